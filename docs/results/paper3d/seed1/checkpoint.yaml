lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 13
generation: 513
evaluations: 76950
generation_rows: 513
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973, 78.95889196202734, 78.89435441209338, 79.14410756245613, 78.48503745316894, 79.52023917681089, 79.14555784651866]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510, 511, 512]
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
    learning_rates: {upper_body: 0.8885284125059566, inter_leg: 0.962077892894059, stance_knee: 0.9786038263938815, swing_knee: 0.8119978220021001, stance_ankle: 1.0756444468089366, swing_ankle: 1.0261897188022204, hip_adduction: 0.9155151488395467}
    pd_gains:
      upper_body: {kp: 36.88731829889275, kd: 1.0712090151581666}
      inter_leg: {kp: 28.1122556412657, kd: 0.2633453115282694}
      stance_knee: {kp: 39.57960728615592, kd: 1.2612962171076998}
      swing_knee: {kp: 2.784365410978448, kd: 0.059743612850789045}
      stance_ankle: {kp: 34.48506029749705, kd: 0.4053406506446472}
      swing_ankle: {kp: 6.882102651721753, kd: 0.34475659518255014}
      hip_adduction: {kp: 15.40364909940426, kd: 1.0451078961003353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06386496329931901, phi_a_st: -0.44691664322503805, dphi_b: -0.017870476032697178, dphi_k_st: 0.12761243544497403, dphi_k_sw: -0.006243481706064358, dphi_a_st: 0.07950753725256599, bias: -0.48563385397543146}
      inter_leg: {phi_t_st: 0.03485432890959262, phi_il: 0.07180270148648363, phi_k_st: 0.030320530573438368, phi_k_sw: -0.12418315275066437, phi_a_st: 0.14305778374774114, dphi_il: -0.2507724973616517, bias: 0.5355781853415506}
      stance_knee: {phi_k_st: -0.07584357619250419, dphi_k_st: 0.21556591286129573, bias: 0.06162108565760504}
      swing_knee: {phi_k_sw: 0.1489196279745382, dphi_k_sw: 0.0556721081644623, bias: -0.14349531367291884}
      stance_ankle: {phi_b: -0.06487072879970389, phi_k_st: -0.016735802678485664, phi_a_st: 0.12581397501610497, phi_a_sw: 0.12571723357755943, dphi_t_st: -0.014379603983815919, dphi_il: 0.0022938584538134033, dphi_k_st: -0.052752801294214106, dphi_a_st: 0.011791815440160874, dphi_a_sw: 0.011715102888920257, bias: -0.5711974881644282}
      swing_ankle: {phi_a_sw: 0.09990281386761155, dphi_a_sw: -0.14014508133097198, bias: 0.06617154515357694}
      hip_adduction: {phi_a_st: 0.18041297239422588, dphi_a_st: -0.060909950075323384, phi_roll: 0.05502179150086878, phi_yaw: -0.10215083394238539, phi_add: 0.16525560756396923, dphi_roll: 0.2177579993218835, dphi_yaw: 0.0702119510775651, dphi_add: -0.11800773269847847, bias: 0.16332987445409308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9075745777713825, inter_leg: 0.9407891532072703, stance_knee: 0.9795687877883138, swing_knee: 0.8257862169673337, stance_ankle: 1.0768442425245905, swing_ankle: 1.02179170268173, hip_adduction: 0.8927971543193073}
    pd_gains:
      upper_body: {kp: 36.90355606521575, kd: 1.1402690674943188}
      inter_leg: {kp: 28.099926765731883, kd: 0.26594837446245473}
      stance_knee: {kp: 39.57385642711576, kd: 1.2602104578188087}
      swing_knee: {kp: 2.797055946762993, kd: 0.06776920336209427}
      stance_ankle: {kp: 34.47309134812169, kd: 0.38130471832149876}
      swing_ankle: {kp: 6.879790693818589, kd: 0.35450553662724726}
      hip_adduction: {kp: 15.408572133454488, kd: 1.0459101228971164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06544399839443073, phi_a_st: -0.44961121654392733, dphi_b: -0.035919384359574175, dphi_k_st: 0.05648347998291048, dphi_k_sw: 0.003082962924420684, dphi_a_st: 0.07071251300313093, bias: -0.4960004826069231}
      inter_leg: {phi_t_st: 0.034738401164177805, phi_il: 0.07608717945687156, phi_k_st: 0.02219419134260277, phi_k_sw: -0.16012340077231063, phi_a_st: 0.13338134935404358, dphi_il: -0.27066793108544424, bias: 0.524247019896035}
      stance_knee: {phi_k_st: -0.09431241400381742, dphi_k_st: 0.24341612688580092, bias: 0.08539140687356002}
      swing_knee: {phi_k_sw: 0.1368115034469054, dphi_k_sw: 0.034776361473271844, bias: -0.18821171544648393}
      stance_ankle: {phi_b: -0.07242191615746425, phi_k_st: -0.005139993527357986, phi_a_st: 0.14459468274535325, phi_a_sw: 0.108479813864885, dphi_t_st: -0.006745592225282971, dphi_il: -0.0015179593116993653, dphi_k_st: -0.04154183973093821, dphi_a_st: 0.002102103793748568, dphi_a_sw: 0.018336261500410612, bias: -0.5839647462315855}
      swing_ankle: {phi_a_sw: 0.10604955040033426, dphi_a_sw: -0.13387563235828073, bias: 0.08984232029996504}
      hip_adduction: {phi_a_st: 0.1981856847443104, dphi_a_st: -0.07568180630332044, phi_roll: 0.07238779484230341, phi_yaw: -0.12623286818835774, phi_add: 0.17825285735435117, dphi_roll: 0.2298611406664122, dphi_yaw: 0.05059586874093211, dphi_add: -0.15889474410997179, bias: 0.16714362687067685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.90797791198708, inter_leg: 0.9410547128658906, stance_knee: 0.9882369256265665, swing_knee: 0.8131522668432901, stance_ankle: 1.0745258221704588, swing_ankle: 1.0029218835924654, hip_adduction: 0.897327283021881}
    pd_gains:
      upper_body: {kp: 36.88903970455425, kd: 1.037246980882417}
      inter_leg: {kp: 28.098559216845448, kd: 0.247945736084919}
      stance_knee: {kp: 39.52931358813925, kd: 1.2534913618430423}
      swing_knee: {kp: 2.770218073480233, kd: 0.053994583756567675}
      stance_ankle: {kp: 34.48663623747911, kd: 0.3651073332435311}
      swing_ankle: {kp: 6.811985475414359, kd: 0.39294001775627363}
      hip_adduction: {kp: 15.423034481213243, kd: 1.0230587639894588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0447393996862661, phi_a_st: -0.44846561621503656, dphi_b: -0.04889957110162294, dphi_k_st: 0.06010082476661882, dphi_k_sw: 0.007852439809421068, dphi_a_st: 0.09120937106334055, bias: -0.5259975066388214}
      inter_leg: {phi_t_st: 0.021347888045410924, phi_il: 0.06613592819716281, phi_k_st: 0.03375059866927346, phi_k_sw: -0.1451880827923773, phi_a_st: 0.1516611039905977, dphi_il: -0.255865619721797, bias: 0.5396965669963996}
      stance_knee: {phi_k_st: -0.08971619085981032, dphi_k_st: 0.2516225952978776, bias: 0.08924374421587701}
      swing_knee: {phi_k_sw: 0.1308495060946595, dphi_k_sw: 0.014199140348615292, bias: -0.13885719899912827}
      stance_ankle: {phi_b: -0.0901698211756091, phi_k_st: -0.017223460038241246, phi_a_st: 0.1533351837603877, phi_a_sw: 0.10281818464249903, dphi_t_st: -0.01989371821385281, dphi_il: -0.00822536865939556, dphi_k_st: -0.12077546375185125, dphi_a_st: -0.010094605281404441, dphi_a_sw: 0.022176273542047802, bias: -0.6038631052984864}
      swing_ankle: {phi_a_sw: 0.0916547852441259, dphi_a_sw: -0.13676468213359932, bias: 0.07229624949778327}
      hip_adduction: {phi_a_st: 0.11704446941311791, dphi_a_st: -0.0496895373140699, phi_roll: 0.0685870410154688, phi_yaw: -0.08315645233775548, phi_add: 0.18560625969787103, dphi_roll: 0.22900470863712094, dphi_yaw: 0.08850225365399482, dphi_add: -0.1515391483229039, bias: 0.1575309548599672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.887097954720883, inter_leg: 0.9630266793390311, stance_knee: 0.9972141865818593, swing_knee: 0.827577409895239, stance_ankle: 1.0934546751165974, swing_ankle: 1.0282141643706142, hip_adduction: 0.880650040544371}
    pd_gains:
      upper_body: {kp: 36.88564129706287, kd: 1.029204552442386}
      inter_leg: {kp: 28.095307156785154, kd: 0.3121586783877382}
      stance_knee: {kp: 39.50589129997445, kd: 1.314919634194738}
      swing_knee: {kp: 2.7921538125114673, kd: 0.07279691119132031}
      stance_ankle: {kp: 34.473888723991884, kd: 0.37823899621324875}
      swing_ankle: {kp: 6.820049924280734, kd: 0.36614581753440495}
      hip_adduction: {kp: 15.433668092281824, kd: 1.054289814795516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05655390965534557, phi_a_st: -0.4314094702856371, dphi_b: -0.014675809062300326, dphi_k_st: 0.12504451534501773, dphi_k_sw: 0.010259632575482526, dphi_a_st: 0.09110127060884583, bias: -0.5066868709338923}
      inter_leg: {phi_t_st: 0.027121969595446223, phi_il: 0.07904310543639888, phi_k_st: 0.033174917834308544, phi_k_sw: -0.19031865068714654, phi_a_st: 0.13865108855190703, dphi_il: -0.23595707036540542, bias: 0.5432015900390654}
      stance_knee: {phi_k_st: -0.0789112993900047, dphi_k_st: 0.2294609086726424, bias: 0.05968373530392465}
      swing_knee: {phi_k_sw: 0.14664816016866616, dphi_k_sw: 0.040400979222094485, bias: -0.14599083543565625}
      stance_ankle: {phi_b: -0.057471617189232264, phi_k_st: -0.0011952786330258376, phi_a_st: 0.1613120547461653, phi_a_sw: 0.11018567702690633, dphi_t_st: -0.02200746001127552, dphi_il: -0.03930071933208291, dphi_k_st: -0.09887381395995538, dphi_a_st: -0.0029378671774528903, dphi_a_sw: 0.015391671747411986, bias: -0.5602273636784094}
      swing_ankle: {phi_a_sw: 0.0478600166477101, dphi_a_sw: -0.1136151873856579, bias: 0.0931006991515194}
      hip_adduction: {phi_a_st: 0.12154214263155717, dphi_a_st: -0.07959816737464531, phi_roll: 0.057209798132402706, phi_yaw: -0.11340062694068746, phi_add: 0.17278698466216233, dphi_roll: 0.23002659934143732, dphi_yaw: 0.05766589618239087, dphi_add: -0.12203558080523134, bias: 0.21563002204368553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8573619999079695, inter_leg: 0.9556282193093077, stance_knee: 0.9934912927669282, swing_knee: 0.8135567676513432, stance_ankle: 1.0618283887314979, swing_ankle: 1.0182661999332443, hip_adduction: 0.9071504597295394}
    pd_gains:
      upper_body: {kp: 36.889031898914205, kd: 1.1256533729785734}
      inter_leg: {kp: 28.121371019973278, kd: 0.2890045378423641}
      stance_knee: {kp: 39.5298230626382, kd: 1.2750202402524493}
      swing_knee: {kp: 2.769814479159731, kd: 0.04629997662979385}
      stance_ankle: {kp: 34.482159421524884, kd: 0.39193896348595203}
      swing_ankle: {kp: 6.870036338879807, kd: 0.3525601026012813}
      hip_adduction: {kp: 15.416108835293203, kd: 1.044480813356943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06316444639233433, phi_a_st: -0.42410756587258097, dphi_b: -0.06603504732794863, dphi_k_st: 0.08384408962136525, dphi_k_sw: -0.002863685134727039, dphi_a_st: 0.07845702412889217, bias: -0.5244771304327366}
      inter_leg: {phi_t_st: 0.052830469976746244, phi_il: 0.05606911816297861, phi_k_st: 0.017695305168841987, phi_k_sw: -0.1604686629201288, phi_a_st: 0.14796269380111438, dphi_il: -0.2795446983818826, bias: 0.5126261187210899}
      stance_knee: {phi_k_st: -0.08449270426077346, dphi_k_st: 0.25167870687349864, bias: 0.079736584614465}
      swing_knee: {phi_k_sw: 0.1408890543638062, dphi_k_sw: 0.029667434259013064, bias: -0.1477182734462955}
      stance_ankle: {phi_b: -0.08449833157536286, phi_k_st: -0.049109313563956966, phi_a_st: 0.12306400369649878, phi_a_sw: 0.14173731833273964, dphi_t_st: 0.007604238468926426, dphi_il: -0.0038124860791423033, dphi_k_st: -0.061548105819848584, dphi_a_st: -0.005298219705018622, dphi_a_sw: 0.01677107467395722, bias: -0.5754698085880706}
      swing_ankle: {phi_a_sw: 0.029086768660340875, dphi_a_sw: -0.13059871052043315, bias: 0.0675483843839228}
      hip_adduction: {phi_a_st: 0.17621413101585515, dphi_a_st: -0.08164466710864869, phi_roll: 0.04998631352358541, phi_yaw: -0.10579695202939196, phi_add: 0.18147711658518073, dphi_roll: 0.23092660652753827, dphi_yaw: 0.06764773695255347, dphi_add: -0.13073208383821666, bias: 0.16414785801086262}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8603856387319027, inter_leg: 0.9759963502022909, stance_knee: 1.0044350427235098, swing_knee: 0.8246740309802283, stance_ankle: 1.079527945692039, swing_ankle: 1.018881647187419, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.9379449393902, kd: 1.0506579251615478}
      inter_leg: {kp: 28.119884569142137, kd: 0.2700229793704831}
      stance_knee: {kp: 39.535593752167266, kd: 1.308287120797857}
      swing_knee: {kp: 2.7692336534908355, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.49106687470023, kd: 0.404914388151736}
      swing_ankle: {kp: 6.861614613065896, kd: 0.3666404389060466}
      hip_adduction: {kp: 15.420094809600277, kd: 1.0220945074483558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05519539427240363, phi_a_st: -0.439097915797797, dphi_b: -0.027005122616408053, dphi_k_st: 0.13630064635250683, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.09915504058906265, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.044479540592345164, phi_il: 0.04311622456152457, phi_k_st: 0.045930787729728015, phi_k_sw: -0.15237607619583501, phi_a_st: 0.11477917564995792, dphi_il: -0.2574519988108733, bias: 0.5106906513577661}
      stance_knee: {phi_k_st: -0.08790028302074558, dphi_k_st: 0.2296357350154621, bias: 0.08054038575521412}
      swing_knee: {phi_k_sw: 0.14240051145701157, dphi_k_sw: 0.057375063214423906, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.08480022628158718, phi_k_st: -0.007016692832865892, phi_a_st: 0.12741404850568575, phi_a_sw: 0.14289463494920632, dphi_t_st: -0.003185393556899111, dphi_il: -0.006422690860162565, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.002825150131859206, bias: -0.5758990712883316}
      swing_ankle: {phi_a_sw: 0.02213771305287036, dphi_a_sw: -0.11689236361865223, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.17935175507613144, dphi_a_st: -0.056190240222278295, phi_roll: 0.047732130612591156, phi_yaw: -0.10949994785124872, phi_add: 0.1838334508330661, dphi_roll: 0.22727333950657866, dphi_yaw: 0.06042789382225323, dphi_add: -0.12782646286469548, bias: 0.18024324766687982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8369683031836973, inter_leg: 0.9506165751479182, stance_knee: 0.9782165839357975, swing_knee: 0.8266957916826628, stance_ankle: 1.076104980138014, swing_ankle: 1.0002721275731097, hip_adduction: 0.8590194465204426}
    pd_gains:
      upper_body: {kp: 36.93543127639837, kd: 1.1236190544664153}
      inter_leg: {kp: 28.1113818569579, kd: 0.2811728935036014}
      stance_knee: {kp: 39.57471595132082, kd: 1.3018934973226055}
      swing_knee: {kp: 2.796448290996399, kd: 0.07893999931165945}
      stance_ankle: {kp: 34.46519190984957, kd: 0.36031912443007613}
      swing_ankle: {kp: 6.8246622892874, kd: 0.37514866554483617}
      hip_adduction: {kp: 15.379208088464978, kd: 1.0186593795239551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049039599923959204, phi_a_st: -0.4590226729424115, dphi_b: -0.02834305519446791, dphi_k_st: 0.11868709534433172, dphi_k_sw: 0.01572727093182964, dphi_a_st: 0.07483848795958856, bias: -0.5008657667321453}
      inter_leg: {phi_t_st: 0.028598355061557636, phi_il: 0.04552358428857493, phi_k_st: 0.015617733397775366, phi_k_sw: -0.1572823074515556, phi_a_st: 0.14482271342856293, dphi_il: -0.26220391782689434, bias: 0.5567442009406297}
      stance_knee: {phi_k_st: -0.07378380938392046, dphi_k_st: 0.223521739137093, bias: 0.08171739147825698}
      swing_knee: {phi_k_sw: 0.16313371590833683, dphi_k_sw: 0.05829683079747965, bias: -0.14039673519475115}
      stance_ankle: {phi_b: -0.03761568995500596, phi_k_st: 0.0007768776460557454, phi_a_st: 0.1617780203228672, phi_a_sw: 0.11092900925231418, dphi_t_st: -0.003986110113550559, dphi_il: -0.007704958703665455, dphi_k_st: -0.15055159746018054, dphi_a_st: 0.013574263412119928, dphi_a_sw: 0.017728901110877365, bias: -0.5567896276751894}
      swing_ankle: {phi_a_sw: 0.03263709960178591, dphi_a_sw: -0.10718526287104824, bias: 0.07527439381357053}
      hip_adduction: {phi_a_st: 0.1369130744420792, dphi_a_st: -0.08656552988570079, phi_roll: 0.053471088665603225, phi_yaw: -0.11505877818872633, phi_add: 0.17815583632061696, dphi_roll: 0.249001207987663, dphi_yaw: 0.046170840583090414, dphi_add: -0.139363248216174, bias: 0.17876408742786593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8313314193919737, inter_leg: 0.9446597576637148, stance_knee: 0.9876812866287171, swing_knee: 0.8119491779165261, stance_ankle: 1.0806179012779376, swing_ankle: 1.016492856770878, hip_adduction: 0.8497759187859341}
    pd_gains:
      upper_body: {kp: 36.940710955019156, kd: 1.0719619522441444}
      inter_leg: {kp: 28.12281794629745, kd: 0.24892995200219678}
      stance_knee: {kp: 39.55125390304365, kd: 1.2927820455525643}
      swing_knee: {kp: 2.7615724021092407, kd: 0.06435745953451494}
      stance_ankle: {kp: 34.483989149705565, kd: 0.37786978116933545}
      swing_ankle: {kp: 6.818084709804437, kd: 0.3885707192557528}
      hip_adduction: {kp: 15.412257030555542, kd: 1.0180272465515676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06260058179388583, phi_a_st: -0.46928882053941834, dphi_b: -0.04059483308981468, dphi_k_st: 0.08354822857606178, dphi_k_sw: 0.007832568000663795, dphi_a_st: 0.08801978263835654, bias: -0.49631532243256166}
      inter_leg: {phi_t_st: 0.03135581496526513, phi_il: 0.03842851339540879, phi_k_st: 0.03214296482981997, phi_k_sw: -0.16006556312722814, phi_a_st: 0.14010160441706124, dphi_il: -0.2492514440800695, bias: 0.5491863189858007}
      stance_knee: {phi_k_st: -0.09676680576801755, dphi_k_st: 0.22078161649068662, bias: 0.054859906339847934}
      swing_knee: {phi_k_sw: 0.17682198842771288, dphi_k_sw: 0.02145966971924838, bias: -0.14762728301969794}
      stance_ankle: {phi_b: -0.05236507504359268, phi_k_st: -0.00823773226957659, phi_a_st: 0.14005484683315178, phi_a_sw: 0.1383458060552688, dphi_t_st: -0.009997577354865242, dphi_il: -0.001234325252700454, dphi_k_st: -0.1403571198272926, dphi_a_st: 0.00025256645255759304, dphi_a_sw: 0.028004103226982678, bias: -0.5709295158262947}
      swing_ankle: {phi_a_sw: 0.05121515884501315, dphi_a_sw: -0.12445722324742234, bias: 0.0974087676210626}
      hip_adduction: {phi_a_st: 0.1406330205692494, dphi_a_st: -0.08579446968963965, phi_roll: 0.06993153362444834, phi_yaw: -0.0904719738152498, phi_add: 0.18185793168755385, dphi_roll: 0.23049204067167334, dphi_yaw: 0.049057350664314214, dphi_add: -0.16327764602432834, bias: 0.21946321075792896}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9508349858928051, stance_knee: 0.9973410362244531, swing_knee: 0.8176602694714447, stance_ankle: 1.079527945692039, swing_ankle: 1.0604450453459793, hip_adduction: 0.8283022829853458}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.0506579251615478}
      inter_leg: {kp: 28.105281133669216, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57732449661278, kd: 1.3013670744260333}
      swing_knee: {kp: 2.7692336534908355, kd: 0.07150421258998567}
      stance_ankle: {kp: 34.49106687470023, kd: 0.3699836988020627}
      swing_ankle: {kp: 6.846008594511095, kd: 0.3801735113372312}
      hip_adduction: {kp: 15.420094809600277, kd: 1.0471950964073984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05519539427240363, phi_a_st: -0.42696023760718654, dphi_b: -0.03574631421930494, dphi_k_st: 0.0869253399389366, dphi_k_sw: -0.005625991430962055, dphi_a_st: 0.07458617510685049, bias: -0.5106834026012126}
      inter_leg: {phi_t_st: 0.03447386914734068, phi_il: 0.06753062747142913, phi_k_st: 0.045930787729728015, phi_k_sw: -0.14693928548586882, phi_a_st: 0.1377802062814363, dphi_il: -0.2773337008661992, bias: 0.5106906513577661}
      stance_knee: {phi_k_st: -0.07979622312802652, dphi_k_st: 0.2296357350154621, bias: 0.0742507261345405}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.05210762920476683, bias: -0.18102982209621357}
      stance_ankle: {phi_b: -0.08480022628158718, phi_k_st: -0.04097815500764403, phi_a_st: 0.15001734009837156, phi_a_sw: 0.1159254103899657, dphi_t_st: -0.007930724765019758, dphi_il: -0.006422690860162565, dphi_k_st: -0.05681450266290882, dphi_a_st: -0.004975791786669344, dphi_a_sw: 0.01765741668246753, bias: -0.5902405219647403}
      swing_ankle: {phi_a_sw: 0.0313440165495296, dphi_a_sw: -0.12343028980826197, bias: 0.07106201607722118}
      hip_adduction: {phi_a_st: 0.17935175507613144, dphi_a_st: -0.060832522410775546, phi_roll: 0.047732130612591156, phi_yaw: -0.11004462706136886, phi_add: 0.1852544127088291, dphi_roll: 0.22727333950657866, dphi_yaw: 0.06927471217217734, dphi_add: -0.13513400002829604, bias: 0.18337283436612745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8908108586921848, inter_leg: 0.9585562107761455, stance_knee: 0.997694124216434, swing_knee: 0.8307773957037459, stance_ankle: 1.0786488986178442, swing_ankle: 1.0203317320972927, hip_adduction: 0.9046495548529014}
    pd_gains:
      upper_body: {kp: 36.9044947880676, kd: 1.066611640195609}
      inter_leg: {kp: 28.10920323301057, kd: 0.2664732101782233}
      stance_knee: {kp: 39.56610174087141, kd: 1.3116502661528362}
      swing_knee: {kp: 2.790251567280726, kd: 0.058991609878376046}
      stance_ankle: {kp: 34.489045776898145, kd: 0.4113074610224085}
      swing_ankle: {kp: 6.876936234822866, kd: 0.3650694105371686}
      hip_adduction: {kp: 15.4120902646296, kd: 1.0469587566741252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057323858023819015, phi_a_st: -0.441847204624108, dphi_b: -0.02210275876362689, dphi_k_st: 0.10622725195552905, dphi_k_sw: 0.0032517855771569846, dphi_a_st: 0.07662510998391464, bias: -0.5106195845804902}
      inter_leg: {phi_t_st: 0.039655368102082235, phi_il: 0.07994474931346453, phi_k_st: 0.042414308281190534, phi_k_sw: -0.13894274655490582, phi_a_st: 0.11116076026088527, dphi_il: -0.25705076394251847, bias: 0.5492758859621247}
      stance_knee: {phi_k_st: -0.09181783826918655, dphi_k_st: 0.20734203941511986, bias: 0.06848455749578011}
      swing_knee: {phi_k_sw: 0.15309774458107803, dphi_k_sw: 0.021942403465348786, bias: -0.145169739607005}
      stance_ankle: {phi_b: -0.07897837843858184, phi_k_st: -0.03172063134957889, phi_a_st: 0.13120488759607982, phi_a_sw: 0.12097001432828293, dphi_t_st: -0.041594365647368646, dphi_il: -0.004896491554641521, dphi_k_st: -0.11234214512954105, dphi_a_st: 0.007620813785423246, dphi_a_sw: 0.00922538053148547, bias: -0.5779773102682862}
      swing_ankle: {phi_a_sw: 0.021389025572679417, dphi_a_sw: -0.11100727119088857, bias: 0.07180228128657745}
      hip_adduction: {phi_a_st: 0.16037908632563494, dphi_a_st: -0.060920709978350376, phi_roll: 0.05915557751946369, phi_yaw: -0.10148354103409586, phi_add: 0.1818039791693885, dphi_roll: 0.23096114022416994, dphi_yaw: 0.05977814868727096, dphi_add: -0.13537693252338032, bias: 0.18599060398172168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.867931472379178, inter_leg: 0.9500849006323683, stance_knee: 0.986410302385898, swing_knee: 0.8189876082552549, stance_ankle: 1.0846589453806714, swing_ankle: 1.0062121553714356, hip_adduction: 0.877441154383197}
    pd_gains:
      upper_body: {kp: 36.939603501735604, kd: 1.025168998797255}
      inter_leg: {kp: 28.095359010131727, kd: 0.29891996380859787}
      stance_knee: {kp: 39.56763292928731, kd: 1.2913937545496579}
      swing_knee: {kp: 2.80566148914468, kd: 0.07485190708893738}
      stance_ankle: {kp: 34.48451760763919, kd: 0.37686332050522603}
      swing_ankle: {kp: 6.83180283582863, kd: 0.36479865733063643}
      hip_adduction: {kp: 15.432163359894027, kd: 1.0498277102769757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05638280161494654, phi_a_st: -0.42061103196283, dphi_b: -0.033698862164935076, dphi_k_st: 0.13538271337145455, dphi_k_sw: 0.009230283308583902, dphi_a_st: 0.07208513229426561, bias: -0.49975836749228625}
      inter_leg: {phi_t_st: 0.022967451484550407, phi_il: 0.06823421008714015, phi_k_st: 0.011033386464803169, phi_k_sw: -0.14600413223390962, phi_a_st: 0.15042875206542566, dphi_il: -0.2261245246426993, bias: 0.5445163774687503}
      stance_knee: {phi_k_st: -0.0690063881826813, dphi_k_st: 0.21689453646729523, bias: 0.052365455217779126}
      swing_knee: {phi_k_sw: 0.16075653389484798, dphi_k_sw: 0.05908593125525769, bias: -0.1779008974416666}
      stance_ankle: {phi_b: -0.06061567424771373, phi_k_st: -0.0006999448266709959, phi_a_st: 0.16422148190286776, phi_a_sw: 0.12013324376646164, dphi_t_st: -0.010848764400212235, dphi_il: -0.02434713641855878, dphi_k_st: -0.086435657105773, dphi_a_st: -0.01396444075723224, dphi_a_sw: 0.015567135995017908, bias: -0.5662795421116642}
      swing_ankle: {phi_a_sw: 0.020235681378723343, dphi_a_sw: -0.10237272557704293, bias: 0.08809923807958556}
      hip_adduction: {phi_a_st: 0.14131240161383957, dphi_a_st: -0.08361187763390639, phi_roll: 0.04947780264098569, phi_yaw: -0.12223226052305484, phi_add: 0.18099715302298774, dphi_roll: 0.24055034755718013, dphi_yaw: 0.038597659393147576, dphi_add: -0.10881096819966744, bias: 0.16674745344668226}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.838238519338353, inter_leg: 0.9749569512652663, stance_knee: 0.9965358174936225, swing_knee: 0.8257249303968153, stance_ankle: 1.0800598889862805, swing_ankle: 1.005969100154593, hip_adduction: 0.8952819744891869}
    pd_gains:
      upper_body: {kp: 36.940871053032986, kd: 1.0947970678137544}
      inter_leg: {kp: 28.11288538636671, kd: 0.3035851181575028}
      stance_knee: {kp: 39.57729485141977, kd: 1.3138466514284692}
      swing_knee: {kp: 2.8230469996442498, kd: 0.05951930961328909}
      stance_ankle: {kp: 34.51529341696465, kd: 0.3601433527661279}
      swing_ankle: {kp: 6.848364627516182, kd: 0.35237283906138706}
      hip_adduction: {kp: 15.427417684165533, kd: 1.037199189063488}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046459085388747275, phi_a_st: -0.4421125401111911, dphi_b: -0.03371763316203144, dphi_k_st: 0.12406272591214898, dphi_k_sw: -0.0013954311947171841, dphi_a_st: 0.08896147834215126, bias: -0.514351248478522}
      inter_leg: {phi_t_st: 0.026633855000186613, phi_il: 0.047755338443910667, phi_k_st: 0.05278278332523683, phi_k_sw: -0.1612019646547743, phi_a_st: 0.15278879064370016, dphi_il: -0.2572924785637218, bias: 0.5323884315750914}
      stance_knee: {phi_k_st: -0.07675250253475682, dphi_k_st: 0.20976725541642802, bias: 0.0711545912689454}
      swing_knee: {phi_k_sw: 0.17953189764854116, dphi_k_sw: 0.017684555344447253, bias: -0.1971954674083982}
      stance_ankle: {phi_b: -0.08075579065929088, phi_k_st: -0.015779386758393646, phi_a_st: 0.16271959777396608, phi_a_sw: 0.15889914458016455, dphi_t_st: -0.002653493293446753, dphi_il: -0.006704982802972655, dphi_k_st: -0.05549132313101812, dphi_a_st: 0.002490599329204475, dphi_a_sw: 0.009186807575913856, bias: -0.5804627512610177}
      swing_ankle: {phi_a_sw: 0.03226778735058285, dphi_a_sw: -0.12264550718605717, bias: 0.06690550290479086}
      hip_adduction: {phi_a_st: 0.1941579999437039, dphi_a_st: -0.053260675291004075, phi_roll: 0.059847785095596635, phi_yaw: -0.1041146522972297, phi_add: 0.15929213909933468, dphi_roll: 0.23265326436395672, dphi_yaw: 0.06451525556787624, dphi_add: -0.13012381746846755, bias: 0.17274981442277182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8858168228969735, inter_leg: 0.9583144462803903, stance_knee: 1.0018861663747762, swing_knee: 0.8253687479400772, stance_ankle: 1.1074414598888813, swing_ankle: 1.0321221788630508, hip_adduction: 0.8824381643122481}
    pd_gains:
      upper_body: {kp: 36.89906410242658, kd: 1.0758349823734996}
      inter_leg: {kp: 28.114700505870424, kd: 0.3129414283725431}
      stance_knee: {kp: 39.59277968685597, kd: 1.2993254867208262}
      swing_knee: {kp: 2.829864271015003, kd: 0.05523108875265731}
      stance_ankle: {kp: 34.48956541031988, kd: 0.36095286031813184}
      swing_ankle: {kp: 6.858487784954857, kd: 0.3791097233548167}
      hip_adduction: {kp: 15.41818243419824, kd: 1.036344368621746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06705744323306485, phi_a_st: -0.41124531464654146, dphi_b: -0.046205366316655186, dphi_k_st: 0.08315574328824336, dphi_k_sw: -0.008162385419718424, dphi_a_st: 0.08018051915236456, bias: -0.5196189409110283}
      inter_leg: {phi_t_st: 0.03198645418989649, phi_il: 0.0627935739609058, phi_k_st: 0.0261229519457945, phi_k_sw: -0.14490445599149535, phi_a_st: 0.13114246028098042, dphi_il: -0.25793836624057076, bias: 0.5378265829520537}
      stance_knee: {phi_k_st: -0.08605147352697302, dphi_k_st: 0.22605163337791237, bias: 0.08051613013371965}
      swing_knee: {phi_k_sw: 0.1454348010647291, dphi_k_sw: 0.04433191410399929, bias: -0.18383655468190813}
      stance_ankle: {phi_b: -0.071405365997042, phi_k_st: -0.006296740105943691, phi_a_st: 0.1520473846209509, phi_a_sw: 0.16223535233724878, dphi_t_st: 0.0025106300072941777, dphi_il: 0.008871491568801525, dphi_k_st: -0.05540916192356101, dphi_a_st: -0.003886322113827531, dphi_a_sw: 0.021407464600869536, bias: -0.5721769803198758}
      swing_ankle: {phi_a_sw: 0.03684090458142407, dphi_a_sw: -0.1236133279275485, bias: 0.07471500128510716}
      hip_adduction: {phi_a_st: 0.14111831746799383, dphi_a_st: -0.051299403351716066, phi_roll: 0.05641671234443499, phi_yaw: -0.10082990974311731, phi_add: 0.18460613352243366, dphi_roll: 0.18295995411168212, dphi_yaw: 0.0649315255132586, dphi_add: -0.13613541272314564, bias: 0.16857714879310132}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.874824268881908, inter_leg: 0.9594887480066205, stance_knee: 0.9987487808753052, swing_knee: 0.8237261629301939, stance_ankle: 1.0910103389871564, swing_ankle: 1.0247714711833884, hip_adduction: 0.874244769098202}
    pd_gains:
      upper_body: {kp: 36.938911609217975, kd: 1.0209228861112052}
      inter_leg: {kp: 28.097331560758253, kd: 0.3084519036811185}
      stance_knee: {kp: 39.500155676146925, kd: 1.295224133484785}
      swing_knee: {kp: 2.7991182172686573, kd: 0.06662817778166957}
      stance_ankle: {kp: 34.47726277600985, kd: 0.3719481037151464}
      swing_ankle: {kp: 6.822856358574843, kd: 0.34798120722564263}
      hip_adduction: {kp: 15.426035938119156, kd: 1.051948121362307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05096547970480668, phi_a_st: -0.41861665271889814, dphi_b: -0.02267521010211082, dphi_k_st: 0.1368893283783338, dphi_k_sw: 0.004065350867336808, dphi_a_st: 0.09386445832735847, bias: -0.5014400037974348}
      inter_leg: {phi_t_st: 0.030526610206213663, phi_il: 0.05897836185414983, phi_k_st: 0.04682549585671047, phi_k_sw: -0.186469459037317, phi_a_st: 0.15631643797357028, dphi_il: -0.22733541381245734, bias: 0.5419506152240705}
      stance_knee: {phi_k_st: -0.10121859300826676, dphi_k_st: 0.22183900804653187, bias: 0.04967998468694016}
      swing_knee: {phi_k_sw: 0.12876419274088652, dphi_k_sw: 0.06493354909105584, bias: -0.18595891385892985}
      stance_ankle: {phi_b: -0.06339244649030067, phi_k_st: -0.01758286651471974, phi_a_st: 0.16493419760685704, phi_a_sw: 0.10819559243301555, dphi_t_st: -0.014231070651813555, dphi_il: -0.018991053102633812, dphi_k_st: -0.09143042289644554, dphi_a_st: -0.011311450337538873, dphi_a_sw: 0.0178122699748998, bias: -0.5615285226516162}
      swing_ankle: {phi_a_sw: 0.05347778845270594, dphi_a_sw: -0.12426924234129057, bias: 0.08116321453367964}
      hip_adduction: {phi_a_st: 0.1389829290340965, dphi_a_st: -0.0641611020179494, phi_roll: 0.054610749557191154, phi_yaw: -0.11250075749289315, phi_add: 0.1661818737801621, dphi_roll: 0.23633981479984087, dphi_yaw: 0.06125836075410461, dphi_add: -0.11953172012528099, bias: 0.16393286539238291}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8465466840978894, inter_leg: 0.9618149634352408, stance_knee: 1.0003448629852847, swing_knee: 0.8166734604541581, stance_ankle: 1.0862084391027373, swing_ankle: 1.026281936982594, hip_adduction: 0.8344537356466106}
    pd_gains:
      upper_body: {kp: 36.92262077320388, kd: 1.0619907093719876}
      inter_leg: {kp: 28.12181837854625, kd: 0.2913147852165206}
      stance_knee: {kp: 39.57272746277411, kd: 1.3122231591704785}
      swing_knee: {kp: 2.776081083718294, kd: 0.06743893704921547}
      stance_ankle: {kp: 34.48447217449424, kd: 0.38413534143165895}
      swing_ankle: {kp: 6.870874079817873, kd: 0.36031848071919964}
      hip_adduction: {kp: 15.406212706681053, kd: 1.0505590138676444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05326828335150201, phi_a_st: -0.42902506303114396, dphi_b: -0.01996911918244575, dphi_k_st: 0.07608751369240839, dphi_k_sw: -0.017315229530991093, dphi_a_st: 0.08991584445282642, bias: -0.5120254243860092}
      inter_leg: {phi_t_st: 0.04182819765724483, phi_il: 0.0812707061299928, phi_k_st: 0.05018990389356213, phi_k_sw: -0.1400670162021363, phi_a_st: 0.157399490970455, dphi_il: -0.27150599440308637, bias: 0.5168459645894632}
      stance_knee: {phi_k_st: -0.08359863414413292, dphi_k_st: 0.2217718496576019, bias: 0.07468992737036048}
      swing_knee: {phi_k_sw: 0.13501760534381493, dphi_k_sw: 0.02677371928385114, bias: -0.13845058616488531}
      stance_ankle: {phi_b: -0.07798891772807451, phi_k_st: -0.04125323376427384, phi_a_st: 0.12934622499740575, phi_a_sw: 0.11830912471070763, dphi_t_st: -0.03013185304583084, dphi_il: -0.006974346909666933, dphi_k_st: -0.06948532107232167, dphi_a_st: 0.017862833122885193, dphi_a_sw: 0.021039452974595103, bias: -0.5695881867928353}
      swing_ankle: {phi_a_sw: 0.03587032802510127, dphi_a_sw: -0.12427098753379562, bias: 0.07219049702207833}
      hip_adduction: {phi_a_st: 0.19243848130291294, dphi_a_st: -0.08257372589943601, phi_roll: 0.040038773884705864, phi_yaw: -0.10606912567536665, phi_add: 0.16887436897170482, dphi_roll: 0.22943916518330476, dphi_yaw: 0.06064649267297294, dphi_add: -0.1314559041963324, bias: 0.22655546992439568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8800819376900749, inter_leg: 0.9653385742797841, stance_knee: 0.9857246501641717, swing_knee: 0.8157951199829548, stance_ankle: 1.0797601082625872, swing_ankle: 1.0371763842839203, hip_adduction: 0.8188647359962729}
    pd_gains:
      upper_body: {kp: 36.930556778083954, kd: 1.0996117201547042}
      inter_leg: {kp: 28.101377292127857, kd: 0.3170293355627839}
      stance_knee: {kp: 39.59654565031951, kd: 1.2957461228342049}
      swing_knee: {kp: 2.7984969383905365, kd: 0.06928768301850864}
      stance_ankle: {kp: 34.488544780186224, kd: 0.38687923948130376}
      swing_ankle: {kp: 6.83281734139673, kd: 0.37271221521178943}
      hip_adduction: {kp: 15.419267458401423, kd: 1.0215402038636385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0493626644370768, phi_a_st: -0.3937117325966311, dphi_b: -0.013585784117537792, dphi_k_st: 0.12228351131125766, dphi_k_sw: 0.0028626784942007415, dphi_a_st: 0.07495868907858737, bias: -0.4930368602790351}
      inter_leg: {phi_t_st: 0.02756240755469, phi_il: 0.06597005854810338, phi_k_st: 0.014470253848632115, phi_k_sw: -0.12972254319902013, phi_a_st: 0.1450149258746977, dphi_il: -0.23399798721910114, bias: 0.5378865766696069}
      stance_knee: {phi_k_st: -0.076532489552538, dphi_k_st: 0.200187740965773, bias: 0.05405500423616617}
      swing_knee: {phi_k_sw: 0.1577849049570529, dphi_k_sw: 0.04699072589020776, bias: -0.18746526588607706}
      stance_ankle: {phi_b: -0.0857214538067842, phi_k_st: -0.01140719604335624, phi_a_st: 0.14623584560023054, phi_a_sw: 0.15555638804357022, dphi_t_st: 0.008287450685564017, dphi_il: 0.015346986853487295, dphi_k_st: -0.039161330389404066, dphi_a_st: 0.01155492881793344, dphi_a_sw: 0.0027264750988193545, bias: -0.582732021362546}
      swing_ankle: {phi_a_sw: 0.020091687174788195, dphi_a_sw: -0.1045716414371561, bias: 0.0702065365853603}
      hip_adduction: {phi_a_st: 0.1629957578067997, dphi_a_st: -0.08529259403484822, phi_roll: 0.0702438513511044, phi_yaw: -0.11096446192567268, phi_add: 0.16680472290522974, dphi_roll: 0.2128326689224039, dphi_yaw: 0.07461301278052822, dphi_add: -0.14764391368283458, bias: 0.17263130097267582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8412809805432615, inter_leg: 0.9663886933689421, stance_knee: 1.0038123951745053, swing_knee: 0.8179991331497363, stance_ankle: 1.0864304261224058, swing_ankle: 1.022941461051085, hip_adduction: 0.8264896198350072}
    pd_gains:
      upper_body: {kp: 36.92641372402683, kd: 1.0682429556542279}
      inter_leg: {kp: 28.125682549995652, kd: 0.2975843790202189}
      stance_knee: {kp: 39.57873249135568, kd: 1.304892795205322}
      swing_knee: {kp: 2.7829587717090543, kd: 0.07295490935101977}
      stance_ankle: {kp: 34.47710775681764, kd: 0.3912503054016694}
      swing_ankle: {kp: 6.867433164147754, kd: 0.37169215191259936}
      hip_adduction: {kp: 15.410542455911438, kd: 1.0524628787142434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052419408997131565, phi_a_st: -0.4256651819625274, dphi_b: -0.02763197710453916, dphi_k_st: 0.0716012264208011, dphi_k_sw: -0.011390827556126148, dphi_a_st: 0.0925932112651433, bias: -0.5111455866339681}
      inter_leg: {phi_t_st: 0.04260010939595881, phi_il: 0.08185516928811155, phi_k_st: 0.052078429444880316, phi_k_sw: -0.14266221617391842, phi_a_st: 0.14667662270611206, dphi_il: -0.26685161560219106, bias: 0.5016629271011508}
      stance_knee: {phi_k_st: -0.08816076981105439, dphi_k_st: 0.21286261072378646, bias: 0.0786137068018625}
      swing_knee: {phi_k_sw: 0.14008383732097576, dphi_k_sw: 0.026869214900258852, bias: -0.1450061461681856}
      stance_ankle: {phi_b: -0.08562515165201834, phi_k_st: -0.025221382440269162, phi_a_st: 0.1353049707287935, phi_a_sw: 0.11735342060613291, dphi_t_st: -0.02490568217651725, dphi_il: -0.0017884502473980539, dphi_k_st: -0.06833451030106778, dphi_a_st: 0.019104460848618415, dphi_a_sw: -0.000903055660302644, bias: -0.5623196132112463}
      swing_ankle: {phi_a_sw: 0.04207972641800697, dphi_a_sw: -0.12180244567745432, bias: 0.07009082980506953}
      hip_adduction: {phi_a_st: 0.19781990807429164, dphi_a_st: -0.08573071167525388, phi_roll: 0.038367907181014356, phi_yaw: -0.10455245762070477, phi_add: 0.1724490465198892, dphi_roll: 0.2362802713151104, dphi_yaw: 0.06148720738680566, dphi_add: -0.1405433148165051, bias: 0.22530897322583704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8668898219910399, inter_leg: 0.9746991137084223, stance_knee: 0.9969388391218477, swing_knee: 0.8155253147687178, stance_ankle: 1.0797298057165123, swing_ankle: 1.0258062789857936, hip_adduction: 0.8153590843010976}
    pd_gains:
      upper_body: {kp: 36.934164559252494, kd: 1.144278320328839}
      inter_leg: {kp: 28.117314500690174, kd: 0.2740383401190709}
      stance_knee: {kp: 39.58794507152255, kd: 1.2921015778243894}
      swing_knee: {kp: 2.7950745004667255, kd: 0.07767546046200993}
      stance_ankle: {kp: 34.49178558900745, kd: 0.4098545914889988}
      swing_ankle: {kp: 6.854465536517912, kd: 0.3712480143565124}
      hip_adduction: {kp: 15.41135416553672, kd: 1.0432128323083818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04982369925947339, phi_a_st: -0.4169876421028295, dphi_b: -0.03226425578856664, dphi_k_st: 0.12320652938730962, dphi_k_sw: 0.003604694535286718, dphi_a_st: 0.08846211071432088, bias: -0.5094758163687774}
      inter_leg: {phi_t_st: 0.02351482114726302, phi_il: 0.03988907701678213, phi_k_st: 0.03882492141179056, phi_k_sw: -0.16032668575672449, phi_a_st: 0.16185113995566816, dphi_il: -0.25964460173223175, bias: 0.5425183526193366}
      stance_knee: {phi_k_st: -0.0696980229989005, dphi_k_st: 0.21768072087133572, bias: 0.07779406277462526}
      swing_knee: {phi_k_sw: 0.1467362233097663, dphi_k_sw: 0.0411283756098048, bias: -0.19872327734417813}
      stance_ankle: {phi_b: -0.06170437687365488, phi_k_st: 0.011746912563186804, phi_a_st: 0.1314291650366389, phi_a_sw: 0.1060614203010618, dphi_t_st: -0.01227176515972132, dphi_il: 0.00482413278831391, dphi_k_st: -0.05628509479347163, dphi_a_st: 0.0049289602243574385, dphi_a_sw: 0.003426202638728146, bias: -0.5849188973991702}
      swing_ankle: {phi_a_sw: 0.028958464828569244, dphi_a_sw: -0.11944356691501733, bias: 0.07713950889694669}
      hip_adduction: {phi_a_st: 0.18416173524790824, dphi_a_st: -0.062219728892187104, phi_roll: 0.053927443075639826, phi_yaw: -0.11918577380400036, phi_add: 0.15606031049324964, dphi_roll: 0.23098638868228755, dphi_yaw: 0.05912804192884959, dphi_add: -0.11426582366717639, bias: 0.18551840549092297}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8605159811313879, inter_leg: 0.9487793242831651, stance_knee: 0.9959357466697494, swing_knee: 0.8196085378826362, stance_ankle: 1.080497155471594, swing_ankle: 1.0270029983021978, hip_adduction: 0.9113903059433316}
    pd_gains:
      upper_body: {kp: 36.90124069973483, kd: 1.140695254584441}
      inter_leg: {kp: 28.100968537920444, kd: 0.2987881880927465}
      stance_knee: {kp: 39.52914744189395, kd: 1.300508972770566}
      swing_knee: {kp: 2.7969675986066562, kd: 0.07404272326880451}
      stance_ankle: {kp: 34.49315677350689, kd: 0.36688055085515736}
      swing_ankle: {kp: 6.81886671217707, kd: 0.37952366733083903}
      hip_adduction: {kp: 15.424500386761245, kd: 1.040919197373852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05431761729536, phi_a_st: -0.4451107844249667, dphi_b: -0.06458479529475888, dphi_k_st: 0.05661612058216981, dphi_k_sw: 0.0020702656860876476, dphi_a_st: 0.0923964091083059, bias: -0.514887341806119}
      inter_leg: {phi_t_st: 0.03980350479726108, phi_il: 0.05468921215341161, phi_k_st: 0.03960689911059133, phi_k_sw: -0.1292258400892439, phi_a_st: 0.1472087162304951, dphi_il: -0.2597878039732303, bias: 0.5427617327426733}
      stance_knee: {phi_k_st: -0.04934624384452367, dphi_k_st: 0.23708735972705583, bias: 0.07204081894339308}
      swing_knee: {phi_k_sw: 0.17163074816826715, dphi_k_sw: 0.0604760878614032, bias: -0.1423287990895679}
      stance_ankle: {phi_b: -0.06624920424095491, phi_k_st: -0.005451148861981762, phi_a_st: 0.14715891238024906, phi_a_sw: 0.10480477466715386, dphi_t_st: -0.003247263406563887, dphi_il: -0.013749776338662652, dphi_k_st: -0.05243676167797029, dphi_a_st: 0.010092516341881254, dphi_a_sw: 0.012608358042936082, bias: -0.5741508547062932}
      swing_ankle: {phi_a_sw: 0.035941457656341616, dphi_a_sw: -0.11987280078898185, bias: 0.08540884101109768}
      hip_adduction: {phi_a_st: 0.16116461743591234, dphi_a_st: -0.07932296507780955, phi_roll: 0.06853498615698607, phi_yaw: -0.11025146883318765, phi_add: 0.18453007216099898, dphi_roll: 0.2469344359446373, dphi_yaw: 0.0496341031856066, dphi_add: -0.13130834604701425, bias: 0.17415130710955593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.871942570466454, inter_leg: 0.9531376855811383, stance_knee: 0.9911271465837863, swing_knee: 0.820472425568471, stance_ankle: 1.0850352045328888, swing_ankle: 1.0286523843551074, hip_adduction: 0.86561218692678}
    pd_gains:
      upper_body: {kp: 36.936772751779046, kd: 1.0234030158939693}
      inter_leg: {kp: 28.08626181977219, kd: 0.30067100045900635}
      stance_knee: {kp: 39.510631303403194, kd: 1.3051176372532454}
      swing_knee: {kp: 2.795893921751682, kd: 0.0669174715396168}
      stance_ankle: {kp: 34.46969591608699, kd: 0.37395363067012244}
      swing_ankle: {kp: 6.822312423799077, kd: 0.348264375868488}
      hip_adduction: {kp: 15.43117939716053, kd: 1.0615308562574524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049144982962022236, phi_a_st: -0.41885796454328417, dphi_b: -0.01858540039668397, dphi_k_st: 0.13656211643964866, dphi_k_sw: -0.00011609541447745982, dphi_a_st: 0.08485953702329226, bias: -0.5041442103945197}
      inter_leg: {phi_t_st: 0.030117789020052837, phi_il: 0.069629249713235, phi_k_st: 0.03711909291298964, phi_k_sw: -0.191219599271847, phi_a_st: 0.1487105373494868, dphi_il: -0.24086245506059742, bias: 0.5422380256483229}
      stance_knee: {phi_k_st: -0.11068750397507465, dphi_k_st: 0.21570039533267593, bias: 0.05263414761626423}
      swing_knee: {phi_k_sw: 0.13642627372742355, dphi_k_sw: 0.06133907511984594, bias: -0.18840787818110225}
      stance_ankle: {phi_b: -0.06561171591111652, phi_k_st: -0.01176966677672028, phi_a_st: 0.1619379596277272, phi_a_sw: 0.10538259861116346, dphi_t_st: -0.018174778795324663, dphi_il: -0.01795805129664472, dphi_k_st: -0.10986442725357749, dphi_a_st: -0.016319160781110863, dphi_a_sw: 0.01703811627034267, bias: -0.5667687467202864}
      swing_ankle: {phi_a_sw: 0.05219962424006854, dphi_a_sw: -0.1284505623775622, bias: 0.08822239172278033}
      hip_adduction: {phi_a_st: 0.13318996639981792, dphi_a_st: -0.08045569980711677, phi_roll: 0.051157606236102444, phi_yaw: -0.12714035713024782, phi_add: 0.1693052135741932, dphi_roll: 0.23238059765903601, dphi_yaw: 0.06604826212327042, dphi_add: -0.11623291037889885, bias: 0.16723650515554647}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9005856139223138, inter_leg: 0.9515361257511346, stance_knee: 0.9898152165200268, swing_knee: 0.8433720070287195, stance_ankle: 1.0725719820279664, swing_ankle: 0.9992265238237035, hip_adduction: 0.896096774908632}
    pd_gains:
      upper_body: {kp: 36.89768710142466, kd: 1.1139030183215979}
      inter_leg: {kp: 28.096629451982224, kd: 0.25802911960343916}
      stance_knee: {kp: 39.52480125862273, kd: 1.252440542833994}
      swing_knee: {kp: 2.7629452664258265, kd: 0.05695903636676328}
      stance_ankle: {kp: 34.48650281062596, kd: 0.3631181527204219}
      swing_ankle: {kp: 6.819245849708155, kd: 0.35879102203436325}
      hip_adduction: {kp: 15.410276083880062, kd: 1.0230350107024004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04282745721358727, phi_a_st: -0.4347668516659134, dphi_b: -0.04335604733607827, dphi_k_st: 0.06828801186678021, dphi_k_sw: 0.007989702878592944, dphi_a_st: 0.08509151977710433, bias: -0.5148826121902034}
      inter_leg: {phi_t_st: 0.024143260994015633, phi_il: 0.030188151746141412, phi_k_st: 0.03854363412149669, phi_k_sw: -0.14137337016223092, phi_a_st: 0.10610843797451947, dphi_il: -0.25437711074086505, bias: 0.5370765454257183}
      stance_knee: {phi_k_st: -0.08444438795999323, dphi_k_st: 0.25040663624880655, bias: 0.06681280445142278}
      swing_knee: {phi_k_sw: 0.1715567597242818, dphi_k_sw: 0.055666086471989014, bias: -0.18807967704880849}
      stance_ankle: {phi_b: -0.08427961977463627, phi_k_st: -0.02285040941944679, phi_a_st: 0.15889344156082402, phi_a_sw: 0.10078634038370604, dphi_t_st: -0.027635361410220074, dphi_il: -0.010052724807641562, dphi_k_st: -0.14387856286952874, dphi_a_st: -0.012795118050255133, dphi_a_sw: 0.01589778031443803, bias: -0.5831606019911082}
      swing_ankle: {phi_a_sw: 0.00012616697881121484, dphi_a_sw: -0.13273024408236644, bias: 0.06745486857565289}
      hip_adduction: {phi_a_st: 0.11362382748629471, dphi_a_st: -0.051951775794809946, phi_roll: 0.07369527663395138, phi_yaw: -0.10769836026839605, phi_add: 0.19180592669373447, dphi_roll: 0.23103857935614983, dphi_yaw: 0.048779386131407074, dphi_add: -0.16022530997712014, bias: 0.15705175400223936}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8658403484841151, inter_leg: 0.9537612081103981, stance_knee: 1.0194337991823006, swing_knee: 0.8151824655889559, stance_ankle: 1.0773675302487993, swing_ankle: 1.029487768784529, hip_adduction: 0.9014212946073057}
    pd_gains:
      upper_body: {kp: 36.88579787658596, kd: 1.1293704565734988}
      inter_leg: {kp: 28.11565111150427, kd: 0.2974473859560013}
      stance_knee: {kp: 39.587099097689006, kd: 1.2993381336039485}
      swing_knee: {kp: 2.797797059033691, kd: 0.0679316563401034}
      stance_ankle: {kp: 34.541718165695976, kd: 0.36718190853687516}
      swing_ankle: {kp: 6.851043478647343, kd: 0.34631845957786067}
      hip_adduction: {kp: 15.402592898237474, kd: 1.0439416873093663}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04631917365139385, phi_a_st: -0.40977189120759233, dphi_b: -0.06255574893985065, dphi_k_st: 0.06141002812959662, dphi_k_sw: -0.00242729388697377, dphi_a_st: 0.08185840716913906, bias: -0.5108048746305037}
      inter_leg: {phi_t_st: 0.04470504367158496, phi_il: 0.05472802119592364, phi_k_st: 0.02658142658809913, phi_k_sw: -0.1302744352527784, phi_a_st: 0.13808864288301165, dphi_il: -0.25047004886132623, bias: 0.5171866549833739}
      stance_knee: {phi_k_st: -0.09840411894206612, dphi_k_st: 0.23800014554690357, bias: 0.07592785866512841}
      swing_knee: {phi_k_sw: 0.16852535996299325, dphi_k_sw: 0.05856015699279292, bias: -0.19344777409283906}
      stance_ankle: {phi_b: -0.07443511270829906, phi_k_st: 0.0029770523322213372, phi_a_st: 0.16199708880141453, phi_a_sw: 0.09281473958100939, dphi_t_st: 0.0020293996299713766, dphi_il: -0.0074464046914192675, dphi_k_st: -0.05384829297670798, dphi_a_st: 0.010760815856407022, dphi_a_sw: 0.007976640794480905, bias: -0.5750284219017766}
      swing_ankle: {phi_a_sw: 0.08247319194275465, dphi_a_sw: -0.12342229592282268, bias: 0.06317093369863586}
      hip_adduction: {phi_a_st: 0.16640126845263145, dphi_a_st: -0.0673024011615453, phi_roll: 0.06676252394492573, phi_yaw: -0.10931130336416653, phi_add: 0.18503275590035806, dphi_roll: 0.25077415798093017, dphi_yaw: 0.07050488856416381, dphi_add: -0.13772197257600582, bias: 0.17337709984106547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8822585242720614, inter_leg: 0.9478638007104713, stance_knee: 0.9742051447984825, swing_knee: 0.8206303872881686, stance_ankle: 1.0666084276998014, swing_ankle: 1.021794245208864, hip_adduction: 0.8136620512588543}
    pd_gains:
      upper_body: {kp: 36.92043451363538, kd: 1.1131193710558276}
      inter_leg: {kp: 28.11147444954196, kd: 0.2628070671479546}
      stance_knee: {kp: 39.58587068110318, kd: 1.2670234712943482}
      swing_knee: {kp: 2.8100760685167425, kd: 0.06859639797351735}
      stance_ankle: {kp: 34.464631707208426, kd: 0.4071649459354543}
      swing_ankle: {kp: 6.884547455082731, kd: 0.3526271599241376}
      hip_adduction: {kp: 15.40294354636037, kd: 1.0620984874367514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04966071117698051, phi_a_st: -0.398879619410444, dphi_b: -0.08728440724315253, dphi_k_st: 0.10787939121520705, dphi_k_sw: -0.00692600902991404, dphi_a_st: 0.07309733774514858, bias: -0.499441078784331}
      inter_leg: {phi_t_st: 0.03528269365172485, phi_il: 0.05979071389084433, phi_k_st: 0.005755692336031349, phi_k_sw: -0.12750768239723978, phi_a_st: 0.13849852446562522, dphi_il: -0.21425344417788136, bias: 0.5293877825832864}
      stance_knee: {phi_k_st: -0.09525892365772452, dphi_k_st: 0.20962712989433316, bias: 0.06551234333909323}
      swing_knee: {phi_k_sw: 0.15481328363646102, dphi_k_sw: 0.05351020527143677, bias: -0.14218980960177116}
      stance_ankle: {phi_b: -0.06280561467984315, phi_k_st: 0.0017841909495332504, phi_a_st: 0.13631059329877876, phi_a_sw: 0.11545215259639183, dphi_t_st: -0.008914664285412426, dphi_il: -0.008252093045075355, dphi_k_st: -0.041230543953936466, dphi_a_st: 0.0036290812573846493, dphi_a_sw: 0.023311770663690997, bias: -0.5674281662642311}
      swing_ankle: {phi_a_sw: 0.1016479452515941, dphi_a_sw: -0.10901290692981688, bias: 0.06933498020477316}
      hip_adduction: {phi_a_st: 0.16401325246986853, dphi_a_st: -0.0579826971445187, phi_roll: 0.05389780449849722, phi_yaw: -0.11189936684612205, phi_add: 0.17544482270969494, dphi_roll: 0.22701151371013406, dphi_yaw: 0.07706091709875672, dphi_add: -0.11837694899209758, bias: 0.2056381041782824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8706038504773463, inter_leg: 0.9851126419152972, stance_knee: 0.9795687877883138, swing_knee: 0.8257862169673337, stance_ankle: 1.0768442425245905, swing_ankle: 1.0039550157657255, hip_adduction: 0.8838799518356111}
    pd_gains:
      upper_body: {kp: 36.90355606521575, kd: 1.0784465000593484}
      inter_leg: {kp: 28.099926765731883, kd: 0.31761858303202345}
      stance_knee: {kp: 39.59066323792041, kd: 1.2638729376183546}
      swing_knee: {kp: 2.80344383839521, kd: 0.06776920336209427}
      stance_ankle: {kp: 34.47865392144258, kd: 0.37309788564004615}
      swing_ankle: {kp: 6.856985781193445, kd: 0.36219415187108156}
      hip_adduction: {kp: 15.41431668563935, kd: 1.020606742979262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04332366353357871, phi_a_st: -0.44961121654392733, dphi_b: -0.035919384359574175, dphi_k_st: 0.05116338056790369, dphi_k_sw: 0.003082962924420684, dphi_a_st: 0.09060384774884482, bias: -0.4960004826069231}
      inter_leg: {phi_t_st: 0.024215996095114937, phi_il: 0.05909868361722952, phi_k_st: 0.045396885523979476, phi_k_sw: -0.1891222897221491, phi_a_st: 0.1357941381135797, dphi_il: -0.26656714109830965, bias: 0.5384153784316328}
      stance_knee: {phi_k_st: -0.08840190055786076, dphi_k_st: 0.2129623334993351, bias: 0.07728749065213256}
      swing_knee: {phi_k_sw: 0.17577226628641462, dphi_k_sw: 0.05395816408641115, bias: -0.1433841674064778}
      stance_ankle: {phi_b: -0.07242191615746425, phi_k_st: -0.012374375898913012, phi_a_st: 0.20088924108401693, phi_a_sw: 0.15512469418241637, dphi_t_st: -0.029496053683388486, dphi_il: -0.0015179593116993653, dphi_k_st: -0.05589543197824341, dphi_a_st: 0.0048422731695158434, dphi_a_sw: 0.012777339978696907, bias: -0.5767862333423744}
      swing_ankle: {phi_a_sw: 0.05321878630632534, dphi_a_sw: -0.1349392444661072, bias: 0.07435586222139584}
      hip_adduction: {phi_a_st: 0.1674271074791594, dphi_a_st: -0.051177620418086975, phi_roll: 0.052703103903632045, phi_yaw: -0.12623286818835774, phi_add: 0.16585574925305444, dphi_roll: 0.19084905231250465, dphi_yaw: 0.0667588254658705, dphi_add: -0.15889474410997179, bias: 0.16714362687067685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886558809512963, inter_leg: 0.9817731724447222, stance_knee: 0.9933395778143472, swing_knee: 0.8167235237902318, stance_ankle: 1.101620055391936, swing_ankle: 1.029528390166466, hip_adduction: 0.8838799518356111}
    pd_gains:
      upper_body: {kp: 36.91681143558354, kd: 1.0784465000593484}
      inter_leg: {kp: 28.111624167507536, kd: 0.3028365016088912}
      stance_knee: {kp: 39.574027401727506, kd: 1.2590211302308643}
      swing_knee: {kp: 2.7913359432434857, kd: 0.060931586688475675}
      stance_ankle: {kp: 34.48592598261554, kd: 0.40184684950512417}
      swing_ankle: {kp: 6.876712311688836, kd: 0.35450808764710573}
      hip_adduction: {kp: 15.414964386065959, kd: 1.0393239659244224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04332366353357871, phi_a_st: -0.44474932324206373, dphi_b: -0.04463695309203783, dphi_k_st: 0.05116338056790369, dphi_k_sw: -0.006523218589363748, dphi_a_st: 0.08947007744531547, bias: -0.5114803315209441}
      inter_leg: {phi_t_st: 0.029876947466551895, phi_il: 0.05909868361722952, phi_k_st: 0.013284150801373382, phi_k_sw: -0.14048736842067097, phi_a_st: 0.13602923650755755, dphi_il: -0.26656714109830965, bias: 0.5210164451207072}
      stance_knee: {phi_k_st: -0.08840190055786076, dphi_k_st: 0.2129623334993351, bias: 0.07371588975390139}
      swing_knee: {phi_k_sw: 0.17577226628641462, dphi_k_sw: 0.03324250486634552, bias: -0.17086117095881656}
      stance_ankle: {phi_b: -0.07680426558958596, phi_k_st: -0.00814083327680275, phi_a_st: 0.20088924108401693, phi_a_sw: 0.15512469418241637, dphi_t_st: -0.006907684405200525, dphi_il: -0.024030620209509936, dphi_k_st: -0.05589543197824341, dphi_a_st: 0.017128015216313183, dphi_a_sw: 0.014223031270649708, bias: -0.5767862333423744}
      swing_ankle: {phi_a_sw: 0.09972693511966911, dphi_a_sw: -0.1349392444661072, bias: 0.06614288314015228}
      hip_adduction: {phi_a_st: 0.1674271074791594, dphi_a_st: -0.06123312774469403, phi_roll: 0.06059108679049421, phi_yaw: -0.09807007069274264, phi_add: 0.1797059322916344, dphi_roll: 0.219231700830193, dphi_yaw: 0.0667588254658705, dphi_add: -0.1363889445669567, bias: 0.1696349806696257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.90797791198708, inter_leg: 0.9410547128658906, stance_knee: 0.9831649092583843, swing_knee: 0.8263235320700353, stance_ankle: 1.0752675951998165, swing_ankle: 1.0029218835924654, hip_adduction: 0.8982310049298589}
    pd_gains:
      upper_body: {kp: 36.93604898297556, kd: 1.0840176714858911}
      inter_leg: {kp: 28.098559216845448, kd: 0.247945736084919}
      stance_knee: {kp: 39.584603410581714, kd: 1.25109488730478}
      swing_knee: {kp: 2.7638283364444183, kd: 0.058502097618976075}
      stance_ankle: {kp: 34.47966490513817, kd: 0.3617949886673755}
      swing_ankle: {kp: 6.809587386068844, kd: 0.39294001775627363}
      hip_adduction: {kp: 15.406451046891405, kd: 1.0257686390060583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06166914901865135, phi_a_st: -0.4144425191175995, dphi_b: -0.047775052013984055, dphi_k_st: 0.060011088233365206, dphi_k_sw: 0.00896677730393684, dphi_a_st: 0.08164141897513136, bias: -0.5157714347639879}
      inter_leg: {phi_t_st: 0.03581002426618322, phi_il: 0.06220357039044449, phi_k_st: 0.03375059866927346, phi_k_sw: -0.1451880827923773, phi_a_st: 0.15203747464441975, dphi_il: -0.255865619721797, bias: 0.5346571002762969}
      stance_knee: {phi_k_st: -0.08971619085981032, dphi_k_st: 0.21212670556700422, bias: 0.07365959059963838}
      swing_knee: {phi_k_sw: 0.12891772949442012, dphi_k_sw: 0.018628014042412055, bias: -0.13885719899912827}
      stance_ankle: {phi_b: -0.0901698211756091, phi_k_st: -0.004964107608819079, phi_a_st: 0.1533351837603877, phi_a_sw: 0.10710170446513415, dphi_t_st: -0.0022879203734073785, dphi_il: -0.002361637997011709, dphi_k_st: -0.04674659741932496, dphi_a_st: -0.013785950005373707, dphi_a_sw: 0.029894041647298867, bias: -0.6038631052984864}
      swing_ankle: {phi_a_sw: 0.08929999938200042, dphi_a_sw: -0.10508503177853096, bias: 0.06743409669816129}
      hip_adduction: {phi_a_st: 0.17076896341092415, dphi_a_st: -0.0496895373140699, phi_roll: 0.0685870410154688, phi_yaw: -0.07629728124423807, phi_add: 0.18990883583956455, dphi_roll: 0.2309502167626276, dphi_yaw: 0.0778350853322521, dphi_add: -0.1480527862080499, bias: 0.1434627746583625}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8334996114527317, inter_leg: 0.981621483354352, stance_knee: 0.987856132053194, swing_knee: 0.8072916566616114, stance_ankle: 1.089089871339542, swing_ankle: 1.0201706772139094, hip_adduction: 0.9179793595090928}
    pd_gains:
      upper_body: {kp: 36.940065826298564, kd: 1.124374156611866}
      inter_leg: {kp: 28.112773434704557, kd: 0.2580447088969406}
      stance_knee: {kp: 39.579444643096906, kd: 1.313005273818898}
      swing_knee: {kp: 2.7920402187257563, kd: 0.06416078714066088}
      stance_ankle: {kp: 34.51341291381379, kd: 0.4000073063263498}
      swing_ankle: {kp: 6.862725894570653, kd: 0.34702904827568004}
      hip_adduction: {kp: 15.417380057017592, kd: 1.0403351004040742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.036336830742717846, phi_a_st: -0.43851035692686396, dphi_b: -0.03965819843323333, dphi_k_st: 0.12321508787200122, dphi_k_sw: -0.009337784736437876, dphi_a_st: 0.07715486513390016, bias: -0.5059201498732601}
      inter_leg: {phi_t_st: 0.023452574165473423, phi_il: 0.05410855584811429, phi_k_st: 0.04555733814062711, phi_k_sw: -0.163658399353112, phi_a_st: 0.14957420412171107, dphi_il: -0.2562107288411201, bias: 0.5367737857025932}
      stance_knee: {phi_k_st: -0.10793741703827654, dphi_k_st: 0.2128322836386573, bias: 0.07588281139926822}
      swing_knee: {phi_k_sw: 0.1536882580548075, dphi_k_sw: 0.02009936973634917, bias: -0.1986267169702281}
      stance_ankle: {phi_b: -0.061184314629583035, phi_k_st: -0.015635095271890463, phi_a_st: 0.14263047552795946, phi_a_sw: 0.12795929328281275, dphi_t_st: 0.005929939961134877, dphi_il: -0.0045284195216726535, dphi_k_st: -0.057885709565576864, dphi_a_st: 0.010311331024735353, dphi_a_sw: 0.012104160304980254, bias: -0.5760691263852942}
      swing_ankle: {phi_a_sw: 0.09240700803462658, dphi_a_sw: -0.1275964070518912, bias: 0.06527001865589811}
      hip_adduction: {phi_a_st: 0.17225037867196688, dphi_a_st: -0.05170044177329248, phi_roll: 0.055862564912041814, phi_yaw: -0.10535439623737808, phi_add: 0.18869615911198295, dphi_roll: 0.20763238679981594, dphi_yaw: 0.06909115497497098, dphi_add: -0.1311478712103652, bias: 0.16346498869611042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8394618306526171, inter_leg: 0.9378865775626984, stance_knee: 0.9722016214187361, swing_knee: 0.8209841614696629, stance_ankle: 1.0826219623246172, swing_ankle: 1.0029074023926963, hip_adduction: 0.8578926732102794}
    pd_gains:
      upper_body: {kp: 36.92538365857198, kd: 1.1350995047322532}
      inter_leg: {kp: 28.110827649121212, kd: 0.28408963113303004}
      stance_knee: {kp: 39.57184586674959, kd: 1.301695262509438}
      swing_knee: {kp: 2.7989901507483053, kd: 0.07346630054754644}
      stance_ankle: {kp: 34.461379523638385, kd: 0.3746291488367516}
      swing_ankle: {kp: 6.825857580894467, kd: 0.37107867190708266}
      hip_adduction: {kp: 15.384134305526139, kd: 1.0154950091913741}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05430316950004414, phi_a_st: -0.4792008040969484, dphi_b: -0.02528192964165666, dphi_k_st: 0.12450156273994642, dphi_k_sw: 0.005365547919391523, dphi_a_st: 0.07901480501019091, bias: -0.5127810230503788}
      inter_leg: {phi_t_st: 0.031166764948040302, phi_il: 0.05606562929443958, phi_k_st: 0.011127117795496135, phi_k_sw: -0.14284891046230763, phi_a_st: 0.1343004093732006, dphi_il: -0.2720350429995323, bias: 0.5479507674951554}
      stance_knee: {phi_k_st: -0.07479208022543316, dphi_k_st: 0.2390274051171516, bias: 0.06955945894566892}
      swing_knee: {phi_k_sw: 0.1697553530015828, dphi_k_sw: 0.05776988489334874, bias: -0.13160263936337377}
      stance_ankle: {phi_b: -0.04226205429740724, phi_k_st: -0.004216513851874266, phi_a_st: 0.15588994462306976, phi_a_sw: 0.11057665928132696, dphi_t_st: -0.011093759893612588, dphi_il: -0.000840521461171838, dphi_k_st: -0.1484940762804764, dphi_a_st: 0.000774517673503059, dphi_a_sw: 0.015587322426675094, bias: -0.5553070424321472}
      swing_ankle: {phi_a_sw: 0.016212375624730435, dphi_a_sw: -0.1097200322220531, bias: 0.07736193298518117}
      hip_adduction: {phi_a_st: 0.1349804594970373, dphi_a_st: -0.08455724248187983, phi_roll: 0.05087334238011976, phi_yaw: -0.12679296192267414, phi_add: 0.18654817845898217, dphi_roll: 0.24259196885856882, dphi_yaw: 0.04409037450251029, dphi_add: -0.1412099599242972, bias: 0.178074614388652}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8845856178244098, inter_leg: 0.9438634114159955, stance_knee: 0.9929644714711165, swing_knee: 0.8062857509374575, stance_ankle: 1.0873512359492565, swing_ankle: 1.0112866844868171, hip_adduction: 0.8142459698348398}
    pd_gains:
      upper_body: {kp: 36.929177174129286, kd: 1.096411402905317}
      inter_leg: {kp: 28.101898718361397, kd: 0.27891007602176027}
      stance_knee: {kp: 39.565539820437955, kd: 1.297160222417471}
      swing_knee: {kp: 2.7648483186634683, kd: 0.062825678673456}
      stance_ankle: {kp: 34.48421616335985, kd: 0.40388140427588126}
      swing_ankle: {kp: 6.819523296962936, kd: 0.3502219478065788}
      hip_adduction: {kp: 15.419422322082156, kd: 1.055630862214008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04907294274355384, phi_a_st: -0.39752602284229677, dphi_b: -0.0273441084250585, dphi_k_st: 0.07627869028652295, dphi_k_sw: -0.006930994466147835, dphi_a_st: 0.08922262817443533, bias: -0.4897468523545991}
      inter_leg: {phi_t_st: 0.031488102342756015, phi_il: 0.037426559772920316, phi_k_st: 0.034156111575856414, phi_k_sw: -0.13128016492578404, phi_a_st: 0.1441629004775129, dphi_il: -0.2709492135234729, bias: 0.5371349409543626}
      stance_knee: {phi_k_st: -0.06942161940065392, dphi_k_st: 0.2231265681645475, bias: 0.05762355980607555}
      swing_knee: {phi_k_sw: 0.1483901272227177, dphi_k_sw: 0.055903460587246864, bias: -0.19144257477136795}
      stance_ankle: {phi_b: -0.059526850618107696, phi_k_st: -0.026794107550267898, phi_a_st: 0.1497505789676179, phi_a_sw: 0.14722071975438514, dphi_t_st: -0.005168938846980043, dphi_il: -0.022581363995039284, dphi_k_st: -0.03500272029542386, dphi_a_st: -0.008811718821120229, dphi_a_sw: -0.00939710568106631, bias: -0.5738526289820421}
      swing_ankle: {phi_a_sw: 0.014957215124517507, dphi_a_sw: -0.15033688439253015, bias: 0.09332220975843751}
      hip_adduction: {phi_a_st: 0.14327093733321158, dphi_a_st: -0.04163970835566094, phi_roll: 0.06892564314951886, phi_yaw: -0.11923543823336152, phi_add: 0.16805805669345855, dphi_roll: 0.2262119905510893, dphi_yaw: 0.0544525464518997, dphi_add: -0.12088533247735948, bias: 0.16659035316118148}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8584765758869802, inter_leg: 0.9643179214283341, stance_knee: 0.9992519116977786, swing_knee: 0.8521029122024051, stance_ankle: 1.0915303810619483, swing_ankle: 1.0092042422600982, hip_adduction: 0.8805936188831763}
    pd_gains:
      upper_body: {kp: 36.91181032953427, kd: 1.1135712126677246}
      inter_leg: {kp: 28.131818807305915, kd: 0.29558966160273353}
      stance_knee: {kp: 39.5776609856575, kd: 1.2680484539819525}
      swing_knee: {kp: 2.765023180389267, kd: 0.047327791603147505}
      stance_ankle: {kp: 34.50930284990089, kd: 0.3989776546112148}
      swing_ankle: {kp: 6.846977998799017, kd: 0.3872401900322606}
      hip_adduction: {kp: 15.407003682648954, kd: 1.043283561163097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059542496246820245, phi_a_st: -0.4232771823362315, dphi_b: -0.03957309545093331, dphi_k_st: 0.07276832571792365, dphi_k_sw: -0.01588439635434398, dphi_a_st: 0.1039053250728308, bias: -0.4928236329569739}
      inter_leg: {phi_t_st: 0.0012179357294366546, phi_il: 0.040028373110275024, phi_k_st: 0.03671243211639233, phi_k_sw: -0.15821495225463897, phi_a_st: 0.1262178565687613, dphi_il: -0.27102050323436283, bias: 0.5320265018832394}
      stance_knee: {phi_k_st: -0.08407087455280693, dphi_k_st: 0.2382392209951779, bias: 0.0965506549392368}
      swing_knee: {phi_k_sw: 0.18466199996959795, dphi_k_sw: 0.04647937098065454, bias: -0.1899885985738191}
      stance_ankle: {phi_b: -0.05452581961556345, phi_k_st: -0.012743313262126854, phi_a_st: 0.14563734115669508, phi_a_sw: 0.14119136716925484, dphi_t_st: -0.017264712408340543, dphi_il: -0.01861907409424965, dphi_k_st: -0.04363616131322437, dphi_a_st: -0.00032582475161893176, dphi_a_sw: 0.014072956172407062, bias: -0.5758375035935335}
      swing_ankle: {phi_a_sw: 0.060823601399975995, dphi_a_sw: -0.11659067230177923, bias: 0.07830012901216858}
      hip_adduction: {phi_a_st: 0.1564762870504925, dphi_a_st: -0.057465169971840216, phi_roll: 0.0643741353806073, phi_yaw: -0.08513023869491147, phi_add: 0.1839332573519199, dphi_roll: 0.20956611928950836, dphi_yaw: 0.05688331564911319, dphi_add: -0.12019171855951355, bias: 0.1787323333659021}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8740447195967112, inter_leg: 0.9430144726614103, stance_knee: 1.0022484783538428, swing_knee: 0.8171666089743628, stance_ankle: 1.0873544747825805, swing_ankle: 1.0283698750140258, hip_adduction: 0.8105453491777882}
    pd_gains:
      upper_body: {kp: 36.92740097726507, kd: 1.1119976661013928}
      inter_leg: {kp: 28.106788845100443, kd: 0.26951094478542686}
      stance_knee: {kp: 39.574981313751785, kd: 1.294130171338916}
      swing_knee: {kp: 2.7997701990533996, kd: 0.0843938524023551}
      stance_ankle: {kp: 34.47716430142113, kd: 0.4050786244694688}
      swing_ankle: {kp: 6.856374345115353, kd: 0.35255811503846884}
      hip_adduction: {kp: 15.404913497546032, kd: 1.0464787166027005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05301728937518222, phi_a_st: -0.41504221332307695, dphi_b: -0.07129125243779652, dphi_k_st: 0.061042119227582806, dphi_k_sw: -0.020586356587587826, dphi_a_st: 0.0757584596554079, bias: -0.5069029345674478}
      inter_leg: {phi_t_st: 0.03944355516536793, phi_il: 0.06324005195177582, phi_k_st: 0.023352569049054694, phi_k_sw: -0.16025145314111508, phi_a_st: 0.13099559465070681, dphi_il: -0.25443058720809597, bias: 0.5211561856825622}
      stance_knee: {phi_k_st: -0.09080968804205358, dphi_k_st: 0.23703469850256698, bias: 0.08615465555919016}
      swing_knee: {phi_k_sw: 0.15237853294116144, dphi_k_sw: 0.034132256219481794, bias: -0.19846225042867946}
      stance_ankle: {phi_b: -0.05414448233060891, phi_k_st: -0.012110732293647978, phi_a_st: 0.12908787143710282, phi_a_sw: 0.09347413446816276, dphi_t_st: -0.0001448843212450312, dphi_il: -0.0066077902734822044, dphi_k_st: -0.06152180583525025, dphi_a_st: 0.0012690930322738837, dphi_a_sw: 0.01743368895633813, bias: -0.5553389059241575}
      swing_ankle: {phi_a_sw: 0.023639858716723854, dphi_a_sw: -0.11819256567964564, bias: 0.06528875969151254}
      hip_adduction: {phi_a_st: 0.18706571259691832, dphi_a_st: -0.06214176081292607, phi_roll: 0.07251381730531514, phi_yaw: -0.09785887658669376, phi_add: 0.17980471721339786, dphi_roll: 0.22980863653066685, dphi_yaw: 0.061482483005394405, dphi_add: -0.14692815070651352, bias: 0.1771321206068734}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9057140889072317, inter_leg: 0.9624417859658754, stance_knee: 0.9558147669593764, swing_knee: 0.8103244785821541, stance_ankle: 1.0750979892548087, swing_ankle: 1.0229369431570388, hip_adduction: 0.8979773695406918}
    pd_gains:
      upper_body: {kp: 36.89943754020351, kd: 1.1450441492446832}
      inter_leg: {kp: 28.10136214347377, kd: 0.3168910739728235}
      stance_knee: {kp: 39.59457106610452, kd: 1.2807437984172914}
      swing_knee: {kp: 2.799110163623761, kd: 0.0727791370453286}
      stance_ankle: {kp: 34.48102111392873, kd: 0.4040442118125458}
      swing_ankle: {kp: 6.817632338068018, kd: 0.3645742943038201}
      hip_adduction: {kp: 15.418052607572532, kd: 1.0574165093142591}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047526720639263345, phi_a_st: -0.3966205125361949, dphi_b: -0.03554090053276354, dphi_k_st: 0.11255066902565247, dphi_k_sw: -0.015020242117448358, dphi_a_st: 0.10518219749471582, bias: -0.4911979510725056}
      inter_leg: {phi_t_st: 0.026681041214018417, phi_il: 0.0535882258549392, phi_k_st: 0.039759171080621644, phi_k_sw: -0.1938538626499555, phi_a_st: 0.13960401670416553, dphi_il: -0.224711578562811, bias: 0.5387889106272894}
      stance_knee: {phi_k_st: -0.11191381696476439, dphi_k_st: 0.20785175026615516, bias: 0.08108436726538171}
      swing_knee: {phi_k_sw: 0.13215135648677184, dphi_k_sw: 0.05973581772545976, bias: -0.14141919309638873}
      stance_ankle: {phi_b: -0.06586090053854605, phi_k_st: -0.008267882798050815, phi_a_st: 0.14260170790420107, phi_a_sw: 0.10833562941716686, dphi_t_st: -0.000681411396346243, dphi_il: 0.01755359694042065, dphi_k_st: -0.051127515736576326, dphi_a_st: 0.011885479653105576, dphi_a_sw: 0.003980554033089287, bias: -0.569527466018627}
      swing_ankle: {phi_a_sw: 0.05695488697907059, dphi_a_sw: -0.14193968734657783, bias: 0.06745799168689057}
      hip_adduction: {phi_a_st: 0.15936324572612248, dphi_a_st: -0.07528446195772899, phi_roll: 0.052539454061576785, phi_yaw: -0.10966655296662195, phi_add: 0.15619849209301997, dphi_roll: 0.21781262576875784, dphi_yaw: 0.047286387807844096, dphi_add: -0.15941007109831273, bias: 0.16340296027972864}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8863380095782599, inter_leg: 0.9851126419152972, stance_knee: 0.9675765142118639, swing_knee: 0.8097463862246295, stance_ankle: 1.0912792554261614, swing_ankle: 1.0039550157657255, hip_adduction: 0.8927971543193073}
    pd_gains:
      upper_body: {kp: 36.90355606521575, kd: 1.1402690674943188}
      inter_leg: {kp: 28.099926765731883, kd: 0.31761858303202345}
      stance_knee: {kp: 39.53833451611916, kd: 1.2936339915969155}
      swing_knee: {kp: 2.797055946762993, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.47865392144258, kd: 0.40831211042564}
      swing_ankle: {kp: 6.842918902758297, kd: 0.35186848076032906}
      hip_adduction: {kp: 15.41431668563935, kd: 1.020606742979262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06544399839443073, phi_a_st: -0.4001060986568637, dphi_b: -0.035919384359574175, dphi_k_st: 0.03955009956274078, dphi_k_sw: 0.003082962924420684, dphi_a_st: 0.09250787619866804, bias: -0.4960004826069231}
      inter_leg: {phi_t_st: 0.026564856869338536, phi_il: 0.04332384083785384, phi_k_st: 0.005357141125624918, phi_k_sw: -0.12675957080460068, phi_a_st: 0.14758541466998265, dphi_il: -0.27066793108544424, bias: 0.5384153784316328}
      stance_knee: {phi_k_st: -0.1118234348525144, dphi_k_st: 0.24341612688580092, bias: 0.07728749065213256}
      swing_knee: {phi_k_sw: 0.14694329074732665, dphi_k_sw: 0.05395816408641115, bias: -0.13792550836815612}
      stance_ankle: {phi_b: -0.07276431990845879, phi_k_st: -0.004138290695327698, phi_a_st: 0.1450356111147215, phi_a_sw: 0.15029048297918476, dphi_t_st: 0.0054473908362309385, dphi_il: -0.0015179593116993653, dphi_k_st: -0.04154183973093821, dphi_a_st: 0.007095254214602258, dphi_a_sw: 0.016385877399746077, bias: -0.5718814575402307}
      swing_ankle: {phi_a_sw: 0.05321878630632534, dphi_a_sw: -0.13510551549125513, bias: 0.08984232029996504}
      hip_adduction: {phi_a_st: 0.1614898021064946, dphi_a_st: -0.07568180630332044, phi_roll: 0.052703103903632045, phi_yaw: -0.10900436328991865, phi_add: 0.15301753264763931, dphi_roll: 0.21507391292480801, dphi_yaw: 0.0721883769880843, dphi_add: -0.15889474410997179, bias: 0.16714362687067685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9104027192406429, inter_leg: 0.9689929823183575, stance_knee: 0.9967786491943758, swing_knee: 0.8206315930384743, stance_ankle: 1.070442079341844, swing_ankle: 1.0013009531013333, hip_adduction: 0.8730518580121719}
    pd_gains:
      upper_body: {kp: 36.929652630837744, kd: 1.0370686736633086}
      inter_leg: {kp: 28.093975171655394, kd: 0.3149306211296531}
      stance_knee: {kp: 39.54142114788539, kd: 1.2931872175960268}
      swing_knee: {kp: 2.800731555374379, kd: 0.07239180387669455}
      stance_ankle: {kp: 34.48578628838678, kd: 0.37213307814549984}
      swing_ankle: {kp: 6.825916878407359, kd: 0.3641456038741673}
      hip_adduction: {kp: 15.432033251950548, kd: 1.0222924337068877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05727319354133924, phi_a_st: -0.4226665993416533, dphi_b: -0.01583018883664096, dphi_k_st: 0.04650681168517448, dphi_k_sw: -0.0001544514007150717, dphi_a_st: 0.09041530483526831, bias: -0.4953887614768721}
      inter_leg: {phi_t_st: 0.02518889752521539, phi_il: 0.043849830423921356, phi_k_st: 0.04489740810959899, phi_k_sw: -0.19811383924149228, phi_a_st: 0.16066126690685556, dphi_il: -0.27057074018991223, bias: 0.5372351510533643}
      stance_knee: {phi_k_st: -0.116849200845589, dphi_k_st: 0.25036556158601236, bias: 0.05935315516544862}
      swing_knee: {phi_k_sw: 0.13858206689982225, dphi_k_sw: 0.06417143987145067, bias: -0.14596769485857913}
      stance_ankle: {phi_b: -0.06889401912663937, phi_k_st: -0.013456280358904811, phi_a_st: 0.158733618830178, phi_a_sw: 0.10706497021782459, dphi_t_st: -0.02785695437744952, dphi_il: -0.006049786761203225, dphi_k_st: -0.09692266538731449, dphi_a_st: 0.006283398152417326, dphi_a_sw: 0.025459413978624657, bias: -0.5607609725206215}
      swing_ankle: {phi_a_sw: 0.05353146887452002, dphi_a_sw: -0.12327328067978183, bias: 0.083865810680947}
      hip_adduction: {phi_a_st: 0.20563756481323087, dphi_a_st: -0.07624546874016994, phi_roll: 0.06026081767618517, phi_yaw: -0.12664158438461076, phi_add: 0.1466089733154156, dphi_roll: 0.2073978947676148, dphi_yaw: 0.04383328366362153, dphi_add: -0.11068533218474061, bias: 0.1651232793790668}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9100034720917624, inter_leg: 0.934711435446444, stance_knee: 0.9777214924358282, swing_knee: 0.8234276119505444, stance_ankle: 1.0783351185694325, swing_ankle: 1.0020624149496453, hip_adduction: 0.8917440286197715}
    pd_gains:
      upper_body: {kp: 36.90117911797237, kd: 1.1197870749200725}
      inter_leg: {kp: 28.096907755078682, kd: 0.32151222478898284}
      stance_knee: {kp: 39.541040046926575, kd: 1.2585243301489761}
      swing_knee: {kp: 2.7975621475377195, kd: 0.07459882006429569}
      stance_ankle: {kp: 34.46319461888125, kd: 0.3786585470987473}
      swing_ankle: {kp: 6.825853129517092, kd: 0.35598909863168476}
      hip_adduction: {kp: 15.407673229999709, kd: 1.0297169903174066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060810983558540574, phi_a_st: -0.4497833488542624, dphi_b: -0.0863299387132508, dphi_k_st: 0.03412009983448816, dphi_k_sw: -0.02338639239036074, dphi_a_st: 0.07357412071305193, bias: -0.5138804524043892}
      inter_leg: {phi_t_st: 0.04874681401525144, phi_il: 0.07496206441651278, phi_k_st: 0.03215609328709222, phi_k_sw: -0.18467333653885892, phi_a_st: 0.12682124977264803, dphi_il: -0.25303377640088204, bias: 0.535766571606046}
      stance_knee: {phi_k_st: -0.1111599127040829, dphi_k_st: 0.24473869383541322, bias: 0.07867394568003616}
      swing_knee: {phi_k_sw: 0.13595121476803596, dphi_k_sw: 0.030974663868332374, bias: -0.1938504501854027}
      stance_ankle: {phi_b: -0.07185960805779312, phi_k_st: -0.013701714251008728, phi_a_st: 0.13788440281219205, phi_a_sw: 0.11192610128630821, dphi_t_st: -0.04397538775944717, dphi_il: -0.009478527276985397, dphi_k_st: -0.04690542035285249, dphi_a_st: -0.0011718153104363573, dphi_a_sw: 0.023985533350032597, bias: -0.5626505386408662}
      swing_ankle: {phi_a_sw: 0.054532230412706835, dphi_a_sw: -0.13336924827049149, bias: 0.06420302631801392}
      hip_adduction: {phi_a_st: 0.20301093677764123, dphi_a_st: -0.07459837037562361, phi_roll: 0.06775320063318502, phi_yaw: -0.10283859580609757, phi_add: 0.16137723473963758, dphi_roll: 0.23269407509225792, dphi_yaw: 0.05114423297324676, dphi_add: -0.14207306867548555, bias: 0.16582815921764227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8673304169416982, inter_leg: 0.955564339372508, stance_knee: 1.0257254456067746, swing_knee: 0.8199400399705234, stance_ankle: 1.073490595919522, swing_ankle: 1.0314025515328518, hip_adduction: 0.9212916378471059}
    pd_gains:
      upper_body: {kp: 36.88668222392425, kd: 1.1277723592103779}
      inter_leg: {kp: 28.127453980905592, kd: 0.30220518228730225}
      stance_knee: {kp: 39.576789350028776, kd: 1.2927358835508769}
      swing_knee: {kp: 2.797319417521992, kd: 0.08013926064203805}
      stance_ankle: {kp: 34.52507636429875, kd: 0.36612310562575895}
      swing_ankle: {kp: 6.848683813425926, kd: 0.33659987808865066}
      hip_adduction: {kp: 15.406863496930807, kd: 1.0329771654337276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052615562979741154, phi_a_st: -0.4038528130415778, dphi_b: -0.06303549746497487, dphi_k_st: 0.05809527408668645, dphi_k_sw: 0.006019956918614831, dphi_a_st: 0.08199510311243054, bias: -0.5181416490592393}
      inter_leg: {phi_t_st: 0.04211300896105225, phi_il: 0.05995960957505461, phi_k_st: 0.033578664976461926, phi_k_sw: -0.13380247576001184, phi_a_st: 0.1365533306539871, dphi_il: -0.26068474241007594, bias: 0.520723635157638}
      stance_knee: {phi_k_st: -0.09593300238852136, dphi_k_st: 0.23170727922492443, bias: 0.07210719750536591}
      swing_knee: {phi_k_sw: 0.17088614945172625, dphi_k_sw: 0.06537646126374444, bias: -0.19523007077629354}
      stance_ankle: {phi_b: -0.06543381985479196, phi_k_st: -0.010686361135581662, phi_a_st: 0.15342039743451483, phi_a_sw: 0.10665697321166803, dphi_t_st: -0.0025214741428077345, dphi_il: -0.016314290247162636, dphi_k_st: -0.054926493548922095, dphi_a_st: 0.016918804590661897, dphi_a_sw: 0.017029979271416154, bias: -0.577471471809376}
      swing_ankle: {phi_a_sw: 0.09309452992989209, dphi_a_sw: -0.11587997571577383, bias: 0.07618392418123049}
      hip_adduction: {phi_a_st: 0.15965513114162408, dphi_a_st: -0.05534456549247827, phi_roll: 0.06862921616792526, phi_yaw: -0.11840534429240915, phi_add: 0.18354866163449976, dphi_roll: 0.2485773614844515, dphi_yaw: 0.06928071150699287, dphi_add: -0.1278140606697667, bias: 0.17849261099334543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8799885600846848, inter_leg: 0.9671559917498732, stance_knee: 0.9713406617582085, swing_knee: 0.80654014599333, stance_ankle: 1.0949367206198093, swing_ankle: 1.034405564161209, hip_adduction: 0.8155761394942339}
    pd_gains:
      upper_body: {kp: 36.92361889566439, kd: 1.0773327074400596}
      inter_leg: {kp: 28.116093600774914, kd: 0.31468153923249537}
      stance_knee: {kp: 39.58069797148923, kd: 1.2878173893293303}
      swing_knee: {kp: 2.805548927681944, kd: 0.06195355932586328}
      stance_ankle: {kp: 34.4835001404238, kd: 0.41276909012580415}
      swing_ankle: {kp: 6.843534398686568, kd: 0.36640945957502297}
      hip_adduction: {kp: 15.413053251162653, kd: 1.0523066283279863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05111202221184391, phi_a_st: -0.40192462346536667, dphi_b: -0.024622594681545606, dphi_k_st: 0.11376298859691253, dphi_k_sw: -0.011693395602713909, dphi_a_st: 0.08823234354226207, bias: -0.4948628149631826}
      inter_leg: {phi_t_st: 0.02596012884499772, phi_il: 0.06437603417555485, phi_k_st: 0.01256265166363591, phi_k_sw: -0.12289014384028912, phi_a_st: 0.15320827575046198, dphi_il: -0.22781456068150935, bias: 0.5281005572151365}
      stance_knee: {phi_k_st: -0.06802540482592029, dphi_k_st: 0.20292599285527885, bias: 0.05599594549118779}
      swing_knee: {phi_k_sw: 0.14738850052817762, dphi_k_sw: 0.06415446413233332, bias: -0.1409326735681021}
      stance_ankle: {phi_b: -0.0728855705584393, phi_k_st: -0.007654318344046391, phi_a_st: 0.14333682205453438, phi_a_sw: 0.15359630211607564, dphi_t_st: 0.0038887385178979295, dphi_il: 0.01897063666624626, dphi_k_st: -0.062127340168693354, dphi_a_st: 0.005172377118022714, dphi_a_sw: 0.005593608809891489, bias: -0.5638384649879186}
      swing_ankle: {phi_a_sw: 0.01076065566033075, dphi_a_sw: -0.14581474130043318, bias: 0.07133422079911754}
      hip_adduction: {phi_a_st: 0.1677142376318305, dphi_a_st: -0.05132235029486998, phi_roll: 0.05958861867534316, phi_yaw: -0.10970708878565766, phi_add: 0.16359701868968846, dphi_roll: 0.2183022355306387, dphi_yaw: 0.07723031288494583, dphi_add: -0.11226011661943995, bias: 0.20506879934122937}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8876266434045418, inter_leg: 0.963563917802235, stance_knee: 0.9857171791776063, swing_knee: 0.8067371124849081, stance_ankle: 1.0927346973620409, swing_ankle: 1.0135356326230884, hip_adduction: 0.8763654712196983}
    pd_gains:
      upper_body: {kp: 36.89272978515737, kd: 1.0257530294999573}
      inter_leg: {kp: 28.111180375240696, kd: 0.3023843319267124}
      stance_knee: {kp: 39.51417180314955, kd: 1.2806517194123914}
      swing_knee: {kp: 2.801316745933147, kd: 0.07029335681415143}
      stance_ankle: {kp: 34.48317813860779, kd: 0.39967145063550646}
      swing_ankle: {kp: 6.821260069576113, kd: 0.3528186497770909}
      hip_adduction: {kp: 15.417359245630571, kd: 1.0491230246250154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06328849762969023, phi_a_st: -0.41115595977829145, dphi_b: -0.014855810095051486, dphi_k_st: 0.0794406591308657, dphi_k_sw: 0.01618925156538349, dphi_a_st: 0.07977508058667863, bias: -0.5071733752809136}
      inter_leg: {phi_t_st: 0.03100288294064424, phi_il: 0.07160159027220883, phi_k_st: 0.01777241035485623, phi_k_sw: -0.1269002274999238, phi_a_st: 0.13433331290025718, dphi_il: -0.2536695587353509, bias: 0.5321785661053002}
      stance_knee: {phi_k_st: -0.09230248607621672, dphi_k_st: 0.23969652233348998, bias: 0.09451229940360026}
      swing_knee: {phi_k_sw: 0.15413458775432196, dphi_k_sw: 0.06703247431690088, bias: -0.1859041661510856}
      stance_ankle: {phi_b: -0.08184814629686829, phi_k_st: -0.01993284507376683, phi_a_st: 0.16190047156959025, phi_a_sw: 0.11673928151905656, dphi_t_st: -0.005315190910237459, dphi_il: -0.026558199181936366, dphi_k_st: -0.10364425829711471, dphi_a_st: -0.0029843259137024803, dphi_a_sw: 0.014535893645715722, bias: -0.5589378883080834}
      swing_ankle: {phi_a_sw: 0.10386691215508692, dphi_a_sw: -0.12057639549422469, bias: 0.08005911320533919}
      hip_adduction: {phi_a_st: 0.13104910584399798, dphi_a_st: -0.07228882549975563, phi_roll: 0.0556846290153212, phi_yaw: -0.09721799210239698, phi_add: 0.17867880777723355, dphi_roll: 0.21438095659742018, dphi_yaw: 0.0610888708448548, dphi_add: -0.11729425274696867, bias: 0.1660654041170047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.825640158640596, inter_leg: 0.977462301181307, stance_knee: 0.9912140438713569, swing_knee: 0.8458878965253585, stance_ankle: 1.0849326030793738, swing_ankle: 1.0041935465594725, hip_adduction: 0.8553203284393684}
    pd_gains:
      upper_body: {kp: 36.90124069973483, kd: 1.0584617497910538}
      inter_leg: {kp: 28.100968537920444, kd: 0.30063030813926717}
      stance_knee: {kp: 39.56181371428663, kd: 1.3096315514020829}
      swing_knee: {kp: 2.825765440546283, kd: 0.079225896138667}
      stance_ankle: {kp: 34.482556294487644, kd: 0.3829513275192299}
      swing_ankle: {kp: 6.815449320465789, kd: 0.3873273692324613}
      hip_adduction: {kp: 15.411281497722134, kd: 1.023269574488077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055750145657328616, phi_a_st: -0.425311905972786, dphi_b: -0.044674431665243305, dphi_k_st: 0.07525279448023997, dphi_k_sw: -0.00546878099570846, dphi_a_st: 0.08750970731105188, bias: -0.49101939334523753}
      inter_leg: {phi_t_st: 0.037422129641436194, phi_il: 0.03374182751183873, phi_k_st: 0.03205592224446556, phi_k_sw: -0.16665087126391492, phi_a_st: 0.1472087162304951, dphi_il: -0.2696179501973708, bias: 0.5312617997206589}
      stance_knee: {phi_k_st: -0.06359110689141348, dphi_k_st: 0.2231926800990756, bias: 0.07204081894339308}
      swing_knee: {phi_k_sw: 0.13780255581959194, dphi_k_sw: 0.027444615320720293, bias: -0.1423287990895679}
      stance_ankle: {phi_b: -0.06335066738835547, phi_k_st: -0.008188747452317525, phi_a_st: 0.14715891238024906, phi_a_sw: 0.1088213078300704, dphi_t_st: -0.00248642955867665, dphi_il: -0.013749776338662652, dphi_k_st: -0.11129315025663923, dphi_a_st: -0.004969752035671842, dphi_a_sw: 0.02269461351714937, bias: -0.545205432552467}
      swing_ankle: {phi_a_sw: 0.047195036985215315, dphi_a_sw: -0.14815442407655838, bias: 0.08540884101109768}
      hip_adduction: {phi_a_st: 0.14760514283871298, dphi_a_st: -0.07932296507780955, phi_roll: 0.07385531902486435, phi_yaw: -0.11025146883318765, phi_add: 0.18454484646840746, dphi_roll: 0.21007277074993877, dphi_yaw: 0.0496341031856066, dphi_add: -0.13130834604701425, bias: 0.17069330444756944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8489007326158478, inter_leg: 0.9480959682396923, stance_knee: 1.0025643270898223, swing_knee: 0.8183971960027042, stance_ankle: 1.098109876906929, swing_ankle: 1.0187916633319403, hip_adduction: 0.9141376733697695}
    pd_gains:
      upper_body: {kp: 36.93274283585195, kd: 1.1170375703075732}
      inter_leg: {kp: 28.111382560774704, kd: 0.2580500395744949}
      stance_knee: {kp: 39.58071079921747, kd: 1.3002784587233978}
      swing_knee: {kp: 2.791998980951292, kd: 0.05868467513085872}
      stance_ankle: {kp: 34.44169241489565, kd: 0.4001197783456826}
      swing_ankle: {kp: 6.870687313632908, kd: 0.3507576024206378}
      hip_adduction: {kp: 15.409356217075349, kd: 1.0210796152007238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059658322557002, phi_a_st: -0.44264983817837517, dphi_b: -0.060729612840724354, dphi_k_st: 0.0762807039393544, dphi_k_sw: 0.009687051498897373, dphi_a_st: 0.0802850841589702, bias: -0.5000500592664475}
      inter_leg: {phi_t_st: 0.034026968630030255, phi_il: 0.07410635854643922, phi_k_st: 0.02234071202574216, phi_k_sw: -0.13146420514527676, phi_a_st: 0.13650951600170244, dphi_il: -0.2559115357508993, bias: 0.555764479002924}
      stance_knee: {phi_k_st: -0.10151587406074136, dphi_k_st: 0.2268439337535361, bias: 0.07420506330784288}
      swing_knee: {phi_k_sw: 0.14341423343586254, dphi_k_sw: 0.06097646377486074, bias: -0.16783609659042878}
      stance_ankle: {phi_b: -0.07777106567235013, phi_k_st: -0.007637979961874297, phi_a_st: 0.12582823850130137, phi_a_sw: 0.11641350372881737, dphi_t_st: 0.03843128944956482, dphi_il: 0.018535019858215325, dphi_k_st: -0.05904762213545374, dphi_a_st: 0.015811056767324406, dphi_a_sw: 0.007457163968935135, bias: -0.5730652340460562}
      swing_ankle: {phi_a_sw: 0.10194451753977556, dphi_a_sw: -0.1342823058537876, bias: 0.06814932313841447}
      hip_adduction: {phi_a_st: 0.16511238661882616, dphi_a_st: -0.06675763213432967, phi_roll: 0.0668677843635004, phi_yaw: -0.10650198845911198, phi_add: 0.14443056241682864, dphi_roll: 0.23310187911395203, dphi_yaw: 0.04089927259766481, dphi_add: -0.1402288784294125, bias: 0.22361996940251672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8530062402387353, inter_leg: 0.9416477932631526, stance_knee: 1.0010166900443194, swing_knee: 0.8448869329176794, stance_ankle: 1.0869176137899996, swing_ankle: 1.0194156056374193, hip_adduction: 0.8283487512666035}
    pd_gains:
      upper_body: {kp: 36.93303745380117, kd: 1.0711150549768749}
      inter_leg: {kp: 28.11453466940525, kd: 0.2597614180335135}
      stance_knee: {kp: 39.583549712525596, kd: 1.3059238281642593}
      swing_knee: {kp: 2.7707041960564993, kd: 0.05197468386615918}
      stance_ankle: {kp: 34.482195336603546, kd: 0.3899310920662268}
      swing_ankle: {kp: 6.8709338815366285, kd: 0.3784723164502743}
      hip_adduction: {kp: 15.406339940284571, kd: 1.0132315632843218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06546920751965206, phi_a_st: -0.46355579710198, dphi_b: -0.043840854495531725, dphi_k_st: 0.06915064102656189, dphi_k_sw: -0.005035047840192999, dphi_a_st: 0.0833317318037697, bias: -0.5051253246029882}
      inter_leg: {phi_t_st: 0.04030097509460988, phi_il: 0.061920949107801444, phi_k_st: 0.027582108081653903, phi_k_sw: -0.16925354653384742, phi_a_st: 0.1448443457413809, dphi_il: -0.28100215602874357, bias: 0.5516650943192486}
      stance_knee: {phi_k_st: -0.09719579717154231, dphi_k_st: 0.21801227424681463, bias: 0.06401056342871807}
      swing_knee: {phi_k_sw: 0.1405785850834751, dphi_k_sw: 0.05329021406219978, bias: -0.14439583703291625}
      stance_ankle: {phi_b: -0.04456250388791329, phi_k_st: -0.006337098938784389, phi_a_st: 0.15515322183719546, phi_a_sw: 0.16135360481753247, dphi_t_st: 0.0011661981421432167, dphi_il: 0.005314014944377211, dphi_k_st: -0.13534190695725837, dphi_a_st: -0.001821080641199954, dphi_a_sw: 0.03410590369941002, bias: -0.5518074434706606}
      swing_ankle: {phi_a_sw: 0.04277027000942764, dphi_a_sw: -0.12574351168626316, bias: 0.08794754048414519}
      hip_adduction: {phi_a_st: 0.19251532816484104, dphi_a_st: -0.09268225532275011, phi_roll: 0.07549043853038297, phi_yaw: -0.10467770820275604, phi_add: 0.15914811980753013, dphi_roll: 0.22699779600684003, dphi_yaw: 0.05518976022697911, dphi_add: -0.1660659062206733, bias: 0.1716291541671132}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8670846176480497, inter_leg: 0.9520693193521782, stance_knee: 0.9993013706448474, swing_knee: 0.8208068248056228, stance_ankle: 1.1010524001439608, swing_ankle: 1.0306959596232346, hip_adduction: 0.8814590190892118}
    pd_gains:
      upper_body: {kp: 36.92174191747885, kd: 1.1259717714315436}
      inter_leg: {kp: 28.104568867830064, kd: 0.3130994724319863}
      stance_knee: {kp: 39.59635071061849, kd: 1.2640230694362922}
      swing_knee: {kp: 2.8020173132445763, kd: 0.06654591685240552}
      stance_ankle: {kp: 34.48296978052507, kd: 0.38096366768663786}
      swing_ankle: {kp: 6.844349379195657, kd: 0.34530339731622756}
      hip_adduction: {kp: 15.413757116979713, kd: 1.0365324029650649}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04889947425839644, phi_a_st: -0.4040307402475257, dphi_b: -0.044636362834561405, dphi_k_st: 0.053160134720819714, dphi_k_sw: 0.006671091807503688, dphi_a_st: 0.0792875335707357, bias: -0.5070534982550717}
      inter_leg: {phi_t_st: 0.03092591962435684, phi_il: 0.058252841840104104, phi_k_st: 0.025135651864321866, phi_k_sw: -0.14798458531394101, phi_a_st: 0.1295631330776534, dphi_il: -0.2607126027624537, bias: 0.5176949310851957}
      stance_knee: {phi_k_st: -0.08269491121976384, dphi_k_st: 0.23016791941506418, bias: 0.06764280434180074}
      swing_knee: {phi_k_sw: 0.1447848898735939, dphi_k_sw: 0.038000274279699445, bias: -0.1743314817570651}
      stance_ankle: {phi_b: -0.06004267129724786, phi_k_st: -0.008666519358326265, phi_a_st: 0.15377468940104713, phi_a_sw: 0.15071778336409847, dphi_t_st: -0.003306018131755909, dphi_il: -0.028334755025252876, dphi_k_st: -0.05414373649770923, dphi_a_st: -0.01708888324633669, dphi_a_sw: 0.014095911932037072, bias: -0.5696117316732286}
      swing_ankle: {phi_a_sw: 0.09536544129190029, dphi_a_sw: -0.1348994780836586, bias: 0.0746770048552751}
      hip_adduction: {phi_a_st: 0.17645602653148518, dphi_a_st: -0.05791708271465454, phi_roll: 0.056572249829615597, phi_yaw: -0.09828401005660885, phi_add: 0.17382613933294852, dphi_roll: 0.19324146880262555, dphi_yaw: 0.0692269360368152, dphi_add: -0.13610647025986855, bias: 0.16710602069623665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8863380095782599, inter_leg: 0.9508349858928051, stance_knee: 0.9973410362244531, swing_knee: 0.8213546234208381, stance_ankle: 1.079527945692039, swing_ankle: 1.0353559532774577, hip_adduction: 0.821439228546821}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.0693279783054233}
      inter_leg: {kp: 28.105281133669216, kd: 0.3168037805142937}
      stance_knee: {kp: 39.587902370642034, kd: 1.2936339915969155}
      swing_knee: {kp: 2.801846352759056, kd: 0.07150421258998567}
      stance_ankle: {kp: 34.49106687470023, kd: 0.40831211042564}
      swing_ankle: {kp: 6.846008594511095, kd: 0.35186848076032906}
      hip_adduction: {kp: 15.413168373513301, kd: 1.0482551088784893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0623753681097607, phi_a_st: -0.4001060986568637, dphi_b: -0.03574631421930494, dphi_k_st: 0.0869253399389366, dphi_k_sw: -0.011435659186561952, dphi_a_st: 0.09250787619866804, bias: -0.5106834026012126}
      inter_leg: {phi_t_st: 0.026564856869338536, phi_il: 0.06753062747142913, phi_k_st: 0.019735675053372276, phi_k_sw: -0.12675957080460068, phi_a_st: 0.14758541466998265, dphi_il: -0.27842308696554424, bias: 0.5322154403399607}
      stance_knee: {phi_k_st: -0.07016971794685697, dphi_k_st: 0.22574401162580987, bias: 0.05606714449875006}
      swing_knee: {phi_k_sw: 0.14694329074732665, dphi_k_sw: 0.06073667982271845, bias: -0.13792550836815612}
      stance_ankle: {phi_b: -0.07326058583068347, phi_k_st: -0.004138290695327698, phi_a_st: 0.13495036302224456, phi_a_sw: 0.15029048297918476, dphi_t_st: -0.007930724765019758, dphi_il: -0.004256980767261391, dphi_k_st: -0.048571945681784606, dphi_a_st: -0.000149297153099256, dphi_a_sw: 0.008729143753168144, bias: -0.5718814575402307}
      swing_ankle: {phi_a_sw: 0.016332828331127456, dphi_a_sw: -0.12343028980826197, bias: 0.07106201607722118}
      hip_adduction: {phi_a_st: 0.13950337445164052, dphi_a_st: -0.060832522410775546, phi_roll: 0.053344458879640795, phi_yaw: -0.10900436328991865, phi_add: 0.1852544127088291, dphi_roll: 0.23648174979622838, dphi_yaw: 0.0721883769880843, dphi_add: -0.13513400002829604, bias: 0.18337283436612745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9754726631922891, stance_knee: 0.994490953359551, swing_knee: 0.8246740309802283, stance_ankle: 1.079527945692039, swing_ankle: 1.0196306507063047, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.1333672813397633}
      inter_leg: {kp: 28.110598631066246, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57791504546822, kd: 1.3120543630614596}
      swing_knee: {kp: 2.794856986526873, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.49106687470023, kd: 0.404914388151736}
      swing_ankle: {kp: 6.818987654447888, kd: 0.3666404389060466}
      hip_adduction: {kp: 15.412412881847937, kd: 1.0491501917466277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054871294048989855, phi_a_st: -0.439097915797797, dphi_b: -0.027005122616408053, dphi_k_st: 0.11479369848847257, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.06379109522167302, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.022253621956420364, phi_il: 0.04311622456152457, phi_k_st: 0.028328774072248417, phi_k_sw: -0.15237607619583501, phi_a_st: 0.1377802062814363, dphi_il: -0.2574519988108733, bias: 0.5449554691137051}
      stance_knee: {phi_k_st: -0.07644008036061198, dphi_k_st: 0.24529482578653647, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.057375063214423906, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.007016692832865892, phi_a_st: 0.14825354389497003, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.002671323676506175, dphi_il: -0.015413718167609615, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.002825150131859206, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.05598177717974575, dphi_a_sw: -0.11689236361865223, bias: 0.09971985623243636}
      hip_adduction: {phi_a_st: 0.18076294226017003, dphi_a_st: -0.05979326020574045, phi_roll: 0.05607993085298137, phi_yaw: -0.10949994785124872, phi_add: 0.1838334508330661, dphi_roll: 0.21624598750908638, dphi_yaw: 0.06927471217217734, dphi_add: -0.12165424670516767, bias: 0.18024324766687982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8867302060703128, inter_leg: 0.9874991018463536, stance_knee: 0.9889886212804998, swing_knee: 0.8217549981087, stance_ankle: 1.0818499110229276, swing_ankle: 1.0594764140292796, hip_adduction: 0.9011620934396247}
    pd_gains:
      upper_body: {kp: 36.940501272118276, kd: 1.09047196671454}
      inter_leg: {kp: 28.113042680337642, kd: 0.27345413502678445}
      stance_knee: {kp: 39.57950784514396, kd: 1.3079580182608004}
      swing_knee: {kp: 2.8169322634176086, kd: 0.06464358334460062}
      stance_ankle: {kp: 34.476674087553036, kd: 0.3768832957753505}
      swing_ankle: {kp: 6.853896807678974, kd: 0.38045177106601397}
      hip_adduction: {kp: 15.414935785603777, kd: 1.051710746107008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06444908099049114, phi_a_st: -0.4415224297665043, dphi_b: -0.030720981424954302, dphi_k_st: 0.1251019588670641, dphi_k_sw: 0.001969765169438892, dphi_a_st: 0.09244460208709035, bias: -0.5094591423694956}
      inter_leg: {phi_t_st: 0.025838637648037902, phi_il: 0.056422760662676305, phi_k_st: 0.03953785267838232, phi_k_sw: -0.16532244234694465, phi_a_st: 0.14167327755004275, dphi_il: -0.2551254071733076, bias: 0.5232543937105545}
      stance_knee: {phi_k_st: -0.07996289995471276, dphi_k_st: 0.2273740861013313, bias: 0.0789430883736609}
      swing_knee: {phi_k_sw: 0.18215688303708155, dphi_k_sw: 0.05615975435375207, bias: -0.1955032363884664}
      stance_ankle: {phi_b: -0.0763989506174888, phi_k_st: -0.02301500810674242, phi_a_st: 0.16824307851807618, phi_a_sw: 0.16210093679979035, dphi_t_st: -0.007699474638178067, dphi_il: -0.004627552901707271, dphi_k_st: -0.04733970598722902, dphi_a_st: 0.014811730203816431, dphi_a_sw: 0.02077935200875778, bias: -0.601232118435756}
      swing_ankle: {phi_a_sw: 0.01911942061451248, dphi_a_sw: -0.1269872736874162, bias: 0.06000950884345153}
      hip_adduction: {phi_a_st: 0.1392241747087867, dphi_a_st: -0.049921606522532996, phi_roll: 0.06849828260742515, phi_yaw: -0.10455800841937943, phi_add: 0.15833356641464344, dphi_roll: 0.22075943402304382, dphi_yaw: 0.07356405123696635, dphi_add: -0.12575727408084258, bias: 0.16415730910468146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8801052769920217, inter_leg: 0.941362661226818, stance_knee: 0.9971972899688969, swing_knee: 0.8207093516779297, stance_ankle: 1.07262093347373, swing_ankle: 1.015603557422078, hip_adduction: 0.9222885164350518}
    pd_gains:
      upper_body: {kp: 36.94183937812536, kd: 1.0864905680300025}
      inter_leg: {kp: 28.113728271093905, kd: 0.2548951754965628}
      stance_knee: {kp: 39.58410831594477, kd: 1.2649278332150813}
      swing_knee: {kp: 2.762793945098696, kd: 0.07776552909634653}
      stance_ankle: {kp: 34.47699776384322, kd: 0.40180466721364927}
      swing_ankle: {kp: 6.871763320777071, kd: 0.3974189527591803}
      hip_adduction: {kp: 15.409192440021863, kd: 1.0368359585535685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0570155502084185, phi_a_st: -0.4247860160385401, dphi_b: -0.04686752968413781, dphi_k_st: 0.0864796681101504, dphi_k_sw: -0.01208388008594211, dphi_a_st: 0.07116222178094818, bias: -0.5188324851544217}
      inter_leg: {phi_t_st: 0.035532880582516475, phi_il: 0.041988575616466774, phi_k_st: 0.012086314345151776, phi_k_sw: -0.1560927486260738, phi_a_st: 0.1505585992082288, dphi_il: -0.2766656955904414, bias: 0.5181649472555913}
      stance_knee: {phi_k_st: -0.10572420996525721, dphi_k_st: 0.21125121168919297, bias: 0.060514692732941494}
      swing_knee: {phi_k_sw: 0.167229000656509, dphi_k_sw: 0.04384952147516918, bias: -0.17548154362611915}
      stance_ankle: {phi_b: -0.07767025700406009, phi_k_st: -0.008616911035315273, phi_a_st: 0.1886262428407929, phi_a_sw: 0.15710043114313132, dphi_t_st: 0.005493378669845526, dphi_il: -0.02549719481905037, dphi_k_st: -0.048388436299695546, dphi_a_st: -0.024590653876090572, dphi_a_sw: 0.008533606578170785, bias: -0.565099923604361}
      swing_ankle: {phi_a_sw: 0.05689686938229133, dphi_a_sw: -0.12977124991061126, bias: 0.06710143156642749}
      hip_adduction: {phi_a_st: 0.1701468358873541, dphi_a_st: -0.0636844248263204, phi_roll: 0.05189817922791085, phi_yaw: -0.1007844491789754, phi_add: 0.19013315821369925, dphi_roll: 0.22541654052854615, dphi_yaw: 0.07710253311011593, dphi_add: -0.13214237435851814, bias: 0.16881012337408904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8823685758292221, inter_leg: 0.9624048114147487, stance_knee: 0.9964551339246326, swing_knee: 0.8205889352532035, stance_ankle: 1.0858948348021453, swing_ankle: 1.0366305792621975, hip_adduction: 0.8235153229511964}
    pd_gains:
      upper_body: {kp: 36.92844049244202, kd: 1.1026473668859218}
      inter_leg: {kp: 28.11038196638741, kd: 0.3037237784245219}
      stance_knee: {kp: 39.58541948930676, kd: 1.2985654334480292}
      swing_knee: {kp: 2.7987223250105058, kd: 0.06334506830326937}
      stance_ankle: {kp: 34.49279530505356, kd: 0.4164530214141462}
      swing_ankle: {kp: 6.850970882194737, kd: 0.35399969276836696}
      hip_adduction: {kp: 15.422000015418407, kd: 1.0569339364589394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0488890768079724, phi_a_st: -0.38034165455491936, dphi_b: -0.02268256965205666, dphi_k_st: 0.12505236991289148, dphi_k_sw: -0.00045103922484823755, dphi_a_st: 0.0994403084636726, bias: -0.5023751632622258}
      inter_leg: {phi_t_st: 0.020163124788632476, phi_il: 0.06376718281955311, phi_k_st: 0.007301759808931739, phi_k_sw: -0.12724019432575553, phi_a_st: 0.14895482282348974, dphi_il: -0.22446228806306298, bias: 0.5304793960408624}
      stance_knee: {phi_k_st: -0.07502086718818149, dphi_k_st: 0.20046420161370582, bias: 0.0700438948088094}
      swing_knee: {phi_k_sw: 0.15066603387130592, dphi_k_sw: 0.05224282135210012, bias: -0.18139986072296613}
      stance_ankle: {phi_b: -0.08384947853693611, phi_k_st: -0.02208964394507958, phi_a_st: 0.1298268042705157, phi_a_sw: 0.15799454494780962, dphi_t_st: 0.01271101077345577, dphi_il: -0.021852767876591506, dphi_k_st: -0.024165872733384205, dphi_a_st: -0.0064585443547134315, dphi_a_sw: -0.007077614461780129, bias: -0.5790080805266135}
      swing_ankle: {phi_a_sw: 0.012538623408643963, dphi_a_sw: -0.13834476865438863, bias: 0.06144660455939779}
      hip_adduction: {phi_a_st: 0.16835870988947427, dphi_a_st: -0.05308610386421031, phi_roll: 0.0646817755762282, phi_yaw: -0.11468968810720434, phi_add: 0.16589444624878869, dphi_roll: 0.2172812323777607, dphi_yaw: 0.08151052842066868, dphi_add: -0.1222810672479623, bias: 0.16462503324553146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8562293314756644, inter_leg: 0.975647931700513, stance_knee: 1.0049900290344222, swing_knee: 0.8164450636447655, stance_ankle: 1.084846288577675, swing_ankle: 1.017127273915268, hip_adduction: 0.831010066445931}
    pd_gains:
      upper_body: {kp: 36.91423838423084, kd: 1.0343710376785942}
      inter_leg: {kp: 28.10888670259739, kd: 0.254320676209218}
      stance_knee: {kp: 39.589340942524984, kd: 1.3018481322233417}
      swing_knee: {kp: 2.7682135313460723, kd: 0.043405451845630355}
      stance_ankle: {kp: 34.48678719994077, kd: 0.39360964618171984}
      swing_ankle: {kp: 6.868001749544308, kd: 0.3705874738242672}
      hip_adduction: {kp: 15.418055629577132, kd: 1.0472980848245326}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058205869218619824, phi_a_st: -0.419623869663184, dphi_b: -0.04560853104003221, dphi_k_st: 0.09723641322776935, dphi_k_sw: -0.012648477920270858, dphi_a_st: 0.08584880608572086, bias: -0.5179822344467722}
      inter_leg: {phi_t_st: 0.0327325822929592, phi_il: 0.05560578866383375, phi_k_st: 0.047830332105000525, phi_k_sw: -0.14708010957193535, phi_a_st: 0.12758653715966492, dphi_il: -0.24065507323396393, bias: 0.5131866856682241}
      stance_knee: {phi_k_st: -0.08967129639848105, dphi_k_st: 0.24089660795431383, bias: 0.07725477184323135}
      swing_knee: {phi_k_sw: 0.14604579858152805, dphi_k_sw: 0.03137426170003929, bias: -0.13421001850256828}
      stance_ankle: {phi_b: -0.06800633433214805, phi_k_st: -0.012004278064287083, phi_a_st: 0.14003813323972117, phi_a_sw: 0.12709273584613479, dphi_t_st: 0.010374024775555995, dphi_il: 0.0020525921458793873, dphi_k_st: -0.055547295127769666, dphi_a_st: -0.011124790519227521, dphi_a_sw: 0.015513591512611419, bias: -0.5707032976589761}
      swing_ankle: {phi_a_sw: 0.10728387788591037, dphi_a_sw: -0.1330127997147191, bias: 0.10203443549533475}
      hip_adduction: {phi_a_st: 0.17623756594189402, dphi_a_st: -0.07885304308330834, phi_roll: 0.05221796324193837, phi_yaw: -0.10865282916886636, phi_add: 0.1514216591201842, dphi_roll: 0.22071481287074882, dphi_yaw: 0.05619985145494762, dphi_add: -0.12997126505928755, bias: 0.216065825479381}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8678170430275013, inter_leg: 0.969822686916062, stance_knee: 0.9979112221174715, swing_knee: 0.8196085378826362, stance_ankle: 1.0857074906013138, swing_ankle: 1.005467952376351, hip_adduction: 0.8827811387673313}
    pd_gains:
      upper_body: {kp: 36.90124069973483, kd: 1.0613819772245912}
      inter_leg: {kp: 28.100968537920444, kd: 0.30063030813926717}
      stance_knee: {kp: 39.52914744189395, kd: 1.3072213499438534}
      swing_knee: {kp: 2.7841559817761548, kd: 0.07314373668290912}
      stance_ankle: {kp: 34.49315677350689, kd: 0.36838571726543257}
      swing_ankle: {kp: 6.81886671217707, kd: 0.37952366733083903}
      hip_adduction: {kp: 15.424500386761245, kd: 1.0468996217405744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055750145657328616, phi_a_st: -0.42732076551127457, dphi_b: -0.021730730286263752, dphi_k_st: 0.058497339457729565, dphi_k_sw: -0.00546878099570846, dphi_a_st: 0.0923964091083059, bias: -0.5096253944192212}
      inter_leg: {phi_t_st: 0.037422129641436194, phi_il: 0.0757210183867765, phi_k_st: 0.03960689911059133, phi_k_sw: -0.14234454882693154, phi_a_st: 0.1472087162304951, dphi_il: -0.25626110027800175, bias: 0.5135767243013606}
      stance_knee: {phi_k_st: -0.08425278090753457, dphi_k_st: 0.23708735972705583, bias: 0.07204081894339308}
      swing_knee: {phi_k_sw: 0.13780255581959194, dphi_k_sw: 0.027444615320720293, bias: -0.14192596680372052}
      stance_ankle: {phi_b: -0.06335066738835547, phi_k_st: -0.01610221694130876, phi_a_st: 0.14715891238024906, phi_a_sw: 0.1088213078300704, dphi_t_st: -0.025783806108717708, dphi_il: -0.013749776338662652, dphi_k_st: -0.11129315025663923, dphi_a_st: 0.019572842103875998, dphi_a_sw: 0.03056655371151978, bias: -0.5661716079335744}
      swing_ankle: {phi_a_sw: 0.035941457656341616, dphi_a_sw: -0.13525010166686, bias: 0.07621590103259039}
      hip_adduction: {phi_a_st: 0.19438024778295362, dphi_a_st: -0.07932296507780955, phi_roll: 0.050088903574695136, phi_yaw: -0.10543850546774744, phi_add: 0.17075091578553933, dphi_roll: 0.21779940823493846, dphi_yaw: 0.0496341031856066, dphi_add: -0.13130834604701425, bias: 0.2253786279411746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8998159077428615, inter_leg: 0.9519349837481927, stance_knee: 0.9869088657221079, swing_knee: 0.8192065665463537, stance_ankle: 1.0628448384761764, swing_ankle: 1.007617060856432, hip_adduction: 0.8705551303153222}
    pd_gains:
      upper_body: {kp: 36.933007622700195, kd: 1.1354250703079425}
      inter_leg: {kp: 28.099173104192673, kd: 0.28135638498946647}
      stance_knee: {kp: 39.57274018749447, kd: 1.30101111237732}
      swing_knee: {kp: 2.8064157556498546, kd: 0.07578154999146444}
      stance_ankle: {kp: 34.46109332683797, kd: 0.3693318967668216}
      swing_ankle: {kp: 6.829067631286978, kd: 0.36859900128950973}
      hip_adduction: {kp: 15.424062663974315, kd: 1.0228525121823375}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05332040417418469, phi_a_st: -0.45016295422618435, dphi_b: -0.03138883684592124, dphi_k_st: 0.12861357727487563, dphi_k_sw: 0.009146200777666853, dphi_a_st: 0.07965755670695734, bias: -0.49102793885218743}
      inter_leg: {phi_t_st: 0.03247556750762185, phi_il: 0.04706876811475386, phi_k_st: 0.033611450202849585, phi_k_sw: -0.18153350967325887, phi_a_st: 0.1441755392099202, dphi_il: -0.27796464659145176, bias: 0.5521280430099162}
      stance_knee: {phi_k_st: -0.09470463384237385, dphi_k_st: 0.2218235966633103, bias: 0.07680643433553523}
      swing_knee: {phi_k_sw: 0.1631530781288025, dphi_k_sw: 0.055209607178504615, bias: -0.14291347695065443}
      stance_ankle: {phi_b: -0.05431191361575269, phi_k_st: 0.004758324570326945, phi_a_st: 0.14834897501676078, phi_a_sw: 0.11115749484743573, dphi_t_st: -0.009823631590133344, dphi_il: -0.0028205121268219165, dphi_k_st: -0.1437589807824908, dphi_a_st: -0.005445894785026148, dphi_a_sw: 0.014481613280698948, bias: -0.563712273789322}
      swing_ankle: {phi_a_sw: 0.056164612160819735, dphi_a_sw: -0.10140552847386666, bias: 0.1093084348967795}
      hip_adduction: {phi_a_st: 0.20490088277376928, dphi_a_st: -0.08752048415216662, phi_roll: 0.049206036290139525, phi_yaw: -0.11488947505721217, phi_add: 0.17997221556360088, dphi_roll: 0.2430492413296265, dphi_yaw: 0.04810690476747812, dphi_add: -0.156187283379463, bias: 0.17085753894942}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8378066309804415, inter_leg: 0.9827327952098655, stance_knee: 0.992800142905548, swing_knee: 0.8108217674421749, stance_ankle: 1.0718943749776995, swing_ankle: 1.0019399641248845, hip_adduction: 0.9105149767859219}
    pd_gains:
      upper_body: {kp: 36.89208050750559, kd: 1.0913508079972953}
      inter_leg: {kp: 28.120930107786684, kd: 0.3039706114378257}
      stance_knee: {kp: 39.58179220034898, kd: 1.311958275798835}
      swing_knee: {kp: 2.788502285585285, kd: 0.07395737939964318}
      stance_ankle: {kp: 34.511048063158725, kd: 0.39678622365931865}
      swing_ankle: {kp: 6.853626748194515, kd: 0.34507761678050686}
      hip_adduction: {kp: 15.416885263863144, kd: 1.0446056118195526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06654354473779218, phi_a_st: -0.4394059771352943, dphi_b: -0.03353339103200107, dphi_k_st: 0.08798787463411262, dphi_k_sw: -0.0012551546271119735, dphi_a_st: 0.0831047251810378, bias: -0.5141047123520897}
      inter_leg: {phi_t_st: 0.04341008571560073, phi_il: 0.07832363713361593, phi_k_st: 0.04235845818082504, phi_k_sw: -0.1309274376831123, phi_a_st: 0.13547856364347788, dphi_il: -0.2634136204537516, bias: 0.5306211249563553}
      stance_knee: {phi_k_st: -0.09870843219082912, dphi_k_st: 0.24281409319248046, bias: 0.0816977966770436}
      swing_knee: {phi_k_sw: 0.18556393721458533, dphi_k_sw: 0.05587912913523916, bias: -0.18469375631861745}
      stance_ankle: {phi_b: -0.07984548775588601, phi_k_st: -0.0201541071435879, phi_a_st: 0.15767186388167756, phi_a_sw: 0.16028686076797893, dphi_t_st: 0.007044219796050932, dphi_il: -0.008485818029612515, dphi_k_st: -0.11430788267432283, dphi_a_st: 0.006095951562879622, dphi_a_sw: 0.016772474230202453, bias: -0.5820452102889789}
      swing_ankle: {phi_a_sw: 0.02927476632575901, dphi_a_sw: -0.11310976838401327, bias: 0.05338730050085086}
      hip_adduction: {phi_a_st: 0.16027153405570543, dphi_a_st: -0.05499759640173887, phi_roll: 0.05076564249277537, phi_yaw: -0.08830829714545314, phi_add: 0.18081715020574438, dphi_roll: 0.22742219359842203, dphi_yaw: 0.05621511488238169, dphi_add: -0.13761636589832463, bias: 0.1553090028417726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8783837208566466, inter_leg: 0.959391262844497, stance_knee: 0.9991569661662344, swing_knee: 0.8324657050630588, stance_ankle: 1.0748374009837958, swing_ankle: 1.0235513509327965, hip_adduction: 0.9173933274861118}
    pd_gains:
      upper_body: {kp: 36.90902669357958, kd: 1.1221901516345243}
      inter_leg: {kp: 28.10105288364317, kd: 0.2732050279040227}
      stance_knee: {kp: 39.56803076787836, kd: 1.2677809139002754}
      swing_knee: {kp: 2.789902221731726, kd: 0.06908893818897564}
      stance_ankle: {kp: 34.47655142625213, kd: 0.39803526487523716}
      swing_ankle: {kp: 6.880637518109871, kd: 0.35381926129203345}
      hip_adduction: {kp: 15.410005606825816, kd: 1.0500391887936704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06281403083212504, phi_a_st: -0.4345923809189643, dphi_b: -0.05073035434126519, dphi_k_st: 0.056287932179615585, dphi_k_sw: -0.019726401664895536, dphi_a_st: 0.07675547387225067, bias: -0.5087442361953083}
      inter_leg: {phi_t_st: 0.03711619321457613, phi_il: 0.08645787297331271, phi_k_st: 0.018556504480856408, phi_k_sw: -0.15732390139140645, phi_a_st: 0.1350204083407064, dphi_il: -0.24109049552011358, bias: 0.5189461710306477}
      stance_knee: {phi_k_st: -0.10115626321137439, dphi_k_st: 0.213921981390851, bias: 0.057277342340723444}
      swing_knee: {phi_k_sw: 0.15393086619521393, dphi_k_sw: 0.036525231781350906, bias: -0.18779004313868}
      stance_ankle: {phi_b: -0.06401456018841478, phi_k_st: -0.012382023678099622, phi_a_st: 0.14012960897984172, phi_a_sw: 0.1238960272034579, dphi_t_st: -0.007350225389667155, dphi_il: -0.0182764266617699, dphi_k_st: -0.059363498164756855, dphi_a_st: -0.016894888568172447, dphi_a_sw: 0.012607714521155642, bias: -0.5732716173864201}
      swing_ankle: {phi_a_sw: 0.10374102611557418, dphi_a_sw: -0.10378393641155143, bias: 0.06532023753243583}
      hip_adduction: {phi_a_st: 0.161660261412763, dphi_a_st: -0.06702239332469101, phi_roll: 0.053610034667472384, phi_yaw: -0.09560987551497005, phi_add: 0.1861353675079595, dphi_roll: 0.21409293475879443, dphi_yaw: 0.05761387368689219, dphi_add: -0.12820878068450267, bias: 0.1627951417200897}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9057256869873216, inter_leg: 0.9294862444217815, stance_knee: 0.989770327075578, swing_knee: 0.8038993536130475, stance_ankle: 1.0767235104697201, swing_ankle: 0.9988730300778809, hip_adduction: 0.8978623936645288}
    pd_gains:
      upper_body: {kp: 36.88764248971522, kd: 1.0383082881168688}
      inter_leg: {kp: 28.093625776716376, kd: 0.2574041562692421}
      stance_knee: {kp: 39.52711942072778, kd: 1.2638185708092307}
      swing_knee: {kp: 2.7709963965367788, kd: 0.05078708573928321}
      stance_ankle: {kp: 34.48356471606033, kd: 0.36781559705993017}
      swing_ankle: {kp: 6.806835392149582, kd: 0.38410138232688823}
      hip_adduction: {kp: 15.425313174094496, kd: 1.02586060168344}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04776401692923375, phi_a_st: -0.44285772255184813, dphi_b: -0.04629491695552566, dphi_k_st: 0.05897489848463182, dphi_k_sw: 0.014515944903349846, dphi_a_st: 0.0877004645830716, bias: -0.532687516942666}
      inter_leg: {phi_t_st: 0.01721876243605926, phi_il: 0.06305954648623972, phi_k_st: 0.029343488477012975, phi_k_sw: -0.14375263700480165, phi_a_st: 0.15640761710795123, dphi_il: -0.25541097317310435, bias: 0.5330838312498385}
      stance_knee: {phi_k_st: -0.07771823131685296, dphi_k_st: 0.2549777609285081, bias: 0.08698950344393176}
      swing_knee: {phi_k_sw: 0.12577885807172146, dphi_k_sw: 0.009282666801731204, bias: -0.138426370406612}
      stance_ankle: {phi_b: -0.10043506056420702, phi_k_st: -0.011017110183906763, phi_a_st: 0.15089514733995055, phi_a_sw: 0.1094437755744944, dphi_t_st: -0.013689262169089843, dphi_il: -0.006843699049305598, dphi_k_st: -0.11089330677281112, dphi_a_st: -0.0011935854820435063, dphi_a_sw: 0.030463334254261495, bias: -0.6119207345090355}
      swing_ankle: {phi_a_sw: 0.08254887783960219, dphi_a_sw: -0.12954226527811996, bias: 0.07001382427462402}
      hip_adduction: {phi_a_st: 0.12575371658847817, dphi_a_st: -0.04591459412889907, phi_roll: 0.06471115398912385, phi_yaw: -0.08696967965917352, phi_add: 0.17852635197390399, dphi_roll: 0.23055103131631274, dphi_yaw: 0.08740250314207675, dphi_add: -0.15506321756875047, bias: 0.15593323319082297}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8603856387319027, inter_leg: 0.9759963502022909, stance_knee: 1.0167299421556317, swing_knee: 0.8186768065013134, stance_ankle: 1.0809954036622504, swing_ankle: 1.0270029983021978, hip_adduction: 0.8283022829853458}
    pd_gains:
      upper_body: {kp: 36.9379449393902, kd: 1.1316485984483589}
      inter_leg: {kp: 28.119884569142137, kd: 0.2987881880927465}
      stance_knee: {kp: 39.5828047018307, kd: 1.300508972770566}
      swing_knee: {kp: 2.7969675986066562, kd: 0.07404272326880451}
      stance_ankle: {kp: 34.53321019257559, kd: 0.36688055085515736}
      swing_ankle: {kp: 6.850564675726195, kd: 0.36846259431024847}
      hip_adduction: {kp: 15.420094809600277, kd: 1.0471950964073984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05431761729536, phi_a_st: -0.4116555166554586, dphi_b: -0.06458479529475888, dphi_k_st: 0.13630064635250683, dphi_k_sw: 0.0020702656860876476, dphi_a_st: 0.09915504058906265, bias: -0.514887341806119}
      inter_leg: {phi_t_st: 0.044479540592345164, phi_il: 0.05468921215341161, phi_k_st: 0.045930787729728015, phi_k_sw: -0.14693928548586882, phi_a_st: 0.1379432310568791, dphi_il: -0.2597878039732303, bias: 0.5197064399882823}
      stance_knee: {phi_k_st: -0.08790028302074558, dphi_k_st: 0.23934474066936964, bias: 0.08054038575521412}
      swing_knee: {phi_k_sw: 0.14240051145701157, dphi_k_sw: 0.028985198567377402, bias: -0.136741046045532}
      stance_ankle: {phi_b: -0.08480022628158718, phi_k_st: -0.04097815500764403, phi_a_st: 0.15473637447480468, phi_a_sw: 0.14289463494920632, dphi_t_st: -0.003247263406563887, dphi_il: -0.006422690860162565, dphi_k_st: -0.05681450266290882, dphi_a_st: -0.003556550818688199, dphi_a_sw: 0.009093300605164455, bias: -0.572929653591145}
      swing_ankle: {phi_a_sw: 0.0313440165495296, dphi_a_sw: -0.12974426118648424, bias: 0.06837739183688452}
      hip_adduction: {phi_a_st: 0.17935175507613144, dphi_a_st: -0.06287993350227038, phi_roll: 0.06853498615698607, phi_yaw: -0.11484561129749124, phi_add: 0.18453007216099898, dphi_roll: 0.22727333950657866, dphi_yaw: 0.06843497213847097, dphi_add: -0.13454034024338143, bias: 0.17796871785568993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.855091847325815, inter_leg: 0.977355432979556, stance_knee: 0.9961186850158132, swing_knee: 0.8201159097958839, stance_ankle: 1.0886437248710794, swing_ankle: 1.029553386484191, hip_adduction: 0.8240042624734109}
    pd_gains:
      upper_body: {kp: 36.93957453128212, kd: 1.0495663484196258}
      inter_leg: {kp: 28.120290123882523, kd: 0.2947143540213569}
      stance_knee: {kp: 39.527866262923034, kd: 1.3132548438729832}
      swing_knee: {kp: 2.770863394081903, kd: 0.060085906636469885}
      stance_ankle: {kp: 34.47812949432185, kd: 0.39304372009450406}
      swing_ankle: {kp: 6.869585035462627, kd: 0.37626367679000605}
      hip_adduction: {kp: 15.425496192539091, kd: 1.0475924604193005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058502102459681606, phi_a_st: -0.4288172873272471, dphi_b: -0.04424514175632557, dphi_k_st: 0.13100356735182642, dphi_k_sw: -0.007426949498889081, dphi_a_st: 0.10448900325044307, bias: -0.5133463345345106}
      inter_leg: {phi_t_st: 0.03768013900958732, phi_il: 0.050143629717048124, phi_k_st: 0.03691960399787515, phi_k_sw: -0.13552330924859501, phi_a_st: 0.14991923506884625, dphi_il: -0.2790248993429028, bias: 0.5088351438405031}
      stance_knee: {phi_k_st: -0.08646765082104857, dphi_k_st: 0.23462786331269458, bias: 0.08365888710882215}
      swing_knee: {phi_k_sw: 0.14883857310997162, dphi_k_sw: 0.031102469064541897, bias: -0.14032571529586277}
      stance_ankle: {phi_b: -0.08817356471312143, phi_k_st: -0.03789662580583359, phi_a_st: 0.1363540283123859, phi_a_sw: 0.14521034394320725, dphi_t_st: -0.0032622592346512637, dphi_il: -0.013202977967478827, dphi_k_st: -0.05611613331941586, dphi_a_st: 0.00033931553829976866, dphi_a_sw: 0.01489460522989488, bias: -0.5877282007661403}
      swing_ankle: {phi_a_sw: 0.0335731809562397, dphi_a_sw: -0.1175747861856892, bias: 0.108165422770339}
      hip_adduction: {phi_a_st: 0.1826785978520478, dphi_a_st: -0.08161731559245368, phi_roll: 0.04795320429744579, phi_yaw: -0.11128194921434514, phi_add: 0.1570430458294677, dphi_roll: 0.21866274734937552, dphi_yaw: 0.0577350697947992, dphi_add: -0.12702180202541266, bias: 0.2175435768757923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.859296230007969, inter_leg: 0.9833379527098164, stance_knee: 0.9984396776560067, swing_knee: 0.822319304841774, stance_ankle: 1.0844127079545594, swing_ankle: 1.0091738027290056, hip_adduction: 0.9024726821187303}
    pd_gains:
      upper_body: {kp: 36.94302945573791, kd: 1.1326646682008754}
      inter_leg: {kp: 28.11364883148785, kd: 0.303548751471011}
      stance_knee: {kp: 39.588573123298566, kd: 1.2994733232334161}
      swing_knee: {kp: 2.798016046808991, kd: 0.06264205301857755}
      stance_ankle: {kp: 34.52140154455939, kd: 0.3598127070937668}
      swing_ankle: {kp: 6.840200788073031, kd: 0.3511127074372014}
      hip_adduction: {kp: 15.413844509047621, kd: 1.041818873070979}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04960646958304946, phi_a_st: -0.4434173900810396, dphi_b: -0.03757595808435166, dphi_k_st: 0.056123287441550436, dphi_k_sw: -0.0014322194799397461, dphi_a_st: 0.08640028928898659, bias: -0.5043948668862811}
      inter_leg: {phi_t_st: 0.04003571214079555, phi_il: 0.05482916697415531, phi_k_st: 0.03588987685524742, phi_k_sw: -0.16206838247117036, phi_a_st: 0.13854994793822445, dphi_il: -0.25851737133540276, bias: 0.5262026859182519}
      stance_knee: {phi_k_st: -0.09662711238097657, dphi_k_st: 0.21395783454579897, bias: 0.0814668942118921}
      swing_knee: {phi_k_sw: 0.17274263179954635, dphi_k_sw: 0.019760730037493245, bias: -0.18808654791331197}
      stance_ankle: {phi_b: -0.05859841413751015, phi_k_st: -0.004922324337748921, phi_a_st: 0.14640822754765404, phi_a_sw: 0.1668285448090449, dphi_t_st: -0.005547209638820075, dphi_il: -0.005167334088183083, dphi_k_st: -0.06448460746181807, dphi_a_st: 0.009181818978100217, dphi_a_sw: 0.020722423778405483, bias: -0.575407549273595}
      swing_ankle: {phi_a_sw: 0.028429751249068234, dphi_a_sw: -0.11682470214777543, bias: 0.06615221652071186}
      hip_adduction: {phi_a_st: 0.16229351240531042, dphi_a_st: -0.04830396290649789, phi_roll: 0.07178531314657884, phi_yaw: -0.11156574377633315, phi_add: 0.17466706657551417, dphi_roll: 0.2252823443906095, dphi_yaw: 0.06902836271332824, dphi_add: -0.12083143577634498, bias: 0.17425439100824752}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.881313667715484, inter_leg: 0.9642719078920979, stance_knee: 0.9726466988827585, swing_knee: 0.8079020256260147, stance_ankle: 1.0929863511730615, swing_ankle: 1.01701280617382, hip_adduction: 0.8212661377851188}
    pd_gains:
      upper_body: {kp: 36.92731918315563, kd: 1.1390477597602198}
      inter_leg: {kp: 28.10077179318734, kd: 0.29206879889898624}
      stance_knee: {kp: 39.58085693342468, kd: 1.2981270020791538}
      swing_knee: {kp: 2.7911297082602164, kd: 0.06135813344196065}
      stance_ankle: {kp: 34.487541938549214, kd: 0.3881760994130308}
      swing_ankle: {kp: 6.82977712023818, kd: 0.37499880816540204}
      hip_adduction: {kp: 15.376640252442462, kd: 1.0155990134275543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05436697104345376, phi_a_st: -0.4032563654988571, dphi_b: -0.022567710857513624, dphi_k_st: 0.12416341345792746, dphi_k_sw: 0.012679367298359745, dphi_a_st: 0.07296355624638051, bias: -0.49306811646264515}
      inter_leg: {phi_t_st: 0.03653819740166127, phi_il: 0.048014809754968545, phi_k_st: 0.01549422109179686, phi_k_sw: -0.11794574407425508, phi_a_st: 0.14085760262562114, dphi_il: -0.2520023108180894, bias: 0.5467298100117796}
      stance_knee: {phi_k_st: -0.0687687810217962, dphi_k_st: 0.23254578641932958, bias: 0.05737335229745069}
      swing_knee: {phi_k_sw: 0.14503965874152047, dphi_k_sw: 0.057149023544159516, bias: -0.13960252846481433}
      stance_ankle: {phi_b: -0.07463545326523716, phi_k_st: 0.0035126868334011303, phi_a_st: 0.13084037883632443, phi_a_sw: 0.15173475136697137, dphi_t_st: 0.011481555490819667, dphi_il: 0.023645323123784513, dphi_k_st: -0.05505558710799037, dphi_a_st: 0.00994302556575515, dphi_a_sw: 0.020014404724529585, bias: -0.5718922301095434}
      swing_ankle: {phi_a_sw: 0.022328850884724086, dphi_a_sw: -0.11726100634883099, bias: 0.07214720906474817}
      hip_adduction: {phi_a_st: 0.17106102685083058, dphi_a_st: -0.08336661147369491, phi_roll: 0.05328234320408217, phi_yaw: -0.11420039744053571, phi_add: 0.17050630518063134, dphi_roll: 0.23469802212342808, dphi_yaw: 0.07235293379354227, dphi_add: -0.13211981198327372, bias: 0.19787904577305943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9030267371321746, inter_leg: 0.9609537504997322, stance_knee: 0.994490953359551, swing_knee: 0.8141428241996042, stance_ankle: 1.0677642029200431, swing_ankle: 1.0211686910601352, hip_adduction: 0.8867583442809869}
    pd_gains:
      upper_body: {kp: 36.893587555213315, kd: 1.1397908662322855}
      inter_leg: {kp: 28.110598631066246, kd: 0.3175397970363309}
      stance_knee: {kp: 39.532010844335964, kd: 1.3120543630614596}
      swing_knee: {kp: 2.7982984657750967, kd: 0.07292238530041642}
      stance_ankle: {kp: 34.49106687470023, kd: 0.3694888472350421}
      swing_ankle: {kp: 6.824854078415615, kd: 0.3713095615293641}
      hip_adduction: {kp: 15.420651676299428, kd: 1.0491501917466277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054871294048989855, phi_a_st: -0.44778256114518417, dphi_b: -0.027005122616408053, dphi_k_st: 0.036679869704557146, dphi_k_sw: 0.010800405542912983, dphi_a_st: 0.0771719887226086, bias: -0.5123017429281793}
      inter_leg: {phi_t_st: 0.022253621956420364, phi_il: 0.04311622456152457, phi_k_st: 0.03558039147169603, phi_k_sw: -0.14912758136328202, phi_a_st: 0.13675868165587826, dphi_il: -0.27560956102975387, bias: 0.5145112788098455}
      stance_knee: {phi_k_st: -0.0847877460722732, dphi_k_st: 0.23953757360844874, bias: 0.0742507261345405}
      swing_knee: {phi_k_sw: 0.1414354700135319, dphi_k_sw: 0.04799997539054887, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.0610156782788642, phi_k_st: -0.010904639646599872, phi_a_st: 0.1746756584983602, phi_a_sw: 0.11527491545604918, dphi_t_st: 0.025564312028147445, dphi_il: -0.011919648934889733, dphi_k_st: -0.05813757266946383, dphi_a_st: -0.0011043950498843907, dphi_a_sw: 0.008466791776243234, bias: -0.5557029155788309}
      swing_ankle: {phi_a_sw: 0.05598177717974575, dphi_a_sw: -0.12431414921441596, bias: 0.1024568894815014}
      hip_adduction: {phi_a_st: 0.18076294226017003, dphi_a_st: -0.08428102482998112, phi_roll: 0.0590175857025146, phi_yaw: -0.11518339337800058, phi_add: 0.1838334508330661, dphi_roll: 0.2351015057746416, dphi_yaw: 0.05146518077727932, dphi_add: -0.13513400002829604, bias: 0.21329859351749775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8565029091863994, inter_leg: 0.9674432281977237, stance_knee: 0.9671531509992763, swing_knee: 0.8508482018653654, stance_ankle: 1.087853549811686, swing_ankle: 1.0087032768938018, hip_adduction: 0.8804004110167643}
    pd_gains:
      upper_body: {kp: 36.9240294365963, kd: 1.110522867895754}
      inter_leg: {kp: 28.107103373782824, kd: 0.29324349029266683}
      stance_knee: {kp: 39.58714316803394, kd: 1.2766049907322843}
      swing_knee: {kp: 2.797402530975706, kd: 0.054531040024953494}
      stance_ankle: {kp: 34.51260468433431, kd: 0.39309047560615734}
      swing_ankle: {kp: 6.858820275464795, kd: 0.3818848205080876}
      hip_adduction: {kp: 15.391104819435308, kd: 1.0268130999503369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04374037962437815, phi_a_st: -0.39216979505919813, dphi_b: -0.012186062299606528, dphi_k_st: 0.12536225626915828, dphi_k_sw: -0.010092309989128257, dphi_a_st: 0.09862649600245925, bias: -0.5010054031413274}
      inter_leg: {phi_t_st: 0.005020337639183127, phi_il: 0.023111697186666846, phi_k_st: 0.03931708749295842, phi_k_sw: -0.15992228747212908, phi_a_st: 0.14204749138954406, dphi_il: -0.2780928753232316, bias: 0.5234112237607681}
      stance_knee: {phi_k_st: -0.0816986007397806, dphi_k_st: 0.23445871351404607, bias: 0.0869800396395894}
      swing_knee: {phi_k_sw: 0.1513675133160951, dphi_k_sw: 0.04616574963870794, bias: -0.1399066991098545}
      stance_ankle: {phi_b: -0.07654797213161749, phi_k_st: 0.014885769898653617, phi_a_st: 0.1380364885033215, phi_a_sw: 0.1557556776022148, dphi_t_st: 0.016354877412416674, dphi_il: 0.015231742869205122, dphi_k_st: -0.053960123939009466, dphi_a_st: 0.03130079045200685, dphi_a_sw: 0.02193329772701594, bias: -0.5780066906154286}
      swing_ankle: {phi_a_sw: 0.04908403808018513, dphi_a_sw: -0.1288828292606745, bias: 0.08039107485144686}
      hip_adduction: {phi_a_st: 0.1566633755075898, dphi_a_st: -0.0646082716167938, phi_roll: 0.045899092441938044, phi_yaw: -0.11132738042975343, phi_add: 0.1668243729356848, dphi_roll: 0.21515952600506263, dphi_yaw: 0.07081178679136538, dphi_add: -0.12602618557019374, bias: 0.17571481582871104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8242089387064845, inter_leg: 0.9423256673194157, stance_knee: 1.0142668453695445, swing_knee: 0.8196639522498902, stance_ankle: 1.079914985354786, swing_ankle: 1.0560205501553728, hip_adduction: 0.9112610812624179}
    pd_gains:
      upper_body: {kp: 36.88683628445749, kd: 1.1393836017265089}
      inter_leg: {kp: 28.123413183714597, kd: 0.30219597497272194}
      stance_knee: {kp: 39.579102424234144, kd: 1.30477010698634}
      swing_knee: {kp: 2.813668684308703, kd: 0.0821761191746284}
      stance_ankle: {kp: 34.52888387332409, kd: 0.36106228051943845}
      swing_ankle: {kp: 6.838395501720561, kd: 0.33907546674763084}
      hip_adduction: {kp: 15.397394264532492, kd: 1.0350531351635561}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0478337552844345, phi_a_st: -0.4087770176095766, dphi_b: -0.03954720969510785, dphi_k_st: 0.12883389283068308, dphi_k_sw: 0.01070898662274667, dphi_a_st: 0.08771457152332902, bias: -0.5081488919123645}
      inter_leg: {phi_t_st: 0.038679541249768, phi_il: 0.06238961224043112, phi_k_st: 0.03596492696449357, phi_k_sw: -0.15694737373126522, phi_a_st: 0.12568181828584, dphi_il: -0.25986813129214215, bias: 0.5506368979372497}
      stance_knee: {phi_k_st: -0.1124014513255098, dphi_k_st: 0.2381412648149289, bias: 0.07711816711492067}
      swing_knee: {phi_k_sw: 0.16937207049050354, dphi_k_sw: 0.06345773894013534, bias: -0.1915639995289031}
      stance_ankle: {phi_b: -0.06699606921244865, phi_k_st: 0.009653206904151886, phi_a_st: 0.14567354540239844, phi_a_sw: 0.09204558919635036, dphi_t_st: -0.0002988704600885902, dphi_il: -0.007603759396251356, dphi_k_st: -0.051315314135493784, dphi_a_st: 0.022648595393374528, dphi_a_sw: 0.019867464857821714, bias: -0.589532113624862}
      swing_ankle: {phi_a_sw: 0.04853931334151209, dphi_a_sw: -0.12740901782193126, bias: 0.06603967173331543}
      hip_adduction: {phi_a_st: 0.17076758440630727, dphi_a_st: -0.06937811138225466, phi_roll: 0.05821656352749358, phi_yaw: -0.10588233031509783, phi_add: 0.1903416962365012, dphi_roll: 0.25019686039284933, dphi_yaw: 0.06063379658216634, dphi_add: -0.14061945105530466, bias: 0.17239273093076513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8313077769554168, inter_leg: 0.9524175339784955, stance_knee: 0.9911673490831449, swing_knee: 0.8201968779242035, stance_ankle: 1.067270591591384, swing_ankle: 1.0152579915179605, hip_adduction: 0.9071870250927925}
    pd_gains:
      upper_body: {kp: 36.94023842547223, kd: 1.0808105667731}
      inter_leg: {kp: 28.119791081288724, kd: 0.2643908020734974}
      stance_knee: {kp: 39.58304838579339, kd: 1.2534455261194863}
      swing_knee: {kp: 2.768594768366986, kd: 0.07383904338817397}
      stance_ankle: {kp: 34.5046088462824, kd: 0.3980938866468559}
      swing_ankle: {kp: 6.813452158198588, kd: 0.3985936844528375}
      hip_adduction: {kp: 15.40034054098255, kd: 1.04333717144841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060302681278617765, phi_a_st: -0.4111808557728483, dphi_b: -0.051099856701189904, dphi_k_st: 0.05920052608681258, dphi_k_sw: -0.004212458585195847, dphi_a_st: 0.08521744335849991, bias: -0.511784364775714}
      inter_leg: {phi_t_st: 0.030864966783910354, phi_il: 0.045854587382601564, phi_k_st: 0.026381203632730887, phi_k_sw: -0.13306405979416924, phi_a_st: 0.1501563331813564, dphi_il: -0.2821599345425789, bias: 0.5383793661704377}
      stance_knee: {phi_k_st: -0.10529730963398251, dphi_k_st: 0.21788685510897926, bias: 0.06849719856704878}
      swing_knee: {phi_k_sw: 0.16983572353623805, dphi_k_sw: 0.03634610796539073, bias: -0.1658301322822282}
      stance_ankle: {phi_b: -0.0782968609931845, phi_k_st: -0.0008724981297816709, phi_a_st: 0.19988340127921564, phi_a_sw: 0.16225104070209054, dphi_t_st: -0.009802325052135597, dphi_il: -0.03060163993395186, dphi_k_st: -0.044824018150091634, dphi_a_st: 0.024579714929227642, dphi_a_sw: 0.017183957453908372, bias: -0.5531644907633985}
      swing_ankle: {phi_a_sw: 0.06319042256881129, dphi_a_sw: -0.10137672256685971, bias: 0.06699851250339652}
      hip_adduction: {phi_a_st: 0.16359228953315047, dphi_a_st: -0.05098845782641138, phi_roll: 0.059020589900642156, phi_yaw: -0.10454556436959428, phi_add: 0.18295523478521658, dphi_roll: 0.24105947341797052, dphi_yaw: 0.08178359988675947, dphi_add: -0.13159579295487212, bias: 0.19711524920686221}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8800147613857481, inter_leg: 0.9799192174505315, stance_knee: 0.9689959959227704, swing_knee: 0.812875108274813, stance_ankle: 1.0905551968771552, swing_ankle: 1.0070737592340457, hip_adduction: 0.8077127174934033}
    pd_gains:
      upper_body: {kp: 36.92309664901241, kd: 1.1366260279356015}
      inter_leg: {kp: 28.105269963126002, kd: 0.29212578746765605}
      stance_knee: {kp: 39.5804273658168, kd: 1.2936339915969155}
      swing_knee: {kp: 2.797185766737173, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.488766118439095, kd: 0.37911038431790395}
      swing_ankle: {kp: 6.826634926256479, kd: 0.37469782183180794}
      hip_adduction: {kp: 15.381247216541167, kd: 1.043228976859594}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05039014192569737, phi_a_st: -0.41811332046494387, dphi_b: -0.03259589496569933, dphi_k_st: 0.12794853791546495, dphi_k_sw: 0.007548627943939082, dphi_a_st: 0.07789631264213857, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.03149832653003551, phi_il: 0.04920568745595068, phi_k_st: 0.012139478300316125, phi_k_sw: -0.15133777938917128, phi_a_st: 0.14758541466998265, dphi_il: -0.27651259530991845, bias: 0.5202738899278028}
      stance_knee: {phi_k_st: -0.07686880577524109, dphi_k_st: 0.22290993654879987, bias: 0.08310993625050538}
      swing_knee: {phi_k_sw: 0.1427989059117543, dphi_k_sw: 0.038690845156511285, bias: -0.19514581066650913}
      stance_ankle: {phi_b: -0.0642309785020546, phi_k_st: -0.004138290695327698, phi_a_st: 0.13495036302224456, phi_a_sw: 0.12138480069887232, dphi_t_st: 0.01668671961047163, dphi_il: 0.017352593293961282, dphi_k_st: -0.06243093478923482, dphi_a_st: 0.018294693539999296, dphi_a_sw: 0.016830441007759864, bias: -0.5843805500245083}
      swing_ankle: {phi_a_sw: 0.02042881132429104, dphi_a_sw: -0.1120919451256146, bias: 0.10131258855225198}
      hip_adduction: {phi_a_st: 0.1614898021064946, dphi_a_st: -0.05862078802575567, phi_roll: 0.04702201819317341, phi_yaw: -0.11338142802736886, phi_add: 0.16590102399139453, dphi_roll: 0.22696091983358826, dphi_yaw: 0.0721883769880843, dphi_add: -0.139967911681169, bias: 0.20653096144000746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8340530586448758, inter_leg: 0.9598613001600796, stance_knee: 0.9669626875333115, swing_knee: 0.8275825845747968, stance_ankle: 1.077886049526652, swing_ankle: 0.9943975730919276, hip_adduction: 0.8601582069590978}
    pd_gains:
      upper_body: {kp: 36.90803752339337, kd: 1.1153198025656417}
      inter_leg: {kp: 28.080972711065204, kd: 0.28910917810655234}
      stance_knee: {kp: 39.558094507123855, kd: 1.2922041745296275}
      swing_knee: {kp: 2.804977897273569, kd: 0.07195610350885874}
      stance_ankle: {kp: 34.486787140293835, kd: 0.4136828811053384}
      swing_ankle: {kp: 6.833807201718399, kd: 0.36350109616255105}
      hip_adduction: {kp: 15.411329776085024, kd: 1.0423420896707936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05704736852175226, phi_a_st: -0.4412720257766508, dphi_b: -0.01867812739454064, dphi_k_st: 0.06716047813026572, dphi_k_sw: 0.011408867770969774, dphi_a_st: 0.08884608913581864, bias: -0.5078466392359333}
      inter_leg: {phi_t_st: 0.049784441114996844, phi_il: 0.035504517849188705, phi_k_st: 0.020568601564980433, phi_k_sw: -0.1419643020926794, phi_a_st: 0.13525126781969488, dphi_il: -0.2527859162712508, bias: 0.5490677225408941}
      stance_knee: {phi_k_st: -0.07906732871160736, dphi_k_st: 0.22264852842386695, bias: 0.07934856294614419}
      swing_knee: {phi_k_sw: 0.16977419881702296, dphi_k_sw: 0.054618661101964304, bias: -0.18939509030446797}
      stance_ankle: {phi_b: -0.04805634971479351, phi_k_st: -0.011294170882051986, phi_a_st: 0.16660907823623747, phi_a_sw: 0.10289020528445371, dphi_t_st: -0.011666320173657572, dphi_il: 0.0032930530940514886, dphi_k_st: -0.1499904084962024, dphi_a_st: 6.915176459817898e-05, dphi_a_sw: 0.016868021030417193, bias: -0.5683754705430277}
      swing_ankle: {phi_a_sw: 0.030289953965679618, dphi_a_sw: -0.12863246271608683, bias: 0.07548817511645799}
      hip_adduction: {phi_a_st: 0.14134593562633974, dphi_a_st: -0.08713341451798572, phi_roll: 0.06726750237960216, phi_yaw: -0.09572837335937025, phi_add: 0.17844820826578703, dphi_roll: 0.21235869639189334, dphi_yaw: 0.04203248656662306, dphi_add: -0.1336368885371925, bias: 0.17579877410056277}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9093358880711487, inter_leg: 0.9690462322127095, stance_knee: 0.9767903398418792, swing_knee: 0.8286314799067944, stance_ankle: 1.0782234792186032, swing_ankle: 1.0025175301392657, hip_adduction: 0.8972850088383495}
    pd_gains:
      upper_body: {kp: 36.908871848293515, kd: 1.0644849715904412}
      inter_leg: {kp: 28.100583822430224, kd: 0.32208879157991144}
      stance_knee: {kp: 39.56987806727923, kd: 1.2546336365249273}
      swing_knee: {kp: 2.7824262491370697, kd: 0.06931503743672401}
      stance_ankle: {kp: 34.47258512374474, kd: 0.39443527606956175}
      swing_ankle: {kp: 6.816404852854388, kd: 0.36739581292012335}
      hip_adduction: {kp: 15.41360230630239, kd: 1.0362719050988398}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06106976122924131, phi_a_st: -0.453504260401927, dphi_b: -0.036692868726470304, dphi_k_st: 0.0726210149327189, dphi_k_sw: -0.00122212862607748, dphi_a_st: 0.08912032983269948, bias: -0.5146442634533214}
      inter_leg: {phi_t_st: 0.039858107475827576, phi_il: 0.04785237103093489, phi_k_st: 0.04606312684630669, phi_k_sw: -0.1877317881909008, phi_a_st: 0.15413071471587877, dphi_il: -0.2750578075137883, bias: 0.5112717502962745}
      stance_knee: {phi_k_st: -0.11510690031065807, dphi_k_st: 0.24211064889281106, bias: 0.07814486334459157}
      swing_knee: {phi_k_sw: 0.14298659386601417, dphi_k_sw: 0.06087393850227052, bias: -0.14741362978521652}
      stance_ankle: {phi_b: -0.07776006361918533, phi_k_st: -0.008777103775135624, phi_a_st: 0.13121566379109795, phi_a_sw: 0.12118539141379797, dphi_t_st: -0.029320876548500494, dphi_il: -0.0004555235396015314, dphi_k_st: -0.0459373305986429, dphi_a_st: 0.007253653288681728, dphi_a_sw: 0.016959097206856146, bias: -0.5745558529979028}
      swing_ankle: {phi_a_sw: 0.0499202384927922, dphi_a_sw: -0.13080160498073665, bias: 0.0903225760158718}
      hip_adduction: {phi_a_st: 0.19759974111739306, dphi_a_st: -0.07468715672024709, phi_roll: 0.050179878476562585, phi_yaw: -0.10516630183007698, phi_add: 0.15546072829779065, dphi_roll: 0.21791154767722523, dphi_yaw: 0.05347684893142217, dphi_add: -0.13353547596078907, bias: 0.22878527297801307}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8356332809862269, inter_leg: 0.9850599200941854, stance_knee: 0.9931256859401416, swing_knee: 0.8186768065013134, stance_ankle: 1.086762868074292, swing_ankle: 1.0270029983021978, hip_adduction: 0.9113903059433316}
    pd_gains:
      upper_body: {kp: 36.94106652836524, kd: 1.0983635452474834}
      inter_leg: {kp: 28.113851843207044, kd: 0.2987881880927465}
      stance_knee: {kp: 39.5828047018307, kd: 1.309431103257858}
      swing_knee: {kp: 2.826160203533073, kd: 0.06457919965785384}
      stance_ankle: {kp: 34.51066874680908, kd: 0.3576970659417658}
      swing_ankle: {kp: 6.851611561416958, kd: 0.3429316083511339}
      hip_adduction: {kp: 15.404666904864772, kd: 1.040919197373852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046543872881168166, phi_a_st: -0.4116555166554586, dphi_b: -0.03531959414601658, dphi_k_st: 0.1271329048393563, dphi_k_sw: 0.006008630892308791, dphi_a_st: 0.09221955640557639, bias: -0.5060386720133794}
      inter_leg: {phi_t_st: 0.023213564630560395, phi_il: 0.05342351607258853, phi_k_st: 0.04006478966821504, phi_k_sw: -0.1292258400892439, phi_a_st: 0.1379432310568791, dphi_il: -0.2597878039732303, bias: 0.5197064399882823}
      stance_knee: {phi_k_st: -0.07970424834025844, dphi_k_st: 0.21215507261626598, bias: 0.07610836356472309}
      swing_knee: {phi_k_sw: 0.17163074816826715, dphi_k_sw: 0.0604760878614032, bias: -0.18778726368988663}
      stance_ankle: {phi_b: -0.07722662204499921, phi_k_st: -0.005451148861981762, phi_a_st: 0.15405074786977674, phi_a_sw: 0.10480477466715386, dphi_t_st: -0.003247263406563887, dphi_il: -0.018861522162697614, dphi_k_st: -0.06486631005168637, dphi_a_st: 0.00549410324311393, dphi_a_sw: 0.012608358042936082, bias: -0.5774995204391252}
      swing_ankle: {phi_a_sw: 0.028743956235527515, dphi_a_sw: -0.11639839102637825, bias: 0.06603035989183478}
      hip_adduction: {phi_a_st: 0.16116461743591234, dphi_a_st: -0.06287993350227038, phi_roll: 0.06559278674070958, phi_yaw: -0.11484561129749124, phi_add: 0.18453007216099898, dphi_roll: 0.2469344359446373, dphi_yaw: 0.06576244158843617, dphi_add: -0.12223317849203488, bias: 0.1711745012846971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080751217828469, inter_leg: 0.9885972769397449, stance_knee: 0.9913467296412781, swing_knee: 0.8265758274811889, stance_ankle: 1.0679402913912468, swing_ankle: 1.001331061141017, hip_adduction: 0.8922370153483621}
    pd_gains:
      upper_body: {kp: 36.94046859169782, kd: 1.097806897943786}
      inter_leg: {kp: 28.108785248088612, kd: 0.32332507189154214}
      stance_knee: {kp: 39.58062707185463, kd: 1.3121344368896128}
      swing_knee: {kp: 2.8272084412417255, kd: 0.06655005468991224}
      stance_ankle: {kp: 34.511772523638285, kd: 0.36414274069905234}
      swing_ankle: {kp: 6.8486711363563595, kd: 0.3444471050828608}
      hip_adduction: {kp: 15.417590843524733, kd: 1.009246729412813}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04246925911861243, phi_a_st: -0.446110337651597, dphi_b: -0.031047853285737524, dphi_k_st: 0.12838403844760907, dphi_k_sw: 0.009152473748428048, dphi_a_st: 0.09656444602005501, bias: -0.5058472869192546}
      inter_leg: {phi_t_st: 0.03180868372251423, phi_il: 0.041040124134600287, phi_k_st: 0.05377243270409731, phi_k_sw: -0.16449550303338661, phi_a_st: 0.15537350671392208, dphi_il: -0.24447018929597977, bias: 0.5395586551748224}
      stance_knee: {phi_k_st: -0.11141379587047685, dphi_k_st: 0.22107650417078614, bias: 0.08487887922615431}
      swing_knee: {phi_k_sw: 0.13621171050144762, dphi_k_sw: 0.014959969896886048, bias: -0.14363661643874212}
      stance_ankle: {phi_b: -0.08102793284774806, phi_k_st: -0.018925950184189876, phi_a_st: 0.15948575810166543, phi_a_sw: 0.10157737274487193, dphi_t_st: -0.03501171695160126, dphi_il: 0.007771125217230579, dphi_k_st: -0.036279138370145125, dphi_a_st: 0.00658865710574571, dphi_a_sw: 0.013231123113102813, bias: -0.5824352046332413}
      swing_ankle: {phi_a_sw: 0.05806227746180523, dphi_a_sw: -0.1162671656111236, bias: 0.06576456272082132}
      hip_adduction: {phi_a_st: 0.20103840587119626, dphi_a_st: -0.07016668588666254, phi_roll: 0.053744613506112204, phi_yaw: -0.12375184779714121, phi_add: 0.1472156287129317, dphi_roll: 0.21897477468425847, dphi_yaw: 0.062186835918347345, dphi_add: -0.12220181157596108, bias: 0.16534570968210607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8839453336617538, inter_leg: 0.9590995278075116, stance_knee: 0.9963127927270597, swing_knee: 0.7986050029246786, stance_ankle: 1.0779943271240433, swing_ankle: 1.0308396630903347, hip_adduction: 0.8204381830225217}
    pd_gains:
      upper_body: {kp: 36.94198804344196, kd: 1.0934185288068654}
      inter_leg: {kp: 28.10491631512724, kd: 0.3090817975380698}
      stance_knee: {kp: 39.585078021373, kd: 1.2936048656459136}
      swing_knee: {kp: 2.794041603738892, kd: 0.06057516449690937}
      stance_ankle: {kp: 34.47528277602212, kd: 0.401533948698876}
      swing_ankle: {kp: 6.844761947263872, kd: 0.3471588641334699}
      hip_adduction: {kp: 15.418136567717344, kd: 1.0524294343492009}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05783826795701077, phi_a_st: -0.3902678707791118, dphi_b: -0.025993748009838374, dphi_k_st: 0.10503052950359683, dphi_k_sw: -0.006395752785993677, dphi_a_st: 0.08451403117545508, bias: -0.49221257307509525}
      inter_leg: {phi_t_st: 0.031449934216247664, phi_il: 0.06477880830991695, phi_k_st: -0.006115503863287358, phi_k_sw: -0.12069176061899682, phi_a_st: 0.13869873170864294, dphi_il: -0.2218651458139669, bias: 0.5379823582503819}
      stance_knee: {phi_k_st: -0.07031227140087648, dphi_k_st: 0.20086100482144714, bias: 0.06379817734358431}
      swing_knee: {phi_k_sw: 0.15411317506236075, dphi_k_sw: 0.07101006323506376, bias: -0.19372193020136183}
      stance_ankle: {phi_b: -0.078507339887071, phi_k_st: -0.026491754708922625, phi_a_st: 0.14332399820176017, phi_a_sw: 0.1502798929952943, dphi_t_st: 0.0009810673362115729, dphi_il: -0.01621414277491548, dphi_k_st: -0.03578124220704924, dphi_a_st: -0.004473476467405396, dphi_a_sw: -0.007348049587241398, bias: -0.5883573037635924}
      swing_ankle: {phi_a_sw: 0.012868129979651964, dphi_a_sw: -0.138339783715187, bias: 0.06932838710307253}
      hip_adduction: {phi_a_st: 0.16723329083574512, dphi_a_st: -0.04981224767172634, phi_roll: 0.059332926458519494, phi_yaw: -0.11721568444348947, phi_add: 0.16522252962321093, dphi_roll: 0.2142910428932056, dphi_yaw: 0.07343992986464187, dphi_add: -0.11751293887132404, bias: 0.1640264828064409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8675568032258132, inter_leg: 0.9805824709239905, stance_knee: 1.0043133397847468, swing_knee: 0.8209425356889157, stance_ankle: 1.1013231598866717, swing_ankle: 1.0252555034802449, hip_adduction: 0.8814054442162358}
    pd_gains:
      upper_body: {kp: 36.92434138204362, kd: 1.0811259905837072}
      inter_leg: {kp: 28.104980679175704, kd: 0.3023207644954696}
      stance_knee: {kp: 39.58261059293272, kd: 1.2606642742673613}
      swing_knee: {kp: 2.8044486693723636, kd: 0.06227403993206416}
      stance_ankle: {kp: 34.48861540706911, kd: 0.3764918532853335}
      swing_ankle: {kp: 6.86033312460936, kd: 0.3456284450838777}
      hip_adduction: {kp: 15.421434192913441, kd: 1.0427039261150113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042686434044767914, phi_a_st: -0.40985065328958126, dphi_b: -0.04781762890454616, dphi_k_st: 0.052915516232148546, dphi_k_sw: -0.008870825065506415, dphi_a_st: 0.08476193352360292, bias: -0.5151289251167979}
      inter_leg: {phi_t_st: 0.026145752854517174, phi_il: 0.06493149270204011, phi_k_st: 0.0149403737185259, phi_k_sw: -0.14730607888902536, phi_a_st: 0.13086299788689373, dphi_il: -0.2671480228091895, bias: 0.5308994101061785}
      stance_knee: {phi_k_st: -0.09685414134510317, dphi_k_st: 0.21412416326888548, bias: 0.07817692690871789}
      swing_knee: {phi_k_sw: 0.16771101822000548, dphi_k_sw: 0.027121472950064392, bias: -0.17575611027100085}
      stance_ankle: {phi_b: -0.0655245625453894, phi_k_st: -0.008527509741589308, phi_a_st: 0.20527749167269743, phi_a_sw: 0.1524556284829579, dphi_t_st: 0.006932263058734806, dphi_il: -0.023669756974493094, dphi_k_st: -0.061025151010655906, dphi_a_st: 0.011548349816889038, dphi_a_sw: 0.022323307842098582, bias: -0.5783787422113449}
      swing_ankle: {phi_a_sw: 0.05681036913297259, dphi_a_sw: -0.14279252658324426, bias: 0.0837279386618436}
      hip_adduction: {phi_a_st: 0.1674095325827833, dphi_a_st: -0.05170273711538237, phi_roll: 0.06554235916924395, phi_yaw: -0.1007790075074219, phi_add: 0.16718743324873472, dphi_roll: 0.19266164262520052, dphi_yaw: 0.06665797792289993, dphi_add: -0.1300187595992982, bias: 0.16976275767703047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.90797791198708, inter_leg: 0.9487793242831651, stance_knee: 0.9831649092583843, swing_knee: 0.8186768065013134, stance_ankle: 1.080497155471594, swing_ankle: 1.0029218835924654, hip_adduction: 0.9113903059433316}
    pd_gains:
      upper_body: {kp: 36.88932733210497, kd: 1.1316485984483589}
      inter_leg: {kp: 28.098559216845448, kd: 0.247945736084919}
      stance_knee: {kp: 39.5828047018307, kd: 1.2534913618430423}
      swing_knee: {kp: 2.7969675986066562, kd: 0.07404272326880451}
      stance_ankle: {kp: 34.47966490513817, kd: 0.3617949886673755}
      swing_ankle: {kp: 6.850564675726195, kd: 0.39294001775627363}
      hip_adduction: {kp: 15.404666904864772, kd: 1.0257686390060583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05431761729536, phi_a_st: -0.4116555166554586, dphi_b: -0.049332857461188914, dphi_k_st: 0.05661612058216981, dphi_k_sw: 0.00896677730393684, dphi_a_st: 0.09120937106334055, bias: -0.5259975066388214}
      inter_leg: {phi_t_st: 0.014564074540355285, phi_il: 0.05468921215341161, phi_k_st: 0.03406068200134926, phi_k_sw: -0.1292258400892439, phi_a_st: 0.1402314578489426, dphi_il: -0.2597878039732303, bias: 0.5367437443028996}
      stance_knee: {phi_k_st: -0.10306309022675665, dphi_k_st: 0.23934474066936964, bias: 0.07360292276870936}
      swing_knee: {phi_k_sw: 0.12891772949442012, dphi_k_sw: 0.0604760878614032, bias: -0.18778726368988663}
      stance_ankle: {phi_b: -0.06624920424095491, phi_k_st: -0.005451148861981762, phi_a_st: 0.1533351837603877, phi_a_sw: 0.10710170446513415, dphi_t_st: -0.003247263406563887, dphi_il: -0.002361637997011709, dphi_k_st: -0.1236531811056812, dphi_a_st: -0.013785950005373707, dphi_a_sw: 0.029894041647298867, bias: -0.572929653591145}
      swing_ankle: {phi_a_sw: 0.08929999938200042, dphi_a_sw: -0.1329079485874482, bias: 0.06837739183688452}
      hip_adduction: {phi_a_st: 0.16116461743591234, dphi_a_st: -0.06287993350227038, phi_roll: 0.06853498615698607, phi_yaw: -0.07629728124423807, phi_add: 0.18990883583956455, dphi_roll: 0.2469344359446373, dphi_yaw: 0.06843497213847097, dphi_add: -0.13454034024338143, bias: 0.1434627746583625}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.849648746404123, inter_leg: 0.9503225542369433, stance_knee: 0.9549486411747249, swing_knee: 0.8271532667764272, stance_ankle: 1.0805290076933076, swing_ankle: 1.0054889619404, hip_adduction: 0.8555194648197791}
    pd_gains:
      upper_body: {kp: 36.92382179766887, kd: 1.12801915318572}
      inter_leg: {kp: 28.10923977312844, kd: 0.28494667281305136}
      stance_knee: {kp: 39.56106855681865, kd: 1.3020076158231932}
      swing_knee: {kp: 2.8066653682014504, kd: 0.06054093591372771}
      stance_ankle: {kp: 34.46021237836523, kd: 0.3587876842262194}
      swing_ankle: {kp: 6.821736541922222, kd: 0.3627020093241699}
      hip_adduction: {kp: 15.39832098523563, kd: 1.0178093262354044}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0516542612640484, phi_a_st: -0.4636701378135502, dphi_b: -0.019738691547247306, dphi_k_st: 0.12488118838802276, dphi_k_sw: 0.00033184861062870053, dphi_a_st: 0.07554593891106778, bias: -0.510799918916766}
      inter_leg: {phi_t_st: 0.04382899693737818, phi_il: 0.030853949962332834, phi_k_st: 0.03717979732269625, phi_k_sw: -0.154465307884612, phi_a_st: 0.14193844149367296, dphi_il: -0.25327165597395834, bias: 0.5528479461833465}
      stance_knee: {phi_k_st: -0.07901324497087757, dphi_k_st: 0.23872501727745377, bias: 0.06082168778709635}
      swing_knee: {phi_k_sw: 0.15895100731057937, dphi_k_sw: 0.04078524759766015, bias: -0.18850471648394218}
      stance_ankle: {phi_b: -0.06282486613214641, phi_k_st: -0.0004634101446579263, phi_a_st: 0.14235687777603243, phi_a_sw: 0.1464253481916983, dphi_t_st: -0.016063309354626673, dphi_il: -0.0076532460819177086, dphi_k_st: -0.15565011681084576, dphi_a_st: 0.001857669512124024, dphi_a_sw: 0.019822855400090232, bias: -0.5621596417554807}
      swing_ankle: {phi_a_sw: 0.007566254182696191, dphi_a_sw: -0.1303521250877373, bias: 0.07497872880318576}
      hip_adduction: {phi_a_st: 0.13401858686979243, dphi_a_st: -0.05184222462509058, phi_roll: 0.06971548649327998, phi_yaw: -0.10438300392063242, phi_add: 0.18775840594899276, dphi_roll: 0.24319742878948186, dphi_yaw: 0.04464338381888977, dphi_add: -0.14354877231273616, bias: 0.16876396034378893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8323925471776913, inter_leg: 0.9631048970111805, stance_knee: 1.0045859766192184, swing_knee: 0.8149819911129319, stance_ankle: 1.0865106733760048, swing_ankle: 1.0686796940481296, hip_adduction: 0.889628608758565}
    pd_gains:
      upper_body: {kp: 36.9081273122608, kd: 1.1112868005042722}
      inter_leg: {kp: 28.107343253247635, kd: 0.2873176796827666}
      stance_knee: {kp: 39.57938160926406, kd: 1.2952549306602796}
      swing_knee: {kp: 2.819786553447474, kd: 0.07246037930018238}
      stance_ankle: {kp: 34.452700926008085, kd: 0.3708093275314351}
      swing_ankle: {kp: 6.832769966689565, kd: 0.3779759619453132}
      hip_adduction: {kp: 15.401161256322212, kd: 1.0293287230940773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04510126301290393, phi_a_st: -0.4146791937083188, dphi_b: -0.03547595816309565, dphi_k_st: 0.12954117784168404, dphi_k_sw: -0.0030487727688954143, dphi_a_st: 0.08332284047070845, bias: -0.5140566793042786}
      inter_leg: {phi_t_st: 0.026306140404687033, phi_il: 0.05644219469621011, phi_k_st: 0.014261312739574896, phi_k_sw: -0.16760721444726598, phi_a_st: 0.12583031076453624, dphi_il: -0.2786824766350696, bias: 0.5587695298790769}
      stance_knee: {phi_k_st: -0.059416009378695234, dphi_k_st: 0.2239048111026421, bias: 0.08390786365058084}
      swing_knee: {phi_k_sw: 0.17193583157927797, dphi_k_sw: 0.053336912882506575, bias: -0.17642642563045513}
      stance_ankle: {phi_b: -0.07047294319408126, phi_k_st: -0.0010193657374822395, phi_a_st: 0.15124668825115653, phi_a_sw: 0.10439019575612635, dphi_t_st: -0.002017036525296237, dphi_il: -0.010943225162901414, dphi_k_st: -0.038510213836937826, dphi_a_st: -0.00210557914417709, dphi_a_sw: 0.013114082476654014, bias: -0.5999513221373444}
      swing_ankle: {phi_a_sw: 0.05369778716506325, dphi_a_sw: -0.12046615569448683, bias: 0.06445351390999925}
      hip_adduction: {phi_a_st: 0.1353038542167808, dphi_a_st: -0.07734358672092308, phi_roll: 0.04778970649357699, phi_yaw: -0.10314747787276735, phi_add: 0.19228178702154017, dphi_roll: 0.22670052876906877, dphi_yaw: 0.04011050722780788, dphi_add: -0.14009962109255422, bias: 0.183313236966975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8405824527106838, inter_leg: 0.947864151069249, stance_knee: 0.9909313144211448, swing_knee: 0.8131011136532231, stance_ankle: 1.0743217830567602, swing_ankle: 1.0046175596077227, hip_adduction: 0.8567924198491692}
    pd_gains:
      upper_body: {kp: 36.92616072208905, kd: 1.1216410843725628}
      inter_leg: {kp: 28.107376976897008, kd: 0.28750284848838525}
      stance_knee: {kp: 39.57403418355185, kd: 1.2742590842408894}
      swing_knee: {kp: 2.802676840846358, kd: 0.07601396787911578}
      stance_ankle: {kp: 34.49141713324764, kd: 0.39827846761177577}
      swing_ankle: {kp: 6.8676326921367234, kd: 0.36953358315953144}
      hip_adduction: {kp: 15.383803058464805, kd: 1.0498670910833066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054195919809008855, phi_a_st: -0.46545760759430815, dphi_b: -0.06751312632674915, dphi_k_st: 0.12756022737480555, dphi_k_sw: 0.00044207504595714445, dphi_a_st: 0.08066094469229147, bias: -0.518439306076812}
      inter_leg: {phi_t_st: 0.037626769549820825, phi_il: 0.07145695768248221, phi_k_st: 0.017599902292225557, phi_k_sw: -0.14704571388537552, phi_a_st: 0.1418649391031664, dphi_il: -0.2697900123111853, bias: 0.5460299153240975}
      stance_knee: {phi_k_st: -0.07698036237705252, dphi_k_st: 0.2457318496242869, bias: 0.08260233487196375}
      swing_knee: {phi_k_sw: 0.1577582178057071, dphi_k_sw: 0.056474885215154626, bias: -0.1810746061502233}
      stance_ankle: {phi_b: -0.04524617859747583, phi_k_st: -0.0016083088242332894, phi_a_st: 0.16101019826624388, phi_a_sw: 0.10941060285640761, dphi_t_st: -0.00934095957312997, dphi_il: -0.012986514275245433, dphi_k_st: -0.15090707647052948, dphi_a_st: 0.004127876005994179, dphi_a_sw: 0.0154795459151651, bias: -0.5592303670056451}
      swing_ankle: {phi_a_sw: 0.025152681572056995, dphi_a_sw: -0.12180777657519465, bias: 0.06478330710323901}
      hip_adduction: {phi_a_st: 0.13881763614249654, dphi_a_st: -0.06092620455522397, phi_roll: 0.05459609129853627, phi_yaw: -0.12113432825815768, phi_add: 0.17687196454683002, dphi_roll: 0.2129415681004222, dphi_yaw: 0.0456565243744641, dphi_add: -0.1381796889422054, bias: 0.15443792645655138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9754726631922891, stance_knee: 0.9930181925091358, swing_knee: 0.8097463862246295, stance_ankle: 1.079527945692039, swing_ankle: 1.0070737592340457, hip_adduction: 0.8296887903936555}
    pd_gains:
      upper_body: {kp: 36.92309664901241, kd: 1.1366260279356015}
      inter_leg: {kp: 28.105281133669216, kd: 0.2700229793704831}
      stance_knee: {kp: 39.5804273658168, kd: 1.2950507501057755}
      swing_knee: {kp: 2.797185766737173, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.488766118439095, kd: 0.37911038431790395}
      swing_ankle: {kp: 6.861614613065896, kd: 0.3666404389060466}
      hip_adduction: {kp: 15.413168373513301, kd: 1.0233430305139304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05039014192569737, phi_a_st: -0.439097915797797, dphi_b: -0.0167536226861621, dphi_k_st: 0.12562353398819112, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.07789631264213857, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.03149832653003551, phi_il: 0.04920568745595068, phi_k_st: 0.012139478300316125, phi_k_sw: -0.12675957080460068, phi_a_st: 0.14758541466998265, dphi_il: -0.2574519988108733, bias: 0.5449554691137051}
      stance_knee: {phi_k_st: -0.07686880577524109, dphi_k_st: 0.24529482578653647, bias: 0.05908618641641735}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.052852940260920196, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.004138290695327698, phi_a_st: 0.13495036302224456, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.002671323676506175, dphi_il: 0.004665659420206839, dphi_k_st: -0.048571945681784606, dphi_a_st: 0.018294693539999296, dphi_a_sw: 0.016830441007759864, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.02042881132429104, dphi_a_sw: -0.1120919451256146, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.16447477223885848, dphi_a_st: -0.08712390258811013, phi_roll: 0.05607993085298137, phi_yaw: -0.1110887245838656, phi_add: 0.16590102399139453, dphi_roll: 0.23716632738476656, dphi_yaw: 0.0721883769880843, dphi_add: -0.139967911681169, bias: 0.20653096144000746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8772309166808446, inter_leg: 0.9691959999493273, stance_knee: 0.9895642104391654, swing_knee: 0.8254274063928393, stance_ankle: 1.0701864432710915, swing_ankle: 1.0280117795374397, hip_adduction: 0.9039750709809744}
    pd_gains:
      upper_body: {kp: 36.91040712092439, kd: 1.0993373818429975}
      inter_leg: {kp: 28.10231370856106, kd: 0.2695553342351727}
      stance_knee: {kp: 39.571393564157844, kd: 1.2555110288071876}
      swing_knee: {kp: 2.7849792315715263, kd: 0.07467614200037294}
      stance_ankle: {kp: 34.4868044020882, kd: 0.40693094267126}
      swing_ankle: {kp: 6.883129727725628, kd: 0.350755984371945}
      hip_adduction: {kp: 15.421695010544038, kd: 1.0585568807652082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05338313239809855, phi_a_st: -0.42897281110989294, dphi_b: -0.02027390982838909, dphi_k_st: 0.11758577215965484, dphi_k_sw: -0.008566944440811002, dphi_a_st: 0.0729303878044, bias: -0.5134644324357955}
      inter_leg: {phi_t_st: 0.026845910550575402, phi_il: 0.06357672930062586, phi_k_st: 0.020913159512079758, phi_k_sw: -0.1634690589273958, phi_a_st: 0.14153673278082657, dphi_il: -0.22240252916280695, bias: 0.5130155036139951}
      stance_knee: {phi_k_st: -0.07396165850098235, dphi_k_st: 0.21561763736532427, bias: 0.06464959391601856}
      swing_knee: {phi_k_sw: 0.15068263493948367, dphi_k_sw: 0.034179698259749924, bias: -0.1877405115037778}
      stance_ankle: {phi_b: -0.07880833529882386, phi_k_st: -0.021943442857548852, phi_a_st: 0.13967051898010577, phi_a_sw: 0.11149563374339119, dphi_t_st: -0.02277504113899516, dphi_il: -0.026325571012311463, dphi_k_st: -0.05420759195673173, dphi_a_st: -0.006948062326028514, dphi_a_sw: 0.027565905815085022, bias: -0.5804601735238377}
      swing_ankle: {phi_a_sw: 0.11134067720075796, dphi_a_sw: -0.1423557452513688, bias: 0.0658182307613713}
      hip_adduction: {phi_a_st: 0.16794717654662156, dphi_a_st: -0.06238031792722421, phi_roll: 0.0739940409536298, phi_yaw: -0.11004120420657872, phi_add: 0.16537339057512424, dphi_roll: 0.22037237012597383, dphi_yaw: 0.045038222834498674, dphi_add: -0.1399246667330711, bias: 0.17141080822512614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8405824527106838, inter_leg: 0.9609292464408478, stance_knee: 0.9689959959227704, swing_knee: 0.8097463862246295, stance_ankle: 1.0905551968771552, swing_ankle: 1.0046175596077227, hip_adduction: 0.8567924198491692}
    pd_gains:
      upper_body: {kp: 36.92309664901241, kd: 1.1366260279356015}
      inter_leg: {kp: 28.105269963126002, kd: 0.28750284848838525}
      stance_knee: {kp: 39.57403418355185, kd: 1.2995639500397036}
      swing_knee: {kp: 2.802676840846358, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.488766118439095, kd: 0.37911038431790395}
      swing_ankle: {kp: 6.826634926256479, kd: 0.36953358315953144}
      hip_adduction: {kp: 15.383803058464805, kd: 1.0209269382858812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054195919809008855, phi_a_st: -0.46545760759430815, dphi_b: -0.022181984763019448, dphi_k_st: 0.12756022737480555, dphi_k_sw: 0.007548627943939082, dphi_a_st: 0.07992632670945546, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.03149832653003551, phi_il: 0.05130950726868062, phi_k_st: 0.012139478300316125, phi_k_sw: -0.14704571388537552, phi_a_st: 0.1418649391031664, dphi_il: -0.25774406135258215, bias: 0.5393483338849904}
      stance_knee: {phi_k_st: -0.07686880577524109, dphi_k_st: 0.23046266113153066, bias: 0.07644890596427967}
      swing_knee: {phi_k_sw: 0.16281907267661883, dphi_k_sw: 0.052852940260920196, bias: -0.14159182474334364}
      stance_ankle: {phi_b: -0.07276431990845879, phi_k_st: -0.0016083088242332894, phi_a_st: 0.16101019826624388, phi_a_sw: 0.11138220824819954, dphi_t_st: 0.01668671961047163, dphi_il: 0.017352593293961282, dphi_k_st: -0.15090707647052948, dphi_a_st: 0.018294693539999296, dphi_a_sw: 0.0154795459151651, bias: -0.5592303670056451}
      swing_ankle: {phi_a_sw: 0.02042881132429104, dphi_a_sw: -0.10798171107310583, bias: 0.08168633422619999}
      hip_adduction: {phi_a_st: 0.1614898021064946, dphi_a_st: -0.08712390258811013, phi_roll: 0.04987039327899399, phi_yaw: -0.12113432825815768, phi_add: 0.18065882694293742, dphi_roll: 0.23716632738476656, dphi_yaw: 0.0456565243744641, dphi_add: -0.139967911681169, bias: 0.17478216513589404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8521914099540536, inter_leg: 0.9628081522072203, stance_knee: 0.9849509996991578, swing_knee: 0.8049473466745872, stance_ankle: 1.0720273856300526, swing_ankle: 1.0164668324015578, hip_adduction: 0.8248495592593915}
    pd_gains:
      upper_body: {kp: 36.89404451132509, kd: 1.0675288607214015}
      inter_leg: {kp: 28.091156378647657, kd: 0.2515841013128202}
      stance_knee: {kp: 39.58064886026294, kd: 1.258730613469682}
      swing_knee: {kp: 2.7683227688047736, kd: 0.060775805969894264}
      stance_ankle: {kp: 34.43698458103754, kd: 0.3826682078850682}
      swing_ankle: {kp: 6.810199181174992, kd: 0.3870931875379861}
      hip_adduction: {kp: 15.42926707623175, kd: 1.020104569448489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04801785394081901, phi_a_st: -0.45568348203736997, dphi_b: -0.04638466126493584, dphi_k_st: 0.06605506980316769, dphi_k_sw: 0.01228021363042475, dphi_a_st: 0.07998677631025472, bias: -0.49866312374131616}
      inter_leg: {phi_t_st: 0.03596736685913932, phi_il: 0.06316891678464764, phi_k_st: 0.015968355954692717, phi_k_sw: -0.17898952689602585, phi_a_st: 0.14663224766013155, dphi_il: -0.2605006680301591, bias: 0.5348780071855895}
      stance_knee: {phi_k_st: -0.08561471573207066, dphi_k_st: 0.2271840518888356, bias: 0.057531612971992635}
      swing_knee: {phi_k_sw: 0.12247474218237689, dphi_k_sw: 0.021427549505879256, bias: -0.13460348791209828}
      stance_ankle: {phi_b: -0.09821231592255099, phi_k_st: -0.012698408055344558, phi_a_st: 0.13020603672801087, phi_a_sw: 0.10364979194448565, dphi_t_st: -0.02388198227880249, dphi_il: 0.008593558822037276, dphi_k_st: -0.0495998921179645, dphi_a_st: -0.0096682246016788, dphi_a_sw: 0.03120687340241467, bias: -0.6135210826926394}
      swing_ankle: {phi_a_sw: 0.0841722814522395, dphi_a_sw: -0.12419838621493319, bias: 0.06143367139985189}
      hip_adduction: {phi_a_st: 0.11299313539771619, dphi_a_st: -0.08500287045287037, phi_roll: 0.07580015897050282, phi_yaw: -0.10323217807608581, phi_add: 0.187559660694208, dphi_roll: 0.23489909501264347, dphi_yaw: 0.048693852534471616, dphi_add: -0.16301329064995204, bias: 0.13726292556472533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.88116380206274, inter_leg: 0.9498372361261116, stance_knee: 0.9933740944582263, swing_knee: 0.8169870889311792, stance_ankle: 1.0799744751292986, swing_ankle: 1.007127326015314, hip_adduction: 0.9138253897984748}
    pd_gains:
      upper_body: {kp: 36.88750090642246, kd: 1.1375817674435464}
      inter_leg: {kp: 28.106943821360687, kd: 0.2616648240102946}
      stance_knee: {kp: 39.58471523394849, kd: 1.260506495846623}
      swing_knee: {kp: 2.7890953981317947, kd: 0.06602020046282371}
      stance_ankle: {kp: 34.48937807553514, kd: 0.40366094939088665}
      swing_ankle: {kp: 6.872535061928927, kd: 0.36664851771392465}
      hip_adduction: {kp: 15.407984272775693, kd: 1.0495625509858664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062143586424840636, phi_a_st: -0.4470861260669474, dphi_b: -0.06438257268247781, dphi_k_st: 0.08708713650300635, dphi_k_sw: -0.01214076616835345, dphi_a_st: 0.1005776890670272, bias: -0.5137755568682026}
      inter_leg: {phi_t_st: 0.02922260342245551, phi_il: 0.04038045312793149, phi_k_st: 0.03441567097125401, phi_k_sw: -0.15572334143809322, phi_a_st: 0.13358579165125564, dphi_il: -0.27354359932878985, bias: 0.5300735282703621}
      stance_knee: {phi_k_st: -0.08022589637700112, dphi_k_st: 0.22355414352086217, bias: 0.07684951395036856}
      swing_knee: {phi_k_sw: 0.15396571126585293, dphi_k_sw: 0.060367296268732155, bias: -0.17141850690876095}
      stance_ankle: {phi_b: -0.0639164231548887, phi_k_st: -0.0016925080512138983, phi_a_st: 0.17789734762467913, phi_a_sw: 0.12014230334359641, dphi_t_st: 0.02717262343666154, dphi_il: -0.03683382791076002, dphi_k_st: -0.1357422616603454, dphi_a_st: 0.015151267950427625, dphi_a_sw: 0.013884999563297367, bias: -0.5581217733197269}
      swing_ankle: {phi_a_sw: 0.04669829074156876, dphi_a_sw: -0.13091122804452643, bias: 0.09446122044977437}
      hip_adduction: {phi_a_st: 0.16094228338800035, dphi_a_st: -0.059793803770178504, phi_roll: 0.04397120366942492, phi_yaw: -0.11504622857165815, phi_add: 0.17703889234263634, dphi_roll: 0.21414658770222586, dphi_yaw: 0.06531405841371621, dphi_add: -0.13104775882759748, bias: 0.21539555322771545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8811961348714041, inter_leg: 0.9590422921372213, stance_knee: 0.9802815195389174, swing_knee: 0.8155731812813863, stance_ankle: 1.0898569250708758, swing_ankle: 1.0312184832713378, hip_adduction: 0.8143991090664044}
    pd_gains:
      upper_body: {kp: 36.933726412605566, kd: 1.0934033984269376}
      inter_leg: {kp: 28.110615931664057, kd: 0.318219660228262}
      stance_knee: {kp: 39.590970208323874, kd: 1.2977139131175561}
      swing_knee: {kp: 2.8002764357105128, kd: 0.05912525625543846}
      stance_ankle: {kp: 34.48712997536078, kd: 0.40860041889710513}
      swing_ankle: {kp: 6.843632495972548, kd: 0.3447782142068843}
      hip_adduction: {kp: 15.420923529922078, kd: 1.062689998772572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059298228302993417, phi_a_st: -0.391653521176815, dphi_b: -0.025345795492581397, dphi_k_st: 0.11500543945310894, dphi_k_sw: -0.00528480018611133, dphi_a_st: 0.09160986800855794, bias: -0.4957579661643485}
      inter_leg: {phi_t_st: 0.022640067186284266, phi_il: 0.0716892284291276, phi_k_st: -0.0012358537388376697, phi_k_sw: -0.13040382503944525, phi_a_st: 0.14079016558338497, dphi_il: -0.22593598897625755, bias: 0.5309645169030544}
      stance_knee: {phi_k_st: -0.06863713680943892, dphi_k_st: 0.1901413530090867, bias: 0.06304487985437898}
      swing_knee: {phi_k_sw: 0.14917751592354633, dphi_k_sw: 0.053547063252842385, bias: -0.18892367186474462}
      stance_ankle: {phi_b: -0.07715962592450708, phi_k_st: -0.02389282461848646, phi_a_st: 0.1454761547842043, phi_a_sw: 0.1453796743256383, dphi_t_st: 0.004297263548129387, dphi_il: -0.029911437335608533, dphi_k_st: -0.04048280247073123, dphi_a_st: -0.009951553167363937, dphi_a_sw: 0.0047249099916711395, bias: -0.5748395612185846}
      swing_ankle: {phi_a_sw: 0.015525746746628578, dphi_a_sw: -0.13943046675786736, bias: 0.06039382548521579}
      hip_adduction: {phi_a_st: 0.17330080797682587, dphi_a_st: -0.05305824245522033, phi_roll: 0.06572849186652653, phi_yaw: -0.11339712312665053, phi_add: 0.17426079664489305, dphi_roll: 0.22161825344008076, dphi_yaw: 0.07632265792097272, dphi_add: -0.12011746824688724, bias: 0.17102665011747323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8405824527106838, inter_leg: 0.958539513100455, stance_knee: 0.9722819547396531, swing_knee: 0.8120019000892537, stance_ankle: 1.0811902327759313, swing_ankle: 1.035714920031655, hip_adduction: 0.8567924198491692}
    pd_gains:
      upper_body: {kp: 36.92616072208905, kd: 1.1301355324427638}
      inter_leg: {kp: 28.107376976897008, kd: 0.31379786771049994}
      stance_knee: {kp: 39.58760539482626, kd: 1.2995639500397036}
      swing_knee: {kp: 2.802676840846358, kd: 0.07601396787911578}
      stance_ankle: {kp: 34.48472335525653, kd: 0.40810517999146206}
      swing_ankle: {kp: 6.842997811722302, kd: 0.35022066464071583}
      hip_adduction: {kp: 15.383803058464805, kd: 1.0209269382858812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054195919809008855, phi_a_st: -0.39355079302832424, dphi_b: -0.020922696449473557, dphi_k_st: 0.12756022737480555, dphi_k_sw: -0.0034872069079075266, dphi_a_st: 0.07992632670945546, bias: -0.5074109918915656}
      inter_leg: {phi_t_st: 0.03167666531253285, phi_il: 0.05130950726868062, phi_k_st: 0.017599902292225557, phi_k_sw: -0.14704571388537552, phi_a_st: 0.14246457244407715, dphi_il: -0.22515759563041063, bias: 0.5348293973476559}
      stance_knee: {phi_k_st: -0.07354851115449754, dphi_k_st: 0.23046266113153066, bias: 0.06275001572023775}
      swing_knee: {phi_k_sw: 0.16281907267661883, dphi_k_sw: 0.05991622970638863, bias: -0.13407793329475054}
      stance_ankle: {phi_b: -0.08066172449860272, phi_k_st: -0.0016083088242332894, phi_a_st: 0.14411745774034743, phi_a_sw: 0.1468958237149541, dphi_t_st: -0.013917318922335246, dphi_il: -0.02233028343334456, dphi_k_st: -0.0378656560282376, dphi_a_st: -0.0068066737922920515, dphi_a_sw: 0.0154795459151651, bias: -0.5799705860281077}
      swing_ankle: {phi_a_sw: 0.013048927191822018, dphi_a_sw: -0.10798171107310583, bias: 0.08168633422619999}
      hip_adduction: {phi_a_st: 0.13881763614249654, dphi_a_st: -0.08652190343409827, phi_roll: 0.06414552694234782, phi_yaw: -0.12113432825815768, phi_add: 0.16403705031437035, dphi_roll: 0.21766548230134347, dphi_yaw: 0.0456565243744641, dphi_add: -0.12267631088405757, bias: 0.17478216513589404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8857943343883705, inter_leg: 0.984721502700839, stance_knee: 0.9829697557714746, swing_knee: 0.8054306254985679, stance_ankle: 1.0818777052951254, swing_ankle: 1.0034314147249004, hip_adduction: 0.893677369083624}
    pd_gains:
      upper_body: {kp: 36.89163505401064, kd: 1.1288007416277892}
      inter_leg: {kp: 28.094775485700342, kd: 0.3010863902227944}
      stance_knee: {kp: 39.582614985143195, kd: 1.2914156812512443}
      swing_knee: {kp: 2.795937654651673, kd: 0.07791251495634112}
      stance_ankle: {kp: 34.47903894975093, kd: 0.38624768149757066}
      swing_ankle: {kp: 6.824994901123671, kd: 0.38265080451695516}
      hip_adduction: {kp: 15.383311748650572, kd: 1.0216421682247545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0508165867711313, phi_a_st: -0.3843549700203002, dphi_b: -0.01827020091895345, dphi_k_st: 0.0394340648205933, dphi_k_sw: 0.0042914402707572895, dphi_a_st: 0.07494006010394719, bias: -0.4910385091225573}
      inter_leg: {phi_t_st: 0.0326532021055314, phi_il: 0.04197816349930784, phi_k_st: 0.010533507869524157, phi_k_sw: -0.19793101203939004, phi_a_st: 0.145590569086158, dphi_il: -0.27309802141280565, bias: 0.5456215445047797}
      stance_knee: {phi_k_st: -0.08310714654672072, dphi_k_st: 0.25363038964978424, bias: 0.07946021102983229}
      swing_knee: {phi_k_sw: 0.14504195940154027, dphi_k_sw: 0.05074950625358165, bias: -0.14299296674384465}
      stance_ankle: {phi_b: -0.06633570547511103, phi_k_st: -0.0018865364567527266, phi_a_st: 0.1310390107820709, phi_a_sw: 0.10944445551806625, dphi_t_st: -0.03823523134130579, dphi_il: 0.0237275290302978, dphi_k_st: -0.05209218187306934, dphi_a_st: 0.008545311821995735, dphi_a_sw: 0.014805859718203432, bias: -0.590920857031264}
      swing_ankle: {phi_a_sw: 0.020679232339761103, dphi_a_sw: -0.1135772813580158, bias: 0.06417107970076977}
      hip_adduction: {phi_a_st: 0.15887923927458958, dphi_a_st: -0.09043464558229539, phi_roll: 0.054062504352751554, phi_yaw: -0.11174474515849472, phi_add: 0.14875221117097795, dphi_roll: 0.23630133521907284, dphi_yaw: 0.06747324342705978, dphi_add: -0.13811350193917646, bias: 0.20765777852082645}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8356332809862269, inter_leg: 0.9559978884758303, stance_knee: 0.9993183428796768, swing_knee: 0.8267978884792838, stance_ankle: 1.088300386446991, swing_ankle: 1.008841574028537, hip_adduction: 0.8791637619596492}
    pd_gains:
      upper_body: {kp: 36.94106652836524, kd: 1.1135524963505665}
      inter_leg: {kp: 28.113851843207044, kd: 0.30597058606137584}
      stance_knee: {kp: 39.582012132220655, kd: 1.2723958193181266}
      swing_knee: {kp: 2.826160203533073, kd: 0.06457919965785384}
      stance_ankle: {kp: 34.51066874680908, kd: 0.39429123674409705}
      swing_ankle: {kp: 6.853720995252414, kd: 0.38319737193374354}
      hip_adduction: {kp: 15.410208240186419, kd: 1.043921184688786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046543872881168166, phi_a_st: -0.43888198856176264, dphi_b: -0.03531959414601658, dphi_k_st: 0.07276258093616056, dphi_k_sw: 0.006008630892308791, dphi_a_st: 0.10094098249733421, bias: -0.49581340477570424}
      inter_leg: {phi_t_st: 0.004011216277865197, phi_il: 0.05342351607258853, phi_k_st: 0.03463521022843414, phi_k_sw: -0.16243852495774141, phi_a_st: 0.11881183596514375, dphi_il: -0.25438849836400873, bias: 0.532123669744857}
      stance_knee: {phi_k_st: -0.0800276373444636, dphi_k_st: 0.23514699558686364, bias: 0.07610836356472309}
      swing_knee: {phi_k_sw: 0.17721277644318653, dphi_k_sw: 0.05397446267238895, bias: -0.19225801781260093}
      stance_ankle: {phi_b: -0.07722662204499921, phi_k_st: -0.015544582141405965, phi_a_st: 0.15405074786977674, phi_a_sw: 0.14417533967433882, dphi_t_st: 0.006545696138475403, dphi_il: -0.008060671562139512, dphi_k_st: -0.06486631005168637, dphi_a_st: 0.00549410324311393, dphi_a_sw: 0.01982506281941978, bias: -0.5785990563663193}
      swing_ankle: {phi_a_sw: 0.028743956235527515, dphi_a_sw: -0.12298403665497086, bias: 0.06603035989183478}
      hip_adduction: {phi_a_st: 0.14852498821937835, dphi_a_st: -0.05206775522470587, phi_roll: 0.06536425104411268, phi_yaw: -0.08058624764719195, phi_add: 0.18479310664560417, dphi_roll: 0.21480918059606935, dphi_yaw: 0.06576244158843617, dphi_add: -0.12223317849203488, bias: 0.17289201148319194}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8723498951212623, inter_leg: 0.9626694629800733, stance_knee: 0.9860863000354371, swing_knee: 0.8228945183939901, stance_ankle: 1.091500243870169, swing_ankle: 1.025477190609746, hip_adduction: 0.8743244409530624}
    pd_gains:
      upper_body: {kp: 36.930628572754244, kd: 1.0611386238635248}
      inter_leg: {kp: 28.092232974677415, kd: 0.3142430482876173}
      stance_knee: {kp: 39.50938090470876, kd: 1.2916100384875857}
      swing_knee: {kp: 2.803371475637207, kd: 0.07631011636008342}
      stance_ankle: {kp: 34.47634429163765, kd: 0.40648985799818843}
      swing_ankle: {kp: 6.852549844849591, kd: 0.3805255080006039}
      hip_adduction: {kp: 15.435162375773945, kd: 1.059556866802686}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06181779178133673, phi_a_st: -0.4157784632626336, dphi_b: -0.03829316031380661, dphi_k_st: 0.12659542018878878, dphi_k_sw: 0.0025956407335999154, dphi_a_st: 0.09219088619944064, bias: -0.501798448357098}
      inter_leg: {phi_t_st: 0.026965802653265057, phi_il: 0.059276985169918764, phi_k_st: 0.041030274127832805, phi_k_sw: -0.18229134808868686, phi_a_st: 0.15305972998424586, dphi_il: -0.23154539219778822, bias: 0.5151744657359363}
      stance_knee: {phi_k_st: -0.10231005198421406, dphi_k_st: 0.2222770335629478, bias: 0.0564255265640839}
      swing_knee: {phi_k_sw: 0.12668731437737785, dphi_k_sw: 0.06675949179598949, bias: -0.18772232387774565}
      stance_ankle: {phi_b: -0.06530165709899585, phi_k_st: -0.021331638110172267, phi_a_st: 0.1565469840584097, phi_a_sw: 0.12180891361339474, dphi_t_st: -0.008818141004906108, dphi_il: -0.026651125751798448, dphi_k_st: -0.10275911661609373, dphi_a_st: -0.014411199324495529, dphi_a_sw: 0.006104819467067238, bias: -0.5537796917832543}
      swing_ankle: {phi_a_sw: 0.053981858915907, dphi_a_sw: -0.13517012152430347, bias: 0.08030935237272648}
      hip_adduction: {phi_a_st: 0.128215060297285, dphi_a_st: -0.062364559390208865, phi_roll: 0.0708111181234546, phi_yaw: -0.1167984718864385, phi_add: 0.15966285947534858, dphi_roll: 0.22794929644547104, dphi_yaw: 0.055720325909678854, dphi_add: -0.11163124075111351, bias: 0.16503046193312543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8938401177975764, inter_leg: 0.9434183393015635, stance_knee: 0.9993447900883187, swing_knee: 0.8144631610366247, stance_ankle: 1.0708414457627535, swing_ankle: 1.0213836951858533, hip_adduction: 0.8148101381885337}
    pd_gains:
      upper_body: {kp: 36.90223280106467, kd: 1.1285463451900464}
      inter_leg: {kp: 28.10499045448609, kd: 0.27405129605452583}
      stance_knee: {kp: 39.576011239752624, kd: 1.3237367817214796}
      swing_knee: {kp: 2.792908149690097, kd: 0.06421147999512969}
      stance_ankle: {kp: 34.49023194338663, kd: 0.37904263793222265}
      swing_ankle: {kp: 6.814099424065747, kd: 0.37766886422133605}
      hip_adduction: {kp: 15.405355952421512, kd: 1.0547814056149842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059966197152353434, phi_a_st: -0.421348432518206, dphi_b: -0.0809575956818624, dphi_k_st: 0.05199250344801221, dphi_k_sw: -0.016907528794561397, dphi_a_st: 0.09466180313542767, bias: -0.5113069345485637}
      inter_leg: {phi_t_st: 0.0361701048639971, phi_il: 0.08006467609049928, phi_k_st: 0.028830341644630476, phi_k_sw: -0.1490348181051337, phi_a_st: 0.130461300818202, dphi_il: -0.25043009331367894, bias: 0.5188738887593698}
      stance_knee: {phi_k_st: -0.09056026313460093, dphi_k_st: 0.2189847253728725, bias: 0.06866820800519992}
      swing_knee: {phi_k_sw: 0.14171906966264408, dphi_k_sw: 0.034832635770687556, bias: -0.1405811721915446}
      stance_ankle: {phi_b: -0.07635051974307513, phi_k_st: -0.008050679436290231, phi_a_st: 0.15389679298699677, phi_a_sw: 0.10514724774072448, dphi_t_st: -0.010572224139235304, dphi_il: -0.02314237511018359, dphi_k_st: -0.061307030592311705, dphi_a_st: 0.00248438848060957, dphi_a_sw: 0.025240199156741094, bias: -0.5551771201455248}
      swing_ankle: {phi_a_sw: 0.05050346799732319, dphi_a_sw: -0.11663495320233817, bias: 0.06576578023563552}
      hip_adduction: {phi_a_st: 0.1551446165878213, dphi_a_st: -0.0549403437197107, phi_roll: 0.07096410578828719, phi_yaw: -0.1118663780668654, phi_add: 0.17966039326037792, dphi_roll: 0.22198213690670104, dphi_yaw: 0.049877104038536374, dphi_add: -0.136379111116204, bias: 0.16757342103845013}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.893727483019711, inter_leg: 0.949949159633914, stance_knee: 0.9909313144211448, swing_knee: 0.8131011136532231, stance_ankle: 1.086762868074292, swing_ankle: 1.008841574028537, hip_adduction: 0.9131733186248506}
    pd_gains:
      upper_body: {kp: 36.89044961753629, kd: 1.1216410843725628}
      inter_leg: {kp: 28.102996370259365, kd: 0.27018880116829963}
      stance_knee: {kp: 39.5801186823548, kd: 1.2742590842408894}
      swing_knee: {kp: 2.790612667199371, kd: 0.07400550008636872}
      stance_ankle: {kp: 34.49141713324764, kd: 0.39827846761177577}
      swing_ankle: {kp: 6.8676326921367234, kd: 0.35195279666153184}
      hip_adduction: {kp: 15.413249214377016, kd: 1.039034543420982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05936095558630051, phi_a_st: -0.43816141823347415, dphi_b: -0.03531959414601658, dphi_k_st: 0.1271329048393563, dphi_k_sw: 0.006008630892308791, dphi_a_st: 0.09221955640557639, bias: -0.5060386720133794}
      inter_leg: {phi_t_st: 0.037626769549820825, phi_il: 0.05342351607258853, phi_k_st: 0.04006478966821504, phi_k_sw: -0.16243852495774141, phi_a_st: 0.13371469787191628, dphi_il: -0.26140146616848464, bias: 0.532123669744857}
      stance_knee: {phi_k_st: -0.07970424834025844, dphi_k_st: 0.21215507261626598, bias: 0.08260233487196375}
      swing_knee: {phi_k_sw: 0.17721277644318653, dphi_k_sw: 0.01930686610452564, bias: -0.19225801781260093}
      stance_ankle: {phi_b: -0.07722662204499921, phi_k_st: -0.0009527388363235519, phi_a_st: 0.15405074786977674, phi_a_sw: 0.10941060285640761, dphi_t_st: 0.006545696138475403, dphi_il: -0.008060671562139512, dphi_k_st: -0.11694445638254565, dphi_a_st: 0.00549410324311393, dphi_a_sw: 0.011219589696360128, bias: -0.5774995204391252}
      swing_ankle: {phi_a_sw: 0.09989029578528054, dphi_a_sw: -0.12180777657519465, bias: 0.06603035989183478}
      hip_adduction: {phi_a_st: 0.15906720594996748, dphi_a_st: -0.06092620455522397, phi_roll: 0.06559278674070958, phi_yaw: -0.09175472865241699, phi_add: 0.17687196454683002, dphi_roll: 0.22539850846995801, dphi_yaw: 0.06576244158843617, dphi_add: -0.12223317849203488, bias: 0.15443792645655138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8404611801675226, inter_leg: 0.9650534099094912, stance_knee: 0.9855580334301112, swing_knee: 0.8205288609708373, stance_ankle: 1.0938076074049254, swing_ankle: 1.0280801633131034, hip_adduction: 0.8287731767874591}
    pd_gains:
      upper_body: {kp: 36.93032668236533, kd: 1.0732733756634698}
      inter_leg: {kp: 28.115575920687995, kd: 0.2502987156358375}
      stance_knee: {kp: 39.587231390647354, kd: 1.3029508129134504}
      swing_knee: {kp: 2.7765916830300146, kd: 0.06098654028001903}
      stance_ankle: {kp: 34.45297823886221, kd: 0.3847855260478572}
      swing_ankle: {kp: 6.88420075274987, kd: 0.38605553497956296}
      hip_adduction: {kp: 15.421077091961791, kd: 1.0220516238801782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06000785227375666, phi_a_st: -0.468728289583296, dphi_b: -0.015797516354454495, dphi_k_st: 0.08209712462508775, dphi_k_sw: 0.010338697303285061, dphi_a_st: 0.10342290698952629, bias: -0.5023140270456219}
      inter_leg: {phi_t_st: 0.029969287111541527, phi_il: 0.0652177920090173, phi_k_st: 0.018422682535851168, phi_k_sw: -0.16621832024174724, phi_a_st: 0.13844314663550486, dphi_il: -0.2589677401942133, bias: 0.5567305962848423}
      stance_knee: {phi_k_st: -0.10899289237699963, dphi_k_st: 0.22483222876628073, bias: 0.05634572416725003}
      swing_knee: {phi_k_sw: 0.14199560845050388, dphi_k_sw: 0.024617010086610238, bias: -0.14103357821667675}
      stance_ankle: {phi_b: -0.08411889433775835, phi_k_st: -0.013885143156611459, phi_a_st: 0.1352357630275649, phi_a_sw: 0.16174446208689075, dphi_t_st: 0.040146591918835836, dphi_il: 0.014652984265053867, dphi_k_st: -0.04609385081882905, dphi_a_st: 0.02107833804382843, dphi_a_sw: 0.004882909290951764, bias: -0.5661194741628979}
      swing_ankle: {phi_a_sw: 0.05176196799857386, dphi_a_sw: -0.13820086399425136, bias: 0.07950606521325011}
      hip_adduction: {phi_a_st: 0.19345307245672327, dphi_a_st: -0.09095005145343875, phi_roll: 0.07625160106657577, phi_yaw: -0.09912876245884197, phi_add: 0.158423911616328, dphi_roll: 0.22860212151189824, dphi_yaw: 0.04344752224673421, dphi_add: -0.1646177888953302, bias: 0.222658384909249}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8383322132614598, inter_leg: 0.9330738355075787, stance_knee: 0.9789035840111061, swing_knee: 0.8264017510415487, stance_ankle: 1.0781721665499233, swing_ankle: 1.0054958689344495, hip_adduction: 0.9027596766599796}
    pd_gains:
      upper_body: {kp: 36.93502829050898, kd: 1.0847171109349125}
      inter_leg: {kp: 28.11403341799813, kd: 0.24717407292551086}
      stance_knee: {kp: 39.57853035424713, kd: 1.2490979454257787}
      swing_knee: {kp: 2.7619774946023865, kd: 0.06693537646636068}
      stance_ankle: {kp: 34.505167918885874, kd: 0.3721269193858579}
      swing_ankle: {kp: 6.81636807502015, kd: 0.39888716665472684}
      hip_adduction: {kp: 15.420665807655894, kd: 1.03654262177052}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06038345355571357, phi_a_st: -0.4184082836661964, dphi_b: -0.04866559692086071, dphi_k_st: 0.06406454143766446, dphi_k_sw: -0.004201022476312073, dphi_a_st: 0.09199579595715475, bias: -0.5160845249615115}
      inter_leg: {phi_t_st: 0.03618412661016464, phi_il: 0.06250953888570197, phi_k_st: 0.03687359993557749, phi_k_sw: -0.14356689176443313, phi_a_st: 0.14127615729781973, dphi_il: -0.26362605456052635, bias: 0.5347281172558451}
      stance_knee: {phi_k_st: -0.09103115334991045, dphi_k_st: 0.253637043264305, bias: 0.07950982889986175}
      swing_knee: {phi_k_sw: 0.16306651116143953, dphi_k_sw: 0.04195060156389243, bias: -0.16301291450494176}
      stance_ankle: {phi_b: -0.09350814840195189, phi_k_st: -0.007253653405268045, phi_a_st: 0.1997610407781295, phi_a_sw: 0.10628363377032098, dphi_t_st: -0.028308846726447557, dphi_il: 0.0050010734045760185, dphi_k_st: -0.12296630171645238, dphi_a_st: 0.02735383060034451, dphi_a_sw: 0.03222248240627973, bias: -0.6091077689361235}
      swing_ankle: {phi_a_sw: 0.05000485204423237, dphi_a_sw: -0.12838518674774413, bias: 0.06644968089954117}
      hip_adduction: {phi_a_st: 0.12037200345049585, dphi_a_st: -0.04864889697494178, phi_roll: 0.062485346373281826, phi_yaw: -0.09109751264647611, phi_add: 0.1941202601869997, dphi_roll: 0.22717662415513018, dphi_yaw: 0.0745291891409695, dphi_add: -0.12923744436216253, bias: 0.15403375334824307}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8205437415586487, inter_leg: 0.9659409417448623, stance_knee: 0.9863650108834924, swing_knee: 0.8150224347072553, stance_ankle: 1.1015513714558816, swing_ankle: 1.0197919229483228, hip_adduction: 0.8896389932124217}
    pd_gains:
      upper_body: {kp: 36.9390171250168, kd: 1.0204105024475174}
      inter_leg: {kp: 28.094016014179196, kd: 0.30883846458137787}
      stance_knee: {kp: 39.513067937236904, kd: 1.3074495950050808}
      swing_knee: {kp: 2.822029502006035, kd: 0.06955752106392984}
      stance_ankle: {kp: 34.45479014709602, kd: 0.36464188252553265}
      swing_ankle: {kp: 6.823457598272145, kd: 0.38449390877132883}
      hip_adduction: {kp: 15.393432995146371, kd: 1.0553686320380307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04969477346889757, phi_a_st: -0.4126346285654073, dphi_b: -0.016384150724552106, dphi_k_st: 0.12661345158285864, dphi_k_sw: -0.008972041403468712, dphi_a_st: 0.09582600756683934, bias: -0.5232255024037613}
      inter_leg: {phi_t_st: 0.029964983956625384, phi_il: 0.06586957956039897, phi_k_st: 0.03169201981278469, phi_k_sw: -0.16540846219373034, phi_a_st: 0.15529448831951642, dphi_il: -0.2232783620028188, bias: 0.546147990116264}
      stance_knee: {phi_k_st: -0.08983245562882244, dphi_k_st: 0.2266607750333044, bias: 0.0819284932166439}
      swing_knee: {phi_k_sw: 0.13378048890658203, dphi_k_sw: 0.06252283078744073, bias: -0.1765288358460607}
      stance_ankle: {phi_b: -0.06347590119754777, phi_k_st: -0.01897759313686767, phi_a_st: 0.16026745239808693, phi_a_sw: 0.10454751721882717, dphi_t_st: -0.019824524696458505, dphi_il: -0.03184993189877551, dphi_k_st: -0.040786072411356254, dphi_a_st: -0.0012409227920019224, dphi_a_sw: 0.02217179278697871, bias: -0.5551796534964324}
      swing_ankle: {phi_a_sw: 0.05047704609546925, dphi_a_sw: -0.13402270600941932, bias: 0.08839395994726641}
      hip_adduction: {phi_a_st: 0.12897301715809026, dphi_a_st: -0.08020091105283139, phi_roll: 0.054262271026847504, phi_yaw: -0.11448888280198484, phi_add: 0.1817988605053187, dphi_roll: 0.23114885607551972, dphi_yaw: 0.05935643501513891, dphi_add: -0.1342160066312949, bias: 0.16183219508384003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.840003529450755, inter_leg: 0.9434670499081319, stance_knee: 0.9919545220059889, swing_knee: 0.8197113229088215, stance_ankle: 1.0590177721192353, swing_ankle: 1.0185867776590063, hip_adduction: 0.8914096855825672}
    pd_gains:
      upper_body: {kp: 36.93947310900313, kd: 1.0789795109961535}
      inter_leg: {kp: 28.110674202950154, kd: 0.253045682735148}
      stance_knee: {kp: 39.581140832283864, kd: 1.2567475318387005}
      swing_knee: {kp: 2.7606293580902266, kd: 0.07695788466007367}
      stance_ankle: {kp: 34.50643259024289, kd: 0.3850343718321395}
      swing_ankle: {kp: 6.807962614083307, kd: 0.4016633107964093}
      hip_adduction: {kp: 15.40737974971968, kd: 1.0311198323217359}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061473085371345805, phi_a_st: -0.41042234888995177, dphi_b: -0.04818602237250632, dphi_k_st: 0.06300863163843225, dphi_k_sw: -0.009258656558275846, dphi_a_st: 0.08129444550101216, bias: -0.5094604934341763}
      inter_leg: {phi_t_st: 0.030003420200949604, phi_il: 0.03957877388873888, phi_k_st: 0.027621671437773512, phi_k_sw: -0.1369656433994773, phi_a_st: 0.15578488310317412, dphi_il: -0.2717126101692808, bias: 0.5283670362686976}
      stance_knee: {phi_k_st: -0.10128686901120955, dphi_k_st: 0.21501174541915144, bias: 0.06768702811635678}
      swing_knee: {phi_k_sw: 0.16194245516976305, dphi_k_sw: 0.048790316127225904, bias: -0.16851898207859606}
      stance_ankle: {phi_b: -0.08579758262052718, phi_k_st: -0.002164795810276658, phi_a_st: 0.19267563708206348, phi_a_sw: 0.14976639880513654, dphi_t_st: -0.008252450640278686, dphi_il: -0.03632807574920697, dphi_k_st: -0.042024190573187514, dphi_a_st: 0.026418533257992427, dphi_a_sw: 0.019370871457091113, bias: -0.5475169538091254}
      swing_ankle: {phi_a_sw: 0.05915094671601807, dphi_a_sw: -0.11005643999733633, bias: 0.07323159733757598}
      hip_adduction: {phi_a_st: 0.17085882139494835, dphi_a_st: -0.040349231051477814, phi_roll: 0.05692720006687893, phi_yaw: -0.09555169994244689, phi_add: 0.18121733060388953, dphi_roll: 0.2358466285346163, dphi_yaw: 0.073967727147059, dphi_add: -0.12582992997729242, bias: 0.20288717807497839}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8761158260664402, inter_leg: 0.9410547128658906, stance_knee: 0.9831649092583843, swing_knee: 0.8100743374135329, stance_ankle: 1.0857541491550171, swing_ankle: 1.0029218835924654, hip_adduction: 0.8295316133649091}
    pd_gains:
      upper_body: {kp: 36.916881156183386, kd: 1.0362444891887306}
      inter_leg: {kp: 28.098559216845448, kd: 0.247945736084919}
      stance_knee: {kp: 39.52931358813925, kd: 1.2534913618430423}
      swing_knee: {kp: 2.792289061543166, kd: 0.058502097618976075}
      stance_ankle: {kp: 34.47966490513817, kd: 0.40973456008365977}
      swing_ankle: {kp: 6.811985475414359, kd: 0.39294001775627363}
      hip_adduction: {kp: 15.423034481213243, kd: 1.0257686390060583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0447393996862661, phi_a_st: -0.3972787724624461, dphi_b: -0.049332857461188914, dphi_k_st: 0.12630148807903907, dphi_k_sw: -0.005447965370340695, dphi_a_st: 0.08864063381361659, bias: -0.48910324444723074}
      inter_leg: {phi_t_st: 0.014564074540355285, phi_il: 0.07091134356746771, phi_k_st: 0.009532930493626026, phi_k_sw: -0.1288496512453744, phi_a_st: 0.1402314578489426, dphi_il: -0.2547242464488243, bias: 0.5367437443028996}
      stance_knee: {phi_k_st: -0.08971619085981032, dphi_k_st: 0.2500382520052549, bias: 0.06891555956692319}
      swing_knee: {phi_k_sw: 0.12891772949442012, dphi_k_sw: 0.018628014042412055, bias: -0.13664446309546074}
      stance_ankle: {phi_b: -0.06917351192042123, phi_k_st: 0.002986170068089956, phi_a_st: 0.1533351837603877, phi_a_sw: 0.15472069101360655, dphi_t_st: 0.020275229924454446, dphi_il: -0.002361637997011709, dphi_k_st: -0.1236531811056812, dphi_a_st: 0.009321009412067288, dphi_a_sw: 0.029894041647298867, bias: -0.573850433141901}
      swing_ankle: {phi_a_sw: 0.02732016869944944, dphi_a_sw: -0.1329079485874482, bias: 0.06743409669816129}
      hip_adduction: {phi_a_st: 0.17019535226575003, dphi_a_st: -0.0496895373140699, phi_roll: 0.0685870410154688, phi_yaw: -0.07629728124423807, phi_add: 0.16484198143846218, dphi_roll: 0.21790859227105627, dphi_yaw: 0.0778350853322521, dphi_add: -0.11834907257835742, bias: 0.1434627746583625}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9023655690821387, inter_leg: 0.978215891961242, stance_knee: 0.9939741415234411, swing_knee: 0.8260572318360349, stance_ankle: 1.0909711461708416, swing_ankle: 0.9999229283497086, hip_adduction: 0.8213217045251727}
    pd_gains:
      upper_body: {kp: 36.928687073390705, kd: 1.0706347282268427}
      inter_leg: {kp: 28.102947579372515, kd: 0.3189234320394569}
      stance_knee: {kp: 39.588168828287195, kd: 1.279642179340955}
      swing_knee: {kp: 2.797543891713287, kd: 0.0700534597159527}
      stance_ankle: {kp: 34.49723896769368, kd: 0.3677362454076915}
      swing_ankle: {kp: 6.851644434558001, kd: 0.3511460033195154}
      hip_adduction: {kp: 15.421778357806787, kd: 1.0244411829929099}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053409707222053515, phi_a_st: -0.44452779804423065, dphi_b: -0.00990400986170649, dphi_k_st: 0.040940989973697335, dphi_k_sw: 0.01475258616486362, dphi_a_st: 0.0958385759181167, bias: -0.4933153404949079}
      inter_leg: {phi_t_st: 0.02268376344897755, phi_il: 0.07112250317780741, phi_k_st: 0.004725286941883568, phi_k_sw: -0.1794207716870413, phi_a_st: 0.1394196531988404, dphi_il: -0.22534695565502227, bias: 0.5254868199456719}
      stance_knee: {phi_k_st: -0.06576538892751435, dphi_k_st: 0.22946577671195426, bias: 0.05651897563590379}
      swing_knee: {phi_k_sw: 0.13631686093513437, dphi_k_sw: 0.05905559217400022, bias: -0.14208550348213322}
      stance_ankle: {phi_b: -0.08440756250677488, phi_k_st: -0.00618625544559506, phi_a_st: 0.1269543856330296, phi_a_sw: 0.11465397950470758, dphi_t_st: -0.0009679532101447711, dphi_il: 0.008635755648220044, dphi_k_st: -0.05030102826570596, dphi_a_st: 0.002752989414513112, dphi_a_sw: 0.010607999141010849, bias: -0.5680855283223655}
      swing_ankle: {phi_a_sw: 0.012896023703978963, dphi_a_sw: -0.13779499971131606, bias: 0.06587307380184529}
      hip_adduction: {phi_a_st: 0.16084180312507276, dphi_a_st: -0.05096219681581396, phi_roll: 0.06031466284349607, phi_yaw: -0.10638640180513699, phi_add: 0.1714800513729608, dphi_roll: 0.22314308236980201, dphi_yaw: 0.0668419814685311, dphi_add: -0.14861358951146303, bias: 0.15482093205022537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886558809512963, inter_leg: 0.9604956839493529, stance_knee: 1.0016604158563878, swing_knee: 0.8167235237902318, stance_ankle: 1.0850176428503733, swing_ankle: 1.0210040109093255, hip_adduction: 0.9126132143582967}
    pd_gains:
      upper_body: {kp: 36.88848612575107, kd: 1.1081360881849274}
      inter_leg: {kp: 28.11020029071306, kd: 0.28665378061809504}
      stance_knee: {kp: 39.574027401727506, kd: 1.302065589521126}
      swing_knee: {kp: 2.819499968027966, kd: 0.06237775160494714}
      stance_ankle: {kp: 34.451717626465474, kd: 0.40184684950512417}
      swing_ankle: {kp: 6.841085321356159, kd: 0.3753115903571912}
      hip_adduction: {kp: 15.397469291284722, kd: 1.0445578557036148}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053497844685222645, phi_a_st: -0.44474932324206373, dphi_b: -0.03882871049823579, dphi_k_st: 0.1287164680338441, dphi_k_sw: -0.008311305310653131, dphi_a_st: 0.07729853697907428, bias: -0.5158498936285985}
      inter_leg: {phi_t_st: 0.029876947466551895, phi_il: 0.06014693018800971, phi_k_st: 0.021525854831645836, phi_k_sw: -0.16669279943271836, phi_a_st: 0.13602923650755755, dphi_il: -0.2736220097942026, bias: 0.5210164451207072}
      stance_knee: {phi_k_st: -0.06389987984054522, dphi_k_st: 0.22714106804724551, bias: 0.08204911262198651}
      swing_knee: {phi_k_sw: 0.15401540879306924, dphi_k_sw: 0.05749491484802934, bias: -0.17086117095881656}
      stance_ankle: {phi_b: -0.07680426558958596, phi_k_st: -0.014515985329679999, phi_a_st: 0.15327860778021718, phi_a_sw: 0.10129689050344752, dphi_t_st: -0.004183910183851416, dphi_il: -0.027625728594494622, dphi_k_st: -0.0478308413963817, dphi_a_st: 0.017128015216313183, dphi_a_sw: 0.014223031270649708, bias: -0.5923623983399319}
      swing_ankle: {phi_a_sw: 0.09972693511966911, dphi_a_sw: -0.11988640642611449, bias: 0.06614288314015228}
      hip_adduction: {phi_a_st: 0.16346054737215485, dphi_a_st: -0.06123312774469403, phi_roll: 0.05061351382186995, phi_yaw: -0.10530131978574934, phi_add: 0.18717521047926713, dphi_roll: 0.22731489027929125, dphi_yaw: 0.03583782651867168, dphi_add: -0.1363889445669567, bias: 0.17816277276080833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8840608554122594, inter_leg: 0.9755415599374044, stance_knee: 0.9917684686419521, swing_knee: 0.8230117469459193, stance_ankle: 1.0860210729558326, swing_ankle: 1.019226795318143, hip_adduction: 0.8095399496970842}
    pd_gains:
      upper_body: {kp: 36.88377126122287, kd: 1.1279534872226775}
      inter_leg: {kp: 28.113852809976702, kd: 0.3108946587421379}
      stance_knee: {kp: 39.59026884075249, kd: 1.3162156445921793}
      swing_knee: {kp: 2.804568757108432, kd: 0.07325371022860071}
      stance_ankle: {kp: 34.48933980655831, kd: 0.4214755798262039}
      swing_ankle: {kp: 6.820499694813584, kd: 0.36462640033112703}
      hip_adduction: {kp: 15.409735107614496, kd: 1.0472736376399832}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06460906791800294, phi_a_st: -0.43076666757668414, dphi_b: -0.029563786567829507, dphi_k_st: 0.12249535032754441, dphi_k_sw: 0.012062101315379482, dphi_a_st: 0.08931781102603277, bias: -0.5030257211984753}
      inter_leg: {phi_t_st: 0.017046195215834732, phi_il: 0.04425082230357879, phi_k_st: 0.027010736393490126, phi_k_sw: -0.15062747048046185, phi_a_st: 0.14423128306740837, dphi_il: -0.27962038755571095, bias: 0.5194234209278361}
      stance_knee: {phi_k_st: -0.08585817630454687, dphi_k_st: 0.23713620718463946, bias: 0.08319489405453535}
      swing_knee: {phi_k_sw: 0.15882542485342196, dphi_k_sw: 0.0404121379108448, bias: -0.14671244812367665}
      stance_ankle: {phi_b: -0.06196794762258761, phi_k_st: -0.01693942229849122, phi_a_st: 0.16878430775489317, phi_a_sw: 0.1184630878627605, dphi_t_st: 0.025668104115350452, dphi_il: -0.012713721878476499, dphi_k_st: -0.0539568399836821, dphi_a_st: 0.005216712649709412, dphi_a_sw: 0.006548572653474906, bias: -0.5541155927341594}
      swing_ankle: {phi_a_sw: 0.06037771032929487, dphi_a_sw: -0.12945729729400957, bias: 0.10155595727748848}
      hip_adduction: {phi_a_st: 0.18177583115196344, dphi_a_st: -0.06080186767614672, phi_roll: 0.04102823931751358, phi_yaw: -0.11306668942216154, phi_add: 0.17969960177180136, dphi_roll: 0.21439713357079693, dphi_yaw: 0.06288656106817332, dphi_add: -0.13875905603346694, bias: 0.21078349627262521}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8739118763315622, inter_leg: 0.9515365180446937, stance_knee: 0.9691156243727463, swing_knee: 0.8201645140766773, stance_ankle: 1.089077130869615, swing_ankle: 1.0213139087119167, hip_adduction: 0.8331097069384482}
    pd_gains:
      upper_body: {kp: 36.89196143184693, kd: 1.131010783996405}
      inter_leg: {kp: 28.107298357154278, kd: 0.2649053151950356}
      stance_knee: {kp: 39.56330673990135, kd: 1.2960711967636023}
      swing_knee: {kp: 2.796045864937443, kd: 0.06475177673663027}
      stance_ankle: {kp: 34.4833290920272, kd: 0.37724249013152994}
      swing_ankle: {kp: 6.876771684209938, kd: 0.38143047918466366}
      hip_adduction: {kp: 15.382957040075484, kd: 1.0480501723227678}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05836493244927725, phi_a_st: -0.39178247192941545, dphi_b: -0.007524832410853834, dphi_k_st: 0.08461931190763769, dphi_k_sw: 0.001204041584752207, dphi_a_st: 0.07411546897400641, bias: -0.5182247674397008}
      inter_leg: {phi_t_st: 0.03683083959716912, phi_il: 0.0758628318500545, phi_k_st: 0.012638773495746493, phi_k_sw: -0.13068333110242447, phi_a_st: 0.13404024383091862, dphi_il: -0.256896283854491, bias: 0.5369311256958974}
      stance_knee: {phi_k_st: -0.0809487839166099, dphi_k_st: 0.23578024440428508, bias: 0.06929161658323182}
      swing_knee: {phi_k_sw: 0.14794321603945107, dphi_k_sw: 0.06334925404382133, bias: -0.13351330098631337}
      stance_ankle: {phi_b: -0.06670983755352725, phi_k_st: -0.0028334017771499045, phi_a_st: 0.1211892750538022, phi_a_sw: 0.12587312980905332, dphi_t_st: 0.000883536335917345, dphi_il: -0.036960544679402345, dphi_k_st: -0.050778631830835266, dphi_a_st: 0.008847327004873793, dphi_a_sw: 0.01344964623373102, bias: -0.5668236674886592}
      swing_ankle: {phi_a_sw: 0.09762807580706864, dphi_a_sw: -0.11612994490893794, bias: 0.06392327338677214}
      hip_adduction: {phi_a_st: 0.164726255475837, dphi_a_st: -0.06415394885637572, phi_roll: 0.05171327456840564, phi_yaw: -0.11072452573177868, phi_add: 0.17981904643260455, dphi_roll: 0.21731068686788596, dphi_yaw: 0.07025668024484115, dphi_add: -0.1340892549326572, bias: 0.16442281544084597}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8577574127604194, inter_leg: 0.9892540934716205, stance_knee: 1.0016398564079905, swing_knee: 0.8154333533292268, stance_ankle: 1.0981527424990374, swing_ankle: 1.033470698548873, hip_adduction: 0.8872919880886976}
    pd_gains:
      upper_body: {kp: 36.91569983576124, kd: 1.0731490966405177}
      inter_leg: {kp: 28.115682658376418, kd: 0.300623418288636}
      stance_knee: {kp: 39.59716687550681, kd: 1.2642398561296406}
      swing_knee: {kp: 2.7980724330854994, kd: 0.05409985564635954}
      stance_ankle: {kp: 34.48721401511573, kd: 0.38704340850380786}
      swing_ankle: {kp: 6.8592505590835895, kd: 0.35866482918375914}
      hip_adduction: {kp: 15.422233455682797, kd: 1.0326957658998714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042085466925749715, phi_a_st: -0.41500010225225076, dphi_b: -0.05200455287443854, dphi_k_st: 0.04714365752797134, dphi_k_sw: 0.0007650011410405817, dphi_a_st: 0.08212429920410468, bias: -0.5112040028323945}
      inter_leg: {phi_t_st: 0.019606530940908445, phi_il: 0.06312675635710947, phi_k_st: 0.017594270141513258, phi_k_sw: -0.13671915519575714, phi_a_st: 0.13828130351863344, dphi_il: -0.2643685953797024, bias: 0.5459182828839152}
      stance_knee: {phi_k_st: -0.09187430499829972, dphi_k_st: 0.203091559972882, bias: 0.07933796058354406}
      swing_knee: {phi_k_sw: 0.17267269046717315, dphi_k_sw: 0.04145727181229991, bias: -0.1727487988582867}
      stance_ankle: {phi_b: -0.06858673240180871, phi_k_st: -0.01669542560670977, phi_a_st: 0.19691160884094536, phi_a_sw: 0.16036713233021715, dphi_t_st: -0.002711741862467693, dphi_il: -0.026493703648409948, dphi_k_st: -0.05929039112555122, dphi_a_st: 0.003260451060588828, dphi_a_sw: 0.012130008506736721, bias: -0.5631467726765897}
      swing_ankle: {phi_a_sw: 0.045029380469812724, dphi_a_sw: -0.1406526665532504, bias: 0.07918666366677792}
      hip_adduction: {phi_a_st: 0.16757488019168978, dphi_a_st: -0.062140972225933275, phi_roll: 0.07034846863406348, phi_yaw: -0.10330675956807635, phi_add: 0.16599280272262956, dphi_roll: 0.188005654718842, dphi_yaw: 0.0676876765109649, dphi_add: -0.1395363454621664, bias: 0.16532278059134262}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8584736586767793, inter_leg: 0.9412467126352777, stance_knee: 1.0226158199216207, swing_knee: 0.8272245437886279, stance_ankle: 1.0826593231800334, swing_ankle: 1.0333326683633304, hip_adduction: 0.9153586230897267}
    pd_gains:
      upper_body: {kp: 36.88650467231949, kd: 1.125616036535472}
      inter_leg: {kp: 28.123963381690086, kd: 0.29512161514958474}
      stance_knee: {kp: 39.58132506820859, kd: 1.3051392889148523}
      swing_knee: {kp: 2.801143192562971, kd: 0.06641836266454595}
      stance_ankle: {kp: 34.53374427356453, kd: 0.3707701865206922}
      swing_ankle: {kp: 6.848509310236376, kd: 0.3480721206356849}
      hip_adduction: {kp: 15.401369624348627, kd: 1.0467690178352347}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05377401654365533, phi_a_st: -0.4132841430541265, dphi_b: -0.06470627156368618, dphi_k_st: 0.05489446290497222, dphi_k_sw: 0.005437809319311508, dphi_a_st: 0.08414973023193392, bias: -0.5090766276747533}
      inter_leg: {phi_t_st: 0.040331828625275366, phi_il: 0.053310558485123345, phi_k_st: 0.03288608988335845, phi_k_sw: -0.12430023656993154, phi_a_st: 0.13388716043468138, dphi_il: -0.2596734849268516, bias: 0.5136293277091825}
      stance_knee: {phi_k_st: -0.09408945084716883, dphi_k_st: 0.24789617766800692, bias: 0.08399371954291793}
      swing_knee: {phi_k_sw: 0.17040239214773584, dphi_k_sw: 0.06128127456540709, bias: -0.18572644069856906}
      stance_ankle: {phi_b: -0.06128283005680957, phi_k_st: -0.013704952220390653, phi_a_st: 0.15728216348503532, phi_a_sw: 0.10432061129200808, dphi_t_st: -0.004880484313268816, dphi_il: -0.015505875981986881, dphi_k_st: -0.04869428640198271, dphi_a_st: 0.017166400138711853, dphi_a_sw: 0.013534514582741863, bias: -0.5671955673938148}
      swing_ankle: {phi_a_sw: 0.08728431966919112, dphi_a_sw: -0.12880255047831962, bias: 0.07299049621730067}
      hip_adduction: {phi_a_st: 0.1597380361486363, dphi_a_st: -0.06225686758306604, phi_roll: 0.06977961180742424, phi_yaw: -0.12061634504651654, phi_add: 0.18708196581185085, dphi_roll: 0.2552120513255007, dphi_yaw: 0.06362631637788484, dphi_add: -0.1389200670398954, bias: 0.17651583946231444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8926749056819867, inter_leg: 0.947152611439492, stance_knee: 0.9970204277581725, swing_knee: 0.8164633091949125, stance_ankle: 1.0721093755032283, swing_ankle: 1.0186955462080234, hip_adduction: 0.8997059809504963}
    pd_gains:
      upper_body: {kp: 36.88599137318893, kd: 1.1256747576924513}
      inter_leg: {kp: 28.097592732980363, kd: 0.26857768230986584}
      stance_knee: {kp: 39.57103999892843, kd: 1.2819472486467516}
      swing_knee: {kp: 2.7988456009237797, kd: 0.06972813065848056}
      stance_ankle: {kp: 34.488356879433205, kd: 0.39044476773350667}
      swing_ankle: {kp: 6.860082571503746, kd: 0.34338378451393725}
      hip_adduction: {kp: 15.411771252510455, kd: 1.0546695576682334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061513740206016146, phi_a_st: -0.43761944131298136, dphi_b: -0.07330027613560376, dphi_k_st: 0.08029396829297986, dphi_k_sw: -0.0001968849340133966, dphi_a_st: 0.07840440274493693, bias: -0.5123236815615014}
      inter_leg: {phi_t_st: 0.031317964688969246, phi_il: 0.07438171364073438, phi_k_st: 0.015869533622215243, phi_k_sw: -0.12742037608933401, phi_a_st: 0.1291812930614161, dphi_il: -0.2629582123756866, bias: 0.5321705040848436}
      stance_knee: {phi_k_st: -0.0936145849953968, dphi_k_st: 0.24460773395776192, bias: 0.07679665011820486}
      swing_knee: {phi_k_sw: 0.16208894980771218, dphi_k_sw: 0.05490633394368692, bias: -0.1818127710191109}
      stance_ankle: {phi_b: -0.07356962502530065, phi_k_st: 0.0012435119097598687, phi_a_st: 0.1630331994236284, phi_a_sw: 0.10020307146269772, dphi_t_st: -0.004543941888694617, dphi_il: -0.010222285692128035, dphi_k_st: -0.11397359140216354, dphi_a_st: 0.011937227983707232, dphi_a_sw: 0.015565641813429202, bias: -0.595350552405226}
      swing_ankle: {phi_a_sw: 0.09637152763088656, dphi_a_sw: -0.12087057808353702, bias: 0.058859501995305596}
      hip_adduction: {phi_a_st: 0.15653946627829007, dphi_a_st: -0.06829354144240295, phi_roll: 0.05449195556421113, phi_yaw: -0.09401618817191658, phi_add: 0.1803072087293201, dphi_roll: 0.20950235848945697, dphi_yaw: 0.06994312179806986, dphi_add: -0.13386280307590684, bias: 0.15531574210838836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8827507645142757, inter_leg: 0.9572277242630691, stance_knee: 0.9930181925091358, swing_knee: 0.8199220835291484, stance_ankle: 1.0775689889885232, swing_ankle: 1.0196306507063047, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.9108789341961, kd: 1.1333672813397633}
      inter_leg: {kp: 28.10225599327649, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57791504546822, kd: 1.2633967749424537}
      swing_knee: {kp: 2.794856986526873, kd: 0.07186189888655097}
      stance_ankle: {kp: 34.476950190931426, kd: 0.404914388151736}
      swing_ankle: {kp: 6.8693279376003415, kd: 0.3509889660077943}
      hip_adduction: {kp: 15.413168373513301, kd: 1.0459983490690805}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.439097915797797, dphi_b: -0.027005122616408053, dphi_k_st: 0.09282783972636494, dphi_k_sw: -0.01211800744550224, dphi_a_st: 0.07901781402051802, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.034970035064208746, phi_il: 0.06298384701602888, phi_k_st: 0.028328774072248417, phi_k_sw: -0.15237607619583501, phi_a_st: 0.1321293188939208, dphi_il: -0.2574519988108733, bias: 0.5222459943126843}
      stance_knee: {phi_k_st: -0.1064128955235079, dphi_k_st: 0.24529482578653647, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.057375063214423906, bias: -0.1823779259765263}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.007016692832865892, phi_a_st: 0.1496227457016201, phi_a_sw: 0.10635048970941603, dphi_t_st: 0.0018129616532095577, dphi_il: 0.001212456135409103, dphi_k_st: -0.10885299758787444, dphi_a_st: -0.01886921249763917, dphi_a_sw: 0.002825150131859206, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.09940801410959278, dphi_a_sw: -0.1283187403062643, bias: 0.06921325139826509}
      hip_adduction: {phi_a_st: 0.16626202742013688, dphi_a_st: -0.059784221860808236, phi_roll: 0.05607993085298137, phi_yaw: -0.10949994785124872, phi_add: 0.1838334508330661, dphi_roll: 0.21639831363070425, dphi_yaw: 0.06927471217217734, dphi_add: -0.13502136455516753, bias: 0.16485709449891484}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8605159811313879, inter_leg: 0.9799192174505315, stance_knee: 1.0167299421556317, swing_knee: 0.812875108274813, stance_ankle: 1.080497155471594, swing_ankle: 1.0270029983021978, hip_adduction: 0.8077127174934033}
    pd_gains:
      upper_body: {kp: 36.88932733210497, kd: 1.1316485984483589}
      inter_leg: {kp: 28.11483701634508, kd: 0.3148352480115438}
      stance_knee: {kp: 39.5828047018307, kd: 1.300508972770566}
      swing_knee: {kp: 2.800572256232036, kd: 0.07404272326880451}
      stance_ankle: {kp: 34.488539608456044, kd: 0.4069423434725923}
      swing_ankle: {kp: 6.850564675726195, kd: 0.37511736144692476}
      hip_adduction: {kp: 15.416886998050988, kd: 1.040919197373852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05431761729536, phi_a_st: -0.4116555166554586, dphi_b: -0.03259589496569933, dphi_k_st: 0.12794853791546495, dphi_k_sw: 0.0020702656860876476, dphi_a_st: 0.08896900228879562, bias: -0.514887341806119}
      inter_leg: {phi_t_st: 0.023795778662446924, phi_il: 0.06707708778780626, phi_k_st: 0.041216695993461255, phi_k_sw: -0.1292258400892439, phi_a_st: 0.1379432310568791, dphi_il: -0.27651259530991845, bias: 0.5202738899278028}
      stance_knee: {phi_k_st: -0.10063494609807597, dphi_k_st: 0.22290993654879987, bias: 0.07360292276870936}
      swing_knee: {phi_k_sw: 0.1427989059117543, dphi_k_sw: 0.038690845156511285, bias: -0.18778726368988663}
      stance_ankle: {phi_b: -0.0642309785020546, phi_k_st: -0.005451148861981762, phi_a_st: 0.15473637447480468, phi_a_sw: 0.12138480069887232, dphi_t_st: -0.003247263406563887, dphi_il: -0.018861522162697614, dphi_k_st: -0.05243676167797029, dphi_a_st: 0.0071744867107392495, dphi_a_sw: 0.012608358042936082, bias: -0.5843805500245083}
      swing_ankle: {phi_a_sw: 0.025726890661188294, dphi_a_sw: -0.11987280078898185, bias: 0.10131258855225198}
      hip_adduction: {phi_a_st: 0.1832066511962597, dphi_a_st: -0.05862078802575567, phi_roll: 0.06916415956787272, phi_yaw: -0.11338142802736886, phi_add: 0.18453007216099898, dphi_roll: 0.2469344359446373, dphi_yaw: 0.06843497213847097, dphi_add: -0.12225762095897838, bias: 0.22032230225293042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9754726631922891, stance_knee: 0.9930181925091358, swing_knee: 0.8246740309802283, stance_ankle: 1.079527945692039, swing_ankle: 1.0196306507063047, hip_adduction: 0.8982310049298589}
    pd_gains:
      upper_body: {kp: 36.93604898297556, kd: 1.1333672813397633}
      inter_leg: {kp: 28.117814946414793, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57791504546822, kd: 1.25109488730478}
      swing_knee: {kp: 2.794856986526873, kd: 0.06934832063581509}
      stance_ankle: {kp: 34.49106687470023, kd: 0.386219967980769}
      swing_ankle: {kp: 6.861614613065896, kd: 0.3949034673417034}
      hip_adduction: {kp: 15.406451046891405, kd: 1.0409938240863736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06166914901865135, phi_a_st: -0.4144425191175995, dphi_b: -0.027005122616408053, dphi_k_st: 0.060011088233365206, dphi_k_sw: -0.003672490344885573, dphi_a_st: 0.08164141897513136, bias: -0.5157714347639879}
      inter_leg: {phi_t_st: 0.03499766980425922, phi_il: 0.03997186489266733, phi_k_st: 0.031349644497130055, phi_k_sw: -0.15237607619583501, phi_a_st: 0.15203747464441975, dphi_il: -0.2747590798587255, bias: 0.5346571002762969}
      stance_knee: {phi_k_st: -0.07644008036061198, dphi_k_st: 0.21212670556700422, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.16581636250422513, dphi_k_sw: 0.036993145557613565, bias: -0.17076700160913696}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.004964107608819079, phi_a_st: 0.19698752822147758, phi_a_sw: 0.15659723850102625, dphi_t_st: -0.002671323676506175, dphi_il: 0.004665659420206839, dphi_k_st: -0.04674659741932496, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.014805082831093934, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.05505122833442485, dphi_a_sw: -0.10508503177853096, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.17076896341092415, dphi_a_st: -0.056190240222278295, phi_roll: 0.05607993085298137, phi_yaw: -0.10949994785124872, phi_add: 0.1838334508330661, dphi_roll: 0.2331968213176639, dphi_yaw: 0.07715511113989502, dphi_add: -0.12165424670516767, bias: 0.199630076129452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8881739830979195, inter_leg: 0.9844239145005259, stance_knee: 0.9894081046611957, swing_knee: 0.8203116834781284, stance_ankle: 1.0846039638777638, swing_ankle: 1.0008095021762777, hip_adduction: 0.8960062818830491}
    pd_gains:
      upper_body: {kp: 36.90547666238432, kd: 1.1306708845008027}
      inter_leg: {kp: 28.108580520564857, kd: 0.26143878255155006}
      stance_knee: {kp: 39.535991248529534, kd: 1.2671272632627912}
      swing_knee: {kp: 2.7942750426633856, kd: 0.07132297281660635}
      stance_ankle: {kp: 34.47609601310347, kd: 0.3712544561118495}
      swing_ankle: {kp: 6.875082249515791, kd: 0.34597872300783256}
      hip_adduction: {kp: 15.414233134721522, kd: 1.0464462300206523}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06665242505760939, phi_a_st: -0.4581906311592795, dphi_b: -0.061849090401408686, dphi_k_st: 0.030510955527318626, dphi_k_sw: 0.004444857920385393, dphi_a_st: 0.08848406513292396, bias: -0.515380972075853}
      inter_leg: {phi_t_st: 0.027731217356221416, phi_il: 0.04235421090115716, phi_k_st: 0.047313244244141094, phi_k_sw: -0.18985335362347616, phi_a_st: 0.15116594611870052, dphi_il: -0.24583206733834714, bias: 0.5348704628293185}
      stance_knee: {phi_k_st: -0.1127952483300546, dphi_k_st: 0.2558843356843926, bias: 0.06237407036760082}
      swing_knee: {phi_k_sw: 0.13911997297412848, dphi_k_sw: 0.037391286872783036, bias: -0.18391196200452029}
      stance_ankle: {phi_b: -0.07675875570377831, phi_k_st: -0.009239989514794569, phi_a_st: 0.13545455259118475, phi_a_sw: 0.11299052521112887, dphi_t_st: -0.004411861172665446, dphi_il: 0.0015412708705306298, dphi_k_st: -0.0456141519441689, dphi_a_st: 6.825594161643037e-05, dphi_a_sw: 0.012137278551824358, bias: -0.5879865416034327}
      swing_ankle: {phi_a_sw: 0.09438395622907035, dphi_a_sw: -0.13768923955089904, bias: 0.07400085900669258}
      hip_adduction: {phi_a_st: 0.16925059554295574, dphi_a_st: -0.06039122275089848, phi_roll: 0.05559871345421656, phi_yaw: -0.09695086509676652, phi_add: 0.15171433403564394, dphi_roll: 0.2098389761084255, dphi_yaw: 0.06372802327222907, dphi_add: -0.15446457127091268, bias: 0.16899915341821614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.87509123514144, inter_leg: 0.9559978884758303, stance_knee: 0.9889343039917778, swing_knee: 0.8227267283421004, stance_ankle: 1.088300386446991, swing_ankle: 1.0258658844309316, hip_adduction: 0.8763505186365464}
    pd_gains:
      upper_body: {kp: 36.93855539096143, kd: 1.0245512885456465}
      inter_leg: {kp: 28.09469972059653, kd: 0.29491753780032803}
      stance_knee: {kp: 39.582012132220655, kd: 1.2984936009027197}
      swing_knee: {kp: 2.769933164997939, kd: 0.049505174400968334}
      stance_ankle: {kp: 34.48158112892951, kd: 0.39429123674409705}
      swing_ankle: {kp: 6.853720995252414, kd: 0.34830472248349514}
      hip_adduction: {kp: 15.410208240186419, kd: 1.043921184688786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05496896469587961, phi_a_st: -0.41913885825049413, dphi_b: -0.015199476871125293, dphi_k_st: 0.07276258093616056, dphi_k_sw: -0.007509746824494642, dphi_a_st: 0.10094098249733421, bias: -0.49581340477570424}
      inter_leg: {phi_t_st: 0.004011216277865197, phi_il: 0.02129786245000788, phi_k_st: 0.03582340269424236, phi_k_sw: -0.1865798604710073, phi_a_st: 0.15855990969099848, dphi_il: -0.23269491217887134, bias: 0.5240162003749739}
      stance_knee: {phi_k_st: -0.10080439426761044, dphi_k_st: 0.2251597697386401, bias: 0.0546110300080292}
      swing_knee: {phi_k_sw: 0.1334787947566169, dphi_k_sw: 0.06241507270162326, bias: -0.18449255811199552}
      stance_ankle: {phi_b: -0.06445920928568508, phi_k_st: -0.019794570880958796, phi_a_st: 0.15038119630477365, phi_a_sw: 0.107864184681562, dphi_t_st: -0.012553021656152156, dphi_il: -0.023899685024916555, dphi_k_st: -0.05753145348808453, dphi_a_st: -0.003226001122836877, dphi_a_sw: 0.0188429251871843, bias: -0.5785990563663193}
      swing_ankle: {phi_a_sw: 0.05711816009810245, dphi_a_sw: -0.12613330184121155, bias: 0.08973281724961397}
      hip_adduction: {phi_a_st: 0.13073845224319672, dphi_a_st: -0.0625275823179534, phi_roll: 0.06536425104411268, phi_yaw: -0.11856381312446908, phi_add: 0.18479310664560417, dphi_roll: 0.21480918059606935, dphi_yaw: 0.05945574974817261, dphi_add: -0.12597128240713104, bias: 0.17289201148319194}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8908755921632182, inter_leg: 0.9722917253839283, stance_knee: 0.9981612524429319, swing_knee: 0.8194725653461281, stance_ankle: 1.0844541293944048, swing_ankle: 1.0205332128164615, hip_adduction: 0.9097772728492813}
    pd_gains:
      upper_body: {kp: 36.91475744985859, kd: 1.110576900538009}
      inter_leg: {kp: 28.10305690515769, kd: 0.26522213863861216}
      stance_knee: {kp: 39.57397637347128, kd: 1.259756367326147}
      swing_knee: {kp: 2.8073959072938233, kd: 0.05762809588821456}
      stance_ankle: {kp: 34.492807871998004, kd: 0.4081855621665038}
      swing_ankle: {kp: 6.876030644888926, kd: 0.35669713327677616}
      hip_adduction: {kp: 15.401921284903366, kd: 1.0497480866555589}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05789735624298095, phi_a_st: -0.42261956407825607, dphi_b: -0.07014483566928152, dphi_k_st: 0.11058175953532323, dphi_k_sw: -0.014382799699094968, dphi_a_st: 0.07247632250840252, bias: -0.5187706444634379}
      inter_leg: {phi_t_st: 0.04121557537833129, phi_il: 0.07538610088238079, phi_k_st: 0.026782100078361952, phi_k_sw: -0.1550173348634346, phi_a_st: 0.13202780130399272, dphi_il: -0.2481231383064997, bias: 0.5459698731400116}
      stance_knee: {phi_k_st: -0.09312077640309524, dphi_k_st: 0.24382154556795108, bias: 0.08011054930937261}
      swing_knee: {phi_k_sw: 0.15395519900770854, dphi_k_sw: 0.039951036877355, bias: -0.18741003354667046}
      stance_ankle: {phi_b: -0.06873851554061904, phi_k_st: -0.005588633200275316, phi_a_st: 0.15080918877764848, phi_a_sw: 0.11481459955233538, dphi_t_st: 0.001403269131274258, dphi_il: -0.012922331659629265, dphi_k_st: -0.05871646805389199, dphi_a_st: 0.009370727974913952, dphi_a_sw: 0.020569103742766666, bias: -0.5907863812212897}
      swing_ankle: {phi_a_sw: 0.020172103665552624, dphi_a_sw: -0.11036246086256371, bias: 0.05599652568767907}
      hip_adduction: {phi_a_st: 0.15332188491169396, dphi_a_st: -0.051131159844783225, phi_roll: 0.06259490967963535, phi_yaw: -0.11993133392660632, phi_add: 0.18452302049869218, dphi_roll: 0.23295400380432058, dphi_yaw: 0.06914680117807429, dphi_add: -0.11939810312583364, bias: 0.17905027797152617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8563691516172708, inter_leg: 0.9736671354456767, stance_knee: 0.9863979268471234, swing_knee: 0.829476125173151, stance_ankle: 1.0856698138458893, swing_ankle: 1.0299839809262343, hip_adduction: 0.8359030684451104}
    pd_gains:
      upper_body: {kp: 36.923132473209805, kd: 1.0568176878807252}
      inter_leg: {kp: 28.120394914256675, kd: 0.29679892629449617}
      stance_knee: {kp: 39.55975988190491, kd: 1.3119114046289844}
      swing_knee: {kp: 2.780423998640933, kd: 0.07340965413569106}
      stance_ankle: {kp: 34.50220635836153, kd: 0.3936396139104723}
      swing_ankle: {kp: 6.868911164172029, kd: 0.36951327131826645}
      hip_adduction: {kp: 15.403985247831717, kd: 1.0476487894537228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05261469745510527, phi_a_st: -0.4329441958180826, dphi_b: -0.019989550995702127, dphi_k_st: 0.08210911962524588, dphi_k_sw: -0.016504769957705077, dphi_a_st: 0.07913230824542924, bias: -0.508102550086068}
      inter_leg: {phi_t_st: 0.03425166206078713, phi_il: 0.07636866534187729, phi_k_st: 0.04471535863680999, phi_k_sw: -0.14768357870893747, phi_a_st: 0.15043242648598118, dphi_il: -0.2617190996043846, bias: 0.5111575511467814}
      stance_knee: {phi_k_st: -0.08353601711048003, dphi_k_st: 0.2093320895762755, bias: 0.088806154797667}
      swing_knee: {phi_k_sw: 0.13617472325627164, dphi_k_sw: 0.019838515222553234, bias: -0.13317959897124493}
      stance_ankle: {phi_b: -0.07110670922349956, phi_k_st: -0.035141335226804286, phi_a_st: 0.12429744012244649, phi_a_sw: 0.1204010156541184, dphi_t_st: -0.02966738324618602, dphi_il: -0.010197739678817418, dphi_k_st: -0.06897954952819603, dphi_a_st: 0.012388605286156602, dphi_a_sw: 0.0015527753645300834, bias: -0.577396105913423}
      swing_ankle: {phi_a_sw: 0.0330087126381985, dphi_a_sw: -0.12103546063886547, bias: 0.06746740458276723}
      hip_adduction: {phi_a_st: 0.19846190551643028, dphi_a_st: -0.07820023320002602, phi_roll: 0.040341169396222655, phi_yaw: -0.10425385792717429, phi_add: 0.16877665323107605, dphi_roll: 0.23181048375937377, dphi_yaw: 0.06298089390875787, dphi_add: -0.13325953955298145, bias: 0.227317273075356}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8516778598852469, inter_leg: 0.9465056144665092, stance_knee: 0.9922489410343222, swing_knee: 0.852345384698266, stance_ankle: 1.0874764547433509, swing_ankle: 1.0140257494499438, hip_adduction: 0.8829992536933275}
    pd_gains:
      upper_body: {kp: 36.88308873911175, kd: 1.1084134774727796}
      inter_leg: {kp: 28.136039882979006, kd: 0.3126443958761354}
      stance_knee: {kp: 39.576239812537715, kd: 1.274162553681838}
      swing_knee: {kp: 2.777606659975977, kd: 0.07672006510626189}
      stance_ankle: {kp: 34.48965343116769, kd: 0.39111787715898005}
      swing_ankle: {kp: 6.844567357105043, kd: 0.3748585679158857}
      hip_adduction: {kp: 15.40930307545523, kd: 1.0575771280576154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061943863129801914, phi_a_st: -0.4171045065610325, dphi_b: -0.027755205295345073, dphi_k_st: 0.12058102012169344, dphi_k_sw: -0.00489334374213579, dphi_a_st: 0.09756725891031019, bias: -0.5133305575012032}
      inter_leg: {phi_t_st: 0.0005713605715742978, phi_il: 0.05087160481819524, phi_k_st: 0.038779499501016335, phi_k_sw: -0.14583006227983944, phi_a_st: 0.14518509017534503, dphi_il: -0.2771769015583983, bias: 0.5194812882191171}
      stance_knee: {phi_k_st: -0.07478496555501482, dphi_k_st: 0.23827340714869266, bias: 0.09415002397630567}
      swing_knee: {phi_k_sw: 0.14325483971549732, dphi_k_sw: 0.03480951642927085, bias: -0.18090060809936673}
      stance_ankle: {phi_b: -0.07179713582023368, phi_k_st: -0.006603433736331589, phi_a_st: 0.14777349070769036, phi_a_sw: 0.14924580238005367, dphi_t_st: -0.0027925780115683843, dphi_il: -0.025397293786338065, dphi_k_st: -0.05386679367284848, dphi_a_st: 0.00738275792488904, dphi_a_sw: 0.013137238602943824, bias: -0.5831203419862657}
      swing_ankle: {phi_a_sw: 0.04871359303887656, dphi_a_sw: -0.11995475316259371, bias: 0.1026048913932073}
      hip_adduction: {phi_a_st: 0.1536657700559682, dphi_a_st: -0.06268530743787451, phi_roll: 0.04651950215676721, phi_yaw: -0.11931016475654724, phi_add: 0.17485227927663816, dphi_roll: 0.2096219951018357, dphi_yaw: 0.0585788861735267, dphi_add: -0.12671855250698244, bias: 0.20890535167948124}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8381475736071777, inter_leg: 0.9481724215627448, stance_knee: 0.9963540822059792, swing_knee: 0.817184642635407, stance_ankle: 1.065257384606651, swing_ankle: 1.0158161839660613, hip_adduction: 0.8982310049298589}
    pd_gains:
      upper_body: {kp: 36.93604898297556, kd: 1.0840176714858911}
      inter_leg: {kp: 28.117814946414793, kd: 0.25458099823308256}
      stance_knee: {kp: 39.584603410581714, kd: 1.25109488730478}
      swing_knee: {kp: 2.759144803289458, kd: 0.06934832063581509}
      stance_ankle: {kp: 34.503406587671165, kd: 0.386219967980769}
      swing_ankle: {kp: 6.809587386068844, kd: 0.3949034673417034}
      hip_adduction: {kp: 15.406451046891405, kd: 1.0409938240863736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06166914901865135, phi_a_st: -0.4144425191175995, dphi_b: -0.047775052013984055, dphi_k_st: 0.060011088233365206, dphi_k_sw: -0.003672490344885573, dphi_a_st: 0.08164141897513136, bias: -0.5157714347639879}
      inter_leg: {phi_t_st: 0.03581002426618322, phi_il: 0.03997186489266733, phi_k_st: 0.031349644497130055, phi_k_sw: -0.13934020786982357, phi_a_st: 0.15203747464441975, dphi_il: -0.2747590798587255, bias: 0.5346571002762969}
      stance_knee: {phi_k_st: -0.10568678716216708, dphi_k_st: 0.21212670556700422, bias: 0.0698371108255022}
      swing_knee: {phi_k_sw: 0.16581636250422513, dphi_k_sw: 0.036993145557613565, bias: -0.17076700160913696}
      stance_ankle: {phi_b: -0.0822895493365822, phi_k_st: -0.004964107608819079, phi_a_st: 0.19698752822147758, phi_a_sw: 0.15659723850102625, dphi_t_st: -0.0022879203734073785, dphi_il: -0.025185550667422178, dphi_k_st: -0.04674659741932496, dphi_a_st: 0.026614747283017, dphi_a_sw: 0.014805082831093934, bias: -0.5532928466541877}
      swing_ankle: {phi_a_sw: 0.05505122833442485, dphi_a_sw: -0.10508503177853096, bias: 0.069110396342234}
      hip_adduction: {phi_a_st: 0.17076896341092415, dphi_a_st: -0.04326653289789861, phi_roll: 0.0566855106764996, phi_yaw: -0.09616031515912184, phi_add: 0.18600856786696496, dphi_roll: 0.2309502167626276, dphi_yaw: 0.07715511113989502, dphi_add: -0.13092908331045172, bias: 0.199630076129452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8222261347195984, inter_leg: 0.9562226590619867, stance_knee: 0.9824407439217501, swing_knee: 0.8402922355771757, stance_ankle: 1.0894686802160802, swing_ankle: 1.0380603103044652, hip_adduction: 0.8544920417044694}
    pd_gains:
      upper_body: {kp: 36.89942378348473, kd: 1.0999562984356122}
      inter_leg: {kp: 28.107320672754128, kd: 0.3164454658731312}
      stance_knee: {kp: 39.592970367867075, kd: 1.2967269445831104}
      swing_knee: {kp: 2.7609123974913707, kd: 0.06347691357514862}
      stance_ankle: {kp: 34.485927062868875, kd: 0.40925547479085383}
      swing_ankle: {kp: 6.8379915164247835, kd: 0.36885140584339865}
      hip_adduction: {kp: 15.42237882582231, kd: 1.0543627550697285}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060127935129091384, phi_a_st: -0.39177610925671796, dphi_b: -0.019484224953451496, dphi_k_st: 0.08286707875683952, dphi_k_sw: 0.0015889303437123686, dphi_a_st: 0.10148793511284912, bias: -0.4856219549093486}
      inter_leg: {phi_t_st: 0.04667467684124827, phi_il: 0.07026796010913591, phi_k_st: 0.04548526170583992, phi_k_sw: -0.15396612014096173, phi_a_st: 0.14443666055304474, dphi_il: -0.2297812794183839, bias: 0.5426881508245786}
      stance_knee: {phi_k_st: -0.07838254912737361, dphi_k_st: 0.2242588215624649, bias: 0.06798329803438133}
      swing_knee: {phi_k_sw: 0.14294672979087583, dphi_k_sw: 0.040720716366340316, bias: -0.18903956030869357}
      stance_ankle: {phi_b: -0.062487563737439134, phi_k_st: -0.01525327052304102, phi_a_st: 0.15040532122453856, phi_a_sw: 0.14647481015862562, dphi_t_st: 0.011372255636908775, dphi_il: -0.018316706698007147, dphi_k_st: -0.04404152159332921, dphi_a_st: -0.000717200713444948, dphi_a_sw: 0.003482863544449488, bias: -0.573244255274763}
      swing_ankle: {phi_a_sw: 0.013465802253569506, dphi_a_sw: -0.13325953340280444, bias: 0.060511118552041575}
      hip_adduction: {phi_a_st: 0.17279136566396422, dphi_a_st: -0.053880125025231894, phi_roll: 0.07245688815191834, phi_yaw: -0.10177022100997964, phi_add: 0.16316268542745252, dphi_roll: 0.21452979325636257, dphi_yaw: 0.04630035097748734, dphi_add: -0.1565974533178134, bias: 0.16497015720214692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8259713170397283, inter_leg: 0.9516137455903348, stance_knee: 0.9667582233908457, swing_knee: 0.8478356962209258, stance_ankle: 1.0626442939314178, swing_ankle: 0.9905136210345558, hip_adduction: 0.884118559675224}
    pd_gains:
      upper_body: {kp: 36.8987374150797, kd: 1.1118609951495253}
      inter_leg: {kp: 28.103596018961507, kd: 0.3140935415172399}
      stance_knee: {kp: 39.53413431388065, kd: 1.2823059289528165}
      swing_knee: {kp: 2.7963931243752946, kd: 0.057684530822351414}
      stance_ankle: {kp: 34.479841041258595, kd: 0.3961154959103288}
      swing_ankle: {kp: 6.820935438332378, kd: 0.36503799966668127}
      hip_adduction: {kp: 15.411710748592542, kd: 1.044710615352288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06057693705864336, phi_a_st: -0.4517713847679706, dphi_b: -0.030056069911407746, dphi_k_st: 0.07230980342800492, dphi_k_sw: 0.001199405122675801, dphi_a_st: 0.08739010352872222, bias: -0.4876695330629339}
      inter_leg: {phi_t_st: 0.05639973089204038, phi_il: 0.03678540554063078, phi_k_st: 0.037210271568881674, phi_k_sw: -0.18730617019086038, phi_a_st: 0.1319610874584991, dphi_il: -0.25536267344081776, bias: 0.534162361184339}
      stance_knee: {phi_k_st: -0.09797758349377138, dphi_k_st: 0.22714008367073646, bias: 0.07390177048559406}
      swing_knee: {phi_k_sw: 0.14043132152060325, dphi_k_sw: 0.05349148134423693, bias: -0.1367760256369227}
      stance_ankle: {phi_b: -0.06924337222101669, phi_k_st: -0.007425162218424021, phi_a_st: 0.15019675803492813, phi_a_sw: 0.13500979964641743, dphi_t_st: -0.014636023230175028, dphi_il: -0.018589240221650226, dphi_k_st: -0.14194168425212358, dphi_a_st: 0.005230422783762477, dphi_a_sw: 0.04168134113740269, bias: -0.5837985073863857}
      swing_ankle: {phi_a_sw: 0.05476605281549579, dphi_a_sw: -0.1272117533481557, bias: 0.09354520990850886}
      hip_adduction: {phi_a_st: 0.14184502281502534, dphi_a_st: -0.08112760587660804, phi_roll: 0.06118847046750067, phi_yaw: -0.10356117291451254, phi_add: 0.18516859776728006, dphi_roll: 0.23957525121352294, dphi_yaw: 0.045207366217351094, dphi_add: -0.14584508710400462, bias: 0.15891929199089272}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8803213883434475, inter_leg: 0.9646517673619617, stance_knee: 0.9969373694214521, swing_knee: 0.8190321869563344, stance_ankle: 1.0971354452033149, swing_ankle: 1.0191638874254776, hip_adduction: 0.893406075422091}
    pd_gains:
      upper_body: {kp: 36.9378381452015, kd: 1.0903642911360154}
      inter_leg: {kp: 28.12937361117573, kd: 0.31610529217154526}
      stance_knee: {kp: 39.57865725993391, kd: 1.304337200334619}
      swing_knee: {kp: 2.790624420218664, kd: 0.06736826052227136}
      stance_ankle: {kp: 34.47928198032848, kd: 0.4140912429626262}
      swing_ankle: {kp: 6.819806470615466, kd: 0.34456780623774624}
      hip_adduction: {kp: 15.424256031548314, kd: 1.046689834351688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057674027543271375, phi_a_st: -0.4107509463847793, dphi_b: -0.04523486770467482, dphi_k_st: 0.11355467014266855, dphi_k_sw: 0.0011441648343426154, dphi_a_st: 0.07906719032203623, bias: -0.49564764778246406}
      inter_leg: {phi_t_st: 0.030424192166918114, phi_il: 0.0645039023263055, phi_k_st: 0.023440856352542415, phi_k_sw: -0.15630899431316603, phi_a_st: 0.14455745236271078, dphi_il: -0.26899036598241244, bias: 0.549905062327171}
      stance_knee: {phi_k_st: -0.07650739329116987, dphi_k_st: 0.19895322636815344, bias: 0.07390459580388951}
      swing_knee: {phi_k_sw: 0.16446572023132208, dphi_k_sw: 0.038446618183952945, bias: -0.18945039867640878}
      stance_ankle: {phi_b: -0.07212642126586692, phi_k_st: -0.02134903186584138, phi_a_st: 0.18349753329741567, phi_a_sw: 0.14315786830094754, dphi_t_st: 0.0006437288548106746, dphi_il: -0.023573501939614258, dphi_k_st: -0.034630418674232916, dphi_a_st: 0.016449482580137488, dphi_a_sw: -0.0025023016924587698, bias: -0.5528469693434334}
      swing_ankle: {phi_a_sw: 0.0022316740664296113, dphi_a_sw: -0.10389316060672417, bias: 0.06257714673080886}
      hip_adduction: {phi_a_st: 0.1667255458085298, dphi_a_st: -0.04418199777090761, phi_roll: 0.05373139969310498, phi_yaw: -0.09482943692084936, phi_add: 0.16805614428972965, dphi_roll: 0.21586082028544437, dphi_yaw: 0.07547616962585552, dphi_add: -0.12334533747766473, bias: 0.19733380830131128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.90797791198708, inter_leg: 0.9410547128658906, stance_knee: 0.9831649092583843, swing_knee: 0.8263235320700353, stance_ankle: 1.0752675951998165, swing_ankle: 0.9937224182062584, hip_adduction: 0.9030808075616341}
    pd_gains:
      upper_body: {kp: 36.891732038590725, kd: 1.0362444891887306}
      inter_leg: {kp: 28.0965402059219, kd: 0.25348489610783453}
      stance_knee: {kp: 39.52659892180313, kd: 1.2534913618430423}
      swing_knee: {kp: 2.7638283364444183, kd: 0.053994583756567675}
      stance_ankle: {kp: 34.48663623747911, kd: 0.3617949886673755}
      swing_ankle: {kp: 6.81840163643877, kd: 0.39294001775627363}
      hip_adduction: {kp: 15.423034481213243, kd: 1.0230587639894588}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0447393996862661, phi_a_st: -0.44846561621503656, dphi_b: -0.049332857461188914, dphi_k_st: 0.06010082476661882, dphi_k_sw: 0.00896677730393684, dphi_a_st: 0.09120937106334055, bias: -0.5259975066388214}
      inter_leg: {phi_t_st: 0.014564074540355285, phi_il: 0.06613592819716281, phi_k_st: 0.030371730445746953, phi_k_sw: -0.1451880827923773, phi_a_st: 0.1516611039905977, dphi_il: -0.255865619721797, bias: 0.5367437443028996}
      stance_knee: {phi_k_st: -0.08971619085981032, dphi_k_st: 0.2516225952978776, bias: 0.07365959059963838}
      swing_knee: {phi_k_sw: 0.12891772949442012, dphi_k_sw: 0.018628014042412055, bias: -0.13940620840100676}
      stance_ankle: {phi_b: -0.0901698211756091, phi_k_st: -0.017223460038241246, phi_a_st: 0.1533351837603877, phi_a_sw: 0.10281818464249903, dphi_t_st: -0.01989371821385281, dphi_il: -0.002361637997011709, dphi_k_st: -0.12077546375185125, dphi_a_st: -0.013785950005373707, dphi_a_sw: 0.029894041647298867, bias: -0.6038631052984864}
      swing_ankle: {phi_a_sw: 0.0916547852441259, dphi_a_sw: -0.1329079485874482, bias: 0.07229624949778327}
      hip_adduction: {phi_a_st: 0.11704446941311791, dphi_a_st: -0.0475626101154415, phi_roll: 0.0636166207532203, phi_yaw: -0.07629728124423807, phi_add: 0.18990883583956455, dphi_roll: 0.22900470863712094, dphi_yaw: 0.0778350853322521, dphi_add: -0.1480527862080499, bias: 0.1575309548599672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8761158260664402, inter_leg: 0.9554395604182424, stance_knee: 0.9649509008875031, swing_knee: 0.8135019151362175, stance_ankle: 1.101620055391936, swing_ankle: 1.029528390166466, hip_adduction: 0.8838799518356111}
    pd_gains:
      upper_body: {kp: 36.91681143558354, kd: 1.0784465000593484}
      inter_leg: {kp: 28.110862545093234, kd: 0.31493169042775027}
      stance_knee: {kp: 39.579660235961256, kd: 1.2638729376183546}
      swing_knee: {kp: 2.80344383839521, kd: 0.06440106413999847}
      stance_ankle: {kp: 34.497048286396016, kd: 0.3856060248452746}
      swing_ankle: {kp: 6.841260012723434, kd: 0.35450808764710573}
      hip_adduction: {kp: 15.409839595546128, kd: 1.052449294608087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05550726373086589, phi_a_st: -0.4132282534889434, dphi_b: -0.02034412036852891, dphi_k_st: 0.12630148807903907, dphi_k_sw: 0.002647655713828263, dphi_a_st: 0.08947007744531547, bias: -0.48910324444723074}
      inter_leg: {phi_t_st: 0.024215996095114937, phi_il: 0.05909868361722952, phi_k_st: 0.009532930493626026, phi_k_sw: -0.1288496512453744, phi_a_st: 0.1405838960483595, dphi_il: -0.26656714109830965, bias: 0.5437650418185812}
      stance_knee: {phi_k_st: -0.07117652561291359, dphi_k_st: 0.2160235839126834, bias: 0.06891555956692319}
      swing_knee: {phi_k_sw: 0.15148757739794044, dphi_k_sw: 0.05979702086696334, bias: -0.17743529977030745}
      stance_ankle: {phi_b: -0.07090436600452363, phi_k_st: 0.002986170068089956, phi_a_st: 0.1380443957711331, phi_a_sw: 0.15472069101360655, dphi_t_st: -0.0017027463179399107, dphi_il: 0.0036034243914832287, dphi_k_st: -0.05589543197824341, dphi_a_st: 0.009321009412067288, dphi_a_sw: 0.009803384808700808, bias: -0.573850433141901}
      swing_ankle: {phi_a_sw: 0.043369140952377296, dphi_a_sw: -0.1349392444661072, bias: 0.07435586222139584}
      hip_adduction: {phi_a_st: 0.1674271074791594, dphi_a_st: -0.05841212176535905, phi_roll: 0.05452032176274533, phi_yaw: -0.09806476132035746, phi_add: 0.16484198143846218, dphi_roll: 0.19084905231250465, dphi_yaw: 0.07087972087235817, dphi_add: -0.11834907257835742, bias: 0.1696349806696257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8771373718493336, inter_leg: 0.9813250751765284, stance_knee: 0.9854684553521724, swing_knee: 0.8127751545319325, stance_ankle: 1.0988041255603065, swing_ankle: 1.0248935348954638, hip_adduction: 0.8125183329736987}
    pd_gains:
      upper_body: {kp: 36.926855189931494, kd: 1.0609612119734126}
      inter_leg: {kp: 28.11315803970217, kd: 0.30763506139985297}
      stance_knee: {kp: 39.58094180634153, kd: 1.2940815903694058}
      swing_knee: {kp: 2.799232565537938, kd: 0.07514052912663742}
      stance_ankle: {kp: 34.49411746814041, kd: 0.40748268988235303}
      swing_ankle: {kp: 6.85890916536787, kd: 0.3634491811416388}
      hip_adduction: {kp: 15.410695942385116, kd: 1.0420728047322863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051220976350408884, phi_a_st: -0.417080691864934, dphi_b: -0.035538934608330276, dphi_k_st: 0.13639310984242525, dphi_k_sw: -0.02088929374873778, dphi_a_st: 0.08423127652930175, bias: -0.5169231371239063}
      inter_leg: {phi_t_st: 0.023289663654841135, phi_il: 0.06487601855095487, phi_k_st: 0.03835685103724062, phi_k_sw: -0.15201064486910235, phi_a_st: 0.14905257374735886, dphi_il: -0.2686165494010326, bias: 0.518700418026966}
      stance_knee: {phi_k_st: -0.0997463056279015, dphi_k_st: 0.21900723499704586, bias: 0.08833106788788514}
      swing_knee: {phi_k_sw: 0.1417295446778389, dphi_k_sw: 0.03863422405410068, bias: -0.19494083876262563}
      stance_ankle: {phi_b: -0.0694046372049365, phi_k_st: -0.0005424420262913829, phi_a_st: 0.13281368784656675, phi_a_sw: 0.11558182382560558, dphi_t_st: -0.00016367742575877078, dphi_il: -0.00024972103075414365, dphi_k_st: -0.06683833154372687, dphi_a_st: 0.0021222459478363424, dphi_a_sw: 0.013437470837019377, bias: -0.5841279975803346}
      swing_ankle: {phi_a_sw: 0.021978134133031832, dphi_a_sw: -0.12511027858858711, bias: 0.0918419406559372}
      hip_adduction: {phi_a_st: 0.18155745267364276, dphi_a_st: -0.04881641693008549, phi_roll: 0.06297532736039498, phi_yaw: -0.11240169854759027, phi_add: 0.15779354030889114, dphi_roll: 0.22365528878272467, dphi_yaw: 0.05772023962247509, dphi_add: -0.12406894991549375, bias: 0.21345275471788952}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8405824527106838, inter_leg: 0.9481724215627448, stance_knee: 0.9722819547396531, swing_knee: 0.8262611206141995, stance_ankle: 1.0811902327759313, swing_ankle: 1.0158161839660613, hip_adduction: 0.8982310049298589}
    pd_gains:
      upper_body: {kp: 36.92616072208905, kd: 1.1301355324427638}
      inter_leg: {kp: 28.107376976897008, kd: 0.28750284848838525}
      stance_knee: {kp: 39.584603410581714, kd: 1.25109488730478}
      swing_knee: {kp: 2.802676840846358, kd: 0.06934832063581509}
      stance_ankle: {kp: 34.460554559326695, kd: 0.3683174998226363}
      swing_ankle: {kp: 6.828897615926455, kd: 0.3949034673417034}
      hip_adduction: {kp: 15.383803058464805, kd: 1.0409938240863736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054195919809008855, phi_a_st: -0.46545760759430815, dphi_b: -0.047775052013984055, dphi_k_st: 0.060011088233365206, dphi_k_sw: 0.011965213490278799, dphi_a_st: 0.07992632670945546, bias: -0.5074109918915656}
      inter_leg: {phi_t_st: 0.03581002426618322, phi_il: 0.05130950726868062, phi_k_st: 0.031349644497130055, phi_k_sw: -0.13934020786982357, phi_a_st: 0.1418649391031664, dphi_il: -0.2697900123111853, bias: 0.5346571002762969}
      stance_knee: {phi_k_st: -0.10568678716216708, dphi_k_st: 0.23046266113153066, bias: 0.0698371108255022}
      swing_knee: {phi_k_sw: 0.16281907267661883, dphi_k_sw: 0.036993145557613565, bias: -0.13407793329475054}
      stance_ankle: {phi_b: -0.0822895493365822, phi_k_st: -0.0016083088242332894, phi_a_st: 0.16101019826624388, phi_a_sw: 0.11138220824819954, dphi_t_st: -0.013917318922335246, dphi_il: -0.006049577083905655, dphi_k_st: -0.04674659741932496, dphi_a_st: 0.026614747283017, dphi_a_sw: 0.014805082831093934, bias: -0.5532928466541877}
      swing_ankle: {phi_a_sw: 0.025152681572056995, dphi_a_sw: -0.10508503177853096, bias: 0.08168633422619999}
      hip_adduction: {phi_a_st: 0.17076896341092415, dphi_a_st: -0.08652190343409827, phi_roll: 0.0566855106764996, phi_yaw: -0.12113432825815768, phi_add: 0.18600856786696496, dphi_roll: 0.2415486259268349, dphi_yaw: 0.0456565243744641, dphi_add: -0.13092908331045172, bias: 0.17478216513589404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8677557435509349, inter_leg: 0.9735076909696172, stance_knee: 0.998800954126389, swing_knee: 0.8066732805084831, stance_ankle: 1.1057883991017272, swing_ankle: 1.0293118445905631, hip_adduction: 0.8880811434225917}
    pd_gains:
      upper_body: {kp: 36.89581495133291, kd: 1.1389481381148894}
      inter_leg: {kp: 28.11394358417936, kd: 0.3260899391345784}
      stance_knee: {kp: 39.58751974803623, kd: 1.2871522441031948}
      swing_knee: {kp: 2.8065667408050343, kd: 0.07309675714054163}
      stance_ankle: {kp: 34.48596628853821, kd: 0.36560827039043914}
      swing_ankle: {kp: 6.825028974534458, kd: 0.3447064051992257}
      hip_adduction: {kp: 15.429819083403089, kd: 1.0408282055836195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04584536582946242, phi_a_st: -0.4476239010751587, dphi_b: -0.054123222333746314, dphi_k_st: 0.057463843721712156, dphi_k_sw: 0.015207791206073167, dphi_a_st: 0.07671567544409362, bias: -0.5114529273120623}
      inter_leg: {phi_t_st: 0.03108058820046257, phi_il: 0.061142688824282705, phi_k_st: 0.013361215886551314, phi_k_sw: -0.13127969313454682, phi_a_st: 0.1315920971792296, dphi_il: -0.26634898073953206, bias: 0.5370226734059025}
      stance_knee: {phi_k_st: -0.08927618446362898, dphi_k_st: 0.23311393431963742, bias: 0.0767239685704077}
      swing_knee: {phi_k_sw: 0.1446830313195765, dphi_k_sw: 0.03554440982668004, bias: -0.1506700885458934}
      stance_ankle: {phi_b: -0.051620251472755896, phi_k_st: -0.012439367627855216, phi_a_st: 0.1988456583310962, phi_a_sw: 0.11808051297849181, dphi_t_st: -0.0003966410366983992, dphi_il: -0.01212376185235936, dphi_k_st: -0.05789719616303153, dphi_a_st: 0.005756390827454848, dphi_a_sw: 0.034403543897700534, bias: -0.5766043045054036}
      swing_ankle: {phi_a_sw: 0.03761468145384832, dphi_a_sw: -0.13170441698959148, bias: 0.07936132058596805}
      hip_adduction: {phi_a_st: 0.1688305514540656, dphi_a_st: -0.0428699500526164, phi_roll: 0.07157716653980185, phi_yaw: -0.09963441548616818, phi_add: 0.16024353519299672, dphi_roll: 0.18997224985623215, dphi_yaw: 0.04764797263714543, dphi_add: -0.15515647650768832, bias: 0.16201020043101397}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8859085889386026, inter_leg: 0.9823602707484997, stance_knee: 0.9934044169723355, swing_knee: 0.8247148040045992, stance_ankle: 1.0933885467238413, swing_ankle: 1.013832213086509, hip_adduction: 0.9160822999506879}
    pd_gains:
      upper_body: {kp: 36.92430813117036, kd: 1.0741522850696958}
      inter_leg: {kp: 28.10783426004874, kd: 0.2776453479484078}
      stance_knee: {kp: 39.59090807004512, kd: 1.2926248846546309}
      swing_knee: {kp: 2.792586405608736, kd: 0.06343459979824459}
      stance_ankle: {kp: 34.48783945511941, kd: 0.41493535316738045}
      swing_ankle: {kp: 6.8652999935096775, kd: 0.36290956052514145}
      hip_adduction: {kp: 15.415483283780823, kd: 1.0221047094308493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06456391902475798, phi_a_st: -0.385098299140622, dphi_b: -0.033774893401153416, dphi_k_st: 0.1182217539659332, dphi_k_sw: 0.007378942842029193, dphi_a_st: 0.08574105269638257, bias: -0.501406533261373}
      inter_leg: {phi_t_st: 0.028900926393614152, phi_il: 0.03481373896125268, phi_k_st: 0.011717307817155371, phi_k_sw: -0.11743472714702206, phi_a_st: 0.11277106877364339, dphi_il: -0.2535392150865598, bias: 0.5393503360533346}
      stance_knee: {phi_k_st: -0.07719692237190741, dphi_k_st: 0.2425619750342067, bias: 0.06212510933975304}
      swing_knee: {phi_k_sw: 0.14589626332908578, dphi_k_sw: 0.06400744313121977, bias: -0.14101968770430537}
      stance_ankle: {phi_b: -0.08102828662468076, phi_k_st: 0.0045153909230110974, phi_a_st: 0.14240283146801808, phi_a_sw: 0.14992655681306966, dphi_t_st: -0.0054401419869199025, dphi_il: 0.017444774293430224, dphi_k_st: -0.04210606018881298, dphi_a_st: -0.00019552159546254186, dphi_a_sw: 0.001907160578654172, bias: -0.575390506552797}
      swing_ankle: {phi_a_sw: 0.017981773258644706, dphi_a_sw: -0.12979125173202483, bias: 0.07253882933754009}
      hip_adduction: {phi_a_st: 0.15704499165534117, dphi_a_st: -0.059169956203348355, phi_roll: 0.05356319153956609, phi_yaw: -0.10472818173841877, phi_add: 0.1855095281527539, dphi_roll: 0.23945426760994795, dphi_yaw: 0.07199953526120623, dphi_add: -0.11788574585088493, bias: 0.18316240661624275}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8850874421135361, inter_leg: 0.9612868295060256, stance_knee: 0.9953501582385164, swing_knee: 0.826967177185555, stance_ankle: 1.094357852620725, swing_ankle: 1.032578753996084, hip_adduction: 0.8795374496210875}
    pd_gains:
      upper_body: {kp: 36.944664672524944, kd: 1.026948147556689}
      inter_leg: {kp: 28.086918823290787, kd: 0.2996260396143079}
      stance_knee: {kp: 39.51474435186367, kd: 1.290184276771761}
      swing_knee: {kp: 2.8031410818197284, kd: 0.07295992869622708}
      stance_ankle: {kp: 34.48177040067392, kd: 0.37101560188637567}
      swing_ankle: {kp: 6.818917624277361, kd: 0.3485028901153374}
      hip_adduction: {kp: 15.426331993945462, kd: 1.0546513260270427}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05756739376678105, phi_a_st: -0.4261899670303178, dphi_b: -0.01582793410355321, dphi_k_st: 0.12847886528030927, dphi_k_sw: -0.0013227660726131828, dphi_a_st: 0.09327673542311611, bias: -0.5013251442476434}
      inter_leg: {phi_t_st: 0.03630263969641365, phi_il: 0.07539307167206512, phi_k_st: 0.028207708959972932, phi_k_sw: -0.19014975161010303, phi_a_st: 0.15790310293809287, dphi_il: -0.23937335751436725, bias: 0.5469593439046149}
      stance_knee: {phi_k_st: -0.10185680988305641, dphi_k_st: 0.22919399856966924, bias: 0.057003412619301495}
      swing_knee: {phi_k_sw: 0.13210735400626064, dphi_k_sw: 0.06265005632887091, bias: -0.1783875564000561}
      stance_ankle: {phi_b: -0.0735066147373168, phi_k_st: -0.01873484541217727, phi_a_st: 0.15848601173072188, phi_a_sw: 0.11420918012869309, dphi_t_st: -0.012932567880396519, dphi_il: -0.031001860586575367, dphi_k_st: -0.10759109958867857, dphi_a_st: -0.006821692441636216, dphi_a_sw: 0.025961246383076904, bias: -0.5502202746601716}
      swing_ankle: {phi_a_sw: 0.05691366807403588, dphi_a_sw: -0.12154181153420972, bias: 0.0844419167264611}
      hip_adduction: {phi_a_st: 0.1270605118615977, dphi_a_st: -0.07940176084372494, phi_roll: 0.05654437933694485, phi_yaw: -0.11506116413805621, phi_add: 0.17348906536173958, dphi_roll: 0.23471876416364135, dphi_yaw: 0.05420270874467541, dphi_add: -0.11062131242688843, bias: 0.172032026400516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9598343064091763, stance_knee: 0.9889343039917778, swing_knee: 0.8227267283421004, stance_ankle: 1.079527945692039, swing_ankle: 1.0258658844309316, hip_adduction: 0.8763505186365464}
    pd_gains:
      upper_body: {kp: 36.9108789341961, kd: 1.0245512885456465}
      inter_leg: {kp: 28.09469972059653, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57791504546822, kd: 1.2984936009027197}
      swing_knee: {kp: 2.800152071326018, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.49106687470023, kd: 0.404914388151736}
      swing_ankle: {kp: 6.861614613065896, kd: 0.34830472248349514}
      hip_adduction: {kp: 15.413168373513301, kd: 1.05747526035112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.4192252170485374, dphi_b: -0.015199476871125293, dphi_k_st: 0.13314257823136433, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.08851846983819964, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.02612349755004891, phi_il: 0.04311622456152457, phi_k_st: 0.028328774072248417, phi_k_sw: -0.1865798604710073, phi_a_st: 0.11477917564995792, dphi_il: -0.23269491217887134, bias: 0.5449554691137051}
      stance_knee: {phi_k_st: -0.07644008036061198, dphi_k_st: 0.2251597697386401, bias: 0.0546110300080292}
      swing_knee: {phi_k_sw: 0.1334787947566169, dphi_k_sw: 0.057375063214423906, bias: -0.17857864460933617}
      stance_ankle: {phi_b: -0.06793314754829421, phi_k_st: -0.019794570880958796, phi_a_st: 0.14825354389497003, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.002671323676506175, dphi_il: -0.023899685024916555, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.002825150131859206, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.05711816009810245, dphi_a_sw: -0.11689236361865223, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.16447477223885848, dphi_a_st: -0.07731561431184145, phi_roll: 0.05401354118609478, phi_yaw: -0.11856381312446908, phi_add: 0.1838334508330661, dphi_roll: 0.23232244966677726, dphi_yaw: 0.05945574974817261, dphi_add: -0.11243373406004417, bias: 0.18024324766687982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8800147613857481, inter_leg: 0.9609292464408478, stance_knee: 0.9689959959227704, swing_knee: 0.8097463862246295, stance_ankle: 1.0905551968771552, swing_ankle: 1.0604450453459793, hip_adduction: 0.886579070952541}
    pd_gains:
      upper_body: {kp: 36.92309664901241, kd: 1.1102966075371994}
      inter_leg: {kp: 28.105269963126002, kd: 0.29212578746765605}
      stance_knee: {kp: 39.5804273658168, kd: 1.3013670744260333}
      swing_knee: {kp: 2.8193769676528637, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.488766118439095, kd: 0.3699836988020627}
      swing_ankle: {kp: 6.826634926256479, kd: 0.37469782183180794}
      hip_adduction: {kp: 15.381247216541167, kd: 1.0482551088784893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0623753681097607, phi_a_st: -0.39538704708282074, dphi_b: -0.0167536226861621, dphi_k_st: 0.12562353398819112, dphi_k_sw: -0.005625991430962055, dphi_a_st: 0.07789631264213857, bias: -0.5106834026012126}
      inter_leg: {phi_t_st: 0.03447386914734068, phi_il: 0.06753062747142913, phi_k_st: 0.019735675053372276, phi_k_sw: -0.12675957080460068, phi_a_st: 0.14758541466998265, dphi_il: -0.27842308696554424, bias: 0.5475507575499442}
      stance_knee: {phi_k_st: -0.07686880577524109, dphi_k_st: 0.22574401162580987, bias: 0.05908618641641735}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.05210762920476683, bias: -0.14159182474334364}
      stance_ankle: {phi_b: -0.07276431990845879, phi_k_st: -0.007016692832865892, phi_a_st: 0.15001734009837156, phi_a_sw: 0.1159254103899657, dphi_t_st: -0.007930724765019758, dphi_il: 0.017352593293961282, dphi_k_st: -0.048571945681784606, dphi_a_st: -0.004975791786669344, dphi_a_sw: 0.016830441007759864, bias: -0.5902405219647403}
      swing_ankle: {phi_a_sw: 0.0935961112352642, dphi_a_sw: -0.1120919451256146, bias: 0.07106201607722118}
      hip_adduction: {phi_a_st: 0.13950337445164052, dphi_a_st: -0.060832522410775546, phi_roll: 0.04702201819317341, phi_yaw: -0.11004462706136886, phi_add: 0.1852544127088291, dphi_roll: 0.23648174979622838, dphi_yaw: 0.06927471217217734, dphi_add: -0.139967911681169, bias: 0.18337283436612745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8569936447039195, inter_leg: 0.9420517249214454, stance_knee: 1.0099803404473389, swing_knee: 0.8171948726217517, stance_ankle: 1.0829331666470394, swing_ankle: 1.0146757787783813, hip_adduction: 0.8563042608269185}
    pd_gains:
      upper_body: {kp: 36.94452406535657, kd: 1.0649099350232891}
      inter_leg: {kp: 28.10102773158936, kd: 0.28899668444515003}
      stance_knee: {kp: 39.53653696962613, kd: 1.2922790109291522}
      swing_knee: {kp: 2.7782692125083726, kd: 0.04932663246957234}
      stance_ankle: {kp: 34.47977023769645, kd: 0.3899161574592396}
      swing_ankle: {kp: 6.864475687519436, kd: 0.3714858672432982}
      hip_adduction: {kp: 15.428112636497977, kd: 1.0447932882610627}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06765418829966181, phi_a_st: -0.42546640693068605, dphi_b: -0.036508015973445024, dphi_k_st: 0.08184296724344618, dphi_k_sw: -0.004120626822062531, dphi_a_st: 0.10617552150532412, bias: -0.5050638306597953}
      inter_leg: {phi_t_st: 0.04091103451270605, phi_il: 0.03308805882355048, phi_k_st: 0.03991120177182096, phi_k_sw: -0.1440082837404252, phi_a_st: 0.14101142401359545, dphi_il: -0.26840681910416436, bias: 0.5118318843292012}
      stance_knee: {phi_k_st: -0.06182096567040756, dphi_k_st: 0.21228171021420536, bias: 0.057173753138032024}
      swing_knee: {phi_k_sw: 0.18027428598226233, dphi_k_sw: 0.04374785291468475, bias: -0.139496037791859}
      stance_ankle: {phi_b: -0.04170002450883664, phi_k_st: -0.00736569471793389, phi_a_st: 0.15212128827315305, phi_a_sw: 0.156735268118957, dphi_t_st: -0.0021845554619570693, dphi_il: -0.007718623615619523, dphi_k_st: -0.13654976422153753, dphi_a_st: -0.007353888563826058, dphi_a_sw: 0.014826105263429928, bias: -0.5319861748446225}
      swing_ankle: {phi_a_sw: 0.030763388784557807, dphi_a_sw: -0.1383459855469615, bias: 0.10392318892980523}
      hip_adduction: {phi_a_st: 0.14633535351803426, dphi_a_st: -0.08363319112460303, phi_roll: 0.052718429592132604, phi_yaw: -0.1088258817601052, phi_add: 0.18653299748031438, dphi_roll: 0.22152094967271624, dphi_yaw: 0.060525399853873306, dphi_add: -0.12373268931524811, bias: 0.17642454297333093}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8630948523701056, inter_leg: 0.9777586743827469, stance_knee: 0.9992306193121807, swing_knee: 0.8080191375966537, stance_ankle: 1.0946732971952695, swing_ankle: 1.025034067686857, hip_adduction: 0.8047014210150119}
    pd_gains:
      upper_body: {kp: 36.91933595751862, kd: 1.059092406002124}
      inter_leg: {kp: 28.12024307985557, kd: 0.3196452534536455}
      stance_knee: {kp: 39.59327510975849, kd: 1.292074218367981}
      swing_knee: {kp: 2.798501605829325, kd: 0.07739200785761459}
      stance_ankle: {kp: 34.48564535680335, kd: 0.41255156156597006}
      swing_ankle: {kp: 6.8465199447317735, kd: 0.3829687169827968}
      hip_adduction: {kp: 15.420022204669806, kd: 1.033545385876949}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05805404293523012, phi_a_st: -0.4093157249592944, dphi_b: -0.03313527448231657, dphi_k_st: 0.13625220419674341, dphi_k_sw: -0.023295606478517854, dphi_a_st: 0.08766148094849324, bias: -0.5103989112631234}
      inter_leg: {phi_t_st: 0.023996409622995825, phi_il: 0.07204446767951643, phi_k_st: 0.045019915593089474, phi_k_sw: -0.14955463000269256, phi_a_st: 0.15949286315721772, dphi_il: -0.2811479886991589, bias: 0.5134865085489098}
      stance_knee: {phi_k_st: -0.0950939374426647, dphi_k_st: 0.22481464789354766, bias: 0.08559558306710667}
      swing_knee: {phi_k_sw: 0.14103605836622898, dphi_k_sw: 0.04044491247075285, bias: -0.19481562585045337}
      stance_ankle: {phi_b: -0.06663942403463059, phi_k_st: 0.0023125821243860163, phi_a_st: 0.14071331064089942, phi_a_sw: 0.11758756572582739, dphi_t_st: -0.0019151834407865414, dphi_il: -0.00041204576385646396, dphi_k_st: -0.07183255029357331, dphi_a_st: 0.0036685072336191914, dphi_a_sw: 0.010861089281243404, bias: -0.5866251090130503}
      swing_ankle: {phi_a_sw: 0.019318927150467163, dphi_a_sw: -0.12552401256554707, bias: 0.10060874837869932}
      hip_adduction: {phi_a_st: 0.1784426552044989, dphi_a_st: -0.06359269567571697, phi_roll: 0.07032068299087875, phi_yaw: -0.11397069121300073, phi_add: 0.1551771748755724, dphi_roll: 0.2287494461216255, dphi_yaw: 0.06396639376503178, dphi_add: -0.12126068828115955, bias: 0.22040887645366958}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8426622534816058, inter_leg: 0.9835429296853752, stance_knee: 0.9979085037029569, swing_knee: 0.8180142919124583, stance_ankle: 1.0818693027070172, swing_ankle: 1.0418161401810093, hip_adduction: 0.8905737783151909}
    pd_gains:
      upper_body: {kp: 36.94839378186639, kd: 1.0996639661169885}
      inter_leg: {kp: 28.11031684994412, kd: 0.31084119796836873}
      stance_knee: {kp: 39.5937108631743, kd: 1.3046206043608095}
      swing_knee: {kp: 2.8279284761843577, kd: 0.05888394813751828}
      stance_ankle: {kp: 34.48766841819842, kd: 0.3591017790735596}
      swing_ankle: {kp: 6.846449210368635, kd: 0.34422505257476504}
      hip_adduction: {kp: 15.426886934307351, kd: 1.050856390939014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05989918630429257, phi_a_st: -0.39014490526545526, dphi_b: -0.022744697999001202, dphi_k_st: 0.11430468697016513, dphi_k_sw: -0.00520495692709459, dphi_a_st: 0.08973671424841692, bias: -0.49642713165458613}
      inter_leg: {phi_t_st: 0.018537678167644102, phi_il: 0.04690679243929809, phi_k_st: 0.04384531792266936, phi_k_sw: -0.12481411845816513, phi_a_st: 0.14020695514990134, dphi_il: -0.2218123736165192, bias: 0.5331251312642807}
      stance_knee: {phi_k_st: -0.07817804890183942, dphi_k_st: 0.21751287643140405, bias: 0.06985164518313253}
      swing_knee: {phi_k_sw: 0.14508005522768014, dphi_k_sw: 0.06216945259295675, bias: -0.19315126047201156}
      stance_ankle: {phi_b: -0.08369622427310078, phi_k_st: -0.018779026574992322, phi_a_st: 0.14086605626247278, phi_a_sw: 0.13820911193086208, dphi_t_st: 0.011077573067663687, dphi_il: -0.021180139896014798, dphi_k_st: -0.062056529038451325, dphi_a_st: -0.008123157569266477, dphi_a_sw: 0.018751955120538885, bias: -0.5838386219175999}
      swing_ankle: {phi_a_sw: 0.020979622223111793, dphi_a_sw: -0.11658187696176987, bias: 0.06589335021501934}
      hip_adduction: {phi_a_st: 0.1960014305782485, dphi_a_st: -0.05000688150552335, phi_roll: 0.058572738114527956, phi_yaw: -0.10891079160588504, phi_add: 0.1655214855184906, dphi_roll: 0.22448108467029226, dphi_yaw: 0.08076863153531275, dphi_add: -0.12276761360013361, bias: 0.17402788790458745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8785316042471225, inter_leg: 0.958539513100455, stance_knee: 0.9859743571797495, swing_knee: 0.8120019000892537, stance_ankle: 1.088467509841731, swing_ankle: 1.035714920031655, hip_adduction: 0.8867583442809869}
    pd_gains:
      upper_body: {kp: 36.93499294211823, kd: 1.0992241622367294}
      inter_leg: {kp: 28.105875358298928, kd: 0.3175397970363309}
      stance_knee: {kp: 39.58760539482626, kd: 1.2787180592518734}
      swing_knee: {kp: 2.7982984657750967, kd: 0.06391935726516652}
      stance_ankle: {kp: 34.48177241651424, kd: 0.40810517999146206}
      swing_ankle: {kp: 6.824854078415615, kd: 0.3687281498147076}
      hip_adduction: {kp: 15.420651676299428, kd: 1.0556616470696776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05203151467008998, phi_a_st: -0.44778256114518417, dphi_b: -0.020922696449473557, dphi_k_st: 0.11545598840708332, dphi_k_sw: 0.010800405542912983, dphi_a_st: 0.0771719887226086, bias: -0.49456439466736996}
      inter_leg: {phi_t_st: 0.02464985635008783, phi_il: 0.05546057355936884, phi_k_st: 0.03558039147169603, phi_k_sw: -0.1247953573369889, phi_a_st: 0.13675868165587826, dphi_il: -0.22515759563041063, bias: 0.5348293973476559}
      stance_knee: {phi_k_st: -0.10012154874510333, dphi_k_st: 0.1981720463454353, bias: 0.0695928190012954}
      swing_knee: {phi_k_sw: 0.1414354700135319, dphi_k_sw: 0.05991622970638863, bias: -0.1885763807773703}
      stance_ankle: {phi_b: -0.08066172449860272, phi_k_st: -0.02385558651977892, phi_a_st: 0.14618548774421455, phi_a_sw: 0.11455103001761238, dphi_t_st: -0.008090526564638743, dphi_il: -0.02233028343334456, dphi_k_st: -0.0378656560282376, dphi_a_st: -0.0068066737922920515, dphi_a_sw: 0.042767647881377296, bias: -0.5799705860281077}
      swing_ankle: {phi_a_sw: 0.05743377599416555, dphi_a_sw: -0.12431414921441596, bias: 0.1024568894815014}
      hip_adduction: {phi_a_st: 0.19907385782442155, dphi_a_st: -0.08428102482998112, phi_roll: 0.0590175857025146, phi_yaw: -0.11216230105160782, phi_add: 0.16403705031437035, dphi_roll: 0.21766548230134347, dphi_yaw: 0.07582846495488026, dphi_add: -0.14826585328628167, bias: 0.16987222966335938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9754726631922891, stance_knee: 0.9930181925091358, swing_knee: 0.8246740309802283, stance_ankle: 1.0909328464905872, swing_ankle: 1.0196306507063047, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.9108789341961, kd: 1.1333672813397633}
      inter_leg: {kp: 28.105281133669216, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57791504546822, kd: 1.2950507501057755}
      swing_knee: {kp: 2.800572256232036, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.49106687470023, kd: 0.4069423434725923}
      swing_ankle: {kp: 6.854674795914697, kd: 0.37511736144692476}
      hip_adduction: {kp: 15.416886998050988, kd: 1.0220945074483558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05457669198228797, phi_a_st: -0.439097915797797, dphi_b: -0.027005122616408053, dphi_k_st: 0.12794853791546495, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.06379109522167302, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.03499766980425922, phi_il: 0.06707708778780626, phi_k_st: 0.041216695993461255, phi_k_sw: -0.15237607619583501, phi_a_st: 0.1558898330925107, dphi_il: -0.2574519988108733, bias: 0.5202738899278028}
      stance_knee: {phi_k_st: -0.10063494609807597, dphi_k_st: 0.22290993654879987, bias: 0.08310993625050538}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.057375063214423906, bias: -0.19514581066650913}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: 0.001723693743666468, phi_a_st: 0.14825354389497003, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.002671323676506175, dphi_il: -0.004877191222035007, dphi_k_st: -0.06243093478923482, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.002825150131859206, bias: -0.5843805500245083}
      swing_ankle: {phi_a_sw: 0.02213771305287036, dphi_a_sw: -0.11689236361865223, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.16447477223885848, dphi_a_st: -0.056190240222278295, phi_roll: 0.06916415956787272, phi_yaw: -0.11338142802736886, phi_add: 0.15785867669783124, dphi_roll: 0.2331968213176639, dphi_yaw: 0.06927471217217734, dphi_add: -0.12225762095897838, bias: 0.22032230225293042}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.859720134760614, inter_leg: 0.9652561924744885, stance_knee: 1.0014613219642967, swing_knee: 0.8490714471161976, stance_ankle: 1.093390678570187, swing_ankle: 1.0167676827265215, hip_adduction: 0.8810878221212453}
    pd_gains:
      upper_body: {kp: 36.917287948721, kd: 1.119234760544511}
      inter_leg: {kp: 28.140583664397873, kd: 0.29617290909937294}
      stance_knee: {kp: 39.58638451755702, kd: 1.2689814018955083}
      swing_knee: {kp: 2.764611668751983, kd: 0.057706702561414684}
      stance_ankle: {kp: 34.514328791583075, kd: 0.40885376529369327}
      swing_ankle: {kp: 6.857608968594413, kd: 0.3851177204867016}
      hip_adduction: {kp: 15.414152221376801, kd: 1.0396144938493963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07112077738539126, phi_a_st: -0.4101192567072335, dphi_b: -0.038919153815484706, dphi_k_st: 0.06980330743343698, dphi_k_sw: -0.009978078752393184, dphi_a_st: 0.09908257960583249, bias: -0.4928591415069016}
      inter_leg: {phi_t_st: 0.007284883547724272, phi_il: 0.020922223822134777, phi_k_st: 0.03478629154554908, phi_k_sw: -0.1670949676388954, phi_a_st: 0.11173826622675306, dphi_il: -0.27824733802712454, bias: 0.5266842827254744}
      stance_knee: {phi_k_st: -0.07694444563465569, dphi_k_st: 0.22934407751712468, bias: 0.09843275370222936}
      swing_knee: {phi_k_sw: 0.1880783475258173, dphi_k_sw: 0.048459103602824176, bias: -0.18245945571218855}
      stance_ankle: {phi_b: -0.06016124631776619, phi_k_st: 0.009353749104285585, phi_a_st: 0.15225096825087572, phi_a_sw: 0.1384151200293413, dphi_t_st: -0.005409011273755502, dphi_il: -0.026423028853670396, dphi_k_st: -0.06237362690733509, dphi_a_st: -0.0036866855987784434, dphi_a_sw: 0.02318232678382784, bias: -0.5781575676420966}
      swing_ankle: {phi_a_sw: 0.04524688213203367, dphi_a_sw: -0.1168571262405682, bias: 0.08586410095084333}
      hip_adduction: {phi_a_st: 0.1555621935102691, dphi_a_st: -0.07089329457199528, phi_roll: 0.06255331124847345, phi_yaw: -0.07664923992442037, phi_add: 0.18834730609003464, dphi_roll: 0.2185507725573641, dphi_yaw: 0.05765011888984936, dphi_add: -0.11656503999216504, bias: 0.178785313832246}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8706008049963369, inter_leg: 0.9418391591255751, stance_knee: 0.9921198968861888, swing_knee: 0.8144009152566787, stance_ankle: 1.0752070051641618, swing_ankle: 1.0085176313693465, hip_adduction: 0.8830942182236483}
    pd_gains:
      upper_body: {kp: 36.89926812041163, kd: 1.117779068771208}
      inter_leg: {kp: 28.101197581538763, kd: 0.28068954991869455}
      stance_knee: {kp: 39.568398721230345, kd: 1.2676651448708955}
      swing_knee: {kp: 2.793040691888227, kd: 0.07705344826056448}
      stance_ankle: {kp: 34.496123835803346, kd: 0.4050346564938477}
      swing_ankle: {kp: 6.812359432327448, kd: 0.37839366780441475}
      hip_adduction: {kp: 15.41969561336392, kd: 1.0542663650437556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05204193830626828, phi_a_st: -0.43383214346877436, dphi_b: -0.0661504449093969, dphi_k_st: 0.08363515403326068, dphi_k_sw: -0.003371932613946024, dphi_a_st: 0.0905841281499779, bias: -0.5196612412331245}
      inter_leg: {phi_t_st: 0.03755916133159422, phi_il: 0.0684363169413824, phi_k_st: 0.02073913168544756, phi_k_sw: -0.17119908914406315, phi_a_st: 0.13847035820009382, dphi_il: -0.25948067174219264, bias: 0.5307727838600751}
      stance_knee: {phi_k_st: -0.08719394693879515, dphi_k_st: 0.24674023046214902, bias: 0.06614309891778003}
      swing_knee: {phi_k_sw: 0.14119042325547865, dphi_k_sw: 0.05032573168310612, bias: -0.13990987774156843}
      stance_ankle: {phi_b: -0.06897490113178771, phi_k_st: -0.003730261414383893, phi_a_st: 0.15070510839553622, phi_a_sw: 0.10914468544600822, dphi_t_st: -0.01951985737601794, dphi_il: -0.0077052190075482625, dphi_k_st: -0.1034585523918393, dphi_a_st: 0.004897951920604305, dphi_a_sw: 0.021686609544493928, bias: -0.5933546637904611}
      swing_ankle: {phi_a_sw: 0.03293426389039123, dphi_a_sw: -0.14565841384814335, bias: 0.05972754941092309}
      hip_adduction: {phi_a_st: 0.1922088448200836, dphi_a_st: -0.07965686669931085, phi_roll: 0.051148989315868795, phi_yaw: -0.09187906033667914, phi_add: 0.17825583262295103, dphi_roll: 0.21815069544676807, dphi_yaw: 0.0635555804426636, dphi_add: -0.14147251708772277, bias: 0.16008060201730273}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8533491557559989, inter_leg: 0.9543419678085073, stance_knee: 1.0096384596296468, swing_knee: 0.8193096057451286, stance_ankle: 1.076669364077467, swing_ankle: 1.0276828563642972, hip_adduction: 0.9106508679646853}
    pd_gains:
      upper_body: {kp: 36.893172945947526, kd: 1.128289553945184}
      inter_leg: {kp: 28.129092428222076, kd: 0.30234112011314324}
      stance_knee: {kp: 39.5797527569731, kd: 1.2996875822376812}
      swing_knee: {kp: 2.7973908698762084, kd: 0.07389596277387284}
      stance_ankle: {kp: 34.53072263154213, kd: 0.3670378935338165}
      swing_ankle: {kp: 6.850218293057915, kd: 0.35394895147166366}
      hip_adduction: {kp: 15.40491222385344, kd: 1.0374786089575758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05041241412788487, phi_a_st: -0.41302722280895693, dphi_b: -0.06173652542829985, dphi_k_st: 0.06073934109604375, dphi_k_sw: 0.008498228508516979, dphi_a_st: 0.08333854684813344, bias: -0.5100096875730061}
      inter_leg: {phi_t_st: 0.04831193692346425, phi_il: 0.04973793001613708, phi_k_st: 0.03771416621306692, phi_k_sw: -0.1292444341442397, phi_a_st: 0.13051240773565512, dphi_il: -0.2601266415982943, bias: 0.5209811791741774}
      stance_knee: {phi_k_st: -0.10685818710746718, dphi_k_st: 0.24079362478441121, bias: 0.07858500576482555}
      swing_knee: {phi_k_sw: 0.17118491785823223, dphi_k_sw: 0.06627906741089926, bias: -0.19252717724846724}
      stance_ankle: {phi_b: -0.06585087364873406, phi_k_st: 0.0034372787393602043, phi_a_st: 0.147528281673079, phi_a_sw: 0.10728462263707256, dphi_t_st: 0.007214458005525032, dphi_il: -0.01887485729997438, dphi_k_st: -0.046161676164990936, dphi_a_st: 0.0146620866610385, dphi_a_sw: 0.016760351547002478, bias: -0.5714018353087041}
      swing_ankle: {phi_a_sw: 0.09206310076194214, dphi_a_sw: -0.12025872462564387, bias: 0.07459763509563316}
      hip_adduction: {phi_a_st: 0.16157391755367398, dphi_a_st: -0.059195030347401256, phi_roll: 0.06318094057591553, phi_yaw: -0.10855391597557855, phi_add: 0.17519888233410344, dphi_roll: 0.2410452360945766, dphi_yaw: 0.06281208581639694, dphi_add: -0.12877169431572646, bias: 0.1804623271601136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8863380095782599, inter_leg: 0.9799192174505315, stance_knee: 0.9675765142118639, swing_knee: 0.812875108274813, stance_ankle: 1.0909328464905872, swing_ankle: 1.0353559532774577, hip_adduction: 0.8077127174934033}
    pd_gains:
      upper_body: {kp: 36.922228454961214, kd: 1.0613829262538736}
      inter_leg: {kp: 28.102645738890423, kd: 0.3148352480115438}
      stance_knee: {kp: 39.587902370642034, kd: 1.2945012406982577}
      swing_knee: {kp: 2.801846352759056, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.488766118439095, kd: 0.40831211042564}
      swing_ankle: {kp: 6.842918902758297, kd: 0.37511736144692476}
      hip_adduction: {kp: 15.413134988857296, kd: 1.0577887514745141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05457669198228797, phi_a_st: -0.4001060986568637, dphi_b: -0.03259589496569933, dphi_k_st: 0.12794853791546495, dphi_k_sw: -0.016055834480978734, dphi_a_st: 0.08896900228879562, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.026564856869338536, phi_il: 0.06707708778780626, phi_k_st: 0.005357141125624918, phi_k_sw: -0.12675957080460068, phi_a_st: 0.1558898330925107, dphi_il: -0.27651259530991845, bias: 0.5322154403399607}
      stance_knee: {phi_k_st: -0.10063494609807597, dphi_k_st: 0.22290993654879987, bias: 0.05606714449875006}
      swing_knee: {phi_k_sw: 0.14694329074732665, dphi_k_sw: 0.038690845156511285, bias: -0.13792550836815612}
      stance_ankle: {phi_b: -0.0642309785020546, phi_k_st: 0.001723693743666468, phi_a_st: 0.13305396075591594, phi_a_sw: 0.15029048297918476, dphi_t_st: -0.0006560677891595812, dphi_il: 0.017352593293961282, dphi_k_st: -0.06243093478923482, dphi_a_st: 0.0071744867107392495, dphi_a_sw: 0.008729143753168144, bias: -0.5843805500245083}
      swing_ankle: {phi_a_sw: 0.016332828331127456, dphi_a_sw: -0.12070658773894641, bias: 0.06892167905765831}
      hip_adduction: {phi_a_st: 0.1614898021064946, dphi_a_st: -0.05807687224276477, phi_roll: 0.06916415956787272, phi_yaw: -0.11338142802736886, phi_add: 0.16590102399139453, dphi_roll: 0.2202759734693596, dphi_yaw: 0.057905973938202335, dphi_add: -0.12225762095897838, bias: 0.20653096144000746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8644554082093584, inter_leg: 0.9503248090018628, stance_knee: 1.0021436671931943, swing_knee: 0.8512425358302055, stance_ankle: 1.0860305184518457, swing_ankle: 1.0277696635078515, hip_adduction: 0.8845877017962455}
    pd_gains:
      upper_body: {kp: 36.91297863946681, kd: 1.1118668500946494}
      inter_leg: {kp: 28.131209825557402, kd: 0.29382324125600967}
      stance_knee: {kp: 39.573792527087384, kd: 1.265522639869754}
      swing_knee: {kp: 2.8127365337582884, kd: 0.04645877682578373}
      stance_ankle: {kp: 34.47240677025588, kd: 0.39308346335992567}
      swing_ankle: {kp: 6.851517005339216, kd: 0.38687352272020903}
      hip_adduction: {kp: 15.412605378417515, kd: 1.0499098581269508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059026479264574876, phi_a_st: -0.4086812391999951, dphi_b: -0.07097132250880071, dphi_k_st: 0.08186178163517761, dphi_k_sw: -0.005171725933488816, dphi_a_st: 0.06892361170101113, bias: -0.48980353250502656}
      inter_leg: {phi_t_st: 0.00043245070399827116, phi_il: 0.015926582880317453, phi_k_st: 0.02398054870260726, phi_k_sw: -0.16145283949571795, phi_a_st: 0.13783795465528784, dphi_il: -0.27840129570601413, bias: 0.5318860909494212}
      stance_knee: {phi_k_st: -0.07603005175420437, dphi_k_st: 0.2355453313839151, bias: 0.0850984312591965}
      swing_knee: {phi_k_sw: 0.1903300276656399, dphi_k_sw: 0.033508677166707745, bias: -0.19055767628462986}
      stance_ankle: {phi_b: -0.06951974982484951, phi_k_st: -0.006784286110083854, phi_a_st: 0.144715421690489, phi_a_sw: 0.1526685878289609, dphi_t_st: -0.012670007512815343, dphi_il: -0.002449390255128342, dphi_k_st: -0.07292753833686183, dphi_a_st: -0.0069754741229439785, dphi_a_sw: 0.014181481146029917, bias: -0.563857461316309}
      swing_ankle: {phi_a_sw: 0.04888022333305706, dphi_a_sw: -0.12065558353370393, bias: 0.07802105766545381}
      hip_adduction: {phi_a_st: 0.16060330181294508, dphi_a_st: -0.0587307568350049, phi_roll: 0.06400871515987762, phi_yaw: -0.10534578736962624, phi_add: 0.1845207172982521, dphi_roll: 0.229072750320926, dphi_yaw: 0.05288647395097258, dphi_add: -0.13147463227709835, bias: 0.16165177799060187}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8727761357686312, inter_leg: 0.9742213586742093, stance_knee: 0.9948659648405994, swing_knee: 0.8136944438478836, stance_ankle: 1.0860521034300157, swing_ankle: 1.0332094281429411, hip_adduction: 0.8039052790163501}
    pd_gains:
      upper_body: {kp: 36.915790422989, kd: 1.067634287303774}
      inter_leg: {kp: 28.11750097859377, kd: 0.26631518164347107}
      stance_knee: {kp: 39.579784101845675, kd: 1.2609361866375846}
      swing_knee: {kp: 2.7870160344896298, kd: 0.07755464551975447}
      stance_ankle: {kp: 34.475258734633606, kd: 0.40245652213411204}
      swing_ankle: {kp: 6.858421203350929, kd: 0.3530097474609009}
      hip_adduction: {kp: 15.413082985211856, kd: 1.0447107924475947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047799967669321174, phi_a_st: -0.42884823843387615, dphi_b: -0.02663048924838693, dphi_k_st: 0.09191819064538222, dphi_k_sw: -0.018824450095472338, dphi_a_st: 0.07929044963997736, bias: -0.509969178332399}
      inter_leg: {phi_t_st: 0.030701061215152575, phi_il: 0.07473390295677279, phi_k_st: 0.016163639265900934, phi_k_sw: -0.14999379604350863, phi_a_st: 0.1295246132852238, dphi_il: -0.2842020293222316, bias: 0.5266013064276917}
      stance_knee: {phi_k_st: -0.10686014118545045, dphi_k_st: 0.2465891083737217, bias: 0.09082938758980395}
      swing_knee: {phi_k_sw: 0.14975371705648602, dphi_k_sw: 0.0366470166881109, bias: -0.18525812073748443}
      stance_ankle: {phi_b: -0.06517717452421774, phi_k_st: -0.017156275840391536, phi_a_st: 0.1483389916305742, phi_a_sw: 0.12769311791351765, dphi_t_st: -0.00800149543002971, dphi_il: 0.006240809336511288, dphi_k_st: -0.04907037900355083, dphi_a_st: 0.005772073931921117, dphi_a_sw: 0.016240921057308823, bias: -0.5817721977494118}
      swing_ankle: {phi_a_sw: 0.09599812933332631, dphi_a_sw: -0.11063207030060411, bias: 0.1035729421065345}
      hip_adduction: {phi_a_st: 0.18527193738216088, dphi_a_st: -0.05770873665953179, phi_roll: 0.06949390905366551, phi_yaw: -0.10421443059371378, phi_add: 0.18439525215558375, dphi_roll: 0.21457145413918488, dphi_yaw: 0.054222394372840876, dphi_add: -0.13365210877665476, bias: 0.2150661830182074}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.856540939997789, inter_leg: 0.9503803689077439, stance_knee: 1.0163972503772711, swing_knee: 0.8224324221255409, stance_ankle: 1.076325539170773, swing_ankle: 1.027462627060573, hip_adduction: 0.910932106585506}
    pd_gains:
      upper_body: {kp: 36.892764471960206, kd: 1.1348455195470912}
      inter_leg: {kp: 28.134717466659794, kd: 0.2973849995245835}
      stance_knee: {kp: 39.57661548351317, kd: 1.3076789776237787}
      swing_knee: {kp: 2.799145309109065, kd: 0.07805207151182982}
      stance_ankle: {kp: 34.5338015009208, kd: 0.36986890874748585}
      swing_ankle: {kp: 6.854041295764368, kd: 0.34239139020714104}
      hip_adduction: {kp: 15.406875055106376, kd: 1.0459544466245922}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05919525787385021, phi_a_st: -0.41392276180976156, dphi_b: -0.06373395717342711, dphi_k_st: 0.05452737463327235, dphi_k_sw: -0.003389244700553711, dphi_a_st: 0.08465017513990815, bias: -0.5152168331337352}
      inter_leg: {phi_t_st: 0.03712402763656962, phi_il: 0.052185111052316144, phi_k_st: 0.03850843279375975, phi_k_sw: -0.12804539641675122, phi_a_st: 0.13760839403072547, dphi_il: -0.25942854688189726, bias: 0.5282734070108992}
      stance_knee: {phi_k_st: -0.10710449039632697, dphi_k_st: 0.2353138596053713, bias: 0.08058852287662857}
      swing_knee: {phi_k_sw: 0.17616733889519537, dphi_k_sw: 0.05900091351628427, bias: -0.18869398634269}
      stance_ankle: {phi_b: -0.07249359307733486, phi_k_st: -0.0025016174881984767, phi_a_st: 0.14258429146436927, phi_a_sw: 0.1118055508724274, dphi_t_st: 0.005413919146632902, dphi_il: -0.010545174611047784, dphi_k_st: -0.05411512226055519, dphi_a_st: 0.025765741045007846, dphi_a_sw: 0.011277481701978953, bias: -0.5697720373708202}
      swing_ankle: {phi_a_sw: 0.09215411981658922, dphi_a_sw: -0.1217899272380106, bias: 0.0706051923519817}
      hip_adduction: {phi_a_st: 0.15916693695724346, dphi_a_st: -0.06735008570732948, phi_roll: 0.06383320623677606, phi_yaw: -0.12300203371662477, phi_add: 0.1871494142800314, dphi_roll: 0.2410363821211242, dphi_yaw: 0.0716410325031487, dphi_add: -0.1251002354009525, bias: 0.18010265592721106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8678170430275013, inter_leg: 0.977462301181307, stance_knee: 0.9889343039917778, swing_knee: 0.8196085378826362, stance_ankle: 1.0931874175324736, swing_ankle: 1.005467952376351, hip_adduction: 0.8763505186365464}
    pd_gains:
      upper_body: {kp: 36.93855539096143, kd: 1.140695254584441}
      inter_leg: {kp: 28.100968537920444, kd: 0.3015853813626121}
      stance_knee: {kp: 39.51099970215473, kd: 1.2984936009027197}
      swing_knee: {kp: 2.800152071326018, kd: 0.079225896138667}
      stance_ankle: {kp: 34.48158112892951, kd: 0.3719546335792231}
      swing_ankle: {kp: 6.8240623911459615, kd: 0.34830472248349514}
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
      upper_body: {phi_b: 0.055750145657328616, phi_a_st: -0.4451107844249667, dphi_b: -0.021730730286263752, dphi_k_st: 0.13314257823136433, dphi_k_sw: 0.003229789772656548, dphi_a_st: 0.0923964091083059, bias: -0.5023631749759914}
      inter_leg: {phi_t_st: 0.037422129641436194, phi_il: 0.06996330281989521, phi_k_st: 0.03960689911059133, phi_k_sw: -0.16963492013200587, phi_a_st: 0.1472087162304951, dphi_il: -0.25626110027800175, bias: 0.5427617327426733}
      stance_knee: {phi_k_st: -0.10080439426761044, dphi_k_st: 0.2251597697386401, bias: 0.07204081894339308}
      swing_knee: {phi_k_sw: 0.1334787947566169, dphi_k_sw: 0.06241507270162326, bias: -0.17857864460933617}
      stance_ankle: {phi_b: -0.06335066738835547, phi_k_st: -0.01610221694130876, phi_a_st: 0.16384211137142626, phi_a_sw: 0.107864184681562, dphi_t_st: -0.012553021656152156, dphi_il: -0.013749776338662652, dphi_k_st: -0.11129315025663923, dphi_a_st: 0.010092516341881254, dphi_a_sw: 0.03056655371151978, bias: -0.5741508547062932}
      swing_ankle: {phi_a_sw: 0.05711816009810245, dphi_a_sw: -0.13525010166686, bias: 0.08973281724961397}
      hip_adduction: {phi_a_st: 0.19143971643675622, dphi_a_st: -0.07731561431184145, phi_roll: 0.05401354118609478, phi_yaw: -0.11856381312446908, phi_add: 0.19384967889728266, dphi_roll: 0.23232244966677726, dphi_yaw: 0.0496341031856066, dphi_add: -0.11243373406004417, bias: 0.16306178000162055}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8376029259319443, inter_leg: 0.9490653765355345, stance_knee: 0.9978233912935324, swing_knee: 0.8160423381983785, stance_ankle: 1.0621377074642526, swing_ankle: 1.0182140689152006, hip_adduction: 0.897004357587823}
    pd_gains:
      upper_body: {kp: 36.94130516392573, kd: 1.0788405580757208}
      inter_leg: {kp: 28.114309807532152, kd: 0.25227216169012384}
      stance_knee: {kp: 39.595330515636235, kd: 1.2525729282144085}
      swing_knee: {kp: 2.7667994809227747, kd: 0.06754542650086279}
      stance_ankle: {kp: 34.499103315918475, kd: 0.3822269383680168}
      swing_ankle: {kp: 6.81020396685583, kd: 0.3953246361392582}
      hip_adduction: {kp: 15.412208399022905, kd: 1.0464430887123801}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058299056816902756, phi_a_st: -0.413024163416666, dphi_b: -0.047627737524485375, dphi_k_st: 0.05968717908031788, dphi_k_sw: -0.00615053895821945, dphi_a_st: 0.07546651709178563, bias: -0.5151195673651574}
      inter_leg: {phi_t_st: 0.040374391527347904, phi_il: 0.03774417376402398, phi_k_st: 0.02645980885064899, phi_k_sw: -0.14021109989191016, phi_a_st: 0.1448585627346036, dphi_il: -0.2738546936743575, bias: 0.5347459668088624}
      stance_knee: {phi_k_st: -0.10089339942244477, dphi_k_st: 0.2219182953172982, bias: 0.07112881825156213}
      swing_knee: {phi_k_sw: 0.1638488208567434, dphi_k_sw: 0.03851408510638895, bias: -0.1737652967888631}
      stance_ankle: {phi_b: -0.07548222985607918, phi_k_st: -0.009737925164602866, phi_a_st: 0.19349409303401455, phi_a_sw: 0.1621453664016822, dphi_t_st: -0.002619003192145265, dphi_il: -0.024935972651161917, dphi_k_st: -0.04671583095751323, dphi_a_st: 0.02814204321162344, dphi_a_sw: 0.01749460908513874, bias: -0.5620962929581972}
      swing_ankle: {phi_a_sw: 0.05420895218697775, dphi_a_sw: -0.10448364343432923, bias: 0.07426768750101043}
      hip_adduction: {phi_a_st: 0.16371500481793066, dphi_a_st: -0.04224834552836326, phi_roll: 0.058938447601279344, phi_yaw: -0.09679593779916613, phi_add: 0.19272122346136514, dphi_roll: 0.2332548488931459, dphi_yaw: 0.07443438445166224, dphi_add: -0.13526705736753272, bias: 0.2058210629996019}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8899029744974727, inter_leg: 0.9930398957084994, stance_knee: 0.9656701806575456, swing_knee: 0.8334774135641765, stance_ankle: 1.0866961467751033, swing_ankle: 1.0063092204872481, hip_adduction: 0.8254328826914425}
    pd_gains:
      upper_body: {kp: 36.9263177075203, kd: 1.148572111730049}
      inter_leg: {kp: 28.094289172294495, kd: 0.3071582596863893}
      stance_knee: {kp: 39.57792866848753, kd: 1.2656018673106573}
      swing_knee: {kp: 2.796973693901346, kd: 0.06019468802119602}
      stance_ankle: {kp: 34.492502103104655, kd: 0.3994332798441255}
      swing_ankle: {kp: 6.842353737903161, kd: 0.3672397108478091}
      hip_adduction: {kp: 15.417054143723105, kd: 1.02095309367484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06297228639037335, phi_a_st: -0.4488649661603426, dphi_b: -0.03792349507521037, dphi_k_st: 0.11312447856437892, dphi_k_sw: -0.01368110326315983, dphi_a_st: 0.0864932333229939, bias: -0.4950615395165445}
      inter_leg: {phi_t_st: 0.030762058351033048, phi_il: 0.06436779419670012, phi_k_st: 0.04499216473900785, phi_k_sw: -0.18885291262016415, phi_a_st: 0.16834950474378527, dphi_il: -0.27297088174598155, bias: 0.5372946835826834}
      stance_knee: {phi_k_st: -0.10035973912400568, dphi_k_st: 0.24172414785865345, bias: 0.07208249113264638}
      swing_knee: {phi_k_sw: 0.1271830893270213, dphi_k_sw: 0.05634513759770663, bias: -0.14928273351879326}
      stance_ankle: {phi_b: -0.07591466849354397, phi_k_st: -0.01395962517800153, phi_a_st: 0.13528689989703874, phi_a_sw: 0.1138264614942904, dphi_t_st: -0.0325858866473409, dphi_il: 0.005069453537042461, dphi_k_st: -0.045174927084758267, dphi_a_st: 0.01173003050011601, dphi_a_sw: 0.015346588527952534, bias: -0.5918098668211091}
      swing_ankle: {phi_a_sw: 0.04628251004256134, dphi_a_sw: -0.12394098925872792, bias: 0.07387909934032033}
      hip_adduction: {phi_a_st: 0.2020300913591947, dphi_a_st: -0.0800715970553201, phi_roll: 0.062163471618873076, phi_yaw: -0.1301680945662787, phi_add: 0.16981835191156386, dphi_roll: 0.21845983098100366, dphi_yaw: 0.05427415329813447, dphi_add: -0.15741084083148768, bias: 0.1697778190299305}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8938374557758649, inter_leg: 0.9447779928189158, stance_knee: 1.0141995663157437, swing_knee: 0.8299938043219813, stance_ankle: 1.0731930927595539, swing_ankle: 1.0175221478423007, hip_adduction: 0.9099019992241572}
    pd_gains:
      upper_body: {kp: 36.889013492511275, kd: 1.126259555917826}
      inter_leg: {kp: 28.109442130013996, kd: 0.2662034593182134}
      stance_knee: {kp: 39.57278412496006, kd: 1.2667046547479486}
      swing_knee: {kp: 2.791319580227641, kd: 0.055858769369548165}
      stance_ankle: {kp: 34.480173439626746, kd: 0.39845248005132244}
      swing_ankle: {kp: 6.877679875257314, kd: 0.3567039792090088}
      hip_adduction: {kp: 15.40342356511646, kd: 1.042276116415902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058708978051547456, phi_a_st: -0.44544386637450895, dphi_b: -0.06283094377561195, dphi_k_st: 0.08664930526685909, dphi_k_sw: -0.0008374190988077145, dphi_a_st: 0.07548674911636526, bias: -0.517837804050304}
      inter_leg: {phi_t_st: 0.027670670267779158, phi_il: 0.06487165432451229, phi_k_st: 0.026561034918471015, phi_k_sw: -0.13586529968116282, phi_a_st: 0.14027712981784735, dphi_il: -0.2583507141934664, bias: 0.5136771816217615}
      stance_knee: {phi_k_st: -0.08115755821015144, dphi_k_st: 0.2235985110684286, bias: 0.07659914291330139}
      swing_knee: {phi_k_sw: 0.1571452524419175, dphi_k_sw: 0.06911638276974971, bias: -0.17294968910905312}
      stance_ankle: {phi_b: -0.08217670040520124, phi_k_st: -0.014251639440263832, phi_a_st: 0.1804063134489301, phi_a_sw: 0.11247028120281748, dphi_t_st: -0.010137254472798046, dphi_il: -0.02524509900051683, dphi_k_st: -0.12839285380871465, dphi_a_st: 0.022250227719087197, dphi_a_sw: 0.02183321253215028, bias: -0.5758185644008393}
      swing_ankle: {phi_a_sw: 0.1061385450611793, dphi_a_sw: -0.11737302137476056, bias: 0.05760059374445362}
      hip_adduction: {phi_a_st: 0.1627765888560698, dphi_a_st: -0.05358459213805302, phi_roll: 0.0659693761803217, phi_yaw: -0.09699868734010045, phi_add: 0.18578799941750826, dphi_roll: 0.21616814881160684, dphi_yaw: 0.0657361894213622, dphi_add: -0.13986586452163777, bias: 0.16613201132765054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.871707365851026, inter_leg: 0.9856256065179568, stance_knee: 0.9681823840537014, swing_knee: 0.8266514672824885, stance_ankle: 1.0810354390955599, swing_ankle: 1.0062775074580237, hip_adduction: 0.9005529571116816}
    pd_gains:
      upper_body: {kp: 36.945275516710616, kd: 1.1030464938249334}
      inter_leg: {kp: 28.120025168632573, kd: 0.2897587433404929}
      stance_knee: {kp: 39.57433100359106, kd: 1.2904086107735602}
      swing_knee: {kp: 2.7978278172788813, kd: 0.0753794119356361}
      stance_ankle: {kp: 34.50252719621844, kd: 0.3766369210129789}
      swing_ankle: {kp: 6.831799757039376, kd: 0.3389789080324279}
      hip_adduction: {kp: 15.377519522814792, kd: 1.0200120357091476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04441734510172158, phi_a_st: -0.40062249332487737, dphi_b: -0.0170913691328845, dphi_k_st: 0.11691169424370955, dphi_k_sw: 0.00820526695062896, dphi_a_st: 0.07697587400491963, bias: -0.5009478122164381}
      inter_leg: {phi_t_st: 0.03138167374832837, phi_il: 0.051501374565545086, phi_k_st: 0.035571241705101495, phi_k_sw: -0.16163099679281034, phi_a_st: 0.14588080914431864, dphi_il: -0.24997473897064645, bias: 0.5320164985570544}
      stance_knee: {phi_k_st: -0.07022605300796271, dphi_k_st: 0.2266064087637044, bias: 0.054624354522210365}
      swing_knee: {phi_k_sw: 0.1878255507475686, dphi_k_sw: 0.05174137161293492, bias: -0.19383946883391517}
      stance_ankle: {phi_b: -0.06658077804637275, phi_k_st: -0.0004100133375291412, phi_a_st: 0.14165576593458343, phi_a_sw: 0.16233430528081483, dphi_t_st: -0.004125734079302801, dphi_il: 0.02447373440764867, dphi_k_st: -0.05335110954852166, dphi_a_st: 0.01657791979118299, dphi_a_sw: 0.01605688417877433, bias: -0.576350566438231}
      swing_ankle: {phi_a_sw: 0.02252297555770115, dphi_a_sw: -0.12118975032580867, bias: 0.061730233256885016}
      hip_adduction: {phi_a_st: 0.16451719987279453, dphi_a_st: -0.08293088156409223, phi_roll: 0.07148981777401067, phi_yaw: -0.10681202105762773, phi_add: 0.1646432280980393, dphi_roll: 0.2413500679474284, dphi_yaw: 0.07127754898170983, dphi_add: -0.1365870661003317, bias: 0.18153393753085756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8961293163218315, inter_leg: 0.988731572953655, stance_knee: 0.9887486982483363, swing_knee: 0.8137395767293738, stance_ankle: 1.0777438123276628, swing_ankle: 1.0209989399389068, hip_adduction: 0.8172564210295615}
    pd_gains:
      upper_body: {kp: 36.88490241898892, kd: 1.140127875915214}
      inter_leg: {kp: 28.102866266002685, kd: 0.307411840147608}
      stance_knee: {kp: 39.587919619923746, kd: 1.3128264250076707}
      swing_knee: {kp: 2.7953757653971776, kd: 0.07271489008139866}
      stance_ankle: {kp: 34.49279872312367, kd: 0.4082516308023509}
      swing_ankle: {kp: 6.821577519021548, kd: 0.3606835019212325}
      hip_adduction: {kp: 15.407158260374727, kd: 1.045411163664882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060827685910624145, phi_a_st: -0.4357532884737379, dphi_b: -0.02717100890411299, dphi_k_st: 0.11773166848820314, dphi_k_sw: 0.007729475536976507, dphi_a_st: 0.08887127219248704, bias: -0.5068032301783184}
      inter_leg: {phi_t_st: 0.022886044931120918, phi_il: 0.0368295907511055, phi_k_st: 0.03258593109160218, phi_k_sw: -0.15333756831569212, phi_a_st: 0.13136644173090997, dphi_il: -0.2741605172776269, bias: 0.5164125344803063}
      stance_knee: {phi_k_st: -0.08331397196450183, dphi_k_st: 0.2365690548816337, bias: 0.07387815079302294}
      swing_knee: {phi_k_sw: 0.15221254343352814, dphi_k_sw: 0.0385444729282317, bias: -0.13672123362746322}
      stance_ankle: {phi_b: -0.06070092654857254, phi_k_st: -0.005062312527789044, phi_a_st: 0.16550825544650785, phi_a_sw: 0.12011290312163227, dphi_t_st: 0.030415114861256885, dphi_il: -0.011472312763154142, dphi_k_st: -0.04509245100818074, dphi_a_st: 0.014496452355205084, dphi_a_sw: 0.002635788654178994, bias: -0.5559458053808708}
      swing_ankle: {phi_a_sw: 0.05060476064616308, dphi_a_sw: -0.14066870118176258, bias: 0.10549933135018202}
      hip_adduction: {phi_a_st: 0.18291365932894477, dphi_a_st: -0.05459459418484093, phi_roll: 0.04049226433248608, phi_yaw: -0.11292236835260254, phi_add: 0.18455372202242926, dphi_roll: 0.21608900900259023, dphi_yaw: 0.07085463759215822, dphi_add: -0.1278581720080705, bias: 0.20992272995623162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8421369563543423, inter_leg: 0.9483762881192501, stance_knee: 0.9973499866630636, swing_knee: 0.8161763117660182, stance_ankle: 1.0728238818650895, swing_ankle: 1.012771460877315, hip_adduction: 0.897994163517156}
    pd_gains:
      upper_body: {kp: 36.94057269434053, kd: 1.085570853673095}
      inter_leg: {kp: 28.119435402335803, kd: 0.25032413346688553}
      stance_knee: {kp: 39.588998019894255, kd: 1.2385887424056348}
      swing_knee: {kp: 2.753232676549433, kd: 0.07036487369038029}
      stance_ankle: {kp: 34.50025995506185, kd: 0.3877159353161115}
      swing_ankle: {kp: 6.804422224400935, kd: 0.3907254018912743}
      hip_adduction: {kp: 15.412654813465496, kd: 1.0447028612148725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05712950584922281, phi_a_st: -0.40338047196898064, dphi_b: -0.05491037048054658, dphi_k_st: 0.054907605073381945, dphi_k_sw: -0.006667333183221101, dphi_a_st: 0.07857096363184048, bias: -0.5147176769868905}
      inter_leg: {phi_t_st: 0.03170976545726238, phi_il: 0.03297194180755149, phi_k_st: 0.02621840529098947, phi_k_sw: -0.14520922220955557, phi_a_st: 0.15979574811813388, dphi_il: -0.26577546135577074, bias: 0.5395455821182509}
      stance_knee: {phi_k_st: -0.10687436179111816, dphi_k_st: 0.21212835758324156, bias: 0.07038830719114116}
      swing_knee: {phi_k_sw: 0.16984379123591783, dphi_k_sw: 0.038762377323653514, bias: -0.17411001936727075}
      stance_ankle: {phi_b: -0.08605694611640398, phi_k_st: -0.004665524373390949, phi_a_st: 0.19912738257978826, phi_a_sw: 0.14777252909158042, dphi_t_st: -0.008512602923300153, dphi_il: -0.019454558239335503, dphi_k_st: -0.047268814148310856, dphi_a_st: 0.017309029569915417, dphi_a_sw: 0.017687677332482478, bias: -0.5492208190661977}
      swing_ankle: {phi_a_sw: 0.061856020940033986, dphi_a_sw: -0.10261988256005783, bias: 0.06926986296562763}
      hip_adduction: {phi_a_st: 0.16281498167061398, dphi_a_st: -0.04265161929227433, phi_roll: 0.05770438582809684, phi_yaw: -0.09847164941445148, phi_add: 0.18550141097237655, dphi_roll: 0.23357634517426418, dphi_yaw: 0.07499100629897403, dphi_add: -0.13545891781182756, bias: 0.20232962006035707}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8827507645142757, inter_leg: 0.9609292464408478, stance_knee: 0.9946576065378405, swing_knee: 0.8199220835291484, stance_ankle: 1.0775689889885232, swing_ankle: 1.0353559532774577, hip_adduction: 0.821439228546821}
    pd_gains:
      upper_body: {kp: 36.914625885880916, kd: 1.0693279783054233}
      inter_leg: {kp: 28.102645738890423, kd: 0.2591019679557762}
      stance_knee: {kp: 39.58096106007951, kd: 1.2633967749424537}
      swing_knee: {kp: 2.788934776916193, kd: 0.07186189888655097}
      stance_ankle: {kp: 34.476950190931426, kd: 0.40831211042564}
      swing_ankle: {kp: 6.8693279376003415, kd: 0.3509889660077943}
      hip_adduction: {kp: 15.413134988857296, kd: 1.0577887514745141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05039014192569737, phi_a_st: -0.4293316718343348, dphi_b: -0.0167536226861621, dphi_k_st: 0.09282783972636494, dphi_k_sw: -0.01211800744550224, dphi_a_st: 0.09250787619866804, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.034970035064208746, phi_il: 0.06813234637517482, phi_k_st: 0.005357141125624918, phi_k_sw: -0.12675957080460068, phi_a_st: 0.1321293188939208, dphi_il: -0.22106168269191995, bias: 0.5322154403399607}
      stance_knee: {phi_k_st: -0.07016971794685697, dphi_k_st: 0.23602560307789325, bias: 0.06666746017067574}
      swing_knee: {phi_k_sw: 0.14615687338685582, dphi_k_sw: 0.06073667982271845, bias: -0.13792550836815612}
      stance_ankle: {phi_b: -0.07276431990845879, phi_k_st: -0.012620080265202442, phi_a_st: 0.1496227457016201, phi_a_sw: 0.15029048297918476, dphi_t_st: 0.0018129616532095577, dphi_il: 0.001212456135409103, dphi_k_st: -0.05405373361260352, dphi_a_st: -0.000149297153099256, dphi_a_sw: 0.008729143753168144, bias: -0.572543209729897}
      swing_ankle: {phi_a_sw: 0.016332828331127456, dphi_a_sw: -0.13510551549125513, bias: 0.06921325139826509}
      hip_adduction: {phi_a_st: 0.16626202742013688, dphi_a_st: -0.059784221860808236, phi_roll: 0.054387594156440434, phi_yaw: -0.10900436328991865, phi_add: 0.1841550119638104, dphi_roll: 0.21639831363070425, dphi_yaw: 0.0721883769880843, dphi_add: -0.13502136455516753, bias: 0.20653096144000746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8833673271218305, inter_leg: 0.9593977924263493, stance_knee: 0.9639464501564818, swing_knee: 0.8126297372239613, stance_ankle: 1.0923179546706212, swing_ankle: 1.0101500406546642, hip_adduction: 0.8301182234905796}
    pd_gains:
      upper_body: {kp: 36.92462736671537, kd: 1.1326654965085652}
      inter_leg: {kp: 28.109848989876543, kd: 0.28660496037137406}
      stance_knee: {kp: 39.57781016575214, kd: 1.2944901956108745}
      swing_knee: {kp: 2.802021671350541, kd: 0.06652039436880564}
      stance_ankle: {kp: 34.48805087733272, kd: 0.38382959363776475}
      swing_ankle: {kp: 6.826832322901743, kd: 0.3746305119986089}
      hip_adduction: {kp: 15.378890656497873, kd: 1.0202282048885716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05561961486293467, phi_a_st: -0.3918131529013644, dphi_b: -0.010667236358377978, dphi_k_st: 0.12573793319456852, dphi_k_sw: -0.0006606501767122182, dphi_a_st: 0.07964983928232765, bias: -0.4986126839127322}
      inter_leg: {phi_t_st: 0.026592368016923478, phi_il: 0.06374048512306808, phi_k_st: 0.016196739860452638, phi_k_sw: -0.11945392865658314, phi_a_st: 0.14978263586238774, dphi_il: -0.2623785624167872, bias: 0.5341651748974117}
      stance_knee: {phi_k_st: -0.07859140769831194, dphi_k_st: 0.2347197912654901, bias: 0.05685314169852183}
      swing_knee: {phi_k_sw: 0.14627858283971457, dphi_k_sw: 0.05466150127045765, bias: -0.1435143959003056}
      stance_ankle: {phi_b: -0.07575745531195749, phi_k_st: -0.009636220482625286, phi_a_st: 0.13305758007819843, phi_a_sw: 0.15404735072474474, dphi_t_st: 0.016350852594773525, dphi_il: 0.015361644749183957, dphi_k_st: -0.04857962681710823, dphi_a_st: 0.01718576531342152, dphi_a_sw: 0.005647411820007503, bias: -0.5676315291448337}
      swing_ankle: {phi_a_sw: 0.018699688670490523, dphi_a_sw: -0.1077303087868032, bias: 0.06885089631428007}
      hip_adduction: {phi_a_st: 0.16973381019162126, dphi_a_st: -0.08485929602730644, phi_roll: 0.045976990820150214, phi_yaw: -0.09952596020114984, phi_add: 0.16589824814125043, dphi_roll: 0.2365121179408946, dphi_yaw: 0.07423276055448859, dphi_add: -0.13850862690641855, bias: 0.19959515642057468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8807459035110371, inter_leg: 0.9608527779353349, stance_knee: 0.9809512977708592, swing_knee: 0.8299970146343583, stance_ankle: 1.0791500635588385, swing_ankle: 1.0078176453655763, hip_adduction: 0.8303360825074351}
    pd_gains:
      upper_body: {kp: 36.908488140347075, kd: 1.1352653811428373}
      inter_leg: {kp: 28.098396091512143, kd: 0.2945027720428357}
      stance_knee: {kp: 39.57550590159446, kd: 1.2613268533802615}
      swing_knee: {kp: 2.8022865629634834, kd: 0.06890384967112569}
      stance_ankle: {kp: 34.477054559491854, kd: 0.3723974820805476}
      swing_ankle: {kp: 6.820026977463329, kd: 0.3773473506921046}
      hip_adduction: {kp: 15.376755589452722, kd: 1.024671093547851}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04508496972078284, phi_a_st: -0.44800548659479783, dphi_b: -0.03421282814419051, dphi_k_st: 0.04559094683830659, dphi_k_sw: 0.012255055447039354, dphi_a_st: 0.0745058810085087, bias: -0.5003579935245961}
      inter_leg: {phi_t_st: 0.034185611068843505, phi_il: 0.043386086971723116, phi_k_st: 0.008015337711626009, phi_k_sw: -0.19222316095212363, phi_a_st: 0.15201081413999262, dphi_il: -0.2583057631104617, bias: 0.5459612619841226}
      stance_knee: {phi_k_st: -0.10965531800970126, dphi_k_st: 0.24869886221311727, bias: 0.07105009185255823}
      swing_knee: {phi_k_sw: 0.13883855754660748, dphi_k_sw: 0.04901711417296391, bias: -0.14345247530581004}
      stance_ankle: {phi_b: -0.07877783409035008, phi_k_st: -0.01937438586904719, phi_a_st: 0.15028725970227044, phi_a_sw: 0.16200588773866362, dphi_t_st: -0.022195083389512028, dphi_il: 0.0055927647716384424, dphi_k_st: -0.039704883025848424, dphi_a_st: -0.004763275085559246, dphi_a_sw: 0.025955618610174702, bias: -0.5827590388590429}
      swing_ankle: {phi_a_sw: 0.021244277883846845, dphi_a_sw: -0.11192117634739059, bias: 0.06376042194986936}
      hip_adduction: {phi_a_st: 0.19414417035255754, dphi_a_st: -0.0955629310228657, phi_roll: 0.058149804922284776, phi_yaw: -0.1116468118643426, phi_add: 0.1505485851465556, dphi_roll: 0.230358678315464, dphi_yaw: 0.047527593696479596, dphi_add: -0.14205837726322368, bias: 0.21549498379425902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8565173695801693, inter_leg: 0.9853824940361794, stance_knee: 1.00438927175153, swing_knee: 0.849145568199642, stance_ankle: 1.088442226466962, swing_ankle: 1.0106184544286072, hip_adduction: 0.8005397355284471}
    pd_gains:
      upper_body: {kp: 36.93202626519611, kd: 1.0598665994587488}
      inter_leg: {kp: 28.136504249884155, kd: 0.3166528761821173}
      stance_knee: {kp: 39.5943142810653, kd: 1.2948106507406707}
      swing_knee: {kp: 2.799289308835733, kd: 0.0464016038546069}
      stance_ankle: {kp: 34.48175720419611, kd: 0.40532175303749823}
      swing_ankle: {kp: 6.858396417194702, kd: 0.37150593345990174}
      hip_adduction: {kp: 15.405529814198438, kd: 1.0446104735325044}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05298842446471828, phi_a_st: -0.4252476048647532, dphi_b: -0.029776146723488765, dphi_k_st: 0.0681170742873532, dphi_k_sw: -0.01052737951992535, dphi_a_st: 0.10579708942115584, bias: -0.507389396292171}
      inter_leg: {phi_t_st: 0.005227241658191822, phi_il: 0.026257888290745834, phi_k_st: 0.03174407244546073, phi_k_sw: -0.14928097444821825, phi_a_st: 0.15225146019307634, dphi_il: -0.26962755061333654, bias: 0.5227787001011962}
      stance_knee: {phi_k_st: -0.07862002812546501, dphi_k_st: 0.22886124824142814, bias: 0.07800602199613482}
      swing_knee: {phi_k_sw: 0.14103551038531684, dphi_k_sw: 0.05496330367764375, bias: -0.1911349956658169}
      stance_ankle: {phi_b: -0.054472046584306655, phi_k_st: -0.0038755945009664597, phi_a_st: 0.13624703683924988, phi_a_sw: 0.1213729030333863, dphi_t_st: -0.00459406234523233, dphi_il: 0.005328745168825039, dphi_k_st: -0.060418501475357565, dphi_a_st: -0.004432163699916297, dphi_a_sw: 0.03179067102352424, bias: -0.5834773159163579}
      swing_ankle: {phi_a_sw: 0.05449946703779885, dphi_a_sw: -0.1230150635954438, bias: 0.08420818875286003}
      hip_adduction: {phi_a_st: 0.1770167819916822, dphi_a_st: -0.0564045355473849, phi_roll: 0.07248630511045065, phi_yaw: -0.1215309861506365, phi_add: 0.1843156866772891, dphi_roll: 0.22630166176050082, dphi_yaw: 0.057024318577375846, dphi_add: -0.1209314083544722, bias: 0.1697239741522259}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8405824527106838, inter_leg: 0.9759963502022909, stance_knee: 0.9722819547396531, swing_knee: 0.8262611206141995, stance_ankle: 1.0811902327759313, swing_ankle: 1.0046175596077227, hip_adduction: 0.8567924198491692}
    pd_gains:
      upper_body: {kp: 36.9379449393902, kd: 1.1301355324427638}
      inter_leg: {kp: 28.119884569142137, kd: 0.2936395759678011}
      stance_knee: {kp: 39.57403418355185, kd: 1.308287120797857}
      swing_knee: {kp: 2.7692336534908355, kd: 0.0506225777906385}
      stance_ankle: {kp: 34.460554559326695, kd: 0.3863005366309897}
      swing_ankle: {kp: 6.828897615926455, kd: 0.36846259431024847}
      hip_adduction: {kp: 15.383803058464805, kd: 1.0471950964073984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05519539427240363, phi_a_st: -0.42696023760718654, dphi_b: -0.040615991487672684, dphi_k_st: 0.13630064635250683, dphi_k_sw: 0.011965213490278799, dphi_a_st: 0.07992632670945546, bias: -0.5125880063864401}
      inter_leg: {phi_t_st: 0.044479540592345164, phi_il: 0.05130950726868062, phi_k_st: 0.045930787729728015, phi_k_sw: -0.14693928548586882, phi_a_st: 0.1418649391031664, dphi_il: -0.2773337008661992, bias: 0.5460299153240975}
      stance_knee: {phi_k_st: -0.07698036237705252, dphi_k_st: 0.23046266113153066, bias: 0.07644890596427967}
      swing_knee: {phi_k_sw: 0.16281907267661883, dphi_k_sw: 0.028985198567377402, bias: -0.13407793329475054}
      stance_ankle: {phi_b: -0.04524617859747583, phi_k_st: -0.0016083088242332894, phi_a_st: 0.16101019826624388, phi_a_sw: 0.14289463494920632, dphi_t_st: -0.003185393556899111, dphi_il: -0.006049577083905655, dphi_k_st: -0.05681450266290882, dphi_a_st: -0.003556550818688199, dphi_a_sw: 0.009093300605164455, bias: -0.5758990712883316}
      swing_ankle: {phi_a_sw: 0.0313440165495296, dphi_a_sw: -0.12974426118648424, bias: 0.08168633422619999}
      hip_adduction: {phi_a_st: 0.17935175507613144, dphi_a_st: -0.08652190343409827, phi_roll: 0.047732130612591156, phi_yaw: -0.10617771172313374, phi_add: 0.15694811734414948, dphi_roll: 0.2415486259268349, dphi_yaw: 0.06042789382225323, dphi_add: -0.14017772463662032, bias: 0.21695017422687557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.886606503409595, inter_leg: 0.9622833801510321, stance_knee: 1.002596066858288, swing_knee: 0.8600571014171886, stance_ankle: 1.0924494783531447, swing_ankle: 1.0097073334164517, hip_adduction: 0.8810253447542534}
    pd_gains:
      upper_body: {kp: 36.90355913159957, kd: 1.1102726302043238}
      inter_leg: {kp: 28.104418456503186, kd: 0.31628915769871324}
      stance_knee: {kp: 39.5982883698092, kd: 1.2677923744148551}
      swing_knee: {kp: 2.8046320508739737, kd: 0.0650428808040206}
      stance_ankle: {kp: 34.49071467571378, kd: 0.4005717535436349}
      swing_ankle: {kp: 6.858076218248351, kd: 0.35894491113861005}
      hip_adduction: {kp: 15.414582035354341, kd: 1.0618268632986183}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054553937096218405, phi_a_st: -0.41163920654717645, dphi_b: -0.011192812673171626, dphi_k_st: 0.06352561677336338, dphi_k_sw: -0.011171009093458454, dphi_a_st: 0.10164496860004432, bias: -0.49938533714188876}
      inter_leg: {phi_t_st: 0.007332937328580927, phi_il: 0.059945921932123204, phi_k_st: 0.037141874538340065, phi_k_sw: -0.1525954666509021, phi_a_st: 0.12033646596817608, dphi_il: -0.2738438936019811, bias: 0.5230556289445436}
      stance_knee: {phi_k_st: -0.08053008157237976, dphi_k_st: 0.2393773600103341, bias: 0.051795454467800234}
      swing_knee: {phi_k_sw: 0.14599868180739, dphi_k_sw: 0.06598682866520464, bias: -0.17942427933748373}
      stance_ankle: {phi_b: -0.0866028720174743, phi_k_st: 0.009529078790009806, phi_a_st: 0.13805464588251684, phi_a_sw: 0.1456590563648294, dphi_t_st: -0.009206890328220389, dphi_il: 0.01503587161788514, dphi_k_st: -0.05729090585326928, dphi_a_st: -0.0010893674007835382, dphi_a_sw: 0.026558392841817286, bias: -0.578581979362976}
      swing_ankle: {phi_a_sw: 0.04307596238072793, dphi_a_sw: -0.12843501999199855, bias: 0.06944160080455197}
      hip_adduction: {phi_a_st: 0.1445937524939148, dphi_a_st: -0.05738962172676587, phi_roll: 0.06741274886676966, phi_yaw: -0.07957554411145162, phi_add: 0.16262729717784163, dphi_roll: 0.2223369856605688, dphi_yaw: 0.07443211524251776, dphi_add: -0.1211342302209283, bias: 0.20474582818429524}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8890089018550227, inter_leg: 0.946808572693898, stance_knee: 0.9995639107894717, swing_knee: 0.8173833330742204, stance_ankle: 1.0776990423218742, swing_ankle: 1.021908763731113, hip_adduction: 0.9146883129997869}
    pd_gains:
      upper_body: {kp: 36.884095332934926, kd: 1.1409868215365915}
      inter_leg: {kp: 28.108568741001505, kd: 0.2660058739619142}
      stance_knee: {kp: 39.573357594323, kd: 1.2638975399251027}
      swing_knee: {kp: 2.7945607383608513, kd: 0.06630565092599162}
      stance_ankle: {kp: 34.49488140163618, kd: 0.4041096054028566}
      swing_ankle: {kp: 6.88288586759132, kd: 0.35909700211027956}
      hip_adduction: {kp: 15.401356131738279, kd: 1.0483157555619613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05603131173006908, phi_a_st: -0.4423709040342163, dphi_b: -0.05892147415145024, dphi_k_st: 0.08105234762092162, dphi_k_sw: -0.004251364207428936, dphi_a_st: 0.07533652023237691, bias: -0.5157534646214559}
      inter_leg: {phi_t_st: 0.029147166067282296, phi_il: 0.08120269243427626, phi_k_st: 0.02997604859536384, phi_k_sw: -0.13108672570704416, phi_a_st: 0.14037235695608924, dphi_il: -0.2605420728819962, bias: 0.5162780644645163}
      stance_knee: {phi_k_st: -0.07893644100896195, dphi_k_st: 0.2312363900291748, bias: 0.0739959256459861}
      swing_knee: {phi_k_sw: 0.16157267812069628, dphi_k_sw: 0.05549924520408351, bias: -0.17045056527289215}
      stance_ankle: {phi_b: -0.07576828269331251, phi_k_st: -0.009490995861662799, phi_a_st: 0.17800805523547658, phi_a_sw: 0.11975057681141148, dphi_t_st: -0.0010778173005556455, dphi_il: -0.031198195650533177, dphi_k_st: -0.12569249395609536, dphi_a_st: 0.017332147345191756, dphi_a_sw: 0.006595343624333065, bias: -0.573087454681337}
      swing_ankle: {phi_a_sw: 0.0962207268408278, dphi_a_sw: -0.1163939928044637, bias: 0.0719091942933744}
      hip_adduction: {phi_a_st: 0.16235431254509675, dphi_a_st: -0.06370315024110491, phi_roll: 0.05561775773520901, phi_yaw: -0.0998630480958175, phi_add: 0.18239123741108543, dphi_roll: 0.22083819582589748, dphi_yaw: 0.06869771458505515, dphi_add: -0.1334073961037882, bias: 0.15925830601066748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.863622996794398, inter_leg: 0.9849533456512468, stance_knee: 0.9991897502302846, swing_knee: 0.8105769752013964, stance_ankle: 1.096593594465172, swing_ankle: 1.0382035844976412, hip_adduction: 0.805840800122918}
    pd_gains:
      upper_body: {kp: 36.92593469377264, kd: 1.0721258620184415}
      inter_leg: {kp: 28.116017594726245, kd: 0.3056625373395038}
      stance_knee: {kp: 39.58552163861695, kd: 1.2918194908371043}
      swing_knee: {kp: 2.795354109890607, kd: 0.07794126653224079}
      stance_ankle: {kp: 34.49724898108025, kd: 0.4076626210350632}
      swing_ankle: {kp: 6.85540160408575, kd: 0.3494755993282892}
      hip_adduction: {kp: 15.417361225276734, kd: 1.0446257200424947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055754564759782174, phi_a_st: -0.40260208509915946, dphi_b: -0.01959369538169952, dphi_k_st: 0.13394156911034086, dphi_k_sw: -0.010602008080981265, dphi_a_st: 0.09350657171334796, bias: -0.5110722008581822}
      inter_leg: {phi_t_st: 0.027696520090733676, phi_il: 0.06390891125451527, phi_k_st: 0.049392086654992055, phi_k_sw: -0.126793510701571, phi_a_st: 0.15487844112838636, dphi_il: -0.2770679449579555, bias: 0.5226839830178194}
      stance_knee: {phi_k_st: -0.05868209892760086, dphi_k_st: 0.22914501219395164, bias: 0.051699527115949544}
      swing_knee: {phi_k_sw: 0.1351157527227041, dphi_k_sw: 0.03237460601878651, bias: -0.13962662595673553}
      stance_ankle: {phi_b: -0.07456251125097967, phi_k_st: 0.0013596322683076488, phi_a_st: 0.1350743054084969, phi_a_sw: 0.128231455763481, dphi_t_st: 0.0030808323725601615, dphi_il: 0.020623446554960543, dphi_k_st: -0.06947924640683098, dphi_a_st: 0.004865424526194604, dphi_a_sw: 0.0042384634588287185, bias: -0.5838696516303884}
      swing_ankle: {phi_a_sw: 0.023113945660393348, dphi_a_sw: -0.13073546235813824, bias: 0.06836609628308694}
      hip_adduction: {phi_a_st: 0.15983183496464384, dphi_a_st: -0.06713955137311761, phi_roll: 0.06397796456373857, phi_yaw: -0.12223655459457106, phi_add: 0.15596475797338094, dphi_roll: 0.21924101448224023, dphi_yaw: 0.0735046250578805, dphi_add: -0.12056715747407482, bias: 0.20774938462564121}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.835390980204046, inter_leg: 0.9617440687207525, stance_knee: 1.0040173339684648, swing_knee: 0.8463185736190546, stance_ankle: 1.076499307607679, swing_ankle: 1.0556437224956439, hip_adduction: 0.8509278556727621}
    pd_gains:
      upper_body: {kp: 36.90268812915921, kd: 1.1106800994420056}
      inter_leg: {kp: 28.095376614759036, kd: 0.29991735539614145}
      stance_knee: {kp: 39.5838506647109, kd: 1.3039116646079878}
      swing_knee: {kp: 2.7632344237467743, kd: 0.07877485882154277}
      stance_ankle: {kp: 34.44384562960421, kd: 0.3733489132007764}
      swing_ankle: {kp: 6.82799406162877, kd: 0.37427754559010884}
      hip_adduction: {kp: 15.40638141816528, kd: 1.0350295339052802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05316656381013398, phi_a_st: -0.44220088785000905, dphi_b: -0.02980329193860733, dphi_k_st: 0.12462127673246759, dphi_k_sw: -0.010516183185993098, dphi_a_st: 0.09353749435696658, bias: -0.509225310646302}
      inter_leg: {phi_t_st: 0.04747138029473441, phi_il: 0.03316684923615465, phi_k_st: 0.02424325406574626, phi_k_sw: -0.16359668669121208, phi_a_st: 0.12400359657166293, dphi_il: -0.24928245655961961, bias: 0.5581611371313736}
      stance_knee: {phi_k_st: -0.06039392838255417, dphi_k_st: 0.2184593349133028, bias: 0.07307652107595923}
      swing_knee: {phi_k_sw: 0.17378162984389806, dphi_k_sw: 0.0550973348583123, bias: -0.17507235951138514}
      stance_ankle: {phi_b: -0.06985801644133716, phi_k_st: -0.006001610285006891, phi_a_st: 0.14478385428528348, phi_a_sw: 0.10048149782706207, dphi_t_st: -0.004878699568913336, dphi_il: -0.014213284323896276, dphi_k_st: -0.04437283973253339, dphi_a_st: 0.0035193656060154236, dphi_a_sw: 0.01403139798654322, bias: -0.5773847200633994}
      swing_ankle: {phi_a_sw: 0.0056218888973075705, dphi_a_sw: -0.1274896826829167, bias: 0.0782689539807293}
      hip_adduction: {phi_a_st: 0.13955319730284732, dphi_a_st: -0.08123733579925937, phi_roll: 0.06707101674658347, phi_yaw: -0.09936799363238061, phi_add: 0.18147633222547277, dphi_roll: 0.22466683121531805, dphi_yaw: 0.028997598439545417, dphi_add: -0.17051112261966794, bias: 0.17484448416226625}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9802867620341343, stance_knee: 0.994490953359551, swing_knee: 0.8195638591873307, stance_ankle: 1.0857074906013138, swing_ankle: 1.0211686910601352, hip_adduction: 0.8121533000819467}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.0613819772245912}
      inter_leg: {kp: 28.110598631066246, kd: 0.3106077498517483}
      stance_knee: {kp: 39.590710578210135, kd: 1.3072213499438534}
      swing_knee: {kp: 2.7841559817761548, kd: 0.07292238530041642}
      stance_ankle: {kp: 34.486888881130746, kd: 0.4186489784565031}
      swing_ankle: {kp: 6.818987654447888, kd: 0.3713095615293641}
      hip_adduction: {kp: 15.412412881847937, kd: 1.0491501917466277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054871294048989855, phi_a_st: -0.42732076551127457, dphi_b: -0.019942066945018426, dphi_k_st: 0.1247336821768154, dphi_k_sw: -0.014099868993115779, dphi_a_st: 0.0870817081893365, bias: -0.5096253944192212}
      inter_leg: {phi_t_st: 0.03761710506935693, phi_il: 0.04311622456152457, phi_k_st: 0.028328774072248417, phi_k_sw: -0.14234454882693154, phi_a_st: 0.1377802062814363, dphi_il: -0.2738427304117413, bias: 0.5145112788098455}
      stance_knee: {phi_k_st: -0.08425278090753457, dphi_k_st: 0.2119686479454316, bias: 0.0742507261345405}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.026582661135556924, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.07499733711318075, phi_k_st: -0.03155500837926532, phi_a_st: 0.1746756584983602, phi_a_sw: 0.12250002238246895, dphi_t_st: 0.025564312028147445, dphi_il: -0.008215622108573104, dphi_k_st: -0.069015957488956, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.00551140711474481, bias: -0.5661716079335744}
      swing_ankle: {phi_a_sw: 0.04242083141948538, dphi_a_sw: -0.12254721939443887, bias: 0.07621590103259039}
      hip_adduction: {phi_a_st: 0.18076294226017003, dphi_a_st: -0.07916594771025365, phi_roll: 0.04534553835534226, phi_yaw: -0.10543850546774744, phi_add: 0.17075091578553933, dphi_roll: 0.23288930653301512, dphi_yaw: 0.06029235815594672, dphi_add: -0.13717571304415332, bias: 0.21329859351749775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8466549967693817, inter_leg: 0.969822686916062, stance_knee: 0.9979112221174715, swing_knee: 0.8195638591873307, stance_ankle: 1.0849326030793738, swing_ankle: 1.0266278774561148, hip_adduction: 0.8553203284393684}
    pd_gains:
      upper_body: {kp: 36.935513187675426, kd: 1.0613819772245912}
      inter_leg: {kp: 28.117465429795427, kd: 0.2941398508332661}
      stance_knee: {kp: 39.57182496257589, kd: 1.3072213499438534}
      swing_knee: {kp: 2.7602758347567757, kd: 0.06195824977056141}
      stance_ankle: {kp: 34.486888881130746, kd: 0.3829513275192299}
      swing_ankle: {kp: 6.815449320465789, kd: 0.3873273692324613}
      hip_adduction: {kp: 15.406067096497477, kd: 1.0440519098494714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06509607808408306, phi_a_st: -0.42732076551127457, dphi_b: -0.044674431665243305, dphi_k_st: 0.07674736114796778, dphi_k_sw: -0.014099868993115779, dphi_a_st: 0.0870817081893365, bias: -0.49101939334523753}
      inter_leg: {phi_t_st: 0.03761710506935693, phi_il: 0.03374182751183873, phi_k_st: 0.03205592224446556, phi_k_sw: -0.16665087126391492, phi_a_st: 0.15569905584779434, dphi_il: -0.2696179501973708, bias: 0.5312617997206589}
      stance_knee: {phi_k_st: -0.06359110689141348, dphi_k_st: 0.2119686479454316, bias: 0.08093723834070905}
      swing_knee: {phi_k_sw: 0.18096857515897435, dphi_k_sw: 0.047997930614979374, bias: -0.1923882023592507}
      stance_ankle: {phi_b: -0.04785290186431764, phi_k_st: -0.008188747452317525, phi_a_st: 0.1332740553893693, phi_a_sw: 0.12250002238246895, dphi_t_st: -0.03054156435138274, dphi_il: -0.008215622108573104, dphi_k_st: -0.1372598332369932, dphi_a_st: -0.004969752035671842, dphi_a_sw: 0.00551140711474481, bias: -0.5661716079335744}
      swing_ankle: {phi_a_sw: 0.04242083141948538, dphi_a_sw: -0.14815442407655838, bias: 0.09535664039023514}
      hip_adduction: {phi_a_st: 0.14760514283871298, dphi_a_st: -0.07916594771025365, phi_roll: 0.04061385385723572, phi_yaw: -0.10577407066030749, phi_add: 0.18454484646840746, dphi_roll: 0.23288930653301512, dphi_yaw: 0.054416034552609516, dphi_add: -0.13717571304415332, bias: 0.17069330444756944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.87610809726798, inter_leg: 0.9638236980304448, stance_knee: 0.9975004781707925, swing_knee: 0.817224583573, stance_ankle: 1.087580060517688, swing_ankle: 1.0240154807457418, hip_adduction: 0.823669969997906}
    pd_gains:
      upper_body: {kp: 36.91214458057399, kd: 1.0680691956951875}
      inter_leg: {kp: 28.12382006916018, kd: 0.26037741980540247}
      stance_knee: {kp: 39.578090926344096, kd: 1.3022205556864475}
      swing_knee: {kp: 2.7878718039463446, kd: 0.05946557499369083}
      stance_ankle: {kp: 34.44250198957766, kd: 0.40568350792541297}
      swing_ankle: {kp: 6.847157015312969, kd: 0.37973977797156994}
      hip_adduction: {kp: 15.41060087468113, kd: 1.0525548896691792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05766458480562288, phi_a_st: -0.3880594581202441, dphi_b: -0.02927790559203424, dphi_k_st: 0.0776275648799324, dphi_k_sw: 0.0009329441648262913, dphi_a_st: 0.09292011431367297, bias: -0.491520679411471}
      inter_leg: {phi_t_st: 0.03939056602218589, phi_il: 0.06553543999129371, phi_k_st: 0.00867558759291437, phi_k_sw: -0.12800424681307776, phi_a_st: 0.14018845230767293, dphi_il: -0.24971264515448846, bias: 0.5534043655779265}
      stance_knee: {phi_k_st: -0.09533929185064599, dphi_k_st: 0.21686951411820107, bias: 0.06474171256880203}
      swing_knee: {phi_k_sw: 0.14357209570755913, dphi_k_sw: 0.021311684315230554, bias: -0.13611701667856646}
      stance_ankle: {phi_b: -0.08377923091534875, phi_k_st: 0.005941111382845884, phi_a_st: 0.13280853063197512, phi_a_sw: 0.15755689152867294, dphi_t_st: 0.013676672446406631, dphi_il: 0.0155958726532864, dphi_k_st: -0.04625563747933415, dphi_a_st: 0.013956730271947677, dphi_a_sw: 0.008456369935994162, bias: -0.5702483520925051}
      swing_ankle: {phi_a_sw: 0.02017694739742797, dphi_a_sw: -0.12837569362968182, bias: 0.07031595025667413}
      hip_adduction: {phi_a_st: 0.19463877411995992, dphi_a_st: -0.05734673156333144, phi_roll: 0.05799273861466191, phi_yaw: -0.10277595240914394, phi_add: 0.15641366578488777, dphi_roll: 0.21580518616437275, dphi_yaw: 0.06584205296920877, dphi_add: -0.16584760874141447, bias: 0.20636786868360887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128245419343542, inter_leg: 0.9450897546060947, stance_knee: 0.9988089573155534, swing_knee: 0.8169718083583799, stance_ankle: 1.0738201307854878, swing_ankle: 1.0186828154563283, hip_adduction: 0.900773637963145}
    pd_gains:
      upper_body: {kp: 36.88739113781297, kd: 1.0899387986992708}
      inter_leg: {kp: 28.103192015220568, kd: 0.2516763918025931}
      stance_knee: {kp: 39.583028092966806, kd: 1.2457526202185347}
      swing_knee: {kp: 2.764138087636058, kd: 0.07226867119005162}
      stance_ankle: {kp: 34.50007711972376, kd: 0.364623307786304}
      swing_ankle: {kp: 6.813209115258166, kd: 0.3892335584774405}
      hip_adduction: {kp: 15.412493960020997, kd: 1.0352104004794733}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042292703816314066, phi_a_st: -0.4166338894853059, dphi_b: -0.055604820308022065, dphi_k_st: 0.05854963572816236, dphi_k_sw: -0.0005667670293670909, dphi_a_st: 0.08790920527520567, bias: -0.513165595077962}
      inter_leg: {phi_t_st: 0.022583314518848735, phi_il: 0.06399267798607541, phi_k_st: 0.03810875766946666, phi_k_sw: -0.14120095565655702, phi_a_st: 0.13701522473813182, dphi_il: -0.26383520268493454, bias: 0.5371839337013027}
      stance_knee: {phi_k_st: -0.10699129511181821, dphi_k_st: 0.2583274345286769, bias: 0.09520396625743596}
      swing_knee: {phi_k_sw: 0.16579476331668647, dphi_k_sw: 0.034355469956560476, bias: -0.1701865919589895}
      stance_ankle: {phi_b: -0.09307767696992927, phi_k_st: -0.02096323248061243, phi_a_st: 0.15887842505844146, phi_a_sw: 0.09868684330920251, dphi_t_st: -0.0032215373328411123, dphi_il: -0.014254137019202256, dphi_k_st: -0.11393292640647813, dphi_a_st: -0.011899584949357053, dphi_a_sw: 0.01942811320700705, bias: -0.5533363564225421}
      swing_ankle: {phi_a_sw: 0.06133330853651234, dphi_a_sw: -0.09350414208811557, bias: 0.06758828699525285}
      hip_adduction: {phi_a_st: 0.1235262884943828, dphi_a_st: -0.04679804568588926, phi_roll: 0.06428346979883706, phi_yaw: -0.10045966875844914, phi_add: 0.18859923562959444, dphi_roll: 0.22730373930732056, dphi_yaw: 0.09094097587587606, dphi_add: -0.1567586184973573, bias: 0.16564269715999522}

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
checksum: 4505c388cc49b3ae
