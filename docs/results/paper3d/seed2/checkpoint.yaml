lrwalk_checkpoint: 1
config_hash: 19aa71274c9ff602
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 1
stage_generation: 9
generation: 509
evaluations: 76350
generation_rows: 509
stage_started: true
elite_fitness: [75.92857439604182, 77.3537352405461, 77.27176215094208, 78.27623965329072, 76.63978086816309, 77.66998401043693, 78.36241768960326, 77.02511473130264, 75.3399037260594]
previous_elite_fitness: [76.46335416276, 75.66674298829294, 75.77972880054004, 76.65010715467203, 75.30697310181591, 75.75085834155871, 75.72701426127576, 75.06827523991078, 76.61831424682899, 76.52044814328815, 75.86288746451258, 76.50106589395877, 76.4505913619943, 75.79813280887312, 75.21186061145605, 75.68241321412869, 75.58785411389604, 76.18869938946308, 76.60632802187516, 75.64673187250095, 75.75835136876191, 76.19181672862315, 75.91566826510598, 78.28719217818951, 76.81720164641011, 76.66602681718773, 76.7644822252288, 75.4692395776473, 75.82668372720875, 77.56620322026917, 76.9303979808454, 76.35423042371697, 76.78091385672701, 76.97975074752854, 77.43428717788724, 75.97181522292489, 76.11183697657758, 77.07442381450728, 76.50475303609382, 79.03912837745715, 78.0001812073686, 78.03908263847417, 77.74004127865274, 77.29530542437031, 78.43008091235484, 77.0132608311145, 77.84175918330958, 76.57790436216999, 77.95748382687144, 76.51916571258768]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508]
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
    learning_rates: {upper_body: 0.943670068746967, inter_leg: 1.020671912544826, stance_knee: 1.0607754021820186, swing_knee: 1.0916483069724483, stance_ankle: 0.9941384614867244, swing_ankle: 0.8687683516831805, hip_adduction: 1.0368773509589815}
    pd_gains:
      upper_body: {kp: 36.79211372545473, kd: 1.0940340411780927}
      inter_leg: {kp: 28.141084556058253, kd: 0.3137591550050337}
      stance_knee: {kp: 39.64035686015147, kd: 1.119212670273003}
      swing_knee: {kp: 2.502810816670704, kd: 0.056069285301738735}
      stance_ankle: {kp: 34.3624137990262, kd: 0.4341783638172883}
      swing_ankle: {kp: 6.6608582135642775, kd: 0.34761028774981084}
      hip_adduction: {kp: 15.619841568787722, kd: 1.110190234869539}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13139487565822325, phi_a_st: 0.0624498117288033, dphi_b: -0.167720126712138, dphi_k_st: 0.15833345550884576, dphi_k_sw: 0.06514583461344048, dphi_a_st: 0.018348632517876756, bias: -0.27185811604954624}
      inter_leg: {phi_t_st: 0.22508664960014366, phi_il: -0.0931213044027431, phi_k_st: 0.08351043085800082, phi_k_sw: -0.11405357478475264, phi_a_st: 0.1347423154158015, dphi_il: -0.4001306211939323, bias: 0.8143730351968121}
      stance_knee: {phi_k_st: -0.011788337665067646, dphi_k_st: -0.047585796714860344, bias: 0.05820568680769832}
      swing_knee: {phi_k_sw: 0.1219732777022356, dphi_k_sw: 0.005650538949843915, bias: -0.1814893312565356}
      stance_ankle: {phi_b: 0.10836630583680802, phi_k_st: 0.011219845334985016, phi_a_st: 0.15787732103405105, phi_a_sw: 0.1314322725168348, dphi_t_st: 0.04679450790234727, dphi_il: 0.09399857189549556, dphi_k_st: -0.10452261211810102, dphi_a_st: 0.02094301491583263, dphi_a_sw: 0.01869496069072184, bias: -0.39085280799816324}
      swing_ankle: {phi_a_sw: 0.07074343743859406, dphi_a_sw: 0.16333022945164108, bias: 0.031209443592693613}
      hip_adduction: {phi_a_st: 0.06119221166564525, dphi_a_st: 0.04286901587205633, phi_roll: 0.061559128618499166, phi_yaw: -0.09555115307492926, phi_add: 0.16332635795939832, dphi_roll: 0.35470979747203774, dphi_yaw: 0.1232707186944767, dphi_add: -0.021607339154517853, bias: 0.16398709166517042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222849693789389, inter_leg: 1.0532394450298366, stance_knee: 1.012060073552208, swing_knee: 1.0668012272871124, stance_ankle: 0.9922008999329441, swing_ankle: 0.9070370379461881, hip_adduction: 1.0256762873893714}
    pd_gains:
      upper_body: {kp: 36.78709835343507, kd: 1.0873676094708458}
      inter_leg: {kp: 28.132658330059176, kd: 0.32938994793836573}
      stance_knee: {kp: 39.6270063092734, kd: 1.0835570894309245}
      swing_knee: {kp: 2.60187002952485, kd: 0.044993420342619064}
      stance_ankle: {kp: 34.36188492320406, kd: 0.44071800420875284}
      swing_ankle: {kp: 6.674817859080938, kd: 0.3624080242944402}
      hip_adduction: {kp: 15.62854753728924, kd: 1.1560409728491672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338234477876207, phi_a_st: 0.07407670119954546, dphi_b: -0.1807170773686862, dphi_k_st: 0.13435119191478065, dphi_k_sw: 0.07668223632124273, dphi_a_st: 0.024115100598575495, bias: -0.2664264940945975}
      inter_leg: {phi_t_st: 0.20348756717259603, phi_il: -0.07453560719014071, phi_k_st: 0.08442485524263212, phi_k_sw: -0.1159220734053015, phi_a_st: 0.14038741764328572, dphi_il: -0.42171444802645425, bias: 0.7913005940185189}
      stance_knee: {phi_k_st: -0.033045037964043476, dphi_k_st: -0.001744691017248173, bias: 0.02783881664642599}
      swing_knee: {phi_k_sw: 0.1371428826444286, dphi_k_sw: 0.011890780235020501, bias: -0.23312116555148163}
      stance_ankle: {phi_b: 0.09534643835573978, phi_k_st: 0.003309757571533932, phi_a_st: 0.1608858982725518, phi_a_sw: 0.1302673943276808, dphi_t_st: 0.04732327540842455, dphi_il: 0.0951126336112116, dphi_k_st: -0.10395468481183928, dphi_a_st: 0.023867199546768816, dphi_a_sw: 0.05936601064312964, bias: -0.41236631539472807}
      swing_ankle: {phi_a_sw: 0.06337882846358299, dphi_a_sw: 0.2029902173890977, bias: 0.029635491628592824}
      hip_adduction: {phi_a_st: 0.019330231596935504, dphi_a_st: 0.06134188591699631, phi_roll: 0.062266201260786136, phi_yaw: -0.09528357272123693, phi_add: 0.1611299472703413, dphi_roll: 0.38317371323785826, dphi_yaw: 0.12826860938305323, dphi_add: -0.016812048959307924, bias: 0.1842142458580699}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9477851840717465, inter_leg: 1.0109114432699797, stance_knee: 1.0399410962497142, swing_knee: 1.0363377850852744, stance_ankle: 1.0015791168998958, swing_ankle: 0.8867729246383135, hip_adduction: 1.0512397145594508}
    pd_gains:
      upper_body: {kp: 36.75900566002321, kd: 1.0866118305339052}
      inter_leg: {kp: 28.148787901875142, kd: 0.3273642689020363}
      stance_knee: {kp: 39.62979243851122, kd: 1.1171828066868645}
      swing_knee: {kp: 2.538211854130438, kd: 0.05444516663638998}
      stance_ankle: {kp: 34.329300886438034, kd: 0.40669624618854633}
      swing_ankle: {kp: 6.673938560496502, kd: 0.3728726420291855}
      hip_adduction: {kp: 15.60815594045776, kd: 1.1222655372105657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14257074558328062, phi_a_st: 0.07135377970932595, dphi_b: -0.17456851385771974, dphi_k_st: 0.13771990559797756, dphi_k_sw: 0.06648965768940117, dphi_a_st: 0.034893453181313386, bias: -0.2767280691239762}
      inter_leg: {phi_t_st: 0.22194878997314524, phi_il: -0.09249768931503277, phi_k_st: 0.046089259624549586, phi_k_sw: -0.10242222744435708, phi_a_st: 0.13805384037716265, dphi_il: -0.3987114893549971, bias: 0.7814359882772167}
      stance_knee: {phi_k_st: -0.06541876829511634, dphi_k_st: -0.01591481456202241, bias: 0.03679454933735269}
      swing_knee: {phi_k_sw: 0.06067777597492108, dphi_k_sw: -0.03279847626016597, bias: -0.24428645652230505}
      stance_ankle: {phi_b: 0.08662865546922005, phi_k_st: -0.0055528236959254944, phi_a_st: 0.16432607042746955, phi_a_sw: 0.14797382074244142, dphi_t_st: 0.02719135826776979, dphi_il: 0.06528736716153635, dphi_k_st: -0.08570578459854485, dphi_a_st: 0.018075413455092094, dphi_a_sw: 0.032439870874353606, bias: -0.41274769998328326}
      swing_ankle: {phi_a_sw: 0.06130114093508841, dphi_a_sw: 0.19501795050999396, bias: 0.024526872897259914}
      hip_adduction: {phi_a_st: 0.025556969205725696, dphi_a_st: 0.05460403502161933, phi_roll: 0.07018126207896574, phi_yaw: -0.08064285299051316, phi_add: 0.17031105753006073, dphi_roll: 0.4163373889980276, dphi_yaw: 0.06118270122183112, dphi_add: -0.0474711591260461, bias: 0.16490448521440074}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9164164595796984, inter_leg: 1.0324014092531693, stance_knee: 1.0274761797267156, swing_knee: 1.0889243832896345, stance_ankle: 0.9756640043097962, swing_ankle: 0.9176788653738042, hip_adduction: 1.034079688201084}
    pd_gains:
      upper_body: {kp: 36.76450304783851, kd: 1.0693586787537581}
      inter_leg: {kp: 28.083289509203368, kd: 0.2807357068768483}
      stance_knee: {kp: 39.641872666695555, kd: 1.0822680489773142}
      swing_knee: {kp: 2.528026273497555, kd: 0.05196754050817797}
      stance_ankle: {kp: 34.339173615785725, kd: 0.4294517715908741}
      swing_ankle: {kp: 6.6779412952737625, kd: 0.3469927251751188}
      hip_adduction: {kp: 15.617922926575998, kd: 1.1162798173287414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13047787619200954, phi_a_st: 0.06777419412216319, dphi_b: -0.15646247966655577, dphi_k_st: 0.16251251000844322, dphi_k_sw: 0.061159770540966545, dphi_a_st: 0.032707642647130615, bias: -0.2458469913626428}
      inter_leg: {phi_t_st: 0.2152616164014624, phi_il: -0.07286570352198464, phi_k_st: 0.07792806022359164, phi_k_sw: -0.12419213222330755, phi_a_st: 0.15335725589382548, dphi_il: -0.42171970381117646, bias: 0.7826538615518094}
      stance_knee: {phi_k_st: -0.0389902548396769, dphi_k_st: -0.034644290315181105, bias: 0.045422723515151475}
      swing_knee: {phi_k_sw: 0.15228350642808614, dphi_k_sw: -0.026744208500230685, bias: -0.22313117282204772}
      stance_ankle: {phi_b: 0.08156409049438816, phi_k_st: -0.013402816119891803, phi_a_st: 0.16396594912824466, phi_a_sw: 0.11951947142991051, dphi_t_st: 0.06449462518819267, dphi_il: 0.07938240939957017, dphi_k_st: -0.1122414299976358, dphi_a_st: 0.02791359567791619, dphi_a_sw: 0.03486019270442064, bias: -0.4136409007393622}
      swing_ankle: {phi_a_sw: 0.03916075284795798, dphi_a_sw: 0.20592695585943205, bias: 0.025513263977000034}
      hip_adduction: {phi_a_st: 0.07193004305496024, dphi_a_st: 0.0745563195252368, phi_roll: 0.0644813546084387, phi_yaw: -0.06584308740805601, phi_add: 0.16037018486380045, dphi_roll: 0.35622221439508955, dphi_yaw: 0.09348950574898793, dphi_add: -0.027696538839415336, bias: 0.16566585762743763}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.976346813231914, inter_leg: 1.0678558587537916, stance_knee: 1.0487240206335442, swing_knee: 1.0679308031214956, stance_ankle: 0.9760862546777159, swing_ankle: 0.9116658399081632, hip_adduction: 1.0225174179517604}
    pd_gains:
      upper_body: {kp: 36.769616134215966, kd: 1.076895944995813}
      inter_leg: {kp: 28.15417213794233, kd: 0.252465847065468}
      stance_knee: {kp: 39.63502311357732, kd: 1.1195605039826615}
      swing_knee: {kp: 2.577435084857577, kd: 0.0477608652055629}
      stance_ankle: {kp: 34.37299690593019, kd: 0.4213869302054304}
      swing_ankle: {kp: 6.66904570718224, kd: 0.3994120853091262}
      hip_adduction: {kp: 15.615658603265896, kd: 1.1303459722657527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12625180227995467, phi_a_st: 0.09027625208991813, dphi_b: -0.17248438719335416, dphi_k_st: 0.1528903103524209, dphi_k_sw: 0.0934095553036578, dphi_a_st: 0.02755915463869799, bias: -0.264332503066992}
      inter_leg: {phi_t_st: 0.21818625715062623, phi_il: -0.0483957882539415, phi_k_st: 0.05986543153882372, phi_k_sw: -0.11676790242240745, phi_a_st: 0.15220474253049127, dphi_il: -0.42305943907352905, bias: 0.7720674056491498}
      stance_knee: {phi_k_st: -0.028455960179041388, dphi_k_st: -0.031667832384629224, bias: 0.04519798401362892}
      swing_knee: {phi_k_sw: 0.1338020715377719, dphi_k_sw: 0.010685211727150364, bias: -0.2504268340501691}
      stance_ankle: {phi_b: 0.08911039136138477, phi_k_st: 0.00951111962801106, phi_a_st: 0.15522950426475626, phi_a_sw: 0.12290890330829282, dphi_t_st: 0.04428421170305757, dphi_il: 0.0864497284073894, dphi_k_st: -0.11115064505631586, dphi_a_st: 0.021912289993044978, dphi_a_sw: 0.012258518281043452, bias: -0.40659591940794043}
      swing_ankle: {phi_a_sw: 0.003427475186102507, dphi_a_sw: 0.1890343648865907, bias: 0.03805096326641121}
      hip_adduction: {phi_a_st: 0.07815423685462303, dphi_a_st: 0.055273496617662926, phi_roll: 0.04421927573090673, phi_yaw: -0.08593513946554802, phi_add: 0.16564072826801948, dphi_roll: 0.3514562579639482, dphi_yaw: 0.1422236495067186, dphi_add: -0.012868660430530216, bias: 0.1618843787832523}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357737586360444, inter_leg: 1.0689143997914259, stance_knee: 1.039111190048727, swing_knee: 1.0632694328887005, stance_ankle: 0.9546721936345609, swing_ankle: 0.8877280729599968, hip_adduction: 1.0395816303822711}
    pd_gains:
      upper_body: {kp: 36.76988361196962, kd: 1.0833007227640377}
      inter_leg: {kp: 28.160548372114068, kd: 0.2755030520817231}
      stance_knee: {kp: 39.65566520691828, kd: 1.1090858361306257}
      swing_knee: {kp: 2.579836424419837, kd: 0.04119139500377073}
      stance_ankle: {kp: 34.33244446343931, kd: 0.43004693845619957}
      swing_ankle: {kp: 6.626938848828253, kd: 0.35378319698894284}
      hip_adduction: {kp: 15.609840215187615, kd: 1.1403874854251175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13197956868982993, phi_a_st: 0.09184270013753741, dphi_b: -0.15301549963728056, dphi_k_st: 0.16585286727609733, dphi_k_sw: 0.106700242463051, dphi_a_st: 0.019845266836052047, bias: -0.26525162460563095}
      inter_leg: {phi_t_st: 0.20871855892016478, phi_il: -0.08740887655039419, phi_k_st: 0.0718706281321049, phi_k_sw: -0.12257259653297821, phi_a_st: 0.15091359255450024, dphi_il: -0.3999274959984686, bias: 0.8123641135052395}
      stance_knee: {phi_k_st: -0.017516599966204773, dphi_k_st: -0.01124444525611408, bias: 0.016581364600174342}
      swing_knee: {phi_k_sw: 0.12216602957649349, dphi_k_sw: 0.010827222823983648, bias: -0.1876223772792396}
      stance_ankle: {phi_b: 0.1063122694924745, phi_k_st: 0.024619957799384667, phi_a_st: 0.19134505817049094, phi_a_sw: 0.14415166297852422, dphi_t_st: 0.030883646170557427, dphi_il: 0.09860748481434746, dphi_k_st: -0.12660207624880573, dphi_a_st: 0.027696292121985776, dphi_a_sw: 0.018713569887439236, bias: -0.3948299811438149}
      swing_ankle: {phi_a_sw: 0.08674069464179884, dphi_a_sw: 0.1953535757700876, bias: 0.022540397236469088}
      hip_adduction: {phi_a_st: 0.11085637284251451, dphi_a_st: 0.03971929490651249, phi_roll: 0.04645528344667775, phi_yaw: -0.04037297132240577, phi_add: 0.1432114061684309, dphi_roll: 0.38009716808061783, dphi_yaw: 0.12965014898843252, dphi_add: -0.024171043168096318, bias: 0.15996107182485333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9146946333439707, inter_leg: 1.0579393913167363, stance_knee: 1.0344764362276824, swing_knee: 1.0766037205344317, stance_ankle: 0.9837211796209884, swing_ankle: 0.8836580836515626, hip_adduction: 1.0405568598871484}
    pd_gains:
      upper_body: {kp: 36.78934364449536, kd: 1.0933357256422065}
      inter_leg: {kp: 28.13384627227319, kd: 0.30504942699290905}
      stance_knee: {kp: 39.63001680128237, kd: 1.0869711389590273}
      swing_knee: {kp: 2.580971063646182, kd: 0.04064533801209887}
      stance_ankle: {kp: 34.3609921105399, kd: 0.44339429725675467}
      swing_ankle: {kp: 6.670732029466731, kd: 0.41510518936079527}
      hip_adduction: {kp: 15.622145779262741, kd: 1.139138790679489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14275200607037902, phi_a_st: 0.07636676832342279, dphi_b: -0.1722611992375804, dphi_k_st: 0.13538364024758567, dphi_k_sw: 0.08373756088806902, dphi_a_st: 0.01602759674743775, bias: -0.27066078149590966}
      inter_leg: {phi_t_st: 0.20505243750558116, phi_il: -0.07494571295284523, phi_k_st: 0.08574142281814541, phi_k_sw: -0.11904384040198693, phi_a_st: 0.14442343931365897, dphi_il: -0.4218601320418009, bias: 0.8175630663001996}
      stance_knee: {phi_k_st: -0.012343735787354445, dphi_k_st: 0.0007734519632215824, bias: 0.0699915147753702}
      swing_knee: {phi_k_sw: 0.13781013028697972, dphi_k_sw: -0.00743325531800133, bias: -0.23178762988247775}
      stance_ankle: {phi_b: 0.08728830438769358, phi_k_st: -0.0024313235998974173, phi_a_st: 0.16076372733331346, phi_a_sw: 0.09893419872476239, dphi_t_st: 0.04515398637657658, dphi_il: 0.0843463991514548, dphi_k_st: -0.10471238146938075, dphi_a_st: 0.02441258267523818, dphi_a_sw: 0.03319476742396726, bias: -0.40963366532011025}
      swing_ankle: {phi_a_sw: 0.06981990244171635, dphi_a_sw: 0.19002012085488465, bias: 0.036692496312700044}
      hip_adduction: {phi_a_st: 0.022473308815243336, dphi_a_st: 0.03524666714062305, phi_roll: 0.05647250696938664, phi_yaw: -0.09530915585044704, phi_add: 0.15805639093990825, dphi_roll: 0.3743404154479497, dphi_yaw: 0.07587943320204982, dphi_add: -0.04912851066745486, bias: 0.17997533662142917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9624904914700049, inter_leg: 1.048599005522062, stance_knee: 1.010066990109341, swing_knee: 1.046300899778411, stance_ankle: 1.0155762104939996, swing_ankle: 0.9101131441529569, hip_adduction: 1.023989083562577}
    pd_gains:
      upper_body: {kp: 36.76076612889061, kd: 1.0837218796511927}
      inter_leg: {kp: 28.12049360309861, kd: 0.30803991895556154}
      stance_knee: {kp: 39.604723232602545, kd: 1.0911739602408883}
      swing_knee: {kp: 2.571701086222246, kd: 0.04994328355953948}
      stance_ankle: {kp: 34.336874328418055, kd: 0.44729519829304354}
      swing_ankle: {kp: 6.67784467209462, kd: 0.4215177024656788}
      hip_adduction: {kp: 15.596377488987851, kd: 1.1158614935501268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.131973308272636, phi_a_st: 0.06358630457186742, dphi_b: -0.1824883998362215, dphi_k_st: 0.16327822684095783, dphi_k_sw: 0.08883598058431316, dphi_a_st: 0.04078299675353801, bias: -0.26734356851814967}
      inter_leg: {phi_t_st: 0.20354498183270237, phi_il: -0.06242592839270386, phi_k_st: 0.06413542232663522, phi_k_sw: -0.11070203662277962, phi_a_st: 0.13797837406365487, dphi_il: -0.3882332131069652, bias: 0.7785147432907306}
      stance_knee: {phi_k_st: -0.02408363788935108, dphi_k_st: 0.012626590461024736, bias: 0.036643269721184965}
      swing_knee: {phi_k_sw: 0.1279443966051748, dphi_k_sw: -0.007763793238353115, bias: -0.24233708486842265}
      stance_ankle: {phi_b: 0.08181695787643266, phi_k_st: 0.022563398050347273, phi_a_st: 0.17821659505122808, phi_a_sw: 0.11824578152048744, dphi_t_st: 0.03083374310872904, dphi_il: 0.08520535485362782, dphi_k_st: -0.09226361875526654, dphi_a_st: 0.017881903269116033, dphi_a_sw: 0.01160286498101188, bias: -0.4032900342835796}
      swing_ankle: {phi_a_sw: 0.06075726714186219, dphi_a_sw: 0.1892002832836638, bias: 0.03030777060108033}
      hip_adduction: {phi_a_st: 0.05821047134299648, dphi_a_st: 0.04374660720375584, phi_roll: 0.08474512180235425, phi_yaw: -0.11911552019042859, phi_add: 0.1649702794464479, dphi_roll: 0.3782186885527426, dphi_yaw: 0.06693123433084135, dphi_add: 0.011983031348705622, bias: 0.18216785656004894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9594741791488053, inter_leg: 1.0670056368047431, stance_knee: 1.0423649430728776, swing_knee: 1.0478445716398477, stance_ankle: 0.9837211796209884, swing_ankle: 0.8836580836515626, hip_adduction: 1.0405568598871484}
    pd_gains:
      upper_body: {kp: 36.79793619558919, kd: 1.0997031675390998}
      inter_leg: {kp: 28.148136102823965, kd: 0.30504942699290905}
      stance_knee: {kp: 39.63001680128237, kd: 1.0904366305330848}
      swing_knee: {kp: 2.580971063646182, kd: 0.04064533801209887}
      stance_ankle: {kp: 34.318330253969116, kd: 0.4329232980572473}
      swing_ankle: {kp: 6.654045457721672, kd: 0.41510518936079527}
      hip_adduction: {kp: 15.617799281320078, kd: 1.139138790679489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14275200607037902, phi_a_st: 0.08025656250188073, dphi_b: -0.1722611992375804, dphi_k_st: 0.1796837029175395, dphi_k_sw: 0.09801923025381505, dphi_a_st: 0.04069909526313032, bias: -0.2698750635171969}
      inter_leg: {phi_t_st: 0.24216321886231498, phi_il: -0.09270209041115281, phi_k_st: 0.0848487938032656, phi_k_sw: -0.10336540974255479, phi_a_st: 0.13223005584713268, dphi_il: -0.4218601320418009, bias: 0.8175630663001996}
      stance_knee: {phi_k_st: -0.04972360044349123, dphi_k_st: -0.01915798579375242, bias: 0.0699915147753702}
      swing_knee: {phi_k_sw: 0.1275809339318426, dphi_k_sw: 0.025727004511144746, bias: -0.18203784389822245}
      stance_ankle: {phi_b: 0.10608020670419975, phi_k_st: 0.003930107624526193, phi_a_st: 0.16076372733331346, phi_a_sw: 0.09893419872476239, dphi_t_st: 0.051216440124209194, dphi_il: 0.0843463991514548, dphi_k_st: -0.08152144879577125, dphi_a_st: 0.017395592343227403, dphi_a_sw: 0.041438223167599195, bias: -0.3948623537645166}
      swing_ankle: {phi_a_sw: 0.059448988860733, dphi_a_sw: 0.19162457149092543, bias: 0.036692496312700044}
      hip_adduction: {phi_a_st: 0.0848418930828366, dphi_a_st: 0.03524666714062305, phi_roll: 0.04148344681777172, phi_yaw: -0.09412977731342675, phi_add: 0.17862288810177146, dphi_roll: 0.3693304578445161, dphi_yaw: 0.07587943320204982, dphi_add: -0.04912851066745486, bias: 0.17711133134521784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921431476575278, inter_leg: 1.0175117914407246, stance_knee: 1.0064456832652409, swing_knee: 1.0517551544054273, stance_ankle: 0.997858332255845, swing_ankle: 0.890582428961522, hip_adduction: 1.0636643679715476}
    pd_gains:
      upper_body: {kp: 36.79920828006873, kd: 1.0676859289806224}
      inter_leg: {kp: 28.103253638165675, kd: 0.29570729972709736}
      stance_knee: {kp: 39.60093723108333, kd: 1.0974693375703415}
      swing_knee: {kp: 2.615091868677894, kd: 0.05127619824544195}
      stance_ankle: {kp: 34.33212019717191, kd: 0.4238740668242733}
      swing_ankle: {kp: 6.652936411983432, kd: 0.3440478089584862}
      hip_adduction: {kp: 15.613107100911574, kd: 1.12306226018831}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14017632866500437, phi_a_st: 0.05799118860402891, dphi_b: -0.17467265786396277, dphi_k_st: 0.16633209297705565, dphi_k_sw: 0.08107051460746965, dphi_a_st: 0.025708057660936808, bias: -0.25219367863621556}
      inter_leg: {phi_t_st: 0.24038676420668983, phi_il: -0.06267261517720575, phi_k_st: 0.0524896531094856, phi_k_sw: -0.11199388412157449, phi_a_st: 0.16545633254710282, dphi_il: -0.42031820090217004, bias: 0.787711432948549}
      stance_knee: {phi_k_st: -0.05743338690162079, dphi_k_st: -0.007282912454584152, bias: 0.0545557168733201}
      swing_knee: {phi_k_sw: 0.12276034061827037, dphi_k_sw: 0.01461918042242584, bias: -0.18896206496617746}
      stance_ankle: {phi_b: 0.08155663128893824, phi_k_st: 0.008802026446407492, phi_a_st: 0.1709966170776416, phi_a_sw: 0.10989789081978811, dphi_t_st: 0.047920691922154965, dphi_il: 0.08637178037163852, dphi_k_st: -0.10815260931312742, dphi_a_st: 0.04120609411420596, dphi_a_sw: 0.02400242967910756, bias: -0.3979624952957034}
      swing_ankle: {phi_a_sw: 0.039696640280828685, dphi_a_sw: 0.1797230195769668, bias: 0.04203090656209701}
      hip_adduction: {phi_a_st: 0.058626255742016506, dphi_a_st: 0.025488615703821868, phi_roll: 0.03004680741750189, phi_yaw: -0.08297086135365536, phi_add: 0.17513663147268263, dphi_roll: 0.3324886654355837, dphi_yaw: 0.09103723623049254, dphi_add: -0.02750987833795095, bias: 0.14339174834953947}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9525610292288003, inter_leg: 1.027959239580453, stance_knee: 1.0352228718232637, swing_knee: 1.057315225124661, stance_ankle: 0.991287188298633, swing_ankle: 0.8755655668238942, hip_adduction: 1.0321813443938785}
    pd_gains:
      upper_body: {kp: 36.794414056145015, kd: 1.0844835690031418}
      inter_leg: {kp: 28.15122374650511, kd: 0.3109069820982762}
      stance_knee: {kp: 39.625323659827714, kd: 1.0689030558060226}
      swing_knee: {kp: 2.608115195348837, kd: 0.05064795734607695}
      stance_ankle: {kp: 34.36712049627906, kd: 0.42026500663412586}
      swing_ankle: {kp: 6.620232194481548, kd: 0.4067718394326746}
      hip_adduction: {kp: 15.617863865644603, kd: 1.1768223770136708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338781208009361, phi_a_st: 0.06554436749603317, dphi_b: -0.17855974814933734, dphi_k_st: 0.16085261783084812, dphi_k_sw: 0.07199688264263521, dphi_a_st: 0.028233071654493253, bias: -0.2484818174973479}
      inter_leg: {phi_t_st: 0.24957457591129514, phi_il: -0.04538999901531752, phi_k_st: 0.05194657426186753, phi_k_sw: -0.1107349917981725, phi_a_st: 0.16250636816480893, dphi_il: -0.4212388937432209, bias: 0.8079171227733123}
      stance_knee: {phi_k_st: -0.060568812100888825, dphi_k_st: -0.016741890186369866, bias: 0.03187965371018685}
      swing_knee: {phi_k_sw: 0.1215570369498408, dphi_k_sw: 0.021523966507355836, bias: -0.19391749736287292}
      stance_ankle: {phi_b: 0.11080195930539997, phi_k_st: 0.009883123770093327, phi_a_st: 0.1725421879890526, phi_a_sw: 0.1154037619688063, dphi_t_st: 0.05298950913566171, dphi_il: 0.08390678164766256, dphi_k_st: -0.10810781813514125, dphi_a_st: 0.03381000846725108, dphi_a_sw: 0.01972335115874748, bias: -0.4124200340503113}
      swing_ankle: {phi_a_sw: 0.04875408261058355, dphi_a_sw: 0.17136488287561802, bias: 0.047059840207763576}
      hip_adduction: {phi_a_st: 0.057662624563618384, dphi_a_st: 0.03561947954134456, phi_roll: 0.049190444801008426, phi_yaw: -0.1014287168651358, phi_add: 0.18244276570213588, dphi_roll: 0.3514667351962514, dphi_yaw: 0.13190584621677887, dphi_add: -0.03461655791705733, bias: 0.13934618290894135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9451866501656372, inter_leg: 1.049043790019829, stance_knee: 1.0111870665339437, swing_knee: 1.0473911426027485, stance_ankle: 0.9760949805924714, swing_ankle: 0.9055597438151323, hip_adduction: 1.0362127344487995}
    pd_gains:
      upper_body: {kp: 36.773680613590635, kd: 1.0731266803985942}
      inter_leg: {kp: 28.135617721994358, kd: 0.3312143081085971}
      stance_knee: {kp: 39.60110865655693, kd: 1.1110379585757828}
      swing_knee: {kp: 2.575722977625078, kd: 0.04176848083067747}
      stance_ankle: {kp: 34.33836915230514, kd: 0.44284833989635564}
      swing_ankle: {kp: 6.661237993963629, kd: 0.35431988728168284}
      hip_adduction: {kp: 15.613925663990175, kd: 1.1153003822281893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13201261989938085, phi_a_st: 0.05208304304489033, dphi_b: -0.1856021948743992, dphi_k_st: 0.1484723071263307, dphi_k_sw: 0.09932332115007736, dphi_a_st: 0.02961961191243446, bias: -0.2645651779320643}
      inter_leg: {phi_t_st: 0.2605773480968436, phi_il: -0.040997796983217046, phi_k_st: 0.06196234078582313, phi_k_sw: -0.11854147982058483, phi_a_st: 0.15974174595633556, dphi_il: -0.40814777985207806, bias: 0.8080037889797442}
      stance_knee: {phi_k_st: -0.028792689854813053, dphi_k_st: -0.01330828365303974, bias: 0.040579637647497786}
      swing_knee: {phi_k_sw: 0.12485175107017321, dphi_k_sw: -0.014771065119402692, bias: -0.2399968618726192}
      stance_ankle: {phi_b: 0.07607763567124765, phi_k_st: 0.02051105109286005, phi_a_st: 0.1908347658557835, phi_a_sw: 0.13712288638449305, dphi_t_st: 0.0618401920593342, dphi_il: 0.08855046360013928, dphi_k_st: -0.07648220789737997, dphi_a_st: 0.02763321493207253, dphi_a_sw: 0.02026715138860797, bias: -0.4039251347650255}
      swing_ankle: {phi_a_sw: 0.07919763076485904, dphi_a_sw: 0.1518694649806641, bias: 0.03248324289617546}
      hip_adduction: {phi_a_st: 0.10388198714994858, dphi_a_st: 0.027587257819679068, phi_roll: 0.05674572535325697, phi_yaw: -0.10995914483018136, phi_add: 0.15270251671826862, dphi_roll: 0.408579930830722, dphi_yaw: 0.12833977324906043, dphi_add: -0.025679987779246346, bias: 0.1751481888547874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9477812786758548, inter_leg: 1.0271308673963653, stance_knee: 1.0227757514256732, swing_knee: 1.0652755946020156, stance_ankle: 0.9771429032702349, swing_ankle: 0.8777141321713137, hip_adduction: 1.024309860136007}
    pd_gains:
      upper_body: {kp: 36.79196753610762, kd: 1.116445446297555}
      inter_leg: {kp: 28.13976504774173, kd: 0.24938209717906062}
      stance_knee: {kp: 39.63721622252529, kd: 1.0600953344229105}
      swing_knee: {kp: 2.597147643093666, kd: 0.04547905912969991}
      stance_ankle: {kp: 34.367546928442096, kd: 0.4284945530889508}
      swing_ankle: {kp: 6.677605248563634, kd: 0.3414479432973493}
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
      upper_body: {phi_b: 0.12538595083317322, phi_a_st: 0.08364956640639926, dphi_b: -0.17352023792717564, dphi_k_st: 0.15866426019999033, dphi_k_sw: 0.11674753712417756, dphi_a_st: 0.02562207264043596, bias: -0.26014965250910915}
      inter_leg: {phi_t_st: 0.2254972983488553, phi_il: -0.0866625485681847, phi_k_st: 0.06491909900672962, phi_k_sw: -0.11186857938656292, phi_a_st: 0.13585566157778486, dphi_il: -0.43287342103559645, bias: 0.8075238600570432}
      stance_knee: {phi_k_st: -0.011869207136491, dphi_k_st: -0.03432453728107275, bias: 0.01254818417458191}
      swing_knee: {phi_k_sw: 0.11938370147526767, dphi_k_sw: -0.015225365775977117, bias: -0.18897243723877433}
      stance_ankle: {phi_b: 0.12024629420515964, phi_k_st: 0.00942737923803455, phi_a_st: 0.16302613472713545, phi_a_sw: 0.13224776653442608, dphi_t_st: 0.04987984737164076, dphi_il: 0.09319311384125117, dphi_k_st: -0.10481349765177819, dphi_a_st: 0.03181112572047144, dphi_a_sw: 0.027908146410667915, bias: -0.4176079654533219}
      swing_ankle: {phi_a_sw: 0.055835568738943187, dphi_a_sw: 0.16557882287291692, bias: 0.04590651736506193}
      hip_adduction: {phi_a_st: 0.07534492735748563, dphi_a_st: 0.02758707738334058, phi_roll: 0.046628475867779594, phi_yaw: -0.09332605716021103, phi_add: 0.15849937642840084, dphi_roll: 0.35313030088641556, dphi_yaw: 0.13513530690397668, dphi_add: -0.025545707386560108, bias: 0.14197066792411892}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509624257968088, inter_leg: 1.0271308673963653, stance_knee: 1.0423649430728776, swing_knee: 1.058665968419962, stance_ankle: 0.9785578322319485, swing_ankle: 0.9121719515315532, hip_adduction: 1.024309860136007}
    pd_gains:
      upper_body: {kp: 36.79196753610762, kd: 1.1142894548408542}
      inter_leg: {kp: 28.15300046722412, kd: 0.2492559662001949}
      stance_knee: {kp: 39.63721622252529, kd: 1.0600953344229105}
      swing_knee: {kp: 2.597147643093666, kd: 0.04547905912969991}
      stance_ankle: {kp: 34.367546928442096, kd: 0.42555626984156397}
      swing_ankle: {kp: 6.679036693228558, kd: 0.3414479432973493}
      hip_adduction: {kp: 15.614880783607497, kd: 1.1294936533818494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13223132269701343, phi_a_st: 0.08025656250188073, dphi_b: -0.17352023792717564, dphi_k_st: 0.1796837029175395, dphi_k_sw: 0.09801923025381505, dphi_a_st: 0.04069909526313032, bias: -0.2648635739856641}
      inter_leg: {phi_t_st: 0.24216321886231498, phi_il: -0.09100912361666327, phi_k_st: 0.06491909900672962, phi_k_sw: -0.10336540974255479, phi_a_st: 0.13585566157778486, dphi_il: -0.43287342103559645, bias: 0.7986943840510236}
      stance_knee: {phi_k_st: -0.011869207136491, dphi_k_st: -0.01915798579375242, bias: 0.010510879043424858}
      swing_knee: {phi_k_sw: 0.1275809339318426, dphi_k_sw: 0.025727004511144746, bias: -0.17709478472773313}
      stance_ankle: {phi_b: 0.12024629420515964, phi_k_st: -0.006970856230418325, phi_a_st: 0.1390111591036986, phi_a_sw: 0.1371494277376351, dphi_t_st: 0.050673226362927815, dphi_il: 0.09319311384125117, dphi_k_st: -0.1053278000325996, dphi_a_st: 0.03181112572047144, dphi_a_sw: 0.041438223167599195, bias: -0.4069983265763051}
      swing_ankle: {phi_a_sw: 0.055835568738943187, dphi_a_sw: 0.19162457149092543, bias: 0.04409864601716159}
      hip_adduction: {phi_a_st: 0.06270071633180598, dphi_a_st: 0.03651144209119826, phi_roll: 0.035892786354718854, phi_yaw: -0.09641138119483775, phi_add: 0.15849937642840084, dphi_roll: 0.3899964212074274, dphi_yaw: 0.07691577437104835, dphi_add: -0.014401983803638042, bias: 0.1470431177336786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500765053893677, inter_leg: 1.0022412541173205, stance_knee: 1.0508144267068316, swing_knee: 1.039003286511515, stance_ankle: 0.9838153161952881, swing_ankle: 0.8776253430791986, hip_adduction: 1.0416456291665892}
    pd_gains:
      upper_body: {kp: 36.784304291268164, kd: 1.109387729222169}
      inter_leg: {kp: 28.140587993201205, kd: 0.3286574830176353}
      stance_knee: {kp: 39.599308452218516, kd: 1.0818905819128772}
      swing_knee: {kp: 2.5896149255596, kd: 0.05576153944474052}
      stance_ankle: {kp: 34.33029368349254, kd: 0.42719750540729584}
      swing_ankle: {kp: 6.656972886859528, kd: 0.3585857293381605}
      hip_adduction: {kp: 15.61269360120564, kd: 1.1287875551633104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1315029862387079, phi_a_st: 0.10313351661554833, dphi_b: -0.16572761808583927, dphi_k_st: 0.16450088867644805, dphi_k_sw: 0.08487619810509912, dphi_a_st: 0.035684181090543284, bias: -0.23752733069223084}
      inter_leg: {phi_t_st: 0.23279836761735592, phi_il: -0.06399049421553438, phi_k_st: 0.07728485671466084, phi_k_sw: -0.10734791927907626, phi_a_st: 0.15522248475963255, dphi_il: -0.4159955970275989, bias: 0.8163006164335255}
      stance_knee: {phi_k_st: -0.03822983508214184, dphi_k_st: -0.005232073920406288, bias: 0.03933801742229992}
      swing_knee: {phi_k_sw: 0.11885942062678975, dphi_k_sw: 0.0103313803626474, bias: -0.23749192919611048}
      stance_ankle: {phi_b: 0.10619470586241875, phi_k_st: 0.007738965509849682, phi_a_st: 0.18628392476396502, phi_a_sw: 0.12862607691582953, dphi_t_st: 0.06654934848922013, dphi_il: 0.09483916592955308, dphi_k_st: -0.11622508426306849, dphi_a_st: 0.031820160166553944, dphi_a_sw: 0.03263393919244457, bias: -0.40441938343829004}
      swing_ankle: {phi_a_sw: 0.06189368371932713, dphi_a_sw: 0.18922719046107395, bias: 0.05819698816867173}
      hip_adduction: {phi_a_st: 0.03899020844285215, dphi_a_st: 0.04368984877197014, phi_roll: 0.032295858526387076, phi_yaw: -0.08181531005318016, phi_add: 0.19000390112442458, dphi_roll: 0.3517572012639945, dphi_yaw: 0.12872404553484462, dphi_add: -0.04597002157380053, bias: 0.1447484927157633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9550048899916728, inter_leg: 1.0523140590528584, stance_knee: 1.0141638948765228, swing_knee: 1.0718798772325526, stance_ankle: 1.0065311145918714, swing_ankle: 0.895712072247406, hip_adduction: 1.030180360419505}
    pd_gains:
      upper_body: {kp: 36.784844031256384, kd: 1.1006633822063687}
      inter_leg: {kp: 28.12643927703357, kd: 0.3262738650933223}
      stance_knee: {kp: 39.63153146862617, kd: 1.0962669181015607}
      swing_knee: {kp: 2.5818621328126987, kd: 0.055762957384867695}
      stance_ankle: {kp: 34.36286612391639, kd: 0.44772317227124436}
      swing_ankle: {kp: 6.6607170951101, kd: 0.35935334390981705}
      hip_adduction: {kp: 15.604804869840203, kd: 1.1213431453032667}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11999787157107188, phi_a_st: 0.07439420899413135, dphi_b: -0.17467701273891192, dphi_k_st: 0.14053124003159137, dphi_k_sw: 0.07669840220248242, dphi_a_st: 0.01939701738463945, bias: -0.2638547598995365}
      inter_leg: {phi_t_st: 0.19231802205232953, phi_il: -0.07315961003389956, phi_k_st: 0.08890490238137312, phi_k_sw: -0.10082879756543409, phi_a_st: 0.13409065905030101, dphi_il: -0.38640869834801855, bias: 0.7721319574319011}
      stance_knee: {phi_k_st: -0.0338900676803468, dphi_k_st: 0.021646109585975522, bias: 0.01271302092956806}
      swing_knee: {phi_k_sw: 0.14588475337030749, dphi_k_sw: -0.007205759110699277, bias: -0.2306898964871009}
      stance_ankle: {phi_b: 0.07105938759242011, phi_k_st: -0.0031074684184643486, phi_a_st: 0.1469951183678309, phi_a_sw: 0.129625639156282, dphi_t_st: 0.06932299500420122, dphi_il: 0.09581986325785678, dphi_k_st: -0.09205280493412363, dphi_a_st: 0.015680175651908424, dphi_a_sw: 0.01623731101329027, bias: -0.40670130003103805}
      swing_ankle: {phi_a_sw: 0.05766066086125615, dphi_a_sw: 0.19949506729936056, bias: 0.028122163643662157}
      hip_adduction: {phi_a_st: 0.07387783106041793, dphi_a_st: 0.07128032632042175, phi_roll: 0.08570694776878196, phi_yaw: -0.09456702906252257, phi_add: 0.16238221685759835, dphi_roll: 0.3821557277686108, dphi_yaw: 0.12111433418144793, dphi_add: 0.005179173899359563, bias: 0.1831631998161279}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9786984047206893, inter_leg: 1.0507019026883702, stance_knee: 1.0053099070032416, swing_knee: 1.0653221849401675, stance_ankle: 0.9831692094100482, swing_ankle: 0.8829019485904912, hip_adduction: 1.0271220149846614}
    pd_gains:
      upper_body: {kp: 36.78540584372579, kd: 1.1108884043816545}
      inter_leg: {kp: 28.1519866051577, kd: 0.2829798189057734}
      stance_knee: {kp: 39.65779740847676, kd: 1.0984827747758157}
      swing_knee: {kp: 2.5651202693414676, kd: 0.05554530273775645}
      stance_ankle: {kp: 34.33896931450512, kd: 0.4335129215731845}
      swing_ankle: {kp: 6.67485565277982, kd: 0.35271268529972993}
      hip_adduction: {kp: 15.614827943487846, kd: 1.1414207774564151}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14103026826239692, phi_a_st: 0.05478777495139507, dphi_b: -0.19198898559480299, dphi_k_st: 0.16717560871541304, dphi_k_sw: 0.10842214895079183, dphi_a_st: 0.019659811632370783, bias: -0.2420951487510908}
      inter_leg: {phi_t_st: 0.2218877421495969, phi_il: -0.09287519262324721, phi_k_st: 0.08569109724688583, phi_k_sw: -0.10363588246042237, phi_a_st: 0.1471120641330724, dphi_il: -0.39878334944631205, bias: 0.8195570502292778}
      stance_knee: {phi_k_st: -0.03179916863957519, dphi_k_st: -0.029246831697535294, bias: 0.01694606035906209}
      swing_knee: {phi_k_sw: 0.11698859931585087, dphi_k_sw: 0.013206706704265353, bias: -0.24121003532392118}
      stance_ankle: {phi_b: 0.1046452592942149, phi_k_st: 0.0025969428396213357, phi_a_st: 0.1638176541759912, phi_a_sw: 0.13753370748144977, dphi_t_st: 0.027663124382537933, dphi_il: 0.09249138804397385, dphi_k_st: -0.11687361374183633, dphi_a_st: 0.04069999632606128, dphi_a_sw: 0.013725779900184257, bias: -0.4051261053418803}
      swing_ankle: {phi_a_sw: 0.007654926068120395, dphi_a_sw: 0.17551319809757449, bias: 0.03082349014261611}
      hip_adduction: {phi_a_st: 0.06293920619579772, dphi_a_st: 0.042747942099074274, phi_roll: 0.03852048012922894, phi_yaw: -0.04184553787347586, phi_add: 0.18855227193695057, dphi_roll: 0.3869298875327586, dphi_yaw: 0.13651038708946786, dphi_add: -0.05028676919715131, bias: 0.16930621559330128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590009387108932, inter_leg: 1.0266989731812608, stance_knee: 1.0172337304246883, swing_knee: 1.091137168228803, stance_ankle: 0.9744028583888927, swing_ankle: 0.8767270699101363, hip_adduction: 1.016561526843095}
    pd_gains:
      upper_body: {kp: 36.7872806229611, kd: 1.1162089547472647}
      inter_leg: {kp: 28.143024962994858, kd: 0.31424001714321304}
      stance_knee: {kp: 39.62669962268402, kd: 1.088245830508704}
      swing_knee: {kp: 2.5949024101253144, kd: 0.03583445558771234}
      stance_ankle: {kp: 34.36539366969038, kd: 0.45009802915524205}
      swing_ankle: {kp: 6.66965009331513, kd: 0.4143757039868609}
      hip_adduction: {kp: 15.61541333317439, kd: 1.1535655226430341}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1213010843336003, phi_a_st: 0.0655770744309266, dphi_b: -0.1697929296334453, dphi_k_st: 0.1627102492747651, dphi_k_sw: 0.12060343251506617, dphi_a_st: 0.03951824847265521, bias: -0.26258168609296995}
      inter_leg: {phi_t_st: 0.22432756866457626, phi_il: -0.08024201771421827, phi_k_st: 0.07684923748672481, phi_k_sw: -0.11692375081448476, phi_a_st: 0.1336761509045622, dphi_il: -0.3817136089539891, bias: 0.7813986888370547}
      stance_knee: {phi_k_st: -0.04052624342920575, dphi_k_st: 0.017022286675302402, bias: 0.04807518692823874}
      swing_knee: {phi_k_sw: 0.1101125411497699, dphi_k_sw: -0.02754731297255078, bias: -0.22004661383588606}
      stance_ankle: {phi_b: 0.0701494685172613, phi_k_st: 0.002473488554170806, phi_a_st: 0.18129750896604144, phi_a_sw: 0.1262045967694548, dphi_t_st: 0.06273447013293212, dphi_il: 0.09986944183307175, dphi_k_st: -0.10145030897967333, dphi_a_st: 0.033563494366130715, dphi_a_sw: 0.031087557612233238, bias: -0.4068748852373318}
      swing_ankle: {phi_a_sw: 0.07729458277316664, dphi_a_sw: 0.18253858413856852, bias: 0.01655285563066384}
      hip_adduction: {phi_a_st: 0.06995096581429094, dphi_a_st: 0.06255765509516609, phi_roll: 0.08904490916111424, phi_yaw: -0.09790997698209773, phi_add: 0.17435114777509894, dphi_roll: 0.36075330617153806, dphi_yaw: 0.12260720279976817, dphi_add: 0.0033846499568909658, bias: 0.13962636639461165}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487289772394886, inter_leg: 1.0236659928614205, stance_knee: 1.0106278984345944, swing_knee: 1.0689097067483557, stance_ankle: 0.9667889380793178, swing_ankle: 0.8889352299225425, hip_adduction: 1.0419642152235182}
    pd_gains:
      upper_body: {kp: 36.76003524790722, kd: 1.0826169774794066}
      inter_leg: {kp: 28.13313051822759, kd: 0.33762112021629714}
      stance_knee: {kp: 39.64662139086988, kd: 1.0975063840486445}
      swing_knee: {kp: 2.5797371559525435, kd: 0.03800057632878223}
      stance_ankle: {kp: 34.33681242875065, kd: 0.4474682426462418}
      swing_ankle: {kp: 6.657665129661428, kd: 0.41537071992962976}
      hip_adduction: {kp: 15.625657847886599, kd: 1.1518380865981281}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13004531987054302, phi_a_st: 0.07442223074659911, dphi_b: -0.15238239073239063, dphi_k_st: 0.14309812971153563, dphi_k_sw: 0.09818810990187134, dphi_a_st: 0.00013762550713692853, bias: -0.28494602643447914}
      inter_leg: {phi_t_st: 0.2226834979651478, phi_il: -0.06131561459834804, phi_k_st: 0.06566351964519505, phi_k_sw: -0.12121044638929743, phi_a_st: 0.14353542234121353, dphi_il: -0.410408782207224, bias: 0.7760878845170182}
      stance_knee: {phi_k_st: -0.023919193189576363, dphi_k_st: -0.029935763998855787, bias: 0.040195646839098965}
      swing_knee: {phi_k_sw: 0.17621830253788381, dphi_k_sw: 0.024065899272905006, bias: -0.2378377122075214}
      stance_ankle: {phi_b: 0.07474638599206505, phi_k_st: -0.0028695797306285973, phi_a_st: 0.18742650177268963, phi_a_sw: 0.13321379563335103, dphi_t_st: 0.04182198882361226, dphi_il: 0.10727985623848878, dphi_k_st: -0.12506173516967967, dphi_a_st: 0.02669731343511496, dphi_a_sw: 0.028833612145932757, bias: -0.4157133609130325}
      swing_ankle: {phi_a_sw: 0.02060519205393551, dphi_a_sw: 0.1887951407560028, bias: 0.023657863444930365}
      hip_adduction: {phi_a_st: 0.05367412481648896, dphi_a_st: 0.03872387423030072, phi_roll: 0.050594049202309505, phi_yaw: -0.10159164111498524, phi_add: 0.15576435413494796, dphi_roll: 0.37438265066386983, dphi_yaw: 0.13034447007367392, dphi_add: -0.04948644215883561, bias: 0.16872641923944243}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92518676690223, inter_leg: 1.0249386421884663, stance_knee: 1.0571686146552275, swing_knee: 1.0724161008392468, stance_ankle: 0.9989601781376849, swing_ankle: 0.8807287342543484, hip_adduction: 1.0310936101615866}
    pd_gains:
      upper_body: {kp: 36.762740625925765, kd: 1.0736545388974112}
      inter_leg: {kp: 28.13913048318645, kd: 0.255835864040904}
      stance_knee: {kp: 39.644406574400776, kd: 1.1154758864794587}
      swing_knee: {kp: 2.5809544805410045, kd: 0.04268672179022907}
      stance_ankle: {kp: 34.36164978744127, kd: 0.43453630918676156}
      swing_ankle: {kp: 6.677352926782312, kd: 0.3957544346906441}
      hip_adduction: {kp: 15.629584354235071, kd: 1.121369258593706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11677992293101845, phi_a_st: 0.08081112340231539, dphi_b: -0.17206431577680292, dphi_k_st: 0.15754606411150981, dphi_k_sw: 0.07214412368441572, dphi_a_st: 0.024174338930515644, bias: -0.27165600632204634}
      inter_leg: {phi_t_st: 0.23307517001607578, phi_il: -0.04388977784733775, phi_k_st: 0.06845820815519446, phi_k_sw: -0.11879089927688423, phi_a_st: 0.13834544383846642, dphi_il: -0.4159547991159989, bias: 0.8095607937526381}
      stance_knee: {phi_k_st: -0.04857160073513947, dphi_k_st: -0.035512258158473364, bias: 0.011112713458687395}
      swing_knee: {phi_k_sw: 0.14124513093744995, dphi_k_sw: -0.018786818157123696, bias: -0.1828449293965747}
      stance_ankle: {phi_b: 0.10361044951383623, phi_k_st: 0.007845497608109792, phi_a_st: 0.15299550190331473, phi_a_sw: 0.12852548745389697, dphi_t_st: 0.04734082479112672, dphi_il: 0.07791223684009052, dphi_k_st: -0.10150813940006163, dphi_a_st: 0.029474730400458452, dphi_a_sw: 0.018113599506954035, bias: -0.4113324013264645}
      swing_ankle: {phi_a_sw: 0.06935992481156707, dphi_a_sw: 0.16038410347281581, bias: 0.04150431066753878}
      hip_adduction: {phi_a_st: 0.07368410233650141, dphi_a_st: 0.025267020889852047, phi_roll: 0.048896106105811396, phi_yaw: -0.07727745736943069, phi_add: 0.1522251630739084, dphi_roll: 0.3517578236104296, dphi_yaw: 0.08808089977646007, dphi_add: -0.025037899004144867, bias: 0.16968072710784265}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9599572190231737, inter_leg: 1.0294671432222324, stance_knee: 1.0533552629809906, swing_knee: 1.0529241388171875, stance_ankle: 0.9776954155730784, swing_ankle: 0.8744025714000874, hip_adduction: 1.0208727416232866}
    pd_gains:
      upper_body: {kp: 36.794795153372746, kd: 1.1150257115473614}
      inter_leg: {kp: 28.14116940243885, kd: 0.2528470747549159}
      stance_knee: {kp: 39.63379799727078, kd: 1.0523476003524057}
      swing_knee: {kp: 2.597262661431639, kd: 0.05002020357378558}
      stance_ankle: {kp: 34.3716266548687, kd: 0.4308161438873433}
      swing_ankle: {kp: 6.6838026424929575, kd: 0.34224733725182194}
      hip_adduction: {kp: 15.622376309518003, kd: 1.145779440961603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12194396842659144, phi_a_st: 0.09286438454988431, dphi_b: -0.18388347068069447, dphi_k_st: 0.14438706189750827, dphi_k_sw: 0.12176376456015449, dphi_a_st: 0.027394352490871077, bias: -0.2714746572363884}
      inter_leg: {phi_t_st: 0.2050394534790446, phi_il: -0.08573499519278746, phi_k_st: 0.058701363724210434, phi_k_sw: -0.11470158990696641, phi_a_st: 0.13101223105980903, dphi_il: -0.43156868355402705, bias: 0.7927853270185629}
      stance_knee: {phi_k_st: -0.017756649218318855, dphi_k_st: -0.044320970217673714, bias: 0.012126992892373746}
      swing_knee: {phi_k_sw: 0.11739937056796362, dphi_k_sw: -0.019416842615602094, bias: -0.1813478499164489}
      stance_ankle: {phi_b: 0.11825565584478216, phi_k_st: -0.0018254772500954902, phi_a_st: 0.17540092297954046, phi_a_sw: 0.12316285341239865, dphi_t_st: 0.052148538615836834, dphi_il: 0.09079256001700618, dphi_k_st: -0.10611779786686494, dphi_a_st: 0.029114356313988284, dphi_a_sw: 0.022493278480784303, bias: -0.4035882336201062}
      swing_ankle: {phi_a_sw: 0.051450484043890035, dphi_a_sw: 0.16125998902638866, bias: 0.04803801939400389}
      hip_adduction: {phi_a_st: 0.06484603714887394, dphi_a_st: 0.03089895876203506, phi_roll: 0.02754425115519385, phi_yaw: -0.09735278822249668, phi_add: 0.1645646523082122, dphi_roll: 0.3508636915694776, dphi_yaw: 0.13539210416325198, dphi_add: -0.01893585500377262, bias: 0.14178712809866095}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568215819901202, inter_leg: 1.0096701764144695, stance_knee: 1.0437941664044534, swing_knee: 1.0348254397664902, stance_ankle: 0.9639478576972254, swing_ankle: 0.8720210056799615, hip_adduction: 1.0311923130880423}
    pd_gains:
      upper_body: {kp: 36.75233020382258, kd: 1.0901977445229638}
      inter_leg: {kp: 28.164983234911407, kd: 0.3049393509822216}
      stance_knee: {kp: 39.62190773950641, kd: 1.1102571414050315}
      swing_knee: {kp: 2.6042314542824747, kd: 0.05758754837310239}
      stance_ankle: {kp: 34.34548979033334, kd: 0.41506141221676723}
      swing_ankle: {kp: 6.675198711239227, kd: 0.40590872072504675}
      hip_adduction: {kp: 15.621602156712916, kd: 1.160093508442124}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12093010943413915, phi_a_st: 0.06802408188629717, dphi_b: -0.179250284909533, dphi_k_st: 0.1660353895130422, dphi_k_sw: 0.0678377244285811, dphi_a_st: 0.007145655119589998, bias: -0.26752629427044006}
      inter_leg: {phi_t_st: 0.20386758709426453, phi_il: -0.08537125572249579, phi_k_st: 0.06792171097554937, phi_k_sw: -0.09092007555355434, phi_a_st: 0.15467223340492178, dphi_il: -0.4123226920979962, bias: 0.7930690805915874}
      stance_knee: {phi_k_st: -0.06008994624566008, dphi_k_st: 0.009432897986832153, bias: 0.02619783237030476}
      swing_knee: {phi_k_sw: 0.13431259067676166, dphi_k_sw: 0.012541118289299593, bias: -0.23525694164965627}
      stance_ankle: {phi_b: 0.1004668864252229, phi_k_st: -0.0027834753580848427, phi_a_st: 0.17324449425375202, phi_a_sw: 0.14243644031724956, dphi_t_st: 0.025517878239962797, dphi_il: 0.09887549848668817, dphi_k_st: -0.10069869790543347, dphi_a_st: 0.05308751898862342, dphi_a_sw: 0.02524214917621659, bias: -0.4081022392700585}
      swing_ankle: {phi_a_sw: 0.014178656119222947, dphi_a_sw: 0.181826827597264, bias: 0.040795172591834156}
      hip_adduction: {phi_a_st: 0.03475863095462631, dphi_a_st: 0.07362549108202478, phi_roll: 0.036105286604050706, phi_yaw: -0.07382743647997964, phi_add: 0.1604897049521509, dphi_roll: 0.38718324715793967, dphi_yaw: 0.08334988615977876, dphi_add: -0.019461664105469165, bias: 0.17892887836784022}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440135592615404, inter_leg: 1.0425462419070175, stance_knee: 1.0511884046125701, swing_knee: 1.0342066537523282, stance_ankle: 0.9490561484202074, swing_ankle: 0.8848585985083859, hip_adduction: 1.0334805423116238}
    pd_gains:
      upper_body: {kp: 36.76817372406749, kd: 1.1032394783548525}
      inter_leg: {kp: 28.11703382350319, kd: 0.26358797097507164}
      stance_knee: {kp: 39.58761281113267, kd: 1.0794337248583012}
      swing_knee: {kp: 2.5937709394750303, kd: 0.06611275265600297}
      stance_ankle: {kp: 34.33095213461653, kd: 0.4214579778665023}
      swing_ankle: {kp: 6.6583041661365545, kd: 0.36050881373258237}
      hip_adduction: {kp: 15.61467720328146, kd: 1.1145167412950294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135894566834745, phi_a_st: 0.07492153892462769, dphi_b: -0.16280336691248337, dphi_k_st: 0.16410835376340568, dphi_k_sw: 0.09479954055775673, dphi_a_st: 0.026102500580201235, bias: -0.2588186172572155}
      inter_leg: {phi_t_st: 0.22178812968464257, phi_il: -0.07289984634699771, phi_k_st: 0.07457603835859725, phi_k_sw: -0.10886530866106525, phi_a_st: 0.13599521446216678, dphi_il: -0.40503376723830603, bias: 0.8105810650812821}
      stance_knee: {phi_k_st: -0.021159161223142278, dphi_k_st: -0.004695635845114723, bias: 0.04862779419781962}
      swing_knee: {phi_k_sw: 0.13880393022951037, dphi_k_sw: 0.001497218592501859, bias: -0.24348392225220516}
      stance_ankle: {phi_b: 0.10557117982430851, phi_k_st: 0.006151063453556273, phi_a_st: 0.18536039339055096, phi_a_sw: 0.1255901615782022, dphi_t_st: 0.06007502449362884, dphi_il: 0.09791626612608442, dphi_k_st: -0.09320819120305103, dphi_a_st: 0.028114151937628094, dphi_a_sw: 0.02742811895327428, bias: -0.40105264987386036}
      swing_ankle: {phi_a_sw: 0.0730024863211984, dphi_a_sw: 0.1825387022979098, bias: 0.037054307495890115}
      hip_adduction: {phi_a_st: 0.0623393701873403, dphi_a_st: 0.036347677539691946, phi_roll: 0.06187487785953402, phi_yaw: -0.04736644556797884, phi_add: 0.1562770244043239, dphi_roll: 0.4038578010025007, dphi_yaw: 0.13398995936092584, dphi_add: -0.006054366058797898, bias: 0.15281857580120797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9455226988050038, inter_leg: 1.0449147482310763, stance_knee: 1.0406802849782724, swing_knee: 1.0370270362952025, stance_ankle: 0.9883433963613784, swing_ankle: 0.8861418078184502, hip_adduction: 1.027263286334622}
    pd_gains:
      upper_body: {kp: 36.7439363095246, kd: 1.0768255455684976}
      inter_leg: {kp: 28.149026859974366, kd: 0.30285668344460137}
      stance_knee: {kp: 39.60192249855878, kd: 1.099261350113349}
      swing_knee: {kp: 2.5279888106538353, kd: 0.04198299212759065}
      stance_ankle: {kp: 34.33948300251272, kd: 0.4405486998006715}
      swing_ankle: {kp: 6.666984967042498, kd: 0.34436931765678575}
      hip_adduction: {kp: 15.628220839904877, kd: 1.115033332598274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13417835187835284, phi_a_st: 0.08584077022018602, dphi_b: -0.1722071027535609, dphi_k_st: 0.17310663295458334, dphi_k_sw: 0.08238577417239303, dphi_a_st: 0.0353474568399804, bias: -0.26324467039908606}
      inter_leg: {phi_t_st: 0.2023298946113683, phi_il: -0.06104992264839764, phi_k_st: 0.055528428119635, phi_k_sw: -0.12736819092638718, phi_a_st: 0.14224817466636638, dphi_il: -0.4337748722140615, bias: 0.8126072838287589}
      stance_knee: {phi_k_st: -0.017294772364877288, dphi_k_st: -0.0195519426876943, bias: 0.027548760132259997}
      swing_knee: {phi_k_sw: 0.15239534961442813, dphi_k_sw: 0.003273298312723973, bias: -0.2508100900324049}
      stance_ankle: {phi_b: 0.09515414880397813, phi_k_st: -0.006587334662429863, phi_a_st: 0.13986857303578643, phi_a_sw: 0.14054485789774138, dphi_t_st: 0.0343771001210714, dphi_il: 0.07900682260757566, dphi_k_st: -0.08122036351965455, dphi_a_st: 0.026066487668806364, dphi_a_sw: 0.054338682475641865, bias: -0.40972192042431593}
      swing_ankle: {phi_a_sw: 0.023682209037228973, dphi_a_sw: 0.20320690681673254, bias: 0.03727671791563936}
      hip_adduction: {phi_a_st: 0.058368689053057574, dphi_a_st: 0.02505526220270475, phi_roll: 0.05308265400024451, phi_yaw: -0.09272285387273699, phi_add: 0.14324238746880935, dphi_roll: 0.3510488913781773, dphi_yaw: 0.07593449688886443, dphi_add: -0.02348120013489694, bias: 0.17126057491084606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509449001713834, inter_leg: 1.0046356585655312, stance_knee: 1.0435649085152645, swing_knee: 1.0418372483821303, stance_ankle: 0.976200295146441, swing_ankle: 0.8738956145836557, hip_adduction: 1.0331190979988993}
    pd_gains:
      upper_body: {kp: 36.80151534439849, kd: 1.1175098190606034}
      inter_leg: {kp: 28.13750035228496, kd: 0.2593181465151203}
      stance_knee: {kp: 39.62826860530712, kd: 1.1194794764781884}
      swing_knee: {kp: 2.606351215281352, kd: 0.04173905715827895}
      stance_ankle: {kp: 34.33512537053266, kd: 0.42587429720308495}
      swing_ankle: {kp: 6.669183744230622, kd: 0.40754468478608985}
      hip_adduction: {kp: 15.616089582060617, kd: 1.156602626654086}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12644368100014564, phi_a_st: 0.0904174557550571, dphi_b: -0.17663124353466805, dphi_k_st: 0.15266152745911954, dphi_k_sw: 0.11578418409238772, dphi_a_st: 0.0010965747381614299, bias: -0.27015867450021286}
      inter_leg: {phi_t_st: 0.21391614969883163, phi_il: -0.10199932664346233, phi_k_st: 0.05951446182539057, phi_k_sw: -0.09570554920450379, phi_a_st: 0.13691952209230765, dphi_il: -0.4320327796226036, bias: 0.8020215602379073}
      stance_knee: {phi_k_st: -0.006486634372256066, dphi_k_st: -0.04366646986773266, bias: -0.002384753183623505}
      swing_knee: {phi_k_sw: 0.1119049442273001, dphi_k_sw: 0.002183220885908648, bias: -0.19129565248573505}
      stance_ankle: {phi_b: 0.11666658246318712, phi_k_st: 0.012976877381518745, phi_a_st: 0.17098866067859908, phi_a_sw: 0.132658832019282, dphi_t_st: 0.028751716099022905, dphi_il: 0.08872784749107263, dphi_k_st: -0.11020195663503782, dphi_a_st: 0.03820211268532533, dphi_a_sw: 0.015593815682432927, bias: -0.41277791089132315}
      swing_ankle: {phi_a_sw: 0.019898481771897715, dphi_a_sw: 0.19462256142261403, bias: 0.0400064667381761}
      hip_adduction: {phi_a_st: 0.03685861410277815, dphi_a_st: 0.07337864087102743, phi_roll: 0.03461507879712903, phi_yaw: -0.09164942508010579, phi_add: 0.1689616441887611, dphi_roll: 0.3910699079838027, dphi_yaw: 0.08834934697810452, dphi_add: -0.03568207118373285, bias: 0.12502264335848934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590993303374516, inter_leg: 1.0607617259153705, stance_knee: 1.043400851098738, swing_knee: 1.050512997829526, stance_ankle: 0.9577320898773932, swing_ankle: 0.9114795503204417, hip_adduction: 1.0283815056400067}
    pd_gains:
      upper_body: {kp: 36.801804607064994, kd: 1.0805104776692818}
      inter_leg: {kp: 28.15803122031756, kd: 0.3076663891094522}
      stance_knee: {kp: 39.634954090479255, kd: 1.0852263718937947}
      swing_knee: {kp: 2.5941870420204847, kd: 0.056383070725940315}
      stance_ankle: {kp: 34.31838874390053, kd: 0.4225879532351662}
      swing_ankle: {kp: 6.676983645787319, kd: 0.41414064047660215}
      hip_adduction: {kp: 15.623435472135649, kd: 1.1266345385213326}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13228087952712564, phi_a_st: 0.08530755489122713, dphi_b: -0.17624002188873186, dphi_k_st: 0.15698111806471346, dphi_k_sw: 0.07846480415007005, dphi_a_st: 0.015216402800305845, bias: -0.2680429569185788}
      inter_leg: {phi_t_st: 0.23879035029794363, phi_il: -0.0972952367909794, phi_k_st: 0.06243730736435539, phi_k_sw: -0.10919892535922941, phi_a_st: 0.13997373262827567, dphi_il: -0.3975537986683751, bias: 0.803053541283168}
      stance_knee: {phi_k_st: -0.06694646527590811, dphi_k_st: -0.02601289529412844, bias: 0.04120866690417373}
      swing_knee: {phi_k_sw: 0.12120148406470722, dphi_k_sw: 0.0020612304449723067, bias: -0.23422533995463402}
      stance_ankle: {phi_b: 0.10039855368095038, phi_k_st: -0.007363808942998301, phi_a_st: 0.16565800243739412, phi_a_sw: 0.14290836981223107, dphi_t_st: 0.04994338081509618, dphi_il: 0.09604904312419502, dphi_k_st: -0.11414319156216225, dphi_a_st: 0.03786228335189966, dphi_a_sw: 0.010737599117184329, bias: -0.4096538841776097}
      swing_ankle: {phi_a_sw: 0.05785112275078014, dphi_a_sw: 0.18679124110921747, bias: 0.042751163002109946}
      hip_adduction: {phi_a_st: 0.03125006554482072, dphi_a_st: 0.06819148377718694, phi_roll: 0.07053874425350672, phi_yaw: -0.09557578696663341, phi_add: 0.16175188070981905, dphi_roll: 0.38729836397821277, dphi_yaw: 0.08393554693041876, dphi_add: -0.027911697989819934, bias: 0.14301519481579614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328718726918195, inter_leg: 1.0400312135993046, stance_knee: 1.016544426124402, swing_knee: 1.09985919945119, stance_ankle: 0.9725633613772406, swing_ankle: 0.9112426714288469, hip_adduction: 1.0403516467413945}
    pd_gains:
      upper_body: {kp: 36.74840857860334, kd: 1.1251331764575365}
      inter_leg: {kp: 28.17258892305126, kd: 0.2986741583310848}
      stance_knee: {kp: 39.61701662747626, kd: 1.0858257909190203}
      swing_knee: {kp: 2.534722387435189, kd: 0.05552885896572403}
      stance_ankle: {kp: 34.338384507856716, kd: 0.42410570233216294}
      swing_ankle: {kp: 6.682812735113789, kd: 0.4043779078062244}
      hip_adduction: {kp: 15.629552603224981, kd: 1.1204776725141314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13096868066275635, phi_a_st: 0.08458834560064832, dphi_b: -0.180643853971669, dphi_k_st: 0.15538131308289127, dphi_k_sw: 0.06029126597867062, dphi_a_st: 0.03300793198735367, bias: -0.26868698444312267}
      inter_leg: {phi_t_st: 0.21951296788967245, phi_il: -0.03800252002327927, phi_k_st: 0.06505360116987584, phi_k_sw: -0.12746204139514233, phi_a_st: 0.1404614539788538, dphi_il: -0.4238202853172553, bias: 0.8062193369414113}
      stance_knee: {phi_k_st: -0.05098986760399618, dphi_k_st: -0.031348855368834624, bias: 0.03285593974485279}
      swing_knee: {phi_k_sw: 0.15516421780781403, dphi_k_sw: 0.017858704192055395, bias: -0.24516553216539355}
      stance_ankle: {phi_b: 0.0848188174016277, phi_k_st: -0.013368371511199167, phi_a_st: 0.17447184174565436, phi_a_sw: 0.15202997098974477, dphi_t_st: 0.02886111714252485, dphi_il: 0.07389962323680509, dphi_k_st: -0.08374708327703005, dphi_a_st: 0.026544214545860312, dphi_a_sw: 0.05413310835728626, bias: -0.4062971496580726}
      swing_ankle: {phi_a_sw: 0.051980102112996404, dphi_a_sw: 0.19797409396984697, bias: 0.025765397189315066}
      hip_adduction: {phi_a_st: 0.05275225279460724, dphi_a_st: 0.07529591188228427, phi_roll: 0.06994248703703568, phi_yaw: -0.08631858811882549, phi_add: 0.1479398654491008, dphi_roll: 0.3566770823346043, dphi_yaw: 0.1355261687279174, dphi_add: -0.039074844276977924, bias: 0.15606241592652695}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9578841560181354, inter_leg: 1.0189544502359107, stance_knee: 1.0241203098630662, swing_knee: 1.0344170123006895, stance_ankle: 0.9742586697514056, swing_ankle: 0.9413418908337849, hip_adduction: 1.0526208614052788}
    pd_gains:
      upper_body: {kp: 36.792601553759596, kd: 1.109931313583059}
      inter_leg: {kp: 28.149074326195827, kd: 0.31946581223331966}
      stance_knee: {kp: 39.61014502680065, kd: 1.098403052529394}
      swing_knee: {kp: 2.595818920061112, kd: 0.05445176208271796}
      stance_ankle: {kp: 34.3497863981511, kd: 0.43025787618765193}
      swing_ankle: {kp: 6.676216306024654, kd: 0.3972235465118128}
      hip_adduction: {kp: 15.630766220389877, kd: 1.1290650249938534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12331878191968336, phi_a_st: 0.10434171348293257, dphi_b: -0.18500144979461736, dphi_k_st: 0.14888056238652883, dphi_k_sw: 0.09985574528016301, dphi_a_st: 0.012247561837211544, bias: -0.2640345195953366}
      inter_leg: {phi_t_st: 0.20375869526553003, phi_il: -0.049174616456338506, phi_k_st: 0.0738994178915727, phi_k_sw: -0.1103785145004635, phi_a_st: 0.1373963765678653, dphi_il: -0.4164008157272343, bias: 0.7928655945048111}
      stance_knee: {phi_k_st: -0.02366004157027165, dphi_k_st: -0.046429464482856585, bias: 0.06000692455197715}
      swing_knee: {phi_k_sw: 0.14631118327709855, dphi_k_sw: 0.019217425065110243, bias: -0.23398885134082095}
      stance_ankle: {phi_b: 0.08144501986707008, phi_k_st: -0.0022752741122898297, phi_a_st: 0.1713163813921259, phi_a_sw: 0.15585985279059406, dphi_t_st: 0.042890513964014824, dphi_il: 0.09740113847071886, dphi_k_st: -0.08218849770600331, dphi_a_st: 0.03171309916635378, dphi_a_sw: 0.04161564526668123, bias: -0.41289918635096784}
      swing_ankle: {phi_a_sw: 0.023570223876135638, dphi_a_sw: 0.1666482907813298, bias: 0.03714019527855483}
      hip_adduction: {phi_a_st: 0.02985017965503103, dphi_a_st: 0.05645058605839992, phi_roll: 0.05106090135240206, phi_yaw: -0.09001363275638341, phi_add: 0.1739728026843162, dphi_roll: 0.3840170558010453, dphi_yaw: 0.0659090091577592, dphi_add: -0.0060964025139264005, bias: 0.16345253602821289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9534368609200429, inter_leg: 0.9990370705663524, stance_knee: 1.0388551677789462, swing_knee: 1.0539254499399524, stance_ankle: 1.0004200156141554, swing_ankle: 0.8788353489226816, hip_adduction: 1.033665456232285}
    pd_gains:
      upper_body: {kp: 36.799085469951606, kd: 1.0859957636270077}
      inter_leg: {kp: 28.148480424136544, kd: 0.33338113051714}
      stance_knee: {kp: 39.626912660980494, kd: 1.1263805882117013}
      swing_knee: {kp: 2.5189963280008274, kd: 0.048046132207363285}
      stance_ankle: {kp: 34.32439206564014, kd: 0.41922042058022085}
      swing_ankle: {kp: 6.617586533314531, kd: 0.38708126675524185}
      hip_adduction: {kp: 15.606749074313257, kd: 1.128844813980132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14172114449271725, phi_a_st: 0.04760606152825498, dphi_b: -0.17860246647080646, dphi_k_st: 0.16891403697238147, dphi_k_sw: 0.06157829072912759, dphi_a_st: 0.0387706664723342, bias: -0.26747930698316064}
      inter_leg: {phi_t_st: 0.215545363501995, phi_il: -0.04566937990022558, phi_k_st: 0.05050391371775665, phi_k_sw: -0.11050434562674553, phi_a_st: 0.1677029828230418, dphi_il: -0.4315696882669628, bias: 0.7970766604964338}
      stance_knee: {phi_k_st: -0.07130912320490412, dphi_k_st: -0.0087788817967187, bias: 0.03967228342238453}
      swing_knee: {phi_k_sw: 0.06749317244303886, dphi_k_sw: -0.03666421333234151, bias: -0.19939107766960368}
      stance_ankle: {phi_b: 0.09719676169587751, phi_k_st: -0.008385056595326953, phi_a_st: 0.1611120898384661, phi_a_sw: 0.11818672758095285, dphi_t_st: 0.05388615170600732, dphi_il: 0.08915148056206136, dphi_k_st: -0.11481591279756964, dphi_a_st: 0.01877689637213132, dphi_a_sw: 0.03650248768241893, bias: -0.40897250557285075}
      swing_ankle: {phi_a_sw: 0.044199258988378703, dphi_a_sw: 0.18584735732028604, bias: 0.03186964862751135}
      hip_adduction: {phi_a_st: 0.03658947273542547, dphi_a_st: 0.05232838207555158, phi_roll: 0.07168950132596054, phi_yaw: -0.1067533522720067, phi_add: 0.16895030338249922, dphi_roll: 0.4275195972520792, dphi_yaw: 0.06805605111175268, dphi_add: -0.037186990215372515, bias: 0.1689692824773247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554497117845161, inter_leg: 1.0007231956338574, stance_knee: 1.020960578170092, swing_knee: 1.0421907923472937, stance_ankle: 0.9860024613001238, swing_ankle: 0.878581873607132, hip_adduction: 1.0357062055777622}
    pd_gains:
      upper_body: {kp: 36.75818245626804, kd: 1.1009299478552463}
      inter_leg: {kp: 28.147708211922716, kd: 0.3313405081770258}
      stance_knee: {kp: 39.608237678676296, kd: 1.0937639141807562}
      swing_knee: {kp: 2.538467391930322, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.328624082644865, kd: 0.44500771174183806}
      swing_ankle: {kp: 6.672455548456471, kd: 0.37365134930321503}
      hip_adduction: {kp: 15.615414732118175, kd: 1.1337130368388295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13686972385821852, phi_a_st: 0.09942297130669787, dphi_b: -0.17032728594063565, dphi_k_st: 0.1676581784174705, dphi_k_sw: 0.07994062130506426, dphi_a_st: 0.03597545982531829, bias: -0.2675353157120965}
      inter_leg: {phi_t_st: 0.23761258326500181, phi_il: -0.0803006342259948, phi_k_st: 0.05545310137963295, phi_k_sw: -0.0929793876005682, phi_a_st: 0.1442670986386525, dphi_il: -0.40217688333489643, bias: 0.7872255048256498}
      stance_knee: {phi_k_st: -0.03190532280982598, dphi_k_st: 0.00686756789383972, bias: 0.05749240764861532}
      swing_knee: {phi_k_sw: 0.12021679249650015, dphi_k_sw: -0.032592293154966, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.08879106589857175, phi_k_st: -0.015874283737998436, phi_a_st: 0.16623073132752533, phi_a_sw: 0.14507613641267036, dphi_t_st: 0.041091062602158675, dphi_il: 0.08664418365354884, dphi_k_st: -0.0921670486465803, dphi_a_st: 0.017009850762321713, dphi_a_sw: 0.03887817742897302, bias: -0.4079877037197799}
      swing_ankle: {phi_a_sw: 0.06500696937585439, dphi_a_sw: 0.1938914260893977, bias: 0.04290136856139962}
      hip_adduction: {phi_a_st: 0.03810517547125206, dphi_a_st: 0.05576293336098838, phi_roll: 0.043700521846780235, phi_yaw: -0.07670872975375728, phi_add: 0.17502922017919892, dphi_roll: 0.41232369117183876, dphi_yaw: 0.07193765159657452, dphi_add: -0.03903020375749133, bias: 0.1683579211961289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241969781101007, inter_leg: 1.0567564975015729, stance_knee: 1.050710096503488, swing_knee: 1.0528664027360437, stance_ankle: 0.9607754594664183, swing_ankle: 0.8641953842727247, hip_adduction: 1.0578736778914453}
    pd_gains:
      upper_body: {kp: 36.75459008449042, kd: 1.0753673691675079}
      inter_leg: {kp: 28.09390136484072, kd: 0.3124755121303509}
      stance_knee: {kp: 39.64084504689219, kd: 1.1194342223417435}
      swing_knee: {kp: 2.539264869568599, kd: 0.056956032019745625}
      stance_ankle: {kp: 34.34447722736561, kd: 0.4394110497188558}
      swing_ankle: {kp: 6.66027944220318, kd: 0.41398378404326064}
      hip_adduction: {kp: 15.592964634977644, kd: 1.1194849547561674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1380898989432553, phi_a_st: 0.06357726058134316, dphi_b: -0.1776148763709781, dphi_k_st: 0.1609813978392186, dphi_k_sw: 0.07082147723422062, dphi_a_st: 0.024073979137418, bias: -0.2661047621400322}
      inter_leg: {phi_t_st: 0.1953336533927947, phi_il: -0.0629741389166131, phi_k_st: 0.06725451452156564, phi_k_sw: -0.09164439266059504, phi_a_st: 0.1397750694198857, dphi_il: -0.40892380396600453, bias: 0.7965731031438823}
      stance_knee: {phi_k_st: -0.04813825761455555, dphi_k_st: 0.005497056101472538, bias: 0.05531527796477721}
      swing_knee: {phi_k_sw: 0.05871247561873927, dphi_k_sw: 0.005701740735063411, bias: -0.23629639541616432}
      stance_ankle: {phi_b: 0.09909969844752495, phi_k_st: -0.008519706652541504, phi_a_st: 0.168974935400336, phi_a_sw: 0.14447525386771606, dphi_t_st: 0.04267394440780768, dphi_il: 0.08074411493656376, dphi_k_st: -0.13564502387518765, dphi_a_st: 0.04351081658679863, dphi_a_sw: 0.014123511218340759, bias: -0.3961279859444336}
      swing_ankle: {phi_a_sw: 0.0655442345111351, dphi_a_sw: 0.1807928904938677, bias: 0.0355721434428041}
      hip_adduction: {phi_a_st: 0.015478984487666023, dphi_a_st: 0.045627037201488675, phi_roll: 0.05725354818670629, phi_yaw: -0.07542269200376378, phi_add: 0.17431551092109346, dphi_roll: 0.39302974299254767, dphi_yaw: 0.08593612849772682, dphi_add: -0.023806015577620125, bias: 0.15447848361631258}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627242063851493, inter_leg: 1.0483855462287188, stance_knee: 1.0237536039589583, swing_knee: 1.09129626506969, stance_ankle: 1.01298900694364, swing_ankle: 0.8791917158355275, hip_adduction: 1.0262185112037128}
    pd_gains:
      upper_body: {kp: 36.76469593707153, kd: 1.0818635086794315}
      inter_leg: {kp: 28.11105745205136, kd: 0.2696239620361412}
      stance_knee: {kp: 39.63423837249747, kd: 1.1086661055883689}
      swing_knee: {kp: 2.5796168340940273, kd: 0.045794573477112806}
      stance_ankle: {kp: 34.33097102114534, kd: 0.4391280343948524}
      swing_ankle: {kp: 6.634249645851771, kd: 0.35725714835927624}
      hip_adduction: {kp: 15.606469131487922, kd: 1.1193268553194153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11996644086098505, phi_a_st: 0.0813398929363988, dphi_b: -0.15784117371517647, dphi_k_st: 0.13582705092459946, dphi_k_sw: 0.10114158516099374, dphi_a_st: 0.03579770252645093, bias: -0.2611956722216095}
      inter_leg: {phi_t_st: 0.20015915262960787, phi_il: -0.06333177579552025, phi_k_st: 0.08108392175374048, phi_k_sw: -0.11025046576158885, phi_a_st: 0.1624890227673114, dphi_il: -0.38958093326132565, bias: 0.8100717166356373}
      stance_knee: {phi_k_st: -0.019516171803294208, dphi_k_st: -0.006923800807441647, bias: 0.03752514666092788}
      swing_knee: {phi_k_sw: 0.14227736572110106, dphi_k_sw: 0.008826008511314192, bias: -0.22800911339296076}
      stance_ankle: {phi_b: 0.11023634281685521, phi_k_st: 0.004103011242138263, phi_a_st: 0.16980023193097027, phi_a_sw: 0.14527250784162335, dphi_t_st: 0.06321778133915404, dphi_il: 0.09954700268497389, dphi_k_st: -0.10108732115162429, dphi_a_st: 0.03100513940163099, dphi_a_sw: 0.018033326929934514, bias: -0.3939528344051532}
      swing_ankle: {phi_a_sw: 0.06134531522206982, dphi_a_sw: 0.19358098241174193, bias: 0.0393602422861726}
      hip_adduction: {phi_a_st: 0.03907987885989117, dphi_a_st: 0.05356138220754404, phi_roll: 0.07168625471913961, phi_yaw: -0.05071000626746124, phi_add: 0.17446401357285812, dphi_roll: 0.38870486135256527, dphi_yaw: 0.13318310194738955, dphi_add: 0.013163402036862714, bias: 0.1539840169271558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9477812786758548, inter_leg: 1.02961513517771, stance_knee: 1.0503952483965564, swing_knee: 1.0652755946020156, stance_ankle: 1.0014471392946915, swing_ankle: 0.9059238335758603, hip_adduction: 1.0187992106172274}
    pd_gains:
      upper_body: {kp: 36.76830732148428, kd: 1.116445446297555}
      inter_leg: {kp: 28.151876797004608, kd: 0.24329018848666467}
      stance_knee: {kp: 39.61556223126501, kd: 1.079069960170823}
      swing_knee: {kp: 2.601050323641328, kd: 0.034968415872040116}
      stance_ankle: {kp: 34.36773175912802, kd: 0.43253610880384435}
      swing_ankle: {kp: 6.677605248563634, kd: 0.39364625834249395}
      hip_adduction: {kp: 15.608846876529894, kd: 1.1580745374018016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11949070787954291, phi_a_st: 0.08364956640639926, dphi_b: -0.17584840605025934, dphi_k_st: 0.15866426019999033, dphi_k_sw: 0.06688450986768989, dphi_a_st: 0.025621749406276574, bias: -0.26014965250910915}
      inter_leg: {phi_t_st: 0.2085293153111172, phi_il: -0.0458512904986552, phi_k_st: 0.06930766356644454, phi_k_sw: -0.11991296907021592, phi_a_st: 0.13760234461687035, dphi_il: -0.42260866566503885, bias: 0.783767733812071}
      stance_knee: {phi_k_st: -0.010515386687172928, dphi_k_st: -0.030683610100449676, bias: 0.042880273520671135}
      swing_knee: {phi_k_sw: 0.116319360163199, dphi_k_sw: -0.015225365775977117, bias: -0.18897243723877433}
      stance_ankle: {phi_b: 0.10236803210294303, phi_k_st: 0.00313457860836896, phi_a_st: 0.14952518689231897, phi_a_sw: 0.13224776653442608, dphi_t_st: 0.037243213600179965, dphi_il: 0.09247272576098359, dphi_k_st: -0.10481349765177819, dphi_a_st: 0.027735229240398982, dphi_a_sw: 0.029899489528298233, bias: -0.41061510881374824}
      swing_ankle: {phi_a_sw: 0.07309961006896909, dphi_a_sw: 0.1574325098552698, bias: 0.04590651736506193}
      hip_adduction: {phi_a_st: 0.07534492735748563, dphi_a_st: 0.025949690704873723, phi_roll: 0.046628475867779594, phi_yaw: -0.09332605716021103, phi_add: 0.14888319090006968, dphi_roll: 0.3574936137196966, dphi_yaw: 0.13513530690397668, dphi_add: -0.025545707386560108, bias: 0.1646499779088155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207899358652578, inter_leg: 1.0147548325421545, stance_knee: 1.0211978896444203, swing_knee: 1.0507145565753702, stance_ankle: 0.9932953909286634, swing_ankle: 0.8822676872090253, hip_adduction: 1.043967669401075}
    pd_gains:
      upper_body: {kp: 36.773480788987875, kd: 1.081266458809903}
      inter_leg: {kp: 28.16272525441361, kd: 0.319654163712628}
      stance_knee: {kp: 39.60986698636564, kd: 1.1105127630116045}
      swing_knee: {kp: 2.5310032392319823, kd: 0.03753864223106233}
      stance_ankle: {kp: 34.34585974021325, kd: 0.40997126980184423}
      swing_ankle: {kp: 6.617167010877737, kd: 0.415696956967382}
      hip_adduction: {kp: 15.614906151415417, kd: 1.1179263433360125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12609377220350193, phi_a_st: 0.07350759179004863, dphi_b: -0.1542747327597433, dphi_k_st: 0.14018571427664916, dphi_k_sw: 0.10445800782171476, dphi_a_st: 0.022990519203058647, bias: -0.27292362330718883}
      inter_leg: {phi_t_st: 0.25959795367026983, phi_il: -0.03818036238903335, phi_k_st: 0.07662622905681336, phi_k_sw: -0.1382803520915892, phi_a_st: 0.1420153896531166, dphi_il: -0.41065036883510825, bias: 0.8039932012860145}
      stance_knee: {phi_k_st: -0.018299109812023522, dphi_k_st: -0.04977376502010201, bias: 0.022556996209403244}
      swing_knee: {phi_k_sw: 0.14325933960148343, dphi_k_sw: 0.03122290811488209, bias: -0.24576920007430142}
      stance_ankle: {phi_b: 0.11729158539685766, phi_k_st: 0.023078116973693222, phi_a_st: 0.15998861364402578, phi_a_sw: 0.13892194409520128, dphi_t_st: 0.054797191795714593, dphi_il: 0.10245948946932072, dphi_k_st: -0.08609872053377017, dphi_a_st: 0.02194911937209619, dphi_a_sw: 0.022026949085794664, bias: -0.4092018216416305}
      swing_ankle: {phi_a_sw: 0.08182584892555408, dphi_a_sw: 0.14722837769417324, bias: 0.025324180666226857}
      hip_adduction: {phi_a_st: 0.055814722743336716, dphi_a_st: 0.021198182293240914, phi_roll: 0.05441205335396765, phi_yaw: -0.0935088757737934, phi_add: 0.14970806625260782, dphi_roll: 0.34162255353423043, dphi_yaw: 0.13356375128562004, dphi_add: -0.029488469434386985, bias: 0.16282362077744064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9478581871256024, inter_leg: 1.064134802267851, stance_knee: 1.0024003868580729, swing_knee: 1.089838762612574, stance_ankle: 0.9628367052248034, swing_ankle: 0.8732905700487513, hip_adduction: 1.0376257452320705}
    pd_gains:
      upper_body: {kp: 36.77601014782771, kd: 1.1171001617255083}
      inter_leg: {kp: 28.130786933104734, kd: 0.30530236850616105}
      stance_knee: {kp: 39.61142526051117, kd: 1.0853217441179586}
      swing_knee: {kp: 2.5129725815546773, kd: 0.040624205012637624}
      stance_ankle: {kp: 34.34526811540116, kd: 0.412822156129472}
      swing_ankle: {kp: 6.654456315918324, kd: 0.359878222947395}
      hip_adduction: {kp: 15.606963213923803, kd: 1.139865109493793}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1273416369144043, phi_a_st: 0.08983645098189531, dphi_b: -0.1714871449106821, dphi_k_st: 0.16480034659009238, dphi_k_sw: 0.09955425190641101, dphi_a_st: 0.03585932841224774, bias: -0.24357104493404633}
      inter_leg: {phi_t_st: 0.23016170989588552, phi_il: -0.03564260414726133, phi_k_st: 0.0739666779671666, phi_k_sw: -0.12012731072695275, phi_a_st: 0.14517363117300502, dphi_il: -0.40499062671387975, bias: 0.8121422081722297}
      stance_knee: {phi_k_st: -0.046113014579766846, dphi_k_st: -0.04017206855355526, bias: 0.015222553112671275}
      swing_knee: {phi_k_sw: 0.12261712599992454, dphi_k_sw: 0.008525396387082123, bias: -0.2240630443329598}
      stance_ankle: {phi_b: 0.08331809705916705, phi_k_st: 0.006349683226980785, phi_a_st: 0.17769741579396764, phi_a_sw: 0.1329555996306474, dphi_t_st: 0.04204090876585555, dphi_il: 0.09147474688486142, dphi_k_st: -0.12255483920021998, dphi_a_st: 0.0489941659502628, dphi_a_sw: 0.008152324286196153, bias: -0.43270686273154296}
      swing_ankle: {phi_a_sw: 0.04666402111513085, dphi_a_sw: 0.14488484505267576, bias: 0.047141812438802576}
      hip_adduction: {phi_a_st: 0.05951981790194007, dphi_a_st: 0.03354878207798066, phi_roll: 0.04355653716480221, phi_yaw: -0.044876640460754236, phi_add: 0.17139032694120998, dphi_roll: 0.3582166064571948, dphi_yaw: 0.12238938976178909, dphi_add: -0.011784498048981951, bias: 0.1479808093576379}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174536217483268, inter_leg: 1.0401385703426596, stance_knee: 1.0331115395899308, swing_knee: 1.0902804444916279, stance_ankle: 1.0026693468300854, swing_ankle: 0.8944104649467525, hip_adduction: 1.0256793236457558}
    pd_gains:
      upper_body: {kp: 36.75133232816407, kd: 1.068108288912684}
      inter_leg: {kp: 28.086666827755916, kd: 0.2651825239481962}
      stance_knee: {kp: 39.644553304897535, kd: 1.0862585226602588}
      swing_knee: {kp: 2.5293889911108853, kd: 0.06713104766018158}
      stance_ankle: {kp: 34.34788052595047, kd: 0.4213727237553488}
      swing_ankle: {kp: 6.656887521028629, kd: 0.33500153627794}
      hip_adduction: {kp: 15.613553335340313, kd: 1.1233456577488437}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1422362090586988, phi_a_st: 0.053167315757630056, dphi_b: -0.1551431921724237, dphi_k_st: 0.15802552693908856, dphi_k_sw: 0.08342345972680938, dphi_a_st: 0.02285045689316077, bias: -0.2558153082089784}
      inter_leg: {phi_t_st: 0.2014465508531804, phi_il: -0.06928106939115276, phi_k_st: 0.07723127625115307, phi_k_sw: -0.12048726199946204, phi_a_st: 0.1577120054477199, dphi_il: -0.4205487974022062, bias: 0.7977902369574444}
      stance_knee: {phi_k_st: -0.038666545929373616, dphi_k_st: -0.04319909408584942, bias: 0.05120621782032826}
      swing_knee: {phi_k_sw: 0.1624859365352951, dphi_k_sw: 0.018592411394779504, bias: -0.22202947028778725}
      stance_ankle: {phi_b: 0.0826390871032592, phi_k_st: -0.0017185719143918078, phi_a_st: 0.17573138322397866, phi_a_sw: 0.12648440548135617, dphi_t_st: 0.05952035316933312, dphi_il: 0.09677954690842387, dphi_k_st: -0.11486108014617882, dphi_a_st: 0.01572156510431902, dphi_a_sw: 0.011488520990937388, bias: -0.4135060337689679}
      swing_ankle: {phi_a_sw: 0.04537442310526412, dphi_a_sw: 0.16002108456186087, bias: 0.025646604860103683}
      hip_adduction: {phi_a_st: 0.07371318524737237, dphi_a_st: 0.02527781732216843, phi_roll: 0.028132752742330812, phi_yaw: -0.05478951196780615, phi_add: 0.15622573409855317, dphi_roll: 0.3442987913717066, dphi_yaw: 0.08875078632168844, dphi_add: -0.04197367842228897, bias: 0.1609980565317639}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9146946333439707, inter_leg: 1.0431159812091597, stance_knee: 1.017969219644098, swing_knee: 1.0702506572764205, stance_ankle: 0.988123240547655, swing_ankle: 0.8837763339611594, hip_adduction: 1.0280441922963686}
    pd_gains:
      upper_body: {kp: 36.78934364449536, kd: 1.0933357256422065}
      inter_leg: {kp: 28.13384627227319, kd: 0.3236126700878963}
      stance_knee: {kp: 39.62284609707073, kd: 1.0869711389590273}
      swing_knee: {kp: 2.5809360736657254, kd: 0.04829802214139345}
      stance_ankle: {kp: 34.33700451353029, kd: 0.4446640114119538}
      swing_ankle: {kp: 6.670732029466731, kd: 0.34795798179912385}
      hip_adduction: {kp: 15.622145779262741, kd: 1.1161606975947975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13667107647865306, phi_a_st: 0.07636676832342279, dphi_b: -0.1741849149427562, dphi_k_st: 0.13538364024758567, dphi_k_sw: 0.08631512786243976, dphi_a_st: 0.029551161604164447, bias: -0.2608480402385304}
      inter_leg: {phi_t_st: 0.20505243750558116, phi_il: -0.07494571295284523, phi_k_st: 0.08574142281814541, phi_k_sw: -0.11904384040198693, phi_a_st: 0.13808945944553364, dphi_il: -0.4300108545708462, bias: 0.7863010901641357}
      stance_knee: {phi_k_st: -0.02934583513886173, dphi_k_st: 0.0007734519632215824, bias: 0.017172358073216334}
      swing_knee: {phi_k_sw: 0.13781013028697972, dphi_k_sw: 0.005329985638467036, bias: -0.24627356944785025}
      stance_ankle: {phi_b: 0.08728830438769358, phi_k_st: -0.007818167223885598, phi_a_st: 0.1571972938629645, phi_a_sw: 0.12950898463480762, dphi_t_st: 0.04515398637657658, dphi_il: 0.09365466385198427, dphi_k_st: -0.08115089775112844, dphi_a_st: 0.01777265269855585, dphi_a_sw: 0.054891361324275224, bias: -0.40963366532011025}
      swing_ankle: {phi_a_sw: 0.06405407634126448, dphi_a_sw: 0.20149219242012872, bias: 0.03115140645553243}
      hip_adduction: {phi_a_st: 0.022473308815243336, dphi_a_st: 0.06109956216933691, phi_roll: 0.05647250696938664, phi_yaw: -0.09530915585044704, phi_add: 0.15805639093990825, dphi_roll: 0.3743404154479497, dphi_yaw: 0.0759727127538576, dphi_add: -0.038528445716901505, bias: 0.17997533662142917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9577640072665684, inter_leg: 1.0249755074638394, stance_knee: 0.9923328403733005, swing_knee: 1.0564038091467127, stance_ankle: 0.9783269974519871, swing_ankle: 0.8676010499475348, hip_adduction: 1.0199281172185202}
    pd_gains:
      upper_body: {kp: 36.76633996498522, kd: 1.0907903503627643}
      inter_leg: {kp: 28.1131387010724, kd: 0.250067511457918}
      stance_knee: {kp: 39.63088065090367, kd: 1.0986145452126677}
      swing_knee: {kp: 2.588569799031494, kd: 0.03989796704084016}
      stance_ankle: {kp: 34.36918879279842, kd: 0.433636241984165}
      swing_ankle: {kp: 6.677307167544723, kd: 0.3452392211993078}
      hip_adduction: {kp: 15.618218536988643, kd: 1.1210279335455213}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12450041125787246, phi_a_st: 0.07668742870248423, dphi_b: -0.16475897633458159, dphi_k_st: 0.13398364713267402, dphi_k_sw: 0.1252236467959445, dphi_a_st: 0.05078518264403585, bias: -0.2586175209775262}
      inter_leg: {phi_t_st: 0.21958966169994504, phi_il: -0.06683746037748022, phi_k_st: 0.06819284230714276, phi_k_sw: -0.11434810210227869, phi_a_st: 0.13870428753265554, dphi_il: -0.3899960107605064, bias: 0.8053910458856026}
      stance_knee: {phi_k_st: -0.04387879656733674, dphi_k_st: -0.04512366460924516, bias: 0.0553167190613307}
      swing_knee: {phi_k_sw: 0.11663224153161322, dphi_k_sw: -0.008852296497345275, bias: -0.18490287335853822}
      stance_ankle: {phi_b: 0.11454651160866143, phi_k_st: -0.005029890096538811, phi_a_st: 0.1588198606101127, phi_a_sw: 0.10947311409385105, dphi_t_st: 0.04490752642137113, dphi_il: 0.09088083913105366, dphi_k_st: -0.1019101505256312, dphi_a_st: 0.03476071596915113, dphi_a_sw: 0.013177384298966775, bias: -0.4051161552192884}
      swing_ankle: {phi_a_sw: 0.0479603946361745, dphi_a_sw: 0.1866784801563887, bias: 0.04551616291267882}
      hip_adduction: {phi_a_st: 0.07051050136499393, dphi_a_st: 0.03203591169367285, phi_roll: 0.03230298959001313, phi_yaw: -0.08786567324425563, phi_add: 0.18091835379558244, dphi_roll: 0.3518315002962063, dphi_yaw: 0.12217507899845778, dphi_add: -0.016070992705626792, bias: 0.14102266385630566}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.922368542864752, inter_leg: 1.0500328469419138, stance_knee: 1.0508446997504262, swing_knee: 1.065725106585948, stance_ankle: 1.005368056072196, swing_ankle: 0.9062934844198977, hip_adduction: 1.0318938137656597}
    pd_gains:
      upper_body: {kp: 36.76056867018755, kd: 1.0803965246992173}
      inter_leg: {kp: 28.138390712599367, kd: 0.24841957732694064}
      stance_knee: {kp: 39.61097556619407, kd: 1.117018699835976}
      swing_knee: {kp: 2.5818261707253183, kd: 0.04389424252726743}
      stance_ankle: {kp: 34.371555551370555, kd: 0.42302526722294076}
      swing_ankle: {kp: 6.664840924500435, kd: 0.3909607628520918}
      hip_adduction: {kp: 15.624707229337227, kd: 1.1227496539469186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12342681468855767, phi_a_st: 0.07664891214991025, dphi_b: -0.16770276848180782, dphi_k_st: 0.16598276285704852, dphi_k_sw: 0.06882165914299368, dphi_a_st: 0.029833953126016364, bias: -0.26078753363926954}
      inter_leg: {phi_t_st: 0.20851296413391138, phi_il: -0.04958245768962579, phi_k_st: 0.06552775924568924, phi_k_sw: -0.11063185957655566, phi_a_st: 0.14316397891457253, dphi_il: -0.42164439475606785, bias: 0.7796419187301258}
      stance_knee: {phi_k_st: -0.05495432705568409, dphi_k_st: -0.028117712542184727, bias: 0.0414002593971282}
      swing_knee: {phi_k_sw: 0.1461336487631054, dphi_k_sw: 0.023102388396740753, bias: -0.19441343882956005}
      stance_ankle: {phi_b: 0.09460999732912699, phi_k_st: 0.012784044901920465, phi_a_st: 0.15991765261616822, phi_a_sw: 0.13052199548588003, dphi_t_st: 0.03691851482268283, dphi_il: 0.09435343319604925, dphi_k_st: -0.1093269503186044, dphi_a_st: 0.022028527670959423, dphi_a_sw: 0.021137872858109377, bias: -0.4232720607080846}
      swing_ankle: {phi_a_sw: 0.06795501345312281, dphi_a_sw: 0.15993186209982108, bias: 0.04033745580784303}
      hip_adduction: {phi_a_st: 0.07562019536860856, dphi_a_st: 0.02705104577535614, phi_roll: 0.050795292988010374, phi_yaw: -0.09240195013484515, phi_add: 0.16685356298846013, dphi_roll: 0.3542863740426936, dphi_yaw: 0.08547853230751927, dphi_add: -0.018159415077750214, bias: 0.1604701725025581}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350230369569213, inter_leg: 1.0255796813364226, stance_knee: 1.0405226246211767, swing_knee: 1.0488652017942888, stance_ankle: 0.9573320541554221, swing_ankle: 0.9189876985153879, hip_adduction: 1.037761046881279}
    pd_gains:
      upper_body: {kp: 36.757250007739195, kd: 1.0919921838433966}
      inter_leg: {kp: 28.16625966409337, kd: 0.3211935697910951}
      stance_knee: {kp: 39.60250458477549, kd: 1.1045788099540903}
      swing_knee: {kp: 2.591324894166553, kd: 0.03206161575913227}
      stance_ankle: {kp: 34.34614870523618, kd: 0.4278573203579552}
      swing_ankle: {kp: 6.629173322816155, kd: 0.3517743288308466}
      hip_adduction: {kp: 15.632313324150731, kd: 1.1267493015670862}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12872174144537846, phi_a_st: 0.06191021534455262, dphi_b: -0.15206759625171953, dphi_k_st: 0.15722492987446218, dphi_k_sw: 0.1017580121715806, dphi_a_st: 0.04143617391708134, bias: -0.2545830034985464}
      inter_leg: {phi_t_st: 0.2237553037804077, phi_il: -0.06402333330923987, phi_k_st: 0.07965665905990012, phi_k_sw: -0.1322851212140717, phi_a_st: 0.1568889776016271, dphi_il: -0.40735284875294864, bias: 0.7999125530789193}
      stance_knee: {phi_k_st: -0.057624675090316095, dphi_k_st: -0.013620220222639267, bias: 0.013411221294223412}
      swing_knee: {phi_k_sw: 0.14993089352693367, dphi_k_sw: -0.027866707553292333, bias: -0.23779040071382157}
      stance_ankle: {phi_b: 0.08259858492379497, phi_k_st: -0.012490984404664531, phi_a_st: 0.1802570596288744, phi_a_sw: 0.13924142651430862, dphi_t_st: 0.029791718119166352, dphi_il: 0.1035777330749136, dphi_k_st: -0.11837895450352266, dphi_a_st: 0.021703523269969372, dphi_a_sw: 0.03335134603915249, bias: -0.4010196811753264}
      swing_ankle: {phi_a_sw: 0.057174717740461456, dphi_a_sw: 0.14734746575345187, bias: 0.023888189245653946}
      hip_adduction: {phi_a_st: 0.07593834296547623, dphi_a_st: 0.07441261144064701, phi_roll: 0.06649856847868206, phi_yaw: -0.10070850521144534, phi_add: 0.14996051951188463, dphi_roll: 0.41138400079944354, dphi_yaw: 0.12292909160523104, dphi_add: -0.028767159661600105, bias: 0.1589623146978657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9392732932517471, inter_leg: 1.0287097956641948, stance_knee: 1.0191373963747372, swing_knee: 1.10897221931381, stance_ankle: 0.9661220696890075, swing_ankle: 0.9059055950023719, hip_adduction: 1.0377891097159841}
    pd_gains:
      upper_body: {kp: 36.764093441346624, kd: 1.0768385583266356}
      inter_leg: {kp: 28.165164050094223, kd: 0.2680922679546426}
      stance_knee: {kp: 39.614168850107454, kd: 1.1042910944300983}
      swing_knee: {kp: 2.5825915101514316, kd: 0.04594008373236412}
      stance_ankle: {kp: 34.34181351829239, kd: 0.43380190319362777}
      swing_ankle: {kp: 6.683190765736221, kd: 0.35264800589314127}
      hip_adduction: {kp: 15.629145380043699, kd: 1.1656244160834979}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13331582008605958, phi_a_st: 0.06258663844701175, dphi_b: -0.1745017451074377, dphi_k_st: 0.15737816172760197, dphi_k_sw: 0.05888847155128797, dphi_a_st: 0.03366166981256559, bias: -0.2615900808177288}
      inter_leg: {phi_t_st: 0.22591882192175058, phi_il: -0.07466829041043105, phi_k_st: 0.08033581530856954, phi_k_sw: -0.08130238781171864, phi_a_st: 0.15562441292392204, dphi_il: -0.4219009496728177, bias: 0.7851409496609677}
      stance_knee: {phi_k_st: -0.044698155798902635, dphi_k_st: -0.034480714998201795, bias: 0.02961211805401131}
      swing_knee: {phi_k_sw: 0.15549886387913534, dphi_k_sw: -0.03361522604814149, bias: -0.24173214685540353}
      stance_ankle: {phi_b: 0.08636132823912611, phi_k_st: -0.004867232910616255, phi_a_st: 0.17348809343334667, phi_a_sw: 0.15381103243016495, dphi_t_st: 0.025652051836075333, dphi_il: 0.07625045463988127, dphi_k_st: -0.12254590653182021, dphi_a_st: 0.03728603598848927, dphi_a_sw: 0.0379323172224595, bias: -0.4112052294191202}
      swing_ankle: {phi_a_sw: 0.05731661081724014, dphi_a_sw: 0.19961304584606568, bias: 0.018822081767997177}
      hip_adduction: {phi_a_st: 0.07306618581337955, dphi_a_st: 0.07266308266992419, phi_roll: 0.0602480839647021, phi_yaw: -0.0667705878560735, phi_add: 0.15780450852717076, dphi_roll: 0.3538322309051784, dphi_yaw: 0.08140651606618654, dphi_add: -0.02846518160687213, bias: 0.1663052563001792}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201565640668401, inter_leg: 1.0188419209593302, stance_knee: 1.0221563129391775, swing_knee: 1.044853526710559, stance_ankle: 0.993805293812694, swing_ankle: 0.9420083414605699, hip_adduction: 1.036165678044318}
    pd_gains:
      upper_body: {kp: 36.748832216843496, kd: 1.0771677582055623}
      inter_leg: {kp: 28.148359068394768, kd: 0.3301897132547033}
      stance_knee: {kp: 39.61227949871763, kd: 1.0813048161560912}
      swing_knee: {kp: 2.600181824832352, kd: 0.040304400479841504}
      stance_ankle: {kp: 34.35373479892588, kd: 0.4422869064825596}
      swing_ankle: {kp: 6.617283907980107, kd: 0.42216823064426756}
      hip_adduction: {kp: 15.630384851524248, kd: 1.1275662859119313}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1435593877459053, phi_a_st: 0.07479085907405864, dphi_b: -0.16782610015840085, dphi_k_st: 0.14407489475952942, dphi_k_sw: 0.08599814492785926, dphi_a_st: 0.0180903795499554, bias: -0.28151292863410704}
      inter_leg: {phi_t_st: 0.22655457457224745, phi_il: -0.08305794987213379, phi_k_st: 0.08675517312701993, phi_k_sw: -0.1221564908692172, phi_a_st: 0.13188281327288076, dphi_il: -0.4109389796299936, bias: 0.7690312193345097}
      stance_knee: {phi_k_st: -0.012582177089195568, dphi_k_st: 0.014069567979393498, bias: 0.04800334073545786}
      swing_knee: {phi_k_sw: 0.11378835298148458, dphi_k_sw: -0.054220232611082594, bias: -0.19789761223148902}
      stance_ankle: {phi_b: 0.09548950049093274, phi_k_st: -0.0033605684687037195, phi_a_st: 0.15091404241851775, phi_a_sw: 0.157150701133704, dphi_t_st: 0.03395758153258964, dphi_il: 0.08339481911884397, dphi_k_st: -0.08307607338748256, dphi_a_st: 0.027042285991099112, dphi_a_sw: 0.04799165797945766, bias: -0.40228214678995394}
      swing_ankle: {phi_a_sw: 0.03319098210637921, dphi_a_sw: 0.18370812535572176, bias: 0.03386156405389299}
      hip_adduction: {phi_a_st: 0.027534321597578276, dphi_a_st: 0.04699672301842462, phi_roll: 0.06087142936594912, phi_yaw: -0.06944927288027031, phi_add: 0.14369738478973834, dphi_roll: 0.340808049669653, dphi_yaw: 0.1310383479114446, dphi_add: -0.03630126669885854, bias: 0.16695285083786388}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9447709634490861, inter_leg: 1.0229532042128298, stance_knee: 1.021400039620192, swing_knee: 1.054742544496408, stance_ankle: 0.9555649891875372, swing_ankle: 0.8799403379412503, hip_adduction: 1.0348934756180106}
    pd_gains:
      upper_body: {kp: 36.75223160613689, kd: 1.1107207351255046}
      inter_leg: {kp: 28.131185709189317, kd: 0.30069948801523716}
      stance_knee: {kp: 39.66353734559836, kd: 1.093879365205652}
      swing_knee: {kp: 2.5940679458278653, kd: 0.0396220001115953}
      stance_ankle: {kp: 34.346930426407546, kd: 0.4367185355067829}
      swing_ankle: {kp: 6.673866991226708, kd: 0.4136775488602413}
      hip_adduction: {kp: 15.608501933214445, kd: 1.14074398582691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14013067970784956, phi_a_st: 0.10146573396358717, dphi_b: -0.17682309058405316, dphi_k_st: 0.14753760341183347, dphi_k_sw: 0.10603505371703639, dphi_a_st: 0.03290236575140784, bias: -0.2419847704344822}
      inter_leg: {phi_t_st: 0.20066334525499888, phi_il: -0.04899405604916181, phi_k_st: 0.07732782185693296, phi_k_sw: -0.12195010635443772, phi_a_st: 0.15643131587797918, dphi_il: -0.4014825037539301, bias: 0.8129770938190255}
      stance_knee: {phi_k_st: -0.04791739671081409, dphi_k_st: -0.0342557643849807, bias: 0.01374910359060659}
      swing_knee: {phi_k_sw: 0.14653611454425292, dphi_k_sw: 0.019166463551661996, bias: -0.24848777621304385}
      stance_ankle: {phi_b: 0.10263524458523132, phi_k_st: -0.0028221203384551884, phi_a_st: 0.1810979901864866, phi_a_sw: 0.13645594539006387, dphi_t_st: 0.03148601035240271, dphi_il: 0.09059784391110769, dphi_k_st: -0.08546091616116129, dphi_a_st: 0.04066377296656517, dphi_a_sw: 0.022171756551655698, bias: -0.4058572064926247}
      swing_ankle: {phi_a_sw: 0.0318039546642746, dphi_a_sw: 0.19307483074502374, bias: 0.04734055133334024}
      hip_adduction: {phi_a_st: 0.061521682966387374, dphi_a_st: 0.039822105973645334, phi_roll: 0.057033409525376035, phi_yaw: -0.045802196858797634, phi_add: 0.18659827766559062, dphi_roll: 0.39285877576968686, dphi_yaw: 0.13154689702228997, dphi_add: -0.01338897567645016, bias: 0.15776388435153152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199116737040284, inter_leg: 1.068671465813904, stance_knee: 1.0242586059471916, swing_knee: 1.0534984249306736, stance_ankle: 0.9938717345280351, swing_ankle: 0.9364423615924399, hip_adduction: 1.0388899012486532}
    pd_gains:
      upper_body: {kp: 36.7545468380555, kd: 1.0832429023166932}
      inter_leg: {kp: 28.135508778215108, kd: 0.33231818369989435}
      stance_knee: {kp: 39.61042935284423, kd: 1.1243870429506715}
      swing_knee: {kp: 2.596677687302133, kd: 0.04644855441995096}
      stance_ankle: {kp: 34.33972075547906, kd: 0.4490733073522941}
      swing_ankle: {kp: 6.618573206269112, kd: 0.3516152944488723}
      hip_adduction: {kp: 15.615021732341356, kd: 1.1245360357777874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12051652389202114, phi_a_st: 0.0682156854623523, dphi_b: -0.1503140775894851, dphi_k_st: 0.16585901665804367, dphi_k_sw: 0.08317235987557578, dphi_a_st: 0.046835126614991646, bias: -0.26671805312694075}
      inter_leg: {phi_t_st: 0.21950958631983247, phi_il: -0.038237525219172674, phi_k_st: 0.08948979901955864, phi_k_sw: -0.12015192946928642, phi_a_st: 0.1323669415955913, dphi_il: -0.3819780463101488, bias: 0.7784789007791101}
      stance_knee: {phi_k_st: -0.014753697537566328, dphi_k_st: 0.004585126599382786, bias: 0.05013346817000607}
      swing_knee: {phi_k_sw: 0.12929708035129348, dphi_k_sw: -0.0070753364280738, bias: -0.1796178049460024}
      stance_ankle: {phi_b: 0.10013029248575064, phi_k_st: 0.02145683984803888, phi_a_st: 0.18936934921375884, phi_a_sw: 0.14125768873079297, dphi_t_st: 0.0336700023782578, dphi_il: 0.07908607870974801, dphi_k_st: -0.09005535496209004, dphi_a_st: 0.02031962458160636, dphi_a_sw: 0.012464222265370632, bias: -0.4036926583105207}
      swing_ankle: {phi_a_sw: 0.08620197607711497, dphi_a_sw: 0.17799348217767041, bias: 0.038206190211563434}
      hip_adduction: {phi_a_st: 0.10450469029694455, dphi_a_st: 0.02555800406197678, phi_roll: 0.061602605936554804, phi_yaw: -0.07813966461513044, phi_add: 0.18207360906174574, dphi_roll: 0.34152271367224196, dphi_yaw: 0.06763978442045543, dphi_add: -0.03855519788207464, bias: 0.1622650872111004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9516736775544496, inter_leg: 1.0254886916445218, stance_knee: 1.0405655923286283, swing_knee: 1.0582027490468557, stance_ankle: 0.9736481115543207, swing_ankle: 0.8709656216231355, hip_adduction: 1.030917263752669}
    pd_gains:
      upper_body: {kp: 36.785624825062136, kd: 1.1062302037672034}
      inter_leg: {kp: 28.140635891441217, kd: 0.26209417824106185}
      stance_knee: {kp: 39.64253901163484, kd: 1.0506686786778239}
      swing_knee: {kp: 2.5981814016749065, kd: 0.04120764122322959}
      stance_ankle: {kp: 34.366875734728886, kd: 0.42281621611334846}
      swing_ankle: {kp: 6.680264973633789, kd: 0.3371185055293768}
      hip_adduction: {kp: 15.616939566452844, kd: 1.1384498477253395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12074053721786464, phi_a_st: 0.08690783767299629, dphi_b: -0.16848559223582726, dphi_k_st: 0.1434379842210682, dphi_k_sw: 0.11996283404054736, dphi_a_st: 0.020056822157437683, bias: -0.2654428027308243}
      inter_leg: {phi_t_st: 0.22056656292935464, phi_il: -0.09603014622907938, phi_k_st: 0.06803176471923071, phi_k_sw: -0.11180682491184171, phi_a_st: 0.1457897506806876, dphi_il: -0.44425173748518476, bias: 0.7943895230466731}
      stance_knee: {phi_k_st: -0.01606081874394806, dphi_k_st: -0.043706440359655076, bias: 0.014959748461827734}
      swing_knee: {phi_k_sw: 0.10604929865565788, dphi_k_sw: -0.008664802649714589, bias: -0.17057064197613525}
      stance_ankle: {phi_b: 0.11887925439868934, phi_k_st: 0.0028541476434366148, phi_a_st: 0.1709460110204361, phi_a_sw: 0.13038985824036783, dphi_t_st: 0.061569620196606736, dphi_il: 0.08636518711650043, dphi_k_st: -0.09991035995272142, dphi_a_st: 0.03653461661831558, dphi_a_sw: 0.028027498780780053, bias: -0.39910004309063696}
      swing_ankle: {phi_a_sw: 0.05812115173544544, dphi_a_sw: 0.17028280650268482, bias: 0.04638380213374718}
      hip_adduction: {phi_a_st: 0.07761487487561985, dphi_a_st: 0.023758343085825476, phi_roll: 0.030740462594069047, phi_yaw: -0.0919578884620975, phi_add: 0.1565134991796546, dphi_roll: 0.35328007988590876, dphi_yaw: 0.12451623439942863, dphi_add: -0.0127720867177548, bias: 0.1367980038024306}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9723920882013325, inter_leg: 1.052661808537621, stance_knee: 1.0438284229113364, swing_knee: 1.0437019783323258, stance_ankle: 0.9685827172686164, swing_ankle: 0.8668568468858275, hip_adduction: 1.040738548171834}
    pd_gains:
      upper_body: {kp: 36.774447571317374, kd: 1.096403732317235}
      inter_leg: {kp: 28.108811120195444, kd: 0.30814085497055604}
      stance_knee: {kp: 39.60796423629786, kd: 1.0743092949731603}
      swing_knee: {kp: 2.5817048364826016, kd: 0.06817744687079723}
      stance_ankle: {kp: 34.33967149850662, kd: 0.42429555903138055}
      swing_ankle: {kp: 6.656237274587682, kd: 0.3877569405404268}
      hip_adduction: {kp: 15.610969445171978, kd: 1.119057041416708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10989903676535441, phi_a_st: 0.08902501744151248, dphi_b: -0.1648403049484498, dphi_k_st: 0.15705593795497774, dphi_k_sw: 0.09009163137246147, dphi_a_st: 0.040968906812159714, bias: -0.2695107353941151}
      inter_leg: {phi_t_st: 0.23282361840806165, phi_il: -0.05052027559925029, phi_k_st: 0.07642856079074895, phi_k_sw: -0.0964075999218627, phi_a_st: 0.13672057655764255, dphi_il: -0.4075059517723457, bias: 0.8047574833598271}
      stance_knee: {phi_k_st: -0.04922369228773755, dphi_k_st: -0.03343663636882204, bias: 0.034047257281427754}
      swing_knee: {phi_k_sw: 0.1305197636757262, dphi_k_sw: 0.022809140100600322, bias: -0.22787899804230566}
      stance_ankle: {phi_b: 0.10697478498111558, phi_k_st: 0.027699682248344168, phi_a_st: 0.1586236973165964, phi_a_sw: 0.1327973701442247, dphi_t_st: 0.05563206887872037, dphi_il: 0.0812986450178587, dphi_k_st: -0.131233911562692, dphi_a_st: 0.030861658943313133, dphi_a_sw: 0.040288672657938916, bias: -0.42177996793407135}
      swing_ankle: {phi_a_sw: 0.05273149409917056, dphi_a_sw: 0.18973523760425515, bias: 0.037816009255865854}
      hip_adduction: {phi_a_st: 0.08497350841680745, dphi_a_st: 0.01465037827409365, phi_roll: 0.064842526865254, phi_yaw: -0.06888451936927388, phi_add: 0.15974321428732083, dphi_roll: 0.3981651351449981, dphi_yaw: 0.1310245979465091, dphi_add: -0.03063907475199387, bias: 0.16900577470651162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9271027243397267, inter_leg: 1.0522874413417667, stance_knee: 1.0290091778608872, swing_knee: 1.0399615441221683, stance_ankle: 0.9838153161952881, swing_ankle: 0.9322061865208282, hip_adduction: 1.047358090345732}
    pd_gains:
      upper_body: {kp: 36.783787834702565, kd: 1.0921245733579266}
      inter_leg: {kp: 28.17259331948614, kd: 0.3286574830176353}
      stance_knee: {kp: 39.599308452218516, kd: 1.1224964097645354}
      swing_knee: {kp: 2.575808648727442, kd: 0.05835053330217933}
      stance_ankle: {kp: 34.336563270302996, kd: 0.44332705266833694}
      swing_ankle: {kp: 6.648712987012534, kd: 0.3895242842194472}
      hip_adduction: {kp: 15.609909918813763, kd: 1.1287875551633104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13009919271338752, phi_a_st: 0.06551667702897103, dphi_b: -0.16572761808583927, dphi_k_st: 0.16704237132378805, dphi_k_sw: 0.08487619810509912, dphi_a_st: 0.04110858284321567, bias: -0.26361852355268595}
      inter_leg: {phi_t_st: 0.19135174288042126, phi_il: -0.06399049421553438, phi_k_st: 0.07728485671466084, phi_k_sw: -0.09752470008972627, phi_a_st: 0.15522248475963255, dphi_il: -0.40180849518245165, bias: 0.7989867630218794}
      stance_knee: {phi_k_st: -0.04901350376317771, dphi_k_st: -0.007944020755130909, bias: 0.04461685725475755}
      swing_knee: {phi_k_sw: 0.16055588119373457, dphi_k_sw: 0.0187993807913085, bias: -0.2366717425883283}
      stance_ankle: {phi_b: 0.08913045313675155, phi_k_st: -0.004199691767439, phi_a_st: 0.1638999987246656, phi_a_sw: 0.12071156723266395, dphi_t_st: 0.05273320128532337, dphi_il: 0.09483916592955308, dphi_k_st: -0.13396694921628213, dphi_a_st: 0.048169450760003965, dphi_a_sw: 0.03263393919244457, bias: -0.3912057160025908}
      swing_ankle: {phi_a_sw: 0.06672536679905242, dphi_a_sw: 0.16562001331345408, bias: 0.038423808021800995}
      hip_adduction: {phi_a_st: 0.03899020844285215, dphi_a_st: 0.03712013154120042, phi_roll: 0.032295858526387076, phi_yaw: -0.08181531005318016, phi_add: 0.16465002515562951, dphi_roll: 0.3517572012639945, dphi_yaw: 0.07533327931300537, dphi_add: -0.04038894517171768, bias: 0.1657076002532475}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149665890307412, inter_leg: 1.0371764371874204, stance_knee: 1.0084647164047722, swing_knee: 1.0487808164976122, stance_ankle: 0.992203519310883, swing_ankle: 0.8922266168746145, hip_adduction: 1.0227058151739121}
    pd_gains:
      upper_body: {kp: 36.76970892123433, kd: 1.0714445928346166}
      inter_leg: {kp: 28.09675624144255, kd: 0.25099864852620674}
      stance_knee: {kp: 39.60152785174962, kd: 1.086553800237697}
      swing_knee: {kp: 2.5459468010247615, kd: 0.05763647149670989}
      stance_ankle: {kp: 34.338469995882654, kd: 0.42901808419183984}
      swing_ankle: {kp: 6.659218811267008, kd: 0.3498490941736682}
      hip_adduction: {kp: 15.58971574100081, kd: 1.1291031335470587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.134627733725603, phi_a_st: 0.05347032068933641, dphi_b: -0.17505729108366314, dphi_k_st: 0.16635234059407253, dphi_k_sw: 0.0895003616341169, dphi_a_st: 0.03189874206479079, bias: -0.24620503744436434}
      inter_leg: {phi_t_st: 0.19219736155403513, phi_il: -0.06557959302750829, phi_k_st: 0.07965264180287215, phi_k_sw: -0.11844397420723013, phi_a_st: 0.13782891921987878, dphi_il: -0.41910745065945904, bias: 0.7980975242351723}
      stance_knee: {phi_k_st: -0.03955787040071509, dphi_k_st: -0.009042218131488984, bias: 0.04345110051797274}
      swing_knee: {phi_k_sw: 0.1157276817166589, dphi_k_sw: 0.024113213471112716, bias: -0.22875381618839322}
      stance_ankle: {phi_b: 0.08155854310235862, phi_k_st: -0.01880190713999129, phi_a_st: 0.16768871069234423, phi_a_sw: 0.12672536726700126, dphi_t_st: 0.04786791574316711, dphi_il: 0.0949806364576118, dphi_k_st: -0.10694142754514577, dphi_a_st: 0.02762781083785438, dphi_a_sw: 0.000397333898128259, bias: -0.4166005074899261}
      swing_ankle: {phi_a_sw: 0.03832466988653043, dphi_a_sw: 0.17680923378114938, bias: 0.031617312095226426}
      hip_adduction: {phi_a_st: 0.014263006913275787, dphi_a_st: 0.04976910458112849, phi_roll: 0.039011795576074336, phi_yaw: -0.07846237991311017, phi_add: 0.15105528679096458, dphi_roll: 0.38289915811555336, dphi_yaw: 0.09305303046855956, dphi_add: -0.03684909950796041, bias: 0.15640252696233334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9165319647013115, inter_leg: 1.0676466876998008, stance_knee: 1.0332681191147486, swing_knee: 1.0504597442569137, stance_ankle: 0.9949646662248437, swing_ankle: 0.928616475042237, hip_adduction: 1.0438199176062082}
    pd_gains:
      upper_body: {kp: 36.763411578535326, kd: 1.0935967636963941}
      inter_leg: {kp: 28.141057947078593, kd: 0.321186004932137}
      stance_knee: {kp: 39.5950418957116, kd: 1.1235541976920345}
      swing_knee: {kp: 2.588282754315321, kd: 0.04286914222454721}
      stance_ankle: {kp: 34.34602665271168, kd: 0.4480321872222638}
      swing_ankle: {kp: 6.626004882018197, kd: 0.3757350977599355}
      hip_adduction: {kp: 15.625522982184007, kd: 1.1220389195409826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1246833507600318, phi_a_st: 0.07063260008364883, dphi_b: -0.16128666940701986, dphi_k_st: 0.16204086192559033, dphi_k_sw: 0.08634064940971287, dphi_a_st: 0.014603655583034584, bias: -0.27510416879369765}
      inter_leg: {phi_t_st: 0.21306239368688015, phi_il: -0.04576920837101613, phi_k_st: 0.07085092937250136, phi_k_sw: -0.1335964722678978, phi_a_st: 0.1550482512026628, dphi_il: -0.40885619955340013, bias: 0.7681301206421257}
      stance_knee: {phi_k_st: -0.021127615464055192, dphi_k_st: 0.012979614054116727, bias: 0.014732358222363903}
      swing_knee: {phi_k_sw: 0.10873611798417407, dphi_k_sw: 0.0036352326748882676, bias: -0.1913671104698312}
      stance_ankle: {phi_b: 0.11216868216183233, phi_k_st: 0.020080574837998525, phi_a_st: 0.18818352782771752, phi_a_sw: 0.1337375713924431, dphi_t_st: 0.06744213161033426, dphi_il: 0.09425097346009416, dphi_k_st: -0.0955242360874214, dphi_a_st: 0.019788354929799114, dphi_a_sw: 0.0235227811462045, bias: -0.39637117463963906}
      swing_ankle: {phi_a_sw: 0.07360006318225601, dphi_a_sw: 0.17808513039830626, bias: 0.029447843604568744}
      hip_adduction: {phi_a_st: 0.03912128434065708, dphi_a_st: 0.03340317943561998, phi_roll: 0.04592836414377268, phi_yaw: -0.07723479746994776, phi_add: 0.1497100498346313, dphi_roll: 0.3560249282499616, dphi_yaw: 0.12626703256480823, dphi_add: -0.035856572813041325, bias: 0.17269282424601157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515260387426612, inter_leg: 1.0271308673963653, stance_knee: 1.0472933179142505, swing_knee: 1.0478445716398477, stance_ankle: 0.9626875601245102, swing_ankle: 0.8762394567180037, hip_adduction: 1.0331965830069185}
    pd_gains:
      upper_body: {kp: 36.79793619558919, kd: 1.0997031675390998}
      inter_leg: {kp: 28.15300046722412, kd: 0.30360085950152577}
      stance_knee: {kp: 39.60590600819402, kd: 1.0904366305330848}
      swing_knee: {kp: 2.597147643093666, kd: 0.04547905912969991}
      stance_ankle: {kp: 34.318330253969116, kd: 0.42555626984156397}
      swing_ankle: {kp: 6.621449759833066, kd: 0.3414479432973493}
      hip_adduction: {kp: 15.626065998562513, kd: 1.1294936533818494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12538595083317322, phi_a_st: 0.08025656250188073, dphi_b: -0.1646458773621873, dphi_k_st: 0.1796837029175395, dphi_k_sw: 0.09801923025381505, dphi_a_st: 0.030389583288577878, bias: -0.25879770864359736}
      inter_leg: {phi_t_st: 0.21716790818111467, phi_il: -0.09270209041115281, phi_k_st: 0.06491909900672962, phi_k_sw: -0.11186857938656292, phi_a_st: 0.13223005584713268, dphi_il: -0.4048823315419457, bias: 0.8027024708382428}
      stance_knee: {phi_k_st: -0.011869207136491, dphi_k_st: -0.042668339714682965, bias: 0.010510879043424858}
      swing_knee: {phi_k_sw: 0.11938370147526767, dphi_k_sw: -0.008237505405597034, bias: -0.17709478472773313}
      stance_ankle: {phi_b: 0.10608020670419975, phi_k_st: 0.002566579844109687, phi_a_st: 0.16302613472713545, phi_a_sw: 0.11991021230330712, dphi_t_st: 0.050673226362927815, dphi_il: 0.08889907701357895, dphi_k_st: -0.08152144879577125, dphi_a_st: 0.03181112572047144, dphi_a_sw: 0.041438223167599195, bias: -0.4044128841074749}
      swing_ankle: {phi_a_sw: 0.055835568738943187, dphi_a_sw: 0.16557882287291692, bias: 0.04409864601716159}
      hip_adduction: {phi_a_st: 0.06853568272118048, dphi_a_st: 0.03651144209119826, phi_roll: 0.06694816400141344, phi_yaw: -0.09412977731342675, phi_add: 0.15849937642840084, dphi_roll: 0.3899964212074274, dphi_yaw: 0.12832891088538825, dphi_add: -0.035713913415311126, bias: 0.15050124701523912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926986055467131, inter_leg: 1.021000354021756, stance_knee: 1.0364006828501826, swing_knee: 1.05466957122717, stance_ankle: 0.9865540330529923, swing_ankle: 0.8719873692649294, hip_adduction: 1.023018598201502}
    pd_gains:
      upper_body: {kp: 36.803250882844914, kd: 1.1199673071388512}
      inter_leg: {kp: 28.14272664999457, kd: 0.3123388088264173}
      stance_knee: {kp: 39.6312683760695, kd: 1.0991461532026219}
      swing_knee: {kp: 2.6107162230042045, kd: 0.061583235958901875}
      stance_ankle: {kp: 34.36748382808278, kd: 0.41825146826941983}
      swing_ankle: {kp: 6.668375773937466, kd: 0.4230112754202268}
      hip_adduction: {kp: 15.629267546803167, kd: 1.1145949598659526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1447140913738276, phi_a_st: 0.051675709239347986, dphi_b: -0.1774391244691097, dphi_k_st: 0.14417696483880954, dphi_k_sw: 0.08326624938755489, dphi_a_st: 0.027816074781624452, bias: -0.2671659165214057}
      inter_leg: {phi_t_st: 0.19627555798272348, phi_il: -0.06129598635680397, phi_k_st: 0.08044375805965095, phi_k_sw: -0.10946809211036047, phi_a_st: 0.1616809178634335, dphi_il: -0.4380594653168886, bias: 0.8028099982850065}
      stance_knee: {phi_k_st: -0.05460956415331552, dphi_k_st: -0.04470914004897997, bias: 0.030392114417318226}
      swing_knee: {phi_k_sw: 0.14079050608058502, dphi_k_sw: 0.021076743944129183, bias: -0.19280396686115642}
      stance_ankle: {phi_b: 0.08620657398963989, phi_k_st: 0.01023454876625845, phi_a_st: 0.17224240202887953, phi_a_sw: 0.12274084771411906, dphi_t_st: 0.0390786029961641, dphi_il: 0.09526239214611872, dphi_k_st: -0.10915506262357547, dphi_a_st: 0.04051515666310725, dphi_a_sw: 0.020971844055216935, bias: -0.4087092073212535}
      swing_ankle: {phi_a_sw: 0.03547419896629875, dphi_a_sw: 0.1828319867242774, bias: 0.051182202613893224}
      hip_adduction: {phi_a_st: 0.064362254527234, dphi_a_st: 0.032633170405286065, phi_roll: 0.05694092040967359, phi_yaw: -0.09723479157648708, phi_add: 0.17159198065831074, dphi_roll: 0.39332226285814265, dphi_yaw: 0.08346896289089409, dphi_add: -0.027019747872455573, bias: 0.14031545982132276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9730780435259995, inter_leg: 1.03609707129374, stance_knee: 1.008378586458936, swing_knee: 1.0536454488629527, stance_ankle: 0.9801443264714169, swing_ankle: 0.8774136090735564, hip_adduction: 1.0395648047743287}
    pd_gains:
      upper_body: {kp: 36.80129673957707, kd: 1.0798283661764305}
      inter_leg: {kp: 28.145946648823994, kd: 0.3103381392556291}
      stance_knee: {kp: 39.62658204557604, kd: 1.0626414236061543}
      swing_knee: {kp: 2.6025186745953945, kd: 0.04909846124585338}
      stance_ankle: {kp: 34.36115435479312, kd: 0.4341939131068167}
      swing_ankle: {kp: 6.672878767244677, kd: 0.34422354536319727}
      hip_adduction: {kp: 15.617701022211604, kd: 1.1354402612379078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12227229834213245, phi_a_st: 0.057964096398057316, dphi_b: -0.1696816645898547, dphi_k_st: 0.1647286143412465, dphi_k_sw: 0.12583402689974305, dphi_a_st: 0.03520147773594683, bias: -0.2697156271537279}
      inter_leg: {phi_t_st: 0.2183976441726125, phi_il: -0.09578483538452384, phi_k_st: 0.08425424772688812, phi_k_sw: -0.10194139632934021, phi_a_st: 0.14735230814416758, dphi_il: -0.4312995826620857, bias: 0.8099079769742232}
      stance_knee: {phi_k_st: -0.0308231430283996, dphi_k_st: -0.043322278420981096, bias: 0.06591891567350762}
      swing_knee: {phi_k_sw: 0.11741049190723594, dphi_k_sw: 0.005392595748395836, bias: -0.1888053813705694}
      stance_ankle: {phi_b: 0.10542834394169981, phi_k_st: 0.0025158545382570883, phi_a_st: 0.16778738301586205, phi_a_sw: 0.1366331246260218, dphi_t_st: 0.03612004574859454, dphi_il: 0.08922227296433828, dphi_k_st: -0.08365302049730232, dphi_a_st: 0.023136651710444357, dphi_a_sw: 0.018273480772624084, bias: -0.3951038192627152}
      swing_ankle: {phi_a_sw: 0.00927800210049167, dphi_a_sw: 0.17723060057980863, bias: 0.023916611245510484}
      hip_adduction: {phi_a_st: 0.06709452948981673, dphi_a_st: 0.05571469633189945, phi_roll: 0.03465519083974058, phi_yaw: -0.08297253421073852, phi_add: 0.16223736682017922, dphi_roll: 0.3745532640404562, dphi_yaw: 0.13129853780005094, dphi_add: -0.030906733916547156, bias: 0.12929008751598547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9455798408844075, inter_leg: 1.0612320032529459, stance_knee: 1.0120455681987133, swing_knee: 1.0917670660458503, stance_ankle: 0.9514235244292593, swing_ankle: 0.8850185991816234, hip_adduction: 1.0332609120705236}
    pd_gains:
      upper_body: {kp: 36.78152895964932, kd: 1.0912707158468682}
      inter_leg: {kp: 28.126399750466096, kd: 0.3044136366540615}
      stance_knee: {kp: 39.62153827534862, kd: 1.0986328086027375}
      swing_knee: {kp: 2.610536523863937, kd: 0.04181567394809513}
      stance_ankle: {kp: 34.3785426636218, kd: 0.4296482886371589}
      swing_ankle: {kp: 6.610549527203602, kd: 0.35480595493040906}
      hip_adduction: {kp: 15.613445668151614, kd: 1.1301064564589158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12349965146657328, phi_a_st: 0.09810795681212196, dphi_b: -0.1788965824744914, dphi_k_st: 0.16803231232871035, dphi_k_sw: 0.10941021322421127, dphi_a_st: 0.027534533132536957, bias: -0.24068009337217702}
      inter_leg: {phi_t_st: 0.26089046199762395, phi_il: -0.0965973025635159, phi_k_st: 0.07540459820063475, phi_k_sw: -0.11345352354835558, phi_a_st: 0.15853332032460626, dphi_il: -0.39907333156282665, bias: 0.8082282348270358}
      stance_knee: {phi_k_st: -0.05527426524725186, dphi_k_st: -0.02066143519243997, bias: 0.0184687815801423}
      swing_knee: {phi_k_sw: 0.1235379843370279, dphi_k_sw: 0.012533820432113082, bias: -0.23562647198951508}
      stance_ankle: {phi_b: 0.1012281195065557, phi_k_st: -0.006413505453316297, phi_a_st: 0.16496759357226534, phi_a_sw: 0.11817761848191018, dphi_t_st: 0.029993346022345952, dphi_il: 0.08293098851026504, dphi_k_st: -0.11081732123664974, dphi_a_st: 0.05685711404342165, dphi_a_sw: 0.014584125754061004, bias: -0.4178997902891277}
      swing_ankle: {phi_a_sw: 0.08395219219405613, dphi_a_sw: 0.1984571897173435, bias: 0.026611586374672133}
      hip_adduction: {phi_a_st: 0.05339764969202839, dphi_a_st: 0.030432772437651422, phi_roll: 0.0513676875633627, phi_yaw: -0.09914479288293276, phi_add: 0.17659246944593482, dphi_roll: 0.3965990445870944, dphi_yaw: 0.1409240257278468, dphi_add: -0.017446672276023843, bias: 0.16074031041857728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9146946333439707, inter_leg: 1.0626341824714947, stance_knee: 1.017969219644098, swing_knee: 1.0702506572764205, stance_ankle: 0.988123240547655, swing_ankle: 0.9018083172753143, hip_adduction: 1.0430631239859791}
    pd_gains:
      upper_body: {kp: 36.75818245626804, kd: 1.0842118512842802}
      inter_leg: {kp: 28.13384627227319, kd: 0.3236126700878963}
      stance_knee: {kp: 39.61501921098194, kd: 1.0869711389590273}
      swing_knee: {kp: 2.5942154840509644, kd: 0.04829802214139345}
      stance_ankle: {kp: 34.34912924268495, kd: 0.4425535505957856}
      swing_ankle: {kp: 6.665614241678638, kd: 0.37365134930321503}
      hip_adduction: {kp: 15.621331612451641, kd: 1.1574038506569726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13260674426932706, phi_a_st: 0.07636676832342279, dphi_b: -0.16764924148276023, dphi_k_st: 0.1666380886107441, dphi_k_sw: 0.08482393508022117, dphi_a_st: 0.01602759674743775, bias: -0.2707530783498634}
      inter_leg: {phi_t_st: 0.20505243750558116, phi_il: -0.07494571295284523, phi_k_st: 0.08574142281814541, phi_k_sw: -0.11904384040198693, phi_a_st: 0.1313878436867785, dphi_il: -0.4300108545708462, bias: 0.777226386459205}
      stance_knee: {phi_k_st: -0.05540040764440854, dphi_k_st: 0.01169180872760505, bias: 0.05150792306663005}
      swing_knee: {phi_k_sw: 0.13781013028697972, dphi_k_sw: -0.0475559201816324, bias: -0.18691497993316325}
      stance_ankle: {phi_b: 0.10656908850032802, phi_k_st: -0.0024313235998974173, phi_a_st: 0.1733217293006032, phi_a_sw: 0.12950898463480762, dphi_t_st: 0.03713674129418235, dphi_il: 0.08756929823244333, dphi_k_st: -0.1074176163806599, dphi_a_st: 0.01777265269855585, dphi_a_sw: 0.024627793889863577, bias: -0.39854492721285195}
      swing_ankle: {phi_a_sw: 0.04391053179349143, dphi_a_sw: 0.20149219242012872, bias: 0.03175999729374204}
      hip_adduction: {phi_a_st: 0.022473308815243336, dphi_a_st: 0.06109956216933691, phi_roll: 0.048862743556622415, phi_yaw: -0.07575459930297274, phi_add: 0.18041727311579292, dphi_roll: 0.3477979190944793, dphi_yaw: 0.12332899377760176, dphi_add: -0.01329274000893946, bias: 0.17997533662142917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9290571878529637, inter_leg: 1.0270245465920664, stance_knee: 1.0222335964068625, swing_knee: 1.0595392749174628, stance_ankle: 0.9893040170466293, swing_ankle: 0.9312310984270805, hip_adduction: 1.0489304335472214}
    pd_gains:
      upper_body: {kp: 36.78815256623498, kd: 1.0975912440600777}
      inter_leg: {kp: 28.12622834199678, kd: 0.32910653742560186}
      stance_knee: {kp: 39.59198232382507, kd: 1.1240077136315767}
      swing_knee: {kp: 2.5909539376054798, kd: 0.05243546313091183}
      stance_ankle: {kp: 34.33373243018506, kd: 0.4343869169144704}
      swing_ankle: {kp: 6.651529472362623, kd: 0.39315387028975307}
      hip_adduction: {kp: 15.61724187666607, kd: 1.1262100334556497}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13138693733779255, phi_a_st: 0.09311698666341361, dphi_b: -0.1591653929836076, dphi_k_st: 0.16504577366729456, dphi_k_sw: 0.09033443434609724, dphi_a_st: 0.03731212409093333, bias: -0.26884791717027745}
      inter_leg: {phi_t_st: 0.17912415775804122, phi_il: -0.06670456970149202, phi_k_st: 0.07695885019621666, phi_k_sw: -0.11625781133216011, phi_a_st: 0.1512822985851189, dphi_il: -0.42077186181823983, bias: 0.804352612333417}
      stance_knee: {phi_k_st: -0.035213767224482606, dphi_k_st: -0.007985476242836204, bias: 0.05323562152596034}
      swing_knee: {phi_k_sw: 0.1550627911640087, dphi_k_sw: 0.016137498256461675, bias: -0.2332269493490808}
      stance_ankle: {phi_b: 0.09026001170988374, phi_k_st: 0.0020132357555891147, phi_a_st: 0.16409752041169742, phi_a_sw: 0.11786060177953715, dphi_t_st: 0.07114397029476228, dphi_il: 0.09891378337386723, dphi_k_st: -0.11039295314736405, dphi_a_st: 0.03857375106710383, dphi_a_sw: 0.031034488860653183, bias: -0.41465958708541034}
      swing_ankle: {phi_a_sw: 0.035039444601157085, dphi_a_sw: 0.16403704569725117, bias: 0.05484818215911341}
      hip_adduction: {phi_a_st: 0.039410316300171826, dphi_a_st: 0.050604702889826256, phi_roll: 0.0403949154264593, phi_yaw: -0.08099204840456328, phi_add: 0.15786413709273728, dphi_roll: 0.3500423037048433, dphi_yaw: 0.07632619833745302, dphi_add: -0.05318875779798733, bias: 0.14585160345384035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515260387426612, inter_leg: 1.0548030274574547, stance_knee: 1.0081230901025815, swing_knee: 1.0926169603771383, stance_ankle: 0.9626875601245102, swing_ankle: 0.8898578334331793, hip_adduction: 1.0331965830069185}
    pd_gains:
      upper_body: {kp: 36.79793619558919, kd: 1.0997031675390998}
      inter_leg: {kp: 28.15300046722412, kd: 0.30360085950152577}
      stance_knee: {kp: 39.60590600819402, kd: 1.0904366305330848}
      swing_knee: {kp: 2.5727558126141896, kd: 0.051062850984656724}
      stance_ankle: {kp: 34.333378505377496, kd: 0.42555626984156397}
      swing_ankle: {kp: 6.658230658173764, kd: 0.4025370784029861}
      hip_adduction: {kp: 15.626065998562513, kd: 1.1294936533818494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13223132269701343, phi_a_st: 0.10146573396358717, dphi_b: -0.1646458773621873, dphi_k_st: 0.16087450398356873, dphi_k_sw: 0.10603505371703639, dphi_a_st: 0.04069909526313032, bias: -0.25879770864359736}
      inter_leg: {phi_t_st: 0.20066334525499888, phi_il: -0.08674890152059113, phi_k_st: 0.05271871020774396, phi_k_sw: -0.10336540974255479, phi_a_st: 0.13223005584713268, dphi_il: -0.4014825037539301, bias: 0.8129770938190255}
      stance_knee: {phi_k_st: -0.04791739671081409, dphi_k_st: -0.01915798579375242, bias: 0.01374910359060659}
      swing_knee: {phi_k_sw: 0.11998018623642209, dphi_k_sw: 0.019166463551661996, bias: -0.18203784389822245}
      stance_ankle: {phi_b: 0.10608020670419975, phi_k_st: 0.005155074457638812, phi_a_st: 0.1810979901864866, phi_a_sw: 0.1371494277376351, dphi_t_st: 0.05028544861895143, dphi_il: 0.08416647339464373, dphi_k_st: -0.12398463497011196, dphi_a_st: 0.0492408531155412, dphi_a_sw: 0.022171756551655698, bias: -0.4069983265763051}
      swing_ankle: {phi_a_sw: 0.059448988860733, dphi_a_sw: 0.19307483074502374, bias: 0.02876208968282302}
      hip_adduction: {phi_a_st: 0.06270071633180598, dphi_a_st: 0.039822105973645334, phi_roll: 0.04277747238574972, phi_yaw: -0.09412977731342675, phi_add: 0.18659827766559062, dphi_roll: 0.3899964212074274, dphi_yaw: 0.13154689702228997, dphi_add: -0.01338897567645016, bias: 0.15050124701523912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9595262785481877, inter_leg: 1.0556534168976566, stance_knee: 1.019787898658349, swing_knee: 1.0587582460270692, stance_ankle: 0.9981636220902297, swing_ankle: 0.9403945679000698, hip_adduction: 1.059554123657044}
    pd_gains:
      upper_body: {kp: 36.78101591535392, kd: 1.1035316359068486}
      inter_leg: {kp: 28.151155328737843, kd: 0.31957566201088594}
      stance_knee: {kp: 39.60588097566831, kd: 1.0908577012009737}
      swing_knee: {kp: 2.582257818739097, kd: 0.046517569876587214}
      stance_ankle: {kp: 34.33143982720278, kd: 0.4310313032551413}
      swing_ankle: {kp: 6.667056617326365, kd: 0.35644996831075815}
      hip_adduction: {kp: 15.630936443351649, kd: 1.1110622565127648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12434481099107184, phi_a_st: 0.09789354467878557, dphi_b: -0.15952491151333062, dphi_k_st: 0.16496612338033648, dphi_k_sw: 0.10401739139244975, dphi_a_st: 0.0127920184696295, bias: -0.268753170596321}
      inter_leg: {phi_t_st: 0.2586226616619334, phi_il: -0.07804121216082048, phi_k_st: 0.08829336252772578, phi_k_sw: -0.11501675581317732, phi_a_st: 0.1143525961570791, dphi_il: -0.4194109658414343, bias: 0.8036058906101541}
      stance_knee: {phi_k_st: -0.01716409847895642, dphi_k_st: 0.008470114112327069, bias: 0.06060442769663976}
      swing_knee: {phi_k_sw: 0.1272416622836786, dphi_k_sw: 0.00600967895165927, bias: -0.17576959795453706}
      stance_ankle: {phi_b: 0.09373050141901079, phi_k_st: -0.01898060557280337, phi_a_st: 0.1705255611271611, phi_a_sw: 0.12857145349231752, dphi_t_st: 0.0649908389235625, dphi_il: 0.09468030368668569, dphi_k_st: -0.10661681875431121, dphi_a_st: 0.038429553403995065, dphi_a_sw: 0.039617669076951696, bias: -0.3992272601726044}
      swing_ankle: {phi_a_sw: 0.07669372928649165, dphi_a_sw: 0.17702613739179177, bias: 0.03915259604937529}
      hip_adduction: {phi_a_st: 0.032413205702112584, dphi_a_st: 0.050820459999188224, phi_roll: 0.0367359132179573, phi_yaw: -0.09579910244150003, phi_add: 0.15323387307270703, dphi_roll: 0.4083699423645312, dphi_yaw: 0.13500451797877322, dphi_add: -0.028481543799431665, bias: 0.147535575383862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9501493573991113, inter_leg: 1.0205372360298286, stance_knee: 1.0104928521249472, swing_knee: 1.0671020869341914, stance_ankle: 0.9884294763223713, swing_ankle: 0.881114972748404, hip_adduction: 1.0292971362782746}
    pd_gains:
      upper_body: {kp: 36.73694570291264, kd: 1.0960782762975547}
      inter_leg: {kp: 28.148628807768134, kd: 0.330422652885624}
      stance_knee: {kp: 39.6590649794237, kd: 1.1128141272386776}
      swing_knee: {kp: 2.5824291823019503, kd: 0.05110821956168605}
      stance_ankle: {kp: 34.33637625236587, kd: 0.43575573568067605}
      swing_ankle: {kp: 6.663822099334323, kd: 0.4191569438212792}
      hip_adduction: {kp: 15.610592635141291, kd: 1.1568532591783982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11297268821401774, phi_a_st: 0.07094051378778143, dphi_b: -0.16269731146354166, dphi_k_st: 0.13668843562973715, dphi_k_sw: 0.09222817015996183, dphi_a_st: 0.004977367436963075, bias: -0.27522177713539225}
      inter_leg: {phi_t_st: 0.22436475162699904, phi_il: -0.07494999502347563, phi_k_st: 0.08618892506870415, phi_k_sw: -0.11679157020630027, phi_a_st: 0.1509124695403434, dphi_il: -0.40167286993619666, bias: 0.7873590129837644}
      stance_knee: {phi_k_st: -0.045379041239208655, dphi_k_st: -0.01696521706882119, bias: 0.06332864644082448}
      swing_knee: {phi_k_sw: 0.17898112740756913, dphi_k_sw: 0.021953764224057697, bias: -0.1988326093107307}
      stance_ankle: {phi_b: 0.09109213758100201, phi_k_st: -0.006090096806997127, phi_a_st: 0.15618357349724807, phi_a_sw: 0.12803723279984866, dphi_t_st: 0.04577429781873857, dphi_il: 0.12386883963582027, dphi_k_st: -0.12098970178488723, dphi_a_st: 0.026147418199263715, dphi_a_sw: 0.025532317762659018, bias: -0.4104822623391157}
      swing_ankle: {phi_a_sw: 0.020368345961032673, dphi_a_sw: 0.18525350497597398, bias: 0.009362757284356506}
      hip_adduction: {phi_a_st: 0.04344000048263278, dphi_a_st: 0.04250808362339644, phi_roll: 0.05422180065906391, phi_yaw: -0.10332713301455311, phi_add: 0.16047696833862363, dphi_roll: 0.3965954238015895, dphi_yaw: 0.06360281641076895, dphi_add: -0.0034342497181160388, bias: 0.166313374067282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192732318761492, inter_leg: 1.0220913687231616, stance_knee: 1.0168959027834055, swing_knee: 1.0479198300304802, stance_ankle: 0.9914104445061297, swing_ankle: 0.8845468846118733, hip_adduction: 1.0305104758467236}
    pd_gains:
      upper_body: {kp: 36.742057453675166, kd: 1.1212955789350671}
      inter_leg: {kp: 28.151741934297807, kd: 0.3001347235955463}
      stance_knee: {kp: 39.61286561422344, kd: 1.0946395713794512}
      swing_knee: {kp: 2.524168159088264, kd: 0.0659539721209948}
      stance_ankle: {kp: 34.34234316549511, kd: 0.41582737862875624}
      swing_ankle: {kp: 6.612824611267505, kd: 0.4172678122476923}
      hip_adduction: {kp: 15.624455757489303, kd: 1.1338559059079854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1355281889039967, phi_a_st: 0.09669721278538418, dphi_b: -0.1590179315631625, dphi_k_st: 0.1498875596930343, dphi_k_sw: 0.08519955368344197, dphi_a_st: 0.024989379181529995, bias: -0.26195867706282816}
      inter_leg: {phi_t_st: 0.20157370582954684, phi_il: -0.038533738057878804, phi_k_st: 0.06161767941180939, phi_k_sw: -0.11766119752562869, phi_a_st: 0.1318096004724594, dphi_il: -0.39704581342143014, bias: 0.8058431013867213}
      stance_knee: {phi_k_st: -0.010404055331227373, dphi_k_st: -0.03651757184998762, bias: 0.039102752319301055}
      swing_knee: {phi_k_sw: 0.14589528357405157, dphi_k_sw: 0.02184339932527154, bias: -0.23498482113180952}
      stance_ankle: {phi_b: 0.09489948175414736, phi_k_st: 0.002433422156264027, phi_a_st: 0.1505619744496289, phi_a_sw: 0.1483644346074617, dphi_t_st: 0.02603031574870711, dphi_il: 0.0776405538285949, dphi_k_st: -0.08075997038475057, dphi_a_st: 0.025006369957189058, dphi_a_sw: 0.03829594432075972, bias: -0.4025896113632436}
      swing_ankle: {phi_a_sw: 0.046245307848290326, dphi_a_sw: 0.15281014448580327, bias: 0.04257709456479074}
      hip_adduction: {phi_a_st: 0.045138860896781895, dphi_a_st: 0.05003020870981117, phi_roll: 0.06580984371236642, phi_yaw: -0.07464091120318453, phi_add: 0.16054603987627325, dphi_roll: 0.3567495799932026, dphi_yaw: 0.1383805371631121, dphi_add: -0.0278332926627846, bias: 0.1702806744058281}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9291553392444043, inter_leg: 1.0241966285753565, stance_knee: 1.0267849421348159, swing_knee: 1.0520581298864422, stance_ankle: 0.9906418971081562, swing_ankle: 0.9266559952890429, hip_adduction: 1.0543683563635822}
    pd_gains:
      upper_body: {kp: 36.78519466917475, kd: 1.0995577744824958}
      inter_leg: {kp: 28.14366465736736, kd: 0.32609399052719634}
      stance_knee: {kp: 39.60491668347369, kd: 1.121766487515302}
      swing_knee: {kp: 2.5826808009829563, kd: 0.055815575758800744}
      stance_ankle: {kp: 34.3300498305894, kd: 0.4324715309769498}
      swing_ankle: {kp: 6.656090625044393, kd: 0.38931794169893597}
      hip_adduction: {kp: 15.616763956987008, kd: 1.1383428010171102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13340313783802316, phi_a_st: 0.08681558673556218, dphi_b: -0.1696269186256701, dphi_k_st: 0.1676314718943555, dphi_k_sw: 0.08652123448073287, dphi_a_st: 0.037211440359362066, bias: -0.264335429410598}
      inter_leg: {phi_t_st: 0.18796700402801023, phi_il: -0.0521664713557123, phi_k_st: 0.07001697772346861, phi_k_sw: -0.11667416803981324, phi_a_st: 0.16360691342810166, dphi_il: -0.4111270453990697, bias: 0.7933530407839601}
      stance_knee: {phi_k_st: -0.035959341875687, dphi_k_st: -0.006356737058443598, bias: 0.053226898575485494}
      swing_knee: {phi_k_sw: 0.15818048831382941, dphi_k_sw: 0.016159299395193723, bias: -0.24175321058144714}
      stance_ankle: {phi_b: 0.09263499365187766, phi_k_st: -0.0063552607085300295, phi_a_st: 0.1589542012318056, phi_a_sw: 0.11751973699619699, dphi_t_st: 0.0699380626072483, dphi_il: 0.0898153750277066, dphi_k_st: -0.11738967860186515, dphi_a_st: 0.03477750468908473, dphi_a_sw: 0.03175606504971929, bias: -0.41669591795409683}
      swing_ankle: {phi_a_sw: 0.03154912338343842, dphi_a_sw: 0.16442834552590946, bias: 0.05189880912850101}
      hip_adduction: {phi_a_st: 0.026555795239506373, dphi_a_st: 0.038978996696078544, phi_roll: 0.029390401822941514, phi_yaw: -0.08406582542965722, phi_add: 0.16723120439550243, dphi_roll: 0.3469824878622183, dphi_yaw: 0.08112416280981695, dphi_add: -0.04937928063858617, bias: 0.14861285443430208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457811574763618, inter_leg: 1.056562111804463, stance_knee: 1.0345291217809696, swing_knee: 1.096530702405037, stance_ankle: 0.9951924164296194, swing_ankle: 0.8812113418160845, hip_adduction: 1.0391910845138759}
    pd_gains:
      upper_body: {kp: 36.778047165666315, kd: 1.081230084498255}
      inter_leg: {kp: 28.127044789445318, kd: 0.31464192401819174}
      stance_knee: {kp: 39.59641293555478, kd: 1.084542283467583}
      swing_knee: {kp: 2.579868401183143, kd: 0.043762318193745944}
      stance_ankle: {kp: 34.34479293685951, kd: 0.4070605287055793}
      swing_ankle: {kp: 6.624952117015382, kd: 0.3546983287176381}
      hip_adduction: {kp: 15.604920927048825, kd: 1.1157445515121482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12578292302639635, phi_a_st: 0.10921346749819835, dphi_b: -0.1613174453583227, dphi_k_st: 0.1685627614236311, dphi_k_sw: 0.10703852741875745, dphi_a_st: 0.01812472880584605, bias: -0.24338673871223132}
      inter_leg: {phi_t_st: 0.26095498618223656, phi_il: -0.08813175934415257, phi_k_st: 0.06984036967192604, phi_k_sw: -0.12047298192510465, phi_a_st: 0.17205032682856808, dphi_il: -0.4099228890919262, bias: 0.8211295798049816}
      stance_knee: {phi_k_st: -0.05703183576646932, dphi_k_st: -0.04326392985939287, bias: 0.021150250671406388}
      swing_knee: {phi_k_sw: 0.12463444225393547, dphi_k_sw: -1.8185897856002643e-05, bias: -0.18360947783957915}
      stance_ankle: {phi_b: 0.09961591788632625, phi_k_st: 0.0031862836232724578, phi_a_st: 0.1844629098676811, phi_a_sw: 0.14024937746773794, dphi_t_st: 0.0630148421514927, dphi_il: 0.09074570395994472, dphi_k_st: -0.11933699676556801, dphi_a_st: 0.051594516172096726, dphi_a_sw: 0.02792550214829817, bias: -0.3983354022876561}
      swing_ankle: {phi_a_sw: 0.08305963738914725, dphi_a_sw: 0.1899206016703788, bias: 0.03156675067509781}
      hip_adduction: {phi_a_st: 0.06643944909682556, dphi_a_st: 0.04798416853735811, phi_roll: 0.05262903061688305, phi_yaw: -0.04867414792224322, phi_add: 0.15352874509146114, dphi_roll: 0.4049027163823034, dphi_yaw: 0.1253672121303517, dphi_add: -0.017490230020341318, bias: 0.17694692240956353}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256020793908387, inter_leg: 1.064702968656423, stance_knee: 1.0401645388063243, swing_knee: 1.0973348582911857, stance_ankle: 0.9684537786049858, swing_ankle: 0.8744748329416806, hip_adduction: 1.0357937234933967}
    pd_gains:
      upper_body: {kp: 36.77692387399551, kd: 1.0824798315747879}
      inter_leg: {kp: 28.109295293350936, kd: 0.30107804500246205}
      stance_knee: {kp: 39.61831674155679, kd: 1.0762506586929215}
      swing_knee: {kp: 2.5173179416732294, kd: 0.06354285374842487}
      stance_ankle: {kp: 34.341250713569345, kd: 0.4235497188301742}
      swing_ankle: {kp: 6.657204860185853, kd: 0.38304252930682686}
      hip_adduction: {kp: 15.619780731616634, kd: 1.1126478680577345}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.112605165622508, phi_a_st: 0.09431842110083899, dphi_b: -0.16269962400684543, dphi_k_st: 0.14770236769416992, dphi_k_sw: 0.08128988612700278, dphi_a_st: 0.03435944613343372, bias: -0.26759757325904027}
      inter_leg: {phi_t_st: 0.22609373657369453, phi_il: -0.03224403796221994, phi_k_st: 0.051663764089922806, phi_k_sw: -0.09988273961021489, phi_a_st: 0.13182426552298568, dphi_il: -0.40448318651340687, bias: 0.8018878548977171}
      stance_knee: {phi_k_st: -0.04140037485873247, dphi_k_st: -0.03958584286121222, bias: 0.044201692202346377}
      swing_knee: {phi_k_sw: 0.11299987786559139, dphi_k_sw: 0.013820529835335889, bias: -0.23901946800484317}
      stance_ankle: {phi_b: 0.09783431316932331, phi_k_st: 0.015898510464140057, phi_a_st: 0.15016084496319596, phi_a_sw: 0.1498254018529684, dphi_t_st: 0.04164716499400761, dphi_il: 0.08990160721944765, dphi_k_st: -0.15237221120564404, dphi_a_st: 0.03271274822289382, dphi_a_sw: 0.014823271257975962, bias: -0.4322845652091669}
      swing_ankle: {phi_a_sw: 0.05456188219241152, dphi_a_sw: 0.1395223500802428, bias: 0.041394099725568366}
      hip_adduction: {phi_a_st: 0.0850364259361356, dphi_a_st: 0.021202634682247673, phi_roll: 0.0644034440525717, phi_yaw: -0.09568748457176968, phi_add: 0.1733513783020237, dphi_roll: 0.3596520168683312, dphi_yaw: 0.12928353717320026, dphi_add: -0.02535297777256641, bias: 0.1714550203529016}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9646319397499983, inter_leg: 1.0453281616126322, stance_knee: 1.0013340915444662, swing_knee: 1.0823172063178714, stance_ankle: 0.9717412153823822, swing_ankle: 0.9071720176389624, hip_adduction: 1.0278238754349436}
    pd_gains:
      upper_body: {kp: 36.76512719669044, kd: 1.0641605369285576}
      inter_leg: {kp: 28.11686274163766, kd: 0.3108893102896806}
      stance_knee: {kp: 39.63334310926167, kd: 1.1000574347200651}
      swing_knee: {kp: 2.5842921718249263, kd: 0.054229285429043386}
      stance_ankle: {kp: 34.34643919479743, kd: 0.44430651231215573}
      swing_ankle: {kp: 6.654790670146492, kd: 0.34550079166062203}
      hip_adduction: {kp: 15.577000624080664, kd: 1.1212622205780383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13632549419545906, phi_a_st: 0.0483105199718291, dphi_b: -0.17946200177136357, dphi_k_st: 0.15453985151173363, dphi_k_sw: 0.08580903053830073, dphi_a_st: 0.03896507628928413, bias: -0.26959940847649605}
      inter_leg: {phi_t_st: 0.23041012521424478, phi_il: -0.06732339852890641, phi_k_st: 0.07492156620473721, phi_k_sw: -0.11532490684641966, phi_a_st: 0.13725438747458332, dphi_il: -0.3893677307207356, bias: 0.7736881446672051}
      stance_knee: {phi_k_st: -0.03000557720015594, dphi_k_st: 0.016204198755291388, bias: 0.049707718150097065}
      swing_knee: {phi_k_sw: 0.13390841950691337, dphi_k_sw: -0.012804273108015289, bias: -0.2248590165580916}
      stance_ankle: {phi_b: 0.07123112377204832, phi_k_st: 0.006024498173222596, phi_a_st: 0.19520173221590334, phi_a_sw: 0.12019411855593658, dphi_t_st: 0.035218984307038265, dphi_il: 0.09583834689133236, dphi_k_st: -0.09540077057774546, dphi_a_st: 0.023793928422124536, dphi_a_sw: 0.01546159424914944, bias: -0.3994674810999872}
      swing_ankle: {phi_a_sw: 0.012787840650503545, dphi_a_sw: 0.1910972730729903, bias: 0.024340695978684816}
      hip_adduction: {phi_a_st: 0.06378768131498952, dphi_a_st: 0.054033185905247465, phi_roll: 0.07171334569698638, phi_yaw: -0.10200724153189229, phi_add: 0.1663754286763231, dphi_roll: 0.36481878899026293, dphi_yaw: 0.1253117874590269, dphi_add: 0.01860614343049574, bias: 0.1772933197930621}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188830935694144, inter_leg: 1.063870218519116, stance_knee: 1.032250652653242, swing_knee: 1.0473911426027485, stance_ankle: 0.99375246506083, swing_ankle: 0.8791123434862973, hip_adduction: 1.0362127344487995}
    pd_gains:
      upper_body: {kp: 36.75818245626804, kd: 1.0822395608877784}
      inter_leg: {kp: 28.147708211922716, kd: 0.3313405081770258}
      stance_knee: {kp: 39.62693768218015, kd: 1.1110379585757828}
      swing_knee: {kp: 2.5875621896235046, kd: 0.04044699332126166}
      stance_ankle: {kp: 34.328624082644865, kd: 0.435641416106143}
      swing_ankle: {kp: 6.622960354500055, kd: 0.37365134930321503}
      hip_adduction: {kp: 15.613925663990175, kd: 1.120931178079999}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13016716173705928, phi_a_st: 0.06935817888121583, dphi_b: -0.15234619284429043, dphi_k_st: 0.14136810748702128, dphi_k_sw: 0.09932332115007736, dphi_a_st: 0.03597545982531829, bias: -0.2645651779320643}
      inter_leg: {phi_t_st: 0.22048639189725402, phi_il: -0.0888961084958873, phi_k_st: 0.07488469820727775, phi_k_sw: -0.1312417907476413, phi_a_st: 0.1442670986386525, dphi_il: -0.40814777985207806, bias: 0.8070729036738902}
      stance_knee: {phi_k_st: -0.06343954633102518, dphi_k_st: -0.008120368403577428, bias: 0.03936589071567295}
      swing_knee: {phi_k_sw: 0.12500105520268792, dphi_k_sw: -0.032592293154966, bias: -0.18533099372096132}
      stance_ankle: {phi_b: 0.09346692883567931, phi_k_st: 0.02051105109286005, phi_a_st: 0.1712549160044136, phi_a_sw: 0.14507613641267036, dphi_t_st: 0.0618401920593342, dphi_il: 0.06910627245512627, dphi_k_st: -0.0921670486465803, dphi_a_st: 0.018817440037967766, dphi_a_sw: 0.04115334761161988, bias: -0.399138104365306}
      swing_ankle: {phi_a_sw: 0.06500696937585439, dphi_a_sw: 0.1518694649806641, bias: 0.03175999729374204}
      hip_adduction: {phi_a_st: 0.10388198714994858, dphi_a_st: 0.027587257819679068, phi_roll: 0.07072536762786709, phi_yaw: -0.09411736827409099, phi_add: 0.15270251671826862, dphi_roll: 0.41232369117183876, dphi_yaw: 0.12833977324906043, dphi_add: -0.025679987779246346, bias: 0.1683579211961289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9651608412997648, inter_leg: 1.0259636278661302, stance_knee: 1.0124731736880876, swing_knee: 1.065947853398607, stance_ankle: 0.9843146840723631, swing_ankle: 0.8886558650877658, hip_adduction: 1.0324799167477992}
    pd_gains:
      upper_body: {kp: 36.74295093744402, kd: 1.0988524345473047}
      inter_leg: {kp: 28.151027211527875, kd: 0.32076969575939507}
      stance_knee: {kp: 39.670932191082485, kd: 1.1037334846639424}
      swing_knee: {kp: 2.586686070171178, kd: 0.04815137360997625}
      stance_ankle: {kp: 34.32604068309295, kd: 0.4378803850455286}
      swing_ankle: {kp: 6.658107729648068, kd: 0.43283714806893087}
      hip_adduction: {kp: 15.622607612744329, kd: 1.1583160355795383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11555694761194368, phi_a_st: 0.07651298369325497, dphi_b: -0.15499616882677103, dphi_k_st: 0.1387686274666974, dphi_k_sw: 0.09057347553572333, dphi_a_st: 0.004198201754152524, bias: -0.2749688656143161}
      inter_leg: {phi_t_st: 0.2279005802356865, phi_il: -0.0802075076454153, phi_k_st: 0.08777004422887613, phi_k_sw: -0.12238704182820662, phi_a_st: 0.15301586528266292, dphi_il: -0.4049820069652491, bias: 0.7839976241198442}
      stance_knee: {phi_k_st: -0.0451330194592666, dphi_k_st: -0.02614507863690502, bias: 0.062018769875378243}
      swing_knee: {phi_k_sw: 0.17737588337866506, dphi_k_sw: 0.023892705849778102, bias: -0.20824722611813448}
      stance_ankle: {phi_b: 0.09197397291869047, phi_k_st: 0.0024277073409089776, phi_a_st: 0.16113260523906045, phi_a_sw: 0.13209878908319983, dphi_t_st: 0.04284837883809628, dphi_il: 0.11084704478088608, dphi_k_st: -0.12453064792232504, dphi_a_st: 0.02537249372712651, dphi_a_sw: 0.03501755289451759, bias: -0.41060514349175586}
      swing_ankle: {phi_a_sw: 0.011948231287614616, dphi_a_sw: 0.19101495415382055, bias: 0.0032709215896582194}
      hip_adduction: {phi_a_st: 0.04393109400118021, dphi_a_st: 0.03584952547422227, phi_roll: 0.06650020674786689, phi_yaw: -0.0972851835552508, phi_add: 0.15125801874537634, dphi_roll: 0.39656992613595404, dphi_yaw: 0.08148225533051354, dphi_add: -0.012897349369032658, bias: 0.1645947700787631}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390414911077946, inter_leg: 1.003015829262115, stance_knee: 1.0369681075694177, swing_knee: 1.0361751465388052, stance_ankle: 0.999771548529591, swing_ankle: 0.8765935276624803, hip_adduction: 1.0350981870323113}
    pd_gains:
      upper_body: {kp: 36.75200159276, kd: 1.07580551796803}
      inter_leg: {kp: 28.14524895162537, kd: 0.316655285010904}
      stance_knee: {kp: 39.60726122072432, kd: 1.104118214461883}
      swing_knee: {kp: 2.5775941399043214, kd: 0.062363183971378855}
      stance_ankle: {kp: 34.330557898456924, kd: 0.4170085565693816}
      swing_ankle: {kp: 6.676508190928355, kd: 0.3362156767863414}
      hip_adduction: {kp: 15.613600654607842, kd: 1.1387500765618814}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13149745748910477, phi_a_st: 0.05208421423063244, dphi_b: -0.17381105807878267, dphi_k_st: 0.15422731249726135, dphi_k_sw: 0.06703450009706036, dphi_a_st: 0.037652711018282686, bias: -0.25962578580848933}
      inter_leg: {phi_t_st: 0.19121219036105663, phi_il: -0.05764424954299081, phi_k_st: 0.06456898551796182, phi_k_sw: -0.12030644849459397, phi_a_st: 0.1471897011477063, dphi_il: -0.43021316339138793, bias: 0.8176197110780128}
      stance_knee: {phi_k_st: -0.056896879712979395, dphi_k_st: -0.0050744662165938415, bias: 0.02914775338915602}
      swing_knee: {phi_k_sw: 0.13078795821056066, dphi_k_sw: 0.00675212802979478, bias: -0.25300902302044326}
      stance_ankle: {phi_b: 0.09981713954945998, phi_k_st: -0.0033368000042118453, phi_a_st: 0.1425702918625447, phi_a_sw: 0.14203016034598534, dphi_t_st: 0.03148948657389774, dphi_il: 0.06446946450308079, dphi_k_st: -0.08836643618592155, dphi_a_st: 0.022165648194925974, dphi_a_sw: 0.03922518761916717, bias: -0.40295487988561934}
      swing_ankle: {phi_a_sw: 0.06828805871645192, dphi_a_sw: 0.2000855544280111, bias: 0.030659024391595797}
      hip_adduction: {phi_a_st: 0.04977008766470858, dphi_a_st: 0.02738660965840168, phi_roll: 0.06391867460214642, phi_yaw: -0.12702839272463737, phi_add: 0.1710631095636379, dphi_roll: 0.41862272144859486, dphi_yaw: 0.06001866405154613, dphi_add: -0.03910720291302734, bias: 0.18017673474855095}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9626221592513585, inter_leg: 1.0333185792013748, stance_knee: 1.042681293540887, swing_knee: 1.0510928506965511, stance_ankle: 0.9849721096857301, swing_ankle: 0.8760034333878985, hip_adduction: 1.0141886229696706}
    pd_gains:
      upper_body: {kp: 36.79605995893512, kd: 1.0813759761393784}
      inter_leg: {kp: 28.151842827162994, kd: 0.31649308345923105}
      stance_knee: {kp: 39.64456560873423, kd: 1.0625210349487477}
      swing_knee: {kp: 2.6119842307076713, kd: 0.054210802653163}
      stance_ankle: {kp: 34.32653978339883, kd: 0.4369088458617913}
      swing_ankle: {kp: 6.614693853597012, kd: 0.35183251091629947}
      hip_adduction: {kp: 15.608230748609202, kd: 1.1371156884047549}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13717167762276578, phi_a_st: 0.05801930085983992, dphi_b: -0.18934252783165378, dphi_k_st: 0.16105930007413022, dphi_k_sw: 0.0887250684117349, dphi_a_st: 0.0317304694684883, bias: -0.24843209347642045}
      inter_leg: {phi_t_st: 0.2227333235405893, phi_il: -0.07076109272920283, phi_k_st: 0.09172514084562196, phi_k_sw: -0.10652630821627292, phi_a_st: 0.17009940678029836, dphi_il: -0.43734773185352244, bias: 0.806762406850043}
      stance_knee: {phi_k_st: -0.030736585557619645, dphi_k_st: -0.03649136330323092, bias: 0.06660758792391501}
      swing_knee: {phi_k_sw: 0.11674390504580757, dphi_k_sw: 0.004496996668391311, bias: -0.1916885725288451}
      stance_ankle: {phi_b: 0.09327494904409417, phi_k_st: -0.006079505432742825, phi_a_st: 0.16442683870994607, phi_a_sw: 0.12494517118447049, dphi_t_st: 0.04680816417044835, dphi_il: 0.08705399189003363, dphi_k_st: -0.08440738344914893, dphi_a_st: 0.030280939025648167, dphi_a_sw: 0.025243404491182404, bias: -0.4186402388598273}
      swing_ankle: {phi_a_sw: 0.04543935905942071, dphi_a_sw: 0.17457889307958532, bias: 0.024649573175925452}
      hip_adduction: {phi_a_st: 0.06549025874680443, dphi_a_st: 0.03608002362084624, phi_roll: 0.057825022074332925, phi_yaw: -0.09402213486426005, phi_add: 0.16085332380408038, dphi_roll: 0.36739114334246786, dphi_yaw: 0.14132985133482112, dphi_add: -0.024513172485182214, bias: 0.14286605452549786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394377593856728, inter_leg: 1.037439120871687, stance_knee: 1.0265119892691328, swing_knee: 1.102616009189249, stance_ankle: 0.9566933342836414, swing_ankle: 0.9192512461273787, hip_adduction: 1.037178560922145}
    pd_gains:
      upper_body: {kp: 36.76249757423326, kd: 1.0816110451062715}
      inter_leg: {kp: 28.16760689875121, kd: 0.27344328679436364}
      stance_knee: {kp: 39.624671009143555, kd: 1.1044498256462234}
      swing_knee: {kp: 2.5802485021320187, kd: 0.05921710494698538}
      stance_ankle: {kp: 34.34536964169749, kd: 0.4316404586853901}
      swing_ankle: {kp: 6.67733440770003, kd: 0.35058582219664086}
      hip_adduction: {kp: 15.62374344871317, kd: 1.147459632542291}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11961374732629293, phi_a_st: 0.06692029808542298, dphi_b: -0.19014717433574457, dphi_k_st: 0.15830956595674628, dphi_k_sw: 0.06961393348755636, dphi_a_st: 0.03076439058080123, bias: -0.25882632422166557}
      inter_leg: {phi_t_st: 0.22631528048139252, phi_il: -0.0720095777000666, phi_k_st: 0.07560960362322841, phi_k_sw: -0.09084923184152481, phi_a_st: 0.14961536253734997, dphi_il: -0.4209254477029388, bias: 0.7948153200403328}
      stance_knee: {phi_k_st: -0.05210867787385165, dphi_k_st: -0.03542033130180037, bias: 0.02735788595395264}
      swing_knee: {phi_k_sw: 0.14817108534429815, dphi_k_sw: -0.03164765568289863, bias: -0.24266154429094156}
      stance_ankle: {phi_b: 0.08978038964779012, phi_k_st: -0.01621731628831049, phi_a_st: 0.1742281039322895, phi_a_sw: 0.14246487668390054, dphi_t_st: 0.028421733153801223, dphi_il: 0.07000460989629002, dphi_k_st: -0.11338419016457654, dphi_a_st: 0.03059011871635299, dphi_a_sw: 0.04067318078346894, bias: -0.410588957124743}
      swing_ankle: {phi_a_sw: 0.06546655868203984, dphi_a_sw: 0.2018527770661048, bias: 0.030917408451280607}
      hip_adduction: {phi_a_st: 0.07315434903243812, dphi_a_st: 0.06996414465983135, phi_roll: 0.05766177510467075, phi_yaw: -0.06996359236131379, phi_add: 0.15427846552733043, dphi_roll: 0.3547039462673556, dphi_yaw: 0.07865177239804638, dphi_add: -0.03415607837866669, bias: 0.17005095957931657}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9548106509728269, inter_leg: 1.0028956259470956, stance_knee: 1.0568860600405683, swing_knee: 1.0358407147117474, stance_ankle: 0.9540646056738903, swing_ankle: 0.8799218291243188, hip_adduction: 1.0342402985724461}
    pd_gains:
      upper_body: {kp: 36.784065489769354, kd: 1.1074198828396615}
      inter_leg: {kp: 28.129383207560977, kd: 0.3069221436255864}
      stance_knee: {kp: 39.66955727274323, kd: 1.0824446730893869}
      swing_knee: {kp: 2.5769972352482386, kd: 0.061643936035664496}
      stance_ankle: {kp: 34.32570918983307, kd: 0.4222493942149045}
      swing_ankle: {kp: 6.6524271879094865, kd: 0.3523656765951532}
      hip_adduction: {kp: 15.627620583288973, kd: 1.1363684671170706}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12918679129021043, phi_a_st: 0.09737045561119273, dphi_b: -0.16786736342252145, dphi_k_st: 0.16379915053570096, dphi_k_sw: 0.11207743377555232, dphi_a_st: 0.024720287986849422, bias: -0.2415952711198618}
      inter_leg: {phi_t_st: 0.2281390738074155, phi_il: -0.08520843514095902, phi_k_st: 0.07909864930620814, phi_k_sw: -0.10010501191993597, phi_a_st: 0.1337579516354024, dphi_il: -0.3992167058137021, bias: 0.8189013207776376}
      stance_knee: {phi_k_st: -0.030275357780166143, dphi_k_st: -0.000369077204960995, bias: 0.040458049630573194}
      swing_knee: {phi_k_sw: 0.12134274395378017, dphi_k_sw: 0.014493518937028894, bias: -0.24378892461430218}
      stance_ankle: {phi_b: 0.10489529439457274, phi_k_st: 0.010048752362233977, phi_a_st: 0.18946673189186203, phi_a_sw: 0.12419131603202865, dphi_t_st: 0.039489390482027514, dphi_il: 0.08136617635713984, dphi_k_st: -0.10719438866022649, dphi_a_st: 0.025452253459368433, dphi_a_sw: 0.035411658220734575, bias: -0.40659396684733334}
      swing_ankle: {phi_a_sw: 0.0623029644758047, dphi_a_sw: 0.18387748418962221, bias: 0.04124354051021827}
      hip_adduction: {phi_a_st: 0.06210632976335964, dphi_a_st: 0.04850907813007044, phi_roll: 0.06245941769873322, phi_yaw: -0.09699678228749181, phi_add: 0.19266662862087974, dphi_roll: 0.3724247860573766, dphi_yaw: 0.12904991573763203, dphi_add: -0.01606729871815815, bias: 0.16358298444991076}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9494170233802663, inter_leg: 1.0353871826050132, stance_knee: 1.0423444536327318, swing_knee: 1.0421907923472937, stance_ankle: 0.9616206522085999, swing_ankle: 0.8738403363290238, hip_adduction: 1.0357062055777622}
    pd_gains:
      upper_body: {kp: 36.79745933093685, kd: 1.0828535633452951}
      inter_leg: {kp: 28.16737144692231, kd: 0.30315215219372615}
      stance_knee: {kp: 39.622828955049705, kd: 1.1180084259324703}
      swing_knee: {kp: 2.595117977594632, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.366293257663315, kd: 0.4208704095486311}
      swing_ankle: {kp: 6.678186494071282, kd: 0.41253282440837663}
      hip_adduction: {kp: 15.616315209324902, kd: 1.174143405164928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12521354449003289, phi_a_st: 0.05502100334848845, dphi_b: -0.17850187551924043, dphi_k_st: 0.16303270073893988, dphi_k_sw: 0.0745607968293111, dphi_a_st: 0.003973611477237541, bias: -0.2673499868021968}
      inter_leg: {phi_t_st: 0.2073555372585922, phi_il: -0.0888961084958873, phi_k_st: 0.06198229565479485, phi_k_sw: -0.0929793876005682, phi_a_st: 0.1442670986386525, dphi_il: -0.43592121278373835, bias: 0.7843163176784259}
      stance_knee: {phi_k_st: -0.058847703513076756, dphi_k_st: -0.021792064369476064, bias: 0.022495142949961616}
      swing_knee: {phi_k_sw: 0.1316629924370908, dphi_k_sw: 0.002934340214277383, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.09651615277921059, phi_k_st: 0.005373707599084452, phi_a_st: 0.1712549160044136, phi_a_sw: 0.11880849332810657, dphi_t_st: 0.025355074167118033, dphi_il: 0.09796428303312515, dphi_k_st: -0.10657259806930754, dphi_a_st: 0.042619271040109416, dphi_a_sw: 0.01722324910754952, bias: -0.410515990495058}
      swing_ankle: {phi_a_sw: 0.01666675483762191, dphi_a_sw: 0.18422725653168665, bias: 0.0444942150678072}
      hip_adduction: {phi_a_st: 0.03160903306872324, dphi_a_st: 0.03631950071389586, phi_roll: 0.04729882197599752, phi_yaw: -0.09803904839215985, phi_add: 0.17491666694744384, dphi_roll: 0.38661605649862646, dphi_yaw: 0.0865610980471297, dphi_add: -0.02813243194353545, bias: 0.1410643896151056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9434298633354351, inter_leg: 1.0392864571214935, stance_knee: 1.0226850334876305, swing_knee: 1.091865178451935, stance_ankle: 0.9621654774813676, swing_ankle: 0.9128469657786914, hip_adduction: 1.0381454151474032}
    pd_gains:
      upper_body: {kp: 36.76131963321067, kd: 1.0807723214168186}
      inter_leg: {kp: 28.17290299398917, kd: 0.2695163535475094}
      stance_knee: {kp: 39.62510241694823, kd: 1.1095973021452998}
      swing_knee: {kp: 2.5836570748655934, kd: 0.04747811280123276}
      stance_ankle: {kp: 34.347314567459385, kd: 0.430658780591206}
      swing_ankle: {kp: 6.683376557880214, kd: 0.34786395524772107}
      hip_adduction: {kp: 15.628487987435305, kd: 1.1520995823458735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12684753955136432, phi_a_st: 0.07072358007468277, dphi_b: -0.17386724839051992, dphi_k_st: 0.1716929433882743, dphi_k_sw: 0.06321894800281048, dphi_a_st: 0.033839421944170014, bias: -0.2636767701084338}
      inter_leg: {phi_t_st: 0.21904208896782892, phi_il: -0.07290516238291728, phi_k_st: 0.07533173937245913, phi_k_sw: -0.08775540150903165, phi_a_st: 0.14813374044569785, dphi_il: -0.42988106357116956, bias: 0.7990532289653952}
      stance_knee: {phi_k_st: -0.04799823855563873, dphi_k_st: -0.036452717337924476, bias: 0.03169553729013207}
      swing_knee: {phi_k_sw: 0.13927598838823854, dphi_k_sw: -0.018313914824030303, bias: -0.2487112562661797}
      stance_ankle: {phi_b: 0.07433446274710279, phi_k_st: -0.009627949491807185, phi_a_st: 0.17721672896306243, phi_a_sw: 0.15081134068936883, dphi_t_st: 0.025547146551860737, dphi_il: 0.07496028355288141, dphi_k_st: -0.12026397734742497, dphi_a_st: 0.03596423149896634, dphi_a_sw: 0.043342577552845464, bias: -0.4090471960293345}
      swing_ankle: {phi_a_sw: 0.07191193185662356, dphi_a_sw: 0.1957019710640827, bias: 0.028461373492782854}
      hip_adduction: {phi_a_st: 0.07324213170766884, dphi_a_st: 0.07496500380592164, phi_roll: 0.06183279300573208, phi_yaw: -0.06594970858750093, phi_add: 0.15054403502047653, dphi_roll: 0.34966472810724375, dphi_yaw: 0.08470195936103683, dphi_add: -0.019805040970543263, bias: 0.17105280137861714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493024802272694, inter_leg: 1.0007231956338574, stance_knee: 1.021400039620192, swing_knee: 1.0421907923472937, stance_ankle: 0.976207484529863, swing_ankle: 0.878581873607132, hip_adduction: 1.0398663073859817}
    pd_gains:
      upper_body: {kp: 36.75223160613689, kd: 1.0828535633452951}
      inter_leg: {kp: 28.143076787936845, kd: 0.3313405081770258}
      stance_knee: {kp: 39.62693768218015, kd: 1.1226414537539289}
      swing_knee: {kp: 2.538467391930322, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.346930426407546, kd: 0.4367185355067829}
      swing_ankle: {kp: 6.678186494071282, kd: 0.37365134930321503}
      hip_adduction: {kp: 15.626632152956825, kd: 1.1337130368388295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13686972385821852, phi_a_st: 0.08470207656322411, dphi_b: -0.17850187551924043, dphi_k_st: 0.14136810748702128, dphi_k_sw: 0.059526690173916194, dphi_a_st: 0.03597545982531829, bias: -0.2707530783498634}
      inter_leg: {phi_t_st: 0.20042836332333464, phi_il: -0.04899405604916181, phi_k_st: 0.07732782185693296, phi_k_sw: -0.0929793876005682, phi_a_st: 0.1442670986386525, dphi_il: -0.40217688333489643, bias: 0.8026660869492203}
      stance_knee: {phi_k_st: -0.06343954633102518, dphi_k_st: -0.04581857666290762, bias: 0.034277083432644774}
      swing_knee: {phi_k_sw: 0.14653611454425292, dphi_k_sw: 0.017009669091146103, bias: -0.2230480214032382}
      stance_ankle: {phi_b: 0.08750186904766132, phi_k_st: -0.0028221203384551884, phi_a_st: 0.1599658463998824, phi_a_sw: 0.1446558015752585, dphi_t_st: 0.03713674129418235, dphi_il: 0.06910627245512627, dphi_k_st: -0.08546091616116129, dphi_a_st: 0.017009850762321713, dphi_a_sw: 0.04115334761161988, bias: -0.40529328614339627}
      swing_ankle: {phi_a_sw: 0.0318039546642746, dphi_a_sw: 0.1938914260893977, bias: 0.03175999729374204}
      hip_adduction: {phi_a_st: 0.051784741350110325, dphi_a_st: 0.041698346230508554, phi_roll: 0.07072536762786709, phi_yaw: -0.07670872975375728, phi_add: 0.17502922017919892, dphi_roll: 0.41232369117183876, dphi_yaw: 0.08866475171183177, dphi_add: -0.038230099594476305, bias: 0.15834556956337956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9919832817878075, inter_leg: 1.0614562359650928, stance_knee: 1.0263225938701226, swing_knee: 1.0523632294806757, stance_ankle: 0.9846498877368459, swing_ankle: 0.8852703094407609, hip_adduction: 1.0436308695771372}
    pd_gains:
      upper_body: {kp: 36.75063951004672, kd: 1.0893219788997661}
      inter_leg: {kp: 28.114043899980185, kd: 0.3371468896810287}
      stance_knee: {kp: 39.60949526440686, kd: 1.1162072681392212}
      swing_knee: {kp: 2.6012611770752656, kd: 0.051356269250642725}
      stance_ankle: {kp: 34.35767043122454, kd: 0.4529753282662923}
      swing_ankle: {kp: 6.631526764331698, kd: 0.34991608665007484}
      hip_adduction: {kp: 15.62529992705533, kd: 1.1270341589677508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13117067875531108, phi_a_st: 0.06557068405956096, dphi_b: -0.1742865190799446, dphi_k_st: 0.17767793611928678, dphi_k_sw: 0.07884154214217803, dphi_a_st: 0.005661935120506631, bias: -0.27344315210115006}
      inter_leg: {phi_t_st: 0.2232492427340852, phi_il: -0.08714234706559658, phi_k_st: 0.08851815410212996, phi_k_sw: -0.12232517779055063, phi_a_st: 0.14581810813124746, dphi_il: -0.382289155011156, bias: 0.7769626231320106}
      stance_knee: {phi_k_st: -0.04498480042947243, dphi_k_st: -0.008913591812738242, bias: 0.036410250366844955}
      swing_knee: {phi_k_sw: 0.11248059285846876, dphi_k_sw: -0.04850313120620174, bias: -0.1861305172588647}
      stance_ankle: {phi_b: 0.1112826290310434, phi_k_st: 0.012821321629708417, phi_a_st: 0.16916861962901375, phi_a_sw: 0.1443021213974539, dphi_t_st: 0.07029936750134605, dphi_il: 0.10004154145463712, dphi_k_st: -0.09985129567105684, dphi_a_st: 0.02562383688996624, dphi_a_sw: 0.020894442879659886, bias: -0.40325103938777035}
      swing_ankle: {phi_a_sw: 0.07625264660591628, dphi_a_sw: 0.17954203570255683, bias: 0.03500991337161887}
      hip_adduction: {phi_a_st: 0.02965760334652089, dphi_a_st: 0.0523577840147647, phi_roll: 0.05468762261131008, phi_yaw: -0.07544455410666272, phi_add: 0.17841229529394265, dphi_roll: 0.35381976032650736, dphi_yaw: 0.07873616160152627, dphi_add: 0.0054144113173001255, bias: 0.15847496224593816}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546174438320739, inter_leg: 1.0310384725505086, stance_knee: 1.0488532220193536, swing_knee: 1.0608156408626863, stance_ankle: 0.9862347756671939, swing_ankle: 0.8789185217868648, hip_adduction: 1.0284651368403157}
    pd_gains:
      upper_body: {kp: 36.79916577474094, kd: 1.0884286293078855}
      inter_leg: {kp: 28.14552535666633, kd: 0.2992021785212894}
      stance_knee: {kp: 39.62730929566229, kd: 1.07496985996563}
      swing_knee: {kp: 2.601946360462292, kd: 0.0502219457496414}
      stance_ankle: {kp: 34.362304074085785, kd: 0.42105657058181817}
      swing_ankle: {kp: 6.6217951442386696, kd: 0.4026605612192281}
      hip_adduction: {kp: 15.615649973453516, kd: 1.1829044638566026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12382179158750573, phi_a_st: 0.05775085489390749, dphi_b: -0.1673602604998356, dphi_k_st: 0.16715860705105903, dphi_k_sw: 0.07346013503127746, dphi_a_st: 0.031173320929513693, bias: -0.24910637854582787}
      inter_leg: {phi_t_st: 0.26441294565841045, phi_il: -0.0494999163710075, phi_k_st: 0.06424485538389783, phi_k_sw: -0.1061688780989944, phi_a_st: 0.1628114812567465, dphi_il: -0.43928339703198954, bias: 0.8078312747433732}
      stance_knee: {phi_k_st: -0.05972862863697699, dphi_k_st: -0.0185102071780089, bias: 0.027370491993348137}
      swing_knee: {phi_k_sw: 0.10742844764628809, dphi_k_sw: 0.011355429909309451, bias: -0.1898399104215288}
      stance_ankle: {phi_b: 0.10295973544818054, phi_k_st: 0.006143591971692869, phi_a_st: 0.17022123906991132, phi_a_sw: 0.11046945723284377, dphi_t_st: 0.048761071714275114, dphi_il: 0.08411682435022654, dphi_k_st: -0.10745533003906843, dphi_a_st: 0.03414263099404926, dphi_a_sw: 0.018012312051295113, bias: -0.40887910290312207}
      swing_ankle: {phi_a_sw: 0.05193160682885592, dphi_a_sw: 0.17983694693655528, bias: 0.04829924380269728}
      hip_adduction: {phi_a_st: 0.0518639067438952, dphi_a_st: 0.03611618059649748, phi_roll: 0.05777701856626076, phi_yaw: -0.10555003521381211, phi_add: 0.16638280579562092, dphi_roll: 0.33832134469921504, dphi_yaw: 0.12260813162889739, dphi_add: -0.028030495408901294, bias: 0.13961876636450268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9589750868482106, inter_leg: 1.037235415381575, stance_knee: 1.027341166752299, swing_knee: 1.0928237731981854, stance_ankle: 1.0095437828943217, swing_ankle: 0.8911949688978631, hip_adduction: 1.0240621507073255}
    pd_gains:
      upper_body: {kp: 36.75034468936249, kd: 1.0895704319124773}
      inter_leg: {kp: 28.086495392567183, kd: 0.26633811364716564}
      stance_knee: {kp: 39.63067910556409, kd: 1.084997405815185}
      swing_knee: {kp: 2.5843806903289677, kd: 0.04334082492291268}
      stance_ankle: {kp: 34.3426797997413, kd: 0.4212526814481233}
      swing_ankle: {kp: 6.663718842827632, kd: 0.41335440915621907}
      hip_adduction: {kp: 15.610893447618635, kd: 1.1213783671164976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12001257058500905, phi_a_st: 0.07038717431848361, dphi_b: -0.17817381607347513, dphi_k_st: 0.13905547682471384, dphi_k_sw: 0.08712415079502796, dphi_a_st: 0.032051329509787396, bias: -0.25203543646716137}
      inter_leg: {phi_t_st: 0.19570371916438845, phi_il: -0.06821436251717225, phi_k_st: 0.06973661562268883, phi_k_sw: -0.10885100974786205, phi_a_st: 0.13449731587220898, dphi_il: -0.41898771910356575, bias: 0.775750576529299}
      stance_knee: {phi_k_st: -0.04468037914053743, dphi_k_st: -0.0406874437829194, bias: 0.04300373240333838}
      swing_knee: {phi_k_sw: 0.14225623693638836, dphi_k_sw: -0.007855455626933645, bias: -0.22502082608160973}
      stance_ankle: {phi_b: 0.08288708984371357, phi_k_st: 0.0003074167235817913, phi_a_st: 0.16725500481094246, phi_a_sw: 0.12313575080311487, dphi_t_st: 0.06230593116494089, dphi_il: 0.09478098643051945, dphi_k_st: -0.09894366649371729, dphi_a_st: 0.015507556031766121, dphi_a_sw: 0.016630893267237944, bias: -0.39949745710721385}
      swing_ankle: {phi_a_sw: 0.03795270250975917, dphi_a_sw: 0.16567377256690735, bias: 0.02307260445807452}
      hip_adduction: {phi_a_st: 0.06855273537444734, dphi_a_st: 0.05254787632638575, phi_roll: 0.03113479288294399, phi_yaw: -0.10864544334859313, phi_add: 0.15555535816107185, dphi_roll: 0.3492765711258203, dphi_yaw: 0.08959818368355132, dphi_add: 0.008559214371179121, bias: 0.18036492235716217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917740753683846, inter_leg: 1.0640295917792713, stance_knee: 1.036934332952095, swing_knee: 1.054183229102518, stance_ankle: 0.9972307968892876, swing_ankle: 0.8664517638874243, hip_adduction: 1.0371763683108024}
    pd_gains:
      upper_body: {kp: 36.7719880170425, kd: 1.0888073998210863}
      inter_leg: {kp: 28.1541145991692, kd: 0.3099025743127251}
      stance_knee: {kp: 39.59410334080805, kd: 1.1074384085142737}
      swing_knee: {kp: 2.592260705960628, kd: 0.04863289548372906}
      stance_ankle: {kp: 34.336622653462946, kd: 0.4328443841479141}
      swing_ankle: {kp: 6.621157840132071, kd: 0.34514691806478}
      hip_adduction: {kp: 15.608751278360861, kd: 1.1071192527859564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12480169880191837, phi_a_st: 0.07014178656725384, dphi_b: -0.14379483492166847, dphi_k_st: 0.16555772696612633, dphi_k_sw: 0.09852515709903019, dphi_a_st: 0.042155822549764556, bias: -0.2707732474383974}
      inter_leg: {phi_t_st: 0.2590681849432491, phi_il: -0.04129125847172419, phi_k_st: 0.07140007885258486, phi_k_sw: -0.13286454071550888, phi_a_st: 0.1579525610971471, dphi_il: -0.4092672797916572, bias: 0.8038479482645231}
      stance_knee: {phi_k_st: -0.02748691346313236, dphi_k_st: -0.013344671696472972, bias: 0.012769429556965528}
      swing_knee: {phi_k_sw: 0.13104801765136942, dphi_k_sw: 0.009553571273472722, bias: -0.1834993237913395}
      stance_ankle: {phi_b: 0.10677477561750104, phi_k_st: 0.02051984728911669, phi_a_st: 0.19530146049798774, phi_a_sw: 0.1436816020911523, dphi_t_st: 0.06393660739651598, dphi_il: 0.09840363542708015, dphi_k_st: -0.08714398245078996, dphi_a_st: 0.020169311010648977, dphi_a_sw: 0.029819369724048923, bias: -0.39232649767068895}
      swing_ankle: {phi_a_sw: 0.07964440438359442, dphi_a_sw: 0.15170374193681005, bias: 0.03354366208697098}
      hip_adduction: {phi_a_st: 0.1017281824498338, dphi_a_st: 0.03003661369071894, phi_roll: 0.06599749361823141, phi_yaw: -0.08856760706427494, phi_add: 0.15870518576553996, dphi_roll: 0.40704980706765187, dphi_yaw: 0.1244544341288099, dphi_add: -0.016121154192842428, bias: 0.16550543248345614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432917400458106, inter_leg: 1.0051551837132147, stance_knee: 1.0329285703154671, swing_knee: 1.0436290307931098, stance_ankle: 1.0078574907266686, swing_ankle: 0.8787932804910155, hip_adduction: 1.037601716921582}
    pd_gains:
      upper_body: {kp: 36.75359387757437, kd: 1.0899909280153384}
      inter_leg: {kp: 28.153008309844477, kd: 0.34259230794154943}
      stance_knee: {kp: 39.62783375479138, kd: 1.1260780850778096}
      swing_knee: {kp: 2.5397790102167965, kd: 0.06594742257781944}
      stance_ankle: {kp: 34.33089916754735, kd: 0.4143319762376053}
      swing_ankle: {kp: 6.676547205393314, kd: 0.3760870988949129}
      hip_adduction: {kp: 15.613886834356608, kd: 1.1310508212866561}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1393224209262299, phi_a_st: 0.07116707617946413, dphi_b: -0.17849611032511103, dphi_k_st: 0.15176879343742486, dphi_k_sw: 0.055490741076277016, dphi_a_st: 0.02518342885033299, bias: -0.26970146629682257}
      inter_leg: {phi_t_st: 0.2205288963418943, phi_il: -0.0884334197760706, phi_k_st: 0.0529843263203148, phi_k_sw: -0.0923171435746625, phi_a_st: 0.14276910732846768, dphi_il: -0.40035029344626244, bias: 0.7839204682268174}
      stance_knee: {phi_k_st: -0.0723505569500923, dphi_k_st: -0.01622493539832261, bias: 0.0329813158984428}
      swing_knee: {phi_k_sw: 0.07784234077676791, dphi_k_sw: -0.03365418112266626, bias: -0.23851154072415798}
      stance_ankle: {phi_b: 0.0888124798912972, phi_k_st: -0.009246704682609354, phi_a_st: 0.16163476897665846, phi_a_sw: 0.15133357959692603, dphi_t_st: 0.03732732677494229, dphi_il: 0.07073110422682798, dphi_k_st: -0.09262245761717167, dphi_a_st: 0.018050878494314637, dphi_a_sw: 0.045561953366119026, bias: -0.4092288357279292}
      swing_ankle: {phi_a_sw: 0.06313117288643229, dphi_a_sw: 0.19463761489529616, bias: 0.02921285093768384}
      hip_adduction: {phi_a_st: 0.03415337426165275, dphi_a_st: 0.04717056906183415, phi_roll: 0.07433757376367807, phi_yaw: -0.07358814792602118, phi_add: 0.17631699319834693, dphi_roll: 0.415127665236934, dphi_yaw: 0.066929348732369, dphi_add: -0.046149004663578366, bias: 0.16860886455775298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9545978722911923, inter_leg: 1.0499259644846424, stance_knee: 1.037724580036325, swing_knee: 1.0496821541930328, stance_ankle: 1.007606854120372, swing_ankle: 0.9139420112567532, hip_adduction: 1.028168618571204}
    pd_gains:
      upper_body: {kp: 36.801479059787944, kd: 1.0784887937659595}
      inter_leg: {kp: 28.146883046953754, kd: 0.3329751828005364}
      stance_knee: {kp: 39.59484546698047, kd: 1.1206998731253468}
      swing_knee: {kp: 2.5879000332242037, kd: 0.0591395317364781}
      stance_ankle: {kp: 34.31962271227942, kd: 0.4055092885215435}
      swing_ankle: {kp: 6.616453594065309, kd: 0.3949796896837787}
      hip_adduction: {kp: 15.62371933699416, kd: 1.1404508257062658}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13122920821498676, phi_a_st: 0.06447591868398939, dphi_b: -0.18461824705437466, dphi_k_st: 0.13798832703621397, dphi_k_sw: 0.08164139936140181, dphi_a_st: 0.034280100109126126, bias: -0.24911855219148213}
      inter_leg: {phi_t_st: 0.2230118265152785, phi_il: -0.08891742332926149, phi_k_st: 0.05387258571427333, phi_k_sw: -0.09703945140685954, phi_a_st: 0.14876890764596762, dphi_il: -0.4021183061974451, bias: 0.7829831429302461}
      stance_knee: {phi_k_st: -0.05573172461774184, dphi_k_st: -0.011123441993157098, bias: 0.031586310079068425}
      swing_knee: {phi_k_sw: 0.06474288460917245, dphi_k_sw: 0.023569823832886316, bias: -0.2444387962909287}
      stance_ankle: {phi_b: 0.10829661210203921, phi_k_st: -0.006920562603040997, phi_a_st: 0.1730612191921058, phi_a_sw: 0.12730353652950152, dphi_t_st: 0.058268406587993773, dphi_il: 0.09799747860731377, dphi_k_st: -0.0707030273336929, dphi_a_st: 0.018552926875874218, dphi_a_sw: 0.04195118312280611, bias: -0.41275432371893844}
      swing_ankle: {phi_a_sw: 0.06481274163392847, dphi_a_sw: 0.19514918986228158, bias: 0.034581640927377186}
      hip_adduction: {phi_a_st: 0.046217017934377304, dphi_a_st: 0.04591866481577551, phi_roll: 0.06745474458403196, phi_yaw: -0.07186520999229025, phi_add: 0.17041281511625309, dphi_roll: 0.4125937212577957, dphi_yaw: 0.06982049899963053, dphi_add: -0.042636634991165906, bias: 0.1526508121508295}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9632427514593922, inter_leg: 1.0537427906477366, stance_knee: 1.0438891033634583, swing_knee: 1.0491948881318163, stance_ankle: 0.9712553228877548, swing_ankle: 0.8750283705846867, hip_adduction: 1.0565532013322276}
    pd_gains:
      upper_body: {kp: 36.74586017920001, kd: 1.0844811497692703}
      inter_leg: {kp: 28.16744378505212, kd: 0.30569124919879725}
      stance_knee: {kp: 39.653143645068575, kd: 1.128466852082275}
      swing_knee: {kp: 2.5742249850230112, kd: 0.05168718324084049}
      stance_ankle: {kp: 34.34163862447126, kd: 0.4402951529033388}
      swing_ankle: {kp: 6.657246702638218, kd: 0.4135370847120084}
      hip_adduction: {kp: 15.605447087221807, kd: 1.1382467127087692}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11015767196199396, phi_a_st: 0.06278265070428868, dphi_b: -0.16838967663819557, dphi_k_st: 0.1655757772052585, dphi_k_sw: 0.06895760994275417, dphi_a_st: 0.043328067183242884, bias: -0.27360639733645814}
      inter_leg: {phi_t_st: 0.23508428561629696, phi_il: -0.09193273905805122, phi_k_st: 0.07258376599752969, phi_k_sw: -0.0941373709536219, phi_a_st: 0.151637497933808, dphi_il: -0.40129994181873324, bias: 0.8054984371599282}
      stance_knee: {phi_k_st: -0.04838489864521368, dphi_k_st: -0.040222469209425765, bias: 0.06768934550900436}
      swing_knee: {phi_k_sw: 0.0764342438249053, dphi_k_sw: 0.026213134340544106, bias: -0.23778154955773778}
      stance_ankle: {phi_b: 0.1000155613266957, phi_k_st: -0.002152754937270304, phi_a_st: 0.1597114945024239, phi_a_sw: 0.15052292340171405, dphi_t_st: 0.06123269001785996, dphi_il: 0.06621364763385679, dphi_k_st: -0.138746791209923, dphi_a_st: 0.046845299534938614, dphi_a_sw: 0.04889499944843876, bias: -0.3911977376822983}
      swing_ankle: {phi_a_sw: 0.06648751382193939, dphi_a_sw: 0.18383261004598803, bias: 0.03588108906481042}
      hip_adduction: {phi_a_st: 0.04781917147347261, dphi_a_st: 0.024953778022436764, phi_roll: 0.05871304523370676, phi_yaw: -0.06758123388857346, phi_add: 0.17010872802557994, dphi_roll: 0.3820871611282412, dphi_yaw: 0.0641601767156335, dphi_add: -0.04812104242812842, bias: 0.1574098762215515}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9218238156654516, inter_leg: 1.0634748709264126, stance_knee: 1.043633547014023, swing_knee: 1.0667612667247703, stance_ankle: 0.9599570193655823, swing_ankle: 0.8910411965527371, hip_adduction: 1.0406358968284326}
    pd_gains:
      upper_body: {kp: 36.74440926311327, kd: 1.0955616807365016}
      inter_leg: {kp: 28.095492086823267, kd: 0.3105224532456745}
      stance_knee: {kp: 39.65978899775051, kd: 1.1126574014064672}
      swing_knee: {kp: 2.5969299251526334, kd: 0.05141674784031654}
      stance_ankle: {kp: 34.32274119856716, kd: 0.4299546798500787}
      swing_ankle: {kp: 6.655310402536105, kd: 0.42395710931412145}
      hip_adduction: {kp: 15.605770736661619, kd: 1.149565990816872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10493599965419179, phi_a_st: 0.07570027406851883, dphi_b: -0.17764660077793712, dphi_k_st: 0.1664577840394957, dphi_k_sw: 0.07964411146284975, dphi_a_st: 0.033135078771823694, bias: -0.2737437135743725}
      inter_leg: {phi_t_st: 0.22912765933679768, phi_il: -0.02032368448636894, phi_k_st: 0.09017298227994384, phi_k_sw: -0.10228862844054747, phi_a_st: 0.12546560761343245, dphi_il: -0.40271198787052276, bias: 0.7807455509659683}
      stance_knee: {phi_k_st: -0.048835108554283246, dphi_k_st: -0.03420118789329821, bias: 0.036489865784367546}
      swing_knee: {phi_k_sw: 0.16991294411612054, dphi_k_sw: 0.014617968937382132, bias: -0.1958408441033554}
      stance_ankle: {phi_b: 0.08160189398549396, phi_k_st: -0.0075764262831939525, phi_a_st: 0.14993266622709453, phi_a_sw: 0.13615963749520782, dphi_t_st: 0.046544482691969195, dphi_il: 0.08819341381722115, dphi_k_st: -0.12509833743201396, dphi_a_st: 0.024908855172065984, dphi_a_sw: 0.015310965742172708, bias: -0.42052285437957104}
      swing_ankle: {phi_a_sw: 0.04309713117323082, dphi_a_sw: 0.1850135516134696, bias: 0.042539628204278764}
      hip_adduction: {phi_a_st: 0.0896654229892352, dphi_a_st: 0.03294946733172628, phi_roll: 0.06512566179963576, phi_yaw: -0.10182121777974672, phi_add: 0.16841850162019223, dphi_roll: 0.3656822744329598, dphi_yaw: 0.0782709082201794, dphi_add: -0.00748277650921828, bias: 0.1746854198989358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9541384973335009, inter_leg: 1.0182515798247653, stance_knee: 1.0259721310241052, swing_knee: 1.0457126953697014, stance_ankle: 0.9614176188492508, swing_ankle: 0.8825674316959066, hip_adduction: 1.0285469176861908}
    pd_gains:
      upper_body: {kp: 36.75323768943505, kd: 1.123235864479792}
      inter_leg: {kp: 28.147895184047172, kd: 0.3030844618741861}
      stance_knee: {kp: 39.6165274275633, kd: 1.1001359666764097}
      swing_knee: {kp: 2.5862191528093557, kd: 0.054260345222959826}
      stance_ankle: {kp: 34.343603376425314, kd: 0.42843202899384253}
      swing_ankle: {kp: 6.678765941967607, kd: 0.4089588881461065}
      hip_adduction: {kp: 15.635569148516648, kd: 1.1243671785155849}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1311433684838109, phi_a_st: 0.08578825877550028, dphi_b: -0.15843615869243569, dphi_k_st: 0.15514578899164294, dphi_k_sw: 0.09016709843255341, dphi_a_st: 0.028921043336080927, bias: -0.2656641228827313}
      inter_leg: {phi_t_st: 0.23396451293795678, phi_il: -0.05215244816693696, phi_k_st: 0.05179279172288617, phi_k_sw: -0.10588488734824371, phi_a_st: 0.11991157404720139, dphi_il: -0.4247351521757918, bias: 0.7925873311722471}
      stance_knee: {phi_k_st: -0.016617724150149886, dphi_k_st: -0.024749980726344243, bias: 0.050089123197414126}
      swing_knee: {phi_k_sw: 0.14942750021477852, dphi_k_sw: 0.015376486479706637, bias: -0.18121312609665335}
      stance_ankle: {phi_b: 0.10381565897299085, phi_k_st: -0.0037615502791988613, phi_a_st: 0.1378164784403476, phi_a_sw: 0.13366342302242507, dphi_t_st: 0.02987124844165823, dphi_il: 0.0827735637721163, dphi_k_st: -0.07868347010764276, dphi_a_st: 0.0426249034543122, dphi_a_sw: 0.02202383395402629, bias: -0.4095388552119495}
      swing_ankle: {phi_a_sw: 0.05798522716003645, dphi_a_sw: 0.20681250935390438, bias: 0.046359076171910506}
      hip_adduction: {phi_a_st: 0.05980375126246251, dphi_a_st: 0.04123887243704033, phi_roll: 0.04726002632800342, phi_yaw: -0.10832124506219917, phi_add: 0.17640122605404107, dphi_roll: 0.37939187899166776, dphi_yaw: 0.08816028798361218, dphi_add: -0.03287649172793896, bias: 0.16113451964809927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9173121154866226, inter_leg: 1.0292088162542192, stance_knee: 1.0151987107874767, swing_knee: 1.052473281230942, stance_ankle: 0.9784958641469086, swing_ankle: 0.8920886845956402, hip_adduction: 1.0582245450082175}
    pd_gains:
      upper_body: {kp: 36.776279076885196, kd: 1.0715064485646943}
      inter_leg: {kp: 28.098107378007978, kd: 0.2582263429018221}
      stance_knee: {kp: 39.60066466057829, kd: 1.0878415533065406}
      swing_knee: {kp: 2.5414603301257923, kd: 0.06765482630467748}
      stance_ankle: {kp: 34.33974116810418, kd: 0.44577235919457325}
      swing_ankle: {kp: 6.665980392813549, kd: 0.3442894824223849}
      hip_adduction: {kp: 15.596668279202282, kd: 1.1270271518973014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13795109706805028, phi_a_st: 0.050737430595396385, dphi_b: -0.16576804645879617, dphi_k_st: 0.17203977015670255, dphi_k_sw: 0.08556618669563718, dphi_a_st: 0.017521542683871162, bias: -0.25521901879493053}
      inter_leg: {phi_t_st: 0.1952056897270538, phi_il: -0.0720199694252998, phi_k_st: 0.0803815603220524, phi_k_sw: -0.1296725021929818, phi_a_st: 0.1306845228393535, dphi_il: -0.4150136156451959, bias: 0.7960175714054358}
      stance_knee: {phi_k_st: -0.020867174750622927, dphi_k_st: 0.0033318981569697157, bias: 0.039946725424071565}
      swing_knee: {phi_k_sw: 0.114704775211505, dphi_k_sw: 0.02238840167619243, bias: -0.24062590768161368}
      stance_ankle: {phi_b: 0.09388832930419312, phi_k_st: -0.007371653189093086, phi_a_st: 0.16887660338943772, phi_a_sw: 0.140007078387872, dphi_t_st: 0.044846874126009094, dphi_il: 0.1005628226996129, dphi_k_st: -0.10324799413174308, dphi_a_st: 0.03923067399981358, dphi_a_sw: 0.008711049661762707, bias: -0.39919445193085373}
      swing_ankle: {phi_a_sw: 0.05795576094699262, dphi_a_sw: 0.17759808287956347, bias: 0.037221286563497824}
      hip_adduction: {phi_a_st: 0.00392995571879136, dphi_a_st: 0.052237486936628365, phi_roll: 0.03450066207145085, phi_yaw: -0.09122731909051451, phi_add: 0.1803735488475132, dphi_roll: 0.38072521628204625, dphi_yaw: 0.10343745919512609, dphi_add: -0.02949875760646607, bias: 0.16228738677259447}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443053121229031, inter_leg: 1.0495457969515751, stance_knee: 1.0628010579479545, swing_knee: 1.0461638026005002, stance_ankle: 0.9838138888840692, swing_ankle: 0.8700523842048988, hip_adduction: 1.0369405703876027}
    pd_gains:
      upper_body: {kp: 36.78121240789424, kd: 1.0963807039818423}
      inter_leg: {kp: 28.14211916310346, kd: 0.30078795916988}
      stance_knee: {kp: 39.5996096607625, kd: 1.0998481533000088}
      swing_knee: {kp: 2.5869900904818053, kd: 0.05487128446369118}
      stance_ankle: {kp: 34.355250417649, kd: 0.43456774471403964}
      swing_ankle: {kp: 6.6533277832467626, kd: 0.34215554035664203}
      hip_adduction: {kp: 15.619978878750812, kd: 1.1321427052158304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12574421368122962, phi_a_st: 0.0768719628176404, dphi_b: -0.16939768218740306, dphi_k_st: 0.1556928383264732, dphi_k_sw: 0.062163041599865056, dphi_a_st: 0.024628482834576495, bias: -0.26349972650831727}
      inter_leg: {phi_t_st: 0.24836983200344692, phi_il: -0.09470582194022874, phi_k_st: 0.07604409233269539, phi_k_sw: -0.10514036021861876, phi_a_st: 0.13180247362738098, dphi_il: -0.4090755142847491, bias: 0.8038988304803044}
      stance_knee: {phi_k_st: -0.01026692818573621, dphi_k_st: -0.050807345708897424, bias: 0.036204075120378654}
      swing_knee: {phi_k_sw: 0.12351827654607048, dphi_k_sw: 0.026696038768171754, bias: -0.1847346654801753}
      stance_ankle: {phi_b: 0.10233789198063224, phi_k_st: 0.0032405309372890235, phi_a_st: 0.14840822075205426, phi_a_sw: 0.13238034327255382, dphi_t_st: 0.05826937963133176, dphi_il: 0.07870580707159378, dphi_k_st: -0.10889115272164396, dphi_a_st: 0.01770722240487033, dphi_a_sw: 0.03995268735620457, bias: -0.4008249131769}
      swing_ankle: {phi_a_sw: 0.06428582882206181, dphi_a_sw: 0.19391593896279594, bias: 0.03227076790981229}
      hip_adduction: {phi_a_st: 0.0689215627613257, dphi_a_st: 0.039644759121746, phi_roll: 0.057369412104846695, phi_yaw: -0.09693706644127288, phi_add: 0.17260191532349126, dphi_roll: 0.3480081412953176, dphi_yaw: 0.071070343627843, dphi_add: -0.04225360033226727, bias: 0.16965530473161344}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9297029118296385, inter_leg: 1.0254659663770465, stance_knee: 1.0301309286299558, swing_knee: 1.0555841086864386, stance_ankle: 0.998233863818741, swing_ankle: 0.9307893636635305, hip_adduction: 1.0443207356123123}
    pd_gains:
      upper_body: {kp: 36.78477289660908, kd: 1.10287080720528}
      inter_leg: {kp: 28.132534399586145, kd: 0.32846565585505516}
      stance_knee: {kp: 39.6057660331025, kd: 1.1167539146508672}
      swing_knee: {kp: 2.588554453640636, kd: 0.047888733081267836}
      stance_ankle: {kp: 34.33985612160655, kd: 0.43583914992469464}
      swing_ankle: {kp: 6.656378877140183, kd: 0.3946758414026961}
      hip_adduction: {kp: 15.618001827840773, kd: 1.1320729094867128}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12712911335961977, phi_a_st: 0.07646983023652718, dphi_b: -0.1694801123856661, dphi_k_st: 0.1761348685551823, dphi_k_sw: 0.08677125521327528, dphi_a_st: 0.04585434940390555, bias: -0.2754557941628925}
      inter_leg: {phi_t_st: 0.19004810679742934, phi_il: -0.08692346665884546, phi_k_st: 0.09697537802527662, phi_k_sw: -0.1209837544558291, phi_a_st: 0.1360534381948422, dphi_il: -0.41065279176408775, bias: 0.7687073694976125}
      stance_knee: {phi_k_st: -0.05312498631022659, dphi_k_st: -0.008639646941115851, bias: 0.05030543740834703}
      swing_knee: {phi_k_sw: 0.15971833681920766, dphi_k_sw: -0.0484496037400089, bias: -0.23066772552622106}
      stance_ankle: {phi_b: 0.09070158125647697, phi_k_st: 0.002756117502053833, phi_a_st: 0.17883076475653376, phi_a_sw: 0.14147125393961973, dphi_t_st: 0.07101708793317017, dphi_il: 0.08965217821264537, dphi_k_st: -0.11239551446963442, dphi_a_st: 0.01155297082876049, dphi_a_sw: 0.019476861647232474, bias: -0.4027032948476385}
      swing_ankle: {phi_a_sw: 0.03860953247524952, dphi_a_sw: 0.17167802451125494, bias: 0.029305125843897138}
      hip_adduction: {phi_a_st: 0.035469887013127296, dphi_a_st: 0.05438426775017509, phi_roll: 0.038992470985414904, phi_yaw: -0.07266685064634079, phi_add: 0.17345468752256013, dphi_roll: 0.3413734770973226, dphi_yaw: 0.07542666673177523, dphi_add: -0.05395965627552744, bias: 0.14554458300867107}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9751604830803272, inter_leg: 1.0352725201065447, stance_knee: 1.027146093749698, swing_knee: 1.0509661756635695, stance_ankle: 0.9905733239771587, swing_ankle: 0.9355800756018695, hip_adduction: 1.0362234449110548}
    pd_gains:
      upper_body: {kp: 36.73889591365086, kd: 1.0842316784635584}
      inter_leg: {kp: 28.08107499287008, kd: 0.2655446482302758}
      stance_knee: {kp: 39.61685770160078, kd: 1.0898667623880212}
      swing_knee: {kp: 2.5936644316779516, kd: 0.048902689085509446}
      stance_ankle: {kp: 34.35004274320027, kd: 0.43906658677587035}
      swing_ankle: {kp: 6.6577354838837985, kd: 0.3381649572357648}
      hip_adduction: {kp: 15.621353587008715, kd: 1.142795045308969}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13374793146956487, phi_a_st: 0.07250751472585915, dphi_b: -0.16559434582454693, dphi_k_st: 0.1643292347844891, dphi_k_sw: 0.09203692959070951, dphi_a_st: 0.02461437090526327, bias: -0.2693263777658756}
      inter_leg: {phi_t_st: 0.2162505752046595, phi_il: -0.06208662521679817, phi_k_st: 0.08934467477098178, phi_k_sw: -0.12982020103718903, phi_a_st: 0.13528987516152635, dphi_il: -0.3823789234070334, bias: 0.8058593508419624}
      stance_knee: {phi_k_st: -0.03673060856130032, dphi_k_st: -0.040598891510372104, bias: 0.03829829840440909}
      swing_knee: {phi_k_sw: 0.10457434564196672, dphi_k_sw: 0.014555502474276736, bias: -0.18319678122673208}
      stance_ankle: {phi_b: 0.10762002538943422, phi_k_st: -0.006133653968194239, phi_a_st: 0.16284363164488572, phi_a_sw: 0.15198302214858853, dphi_t_st: 0.06405348700583283, dphi_il: 0.07887977484253118, dphi_k_st: -0.11372075347250045, dphi_a_st: 0.014198862943543077, dphi_a_sw: 0.0031032953540084908, bias: -0.4143965962817982}
      swing_ankle: {phi_a_sw: 0.04741170537624268, dphi_a_sw: 0.16513625330413564, bias: 0.033114208519104814}
      hip_adduction: {phi_a_st: 0.07335312607477659, dphi_a_st: 0.05963751281771315, phi_roll: 0.029252926078762523, phi_yaw: -0.08803723521634357, phi_add: 0.18088450737191006, dphi_roll: 0.34628978853223186, dphi_yaw: 0.07579507897192256, dphi_add: -0.03878005287258755, bias: 0.16999017213630213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9801480352121205, inter_leg: 1.0649018601322517, stance_knee: 1.0270761788656069, swing_knee: 1.0477898311888687, stance_ankle: 0.9773196419084837, swing_ankle: 0.9310345204717555, hip_adduction: 1.051617599867498}
    pd_gains:
      upper_body: {kp: 36.76244019562795, kd: 1.0850476761195873}
      inter_leg: {kp: 28.142031322453366, kd: 0.32427005607011367}
      stance_knee: {kp: 39.61354240211965, kd: 1.1171465465291368}
      swing_knee: {kp: 2.587533559782755, kd: 0.04883008673019719}
      stance_ankle: {kp: 34.35423831555829, kd: 0.43900512971901107}
      swing_ankle: {kp: 6.659623941941924, kd: 0.3687443535041923}
      hip_adduction: {kp: 15.62548029331398, kd: 1.1218434667112402}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12438480842246724, phi_a_st: 0.0726136311342276, dphi_b: -0.17047858652370307, dphi_k_st: 0.16783859198454262, dphi_k_sw: 0.0876833374209621, dphi_a_st: 0.01323405768254944, bias: -0.26596331660763994}
      inter_leg: {phi_t_st: 0.22013741553057786, phi_il: -0.08788550805661499, phi_k_st: 0.08367868836876848, phi_k_sw: -0.13011000221598207, phi_a_st: 0.13422118869028388, dphi_il: -0.38139101710739903, bias: 0.7841932082306468}
      stance_knee: {phi_k_st: -0.05233906385096255, dphi_k_st: 0.0027643154278548954, bias: 0.036538473925999425}
      swing_knee: {phi_k_sw: 0.10220426306106636, dphi_k_sw: -0.04540632380855312, bias: -0.1846642353423425}
      stance_ankle: {phi_b: 0.10343830837949419, phi_k_st: -0.010659635844396966, phi_a_st: 0.17644337886680891, phi_a_sw: 0.1461593076081602, dphi_t_st: 0.05488817877606168, dphi_il: 0.08404773155156645, dphi_k_st: -0.09932064550071266, dphi_a_st: 0.014625238141643465, dphi_a_sw: 0.03070100333323849, bias: -0.403595328476916}
      swing_ankle: {phi_a_sw: 0.040558447327171405, dphi_a_sw: 0.17544187034020936, bias: 0.029522069351296656}
      hip_adduction: {phi_a_st: 0.03337182190137016, dphi_a_st: 0.03652753260473907, phi_roll: 0.05289565651734039, phi_yaw: -0.08295338622504692, phi_add: 0.18054413183962523, dphi_roll: 0.34857054909042456, dphi_yaw: 0.0756185905564582, dphi_add: -0.038993429081631295, bias: 0.16936112054418495}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9871001922923437, inter_leg: 1.0628184930194557, stance_knee: 1.0106513028682602, swing_knee: 1.0435359007023743, stance_ankle: 0.9826502219195598, swing_ankle: 0.8962621884709353, hip_adduction: 1.037431654263277}
    pd_gains:
      upper_body: {kp: 36.76081759324953, kd: 1.0893616870337586}
      inter_leg: {kp: 28.098194714814877, kd: 0.2570768690971525}
      stance_knee: {kp: 39.60952059033202, kd: 1.1223174128120534}
      swing_knee: {kp: 2.585203911374857, kd: 0.04055983787427883}
      stance_ankle: {kp: 34.34138816383873, kd: 0.4434472210925349}
      swing_ankle: {kp: 6.667549355352074, kd: 0.37710122050177586}
      hip_adduction: {kp: 15.622601340095583, kd: 1.1173294551017852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13847012592987792, phi_a_st: 0.04509042611939028, dphi_b: -0.16700601488594718, dphi_k_st: 0.17175950409342397, dphi_k_sw: 0.08807231983058772, dphi_a_st: 0.009009258340698448, bias: -0.26449482668030116}
      inter_leg: {phi_t_st: 0.1948588580938385, phi_il: -0.0779479446179637, phi_k_st: 0.08954874754190818, phi_k_sw: -0.11926910750860521, phi_a_st: 0.12835552358954896, dphi_il: -0.40544992434731497, bias: 0.7940872597646821}
      stance_knee: {phi_k_st: -0.05323586064362048, dphi_k_st: -0.0008147347328646957, bias: 0.04594034537584571}
      swing_knee: {phi_k_sw: 0.10857704923110605, dphi_k_sw: 0.013555565226615716, bias: -0.23379798962465928}
      stance_ankle: {phi_b: 0.08936742240634167, phi_k_st: -0.005086339966666143, phi_a_st: 0.17383444200824863, phi_a_sw: 0.13212576962805245, dphi_t_st: 0.034599696465454084, dphi_il: 0.09346346209521303, dphi_k_st: -0.10412783714723937, dphi_a_st: 0.026165977947366262, dphi_a_sw: 0.014203271242022652, bias: -0.39179459127832306}
      swing_ankle: {phi_a_sw: 0.05638787334168066, dphi_a_sw: 0.1732586076344836, bias: 0.04435331825689883}
      hip_adduction: {phi_a_st: 0.035666848822067554, dphi_a_st: 0.04721913677205552, phi_roll: 0.04109384960140495, phi_yaw: -0.06730406678723383, phi_add: 0.17455712692731787, dphi_roll: 0.34704268826315904, dphi_yaw: 0.08924069841610803, dphi_add: -0.036666705328264125, bias: 0.17041500448894026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9648710087422346, inter_leg: 1.0464674149508393, stance_knee: 1.0233201644063517, swing_knee: 1.0627637386390942, stance_ankle: 0.9745789527785593, swing_ankle: 0.913782226526245, hip_adduction: 1.038957777020985}
    pd_gains:
      upper_body: {kp: 36.76277055725012, kd: 1.0859949665253155}
      inter_leg: {kp: 28.15672636280415, kd: 0.2626448617185071}
      stance_knee: {kp: 39.595372489031995, kd: 1.1176349144103868}
      swing_knee: {kp: 2.6071491712108568, kd: 0.0505384358146433}
      stance_ankle: {kp: 34.33617596580417, kd: 0.43795126966998205}
      swing_ankle: {kp: 6.618138243779157, kd: 0.40459200246267196}
      hip_adduction: {kp: 15.624585344656749, kd: 1.1301119460245266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1405684601504943, phi_a_st: 0.08652842605245085, dphi_b: -0.1613260496170499, dphi_k_st: 0.14959754914819123, dphi_k_sw: 0.08806336973077736, dphi_a_st: 0.030227651305025936, bias: -0.26054389802619665}
      inter_leg: {phi_t_st: 0.20825468652348597, phi_il: -0.08620992055574034, phi_k_st: 0.0885249384274506, phi_k_sw: -0.09807657410886211, phi_a_st: 0.13665563264715505, dphi_il: -0.4011381107515497, bias: 0.805078397215944}
      stance_knee: {phi_k_st: -0.048974408531405715, dphi_k_st: -0.0046950083014082235, bias: 0.04441677163856555}
      swing_knee: {phi_k_sw: 0.13698263149893175, dphi_k_sw: 0.025096274834601674, bias: -0.23475204015119333}
      stance_ankle: {phi_b: 0.10578945755273342, phi_k_st: 0.010247965558507661, phi_a_st: 0.13823321580335418, phi_a_sw: 0.14995311987392704, dphi_t_st: 0.046893812289406096, dphi_il: 0.08547085095959187, dphi_k_st: -0.08093237716384043, dphi_a_st: 0.018381707703794044, dphi_a_sw: 0.020036313281475718, bias: -0.39847928517357184}
      swing_ankle: {phi_a_sw: 0.06245687115116672, dphi_a_sw: 0.19506358377991154, bias: 0.04213790539913683}
      hip_adduction: {phi_a_st: 0.06228385162565321, dphi_a_st: 0.03536371184560109, phi_roll: 0.06688354517082207, phi_yaw: -0.0524845058991912, phi_add: 0.17583731613408773, dphi_roll: 0.41061803357311666, dphi_yaw: 0.13059178056354262, dphi_add: -0.029686702808355545, bias: 0.15778094557534647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.953796394034903, inter_leg: 1.0009146321151703, stance_knee: 1.0417227041886445, swing_knee: 1.0522105196078166, stance_ankle: 0.9985930124088073, swing_ankle: 0.8750534182322889, hip_adduction: 1.0434717396015685}
    pd_gains:
      upper_body: {kp: 36.75902695569327, kd: 1.0835696708994371}
      inter_leg: {kp: 28.144961372111364, kd: 0.3344436617396967}
      stance_knee: {kp: 39.61675156705859, kd: 1.114679740006863}
      swing_knee: {kp: 2.5385007654496716, kd: 0.059133260221575695}
      stance_ankle: {kp: 34.327942347829165, kd: 0.4209990214120597}
      swing_ankle: {kp: 6.676238737283161, kd: 0.3747334551832371}
      hip_adduction: {kp: 15.612872003052152, kd: 1.133611041814137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1301342931759169, phi_a_st: 0.0779839966604577, dphi_b: -0.173368324099166, dphi_k_st: 0.14611640655363092, dphi_k_sw: 0.05644047285630192, dphi_a_st: 0.029654529125373245, bias: -0.26949815248583026}
      inter_leg: {phi_t_st: 0.22163104127537375, phi_il: -0.09174430198891961, phi_k_st: 0.047160176194031435, phi_k_sw: -0.08675743623090015, phi_a_st: 0.14324367551497497, dphi_il: -0.4068213756592858, bias: 0.7872695933392679}
      stance_knee: {phi_k_st: -0.06947559267258714, dphi_k_st: -0.004330681035462155, bias: 0.037709914099982776}
      swing_knee: {phi_k_sw: 0.06869000288353146, dphi_k_sw: -0.03414956721314015, bias: -0.2409715272020246}
      stance_ankle: {phi_b: 0.09542432841894827, phi_k_st: -0.0066327666586241864, phi_a_st: 0.1700023948965503, phi_a_sw: 0.1463521166364783, dphi_t_st: 0.043728694156100034, dphi_il: 0.06858706620510018, dphi_k_st: -0.09546087637366216, dphi_a_st: 0.013057742296141326, dphi_a_sw: 0.041970198899073156, bias: -0.4079995292642061}
      swing_ankle: {phi_a_sw: 0.06048555260666987, dphi_a_sw: 0.19579848252534066, bias: 0.034902414918940874}
      hip_adduction: {phi_a_st: 0.03536286713733485, dphi_a_st: 0.04959994674746451, phi_roll: 0.0588861536324224, phi_yaw: -0.06959252108101059, phi_add: 0.17616800013271716, dphi_roll: 0.421638842072615, dphi_yaw: 0.0683859376371493, dphi_add: -0.03869100134642011, bias: 0.17161653556340073}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9494678406717851, inter_leg: 1.0522083288400714, stance_knee: 1.009410664995661, swing_knee: 1.0696411641060053, stance_ankle: 0.9900429684925515, swing_ankle: 0.8906533596317898, hip_adduction: 1.043449652618576}
    pd_gains:
      upper_body: {kp: 36.785189665307406, kd: 1.1149754682441868}
      inter_leg: {kp: 28.136674513241104, kd: 0.31048531504835436}
      stance_knee: {kp: 39.63011333039315, kd: 1.0645463598981295}
      swing_knee: {kp: 2.5838436142888295, kd: 0.04399189455947185}
      stance_ankle: {kp: 34.355220916219196, kd: 0.43790413149778484}
      swing_ankle: {kp: 6.676906968166664, kd: 0.33557968705727664}
      hip_adduction: {kp: 15.609968796140285, kd: 1.144910725404686}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1358710973569663, phi_a_st: 0.06555247348464485, dphi_b: -0.184444839953364, dphi_k_st: 0.15677225594651215, dphi_k_sw: 0.12997845974213434, dphi_a_st: 0.033034466357475395, bias: -0.26335087703728705}
      inter_leg: {phi_t_st: 0.21157529214668977, phi_il: -0.08074965356905978, phi_k_st: 0.07075702009463013, phi_k_sw: -0.09586987953238661, phi_a_st: 0.14957606155101147, dphi_il: -0.4267400769293108, bias: 0.8107377967548398}
      stance_knee: {phi_k_st: -0.008406598612024516, dphi_k_st: -0.03787764050270173, bias: 0.0022663809274858326}
      swing_knee: {phi_k_sw: 0.12246623556411874, dphi_k_sw: 0.009927380645532221, bias: -0.1843728180008187}
      stance_ankle: {phi_b: 0.10350668095999231, phi_k_st: 0.009057201578210588, phi_a_st: 0.16340752085721522, phi_a_sw: 0.12342486205457678, dphi_t_st: 0.04399128366025959, dphi_il: 0.09370217750800473, dphi_k_st: -0.0903926499002568, dphi_a_st: 0.028649485577699876, dphi_a_sw: 0.002433820716030202, bias: -0.38837132391653334}
      swing_ankle: {phi_a_sw: 0.06445117506621968, dphi_a_sw: 0.17403501151651368, bias: 0.023224025350755555}
      hip_adduction: {phi_a_st: 0.06938945158607733, dphi_a_st: 0.031272929205854436, phi_roll: 0.03869135684374237, phi_yaw: -0.07599977859773574, phi_add: 0.16015787440799636, dphi_roll: 0.3475232118780823, dphi_yaw: 0.1447916638173325, dphi_add: -0.025430784809264095, bias: 0.1225844052665372}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9471268988034429, inter_leg: 1.0222117766387273, stance_knee: 1.015541737141259, swing_knee: 1.044430188706764, stance_ankle: 0.9850824314260431, swing_ankle: 0.9201022722447368, hip_adduction: 1.043835985341883}
    pd_gains:
      upper_body: {kp: 36.740075579582545, kd: 1.1007227465700082}
      inter_leg: {kp: 28.15123416828297, kd: 0.30102928976873894}
      stance_knee: {kp: 39.66255312540258, kd: 1.1117032105303033}
      swing_knee: {kp: 2.5866430383229777, kd: 0.054750626394884934}
      stance_ankle: {kp: 34.33866432813325, kd: 0.4274965184291277}
      swing_ankle: {kp: 6.623539925206559, kd: 0.43334535440558347}
      hip_adduction: {kp: 15.615401613765993, kd: 1.1545112148233192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1184976553241053, phi_a_st: 0.0800775369470274, dphi_b: -0.15813448808309455, dphi_k_st: 0.17368890234431267, dphi_k_sw: 0.08608010962196441, dphi_a_st: 0.040204162740613114, bias: -0.27572058277718525}
      inter_leg: {phi_t_st: 0.2188813878441712, phi_il: -0.08913332355259615, phi_k_st: 0.08769723148372043, phi_k_sw: -0.1185567606794419, phi_a_st: 0.14062341564558245, dphi_il: -0.4015125329607043, bias: 0.7935552837836757}
      stance_knee: {phi_k_st: -0.0540789871089694, dphi_k_st: -0.021920012110104276, bias: 0.05569257344488968}
      swing_knee: {phi_k_sw: 0.12931251329467722, dphi_k_sw: 0.022222216227292344, bias: -0.18354961523745578}
      stance_ankle: {phi_b: 0.11130601673724494, phi_k_st: -0.0015705120208833654, phi_a_st: 0.16472710650322903, phi_a_sw: 0.14281041023442503, dphi_t_st: 0.04802613267406035, dphi_il: 0.08946895541053523, dphi_k_st: -0.1283893270540507, dphi_a_st: 0.014407814888077875, dphi_a_sw: 0.03908018848738683, bias: -0.41519602482630397}
      swing_ankle: {phi_a_sw: 0.01551261997408419, dphi_a_sw: 0.18814875631631717, bias: 0.012922441792999343}
      hip_adduction: {phi_a_st: 0.03702279648351409, dphi_a_st: 0.03016262403210452, phi_roll: 0.05910826689705538, phi_yaw: -0.09081745754701923, phi_add: 0.1631901039546773, dphi_roll: 0.3882601184508336, dphi_yaw: 0.08152577987895473, dphi_add: -0.04253183701302399, bias: 0.1663866341577621}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9490930544360101, inter_leg: 1.0232640798022508, stance_knee: 1.0300959725939602, swing_knee: 1.0595770585961175, stance_ankle: 0.9900233264907295, swing_ankle: 0.8848120809975424, hip_adduction: 1.052504313949246}
    pd_gains:
      upper_body: {kp: 36.74069758767681, kd: 1.0975371290631597}
      inter_leg: {kp: 28.137099875360704, kd: 0.32347327074868654}
      stance_knee: {kp: 39.666529675227075, kd: 1.1109943546710008}
      swing_knee: {kp: 2.5911164746435733, kd: 0.057903768182550594}
      stance_ankle: {kp: 34.33827957707257, kd: 0.43899660275876756}
      swing_ankle: {kp: 6.652677335137635, kd: 0.42587321822866314}
      hip_adduction: {kp: 15.611632384077947, kd: 1.147145045879545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14468255135596828, phi_a_st: 0.09507666545605352, dphi_b: -0.16312457761728996, dphi_k_st: 0.168880764829552, dphi_k_sw: 0.07746339813393334, dphi_a_st: 0.0404480142231637, bias: -0.260426959995102}
      inter_leg: {phi_t_st: 0.18527188798023617, phi_il: -0.06373306610778096, phi_k_st: 0.07842864519845483, phi_k_sw: -0.12255085489477763, phi_a_st: 0.14970603748585923, dphi_il: -0.39578871378492203, bias: 0.8001566044115119}
      stance_knee: {phi_k_st: -0.03711531613322997, dphi_k_st: -0.025906006626468834, bias: 0.04853476068729726}
      swing_knee: {phi_k_sw: 0.16768784512244306, dphi_k_sw: 0.025511385144067394, bias: -0.23954942478075192}
      stance_ankle: {phi_b: 0.09579246785135233, phi_k_st: -0.005397422688643934, phi_a_st: 0.15961139671592456, phi_a_sw: 0.12873087708229258, dphi_t_st: 0.06279646781651733, dphi_il: 0.08868144489578778, dphi_k_st: -0.1292979907105107, dphi_a_st: 0.016791822968498904, dphi_a_sw: 0.03628731424671149, bias: -0.4050100840904528}
      swing_ankle: {phi_a_sw: 0.019505195468808516, dphi_a_sw: 0.16532768390584004, bias: 0.06005349782373221}
      hip_adduction: {phi_a_st: 0.051390260811549994, dphi_a_st: 0.04625000758385937, phi_roll: 0.0265257736311017, phi_yaw: -0.08102969278351405, phi_add: 0.16387805433432473, dphi_roll: 0.35822604510936396, dphi_yaw: 0.08094126635494231, dphi_add: -0.04480352107695553, bias: 0.16347088005840318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468541775574328, inter_leg: 0.9942013367645451, stance_knee: 1.0208393022492497, swing_knee: 1.040213418424874, stance_ankle: 0.9724091982623707, swing_ankle: 0.8794066740813671, hip_adduction: 1.0411371523196962}
    pd_gains:
      upper_body: {kp: 36.75453215866849, kd: 1.1104002584222756}
      inter_leg: {kp: 28.143550054573282, kd: 0.3057083340108651}
      stance_knee: {kp: 39.669390470918295, kd: 1.0944960782363655}
      swing_knee: {kp: 2.5748171177049586, kd: 0.05153532268061361}
      stance_ankle: {kp: 34.353560702707256, kd: 0.4291957068868021}
      swing_ankle: {kp: 6.668900579509647, kd: 0.3591305603859228}
      hip_adduction: {kp: 15.63548765367337, kd: 1.1230226865244914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14142806372124445, phi_a_st: 0.09237873124888046, dphi_b: -0.1579421416944355, dphi_k_st: 0.14549511077812585, dphi_k_sw: 0.11372836047757856, dphi_a_st: 0.03021832001579825, bias: -0.26946518738655906}
      inter_leg: {phi_t_st: 0.19228049515987056, phi_il: -0.048837415294463365, phi_k_st: 0.0736936444620536, phi_k_sw: -0.11194996476357853, phi_a_st: 0.1355769852497631, dphi_il: -0.4240937902544255, bias: 0.8043012013829645}
      stance_knee: {phi_k_st: -0.021184918119222327, dphi_k_st: -0.008368205647583829, bias: 0.03791511491511593}
      swing_knee: {phi_k_sw: 0.145989264242308, dphi_k_sw: 0.007671045917096182, bias: -0.2418767285809139}
      stance_ankle: {phi_b: 0.08240598702074577, phi_k_st: -0.0011273082501164675, phi_a_st: 0.18724689294637364, phi_a_sw: 0.12484144640282348, dphi_t_st: 0.04648465198941733, dphi_il: 0.0793962118768353, dphi_k_st: -0.09406548688935878, dphi_a_st: 0.03716605930584208, dphi_a_sw: 0.02481071313320132, bias: -0.39913962107090295}
      swing_ankle: {phi_a_sw: 0.032909870531537475, dphi_a_sw: 0.16310608885531938, bias: 0.04737061190912066}
      hip_adduction: {phi_a_st: 0.06363568963151577, dphi_a_st: 0.033295578324082246, phi_roll: 0.06151106021828317, phi_yaw: -0.08832257769809289, phi_add: 0.18166242069086666, dphi_roll: 0.38762343258984766, dphi_yaw: 0.13180147681145402, dphi_add: -0.020184976885477886, bias: 0.159950787489963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9514684594338543, inter_leg: 1.0123788771915612, stance_knee: 1.066720894910296, swing_knee: 1.0475020488793307, stance_ankle: 0.9919144889702805, swing_ankle: 0.886670893326212, hip_adduction: 1.037806243000341}
    pd_gains:
      upper_body: {kp: 36.779140996252465, kd: 1.0930434918151768}
      inter_leg: {kp: 28.14138527963435, kd: 0.3135432224438115}
      stance_knee: {kp: 39.63216986488045, kd: 1.092895050437222}
      swing_knee: {kp: 2.510066004867587, kd: 0.04950568915353609}
      stance_ankle: {kp: 34.33779553785567, kd: 0.4281838268113448}
      swing_ankle: {kp: 6.653414633701559, kd: 0.3517685144496659}
      hip_adduction: {kp: 15.617261009503673, kd: 1.116221886467897}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14010289966358072, phi_a_st: 0.04034766890538307, dphi_b: -0.17109522506677124, dphi_k_st: 0.1694082851298463, dphi_k_sw: 0.06110306321432152, dphi_a_st: 0.020934558973760238, bias: -0.2661346021799609}
      inter_leg: {phi_t_st: 0.20017737641488242, phi_il: -0.06534346037985655, phi_k_st: 0.08652897076451811, phi_k_sw: -0.10792929676332864, phi_a_st: 0.12950718881148346, dphi_il: -0.41239508164380756, bias: 0.8075159382629264}
      stance_knee: {phi_k_st: -0.0010371570514606417, dphi_k_st: -0.04484865652371051, bias: 0.04677815053795666}
      swing_knee: {phi_k_sw: 0.12129503106877991, dphi_k_sw: 0.017882588243911948, bias: -0.2373870283482814}
      stance_ankle: {phi_b: 0.10790742824702494, phi_k_st: 0.005396121180120242, phi_a_st: 0.15994464999151153, phi_a_sw: 0.13231145641600833, dphi_t_st: 0.04872666743297042, dphi_il: 0.09957569727473002, dphi_k_st: -0.10991085910174608, dphi_a_st: 0.03281300598292129, dphi_a_sw: 0.01169024593837221, bias: -0.39337200529939925}
      swing_ankle: {phi_a_sw: 0.07190417050982889, dphi_a_sw: 0.1792069926439993, bias: 0.033555005730791496}
      hip_adduction: {phi_a_st: 0.06381117665547073, dphi_a_st: 0.046593966614120116, phi_roll: 0.06662478701412593, phi_yaw: -0.10230838056257613, phi_add: 0.1420202224162173, dphi_roll: 0.36210026451400057, dphi_yaw: 0.0965421250101469, dphi_add: -0.028229475599801646, bias: 0.15187505019622563}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94684505630973, inter_leg: 1.0324719949218186, stance_knee: 1.0535825934282532, swing_knee: 1.0918211186794167, stance_ankle: 0.9921474584893477, swing_ankle: 0.9398396883256819, hip_adduction: 1.065839647856428}
    pd_gains:
      upper_body: {kp: 36.793431726153564, kd: 1.1092166180795129}
      inter_leg: {kp: 28.150350876943527, kd: 0.3103603402405194}
      stance_knee: {kp: 39.607304876063345, kd: 1.0912807995620215}
      swing_knee: {kp: 2.5948004340704367, kd: 0.06662525057772963}
      stance_ankle: {kp: 34.34027754388046, kd: 0.43140152784599567}
      swing_ankle: {kp: 6.676980600118745, kd: 0.38930918304448586}
      hip_adduction: {kp: 15.617972149000066, kd: 1.1047831909622023}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12274463632318801, phi_a_st: 0.09594975919814996, dphi_b: -0.17851375463260521, dphi_k_st: 0.15635983769531772, dphi_k_sw: 0.08347397415013663, dphi_a_st: 0.0055414728177531035, bias: -0.26967815830609815}
      inter_leg: {phi_t_st: 0.2298074289637184, phi_il: -0.08219854652663255, phi_k_st: 0.07046178980035656, phi_k_sw: -0.11033470815622558, phi_a_st: 0.12860237728581153, dphi_il: -0.41546700677033943, bias: 0.7954476574711523}
      stance_knee: {phi_k_st: -0.009358888440502373, dphi_k_st: 0.01000829026243763, bias: 0.039237663706415876}
      swing_knee: {phi_k_sw: 0.13146525221264269, dphi_k_sw: 0.007818899212733186, bias: -0.17995110693012006}
      stance_ankle: {phi_b: 0.09682913748610486, phi_k_st: 0.0024171037044840036, phi_a_st: 0.15617740144797293, phi_a_sw: 0.13469170535893418, dphi_t_st: 0.05322810898654341, dphi_il: 0.0816371831007545, dphi_k_st: -0.11833332891723715, dphi_a_st: 0.02284768400881789, dphi_a_sw: 0.01276935449634535, bias: -0.38417206639254187}
      swing_ankle: {phi_a_sw: 0.07653244312839622, dphi_a_sw: 0.17357418891687482, bias: 0.047283128508013444}
      hip_adduction: {phi_a_st: 0.033921898289617454, dphi_a_st: 0.055271081513323043, phi_roll: 0.059128378122677495, phi_yaw: -0.08717577259343076, phi_add: 0.15770861298663838, dphi_roll: 0.35761006359182246, dphi_yaw: 0.06655590499114887, dphi_add: -0.012246674271755686, bias: 0.16382519558706574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296913065673899, inter_leg: 1.0238909173667818, stance_knee: 1.0298901757339478, swing_knee: 1.102419646981901, stance_ankle: 0.985961329663756, swing_ankle: 0.9326158103779251, hip_adduction: 1.038666929040511}
    pd_gains:
      upper_body: {kp: 36.78382983597642, kd: 1.0942031363840505}
      inter_leg: {kp: 28.137076197136473, kd: 0.33008947001625966}
      stance_knee: {kp: 39.60548073758169, kd: 1.1141117667318832}
      swing_knee: {kp: 2.574337293877672, kd: 0.0555247730602083}
      stance_ankle: {kp: 34.36560683597404, kd: 0.43012534829548055}
      swing_ankle: {kp: 6.656549748891413, kd: 0.40008165383924166}
      hip_adduction: {kp: 15.619420496665466, kd: 1.1292160514170073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12537531365159407, phi_a_st: 0.09020947396912633, dphi_b: -0.16167882269077868, dphi_k_st: 0.1636930483358212, dphi_k_sw: 0.08623023539368065, dphi_a_st: 0.011922008216290995, bias: -0.26066692682474235}
      inter_leg: {phi_t_st: 0.19064908829438604, phi_il: -0.09868939431354205, phi_k_st: 0.06827292312692428, phi_k_sw: -0.1140691230544487, phi_a_st: 0.159534179396161, dphi_il: -0.42017417797470713, bias: 0.801985949527736}
      stance_knee: {phi_k_st: -0.005415348787320044, dphi_k_st: -0.03930578905444727, bias: 0.04198512645739832}
      swing_knee: {phi_k_sw: 0.15862010588412817, dphi_k_sw: 0.020329320689602418, bias: -0.24342606080846466}
      stance_ankle: {phi_b: 0.08301702245326263, phi_k_st: -0.006605144593066126, phi_a_st: 0.16295738235219961, phi_a_sw: 0.12092723464526976, dphi_t_st: 0.03801338589089353, dphi_il: 0.0999549611911793, dphi_k_st: -0.10818861955624656, dphi_a_st: 0.039784366044076765, dphi_a_sw: 0.03572481939304921, bias: -0.3984000534463461}
      swing_ankle: {phi_a_sw: 0.07193594567750558, dphi_a_sw: 0.16383870360562977, bias: 0.037574241605699395}
      hip_adduction: {phi_a_st: 0.06856554189798636, dphi_a_st: 0.04099372389172751, phi_roll: 0.02563181514651617, phi_yaw: -0.09566609267081838, phi_add: 0.16480755045586262, dphi_roll: 0.3548226813433939, dphi_yaw: 0.1288942619154192, dphi_add: -0.04205890597198306, bias: 0.14557089028417877}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515260387426612, inter_leg: 1.0565671556588292, stance_knee: 1.0081230901025815, swing_knee: 1.0926169603771383, stance_ankle: 0.9626875601245102, swing_ankle: 0.8898578334331793, hip_adduction: 1.0331965830069185}
    pd_gains:
      upper_body: {kp: 36.790234100109984, kd: 1.0997031675390998}
      inter_leg: {kp: 28.131185709189317, kd: 0.30360085950152577}
      stance_knee: {kp: 39.60590600819402, kd: 1.093879365205652}
      swing_knee: {kp: 2.5727558126141896, kd: 0.0396220001115953}
      stance_ankle: {kp: 34.333378505377496, kd: 0.42555626984156397}
      swing_ankle: {kp: 6.621449759833066, kd: 0.3531140478663871}
      hip_adduction: {kp: 15.608501933214445, kd: 1.1294936533818494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12625965988398904, phi_a_st: 0.10146573396358717, dphi_b: -0.1646458773621873, dphi_k_st: 0.16087450398356873, dphi_k_sw: 0.10603505371703639, dphi_a_st: 0.04069909526313032, bias: -0.2419847704344822}
      inter_leg: {phi_t_st: 0.20066334525499888, phi_il: -0.08674890152059113, phi_k_st: 0.05271871020774396, phi_k_sw: -0.10336540974255479, phi_a_st: 0.13223005584713268, dphi_il: -0.4048823315419457, bias: 0.8027024708382428}
      stance_knee: {phi_k_st: -0.04972360044349123, dphi_k_st: -0.01915798579375242, bias: 0.046227709945411845}
      swing_knee: {phi_k_sw: 0.1275809339318426, dphi_k_sw: 0.025727004511144746, bias: -0.24848777621304385}
      stance_ankle: {phi_b: 0.10608020670419975, phi_k_st: 0.005155074457638812, phi_a_st: 0.1810979901864866, phi_a_sw: 0.13645594539006387, dphi_t_st: 0.05028544861895143, dphi_il: 0.08416647339464373, dphi_k_st: -0.12398463497011196, dphi_a_st: 0.017395592343227403, dphi_a_sw: 0.022171756551655698, bias: -0.4069983265763051}
      swing_ankle: {phi_a_sw: 0.059448988860733, dphi_a_sw: 0.19162457149092543, bias: 0.043618449004081586}
      hip_adduction: {phi_a_st: 0.06270071633180598, dphi_a_st: 0.03651144209119826, phi_roll: 0.04277747238574972, phi_yaw: -0.045802196858797634, phi_add: 0.18659827766559062, dphi_roll: 0.38186190557531113, dphi_yaw: 0.13154689702228997, dphi_add: -0.01338897567645016, bias: 0.15776388435153152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917000604466738, inter_leg: 1.0685961294928266, stance_knee: 1.031987087614643, swing_knee: 1.1019178013421396, stance_ankle: 0.9779909435672048, swing_ankle: 0.8755240016272168, hip_adduction: 1.0376315605079742}
    pd_gains:
      upper_body: {kp: 36.74196725961144, kd: 1.0912741369604726}
      inter_leg: {kp: 28.097632762399687, kd: 0.3062170082375075}
      stance_knee: {kp: 39.61263642193447, kd: 1.0802300438581975}
      swing_knee: {kp: 2.5330428556801348, kd: 0.06020210566208095}
      stance_ankle: {kp: 34.338116819143146, kd: 0.40909879377132474}
      swing_ankle: {kp: 6.649248655261387, kd: 0.42818146324420836}
      hip_adduction: {kp: 15.628429442264032, kd: 1.1111170694986863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14189826721758927, phi_a_st: 0.08948446773550467, dphi_b: -0.17007915645337815, dphi_k_st: 0.14648252562801214, dphi_k_sw: 0.08799455324495264, dphi_a_st: 0.028632271096169348, bias: -0.26907378320675107}
      inter_leg: {phi_t_st: 0.2032611454569926, phi_il: -0.04820544656203503, phi_k_st: 0.058034428319123706, phi_k_sw: -0.10503615625056695, phi_a_st: 0.1393718696798817, dphi_il: -0.3988397320173738, bias: 0.8038145113439753}
      stance_knee: {phi_k_st: -0.009610007789321973, dphi_k_st: -0.02892569196102211, bias: 0.03562598621250195}
      swing_knee: {phi_k_sw: 0.1476429424483683, dphi_k_sw: 0.006390696977463936, bias: -0.23674935287275203}
      stance_ankle: {phi_b: 0.09131196486616427, phi_k_st: 0.01693039279076077, phi_a_st: 0.13922561691327945, phi_a_sw: 0.1297142102879932, dphi_t_st: 0.03528312485325528, dphi_il: 0.08716960957734948, dphi_k_st: -0.1379842408261887, dphi_a_st: 0.03988394838201845, dphi_a_sw: 0.012484422022160577, bias: -0.4240131850903359}
      swing_ankle: {phi_a_sw: 0.05143775109130287, dphi_a_sw: 0.14885524247663892, bias: 0.04773948973084318}
      hip_adduction: {phi_a_st: 0.08397843547603136, dphi_a_st: 0.04920076835269723, phi_roll: 0.06284326650654579, phi_yaw: -0.08355536854304509, phi_add: 0.14589522017286788, dphi_roll: 0.3577281586496217, dphi_yaw: 0.12832993210825572, dphi_add: -0.021482298929645913, bias: 0.16577549538620562}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9625336585201838, inter_leg: 1.0712124566322239, stance_knee: 1.0241172446996674, swing_knee: 1.0707593399683655, stance_ankle: 0.9882528905958032, swing_ankle: 0.9367071518303962, hip_adduction: 1.049933958852035}
    pd_gains:
      upper_body: {kp: 36.78399209187802, kd: 1.0739116791875747}
      inter_leg: {kp: 28.14949258479935, kd: 0.32378000501071114}
      stance_knee: {kp: 39.60523631501998, kd: 1.114759903879001}
      swing_knee: {kp: 2.590026663723658, kd: 0.05894713366344287}
      stance_ankle: {kp: 34.32639780650399, kd: 0.4420033184040908}
      swing_ankle: {kp: 6.664490541567898, kd: 0.3881474439868076}
      hip_adduction: {kp: 15.616086308928523, kd: 1.1327776401468466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15027248421708803, phi_a_st: 0.09477299274158689, dphi_b: -0.1728800183435838, dphi_k_st: 0.1545012917749873, dphi_k_sw: 0.060802434448191986, dphi_a_st: 0.03165390127566861, bias: -0.26285401819209775}
      inter_leg: {phi_t_st: 0.20968752951224448, phi_il: -0.0799232500270797, phi_k_st: 0.09478638681792417, phi_k_sw: -0.10844876250819481, phi_a_st: 0.13589576497536002, dphi_il: -0.4234759637843912, bias: 0.8089347594404608}
      stance_knee: {phi_k_st: -0.009851046990022403, dphi_k_st: -0.04059721926867041, bias: 0.07569578529754772}
      swing_knee: {phi_k_sw: 0.13527044435984756, dphi_k_sw: -0.01019627112598176, bias: -0.22163374476724676}
      stance_ankle: {phi_b: 0.08429402525410898, phi_k_st: -0.014100942827948435, phi_a_st: 0.16927177402215224, phi_a_sw: 0.09888889121784114, dphi_t_st: 0.038847695332696414, dphi_il: 0.07849300550465, dphi_k_st: -0.11554322187412926, dphi_a_st: 0.026657085707788828, dphi_a_sw: 0.038429793084908036, bias: -0.40178504373236856}
      swing_ankle: {phi_a_sw: 0.06994461726471181, dphi_a_sw: 0.1665390903950665, bias: 0.02716657687232326}
      hip_adduction: {phi_a_st: 0.030912071933427612, dphi_a_st: 0.05855650691428487, phi_roll: 0.03992010176899543, phi_yaw: -0.10137366188556646, phi_add: 0.15373634990612453, dphi_roll: 0.3864331622439023, dphi_yaw: 0.08858412675260717, dphi_add: -0.04800810737473439, bias: 0.14624977801192549}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9853937196339225, inter_leg: 1.067498169547829, stance_knee: 1.0113248527745469, swing_knee: 1.0636524744175182, stance_ankle: 1.0040654375662328, swing_ankle: 0.8893351583143875, hip_adduction: 1.019346984236072}
    pd_gains:
      upper_body: {kp: 36.76450860165933, kd: 1.0918830821605694}
      inter_leg: {kp: 28.119278939311343, kd: 0.31067976016895776}
      stance_knee: {kp: 39.63484111052574, kd: 1.0996817452718854}
      swing_knee: {kp: 2.5795306618886547, kd: 0.05271424366304597}
      stance_ankle: {kp: 34.33444190274857, kd: 0.43364392598631507}
      swing_ankle: {kp: 6.633636761750908, kd: 0.41395962013247445}
      hip_adduction: {kp: 15.612912476565882, kd: 1.1164951299238413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11727393210933894, phi_a_st: 0.06950240365662798, dphi_b: -0.1802515871611935, dphi_k_st: 0.16774249564803004, dphi_k_sw: 0.10062131100691364, dphi_a_st: 0.036523355873755534, bias: -0.2722011219170771}
      inter_leg: {phi_t_st: 0.20441581263207348, phi_il: -0.07484280835012927, phi_k_st: 0.08320139079789232, phi_k_sw: -0.10718199698943912, phi_a_st: 0.1688677070202286, dphi_il: -0.41575234123548765, bias: 0.8199771120286038}
      stance_knee: {phi_k_st: -0.04613803141984807, dphi_k_st: 0.02384641241530052, bias: 0.0355293591996327}
      swing_knee: {phi_k_sw: 0.13862189728554822, dphi_k_sw: 0.008817749385706909, bias: -0.2287783362078327}
      stance_ankle: {phi_b: 0.09800553920396941, phi_k_st: 0.0061081123403199985, phi_a_st: 0.17497537374662292, phi_a_sw: 0.15536755979231573, dphi_t_st: 0.06758897498695396, dphi_il: 0.09815446354034069, dphi_k_st: -0.095462731872025, dphi_a_st: 0.021469514417222668, dphi_a_sw: 0.022481798775669824, bias: -0.398035539921596}
      swing_ankle: {phi_a_sw: 0.08158634157566957, dphi_a_sw: 0.19269466996445114, bias: 0.0391658594757976}
      hip_adduction: {phi_a_st: 0.06340863466100499, dphi_a_st: 0.04869532939290318, phi_roll: 0.07444414132511872, phi_yaw: -0.1022529973783593, phi_add: 0.17101093135497458, dphi_roll: 0.3887069177303663, dphi_yaw: 0.1335941595244001, dphi_add: -0.0008693601202000789, bias: 0.18178326199344558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9404717106051674, inter_leg: 1.0352857631736097, stance_knee: 1.0425816049800944, swing_knee: 1.1039237593529478, stance_ankle: 1.0015372863586616, swing_ankle: 0.878581873607132, hip_adduction: 1.0357062055777622}
    pd_gains:
      upper_body: {kp: 36.760712670609315, kd: 1.0799785483763178}
      inter_leg: {kp: 28.170780331752685, kd: 0.2748663490311553}
      stance_knee: {kp: 39.62693768218015, kd: 1.1226414537539289}
      swing_knee: {kp: 2.5808213322274347, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.328624082644865, kd: 0.42667650288555775}
      swing_ankle: {kp: 6.678186494071282, kd: 0.35102447314633034}
      hip_adduction: {kp: 15.614980859863248, kd: 1.1337130368388295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12664296640817777, phi_a_st: 0.06935817888121583, dphi_b: -0.17850187551924043, dphi_k_st: 0.14136810748702128, dphi_k_sw: 0.06405148019864346, dphi_a_st: 0.030870201994121226, bias: -0.2707530783498634}
      inter_leg: {phi_t_st: 0.2222274481948019, phi_il: -0.0888961084958873, phi_k_st: 0.05545310137963295, phi_k_sw: -0.0929793876005682, phi_a_st: 0.1442670986386525, dphi_il: -0.40217688333489643, bias: 0.7872255048256498}
      stance_knee: {phi_k_st: -0.052429792164470426, dphi_k_st: -0.03896642114682514, bias: 0.03936589071567295}
      swing_knee: {phi_k_sw: 0.1496956267687691, dphi_k_sw: -0.02435536692252124, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.09346692883567931, phi_k_st: -0.013368946629026393, phi_a_st: 0.1712549160044136, phi_a_sw: 0.14507613641267036, dphi_t_st: 0.03713674129418235, dphi_il: 0.06910627245512627, dphi_k_st: -0.0921670486465803, dphi_a_st: 0.017009850762321713, dphi_a_sw: 0.04115334761161988, bias: -0.4079877037197799}
      swing_ankle: {phi_a_sw: 0.06382880275931024, dphi_a_sw: 0.1938914260893977, bias: 0.03175999729374204}
      hip_adduction: {phi_a_st: 0.031610519970647705, dphi_a_st: 0.07424164213353379, phi_roll: 0.07072536762786709, phi_yaw: -0.06579432049642178, phi_add: 0.1589902011476233, dphi_roll: 0.3501287790950153, dphi_yaw: 0.06530650326774459, dphi_add: -0.038230099594476305, bias: 0.16735291490923124}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221208776021655, inter_leg: 1.0539646734577555, stance_knee: 1.008378586458936, swing_knee: 1.0722543311916415, stance_ankle: 0.9941058715143367, swing_ankle: 0.8911949688978631, hip_adduction: 1.027197258071076}
    pd_gains:
      upper_body: {kp: 36.78797623986024, kd: 1.0677619070590585}
      inter_leg: {kp: 28.086495392567183, kd: 0.26633811364716564}
      stance_knee: {kp: 39.646004693052845, kd: 1.1023995431806624}
      swing_knee: {kp: 2.535993661303919, kd: 0.059962284616942745}
      stance_ankle: {kp: 34.32984119621446, kd: 0.4212526814481233}
      swing_ankle: {kp: 6.672878767244677, kd: 0.3422074356118124}
      hip_adduction: {kp: 15.619493108716494, kd: 1.118593678173358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1351523281997293, phi_a_st: 0.052186666346166886, dphi_b: -0.18792572959683754, dphi_k_st: 0.15999026663050078, dphi_k_sw: 0.08406825672061695, dphi_a_st: 0.032051329509787396, bias: -0.2617615698580368}
      inter_leg: {phi_t_st: 0.19570371916438845, phi_il: -0.06898945726496303, phi_k_st: 0.08015364720788465, phi_k_sw: -0.10194139632934021, phi_a_st: 0.14735230814416758, dphi_il: -0.41898771910356575, bias: 0.795623078304181}
      stance_knee: {phi_k_st: -0.0308231430283996, dphi_k_st: -0.03689209482856411, bias: 0.06591891567350762}
      swing_knee: {phi_k_sw: 0.15349521904118688, dphi_k_sw: 0.022505143653210536, bias: -0.2192017283180296}
      stance_ankle: {phi_b: 0.08288708984371357, phi_k_st: 0.0003074167235817913, phi_a_st: 0.16725500481094246, phi_a_sw: 0.1241389446299776, dphi_t_st: 0.06230593116494089, dphi_il: 0.09478098643051945, dphi_k_st: -0.11405919115728423, dphi_a_st: 0.023136651710444357, dphi_a_sw: 0.009854483786229799, bias: -0.41384513883237756}
      swing_ankle: {phi_a_sw: 0.03795270250975917, dphi_a_sw: 0.16567377256690735, bias: 0.02624181339679079}
      hip_adduction: {phi_a_st: 0.07192864461039981, dphi_a_st: 0.05571469633189945, phi_roll: 0.03465519083974058, phi_yaw: -0.05868194691395415, phi_add: 0.16223736682017922, dphi_roll: 0.3492765711258203, dphi_yaw: 0.13936195618175765, dphi_add: -0.04441429835066554, bias: 0.16801129037353296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9208229332944066, inter_leg: 1.0229532042128298, stance_knee: 1.0425816049800944, swing_knee: 1.0421907923472937, stance_ankle: 1.0015372863586616, swing_ankle: 0.878581873607132, hip_adduction: 1.0387633408670969}
    pd_gains:
      upper_body: {kp: 36.74408650120806, kd: 1.1183893188929743}
      inter_leg: {kp: 28.156215280068885, kd: 0.3313405081770258}
      stance_knee: {kp: 39.61555188536073, kd: 1.0871994535297067}
      swing_knee: {kp: 2.538467391930322, kd: 0.05731905253664564}
      stance_ankle: {kp: 34.328624082644865, kd: 0.41182388426543315}
      swing_ankle: {kp: 6.678186494071282, kd: 0.4136775488602413}
      hip_adduction: {kp: 15.626632152956825, kd: 1.1220535205336397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.141872088523837, phi_a_st: 0.09119550743834436, dphi_b: -0.16538986914590978, dphi_k_st: 0.14753760341183347, dphi_k_sw: 0.059526690173916194, dphi_a_st: 0.03597545982531829, bias: -0.2707530783498634}
      inter_leg: {phi_t_st: 0.20042836332333464, phi_il: -0.0888961084958873, phi_k_st: 0.05545310137963295, phi_k_sw: -0.0929793876005682, phi_a_st: 0.13455376905837013, dphi_il: -0.40217688333489643, bias: 0.7872255048256498}
      stance_knee: {phi_k_st: -0.06343954633102518, dphi_k_st: -0.008120368403577428, bias: 0.036377981196782656}
      swing_knee: {phi_k_sw: 0.14653611454425292, dphi_k_sw: 0.01916258984432341, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.09346692883567931, phi_k_st: -0.0028221203384551884, phi_a_st: 0.1712549160044136, phi_a_sw: 0.14507613641267036, dphi_t_st: 0.03764342796565612, dphi_il: 0.08108161324796409, dphi_k_st: -0.0921670486465803, dphi_a_st: 0.017009850762321713, dphi_a_sw: 0.04115334761161988, bias: -0.4079877037197799}
      swing_ankle: {phi_a_sw: 0.05589053090716698, dphi_a_sw: 0.14631879700329772, bias: 0.0402845499022544}
      hip_adduction: {phi_a_st: 0.031610519970647705, dphi_a_st: 0.0508410984328825, phi_roll: 0.07072536762786709, phi_yaw: -0.07670872975375728, phi_add: 0.14856125046006952, dphi_roll: 0.34827966666164756, dphi_yaw: 0.06530650326774459, dphi_add: -0.038230099594476305, bias: 0.1683579211961289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9451866501656372, inter_leg: 1.0353871826050132, stance_knee: 1.0111870665339437, swing_knee: 1.0513805739762914, stance_ankle: 0.9855848518782311, swing_ankle: 0.8738403363290238, hip_adduction: 1.0243297170827663}
    pd_gains:
      upper_body: {kp: 36.76505670206924, kd: 1.0887049506494533}
      inter_leg: {kp: 28.146539111845417, kd: 0.3312143081085971}
      stance_knee: {kp: 39.622828955049705, kd: 1.0920961577692205}
      swing_knee: {kp: 2.575722977625078, kd: 0.04176848083067747}
      stance_ankle: {kp: 34.32420426382748, kd: 0.44284833989635564}
      swing_ankle: {kp: 6.661237993963629, kd: 0.34626151678221917}
      hip_adduction: {kp: 15.594986612867675, kd: 1.1153003822281893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13003342729531903, phi_a_st: 0.05502100334848845, dphi_b: -0.17275974826806959, dphi_k_st: 0.1484723071263307, dphi_k_sw: 0.09198529244410553, dphi_a_st: 0.029610557173634353, bias: -0.25041843855068846}
      inter_leg: {phi_t_st: 0.252426333394292, phi_il: -0.06125564318028227, phi_k_st: 0.06196234078582313, phi_k_sw: -0.10858595883558476, phi_a_st: 0.14255810481645156, dphi_il: -0.421238189696742, bias: 0.8080037889797442}
      stance_knee: {phi_k_st: -0.058847703513076756, dphi_k_st: -0.021061431657241014, bias: 0.03589319658240939}
      swing_knee: {phi_k_sw: 0.12485175107017321, dphi_k_sw: 0.01254223747039272, bias: -0.2399968618726192}
      stance_ankle: {phi_b: 0.0997957507684769, phi_k_st: 0.005373707599084452, phi_a_st: 0.1908347658557835, phi_a_sw: 0.14186233204421594, dphi_t_st: 0.03608224777185366, dphi_il: 0.08855046360013928, dphi_k_st: -0.07648220789737997, dphi_a_st: 0.02763321493207253, dphi_a_sw: 0.02150198357801048, bias: -0.4039251347650255}
      swing_ankle: {phi_a_sw: 0.01824399319686513, dphi_a_sw: 0.19044236782448726, bias: 0.0444942150678072}
      hip_adduction: {phi_a_st: 0.06629441698476615, dphi_a_st: 0.03631950071389586, phi_roll: 0.05210084611370947, phi_yaw: -0.09803904839215985, phi_add: 0.17491666694744384, dphi_roll: 0.3452146630799366, dphi_yaw: 0.12440939234944495, dphi_add: -0.04518429242336208, bias: 0.1410643896151056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489818358985879, inter_leg: 1.0288832164229995, stance_knee: 1.0488165825632059, swing_knee: 1.0640358473884917, stance_ankle: 0.9849488526169637, swing_ankle: 0.9272830624758719, hip_adduction: 1.0421825101964584}
    pd_gains:
      upper_body: {kp: 36.79287758423429, kd: 1.081194265240479}
      inter_leg: {kp: 28.138700269569448, kd: 0.29591157499407894}
      stance_knee: {kp: 39.62461124558772, kd: 1.0658806941522823}
      swing_knee: {kp: 2.6166882323812626, kd: 0.04581571505627993}
      stance_ankle: {kp: 34.363633704348985, kd: 0.43754492542522}
      swing_ankle: {kp: 6.608873244219736, kd: 0.4112637601848357}
      hip_adduction: {kp: 15.614697380071455, kd: 1.1262089570256921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12960764310978512, phi_a_st: 0.0550635650112791, dphi_b: -0.1737337165558882, dphi_k_st: 0.16867248837095172, dphi_k_sw: 0.07287587749631, dphi_a_st: 0.03540108792242881, bias: -0.26990419356969286}
      inter_leg: {phi_t_st: 0.18933790386826518, phi_il: -0.06603012540502054, phi_k_st: 0.07357489420914055, phi_k_sw: -0.1047559507631169, phi_a_st: 0.15223326834633252, dphi_il: -0.4180514585741249, bias: 0.7910172605282924}
      stance_knee: {phi_k_st: -0.03808310900246942, dphi_k_st: -0.013842045713509716, bias: 0.03611918535252552}
      swing_knee: {phi_k_sw: 0.16720770403275803, dphi_k_sw: 0.0188242113792536, bias: -0.22576351424980073}
      stance_ankle: {phi_b: 0.0915083284070224, phi_k_st: 0.004933416763023234, phi_a_st: 0.16354881140988192, phi_a_sw: 0.11758213119277001, dphi_t_st: 0.07558447315707263, dphi_il: 0.08774263183445734, dphi_k_st: -0.11524351307942174, dphi_a_st: 0.041480447365343474, dphi_a_sw: 0.02746103682054988, bias: -0.4132095110524726}
      swing_ankle: {phi_a_sw: 0.04951358469454807, dphi_a_sw: 0.16656896775983868, bias: 0.035663286555927154}
      hip_adduction: {phi_a_st: 0.049510586047719456, dphi_a_st: 0.033760975609239983, phi_roll: 0.047609369199447346, phi_yaw: -0.09787483610443354, phi_add: 0.16961284153362963, dphi_roll: 0.33731735895960907, dphi_yaw: 0.12972062366161996, dphi_add: -0.02763078346886424, bias: 0.14763119198772723}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9491657302694216, inter_leg: 1.03235739785493, stance_knee: 1.0564942144722245, swing_knee: 1.0760487144209576, stance_ankle: 0.9819075467326411, swing_ankle: 0.8908421852636822, hip_adduction: 1.0171747841339693}
    pd_gains:
      upper_body: {kp: 36.79794008901494, kd: 1.1227736729300821}
      inter_leg: {kp: 28.14346380218994, kd: 0.30948259686949753}
      stance_knee: {kp: 39.621310407465025, kd: 1.0631576565806888}
      swing_knee: {kp: 2.5933791494409513, kd: 0.05349076049531071}
      stance_ankle: {kp: 34.33051356707449, kd: 0.4264648729061072}
      swing_ankle: {kp: 6.672318505777331, kd: 0.3385152318978595}
      hip_adduction: {kp: 15.624829287651094, kd: 1.1415543613596344}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11667835408668893, phi_a_st: 0.09214843769788054, dphi_b: -0.16666334723652565, dphi_k_st: 0.15758676478812522, dphi_k_sw: 0.12525338621266596, dphi_a_st: 0.0321035918640899, bias: -0.2596959078923346}
      inter_leg: {phi_t_st: 0.21942931592557507, phi_il: -0.09564940587753565, phi_k_st: 0.08151929877614225, phi_k_sw: -0.10529122261014659, phi_a_st: 0.14882209917782366, dphi_il: -0.4323584753272939, bias: 0.8038594442294323}
      stance_knee: {phi_k_st: -0.006897243278850383, dphi_k_st: -0.04227574530251203, bias: 0.06537704720665327}
      swing_knee: {phi_k_sw: 0.11296926250626228, dphi_k_sw: -0.01125704850319541, bias: -0.24275429548624608}
      stance_ankle: {phi_b: 0.10202331631313773, phi_k_st: -0.00870287434589839, phi_a_st: 0.16706733149777278, phi_a_sw: 0.1340612752909426, dphi_t_st: 0.045462245446151774, dphi_il: 0.08408019994423822, dphi_k_st: -0.0811105102785037, dphi_a_st: 0.021584169989676747, dphi_a_sw: 0.022656779166237623, bias: -0.40015441446668076}
      swing_ankle: {phi_a_sw: 0.01477293184887334, dphi_a_sw: 0.1883796352357397, bias: 0.026992412065550076}
      hip_adduction: {phi_a_st: 0.06917178614987748, dphi_a_st: 0.05155283529915644, phi_roll: 0.03248870998222287, phi_yaw: -0.0862657914751015, phi_add: 0.15221859577521438, dphi_roll: 0.3723661361344025, dphi_yaw: 0.14398127506395453, dphi_add: -0.04937738529061635, bias: 0.12532142059048035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221208776021655, inter_leg: 1.037235415381575, stance_knee: 1.017969219644098, swing_knee: 1.0928237731981854, stance_ankle: 0.9941058715143367, swing_ankle: 0.8911949688978631, hip_adduction: 1.0246930897663247}
    pd_gains:
      upper_body: {kp: 36.75034468936249, kd: 1.0933357256422065}
      inter_leg: {kp: 28.13384627227319, kd: 0.3236126700878963}
      stance_knee: {kp: 39.646004693052845, kd: 1.084997405815185}
      swing_knee: {kp: 2.535993661303919, kd: 0.04829802214139345}
      stance_ankle: {kp: 34.3426797997413, kd: 0.4212526814481233}
      swing_ankle: {kp: 6.669315969578171, kd: 0.35775071741060743}
      hip_adduction: {kp: 15.619493108716494, kd: 1.118593678173358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13524907052885324, phi_a_st: 0.07636676832342279, dphi_b: -0.15913587575839516, dphi_k_st: 0.15999026663050078, dphi_k_sw: 0.08712415079502796, dphi_a_st: 0.032051329509787396, bias: -0.27066078149590966}
      inter_leg: {phi_t_st: 0.19570371916438845, phi_il: -0.07494571295284523, phi_k_st: 0.08015364720788465, phi_k_sw: -0.12449684731055563, phi_a_st: 0.13808945944553364, dphi_il: -0.41898771910356575, bias: 0.7863010901641357}
      stance_knee: {phi_k_st: -0.04010504931347175, dphi_k_st: -0.0406874437829194, bias: 0.017172358073216334}
      swing_knee: {phi_k_sw: 0.15349521904118688, dphi_k_sw: 0.006917738112186732, bias: -0.23178762988247775}
      stance_ankle: {phi_b: 0.08728830438769358, phi_k_st: -0.0024313235998974173, phi_a_st: 0.1571972938629645, phi_a_sw: 0.1241389446299776, dphi_t_st: 0.06230593116494089, dphi_il: 0.09365466385198427, dphi_k_st: -0.11405919115728423, dphi_a_st: 0.01777265269855585, dphi_a_sw: 0.009854483786229799, bias: -0.40963366532011025}
      swing_ankle: {phi_a_sw: 0.06405407634126448, dphi_a_sw: 0.16567377256690735, bias: 0.02624181339679079}
      hip_adduction: {phi_a_st: 0.022473308815243336, dphi_a_st: 0.0311976931736394, phi_roll: 0.03113479288294399, phi_yaw: -0.05868194691395415, phi_add: 0.15555535816107185, dphi_roll: 0.3492765711258203, dphi_yaw: 0.12332899377760176, dphi_add: -0.01329274000893946, bias: 0.17997533662142917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213214521496885, inter_leg: 1.024698701064239, stance_knee: 1.0302578421553037, swing_knee: 1.0879741071022904, stance_ankle: 0.9929997572007896, swing_ankle: 0.8869828943600048, hip_adduction: 1.0257070684867702}
    pd_gains:
      upper_body: {kp: 36.757488409989016, kd: 1.0731105672329884}
      inter_leg: {kp: 28.137068681566557, kd: 0.26819059496056813}
      stance_knee: {kp: 39.64651844360493, kd: 1.1112958145315146}
      swing_knee: {kp: 2.5464324076772957, kd: 0.06171618173545181}
      stance_ankle: {kp: 34.34377451920962, kd: 0.4329044397889498}
      swing_ankle: {kp: 6.675612257746266, kd: 0.34119841360950104}
      hip_adduction: {kp: 15.623453250931702, kd: 1.117380029549517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13893772254151998, phi_a_st: 0.05969407598317511, dphi_b: -0.16828981958425612, dphi_k_st: 0.15119621761699983, dphi_k_sw: 0.09006649085441795, dphi_a_st: 0.03522454280068104, bias: -0.25412188290673415}
      inter_leg: {phi_t_st: 0.22206586061931669, phi_il: -0.07185175640208942, phi_k_st: 0.0844318396369276, phi_k_sw: -0.12004879910065798, phi_a_st: 0.14409546590408157, dphi_il: -0.4009557225537498, bias: 0.8079992001926051}
      stance_knee: {phi_k_st: -0.03318925238021398, dphi_k_st: -0.04496869439840249, bias: 0.037609082820022115}
      swing_knee: {phi_k_sw: 0.15145424492945395, dphi_k_sw: 0.015765385899251, bias: -0.21655913248801148}
      stance_ankle: {phi_b: 0.10176904364619707, phi_k_st: 0.008735508232042067, phi_a_st: 0.15454555935175085, phi_a_sw: 0.12278344766936096, dphi_t_st: 0.06561617591762867, dphi_il: 0.10034723578312392, dphi_k_st: -0.10416913510958144, dphi_a_st: 0.01768702445013641, dphi_a_sw: 0.010949981975940725, bias: -0.39267733240914277}
      swing_ankle: {phi_a_sw: 0.07910734727180499, dphi_a_sw: 0.1765754470769317, bias: 0.03270230405132194}
      hip_adduction: {phi_a_st: 0.06433098172116723, dphi_a_st: 0.023446493390199056, phi_roll: 0.05003734741824396, phi_yaw: -0.09551141908872811, phi_add: 0.1594011958905305, dphi_roll: 0.357096640627076, dphi_yaw: 0.0949310911333067, dphi_add: -0.02549240664575457, bias: 0.16232415056654775}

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
    learning_rates: {upper_body: 0.9594741791488053, inter_leg: 1.0670056368047431, stance_knee: 1.008378586458936, swing_knee: 1.0766037205344317, stance_ankle: 0.9801443264714169, swing_ankle: 0.8836580836515626, hip_adduction: 1.027197258071076}
    pd_gains:
      upper_body: {kp: 36.794478513380966, kd: 1.0715800455293811}
      inter_leg: {kp: 28.145946648823994, kd: 0.3103381392556291}
      stance_knee: {kp: 39.64073219348198, kd: 1.1083603283108099}
      swing_knee: {kp: 2.5815702616649303, kd: 0.04909846124585338}
      stance_ankle: {kp: 34.32984119621446, kd: 0.4341939131068167}
      swing_ankle: {kp: 6.654045457721672, kd: 0.41510518936079527}
      hip_adduction: {kp: 15.617799281320078, kd: 1.1354402612379078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1351523281997293, phi_a_st: 0.057964096398057316, dphi_b: -0.18792572959683754, dphi_k_st: 0.1647286143412465, dphi_k_sw: 0.08406825672061695, dphi_a_st: 0.03520147773594683, bias: -0.2698750635171969}
      inter_leg: {phi_t_st: 0.21923256186361756, phi_il: -0.07842673398580703, phi_k_st: 0.08425424772688812, phi_k_sw: -0.10194139632934021, phi_a_st: 0.14442343931365897, dphi_il: -0.4218601320418009, bias: 0.8099079769742232}
      stance_knee: {phi_k_st: -0.0308231430283996, dphi_k_st: -0.0376817273799436, bias: 0.06591891567350762}
      swing_knee: {phi_k_sw: 0.13388320783414676, dphi_k_sw: 0.005392595748395836, bias: -0.213085284180633}
      stance_ankle: {phi_b: 0.09212551741915999, phi_k_st: 0.003930107624526193, phi_a_st: 0.16227672040177182, phi_a_sw: 0.12587331466920615, dphi_t_st: 0.03612004574859454, dphi_il: 0.08922227296433828, dphi_k_st: -0.08365302049730232, dphi_a_st: 0.02441258267523818, dphi_a_sw: 0.011086834580732787, bias: -0.3951038192627152}
      swing_ankle: {phi_a_sw: 0.06981990244171635, dphi_a_sw: 0.19002012085488465, bias: 0.023916611245510484}
      hip_adduction: {phi_a_st: 0.0848418930828366, dphi_a_st: 0.03524666714062305, phi_roll: 0.04148344681777172, phi_yaw: -0.09248892724837501, phi_add: 0.16223736682017922, dphi_roll: 0.3745532640404562, dphi_yaw: 0.07587943320204982, dphi_add: -0.04912851066745486, bias: 0.16801129037353296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590638965333113, inter_leg: 1.0347425854673609, stance_knee: 1.0473118450077052, swing_knee: 1.0446962700224336, stance_ankle: 0.987202547576507, swing_ankle: 0.8656971114006315, hip_adduction: 1.0243961909163923}
    pd_gains:
      upper_body: {kp: 36.79822142206268, kd: 1.085929972814857}
      inter_leg: {kp: 28.152977317806744, kd: 0.300433647119798}
      stance_knee: {kp: 39.619680074804755, kd: 1.0708086731000337}
      swing_knee: {kp: 2.629326400377694, kd: 0.045719227223769296}
      stance_ankle: {kp: 34.36055622778807, kd: 0.416373485215596}
      swing_ankle: {kp: 6.616079098869454, kd: 0.4018509160984256}
      hip_adduction: {kp: 15.623526583839665, kd: 1.1816355024040694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12456343778430405, phi_a_st: 0.06548639760416824, dphi_b: -0.17919104370377617, dphi_k_st: 0.16643016264933255, dphi_k_sw: 0.07391482363031261, dphi_a_st: 0.037291619276754055, bias: -0.2553518297791608}
      inter_leg: {phi_t_st: 0.2652068719948559, phi_il: -0.057094931222053044, phi_k_st: 0.044135268790303064, phi_k_sw: -0.10767269907450966, phi_a_st: 0.17683133869360215, dphi_il: -0.43138429896400454, bias: 0.8067179372571188}
      stance_knee: {phi_k_st: -0.05747523626754848, dphi_k_st: -0.023715144444735943, bias: 0.03693194587321853}
      swing_knee: {phi_k_sw: 0.11659096071396068, dphi_k_sw: 0.010041586607118073, bias: -0.1977679128504489}
      stance_ankle: {phi_b: 0.1012285401547772, phi_k_st: 0.0029185866031888495, phi_a_st: 0.16653764394431567, phi_a_sw: 0.11486131984381721, dphi_t_st: 0.04912205704793654, dphi_il: 0.08093465393949874, dphi_k_st: -0.1103888835884575, dphi_a_st: 0.029227023086121223, dphi_a_sw: 0.025162425748301662, bias: -0.42107126919040744}
      swing_ankle: {phi_a_sw: 0.04467499767324393, dphi_a_sw: 0.17356779516359527, bias: 0.045185337735206055}
      hip_adduction: {phi_a_st: 0.07148655703041706, dphi_a_st: 0.03449937827731063, phi_roll: 0.05035823388736215, phi_yaw: -0.10220345006774002, phi_add: 0.18093351194923854, dphi_roll: 0.34625633977402287, dphi_yaw: 0.1240601912738263, dphi_add: -0.040665209725958086, bias: 0.13707908237800936}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9869276519272988, inter_leg: 1.0273990263590738, stance_knee: 1.028025960159006, swing_knee: 1.0445049491151952, stance_ankle: 0.9788152866693084, swing_ankle: 0.9305816211569711, hip_adduction: 1.0471488024872249}
    pd_gains:
      upper_body: {kp: 36.79409781665361, kd: 1.10643512325688}
      inter_leg: {kp: 28.14333396543225, kd: 0.33325892329486456}
      stance_knee: {kp: 39.60695663476714, kd: 1.0949889866583327}
      swing_knee: {kp: 2.5907211164591457, kd: 0.057365187382225805}
      stance_ankle: {kp: 34.346855080930496, kd: 0.44526658041701306}
      swing_ankle: {kp: 6.664855670826402, kd: 0.3868666850528528}
      hip_adduction: {kp: 15.616081425440687, kd: 1.1204930134923965}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12479996763628756, phi_a_st: 0.10010973780651858, dphi_b: -0.16338600729858133, dphi_k_st: 0.17049599152276287, dphi_k_sw: 0.09074957553589927, dphi_a_st: 0.0003249344448059289, bias: -0.2752931111730772}
      inter_leg: {phi_t_st: 0.21100364467484464, phi_il: -0.08366678654396492, phi_k_st: 0.09339577889498167, phi_k_sw: -0.11510247435261567, phi_a_st: 0.1310615739862979, dphi_il: -0.4135718818326475, bias: 0.7796000354094732}
      stance_knee: {phi_k_st: -0.024043450062036273, dphi_k_st: 0.005168755959082476, bias: 0.05222222327860327}
      swing_knee: {phi_k_sw: 0.11589157191115751, dphi_k_sw: -0.04804751039850667, bias: -0.18515071334040265}
      stance_ankle: {phi_b: 0.08631402493700799, phi_k_st: -0.013000667008778779, phi_a_st: 0.16514859375341984, phi_a_sw: 0.14581282560896908, dphi_t_st: 0.03197091236730305, dphi_il: 0.08792598177651748, dphi_k_st: -0.11028715988653669, dphi_a_st: 0.03415827746847137, dphi_a_sw: 0.020360177118453462, bias: -0.4071432474321109}
      swing_ankle: {phi_a_sw: 0.06761880415335225, dphi_a_sw: 0.1658027195402557, bias: 0.04335901709766321}
      hip_adduction: {phi_a_st: 0.031313596088285475, dphi_a_st: 0.04543016747111675, phi_roll: 0.04621274954974056, phi_yaw: -0.09304266509329916, phi_add: 0.1841568285072678, dphi_roll: 0.3843724584116186, dphi_yaw: 0.0704944769753751, dphi_add: -0.04397938246378904, bias: 0.16594913218176063}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932263388602309, inter_leg: 1.0261559603737498, stance_knee: 1.0373065099406882, swing_knee: 1.0974647144633751, stance_ankle: 0.9587624373030129, swing_ankle: 0.9318461930784583, hip_adduction: 1.0475147974736947}
    pd_gains:
      upper_body: {kp: 36.778821458566526, kd: 1.09792347824845}
      inter_leg: {kp: 28.142928264557153, kd: 0.32851000396758395}
      stance_knee: {kp: 39.60829796775654, kd: 1.1184918012625014}
      swing_knee: {kp: 2.5860423405376656, kd: 0.05613039172361542}
      stance_ankle: {kp: 34.338914803078346, kd: 0.4373469763712366}
      swing_ankle: {kp: 6.655156801151414, kd: 0.3876995245894639}
      hip_adduction: {kp: 15.607612418961518, kd: 1.120866441463943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1304224847898224, phi_a_st: 0.09284818210580835, dphi_b: -0.17587500316522736, dphi_k_st: 0.1555144479180092, dphi_k_sw: 0.08069693944973796, dphi_a_st: 0.03656063368680102, bias: -0.26867092389195607}
      inter_leg: {phi_t_st: 0.2238163678275084, phi_il: -0.06067304980338809, phi_k_st: 0.05121715249675158, phi_k_sw: -0.09819501044675442, phi_a_st: 0.1372355192408125, dphi_il: -0.40057632709592755, bias: 0.801843905411473}
      stance_knee: {phi_k_st: -0.04513477514735156, dphi_k_st: -0.015557835976311673, bias: 0.03655946589223946}
      swing_knee: {phi_k_sw: 0.15874975663324634, dphi_k_sw: 0.018363951623585464, bias: -0.24204185917783735}
      stance_ankle: {phi_b: 0.09232517628260974, phi_k_st: -0.0027182113448370516, phi_a_st: 0.14694112767772347, phi_a_sw: 0.1381523125351867, dphi_t_st: 0.03544526740222523, dphi_il: 0.09780799757262809, dphi_k_st: -0.1428181063702451, dphi_a_st: 0.0300839540477296, dphi_a_sw: 0.03692822124762242, bias: -0.4192534517756129}
      swing_ankle: {phi_a_sw: 0.0526494015469104, dphi_a_sw: 0.15910586720596412, bias: 0.06082894362819487}
      hip_adduction: {phi_a_st: 0.07626796199544518, dphi_a_st: 0.014715606589484112, phi_roll: 0.06378190331395714, phi_yaw: -0.08392731266247236, phi_add: 0.1704959056199836, dphi_roll: 0.3516363759541511, dphi_yaw: 0.07655475820846804, dphi_add: -0.030424997911919063, bias: 0.1436704105449898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493024802272694, inter_leg: 1.0007231956338574, stance_knee: 1.0472933179142505, swing_knee: 1.0421907923472937, stance_ankle: 1.0015372863586616, swing_ankle: 0.8762394567180037, hip_adduction: 1.024309860136007}
    pd_gains:
      upper_body: {kp: 36.75818245626804, kd: 1.1142894548408542}
      inter_leg: {kp: 28.147708211922716, kd: 0.3313405081770258}
      stance_knee: {kp: 39.62693768218015, kd: 1.0600953344229105}
      swing_knee: {kp: 2.597147643093666, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.367546928442096, kd: 0.41609523433385737}
      swing_ankle: {kp: 6.679036693228558, kd: 0.3414479432973493}
      hip_adduction: {kp: 15.614880783607497, kd: 1.1337130368388295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13686972385821852, phi_a_st: 0.08963360339539286, dphi_b: -0.17352023792717564, dphi_k_st: 0.14924449522737154, dphi_k_sw: 0.059526690173916194, dphi_a_st: 0.03597545982531829, bias: -0.2707530783498634}
      inter_leg: {phi_t_st: 0.21716790818111467, phi_il: -0.09100912361666327, phi_k_st: 0.05545310137963295, phi_k_sw: -0.11186857938656292, phi_a_st: 0.13585566157778486, dphi_il: -0.43287342103559645, bias: 0.7872255048256498}
      stance_knee: {phi_k_st: -0.06343954633102518, dphi_k_st: -0.008120368403577428, bias: 0.010510879043424858}
      swing_knee: {phi_k_sw: 0.06624090231254846, dphi_k_sw: -0.008237505405597034, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.09346692883567931, phi_k_st: 0.002566579844109687, phi_a_st: 0.16302613472713545, phi_a_sw: 0.11991021230330712, dphi_t_st: 0.03713674129418235, dphi_il: 0.06910627245512627, dphi_k_st: -0.1053278000325996, dphi_a_st: 0.017009850762321713, dphi_a_sw: 0.04115334761161988, bias: -0.4079877037197799}
      swing_ankle: {phi_a_sw: 0.055835568738943187, dphi_a_sw: 0.1938914260893977, bias: 0.04409864601716159}
      hip_adduction: {phi_a_st: 0.031610519970647705, dphi_a_st: 0.02758707738334058, phi_roll: 0.035892786354718854, phi_yaw: -0.07670872975375728, phi_add: 0.17502922017919892, dphi_roll: 0.35313030088641556, dphi_yaw: 0.06530650326774459, dphi_add: -0.014401983803638042, bias: 0.1683579211961289}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9496479054138757, inter_leg: 1.0195377327714958, stance_knee: 1.0281254664411061, swing_knee: 1.054580060510348, stance_ankle: 0.977711927436008, swing_ankle: 0.884092832957935, hip_adduction: 1.037262520042905}
    pd_gains:
      upper_body: {kp: 36.7722341094663, kd: 1.1144918778742758}
      inter_leg: {kp: 28.132971843447216, kd: 0.3371351875774842}
      stance_knee: {kp: 39.62241742515886, kd: 1.0984226155257564}
      swing_knee: {kp: 2.5787791725626783, kd: 0.041837213553796056}
      stance_ankle: {kp: 34.32803082848549, kd: 0.4384318067366113}
      swing_ankle: {kp: 6.674450186821216, kd: 0.4086216642453904}
      hip_adduction: {kp: 15.595060583468934, kd: 1.1260990567513967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1296644779337701, phi_a_st: 0.04869263017010124, dphi_b: -0.18335629023813074, dphi_k_st: 0.1419180097031197, dphi_k_sw: 0.09700088677583782, dphi_a_st: 0.03963968778724311, bias: -0.2772461488921492}
      inter_leg: {phi_t_st: 0.201485127508661, phi_il: -0.060373701681248365, phi_k_st: 0.08114278825314157, phi_k_sw: -0.12187584671947192, phi_a_st: 0.14068691699091831, dphi_il: -0.43299034416861737, bias: 0.7942096794180625}
      stance_knee: {phi_k_st: -0.02329526437564719, dphi_k_st: -0.023176213522010936, bias: 0.03810097348288243}
      swing_knee: {phi_k_sw: 0.13977294439482302, dphi_k_sw: 0.014650372052285983, bias: -0.2388162670685893}
      stance_ankle: {phi_b: 0.07557180169404247, phi_k_st: -0.009314301294910742, phi_a_st: 0.15433776963759765, phi_a_sw: 0.14367455644399882, dphi_t_st: 0.04719825584827317, dphi_il: 0.08927554810803337, dphi_k_st: -0.08800394434247649, dphi_a_st: 0.02481036115716445, dphi_a_sw: 0.0038471215761755337, bias: -0.4061581435445858}
      swing_ankle: {phi_a_sw: 0.019444664394892678, dphi_a_sw: 0.19082738842768707, bias: 0.023826156317255157}
      hip_adduction: {phi_a_st: 0.0473134162386416, dphi_a_st: 0.06958032947644044, phi_roll: 0.05319712932282554, phi_yaw: -0.11424454002275014, phi_add: 0.15840215463910012, dphi_roll: 0.39514369257232934, dphi_yaw: 0.08752278199944648, dphi_add: -0.012019334742391134, bias: 0.17257212836791525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261031373787506, inter_leg: 1.0365924323959694, stance_knee: 1.0232943367254874, swing_knee: 1.0506717522001374, stance_ankle: 0.9763930242350236, swing_ankle: 0.9190811034131089, hip_adduction: 1.0324716484080079}
    pd_gains:
      upper_body: {kp: 36.76465815961276, kd: 1.1160926535535138}
      inter_leg: {kp: 28.13610959790348, kd: 0.3014281548043019}
      stance_knee: {kp: 39.61337907782975, kd: 1.1162107585012528}
      swing_knee: {kp: 2.5786601720379974, kd: 0.057124176686463614}
      stance_ankle: {kp: 34.334116529382946, kd: 0.4345542281430841}
      swing_ankle: {kp: 6.678366941522656, kd: 0.3586640532547502}
      hip_adduction: {kp: 15.624303408376983, kd: 1.1297746923324972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14109518947698393, phi_a_st: 0.08135804267836307, dphi_b: -0.17535970021869368, dphi_k_st: 0.15381990623060807, dphi_k_sw: 0.09200971918440992, dphi_a_st: 0.03175890423046915, bias: -0.26971799999347984}
      inter_leg: {phi_t_st: 0.22318618066406204, phi_il: -0.05189340850429616, phi_k_st: 0.07529709211231377, phi_k_sw: -0.12716715235395695, phi_a_st: 0.1499881390761432, dphi_il: -0.4224715712797569, bias: 0.7916585237889259}
      stance_knee: {phi_k_st: -0.020065405576135197, dphi_k_st: -0.04149908970904223, bias: 0.027092845826702894}
      swing_knee: {phi_k_sw: 0.1447907242665706, dphi_k_sw: 0.015284706506716268, bias: -0.23640886612042566}
      stance_ankle: {phi_b: 0.08072763402167425, phi_k_st: 0.00011555017391468546, phi_a_st: 0.1525907993830795, phi_a_sw: 0.13951448881851192, dphi_t_st: 0.032344349422413744, dphi_il: 0.07863116824700496, dphi_k_st: -0.0819088797191404, dphi_a_st: 0.03081077791092409, dphi_a_sw: 0.026785510818230378, bias: -0.4037274856699168}
      swing_ankle: {phi_a_sw: 0.06475136959855296, dphi_a_sw: 0.20817528848549988, bias: 0.045054478073819376}
      hip_adduction: {phi_a_st: 0.052419472784605, dphi_a_st: 0.0771790584937681, phi_roll: 0.05594957284770464, phi_yaw: -0.09703945081544316, phi_add: 0.161943201578272, dphi_roll: 0.3512366039150519, dphi_yaw: 0.07717334714366893, dphi_add: -0.006341398146512792, bias: 0.16658064319691354}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194643759565856, inter_leg: 1.0431159812091597, stance_knee: 1.0379154067904768, swing_knee: 1.0524671908710914, stance_ankle: 0.9689469346775735, swing_ankle: 0.8912984129172137, hip_adduction: 1.0267152287232735}
    pd_gains:
      upper_body: {kp: 36.778097431950066, kd: 1.0759789965040136}
      inter_leg: {kp: 28.098373618932488, kd: 0.31399739374203417}
      stance_knee: {kp: 39.598363710831244, kd: 1.0951720101353488}
      swing_knee: {kp: 2.539527744284301, kd: 0.06096144829761432}
      stance_ankle: {kp: 34.33654504315487, kd: 0.4446640114119538}
      swing_ankle: {kp: 6.661437226618144, kd: 0.34795798179912385}
      hip_adduction: {kp: 15.594445779680708, kd: 1.1161606975947975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13897198989720433, phi_a_st: 0.04730625880301449, dphi_b: -0.1741849149427562, dphi_k_st: 0.16976351234421283, dphi_k_sw: 0.08955954337577952, dphi_a_st: 0.023225497470325637, bias: -0.2608480402385304}
      inter_leg: {phi_t_st: 0.1944676726130437, phi_il: -0.06832871891026866, phi_k_st: 0.08031847725635378, phi_k_sw: -0.12240715051632348, phi_a_st: 0.14606553727053354, dphi_il: -0.42901415497111495, bias: 0.8141378191749012}
      stance_knee: {phi_k_st: -0.02197334419299926, dphi_k_st: -0.019629494221798424, bias: 0.03518498745625653}
      swing_knee: {phi_k_sw: 0.11478058527940276, dphi_k_sw: 0.013039077589243636, bias: -0.24627356944785025}
      stance_ankle: {phi_b: 0.10880593154130379, phi_k_st: -0.004168341489154907, phi_a_st: 0.1413591227203523, phi_a_sw: 0.13930979798312332, dphi_t_st: 0.03352872073414314, dphi_il: 0.09423694661819003, dphi_k_st: -0.08115089775112844, dphi_a_st: 0.017257090709130347, dphi_a_sw: 0.047567612031097536, bias: -0.40315113093715765}
      swing_ankle: {phi_a_sw: 0.018348661549599233, dphi_a_sw: 0.18966336843601916, bias: 0.03671641416799576}
      hip_adduction: {phi_a_st: 0.015417311558224789, dphi_a_st: 0.052162350333331296, phi_roll: 0.031848984633132425, phi_yaw: -0.07758684848030803, phi_add: 0.17464091200772083, dphi_roll: 0.37840598838899525, dphi_yaw: 0.0759727127538576, dphi_add: -0.03278496848510776, bias: 0.154512586682303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9511193713688187, inter_leg: 1.0619338737579977, stance_knee: 1.0108935360066529, swing_knee: 1.1050099212020108, stance_ankle: 0.9741303719248874, swing_ankle: 0.8847611259687169, hip_adduction: 1.0414820199299537}
    pd_gains:
      upper_body: {kp: 36.789028465225925, kd: 1.0784767393736203}
      inter_leg: {kp: 28.14736266743076, kd: 0.30167583215178234}
      stance_knee: {kp: 39.628671951852056, kd: 1.1132674159782272}
      swing_knee: {kp: 2.5746537015845585, kd: 0.039565383784099246}
      stance_ankle: {kp: 34.34018417005883, kd: 0.4366114069632038}
      swing_ankle: {kp: 6.653696767434714, kd: 0.42219165181767304}
      hip_adduction: {kp: 15.603307813141495, kd: 1.137959995354219}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1212744621827562, phi_a_st: 0.05495291811059578, dphi_b: -0.16795891104955435, dphi_k_st: 0.1634652514575364, dphi_k_sw: 0.06585712127703708, dphi_a_st: 0.03878312734026643, bias: -0.2739294383337059}
      inter_leg: {phi_t_st: 0.22543753797884827, phi_il: -0.0718873943652388, phi_k_st: 0.07726189160900193, phi_k_sw: -0.11347449495514483, phi_a_st: 0.14782578379480132, dphi_il: -0.4108729910601061, bias: 0.798549090563493}
      stance_knee: {phi_k_st: -0.017414172300049796, dphi_k_st: -0.032737527510995804, bias: 0.04018797936115619}
      swing_knee: {phi_k_sw: 0.15718749137145857, dphi_k_sw: -0.0028369975914542614, bias: -0.25754098166971284}
      stance_ankle: {phi_b: 0.08490648508174929, phi_k_st: 0.0008323231962277622, phi_a_st: 0.1694219686654192, phi_a_sw: 0.09497902660739668, dphi_t_st: 0.028666747928861154, dphi_il: 0.07940877656527656, dphi_k_st: -0.11118365224030134, dphi_a_st: 0.02010985102409591, dphi_a_sw: 0.03493894890714983, bias: -0.39998514945811303}
      swing_ankle: {phi_a_sw: 0.0668617001064517, dphi_a_sw: 0.19393886274023966, bias: 0.01579010026945088}
      hip_adduction: {phi_a_st: 0.07607943306979578, dphi_a_st: 0.03144155766364781, phi_roll: 0.059546317119351856, phi_yaw: -0.08802707303174478, phi_add: 0.1648418808058768, dphi_roll: 0.3495867624011181, dphi_yaw: 0.07243977177634452, dphi_add: -0.04211763068882975, bias: 0.1683256500360923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251928582459052, inter_leg: 1.0612713197937145, stance_knee: 1.0370533915761873, swing_knee: 1.091746769491809, stance_ankle: 0.989220439362406, swing_ankle: 0.8814344226943234, hip_adduction: 1.0253973993606933}
    pd_gains:
      upper_body: {kp: 36.75132179584715, kd: 1.0803717576456002}
      inter_leg: {kp: 28.078087061995394, kd: 0.33551485724518454}
      stance_knee: {kp: 39.622922478411226, kd: 1.0872992994532509}
      swing_knee: {kp: 2.5959809388962736, kd: 0.06314172039587031}
      stance_ankle: {kp: 34.35788236364989, kd: 0.45044260628119137}
      swing_ankle: {kp: 6.662230433134708, kd: 0.38018945705007134}
      hip_adduction: {kp: 15.622445575791216, kd: 1.1268832857045674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13494175380898996, phi_a_st: 0.047873910605109635, dphi_b: -0.16200526127146397, dphi_k_st: 0.16757952259680944, dphi_k_sw: 0.08357059051840046, dphi_a_st: 0.03546852865108164, bias: -0.26842219732429917}
      inter_leg: {phi_t_st: 0.2221666661880264, phi_il: -0.09238790624042795, phi_k_st: 0.0756423337049518, phi_k_sw: -0.11740312909725101, phi_a_st: 0.13409128968423564, dphi_il: -0.38391327755385196, bias: 0.7816308975270765}
      stance_knee: {phi_k_st: -0.034481078628547185, dphi_k_st: 0.007310849611003557, bias: 0.046713448142567275}
      swing_knee: {phi_k_sw: 0.15380515502226763, dphi_k_sw: -0.041640320854106266, bias: -0.19020033689173194}
      stance_ankle: {phi_b: 0.08995524315495393, phi_k_st: -0.0007725046797105303, phi_a_st: 0.17031564320670117, phi_a_sw: 0.13750593378003115, dphi_t_st: 0.0743525222395734, dphi_il: 0.09480151467584694, dphi_k_st: -0.10841917175717944, dphi_a_st: 0.02490115472728831, dphi_a_sw: 0.02018940378832136, bias: -0.39853300482462883}
      swing_ankle: {phi_a_sw: 0.035785869686733404, dphi_a_sw: 0.17110874968050227, bias: 0.025408785965244207}
      hip_adduction: {phi_a_st: 0.0698568016126014, dphi_a_st: 0.031032456572672937, phi_roll: 0.04808137967951812, phi_yaw: -0.08127906497935206, phi_add: 0.1529719979609788, dphi_roll: 0.34592819368442795, dphi_yaw: 0.08081680194840671, dphi_add: -0.03904591699733664, bias: 0.16755968742328042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926250606825255, inter_leg: 1.061109352363045, stance_knee: 1.040548688479624, swing_knee: 1.0945398974534473, stance_ankle: 0.9554963829256514, swing_ankle: 0.8969968217117947, hip_adduction: 1.0386711403383726}
    pd_gains:
      upper_body: {kp: 36.74065613430839, kd: 1.0725295519478317}
      inter_leg: {kp: 28.09559518112727, kd: 0.2960359217017566}
      stance_knee: {kp: 39.64304729641106, kd: 1.0840588117295598}
      swing_knee: {kp: 2.5269054683226795, kd: 0.06318218311208658}
      stance_ankle: {kp: 34.34262865582375, kd: 0.42134325418028473}
      swing_ankle: {kp: 6.6500057039006375, kd: 0.3956245307484818}
      hip_adduction: {kp: 15.618142682820634, kd: 1.1304535749536342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11702279681278578, phi_a_st: 0.043981986754108256, dphi_b: -0.15898221108401628, dphi_k_st: 0.162524445270402, dphi_k_sw: 0.09425100866610288, dphi_a_st: 0.03732852434578653, bias: -0.2667914484727981}
      inter_leg: {phi_t_st: 0.22501533367217497, phi_il: -0.04776381362449835, phi_k_st: 0.08108862637727113, phi_k_sw: -0.1019902864622106, phi_a_st: 0.14551747322596917, dphi_il: -0.41130549029319996, bias: 0.7923391097100141}
      stance_knee: {phi_k_st: -0.04595416607807815, dphi_k_st: -0.038963281091937293, bias: 0.032943734992231716}
      swing_knee: {phi_k_sw: 0.14998004235805346, dphi_k_sw: 0.007129025211120591, bias: -0.21887919935041347}
      stance_ankle: {phi_b: 0.09466391006027317, phi_k_st: 0.01596162647819376, phi_a_st: 0.14709089304117112, phi_a_sw: 0.12333278137188765, dphi_t_st: 0.06350427987928545, dphi_il: 0.09254912353121413, dphi_k_st: -0.14044731511752456, dphi_a_st: 0.0361938483647147, dphi_a_sw: 0.002436927698675863, bias: -0.4156459265763942}
      swing_ankle: {phi_a_sw: 0.02991137633897558, dphi_a_sw: 0.16741592858113916, bias: 0.04139545548961929}
      hip_adduction: {phi_a_st: 0.081017544010908, dphi_a_st: 0.023372507491983337, phi_roll: 0.03285040595359169, phi_yaw: -0.07890460794638879, phi_add: 0.15802832213754542, dphi_roll: 0.3608967293812173, dphi_yaw: 0.09191194041174879, dphi_add: -0.0425145218362942, bias: 0.15685157667711125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489330154569038, inter_leg: 1.0476098081983718, stance_knee: 1.0398132452369826, swing_knee: 1.0384800262609717, stance_ankle: 0.9743949676784213, swing_ankle: 0.9014921203468284, hip_adduction: 1.0284473218237}
    pd_gains:
      upper_body: {kp: 36.755748034987036, kd: 1.0885093687031082}
      inter_leg: {kp: 28.143164531611127, kd: 0.3347378464002739}
      stance_knee: {kp: 39.62110131259405, kd: 1.1174517234036399}
      swing_knee: {kp: 2.5802449026413985, kd: 0.04422501123426811}
      stance_ankle: {kp: 34.33536580083597, kd: 0.41198776851143215}
      swing_ankle: {kp: 6.659742400505088, kd: 0.3725981937219714}
      hip_adduction: {kp: 15.61758215096254, kd: 1.1374438077245694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13646138588354545, phi_a_st: 0.07743751477113427, dphi_b: -0.18971809334321543, dphi_k_st: 0.14653899132712295, dphi_k_sw: 0.08927604627272988, dphi_a_st: 0.03404432238786597, bias: -0.264295407224463}
      inter_leg: {phi_t_st: 0.21376775287924407, phi_il: -0.063131397007919, phi_k_st: 0.04314555716068642, phi_k_sw: -0.08766965526270352, phi_a_st: 0.14197446918186588, dphi_il: -0.41145942557324683, bias: 0.7956353443024641}
      stance_knee: {phi_k_st: -0.056966422885680164, dphi_k_st: -0.025466835032445262, bias: 0.035515704070064304}
      swing_knee: {phi_k_sw: 0.06679795519971186, dphi_k_sw: -0.003692916326428982, bias: -0.23577559351367092}
      stance_ankle: {phi_b: 0.09870573211590228, phi_k_st: -0.0009085578795837274, phi_a_st: 0.1662697743601835, phi_a_sw: 0.15047078209349055, dphi_t_st: 0.036871414741949486, dphi_il: 0.07119427078544348, dphi_k_st: -0.08830102254628493, dphi_a_st: 0.026873648576942, dphi_a_sw: 0.03619018541387323, bias: -0.4095596378784914}
      swing_ankle: {phi_a_sw: 0.016852910418963994, dphi_a_sw: 0.1923392917733625, bias: 0.0373145593518684}
      hip_adduction: {phi_a_st: 0.038097684792181494, dphi_a_st: 0.07205878575429724, phi_roll: 0.06735242121521967, phi_yaw: -0.08162917280787554, phi_add: 0.1787020187191295, dphi_roll: 0.4151739509025589, dphi_yaw: 0.07686768972165234, dphi_add: -0.043877262909459445, bias: 0.16596122072857142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9447709634490861, inter_leg: 1.0522874413417667, stance_knee: 1.0447590920446106, swing_knee: 1.0926169603771383, stance_ankle: 0.9702250415740364, swing_ankle: 0.8898578334331793, hip_adduction: 1.0494441797934224}
    pd_gains:
      upper_body: {kp: 36.75101481145432, kd: 1.1107207351255046}
      inter_leg: {kp: 28.17259331948614, kd: 0.2806950935456772}
      stance_knee: {kp: 39.65098868939606, kd: 1.093879365205652}
      swing_knee: {kp: 2.575808648727442, kd: 0.0396220001115953}
      stance_ankle: {kp: 34.33938498729314, kd: 0.44332705266833694}
      swing_ankle: {kp: 6.648712987012534, kd: 0.3531140478663871}
      hip_adduction: {kp: 15.609909918813763, kd: 1.1355382884392604}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10385438334969777, phi_a_st: 0.06551667702897103, dphi_b: -0.17286979858486368, dphi_k_st: 0.16704237132378805, dphi_k_sw: 0.06707659397734281, dphi_a_st: 0.04110858284321567, bias: -0.27174950417596266}
      inter_leg: {phi_t_st: 0.20066334525499888, phi_il: -0.08674890152059113, phi_k_st: 0.06822285981381032, phi_k_sw: -0.09752470008972627, phi_a_st: 0.15643131587797918, dphi_il: -0.40180849518245165, bias: 0.8041664382714288}
      stance_knee: {phi_k_st: -0.04901350376317771, dphi_k_st: -0.03238358100628002, bias: 0.0628769768949859}
      swing_knee: {phi_k_sw: 0.07055665547566242, dphi_k_sw: 0.020848838712156727, bias: -0.24848777621304385}
      stance_ankle: {phi_b: 0.10575529730833427, phi_k_st: 0.005155074457638812, phi_a_st: 0.1810979901864866, phi_a_sw: 0.13645594539006387, dphi_t_st: 0.05273320128532337, dphi_il: 0.07633155373319822, dphi_k_st: -0.12398463497011196, dphi_a_st: 0.0492408531155412, dphi_a_sw: 0.022171756551655698, bias: -0.3912057160025908}
      swing_ankle: {phi_a_sw: 0.06672536679905242, dphi_a_sw: 0.18568164465069983, bias: 0.02876208968282302}
      hip_adduction: {phi_a_st: 0.04283343324671038, dphi_a_st: 0.039822105973645334, phi_roll: 0.04277747238574972, phi_yaw: -0.045802196858797634, phi_add: 0.1627809354437513, dphi_roll: 0.3942027704935914, dphi_yaw: 0.13154689702228997, dphi_add: -0.01338897567645016, bias: 0.1657076002532475}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9079317717569768, inter_leg: 1.0275682622040698, stance_knee: 1.0580730102379698, swing_knee: 1.0714474282504907, stance_ankle: 0.9736946589788157, swing_ankle: 0.8669404930645479, hip_adduction: 1.02870552793444}
    pd_gains:
      upper_body: {kp: 36.7830472990112, kd: 1.1183208090628247}
      inter_leg: {kp: 28.139710616545806, kd: 0.3238636100311671}
      stance_knee: {kp: 39.63113783437542, kd: 1.0836280222416363}
      swing_knee: {kp: 2.602791891476479, kd: 0.059269126047971334}
      stance_ankle: {kp: 34.3595206205373, kd: 0.4280906137366405}
      swing_ankle: {kp: 6.671166699218008, kd: 0.34602971323503007}
      hip_adduction: {kp: 15.622585998431257, kd: 1.1430119075077743}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1298536275591586, phi_a_st: 0.07432186938490758, dphi_b: -0.1784796243656038, dphi_k_st: 0.13682716296731925, dphi_k_sw: 0.12801455403178938, dphi_a_st: 0.031050134366505767, bias: -0.2678813386377449}
      inter_leg: {phi_t_st: 0.2069666464766864, phi_il: -0.09390666691371594, phi_k_st: 0.06416750128912808, phi_k_sw: -0.11957725192736203, phi_a_st: 0.1320477429027562, dphi_il: -0.4355481143007644, bias: 0.7917276664778272}
      stance_knee: {phi_k_st: -0.039209248334252815, dphi_k_st: 0.005361914022625152, bias: 0.005243944673058728}
      swing_knee: {phi_k_sw: 0.12373940636197053, dphi_k_sw: -0.0009436774406706341, bias: -0.23202712881327836}
      stance_ankle: {phi_b: 0.13044121709980563, phi_k_st: -0.002492647001141464, phi_a_st: 0.1575765603611489, phi_a_sw: 0.11795971715721652, dphi_t_st: 0.045631872462537956, dphi_il: 0.09451050889355844, dphi_k_st: -0.10774737842118688, dphi_a_st: 0.011292256148994054, dphi_a_sw: 0.049250999434527154, bias: -0.4082402914688362}
      swing_ankle: {phi_a_sw: 0.048695531425885064, dphi_a_sw: 0.15504459764784684, bias: 0.01947709500812337}
      hip_adduction: {phi_a_st: 0.06899905862656057, dphi_a_st: 0.04536264034908388, phi_roll: 0.052767098451537896, phi_yaw: -0.10138873616015091, phi_add: 0.1611560337088719, dphi_roll: 0.3751218535511304, dphi_yaw: 0.12663605161019476, dphi_add: -0.01766273557968706, bias: 0.17899204330651572}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9664409107498863, inter_leg: 1.0500626130490973, stance_knee: 1.015594461779143, swing_knee: 1.0704764299993597, stance_ankle: 0.9899829972466649, swing_ankle: 0.882177921987827, hip_adduction: 1.0293509527389573}
    pd_gains:
      upper_body: {kp: 36.76581524666981, kd: 1.073667253805435}
      inter_leg: {kp: 28.154794589064096, kd: 0.2586483338153037}
      stance_knee: {kp: 39.60241107291834, kd: 1.1016440853344605}
      swing_knee: {kp: 2.589714626741389, kd: 0.056814854402293814}
      stance_ankle: {kp: 34.34072264246893, kd: 0.43220216649536863}
      swing_ankle: {kp: 6.635715063673093, kd: 0.3534474221831075}
      hip_adduction: {kp: 15.618362092062902, kd: 1.11692464946251}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13590725798547804, phi_a_st: 0.06298576049927154, dphi_b: -0.173516542967116, dphi_k_st: 0.16035862508835375, dphi_k_sw: 0.09882695333905768, dphi_a_st: 0.038126213659998694, bias: -0.2632515740738991}
      inter_leg: {phi_t_st: 0.22161243531469915, phi_il: -0.08864728504008026, phi_k_st: 0.08849176245230196, phi_k_sw: -0.11655355778740246, phi_a_st: 0.14573571746494604, dphi_il: -0.4086938831686186, bias: 0.8118079196693433}
      stance_knee: {phi_k_st: -0.01947196171056534, dphi_k_st: -0.01342374928933789, bias: 0.03572383609898904}
      swing_knee: {phi_k_sw: 0.1287697302529461, dphi_k_sw: -0.0004827751679013772, bias: -0.2141101211481313}
      stance_ankle: {phi_b: 0.10158624670535421, phi_k_st: 0.00041701646758463906, phi_a_st: 0.1735987705014714, phi_a_sw: 0.09668521786434126, dphi_t_st: 0.05257735358325112, dphi_il: 0.08055564507085203, dphi_k_st: -0.11609727945775006, dphi_a_st: 0.016423986406211333, dphi_a_sw: 0.021525344862613947, bias: -0.39742833009468154}
      swing_ankle: {phi_a_sw: 0.07349192607462186, dphi_a_sw: 0.1924724739741024, bias: 0.047575402279611184}
      hip_adduction: {phi_a_st: 0.031599222556519944, dphi_a_st: 0.04128694498483446, phi_roll: 0.038609228845896446, phi_yaw: -0.09801496122751581, phi_add: 0.14710427286881078, dphi_roll: 0.373287936257753, dphi_yaw: 0.07559201280671525, dphi_add: 0.006565066721360008, bias: 0.1554966351228429}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088003261990327, inter_leg: 1.0529958888672386, stance_knee: 1.0139011458434848, swing_knee: 1.0721585189608036, stance_ankle: 0.987192601370194, swing_ankle: 0.9015721442017641, hip_adduction: 1.0278897335936426}
    pd_gains:
      upper_body: {kp: 36.78207777678964, kd: 1.0973728071371616}
      inter_leg: {kp: 28.13106664165081, kd: 0.3168094727123231}
      stance_knee: {kp: 39.619506789384076, kd: 1.0817080224016178}
      swing_knee: {kp: 2.5926766697021324, kd: 0.046145655176592845}
      stance_ankle: {kp: 34.35941665928811, kd: 0.4401018427138648}
      swing_ankle: {kp: 6.660177541434996, kd: 0.35860456134904245}
      hip_adduction: {kp: 15.625009674619943, kd: 1.1542611675746888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13659492182660768, phi_a_st: 0.07680144204738386, dphi_b: -0.1771122331642631, dphi_k_st: 0.14004820002761653, dphi_k_sw: 0.08563353493146432, dphi_a_st: 0.011026203111843236, bias: -0.2720296302702312}
      inter_leg: {phi_t_st: 0.20915492151804804, phi_il: -0.07811526625056356, phi_k_st: 0.09010188201269126, phi_k_sw: -0.11872630804414414, phi_a_st: 0.1426268119590519, dphi_il: -0.42826089877718987, bias: 0.7879320036534619}
      stance_knee: {phi_k_st: -0.03676252197901067, dphi_k_st: -0.005402945277040234, bias: 0.022697367107054073}
      swing_knee: {phi_k_sw: 0.13021855693642714, dphi_k_sw: 0.015758372808929416, bias: -0.23364688514540777}
      stance_ankle: {phi_b: 0.10010806096811525, phi_k_st: 0.0009415974934784094, phi_a_st: 0.1624172574537139, phi_a_sw: 0.13276122092429582, dphi_t_st: 0.046365613319672004, dphi_il: 0.09716207995518979, dphi_k_st: -0.10748257962574433, dphi_a_st: 0.012987485009923798, dphi_a_sw: 0.05258624744513832, bias: -0.4183043535746319}
      swing_ankle: {phi_a_sw: 0.06717325206514448, dphi_a_sw: 0.20132234242826857, bias: 0.038057450225684866}
      hip_adduction: {phi_a_st: 0.016574257853445136, dphi_a_st: 0.06210669091295415, phi_roll: 0.06898201457755179, phi_yaw: -0.09461070050717674, phi_add: 0.15416308232283377, dphi_roll: 0.37162481708129075, dphi_yaw: 0.11862556099021615, dphi_add: -0.011306655670133834, bias: 0.18293326375256455}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261217345112107, inter_leg: 1.0569174301449964, stance_knee: 1.0416137927819928, swing_knee: 1.0893658349760995, stance_ankle: 0.9577613005226416, swing_ankle: 0.8733944677066773, hip_adduction: 1.028660567353247}
    pd_gains:
      upper_body: {kp: 36.775924177281354, kd: 1.094321946884111}
      inter_leg: {kp: 28.107538052425387, kd: 0.2977702274676773}
      stance_knee: {kp: 39.613362416415, kd: 1.0892922917633998}
      swing_knee: {kp: 2.5198355321216943, kd: 0.054976486452150586}
      stance_ankle: {kp: 34.34032107992837, kd: 0.4244397397169763}
      swing_ankle: {kp: 6.651093840303239, kd: 0.3837385038229985}
      hip_adduction: {kp: 15.604558621547095, kd: 1.1187339978365896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11736710989989259, phi_a_st: 0.08814881788477934, dphi_b: -0.17930470704289928, dphi_k_st: 0.1625231573796374, dphi_k_sw: 0.08129936851569225, dphi_a_st: 0.03273287373359654, bias: -0.2664144984395154}
      inter_leg: {phi_t_st: 0.22950088182517317, phi_il: -0.03089110679915907, phi_k_st: 0.05781235789771401, phi_k_sw: -0.10718372562316314, phi_a_st: 0.13283121684265609, dphi_il: -0.4054250231309261, bias: 0.7928838058956874}
      stance_knee: {phi_k_st: -0.04872190903906864, dphi_k_st: -0.02139515699705296, bias: 0.032206351456904814}
      swing_knee: {phi_k_sw: 0.11599449780429813, dphi_k_sw: 0.018213631584413706, bias: -0.2298878848694898}
      stance_ankle: {phi_b: 0.09160194497432948, phi_k_st: 0.0031716634698580187, phi_a_st: 0.1527952512532598, phi_a_sw: 0.14348074474353437, dphi_t_st: 0.045405321587642475, dphi_il: 0.0880750011565562, dphi_k_st: -0.14022288696331767, dphi_a_st: 0.03341875578919161, dphi_a_sw: 0.017398227103715237, bias: -0.4233755974511311}
      swing_ankle: {phi_a_sw: 0.05447903314960241, dphi_a_sw: 0.13962630437476387, bias: 0.036859911885590894}
      hip_adduction: {phi_a_st: 0.08146601150139729, dphi_a_st: 0.02592126927328719, phi_roll: 0.0660439349997894, phi_yaw: -0.08310797822521601, phi_add: 0.16379770513665276, dphi_roll: 0.3559177362599163, dphi_yaw: 0.12279763892883944, dphi_add: -0.02665671027418897, bias: 0.17410593576287492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9272667756265428, inter_leg: 1.0571725686141886, stance_knee: 1.0378293129992269, swing_knee: 1.0464991618341217, stance_ankle: 0.9934678795206596, swing_ankle: 0.8850287558899217, hip_adduction: 1.0377238922887237}
    pd_gains:
      upper_body: {kp: 36.78855791899842, kd: 1.0981845884912422}
      inter_leg: {kp: 28.11115597358908, kd: 0.3016978819776668}
      stance_knee: {kp: 39.615150712901176, kd: 1.0737920811645818}
      swing_knee: {kp: 2.5839696036025823, kd: 0.04513985958923015}
      stance_ankle: {kp: 34.34022911729414, kd: 0.439593210527879}
      swing_ankle: {kp: 6.659392679196132, kd: 0.3553361259879636}
      hip_adduction: {kp: 15.620377354156146, kd: 1.1273388346643025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13111109318640718, phi_a_st: 0.08581749190719949, dphi_b: -0.15096365103209297, dphi_k_st: 0.1608140612662167, dphi_k_sw: 0.09644969853421335, dphi_a_st: 0.03380221120418976, bias: -0.25750591176072013}
      inter_leg: {phi_t_st: 0.2615692289010399, phi_il: -0.03129430936633154, phi_k_st: 0.047921260214273606, phi_k_sw: -0.13470778780069068, phi_a_st: 0.1605768537708864, dphi_il: -0.39783160101922743, bias: 0.8070745734985233}
      stance_knee: {phi_k_st: -0.016793804180697845, dphi_k_st: -0.010999952104649206, bias: 0.01772742403447651}
      swing_knee: {phi_k_sw: 0.11433581643983323, dphi_k_sw: 0.010704948998341218, bias: -0.1902290945005603}
      stance_ankle: {phi_b: 0.08429698141797334, phi_k_st: 0.021137015499040717, phi_a_st: 0.18679031652212796, phi_a_sw: 0.13175579256579814, dphi_t_st: 0.040665566368590644, dphi_il: 0.10309441422365075, dphi_k_st: -0.09716582446577661, dphi_a_st: 0.020695011957915087, dphi_a_sw: 0.014247006940822326, bias: -0.39317534055305364}
      swing_ankle: {phi_a_sw: 0.053291254984851, dphi_a_sw: 0.15645343539535184, bias: 0.03260905295944447}
      hip_adduction: {phi_a_st: 0.07827534107253209, dphi_a_st: 0.021897659962733934, phi_roll: 0.05495533763821651, phi_yaw: -0.08414672487851844, phi_add: 0.16264390297258496, dphi_roll: 0.353727252490927, dphi_yaw: 0.13368646156532735, dphi_add: -0.025565703627536494, bias: 0.16948690470299993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238049866937975, inter_leg: 1.0267595212121101, stance_knee: 1.05248286515896, swing_knee: 1.0582567850918059, stance_ankle: 0.9970064851641285, swing_ankle: 0.9040875870698406, hip_adduction: 1.0511572744857285}
    pd_gains:
      upper_body: {kp: 36.766256870265124, kd: 1.08352609060542}
      inter_leg: {kp: 28.135171368825567, kd: 0.32980210792564507}
      stance_knee: {kp: 39.59884826677248, kd: 1.1114493879140082}
      swing_knee: {kp: 2.5809169790183066, kd: 0.048044795539364776}
      stance_ankle: {kp: 34.37296793392662, kd: 0.42349503304217223}
      swing_ankle: {kp: 6.6565079155495885, kd: 0.38415214493609906}
      hip_adduction: {kp: 15.615677893378866, kd: 1.1271215740201823}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1163281188724332, phi_a_st: 0.08759204486487698, dphi_b: -0.1649710493988476, dphi_k_st: 0.1572016348710474, dphi_k_sw: 0.05455435634636227, dphi_a_st: 0.02347436453659637, bias: -0.2615367440767754}
      inter_leg: {phi_t_st: 0.20742896166698294, phi_il: -0.040316597465718654, phi_k_st: 0.0747541829844778, phi_k_sw: -0.11962319747151476, phi_a_st: 0.15183741499953052, dphi_il: -0.41391844487138413, bias: 0.789361540737011}
      stance_knee: {phi_k_st: -0.04787897207063314, dphi_k_st: -0.008382986841816539, bias: 0.05125254878588476}
      swing_knee: {phi_k_sw: 0.15399393328463792, dphi_k_sw: 0.01988087910544098, bias: -0.1913337262432947}
      stance_ankle: {phi_b: 0.09590237693616974, phi_k_st: -0.001322812428012293, phi_a_st: 0.14354195765804137, phi_a_sw: 0.12197507809447164, dphi_t_st: 0.039144112498398345, dphi_il: 0.09664566223983984, dphi_k_st: -0.11365917310051893, dphi_a_st: 0.028450949118117057, dphi_a_sw: 0.029996299797175035, bias: -0.410078736605328}
      swing_ankle: {phi_a_sw: 0.07393540534404251, dphi_a_sw: 0.1530775758319489, bias: 0.06017175732045789}
      hip_adduction: {phi_a_st: 0.04268373046179495, dphi_a_st: 0.026563380028855162, phi_roll: 0.04670178707393874, phi_yaw: -0.08011658413350585, phi_add: 0.16747598970968774, dphi_roll: 0.3495708377887515, dphi_yaw: 0.07080731847952493, dphi_add: -0.04879876202067707, bias: 0.1591492798521653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.972260110132728, inter_leg: 1.0612244027815672, stance_knee: 1.0099759778950552, swing_knee: 1.068517663689991, stance_ankle: 0.9860100529665318, swing_ankle: 0.8816744573416287, hip_adduction: 1.0210131903517263}
    pd_gains:
      upper_body: {kp: 36.7895738610304, kd: 1.0742125862885756}
      inter_leg: {kp: 28.141732964252867, kd: 0.3214885314487585}
      stance_knee: {kp: 39.63683581253237, kd: 1.0996247891743782}
      swing_knee: {kp: 2.586037673134501, kd: 0.04804855755601078}
      stance_ankle: {kp: 34.336962170708695, kd: 0.43949544985709554}
      swing_ankle: {kp: 6.6696756111011615, kd: 0.33694031437851196}
      hip_adduction: {kp: 15.618256124710019, kd: 1.1461376699725276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13045813997372685, phi_a_st: 0.06416845883804612, dphi_b: -0.18709459132019238, dphi_k_st: 0.16920830371689238, dphi_k_sw: 0.08798730785413601, dphi_a_st: 0.03637063930320931, bias: -0.2641957357724748}
      inter_leg: {phi_t_st: 0.22051232612665833, phi_il: -0.07800204440793743, phi_k_st: 0.09236904478743406, phi_k_sw: -0.09921030067751778, phi_a_st: 0.14828289094525274, dphi_il: -0.42331003337104856, bias: 0.8049212909682888}
      stance_knee: {phi_k_st: -0.04187008344910288, dphi_k_st: -0.040014671077487865, bias: 0.06926484655568643}
      swing_knee: {phi_k_sw: 0.12094279803952122, dphi_k_sw: 0.005546138899406367, bias: -0.25291812403468655}
      stance_ankle: {phi_b: 0.09374346469387827, phi_k_st: -0.004020016968928101, phi_a_st: 0.1628581107536794, phi_a_sw: 0.12620253004840665, dphi_t_st: 0.035696889645312466, dphi_il: 0.09175742713214462, dphi_k_st: -0.07803511653747851, dphi_a_st: 0.02371054070595467, dphi_a_sw: 0.012683204127382396, bias: -0.39132168110713916}
      swing_ankle: {phi_a_sw: 0.019056578648890904, dphi_a_sw: 0.1776992681049804, bias: 0.03295370831444934}
      hip_adduction: {phi_a_st: 0.0682257851158021, dphi_a_st: 0.058767519462790234, phi_roll: 0.025636924411013652, phi_yaw: -0.08424517033823468, phi_add: 0.16445292790437022, dphi_roll: 0.3742874160956926, dphi_yaw: 0.14011464286465736, dphi_add: -0.04155759333034412, bias: 0.16557265224341566}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9434567694472192, inter_leg: 1.0560201290344555, stance_knee: 1.0124567389771675, swing_knee: 1.0824453208862872, stance_ankle: 0.9750389652399319, swing_ankle: 0.9043137848130054, hip_adduction: 1.0268690157009293}
    pd_gains:
      upper_body: {kp: 36.77137967680732, kd: 1.0740769361729186}
      inter_leg: {kp: 28.13104459668467, kd: 0.2536686177326024}
      stance_knee: {kp: 39.64741670572344, kd: 1.0928397369365057}
      swing_knee: {kp: 2.573871450666296, kd: 0.04755060744358955}
      stance_ankle: {kp: 34.32124741653099, kd: 0.4523641839987297}
      swing_ankle: {kp: 6.661212785681461, kd: 0.3454849901412257}
      hip_adduction: {kp: 15.619754706358972, kd: 1.128076103696287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1404850945061821, phi_a_st: 0.057117027483055416, dphi_b: -0.1518915596741744, dphi_k_st: 0.1513550976644227, dphi_k_sw: 0.10213287732824222, dphi_a_st: 0.030980088914154675, bias: -0.2568212870697703}
      inter_leg: {phi_t_st: 0.2150203737447124, phi_il: -0.06373795272513895, phi_k_st: 0.05971177568889802, phi_k_sw: -0.11766333241743149, phi_a_st: 0.16278590881281657, dphi_il: -0.41330992853030596, bias: 0.8192735667270477}
      stance_knee: {phi_k_st: -0.03230829109999623, dphi_k_st: -0.016653421036048516, bias: 0.034607460526640994}
      swing_knee: {phi_k_sw: 0.1383713521483351, dphi_k_sw: -0.006314753673112577, bias: -0.23817418298590157}
      stance_ankle: {phi_b: 0.077529988964303, phi_k_st: 0.00553168714954878, phi_a_st: 0.1799252347013034, phi_a_sw: 0.1479747031022798, dphi_t_st: 0.06126007923589212, dphi_il: 0.09197220303867878, dphi_k_st: -0.0721195960291529, dphi_a_st: 0.028754810514089627, dphi_a_sw: 0.0047930181345062885, bias: -0.39980169512867697}
      swing_ankle: {phi_a_sw: 0.07076756804771002, dphi_a_sw: 0.1888928512870966, bias: 0.02120279384434049}
      hip_adduction: {phi_a_st: 0.030991776155963435, dphi_a_st: 0.0031665766838576952, phi_roll: 0.07296153968745038, phi_yaw: -0.054856278433365026, phi_add: 0.15316195449398876, dphi_roll: 0.41192889883521505, dphi_yaw: 0.1290265810430918, dphi_add: -0.0419406498923157, bias: 0.15957108631613615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.958223916996662, inter_leg: 1.059964891701054, stance_knee: 1.0134849012198586, swing_knee: 1.0454538972458045, stance_ankle: 0.9822035943051569, swing_ankle: 0.8836429301635766, hip_adduction: 1.0290126835563205}
    pd_gains:
      upper_body: {kp: 36.7566157535869, kd: 1.0763377451770542}
      inter_leg: {kp: 28.155132085204855, kd: 0.2930423162036512}
      stance_knee: {kp: 39.64510024275602, kd: 1.109968058804393}
      swing_knee: {kp: 2.587604960668051, kd: 0.05619366639288884}
      stance_ankle: {kp: 34.33911119633264, kd: 0.4366431279167642}
      swing_ankle: {kp: 6.667426707800966, kd: 0.41049662001429277}
      hip_adduction: {kp: 15.6146956543379, kd: 1.149703540643422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14501676116309398, phi_a_st: 0.05760379174547901, dphi_b: -0.18606060097921132, dphi_k_st: 0.16479280227870963, dphi_k_sw: 0.08036816175872195, dphi_a_st: 0.0374107027867761, bias: -0.2577461497376223}
      inter_leg: {phi_t_st: 0.21981673614086572, phi_il: -0.08889772462425605, phi_k_st: 0.06739465307529639, phi_k_sw: -0.08866841772400072, phi_a_st: 0.15629332381299924, dphi_il: -0.4219222512566682, bias: 0.7918018631670818}
      stance_knee: {phi_k_st: -0.027408185487466395, dphi_k_st: -0.03195444361392481, bias: 0.05920099430417562}
      swing_knee: {phi_k_sw: 0.12594983576859178, dphi_k_sw: 0.019240726398997387, bias: -0.2444087181288639}
      stance_ankle: {phi_b: 0.09751520048277457, phi_k_st: 0.005046256715073529, phi_a_st: 0.1727779755232655, phi_a_sw: 0.14170883215676208, dphi_t_st: 0.030006058083806374, dphi_il: 0.09195214147873018, dphi_k_st: -0.11488076752656197, dphi_a_st: 0.021383439977866313, dphi_a_sw: 0.00951140118104088, bias: -0.39813041759952317}
      swing_ankle: {phi_a_sw: 0.015944324125881877, dphi_a_sw: 0.1832655661427164, bias: 0.04885719107859776}
      hip_adduction: {phi_a_st: 0.03211594809414776, dphi_a_st: 0.07830535075449264, phi_roll: 0.058229650971721066, phi_yaw: -0.08670869002998248, phi_add: 0.17222597745750215, dphi_roll: 0.3687761381923341, dphi_yaw: 0.13705700218492603, dphi_add: -0.051426991751883144, bias: 0.17113200157655725}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.953984422517184, inter_leg: 1.0524795200302535, stance_knee: 0.9995044016846937, swing_knee: 1.0745409543503508, stance_ankle: 1.002601622554456, swing_ankle: 0.8975399174453638, hip_adduction: 1.0337232194597914}
    pd_gains:
      upper_body: {kp: 36.768715738982415, kd: 1.0862743255921108}
      inter_leg: {kp: 28.119061836489884, kd: 0.31103843301749506}
      stance_knee: {kp: 39.61856268053795, kd: 1.1207657866670164}
      swing_knee: {kp: 2.5923990131495134, kd: 0.038794287358983194}
      stance_ankle: {kp: 34.36641432126666, kd: 0.4241285366482182}
      swing_ankle: {kp: 6.659781613993439, kd: 0.3888828787678992}
      hip_adduction: {kp: 15.61205071861348, kd: 1.1145375814529392}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12089912755565262, phi_a_st: 0.0678578324256405, dphi_b: -0.17652379005076516, dphi_k_st: 0.13668641724610633, dphi_k_sw: 0.06005349489809477, dphi_a_st: 0.01903830655575104, bias: -0.2656627246257383}
      inter_leg: {phi_t_st: 0.2029762147826359, phi_il: -0.05081408058510835, phi_k_st: 0.06678326445122633, phi_k_sw: -0.1168943900494671, phi_a_st: 0.14155783681512576, dphi_il: -0.41603403214723245, bias: 0.7877950937799508}
      stance_knee: {phi_k_st: -0.03628238596321482, dphi_k_st: -0.029336241153692138, bias: 0.04803188031700594}
      swing_knee: {phi_k_sw: 0.1318318233939009, dphi_k_sw: -0.006456221099858392, bias: -0.1846233025106217}
      stance_ankle: {phi_b: 0.10831687480293534, phi_k_st: 0.004370867973393993, phi_a_st: 0.1455967350391109, phi_a_sw: 0.12826894930879426, dphi_t_st: 0.04371325264781212, dphi_il: 0.08809566273638333, dphi_k_st: -0.1075818226435912, dphi_a_st: 0.026496836430382767, dphi_a_sw: 0.02691272524297815, bias: -0.4060682110273846}
      swing_ankle: {phi_a_sw: 0.05528154422102963, dphi_a_sw: 0.15839491758845023, bias: 0.024061147419350084}
      hip_adduction: {phi_a_st: 0.0868608040122462, dphi_a_st: 0.019357324118427048, phi_roll: 0.04421790382165504, phi_yaw: -0.11029357646546667, phi_add: 0.1786457886165612, dphi_roll: 0.3876539554320689, dphi_yaw: 0.09476433526300901, dphi_add: 0.007067758385630974, bias: 0.1693642052807693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9208542565313548, inter_leg: 1.0748637675717345, stance_knee: 1.0384887396980282, swing_knee: 1.0644009283042803, stance_ankle: 0.9823112069279898, swing_ankle: 0.8752640593007535, hip_adduction: 1.0332825783796862}
    pd_gains:
      upper_body: {kp: 36.77595574200983, kd: 1.0717814279680902}
      inter_leg: {kp: 28.149500073172227, kd: 0.2585023220763785}
      stance_knee: {kp: 39.61225972715738, kd: 1.0980600904396043}
      swing_knee: {kp: 2.5766315963180824, kd: 0.04012295932354308}
      stance_ankle: {kp: 34.33784496309775, kd: 0.4354575851006813}
      swing_ankle: {kp: 6.672284155580537, kd: 0.3532260135959587}
      hip_adduction: {kp: 15.598874598949415, kd: 1.1335344111004189}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1400852867573484, phi_a_st: 0.04713587191095288, dphi_b: -0.16247952076306996, dphi_k_st: 0.17181940326284978, dphi_k_sw: 0.10065838060773824, dphi_a_st: 0.043518560253307366, bias: -0.2729170131375762}
      inter_leg: {phi_t_st: 0.20071852303499382, phi_il: -0.06262669858683415, phi_k_st: 0.07829532922758325, phi_k_sw: -0.12246338453125215, phi_a_st: 0.1608362371135999, dphi_il: -0.403089865483638, bias: 0.7944076020063277}
      stance_knee: {phi_k_st: -0.020654594442315946, dphi_k_st: -0.0019245953936427966, bias: 0.04679602099966301}
      swing_knee: {phi_k_sw: 0.11402313258545044, dphi_k_sw: 0.015347030504740176, bias: -0.23664995961233937}
      stance_ankle: {phi_b: 0.08738492001336835, phi_k_st: -0.0016750891920309166, phi_a_st: 0.17395198490752783, phi_a_sw: 0.1394127615506911, dphi_t_st: 0.03871535397379376, dphi_il: 0.08565757825585724, dphi_k_st: -0.10899237247306819, dphi_a_st: 0.03722562546646004, dphi_a_sw: 0.024051779429233804, bias: -0.40770207559285304}
      swing_ankle: {phi_a_sw: 0.05925250849397358, dphi_a_sw: 0.15028171514028757, bias: 0.0285888954615151}
      hip_adduction: {phi_a_st: 0.022349173434259323, dphi_a_st: 0.056377934669268256, phi_roll: 0.02686187351465699, phi_yaw: -0.08310342505051241, phi_add: 0.17433793112897458, dphi_roll: 0.4006276515751658, dphi_yaw: 0.10004356110889942, dphi_add: -0.021071448664870367, bias: 0.15248155800327615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9621505318369037, inter_leg: 1.0627702723362005, stance_knee: 1.0221756719904203, swing_knee: 1.0757475174916404, stance_ankle: 0.9999703447872401, swing_ankle: 0.913694618359923, hip_adduction: 1.024967234289703}
    pd_gains:
      upper_body: {kp: 36.77107254523065, kd: 1.0864042936453138}
      inter_leg: {kp: 28.133994822272705, kd: 0.3337542701858554}
      stance_knee: {kp: 39.62070667972647, kd: 1.089404668156935}
      swing_knee: {kp: 2.5845570695426234, kd: 0.0411863718891154}
      stance_ankle: {kp: 34.338716052072215, kd: 0.4447125584311777}
      swing_ankle: {kp: 6.662442105559112, kd: 0.41164421237556886}
      hip_adduction: {kp: 15.617170520179277, kd: 1.1285070825789625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1208837803219778, phi_a_st: 0.0759625061037063, dphi_b: -0.18365308947790554, dphi_k_st: 0.1259639784652154, dphi_k_sw: 0.07132488239658137, dphi_a_st: 0.01280676839879185, bias: -0.27809707973019976}
      inter_leg: {phi_t_st: 0.22407406104435476, phi_il: -0.06813975087256464, phi_k_st: 0.0865085426457228, phi_k_sw: -0.1105657299450759, phi_a_st: 0.13801554863274257, dphi_il: -0.4155893352147316, bias: 0.7745295642000427}
      stance_knee: {phi_k_st: -0.04260854516635021, dphi_k_st: 0.0037334325944646915, bias: 0.013322189520105731}
      swing_knee: {phi_k_sw: 0.14632862155750692, dphi_k_sw: -0.0058600569965047596, bias: -0.22592135378669542}
      stance_ankle: {phi_b: 0.07606833211017223, phi_k_st: -0.005949468360159225, phi_a_st: 0.15176016713289786, phi_a_sw: 0.12519128776405464, dphi_t_st: 0.06907093861108725, dphi_il: 0.08799925537193816, dphi_k_st: -0.10376285373653686, dphi_a_st: 0.011473702925493654, dphi_a_sw: 0.013802975732196451, bias: -0.4035254536628254}
      swing_ankle: {phi_a_sw: 0.06790099839129046, dphi_a_sw: 0.1958824430485768, bias: 0.021420743827590266}
      hip_adduction: {phi_a_st: 0.02207369336002966, dphi_a_st: 0.069320809278518, phi_roll: 0.07764007917720804, phi_yaw: -0.10284000782697407, phi_add: 0.16009979202158534, dphi_roll: 0.39734754057973354, dphi_yaw: 0.07836133603435937, dphi_add: 0.014228931334647714, bias: 0.18016027647526445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9539376086260386, inter_leg: 1.0367418660859278, stance_knee: 1.0273101821912387, swing_knee: 1.073655784477495, stance_ankle: 0.9780127909854656, swing_ankle: 0.8889435848535048, hip_adduction: 1.0308339138543754}
    pd_gains:
      upper_body: {kp: 36.78404883710171, kd: 1.1196241783548737}
      inter_leg: {kp: 28.149998376714453, kd: 0.30601216531533504}
      stance_knee: {kp: 39.64397374975808, kd: 1.0697268228767125}
      swing_knee: {kp: 2.5977279245872245, kd: 0.04301772437558644}
      stance_ankle: {kp: 34.36768224292857, kd: 0.4222942123487288}
      swing_ankle: {kp: 6.682289001626266, kd: 0.3469216048955659}
      hip_adduction: {kp: 15.612617728647322, kd: 1.1583962508589754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12887565055871453, phi_a_st: 0.08239209507642918, dphi_b: -0.18979657020347004, dphi_k_st: 0.16037829596435718, dphi_k_sw: 0.08353622014521843, dphi_a_st: 0.031531294873341054, bias: -0.26046825684184727}
      inter_leg: {phi_t_st: 0.21398737412266544, phi_il: -0.07827435213825888, phi_k_st: 0.0710786673159837, phi_k_sw: -0.10783933414792385, phi_a_st: 0.14708374271290084, dphi_il: -0.4159011729834104, bias: 0.8116773538336113}
      stance_knee: {phi_k_st: -0.030549189539333787, dphi_k_st: -0.03434478100778224, bias: 0.0657616999465677}
      swing_knee: {phi_k_sw: 0.11886672885344698, dphi_k_sw: -0.01261270854867855, bias: -0.24377237187427572}
      stance_ankle: {phi_b: 0.10466048387218004, phi_k_st: -0.001672447381117659, phi_a_st: 0.16473886012450006, phi_a_sw: 0.12334882662171617, dphi_t_st: 0.03956442451763937, dphi_il: 0.08483773283068925, dphi_k_st: -0.10497436190593867, dphi_a_st: 0.027997546842021125, dphi_a_sw: 0.008511595021837464, bias: -0.40139281987728537}
      swing_ankle: {phi_a_sw: 0.0068352691993349615, dphi_a_sw: 0.17815780582105847, bias: 0.0551902960339995}
      hip_adduction: {phi_a_st: 0.07707585827283296, dphi_a_st: 0.024340504869940584, phi_roll: 0.04552495408180775, phi_yaw: -0.09299159078786243, phi_add: 0.15315125313151773, dphi_roll: 0.37528708393311255, dphi_yaw: 0.14456966693024442, dphi_add: -0.029238515332223193, bias: 0.1391456828101902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9656163241793747, inter_leg: 1.0624029051378434, stance_knee: 1.0585205319272804, swing_knee: 1.0746383182963888, stance_ankle: 0.9826918106273479, swing_ankle: 0.8831206792846804, hip_adduction: 1.0378049002772025}
    pd_gains:
      upper_body: {kp: 36.78953615125519, kd: 1.0908649177531013}
      inter_leg: {kp: 28.14406811720563, kd: 0.3070303511586875}
      stance_knee: {kp: 39.64578789850094, kd: 1.1108385964125107}
      swing_knee: {kp: 2.5111664588011, kd: 0.05209261548938533}
      stance_ankle: {kp: 34.34749289077512, kd: 0.42888470855901106}
      swing_ankle: {kp: 6.652333562033087, kd: 0.3537950160462715}
      hip_adduction: {kp: 15.624559112919568, kd: 1.1280852733913553}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1321141273591745, phi_a_st: 0.05447714615049516, dphi_b: -0.16599481195597687, dphi_k_st: 0.16317350596838423, dphi_k_sw: 0.054243920946800334, dphi_a_st: 0.018892977943560173, bias: -0.2694369389758615}
      inter_leg: {phi_t_st: 0.22663262847874027, phi_il: -0.09052478424802796, phi_k_st: 0.08182211792244237, phi_k_sw: -0.10510495110381532, phi_a_st: 0.1527845618119662, dphi_il: -0.42911243916624126, bias: 0.8219098958975457}
      stance_knee: {phi_k_st: -0.0052808464015915895, dphi_k_st: -0.03485888444802601, bias: 0.04661300406277198}
      swing_knee: {phi_k_sw: 0.12788279288551618, dphi_k_sw: 0.005846429545340415, bias: -0.21034376623782833}
      stance_ankle: {phi_b: 0.11222891037493282, phi_k_st: 0.0025117152235640716, phi_a_st: 0.16007523363378517, phi_a_sw: 0.13140569679813485, dphi_t_st: 0.041995993930620146, dphi_il: 0.09098526671667424, dphi_k_st: -0.11096412522113885, dphi_a_st: 0.01940090401018915, dphi_a_sw: 0.034101836822378516, bias: -0.3998336330289048}
      swing_ankle: {phi_a_sw: 0.06906050020677769, dphi_a_sw: 0.17892473250613988, bias: 0.037044204196899085}
      hip_adduction: {phi_a_st: 0.06021907989480811, dphi_a_st: 0.031894722948283515, phi_roll: 0.042275605418810244, phi_yaw: -0.08797470100952252, phi_add: 0.15630420951348184, dphi_roll: 0.3662644953398433, dphi_yaw: 0.07601929580485849, dphi_add: -0.04518000235044169, bias: 0.15828458422422872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9563407487425843, inter_leg: 1.0234023023633056, stance_knee: 1.053065562590951, swing_knee: 1.0727610180606204, stance_ankle: 0.9794863982361237, swing_ankle: 0.8719827967559768, hip_adduction: 1.0283813322998048}
    pd_gains:
      upper_body: {kp: 36.789224720895824, kd: 1.1108357074171342}
      inter_leg: {kp: 28.12879135019319, kd: 0.2984875068280764}
      stance_knee: {kp: 39.63651930235927, kd: 1.0965156399587843}
      swing_knee: {kp: 2.594724646825476, kd: 0.03810292427526716}
      stance_ankle: {kp: 34.34958187133904, kd: 0.442350071403375}
      swing_ankle: {kp: 6.673517465582475, kd: 0.4118299380962887}
      hip_adduction: {kp: 15.613850487211304, kd: 1.1423616296692913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13893062959958752, phi_a_st: 0.08681799094546618, dphi_b: -0.18012411707850784, dphi_k_st: 0.14168856127998386, dphi_k_sw: 0.12975268100088436, dphi_a_st: 0.035327207575004176, bias: -0.26672001695903524}
      inter_leg: {phi_t_st: 0.2269529188543505, phi_il: -0.09419094955556587, phi_k_st: 0.0719633969079033, phi_k_sw: -0.12288361271495786, phi_a_st: 0.1289368412916287, dphi_il: -0.43504279885047403, bias: 0.8006757023542861}
      stance_knee: {phi_k_st: -0.021178509270415855, dphi_k_st: -0.05176405513058481, bias: 0.0014115088203633594}
      swing_knee: {phi_k_sw: 0.14464954576610844, dphi_k_sw: 0.025019891399096897, bias: -0.17764114662938846}
      stance_ankle: {phi_b: 0.121166047820673, phi_k_st: -0.0009033350044592441, phi_a_st: 0.16623732348309425, phi_a_sw: 0.12280708230501702, dphi_t_st: 0.045270970994041926, dphi_il: 0.09072184855787999, dphi_k_st: -0.08707536105206058, dphi_a_st: 0.037379526926533665, dphi_a_sw: 0.029641525901659662, bias: -0.39662292342832844}
      swing_ankle: {phi_a_sw: 0.032575442049238554, dphi_a_sw: 0.16201559839568183, bias: 0.04461834404139612}
      hip_adduction: {phi_a_st: 0.05991114990154181, dphi_a_st: 0.025404362449380383, phi_roll: 0.03934484532407453, phi_yaw: -0.08884705029418462, phi_add: 0.15112662197126164, dphi_roll: 0.347047616441228, dphi_yaw: 0.08804118601498825, dphi_add: -0.024403556502949973, bias: 0.16425270381156773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9509624257968088, inter_leg: 1.0508286997786322, stance_knee: 1.0226992804087556, swing_knee: 1.058665968419962, stance_ankle: 0.9785578322319485, swing_ankle: 0.8891970765966166, hip_adduction: 1.024309860136007}
    pd_gains:
      upper_body: {kp: 36.79196753610762, kd: 1.080611520272941}
      inter_leg: {kp: 28.114860525705726, kd: 0.2492559662001949}
      stance_knee: {kp: 39.63721622252529, kd: 1.0600953344229105}
      swing_knee: {kp: 2.597147643093666, kd: 0.04547905912969991}
      stance_ankle: {kp: 34.367546928442096, kd: 0.4284945530889508}
      swing_ankle: {kp: 6.679036693228558, kd: 0.3554762058650425}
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
      upper_body: {phi_b: 0.13491240530391332, phi_a_st: 0.08963360339539286, dphi_b: -0.17352023792717564, dphi_k_st: 0.1604409925199709, dphi_k_sw: 0.09867003313834696, dphi_a_st: 0.035623485650273866, bias: -0.26071718068394917}
      inter_leg: {phi_t_st: 0.20270644633183757, phi_il: -0.09100912361666327, phi_k_st: 0.06491909900672962, phi_k_sw: -0.11186857938656292, phi_a_st: 0.1616348635598183, dphi_il: -0.43287342103559645, bias: 0.8154957443230777}
      stance_knee: {phi_k_st: -0.011869207136491, dphi_k_st: -0.005910703988035277, bias: 0.040164133608251}
      swing_knee: {phi_k_sw: 0.13184178719577477, dphi_k_sw: -0.008237505405597034, bias: -0.23218722502851563}
      stance_ankle: {phi_b: 0.10165258633446848, phi_k_st: 0.003371087826251665, phi_a_st: 0.16302613472713545, phi_a_sw: 0.11991021230330712, dphi_t_st: 0.050673226362927815, dphi_il: 0.10044288640354293, dphi_k_st: -0.1053278000325996, dphi_a_st: 0.02662624921889191, dphi_a_sw: 0.02151416352354565, bias: -0.4044128841074749}
      swing_ankle: {phi_a_sw: 0.07286352613510388, dphi_a_sw: 0.1781191349340894, bias: 0.03631670118343618}
      hip_adduction: {phi_a_st: 0.0355894442483848, dphi_a_st: -0.0022510820747926666, phi_roll: 0.035892786354718854, phi_yaw: -0.09641138119483775, phi_add: 0.15162066433856572, dphi_roll: 0.35313030088641556, dphi_yaw: 0.12832891088538825, dphi_add: -0.014401983803638042, bias: 0.1470431177336786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554694412559138, inter_leg: 1.0577559686308813, stance_knee: 1.046828194960144, swing_knee: 1.0474252555742205, stance_ankle: 0.9533005803258316, swing_ankle: 0.9120879423336127, hip_adduction: 1.0339669599151482}
    pd_gains:
      upper_body: {kp: 36.797672250651146, kd: 1.1122398501025827}
      inter_leg: {kp: 28.15326779142068, kd: 0.3080856102199147}
      stance_knee: {kp: 39.597515422784056, kd: 1.098561370982382}
      swing_knee: {kp: 2.583160807191023, kd: 0.05207468028724733}
      stance_ankle: {kp: 34.31387488148217, kd: 0.4317059923487907}
      swing_ankle: {kp: 6.6171054424823925, kd: 0.39623817051266996}
      hip_adduction: {kp: 15.632315764745679, kd: 1.1245855474136133}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13108857877722874, phi_a_st: 0.08224458240015832, dphi_b: -0.1609366922206978, dphi_k_st: 0.1788947582664694, dphi_k_sw: 0.09557219642790471, dphi_a_st: 0.035739720330804525, bias: -0.2614250585837003}
      inter_leg: {phi_t_st: 0.23688588602869423, phi_il: -0.09206813856035358, phi_k_st: 0.055115169348702996, phi_k_sw: -0.09645915626088444, phi_a_st: 0.12820075624462896, dphi_il: -0.40713424018723554, bias: 0.8022701711568849}
      stance_knee: {phi_k_st: -0.05328942259006238, dphi_k_st: -0.01858611195722649, bias: 0.04462852916109094}
      swing_knee: {phi_k_sw: 0.1298244589815299, dphi_k_sw: 0.021143028449582702, bias: -0.1841311608144002}
      stance_ankle: {phi_b: 0.10938740318161934, phi_k_st: -0.0045337547257017375, phi_a_st: 0.14603440327151013, phi_a_sw: 0.13547246949966743, dphi_t_st: 0.04980821256931293, dphi_il: 0.09393069948529241, dphi_k_st: -0.08289748734035833, dphi_a_st: 0.018048475624133416, dphi_a_sw: 0.04004719981316268, bias: -0.3991374496484314}
      swing_ankle: {phi_a_sw: 0.06129742190035941, dphi_a_sw: 0.19131189767407145, bias: 0.049899679928687574}
      hip_adduction: {phi_a_st: 0.06047868187000449, dphi_a_st: 0.04296106867785086, phi_roll: 0.06526056450542726, phi_yaw: -0.08486444821607624, phi_add: 0.18296610859406987, dphi_roll: 0.3958824433577208, dphi_yaw: 0.0723504767798684, dphi_add: -0.037555830572395275, bias: 0.15120938057163869}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928782173037248, inter_leg: 1.0312576671492169, stance_knee: 1.0474067949980275, swing_knee: 1.091302459306126, stance_ankle: 0.9712906878251013, swing_ankle: 0.8872742678964032, hip_adduction: 1.0317124354700267}
    pd_gains:
      upper_body: {kp: 36.74463323823627, kd: 1.0548787247321612}
      inter_leg: {kp: 28.145983780779712, kd: 0.25482888674777676}
      stance_knee: {kp: 39.62959893065843, kd: 1.0597357946239159}
      swing_knee: {kp: 2.532485155134149, kd: 0.06303240168292057}
      stance_ankle: {kp: 34.34435084950977, kd: 0.4214998921251969}
      swing_ankle: {kp: 6.675538781316367, kd: 0.33862674972745793}
      hip_adduction: {kp: 15.623035576112086, kd: 1.1222440257905886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11580668980001163, phi_a_st: 0.09272456153893721, dphi_b: -0.15640944044737407, dphi_k_st: 0.15937401085201344, dphi_k_sw: 0.08499585737399547, dphi_a_st: 0.036458201784064045, bias: -0.2730628009480771}
      inter_leg: {phi_t_st: 0.2288868913568216, phi_il: -0.06828051370208067, phi_k_st: 0.06365202096670883, phi_k_sw: -0.12412241961761232, phi_a_st: 0.15343231451985465, dphi_il: -0.4323183542968502, bias: 0.8004801492992886}
      stance_knee: {phi_k_st: -0.017949836140956885, dphi_k_st: -0.04704877211556288, bias: 0.043912186326409114}
      swing_knee: {phi_k_sw: 0.14399119774476749, dphi_k_sw: 0.026890878448377585, bias: -0.19045129249938889}
      stance_ankle: {phi_b: 0.10156709901336793, phi_k_st: -0.004235702784451071, phi_a_st: 0.16498241063351926, phi_a_sw: 0.1405284009893207, dphi_t_st: 0.040397831257213246, dphi_il: 0.09722601687361844, dphi_k_st: -0.10944167046288973, dphi_a_st: 0.027911099087266793, dphi_a_sw: 0.014805772020258616, bias: -0.4207885845041807}
      swing_ankle: {phi_a_sw: 0.0656774023085397, dphi_a_sw: 0.1625344999632732, bias: 0.04719402524699813}
      hip_adduction: {phi_a_st: 0.07079154489404044, dphi_a_st: 0.02466635299214853, phi_roll: 0.024449020219454158, phi_yaw: -0.0920325566324564, phi_add: 0.16858436993497697, dphi_roll: 0.35544671232455904, dphi_yaw: 0.12522507410717482, dphi_add: -0.03596836745191165, bias: 0.15957668868120695}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206401730823657, inter_leg: 1.0566725209261218, stance_knee: 1.038256401819701, swing_knee: 1.0649544632222365, stance_ankle: 1.0050627436811228, swing_ankle: 0.906426311482923, hip_adduction: 1.0317104475612968}
    pd_gains:
      upper_body: {kp: 36.77703185661502, kd: 1.0812491707446277}
      inter_leg: {kp: 28.160205141167378, kd: 0.24304184903606166}
      stance_knee: {kp: 39.62681424832028, kd: 1.1075533011358016}
      swing_knee: {kp: 2.5806062329432535, kd: 0.037363433331222454}
      stance_ankle: {kp: 34.366139858411046, kd: 0.4271773269585369}
      swing_ankle: {kp: 6.668342829163041, kd: 0.3831298085693062}
      hip_adduction: {kp: 15.627176975736806, kd: 1.1274942064851827}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12941221887671137, phi_a_st: 0.07033067467745044, dphi_b: -0.16143600788810983, dphi_k_st: 0.14729314643811905, dphi_k_sw: 0.0666749782467298, dphi_a_st: 0.024489172994487347, bias: -0.26292148629573275}
      inter_leg: {phi_t_st: 0.2687619785289111, phi_il: -0.050438985310782496, phi_k_st: 0.06572113316524253, phi_k_sw: -0.12618616065082244, phi_a_st: 0.12925546023906206, dphi_il: -0.420145006968543, bias: 0.8133283731850546}
      stance_knee: {phi_k_st: -0.027355195351503915, dphi_k_st: -0.029980886778973887, bias: 0.05082765115554369}
      swing_knee: {phi_k_sw: 0.1284462577567936, dphi_k_sw: 0.02244341881030847, bias: -0.18045957109117539}
      stance_ankle: {phi_b: 0.09068653204701468, phi_k_st: 0.0002376299999133631, phi_a_st: 0.19134469911076452, phi_a_sw: 0.13925085551487384, dphi_t_st: 0.04335026664562861, dphi_il: 0.09198109218386838, dphi_k_st: -0.11306222521161707, dphi_a_st: 0.024475764587275257, dphi_a_sw: 0.01724236725124348, bias: -0.406840638869823}
      swing_ankle: {phi_a_sw: 0.07471901385506063, dphi_a_sw: 0.15119627591595028, bias: 0.02847283272713942}
      hip_adduction: {phi_a_st: 0.11342467617764773, dphi_a_st: 0.026130530231325867, phi_roll: 0.05225572114617123, phi_yaw: -0.08749258352375879, phi_add: 0.15897727170807224, dphi_roll: 0.4088749240410235, dphi_yaw: 0.08217954081409488, dphi_add: -0.026075121262922475, bias: 0.1729580945450769}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9666466289051258, inter_leg: 1.0501438800997591, stance_knee: 1.0411352418965172, swing_knee: 1.0449398172580784, stance_ankle: 0.9679007803697632, swing_ankle: 0.8707399953976632, hip_adduction: 1.0514776527986043}
    pd_gains:
      upper_body: {kp: 36.753637618110595, kd: 1.097578722580812}
      inter_leg: {kp: 28.1679233220967, kd: 0.3079324583928246}
      stance_knee: {kp: 39.647142560555416, kd: 1.123487009479429}
      swing_knee: {kp: 2.574955604783384, kd: 0.058481548559962265}
      stance_ankle: {kp: 34.33980433700155, kd: 0.44793306056006715}
      swing_ankle: {kp: 6.646757284319913, kd: 0.4063100258212086}
      hip_adduction: {kp: 15.61737363167879, kd: 1.1303818420788978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09869249139633716, phi_a_st: 0.07645299104302812, dphi_b: -0.16909309843658543, dphi_k_st: 0.17482752482700958, dphi_k_sw: 0.06683212059273257, dphi_a_st: 0.030903361151703824, bias: -0.2759191586836524}
      inter_leg: {phi_t_st: 0.2190605486823899, phi_il: -0.09346172409649797, phi_k_st: 0.06560835672336335, phi_k_sw: -0.10067855921686138, phi_a_st: 0.12860127044021807, dphi_il: -0.3991291754708285, bias: 0.792621708331439}
      stance_knee: {phi_k_st: -0.046618699940693, dphi_k_st: -0.034617325488975025, bias: 0.06772774476403907}
      swing_knee: {phi_k_sw: 0.07115266094069034, dphi_k_sw: 0.022628617073029416, bias: -0.2369378182868869}
      stance_ankle: {phi_b: 0.10430785952063477, phi_k_st: -0.004051917134306028, phi_a_st: 0.15548997159473452, phi_a_sw: 0.14783779321438578, dphi_t_st: 0.04681473991222047, dphi_il: 0.07821930907241924, dphi_k_st: -0.12623176465399738, dphi_a_st: 0.045944544209641364, dphi_a_sw: 0.03376401230649663, bias: -0.3862579008473889}
      swing_ankle: {phi_a_sw: 0.07612546224071717, dphi_a_sw: 0.19005364564608737, bias: 0.04145250716024408}
      hip_adduction: {phi_a_st: 0.04463285378187993, dphi_a_st: 0.031250211448482515, phi_roll: 0.07084211624823798, phi_yaw: -0.07707993003832968, phi_add: 0.16616125355452402, dphi_roll: 0.39598004861200814, dphi_yaw: 0.06559164050402934, dphi_add: -0.0420532157053226, bias: 0.16371469961448934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9506344634936037, inter_leg: 1.021603614287781, stance_knee: 1.032250652653242, swing_knee: 1.0626686787460353, stance_ankle: 0.9918337459282819, swing_ankle: 0.8878700695086599, hip_adduction: 1.0362127344487995}
    pd_gains:
      upper_body: {kp: 36.773680613590635, kd: 1.0822395608877784}
      inter_leg: {kp: 28.154873552860774, kd: 0.313933780710209}
      stance_knee: {kp: 39.66282236043117, kd: 1.1087499581453923}
      swing_knee: {kp: 2.58761091327255, kd: 0.04044699332126166}
      stance_ankle: {kp: 34.330727522072095, kd: 0.435641416106143}
      swing_ankle: {kp: 6.659878867493122, kd: 0.35431988728168284}
      hip_adduction: {kp: 15.619766342291225, kd: 1.120931178079999}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13016716173705928, phi_a_st: 0.073600459430324, dphi_b: -0.1580739577702115, dphi_k_st: 0.13800782970027572, dphi_k_sw: 0.09932332115007736, dphi_a_st: 0.004429481697777599, bias: -0.2645651779320643}
      inter_leg: {phi_t_st: 0.2605773480968436, phi_il: -0.07892222610652937, phi_k_st: 0.08775090641924936, phi_k_sw: -0.11618946601104159, phi_a_st: 0.14726265064709196, dphi_il: -0.40814777985207806, bias: 0.8070729036738902}
      stance_knee: {phi_k_st: -0.046459085352485385, dphi_k_st: -0.02607567728751691, bias: 0.01833486179473143}
      swing_knee: {phi_k_sw: 0.12500105520268792, dphi_k_sw: 0.023227779381823833, bias: -0.20332979197402545}
      stance_ankle: {phi_b: 0.09207602403562691, phi_k_st: 0.02051105109286005, phi_a_st: 0.18682965080520333, phi_a_sw: 0.13197112290773924, dphi_t_st: 0.046164120257903764, dphi_il: 0.11310602281801657, dphi_k_st: -0.0905691248494351, dphi_a_st: 0.01991702270324916, dphi_a_sw: 0.02026715138860797, bias: -0.399138104365306}
      swing_ankle: {phi_a_sw: 0.01669809881305159, dphi_a_sw: 0.1518694649806641, bias: 0.03248324289617546}
      hip_adduction: {phi_a_st: 0.04011373405664864, dphi_a_st: 0.040364595099298475, phi_roll: 0.061533451905585, phi_yaw: -0.098484414190965, phi_add: 0.15270251671826862, dphi_roll: 0.3949051517674245, dphi_yaw: 0.07383937510822756, dphi_add: -0.005311377548184726, bias: 0.16725419401508201}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9724368275266453, inter_leg: 1.0584280910701012, stance_knee: 1.0109681945964122, swing_knee: 1.0730388947261102, stance_ankle: 0.9726439567716678, swing_ankle: 0.8926309508124466, hip_adduction: 1.0209289092205067}
    pd_gains:
      upper_body: {kp: 36.78450847043519, kd: 1.0801767770333923}
      inter_leg: {kp: 28.144112509832254, kd: 0.30396768175001126}
      stance_knee: {kp: 39.632452099882606, kd: 1.105361869485259}
      swing_knee: {kp: 2.5800996875457907, kd: 0.04443155836883329}
      stance_ankle: {kp: 34.32200163114166, kd: 0.4297178202249843}
      swing_ankle: {kp: 6.6757361251915786, kd: 0.33989142322258725}
      hip_adduction: {kp: 15.617396672614078, kd: 1.1334483571056038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14392693898858644, phi_a_st: 0.0645017965463404, dphi_b: -0.1795085226592519, dphi_k_st: 0.1657473642395596, dphi_k_sw: 0.0935515470641018, dphi_a_st: 0.036062761670895956, bias: -0.25237441335072763}
      inter_leg: {phi_t_st: 0.20596220690974923, phi_il: -0.08533265618087976, phi_k_st: 0.08774012949588439, phi_k_sw: -0.10450907054009324, phi_a_st: 0.15303045093794296, dphi_il: -0.4146067921072045, bias: 0.8095104854184965}
      stance_knee: {phi_k_st: -0.03160230600681914, dphi_k_st: -0.0318228541167173, bias: 0.07029885727398923}
      swing_knee: {phi_k_sw: 0.1326498966417762, dphi_k_sw: -0.00227321822787341, bias: -0.24877517084156245}
      stance_ankle: {phi_b: 0.09758335404980782, phi_k_st: -0.001961438559544136, phi_a_st: 0.15271281866695469, phi_a_sw: 0.11637606210349895, dphi_t_st: 0.035095953080372666, dphi_il: 0.08840481124778873, dphi_k_st: -0.08755263820951766, dphi_a_st: 0.020728167209989674, dphi_a_sw: 0.010094685083462647, bias: -0.3939049379330998}
      swing_ankle: {phi_a_sw: -0.00292223255416724, dphi_a_sw: 0.17574183950446975, bias: 0.020412995009291213}
      hip_adduction: {phi_a_st: 0.06842859250308046, dphi_a_st: 0.05331098740399006, phi_roll: 0.03018001247601389, phi_yaw: -0.07796339459767056, phi_add: 0.1753812698978298, dphi_roll: 0.3816730241917149, dphi_yaw: 0.14152935167313252, dphi_add: -0.05131420706609995, bias: 0.16628795557842865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9722146470649172, inter_leg: 1.0573184097897632, stance_knee: 1.0262083150202965, swing_knee: 1.0592893828796244, stance_ankle: 0.9811052023441716, swing_ankle: 0.9311582150145185, hip_adduction: 1.0523820947348272}
    pd_gains:
      upper_body: {kp: 36.757481484898555, kd: 1.0814143986528317}
      inter_leg: {kp: 28.111818859094594, kd: 0.33581682355329795}
      stance_knee: {kp: 39.60355724633382, kd: 1.1100613425392845}
      swing_knee: {kp: 2.589672312927112, kd: 0.06458642176636933}
      stance_ankle: {kp: 34.33711387564509, kd: 0.44247722161950054}
      swing_ankle: {kp: 6.649642058436375, kd: 0.39167891966838364}
      hip_adduction: {kp: 15.604905656282677, kd: 1.1270212728226385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12916932568812647, phi_a_st: 0.08426970837915386, dphi_b: -0.16410783999442588, dphi_k_st: 0.15701058415845237, dphi_k_sw: 0.10031648069014891, dphi_a_st: 0.03356516891393933, bias: -0.26777752800502647}
      inter_leg: {phi_t_st: 0.20593205474215404, phi_il: -0.06494778055137665, phi_k_st: 0.0850331040563099, phi_k_sw: -0.11958617991463671, phi_a_st: 0.1630614211941972, dphi_il: -0.4169590452861112, bias: 0.8141493051409429}
      stance_knee: {phi_k_st: -0.012963949731386685, dphi_k_st: -0.00973788195996142, bias: 0.037527998446051286}
      swing_knee: {phi_k_sw: 0.13258815066620153, dphi_k_sw: 0.011023130550563493, bias: -0.23480170837716527}
      stance_ankle: {phi_b: 0.10050426560457065, phi_k_st: -0.007544263051344664, phi_a_st: 0.17137747287136906, phi_a_sw: 0.1368747861085583, dphi_t_st: 0.06559899549477989, dphi_il: 0.09957516694619752, dphi_k_st: -0.12404805238424572, dphi_a_st: 0.03754542103157515, dphi_a_sw: 0.02634640994998424, bias: -0.4163394822970583}
      swing_ankle: {phi_a_sw: 0.03605166874752268, dphi_a_sw: 0.1813632539975548, bias: 0.05168224823238447}
      hip_adduction: {phi_a_st: 0.03951851092065276, dphi_a_st: 0.04555137582619764, phi_roll: 0.06193708012185615, phi_yaw: -0.05002705922178266, phi_add: 0.158372807935346, dphi_roll: 0.3551675274343745, dphi_yaw: 0.08560394431553563, dphi_add: 0.0013712940322313976, bias: 0.1443502863243839}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9510768293215789, inter_leg: 1.0039894484054215, stance_knee: 1.039212217002666, swing_knee: 1.0456003016067543, stance_ankle: 0.9588014088954567, swing_ankle: 0.8864838758216536, hip_adduction: 1.035658711127133}
    pd_gains:
      upper_body: {kp: 36.762190925484276, kd: 1.0783377692013818}
      inter_leg: {kp: 28.163064321464713, kd: 0.2985106574495217}
      stance_knee: {kp: 39.62866675041949, kd: 1.1276854534608778}
      swing_knee: {kp: 2.5945127495229787, kd: 0.06333477606908784}
      stance_ankle: {kp: 34.34529307444311, kd: 0.4162366513741106}
      swing_ankle: {kp: 6.671077464907004, kd: 0.4099870455020977}
      hip_adduction: {kp: 15.62428234374028, kd: 1.1540642995980614}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12293692611340674, phi_a_st: 0.078342036183073, dphi_b: -0.1842561659233339, dphi_k_st: 0.16098215891694576, dphi_k_sw: 0.07595794715709257, dphi_a_st: 0.01147122940408224, bias: -0.26209608757287384}
      inter_leg: {phi_t_st: 0.20825961263823037, phi_il: -0.0882570598240736, phi_k_st: 0.05613428876260168, phi_k_sw: -0.10201559731043651, phi_a_st: 0.14891691211133, dphi_il: -0.4034717762470619, bias: 0.7758765310162935}
      stance_knee: {phi_k_st: -0.06714340670988772, dphi_k_st: 0.01155559305192231, bias: 0.027956027582353438}
      swing_knee: {phi_k_sw: 0.12900590138909554, dphi_k_sw: 0.009365577677532846, bias: -0.2359651551103169}
      stance_ankle: {phi_b: 0.09783265276748421, phi_k_st: -0.004916504413114062, phi_a_st: 0.1707817876108057, phi_a_sw: 0.15058936116145305, dphi_t_st: 0.022308512381045437, dphi_il: 0.09845017965281705, dphi_k_st: -0.11249320662096962, dphi_a_st: 0.045655805143494294, dphi_a_sw: 0.015725635064920612, bias: -0.4231175763381343}
      swing_ankle: {phi_a_sw: 0.015127545443921815, dphi_a_sw: 0.18866163247935286, bias: 0.03744841318117462}
      hip_adduction: {phi_a_st: 0.03288907703168816, dphi_a_st: 0.07548270695651929, phi_roll: 0.05511526408768006, phi_yaw: -0.07487815679364733, phi_add: 0.16588232508832382, dphi_roll: 0.38983243777680876, dphi_yaw: 0.08579804500056629, dphi_add: -0.026163864539049227, bias: 0.15933764018712943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9551307536136249, inter_leg: 1.0007231956338574, stance_knee: 1.0344764362276824, swing_knee: 1.0766037205344317, stance_ankle: 0.9616206522085999, swing_ankle: 0.878581873607132, hip_adduction: 1.0405568598871484}
    pd_gains:
      upper_body: {kp: 36.794478513380966, kd: 1.0715800455293811}
      inter_leg: {kp: 28.148136102823965, kd: 0.30504942699290905}
      stance_knee: {kp: 39.63001680128237, kd: 1.1083603283108099}
      swing_knee: {kp: 2.595117977594632, kd: 0.05994842446881886}
      stance_ankle: {kp: 34.335271169906086, kd: 0.4329232980572473}
      swing_ankle: {kp: 6.654045457721672, kd: 0.41510518936079527}
      hip_adduction: {kp: 15.617799281320078, kd: 1.1539723337276053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12521354449003289, phi_a_st: 0.07317466956572202, dphi_b: -0.17850187551924043, dphi_k_st: 0.16303270073893988, dphi_k_sw: 0.07588262130912053, dphi_a_st: 0.03132803385837707, bias: -0.2673499868021968}
      inter_leg: {phi_t_st: 0.22350490062736775, phi_il: -0.07842673398580703, phi_k_st: 0.06198229565479485, phi_k_sw: -0.0929793876005682, phi_a_st: 0.14442343931365897, dphi_il: -0.4218601320418009, bias: 0.8175630663001996}
      stance_knee: {phi_k_st: -0.012343735787354445, dphi_k_st: 0.006968654182416403, bias: 0.0699915147753702}
      swing_knee: {phi_k_sw: 0.13388320783414676, dphi_k_sw: -0.00743325531800133, bias: -0.24061167211310705}
      stance_ankle: {phi_b: 0.08641795702428048, phi_k_st: 0.003930107624526193, phi_a_st: 0.1712549160044136, phi_a_sw: 0.09893419872476239, dphi_t_st: 0.025355074167118033, dphi_il: 0.0843463991514548, dphi_k_st: -0.11002656702133111, dphi_a_st: 0.042619271040109416, dphi_a_sw: 0.01722324910754952, bias: -0.3948623537645166}
      swing_ankle: {phi_a_sw: 0.06981990244171635, dphi_a_sw: 0.19002012085488465, bias: 0.04123051243564528}
      hip_adduction: {phi_a_st: 0.03160903306872324, dphi_a_st: 0.07609917259282939, phi_roll: 0.04148344681777172, phi_yaw: -0.09248892724837501, phi_add: 0.15397893041610586, dphi_roll: 0.38661605649862646, dphi_yaw: 0.0865610980471297, dphi_add: -0.02813243194353545, bias: 0.16883951159455618}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243867363442899, inter_leg: 1.0263005889945278, stance_knee: 1.018656652519932, swing_knee: 1.0506961607383116, stance_ankle: 0.9900330133862355, swing_ankle: 0.8917338051193305, hip_adduction: 1.0630168072215098}
    pd_gains:
      upper_body: {kp: 36.781605273602906, kd: 1.069718974131228}
      inter_leg: {kp: 28.101790763753467, kd: 0.2613602483529141}
      stance_knee: {kp: 39.60303780967422, kd: 1.0888392183506452}
      swing_knee: {kp: 2.53910840749252, kd: 0.053550745772036105}
      stance_ankle: {kp: 34.344811999909574, kd: 0.449119645028256}
      swing_ankle: {kp: 6.661963949618833, kd: 0.34771118962203973}
      hip_adduction: {kp: 15.604131806448096, kd: 1.1385727618081194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13572229957130544, phi_a_st: 0.05315156559792439, dphi_b: -0.1692341638855723, dphi_k_st: 0.1694985818569834, dphi_k_sw: 0.09246981528038353, dphi_a_st: 0.02085989781583336, bias: -0.2543386393710849}
      inter_leg: {phi_t_st: 0.1963217291856722, phi_il: -0.07084067825366369, phi_k_st: 0.08016624624813937, phi_k_sw: -0.13048018124377825, phi_a_st: 0.1333446975282939, dphi_il: -0.41548650363668505, bias: 0.7807535621627562}
      stance_knee: {phi_k_st: -0.03120233276308653, dphi_k_st: -0.0016288900738433399, bias: 0.05279932077155368}
      swing_knee: {phi_k_sw: 0.11479099141974512, dphi_k_sw: 0.001624754950272157, bias: -0.22795868666226063}
      stance_ankle: {phi_b: 0.09183347340749239, phi_k_st: -0.0031592345086292207, phi_a_st: 0.17469864057158968, phi_a_sw: 0.1382798786725539, dphi_t_st: 0.04552163857642374, dphi_il: 0.0908137132181515, dphi_k_st: -0.10252382729427005, dphi_a_st: 0.0352916253450408, dphi_a_sw: 0.01484654305291961, bias: -0.40085203725792257}
      swing_ankle: {phi_a_sw: 0.06456249511933788, dphi_a_sw: 0.1734524895220739, bias: 0.045092744868271945}
      hip_adduction: {phi_a_st: 0.0200459398843002, dphi_a_st: 0.042842891159576645, phi_roll: 0.036002851424976036, phi_yaw: -0.06346983663969603, phi_add: 0.17541668412398267, dphi_roll: 0.3727868880092837, dphi_yaw: 0.0942321286264248, dphi_add: -0.03531412487004737, bias: 0.15059071641704797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.965608941462774, inter_leg: 1.060117886062931, stance_knee: 1.0486105858357437, swing_knee: 1.0648378773873934, stance_ankle: 0.9805502488166711, swing_ankle: 0.8989509325576247, hip_adduction: 1.0550936833674485}
    pd_gains:
      upper_body: {kp: 36.74961082029788, kd: 1.0903697518157944}
      inter_leg: {kp: 28.163527141907874, kd: 0.32112751397959044}
      stance_knee: {kp: 39.61671226815306, kd: 1.1246910455246035}
      swing_knee: {kp: 2.5728635124749135, kd: 0.052379189426043846}
      stance_ankle: {kp: 34.343145480122494, kd: 0.4357734053287294}
      swing_ankle: {kp: 6.648002484846408, kd: 0.3971368676561542}
      hip_adduction: {kp: 15.60238311889673, kd: 1.1383557166801757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11999409702817558, phi_a_st: 0.06438678508221037, dphi_b: -0.16828872734359462, dphi_k_st: 0.16562944132088878, dphi_k_sw: 0.061633400937283464, dphi_a_st: 0.018980684633975828, bias: -0.2709087135599084}
      inter_leg: {phi_t_st: 0.19729577620040264, phi_il: -0.09540520082719983, phi_k_st: 0.06579660386990091, phi_k_sw: -0.11378576771951118, phi_a_st: 0.1353742378407292, dphi_il: -0.40562645725897095, bias: 0.7778721341409633}
      stance_knee: {phi_k_st: -0.04959166525522277, dphi_k_st: -0.03171608249935216, bias: 0.037847567034665686}
      swing_knee: {phi_k_sw: 0.07958050497142041, dphi_k_sw: 0.01978483299047288, bias: -0.18795441257364975}
      stance_ankle: {phi_b: 0.09797021274736938, phi_k_st: -0.0008613113941477813, phi_a_st: 0.14029664251804863, phi_a_sw: 0.1324606170338018, dphi_t_st: 0.03805424238873229, dphi_il: 0.0923086572911365, dphi_k_st: -0.1057575062132703, dphi_a_st: 0.04823955489746581, dphi_a_sw: 0.05519888811800413, bias: -0.3865432398560385}
      swing_ankle: {phi_a_sw: 0.07316773012884202, dphi_a_sw: 0.16247448267943215, bias: 0.04435861219843353}
      hip_adduction: {phi_a_st: 0.04119691974960782, dphi_a_st: 0.034286034752380914, phi_roll: 0.04013112444227158, phi_yaw: -0.08436851730083135, phi_add: 0.15940094833630017, dphi_roll: 0.36623342248710555, dphi_yaw: 0.06730580695960935, dphi_add: -0.04335666568661308, bias: 0.16601905468560396}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487409548723198, inter_leg: 1.059408594364665, stance_knee: 1.0281028625367563, swing_knee: 1.0392883765027332, stance_ankle: 0.9728078362392847, swing_ankle: 0.8806925035751011, hip_adduction: 1.0352236451749364}
    pd_gains:
      upper_body: {kp: 36.779123865183756, kd: 1.1207500883121553}
      inter_leg: {kp: 28.141339710046566, kd: 0.309056124316669}
      stance_knee: {kp: 39.625304319001025, kd: 1.1091864266954203}
      swing_knee: {kp: 2.589815835329346, kd: 0.03612562938657005}
      stance_ankle: {kp: 34.33419391002006, kd: 0.4295768661304972}
      swing_ankle: {kp: 6.621231345298385, kd: 0.33374290010498264}
      hip_adduction: {kp: 15.609826767178795, kd: 1.139841188236626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12947161962735954, phi_a_st: 0.08965192798244095, dphi_b: -0.16089951709133976, dphi_k_st: 0.162306451400529, dphi_k_sw: 0.10346494121899469, dphi_a_st: 0.041377648392379104, bias: -0.2720321711889456}
      inter_leg: {phi_t_st: 0.22476858120581114, phi_il: -0.09827871102719117, phi_k_st: 0.06787699770045978, phi_k_sw: -0.12383436638963898, phi_a_st: 0.16461703014840415, dphi_il: -0.4109554404471221, bias: 0.8050629553159986}
      stance_knee: {phi_k_st: -0.02398996647930294, dphi_k_st: -0.009764751274627292, bias: 0.01740133034126771}
      swing_knee: {phi_k_sw: 0.1340850686575144, dphi_k_sw: 0.00043619200101200793, bias: -0.1943289645042801}
      stance_ankle: {phi_b: 0.10828456097513585, phi_k_st: 0.0187238213743821, phi_a_st: 0.18967371174335562, phi_a_sw: 0.13333165728454952, dphi_t_st: 0.06296998190303402, dphi_il: 0.08418120259358461, dphi_k_st: -0.09268922998282679, dphi_a_st: 0.03051826478560778, dphi_a_sw: 0.021969289699913432, bias: -0.41810198436281787}
      swing_ankle: {phi_a_sw: 0.08144828129258112, dphi_a_sw: 0.1752573541672688, bias: 0.052388524620880575}
      hip_adduction: {phi_a_st: 0.0681569519037334, dphi_a_st: 0.03415754311144785, phi_roll: 0.05671458312866858, phi_yaw: -0.08239079086511555, phi_add: 0.16934706516268466, dphi_roll: 0.41330818641595507, dphi_yaw: 0.12816144834708526, dphi_add: -0.0399019424997808, bias: 0.16645921862246463}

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
checksum: 95e4d6f9598f819e
