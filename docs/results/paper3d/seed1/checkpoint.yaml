lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 7
generation: 507
evaluations: 76050
generation_rows: 507
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [500, 501, 502, 503, 504, 505, 506]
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
    learning_rates: {upper_body: 0.8953539926638673, inter_leg: 0.9525034831058168, stance_knee: 0.9908175637875831, swing_knee: 0.8034497412276217, stance_ankle: 1.0798354345694798, swing_ankle: 1.011343636802856, hip_adduction: 0.86870795801969}
    pd_gains:
      upper_body: {kp: 36.91833217768475, kd: 1.0135657079558638}
      inter_leg: {kp: 28.103362523999614, kd: 0.28171456219416185}
      stance_knee: {kp: 39.57449848302022, kd: 1.2862811861000882}
      swing_knee: {kp: 2.7843807496938204, kd: 0.054610267029900045}
      stance_ankle: {kp: 34.51131166421102, kd: 0.3865652690023745}
      swing_ankle: {kp: 6.833833771966755, kd: 0.4244099959014667}
      hip_adduction: {kp: 15.42049050287727, kd: 1.0410633936743587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06754620332963987, phi_a_st: -0.39275636862404395, dphi_b: -0.033946937162700815, dphi_k_st: 0.06480805780931205, dphi_k_sw: -0.008472830434140443, dphi_a_st: 0.0667814094311309, bias: -0.49853423481150566}
      inter_leg: {phi_t_st: 0.019450590521831543, phi_il: 0.04095972152208549, phi_k_st: 0.012269189046417276, phi_k_sw: -0.1779264143515435, phi_a_st: 0.14546850194811603, dphi_il: -0.24204785839130127, bias: 0.5576903003894397}
      stance_knee: {phi_k_st: -0.08033257831178897, dphi_k_st: 0.23585531424283251, bias: 0.09112142022756288}
      swing_knee: {phi_k_sw: 0.17670729484503137, dphi_k_sw: 0.03659155492434981, bias: -0.17800999613267482}
      stance_ankle: {phi_b: -0.0758652840552791, phi_k_st: -0.015682522804861265, phi_a_st: 0.1398044774285645, phi_a_sw: 0.17063305137935858, dphi_t_st: -0.020806765404471614, dphi_il: -0.025387893126033304, dphi_k_st: -0.054058047472089324, dphi_a_st: -0.00026393169084961896, dphi_a_sw: 0.02651939431947647, bias: -0.5745259499030121}
      swing_ankle: {phi_a_sw: 0.06094087942503507, dphi_a_sw: -0.0935675535459123, bias: 0.07310414812905716}
      hip_adduction: {phi_a_st: 0.1520535891073471, dphi_a_st: -0.0769583292230691, phi_roll: 0.06457316571131838, phi_yaw: -0.10376748937085598, phi_add: 0.18425415985942978, dphi_roll: 0.22065659146802621, dphi_yaw: 0.0788199850063754, dphi_add: -0.15129662983363232, bias: 0.2033779294777737}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9066230030266701, inter_leg: 0.9692353878444742, stance_knee: 0.9975515518512655, swing_knee: 0.8311369802128259, stance_ankle: 1.1138176329024396, swing_ankle: 1.013921254199805, hip_adduction: 0.8389134049585069}
    pd_gains:
      upper_body: {kp: 36.931146193508866, kd: 1.0641888289636976}
      inter_leg: {kp: 28.104000354655255, kd: 0.266648459923878}
      stance_knee: {kp: 39.550661471633845, kd: 1.2682910691144593}
      swing_knee: {kp: 2.768434619515804, kd: 0.05981906297187812}
      stance_ankle: {kp: 34.48843333032721, kd: 0.37715470900926784}
      swing_ankle: {kp: 6.87160760447092, kd: 0.3508972623310195}
      hip_adduction: {kp: 15.41039547751087, kd: 1.050719940909206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0529591963959077, phi_a_st: -0.4186120427473975, dphi_b: -0.03437742763411716, dphi_k_st: 0.05231554484089256, dphi_k_sw: 0.0069829379309037775, dphi_a_st: 0.07146606640722741, bias: -0.49998217059705297}
      inter_leg: {phi_t_st: 0.024299124547930526, phi_il: 0.06675649127549871, phi_k_st: 0.016338358311211353, phi_k_sw: -0.1519021690572529, phi_a_st: 0.1268553849449179, dphi_il: -0.2564198981053577, bias: 0.5307924720339572}
      stance_knee: {phi_k_st: -0.07266265823877743, dphi_k_st: 0.24970756216243997, bias: 0.07946146641471258}
      swing_knee: {phi_k_sw: 0.1721056626293841, dphi_k_sw: 0.03471577292459461, bias: -0.17992524904142537}
      stance_ankle: {phi_b: -0.09980614954038661, phi_k_st: -0.0011536204322016477, phi_a_st: 0.13637922255409116, phi_a_sw: 0.1520699349940857, dphi_t_st: 0.0016230330574676021, dphi_il: 0.005282333741824174, dphi_k_st: -0.061068468048452305, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.012754647324529165, bias: -0.5763483722560124}
      swing_ankle: {phi_a_sw: 0.03052487183180694, dphi_a_sw: -0.1357180402070249, bias: 0.08263189280263206}
      hip_adduction: {phi_a_st: 0.1609049181578777, dphi_a_st: -0.07626631624117436, phi_roll: 0.04321543863559584, phi_yaw: -0.10257131141871799, phi_add: 0.1796548063590455, dphi_roll: 0.22495122003374635, dphi_yaw: 0.0712790221468503, dphi_add: -0.1461030332725922, bias: 0.16438155420092773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089525439011336, inter_leg: 0.9656738042751614, stance_knee: 0.9998549885873882, swing_knee: 0.8193631619376612, stance_ankle: 1.119201292610524, swing_ankle: 1.014195950703443, hip_adduction: 0.8857730382458812}
    pd_gains:
      upper_body: {kp: 36.91786831004365, kd: 1.1370470598761557}
      inter_leg: {kp: 28.09653982021056, kd: 0.25946794536793594}
      stance_knee: {kp: 39.544725135218336, kd: 1.2634579386186495}
      swing_knee: {kp: 2.8019371585710946, kd: 0.0600214138404574}
      stance_ankle: {kp: 34.48995828920625, kd: 0.38069325314095104}
      swing_ankle: {kp: 6.826203648412788, kd: 0.3747113449032325}
      hip_adduction: {kp: 15.41284341595074, kd: 1.0363188625413389}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049690850781074256, phi_a_st: -0.417389760863717, dphi_b: -0.03773236838045649, dphi_k_st: 0.05238137592639094, dphi_k_sw: -0.0014870915702499838, dphi_a_st: 0.06874385225095264, bias: -0.5107859760624991}
      inter_leg: {phi_t_st: 0.025923907990503273, phi_il: 0.042761327112746196, phi_k_st: 0.025485042669429723, phi_k_sw: -0.17780965936050425, phi_a_st: 0.145929804237826, dphi_il: -0.26217157183398054, bias: 0.5347387050205891}
      stance_knee: {phi_k_st: -0.0948318739875588, dphi_k_st: 0.21713582623094704, bias: 0.07990495769660187}
      swing_knee: {phi_k_sw: 0.12194190013334577, dphi_k_sw: 0.0305957580895264, bias: -0.18294920693685293}
      stance_ankle: {phi_b: -0.050666882813381504, phi_k_st: 0.0028990319137764554, phi_a_st: 0.13974939225292596, phi_a_sw: 0.15127277189402755, dphi_t_st: -0.008262433261523372, dphi_il: 0.012903423448071851, dphi_k_st: -0.12039133470586111, dphi_a_st: 0.005730794449321415, dphi_a_sw: 0.021157937136712966, bias: -0.5846788684744725}
      swing_ankle: {phi_a_sw: 0.04924941594761364, dphi_a_sw: -0.13021087199196613, bias: 0.09237433921950086}
      hip_adduction: {phi_a_st: 0.17545609796669429, dphi_a_st: -0.060263572752328506, phi_roll: 0.03804976309075226, phi_yaw: -0.10747328111564534, phi_add: 0.1807292937005227, dphi_roll: 0.21834533419664673, dphi_yaw: 0.05349235044584478, dphi_add: -0.1484369565520047, bias: 0.16254024410230616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8687814351475245, inter_leg: 0.9544043339562476, stance_knee: 0.9731618003630078, swing_knee: 0.8298188132168234, stance_ankle: 1.087518611288101, swing_ankle: 1.0345619618886273, hip_adduction: 0.8372704296838779}
    pd_gains:
      upper_body: {kp: 36.900246847918574, kd: 1.0496678779199564}
      inter_leg: {kp: 28.104902019686687, kd: 0.26826962340340604}
      stance_knee: {kp: 39.572634888944215, kd: 1.270365670853325}
      swing_knee: {kp: 2.7633909734392965, kd: 0.06629144546351762}
      stance_ankle: {kp: 34.53857838612861, kd: 0.37780586205212746}
      swing_ankle: {kp: 6.8787258612835105, kd: 0.36440451513328276}
      hip_adduction: {kp: 15.424582674791429, kd: 1.019293635558491}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06577466364115694, phi_a_st: -0.4179463406172786, dphi_b: -0.03862603409445295, dphi_k_st: 0.046011442559939865, dphi_k_sw: -0.020543721372507453, dphi_a_st: 0.07844914576827468, bias: -0.4992991302022147}
      inter_leg: {phi_t_st: 0.03149815615718273, phi_il: 0.061818938411498235, phi_k_st: 0.007502350352593395, phi_k_sw: -0.14228150398668343, phi_a_st: 0.1486352932125786, dphi_il: -0.26510558054366246, bias: 0.5556935944915564}
      stance_knee: {phi_k_st: -0.07394873715608231, dphi_k_st: 0.22328737382036404, bias: 0.07747863969767327}
      swing_knee: {phi_k_sw: 0.1432653767216823, dphi_k_sw: 0.03767114032283214, bias: -0.18202652372394915}
      stance_ankle: {phi_b: -0.09727210633599898, phi_k_st: -0.0042257598996970885, phi_a_st: 0.13560086243266337, phi_a_sw: 0.09512558675892932, dphi_t_st: 0.0025117432566276214, dphi_il: -0.01343939311897195, dphi_k_st: -0.13193087525378144, dphi_a_st: 0.007040932474725219, dphi_a_sw: -0.008248210117536951, bias: -0.571235683162145}
      swing_ankle: {phi_a_sw: 0.04551619366764603, dphi_a_sw: -0.12896977560967546, bias: 0.0790832285604369}
      hip_adduction: {phi_a_st: 0.1589660122445235, dphi_a_st: -0.06832396072441924, phi_roll: 0.03795518984938456, phi_yaw: -0.09951619692231867, phi_add: 0.16844131828904796, dphi_roll: 0.2275923713495705, dphi_yaw: 0.04923370237820469, dphi_add: -0.14845397331169444, bias: 0.16503300634620585}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8639017862385079, inter_leg: 0.9650621409231828, stance_knee: 0.9971058708270146, swing_knee: 0.8231155435810735, stance_ankle: 1.0887220325890739, swing_ankle: 1.0132805951108068, hip_adduction: 0.888534265264368}
    pd_gains:
      upper_body: {kp: 36.91196967243808, kd: 1.1217759070462234}
      inter_leg: {kp: 28.09915173198115, kd: 0.2672357794686808}
      stance_knee: {kp: 39.5275364207364, kd: 1.3118648078991335}
      swing_knee: {kp: 2.785789410584234, kd: 0.07139427155549066}
      stance_ankle: {kp: 34.49443371806097, kd: 0.38795825895895947}
      swing_ankle: {kp: 6.817608125925352, kd: 0.37349189796839055}
      hip_adduction: {kp: 15.41621945506194, kd: 1.0179786078402824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07583504667112737, phi_a_st: -0.4383184472187839, dphi_b: -0.03394568776626832, dphi_k_st: 0.14542548198524854, dphi_k_sw: 0.014184026103893953, dphi_a_st: 0.0747637235600002, bias: -0.4947354642284083}
      inter_leg: {phi_t_st: 0.02204280591832169, phi_il: 0.06404959872411688, phi_k_st: 0.0273995684780549, phi_k_sw: -0.1292141220040231, phi_a_st: 0.10930210068725718, dphi_il: -0.2582427690006016, bias: 0.5347482022472858}
      stance_knee: {phi_k_st: -0.07320131432760348, dphi_k_st: 0.23939852852456694, bias: 0.08354235262735196}
      swing_knee: {phi_k_sw: 0.18228815389338568, dphi_k_sw: 0.031595193192288, bias: -0.1766809968691703}
      stance_ankle: {phi_b: -0.10616511315290697, phi_k_st: -0.005565833908649084, phi_a_st: 0.18329680028928894, phi_a_sw: 0.1181883085660127, dphi_t_st: 0.026976142939596298, dphi_il: -0.0197918025128758, dphi_k_st: -0.05170003999381954, dphi_a_st: 0.0007838125156675092, dphi_a_sw: 0.03278093019701834, bias: -0.5791846680152298}
      swing_ankle: {phi_a_sw: 0.0677833338492333, dphi_a_sw: -0.13032338959555345, bias: 0.09175500903745062}
      hip_adduction: {phi_a_st: 0.19529761234342954, dphi_a_st: -0.0645241864824369, phi_roll: 0.04722641503840951, phi_yaw: -0.11653623854275393, phi_add: 0.16815026837252042, dphi_roll: 0.21232769265913803, dphi_yaw: 0.05544065909049317, dphi_add: -0.13493491872054098, bias: 0.162952043649611}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8781651598100809, inter_leg: 0.9718163539853827, stance_knee: 0.9794614272047296, swing_knee: 0.8174637498331242, stance_ankle: 1.088900070340687, swing_ankle: 1.0092384175300755, hip_adduction: 0.8250462519932937}
    pd_gains:
      upper_body: {kp: 36.935320608063186, kd: 1.1189715298666163}
      inter_leg: {kp: 28.10523001542435, kd: 0.2913830484213121}
      stance_knee: {kp: 39.57097328949885, kd: 1.2791162647643783}
      swing_knee: {kp: 2.7969865946145553, kd: 0.0718509257501708}
      stance_ankle: {kp: 34.467683619793306, kd: 0.38614476879586357}
      swing_ankle: {kp: 6.836908436509012, kd: 0.34519138654307546}
      hip_adduction: {kp: 15.41273829638685, kd: 1.039334926634003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05866322997200875, phi_a_st: -0.39503890339526826, dphi_b: -0.02026749442687835, dphi_k_st: 0.1223102877601383, dphi_k_sw: 0.013242532037146955, dphi_a_st: 0.07298470225239473, bias: -0.4923872878397023}
      inter_leg: {phi_t_st: 0.020774446927101228, phi_il: 0.05976761131844591, phi_k_st: 0.018881980583600765, phi_k_sw: -0.14846977152318405, phi_a_st: 0.14284137930146504, dphi_il: -0.23807021971712494, bias: 0.5354753011663846}
      stance_knee: {phi_k_st: -0.09957028872194644, dphi_k_st: 0.2337958441320703, bias: 0.06272111412410224}
      swing_knee: {phi_k_sw: 0.13767064881732066, dphi_k_sw: 0.05683928359057974, bias: -0.1818674811082635}
      stance_ankle: {phi_b: -0.07851601104376293, phi_k_st: -0.01883351099431739, phi_a_st: 0.1399639282652157, phi_a_sw: 0.16391595302497106, dphi_t_st: -0.007873035942653615, dphi_il: -0.010916147788732834, dphi_k_st: -0.06801447437325017, dphi_a_st: 0.0022300667940025653, dphi_a_sw: 0.0036037145209925226, bias: -0.5693744664498284}
      swing_ankle: {phi_a_sw: 0.034265646531199734, dphi_a_sw: -0.12487637948677612, bias: 0.08243900438478566}
      hip_adduction: {phi_a_st: 0.16206469134080134, dphi_a_st: -0.06052256486958513, phi_roll: 0.060405313443817596, phi_yaw: -0.09971594220990117, phi_add: 0.15505374744830905, dphi_roll: 0.22828362526796603, dphi_yaw: 0.06342169828446585, dphi_add: -0.136231092601101, bias: 0.17310589431221876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8756618230578131, inter_leg: 0.9544762858396663, stance_knee: 0.9881158066967591, swing_knee: 0.8098945417376289, stance_ankle: 1.0881483225394255, swing_ankle: 1.0741278913380627, hip_adduction: 0.8859080281893675}
    pd_gains:
      upper_body: {kp: 36.91323840828447, kd: 1.114419463953611}
      inter_leg: {kp: 28.110600935929416, kd: 0.2901539230228987}
      stance_knee: {kp: 39.557543148393854, kd: 1.2666784047851527}
      swing_knee: {kp: 2.7647028106249745, kd: 0.05240948957022981}
      stance_ankle: {kp: 34.54109888050244, kd: 0.3817558584314614}
      swing_ankle: {kp: 6.861887279565184, kd: 0.36055382582508627}
      hip_adduction: {kp: 15.43154767808538, kd: 1.025104519977433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05534814125437653, phi_a_st: -0.4186120427473975, dphi_b: -0.03748938154205409, dphi_k_st: 0.09982333340202502, dphi_k_sw: -0.001563407726303809, dphi_a_st: 0.08813476128076332, bias: -0.5135109108872128}
      inter_leg: {phi_t_st: 0.03053952430009264, phi_il: 0.06287969246582646, phi_k_st: 0.03979865460156892, phi_k_sw: -0.14155254467244577, phi_a_st: 0.1479536426218438, dphi_il: -0.27156239766672524, bias: 0.5279747484217305}
      stance_knee: {phi_k_st: -0.1066877983339738, dphi_k_st: 0.22426793394146016, bias: 0.07294510020552887}
      swing_knee: {phi_k_sw: 0.17215720835166848, dphi_k_sw: 0.03471577292459461, bias: -0.1639881142646226}
      stance_ankle: {phi_b: -0.06857998891447199, phi_k_st: -0.003671353596302384, phi_a_st: 0.15831768261880608, phi_a_sw: 0.10859994330983141, dphi_t_st: -0.0026691411590323644, dphi_il: 0.005282333741824174, dphi_k_st: -0.0498426366761771, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.022068660093822592, bias: -0.5698498572492059}
      swing_ankle: {phi_a_sw: 0.03729964864081826, dphi_a_sw: -0.11726489896794819, bias: 0.0637784694756894}
      hip_adduction: {phi_a_st: 0.17177694426172033, dphi_a_st: -0.0669313313372672, phi_roll: 0.06584611132874478, phi_yaw: -0.1084084858768124, phi_add: 0.1911985588291917, dphi_roll: 0.22519649241854056, dphi_yaw: 0.048472239329501184, dphi_add: -0.13590132184144604, bias: 0.15723780564168732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9047057254759522, inter_leg: 0.95167916805895, stance_knee: 0.9824213380724369, swing_knee: 0.8216650497417594, stance_ankle: 1.0798354345694798, swing_ankle: 1.0121302964409749, hip_adduction: 0.8961789281231687}
    pd_gains:
      upper_body: {kp: 36.92249396000003, kd: 1.0135657079558638}
      inter_leg: {kp: 28.103362523999614, kd: 0.28941785766145356}
      stance_knee: {kp: 39.58282010893106, kd: 1.284564211414625}
      swing_knee: {kp: 2.7854448628349924, kd: 0.05667565506145487}
      stance_ankle: {kp: 34.490806740300584, kd: 0.3945558997535397}
      swing_ankle: {kp: 6.835433093237296, kd: 0.4244099959014667}
      hip_adduction: {kp: 15.414108493368884, kd: 1.029665173313147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06754620332963987, phi_a_st: -0.39605658910822605, dphi_b: -0.04753322084642013, dphi_k_st: 0.09598048948826818, dphi_k_sw: 0.008644775541976596, dphi_a_st: 0.0667814094311309, bias: -0.49853423481150566}
      inter_leg: {phi_t_st: 0.01682929811979358, phi_il: 0.06701318944351402, phi_k_st: 0.011243633840677744, phi_k_sw: -0.1261534531819147, phi_a_st: 0.13574296731941893, dphi_il: -0.24254861604886113, bias: 0.5576903003894397}
      stance_knee: {phi_k_st: -0.09865231994426031, dphi_k_st: 0.2126231764997476, bias: 0.06764246745855418}
      swing_knee: {phi_k_sw: 0.17670729484503137, dphi_k_sw: 0.04801975490181269, bias: -0.18107343794431124}
      stance_ankle: {phi_b: -0.0758652840552791, phi_k_st: -0.02760318657408175, phi_a_st: 0.1398044774285645, phi_a_sw: 0.17063305137935858, dphi_t_st: 0.00087467638635607, dphi_il: -0.01928752489940413, dphi_k_st: -0.0824158887630947, dphi_a_st: 0.005919524090696285, dphi_a_sw: 0.03529834616974433, bias: -0.5778817714138978}
      swing_ankle: {phi_a_sw: 0.06094087942503507, dphi_a_sw: -0.1197512342391542, bias: 0.07504743553146519}
      hip_adduction: {phi_a_st: 0.1693822491125707, dphi_a_st: -0.07976611599900862, phi_roll: 0.06421112000956983, phi_yaw: -0.11164286244219537, phi_add: 0.18425415985942978, dphi_roll: 0.22528396411213483, dphi_yaw: 0.07009112178788648, dphi_add: -0.13142991942459392, bias: 0.1966424494299931}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.853306988130717, inter_leg: 0.9636273716080883, stance_knee: 0.9953071887728239, swing_knee: 0.8195146871096581, stance_ankle: 1.0818619959460452, swing_ankle: 1.013806817794749, hip_adduction: 0.9061787495588862}
    pd_gains:
      upper_body: {kp: 36.916727961081065, kd: 1.1268570472430361}
      inter_leg: {kp: 28.09407263595946, kd: 0.27066973699530045}
      stance_knee: {kp: 39.539223271401134, kd: 1.25475204816906}
      swing_knee: {kp: 2.796126377160898, kd: 0.06222255834722571}
      stance_ankle: {kp: 34.49280183775088, kd: 0.3912983173139989}
      swing_ankle: {kp: 6.82407888727406, kd: 0.3900969526710081}
      hip_adduction: {kp: 15.418010648376766, kd: 1.0271150715200046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05976545038998379, phi_a_st: -0.43816225932481373, dphi_b: -0.03905035121461748, dphi_k_st: 0.07255676498442425, dphi_k_sw: 0.011704564255007257, dphi_a_st: 0.06174127983289962, bias: -0.5086410676634102}
      inter_leg: {phi_t_st: 0.012137611911569793, phi_il: 0.05599913034471724, phi_k_st: 0.023577210777426662, phi_k_sw: -0.12698369970392756, phi_a_st: 0.10712854578796695, dphi_il: -0.2508779536433646, bias: 0.5126103292774652}
      stance_knee: {phi_k_st: -0.08240107217726961, dphi_k_st: 0.22392087641361041, bias: 0.08599756509326197}
      swing_knee: {phi_k_sw: 0.16552825388258563, dphi_k_sw: 0.029873443406109323, bias: -0.17266571611405265}
      stance_ankle: {phi_b: -0.07722841445272398, phi_k_st: -0.00021177169914800113, phi_a_st: 0.1411074401947564, phi_a_sw: 0.14160695225250006, dphi_t_st: 0.004473987987758351, dphi_il: -0.011763686382604013, dphi_k_st: -0.08519698629066709, dphi_a_st: -0.0029454912428858024, dphi_a_sw: 0.03392056104557766, bias: -0.5885212067075283}
      swing_ankle: {phi_a_sw: 0.06856302946327417, dphi_a_sw: -0.1295559117116084, bias: 0.07043323793076788}
      hip_adduction: {phi_a_st: 0.1521818827676433, dphi_a_st: -0.06825834452472086, phi_roll: 0.0445821731769744, phi_yaw: -0.06875137425576362, phi_add: 0.17405683366603059, dphi_roll: 0.22884497302088022, dphi_yaw: 0.05031356290068998, dphi_add: -0.13034573061810056, bias: 0.16184884510643482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8608186519922641, inter_leg: 0.9715208508346816, stance_knee: 1.0030946932970863, swing_knee: 0.8288042774080016, stance_ankle: 1.0551103737508292, swing_ankle: 1.0211534376253188, hip_adduction: 0.8794449546762914}
    pd_gains:
      upper_body: {kp: 36.94418079923389, kd: 1.0724145409119894}
      inter_leg: {kp: 28.113082730159427, kd: 0.279140879275673}
      stance_knee: {kp: 39.57154436570752, kd: 1.2650710153139848}
      swing_knee: {kp: 2.7724600188492983, kd: 0.060392891831056686}
      stance_ankle: {kp: 34.542117602109535, kd: 0.37892162802402196}
      swing_ankle: {kp: 6.857472052206036, kd: 0.36806471681231295}
      hip_adduction: {kp: 15.416712639932852, kd: 1.0388948858493345}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05913004795482964, phi_a_st: -0.41018541900042843, dphi_b: -0.01694141179878908, dphi_k_st: 0.10054246757198113, dphi_k_sw: 0.027544338976313934, dphi_a_st: 0.08625556332869473, bias: -0.4869588226876852}
      inter_leg: {phi_t_st: 0.03977363952920308, phi_il: 0.06640304065664904, phi_k_st: 0.016357648105542622, phi_k_sw: -0.16080168804015768, phi_a_st: 0.1259499344662164, dphi_il: -0.2629337226628391, bias: 0.5432273278737548}
      stance_knee: {phi_k_st: -0.061025234247943025, dphi_k_st: 0.1590336906460349, bias: 0.07116668287725886}
      swing_knee: {phi_k_sw: 0.16081719698260288, dphi_k_sw: 0.0410023669155883, bias: -0.14821516852631145}
      stance_ankle: {phi_b: -0.04788314219546075, phi_k_st: -0.00271985164257582, phi_a_st: 0.14458838567767154, phi_a_sw: 0.1474958890996756, dphi_t_st: 0.009358550198871636, dphi_il: -0.021843871524690285, dphi_k_st: -0.05394283757066521, dphi_a_st: -0.006448879727792336, dphi_a_sw: 0.02161071093517932, bias: -0.5964473020620201}
      swing_ankle: {phi_a_sw: 0.10047908530306617, dphi_a_sw: -0.1504103710251345, bias: 0.0981986598203025}
      hip_adduction: {phi_a_st: 0.16289707113189367, dphi_a_st: -0.07566322516228233, phi_roll: 0.04199382125096765, phi_yaw: -0.09077011660218005, phi_add: 0.1463929812505439, dphi_roll: 0.22242308272176028, dphi_yaw: 0.07041358329973021, dphi_add: -0.13564720305165898, bias: 0.19979734369339833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8762659864058558, inter_leg: 0.9717798018415187, stance_knee: 0.9834268605054499, swing_knee: 0.8150201268504973, stance_ankle: 1.0896325893911873, swing_ankle: 1.0281370561267442, hip_adduction: 0.831822163242358}
    pd_gains:
      upper_body: {kp: 36.92325151768262, kd: 1.054220354167209}
      inter_leg: {kp: 28.112692015863797, kd: 0.29150874132153537}
      stance_knee: {kp: 39.56821586355624, kd: 1.3267998395413731}
      swing_knee: {kp: 2.7882411919767303, kd: 0.0617471866724307}
      stance_ankle: {kp: 34.50096316303377, kd: 0.3824239955698004}
      swing_ankle: {kp: 6.850704171994428, kd: 0.36774796022874096}
      hip_adduction: {kp: 15.408191748405502, kd: 1.0415600774413092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06406337160167727, phi_a_st: -0.4398338373785287, dphi_b: -0.025345805985025442, dphi_k_st: 0.13544331911968435, dphi_k_sw: 0.008837854861786846, dphi_a_st: 0.08151029782855375, bias: -0.49471303065055267}
      inter_leg: {phi_t_st: 0.028754162403643438, phi_il: 0.057208046151800904, phi_k_st: 0.038757625896630524, phi_k_sw: -0.14186181247397028, phi_a_st: 0.13616824129209637, dphi_il: -0.2616873598748206, bias: 0.5425284555228769}
      stance_knee: {phi_k_st: -0.06490878545751705, dphi_k_st: 0.158727649177256, bias: 0.06715457691938133}
      swing_knee: {phi_k_sw: 0.1467552949733988, dphi_k_sw: 0.052221585126724486, bias: -0.14787216545856585}
      stance_ankle: {phi_b: -0.06684417897723553, phi_k_st: -0.035863818552018534, phi_a_st: 0.15179538950091062, phi_a_sw: 0.09707482193421657, dphi_t_st: -0.02336871896003786, dphi_il: -0.004811803237604708, dphi_k_st: -0.118965954697356, dphi_a_st: -0.005870459707034556, dphi_a_sw: 0.01421562988574185, bias: -0.5792902499978211}
      swing_ankle: {phi_a_sw: 0.0505350549851183, dphi_a_sw: -0.13985377829647708, bias: 0.08374480176759276}
      hip_adduction: {phi_a_st: 0.17247259454481026, dphi_a_st: -0.07987123627333026, phi_roll: 0.04765584457737816, phi_yaw: -0.10279671445020508, phi_add: 0.16320794501101737, dphi_roll: 0.2299485745454299, dphi_yaw: 0.06047777824710813, dphi_add: -0.13368055886361851, bias: 0.1636683440352449}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8538621007760655, inter_leg: 0.9693469701226284, stance_knee: 0.9949567176032263, swing_knee: 0.8102837988871839, stance_ankle: 1.083206799360412, swing_ankle: 1.0420923088550198, hip_adduction: 0.8858109065089165}
    pd_gains:
      upper_body: {kp: 36.93596233120878, kd: 1.120805601112433}
      inter_leg: {kp: 28.11364519909762, kd: 0.2910070775705598}
      stance_knee: {kp: 39.553901880062206, kd: 1.256416453868298}
      swing_knee: {kp: 2.8033054150098016, kd: 0.059513525398084036}
      stance_ankle: {kp: 34.502891401382016, kd: 0.38910386313533035}
      swing_ankle: {kp: 6.817149037853448, kd: 0.39478849688185064}
      hip_adduction: {kp: 15.430077608939424, kd: 1.0216073111946082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054109939851281354, phi_a_st: -0.3977399077393895, dphi_b: -0.023631112266009772, dphi_k_st: 0.06773908999814153, dphi_k_sw: 0.021775524651782563, dphi_a_st: 0.08926051199747455, bias: -0.48093347537711356}
      inter_leg: {phi_t_st: 0.04180063910803708, phi_il: 0.06829173138547802, phi_k_st: 0.028514831341524223, phi_k_sw: -0.13746333702900437, phi_a_st: 0.11969728112664467, dphi_il: -0.2656616899394233, bias: 0.5420392656893553}
      stance_knee: {phi_k_st: -0.060047358567384884, dphi_k_st: 0.22824898224378523, bias: 0.07322213125612026}
      swing_knee: {phi_k_sw: 0.16111654773540576, dphi_k_sw: 0.04626314819027253, bias: -0.18017846916070365}
      stance_ankle: {phi_b: -0.04777907036064992, phi_k_st: -0.006945426844397273, phi_a_st: 0.13780811076834287, phi_a_sw: 0.1437532679525829, dphi_t_st: -0.006052144555746764, dphi_il: -0.017132813003954438, dphi_k_st: -0.09297719404421416, dphi_a_st: -0.012288022069041872, dphi_a_sw: 0.02536976931344495, bias: -0.5848647103298411}
      swing_ankle: {phi_a_sw: 0.10914614442430286, dphi_a_sw: -0.12716646268410234, bias: 0.07305119184018057}
      hip_adduction: {phi_a_st: 0.16953028562437236, dphi_a_st: -0.06734065527400115, phi_roll: 0.047051211844939864, phi_yaw: -0.0816400881412672, phi_add: 0.1683396679635737, dphi_roll: 0.22784985874669544, dphi_yaw: 0.0599450163857456, dphi_add: -0.13432414270670598, bias: 0.17732462311334876}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9051614743426765, inter_leg: 0.9444492827143892, stance_knee: 0.9850633543964787, swing_knee: 0.8370923422266757, stance_ankle: 1.0781560122354699, swing_ankle: 1.0077540623978922, hip_adduction: 0.9008777129047176}
    pd_gains:
      upper_body: {kp: 36.93679691953905, kd: 1.1194496618969736}
      inter_leg: {kp: 28.10824941827211, kd: 0.2933201277899119}
      stance_knee: {kp: 39.57758169444568, kd: 1.2967258304571334}
      swing_knee: {kp: 2.765056931534289, kd: 0.06186166737510059}
      stance_ankle: {kp: 34.48862938906992, kd: 0.39976263669236384}
      swing_ankle: {kp: 6.873378385142326, kd: 0.344575845020939}
      hip_adduction: {kp: 15.409878236528957, kd: 1.0488106964552937}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05179681170268314, phi_a_st: -0.39572046000213446, dphi_b: -0.027291329742728687, dphi_k_st: 0.09948149303654638, dphi_k_sw: 0.011006141003457415, dphi_a_st: 0.08886294056686037, bias: -0.5005681823673884}
      inter_leg: {phi_t_st: 0.0454887978422402, phi_il: 0.07069450523867854, phi_k_st: 0.013637652411899164, phi_k_sw: -0.15299663151704207, phi_a_st: 0.1414222680232375, dphi_il: -0.2521434718013654, bias: 0.5546402607497036}
      stance_knee: {phi_k_st: -0.07243664139879487, dphi_k_st: 0.20537523696932233, bias: 0.07386458089381132}
      swing_knee: {phi_k_sw: 0.17654964049910815, dphi_k_sw: 0.03475062888301826, bias: -0.17761034099399678}
      stance_ankle: {phi_b: -0.07446795300063662, phi_k_st: -0.027308053460765685, phi_a_st: 0.13607749828911334, phi_a_sw: 0.1293024659896722, dphi_t_st: 0.02466462566520544, dphi_il: -0.012471977577803255, dphi_k_st: -0.08638294595419609, dphi_a_st: 0.0016073445143790117, dphi_a_sw: 0.02279883023833565, bias: -0.5751063721116109}
      swing_ankle: {phi_a_sw: 0.017229741407623133, dphi_a_sw: -0.08259629960612846, bias: 0.08059901349724594}
      hip_adduction: {phi_a_st: 0.1621351006725273, dphi_a_st: -0.07561203608232195, phi_roll: 0.056045590662342964, phi_yaw: -0.09667780693337644, phi_add: 0.18452601376131011, dphi_roll: 0.23520082881274382, dphi_yaw: 0.07206582785544396, dphi_add: -0.13918547225175718, bias: 0.20435286522220694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8673504923490105, inter_leg: 0.947363015373935, stance_knee: 0.9768909700580244, swing_knee: 0.8039106501686873, stance_ankle: 1.0889056072319607, swing_ankle: 1.0766151819888026, hip_adduction: 0.8797017919942928}
    pd_gains:
      upper_body: {kp: 36.91015240920585, kd: 1.1376639911070738}
      inter_leg: {kp: 28.113691390894527, kd: 0.2668047692628995}
      stance_knee: {kp: 39.567014847344865, kd: 1.2684893577726535}
      swing_knee: {kp: 2.8145263543404146, kd: 0.07452707639456797}
      stance_ankle: {kp: 34.541774826616994, kd: 0.3722781394896278}
      swing_ankle: {kp: 6.813356255741974, kd: 0.36736661526900904}
      hip_adduction: {kp: 15.428796401937962, kd: 1.0424071745251613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0447844749800521, phi_a_st: -0.40773399577268327, dphi_b: -0.02648873680013684, dphi_k_st: 0.16162818010646138, dphi_k_sw: -0.025126256902146968, dphi_a_st: 0.07914407948453175, bias: -0.5121063436156211}
      inter_leg: {phi_t_st: 0.051943109479266635, phi_il: 0.05782781784980964, phi_k_st: 0.021215839194585147, phi_k_sw: -0.15354785989179948, phi_a_st: 0.13556605510959116, dphi_il: -0.2595956185234169, bias: 0.5305932666948247}
      stance_knee: {phi_k_st: -0.06488823361313839, dphi_k_st: 0.22151285863520342, bias: 0.09386986772929778}
      swing_knee: {phi_k_sw: 0.16066502178234748, dphi_k_sw: 0.036644927816035046, bias: -0.17605572426367966}
      stance_ankle: {phi_b: -0.061116437874735245, phi_k_st: -0.021193505149213105, phi_a_st: 0.1396987889546132, phi_a_sw: 0.10932877731667323, dphi_t_st: 0.014401595957066835, dphi_il: 0.0055715431017159915, dphi_k_st: -0.060507817296188954, dphi_a_st: -0.023558566700303825, dphi_a_sw: 0.005773519465415804, bias: -0.5928364932914707}
      swing_ankle: {phi_a_sw: 0.04220028406416688, dphi_a_sw: -0.13848586300034557, bias: 0.0756002217523348}
      hip_adduction: {phi_a_st: 0.1513029658240536, dphi_a_st: -0.04622419848726822, phi_roll: 0.051168917823632316, phi_yaw: -0.11031594345431392, phi_add: 0.1549621142070426, dphi_roll: 0.2343777124764191, dphi_yaw: 0.06790529724754871, dphi_add: -0.15439782632894486, bias: 0.16234412185011524}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8753933374480233, inter_leg: 0.9646495073103443, stance_knee: 0.9761051243551038, swing_knee: 0.8180666491883136, stance_ankle: 1.0943058158961243, swing_ankle: 1.0083149453901576, hip_adduction: 0.8884487657493662}
    pd_gains:
      upper_body: {kp: 36.931761711740215, kd: 1.1342581323256862}
      inter_leg: {kp: 28.10108294807044, kd: 0.2871914781748333}
      stance_knee: {kp: 39.57079221573728, kd: 1.258071469676402}
      swing_knee: {kp: 2.7903646547694105, kd: 0.0727262267684848}
      stance_ankle: {kp: 34.476023606819325, kd: 0.40274688628143396}
      swing_ankle: {kp: 6.8385006432493824, kd: 0.3524951517097053}
      hip_adduction: {kp: 15.413811094169851, kd: 1.0406944912843386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06138379924102135, phi_a_st: -0.409750429244541, dphi_b: -0.01619772649117192, dphi_k_st: 0.044672739626420266, dphi_k_sw: 0.007065315252114833, dphi_a_st: 0.08313567826319489, bias: -0.5115101357476738}
      inter_leg: {phi_t_st: 0.014897481723949281, phi_il: 0.07044315369063926, phi_k_st: 0.016128284160447887, phi_k_sw: -0.14731099350236226, phi_a_st: 0.14272342459818224, dphi_il: -0.246516412926715, bias: 0.5201885696713106}
      stance_knee: {phi_k_st: -0.09082663741785472, dphi_k_st: 0.21782442756346207, bias: 0.06708613748103824}
      swing_knee: {phi_k_sw: 0.148799273285312, dphi_k_sw: 0.023807704192299606, bias: -0.17943795921780864}
      stance_ankle: {phi_b: -0.042739666007826374, phi_k_st: -0.029849518358374075, phi_a_st: 0.13855595176401786, phi_a_sw: 0.14052730383303694, dphi_t_st: -0.0045317557063282755, dphi_il: -0.013530521119389842, dphi_k_st: -0.1451508986371015, dphi_a_st: -0.007869810298495011, dphi_a_sw: 0.008961542461390136, bias: -0.5746595405945396}
      swing_ankle: {phi_a_sw: 0.028009339690390093, dphi_a_sw: -0.10855949151009585, bias: 0.10270801950069107}
      hip_adduction: {phi_a_st: 0.1682685139356366, dphi_a_st: -0.06518171514697176, phi_roll: 0.05327114079376907, phi_yaw: -0.10033089920376378, phi_add: 0.15106774927401373, dphi_roll: 0.23166340986179396, dphi_yaw: 0.044180520439671515, dphi_add: -0.1284286763322869, bias: 0.17804767063368498}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8628100058816195, inter_leg: 0.9581633097857468, stance_knee: 1.0054353812907424, swing_knee: 0.8212290264412722, stance_ankle: 1.0772831898065869, swing_ankle: 1.0435970829600754, hip_adduction: 0.8865709298368768}
    pd_gains:
      upper_body: {kp: 36.934222169567555, kd: 1.1121193681353412}
      inter_leg: {kp: 28.12157348047165, kd: 0.28235599614527596}
      stance_knee: {kp: 39.55226929385578, kd: 1.2724528890696185}
      swing_knee: {kp: 2.78361622968446, kd: 0.05744279409604428}
      stance_ankle: {kp: 34.494221631270385, kd: 0.3746695210231457}
      swing_ankle: {kp: 6.848155690861152, kd: 0.39229498521393874}
      hip_adduction: {kp: 15.419717536446676, kd: 1.012216270581466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04986429623361794, phi_a_st: -0.39788371372515874, dphi_b: -0.028428862721106785, dphi_k_st: 0.1388232051345465, dphi_k_sw: 0.011206014029751177, dphi_a_st: 0.07412148400683005, bias: -0.4905501844621908}
      inter_leg: {phi_t_st: 0.03266853900760496, phi_il: 0.07007400940584352, phi_k_st: 0.023663980559441713, phi_k_sw: -0.14551071234291382, phi_a_st: 0.13617072635676536, dphi_il: -0.2650046208609103, bias: 0.5364436366418912}
      stance_knee: {phi_k_st: -0.047649144906618535, dphi_k_st: 0.1615624331729516, bias: 0.07010507541301644}
      swing_knee: {phi_k_sw: 0.1434198406441466, dphi_k_sw: 0.041020176726344865, bias: -0.16234596117457856}
      stance_ankle: {phi_b: -0.06662641740652198, phi_k_st: -0.02057495379211851, phi_a_st: 0.15539053775653303, phi_a_sw: 0.1427895827809769, dphi_t_st: 0.025412290925118132, dphi_il: -0.003713230673151393, dphi_k_st: -0.13131803508822038, dphi_a_st: -0.014962812086117551, dphi_a_sw: 0.03354627634060597, bias: -0.5527842665808772}
      swing_ankle: {phi_a_sw: 0.04438146202786737, dphi_a_sw: -0.13519325562142637, bias: 0.0842032135450886}
      hip_adduction: {phi_a_st: 0.18097161195618042, dphi_a_st: -0.06911578842612655, phi_roll: 0.0621422719840739, phi_yaw: -0.11699124373464885, phi_add: 0.1811273713386213, dphi_roll: 0.22772222474682002, dphi_yaw: 0.06540221854613198, dphi_add: -0.13531993195751443, bias: 0.18056859696245425}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8754593247933771, inter_leg: 0.9602788752671461, stance_knee: 1.0003788391759176, swing_knee: 0.832823233167902, stance_ankle: 1.090240886496051, swing_ankle: 1.0647548779528728, hip_adduction: 0.8894936335012413}
    pd_gains:
      upper_body: {kp: 36.92319505508014, kd: 1.1227635990030247}
      inter_leg: {kp: 28.105892862830437, kd: 0.3185492043921312}
      stance_knee: {kp: 39.527445379462186, kd: 1.2757000596818557}
      swing_knee: {kp: 2.7858402848739567, kd: 0.06777766578150449}
      stance_ankle: {kp: 34.51581017507199, kd: 0.41967426957613574}
      swing_ankle: {kp: 6.817643411066522, kd: 0.3797615434379896}
      hip_adduction: {kp: 15.44453284670358, kd: 1.035684817350416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0636542791341149, phi_a_st: -0.42025865487883096, dphi_b: -0.04495506989585132, dphi_k_st: 0.10217208788370917, dphi_k_sw: -0.011927584048004248, dphi_a_st: 0.09172510634989975, bias: -0.5029852604254709}
      inter_leg: {phi_t_st: 0.018145684785794983, phi_il: 0.05830806603595296, phi_k_st: 0.03873590826422709, phi_k_sw: -0.18394180270417182, phi_a_st: 0.14403657058788968, dphi_il: -0.25939898166520603, bias: 0.5367809311657025}
      stance_knee: {phi_k_st: -0.08791216199871756, dphi_k_st: 0.23880540806405218, bias: 0.08900293507727024}
      swing_knee: {phi_k_sw: 0.18180986784214542, dphi_k_sw: 0.03643970137236199, bias: -0.18384425094441254}
      stance_ankle: {phi_b: -0.09892215889919073, phi_k_st: 0.0006714936946372509, phi_a_st: 0.15528157566964956, phi_a_sw: 0.11280652669875388, dphi_t_st: -0.004204854951198043, dphi_il: -0.020008333141067498, dphi_k_st: -0.04360333769844589, dphi_a_st: -0.026360956943983247, dphi_a_sw: 0.021462398478367867, bias: -0.5812033476295119}
      swing_ankle: {phi_a_sw: 0.04628833625575592, dphi_a_sw: -0.10240493799661907, bias: 0.06409552607749185}
      hip_adduction: {phi_a_st: 0.1515264363004993, dphi_a_st: -0.08916650987787528, phi_roll: 0.06470052986130391, phi_yaw: -0.11814574066959786, phi_add: 0.18412689160345705, dphi_roll: 0.21530363027638785, dphi_yaw: 0.07288324689140603, dphi_add: -0.15488215963699728, bias: 0.16140305923829618}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8748370973947797, inter_leg: 0.9635947660931902, stance_knee: 0.9813240245011727, swing_knee: 0.8220953600463047, stance_ankle: 1.097126188341268, swing_ankle: 1.0031488864899272, hip_adduction: 0.8317290802266374}
    pd_gains:
      upper_body: {kp: 36.93018198150778, kd: 1.1197772010814606}
      inter_leg: {kp: 28.107512363993102, kd: 0.29511009928037146}
      stance_knee: {kp: 39.57922132871226, kd: 1.28684085482819}
      swing_knee: {kp: 2.8017631101255773, kd: 0.06172679148927454}
      stance_ankle: {kp: 34.48439706441463, kd: 0.400930273754074}
      swing_ankle: {kp: 6.845921416800001, kd: 0.356514846371713}
      hip_adduction: {kp: 15.411386197517684, kd: 1.040959435094051}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059778650484013804, phi_a_st: -0.39701618474666245, dphi_b: -0.016881215263889675, dphi_k_st: 0.13032299175681936, dphi_k_sw: 0.0077006905815645834, dphi_a_st: 0.08196595442640679, bias: -0.4902195260125017}
      inter_leg: {phi_t_st: 0.02194169928496746, phi_il: 0.0706615732980369, phi_k_st: 0.01736615415412584, phi_k_sw: -0.15483195473941558, phi_a_st: 0.14343587372197483, dphi_il: -0.24232005699132628, bias: 0.5351397032470522}
      stance_knee: {phi_k_st: -0.09043545337272328, dphi_k_st: 0.23299587948222464, bias: 0.07093674915648208}
      swing_knee: {phi_k_sw: 0.15003690295027208, dphi_k_sw: 0.05395060816919128, bias: -0.1856617127383067}
      stance_ankle: {phi_b: -0.05972075301329044, phi_k_st: -0.029257209430847246, phi_a_st: 0.14206426055258495, phi_a_sw: 0.15303767096840937, dphi_t_st: 0.006393413620564202, dphi_il: -0.004416460800601236, dphi_k_st: -0.07920842949000562, dphi_a_st: -0.004632755685365615, dphi_a_sw: 0.0026057656625557667, bias: -0.5714609816857079}
      swing_ankle: {phi_a_sw: 0.03371155097739248, dphi_a_sw: -0.12368735313063015, bias: 0.07472032596731747}
      hip_adduction: {phi_a_st: 0.16697208770043281, dphi_a_st: -0.06298427526545511, phi_roll: 0.05784622054833551, phi_yaw: -0.10240814386479863, phi_add: 0.16504551346120333, dphi_roll: 0.231258115688015, dphi_yaw: 0.06335136052213548, dphi_add: -0.12825940602366684, bias: 0.17660492697945948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8953539926638673, inter_leg: 0.9525034831058168, stance_knee: 0.9758130632170242, swing_knee: 0.8370709604094582, stance_ankle: 1.0973319689643664, swing_ankle: 1.0162040303074271, hip_adduction: 0.832751059179736}
    pd_gains:
      upper_body: {kp: 36.926296025208686, kd: 1.0681298563203176}
      inter_leg: {kp: 28.12372716399736, kd: 0.2787244166180181}
      stance_knee: {kp: 39.55485440396086, kd: 1.2862811861000882}
      swing_knee: {kp: 2.7843807496938204, kd: 0.06663901490072038}
      stance_ankle: {kp: 34.478322004254494, kd: 0.3709012788883975}
      swing_ankle: {kp: 6.859723528964676, kd: 0.37183955283582965}
      hip_adduction: {kp: 15.41897351397069, kd: 1.0417900666491373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06354720877968882, phi_a_st: -0.39275636862404395, dphi_b: -0.033946937162700815, dphi_k_st: 0.06480805780931205, dphi_k_sw: -0.009754191144979418, dphi_a_st: 0.07503148966833294, bias: -0.5003698186131221}
      inter_leg: {phi_t_st: 0.019450590521831543, phi_il: 0.06568644674607148, phi_k_st: 0.014443531569422716, phi_k_sw: -0.15632908921249855, phi_a_st: 0.14546850194811603, dphi_il: -0.26486112372982284, bias: 0.5611187704770332}
      stance_knee: {phi_k_st: -0.08033257831178897, dphi_k_st: 0.23585531424283251, bias: 0.0824978804451572}
      swing_knee: {phi_k_sw: 0.16242512198165351, dphi_k_sw: 0.04503360052071792, bias: -0.17800999613267482}
      stance_ankle: {phi_b: -0.07181525950043949, phi_k_st: -0.03606879689450969, phi_a_st: 0.151312125199012, phi_a_sw: 0.10535998253862632, dphi_t_st: 0.011689621939544365, dphi_il: -0.025387893126033304, dphi_k_st: -0.054058047472089324, dphi_a_st: 0.008107447220764749, dphi_a_sw: 0.038470231697771834, bias: -0.5999795035199362}
      swing_ankle: {phi_a_sw: 0.048371156193984924, dphi_a_sw: -0.1332773636802868, bias: 0.07567220362233172}
      hip_adduction: {phi_a_st: 0.1520535891073471, dphi_a_st: -0.08261885314381785, phi_roll: 0.05027619003935366, phi_yaw: -0.10376748937085598, phi_add: 0.14686460315140892, dphi_roll: 0.2203900998596998, dphi_yaw: 0.0788199850063754, dphi_add: -0.15129662983363232, bias: 0.19517345501350616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8815013155361509, inter_leg: 0.9593117148727852, stance_knee: 0.9761069542886529, swing_knee: 0.8252589652553047, stance_ankle: 1.08078597072738, swing_ankle: 1.010031804056095, hip_adduction: 0.88048002495528}
    pd_gains:
      upper_body: {kp: 36.90542468052357, kd: 1.1390730311350248}
      inter_leg: {kp: 28.106195776591633, kd: 0.26928209859557367}
      stance_knee: {kp: 39.549322665303976, kd: 1.279927155936982}
      swing_knee: {kp: 2.8080182088287, kd: 0.061120479090610226}
      stance_ankle: {kp: 34.4648736512255, kd: 0.38573228635804935}
      swing_ankle: {kp: 6.880700953353309, kd: 0.3785036246273458}
      hip_adduction: {kp: 15.4013663168263, kd: 1.0317520661494786}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048870355345883555, phi_a_st: -0.4562330416782071, dphi_b: -0.026114258173814704, dphi_k_st: 0.09967639525390082, dphi_k_sw: -0.010865906269906933, dphi_a_st: 0.06801775744181326, bias: -0.507018768615827}
      inter_leg: {phi_t_st: 0.032805155140727765, phi_il: 0.07840164566217953, phi_k_st: 0.026454281888474478, phi_k_sw: -0.15672909759215414, phi_a_st: 0.13257334511662802, dphi_il: -0.24710788650353838, bias: 0.5182548646572072}
      stance_knee: {phi_k_st: -0.10605585654874218, dphi_k_st: 0.17637241160340683, bias: 0.08836434533908383}
      swing_knee: {phi_k_sw: 0.14930821905713373, dphi_k_sw: 0.05375488446312911, bias: -0.15502453281393672}
      stance_ankle: {phi_b: -0.05000992358017188, phi_k_st: 0.008823466811204574, phi_a_st: 0.14741688671007613, phi_a_sw: 0.10553756962729953, dphi_t_st: -0.008422223941359391, dphi_il: 0.002180630152359056, dphi_k_st: -0.11364248210480687, dphi_a_st: -0.006030646083009882, dphi_a_sw: 0.010564149060224938, bias: -0.5668280569887653}
      swing_ankle: {phi_a_sw: 0.06326013472320283, dphi_a_sw: -0.11222818031449135, bias: 0.08787004227371718}
      hip_adduction: {phi_a_st: 0.17256527698392088, dphi_a_st: -0.06356170886766228, phi_roll: 0.04441758368044044, phi_yaw: -0.09825025639597725, phi_add: 0.1866122326001581, dphi_roll: 0.23637873741732207, dphi_yaw: 0.04976788716092441, dphi_add: -0.13714147555672687, bias: 0.15872764703621473}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8557418412327581, inter_leg: 0.9699488579523596, stance_knee: 0.9859048537789658, swing_knee: 0.8055181788282049, stance_ankle: 1.080183684625041, swing_ankle: 1.0751333702926469, hip_adduction: 0.8863843447934389}
    pd_gains:
      upper_body: {kp: 36.922335815995226, kd: 1.068316678286796}
      inter_leg: {kp: 28.11455311756414, kd: 0.30992215121638944}
      stance_knee: {kp: 39.58086438060107, kd: 1.3184899313058076}
      swing_knee: {kp: 2.7745341974394613, kd: 0.044833327493748236}
      stance_ankle: {kp: 34.54381910473644, kd: 0.3777044163187523}
      swing_ankle: {kp: 6.864403254277825, kd: 0.3640074732085436}
      hip_adduction: {kp: 15.42789724022824, kd: 1.0477021395937431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053102090485679466, phi_a_st: -0.3919781081784949, dphi_b: -0.044399177744276985, dphi_k_st: 0.10023520750791072, dphi_k_sw: 0.014507788739176703, dphi_a_st: 0.08551808135191943, bias: -0.5035687952966704}
      inter_leg: {phi_t_st: 0.07242424759050274, phi_il: 0.06390959006808226, phi_k_st: 0.019387004380201092, phi_k_sw: -0.14944132517315628, phi_a_st: 0.12653687571467018, dphi_il: -0.2428243883960599, bias: 0.5550860858754023}
      stance_knee: {phi_k_st: -0.10716034194994171, dphi_k_st: 0.2559728178671122, bias: 0.09533893344706235}
      swing_knee: {phi_k_sw: 0.16616817675591716, dphi_k_sw: 0.02109148764933981, bias: -0.14809695679345133}
      stance_ankle: {phi_b: -0.099737437992173, phi_k_st: -0.024441682476840282, phi_a_st: 0.1578621121504093, phi_a_sw: 0.10629584646495185, dphi_t_st: 0.002005273224533809, dphi_il: -0.018581888403759163, dphi_k_st: -0.05861879490729124, dphi_a_st: -0.0099831983495322, dphi_a_sw: 0.0295352171281524, bias: -0.5660312507420405}
      swing_ankle: {phi_a_sw: 0.027688795925961518, dphi_a_sw: -0.09015274408488308, bias: 0.08114491967865704}
      hip_adduction: {phi_a_st: 0.14749545646100007, dphi_a_st: -0.06983349687003584, phi_roll: 0.05974566988966012, phi_yaw: -0.09262787246617157, phi_add: 0.16870640949575996, dphi_roll: 0.22104388225678775, dphi_yaw: 0.08972773221857333, dphi_add: -0.1386735229921178, bias: 0.15253322724301374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9086335484737289, inter_leg: 0.9559075557896978, stance_knee: 0.9994243263084837, swing_knee: 0.8125651163584449, stance_ankle: 1.1034473664428157, swing_ankle: 1.0185542571212496, hip_adduction: 0.8877946620628271}
    pd_gains:
      upper_body: {kp: 36.906666780674776, kd: 1.125152574721159}
      inter_leg: {kp: 28.10567433507025, kd: 0.26497460513793053}
      stance_knee: {kp: 39.545754915682785, kd: 1.2708742877272983}
      swing_knee: {kp: 2.800483648546056, kd: 0.06822914551587946}
      stance_ankle: {kp: 34.491825971476885, kd: 0.37067604604979826}
      swing_ankle: {kp: 6.81963497386444, kd: 0.38080625626610826}
      hip_adduction: {kp: 15.40864544583551, kd: 1.0279424417083867}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.047303175801017165, phi_a_st: -0.4120763699458606, dphi_b: -0.033016416147676905, dphi_k_st: 0.05490625428453697, dphi_k_sw: 0.0068965956204741306, dphi_a_st: 0.07168519947942474, bias: -0.5066961798194899}
      inter_leg: {phi_t_st: 0.024487051920148738, phi_il: 0.04403733688359608, phi_k_st: 0.026266067119176225, phi_k_sw: -0.16543567589425276, phi_a_st: 0.13674010744277285, dphi_il: -0.25817605002558774, bias: 0.5297338541893718}
      stance_knee: {phi_k_st: -0.09802856819453808, dphi_k_st: 0.21698828973190426, bias: 0.0824032762239012}
      swing_knee: {phi_k_sw: 0.12499228113275168, dphi_k_sw: 0.03591071645444134, bias: -0.17734789789029426}
      stance_ankle: {phi_b: -0.06164517523633851, phi_k_st: 0.0017755453093047685, phi_a_st: 0.13662354248778547, phi_a_sw: 0.14426374012771695, dphi_t_st: -0.003274634658766944, dphi_il: 0.007790295166517518, dphi_k_st: -0.12151565378272104, dphi_a_st: 0.013141713179443251, dphi_a_sw: 0.013150454851023532, bias: -0.5743270490589764}
      swing_ankle: {phi_a_sw: 0.050979655961383145, dphi_a_sw: -0.13641301394115932, bias: 0.09859244725548257}
      hip_adduction: {phi_a_st: 0.18940364002141968, dphi_a_st: -0.059704657067746136, phi_roll: 0.04142564006584453, phi_yaw: -0.10768738829727087, phi_add: 0.1806528340804107, dphi_roll: 0.2262650075734676, dphi_yaw: 0.05618480856423075, dphi_add: -0.13639561227604718, bias: 0.16667008464870905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.908873678538197, inter_leg: 0.9628267562229577, stance_knee: 0.9890732910270681, swing_knee: 0.814042477724412, stance_ankle: 1.1111539096578753, swing_ankle: 1.0158891368576346, hip_adduction: 0.8855044036919898}
    pd_gains:
      upper_body: {kp: 36.904967442750184, kd: 1.139190105975612}
      inter_leg: {kp: 28.105008578557154, kd: 0.268074215837485}
      stance_knee: {kp: 39.546935632523684, kd: 1.267138846286949}
      swing_knee: {kp: 2.8018311619467844, kd: 0.07069274915444436}
      stance_ankle: {kp: 34.49077413697092, kd: 0.3742295630202673}
      swing_ankle: {kp: 6.830600741870276, kd: 0.3718279591936363}
      hip_adduction: {kp: 15.413203434924354, kd: 1.0309803119070866}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05858795205431936, phi_a_st: -0.4131351543955577, dphi_b: -0.03402343072422205, dphi_k_st: 0.05196120090006014, dphi_k_sw: 0.01422716019100674, dphi_a_st: 0.06313068338380323, bias: -0.5143766150313399}
      inter_leg: {phi_t_st: 0.02508807304819011, phi_il: 0.04270370007294385, phi_k_st: 0.03196392216780202, phi_k_sw: -0.16779556065560736, phi_a_st: 0.1484713482220439, dphi_il: -0.2615253491922337, bias: 0.5298395552082524}
      stance_knee: {phi_k_st: -0.10474725371130912, dphi_k_st: 0.21892554552123056, bias: 0.07759165450124245}
      swing_knee: {phi_k_sw: 0.12716645153892428, dphi_k_sw: 0.037306196350873184, bias: -0.17885329227425237}
      stance_ankle: {phi_b: -0.06063681897686797, phi_k_st: 0.0035761401384933333, phi_a_st: 0.13809663149414053, phi_a_sw: 0.15269043107536237, dphi_t_st: -0.007649760022155336, dphi_il: 0.01160446371750248, dphi_k_st: -0.12962023483610155, dphi_a_st: 0.010039356713144968, dphi_a_sw: 0.014168015462313593, bias: -0.5651654518362216}
      swing_ankle: {phi_a_sw: 0.046602646774659175, dphi_a_sw: -0.13268815749596607, bias: 0.10196067909219403}
      hip_adduction: {phi_a_st: 0.17957177909146577, dphi_a_st: -0.05335807088599223, phi_roll: 0.04876179039297529, phi_yaw: -0.11309122300980802, phi_add: 0.18821165856662225, dphi_roll: 0.23247790223754802, dphi_yaw: 0.04429842120642856, dphi_add: -0.1511434834965957, bias: 0.17019336453447925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8703389048505149, inter_leg: 0.9590399564022206, stance_knee: 0.9993059600383286, swing_knee: 0.8282229378107153, stance_ankle: 1.0996610803240285, swing_ankle: 1.0148825184283663, hip_adduction: 0.8782647647094517}
    pd_gains:
      upper_body: {kp: 36.92860590229677, kd: 1.1278800159550517}
      inter_leg: {kp: 28.107376537490357, kd: 0.2909065476657494}
      stance_knee: {kp: 39.5733451242442, kd: 1.266179801401599}
      swing_knee: {kp: 2.777003154521231, kd: 0.07159757967461698}
      stance_ankle: {kp: 34.48394154503192, kd: 0.38872362817506284}
      swing_ankle: {kp: 6.847445091778629, kd: 0.37988788422123254}
      hip_adduction: {kp: 15.392725036710962, kd: 1.0295763759035412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05395981974417534, phi_a_st: -0.4404026093652696, dphi_b: -0.03725620968226501, dphi_k_st: 0.12715406441961594, dphi_k_sw: 0.00038383510771243697, dphi_a_st: 0.08191240918533332, bias: -0.5086798216959217}
      inter_leg: {phi_t_st: 0.03940954308223028, phi_il: 0.05503196110440748, phi_k_st: 0.01676729540715059, phi_k_sw: -0.14141929316451826, phi_a_st: 0.12598898137040188, dphi_il: -0.26478906472219926, bias: 0.5216535791663608}
      stance_knee: {phi_k_st: -0.04664664065887338, dphi_k_st: 0.2153304402854354, bias: 0.06832149529635853}
      swing_knee: {phi_k_sw: 0.1571261088850456, dphi_k_sw: 0.03749952517873983, bias: -0.14794099680464634}
      stance_ankle: {phi_b: -0.055367849889746995, phi_k_st: 0.009033176193415317, phi_a_st: 0.15063897424506442, phi_a_sw: 0.14425280328381826, dphi_t_st: -0.006662850727066389, dphi_il: -0.0117567693925729, dphi_k_st: -0.14879403387694184, dphi_a_st: -0.018372831020114215, dphi_a_sw: 0.0025879419676232175, bias: -0.5622579585713025}
      swing_ankle: {phi_a_sw: 0.08992782925477273, dphi_a_sw: -0.15501827259001752, bias: 0.0705185606619521}
      hip_adduction: {phi_a_st: 0.18083538680683492, dphi_a_st: -0.07246036210988482, phi_roll: 0.04682704212903735, phi_yaw: -0.09593610145904831, phi_add: 0.17478980200001926, dphi_roll: 0.23419197349756204, dphi_yaw: 0.07496424823258874, dphi_add: -0.12244531126598918, bias: 0.17504906613603186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8527346970263036, inter_leg: 0.9797872709938452, stance_knee: 0.9948397454747037, swing_knee: 0.8113004792325857, stance_ankle: 1.0892303617805978, swing_ankle: 1.0196481518841018, hip_adduction: 0.8763021362941882}
    pd_gains:
      upper_body: {kp: 36.93494658943755, kd: 1.0198263010397661}
      inter_leg: {kp: 28.09917420106306, kd: 0.28431312827270055}
      stance_knee: {kp: 39.54648090197453, kd: 1.3062372771348578}
      swing_knee: {kp: 2.800447275337236, kd: 0.04899908931158586}
      stance_ankle: {kp: 34.529304726014075, kd: 0.39646734526625355}
      swing_ankle: {kp: 6.854553457918905, kd: 0.3569028820730681}
      hip_adduction: {kp: 15.419296161720547, kd: 1.0211643777795958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06718581695623144, phi_a_st: -0.4430697428344966, dphi_b: -0.03845739153226274, dphi_k_st: 0.14351225136880597, dphi_k_sw: 0.0037818409741789683, dphi_a_st: 0.07773148812425701, bias: -0.4847066212277013}
      inter_leg: {phi_t_st: 0.024890740226930472, phi_il: 0.05736781000051172, phi_k_st: 0.012117892558144088, phi_k_sw: -0.14856767824082068, phi_a_st: 0.1382472140764446, dphi_il: -0.285614554461945, bias: 0.5238551001455685}
      stance_knee: {phi_k_st: -0.0617911269443327, dphi_k_st: 0.20929029762170231, bias: 0.052272212076053884}
      swing_knee: {phi_k_sw: 0.1382826619238428, dphi_k_sw: 0.03759284500572266, bias: -0.14597291836479645}
      stance_ankle: {phi_b: -0.06466014854276095, phi_k_st: 0.0006540317726233553, phi_a_st: 0.15080370227664125, phi_a_sw: 0.11124386017151136, dphi_t_st: -0.006732046485552998, dphi_il: -0.008760688341610737, dphi_k_st: -0.1301709868458666, dphi_a_st: 0.005944034558286486, dphi_a_sw: 0.009273977745470785, bias: -0.5774578940531154}
      swing_ankle: {phi_a_sw: 0.04181535716518161, dphi_a_sw: -0.13467744639972024, bias: 0.08643000161863555}
      hip_adduction: {phi_a_st: 0.18071546183446643, dphi_a_st: -0.07247597632294922, phi_roll: 0.03497092406059852, phi_yaw: -0.10638849688029935, phi_add: 0.15943189719540438, dphi_roll: 0.23154012146533848, dphi_yaw: 0.06849018250510266, dphi_add: -0.12869570178378958, bias: 0.19432332938797914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8639017862385079, inter_leg: 0.9860220543101927, stance_knee: 1.009066416972897, swing_knee: 0.8406988923411443, stance_ankle: 1.10669703597022, swing_ankle: 1.0159172422013871, hip_adduction: 0.888534265264368}
    pd_gains:
      upper_body: {kp: 36.91196967243808, kd: 1.1217759070462234}
      inter_leg: {kp: 28.12610116152812, kd: 0.30167461641870075}
      stance_knee: {kp: 39.53043731957128, kd: 1.3107510689232398}
      swing_knee: {kp: 2.785789410584234, kd: 0.07139427155549066}
      stance_ankle: {kp: 34.53615956371045, kd: 0.4034712612973361}
      swing_ankle: {kp: 6.8620803500012535, kd: 0.37349189796839055}
      hip_adduction: {kp: 15.417709491515913, kd: 1.0179786078402824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07583504667112737, phi_a_st: -0.4172597546241782, dphi_b: -0.042835905031020895, dphi_k_st: 0.14542548198524854, dphi_k_sw: 0.0006680085592818286, dphi_a_st: 0.06671498577880829, bias: -0.4947354642284083}
      inter_leg: {phi_t_st: 0.030257434265136423, phi_il: 0.04415051738101143, phi_k_st: 0.0273995684780549, phi_k_sw: -0.17856814704763405, phi_a_st: 0.13448566888198338, dphi_il: -0.2898528769276276, bias: 0.5249869393022633}
      stance_knee: {phi_k_st: -0.08399891630783482, dphi_k_st: 0.23939852852456694, bias: 0.08029900942685983}
      swing_knee: {phi_k_sw: 0.10595611024993781, dphi_k_sw: 0.03265896838613929, bias: -0.17089657714535836}
      stance_ankle: {phi_b: -0.10616511315290697, phi_k_st: -0.01578110035595359, phi_a_st: 0.15222231199041145, phi_a_sw: 0.1181883085660127, dphi_t_st: 0.026976142939596298, dphi_il: -0.010625385768145153, dphi_k_st: -0.05170003999381954, dphi_a_st: 0.0007838125156675092, dphi_a_sw: 0.03278093019701834, bias: -0.5721412487832263}
      swing_ankle: {phi_a_sw: 0.050544961141684996, dphi_a_sw: -0.13483438474500192, bias: 0.09175500903745062}
      hip_adduction: {phi_a_st: 0.19529761234342954, dphi_a_st: -0.08176972153090771, phi_roll: 0.050191907862504236, phi_yaw: -0.11653623854275393, phi_add: 0.19047952034795085, dphi_roll: 0.23550362964852667, dphi_yaw: 0.05544065909049317, dphi_add: -0.14982490009608251, bias: 0.20112431967840352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8910539579951785, inter_leg: 0.961426352129231, stance_knee: 1.0066348128148614, swing_knee: 0.8332191434418523, stance_ankle: 1.11114686923263, swing_ankle: 1.0063365779411886, hip_adduction: 0.8862837213445365}
    pd_gains:
      upper_body: {kp: 36.91753384695973, kd: 1.0414709280422143}
      inter_leg: {kp: 28.12299114345828, kd: 0.2843834890091249}
      stance_knee: {kp: 39.54947291337422, kd: 1.2837712805311032}
      swing_knee: {kp: 2.791108821503461, kd: 0.06535192359903996}
      stance_ankle: {kp: 34.47660234055165, kd: 0.37208414302420645}
      swing_ankle: {kp: 6.866055029556102, kd: 0.36227938406957083}
      hip_adduction: {kp: 15.416443625246252, kd: 1.0306707229077712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05467490049953299, phi_a_st: -0.4143608964816918, dphi_b: -0.028004696861218085, dphi_k_st: 0.06194702457637229, dphi_k_sw: 0.00031208997796793904, dphi_a_st: 0.06683371447119986, bias: -0.511958933504134}
      inter_leg: {phi_t_st: 0.03548981921509848, phi_il: 0.0639779362566638, phi_k_st: -0.004486448063403802, phi_k_sw: -0.13252865147914822, phi_a_st: 0.14297201614490856, dphi_il: -0.26466262534821466, bias: 0.5279231303940995}
      stance_knee: {phi_k_st: -0.10326620911872134, dphi_k_st: 0.21217063782148876, bias: 0.08135273880749913}
      swing_knee: {phi_k_sw: 0.10486588586376883, dphi_k_sw: 0.05000591534656268, bias: -0.17414479529363264}
      stance_ankle: {phi_b: -0.06876688160287303, phi_k_st: -0.00717428943846829, phi_a_st: 0.156582072301163, phi_a_sw: 0.14970308049891723, dphi_t_st: -0.013838545553411446, dphi_il: -0.0033884957588546645, dphi_k_st: -0.05730154745135089, dphi_a_st: 0.0066265395723888836, dphi_a_sw: 0.0474375155817505, bias: -0.5628363991420656}
      swing_ankle: {phi_a_sw: 0.051041570753958244, dphi_a_sw: -0.09475947953800572, bias: 0.06654011854201068}
      hip_adduction: {phi_a_st: 0.15434700157213913, dphi_a_st: -0.07511701171698824, phi_roll: 0.05152922214030996, phi_yaw: -0.11507877406662487, phi_add: 0.1943042849117356, dphi_roll: 0.23198788559371372, dphi_yaw: 0.07905523238041294, dphi_add: -0.14001452801802922, bias: 0.1694469574759923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8574752462323832, inter_leg: 0.9692353878444742, stance_knee: 0.9813471986028613, swing_knee: 0.8228918748762197, stance_ankle: 1.0441338322669462, swing_ankle: 1.0093431715307934, hip_adduction: 0.8389134049585069}
    pd_gains:
      upper_body: {kp: 36.931146193508866, kd: 1.0457640788181828}
      inter_leg: {kp: 28.092644064708075, kd: 0.28139830276846006}
      stance_knee: {kp: 39.578915794335444, kd: 1.3090400091342536}
      swing_knee: {kp: 2.8057964792151755, kd: 0.06102105347216422}
      stance_ankle: {kp: 34.48454080355382, kd: 0.37624309249826954}
      swing_ankle: {kp: 6.8428669106288105, kd: 0.3508972623310195}
      hip_adduction: {kp: 15.405916090976882, kd: 1.050719940909206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07152740006278015, phi_a_st: -0.39678623034732047, dphi_b: -0.04111637682026366, dphi_k_st: 0.13213028561351325, dphi_k_sw: -0.001769144317659701, dphi_a_st: 0.08086626629477318, bias: -0.49998217059705297}
      inter_leg: {phi_t_st: 0.0713861622789147, phi_il: 0.03846680624072095, phi_k_st: 0.016338358311211353, phi_k_sw: -0.16047038883759482, phi_a_st: 0.1268553849449179, dphi_il: -0.2468071547081924, bias: 0.5247276875857168}
      stance_knee: {phi_k_st: -0.04362915915837397, dphi_k_st: 0.24970756216243997, bias: 0.052833820729881874}
      swing_knee: {phi_k_sw: 0.1721056626293841, dphi_k_sw: 0.037436276183687334, bias: -0.16945706419087259}
      stance_ankle: {phi_b: -0.06387637137542228, phi_k_st: -0.0010520095624408877, phi_a_st: 0.16989182736799932, phi_a_sw: 0.1507263192523775, dphi_t_st: 0.022067859656793625, dphi_il: -0.004980381833511645, dphi_k_st: -0.061068468048452305, dphi_a_st: -0.01345453518758718, dphi_a_sw: 0.012754647324529165, bias: -0.6091094726201561}
      swing_ankle: {phi_a_sw: 0.03281891490625647, dphi_a_sw: -0.08765531062487425, bias: 0.08263189280263206}
      hip_adduction: {phi_a_st: 0.1609049181578777, dphi_a_st: -0.06676694850444077, phi_roll: 0.05753488299128814, phi_yaw: -0.10257131141871799, phi_add: 0.16686467723441775, dphi_roll: 0.22819593296656665, dphi_yaw: 0.0712790221468503, dphi_add: -0.13422802504154624, bias: 0.21354788777581796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8761055723166348, inter_leg: 0.9670037542816208, stance_knee: 0.9799303092188756, swing_knee: 0.812108356253003, stance_ankle: 1.0936629332768166, swing_ankle: 1.0186517895228033, hip_adduction: 0.8382565965760391}
    pd_gains:
      upper_body: {kp: 36.93385778742168, kd: 1.1112973119798473}
      inter_leg: {kp: 28.10029125515678, kd: 0.30356439082495934}
      stance_knee: {kp: 39.57329432712523, kd: 1.2883041727667346}
      swing_knee: {kp: 2.791256642639907, kd: 0.06887996761094134}
      stance_ankle: {kp: 34.47309373282421, kd: 0.40384782708383665}
      swing_ankle: {kp: 6.855723953541827, kd: 0.3472457390238736}
      hip_adduction: {kp: 15.417233190763723, kd: 1.0454864965406974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05697846703071462, phi_a_st: -0.39860084303341864, dphi_b: -0.02314447173773475, dphi_k_st: 0.12910037602980748, dphi_k_sw: 0.006232168816750715, dphi_a_st: 0.08258468268380517, bias: -0.49698101635322167}
      inter_leg: {phi_t_st: 0.01908852553003241, phi_il: 0.0636683888865615, phi_k_st: 0.013282351646052105, phi_k_sw: -0.1452380588154425, phi_a_st: 0.14496032812215906, dphi_il: -0.23775686639262752, bias: 0.5414235291306576}
      stance_knee: {phi_k_st: -0.09454542059738828, dphi_k_st: 0.2371950688432547, bias: 0.07032173842309472}
      swing_knee: {phi_k_sw: 0.15330608887815053, dphi_k_sw: 0.05412393188188212, bias: -0.18280094459343155}
      stance_ankle: {phi_b: -0.06816150949549127, phi_k_st: -0.010905425590973572, phi_a_st: 0.15018094126164847, phi_a_sw: 0.15488147038200217, dphi_t_st: 0.007052036792794992, dphi_il: -0.011635730915358664, dphi_k_st: -0.0666335176434465, dphi_a_st: 0.0025479163585393344, dphi_a_sw: 0.0023967175263103283, bias: -0.5649697374959679}
      swing_ankle: {phi_a_sw: 0.027328619458342286, dphi_a_sw: -0.1346717534643392, bias: 0.0739870424020534}
      hip_adduction: {phi_a_st: 0.16816668277015845, dphi_a_st: -0.0640725189826907, phi_roll: 0.06478427745775588, phi_yaw: -0.10597269084506544, phi_add: 0.16020177794833915, dphi_roll: 0.22451668330943367, dphi_yaw: 0.06871785702040008, dphi_add: -0.12324763854519491, bias: 0.16566714785204828}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9072443170084235, inter_leg: 0.9494374821214013, stance_knee: 0.9974929847252918, swing_knee: 0.8200223075689801, stance_ankle: 1.1168378185763732, swing_ankle: 1.010339452241784, hip_adduction: 0.8873352530548065}
    pd_gains:
      upper_body: {kp: 36.90647788557996, kd: 1.131794324863534}
      inter_leg: {kp: 28.10919881206407, kd: 0.261754585843441}
      stance_knee: {kp: 39.55220230540749, kd: 1.269970517191671}
      swing_knee: {kp: 2.803699098944488, kd: 0.06685825192028347}
      stance_ankle: {kp: 34.47905413939878, kd: 0.37849178551966256}
      swing_ankle: {kp: 6.825285740714215, kd: 0.37295434639187824}
      hip_adduction: {kp: 15.408677086501898, kd: 1.0259698258520848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056305008031009705, phi_a_st: -0.41821976058764754, dphi_b: -0.035178551735659196, dphi_k_st: 0.04982273532389909, dphi_k_sw: 0.007528414063925166, dphi_a_st: 0.07153974070983997, bias: -0.5132890543720385}
      inter_leg: {phi_t_st: 0.02528188866293235, phi_il: 0.04360962970111376, phi_k_st: 0.032549302207893135, phi_k_sw: -0.1646111593641338, phi_a_st: 0.14337975808196537, dphi_il: -0.25236378143450644, bias: 0.5338033995406193}
      stance_knee: {phi_k_st: -0.10276622561937498, dphi_k_st: 0.2275818205691173, bias: 0.08313571229723098}
      swing_knee: {phi_k_sw: 0.11802821898274465, dphi_k_sw: 0.032108941824420874, bias: -0.1828087171629014}
      stance_ankle: {phi_b: -0.05733807885870919, phi_k_st: -0.00742444619752946, phi_a_st: 0.13710623191862892, phi_a_sw: 0.15053901678136422, dphi_t_st: 0.010729535745161754, dphi_il: -0.00040717695423247297, dphi_k_st: -0.12687021269652782, dphi_a_st: 0.014173704871737589, dphi_a_sw: 0.013899370078104635, bias: -0.5875799432685754}
      swing_ankle: {phi_a_sw: 0.04948435027332992, dphi_a_sw: -0.13814829095012454, bias: 0.10173862401273479}
      hip_adduction: {phi_a_st: 0.18548302700238994, dphi_a_st: -0.06175815934023854, phi_roll: 0.047203615716191166, phi_yaw: -0.11670200786449779, phi_add: 0.18475022170525282, dphi_roll: 0.217026649625287, dphi_yaw: 0.057369334827535395, dphi_add: -0.1455706725828372, bias: 0.156125965761681}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9029955228307467, inter_leg: 0.9558905180733643, stance_knee: 1.009860298299424, swing_knee: 0.8162588226303505, stance_ankle: 1.0417086183165214, swing_ankle: 1.030672349344851, hip_adduction: 0.8925481139053354}
    pd_gains:
      upper_body: {kp: 36.949681604803644, kd: 1.0684863614778428}
      inter_leg: {kp: 28.083153193614386, kd: 0.26939468575776493}
      stance_knee: {kp: 39.54582098395381, kd: 1.3000015467455905}
      swing_knee: {kp: 2.809114230845854, kd: 0.06119728841679084}
      stance_ankle: {kp: 34.50547621468266, kd: 0.38737858135576003}
      swing_ankle: {kp: 6.832141707733731, kd: 0.4027504288149595}
      hip_adduction: {kp: 15.411027123459967, kd: 1.0123187772112872}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05019754738424104, phi_a_st: -0.41984992374540486, dphi_b: -0.035664543484021, dphi_k_st: 0.14089312460382478, dphi_k_sw: 0.002967493901349685, dphi_a_st: 0.09506448070137542, bias: -0.49055164939268775}
      inter_leg: {phi_t_st: 0.04983096084902027, phi_il: 0.03726174517674018, phi_k_st: 0.011552734491897663, phi_k_sw: -0.16360437185155907, phi_a_st: 0.13293180962519668, dphi_il: -0.280265956893171, bias: 0.5159313443164409}
      stance_knee: {phi_k_st: -0.039879258932314386, dphi_k_st: 0.23609060582971744, bias: 0.04868834417404674}
      swing_knee: {phi_k_sw: 0.1469994508860878, dphi_k_sw: 0.03429527939796629, bias: -0.16672313845220393}
      stance_ankle: {phi_b: -0.06765393560751348, phi_k_st: -0.0015728834990120467, phi_a_st: 0.17262299912357057, phi_a_sw: 0.1328655662609939, dphi_t_st: 0.004147679125846928, dphi_il: -0.015603432801056251, dphi_k_st: -0.08366936364698138, dphi_a_st: -0.024299928808606278, dphi_a_sw: 0.006735069586098126, bias: -0.5688271184467459}
      swing_ankle: {phi_a_sw: 0.029638311576645877, dphi_a_sw: -0.13998712306490765, bias: 0.08324741447559778}
      hip_adduction: {phi_a_st: 0.17266156907784422, dphi_a_st: -0.06608730350442649, phi_roll: 0.06304952415932695, phi_yaw: -0.086650848905047, phi_add: 0.16877133026538504, dphi_roll: 0.22702999164275556, dphi_yaw: 0.05780752574160871, dphi_add: -0.14225336456894125, bias: 0.179251647028912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.882599312353609, inter_leg: 0.9528135885889214, stance_knee: 0.98873219170729, swing_knee: 0.8009617703318515, stance_ankle: 1.0762201617459775, swing_ankle: 1.0231807538283304, hip_adduction: 0.8778428996924162}
    pd_gains:
      upper_body: {kp: 36.92288055803479, kd: 1.0554289774236973}
      inter_leg: {kp: 28.10625470607191, kd: 0.2966058060845587}
      stance_knee: {kp: 39.57139639463283, kd: 1.3025172777087506}
      swing_knee: {kp: 2.8170781649012593, kd: 0.06278667653999234}
      stance_ankle: {kp: 34.49750030857609, kd: 0.3857085957388086}
      swing_ankle: {kp: 6.85695159407866, kd: 0.3652632755024164}
      hip_adduction: {kp: 15.410666975075799, kd: 1.0258049151974755}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05481304215950958, phi_a_st: -0.3889145813760204, dphi_b: -0.02676160576121145, dphi_k_st: 0.0976634936193417, dphi_k_sw: 0.0037598692462383143, dphi_a_st: 0.07125598725893845, bias: -0.5229021918747927}
      inter_leg: {phi_t_st: 0.025660831450897162, phi_il: 0.06459160673540028, phi_k_st: 0.006983810448998395, phi_k_sw: -0.12392989039907185, phi_a_st: 0.1466597742496394, dphi_il: -0.26236181004072107, bias: 0.5260730551182183}
      stance_knee: {phi_k_st: -0.09316606769590371, dphi_k_st: 0.2209438136871847, bias: 0.06911242319152625}
      swing_knee: {phi_k_sw: 0.14890656968426902, dphi_k_sw: 0.030465421966527396, bias: -0.1794786820798489}
      stance_ankle: {phi_b: -0.05445481584997583, phi_k_st: -0.006142277079338565, phi_a_st: 0.1379624862238148, phi_a_sw: 0.1313460079085974, dphi_t_st: -0.006730691847448667, dphi_il: 0.007020747876356532, dphi_k_st: -0.08260144658440953, dphi_a_st: 0.002984030830126195, dphi_a_sw: 0.027363162179382762, bias: -0.570097252691766}
      swing_ankle: {phi_a_sw: 0.01771071989963296, dphi_a_sw: -0.1363523890408344, bias: 0.09194925635419313}
      hip_adduction: {phi_a_st: 0.16798486549071454, dphi_a_st: -0.07251984740694507, phi_roll: 0.052437408661608884, phi_yaw: -0.11360061188415385, phi_add: 0.16579750652218608, dphi_roll: 0.22051985829828996, dphi_yaw: 0.047801610914396185, dphi_add: -0.14408541377802464, bias: 0.17565097507312355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9078754503283358, inter_leg: 0.954975616874571, stance_knee: 0.9672578082303754, swing_knee: 0.8166743075275602, stance_ankle: 1.0980101966240516, swing_ankle: 1.0111820452327303, hip_adduction: 0.8263135361717128}
    pd_gains:
      upper_body: {kp: 36.947674015318555, kd: 1.064301544972576}
      inter_leg: {kp: 28.0919244966147, kd: 0.27970280895276056}
      stance_knee: {kp: 39.55993981065679, kd: 1.2882289965127522}
      swing_knee: {kp: 2.8048437504357735, kd: 0.058635510058889825}
      stance_ankle: {kp: 34.5537843701929, kd: 0.3831202527785847}
      swing_ankle: {kp: 6.87038338881843, kd: 0.3674977759412103}
      hip_adduction: {kp: 15.402497298291792, kd: 1.0171909244686315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060599244108404435, phi_a_st: -0.40927455190790835, dphi_b: -0.023378681287157692, dphi_k_st: 0.16508566523239984, dphi_k_sw: -0.004924249810186675, dphi_a_st: 0.07644485757957455, bias: -0.4872642345874836}
      inter_leg: {phi_t_st: 0.06418967414386904, phi_il: 0.07783506125511148, phi_k_st: 0.010987757738328703, phi_k_sw: -0.15783823068734024, phi_a_st: 0.13597493337767605, dphi_il: -0.2649282655443202, bias: 0.5607150878897155}
      stance_knee: {phi_k_st: -0.06713190391382638, dphi_k_st: 0.24014080882069982, bias: 0.06244761735647281}
      swing_knee: {phi_k_sw: 0.14881051697868228, dphi_k_sw: 0.03891236202333555, bias: -0.15906041481970923}
      stance_ankle: {phi_b: -0.09961219113366596, phi_k_st: -0.0366351404853086, phi_a_st: 0.13377691377398532, phi_a_sw: 0.10235936653406605, dphi_t_st: 0.016021038988265016, dphi_il: -0.002764134760025267, dphi_k_st: -0.07505557950833888, dphi_a_st: -0.015093603273509112, dphi_a_sw: -0.0016479313901847596, bias: -0.5761077663340409}
      swing_ankle: {phi_a_sw: 0.052324764415562795, dphi_a_sw: -0.13616414525948678, bias: 0.0895089998330332}
      hip_adduction: {phi_a_st: 0.1522045414683591, dphi_a_st: -0.06478029633333375, phi_roll: 0.0512593040268582, phi_yaw: -0.09266629955483932, phi_add: 0.16249590823747656, dphi_roll: 0.23057047972295533, dphi_yaw: 0.06366555567722323, dphi_add: -0.14116722483057295, bias: 0.19254537994858667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9048231301846394, inter_leg: 0.9565565264883386, stance_knee: 1.0060081012835107, swing_knee: 0.8142886470178365, stance_ankle: 1.0681947096013613, swing_ankle: 1.02515314114831, hip_adduction: 0.9003102403213096}
    pd_gains:
      upper_body: {kp: 36.922562317769696, kd: 1.113977829752128}
      inter_leg: {kp: 28.091062088623413, kd: 0.2897188499719185}
      stance_knee: {kp: 39.58310878777518, kd: 1.2945705060916957}
      swing_knee: {kp: 2.8101899677273243, kd: 0.05507474598812393}
      stance_ankle: {kp: 34.48128642764172, kd: 0.38259164267508255}
      swing_ankle: {kp: 6.832775574169659, kd: 0.4021080896101416}
      hip_adduction: {kp: 15.407236860548268, kd: 1.018201871403107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.063129959240667, phi_a_st: -0.3927970991397789, dphi_b: -0.028667751058711177, dphi_k_st: 0.09980683687296378, dphi_k_sw: 0.006270316689659562, dphi_a_st: 0.09595459648597791, bias: -0.4906768740219003}
      inter_leg: {phi_t_st: 0.03944330459179604, phi_il: 0.06957081043630085, phi_k_st: 0.017978477235136823, phi_k_sw: -0.1318186412555529, phi_a_st: 0.1347000016010262, dphi_il: -0.24325777615988603, bias: 0.5208870743952705}
      stance_knee: {phi_k_st: -0.03954956164135454, dphi_k_st: 0.20361103247260973, bias: 0.039938209170154955}
      swing_knee: {phi_k_sw: 0.17449737688089784, dphi_k_sw: 0.04984816546619323, bias: -0.17771487565703922}
      stance_ankle: {phi_b: -0.07266837592782141, phi_k_st: 0.00669632491346277, phi_a_st: 0.13534524523900338, phi_a_sw: 0.13213135245009716, dphi_t_st: -0.001220719808065384, dphi_il: -0.0041022711219700515, dphi_k_st: -0.0837020318019291, dphi_a_st: -0.02533432551983328, dphi_a_sw: 0.016075681354457937, bias: -0.5868540445786681}
      swing_ankle: {phi_a_sw: 0.03421263370022147, dphi_a_sw: -0.1387489750476795, bias: 0.07486248805560845}
      hip_adduction: {phi_a_st: 0.1798301666512651, dphi_a_st: -0.08054217751375294, phi_roll: 0.06269262873085968, phi_yaw: -0.09254250963624004, phi_add: 0.1733663524432875, dphi_roll: 0.23137443004579866, dphi_yaw: 0.05899568360653922, dphi_add: -0.13723024558735597, bias: 0.20027033409060802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8444517720043314, inter_leg: 0.9611067613593824, stance_knee: 1.014258348769814, swing_knee: 0.8094283872055635, stance_ankle: 1.0835472243558175, swing_ankle: 1.07231322514828, hip_adduction: 0.87675559297928}
    pd_gains:
      upper_body: {kp: 36.911269376671974, kd: 1.1328157610575769}
      inter_leg: {kp: 28.109110333191136, kd: 0.27241937739677047}
      stance_knee: {kp: 39.56246342243824, kd: 1.2548617487108422}
      swing_knee: {kp: 2.8075784710855403, kd: 0.07187357100401005}
      stance_ankle: {kp: 34.53030401309059, kd: 0.3798957974269142}
      swing_ankle: {kp: 6.826530356548294, kd: 0.3816604335000544}
      hip_adduction: {kp: 15.416787875466227, kd: 1.032683502025396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05403225020516716, phi_a_st: -0.42384294563063923, dphi_b: -0.03133150449470125, dphi_k_st: 0.10928349390201017, dphi_k_sw: 0.00998127630569472, dphi_a_st: 0.0775575292875656, bias: -0.5110022273086091}
      inter_leg: {phi_t_st: 0.03540743083029189, phi_il: 0.05585888633999028, phi_k_st: 0.013616572227395861, phi_k_sw: -0.14446322752884397, phi_a_st: 0.13467848921667916, dphi_il: -0.2644897256459431, bias: 0.5363553118339497}
      stance_knee: {phi_k_st: -0.1060446929525462, dphi_k_st: 0.22900749770917794, bias: 0.07381683259998081}
      swing_knee: {phi_k_sw: 0.1678547061126683, dphi_k_sw: 0.024070298467082807, bias: -0.17610153816559038}
      stance_ankle: {phi_b: -0.046986405178647876, phi_k_st: 0.007091121932450266, phi_a_st: 0.1461204636996273, phi_a_sw: 0.10657768894667516, dphi_t_st: -0.02506590910583754, dphi_il: 0.0010290603835892038, dphi_k_st: -0.04464807105783277, dphi_a_st: 0.013215202963815537, dphi_a_sw: 0.021101772009911715, bias: -0.5599154921883746}
      swing_ankle: {phi_a_sw: 0.04390867319607983, dphi_a_sw: -0.12951906435292748, bias: 0.07150384018800536}
      hip_adduction: {phi_a_st: 0.14505041584967598, dphi_a_st: -0.051661075002273044, phi_roll: 0.04198319016724016, phi_yaw: -0.09742470044874788, phi_add: 0.1934617364564511, dphi_roll: 0.23209502483994202, dphi_yaw: 0.06987032047866817, dphi_add: -0.1474729946642983, bias: 0.1653901338551885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8796268412466952, inter_leg: 0.9499216789482567, stance_knee: 0.9959439125196645, swing_knee: 0.810259360968335, stance_ankle: 1.0805226705583146, swing_ankle: 1.0098165629429912, hip_adduction: 0.8481979709467852}
    pd_gains:
      upper_body: {kp: 36.93505131669759, kd: 1.0186868623982586}
      inter_leg: {kp: 28.144359195861973, kd: 0.2882793119341485}
      stance_knee: {kp: 39.57434631607114, kd: 1.2802038539632061}
      swing_knee: {kp: 2.7568350797728347, kd: 0.06955405584055065}
      stance_ankle: {kp: 34.530363812898145, kd: 0.3576866952725304}
      swing_ankle: {kp: 6.845386680670217, kd: 0.39121915738131663}
      hip_adduction: {kp: 15.429786945906802, kd: 1.0448392545481833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06086881721597904, phi_a_st: -0.44391009440461404, dphi_b: -0.04951282424095623, dphi_k_st: 0.09560444137673252, dphi_k_sw: 0.013469062259519065, dphi_a_st: 0.07284479473022903, bias: -0.5061818076480995}
      inter_leg: {phi_t_st: 0.029203721288731017, phi_il: 0.06768788165662293, phi_k_st: 0.015947377615450273, phi_k_sw: -0.15135761198607883, phi_a_st: 0.12916962995342762, dphi_il: -0.2697734573599367, bias: 0.5318225656366287}
      stance_knee: {phi_k_st: -0.08250539172901503, dphi_k_st: 0.16481417846090668, bias: 0.060510846719443095}
      swing_knee: {phi_k_sw: 0.16860538832944097, dphi_k_sw: 0.014651987865799517, bias: -0.13723726171609013}
      stance_ankle: {phi_b: -0.08484924006726192, phi_k_st: -0.01979937908316646, phi_a_st: 0.1697475659694646, phi_a_sw: 0.126053028400282, dphi_t_st: 0.008800256090751133, dphi_il: -0.017875005701009892, dphi_k_st: -0.13814062104665276, dphi_a_st: 0.020572397893077507, dphi_a_sw: 0.022156613651752734, bias: -0.586158495288477}
      swing_ankle: {phi_a_sw: 0.06705341031008333, dphi_a_sw: -0.13220321710834634, bias: 0.07160141144457761}
      hip_adduction: {phi_a_st: 0.16876844895998977, dphi_a_st: -0.06194623004721495, phi_roll: 0.051295679846496, phi_yaw: -0.08165025656480215, phi_add: 0.16030703795427717, dphi_roll: 0.22623487257647326, dphi_yaw: 0.08112481389753394, dphi_add: -0.15098692049236478, bias: 0.16214509392908116}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8394302827395318, inter_leg: 0.9643825683985437, stance_knee: 0.9951409438602573, swing_knee: 0.8254685267122619, stance_ankle: 1.0892404934444073, swing_ankle: 1.0205060699342905, hip_adduction: 0.916138722543891}
    pd_gains:
      upper_body: {kp: 36.92336986380216, kd: 1.053727980309281}
      inter_leg: {kp: 28.11400293416818, kd: 0.2705895857665794}
      stance_knee: {kp: 39.52642219536769, kd: 1.2570032321277012}
      swing_knee: {kp: 2.796008484929544, kd: 0.06256520584273302}
      stance_ankle: {kp: 34.498720554750726, kd: 0.37640046966494667}
      swing_ankle: {kp: 6.858063670381572, kd: 0.36468253786156}
      hip_adduction: {kp: 15.411311437537687, kd: 1.0225342898901266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06208065233288469, phi_a_st: -0.43712903863683006, dphi_b: -0.025430154840232283, dphi_k_st: 0.04579580868077447, dphi_k_sw: 0.005924816047753281, dphi_a_st: 0.09058895124254118, bias: -0.5128704302584071}
      inter_leg: {phi_t_st: 0.020952455921972014, phi_il: 0.05597421446262026, phi_k_st: 0.030659053055317805, phi_k_sw: -0.1387934716835498, phi_a_st: 0.1490707821148568, dphi_il: -0.26028509250203596, bias: 0.5183091126608503}
      stance_knee: {phi_k_st: -0.08030791480338625, dphi_k_st: 0.2178513720697375, bias: 0.0842350962444113}
      swing_knee: {phi_k_sw: 0.14014880560981705, dphi_k_sw: 0.030698542741583144, bias: -0.18065472862019327}
      stance_ankle: {phi_b: -0.05220690691972174, phi_k_st: -0.002047932630787724, phi_a_st: 0.13619328522408997, phi_a_sw: 0.15907982156600223, dphi_t_st: -0.015258949524344222, dphi_il: -0.0006562380468218779, dphi_k_st: -0.12398538147210528, dphi_a_st: 0.0006921602490650811, dphi_a_sw: 0.025999979235352327, bias: -0.581633317568168}
      swing_ankle: {phi_a_sw: 0.04476593068692728, dphi_a_sw: -0.12735389409361786, bias: 0.08072139136502696}
      hip_adduction: {phi_a_st: 0.16556331633149743, dphi_a_st: -0.07015469361613237, phi_roll: 0.04913664101504427, phi_yaw: -0.08734770897063014, phi_add: 0.1613009661944565, dphi_roll: 0.22884032792527062, dphi_yaw: 0.048267364139113304, dphi_add: -0.154127281083254, bias: 0.153252109600174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9057220283678509, inter_leg: 0.9514364247622807, stance_knee: 1.0010487292751624, swing_knee: 0.8228918748762197, stance_ankle: 1.0441338322669462, swing_ankle: 1.0287988486307922, hip_adduction: 0.834654357254847}
    pd_gains:
      upper_body: {kp: 36.934231986264635, kd: 1.0457640788181828}
      inter_leg: {kp: 28.104806241538764, kd: 0.2954655904602534}
      stance_knee: {kp: 39.57666943394993, kd: 1.2741696536838143}
      swing_knee: {kp: 2.8057964792151755, kd: 0.06102105347216422}
      stance_ankle: {kp: 34.49567473984284, kd: 0.37624309249826954}
      swing_ankle: {kp: 6.8239025784176786, kd: 0.39015991562529584}
      hip_adduction: {kp: 15.412420937608259, kd: 1.0172472006838942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05731703476127693, phi_a_st: -0.4225090203134521, dphi_b: -0.03152693117287259, dphi_k_st: 0.13731641130291028, dphi_k_sw: -0.001769144317659701, dphi_a_st: 0.0772314542891287, bias: -0.48803222029130083}
      inter_leg: {phi_t_st: 0.05527101012943023, phi_il: 0.03126290461049312, phi_k_st: 0.017019422166748198, phi_k_sw: -0.14908981758684736, phi_a_st: 0.13319934900398012, dphi_il: -0.27002898558321065, bias: 0.5260519094796018}
      stance_knee: {phi_k_st: -0.04362915915837397, dphi_k_st: 0.23401893465730553, bias: 0.08340260810735119}
      swing_knee: {phi_k_sw: 0.15301391574550707, dphi_k_sw: 0.04808690178346449, bias: -0.15361042501081887}
      stance_ankle: {phi_b: -0.062036421762812155, phi_k_st: -0.022116486237518353, phi_a_st: 0.16989182736799932, phi_a_sw: 0.1507263192523775, dphi_t_st: -0.007717942002914097, dphi_il: -0.004285575840785536, dphi_k_st: -0.1414514914313832, dphi_a_st: -0.01345453518758718, dphi_a_sw: 0.011894293505250186, bias: -0.5712224820959417}
      swing_ankle: {phi_a_sw: 0.04127112691767628, dphi_a_sw: -0.139136186301256, bias: 0.08419111920828198}
      hip_adduction: {phi_a_st: 0.17112895992434599, dphi_a_st: -0.07132638101257842, phi_roll: 0.046902637060113495, phi_yaw: -0.09113763003638245, phi_add: 0.16592776053068825, dphi_roll: 0.23310152092511627, dphi_yaw: 0.07344214360194008, dphi_add: -0.12121005072309812, bias: 0.17182366604776872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8756958807573739, inter_leg: 0.9776653521884703, stance_knee: 1.0019398549276157, swing_knee: 0.824562831891936, stance_ankle: 1.1011344668602312, swing_ankle: 1.024774133644779, hip_adduction: 0.8955563285537633}
    pd_gains:
      upper_body: {kp: 36.91754705400747, kd: 1.125943029775263}
      inter_leg: {kp: 28.103453452459913, kd: 0.30135984985223846}
      stance_knee: {kp: 39.520039876438254, kd: 1.2862981218015679}
      swing_knee: {kp: 2.789524079370848, kd: 0.0758909176898486}
      stance_ankle: {kp: 34.470889495842236, kd: 0.40074673342767636}
      swing_ankle: {kp: 6.852963304551146, kd: 0.3594500422707762}
      hip_adduction: {kp: 15.40971536338551, kd: 1.0214554010692736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07027949473529069, phi_a_st: -0.4130272822402393, dphi_b: -0.044368218509812596, dphi_k_st: 0.12431597649692161, dphi_k_sw: 0.0019696427298468745, dphi_a_st: 0.0808582898428969, bias: -0.48711762077374904}
      inter_leg: {phi_t_st: 0.019646747772414194, phi_il: 0.06129078686816582, phi_k_st: 0.029175071991645006, phi_k_sw: -0.14945701313836726, phi_a_st: 0.1452545740159075, dphi_il: -0.2873695882991269, bias: 0.5381621067034559}
      stance_knee: {phi_k_st: -0.08887025228906306, dphi_k_st: 0.22725963996844, bias: 0.07776719176353927}
      swing_knee: {phi_k_sw: 0.18840753016178186, dphi_k_sw: 0.030666265416814414, bias: -0.1867372920811313}
      stance_ankle: {phi_b: -0.07144634786253554, phi_k_st: -0.007792689768896691, phi_a_st: 0.18988250129949968, phi_a_sw: 0.15886134434540491, dphi_t_st: 0.004911036984024207, dphi_il: -0.02379641356966223, dphi_k_st: -0.07371999906647121, dphi_a_st: -0.006165154666794957, dphi_a_sw: 0.003654193866546058, bias: -0.5601898454921043}
      swing_ankle: {phi_a_sw: 0.03351905038791935, dphi_a_sw: -0.13710328818771672, bias: 0.08094560311789044}
      hip_adduction: {phi_a_st: 0.1684160093532206, dphi_a_st: -0.08578347370726414, phi_roll: 0.062201874760942556, phi_yaw: -0.10075135486438613, phi_add: 0.16167854790873143, dphi_roll: 0.23770724876544827, dphi_yaw: 0.07499132134075163, dphi_add: -0.14476760164372224, bias: 0.18121049897012712}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8783418810785368, inter_leg: 0.974025689967636, stance_knee: 0.983878225784267, swing_knee: 0.813610909137942, stance_ankle: 1.07550771660589, swing_ankle: 0.9977115719444846, hip_adduction: 0.8381863584247906}
    pd_gains:
      upper_body: {kp: 36.92727863607407, kd: 1.12134553328911}
      inter_leg: {kp: 28.116697368211604, kd: 0.29293309975107745}
      stance_knee: {kp: 39.57582756455422, kd: 1.3174878843422024}
      swing_knee: {kp: 2.7716320045371248, kd: 0.06898545745454991}
      stance_ankle: {kp: 34.47821883350139, kd: 0.4009539681677206}
      swing_ankle: {kp: 6.8592608137094295, kd: 0.3602650944669751}
      hip_adduction: {kp: 15.390326154128678, kd: 1.0436580687495052}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05017309976227882, phi_a_st: -0.4440859734929816, dphi_b: -0.023574932011402677, dphi_k_st: 0.1280129367313865, dphi_k_sw: -0.0012462021966177187, dphi_a_st: 0.07310642318248067, bias: -0.5036279020361613}
      inter_leg: {phi_t_st: 0.018971368402374338, phi_il: 0.05219785441700417, phi_k_st: 0.01621890324982744, phi_k_sw: -0.14999136180965347, phi_a_st: 0.14841091904818743, dphi_il: -0.243320429862498, bias: 0.544595371386188}
      stance_knee: {phi_k_st: -0.10000825384365605, dphi_k_st: 0.23471335947255234, bias: 0.06613262336043109}
      swing_knee: {phi_k_sw: 0.15008916416654192, dphi_k_sw: 0.05524490203593285, bias: -0.14022347674874228}
      stance_ankle: {phi_b: -0.0661813816818168, phi_k_st: -0.0344775397559129, phi_a_st: 0.14213469360352854, phi_a_sw: 0.14982880834291862, dphi_t_st: -0.009386054770633423, dphi_il: 0.0035804773950245026, dphi_k_st: -0.07402542850099565, dphi_a_st: -0.008062240232134395, dphi_a_sw: 0.0024882928773236543, bias: -0.5548961195534358}
      swing_ankle: {phi_a_sw: 0.028925613518127072, dphi_a_sw: -0.14538428682309298, bias: 0.08368861222880726}
      hip_adduction: {phi_a_st: 0.1670799998502543, dphi_a_st: -0.07455463907467968, phi_roll: 0.053905735515150245, phi_yaw: -0.10355690689134425, phi_add: 0.17675984317825025, dphi_roll: 0.2304662813557345, dphi_yaw: 0.06834104394247893, dphi_add: -0.11926962879517673, bias: 0.1812773862297529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8756618230578131, inter_leg: 0.9632657804264019, stance_knee: 1.009066416972897, swing_knee: 0.8098945417376289, stance_ankle: 1.0884753076979545, swing_ankle: 1.0741278913380627, hip_adduction: 0.8820375456524204}
    pd_gains:
      upper_body: {kp: 36.91323840828447, kd: 1.114419463953611}
      inter_leg: {kp: 28.118794002481142, kd: 0.3151589942810266}
      stance_knee: {kp: 39.557543148393854, kd: 1.272115563387894}
      swing_knee: {kp: 2.821062674835926, kd: 0.05240948957022981}
      stance_ankle: {kp: 34.54109888050244, kd: 0.3863950042605485}
      swing_ankle: {kp: 6.8620803500012535, kd: 0.37067647441885493}
      hip_adduction: {kp: 15.41289502629792, kd: 1.025104519977433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05326317501999572, phi_a_st: -0.42064704588266794, dphi_b: -0.03875524516052926, dphi_k_st: 0.06395297851311776, dphi_k_sw: 0.0006680085592818286, dphi_a_st: 0.08813476128076332, bias: -0.511700434023602}
      inter_leg: {phi_t_st: 0.030257434265136423, phi_il: 0.04415051738101143, phi_k_st: 0.04091048328842791, phi_k_sw: -0.15131363379293425, phi_a_st: 0.13448566888198338, dphi_il: -0.27156239766672524, bias: 0.5249869393022633}
      stance_knee: {phi_k_st: -0.10146043796273295, dphi_k_st: 0.23519314312129214, bias: 0.08489384709972472}
      swing_knee: {phi_k_sw: 0.17215720835166848, dphi_k_sw: 0.03723882635076141, bias: -0.17089657714535836}
      stance_ankle: {phi_b: -0.06857998891447199, phi_k_st: -0.01578110035595359, phi_a_st: 0.15831768261880608, phi_a_sw: 0.10859994330983141, dphi_t_st: -0.00835278423860162, dphi_il: -0.021552365691579763, dphi_k_st: -0.0498426366761771, dphi_a_st: -0.014034482499750742, dphi_a_sw: 0.012501163398367916, bias: -0.5721412487832263}
      swing_ankle: {phi_a_sw: 0.045945040258594014, dphi_a_sw: -0.11726489896794819, bias: 0.0637784694756894}
      hip_adduction: {phi_a_st: 0.14892230593285183, dphi_a_st: -0.0669313313372672, phi_roll: 0.050191907862504236, phi_yaw: -0.09197837865571225, phi_add: 0.19047952034795085, dphi_roll: 0.2261264561258834, dphi_yaw: 0.05870136607674379, dphi_add: -0.13590132184144604, bias: 0.15723780564168732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8797853108438695, inter_leg: 0.9668444765402904, stance_knee: 0.980378027386072, swing_knee: 0.8198854690163134, stance_ankle: 1.0909195909864344, swing_ankle: 1.0121006800848897, hip_adduction: 0.9129969196192491}
    pd_gains:
      upper_body: {kp: 36.92612930656108, kd: 1.0426015766698102}
      inter_leg: {kp: 28.114541125443697, kd: 0.261075251561822}
      stance_knee: {kp: 39.53479838377392, kd: 1.277252191335464}
      swing_knee: {kp: 2.80981759063461, kd: 0.07810743761884226}
      stance_ankle: {kp: 34.47116437880246, kd: 0.4012526708447542}
      swing_ankle: {kp: 6.836071681507686, kd: 0.3964032412096429}
      hip_adduction: {kp: 15.401805091090234, kd: 1.0294741802171348}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06028659853098067, phi_a_st: -0.4432829077593845, dphi_b: -0.05359124278124624, dphi_k_st: 0.14092611631498253, dphi_k_sw: 0.01539227363112081, dphi_a_st: 0.06214089400044735, bias: -0.5164736142892911}
      inter_leg: {phi_t_st: 0.016899743478004402, phi_il: 0.07478739379953442, phi_k_st: 0.02104131030989637, phi_k_sw: -0.12727881914367306, phi_a_st: 0.13020472650692938, dphi_il: -0.2593623120254781, bias: 0.5206430542001766}
      stance_knee: {phi_k_st: -0.06565987130818057, dphi_k_st: 0.16186280943810358, bias: 0.057136565256488685}
      swing_knee: {phi_k_sw: 0.1424632447615269, dphi_k_sw: 0.0189206436876195, bias: -0.14881518067770913}
      stance_ankle: {phi_b: -0.07332513844210577, phi_k_st: -0.015042320318491884, phi_a_st: 0.15036433616678185, phi_a_sw: 0.14542961894903397, dphi_t_st: 0.012739608404228372, dphi_il: -0.000978315984255918, dphi_k_st: -0.10953563590786611, dphi_a_st: -0.007010198852586739, dphi_a_sw: 0.04386570562887257, bias: -0.569780923861726}
      swing_ankle: {phi_a_sw: 0.07860441664675917, dphi_a_sw: -0.13862051687948815, bias: 0.07678524191400439}
      hip_adduction: {phi_a_st: 0.13576921053650215, dphi_a_st: -0.06019873100760385, phi_roll: 0.05276768178983647, phi_yaw: -0.11627092246564377, phi_add: 0.15703979351962152, dphi_roll: 0.23095957465159347, dphi_yaw: 0.06429433656301652, dphi_add: -0.14595921374198392, bias: 0.1647559918333905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9013430514300456, inter_leg: 0.9520191044557497, stance_knee: 0.9905313359996523, swing_knee: 0.8141795926053752, stance_ankle: 1.113629633355611, swing_ankle: 1.0135973811773056, hip_adduction: 0.8861971670339156}
    pd_gains:
      upper_body: {kp: 36.91065875849729, kd: 1.0622322861532962}
      inter_leg: {kp: 28.09245066834928, kd: 0.2694219684821338}
      stance_knee: {kp: 39.554584773957465, kd: 1.299301532137672}
      swing_knee: {kp: 2.8096442724112274, kd: 0.055017320986866444}
      stance_ankle: {kp: 34.48312335963121, kd: 0.3946646291177407}
      swing_ankle: {kp: 6.810304571659632, kd: 0.39815184280148064}
      hip_adduction: {kp: 15.413158103562912, kd: 1.0080918657278792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04720265326752173, phi_a_st: -0.4127441322380339, dphi_b: -0.038763372440648716, dphi_k_st: 0.14226034897749942, dphi_k_sw: 0.014269412811425047, dphi_a_st: 0.09356291318495533, bias: -0.48525330111891213}
      inter_leg: {phi_t_st: 0.02735788890202569, phi_il: 0.04708409100701953, phi_k_st: 0.02530815827587937, phi_k_sw: -0.15451749444581805, phi_a_st: 0.155907855051555, dphi_il: -0.26549622629311803, bias: 0.5170562378755031}
      stance_knee: {phi_k_st: -0.03790431576427137, dphi_k_st: 0.2214954233050074, bias: 0.08249628244168171}
      swing_knee: {phi_k_sw: 0.11832657993169413, dphi_k_sw: 0.03397743448236378, bias: -0.16620676883355714}
      stance_ankle: {phi_b: -0.06743613780600342, phi_k_st: -0.002488826075819706, phi_a_st: 0.1720027577039146, phi_a_sw: 0.14986499694460187, dphi_t_st: 0.000835015948742884, dphi_il: 0.004197886922994819, dphi_k_st: -0.12250902895631988, dphi_a_st: -0.015957706873588526, dphi_a_sw: 0.020090489035430727, bias: -0.5639176120684908}
      swing_ankle: {phi_a_sw: 0.035803393998153285, dphi_a_sw: -0.1376689117090001, bias: 0.08390509411269406}
      hip_adduction: {phi_a_st: 0.19262238029596876, dphi_a_st: -0.061536937367139555, phi_roll: 0.03555607320981022, phi_yaw: -0.08652131038698134, phi_add: 0.1843650538228064, dphi_roll: 0.21284481739854616, dphi_yaw: 0.06331483111298224, dphi_add: -0.15257030319829604, bias: 0.1704273215124568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8487488390376539, inter_leg: 0.9628326043748696, stance_knee: 1.009066416972897, swing_knee: 0.8272421356187617, stance_ankle: 1.10669703597022, swing_ankle: 1.0163342826821373, hip_adduction: 0.8820375456524204}
    pd_gains:
      upper_body: {kp: 36.90712384912277, kd: 1.1269623031320868}
      inter_leg: {kp: 28.107869890418925, kd: 0.284169211641308}
      stance_knee: {kp: 39.53922411216138, kd: 1.3107510689232398}
      swing_knee: {kp: 2.821062674835926, kd: 0.07264988024558731}
      stance_ankle: {kp: 34.53615956371045, kd: 0.36863168275302277}
      swing_ankle: {kp: 6.822192019263588, kd: 0.3573661956216513}
      hip_adduction: {kp: 15.414395848214834, kd: 1.0446914775235412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05766730118061985, phi_a_st: -0.42064704588266794, dphi_b: -0.024931709024524438, dphi_k_st: 0.09313697004104239, dphi_k_sw: 0.0006680085592818286, dphi_a_st: 0.06594646844855766, bias: -0.5028495420083053}
      inter_leg: {phi_t_st: 0.04417814155759106, phi_il: 0.06333781270617249, phi_k_st: 0.04091048328842791, phi_k_sw: -0.16496283598283543, phi_a_st: 0.1274449228479241, dphi_il: -0.2553347548963521, bias: 0.5249869393022633}
      stance_knee: {phi_k_st: -0.09918333296600897, dphi_k_st: 0.2583906800089582, bias: 0.0694032982276806}
      swing_knee: {phi_k_sw: 0.10595611024993781, dphi_k_sw: 0.03723882635076141, bias: -0.17089657714535836}
      stance_ankle: {phi_b: -0.07288794895410586, phi_k_st: 0.010176764721562936, phi_a_st: 0.15222231199041145, phi_a_sw: 0.11583075072460776, dphi_t_st: 0.009757910508872598, dphi_il: -0.010625385768145153, dphi_k_st: -0.04632042465684058, dphi_a_st: 0.010466226782162425, dphi_a_sw: 0.012501163398367916, bias: -0.5994801928982556}
      swing_ankle: {phi_a_sw: 0.04971416547707344, dphi_a_sw: -0.15537572270206212, bias: 0.08856373156483545}
      hip_adduction: {phi_a_st: 0.1779296548405965, dphi_a_st: -0.07014579626494677, phi_roll: 0.04498583993052532, phi_yaw: -0.10011739392235773, phi_add: 0.16962741128601438, dphi_roll: 0.23550362964852667, dphi_yaw: 0.05517236648519878, dphi_add: -0.13144688445048877, bias: 0.20524260025729754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8735483534950097, inter_leg: 0.9525825177766714, stance_knee: 0.9770898860283753, swing_knee: 0.8342847462378499, stance_ankle: 1.0817807192549285, swing_ankle: 1.028509711864407, hip_adduction: 0.8317481163064875}
    pd_gains:
      upper_body: {kp: 36.92436048334142, kd: 1.059384251452864}
      inter_leg: {kp: 28.110903999001657, kd: 0.2659660223412858}
      stance_knee: {kp: 39.57172939879647, kd: 1.3134305192679545}
      swing_knee: {kp: 2.7611112205021353, kd: 0.07203668280253808}
      stance_ankle: {kp: 34.53967057329988, kd: 0.36597727208412223}
      swing_ankle: {kp: 6.871880761992742, kd: 0.3669514628980737}
      hip_adduction: {kp: 15.418312913717484, kd: 1.0475223269232954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06428245474828302, phi_a_st: -0.4152145308989551, dphi_b: -0.02630691312955526, dphi_k_st: 0.15322425701300937, dphi_k_sw: -0.02157089579172374, dphi_a_st: 0.07374986071744284, bias: -0.4974070072800334}
      inter_leg: {phi_t_st: 0.05922836686697394, phi_il: 0.0573132245232111, phi_k_st: 0.02095029811275514, phi_k_sw: -0.15485957632010697, phi_a_st: 0.14431111509383315, dphi_il: -0.2784196002713342, bias: 0.5586007205681194}
      stance_knee: {phi_k_st: -0.07489433438221085, dphi_k_st: 0.2265739795174324, bias: 0.08481316212306374}
      swing_knee: {phi_k_sw: 0.15754143685861416, dphi_k_sw: 0.04009522795097419, bias: -0.14968675918815358}
      stance_ankle: {phi_b: -0.09910499279450058, phi_k_st: -0.031485846328174194, phi_a_st: 0.13242042793766473, phi_a_sw: 0.10608485398521943, dphi_t_st: 0.003920761819050857, dphi_il: -0.01509150886602983, dphi_k_st: -0.06616141207483282, dphi_a_st: -0.015835417268356942, dphi_a_sw: 0.005717155040752152, bias: -0.611835386021481}
      swing_ankle: {phi_a_sw: 0.0516713357180041, dphi_a_sw: -0.12837100094640153, bias: 0.07556474238835183}
      hip_adduction: {phi_a_st: 0.1631685589832954, dphi_a_st: -0.07996717561088701, phi_roll: 0.06192599926304586, phi_yaw: -0.10666000502360863, phi_add: 0.1506309906732405, dphi_roll: 0.2253963067021006, dphi_yaw: 0.06517571594208468, dphi_add: -0.1360477804105699, bias: 0.19615471110571914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8478140169415119, inter_leg: 0.9549548241657269, stance_knee: 1.0084948114189929, swing_knee: 0.8425127668752451, stance_ankle: 1.100598934920513, swing_ankle: 1.019874257776112, hip_adduction: 0.9094130982221226}
    pd_gains:
      upper_body: {kp: 36.91957269792612, kd: 1.0316902700650605}
      inter_leg: {kp: 28.11990402525284, kd: 0.29204456892392844}
      stance_knee: {kp: 39.530649915525295, kd: 1.314312882185976}
      swing_knee: {kp: 2.8254089266530316, kd: 0.055124198022875014}
      stance_ankle: {kp: 34.53777150077167, kd: 0.391941080812728}
      swing_ankle: {kp: 6.835137182425986, kd: 0.36724676200242207}
      hip_adduction: {kp: 15.426335110683151, kd: 1.0293470099744857}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0625668273295141, phi_a_st: -0.4173199782595124, dphi_b: -0.04201531411507925, dphi_k_st: 0.07033514176358599, dphi_k_sw: 0.007998209317473366, dphi_a_st: 0.10147807878539535, bias: -0.5035353763826045}
      inter_leg: {phi_t_st: 0.03786690129975096, phi_il: 0.034461343569249944, phi_k_st: 0.03768238622011587, phi_k_sw: -0.16169419386834238, phi_a_st: 0.1034543272396441, dphi_il: -0.2621654419850573, bias: 0.5247413198411925}
      stance_knee: {phi_k_st: -0.08262315378831896, dphi_k_st: 0.22774214563682688, bias: 0.08792903525727108}
      swing_knee: {phi_k_sw: 0.16911743742585605, dphi_k_sw: 0.004008474680414773, bias: -0.16905337558248493}
      stance_ankle: {phi_b: -0.07624698348670017, phi_k_st: -0.01676036099698626, phi_a_st: 0.16796332765344782, phi_a_sw: 0.13995580336865635, dphi_t_st: -0.0020759899897744172, dphi_il: -0.0006406364039556827, dphi_k_st: -0.08708692855017101, dphi_a_st: -0.00814994228971591, dphi_a_sw: 0.0453495914917422, bias: -0.5822619885641692}
      swing_ankle: {phi_a_sw: 0.05045030346266375, dphi_a_sw: -0.12404040830521869, bias: 0.06664026335218738}
      hip_adduction: {phi_a_st: 0.13511875060269365, dphi_a_st: -0.06867857930042018, phi_roll: 0.05341192187781367, phi_yaw: -0.10185064181320247, phi_add: 0.19741292329666973, dphi_roll: 0.23524623219786198, dphi_yaw: 0.052648475943228516, dphi_add: -0.12768346569714628, bias: 0.16461130063662718}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8454585823411777, inter_leg: 0.9631855066451314, stance_knee: 1.006861623747636, swing_knee: 0.83113856835808, stance_ankle: 1.100623891880207, swing_ankle: 1.020718987358907, hip_adduction: 0.8858015168837851}
    pd_gains:
      upper_body: {kp: 36.911312639919906, kd: 1.0318353030591336}
      inter_leg: {kp: 28.111059675087777, kd: 0.28140419418224744}
      stance_knee: {kp: 39.53780224239585, kd: 1.3220190879829983}
      swing_knee: {kp: 2.8231074889750483, kd: 0.06891529614625098}
      stance_ankle: {kp: 34.53966092850607, kd: 0.38102349475169917}
      swing_ankle: {kp: 6.86304801384724, kd: 0.3629218462111644}
      hip_adduction: {kp: 15.424560564038705, kd: 1.0324502031438665}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05258032355696189, phi_a_st: -0.4210734929766927, dphi_b: -0.04974342479686322, dphi_k_st: 0.05990789611687877, dphi_k_sw: 0.006186507491968571, dphi_a_st: 0.06919571934033797, bias: -0.5122321244366667}
      inter_leg: {phi_t_st: 0.0366754614155883, phi_il: 0.04139781246643268, phi_k_st: 0.03445360581054137, phi_k_sw: -0.16220013058323834, phi_a_st: 0.14104812012921839, dphi_il: -0.2458643960120961, bias: 0.5332997596923023}
      stance_knee: {phi_k_st: -0.11103676361988045, dphi_k_st: 0.22384307406227932, bias: 0.08394517966002527}
      swing_knee: {phi_k_sw: 0.09721635407906029, dphi_k_sw: 0.0415277111909452, bias: -0.170784535920158}
      stance_ankle: {phi_b: -0.08006823715937328, phi_k_st: -0.02215998251627079, phi_a_st: 0.16096490230581906, phi_a_sw: 0.12460645025917069, dphi_t_st: -0.011275431626653717, dphi_il: 0.000351163083356658, dphi_k_st: -0.053749510741230265, dphi_a_st: -0.0026383270378257757, dphi_a_sw: 0.016922288860930473, bias: -0.5829110261038847}
      swing_ankle: {phi_a_sw: 0.047315165754386754, dphi_a_sw: -0.14479010754167018, bias: 0.06853230610866463}
      hip_adduction: {phi_a_st: 0.17502488467786734, dphi_a_st: -0.07506014689861024, phi_roll: 0.04948545444370128, phi_yaw: -0.10813258098207, phi_add: 0.19701154308933383, dphi_roll: 0.23234850273476243, dphi_yaw: 0.05720969391584916, dphi_add: -0.1310359382790072, bias: 0.16128082584146938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9105073658566105, inter_leg: 0.9827604420184811, stance_knee: 0.9803855992742743, swing_knee: 0.8217191571754698, stance_ankle: 1.0807894883755065, swing_ankle: 1.016095266687786, hip_adduction: 0.868430943623504}
    pd_gains:
      upper_body: {kp: 36.91799475779869, kd: 1.0167364778005201}
      inter_leg: {kp: 28.09974468153769, kd: 0.29061389685077194}
      stance_knee: {kp: 39.56524963499806, kd: 1.2883906769902855}
      swing_knee: {kp: 2.7588183461905076, kd: 0.0631146392194548}
      stance_ankle: {kp: 34.50672871392164, kd: 0.38343386698157533}
      swing_ankle: {kp: 6.838159480159244, kd: 0.4291159894263844}
      hip_adduction: {kp: 15.40850505548078, kd: 1.032621943284606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06883870671190086, phi_a_st: -0.3961394762688127, dphi_b: -0.05127490008964694, dphi_k_st: 0.08930878286807273, dphi_k_sw: -0.013909819969556246, dphi_a_st: 0.06971483971127751, bias: -0.5017093257505417}
      inter_leg: {phi_t_st: 0.02265555012011873, phi_il: 0.04407418329892453, phi_k_st: 0.0058855741276316155, phi_k_sw: -0.17861648533928506, phi_a_st: 0.12819938508330114, dphi_il: -0.24708916783136411, bias: 0.5552806892276888}
      stance_knee: {phi_k_st: -0.10233335023798523, dphi_k_st: 0.22955626216334576, bias: 0.08039804208841726}
      swing_knee: {phi_k_sw: 0.18074343902709433, dphi_k_sw: 0.03263698422207518, bias: -0.17651724266525}
      stance_ankle: {phi_b: -0.07421790159700258, phi_k_st: -0.012117064121185758, phi_a_st: 0.14206199736593003, phi_a_sw: 0.1730543961979211, dphi_t_st: 0.005340217372017926, dphi_il: -0.023479838953908864, dphi_k_st: -0.0764559258441011, dphi_a_st: 0.003926011671064763, dphi_a_sw: 0.01920557313899507, bias: -0.5706094581033275}
      swing_ankle: {phi_a_sw: 0.06539304411111352, dphi_a_sw: -0.13690489532301245, bias: 0.06888609240372985}
      hip_adduction: {phi_a_st: 0.1654625198889436, dphi_a_st: -0.08083927045917676, phi_roll: 0.0657129929664722, phi_yaw: -0.09656667271825391, phi_add: 0.17391371390852903, dphi_roll: 0.22464436060837342, dphi_yaw: 0.07341217857006407, dphi_add: -0.14006608534653084, bias: 0.20832328971324332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9116583464279365, inter_leg: 0.9649886969712528, stance_knee: 0.983188692483719, swing_knee: 0.8057729262778764, stance_ankle: 1.1217964540565222, swing_ankle: 1.0283312047150137, hip_adduction: 0.8811494192208139}
    pd_gains:
      upper_body: {kp: 36.92010075459967, kd: 1.1329699605091268}
      inter_leg: {kp: 28.117097077751257, kd: 0.25979906601311353}
      stance_knee: {kp: 39.55979779308814, kd: 1.3211738235267885}
      swing_knee: {kp: 2.8129084371108792, kd: 0.05938273373505299}
      stance_ankle: {kp: 34.496815715096176, kd: 0.3846426303124427}
      swing_ankle: {kp: 6.857273942001735, kd: 0.36039464708695335}
      hip_adduction: {kp: 15.415472943356757, kd: 1.039191875525939}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05961139457456584, phi_a_st: -0.4133217758630021, dphi_b: -0.0339630297541988, dphi_k_st: 0.06346811478879254, dphi_k_sw: 0.008068315386249409, dphi_a_st: 0.06616662832890174, bias: -0.4987369137203608}
      inter_leg: {phi_t_st: 0.03128836698834522, phi_il: 0.06188586111773077, phi_k_st: 0.04498731824803653, phi_k_sw: -0.17705286740827847, phi_a_st: 0.12653817762902705, dphi_il: -0.26491484719112685, bias: 0.5395592686851018}
      stance_knee: {phi_k_st: -0.08048448634273582, dphi_k_st: 0.15530149836762935, bias: 0.0818938212280366}
      swing_knee: {phi_k_sw: 0.18082454065305134, dphi_k_sw: 0.0410742669598804, bias: -0.15338574162463922}
      stance_ankle: {phi_b: -0.06970437964635494, phi_k_st: 0.008184731231174174, phi_a_st: 0.1482143253520316, phi_a_sw: 0.10954079689797666, dphi_t_st: -0.01516435202660547, dphi_il: -0.008817198071411871, dphi_k_st: -0.12201249585603222, dphi_a_st: -0.003349005335859382, dphi_a_sw: -0.003994719697940451, bias: -0.5758384129630868}
      swing_ankle: {phi_a_sw: 0.040271298748296595, dphi_a_sw: -0.12149836738942546, bias: 0.10129813518530181}
      hip_adduction: {phi_a_st: 0.1869424957726954, dphi_a_st: -0.052976525426209585, phi_roll: 0.06097557088832169, phi_yaw: -0.09090001430082423, phi_add: 0.16156329350798695, dphi_roll: 0.23187679572553543, dphi_yaw: 0.046107826190307594, dphi_add: -0.1391075487596177, bias: 0.15415837606995794}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8857279337144195, inter_leg: 0.9597158209370161, stance_knee: 0.9971043208382425, swing_knee: 0.8129905875598347, stance_ankle: 1.1002902078591208, swing_ankle: 1.0149448546910487, hip_adduction: 0.8879965276815815}
    pd_gains:
      upper_body: {kp: 36.93192037173447, kd: 1.018410824154422}
      inter_leg: {kp: 28.11452262356818, kd: 0.29475759405130936}
      stance_knee: {kp: 39.55842426828993, kd: 1.2704490284965209}
      swing_knee: {kp: 2.8074474589435274, kd: 0.07215943938993598}
      stance_ankle: {kp: 34.503221088482015, kd: 0.38201489715461706}
      swing_ankle: {kp: 6.825679380638352, kd: 0.3643663867707947}
      hip_adduction: {kp: 15.413172402838399, kd: 1.0282590139169019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049199464003989765, phi_a_st: -0.42384681629210214, dphi_b: -0.029170059985348277, dphi_k_st: 0.10096192235258483, dphi_k_sw: -0.0008789471525181992, dphi_a_st: 0.08988543543294955, bias: -0.5144171063942167}
      inter_leg: {phi_t_st: 0.038015623519507456, phi_il: 0.03338401450876971, phi_k_st: 0.049849770225849084, phi_k_sw: -0.15957679148999573, phi_a_st: 0.1428910571942116, dphi_il: -0.25216740502370216, bias: 0.5241875115285798}
      stance_knee: {phi_k_st: -0.10876205105096405, dphi_k_st: 0.22674190656598775, bias: 0.08310284466990375}
      swing_knee: {phi_k_sw: 0.15508482401996204, dphi_k_sw: 0.050325859615118367, bias: -0.15447799033139725}
      stance_ankle: {phi_b: -0.06037823231833492, phi_k_st: 0.0049732066188137615, phi_a_st: 0.15776565383825353, phi_a_sw: 0.11119196182974989, dphi_t_st: -0.014510943502369651, dphi_il: -0.011948720153404039, dphi_k_st: -0.04397828583911458, dphi_a_st: -0.017579711774037797, dphi_a_sw: 0.005672091990144537, bias: -0.5477935088929602}
      swing_ankle: {phi_a_sw: 0.03570477310452695, dphi_a_sw: -0.11453062370532548, bias: 0.06704461384918729}
      hip_adduction: {phi_a_st: 0.16861364504327095, dphi_a_st: -0.07015819573112854, phi_roll: 0.04814218149333259, phi_yaw: -0.11013429169362199, phi_add: 0.1911987833233973, dphi_roll: 0.23279723523352105, dphi_yaw: 0.07525100916806889, dphi_add: -0.14213318091265928, bias: 0.17090578346016452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9057220283678509, inter_leg: 0.9514364247622807, stance_knee: 1.0059783911474158, swing_knee: 0.8272421356187617, stance_ankle: 1.0853396924023537, swing_ankle: 1.0141808699521433, hip_adduction: 0.8608638007802135}
    pd_gains:
      upper_body: {kp: 36.953764221757524, kd: 1.1269623031320868}
      inter_leg: {kp: 28.110835158654037, kd: 0.28139830276846006}
      stance_knee: {kp: 39.62079191413214, kd: 1.2635407599522548}
      swing_knee: {kp: 2.8136925283180254, kd: 0.07264988024558731}
      stance_ankle: {kp: 34.4781372079932, kd: 0.36863168275302277}
      swing_ankle: {kp: 6.8428669106288105, kd: 0.3646954603733285}
      hip_adduction: {kp: 15.405916090976882, kd: 1.0172472006838942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05766730118061985, phi_a_st: -0.4427461804883236, dphi_b: -0.024931709024524438, dphi_k_st: 0.13731641130291028, dphi_k_sw: 0.010005767375862446, dphi_a_st: 0.06594646844855766, bias: -0.5028495420083053}
      inter_leg: {phi_t_st: 0.05527101012943023, phi_il: 0.03846680624072095, phi_k_st: 0.017019422166748198, phi_k_sw: -0.1629500722369213, phi_a_st: 0.1274449228479241, dphi_il: -0.251967405974743, bias: 0.5247276875857168}
      stance_knee: {phi_k_st: -0.04362915915837397, dphi_k_st: 0.2583906800089582, bias: 0.052833820729881874}
      swing_knee: {phi_k_sw: 0.15250456611171387, dphi_k_sw: 0.03633384930264439, bias: -0.16945706419087259}
      stance_ankle: {phi_b: -0.06387637137542228, phi_k_st: 0.010176764721562936, phi_a_st: 0.16989182736799932, phi_a_sw: 0.1507263192523775, dphi_t_st: 0.009757910508872598, dphi_il: 0.015852263171053628, dphi_k_st: -0.07235241680833869, dphi_a_st: -0.01345453518758718, dphi_a_sw: 0.019750732928195888, bias: -0.5712224820959417}
      swing_ankle: {phi_a_sw: 0.03281891490625647, dphi_a_sw: -0.14359155793364192, bias: 0.08419111920828198}
      hip_adduction: {phi_a_st: 0.17112895992434599, dphi_a_st: -0.07014579626494677, phi_roll: 0.059099066890864214, phi_yaw: -0.09113763003638245, phi_add: 0.16962741128601438, dphi_roll: 0.220921103197832, dphi_yaw: 0.05517236648519878, dphi_add: -0.14042112487240002, bias: 0.15920103600492985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8822354067507326, inter_leg: 0.9589442648326646, stance_knee: 0.9972098036322481, swing_knee: 0.8130998588859355, stance_ankle: 1.0892891307809798, swing_ankle: 1.0680410020049655, hip_adduction: 0.8867408594088716}
    pd_gains:
      upper_body: {kp: 36.92436685835668, kd: 1.0189809488496844}
      inter_leg: {kp: 28.099135932607503, kd: 0.2868144589377574}
      stance_knee: {kp: 39.55295209289874, kd: 1.2703378839900905}
      swing_knee: {kp: 2.792264838167489, kd: 0.058832592605492784}
      stance_ankle: {kp: 34.541899575220675, kd: 0.3958212787085513}
      swing_ankle: {kp: 6.853195372534352, kd: 0.37266681068267943}
      hip_adduction: {kp: 15.41419494961971, kd: 1.0286890056168703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05139854931743143, phi_a_st: -0.4387252180158789, dphi_b: -0.03731800255151458, dphi_k_st: 0.100032360133454, dphi_k_sw: -0.005671876894847695, dphi_a_st: 0.08589020021166303, bias: -0.4931321069472532}
      inter_leg: {phi_t_st: 0.02872108696291625, phi_il: 0.05935556625508463, phi_k_st: 0.041740579260925934, phi_k_sw: -0.1511839905268911, phi_a_st: 0.14440220316564387, dphi_il: -0.25184778054174967, bias: 0.5329411433088346}
      stance_knee: {phi_k_st: -0.06254467873743884, dphi_k_st: 0.21115660697949262, bias: 0.08804137546693275}
      swing_knee: {phi_k_sw: 0.14266682307504672, dphi_k_sw: 0.020178586412646225, bias: -0.15642126129377681}
      stance_ankle: {phi_b: -0.0650769946815734, phi_k_st: 0.0016694218991228828, phi_a_st: 0.15219932460462957, phi_a_sw: 0.1082536711115664, dphi_t_st: -0.0010099356148181404, dphi_il: -0.01935694584197055, dphi_k_st: -0.1314588412354445, dphi_a_st: -0.012744350936641918, dphi_a_sw: 0.019180310461137495, bias: -0.5743114129718075}
      swing_ankle: {phi_a_sw: 0.038296152005457, dphi_a_sw: -0.13188589655279362, bias: 0.06537461605667994}
      hip_adduction: {phi_a_st: 0.1543896259177891, dphi_a_st: -0.0744537878612833, phi_roll: 0.06697429159449508, phi_yaw: -0.096855442872161, phi_add: 0.18289508172603458, dphi_roll: 0.22988084780922038, dphi_yaw: 0.0732476722952115, dphi_add: -0.13952147666729325, bias: 0.16772878444693365}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8678068597290776, inter_leg: 0.9884546580083586, stance_knee: 1.0012954031284949, swing_knee: 0.8172754525605507, stance_ankle: 1.0930673895766538, swing_ankle: 1.0078657351868103, hip_adduction: 0.8789381440493538}
    pd_gains:
      upper_body: {kp: 36.90847947678634, kd: 1.1183830615958374}
      inter_leg: {kp: 28.113771513102748, kd: 0.30294158167867685}
      stance_knee: {kp: 39.56060911479358, kd: 1.2678437272996366}
      swing_knee: {kp: 2.7888287406512218, kd: 0.07058146662078299}
      stance_ankle: {kp: 34.54002459434767, kd: 0.40669639400152924}
      swing_ankle: {kp: 6.8098103791902584, kd: 0.36403273086465565}
      hip_adduction: {kp: 15.416751484702738, kd: 1.0267566869523583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07475690641556558, phi_a_st: -0.40679476232234163, dphi_b: -0.03973666748705423, dphi_k_st: 0.14515544452154927, dphi_k_sw: 0.008481681492470805, dphi_a_st: 0.09113808823466414, bias: -0.5063595751183019}
      inter_leg: {phi_t_st: 0.03339936086988709, phi_il: 0.049005534808893525, phi_k_st: 0.019814626409209092, phi_k_sw: -0.1485435682388418, phi_a_st: 0.1407054097292054, dphi_il: -0.2814022358623518, bias: 0.5355621918349218}
      stance_knee: {phi_k_st: -0.10305357734062418, dphi_k_st: 0.23874546627595902, bias: 0.0839676077233447}
      swing_knee: {phi_k_sw: 0.17359882575653462, dphi_k_sw: 0.027072435883463093, bias: -0.1842817916421185}
      stance_ankle: {phi_b: -0.10417473231329558, phi_k_st: 0.0003437860060003274, phi_a_st: 0.1590321882210113, phi_a_sw: 0.11139193183701701, dphi_t_st: 0.0008503115547007331, dphi_il: -0.025114075832658515, dphi_k_st: -0.04903773313317804, dphi_a_st: 0.0024438618666267316, dphi_a_sw: 0.01635155739437073, bias: -0.5809708394332879}
      swing_ankle: {phi_a_sw: 0.06827387436420349, dphi_a_sw: -0.13267622236405743, bias: 0.08732768780025264}
      hip_adduction: {phi_a_st: 0.19880921501601936, dphi_a_st: -0.06472616239245002, phi_roll: 0.06914986530081071, phi_yaw: -0.11437477519025091, phi_add: 0.16811562655787277, dphi_roll: 0.21241089473871633, dphi_yaw: 0.05151089466448954, dphi_add: -0.13201074068666527, bias: 0.1981980496705322}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8501763970069263, inter_leg: 0.9693969779707585, stance_knee: 0.995300742403685, swing_knee: 0.820984627700604, stance_ankle: 1.0838666833873203, swing_ankle: 1.0134244612693661, hip_adduction: 0.879807998670964}
    pd_gains:
      upper_body: {kp: 36.934638399961194, kd: 1.0181610090536475}
      inter_leg: {kp: 28.104280956466194, kd: 0.28857269567152}
      stance_knee: {kp: 39.54919355183097, kd: 1.3082866094326793}
      swing_knee: {kp: 2.7927727158107474, kd: 0.05048785063758565}
      stance_ankle: {kp: 34.520385247957535, kd: 0.40440500012303526}
      swing_ankle: {kp: 6.855996261223969, kd: 0.35746178433496334}
      hip_adduction: {kp: 15.412438692192323, kd: 1.0220411410014112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07076518505599237, phi_a_st: -0.4415540645235053, dphi_b: -0.03252131816633698, dphi_k_st: 0.1414116814111101, dphi_k_sw: 0.006079936195323272, dphi_a_st: 0.08419210711395018, bias: -0.4942658906933713}
      inter_leg: {phi_t_st: 0.03025421895173711, phi_il: 0.06030044753102422, phi_k_st: 0.024806259106757662, phi_k_sw: -0.15213498294836475, phi_a_st: 0.1354261562876838, dphi_il: -0.2691194915254349, bias: 0.5320284860729588}
      stance_knee: {phi_k_st: -0.06744468025348577, dphi_k_st: 0.215001285114629, bias: 0.06079088877813843}
      swing_knee: {phi_k_sw: 0.1366731928068114, dphi_k_sw: 0.029101874130401884, bias: -0.15252677430150724}
      stance_ankle: {phi_b: -0.07843188373329378, phi_k_st: 0.0083803598004757, phi_a_st: 0.13847983087751664, phi_a_sw: 0.10405780083012461, dphi_t_st: -0.016651498580529778, dphi_il: 0.0012079030545008428, dphi_k_st: -0.1285471759505346, dphi_a_st: -0.002290172269538546, dphi_a_sw: 0.019613974781266218, bias: -0.5795216931496731}
      swing_ankle: {phi_a_sw: 0.03824795887191545, dphi_a_sw: -0.12341812565608071, bias: 0.09537252547519263}
      hip_adduction: {phi_a_st: 0.1708909046867645, dphi_a_st: -0.06664866733097387, phi_roll: 0.04046972879477255, phi_yaw: -0.10764288426707877, phi_add: 0.15686096091106344, dphi_roll: 0.23359698386331926, dphi_yaw: 0.060506075153319835, dphi_add: -0.1360455953403498, bias: 0.20184810250842405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9000947106712534, inter_leg: 0.9545895452540499, stance_knee: 0.9813471986028613, swing_knee: 0.8311369802128259, stance_ankle: 1.0484326585679105, swing_ankle: 1.0093431715307934, hip_adduction: 0.8389134049585069}
    pd_gains:
      upper_body: {kp: 36.931146193508866, kd: 1.0641888289636976}
      inter_leg: {kp: 28.089467660135, kd: 0.2749396567588942}
      stance_knee: {kp: 39.55196745432959, kd: 1.2933025937447964}
      swing_knee: {kp: 2.8082481151853917, kd: 0.05981906297187812}
      stance_ankle: {kp: 34.501518137202076, kd: 0.39200696548590386}
      swing_ankle: {kp: 6.842775478950393, kd: 0.3508972623310195}
      hip_adduction: {kp: 15.406268099586546, kd: 1.0112855681426673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05850472870090163, phi_a_st: -0.39678623034732047, dphi_b: -0.03437742763411716, dphi_k_st: 0.13753057279423406, dphi_k_sw: -0.009650181731529477, dphi_a_st: 0.09609420508191588, bias: -0.48786633269185786}
      inter_leg: {phi_t_st: 0.04244955211882037, phi_il: 0.06675649127549871, phi_k_st: 0.016338358311211353, phi_k_sw: -0.15807981457497947, phi_a_st: 0.13463521115478255, dphi_il: -0.27277165456714525, bias: 0.522862943501265}
      stance_knee: {phi_k_st: -0.037213107123931596, dphi_k_st: 0.23622801496916024, bias: 0.04813440707557582}
      swing_knee: {phi_k_sw: 0.14681359842658914, dphi_k_sw: 0.026796271994465357, bias: -0.16707678587590502}
      stance_ankle: {phi_b: -0.06619701497800314, phi_k_st: 0.0003986289989935995, phi_a_st: 0.17552200473036153, phi_a_sw: 0.15457737081524955, dphi_t_st: 0.022067859656793625, dphi_il: -0.016849424632972412, dphi_k_st: -0.061068468048452305, dphi_a_st: -0.01643296093429649, dphi_a_sw: 0.012754647324529165, bias: -0.6091094726201561}
      swing_ankle: {phi_a_sw: 0.03052487183180694, dphi_a_sw: -0.08765531062487425, bias: 0.08263189280263206}
      hip_adduction: {phi_a_st: 0.1729890313723931, dphi_a_st: -0.0657600340630475, phi_roll: 0.05753488299128814, phi_yaw: -0.0912588185662729, phi_add: 0.1696290115275595, dphi_roll: 0.21940020145155825, dphi_yaw: 0.0712790221468503, dphi_add: -0.1326638400228342, bias: 0.17617513167055426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8545240187696265, inter_leg: 0.9677081491650306, stance_knee: 0.9980020543892818, swing_knee: 0.8326331585590371, stance_ankle: 1.089649123083113, swing_ankle: 1.0155661613361677, hip_adduction: 0.8861257909976495}
    pd_gains:
      upper_body: {kp: 36.90974511314004, kd: 1.0600315902968502}
      inter_leg: {kp: 28.10261510963487, kd: 0.2868845411421247}
      stance_knee: {kp: 39.55318569808135, kd: 1.268776302745624}
      swing_knee: {kp: 2.7665697429197613, kd: 0.07437789324130627}
      stance_ankle: {kp: 34.47262884072503, kd: 0.3744533989790048}
      swing_ankle: {kp: 6.81860852533551, kd: 0.3518371875086556}
      hip_adduction: {kp: 15.41716179246255, kd: 1.0486589644282276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07369780987745753, phi_a_st: -0.4226649158574353, dphi_b: -0.027572486403533103, dphi_k_st: 0.0574347430837026, dphi_k_sw: -0.005813346511178507, dphi_a_st: 0.06859748931277744, bias: -0.5135046694021462}
      inter_leg: {phi_t_st: 0.018239283936584024, phi_il: 0.044982373695252785, phi_k_st: 0.012305102698864513, phi_k_sw: -0.16691818129261074, phi_a_st: 0.12461734323280946, dphi_il: -0.24760433444002464, bias: 0.5537201377840015}
      stance_knee: {phi_k_st: -0.10089863586338411, dphi_k_st: 0.2476114271480664, bias: 0.08107334784884451}
      swing_knee: {phi_k_sw: 0.11846991295033267, dphi_k_sw: 0.03297879208261895, bias: -0.15461834184454923}
      stance_ankle: {phi_b: -0.08369452107064171, phi_k_st: -0.005309071268993756, phi_a_st: 0.13676652108466605, phi_a_sw: 0.1478836279369701, dphi_t_st: 0.009508277138770279, dphi_il: -0.0067445418898777944, dphi_k_st: -0.12717276575132877, dphi_a_st: -0.0042952241112875055, dphi_a_sw: 0.018010325715955514, bias: -0.6130726411705583}
      swing_ankle: {phi_a_sw: 0.05467735638274235, dphi_a_sw: -0.12903172755599776, bias: 0.07961149485331873}
      hip_adduction: {phi_a_st: 0.1809041650606937, dphi_a_st: -0.06083991832075658, phi_roll: 0.039849766863787286, phi_yaw: -0.099634047499867, phi_add: 0.16722263712306534, dphi_roll: 0.2231521552059883, dphi_yaw: 0.05722497586866622, dphi_add: -0.1438239033991865, bias: 0.15656812200373438}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8499712942325296, inter_leg: 0.9702285559885838, stance_knee: 0.9921300971549302, swing_knee: 0.8126094195369339, stance_ankle: 1.0843941089606033, swing_ankle: 1.0117900658288306, hip_adduction: 0.8893297449096852}
    pd_gains:
      upper_body: {kp: 36.93041569105389, kd: 1.0134693756148379}
      inter_leg: {kp: 28.09489202346951, kd: 0.29204431721537344}
      stance_knee: {kp: 39.53707813011958, kd: 1.3141936371967768}
      swing_knee: {kp: 2.79014301436494, kd: 0.05609238947858858}
      stance_ankle: {kp: 34.5262036020297, kd: 0.3873502976945454}
      swing_ankle: {kp: 6.858923875217499, kd: 0.3567600746135781}
      hip_adduction: {kp: 15.413170011683544, kd: 1.024893372786596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06729659691439735, phi_a_st: -0.4402416270754983, dphi_b: -0.037438031209501135, dphi_k_st: 0.13742706350319714, dphi_k_sw: -0.0031309893376446065, dphi_a_st: 0.09402106289109222, bias: -0.4928477982075863}
      inter_leg: {phi_t_st: 0.024384563256759563, phi_il: 0.048869102393539254, phi_k_st: 0.024128233409510598, phi_k_sw: -0.1435666161809163, phi_a_st: 0.1412425436808455, dphi_il: -0.2683342553460492, bias: 0.529232938919551}
      stance_knee: {phi_k_st: -0.057485426833702225, dphi_k_st: 0.20648462775158447, bias: 0.05096294262377806}
      swing_knee: {phi_k_sw: 0.14584068373208958, dphi_k_sw: 0.031570160354529045, bias: -0.15020602147398457}
      stance_ankle: {phi_b: -0.07203221447410997, phi_k_st: -0.007768251481197631, phi_a_st: 0.14258976972568085, phi_a_sw: 0.10875418517668424, dphi_t_st: -0.017458146981170923, dphi_il: -0.0069596390518132665, dphi_k_st: -0.13070579905538476, dphi_a_st: -0.002604873981771519, dphi_a_sw: 0.01380903103463728, bias: -0.5748776051978094}
      swing_ankle: {phi_a_sw: 0.03464620531584532, dphi_a_sw: -0.12686000127797514, bias: 0.08600769943252964}
      hip_adduction: {phi_a_st: 0.18321831118833778, dphi_a_st: -0.073544189277781, phi_roll: 0.040985701532239335, phi_yaw: -0.10459938004684703, phi_add: 0.15274791572640808, dphi_roll: 0.22825992939753958, dphi_yaw: 0.06129710474510645, dphi_add: -0.1306737147214181, bias: 0.21398629482924952}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8868071547433725, inter_leg: 0.9636701973803216, stance_knee: 0.9885628392767046, swing_knee: 0.8168373942972709, stance_ankle: 1.0905552915570729, swing_ankle: 1.0675457568084488, hip_adduction: 0.8917872702015176}
    pd_gains:
      upper_body: {kp: 36.927921323665686, kd: 1.120688161004099}
      inter_leg: {kp: 28.108127874235908, kd: 0.3129486369202285}
      stance_knee: {kp: 39.55231560791798, kd: 1.2709739456478297}
      swing_knee: {kp: 2.7576749898164667, kd: 0.060383353328720996}
      stance_ankle: {kp: 34.536351131440426, kd: 0.38617508858385097}
      swing_ankle: {kp: 6.8781723833144, kd: 0.37362485857240096}
      hip_adduction: {kp: 15.426785607886249, kd: 1.0323406608483612}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.043777738684947685, phi_a_st: -0.4120560862934095, dphi_b: -0.03657149233287284, dphi_k_st: 0.09822078630846257, dphi_k_sw: -0.007387739295520147, dphi_a_st: 0.08605353420857847, bias: -0.5148697432123709}
      inter_leg: {phi_t_st: 0.031595192651010864, phi_il: 0.06407072989016306, phi_k_st: 0.048499038475039724, phi_k_sw: -0.15819232258006707, phi_a_st: 0.14414777479147498, dphi_il: -0.2510811510042142, bias: 0.5272516141525487}
      stance_knee: {phi_k_st: -0.11301071855337834, dphi_k_st: 0.23388472526510712, bias: 0.08975200869098629}
      swing_knee: {phi_k_sw: 0.17220668690894111, dphi_k_sw: 0.024015360064922792, bias: -0.15724321986689552}
      stance_ankle: {phi_b: -0.06434769329560894, phi_k_st: 0.005342825848429858, phi_a_st: 0.14589670775896255, phi_a_sw: 0.10855904660893195, dphi_t_st: -0.009747384468423768, dphi_il: -0.013416259898971026, dphi_k_st: -0.04307223100161961, dphi_a_st: -0.009025686336302803, dphi_a_sw: 0.020035424929826205, bias: -0.5896618310641509}
      swing_ankle: {phi_a_sw: 0.05540554404184716, dphi_a_sw: -0.11029095768670812, bias: 0.0669266674337337}
      hip_adduction: {phi_a_st: 0.1535588775457809, dphi_a_st: -0.07168632918526022, phi_roll: 0.06519162644487843, phi_yaw: -0.09304412528069773, phi_add: 0.18188094112432568, dphi_roll: 0.2258141973011278, dphi_yaw: 0.07936167959666274, dphi_add: -0.13429200508390418, bias: 0.16754394127399846}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.845777532753877, inter_leg: 0.9498073590627103, stance_knee: 0.9968870872833132, swing_knee: 0.8023516603730425, stance_ankle: 1.0780403560636338, swing_ankle: 1.0201457619486909, hip_adduction: 0.9051702411952363}
    pd_gains:
      upper_body: {kp: 36.9247972286351, kd: 1.0446172116413452}
      inter_leg: {kp: 28.151160672392002, kd: 0.2853866935679473}
      stance_knee: {kp: 39.52717922948473, kd: 1.278831964468805}
      swing_knee: {kp: 2.7622415629554005, kd: 0.057455375122070995}
      stance_ankle: {kp: 34.50264215878639, kd: 0.4064715675477195}
      swing_ankle: {kp: 6.831011986139945, kd: 0.39310314043675226}
      hip_adduction: {kp: 15.426451760250954, kd: 1.0460451023817954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05614088982886298, phi_a_st: -0.4426206976727437, dphi_b: -0.05143177317889027, dphi_k_st: 0.0731100541231181, dphi_k_sw: 0.010749761058238686, dphi_a_st: 0.09787549193085385, bias: -0.5052049974091907}
      inter_leg: {phi_t_st: 0.023549054910540122, phi_il: 0.06866902150727211, phi_k_st: 0.021004180267793396, phi_k_sw: -0.12648472750128076, phi_a_st: 0.1133095683126751, dphi_il: -0.26499516461473877, bias: 0.5261380615429668}
      stance_knee: {phi_k_st: -0.08665886849404592, dphi_k_st: 0.23504290044932533, bias: 0.09887523191135822}
      swing_knee: {phi_k_sw: 0.16322773741145444, dphi_k_sw: 0.011680045490788509, bias: -0.18263380261712925}
      stance_ankle: {phi_b: -0.08368234230107072, phi_k_st: -0.020665308647681086, phi_a_st: 0.17133770302558687, phi_a_sw: 0.1447398867004237, dphi_t_st: 0.006779182449558508, dphi_il: -0.018378413178994312, dphi_k_st: -0.09017215297284292, dphi_a_st: -0.009834440605769955, dphi_a_sw: 0.037642873983065823, bias: -0.5793275439868127}
      swing_ankle: {phi_a_sw: 0.09010288004157341, dphi_a_sw: -0.1286617789380789, bias: 0.0766046457250961}
      hip_adduction: {phi_a_st: 0.13015768633072428, dphi_a_st: -0.06493301244962763, phi_roll: 0.060114721596692525, phi_yaw: -0.08158732087721283, phi_add: 0.15853300294897138, dphi_roll: 0.22490236037168596, dphi_yaw: 0.08461387574365367, dphi_add: -0.1540884451879921, bias: 0.16237745299818518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9047664398551353, inter_leg: 0.95613662724871, stance_knee: 0.9920847187792072, swing_knee: 0.7963355412024219, stance_ankle: 1.0735144598158146, swing_ankle: 1.0138803329682682, hip_adduction: 0.8875132484791431}
    pd_gains:
      upper_body: {kp: 36.923735091492716, kd: 1.133088794006573}
      inter_leg: {kp: 28.107757831463204, kd: 0.2880196200068758}
      stance_knee: {kp: 39.574300754054406, kd: 1.2704583373074583}
      swing_knee: {kp: 2.8212686075852, kd: 0.057531737111651285}
      stance_ankle: {kp: 34.48344576634622, kd: 0.38047729440887007}
      swing_ankle: {kp: 6.8602686657716525, kd: 0.38310063944552564}
      hip_adduction: {kp: 15.402247245922299, kd: 1.0378892970168447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04580202943822352, phi_a_st: -0.3996111612184498, dphi_b: -0.03800682670219044, dphi_k_st: 0.07604144144083765, dphi_k_sw: 0.01770585786740362, dphi_a_st: 0.0834612818866899, bias: -0.5155400545789292}
      inter_leg: {phi_t_st: 0.03762016969867224, phi_il: 0.06704348204977977, phi_k_st: 0.037209608627093264, phi_k_sw: -0.12938052752558027, phi_a_st: 0.1243919632903328, dphi_il: -0.26623693494758904, bias: 0.5505289698795273}
      stance_knee: {phi_k_st: -0.07752650585738713, dphi_k_st: 0.22721622949778683, bias: 0.07473798735693944}
      swing_knee: {phi_k_sw: 0.17792705003834972, dphi_k_sw: 0.05027062843660505, bias: -0.177996288096047}
      stance_ankle: {phi_b: -0.09234898195472047, phi_k_st: -0.002125740459418078, phi_a_st: 0.1461931502952666, phi_a_sw: 0.1365213645826611, dphi_t_st: 0.012219703561627934, dphi_il: -0.020818634398480074, dphi_k_st: -0.14567100591721577, dphi_a_st: 0.009973465221086835, dphi_a_sw: 0.02425489201057425, bias: -0.5959044101966653}
      swing_ankle: {phi_a_sw: 0.019136870628410626, dphi_a_sw: -0.12246341534808891, bias: 0.09364288915046692}
      hip_adduction: {phi_a_st: 0.17041516008280597, dphi_a_st: -0.04620369283587987, phi_roll: 0.07417972790129804, phi_yaw: -0.10732555988047994, phi_add: 0.19375991775190304, dphi_roll: 0.2291090888278654, dphi_yaw: 0.06501129050311821, dphi_add: -0.13263468831953698, bias: 0.19852273121227382}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9003482712502744, inter_leg: 0.9636812129977578, stance_knee: 1.0075634973411707, swing_knee: 0.8065424959278706, stance_ankle: 1.11361749835345, swing_ankle: 1.0199670067501116, hip_adduction: 0.8837922763750056}
    pd_gains:
      upper_body: {kp: 36.905588909528724, kd: 1.1253934329468942}
      inter_leg: {kp: 28.11264558466725, kd: 0.26290844234213395}
      stance_knee: {kp: 39.53222352781578, kd: 1.2678563835566152}
      swing_knee: {kp: 2.826587310727484, kd: 0.04942651601663734}
      stance_ankle: {kp: 34.540762190202145, kd: 0.39115472890274194}
      swing_ankle: {kp: 6.856137670031906, kd: 0.35770190121889933}
      hip_adduction: {kp: 15.418703864025074, kd: 1.042268628933908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05873592930450539, phi_a_st: -0.411848575798924, dphi_b: -0.04574611439658065, dphi_k_st: 0.057147201340728315, dphi_k_sw: -0.004180508884004461, dphi_a_st: 0.06347340898943743, bias: -0.5229086703149392}
      inter_leg: {phi_t_st: 0.035880910141795404, phi_il: 0.04030661399847665, phi_k_st: 0.04375455386502752, phi_k_sw: -0.16611594840217112, phi_a_st: 0.1285228997534554, dphi_il: -0.2705779766434559, bias: 0.5407592032449164}
      stance_knee: {phi_k_st: -0.10903069787878963, dphi_k_st: 0.23348356042096763, bias: 0.08318932985116259}
      swing_knee: {phi_k_sw: 0.18363542990947637, dphi_k_sw: 0.049168731162764684, bias: -0.17578174976006677}
      stance_ankle: {phi_b: -0.07685712292283962, phi_k_st: -0.013959169431833073, phi_a_st: 0.15206282494765513, phi_a_sw: 0.12182899477203898, dphi_t_st: -0.0002259589111253419, dphi_il: -0.012769168384421731, dphi_k_st: -0.14002065747176753, dphi_a_st: 0.0029458623035601922, dphi_a_sw: 0.013812795889032123, bias: -0.6007709983589857}
      swing_ankle: {phi_a_sw: 0.0446424430991736, dphi_a_sw: -0.11407815751056508, bias: 0.09686485150313058}
      hip_adduction: {phi_a_st: 0.17390571801442545, dphi_a_st: -0.047710556071747734, phi_roll: 0.04914332242912724, phi_yaw: -0.10080556203523361, phi_add: 0.19150741377401528, dphi_roll: 0.2331091952087808, dphi_yaw: 0.042216454671264385, dphi_add: -0.13943164499430372, bias: 0.1638726576220202}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8979993544520523, inter_leg: 0.9528819147013355, stance_knee: 1.0026746801754458, swing_knee: 0.7919728607060034, stance_ankle: 1.0717245620809228, swing_ankle: 1.0351346064916072, hip_adduction: 0.8882863863799093}
    pd_gains:
      upper_body: {kp: 36.949704830369186, kd: 1.1029875134971678}
      inter_leg: {kp: 28.094971761887862, kd: 0.27850799718286257}
      stance_knee: {kp: 39.55692970033037, kd: 1.285688733936894}
      swing_knee: {kp: 2.8086903582750433, kd: 0.06550170969848579}
      stance_ankle: {kp: 34.48438566943274, kd: 0.3738111907209207}
      swing_ankle: {kp: 6.843879673894994, kd: 0.3681989973285222}
      hip_adduction: {kp: 15.40422771906128, kd: 1.0372444232803928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05786621835232522, phi_a_st: -0.3941014901224286, dphi_b: -0.03502177974194306, dphi_k_st: 0.05289712501438338, dphi_k_sw: 0.0012302753202954055, dphi_a_st: 0.06614310004836763, bias: -0.49134104130557854}
      inter_leg: {phi_t_st: 0.019242302871916726, phi_il: 0.038888155989220824, phi_k_st: 0.02027129694921162, phi_k_sw: -0.16241413772859148, phi_a_st: 0.13403735930245264, dphi_il: -0.26080341417881087, bias: 0.5211771323626537}
      stance_knee: {phi_k_st: -0.05517425268836396, dphi_k_st: 0.22966068930153538, bias: 0.05304074681578691}
      swing_knee: {phi_k_sw: 0.15208762334743403, dphi_k_sw: 0.04917162077868404, bias: -0.16611172487330494}
      stance_ankle: {phi_b: -0.05736913655599142, phi_k_st: -0.013984872515968864, phi_a_st: 0.16717234123497732, phi_a_sw: 0.1480302579632016, dphi_t_st: -0.01420663383168227, dphi_il: 0.008542212692421981, dphi_k_st: -0.07143657159764659, dphi_a_st: 0.004196671301135874, dphi_a_sw: 0.014673895790722693, bias: -0.5734685159336569}
      swing_ankle: {phi_a_sw: 0.04903926836754326, dphi_a_sw: -0.1415606554096447, bias: 0.0838828993056324}
      hip_adduction: {phi_a_st: 0.16382414233167583, dphi_a_st: -0.07419227252924716, phi_roll: 0.048999597247302205, phi_yaw: -0.08976832146132621, phi_add: 0.17971465350103605, dphi_roll: 0.2322742540167036, dphi_yaw: 0.061539520436329445, dphi_add: -0.14334376899046525, bias: 0.16339824880802542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9068014701942908, inter_leg: 0.956360035758678, stance_knee: 0.9917967481608635, swing_knee: 0.824040405444084, stance_ankle: 1.0830742825295785, swing_ankle: 1.0083615524349585, hip_adduction: 0.8952249669066886}
    pd_gains:
      upper_body: {kp: 36.915753282232636, kd: 1.1127934583482841}
      inter_leg: {kp: 28.113574301355868, kd: 0.2842057253658732}
      stance_knee: {kp: 39.57710858254781, kd: 1.2941846721668044}
      swing_knee: {kp: 2.791625615100056, kd: 0.05599097297638308}
      stance_ankle: {kp: 34.49210493599216, kd: 0.4027712542806706}
      swing_ankle: {kp: 6.840636759350419, kd: 0.4304880790951782}
      hip_adduction: {kp: 15.40643190797416, kd: 1.0212784267639998}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04301323368226495, phi_a_st: -0.3969998961818353, dphi_b: -0.02290311952070997, dphi_k_st: 0.09692413597018909, dphi_k_sw: 0.01183618629023118, dphi_a_st: 0.07415594529006272, bias: -0.48264769303155425}
      inter_leg: {phi_t_st: 0.046346317829375754, phi_il: 0.06979141406723809, phi_k_st: 0.014754039486876685, phi_k_sw: -0.1292019318743184, phi_a_st: 0.1430884423008613, dphi_il: -0.23640018448736141, bias: 0.5529948250214517}
      stance_knee: {phi_k_st: -0.08547747312786821, dphi_k_st: 0.20603614873273202, bias: 0.0713275586396024}
      swing_knee: {phi_k_sw: 0.1740211365851476, dphi_k_sw: 0.04951478298297811, bias: -0.182148506917207}
      stance_ankle: {phi_b: -0.07926147671414938, phi_k_st: -0.02119511111041024, phi_a_st: 0.1440364164098957, phi_a_sw: 0.1299548865314057, dphi_t_st: 0.005479107389330843, dphi_il: -0.017283735261125564, dphi_k_st: -0.0865125192039646, dphi_a_st: 0.0009173742350938778, dphi_a_sw: 0.04402550138958345, bias: -0.5783592213937986}
      swing_ankle: {phi_a_sw: 0.015911183488134334, dphi_a_sw: -0.12356400721619146, bias: 0.07271954022232606}
      hip_adduction: {phi_a_st: 0.1723712050752537, dphi_a_st: -0.07624985878927694, phi_roll: 0.06737492604429506, phi_yaw: -0.10070722109809578, phi_add: 0.18075659204639188, dphi_roll: 0.22176583833337946, dphi_yaw: 0.06595150506870048, dphi_add: -0.12547965203480313, bias: 0.19998293178053533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.883615195521368, inter_leg: 0.9532318369803096, stance_knee: 0.9900957421710652, swing_knee: 0.830157097466203, stance_ankle: 1.1078940464978033, swing_ankle: 1.0047801157972795, hip_adduction: 0.8796774893880309}
    pd_gains:
      upper_body: {kp: 36.94487310578897, kd: 1.0198690613372539}
      inter_leg: {kp: 28.112189732729526, kd: 0.26057586114434245}
      stance_knee: {kp: 39.56336236832873, kd: 1.2621133153187427}
      swing_knee: {kp: 2.814709676954554, kd: 0.06591386442748463}
      stance_ankle: {kp: 34.53216517615584, kd: 0.3537832491776105}
      swing_ankle: {kp: 6.850017275776945, kd: 0.43156672376686017}
      hip_adduction: {kp: 15.420376718661181, kd: 1.0339364355725442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042347748708511754, phi_a_st: -0.38710282482871705, dphi_b: -0.03763022655973273, dphi_k_st: 0.09773877990939868, dphi_k_sw: 0.006086337901857385, dphi_a_st: 0.07889431509921711, bias: -0.506894950997668}
      inter_leg: {phi_t_st: 0.06749649539241356, phi_il: 0.05093790158239683, phi_k_st: 0.01938458242444595, phi_k_sw: -0.14787275397724323, phi_a_st: 0.12408707370348908, dphi_il: -0.262465101762537, bias: 0.5532250526923589}
      stance_knee: {phi_k_st: -0.08180106715726529, dphi_k_st: 0.1678364836470976, bias: 0.06327900375558727}
      swing_knee: {phi_k_sw: 0.17700513327055029, dphi_k_sw: 0.05520408845931507, bias: -0.13419189216419072}
      stance_ankle: {phi_b: -0.08044335083885244, phi_k_st: 0.006096771435023722, phi_a_st: 0.1425297401373064, phi_a_sw: 0.110205471892687, dphi_t_st: -0.0201380424817304, dphi_il: -0.01594306863772996, dphi_k_st: -0.12998717319783018, dphi_a_st: 0.014796209635510808, dphi_a_sw: 0.012500351095857903, bias: -0.5640429166487918}
      swing_ankle: {phi_a_sw: 0.07052383142172226, dphi_a_sw: -0.1225863683705486, bias: 0.07576628094460909}
      hip_adduction: {phi_a_st: 0.17484045197977238, dphi_a_st: -0.08836337035371067, phi_roll: 0.03639671681681793, phi_yaw: -0.08661311442040022, phi_add: 0.18232853223444095, dphi_roll: 0.2326241281112692, dphi_yaw: 0.0776224119713385, dphi_add: -0.12523157159058276, bias: 0.16709576654763433}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8771823554526701, inter_leg: 0.964747572666786, stance_knee: 0.9961041221296876, swing_knee: 0.8099760565907859, stance_ankle: 1.0935555887322772, swing_ankle: 1.0347894929430317, hip_adduction: 0.8223896055489418}
    pd_gains:
      upper_body: {kp: 36.9247568315033, kd: 1.056084776194113}
      inter_leg: {kp: 28.108838127088944, kd: 0.2830542653351655}
      stance_knee: {kp: 39.548425503741825, kd: 1.3195383969195138}
      swing_knee: {kp: 2.814257300386964, kd: 0.06510735280934152}
      stance_ankle: {kp: 34.49001676851527, kd: 0.3778318165270879}
      swing_ankle: {kp: 6.857059154394404, kd: 0.36377842098510405}
      hip_adduction: {kp: 15.404717026806363, kd: 1.0309982923382293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05866024205063029, phi_a_st: -0.4476062945974003, dphi_b: -0.04133565528423286, dphi_k_st: 0.059354281553389836, dphi_k_sw: -0.00031627166866087593, dphi_a_st: 0.0841934853595021, bias: -0.5156899438481892}
      inter_leg: {phi_t_st: 0.02330576041656712, phi_il: 0.06012428686781846, phi_k_st: 0.015665480681351727, phi_k_sw: -0.13620566548241114, phi_a_st: 0.12705179995408514, dphi_il: -0.259383541071377, bias: 0.5376826668801038}
      stance_knee: {phi_k_st: -0.09757645501346578, dphi_k_st: 0.16378327496214082, bias: 0.07139249337790256}
      swing_knee: {phi_k_sw: 0.15743487636734624, dphi_k_sw: 0.048723487051239564, bias: -0.18576209114099618}
      stance_ankle: {phi_b: -0.057149977278439235, phi_k_st: -8.044466017152101e-05, phi_a_st: 0.143936862476776, phi_a_sw: 0.1454061108943297, dphi_t_st: -0.013116593738459553, dphi_il: -0.016613455495393635, dphi_k_st: -0.1315529875678706, dphi_a_st: -0.012582584305709337, dphi_a_sw: 0.0035534228012090788, bias: -0.5712898555816674}
      swing_ankle: {phi_a_sw: 0.04592021451658716, dphi_a_sw: -0.13322155307249214, bias: 0.09233436746757653}
      hip_adduction: {phi_a_st: 0.17326326606418002, dphi_a_st: -0.0733629259024696, phi_roll: 0.05859857715798615, phi_yaw: -0.11454135280897268, phi_add: 0.1673841688655844, dphi_roll: 0.22471855010407382, dphi_yaw: 0.04489350999145052, dphi_add: -0.13121908773261626, bias: 0.17063791249355234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.863325674902573, inter_leg: 0.9528635423959432, stance_knee: 1.001497791056145, swing_knee: 0.8274769821956607, stance_ankle: 1.0926299057461977, swing_ankle: 1.0200935009825596, hip_adduction: 0.862183027530718}
    pd_gains:
      upper_body: {kp: 36.91682985030933, kd: 1.1273474473517406}
      inter_leg: {kp: 28.11345809805342, kd: 0.29080637251221214}
      stance_knee: {kp: 39.612549359620154, kd: 1.2592884216274687}
      swing_knee: {kp: 2.816021853938389, kd: 0.07062551440645924}
      stance_ankle: {kp: 34.49939745028761, kd: 0.3821166128441879}
      swing_ankle: {kp: 6.820407844997695, kd: 0.37125000734094127}
      hip_adduction: {kp: 15.410205710531303, kd: 1.0452482140748012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054663444276478484, phi_a_st: -0.42300258531907914, dphi_b: -0.019566999992412123, dphi_k_st: 0.09446696090986972, dphi_k_sw: 0.015449783279501592, dphi_a_st: 0.07110806974612253, bias: -0.5125223052258214}
      inter_leg: {phi_t_st: 0.041023980115678156, phi_il: 0.060188264610582944, phi_k_st: 0.0341077530304997, phi_k_sw: -0.16199704695407613, phi_a_st: 0.1236460990828475, dphi_il: -0.24676511183032002, bias: 0.5629945373984643}
      stance_knee: {phi_k_st: -0.10199935930091603, dphi_k_st: 0.2260574254019276, bias: 0.08022384432514781}
      swing_knee: {phi_k_sw: 0.15040400035638776, dphi_k_sw: 0.02916417152194935, bias: -0.14907834195341915}
      stance_ankle: {phi_b: -0.07216859046638605, phi_k_st: -0.0002842490138637091, phi_a_st: 0.1396568741408061, phi_a_sw: 0.13838534374227698, dphi_t_st: 0.00596015299612312, dphi_il: -0.005557818258611133, dphi_k_st: -0.08918349651615684, dphi_a_st: 0.009153993317582829, dphi_a_sw: 0.016986442365562043, bias: -0.6069426643910022}
      swing_ankle: {phi_a_sw: 0.03676277147833486, dphi_a_sw: -0.15783639669642055, bias: 0.0901735772108589}
      hip_adduction: {phi_a_st: 0.17634861228202295, dphi_a_st: -0.07229392893264111, phi_roll: 0.05129480812394685, phi_yaw: -0.11069337238034918, phi_add: 0.17758053811371258, dphi_roll: 0.23508635813202108, dphi_yaw: 0.07316933867757595, dphi_add: -0.1142197370350244, bias: 0.18269784152002277}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9028760425614736, inter_leg: 0.9633922594599973, stance_knee: 0.9948682607955108, swing_knee: 0.8187920437822891, stance_ankle: 1.1093021755325256, swing_ankle: 1.0080631414709893, hip_adduction: 0.8925185803944629}
    pd_gains:
      upper_body: {kp: 36.907413153196615, kd: 1.020785735751551}
      inter_leg: {kp: 28.106071029591593, kd: 0.2673077534709633}
      stance_knee: {kp: 39.5449481673862, kd: 1.2774006404834344}
      swing_knee: {kp: 2.797076751760909, kd: 0.056839538391806624}
      stance_ankle: {kp: 34.505032751326034, kd: 0.3810507623371504}
      swing_ankle: {kp: 6.842518705060899, kd: 0.41801868649281065}
      hip_adduction: {kp: 15.422693159661359, kd: 1.0413936812407687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054870157875008346, phi_a_st: -0.41383042207797727, dphi_b: -0.04024769799509408, dphi_k_st: 0.04992376085755143, dphi_k_sw: 0.00625680193680946, dphi_a_st: 0.07041842164833402, bias: -0.49913308951782953}
      inter_leg: {phi_t_st: 0.02914916842885552, phi_il: 0.04770003651747688, phi_k_st: 0.00230622625939474, phi_k_sw: -0.1728460076067364, phi_a_st: 0.12390004538728716, dphi_il: -0.23655355883124168, bias: 0.5290217282400717}
      stance_knee: {phi_k_st: -0.11182510048046128, dphi_k_st: 0.218962266277002, bias: 0.07543871276849815}
      swing_knee: {phi_k_sw: 0.18073116545453313, dphi_k_sw: 0.036899652641220394, bias: -0.18816037696812005}
      stance_ankle: {phi_b: -0.08759179574034272, phi_k_st: -0.00413006979753739, phi_a_st: 0.1397600333094969, phi_a_sw: 0.15726725687431362, dphi_t_st: 0.0009404123770540543, dphi_il: -0.015138746126082094, dphi_k_st: -0.07912860193830654, dphi_a_st: 0.003624023956098455, dphi_a_sw: 0.025866201514018562, bias: -0.5797595860321685}
      swing_ankle: {phi_a_sw: 0.06598361755087541, dphi_a_sw: -0.14324612185122998, bias: 0.09879195535274923}
      hip_adduction: {phi_a_st: 0.1694785456921949, dphi_a_st: -0.07864155517588019, phi_roll: 0.0702455484531505, phi_yaw: -0.10472736239757359, phi_add: 0.1843551946853576, dphi_roll: 0.22210403156263453, dphi_yaw: 0.07702491276159061, dphi_add: -0.13888888649080655, bias: 0.19951753230933456}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8529770422902254, inter_leg: 0.953285483019709, stance_knee: 0.999694261596696, swing_knee: 0.8022483396667437, stance_ankle: 1.1164938442488286, swing_ankle: 1.0095660113801017, hip_adduction: 0.8825112596703717}
    pd_gains:
      upper_body: {kp: 36.92586431525054, kd: 1.0466871475369948}
      inter_leg: {kp: 28.13756871245575, kd: 0.26907834464720604}
      stance_knee: {kp: 39.53267239046034, kd: 1.2921042483667995}
      swing_knee: {kp: 2.8174262547095976, kd: 0.051787650539310504}
      stance_ankle: {kp: 34.47048910951883, kd: 0.3881419315677002}
      swing_ankle: {kp: 6.836401239663014, kd: 0.3846310919774267}
      hip_adduction: {kp: 15.429695216648499, kd: 1.0369850338081388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04814001086413847, phi_a_st: -0.4140019472989692, dphi_b: -0.05382524852064456, dphi_k_st: 0.07281347597672908, dphi_k_sw: 0.011463855574641328, dphi_a_st: 0.09133473557550408, bias: -0.5066217933926216}
      inter_leg: {phi_t_st: 0.021572324306294122, phi_il: 0.06996680374567986, phi_k_st: 0.0030908094108041996, phi_k_sw: -0.17560025011450847, phi_a_st: 0.12448877950800855, dphi_il: -0.2729815267061904, bias: 0.5222654412353538}
      stance_knee: {phi_k_st: -0.08773684911109114, dphi_k_st: 0.23322362716998982, bias: 0.09472715162725297}
      swing_knee: {phi_k_sw: 0.1649116663397153, dphi_k_sw: 0.04732991171754318, bias: -0.15427452592793944}
      stance_ankle: {phi_b: -0.0860945786934638, phi_k_st: -0.02535768930939874, phi_a_st: 0.1458995174888636, phi_a_sw: 0.13361239214552206, dphi_t_st: 0.0023002141649739504, dphi_il: -0.009713598852354802, dphi_k_st: -0.0856371928402799, dphi_a_st: -0.002676518224127288, dphi_a_sw: 0.04404523693157229, bias: -0.5880634473560076}
      swing_ankle: {phi_a_sw: 0.03448730643739503, dphi_a_sw: -0.12587413953093007, bias: 0.0963617862174373}
      hip_adduction: {phi_a_st: 0.18483902749473394, dphi_a_st: -0.04486508820526883, phi_roll: 0.04538817998128548, phi_yaw: -0.08236097038782103, phi_add: 0.18883371161876852, dphi_roll: 0.23420595529372643, dphi_yaw: 0.0437323693809422, dphi_add: -0.14131870324376822, bias: 0.16030019955929714}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8428162251127722, inter_leg: 0.9605191678905891, stance_knee: 0.9758130632170242, swing_knee: 0.8401446380683905, stance_ankle: 1.0973319689643664, swing_ankle: 1.0162040303074271, hip_adduction: 0.832751059179736}
    pd_gains:
      upper_body: {kp: 36.931752077441786, kd: 1.0681298563203176}
      inter_leg: {kp: 28.11273614742603, kd: 0.27659477227355445}
      stance_knee: {kp: 39.53272662627697, kd: 1.3194152421450418}
      swing_knee: {kp: 2.8209643098106847, kd: 0.06599601588886832}
      stance_ankle: {kp: 34.547905457293155, kd: 0.3709012788883975}
      swing_ankle: {kp: 6.8597167995839605, kd: 0.3685790487844001}
      hip_adduction: {kp: 15.417236060314307, kd: 1.027763789223172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06878680224842411, phi_a_st: -0.4060139279378087, dphi_b: -0.042442871910298476, dphi_k_st: 0.061882784886092654, dphi_k_sw: -0.009754191144979418, dphi_a_st: 0.07503148966833294, bias: -0.5133803895454335}
      inter_leg: {phi_t_st: 0.06373001346934415, phi_il: 0.06961751877500551, phi_k_st: 0.03913454698384547, phi_k_sw: -0.16344895145995636, phi_a_st: 0.13080109222797576, dphi_il: -0.26486112372982284, bias: 0.5611187704770332}
      stance_knee: {phi_k_st: -0.10822007872892538, dphi_k_st: 0.22571982047464462, bias: 0.0824978804451572}
      swing_knee: {phi_k_sw: 0.1561765682417499, dphi_k_sw: 0.039198644039998246, bias: -0.172570670865578}
      stance_ankle: {phi_b: -0.10402282031820632, phi_k_st: -0.03606879689450969, phi_a_st: 0.1364482211728015, phi_a_sw: 0.13129742322381838, dphi_t_st: 0.011689621939544365, dphi_il: -0.001401164194989219, dphi_k_st: -0.04922125742515531, dphi_a_st: -0.012905394643781612, dphi_a_sw: 0.008522266620753696, bias: -0.5999795035199362}
      swing_ankle: {phi_a_sw: 0.05345717374117115, dphi_a_sw: -0.15364333852767179, bias: 0.07594101580205505}
      hip_adduction: {phi_a_st: 0.17528398327489458, dphi_a_st: -0.07417483321377868, phi_roll: 0.05010829197741714, phi_yaw: -0.10771143673042444, phi_add: 0.19372971667120167, dphi_roll: 0.2349514535322386, dphi_yaw: 0.05622121498675088, dphi_add: -0.13090665040083066, bias: 0.16184638721536984}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088341864705252, inter_leg: 0.9604183256832214, stance_knee: 0.9995839247439599, swing_knee: 0.8042647017696073, stance_ankle: 1.1188221526949444, swing_ankle: 1.0114074191747278, hip_adduction: 0.8855144876518607}
    pd_gains:
      upper_body: {kp: 36.902450878868486, kd: 1.1314883801893216}
      inter_leg: {kp: 28.10634137200001, kd: 0.2617070771254076}
      stance_knee: {kp: 39.55947838583498, kd: 1.269591562231029}
      swing_knee: {kp: 2.8146332096062707, kd: 0.05113868506636479}
      stance_ankle: {kp: 34.478185715276766, kd: 0.3850426616002003}
      swing_ankle: {kp: 6.852421455293506, kd: 0.38285005977173486}
      hip_adduction: {kp: 15.41487661768197, kd: 1.0364949914643409}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05583013046978124, phi_a_st: -0.4142441840647066, dphi_b: -0.03819076290698368, dphi_k_st: 0.07069709419460171, dphi_k_sw: 0.008878272735509445, dphi_a_st: 0.07043229657372282, bias: -0.5124393222831428}
      inter_leg: {phi_t_st: 0.012900687203050154, phi_il: 0.06192497689500175, phi_k_st: 0.03572248911448624, phi_k_sw: -0.17229797276238007, phi_a_st: 0.12561518522081674, dphi_il: -0.2688154820764315, bias: 0.5410359977293546}
      stance_knee: {phi_k_st: -0.08009656206462762, dphi_k_st: 0.232631317159389, bias: 0.07784525946966074}
      swing_knee: {phi_k_sw: 0.17688429376477247, dphi_k_sw: 0.04922841146603811, bias: -0.16496279696477817}
      stance_ankle: {phi_b: -0.06744773980009294, phi_k_st: -0.005477264329954991, phi_a_st: 0.14820648989079052, phi_a_sw: 0.1293203476284083, dphi_t_st: 0.004643664878646913, dphi_il: -0.014520719880002322, dphi_k_st: -0.1388023151492815, dphi_a_st: -0.000292805343150326, dphi_a_sw: 0.03840997684270464, bias: -0.595560626693805}
      swing_ankle: {phi_a_sw: 0.037628936964088186, dphi_a_sw: -0.12335998051005041, bias: 0.09810694171068954}
      hip_adduction: {phi_a_st: 0.17752602988400173, dphi_a_st: -0.053190657550945514, phi_roll: 0.0640767828436595, phi_yaw: -0.08778778232601626, phi_add: 0.18694795317285343, dphi_roll: 0.2329102103994474, dphi_yaw: 0.04630073268507837, dphi_add: -0.13777163599877795, bias: 0.1559602715720527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8953539926638673, inter_leg: 0.9605607276604373, stance_knee: 1.002819379459749, swing_knee: 0.8121244741575931, stance_ankle: 1.0666028295848056, swing_ankle: 1.0286611937899497, hip_adduction: 0.8261509803103739}
    pd_gains:
      upper_body: {kp: 36.92898471138073, kd: 1.052198934708301}
      inter_leg: {kp: 28.12372716399736, kd: 0.28171456219416185}
      stance_knee: {kp: 39.55485440396086, kd: 1.3139632972287612}
      swing_knee: {kp: 2.7871435411380436, kd: 0.06663901490072038}
      stance_ankle: {kp: 34.478322004254494, kd: 0.37237960050524366}
      swing_ankle: {kp: 6.833833771966755, kd: 0.37183955283582965}
      hip_adduction: {kp: 15.42049050287727, kd: 1.0371686114728933}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05421011418051407, phi_a_st: -0.39275636862404395, dphi_b: -0.033946937162700815, dphi_k_st: 0.14360895184643768, dphi_k_sw: -0.008472830434140443, dphi_a_st: 0.07264448105286626, bias: -0.5009522755868411}
      inter_leg: {phi_t_st: 0.019450590521831543, phi_il: 0.06568644674607148, phi_k_st: 0.0005458836235103966, phi_k_sw: -0.13268431091430166, phi_a_st: 0.14546850194811603, dphi_il: -0.2646244329740127, bias: 0.523558897185741}
      stance_knee: {phi_k_st: -0.08033257831178897, dphi_k_st: 0.16836232545391142, bias: 0.09112142022756288}
      swing_knee: {phi_k_sw: 0.1557176602972303, dphi_k_sw: 0.04503360052071792, bias: -0.17069760350067148}
      stance_ankle: {phi_b: -0.0628996419288851, phi_k_st: -0.015682522804861265, phi_a_st: 0.15368711929333098, phi_a_sw: 0.14078797515692468, dphi_t_st: -0.020806765404471614, dphi_il: -0.0036656048774227567, dphi_k_st: -0.054058047472089324, dphi_a_st: 0.008107447220764749, dphi_a_sw: 0.008942784549474617, bias: -0.5707326467134752}
      swing_ankle: {phi_a_sw: 0.048371156193984924, dphi_a_sw: -0.13392750667553746, bias: 0.08733628982891042}
      hip_adduction: {phi_a_st: 0.1520535891073471, dphi_a_st: -0.06915810784168502, phi_roll: 0.05027619003935366, phi_yaw: -0.1150952934126037, phi_add: 0.16951951470822021, dphi_roll: 0.22668164170376504, dphi_yaw: 0.0788199850063754, dphi_add: -0.15129662983363232, bias: 0.16858798737219974}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8781119483492229, inter_leg: 0.9536870794941412, stance_knee: 0.9755785506229003, swing_knee: 0.8112365427415968, stance_ankle: 1.0861798979019683, swing_ankle: 1.0767745369713313, hip_adduction: 0.8916644739423975}
    pd_gains:
      upper_body: {kp: 36.902186126164075, kd: 1.1458794507963486}
      inter_leg: {kp: 28.111288866546758, kd: 0.30967327461908756}
      stance_knee: {kp: 39.52246482501288, kd: 1.2688784943460032}
      swing_knee: {kp: 2.8168941116020045, kd: 0.07427093262939612}
      stance_ankle: {kp: 34.5471516814485, kd: 0.3794453285746034}
      swing_ankle: {kp: 6.862760757386745, kd: 0.34966120161931313}
      hip_adduction: {kp: 15.402790861696428, kd: 1.03738896632253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05767685262030377, phi_a_st: -0.4452384335287688, dphi_b: -0.04027680162461914, dphi_k_st: 0.13741532731028663, dphi_k_sw: 0.009043016644359022, dphi_a_st: 0.06132677271066388, bias: -0.5146548286513711}
      inter_leg: {phi_t_st: 0.025119864820511168, phi_il: 0.0817519633886915, phi_k_st: 0.024620070877418174, phi_k_sw: -0.14411256660309188, phi_a_st: 0.14323249233112734, dphi_il: -0.2684427426050104, bias: 0.5289403240234681}
      stance_knee: {phi_k_st: -0.058074868989454444, dphi_k_st: 0.16647463478641866, bias: 0.06537448590558424}
      swing_knee: {phi_k_sw: 0.1478207542326749, dphi_k_sw: 0.05203585514929745, bias: -0.16191932945611948}
      stance_ankle: {phi_b: -0.04948578578534636, phi_k_st: 0.004157819995300334, phi_a_st: 0.15054586403173262, phi_a_sw: 0.13719768402842308, dphi_t_st: -0.014780230839282479, dphi_il: -0.02643968516807566, dphi_k_st: -0.12110919562072506, dphi_a_st: -0.0052138815724448095, dphi_a_sw: 0.015787247473315637, bias: -0.5634694853333029}
      swing_ankle: {phi_a_sw: 0.06699900770192409, dphi_a_sw: -0.14177068308451723, bias: 0.08798288680397576}
      hip_adduction: {phi_a_st: 0.14867838653003757, dphi_a_st: -0.06589065559376477, phi_roll: 0.05329865844548907, phi_yaw: -0.0955337193418718, phi_add: 0.19700773279793984, dphi_roll: 0.2199855481443547, dphi_yaw: 0.0710170455236082, dphi_add: -0.1399990565573677, bias: 0.14712465245347894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8559037860927698, inter_leg: 0.9643633519419869, stance_knee: 0.9858282610212757, swing_knee: 0.8198010352953728, stance_ankle: 1.0983721453207151, swing_ankle: 1.0055569370340545, hip_adduction: 0.876788760552025}
    pd_gains:
      upper_body: {kp: 36.917679115390634, kd: 1.1219940490099831}
      inter_leg: {kp: 28.10666819470343, kd: 0.28145439531753297}
      stance_knee: {kp: 39.52787072114642, kd: 1.3128022530863477}
      swing_knee: {kp: 2.7890418490542457, kd: 0.06701725564998802}
      stance_ankle: {kp: 34.47881876086136, kd: 0.40888798200564763}
      swing_ankle: {kp: 6.852865036956673, kd: 0.35796651283872455}
      hip_adduction: {kp: 15.41617339911601, kd: 1.0202900488096713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05348389863717097, phi_a_st: -0.3956322024138456, dphi_b: -0.02665663848736715, dphi_k_st: 0.12872526745001056, dphi_k_sw: 0.0046607491327397554, dphi_a_st: 0.0747383895428409, bias: -0.5019957886870273}
      inter_leg: {phi_t_st: 0.02055259389613082, phi_il: 0.06511748329636542, phi_k_st: 0.020423049276666373, phi_k_sw: -0.1503763858173599, phi_a_st: 0.1431134088750546, dphi_il: -0.230649606616593, bias: 0.5392178981234881}
      stance_knee: {phi_k_st: -0.09765635769328074, dphi_k_st: 0.23667546076511906, bias: 0.0850860294434249}
      swing_knee: {phi_k_sw: 0.1027556015393474, dphi_k_sw: 0.057073804596818815, bias: -0.17351479460065122}
      stance_ankle: {phi_b: -0.06992025767381874, phi_k_st: -0.023126479773294798, phi_a_st: 0.15726728442711205, phi_a_sw: 0.12072108750369337, dphi_t_st: -0.00903714185241496, dphi_il: -0.004974585720072028, dphi_k_st: -0.050145105304908885, dphi_a_st: 0.002266234125321295, dphi_a_sw: -0.0036570920088301265, bias: -0.569038801020484}
      swing_ankle: {phi_a_sw: 0.05023604118976956, dphi_a_sw: -0.13135605105576917, bias: 0.07635486921605732}
      hip_adduction: {phi_a_st: 0.16797442790918976, dphi_a_st: -0.059659116153225986, phi_roll: 0.06191919727836309, phi_yaw: -0.10589397556439957, phi_add: 0.1913449605295861, dphi_roll: 0.2273371774631146, dphi_yaw: 0.053194555328078125, dphi_add: -0.14011382584434937, bias: 0.1722616149541817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.873073418909238, inter_leg: 0.9627419439616184, stance_knee: 1.0014083787924015, swing_knee: 0.8177991146306373, stance_ankle: 1.0900564185769286, swing_ankle: 1.0621348904317773, hip_adduction: 0.8851881571306428}
    pd_gains:
      upper_body: {kp: 36.899661144697866, kd: 1.0549195516614738}
      inter_leg: {kp: 28.110847566567084, kd: 0.26874584869439405}
      stance_knee: {kp: 39.56766140141023, kd: 1.2709640095524424}
      swing_knee: {kp: 2.8129515823820284, kd: 0.06609589279638611}
      stance_ankle: {kp: 34.54211830529837, kd: 0.3698178551841182}
      swing_ankle: {kp: 6.868501076136787, kd: 0.38120223225568983}
      hip_adduction: {kp: 15.407086507155775, kd: 1.025087510276029}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049300932872799186, phi_a_st: -0.422717745223428, dphi_b: -0.040756601124138044, dphi_k_st: 0.1042308634843504, dphi_k_sw: 0.00149674344046627, dphi_a_st: 0.08534543482656155, bias: -0.5046072886180462}
      inter_leg: {phi_t_st: 0.02754527879979487, phi_il: 0.06259134546724374, phi_k_st: 0.03043478430907889, phi_k_sw: -0.15247935924713948, phi_a_st: 0.14162871747810168, dphi_il: -0.27428757878945825, bias: 0.5386511049350675}
      stance_knee: {phi_k_st: -0.09958824656782576, dphi_k_st: 0.23359114119346694, bias: 0.07748034605865894}
      swing_knee: {phi_k_sw: 0.17678873233713657, dphi_k_sw: 0.032516752864642146, bias: -0.18129950771812584}
      stance_ankle: {phi_b: -0.061026258345064435, phi_k_st: -0.0027304519112181427, phi_a_st: 0.1319724721108331, phi_a_sw: 0.15430625340146442, dphi_t_st: -0.017853485926731194, dphi_il: -0.002500304435050519, dphi_k_st: -0.12482021545515448, dphi_a_st: 0.01616342520001922, dphi_a_sw: 0.02036410335292884, bias: -0.5690955173299833}
      swing_ankle: {phi_a_sw: 0.03545600648622097, dphi_a_sw: -0.12799051456675548, bias: 0.08810751162904353}
      hip_adduction: {phi_a_st: 0.16958565890241434, dphi_a_st: -0.07049766452453927, phi_roll: 0.04253023890911413, phi_yaw: -0.08059832953703967, phi_add: 0.16078026581291543, dphi_roll: 0.22670255283820007, dphi_yaw: 0.06814824046002427, dphi_add: -0.14901490240838536, bias: 0.16691335069497998}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8756265192854281, inter_leg: 0.959394804096301, stance_knee: 0.9932951421989205, swing_knee: 0.8097083484462292, stance_ankle: 1.0901260120602803, swing_ankle: 1.018854668024844, hip_adduction: 0.8654352020195463}
    pd_gains:
      upper_body: {kp: 36.915141219866925, kd: 1.111959297539077}
      inter_leg: {kp: 28.113564961059282, kd: 0.32450131901923246}
      stance_knee: {kp: 39.61903984749498, kd: 1.2628512233874924}
      swing_knee: {kp: 2.7636590133441454, kd: 0.048532829786807605}
      stance_ankle: {kp: 34.54703018046236, kd: 0.4039844198930886}
      swing_ankle: {kp: 6.817134735618809, kd: 0.36965047081374813}
      hip_adduction: {kp: 15.409325834363601, kd: 1.0429988653996094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061298603234768344, phi_a_st: -0.4028124989399914, dphi_b: -0.03967116915794012, dphi_k_st: 0.10217905644371521, dphi_k_sw: 0.011725787261987084, dphi_a_st: 0.06242371349467677, bias: -0.5018069922589523}
      inter_leg: {phi_t_st: 0.028969315215845375, phi_il: 0.0643596882785822, phi_k_st: 0.03760839891824748, phi_k_sw: -0.15018447496852277, phi_a_st: 0.13657152110170875, dphi_il: -0.24777313759928854, bias: 0.5318702260592386}
      stance_knee: {phi_k_st: -0.11134390915074037, dphi_k_st: 0.26542464490620593, bias: 0.06496337826880284}
      swing_knee: {phi_k_sw: 0.13097633461944871, dphi_k_sw: 0.023862657990645353, bias: -0.17880205714778563}
      stance_ankle: {phi_b: -0.06636148433763299, phi_k_st: 0.009799397709966113, phi_a_st: 0.16442276903950973, phi_a_sw: 0.14367039921842306, dphi_t_st: 0.01640423325776884, dphi_il: -0.017901583553533926, dphi_k_st: -0.09163224387201328, dphi_a_st: 0.004560693280711655, dphi_a_sw: 0.03404892040482411, bias: -0.5987753688172323}
      swing_ankle: {phi_a_sw: 0.05257595044096616, dphi_a_sw: -0.1226173148687996, bias: 0.07011315729669473}
      hip_adduction: {phi_a_st: 0.14739431372471415, dphi_a_st: -0.06371346038400821, phi_roll: 0.04162779686779953, phi_yaw: -0.1026988903737943, phi_add: 0.1982134766702014, dphi_roll: 0.22184184634644416, dphi_yaw: 0.08908648809404755, dphi_add: -0.1435365134682266, bias: 0.16384528012735203}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.879332945622541, inter_leg: 0.9687600339743558, stance_knee: 0.9904083108270324, swing_knee: 0.8279263360575705, stance_ankle: 1.094002343859782, swing_ankle: 1.0046045460577913, hip_adduction: 0.8919205331604944}
    pd_gains:
      upper_body: {kp: 36.90071279027858, kd: 1.147779758079409}
      inter_leg: {kp: 28.1089964497932, kd: 0.27067690726743115}
      stance_knee: {kp: 39.51912054342685, kd: 1.2806954405333866}
      swing_knee: {kp: 2.8159363683703753, kd: 0.07568691423891415}
      stance_ankle: {kp: 34.481176257961074, kd: 0.3836154843848998}
      swing_ankle: {kp: 6.855947019423323, kd: 0.3566569259406701}
      hip_adduction: {kp: 15.404630834211444, kd: 1.0259374892834905}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049533987211820014, phi_a_st: -0.45045990822807946, dphi_b: -0.024837614536162303, dphi_k_st: 0.1277415427633033, dphi_k_sw: 0.007180078672645099, dphi_a_st: 0.05769563701826114, bias: -0.5209637679282927}
      inter_leg: {phi_t_st: 0.02366815196076035, phi_il: 0.07342482314246974, phi_k_st: 0.02705915562325173, phi_k_sw: -0.15118148002077447, phi_a_st: 0.1250171710552049, dphi_il: -0.26383543296206874, bias: 0.5239173097708836}
      stance_knee: {phi_k_st: -0.05633190351479127, dphi_k_st: 0.1637963272069338, bias: 0.06338657598580215}
      swing_knee: {phi_k_sw: 0.14736808608827198, dphi_k_sw: 0.056144588766208856, bias: -0.15379183224496773}
      stance_ankle: {phi_b: -0.05286821106870441, phi_k_st: -0.024535751532097298, phi_a_st: 0.1522388470527032, phi_a_sw: 0.1335229651534525, dphi_t_st: -0.01674917613853725, dphi_il: 0.0007947226472580738, dphi_k_st: -0.1137139254968578, dphi_a_st: -0.011776953625443846, dphi_a_sw: 0.0013813749627356788, bias: -0.5731776862864889}
      swing_ankle: {phi_a_sw: 0.050958859431666066, dphi_a_sw: -0.13097556040610903, bias: 0.07022840974339367}
      hip_adduction: {phi_a_st: 0.17098913071305177, dphi_a_st: -0.07027111542456987, phi_roll: 0.047357573939563524, phi_yaw: -0.11266062322994008, phi_add: 0.1907677423289034, dphi_roll: 0.22320182708789307, dphi_yaw: 0.060214554107749105, dphi_add: -0.13953869606207298, bias: 0.16287473051957518}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8391265165096863, inter_leg: 0.9628326043748696, stance_knee: 1.008683297626279, swing_knee: 0.8272421356187617, stance_ankle: 1.0853396924023537, swing_ankle: 1.074625995666788, hip_adduction: 0.8608638007802135}
    pd_gains:
      upper_body: {kp: 36.908052361074134, kd: 1.1355053934466097}
      inter_leg: {kp: 28.110835158654037, kd: 0.26867391372314486}
      stance_knee: {kp: 39.555639994653156, kd: 1.2635407599522548}
      swing_knee: {kp: 2.8121024409461572, kd: 0.07048223778635113}
      stance_ankle: {kp: 34.4781372079932, kd: 0.36863168275302277}
      swing_ankle: {kp: 6.818971412415386, kd: 0.3800492979852406}
      hip_adduction: {kp: 15.414395848214834, kd: 1.0446914775235412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04730549451636095, phi_a_st: -0.41879041854779436, dphi_b: -0.03560231234288463, dphi_k_st: 0.10848769382967244, dphi_k_sw: 0.010005767375862446, dphi_a_st: 0.07613103492603401, bias: -0.5028495420083053}
      inter_leg: {phi_t_st: 0.03578076365874117, phi_il: 0.06333781270617249, phi_k_st: 0.02083473232680557, phi_k_sw: -0.1629500722369213, phi_a_st: 0.13716991672311624, dphi_il: -0.251967405974743, bias: 0.5284160069387825}
      stance_knee: {phi_k_st: -0.09773943670337554, dphi_k_st: 0.2583906800089582, bias: 0.0694032982276806}
      swing_knee: {phi_k_sw: 0.12989517969095885, dphi_k_sw: 0.02610363114145688, bias: -0.17792722693977278}
      stance_ankle: {phi_b: -0.07288794895410586, phi_k_st: 0.007391903559651697, phi_a_st: 0.13665595141877282, phi_a_sw: 0.11098007473172927, dphi_t_st: 0.009757910508872598, dphi_il: 0.004318488876373734, dphi_k_st: -0.09245405322519656, dphi_a_st: 0.013867837327081864, dphi_a_sw: 0.019750732928195888, bias: -0.5635569882888397}
      swing_ankle: {phi_a_sw: 0.037050715540252015, dphi_a_sw: -0.15537572270206212, bias: 0.08856373156483545}
      hip_adduction: {phi_a_st: 0.1779296548405965, dphi_a_st: -0.07014579626494677, phi_roll: 0.044997155488432534, phi_yaw: -0.08822950821522318, phi_add: 0.18409199826014108, dphi_roll: 0.220921103197832, dphi_yaw: 0.05517236648519878, dphi_add: -0.1484265449393585, bias: 0.20524260025729754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9095726787172784, inter_leg: 0.98576183940301, stance_knee: 0.9873833954319203, swing_knee: 0.8283526612307918, stance_ankle: 1.0679584436873404, swing_ankle: 1.0160474469487868, hip_adduction: 0.8674190948129612}
    pd_gains:
      upper_body: {kp: 36.91910024024737, kd: 1.0140400550919517}
      inter_leg: {kp: 28.10932102648441, kd: 0.2914949050409166}
      stance_knee: {kp: 39.5697183023559, kd: 1.287192552932622}
      swing_knee: {kp: 2.751862591095215, kd: 0.05260125968692911}
      stance_ankle: {kp: 34.51519477441855, kd: 0.3823473583978555}
      swing_ankle: {kp: 6.836535936778778, kd: 0.42932176993960386}
      hip_adduction: {kp: 15.416800490892232, kd: 1.0432844444473988}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06729216411427873, phi_a_st: -0.4002337387137374, dphi_b: -0.05125703823484067, dphi_k_st: 0.09151376698147459, dphi_k_sw: -0.01664463201795847, dphi_a_st: 0.071705783704033, bias: -0.5005332380367687}
      inter_leg: {phi_t_st: 0.019259023817616294, phi_il: 0.03902786566975453, phi_k_st: 0.023907819655470196, phi_k_sw: -0.18533313197062593, phi_a_st: 0.12916674253429727, dphi_il: -0.2396184701833586, bias: 0.559545964877384}
      stance_knee: {phi_k_st: -0.08689273464257245, dphi_k_st: 0.22310477198477885, bias: 0.07324094476290889}
      swing_knee: {phi_k_sw: 0.17147089228901433, dphi_k_sw: 0.044186832552236543, bias: -0.18214661145007358}
      stance_ankle: {phi_b: -0.07031551406626671, phi_k_st: -0.030005633576722826, phi_a_st: 0.13993043850316148, phi_a_sw: 0.1684789690588372, dphi_t_st: -0.011113990339128679, dphi_il: -0.014122629567274614, dphi_k_st: -0.07488109725203874, dphi_a_st: -0.002080843436623574, dphi_a_sw: 0.023247973673936655, bias: -0.5779323791303442}
      swing_ankle: {phi_a_sw: 0.07504942725237815, dphi_a_sw: -0.13132916007410778, bias: 0.068886039119534}
      hip_adduction: {phi_a_st: 0.17010384057145161, dphi_a_st: -0.07437452773086609, phi_roll: 0.06840376320894699, phi_yaw: -0.09896215321609324, phi_add: 0.18748092321611598, dphi_roll: 0.22354706652650552, dphi_yaw: 0.07287202933048353, dphi_add: -0.14572314090600233, bias: 0.20598979822086202}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.871071682369865, inter_leg: 0.9700067097575444, stance_knee: 0.97205370148556, swing_knee: 0.8396095701796595, stance_ankle: 1.102595006859327, swing_ankle: 1.0134400878100567, hip_adduction: 0.8355739850196904}
    pd_gains:
      upper_body: {kp: 36.91967044089715, kd: 1.0404481024178804}
      inter_leg: {kp: 28.111966916935685, kd: 0.2797543667034709}
      stance_knee: {kp: 39.52800261446111, kd: 1.3122016959253129}
      swing_knee: {kp: 2.770738899428173, kd: 0.06914210079694724}
      stance_ankle: {kp: 34.5387236162136, kd: 0.380980444786697}
      swing_ankle: {kp: 6.867083543608097, kd: 0.3751349310054198}
      hip_adduction: {kp: 15.423269583518653, kd: 1.0501369173569342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0699501584910777, phi_a_st: -0.4257349704284629, dphi_b: -0.04173453446501978, dphi_k_st: 0.06401516022082562, dphi_k_sw: -0.01395271508916348, dphi_a_st: 0.07784360135798031, bias: -0.5136705645185486}
      inter_leg: {phi_t_st: 0.06284866687009615, phi_il: 0.06656613579412718, phi_k_st: 0.013878664228208215, phi_k_sw: -0.16080782614309616, phi_a_st: 0.12488077231737853, dphi_il: -0.25912714079759713, bias: 0.5570692573012339}
      stance_knee: {phi_k_st: -0.11272075071057254, dphi_k_st: 0.21169237483125472, bias: 0.07782362788135307}
      swing_knee: {phi_k_sw: 0.15449521974331912, dphi_k_sw: 0.031539053054956946, bias: -0.1746561024991789}
      stance_ankle: {phi_b: -0.07251629249130181, phi_k_st: -0.01390778167150024, phi_a_st: 0.14971761793402893, phi_a_sw: 0.13666564015267937, dphi_t_st: -0.006844935291839297, dphi_il: -8.523844212240711e-05, dphi_k_st: -0.0506800418468147, dphi_a_st: 0.008864824934598683, dphi_a_sw: 0.007781117477373925, bias: -0.6026623978371797}
      swing_ankle: {phi_a_sw: 0.052189133440053465, dphi_a_sw: -0.13338574207368253, bias: 0.0670087763422302}
      hip_adduction: {phi_a_st: 0.1565553636817245, dphi_a_st: -0.08438227107793839, phi_roll: 0.05503371856900805, phi_yaw: -0.11227014619884655, phi_add: 0.19309049727576674, dphi_roll: 0.23782275504673034, dphi_yaw: 0.06683053989883816, dphi_add: -0.1312617682833949, bias: 0.19057417530307427}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8537836599773911, inter_leg: 0.9478635738192984, stance_knee: 0.9849015913815828, swing_knee: 0.8361822108469449, stance_ankle: 1.0900327037925959, swing_ankle: 1.0089050328664506, hip_adduction: 0.9175229193462502}
    pd_gains:
      upper_body: {kp: 36.915923336597956, kd: 1.054804200433407}
      inter_leg: {kp: 28.139133839842494, kd: 0.28349623991174333}
      stance_knee: {kp: 39.57243236827741, kd: 1.3048973336030991}
      swing_knee: {kp: 2.7689078016041795, kd: 0.056283237712743336}
      stance_ankle: {kp: 34.484903322502184, kd: 0.378441996842254}
      swing_ankle: {kp: 6.869366712275016, kd: 0.3928695575419607}
      hip_adduction: {kp: 15.425022045275673, kd: 1.0563018117459004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053233477911790936, phi_a_st: -0.44861276837706576, dphi_b: -0.04959922094884002, dphi_k_st: 0.06911426427368669, dphi_k_sw: 0.016789700943637412, dphi_a_st: 0.09366502277582633, bias: -0.5034035627517109}
      inter_leg: {phi_t_st: 0.07023863765435726, phi_il: 0.06834266974565777, phi_k_st: 0.012989253742042444, phi_k_sw: -0.14211364817450373, phi_a_st: 0.12337569512103286, dphi_il: -0.25426467771367606, bias: 0.538987280683457}
      stance_knee: {phi_k_st: -0.08595780027724223, dphi_k_st: 0.2522572383708989, bias: 0.08675473465182983}
      swing_knee: {phi_k_sw: 0.1668654047528395, dphi_k_sw: 0.04609010865638374, bias: -0.1551486698537849}
      stance_ankle: {phi_b: -0.10151980098802986, phi_k_st: -0.03463104585863895, phi_a_st: 0.1415184417201578, phi_a_sw: 0.13760075306424774, dphi_t_st: 0.011670836954320932, dphi_il: -0.018526629147433478, dphi_k_st: -0.08475427738885866, dphi_a_st: -0.000707146726059444, dphi_a_sw: 0.011234179378932096, bias: -0.5731272956751885}
      swing_ankle: {phi_a_sw: 0.03436473845596211, dphi_a_sw: -0.08668159762445275, bias: 0.08376230482125073}
      hip_adduction: {phi_a_st: 0.15918161838783726, dphi_a_st: -0.07517398338344078, phi_roll: 0.05403171644190145, phi_yaw: -0.08709656852596791, phi_add: 0.1593164454207714, dphi_roll: 0.22035597760002296, dphi_yaw: 0.07266863040204966, dphi_add: -0.13001068999666476, bias: 0.21613709039239223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8855890665515265, inter_leg: 0.9515850697676749, stance_knee: 0.9935353495748481, swing_knee: 0.8182415263817935, stance_ankle: 1.0921044924523402, swing_ankle: 1.078760461954649, hip_adduction: 0.8865124543285711}
    pd_gains:
      upper_body: {kp: 36.8996063475389, kd: 1.1137209781571498}
      inter_leg: {kp: 28.10960959818778, kd: 0.2682763343561197}
      stance_knee: {kp: 39.55655999335604, kd: 1.264674204700445}
      swing_knee: {kp: 2.797651140591731, kd: 0.06956792145370323}
      stance_ankle: {kp: 34.53508870577203, kd: 0.39764556435856013}
      swing_ankle: {kp: 6.874400081613838, kd: 0.3646262117360238}
      hip_adduction: {kp: 15.432510950105613, kd: 1.0211336623543095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04859673753534601, phi_a_st: -0.4164675945738708, dphi_b: -0.03459582639562586, dphi_k_st: 0.054925768014820985, dphi_k_sw: -0.0028850900760147556, dphi_a_st: 0.07828110733392019, bias: -0.5071485443058166}
      inter_leg: {phi_t_st: 0.030850636427932836, phi_il: 0.06386958500166953, phi_k_st: 0.03275753186599234, phi_k_sw: -0.16196820695578584, phi_a_st: 0.14593627483115373, dphi_il: -0.24350713778949915, bias: 0.5260650026602728}
      stance_knee: {phi_k_st: -0.09792247725313154, dphi_k_st: 0.22505332093578923, bias: 0.09022474698258819}
      swing_knee: {phi_k_sw: 0.12660909196229192, dphi_k_sw: 0.038614834083830915, bias: -0.17999306716867325}
      stance_ankle: {phi_b: -0.06216907105661606, phi_k_st: 0.00641741592581903, phi_a_st: 0.13666197392950916, phi_a_sw: 0.11231566462553974, dphi_t_st: -0.0013881003136620106, dphi_il: -0.015724052232152817, dphi_k_st: -0.13239004153874107, dphi_a_st: 0.015338494059627387, dphi_a_sw: 0.021972619347259543, bias: -0.580628327391245}
      swing_ankle: {phi_a_sw: 0.03602860363843122, dphi_a_sw: -0.13622997033826947, bias: 0.09577681886435162}
      hip_adduction: {phi_a_st: 0.15511288361726097, dphi_a_st: -0.06229788007333341, phi_roll: 0.072882913924494, phi_yaw: -0.09945736708210612, phi_add: 0.18110910786793785, dphi_roll: 0.22538766366857943, dphi_yaw: 0.07225913984325161, dphi_add: -0.13707586673885752, bias: 0.16504871495467754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8738783836440608, inter_leg: 0.9512802965413338, stance_knee: 0.9768471223673231, swing_knee: 0.830920678906176, stance_ankle: 1.0871814882320898, swing_ankle: 1.0030437750969088, hip_adduction: 0.8869869721957696}
    pd_gains:
      upper_body: {kp: 36.903532052644564, kd: 1.1506716826425951}
      inter_leg: {kp: 28.111484366222463, kd: 0.29613832756651337}
      stance_knee: {kp: 39.57802585743402, kd: 1.27593007886374}
      swing_knee: {kp: 2.821549575973581, kd: 0.08105055049768518}
      stance_ankle: {kp: 34.49745407885769, kd: 0.3873400993486595}
      swing_ankle: {kp: 6.828249094918825, kd: 0.367267176767695}
      hip_adduction: {kp: 15.411024660238809, kd: 1.038059117632252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05575207132132244, phi_a_st: -0.4529548929920543, dphi_b: -0.024148700866780157, dphi_k_st: 0.07115156394854316, dphi_k_sw: 0.019149751762666815, dphi_a_st: 0.058269863559872445, bias: -0.5153624285764056}
      inter_leg: {phi_t_st: 0.015093664922006507, phi_il: 0.03306224075370414, phi_k_st: 0.04596164508785383, phi_k_sw: -0.1432732457948707, phi_a_st: 0.13287212060289091, dphi_il: -0.2626153817242168, bias: 0.5162826728826263}
      stance_knee: {phi_k_st: -0.05240940757293426, dphi_k_st: 0.17109580110659667, bias: 0.05908573113111954}
      swing_knee: {phi_k_sw: 0.14940542700589776, dphi_k_sw: 0.05620923635091803, bias: -0.14949855250126676}
      stance_ankle: {phi_b: -0.055308879077599564, phi_k_st: -0.020180809711921682, phi_a_st: 0.14995102331653004, phi_a_sw: 0.13329116571509864, dphi_t_st: -0.010608262037323155, dphi_il: -0.012816144028282163, dphi_k_st: -0.11092739536894955, dphi_a_st: -0.011478399034173692, dphi_a_sw: 0.009096456848996163, bias: -0.5773204163850674}
      swing_ankle: {phi_a_sw: 0.0641822205322461, dphi_a_sw: -0.13978384356470053, bias: 0.09477961590203982}
      hip_adduction: {phi_a_st: 0.17563192675324388, dphi_a_st: -0.06988451406002273, phi_roll: 0.04289139223136575, phi_yaw: -0.10093695525507665, phi_add: 0.18862282051153006, dphi_roll: 0.2230520621860558, dphi_yaw: 0.07153642275753626, dphi_add: -0.11672117085423678, bias: 0.1729353118847948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8459909513412072, inter_leg: 0.9725474813136143, stance_knee: 0.9875159628417176, swing_knee: 0.8163405558740636, stance_ankle: 1.083718923090213, swing_ankle: 1.0132805951108068, hip_adduction: 0.9116812253755359}
    pd_gains:
      upper_body: {kp: 36.923909268820964, kd: 1.1283855567637284}
      inter_leg: {kp: 28.111759968314203, kd: 0.2672357794686808}
      stance_knee: {kp: 39.5275364207364, kd: 1.2595299665724597}
      swing_knee: {kp: 2.798882643474922, kd: 0.06253796631915001}
      stance_ankle: {kp: 34.49443371806097, kd: 0.3837354921912272}
      swing_ankle: {kp: 6.856716183094619, kd: 0.3618044307763322}
      hip_adduction: {kp: 15.41621945506194, kd: 1.0236328330498154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060050904423300654, phi_a_st: -0.4383184472187839, dphi_b: -0.024268728821526947, dphi_k_st: 0.13974862748463646, dphi_k_sw: 0.01008884027849899, dphi_a_st: 0.08036038693538253, bias: -0.49335479306262564}
      inter_leg: {phi_t_st: 0.02204280591832169, phi_il: 0.06404959872411688, phi_k_st: 0.03254859468982453, phi_k_sw: -0.1292141220040231, phi_a_st: 0.10930210068725718, dphi_il: -0.2582427690006016, bias: 0.5369502496242267}
      stance_knee: {phi_k_st: -0.06453464515727185, dphi_k_st: 0.16659239450736535, bias: 0.05934251587002284}
      swing_knee: {phi_k_sw: 0.14434961581773254, dphi_k_sw: 0.055194550648269156, bias: -0.1766809968691703}
      stance_ankle: {phi_b: -0.06991091256873849, phi_k_st: -0.032882978028655446, phi_a_st: 0.13605709734132249, phi_a_sw: 0.14859187057134654, dphi_t_st: -0.01821206542862769, dphi_il: -0.009582026645698079, dphi_k_st: -0.08398641844608998, dphi_a_st: -0.003289138535615334, dphi_a_sw: 0.036780949703685825, bias: -0.5861001738040565}
      swing_ankle: {phi_a_sw: 0.040718548138408764, dphi_a_sw: -0.13032338959555345, bias: 0.08232524188452764}
      hip_adduction: {phi_a_st: 0.16678583339621308, dphi_a_st: -0.0645241864824369, phi_roll: 0.04722641503840951, phi_yaw: -0.08105778306947384, phi_add: 0.16270830271793593, dphi_roll: 0.23099485246735857, dphi_yaw: 0.06127840377782584, dphi_add: -0.1338498415739137, bias: 0.162952043649611}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9027393417730168, inter_leg: 0.9565158484974506, stance_knee: 0.9808180845775982, swing_knee: 0.819658685287375, stance_ankle: 1.0771588905192766, swing_ankle: 1.0059026242560338, hip_adduction: 0.8883240651582556}
    pd_gains:
      upper_body: {kp: 36.96043568977714, kd: 1.0581777852818708}
      inter_leg: {kp: 28.093756441091976, kd: 0.27698098068702154}
      stance_knee: {kp: 39.573828024812215, kd: 1.312382029744245}
      swing_knee: {kp: 2.807375385406012, kd: 0.06572125252344897}
      stance_ankle: {kp: 34.50039918806765, kd: 0.3885002246263945}
      swing_ankle: {kp: 6.839006826038255, kd: 0.3885922202931245}
      hip_adduction: {kp: 15.3914597625306, kd: 1.0316421041915471}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05528535414677503, phi_a_st: -0.4463854300968973, dphi_b: -0.03758707941355481, dphi_k_st: 0.13743390360341146, dphi_k_sw: 0.015792087597936103, dphi_a_st: 0.07227367242530101, bias: -0.4901391872907614}
      inter_leg: {phi_t_st: 0.05479229887960048, phi_il: 0.03116998695256962, phi_k_st: 0.015409957626379311, phi_k_sw: -0.13940224848746033, phi_a_st: 0.1343731538126583, dphi_il: -0.2651151557019403, bias: 0.5181381161437467}
      stance_knee: {phi_k_st: -0.06792453887542332, dphi_k_st: 0.16118775133160004, bias: 0.04894222660382484}
      swing_knee: {phi_k_sw: 0.15354523092187808, dphi_k_sw: 0.05227624051955797, bias: -0.15234867507819896}
      stance_ankle: {phi_b: -0.060724725823632766, phi_k_st: -0.019878129694953735, phi_a_st: 0.14683894037194628, phi_a_sw: 0.10910695305788562, dphi_t_st: -0.010226011968725147, dphi_il: -0.012463075856803035, dphi_k_st: -0.1493902447584612, dphi_a_st: -0.01167582145456237, dphi_a_sw: 0.012423920290968686, bias: -0.5704815028220463}
      swing_ankle: {phi_a_sw: 0.04047653878550718, dphi_a_sw: -0.14245972078542357, bias: 0.07610246328882983}
      hip_adduction: {phi_a_st: 0.17507178242720084, dphi_a_st: -0.07893603949005165, phi_roll: 0.057394303677105345, phi_yaw: -0.10927907800372709, phi_add: 0.17564668696764593, dphi_roll: 0.22303532969571246, dphi_yaw: 0.07220182165076264, dphi_add: -0.1413999313471286, bias: 0.16003934434003617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8650859296941802, inter_leg: 0.9545895452540499, stance_knee: 0.9758130632170242, swing_knee: 0.8134814578252476, stance_ankle: 1.0973319689643664, swing_ankle: 1.0226979056576138, hip_adduction: 0.8874536713068177}
    pd_gains:
      upper_body: {kp: 36.942830703950655, kd: 1.0681298563203176}
      inter_leg: {kp: 28.11310129962024, kd: 0.2787244166180181}
      stance_knee: {kp: 39.55196745432959, kd: 1.3119999534034406}
      swing_knee: {kp: 2.7684362146238106, kd: 0.05775312912030848}
      stance_ankle: {kp: 34.501518137202076, kd: 0.3709012788883975}
      swing_ankle: {kp: 6.859723528964676, kd: 0.3991799385065266}
      hip_adduction: {kp: 15.41897351397069, kd: 1.0417900666491373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06878680224842411, phi_a_st: -0.4154984395212712, dphi_b: -0.024447350315272558, dphi_k_st: 0.13753057279423406, dphi_k_sw: 0.005082157211811325, dphi_a_st: 0.07503148966833294, bias: -0.5003698186131221}
      inter_leg: {phi_t_st: 0.04244955211882037, phi_il: 0.06961751877500551, phi_k_st: 0.014443531569422716, phi_k_sw: -0.15632908921249855, phi_a_st: 0.13463521115478255, dphi_il: -0.27277165456714525, bias: 0.5611187704770332}
      stance_knee: {phi_k_st: -0.06382627466721248, dphi_k_st: 0.22571982047464462, bias: 0.04813440707557582}
      swing_knee: {phi_k_sw: 0.14681359842658914, dphi_k_sw: 0.026796271994465357, bias: -0.15177804456155522}
      stance_ankle: {phi_b: -0.06619701497800314, phi_k_st: -0.03606879689450969, phi_a_st: 0.17552200473036153, phi_a_sw: 0.13472507617994753, dphi_t_st: 0.011689621939544365, dphi_il: -0.02095590306709306, dphi_k_st: -0.07763945900657314, dphi_a_st: -0.01643296093429649, dphi_a_sw: 0.010969184002954468, bias: -0.56780490029405}
      swing_ankle: {phi_a_sw: 0.035062751423129146, dphi_a_sw: -0.14295806795622903, bias: 0.0772545380599119}
      hip_adduction: {phi_a_st: 0.1729890313723931, dphi_a_st: -0.0657600340630475, phi_roll: 0.05705232562067745, phi_yaw: -0.0912588185662729, phi_add: 0.1696290115275595, dphi_roll: 0.2203900998596998, dphi_yaw: 0.066917202854268, dphi_add: -0.13090665040083066, bias: 0.19517345501350616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8764054815938347, inter_leg: 0.9584487854628883, stance_knee: 0.9685003294056145, swing_knee: 0.8191279380160448, stance_ankle: 1.0874721920023738, swing_ankle: 1.0244526015376938, hip_adduction: 0.8260914113979951}
    pd_gains:
      upper_body: {kp: 36.941503339818674, kd: 1.0656108962295143}
      inter_leg: {kp: 28.114633316025255, kd: 0.27930979865311717}
      stance_knee: {kp: 39.571793947832724, kd: 1.315415018032079}
      swing_knee: {kp: 2.7744359261944114, kd: 0.0651128453875303}
      stance_ankle: {kp: 34.53135309382945, kd: 0.3780481256166856}
      swing_ankle: {kp: 6.865751576138598, kd: 0.3741424321996282}
      hip_adduction: {kp: 15.421027574318472, kd: 1.046204491228919}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06870566388637053, phi_a_st: -0.4127366672880931, dphi_b: -0.01996689577742681, dphi_k_st: 0.15470084796372502, dphi_k_sw: -0.017805216402532683, dphi_a_st: 0.07391408785711544, bias: -0.5012496769934985}
      inter_leg: {phi_t_st: 0.0500489936263684, phi_il: 0.07059067781255002, phi_k_st: 0.013771740012922494, phi_k_sw: -0.15274961900486145, phi_a_st: 0.13448217928845493, dphi_il: -0.27202410226411106, bias: 0.559216410789265}
      stance_knee: {phi_k_st: -0.06669031262347287, dphi_k_st: 0.22661633503711362, bias: 0.0792490363242643}
      swing_knee: {phi_k_sw: 0.1629324021079937, dphi_k_sw: 0.04242059045822064, bias: -0.15289098483549035}
      stance_ankle: {phi_b: -0.08253519514783689, phi_k_st: -0.037263130007835314, phi_a_st: 0.13428432547492644, phi_a_sw: 0.10036100745361501, dphi_t_st: 0.006233241104396428, dphi_il: -0.012265737977456035, dphi_k_st: -0.07743778784777758, dphi_a_st: -0.015559742956943111, dphi_a_sw: -0.00423272645193876, bias: -0.6010946413584691}
      swing_ankle: {phi_a_sw: 0.05414863953157375, dphi_a_sw: -0.136320764122414, bias: 0.06948508761161434}
      hip_adduction: {phi_a_st: 0.1610382808422339, dphi_a_st: -0.07424397267974017, phi_roll: 0.05887093386251483, phi_yaw: -0.11098111886074742, phi_add: 0.1521374018665598, dphi_roll: 0.23312981769641739, dphi_yaw: 0.07137786243882689, dphi_add: -0.12218066878093854, bias: 0.19806733191256748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8649039406469222, inter_leg: 0.9555954167662677, stance_knee: 0.9970526045457463, swing_knee: 0.8174851773152331, stance_ankle: 1.090653087731393, swing_ankle: 1.0661734889324463, hip_adduction: 0.8880775143192359}
    pd_gains:
      upper_body: {kp: 36.930061191335206, kd: 1.120893525389235}
      inter_leg: {kp: 28.114987227088985, kd: 0.30876007107108155}
      stance_knee: {kp: 39.56843005977259, kd: 1.2735539232722457}
      swing_knee: {kp: 2.7716197090475316, kd: 0.08279757453641627}
      stance_ankle: {kp: 34.48586201481653, kd: 0.3983522673186961}
      swing_ankle: {kp: 6.856884534829814, kd: 0.3696088782623747}
      hip_adduction: {kp: 15.397516898685765, kd: 1.028530898293895}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059068805287266615, phi_a_st: -0.42322008977600045, dphi_b: -0.03547988097400495, dphi_k_st: 0.10408385676551654, dphi_k_sw: 0.0010722986585080217, dphi_a_st: 0.08012786280810795, bias: -0.5183305770597192}
      inter_leg: {phi_t_st: 0.03369048586916149, phi_il: 0.047376643968484365, phi_k_st: 0.01683743675968333, phi_k_sw: -0.16021860976025437, phi_a_st: 0.12639005599171896, dphi_il: -0.2787029973209104, bias: 0.5454982798207918}
      stance_knee: {phi_k_st: -0.10810081931506438, dphi_k_st: 0.15625593624384485, bias: 0.0875165915662802}
      swing_knee: {phi_k_sw: 0.17138194460331269, dphi_k_sw: 0.01847627743265001, bias: -0.1553632490234484}
      stance_ankle: {phi_b: -0.05128306347781671, phi_k_st: 0.003558641311597343, phi_a_st: 0.14587578926620098, phi_a_sw: 0.11137992958037896, dphi_t_st: -0.013526336771792283, dphi_il: -0.01856748935917536, dphi_k_st: -0.05596530485742273, dphi_a_st: -0.018282752700143352, dphi_a_sw: 0.009120801439426098, bias: -0.5770751863570958}
      swing_ankle: {phi_a_sw: 0.035459995145172035, dphi_a_sw: -0.15523974087781592, bias: 0.07227120322993358}
      hip_adduction: {phi_a_st: 0.15088196429052, dphi_a_st: -0.0700241699543382, phi_roll: 0.0529043423797443, phi_yaw: -0.10313135882469991, phi_add: 0.18451790568731505, dphi_roll: 0.2286047963943263, dphi_yaw: 0.06891864835518999, dphi_add: -0.12697310185556163, bias: 0.17616937114915418}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9077854725917677, inter_leg: 0.9533017573390113, stance_knee: 1.002523876602859, swing_knee: 0.823059728711919, stance_ankle: 1.0460245886632105, swing_ankle: 1.0343314525766332, hip_adduction: 0.8938177090425857}
    pd_gains:
      upper_body: {kp: 36.951370006221374, kd: 1.040679361538531}
      inter_leg: {kp: 28.09766851104438, kd: 0.27534291982887604}
      stance_knee: {kp: 39.562973582531896, kd: 1.2893386589356342}
      swing_knee: {kp: 2.799493597945823, kd: 0.06441029573469802}
      stance_ankle: {kp: 34.49582794728272, kd: 0.3773119646582008}
      swing_ankle: {kp: 6.839241210178787, kd: 0.39830122317205574}
      hip_adduction: {kp: 15.403796907739439, kd: 1.014994978307894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054244563759041554, phi_a_st: -0.4222471457151374, dphi_b: -0.04150293236607153, dphi_k_st: 0.14272544140038945, dphi_k_sw: 0.0063511918966246625, dphi_a_st: 0.08368633700308314, bias: -0.4947244136478033}
      inter_leg: {phi_t_st: 0.058762128198359305, phi_il: 0.04469855579148137, phi_k_st: 0.025916108029069296, phi_k_sw: -0.15879020299788865, phi_a_st: 0.13829807103462036, dphi_il: -0.27113707719847574, bias: 0.5189389473088303}
      stance_knee: {phi_k_st: -0.04160929365014298, dphi_k_st: 0.24056705879777057, bias: 0.05580695545066719}
      swing_knee: {phi_k_sw: 0.1587083169014257, dphi_k_sw: 0.03127983877335123, bias: -0.1703347079697735}
      stance_ankle: {phi_b: -0.06484576656315218, phi_k_st: 0.0044659646594132196, phi_a_st: 0.1751024955842944, phi_a_sw: 0.15458844534615276, dphi_t_st: 0.011325843507841686, dphi_il: -0.009705917688331312, dphi_k_st: -0.07105203978169723, dphi_a_st: -0.005225430073500504, dphi_a_sw: 0.004662088862357638, bias: -0.5697561697442884}
      swing_ankle: {phi_a_sw: 0.04677733633484435, dphi_a_sw: -0.15180829970559848, bias: 0.08994866047758968}
      hip_adduction: {phi_a_st: 0.16469549794820268, dphi_a_st: -0.06165628828715793, phi_roll: 0.05680365727687177, phi_yaw: -0.08883895820047201, phi_add: 0.16552414497654774, dphi_roll: 0.2362482738081575, dphi_yaw: 0.06953921292138866, dphi_add: -0.14528772371582496, bias: 0.15892105681390006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9057220283678509, inter_leg: 0.9514364247622807, stance_knee: 1.009066416972897, swing_knee: 0.8406988923411443, stance_ankle: 1.0441338322669462, swing_ankle: 1.0287988486307922, hip_adduction: 0.8919839937449816}
    pd_gains:
      upper_body: {kp: 36.953764221757524, kd: 1.0457640788181828}
      inter_leg: {kp: 28.092644064708075, kd: 0.28139830276846006}
      stance_knee: {kp: 39.53922411216138, kd: 1.2877673785491643}
      swing_knee: {kp: 2.821062674835926, kd: 0.06983612351818395}
      stance_ankle: {kp: 34.53615956371045, kd: 0.3863950042605485}
      swing_ankle: {kp: 6.8428669106288105, kd: 0.39015991562529584}
      hip_adduction: {kp: 15.405916090976882, kd: 1.0172472006838942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053918334318959794, phi_a_st: -0.4225090203134521, dphi_b: -0.04111637682026366, dphi_k_st: 0.06395297851311776, dphi_k_sw: -0.001769144317659701, dphi_a_st: 0.09186405708978156, bias: -0.5031432943929612}
      inter_leg: {phi_t_st: 0.05527101012943023, phi_il: 0.03846680624072095, phi_k_st: 0.04091048328842791, phi_k_sw: -0.16047038883759482, phi_a_st: 0.13448566888198338, dphi_il: -0.2666269071027679, bias: 0.5247276875857168}
      stance_knee: {phi_k_st: -0.10146043796273295, dphi_k_st: 0.23401893465730553, bias: 0.052833820729881874}
      swing_knee: {phi_k_sw: 0.10595611024993781, dphi_k_sw: 0.03723882635076141, bias: -0.16945706419087259}
      stance_ankle: {phi_b: -0.06387637137542228, phi_k_st: -0.0010520095624408877, phi_a_st: 0.16989182736799932, phi_a_sw: 0.11583075072460776, dphi_t_st: -0.00835278423860162, dphi_il: -0.004980381833511645, dphi_k_st: -0.07235241680833869, dphi_a_st: -0.01345453518758718, dphi_a_sw: 0.012501163398367916, bias: -0.5721412487832263}
      swing_ankle: {phi_a_sw: 0.050544961141684996, dphi_a_sw: -0.15309550677505043, bias: 0.07197094613589644}
      hip_adduction: {phi_a_st: 0.17112895992434599, dphi_a_st: -0.06847203406049852, phi_roll: 0.050191907862504236, phi_yaw: -0.09113763003638245, phi_add: 0.16592776053068825, dphi_roll: 0.23550362964852667, dphi_yaw: 0.06724565296332408, dphi_add: -0.14042112487240002, bias: 0.16795977723858543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9002972677852237, inter_leg: 0.9536568836789785, stance_knee: 0.9953252544662803, swing_knee: 0.8114217716520362, stance_ankle: 1.118878327246838, swing_ankle: 1.0127753855278265, hip_adduction: 0.8966838922973042}
    pd_gains:
      upper_body: {kp: 36.92174743662724, kd: 1.1046601528560236}
      inter_leg: {kp: 28.1053831859431, kd: 0.25644204549822613}
      stance_knee: {kp: 39.56031965181851, kd: 1.281304165194804}
      swing_knee: {kp: 2.8011512419356692, kd: 0.06751845768052364}
      stance_ankle: {kp: 34.4927910942383, kd: 0.3777866234377537}
      swing_ankle: {kp: 6.830533731875709, kd: 0.3770758968749457}
      hip_adduction: {kp: 15.422895957233402, kd: 1.0363805986215024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06520507551606637, phi_a_st: -0.3865780494793436, dphi_b: -0.030125202192179606, dphi_k_st: 0.06954136645823711, dphi_k_sw: 0.0010517880329206138, dphi_a_st: 0.07374795656255363, bias: -0.5113105269709306}
      inter_leg: {phi_t_st: 0.016377194539415316, phi_il: 0.0719056456093936, phi_k_st: 0.0016116945507597701, phi_k_sw: -0.14243371335661348, phi_a_st: 0.14541814470464778, dphi_il: -0.2509345866226671, bias: 0.5202512472180371}
      stance_knee: {phi_k_st: -0.07146774886573529, dphi_k_st: 0.23049031028001266, bias: 0.09190544949148459}
      swing_knee: {phi_k_sw: 0.1699547281430211, dphi_k_sw: 0.04269693120165296, bias: -0.17858063908808636}
      stance_ankle: {phi_b: -0.0695708218291825, phi_k_st: -0.019168485449798937, phi_a_st: 0.14035671693577242, phi_a_sw: 0.14903136541241593, dphi_t_st: -0.0007236964335616712, dphi_il: -0.022905459395348986, dphi_k_st: -0.05666927867731664, dphi_a_st: 0.00823355276535665, dphi_a_sw: 0.020613732693312282, bias: -0.5713626657770308}
      swing_ankle: {phi_a_sw: 0.05431783528141161, dphi_a_sw: -0.13489472048048876, bias: 0.07343364928619013}
      hip_adduction: {phi_a_st: 0.1495315898732309, dphi_a_st: -0.05766378490363038, phi_roll: 0.04255912219540124, phi_yaw: -0.10725344183554272, phi_add: 0.17725978343541687, dphi_roll: 0.2386752874854964, dphi_yaw: 0.04477980397655816, dphi_add: -0.14699484223801287, bias: 0.1579916162781531}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8978349385117147, inter_leg: 0.956381198591786, stance_knee: 1.0107267334386993, swing_knee: 0.8233965654647781, stance_ankle: 1.041963737755293, swing_ankle: 1.0258097141144515, hip_adduction: 0.8913862176881798}
    pd_gains:
      upper_body: {kp: 36.9530754540263, kd: 1.0508459274068092}
      inter_leg: {kp: 28.09932587161287, kd: 0.2698843349317738}
      stance_knee: {kp: 39.5544067426153, kd: 1.286333149253819}
      swing_knee: {kp: 2.802638404661088, kd: 0.05879681546160558}
      stance_ankle: {kp: 34.48899728609723, kd: 0.3852810094988277}
      swing_ankle: {kp: 6.8419160207070036, kd: 0.39124717904013456}
      hip_adduction: {kp: 15.398531211038684, kd: 1.024621209444682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04836601025726658, phi_a_st: -0.4284031462911893, dphi_b: -0.04587410030182769, dphi_k_st: 0.13837727716279796, dphi_k_sw: 0.0020716193360569204, dphi_a_st: 0.09276151801964101, bias: -0.48737515665784387}
      inter_leg: {phi_t_st: 0.055927558093892056, phi_il: 0.03745737345484488, phi_k_st: 0.011139107457716783, phi_k_sw: -0.16151133813455562, phi_a_st: 0.132516936000442, dphi_il: -0.266494977629316, bias: 0.5190516567759569}
      stance_knee: {phi_k_st: -0.038050819224132094, dphi_k_st: 0.2414598532207936, bias: 0.054070653528647775}
      swing_knee: {phi_k_sw: 0.1569331966905388, dphi_k_sw: 0.03973250706252854, bias: -0.17204941967309298}
      stance_ankle: {phi_b: -0.05192555968162277, phi_k_st: -0.009317644551101806, phi_a_st: 0.1694431788611425, phi_a_sw: 0.1551468338632552, dphi_t_st: 0.008845703342223404, dphi_il: 0.0024695240130755153, dphi_k_st: -0.07235501285454676, dphi_a_st: -0.009224457905022224, dphi_a_sw: 0.01324292266656849, bias: -0.567215366097238}
      swing_ankle: {phi_a_sw: 0.028245835773140528, dphi_a_sw: -0.14207291918005582, bias: 0.07723253319662943}
      hip_adduction: {phi_a_st: 0.16701638420232315, dphi_a_st: -0.05280064436385665, phi_roll: 0.06764148959541391, phi_yaw: -0.0910702877338715, phi_add: 0.16611137728113337, dphi_roll: 0.22605736990235753, dphi_yaw: 0.06783360845988248, dphi_add: -0.13672969036944574, bias: 0.16406242304165924}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8589038263682387, inter_leg: 0.9629622336117716, stance_knee: 0.9747984698769183, swing_knee: 0.8357925685805344, stance_ankle: 1.0975598194193321, swing_ankle: 1.01223009630746, hip_adduction: 0.8324479925936199}
    pd_gains:
      upper_body: {kp: 36.93962471442872, kd: 1.0633680255703903}
      inter_leg: {kp: 28.107862875483313, kd: 0.28546729542182975}
      stance_knee: {kp: 39.577706487345345, kd: 1.3081030418564976}
      swing_knee: {kp: 2.769641760659054, kd: 0.06157825020443012}
      stance_ankle: {kp: 34.555982726314554, kd: 0.36447342884549955}
      swing_ankle: {kp: 6.854563141663342, kd: 0.3650614105417062}
      hip_adduction: {kp: 15.412732793935795, kd: 1.0388199249444994}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06810308563567145, phi_a_st: -0.3998656195639414, dphi_b: -0.02837590944304618, dphi_k_st: 0.15916482371449056, dphi_k_sw: -0.01057810030113532, dphi_a_st: 0.08177986999351554, bias: -0.49973264494059516}
      inter_leg: {phi_t_st: 0.06679799748744433, phi_il: 0.07183445472404242, phi_k_st: 0.009868171522114064, phi_k_sw: -0.1571778867209695, phi_a_st: 0.13100608440946865, dphi_il: -0.2604217305814865, bias: 0.568349565392058}
      stance_knee: {phi_k_st: -0.06716282949597233, dphi_k_st: 0.2285677323694268, bias: 0.08496504406399401}
      swing_knee: {phi_k_sw: 0.15436465539007413, dphi_k_sw: 0.04416235724171311, bias: -0.1458567443495862}
      stance_ankle: {phi_b: -0.09829022680317136, phi_k_st: -0.03068877403615835, phi_a_st: 0.1341000131404349, phi_a_sw: 0.10450447674912605, dphi_t_st: 0.016557862579012466, dphi_il: -0.017922815804563258, dphi_k_st: -0.04786806311011454, dphi_a_st: -0.007824564864007386, dphi_a_sw: 0.008362297008442097, bias: -0.5959227282084594}
      swing_ankle: {phi_a_sw: 0.04782692338989526, dphi_a_sw: -0.13891988699705723, bias: 0.08182049346689951}
      hip_adduction: {phi_a_st: 0.16116463946401444, dphi_a_st: -0.08865890252192313, phi_roll: 0.05861065795970339, phi_yaw: -0.11551248817388744, phi_add: 0.14669385614651292, dphi_roll: 0.22613728248360698, dphi_yaw: 0.0641953190489205, dphi_add: -0.13046605550728593, bias: 0.20071864187365843}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8574651258086791, inter_leg: 0.9721412180155664, stance_knee: 1.0043048744787417, swing_knee: 0.843421771743312, stance_ankle: 1.0973401957857274, swing_ankle: 1.0193587734767469, hip_adduction: 0.8779887035862134}
    pd_gains:
      upper_body: {kp: 36.904289004380615, kd: 1.0628453711899242}
      inter_leg: {kp: 28.099893279302357, kd: 0.2847758760371381}
      stance_knee: {kp: 39.54437136714913, kd: 1.3054426590006218}
      swing_knee: {kp: 2.7675558423000837, kd: 0.0675724948659623}
      stance_ankle: {kp: 34.4796138971971, kd: 0.38006835506886205}
      swing_ankle: {kp: 6.868116135264193, kd: 0.3515012216797885}
      hip_adduction: {kp: 15.421039670971522, kd: 1.0536691375190388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07568024439272614, phi_a_st: -0.4197149304906175, dphi_b: -0.04370997973518528, dphi_k_st: 0.059636247563052136, dphi_k_sw: 0.007152852429457018, dphi_a_st: 0.08055680078115403, bias: -0.49901072266084334}
      inter_leg: {phi_t_st: 0.03657619259460001, phi_il: 0.043843534263541456, phi_k_st: 0.017763998774175095, phi_k_sw: -0.1543353394883203, phi_a_st: 0.13011167539121302, dphi_il: -0.25562326446958056, bias: 0.5562529643757838}
      stance_knee: {phi_k_st: -0.05606753630866518, dphi_k_st: 0.24869758819361704, bias: 0.08822330286394141}
      swing_knee: {phi_k_sw: 0.16859639870330584, dphi_k_sw: 0.03601942621040436, bias: -0.15624968396894318}
      stance_ankle: {phi_b: -0.07361685517956693, phi_k_st: -0.007926693982747467, phi_a_st: 0.15301358974609947, phi_a_sw: 0.11138343292554158, dphi_t_st: 0.020963956306902117, dphi_il: -0.0096231658837172, dphi_k_st: -0.04797398003061586, dphi_a_st: -0.000537042002245856, dphi_a_sw: 0.01846891035500129, bias: -0.5583215159048899}
      swing_ankle: {phi_a_sw: 0.04312055722780864, dphi_a_sw: -0.15326255129411825, bias: 0.07779647539150453}
      hip_adduction: {phi_a_st: 0.16521172700984024, dphi_a_st: -0.07223792935819598, phi_roll: 0.05426914064137023, phi_yaw: -0.10207765594713732, phi_add: 0.17114519440311105, dphi_roll: 0.21618798056030505, dphi_yaw: 0.05391278084964308, dphi_add: -0.13264856708044376, bias: 0.17073984591144553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9098058486491722, inter_leg: 0.9572884446030071, stance_knee: 0.990756423295012, swing_knee: 0.8283088674303292, stance_ankle: 1.0940262232344662, swing_ankle: 1.0108125506535708, hip_adduction: 0.9123010501215938}
    pd_gains:
      upper_body: {kp: 36.91916549651076, kd: 1.1276744070583125}
      inter_leg: {kp: 28.102750127083418, kd: 0.2657933756025317}
      stance_knee: {kp: 39.51993863278682, kd: 1.2572993590719874}
      swing_knee: {kp: 2.798127960294004, kd: 0.06619367284843235}
      stance_ankle: {kp: 34.50242411614477, kd: 0.381587299722147}
      swing_ankle: {kp: 6.8307761610084325, kd: 0.38442522091386744}
      hip_adduction: {kp: 15.412174934720309, kd: 1.032012206028664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05593213731291459, phi_a_st: -0.4197501033568495, dphi_b: -0.020480019702087227, dphi_k_st: 0.07670161165581305, dphi_k_sw: 0.020921394434551526, dphi_a_st: 0.08006016699803611, bias: -0.5039359283176404}
      inter_leg: {phi_t_st: 0.01751996925021835, phi_il: 0.057088149563909694, phi_k_st: 0.018913028355943377, phi_k_sw: -0.12560368296422927, phi_a_st: 0.11324020854835364, dphi_il: -0.25811765515234414, bias: 0.5296860926775073}
      stance_knee: {phi_k_st: -0.10117601033988048, dphi_k_st: 0.231696537636926, bias: 0.07832608213869363}
      swing_knee: {phi_k_sw: 0.12303799103765348, dphi_k_sw: 0.03352464810070611, bias: -0.18009221810209883}
      stance_ankle: {phi_b: -0.07171742685981802, phi_k_st: -0.00491261354680772, phi_a_st: 0.13335673426185982, phi_a_sw: 0.14801598930080148, dphi_t_st: 0.01427929153543454, dphi_il: 0.009172356243993781, dphi_k_st: -0.131872327204885, dphi_a_st: -0.007608355237891187, dphi_a_sw: 0.03683044167876159, bias: -0.5924810106513749}
      swing_ankle: {phi_a_sw: 0.05130998612502379, dphi_a_sw: -0.13297615958776474, bias: 0.09254623998890224}
      hip_adduction: {phi_a_st: 0.15825655023197616, dphi_a_st: -0.06353300797016118, phi_roll: 0.04127161141764756, phi_yaw: -0.07963192142738443, phi_add: 0.17866344912104587, dphi_roll: 0.2343884815479845, dphi_yaw: 0.044691696714638934, dphi_add: -0.14327014104649788, bias: 0.16794908605689834}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8623025417287538, inter_leg: 0.956658714074656, stance_knee: 0.9767536812538377, swing_knee: 0.8240818566486868, stance_ankle: 1.0889880091849322, swing_ankle: 1.0242379417655039, hip_adduction: 0.8379249278841795}
    pd_gains:
      upper_body: {kp: 36.933007024703606, kd: 1.0651676087464326}
      inter_leg: {kp: 28.099445163202944, kd: 0.2671201047818913}
      stance_knee: {kp: 39.571067499096166, kd: 1.3194814570691198}
      swing_knee: {kp: 2.767481885984668, kd: 0.061900400521613386}
      stance_ankle: {kp: 34.543660286829954, kd: 0.3681111029802963}
      swing_ankle: {kp: 6.870611552407412, kd: 0.3723239923237582}
      hip_adduction: {kp: 15.425366390648671, kd: 1.0369820779843801}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06854258071958952, phi_a_st: -0.406239356602889, dphi_b: -0.022831566137509834, dphi_k_st: 0.1522774728829863, dphi_k_sw: -0.015298861256754536, dphi_a_st: 0.06491201925551195, bias: -0.5039580106812401}
      inter_leg: {phi_t_st: 0.05663494338859629, phi_il: 0.05736609639767938, phi_k_st: 0.016562451969166916, phi_k_sw: -0.14662766357846566, phi_a_st: 0.12636876668830813, dphi_il: -0.2731275971326525, bias: 0.555009858477167}
      stance_knee: {phi_k_st: -0.07963985879768852, dphi_k_st: 0.22924251897471778, bias: 0.07348701131544795}
      swing_knee: {phi_k_sw: 0.1565059417266644, dphi_k_sw: 0.03491697645675423, bias: -0.15658132784625675}
      stance_ankle: {phi_b: -0.09644979632397542, phi_k_st: -0.03618698195380033, phi_a_st: 0.13657760037453043, phi_a_sw: 0.11719850224070345, dphi_t_st: 0.016328216724429113, dphi_il: -0.015440689837061025, dphi_k_st: -0.07318227092198051, dphi_a_st: -0.017918459026197035, dphi_a_sw: 3.175603302225946e-05, bias: -0.6024144358546765}
      swing_ankle: {phi_a_sw: 0.05332654934019923, dphi_a_sw: -0.13286445324573973, bias: 0.08296705716951885}
      hip_adduction: {phi_a_st: 0.15554401697432937, dphi_a_st: -0.07144785750420092, phi_roll: 0.061602534172335466, phi_yaw: -0.11039568513775144, phi_add: 0.13871737182700683, dphi_roll: 0.22705066467072973, dphi_yaw: 0.06198505259150493, dphi_add: -0.1326205038359281, bias: 0.1994497052040051}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8675350840946372, inter_leg: 0.9600491831721922, stance_knee: 0.9818695197363507, swing_knee: 0.8444690220710119, stance_ankle: 1.0966665780942517, swing_ankle: 1.0099303859145603, hip_adduction: 0.837525884363281}
    pd_gains:
      upper_body: {kp: 36.93674247352435, kd: 1.0517788683693567}
      inter_leg: {kp: 28.103695539400427, kd: 0.2985385768373496}
      stance_knee: {kp: 39.577013908978415, kd: 1.3045309814647907}
      swing_knee: {kp: 2.803983767092965, kd: 0.07032255345864251}
      stance_ankle: {kp: 34.48672366968111, kd: 0.4001046840072548}
      swing_ankle: {kp: 6.81880676472784, kd: 0.3761016339778055}
      hip_adduction: {kp: 15.42120049827822, kd: 1.046002667238472}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049413293481782736, phi_a_st: -0.4402956009305924, dphi_b: -0.0162889710472403, dphi_k_st: 0.13243646612932056, dphi_k_sw: 0.01631746311369825, dphi_a_st: 0.08058483605360517, bias: -0.5069457169534699}
      inter_leg: {phi_t_st: 0.03361937658077198, phi_il: 0.037464868479989547, phi_k_st: 0.047054719173674216, phi_k_sw: -0.15788040994431732, phi_a_st: 0.1251834424661347, dphi_il: -0.26324499555247766, bias: 0.5414614731132633}
      stance_knee: {phi_k_st: -0.0612463786798184, dphi_k_st: 0.2282922410862215, bias: 0.08080624204917394}
      swing_knee: {phi_k_sw: 0.15175025522713717, dphi_k_sw: 0.05211235306117599, bias: -0.14193217227396818}
      stance_ankle: {phi_b: -0.07363685132355507, phi_k_st: -0.030977124430518206, phi_a_st: 0.15226583943326613, phi_a_sw: 0.10687811879044146, dphi_t_st: -0.013219706694471145, dphi_il: -0.00532461579794511, dphi_k_st: -0.15293661901149666, dphi_a_st: 0.008295669108850282, dphi_a_sw: 0.011757802492106693, bias: -0.5598466294845957}
      swing_ankle: {phi_a_sw: 0.04749143177454864, dphi_a_sw: -0.156733057859392, bias: 0.06688356622051467}
      hip_adduction: {phi_a_st: 0.16866065645547007, dphi_a_st: -0.06801453583689429, phi_roll: 0.04855871288851756, phi_yaw: -0.11278903083138457, phi_add: 0.1772600820317214, dphi_roll: 0.23503032698322884, dphi_yaw: 0.07886857839060496, dphi_add: -0.1261850773512679, bias: 0.17638658163927862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8830439252432021, inter_leg: 0.9515785072295038, stance_knee: 0.9998054200450646, swing_knee: 0.8230220422438854, stance_ankle: 1.0911293665349873, swing_ankle: 1.0177404286914045, hip_adduction: 0.8853320168322608}
    pd_gains:
      upper_body: {kp: 36.92572632307024, kd: 1.1168546507884327}
      inter_leg: {kp: 28.11124245483189, kd: 0.28736432648731086}
      stance_knee: {kp: 39.58106461943999, kd: 1.2643222946319175}
      swing_knee: {kp: 2.7855197043947264, kd: 0.05566633796669796}
      stance_ankle: {kp: 34.54093980240106, kd: 0.4017613884773259}
      swing_ankle: {kp: 6.826180850726796, kd: 0.4318578772598334}
      hip_adduction: {kp: 15.412518621388742, kd: 1.0295549384498788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04530923901986778, phi_a_st: -0.3922186736696722, dphi_b: -0.030297361497611763, dphi_k_st: 0.09409435053422943, dphi_k_sw: -0.006125116410356308, dphi_a_st: 0.08348449350561965, bias: -0.5173481252963226}
      inter_leg: {phi_t_st: 0.03605070173411243, phi_il: 0.0643414012946019, phi_k_st: 0.011598883617574477, phi_k_sw: -0.16313784223476038, phi_a_st: 0.13962593817073837, dphi_il: -0.24555805149584542, bias: 0.5242346877792172}
      stance_knee: {phi_k_st: -0.08566044634722854, dphi_k_st: 0.20825435446470816, bias: 0.08935713823059606}
      swing_knee: {phi_k_sw: 0.1719932650336212, dphi_k_sw: 0.0459333794007344, bias: -0.15766928521487203}
      stance_ankle: {phi_b: -0.07538692851331964, phi_k_st: -0.03309114627994935, phi_a_st: 0.13850788552817542, phi_a_sw: 0.11517626694959548, dphi_t_st: -0.003652448185609673, dphi_il: -0.028086142108111813, dphi_k_st: -0.06036543344471894, dphi_a_st: -0.011271595822451566, dphi_a_sw: 0.044077736861276466, bias: -0.587497850447063}
      swing_ankle: {phi_a_sw: 0.03864547792445263, dphi_a_sw: -0.11255029862961488, bias: 0.07551823734952501}
      hip_adduction: {phi_a_st: 0.1663906417266073, dphi_a_st: -0.08595864872419387, phi_roll: 0.06464199476979954, phi_yaw: -0.09852146979142565, phi_add: 0.18509159304782302, dphi_roll: 0.2233181697598618, dphi_yaw: 0.07472348293262411, dphi_add: -0.12782561379143292, bias: 0.171230148405048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8461876193514216, inter_leg: 0.9693096416150672, stance_knee: 0.9972736102838726, swing_knee: 0.8051977114480611, stance_ankle: 1.0888952879072522, swing_ankle: 1.012477235007626, hip_adduction: 0.879135977518612}
    pd_gains:
      upper_body: {kp: 36.91280407722322, kd: 1.1363060661154223}
      inter_leg: {kp: 28.091331460160998, kd: 0.2674467768063168}
      stance_knee: {kp: 39.5513178087267, kd: 1.258221521420292}
      swing_knee: {kp: 2.804960784893508, kd: 0.06420357614326502}
      stance_ankle: {kp: 34.49337956050309, kd: 0.3903513613453704}
      swing_ankle: {kp: 6.814611692088464, kd: 0.38964220230502317}
      hip_adduction: {kp: 15.407454097505687, kd: 1.0323100020794238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048032492968305154, phi_a_st: -0.441017928358019, dphi_b: -0.04169715533650521, dphi_k_st: 0.07955856082663701, dphi_k_sw: 0.01692633603207237, dphi_a_st: 0.06054319155355668, bias: -0.5121725600970752}
      inter_leg: {phi_t_st: 0.042972678259128365, phi_il: 0.051255630122726534, phi_k_st: 0.01825660368265998, phi_k_sw: -0.13544821401392299, phi_a_st: 0.1444553050526478, dphi_il: -0.2688533145904843, bias: 0.5333367605808682}
      stance_knee: {phi_k_st: -0.09333358756063005, dphi_k_st: 0.23389392613157511, bias: 0.08695530220877544}
      swing_knee: {phi_k_sw: 0.17522099166304142, dphi_k_sw: 0.021393433789257114, bias: -0.1854983455765282}
      stance_ankle: {phi_b: -0.07604170626555304, phi_k_st: -0.004156930954691553, phi_a_st: 0.12954852552441468, phi_a_sw: 0.1173928698776966, dphi_t_st: -0.0088238563075436, dphi_il: 0.003029735759565613, dphi_k_st: -0.051718033087392916, dphi_a_st: -0.012127677660375093, dphi_a_sw: 0.03305690525599928, bias: -0.5628260004777077}
      swing_ankle: {phi_a_sw: 0.054102898405628694, dphi_a_sw: -0.1296762832155396, bias: 0.06750177432404698}
      hip_adduction: {phi_a_st: 0.14077171353882015, dphi_a_st: -0.06636392872073028, phi_roll: 0.04814144801488789, phi_yaw: -0.0867553758631657, phi_add: 0.16096670880307878, dphi_roll: 0.2253117516984362, dphi_yaw: 0.05793633141335224, dphi_add: -0.14308354486551053, bias: 0.17054273622719138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8722719918525111, inter_leg: 0.9511089901416646, stance_knee: 0.9831004434138544, swing_knee: 0.8148148661607125, stance_ankle: 1.0886472358040868, swing_ankle: 1.065329514577929, hip_adduction: 0.8913064341600185}
    pd_gains:
      upper_body: {kp: 36.92893025066495, kd: 1.11280214531968}
      inter_leg: {kp: 28.11988996498463, kd: 0.3098240868006886}
      stance_knee: {kp: 39.553846345513605, kd: 1.2637741976170351}
      swing_knee: {kp: 2.7591003777751197, kd: 0.05331505050938741}
      stance_ankle: {kp: 34.53785446524761, kd: 0.39441499040649386}
      swing_ankle: {kp: 6.8882315370359235, kd: 0.3655056484429926}
      hip_adduction: {kp: 15.430141791075693, kd: 1.0223413872473879}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05049308070806013, phi_a_st: -0.4131800839793666, dphi_b: -0.0392863152927039, dphi_k_st: 0.09978524553798028, dphi_k_sw: 0.009987764202865373, dphi_a_st: 0.09053236004736229, bias: -0.5152031407545483}
      inter_leg: {phi_t_st: 0.03626045580458668, phi_il: 0.06488578782276462, phi_k_st: 0.03244167945362132, phi_k_sw: -0.1620664677467411, phi_a_st: 0.14092917736546498, dphi_il: -0.25698882961375163, bias: 0.5226320557168119}
      stance_knee: {phi_k_st: -0.10145238434487255, dphi_k_st: 0.22925022329322803, bias: 0.09347284375511956}
      swing_knee: {phi_k_sw: 0.17127336334543045, dphi_k_sw: 0.027910238238460047, bias: -0.16588917932352198}
      stance_ankle: {phi_b: -0.07157755744206448, phi_k_st: -0.009665151524056385, phi_a_st: 0.16361060595920682, phi_a_sw: 0.09213688910263561, dphi_t_st: -0.016811230531432828, dphi_il: -0.01394377133299679, dphi_k_st: -0.04956398474776552, dphi_a_st: -0.012496167862247016, dphi_a_sw: 0.021367606799933117, bias: -0.5743492463581396}
      swing_ankle: {phi_a_sw: 0.04484474473035399, dphi_a_sw: -0.12118237956112624, bias: 0.055678059198465114}
      hip_adduction: {phi_a_st: 0.14718641063636426, dphi_a_st: -0.06335170325254542, phi_roll: 0.07441760881110102, phi_yaw: -0.09807015575598503, phi_add: 0.18140187337838576, dphi_roll: 0.2256762712513576, dphi_yaw: 0.08060400155841962, dphi_add: -0.13677098209541383, bias: 0.16451761375275256}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8574752462323832, inter_leg: 0.9692353878444742, stance_knee: 0.9813471986028613, swing_knee: 0.8311369802128259, stance_ankle: 1.1188221526949444, swing_ankle: 1.0093431715307934, hip_adduction: 0.8855144876518607}
    pd_gains:
      upper_body: {kp: 36.902450878868486, kd: 1.0641888289636976}
      inter_leg: {kp: 28.10634137200001, kd: 0.2617070771254076}
      stance_knee: {kp: 39.55947838583498, kd: 1.3090400091342536}
      swing_knee: {kp: 2.8146332096062707, kd: 0.05981906297187812}
      stance_ankle: {kp: 34.48454080355382, kd: 0.37715470900926784}
      swing_ankle: {kp: 6.852421455293506, kd: 0.38285005977173486}
      hip_adduction: {kp: 15.41487661768197, kd: 1.050719940909206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05583013046978124, phi_a_st: -0.4142441840647066, dphi_b: -0.03437742763411716, dphi_k_st: 0.07069709419460171, dphi_k_sw: -0.009650181731529477, dphi_a_st: 0.07043229657372282, bias: -0.5124393222831428}
      inter_leg: {phi_t_st: 0.012900687203050154, phi_il: 0.06192497689500175, phi_k_st: 0.03572248911448624, phi_k_sw: -0.17229797276238007, phi_a_st: 0.12561518522081674, dphi_il: -0.2688154820764315, bias: 0.5410359977293546}
      stance_knee: {phi_k_st: -0.08009656206462762, dphi_k_st: 0.24970756216243997, bias: 0.07996171524240626}
      swing_knee: {phi_k_sw: 0.17688429376477247, dphi_k_sw: 0.037436276183687334, bias: -0.15318234221973784}
      stance_ankle: {phi_b: -0.09980614954038661, phi_k_st: -0.005477264329954991, phi_a_st: 0.14820648989079052, phi_a_sw: 0.1293203476284083, dphi_t_st: 0.022067859656793625, dphi_il: -0.014520719880002322, dphi_k_st: -0.061068468048452305, dphi_a_st: -0.000292805343150326, dphi_a_sw: 0.012754647324529165, bias: -0.595560626693805}
      swing_ankle: {phi_a_sw: 0.03052487183180694, dphi_a_sw: -0.12335998051005041, bias: 0.09810694171068954}
      hip_adduction: {phi_a_st: 0.17752602988400173, dphi_a_st: -0.053190657550945514, phi_roll: 0.0640767828436595, phi_yaw: -0.08778778232601626, phi_add: 0.18694795317285343, dphi_roll: 0.2329102103994474, dphi_yaw: 0.0712790221468503, dphi_add: -0.13422802504154624, bias: 0.1559602715720527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9015301592517346, inter_leg: 0.95167916805895, stance_knee: 0.9975515518512655, swing_knee: 0.8159970883183174, stance_ankle: 1.0754003688112734, swing_ankle: 1.013921254199805, hip_adduction: 0.8901180995771844}
    pd_gains:
      upper_body: {kp: 36.92249396000003, kd: 1.1332720267540424}
      inter_leg: {kp: 28.108947599619118, kd: 0.266648459923878}
      stance_knee: {kp: 39.550661471633845, kd: 1.2682910691144593}
      swing_knee: {kp: 2.7854448628349924, kd: 0.05667565506145487}
      stance_ankle: {kp: 34.48843333032721, kd: 0.3746471574056354}
      swing_ankle: {kp: 6.837157756334231, kd: 0.4308428568149883}
      hip_adduction: {kp: 15.407506985310654, kd: 1.029665173313147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0529591963959077, phi_a_st: -0.4186120427473975, dphi_b: -0.027923729910606494, dphi_k_st: 0.09681792562484448, dphi_k_sw: 0.0069829379309037775, dphi_a_st: 0.07146606640722741, bias: -0.4932586450344275}
      inter_leg: {phi_t_st: 0.04386093260637078, phi_il: 0.06701318944351402, phi_k_st: 0.027156549823476976, phi_k_sw: -0.1261534531819147, phi_a_st: 0.13574296731941893, dphi_il: -0.2564198981053577, bias: 0.5307924720339572}
      stance_knee: {phi_k_st: -0.09107853723660951, dphi_k_st: 0.2126231764997476, bias: 0.07946146641471258}
      swing_knee: {phi_k_sw: 0.17682089439204918, dphi_k_sw: 0.04801975490181269, bias: -0.17992524904142537}
      stance_ankle: {phi_b: -0.07997435050025117, phi_k_st: -0.023780715464374682, phi_a_st: 0.13637922255409116, phi_a_sw: 0.1520699349940857, dphi_t_st: 0.0026836291380749827, dphi_il: 0.005282333741824174, dphi_k_st: -0.12727650720113873, dphi_a_st: 0.005919524090696285, dphi_a_sw: 0.019422839371612814, bias: -0.5778817714138978}
      swing_ankle: {phi_a_sw: 0.01837937587768093, dphi_a_sw: -0.1357180402070249, bias: 0.07504743553146519}
      hip_adduction: {phi_a_st: 0.18477546291132005, dphi_a_st: -0.05689335402391085, phi_roll: 0.06421112000956983, phi_yaw: -0.10638061334149276, phi_add: 0.18487409743740602, dphi_roll: 0.22495122003374635, dphi_yaw: 0.049882908940519916, dphi_add: -0.1461030332725922, bias: 0.16438155420092773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8891131949843507, inter_leg: 0.9613671532807777, stance_knee: 1.0079321483538504, swing_knee: 0.8232757067915247, stance_ankle: 1.1052928941681768, swing_ankle: 1.020556347312812, hip_adduction: 0.8842001700014948}
    pd_gains:
      upper_body: {kp: 36.93479498882438, kd: 1.1283855567637284}
      inter_leg: {kp: 28.11602325240194, kd: 0.2880618319061163}
      stance_knee: {kp: 39.552497023139786, kd: 1.2595299665724597}
      swing_knee: {kp: 2.7971560138645204, kd: 0.06951733472538335}
      stance_ankle: {kp: 34.489908468739124, kd: 0.3857799713232175}
      swing_ankle: {kp: 6.845379003414337, kd: 0.37553179551071286}
      hip_adduction: {kp: 15.421637463254362, kd: 1.0236328330498154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060050904423300654, phi_a_st: -0.39978216389961146, dphi_b: -0.03394568776626832, dphi_k_st: 0.09309783574016729, dphi_k_sw: 0.005809965035151197, dphi_a_st: 0.08103672103109077, bias: -0.4877963133521691}
      inter_leg: {phi_t_st: 0.031922934143216626, phi_il: 0.06844689875952027, phi_k_st: 0.02618806496359899, phi_k_sw: -0.14087516139596154, phi_a_st: 0.12250956582016155, dphi_il: -0.2576132666038767, bias: 0.5217090230123261}
      stance_knee: {phi_k_st: -0.04982221197033515, dphi_k_st: 0.15600046203213194, bias: 0.06992811057107698}
      swing_knee: {phi_k_sw: 0.14188214946824718, dphi_k_sw: 0.031595193192288, bias: -0.16938518090620602}
      stance_ankle: {phi_b: -0.04408609329776561, phi_k_st: -0.0002722491250058425, phi_a_st: 0.15244481122447717, phi_a_sw: 0.14859187057134654, dphi_t_st: -0.0036537523485982255, dphi_il: -0.004701590572924835, dphi_k_st: -0.1426768049295518, dphi_a_st: -0.010847006364329672, dphi_a_sw: 0.025316640940273902, bias: -0.5595768014472844}
      swing_ankle: {phi_a_sw: 0.10515200058840576, dphi_a_sw: -0.15108959706021133, bias: 0.10306526184002554}
      hip_adduction: {phi_a_st: 0.17115737155623925, dphi_a_st: -0.06678063413793449, phi_roll: 0.04931045347650974, phi_yaw: -0.0956720441245113, phi_add: 0.17641583419837503, dphi_roll: 0.22656212729952624, dphi_yaw: 0.06547235050222237, dphi_add: -0.1292898731302945, bias: 0.17215586196666452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9066176615070748, inter_leg: 0.9540652858542403, stance_knee: 0.9982522064530875, swing_knee: 0.8187503888596865, stance_ankle: 1.0405181234680836, swing_ankle: 1.0312418390959717, hip_adduction: 0.8902908009607862}
    pd_gains:
      upper_body: {kp: 36.9512685960098, kd: 1.042642135063496}
      inter_leg: {kp: 28.092679719330558, kd: 0.27296329901947664}
      stance_knee: {kp: 39.55440520265438, kd: 1.286346959366026}
      swing_knee: {kp: 2.80424907251971, kd: 0.054686685377359615}
      stance_ankle: {kp: 34.500968853482256, kd: 0.3709144689473615}
      swing_ankle: {kp: 6.834922412031808, kd: 0.3928401348750713}
      hip_adduction: {kp: 15.407802003279336, kd: 1.01264177126258}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05669332710561488, phi_a_st: -0.42539779899918684, dphi_b: -0.040063557180950636, dphi_k_st: 0.1336197746866807, dphi_k_sw: -0.004946895002801319, dphi_a_st: 0.07954524331035674, bias: -0.4822707619112612}
      inter_leg: {phi_t_st: 0.044633642298959934, phi_il: 0.033842764673548006, phi_k_st: 0.022143000006515194, phi_k_sw: -0.15855733725947105, phi_a_st: 0.1347414588538834, dphi_il: -0.26798928160281776, bias: 0.5243151961244799}
      stance_knee: {phi_k_st: -0.043856383553445843, dphi_k_st: 0.22772747054635428, bias: 0.05373127208421425}
      swing_knee: {phi_k_sw: 0.15454126114780709, dphi_k_sw: 0.03134996957987716, bias: -0.16459141279710754}
      stance_ankle: {phi_b: -0.06290868968641404, phi_k_st: -0.0017634377821760432, phi_a_st: 0.17496752711808172, phi_a_sw: 0.14906482673938037, dphi_t_st: 0.017969913911753108, dphi_il: 0.0009577117309790637, dphi_k_st: -0.07867052243475733, dphi_a_st: -0.01594168643691731, dphi_a_sw: 0.007811212764474238, bias: -0.5672400274336645}
      swing_ankle: {phi_a_sw: 0.01988667497696151, dphi_a_sw: -0.1360097931652592, bias: 0.0848242844233221}
      hip_adduction: {phi_a_st: 0.16848465518218447, dphi_a_st: -0.06530344073957715, phi_roll: 0.06145920078154721, phi_yaw: -0.08722136010029456, phi_add: 0.16288823545635653, dphi_roll: 0.23920335187911979, dphi_yaw: 0.07297903624519583, dphi_add: -0.14376748817544124, bias: 0.15650432017330643}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8664995044276627, inter_leg: 0.9713064313066648, stance_knee: 0.9811746692036996, swing_knee: 0.8421300060604843, stance_ankle: 1.0918782845397321, swing_ankle: 1.02157370265901, hip_adduction: 0.8327838227512062}
    pd_gains:
      upper_body: {kp: 36.933738855052134, kd: 1.066823373440309}
      inter_leg: {kp: 28.119380016843603, kd: 0.28125176634397675}
      stance_knee: {kp: 39.56857982155422, kd: 1.30919005854755}
      swing_knee: {kp: 2.7669604816535194, kd: 0.06923090787188824}
      stance_ankle: {kp: 34.5427390939688, kd: 0.3662675618150972}
      swing_ankle: {kp: 6.864134798989533, kd: 0.3722837418036911}
      hip_adduction: {kp: 15.417964281197804, kd: 1.0471948870727195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060855562434058715, phi_a_st: -0.4044698658287669, dphi_b: -0.021251776283980783, dphi_k_st: 0.1602698931378082, dphi_k_sw: -0.007869605808471514, dphi_a_st: 0.0781779924691437, bias: -0.4990915764384504}
      inter_leg: {phi_t_st: 0.06370443120919017, phi_il: 0.06948416450535287, phi_k_st: 0.027400395769174527, phi_k_sw: -0.16313792076642708, phi_a_st: 0.13145648003930585, dphi_il: -0.2662163547068975, bias: 0.5621124112292482}
      stance_knee: {phi_k_st: -0.07187638845464692, dphi_k_st: 0.22362005406317464, bias: 0.08562191146632382}
      swing_knee: {phi_k_sw: 0.15346272968249755, dphi_k_sw: 0.040886768839249715, bias: -0.15577172331076997}
      stance_ankle: {phi_b: -0.10608244156168999, phi_k_st: -0.03668141945233462, phi_a_st: 0.1226083440643071, phi_a_sw: 0.09530195506088705, dphi_t_st: 0.012735698667070371, dphi_il: -0.02174683720345353, dphi_k_st: -0.06335285795739488, dphi_a_st: -0.017538508152295785, dphi_a_sw: 0.004435158038390124, bias: -0.61147828302105}
      swing_ankle: {phi_a_sw: 0.06178255419724984, dphi_a_sw: -0.13407876701740312, bias: 0.07408136229615395}
      hip_adduction: {phi_a_st: 0.16052749064862934, dphi_a_st: -0.07883315867741308, phi_roll: 0.054434657813365143, phi_yaw: -0.1089651739089465, phi_add: 0.1490467859981635, dphi_roll: 0.22049764859621482, dphi_yaw: 0.0656229835976492, dphi_add: -0.12618228705308088, bias: 0.19498465527051204}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8487777428831387, inter_leg: 0.9499216789482567, stance_knee: 0.9971058708270146, swing_knee: 0.810259360968335, stance_ankle: 1.0805226705583146, swing_ankle: 1.013789607269208, hip_adduction: 0.9131385427849195}
    pd_gains:
      upper_body: {kp: 36.92128106623354, kd: 1.0448674779592213}
      inter_leg: {kp: 28.144359195861973, kd: 0.2882793119341485}
      stance_knee: {kp: 39.53216189798107, kd: 1.2595299665724597}
      swing_knee: {kp: 2.7709390493831103, kd: 0.06253796631915001}
      stance_ankle: {kp: 34.498184826765, kd: 0.38795825895895947}
      swing_ankle: {kp: 6.838915540809484, kd: 0.3864874394632802}
      hip_adduction: {kp: 15.41621945506194, kd: 1.0448392545481833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06086881721597904, phi_a_st: -0.4383184472187839, dphi_b: -0.04951282424095623, dphi_k_st: 0.0733637998732916, dphi_k_sw: 0.013469062259519065, dphi_a_st: 0.09257008586858473, bias: -0.5061818076480995}
      inter_leg: {phi_t_st: 0.029203721288731017, phi_il: 0.06404959872411688, phi_k_st: 0.015947377615450273, phi_k_sw: -0.13268629966587192, phi_a_st: 0.10807228797066266, dphi_il: -0.2697734573599367, bias: 0.5318225656366287}
      stance_knee: {phi_k_st: -0.08250539172901503, dphi_k_st: 0.23760668832240903, bias: 0.08354235262735196}
      swing_knee: {phi_k_sw: 0.1680794822957421, dphi_k_sw: 0.014651987865799517, bias: -0.17791140014823237}
      stance_ankle: {phi_b: -0.07993206863872261, phi_k_st: -0.004037318188034335, phi_a_st: 0.13605709734132249, phi_a_sw: 0.14859187057134654, dphi_t_st: -0.004462263341340393, dphi_il: -0.014895360641815639, dphi_k_st: -0.0847908044752685, dphi_a_st: -0.007970814320366802, dphi_a_sw: 0.036780949703685825, bias: -0.5861001738040565}
      swing_ankle: {phi_a_sw: 0.08718896258523823, dphi_a_sw: -0.13220321710834634, bias: 0.07160141144457761}
      hip_adduction: {phi_a_st: 0.1346245517881474, dphi_a_st: -0.0645241864824369, phi_roll: 0.04722641503840951, phi_yaw: -0.08105778306947384, phi_add: 0.16030703795427717, dphi_roll: 0.22623487257647326, dphi_yaw: 0.08112481389753394, dphi_add: -0.13493491872054098, bias: 0.16214509392908116}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8724931410342903, inter_leg: 0.9637514225388336, stance_knee: 0.9789076132390829, swing_knee: 0.8077835156623128, stance_ankle: 1.1002098847517179, swing_ankle: 1.0254391971933052, hip_adduction: 0.884852459800976}
    pd_gains:
      upper_body: {kp: 36.916570045503846, kd: 1.0561443057236009}
      inter_leg: {kp: 28.10977671208297, kd: 0.28662660434856474}
      stance_knee: {kp: 39.575205589097614, kd: 1.2701402782709255}
      swing_knee: {kp: 2.8140777159245696, kd: 0.0704672890553328}
      stance_ankle: {kp: 34.493810006715655, kd: 0.3797244524832269}
      swing_ankle: {kp: 6.862566266140932, kd: 0.3619107906675791}
      hip_adduction: {kp: 15.416702830669198, kd: 1.0205396469711736}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.062231648789160696, phi_a_st: -0.41858744371129847, dphi_b: -0.04217813843703996, dphi_k_st: 0.0576181189492944, dphi_k_sw: -0.006930603362348909, dphi_a_st: 0.08662732595327716, bias: -0.5103226137057563}
      inter_leg: {phi_t_st: 0.0280578808786972, phi_il: 0.05749144596700362, phi_k_st: 0.02934702640768982, phi_k_sw: -0.13036123599914554, phi_a_st: 0.14662097425877657, dphi_il: -0.26375277455716484, bias: 0.5323450604188256}
      stance_knee: {phi_k_st: -0.09101075881120275, dphi_k_st: 0.2248775505190857, bias: 0.07232589037001468}
      swing_knee: {phi_k_sw: 0.14402964214530836, dphi_k_sw: 0.033801423334002996, bias: -0.1777115950634761}
      stance_ankle: {phi_b: -0.05577455843419863, phi_k_st: -0.0007294746352669241, phi_a_st: 0.14918014308346866, phi_a_sw: 0.15608304052594732, dphi_t_st: -0.007322871839377591, dphi_il: 0.004659726555650088, dphi_k_st: -0.13071089054767962, dphi_a_st: 0.0018122768665180602, dphi_a_sw: 0.020948126070400287, bias: -0.5796288401329286}
      swing_ankle: {phi_a_sw: 0.03697743907806291, dphi_a_sw: -0.12700650144970452, bias: 0.08599099839087261}
      hip_adduction: {phi_a_st: 0.16584512930850417, dphi_a_st: -0.0713409933943534, phi_roll: 0.04666562065269065, phi_yaw: -0.10590618108159534, phi_add: 0.16270654529447257, dphi_roll: 0.2204735664663202, dphi_yaw: 0.050524604851772605, dphi_add: -0.15182394170908425, bias: 0.17504670748730822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8639017862385079, inter_leg: 0.9860220543101927, stance_knee: 0.9881158066967591, swing_knee: 0.8331522411365622, stance_ankle: 1.0887220325890739, swing_ankle: 1.0741278913380627, hip_adduction: 0.888534265264368}
    pd_gains:
      upper_body: {kp: 36.91196967243808, kd: 1.1217759070462234}
      inter_leg: {kp: 28.118794002481142, kd: 0.30167461641870075}
      stance_knee: {kp: 39.557543148393854, kd: 1.272115563387894}
      swing_knee: {kp: 2.785789410584234, kd: 0.05240948957022981}
      stance_ankle: {kp: 34.5234282697498, kd: 0.3947130356732799}
      swing_ankle: {kp: 6.817608125925352, kd: 0.37067647441885493}
      hip_adduction: {kp: 15.417709491515913, kd: 1.0179786078402824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07583504667112737, phi_a_st: -0.4172597546241782, dphi_b: -0.042835905031020895, dphi_k_st: 0.14542548198524854, dphi_k_sw: -0.011298426185474369, dphi_a_st: 0.0747637235600002, bias: -0.511700434023602}
      inter_leg: {phi_t_st: 0.021505282700065312, phi_il: 0.05166921562149661, phi_k_st: 0.0273995684780549, phi_k_sw: -0.15131363379293425, phi_a_st: 0.1425584013622229, dphi_il: -0.27156239766672524, bias: 0.5347482022472858}
      stance_knee: {phi_k_st: -0.1066877983339738, dphi_k_st: 0.23939852852456694, bias: 0.0845495279117493}
      swing_knee: {phi_k_sw: 0.18228815389338568, dphi_k_sw: 0.03265896838613929, bias: -0.1831896808412612}
      stance_ankle: {phi_b: -0.06857998891447199, phi_k_st: -0.005565833908649084, phi_a_st: 0.15831768261880608, phi_a_sw: 0.10859994330983141, dphi_t_st: 0.026976142939596298, dphi_il: -0.021552365691579763, dphi_k_st: -0.05170003999381954, dphi_a_st: 0.0007838125156675092, dphi_a_sw: 0.022068660093822592, bias: -0.5698498572492059}
      swing_ankle: {phi_a_sw: 0.045945040258594014, dphi_a_sw: -0.11726489896794819, bias: 0.0637784694756894}
      hip_adduction: {phi_a_st: 0.19529761234342954, dphi_a_st: -0.0669313313372672, phi_roll: 0.06584611132874478, phi_yaw: -0.11653623854275393, phi_add: 0.16815026837252042, dphi_roll: 0.2261264561258834, dphi_yaw: 0.05544065909049317, dphi_add: -0.13590132184144604, bias: 0.15723780564168732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8391265165096863, inter_leg: 0.9616540625356131, stance_knee: 0.981479686414551, swing_knee: 0.8274171394931698, stance_ankle: 1.0875870908863523, swing_ankle: 1.074625995666788, hip_adduction: 0.879577162095568}
    pd_gains:
      upper_body: {kp: 36.93042089539785, kd: 1.1355053934466097}
      inter_leg: {kp: 28.114386046778016, kd: 0.2957798639153372}
      stance_knee: {kp: 39.555639994653156, kd: 1.3117239141953119}
      swing_knee: {kp: 2.8121024409461572, kd: 0.07048223778635113}
      stance_ankle: {kp: 34.48800944365114, kd: 0.3931935894473827}
      swing_ankle: {kp: 6.857872699416422, kd: 0.3650566960748798}
      hip_adduction: {kp: 15.395055264087782, kd: 1.0331747141332397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04730549451636095, phi_a_st: -0.41879041854779436, dphi_b: -0.02331273076076174, dphi_k_st: 0.13871559531810504, dphi_k_sw: 0.003020755111953974, dphi_a_st: 0.07552980500023976, bias: -0.5067013335566073}
      inter_leg: {phi_t_st: 0.03578076365874117, phi_il: 0.05136738550245177, phi_k_st: 0.02083473232680557, phi_k_sw: -0.15316224843441964, phi_a_st: 0.13716991672311624, dphi_il: -0.26311925250114454, bias: 0.5434316972977484}
      stance_knee: {phi_k_st: -0.06327034406321133, dphi_k_st: 0.16034917358504938, bias: 0.07790179006615475}
      swing_knee: {phi_k_sw: 0.15581446873550683, dphi_k_sw: 0.05630786500767469, bias: -0.14432475672384237}
      stance_ankle: {phi_b: -0.05921883098727778, phi_k_st: 0.007391903559651697, phi_a_st: 0.14725616807355163, phi_a_sw: 0.11098007473172927, dphi_t_st: -0.01085698248834925, dphi_il: -0.0011996479955387585, dphi_k_st: -0.1513756111975085, dphi_a_st: -0.0032621849772617906, dphi_a_sw: 0.021949510732870277, bias: -0.5632549356767946}
      swing_ankle: {phi_a_sw: 0.037050715540252015, dphi_a_sw: -0.14767913681713676, bias: 0.07404363230720729}
      hip_adduction: {phi_a_st: 0.14382034619162154, dphi_a_st: -0.0736092950214377, phi_roll: 0.05102187734035435, phi_yaw: -0.08822950821522318, phi_add: 0.17538899431744603, dphi_roll: 0.23430393653525322, dphi_yaw: 0.06998705108557363, dphi_add: -0.14525786104401564, bias: 0.17424949968020786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8663493124742845, inter_leg: 0.9575346389577878, stance_knee: 0.9850393068290588, swing_knee: 0.8347274576631871, stance_ankle: 1.083718923090213, swing_ankle: 1.0181033202467795, hip_adduction: 0.9116812253755359}
    pd_gains:
      upper_body: {kp: 36.934231986264635, kd: 1.1283855567637284}
      inter_leg: {kp: 28.09915173198115, kd: 0.2954655904602534}
      stance_knee: {kp: 39.5275364207364, kd: 1.2595299665724597}
      swing_knee: {kp: 2.808091883798986, kd: 0.06253796631915001}
      stance_ankle: {kp: 34.49443371806097, kd: 0.3872187854404416}
      swing_ankle: {kp: 6.8239025784176786, kd: 0.3864874394632802}
      hip_adduction: {kp: 15.41621945506194, kd: 1.0402948560001102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060050904423300654, phi_a_st: -0.4383184472187839, dphi_b: -0.03152693117287259, dphi_k_st: 0.0733637998732916, dphi_k_sw: 0.01860287017972901, dphi_a_st: 0.06413700204687045, bias: -0.5092728052234363}
      inter_leg: {phi_t_st: 0.03289679054035585, phi_il: 0.03126290461049312, phi_k_st: 0.023366869807157967, phi_k_sw: -0.14908981758684736, phi_a_st: 0.10930210068725718, dphi_il: -0.2582427690006016, bias: 0.5253968311860755}
      stance_knee: {phi_k_st: -0.07320131432760348, dphi_k_st: 0.2247510034879217, bias: 0.08354235262735196}
      swing_knee: {phi_k_sw: 0.15301391574550707, dphi_k_sw: 0.031595193192288, bias: -0.1766809968691703}
      stance_ankle: {phi_b: -0.07993206863872261, phi_k_st: -0.022116486237518353, phi_a_st: 0.13605709734132249, phi_a_sw: 0.10942991808186302, dphi_t_st: -0.004462263341340393, dphi_il: -0.004285575840785536, dphi_k_st: -0.08398641844608998, dphi_a_st: 0.01061472593877646, dphi_a_sw: 0.011894293505250186, bias: -0.558386829645643}
      swing_ankle: {phi_a_sw: 0.04127112691767628, dphi_a_sw: -0.13032338959555345, bias: 0.08810550865781247}
      hip_adduction: {phi_a_st: 0.17310344589294982, dphi_a_st: -0.07132638101257842, phi_roll: 0.04722641503840951, phi_yaw: -0.08105778306947384, phi_add: 0.18768100151619352, dphi_roll: 0.22871967748383001, dphi_yaw: 0.0486504500660366, dphi_add: -0.13493491872054098, bias: 0.17182366604776872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9068546274660296, inter_leg: 0.960660258969344, stance_knee: 0.9838118441055731, swing_knee: 0.8116441867120328, stance_ankle: 1.0853680679042532, swing_ankle: 1.008901006927407, hip_adduction: 0.8790354839896828}
    pd_gains:
      upper_body: {kp: 36.91690644023828, kd: 1.1268989725107381}
      inter_leg: {kp: 28.1002551664417, kd: 0.28336562022624195}
      stance_knee: {kp: 39.61611087991121, kd: 1.2685534171514647}
      swing_knee: {kp: 2.7548680796577547, kd: 0.057919942961250755}
      stance_ankle: {kp: 34.51116841010563, kd: 0.39139330488780943}
      swing_ankle: {kp: 6.817451265432137, kd: 0.3677352317169826}
      hip_adduction: {kp: 15.404871116350067, kd: 1.0390115176386387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06021244624202862, phi_a_st: -0.4035833640499505, dphi_b: -0.01964878972963958, dphi_k_st: 0.09179682450978706, dphi_k_sw: -0.012364577808622643, dphi_a_st: 0.06789405630007395, bias: -0.49665740857840307}
      inter_leg: {phi_t_st: 0.016776964901173332, phi_il: 0.06048607193966714, phi_k_st: 0.00940514626882559, phi_k_sw: -0.17654719862106896, phi_a_st: 0.12887013712146173, dphi_il: -0.25281996586170985, bias: 0.5661240613035445}
      stance_knee: {phi_k_st: -0.10167565680534142, dphi_k_st: 0.22790893075832774, bias: 0.07779688791740919}
      swing_knee: {phi_k_sw: 0.12913250831805037, dphi_k_sw: 0.03673997960455739, bias: -0.18519449068772992}
      stance_ankle: {phi_b: -0.07617264391198801, phi_k_st: -0.025768823730005275, phi_a_st: 0.13993938114904658, phi_a_sw: 0.17113118871076793, dphi_t_st: 0.0035250762747776124, dphi_il: 0.014942800213963011, dphi_k_st: -0.07947647664894658, dphi_a_st: 0.00748102460325741, dphi_a_sw: 0.02560049841302461, bias: -0.6057901741235936}
      swing_ankle: {phi_a_sw: 0.06365715429952012, dphi_a_sw: -0.14987711802675927, bias: 0.08310726628689795}
      hip_adduction: {phi_a_st: 0.17500581801878878, dphi_a_st: -0.07593853441171076, phi_roll: 0.059284597934489563, phi_yaw: -0.10140128327361667, phi_add: 0.16223220904660343, dphi_roll: 0.22381864909673313, dphi_yaw: 0.06345201361192519, dphi_add: -0.14474017799087502, bias: 0.20469818393819272}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8574752462323832, inter_leg: 0.9525034831058168, stance_knee: 0.9908175637875831, swing_knee: 0.8034497412276217, stance_ankle: 1.075278630059671, swing_ankle: 1.011343636802856, hip_adduction: 0.8979984763220334}
    pd_gains:
      upper_body: {kp: 36.926296025208686, kd: 1.1072906967592135}
      inter_leg: {kp: 28.1070053218176, kd: 0.28171456219416185}
      stance_knee: {kp: 39.578915794335444, kd: 1.2862811861000882}
      swing_knee: {kp: 2.768434619515804, kd: 0.06663901490072038}
      stance_ankle: {kp: 34.478322004254494, kd: 0.37715470900926784}
      swing_ankle: {kp: 6.87160760447092, kd: 0.37183955283582965}
      hip_adduction: {kp: 15.42136106306054, kd: 1.0371686114728933}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07152740006278015, phi_a_st: -0.39275636862404395, dphi_b: -0.03437742763411716, dphi_k_st: 0.13213028561351325, dphi_k_sw: -0.009650181731529477, dphi_a_st: 0.06575323164085879, bias: -0.49998217059705297}
      inter_leg: {phi_t_st: 0.019450590521831543, phi_il: 0.06675649127549871, phi_k_st: 0.0005458836235103966, phi_k_sw: -0.1519021690572529, phi_a_st: 0.1268553849449179, dphi_il: -0.2468071547081924, bias: 0.5522888481434867}
      stance_knee: {phi_k_st: -0.07266265823877743, dphi_k_st: 0.23585531424283251, bias: 0.07996171524240626}
      swing_knee: {phi_k_sw: 0.16242512198165351, dphi_k_sw: 0.037436276183687334, bias: -0.17800999613267482}
      stance_ankle: {phi_b: -0.09980614954038661, phi_k_st: -0.015682522804861265, phi_a_st: 0.151312125199012, phi_a_sw: 0.1499175671418301, dphi_t_st: -0.020806765404471614, dphi_il: -0.025387893126033304, dphi_k_st: -0.054058047472089324, dphi_a_st: -0.00763242052057783, dphi_a_sw: 0.038470231697771834, bias: -0.5707326467134752}
      swing_ankle: {phi_a_sw: 0.03052487183180694, dphi_a_sw: -0.0935675535459123, bias: 0.08263189280263206}
      hip_adduction: {phi_a_st: 0.1520535891073471, dphi_a_st: -0.060889933656624914, phi_roll: 0.05753488299128814, phi_yaw: -0.10257131141871799, phi_add: 0.16686467723441775, dphi_roll: 0.22713986508283793, dphi_yaw: 0.0788199850063754, dphi_add: -0.13422802504154624, bias: 0.1611393334979228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8830715383666712, inter_leg: 0.9650959464238424, stance_knee: 0.9828084038517636, swing_knee: 0.8286344934711093, stance_ankle: 1.089213328199619, swing_ankle: 1.0431422755460582, hip_adduction: 0.8845437009397756}
    pd_gains:
      upper_body: {kp: 36.901535216093826, kd: 1.1159200525256927}
      inter_leg: {kp: 28.109238650939673, kd: 0.2891994073636212}
      stance_knee: {kp: 39.552497023139786, kd: 1.27257774839937}
      swing_knee: {kp: 2.811589263803501, kd: 0.05518012280798578}
      stance_ankle: {kp: 34.489908468739124, kd: 0.3857799713232175}
      swing_ankle: {kp: 6.863610187097452, kd: 0.360045569661423}
      hip_adduction: {kp: 15.398653140642486, kd: 1.0348578420190233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05767274057870454, phi_a_st: -0.39978216389961146, dphi_b: -0.028007302545421605, dphi_k_st: 0.09309783574016729, dphi_k_sw: 0.025830557393093354, dphi_a_st: 0.08103672103109077, bias: -0.5165762640296999}
      inter_leg: {phi_t_st: 0.01905773911189171, phi_il: 0.07647056604942998, phi_k_st: 0.02618806496359899, phi_k_sw: -0.13940360038421487, phi_a_st: 0.12250956582016155, dphi_il: -0.2576132666038767, bias: 0.5454330707551084}
      stance_knee: {phi_k_st: -0.05365307614643097, dphi_k_st: 0.15600046203213194, bias: 0.06069868591442515}
      swing_knee: {phi_k_sw: 0.14629840890804738, dphi_k_sw: 0.05211777097830768, bias: -0.17497720392019628}
      stance_ankle: {phi_b: -0.04408609329776561, phi_k_st: -0.0022518165370336305, phi_a_st: 0.1539531350596084, phi_a_sw: 0.13786019161143864, dphi_t_st: 0.027669490772518672, dphi_il: -0.004701590572924835, dphi_k_st: -0.1514811094739036, dphi_a_st: -0.017768858399721504, dphi_a_sw: 0.010789592012928768, bias: -0.5678856581900005}
      swing_ankle: {phi_a_sw: 0.10515200058840576, dphi_a_sw: -0.15108959706021133, bias: 0.08133252451113376}
      hip_adduction: {phi_a_st: 0.1785894975770192, dphi_a_st: -0.07240597283549836, phi_roll: 0.048465500628642064, phi_yaw: -0.10767333974498407, phi_add: 0.17595792686591022, dphi_roll: 0.23352934116060406, dphi_yaw: 0.057538507518220164, dphi_add: -0.1292898731302945, bias: 0.16401525995631894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8668168779677594, inter_leg: 0.9557327553555998, stance_knee: 0.9756446436859879, swing_knee: 0.8292896375650829, stance_ankle: 1.0799685892766917, swing_ankle: 1.0155671072914079, hip_adduction: 0.8334376464681483}
    pd_gains:
      upper_body: {kp: 36.92853668799658, kd: 1.0553950222939148}
      inter_leg: {kp: 28.11997026009985, kd: 0.2967104240989541}
      stance_knee: {kp: 39.563013301351795, kd: 1.308260392474686}
      swing_knee: {kp: 2.7747477334823443, kd: 0.08013002683066649}
      stance_ankle: {kp: 34.474303161928894, kd: 0.3956777836825378}
      swing_ankle: {kp: 6.863726158871716, kd: 0.36573062983110016}
      hip_adduction: {kp: 15.387281745344964, kd: 1.0310956950108112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06278534539431577, phi_a_st: -0.4392480565801212, dphi_b: -0.020785991653414482, dphi_k_st: 0.14065009686047172, dphi_k_sw: 0.020030964101182356, dphi_a_st: 0.07489711226974362, bias: -0.5131925389243689}
      inter_leg: {phi_t_st: 0.03127959816877669, phi_il: 0.052011375562825674, phi_k_st: 0.01716321071268068, phi_k_sw: -0.151864060063428, phi_a_st: 0.13003609017439619, dphi_il: -0.2804764558459556, bias: 0.5438200065379676}
      stance_knee: {phi_k_st: -0.06536135860416754, dphi_k_st: 0.15858970109579112, bias: 0.07955698874905212}
      swing_knee: {phi_k_sw: 0.15102127671892926, dphi_k_sw: 0.05441140284643644, bias: -0.14411852644285963}
      stance_ankle: {phi_b: -0.059282971195223806, phi_k_st: -0.02871481446121829, phi_a_st: 0.14960358213399325, phi_a_sw: 0.0987974841521785, dphi_t_st: -0.008945493895056241, dphi_il: -0.0007823626019327911, dphi_k_st: -0.15031378927563227, dphi_a_st: 0.0029495279767924308, dphi_a_sw: 0.01708865225261292, bias: -0.5634783071336822}
      swing_ankle: {phi_a_sw: 0.03577989388421184, dphi_a_sw: -0.1470509034988171, bias: 0.07684828773726689}
      hip_adduction: {phi_a_st: 0.17283209803052274, dphi_a_st: -0.06621013365778466, phi_roll: 0.0536107633883308, phi_yaw: -0.10305437809908147, phi_add: 0.16912555874385493, dphi_roll: 0.23574731813889654, dphi_yaw: 0.06784664722129373, dphi_add: -0.12351744153711863, bias: 0.17615391771468739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.911351281436575, inter_leg: 0.9495960387106647, stance_knee: 1.0003806893533562, swing_knee: 0.8398588304090706, stance_ankle: 1.1092966041288275, swing_ankle: 1.0210831302825873, hip_adduction: 0.88208517811562}
    pd_gains:
      upper_body: {kp: 36.93748964900787, kd: 1.1308232086334873}
      inter_leg: {kp: 28.098725300150353, kd: 0.2745828686922987}
      stance_knee: {kp: 39.5700089165817, kd: 1.3180228237049048}
      swing_knee: {kp: 2.7722973946867766, kd: 0.07645486985867656}
      stance_ankle: {kp: 34.52479206177265, kd: 0.38251316985719086}
      swing_ankle: {kp: 6.875968908334795, kd: 0.3722809776907806}
      hip_adduction: {kp: 15.410827895747708, kd: 1.0463079263492265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05822021635138772, phi_a_st: -0.4067734224955402, dphi_b: -0.04111559784811531, dphi_k_st: 0.16029439855433986, dphi_k_sw: 0.0014096169468178947, dphi_a_st: 0.08424623101399817, bias: -0.4969301971996607}
      inter_leg: {phi_t_st: 0.04959237765650531, phi_il: 0.07121126072426487, phi_k_st: 0.01786648313695069, phi_k_sw: -0.15068802389519612, phi_a_st: 0.13704329589139472, dphi_il: -0.27110173464649706, bias: 0.5140852062321916}
      stance_knee: {phi_k_st: -0.050874603989050006, dphi_k_st: 0.22149278982625228, bias: 0.06845346926188561}
      swing_knee: {phi_k_sw: 0.1753836730580693, dphi_k_sw: 0.03080877549857272, bias: -0.16722298428015198}
      stance_ankle: {phi_b: -0.09343844596738873, phi_k_st: -0.029856998568969655, phi_a_st: 0.1386606318814201, phi_a_sw: 0.09595876051199717, dphi_t_st: -0.00406810242567071, dphi_il: -0.02293617854638194, dphi_k_st: -0.0770283561946662, dphi_a_st: -0.008503878160159755, dphi_a_sw: 0.011864931046739588, bias: -0.6013974890514159}
      swing_ankle: {phi_a_sw: 0.09595190738395336, dphi_a_sw: -0.13239797732696065, bias: 0.1041018248040545}
      hip_adduction: {phi_a_st: 0.1655379627272059, dphi_a_st: -0.07302193203430847, phi_roll: 0.048789920160161065, phi_yaw: -0.1100929452968914, phi_add: 0.17331929445324973, dphi_roll: 0.21965893385325563, dphi_yaw: 0.04926619414532933, dphi_add: -0.13855391721079277, bias: 0.16669740861257748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8902900249125266, inter_leg: 0.960389722439953, stance_knee: 1.0117157522206985, swing_knee: 0.8141288035854298, stance_ankle: 1.0977251912877262, swing_ankle: 1.0431254072595888, hip_adduction: 0.8650154505173291}
    pd_gains:
      upper_body: {kp: 36.94121904103532, kd: 1.1306971828372925}
      inter_leg: {kp: 28.10642384311162, kd: 0.2593213839821189}
      stance_knee: {kp: 39.55366255726891, kd: 1.2662497789041056}
      swing_knee: {kp: 2.7960563007691315, kd: 0.056661129127427996}
      stance_ankle: {kp: 34.486729395193024, kd: 0.3883504868462764}
      swing_ankle: {kp: 6.813319438235145, kd: 0.36176973372166504}
      hip_adduction: {kp: 15.419720881487276, kd: 1.0268661558034002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05203556406010879, phi_a_st: -0.40227352090990953, dphi_b: -0.02674073013838821, dphi_k_st: 0.09394714017410828, dphi_k_sw: 0.017131455595368824, dphi_a_st: 0.07215234108084753, bias: -0.5097014681064332}
      inter_leg: {phi_t_st: 0.022817786981047167, phi_il: 0.06425103762080223, phi_k_st: 0.02751816834070659, phi_k_sw: -0.13716041929298398, phi_a_st: 0.1229834028980243, dphi_il: -0.25198526923460307, bias: 0.5442672100328356}
      stance_knee: {phi_k_st: -0.06046669427846388, dphi_k_st: 0.26152551369846555, bias: 0.08189657251456449}
      swing_knee: {phi_k_sw: 0.13088784292670255, dphi_k_sw: 0.028479476305678514, bias: -0.177170886632933}
      stance_ankle: {phi_b: -0.048506562922494605, phi_k_st: -0.0021060206746033264, phi_a_st: 0.15901349296162096, phi_a_sw: 0.15030435355364927, dphi_t_st: 0.00881637854824684, dphi_il: 0.020867132724237385, dphi_k_st: -0.14732652504589186, dphi_a_st: -0.019680647549569955, dphi_a_sw: 0.031315218403090685, bias: -0.597045275297445}
      swing_ankle: {phi_a_sw: 0.10577233286170368, dphi_a_sw: -0.1459689947411274, bias: 0.09214637508449845}
      hip_adduction: {phi_a_st: 0.18037920985090114, dphi_a_st: -0.06380034521953852, phi_roll: 0.04739289878641677, phi_yaw: -0.10501519466286087, phi_add: 0.17021417459621457, dphi_roll: 0.23111963928977283, dphi_yaw: 0.06656375119496993, dphi_add: -0.14879810885215114, bias: 0.19947760183192503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8428162251127722, inter_leg: 0.9573256544591279, stance_knee: 0.9975515518512655, swing_knee: 0.8159970883183174, stance_ankle: 1.1021062761912703, swing_ankle: 1.0155899082540558, hip_adduction: 0.8901180995771844}
    pd_gains:
      upper_body: {kp: 36.91162494262465, kd: 1.1332720267540424}
      inter_leg: {kp: 28.11273614742603, kd: 0.27659477227355445}
      stance_knee: {kp: 39.53272662627697, kd: 1.2682910691144593}
      swing_knee: {kp: 2.8013077496088568, kd: 0.06827227427726223}
      stance_ankle: {kp: 34.48843333032721, kd: 0.3746471574056354}
      swing_ankle: {kp: 6.82362647495883, kd: 0.37767219443831807}
      hip_adduction: {kp: 15.41039547751087, kd: 1.0322791259230863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0529591963959077, phi_a_st: -0.4186120427473975, dphi_b: -0.03748938154205409, dphi_k_st: 0.061882784886092654, dphi_k_sw: 0.0069829379309037775, dphi_a_st: 0.06960566980248031, bias: -0.5135109108872128}
      inter_leg: {phi_t_st: 0.024299124547930526, phi_il: 0.04137079494663919, phi_k_st: 0.027156549823476976, phi_k_sw: -0.16344895145995636, phi_a_st: 0.14425761544247023, dphi_il: -0.24737345074639827, bias: 0.5307924720339572}
      stance_knee: {phi_k_st: -0.1025134018101731, dphi_k_st: 0.22426793394146016, bias: 0.08514216183773883}
      swing_knee: {phi_k_sw: 0.12401351750004924, dphi_k_sw: 0.03523880466092846, bias: -0.17992524904142537}
      stance_ankle: {phi_b: -0.07663103825892009, phi_k_st: -0.0011536204322016477, phi_a_st: 0.15306429210727548, phi_a_sw: 0.13129742322381838, dphi_t_st: 0.0016230330574676021, dphi_il: 0.005282333741824174, dphi_k_st: -0.04922125742515531, dphi_a_st: 0.003969309075938787, dphi_a_sw: 0.019422839371612814, bias: -0.577871288046259}
      swing_ankle: {phi_a_sw: 0.04746378993968397, dphi_a_sw: -0.1357180402070249, bias: 0.06893628954427275}
      hip_adduction: {phi_a_st: 0.18477546291132005, dphi_a_st: -0.05689335402391085, phi_roll: 0.05010829197741714, phi_yaw: -0.10638061334149276, phi_add: 0.1796548063590455, dphi_roll: 0.22495122003374635, dphi_yaw: 0.049882908940519916, dphi_add: -0.1461030332725922, bias: 0.16438155420092773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8646256913509711, inter_leg: 0.9634605244616472, stance_knee: 1.0025585124351413, swing_knee: 0.8059381558742807, stance_ankle: 1.0663119071654645, swing_ankle: 1.0186869415345479, hip_adduction: 0.8226936500971286}
    pd_gains:
      upper_body: {kp: 36.93316430823423, kd: 1.0591439128988693}
      inter_leg: {kp: 28.090398950871336, kd: 0.2880122625000774}
      stance_knee: {kp: 39.55205566307108, kd: 1.3108253925122615}
      swing_knee: {kp: 2.783859059744219, kd: 0.058506369509893505}
      stance_ankle: {kp: 34.4951353972096, kd: 0.380196546156184}
      swing_ankle: {kp: 6.853740200334828, kd: 0.39755155406250314}
      hip_adduction: {kp: 15.404299829432045, kd: 1.0166572616192449}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05490615403626018, phi_a_st: -0.44072995419471994, dphi_b: -0.026698109614542255, dphi_k_st: 0.13447792744774714, dphi_k_sw: 0.002836075359659647, dphi_a_st: 0.07120800150061248, bias: -0.4928967251063279}
      inter_leg: {phi_t_st: 0.040433063926666964, phi_il: 0.06018324477317377, phi_k_st: 0.013863144788972994, phi_k_sw: -0.13969994176332104, phi_a_st: 0.1396521251342147, dphi_il: -0.264138129554422, bias: 0.5252459829529329}
      stance_knee: {phi_k_st: -0.06244200489484833, dphi_k_st: 0.155327487579014, bias: 0.06835892056611129}
      swing_knee: {phi_k_sw: 0.15384397667261276, dphi_k_sw: 0.031148914101670363, bias: -0.17161432454440745}
      stance_ankle: {phi_b: -0.0625394640518324, phi_k_st: -0.01124226577487675, phi_a_st: 0.15033875495490612, phi_a_sw: 0.14093150723203718, dphi_t_st: -0.0073636020518239335, dphi_il: -0.006589027115228671, dphi_k_st: -0.14596441294417237, dphi_a_st: -0.007487975458046682, dphi_a_sw: 0.004549326238583678, bias: -0.5604828345864452}
      swing_ankle: {phi_a_sw: 0.04144665923601667, dphi_a_sw: -0.13510303874650811, bias: 0.09588289367340543}
      hip_adduction: {phi_a_st: 0.1689396451818849, dphi_a_st: -0.07620604227788783, phi_roll: 0.06632997288467814, phi_yaw: -0.11594316987240158, phi_add: 0.178135976409692, dphi_roll: 0.232378941274736, dphi_yaw: 0.07124900846750994, dphi_add: -0.13759223710456117, bias: 0.1692584692063624}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8629749446342848, inter_leg: 0.9800770124584377, stance_knee: 1.003063245279805, swing_knee: 0.8292748099968033, stance_ankle: 1.0863433667787776, swing_ankle: 1.0130574762293059, hip_adduction: 0.8915896443931859}
    pd_gains:
      upper_body: {kp: 36.91534976376845, kd: 1.1211493541009947}
      inter_leg: {kp: 28.122557594445084, kd: 0.30268955811453524}
      stance_knee: {kp: 39.527708787235554, kd: 1.308270416967143}
      swing_knee: {kp: 2.790482142666889, kd: 0.06541724679661007}
      stance_ankle: {kp: 34.52666084851092, kd: 0.40322647425442815}
      swing_ankle: {kp: 6.813309844864799, kd: 0.37217745668947083}
      hip_adduction: {kp: 15.418461717384371, kd: 1.018245811121749}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07779692398534119, phi_a_st: -0.4161015853966504, dphi_b: -0.040602664100760015, dphi_k_st: 0.1394943385020881, dphi_k_sw: -0.001260394133126775, dphi_a_st: 0.07281658155334554, bias: -0.4964270722327755}
      inter_leg: {phi_t_st: 0.023425287786051806, phi_il: 0.0466535502985182, phi_k_st: 0.02879770624315562, phi_k_sw: -0.17686215404283037, phi_a_st: 0.14174724416906642, dphi_il: -0.28394702703242114, bias: 0.5381475071493693}
      stance_knee: {phi_k_st: -0.08855862954205096, dphi_k_st: 0.23234155726809783, bias: 0.0761096970064014}
      swing_knee: {phi_k_sw: 0.177315781727517, dphi_k_sw: 0.02932535559329988, bias: -0.18048380726768196}
      stance_ankle: {phi_b: -0.1177653653259817, phi_k_st: -0.004305597665879839, phi_a_st: 0.17939590812828904, phi_a_sw: 0.1187868831048433, dphi_t_st: 0.030944638629139692, dphi_il: -0.029225309773860383, dphi_k_st: -0.04863051227725224, dphi_a_st: 0.005706865991311462, dphi_a_sw: 0.03478849433761999, bias: -0.5768588826122807}
      swing_ankle: {phi_a_sw: 0.059196716222703574, dphi_a_sw: -0.13501353137883823, bias: 0.1026490429133984}
      hip_adduction: {phi_a_st: 0.19539052362159198, dphi_a_st: -0.0729005801860904, phi_roll: 0.0738852584551974, phi_yaw: -0.11738140222765886, phi_add: 0.17585144824787835, dphi_roll: 0.20984071935693077, dphi_yaw: 0.047345865291650954, dphi_add: -0.1575238582473138, bias: 0.19600773849841027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9066230030266701, inter_leg: 0.959931438576562, stance_knee: 0.9975515518512655, swing_knee: 0.8159970883183174, stance_ankle: 1.1138176329024396, swing_ankle: 1.008520253211787, hip_adduction: 0.8861739560827349}
    pd_gains:
      upper_body: {kp: 36.901535216093826, kd: 1.1477819185948814}
      inter_leg: {kp: 28.109238650939673, kd: 0.2682922393679014}
      stance_knee: {kp: 39.52874671362409, kd: 1.273535204499529}
      swing_knee: {kp: 2.8013077496088568, kd: 0.06827227427726223}
      stance_ankle: {kp: 34.47613898203819, kd: 0.3746471574056354}
      swing_ankle: {kp: 6.82362647495883, kd: 0.37767219443831807}
      hip_adduction: {kp: 15.41039547751087, kd: 1.0322791259230863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05767274057870454, phi_a_st: -0.44667526928292367, dphi_b: -0.029498479665010114, dphi_k_st: 0.05231554484089256, dphi_k_sw: 0.008402500311704168, dphi_a_st: 0.06144268911779074, bias: -0.5135109108872128}
      inter_leg: {phi_t_st: 0.01905773911189171, phi_il: 0.0459064743576698, phi_k_st: 0.02181014229504293, phi_k_sw: -0.1549993590989913, phi_a_st: 0.14425761544247023, dphi_il: -0.2585658796479037, bias: 0.5214283002933013}
      stance_knee: {phi_k_st: -0.1025134018101731, dphi_k_st: 0.22426793394146016, bias: 0.06069868591442515}
      swing_knee: {phi_k_sw: 0.14629840890804738, dphi_k_sw: 0.05211777097830768, bias: -0.14943448646235896}
      stance_ankle: {phi_b: -0.059659360636173026, phi_k_st: -0.018879512697657187, phi_a_st: 0.13637922255409116, phi_a_sw: 0.1520699349940857, dphi_t_st: -0.015516251522558288, dphi_il: -0.00037849528794297455, dphi_k_st: -0.11512999349561262, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.010789592012928768, bias: -0.5678856581900005}
      swing_ankle: {phi_a_sw: 0.05098155013862972, dphi_a_sw: -0.13489259266754464, bias: 0.08133252451113376}
      hip_adduction: {phi_a_st: 0.18477546291132005, dphi_a_st: -0.07240597283549836, phi_roll: 0.04321543863559584, phi_yaw: -0.10767333974498407, phi_add: 0.1796548063590455, dphi_roll: 0.22495122003374635, dphi_yaw: 0.049882908940519916, dphi_add: -0.1461030332725922, bias: 0.16438155420092773}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8523030220724409, inter_leg: 0.9897452385828462, stance_knee: 0.999483619735927, swing_knee: 0.8394726323314243, stance_ankle: 1.0762883150820004, swing_ankle: 1.0154294757475006, hip_adduction: 0.8454188911816602}
    pd_gains:
      upper_body: {kp: 36.932601649566735, kd: 1.018456633598992}
      inter_leg: {kp: 28.1434047502955, kd: 0.2897359444598216}
      stance_knee: {kp: 39.53745506947007, kd: 1.2855374134386885}
      swing_knee: {kp: 2.765714792723606, kd: 0.07648558410784276}
      stance_ankle: {kp: 34.500324439709466, kd: 0.400969780000854}
      swing_ankle: {kp: 6.837546772689654, kd: 0.43644487882153443}
      hip_adduction: {kp: 15.415746569720453, kd: 1.0472514721266262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04337579460585728, phi_a_st: -0.3937873101859941, dphi_b: -0.051902555766883345, dphi_k_st: 0.059367408512902384, dphi_k_sw: 0.02746116703093976, dphi_a_st: 0.07089451013800635, bias: -0.5044186971109571}
      inter_leg: {phi_t_st: 0.05606427926428252, phi_il: 0.05353673000948483, phi_k_st: 0.026096134807262847, phi_k_sw: -0.1361787108183644, phi_a_st: 0.11024324730462369, dphi_il: -0.2845910612460514, bias: 0.5312970510905464}
      stance_knee: {phi_k_st: -0.0830224198926154, dphi_k_st: 0.1663629937788316, bias: 0.09185612909710644}
      swing_knee: {phi_k_sw: 0.16803068161791573, dphi_k_sw: 0.0541903455560198, bias: -0.18450989350394095}
      stance_ankle: {phi_b: -0.08813885974433895, phi_k_st: 0.0007962556204251768, phi_a_st: 0.17331852500998926, phi_a_sw: 0.12735640028543807, dphi_t_st: 0.010793816831735865, dphi_il: -0.016774582221838922, dphi_k_st: -0.08790150741286969, dphi_a_st: 0.01781078916746691, dphi_a_sw: 0.04755496473507291, bias: -0.6037264905706239}
      swing_ankle: {phi_a_sw: 0.0653461773035526, dphi_a_sw: -0.1274781266097122, bias: 0.07642301984040718}
      hip_adduction: {phi_a_st: 0.16824312430061705, dphi_a_st: -0.06383581340956444, phi_roll: 0.03553991510941917, phi_yaw: -0.07885556819390427, phi_add: 0.16162887467230305, dphi_roll: 0.22811462992036824, dphi_yaw: 0.07532649580382554, dphi_add: -0.12776346482249293, bias: 0.16233606313930937}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8848073183272231, inter_leg: 0.9618828326441913, stance_knee: 1.006915755089705, swing_knee: 0.8199841168353432, stance_ankle: 1.0512193873734827, swing_ankle: 1.0173472064948095, hip_adduction: 0.9169547124297784}
    pd_gains:
      upper_body: {kp: 36.92112921109755, kd: 1.1138776938036001}
      inter_leg: {kp: 28.098395265751808, kd: 0.26105320200682347}
      stance_knee: {kp: 39.55888172782017, kd: 1.2701038267707216}
      swing_knee: {kp: 2.797366017845637, kd: 0.0528617851938128}
      stance_ankle: {kp: 34.49924060656097, kd: 0.37635627080627326}
      swing_ankle: {kp: 6.854878499940599, kd: 0.3867282509763581}
      hip_adduction: {kp: 15.4209009669693, kd: 1.028139310162327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05245645419925312, phi_a_st: -0.4389510045565184, dphi_b: -0.03732812680005325, dphi_k_st: 0.06757477897399947, dphi_k_sw: 0.018490859878707747, dphi_a_st: 0.05915074349996403, bias: -0.5115462574333275}
      inter_leg: {phi_t_st: 0.02030802727063094, phi_il: 0.06211824981759107, phi_k_st: 0.019278245316144804, phi_k_sw: -0.13583364716471458, phi_a_st: 0.1185354209908189, dphi_il: -0.25509895421890966, bias: 0.5244326461911343}
      stance_knee: {phi_k_st: -0.06839349413258367, dphi_k_st: 0.15027329197587963, bias: 0.0729268263192159}
      swing_knee: {phi_k_sw: 0.13680073110816385, dphi_k_sw: 0.02689584261605846, bias: -0.17123958118238625}
      stance_ankle: {phi_b: -0.0732132494066032, phi_k_st: 0.0016244608229713789, phi_a_st: 0.14195991219326362, phi_a_sw: 0.1546315019372614, dphi_t_st: 0.029760989361631126, dphi_il: -4.0921393521809075e-05, dphi_k_st: -0.08705631968976793, dphi_a_st: 0.0073334744149993825, dphi_a_sw: 0.02774849283621167, bias: -0.5585373042016547}
      swing_ankle: {phi_a_sw: 0.10270241459374431, dphi_a_sw: -0.16060795813081075, bias: 0.07421866148412598}
      hip_adduction: {phi_a_st: 0.15449044866393224, dphi_a_st: -0.06098802697235634, phi_roll: 0.050354575590891335, phi_yaw: -0.07459012730407472, phi_add: 0.1748219143220636, dphi_roll: 0.23417405140318204, dphi_yaw: 0.04623996477635652, dphi_add: -0.13969402167989176, bias: 0.16766663779504198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8440618667614961, inter_leg: 0.974599603819265, stance_knee: 0.981003763418014, swing_knee: 0.8232611127015318, stance_ankle: 1.0844346981308697, swing_ankle: 1.013702808891769, hip_adduction: 0.8877416328552703}
    pd_gains:
      upper_body: {kp: 36.91215558366921, kd: 1.1491411851991484}
      inter_leg: {kp: 28.102650846349487, kd: 0.27111253545809605}
      stance_knee: {kp: 39.533894291820545, kd: 1.3113430864140756}
      swing_knee: {kp: 2.806909060335709, kd: 0.0790936505075678}
      stance_ankle: {kp: 34.53403538554941, kd: 0.3823239513242474}
      swing_ankle: {kp: 6.8683247791594635, kd: 0.3599291720261181}
      hip_adduction: {kp: 15.399678516063446, kd: 1.0356327239804914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06090791841391753, phi_a_st: -0.41743504132480114, dphi_b: -0.04307116163943916, dphi_k_st: 0.13438656860952197, dphi_k_sw: 0.008576163988839706, dphi_a_st: 0.06752621228081007, bias: -0.5167313814487979}
      inter_leg: {phi_t_st: 0.01569153492802853, phi_il: 0.06343515414205857, phi_k_st: 0.03816010246611683, phi_k_sw: -0.14628242796045085, phi_a_st: 0.12579236185762294, dphi_il: -0.24187252720198674, bias: 0.5226642721903147}
      stance_knee: {phi_k_st: -0.06345350774317071, dphi_k_st: 0.16706200971855428, bias: 0.08015459295761708}
      swing_knee: {phi_k_sw: 0.10042154545920237, dphi_k_sw: 0.0350049781829394, bias: -0.14591724904123535}
      stance_ankle: {phi_b: -0.045287768925412294, phi_k_st: -0.014970564306773192, phi_a_st: 0.15086357754147808, phi_a_sw: 0.1380455785193093, dphi_t_st: -0.013704099559272095, dphi_il: 0.0013345037643271505, dphi_k_st: -0.04217469250138269, dphi_a_st: -0.011516010080726594, dphi_a_sw: 0.012978700561710962, bias: -0.5811415178748439}
      swing_ankle: {phi_a_sw: 0.041906687209817065, dphi_a_sw: -0.13658222220839836, bias: 0.08128420266356087}
      hip_adduction: {phi_a_st: 0.18761804245983205, dphi_a_st: -0.06987345736595162, phi_roll: 0.04627157261905487, phi_yaw: -0.10807352599882362, phi_add: 0.19639200011157779, dphi_roll: 0.2360563074513242, dphi_yaw: 0.058614849732382006, dphi_add: -0.13817761595645608, bias: 0.16845210673846947}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8769802592248297, inter_leg: 0.9387945103367018, stance_knee: 0.9843880916863943, swing_knee: 0.8254453355948798, stance_ankle: 1.097442360995615, swing_ankle: 1.0050903441625423, hip_adduction: 0.8480268161779675}
    pd_gains:
      upper_body: {kp: 36.93336923208779, kd: 1.0589459783270405}
      inter_leg: {kp: 28.09835967442405, kd: 0.27405964967234747}
      stance_knee: {kp: 39.567753888621205, kd: 1.3125196458222481}
      swing_knee: {kp: 2.764345499928732, kd: 0.06415429390520713}
      stance_ankle: {kp: 34.52861484013391, kd: 0.3599956581053719}
      swing_ankle: {kp: 6.872581341696848, kd: 0.36786066895916913}
      hip_adduction: {kp: 15.420856579223225, kd: 1.0452539605500593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04854197782143952, phi_a_st: -0.39195967256247366, dphi_b: -0.028803286817452277, dphi_k_st: 0.09638859300941284, dphi_k_sw: -0.02209113804808138, dphi_a_st: 0.06712051962450587, bias: -0.49943384610576974}
      inter_leg: {phi_t_st: 0.05360799025711958, phi_il: 0.05637240745302981, phi_k_st: 0.022755442821940586, phi_k_sw: -0.1475588707318627, phi_a_st: 0.13639749561851497, dphi_il: -0.2743763055761555, bias: 0.55185554453666}
      stance_knee: {phi_k_st: -0.06331904817773418, dphi_k_st: 0.22056393816594005, bias: 0.08543486457893842}
      swing_knee: {phi_k_sw: 0.14994133084991065, dphi_k_sw: 0.04115011931782786, bias: -0.13795870954323927}
      stance_ankle: {phi_b: -0.07714111068227235, phi_k_st: 0.006931115741398515, phi_a_st: 0.12971021785069592, phi_a_sw: 0.10762429404107159, dphi_t_st: 0.00010024270674861228, dphi_il: -0.011249959680112383, dphi_k_st: -0.07628553772481057, dphi_a_st: 0.014311324308570121, dphi_a_sw: -0.011490807609703644, bias: -0.599818827267787}
      swing_ankle: {phi_a_sw: 0.041858493138475984, dphi_a_sw: -0.1396791796886429, bias: 0.08375649881994891}
      hip_adduction: {phi_a_st: 0.16433819369601282, dphi_a_st: -0.08766085541747813, phi_roll: 0.049788476169367664, phi_yaw: -0.09251427656214052, phi_add: 0.16969677605796996, dphi_roll: 0.23738224767681498, dphi_yaw: 0.07317351810030563, dphi_add: -0.13181509994020937, bias: 0.1920227265111213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8568763918136769, inter_leg: 0.9930115353225243, stance_knee: 1.004730655766142, swing_knee: 0.8434321478399471, stance_ankle: 1.0925634931276844, swing_ankle: 1.0114551681814963, hip_adduction: 0.883433031869178}
    pd_gains:
      upper_body: {kp: 36.912042086965165, kd: 1.1240067902004849}
      inter_leg: {kp: 28.13294308317554, kd: 0.31005177106392806}
      stance_knee: {kp: 39.53917282366289, kd: 1.3210632693242916}
      swing_knee: {kp: 2.7852774396586217, kd: 0.06922508187847794}
      stance_ankle: {kp: 34.522832167018834, kd: 0.41067857063406576}
      swing_ankle: {kp: 6.821286487505615, kd: 0.37898084720695424}
      hip_adduction: {kp: 15.412923731701321, kd: 1.0145235093867546}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0765515790900739, phi_a_st: -0.4168137783652301, dphi_b: -0.04072034324004309, dphi_k_st: 0.14981410508465282, dphi_k_sw: -0.010598115885515678, dphi_a_st: 0.0763787155197431, bias: -0.49515374999979855}
      inter_leg: {phi_t_st: 0.022598365716233835, phi_il: 0.0543317298175462, phi_k_st: 0.027744905497047497, phi_k_sw: -0.17627710087576867, phi_a_st: 0.14526622788939855, dphi_il: -0.29116733461089805, bias: 0.5398060607438686}
      stance_knee: {phi_k_st: -0.07813314936740089, dphi_k_st: 0.2404221136009018, bias: 0.08259401122016517}
      swing_knee: {phi_k_sw: 0.18027291636811812, dphi_k_sw: 0.032039825379435415, bias: -0.1820106039164156}
      stance_ankle: {phi_b: -0.10061662361786593, phi_k_st: -0.0012612029951068575, phi_a_st: 0.18297108341024027, phi_a_sw: 0.13681597328825354, dphi_t_st: 0.02222829832689622, dphi_il: -0.023834530789027433, dphi_k_st: -0.04237705033701646, dphi_a_st: 0.004796599912343054, dphi_a_sw: 0.04622885619588772, bias: -0.5813198235220977}
      swing_ankle: {phi_a_sw: 0.06119197289016842, dphi_a_sw: -0.13666394335595072, bias: 0.09662724838440519}
      hip_adduction: {phi_a_st: 0.19653501075840965, dphi_a_st: -0.07375487852774824, phi_roll: 0.06833228270886721, phi_yaw: -0.11307937265725979, phi_add: 0.1636787135624143, dphi_roll: 0.21490355787445273, dphi_yaw: 0.06037710526370827, dphi_add: -0.14838604267999697, bias: 0.2049065463476056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8639017862385079, inter_leg: 0.9819635442900555, stance_knee: 0.9824213380724369, swing_knee: 0.8331522411365622, stance_ankle: 1.0798354345694798, swing_ankle: 1.0165687854799617, hip_adduction: 0.888534265264368}
    pd_gains:
      upper_body: {kp: 36.91196967243808, kd: 1.0135657079558638}
      inter_leg: {kp: 28.12610116152812, kd: 0.28880830348774855}
      stance_knee: {kp: 39.53043731957128, kd: 1.284564211414625}
      swing_knee: {kp: 2.785789410584234, kd: 0.054610267029900045}
      stance_ankle: {kp: 34.51131166421102, kd: 0.4034712612973361}
      swing_ankle: {kp: 6.835433093237296, kd: 0.4244099959014667}
      hip_adduction: {kp: 15.414108493368884, kd: 1.0410633936743587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07583504667112737, phi_a_st: -0.3950804318406967, dphi_b: -0.04753322084642013, dphi_k_st: 0.09598048948826818, dphi_k_sw: -0.011298426185474369, dphi_a_st: 0.0667814094311309, bias: -0.49853423481150566}
      inter_leg: {phi_t_st: 0.021505282700065312, phi_il: 0.05166921562149661, phi_k_st: 0.012269189046417276, phi_k_sw: -0.17856814704763405, phi_a_st: 0.12898415118521156, dphi_il: -0.24204785839130127, bias: 0.5347482022472858}
      stance_knee: {phi_k_st: -0.09865231994426031, dphi_k_st: 0.229424976525578, bias: 0.08029900942685983}
      swing_knee: {phi_k_sw: 0.18228815389338568, dphi_k_sw: 0.03659155492434981, bias: -0.1831896808412612}
      stance_ankle: {phi_b: -0.10616511315290697, phi_k_st: -0.005565833908649084, phi_a_st: 0.18329680028928894, phi_a_sw: 0.1181883085660127, dphi_t_st: 0.026976142939596298, dphi_il: -0.0197918025128758, dphi_k_st: -0.08062359786496935, dphi_a_st: -0.00026393169084961896, dphi_a_sw: 0.03278093019701834, bias: -0.5791846680152298}
      swing_ankle: {phi_a_sw: 0.06094087942503507, dphi_a_sw: -0.13100602302324305, bias: 0.09175500903745062}
      hip_adduction: {phi_a_st: 0.1693822491125707, dphi_a_st: -0.0769583292230691, phi_roll: 0.06457316571131838, phi_yaw: -0.0986380541190274, phi_add: 0.18425415985942978, dphi_roll: 0.22065659146802621, dphi_yaw: 0.05544065909049317, dphi_add: -0.14982490009608251, bias: 0.20112431967840352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8406563689249827, inter_leg: 0.9519094057576146, stance_knee: 1.0117993385580442, swing_knee: 0.8009831011744644, stance_ankle: 1.0923102031656788, swing_ankle: 1.0743350516463095, hip_adduction: 0.8794902171881485}
    pd_gains:
      upper_body: {kp: 36.90991830436444, kd: 1.0357714385689258}
      inter_leg: {kp: 28.10804829267815, kd: 0.27584393758238607}
      stance_knee: {kp: 39.528799948716504, kd: 1.3218934553468311}
      swing_knee: {kp: 2.825299104410082, kd: 0.07320196495341662}
      stance_ankle: {kp: 34.547661562755536, kd: 0.3947318364496436}
      swing_ankle: {kp: 6.864766541845557, kd: 0.3718988128440569}
      hip_adduction: {kp: 15.432589088701771, kd: 1.0292999764579636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051136921721777764, phi_a_st: -0.43055459521739753, dphi_b: -0.033018672390035114, dphi_k_st: 0.056385257458790604, dphi_k_sw: 0.009995837620636433, dphi_a_st: 0.08782796828702877, bias: -0.508194185135492}
      inter_leg: {phi_t_st: 0.031850939753003044, phi_il: 0.06633370901626465, phi_k_st: 0.044000734298125455, phi_k_sw: -0.15167113794710405, phi_a_st: 0.15365906861723758, dphi_il: -0.24013710027353227, bias: 0.5294785723229067}
      stance_knee: {phi_k_st: -0.11296246017669928, dphi_k_st: 0.22870965299405024, bias: 0.08692275711472877}
      swing_knee: {phi_k_sw: 0.10960200860498867, dphi_k_sw: 0.027042128055934034, bias: -0.17634346185379077}
      stance_ankle: {phi_b: -0.0635560899393532, phi_k_st: -0.017131376377127937, phi_a_st: 0.15036462528802036, phi_a_sw: 0.12968996697161123, dphi_t_st: -0.011715515908562204, dphi_il: -0.02279575555158005, dphi_k_st: -0.05637410428651923, dphi_a_st: -0.002208459791105396, dphi_a_sw: 0.02396027635326458, bias: -0.5673511748457577}
      swing_ankle: {phi_a_sw: 0.043913797341390295, dphi_a_sw: -0.11682479881808178, bias: 0.07758699870613027}
      hip_adduction: {phi_a_st: 0.1485766967205682, dphi_a_st: -0.06994468123840167, phi_roll: 0.0671797847763613, phi_yaw: -0.1097064345210614, phi_add: 0.20047951015423962, dphi_roll: 0.21879247955148254, dphi_yaw: 0.06053597125320096, dphi_add: -0.1330354036525773, bias: 0.1565459565265248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9064828574521288, inter_leg: 0.9621209569014842, stance_knee: 0.9888735985420654, swing_knee: 0.8174819621672184, stance_ankle: 1.0883240770741824, swing_ankle: 1.018808068333213, hip_adduction: 0.8762865341068946}
    pd_gains:
      upper_body: {kp: 36.91387941782883, kd: 1.1353008006284133}
      inter_leg: {kp: 28.10653567080089, kd: 0.2866199636197271}
      stance_knee: {kp: 39.55495809195486, kd: 1.2708915806048038}
      swing_knee: {kp: 2.813066683854559, kd: 0.056521867504446356}
      stance_ankle: {kp: 34.48558982921898, kd: 0.380125419588604}
      swing_ankle: {kp: 6.856070264457176, kd: 0.38678542361868273}
      hip_adduction: {kp: 15.407420270936488, kd: 1.0206280200139315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05024534800184758, phi_a_st: -0.4242309796689057, dphi_b: -0.039494838632674716, dphi_k_st: 0.051773741165013897, dphi_k_sw: -0.005572688683097699, dphi_a_st: 0.07217804196508769, bias: -0.504488678812395}
      inter_leg: {phi_t_st: 0.028651259289794225, phi_il: 0.055447222171863354, phi_k_st: 0.020413574851450903, phi_k_sw: -0.1349519960412366, phi_a_st: 0.13113035959073258, dphi_il: -0.2620505275017447, bias: 0.5349780126944021}
      stance_knee: {phi_k_st: -0.1015614831646914, dphi_k_st: 0.22840725479706425, bias: 0.08337544676104623}
      swing_knee: {phi_k_sw: 0.14523954467068628, dphi_k_sw: 0.05501178730752511, bias: -0.17687018326661078}
      stance_ankle: {phi_b: -0.05729403051283299, phi_k_st: -0.00015728942259275866, phi_a_st: 0.13518884941722356, phi_a_sw: 0.13290488480765938, dphi_t_st: -0.00795217000829173, dphi_il: 0.011365120811634283, dphi_k_st: -0.11639590347490654, dphi_a_st: 0.008455589804832499, dphi_a_sw: 0.03129694099786998, bias: -0.5766175582149305}
      swing_ankle: {phi_a_sw: 0.037716085292321226, dphi_a_sw: -0.1294423107468207, bias: 0.08903621395260805}
      hip_adduction: {phi_a_st: 0.17336114220500157, dphi_a_st: -0.05186664029794843, phi_roll: 0.0627973631666469, phi_yaw: -0.08994071531923097, phi_add: 0.15895554098212625, dphi_roll: 0.22034687983665097, dphi_yaw: 0.0358927554514806, dphi_add: -0.13758130538172433, bias: 0.16948232104337047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8832908804399657, inter_leg: 0.9725474813136143, stance_knee: 0.9875159628417176, swing_knee: 0.8401446380683905, stance_ankle: 1.091902465189276, swing_ankle: 1.0241958762641254, hip_adduction: 0.8318015821540224}
    pd_gains:
      upper_body: {kp: 36.91162494262465, kd: 1.0528795644203364}
      inter_leg: {kp: 28.111759968314203, kd: 0.29015400384427636}
      stance_knee: {kp: 39.53272662627697, kd: 1.3121044012165501}
      swing_knee: {kp: 2.789905398116473, kd: 0.060327054168056865}
      stance_ankle: {kp: 34.50479324792705, kd: 0.3837354921912272}
      swing_ankle: {kp: 6.856716183094619, kd: 0.361876647020963}
      hip_adduction: {kp: 15.417236060314307, kd: 1.027763789223172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053570590126995284, phi_a_st: -0.42211432611816935, dphi_b: -0.042442871910298476, dphi_k_st: 0.061882784886092654, dphi_k_sw: 6.855012731718404e-06, dphi_a_st: 0.08036038693538253, bias: -0.5133803895454335}
      inter_leg: {phi_t_st: 0.033963140911341186, phi_il: 0.06095118991516484, phi_k_st: 0.03913454698384547, phi_k_sw: -0.13935086780832778, phi_a_st: 0.14215855078451578, dphi_il: -0.24737345074639827, bias: 0.5369502496242267}
      stance_knee: {phi_k_st: -0.06453464515727185, dphi_k_st: 0.22088611251043816, bias: 0.05934251587002284}
      swing_knee: {phi_k_sw: 0.10245607766293292, dphi_k_sw: 0.055194550648269156, bias: -0.172570670865578}
      stance_ankle: {phi_b: -0.06991091256873849, phi_k_st: -0.016349393939374707, phi_a_st: 0.15306429210727548, phi_a_sw: 0.10165251421200479, dphi_t_st: -0.010621688689812742, dphi_il: -0.006145569630636811, dphi_k_st: -0.04922125742515531, dphi_a_st: -0.003289138535615334, dphi_a_sw: 0.013782629632443495, bias: -0.5754293160906452}
      swing_ankle: {phi_a_sw: 0.04746378993968397, dphi_a_sw: -0.13356640183292623, bias: 0.06893628954427275}
      hip_adduction: {phi_a_st: 0.17528398327489458, dphi_a_st: -0.07417483321377868, phi_roll: 0.05010829197741714, phi_yaw: -0.10829297886996603, phi_add: 0.19372971667120167, dphi_roll: 0.2349514535322386, dphi_yaw: 0.05622121498675088, dphi_add: -0.12836018809400143, bias: 0.16184638721536984}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8842675201320258, inter_leg: 0.9570217603037959, stance_knee: 0.9994777718505183, swing_knee: 0.830846128003567, stance_ankle: 1.0883787094557396, swing_ankle: 1.0684218542405817, hip_adduction: 0.9180300585675488}
    pd_gains:
      upper_body: {kp: 36.93020684842795, kd: 1.1158281525845541}
      inter_leg: {kp: 28.12183326240702, kd: 0.2700184229875143}
      stance_knee: {kp: 39.55397663826784, kd: 1.2729254950137798}
      swing_knee: {kp: 2.7628792021316544, kd: 0.06244661408374102}
      stance_ankle: {kp: 34.495537215050646, kd: 0.3789016087951097}
      swing_ankle: {kp: 6.8782225648739015, kd: 0.3764132722091468}
      hip_adduction: {kp: 15.438957020736382, kd: 1.0272510718885817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04983340225571544, phi_a_st: -0.4291982986947782, dphi_b: -0.04535617738232788, dphi_k_st: 0.08381261609024909, dphi_k_sw: 0.0075210270373808055, dphi_a_st: 0.08040775164935336, bias: -0.5075726932779849}
      inter_leg: {phi_t_st: 0.03525081695245008, phi_il: 0.06352043817440048, phi_k_st: 0.03427532986900938, phi_k_sw: -0.16510823737486097, phi_a_st: 0.14898074489545945, dphi_il: -0.253319235983709, bias: 0.5344285036551149}
      stance_knee: {phi_k_st: -0.0677484625799776, dphi_k_st: 0.22499736923794117, bias: 0.09141394960643605}
      swing_knee: {phi_k_sw: 0.16668865094532265, dphi_k_sw: 0.028944364126360693, bias: -0.14917105939754968}
      stance_ankle: {phi_b: -0.07755266326933219, phi_k_st: 0.0014497563183354933, phi_a_st: 0.12986773962049458, phi_a_sw: 0.1474652189403563, dphi_t_st: 0.003626435090952418, dphi_il: -0.011641106902158126, dphi_k_st: -0.04437897110458476, dphi_a_st: 0.004453882933821509, dphi_a_sw: 0.034226895968962695, bias: -0.5897484129243725}
      swing_ankle: {phi_a_sw: 0.0424622857906061, dphi_a_sw: -0.12206451596452288, bias: 0.0696232997797935}
      hip_adduction: {phi_a_st: 0.15822129875571417, dphi_a_st: -0.06768859493814226, phi_roll: 0.048312296218778826, phi_yaw: -0.10006904146309324, phi_add: 0.16371744361079926, dphi_roll: 0.22762811272698177, dphi_yaw: 0.052868508399924616, dphi_add: -0.136881131377819, bias: 0.1643877831316415}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.859940984348895, inter_leg: 0.9796688496239208, stance_knee: 1.005199913639, swing_knee: 0.8251015676156349, stance_ankle: 1.08471621763339, swing_ankle: 1.0068270641562436, hip_adduction: 0.8798400776003689}
    pd_gains:
      upper_body: {kp: 36.91296004062915, kd: 1.12285362228644}
      inter_leg: {kp: 28.131411980532256, kd: 0.30833823321935666}
      stance_knee: {kp: 39.524641330927544, kd: 1.3146241342687779}
      swing_knee: {kp: 2.778574424593637, kd: 0.06506792894866757}
      stance_ankle: {kp: 34.51312044956187, kd: 0.4045785541277811}
      swing_ankle: {kp: 6.81333588245119, kd: 0.3791889652925835}
      hip_adduction: {kp: 15.414624527018354, kd: 1.0224187103310711}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08141764650982257, phi_a_st: -0.41913208739303454, dphi_b: -0.04637626460762184, dphi_k_st: 0.1392415351880166, dphi_k_sw: -0.010230491527899692, dphi_a_st: 0.08063025704838683, bias: -0.4956294398489457}
      inter_leg: {phi_t_st: 0.024153930509933877, phi_il: 0.05444528394570236, phi_k_st: 0.027349767120474405, phi_k_sw: -0.1736141153217916, phi_a_st: 0.14531392112340408, dphi_il: -0.29102840067002295, bias: 0.5389521022506426}
      stance_knee: {phi_k_st: -0.08779341810218269, dphi_k_st: 0.23038674354817082, bias: 0.07891637453954262}
      swing_knee: {phi_k_sw: 0.18487112987391835, dphi_k_sw: 0.0368882485339446, bias: -0.18058579455808538}
      stance_ankle: {phi_b: -0.11062753674484116, phi_k_st: -0.011364513671554265, phi_a_st: 0.19003401178275042, phi_a_sw: 0.12981499978347338, dphi_t_st: 0.02607008335965427, dphi_il: -0.018513087219310113, dphi_k_st: -0.04932070615597307, dphi_a_st: 0.017243607097150854, dphi_a_sw: 0.02758108378933968, bias: -0.5819381747591867}
      swing_ankle: {phi_a_sw: 0.07727956296407561, dphi_a_sw: -0.13242976520618582, bias: 0.08647095724532496}
      hip_adduction: {phi_a_st: 0.19187471749157428, dphi_a_st: -0.07993538093924943, phi_roll: 0.06876793089249082, phi_yaw: -0.1199497176548133, phi_add: 0.16360020916210696, dphi_roll: 0.20521331487002895, dphi_yaw: 0.05278147396506819, dphi_add: -0.1550158131194751, bias: 0.19899520739882545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8506623430696308, inter_leg: 0.955305116391024, stance_knee: 0.9992925057443227, swing_knee: 0.8207350607784094, stance_ankle: 1.0879448982729447, swing_ankle: 1.0185147122388543, hip_adduction: 0.8879552097073178}
    pd_gains:
      upper_body: {kp: 36.9298932246829, kd: 1.060108329212895}
      inter_leg: {kp: 28.091419450678607, kd: 0.27732220786017414}
      stance_knee: {kp: 39.55163134761165, kd: 1.313012999479245}
      swing_knee: {kp: 2.805835781810789, kd: 0.053741166121177186}
      stance_ankle: {kp: 34.50024540353441, kd: 0.3934445861051371}
      swing_ankle: {kp: 6.849254121101953, kd: 0.3564062644991525}
      hip_adduction: {kp: 15.414737576205239, kd: 1.015290225211682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.066278185869405, phi_a_st: -0.43805361214801447, dphi_b: -0.038605396224791956, dphi_k_st: 0.13583069149363103, dphi_k_sw: -0.0006784356863572863, dphi_a_st: 0.08901597446923368, bias: -0.48850929511707386}
      inter_leg: {phi_t_st: 0.02705348297782801, phi_il: 0.046965902733647556, phi_k_st: 0.02188644608712328, phi_k_sw: -0.15847265171409883, phi_a_st: 0.13200596676544765, dphi_il: -0.2704953526157243, bias: 0.5341000723243395}
      stance_knee: {phi_k_st: -0.07859870133062867, dphi_k_st: 0.2307442481996497, bias: 0.05354139967620024}
      swing_knee: {phi_k_sw: 0.1502367602436802, dphi_k_sw: 0.02732799753180901, bias: -0.1422926665846571}
      stance_ankle: {phi_b: -0.06154252328691959, phi_k_st: -0.004910840232178287, phi_a_st: 0.14624099088338877, phi_a_sw: 0.14099170922288431, dphi_t_st: -0.01061740467573085, dphi_il: -0.0162030123165444, dphi_k_st: -0.07477619185095377, dphi_a_st: -0.003286868869732465, dphi_a_sw: 0.0066804734052683095, bias: -0.5659505221508617}
      swing_ankle: {phi_a_sw: 0.04116848845501683, dphi_a_sw: -0.13235882199738186, bias: 0.08785835178586725}
      hip_adduction: {phi_a_st: 0.17769970893494824, dphi_a_st: -0.07845176805027358, phi_roll: 0.03671424849002013, phi_yaw: -0.08425932840272667, phi_add: 0.17229273981482243, dphi_roll: 0.23611791184726638, dphi_yaw: 0.06174970228973549, dphi_add: -0.13125616354149527, bias: 0.17918021381405932}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8992213041279249, inter_leg: 0.9639176636945176, stance_knee: 0.9977104842805622, swing_knee: 0.8210482732204795, stance_ankle: 1.1146761158538048, swing_ankle: 1.0089110062025295, hip_adduction: 0.8897268852706925}
    pd_gains:
      upper_body: {kp: 36.90676783245399, kd: 1.1335650296297852}
      inter_leg: {kp: 28.10640382251034, kd: 0.25544933646350404}
      stance_knee: {kp: 39.5669501724232, kd: 1.2738255334131356}
      swing_knee: {kp: 2.7999130151773253, kd: 0.0727508907521092}
      stance_ankle: {kp: 34.48774877131913, kd: 0.37339914309574923}
      swing_ankle: {kp: 6.849931756463715, kd: 0.39456126147631465}
      hip_adduction: {kp: 15.414392489317162, kd: 1.039385127685874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060284102317436736, phi_a_st: -0.41388735122341813, dphi_b: -0.04119385416088899, dphi_k_st: 0.05614383851099089, dphi_k_sw: 0.013756169754852117, dphi_a_st: 0.07243235998979242, bias: -0.5093776570270946}
      inter_leg: {phi_t_st: 0.015569596942302935, phi_il: 0.03775066678847683, phi_k_st: 0.030240389306904144, phi_k_sw: -0.17543913435018235, phi_a_st: 0.12555277116421426, dphi_il: -0.2523020856475259, bias: 0.5485904185480843}
      stance_knee: {phi_k_st: -0.10055592309708526, dphi_k_st: 0.22739922430943646, bias: 0.07877182680955609}
      swing_knee: {phi_k_sw: 0.12154866276523218, dphi_k_sw: 0.055011544171259585, bias: -0.17621912873643147}
      stance_ankle: {phi_b: -0.0590837396782612, phi_k_st: -0.002390003905451251, phi_a_st: 0.14150724859253705, phi_a_sw: 0.13931599408401388, dphi_t_st: 0.00832134454602414, dphi_il: -0.018605491527701454, dphi_k_st: -0.12712745012420984, dphi_a_st: 0.018129059467196028, dphi_a_sw: 0.025225592530163377, bias: -0.5941999425600222}
      swing_ankle: {phi_a_sw: 0.04094632400410266, dphi_a_sw: -0.12116890855923425, bias: 0.09465806724568351}
      hip_adduction: {phi_a_st: 0.1907229636103411, dphi_a_st: -0.05461288918013446, phi_roll: 0.06577787655032931, phi_yaw: -0.08480011442350104, phi_add: 0.18311412724112477, dphi_roll: 0.23393949653080245, dphi_yaw: 0.05118505314963882, dphi_add: -0.13851691967216273, bias: 0.1518359481090858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8564263725413803, inter_leg: 0.958344105394939, stance_knee: 0.9997737498337486, swing_knee: 0.8108689427406693, stance_ankle: 1.0889545086530308, swing_ankle: 1.0062174630442748, hip_adduction: 0.8916484693462209}
    pd_gains:
      upper_body: {kp: 36.929172033227964, kd: 1.0175039353220106}
      inter_leg: {kp: 28.103015382763633, kd: 0.32644782740383016}
      stance_knee: {kp: 39.54927351165647, kd: 1.2723446942363652}
      swing_knee: {kp: 2.7949914561275775, kd: 0.06067548816514542}
      stance_ankle: {kp: 34.54183927620873, kd: 0.3790614724700751}
      swing_ankle: {kp: 6.863264860816618, kd: 0.3675629085922406}
      hip_adduction: {kp: 15.433648370449482, kd: 1.0209016638333224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0667090316669198, phi_a_st: -0.4221150846799206, dphi_b: -0.03167395371706757, dphi_k_st: 0.13913309823294615, dphi_k_sw: 0.0038921686488946872, dphi_a_st: 0.08483465363651116, bias: -0.4927231704853467}
      inter_leg: {phi_t_st: 0.02779894464557036, phi_il: 0.05536395906132172, phi_k_st: 0.021237230008788063, phi_k_sw: -0.1552068197764444, phi_a_st: 0.13213380848869316, dphi_il: -0.2511251306662623, bias: 0.534709369845109}
      stance_knee: {phi_k_st: -0.10453380527802754, dphi_k_st: 0.2334416238219319, bias: 0.04732736170831969}
      swing_knee: {phi_k_sw: 0.16784749496484702, dphi_k_sw: 0.01779251785136621, bias: -0.14882158808764157}
      stance_ankle: {phi_b: -0.06511647601288967, phi_k_st: 0.01525855226986805, phi_a_st: 0.13747127030477002, phi_a_sw: 0.11559667748255102, dphi_t_st: -0.0023202577051043187, dphi_il: -0.018385425009896747, dphi_k_st: -0.1330857393283248, dphi_a_st: 0.0013371890085704355, dphi_a_sw: 0.007885150058704656, bias: -0.5715923374474433}
      swing_ankle: {phi_a_sw: 0.045936697282841346, dphi_a_sw: -0.11194192769505872, bias: 0.08643821873241417}
      hip_adduction: {phi_a_st: 0.1715081681483689, dphi_a_st: -0.07421473085831225, phi_roll: 0.0432287145863607, phi_yaw: -0.09349843554201329, phi_add: 0.18392959583079774, dphi_roll: 0.22415138221753284, dphi_yaw: 0.07438421944098961, dphi_add: -0.14230229054981589, bias: 0.19884126471496222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8649164793566634, inter_leg: 0.9787356086050978, stance_knee: 0.986369899509396, swing_knee: 0.8287006975224634, stance_ankle: 1.0942923747480067, swing_ankle: 1.0174687226782642, hip_adduction: 0.8881663832328084}
    pd_gains:
      upper_body: {kp: 36.90352209643027, kd: 1.1188893759148115}
      inter_leg: {kp: 28.106230249056065, kd: 0.2960024294004221}
      stance_knee: {kp: 39.582269644628504, kd: 1.2844769759633765}
      swing_knee: {kp: 2.8106895751015375, kd: 0.08208457524170786}
      stance_ankle: {kp: 34.527988174539374, kd: 0.39596161044660805}
      swing_ankle: {kp: 6.834314927254269, kd: 0.36597217306428365}
      hip_adduction: {kp: 15.4149002660589, kd: 1.025040124181973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05462277807454624, phi_a_st: -0.43199384639322924, dphi_b: -0.051748680211051556, dphi_k_st: 0.07438767010454068, dphi_k_sw: -0.00967687896771675, dphi_a_st: 0.07674767561651172, bias: -0.5035806090867319}
      inter_leg: {phi_t_st: 0.033229002620203604, phi_il: 0.030696002257619804, phi_k_st: 0.03640801905553015, phi_k_sw: -0.17325450319402227, phi_a_st: 0.1412006631862182, dphi_il: -0.27420588987430583, bias: 0.5387931500628057}
      stance_knee: {phi_k_st: -0.0887568543016989, dphi_k_st: 0.24069012497390826, bias: 0.08542727184925368}
      swing_knee: {phi_k_sw: 0.18249867027024244, dphi_k_sw: 0.028719945684158702, bias: -0.18005530552948942}
      stance_ankle: {phi_b: -0.061360001998256725, phi_k_st: -0.0051022700509298835, phi_a_st: 0.18782736567188998, phi_a_sw: 0.11454799300226347, dphi_t_st: 0.027832114294578065, dphi_il: -0.010251736204242533, dphi_k_st: -0.05107693229477319, dphi_a_st: -0.001807410475070784, dphi_a_sw: 0.02842251460599102, bias: -0.5837269836596884}
      swing_ankle: {phi_a_sw: 0.06987217712583457, dphi_a_sw: -0.13554935198777418, bias: 0.08808308834410927}
      hip_adduction: {phi_a_st: 0.17982596719285726, dphi_a_st: -0.08126832003643959, phi_roll: 0.04591853313425408, phi_yaw: -0.11458280726929874, phi_add: 0.17429494185232916, dphi_roll: 0.21226909571722313, dphi_yaw: 0.05353211970207456, dphi_add: -0.14732652372246263, bias: 0.1786857606082615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8797235237234403, inter_leg: 0.9604687224244653, stance_knee: 0.990320177300537, swing_knee: 0.8221757184160758, stance_ankle: 1.0830162048154104, swing_ankle: 1.0222340608062537, hip_adduction: 0.8900846195973565}
    pd_gains:
      upper_body: {kp: 36.89944328609385, kd: 1.0114151324138745}
      inter_leg: {kp: 28.112778441666855, kd: 0.2995563369816032}
      stance_knee: {kp: 39.52515552115805, kd: 1.2755118251371989}
      swing_knee: {kp: 2.754440257311648, kd: 0.07107839597777818}
      stance_ankle: {kp: 34.48399251685458, kd: 0.37875986859126926}
      swing_ankle: {kp: 6.869561080023451, kd: 0.35775462009168435}
      hip_adduction: {kp: 15.405594582225367, kd: 1.0468099104840782}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06037358118998946, phi_a_st: -0.3957049484748125, dphi_b: -0.027816781659355885, dphi_k_st: 0.09955118099899675, dphi_k_sw: 0.006530640166923041, dphi_a_st: 0.07064293299929592, bias: -0.5149333003815899}
      inter_leg: {phi_t_st: 0.019911680621319913, phi_il: 0.04917407573530535, phi_k_st: 0.022974627065512596, phi_k_sw: -0.15608304772109619, phi_a_st: 0.1347595035176082, dphi_il: -0.25993733205439323, bias: 0.5257752826522616}
      stance_knee: {phi_k_st: -0.09692202461929116, dphi_k_st: 0.22467724939527303, bias: 0.06836065381781498}
      swing_knee: {phi_k_sw: 0.17632740475948017, dphi_k_sw: 0.03861996738217969, bias: -0.1835460180182215}
      stance_ankle: {phi_b: -0.08203129184848318, phi_k_st: -0.029585248483789694, phi_a_st: 0.1396212164179645, phi_a_sw: 0.14053184692189605, dphi_t_st: 0.004205219771232594, dphi_il: -0.0026561816206372006, dphi_k_st: -0.1219012440934409, dphi_a_st: -0.002632922423435276, dphi_a_sw: 0.02867612411079372, bias: -0.5698729864283529}
      swing_ankle: {phi_a_sw: 0.058933224980055404, dphi_a_sw: -0.13007950284466713, bias: 0.06355153630077037}
      hip_adduction: {phi_a_st: 0.1673973560043763, dphi_a_st: -0.07710106078233787, phi_roll: 0.044804937798536365, phi_yaw: -0.0994351408277558, phi_add: 0.20305626786897685, dphi_roll: 0.2254132193258854, dphi_yaw: 0.061554607325715445, dphi_add: -0.13989452750043266, bias: 0.16579715900844655}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8663493124742845, inter_leg: 0.9575346389577878, stance_knee: 0.9883602801055273, swing_knee: 0.8089627584542517, stance_ankle: 1.0881483225394255, swing_ankle: 1.019890756724824, hip_adduction: 0.8777589535990622}
    pd_gains:
      upper_body: {kp: 36.934231986264635, kd: 1.0182038408217557}
      inter_leg: {kp: 28.110600935929416, kd: 0.2901539230228987}
      stance_knee: {kp: 39.57304730014295, kd: 1.2741696536838143}
      swing_knee: {kp: 2.8143921581124904, kd: 0.08040094062601463}
      stance_ankle: {kp: 34.49567473984284, kd: 0.3872187854404416}
      swing_ankle: {kp: 6.860885598415334, kd: 0.36055382582508627}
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
      upper_body: {phi_b: 0.05731703476127693, phi_a_st: -0.4186120427473975, dphi_b: -0.03152693117287259, dphi_k_st: 0.0742507307426718, dphi_k_sw: -0.001563407726303809, dphi_a_st: 0.08050103555767815, bias: -0.5135109108872128}
      inter_leg: {phi_t_st: 0.03289679054035585, phi_il: 0.03126290461049312, phi_k_st: 0.04927576057807823, phi_k_sw: -0.14908981758684736, phi_a_st: 0.1421923594234465, dphi_il: -0.2622214963064309, bias: 0.5260519094796018}
      stance_knee: {phi_k_st: -0.09699809308048653, dphi_k_st: 0.2247510034879217, bias: 0.07294510020552887}
      swing_knee: {phi_k_sw: 0.15301391574550707, dphi_k_sw: 0.03471577292459461, bias: -0.15361042501081887}
      stance_ankle: {phi_b: -0.06275128176186624, phi_k_st: -0.003671353596302384, phi_a_st: 0.1511376803717066, phi_a_sw: 0.15307171192889152, dphi_t_st: -0.008739326246232538, dphi_il: -0.004285575840785536, dphi_k_st: -0.12630900434233733, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.021224313719183707, bias: -0.5704068801701228}
      swing_ankle: {phi_a_sw: 0.04127112691767628, dphi_a_sw: -0.139136186301256, bias: 0.08810550865781247}
      hip_adduction: {phi_a_st: 0.17310344589294982, dphi_a_st: -0.07132638101257842, phi_roll: 0.04611950905121183, phi_yaw: -0.1084084858768124, phi_add: 0.18768100151619352, dphi_roll: 0.23310152092511627, dphi_yaw: 0.048472239329501184, dphi_add: -0.12121005072309812, bias: 0.17182366604776872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9066230030266701, inter_leg: 0.959931438576562, stance_knee: 0.9975515518512655, swing_knee: 0.8159970883183174, stance_ankle: 1.085772677477717, swing_ankle: 1.013921254199805, hip_adduction: 0.8389134049585069}
    pd_gains:
      upper_body: {kp: 36.90752577989776, kd: 1.0641888289636976}
      inter_leg: {kp: 28.104000354655255, kd: 0.2795764367513831}
      stance_knee: {kp: 39.550661471633845, kd: 1.3090400091342536}
      swing_knee: {kp: 2.768434619515804, kd: 0.05981906297187812}
      stance_ankle: {kp: 34.48454080355382, kd: 0.3746471574056354}
      swing_ankle: {kp: 6.87160760447092, kd: 0.3508972623310195}
      hip_adduction: {kp: 15.41039547751087, kd: 1.0322791259230863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0529591963959077, phi_a_st: -0.4186120427473975, dphi_b: -0.03748938154205409, dphi_k_st: 0.05231554484089256, dphi_k_sw: 0.0069829379309037775, dphi_a_st: 0.08086626629477318, bias: -0.49998217059705297}
      inter_leg: {phi_t_st: 0.024299124547930526, phi_il: 0.06675649127549871, phi_k_st: 0.027156549823476976, phi_k_sw: -0.1519021690572529, phi_a_st: 0.14425761544247023, dphi_il: -0.2564198981053577, bias: 0.5307924720339572}
      stance_knee: {phi_k_st: -0.07266265823877743, dphi_k_st: 0.22426793394146016, bias: 0.07946146641471258}
      swing_knee: {phi_k_sw: 0.1721056626293841, dphi_k_sw: 0.037436276183687334, bias: -0.15318234221973784}
      stance_ankle: {phi_b: -0.09980614954038661, phi_k_st: -0.0011536204322016477, phi_a_st: 0.13637922255409116, phi_a_sw: 0.1520699349940857, dphi_t_st: 0.0016230330574676021, dphi_il: 0.005282333741824174, dphi_k_st: -0.061068468048452305, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.012754647324529165, bias: -0.6091094726201561}
      swing_ankle: {phi_a_sw: 0.03052487183180694, dphi_a_sw: -0.1357180402070249, bias: 0.09367567723592826}
      hip_adduction: {phi_a_st: 0.1609049181578777, dphi_a_st: -0.07626631624117436, phi_roll: 0.04321543863559584, phi_yaw: -0.10638061334149276, phi_add: 0.16686467723441775, dphi_roll: 0.22495122003374635, dphi_yaw: 0.0712790221468503, dphi_add: -0.13422802504154624, bias: 0.21354788777581796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8891131949843507, inter_leg: 0.9700074852327577, stance_knee: 0.9883602801055273, swing_knee: 0.8089627584542517, stance_ankle: 1.0514099598397326, swing_ankle: 1.019890756724824, hip_adduction: 0.8777589535990622}
    pd_gains:
      upper_body: {kp: 36.908015131401676, kd: 1.0528276632847435}
      inter_leg: {kp: 28.110600935929416, kd: 0.2891994073636212}
      stance_knee: {kp: 39.57304730014295, kd: 1.27257774839937}
      swing_knee: {kp: 2.8143921581124904, kd: 0.06669398648408527}
      stance_ankle: {kp: 34.48482458050911, kd: 0.3817558584314614}
      swing_ankle: {kp: 6.860885598415334, kd: 0.36055382582508627}
      hip_adduction: {kp: 15.409059296194213, kd: 1.0211259952094154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06126688245485947, phi_a_st: -0.39978216389961146, dphi_b: -0.03748938154205409, dphi_k_st: 0.09309783574016729, dphi_k_sw: 0.025830557393093354, dphi_a_st: 0.08103672103109077, bias: -0.5135109108872128}
      inter_leg: {phi_t_st: 0.03053952430009264, phi_il: 0.06287969246582646, phi_k_st: 0.02618806496359899, phi_k_sw: -0.13940360038421487, phi_a_st: 0.12250956582016155, dphi_il: -0.2576132666038767, bias: 0.5307924720339572}
      stance_knee: {phi_k_st: -0.05365307614643097, dphi_k_st: 0.22426793394146016, bias: 0.07790274998816428}
      swing_knee: {phi_k_sw: 0.14188214946824718, dphi_k_sw: 0.04153921344846521, bias: -0.17992524904142537}
      stance_ankle: {phi_b: -0.04408609329776561, phi_k_st: -0.0022518165370336305, phi_a_st: 0.13637922255409116, phi_a_sw: 0.15307171192889152, dphi_t_st: 0.027669490772518672, dphi_il: 0.005282333741824174, dphi_k_st: -0.12630900434233733, dphi_a_st: 0.010409275349076184, dphi_a_sw: 0.021224313719183707, bias: -0.5704068801701228}
      swing_ankle: {phi_a_sw: 0.03729964864081826, dphi_a_sw: -0.15108959706021133, bias: 0.08582448275889895}
      hip_adduction: {phi_a_st: 0.17177694426172033, dphi_a_st: -0.07028070063586463, phi_roll: 0.04931045347650974, phi_yaw: -0.1084084858768124, phi_add: 0.17595792686591022, dphi_roll: 0.22519649241854056, dphi_yaw: 0.048472239329501184, dphi_add: -0.1461030332725922, bias: 0.16916155901764618}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9096012182806424, inter_leg: 0.9657363926447141, stance_knee: 0.9904554393796805, swing_knee: 0.8285674346590506, stance_ankle: 1.0897444573410888, swing_ankle: 1.01612752082527, hip_adduction: 0.8892004255532799}
    pd_gains:
      upper_body: {kp: 36.90042421771401, kd: 1.1112137670275624}
      inter_leg: {kp: 28.105224353441795, kd: 0.2728152243001565}
      stance_knee: {kp: 39.527401030017984, kd: 1.29763928082538}
      swing_knee: {kp: 2.809888012528841, kd: 0.07615386068952222}
      stance_ankle: {kp: 34.48563987536673, kd: 0.38210000650708376}
      swing_ankle: {kp: 6.8611296021029196, kd: 0.43765379777808155}
      hip_adduction: {kp: 15.398469706606656, kd: 1.035158546993043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05885763409534712, phi_a_st: -0.44850610202117236, dphi_b: -0.030579888054936694, dphi_k_st: 0.0954066369130362, dphi_k_sw: 0.008830906975835719, dphi_a_st: 0.08119380599646239, bias: -0.5204620652122453}
      inter_leg: {phi_t_st: 0.045516485774664904, phi_il: 0.07005187072478157, phi_k_st: 0.030029666869743375, phi_k_sw: -0.1280007784616147, phi_a_st: 0.13438551538428925, dphi_il: -0.23890839838994168, bias: 0.5514810589433714}
      stance_knee: {phi_k_st: -0.0822115387983271, dphi_k_st: 0.21164028272295368, bias: 0.06445968663085211}
      swing_knee: {phi_k_sw: 0.1781068273630455, dphi_k_sw: 0.04661614269322867, bias: -0.1760310284717656}
      stance_ankle: {phi_b: -0.054630065154771916, phi_k_st: -0.024577010505292336, phi_a_st: 0.14683757588928434, phi_a_sw: 0.13152376458071913, dphi_t_st: 0.000465243395703167, dphi_il: -0.017270954265828073, dphi_k_st: -0.0815351095792948, dphi_a_st: -0.01994566861486935, dphi_a_sw: 0.01038126182009236, bias: -0.5629213802547884}
      swing_ankle: {phi_a_sw: 0.022923133447837085, dphi_a_sw: -0.13213449073184566, bias: 0.08473171063550189}
      hip_adduction: {phi_a_st: 0.17262654720927686, dphi_a_st: -0.07484733777190042, phi_roll: 0.06845954335955877, phi_yaw: -0.10699136876362288, phi_add: 0.1812647600462308, dphi_roll: 0.21226181775382294, dphi_yaw: 0.06383444850631163, dphi_add: -0.1240286620330687, bias: 0.19637861563550502}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8729446232951121, inter_leg: 0.9492003239268311, stance_knee: 0.9823767760903677, swing_knee: 0.8148672717591425, stance_ankle: 1.095624881991087, swing_ankle: 1.0716906153033738, hip_adduction: 0.836019489953227}
    pd_gains:
      upper_body: {kp: 36.92479393950024, kd: 1.1202212520887238}
      inter_leg: {kp: 28.118506845438446, kd: 0.29000587410262185}
      stance_knee: {kp: 39.574699402531984, kd: 1.2712337755313017}
      swing_knee: {kp: 2.7880962303656385, kd: 0.0662740149830022}
      stance_ankle: {kp: 34.47424784993371, kd: 0.40309990643618065}
      swing_ankle: {kp: 6.84128079611429, kd: 0.3620670173533523}
      hip_adduction: {kp: 15.421986147832863, kd: 1.0457900962992268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06281727482792834, phi_a_st: -0.3953502531020276, dphi_b: -0.03191473544483537, dphi_k_st: 0.12605521012510276, dphi_k_sw: 0.0028922891670935926, dphi_a_st: 0.08001111271062115, bias: -0.48894232258069575}
      inter_leg: {phi_t_st: 0.049022002741691606, phi_il: 0.056490736195356044, phi_k_st: 0.04509785719610788, phi_k_sw: -0.1549027905634843, phi_a_st: 0.13792286517267022, dphi_il: -0.23830018600854114, bias: 0.5342518062721106}
      stance_knee: {phi_k_st: -0.10466479454460162, dphi_k_st: 0.23330401749393787, bias: 0.06272840672635248}
      swing_knee: {phi_k_sw: 0.14068865291130106, dphi_k_sw: 0.02116307317979546, bias: -0.1572298617184209}
      stance_ankle: {phi_b: -0.06817846753800513, phi_k_st: -0.00014451873958952607, phi_a_st: 0.15809695727007725, phi_a_sw: 0.14200979439459685, dphi_t_st: 0.0107345852767606, dphi_il: -0.009873596285926795, dphi_k_st: -0.04445403661630967, dphi_a_st: -0.000700275995735056, dphi_a_sw: 0.0132460439798844, bias: -0.5794877767354993}
      swing_ankle: {phi_a_sw: 0.024585768319577185, dphi_a_sw: -0.1105128612223236, bias: 0.06335775836444078}
      hip_adduction: {phi_a_st: 0.17080063277840246, dphi_a_st: -0.07513249064507174, phi_roll: 0.06253198494065869, phi_yaw: -0.10197884982556142, phi_add: 0.15740249788151459, dphi_roll: 0.23380371229225996, dphi_yaw: 0.06879465736109527, dphi_add: -0.11890544170958434, bias: 0.17806792571530103}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.879264782437002, inter_leg: 0.9795137491685657, stance_knee: 0.990533352093103, swing_knee: 0.8180437233554285, stance_ankle: 1.0898450970336422, swing_ankle: 1.0122228627457743, hip_adduction: 0.8278641696656812}
    pd_gains:
      upper_body: {kp: 36.9300100568302, kd: 1.0184520959454562}
      inter_leg: {kp: 28.10238771028267, kd: 0.2761490997506449}
      stance_knee: {kp: 39.567715388792934, kd: 1.2798204386051986}
      swing_knee: {kp: 2.751036153491619, kd: 0.058511729342995394}
      stance_ankle: {kp: 34.50125116497781, kd: 0.3547011467136848}
      swing_ankle: {kp: 6.847060487210014, kd: 0.3643905433041161}
      hip_adduction: {kp: 15.404726472850957, kd: 1.0444079775301114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050530909191776954, phi_a_st: -0.39579115187856395, dphi_b: -0.03258167909069613, dphi_k_st: 0.1338443776154974, dphi_k_sw: 0.014158722788257187, dphi_a_st: 0.07813416890334837, bias: -0.5094707717333002}
      inter_leg: {phi_t_st: 0.029623268850244695, phi_il: 0.05286909631793619, phi_k_st: 0.023883927602660344, phi_k_sw: -0.14268472886867958, phi_a_st: 0.11965051238899571, dphi_il: -0.2561299336348536, bias: 0.5410356371332504}
      stance_knee: {phi_k_st: -0.08922318267610702, dphi_k_st: 0.16679272069323037, bias: 0.06170961867225159}
      swing_knee: {phi_k_sw: 0.14563152787648134, dphi_k_sw: 0.05225210760663028, bias: -0.15455844313157185}
      stance_ankle: {phi_b: -0.08396310203612262, phi_k_st: -0.026955771627903705, phi_a_st: 0.16270044897774266, phi_a_sw: 0.12368589180528097, dphi_t_st: -0.00985968420913831, dphi_il: 0.00010453662775282164, dphi_k_st: -0.1286713871934807, dphi_a_st: -0.00808172767781517, dphi_a_sw: 0.0047509690236287394, bias: -0.5822301164943249}
      swing_ankle: {phi_a_sw: 0.07590496813087952, dphi_a_sw: -0.13496078705146403, bias: 0.08399263127696056}
      hip_adduction: {phi_a_st: 0.17234959927919724, dphi_a_st: -0.07273611918396987, phi_roll: 0.0420823140549435, phi_yaw: -0.1078123684795244, phi_add: 0.1692757044250084, dphi_roll: 0.23067337873321941, dphi_yaw: 0.05941014338398457, dphi_add: -0.12289684311668285, bias: 0.1627428925518205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8752809730853631, inter_leg: 0.9892999840588238, stance_knee: 1.0024395586639065, swing_knee: 0.8226818094367152, stance_ankle: 1.1189119315400027, swing_ankle: 1.0056150709533327, hip_adduction: 0.8496514397886109}
    pd_gains:
      upper_body: {kp: 36.94100581174443, kd: 1.127201219353696}
      inter_leg: {kp: 28.100184787603492, kd: 0.2823379967779085}
      stance_knee: {kp: 39.562142344219104, kd: 1.2725467008222642}
      swing_knee: {kp: 2.8103423244593, kd: 0.07618134110108139}
      stance_ankle: {kp: 34.47282050607431, kd: 0.3905188884441898}
      swing_ankle: {kp: 6.847023260955393, kd: 0.43040835101947356}
      hip_adduction: {kp: 15.413768184965143, kd: 1.0302203135054342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.061722705608393276, phi_a_st: -0.39947300628644, dphi_b: -0.03309865469361485, dphi_k_st: 0.09196614233791037, dphi_k_sw: 0.007511178417001034, dphi_a_st: 0.07218034503444702, bias: -0.5187369770480535}
      inter_leg: {phi_t_st: 0.06541721893379017, phi_il: 0.054005126774194535, phi_k_st: 0.03969477774712746, phi_k_sw: -0.17572294019402873, phi_a_st: 0.1222721898315951, dphi_il: -0.2640093310738523, bias: 0.5357717934491292}
      stance_knee: {phi_k_st: -0.08298277078201255, dphi_k_st: 0.15928665666101086, bias: 0.08424519902295709}
      swing_knee: {phi_k_sw: 0.17027077867458917, dphi_k_sw: 0.04741310437349034, bias: -0.1732796453393142}
      stance_ankle: {phi_b: -0.07478290031835085, phi_k_st: -0.013062404707661995, phi_a_st: 0.1366356439745643, phi_a_sw: 0.13791984347992373, dphi_t_st: 0.002683180337086542, dphi_il: -0.016368607865054313, dphi_k_st: -0.14357677828893162, dphi_a_st: 0.020661642764056458, dphi_a_sw: 0.017001984513922663, bias: -0.5875752276496538}
      swing_ankle: {phi_a_sw: 0.04795584113718533, dphi_a_sw: -0.12741581990460205, bias: 0.07992866596176011}
      hip_adduction: {phi_a_st: 0.1747896454913459, dphi_a_st: -0.05688266747293206, phi_roll: 0.041385174846831435, phi_yaw: -0.08830668380317355, phi_add: 0.19351279001793326, dphi_roll: 0.23210895169763815, dphi_yaw: 0.04434883874172735, dphi_add: -0.13623924340927432, bias: 0.21206887783683748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8852584571561676, inter_leg: 0.9539420754652727, stance_knee: 1.005731848157345, swing_knee: 0.8367348153438573, stance_ankle: 1.052305415663614, swing_ankle: 1.039077591155457, hip_adduction: 0.8319516629607817}
    pd_gains:
      upper_body: {kp: 36.933281649959675, kd: 1.0691711941093487}
      inter_leg: {kp: 28.11224477831631, kd: 0.2867182601267295}
      stance_knee: {kp: 39.57347182571886, kd: 1.3146231466752907}
      swing_knee: {kp: 2.7761571981629816, kd: 0.07158208103869805}
      stance_ankle: {kp: 34.50237168065355, kd: 0.37183633086972223}
      swing_ankle: {kp: 6.857941537885522, kd: 0.38275980512043933}
      hip_adduction: {kp: 15.413944419071205, kd: 1.033561112544854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04813787288896353, phi_a_st: -0.4093636420376878, dphi_b: -0.03338158784571254, dphi_k_st: 0.15715073189534318, dphi_k_sw: -0.010757981935504892, dphi_a_st: 0.08097728415927824, bias: -0.48892618712875496}
      inter_leg: {phi_t_st: 0.06986134252918744, phi_il: 0.0689373631947072, phi_k_st: 0.021049700297009553, phi_k_sw: -0.13731155617751709, phi_a_st: 0.11776856305815808, dphi_il: -0.2588805631960586, bias: 0.5501703382297675}
      stance_knee: {phi_k_st: -0.05266564875949602, dphi_k_st: 0.23167272989401733, bias: 0.07858361372916883}
      swing_knee: {phi_k_sw: 0.16101849515818106, dphi_k_sw: 0.03951306225535528, bias: -0.15773021605426396}
      stance_ankle: {phi_b: -0.10212018534734844, phi_k_st: -0.00551813658284825, phi_a_st: 0.14090856004408703, phi_a_sw: 0.09956593388232245, dphi_t_st: 0.01648494256438679, dphi_il: -0.021387662823297418, dphi_k_st: -0.0545231628166668, dphi_a_st: -0.004832183942408133, dphi_a_sw: -0.0024631640133902857, bias: -0.5566996303324987}
      swing_ankle: {phi_a_sw: 0.054216118598574885, dphi_a_sw: -0.1511740121293678, bias: 0.10011725816929902}
      hip_adduction: {phi_a_st: 0.17645087458964598, dphi_a_st: -0.06317567118329157, phi_roll: 0.05112439976404087, phi_yaw: -0.11038792236806742, phi_add: 0.18076977568496808, dphi_roll: 0.22439233357252597, dphi_yaw: 0.06731584810887802, dphi_add: -0.13580100336935433, bias: 0.19085339304468402}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.885564665857746, inter_leg: 0.9849978439742455, stance_knee: 0.9854028551848422, swing_knee: 0.8305372282506929, stance_ankle: 1.0920214278117049, swing_ankle: 1.033245123158983, hip_adduction: 0.8308990406860663}
    pd_gains:
      upper_body: {kp: 36.92325969813569, kd: 1.1259077606061165}
      inter_leg: {kp: 28.119556413470594, kd: 0.30039340766241224}
      stance_knee: {kp: 39.531145464856806, kd: 1.3088973178244883}
      swing_knee: {kp: 2.786108884298511, kd: 0.07835238963743858}
      stance_ankle: {kp: 34.50247512878408, kd: 0.3979656872553795}
      swing_ankle: {kp: 6.824276359132148, kd: 0.37718876158707954}
      hip_adduction: {kp: 15.412201611673172, kd: 1.0398430565758923}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0647930106288814, phi_a_st: -0.43581390557212185, dphi_b: -0.025937297610415758, dphi_k_st: 0.1418244308601716, dphi_k_sw: 0.011620350804896307, dphi_a_st: 0.07001888108320126, bias: -0.49830340156212105}
      inter_leg: {phi_t_st: 0.012812308171114428, phi_il: 0.04968932635267406, phi_k_st: 0.018729596883735804, phi_k_sw: -0.13617809235923745, phi_a_st: 0.14464131313024922, dphi_il: -0.2687910644978034, bias: 0.5326462110656762}
      stance_knee: {phi_k_st: -0.0834485515257779, dphi_k_st: 0.23924145122611257, bias: 0.06617062917533989}
      swing_knee: {phi_k_sw: 0.14529733852971205, dphi_k_sw: 0.029087535278462116, bias: -0.18582570800115328}
      stance_ankle: {phi_b: -0.07219430659329658, phi_k_st: -0.03161136243100017, phi_a_st: 0.1538782435809034, phi_a_sw: 0.12221297369301518, dphi_t_st: 0.024128727759933404, dphi_il: -0.008199264927859905, dphi_k_st: -0.04812508937342273, dphi_a_st: -0.008768404623835255, dphi_a_sw: 0.030471367788933782, bias: -0.5711260202164787}
      swing_ankle: {phi_a_sw: 0.06096807917938559, dphi_a_sw: -0.12989258636432582, bias: 0.09868200530067185}
      hip_adduction: {phi_a_st: 0.16577072815154487, dphi_a_st: -0.08075461764248035, phi_roll: 0.059631680694243114, phi_yaw: -0.11843839213492474, phi_add: 0.16080102936529597, dphi_roll: 0.22396584824716678, dphi_yaw: 0.05084322106159675, dphi_add: -0.15184330218610192, bias: 0.19263584067296807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8750530549358962, inter_leg: 0.9553446988418534, stance_knee: 0.9929558685100195, swing_knee: 0.8082977789256368, stance_ankle: 1.1037583739334187, swing_ankle: 1.0682183836733892, hip_adduction: 0.8877700122492614}
    pd_gains:
      upper_body: {kp: 36.91518966644394, kd: 1.1121085052009874}
      inter_leg: {kp: 28.120816944474658, kd: 0.2607944865189402}
      stance_knee: {kp: 39.5477721815899, kd: 1.276779789317706}
      swing_knee: {kp: 2.811699438678946, kd: 0.053008991293707224}
      stance_ankle: {kp: 34.547904978363086, kd: 0.3906210535193472}
      swing_ankle: {kp: 6.861590674252905, kd: 0.36897360079608005}
      hip_adduction: {kp: 15.413503336407107, kd: 1.0179210575284954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056950333637320494, phi_a_st: -0.4109843177448593, dphi_b: -0.03864893197015648, dphi_k_st: 0.06718663453461396, dphi_k_sw: 0.009136430649028146, dphi_a_st: 0.08464583926495166, bias: -0.5050258714601563}
      inter_leg: {phi_t_st: 0.02433610702366429, phi_il: 0.0599907564964775, phi_k_st: 0.03457274218798513, phi_k_sw: -0.15047116492419882, phi_a_st: 0.15057044170260858, dphi_il: -0.25951993518009303, bias: 0.5418011332509677}
      stance_knee: {phi_k_st: -0.11756055842874459, dphi_k_st: 0.22973309120811952, bias: 0.08936254562915781}
      swing_knee: {phi_k_sw: 0.17536739783151922, dphi_k_sw: 0.020163715115336163, bias: -0.16517655751353624}
      stance_ankle: {phi_b: -0.05763073627077201, phi_k_st: -0.008086727203862833, phi_a_st: 0.16553124497151472, phi_a_sw: 0.10850657710072674, dphi_t_st: -0.0026584956208919493, dphi_il: -0.019695555241463845, dphi_k_st: -0.13221172277674767, dphi_a_st: -0.0020699002354022215, dphi_a_sw: 0.012211497079517809, bias: -0.5907981488758294}
      swing_ankle: {phi_a_sw: 0.03581977612621614, dphi_a_sw: -0.12294847065184379, bias: 0.058711448866165604}
      hip_adduction: {phi_a_st: 0.18026544746969814, dphi_a_st: -0.048780582907667236, phi_roll: 0.06511669635029481, phi_yaw: -0.09120826652006825, phi_add: 0.18253943084003696, dphi_roll: 0.22976187486140673, dphi_yaw: 0.0490998414955057, dphi_add: -0.1359548403421342, bias: 0.16762971624268583}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8391265165096863, inter_leg: 0.9605191678905891, stance_knee: 0.9758130632170242, swing_knee: 0.8083042664041613, stance_ankle: 1.0973319689643664, swing_ankle: 1.0162040303074271, hip_adduction: 0.832751059179736}
    pd_gains:
      upper_body: {kp: 36.931752077441786, kd: 1.0681298563203176}
      inter_leg: {kp: 28.11310129962024, kd: 0.26867391372314486}
      stance_knee: {kp: 39.57117744406909, kd: 1.3119999534034406}
      swing_knee: {kp: 2.8121024409461572, kd: 0.06599601588886832}
      stance_ankle: {kp: 34.532911191800046, kd: 0.3684863048021668}
      swing_ankle: {kp: 6.859723528964676, kd: 0.3800492979852406}
      hip_adduction: {kp: 15.41897351397069, kd: 1.0417900666491373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06878680224842411, phi_a_st: -0.4060139279378087, dphi_b: -0.03560231234288463, dphi_k_st: 0.10848769382967244, dphi_k_sw: -0.009754191144979418, dphi_a_st: 0.07613103492603401, bias: -0.5067013335566073}
      inter_leg: {phi_t_st: 0.03578076365874117, phi_il: 0.05136738550245177, phi_k_st: 0.02083473232680557, phi_k_sw: -0.15632908921249855, phi_a_st: 0.13080109222797576, dphi_il: -0.26311925250114454, bias: 0.5611187704770332}
      stance_knee: {phi_k_st: -0.09773943670337554, dphi_k_st: 0.22571982047464462, bias: 0.0711318987349889}
      swing_knee: {phi_k_sw: 0.17472809410935283, dphi_k_sw: 0.03014715205393754, bias: -0.17792722693977278}
      stance_ankle: {phi_b: -0.05277333507842948, phi_k_st: -0.03606879689450969, phi_a_st: 0.1364482211728015, phi_a_sw: 0.10535998253862632, dphi_t_st: -0.020604946688342098, dphi_il: 0.004318488876373734, dphi_k_st: -0.05223387989201554, dphi_a_st: -0.012905394643781612, dphi_a_sw: 0.021949510732870277, bias: -0.5635569882888397}
      swing_ankle: {phi_a_sw: 0.05345717374117115, dphi_a_sw: -0.1332773636802868, bias: 0.07404363230720729}
      hip_adduction: {phi_a_st: 0.14382034619162154, dphi_a_st: -0.054019517694921415, phi_roll: 0.05444217141503604, phi_yaw: -0.10858735751012205, phi_add: 0.18409199826014108, dphi_roll: 0.23157990171670476, dphi_yaw: 0.07472572476550887, dphi_add: -0.13090665040083066, bias: 0.19517345501350616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8614296361564918, inter_leg: 0.96738191625111, stance_knee: 0.9826269493946501, swing_knee: 0.8271080870435515, stance_ankle: 1.086665224639534, swing_ankle: 1.0089752801742695, hip_adduction: 0.8426981823138245}
    pd_gains:
      upper_body: {kp: 36.92895971581452, kd: 1.0612060916576973}
      inter_leg: {kp: 28.099256057900764, kd: 0.28176981343734414}
      stance_knee: {kp: 39.57217326659578, kd: 1.3149512081735601}
      swing_knee: {kp: 2.7621307104824466, kd: 0.06658953842061587}
      stance_ankle: {kp: 34.487171378765495, kd: 0.3765172834032172}
      swing_ankle: {kp: 6.87335663319258, kd: 0.3627672213804631}
      hip_adduction: {kp: 15.427563562798548, kd: 1.0512111355652836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06457653522308947, phi_a_st: -0.3959661611887953, dphi_b: -0.04147712546633244, dphi_k_st: 0.1346834691246254, dphi_k_sw: -0.0040189359574161875, dphi_a_st: 0.07824460173676416, bias: -0.49666195070487357}
      inter_leg: {phi_t_st: 0.0710382774408868, phi_il: 0.06739115239765242, phi_k_st: 0.018734315569292885, phi_k_sw: -0.15855876647984393, phi_a_st: 0.125146210312605, dphi_il: -0.24221991688568587, bias: 0.5526257177153631}
      stance_knee: {phi_k_st: -0.05872042709257338, dphi_k_st: 0.25054883675672573, bias: 0.08043844621625285}
      swing_knee: {phi_k_sw: 0.16734932700785876, dphi_k_sw: 0.03939590307018068, bias: -0.15757977422849626}
      stance_ankle: {phi_b: -0.10242725326400452, phi_k_st: -0.022411348436685068, phi_a_st: 0.13910340936768326, phi_a_sw: 0.15760125784157825, dphi_t_st: 0.02183657842580851, dphi_il: -0.012774752661230175, dphi_k_st: -0.06341289385699306, dphi_a_st: -0.013027037221020827, dphi_a_sw: 0.01195641672856754, bias: -0.6042429209590309}
      swing_ankle: {phi_a_sw: 0.031241929604198842, dphi_a_sw: -0.0894231914861959, bias: 0.0874029602746033}
      hip_adduction: {phi_a_st: 0.16028725761698207, dphi_a_st: -0.07346450862628892, phi_roll: 0.05518221278981681, phi_yaw: -0.10316707303660443, phi_add: 0.1706556316246242, dphi_roll: 0.21501794298459992, dphi_yaw: 0.06955733018376142, dphi_add: -0.13447790574445517, bias: 0.21583508045060795}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9048269322712285, inter_leg: 0.9555954439919537, stance_knee: 0.9776915445851107, swing_knee: 0.8259494390474524, stance_ankle: 1.0879518931850745, swing_ankle: 1.003440699068284, hip_adduction: 0.8408232510654369}
    pd_gains:
      upper_body: {kp: 36.93588991302279, kd: 1.0651729606909006}
      inter_leg: {kp: 28.112863864251015, kd: 0.25845084987200334}
      stance_knee: {kp: 39.580886518370455, kd: 1.3077664821265496}
      swing_knee: {kp: 2.7927719395492896, kd: 0.06919646759747165}
      stance_ankle: {kp: 34.48391065711433, kd: 0.3776797733278271}
      swing_ankle: {kp: 6.872002555857036, kd: 0.3704540368109285}
      hip_adduction: {kp: 15.419318719788748, kd: 1.0309052280465374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05831499910117345, phi_a_st: -0.39288582398606886, dphi_b: -0.03733370288173153, dphi_k_st: 0.052587472095160834, dphi_k_sw: 0.008489291902089581, dphi_a_st: 0.08111318393325137, bias: -0.4922508825727314}
      inter_leg: {phi_t_st: 0.021398955637486446, phi_il: 0.07368468425739648, phi_k_st: 0.015498926535362416, phi_k_sw: -0.15534547562166573, phi_a_st: 0.12463997712452927, dphi_il: -0.2484237151501197, bias: 0.5245914974407712}
      stance_knee: {phi_k_st: -0.09434791511847483, dphi_k_st: 0.24557223064503877, bias: 0.07720639178589778}
      swing_knee: {phi_k_sw: 0.12965746416072357, dphi_k_sw: 0.03849152553371442, bias: -0.1495197105713869}
      stance_ankle: {phi_b: -0.09877929209381071, phi_k_st: -0.0015284017125111811, phi_a_st: 0.1388180323651515, phi_a_sw: 0.16549232655189217, dphi_t_st: 0.009137273232775543, dphi_il: 0.0017688029144152114, dphi_k_st: -0.12830977988033737, dphi_a_st: -0.0009038813499546924, dphi_a_sw: 0.01247826757339737, bias: -0.6065356189806167}
      swing_ankle: {phi_a_sw: 0.05226598652951285, dphi_a_sw: -0.08217834465985314, bias: 0.10090673807339264}
      hip_adduction: {phi_a_st: 0.18336843949287973, dphi_a_st: -0.05611987948604845, phi_roll: 0.05480936864493771, phi_yaw: -0.10392231604059061, phi_add: 0.1644015391234237, dphi_roll: 0.22400382756762344, dphi_yaw: 0.07127371701321769, dphi_add: -0.13764026981129368, bias: 0.1676604106170202}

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
    learning_rates: {upper_body: 0.9057220283678509, inter_leg: 0.9650959464238424, stance_knee: 1.0010487292751624, swing_knee: 0.8228918748762197, stance_ankle: 1.089213328199619, swing_ankle: 1.0287988486307922, hip_adduction: 0.8861739560827349}
    pd_gains:
      upper_body: {kp: 36.901535216093826, kd: 1.1477819185948814}
      inter_leg: {kp: 28.092644064708075, kd: 0.2682922393679014}
      stance_knee: {kp: 39.52874671362409, kd: 1.273535204499529}
      swing_knee: {kp: 2.8057964792151755, kd: 0.07600155533717112}
      stance_ankle: {kp: 34.47613898203819, kd: 0.37624309249826954}
      swing_ankle: {kp: 6.8428669106288105, kd: 0.39015991562529584}
      hip_adduction: {kp: 15.398653140642486, kd: 1.0172472006838942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053918334318959794, phi_a_st: -0.4225090203134521, dphi_b: -0.029498479665010114, dphi_k_st: 0.13731641130291028, dphi_k_sw: 0.008402500311704168, dphi_a_st: 0.06144268911779074, bias: -0.5165762640296999}
      inter_leg: {phi_t_st: 0.05527101012943023, phi_il: 0.03846680624072095, phi_k_st: 0.017019422166748198, phi_k_sw: -0.1549993590989913, phi_a_st: 0.13251766087386838, dphi_il: -0.2585658796479037, bias: 0.5214283002933013}
      stance_knee: {phi_k_st: -0.04362915915837397, dphi_k_st: 0.1675770133931428, bias: 0.052833820729881874}
      swing_knee: {phi_k_sw: 0.14629840890804738, dphi_k_sw: 0.05211777097830768, bias: -0.14943448646235896}
      stance_ankle: {phi_b: -0.05345032556947718, phi_k_st: -0.0010520095624408877, phi_a_st: 0.16989182736799932, phi_a_sw: 0.1507263192523775, dphi_t_st: 0.01137179713365846, dphi_il: -0.00037849528794297455, dphi_k_st: -0.07235241680833869, dphi_a_st: -0.011111877647722123, dphi_a_sw: 0.010789592012928768, bias: -0.5712224820959417}
      swing_ankle: {phi_a_sw: 0.03281891490625647, dphi_a_sw: -0.14359155793364192, bias: 0.08133252451113376}
      hip_adduction: {phi_a_st: 0.17137606617065082, dphi_a_st: -0.06676694850444077, phi_roll: 0.059099066890864214, phi_yaw: -0.09113763003638245, phi_add: 0.1937977698031552, dphi_roll: 0.2265759212490863, dphi_yaw: 0.06724565296332408, dphi_add: -0.14343687893605658, bias: 0.15920103600492985}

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
checksum: 786d9cd54c0df160
