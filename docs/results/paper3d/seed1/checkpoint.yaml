lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 34
generation: 534
evaluations: 80100
generation_rows: 534
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973, 78.95889196202734, 78.89435441209338, 79.14410756245613, 78.48503745316894, 79.52023917681089, 79.14555784651866, 81.01887131386326, 79.73755868340662, 80.8140001894188, 78.61966339421092, 79.99528070686749, 79.85577569457199, 78.88062176829985, 80.20644930885744, 79.80494371364016, 80.5516442277291, 78.98523179791434, 78.98721966573547, 79.1616551708599, 79.51994879406848, 81.92054267598247, 79.52127658233822, 79.90105691528943, 79.97065320227199, 80.25283855728334, 79.94779423828943, 81.26969847864265]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512, 513, 514, 515, 516, 517, 518, 519, 520, 521, 522, 523, 524, 525, 526, 527, 528, 529, 530, 531, 532, 533]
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
    learning_rates: {upper_body: 0.8605489040432319, inter_leg: 0.9922649702234282, stance_knee: 0.994941919411544, swing_knee: 0.8073825003391945, stance_ankle: 1.1029423608832065, swing_ankle: 1.0144635463459444, hip_adduction: 0.9022986353661773}
    pd_gains:
      upper_body: {kp: 36.892841939470955, kd: 1.1099794532950513}
      inter_leg: {kp: 28.08923657126028, kd: 0.29961895320580173}
      stance_knee: {kp: 39.53236242289457, kd: 1.2964434047966824}
      swing_knee: {kp: 2.7671768469711675, kd: 0.06122386570707913}
      stance_ankle: {kp: 34.473393072724434, kd: 0.38197880574888793}
      swing_ankle: {kp: 6.866255003055122, kd: 0.3901998564482925}
      hip_adduction: {kp: 15.388759940178804, kd: 1.029807587773344}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06263689447438056, phi_a_st: -0.42843016553799257, dphi_b: -0.034359154861693386, dphi_k_st: 0.07862093429806792, dphi_k_sw: 0.017802004627585823, dphi_a_st: 0.03868635504215973, bias: -0.5109892414372825}
      inter_leg: {phi_t_st: 0.06340788535904296, phi_il: 0.051420444342874676, phi_k_st: 0.03656427401755109, phi_k_sw: -0.16862190709529737, phi_a_st: 0.09541575934999655, dphi_il: -0.2618234314245546, bias: 0.5438649308568162}
      stance_knee: {phi_k_st: -0.06078510336153701, dphi_k_st: 0.20599563730452702, bias: 0.06248189539791102}
      swing_knee: {phi_k_sw: 0.15976664871835958, dphi_k_sw: 0.04302744362625938, bias: -0.1520484448467952}
      stance_ankle: {phi_b: -0.07675822663765242, phi_k_st: -0.03102052932315501, phi_a_st: 0.15642589913669952, phi_a_sw: 0.11623338841587026, dphi_t_st: -0.00020046548608558794, dphi_il: -0.010723780873057047, dphi_k_st: -0.05398780537332204, dphi_a_st: -0.0013483488150803713, dphi_a_sw: 0.010512879413641879, bias: -0.5601250963952401}
      swing_ankle: {phi_a_sw: 0.09673955651413525, dphi_a_sw: -0.14353728837203783, bias: 0.07124327412776797}
      hip_adduction: {phi_a_st: 0.18790260956846344, dphi_a_st: -0.06554476369644299, phi_roll: 0.05282847992919732, phi_yaw: -0.14752342945004066, phi_add: 0.1612009616021879, dphi_roll: 0.2427835410412364, dphi_yaw: 0.06894678180974281, dphi_add: -0.1623100673542861, bias: 0.21398027254828944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8613456622953765, inter_leg: 1.0003241947694932, stance_knee: 1.0023749341217456, swing_knee: 0.799471951267692, stance_ankle: 1.100655051997812, swing_ankle: 1.0148505659912916, hip_adduction: 0.9072276399395954}
    pd_gains:
      upper_body: {kp: 36.89575242380134, kd: 1.1188862301252238}
      inter_leg: {kp: 28.083250124084707, kd: 0.3018078881387344}
      stance_knee: {kp: 39.537373974360044, kd: 1.3064845293459895}
      swing_knee: {kp: 2.776794252394628, kd: 0.06453293951956106}
      stance_ankle: {kp: 34.46988155069526, kd: 0.3713693964642635}
      swing_ankle: {kp: 6.845717551015969, kd: 0.39168196454914567}
      hip_adduction: {kp: 15.42804773921083, kd: 1.0311295885570344}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05838485420609301, phi_a_st: -0.42352801429647663, dphi_b: -0.031734043739323835, dphi_k_st: 0.09278433952522189, dphi_k_sw: 0.014883026029000403, dphi_a_st: 0.038834142609077596, bias: -0.511127576074562}
      inter_leg: {phi_t_st: 0.07168410549029904, phi_il: 0.05618273112727059, phi_k_st: 0.03937653252767555, phi_k_sw: -0.16948234754202496, phi_a_st: 0.13661353422474373, dphi_il: -0.2627093362871147, bias: 0.5384767291276408}
      stance_knee: {phi_k_st: -0.04904062909922671, dphi_k_st: 0.16437464077602645, bias: 0.05795497811655099}
      swing_knee: {phi_k_sw: 0.1305028799337569, dphi_k_sw: 0.04419308008982683, bias: -0.17214627925376222}
      stance_ankle: {phi_b: -0.08385285582062801, phi_k_st: -0.027990553311383816, phi_a_st: 0.1523165411821755, phi_a_sw: 0.11202496347191092, dphi_t_st: -0.005545105072800138, dphi_il: -0.007651522805909267, dphi_k_st: -0.13341579435119244, dphi_a_st: -0.0006700411972320099, dphi_a_sw: 0.023821779363983126, bias: -0.5580359115462749}
      swing_ankle: {phi_a_sw: 0.09903230843129443, dphi_a_sw: -0.14282029980173197, bias: 0.08014650464399979}
      hip_adduction: {phi_a_st: 0.16712961654940098, dphi_a_st: -0.06738601041124105, phi_roll: 0.05739971573852235, phi_yaw: -0.15122619641960333, phi_add: 0.164704966664013, dphi_roll: 0.24195598183555628, dphi_yaw: 0.06899599912951886, dphi_add: -0.15845753129871498, bias: 0.22111629321002624}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8433378195949334, inter_leg: 0.9624691421756616, stance_knee: 0.9943178807967232, swing_knee: 0.8158582897616082, stance_ankle: 1.0784361570973509, swing_ankle: 1.00572002453856, hip_adduction: 0.907571114575411}
    pd_gains:
      upper_body: {kp: 36.913709129086534, kd: 1.0449675393853963}
      inter_leg: {kp: 28.13090448142747, kd: 0.2867064198917047}
      stance_knee: {kp: 39.53522705499964, kd: 1.2690231102314824}
      swing_knee: {kp: 2.779611304272224, kd: 0.05783749115958546}
      stance_ankle: {kp: 34.495030714838585, kd: 0.375898117902747}
      swing_ankle: {kp: 6.840472054758942, kd: 0.38716969442152327}
      hip_adduction: {kp: 15.420551838409434, kd: 1.0423363271719432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06148090877372436, phi_a_st: -0.43834513185133983, dphi_b: -0.033445518963234715, dphi_k_st: 0.0699364793887439, dphi_k_sw: 0.016929745070534886, dphi_a_st: 0.07610391668397079, bias: -0.5060357707948655}
      inter_leg: {phi_t_st: 0.02142383632635552, phi_il: 0.06286177206642193, phi_k_st: 0.018950106029934265, phi_k_sw: -0.13982993825382548, phi_a_st: 0.11976843489755426, dphi_il: -0.26942807926575096, bias: 0.5311826187619646}
      stance_knee: {phi_k_st: -0.08395035789921614, dphi_k_st: 0.24738116877653518, bias: 0.08170948839690698}
      swing_knee: {phi_k_sw: 0.17593503253838974, dphi_k_sw: 0.01580940541868257, bias: -0.17275114870913527}
      stance_ankle: {phi_b: -0.07734621758317203, phi_k_st: -0.010958699809494807, phi_a_st: 0.16491459330804462, phi_a_sw: 0.14680213585252713, dphi_t_st: 0.0033268538497916197, dphi_il: -0.01227926903058946, dphi_k_st: -0.072017987706433, dphi_a_st: -0.0011650212733365969, dphi_a_sw: 0.027655434760436463, bias: -0.566641693971852}
      swing_ankle: {phi_a_sw: 0.08323311993806909, dphi_a_sw: -0.1320702958175256, bias: 0.07732280079684431}
      hip_adduction: {phi_a_st: 0.1142227024951928, dphi_a_st: -0.06687132002425741, phi_roll: 0.04336660441354958, phi_yaw: -0.08656568795842852, phi_add: 0.17211590218817724, dphi_roll: 0.22537611532396837, dphi_yaw: 0.06435969069390306, dphi_add: -0.1307044896068939, bias: 0.16759580038331848}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.901108674871994, inter_leg: 0.9791317615368899, stance_knee: 1.0106247788211142, swing_knee: 0.8147748679019667, stance_ankle: 1.053479177531745, swing_ankle: 1.0649858997386306, hip_adduction: 0.8854240965994037}
    pd_gains:
      upper_body: {kp: 36.91593043401132, kd: 1.1128028741485358}
      inter_leg: {kp: 28.101814072582524, kd: 0.2866304416071528}
      stance_knee: {kp: 39.55568480397843, kd: 1.30815963287902}
      swing_knee: {kp: 2.7740853652765436, kd: 0.0512786694480739}
      stance_ankle: {kp: 34.545884573338, kd: 0.3747890945420915}
      swing_ankle: {kp: 6.864922254600052, kd: 0.34061180694053916}
      hip_adduction: {kp: 15.394089815390053, kd: 1.032690957996476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07732753923584705, phi_a_st: -0.40329608867669814, dphi_b: -0.03341442457232058, dphi_k_st: 0.08911219016431517, dphi_k_sw: 0.022989042025628976, dphi_a_st: 0.06923441602541455, bias: -0.5075308817055402}
      inter_leg: {phi_t_st: 0.013007803671179808, phi_il: 0.06658673291375475, phi_k_st: 0.07107067348205069, phi_k_sw: -0.2067477202052972, phi_a_st: 0.12828467730750054, dphi_il: -0.271470410145408, bias: 0.5343461761502787}
      stance_knee: {phi_k_st: -0.06397541685382331, dphi_k_st: 0.22022298559483047, bias: 0.07726408557877758}
      swing_knee: {phi_k_sw: 0.14150737659903384, dphi_k_sw: 0.027107183597188285, bias: -0.14262139676766705}
      stance_ankle: {phi_b: -0.06940397660682666, phi_k_st: 0.006682494644044094, phi_a_st: 0.17697550973863516, phi_a_sw: 0.11307557961866005, dphi_t_st: 0.04084277480607633, dphi_il: -0.01067372798830873, dphi_k_st: -0.07353800921916845, dphi_a_st: -0.005922428946838292, dphi_a_sw: 0.016626868040173597, bias: -0.5650560307307363}
      swing_ankle: {phi_a_sw: 0.04392086063089347, dphi_a_sw: -0.10715057998933568, bias: 0.04850587147979684}
      hip_adduction: {phi_a_st: 0.06825707295163823, dphi_a_st: -0.06406980452238627, phi_roll: 0.056595138808247694, phi_yaw: -0.10093599854290694, phi_add: 0.15955293497571135, dphi_roll: 0.22438726641620577, dphi_yaw: 0.081143950470599, dphi_add: -0.13652090821999902, bias: 0.2096018629832592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8540223959992104, inter_leg: 0.9652509023786423, stance_knee: 0.9982041763613901, swing_knee: 0.826742119759335, stance_ankle: 1.0988129889453238, swing_ankle: 1.0155004241666987, hip_adduction: 0.8502538606638967}
    pd_gains:
      upper_body: {kp: 36.912101879953454, kd: 1.1318010602289967}
      inter_leg: {kp: 28.11099423796919, kd: 0.27177128621047636}
      stance_knee: {kp: 39.609874219155095, kd: 1.283876129204146}
      swing_knee: {kp: 2.8123698678630054, kd: 0.07505866944776832}
      stance_ankle: {kp: 34.47871663455726, kd: 0.3685385201546048}
      swing_ankle: {kp: 6.816804862661087, kd: 0.3580722902939001}
      hip_adduction: {kp: 15.40808156267359, kd: 1.0430551035480788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052544344538732204, phi_a_st: -0.43291542229391866, dphi_b: -0.018169334997186648, dphi_k_st: 0.08005034574412348, dphi_k_sw: 0.015671930403490523, dphi_a_st: 0.05869627089939396, bias: -0.509454821744182}
      inter_leg: {phi_t_st: 0.04125938873007628, phi_il: 0.056465597808258564, phi_k_st: 0.02972233399944514, phi_k_sw: -0.15771201247210662, phi_a_st: 0.12950784682083585, dphi_il: -0.2576748082372603, bias: 0.5578101156560492}
      stance_knee: {phi_k_st: -0.09480819821472347, dphi_k_st: 0.24039127198744417, bias: 0.07526234783230075}
      swing_knee: {phi_k_sw: 0.1257445990183614, dphi_k_sw: 0.030001387240235843, bias: -0.18079763222102913}
      stance_ankle: {phi_b: -0.06966598694020008, phi_k_st: 0.005339879687830258, phi_a_st: 0.13691780252284463, phi_a_sw: 0.12356601286649233, dphi_t_st: 0.0019870608577621032, dphi_il: 0.011199953598912762, dphi_k_st: -0.08782234490572435, dphi_a_st: 0.002488906295228768, dphi_a_sw: 0.014661803728499683, bias: -0.6068589341016465}
      swing_ankle: {phi_a_sw: 0.055780783612174756, dphi_a_sw: -0.15472599389414224, bias: 0.08369812073116395}
      hip_adduction: {phi_a_st: 0.17756215590069313, dphi_a_st: -0.06151048422178654, phi_roll: 0.03988924314701525, phi_yaw: -0.12237006160058175, phi_add: 0.17679834269595165, dphi_roll: 0.22719990379123783, dphi_yaw: 0.05959855924382234, dphi_add: -0.14380175772027046, bias: 0.20257862899042303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8705100315925342, inter_leg: 0.9676525008513881, stance_knee: 0.9816973537988529, swing_knee: 0.8184608446858969, stance_ankle: 1.0826840429156752, swing_ankle: 1.0208367276255905, hip_adduction: 0.8230575494862182}
    pd_gains:
      upper_body: {kp: 36.93696525073542, kd: 1.0538150492681726}
      inter_leg: {kp: 28.11035089363976, kd: 0.28246477422871}
      stance_knee: {kp: 39.57797820596967, kd: 1.3149673658793157}
      swing_knee: {kp: 2.78844732417831, kd: 0.06378073526539417}
      stance_ankle: {kp: 34.497756843429464, kd: 0.3825358394666848}
      swing_ankle: {kp: 6.865742889201995, kd: 0.3702323865816112}
      hip_adduction: {kp: 15.400764356608034, kd: 1.0363012429687277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061304706892713376, phi_a_st: -0.44734765214767636, dphi_b: -0.026402503503358765, dphi_k_st: 0.140855804663264, dphi_k_sw: 0.0165471384950804, dphi_a_st: 0.07611429372697699, bias: -0.4976351519917491}
      inter_leg: {phi_t_st: 0.03112944116018895, phi_il: 0.059733108791670556, phi_k_st: 0.020599648934127766, phi_k_sw: -0.14584767912355764, phi_a_st: 0.11707771929849503, dphi_il: -0.2734749095936556, bias: 0.550256896960993}
      stance_knee: {phi_k_st: -0.05420783182054941, dphi_k_st: 0.1602910318442552, bias: 0.06549162384313527}
      swing_knee: {phi_k_sw: 0.13980078321932737, dphi_k_sw: 0.0467538491823698, bias: -0.16145469203822693}
      stance_ankle: {phi_b: -0.05590660407790039, phi_k_st: -0.016641412015527206, phi_a_st: 0.15553368327327802, phi_a_sw: 0.1067985198953931, dphi_t_st: 0.0015597987859159706, dphi_il: 0.005041080758973064, dphi_k_st: -0.14023466761996023, dphi_a_st: -0.011702548292263087, dphi_a_sw: 0.012033085847469729, bias: -0.5677935638872414}
      swing_ankle: {phi_a_sw: 0.04397582305420398, dphi_a_sw: -0.13155753765993772, bias: 0.09115262342529765}
      hip_adduction: {phi_a_st: 0.16972939677316234, dphi_a_st: -0.06964705342309568, phi_roll: 0.046747956899516496, phi_yaw: -0.10740937527116479, phi_add: 0.16259723525100853, dphi_roll: 0.22697247157236877, dphi_yaw: 0.07196800126305257, dphi_add: -0.13220674800005613, bias: 0.16528220667579652}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8663493124742845, inter_leg: 0.9575346389577878, stance_knee: 0.9850393068290588, swing_knee: 0.8347274576631871, stance_ankle: 1.0988559724633338, swing_ankle: 1.0181033202467795, hip_adduction: 0.834654357254847}
    pd_gains:
      upper_body: {kp: 36.934231986264635, kd: 1.0182038408217557}
      inter_leg: {kp: 28.104806241538764, kd: 0.2954655904602534}
      stance_knee: {kp: 39.57666943394993, kd: 1.2741696536838143}
      swing_knee: {kp: 2.808091883798986, kd: 0.08040094062601463}
      stance_ankle: {kp: 34.49567473984284, kd: 0.3872187854404416}
      swing_ankle: {kp: 6.8239025784176786, kd: 0.36578463044603005}
      hip_adduction: {kp: 15.412420937608259, kd: 1.0402948560001102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05731703476127693, phi_a_st: -0.42721819575180486, dphi_b: -0.03152693117287259, dphi_k_st: 0.0742507307426718, dphi_k_sw: 0.01860287017972901, dphi_a_st: 0.0772314542891287, bias: -0.5110082450517905}
      inter_leg: {phi_t_st: 0.03289679054035585, phi_il: 0.03126290461049312, phi_k_st: 0.04927576057807823, phi_k_sw: -0.14908981758684736, phi_a_st: 0.1421923594234465, dphi_il: -0.27002898558321065, bias: 0.5260519094796018}
      stance_knee: {phi_k_st: -0.09500657802110349, dphi_k_st: 0.2247510034879217, bias: 0.08340260810735119}
      swing_knee: {phi_k_sw: 0.15301391574550707, dphi_k_sw: 0.04808690178346449, bias: -0.15361042501081887}
      stance_ankle: {phi_b: -0.062036421762812155, phi_k_st: -0.022116486237518353, phi_a_st: 0.1511376803717066, phi_a_sw: 0.10942991808186302, dphi_t_st: -0.007717942002914097, dphi_il: -0.004285575840785536, dphi_k_st: -0.1414514914313832, dphi_a_st: 0.01061472593877646, dphi_a_sw: 0.011894293505250186, bias: -0.558386829645643}
      swing_ankle: {phi_a_sw: 0.04127112691767628, dphi_a_sw: -0.139136186301256, bias: 0.08810550865781247}
      hip_adduction: {phi_a_st: 0.17310344589294982, dphi_a_st: -0.07132638101257842, phi_roll: 0.046902637060113495, phi_yaw: -0.10844362777708302, phi_add: 0.18768100151619352, dphi_roll: 0.23310152092511627, dphi_yaw: 0.07344214360194008, dphi_add: -0.12121005072309812, bias: 0.17182366604776872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.862969445508867, inter_leg: 0.9595674118616576, stance_knee: 0.9941652566217851, swing_knee: 0.82876097503891, stance_ankle: 1.0932835264312348, swing_ankle: 1.0213180622269675, hip_adduction: 0.8252419800841152}
    pd_gains:
      upper_body: {kp: 36.939515649130534, kd: 1.019704419513125}
      inter_leg: {kp: 28.11282458563589, kd: 0.29828457601899694}
      stance_knee: {kp: 39.579638145268916, kd: 1.2730517072893113}
      swing_knee: {kp: 2.805592792468658, kd: 0.07544568315012257}
      stance_ankle: {kp: 34.496176677153436, kd: 0.3884492400117326}
      swing_ankle: {kp: 6.826057053110058, kd: 0.36742653152491783}
      hip_adduction: {kp: 15.413365265080186, kd: 1.0446100902425999}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05330558365371269, phi_a_st: -0.4258415849748053, dphi_b: -0.0319361162928114, dphi_k_st: 0.07211490278072807, dphi_k_sw: 0.01660631622576164, dphi_a_st: 0.07998072311483935, bias: -0.5086908489240827}
      inter_leg: {phi_t_st: 0.036364265158401715, phi_il: 0.03563342853435027, phi_k_st: 0.04995649773755282, phi_k_sw: -0.14826989476265112, phi_a_st: 0.14316050016400655, dphi_il: -0.2673886035275225, bias: 0.5222500012246357}
      stance_knee: {phi_k_st: -0.09541076755547218, dphi_k_st: 0.2187076800241339, bias: 0.08167962682009068}
      swing_knee: {phi_k_sw: 0.15287768312461916, dphi_k_sw: 0.04952897142226287, bias: -0.1521448476354076}
      stance_ankle: {phi_b: -0.06065665426577655, phi_k_st: -0.028603084721410113, phi_a_st: 0.15006969249020147, phi_a_sw: 0.11262719725702065, dphi_t_st: -0.009512670082169836, dphi_il: 0.0015845286298395772, dphi_k_st: -0.1431193754388821, dphi_a_st: 0.01530132427009084, dphi_a_sw: 0.0072980408506169575, bias: -0.5533579726496547}
      swing_ankle: {phi_a_sw: 0.05181859780274027, dphi_a_sw: -0.12984609153461552, bias: 0.09081281632428086}
      hip_adduction: {phi_a_st: 0.17750022148890404, dphi_a_st: -0.06695168969006034, phi_roll: 0.04213117998313689, phi_yaw: -0.11497605077970931, phi_add: 0.1857365459701577, dphi_roll: 0.22706261480747036, dphi_yaw: 0.07086719645475495, dphi_add: -0.12130623187349085, bias: 0.1719407850446246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8558528533018773, inter_leg: 0.9595638066897578, stance_knee: 0.9795262493568931, swing_knee: 0.8353970842699431, stance_ankle: 1.0931331967364637, swing_ankle: 1.0126792038851602, hip_adduction: 0.8366723630231401}
    pd_gains:
      upper_body: {kp: 36.93994389877007, kd: 1.0678675317086022}
      inter_leg: {kp: 28.101104254418285, kd: 0.2704534175319098}
      stance_knee: {kp: 39.582957974954304, kd: 1.3171257567424008}
      swing_knee: {kp: 2.770641445541741, kd: 0.06265854429434929}
      stance_ankle: {kp: 34.55799740865322, kd: 0.35759527534112434}
      swing_ankle: {kp: 6.869682053607203, kd: 0.3683476582031485}
      hip_adduction: {kp: 15.409759216567338, kd: 1.0465947523532788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06962418787971122, phi_a_st: -0.3938416908334246, dphi_b: -0.0219491587243195, dphi_k_st: 0.15094099706636993, dphi_k_sw: -0.0020937791405017826, dphi_a_st: 0.07846460502328409, bias: -0.4957659634891215}
      inter_leg: {phi_t_st: 0.071496354467859, phi_il: 0.06514294738916644, phi_k_st: 0.010561194783944919, phi_k_sw: -0.1646694597979031, phi_a_st: 0.12915807842586513, dphi_il: -0.27064426433334565, bias: 0.5660022448716127}
      stance_knee: {phi_k_st: -0.06526303618704585, dphi_k_st: 0.23273959238857064, bias: 0.08137067947685676}
      swing_knee: {phi_k_sw: 0.1488697781401386, dphi_k_sw: 0.04811848241999726, bias: -0.1437696245346783}
      stance_ankle: {phi_b: -0.10101105531004566, phi_k_st: -0.02564941354302468, phi_a_st: 0.1332647592543434, phi_a_sw: 0.10368660825514232, dphi_t_st: 0.01079926323425455, dphi_il: -0.017018267105230238, dphi_k_st: -0.03964126177593165, dphi_a_st: -0.004795430868867071, dphi_a_sw: 0.004000181459747014, bias: -0.5968353013284035}
      swing_ankle: {phi_a_sw: 0.0489830817238334, dphi_a_sw: -0.13918236777903173, bias: 0.07030296670632251}
      hip_adduction: {phi_a_st: 0.166584930460051, dphi_a_st: -0.08204332651953741, phi_roll: 0.059133391944988574, phi_yaw: -0.11568367821534518, phi_add: 0.14307302976634156, dphi_roll: 0.22743909210078897, dphi_yaw: 0.06031106227383027, dphi_add: -0.13335919526042145, bias: 0.1899391643732673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8697088346435666, inter_leg: 0.9628992304620886, stance_knee: 0.9930181925091358, swing_knee: 0.8096904897443326, stance_ankle: 1.089662651172637, swing_ankle: 1.036936637875425, hip_adduction: 0.8895546028745899}
    pd_gains:
      upper_body: {kp: 36.92572710687604, kd: 1.1333672813397633}
      inter_leg: {kp: 28.112399867228493, kd: 0.27267284254410107}
      stance_knee: {kp: 39.579152492559665, kd: 1.2809395450431478}
      swing_knee: {kp: 2.805123059021845, kd: 0.06510321476326768}
      stance_ankle: {kp: 34.460432371561666, kd: 0.3823760595589653}
      swing_ankle: {kp: 6.831035979161962, kd: 0.3713095615293641}
      hip_adduction: {kp: 15.410494416730085, kd: 1.0220945074483558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.46306626814343477, dphi_b: -0.027005122616408053, dphi_k_st: 0.05890235255976867, dphi_k_sw: 0.009294745427219725, dphi_a_st: 0.08874277202286238, bias: -0.5134179401044041}
      inter_leg: {phi_t_st: 0.027625236671560575, phi_il: 0.06377012426834054, phi_k_st: 0.025563387304206896, phi_k_sw: -0.15237607619583501, phi_a_st: 0.14903855368417385, dphi_il: -0.26531862814078533, bias: 0.5358334540303865}
      stance_knee: {phi_k_st: -0.0847877460722732, dphi_k_st: 0.23022255294339983, bias: 0.07957980381177912}
      swing_knee: {phi_k_sw: 0.14362708104188798, dphi_k_sw: 0.05620789464514112, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.06082349948300816, phi_k_st: -0.008493196939254783, phi_a_st: 0.15508588761742964, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.008457966129068569, dphi_il: -0.015413718167609615, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.003892697323814029, dphi_a_sw: 0.016959711793807255, bias: -0.5557029155788309}
      swing_ankle: {phi_a_sw: 0.05598177717974575, dphi_a_sw: -0.11762249986209256, bias: 0.08340051516848644}
      hip_adduction: {phi_a_st: 0.17164825222450866, dphi_a_st: -0.0623546044539728, phi_roll: 0.048315335908583903, phi_yaw: -0.10552343315546767, phi_add: 0.19085468238245235, dphi_roll: 0.23062307208389393, dphi_yaw: 0.03953928055632425, dphi_add: -0.15012003676896646, bias: 0.16754465434371055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833228877183464, inter_leg: 0.9475560990098196, stance_knee: 0.9704311150483125, swing_knee: 0.8205562016938062, stance_ankle: 1.0851186782489999, swing_ankle: 1.0092541005438571, hip_adduction: 0.8484802815563731}
    pd_gains:
      upper_body: {kp: 36.92348512363513, kd: 1.1376177391334321}
      inter_leg: {kp: 28.101556118997937, kd: 0.29697253190514666}
      stance_knee: {kp: 39.58228189270023, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8002576282684326, kd: 0.07052626190314118}
      stance_ankle: {kp: 34.460336253650105, kd: 0.3836227894432101}
      swing_ankle: {kp: 6.832692048990257, kd: 0.37972848117210745}
      hip_adduction: {kp: 15.388487991061607, kd: 1.0237687286644064}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055417207057129964, phi_a_st: -0.4628428966432458, dphi_b: -0.02276866002837464, dphi_k_st: 0.13004198247716478, dphi_k_sw: -0.00013261424200045968, dphi_a_st: 0.08549352707681494, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.046994969743637136, phi_k_st: 0.020699575875537217, phi_k_sw: -0.15035785030992097, phi_a_st: 0.13693767648115376, dphi_il: -0.26551912433906366, bias: 0.5464952458840706}
      stance_knee: {phi_k_st: -0.07588922191413756, dphi_k_st: 0.2288130662719855, bias: 0.07395764246795442}
      swing_knee: {phi_k_sw: 0.16387206932822582, dphi_k_sw: 0.05157897706688974, bias: -0.14745151377702467}
      stance_ankle: {phi_b: -0.05610797933717136, phi_k_st: -0.0046516318079903125, phi_a_st: 0.1536021454382834, phi_a_sw: 0.10994608244049577, dphi_t_st: -0.012217191839099103, dphi_il: -0.01077390164524239, dphi_k_st: -0.14517326006864906, dphi_a_st: 0.011605192337994577, dphi_a_sw: 0.019054026076156187, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.019924620678972854, dphi_a_sw: -0.11838383030958087, bias: 0.08360984640861582}
      hip_adduction: {phi_a_st: 0.14011180119883396, dphi_a_st: -0.08611394749625377, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.18640722153471256, dphi_roll: 0.24085366885643558, dphi_yaw: 0.03964941538139558, dphi_add: -0.14531246981933366, bias: 0.17789564125313304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9628992304620886, stance_knee: 0.9930181925091358, swing_knee: 0.8141428241996042, stance_ankle: 1.079527945692039, swing_ankle: 1.0196306507063047, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.1333672813397633}
      inter_leg: {kp: 28.105281133669216, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57732449661278, kd: 1.3120543630614596}
      swing_knee: {kp: 2.7889260216239724, kd: 0.0696200403441767}
      stance_ankle: {kp: 34.49106687470023, kd: 0.3944836847665859}
      swing_ankle: {kp: 6.818987654447888, kd: 0.3713095615293641}
      hip_adduction: {kp: 15.413168373513301, kd: 1.0220945074483558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.439097915797797, dphi_b: -0.027005122616408053, dphi_k_st: 0.0869253399389366, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.06379109522167302, bias: -0.5106834026012126}
      inter_leg: {phi_t_st: 0.027625236671560575, phi_il: 0.04311622456152457, phi_k_st: 0.028328774072248417, phi_k_sw: -0.15237607619583501, phi_a_st: 0.1377802062814363, dphi_il: -0.2574519988108733, bias: 0.5444472176165643}
      stance_knee: {phi_k_st: -0.0847877460722732, dphi_k_st: 0.23953757360844874, bias: 0.0742507261345405}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.057375063214423906, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.007016692832865892, phi_a_st: 0.1746756584983602, phi_a_sw: 0.10635048970941603, dphi_t_st: 0.025564312028147445, dphi_il: -0.015413718167609615, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.01765741668246753, bias: -0.5557029155788309}
      swing_ankle: {phi_a_sw: 0.05598177717974575, dphi_a_sw: -0.12343028980826197, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.16447477223885848, dphi_a_st: -0.07150009954778162, phi_roll: 0.04534553835534226, phi_yaw: -0.11518339337800058, phi_add: 0.1838334508330661, dphi_roll: 0.21624598750908638, dphi_yaw: 0.06927471217217734, dphi_add: -0.13513400002829604, bias: 0.1570887273384022}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.825640158640596, inter_leg: 0.9457116965082074, stance_knee: 0.9912140438713569, swing_knee: 0.8458878965253585, stance_ankle: 1.0849326030793738, swing_ankle: 1.0041935465594725, hip_adduction: 0.8553203284393684}
    pd_gains:
      upper_body: {kp: 36.935513187675426, kd: 1.0584617497910538}
      inter_leg: {kp: 28.10026715368847, kd: 0.29202895478889274}
      stance_knee: {kp: 39.56181371428663, kd: 1.2954609004448547}
      swing_knee: {kp: 2.7602758347567757, kd: 0.06195824977056141}
      stance_ankle: {kp: 34.482556294487644, kd: 0.3829513275192299}
      swing_ankle: {kp: 6.815449320465789, kd: 0.3873273692324613}
      hip_adduction: {kp: 15.411281497722134, kd: 1.0440519098494714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06509607808408306, phi_a_st: -0.425311905972786, dphi_b: -0.044674431665243305, dphi_k_st: 0.07525279448023997, dphi_k_sw: -0.00535158095579681, dphi_a_st: 0.08750970731105188, bias: -0.49101939334523753}
      inter_leg: {phi_t_st: 0.03647531970890762, phi_il: 0.03374182751183873, phi_k_st: 0.03205592224446556, phi_k_sw: -0.16665087126391492, phi_a_st: 0.15569905584779434, dphi_il: -0.2696179501973708, bias: 0.5312617997206589}
      stance_knee: {phi_k_st: -0.06359110689141348, dphi_k_st: 0.2231926800990756, bias: 0.06003875337621507}
      swing_knee: {phi_k_sw: 0.18096857515897435, dphi_k_sw: 0.047997930614979374, bias: -0.1923882023592507}
      stance_ankle: {phi_b: -0.04785290186431764, phi_k_st: -0.008188747452317525, phi_a_st: 0.14935861237543707, phi_a_sw: 0.14455238546921206, dphi_t_st: -0.00248642955867665, dphi_il: 0.007788832973265707, dphi_k_st: -0.1372598332369932, dphi_a_st: -0.004969752035671842, dphi_a_sw: 0.02269461351714937, bias: -0.545205432552467}
      swing_ankle: {phi_a_sw: 0.047195036985215315, dphi_a_sw: -0.14815442407655838, bias: 0.09535664039023514}
      hip_adduction: {phi_a_st: 0.14760514283871298, dphi_a_st: -0.04236552815883751, phi_roll: 0.07385531902486435, phi_yaw: -0.10577407066030749, phi_add: 0.18454484646840746, dphi_roll: 0.21007277074993877, dphi_yaw: 0.054416034552609516, dphi_add: -0.1598666816826489, bias: 0.17069330444756944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915462148593483, inter_leg: 0.9545260952268703, stance_knee: 0.9975220556291712, swing_knee: 0.8220483175981498, stance_ankle: 1.0761691953607868, swing_ankle: 1.0629857509681013, hip_adduction: 0.8800373434218904}
    pd_gains:
      upper_body: {kp: 36.89297732236342, kd: 1.1163010776287883}
      inter_leg: {kp: 28.100571927331178, kd: 0.27395361067603097}
      stance_knee: {kp: 39.57653052816125, kd: 1.3023168058262025}
      swing_knee: {kp: 2.8200775245644185, kd: 0.07106114947788487}
      stance_ankle: {kp: 34.49259212214609, kd: 0.37446350313626164}
      swing_ankle: {kp: 6.8463930128760575, kd: 0.37710366178749966}
      hip_adduction: {kp: 15.411128637063436, kd: 1.051615106228204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0632514374580167, phi_a_st: -0.4192842138127441, dphi_b: -0.03356200893210719, dphi_k_st: 0.09151520217744026, dphi_k_sw: -0.00339358635673336, dphi_a_st: 0.0732336233760908, bias: -0.5088636207393151}
      inter_leg: {phi_t_st: 0.04240213289287265, phi_il: 0.06565025348694563, phi_k_st: 0.02809562949121415, phi_k_sw: -0.1630978170469223, phi_a_st: 0.13638440472069532, dphi_il: -0.2720296382430776, bias: 0.5448210316388068}
      stance_knee: {phi_k_st: -0.07317891164443815, dphi_k_st: 0.22099735574943974, bias: 0.07346889425981555}
      swing_knee: {phi_k_sw: 0.14926194399408824, dphi_k_sw: 0.048922857154613704, bias: -0.17763239277421886}
      stance_ankle: {phi_b: -0.06831975538745054, phi_k_st: -0.004012481369717387, phi_a_st: 0.1422993237212856, phi_a_sw: 0.11868047950415446, dphi_t_st: -0.019354879990471988, dphi_il: 0.0011975284307549358, dphi_k_st: -0.0593978243763035, dphi_a_st: 0.0019758618700652514, dphi_a_sw: 0.01934498994802445, bias: -0.5896485473189652}
      swing_ankle: {phi_a_sw: 0.0988288590789383, dphi_a_sw: -0.13034341332174623, bias: 0.07530762794973392}
      hip_adduction: {phi_a_st: 0.1399693261093244, dphi_a_st: -0.059478520821445294, phi_roll: 0.048981752588965775, phi_yaw: -0.09918688263785326, phi_add: 0.18397610762365, dphi_roll: 0.24195495552186072, dphi_yaw: 0.06805474661678737, dphi_add: -0.13429367320547744, bias: 0.1840359522190757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8678170430275013, inter_leg: 0.9545260952268703, stance_knee: 0.9975220556291712, swing_knee: 0.8220483175981498, stance_ankle: 1.0931874175324736, swing_ankle: 1.0629857509681013, hip_adduction: 0.8800373434218904}
    pd_gains:
      upper_body: {kp: 36.93855539096143, kd: 1.1163010776287883}
      inter_leg: {kp: 28.100571927331178, kd: 0.27395361067603097}
      stance_knee: {kp: 39.51099970215473, kd: 1.3023168058262025}
      swing_knee: {kp: 2.800152071326018, kd: 0.07106114947788487}
      stance_ankle: {kp: 34.48158112892951, kd: 0.37446350313626164}
      swing_ankle: {kp: 6.8463930128760575, kd: 0.34830472248349514}
      hip_adduction: {kp: 15.424500386761245, kd: 1.05747526035112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055750145657328616, phi_a_st: -0.4192842138127441, dphi_b: -0.03356200893210719, dphi_k_st: 0.09151520217744026, dphi_k_sw: 0.003229789772656548, dphi_a_st: 0.0923964091083059, bias: -0.5088636207393151}
      inter_leg: {phi_t_st: 0.04240213289287265, phi_il: 0.06565025348694563, phi_k_st: 0.02809562949121415, phi_k_sw: -0.16963492013200587, phi_a_st: 0.13638440472069532, dphi_il: -0.2720296382430776, bias: 0.5427617327426733}
      stance_knee: {phi_k_st: -0.07317891164443815, dphi_k_st: 0.2251597697386401, bias: 0.07346889425981555}
      swing_knee: {phi_k_sw: 0.1334787947566169, dphi_k_sw: 0.048922857154613704, bias: -0.17857864460933617}
      stance_ankle: {phi_b: -0.06831975538745054, phi_k_st: -0.01610221694130876, phi_a_st: 0.16384211137142626, phi_a_sw: 0.11868047950415446, dphi_t_st: -0.012553021656152156, dphi_il: -0.013749776338662652, dphi_k_st: -0.11129315025663923, dphi_a_st: 0.0019758618700652514, dphi_a_sw: 0.03056655371151978, bias: -0.5741508547062932}
      swing_ankle: {phi_a_sw: 0.0988288590789383, dphi_a_sw: -0.13034341332174623, bias: 0.08973281724961397}
      hip_adduction: {phi_a_st: 0.1399693261093244, dphi_a_st: -0.059478520821445294, phi_roll: 0.05401354118609478, phi_yaw: -0.09918688263785326, phi_add: 0.19384967889728266, dphi_roll: 0.23232244966677726, dphi_yaw: 0.06805474661678737, dphi_add: -0.13429367320547744, bias: 0.16306178000162055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8981515123974292, inter_leg: 0.9436984783349204, stance_knee: 0.9800081273093458, swing_knee: 0.8211248057834215, stance_ankle: 1.0797695564458956, swing_ankle: 1.0275935824330826, hip_adduction: 0.8919213512498309}
    pd_gains:
      upper_body: {kp: 36.90431732319219, kd: 1.1456701829338585}
      inter_leg: {kp: 28.105435637784698, kd: 0.27450683360289696}
      stance_knee: {kp: 39.56667239538853, kd: 1.2628279848457449}
      swing_knee: {kp: 2.7945100100828166, kd: 0.07045677288429185}
      stance_ankle: {kp: 34.4758815060751, kd: 0.376153050338447}
      swing_ankle: {kp: 6.878906851039627, kd: 0.3505579560508362}
      hip_adduction: {kp: 15.408873859281917, kd: 1.0425705333143873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08268783039513349, phi_a_st: -0.440915480177083, dphi_b: -0.0379409805792393, dphi_k_st: 0.044548457256580534, dphi_k_sw: 0.0038275546206292055, dphi_a_st: 0.061789162805316766, bias: -0.4969628532406504}
      inter_leg: {phi_t_st: 0.04415948788293299, phi_il: 0.060797547262153195, phi_k_st: 0.025381211926967177, phi_k_sw: -0.1513874807595687, phi_a_st: 0.12298595359273401, dphi_il: -0.2700265153736267, bias: 0.5219517973031008}
      stance_knee: {phi_k_st: -0.09230188485750047, dphi_k_st: 0.23633876434817186, bias: 0.09724795004568165}
      swing_knee: {phi_k_sw: 0.13727514539093527, dphi_k_sw: 0.037066951486811675, bias: -0.18414407854315634}
      stance_ankle: {phi_b: -0.05545686359961623, phi_k_st: -0.008092714608232039, phi_a_st: 0.1455292865327391, phi_a_sw: 0.11964883951568638, dphi_t_st: -0.009398033016349325, dphi_il: -0.004264985609863717, dphi_k_st: -0.03796357076872914, dphi_a_st: -0.02068844368791399, dphi_a_sw: 0.021579763833139094, bias: -0.5840880902761761}
      swing_ankle: {phi_a_sw: 0.10976064163404903, dphi_a_sw: -0.14366053095085318, bias: 0.0922575177224507}
      hip_adduction: {phi_a_st: 0.19787722651972658, dphi_a_st: -0.059745861999169446, phi_roll: 0.0677584179381754, phi_yaw: -0.12960929108796612, phi_add: 0.17070166238861828, dphi_roll: 0.2367145393249619, dphi_yaw: 0.046805973118306234, dphi_add: -0.16055174068690584, bias: 0.16709903887146765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.842252071723378, inter_leg: 0.9671854303911507, stance_knee: 0.9802019163804739, swing_knee: 0.8198514493569636, stance_ankle: 1.069341405109411, swing_ankle: 1.0061859264471802, hip_adduction: 0.8899075862229681}
    pd_gains:
      upper_body: {kp: 36.93626436478614, kd: 1.1041563206135734}
      inter_leg: {kp: 28.11055753952589, kd: 0.2491114613262648}
      stance_knee: {kp: 39.5750557310896, kd: 1.2479254408417424}
      swing_knee: {kp: 2.825864992540192, kd: 0.079159087797433}
      stance_ankle: {kp: 34.48632278455442, kd: 0.38774133049778997}
      swing_ankle: {kp: 6.885310415077315, kd: 0.35493220903766887}
      hip_adduction: {kp: 15.423261933842557, kd: 1.049016711427543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05205733459858813, phi_a_st: -0.43873290921666036, dphi_b: -0.025367802209928327, dphi_k_st: 0.10304542546260012, dphi_k_sw: 0.0011087344408715616, dphi_a_st: 0.07662782913822953, bias: -0.5300499173179367}
      inter_leg: {phi_t_st: 0.027806545910974024, phi_il: 0.041973817095334987, phi_k_st: 0.04609525270774303, phi_k_sw: -0.170126472833216, phi_a_st: 0.1576599955845446, dphi_il: -0.25873692143507415, bias: 0.528765078067513}
      stance_knee: {phi_k_st: -0.08427279452439923, dphi_k_st: 0.21741874322965637, bias: 0.07673950938017075}
      swing_knee: {phi_k_sw: 0.17973620400285859, dphi_k_sw: 0.056699971116970845, bias: -0.17347889646935089}
      stance_ankle: {phi_b: -0.08620349869107326, phi_k_st: -0.02634148515126382, phi_a_st: 0.15293966069412882, phi_a_sw: 0.155921892552629, dphi_t_st: -0.006176995262848815, dphi_il: -0.014759381233465079, dphi_k_st: -0.03241219301569116, dphi_a_st: -0.01532237836523446, dphi_a_sw: 0.022331014315837634, bias: -0.5737707175567556}
      swing_ankle: {phi_a_sw: 0.03244224567472035, dphi_a_sw: -0.13895165981867183, bias: 0.07738556546007584}
      hip_adduction: {phi_a_st: 0.19395559815268423, dphi_a_st: -0.05690557348013732, phi_roll: 0.0527963885117049, phi_yaw: -0.10062143826929565, phi_add: 0.17200169940482277, dphi_roll: 0.22293881579408473, dphi_yaw: 0.07597125126987439, dphi_add: -0.1161606735394517, bias: 0.21338398582358892}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9096361982807659, inter_leg: 0.9545939294765561, stance_knee: 0.9847428242166378, swing_knee: 0.8090756967939845, stance_ankle: 1.0774565032739374, swing_ankle: 1.0254945689397306, hip_adduction: 0.9007917128969324}
    pd_gains:
      upper_body: {kp: 36.90469150478362, kd: 1.0938637511295062}
      inter_leg: {kp: 28.110827775372414, kd: 0.2713549032700075}
      stance_knee: {kp: 39.5379208075587, kd: 1.2607324351722904}
      swing_knee: {kp: 2.7777218377706703, kd: 0.0688592508652874}
      stance_ankle: {kp: 34.484805918999314, kd: 0.35811144737923634}
      swing_ankle: {kp: 6.879825910386601, kd: 0.3606312931200785}
      hip_adduction: {kp: 15.420713792988938, kd: 1.0452483731357174}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08249540293374448, phi_a_st: -0.4576887208107625, dphi_b: -0.03795288302915099, dphi_k_st: 0.12718349469962134, dphi_k_sw: -0.007037441587671076, dphi_a_st: 0.08047433002990396, bias: -0.4922229578129745}
      inter_leg: {phi_t_st: 0.03127816526194075, phi_il: 0.06864292898707318, phi_k_st: 0.05134048451303548, phi_k_sw: -0.18975514667272536, phi_a_st: 0.11201470418220687, dphi_il: -0.26596710169543636, bias: 0.516301330762334}
      stance_knee: {phi_k_st: -0.07851803548302977, dphi_k_st: 0.20726366934418108, bias: 0.08026274331297499}
      swing_knee: {phi_k_sw: 0.17162480151450568, dphi_k_sw: 0.04622705547128034, bias: -0.1881898330276181}
      stance_ankle: {phi_b: -0.05676107594824826, phi_k_st: 0.009341561050272213, phi_a_st: 0.148827633320675, phi_a_sw: 0.10944632425233862, dphi_t_st: -0.010237898834482692, dphi_il: -0.013741294854807056, dphi_k_st: -0.04314939737436965, dphi_a_st: -0.0037577539148637633, dphi_a_sw: 0.009205554077859649, bias: -0.5787518035167751}
      swing_ankle: {phi_a_sw: 0.10654455223726045, dphi_a_sw: -0.15038422697721135, bias: 0.09507069887640142}
      hip_adduction: {phi_a_st: 0.15863118654082972, dphi_a_st: -0.06128722939338714, phi_roll: 0.06179519721987176, phi_yaw: -0.08713166530674045, phi_add: 0.1632907134590833, dphi_roll: 0.2483359211972679, dphi_yaw: 0.05144381526909846, dphi_add: -0.11582324213208242, bias: 0.1781456348742524}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8693190866335275, inter_leg: 0.9618250884923149, stance_knee: 1.0070426993591928, swing_knee: 0.832933869930389, stance_ankle: 1.0917573190490348, swing_ankle: 1.0412504250364822, hip_adduction: 0.8155405362836076}
    pd_gains:
      upper_body: {kp: 36.93791655156106, kd: 1.1001023074808713}
      inter_leg: {kp: 28.124121754658155, kd: 0.2986267604400737}
      stance_knee: {kp: 39.569238098999286, kd: 1.3187256192283445}
      swing_knee: {kp: 2.794413909479167, kd: 0.06605696063362664}
      stance_ankle: {kp: 34.50554718964506, kd: 0.37899442909306047}
      swing_ankle: {kp: 6.835242031037175, kd: 0.36566828190537487}
      hip_adduction: {kp: 15.399204379547006, kd: 1.0428092481080045}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06350853695820166, phi_a_st: -0.42233826459697976, dphi_b: -0.04409432375136729, dphi_k_st: 0.11985842580879473, dphi_k_sw: 0.013105845779843445, dphi_a_st: 0.07655351189715703, bias: -0.5149029704700827}
      inter_leg: {phi_t_st: 0.023229814540764903, phi_il: 0.07197546391037116, phi_k_st: 0.0063773236904860284, phi_k_sw: -0.1433177509943379, phi_a_st: 0.13645812466621593, dphi_il: -0.258910432999283, bias: 0.5320975366052011}
      stance_knee: {phi_k_st: -0.07879683367776602, dphi_k_st: 0.2053707490986036, bias: 0.06766653726410873}
      swing_knee: {phi_k_sw: 0.17389372585597296, dphi_k_sw: 0.06125189612664647, bias: -0.1753591290292637}
      stance_ankle: {phi_b: -0.07508615778937155, phi_k_st: -0.0037188214357649703, phi_a_st: 0.14129103676528906, phi_a_sw: 0.16212962919957674, dphi_t_st: -0.0082803938622682, dphi_il: 0.005860617184143999, dphi_k_st: -0.12203353951259044, dphi_a_st: 0.012314318357468958, dphi_a_sw: 0.017767527437835294, bias: -0.5939168446520975}
      swing_ankle: {phi_a_sw: 0.022432846044211422, dphi_a_sw: -0.09382377390606916, bias: 0.06217846436974866}
      hip_adduction: {phi_a_st: 0.1535684421082942, dphi_a_st: -0.06739945356354302, phi_roll: 0.06268320132782298, phi_yaw: -0.11383873728608604, phi_add: 0.19326901709269043, dphi_roll: 0.2563300022354966, dphi_yaw: 0.06418383468522561, dphi_add: -0.12349360683787973, bias: 0.16826378356994606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8456593565663632, inter_leg: 0.9545511150202963, stance_knee: 0.9960143983585419, swing_knee: 0.8288989910602161, stance_ankle: 1.092993614077359, swing_ankle: 1.0077445533499079, hip_adduction: 0.9364288069584117}
    pd_gains:
      upper_body: {kp: 36.933022529145, kd: 1.1030864588460105}
      inter_leg: {kp: 28.110294046354852, kd: 0.2982472785496321}
      stance_knee: {kp: 39.56115783730717, kd: 1.3153685171254912}
      swing_knee: {kp: 2.829247961986446, kd: 0.06509289327057709}
      stance_ankle: {kp: 34.52551257340903, kd: 0.3780032366690748}
      swing_ankle: {kp: 6.853665770956888, kd: 0.35605404830781184}
      hip_adduction: {kp: 15.409269068553366, kd: 1.048797172465901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0464568254663278, phi_a_st: -0.4464183093955038, dphi_b: -0.06270404152742408, dphi_k_st: 0.09031823403442465, dphi_k_sw: -0.00015291528903685727, dphi_a_st: 0.10341996379921833, bias: -0.5235773698829912}
      inter_leg: {phi_t_st: 0.046758126506537045, phi_il: 0.04995830367476816, phi_k_st: 0.04606636656934191, phi_k_sw: -0.13135556584355734, phi_a_st: 0.1606803813409114, dphi_il: -0.27589363058044875, bias: 0.5478778395616576}
      stance_knee: {phi_k_st: -0.08134539431299598, dphi_k_st: 0.20533365632689957, bias: 0.07177491418984383}
      swing_knee: {phi_k_sw: 0.1666506958693892, dphi_k_sw: 0.06437625191139762, bias: -0.18012713470908093}
      stance_ankle: {phi_b: -0.07867364101416743, phi_k_st: -0.020218177632558704, phi_a_st: 0.1604970636071586, phi_a_sw: 0.08135684521037084, dphi_t_st: -0.022940384182557103, dphi_il: -0.0019255551941063968, dphi_k_st: -0.035240853965400123, dphi_a_st: -0.0011556909679070766, dphi_a_sw: 0.008719878433834009, bias: -0.5755611510130784}
      swing_ankle: {phi_a_sw: 0.11289177992831842, dphi_a_sw: -0.11436341901969702, bias: 0.06576175415904394}
      hip_adduction: {phi_a_st: 0.1534055343085029, dphi_a_st: -0.04623003831739516, phi_roll: 0.05358669151410789, phi_yaw: -0.07805091703378877, phi_add: 0.18234941996923312, dphi_roll: 0.2261311495209368, dphi_yaw: 0.0557002674788474, dphi_add: -0.11010631536901658, bias: 0.168337752581654}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8492746966627145, inter_leg: 0.9585992784542096, stance_knee: 0.9924562222829747, swing_knee: 0.82690723702443, stance_ankle: 1.094961117049253, swing_ankle: 1.029380460772227, hip_adduction: 0.9241949917710776}
    pd_gains:
      upper_body: {kp: 36.93264265290645, kd: 1.0919835774495552}
      inter_leg: {kp: 28.1155271628538, kd: 0.2988029604698488}
      stance_knee: {kp: 39.57428189175666, kd: 1.3129691301190798}
      swing_knee: {kp: 2.799418875982696, kd: 0.06569756140132763}
      stance_ankle: {kp: 34.50369440463584, kd: 0.3521180854550039}
      swing_ankle: {kp: 6.862388416117452, kd: 0.3670645084957004}
      hip_adduction: {kp: 15.413122066252054, kd: 1.0319246596290563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0492580021490413, phi_a_st: -0.41529816644903017, dphi_b: -0.029126416359583605, dphi_k_st: 0.12430588560178697, dphi_k_sw: -0.005640143757705247, dphi_a_st: 0.10452013606539587, bias: -0.5053162942288683}
      inter_leg: {phi_t_st: 0.006914117288446079, phi_il: 0.050684000522100356, phi_k_st: 0.027111732349067046, phi_k_sw: -0.1352037871466235, phi_a_st: 0.14090444546698952, dphi_il: -0.250488175456709, bias: 0.5260318579440143}
      stance_knee: {phi_k_st: -0.0883621866471367, dphi_k_st: 0.21437662742865193, bias: 0.08344905341667902}
      swing_knee: {phi_k_sw: 0.14889640874587093, dphi_k_sw: 0.05466407167409423, bias: -0.1774482273920621}
      stance_ankle: {phi_b: -0.06226763800118806, phi_k_st: 0.005237491596526073, phi_a_st: 0.14661423882327573, phi_a_sw: 0.08844001594987198, dphi_t_st: -0.006218315903361095, dphi_il: -0.007940092319572212, dphi_k_st: -0.05245303681286833, dphi_a_st: -0.01759003981292192, dphi_a_sw: 0.015639823393474757, bias: -0.581252119564663}
      swing_ankle: {phi_a_sw: 0.018673578664693356, dphi_a_sw: -0.094165188655634, bias: 0.067110428920396}
      hip_adduction: {phi_a_st: 0.1470770254624494, dphi_a_st: -0.05528402551857745, phi_roll: 0.059304598436764264, phi_yaw: -0.07906701242592339, phi_add: 0.19371996962052884, dphi_roll: 0.2469973292396456, dphi_yaw: 0.07028877801296195, dphi_add: -0.13365180844992947, bias: 0.17785115669836724}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8955649490063987, inter_leg: 0.9466172079795138, stance_knee: 0.9975733510053758, swing_knee: 0.8125767928203539, stance_ankle: 1.077386186389545, swing_ankle: 1.0551504673486398, hip_adduction: 0.8808947648534857}
    pd_gains:
      upper_body: {kp: 36.933719568428884, kd: 1.085303579763853}
      inter_leg: {kp: 28.110245892585674, kd: 0.2635943698970843}
      stance_knee: {kp: 39.47331606293091, kd: 1.2753383002991143}
      swing_knee: {kp: 2.7894747854188853, kd: 0.06952048462557997}
      stance_ankle: {kp: 34.50906124431426, kd: 0.3745120958420152}
      swing_ankle: {kp: 6.856917197214004, kd: 0.3649960483902671}
      hip_adduction: {kp: 15.419466656367693, kd: 1.0426420473618754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05602129131999607, phi_a_st: -0.42567890477501474, dphi_b: -0.04137308918319461, dphi_k_st: 0.08696728203997821, dphi_k_sw: 0.007265935247636958, dphi_a_st: 0.06894202864531054, bias: -0.5206986506887249}
      inter_leg: {phi_t_st: 0.006678411470320185, phi_il: 0.05735680561713277, phi_k_st: 0.01458881409893853, phi_k_sw: -0.15413487047769434, phi_a_st: 0.15234296182752224, dphi_il: -0.2820373982499974, bias: 0.5494081806866993}
      stance_knee: {phi_k_st: -0.07282486733504473, dphi_k_st: 0.2237404001821906, bias: 0.08083447059981043}
      swing_knee: {phi_k_sw: 0.149499862857771, dphi_k_sw: 0.04183485309868741, bias: -0.18253351237569082}
      stance_ankle: {phi_b: -0.08475261393279059, phi_k_st: -0.022753384457823028, phi_a_st: 0.17796669133230106, phi_a_sw: 0.10995337059728146, dphi_t_st: 0.004777584518892408, dphi_il: -0.03182371399115713, dphi_k_st: -0.09498875595611489, dphi_a_st: 0.020384656398457324, dphi_a_sw: 0.01967910129307222, bias: -0.5683281682609607}
      swing_ankle: {phi_a_sw: 0.017240079705168974, dphi_a_sw: -0.1266427536583739, bias: 0.08950218410090141}
      hip_adduction: {phi_a_st: 0.15815416576800898, dphi_a_st: -0.0469259503390483, phi_roll: 0.046276920880265957, phi_yaw: -0.1282135187709271, phi_add: 0.1904090895433556, dphi_roll: 0.25979799225464834, dphi_yaw: 0.0660536697732274, dphi_add: -0.12632795161101157, bias: 0.17458037317625386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8252938062502917, inter_leg: 0.9359206951176414, stance_knee: 0.9811301029453319, swing_knee: 0.83199748351379, stance_ankle: 1.076536509663512, swing_ankle: 1.0304951697252704, hip_adduction: 0.8762730914654349}
    pd_gains:
      upper_body: {kp: 36.93751898071297, kd: 1.1134303696452297}
      inter_leg: {kp: 28.111164579635957, kd: 0.3022290002634161}
      stance_knee: {kp: 39.57179835115437, kd: 1.313295733437719}
      swing_knee: {kp: 2.8302680460639995, kd: 0.0776154138671959}
      stance_ankle: {kp: 34.4816591049546, kd: 0.3724826947573381}
      swing_ankle: {kp: 6.856120771548073, kd: 0.37561740281222955}
      hip_adduction: {kp: 15.40562808806344, kd: 1.0458627467829276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07267934395809009, phi_a_st: -0.441841413158708, dphi_b: -0.032896347296753684, dphi_k_st: 0.08507515428293529, dphi_k_sw: 0.007926554622959147, dphi_a_st: 0.07812205102071286, bias: -0.526484051246433}
      inter_leg: {phi_t_st: 0.017170066790200677, phi_il: 0.07431422052716329, phi_k_st: 0.020690189241569207, phi_k_sw: -0.15831095659778815, phi_a_st: 0.14385331459597384, dphi_il: -0.2802269116456906, bias: 0.5401838693167839}
      stance_knee: {phi_k_st: -0.07283660516862053, dphi_k_st: 0.23799926811166877, bias: 0.08060796798121808}
      swing_knee: {phi_k_sw: 0.1625493850666126, dphi_k_sw: 0.045616561188843864, bias: -0.1979153653642199}
      stance_ankle: {phi_b: -0.07585420276692503, phi_k_st: -0.027786339302721782, phi_a_st: 0.14561103988327867, phi_a_sw: 0.19137203449075862, dphi_t_st: -0.0019023080520766792, dphi_il: 0.0030394349986564055, dphi_k_st: -0.046533100623060125, dphi_a_st: -0.003419710729883028, dphi_a_sw: 0.019146225545572385, bias: -0.5766139845948718}
      swing_ankle: {phi_a_sw: 0.022013690955028264, dphi_a_sw: -0.1281121207976346, bias: 0.05653455733275334}
      hip_adduction: {phi_a_st: 0.11684719787970813, dphi_a_st: -0.07309775047992653, phi_roll: 0.04817875290437468, phi_yaw: -0.08325546301745815, phi_add: 0.18288022489646277, dphi_roll: 0.2523614541244522, dphi_yaw: 0.0729552243727794, dphi_add: -0.14036620172684178, bias: 0.17038860541800688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9002971593398903, inter_leg: 0.9249786815665307, stance_knee: 0.9778744549562134, swing_knee: 0.8197980709576081, stance_ankle: 1.050927925586082, swing_ankle: 1.0599197626632608, hip_adduction: 0.9419127043822326}
    pd_gains:
      upper_body: {kp: 36.91701942106623, kd: 1.1199572775757798}
      inter_leg: {kp: 28.11002564907616, kd: 0.28390382690872756}
      stance_knee: {kp: 39.49215885338136, kd: 1.3178261141101353}
      swing_knee: {kp: 2.7859728223739575, kd: 0.07666112067648476}
      stance_ankle: {kp: 34.482723946557776, kd: 0.3679328091711077}
      swing_ankle: {kp: 6.84369643099601, kd: 0.37643407978390325}
      hip_adduction: {kp: 15.409721560336376, kd: 1.0309801617926952}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07229972305747275, phi_a_st: -0.433642496344415, dphi_b: -0.04995763379224639, dphi_k_st: 0.09316338736701879, dphi_k_sw: 0.007844171348187554, dphi_a_st: 0.08644477851477107, bias: -0.5164795548946614}
      inter_leg: {phi_t_st: 0.04379325748102669, phi_il: 0.07500709381715705, phi_k_st: 0.032503255525797484, phi_k_sw: -0.16086574549047378, phi_a_st: 0.137968717136049, dphi_il: -0.2904014200151215, bias: 0.5392526957878683}
      stance_knee: {phi_k_st: -0.08104676585542762, dphi_k_st: 0.22810656135703333, bias: 0.06768775239363499}
      swing_knee: {phi_k_sw: 0.1253301814089566, dphi_k_sw: 0.05635826273582932, bias: -0.1849060905568193}
      stance_ankle: {phi_b: -0.08275767474236946, phi_k_st: -0.02809022603358875, phi_a_st: 0.17713143132102205, phi_a_sw: 0.11719017717453162, dphi_t_st: 0.006972410126235833, dphi_il: -0.010032353219489946, dphi_k_st: -0.04142832894243844, dphi_a_st: 0.0075412696657560264, dphi_a_sw: 0.00659926849267105, bias: -0.5756604729623332}
      swing_ankle: {phi_a_sw: 0.10478909231521322, dphi_a_sw: -0.12163465157777743, bias: 0.10250323001800059}
      hip_adduction: {phi_a_st: 0.12035956666212075, dphi_a_st: -0.06806730919125689, phi_roll: 0.03270713884049115, phi_yaw: -0.09375647517023321, phi_add: 0.16933067644480987, dphi_roll: 0.2395311627828884, dphi_yaw: 0.04461186983794678, dphi_add: -0.1368468325056441, bias: 0.157616257474825}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833709514822374, inter_leg: 0.9555009507932364, stance_knee: 0.994695644827356, swing_knee: 0.8469551917623472, stance_ankle: 1.0787514166625396, swing_ankle: 1.0015068369616147, hip_adduction: 0.8775779013103423}
    pd_gains:
      upper_body: {kp: 36.92464090581563, kd: 1.0989225302411718}
      inter_leg: {kp: 28.095378833742355, kd: 0.2732435514338787}
      stance_knee: {kp: 39.58790212615533, kd: 1.2919263843734785}
      swing_knee: {kp: 2.808573073375828, kd: 0.08394620126097238}
      stance_ankle: {kp: 34.519856995176774, kd: 0.38270463901099816}
      swing_ankle: {kp: 6.834128855191442, kd: 0.3344769238475474}
      hip_adduction: {kp: 15.383561609012284, kd: 1.056831855905092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07768321103185884, phi_a_st: -0.4358357239771802, dphi_b: -0.0537576357266532, dphi_k_st: 0.14528757799858033, dphi_k_sw: -0.0034100363441122617, dphi_a_st: 0.09541875273333515, bias: -0.512919686686085}
      inter_leg: {phi_t_st: 0.027024644727089833, phi_il: 0.02965920392577971, phi_k_st: 0.025336536581565365, phi_k_sw: -0.16493747278045023, phi_a_st: 0.15455892289425346, dphi_il: -0.26287256968958145, bias: 0.5535762266087288}
      stance_knee: {phi_k_st: -0.07360666989319709, dphi_k_st: 0.2384901245850597, bias: 0.07314493157944121}
      swing_knee: {phi_k_sw: 0.17361973236077446, dphi_k_sw: 0.03391061497920507, bias: -0.18023936792808964}
      stance_ankle: {phi_b: -0.08576882763633051, phi_k_st: -0.017178308732012045, phi_a_st: 0.18775820506448354, phi_a_sw: 0.13856323307009458, dphi_t_st: 0.01508317009094603, dphi_il: -0.018947669932401365, dphi_k_st: -0.11309622189945429, dphi_a_st: -0.005460483952907984, dphi_a_sw: 0.013597345599361835, bias: -0.5646188770920593}
      swing_ankle: {phi_a_sw: 0.01588190276966525, dphi_a_sw: -0.11160967835745562, bias: 0.043304223358841966}
      hip_adduction: {phi_a_st: 0.12208720475755452, dphi_a_st: -0.06639531930677059, phi_roll: 0.04854781252884403, phi_yaw: -0.10524547076836871, phi_add: 0.2005125503788377, dphi_roll: 0.24790747965142937, dphi_yaw: 0.0650570939109353, dphi_add: -0.1159516538711122, bias: 0.17898465345770118}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9064694141338439, inter_leg: 0.9545152903384521, stance_knee: 1.000472513530037, swing_knee: 0.8373204477431606, stance_ankle: 1.080359181883744, swing_ankle: 1.0441375279697795, hip_adduction: 0.8854084401846405}
    pd_gains:
      upper_body: {kp: 36.92008177665652, kd: 1.1134274953116723}
      inter_leg: {kp: 28.127018421542186, kd: 0.2928071034019213}
      stance_knee: {kp: 39.551195972892195, kd: 1.2581798886516191}
      swing_knee: {kp: 2.780885062768484, kd: 0.06058919273091773}
      stance_ankle: {kp: 34.52705722528761, kd: 0.3644492994332405}
      swing_ankle: {kp: 6.819202969855892, kd: 0.37551279439080837}
      hip_adduction: {kp: 15.38108516240066, kd: 1.0498006862541267}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05609744874607962, phi_a_st: -0.43557346387029283, dphi_b: -0.03219987969531362, dphi_k_st: 0.11312801540267772, dphi_k_sw: -0.006099260485446152, dphi_a_st: 0.10475873389441592, bias: -0.49744459277749087}
      inter_leg: {phi_t_st: 0.05836118701232862, phi_il: 0.07449509969230723, phi_k_st: 0.019037534866401435, phi_k_sw: -0.15252344380983607, phi_a_st: 0.12937250289776447, dphi_il: -0.2742526098250698, bias: 0.5381576065910803}
      stance_knee: {phi_k_st: -0.06593247730841736, dphi_k_st: 0.23858909457742591, bias: 0.06918487247052109}
      swing_knee: {phi_k_sw: 0.1734939877824874, dphi_k_sw: 0.043697822739304504, bias: -0.20916337574242888}
      stance_ankle: {phi_b: -0.08500681129933234, phi_k_st: -0.005377243203077604, phi_a_st: 0.16936289256359455, phi_a_sw: 0.0978786727468679, dphi_t_st: 0.028242585055758967, dphi_il: -0.0161534398500764, dphi_k_st: -0.11290331514283093, dphi_a_st: -0.005601117927212082, dphi_a_sw: 0.020756369615851963, bias: -0.5594247117484481}
      swing_ankle: {phi_a_sw: 0.09886132175665607, dphi_a_sw: -0.1371884257765951, bias: 0.07492824519289752}
      hip_adduction: {phi_a_st: 0.13968120336217357, dphi_a_st: -0.06383142654408036, phi_roll: 0.05046667041769806, phi_yaw: -0.09637174018280213, phi_add: 0.1791399311833753, dphi_roll: 0.2451285201184322, dphi_yaw: 0.08527937217380231, dphi_add: -0.11637522499407417, bias: 0.17480732320984516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8960029419888268, inter_leg: 0.9403555827677766, stance_knee: 0.9833528649220278, swing_knee: 0.8299818533020759, stance_ankle: 1.0821756238620206, swing_ankle: 1.0375774786729441, hip_adduction: 0.8802633586181013}
    pd_gains:
      upper_body: {kp: 36.94547377434752, kd: 1.1143842225088776}
      inter_leg: {kp: 28.113830829302337, kd: 0.27936788494571313}
      stance_knee: {kp: 39.55843151186888, kd: 1.273859382929088}
      swing_knee: {kp: 2.8066859643529147, kd: 0.06895396232462822}
      stance_ankle: {kp: 34.53652382197027, kd: 0.3768587292117408}
      swing_ankle: {kp: 6.840961206536082, kd: 0.3944779376460664}
      hip_adduction: {kp: 15.398732791118745, kd: 1.051823823067181}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045430591889716064, phi_a_st: -0.413966000323216, dphi_b: -0.042689661134362664, dphi_k_st: 0.0861046843345529, dphi_k_sw: 0.00635768506026479, dphi_a_st: 0.10437042043680674, bias: -0.5114969046239514}
      inter_leg: {phi_t_st: 0.012054690039267369, phi_il: 0.06634325009368772, phi_k_st: 0.026230209644987436, phi_k_sw: -0.1518409212664768, phi_a_st: 0.13471893596377815, dphi_il: -0.26463950775429246, bias: 0.5317937818641086}
      stance_knee: {phi_k_st: -0.08541612632791208, dphi_k_st: 0.23046100459135782, bias: 0.08734591147142522}
      swing_knee: {phi_k_sw: 0.15828924846811274, dphi_k_sw: 0.03999511269474236, bias: -0.17950203747806914}
      stance_ankle: {phi_b: -0.06799898293377003, phi_k_st: -0.0152260511391578, phi_a_st: 0.15774093868882008, phi_a_sw: 0.1161051681301781, dphi_t_st: 0.0176260613895391, dphi_il: -0.004271678809531611, dphi_k_st: -0.07493097205737449, dphi_a_st: 0.010389576357321389, dphi_a_sw: 0.032854130127394375, bias: -0.5633132272852901}
      swing_ankle: {phi_a_sw: 0.010724785718062568, dphi_a_sw: -0.14320345238597568, bias: 0.07487727854183719}
      hip_adduction: {phi_a_st: 0.1669858355218977, dphi_a_st: -0.05385311957619966, phi_roll: 0.042288649692900845, phi_yaw: -0.11870355424383357, phi_add: 0.18509646039846783, dphi_roll: 0.2632949447224194, dphi_yaw: 0.03699674884755693, dphi_add: -0.11419923705323638, bias: 0.17537618408141772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8857871796594506, inter_leg: 0.9466176162020173, stance_knee: 0.99253262398524, swing_knee: 0.8308554632645837, stance_ankle: 1.0994347707867447, swing_ankle: 1.0400824579865635, hip_adduction: 0.8985959450892954}
    pd_gains:
      upper_body: {kp: 36.90461568834218, kd: 1.1091644293522311}
      inter_leg: {kp: 28.118845576299204, kd: 0.278483346918274}
      stance_knee: {kp: 39.5650676279187, kd: 1.2761609087199868}
      swing_knee: {kp: 2.805844434763923, kd: 0.05239916802521541}
      stance_ankle: {kp: 34.48893329975903, kd: 0.38093073662104004}
      swing_ankle: {kp: 6.838062996357273, kd: 0.35294331785362476}
      hip_adduction: {kp: 15.407647100390514, kd: 1.0671856964846358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04707702306414098, phi_a_st: -0.42413201906953457, dphi_b: -0.031011963874894653, dphi_k_st: 0.11408889886750961, dphi_k_sw: 0.013626745162604294, dphi_a_st: 0.10711696787062477, bias: -0.5022203746402542}
      inter_leg: {phi_t_st: 0.0554441368172941, phi_il: 0.07643663836600981, phi_k_st: 0.036143211396397826, phi_k_sw: -0.14027950601911734, phi_a_st: 0.13112739607090268, dphi_il: -0.28909077867626437, bias: 0.5429093860987609}
      stance_knee: {phi_k_st: -0.07552898715791827, dphi_k_st: 0.22401706599738977, bias: 0.06983436275657036}
      swing_knee: {phi_k_sw: 0.12505169630300542, dphi_k_sw: 0.03482518719841313, bias: -0.18639082357940487}
      stance_ankle: {phi_b: -0.056797603481446454, phi_k_st: -0.006861582424656579, phi_a_st: 0.18778031731243602, phi_a_sw: 0.10725052390868305, dphi_t_st: -0.01536191446892588, dphi_il: -0.00645217975309625, dphi_k_st: -0.029737385957268894, dphi_a_st: -0.008179424915965502, dphi_a_sw: 0.01636400513271733, bias: -0.5791369475776128}
      swing_ankle: {phi_a_sw: 0.0066069912314945045, dphi_a_sw: -0.11683679758601691, bias: 0.07943595586859573}
      hip_adduction: {phi_a_st: 0.15252020230118157, dphi_a_st: -0.06257198485616443, phi_roll: 0.04237754121423502, phi_yaw: -0.10572273454534824, phi_add: 0.16071839108753197, dphi_roll: 0.2636611886732407, dphi_yaw: 0.07040764100028467, dphi_add: -0.14065719982118965, bias: 0.16973273489340437}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.900706803765906, inter_leg: 0.955907550086873, stance_knee: 1.0226450938000051, swing_knee: 0.8091989393753983, stance_ankle: 1.0699293821952738, swing_ankle: 1.0411490737090183, hip_adduction: 0.8881436616871757}
    pd_gains:
      upper_body: {kp: 36.94817619152174, kd: 1.098709685002285}
      inter_leg: {kp: 28.116764814558273, kd: 0.2610436091613205}
      stance_knee: {kp: 39.549566876805905, kd: 1.2914992073240663}
      swing_knee: {kp: 2.794987958114458, kd: 0.06537645579096665}
      stance_ankle: {kp: 34.527228216951684, kd: 0.37547813164331684}
      swing_ankle: {kp: 6.82774208271127, kd: 0.3945615053645544}
      hip_adduction: {kp: 15.381147875836424, kd: 1.0538941972058542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07187901258709209, phi_a_st: -0.4409202803483085, dphi_b: -0.04338485285535575, dphi_k_st: 0.11947023320975965, dphi_k_sw: 0.011981849352833383, dphi_a_st: 0.081197844708276, bias: -0.4878788080345748}
      inter_leg: {phi_t_st: 0.03400814630300131, phi_il: 0.03076838955619426, phi_k_st: 0.021147638997323265, phi_k_sw: -0.12990676688154812, phi_a_st: 0.1456790304263206, dphi_il: -0.284043190748203, bias: 0.5480560873478938}
      stance_knee: {phi_k_st: -0.0704713752089769, dphi_k_st: 0.1905654948279018, bias: 0.07008746049469479}
      swing_knee: {phi_k_sw: 0.15581326772538476, dphi_k_sw: 0.05162046982010323, bias: -0.18285942848609074}
      stance_ankle: {phi_b: -0.06970494353383577, phi_k_st: 0.004687728256422647, phi_a_st: 0.17840656598954496, phi_a_sw: 0.11469944953090881, dphi_t_st: 0.02541133889438791, dphi_il: -0.019820063112407957, dphi_k_st: -0.04872217656009041, dphi_a_st: 0.0020750271057973025, dphi_a_sw: 0.023563842138283296, bias: -0.5641834422168286}
      swing_ankle: {phi_a_sw: -0.001519984471537823, dphi_a_sw: -0.12402764859601739, bias: 0.07098072290371212}
      hip_adduction: {phi_a_st: 0.17261153444801133, dphi_a_st: -0.04900051084773225, phi_roll: 0.04970259397469381, phi_yaw: -0.08934999719504566, phi_add: 0.18369795859267088, dphi_roll: 0.2285284125036392, dphi_yaw: 0.0552326836284586, dphi_add: -0.11389914556976638, bias: 0.15881280405816048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8226691912278733, inter_leg: 0.9530450484555203, stance_knee: 1.0255636500237324, swing_knee: 0.8168107715723638, stance_ankle: 1.0478310419927843, swing_ankle: 1.0282158156529944, hip_adduction: 0.7935209060630694}
    pd_gains:
      upper_body: {kp: 36.95676854895617, kd: 1.1095413621939711}
      inter_leg: {kp: 28.12198002869344, kd: 0.26901874483039745}
      stance_knee: {kp: 39.59880484093364, kd: 1.2716937914925033}
      swing_knee: {kp: 2.824211753281229, kd: 0.06180838631880599}
      stance_ankle: {kp: 34.49904241051039, kd: 0.376153801915943}
      swing_ankle: {kp: 6.874458559011045, kd: 0.3916290940179319}
      hip_adduction: {kp: 15.412349850903677, kd: 1.040885276213495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07437013406112274, phi_a_st: -0.42995392704751634, dphi_b: -0.04804970770394588, dphi_k_st: 0.12187656576758704, dphi_k_sw: 0.015394881344993587, dphi_a_st: 0.0967830333853518, bias: -0.48080547759203396}
      inter_leg: {phi_t_st: 0.042496116582620466, phi_il: 0.03632405384669672, phi_k_st: 0.03268054123881359, phi_k_sw: -0.1936716489203105, phi_a_st: 0.14351042800932606, dphi_il: -0.2567150778851359, bias: 0.5575557402766627}
      stance_knee: {phi_k_st: -0.07395701912742028, dphi_k_st: 0.23203293443687703, bias: 0.07481909689289362}
      swing_knee: {phi_k_sw: 0.16506010646320843, dphi_k_sw: 0.023129214511184586, bias: -0.20162815579356133}
      stance_ankle: {phi_b: -0.08264003478822107, phi_k_st: -0.02031608663642717, phi_a_st: 0.16442447416347294, phi_a_sw: 0.17695038476817473, dphi_t_st: -0.004259614518485241, dphi_il: -0.007275351676181704, dphi_k_st: -0.062080052875765616, dphi_a_st: 0.004923216898089972, dphi_a_sw: 0.030929184546021067, bias: -0.5683491056305208}
      swing_ankle: {phi_a_sw: 0.015863848305643545, dphi_a_sw: -0.14925066250900892, bias: 0.06169381447052014}
      hip_adduction: {phi_a_st: 0.15789412904926212, dphi_a_st: -0.06278555677486995, phi_roll: 0.03218449070141443, phi_yaw: -0.08836107268258564, phi_add: 0.1721527984721108, dphi_roll: 0.230633901152871, dphi_yaw: 0.04165981337007804, dphi_add: -0.12220187739597962, bias: 0.16720631171150221}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8819168277826445, inter_leg: 0.9523489229020109, stance_knee: 0.998570900066029, swing_knee: 0.8170673101422505, stance_ankle: 1.0681496449419112, swing_ankle: 1.0302707676253902, hip_adduction: 0.8029951913211856}
    pd_gains:
      upper_body: {kp: 36.90768097770774, kd: 1.096907415174038}
      inter_leg: {kp: 28.11032951521757, kd: 0.2780389434980749}
      stance_knee: {kp: 39.559219126706694, kd: 1.3373959979439334}
      swing_knee: {kp: 2.8679948878919324, kd: 0.055988561301407995}
      stance_ankle: {kp: 34.49177114349214, kd: 0.37256742609551247}
      swing_ankle: {kp: 6.848798752540437, kd: 0.37332564121275064}
      hip_adduction: {kp: 15.420770022230656, kd: 1.0557234093254253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04820769255122259, phi_a_st: -0.43517059246336565, dphi_b: -0.028637848081181146, dphi_k_st: 0.1426788006661936, dphi_k_sw: -0.001277275780802701, dphi_a_st: 0.11618540908560614, bias: -0.4987732036199973}
      inter_leg: {phi_t_st: 0.05070542423625761, phi_il: 0.06493157842104182, phi_k_st: 0.01278738686200405, phi_k_sw: -0.11734011802999161, phi_a_st: 0.1454413615680019, dphi_il: -0.27705742552834517, bias: 0.5378926984238097}
      stance_knee: {phi_k_st: -0.06937065060298507, dphi_k_st: 0.23797807084692957, bias: 0.07205643962241898}
      swing_knee: {phi_k_sw: 0.17926860142731807, dphi_k_sw: 0.04432915737914497, bias: -0.20425223695539366}
      stance_ankle: {phi_b: -0.07529270925326592, phi_k_st: -0.008577590751846411, phi_a_st: 0.16286085897230093, phi_a_sw: 0.0979786912221926, dphi_t_st: 0.02496611015590931, dphi_il: -0.02216800277440761, dphi_k_st: -0.10783104194238669, dphi_a_st: -0.013358541057635285, dphi_a_sw: 0.026992606226373866, bias: -0.5671897125642141}
      swing_ankle: {phi_a_sw: 0.09575437754176618, dphi_a_sw: -0.12094440718444983, bias: 0.05896888006794185}
      hip_adduction: {phi_a_st: 0.19357796020494647, dphi_a_st: -0.06533611387292469, phi_roll: 0.06909311365571498, phi_yaw: -0.11649348995053695, phi_add: 0.18556101487415078, dphi_roll: 0.26193233239193303, dphi_yaw: 0.08171289096320924, dphi_add: -0.10562571075021242, bias: 0.17516516949982042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9018484659691608, inter_leg: 0.9639991415828657, stance_knee: 0.9746215879672845, swing_knee: 0.8466987777229145, stance_ankle: 1.0799388358621373, swing_ankle: 1.0268352232651967, hip_adduction: 0.8858626861271589}
    pd_gains:
      upper_body: {kp: 36.92252375763288, kd: 1.1002607612245294}
      inter_leg: {kp: 28.11930635724843, kd: 0.2743095777994627}
      stance_knee: {kp: 39.55834669774992, kd: 1.2573906784140156}
      swing_knee: {kp: 2.8082156451591347, kd: 0.050342109621878864}
      stance_ankle: {kp: 34.534838270508686, kd: 0.36787034812443486}
      swing_ankle: {kp: 6.827711944938491, kd: 0.39644029309660295}
      hip_adduction: {kp: 15.387490779114076, kd: 1.0468429158110002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044410508760326296, phi_a_st: -0.4126124186589786, dphi_b: -0.05575722570621044, dphi_k_st: 0.1204545458120749, dphi_k_sw: 0.01566021265150712, dphi_a_st: 0.10201966072873864, bias: -0.5027618808435854}
      inter_leg: {phi_t_st: 0.05983937537089028, phi_il: 0.07449737962346326, phi_k_st: 0.033380127350612236, phi_k_sw: -0.15080512305889554, phi_a_st: 0.14519750162380188, dphi_il: -0.2633530863636566, bias: 0.5357866149621843}
      stance_knee: {phi_k_st: -0.0837133763756813, dphi_k_st: 0.1778213265631666, bias: 0.08270407012179223}
      swing_knee: {phi_k_sw: 0.17425613032719137, dphi_k_sw: 0.04986494422746936, bias: -0.18253583295678785}
      stance_ankle: {phi_b: -0.06885539250639036, phi_k_st: -0.00487732189463279, phi_a_st: 0.15424204627828642, phi_a_sw: 0.12179536997666067, dphi_t_st: -0.005700177753048347, dphi_il: 0.003900386335101834, dphi_k_st: -0.09070197609695022, dphi_a_st: 0.015885624770056343, dphi_a_sw: 0.01123671551916583, bias: -0.5697634539895368}
      swing_ankle: {phi_a_sw: 0.09144896850195666, dphi_a_sw: -0.14662088094050435, bias: 0.07862503900949444}
      hip_adduction: {phi_a_st: 0.15239340763855377, dphi_a_st: -0.06431552377124895, phi_roll: 0.025862532506857293, phi_yaw: -0.1106420561414962, phi_add: 0.15193252316802203, dphi_roll: 0.2520459388937572, dphi_yaw: 0.0864695325660455, dphi_add: -0.12720785486911595, bias: 0.1631486946704968}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986232506718725, inter_leg: 0.9673946624429691, stance_knee: 0.9746215879672845, swing_knee: 0.8466987777229145, stance_ankle: 1.0763202164139065, swing_ankle: 1.023729055715768, hip_adduction: 0.8858626861271589}
    pd_gains:
      upper_body: {kp: 36.92612349196741, kd: 1.0975516534612795}
      inter_leg: {kp: 28.108983560470527, kd: 0.2727930846365313}
      stance_knee: {kp: 39.55834669774992, kd: 1.2783993998245966}
      swing_knee: {kp: 2.804568736612434, kd: 0.050342109621878864}
      stance_ankle: {kp: 34.53806280295083, kd: 0.36787034812443486}
      swing_ankle: {kp: 6.825967726736767, kd: 0.39644029309660295}
      hip_adduction: {kp: 15.387490779114076, kd: 1.0515510864356366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050954577163891734, phi_a_st: -0.4145221768512449, dphi_b: -0.05575722570621044, dphi_k_st: 0.11451221788978497, dphi_k_sw: 0.01566021265150712, dphi_a_st: 0.10201966072873864, bias: -0.5027618808435854}
      inter_leg: {phi_t_st: 0.05983937537089028, phi_il: 0.08810654851629135, phi_k_st: 0.04308915030535959, phi_k_sw: -0.15080512305889554, phi_a_st: 0.13412445165359765, dphi_il: -0.2876421260801347, bias: 0.5296706395020366}
      stance_knee: {phi_k_st: -0.0837133763756813, dphi_k_st: 0.17211839120713582, bias: 0.08270407012179223}
      swing_knee: {phi_k_sw: 0.13280605527324052, dphi_k_sw: 0.04986494422746936, bias: -0.206873871017529}
      stance_ankle: {phi_b: -0.06885539250639036, phi_k_st: 0.0035893564210656564, phi_a_st: 0.15424204627828642, phi_a_sw: 0.12168500174014787, dphi_t_st: -0.005700177753048347, dphi_il: 0.003900386335101834, dphi_k_st: -0.0876018512886805, dphi_a_st: 0.015885624770056343, dphi_a_sw: 0.01663057749065618, bias: -0.5805734076703026}
      swing_ankle: {phi_a_sw: 0.010703463516384416, dphi_a_sw: -0.14662088094050435, bias: 0.07862503900949444}
      hip_adduction: {phi_a_st: 0.15239340763855377, dphi_a_st: -0.06431552377124895, phi_roll: 0.027969320146520465, phi_yaw: -0.1148181500085051, phi_add: 0.14557208246698186, dphi_roll: 0.2520459388937572, dphi_yaw: 0.07772497487124384, dphi_add: -0.12720785486911595, bias: 0.14774679519082168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168120029995035, inter_leg: 0.9571191392899197, stance_knee: 0.9839939657497737, swing_knee: 0.8306172772169854, stance_ankle: 1.083820086683425, swing_ankle: 1.0155878109546805, hip_adduction: 0.8795606607771904}
    pd_gains:
      upper_body: {kp: 36.91755984075359, kd: 1.1052756556639938}
      inter_leg: {kp: 28.125310334364684, kd: 0.2733990007704874}
      stance_knee: {kp: 39.56467261814452, kd: 1.2562543516860074}
      swing_knee: {kp: 2.811470767841641, kd: 0.04118881250229779}
      stance_ankle: {kp: 34.5418045722025, kd: 0.3715304607258894}
      swing_ankle: {kp: 6.826627862598054, kd: 0.39238471191475965}
      hip_adduction: {kp: 15.391423977758839, kd: 1.0522480845512474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05945783108585092, phi_a_st: -0.41155757025916845, dphi_b: -0.04550172494631265, dphi_k_st: 0.11720798086052277, dphi_k_sw: 0.021463698285196144, dphi_a_st: 0.0987784142543561, bias: -0.4919902752820352}
      inter_leg: {phi_t_st: 0.062296167699195534, phi_il: 0.08979555863833884, phi_k_st: 0.050091799925754917, phi_k_sw: -0.16151306796194645, phi_a_st: 0.140947121623566, dphi_il: -0.29837653258272484, bias: 0.5360879690196589}
      stance_knee: {phi_k_st: -0.08501623009695744, dphi_k_st: 0.18133256648346568, bias: 0.09219442298465652}
      swing_knee: {phi_k_sw: 0.17288828525241023, dphi_k_sw: 0.07134805661302829, bias: -0.1795311272541022}
      stance_ankle: {phi_b: -0.0829200451932078, phi_k_st: -0.01608120099534828, phi_a_st: 0.16881172256001156, phi_a_sw: 0.11980004483319623, dphi_t_st: -9.855292707489603e-05, dphi_il: 0.005100083647316659, dphi_k_st: -0.08951988816336859, dphi_a_st: 0.006495932505605926, dphi_a_sw: 0.012762548408675016, bias: -0.580981408143523}
      swing_ankle: {phi_a_sw: 0.10035613259171047, dphi_a_sw: -0.11713807416689283, bias: 0.053620050457853605}
      hip_adduction: {phi_a_st: 0.15313973761875554, dphi_a_st: -0.07013542817588628, phi_roll: 0.041142215340248686, phi_yaw: -0.1169652251084873, phi_add: 0.16542335292017638, dphi_roll: 0.24981060097324104, dphi_yaw: 0.06745121421047393, dphi_add: -0.13277527050902668, bias: 0.1544407787164572}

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
    learning_rates: {upper_body: 0.8987924007941247, inter_leg: 0.9318106791289746, stance_knee: 1.0059059488502928, swing_knee: 0.812312073461665, stance_ankle: 1.0785053988072855, swing_ankle: 1.031170411516617, hip_adduction: 0.8908660097282499}
    pd_gains:
      upper_body: {kp: 36.91515044610398, kd: 1.1004663124315226}
      inter_leg: {kp: 28.129838811572416, kd: 0.2828868350597614}
      stance_knee: {kp: 39.56142736401935, kd: 1.2583632022150117}
      swing_knee: {kp: 2.796427722103883, kd: 0.04998885262049051}
      stance_ankle: {kp: 34.543793514930044, kd: 0.3882273287089523}
      swing_ankle: {kp: 6.810756124905605, kd: 0.3745314488195282}
      hip_adduction: {kp: 15.405829375719627, kd: 1.0677679539110598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06069672317143389, phi_a_st: -0.43813830187113295, dphi_b: -0.02875777413896493, dphi_k_st: 0.08746166819231882, dphi_k_sw: -0.011204553086699782, dphi_a_st: 0.1168832359823124, bias: -0.4810504356277923}
      inter_leg: {phi_t_st: 0.03617439645325114, phi_il: 0.05370843024743761, phi_k_st: 0.04442184936640818, phi_k_sw: -0.11943482634481743, phi_a_st: 0.15959671245574575, dphi_il: -0.294083836434737, bias: 0.5312264777390165}
      stance_knee: {phi_k_st: -0.08791773537270231, dphi_k_st: 0.23974362807089866, bias: 0.06124451406943209}
      swing_knee: {phi_k_sw: 0.1656311697609586, dphi_k_sw: 0.06448790129644548, bias: -0.2030870090862314}
      stance_ankle: {phi_b: -0.07212761757832717, phi_k_st: -0.009574153159354235, phi_a_st: 0.14729236216705816, phi_a_sw: 0.1257878366147326, dphi_t_st: 0.03168331533550348, dphi_il: 0.006074702520732794, dphi_k_st: -0.07189454056268811, dphi_a_st: -0.0173793339110807, dphi_a_sw: 0.011745523612274433, bias: -0.5678484574498603}
      swing_ankle: {phi_a_sw: 0.009125353332706141, dphi_a_sw: -0.15813564740416355, bias: 0.06839437991958588}
      hip_adduction: {phi_a_st: 0.16333610885109864, dphi_a_st: -0.060278443633716636, phi_roll: 0.05794450986175048, phi_yaw: -0.0823998395894031, phi_add: 0.1556120475059315, dphi_roll: 0.2439831731455467, dphi_yaw: 0.07188543915920168, dphi_add: -0.10335114266335378, bias: 0.16434670938152485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8957830615760681, inter_leg: 0.9791090391816997, stance_knee: 0.9697928404945226, swing_knee: 0.8612521019366147, stance_ankle: 1.0751897041472738, swing_ankle: 1.0518560818594385, hip_adduction: 0.9122884549494902}
    pd_gains:
      upper_body: {kp: 36.91910742487288, kd: 1.0979137083334005}
      inter_leg: {kp: 28.1004454727195, kd: 0.266823141478766}
      stance_knee: {kp: 39.548685096476206, kd: 1.2774553121854304}
      swing_knee: {kp: 2.8129987451990206, kd: 0.04977181601399443}
      stance_ankle: {kp: 34.54762945040608, kd: 0.3505175412399042}
      swing_ankle: {kp: 6.821982693863319, kd: 0.3744220650350461}
      hip_adduction: {kp: 15.440286667185616, kd: 1.0576628618270814}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04813872355239392, phi_a_st: -0.4254894235387252, dphi_b: -0.06257845227085701, dphi_k_st: 0.11184321829311171, dphi_k_sw: 0.013687538728109983, dphi_a_st: 0.08703524104706645, bias: -0.5014679798070104}
      inter_leg: {phi_t_st: 0.03879037463443088, phi_il: 0.08754034728767, phi_k_st: 0.02173402373895071, phi_k_sw: -0.15804438661813497, phi_a_st: 0.1345542613969381, dphi_il: -0.2899161591493335, bias: 0.535136949623116}
      stance_knee: {phi_k_st: -0.09347550883454121, dphi_k_st: 0.1761932582157476, bias: 0.059919830370255264}
      swing_knee: {phi_k_sw: 0.16544145164252694, dphi_k_sw: 0.046212730038053006, bias: -0.1940562666123559}
      stance_ankle: {phi_b: -0.06460720040301857, phi_k_st: 0.00891453802803815, phi_a_st: 0.1355749347645139, phi_a_sw: 0.11828699189539114, dphi_t_st: 0.029955920792781105, dphi_il: 0.0024208262394565224, dphi_k_st: -0.0985005984828978, dphi_a_st: 0.017537905902867072, dphi_a_sw: 0.03221899234228196, bias: -0.5897354589490904}
      swing_ankle: {phi_a_sw: 0.02493444101904832, dphi_a_sw: -0.15003016006454573, bias: 0.056909175521776496}
      hip_adduction: {phi_a_st: 0.15594963317872262, dphi_a_st: -0.061180337767094306, phi_roll: 0.04010626052034628, phi_yaw: -0.11223239660353834, phi_add: 0.14551312856308654, dphi_roll: 0.2551812811905934, dphi_yaw: 0.07023132325082156, dphi_add: -0.10990736816642804, bias: 0.15951104302508629}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191175210393733, inter_leg: 0.9659064709157033, stance_knee: 1.0009269075848992, swing_knee: 0.8370427334872768, stance_ankle: 1.0925118717948639, swing_ankle: 1.0087572469574346, hip_adduction: 0.8844965768591438}
    pd_gains:
      upper_body: {kp: 36.93904857839547, kd: 1.1030228906459736}
      inter_leg: {kp: 28.124497648420835, kd: 0.2670707185703775}
      stance_knee: {kp: 39.554145610255226, kd: 1.2683998551824098}
      swing_knee: {kp: 2.777291138422873, kd: 0.06629817455176136}
      stance_ankle: {kp: 34.54147374773313, kd: 0.38153357064752796}
      swing_ankle: {kp: 6.83781136728239, kd: 0.36308390995975104}
      hip_adduction: {kp: 15.368100044979636, kd: 1.0566241678350998}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04552970439285109, phi_a_st: -0.4083283245082817, dphi_b: -0.04081350606314414, dphi_k_st: 0.12130468921577468, dphi_k_sw: 0.004361827100805356, dphi_a_st: 0.09681076437625775, bias: -0.5102505144709133}
      inter_leg: {phi_t_st: 0.060692732985152355, phi_il: 0.08387043806897844, phi_k_st: 0.05153728261416751, phi_k_sw: -0.13395629283905994, phi_a_st: 0.1331016369548987, dphi_il: -0.28633096876199954, bias: 0.5302180010435147}
      stance_knee: {phi_k_st: -0.08448141299876857, dphi_k_st: 0.24389865880281747, bias: 0.09376695117384437}
      swing_knee: {phi_k_sw: 0.17880538353825418, dphi_k_sw: 0.06918924535557731, bias: -0.18054405810921262}
      stance_ankle: {phi_b: -0.08874238376820172, phi_k_st: -0.023311041370127447, phi_a_st: 0.15605094152454096, phi_a_sw: 0.1168258060990802, dphi_t_st: 0.0014543759671241585, dphi_il: 0.017756872816226545, dphi_k_st: -0.07916455796083358, dphi_a_st: 0.030412114289267014, dphi_a_sw: 0.0189082413716541, bias: -0.5904920068701405}
      swing_ankle: {phi_a_sw: 0.10565643931614602, dphi_a_sw: -0.11461075262708147, bias: 0.04736215186631963}
      hip_adduction: {phi_a_st: 0.1502090227687062, dphi_a_st: -0.07024407123783735, phi_roll: 0.04788134042609812, phi_yaw: -0.10995488320341497, phi_add: 0.19595916850549647, dphi_roll: 0.2552959271341504, dphi_yaw: 0.07309235734637039, dphi_add: -0.1339299667581124, bias: 0.16227622085512725}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8682426253621187, inter_leg: 0.9302617500363322, stance_knee: 1.0037804299321913, swing_knee: 0.8353005828750559, stance_ankle: 1.1120060431327654, swing_ankle: 1.0235236057989439, hip_adduction: 0.863143638064688}
    pd_gains:
      upper_body: {kp: 36.9178944304447, kd: 1.0937544381414421}
      inter_leg: {kp: 28.117064525429267, kd: 0.25279821518720746}
      stance_knee: {kp: 39.577582518319055, kd: 1.2517457110801706}
      swing_knee: {kp: 2.7694642036183255, kd: 0.07994198474217948}
      stance_ankle: {kp: 34.50806249520079, kd: 0.39395947978771395}
      swing_ankle: {kp: 6.848119713749957, kd: 0.4024848626624305}
      hip_adduction: {kp: 15.382702823397377, kd: 1.0393654991853942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05477686611781644, phi_a_st: -0.45639081146408095, dphi_b: -0.06452643314308243, dphi_k_st: 0.12428759331332075, dphi_k_sw: 0.01740972982379923, dphi_a_st: 0.0821038795142193, bias: -0.4999232734649882}
      inter_leg: {phi_t_st: 0.0641575124945214, phi_il: 0.07650545247719344, phi_k_st: 0.04712415308141764, phi_k_sw: -0.1662481995113932, phi_a_st: 0.14814013647201937, dphi_il: -0.2978543069881559, bias: 0.5215085866278367}
      stance_knee: {phi_k_st: -0.08752157473165645, dphi_k_st: 0.21354854683824473, bias: 0.08301073721778668}
      swing_knee: {phi_k_sw: 0.16897467650710918, dphi_k_sw: 0.019737965899016982, bias: -0.17026185980438846}
      stance_ankle: {phi_b: -0.07092277712657, phi_k_st: -0.009744351385006044, phi_a_st: 0.1623917549832337, phi_a_sw: 0.111411183602437, dphi_t_st: 0.0009834237813758171, dphi_il: 0.015527930701361561, dphi_k_st: -0.10076673865792479, dphi_a_st: 0.0299203646650599, dphi_a_sw: 0.005319700440757712, bias: -0.576450675690902}
      swing_ankle: {phi_a_sw: 0.015723057188478926, dphi_a_sw: -0.12833358338065146, bias: 0.07596572590075351}
      hip_adduction: {phi_a_st: 0.1449643165197395, dphi_a_st: -0.0701200071229417, phi_roll: 0.0431575723080369, phi_yaw: -0.10530776695127084, phi_add: 0.17610584281380634, dphi_roll: 0.2782603785405505, dphi_yaw: 0.07199148186740699, dphi_add: -0.10904065452885199, bias: 0.15624581348607272}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986232506718725, inter_leg: 0.9759101794491706, stance_knee: 0.9808730551067557, swing_knee: 0.8078375368144505, stance_ankle: 1.066118011516239, swing_ankle: 1.0221791754782623, hip_adduction: 0.8880193222087382}
    pd_gains:
      upper_body: {kp: 36.92612349196741, kd: 1.0975516534612795}
      inter_leg: {kp: 28.108983560470527, kd: 0.2827077520497453}
      stance_knee: {kp: 39.55908107466329, kd: 1.3489761157125886}
      swing_knee: {kp: 2.855538244004921, kd: 0.06305614806560145}
      stance_ankle: {kp: 34.478648193950534, kd: 0.39224723133898876}
      swing_ankle: {kp: 6.825967726736767, kd: 0.39644029309660295}
      hip_adduction: {kp: 15.435309340783434, kd: 1.0468429158110002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05585279638345196, phi_a_st: -0.4022107290740364, dphi_b: -0.04596712611829827, dphi_k_st: 0.15572000507515693, dphi_k_sw: 0.009494912342352717, dphi_a_st: 0.10261397270755829, bias: -0.5027618808435854}
      inter_leg: {phi_t_st: 0.05983937537089028, phi_il: 0.05987993571173908, phi_k_st: 0.04308915030535959, phi_k_sw: -0.15080512305889554, phi_a_st: 0.1218772494836543, dphi_il: -0.2876421260801347, bias: 0.5530940576500532}
      stance_knee: {phi_k_st: -0.0837133763756813, dphi_k_st: 0.17211839120713582, bias: 0.08270407012179223}
      swing_knee: {phi_k_sw: 0.17465391948566367, dphi_k_sw: 0.04986494422746936, bias: -0.19561419833827107}
      stance_ankle: {phi_b: -0.07005056368184828, phi_k_st: -0.003542084159844827, phi_a_st: 0.15440011872108034, phi_a_sw: 0.1178790030843311, dphi_t_st: -0.0029382292599510877, dphi_il: -0.015353135057965206, dphi_k_st: -0.08467249154515673, dphi_a_st: 0.015885624770056343, dphi_a_sw: 0.023450755777254084, bias: -0.554490046383583}
      swing_ankle: {phi_a_sw: 0.010703463516384416, dphi_a_sw: -0.11587363957310841, bias: 0.08082637429104744}
      hip_adduction: {phi_a_st: 0.15239340763855377, dphi_a_st: -0.06895303917418778, phi_roll: 0.05733840351302128, phi_yaw: -0.10907150971340425, phi_add: 0.17549842558723036, dphi_roll: 0.2573902510910775, dphi_yaw: 0.07806677619368503, dphi_add: -0.0967263934609408, bias: 0.14774679519082168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8743179466509399, inter_leg: 0.9628992204415262, stance_knee: 0.98016071708151, swing_knee: 0.8284307774155163, stance_ankle: 1.0853315698355535, swing_ankle: 1.0247140711433247, hip_adduction: 0.8818430574262386}
    pd_gains:
      upper_body: {kp: 36.926446921880824, kd: 1.0991205699792288}
      inter_leg: {kp: 28.122440861851988, kd: 0.2725184266415871}
      stance_knee: {kp: 39.57035443642628, kd: 1.2558013703929511}
      swing_knee: {kp: 2.7721627841293257, kd: 0.06971325303402526}
      stance_ankle: {kp: 34.54862292372217, kd: 0.35962523561382015}
      swing_ankle: {kp: 6.847772434666549, kd: 0.37821514517630545}
      hip_adduction: {kp: 15.395110733037223, kd: 1.0480060873241595}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056464689410375704, phi_a_st: -0.4201572502123937, dphi_b: -0.04900086938411732, dphi_k_st: 0.11502935924768314, dphi_k_sw: 0.029212086971792076, dphi_a_st: 0.1036648822276974, bias: -0.49699428967655995}
      inter_leg: {phi_t_st: 0.05944871651522577, phi_il: 0.09011856200844612, phi_k_st: 0.023983720624693044, phi_k_sw: -0.15568806729876558, phi_a_st: 0.1561996067184121, dphi_il: -0.2889134102160808, bias: 0.5286397252352293}
      stance_knee: {phi_k_st: -0.08537923069294075, dphi_k_st: 0.2177389840411426, bias: 0.09234357101338979}
      swing_knee: {phi_k_sw: 0.1526585011985824, dphi_k_sw: 0.061349986422694555, bias: -0.18429439545249338}
      stance_ankle: {phi_b: -0.08736976336399593, phi_k_st: -0.010386142470710163, phi_a_st: 0.15982824610920177, phi_a_sw: 0.10534468894985832, dphi_t_st: -0.002431678631494214, dphi_il: 0.009109143646840186, dphi_k_st: -0.08131411591317979, dphi_a_st: 0.021329179560746512, dphi_a_sw: 0.012412390246108497, bias: -0.5754267334474815}
      swing_ankle: {phi_a_sw: -0.010786933422543003, dphi_a_sw: -0.1166855571512905, bias: 0.088173002181223}
      hip_adduction: {phi_a_st: 0.16441634791212562, dphi_a_st: -0.04700390121822356, phi_roll: 0.044245581567077884, phi_yaw: -0.13216917972601372, phi_add: 0.16996171419145356, dphi_roll: 0.21989346609426427, dphi_yaw: 0.07217027888438235, dphi_add: -0.13468295616257922, bias: 0.15391895461608848}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9001050936184557, inter_leg: 0.9748752187135789, stance_knee: 0.9813537119056355, swing_knee: 0.806087779146376, stance_ankle: 1.0742752142992757, swing_ankle: 1.0434508141595915, hip_adduction: 0.8612851570637542}
    pd_gains:
      upper_body: {kp: 36.92897151087984, kd: 1.084466105080947}
      inter_leg: {kp: 28.11000997018459, kd: 0.280027723403508}
      stance_knee: {kp: 39.556573666155124, kd: 1.3486678244776853}
      swing_knee: {kp: 2.8506655663681695, kd: 0.059465078519220255}
      stance_ankle: {kp: 34.47137114409873, kd: 0.392470498510531}
      swing_ankle: {kp: 6.869432225568683, kd: 0.37168306237805726}
      hip_adduction: {kp: 15.43020432809251, kd: 1.0411533928281187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07421837040463042, phi_a_st: -0.39374758783138886, dphi_b: -0.04730248007346688, dphi_k_st: 0.15823663300870058, dphi_k_sw: 0.0038675809476750953, dphi_a_st: 0.10191854803393932, bias: -0.49141097436413317}
      inter_leg: {phi_t_st: 0.000994282674399783, phi_il: 0.05870978352585126, phi_k_st: 0.02353141243203584, phi_k_sw: -0.10786666160605418, phi_a_st: 0.1097181369681378, dphi_il: -0.2629067836763079, bias: 0.5313811644295745}
      stance_knee: {phi_k_st: -0.07766058184954037, dphi_k_st: 0.24975013045775638, bias: 0.07009055728171414}
      swing_knee: {phi_k_sw: 0.18212016134089393, dphi_k_sw: 0.058792505993259817, bias: -0.1962804351541594}
      stance_ankle: {phi_b: -0.06483245537319127, phi_k_st: -0.014827542168418983, phi_a_st: 0.15809500050088104, phi_a_sw: 0.1323819851910812, dphi_t_st: 0.006462903048327311, dphi_il: -0.012200053139665084, dphi_k_st: -0.08396018720316993, dphi_a_st: 0.00744127438233327, dphi_a_sw: 0.022881196386309765, bias: -0.5498162601555299}
      swing_ankle: {phi_a_sw: 0.019214535312222357, dphi_a_sw: -0.11471330828006114, bias: 0.05506394862849929}
      hip_adduction: {phi_a_st: 0.181268019207806, dphi_a_st: -0.06862704527898128, phi_roll: 0.05790596652433732, phi_yaw: -0.1120860160260327, phi_add: 0.1769899519494184, dphi_roll: 0.2557922209679494, dphi_yaw: 0.08587807464420011, dphi_add: -0.10182786979922825, bias: 0.15083346241004061}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986232506718725, inter_leg: 0.9673946624429691, stance_knee: 0.9746215879672845, swing_knee: 0.8466987777229145, stance_ankle: 1.05574827728865, swing_ankle: 1.0419995756978402, hip_adduction: 0.8880193222087382}
    pd_gains:
      upper_body: {kp: 36.92612349196741, kd: 1.1108815257650375}
      inter_leg: {kp: 28.118798086526002, kd: 0.2727930846365313}
      stance_knee: {kp: 39.56242282742088, kd: 1.2548567676603313}
      swing_knee: {kp: 2.8011917949401144, kd: 0.050342109621878864}
      stance_ankle: {kp: 34.540457070853705, kd: 0.36484043844986236}
      swing_ankle: {kp: 6.832025224677425, kd: 0.40758605086683464}
      hip_adduction: {kp: 15.404058353019444, kd: 1.0626284031643896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053875248053454054, phi_a_st: -0.4145221768512449, dphi_b: -0.04362979408734105, dphi_k_st: 0.12015069874721214, dphi_k_sw: 0.014236445897808743, dphi_a_st: 0.10201966072873864, bias: -0.5027618808435854}
      inter_leg: {phi_t_st: 0.05983937537089028, phi_il: 0.08810654851629135, phi_k_st: 0.04308915030535959, phi_k_sw: -0.15080512305889554, phi_a_st: 0.12400225758627961, dphi_il: -0.29253108718786264, bias: 0.5448531000198776}
      stance_knee: {phi_k_st: -0.0837133763756813, dphi_k_st: 0.17211839120713582, bias: 0.08270407012179223}
      swing_knee: {phi_k_sw: 0.17465391948566367, dphi_k_sw: 0.04986494422746936, bias: -0.17774010326201267}
      stance_ankle: {phi_b: -0.06798151516940676, phi_k_st: -0.0040702505806765096, phi_a_st: 0.15682511067356134, phi_a_sw: 0.10709464745588114, dphi_t_st: 0.027874425513501517, dphi_il: 0.003900386335101834, dphi_k_st: -0.0876018512886805, dphi_a_st: -0.02801852184289092, dphi_a_sw: 0.017948168301598802, bias: -0.5835668507417896}
      swing_ankle: {phi_a_sw: 0.010703463516384416, dphi_a_sw: -0.14662088094050435, bias: 0.08082637429104744}
      hip_adduction: {phi_a_st: 0.15239340763855377, dphi_a_st: -0.06431552377124895, phi_roll: 0.0468686965157132, phi_yaw: -0.08288771136628646, phi_add: 0.14557208246698186, dphi_roll: 0.27636564511949263, dphi_yaw: 0.0689727309861432, dphi_add: -0.1206354998675182, bias: 0.17977780367661203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8878254059849611, inter_leg: 0.9250558191469562, stance_knee: 0.9719471530226721, swing_knee: 0.8427756301265094, stance_ankle: 1.0744817744959292, swing_ankle: 1.0220325093725404, hip_adduction: 0.8858971465898747}
    pd_gains:
      upper_body: {kp: 36.92840244935276, kd: 1.097380353611588}
      inter_leg: {kp: 28.111166240806316, kd: 0.28165519725584803}
      stance_knee: {kp: 39.55949128059027, kd: 1.280177305012912}
      swing_knee: {kp: 2.8068079221959716, kd: 0.05622813906481906}
      stance_ankle: {kp: 34.5188826007057, kd: 0.36925688795570116}
      swing_ankle: {kp: 6.836706517201399, kd: 0.35244332085543256}
      hip_adduction: {kp: 15.38405822832724, kd: 1.055223256226451}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047664447158847885, phi_a_st: -0.41370622196854845, dphi_b: -0.0592070781285165, dphi_k_st: 0.11867084054478648, dphi_k_sw: 0.02770538534232459, dphi_a_st: 0.08851989406873093, bias: -0.5002135775845477}
      inter_leg: {phi_t_st: 0.07138072232200199, phi_il: 0.08121555495864484, phi_k_st: 0.03899752208311729, phi_k_sw: -0.1456644988240274, phi_a_st: 0.12043515448928412, dphi_il: -0.2796835841446197, bias: 0.5493051462900581}
      stance_knee: {phi_k_st: -0.08926153953043203, dphi_k_st: 0.18190045884759412, bias: 0.08903257967568844}
      swing_knee: {phi_k_sw: 0.18933160252932998, dphi_k_sw: 0.02627718365869594, bias: -0.21454387258005894}
      stance_ankle: {phi_b: -0.07005982159055633, phi_k_st: 0.00964651136254284, phi_a_st: 0.13771087193719772, phi_a_sw: 0.12617465789068122, dphi_t_st: 0.03061616918690531, dphi_il: 0.01085388679978902, dphi_k_st: -0.08283234291658671, dphi_a_st: 0.01811267283493608, dphi_a_sw: 0.0359657108787764, bias: -0.5712837630068816}
      swing_ankle: {phi_a_sw: 0.012645976086884132, dphi_a_sw: -0.15437025966794765, bias: 0.07400281736667425}
      hip_adduction: {phi_a_st: 0.10961469358372385, dphi_a_st: -0.05758263539242491, phi_roll: 0.02598307297358253, phi_yaw: -0.1076791798246468, phi_add: 0.1413174466074991, dphi_roll: 0.24018161579467528, dphi_yaw: 0.043939077567854944, dphi_add: -0.1145043071672086, bias: 0.1521667200463005}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8766289257077625, inter_leg: 0.9402856685540586, stance_knee: 1.0009705124986727, swing_knee: 0.8266273360843428, stance_ankle: 1.0757771817439983, swing_ankle: 1.0429722901143812, hip_adduction: 0.8811578094919089}
    pd_gains:
      upper_body: {kp: 36.91770638027044, kd: 1.0976773377243914}
      inter_leg: {kp: 28.102433813802165, kd: 0.25827143105923545}
      stance_knee: {kp: 39.571478897064814, kd: 1.2872556256057857}
      swing_knee: {kp: 2.8094950110679484, kd: 0.07104222287686361}
      stance_ankle: {kp: 34.52628051500116, kd: 0.37336327537468406}
      swing_ankle: {kp: 6.825669008715142, kd: 0.39668309020732556}
      hip_adduction: {kp: 15.387953729636681, kd: 1.053211862832765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05431753687264353, phi_a_st: -0.42326426982256077, dphi_b: -0.04886535958959296, dphi_k_st: 0.11618237249692082, dphi_k_sw: 0.024624338849255467, dphi_a_st: 0.09293120568080941, bias: -0.49753710925625083}
      inter_leg: {phi_t_st: 0.05972491521259064, phi_il: 0.10181511185810221, phi_k_st: 0.024281664265347988, phi_k_sw: -0.16806775930000067, phi_a_st: 0.13332114917084523, dphi_il: -0.2875006847207865, bias: 0.5298743394278373}
      stance_knee: {phi_k_st: -0.0953364834493981, dphi_k_st: 0.1754489267454329, bias: 0.09090043576726539}
      swing_knee: {phi_k_sw: 0.16925602484760294, dphi_k_sw: 0.05045970974460454, bias: -0.18004692474115588}
      stance_ankle: {phi_b: -0.07576591586599896, phi_k_st: -0.0015891537093611924, phi_a_st: 0.15477288384278054, phi_a_sw: 0.11816689370400096, dphi_t_st: -0.005797828606683748, dphi_il: 0.010803008523730125, dphi_k_st: -0.10308436746096021, dphi_a_st: 0.02012123948144711, dphi_a_sw: 0.022841570449094566, bias: -0.5705889756639558}
      swing_ankle: {phi_a_sw: 0.010528968286222014, dphi_a_sw: -0.12062450351574587, bias: 0.08413721549884581}
      hip_adduction: {phi_a_st: 0.18192289104439657, dphi_a_st: -0.07365496860001328, phi_roll: 0.04540097842021199, phi_yaw: -0.11149906961072313, phi_add: 0.15759544398300224, dphi_roll: 0.2788492004706459, dphi_yaw: 0.06602755267050235, dphi_add: -0.09924310526384254, bias: 0.15884536100886001}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8870778080490107, inter_leg: 0.9543232579556388, stance_knee: 0.9689734144724776, swing_knee: 0.8449528942998541, stance_ankle: 1.0770414768439565, swing_ankle: 1.037735336268462, hip_adduction: 0.892054152272829}
    pd_gains:
      upper_body: {kp: 36.92431541128625, kd: 1.0947688432049756}
      inter_leg: {kp: 28.115555971194556, kd: 0.2720890889202112}
      stance_knee: {kp: 39.55786561140383, kd: 1.2521962212584712}
      swing_knee: {kp: 2.8117883703376494, kd: 0.05569966226370805}
      stance_ankle: {kp: 34.526921140622385, kd: 0.35118582042826074}
      swing_ankle: {kp: 6.835380646393891, kd: 0.39401550715001815}
      hip_adduction: {kp: 15.39260228936965, kd: 1.0524356055999693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0608807699803445, phi_a_st: -0.42290759876653167, dphi_b: -0.056487908157252874, dphi_k_st: 0.1263989727497296, dphi_k_sw: 0.024622378339876825, dphi_a_st: 0.09160204816867255, bias: -0.5033798078523573}
      inter_leg: {phi_t_st: 0.06020490357369061, phi_il: 0.10076574624762574, phi_k_st: 0.021746408810869613, phi_k_sw: -0.14636142717135672, phi_a_st: 0.1328201554484245, dphi_il: -0.27863064190981274, bias: 0.5470678098999452}
      stance_knee: {phi_k_st: -0.08432256756683125, dphi_k_st: 0.1818343359901198, bias: 0.07627677590753597}
      swing_knee: {phi_k_sw: 0.17798264467498356, dphi_k_sw: 0.05321421766263759, bias: -0.17613409247603862}
      stance_ankle: {phi_b: -0.07054827301324174, phi_k_st: 0.003668612669007917, phi_a_st: 0.15008673362323027, phi_a_sw: 0.11093483786610558, dphi_t_st: 0.021786568028507806, dphi_il: -0.0026563294680258366, dphi_k_st: -0.08892226986498279, dphi_a_st: 0.019265186301599423, dphi_a_sw: 0.024459074026937193, bias: -0.5683721573578618}
      swing_ankle: {phi_a_sw: 0.0015263021169089042, dphi_a_sw: -0.13135982605125532, bias: 0.049440542194914866}
      hip_adduction: {phi_a_st: 0.15010501121112785, dphi_a_st: -0.07159157534695401, phi_roll: 0.045881187565658135, phi_yaw: -0.10998849034023994, phi_add: 0.15712312039472462, dphi_roll: 0.2725203421372391, dphi_yaw: 0.06404527586016705, dphi_add: -0.09349937170863717, bias: 0.165553817716114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.892600463185817, inter_leg: 0.939898193858613, stance_knee: 0.9901468041490865, swing_knee: 0.8338732838339946, stance_ankle: 1.0674385487093465, swing_ankle: 1.0326208898034988, hip_adduction: 0.8877519820153227}
    pd_gains:
      upper_body: {kp: 36.92996316048928, kd: 1.0914277231981881}
      inter_leg: {kp: 28.104123191603016, kd: 0.2659759033712372}
      stance_knee: {kp: 39.56199161890294, kd: 1.2385658924617031}
      swing_knee: {kp: 2.7724043520376704, kd: 0.06453261739743696}
      stance_ankle: {kp: 34.546284634442394, kd: 0.36861591247388104}
      swing_ankle: {kp: 6.835091252364928, kd: 0.398202788773055}
      hip_adduction: {kp: 15.368483620058576, kd: 1.055421360858342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05792891951346209, phi_a_st: -0.42176715042839935, dphi_b: -0.04358070431545869, dphi_k_st: 0.09046102260837192, dphi_k_sw: 0.021372928940530708, dphi_a_st: 0.09137013583428252, bias: -0.5075547419584702}
      inter_leg: {phi_t_st: 0.06739959772220426, phi_il: 0.07218587271225872, phi_k_st: 0.01656530163834185, phi_k_sw: -0.12734123165563796, phi_a_st: 0.14344692544568594, dphi_il: -0.2867626563062044, bias: 0.5544140063937715}
      stance_knee: {phi_k_st: -0.07996919585639697, dphi_k_st: 0.24314482613114496, bias: 0.08942298036335526}
      swing_knee: {phi_k_sw: 0.15437783785401266, dphi_k_sw: 0.032156506582677595, bias: -0.17986596562046647}
      stance_ankle: {phi_b: -0.08158564240666555, phi_k_st: 0.0005737768600186863, phi_a_st: 0.15016298342991685, phi_a_sw: 0.11984722856221845, dphi_t_st: -0.007150318948297181, dphi_il: 0.004982004035483005, dphi_k_st: -0.11755718347900604, dphi_a_st: 0.022514441389635848, dphi_a_sw: 0.0056897480048755415, bias: -0.5844960144411997}
      swing_ankle: {phi_a_sw: 0.08643009271869828, dphi_a_sw: -0.11984809621407706, bias: 0.07624029329424888}
      hip_adduction: {phi_a_st: 0.15027668486048204, dphi_a_st: -0.05851185510605562, phi_roll: 0.035855484920382825, phi_yaw: -0.0901599504472193, phi_add: 0.17604696936434144, dphi_roll: 0.2421215825519026, dphi_yaw: 0.08330502409453784, dphi_add: -0.11526365351760995, bias: 0.1646263512252345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9028378118793279, inter_leg: 0.9377943866331576, stance_knee: 1.0028840655962061, swing_knee: 0.8425151206703874, stance_ankle: 1.1100848888986352, swing_ankle: 1.0431126577529901, hip_adduction: 0.9039440485645761}
    pd_gains:
      upper_body: {kp: 36.928794903593555, kd: 1.1160764531563168}
      inter_leg: {kp: 28.096911289255797, kd: 0.2673092510796635}
      stance_knee: {kp: 39.55317654167874, kd: 1.3424008478772806}
      swing_knee: {kp: 2.8652448606263996, kd: 0.04096953576192095}
      stance_ankle: {kp: 34.47027024356385, kd: 0.3822290765684669}
      swing_ankle: {kp: 6.868675191005543, kd: 0.3736847959066769}
      hip_adduction: {kp: 15.374215770233066, kd: 1.0569533004422242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06116435369893994, phi_a_st: -0.4528053378364476, dphi_b: -0.05872839877374739, dphi_k_st: 0.12639363403669607, dphi_k_sw: 0.014982608647478544, dphi_a_st: 0.08366417633465528, bias: -0.4972452759142029}
      inter_leg: {phi_t_st: 0.03662906080784947, phi_il: 0.09475265696350955, phi_k_st: 0.04336486150080323, phi_k_sw: -0.15671787812480334, phi_a_st: 0.13089444138514533, dphi_il: -0.2973651913295163, bias: 0.5317454345698495}
      stance_knee: {phi_k_st: -0.07770843577010299, dphi_k_st: 0.18312775625475278, bias: 0.08590658809840358}
      swing_knee: {phi_k_sw: 0.16576591175437563, dphi_k_sw: 0.03802381916722021, bias: -0.18682656204354875}
      stance_ankle: {phi_b: -0.055406229436535004, phi_k_st: 0.022155982550783708, phi_a_st: 0.1974123451237323, phi_a_sw: 0.11856422282112533, dphi_t_st: 0.0038564980500745034, dphi_il: -0.014259170386810726, dphi_k_st: -0.017092545445243766, dphi_a_st: 0.00772383958075294, dphi_a_sw: 0.024027048489617096, bias: -0.5572746632978925}
      swing_ankle: {phi_a_sw: 0.09232305987337125, dphi_a_sw: -0.14186690232795002, bias: 0.07596903549450211}
      hip_adduction: {phi_a_st: 0.17567849156869372, dphi_a_st: -0.07435327651878723, phi_roll: 0.03919175810329134, phi_yaw: -0.12937310160796217, phi_add: 0.18503232273841846, dphi_roll: 0.24093904740555727, dphi_yaw: 0.07758331062875194, dphi_add: -0.09040558101689439, bias: 0.1465982026246125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8779014550781561, inter_leg: 0.9276435130653183, stance_knee: 1.0019554233709378, swing_knee: 0.8481452904701665, stance_ankle: 1.104192044380113, swing_ankle: 1.0454364055448826, hip_adduction: 0.8843641512892648}
    pd_gains:
      upper_body: {kp: 36.92174776583383, kd: 1.1103878811110244}
      inter_leg: {kp: 28.11815071742545, kd: 0.2652227902749153}
      stance_knee: {kp: 39.56987341428253, kd: 1.2903637472623888}
      swing_knee: {kp: 2.7748455946374118, kd: 0.04669827451260198}
      stance_ankle: {kp: 34.53165641273931, kd: 0.38741097273477715}
      swing_ankle: {kp: 6.839752200018562, kd: 0.3899717138507827}
      hip_adduction: {kp: 15.378497730074526, kd: 1.0487995471007192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06445591332844208, phi_a_st: -0.44284864478145924, dphi_b: -0.06450043777627211, dphi_k_st: 0.11824114368228644, dphi_k_sw: 0.015569919611581499, dphi_a_st: 0.07815184620934561, bias: -0.49759666851763373}
      inter_leg: {phi_t_st: 0.06257088829599479, phi_il: 0.030768157869853152, phi_k_st: 0.031153798933534215, phi_k_sw: -0.14633614481729668, phi_a_st: 0.14167171223355074, dphi_il: -0.2923219087065729, bias: 0.5533425909799216}
      stance_knee: {phi_k_st: -0.09054515123158427, dphi_k_st: 0.20591641430858593, bias: 0.0926860272632098}
      swing_knee: {phi_k_sw: 0.1720809903711809, dphi_k_sw: 0.03060930969082691, bias: -0.1907680143703056}
      stance_ankle: {phi_b: -0.07182196282758507, phi_k_st: 0.007769853237423967, phi_a_st: 0.16493545162974274, phi_a_sw: 0.128251606978747, dphi_t_st: 0.0034104731536435703, dphi_il: -0.022259580354874787, dphi_k_st: -0.012815981242140617, dphi_a_st: 0.021576344589701535, dphi_a_sw: 0.0057908507738802795, bias: -0.5700848090038487}
      swing_ankle: {phi_a_sw: 0.08649534728226503, dphi_a_sw: -0.13946810767965762, bias: 0.07251002659254743}
      hip_adduction: {phi_a_st: 0.18199818504039536, dphi_a_st: -0.06545564926716643, phi_roll: 0.055157236070029536, phi_yaw: -0.12778572440256308, phi_add: 0.17847122566624313, dphi_roll: 0.27638113288604177, dphi_yaw: 0.0483984664146754, dphi_add: -0.11414344754110217, bias: 0.15119963384137655}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8972820833658421, inter_leg: 0.9349655442139253, stance_knee: 0.9914743989803886, swing_knee: 0.8313959970649145, stance_ankle: 1.0728794454551223, swing_ankle: 1.0347301760022687, hip_adduction: 0.8849895963903137}
    pd_gains:
      upper_body: {kp: 36.91576264578204, kd: 1.1005018771453745}
      inter_leg: {kp: 28.10318980981874, kd: 0.28550120252219624}
      stance_knee: {kp: 39.558430179732724, kd: 1.2570938500639826}
      swing_knee: {kp: 2.7806338914446473, kd: 0.07213453577878233}
      stance_ankle: {kp: 34.54403454719636, kd: 0.39041332402304}
      swing_ankle: {kp: 6.813991474007416, kd: 0.3679511239315795}
      hip_adduction: {kp: 15.402855223188057, kd: 1.069158275739918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05960743381495654, phi_a_st: -0.43275684821016125, dphi_b: -0.04445684300698546, dphi_k_st: 0.08926248724433922, dphi_k_sw: 0.023357560589594237, dphi_a_st: 0.12051481948466114, bias: -0.48414902743484856}
      inter_leg: {phi_t_st: 0.032558848805052415, phi_il: 0.059257832799004276, phi_k_st: 0.0430510276106444, phi_k_sw: -0.12848659794868755, phi_a_st: 0.14591183489979753, dphi_il: -0.2823810522550217, bias: 0.5291604079280456}
      stance_knee: {phi_k_st: -0.10117312253073502, dphi_k_st: 0.18666612497130944, bias: 0.09799704413810828}
      swing_knee: {phi_k_sw: 0.17002403959055926, dphi_k_sw: 0.06633324547775336, bias: -0.1818163521929601}
      stance_ankle: {phi_b: -0.0645954256746196, phi_k_st: -0.012053784776388198, phi_a_st: 0.14568888572665004, phi_a_sw: 0.12034357666226181, dphi_t_st: 0.002598561612511255, dphi_il: -0.007356889386284218, dphi_k_st: -0.11427943317595417, dphi_a_st: -0.017790419133751303, dphi_a_sw: 0.015013109670163184, bias: -0.5568771857624318}
      swing_ankle: {phi_a_sw: 0.006328016770787914, dphi_a_sw: -0.1522664897475714, bias: 0.07967916251505328}
      hip_adduction: {phi_a_st: 0.15029104241698146, dphi_a_st: -0.06260650887201351, phi_roll: 0.060893307452156833, phi_yaw: -0.09002976200125724, phi_add: 0.15316002474964724, dphi_roll: 0.24203899714638497, dphi_yaw: 0.07366330218332694, dphi_add: -0.08814308928215436, bias: 0.16753837701918775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8980846142651822, inter_leg: 0.9471068021512339, stance_knee: 0.9832555846244632, swing_knee: 0.8379563178686353, stance_ankle: 1.0745756626556615, swing_ankle: 1.029889487003486, hip_adduction: 0.8843967368077865}
    pd_gains:
      upper_body: {kp: 36.94188292555654, kd: 1.080138939563004}
      inter_leg: {kp: 28.11062101295136, kd: 0.26949709601166927}
      stance_knee: {kp: 39.56238504311061, kd: 1.2383231033817825}
      swing_knee: {kp: 2.7708475196890086, kd: 0.06651763407490263}
      stance_ankle: {kp: 34.54665626845263, kd: 0.3776208195986668}
      swing_ankle: {kp: 6.825962563187337, kd: 0.3958970460312372}
      hip_adduction: {kp: 15.366454959212524, kd: 1.0575672810988075}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061139837739872686, phi_a_st: -0.4262064705423156, dphi_b: -0.047343162610041026, dphi_k_st: 0.08737178025857759, dphi_k_sw: 0.020698300077023314, dphi_a_st: 0.08652218619931328, bias: -0.5004403640811681}
      inter_leg: {phi_t_st: 0.07784066052630723, phi_il: 0.08155097481237628, phi_k_st: 0.01763844455404476, phi_k_sw: -0.13563485787474341, phi_a_st: 0.14064801385682138, dphi_il: -0.2636745065883352, bias: 0.5638664506829315}
      stance_knee: {phi_k_st: -0.08017370023082322, dphi_k_st: 0.22245969696451062, bias: 0.09191329669807101}
      swing_knee: {phi_k_sw: 0.16134333958371827, dphi_k_sw: 0.0321518502872178, bias: -0.17833204073532818}
      stance_ankle: {phi_b: -0.06849344664227469, phi_k_st: 0.00027107165970078473, phi_a_st: 0.15571603099429004, phi_a_sw: 0.12095417455031691, dphi_t_st: -0.003475803919780864, dphi_il: -0.007603987616893253, dphi_k_st: -0.11370821665242277, dphi_a_st: 0.006631958865760036, dphi_a_sw: 0.007114955597519887, bias: -0.5803928712573999}
      swing_ankle: {phi_a_sw: 0.07935519944161551, dphi_a_sw: -0.12162386044929817, bias: 0.09313953262345322}
      hip_adduction: {phi_a_st: 0.15830560222071616, dphi_a_st: -0.04952290323791597, phi_roll: 0.034172851977331824, phi_yaw: -0.09138607065332963, phi_add: 0.167240332134911, dphi_roll: 0.24380658286279913, dphi_yaw: 0.08164895571403344, dphi_add: -0.09363239922098825, bias: 0.16488190192261462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9081631158241863, inter_leg: 0.9055223657861533, stance_knee: 0.9883540371690946, swing_knee: 0.8283064468536068, stance_ankle: 1.0899063525749941, swing_ankle: 1.0283441774076703, hip_adduction: 0.8913890728234865}
    pd_gains:
      upper_body: {kp: 36.9513624513317, kd: 1.1007248288710554}
      inter_leg: {kp: 28.11511984010046, kd: 0.2631557536987225}
      stance_knee: {kp: 39.52404546983818, kd: 1.2747465359063985}
      swing_knee: {kp: 2.7852328810818237, kd: 0.04959545683524982}
      stance_ankle: {kp: 34.527164027465155, kd: 0.39250948178305856}
      swing_ankle: {kp: 6.833102590726475, kd: 0.34606654580854596}
      hip_adduction: {kp: 15.381514858995153, kd: 1.0820734558245126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04430846322268044, phi_a_st: -0.4334258341752463, dphi_b: -0.02864892892832251, dphi_k_st: 0.11026562110094384, dphi_k_sw: 0.005266309288418116, dphi_a_st: 0.10615206565896088, bias: -0.47191393063006115}
      inter_leg: {phi_t_st: 0.025656201856898653, phi_il: 0.04251859257711292, phi_k_st: 0.03556608396907291, phi_k_sw: -0.14757683743139044, phi_a_st: 0.1374819561759609, dphi_il: -0.283557739613705, bias: 0.5250236646418911}
      stance_knee: {phi_k_st: -0.07675225071326647, dphi_k_st: 0.1740311746808703, bias: 0.08575704298010126}
      swing_knee: {phi_k_sw: 0.17454315312212032, dphi_k_sw: 0.04160602124899919, bias: -0.19853893136466647}
      stance_ankle: {phi_b: -0.07116511209763217, phi_k_st: -0.003389395402869275, phi_a_st: 0.16121672058011052, phi_a_sw: 0.13786785234044524, dphi_t_st: 0.025540963297977157, dphi_il: 0.0011104110295382316, dphi_k_st: -0.10328495553364825, dphi_a_st: 0.017680352960986627, dphi_a_sw: 0.017772919754110578, bias: -0.5674680667885389}
      swing_ankle: {phi_a_sw: 0.013203375685774172, dphi_a_sw: -0.13568354670417968, bias: 0.07772802412348805}
      hip_adduction: {phi_a_st: 0.1718850298295152, dphi_a_st: -0.06323121056849759, phi_roll: 0.04179053406289149, phi_yaw: -0.08574622203087691, phi_add: 0.18996695148127155, dphi_roll: 0.26862723281028, dphi_yaw: 0.05579096529316405, dphi_add: -0.13121082359276784, bias: 0.14464874832593091}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8909267016526595, inter_leg: 0.9523554112901395, stance_knee: 0.9878215727466868, swing_knee: 0.837855851197045, stance_ankle: 1.078390142893424, swing_ankle: 1.0333829706106854, hip_adduction: 0.893607042306432}
    pd_gains:
      upper_body: {kp: 36.908721353010236, kd: 1.097549059286493}
      inter_leg: {kp: 28.10827550095608, kd: 0.2678539190013558}
      stance_knee: {kp: 39.57277777114463, kd: 1.2825046807681977}
      swing_knee: {kp: 2.7871342866608617, kd: 0.06794371408709134}
      stance_ankle: {kp: 34.550440143249155, kd: 0.3786981471561868}
      swing_ankle: {kp: 6.83537055183477, kd: 0.39342784079882576}
      hip_adduction: {kp: 15.446988709894917, kd: 1.0454181216835694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05940995405788734, phi_a_st: -0.4364533318696624, dphi_b: -0.03400147033559544, dphi_k_st: 0.10434770387459762, dphi_k_sw: 0.00666416257435417, dphi_a_st: 0.09688318121250541, bias: -0.5183318958954404}
      inter_leg: {phi_t_st: 0.021736124523062474, phi_il: 0.0675478955511733, phi_k_st: 0.02753567567866203, phi_k_sw: -0.13355664009809398, phi_a_st: 0.15103156885949443, dphi_il: -0.27023992952453657, bias: 0.5594314061533434}
      stance_knee: {phi_k_st: -0.08263029200433014, dphi_k_st: 0.21061067321292914, bias: 0.07589633239819611}
      swing_knee: {phi_k_sw: 0.15500283325965222, dphi_k_sw: 0.0176927383848358, bias: -0.17321753720162422}
      stance_ankle: {phi_b: -0.06772535878132963, phi_k_st: 0.00022424046980836485, phi_a_st: 0.15916856745477723, phi_a_sw: 0.12097267331574046, dphi_t_st: 0.027119403531778226, dphi_il: -0.012589638098343516, dphi_k_st: -0.06528245211487028, dphi_a_st: 0.03146038825545283, dphi_a_sw: 0.00923877670679939, bias: -0.5847431325635803}
      swing_ankle: {phi_a_sw: 0.00022939862962037137, dphi_a_sw: -0.10231894621302631, bias: 0.05084672177560487}
      hip_adduction: {phi_a_st: 0.15019366579078036, dphi_a_st: -0.06398633000382671, phi_roll: 0.06041297456466134, phi_yaw: -0.10292435818777898, phi_add: 0.19156536859549253, dphi_roll: 0.25518227784913117, dphi_yaw: 0.07161333519858858, dphi_add: -0.10390513743710061, bias: 0.15261147587743001}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8734601831620693, inter_leg: 0.9640146604852959, stance_knee: 1.0053470914952158, swing_knee: 0.8072194965061655, stance_ankle: 1.0726946369323376, swing_ankle: 1.0489558805262198, hip_adduction: 0.8805493338623702}
    pd_gains:
      upper_body: {kp: 36.9180856660779, kd: 1.0942791608327553}
      inter_leg: {kp: 28.109580469956263, kd: 0.26307002220211656}
      stance_knee: {kp: 39.55281781407871, kd: 1.2744908639905181}
      swing_knee: {kp: 2.7789712357444043, kd: 0.06328562937386496}
      stance_ankle: {kp: 34.525721786779854, kd: 0.3722420983028996}
      swing_ankle: {kp: 6.827480630906774, kd: 0.39131610841254155}
      hip_adduction: {kp: 15.415212200964145, kd: 1.0491183847373042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053047519074969005, phi_a_st: -0.41188426409722495, dphi_b: -0.032422377775885566, dphi_k_st: 0.09586506598364143, dphi_k_sw: 0.012690502811837076, dphi_a_st: 0.07292355017443726, bias: -0.5021803436216123}
      inter_leg: {phi_t_st: 0.059154331265148914, phi_il: 0.06482736726726164, phi_k_st: 0.029400228884433836, phi_k_sw: -0.1499243853476283, phi_a_st: 0.14192308288739428, dphi_il: -0.2995652374903972, bias: 0.5312515183822679}
      stance_knee: {phi_k_st: -0.07537040959668657, dphi_k_st: 0.20792799571440346, bias: 0.06858923828178046}
      swing_knee: {phi_k_sw: 0.1280295979583699, dphi_k_sw: 0.06392265278897225, bias: -0.1714205403169536}
      stance_ankle: {phi_b: -0.07567769194159664, phi_k_st: -0.00030244963422554685, phi_a_st: 0.14912783650660397, phi_a_sw: 0.09121716744950252, dphi_t_st: -0.0018073653386934088, dphi_il: -0.03250308547879163, dphi_k_st: -0.019985515819215788, dphi_a_st: -0.0012364729201957596, dphi_a_sw: 0.004029633117417172, bias: -0.5671503274068171}
      swing_ankle: {phi_a_sw: -0.004396233467799205, dphi_a_sw: -0.14397550892577698, bias: 0.07665819009153343}
      hip_adduction: {phi_a_st: 0.1707233290265543, dphi_a_st: -0.03870709631140197, phi_roll: 0.04716194459464897, phi_yaw: -0.08722047373536548, phi_add: 0.17883144640004003, dphi_roll: 0.26014371200364195, dphi_yaw: 0.07271536541673629, dphi_add: -0.13191307484363052, bias: 0.14993739190316097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9016841747687967, inter_leg: 0.967717584107821, stance_knee: 0.99468636020769, swing_knee: 0.8433279736990401, stance_ankle: 1.0658899542985922, swing_ankle: 1.0507461735997625, hip_adduction: 0.9120965046918061}
    pd_gains:
      upper_body: {kp: 36.917700447342874, kd: 1.1013997361886998}
      inter_leg: {kp: 28.100284308282298, kd: 0.27417901379638865}
      stance_knee: {kp: 39.55341176060555, kd: 1.3537278353049444}
      swing_knee: {kp: 2.8616013106565013, kd: 0.059290602947554796}
      stance_ankle: {kp: 34.47514287381574, kd: 0.3979721595294587}
      swing_ankle: {kp: 6.86664182687472, kd: 0.3696058153264354}
      hip_adduction: {kp: 15.437201320915284, kd: 1.060482969153591}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048058019997080224, phi_a_st: -0.4231985003158021, dphi_b: -0.0391417816094486, dphi_k_st: 0.13579160954983832, dphi_k_sw: 0.018368620731283838, dphi_a_st: 0.09301152434309866, bias: -0.5005553722879545}
      inter_leg: {phi_t_st: 0.04386234206750798, phi_il: 0.08303407581225412, phi_k_st: 0.025019662627897, phi_k_sw: -0.12390632377937963, phi_a_st: 0.13577995107744492, dphi_il: -0.2767995613728001, bias: 0.5272894847151951}
      stance_knee: {phi_k_st: -0.09400915958620651, dphi_k_st: 0.18386616873007222, bias: 0.059036186902843256}
      swing_knee: {phi_k_sw: 0.15595284255974792, dphi_k_sw: 0.07902059899902909, bias: -0.18569691039903613}
      stance_ankle: {phi_b: -0.06799327004212352, phi_k_st: -8.508894669681467e-05, phi_a_st: 0.1938680980017195, phi_a_sw: 0.11412146327361201, dphi_t_st: 0.03268677876354465, dphi_il: -0.020063290970575413, dphi_k_st: -0.09404417974806396, dphi_a_st: -0.0058965031411593385, dphi_a_sw: 0.020140886138010967, bias: -0.5566944894500477}
      swing_ankle: {phi_a_sw: 0.011495966849963428, dphi_a_sw: -0.14836015987895335, bias: 0.05074455860961216}
      hip_adduction: {phi_a_st: 0.18001942881956723, dphi_a_st: -0.04754142113868995, phi_roll: 0.03337585434119187, phi_yaw: -0.10048485468488343, phi_add: 0.18359983662819174, dphi_roll: 0.2532919235147318, dphi_yaw: 0.08107580781968345, dphi_add: -0.10083373322748804, bias: 0.15027430110355228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8944828512672536, inter_leg: 0.9285253014875369, stance_knee: 0.9910702841830981, swing_knee: 0.8159702034211563, stance_ankle: 1.071923914257515, swing_ankle: 1.0279121056888216, hip_adduction: 0.8881678217331757}
    pd_gains:
      upper_body: {kp: 36.91829498308561, kd: 1.0965528530370727}
      inter_leg: {kp: 28.119825779035423, kd: 0.2895643570479359}
      stance_knee: {kp: 39.555639741119585, kd: 1.2619399701349026}
      swing_knee: {kp: 2.8544988211348086, kd: 0.0503209140041049}
      stance_ankle: {kp: 34.54660096705647, kd: 0.39657008138812033}
      swing_ankle: {kp: 6.811052702317476, kd: 0.3720951903890394}
      hip_adduction: {kp: 15.424856399493073, kd: 1.0629517585507902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056236370412791094, phi_a_st: -0.4020198356052422, dphi_b: -0.04212551135467264, dphi_k_st: 0.14029537334421804, dphi_k_sw: -0.014353834773558184, dphi_a_st: 0.10327021627916834, bias: -0.4975778173337068}
      inter_leg: {phi_t_st: 0.020776680433306945, phi_il: 0.06272422573936386, phi_k_st: 0.027832713909151, phi_k_sw: -0.1250167073612612, phi_a_st: 0.13070941963987923, dphi_il: -0.27540527006967785, bias: 0.5323837458735655}
      stance_knee: {phi_k_st: -0.072033601965073, dphi_k_st: 0.22383701990101024, bias: 0.0677453224941208}
      swing_knee: {phi_k_sw: 0.17449802481191742, dphi_k_sw: 0.05570891741370541, bias: -0.19865522062636318}
      stance_ankle: {phi_b: -0.07647619863155454, phi_k_st: -0.01790528555175313, phi_a_st: 0.14996511140422136, phi_a_sw: 0.1227017240035713, dphi_t_st: 0.022844844437501767, dphi_il: 0.003746131754074955, dphi_k_st: -0.09096785407157557, dphi_a_st: -0.017653804811841745, dphi_a_sw: 0.022367433840792973, bias: -0.5729020534778672}
      swing_ankle: {phi_a_sw: 0.010450537070306156, dphi_a_sw: -0.09578999265683066, bias: 0.07430066818673722}
      hip_adduction: {phi_a_st: 0.153323645600018, dphi_a_st: -0.0590253420481935, phi_roll: 0.05720109805688216, phi_yaw: -0.08547831514342992, phi_add: 0.1782842732884165, dphi_roll: 0.2436563764039484, dphi_yaw: 0.06923093672094839, dphi_add: -0.10345688573183036, bias: 0.15194195000708938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8866701792127039, inter_leg: 0.9246254425653866, stance_knee: 0.9673667301722427, swing_knee: 0.817226463369586, stance_ankle: 1.0541638391322472, swing_ankle: 1.0371974440985217, hip_adduction: 0.8982170188312109}
    pd_gains:
      upper_body: {kp: 36.939829862807514, kd: 1.0984614635196253}
      inter_leg: {kp: 28.095798570732367, kd: 0.2829871810930081}
      stance_knee: {kp: 39.56988043913087, kd: 1.2744796605765298}
      swing_knee: {kp: 2.8613356921445865, kd: 0.06334629060445914}
      stance_ankle: {kp: 34.52035516829433, kd: 0.36869473014055987}
      swing_ankle: {kp: 6.825675425485452, kd: 0.37003998846642505}
      hip_adduction: {kp: 15.383199763974622, kd: 1.0548962790268441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05342242687587976, phi_a_st: -0.4359882101795427, dphi_b: -0.04420390162954814, dphi_k_st: 0.12141827802723654, dphi_k_sw: 0.000819553631012381, dphi_a_st: 0.09681023652811852, bias: -0.4984880402441758}
      inter_leg: {phi_t_st: 0.08406036547847925, phi_il: 0.06129393800507188, phi_k_st: 0.03706968701039843, phi_k_sw: -0.10641145512491569, phi_a_st: 0.12487908752944873, dphi_il: -0.27853744959006754, bias: 0.5270297580140023}
      stance_knee: {phi_k_st: -0.08180909118222386, dphi_k_st: 0.1629348286672421, bias: 0.0879221028157202}
      swing_knee: {phi_k_sw: 0.18916854167448646, dphi_k_sw: 0.028932456595628545, bias: -0.2123468657478996}
      stance_ankle: {phi_b: -0.07337761732528024, phi_k_st: 0.0034274429662155786, phi_a_st: 0.14583615897056038, phi_a_sw: 0.10990893251143187, dphi_t_st: 0.02156995695920042, dphi_il: 0.008267615366020067, dphi_k_st: -0.0979670691521456, dphi_a_st: -0.01796731088569889, dphi_a_sw: 0.03792605253221419, bias: -0.5739298379784155}
      swing_ankle: {phi_a_sw: 0.02636779827265083, dphi_a_sw: -0.12270612937632121, bias: 0.0743814013118129}
      hip_adduction: {phi_a_st: 0.20247770197585924, dphi_a_st: -0.06212019036333381, phi_roll: 0.026164826423132392, phi_yaw: -0.12165201022564595, phi_add: 0.17240988812701546, dphi_roll: 0.261048406352817, dphi_yaw: 0.04763318258870391, dphi_add: -0.12941377777220056, bias: 0.18232690462216847}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8754831460345196, inter_leg: 0.9398235790689561, stance_knee: 0.988245214290886, swing_knee: 0.8053430538215282, stance_ankle: 1.071626071167005, swing_ankle: 1.049782552373636, hip_adduction: 0.8660350399728205}
    pd_gains:
      upper_body: {kp: 36.910511945281065, kd: 1.0998784937174315}
      inter_leg: {kp: 28.099677713873053, kd: 0.2759797611481897}
      stance_knee: {kp: 39.55863349841828, kd: 1.3359249110610605}
      swing_knee: {kp: 2.8553092254997594, kd: 0.0697378241771445}
      stance_ankle: {kp: 34.52765296398889, kd: 0.373734816055773}
      swing_ankle: {kp: 6.844293371762405, kd: 0.3605967537084025}
      hip_adduction: {kp: 15.378941853460935, kd: 1.0447391959735277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056639914716289735, phi_a_st: -0.39948457719147834, dphi_b: -0.05320423457183686, dphi_k_st: 0.11900809097725239, dphi_k_sw: 0.015013192750065577, dphi_a_st: 0.1089200236635195, bias: -0.4916570526983493}
      inter_leg: {phi_t_st: 0.060273040222054076, phi_il: 0.07609569933659413, phi_k_st: 0.012934499248477326, phi_k_sw: -0.11661662718365326, phi_a_st: 0.1325898371208828, dphi_il: -0.2685032606132076, bias: 0.5275769442479787}
      stance_knee: {phi_k_st: -0.09855667093738475, dphi_k_st: 0.1935172522998369, bias: 0.09088684186021231}
      swing_knee: {phi_k_sw: 0.18323425786730593, dphi_k_sw: 0.049324787342149165, bias: -0.1809352153123286}
      stance_ankle: {phi_b: -0.07223601683871964, phi_k_st: -0.025742185606278375, phi_a_st: 0.15126294996067113, phi_a_sw: 0.12011443969242105, dphi_t_st: -0.0038673473655757165, dphi_il: 0.024004037098425166, dphi_k_st: -0.11198844819954702, dphi_a_st: -0.008319587348699033, dphi_a_sw: 0.019988650994704635, bias: -0.5711952638738043}
      swing_ankle: {phi_a_sw: 0.00911225565898898, dphi_a_sw: -0.1127064735906479, bias: 0.05157079280514331}
      hip_adduction: {phi_a_st: 0.14473384103980869, dphi_a_st: -0.07275951646884692, phi_roll: 0.03654641114757751, phi_yaw: -0.10628302770127866, phi_add: 0.18311602917739178, dphi_roll: 0.2605674679915838, dphi_yaw: 0.07807738825103211, dphi_add: -0.10109868379480338, bias: 0.16281998110794468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8893120581026959, inter_leg: 0.9174620208283806, stance_knee: 0.9649707184356381, swing_knee: 0.8488330814171262, stance_ankle: 1.0759718618150382, swing_ankle: 1.0168341371439584, hip_adduction: 0.8772708425096787}
    pd_gains:
      upper_body: {kp: 36.92333769848373, kd: 1.0989802078315956}
      inter_leg: {kp: 28.10241934102308, kd: 0.2718348273480095}
      stance_knee: {kp: 39.55352205651783, kd: 1.2689752855194236}
      swing_knee: {kp: 2.80059539695964, kd: 0.06115576710725115}
      stance_ankle: {kp: 34.517094570045074, kd: 0.3762990479877351}
      swing_ankle: {kp: 6.837811523392842, kd: 0.36640846239530706}
      hip_adduction: {kp: 15.397203700951213, kd: 1.0590638680531563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053108935483297884, phi_a_st: -0.4229629376231907, dphi_b: -0.05175020294583284, dphi_k_st: 0.12165880443334234, dphi_k_sw: 0.02735378937775221, dphi_a_st: 0.09896232139635902, bias: -0.5030460810675519}
      inter_leg: {phi_t_st: 0.06639713253667648, phi_il: 0.08135235732518924, phi_k_st: 0.027420869490195236, phi_k_sw: -0.14687355244774908, phi_a_st: 0.13625761635986844, dphi_il: -0.2799875678920439, bias: 0.5605650374030005}
      stance_knee: {phi_k_st: -0.0750617917571422, dphi_k_st: 0.1850706297554851, bias: 0.0955488907002892}
      swing_knee: {phi_k_sw: 0.1868748746747751, dphi_k_sw: 0.03530626784672756, bias: -0.2135196987101834}
      stance_ankle: {phi_b: -0.07430484758123991, phi_k_st: 0.0038706350484103693, phi_a_st: 0.12907311881583683, phi_a_sw: 0.1326129458086615, dphi_t_st: 0.029759470412163494, dphi_il: -0.004478333039733593, dphi_k_st: -0.09135446941818881, dphi_a_st: 0.018904053302741544, dphi_a_sw: 0.02315635972511499, bias: -0.5734177357864397}
      swing_ankle: {phi_a_sw: 0.02750366508341135, dphi_a_sw: -0.15519528049293113, bias: 0.07732056651802774}
      hip_adduction: {phi_a_st: 0.11348808713198479, dphi_a_st: -0.06094441018623747, phi_roll: 0.029013224700321794, phi_yaw: -0.11110743325344419, phi_add: 0.146277604184046, dphi_roll: 0.23949600292992684, dphi_yaw: 0.043162317988497685, dphi_add: -0.12362702024803428, bias: 0.15209327665789849}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8932769714235357, inter_leg: 0.9541965492350055, stance_knee: 0.9831140772467126, swing_knee: 0.8118736246447414, stance_ankle: 1.0730834072779014, swing_ankle: 1.0264835943289843, hip_adduction: 0.8897172324318503}
    pd_gains:
      upper_body: {kp: 36.92238149387813, kd: 1.0751672808116726}
      inter_leg: {kp: 28.11981923189833, kd: 0.2664828035522819}
      stance_knee: {kp: 39.56518290629758, kd: 1.252897040024816}
      swing_knee: {kp: 2.852977396668145, kd: 0.04631721436484529}
      stance_ankle: {kp: 34.4724669275881, kd: 0.36246769662616257}
      swing_ankle: {kp: 6.8344960362348, kd: 0.3693307636930103}
      hip_adduction: {kp: 15.433898163360242, kd: 1.0520296592192864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07186725763618373, phi_a_st: -0.41568374448477324, dphi_b: -0.04758695769113604, dphi_k_st: 0.1276382325732751, dphi_k_sw: 0.010990520749072061, dphi_a_st: 0.10676930134487737, bias: -0.5027646315877774}
      inter_leg: {phi_t_st: 0.05863029096391021, phi_il: 0.05958130453102628, phi_k_st: 0.015989720030577942, phi_k_sw: -0.11338077483323268, phi_a_st: 0.12770966410087897, dphi_il: -0.2677429461109109, bias: 0.5253776749118251}
      stance_knee: {phi_k_st: -0.07408416672029296, dphi_k_st: 0.16583665494564495, bias: 0.07481875504698778}
      swing_knee: {phi_k_sw: 0.16892043539725538, dphi_k_sw: 0.04183943346473026, bias: -0.18110316886803385}
      stance_ankle: {phi_b: -0.0719104477540938, phi_k_st: -0.003202345452631666, phi_a_st: 0.15425771382522852, phi_a_sw: 0.11908692189337795, dphi_t_st: 0.0096203312191105, dphi_il: 0.007961286093949062, dphi_k_st: -0.08424775583878734, dphi_a_st: 0.02071068344461043, dphi_a_sw: 0.02300623576555298, bias: -0.5565601747865712}
      swing_ankle: {phi_a_sw: -0.0008700329463925439, dphi_a_sw: -0.14133171308226755, bias: 0.05815252381690514}
      hip_adduction: {phi_a_st: 0.1544064299584688, dphi_a_st: -0.06743917088187533, phi_roll: 0.04275496100548131, phi_yaw: -0.10908644562248673, phi_add: 0.1734494429001791, dphi_roll: 0.2784919101475105, dphi_yaw: 0.07971813426108386, dphi_add: -0.09904958249495452, bias: 0.15482498135171213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8905204493929264, inter_leg: 0.9589453432698719, stance_knee: 1.015348607675446, swing_knee: 0.828623704868893, stance_ankle: 1.0849138565802292, swing_ankle: 1.045311590307872, hip_adduction: 0.8859952708934365}
    pd_gains:
      upper_body: {kp: 36.939675444091456, kd: 1.0941831183077104}
      inter_leg: {kp: 28.124720242934746, kd: 0.2816476082286726}
      stance_knee: {kp: 39.55732062048893, kd: 1.2628204756685284}
      swing_knee: {kp: 2.770941094896228, kd: 0.05972153159562268}
      stance_ankle: {kp: 34.5265581607937, kd: 0.368538575273123}
      swing_ankle: {kp: 6.838240535054049, kd: 0.371723369137011}
      hip_adduction: {kp: 15.37353398912582, kd: 1.0503722985234014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07052938094571734, phi_a_st: -0.39955429013744437, dphi_b: -0.04763036076636479, dphi_k_st: 0.12800919193644839, dphi_k_sw: 0.005705562215553011, dphi_a_st: 0.0964489578021236, bias: -0.4865032052201844}
      inter_leg: {phi_t_st: 0.030660166914147937, phi_il: 0.07038818358861179, phi_k_st: 0.022241697799082645, phi_k_sw: -0.11343217539946521, phi_a_st: 0.12192487246105033, dphi_il: -0.29092586073645527, bias: 0.5611418420490761}
      stance_knee: {phi_k_st: -0.07033910597307884, dphi_k_st: 0.24130643745156277, bias: 0.07188202910792009}
      swing_knee: {phi_k_sw: 0.1689136062676368, dphi_k_sw: 0.044406495902697456, bias: -0.18935073134608232}
      stance_ankle: {phi_b: -0.07891056538393265, phi_k_st: 0.0005920888784731052, phi_a_st: 0.1492361635349689, phi_a_sw: 0.13494167588690134, dphi_t_st: 0.017440048337977486, dphi_il: 0.0010000103378048388, dphi_k_st: -0.11787585691738287, dphi_a_st: 0.03028824259172358, dphi_a_sw: 0.024710113039214766, bias: -0.5726733292204744}
      swing_ankle: {phi_a_sw: 0.08389461276398404, dphi_a_sw: -0.1586630922256018, bias: 0.045809309591536014}
      hip_adduction: {phi_a_st: 0.1997075032383285, dphi_a_st: -0.06342149457060454, phi_roll: 0.034649404133635354, phi_yaw: -0.12276688507118944, phi_add: 0.1756944366367179, dphi_roll: 0.26695821677425036, dphi_yaw: 0.04143802997387955, dphi_add: -0.12030074182038467, bias: 0.1563174006760035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8749637644403047, inter_leg: 0.9339218246054499, stance_knee: 0.9757689832096835, swing_knee: 0.8471814556654365, stance_ankle: 1.06382556918561, swing_ankle: 1.0468883995256097, hip_adduction: 0.8821630547351371}
    pd_gains:
      upper_body: {kp: 36.91706704110855, kd: 1.0836141407236708}
      inter_leg: {kp: 28.114364218281718, kd: 0.2905977323499258}
      stance_knee: {kp: 39.56213267670996, kd: 1.2466609568874634}
      swing_knee: {kp: 2.770998074201316, kd: 0.06461118713490585}
      stance_ankle: {kp: 34.50430000399667, kd: 0.3511390367343451}
      swing_ankle: {kp: 6.86334843446, kd: 0.39117948959001064}
      hip_adduction: {kp: 15.372689329680616, kd: 1.0492197847982465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0660007977867018, phi_a_st: -0.4164727910035771, dphi_b: -0.04890008712010349, dphi_k_st: 0.11657159785383056, dphi_k_sw: 0.007360621078350633, dphi_a_st: 0.10340086308544938, bias: -0.5013299292977532}
      inter_leg: {phi_t_st: 0.05379026665530359, phi_il: 0.0726040856554971, phi_k_st: 0.0370207429978836, phi_k_sw: -0.15582369419254477, phi_a_st: 0.11917396840891968, dphi_il: -0.2625755530001885, bias: 0.5548868434878058}
      stance_knee: {phi_k_st: -0.09267796397535873, dphi_k_st: 0.19873412939578433, bias: 0.08426705801665524}
      swing_knee: {phi_k_sw: 0.16935835217679457, dphi_k_sw: 0.04021913532273347, bias: -0.1762489107032625}
      stance_ankle: {phi_b: -0.06303150130093425, phi_k_st: -0.00891712783214072, phi_a_st: 0.1638644671002576, phi_a_sw: 0.11978642005603946, dphi_t_st: -0.004739676762682096, dphi_il: -0.013495478082729679, dphi_k_st: -0.1053155484506164, dphi_a_st: 0.02228412850292316, dphi_a_sw: 0.0008182058750139899, bias: -0.5683989645716876}
      swing_ankle: {phi_a_sw: 0.09319103692241125, dphi_a_sw: -0.11806499690640362, bias: 0.0764939668380881}
      hip_adduction: {phi_a_st: 0.13911275535092038, dphi_a_st: -0.08134877683264656, phi_roll: 0.05468509019124931, phi_yaw: -0.11502080355932572, phi_add: 0.18044207756368083, dphi_roll: 0.28091730322098, dphi_yaw: 0.058285199102222233, dphi_add: -0.09048754283890756, bias: 0.1478816711558299}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8891477215988979, inter_leg: 0.9635943358130465, stance_knee: 0.9748468581708186, swing_knee: 0.8196659036248611, stance_ankle: 1.0761532233329656, swing_ankle: 1.0187448647838468, hip_adduction: 0.8762399966692168}
    pd_gains:
      upper_body: {kp: 36.915830850332405, kd: 1.0922101222243157}
      inter_leg: {kp: 28.091820568284415, kd: 0.26664873749960577}
      stance_knee: {kp: 39.550208046466466, kd: 1.270309317050393}
      swing_knee: {kp: 2.8085411936983884, kd: 0.0602485445808434}
      stance_ankle: {kp: 34.51933368532221, kd: 0.37674098493191127}
      swing_ankle: {kp: 6.823789748946735, kd: 0.36729579675567636}
      hip_adduction: {kp: 15.387784834167594, kd: 1.054160238154016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06558121474344562, phi_a_st: -0.4278823139395094, dphi_b: -0.06391636255885833, dphi_k_st: 0.1181559966202984, dphi_k_sw: -0.0019681163004499538, dphi_a_st: 0.10024934524584045, bias: -0.48956148640824565}
      inter_leg: {phi_t_st: 0.017660458253569968, phi_il: 0.07403790097072871, phi_k_st: 0.025578927148202715, phi_k_sw: -0.14948638617030824, phi_a_st: 0.15168817294880974, dphi_il: -0.30440690589989494, bias: 0.5365024347487413}
      stance_knee: {phi_k_st: -0.0895286046252322, dphi_k_st: 0.16003973517640188, bias: 0.06919928111485465}
      swing_knee: {phi_k_sw: 0.16051056618429144, dphi_k_sw: 0.0466224020556638, bias: -0.21434395227575603}
      stance_ankle: {phi_b: -0.07118981572659866, phi_k_st: -0.012744621446780515, phi_a_st: 0.15670175445471016, phi_a_sw: 0.11291411493463681, dphi_t_st: -0.0029581319708870276, dphi_il: -0.010691331704735879, dphi_k_st: -0.056130037127303814, dphi_a_st: 0.02346229093562379, dphi_a_sw: 0.01014659681521906, bias: -0.5739104158590039}
      swing_ankle: {phi_a_sw: 0.07808357338198994, dphi_a_sw: -0.14454702292606922, bias: 0.06938322793735625}
      hip_adduction: {phi_a_st: 0.19779007484919292, dphi_a_st: -0.049764055744057234, phi_roll: 0.06797700670312036, phi_yaw: -0.11825947505851686, phi_add: 0.15360923837834892, dphi_roll: 0.25810670250200896, dphi_yaw: 0.084736070783989, dphi_add: -0.12595280685774793, bias: 0.14725949117453274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8900484097204144, inter_leg: 0.9376185012329855, stance_knee: 0.9887733679664943, swing_knee: 0.8333577339947317, stance_ankle: 1.0727396154589106, swing_ankle: 1.043710517809804, hip_adduction: 0.8579488596262812}
    pd_gains:
      upper_body: {kp: 36.91729977529558, kd: 1.0923824965969866}
      inter_leg: {kp: 28.12411814797985, kd: 0.2793376052752866}
      stance_knee: {kp: 39.568839810310216, kd: 1.288266846818897}
      swing_knee: {kp: 2.85913445842991, kd: 0.07252763722199781}
      stance_ankle: {kp: 34.4854790403635, kd: 0.3718682533335552}
      swing_ankle: {kp: 6.8256724362025185, kd: 0.3623173332795756}
      hip_adduction: {kp: 15.411253487168608, kd: 1.0340985249517967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06809857971456316, phi_a_st: -0.4137402803135787, dphi_b: -0.04102392781396352, dphi_k_st: 0.10620689631730425, dphi_k_sw: 0.013006046829866096, dphi_a_st: 0.09519030235969966, bias: -0.5001559754879875}
      inter_leg: {phi_t_st: 0.02918632827734761, phi_il: 0.06885450539993, phi_k_st: 0.038260832638029, phi_k_sw: -0.16156877751299176, phi_a_st: 0.14496675842730083, dphi_il: -0.2653794394160758, bias: 0.5414400624889822}
      stance_knee: {phi_k_st: -0.08138808609397785, dphi_k_st: 0.22068180452744532, bias: 0.0688396744148763}
      swing_knee: {phi_k_sw: 0.15357761023042754, dphi_k_sw: 0.06301264718217392, bias: -0.17441278000790136}
      stance_ankle: {phi_b: -0.06597788960849356, phi_k_st: -0.006806160388618516, phi_a_st: 0.14387861294176257, phi_a_sw: 0.1211772125885732, dphi_t_st: 0.020042347895356846, dphi_il: -0.017121032231343102, dphi_k_st: -0.08565755911547834, dphi_a_st: 0.006457305826757271, dphi_a_sw: 0.023436456022158113, bias: -0.5650788149989624}
      swing_ankle: {phi_a_sw: 0.013878423425788183, dphi_a_sw: -0.11071017550560235, bias: 0.05169031197102323}
      hip_adduction: {phi_a_st: 0.18559384474158738, dphi_a_st: -0.06021817085721538, phi_roll: 0.060118707655179585, phi_yaw: -0.09006821252830587, phi_add: 0.18675710157801795, dphi_roll: 0.24534289782459087, dphi_yaw: 0.06951579437242596, dphi_add: -0.09532317496009429, bias: 0.15391776199351248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.890215516505786, inter_leg: 0.9369913324710374, stance_knee: 0.9924801106135754, swing_knee: 0.8289402413725052, stance_ankle: 1.0753212479216046, swing_ankle: 1.0244205818786376, hip_adduction: 0.8880418232859334}
    pd_gains:
      upper_body: {kp: 36.93520585095587, kd: 1.0950837325083005}
      inter_leg: {kp: 28.108564261642815, kd: 0.27223893325036624}
      stance_knee: {kp: 39.56167551709053, kd: 1.2389617224815452}
      swing_knee: {kp: 2.7691210463351235, kd: 0.06982997002874718}
      stance_ankle: {kp: 34.54860379789459, kd: 0.3820254209547056}
      swing_ankle: {kp: 6.824631578595557, kd: 0.3668271992641262}
      hip_adduction: {kp: 15.36816660118621, kd: 1.0607795245085307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04672768549381414, phi_a_st: -0.4057514321742267, dphi_b: -0.040702175997592425, dphi_k_st: 0.08999783128923342, dphi_k_sw: 0.02240385984497845, dphi_a_st: 0.0955896665867432, bias: -0.5103359623403452}
      inter_leg: {phi_t_st: 0.06664053422684067, phi_il: 0.06929608054480708, phi_k_st: 0.02261405445591686, phi_k_sw: -0.1394932827644012, phi_a_st: 0.13976311555764903, dphi_il: -0.2856755976763979, bias: 0.5570233932455175}
      stance_knee: {phi_k_st: -0.08875773595640149, dphi_k_st: 0.24663895695517588, bias: 0.09343143920732219}
      swing_knee: {phi_k_sw: 0.14982901966127526, dphi_k_sw: 0.0289038623547267, bias: -0.18991671278697}
      stance_ankle: {phi_b: -0.08451450334384837, phi_k_st: -0.004677776748021509, phi_a_st: 0.14058573370732633, phi_a_sw: 0.11689801397691862, dphi_t_st: 0.01673952650921115, dphi_il: 0.00906619690516755, dphi_k_st: -0.11736013173334911, dphi_a_st: 0.01631290568546152, dphi_a_sw: 0.020433845374782586, bias: -0.5782753094141676}
      swing_ankle: {phi_a_sw: 0.0037521160300247195, dphi_a_sw: -0.16156515958347162, bias: 0.0764730775952433}
      hip_adduction: {phi_a_st: 0.11237077554181514, dphi_a_st: -0.0639191185561833, phi_roll: 0.03564415464664472, phi_yaw: -0.08632373385560384, phi_add: 0.18194182926068317, dphi_roll: 0.2400291894022633, dphi_yaw: 0.039484086832462455, dphi_add: -0.11305152795093963, bias: 0.16596411666682484}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8952688526981194, inter_leg: 0.9618724144788986, stance_knee: 0.9979129782872944, swing_knee: 0.8422797070128378, stance_ankle: 1.076001779790905, swing_ankle: 1.0484965224152547, hip_adduction: 0.9091239614332416}
    pd_gains:
      upper_body: {kp: 36.91542016778506, kd: 1.0996117803051435}
      inter_leg: {kp: 28.09913896888078, kd: 0.26860358481623375}
      stance_knee: {kp: 39.55219555777702, kd: 1.347248504888363}
      swing_knee: {kp: 2.862409680269452, kd: 0.059414747276116585}
      stance_ankle: {kp: 34.4746378059361, kd: 0.391007877622154}
      swing_ankle: {kp: 6.865122156091012, kd: 0.38583515778895827}
      hip_adduction: {kp: 15.439318695778814, kd: 1.0640142403843809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05214596114362793, phi_a_st: -0.425983125396354, dphi_b: -0.03523708025048705, dphi_k_st: 0.14296556906948046, dphi_k_sw: 0.018103723533716864, dphi_a_st: 0.09048340733264648, bias: -0.5016484854096048}
      inter_leg: {phi_t_st: 0.03410637501069113, phi_il: 0.08499399504732748, phi_k_st: 0.014509169379625195, phi_k_sw: -0.1276097914177768, phi_a_st: 0.13744921396635704, dphi_il: -0.2835323208911415, bias: 0.5214936671237137}
      stance_knee: {phi_k_st: -0.07955356292149038, dphi_k_st: 0.1872341790239374, bias: 0.06202795905444692}
      swing_knee: {phi_k_sw: 0.1715760502098428, dphi_k_sw: 0.07952565148548825, bias: -0.19198621085388629}
      stance_ankle: {phi_b: -0.06221489132306057, phi_k_st: -9.868004439132349e-05, phi_a_st: 0.1881444808846944, phi_a_sw: 0.10428771991681762, dphi_t_st: 0.02807673725932566, dphi_il: -0.028173463751323295, dphi_k_st: -0.09804868335264298, dphi_a_st: 0.008325050614493944, dphi_a_sw: 0.03179975096905848, bias: -0.5577206155158966}
      swing_ankle: {phi_a_sw: 0.019580735747549906, dphi_a_sw: -0.15514695802966294, bias: 0.04800347472361799}
      hip_adduction: {phi_a_st: 0.16843555040502922, dphi_a_st: -0.050967834860642526, phi_roll: 0.04259120028648649, phi_yaw: -0.11072091945011071, phi_add: 0.18699385975614147, dphi_roll: 0.24797836421533728, dphi_yaw: 0.07597960424576088, dphi_add: -0.11055128599420405, bias: 0.166846302444759}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8962551073453917, inter_leg: 0.9221405587629723, stance_knee: 0.9675231577308647, swing_knee: 0.8414485845261898, stance_ankle: 1.076632977019789, swing_ankle: 1.0220050388903514, hip_adduction: 0.8849895963903137}
    pd_gains:
      upper_body: {kp: 36.93115092587372, kd: 1.098724666884894}
      inter_leg: {kp: 28.10516336330542, kd: 0.268180156226802}
      stance_knee: {kp: 39.55656451978258, kd: 1.2752091507183636}
      swing_knee: {kp: 2.7806338914446473, kd: 0.05834333391609885}
      stance_ankle: {kp: 34.54403454719636, kd: 0.3725723626186619}
      swing_ankle: {kp: 6.838023880353888, kd: 0.35806804661248914}
      hip_adduction: {kp: 15.388047921342663, kd: 1.0580357435612395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0638768158214267, phi_a_st: -0.41507564159171406, dphi_b: -0.05022925156865509, dphi_k_st: 0.11851886567545263, dphi_k_sw: 0.023357560589594237, dphi_a_st: 0.09634592109997102, bias: -0.5046328351411988}
      inter_leg: {phi_t_st: 0.06278734762271052, phi_il: 0.08133801760431048, phi_k_st: 0.0430510276106444, phi_k_sw: -0.142754166467814, phi_a_st: 0.14591183489979753, dphi_il: -0.28511876439254297, bias: 0.5261027644273405}
      stance_knee: {phi_k_st: -0.10117312253073502, dphi_k_st: 0.18666612497130944, bias: 0.08784335500814541}
      swing_knee: {phi_k_sw: 0.1882608698879812, dphi_k_sw: 0.03233318861675538, bias: -0.21259742476717852}
      stance_ankle: {phi_b: -0.0645954256746196, phi_k_st: -0.012053784776388198, phi_a_st: 0.14690010480493385, phi_a_sw: 0.13007983627908065, dphi_t_st: 0.002598561612511255, dphi_il: -0.00026493183050947753, dphi_k_st: -0.0905756037455162, dphi_a_st: 0.016293602791847887, dphi_a_sw: 0.029576117632100236, bias: -0.5743346103102165}
      swing_ankle: {phi_a_sw: 0.01429205203531577, dphi_a_sw: -0.11097701105862723, bias: 0.0958245672679036}
      hip_adduction: {phi_a_st: 0.15029104241698146, dphi_a_st: -0.05894532773486487, phi_roll: 0.03194058236148574, phi_yaw: -0.10952907049402856, phi_add: 0.14393046553709293, dphi_roll: 0.23224838815324897, dphi_yaw: 0.0660188582158574, dphi_add: -0.11712583679178656, bias: 0.15283534121996767}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8846070555187031, inter_leg: 0.9321574135940279, stance_knee: 0.9686365184561495, swing_knee: 0.8374251348958712, stance_ankle: 1.063716558226647, swing_ankle: 1.0313812621838843, hip_adduction: 0.8825103940150699}
    pd_gains:
      upper_body: {kp: 36.9178426467434, kd: 1.0902183508978505}
      inter_leg: {kp: 28.111290983477083, kd: 0.27958253927932947}
      stance_knee: {kp: 39.570133205432434, kd: 1.2440126963834655}
      swing_knee: {kp: 2.7683035824085986, kd: 0.06336950680863476}
      stance_ankle: {kp: 34.53564578234582, kd: 0.35475884437457345}
      swing_ankle: {kp: 6.829606760235011, kd: 0.3902356430427047}
      hip_adduction: {kp: 15.37885817879437, kd: 1.0342127083130574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0521548205638945, phi_a_st: -0.40778088361812725, dphi_b: -0.04855338022817594, dphi_k_st: 0.12119317714250936, dphi_k_sw: 0.008243815243282595, dphi_a_st: 0.09976381123247786, bias: -0.5069823058048618}
      inter_leg: {phi_t_st: 0.05212043670462396, phi_il: 0.08215136472666516, phi_k_st: 0.046372023671673195, phi_k_sw: -0.16152455528357754, phi_a_st: 0.12675526839318446, dphi_il: -0.2687401081329075, bias: 0.5531668078167574}
      stance_knee: {phi_k_st: -0.09953227525892001, dphi_k_st: 0.15961929490087856, bias: 0.0906577943771713}
      swing_knee: {phi_k_sw: 0.16770580043638678, dphi_k_sw: 0.046287941725207, bias: -0.17144977945954926}
      stance_ankle: {phi_b: -0.07187167259923952, phi_k_st: 0.00584690156519134, phi_a_st: 0.15591808003398602, phi_a_sw: 0.1203672800020282, dphi_t_st: 0.007089889767369276, dphi_il: 0.010414649884638588, dphi_k_st: -0.10078368108735579, dphi_a_st: 0.018549297289194404, dphi_a_sw: 0.0052355420841670676, bias: -0.5823375623957684}
      swing_ankle: {phi_a_sw: 0.015326805786479276, dphi_a_sw: -0.12111633921704291, bias: 0.08171037998006876}
      hip_adduction: {phi_a_st: 0.15221038110131127, dphi_a_st: -0.0830587730685196, phi_roll: 0.043787504148627795, phi_yaw: -0.10677472352427164, phi_add: 0.1747695997755705, dphi_roll: 0.2772423797372268, dphi_yaw: 0.06748545007681772, dphi_add: -0.08313990402335592, bias: 0.14960104837332278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8901794247230834, inter_leg: 0.9613773488770894, stance_knee: 0.9745786658173632, swing_knee: 0.8513908419131485, stance_ankle: 1.0796832720164156, swing_ankle: 1.0258930779794948, hip_adduction: 0.8857121542846024}
    pd_gains:
      upper_body: {kp: 36.92270602969481, kd: 1.0958867099033855}
      inter_leg: {kp: 28.10516336330542, kd: 0.27485182127785845}
      stance_knee: {kp: 39.55656451978258, kd: 1.2747213837288358}
      swing_knee: {kp: 2.8017617217944464, kd: 0.05156453017693809}
      stance_ankle: {kp: 34.52202762603466, kd: 0.3725723626186619}
      swing_ankle: {kp: 6.838824783014993, kd: 0.35806804661248914}
      hip_adduction: {kp: 15.388838665814566, kd: 1.0505672114313125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04676673960338785, phi_a_st: -0.41507564159171406, dphi_b: -0.05221723775297718, dphi_k_st: 0.11851886567545263, dphi_k_sw: 0.019658013104760303, dphi_a_st: 0.09332997531607097, bias: -0.5057341706932671}
      inter_leg: {phi_t_st: 0.06819147749052043, phi_il: 0.08133801760431048, phi_k_st: 0.03405773606060852, phi_k_sw: -0.1505237005702965, phi_a_st: 0.13342596587819816, dphi_il: -0.279131825975399, bias: 0.5581987177648331}
      stance_knee: {phi_k_st: -0.07812312270740492, dphi_k_st: 0.17717921309374438, bias: 0.08784335500814541}
      swing_knee: {phi_k_sw: 0.1882608698879812, dphi_k_sw: 0.047066010127872586, bias: -0.20572388398711816}
      stance_ankle: {phi_b: -0.06824395687660101, phi_k_st: 0.0032713152668650603, phi_a_st: 0.15427369926607387, phi_a_sw: 0.13007983627908065, dphi_t_st: 0.02565922612636413, dphi_il: -0.00026493183050947753, dphi_k_st: -0.0905756037455162, dphi_a_st: 0.01195232558938207, dphi_a_sw: 0.02640253835957559, bias: -0.5844857814888639}
      swing_ankle: {phi_a_sw: 0.01429205203531577, dphi_a_sw: -0.14113415825146614, bias: 0.07718783733215993}
      hip_adduction: {phi_a_st: 0.14451682909197078, dphi_a_st: -0.07038452046716019, phi_roll: 0.03194058236148574, phi_yaw: -0.10558072632737336, phi_add: 0.14393046553709293, dphi_roll: 0.25416177378160926, dphi_yaw: 0.0415330711431985, dphi_add: -0.11712583679178656, bias: 0.14466405271883204}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8955987820596528, inter_leg: 0.9291168986904725, stance_knee: 1.008284267986902, swing_knee: 0.8188979366266494, stance_ankle: 1.0751565980559905, swing_ankle: 1.0273119411811968, hip_adduction: 0.8830174711586738}
    pd_gains:
      upper_body: {kp: 36.91853287562843, kd: 1.087521000633071}
      inter_leg: {kp: 28.126556744342384, kd: 0.28472573467017503}
      stance_knee: {kp: 39.55229290123266, kd: 1.3411877259702998}
      swing_knee: {kp: 2.775264581058164, kd: 0.07112511286561407}
      stance_ankle: {kp: 34.536850559341545, kd: 0.38631312430327713}
      swing_ankle: {kp: 6.835339056964563, kd: 0.3729217674535276}
      hip_adduction: {kp: 15.448351027127933, kd: 1.0506834287076574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04440486982319395, phi_a_st: -0.43859260621101537, dphi_b: -0.06730154044347376, dphi_k_st: 0.10145477852080914, dphi_k_sw: 0.004799431479747582, dphi_a_st: 0.10541281903361334, bias: -0.5120735160884664}
      inter_leg: {phi_t_st: 0.06284520597770299, phi_il: 0.07082896876271705, phi_k_st: 0.02637337496581405, phi_k_sw: -0.1337385076870353, phi_a_st: 0.13229216322143386, dphi_il: -0.28144501340049205, bias: 0.5587305271117433}
      stance_knee: {phi_k_st: -0.08494947279759658, dphi_k_st: 0.24940268795268683, bias: 0.0889306322365657}
      swing_knee: {phi_k_sw: 0.18213759758447257, dphi_k_sw: 0.029050327113859832, bias: -0.18921044374484403}
      stance_ankle: {phi_b: -0.08523073711782474, phi_k_st: 0.010946368332818701, phi_a_st: 0.14393150923504663, phi_a_sw: 0.1069694697956104, dphi_t_st: 0.025245809204254347, dphi_il: 0.008264523813467305, dphi_k_st: -0.10550904514221784, dphi_a_st: 0.025492532909293396, dphi_a_sw: 0.013939091050245142, bias: -0.5846546402902221}
      swing_ankle: {phi_a_sw: 0.013070322600925353, dphi_a_sw: -0.11079321685720013, bias: 0.07005461387962406}
      hip_adduction: {phi_a_st: 0.1390572914655056, dphi_a_st: -0.06614324146380093, phi_roll: 0.060772503778743166, phi_yaw: -0.105234865333826, phi_add: 0.18713521511215978, dphi_roll: 0.2577946206138606, dphi_yaw: 0.07674950666941763, dphi_add: -0.10325977949046629, bias: 0.14158050070689548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8867756013744051, inter_leg: 0.9534328087953098, stance_knee: 1.0093928628809674, swing_knee: 0.8166464487059587, stance_ankle: 1.0667046969414686, swing_ankle: 1.0353669068432232, hip_adduction: 0.8835599750389326}
    pd_gains:
      upper_body: {kp: 36.94616160013084, kd: 1.1040392678390563}
      inter_leg: {kp: 28.102049783799345, kd: 0.2769953651365476}
      stance_knee: {kp: 39.58977772936572, kd: 1.3417050456176778}
      swing_knee: {kp: 2.772653082856493, kd: 0.061989575820384356}
      stance_ankle: {kp: 34.493014688706516, kd: 0.38021141204086495}
      swing_ankle: {kp: 6.839162655355209, kd: 0.365589560838877}
      hip_adduction: {kp: 15.391759798714075, kd: 1.0492930048330615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06885907464063781, phi_a_st: -0.43863179119166296, dphi_b: -0.05185857371439434, dphi_k_st: 0.1158144753675443, dphi_k_sw: -0.0006694164547190939, dphi_a_st: 0.07957292171674948, bias: -0.5058222313008551}
      inter_leg: {phi_t_st: 0.07313311200463152, phi_il: 0.07151907686577745, phi_k_st: 0.01876420147817099, phi_k_sw: -0.10779311707509397, phi_a_st: 0.12962648541749844, dphi_il: -0.28007724791723987, bias: 0.5280471791770942}
      stance_knee: {phi_k_st: -0.08631716919257718, dphi_k_st: 0.25291067107967613, bias: 0.07955234521774475}
      swing_knee: {phi_k_sw: 0.15074001918874297, dphi_k_sw: 0.02741537166407693, bias: -0.1790147539119129}
      stance_ankle: {phi_b: -0.08258105683183699, phi_k_st: 0.0022825444232218504, phi_a_st: 0.17877215682188907, phi_a_sw: 0.10729888106465277, dphi_t_st: 0.018409591152666792, dphi_il: 0.01346314200234699, dphi_k_st: -0.0508552038859107, dphi_a_st: -0.021404102746856613, dphi_a_sw: 0.020756600784268525, bias: -0.5753043740812864}
      swing_ankle: {phi_a_sw: 0.013256157658953122, dphi_a_sw: -0.12730297046491615, bias: 0.05776869218347839}
      hip_adduction: {phi_a_st: 0.2059575163933236, dphi_a_st: -0.059566701866013566, phi_roll: 0.07097953830124003, phi_yaw: -0.1185663554649114, phi_add: 0.18228862501493295, dphi_roll: 0.25416407270668434, dphi_yaw: 0.07496320185326523, dphi_add: -0.10373118682921353, bias: 0.1508169644134154}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8932893756186799, inter_leg: 0.9332987535678592, stance_knee: 0.9904987422822826, swing_knee: 0.8290886465241194, stance_ankle: 1.0661111069552691, swing_ankle: 1.035263955914842, hip_adduction: 0.884905836886658}
    pd_gains:
      upper_body: {kp: 36.93408374436808, kd: 1.0837093803499895}
      inter_leg: {kp: 28.098920554468343, kd: 0.2664974206010628}
      stance_knee: {kp: 39.524839654779626, kd: 1.2322111010988717}
      swing_knee: {kp: 2.7726792139993894, kd: 0.07346778643437171}
      stance_ankle: {kp: 34.546198899752326, kd: 0.36250221324364884}
      swing_ankle: {kp: 6.832545108079778, kd: 0.39847684479716133}
      hip_adduction: {kp: 15.382982720641468, kd: 1.062834180886561}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06037847686840248, phi_a_st: -0.42882258826703407, dphi_b: -0.044303974809373495, dphi_k_st: 0.08984484885374971, dphi_k_sw: 0.019232672139203884, dphi_a_st: 0.08768104932754597, bias: -0.497867609002736}
      inter_leg: {phi_t_st: 0.06798929077831722, phi_il: 0.07901287563778055, phi_k_st: 0.04425991732394397, phi_k_sw: -0.1323757636448987, phi_a_st: 0.14206004699998703, dphi_il: -0.2871917322349698, bias: 0.5576194928153606}
      stance_knee: {phi_k_st: -0.09890868378355698, dphi_k_st: 0.1895995297705393, bias: 0.09445545383051956}
      swing_knee: {phi_k_sw: 0.15117903515825887, dphi_k_sw: 0.04392879882810971, bias: -0.17938244710662601}
      stance_ankle: {phi_b: -0.0647846567478602, phi_k_st: -0.01718792557766368, phi_a_st: 0.14519895524875157, phi_a_sw: 0.11777301442229571, dphi_t_st: -0.003228465489853909, dphi_il: -0.005070965322287305, dphi_k_st: -0.12308816473159424, dphi_a_st: 0.01357986680130158, dphi_a_sw: -0.00022839961295712495, bias: -0.5448295883196573}
      swing_ankle: {phi_a_sw: 0.09069759240267844, dphi_a_sw: -0.11439781575247976, bias: 0.0977414422236056}
      hip_adduction: {phi_a_st: 0.15537742613777372, dphi_a_st: -0.06841153736292009, phi_roll: 0.03051716640905732, phi_yaw: -0.0883015916334269, phi_add: 0.17402092768191038, dphi_roll: 0.24026543157560068, dphi_yaw: 0.07055683551453913, dphi_add: -0.08326408222099686, bias: 0.14639605927483973}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8948632268256702, inter_leg: 0.9345980864258611, stance_knee: 1.0056400006619204, swing_knee: 0.8312070452422533, stance_ankle: 1.1195972050660068, swing_ankle: 1.0471314505630813, hip_adduction: 0.889043157524081}
    pd_gains:
      upper_body: {kp: 36.936059992091835, kd: 1.1094107839294558}
      inter_leg: {kp: 28.104441922125517, kd: 0.27369050158120783}
      stance_knee: {kp: 39.570046002492795, kd: 1.237383754234625}
      swing_knee: {kp: 2.765612540235385, kd: 0.07604090827938516}
      stance_ankle: {kp: 34.52095389350639, kd: 0.38474674728401237}
      swing_ankle: {kp: 6.828908548871605, kd: 0.40653516711979015}
      hip_adduction: {kp: 15.385753056354455, kd: 1.0385903802161778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06203938928409158, phi_a_st: -0.42171536404742355, dphi_b: -0.04880685527620455, dphi_k_st: 0.11854887733122033, dphi_k_sw: 0.02338356037031217, dphi_a_st: 0.08390546296585186, bias: -0.4907237266103371}
      inter_leg: {phi_t_st: 0.05614365738362255, phi_il: 0.04335878458069271, phi_k_st: 0.028713152016306795, phi_k_sw: -0.15962538431589518, phi_a_st: 0.1428899188428849, dphi_il: -0.28432914736057185, bias: 0.533584799378166}
      stance_knee: {phi_k_st: -0.11119421851183697, dphi_k_st: 0.19057419645149593, bias: 0.11165086188571409}
      swing_knee: {phi_k_sw: 0.16510649816069473, dphi_k_sw: 0.04788731856980022, bias: -0.17895267848798327}
      stance_ankle: {phi_b: -0.06885005122454758, phi_k_st: -0.012644330654956362, phi_a_st: 0.1473640481445659, phi_a_sw: 0.10885928184362056, dphi_t_st: 0.0008643902169893924, dphi_il: 0.017787636815374736, dphi_k_st: -0.09950310392798803, dphi_a_st: -0.014525916650510467, dphi_a_sw: 0.03516334525267481, bias: -0.5685790667940495}
      swing_ankle: {phi_a_sw: 0.016370725327620426, dphi_a_sw: -0.1151008425582324, bias: 0.09481435641071029}
      hip_adduction: {phi_a_st: 0.14542983368509377, dphi_a_st: -0.07198324762266713, phi_roll: 0.029602898378293507, phi_yaw: -0.108434639327971, phi_add: 0.18828363647409802, dphi_roll: 0.22967873346934636, dphi_yaw: 0.08505194476831111, dphi_add: -0.10180586399663297, bias: 0.1602393009041007}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.894881628845648, inter_leg: 0.9213335788789028, stance_knee: 0.9586005629048739, swing_knee: 0.8359872054305701, stance_ankle: 1.083209872357917, swing_ankle: 1.0196984189553264, hip_adduction: 0.8910459390361698}
    pd_gains:
      upper_body: {kp: 36.9234817074361, kd: 1.0915175062571125}
      inter_leg: {kp: 28.105972313116816, kd: 0.28547859887980837}
      stance_knee: {kp: 39.552768899426354, kd: 1.274489359423184}
      swing_knee: {kp: 2.8011224360764433, kd: 0.05960647862241325}
      stance_ankle: {kp: 34.522634008207156, kd: 0.3692121109423388}
      swing_ankle: {kp: 6.84070098288258, kd: 0.35418100220852167}
      hip_adduction: {kp: 15.38574845857165, kd: 1.0524603050411705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047884263591161685, phi_a_st: -0.4142042819513668, dphi_b: -0.04862136748412877, dphi_k_st: 0.11015224665592642, dphi_k_sw: 0.018781957864322112, dphi_a_st: 0.09820192039381191, bias: -0.5096162760012968}
      inter_leg: {phi_t_st: 0.0623347868793762, phi_il: 0.0813311208525854, phi_k_st: 0.030458332328155206, phi_k_sw: -0.14257901695222785, phi_a_st: 0.13662244508962357, dphi_il: -0.2778104504498759, bias: 0.5577916408229017}
      stance_knee: {phi_k_st: -0.08477899124483262, dphi_k_st: 0.16523267419985496, bias: 0.0862590886401016}
      swing_knee: {phi_k_sw: 0.17385968312593275, dphi_k_sw: 0.03396887403411554, bias: -0.21839949781411686}
      stance_ankle: {phi_b: -0.0738328953081093, phi_k_st: -0.0038350892932576975, phi_a_st: 0.14244096285063423, phi_a_sw: 0.12682410264980754, dphi_t_st: 0.025220740681865025, dphi_il: 0.0014430588629597576, dphi_k_st: -0.0927644153979445, dphi_a_st: 0.021943880908715345, dphi_a_sw: 0.01560653789028148, bias: -0.5733577399841744}
      swing_ankle: {phi_a_sw: 0.015555399647899365, dphi_a_sw: -0.1592950779467486, bias: 0.07105408367905498}
      hip_adduction: {phi_a_st: 0.11508422670896286, dphi_a_st: -0.05508175749396207, phi_roll: 0.030282246934070813, phi_yaw: -0.11058199805932824, phi_add: 0.147608381643036, dphi_roll: 0.23430213260387683, dphi_yaw: 0.048498538779719595, dphi_add: -0.11854036822373581, bias: 0.15896879459334318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9014198306151748, inter_leg: 0.9482176031728649, stance_knee: 1.000066038490891, swing_knee: 0.8281968852111535, stance_ankle: 1.109549049438536, swing_ankle: 1.0327946390771028, hip_adduction: 0.8697887289402458}
    pd_gains:
      upper_body: {kp: 36.91556038384487, kd: 1.0924893488374612}
      inter_leg: {kp: 28.09723639656619, kd: 0.2883525945109045}
      stance_knee: {kp: 39.56238625416701, kd: 1.2612139959587958}
      swing_knee: {kp: 2.806792354361156, kd: 0.059097929585977226}
      stance_ankle: {kp: 34.525627887534284, kd: 0.38882250426992737}
      swing_ankle: {kp: 6.814457431793701, kd: 0.40942772842266417}
      hip_adduction: {kp: 15.384459054788723, kd: 1.033645835245123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054870901917626606, phi_a_st: -0.43070530641603477, dphi_b: -0.031594872042561, dphi_k_st: 0.0892006724724211, dphi_k_sw: -0.016071185559032572, dphi_a_st: 0.09829798180836713, bias: -0.5003720055622124}
      inter_leg: {phi_t_st: 0.052779310630281726, phi_il: 0.05984507694612401, phi_k_st: 0.026840015993687356, phi_k_sw: -0.13179337757761345, phi_a_st: 0.15306618618812282, dphi_il: -0.2659750515815651, bias: 0.5294008073433498}
      stance_knee: {phi_k_st: -0.08580042694486174, dphi_k_st: 0.2000255970650521, bias: 0.06280036430619017}
      swing_knee: {phi_k_sw: 0.16715379040519462, dphi_k_sw: 0.05388329738791541, bias: -0.1990549690797374}
      stance_ankle: {phi_b: -0.05914048148057455, phi_k_st: -0.008814511036428902, phi_a_st: 0.1753629915756253, phi_a_sw: 0.11742709954269215, dphi_t_st: 0.035673209707920775, dphi_il: 0.0072350332807870656, dphi_k_st: -0.09674727706466453, dphi_a_st: -0.01740506512338197, dphi_a_sw: 0.016426753792843102, bias: -0.5688645851025927}
      swing_ankle: {phi_a_sw: 0.007467942462072906, dphi_a_sw: -0.12309454033563182, bias: 0.08113978373590233}
      hip_adduction: {phi_a_st: 0.14484956818446412, dphi_a_st: -0.06218072847077452, phi_roll: 0.034935700761175165, phi_yaw: -0.09169705320295185, phi_add: 0.17212490560992819, dphi_roll: 0.24067563607401093, dphi_yaw: 0.08450808166423898, dphi_add: -0.10345332610578703, bias: 0.16361805842910226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8875015075485962, inter_leg: 0.935732276899835, stance_knee: 1.006064984627682, swing_knee: 0.842805874469834, stance_ankle: 1.100705949773925, swing_ankle: 1.0461570042206052, hip_adduction: 0.8807479524163634}
    pd_gains:
      upper_body: {kp: 36.93223762462713, kd: 1.10691956334024}
      inter_leg: {kp: 28.128403908939678, kd: 0.2659174320265819}
      stance_knee: {kp: 39.58716520788298, kd: 1.2789024918758618}
      swing_knee: {kp: 2.7698173680637694, kd: 0.0474740746231177}
      stance_ankle: {kp: 34.52198862805008, kd: 0.3823456403786966}
      swing_ankle: {kp: 6.849881114533352, kd: 0.3769689363190596}
      hip_adduction: {kp: 15.36549830602159, kd: 1.0426825477427046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057782852596897805, phi_a_st: -0.4458125098636249, dphi_b: -0.06331024225191484, dphi_k_st: 0.12632281920197155, dphi_k_sw: 0.011202057432389828, dphi_a_st: 0.07473750047760763, bias: -0.4958695671923962}
      inter_leg: {phi_t_st: 0.06155947632730753, phi_il: 0.03147160572999101, phi_k_st: 0.03719223988868993, phi_k_sw: -0.1483194633271578, phi_a_st: 0.13791042613222668, dphi_il: -0.29804315105140305, bias: 0.551100397152687}
      stance_knee: {phi_k_st: -0.08452615734081442, dphi_k_st: 0.21828981809238326, bias: 0.08482145576526974}
      swing_knee: {phi_k_sw: 0.1580418321347085, dphi_k_sw: 0.039480159565342815, bias: -0.19883450204393688}
      stance_ankle: {phi_b: -0.06847237125908413, phi_k_st: 0.007559953054111983, phi_a_st: 0.1749533140139531, phi_a_sw: 0.12420927718948291, dphi_t_st: 0.0009227296852915906, dphi_il: -0.022510095460992474, dphi_k_st: -0.024026491162814127, dphi_a_st: 0.028560982810979543, dphi_a_sw: -0.0017794262989130512, bias: -0.571723658812438}
      swing_ankle: {phi_a_sw: 0.09213716794648401, dphi_a_sw: -0.14209073935062, bias: 0.06605471615315907}
      hip_adduction: {phi_a_st: 0.1823309661101919, dphi_a_st: -0.06617520473907293, phi_roll: 0.05610595131971616, phi_yaw: -0.1252620582041278, phi_add: 0.17736850864802103, dphi_roll: 0.26669280298001496, dphi_yaw: 0.04618850920276836, dphi_add: -0.11478326904627537, bias: 0.14659837773693987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.89638773542952, inter_leg: 0.9517229581563963, stance_knee: 0.9841347507801033, swing_knee: 0.8110166104707357, stance_ankle: 1.0772965081263919, swing_ankle: 1.0404358562055274, hip_adduction: 0.8877556168314577}
    pd_gains:
      upper_body: {kp: 36.916248318032174, kd: 1.0949255487445375}
      inter_leg: {kp: 28.122275334498998, kd: 0.2652114506639328}
      stance_knee: {kp: 39.580852408738984, kd: 1.2808544289850883}
      swing_knee: {kp: 2.77253419342082, kd: 0.05720017646823816}
      stance_ankle: {kp: 34.484539848103296, kd: 0.37413087016612045}
      swing_ankle: {kp: 6.825882484042083, kd: 0.390871612585198}
      hip_adduction: {kp: 15.442945549517935, kd: 1.055603440602211}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05095934929852758, phi_a_st: -0.4113758410812133, dphi_b: -0.03910946726182897, dphi_k_st: 0.11613770298690841, dphi_k_sw: 0.023252167106336666, dphi_a_st: 0.12191503966547707, bias: -0.49676603872790615}
      inter_leg: {phi_t_st: 0.05817176596437155, phi_il: 0.06533374621242885, phi_k_st: 0.026773235202524146, phi_k_sw: -0.1374946775616291, phi_a_st: 0.12668985424540355, dphi_il: -0.2834997493453633, bias: 0.5584640718634921}
      stance_knee: {phi_k_st: -0.07101848091024768, dphi_k_st: 0.22049861519486744, bias: 0.06457465377994447}
      swing_knee: {phi_k_sw: 0.14354178165513204, dphi_k_sw: 0.030608598077944065, bias: -0.18595514398804505}
      stance_ankle: {phi_b: -0.07932398901164604, phi_k_st: -2.3200280769002796e-06, phi_a_st: 0.14755165844149126, phi_a_sw: 0.10670036831746546, dphi_t_st: 0.022560105691416695, dphi_il: -0.005908337885207579, dphi_k_st: -0.09435423056127652, dphi_a_st: 0.00633986236715301, dphi_a_sw: 0.010680328969609448, bias: -0.5782908772987038}
      swing_ankle: {phi_a_sw: 0.010088670810649986, dphi_a_sw: -0.12230304837876607, bias: 0.07535166671858008}
      hip_adduction: {phi_a_st: 0.16363634356647389, dphi_a_st: -0.04224266322090791, phi_roll: 0.05362471850501334, phi_yaw: -0.11055036938048458, phi_add: 0.17779800028796944, dphi_roll: 0.2391262501841655, dphi_yaw: 0.0735445513491387, dphi_add: -0.09996202581486405, bias: 0.15695223252472554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8846894037340395, inter_leg: 0.9653836761797157, stance_knee: 1.0053004318080874, swing_knee: 0.8091635569183624, stance_ankle: 1.0821439971315578, swing_ankle: 1.0269809457280983, hip_adduction: 0.8892741540605996}
    pd_gains:
      upper_body: {kp: 36.93073356144677, kd: 1.0945098907451387}
      inter_leg: {kp: 28.126618065085342, kd: 0.2640499492613782}
      stance_knee: {kp: 39.57538101477767, kd: 1.264939691243511}
      swing_knee: {kp: 2.7844643534942506, kd: 0.0668184453354069}
      stance_ankle: {kp: 34.54005069799869, kd: 0.3824774422389766}
      swing_ankle: {kp: 6.837780868682428, kd: 0.39607280928839705}
      hip_adduction: {kp: 15.412188812365583, kd: 1.0651484482852798}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06114133451558475, phi_a_st: -0.4001170315978795, dphi_b: -0.04765906117132503, dphi_k_st: 0.11760817754772555, dphi_k_sw: 0.007817906869620066, dphi_a_st: 0.10060126553380119, bias: -0.5105448794051282}
      inter_leg: {phi_t_st: 0.03396532175985185, phi_il: 0.06547911487316056, phi_k_st: 0.028999576642360605, phi_k_sw: -0.14056378692762164, phi_a_st: 0.14737774133655787, dphi_il: -0.2866756853393209, bias: 0.5540419428265425}
      stance_knee: {phi_k_st: -0.07441051996349124, dphi_k_st: 0.23740476839984984, bias: 0.09108137829293403}
      swing_knee: {phi_k_sw: 0.13366474217133004, dphi_k_sw: 0.06679619868518133, bias: -0.19612982953982291}
      stance_ankle: {phi_b: -0.08279532785802508, phi_k_st: 0.007224942203631861, phi_a_st: 0.16924132069434955, phi_a_sw: 0.13888135222977904, dphi_t_st: -0.0023920553840364985, dphi_il: -0.011241208448813296, dphi_k_st: -0.0952333896129674, dphi_a_st: 0.026941136908873488, dphi_a_sw: 0.019295579945169422, bias: -0.5644957532194875}
      swing_ankle: {phi_a_sw: 0.003315523868546284, dphi_a_sw: -0.1306452834090789, bias: 0.07355133850610072}
      hip_adduction: {phi_a_st: 0.12900062675022433, dphi_a_st: -0.05288319095259518, phi_roll: 0.049685158542295424, phi_yaw: -0.10667829622472097, phi_add: 0.18290160093263402, dphi_roll: 0.25829924271852256, dphi_yaw: 0.07355041696299106, dphi_add: -0.13644280212152907, bias: 0.14420514143078905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8655285222887643, inter_leg: 0.9140997508769132, stance_knee: 0.9578702772428306, swing_knee: 0.8427940897402536, stance_ankle: 1.0689407756730145, swing_ankle: 1.0276404635995628, hip_adduction: 0.8893053401570383}
    pd_gains:
      upper_body: {kp: 36.91247825242824, kd: 1.089380239013453}
      inter_leg: {kp: 28.114900296156534, kd: 0.2844259098400152}
      stance_knee: {kp: 39.56134185097259, kd: 1.27515384910129}
      swing_knee: {kp: 2.8006308848401082, kd: 0.057251083587183}
      stance_ankle: {kp: 34.52346059993152, kd: 0.36226166552836053}
      swing_ankle: {kp: 6.838315171249149, kd: 0.35899502918412896}
      hip_adduction: {kp: 15.390926552369079, kd: 1.0560747246116315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05186840934648923, phi_a_st: -0.4059207407337194, dphi_b: -0.04773746784657106, dphi_k_st: 0.11975446463802399, dphi_k_sw: 0.012714143671699311, dphi_a_st: 0.10115219599991924, bias: -0.5072217901037501}
      inter_leg: {phi_t_st: 0.06263812083558015, phi_il: 0.072410042958517, phi_k_st: 0.040885016787285164, phi_k_sw: -0.15472044015688827, phi_a_st: 0.13402859963385486, dphi_il: -0.26313643433581724, bias: 0.5498625176184218}
      stance_knee: {phi_k_st: -0.08110182309088246, dphi_k_st: 0.1713023387229935, bias: 0.08939997686689047}
      swing_knee: {phi_k_sw: 0.17524110953809835, dphi_k_sw: 0.03649752610476917, bias: -0.2195537359181273}
      stance_ankle: {phi_b: -0.06135190389972024, phi_k_st: -0.000619923802693669, phi_a_st: 0.1619349316147841, phi_a_sw: 0.11565593086959654, dphi_t_st: 0.02390796039154324, dphi_il: -0.0003392379001510941, dphi_k_st: -0.0927057318091783, dphi_a_st: 0.018027025540361154, dphi_a_sw: 0.0019517183678005872, bias: -0.5636266204228618}
      swing_ankle: {phi_a_sw: 0.010372512710789704, dphi_a_sw: -0.12491025036161811, bias: 0.08250789677466358}
      hip_adduction: {phi_a_st: 0.14202761181194337, dphi_a_st: -0.06828681528642626, phi_roll: 0.02601261637185465, phi_yaw: -0.11655158106319012, phi_add: 0.17628508070443905, dphi_roll: 0.23079915350952515, dphi_yaw: 0.06276434312483564, dphi_add: -0.11886921239222208, bias: 0.14967800360205086}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8981272929155931, inter_leg: 0.9398134060302926, stance_knee: 0.9999208433881079, swing_knee: 0.8171172764869314, stance_ankle: 1.059945667264313, swing_ankle: 1.052756659103319, hip_adduction: 0.8845959427321597}
    pd_gains:
      upper_body: {kp: 36.92235191557231, kd: 1.1160728385749659}
      inter_leg: {kp: 28.10435376424181, kd: 0.26486716992607606}
      stance_knee: {kp: 39.555249808147636, kd: 1.2821184352701416}
      swing_knee: {kp: 2.8611761161475773, kd: 0.06334656457068898}
      stance_ankle: {kp: 34.46584975901064, kd: 0.4001840203197606}
      swing_ankle: {kp: 6.830620329071467, kd: 0.37603476722856477}
      hip_adduction: {kp: 15.434212177329234, kd: 1.0641009967782888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047645421137166494, phi_a_st: -0.427388769713251, dphi_b: -0.040353275450345685, dphi_k_st: 0.11909594036919997, dphi_k_sw: 0.017997277187577425, dphi_a_st: 0.09123760725266841, bias: -0.5076661905449262}
      inter_leg: {phi_t_st: 0.04443061368116652, phi_il: 0.07678713793323695, phi_k_st: 0.03622427565259971, phi_k_sw: -0.15406039097944754, phi_a_st: 0.12934652339650654, dphi_il: -0.29258400700624676, bias: 0.5252085775512262}
      stance_knee: {phi_k_st: -0.07455821329067265, dphi_k_st: 0.18389530068345977, bias: 0.06946094911075083}
      swing_knee: {phi_k_sw: 0.13697406250748076, dphi_k_sw: 0.08371621517716574, bias: -0.191938118938288}
      stance_ankle: {phi_b: -0.07849258854784903, phi_k_st: 0.0037496678390878248, phi_a_st: 0.19457263171786432, phi_a_sw: 0.10920851205143403, dphi_t_st: 0.0314741964910591, dphi_il: 0.007913505252517114, dphi_k_st: -0.09402097542315022, dphi_a_st: -0.021749604239574227, dphi_a_sw: 0.009837407769077757, bias: -0.5604566068942582}
      swing_ankle: {phi_a_sw: 0.025599656690625763, dphi_a_sw: -0.15135500903506216, bias: 0.05223647844611971}
      hip_adduction: {phi_a_st: 0.17681587528200918, dphi_a_st: -0.03876212104339074, phi_roll: 0.03735056987006698, phi_yaw: -0.08239611750597854, phi_add: 0.18651849678846447, dphi_roll: 0.24561961655185768, dphi_yaw: 0.07394359203586111, dphi_add: -0.09408766452968245, bias: 0.16015713283071964}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8872541513414516, inter_leg: 0.9407908931415961, stance_knee: 0.9892435179346888, swing_knee: 0.8369792604597557, stance_ankle: 1.0587099609733532, swing_ankle: 1.0268649207377734, hip_adduction: 0.8912715861782745}
    pd_gains:
      upper_body: {kp: 36.93267211575429, kd: 1.1096650084084718}
      inter_leg: {kp: 28.111365748445515, kd: 0.2724839983571384}
      stance_knee: {kp: 39.556368522481144, kd: 1.2318140372120148}
      swing_knee: {kp: 2.77402918396003, kd: 0.07363471323647053}
      stance_ankle: {kp: 34.54461197214356, kd: 0.3654209662591979}
      swing_ankle: {kp: 6.8278712426040125, kd: 0.4064452482304439}
      hip_adduction: {kp: 15.367512966979293, kd: 1.0593064581923823}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05686709697101978, phi_a_st: -0.4274859712616113, dphi_b: -0.04172565836554198, dphi_k_st: 0.11716107378272612, dphi_k_sw: 0.015637804741410723, dphi_a_st: 0.09218649606831382, bias: -0.49729027579462237}
      inter_leg: {phi_t_st: 0.059363172272215006, phi_il: 0.07767565866810275, phi_k_st: 0.03560417942778665, phi_k_sw: -0.15245647070447968, phi_a_st: 0.1431402434095566, dphi_il: -0.2587746390226411, bias: 0.5571024042133355}
      stance_knee: {phi_k_st: -0.07642952287709699, dphi_k_st: 0.22212142475979071, bias: 0.06963283278293836}
      swing_knee: {phi_k_sw: 0.14612786980929993, dphi_k_sw: 0.05245369648979672, bias: -0.1888397666360975}
      stance_ankle: {phi_b: -0.07125114355770583, phi_k_st: -0.011266485273433265, phi_a_st: 0.14016104326474083, phi_a_sw: 0.1184883506716669, dphi_t_st: -0.011529958047427418, dphi_il: 0.0071026313256146644, dphi_k_st: -0.11271199995776332, dphi_a_st: -0.01999014762954389, dphi_a_sw: 0.016633914226289185, bias: -0.5813354114846484}
      swing_ankle: {phi_a_sw: 0.00010287281966177286, dphi_a_sw: -0.12387450862961032, bias: 0.08809451841793292}
      hip_adduction: {phi_a_st: 0.17120637538652014, dphi_a_st: -0.06159507254970383, phi_roll: 0.04958713576806338, phi_yaw: -0.08510466736291665, phi_add: 0.1709544921444983, dphi_roll: 0.28088038206335625, dphi_yaw: 0.07484128423405129, dphi_add: -0.09660788897895471, bias: 0.1631055026160919}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8897420741410119, inter_leg: 0.9680856072145365, stance_knee: 0.9792774120584478, swing_knee: 0.8548863058185222, stance_ankle: 1.0857663011347587, swing_ankle: 1.0275863911024914, hip_adduction: 0.8808469944060147}
    pd_gains:
      upper_body: {kp: 36.917240780561436, kd: 1.0975505314984304}
      inter_leg: {kp: 28.113380320116008, kd: 0.2807148403643776}
      stance_knee: {kp: 39.57173781914933, kd: 1.2722749507804632}
      swing_knee: {kp: 2.811074611471035, kd: 0.047263393405073816}
      stance_ankle: {kp: 34.52622024892158, kd: 0.37105108354494964}
      swing_ankle: {kp: 6.831378423811804, kd: 0.39754765548703214}
      hip_adduction: {kp: 15.388462247631981, kd: 1.0574150323934621}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0461918989183021, phi_a_st: -0.41739742095537435, dphi_b: -0.05286723509107612, dphi_k_st: 0.12185158438888284, dphi_k_sw: 0.02141486769096255, dphi_a_st: 0.10285946391516274, bias: -0.4992980272892491}
      inter_leg: {phi_t_st: 0.05916472777831858, phi_il: 0.078872518727834, phi_k_st: 0.04786202508872628, phi_k_sw: -0.14547679002253394, phi_a_st: 0.13817162147599732, dphi_il: -0.2860679553341133, bias: 0.53532627156237}
      stance_knee: {phi_k_st: -0.07700557918800803, dphi_k_st: 0.17923881759622945, bias: 0.08747540973692755}
      swing_knee: {phi_k_sw: 0.12717121864796127, dphi_k_sw: 0.04475992961923019, bias: -0.20516012529534822}
      stance_ankle: {phi_b: -0.0645365188415122, phi_k_st: 0.0018420953461353291, phi_a_st: 0.15912820494181248, phi_a_sw: 0.1156246074046221, dphi_t_st: 0.007615282582852946, dphi_il: 0.0066884121034176906, dphi_k_st: -0.09143141771721859, dphi_a_st: 0.007946009630663345, dphi_a_sw: 0.029963479822864368, bias: -0.5810432400184595}
      swing_ankle: {phi_a_sw: 0.01773155230754242, dphi_a_sw: -0.144578060202532, bias: 0.07442078691708372}
      hip_adduction: {phi_a_st: 0.14046090036507916, dphi_a_st: -0.07008723091007744, phi_roll: 0.030732254206649896, phi_yaw: -0.10565907839493989, phi_add: 0.13865491203394392, dphi_roll: 0.25319366268834903, dphi_yaw: 0.07747421971141275, dphi_add: -0.12968432065658209, bias: 0.1448849440282106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8673347601956501, inter_leg: 0.9493318038340114, stance_knee: 0.9844589013622641, swing_knee: 0.8526513306434558, stance_ankle: 1.119577959216329, swing_ankle: 1.0343983633520366, hip_adduction: 0.887478629200232}
    pd_gains:
      upper_body: {kp: 36.91718694872365, kd: 1.0969155772935888}
      inter_leg: {kp: 28.108037342849777, kd: 0.2630861588744217}
      stance_knee: {kp: 39.564700453807625, kd: 1.2727602874487156}
      swing_knee: {kp: 2.78293078952677, kd: 0.06179691746992899}
      stance_ankle: {kp: 34.541526758743345, kd: 0.3784228276969409}
      swing_ankle: {kp: 6.824250760657548, kd: 0.39926865130355776}
      hip_adduction: {kp: 15.401113445804063, kd: 1.0612004020488326}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04958973295692183, phi_a_st: -0.40616629589464515, dphi_b: -0.039427504001524144, dphi_k_st: 0.09106884947239421, dphi_k_sw: 0.009999021953942422, dphi_a_st: 0.08114381097933245, bias: -0.49300551249364516}
      inter_leg: {phi_t_st: 0.054853353924779566, phi_il: 0.04476793479069577, phi_k_st: 0.025523815933489638, phi_k_sw: -0.15570039233918753, phi_a_st: 0.13781379115940923, dphi_il: -0.2782250055351368, bias: 0.5333524875828218}
      stance_knee: {phi_k_st: -0.06562189593413587, dphi_k_st: 0.2083630900587613, bias: 0.06025443325062426}
      swing_knee: {phi_k_sw: 0.14387016774432396, dphi_k_sw: 0.0353650138326716, bias: -0.168799928860658}
      stance_ankle: {phi_b: -0.06756642378942863, phi_k_st: -0.012174078657209271, phi_a_st: 0.14192943262634342, phi_a_sw: 0.1110369122008144, dphi_t_st: 0.02486982722844161, dphi_il: -0.023516521445662103, dphi_k_st: -0.01574387964594782, dphi_a_st: 0.010130062897907004, dphi_a_sw: 0.0052555519457073326, bias: -0.5615866672476452}
      swing_ankle: {phi_a_sw: 0.01899864800135059, dphi_a_sw: -0.141915175200891, bias: 0.06740961276402713}
      hip_adduction: {phi_a_st: 0.17681918504211086, dphi_a_st: -0.04929097756355453, phi_roll: 0.04733671366370988, phi_yaw: -0.09905433434873022, phi_add: 0.17074152515915855, dphi_roll: 0.2345994491935231, dphi_yaw: 0.0713416783589865, dphi_add: -0.13018284502456012, bias: 0.16076950939539178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9098968631967509, inter_leg: 0.9175480976396402, stance_knee: 1.0022210048513704, swing_knee: 0.8242747853351631, stance_ankle: 1.0935723375476123, swing_ankle: 1.0381240662963607, hip_adduction: 0.8803750360526457}
    pd_gains:
      upper_body: {kp: 36.959464222422255, kd: 1.0969126880791111}
      inter_leg: {kp: 28.117605619400916, kd: 0.2568884302289486}
      stance_knee: {kp: 39.55576444943684, kd: 1.2830568573921246}
      swing_knee: {kp: 2.7865963334441006, kd: 0.05817788080329172}
      stance_ankle: {kp: 34.532716727089046, kd: 0.37770899812989683}
      swing_ankle: {kp: 6.832137761305807, kd: 0.3518568082960087}
      hip_adduction: {kp: 15.381899185431044, kd: 1.0657277094592439}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05103669687948979, phi_a_st: -0.4386089063175765, dphi_b: -0.04066611749305588, dphi_k_st: 0.11281894948562397, dphi_k_sw: 0.023011590812488197, dphi_a_st: 0.10138450129579314, bias: -0.4944810809031137}
      inter_leg: {phi_t_st: 0.05555166987648124, phi_il: 0.07585001649856529, phi_k_st: 0.03512419621885243, phi_k_sw: -0.15305986739407032, phi_a_st: 0.13002422494919663, dphi_il: -0.297391534270697, bias: 0.5256045495262398}
      stance_knee: {phi_k_st: -0.08233253351207132, dphi_k_st: 0.21685240118912846, bias: 0.07767648317633566}
      swing_knee: {phi_k_sw: 0.13253325201390329, dphi_k_sw: 0.04814508695829093, bias: -0.18536417811551947}
      stance_ankle: {phi_b: -0.08147491209281296, phi_k_st: 0.0028053706104729306, phi_a_st: 0.16508869059076045, phi_a_sw: 0.10534627600482872, dphi_t_st: 0.024265496282583114, dphi_il: 0.005011389959434717, dphi_k_st: -0.10689688894504693, dphi_a_st: -0.022752000826456065, dphi_a_sw: 0.019079145417295676, bias: -0.5890700577633684}
      swing_ankle: {phi_a_sw: 0.014271631324247759, dphi_a_sw: -0.13545332574382413, bias: 0.07366941081826689}
      hip_adduction: {phi_a_st: 0.16254021496570226, dphi_a_st: -0.05323036784808038, phi_roll: 0.04692252017232539, phi_yaw: -0.08216698410592524, phi_add: 0.18589792973733962, dphi_roll: 0.26874177459760457, dphi_yaw: 0.06604862647023853, dphi_add: -0.12117146482638336, bias: 0.17701318197310917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8768501732030423, inter_leg: 0.9580435695307326, stance_knee: 0.978060071310804, swing_knee: 0.831111736462224, stance_ankle: 1.0768388757463467, swing_ankle: 1.0233525830618768, hip_adduction: 0.8815024576702055}
    pd_gains:
      upper_body: {kp: 36.92597684725717, kd: 1.0956840393355727}
      inter_leg: {kp: 28.12094864315346, kd: 0.26710674145939967}
      stance_knee: {kp: 39.56207928904516, kd: 1.3424515951968434}
      swing_knee: {kp: 2.7665333243843837, kd: 0.06661482928576655}
      stance_ankle: {kp: 34.53988154224688, kd: 0.36609469427091773}
      swing_ankle: {kp: 6.83583490432252, kd: 0.38523174192938847}
      hip_adduction: {kp: 15.397404742376855, kd: 1.0483858882536143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04987025161689662, phi_a_st: -0.42082090189000926, dphi_b: -0.0570850438243089, dphi_k_st: 0.11497897655544533, dphi_k_sw: 0.007011551419209257, dphi_a_st: 0.09863548468586311, bias: -0.49494457246140056}
      inter_leg: {phi_t_st: 0.03972006212048758, phi_il: 0.06787252743989891, phi_k_st: 0.030339200610106108, phi_k_sw: -0.13482627918210882, phi_a_st: 0.14832496778217505, dphi_il: -0.25964952045278983, bias: 0.5327255846358584}
      stance_knee: {phi_k_st: -0.0868830141892407, dphi_k_st: 0.21290453052305106, bias: 0.07716949703493792}
      swing_knee: {phi_k_sw: 0.14976596603175968, dphi_k_sw: 0.052110856272445744, bias: -0.1796455970642766}
      stance_ankle: {phi_b: -0.06552449829638642, phi_k_st: -0.00029805335467836345, phi_a_st: 0.16170182802273295, phi_a_sw: 0.10215994855307015, dphi_t_st: -0.006275374632576033, dphi_il: 0.00020453316710534585, dphi_k_st: -0.10235960531196675, dphi_a_st: 0.022818370817921742, dphi_a_sw: 0.01357389306219418, bias: -0.5709434733699695}
      swing_ankle: {phi_a_sw: -0.022616831093237075, dphi_a_sw: -0.11849308563582625, bias: 0.08928947466991784}
      hip_adduction: {phi_a_st: 0.16807623462659313, dphi_a_st: -0.03584285853971562, phi_roll: 0.04834418158002302, phi_yaw: -0.12651007356268745, phi_add: 0.18038962970767602, dphi_roll: 0.22774918088905843, dphi_yaw: 0.08680678539371842, dphi_add: -0.09487146174547947, bias: 0.1633425606339952}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9014441031544632, inter_leg: 0.9353010337373762, stance_knee: 0.9804741883939709, swing_knee: 0.8323046366568979, stance_ankle: 1.0705928384519348, swing_ankle: 1.045699929230442, hip_adduction: 0.8810949732243898}
    pd_gains:
      upper_body: {kp: 36.92555094256293, kd: 1.0929984001944204}
      inter_leg: {kp: 28.11628876566621, kd: 0.26203571501798795}
      stance_knee: {kp: 39.57661863333228, kd: 1.2872554767553606}
      swing_knee: {kp: 2.7677053323050784, kd: 0.03939585249659724}
      stance_ankle: {kp: 34.55299959582157, kd: 0.37138283751959933}
      swing_ankle: {kp: 6.832827664166878, kd: 0.3904885138020642}
      hip_adduction: {kp: 15.370267143435926, kd: 1.0567477648704164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05729422351372629, phi_a_st: -0.4433852705995684, dphi_b: -0.043274329871033065, dphi_k_st: 0.08219612223782086, dphi_k_sw: 0.022980397290893153, dphi_a_st: 0.09382627096329599, bias: -0.5010115040196429}
      inter_leg: {phi_t_st: 0.05425704555065628, phi_il: 0.08546925141404428, phi_k_st: 0.03964154425488653, phi_k_sw: -0.14418123778032674, phi_a_st: 0.14612800506086818, dphi_il: -0.30410247864203066, bias: 0.5579678068470916}
      stance_knee: {phi_k_st: -0.08346345448188412, dphi_k_st: 0.218875341345656, bias: 0.08458946876119935}
      swing_knee: {phi_k_sw: 0.16364437388395933, dphi_k_sw: 0.02937726134030761, bias: -0.18044215022187057}
      stance_ankle: {phi_b: -0.06133580612866146, phi_k_st: 0.013510095920565405, phi_a_st: 0.17045463909805125, phi_a_sw: 0.11241261513964076, dphi_t_st: 0.003746215517508367, dphi_il: -0.006532068701107308, dphi_k_st: -0.007954697045915933, dphi_a_st: 0.019521808192758765, dphi_a_sw: 0.014869275143891837, bias: -0.5855970795332666}
      swing_ankle: {phi_a_sw: 0.09058509258752247, dphi_a_sw: -0.11977299233501083, bias: 0.07258484649029058}
      hip_adduction: {phi_a_st: 0.1441911775344636, dphi_a_st: -0.07461092716157647, phi_roll: 0.028560650745442596, phi_yaw: -0.1347037381091228, phi_add: 0.1739968646331139, dphi_roll: 0.2388597563432025, dphi_yaw: 0.038087946580193696, dphi_add: -0.10147827226404771, bias: 0.15016473699136715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9005020772058994, inter_leg: 0.9480780236393704, stance_knee: 0.990932997075337, swing_knee: 0.8361044539775999, stance_ankle: 1.0611405869402082, swing_ankle: 1.0354981040422924, hip_adduction: 0.8932769199992}
    pd_gains:
      upper_body: {kp: 36.940432790859234, kd: 1.0909526085803463}
      inter_leg: {kp: 28.107317436979894, kd: 0.2649293249319006}
      stance_knee: {kp: 39.56001482012934, kd: 1.2935562431921004}
      swing_knee: {kp: 2.7863738789719554, kd: 0.06784124716480593}
      stance_ankle: {kp: 34.54576924804825, kd: 0.3631799287073026}
      swing_ankle: {kp: 6.823620651710908, kd: 0.3886015876004129}
      hip_adduction: {kp: 15.418762963617276, kd: 1.0530276814364035}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05212413563868345, phi_a_st: -0.42068019567332354, dphi_b: -0.036418827953817824, dphi_k_st: 0.11158050648693933, dphi_k_sw: 0.013756639544494981, dphi_a_st: 0.09332075241074125, bias: -0.5158430307575144}
      inter_leg: {phi_t_st: 0.06556593314376431, phi_il: 0.08226506662104408, phi_k_st: 0.014693163098645238, phi_k_sw: -0.1219552555769391, phi_a_st: 0.1467988605202093, dphi_il: -0.2583749912871092, bias: 0.5695823506339466}
      stance_knee: {phi_k_st: -0.08171672068607769, dphi_k_st: 0.2170206621239332, bias: 0.0864078091865002}
      swing_knee: {phi_k_sw: 0.16184825072618597, dphi_k_sw: 0.024456277548843903, bias: -0.17431765241681096}
      stance_ankle: {phi_b: -0.06538044359320298, phi_k_st: -0.008967601746954759, phi_a_st: 0.14797599997562225, phi_a_sw: 0.11935546862091931, dphi_t_st: -0.002069139279387574, dphi_il: 0.014686533404280017, dphi_k_st: -0.06645705255332454, dphi_a_st: 0.012753256441993386, dphi_a_sw: -0.0025129248148885843, bias: -0.5692239595683699}
      swing_ankle: {phi_a_sw: 0.08538711502798078, dphi_a_sw: -0.11064135895925112, bias: 0.10206362958638947}
      hip_adduction: {phi_a_st: 0.15262091383966744, dphi_a_st: -0.04156313026834954, phi_roll: 0.05682974763355628, phi_yaw: -0.08946181443706179, phi_add: 0.19010135466859157, dphi_roll: 0.23268956521962547, dphi_yaw: 0.0703394655869588, dphi_add: -0.09507399695318455, bias: 0.16573639155980463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8877165437064765, inter_leg: 0.93385784018325, stance_knee: 1.0028025914154146, swing_knee: 0.8455483387950937, stance_ankle: 1.1061866169700756, swing_ankle: 1.0358262503446425, hip_adduction: 0.8801294359274517}
    pd_gains:
      upper_body: {kp: 36.92196067381215, kd: 1.112012037740815}
      inter_leg: {kp: 28.127439681433827, kd: 0.2578703902606672}
      stance_knee: {kp: 39.57316485328947, kd: 1.2821961255826269}
      swing_knee: {kp: 2.7682771098024244, kd: 0.044100288842740816}
      stance_ankle: {kp: 34.5289608370112, kd: 0.3819401613978061}
      swing_ankle: {kp: 6.848575560189914, kd: 0.38665608377940625}
      hip_adduction: {kp: 15.36640417535167, kd: 1.0397889621800493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05916576795045257, phi_a_st: -0.45025191926207014, dphi_b: -0.0639458871350244, dphi_k_st: 0.11972586378403191, dphi_k_sw: 0.015055720299107239, dphi_a_st: 0.08730522373708383, bias: -0.49716162495261496}
      inter_leg: {phi_t_st: 0.05508110193606174, phi_il: 0.032736412199744575, phi_k_st: 0.04337211270855509, phi_k_sw: -0.15531363006553828, phi_a_st: 0.13851394440485562, dphi_il: -0.2912750709046981, bias: 0.5529490085501075}
      stance_knee: {phi_k_st: -0.09512829066119705, dphi_k_st: 0.20789168531463842, bias: 0.09513445055520117}
      swing_knee: {phi_k_sw: 0.16237914744231713, dphi_k_sw: 0.03907913856815881, bias: -0.19112415728121174}
      stance_ankle: {phi_b: -0.06545661296758254, phi_k_st: 0.015609475552524928, phi_a_st: 0.16961897717653762, phi_a_sw: 0.13010334152952954, dphi_t_st: 0.008935412579675733, dphi_il: -0.03062153193714745, dphi_k_st: -0.01749501810416199, dphi_a_st: 0.021240945819651063, dphi_a_sw: 0.01240686168946221, bias: -0.5636935589461455}
      swing_ankle: {phi_a_sw: 0.08647922596907154, dphi_a_sw: -0.14619438761983056, bias: 0.06607221996964105}
      hip_adduction: {phi_a_st: 0.1820811938513856, dphi_a_st: -0.07226089982946976, phi_roll: 0.04579485659704867, phi_yaw: -0.12485635350692852, phi_add: 0.175446989081937, dphi_roll: 0.27187932687762456, dphi_yaw: 0.049120632054697605, dphi_add: -0.10929815704572664, bias: 0.15707137002677127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9177358921101504, inter_leg: 0.9517494196164564, stance_knee: 0.9658325764640857, swing_knee: 0.8292718497162042, stance_ankle: 1.0944014245244977, swing_ankle: 1.0332712817742864, hip_adduction: 0.8820758161058926}
    pd_gains:
      upper_body: {kp: 36.921620941333956, kd: 1.0925250032923737}
      inter_leg: {kp: 28.11473848655295, kd: 0.24839309912722216}
      stance_knee: {kp: 39.55057015035031, kd: 1.2428224793654477}
      swing_knee: {kp: 2.766525553462738, kd: 0.036310913911599366}
      stance_ankle: {kp: 34.54143860220469, kd: 0.36852753157674045}
      swing_ankle: {kp: 6.82572632814701, kd: 0.389792119149755}
      hip_adduction: {kp: 15.38339510501706, kd: 1.0471721313303828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04927755001562615, phi_a_st: -0.4205538297062579, dphi_b: -0.06220313380371317, dphi_k_st: 0.12500964865354885, dphi_k_sw: 0.014600161989549776, dphi_a_st: 0.09688539388971548, bias: -0.48927994810530534}
      inter_leg: {phi_t_st: 0.03153116775443785, phi_il: 0.09622315755341984, phi_k_st: 0.03347395787896108, phi_k_sw: -0.15190327866884293, phi_a_st: 0.1376914697523289, dphi_il: -0.2658939441311242, bias: 0.5513450459211353}
      stance_knee: {phi_k_st: -0.0867110314082247, dphi_k_st: 0.18666946179216365, bias: 0.09155763052130735}
      swing_knee: {phi_k_sw: 0.16979346579977841, dphi_k_sw: 0.0691630900743039, bias: -0.1729396451402873}
      stance_ankle: {phi_b: -0.07576197861291174, phi_k_st: -0.014410171979939176, phi_a_st: 0.16487030010191048, phi_a_sw: 0.1117741585373301, dphi_t_st: 0.00719203104673518, dphi_il: -0.006117986338057546, dphi_k_st: -0.09930297804178886, dphi_a_st: 0.01937862887796459, dphi_a_sw: 0.008553902938638112, bias: -0.5889110028106954}
      swing_ankle: {phi_a_sw: 0.1001386683923518, dphi_a_sw: -0.11404854770883043, bias: 0.06352907785323826}
      hip_adduction: {phi_a_st: 0.14142182249458596, dphi_a_st: -0.033075989606076134, phi_roll: 0.05306348793379032, phi_yaw: -0.1175302074200121, phi_add: 0.17130366387965051, dphi_roll: 0.28182657773488806, dphi_yaw: 0.058336712215803666, dphi_add: -0.12905200010052967, bias: 0.14991620351589643}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8997674430181973, inter_leg: 0.9549510266837048, stance_knee: 0.9668198984946301, swing_knee: 0.8409917262149064, stance_ankle: 1.0828726651567395, swing_ankle: 1.0135815936963883, hip_adduction: 0.8860579166914083}
    pd_gains:
      upper_body: {kp: 36.91210885394155, kd: 1.1018637263289222}
      inter_leg: {kp: 28.117749819674508, kd: 0.25035564323346016}
      stance_knee: {kp: 39.5720149292962, kd: 1.2558220209048903}
      swing_knee: {kp: 2.814247100970665, kd: 0.05979524225466522}
      stance_ankle: {kp: 34.5475925584497, kd: 0.3620491642254184}
      swing_ankle: {kp: 6.818373631800069, kd: 0.39098545090380776}
      hip_adduction: {kp: 15.394257423295892, kd: 1.0553510276130924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06330324238443691, phi_a_st: -0.41112663920998227, dphi_b: -0.06275713558087782, dphi_k_st: 0.11430808287368306, dphi_k_sw: 0.024102324926718488, dphi_a_st: 0.10011244676084219, bias: -0.4988560263485223}
      inter_leg: {phi_t_st: 0.0515140426870102, phi_il: 0.08025336189479557, phi_k_st: 0.019531525217719052, phi_k_sw: -0.14495587672296953, phi_a_st: 0.1240685505628745, dphi_il: -0.2916270797783171, bias: 0.5425458980260314}
      stance_knee: {phi_k_st: -0.10581853261450197, dphi_k_st: 0.17639861485439762, bias: 0.08789112264485932}
      swing_knee: {phi_k_sw: 0.1785014028839253, dphi_k_sw: 0.04644511842175527, bias: -0.1811100710999299}
      stance_ankle: {phi_b: -0.08345692035044695, phi_k_st: -0.01113603092038752, phi_a_st: 0.16027861071062716, phi_a_sw: 0.11208120796842344, dphi_t_st: 0.010277739654769134, dphi_il: 0.0033072348273270615, dphi_k_st: -0.09643897506058507, dphi_a_st: 0.021049497577526513, dphi_a_sw: 0.014384085690332855, bias: -0.5726850991716468}
      swing_ankle: {phi_a_sw: 0.09201484221635979, dphi_a_sw: -0.12158252791776564, bias: 0.04823866003741763}
      hip_adduction: {phi_a_st: 0.17836375170452662, dphi_a_st: -0.056836374830412775, phi_roll: 0.036974985822775114, phi_yaw: -0.11293469838357797, phi_add: 0.15825395231902517, dphi_roll: 0.2742039791471378, dphi_yaw: 0.06018159738935537, dphi_add: -0.13688901133030307, bias: 0.16321174270660904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8943052368920376, inter_leg: 0.939898193858613, stance_knee: 0.9901468041490865, swing_knee: 0.8338732838339946, stance_ankle: 1.0674385487093465, swing_ankle: 1.0419995756978402, hip_adduction: 0.8877519820153227}
    pd_gains:
      upper_body: {kp: 36.935374602214026, kd: 1.1108815257650375}
      inter_leg: {kp: 28.118798086526002, kd: 0.2679596395806154}
      stance_knee: {kp: 39.55352850687439, kd: 1.2385658924617031}
      swing_knee: {kp: 2.8011917949401144, kd: 0.0724249210666104}
      stance_ankle: {kp: 34.546284634442394, kd: 0.36861591247388104}
      swing_ankle: {kp: 6.835091252364928, kd: 0.40758605086683464}
      hip_adduction: {kp: 15.404058353019444, kd: 1.0626284031643896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053875248053454054, phi_a_st: -0.4347592705093988, dphi_b: -0.04362979408734105, dphi_k_st: 0.11742845195000369, dphi_k_sw: 0.017939295916844147, dphi_a_st: 0.09137013583428252, bias: -0.5000613475938103}
      inter_leg: {phi_t_st: 0.04698277214490353, phi_il: 0.07780954382309818, phi_k_st: 0.03798492429426793, phi_k_sw: -0.15034696471996498, phi_a_st: 0.12400225758627961, dphi_il: -0.2637685025141424, bias: 0.5630899260050148}
      stance_knee: {phi_k_st: -0.07304208917183246, dphi_k_st: 0.21631319602058938, bias: 0.07337428144678415}
      swing_knee: {phi_k_sw: 0.15437783785401266, dphi_k_sw: 0.032156506582677595, bias: -0.18771601855302822}
      stance_ankle: {phi_b: -0.07964327202328791, phi_k_st: 0.0005737768600186863, phi_a_st: 0.14387252443975013, phi_a_sw: 0.11984722856221845, dphi_t_st: -0.007150318948297181, dphi_il: 0.004747713846566737, dphi_k_st: -0.0371924470142139, dphi_a_st: 0.010655148778020932, dphi_a_sw: 0.0056897480048755415, bias: -0.5844960144411997}
      swing_ankle: {phi_a_sw: 0.0026070977277857276, dphi_a_sw: -0.11984809621407706, bias: 0.06979696174314093}
      hip_adduction: {phi_a_st: 0.16943643433810004, dphi_a_st: -0.050122096142764805, phi_roll: 0.04760298963047538, phi_yaw: -0.08288771136628646, phi_add: 0.17604696936434144, dphi_roll: 0.27636564511949263, dphi_yaw: 0.0689727309861432, dphi_add: -0.09466712855220283, bias: 0.1646263512252345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8791983152696724, inter_leg: 0.9644355607832954, stance_knee: 1.0094692311973819, swing_knee: 0.8394928699574643, stance_ankle: 1.0769238173302211, swing_ankle: 1.0203715752121059, hip_adduction: 0.8798506401587965}
    pd_gains:
      upper_body: {kp: 36.92494472875884, kd: 1.1090861881340166}
      inter_leg: {kp: 28.111658857709152, kd: 0.24739934184701853}
      stance_knee: {kp: 39.56618206219981, kd: 1.2489617377152775}
      swing_knee: {kp: 2.7666057149710546, kd: 0.06849289087453626}
      stance_ankle: {kp: 34.50884684651748, kd: 0.38283844701985675}
      swing_ankle: {kp: 6.83004519754287, kd: 0.40096241600132965}
      hip_adduction: {kp: 15.373472008576414, kd: 1.0585923289376564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.065053968810623, phi_a_st: -0.41403963113263326, dphi_b: -0.0537634143154281, dphi_k_st: 0.12291105709674924, dphi_k_sw: 0.01646432602114862, dphi_a_st: 0.1009656850498604, bias: -0.5002289272853264}
      inter_leg: {phi_t_st: 0.06852864230992038, phi_il: 0.08341921842298164, phi_k_st: 0.024443889269773693, phi_k_sw: -0.15153793263234538, phi_a_st: 0.1319221725864759, dphi_il: -0.26338824619803775, bias: 0.527063156587496}
      stance_knee: {phi_k_st: -0.09285168455184871, dphi_k_st: 0.1959076990413364, bias: 0.0832835559849915}
      swing_knee: {phi_k_sw: 0.1385661603247077, dphi_k_sw: 0.04595523022255105, bias: -0.2068335647268503}
      stance_ankle: {phi_b: -0.06485261696619415, phi_k_st: -0.00037729989664531897, phi_a_st: 0.1555067170921679, phi_a_sw: 0.12583781953034567, dphi_t_st: 0.003585186405354439, dphi_il: 0.01309613161724199, dphi_k_st: -0.09623801596782294, dphi_a_st: 0.011198576056061975, dphi_a_sw: 0.018143287416465648, bias: -0.5879781870295596}
      swing_ankle: {phi_a_sw: 0.02413089197445681, dphi_a_sw: -0.11130341337947267, bias: 0.08705157714347059}
      hip_adduction: {phi_a_st: 0.1488870076961035, dphi_a_st: -0.06729379162833732, phi_roll: 0.046367189046396855, phi_yaw: -0.10610036851009151, phi_add: 0.1827553489750401, dphi_roll: 0.26712232684707504, dphi_yaw: 0.08040465107898051, dphi_add: -0.13694732670266618, bias: 0.14384621995836308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8926554299468595, inter_leg: 0.9410016387612541, stance_knee: 0.9979725176671691, swing_knee: 0.8304539014227058, stance_ankle: 1.131159232210402, swing_ankle: 1.018877810395743, hip_adduction: 0.8825767886117469}
    pd_gains:
      upper_body: {kp: 36.93800060685966, kd: 1.1025387492045997}
      inter_leg: {kp: 28.104135735664723, kd: 0.2647896428658076}
      stance_knee: {kp: 39.52745612554306, kd: 1.2466193981013678}
      swing_knee: {kp: 2.7800793746223644, kd: 0.06616798042133762}
      stance_ankle: {kp: 34.53149152050217, kd: 0.3791129013548332}
      swing_ankle: {kp: 6.8384653503298205, kd: 0.40061207044374786}
      hip_adduction: {kp: 15.390918800317241, kd: 1.062764568287481}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05485207739728387, phi_a_st: -0.42406909544601024, dphi_b: -0.04423224823942574, dphi_k_st: 0.08354187773188662, dphi_k_sw: 0.023482975378648782, dphi_a_st: 0.08949359089906897, bias: -0.499774925198614}
      inter_leg: {phi_t_st: 0.06879317735283394, phi_il: 0.040492245938293446, phi_k_st: 0.0391141267638477, phi_k_sw: -0.12853939969591302, phi_a_st: 0.1316863309535421, dphi_il: -0.28530896753149576, bias: 0.5301716042423502}
      stance_knee: {phi_k_st: -0.09999595763979552, dphi_k_st: 0.19819945011180437, bias: 0.09067977236639647}
      swing_knee: {phi_k_sw: 0.16506642150075868, dphi_k_sw: 0.04814041360149739, bias: -0.18231209875992857}
      stance_ankle: {phi_b: -0.06573734731398533, phi_k_st: -0.005207461845831288, phi_a_st: 0.14423741415179622, phi_a_sw: 0.10752128538043179, dphi_t_st: 0.0001803961695458242, dphi_il: 0.009948835161346764, dphi_k_st: -0.09494771406177259, dphi_a_st: 0.01005197551583292, dphi_a_sw: 0.03580501882982922, bias: -0.5653656817695205}
      swing_ankle: {phi_a_sw: 0.08695519936068138, dphi_a_sw: -0.11359179989880433, bias: 0.08278715313669266}
      hip_adduction: {phi_a_st: 0.13101257428925892, dphi_a_st: -0.06538316183929263, phi_roll: 0.038447962102465885, phi_yaw: -0.12350573371935478, phi_add: 0.17798642477266038, dphi_roll: 0.226929495850181, dphi_yaw: 0.075474219990218, dphi_add: -0.10615676175226957, bias: 0.1462724646715689}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8706247871262638, inter_leg: 0.9565392786661998, stance_knee: 0.9877620001458908, swing_knee: 0.8464474279579054, stance_ankle: 1.1151983138152235, swing_ankle: 1.0453155014396491, hip_adduction: 0.8907854592484289}
    pd_gains:
      upper_body: {kp: 36.91357578607885, kd: 1.10252663459824}
      inter_leg: {kp: 28.106969455535946, kd: 0.2569275933913297}
      stance_knee: {kp: 39.5552748182189, kd: 1.2806094839942845}
      swing_knee: {kp: 2.784784668403938, kd: 0.05229711021692071}
      stance_ankle: {kp: 34.5290007339802, kd: 0.3837810070360625}
      swing_ankle: {kp: 6.828313677241176, kd: 0.39453192912078}
      hip_adduction: {kp: 15.407935947661299, kd: 1.0512528370110124}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045700038263045875, phi_a_st: -0.4127067814974498, dphi_b: -0.039505737473434076, dphi_k_st: 0.09435892939293974, dphi_k_sw: 0.024339093175162817, dphi_a_st: 0.07841980170542592, bias: -0.4878329218125745}
      inter_leg: {phi_t_st: 0.057467290908091204, phi_il: 0.03330276534672959, phi_k_st: 0.022811139338186372, phi_k_sw: -0.1528685506349575, phi_a_st: 0.14258389833223617, dphi_il: -0.2810537841763625, bias: 0.535915960072165}
      stance_knee: {phi_k_st: -0.08202073323537505, dphi_k_st: 0.20591623609775442, bias: 0.06882555589460325}
      swing_knee: {phi_k_sw: 0.13827153236829526, dphi_k_sw: 0.021965118355152483, bias: -0.17413243767153383}
      stance_ankle: {phi_b: -0.06726449833784537, phi_k_st: -0.01239822700524584, phi_a_st: 0.14483969341542377, phi_a_sw: 0.11043234555811889, dphi_t_st: 0.02416956452814254, dphi_il: -0.03157556349400529, dphi_k_st: -0.00993927347878045, dphi_a_st: 0.010314354851549358, dphi_a_sw: 0.006607051866876758, bias: -0.5597854312274371}
      swing_ankle: {phi_a_sw: 0.019495771885478633, dphi_a_sw: -0.14737591787542378, bias: 0.0795042727758301}
      hip_adduction: {phi_a_st: 0.17305137029092033, dphi_a_st: -0.04481376947047563, phi_roll: 0.04824645334344119, phi_yaw: -0.10194861341506349, phi_add: 0.17576914557603077, dphi_roll: 0.24161424226790224, dphi_yaw: 0.07251822362155468, dphi_add: -0.1256912966021674, bias: 0.15859351572726513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8889627006545326, inter_leg: 0.9637180162401298, stance_knee: 1.0189201748330494, swing_knee: 0.8433929375823385, stance_ankle: 1.0668251780858893, swing_ankle: 1.0458337904186594, hip_adduction: 0.8873514739286744}
    pd_gains:
      upper_body: {kp: 36.93702028122316, kd: 1.093061057841793}
      inter_leg: {kp: 28.10847089406295, kd: 0.2830824867064402}
      stance_knee: {kp: 39.552418435809656, kd: 1.2685139323596386}
      swing_knee: {kp: 2.800250650882308, kd: 0.06370507432709956}
      stance_ankle: {kp: 34.52538908790922, kd: 0.3619393774435883}
      swing_ankle: {kp: 6.832482991873738, kd: 0.3922068317701339}
      hip_adduction: {kp: 15.394131534532182, kd: 1.0490086105042442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07254885396980212, phi_a_st: -0.4373163130791291, dphi_b: -0.04769190803502945, dphi_k_st: 0.11832730348629243, dphi_k_sw: 0.006458215799033691, dphi_a_st: 0.08321731276815984, bias: -0.49478908474699823}
      inter_leg: {phi_t_st: 0.019662522247287546, phi_il: 0.07240836308648402, phi_k_st: 0.03412746629369414, phi_k_sw: -0.11244180316529766, phi_a_st: 0.1257424709686681, dphi_il: -0.2886811338850739, bias: 0.5324603533733777}
      stance_knee: {phi_k_st: -0.07441381149696322, dphi_k_st: 0.24290811611150986, bias: 0.07665162505967173}
      swing_knee: {phi_k_sw: 0.15795315569458437, dphi_k_sw: 0.041958341990791445, bias: -0.18197573422026445}
      stance_ankle: {phi_b: -0.07893040016939244, phi_k_st: 0.012775798210537065, phi_a_st: 0.15697264054906787, phi_a_sw: 0.1152646887126093, dphi_t_st: -0.002698621965689564, dphi_il: 0.0006828488244192388, dphi_k_st: -0.08047015487056972, dphi_a_st: -0.024699933113909438, dphi_a_sw: 0.014984549869273172, bias: -0.5839742115868577}
      swing_ankle: {phi_a_sw: 0.020366009583357755, dphi_a_sw: -0.12406497267179145, bias: 0.07873699365810352}
      hip_adduction: {phi_a_st: 0.17082159066806765, dphi_a_st: -0.0654767678268057, phi_roll: 0.0579467087748063, phi_yaw: -0.12178206773988666, phi_add: 0.15355510672664838, dphi_roll: 0.2498493875924215, dphi_yaw: 0.08572825481999861, dphi_add: -0.11992860889032711, bias: 0.17421491483369178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8995293113416338, inter_leg: 0.9225222996448469, stance_knee: 1.0030477668630629, swing_knee: 0.8419313251073496, stance_ankle: 1.1074677314826962, swing_ankle: 1.0268365853374548, hip_adduction: 0.8874862844813018}
    pd_gains:
      upper_body: {kp: 36.918396388982096, kd: 1.0948619349181812}
      inter_leg: {kp: 28.1236637518681, kd: 0.26197472731886196}
      stance_knee: {kp: 39.55701330143345, kd: 1.2645063081536565}
      swing_knee: {kp: 2.782865951797922, kd: 0.06635586454780693}
      stance_ankle: {kp: 34.52110418348518, kd: 0.37824883706437595}
      swing_ankle: {kp: 6.827914034849964, kd: 0.38646586333963656}
      hip_adduction: {kp: 15.375447807187475, kd: 1.0657196704276901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043509503065245814, phi_a_st: -0.40376030740156277, dphi_b: -0.047866712361435186, dphi_k_st: 0.09318476042521823, dphi_k_sw: 0.018231259336988683, dphi_a_st: 0.07638002183470344, bias: -0.5073278277526235}
      inter_leg: {phi_t_st: 0.05915623790651674, phi_il: 0.0755599867539391, phi_k_st: 0.02505352607576065, phi_k_sw: -0.14416282280278578, phi_a_st: 0.14889581964348372, dphi_il: -0.29675348578959937, bias: 0.5479810759807029}
      stance_knee: {phi_k_st: -0.06844532529419549, dphi_k_st: 0.20424034847816244, bias: 0.08912653985119223}
      swing_knee: {phi_k_sw: 0.17021994328079512, dphi_k_sw: 0.028795946437679253, bias: -0.1703250174098938}
      stance_ankle: {phi_b: -0.0808580882387672, phi_k_st: 0.002476340167410416, phi_a_st: 0.14644663980293154, phi_a_sw: 0.1406762131139071, dphi_t_st: 0.024884020592033068, dphi_il: 0.004323423312409312, dphi_k_st: -0.10952946202336548, dphi_a_st: 0.0332626356284541, dphi_a_sw: 0.0122136194890256, bias: -0.5848049173713842}
      swing_ankle: {phi_a_sw: 0.021628987499104486, dphi_a_sw: -0.15177920804720674, bias: 0.07779420337168146}
      hip_adduction: {phi_a_st: 0.16965372979407234, dphi_a_st: -0.06390435073237934, phi_roll: 0.0494888097319758, phi_yaw: -0.10737735200104508, phi_add: 0.19786140669949673, dphi_roll: 0.23269622044251606, dphi_yaw: 0.07904442071057947, dphi_add: -0.11480286276172129, bias: 0.15593208233846825}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9209462551136565, inter_leg: 0.9600662280961867, stance_knee: 0.9695674549366302, swing_knee: 0.834873856754293, stance_ankle: 1.1040447074498023, swing_ankle: 1.0304571303370424, hip_adduction: 0.8831587994456084}
    pd_gains:
      upper_body: {kp: 36.92598217433737, kd: 1.0991043171710255}
      inter_leg: {kp: 28.117556575541645, kd: 0.2550394096657024}
      stance_knee: {kp: 39.54920766730816, kd: 1.2576076021394929}
      swing_knee: {kp: 2.7660813642856454, kd: 0.04547920738238588}
      stance_ankle: {kp: 34.545223300063554, kd: 0.38045418200597025}
      swing_ankle: {kp: 6.830834127989975, kd: 0.39640392493281346}
      hip_adduction: {kp: 15.38820964665999, kd: 1.0425309033467127}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054396435960800474, phi_a_st: -0.4238860748791987, dphi_b: -0.054928830630185006, dphi_k_st: 0.11530894264253991, dphi_k_sw: 0.020490152320753685, dphi_a_st: 0.10566981880713472, bias: -0.4968024051504745}
      inter_leg: {phi_t_st: 0.024585924353581107, phi_il: 0.09263908275189486, phi_k_st: 0.0373368095456834, phi_k_sw: -0.1472924415377398, phi_a_st: 0.1418517226099207, dphi_il: -0.28763422357690277, bias: 0.5427975318830843}
      stance_knee: {phi_k_st: -0.07537713850528778, dphi_k_st: 0.18159137057810437, bias: 0.07336977137147405}
      swing_knee: {phi_k_sw: 0.1696551197984677, dphi_k_sw: 0.07719389025827433, bias: -0.17049519844451896}
      stance_ankle: {phi_b: -0.08503297511706302, phi_k_st: -0.008389724159565643, phi_a_st: 0.16554671302357113, phi_a_sw: 0.11638828909068519, dphi_t_st: 0.023183571566237085, dphi_il: 0.003539474904593846, dphi_k_st: -0.09666515243655179, dphi_a_st: -0.018766996463127503, dphi_a_sw: 0.017823904807982887, bias: -0.5857256634061988}
      swing_ankle: {phi_a_sw: 0.094285492755982, dphi_a_sw: -0.12406326724343746, bias: 0.05444855470048371}
      hip_adduction: {phi_a_st: 0.14792529868602122, dphi_a_st: -0.026496356196621315, phi_roll: 0.02207359208514783, phi_yaw: -0.12191212082854597, phi_add: 0.1581714157183785, dphi_roll: 0.2451906450824213, dphi_yaw: 0.07303509019299854, dphi_add: -0.11698501208886523, bias: 0.15336883599887505}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8808289604793245, inter_leg: 0.967045217554915, stance_knee: 0.9840783893326618, swing_knee: 0.8043563797607468, stance_ankle: 1.0946227957145067, swing_ankle: 1.0199183033141215, hip_adduction: 0.8884901678145738}
    pd_gains:
      upper_body: {kp: 36.91677338167548, kd: 1.095441247260305}
      inter_leg: {kp: 28.118391168120837, kd: 0.278341221058258}
      stance_knee: {kp: 39.587672750965886, kd: 1.338554890771379}
      swing_knee: {kp: 2.7738117731782346, kd: 0.07023271169998821}
      stance_ankle: {kp: 34.478299866558125, kd: 0.3710939611140078}
      swing_ankle: {kp: 6.834174595510491, kd: 0.37897949949731474}
      hip_adduction: {kp: 15.439236262359925, kd: 1.0451458864352805}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05633260560595748, phi_a_st: -0.4407570574791994, dphi_b: -0.0569766015825231, dphi_k_st: 0.10634255159879309, dphi_k_sw: 0.0061300005247756, dphi_a_st: 0.11752582926396493, bias: -0.5157645980340222}
      inter_leg: {phi_t_st: 0.06066365057506684, phi_il: 0.07994872249765594, phi_k_st: 0.015976549094254555, phi_k_sw: -0.13025174221473643, phi_a_st: 0.12983556011842373, dphi_il: -0.2776146446380322, bias: 0.5495949452417842}
      stance_knee: {phi_k_st: -0.08477862635750501, dphi_k_st: 0.22692534670054954, bias: 0.07865163718349286}
      swing_knee: {phi_k_sw: 0.18560151942691697, dphi_k_sw: 0.02865450832106231, bias: -0.1925630655660765}
      stance_ankle: {phi_b: -0.07201476723092948, phi_k_st: -0.00429477704086712, phi_a_st: 0.14668166015878514, phi_a_sw: 0.1097213403691801, dphi_t_st: 0.009193467518986413, dphi_il: -0.021733683931018526, dphi_k_st: -0.0983506033663982, dphi_a_st: 0.01957069976037789, dphi_a_sw: 0.01692462275580414, bias: -0.5857355643534616}
      swing_ankle: {phi_a_sw: 0.00928765222097029, dphi_a_sw: -0.11496360473724607, bias: 0.06386994323824513}
      hip_adduction: {phi_a_st: 0.14446587234801547, dphi_a_st: -0.06368369281926649, phi_roll: 0.05489582097445227, phi_yaw: -0.1035928713100566, phi_add: 0.17881307664664373, dphi_roll: 0.25818447436372016, dphi_yaw: 0.06910102754570305, dphi_add: -0.0930994657521727, bias: 0.1364954740539139}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8779341015919354, inter_leg: 0.9442949697436361, stance_knee: 0.993139607706856, swing_knee: 0.8493293051191285, stance_ankle: 1.071941389673772, swing_ankle: 1.0361938160184259, hip_adduction: 0.8971255737309318}
    pd_gains:
      upper_body: {kp: 36.916451738135976, kd: 1.1041200595327738}
      inter_leg: {kp: 28.1081727140923, kd: 0.2688828522970924}
      stance_knee: {kp: 39.56238655052611, kd: 1.2508004661268464}
      swing_knee: {kp: 2.760733827088135, kd: 0.07029894488934886}
      stance_ankle: {kp: 34.52867032689505, kd: 0.3754299642201417}
      swing_ankle: {kp: 6.860508814172621, kd: 0.39846158319546165}
      hip_adduction: {kp: 15.383257756576493, kd: 1.044206209582683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0638641996652653, phi_a_st: -0.4163761026238604, dphi_b: -0.05803047555746271, dphi_k_st: 0.11596913544581747, dphi_k_sw: 0.022206975583357012, dphi_a_st: 0.09762649169713537, bias: -0.49689016625261284}
      inter_leg: {phi_t_st: 0.05461963879877989, phi_il: 0.08556085011342006, phi_k_st: 0.03435104182948921, phi_k_sw: -0.15452624259650533, phi_a_st: 0.13550628262096207, dphi_il: -0.2723486773244268, bias: 0.5307769227589306}
      stance_knee: {phi_k_st: -0.09395468200514476, dphi_k_st: 0.20021326563752312, bias: 0.09323145704160007}
      swing_knee: {phi_k_sw: 0.16972815356002133, dphi_k_sw: 0.04930538843031266, bias: -0.16863718555819734}
      stance_ankle: {phi_b: -0.06957528291062821, phi_k_st: -0.012842438495521063, phi_a_st: 0.16990767268115348, phi_a_sw: 0.11905365845163442, dphi_t_st: -0.0037119089116586963, dphi_il: 0.006920782357478866, dphi_k_st: -0.11122878622090565, dphi_a_st: -0.01627985576495483, dphi_a_sw: -0.0036046942852011763, bias: -0.5677709308770259}
      swing_ankle: {phi_a_sw: 0.08210554099759801, dphi_a_sw: -0.12409640410138614, bias: 0.0813332240902163}
      hip_adduction: {phi_a_st: 0.14706036737472186, dphi_a_st: -0.07812184076059625, phi_roll: 0.03802208486894994, phi_yaw: -0.10498229089271027, phi_add: 0.1800096132736051, dphi_roll: 0.27883687978231525, dphi_yaw: 0.055801136214328056, dphi_add: -0.09365248927987668, bias: 0.1661723254282902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8942227481689525, inter_leg: 0.9571191392899197, stance_knee: 0.9744636101290451, swing_knee: 0.8306172772169854, stance_ankle: 1.0794746073569752, swing_ankle: 1.0155878109546805, hip_adduction: 0.8795606607771904}
    pd_gains:
      upper_body: {kp: 36.91846052294167, kd: 1.1052756556639938}
      inter_leg: {kp: 28.10936179457372, kd: 0.2733990007704874}
      stance_knee: {kp: 39.55142619121293, kd: 1.2562543516860074}
      swing_knee: {kp: 2.807717432282489, kd: 0.04118881250229779}
      stance_ankle: {kp: 34.542003747232506, kd: 0.3715304607258894}
      swing_ankle: {kp: 6.825810011658482, kd: 0.39238471191475965}
      hip_adduction: {kp: 15.391423977758839, kd: 1.0461171795916553}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04798857837725228, phi_a_st: -0.40892528902577885, dphi_b: -0.04550172494631265, dphi_k_st: 0.11447670806544248, dphi_k_sw: 0.021463698285196144, dphi_a_st: 0.0987784142543561, bias: -0.498750588529455}
      inter_leg: {phi_t_st: 0.062296167699195534, phi_il: 0.08673488830902969, phi_k_st: 0.03720749139493311, phi_k_sw: -0.16151306796194645, phi_a_st: 0.12675604464816842, dphi_il: -0.29837653258272484, bias: 0.5360879690196589}
      stance_knee: {phi_k_st: -0.08541246261527374, dphi_k_st: 0.16930192126332738, bias: 0.09219442298465652}
      swing_knee: {phi_k_sw: 0.13917054041105445, dphi_k_sw: 0.07134805661302829, bias: -0.2092715146147413}
      stance_ankle: {phi_b: -0.06288296193991343, phi_k_st: -0.01608120099534828, phi_a_st: 0.14717931467307085, phi_a_sw: 0.11980004483319623, dphi_t_st: -9.855292707489603e-05, dphi_il: 0.005100083647316659, dphi_k_st: -0.08951988816336859, dphi_a_st: 0.006495932505605926, dphi_a_sw: 0.012932966168963417, bias: -0.580981408143523}
      swing_ankle: {phi_a_sw: 0.013108415169538964, dphi_a_sw: -0.14565849429991148, bias: 0.053620050457853605}
      hip_adduction: {phi_a_st: 0.1616251711056825, dphi_a_st: -0.07013542817588628, phi_roll: 0.041142215340248686, phi_yaw: -0.1169652251084873, phi_add: 0.16542335292017638, dphi_roll: 0.25244733491607035, dphi_yaw: 0.08325400206083693, dphi_add: -0.13277527050902668, bias: 0.1509855122622389}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8661808162186562, inter_leg: 0.9437617679702021, stance_knee: 0.9768923987015778, swing_knee: 0.8547187511978849, stance_ankle: 1.1114265278037128, swing_ankle: 1.0302418005328666, hip_adduction: 0.8995534079509676}
    pd_gains:
      upper_body: {kp: 36.92026070290042, kd: 1.0931035428167357}
      inter_leg: {kp: 28.094743516348952, kd: 0.26295751358088354}
      stance_knee: {kp: 39.57101434855854, kd: 1.2566163900866676}
      swing_knee: {kp: 2.7649647349133053, kd: 0.0763597470983552}
      stance_ankle: {kp: 34.52315040611951, kd: 0.3534622537890179}
      swing_ankle: {kp: 6.843420972478495, kd: 0.3990656432136615}
      hip_adduction: {kp: 15.378326009671005, kd: 1.0406598526481319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0592361973807703, phi_a_st: -0.4217710796655387, dphi_b: -0.0450103129540735, dphi_k_st: 0.11184673419263134, dphi_k_sw: 0.012902826758977276, dphi_a_st: 0.08482203797441766, bias: -0.4904699615229475}
      inter_leg: {phi_t_st: 0.0597414145000089, phi_il: 0.07544548154912363, phi_k_st: 0.04366777292554053, phi_k_sw: -0.14790321048424768, phi_a_st: 0.13240486829748332, dphi_il: -0.26261142107336494, bias: 0.5277493569698715}
      stance_knee: {phi_k_st: -0.09460206783137577, dphi_k_st: 0.20103273703976277, bias: 0.08881067024892664}
      swing_knee: {phi_k_sw: 0.1686443996872447, dphi_k_sw: 0.040421904879023286, bias: -0.16942750368013235}
      stance_ankle: {phi_b: -0.06533362582751256, phi_k_st: 0.010491895206382223, phi_a_st: 0.16888977112710424, phi_a_sw: 0.11757446101155787, dphi_t_st: -0.009128713096325087, dphi_il: -0.015323650146418177, dphi_k_st: -0.0949381143154491, dphi_a_st: -0.016651720376511196, dphi_a_sw: 0.03189105772917271, bias: -0.5675166698165139}
      swing_ankle: {phi_a_sw: 0.09045584238682679, dphi_a_sw: -0.12066537372318879, bias: 0.08340040885332278}
      hip_adduction: {phi_a_st: 0.15060701583036076, dphi_a_st: -0.07846584612882578, phi_roll: 0.0409803470896445, phi_yaw: -0.10463460622248114, phi_add: 0.18587965734169912, dphi_roll: 0.2796610470863188, dphi_yaw: 0.07825020716137772, dphi_add: -0.0950277530054709, bias: 0.16174150991860817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986092775055149, inter_leg: 0.9559702734822714, stance_knee: 0.9808730551067557, swing_knee: 0.8252706154091555, stance_ankle: 1.066118011516239, swing_ankle: 1.0389081685200956, hip_adduction: 0.852949231266116}
    pd_gains:
      upper_body: {kp: 36.91885731722873, kd: 1.0827032836727077}
      inter_leg: {kp: 28.113124687899862, kd: 0.2558556265325768}
      stance_knee: {kp: 39.55908107466329, kd: 1.3489761157125886}
      swing_knee: {kp: 2.7690604978182973, kd: 0.040405677824188885}
      stance_ankle: {kp: 34.546440697982625, kd: 0.39224723133898876}
      swing_ankle: {kp: 6.869691032200447, kd: 0.3694410182271049}
      hip_adduction: {kp: 15.389049448518616, kd: 1.0447453236552815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049460663025807594, phi_a_st: -0.4022107290740364, dphi_b: -0.04596712611829827, dphi_k_st: 0.15572000507515693, dphi_k_sw: 0.013822151184422135, dphi_a_st: 0.09879025483906573, bias: -0.4857938643135447}
      inter_leg: {phi_t_st: 0.025853651028552416, phi_il: 0.09529023607899395, phi_k_st: 0.03891430631522301, phi_k_sw: -0.11305502896907406, phi_a_st: 0.14226447812941792, dphi_il: -0.2686901497511068, bias: 0.5304462699794249}
      stance_knee: {phi_k_st: -0.06549901865094986, dphi_k_st: 0.1893545201650181, bias: 0.06931140128255814}
      swing_knee: {phi_k_sw: 0.1698507589701499, dphi_k_sw: 0.07035855267825097, bias: -0.1727225816984005}
      stance_ankle: {phi_b: -0.07005056368184828, phi_k_st: -0.02207181553430066, phi_a_st: 0.17176744651590725, phi_a_sw: 0.11088137117939917, dphi_t_st: 0.01378285180320099, dphi_il: -0.015353135057965206, dphi_k_st: -0.08467249154515673, dphi_a_st: -0.020241608457564994, dphi_a_sw: 0.019254097892738853, bias: -0.554490046383583}
      swing_ankle: {phi_a_sw: 0.013179620661815, dphi_a_sw: -0.11587363957310841, bias: 0.059608986711379146}
      hip_adduction: {phi_a_st: 0.14140914603919727, dphi_a_st: -0.033690759352270026, phi_roll: 0.05733840351302128, phi_yaw: -0.12246625812127829, phi_add: 0.17549842558723036, dphi_roll: 0.25080781167306265, dphi_yaw: 0.07806677619368503, dphi_add: -0.10002547961527583, bias: 0.15113641113264908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9109608165490286, inter_leg: 0.9723746529994283, stance_knee: 0.9890793534581634, swing_knee: 0.845931260135083, stance_ankle: 1.073137257687633, swing_ankle: 1.0468870177671394, hip_adduction: 0.9062930539982387}
    pd_gains:
      upper_body: {kp: 36.9056766126002, kd: 1.097835714452185}
      inter_leg: {kp: 28.109122885775392, kd: 0.2804823741578489}
      stance_knee: {kp: 39.55329228233792, kd: 1.3440073465453757}
      swing_knee: {kp: 2.869416947804564, kd: 0.05098946372698513}
      stance_ankle: {kp: 34.473558548450164, kd: 0.3908677076430899}
      swing_ankle: {kp: 6.863795426065627, kd: 0.37695296082402263}
      hip_adduction: {kp: 15.441031931702065, kd: 1.0588359779745786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06217896749026025, phi_a_st: -0.4289223739008158, dphi_b: -0.037312676090315175, dphi_k_st: 0.14136259450453809, dphi_k_sw: 0.012027689927153511, dphi_a_st: 0.09481293493757914, bias: -0.5001587497940226}
      inter_leg: {phi_t_st: 0.025704958867333115, phi_il: 0.08692713188341943, phi_k_st: 0.02183060289993979, phi_k_sw: -0.11902552586364454, phi_a_st: 0.13638174808281647, dphi_il: -0.28878528019408467, bias: 0.5342513275850685}
      stance_knee: {phi_k_st: -0.07459826231494991, dphi_k_st: 0.1846807120999379, bias: 0.0700989129875357}
      swing_knee: {phi_k_sw: 0.16092395729609937, dphi_k_sw: 0.07167110877152287, bias: -0.1903385025485696}
      stance_ankle: {phi_b: -0.06740971672774514, phi_k_st: -0.0004223914087473019, phi_a_st: 0.19456552238087355, phi_a_sw: 0.10474302294860406, dphi_t_st: 0.03314461567591631, dphi_il: -0.030294863350572576, dphi_k_st: -0.08855416578685132, dphi_a_st: 0.013850725213666516, dphi_a_sw: 0.029474443247740394, bias: -0.56360964458869}
      swing_ankle: {phi_a_sw: 0.017287659244929417, dphi_a_sw: -0.14164737251283924, bias: 0.047964437819084584}
      hip_adduction: {phi_a_st: 0.1825400265395458, dphi_a_st: -0.04748402057384139, phi_roll: 0.03635633788616875, phi_yaw: -0.10623181981718649, phi_add: 0.1804394235007315, dphi_roll: 0.24634592361207447, dphi_yaw: 0.07202313233455294, dphi_add: -0.10053077565433699, bias: 0.1680274808584084}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.893559881142674, inter_leg: 0.9338009877818977, stance_knee: 1.0009615309996038, swing_knee: 0.8331662605459225, stance_ankle: 1.070294622112102, swing_ankle: 1.0243498390623489, hip_adduction: 0.8641034121041116}
    pd_gains:
      upper_body: {kp: 36.954528203788094, kd: 1.0972754453112976}
      inter_leg: {kp: 28.10416716558301, kd: 0.274511746166891}
      stance_knee: {kp: 39.56765707376439, kd: 1.2944516504217283}
      swing_knee: {kp: 2.7805317903773137, kd: 0.07091180950959901}
      stance_ankle: {kp: 34.52094502201485, kd: 0.36808508695909337}
      swing_ankle: {kp: 6.834155945858744, kd: 0.40965595618802886}
      hip_adduction: {kp: 15.406266554400114, kd: 1.047566344765607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0653134674572752, phi_a_st: -0.4224488796265076, dphi_b: -0.056716357806389846, dphi_k_st: 0.10031850467041074, dphi_k_sw: 0.018025713724846664, dphi_a_st: 0.09361507640150787, bias: -0.5173076176018364}
      inter_leg: {phi_t_st: 0.0685437001174717, phi_il: 0.07527675820627164, phi_k_st: 0.0361815836120081, phi_k_sw: -0.1662398012440046, phi_a_st: 0.1460200290817849, dphi_il: -0.2673167735766957, bias: 0.5715311045144689}
      stance_knee: {phi_k_st: -0.0948275503246994, dphi_k_st: 0.19498723368525286, bias: 0.07495345197020903}
      swing_knee: {phi_k_sw: 0.17815336514300975, dphi_k_sw: 0.048714854154351, bias: -0.17562018714663508}
      stance_ankle: {phi_b: -0.06645028842939417, phi_k_st: -0.014175628087215677, phi_a_st: 0.14701554727651922, phi_a_sw: 0.12501047109557467, dphi_t_st: 0.01684059127373716, dphi_il: -0.016369428624357724, dphi_k_st: -0.06296953556260568, dphi_a_st: 0.019194147504711392, dphi_a_sw: 0.01850084010881452, bias: -0.5701087468406848}
      swing_ankle: {phi_a_sw: 0.00415828949221979, dphi_a_sw: -0.12469156717021118, bias: 0.0816060075038144}
      hip_adduction: {phi_a_st: 0.15632025332377542, dphi_a_st: -0.06355752589807248, phi_roll: 0.03900251719480144, phi_yaw: -0.11457920142786747, phi_add: 0.18251695996989797, dphi_roll: 0.24405005915411523, dphi_yaw: 0.08398393962346659, dphi_add: -0.09681560728167339, bias: 0.15054687905454137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978058234760324, inter_leg: 0.9506973735498396, stance_knee: 0.9996486502054925, swing_knee: 0.8178634556857719, stance_ankle: 1.0696963558430375, swing_ankle: 1.0386520983815082, hip_adduction: 0.8835962050354141}
    pd_gains:
      upper_body: {kp: 36.91096403017923, kd: 1.0851443010508923}
      inter_leg: {kp: 28.116645333400637, kd: 0.27563691821707803}
      stance_knee: {kp: 39.55132811307762, kd: 1.246445763383304}
      swing_knee: {kp: 2.7591403681082975, kd: 0.0661496168039999}
      stance_ankle: {kp: 34.53148909716239, kd: 0.39703607565283694}
      swing_ankle: {kp: 6.852729156051369, kd: 0.3923320230601053}
      hip_adduction: {kp: 15.37890232250591, kd: 1.070706894741631}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053605304194656186, phi_a_st: -0.4328871994581995, dphi_b: -0.050317918735930244, dphi_k_st: 0.08756721847045491, dphi_k_sw: -0.016749969678845032, dphi_a_st: 0.11916943733751825, bias: -0.4819734501474056}
      inter_leg: {phi_t_st: 0.03617381956465325, phi_il: 0.05689482141099819, phi_k_st: 0.03207315487758053, phi_k_sw: -0.12382761991037079, phi_a_st: 0.133043901944902, dphi_il: -0.28218992059522713, bias: 0.5487476050048802}
      stance_knee: {phi_k_st: -0.07819699733203285, dphi_k_st: 0.20945532874713121, bias: 0.06661419201610527}
      swing_knee: {phi_k_sw: 0.1643685006121737, dphi_k_sw: 0.05183867624830561, bias: -0.1758715934318472}
      stance_ankle: {phi_b: -0.06022107859480842, phi_k_st: 0.004016624101747345, phi_a_st: 0.14501039015509223, phi_a_sw: 0.1120821445609078, dphi_t_st: 0.02287242033888324, dphi_il: -0.0012874883474505616, dphi_k_st: -0.10934880159230806, dphi_a_st: -0.0164513038347779, dphi_a_sw: 0.002196738983627937, bias: -0.5793426657976858}
      swing_ankle: {phi_a_sw: 0.0036013749733061953, dphi_a_sw: -0.12063373606573455, bias: 0.08569714316989516}
      hip_adduction: {phi_a_st: 0.15769367424210162, dphi_a_st: -0.05894580561638839, phi_roll: 0.05809823655118411, phi_yaw: -0.08994915528060457, phi_add: 0.1414371642863864, dphi_roll: 0.2415350948780753, dphi_yaw: 0.07371924071174621, dphi_add: -0.08382699569505893, bias: 0.167296635284832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9136446885835958, inter_leg: 0.9786477913839735, stance_knee: 0.9802303708278773, swing_knee: 0.8087167617139932, stance_ankle: 1.0835948319809494, swing_ankle: 1.0384271594470198, hip_adduction: 0.8498364507440418}
    pd_gains:
      upper_body: {kp: 36.9152963970752, kd: 1.094203648355045}
      inter_leg: {kp: 28.11948391976208, kd: 0.2688672917244705}
      stance_knee: {kp: 39.57128442313629, kd: 1.3464186159062423}
      swing_knee: {kp: 2.854236775558224, kd: 0.0770031134068042}
      stance_ankle: {kp: 34.48610756363464, kd: 0.3967574680346934}
      swing_ankle: {kp: 6.861339356727174, kd: 0.36490095316734167}
      hip_adduction: {kp: 15.428012613334353, kd: 1.0312392760431943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06819820459756104, phi_a_st: -0.40268460863037625, dphi_b: -0.03347389499668849, dphi_k_st: 0.13738119264167561, dphi_k_sw: 0.011294942999509373, dphi_a_st: 0.10521524170161578, bias: -0.49968687306296605}
      inter_leg: {phi_t_st: 0.011733395729595027, phi_il: 0.06335280633992216, phi_k_st: 0.029867518078134717, phi_k_sw: -0.11277748198833235, phi_a_st: 0.12937682643843645, dphi_il: -0.2668405113000068, bias: 0.539240665588648}
      stance_knee: {phi_k_st: -0.07020529482346409, dphi_k_st: 0.23210863020362624, bias: 0.07484368104808675}
      swing_knee: {phi_k_sw: 0.17916604589304977, dphi_k_sw: 0.07162430519300914, bias: -0.19645416285025402}
      stance_ankle: {phi_b: -0.07455645146679597, phi_k_st: -0.004354441676343701, phi_a_st: 0.150777326163317, phi_a_sw: 0.12421722916143188, dphi_t_st: 0.034277896783602116, dphi_il: -0.008133131813343634, dphi_k_st: -0.09334689492061637, dphi_a_st: -0.00020288976684369742, dphi_a_sw: 0.026569656938048112, bias: -0.57932723893266}
      swing_ankle: {phi_a_sw: 0.005550968843389322, dphi_a_sw: -0.09588309625311164, bias: 0.06201679350619224}
      hip_adduction: {phi_a_st: 0.18241573253285906, dphi_a_st: -0.06155924776417291, phi_roll: 0.04141257213998947, phi_yaw: -0.09906436340948258, phi_add: 0.17293511837577305, dphi_roll: 0.25539792452923543, dphi_yaw: 0.06218319485246917, dphi_add: -0.09571205663133399, bias: 0.15426874222175993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9028251677019876, inter_leg: 0.9542209030393717, stance_knee: 0.976797733504192, swing_knee: 0.8575789982114969, stance_ankle: 1.0784567147392634, swing_ankle: 1.0461891552265645, hip_adduction: 0.9172802703005682}
    pd_gains:
      upper_body: {kp: 36.91555840200354, kd: 1.0931303466690603}
      inter_leg: {kp: 28.09910309435175, kd: 0.27264441078930457}
      stance_knee: {kp: 39.55993343100771, kd: 1.3572916859787094}
      swing_knee: {kp: 2.869511510455195, kd: 0.05788775522674213}
      stance_ankle: {kp: 34.53024869401933, kd: 0.39429334793250087}
      swing_ankle: {kp: 6.8254584308167345, kd: 0.39079685995064345}
      hip_adduction: {kp: 15.437361947354674, kd: 1.0584615002809374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059037647837999675, phi_a_st: -0.4287190893581048, dphi_b: -0.046436531605582906, dphi_k_st: 0.14781045181302374, dphi_k_sw: 0.025602774215781825, dphi_a_st: 0.09622534011924683, bias: -0.4936294050673236}
      inter_leg: {phi_t_st: 0.02940470246135404, phi_il: 0.025864359362979043, phi_k_st: 0.023946867451582574, phi_k_sw: -0.128943007006611, phi_a_st: 0.13543912729719515, dphi_il: -0.2899784055764461, bias: 0.5222497840043231}
      stance_knee: {phi_k_st: -0.07103519130583086, dphi_k_st: 0.20285431852896882, bias: 0.06599454200288438}
      swing_knee: {phi_k_sw: 0.1721152932425265, dphi_k_sw: 0.08106792653412152, bias: -0.17218350643797908}
      stance_ankle: {phi_b: -0.061521418664072715, phi_k_st: -0.0049339543329944896, phi_a_st: 0.14140832868622086, phi_a_sw: 0.10203961823754258, dphi_t_st: 0.028858475992742133, dphi_il: -0.03058786325713624, dphi_k_st: -0.021544582829154967, dphi_a_st: 0.016014988086317957, dphi_a_sw: 0.01873482606150484, bias: -0.5503440149964048}
      swing_ankle: {phi_a_sw: 0.022715574229731483, dphi_a_sw: -0.1452368552164781, bias: 0.04718621093725048}
      hip_adduction: {phi_a_st: 0.17104236766284808, dphi_a_st: -0.04021531871107546, phi_roll: 0.03673400072729597, phi_yaw: -0.09788192504734114, phi_add: 0.1911480458117936, dphi_roll: 0.2364958603842237, dphi_yaw: 0.07333269667625389, dphi_add: -0.11145138570603898, bias: 0.15305927147080567}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.885570208301397, inter_leg: 0.9397314282211052, stance_knee: 0.99261842487572, swing_knee: 0.8452456607541956, stance_ankle: 1.1062120716000958, swing_ankle: 1.0228847045572587, hip_adduction: 0.8868733190009002}
    pd_gains:
      upper_body: {kp: 36.92099071533453, kd: 1.0953065194519624}
      inter_leg: {kp: 28.112068729155283, kd: 0.2605796810579773}
      stance_knee: {kp: 39.56719825217388, kd: 1.2963011993017342}
      swing_knee: {kp: 2.770026500389487, kd: 0.051231772718489346}
      stance_ankle: {kp: 34.52229336341456, kd: 0.37043642529603593}
      swing_ankle: {kp: 6.837934673937556, kd: 0.3939829676203144}
      hip_adduction: {kp: 15.392569141923232, kd: 1.0442517519719419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06040929177725501, phi_a_st: -0.45151116626318627, dphi_b: -0.06559280423275253, dphi_k_st: 0.12273196861001116, dphi_k_sw: 0.012954577134641647, dphi_a_st: 0.10381730651755859, bias: -0.5105892129091602}
      inter_leg: {phi_t_st: 0.0588177911449327, phi_il: 0.03285687311551409, phi_k_st: 0.032105490490189764, phi_k_sw: -0.14187680826207136, phi_a_st: 0.13898841392289635, dphi_il: -0.2822201742975841, bias: 0.5536258770933163}
      stance_knee: {phi_k_st: -0.0752162388066691, dphi_k_st: 0.21681719775204764, bias: 0.08124968257835587}
      swing_knee: {phi_k_sw: 0.17386210457106163, dphi_k_sw: 0.022661831668095, bias: -0.18323276033329539}
      stance_ankle: {phi_b: -0.06744515667382336, phi_k_st: 0.02604044815511542, phi_a_st: 0.17823800659880276, phi_a_sw: 0.12024046829186782, dphi_t_st: 0.0044847132771139156, dphi_il: -0.011316409317977017, dphi_k_st: -0.02315664358933918, dphi_a_st: 0.028842617597154674, dphi_a_sw: 0.00839284463770856, bias: -0.568585819084504}
      swing_ankle: {phi_a_sw: 0.019949694441129262, dphi_a_sw: -0.13048781668563458, bias: 0.06938562233583302}
      hip_adduction: {phi_a_st: 0.17088775049400626, dphi_a_st: -0.06615849864363316, phi_roll: 0.05704497700267938, phi_yaw: -0.08060639295252374, phi_add: 0.16250268519047747, dphi_roll: 0.2728163892259913, dphi_yaw: 0.07582320319294823, dphi_add: -0.09751374860430703, bias: 0.16553646115514845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8953293395611766, inter_leg: 0.9242777902238775, stance_knee: 0.9826259358626567, swing_knee: 0.8093586459202914, stance_ankle: 1.0775847782808543, swing_ankle: 1.0318018822540374, hip_adduction: 0.8558042420100985}
    pd_gains:
      upper_body: {kp: 36.9163070537432, kd: 1.0873539172422078}
      inter_leg: {kp: 28.112699764166827, kd: 0.2730488701207354}
      stance_knee: {kp: 39.546555946957476, kd: 1.3522276056933054}
      swing_knee: {kp: 2.8657121366206093, kd: 0.06082101415189179}
      stance_ankle: {kp: 34.470762563424664, kd: 0.39491592617706606}
      swing_ankle: {kp: 6.84056928031591, kd: 0.3806476167369354}
      hip_adduction: {kp: 15.43841137729693, kd: 1.0566322431715702}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07031562589104141, phi_a_st: -0.3963015713569026, dphi_b: -0.04435978015321168, dphi_k_st: 0.14909952684692662, dphi_k_sw: 0.010201896486060789, dphi_a_st: 0.08872981928266543, bias: -0.5100076721471534}
      inter_leg: {phi_t_st: 0.06415872568938365, phi_il: 0.08134437685221767, phi_k_st: 0.039099269417163816, phi_k_sw: -0.13265297406023013, phi_a_st: 0.11505855999031463, dphi_il: -0.27013726512568964, bias: 0.5247445678446955}
      stance_knee: {phi_k_st: -0.0829868056141504, dphi_k_st: 0.2516770323028939, bias: 0.07268633848874327}
      swing_knee: {phi_k_sw: 0.178528639462054, dphi_k_sw: 0.06312785065605209, bias: -0.21614975744248952}
      stance_ankle: {phi_b: -0.07682108046532919, phi_k_st: 0.004506047186212657, phi_a_st: 0.14150799168444497, phi_a_sw: 0.13082709345375418, dphi_t_st: 0.029278131871503257, dphi_il: 0.0071453691038055964, dphi_k_st: -0.08205391881567413, dphi_a_st: 0.011894108471415542, dphi_a_sw: 0.011866065305981515, bias: -0.5533975064838895}
      swing_ankle: {phi_a_sw: 0.012675140220090295, dphi_a_sw: -0.16310159003126853, bias: 0.05204648806391653}
      hip_adduction: {phi_a_st: 0.18814409537052468, dphi_a_st: -0.06769469284183045, phi_roll: 0.04681727119754492, phi_yaw: -0.09862549418196231, phi_add: 0.13803622835444834, dphi_roll: 0.2611851604599568, dphi_yaw: 0.037565129457562144, dphi_add: -0.10880313904212917, bias: 0.15282549085847597}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9014776399770446, inter_leg: 0.9624484950747364, stance_knee: 0.9715432885140894, swing_knee: 0.8446136018325994, stance_ankle: 1.0751212567691657, swing_ankle: 1.0343631055186966, hip_adduction: 0.8747641606496352}
    pd_gains:
      upper_body: {kp: 36.92741608762302, kd: 1.09801123884718}
      inter_leg: {kp: 28.116591433538485, kd: 0.25516813670486216}
      stance_knee: {kp: 39.56026873330776, kd: 1.289947144931031}
      swing_knee: {kp: 2.8114453843325844, kd: 0.05724341083898106}
      stance_ankle: {kp: 34.529164444242625, kd: 0.3744086873091814}
      swing_ankle: {kp: 6.819703879729335, kd: 0.3964517796953144}
      hip_adduction: {kp: 15.391575431418733, kd: 1.0457048366265724}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05507642048388604, phi_a_st: -0.4236228422799751, dphi_b: -0.06430185245242875, dphi_k_st: 0.11767179120891696, dphi_k_sw: 0.025632119425730356, dphi_a_st: 0.08967277665411648, bias: -0.5046169314716212}
      inter_leg: {phi_t_st: 0.05722032974775755, phi_il: 0.09974300745590077, phi_k_st: 0.02466576109213022, phi_k_sw: -0.14764474559644303, phi_a_st: 0.12568392554367774, dphi_il: -0.28750586418642693, bias: 0.5392657816429878}
      stance_knee: {phi_k_st: -0.09985038841534813, dphi_k_st: 0.18439575727064078, bias: 0.08666072417543268}
      swing_knee: {phi_k_sw: 0.17695092286744019, dphi_k_sw: 0.04909215808777375, bias: -0.1858621368781398}
      stance_ankle: {phi_b: -0.07311046470759719, phi_k_st: 0.0012440118533235543, phi_a_st: 0.17167453878824568, phi_a_sw: 0.10990455796100072, dphi_t_st: 0.036697646833057276, dphi_il: 0.010061993442830168, dphi_k_st: -0.10360842427755797, dphi_a_st: 0.013586585316353447, dphi_a_sw: 0.015449899376207062, bias: -0.5744173932192519}
      swing_ankle: {phi_a_sw: 0.008340527474974841, dphi_a_sw: -0.1265716211399474, bias: 0.06361141241129778}
      hip_adduction: {phi_a_st: 0.1802806452009483, dphi_a_st: -0.05925187370921023, phi_roll: 0.04377310333964198, phi_yaw: -0.11641618748614538, phi_add: 0.16179512027272988, dphi_roll: 0.2766569065648021, dphi_yaw: 0.07030886387970749, dphi_add: -0.13549407245470071, bias: 0.16098318527077113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8863164744131606, inter_leg: 0.9352758226576477, stance_knee: 0.9891488920240596, swing_knee: 0.8257196273338353, stance_ankle: 1.0722936771116667, swing_ankle: 1.0401529528741555, hip_adduction: 0.8743081119737182}
    pd_gains:
      upper_body: {kp: 36.9299274774063, kd: 1.0874840661392777}
      inter_leg: {kp: 28.104425915724875, kd: 0.2593464560660238}
      stance_knee: {kp: 39.56101062256068, kd: 1.2405891317913325}
      swing_knee: {kp: 2.7691206814821308, kd: 0.06962584883399091}
      stance_ankle: {kp: 34.55021227844161, kd: 0.36452947954596554}
      swing_ankle: {kp: 6.82921798962552, kd: 0.39447642145541345}
      hip_adduction: {kp: 15.367184473454634, kd: 1.0642753186395093}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05819222525036002, phi_a_st: -0.4306274156020059, dphi_b: -0.044911471184588374, dphi_k_st: 0.1240401242939154, dphi_k_sw: 0.008690265260803418, dphi_a_st: 0.07933421204136214, bias: -0.49924428467707727}
      inter_leg: {phi_t_st: 0.02396274131520278, phi_il: 0.06870819989498815, phi_k_st: 0.007515667972332446, phi_k_sw: -0.10664834043762214, phi_a_st: 0.15498755193897215, dphi_il: -0.31306142996367253, bias: 0.5644289702699482}
      stance_knee: {phi_k_st: -0.06721762271492852, dphi_k_st: 0.21822587942152258, bias: 0.08947958861281763}
      swing_knee: {phi_k_sw: 0.1564642735100303, dphi_k_sw: 0.032414714513424855, bias: -0.18450243737083244}
      stance_ankle: {phi_b: -0.07047544556171507, phi_k_st: 0.010316702446426443, phi_a_st: 0.17607302028409588, phi_a_sw: 0.12379717786204339, dphi_t_st: -0.00297485639146566, dphi_il: 0.015648713408373937, dphi_k_st: -0.12017063419037953, dphi_a_st: 0.011417710946036443, dphi_a_sw: 0.02059955666611316, bias: -0.580654549970252}
      swing_ankle: {phi_a_sw: 0.08246489377080703, dphi_a_sw: -0.12370911214285478, bias: 0.048420026821188726}
      hip_adduction: {phi_a_st: 0.20544303283110885, dphi_a_st: -0.06049322054685838, phi_roll: 0.027035857963976766, phi_yaw: -0.11936067568698716, phi_add: 0.17398946214880592, dphi_roll: 0.2466537348110777, dphi_yaw: 0.06987943251055632, dphi_add: -0.12760743050996617, bias: 0.16659992491997228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8900549826878473, inter_leg: 0.9660235871387063, stance_knee: 0.9857026650619972, swing_knee: 0.8451495783215054, stance_ankle: 1.082609304450716, swing_ankle: 1.0232471610151304, hip_adduction: 0.8951213118823793}
    pd_gains:
      upper_body: {kp: 36.92896234894311, kd: 1.0973602816873749}
      inter_leg: {kp: 28.116683746836785, kd: 0.28397662004167373}
      stance_knee: {kp: 39.560658473441784, kd: 1.3352895813941954}
      swing_knee: {kp: 2.802515920209498, kd: 0.053252631454590894}
      stance_ankle: {kp: 34.54157609635286, kd: 0.3772463474572229}
      swing_ankle: {kp: 6.830820373750033, kd: 0.3761693169549264}
      hip_adduction: {kp: 15.44711438702641, kd: 1.050674440663459}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045770180453119994, phi_a_st: -0.4355412574300763, dphi_b: -0.06592861915408463, dphi_k_st: 0.11106415402721224, dphi_k_sw: 0.01584866479633293, dphi_a_st: 0.10402333526355949, bias: -0.5058855271355543}
      inter_leg: {phi_t_st: 0.05961256809188891, phi_il: 0.08380926786339918, phi_k_st: 0.020445685783550424, phi_k_sw: -0.1574426095168694, phi_a_st: 0.12714356373804683, dphi_il: -0.2772910657495254, bias: 0.5567702946610917}
      stance_knee: {phi_k_st: -0.07628663241179791, dphi_k_st: 0.23291227418148405, bias: 0.08018844802336812}
      swing_knee: {phi_k_sw: 0.16993127629227062, dphi_k_sw: 0.05294954944080107, bias: -0.19214359735534473}
      stance_ankle: {phi_b: -0.07785419470513791, phi_k_st: 0.004437696180085514, phi_a_st: 0.15779729156584563, phi_a_sw: 0.11044992986173718, dphi_t_st: 0.01614043553502763, dphi_il: -0.02694380837498932, dphi_k_st: -0.08446155229580407, dphi_a_st: 0.03246281607330117, dphi_a_sw: 0.005437633501884405, bias: -0.5784906129570507}
      swing_ankle: {phi_a_sw: 0.011708349192236124, dphi_a_sw: -0.11379751504889553, bias: 0.08079934209799094}
      hip_adduction: {phi_a_st: 0.15438631996297192, dphi_a_st: -0.06941995784402503, phi_roll: 0.04436424706672665, phi_yaw: -0.09737690269585594, phi_add: 0.1816384954471982, dphi_roll: 0.26028431076808134, dphi_yaw: 0.09326143559589593, dphi_add: -0.09512306204268112, bias: 0.13626215051136464}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8891515236615166, inter_leg: 0.9335074602324127, stance_knee: 1.0009313129185977, swing_knee: 0.8197232860411441, stance_ankle: 1.0813250529094376, swing_ankle: 1.0370301659390195, hip_adduction: 0.8874114247783679}
    pd_gains:
      upper_body: {kp: 36.90752900859979, kd: 1.094738063584501}
      inter_leg: {kp: 28.1225192704136, kd: 0.28796206073816794}
      stance_knee: {kp: 39.56127769216025, kd: 1.2564087419296899}
      swing_knee: {kp: 2.768846325630535, kd: 0.06704396332769656}
      stance_ankle: {kp: 34.48750467135458, kd: 0.3794475626350025}
      swing_ankle: {kp: 6.814191709814798, kd: 0.37247593606110024}
      hip_adduction: {kp: 15.40352696710218, kd: 1.044766819974312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056655264599858, phi_a_st: -0.42713394657047804, dphi_b: -0.06093226078600407, dphi_k_st: 0.09518832303453802, dphi_k_sw: 0.01381392308547039, dphi_a_st: 0.11975812052151229, bias: -0.5210329250294135}
      inter_leg: {phi_t_st: 0.05679094838657352, phi_il: 0.0723745368098408, phi_k_st: 0.018527023257016533, phi_k_sw: -0.1293087698201658, phi_a_st: 0.1293838704390987, dphi_il: -0.268850726234252, bias: 0.5261412130067706}
      stance_knee: {phi_k_st: -0.08751464347316448, dphi_k_st: 0.24721200621194309, bias: 0.07129004851895182}
      swing_knee: {phi_k_sw: 0.1685583383119931, dphi_k_sw: 0.06339109700879283, bias: -0.18697463346017265}
      stance_ankle: {phi_b: -0.06965437050390157, phi_k_st: -0.010617314011243984, phi_a_st: 0.16221312339214528, phi_a_sw: 0.1268105266675334, dphi_t_st: 0.027978666005085823, dphi_il: -0.021353025961853966, dphi_k_st: -0.07472025776229382, dphi_a_st: 0.035253014133292904, dphi_a_sw: 0.014459734924046322, bias: -0.5836166775647376}
      swing_ankle: {phi_a_sw: 0.009133247647706065, dphi_a_sw: -0.14677029488129326, bias: 0.048943751344890284}
      hip_adduction: {phi_a_st: 0.14368693045288614, dphi_a_st: -0.07113334340590821, phi_roll: 0.06033372411080563, phi_yaw: -0.10251816761670418, phi_add: 0.17946935398664748, dphi_roll: 0.25622355728160773, dphi_yaw: 0.07095935371931573, dphi_add: -0.09808065626307237, bias: 0.16573742036291478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8999665724079288, inter_leg: 0.9782191381436149, stance_knee: 0.975012935665925, swing_knee: 0.8092706855441244, stance_ankle: 1.0611964037003327, swing_ankle: 1.0408732545626789, hip_adduction: 0.8564930512299962}
    pd_gains:
      upper_body: {kp: 36.92248002198272, kd: 1.0921609978538904}
      inter_leg: {kp: 28.120680459608273, kd: 0.2833472479393545}
      stance_knee: {kp: 39.563156924739864, kd: 1.3476706042211268}
      swing_knee: {kp: 2.8593261572639133, kd: 0.06940276121857016}
      stance_ankle: {kp: 34.483093750494085, kd: 0.38889695380789796}
      swing_ankle: {kp: 6.870534127552478, kd: 0.36605823347667493}
      hip_adduction: {kp: 15.431592192427646, kd: 1.0459889833938616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07042723537017205, phi_a_st: -0.40230469791099416, dphi_b: -0.046447361850847385, dphi_k_st: 0.15560739205862584, dphi_k_sw: 0.007361323014365328, dphi_a_st: 0.10706669511824496, bias: -0.49169428500931284}
      inter_leg: {phi_t_st: 0.004369724719671756, phi_il: 0.06004396651517736, phi_k_st: 0.015737552680060975, phi_k_sw: -0.1180536532370776, phi_a_st: 0.12132638383494405, dphi_il: -0.27167578962957256, bias: 0.5261332944407513}
      stance_knee: {phi_k_st: -0.07792318282351542, dphi_k_st: 0.2351524788598441, bias: 0.07017919502419503}
      swing_knee: {phi_k_sw: 0.18433655659248696, dphi_k_sw: 0.07148988395014483, bias: -0.20367162587114507}
      stance_ankle: {phi_b: -0.07368758321013263, phi_k_st: -0.006551662573064989, phi_a_st: 0.15677081411626273, phi_a_sw: 0.11535601459839849, dphi_t_st: 0.014709902911068187, dphi_il: -0.02175182895314906, dphi_k_st: -0.08773176056949475, dphi_a_st: 0.02176302513459604, dphi_a_sw: 0.029101148361551324, bias: -0.5565356250178629}
      swing_ankle: {phi_a_sw: 0.014984155361865687, dphi_a_sw: -0.112596678799019, bias: 0.06276161666878606}
      hip_adduction: {phi_a_st: 0.17902177870171287, dphi_a_st: -0.07565788753171968, phi_roll: 0.06413090002377411, phi_yaw: -0.10703116932220107, phi_add: 0.17795751601314325, dphi_roll: 0.25562244502065423, dphi_yaw: 0.07358942372379097, dphi_add: -0.10377943972360765, bias: 0.1583760882517269}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9182815174350897, inter_leg: 0.9734932813298124, stance_knee: 0.9934489213036573, swing_knee: 0.8319249337884511, stance_ankle: 1.0620208610401884, swing_ankle: 1.0443233444797444, hip_adduction: 0.8859997789603494}
    pd_gains:
      upper_body: {kp: 36.94554727569377, kd: 1.0972866701563906}
      inter_leg: {kp: 28.131344981444492, kd: 0.26312521392807386}
      stance_knee: {kp: 39.58013740534607, kd: 1.2750040126369122}
      swing_knee: {kp: 2.7893951072467504, kd: 0.06063916629464974}
      stance_ankle: {kp: 34.543030544264084, kd: 0.38721725586872274}
      swing_ankle: {kp: 6.8353440598922255, kd: 0.3894273289112905}
      hip_adduction: {kp: 15.394723198147622, kd: 1.071422940082979}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047956986536193826, phi_a_st: -0.4372409894439219, dphi_b: -0.04294360432683113, dphi_k_st: 0.1151705483745373, dphi_k_sw: 0.017679229846224144, dphi_a_st: 0.10450038410191281, bias: -0.4880030125173192}
      inter_leg: {phi_t_st: 0.023864653618431347, phi_il: 0.068456087081821, phi_k_st: 0.02990116410928317, phi_k_sw: -0.16510157855572533, phi_a_st: 0.14670102459903356, dphi_il: -0.2923005649186636, bias: 0.5207548858836291}
      stance_knee: {phi_k_st: -0.0979829003548627, dphi_k_st: 0.18157239853824184, bias: 0.08111121473497732}
      swing_knee: {phi_k_sw: 0.17541830247669488, dphi_k_sw: 0.06838660100484319, bias: -0.20065426968046202}
      stance_ankle: {phi_b: -0.08324441557114959, phi_k_st: 0.00039124801398948174, phi_a_st: 0.1705790031089663, phi_a_sw: 0.1349922402781516, dphi_t_st: 0.028148276027837996, dphi_il: -0.000381766547784013, dphi_k_st: -0.10090469608499857, dphi_a_st: 0.01777022648219613, dphi_a_sw: 0.0054096329601592205, bias: -0.5642196503572401}
      swing_ankle: {phi_a_sw: -0.000362616737638116, dphi_a_sw: -0.1237617899450399, bias: 0.0673776660182249}
      hip_adduction: {phi_a_st: 0.1685011715097075, dphi_a_st: -0.04850653113391525, phi_roll: 0.05103156772232726, phi_yaw: -0.08743928867247058, phi_add: 0.1908253124265921, dphi_roll: 0.2688650050575844, dphi_yaw: 0.07267196784880156, dphi_add: -0.12967252575995009, bias: 0.14825046319305699}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9021358185646033, inter_leg: 0.9448353929994714, stance_knee: 0.9900788646809213, swing_knee: 0.8198928003537048, stance_ankle: 1.0762004028070273, swing_ankle: 1.0393793966169589, hip_adduction: 0.8583652828978716}
    pd_gains:
      upper_body: {kp: 36.932572225197205, kd: 1.099471918459036}
      inter_leg: {kp: 28.093574774398167, kd: 0.2599787439986616}
      stance_knee: {kp: 39.56294472941814, kd: 1.3511868544751628}
      swing_knee: {kp: 2.771249307215197, kd: 0.05596771308924261}
      stance_ankle: {kp: 34.48802519225017, kd: 0.3955052213070362}
      swing_ankle: {kp: 6.866225413924873, kd: 0.3571123614115115}
      hip_adduction: {kp: 15.369257746174592, kd: 1.0303503914323526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05103069241438228, phi_a_st: -0.42377021633392636, dphi_b: -0.043461377372963406, dphi_k_st: 0.1181597638918858, dphi_k_sw: 0.009923985004920668, dphi_a_st: 0.10713054515940865, bias: -0.49929583556643486}
      inter_leg: {phi_t_st: 0.06675998256625482, phi_il: 0.06727979418271338, phi_k_st: 0.030143465445653477, phi_k_sw: -0.10258779405722018, phi_a_st: 0.1310191535459847, dphi_il: -0.2696999342829748, bias: 0.5296846159310765}
      stance_knee: {phi_k_st: -0.08265602538426303, dphi_k_st: 0.19805796371730433, bias: 0.08820303411584342}
      swing_knee: {phi_k_sw: 0.17432353416254864, dphi_k_sw: 0.050158879859532275, bias: -0.1800345082983262}
      stance_ankle: {phi_b: -0.06255339298369969, phi_k_st: -0.013666877659325546, phi_a_st: 0.15356652855031935, phi_a_sw: 0.114311363262181, dphi_t_st: 0.03157546028842414, dphi_il: -0.006061942874294755, dphi_k_st: -0.0853055042535752, dphi_a_st: 0.014450245283561453, dphi_a_sw: 0.00863920049321648, bias: -0.582312185164832}
      swing_ankle: {phi_a_sw: 0.022383371890313402, dphi_a_sw: -0.1060333047810514, bias: 0.07677250253879689}
      hip_adduction: {phi_a_st: 0.18735956953081612, dphi_a_st: -0.05545745542443875, phi_roll: 0.04306554708476124, phi_yaw: -0.1136274951274032, phi_add: 0.17145717492007642, dphi_roll: 0.2764699719647166, dphi_yaw: 0.08336150473068417, dphi_add: -0.09550282066281804, bias: 0.15875178249144492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8699120104527723, inter_leg: 0.946858918859822, stance_knee: 1.0155606297557942, swing_knee: 0.8230790061975014, stance_ankle: 1.070063015971697, swing_ankle: 1.0315453147023856, hip_adduction: 0.8733506188130857}
    pd_gains:
      upper_body: {kp: 36.909461825463914, kd: 1.1032149968309228}
      inter_leg: {kp: 28.11628419112742, kd: 0.2704127200397822}
      stance_knee: {kp: 39.57737559172646, kd: 1.2401550219011708}
      swing_knee: {kp: 2.7673800539626865, kd: 0.07563065482087525}
      stance_ankle: {kp: 34.510276204825175, kd: 0.3734055763639214}
      swing_ankle: {kp: 6.841703320713185, kd: 0.40609080713910795}
      hip_adduction: {kp: 15.382233853068875, kd: 1.045961621977853}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05783261468425435, phi_a_st: -0.4227825034263738, dphi_b: -0.05013943399880988, dphi_k_st: 0.10920018100121157, dphi_k_sw: 0.01814963736078935, dphi_a_st: 0.09867439462100688, bias: -0.49904091524721866}
      inter_leg: {phi_t_st: 0.059111940493055924, phi_il: 0.07208078285740249, phi_k_st: 0.0267749120739405, phi_k_sw: -0.15437289902250023, phi_a_st: 0.1307316078786164, dphi_il: -0.2491162861788906, bias: 0.5488393158763403}
      stance_knee: {phi_k_st: -0.09406173680331617, dphi_k_st: 0.20025775726156628, bias: 0.0922270734272871}
      swing_knee: {phi_k_sw: 0.17331424055795178, dphi_k_sw: 0.05577342965124386, bias: -0.17950179849540007}
      stance_ankle: {phi_b: -0.0678786183432827, phi_k_st: 0.0007285393651197758, phi_a_st: 0.17377735351554502, phi_a_sw: 0.11849147191249669, dphi_t_st: -0.01618561873422089, dphi_il: 0.018792391701536126, dphi_k_st: -0.09950350234594871, dphi_a_st: -0.024992357680964406, dphi_a_sw: 0.0012647385804803388, bias: -0.5704474411843263}
      swing_ankle: {phi_a_sw: 0.017091571396653293, dphi_a_sw: -0.12135199700227044, bias: 0.07894311252229456}
      hip_adduction: {phi_a_st: 0.14511249709914942, dphi_a_st: -0.06884625081479465, phi_roll: 0.04709920632522714, phi_yaw: -0.10384165621961822, phi_add: 0.18273621811077737, dphi_roll: 0.27989559587302576, dphi_yaw: 0.058758799490690475, dphi_add: -0.09864998908327641, bias: 0.15258050187018626}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8692386044126285, inter_leg: 0.9405877740112806, stance_knee: 0.9841347507801033, swing_knee: 0.8313959970649145, stance_ankle: 1.076632977019789, swing_ankle: 1.0485752837961915, hip_adduction: 0.8832960908409938}
    pd_gains:
      upper_body: {kp: 36.91757749793484, kd: 1.1057309016061898}
      inter_leg: {kp: 28.10318980981874, kd: 0.268180156226802}
      stance_knee: {kp: 39.52405941608774, kd: 1.2808544289850883}
      swing_knee: {kp: 2.782553041225012, kd: 0.056587802524674796}
      stance_ankle: {kp: 34.53140274764433, kd: 0.37413087016612045}
      swing_ankle: {kp: 6.838023880353888, kd: 0.3903793583369231}
      hip_adduction: {kp: 15.388047921342663, kd: 1.0580357435612395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0638768158214267, phi_a_st: -0.4247017763364212, dphi_b: -0.04445684300698546, dphi_k_st: 0.09547998808749444, dphi_k_sw: 0.023252167106336666, dphi_a_st: 0.08096302180049254, bias: -0.4957023926088704}
      inter_leg: {phi_t_st: 0.05817176596437155, phi_il: 0.029312536622937133, phi_k_st: 0.026773235202524146, phi_k_sw: -0.1556431374579131, phi_a_st: 0.14591183489979753, dphi_il: -0.28511876439254297, bias: 0.5261027644273405}
      stance_knee: {phi_k_st: -0.07101848091024768, dphi_k_st: 0.18666612497130944, bias: 0.06457465377994447}
      swing_knee: {phi_k_sw: 0.14837255073481717, dphi_k_sw: 0.02823541560755495, bias: -0.1818163521929601}
      stance_ankle: {phi_b: -0.07185236075554619, phi_k_st: -0.012053784776388198, phi_a_st: 0.14755165844149126, phi_a_sw: 0.1109050889504153, dphi_t_st: 0.02241168534929167, dphi_il: -0.007356889386284218, dphi_k_st: -0.11427943317595417, dphi_a_st: 0.012892172143634738, dphi_a_sw: 0.029576117632100236, bias: -0.5568771857624318}
      swing_ankle: {phi_a_sw: 0.015601030984204206, dphi_a_sw: -0.14522848131046054, bias: 0.07535166671858008}
      hip_adduction: {phi_a_st: 0.15029104241698146, dphi_a_st: -0.07434230414231986, phi_roll: 0.037222385218235676, phi_yaw: -0.09650614944115704, phi_add: 0.18424860498934462, dphi_roll: 0.2391262501841655, dphi_yaw: 0.0742638025655005, dphi_add: -0.125953670201153, bias: 0.14257249926071838}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9065280444154742, inter_leg: 0.9481702786796882, stance_knee: 0.974728579972334, swing_knee: 0.8356671832203694, stance_ankle: 1.0758841059782518, swing_ankle: 1.0115495386358444, hip_adduction: 0.8863947738234771}
    pd_gains:
      upper_body: {kp: 36.92281803006712, kd: 1.096481608039236}
      inter_leg: {kp: 28.11829629192338, kd: 0.2641692678133202}
      stance_knee: {kp: 39.55939783061247, kd: 1.2588736906483775}
      swing_knee: {kp: 2.812326097711342, kd: 0.040294886642634975}
      stance_ankle: {kp: 34.54471351185467, kd: 0.37620546905024455}
      swing_ankle: {kp: 6.833996461557416, kd: 0.3959420395248765}
      hip_adduction: {kp: 15.394525233223517, kd: 1.0580239155800897}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06308311528305346, phi_a_st: -0.4143932411232465, dphi_b: -0.055019114817598025, dphi_k_st: 0.11219735888041017, dphi_k_sw: 0.02727362547666929, dphi_a_st: 0.10597312472513544, bias: -0.49546169273173596}
      inter_leg: {phi_t_st: 0.040719495601008224, phi_il: 0.08454750843916613, phi_k_st: 0.04958949194058293, phi_k_sw: -0.15566004397957497, phi_a_st: 0.15933089448631116, dphi_il: -0.2988586292792977, bias: 0.5331023398079927}
      stance_knee: {phi_k_st: -0.09106373643754533, dphi_k_st: 0.1845585351026077, bias: 0.08652986950050162}
      swing_knee: {phi_k_sw: 0.1513033465759176, dphi_k_sw: 0.04950065154907075, bias: -0.17932877990096632}
      stance_ankle: {phi_b: -0.06418754249141893, phi_k_st: -0.016049510693792023, phi_a_st: 0.1802727032675912, phi_a_sw: 0.10724086585576523, dphi_t_st: 0.003602729358154235, dphi_il: 0.0036318312151191086, dphi_k_st: -0.09912594631890213, dphi_a_st: 0.012054253407454512, dphi_a_sw: 0.002678192522970705, bias: -0.5676944278184353}
      swing_ankle: {phi_a_sw: 0.1021621590057806, dphi_a_sw: -0.11797494236991156, bias: 0.08867728969596263}
      hip_adduction: {phi_a_st: 0.1513548029780347, dphi_a_st: -0.06723320150827039, phi_roll: 0.03779790355123341, phi_yaw: -0.12215366940615256, phi_add: 0.17447548159905904, dphi_roll: 0.24946862683520038, dphi_yaw: 0.07796403916059315, dphi_add: -0.12772101213418777, bias: 0.16195625915047582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8737321724824633, inter_leg: 0.9463747860245632, stance_knee: 0.992057051664606, swing_knee: 0.8143040072662864, stance_ankle: 1.1006631041454111, swing_ankle: 1.0319520769358008, hip_adduction: 0.8748877793359878}
    pd_gains:
      upper_body: {kp: 36.919114099868224, kd: 1.11203574431783}
      inter_leg: {kp: 28.12191035211347, kd: 0.2798772350233633}
      stance_knee: {kp: 39.565903909689254, kd: 1.3444701328857467}
      swing_knee: {kp: 2.7722797922364713, kd: 0.04338387717140163}
      stance_ankle: {kp: 34.49293142081949, kd: 0.383894659779872}
      swing_ankle: {kp: 6.830888701007397, kd: 0.3938243017500806}
      hip_adduction: {kp: 15.442096449561696, kd: 1.0491028851388031}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06961554284145498, phi_a_st: -0.44481688231730754, dphi_b: -0.05730153037538584, dphi_k_st: 0.11622571368673532, dphi_k_sw: -0.0011147537507374848, dphi_a_st: 0.12268674979080826, bias: -0.5037102540953824}
      inter_leg: {phi_t_st: 0.05848752275552094, phi_il: 0.029688628477102703, phi_k_st: 0.047996297123283654, phi_k_sw: -0.1331315645236842, phi_a_st: 0.13863215643232202, dphi_il: -0.2782806791100641, bias: 0.5494936596673841}
      stance_knee: {phi_k_st: -0.07732654790548012, dphi_k_st: 0.2248688208385154, bias: 0.08230599615246138}
      swing_knee: {phi_k_sw: 0.18698909943607597, dphi_k_sw: 0.03929928294367409, bias: -0.18564609966783052}
      stance_ankle: {phi_b: -0.09411167656605562, phi_k_st: -0.012909990784276695, phi_a_st: 0.17713669453074823, phi_a_sw: 0.12957914090215836, dphi_t_st: 0.017882332717946123, dphi_il: -0.018852768982678625, dphi_k_st: -0.0951365186699555, dphi_a_st: 0.018540984064213697, dphi_a_sw: 0.008149066790571457, bias: -0.5762667365972749}
      swing_ankle: {phi_a_sw: 0.08727517940993407, dphi_a_sw: -0.14458714229521952, bias: 0.05609324493060672}
      hip_adduction: {phi_a_st: 0.17155508040210715, dphi_a_st: -0.06036169204092895, phi_roll: 0.06545221216780299, phi_yaw: -0.13240046195821345, phi_add: 0.18165084655691363, dphi_roll: 0.25563061027261175, dphi_yaw: 0.07275592919308627, dphi_add: -0.09323325854098358, bias: 0.14839561810965454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8785588978543465, inter_leg: 0.967728276577319, stance_knee: 0.970358638875271, swing_knee: 0.8144432265642101, stance_ankle: 1.0757173960062063, swing_ankle: 1.02687781843788, hip_adduction: 0.8859097958318337}
    pd_gains:
      upper_body: {kp: 36.91379592985281, kd: 1.0974788200928787}
      inter_leg: {kp: 28.119347304246485, kd: 0.2879173183476021}
      stance_knee: {kp: 39.564222165786774, kd: 1.3302761409241926}
      swing_knee: {kp: 2.792743852903196, kd: 0.07237624727073255}
      stance_ankle: {kp: 34.539866203984516, kd: 0.379968391126262}
      swing_ankle: {kp: 6.806257092243669, kd: 0.36554255374219785}
      hip_adduction: {kp: 15.390941850427302, kd: 1.0787944465630481}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05663184585868665, phi_a_st: -0.4239751035025604, dphi_b: -0.053759427544463126, dphi_k_st: 0.08088368772989164, dphi_k_sw: -0.007907418026716885, dphi_a_st: 0.12237481981936789, bias: -0.4985051101170972}
      inter_leg: {phi_t_st: 0.036908811309261824, phi_il: 0.07290652454438218, phi_k_st: 0.02736960661358731, phi_k_sw: -0.12494778507722719, phi_a_st: 0.15887256024738813, dphi_il: -0.2620783179517864, bias: 0.5273182781602122}
      stance_knee: {phi_k_st: -0.08135328002781314, dphi_k_st: 0.24613430853126209, bias: 0.08369893551912767}
      swing_knee: {phi_k_sw: 0.1685538540831749, dphi_k_sw: 0.06127396622010493, bias: -0.1821025363272906}
      stance_ankle: {phi_b: -0.06329375933670994, phi_k_st: -0.010945517326484196, phi_a_st: 0.14576479911328988, phi_a_sw: 0.09090162282438582, dphi_t_st: -0.011984983048865196, dphi_il: 0.001190047173851467, dphi_k_st: -0.08691623422158531, dphi_a_st: -0.021686036887252635, dphi_a_sw: 0.01590277808710117, bias: -0.5713978097661729}
      swing_ankle: {phi_a_sw: -0.002146804632686833, dphi_a_sw: -0.15083019595749242, bias: 0.07179992425608055}
      hip_adduction: {phi_a_st: 0.16976376689823813, dphi_a_st: -0.04258743018981556, phi_roll: 0.058013418272211195, phi_yaw: -0.1281883495627874, phi_add: 0.15118966437653084, dphi_roll: 0.24233054351083996, dphi_yaw: 0.0757106239167047, dphi_add: -0.09297796097538269, bias: 0.1624809199288189}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8915536450740962, inter_leg: 0.9723446288973591, stance_knee: 0.9824970563147427, swing_knee: 0.8099817170355645, stance_ankle: 1.069318898662338, swing_ankle: 1.0450232892070175, hip_adduction: 0.8606802657504041}
    pd_gains:
      upper_body: {kp: 36.91747202859096, kd: 1.076910980264872}
      inter_leg: {kp: 28.113122441140764, kd: 0.2831765843682797}
      stance_knee: {kp: 39.55406459069511, kd: 1.3557422539257311}
      swing_knee: {kp: 2.853930777389993, kd: 0.06394939829703404}
      stance_ankle: {kp: 34.48401941763088, kd: 0.3825404027973388}
      swing_ankle: {kp: 6.871760154922302, kd: 0.3641515689514724}
      hip_adduction: {kp: 15.441215980919587, kd: 1.0425256507065053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06943600793233938, phi_a_st: -0.40200179539217873, dphi_b: -0.038703710713192674, dphi_k_st: 0.1509849571982317, dphi_k_sw: 0.008644734832964844, dphi_a_st: 0.1031055034810043, bias: -0.4937074291828342}
      inter_leg: {phi_t_st: -0.0043030883972765, phi_il: 0.05766954879205259, phi_k_st: 0.017683500177240286, phi_k_sw: -0.1089842583424553, phi_a_st: 0.12264372154757809, dphi_il: -0.2616376044152584, bias: 0.525765470489515}
      stance_knee: {phi_k_st: -0.0797080028862361, dphi_k_st: 0.23640952004772312, bias: 0.07372301563162181}
      swing_knee: {phi_k_sw: 0.17551972050970532, dphi_k_sw: 0.06801915003706831, bias: -0.19688709631697832}
      stance_ankle: {phi_b: -0.07750938160042942, phi_k_st: -0.025290314841213506, phi_a_st: 0.1527460379553496, phi_a_sw: 0.12706283573891555, dphi_t_st: 0.017091457363281513, dphi_il: -0.015206534719516718, dphi_k_st: -0.08570533259375653, dphi_a_st: 0.014047416844386481, dphi_a_sw: 0.01934002710158059, bias: -0.5551606909791242}
      swing_ankle: {phi_a_sw: 0.004622507207506855, dphi_a_sw: -0.11949391666828188, bias: 0.05395769858224626}
      hip_adduction: {phi_a_st: 0.1763474910015961, dphi_a_st: -0.06754012642422139, phi_roll: 0.061458457737381976, phi_yaw: -0.11047538720706562, phi_add: 0.17465413809078176, dphi_roll: 0.25696260750544564, dphi_yaw: 0.0850137076719924, dphi_add: -0.10467346261908597, bias: 0.15432499680704526}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.902601934842221, inter_leg: 0.9671210556872814, stance_knee: 1.0215663935814525, swing_knee: 0.8184944114388847, stance_ankle: 1.0664180121135989, swing_ankle: 1.0318488276232929, hip_adduction: 0.8861686880506873}
    pd_gains:
      upper_body: {kp: 36.92999780332278, kd: 1.0983234098053147}
      inter_leg: {kp: 28.118904143357682, kd: 0.2599779953534281}
      stance_knee: {kp: 39.57195240386564, kd: 1.263051847957528}
      swing_knee: {kp: 2.781029966730919, kd: 0.05186392688114479}
      stance_ankle: {kp: 34.545414983890154, kd: 0.3729662897962619}
      swing_ankle: {kp: 6.833380320454519, kd: 0.4027048048150668}
      hip_adduction: {kp: 15.413443744083038, kd: 1.0644194882666809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0557897458999881, phi_a_st: -0.438819471137271, dphi_b: -0.050130707322357845, dphi_k_st: 0.09649401816458768, dphi_k_sw: -0.015560745769325379, dphi_a_st: 0.11181907159394851, bias: -0.4886496127418486}
      inter_leg: {phi_t_st: 0.03500173675364061, phi_il: 0.05445323186363904, phi_k_st: 0.0481813111441501, phi_k_sw: -0.13149585600615965, phi_a_st: 0.1534790338760343, dphi_il: -0.29727151301657295, bias: 0.5395138892959377}
      stance_knee: {phi_k_st: -0.0885658241024864, dphi_k_st: 0.17664307705946067, bias: 0.07598680769468917}
      swing_knee: {phi_k_sw: 0.1677376532222263, dphi_k_sw: 0.0619238347627672, bias: -0.19768615521814667}
      stance_ankle: {phi_b: -0.06506666315646684, phi_k_st: -0.00570820646013502, phi_a_st: 0.16490348304713723, phi_a_sw: 0.11546495685923067, dphi_t_st: 0.03144952584018873, dphi_il: -0.00769005103479992, dphi_k_st: -0.07515334690977238, dphi_a_st: 0.018047775518940205, dphi_a_sw: 0.014200579992270337, bias: -0.5667074873180812}
      swing_ankle: {phi_a_sw: 0.005163186126796758, dphi_a_sw: -0.1262501915622973, bias: 0.06964492020496103}
      hip_adduction: {phi_a_st: 0.16826859763924243, dphi_a_st: -0.057812833967377034, phi_roll: 0.048828334986753985, phi_yaw: -0.08843803470013481, phi_add: 0.18760524752836744, dphi_roll: 0.2414062549774347, dphi_yaw: 0.07198294097846242, dphi_add: -0.13405217000425848, bias: 0.14483928080938888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8972820833658421, inter_leg: 0.9722723360607088, stance_knee: 0.9983622332906098, swing_knee: 0.8172728593355894, stance_ankle: 1.0736539646455552, swing_ankle: 1.0347301760022687, hip_adduction: 0.8875417815394314}
    pd_gains:
      upper_body: {kp: 36.912677988304566, kd: 1.1005018771453745}
      inter_leg: {kp: 28.121544783658454, kd: 0.2703452187685544}
      stance_knee: {kp: 39.558430179732724, kd: 1.2570938500639826}
      swing_knee: {kp: 2.7974479807204524, kd: 0.05585701836362029}
      stance_ankle: {kp: 34.47208358229642, kd: 0.39228985445466075}
      swing_ankle: {kp: 6.813991474007416, kd: 0.3726633152370136}
      hip_adduction: {kp: 15.437937086933209, kd: 1.069158275739918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05960743381495654, phi_a_st: -0.43275684821016125, dphi_b: -0.03230250540092638, dphi_k_st: 0.09138471950030169, dphi_k_sw: 0.018708820233779854, dphi_a_st: 0.09057287466719893, bias: -0.502447958031236}
      inter_leg: {phi_t_st: 0.032558848805052415, phi_il: 0.059257832799004276, phi_k_st: 0.021735186740250323, phi_k_sw: -0.12338297977245187, phi_a_st: 0.15628052090489117, dphi_il: -0.2823810522550217, bias: 0.5291604079280456}
      stance_knee: {phi_k_st: -0.08072889058094979, dphi_k_st: 0.2487488687387319, bias: 0.06589843619461357}
      swing_knee: {phi_k_sw: 0.17002403959055926, dphi_k_sw: 0.07477033528888333, bias: -0.187075420925405}
      stance_ankle: {phi_b: -0.06787106183884746, phi_k_st: 0.0006505667765361865, phi_a_st: 0.19287698918786236, phi_a_sw: 0.12034357666226181, dphi_t_st: 0.031141672867519822, dphi_il: -0.02352700319324313, dphi_k_st: -0.07797378901392153, dphi_a_st: -0.017790419133751303, dphi_a_sw: 0.0247438348957393, bias: -0.5727473737985312}
      swing_ankle: {phi_a_sw: 0.006328016770787914, dphi_a_sw: -0.14713221200957322, bias: 0.07967916251505328}
      hip_adduction: {phi_a_st: 0.17489554130810842, dphi_a_st: -0.06260650887201351, phi_roll: 0.0377884804659489, phi_yaw: -0.09002976200125724, phi_add: 0.15316002474964724, dphi_roll: 0.24203899714638497, dphi_yaw: 0.07366330218332694, dphi_add: -0.09993238813628258, bias: 0.16753837701918775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9121182692292044, inter_leg: 0.9736895385884018, stance_knee: 0.9873713329907419, swing_knee: 0.8300518050416901, stance_ankle: 1.0689993652389371, swing_ankle: 1.0440549830568937, hip_adduction: 0.8539854578595646}
    pd_gains:
      upper_body: {kp: 36.91518220405902, kd: 1.0891138770712687}
      inter_leg: {kp: 28.124952935603694, kd: 0.2828066734196525}
      stance_knee: {kp: 39.56821711014023, kd: 1.3456556073439574}
      swing_knee: {kp: 2.85594214068357, kd: 0.06746323939815625}
      stance_ankle: {kp: 34.47859544780078, kd: 0.40029435845233186}
      swing_ankle: {kp: 6.868573863017389, kd: 0.3644663267280894}
      hip_adduction: {kp: 15.434918383298609, kd: 1.0243963651875203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07125695225869458, phi_a_st: -0.4040772843620988, dphi_b: -0.029170289240287292, dphi_k_st: 0.14180236688857836, dphi_k_sw: 0.013993459663101091, dphi_a_st: 0.10998012399190152, bias: -0.4932108692555518}
      inter_leg: {phi_t_st: 0.008757202423144584, phi_il: 0.06794141347088793, phi_k_st: 0.024545999554840908, phi_k_sw: -0.10868786523005508, phi_a_st: 0.12530665902156862, dphi_il: -0.2699876783481174, bias: 0.5422381916548983}
      stance_knee: {phi_k_st: -0.0672868860200059, dphi_k_st: 0.22602842656974026, bias: 0.07332547902727765}
      swing_knee: {phi_k_sw: 0.1769581133448855, dphi_k_sw: 0.06311704771184722, bias: -0.1910601099901135}
      stance_ankle: {phi_b: -0.060074459954264886, phi_k_st: -0.0039727152994612856, phi_a_st: 0.14884783765074994, phi_a_sw: 0.11444490780593188, dphi_t_st: 0.029161118863650026, dphi_il: -0.015688095799724595, dphi_k_st: -0.08702358982531151, dphi_a_st: 0.005957848195824762, dphi_a_sw: 0.027822494953869147, bias: -0.5682937411895649}
      swing_ankle: {phi_a_sw: 0.00491767115216612, dphi_a_sw: -0.10829806893056124, bias: 0.052937658392331326}
      hip_adduction: {phi_a_st: 0.1779517164029441, dphi_a_st: -0.0581375757476417, phi_roll: 0.036678152236026766, phi_yaw: -0.10705058304211412, phi_add: 0.16970471727286587, dphi_roll: 0.24930069799140697, dphi_yaw: 0.07397081717450224, dphi_add: -0.10136506016519296, bias: 0.1607210646450864}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8955338681758332, inter_leg: 0.9410670927794411, stance_knee: 0.9936908633346864, swing_knee: 0.8205404231556771, stance_ankle: 1.05574827728865, swing_ankle: 1.023729055715768, hip_adduction: 0.8891894275165021}
    pd_gains:
      upper_body: {kp: 36.91217256277651, kd: 1.1020904792213757}
      inter_leg: {kp: 28.115865019373636, kd: 0.25599846599946846}
      stance_knee: {kp: 39.55352850687439, kd: 1.295803472127944}
      swing_knee: {kp: 2.8011917949401144, kd: 0.058416225812381595}
      stance_ankle: {kp: 34.51825151630119, kd: 0.3819234771373391}
      swing_ankle: {kp: 6.839960243107038, kd: 0.3928121852291024}
      hip_adduction: {kp: 15.392593256434543, kd: 1.0626284031643896}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05540539909272316, phi_a_st: -0.44961367754422965, dphi_b: -0.06145218920393567, dphi_k_st: 0.12216339248209127, dphi_k_sw: 0.017939295916844147, dphi_a_st: 0.09654900963481099, bias: -0.5067952350941828}
      inter_leg: {phi_t_st: 0.0638261031042749, phi_il: 0.07704027826001902, phi_k_st: 0.04308915030535959, phi_k_sw: -0.1452720611547591, phi_a_st: 0.12400225758627961, dphi_il: -0.29216868904655613, bias: 0.5448531000198776}
      stance_knee: {phi_k_st: -0.07304208917183246, dphi_k_st: 0.2101803259589968, bias: 0.08143144094970428}
      swing_knee: {phi_k_sw: 0.13132183382003243, dphi_k_sw: 0.031020706469430386, bias: -0.18771601855302822}
      stance_ankle: {phi_b: -0.07964327202328791, phi_k_st: 0.015838626573512593, phi_a_st: 0.16917638654417846, phi_a_sw: 0.10709464745588114, dphi_t_st: 0.027874425513501517, dphi_il: 0.004747713846566737, dphi_k_st: -0.017807047435588624, dphi_a_st: 0.029066220070663493, dphi_a_sw: 0.008352146139167552, bias: -0.5835668507417896}
      swing_ankle: {phi_a_sw: 0.0026070977277857276, dphi_a_sw: -0.12879744240464713, bias: 0.07315205927190536}
      hip_adduction: {phi_a_st: 0.17346721352477246, dphi_a_st: -0.050122096142764805, phi_roll: 0.04760298963047538, phi_yaw: -0.08422562757899939, phi_add: 0.17120134512950147, dphi_roll: 0.27636564511949263, dphi_yaw: 0.0689727309861432, dphi_add: -0.10253374064329725, bias: 0.17977780367661203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8906985375239488, inter_leg: 0.9526556498676916, stance_knee: 0.9796628353973432, swing_knee: 0.8316243536250545, stance_ankle: 1.1159404694110426, swing_ankle: 1.031154775028273, hip_adduction: 0.885748414649218}
    pd_gains:
      upper_body: {kp: 36.92914518849814, kd: 1.1015283793882527}
      inter_leg: {kp: 28.11935160507483, kd: 0.27257576209826473}
      stance_knee: {kp: 39.570013328027294, kd: 1.3379007902774693}
      swing_knee: {kp: 2.770273452530918, kd: 0.07120955816326636}
      stance_ankle: {kp: 34.51323182307483, kd: 0.3742540402406526}
      swing_ankle: {kp: 6.845734526044454, kd: 0.3912824123184801}
      hip_adduction: {kp: 15.393160312428112, kd: 1.0419863752490746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05838640539149593, phi_a_st: -0.42331049129709486, dphi_b: -0.06517224070513386, dphi_k_st: 0.11718413227382306, dphi_k_sw: 0.015277006860477976, dphi_a_st: 0.10613844588941286, bias: -0.4979293554895094}
      inter_leg: {phi_t_st: 0.04004938111345214, phi_il: 0.030982585906975172, phi_k_st: 0.04231426553555552, phi_k_sw: -0.1383862680116147, phi_a_st: 0.14561587715082192, dphi_il: -0.28881756227779376, bias: 0.5273518507049157}
      stance_knee: {phi_k_st: -0.08591079334273433, dphi_k_st: 0.20749126635825077, bias: 0.07152366201312899}
      swing_knee: {phi_k_sw: 0.1719366343460484, dphi_k_sw: 0.04966451712351772, bias: -0.18425898289595413}
      stance_ankle: {phi_b: -0.05868128079709586, phi_k_st: 0.01715738821123973, phi_a_st: 0.17196096029332342, phi_a_sw: 0.12037321985337845, dphi_t_st: -0.009528044063905276, dphi_il: -0.01577930559094796, dphi_k_st: -0.10399599876549537, dphi_a_st: 0.01775179057764513, dphi_a_sw: -0.00029314308325418745, bias: -0.5821068305225675}
      swing_ankle: {phi_a_sw: 0.012643864734031156, dphi_a_sw: -0.10918607573930521, bias: 0.07460308422123782}
      hip_adduction: {phi_a_st: 0.17076774680419787, dphi_a_st: -0.07543676794228661, phi_roll: 0.05004171772652651, phi_yaw: -0.12359397009179895, phi_add: 0.179104139234169, dphi_roll: 0.2220862337179762, dphi_yaw: 0.08111124595468884, dphi_add: -0.10511782587527845, bias: 0.14765831569074647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8893957635806575, inter_leg: 0.928725251191111, stance_knee: 0.99827201915336, swing_knee: 0.8355579851696576, stance_ankle: 1.079584270921644, swing_ankle: 1.021916591531602, hip_adduction: 0.889529671027086}
    pd_gains:
      upper_body: {kp: 36.93056125337513, kd: 1.0956285223623632}
      inter_leg: {kp: 28.11095949755797, kd: 0.26025137168604207}
      stance_knee: {kp: 39.55554234148631, kd: 1.2300789557895089}
      swing_knee: {kp: 2.7725130853846522, kd: 0.04434946633932023}
      stance_ankle: {kp: 34.55303228709719, kd: 0.3921338329696227}
      swing_ankle: {kp: 6.840169697215322, kd: 0.40623446532141233}
      hip_adduction: {kp: 15.412330339511456, kd: 1.062771501361891}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06235782226779987, phi_a_st: -0.41121663564827043, dphi_b: -0.04061961599876478, dphi_k_st: 0.12134554695680606, dphi_k_sw: 0.009891607152942359, dphi_a_st: 0.09756192799730348, bias: -0.5063607602170723}
      inter_leg: {phi_t_st: 0.03220097891253377, phi_il: 0.06482420285977002, phi_k_st: 0.01740293003210781, phi_k_sw: -0.14956124633085693, phi_a_st: 0.15278522577385692, dphi_il: -0.2929630355496382, bias: 0.5396293942022028}
      stance_knee: {phi_k_st: -0.08601368472058812, dphi_k_st: 0.1798405635182584, bias: 0.09315410384201042}
      swing_knee: {phi_k_sw: 0.13062918875833454, dphi_k_sw: 0.034505958595353964, bias: -0.19599903042376607}
      stance_ankle: {phi_b: -0.055324688599804425, phi_k_st: -0.008453702101507157, phi_a_st: 0.17890970680334184, phi_a_sw: 0.12070409924961412, dphi_t_st: -0.012235964826477031, dphi_il: 0.0027426361405387435, dphi_k_st: -0.08766901342999639, dphi_a_st: 0.017957874925513723, dphi_a_sw: 0.01488941607292499, bias: -0.5698523929462554}
      swing_ankle: {phi_a_sw: -0.00026752836280591157, dphi_a_sw: -0.135273401329884, bias: 0.07859884319128804}
      hip_adduction: {phi_a_st: 0.1670364903727182, dphi_a_st: -0.060500701122924896, phi_roll: 0.044828253230719296, phi_yaw: -0.09320472202011765, phi_add: 0.1820798703681112, dphi_roll: 0.2666444401733756, dphi_yaw: 0.0696649706184834, dphi_add: -0.1403179349108711, bias: 0.14186955823391054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8775754979065787, inter_leg: 0.966598640110158, stance_knee: 0.9732078006321894, swing_knee: 0.8299189192949632, stance_ankle: 1.0688104030473071, swing_ankle: 1.0221143785589528, hip_adduction: 0.8846599979444121}
    pd_gains:
      upper_body: {kp: 36.92792659298849, kd: 1.101884308875647}
      inter_leg: {kp: 28.119038571722488, kd: 0.26082487639207497}
      stance_knee: {kp: 39.5651147897282, kd: 1.3376573928052224}
      swing_knee: {kp: 2.767355066545772, kd: 0.07543153735801066}
      stance_ankle: {kp: 34.541238227801166, kd: 0.37295740498743113}
      swing_ankle: {kp: 6.842242985937292, kd: 0.37006909734060583}
      hip_adduction: {kp: 15.395468943936203, kd: 1.0469377798780408}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052704883450680855, phi_a_st: -0.4199436987671737, dphi_b: -0.058709609150271375, dphi_k_st: 0.12634039799118538, dphi_k_sw: 0.016776230657853518, dphi_a_st: 0.10828064866088628, bias: -0.5032959338602494}
      inter_leg: {phi_t_st: 0.02849331360013567, phi_il: 0.07418937411986208, phi_k_st: 0.026375605072076296, phi_k_sw: -0.13363701940750666, phi_a_st: 0.1521207366239209, dphi_il: -0.255156387210489, bias: 0.5267873610737284}
      stance_knee: {phi_k_st: -0.08746848212580874, dphi_k_st: 0.20408600770910193, bias: 0.08149320706793328}
      swing_knee: {phi_k_sw: 0.1549144163566687, dphi_k_sw: 0.04520974162885436, bias: -0.1804973183027952}
      stance_ankle: {phi_b: -0.06162731092891316, phi_k_st: -0.0009159427263055672, phi_a_st: 0.1674522177352672, phi_a_sw: 0.10758722541111208, dphi_t_st: -0.006911470886803864, dphi_il: 0.01049270988298009, dphi_k_st: -0.08978171942915414, dphi_a_st: 0.019955746228411682, dphi_a_sw: 0.0024205191055701944, bias: -0.57099885380437}
      swing_ankle: {phi_a_sw: -0.009575182057299873, dphi_a_sw: -0.12713659499828447, bias: 0.09791583985364781}
      hip_adduction: {phi_a_st: 0.16734151496410996, dphi_a_st: -0.044234345830040114, phi_roll: 0.042693721315916616, phi_yaw: -0.12467984790597433, phi_add: 0.17568875490219832, dphi_roll: 0.2193414281051167, dphi_yaw: 0.08766881410123387, dphi_add: -0.09177725039706633, bias: 0.16587004370513458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8900571914775731, inter_leg: 0.9371316745196675, stance_knee: 0.9835386622306618, swing_knee: 0.84675744819852, stance_ankle: 1.066521779592477, swing_ankle: 1.029850952800416, hip_adduction: 0.8840958879122034}
    pd_gains:
      upper_body: {kp: 36.93200282655264, kd: 1.0956082615352243}
      inter_leg: {kp: 28.107291195681487, kd: 0.26103555752744073}
      stance_knee: {kp: 39.566889702663744, kd: 1.2392140726029046}
      swing_knee: {kp: 2.774406967489103, kd: 0.057474974017173545}
      stance_ankle: {kp: 34.544889093259506, kd: 0.3841801693535581}
      swing_ankle: {kp: 6.839870590888135, kd: 0.37351462818442815}
      hip_adduction: {kp: 15.364940986446566, kd: 1.0606720647353207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050318230416936796, phi_a_st: -0.40443616637545826, dphi_b: -0.04484476227752018, dphi_k_st: 0.08539966973446489, dphi_k_sw: 0.020331633055916735, dphi_a_st: 0.09459512762213187, bias: -0.5186086914367551}
      inter_leg: {phi_t_st: 0.07216225567426701, phi_il: 0.07757522419417252, phi_k_st: 0.014578946269718458, phi_k_sw: -0.14889518197736223, phi_a_st: 0.1362654107655319, dphi_il: -0.2759546231141762, bias: 0.5515740576515097}
      stance_knee: {phi_k_st: -0.08500984958186647, dphi_k_st: 0.2286534471910959, bias: 0.0888337259301734}
      swing_knee: {phi_k_sw: 0.15614082100783902, dphi_k_sw: 0.03618239485935221, bias: -0.18326953364703463}
      stance_ankle: {phi_b: -0.07580449275369829, phi_k_st: 0.013472344263609763, phi_a_st: 0.13993006615783757, phi_a_sw: 0.12325747112767671, dphi_t_st: 0.026590153227622426, dphi_il: 0.003866889253767462, dphi_k_st: -0.12340162610359257, dphi_a_st: 0.029055145546710917, dphi_a_sw: 0.014007983282496087, bias: -0.5833247610698457}
      swing_ankle: {phi_a_sw: 0.00285814880100139, dphi_a_sw: -0.15426288785717715, bias: 0.07893531441972806}
      hip_adduction: {phi_a_st: 0.12254680004246565, dphi_a_st: -0.06129847312481903, phi_roll: 0.03807983136301463, phi_yaw: -0.08595353223143588, phi_add: 0.18728945446460235, dphi_roll: 0.24869029778615545, dphi_yaw: 0.03505388019562711, dphi_add: -0.11656714022992731, bias: 0.15255792316324554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.887081274114469, inter_leg: 0.9854956693926932, stance_knee: 1.0042675135943295, swing_knee: 0.8131014578183536, stance_ankle: 1.1189207527631853, swing_ankle: 1.0372618929103303, hip_adduction: 0.8699025321331518}
    pd_gains:
      upper_body: {kp: 36.926581941293364, kd: 1.0968744634364938}
      inter_leg: {kp: 28.133071010593692, kd: 0.2483971164638755}
      stance_knee: {kp: 39.56685229922082, kd: 1.2471795808357582}
      swing_knee: {kp: 2.7685527774283845, kd: 0.06785576753414749}
      stance_ankle: {kp: 34.51650882266258, kd: 0.37414006222680335}
      swing_ankle: {kp: 6.840162049987115, kd: 0.4113601987918405}
      hip_adduction: {kp: 15.425422272967422, kd: 1.0488493700081363}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05486568953035007, phi_a_st: -0.4190049785996434, dphi_b: -0.03636481270292427, dphi_k_st: 0.12158219634659372, dphi_k_sw: 0.0060078093725612555, dphi_a_st: 0.10560975135956051, bias: -0.5015262906415585}
      inter_leg: {phi_t_st: 0.0535741648799852, phi_il: 0.0831484076539093, phi_k_st: 0.03006182677946889, phi_k_sw: -0.10996169706110794, phi_a_st: 0.13044779004030554, dphi_il: -0.267843523349557, bias: 0.5247680736127937}
      stance_knee: {phi_k_st: -0.09504873116486125, dphi_k_st: 0.22576024332231737, bias: 0.06754231483320397}
      swing_knee: {phi_k_sw: 0.17038087838676635, dphi_k_sw: 0.05230498684059021, bias: -0.2013384882299823}
      stance_ankle: {phi_b: -0.06674089892453734, phi_k_st: 0.004617031246744847, phi_a_st: 0.15871622344568412, phi_a_sw: 0.11721160388257836, dphi_t_st: 0.004666269788735765, dphi_il: 0.01614997475993231, dphi_k_st: -0.09945742469026574, dphi_a_st: 0.0010313449533039445, dphi_a_sw: 0.015030007130867738, bias: -0.5719320825758447}
      swing_ankle: {phi_a_sw: 0.024490335550275383, dphi_a_sw: -0.09229764081436688, bias: 0.08059259326763005}
      hip_adduction: {phi_a_st: 0.14785552255306467, dphi_a_st: -0.06574675001461618, phi_roll: 0.04579246331266087, phi_yaw: -0.10381789345755066, phi_add: 0.17641197865210256, dphi_roll: 0.27250844484335673, dphi_yaw: 0.08442550575796931, dphi_add: -0.09940036743408154, bias: 0.16687705395839886}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8938348047717769, inter_leg: 0.9761383796766909, stance_knee: 0.9854810470844746, swing_knee: 0.8461044375611022, stance_ankle: 1.066028133809358, swing_ankle: 1.0220539116674667, hip_adduction: 0.8841961669014738}
    pd_gains:
      upper_body: {kp: 36.92393669784844, kd: 1.100438011972054}
      inter_leg: {kp: 28.107605638949373, kd: 0.2753812173590642}
      stance_knee: {kp: 39.572404983919, kd: 1.2518968291324084}
      swing_knee: {kp: 2.8051993389200183, kd: 0.05446233346933109}
      stance_ankle: {kp: 34.542059174911, kd: 0.36901177749858505}
      swing_ankle: {kp: 6.835097015542514, kd: 0.3968680097542614}
      hip_adduction: {kp: 15.38001369671952, kd: 1.050072822548476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0592901084760408, phi_a_st: -0.41675041723610246, dphi_b: -0.047575567279399836, dphi_k_st: 0.11231507322644439, dphi_k_sw: 0.010740713853076494, dphi_a_st: 0.10515253066113092, bias: -0.4979903288658724}
      inter_leg: {phi_t_st: 0.06355072998639887, phi_il: 0.09107493865592499, phi_k_st: 0.0471612070243602, phi_k_sw: -0.14760081828493948, phi_a_st: 0.1361586914760544, dphi_il: -0.285303448323773, bias: 0.5570504105460612}
      stance_knee: {phi_k_st: -0.09120646075310672, dphi_k_st: 0.1664134410897486, bias: 0.08480466696481673}
      swing_knee: {phi_k_sw: 0.17631883300816809, dphi_k_sw: 0.05476365039885482, bias: -0.1838336034929216}
      stance_ankle: {phi_b: -0.06863792191867704, phi_k_st: 0.004867009537513952, phi_a_st: 0.15737564383397978, phi_a_sw: 0.1210353986049891, dphi_t_st: -0.0050855977827884025, dphi_il: 0.006353522225638035, dphi_k_st: -0.08880585893914739, dphi_a_st: 0.014255427677890764, dphi_a_sw: -0.00440595521995378, bias: -0.5806972902374798}
      swing_ankle: {phi_a_sw: 0.014190141968794407, dphi_a_sw: -0.14451263654508056, bias: 0.07620075428052378}
      hip_adduction: {phi_a_st: 0.1511297526544307, dphi_a_st: -0.05765876800157837, phi_roll: 0.04683104605624536, phi_yaw: -0.12150755939389755, phi_add: 0.14637742045435856, dphi_roll: 0.27961106634073046, dphi_yaw: 0.08010739005425768, dphi_add: -0.09541607878572805, bias: 0.14075103060462135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8962480727963734, inter_leg: 0.9394153712621489, stance_knee: 0.9961556865041882, swing_knee: 0.8354162409774462, stance_ankle: 1.0792342418434564, swing_ankle: 1.0399009172348985, hip_adduction: 0.8836830989610542}
    pd_gains:
      upper_body: {kp: 36.93443269910552, kd: 1.1025491146934265}
      inter_leg: {kp: 28.098800037162707, kd: 0.26082417738296465}
      stance_knee: {kp: 39.523026618979, kd: 1.2385368297497523}
      swing_knee: {kp: 2.780402927330951, kd: 0.07104610723692249}
      stance_ankle: {kp: 34.544198628322704, kd: 0.37799779628470254}
      swing_ankle: {kp: 6.839814404755574, kd: 0.4065168925003097}
      hip_adduction: {kp: 15.397243332774377, kd: 1.0556727171802618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06069978276233824, phi_a_st: -0.4271992878730815, dphi_b: -0.0348287549982551, dphi_k_st: 0.08711584570454331, dphi_k_sw: 0.022843205086164775, dphi_a_st: 0.0876650187450546, bias: -0.49780325382367907}
      inter_leg: {phi_t_st: 0.05393674685772004, phi_il: 0.038530481009295375, phi_k_st: 0.04216461101082388, phi_k_sw: -0.13902007112988668, phi_a_st: 0.1435957036231164, dphi_il: -0.285507047717072, bias: 0.5202218706092387}
      stance_knee: {phi_k_st: -0.09857535375245124, dphi_k_st: 0.1851952983357204, bias: 0.10179834929176154}
      swing_knee: {phi_k_sw: 0.14758336255020646, dphi_k_sw: 0.04490786833811511, bias: -0.1874433660756768}
      stance_ankle: {phi_b: -0.06672007118282779, phi_k_st: -0.01163962562337753, phi_a_st: 0.15299187785714036, phi_a_sw: 0.11106915409252321, dphi_t_st: 0.004560435955975425, dphi_il: -0.009782052576697751, dphi_k_st: -0.10744469519183081, dphi_a_st: 0.007728514788497243, dphi_a_sw: 0.030981148445102295, bias: -0.5590595749491071}
      swing_ankle: {phi_a_sw: 0.09098754282014503, dphi_a_sw: -0.10601207191100058, bias: 0.10410387909417831}
      hip_adduction: {phi_a_st: 0.14715705506777377, dphi_a_st: -0.07339656236127418, phi_roll: 0.03545807278651177, phi_yaw: -0.09521754908713478, phi_add: 0.17988349784100438, dphi_roll: 0.23266529583449536, dphi_yaw: 0.0625627653212032, dphi_add: -0.09442673267306248, bias: 0.14669006015271943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9043903132186134, inter_leg: 0.9552421206518652, stance_knee: 0.9908520776078548, swing_knee: 0.8115489051708312, stance_ankle: 1.0838120747715108, swing_ankle: 1.0321482058817728, hip_adduction: 0.9026192880376774}
    pd_gains:
      upper_body: {kp: 36.915667015647216, kd: 1.091949413126643}
      inter_leg: {kp: 28.09865912109366, kd: 0.2790759594868167}
      stance_knee: {kp: 39.59347090704535, kd: 1.340073518404648}
      swing_knee: {kp: 2.7793084354063757, kd: 0.07403201755821033}
      stance_ankle: {kp: 34.47645221853377, kd: 0.37176973552592935}
      swing_ankle: {kp: 6.832690704584691, kd: 0.3788927258766764}
      hip_adduction: {kp: 15.445832279349466, kd: 1.0432435442264314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05565957093205762, phi_a_st: -0.42761829937055834, dphi_b: -0.04008876147636852, dphi_k_st: 0.10774428941157953, dphi_k_sw: 0.02482572772260817, dphi_a_st: 0.11237550353105723, bias: -0.4973896920828355}
      inter_leg: {phi_t_st: 0.059566154345221, phi_il: 0.029107281831429285, phi_k_st: 0.04253656044587241, phi_k_sw: -0.144270971865044, phi_a_st: 0.13083914465007954, dphi_il: -0.29021305190597857, bias: 0.5251128545140067}
      stance_knee: {phi_k_st: -0.09956082715104579, dphi_k_st: 0.18419203148106636, bias: 0.07880045442548733}
      swing_knee: {phi_k_sw: 0.18207978732235222, dphi_k_sw: 0.03956598269556509, bias: -0.18384372441704785}
      stance_ankle: {phi_b: -0.08643594450215855, phi_k_st: -0.005057563506419989, phi_a_st: 0.1508411203112142, phi_a_sw: 0.10912884324722276, dphi_t_st: 0.009648480931455152, dphi_il: -0.02285988737910995, dphi_k_st: -0.09568746663352744, dphi_a_st: 0.03759186448111929, dphi_a_sw: 0.017047918834054876, bias: -0.5850969403142806}
      swing_ankle: {phi_a_sw: 0.08745826573301813, dphi_a_sw: -0.11654658399231564, bias: 0.095493065497088}
      hip_adduction: {phi_a_st: 0.1466395690892096, dphi_a_st: -0.0623118523854928, phi_roll: 0.04956463971792002, phi_yaw: -0.08456075242375882, phi_add: 0.17727249336173717, dphi_roll: 0.2255228988185879, dphi_yaw: 0.07110999331131747, dphi_add: -0.10216235532855647, bias: 0.1449024546283985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8730730116609559, inter_leg: 0.9568895114423459, stance_knee: 0.9949203615040515, swing_knee: 0.8456075808370134, stance_ankle: 1.0704174650268141, swing_ankle: 1.033652785994054, hip_adduction: 0.8766036000021864}
    pd_gains:
      upper_body: {kp: 36.94130736378695, kd: 1.1056976522461168}
      inter_leg: {kp: 28.10349254501715, kd: 0.26250672175388456}
      stance_knee: {kp: 39.55925737522643, kd: 1.2751036520836212}
      swing_knee: {kp: 2.770551094374925, kd: 0.06035283502007419}
      stance_ankle: {kp: 34.54718861311863, kd: 0.36613755997604097}
      swing_ankle: {kp: 6.832063137438914, kd: 0.3926156143501207}
      hip_adduction: {kp: 15.373868201334094, kd: 1.0528155856102632}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059472666287739936, phi_a_st: -0.4207765852123385, dphi_b: -0.035866513996615036, dphi_k_st: 0.09161651507647271, dphi_k_sw: 0.022638467469617715, dphi_a_st: 0.08612588349635046, bias: -0.49603559119469703}
      inter_leg: {phi_t_st: 0.0673368118421044, phi_il: 0.07177534742868587, phi_k_st: 0.018773415320626555, phi_k_sw: -0.1274613848417929, phi_a_st: 0.1430990424414529, dphi_il: -0.2771152946242154, bias: 0.5280941560283282}
      stance_knee: {phi_k_st: -0.08104153734872713, dphi_k_st: 0.2017528957660701, bias: 0.09340138835326928}
      swing_knee: {phi_k_sw: 0.1519671057844702, dphi_k_sw: 0.032513307369299665, bias: -0.189403559111044}
      stance_ankle: {phi_b: -0.06627533089014934, phi_k_st: -0.013773686626050975, phi_a_st: 0.14655874621702702, phi_a_sw: 0.11904297327105906, dphi_t_st: 0.024440553498287405, dphi_il: -0.02681741361526046, dphi_k_st: -0.026421138671893045, dphi_a_st: 0.004694846241544487, dphi_a_sw: 0.005449391966219194, bias: -0.5620553465969359}
      swing_ankle: {phi_a_sw: 0.015775847198674097, dphi_a_sw: -0.12845064211329393, bias: 0.09083809367535418}
      hip_adduction: {phi_a_st: 0.1731755783817669, dphi_a_st: -0.04327294544506625, phi_roll: 0.05465984556523502, phi_yaw: -0.09563803133901298, phi_add: 0.18067308372826846, dphi_roll: 0.23847590369255442, dphi_yaw: 0.0773340399355231, dphi_add: -0.12869357377557053, bias: 0.1645596336545487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8972915050516275, inter_leg: 0.9588874185367374, stance_knee: 1.0097467257444455, swing_knee: 0.8392871656355491, stance_ankle: 1.0873382231008304, swing_ankle: 1.0126107523024028, hip_adduction: 0.8938474165624436}
    pd_gains:
      upper_body: {kp: 36.93562676559776, kd: 1.0883015122554174}
      inter_leg: {kp: 28.12309922734461, kd: 0.26228567339639486}
      stance_knee: {kp: 39.561483083336825, kd: 1.2528707660254577}
      swing_knee: {kp: 2.7828146400784606, kd: 0.0619153814341469}
      stance_ankle: {kp: 34.5310132168951, kd: 0.37888347317738086}
      swing_ankle: {kp: 6.8375125586058045, kd: 0.3991388315319173}
      hip_adduction: {kp: 15.382683746043188, kd: 1.0688970810303169}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056315982965014166, phi_a_st: -0.4082187466820942, dphi_b: -0.03633853712313032, dphi_k_st: 0.11842446280479076, dphi_k_sw: 0.023068007719778502, dphi_a_st: 0.09706951779292737, bias: -0.48126126440907196}
      inter_leg: {phi_t_st: 0.06248530772098671, phi_il: 0.09078928778915354, phi_k_st: 0.04312736853495303, phi_k_sw: -0.16331579261340973, phi_a_st: 0.14139233801809645, dphi_il: -0.2848411501061985, bias: 0.5344969916569097}
      stance_knee: {phi_k_st: -0.08520167895040984, dphi_k_st: 0.2294976741051405, bias: 0.0884973062254464}
      swing_knee: {phi_k_sw: 0.16254940429499687, dphi_k_sw: 0.04164263483685116, bias: -0.2065246993291901}
      stance_ankle: {phi_b: -0.08091622293691397, phi_k_st: -0.020543031171819867, phi_a_st: 0.1612716456353147, phi_a_sw: 0.14327248559774236, dphi_t_st: 0.018607100161960096, dphi_il: -0.00026315552009429114, dphi_k_st: -0.09074980577279561, dphi_a_st: 0.011151468865797638, dphi_a_sw: 0.012015339151847656, bias: -0.5880222708444247}
      swing_ankle: {phi_a_sw: 0.09964563162252904, dphi_a_sw: -0.1635945344687507, bias: 0.05715648295343789}
      hip_adduction: {phi_a_st: 0.12544691296464427, dphi_a_st: -0.07078804538099824, phi_roll: 0.03416804388424983, phi_yaw: -0.11225251125249822, phi_add: 0.16954679583268173, dphi_roll: 0.2574477712989275, dphi_yaw: 0.04269885820199541, dphi_add: -0.1309343334854091, bias: 0.15318771089421326}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9094139331508416, inter_leg: 0.939898193858613, stance_knee: 0.9901468041490865, swing_knee: 0.8201891250888506, stance_ankle: 1.0727396154589106, swing_ankle: 1.043710517809804, hip_adduction: 0.8877519820153227}
    pd_gains:
      upper_body: {kp: 36.935374602214026, kd: 1.0914277231981881}
      inter_leg: {kp: 28.104123191603016, kd: 0.2679596395806154}
      stance_knee: {kp: 39.56199161890294, kd: 1.3464633452883317}
      swing_knee: {kp: 2.7724043520376704, kd: 0.07013788010780606}
      stance_ankle: {kp: 34.546284634442394, kd: 0.36861591247388104}
      swing_ankle: {kp: 6.8664504714173455, kd: 0.398202788773055}
      hip_adduction: {kp: 15.43085654852172, kd: 1.055421360858342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05792891951346209, phi_a_st: -0.404254356627458, dphi_b: -0.04358070431545869, dphi_k_st: 0.09046102260837192, dphi_k_sw: 0.021372928940530708, dphi_a_st: 0.09137013583428252, bias: -0.5000613475938103}
      inter_leg: {phi_t_st: 0.012004482964914978, phi_il: 0.07780954382309818, phi_k_st: 0.025367939102556216, phi_k_sw: -0.11238016748513589, phi_a_st: 0.1270170801238767, dphi_il: -0.2637685025141424, bias: 0.5630899260050148}
      stance_knee: {phi_k_st: -0.07504183503811691, dphi_k_st: 0.23097968899696375, bias: 0.0720290428712026}
      swing_knee: {phi_k_sw: 0.15437783785401266, dphi_k_sw: 0.06301264718217392, bias: -0.19485898296537796}
      stance_ankle: {phi_b: -0.06789502502869851, phi_k_st: 0.0005737768600186863, phi_a_st: 0.14387252443975013, phi_a_sw: 0.11984722856221845, dphi_t_st: 0.024386584139967984, dphi_il: 0.0011028657391934887, dphi_k_st: -0.11755718347900604, dphi_a_st: 0.010655148778020932, dphi_a_sw: 0.0056897480048755415, bias: -0.5650788149989624}
      swing_ankle: {phi_a_sw: 0.08643009271869828, dphi_a_sw: -0.11984809621407706, bias: 0.05169031197102323}
      hip_adduction: {phi_a_st: 0.15027668486048204, dphi_a_st: -0.06021817085721538, phi_roll: 0.05265065294872426, phi_yaw: -0.0901599504472193, phi_add: 0.17604696936434144, dphi_roll: 0.2512749394587694, dphi_yaw: 0.06951579437242596, dphi_add: -0.09864218404485724, bias: 0.1646263512252345}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168120029995035, inter_leg: 0.9405877740112806, stance_knee: 0.9839939657497737, swing_knee: 0.8306172772169854, stance_ankle: 1.083820086683425, swing_ankle: 1.0485752837961915, hip_adduction: 0.8849895963903137}
    pd_gains:
      upper_body: {kp: 36.93115092587372, kd: 1.098724666884894}
      inter_leg: {kp: 28.125310334364684, kd: 0.268180156226802}
      stance_knee: {kp: 39.56467261814452, kd: 1.2562543516860074}
      swing_knee: {kp: 2.811470767841641, kd: 0.04118881250229779}
      stance_ankle: {kp: 34.54403454719636, kd: 0.3722334898903734}
      swing_ankle: {kp: 6.838023880353888, kd: 0.4028996757079374}
      hip_adduction: {kp: 15.388047921342663, kd: 1.0580357435612395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05945783108585092, phi_a_st: -0.41155757025916845, dphi_b: -0.04550172494631265, dphi_k_st: 0.08926248724433922, dphi_k_sw: 0.021463698285196144, dphi_a_st: 0.09077119907107686, bias: -0.4919902752820352}
      inter_leg: {phi_t_st: 0.06278734762271052, phi_il: 0.039895249092863544, phi_k_st: 0.0430510276106444, phi_k_sw: -0.16151306796194645, phi_a_st: 0.14591183489979753, dphi_il: -0.28511876439254297, bias: 0.5360879690196589}
      stance_knee: {phi_k_st: -0.10117312253073502, dphi_k_st: 0.18133256648346568, bias: 0.09219442298465652}
      swing_knee: {phi_k_sw: 0.17288828525241023, dphi_k_sw: 0.046775240599587174, bias: -0.1795311272541022}
      stance_ankle: {phi_b: -0.0829200451932078, phi_k_st: -0.01608120099534828, phi_a_st: 0.16881172256001156, phi_a_sw: 0.11980004483319623, dphi_t_st: 0.002598561612511255, dphi_il: -0.007356889386284218, dphi_k_st: -0.11427943317595417, dphi_a_st: 0.006495932505605926, dphi_a_sw: 0.012762548408675016, bias: -0.5568771857624318}
      swing_ankle: {phi_a_sw: 0.10035613259171047, dphi_a_sw: -0.11713807416689283, bias: 0.053620050457853605}
      hip_adduction: {phi_a_st: 0.15313973761875554, dphi_a_st: -0.07434230414231986, phi_roll: 0.041142215340248686, phi_yaw: -0.1169652251084873, phi_add: 0.18424860498934462, dphi_roll: 0.24981060097324104, dphi_yaw: 0.06745121421047393, dphi_add: -0.13277527050902668, bias: 0.1544407787164572}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8984697255957135, inter_leg: 0.9434854538067883, stance_knee: 0.9935589563690274, swing_knee: 0.8376990028167329, stance_ankle: 1.0730298549288022, swing_ankle: 1.0344945541257982, hip_adduction: 0.8877515747100837}
    pd_gains:
      upper_body: {kp: 36.92705922321632, kd: 1.0947829709964472}
      inter_leg: {kp: 28.096639443901076, kd: 0.26582660084989995}
      stance_knee: {kp: 39.5548193168568, kd: 1.2445526009023546}
      swing_knee: {kp: 2.770656659934395, kd: 0.05824224438195956}
      stance_ankle: {kp: 34.53787441190496, kd: 0.3792246823702949}
      swing_ankle: {kp: 6.830256001744619, kd: 0.36652398342595144}
      hip_adduction: {kp: 15.371574597630069, kd: 1.0582533694312872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05905511613788195, phi_a_st: -0.405074767553779, dphi_b: -0.03540005045226734, dphi_k_st: 0.09134509303125816, dphi_k_sw: 0.02597173798906957, dphi_a_st: 0.09249201703352744, bias: -0.5084009073683803}
      inter_leg: {phi_t_st: 0.061017548401248504, phi_il: 0.06784478451012453, phi_k_st: 0.018380801918448562, phi_k_sw: -0.15880796189946844, phi_a_st: 0.12976898175304866, dphi_il: -0.2926386957973421, bias: 0.5539796442621386}
      stance_knee: {phi_k_st: -0.07800930213883046, dphi_k_st: 0.24792674050306948, bias: 0.08632714551843919}
      swing_knee: {phi_k_sw: 0.15330766244325864, dphi_k_sw: 0.042565222949609495, bias: -0.18639874447949684}
      stance_ankle: {phi_b: -0.0691122608776877, phi_k_st: 0.008100988905501894, phi_a_st: 0.14267089310339462, phi_a_sw: 0.11778764077712246, dphi_t_st: 0.025484139201944363, dphi_il: 0.010391143359960445, dphi_k_st: -0.12093234497266181, dphi_a_st: 0.011544545302172166, dphi_a_sw: 0.013086097914534675, bias: -0.578794346057418}
      swing_ankle: {phi_a_sw: 0.01910188077000289, dphi_a_sw: -0.15083922892542848, bias: 0.06791096421931098}
      hip_adduction: {phi_a_st: 0.11969179659348161, dphi_a_st: -0.06047717771676957, phi_roll: 0.03815742593636377, phi_yaw: -0.09613073919828052, phi_add: 0.18894828125948734, dphi_roll: 0.2487019965688843, dphi_yaw: 0.03487361756699379, dphi_add: -0.12414168812715597, bias: 0.165234960482479}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8941637386171016, inter_leg: 0.9309879496930055, stance_knee: 0.9876442877926414, swing_knee: 0.8289448430024389, stance_ankle: 1.0665321009947402, swing_ankle: 1.0305476050646687, hip_adduction: 0.887150533938276}
    pd_gains:
      upper_body: {kp: 36.93050508848259, kd: 1.0980047467494627}
      inter_leg: {kp: 28.10122605111994, kd: 0.27531414368785617}
      stance_knee: {kp: 39.565731958296396, kd: 1.236035535682252}
      swing_knee: {kp: 2.7696523955981993, kd: 0.06007339184945895}
      stance_ankle: {kp: 34.538786875649166, kd: 0.3837818177290085}
      swing_ankle: {kp: 6.840928803124195, kd: 0.36426226074407125}
      hip_adduction: {kp: 15.360463514996631, kd: 1.0725373991388725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05297280059792811, phi_a_st: -0.40827445556570297, dphi_b: -0.043383810365356386, dphi_k_st: 0.09351177525378135, dphi_k_sw: 0.02545526213187803, dphi_a_st: 0.09244057028515462, bias: -0.5052831865587697}
      inter_leg: {phi_t_st: 0.06974780991596438, phi_il: 0.06474590685415146, phi_k_st: 0.009160256201194648, phi_k_sw: -0.14980124563256375, phi_a_st: 0.1467302120818617, dphi_il: -0.28699277107080945, bias: 0.5600648475315272}
      stance_knee: {phi_k_st: -0.07496518480089832, dphi_k_st: 0.24097042818656061, bias: 0.08988797271674837}
      swing_knee: {phi_k_sw: 0.15109239441840938, dphi_k_sw: 0.042264063748067106, bias: -0.18529541133533053}
      stance_ankle: {phi_b: -0.09308953166374827, phi_k_st: -0.000675071815490846, phi_a_st: 0.15682668808611797, phi_a_sw: 0.11871220304922821, dphi_t_st: 0.021095847040445915, dphi_il: -0.0021585827663491066, dphi_k_st: -0.11184801655667105, dphi_a_st: 0.028909425268428664, dphi_a_sw: 0.016607149754232692, bias: -0.588436174805584}
      swing_ankle: {phi_a_sw: 0.015127493173676556, dphi_a_sw: -0.15174464025336412, bias: 0.07911630563578861}
      hip_adduction: {phi_a_st: 0.12589662167340304, dphi_a_st: -0.06539876855805504, phi_roll: 0.03013999042862018, phi_yaw: -0.08702099743773792, phi_add: 0.1864590320638039, dphi_roll: 0.2426941436478899, dphi_yaw: 0.0460321027116192, dphi_add: -0.10688601470178072, bias: 0.15804182357312235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8834081387944783, inter_leg: 0.9186364788470694, stance_knee: 0.9713933780582679, swing_knee: 0.8480701063627729, stance_ankle: 1.081722912442548, swing_ankle: 1.022390177622594, hip_adduction: 0.8890882628492744}
    pd_gains:
      upper_body: {kp: 36.91931641187307, kd: 1.0890328551510886}
      inter_leg: {kp: 28.10657678787094, kd: 0.2805575045322883}
      stance_knee: {kp: 39.56088852346992, kd: 1.2763414729374685}
      swing_knee: {kp: 2.806658590769463, kd: 0.06357406816191524}
      stance_ankle: {kp: 34.517966119836565, kd: 0.37025663792596214}
      swing_ankle: {kp: 6.839594252819952, kd: 0.3666246345968349}
      hip_adduction: {kp: 15.383391502539952, kd: 1.0587789927078317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042532229569188076, phi_a_st: -0.4136956226068108, dphi_b: -0.046924085872047626, dphi_k_st: 0.12332180607303525, dphi_k_sw: 0.015616761013534059, dphi_a_st: 0.09837842249514434, bias: -0.5082264668745736}
      inter_leg: {phi_t_st: 0.06476635972544897, phi_il: 0.08573313615698028, phi_k_st: 0.03519835896669773, phi_k_sw: -0.1414867740816089, phi_a_st: 0.12852182476233034, dphi_il: -0.2805449697790526, bias: 0.5630470295554137}
      stance_knee: {phi_k_st: -0.0803947870516004, dphi_k_st: 0.18014787717456973, bias: 0.08948984689420111}
      swing_knee: {phi_k_sw: 0.187612418316133, dphi_k_sw: 0.03540141876681484, bias: -0.21473810993962036}
      stance_ankle: {phi_b: -0.06548231268036825, phi_k_st: 0.011466598461953064, phi_a_st: 0.13609465044747937, phi_a_sw: 0.13444996808321438, dphi_t_st: 0.02464461721277576, dphi_il: -0.006300517784732038, dphi_k_st: -0.08731805589503365, dphi_a_st: 0.0141471458374653, dphi_a_sw: 0.0328725072861516, bias: -0.5730305602018668}
      swing_ankle: {phi_a_sw: 0.005332433027454304, dphi_a_sw: -0.164096849332803, bias: 0.07862619974057665}
      hip_adduction: {phi_a_st: 0.11178580750293114, dphi_a_st: -0.0648572939454903, phi_roll: 0.038886604648908585, phi_yaw: -0.12310282910052353, phi_add: 0.14140960557629492, dphi_roll: 0.24183755598924403, dphi_yaw: 0.04951044792907277, dphi_add: -0.11713729731387672, bias: 0.15212380001663445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986092775055149, inter_leg: 0.9653836761797157, stance_knee: 0.9808730551067557, swing_knee: 0.8078375368144505, stance_ankle: 1.0667086369394883, swing_ankle: 1.0389081685200956, hip_adduction: 0.852949231266116}
    pd_gains:
      upper_body: {kp: 36.91885731722873, kd: 1.0827032836727077}
      inter_leg: {kp: 28.11804883315466, kd: 0.26163879030615017}
      stance_knee: {kp: 39.57538101477767, kd: 1.267204358389459}
      swing_knee: {kp: 2.7844643534942506, kd: 0.06305614806560145}
      stance_ankle: {kp: 34.478648193950534, kd: 0.37656973761459506}
      swing_ankle: {kp: 6.869691032200447, kd: 0.39607280928839705}
      hip_adduction: {kp: 15.412188812365583, kd: 1.0566256162331225}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06812067909380594, phi_a_st: -0.4022107290740364, dphi_b: -0.04765906117132503, dphi_k_st: 0.11760817754772555, dphi_k_sw: 0.009494912342352717, dphi_a_st: 0.1008927101371542, bias: -0.49411922022800886}
      inter_leg: {phi_t_st: 0.0014389904128621622, phi_il: 0.05987993571173908, phi_k_st: 0.01670531157007991, phi_k_sw: -0.11305502896907406, phi_a_st: 0.1218772494836543, dphi_il: -0.2686901497511068, bias: 0.5296950959725117}
      stance_knee: {phi_k_st: -0.10080851711478257, dphi_k_st: 0.2449813166533493, bias: 0.06869904561166748}
      swing_knee: {phi_k_sw: 0.13366474217133004, dphi_k_sw: 0.06679619868518133, bias: -0.19561419833827107}
      stance_ankle: {phi_b: -0.05971982071893169, phi_k_st: -0.02207181553430066, phi_a_st: 0.16924132069434955, phi_a_sw: 0.1194741874403463, dphi_t_st: 0.01378285180320099, dphi_il: -0.011241208448813296, dphi_k_st: -0.08467249154515673, dphi_a_st: 0.01863907997354551, dphi_a_sw: 0.0101858462575729, bias: -0.5644957532194875}
      swing_ankle: {phi_a_sw: 0.003315523868546284, dphi_a_sw: -0.1306452834090789, bias: 0.05803251833880788}
      hip_adduction: {phi_a_st: 0.16986098240616104, dphi_a_st: -0.06895303917418778, phi_roll: 0.049685158542295424, phi_yaw: -0.10907150971340425, phi_add: 0.17549842558723036, dphi_roll: 0.26091183462417794, dphi_yaw: 0.07806677619368503, dphi_add: -0.13644280212152907, bias: 0.14420514143078905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8918540743363623, inter_leg: 0.9202649109787903, stance_knee: 1.0037007720432864, swing_knee: 0.8361193775057372, stance_ankle: 1.0814323417284097, swing_ankle: 1.034952389906189, hip_adduction: 0.8903886562635794}
    pd_gains:
      upper_body: {kp: 36.93942085333283, kd: 1.089170147362513}
      inter_leg: {kp: 28.12851140262832, kd: 0.26443162914550006}
      stance_knee: {kp: 39.56371874740164, kd: 1.2668443568928454}
      swing_knee: {kp: 2.776500704537434, kd: 0.07190454875940522}
      stance_ankle: {kp: 34.534053174083276, kd: 0.3838156732338702}
      swing_ankle: {kp: 6.840280743897813, kd: 0.36765406878787715}
      hip_adduction: {kp: 15.364422389038479, kd: 1.0631694462112653}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04485634438736132, phi_a_st: -0.3993944835722075, dphi_b: -0.038969110141216304, dphi_k_st: 0.11658818204929573, dphi_k_sw: 0.012142490781030848, dphi_a_st: 0.10285668889949381, bias: -0.503035479642342}
      inter_leg: {phi_t_st: 0.06525441213651442, phi_il: 0.06632353061804873, phi_k_st: 0.02836524752387414, phi_k_sw: -0.1434555804915046, phi_a_st: 0.13605842504931134, dphi_il: -0.28674437064554587, bias: 0.5536138914297093}
      stance_knee: {phi_k_st: -0.07129523159361649, dphi_k_st: 0.2345055786404098, bias: 0.08361401360006263}
      swing_knee: {phi_k_sw: 0.17371551439027325, dphi_k_sw: 0.04190650675806575, bias: -0.20211608813944734}
      stance_ankle: {phi_b: -0.07980162297823895, phi_k_st: 0.015313422446117013, phi_a_st: 0.1342956329231246, phi_a_sw: 0.14230645731663477, dphi_t_st: 0.019784487835112236, dphi_il: 0.003069501978725942, dphi_k_st: -0.10417033491275066, dphi_a_st: 0.018928331974939185, dphi_a_sw: 0.025551034082596992, bias: -0.5841191945980423}
      swing_ankle: {phi_a_sw: 0.017998831453603193, dphi_a_sw: -0.16545543807141594, bias: 0.07341936200481142}
      hip_adduction: {phi_a_st: 0.12481291396356968, dphi_a_st: -0.06306422745842363, phi_roll: 0.03622849273781537, phi_yaw: -0.10315499309732351, phi_add: 0.1951872798947357, dphi_roll: 0.2579676180979787, dphi_yaw: 0.04489837341598397, dphi_add: -0.11703654948789313, bias: 0.15858153659106394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8779123631273078, inter_leg: 0.937010683982575, stance_knee: 1.0094683763198666, swing_knee: 0.8192008392020831, stance_ankle: 1.0637438773310588, swing_ankle: 1.0341925269311214, hip_adduction: 0.8653319119539822}
    pd_gains:
      upper_body: {kp: 36.91670692707247, kd: 1.1006542035569018}
      inter_leg: {kp: 28.09628373851236, kd: 0.28155791065566915}
      stance_knee: {kp: 39.56413151684074, kd: 1.3474378639493119}
      swing_knee: {kp: 2.7645443240652665, kd: 0.06703402335909568}
      stance_ankle: {kp: 34.52196968155016, kd: 0.3833216967096803}
      swing_ankle: {kp: 6.841487679347647, kd: 0.40866738328257235}
      hip_adduction: {kp: 15.363635797593862, kd: 1.0548093079649894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05609175893002092, phi_a_st: -0.4116858524063758, dphi_b: -0.05288202559795662, dphi_k_st: 0.12112261647832154, dphi_k_sw: 0.011333507290378249, dphi_a_st: 0.08303096395821656, bias: -0.48623825529395864}
      inter_leg: {phi_t_st: 0.06296822028568912, phi_il: 0.08066525719383659, phi_k_st: 0.03168108993451354, phi_k_sw: -0.15230985943518544, phi_a_st: 0.15403211678301978, dphi_il: -0.2675530265110776, bias: 0.5380251734276675}
      stance_knee: {phi_k_st: -0.0883410467743981, dphi_k_st: 0.18831965232992973, bias: 0.07384945917438719}
      swing_knee: {phi_k_sw: 0.14921679193755813, dphi_k_sw: 0.05345368381412295, bias: -0.18013853933216306}
      stance_ankle: {phi_b: -0.0788540427992, phi_k_st: -0.008528460270221003, phi_a_st: 0.1599013713135564, phi_a_sw: 0.12035711242134335, dphi_t_st: 0.027367515067462638, dphi_il: 0.006066356256465299, dphi_k_st: -0.10841824624736444, dphi_a_st: -0.02633495723989201, dphi_a_sw: 0.021098024483881535, bias: -0.5834417503923502}
      swing_ankle: {phi_a_sw: 0.014955613913990208, dphi_a_sw: -0.11612172105818941, bias: 0.05026319133366479}
      hip_adduction: {phi_a_st: 0.20076259014479853, dphi_a_st: -0.06021299742288122, phi_roll: 0.0715016825671588, phi_yaw: -0.1148362592445021, phi_add: 0.18034433611424225, dphi_roll: 0.2833019733292249, dphi_yaw: 0.07717334569041956, dphi_add: -0.09246838522112558, bias: 0.1729710901681205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9076000311176854, inter_leg: 0.9567978599446905, stance_knee: 0.9722044198409813, swing_knee: 0.8253859413156959, stance_ankle: 1.077525059727886, swing_ankle: 1.015619127630715, hip_adduction: 0.8806924658945298}
    pd_gains:
      upper_body: {kp: 36.929309964686546, kd: 1.095701159787575}
      inter_leg: {kp: 28.119962738965544, kd: 0.26262681172895164}
      stance_knee: {kp: 39.551021341929335, kd: 1.2827103584789759}
      swing_knee: {kp: 2.7970454852781645, kd: 0.060240948199020684}
      stance_ankle: {kp: 34.52050370120246, kd: 0.37821627840246547}
      swing_ankle: {kp: 6.830830519626946, kd: 0.3635563394654036}
      hip_adduction: {kp: 15.397117446864511, kd: 1.0609843905194458}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049004633151210064, phi_a_st: -0.4179758520017964, dphi_b: -0.06547462781912691, dphi_k_st: 0.11973391161067175, dphi_k_sw: 0.03317858481986006, dphi_a_st: 0.09837436859807928, bias: -0.5015458651086275}
      inter_leg: {phi_t_st: 0.07431424086193046, phi_il: 0.07634599632805039, phi_k_st: 0.031965499184800975, phi_k_sw: -0.1424645247508366, phi_a_st: 0.13574764358098568, dphi_il: -0.27687204414081823, bias: 0.5401492397527667}
      stance_knee: {phi_k_st: -0.09963857136705721, dphi_k_st: 0.1696496764069814, bias: 0.08647681662558214}
      swing_knee: {phi_k_sw: 0.1887464901573397, dphi_k_sw: 0.03869775084056648, bias: -0.21237852373706498}
      stance_ankle: {phi_b: -0.07868866818305081, phi_k_st: -0.003610910156092502, phi_a_st: 0.14334981852473727, phi_a_sw: 0.11386544438015167, dphi_t_st: 0.0344263595149756, dphi_il: -0.004478661860893976, dphi_k_st: -0.0846820095682098, dphi_a_st: 0.022673177298620846, dphi_a_sw: 0.024208267641556754, bias: -0.5775793648772128}
      swing_ankle: {phi_a_sw: 0.01115725460068948, dphi_a_sw: -0.1228436621869928, bias: 0.04948086262106325}
      hip_adduction: {phi_a_st: 0.18534344898568994, dphi_a_st: -0.052640567271380265, phi_roll: 0.04442657748214832, phi_yaw: -0.11295986376623593, phi_add: 0.13880913513862442, dphi_roll: 0.2814949249766412, dphi_yaw: 0.046017466970904974, dphi_add: -0.12667006816260173, bias: 0.14866650351248012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9001558863219205, inter_leg: 0.9528983275221519, stance_knee: 1.013147686961652, swing_knee: 0.8040022359892929, stance_ankle: 1.0677751034126657, swing_ankle: 1.0287580437030612, hip_adduction: 0.8910948010717566}
    pd_gains:
      upper_body: {kp: 36.92591891266555, kd: 1.0973723436744016}
      inter_leg: {kp: 28.098356198278477, kd: 0.27715740089113355}
      stance_knee: {kp: 39.58020402292657, kd: 1.2753149291618837}
      swing_knee: {kp: 2.789753634599336, kd: 0.05311655918345049}
      stance_ankle: {kp: 34.53005519249073, kd: 0.37234784117352987}
      swing_ankle: {kp: 6.8295733568154375, kd: 0.3983087334412628}
      hip_adduction: {kp: 15.409387974352294, kd: 1.051698888911709}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06017336026113461, phi_a_st: -0.420720114250292, dphi_b: -0.04748872784564893, dphi_k_st: 0.12733564259747301, dphi_k_sw: 0.013463068245675154, dphi_a_st: 0.09752664618934194, bias: -0.49577158630278684}
      inter_leg: {phi_t_st: 0.034614419246834324, phi_il: 0.06528939263032929, phi_k_st: 0.048664866280646216, phi_k_sw: -0.1464052793739437, phi_a_st: 0.15199631206239306, dphi_il: -0.29691817627606326, bias: 0.5307517625225301}
      stance_knee: {phi_k_st: -0.10697583003861774, dphi_k_st: 0.1785132932458491, bias: 0.08993602381484392}
      swing_knee: {phi_k_sw: 0.13871979041540253, dphi_k_sw: 0.04237700268593253, bias: -0.19771496978078099}
      stance_ankle: {phi_b: -0.073621757253478, phi_k_st: 0.0019811066656327757, phi_a_st: 0.15757547828357069, phi_a_sw: 0.12120216602309294, dphi_t_st: -0.0021037432562459233, dphi_il: -0.014014387937701014, dphi_k_st: -0.09269826297065874, dphi_a_st: 0.004888770374994429, dphi_a_sw: 0.010507427820698917, bias: -0.5854934629560434}
      swing_ankle: {phi_a_sw: 0.010638839379143042, dphi_a_sw: -0.14106748179458325, bias: 0.08004815449778203}
      hip_adduction: {phi_a_st: 0.15277237597491355, dphi_a_st: -0.07189763187031957, phi_roll: 0.028245485614578743, phi_yaw: -0.09398818886696968, phi_add: 0.18131657302581491, dphi_roll: 0.26191656011319586, dphi_yaw: 0.07789872003483993, dphi_add: -0.13011358723588234, bias: 0.14481010497219948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986092775055149, inter_leg: 0.9759101794491706, stance_knee: 0.9983622332906098, swing_knee: 0.8172728593355894, stance_ankle: 1.066118011516239, swing_ankle: 1.0347301760022687, hip_adduction: 0.8875417815394314}
    pd_gains:
      upper_body: {kp: 36.91576264578204, kd: 1.0827032836727077}
      inter_leg: {kp: 28.11804883315466, kd: 0.2827077520497453}
      stance_knee: {kp: 39.55908107466329, kd: 1.3489761157125886}
      swing_knee: {kp: 2.7974479807204524, kd: 0.055122123232839}
      stance_ankle: {kp: 34.53702979915222, kd: 0.39041332402304}
      swing_ankle: {kp: 6.869691032200447, kd: 0.3679511239315795}
      hip_adduction: {kp: 15.435309340783434, kd: 1.0447453236552815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06812067909380594, phi_a_st: -0.43275684821016125, dphi_b: -0.03230250540092638, dphi_k_st: 0.09138471950030169, dphi_k_sw: -0.011646832505874331, dphi_a_st: 0.10261397270755829, bias: -0.48414902743484856}
      inter_leg: {phi_t_st: 0.032558848805052415, phi_il: 0.059257832799004276, phi_k_st: 0.033395696957963475, phi_k_sw: -0.12761094146459043, phi_a_st: 0.1218772494836543, dphi_il: -0.2686901497511068, bias: 0.5291604079280456}
      stance_knee: {phi_k_st: -0.08235066147059497, dphi_k_st: 0.2449813166533493, bias: 0.06589843619461357}
      swing_knee: {phi_k_sw: 0.1790390165849161, dphi_k_sw: 0.06633324547775336, bias: -0.19561419833827107}
      stance_ankle: {phi_b: -0.07005056368184828, phi_k_st: -0.02207181553430066, phi_a_st: 0.15440011872108034, phi_a_sw: 0.12423709865926215, dphi_t_st: 0.026870810848866795, dphi_il: -0.015353135057965206, dphi_k_st: -0.08467249154515673, dphi_a_st: -0.017790419133751303, dphi_a_sw: 0.015013109670163184, bias: -0.554490046383583}
      swing_ankle: {phi_a_sw: 0.013179620661815, dphi_a_sw: -0.11587363957310841, bias: 0.05803251833880788}
      hip_adduction: {phi_a_st: 0.1562580172661538, dphi_a_st: -0.06895303917418778, phi_roll: 0.05733840351302128, phi_yaw: -0.09002976200125724, phi_add: 0.17549842558723036, dphi_roll: 0.2573902510910775, dphi_yaw: 0.07806677619368503, dphi_add: -0.10002547961527583, bias: 0.16753837701918775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129142128059422, inter_leg: 0.9632805348521092, stance_knee: 0.970539095131168, swing_knee: 0.8491672663669456, stance_ankle: 1.0898091625729014, swing_ankle: 1.0192163711642346, hip_adduction: 0.8749266573651058}
    pd_gains:
      upper_body: {kp: 36.957359295612605, kd: 1.0942919925240087}
      inter_leg: {kp: 28.12631167963411, kd: 0.26604385073032666}
      stance_knee: {kp: 39.55630680758616, kd: 1.272897231396997}
      swing_knee: {kp: 2.810261331140852, kd: 0.0437379092451706}
      stance_ankle: {kp: 34.54282448963214, kd: 0.36274553907557483}
      swing_ankle: {kp: 6.832383080351661, kd: 0.35292264898347975}
      hip_adduction: {kp: 15.38959032885158, kd: 1.0782008053070329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04223941993941127, phi_a_st: -0.4348772619356763, dphi_b: -0.050430019375653695, dphi_k_st: 0.12115413941411958, dphi_k_sw: 0.023984710611372605, dphi_a_st: 0.10017768919870325, bias: -0.4873872939323899}
      inter_leg: {phi_t_st: 0.05591195095867264, phi_il: 0.08520275268717828, phi_k_st: 0.04941162880398653, phi_k_sw: -0.1534901761488156, phi_a_st: 0.13603364776452018, dphi_il: -0.28181740916549936, bias: 0.5206325458851632}
      stance_knee: {phi_k_st: -0.07988489115000917, dphi_k_st: 0.1800409860875739, bias: 0.08691834679971361}
      swing_knee: {phi_k_sw: 0.17511639227578113, dphi_k_sw: 0.04208482919553267, bias: -0.19447859927021707}
      stance_ankle: {phi_b: -0.07258189945403871, phi_k_st: -0.004473983651420957, phi_a_st: 0.15806006857919738, phi_a_sw: 0.11263789425595783, dphi_t_st: 0.03040404960244538, dphi_il: 0.011443894741352892, dphi_k_st: -0.0913242943520242, dphi_a_st: 0.009358588422350793, dphi_a_sw: 0.023405009746464443, bias: -0.5890550469058692}
      swing_ankle: {phi_a_sw: 0.007433601043578818, dphi_a_sw: -0.14894600415607823, bias: 0.06707939469411597}
      hip_adduction: {phi_a_st: 0.1780531250912128, dphi_a_st: -0.07550620932369524, phi_roll: 0.024121527822023908, phi_yaw: -0.10372924655908826, phi_add: 0.19209802447832333, dphi_roll: 0.25526653216239, dphi_yaw: 0.07542522029442593, dphi_add: -0.12599371258268355, bias: 0.1490728094578007}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8871972471263875, inter_leg: 0.977733174418099, stance_knee: 0.999872917080853, swing_knee: 0.813877038180232, stance_ankle: 1.0739814186847745, swing_ankle: 1.0341725736918141, hip_adduction: 0.8468499549457791}
    pd_gains:
      upper_body: {kp: 36.91688638806889, kd: 1.0954957714612246}
      inter_leg: {kp: 28.1244674732076, kd: 0.2835646025310769}
      stance_knee: {kp: 39.552988386369684, kd: 1.3494563791498466}
      swing_knee: {kp: 2.798427536553601, kd: 0.06261045605131581}
      stance_ankle: {kp: 34.54207065446635, kd: 0.398111602268128}
      swing_ankle: {kp: 6.867867121146298, kd: 0.3694073477814916}
      hip_adduction: {kp: 15.403582726952555, kd: 1.065906084244709}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05481224914470262, phi_a_st: -0.4292039733068958, dphi_b: -0.04809674351060792, dphi_k_st: 0.09452889546439278, dphi_k_sw: -0.0145418995189052, dphi_a_st: 0.11117434740100365, bias: -0.4840578644428725}
      inter_leg: {phi_t_st: 0.02056345208478902, phi_il: 0.059804550937473056, phi_k_st: 0.024473069116200705, phi_k_sw: -0.10512863837249903, phi_a_st: 0.12059928637417415, dphi_il: -0.2674537165018975, bias: 0.531752897500189}
      stance_knee: {phi_k_st: -0.07941042255012769, dphi_k_st: 0.24487679607226795, bias: 0.06188418636446236}
      swing_knee: {phi_k_sw: 0.1828823437184107, dphi_k_sw: 0.060630942719006015, bias: -0.1989328809624575}
      stance_ankle: {phi_b: -0.07163438615659218, phi_k_st: -0.01649796330391388, phi_a_st: 0.1639055276967984, phi_a_sw: 0.12058585228855899, dphi_t_st: 0.037767057161447015, dphi_il: -0.02124391676518373, dphi_k_st: -0.07598512308237697, dphi_a_st: -0.01698948834503239, dphi_a_sw: 0.01728905303679428, bias: -0.5766474326119525}
      swing_ankle: {phi_a_sw: 0.008011887016250004, dphi_a_sw: -0.15027138833282497, bias: 0.05867839959154378}
      hip_adduction: {phi_a_st: 0.18221811809326827, dphi_a_st: -0.0697831015974371, phi_roll: 0.0636448702142158, phi_yaw: -0.09061598277527008, phi_add: 0.18166769909895217, dphi_roll: 0.25277759892369095, dphi_yaw: 0.08083305101182602, dphi_add: -0.10463158863908749, bias: 0.17024278331814618}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170465376953731, inter_leg: 0.958689529896415, stance_knee: 0.9860874997677072, swing_knee: 0.8117585950780375, stance_ankle: 1.078108983185598, swing_ankle: 1.0282893644827389, hip_adduction: 0.8823901752305457}
    pd_gains:
      upper_body: {kp: 36.907894278395275, kd: 1.085563544108869}
      inter_leg: {kp: 28.116167981195733, kd: 0.2738927170464946}
      stance_knee: {kp: 39.56486903371618, kd: 1.3441775859209044}
      swing_knee: {kp: 2.81030534344636, kd: 0.06328524724895805}
      stance_ankle: {kp: 34.46951087799251, kd: 0.37017501559245913}
      swing_ankle: {kp: 6.819122233975683, kd: 0.38418813282611314}
      hip_adduction: {kp: 15.442023251878538, kd: 1.0642674658472278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05350363557956435, phi_a_st: -0.40582634438501064, dphi_b: -0.05154752945345671, dphi_k_st: 0.10525636955436023, dphi_k_sw: 0.023870751986730783, dphi_a_st: 0.11264271557213791, bias: -0.5161062915683329}
      inter_leg: {phi_t_st: 0.06442299779405511, phi_il: 0.0712339207256992, phi_k_st: 0.053833430252420086, phi_k_sw: -0.16604328864624188, phi_a_st: 0.13544146492593115, dphi_il: -0.2929623752291696, bias: 0.5323820744238785}
      stance_knee: {phi_k_st: -0.0860814615306851, dphi_k_st: 0.17659841103299204, bias: 0.07426783739144058}
      swing_knee: {phi_k_sw: 0.17078117931149459, dphi_k_sw: 0.06810771533245744, bias: -0.1735555561086678}
      stance_ankle: {phi_b: -0.07090515711770616, phi_k_st: -0.015433654096980035, phi_a_st: 0.16033221957386606, phi_a_sw: 0.11570372505502655, dphi_t_st: 0.008122922577049413, dphi_il: -0.024484580626960788, dphi_k_st: -0.09387227890051138, dphi_a_st: -0.0028089758208900157, dphi_a_sw: 0.0014367701450313016, bias: -0.5797113049830167}
      swing_ankle: {phi_a_sw: 0.08780747210755804, dphi_a_sw: -0.11689430413548424, bias: 0.0612113915234014}
      hip_adduction: {phi_a_st: 0.15023749532513564, dphi_a_st: -0.06935364547231491, phi_roll: 0.0627540593757244, phi_yaw: -0.10184698850844214, phi_add: 0.1810827557915017, dphi_roll: 0.24380231953594161, dphi_yaw: 0.066443586083936, dphi_add: -0.1354551364141341, bias: 0.15262371151281826}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.901455588866919, inter_leg: 0.9841067886668924, stance_knee: 0.9754210816221374, swing_knee: 0.8342369394876478, stance_ankle: 1.081507548670382, swing_ankle: 1.0173811170588973, hip_adduction: 0.8870797916356937}
    pd_gains:
      upper_body: {kp: 36.91972165951928, kd: 1.085059571598321}
      inter_leg: {kp: 28.103359132577694, kd: 0.2658158608974832}
      stance_knee: {kp: 39.55431503509674, kd: 1.261707970342921}
      swing_knee: {kp: 2.8015635886232944, kd: 0.05857271649748151}
      stance_ankle: {kp: 34.54008377581384, kd: 0.36372851818767776}
      swing_ankle: {kp: 6.833631141953349, kd: 0.3933188214764663}
      hip_adduction: {kp: 15.393357614836242, kd: 1.039373034155794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057102983466567954, phi_a_st: -0.40509526843476173, dphi_b: -0.06635526395290417, dphi_k_st: 0.11738741678613707, dphi_k_sw: 0.018189695113813367, dphi_a_st: 0.10388158580831419, bias: -0.5086036630533843}
      inter_leg: {phi_t_st: 0.0571531293208684, phi_il: 0.09242524608404727, phi_k_st: 0.04079285408714655, phi_k_sw: -0.15966907914174544, phi_a_st: 0.12570555825404262, dphi_il: -0.2817875329199391, bias: 0.541602852584717}
      stance_knee: {phi_k_st: -0.0849720572887441, dphi_k_st: 0.16554622524021317, bias: 0.07918376604006572}
      swing_knee: {phi_k_sw: 0.14101838060459543, dphi_k_sw: 0.04380009728391669, bias: -0.2137774412449749}
      stance_ankle: {phi_b: -0.05202279475522754, phi_k_st: 0.0030406020476945296, phi_a_st: 0.14545018099694595, phi_a_sw: 0.1170088332966161, dphi_t_st: 0.0029973975045118574, dphi_il: -0.004465488760789399, dphi_k_st: -0.10889684092313232, dphi_a_st: 0.02137496015307599, dphi_a_sw: 0.009308887786004598, bias: -0.5831703945567274}
      swing_ankle: {phi_a_sw: 0.0068175887634711885, dphi_a_sw: -0.1444088319643449, bias: 0.07066947927954907}
      hip_adduction: {phi_a_st: 0.1634542199716048, dphi_a_st: -0.0604722380488134, phi_roll: 0.037626588550686166, phi_yaw: -0.11378052104177756, phi_add: 0.14605909779090964, dphi_roll: 0.25747381261455754, dphi_yaw: 0.08547684025369115, dphi_add: -0.1392397219084673, bias: 0.14712580236992548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.879673985686124, inter_leg: 0.9323358914980521, stance_knee: 1.002932325596644, swing_knee: 0.8355948905969234, stance_ankle: 1.085045491159736, swing_ankle: 1.031802233940059, hip_adduction: 0.8617162255894638}
    pd_gains:
      upper_body: {kp: 36.91615221325636, kd: 1.1067061316820315}
      inter_leg: {kp: 28.10111977312267, kd: 0.2750842188122731}
      stance_knee: {kp: 39.56550022045206, kd: 1.2559844233112125}
      swing_knee: {kp: 2.7697013588044204, kd: 0.06044016485026325}
      stance_ankle: {kp: 34.52113694637143, kd: 0.3763264439156288}
      swing_ankle: {kp: 6.8459756881510225, kd: 0.4040046301766584}
      hip_adduction: {kp: 15.371564369948683, kd: 1.0479577741390382}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06122652171255787, phi_a_st: -0.41544638078662904, dphi_b: -0.050981256221847626, dphi_k_st: 0.11892097511535052, dphi_k_sw: 0.009118023475275142, dphi_a_st: 0.092170490717355, bias: -0.4970911396775405}
      inter_leg: {phi_t_st: 0.0632633242972379, phi_il: 0.07101598467117105, phi_k_st: 0.026716204875194566, phi_k_sw: -0.14749133322176328, phi_a_st: 0.12513140080959506, dphi_il: -0.25551104865555996, bias: 0.5300962414910889}
      stance_knee: {phi_k_st: -0.07899235418335812, dphi_k_st: 0.19629320935946648, bias: 0.09483678473530213}
      swing_knee: {phi_k_sw: 0.1740115352197628, dphi_k_sw: 0.05133749733968741, bias: -0.17453153127135165}
      stance_ankle: {phi_b: -0.06873920223837243, phi_k_st: 0.003905919241785342, phi_a_st: 0.15896637940391306, phi_a_sw: 0.12298523289611749, dphi_t_st: -0.00549158229220229, dphi_il: 0.002130987690112841, dphi_k_st: -0.09202523707070984, dphi_a_st: 0.015650338673746017, dphi_a_sw: 0.019156796592546686, bias: -0.5686823767744235}
      swing_ankle: {phi_a_sw: 0.010460097967874574, dphi_a_sw: -0.12332101157710301, bias: 0.07622632473640643}
      hip_adduction: {phi_a_st: 0.15234357050737185, dphi_a_st: -0.061686545308436806, phi_roll: 0.04363621765087069, phi_yaw: -0.11350705085778168, phi_add: 0.1785127183317582, dphi_roll: 0.27915005432735485, dphi_yaw: 0.08104106603361079, dphi_add: -0.09746794246101292, bias: 0.16333423005082182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9098359889137401, inter_leg: 0.9563747273839383, stance_knee: 0.9870301295308507, swing_knee: 0.8182914646700388, stance_ankle: 1.1113708296319484, swing_ankle: 1.0400270379855803, hip_adduction: 0.8597284863947693}
    pd_gains:
      upper_body: {kp: 36.921705095956966, kd: 1.1042784581136635}
      inter_leg: {kp: 28.124217531131023, kd: 0.2883456435849277}
      stance_knee: {kp: 39.55097824838924, kd: 1.3415018250748785}
      swing_knee: {kp: 2.8632012942084577, kd: 0.05858022390320819}
      stance_ankle: {kp: 34.53563751855828, kd: 0.41111547003687576}
      swing_ankle: {kp: 6.864744104770938, kd: 0.386728284032776}
      hip_adduction: {kp: 15.406324208557818, kd: 1.0394031288447725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05276123186934906, phi_a_st: -0.4067953918300235, dphi_b: -0.03960011689796526, dphi_k_st: 0.09441874448494865, dphi_k_sw: 0.00397004470377754, dphi_a_st: 0.10888993865087065, bias: -0.5004384870801711}
      inter_leg: {phi_t_st: 0.06064201936365891, phi_il: 0.02632962869542528, phi_k_st: 0.019223119045914915, phi_k_sw: -0.11668939161126379, phi_a_st: 0.13943708991657786, dphi_il: -0.27978815872711066, bias: 0.5362395154272133}
      stance_knee: {phi_k_st: -0.07894241418319674, dphi_k_st: 0.22606996394987805, bias: 0.07048181094494574}
      swing_knee: {phi_k_sw: 0.17057326106574908, dphi_k_sw: 0.03499263232369312, bias: -0.18601330585517972}
      stance_ankle: {phi_b: -0.06574880021471882, phi_k_st: -0.007878316459296153, phi_a_st: 0.1496676692215962, phi_a_sw: 0.11084275375150934, dphi_t_st: 0.024753457707960228, dphi_il: -0.023396185733286983, dphi_k_st: -0.08904566911678127, dphi_a_st: 0.003399301569356615, dphi_a_sw: 0.008527492720807201, bias: -0.563368010062566}
      swing_ankle: {phi_a_sw: 0.02057280722523864, dphi_a_sw: -0.14843202893974547, bias: 0.0597615774826125}
      hip_adduction: {phi_a_st: 0.17193520866692447, dphi_a_st: -0.04033982345018914, phi_roll: 0.05037468463582425, phi_yaw: -0.106820737472406, phi_add: 0.17234805615530094, dphi_roll: 0.23747193504951172, dphi_yaw: 0.061500710944451635, dphi_add: -0.0935056748400714, bias: 0.15462876815022672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.922290283156855, inter_leg: 0.9881990035679874, stance_knee: 0.9794132657983917, swing_knee: 0.817863359758927, stance_ankle: 1.071639898399711, swing_ankle: 1.0477214450548162, hip_adduction: 0.8600667313691183}
    pd_gains:
      upper_body: {kp: 36.92070119982799, kd: 1.0974876543804504}
      inter_leg: {kp: 28.11491062158956, kd: 0.2775072656460475}
      stance_knee: {kp: 39.55651359017938, kd: 1.3418911714572823}
      swing_knee: {kp: 2.853690249867022, kd: 0.074056224143045}
      stance_ankle: {kp: 34.48245434648184, kd: 0.3950188651173583}
      swing_ankle: {kp: 6.876430094794964, kd: 0.36487552222813935}
      hip_adduction: {kp: 15.432186623311337, kd: 1.0339724061671336}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07195772126875805, phi_a_st: -0.4071131577684026, dphi_b: -0.04386453534497642, dphi_k_st: 0.13772847192666055, dphi_k_sw: 0.0086236040603814, dphi_a_st: 0.11229095961253548, bias: -0.5011635710353296}
      inter_leg: {phi_t_st: 0.013667356787871286, phi_il: 0.0789648161006425, phi_k_st: 0.024769554114000284, phi_k_sw: -0.1049309613843479, phi_a_st: 0.12183498850653955, dphi_il: -0.26318018942553, bias: 0.5464806012000832}
      stance_knee: {phi_k_st: -0.07142591558761359, dphi_k_st: 0.24101805983221972, bias: 0.07249513991917599}
      swing_knee: {phi_k_sw: 0.17830812533346738, dphi_k_sw: 0.0605844623123418, bias: -0.19334382232066466}
      stance_ankle: {phi_b: -0.05813207386688009, phi_k_st: -0.006206577458932359, phi_a_st: 0.15677165666488133, phi_a_sw: 0.12325233491562732, dphi_t_st: 0.018625267328970775, dphi_il: -0.022204429039706236, dphi_k_st: -0.09077216921470019, dphi_a_st: 0.010298292302948221, dphi_a_sw: 0.02032330108888516, bias: -0.5708933262689669}
      swing_ankle: {phi_a_sw: 0.011187085376611084, dphi_a_sw: -0.09874396176678776, bias: 0.05271872448951046}
      hip_adduction: {phi_a_st: 0.18474134524015673, dphi_a_st: -0.06354573601936682, phi_roll: 0.054873785880187397, phi_yaw: -0.10628674151479166, phi_add: 0.17607690103644316, dphi_roll: 0.24910317477116098, dphi_yaw: 0.06674218039728126, dphi_add: -0.11018670469248235, bias: 0.15652166281450772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8785311493891114, inter_leg: 0.9438988477854775, stance_knee: 1.004882046001449, swing_knee: 0.8340832370450383, stance_ankle: 1.099007742216105, swing_ankle: 1.0223621542768502, hip_adduction: 0.8605012139419468}
    pd_gains:
      upper_body: {kp: 36.925666237915316, kd: 1.1068200882753774}
      inter_leg: {kp: 28.11593363242624, kd: 0.25973290092194184}
      stance_knee: {kp: 39.5657710981719, kd: 1.2539062677892838}
      swing_knee: {kp: 2.775196927671263, kd: 0.05830687525507851}
      stance_ankle: {kp: 34.52114182464251, kd: 0.38357157646372286}
      swing_ankle: {kp: 6.839644509291503, kd: 0.409883215648539}
      hip_adduction: {kp: 15.37201179985516, kd: 1.044354370886604}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055011693495557144, phi_a_st: -0.4205722010344891, dphi_b: -0.05438022971732974, dphi_k_st: 0.12709586769453773, dphi_k_sw: 0.01678958474038917, dphi_a_st: 0.09368372838489893, bias: -0.5063735533533518}
      inter_leg: {phi_t_st: 0.07098508282010121, phi_il: 0.07213616663277503, phi_k_st: 0.037292596364723624, phi_k_sw: -0.15093820405895184, phi_a_st: 0.14731761795789874, dphi_il: -0.2924635975507353, bias: 0.5275561195736646}
      stance_knee: {phi_k_st: -0.08027696838748452, dphi_k_st: 0.20856663427365982, bias: 0.08500971126506959}
      swing_knee: {phi_k_sw: 0.17832832953231728, dphi_k_sw: 0.030223313967603974, bias: -0.18484350142986666}
      stance_ankle: {phi_b: -0.07660089494680963, phi_k_st: 0.024630994729978335, phi_a_st: 0.15801131232199528, phi_a_sw: 0.11164139044524721, dphi_t_st: 0.0008471329883341465, dphi_il: 0.007850892765668709, dphi_k_st: -0.09301900316848376, dphi_a_st: 0.01911625184929055, dphi_a_sw: 0.026760918082375934, bias: -0.5712595260805362}
      swing_ankle: {phi_a_sw: 0.018435707475532345, dphi_a_sw: -0.1130199255318084, bias: 0.08083557452875602}
      hip_adduction: {phi_a_st: 0.15561458317302135, dphi_a_st: -0.06547367390002003, phi_roll: 0.04771591901610372, phi_yaw: -0.1195466060683684, phi_add: 0.17727054991850627, dphi_roll: 0.2782593972590332, dphi_yaw: 0.08222947411372887, dphi_add: -0.09875042179984109, bias: 0.1609463022364904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.909214417182181, inter_leg: 0.9662370719672636, stance_knee: 0.9979820624770527, swing_knee: 0.8388713782897864, stance_ankle: 1.0754085302803233, swing_ankle: 1.0496028176405614, hip_adduction: 0.9162090693620604}
    pd_gains:
      upper_body: {kp: 36.91200315381662, kd: 1.097780614203428}
      inter_leg: {kp: 28.100200026004885, kd: 0.26918460490910046}
      stance_knee: {kp: 39.54909921333348, kd: 1.347406037612865}
      swing_knee: {kp: 2.862141657730735, kd: 0.05859844938161249}
      stance_ankle: {kp: 34.47800104113923, kd: 0.38569745731630295}
      swing_ankle: {kp: 6.8518802529978, kd: 0.3643348585134022}
      hip_adduction: {kp: 15.445294054247881, kd: 1.0596198644146342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060548717448430316, phi_a_st: -0.4242701358036113, dphi_b: -0.036772352470260485, dphi_k_st: 0.13862127587899115, dphi_k_sw: 0.01422942284096946, dphi_a_st: 0.0858767975813144, bias: -0.5049283548563858}
      inter_leg: {phi_t_st: 0.033810908180632496, phi_il: 0.0860817211297004, phi_k_st: 0.02613514627903599, phi_k_sw: -0.12179725438852773, phi_a_st: 0.1379103122505708, dphi_il: -0.27639677617283825, bias: 0.510433272872621}
      stance_knee: {phi_k_st: -0.07984192709262877, dphi_k_st: 0.18063250172635023, bias: 0.0681572507851744}
      swing_knee: {phi_k_sw: 0.15783200916809603, dphi_k_sw: 0.0751510838358561, bias: -0.17851769015598137}
      stance_ankle: {phi_b: -0.06988454759676757, phi_k_st: -0.001242532114205781, phi_a_st: 0.18837328777886933, phi_a_sw: 0.10403386687022427, dphi_t_st: 0.0323142691190488, dphi_il: -0.02051220242736767, dphi_k_st: -0.0903288949307687, dphi_a_st: -0.009816373321824903, dphi_a_sw: 0.01966206633563187, bias: -0.5724128695921654}
      swing_ankle: {phi_a_sw: 0.022131692994931066, dphi_a_sw: -0.14437250417859585, bias: 0.046912635072010433}
      hip_adduction: {phi_a_st: 0.17820719801673093, dphi_a_st: -0.04839325699956562, phi_roll: 0.03687628556464511, phi_yaw: -0.09509187697664033, phi_add: 0.18268002330425012, dphi_roll: 0.24457079587737854, dphi_yaw: 0.07599333315020464, dphi_add: -0.10374552799412272, bias: 0.16182991041307976}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9254468230523801, inter_leg: 0.9611661997486837, stance_knee: 0.9902411644143124, swing_knee: 0.8294332748724744, stance_ankle: 1.0846982203890472, swing_ankle: 1.0321147088141855, hip_adduction: 0.8745947200166815}
    pd_gains:
      upper_body: {kp: 36.92313385925646, kd: 1.1035880290235325}
      inter_leg: {kp: 28.11837038688283, kd: 0.26081792146741983}
      stance_knee: {kp: 39.56471663028661, kd: 1.2526879689835422}
      swing_knee: {kp: 2.8127928482979034, kd: 0.05503821323938935}
      stance_ankle: {kp: 34.54014528628648, kd: 0.3659692017347143}
      swing_ankle: {kp: 6.835153825252217, kd: 0.3942988373765784}
      hip_adduction: {kp: 15.390555360453826, kd: 1.0611853355129293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057404993023420205, phi_a_st: -0.4229932652994153, dphi_b: -0.05131575518159953, dphi_k_st: 0.11645598505912258, dphi_k_sw: 0.02440895009541705, dphi_a_st: 0.09898374600602564, bias: -0.49659534293812757}
      inter_leg: {phi_t_st: 0.055893488653664954, phi_il: 0.09628412223349977, phi_k_st: 0.023980313684766576, phi_k_sw: -0.150961945059086, phi_a_st: 0.13315121287183068, dphi_il: -0.290174742556389, bias: 0.534313272267651}
      stance_knee: {phi_k_st: -0.10233717578623408, dphi_k_st: 0.17571585905419432, bias: 0.10152390026888042}
      swing_knee: {phi_k_sw: 0.17651549339967829, dphi_k_sw: 0.07072447588495788, bias: -0.1848266233828191}
      stance_ankle: {phi_b: -0.08969321013493178, phi_k_st: 0.0005325470902742937, phi_a_st: 0.15816810141040946, phi_a_sw: 0.12156382751988687, dphi_t_st: -0.008515475316828117, dphi_il: 0.007740815089423374, dphi_k_st: -0.08683876471001445, dphi_a_st: 0.020594165614500663, dphi_a_sw: 0.023536378756593836, bias: -0.5692330153100731}
      swing_ankle: {phi_a_sw: 0.10291202871071926, dphi_a_sw: -0.11594667337378883, bias: 0.04953803702351243}
      hip_adduction: {phi_a_st: 0.18606390019719185, dphi_a_st: -0.050491797966936376, phi_roll: 0.04206727102582591, phi_yaw: -0.10701759972072131, phi_add: 0.1601165871492004, dphi_roll: 0.2595587796614792, dphi_yaw: 0.07106327232347465, dphi_add: -0.14463049364277886, bias: 0.15167593697307713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8922871493446175, inter_leg: 0.9513959918658229, stance_knee: 0.9943485906643617, swing_knee: 0.8463554741089947, stance_ankle: 1.0715389578049674, swing_ankle: 1.020477391068124, hip_adduction: 0.8729523877352927}
    pd_gains:
      upper_body: {kp: 36.923241642699224, kd: 1.0976439028016893}
      inter_leg: {kp: 28.099690535234657, kd: 0.2771480344162768}
      stance_knee: {kp: 39.55591371726225, kd: 1.2566243897973612}
      swing_knee: {kp: 2.86312595875177, kd: 0.05754154344582547}
      stance_ankle: {kp: 34.513686582999114, kd: 0.39107580602555686}
      swing_ankle: {kp: 6.837238745320418, kd: 0.3719248055439845}
      hip_adduction: {kp: 15.443245910538959, kd: 1.0586081032694634}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06597176187579856, phi_a_st: -0.42755208069949835, dphi_b: -0.042503991406484094, dphi_k_st: 0.1161916898149981, dphi_k_sw: 0.02180577775226397, dphi_a_st: 0.08377590244219275, bias: -0.5055590638523212}
      inter_leg: {phi_t_st: 0.06460277843963731, phi_il: 0.07209124995558414, phi_k_st: 0.024194770380335386, phi_k_sw: -0.14633529241769325, phi_a_st: 0.12990815342152573, dphi_il: -0.27865896393456424, bias: 0.5254546034726484}
      stance_knee: {phi_k_st: -0.08621808695942969, dphi_k_st: 0.18133930489046912, bias: 0.06162748615043855}
      swing_knee: {phi_k_sw: 0.1617987206482517, dphi_k_sw: 0.07075497995851, bias: -0.18637156808463562}
      stance_ankle: {phi_b: -0.07374301244952498, phi_k_st: -0.0060813853014220895, phi_a_st: 0.16687498911197837, phi_a_sw: 0.11582184946823079, dphi_t_st: 0.030787322457033393, dphi_il: 0.014745257233535109, dphi_k_st: -0.10035526268066332, dphi_a_st: -0.014971985152576963, dphi_a_sw: 0.03049507836942194, bias: -0.5677816301645502}
      swing_ankle: {phi_a_sw: 0.021553659536669247, dphi_a_sw: -0.1472086962449832, bias: 0.04004524129472908}
      hip_adduction: {phi_a_st: 0.17126137501711727, dphi_a_st: -0.06731523999237511, phi_roll: 0.04209025308062983, phi_yaw: -0.10070954187280384, phi_add: 0.18003606935972477, dphi_roll: 0.24653399766381848, dphi_yaw: 0.07648957898474006, dphi_add: -0.10401737854386178, bias: 0.16111192332903104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9123232563828971, inter_leg: 0.9120200211610311, stance_knee: 0.9940459379757794, swing_knee: 0.8318408551825618, stance_ankle: 1.0908143751487844, swing_ankle: 1.035777013764319, hip_adduction: 0.8848661127184884}
    pd_gains:
      upper_body: {kp: 36.95060886806646, kd: 1.100629074203123}
      inter_leg: {kp: 28.12280710871363, kd: 0.26359550071285665}
      stance_knee: {kp: 39.5247480165421, kd: 1.2776524842901251}
      swing_knee: {kp: 2.784801549378706, kd: 0.045279073296107274}
      stance_ankle: {kp: 34.529159946773106, kd: 0.3879125043229964}
      swing_ankle: {kp: 6.833449648078747, kd: 0.35417224068276026}
      hip_adduction: {kp: 15.389704890221688, kd: 1.071993945344592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048745785495969404, phi_a_st: -0.43489906355598096, dphi_b: -0.041812004672838146, dphi_k_st: 0.11559659060910789, dphi_k_sw: 0.01426329773313041, dphi_a_st: 0.10318199715200721, bias: -0.4881896990283653}
      inter_leg: {phi_t_st: 0.030975384939575502, phi_il: 0.040026702988531344, phi_k_st: 0.028335828514366404, phi_k_sw: -0.1510833623828942, phi_a_st: 0.1328938030650797, dphi_il: -0.2873744613494622, bias: 0.5262030437189179}
      stance_knee: {phi_k_st: -0.07879439699368233, dphi_k_st: 0.17766528743122476, bias: 0.08823404501137666}
      swing_knee: {phi_k_sw: 0.17396872817051048, dphi_k_sw: 0.040703296056947696, bias: -0.19609909862047104}
      stance_ankle: {phi_b: -0.07847461084439608, phi_k_st: -0.007475481900495261, phi_a_st: 0.16197574367646853, phi_a_sw: 0.13740337036307781, dphi_t_st: 0.022531392882115114, dphi_il: -0.007193305017850217, dphi_k_st: -0.09865461831786163, dphi_a_st: 0.01773039583478617, dphi_a_sw: 0.02637262237374206, bias: -0.5750781114836024}
      swing_ankle: {phi_a_sw: 0.013593645916908455, dphi_a_sw: -0.13753211958585876, bias: 0.07370603333850516}
      hip_adduction: {phi_a_st: 0.1791748422854371, dphi_a_st: -0.05953622145571203, phi_roll: 0.04492638176934454, phi_yaw: -0.09176966922784277, phi_add: 0.18671207780682597, dphi_roll: 0.2706763766930428, dphi_yaw: 0.06011589580592803, dphi_add: -0.1281889391682187, bias: 0.14808801248081271}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8805622507005727, inter_leg: 0.9517229581563963, stance_knee: 0.9872225153801647, swing_knee: 0.8435416316857101, stance_ankle: 1.0772965081263919, swing_ankle: 1.0407053111656808, hip_adduction: 0.8822396756470717}
    pd_gains:
      upper_body: {kp: 36.916248318032174, kd: 1.0949255487445375}
      inter_leg: {kp: 28.122275334498998, kd: 0.27796386952056906}
      stance_knee: {kp: 39.57665580103981, kd: 1.3379931402974712}
      swing_knee: {kp: 2.772413070820762, kd: 0.04733023275993987}
      stance_ankle: {kp: 34.53224694291129, kd: 0.37592786286979624}
      swing_ankle: {kp: 6.841538308370607, kd: 0.390871612585198}
      hip_adduction: {kp: 15.442945549517935, kd: 1.0480254114041803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06257007771661754, phi_a_st: -0.4440745019795269, dphi_b: -0.059166867507795415, dphi_k_st: 0.11613770298690841, dphi_k_sw: 0.01168190465748738, dphi_a_st: 0.08571921736973089, bias: -0.5046133831319538}
      inter_leg: {phi_t_st: 0.0695887034197537, phi_il: 0.03238879796692238, phi_k_st: 0.03755043498854335, phi_k_sw: -0.1374946775616291, phi_a_st: 0.14474704189060794, dphi_il: -0.298071914199112, bias: 0.5584640718634921}
      stance_knee: {phi_k_st: -0.08568337125362907, dphi_k_st: 0.22049861519486744, bias: 0.07225575316942794}
      swing_knee: {phi_k_sw: 0.18435012472475948, dphi_k_sw: 0.030608598077944065, bias: -0.1891889739148018}
      stance_ankle: {phi_b: -0.07932398901164604, phi_k_st: -2.3200280769002796e-06, phi_a_st: 0.1737395377602284, phi_a_sw: 0.10091786366802345, dphi_t_st: 0.006421209279361536, dphi_il: -0.02097076267151094, dphi_k_st: -0.0161306861645776, dphi_a_st: 0.020197425189646987, dphi_a_sw: 0.010680328969609448, bias: -0.5782908772987038}
      swing_ankle: {phi_a_sw: 0.09128554286314587, dphi_a_sw: -0.14526209451896005, bias: 0.06946712799392679}
      hip_adduction: {phi_a_st: 0.1754218283863134, dphi_a_st: -0.06691709732063983, phi_roll: 0.055103995649386374, phi_yaw: -0.11055036938048458, phi_add: 0.17779800028796944, dphi_roll: 0.27478116323027857, dphi_yaw: 0.0735445513491387, dphi_add: -0.09996202581486405, bias: 0.1456517628776778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8986232506718725, inter_leg: 0.9673946624429691, stance_knee: 0.9746215879672845, swing_knee: 0.8466987777229145, stance_ankle: 1.0763202164139065, swing_ankle: 1.0221791754782623, hip_adduction: 0.8880193222087382}
    pd_gains:
      upper_body: {kp: 36.92612349196741, kd: 1.0975516534612795}
      inter_leg: {kp: 28.108983560470527, kd: 0.27796386952056906}
      stance_knee: {kp: 39.580852408738984, kd: 1.3379931402974712}
      swing_knee: {kp: 2.804568736612434, kd: 0.050342109621878864}
      stance_ankle: {kp: 34.534838270508686, kd: 0.36484043844986236}
      swing_ankle: {kp: 6.825967726736767, kd: 0.39644029309660295}
      hip_adduction: {kp: 15.442945549517935, kd: 1.0480254114041803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05585279638345196, phi_a_st: -0.4333178860162327, dphi_b: -0.05575722570621044, dphi_k_st: 0.12015069874721214, dphi_k_sw: 0.0018913470459868244, dphi_a_st: 0.12191503966547707, bias: -0.5027618808435854}
      inter_leg: {phi_t_st: 0.05983937537089028, phi_il: 0.06533374621242885, phi_k_st: 0.01720119548278657, phi_k_sw: -0.1374946775616291, phi_a_st: 0.13412445165359765, dphi_il: -0.2876421260801347, bias: 0.5584640718634921}
      stance_knee: {phi_k_st: -0.0791939353877152, dphi_k_st: 0.17211839120713582, bias: 0.07225575316942794}
      swing_knee: {phi_k_sw: 0.18435012472475948, dphi_k_sw: 0.04986494422746936, bias: -0.17774010326201267}
      stance_ankle: {phi_b: -0.07932398901164604, phi_k_st: -0.003542084159844827, phi_a_st: 0.14484796856026902, phi_a_sw: 0.1178790030843311, dphi_t_st: 0.022560105691416695, dphi_il: 0.003900386335101834, dphi_k_st: -0.0876018512886805, dphi_a_st: 0.020197425189646987, dphi_a_sw: 0.004768579199900099, bias: -0.5782908772987038}
      swing_ankle: {phi_a_sw: 0.010703463516384416, dphi_a_sw: -0.14662088094050435, bias: 0.06365621665383514}
      hip_adduction: {phi_a_st: 0.16363634356647389, dphi_a_st: -0.06691709732063983, phi_roll: 0.0468686965157132, phi_yaw: -0.11055036938048458, phi_add: 0.14557208246698186, dphi_roll: 0.25401063178722855, dphi_yaw: 0.0735445513491387, dphi_add: -0.0967263934609408, bias: 0.1456517628776778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8805622507005727, inter_leg: 0.9358053997577193, stance_knee: 0.9984913353105518, swing_knee: 0.8435416316857101, stance_ankle: 1.1051502903397146, swing_ankle: 1.0419995756978402, hip_adduction: 0.883792490318656}
    pd_gains:
      upper_body: {kp: 36.91217256277651, kd: 1.1107973692828785}
      inter_leg: {kp: 28.118798086526002, kd: 0.25599846599946846}
      stance_knee: {kp: 39.57665580103981, kd: 1.2809748668927952}
      swing_knee: {kp: 2.772413070820762, kd: 0.058416225812381595}
      stance_ankle: {kp: 34.53224694291129, kd: 0.383896221577156}
      swing_ankle: {kp: 6.841538308370607, kd: 0.3919192446078503}
      hip_adduction: {kp: 15.371736695836104, kd: 1.045976664580337}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053875248053454054, phi_a_st: -0.4440745019795269, dphi_b: -0.04362979408734105, dphi_k_st: 0.11958702765060321, dphi_k_sw: 0.01168190465748738, dphi_a_st: 0.09654900963481099, bias: -0.49812762845919994}
      inter_leg: {phi_t_st: 0.06065843430229071, phi_il: 0.07704027826001902, phi_k_st: 0.03798492429426793, phi_k_sw: -0.15034696471996498, phi_a_st: 0.14474704189060794, dphi_il: -0.298071914199112, bias: 0.5537064489508132}
      stance_knee: {phi_k_st: -0.08568337125362907, dphi_k_st: 0.21412577896160784, bias: 0.08638141420237906}
      swing_knee: {phi_k_sw: 0.16576860156064052, dphi_k_sw: 0.03374967546202501, bias: -0.1891889739148018}
      stance_ankle: {phi_b: -0.07964327202328791, phi_k_st: -0.0040702505806765096, phi_a_st: 0.1737395377602284, phi_a_sw: 0.10709464745588114, dphi_t_st: 0.027874425513501517, dphi_il: 0.004747713846566737, dphi_k_st: -0.0371924470142139, dphi_a_st: -0.02801852184289092, dphi_a_sw: 0.017948168301598802, bias: -0.5835668507417896}
      swing_ankle: {phi_a_sw: 0.09128554286314587, dphi_a_sw: -0.14526209451896005, bias: 0.06979696174314093}
      hip_adduction: {phi_a_st: 0.16943643433810004, dphi_a_st: -0.06913647613660917, phi_roll: 0.055103995649386374, phi_yaw: -0.08288771136628646, phi_add: 0.1751750477936207, dphi_roll: 0.27636564511949263, dphi_yaw: 0.0444506217390658, dphi_add: -0.10766397434047521, bias: 0.17977780367661203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8961069732500254, inter_leg: 0.9517321945168667, stance_knee: 0.9694823395080588, swing_knee: 0.8290771892530274, stance_ankle: 1.0600850270032456, swing_ankle: 1.0387862494933222, hip_adduction: 0.8908514546399022}
    pd_gains:
      upper_body: {kp: 36.92972303792809, kd: 1.0972733425588015}
      inter_leg: {kp: 28.102746944222915, kd: 0.26471907818990953}
      stance_knee: {kp: 39.554478144116246, kd: 1.2393926456432538}
      swing_knee: {kp: 2.765189284509326, kd: 0.07050905765246546}
      stance_ankle: {kp: 34.55958499528586, kd: 0.3881392116159542}
      swing_ankle: {kp: 6.837138325662268, kd: 0.3966447250559994}
      hip_adduction: {kp: 15.368092441560256, kd: 1.0513508917782854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05471113236562633, phi_a_st: -0.42714133140986504, dphi_b: -0.04498234933990808, dphi_k_st: 0.08898712989838789, dphi_k_sw: 0.019660919147892898, dphi_a_st: 0.09807000223660046, bias: -0.4824593512138471}
      inter_leg: {phi_t_st: 0.07066391163477635, phi_il: 0.09000405612784174, phi_k_st: 0.01824936189488633, phi_k_sw: -0.12240864631472713, phi_a_st: 0.1350312274714194, dphi_il: -0.25651824336382395, bias: 0.5369601235060798}
      stance_knee: {phi_k_st: -0.08504904251044276, dphi_k_st: 0.21844770348208814, bias: 0.07159247431190918}
      swing_knee: {phi_k_sw: 0.17312144468779242, dphi_k_sw: 0.026001107833803088, bias: -0.17658880667851562}
      stance_ankle: {phi_b: -0.06993595051055296, phi_k_st: -0.004195635959263223, phi_a_st: 0.13476357666385033, phi_a_sw: 0.1037031971805734, dphi_t_st: 0.013467699337756338, dphi_il: 0.019177101646169308, dphi_k_st: -0.10432339883591053, dphi_a_st: 0.007129206799448921, dphi_a_sw: 0.007297301481239979, bias: -0.5822884756820483}
      swing_ankle: {phi_a_sw: 0.0757683355595572, dphi_a_sw: -0.11905776637741791, bias: 0.05307017041636108}
      hip_adduction: {phi_a_st: 0.14115451920055372, dphi_a_st: -0.04836800466138468, phi_roll: 0.03432967378835657, phi_yaw: -0.12824510934335118, phi_add: 0.16138222227860308, dphi_roll: 0.2534724002335045, dphi_yaw: 0.08339253923832883, dphi_add: -0.09469727605029532, bias: 0.16062825009033765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.893882860352389, inter_leg: 0.9524015116150114, stance_knee: 0.9919574922769785, swing_knee: 0.8353109850137738, stance_ankle: 1.1123064518849954, swing_ankle: 1.0425945868644428, hip_adduction: 0.8977269596859853}
    pd_gains:
      upper_body: {kp: 36.92105325903204, kd: 1.106658898145169}
      inter_leg: {kp: 28.111811366294997, kd: 0.2665947837834615}
      stance_knee: {kp: 39.55928516193127, kd: 1.287583223295459}
      swing_knee: {kp: 2.781283301740438, kd: 0.060411268424326404}
      stance_ankle: {kp: 34.54461818071846, kd: 0.3697358067380458}
      swing_ankle: {kp: 6.8185909394660325, kd: 0.3677957639280973}
      hip_adduction: {kp: 15.412070863192387, kd: 1.068048010159929}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04020758233180059, phi_a_st: -0.4006578202871053, dphi_b: -0.03389690749320715, dphi_k_st: 0.09636281413469219, dphi_k_sw: 0.025056799705029265, dphi_a_st: 0.10018957861461693, bias: -0.5039831822946828}
      inter_leg: {phi_t_st: 0.07534257346984277, phi_il: 0.07376671721115723, phi_k_st: 0.02173767006453764, phi_k_sw: -0.15622350483019914, phi_a_st: 0.13935612932475505, dphi_il: -0.2909395638347877, bias: 0.517824388349047}
      stance_knee: {phi_k_st: -0.06240763869056677, dphi_k_st: 0.20710604447431302, bias: 0.06845458480232641}
      swing_knee: {phi_k_sw: 0.1411662535195511, dphi_k_sw: 0.028381614655605725, bias: -0.1726854980765619}
      stance_ankle: {phi_b: -0.0771616662535297, phi_k_st: -0.004070200806925103, phi_a_st: 0.14334561279288588, phi_a_sw: 0.1205967913964497, dphi_t_st: 0.019384821704747132, dphi_il: -0.027305648174315144, dphi_k_st: -0.03225320867719408, dphi_a_st: 0.0319090897859042, dphi_a_sw: 0.0007881078982742307, bias: -0.5513337992610664}
      swing_ankle: {phi_a_sw: 0.012585902523721274, dphi_a_sw: -0.1381335725236643, bias: 0.07511740985865664}
      hip_adduction: {phi_a_st: 0.16737747370762635, dphi_a_st: -0.04444342286861235, phi_roll: 0.030659429845007097, phi_yaw: -0.09120886395160335, phi_add: 0.1729960574546346, dphi_roll: 0.23575573761895013, dphi_yaw: 0.038635060804978874, dphi_add: -0.11828187988355433, bias: 0.16646964605952178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8783738126776631, inter_leg: 0.9406632374860852, stance_knee: 0.9793439036860511, swing_knee: 0.8183280147390096, stance_ankle: 1.1368963601254745, swing_ankle: 1.0425338282724472, hip_adduction: 0.886034980523194}
    pd_gains:
      upper_body: {kp: 36.91928701363237, kd: 1.0950492004885535}
      inter_leg: {kp: 28.118562758335056, kd: 0.2534668333527623}
      stance_knee: {kp: 39.57224856025668, kd: 1.2440865218663308}
      swing_knee: {kp: 2.7662335653568, kd: 0.05944301470148377}
      stance_ankle: {kp: 34.51149531998505, kd: 0.36077515523510334}
      swing_ankle: {kp: 6.859212914011156, kd: 0.40425433457752774}
      hip_adduction: {kp: 15.37347994667975, kd: 1.03771787644899}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05943754061257254, phi_a_st: -0.41794400521576125, dphi_b: -0.060845436601085386, dphi_k_st: 0.11041976718077194, dphi_k_sw: 0.015860849935713708, dphi_a_st: 0.09844983921722217, bias: -0.5090005811605095}
      inter_leg: {phi_t_st: 0.057332947797905875, phi_il: 0.07575687393102767, phi_k_st: 0.038165602982148786, phi_k_sw: -0.15243803705529108, phi_a_st: 0.13121340860769917, dphi_il: -0.26583000002315155, bias: 0.5503936355395733}
      stance_knee: {phi_k_st: -0.08908278649733194, dphi_k_st: 0.20278935033836423, bias: 0.0887170908190703}
      swing_knee: {phi_k_sw: 0.16970539517832417, dphi_k_sw: 0.04703043667468365, bias: -0.17632136382467814}
      stance_ankle: {phi_b: -0.06748024864858101, phi_k_st: 0.001395435824262547, phi_a_st: 0.15428846283461115, phi_a_sw: 0.11183220144808487, dphi_t_st: -0.015741275604033173, dphi_il: 0.020333255860319137, dphi_k_st: -0.09551799304580266, dphi_a_st: 0.018140611283342968, dphi_a_sw: -0.0025142934057636175, bias: -0.5676538565626219}
      swing_ankle: {phi_a_sw: 0.018020044555013968, dphi_a_sw: -0.1255365951815812, bias: 0.07670975669424895}
      hip_adduction: {phi_a_st: 0.14320872208677726, dphi_a_st: -0.08189842304683441, phi_roll: 0.048910128659014986, phi_yaw: -0.11248923565025455, phi_add: 0.16720416096975524, dphi_roll: 0.2806824461266488, dphi_yaw: 0.06388758355024789, dphi_add: -0.0847367933608433, bias: 0.15040204410386246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8775672888233461, inter_leg: 0.9440344183403993, stance_knee: 1.0028337779174499, swing_knee: 0.8277194358835162, stance_ankle: 1.068964567500776, swing_ankle: 1.0362823900728382, hip_adduction: 0.8588214603392602}
    pd_gains:
      upper_body: {kp: 36.92269110543506, kd: 1.110606655206365}
      inter_leg: {kp: 28.100066516283988, kd: 0.264233772269901}
      stance_knee: {kp: 39.5672629321515, kd: 1.2620181152142544}
      swing_knee: {kp: 2.7651224751273276, kd: 0.06800012868382613}
      stance_ankle: {kp: 34.52632590338045, kd: 0.3747285321571188}
      swing_ankle: {kp: 6.843914524047936, kd: 0.4088220100126497}
      hip_adduction: {kp: 15.374924173580343, kd: 1.0518778964761022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055666695777114, phi_a_st: -0.4165133558162333, dphi_b: -0.05552323157365995, dphi_k_st: 0.12648094804996765, dphi_k_sw: 0.011103807562690133, dphi_a_st: 0.09358352038565425, bias: -0.49678772023641193}
      inter_leg: {phi_t_st: 0.06630263113224523, phi_il: 0.06920189322090138, phi_k_st: 0.03708546515515091, phi_k_sw: -0.15300122446533554, phi_a_st: 0.13505504033913301, dphi_il: -0.25836020487605327, bias: 0.5237532142336739}
      stance_knee: {phi_k_st: -0.08778044778434729, dphi_k_st: 0.20377068216486566, bias: 0.08317720730035452}
      swing_knee: {phi_k_sw: 0.1720031596995499, dphi_k_sw: 0.05062846727981429, bias: -0.18105028609092608}
      stance_ankle: {phi_b: -0.05571691000286826, phi_k_st: -0.010993361557630626, phi_a_st: 0.15813474247505274, phi_a_sw: 0.11003714236267191, dphi_t_st: -0.002965475900996291, dphi_il: 0.008379793563612983, dphi_k_st: -0.1058427137887781, dphi_a_st: 0.020143046853044286, dphi_a_sw: 0.02198202087447674, bias: -0.5712208442415563}
      swing_ankle: {phi_a_sw: 0.014122470568384199, dphi_a_sw: -0.12295851474794368, bias: 0.08124256292682729}
      hip_adduction: {phi_a_st: 0.15470158187817354, dphi_a_st: -0.06442471634449778, phi_roll: 0.04190700825001497, phi_yaw: -0.12062967566744814, phi_add: 0.18529738743044016, dphi_roll: 0.2752195905030451, dphi_yaw: 0.07488660412008173, dphi_add: -0.09277575422238302, bias: 0.16878256698506275}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8972820833658421, inter_leg: 0.939898193858613, stance_knee: 0.9983622332906098, swing_knee: 0.8338732838339946, stance_ankle: 1.0728794454551223, swing_ankle: 1.0326208898034988, hip_adduction: 0.8877519820153227}
    pd_gains:
      upper_body: {kp: 36.92996316048928, kd: 1.1005018771453745}
      inter_leg: {kp: 28.104123191603016, kd: 0.28550120252219624}
      stance_knee: {kp: 39.56199161890294, kd: 1.2570938500639826}
      swing_knee: {kp: 2.773791559546427, kd: 0.06453261739743696}
      stance_ankle: {kp: 34.53702979915222, kd: 0.3852559542714789}
      swing_ankle: {kp: 6.835091252364928, kd: 0.3641893591199399}
      hip_adduction: {kp: 15.402855223188057, kd: 1.069158275739918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051075471202231916, phi_a_st: -0.40855812834148175, dphi_b: -0.04259163282527008, dphi_k_st: 0.09138471950030169, dphi_k_sw: 0.021372928940530708, dphi_a_st: 0.12051481948466114, bias: -0.5075547419584702}
      inter_leg: {phi_t_st: 0.032558848805052415, phi_il: 0.059257832799004276, phi_k_st: 0.01656530163834185, phi_k_sw: -0.12761094146459043, phi_a_st: 0.15628052090489117, dphi_il: -0.2867626563062044, bias: 0.5291604079280456}
      stance_knee: {phi_k_st: -0.08235066147059497, dphi_k_st: 0.2487488687387319, bias: 0.06589843619461357}
      swing_knee: {phi_k_sw: 0.15437783785401266, dphi_k_sw: 0.03591446356146734, bias: -0.19727076282572623}
      stance_ankle: {phi_b: -0.06671236855194052, phi_k_st: -0.010766817972961423, phi_a_st: 0.15016298342991685, phi_a_sw: 0.11984722856221845, dphi_t_st: 0.02268182973621928, dphi_il: 0.0020380746796145365, dphi_k_st: -0.07797378901392153, dphi_a_st: 0.022514441389635848, dphi_a_sw: 0.020859858178486995, bias: -0.5844960144411997}
      swing_ankle: {phi_a_sw: 0.006328016770787914, dphi_a_sw: -0.1522664897475714, bias: 0.07967916251505328}
      hip_adduction: {phi_a_st: 0.12121446007583532, dphi_a_st: -0.05851185510605562, phi_roll: 0.060893307452156833, phi_yaw: -0.09002976200125724, phi_add: 0.15316002474964724, dphi_roll: 0.24203899714638497, dphi_yaw: 0.07366330218332694, dphi_add: -0.10232680765081446, bias: 0.16753837701918775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8987544266100839, inter_leg: 0.9690111074737254, stance_knee: 0.9722662760824975, swing_knee: 0.8503909783095849, stance_ankle: 1.0769361599722318, swing_ankle: 1.0231874364522175, hip_adduction: 0.8890361695827226}
    pd_gains:
      upper_body: {kp: 36.93201913447763, kd: 1.0992269800999686}
      inter_leg: {kp: 28.106909669847607, kd: 0.27073790220841326}
      stance_knee: {kp: 39.561021904787744, kd: 1.2542891982436588}
      swing_knee: {kp: 2.8099115369015695, kd: 0.041283320644200844}
      stance_ankle: {kp: 34.529634635985516, kd: 0.3644314049612328}
      swing_ankle: {kp: 6.819568877118988, kd: 0.39244230530717417}
      hip_adduction: {kp: 15.375168981675452, kd: 1.0427248739104984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05373660160371274, phi_a_st: -0.40883251009682225, dphi_b: -0.054306195410641696, dphi_k_st: 0.12016137159274251, dphi_k_sw: 0.02841665996027056, dphi_a_st: 0.10515321017683037, bias: -0.5006861003951331}
      inter_leg: {phi_t_st: 0.05893611782122307, phi_il: 0.09314660129171856, phi_k_st: 0.04002837647239953, phi_k_sw: -0.1497319144639685, phi_a_st: 0.1354886817679901, dphi_il: -0.29270273431267835, bias: 0.5515340609187036}
      stance_knee: {phi_k_st: -0.07798436706040095, dphi_k_st: 0.17396083666257775, bias: 0.0830183787725329}
      swing_knee: {phi_k_sw: 0.1757802286362644, dphi_k_sw: 0.04093259519130626, bias: -0.17627258337643875}
      stance_ankle: {phi_b: -0.06204091309872489, phi_k_st: 0.0009700054952374707, phi_a_st: 0.15457592564685646, phi_a_sw: 0.11613394351029514, dphi_t_st: -0.005935358542953692, dphi_il: -0.007300178402570063, dphi_k_st: -0.09029309572920607, dphi_a_st: 0.018898516448978053, dphi_a_sw: 0.012329445494684723, bias: -0.5694184593648488}
      swing_ankle: {phi_a_sw: 0.011492215711071674, dphi_a_sw: -0.1423425441891912, bias: 0.08118844313118823}
      hip_adduction: {phi_a_st: 0.14707969846965582, dphi_a_st: -0.06823395708382987, phi_roll: 0.050346125821642204, phi_yaw: -0.11491514685261887, phi_add: 0.14106547459484284, dphi_roll: 0.2730063993178397, dphi_yaw: 0.08206183224875262, dphi_add: -0.091250595223269, bias: 0.1541230830846212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9196324286887568, inter_leg: 0.9683904418359863, stance_knee: 0.9702080578874591, swing_knee: 0.8357453242395435, stance_ankle: 1.1002807994769004, swing_ankle: 1.037919841055536, hip_adduction: 0.8826673441081987}
    pd_gains:
      upper_body: {kp: 36.919225045958264, kd: 1.1051788696412865}
      inter_leg: {kp: 28.101967723823467, kd: 0.27947936483269614}
      stance_knee: {kp: 39.561644698748786, kd: 1.266724568363086}
      swing_knee: {kp: 2.7708824126456495, kd: 0.04878795937963153}
      stance_ankle: {kp: 34.53481371406494, kd: 0.3754925389324654}
      swing_ankle: {kp: 6.82168463123948, kd: 0.38419518690481236}
      hip_adduction: {kp: 15.39336578034632, kd: 1.0475943778251973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060488886598093206, phi_a_st: -0.416510052821999, dphi_b: -0.06194984866930002, dphi_k_st: 0.11629204597321581, dphi_k_sw: 0.013661848049092935, dphi_a_st: 0.10474605396832713, bias: -0.49359831739860516}
      inter_leg: {phi_t_st: 0.029107819759377936, phi_il: 0.09418502736357272, phi_k_st: 0.04897601721820311, phi_k_sw: -0.15362888688452583, phi_a_st: 0.14947393056268574, dphi_il: -0.27941459600409074, bias: 0.5288528446263842}
      stance_knee: {phi_k_st: -0.09304865811579435, dphi_k_st: 0.1950594102003172, bias: 0.08049493546431963}
      swing_knee: {phi_k_sw: 0.17456331513275763, dphi_k_sw: 0.07081195761338527, bias: -0.17092230727555321}
      stance_ankle: {phi_b: -0.07909240910937985, phi_k_st: -0.004054004407856211, phi_a_st: 0.17609113585013347, phi_a_sw: 0.11571217489381909, dphi_t_st: 0.0026983812551223847, dphi_il: 0.00375841027675378, dphi_k_st: -0.09222210111491894, dphi_a_st: 0.0039106353094920795, dphi_a_sw: 0.006860292826676495, bias: -0.5771964194280719}
      swing_ankle: {phi_a_sw: 0.10332982949519424, dphi_a_sw: -0.1179308428223351, bias: 0.048867710548673886}
      hip_adduction: {phi_a_st: 0.13507726744585066, dphi_a_st: -0.0737646952937156, phi_roll: 0.041772679370459365, phi_yaw: -0.12038083078220661, phi_add: 0.17031854583280245, dphi_roll: 0.24260575088471797, dphi_yaw: 0.08282431257478114, dphi_add: -0.12644957900944973, bias: 0.15260835420289115}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9134258216477361, inter_leg: 0.9561502698418605, stance_knee: 0.9722234075795756, swing_knee: 0.8245634844739081, stance_ankle: 1.063194868950048, swing_ankle: 1.0296911222170497, hip_adduction: 0.8849746037610979}
    pd_gains:
      upper_body: {kp: 36.92085519121735, kd: 1.0932953471981164}
      inter_leg: {kp: 28.10566477141966, kd: 0.27640262171434127}
      stance_knee: {kp: 39.56355528731983, kd: 1.2534225226224143}
      swing_knee: {kp: 2.771013100006211, kd: 0.07376389730008272}
      stance_ankle: {kp: 34.54956924394254, kd: 0.38122846544992356}
      swing_ankle: {kp: 6.832165799663124, kd: 0.39572985163261404}
      hip_adduction: {kp: 15.369631846031218, kd: 1.0604538945601956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05300383672991237, phi_a_st: -0.42097786823303956, dphi_b: -0.04515764127159485, dphi_k_st: 0.09448951956984357, dphi_k_sw: 0.024848970192783353, dphi_a_st: 0.09643903057170425, bias: -0.49755052026584373}
      inter_leg: {phi_t_st: 0.02924444755454348, phi_il: 0.0837670879286214, phi_k_st: 0.021659031656448117, phi_k_sw: -0.15105844919637348, phi_a_st: 0.14097386271198217, dphi_il: -0.26479124110635455, bias: 0.5238773102645994}
      stance_knee: {phi_k_st: -0.07756673543735514, dphi_k_st: 0.18977855598099605, bias: 0.06768544798899612}
      swing_knee: {phi_k_sw: 0.15364443057120852, dphi_k_sw: 0.0664519492921749, bias: -0.1644219232252842}
      stance_ankle: {phi_b: -0.07821554651273582, phi_k_st: -0.017576075174493472, phi_a_st: 0.14433676382805558, phi_a_sw: 0.1095697557096701, dphi_t_st: 0.019923363620757247, dphi_il: 0.02024529939304946, dphi_k_st: -0.09218483967410264, dphi_a_st: 0.011660189414304148, dphi_a_sw: 0.012277469393951818, bias: -0.5771098418048635}
      swing_ankle: {phi_a_sw: 0.08249742849180533, dphi_a_sw: -0.1154008207408634, bias: 0.06730153249400236}
      hip_adduction: {phi_a_st: 0.14244038795311545, dphi_a_st: -0.06292862066268744, phi_roll: 0.024254157936517546, phi_yaw: -0.12245307909795958, phi_add: 0.16286671213407794, dphi_roll: 0.23497752347383336, dphi_yaw: 0.08171822699716752, dphi_add: -0.114238723652184, bias: 0.17362700486240895}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8826840587472515, inter_leg: 0.9178348456225416, stance_knee: 1.0026825476925736, swing_knee: 0.8348974937581124, stance_ankle: 1.0695093571147238, swing_ankle: 1.0391108243090403, hip_adduction: 0.8782525132279759}
    pd_gains:
      upper_body: {kp: 36.916403797383715, kd: 1.121529238165019}
      inter_leg: {kp: 28.105286160357196, kd: 0.28444811282936366}
      stance_knee: {kp: 39.57183774920277, kd: 1.2780463908803665}
      swing_knee: {kp: 2.800356453821167, kd: 0.04592616424489372}
      stance_ankle: {kp: 34.52675712717726, kd: 0.37759783588139706}
      swing_ankle: {kp: 6.836056176460621, kd: 0.3828037812812682}
      hip_adduction: {kp: 15.388180929739239, kd: 1.051421643649552}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057471415663673045, phi_a_st: -0.4124416291935476, dphi_b: -0.05298667701146173, dphi_k_st: 0.12245212131658555, dphi_k_sw: 0.022998569888829316, dphi_a_st: 0.09855941280990715, bias: -0.497619931600604}
      inter_leg: {phi_t_st: 0.06565805745983926, phi_il: 0.07880773516736947, phi_k_st: 0.031653908792593215, phi_k_sw: -0.15263932458729057, phi_a_st: 0.1350716263181692, dphi_il: -0.29622494175115344, bias: 0.5539819395631979}
      stance_knee: {phi_k_st: -0.07851990666316547, dphi_k_st: 0.2066457437438235, bias: 0.09502365434841814}
      swing_knee: {phi_k_sw: 0.18479961445836654, dphi_k_sw: 0.03146575189039601, bias: -0.20442227644157285}
      stance_ankle: {phi_b: -0.06147107132987025, phi_k_st: 0.0020606540181147956, phi_a_st: 0.16989173014648012, phi_a_sw: 0.12263274802106974, dphi_t_st: 0.024401234262551794, dphi_il: 0.006229578147880665, dphi_k_st: -0.012827957009436227, dphi_a_st: 0.01919639921295608, dphi_a_sw: 0.022877359463864374, bias: -0.5735937576557283}
      swing_ankle: {phi_a_sw: 0.09557954579731047, dphi_a_sw: -0.1695887120819019, bias: 0.08946417388978167}
      hip_adduction: {phi_a_st: 0.18100712860494306, dphi_a_st: -0.05856282561133774, phi_roll: 0.05372942079619255, phi_yaw: -0.10516801856198116, phi_add: 0.14299758132668125, dphi_roll: 0.2698198288904558, dphi_yaw: 0.038705780696277496, dphi_add: -0.10419541930600963, bias: 0.15373571086476798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168120029995035, inter_leg: 0.947191512308808, stance_knee: 0.9839939657497737, swing_knee: 0.8230413094902417, stance_ankle: 1.083820086683425, swing_ankle: 1.0268260640797444, hip_adduction: 0.8795606607771904}
    pd_gains:
      upper_body: {kp: 36.91755984075359, kd: 1.1034409674317562}
      inter_leg: {kp: 28.094339975622514, kd: 0.2525709727921822}
      stance_knee: {kp: 39.5699214179773, kd: 1.2562543516860074}
      swing_knee: {kp: 2.7692371081403455, kd: 0.04118881250229779}
      stance_ankle: {kp: 34.5418045722025, kd: 0.3715304607258894}
      swing_ankle: {kp: 6.826627862598054, kd: 0.4040858340488751}
      hip_adduction: {kp: 15.391423977758839, kd: 1.0446522832128964}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05945783108585092, phi_a_st: -0.41155757025916845, dphi_b: -0.04427254812103226, dphi_k_st: 0.11192960287879533, dphi_k_sw: 0.017170900919313403, dphi_a_st: 0.0987784142543561, bias: -0.4919902752820352}
      inter_leg: {phi_t_st: 0.062296167699195534, phi_il: 0.07753512315138442, phi_k_st: 0.050091799925754917, phi_k_sw: -0.16151306796194645, phi_a_st: 0.140947121623566, dphi_il: -0.29837653258272484, bias: 0.5360879690196589}
      stance_knee: {phi_k_st: -0.09384550683391871, dphi_k_st: 0.18133256648346568, bias: 0.08675062527721318}
      swing_knee: {phi_k_sw: 0.17288828525241023, dphi_k_sw: 0.07134805661302829, bias: -0.17721795616400066}
      stance_ankle: {phi_b: -0.06243734919515114, phi_k_st: -0.005789631377279747, phi_a_st: 0.16060500570009098, phi_a_sw: 0.11980004483319623, dphi_t_st: 0.002575601340565326, dphi_il: 0.011792200238942124, dphi_k_st: -0.08951988816336859, dphi_a_st: -0.020552251884387106, dphi_a_sw: 0.019539999913895705, bias: -0.569296235613278}
      swing_ankle: {phi_a_sw: 0.10035613259171047, dphi_a_sw: -0.1093350014466912, bias: 0.053620050457853605}
      hip_adduction: {phi_a_st: 0.15313973761875554, dphi_a_st: -0.07013542817588628, phi_roll: 0.041142215340248686, phi_yaw: -0.11327228608121297, phi_add: 0.16542335292017638, dphi_roll: 0.24981060097324104, dphi_yaw: 0.06745121421047393, dphi_add: -0.13277527050902668, bias: 0.1544407787164572}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8762333506190539, inter_leg: 0.9467021914747282, stance_knee: 1.0071536845580475, swing_knee: 0.8346737503546978, stance_ankle: 1.0869994517872419, swing_ankle: 1.0357552195481479, hip_adduction: 0.8676951214546798}
    pd_gains:
      upper_body: {kp: 36.918064062887126, kd: 1.1065861572379847}
      inter_leg: {kp: 28.09116590187081, kd: 0.26105575685180926}
      stance_knee: {kp: 39.55955535150225, kd: 1.2485247930398835}
      swing_knee: {kp: 2.776060600978955, kd: 0.05863641924942776}
      stance_ankle: {kp: 34.53151133864908, kd: 0.3710275203534965}
      swing_ankle: {kp: 6.855931068195466, kd: 0.4070685136964838}
      hip_adduction: {kp: 15.371385359581222, kd: 1.0431239429266648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06254664484493153, phi_a_st: -0.4142839846796754, dphi_b: -0.06229483224619393, dphi_k_st: 0.11747435935702974, dphi_k_sw: 0.015776469737215235, dphi_a_st: 0.08377194230529646, bias: -0.5012739782135345}
      inter_leg: {phi_t_st: 0.06425702067109089, phi_il: 0.07901512614745235, phi_k_st: 0.029165842371048772, phi_k_sw: -0.14713857646921158, phi_a_st: 0.13928719897510572, dphi_il: -0.2592652711893196, bias: 0.5330727867705567}
      stance_knee: {phi_k_st: -0.08245092960535914, dphi_k_st: 0.18967350789953613, bias: 0.07876620486896571}
      swing_knee: {phi_k_sw: 0.1794402147725582, dphi_k_sw: 0.047149051660474436, bias: -0.18167460455544507}
      stance_ankle: {phi_b: -0.07641216720650408, phi_k_st: 0.004750924338162854, phi_a_st: 0.1519791272353643, phi_a_sw: 0.11514826134612646, dphi_t_st: 0.005649105220382242, dphi_il: 0.00833268257304189, dphi_k_st: -0.10214950781425557, dphi_a_st: 0.018775220351417012, dphi_a_sw: 0.01406794916967672, bias: -0.5661236813354074}
      swing_ankle: {phi_a_sw: 0.00814973394668114, dphi_a_sw: -0.11989423807739623, bias: 0.0830895101192155}
      hip_adduction: {phi_a_st: 0.1484164301630644, dphi_a_st: -0.06186947620471283, phi_roll: 0.05076970453666892, phi_yaw: -0.11983765511340591, phi_add: 0.17212253880606243, dphi_roll: 0.2709021109679466, dphi_yaw: 0.08708055184629268, dphi_add: -0.10620979732498206, bias: 0.16367419261983818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8849533365345581, inter_leg: 0.9621721183447892, stance_knee: 1.003955833249608, swing_knee: 0.8260033937236411, stance_ankle: 1.0505285352544818, swing_ankle: 1.0197280928384271, hip_adduction: 0.8920090571737148}
    pd_gains:
      upper_body: {kp: 36.92303123546376, kd: 1.098961844154156}
      inter_leg: {kp: 28.124804270056735, kd: 0.2609795042498044}
      stance_knee: {kp: 39.556453693889694, kd: 1.3352077363361046}
      swing_knee: {kp: 2.7995637294291273, kd: 0.0580126766622236}
      stance_ankle: {kp: 34.54599644357482, kd: 0.36753242235947703}
      swing_ankle: {kp: 6.834572347276996, kd: 0.37916559478539424}
      hip_adduction: {kp: 15.399736651442645, kd: 1.0493198257477707}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04893413984577688, phi_a_st: -0.4409080502133565, dphi_b: -0.05471339573164431, dphi_k_st: 0.11206789206184571, dphi_k_sw: 0.017060113232133033, dphi_a_st: 0.0993160209354739, bias: -0.5112260976761938}
      inter_leg: {phi_t_st: 0.04292986317319811, phi_il: 0.07659122572429418, phi_k_st: 0.022551204325886396, phi_k_sw: -0.1297336469846848, phi_a_st: 0.1227439024101339, dphi_il: -0.25799245009003663, bias: 0.5363492651074305}
      stance_knee: {phi_k_st: -0.08947514186572714, dphi_k_st: 0.21118342340398313, bias: 0.08046139536343082}
      swing_knee: {phi_k_sw: 0.13420496270964777, dphi_k_sw: 0.05674403429897254, bias: -0.18332944243306362}
      stance_ankle: {phi_b: -0.08935797710313878, phi_k_st: -0.007542510855857231, phi_a_st: 0.16159050197669234, phi_a_sw: 0.10777687274231096, dphi_t_st: -0.0024246536670277986, dphi_il: 0.0018778438377127682, dphi_k_st: -0.10022029784886362, dphi_a_st: -0.030269460991237757, dphi_a_sw: 0.007229658961880202, bias: -0.594331951956015}
      swing_ankle: {phi_a_sw: -0.013953821923558329, dphi_a_sw: -0.12795527682372845, bias: 0.07632464178526725}
      hip_adduction: {phi_a_st: 0.16797215196434873, dphi_a_st: -0.04637186455888413, phi_roll: 0.050817728959527374, phi_yaw: -0.08594524000147138, phi_add: 0.18681192365993596, dphi_roll: 0.2709908955613812, dphi_yaw: 0.07586790465724481, dphi_add: -0.09609921828479945, bias: 0.16004421557466647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.892600463185817, inter_leg: 0.9832739574638723, stance_knee: 0.9880600439950339, swing_knee: 0.8338732838339946, stance_ankle: 1.0727396154589106, swing_ankle: 1.0326208898034988, hip_adduction: 0.8877519820153227}
    pd_gains:
      upper_body: {kp: 36.92996316048928, kd: 1.0923824965969866}
      inter_leg: {kp: 28.12411814797985, kd: 0.2659759033712372}
      stance_knee: {kp: 39.56199161890294, kd: 1.2385658924617031}
      swing_knee: {kp: 2.85913445842991, kd: 0.06453261739743696}
      stance_ankle: {kp: 34.4854790403635, kd: 0.3959819829190541}
      swing_ankle: {kp: 6.835091252364928, kd: 0.3641893591199399}
      hip_adduction: {kp: 15.368483620058576, kd: 1.0340985249517967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051075471202231916, phi_a_st: -0.404254356627458, dphi_b: -0.04102392781396352, dphi_k_st: 0.1397601987450277, dphi_k_sw: 0.013006046829866096, dphi_a_st: 0.09137013583428252, bias: -0.5001559754879875}
      inter_leg: {phi_t_st: 0.06739959772220426, phi_il: 0.07218587271225872, phi_k_st: 0.01656530163834185, phi_k_sw: -0.11238016748513589, phi_a_st: 0.1388198286536633, dphi_il: -0.2867626563062044, bias: 0.5544140063937715}
      stance_knee: {phi_k_st: -0.07824399198794676, dphi_k_st: 0.24314482613114496, bias: 0.08942298036335526}
      swing_knee: {phi_k_sw: 0.15437783785401266, dphi_k_sw: 0.03591446356146734, bias: -0.19485898296537796}
      stance_ankle: {phi_b: -0.08158564240666555, phi_k_st: -0.006806160388618516, phi_a_st: 0.15333629033829196, phi_a_sw: 0.11984722856221845, dphi_t_st: 0.024386584139967984, dphi_il: 0.004982004035483005, dphi_k_st: -0.08565755911547834, dphi_a_st: 0.006457305826757271, dphi_a_sw: 0.021665388266172172, bias: -0.5844960144411997}
      swing_ankle: {phi_a_sw: 0.01060175365637494, dphi_a_sw: -0.15079315461539444, bias: 0.05169031197102323}
      hip_adduction: {phi_a_st: 0.12121446007583532, dphi_a_st: -0.05851185510605562, phi_roll: 0.03815113962233569, phi_yaw: -0.0901599504472193, phi_add: 0.19128469751151822, dphi_roll: 0.2512749394587694, dphi_yaw: 0.06951579437242596, dphi_add: -0.09864218404485724, bias: 0.1560617070905946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080047279928378, inter_leg: 0.979036688584608, stance_knee: 0.99223946799254, swing_knee: 0.8433445111288639, stance_ankle: 1.0752911873224065, swing_ankle: 1.05335279830373, hip_adduction: 0.9110749886989306}
    pd_gains:
      upper_body: {kp: 36.90629032745711, kd: 1.1069250941793078}
      inter_leg: {kp: 28.092752743486326, kd: 0.2701011773189699}
      stance_knee: {kp: 39.54971117167295, kd: 1.3455672789486341}
      swing_knee: {kp: 2.8686473461902073, kd: 0.05070939817045865}
      stance_ankle: {kp: 34.467459010389184, kd: 0.38834119170599996}
      swing_ankle: {kp: 6.858542663315215, kd: 0.37387989417856066}
      hip_adduction: {kp: 15.437822787147178, kd: 1.0646833462102987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05010306927297633, phi_a_st: -0.421737523019976, dphi_b: -0.03057073311159444, dphi_k_st: 0.13996520870263784, dphi_k_sw: 0.013269160833433269, dphi_a_st: 0.09309857229761664, bias: -0.49889143467419933}
      inter_leg: {phi_t_st: 0.03583334735984771, phi_il: 0.09415034536331898, phi_k_st: 0.014424857601127439, phi_k_sw: -0.1209574241688433, phi_a_st: 0.12934454993761776, dphi_il: -0.2823471662810832, bias: 0.5247246296097481}
      stance_knee: {phi_k_st: -0.07768189735533063, dphi_k_st: 0.18191339591151315, bias: 0.06986984363567476}
      swing_knee: {phi_k_sw: 0.15677712936381122, dphi_k_sw: 0.07878317972632352, bias: -0.18686103899452844}
      stance_ankle: {phi_b: -0.07572761444472387, phi_k_st: 0.0038474885467781753, phi_a_st: 0.18289588151143246, phi_a_sw: 0.10897349521202679, dphi_t_st: 0.04077239935573872, dphi_il: -0.023359143645177594, dphi_k_st: -0.09243581963120569, dphi_a_st: 0.00798355782268323, dphi_a_sw: 0.01838920776375358, bias: -0.5511933043747869}
      swing_ankle: {phi_a_sw: 0.029622834823584177, dphi_a_sw: -0.14060722272641113, bias: 0.038462938951699506}
      hip_adduction: {phi_a_st: 0.16825667127445437, dphi_a_st: -0.058412928954353745, phi_roll: 0.04574509247059083, phi_yaw: -0.0947455476774854, phi_add: 0.19195518886313775, dphi_roll: 0.24682081173688944, dphi_yaw: 0.07149674180359664, dphi_add: -0.09343028105173563, bias: 0.15083872906218662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9085496614858203, inter_leg: 0.9709366102277258, stance_knee: 0.9822002048625125, swing_knee: 0.8505958434729396, stance_ankle: 1.085983109585466, swing_ankle: 1.0316122530788019, hip_adduction: 0.8819129421561536}
    pd_gains:
      upper_body: {kp: 36.931003958241284, kd: 1.1021434391168528}
      inter_leg: {kp: 28.105813076413696, kd: 0.26689999740999676}
      stance_knee: {kp: 39.52161081181777, kd: 1.2775176030925353}
      swing_knee: {kp: 2.801843685570409, kd: 0.054281703657988324}
      stance_ankle: {kp: 34.535337517168, kd: 0.3658686189374049}
      swing_ankle: {kp: 6.823941866087572, kd: 0.36276091389773585}
      hip_adduction: {kp: 15.377641512831788, kd: 1.070582342288304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04971661992316695, phi_a_st: -0.43240616709264423, dphi_b: -0.030808959907767317, dphi_k_st: 0.11698391529338807, dphi_k_sw: 0.012113099473077264, dphi_a_st: 0.10743422848836913, bias: -0.4999341886835411}
      inter_leg: {phi_t_st: 0.054778979099443625, phi_il: 0.08691267695327726, phi_k_st: 0.01915145012727481, phi_k_sw: -0.1529706773578358, phi_a_st: 0.13553717143371669, dphi_il: -0.28272728820029963, bias: 0.5528119098410385}
      stance_knee: {phi_k_st: -0.07379087610995272, dphi_k_st: 0.17813140488348592, bias: 0.08002362038796514}
      swing_knee: {phi_k_sw: 0.17363397511247328, dphi_k_sw: 0.04254216352724321, bias: -0.19611426848789146}
      stance_ankle: {phi_b: -0.07526923474259574, phi_k_st: -0.0021015062548951813, phi_a_st: 0.16647002327451524, phi_a_sw: 0.12051799887580358, dphi_t_st: -0.00814985898693412, dphi_il: -0.0020357806783218753, dphi_k_st: -0.08114344965650636, dphi_a_st: 0.011564267482544759, dphi_a_sw: 0.004070499756696336, bias: -0.5654652172753745}
      swing_ankle: {phi_a_sw: 0.006513226934293919, dphi_a_sw: -0.13836241266436852, bias: 0.07289903329163921}
      hip_adduction: {phi_a_st: 0.15514982529094565, dphi_a_st: -0.07013004367292854, phi_roll: 0.043528309989848725, phi_yaw: -0.09049233965394898, phi_add: 0.13987942213762206, dphi_roll: 0.27086971356652967, dphi_yaw: 0.05825981334699458, dphi_add: -0.12910043668177495, bias: 0.137806754320542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8709624560877418, inter_leg: 0.9392879415175274, stance_knee: 1.003508134333667, swing_knee: 0.8249919641628707, stance_ankle: 1.082807790773729, swing_ankle: 1.0379331537519845, hip_adduction: 0.8788810084436048}
    pd_gains:
      upper_body: {kp: 36.912873782978906, kd: 1.1103664476391846}
      inter_leg: {kp: 28.100536692630943, kd: 0.2652600220078431}
      stance_knee: {kp: 39.56254833309774, kd: 1.2698179337043953}
      swing_knee: {kp: 2.7794442106333648, kd: 0.07015495839786674}
      stance_ankle: {kp: 34.530916399658416, kd: 0.3787901789143166}
      swing_ankle: {kp: 6.840268106230519, kd: 0.36003171882467716}
      hip_adduction: {kp: 15.36820554150786, kd: 1.0368125909770733}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0399586033074383, phi_a_st: -0.3984838191266398, dphi_b: -0.04243825498983468, dphi_k_st: 0.11981764326051193, dphi_k_sw: 0.02731310595273008, dphi_a_st: 0.09159755574392879, bias: -0.517414546566879}
      inter_leg: {phi_t_st: 0.04573464137733676, phi_il: 0.07075776376186668, phi_k_st: 0.03141456175613009, phi_k_sw: -0.14394183638997338, phi_a_st: 0.1322106032718179, dphi_il: -0.2861160622992065, bias: 0.5292094013166964}
      stance_knee: {phi_k_st: -0.07657119097327132, dphi_k_st: 0.22830806091771894, bias: 0.09016303201831932}
      swing_knee: {phi_k_sw: 0.1650041916926139, dphi_k_sw: 0.04359403751762832, bias: -0.17881292762224524}
      stance_ankle: {phi_b: -0.06019090486632309, phi_k_st: 0.01158465757871334, phi_a_st: 0.14682568285105846, phi_a_sw: 0.1155700929161732, dphi_t_st: 0.023354761262388803, dphi_il: 0.0061285716833341785, dphi_k_st: -0.10537131434110851, dphi_a_st: -0.010917574494948297, dphi_a_sw: 0.02024484830307875, bias: -0.5765280913804928}
      swing_ankle: {phi_a_sw: 0.008577874547832022, dphi_a_sw: -0.11794463641590279, bias: 0.09097614498224045}
      hip_adduction: {phi_a_st: 0.12602054058058434, dphi_a_st: -0.06003644683024588, phi_roll: 0.04146409478744182, phi_yaw: -0.1113722511172879, phi_add: 0.17965516585776567, dphi_roll: 0.2844799923409103, dphi_yaw: 0.08564889893385938, dphi_add: -0.12320464332343481, bias: 0.14944643348959186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8951449460127646, inter_leg: 0.9432266032400637, stance_knee: 1.0034206213987131, swing_knee: 0.8482816424338135, stance_ankle: 1.0704604551485701, swing_ankle: 1.0524444993781994, hip_adduction: 0.9050308611490953}
    pd_gains:
      upper_body: {kp: 36.912443552676066, kd: 1.1016339979804408}
      inter_leg: {kp: 28.106428942670195, kd: 0.27239081229775314}
      stance_knee: {kp: 39.55308647385688, kd: 1.349700711079989}
      swing_knee: {kp: 2.768099321094751, kd: 0.047617853531515576}
      stance_ankle: {kp: 34.47519032438215, kd: 0.3874036331180392}
      swing_ankle: {kp: 6.839285522469096, kd: 0.3702177774100581}
      hip_adduction: {kp: 15.442435618753386, kd: 1.0305077155004703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06497645492594484, phi_a_st: -0.4272826455954083, dphi_b: -0.04939167650348407, dphi_k_st: 0.14834757587739825, dphi_k_sw: 0.001433527550924782, dphi_a_st: 0.09655978761920203, bias: -0.49639717526299204}
      inter_leg: {phi_t_st: 0.057003987656545754, phi_il: 0.09292529153222631, phi_k_st: 0.03395035222290781, phi_k_sw: -0.11861622800221563, phi_a_st: 0.13322661509549352, dphi_il: -0.25665725544931545, bias: 0.5308149558370292}
      stance_knee: {phi_k_st: -0.10190086956508662, dphi_k_st: 0.19033508764560625, bias: 0.08949165033844109}
      swing_knee: {phi_k_sw: 0.18109880143250492, dphi_k_sw: 0.07753068910712402, bias: -0.1736735294020734}
      stance_ankle: {phi_b: -0.0663432946993556, phi_k_st: -0.006397671529857341, phi_a_st: 0.16110930275104957, phi_a_sw: 0.11321933584006008, dphi_t_st: -0.008717811462634341, dphi_il: 0.010560485359591748, dphi_k_st: -0.09844818980164304, dphi_a_st: -0.015330433705932001, dphi_a_sw: 0.02661252857980442, bias: -0.5614841031934806}
      swing_ankle: {phi_a_sw: 0.007348447568908193, dphi_a_sw: -0.1330729055984518, bias: 0.0531666950662348}
      hip_adduction: {phi_a_st: 0.1673103930887559, dphi_a_st: -0.050382703485135974, phi_roll: 0.03277149162483954, phi_yaw: -0.11687737937676472, phi_add: 0.18543732905267288, dphi_roll: 0.27978825899958054, dphi_yaw: 0.07897822589940809, dphi_add: -0.10139795564234537, bias: 0.15608212769010077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8999435029438018, inter_leg: 0.9757307571419245, stance_knee: 1.0029310596190875, swing_knee: 0.8521640223051377, stance_ankle: 1.075869193563011, swing_ankle: 1.054584460646307, hip_adduction: 0.9091986300567871}
    pd_gains:
      upper_body: {kp: 36.92041393339011, kd: 1.0981232507985546}
      inter_leg: {kp: 28.107873795519783, kd: 0.27052987494545633}
      stance_knee: {kp: 39.563740692935966, kd: 1.357369148772658}
      swing_knee: {kp: 2.808551172240468, kd: 0.05828758062372046}
      stance_ankle: {kp: 34.468727685726826, kd: 0.35901462813396584}
      swing_ankle: {kp: 6.870929933646617, kd: 0.3676448858117341}
      hip_adduction: {kp: 15.448776924483271, kd: 1.061596353375412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05409218385877149, phi_a_st: -0.4160930824757001, dphi_b: -0.052977940852334295, dphi_k_st: 0.14564679549255605, dphi_k_sw: 0.02195961288765033, dphi_a_st: 0.0867701176677979, bias: -0.5011105175905844}
      inter_leg: {phi_t_st: 0.053655114620943065, phi_il: 0.07899330511052069, phi_k_st: 0.014419364048099133, phi_k_sw: -0.11553058606269687, phi_a_st: 0.13679408567559845, dphi_il: -0.28770442740289814, bias: 0.5410780581626542}
      stance_knee: {phi_k_st: -0.08189696653663385, dphi_k_st: 0.18267834436299626, bias: 0.05697715219779065}
      swing_knee: {phi_k_sw: 0.1321400917296288, dphi_k_sw: 0.07488386139731644, bias: -0.20665810483218378}
      stance_ankle: {phi_b: -0.07125349492982444, phi_k_st: 0.0016035975178400321, phi_a_st: 0.18368526788614253, phi_a_sw: 0.11262213804279123, dphi_t_st: 0.026125501302541602, dphi_il: -0.02084525384532336, dphi_k_st: -0.09654018858931493, dphi_a_st: 0.0002376412364182665, dphi_a_sw: 0.02068149889215951, bias: -0.5850128266753423}
      swing_ankle: {phi_a_sw: 0.023414260822354916, dphi_a_sw: -0.14037204236894282, bias: 0.04993114702360482}
      hip_adduction: {phi_a_st: 0.17163144794442425, dphi_a_st: -0.06951718611705672, phi_roll: 0.020453001467559878, phi_yaw: -0.09919822068696954, phi_add: 0.14353496761871334, dphi_roll: 0.2548150036384565, dphi_yaw: 0.07124961367677028, dphi_add: -0.12386820769478468, bias: 0.15766730057126027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8763631446828319, inter_leg: 0.9417505403656619, stance_knee: 0.9979788352530706, swing_knee: 0.8073578345017152, stance_ankle: 1.0696548953811407, swing_ankle: 1.0360649077197428, hip_adduction: 0.865741940999026}
    pd_gains:
      upper_body: {kp: 36.91171207804013, kd: 1.111854410482161}
      inter_leg: {kp: 28.097606082727822, kd: 0.2736857538683522}
      stance_knee: {kp: 39.55815900437576, kd: 1.3489258425499884}
      swing_knee: {kp: 2.771905792033548, kd: 0.0664441582225421}
      stance_ankle: {kp: 34.48078205189643, kd: 0.40377293184814134}
      swing_ankle: {kp: 6.858717100227942, kd: 0.3676236945178552}
      hip_adduction: {kp: 15.433736719229596, kd: 1.044516596655353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06809355473979718, phi_a_st: -0.39817714588475334, dphi_b: -0.05314695386769485, dphi_k_st: 0.11570057096075347, dphi_k_sw: 0.005065018134051533, dphi_a_st: 0.08297885427192651, bias: -0.4878001962586423}
      inter_leg: {phi_t_st: 0.06913688975006192, phi_il: 0.06693312133468855, phi_k_st: 0.03320052709387927, phi_k_sw: -0.15489789907572798, phi_a_st: 0.1329343243619654, dphi_il: -0.2690569613126267, bias: 0.5319303658999319}
      stance_knee: {phi_k_st: -0.07653682777552132, dphi_k_st: 0.23417529294565187, bias: 0.0839753305629549}
      swing_knee: {phi_k_sw: 0.1782456323162628, dphi_k_sw: 0.05306324469683755, bias: -0.17881194962550095}
      stance_ankle: {phi_b: -0.0707051497289139, phi_k_st: 0.00571437697141694, phi_a_st: 0.15781667130755864, phi_a_sw: 0.12388102709589194, dphi_t_st: -0.0021509671566034214, dphi_il: -0.022484528583951037, dphi_k_st: -0.0985402553099766, dphi_a_st: 0.013426027524532343, dphi_a_sw: 0.0210236348248051, bias: -0.5704948458540853}
      swing_ankle: {phi_a_sw: 0.006006879301683208, dphi_a_sw: -0.1116848257777312, bias: 0.056760312186477264}
      hip_adduction: {phi_a_st: 0.18777260562924503, dphi_a_st: -0.061137614033675146, phi_roll: 0.03735153673352773, phi_yaw: -0.11162389884045613, phi_add: 0.1716930691438438, dphi_roll: 0.2730999000880751, dphi_yaw: 0.07460308679082002, dphi_add: -0.10897421031748877, bias: 0.15169958237134296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8813335550452375, inter_leg: 0.9366616321425235, stance_knee: 1.0038253405768789, swing_knee: 0.8478292712078463, stance_ankle: 1.065057333060122, swing_ankle: 1.0401514414970496, hip_adduction: 0.887645527959541}
    pd_gains:
      upper_body: {kp: 36.902832185655114, kd: 1.1079781389711252}
      inter_leg: {kp: 28.116380362635972, kd: 0.26403442646208325}
      stance_knee: {kp: 39.56070624132757, kd: 1.2957590087448414}
      swing_knee: {kp: 2.7813525009759217, kd: 0.05114602482342512}
      stance_ankle: {kp: 34.53011090425524, kd: 0.3928188665487128}
      swing_ankle: {kp: 6.838199486496814, kd: 0.3898633884392471}
      hip_adduction: {kp: 15.368274579795703, kd: 1.0489801420278808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05336385100154869, phi_a_st: -0.4436415589337179, dphi_b: -0.04119004928206862, dphi_k_st: 0.11622139443147315, dphi_k_sw: 0.010480361230514084, dphi_a_st: 0.08778236229295021, bias: -0.4926392973672656}
      inter_leg: {phi_t_st: 0.050193735244393314, phi_il: 0.030294061333308295, phi_k_st: 0.04012865012102511, phi_k_sw: -0.15482526830067292, phi_a_st: 0.14399640143193188, dphi_il: -0.29951525226549347, bias: 0.5394708283388485}
      stance_knee: {phi_k_st: -0.08335439915723625, dphi_k_st: 0.20868996860584865, bias: 0.08730449208137048}
      swing_knee: {phi_k_sw: 0.1675130126510754, dphi_k_sw: 0.036272184048518216, bias: -0.18973045905438377}
      stance_ankle: {phi_b: -0.06145139093875651, phi_k_st: 0.011281903484355519, phi_a_st: 0.1606556281030759, phi_a_sw: 0.1323159578227864, dphi_t_st: 0.02049415680581207, dphi_il: -0.03327036037025877, dphi_k_st: -0.03425888156045325, dphi_a_st: -0.02077920808221182, dphi_a_sw: 0.010209627370853118, bias: -0.5849395761557465}
      swing_ankle: {phi_a_sw: 0.09616832543453063, dphi_a_sw: -0.13901845370401084, bias: 0.07322501344589794}
      hip_adduction: {phi_a_st: 0.17252505342344915, dphi_a_st: -0.06936181297190014, phi_roll: 0.05140989566553977, phi_yaw: -0.12519364133434413, phi_add: 0.17412307121176684, dphi_roll: 0.2792869775802149, dphi_yaw: 0.06920431994788394, dphi_add: -0.11022423210077635, bias: 0.1513221611434651}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.882392245605535, inter_leg: 0.9318158698500452, stance_knee: 1.0103244943195662, swing_knee: 0.8361562880658604, stance_ankle: 1.0610949675111723, swing_ankle: 1.037133441450273, hip_adduction: 0.8834837706133403}
    pd_gains:
      upper_body: {kp: 36.9099145277237, kd: 1.1097596382165593}
      inter_leg: {kp: 28.108883424923928, kd: 0.2626942138588379}
      stance_knee: {kp: 39.5536776650189, kd: 1.280259145522677}
      swing_knee: {kp: 2.775610216412469, kd: 0.06785545819911477}
      stance_ankle: {kp: 34.503126925202025, kd: 0.38479182428604786}
      swing_ankle: {kp: 6.832437970644272, kd: 0.390824773012094}
      hip_adduction: {kp: 15.364335314314927, kd: 1.0463934364816312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06203697627937123, phi_a_st: -0.4494387786788302, dphi_b: -0.05246059731591902, dphi_k_st: 0.12440609520923454, dphi_k_sw: 0.009992456604335476, dphi_a_st: 0.10685618835726535, bias: -0.5094872321447549}
      inter_leg: {phi_t_st: 0.057331280165700424, phi_il: 0.03558840155024583, phi_k_st: 0.04052483699711255, phi_k_sw: -0.1518004753768751, phi_a_st: 0.12206357577868567, dphi_il: -0.26721164412654885, bias: 0.5574967703189567}
      stance_knee: {phi_k_st: -0.07675221655216259, dphi_k_st: 0.21421107197013986, bias: 0.07673042082079944}
      swing_knee: {phi_k_sw: 0.16813554318113688, dphi_k_sw: 0.0523383037675326, bias: -0.1869142646231367}
      stance_ankle: {phi_b: -0.0757587958767528, phi_k_st: 0.01341635287767606, phi_a_st: 0.1588540972346211, phi_a_sw: 0.12940781241828103, dphi_t_st: -0.017518742840944256, dphi_il: -0.017659717456115727, dphi_k_st: -0.1040743901617344, dphi_a_st: 0.01341372851341073, dphi_a_sw: 0.0036101198222247975, bias: -0.577148944109037}
      swing_ankle: {phi_a_sw: 0.09296335322939406, dphi_a_sw: -0.12245366196706214, bias: 0.0678593479234528}
      hip_adduction: {phi_a_st: 0.1742892506943164, dphi_a_st: -0.08299983193662001, phi_roll: 0.055108718811582726, phi_yaw: -0.12454875908584273, phi_add: 0.17498477009045296, dphi_roll: 0.27408700336507585, dphi_yaw: 0.05257345832732986, dphi_add: -0.10734121880512466, bias: 0.14884942274215313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8975038035880023, inter_leg: 0.9756956758024308, stance_knee: 0.9794567110048008, swing_knee: 0.8420540734918898, stance_ankle: 1.0735243608935077, swing_ankle: 1.024005044642068, hip_adduction: 0.883919195052089}
    pd_gains:
      upper_body: {kp: 36.92116032052327, kd: 1.0933687887397041}
      inter_leg: {kp: 28.11112728567901, kd: 0.27745568478844607}
      stance_knee: {kp: 39.556792174634175, kd: 1.2416054514805774}
      swing_knee: {kp: 2.765055962202103, kd: 0.047869097421008026}
      stance_ankle: {kp: 34.50487884911704, kd: 0.3603053869337287}
      swing_ankle: {kp: 6.857859124350396, kd: 0.40112596009328194}
      hip_adduction: {kp: 15.395965084369234, kd: 1.05226414035608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053255165571909555, phi_a_st: -0.4133042973440177, dphi_b: -0.0668286576064023, dphi_k_st: 0.11558682016345852, dphi_k_sw: 0.006282519896526652, dphi_a_st: 0.09818981868353865, bias: -0.5023598725263502}
      inter_leg: {phi_t_st: 0.05175201522375496, phi_il: 0.08436351449442427, phi_k_st: 0.03138732158116357, phi_k_sw: -0.1619514259761331, phi_a_st: 0.13235635077479813, dphi_il: -0.28776867128976896, bias: 0.5394661153231923}
      stance_knee: {phi_k_st: -0.09513927801283256, dphi_k_st: 0.2011723619437946, bias: 0.09094104346812795}
      swing_knee: {phi_k_sw: 0.14399927195140344, dphi_k_sw: 0.0376028815346088, bias: -0.17354749806491543}
      stance_ankle: {phi_b: -0.0765806143143675, phi_k_st: -0.009833878435636977, phi_a_st: 0.16548824466349302, phi_a_sw: 0.11569267270593003, dphi_t_st: -0.02916453932978002, dphi_il: -0.013451098684352562, dphi_k_st: -0.10182506902168853, dphi_a_st: 0.01846942774192101, dphi_a_sw: 0.01546489744167167, bias: -0.5840198512434367}
      swing_ankle: {phi_a_sw: 0.01162915182916536, dphi_a_sw: -0.12524364226086163, bias: 0.0864301563662919}
      hip_adduction: {phi_a_st: 0.15394885688439924, dphi_a_st: -0.061734586988707145, phi_roll: 0.04884104394475702, phi_yaw: -0.11139568180985164, phi_add: 0.14896851368874792, dphi_roll: 0.2523917131031164, dphi_yaw: 0.0809189861566122, dphi_add: -0.13290466103110132, bias: 0.14639782193839282}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8846294393344805, inter_leg: 0.939481871102917, stance_knee: 0.9994759238287294, swing_knee: 0.8474246673280641, stance_ankle: 1.0549745547019578, swing_ankle: 1.0401596557893922, hip_adduction: 0.8989399626216176}
    pd_gains:
      upper_body: {kp: 36.916019519021745, kd: 1.1161478575727735}
      inter_leg: {kp: 28.111224974609197, kd: 0.2610534068391561}
      stance_knee: {kp: 39.55943682670748, kd: 1.2942509322005251}
      swing_knee: {kp: 2.771133573599772, kd: 0.06466470214823217}
      stance_ankle: {kp: 34.534191526844815, kd: 0.3836230195718518}
      swing_ankle: {kp: 6.827816011627807, kd: 0.40074488914932843}
      hip_adduction: {kp: 15.383358717500526, kd: 1.0458599301173346}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0552761020181933, phi_a_st: -0.4151001957769039, dphi_b: -0.05220816781260661, dphi_k_st: 0.12666346854162797, dphi_k_sw: 0.018023926586533016, dphi_a_st: 0.09655836151584209, bias: -0.49826148015827676}
      inter_leg: {phi_t_st: 0.04275681969330479, phi_il: 0.08033416904360412, phi_k_st: 0.03482183937283194, phi_k_sw: -0.14697320883785978, phi_a_st: 0.12637786358574096, dphi_il: -0.2883607525089922, bias: 0.5437014803280982}
      stance_knee: {phi_k_st: -0.06549646155181156, dphi_k_st: 0.2050210858726487, bias: 0.07272628381547468}
      swing_knee: {phi_k_sw: 0.12581103075510225, dphi_k_sw: 0.05774818394716805, bias: -0.16581803695330874}
      stance_ankle: {phi_b: -0.06821875898956187, phi_k_st: -0.0013098138048200916, phi_a_st: 0.1606851824606208, phi_a_sw: 0.10983426454817233, dphi_t_st: -0.00969125559576855, dphi_il: -0.010439517390658123, dphi_k_st: -0.03867175751700141, dphi_a_st: -0.02937938674387438, dphi_a_sw: 0.004921914389847269, bias: -0.5920243580414941}
      swing_ankle: {phi_a_sw: 0.0007944152913545888, dphi_a_sw: -0.10975949615793586, bias: 0.07746513299737792}
      hip_adduction: {phi_a_st: 0.1355333506550442, dphi_a_st: -0.0567009998646622, phi_roll: 0.05242252276676881, phi_yaw: -0.08408491995223563, phi_add: 0.1759493440300054, dphi_roll: 0.2835840958493481, dphi_yaw: 0.06523798432688592, dphi_add: -0.09053778602274351, bias: 0.15076968454104916}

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
    learning_rates: {upper_body: 0.9104423089440068, inter_leg: 1.0389965753548465, stance_knee: 0.975329738331206, swing_knee: 0.8085890322771553, stance_ankle: 1.1002665350085181, swing_ankle: 0.9923616593325827, hip_adduction: 0.8973906480851258}
    pd_gains:
      upper_body: {kp: 36.90749724457178, kd: 1.0446970190774172}
      inter_leg: {kp: 28.091655409856198, kd: 0.29742984820308155}
      stance_knee: {kp: 39.53821636160219, kd: 1.2947331560816366}
      swing_knee: {kp: 2.7452127386949012, kd: 0.05177308350026546}
      stance_ankle: {kp: 34.477890629731185, kd: 0.3792230427004558}
      swing_ankle: {kp: 6.846724376844172, kd: 0.3635984096085675}
      hip_adduction: {kp: 15.408309361131577, kd: 1.0240242060728668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055124744969506756, phi_a_st: -0.42592940270611296, dphi_b: -0.03611016276574517, dphi_k_st: 0.10594898478005593, dphi_k_sw: -0.021600267503285628, dphi_a_st: 0.0635813766248902, bias: -0.5168690025797046}
      inter_leg: {phi_t_st: 0.018188691193925414, phi_il: 0.02211050438899937, phi_k_st: 0.060885431162892495, phi_k_sw: -0.17833644616552718, phi_a_st: 0.1198948095816643, dphi_il: -0.2668480416123554, bias: 0.5063777854433339}
      stance_knee: {phi_k_st: -0.07724128566290837, dphi_k_st: 0.182231856882259, bias: 0.06158164921625511}
      swing_knee: {phi_k_sw: 0.1487524349842426, dphi_k_sw: 0.03132120843868086, bias: -0.1426217829795734}
      stance_ankle: {phi_b: -0.07768851858003815, phi_k_st: 0.027933372399356258, phi_a_st: 0.1733996350774814, phi_a_sw: 0.13861318588313293, dphi_t_st: -0.030898822400581647, dphi_il: -0.03286977971604783, dphi_k_st: -0.0963132582756835, dphi_a_st: 0.008301909135391116, dphi_a_sw: 0.011222955419995498, bias: -0.6029050708061199}
      swing_ankle: {phi_a_sw: 0.04544328776006985, dphi_a_sw: -0.12507797798110448, bias: 0.04957382082251938}
      hip_adduction: {phi_a_st: 0.11274330506200565, dphi_a_st: -0.059479182564628384, phi_roll: 0.07521642184894645, phi_yaw: -0.11299729221629748, phi_add: 0.15475775372823075, dphi_roll: 0.23901717734065725, dphi_yaw: 0.04706816130893657, dphi_add: -0.13715842353850755, bias: 0.20686145178970253}

winner_tournament_mean:
  sil: 77.05997947731643
checksum: 729f8b888ca68b64
