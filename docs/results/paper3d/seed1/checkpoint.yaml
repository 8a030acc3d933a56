lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 11
generation: 511
evaluations: 76650
generation_rows: 511
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973, 78.95889196202734, 78.89435441209338, 79.14410756245613, 78.48503745316894]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [500, 501, 502, 503, 504, 505, 506, 507, 508, 509, 510]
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
    learning_rates: {upper_body: 0.8344606180741758, inter_leg: 0.936577503904331, stance_knee: 0.9943520192214846, swing_knee: 0.8098506208280226, stance_ankle: 1.0950254094782457, swing_ankle: 1.0284142660153692, hip_adduction: 0.8798007261109344}
    pd_gains:
      upper_body: {kp: 36.89325661997132, kd: 1.1429893051111117}
      inter_leg: {kp: 28.09406851768314, kd: 0.3059201276352317}
      stance_knee: {kp: 39.529594947064425, kd: 1.2774863169406803}
      swing_knee: {kp: 2.7652739144107357, kd: 0.06662030603640563}
      stance_ankle: {kp: 34.50102292675649, kd: 0.3983159903143081}
      swing_ankle: {kp: 6.826190480630797, kd: 0.3977216743420016}
      hip_adduction: {kp: 15.422633270215165, kd: 1.0502297804408613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06145293468644963, phi_a_st: -0.4164930559883093, dphi_b: -0.03469515322117295, dphi_k_st: 0.06179927479049824, dphi_k_sw: -0.001856057930717935, dphi_a_st: 0.09641924981970906, bias: -0.5068866696546854}
      inter_leg: {phi_t_st: 0.020183004922922444, phi_il: 0.06581313314402107, phi_k_st: 0.01601885647446775, phi_k_sw: -0.13908722362558676, phi_a_st: 0.1478208539074727, dphi_il: -0.2567219082994118, bias: 0.551456774288916}
      stance_knee: {phi_k_st: -0.09127546288862856, dphi_k_st: 0.25030726124655217, bias: 0.07392707163530847}
      swing_knee: {phi_k_sw: 0.17208042767924644, dphi_k_sw: 0.01702545888231603, bias: -0.1467469644041817}
      stance_ankle: {phi_b: -0.09472399103449088, phi_k_st: -0.011329788627631884, phi_a_st: 0.184421611064282, phi_a_sw: 0.10145582724008757, dphi_t_st: -0.009692973716963373, dphi_il: -0.020060277189243712, dphi_k_st: -0.059132958800032276, dphi_a_st: -0.006775732011728918, dphi_a_sw: 0.04579644919675839, bias: -0.5803950610457842}
      swing_ankle: {phi_a_sw: 0.07563983968835744, dphi_a_sw: -0.14042808501726312, bias: 0.07373893743321104}
      hip_adduction: {phi_a_st: 0.12288198991503381, dphi_a_st: -0.04715293785987995, phi_roll: 0.06369426699602035, phi_yaw: -0.10986548572031736, phi_add: 0.18852949670581712, dphi_roll: 0.22383210008469506, dphi_yaw: 0.08470478811496589, dphi_add: -0.1491025710847588, bias: 0.15194456832139386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8627086780277643, inter_leg: 0.9653311414506809, stance_knee: 0.9853707288684073, swing_knee: 0.8211661387335657, stance_ankle: 1.0915369102737698, swing_ankle: 1.020888197848441, hip_adduction: 0.8878619876829071}
    pd_gains:
      upper_body: {kp: 36.94331270485121, kd: 1.1236580858531575}
      inter_leg: {kp: 28.118504137554925, kd: 0.29633332464826134}
      stance_knee: {kp: 39.58601104461948, kd: 1.3125696077807436}
      swing_knee: {kp: 2.787951586633596, kd: 0.06701963275155466}
      stance_ankle: {kp: 34.49329134882624, kd: 0.38979976223675133}
      swing_ankle: {kp: 6.867503799186763, kd: 0.3444391192508272}
      hip_adduction: {kp: 15.432576704952025, kd: 1.0367536942300548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048083931826076794, phi_a_st: -0.4295462622241496, dphi_b: -0.022535111552547338, dphi_k_st: 0.07615043502787264, dphi_k_sw: -0.007086104333053707, dphi_a_st: 0.09857903804289983, bias: -0.5049107561511601}
      inter_leg: {phi_t_st: 0.034379530314767946, phi_il: 0.022875971229293378, phi_k_st: 0.008116488521107653, phi_k_sw: -0.1387645721676813, phi_a_st: 0.12917515896740736, dphi_il: -0.21915729206907142, bias: 0.5145854658114412}
      stance_knee: {phi_k_st: -0.09746665927528442, dphi_k_st: 0.21451301713987644, bias: 0.07693352545634163}
      swing_knee: {phi_k_sw: 0.13710750700250648, dphi_k_sw: 0.042932854369981704, bias: -0.14674072615187256}
      stance_ankle: {phi_b: -0.07247721557638784, phi_k_st: -0.02526394925344962, phi_a_st: 0.1341848982168957, phi_a_sw: 0.12479892289561076, dphi_t_st: -0.00582239355225384, dphi_il: -0.000664529431453462, dphi_k_st: -0.05609701445343408, dphi_a_st: 0.01502805550018004, dphi_a_sw: 0.02657429495117794, bias: -0.5780436024261709}
      swing_ankle: {phi_a_sw: 0.02972558355588459, dphi_a_sw: -0.1224757293331167, bias: 0.09166459735517388}
      hip_adduction: {phi_a_st: 0.18623388224298074, dphi_a_st: -0.08100365432647302, phi_roll: 0.05107039246062973, phi_yaw: -0.10881506477435463, phi_add: 0.18697193532091874, dphi_roll: 0.23119912815440458, dphi_yaw: 0.05749968415724162, dphi_add: -0.13771650435250737, bias: 0.22345435622649928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833228877183464, inter_leg: 0.9475560990098196, stance_knee: 0.9704311150483125, swing_knee: 0.8205562016938062, stance_ankle: 1.0859112461348155, swing_ankle: 1.0092541005438571, hip_adduction: 0.8922462872519653}
    pd_gains:
      upper_body: {kp: 36.91576852469224, kd: 1.147076203751527}
      inter_leg: {kp: 28.101556118997937, kd: 0.2736365405937209}
      stance_knee: {kp: 39.57475257788166, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8002576282684326, kd: 0.07052626190314118}
      stance_ankle: {kp: 34.460336253650105, kd: 0.3595807945144248}
      swing_ankle: {kp: 6.877294924442453, kd: 0.37972848117210745}
      hip_adduction: {kp: 15.396696985376474, kd: 1.032806098500559}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055163513564061614, phi_a_st: -0.4628428966432458, dphi_b: -0.03487479071111717, dphi_k_st: 0.13004198247716478, dphi_k_sw: -0.003789161708250076, dphi_a_st: 0.08549352707681494, bias: -0.5213687119442116}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.07740750115193713, phi_k_st: 0.020699575875537217, phi_k_sw: -0.15035785030992097, phi_a_st: 0.13693767648115376, dphi_il: -0.26551912433906366, bias: 0.5475075540253103}
      stance_knee: {phi_k_st: -0.07588922191413756, dphi_k_st: 0.2288130662719855, bias: 0.07395764246795442}
      swing_knee: {phi_k_sw: 0.16387206932822582, dphi_k_sw: 0.05157897706688974, bias: -0.14745151377702467}
      stance_ankle: {phi_b: -0.05610797933717136, phi_k_st: -0.0046516318079903125, phi_a_st: 0.1536021454382834, phi_a_sw: 0.10994608244049577, dphi_t_st: 0.001220968416868098, dphi_il: -0.01077390164524239, dphi_k_st: -0.14517326006864906, dphi_a_st: 0.011605192337994577, dphi_a_sw: 0.019054026076156187, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.06050842648324356, dphi_a_sw: -0.11838383030958087, bias: 0.08360984640861582}
      hip_adduction: {phi_a_st: 0.14011180119883396, dphi_a_st: -0.08611394749625377, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.18640722153471256, dphi_roll: 0.22017527875188658, dphi_yaw: 0.05256197018576578, dphi_add: -0.14531246981933366, bias: 0.1610309399844278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8603747720849246, inter_leg: 0.9797670152293528, stance_knee: 0.995961358281585, swing_knee: 0.8137857281508588, stance_ankle: 1.0825983264173267, swing_ankle: 1.016955094862224, hip_adduction: 0.8744931788374688}
    pd_gains:
      upper_body: {kp: 36.94198870432506, kd: 1.0731741919303448}
      inter_leg: {kp: 28.118968149696695, kd: 0.29721881186570615}
      stance_knee: {kp: 39.56355920185046, kd: 1.3028109592091237}
      swing_knee: {kp: 2.7661742406466243, kd: 0.07548835216308819}
      stance_ankle: {kp: 34.48859394989321, kd: 0.3845926975379848}
      swing_ankle: {kp: 6.869232160507588, kd: 0.3698236364790059}
      hip_adduction: {kp: 15.439790703077353, kd: 1.0389035464140342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04787232675461253, phi_a_st: -0.42019258717172386, dphi_b: -0.03983384432776907, dphi_k_st: 0.1435457678389947, dphi_k_sw: -0.00451395869309014, dphi_a_st: 0.060383625316372785, bias: -0.5011895511866848}
      inter_leg: {phi_t_st: 0.043753821241734915, phi_il: 0.02370637491777131, phi_k_st: 0.040874163096419655, phi_k_sw: -0.15500993411025368, phi_a_st: 0.1339490843458853, dphi_il: -0.2318081912440878, bias: 0.5140998223389829}
      stance_knee: {phi_k_st: -0.09772485246713436, dphi_k_st: 0.24632674228274218, bias: 0.07416860736189325}
      swing_knee: {phi_k_sw: 0.13695484025664456, dphi_k_sw: 0.043583788902221726, bias: -0.1391566186910609}
      stance_ankle: {phi_b: -0.06922471425422427, phi_k_st: -0.01978980327460987, phi_a_st: 0.12778331141459068, phi_a_sw: 0.11147026062308098, dphi_t_st: -0.020058469931421876, dphi_il: -0.0014742862304549789, dphi_k_st: -0.13673174622590248, dphi_a_st: 0.007071338950260918, dphi_a_sw: 0.021304986544013162, bias: -0.571096097367632}
      swing_ankle: {phi_a_sw: 0.029994543951270235, dphi_a_sw: -0.12024101648105653, bias: 0.10031922106090335}
      hip_adduction: {phi_a_st: 0.16626403837200682, dphi_a_st: -0.08398256510894778, phi_roll: 0.04636605335690614, phi_yaw: -0.11948744476770239, phi_add: 0.15980446807701676, dphi_roll: 0.22133681592589097, dphi_yaw: 0.06010795283356865, dphi_add: -0.13889995222304416, bias: 0.21616808502236434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9119113898040304, inter_leg: 0.971417034094018, stance_knee: 0.9861394882893948, swing_knee: 0.8298862474337442, stance_ankle: 1.0829612188089484, swing_ankle: 1.029457400771288, hip_adduction: 0.8879948857959695}
    pd_gains:
      upper_body: {kp: 36.89770808471169, kd: 1.1485067355834346}
      inter_leg: {kp: 28.120667198781764, kd: 0.25335304573632006}
      stance_knee: {kp: 39.58297566918508, kd: 1.303957406185304}
      swing_knee: {kp: 2.8040676338536885, kd: 0.059438954968250836}
      stance_ankle: {kp: 34.45330588203115, kd: 0.3791407590760267}
      swing_ankle: {kp: 6.80999307988599, kd: 0.37974907151770854}
      hip_adduction: {kp: 15.417760760256252, kd: 1.0227129270559272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04178634483802575, phi_a_st: -0.46418282782458664, dphi_b: -0.02168283693570375, dphi_k_st: 0.06258059862605772, dphi_k_sw: 0.006419202545075032, dphi_a_st: 0.05587207957103701, bias: -0.49574797547580957}
      inter_leg: {phi_t_st: 0.033360878130829816, phi_il: 0.0628571629508296, phi_k_st: 0.013677084104865638, phi_k_sw: -0.17176351730731967, phi_a_st: 0.14079545703649557, dphi_il: -0.24749825960232236, bias: 0.5515175077575412}
      stance_knee: {phi_k_st: -0.1071749081066296, dphi_k_st: 0.22303730578575853, bias: 0.06610264448424048}
      swing_knee: {phi_k_sw: 0.140578353492879, dphi_k_sw: 0.030860059596042697, bias: -0.18218406073906065}
      stance_ankle: {phi_b: -0.10439638139723931, phi_k_st: -0.005889215959231727, phi_a_st: 0.15420785642762855, phi_a_sw: 0.1668710700900212, dphi_t_st: 0.032924620183073676, dphi_il: 0.01076379422911445, dphi_k_st: -0.05457938319975668, dphi_a_st: 0.01868499821816653, dphi_a_sw: 0.01693541044253696, bias: -0.5844795661126965}
      swing_ankle: {phi_a_sw: 0.1007367680932555, dphi_a_sw: -0.1380112663182857, bias: 0.06232420722451457}
      hip_adduction: {phi_a_st: 0.18846136065058577, dphi_a_st: -0.06918128301853661, phi_roll: 0.06667626763954901, phi_yaw: -0.10697001026067819, phi_add: 0.15286974190634814, dphi_roll: 0.22333773934102516, dphi_yaw: 0.04669591222803084, dphi_add: -0.1626196981644597, bias: 0.18391699824916435}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8287750710067696, inter_leg: 0.9631436997388234, stance_knee: 0.9739688810507411, swing_knee: 0.8429185089722181, stance_ankle: 1.0803478664957356, swing_ankle: 1.0031866523235897, hip_adduction: 0.8520102196628678}
    pd_gains:
      upper_body: {kp: 36.903873067382015, kd: 1.1127898276565458}
      inter_leg: {kp: 28.097741319142678, kd: 0.29625049220439914}
      stance_knee: {kp: 39.558585926064374, kd: 1.2902618130199905}
      swing_knee: {kp: 2.763741774248477, kd: 0.05621062930355976}
      stance_ankle: {kp: 34.481180998173386, kd: 0.39660016864761194}
      swing_ankle: {kp: 6.8157560682756655, kd: 0.3664867962006572}
      hip_adduction: {kp: 15.411998226280463, kd: 1.0443226464996986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05902910178026823, phi_a_st: -0.4460759949056866, dphi_b: -0.03758310530443085, dphi_k_st: 0.07428275126694915, dphi_k_sw: 0.00011628923297179669, dphi_a_st: 0.09008163182141618, bias: -0.4961084329786208}
      inter_leg: {phi_t_st: 0.038071455036700265, phi_il: 0.033535872695447236, phi_k_st: 0.03549437694405782, phi_k_sw: -0.15106672131471788, phi_a_st: 0.10178089099468783, dphi_il: -0.24922665363127847, bias: 0.5380087083076389}
      stance_knee: {phi_k_st: -0.07326699659415956, dphi_k_st: 0.2183129583237576, bias: 0.06428359667310336}
      swing_knee: {phi_k_sw: 0.17788720977963746, dphi_k_sw: 0.04504980998698856, bias: -0.1888907421666274}
      stance_ankle: {phi_b: -0.07057692658232244, phi_k_st: -0.011419949906986037, phi_a_st: 0.14641925600557695, phi_a_sw: 0.14442780829961135, dphi_t_st: -0.015082557705715628, dphi_il: 0.004317356453460552, dphi_k_st: -0.14601423109227857, dphi_a_st: -0.000807076768003164, dphi_a_sw: 0.012391558484131036, bias: -0.5856125144637898}
      swing_ankle: {phi_a_sw: 0.014690054234934713, dphi_a_sw: -0.13050113161638838, bias: 0.0744504517389897}
      hip_adduction: {phi_a_st: 0.15188566706519233, dphi_a_st: -0.0500213662770085, phi_roll: 0.06841155011124435, phi_yaw: -0.10428325924014126, phi_add: 0.18325765283211343, dphi_roll: 0.2154826954034114, dphi_yaw: 0.05292296969030601, dphi_add: -0.1601564093549202, bias: 0.1698235777891075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.826933148672637, inter_leg: 0.9614575389544249, stance_knee: 1.0065110617435211, swing_knee: 0.8213546234208381, stance_ankle: 1.0857558512080387, swing_ankle: 1.0604450453459793, hip_adduction: 0.886579070952541}
    pd_gains:
      upper_body: {kp: 36.91178852660559, kd: 1.1102966075371994}
      inter_leg: {kp: 28.11263466876477, kd: 0.2820768768255012}
      stance_knee: {kp: 39.58470909179923, kd: 1.3013670744260333}
      swing_knee: {kp: 2.8193769676528637, kd: 0.07150421258998567}
      stance_ankle: {kp: 34.45592976832511, kd: 0.3699836988020627}
      swing_ankle: {kp: 6.846008594511095, kd: 0.3801735113372312}
      hip_adduction: {kp: 15.391396326767406, kd: 1.031589788674214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05603780775724662, phi_a_st: -0.41986859466187365, dphi_b: -0.03574631421930494, dphi_k_st: 0.1283114290708074, dphi_k_sw: -0.006114707478023727, dphi_a_st: 0.07680554611269327, bias: -0.5094856415368643}
      inter_leg: {phi_t_st: 0.031671307760442004, phi_il: 0.05874640187397973, phi_k_st: 0.019735675053372276, phi_k_sw: -0.15631997665104677, phi_a_st: 0.12850093457654205, dphi_il: -0.27842308696554424, bias: 0.5475507575499442}
      stance_knee: {phi_k_st: -0.06980268288164945, dphi_k_st: 0.22574401162580987, bias: 0.07300723899712351}
      swing_knee: {phi_k_sw: 0.1677394899762938, dphi_k_sw: 0.05210762920476683, bias: -0.17157917639282494}
      stance_ankle: {phi_b: -0.07326058583068347, phi_k_st: 0.001559257395579231, phi_a_st: 0.15001734009837156, phi_a_sw: 0.10426171154201049, dphi_t_st: -0.006021340716936385, dphi_il: -0.004256980767261391, dphi_k_st: -0.056654162641959924, dphi_a_st: -0.004975791786669344, dphi_a_sw: 0.006736797070232134, bias: -0.5902405219647403}
      swing_ankle: {phi_a_sw: 0.05175245004869934, dphi_a_sw: -0.11843676366498777, bias: 0.07106201607722118}
      hip_adduction: {phi_a_st: 0.13950337445164052, dphi_a_st: -0.07611422622581722, phi_roll: 0.050475210366653464, phi_yaw: -0.11004462706136886, phi_add: 0.1852544127088291, dphi_roll: 0.23648174979622838, dphi_yaw: 0.039634233212164194, dphi_add: -0.13760086257637366, bias: 0.18337283436612745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8848299667284197, inter_leg: 0.9671135363724813, stance_knee: 0.9932863467145767, swing_knee: 0.8255812567310226, stance_ankle: 1.0823562676173606, swing_ankle: 1.0241726711211345, hip_adduction: 0.8090989525855435}
    pd_gains:
      upper_body: {kp: 36.93244454987849, kd: 1.0977660980914123}
      inter_leg: {kp: 28.09601435899578, kd: 0.31489358897280006}
      stance_knee: {kp: 39.57614129221523, kd: 1.2906808976257855}
      swing_knee: {kp: 2.7937263981326876, kd: 0.0698122992628179}
      stance_ankle: {kp: 34.49235248056728, kd: 0.4062206099779078}
      swing_ankle: {kp: 6.84987073437256, kd: 0.3509072416795066}
      hip_adduction: {kp: 15.414268162829543, kd: 1.0494736871389327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0508725520641662, phi_a_st: -0.390275457735728, dphi_b: -0.020671780453968846, dphi_k_st: 0.1265545870487707, dphi_k_sw: 0.005404088273951033, dphi_a_st: 0.08357921169596667, bias: -0.5046229828174171}
      inter_leg: {phi_t_st: 0.025419950415720843, phi_il: 0.050284665354585804, phi_k_st: 0.005523892776445794, phi_k_sw: -0.13681207006560522, phi_a_st: 0.1510763542258677, dphi_il: -0.2291124742556737, bias: 0.5481684893664053}
      stance_knee: {phi_k_st: -0.07816527607729898, dphi_k_st: 0.20914047147209003, bias: 0.0691327298081939}
      swing_knee: {phi_k_sw: 0.14200247933668025, dphi_k_sw: 0.058948382724277174, bias: -0.19754411976313374}
      stance_ankle: {phi_b: -0.06584831364583972, phi_k_st: 0.004901262614438928, phi_a_st: 0.16059742025260582, phi_a_sw: 0.15505824214855277, dphi_t_st: 0.012514040337113813, dphi_il: -0.03248265738010872, dphi_k_st: -0.05668803334378538, dphi_a_st: 0.0016601997819703405, dphi_a_sw: 0.014100656089274329, bias: -0.5677568475013515}
      swing_ankle: {phi_a_sw: 0.031709958212296004, dphi_a_sw: -0.10953193237362371, bias: 0.07735030167418502}
      hip_adduction: {phi_a_st: 0.16005169404276287, dphi_a_st: -0.052515013063324865, phi_roll: 0.07019663934194402, phi_yaw: -0.11445899583649037, phi_add: 0.15929481087419736, dphi_roll: 0.20857162365760976, dphi_yaw: 0.06213528921735785, dphi_add: -0.1222343177601493, bias: 0.16146177330330008}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8382782826853872, inter_leg: 0.9811732070824218, stance_knee: 1.003726393810421, swing_knee: 0.8156828687428639, stance_ankle: 1.0919191582311947, swing_ankle: 1.0103107739036814, hip_adduction: 0.8895220859652473}
    pd_gains:
      upper_body: {kp: 36.93474061778265, kd: 1.1144133664258646}
      inter_leg: {kp: 28.118225094095955, kd: 0.2808039790304883}
      stance_knee: {kp: 39.57751578513303, kd: 1.27175169922081}
      swing_knee: {kp: 2.820485571318089, kd: 0.0680528500557984}
      stance_ankle: {kp: 34.47187119127458, kd: 0.36769946075049653}
      swing_ankle: {kp: 6.85304921940754, kd: 0.35133020493922196}
      hip_adduction: {kp: 15.415194983725069, kd: 1.0384762788302069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.041230939791932326, phi_a_st: -0.4236108626710174, dphi_b: -0.03889454336648461, dphi_k_st: 0.06116650087637217, dphi_k_sw: -0.011486565127429078, dphi_a_st: 0.09080658883719714, bias: -0.5152802395952966}
      inter_leg: {phi_t_st: 0.030623478736237813, phi_il: 0.05473927461349215, phi_k_st: 0.038265161219408136, phi_k_sw: -0.14835470279687668, phi_a_st: 0.14462918618742635, dphi_il: -0.25106424619471585, bias: 0.5155074928033694}
      stance_knee: {phi_k_st: -0.06200901444764407, dphi_k_st: 0.23383876629247421, bias: 0.07695839080580333}
      swing_knee: {phi_k_sw: 0.17346647135169246, dphi_k_sw: 0.027888113703173054, bias: -0.17336154492622205}
      stance_ankle: {phi_b: -0.07675056287577918, phi_k_st: -0.018019219397245427, phi_a_st: 0.1570672050547317, phi_a_sw: 0.092860291508297, dphi_t_st: -0.0019779289658711325, dphi_il: 0.0026096070953211302, dphi_k_st: -0.05630468248973507, dphi_a_st: 0.010928167619688345, dphi_a_sw: 0.00253519085238659, bias: -0.569673248884608}
      swing_ankle: {phi_a_sw: 0.03886877600853087, dphi_a_sw: -0.11411397612137589, bias: 0.0711958240307087}
      hip_adduction: {phi_a_st: 0.18944551254978684, dphi_a_st: -0.06052237175485986, phi_roll: 0.06258941764905945, phi_yaw: -0.10871744500669084, phi_add: 0.19467733699994538, dphi_roll: 0.23124629764408441, dphi_yaw: 0.05173175533860158, dphi_add: -0.13317271575497472, bias: 0.16848215369027825}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9052660881624642, inter_leg: 0.9663383958198049, stance_knee: 0.9827647102579629, swing_knee: 0.8271858906128733, stance_ankle: 1.0869009845339728, swing_ankle: 1.0318881196974485, hip_adduction: 0.889845850558175}
    pd_gains:
      upper_body: {kp: 36.895786860915734, kd: 1.1423217043974336}
      inter_leg: {kp: 28.103538154453844, kd: 0.3195005902359064}
      stance_knee: {kp: 39.5347957060021, kd: 1.3012961908150007}
      swing_knee: {kp: 2.7966719820516532, kd: 0.059071181795307896}
      stance_ankle: {kp: 34.45849426666743, kd: 0.3749470546252944}
      swing_ankle: {kp: 6.80734446824385, kd: 0.3767882136344494}
      hip_adduction: {kp: 15.41857743874324, kd: 1.0177119756177138}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05792273195528391, phi_a_st: -0.4572320036139126, dphi_b: -0.025122621791497934, dphi_k_st: 0.041448866174553796, dphi_k_sw: 0.006549844983082578, dphi_a_st: 0.08656074580903414, bias: -0.4962586387037369}
      inter_leg: {phi_t_st: 0.026555000817067843, phi_il: 0.06449992774119909, phi_k_st: 0.011307141690401744, phi_k_sw: -0.18026629481052886, phi_a_st: 0.143131935940102, dphi_il: -0.24430688870450307, bias: 0.5474578282605106}
      stance_knee: {phi_k_st: -0.10171077439225441, dphi_k_st: 0.23100260112979112, bias: 0.06362002215865618}
      swing_knee: {phi_k_sw: 0.1428582906580384, dphi_k_sw: 0.035545291387421823, bias: -0.14716575390697154}
      stance_ankle: {phi_b: -0.10283568069016284, phi_k_st: -0.012056233137278083, phi_a_st: 0.14045680925758902, phi_a_sw: 0.16250635489022208, dphi_t_st: -0.021019230351765457, dphi_il: -0.004775527994728305, dphi_k_st: -0.05875577436113277, dphi_a_st: 0.012289601041491821, dphi_a_sw: 0.03525286273084573, bias: -0.5738290302228406}
      swing_ankle: {phi_a_sw: 0.09832735484058448, dphi_a_sw: -0.1285113442875645, bias: 0.08651681005889322}
      hip_adduction: {phi_a_st: 0.19314368365987633, dphi_a_st: -0.07787683183689281, phi_roll: 0.07018388748704252, phi_yaw: -0.10544695007001023, phi_add: 0.1612342535578645, dphi_roll: 0.22303791968688533, dphi_yaw: 0.058532089100540925, dphi_add: -0.15968723650126532, bias: 0.2007937115516198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833171197323499, inter_leg: 0.9501320837367315, stance_knee: 0.9777730218494277, swing_knee: 0.8281778362753233, stance_ankle: 1.090148260631628, swing_ankle: 1.0155521017940135, hip_adduction: 0.9090998566783057}
    pd_gains:
      upper_body: {kp: 36.892327006496906, kd: 1.0333228796062361}
      inter_leg: {kp: 28.106415094703884, kd: 0.2892081440743279}
      stance_knee: {kp: 39.5293591624759, kd: 1.3120835183774529}
      swing_knee: {kp: 2.7662157268511356, kd: 0.07519660162801792}
      stance_ankle: {kp: 34.50348742967478, kd: 0.3838506571149498}
      swing_ankle: {kp: 6.837722501150547, kd: 0.3680514737018189}
      hip_adduction: {kp: 15.428423885054833, kd: 1.0544737299466602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0640053176948396, phi_a_st: -0.4177796998956281, dphi_b: -0.038480870840953446, dphi_k_st: 0.13629189558197446, dphi_k_sw: 0.0014089859817686468, dphi_a_st: 0.08154002923838381, bias: -0.5063309224183979}
      inter_leg: {phi_t_st: 0.034926306514038254, phi_il: 0.07295093477180395, phi_k_st: 0.03599983210977048, phi_k_sw: -0.14978098681863766, phi_a_st: 0.14478761764277748, dphi_il: -0.26238321994008246, bias: 0.5386060151661409}
      stance_knee: {phi_k_st: -0.055127759497038076, dphi_k_st: 0.240466245761765, bias: 0.08483827700338405}
      swing_knee: {phi_k_sw: 0.1739805460172795, dphi_k_sw: 0.024574944542585377, bias: -0.1764903105171378}
      stance_ankle: {phi_b: -0.048794299304284174, phi_k_st: -0.013097386383763902, phi_a_st: 0.16256683474910225, phi_a_sw: 0.14285627341916748, dphi_t_st: -0.0037686242190924047, dphi_il: -0.001483168780149936, dphi_k_st: -0.11334414016951821, dphi_a_st: -0.006875961166293399, dphi_a_sw: 0.026582801986111772, bias: -0.5607431743273072}
      swing_ankle: {phi_a_sw: 0.022987826408880214, dphi_a_sw: -0.11866410462281325, bias: 0.06800788966529042}
      hip_adduction: {phi_a_st: 0.13563622931148708, dphi_a_st: -0.04786597990036712, phi_roll: 0.05929621710176981, phi_yaw: -0.11410191411973576, phi_add: 0.1909488450551907, dphi_roll: 0.23500031765830803, dphi_yaw: 0.06529663584091218, dphi_add: -0.13578261587779494, bias: 0.19062660906342474}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8649973710771982, inter_leg: 0.9899218677265063, stance_knee: 0.9825343246390523, swing_knee: 0.8081459093255716, stance_ankle: 1.0826177371450152, swing_ankle: 1.0292778326451126, hip_adduction: 0.8781751304516777}
    pd_gains:
      upper_body: {kp: 36.92480389899387, kd: 1.0579037270834757}
      inter_leg: {kp: 28.11558774779189, kd: 0.30914655995215773}
      stance_knee: {kp: 39.53444809406685, kd: 1.3016675455293554}
      swing_knee: {kp: 2.8029924460530036, kd: 0.06635515351327474}
      stance_ankle: {kp: 34.476411176339326, kd: 0.407415600047164}
      swing_ankle: {kp: 6.848351877988721, kd: 0.35386932841441177}
      hip_adduction: {kp: 15.423441954655834, kd: 1.0195587434219222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04755205014141696, phi_a_st: -0.4562898892591389, dphi_b: -0.016735172369549117, dphi_k_st: 0.14211620206033915, dphi_k_sw: 0.015696498460819577, dphi_a_st: 0.08939285056898766, bias: -0.5069941612784109}
      inter_leg: {phi_t_st: 0.008852232038921048, phi_il: 0.06439643341239383, phi_k_st: 0.0346977488779019, phi_k_sw: -0.13387769539534672, phi_a_st: 0.1470704092379635, dphi_il: -0.2221279575922508, bias: 0.5354639537680291}
      stance_knee: {phi_k_st: -0.071466679600856, dphi_k_st: 0.2166185051052387, bias: 0.05118897917870606}
      swing_knee: {phi_k_sw: 0.1487009761592829, dphi_k_sw: 0.03046733919402001, bias: -0.1887742303738872}
      stance_ankle: {phi_b: -0.08105011586856865, phi_k_st: -0.005474711530903814, phi_a_st: 0.13769936275271497, phi_a_sw: 0.137466063935129, dphi_t_st: 0.015601025336422884, dphi_il: 0.003895414764489647, dphi_k_st: -0.05008380310356191, dphi_a_st: -0.008977098840716907, dphi_a_sw: 0.006368557471311102, bias: -0.5759835565534142}
      swing_ankle: {phi_a_sw: 0.037841004802466924, dphi_a_sw: -0.1207929784551948, bias: 0.06610288378747217}
      hip_adduction: {phi_a_st: 0.17945443383593337, dphi_a_st: -0.0772522829414738, phi_roll: 0.051647568995266034, phi_yaw: -0.11176826010756363, phi_add: 0.16600613840931028, dphi_roll: 0.21168412712413953, dphi_yaw: 0.07439023658539051, dphi_add: -0.12270020504417899, bias: 0.1652279075341829}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.903671758337846, inter_leg: 0.9693781909287943, stance_knee: 0.9877986140061565, swing_knee: 0.8132935301551613, stance_ankle: 1.0743535705352913, swing_ankle: 1.0365757729528065, hip_adduction: 0.8739116844952899}
    pd_gains:
      upper_body: {kp: 36.90139518815441, kd: 1.147843572324068}
      inter_leg: {kp: 28.113663157659207, kd: 0.3082441386261967}
      stance_knee: {kp: 39.526924554885234, kd: 1.3086596660156962}
      swing_knee: {kp: 2.791411376665451, kd: 0.0664870668649199}
      stance_ankle: {kp: 34.4777662254174, kd: 0.37961301368920397}
      swing_ankle: {kp: 6.820733997966308, kd: 0.36760158424977873}
      hip_adduction: {kp: 15.413344825219069, kd: 1.0233378209385962}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051452165398469675, phi_a_st: -0.44444968681310193, dphi_b: -0.03385419200082999, dphi_k_st: 0.0582424656316563, dphi_k_sw: 0.003104623404329053, dphi_a_st: 0.060410996562100666, bias: -0.4964213425853583}
      inter_leg: {phi_t_st: 0.024876511838346733, phi_il: 0.05433512558101217, phi_k_st: 0.03897634650889755, phi_k_sw: -0.17640851327775878, phi_a_st: 0.15274737938805957, dphi_il: -0.2527091008735672, bias: 0.5425865526410996}
      stance_knee: {phi_k_st: -0.08085660277381466, dphi_k_st: 0.22788058246397436, bias: 0.0588277796283224}
      swing_knee: {phi_k_sw: 0.14556324730566428, dphi_k_sw: 0.036650950139931124, bias: -0.17311294272657954}
      stance_ankle: {phi_b: -0.10253739177421042, phi_k_st: -0.007081645348362576, phi_a_st: 0.195145460792851, phi_a_sw: 0.10627187351666545, dphi_t_st: -0.0010680336460849975, dphi_il: -0.010464270388442625, dphi_k_st: -0.04250517573167526, dphi_a_st: 0.012671532290449063, dphi_a_sw: 0.03195535581509966, bias: -0.5624724198732451}
      swing_ankle: {phi_a_sw: 0.05535137435196022, dphi_a_sw: -0.11525424311404034, bias: 0.07564874922176987}
      hip_adduction: {phi_a_st: 0.20106320798874072, dphi_a_st: -0.0729953403552336, phi_roll: 0.04109442395521137, phi_yaw: -0.12094146941487721, phi_add: 0.19112876833813933, dphi_roll: 0.22837053304497562, dphi_yaw: 0.03663174288567802, dphi_add: -0.15040395987010455, bias: 0.16181594853414852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8982318719394838, inter_leg: 0.9552931079667966, stance_knee: 0.9619824283091087, swing_knee: 0.8103831450551883, stance_ankle: 1.0735012344355148, swing_ankle: 1.0028383719295024, hip_adduction: 0.8846338062908147}
    pd_gains:
      upper_body: {kp: 36.92624111439536, kd: 1.1517178626175797}
      inter_leg: {kp: 28.112006145330117, kd: 0.27853149309597114}
      stance_knee: {kp: 39.52817669503983, kd: 1.2630277204994602}
      swing_knee: {kp: 2.7892540205030874, kd: 0.06287078171636579}
      stance_ankle: {kp: 34.52333584860998, kd: 0.3859321347420442}
      swing_ankle: {kp: 6.81001872536893, kd: 0.3867608667768378}
      hip_adduction: {kp: 15.419211581472323, kd: 1.0567225103132718}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05054716597904546, phi_a_st: -0.45052146207245836, dphi_b: -0.04096121697999481, dphi_k_st: 0.05820551472673809, dphi_k_sw: -0.013268362147167841, dphi_a_st: 0.09238816027501671, bias: -0.49234763137348636}
      inter_leg: {phi_t_st: 0.020845798360953807, phi_il: 0.041416515062071516, phi_k_st: 0.02406119733547344, phi_k_sw: -0.17675548244356953, phi_a_st: 0.1437691460707876, dphi_il: -0.25347333636411096, bias: 0.5290661694228774}
      stance_knee: {phi_k_st: -0.09064143246466955, dphi_k_st: 0.2320417904888598, bias: 0.08031145840366757}
      swing_knee: {phi_k_sw: 0.15085311732187168, dphi_k_sw: 0.026587240623864916, bias: -0.13460907876280476}
      stance_ankle: {phi_b: -0.07128020073698678, phi_k_st: -0.014237267325136346, phi_a_st: 0.14263163077545798, phi_a_sw: 0.14683615791205093, dphi_t_st: -0.022808872995989674, dphi_il: 0.015822340565270637, dphi_k_st: -0.06788028752103326, dphi_a_st: 0.006799236592861049, dphi_a_sw: 0.015442131577711283, bias: -0.576316647393727}
      swing_ankle: {phi_a_sw: 0.024594067437999634, dphi_a_sw: -0.1459694754387348, bias: 0.08849124888908344}
      hip_adduction: {phi_a_st: 0.1589255459561917, dphi_a_st: -0.05815907864198279, phi_roll: 0.03800024591946513, phi_yaw: -0.0911298393161279, phi_add: 0.16625485572122067, dphi_roll: 0.23938051640874772, dphi_yaw: 0.08486944445315693, dphi_add: -0.12376433130021737, bias: 0.2087170723515029}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.842310355306385, inter_leg: 0.9516102323815017, stance_knee: 0.9957667846106276, swing_knee: 0.8206177028362633, stance_ankle: 1.0909655491225327, swing_ankle: 1.0192762072854404, hip_adduction: 0.8498299096589406}
    pd_gains:
      upper_body: {kp: 36.93428194585567, kd: 1.104198050730741}
      inter_leg: {kp: 28.098180330300583, kd: 0.3098802684132678}
      stance_knee: {kp: 39.59473640320309, kd: 1.3077039266414394}
      swing_knee: {kp: 2.8054596845845383, kd: 0.06760906380193218}
      stance_ankle: {kp: 34.47979937529728, kd: 0.38180016312417875}
      swing_ankle: {kp: 6.85131721072616, kd: 0.3778469871148335}
      hip_adduction: {kp: 15.412382087041824, kd: 1.0498167651075112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04564842824243153, phi_a_st: -0.4517126454567592, dphi_b: -0.026377359334907726, dphi_k_st: 0.1329206236313863, dphi_k_sw: 0.0057780669603797186, dphi_a_st: 0.08353588822778589, bias: -0.49864640906293967}
      inter_leg: {phi_t_st: 0.027112617568850337, phi_il: 0.04861668898441544, phi_k_st: 0.017920818878128762, phi_k_sw: -0.15418555055328295, phi_a_st: 0.14171640482123618, dphi_il: -0.2656380268062426, bias: 0.5411811972020778}
      stance_knee: {phi_k_st: -0.07436277373717938, dphi_k_st: 0.22748764940086755, bias: 0.061443853605931034}
      swing_knee: {phi_k_sw: 0.13961526322926474, dphi_k_sw: 0.050343273160496464, bias: -0.14996423368906317}
      stance_ankle: {phi_b: -0.06455480103492331, phi_k_st: 0.007855175681422945, phi_a_st: 0.15581706480418742, phi_a_sw: 0.1496351526522975, dphi_t_st: -0.00842929352216362, dphi_il: -0.023602917210323864, dphi_k_st: -0.06471919476430987, dphi_a_st: 4.459479828850888e-05, dphi_a_sw: 0.021756692288718363, bias: -0.5543785314731717}
      swing_ankle: {phi_a_sw: 0.036890572459141735, dphi_a_sw: -0.13519909439577937, bias: 0.08377228415852175}
      hip_adduction: {phi_a_st: 0.1693503168502668, dphi_a_st: -0.08300617635344446, phi_roll: 0.05099287770565008, phi_yaw: -0.1243352056368271, phi_add: 0.17153481968534112, dphi_roll: 0.20382935791215534, dphi_yaw: 0.039151049533366344, dphi_add: -0.14274056883554181, bias: 0.17757914907794578}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8396377305793334, inter_leg: 0.9878588099393353, stance_knee: 0.9923989857017602, swing_knee: 0.8115558883334377, stance_ankle: 1.0783979300338544, swing_ankle: 1.0239858331886396, hip_adduction: 0.8318666475706324}
    pd_gains:
      upper_body: {kp: 36.945679730825304, kd: 1.0719530969698188}
      inter_leg: {kp: 28.100542815129966, kd: 0.29466863268345034}
      stance_knee: {kp: 39.578768610656034, kd: 1.3090020592897431}
      swing_knee: {kp: 2.8269907783630353, kd: 0.07210966258308373}
      stance_ankle: {kp: 34.50465403838149, kd: 0.3733355693176981}
      swing_ankle: {kp: 6.871853309152491, kd: 0.3736483112100862}
      hip_adduction: {kp: 15.393405700002377, kd: 1.0431867041264835}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0532511791937885, phi_a_st: -0.42216888109745226, dphi_b: -0.03512876743669726, dphi_k_st: 0.0470969674380812, dphi_k_sw: -0.013364856628136213, dphi_a_st: 0.09172034582232762, bias: -0.4891999329406713}
      inter_leg: {phi_t_st: 0.0345977523959376, phi_il: 0.04515188788821275, phi_k_st: 0.048380551101675766, phi_k_sw: -0.16078890241585894, phi_a_st: 0.15836497409853412, dphi_il: -0.2635061450543458, bias: 0.5315402893685051}
      stance_knee: {phi_k_st: -0.05496764456016696, dphi_k_st: 0.2045072916565389, bias: 0.07120807745871127}
      swing_knee: {phi_k_sw: 0.17244256767205499, dphi_k_sw: 0.042143575056294624, bias: -0.1693976273362034}
      stance_ankle: {phi_b: -0.041350387095519955, phi_k_st: -0.019472498594219713, phi_a_st: 0.1494283799027993, phi_a_sw: 0.11595163710127175, dphi_t_st: -0.005239174534842062, dphi_il: 0.007302469971929172, dphi_k_st: -0.13593726887874613, dphi_a_st: -0.0015276848818797364, dphi_a_sw: 0.029895421168206846, bias: -0.5468821716458849}
      swing_ankle: {phi_a_sw: 0.028424786374573657, dphi_a_sw: -0.15113696031189025, bias: 0.10417647803610618}
      hip_adduction: {phi_a_st: 0.1789273319898211, dphi_a_st: -0.06998862658997014, phi_roll: 0.04909261041268705, phi_yaw: -0.11224416578268757, phi_add: 0.18571213696433717, dphi_roll: 0.21919852039267895, dphi_yaw: 0.06622824875808075, dphi_add: -0.12012831645451455, bias: 0.17730850652602298}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8886986250688645, inter_leg: 0.9508349858928051, stance_knee: 0.9973410362244531, swing_knee: 0.8141428241996042, stance_ankle: 1.079527945692039, swing_ankle: 1.0196306507063047, hip_adduction: 0.9134934393605753}
    pd_gains:
      upper_body: {kp: 36.8882093825882, kd: 1.1217730964116763}
      inter_leg: {kp: 28.105281133669216, kd: 0.2700229793704831}
      stance_knee: {kp: 39.57732449661278, kd: 1.2677414941987921}
      swing_knee: {kp: 2.7889260216239724, kd: 0.0696200403441767}
      stance_ankle: {kp: 34.49106687470023, kd: 0.3944836847665859}
      swing_ankle: {kp: 6.87038418570485, kd: 0.3486959563583914}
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
      upper_body: {phi_b: 0.0623753681097607, phi_a_st: -0.439097915797797, dphi_b: -0.0645981572419863, dphi_k_st: 0.0869253399389366, dphi_k_sw: -0.005625991430962055, dphi_a_st: 0.07458617510685049, bias: -0.5106834026012126}
      inter_leg: {phi_t_st: 0.03447386914734068, phi_il: 0.06753062747142913, phi_k_st: 0.022153080286020494, phi_k_sw: -0.12925173130886514, phi_a_st: 0.1377802062814363, dphi_il: -0.2574519988108733, bias: 0.5247982477299941}
      stance_knee: {phi_k_st: -0.07979622312802652, dphi_k_st: 0.23953757360844874, bias: 0.0742507261345405}
      swing_knee: {phi_k_sw: 0.1501740706140248, dphi_k_sw: 0.057375063214423906, bias: -0.18102982209621357}
      stance_ankle: {phi_b: -0.07460856399294909, phi_k_st: -0.007016692832865892, phi_a_st: 0.1746756584983602, phi_a_sw: 0.1159254103899657, dphi_t_st: -0.007930724765019758, dphi_il: -0.024401344173112523, dphi_k_st: -0.12205745174798512, dphi_a_st: 0.011800667614330927, dphi_a_sw: 0.01765741668246753, bias: -0.5775324754348502}
      swing_ankle: {phi_a_sw: 0.0935961112352642, dphi_a_sw: -0.12343028980826197, bias: 0.07058118534453375}
      hip_adduction: {phi_a_st: 0.16447477223885848, dphi_a_st: -0.060832522410775546, phi_roll: 0.059601434334424164, phi_yaw: -0.10028019032813758, phi_add: 0.1838334508330661, dphi_roll: 0.21624598750908638, dphi_yaw: 0.06927471217217734, dphi_add: -0.13513400002829604, bias: 0.1570887273384022}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9100557312489165, inter_leg: 0.9459827155911246, stance_knee: 0.9915843931780245, swing_knee: 0.8112240655433497, stance_ankle: 1.0833364547979607, swing_ankle: 1.0091582844863807, hip_adduction: 0.8816086585696422}
    pd_gains:
      upper_body: {kp: 36.907270218857214, kd: 1.1480818376117456}
      inter_leg: {kp: 28.099813437438964, kd: 0.3058440549093823}
      stance_knee: {kp: 39.529493818967254, kd: 1.315032847094425}
      swing_knee: {kp: 2.8228140571572187, kd: 0.065052138190213}
      stance_ankle: {kp: 34.47774793207849, kd: 0.38045971704112996}
      swing_ankle: {kp: 6.810545341747062, kd: 0.377162316062315}
      hip_adduction: {kp: 15.419018786173064, kd: 1.0084377693137794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06146135451862808, phi_a_st: -0.4532646489970804, dphi_b: -0.03618445273079106, dphi_k_st: 0.038310378134331344, dphi_k_sw: 0.010437881929186273, dphi_a_st: 0.0634136993504207, bias: -0.4882755904605659}
      inter_leg: {phi_t_st: 0.028216983583004743, phi_il: 0.04783363077044626, phi_k_st: 0.029884569722083826, phi_k_sw: -0.17418108258468223, phi_a_st: 0.1449506066326053, dphi_il: -0.25690415669475974, bias: 0.5472542985226921}
      stance_knee: {phi_k_st: -0.0997161748545706, dphi_k_st: 0.21828830789093262, bias: 0.04791053325264589}
      swing_knee: {phi_k_sw: 0.14381223530608434, dphi_k_sw: 0.033294907196537396, bias: -0.18191545029600303}
      stance_ankle: {phi_b: -0.09861671567659387, phi_k_st: -0.0015791262848906971, phi_a_st: 0.20487060411189412, phi_a_sw: 0.14415568497304515, dphi_t_st: 0.02332286915088045, dphi_il: -0.010544849383071875, dphi_k_st: -0.049121399693792, dphi_a_st: 0.0028481933104284782, dphi_a_sw: 0.018224849750712563, bias: -0.5874267590573247}
      swing_ankle: {phi_a_sw: 0.08773985593297648, dphi_a_sw: -0.13656821851122883, bias: 0.08163441228065713}
      hip_adduction: {phi_a_st: 0.1917179486053845, dphi_a_st: -0.08251071609553232, phi_roll: 0.04722706042292845, phi_yaw: -0.10475413181150774, phi_add: 0.1639027750939657, dphi_roll: 0.22110745425505748, dphi_yaw: 0.04747134584915465, dphi_add: -0.15683685820880813, bias: 0.19096545842628332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8697088346435666, inter_leg: 0.9646176127542094, stance_knee: 0.9823540522646166, swing_knee: 0.8081459093255716, stance_ankle: 1.0785961252449436, swing_ankle: 1.036936637875425, hip_adduction: 0.8796649641821701}
    pd_gains:
      upper_body: {kp: 36.900547217767034, kd: 1.1333672813397633}
      inter_leg: {kp: 28.091620754738344, kd: 0.30914655995215773}
      stance_knee: {kp: 39.579152492559665, kd: 1.3120543630614596}
      swing_knee: {kp: 2.792349170028685, kd: 0.07061210852797653}
      stance_ankle: {kp: 34.48906607137507, kd: 0.3810693958859345}
      swing_ankle: {kp: 6.818987654447888, kd: 0.3530237573118102}
      hip_adduction: {kp: 15.423441954655834, kd: 1.0579553874636984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.44528197041824663, dphi_b: -0.016735172369549117, dphi_k_st: 0.12282127417681517, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.06379109522167302, bias: -0.4945794092993742}
      inter_leg: {phi_t_st: 0.030162216653686458, phi_il: 0.06439643341239383, phi_k_st: 0.00790727848908671, phi_k_sw: -0.13387769539534672, phi_a_st: 0.14903855368417385, dphi_il: -0.25637127078155925, bias: 0.5444472176165643}
      stance_knee: {phi_k_st: -0.071466679600856, dphi_k_st: 0.2259009470340143, bias: 0.05919034179979216}
      swing_knee: {phi_k_sw: 0.14362708104188798, dphi_k_sw: 0.06098628421843148, bias: -0.1887742303738872}
      stance_ankle: {phi_b: -0.06968991860045633, phi_k_st: -0.005474711530903814, phi_a_st: 0.15508588761742964, phi_a_sw: 0.10635048970941603, dphi_t_st: 0.015601025336422884, dphi_il: -0.021581121045112128, dphi_k_st: -0.05008380310356191, dphi_a_st: 0.004761339056053983, dphi_a_sw: 0.006368557471311102, bias: -0.5759835565534142}
      swing_ankle: {phi_a_sw: 0.026077813529384798, dphi_a_sw: -0.11762249986209256, bias: 0.06610288378747217}
      hip_adduction: {phi_a_st: 0.1679409936130585, dphi_a_st: -0.07150009954778162, phi_roll: 0.04534553835534226, phi_yaw: -0.11176826010756363, phi_add: 0.19085468238245235, dphi_roll: 0.21168412712413953, dphi_yaw: 0.03953928055632425, dphi_add: -0.1577305949892474, bias: 0.1652279075341829}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8298348806712241, inter_leg: 0.9706499996395341, stance_knee: 0.9753096986659392, swing_knee: 0.8105789134959612, stance_ankle: 1.088623352058417, swing_ankle: 1.0123420903659897, hip_adduction: 0.8843314477464869}
    pd_gains:
      upper_body: {kp: 36.92173943901486, kd: 1.141188625495099}
      inter_leg: {kp: 28.09936802119442, kd: 0.2693184345225881}
      stance_knee: {kp: 39.578030496162846, kd: 1.2871680499537796}
      swing_knee: {kp: 2.766486597950988, kd: 0.0736339729972149}
      stance_ankle: {kp: 34.532980676724705, kd: 0.3890859735607056}
      swing_ankle: {kp: 6.880515576806488, kd: 0.3629285549220183}
      hip_adduction: {kp: 15.393538270484614, kd: 1.034976786172274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05080550951149702, phi_a_st: -0.4141380430648116, dphi_b: -0.039539877675184736, dphi_k_st: 0.06897010089726212, dphi_k_sw: 0.0035921567990511273, dphi_a_st: 0.09038858228113791, bias: -0.5147129105960714}
      inter_leg: {phi_t_st: 0.03826437695845405, phi_il: 0.04452688819381671, phi_k_st: 0.024235222766467047, phi_k_sw: -0.14424546007641526, phi_a_st: 0.15097574249082538, dphi_il: -0.2609549971908767, bias: 0.5367808095862105}
      stance_knee: {phi_k_st: -0.06826986642225609, dphi_k_st: 0.23846278654408035, bias: 0.07871307934153736}
      swing_knee: {phi_k_sw: 0.15113167562370497, dphi_k_sw: 0.03459251641995718, bias: -0.1653793195911534}
      stance_ankle: {phi_b: -0.054402575726979735, phi_k_st: -0.006640497488059635, phi_a_st: 0.14958561112859908, phi_a_sw: 0.10410216367517819, dphi_t_st: -0.005541263183103027, dphi_il: -0.0256187362652054, dphi_k_st: -0.0502698650077673, dphi_a_st: 0.015259607340879848, dphi_a_sw: 0.031670683182512545, bias: -0.5630922741241705}
      swing_ankle: {phi_a_sw: 0.05749079476534293, dphi_a_sw: -0.1272980261655485, bias: 0.09197488587979931}
      hip_adduction: {phi_a_st: 0.14648529521999232, dphi_a_st: -0.06461126936386852, phi_roll: 0.042312647035599796, phi_yaw: -0.10830202079346712, phi_add: 0.18227943639023692, dphi_roll: 0.21850608373699842, dphi_yaw: 0.04697119774555767, dphi_add: -0.14751483408765886, bias: 0.17719211826153117}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.865038347729965, inter_leg: 0.9706499996395341, stance_knee: 0.9938736402466957, swing_knee: 0.8023516603730425, stance_ankle: 1.0968582451067816, swing_ankle: 1.0181618812411417, hip_adduction: 0.8843314477464869}
    pd_gains:
      upper_body: {kp: 36.91248271179276, kd: 1.1153499862539349}
      inter_leg: {kp: 28.125072051887578, kd: 0.28733250793794013}
      stance_knee: {kp: 39.578030496162846, kd: 1.269591562231029}
      swing_knee: {kp: 2.8193628682658973, kd: 0.054693291117715016}
      stance_ankle: {kp: 34.532980676724705, kd: 0.3790331721567877}
      swing_ankle: {kp: 6.855386212341261, kd: 0.3821242205250137}
      hip_adduction: {kp: 15.412009001878776, kd: 1.019424742782092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06219269087024155, phi_a_st: -0.4141380430648116, dphi_b: -0.03819076290698368, dphi_k_st: 0.05258980539378337, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.09038858228113791, bias: -0.4929546207863487}
      inter_leg: {phi_t_st: 0.023549054910540122, phi_il: 0.045036123802155485, phi_k_st: 0.03572248911448624, phi_k_sw: -0.17150188077292372, phi_a_st: 0.15097574249082538, dphi_il: -0.2698282643746756, bias: 0.5367808095862105}
      stance_knee: {phi_k_st: -0.10319939177271117, dphi_k_st: 0.23347948869193882, bias: 0.07871307934153736}
      swing_knee: {phi_k_sw: 0.1781700064072264, dphi_k_sw: 0.04499965157850454, bias: -0.17928595205457662}
      stance_ankle: {phi_b: -0.06509238386414803, phi_k_st: -0.018659403383059707, phi_a_st: 0.152596790203192, phi_a_sw: 0.1447398867004237, dphi_t_st: -0.005541263183103027, dphi_il: -0.0256187362652054, dphi_k_st: -0.07612632164993798, dphi_a_st: -0.011233007212608758, dphi_a_sw: 0.03840997684270464, bias: -0.5786808602740134}
      swing_ankle: {phi_a_sw: 0.08347161301040645, dphi_a_sw: -0.1286617789380789, bias: 0.07099700968318341}
      hip_adduction: {phi_a_st: 0.14648529521999232, dphi_a_st: -0.06461126936386852, phi_roll: 0.042312647035599796, phi_yaw: -0.09140868528788741, phi_add: 0.1592888181397741, dphi_roll: 0.22490236037168596, dphi_yaw: 0.04697119774555767, dphi_add: -0.14248597491773876, bias: 0.17719211826153117}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8711549201377372, inter_leg: 0.9671677319901898, stance_knee: 0.9763886439782538, swing_knee: 0.7970318263440588, stance_ankle: 1.093518596078464, swing_ankle: 1.029898980694642, hip_adduction: 0.8806091385653669}
    pd_gains:
      upper_body: {kp: 36.91481917889787, kd: 1.1438293148610403}
      inter_leg: {kp: 28.11434083118814, kd: 0.27381206837338706}
      stance_knee: {kp: 39.57817502872947, kd: 1.296400610143679}
      swing_knee: {kp: 2.797420313503849, kd: 0.06872046973662214}
      stance_ankle: {kp: 34.454443790032165, kd: 0.3714119318353017}
      swing_ankle: {kp: 6.880950309716659, kd: 0.35506937000527317}
      hip_adduction: {kp: 15.398826102054842, kd: 1.0361616294408234}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05881032806044534, phi_a_st: -0.4571782383703823, dphi_b: -0.03221035059364508, dphi_k_st: 0.07092984454754163, dphi_k_sw: -0.005397267321123075, dphi_a_st: 0.06752997788452149, bias: -0.5316178151632375}
      inter_leg: {phi_t_st: 0.017429464579651104, phi_il: 0.07452231544914102, phi_k_st: 0.02294717266430374, phi_k_sw: -0.14873817617055204, phi_a_st: 0.1365701730331419, dphi_il: -0.26700491522758685, bias: 0.5422995020629198}
      stance_knee: {phi_k_st: -0.08324939668808658, dphi_k_st: 0.16946414546639907, bias: 0.09646887006095752}
      swing_knee: {phi_k_sw: 0.14972179769860697, dphi_k_sw: 0.04658883143283257, bias: -0.16307793403851964}
      stance_ankle: {phi_b: -0.06423257949330143, phi_k_st: -0.017848969950796496, phi_a_st: 0.15206344803661648, phi_a_sw: 0.16204972770844236, dphi_t_st: 0.00047377325453070926, dphi_il: 0.023556792707157333, dphi_k_st: -0.12053273131301907, dphi_a_st: -0.015327028079860038, dphi_a_sw: 0.008106124244891245, bias: -0.5800064580853475}
      swing_ankle: {phi_a_sw: 0.05663013877774515, dphi_a_sw: -0.12378965272153337, bias: 0.08263857020954087}
      hip_adduction: {phi_a_st: 0.14816322095946713, dphi_a_st: -0.06772419762164007, phi_roll: 0.0450058808012102, phi_yaw: -0.10206420586824823, phi_add: 0.1417292436546593, dphi_roll: 0.21623832980935487, dphi_yaw: 0.051207947343376546, dphi_add: -0.14565524278099384, bias: 0.15995480559911837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8552075741604483, inter_leg: 0.947167219683981, stance_knee: 0.989866522110969, swing_knee: 0.8145379924408157, stance_ankle: 1.076528450764966, swing_ankle: 1.0285149242484297, hip_adduction: 0.8531659799212947}
    pd_gains:
      upper_body: {kp: 36.93306076859004, kd: 1.061064155661245}
      inter_leg: {kp: 28.098617468775306, kd: 0.28432478847505616}
      stance_knee: {kp: 39.56135981947613, kd: 1.3094108570219687}
      swing_knee: {kp: 2.809702186268496, kd: 0.0684078252413467}
      stance_ankle: {kp: 34.50028282648637, kd: 0.38807273573564577}
      swing_ankle: {kp: 6.8736919808456705, kd: 0.3856356931185374}
      hip_adduction: {kp: 15.396409114221576, kd: 1.0373105450354831}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04921133339895544, phi_a_st: -0.42788641879751216, dphi_b: -0.04416106739692004, dphi_k_st: 0.05032777771205449, dphi_k_sw: 0.01912142117774026, dphi_a_st: 0.07908372867737473, bias: -0.4981282033403635}
      inter_leg: {phi_t_st: 0.04449969593520851, phi_il: 0.03605137262420486, phi_k_st: 0.03460606028073649, phi_k_sw: -0.15921748672996283, phi_a_st: 0.1535238762131322, dphi_il: -0.2761200603525801, bias: 0.5143598180887589}
      stance_knee: {phi_k_st: -0.06138474650690643, dphi_k_st: 0.22134703093382774, bias: 0.06490788184305787}
      swing_knee: {phi_k_sw: 0.1609166167858792, dphi_k_sw: 0.03712081783593299, bias: -0.1422486402225022}
      stance_ankle: {phi_b: -0.05191661242535158, phi_k_st: -0.0033286766133520857, phi_a_st: 0.15326958695725365, phi_a_sw: 0.1456827407088771, dphi_t_st: -0.005553772972438005, dphi_il: -0.003531976360019392, dphi_k_st: -0.13811783691836257, dphi_a_st: 0.007182406108529616, dphi_a_sw: 0.024091928574120472, bias: -0.5524385824301955}
      swing_ankle: {phi_a_sw: 0.0419838120506597, dphi_a_sw: -0.15634220510942357, bias: 0.0986892669097678}
      hip_adduction: {phi_a_st: 0.17612124078704808, dphi_a_st: -0.08993153751041129, phi_roll: 0.045570157086814694, phi_yaw: -0.10305601499256442, phi_add: 0.17777291434319084, dphi_roll: 0.21938121267115385, dphi_yaw: 0.06566190489746934, dphi_add: -0.12164177695339878, bias: 0.1754614028595722}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8313322580432874, inter_leg: 0.9663305865848882, stance_knee: 0.9685873269865605, swing_knee: 0.8320263093172033, stance_ankle: 1.090859484258952, swing_ankle: 1.020361142491945, hip_adduction: 0.8900532194330322}
    pd_gains:
      upper_body: {kp: 36.92391454689895, kd: 1.1404097951495238}
      inter_leg: {kp: 28.100254998702216, kd: 0.2680402065544178}
      stance_knee: {kp: 39.57712303896797, kd: 1.288598100620228}
      swing_knee: {kp: 2.7595848007666635, kd: 0.07696536981970352}
      stance_ankle: {kp: 34.44505073295354, kd: 0.3814562379161504}
      swing_ankle: {kp: 6.879803134386149, kd: 0.3661625590523677}
      hip_adduction: {kp: 15.396323848519218, kd: 1.0327926495060182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04498580717290725, phi_a_st: -0.4662551181746861, dphi_b: -0.03879737448783051, dphi_k_st: 0.06630964662941795, dphi_k_sw: 0.002013730016259655, dphi_a_st: 0.06590967936191484, bias: -0.5013874567563658}
      inter_leg: {phi_t_st: 0.047725634069387075, phi_il: 0.046156985172622476, phi_k_st: 0.028239077432664437, phi_k_sw: -0.14908982992878186, phi_a_st: 0.15638803002630816, dphi_il: -0.25721096267563737, bias: 0.5368301721333171}
      stance_knee: {phi_k_st: -0.07131586693971767, dphi_k_st: 0.23984329729596285, bias: 0.07531709771768408}
      swing_knee: {phi_k_sw: 0.1540565080750192, dphi_k_sw: 0.03146428740843784, bias: -0.1562811695362421}
      stance_ankle: {phi_b: -0.06374424895316075, phi_k_st: -0.003938495327719218, phi_a_st: 0.14942445573663532, phi_a_sw: 0.16979947233064077, dphi_t_st: -0.010197891968787592, dphi_il: 0.003429569724391091, dphi_k_st: -0.14777058103447754, dphi_a_st: 0.01844663579054882, dphi_a_sw: 0.03895941843056867, bias: -0.5504787299045709}
      swing_ankle: {phi_a_sw: 0.02173242056209458, dphi_a_sw: -0.11428960731294797, bias: 0.0878272804338231}
      hip_adduction: {phi_a_st: 0.14944565945722157, dphi_a_st: -0.06918915299711427, phi_roll: 0.05319799457997777, phi_yaw: -0.10487773558020792, phi_add: 0.18807097152666952, dphi_roll: 0.23557210828635605, dphi_yaw: 0.06036671897188656, dphi_add: -0.14122896124319417, bias: 0.18168891427916142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8615481683143369, inter_leg: 0.9909511700596152, stance_knee: 0.9766530369139765, swing_knee: 0.8014498303179958, stance_ankle: 1.0769023221697849, swing_ankle: 1.0261103206232747, hip_adduction: 0.8888471502706428}
    pd_gains:
      upper_body: {kp: 36.91996596666694, kd: 1.1028521155781483}
      inter_leg: {kp: 28.10364773438439, kd: 0.2923625870485312}
      stance_knee: {kp: 39.59213341967876, kd: 1.2925396226594437}
      swing_knee: {kp: 2.796343428004763, kd: 0.047513213840728506}
      stance_ankle: {kp: 34.47852030785244, kd: 0.4143913836280622}
      swing_ankle: {kp: 6.852675149740583, kd: 0.3437972426816382}
      hip_adduction: {kp: 15.413779444028394, kd: 1.0185508222057384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05437284956910607, phi_a_st: -0.4577997620716078, dphi_b: -0.038606411045383295, dphi_k_st: 0.12009050315782761, dphi_k_sw: 0.003125897395512731, dphi_a_st: 0.09426752587224217, bias: -0.505777372075305}
      inter_leg: {phi_t_st: 0.017351169276005076, phi_il: 0.02847379992178782, phi_k_st: 0.009530304822621271, phi_k_sw: -0.13039977949638967, phi_a_st: 0.14428896817553627, dphi_il: -0.2608449968095832, bias: 0.5227030996589144}
      stance_knee: {phi_k_st: -0.05832915312382429, dphi_k_st: 0.22547698490329188, bias: 0.05784954887172243}
      swing_knee: {phi_k_sw: 0.15317165302461253, dphi_k_sw: 0.06356556957002517, bias: -0.14377244732087985}
      stance_ankle: {phi_b: -0.07214183196926262, phi_k_st: -0.005905963413920483, phi_a_st: 0.17176749444293973, phi_a_sw: 0.150865344636294, dphi_t_st: 0.009978371887054503, dphi_il: -0.022840672182549517, dphi_k_st: -0.1175257587506785, dphi_a_st: -0.005660445386902724, dphi_a_sw: 0.017865884714500783, bias: -0.5877398501569997}
      swing_ankle: {phi_a_sw: 0.040080049901264264, dphi_a_sw: -0.1351421438947867, bias: 0.10478119362783951}
      hip_adduction: {phi_a_st: 0.1760531398650781, dphi_a_st: -0.07323813894128108, phi_roll: 0.04606849496720014, phi_yaw: -0.1103745209567386, phi_add: 0.1644577158079448, dphi_roll: 0.24555622414753245, dphi_yaw: 0.06515335515702246, dphi_add: -0.12926740302437104, bias: 0.21971382018717003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8467591998515371, inter_leg: 0.9802833526101106, stance_knee: 0.9953500229877194, swing_knee: 0.8208998130789068, stance_ankle: 1.0866483100097304, swing_ankle: 1.022380312910525, hip_adduction: 0.8945722809349422}
    pd_gains:
      upper_body: {kp: 36.919561280241105, kd: 1.1433510172442722}
      inter_leg: {kp: 28.100578941337805, kd: 0.30400137070589217}
      stance_knee: {kp: 39.57340135048983, kd: 1.2849530948216814}
      swing_knee: {kp: 2.8212829603534066, kd: 0.07195062692878072}
      stance_ankle: {kp: 34.469260693543276, kd: 0.36377974932679885}
      swing_ankle: {kp: 6.857862544287086, kd: 0.4041880952925695}
      hip_adduction: {kp: 15.409442871859468, kd: 1.0414510650829427}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06251160423538518, phi_a_st: -0.44869439263122757, dphi_b: -0.03171710340988032, dphi_k_st: 0.04629955553288037, dphi_k_sw: -0.01785467427153894, dphi_a_st: 0.09295013820145177, bias: -0.5047730239071943}
      inter_leg: {phi_t_st: 0.012943361291638257, phi_il: 0.055127649433381935, phi_k_st: 0.04594387833967932, phi_k_sw: -0.15738513116405473, phi_a_st: 0.13230373300898218, dphi_il: -0.2527210047789175, bias: 0.5314077666789542}
      stance_knee: {phi_k_st: -0.05752225203754905, dphi_k_st: 0.2107407652554262, bias: 0.05388945491425993}
      swing_knee: {phi_k_sw: 0.17181372223680846, dphi_k_sw: 0.017148564401195165, bias: -0.14770189413671495}
      stance_ankle: {phi_b: -0.08773810469955136, phi_k_st: -0.007229793101944669, phi_a_st: 0.18228617147184709, phi_a_sw: 0.11633574404851867, dphi_t_st: -0.01446327447407511, dphi_il: -0.0011929407460928316, dphi_k_st: -0.056621464219748986, dphi_a_st: -0.003376073381213629, dphi_a_sw: 0.009633534063645182, bias: -0.5758829508055511}
      swing_ankle: {phi_a_sw: 0.0395002160038119, dphi_a_sw: -0.1513612823614482, bias: 0.07111907953099374}
      hip_adduction: {phi_a_st: 0.18782014875466507, dphi_a_st: -0.06524577364017813, phi_roll: 0.04069770131339436, phi_yaw: -0.1134919429843709, phi_add: 0.16519264329441208, dphi_roll: 0.2286765176378457, dphi_yaw: 0.08202345767640566, dphi_add: -0.13015486544273164, bias: 0.18132728405198054}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8742046103603842, inter_leg: 0.9581962985118333, stance_knee: 0.9894492548428746, swing_knee: 0.8126933792067106, stance_ankle: 1.080065596152773, swing_ankle: 1.0344253612799226, hip_adduction: 0.8807403770290639}
    pd_gains:
      upper_body: {kp: 36.90094161713871, kd: 1.142126503804717}
      inter_leg: {kp: 28.11442521026379, kd: 0.29093325709332224}
      stance_knee: {kp: 39.57403163647388, kd: 1.303665360525715}
      swing_knee: {kp: 2.7884136399040282, kd: 0.07531349820853227}
      stance_ankle: {kp: 34.48071225787121, kd: 0.3852563024983165}
      swing_ankle: {kp: 6.822167098811358, kd: 0.36637890472702395}
      hip_adduction: {kp: 15.416126688798778, kd: 1.0212112827944548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05369400872250447, phi_a_st: -0.4411297599100882, dphi_b: -0.028238725244104704, dphi_k_st: 0.0651599226146751, dphi_k_sw: 0.00694476093906644, dphi_a_st: 0.06581194905393548, bias: -0.48587093773809303}
      inter_leg: {phi_t_st: 0.028381700529920388, phi_il: 0.039787903942282155, phi_k_st: 0.02415347123696278, phi_k_sw: -0.15595177124637524, phi_a_st: 0.15207968164321936, dphi_il: -0.25640489949863626, bias: 0.5463042009112028}
      stance_knee: {phi_k_st: -0.07944077836079451, dphi_k_st: 0.22694114083841913, bias: 0.05582147306223916}
      swing_knee: {phi_k_sw: 0.14666746009105405, dphi_k_sw: 0.059013853331457415, bias: -0.1430207925528853}
      stance_ankle: {phi_b: -0.054231314001843806, phi_k_st: -0.023913015005450594, phi_a_st: 0.14861806946593048, phi_a_sw: 0.10094472518340943, dphi_t_st: 0.018570190646566974, dphi_il: -0.018869247996771317, dphi_k_st: -0.11586686119784831, dphi_a_st: 0.010413996224808124, dphi_a_sw: 0.03424309071756913, bias: -0.5596545941443292}
      swing_ankle: {phi_a_sw: 0.050431596687398605, dphi_a_sw: -0.11837310277291332, bias: 0.0775640302837852}
      hip_adduction: {phi_a_st: 0.1922949672547753, dphi_a_st: -0.0740225893101967, phi_roll: 0.04122620732135693, phi_yaw: -0.11733772471399259, phi_add: 0.19016410648859872, dphi_roll: 0.22532795038574627, dphi_yaw: 0.03942259797118643, dphi_add: -0.1494703920643425, bias: 0.16595028277704857}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8841444995566334, inter_leg: 0.9664313521980696, stance_knee: 0.9966930278495195, swing_knee: 0.7959257796187872, stance_ankle: 1.0866415114183183, swing_ankle: 1.0335890946537398, hip_adduction: 0.8890199281967195}
    pd_gains:
      upper_body: {kp: 36.9058103734818, kd: 1.100354665035721}
      inter_leg: {kp: 28.09681500627224, kd: 0.31321334232242765}
      stance_knee: {kp: 39.57883991147354, kd: 1.292385987142673}
      swing_knee: {kp: 2.807982306784394, kd: 0.06958185088894434}
      stance_ankle: {kp: 34.45691518813568, kd: 0.3603172322429882}
      swing_ankle: {kp: 6.880692595075442, kd: 0.34543549752065367}
      hip_adduction: {kp: 15.40077409284925, kd: 1.028198402255737}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052025438032568476, phi_a_st: -0.4587577277592661, dphi_b: -0.0347257470246797, dphi_k_st: 0.06859995033591139, dphi_k_sw: 0.007224037274023029, dphi_a_st: 0.06631564287708101, bias: -0.4939871414861449}
      inter_leg: {phi_t_st: 0.011392134883774828, phi_il: 0.07880312192927878, phi_k_st: 0.02970189930515993, phi_k_sw: -0.12531708084117402, phi_a_st: 0.14621856905924024, dphi_il: -0.256886098956238, bias: 0.5418818663354467}
      stance_knee: {phi_k_st: -0.08871478043202691, dphi_k_st: 0.2133662625810218, bias: 0.09718463320099861}
      swing_knee: {phi_k_sw: 0.14576934432914185, dphi_k_sw: 0.052268106657872564, bias: -0.19406565600709239}
      stance_ankle: {phi_b: -0.05395211398462019, phi_k_st: 0.0023356828711035785, phi_a_st: 0.1504498550573865, phi_a_sw: 0.15308159327790222, dphi_t_st: -0.004330542786757371, dphi_il: -0.015578923670970293, dphi_k_st: -0.12347369721952764, dphi_a_st: -0.010803109667154262, dphi_a_sw: -0.00635203810290548, bias: -0.5760990589947188}
      swing_ankle: {phi_a_sw: 0.06362730978696292, dphi_a_sw: -0.12201158055188743, bias: 0.05530048164264774}
      hip_adduction: {phi_a_st: 0.16871637384052038, dphi_a_st: -0.0538011591104142, phi_roll: 0.05341186938476122, phi_yaw: -0.11707258608422252, phi_add: 0.16238567155117986, dphi_roll: 0.22821907827379204, dphi_yaw: 0.06398042018453827, dphi_add: -0.1566336647501973, bias: 0.1591711080040462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9073914436827545, inter_leg: 0.9575698450224125, stance_knee: 0.9701799050984358, swing_knee: 0.802643630157349, stance_ankle: 1.0776432407528007, swing_ankle: 1.0103950900306402, hip_adduction: 0.8853521783440587}
    pd_gains:
      upper_body: {kp: 36.906147190137816, kd: 1.059227750543859}
      inter_leg: {kp: 28.118494969298883, kd: 0.2807704710129405}
      stance_knee: {kp: 39.51017575685814, kd: 1.3078070738467007}
      swing_knee: {kp: 2.798291780717996, kd: 0.06702378368884}
      stance_ankle: {kp: 34.47724278053702, kd: 0.36335084805979645}
      swing_ankle: {kp: 6.87401191979782, kd: 0.35149081706001833}
      hip_adduction: {kp: 15.404886296348554, kd: 1.0473773774943351}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05203713168948354, phi_a_st: -0.38065903574845855, dphi_b: -0.036935288505170964, dphi_k_st: 0.04528416236083573, dphi_k_sw: 0.006292865149129596, dphi_a_st: 0.0776590378827058, bias: -0.5042203318147639}
      inter_leg: {phi_t_st: 0.02506504277740597, phi_il: 0.03875010063843007, phi_k_st: 0.027305907886148104, phi_k_sw: -0.16367288651684325, phi_a_st: 0.14702472462594895, dphi_il: -0.25823973263867234, bias: 0.5188560255096717}
      stance_knee: {phi_k_st: -0.06114251520564183, dphi_k_st: 0.22429631363162641, bias: 0.07580695619098132}
      swing_knee: {phi_k_sw: 0.15386093510894042, dphi_k_sw: 0.036964108208638345, bias: -0.1461662875651669}
      stance_ankle: {phi_b: -0.12160925964479066, phi_k_st: -0.021236585152338953, phi_a_st: 0.1767236026338653, phi_a_sw: 0.14021388622558992, dphi_t_st: 0.028364527484440474, dphi_il: 0.0036794617453542525, dphi_k_st: -0.07881949358766552, dphi_a_st: -0.008108643697122437, dphi_a_sw: 0.03487930202497324, bias: -0.5735196609288423}
      swing_ankle: {phi_a_sw: 0.04464802618158378, dphi_a_sw: -0.12263529309735065, bias: 0.10297946516792311}
      hip_adduction: {phi_a_st: 0.18880801682544968, dphi_a_st: -0.04922072444516224, phi_roll: 0.050906748655395906, phi_yaw: -0.09503442153773611, phi_add: 0.15596399308459932, dphi_roll: 0.22433757492737988, dphi_yaw: 0.06826511813004463, dphi_add: -0.15125827250145038, bias: 0.21977981123982868}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8649973710771982, inter_leg: 0.9448678857954925, stance_knee: 0.9825343246390523, swing_knee: 0.8298743271567146, stance_ankle: 1.0906259086286865, swing_ankle: 1.0251823434760048, hip_adduction: 0.8781751304516777}
    pd_gains:
      upper_body: {kp: 36.89743717501797, kd: 1.0350589441662847}
      inter_leg: {kp: 28.10309307586626, kd: 0.28911221909241}
      stance_knee: {kp: 39.528243023124865, kd: 1.3102938603878562}
      swing_knee: {kp: 2.767022334680722, kd: 0.07590963144990547}
      stance_ankle: {kp: 34.50429719030111, kd: 0.38256866891168495}
      swing_ankle: {kp: 6.872028596224847, kd: 0.35386932841441177}
      hip_adduction: {kp: 15.430830402953942, kd: 1.0195587434219222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05495421573626695, phi_a_st: -0.4562898892591389, dphi_b: -0.0383628885207222, dphi_k_st: 0.14211620206033915, dphi_k_sw: 0.0012980051223517156, dphi_a_st: 0.08219764062123351, bias: -0.5069941612784109}
      inter_leg: {phi_t_st: 0.039578877965368374, phi_il: 0.023589060964380962, phi_k_st: 0.0346977488779019, phi_k_sw: -0.14676333209238654, phi_a_st: 0.1506988508017495, dphi_il: -0.2575983758697249, bias: 0.5367629138187313}
      stance_knee: {phi_k_st: -0.058708261359873073, dphi_k_st: 0.22706463601468255, bias: 0.05118897917870606}
      swing_knee: {phi_k_sw: 0.1487009761592829, dphi_k_sw: 0.034282525631373184, bias: -0.18578103925636164}
      stance_ankle: {phi_b: -0.08105011586856865, phi_k_st: -0.0128901116259364, phi_a_st: 0.15750061526915218, phi_a_sw: 0.13953081914885945, dphi_t_st: 0.002646466588055136, dphi_il: -0.010407107074145133, dphi_k_st: -0.11176069154713601, dphi_a_st: -0.011534820355690454, dphi_a_sw: 0.027287676033885395, bias: -0.5608460391699496}
      swing_ankle: {phi_a_sw: 0.037841004802466924, dphi_a_sw: -0.1207929784551948, bias: 0.06398460485643367}
      hip_adduction: {phi_a_st: 0.17945443383593337, dphi_a_st: -0.0463091849130663, phi_roll: 0.06310898591115731, phi_yaw: -0.10429288669204383, phi_add: 0.15731449580329168, dphi_roll: 0.2366067735270056, dphi_yaw: 0.061075365341881085, dphi_add: -0.13219876227100277, bias: 0.1854214326799361}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.865038347729965, inter_leg: 0.9706499996395341, stance_knee: 0.9970397883815941, swing_knee: 0.8105789134959612, stance_ankle: 1.0968582451067816, swing_ankle: 1.0178610484662018, hip_adduction: 0.8843314477464869}
    pd_gains:
      upper_body: {kp: 36.92863786881003, kd: 1.0746339092977262}
      inter_leg: {kp: 28.11402348070137, kd: 0.28733250793794013}
      stance_knee: {kp: 39.578030496162846, kd: 1.2708237827176625}
      swing_knee: {kp: 2.757791456409281, kd: 0.07013994926058999}
      stance_ankle: {kp: 34.494216515270224, kd: 0.3897527403793213}
      swing_ankle: {kp: 6.855386212341261, kd: 0.3629285549220183}
      hip_adduction: {kp: 15.412009001878776, kd: 1.0410774389329063}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0566701807526886, phi_a_st: -0.4141380430648116, dphi_b: -0.045338648370823534, dphi_k_st: 0.05977528562986141, dphi_k_sw: -0.009102046201096722, dphi_a_st: 0.09038858228113791, bias: -0.5128962114161867}
      inter_leg: {phi_t_st: 0.03726966186501766, phi_il: 0.030997736667609473, phi_k_st: 0.036249700079655396, phi_k_sw: -0.14219133414104992, phi_a_st: 0.15097574249082538, dphi_il: -0.2698282643746756, bias: 0.5367808095862105}
      stance_knee: {phi_k_st: -0.10319939177271117, dphi_k_st: 0.21232789231386548, bias: 0.07106988516695398}
      swing_knee: {phi_k_sw: 0.1781700064072264, dphi_k_sw: 0.03632170113124775, bias: -0.17837955744994569}
      stance_ankle: {phi_b: -0.08825696497600308, phi_k_st: -0.006640497488059635, phi_a_st: 0.1876406295236765, phi_a_sw: 0.15606856366677813, dphi_t_st: -0.004047231916617274, dphi_il: -0.022487062007863025, dphi_k_st: -0.0502698650077673, dphi_a_st: 0.026437522422440317, dphi_a_sw: 0.019754206550953213, bias: -0.555923182704813}
      swing_ankle: {phi_a_sw: 0.0478591910228742, dphi_a_sw: -0.11020611489149157, bias: 0.07470141981521541}
      hip_adduction: {phi_a_st: 0.1788157290549388, dphi_a_st: -0.04451254518347586, phi_roll: 0.03878667962477896, phi_yaw: -0.09146248870396903, phi_add: 0.18779907419895323, dphi_roll: 0.21850608373699842, dphi_yaw: 0.07344808054877641, dphi_add: -0.13148252129701368, bias: 0.17719211826153117}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9067180701734405, inter_leg: 0.9604183256832214, stance_knee: 0.9938736402466957, swing_knee: 0.8023516603730425, stance_ankle: 1.0785961252449436, swing_ankle: 1.0181618812411417, hip_adduction: 0.889845850558175}
    pd_gains:
      upper_body: {kp: 36.902450878868486, kd: 1.1508071078957702}
      inter_leg: {kp: 28.105030121043026, kd: 0.3195005902359064}
      stance_knee: {kp: 39.52717922948473, kd: 1.269591562231029}
      swing_knee: {kp: 2.7966719820516532, kd: 0.07061210852797653}
      stance_ankle: {kp: 34.50264215878639, kd: 0.3749470546252944}
      swing_ankle: {kp: 6.8197170305715495, kd: 0.36167305294774577}
      hip_adduction: {kp: 15.418407355999314, kd: 1.0460451023817954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05792273195528391, phi_a_st: -0.38386631027260654, dphi_b: -0.03819076290698368, dphi_k_st: 0.05258980539378337, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.08656074580903414, bias: -0.4929546207863487}
      inter_leg: {phi_t_st: 0.023549054910540122, phi_il: 0.045036123802155485, phi_k_st: 0.03572248911448624, phi_k_sw: -0.18026629481052886, phi_a_st: 0.1133095683126751, dphi_il: -0.25637127078155925, bias: 0.5490338802153316}
      stance_knee: {phi_k_st: -0.10171077439225441, dphi_k_st: 0.2254985092167369, bias: 0.07364536614831646}
      swing_knee: {phi_k_sw: 0.1428582906580384, dphi_k_sw: 0.03763994391831965, bias: -0.17928595205457662}
      stance_ankle: {phi_b: -0.11023664087071096, phi_k_st: -0.012056233137278083, phi_a_st: 0.18691380889541978, phi_a_sw: 0.11035989354867283, dphi_t_st: 0.025564312028147445, dphi_il: 0.009946938890094235, dphi_k_st: -0.07612632164993798, dphi_a_st: 0.002385629193314992, dphi_a_sw: 0.03840997684270464, bias: -0.5786808602740134}
      swing_ankle: {phi_a_sw: 0.08347161301040645, dphi_a_sw: -0.1286617789380789, bias: 0.08651681005889322}
      hip_adduction: {phi_a_st: 0.13015768633072428, dphi_a_st: -0.053190657550945514, phi_roll: 0.04534553835534226, phi_yaw: -0.09140868528788741, phi_add: 0.1592888181397741, dphi_roll: 0.22490236037168596, dphi_yaw: 0.058532089100540925, dphi_add: -0.15298716480748242, bias: 0.17061452686204365}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8848498290504362, inter_leg: 0.9945888263808152, stance_knee: 0.9933835725567499, swing_knee: 0.8160606872523323, stance_ankle: 1.0977818511894122, swing_ankle: 0.9999174922814363, hip_adduction: 0.8813699953505144}
    pd_gains:
      upper_body: {kp: 36.90164571921062, kd: 1.156601271682281}
      inter_leg: {kp: 28.10978779260994, kd: 0.3002930204170754}
      stance_knee: {kp: 39.517239094726165, kd: 1.2933814151499516}
      swing_knee: {kp: 2.8021305465031427, kd: 0.06837028962129452}
      stance_ankle: {kp: 34.47271611065285, kd: 0.38111083116089833}
      swing_ankle: {kp: 6.810864240074199, kd: 0.3938555510154898}
      hip_adduction: {kp: 15.424038255108321, kd: 1.0618715556155771}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06526765648892686, phi_a_st: -0.4608761443847325, dphi_b: -0.03111531806716559, dphi_k_st: 0.07238363215140692, dphi_k_sw: 0.020153887539798764, dphi_a_st: 0.09309608564217911, bias: -0.513321046652044}
      inter_leg: {phi_t_st: 0.007814456688497099, phi_il: 0.035074788092221434, phi_k_st: 0.050136859534706146, phi_k_sw: -0.15387733733600467, phi_a_st: 0.13554206791517326, dphi_il: -0.2604325849753694, bias: 0.5327094477188776}
      stance_knee: {phi_k_st: -0.10671281556605867, dphi_k_st: 0.2323003254630644, bias: 0.10366094292361985}
      swing_knee: {phi_k_sw: 0.14869861094864179, dphi_k_sw: 0.049364697625935434, bias: -0.1495054045221774}
      stance_ankle: {phi_b: -0.06133009384846986, phi_k_st: -0.022442605968930426, phi_a_st: 0.14376381364683666, phi_a_sw: 0.1483342951293787, dphi_t_st: 0.018079692107179968, dphi_il: -0.02740816906608664, dphi_k_st: -0.05195477920511966, dphi_a_st: -0.01770521883297351, dphi_a_sw: 0.013321809266223101, bias: -0.5671040766053519}
      swing_ankle: {phi_a_sw: 0.06789953397537063, dphi_a_sw: -0.11116186606674344, bias: 0.08426797381476973}
      hip_adduction: {phi_a_st: 0.1830508062296826, dphi_a_st: -0.07788277948757714, phi_roll: 0.05156826066866493, phi_yaw: -0.10763381358978842, phi_add: 0.1578833586084045, dphi_roll: 0.21189783523412142, dphi_yaw: 0.05750229987714747, dphi_add: -0.13003781317583513, bias: 0.1904059836665266}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8478815617598393, inter_leg: 0.9673552893188707, stance_knee: 0.9955796306069339, swing_knee: 0.809145876675111, stance_ankle: 1.0793384781505442, swing_ankle: 1.0099638411512941, hip_adduction: 0.8387238538710543}
    pd_gains:
      upper_body: {kp: 36.934624456093296, kd: 1.1402203067967929}
      inter_leg: {kp: 28.1004141370024, kd: 0.2904430611922486}
      stance_knee: {kp: 39.54976361595075, kd: 1.3068610551161284}
      swing_knee: {kp: 2.7633439235636876, kd: 0.07005394365149435}
      stance_ankle: {kp: 34.50449728798777, kd: 0.38918299243802346}
      swing_ankle: {kp: 6.83107297472825, kd: 0.3937166410174943}
      hip_adduction: {kp: 15.438117993912622, kd: 1.054416567995989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046109233732379136, phi_a_st: -0.4550185485542451, dphi_b: -0.0323047445824449, dphi_k_st: 0.04904329078396742, dphi_k_sw: 0.020685544861682916, dphi_a_st: 0.09725539733360425, bias: -0.4965807798160463}
      inter_leg: {phi_t_st: 0.013763335205346982, phi_il: 0.06256244281136011, phi_k_st: 0.01917643477085583, phi_k_sw: -0.16573154633728376, phi_a_st: 0.1441084606070093, dphi_il: -0.27474608229836234, bias: 0.5637563998196168}
      stance_knee: {phi_k_st: -0.09123348740573772, dphi_k_st: 0.21540099259291284, bias: 0.06982092398763558}
      swing_knee: {phi_k_sw: 0.16630382138985594, dphi_k_sw: 0.004522190651103854, bias: -0.14720928853386656}
      stance_ankle: {phi_b: -0.047695537503837, phi_k_st: -0.0035947790015038433, phi_a_st: 0.18399918017246777, phi_a_sw: 0.09912253987499989, dphi_t_st: -0.015329338829547816, dphi_il: -0.02234254334937216, dphi_k_st: -0.13591910554318112, dphi_a_st: -0.003702831146783251, dphi_a_sw: 0.037554283931266405, bias: -0.5858362906872869}
      swing_ankle: {phi_a_sw: 0.06475185668471543, dphi_a_sw: -0.15633521413077314, bias: 0.09732371133411878}
      hip_adduction: {phi_a_st: 0.17451983865613996, dphi_a_st: -0.08262016463109031, phi_roll: 0.04363284643282949, phi_yaw: -0.10989542730465471, phi_add: 0.17743297981396625, dphi_roll: 0.22077470895386253, dphi_yaw: 0.0781648068743924, dphi_add: -0.12493963379215689, bias: 0.17739780823266058}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8292397051134957, inter_leg: 0.9754726631922891, stance_knee: 0.9856167257716637, swing_knee: 0.8246740309802283, stance_ankle: 1.081069585754363, swing_ankle: 1.0092501985296018, hip_adduction: 0.9174445002583093}
    pd_gains:
      upper_body: {kp: 36.9108789341961, kd: 1.049899211157248}
      inter_leg: {kp: 28.0954123225288, kd: 0.2864674120223742}
      stance_knee: {kp: 39.57791504546822, kd: 1.2950507501057755}
      swing_knee: {kp: 2.794856986526873, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.4947301250027, kd: 0.404914388151736}
      swing_ankle: {kp: 6.861614613065896, kd: 0.3666404389060466}
      hip_adduction: {kp: 15.412577536079135, kd: 1.0564427975326551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05437688833786284, phi_a_st: -0.43096684716668776, dphi_b: -0.06829464419285644, dphi_k_st: 0.11479369848847257, dphi_k_sw: 0.0022314789790592753, dphi_a_st: 0.09192742804856019, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.03499766980425922, phi_il: 0.057396853207674944, phi_k_st: 0.026030123450292778, phi_k_sw: -0.16556517861732065, phi_a_st: 0.11477917564995792, dphi_il: -0.22937715581295476, bias: 0.5449554691137051}
      stance_knee: {phi_k_st: -0.07644008036061198, dphi_k_st: 0.24529482578653647, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.153380263401653, dphi_k_sw: 0.05181753576569207, bias: -0.18661203309707217}
      stance_ankle: {phi_b: -0.08521096992662201, phi_k_st: -0.006301604530917854, phi_a_st: 0.14825354389497003, phi_a_sw: 0.11884811932322019, dphi_t_st: -0.002671323676506175, dphi_il: 0.004665659420206839, dphi_k_st: -0.05758005749896262, dphi_a_st: 0.0029155038663179235, dphi_a_sw: 0.002825150131859206, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.02213771305287036, dphi_a_sw: -0.11689236361865223, bias: 0.08720202033519002}
      hip_adduction: {phi_a_st: 0.1743463826536381, dphi_a_st: -0.056190240222278295, phi_roll: 0.05607993085298137, phi_yaw: -0.10949994785124872, phi_add: 0.16683491621579308, dphi_roll: 0.2331968213176639, dphi_yaw: 0.07564029332274382, dphi_add: -0.12165424670516767, bias: 0.18024324766687982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9007688520195779, inter_leg: 0.9593091549919968, stance_knee: 0.9951303385720957, swing_knee: 0.8108008187214462, stance_ankle: 1.0807868771229494, swing_ankle: 1.0183061794334634, hip_adduction: 0.878508960450772}
    pd_gains:
      upper_body: {kp: 36.89923357872946, kd: 1.147143537925752}
      inter_leg: {kp: 28.101021258596358, kd: 0.28393361923682753}
      stance_knee: {kp: 39.51970863138812, kd: 1.273181308245154}
      swing_knee: {kp: 2.7957524178191866, kd: 0.06524173459025237}
      stance_ankle: {kp: 34.502930606222385, kd: 0.3903457100922989}
      swing_ankle: {kp: 6.838064121085598, kd: 0.3793935011201227}
      hip_adduction: {kp: 15.425559729585574, kd: 1.0378952664165548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06523778681167697, phi_a_st: -0.38006696165720644, dphi_b: -0.046253324619985985, dphi_k_st: 0.0561060605802425, dphi_k_sw: 0.012612362398974567, dphi_a_st: 0.054448904997171685, bias: -0.4894637926670434}
      inter_leg: {phi_t_st: 0.0220796059579783, phi_il: 0.050153796252376426, phi_k_st: 0.027400854349214836, phi_k_sw: -0.1727443227804817, phi_a_st: 0.11210229502910307, dphi_il: -0.2554960476586576, bias: 0.5461695659182235}
      stance_knee: {phi_k_st: -0.09826227001350857, dphi_k_st: 0.22730078247771232, bias: 0.08626402198646808}
      swing_knee: {phi_k_sw: 0.14801707263998568, dphi_k_sw: 0.03471315772169132, bias: -0.17454250897875792}
      stance_ankle: {phi_b: -0.10984120304942432, phi_k_st: -0.029109545015146385, phi_a_st: 0.19090280899136985, phi_a_sw: 0.14156489458238916, dphi_t_st: 0.022816675476747414, dphi_il: 0.009775394327046383, dphi_k_st: -0.07333819845098953, dphi_a_st: 0.011812302802438668, dphi_a_sw: 0.03474588974575178, bias: -0.5869687339717218}
      swing_ankle: {phi_a_sw: 0.08558485382194175, dphi_a_sw: -0.12040452656027902, bias: 0.07519067427230021}
      hip_adduction: {phi_a_st: 0.13373721270314912, dphi_a_st: -0.05300885316878584, phi_roll: 0.04758394092074816, phi_yaw: -0.09394489814696404, phi_add: 0.16037880846188263, dphi_roll: 0.2192932001346149, dphi_yaw: 0.09313518832769382, dphi_add: -0.13864477071174472, bias: 0.20093221951602516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8855989128046611, inter_leg: 0.9729272562519528, stance_knee: 0.980969226339911, swing_knee: 0.8196617932162609, stance_ankle: 1.092917919731782, swing_ankle: 1.02891501254391, hip_adduction: 0.823132264246744}
    pd_gains:
      upper_body: {kp: 36.928583987705515, kd: 1.0761674967595516}
      inter_leg: {kp: 28.114977270319102, kd: 0.24664220048854815}
      stance_knee: {kp: 39.57619650366271, kd: 1.2717076685701694}
      swing_knee: {kp: 2.759477054216698, kd: 0.07148130239186563}
      stance_ankle: {kp: 34.53081863476615, kd: 0.38922757477218006}
      swing_ankle: {kp: 6.883292036421373, kd: 0.38950114859466967}
      hip_adduction: {kp: 15.405471997756058, kd: 1.0427485868226278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06506460188817229, phi_a_st: -0.45720826115413876, dphi_b: -0.05301981333550837, dphi_k_st: 0.05422706723231509, dphi_k_sw: 0.019554426230299023, dphi_a_st: 0.10042001995360807, bias: -0.5194385995294527}
      inter_leg: {phi_t_st: 0.041425022752301754, phi_il: 0.025318854136947604, phi_k_st: 0.029628277231630737, phi_k_sw: -0.1521584384590247, phi_a_st: 0.14890162699617818, dphi_il: -0.28002487687942085, bias: 0.5162817270756428}
      stance_knee: {phi_k_st: -0.05089685912689912, dphi_k_st: 0.21432662099766833, bias: 0.07567790845425094}
      swing_knee: {phi_k_sw: 0.14425301677157149, dphi_k_sw: 0.03870809778275494, bias: -0.14511629007019006}
      stance_ankle: {phi_b: -0.061621535315905085, phi_k_st: 0.005039957379360085, phi_a_st: 0.18868494165604688, phi_a_sw: 0.14383682547801993, dphi_t_st: -0.012149398552532727, dphi_il: -0.020118283426766383, dphi_k_st: -0.11462956096714695, dphi_a_st: 0.0024398454708858984, dphi_a_sw: -0.010904019663172147, bias: -0.555124389263003}
      swing_ankle: {phi_a_sw: 0.04584728804040096, dphi_a_sw: -0.10423315171791682, bias: 0.08884813658628683}
      hip_adduction: {phi_a_st: 0.17675639394152248, dphi_a_st: -0.043546454346496254, phi_roll: 0.0361130970228456, phi_yaw: -0.0928953996032242, phi_add: 0.1833989949595271, dphi_roll: 0.220414303252241, dphi_yaw: 0.0413744773642972, dphi_add: -0.14314068768558855, bias: 0.18095241978438525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8826389720971197, inter_leg: 0.9705213303713386, stance_knee: 0.9833081077575265, swing_knee: 0.7990206689715321, stance_ankle: 1.0913011974679763, swing_ankle: 1.030199503381295, hip_adduction: 0.8183440524577452}
    pd_gains:
      upper_body: {kp: 36.92473725220565, kd: 1.113967328555332}
      inter_leg: {kp: 28.08918860248835, kd: 0.3118560016931659}
      stance_knee: {kp: 39.576945498321635, kd: 1.30891140742857}
      swing_knee: {kp: 2.8018579366106957, kd: 0.06290938152255393}
      stance_ankle: {kp: 34.489616210717905, kd: 0.40822145212262834}
      swing_ankle: {kp: 6.847112079969228, kd: 0.35879739842068603}
      hip_adduction: {kp: 15.426918109856746, kd: 1.0637785587937765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04902192772383458, phi_a_st: -0.4087991358743041, dphi_b: -0.017090769443632886, dphi_k_st: 0.12215403419007138, dphi_k_sw: 0.007588632318885436, dphi_a_st: 0.0936122854250947, bias: -0.5044661650212919}
      inter_leg: {phi_t_st: 0.03375357648519346, phi_il: 0.07535224331106785, phi_k_st: -0.0035196015762387067, phi_k_sw: -0.13814295741884142, phi_a_st: 0.14685768460078064, dphi_il: -0.22366225594870479, bias: 0.5392840305856267}
      stance_knee: {phi_k_st: -0.07071432272401804, dphi_k_st: 0.22361585951179433, bias: 0.058732185806413276}
      swing_knee: {phi_k_sw: 0.14864729855267883, dphi_k_sw: 0.057148532557956815, bias: -0.1845558194027902}
      stance_ankle: {phi_b: -0.07449211574800367, phi_k_st: 0.008968525534866283, phi_a_st: 0.14331279390555518, phi_a_sw: 0.16701232678802996, dphi_t_st: 0.01672546322407434, dphi_il: -0.027395232689470802, dphi_k_st: -0.05347143947637836, dphi_a_st: 0.006423736832406964, dphi_a_sw: 0.006283861441567149, bias: -0.574927283132678}
      swing_ankle: {phi_a_sw: 0.03138146014169715, dphi_a_sw: -0.14105363162707077, bias: 0.07227657578080735}
      hip_adduction: {phi_a_st: 0.16390473638375697, dphi_a_st: -0.06310650121323165, phi_roll: 0.055436480179168864, phi_yaw: -0.11857863924898124, phi_add: 0.16652743336420606, dphi_roll: 0.21463058823763864, dphi_yaw: 0.07282639990148983, dphi_add: -0.12310176962982163, bias: 0.16606797727632874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8500960448939088, inter_leg: 0.9533151343691663, stance_knee: 1.0035758076061982, swing_knee: 0.8135769687713855, stance_ankle: 1.0797258844797712, swing_ankle: 1.0316798501295432, hip_adduction: 0.8806102810776932}
    pd_gains:
      upper_body: {kp: 36.9037557514277, kd: 1.0742347095529687}
      inter_leg: {kp: 28.106754177253, kd: 0.28014081355899234}
      stance_knee: {kp: 39.53307517346732, kd: 1.27553458362726}
      swing_knee: {kp: 2.81964925364641, kd: 0.07478937048529175}
      stance_ankle: {kp: 34.506254370717535, kd: 0.39647461837796577}
      swing_ankle: {kp: 6.837563184432497, kd: 0.37626659614427976}
      hip_adduction: {kp: 15.412079551600137, kd: 1.0378950709440304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05706788245469802, phi_a_st: -0.3921463525467626, dphi_b: -0.038725248935357864, dphi_k_st: 0.047923618027105784, dphi_k_sw: 0.01544577149132743, dphi_a_st: 0.09272421027529917, bias: -0.502182840005291}
      inter_leg: {phi_t_st: 0.033483116960018176, phi_il: 0.04120461890688659, phi_k_st: 0.03541746739111862, phi_k_sw: -0.17386005240189842, phi_a_st: 0.15515999819349488, dphi_il: -0.27173714866246107, bias: 0.514369137752148}
      stance_knee: {phi_k_st: -0.09358908141208092, dphi_k_st: 0.22494929443657471, bias: 0.06966057319046147}
      swing_knee: {phi_k_sw: 0.15129502265281602, dphi_k_sw: 0.034405343806469875, bias: -0.15002764294654178}
      stance_ankle: {phi_b: -0.04538879675066327, phi_k_st: -0.02039378181840189, phi_a_st: 0.14894623189963357, phi_a_sw: 0.13449228625525264, dphi_t_st: 0.02831788683635358, dphi_il: 0.0026851853714025525, dphi_k_st: -0.06600405782573235, dphi_a_st: 0.022792858793752774, dphi_a_sw: 0.02755544645705496, bias: -0.5522403879130435}
      swing_ankle: {phi_a_sw: 0.044943213799187816, dphi_a_sw: -0.1318242564122563, bias: 0.09567108362710806}
      hip_adduction: {phi_a_st: 0.13481566806793935, dphi_a_st: -0.08537702962830286, phi_roll: 0.04190469423991173, phi_yaw: -0.10445204300155105, phi_add: 0.187402186833154, dphi_roll: 0.2284468823156161, dphi_yaw: 0.07496237403131771, dphi_add: -0.13658902401487813, bias: 0.20618091420781143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8428448657805061, inter_leg: 0.9667972333167063, stance_knee: 0.9808171633446248, swing_knee: 0.8261184614667428, stance_ankle: 1.074696960894041, swing_ankle: 1.0429522285778874, hip_adduction: 0.8765273959352059}
    pd_gains:
      upper_body: {kp: 36.9155703408747, kd: 1.134952339500143}
      inter_leg: {kp: 28.115757738578335, kd: 0.30922956236728855}
      stance_knee: {kp: 39.57799592609888, kd: 1.303718253586366}
      swing_knee: {kp: 2.802840869086241, kd: 0.06264352543788058}
      stance_ankle: {kp: 34.463433282449294, kd: 0.38877261087503556}
      swing_ankle: {kp: 6.830572099455772, kd: 0.3817053701049335}
      hip_adduction: {kp: 15.408287927758666, kd: 1.0273162414992818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.053543219430281314, phi_a_st: -0.44813067864684536, dphi_b: -0.023776332762338183, dphi_k_st: 0.05794496019042072, dphi_k_sw: 0.0074276463180951895, dphi_a_st: 0.09250297019131075, bias: -0.5130284343445393}
      inter_leg: {phi_t_st: 0.03151569347964452, phi_il: 0.051678802757839766, phi_k_st: 0.015852720408063233, phi_k_sw: -0.15832080021298078, phi_a_st: 0.13498585800533894, dphi_il: -0.26402820738756616, bias: 0.551712466257299}
      stance_knee: {phi_k_st: -0.06426569606644902, dphi_k_st: 0.2327247336573459, bias: 0.06007394889980896}
      swing_knee: {phi_k_sw: 0.14499265282439786, dphi_k_sw: 0.05272312166127402, bias: -0.15247591679814246}
      stance_ankle: {phi_b: -0.05837902070301474, phi_k_st: -0.008340716271654247, phi_a_st: 0.1527165877048334, phi_a_sw: 0.1089123284128833, dphi_t_st: -0.02109667768285179, dphi_il: -0.016215619497992096, dphi_k_st: -0.11728236920201858, dphi_a_st: 0.0078062121719909856, dphi_a_sw: 0.027471815568737484, bias: -0.5598059750741147}
      swing_ankle: {phi_a_sw: 0.056397691195033094, dphi_a_sw: -0.11779342713385542, bias: 0.08141967542217839}
      hip_adduction: {phi_a_st: 0.18565114643013905, dphi_a_st: -0.08393062174091181, phi_roll: 0.05491785133921949, phi_yaw: -0.12684952859348875, phi_add: 0.17783881577415106, dphi_roll: 0.23255155055534116, dphi_yaw: 0.0414198368191843, dphi_add: -0.1679554423482392, bias: 0.1748737267478425}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8776694729977783, inter_leg: 0.9659005588918432, stance_knee: 0.9874012302356174, swing_knee: 0.8045917558373381, stance_ankle: 1.0983807441149982, swing_ankle: 1.0322872144777984, hip_adduction: 0.8219390052278555}
    pd_gains:
      upper_body: {kp: 36.92861811409889, kd: 1.1109972699228101}
      inter_leg: {kp: 28.092126005030234, kd: 0.3064957530766622}
      stance_knee: {kp: 39.58906342401356, kd: 1.3014477185104043}
      swing_knee: {kp: 2.805451439983925, kd: 0.06385649313810296}
      stance_ankle: {kp: 34.496568860951605, kd: 0.40391581015956907}
      swing_ankle: {kp: 6.847063071205504, kd: 0.349179503400341}
      hip_adduction: {kp: 15.428194931918377, kd: 1.0647349468472664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05540657966440711, phi_a_st: -0.39202167782404723, dphi_b: -0.013535492067524121, dphi_k_st: 0.13343915794623626, dphi_k_sw: -0.0001041496000016471, dphi_a_st: 0.0937368572246586, bias: -0.49694676903306634}
      inter_leg: {phi_t_st: 0.03726195101590375, phi_il: 0.05885772163961236, phi_k_st: 0.0064419036575770715, phi_k_sw: -0.13399833366722327, phi_a_st: 0.14197762669135636, dphi_il: -0.2226004932637076, bias: 0.5299505538276523}
      stance_knee: {phi_k_st: -0.0709748246543374, dphi_k_st: 0.20220642633027427, bias: 0.05276465220078149}
      swing_knee: {phi_k_sw: 0.14981218938916815, dphi_k_sw: 0.06153009972486915, bias: -0.18675579087294344}
      stance_ankle: {phi_b: -0.061807552579663166, phi_k_st: -0.007511366222130546, phi_a_st: 0.13021790034197353, phi_a_sw: 0.16139909960011747, dphi_t_st: 0.011504109765104938, dphi_il: -0.02139639563285995, dphi_k_st: -0.0454800060369923, dphi_a_st: 0.009841286279308237, dphi_a_sw: -0.0038088789071560967, bias: -0.5672379664794973}
      swing_ankle: {phi_a_sw: 0.020165068869644892, dphi_a_sw: -0.13700143306398166, bias: 0.06663124119245911}
      hip_adduction: {phi_a_st: 0.16350497629879254, dphi_a_st: -0.06287719424497053, phi_roll: 0.05881603674549099, phi_yaw: -0.11141017196995377, phi_add: 0.16019389761193426, dphi_roll: 0.21434419620681683, dphi_yaw: 0.07982494128030748, dphi_add: -0.12425257093608617, bias: 0.16857444023394935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8846308735785633, inter_leg: 0.9683043988205726, stance_knee: 0.9880669155063149, swing_knee: 0.8066407478815147, stance_ankle: 1.0965865788594313, swing_ankle: 1.0245167674223874, hip_adduction: 0.8764267670711162}
    pd_gains:
      upper_body: {kp: 36.94317647913328, kd: 1.1050057597787128}
      inter_leg: {kp: 28.11223015742348, kd: 0.2892866827413385}
      stance_knee: {kp: 39.58761195910054, kd: 1.2936651036635025}
      swing_knee: {kp: 2.7952386202295583, kd: 0.07111124231371593}
      stance_ankle: {kp: 34.47622636848905, kd: 0.4125558596441611}
      swing_ankle: {kp: 6.825050110802131, kd: 0.3613231965653971}
      hip_adduction: {kp: 15.422170279643765, kd: 1.0445795245049927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050956241076678226, phi_a_st: -0.44483097869809274, dphi_b: -0.022997512746990672, dphi_k_st: 0.12521518317580874, dphi_k_sw: 0.01599254238240239, dphi_a_st: 0.08942237439808136, bias: -0.49760436228241867}
      inter_leg: {phi_t_st: 0.023646279920552665, phi_il: 0.06305438879550596, phi_k_st: 0.009697861330882027, phi_k_sw: -0.15458854230658556, phi_a_st: 0.15368889520601337, dphi_il: -0.258931563797095, bias: 0.545735019730185}
      stance_knee: {phi_k_st: -0.07716797602334993, dphi_k_st: 0.22781613255605787, bias: 0.08238431498761928}
      swing_knee: {phi_k_sw: 0.14460926149244047, dphi_k_sw: 0.05801877837875721, bias: -0.13533841480455136}
      stance_ankle: {phi_b: -0.06285636585727941, phi_k_st: -0.018958986861936842, phi_a_st: 0.1589886088675224, phi_a_sw: 0.1434859527234735, dphi_t_st: 0.007381659144886983, dphi_il: -0.03347645215849985, dphi_k_st: -0.06793969424345214, dphi_a_st: -0.017685471359765236, dphi_a_sw: -0.00315776571052376, bias: -0.5694124581554839}
      swing_ankle: {phi_a_sw: 0.031086931550620565, dphi_a_sw: -0.11647016553587687, bias: 0.08239503694150861}
      hip_adduction: {phi_a_st: 0.17298489726412164, dphi_a_st: -0.05941251010905123, phi_roll: 0.049890044073433386, phi_yaw: -0.1094637748489216, phi_add: 0.16499242963565974, dphi_roll: 0.20196476945270547, dphi_yaw: 0.05580276471214726, dphi_add: -0.13477228388038082, bias: 0.18456073323248157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8583723743673883, inter_leg: 0.9583930847194597, stance_knee: 0.9978442273411141, swing_knee: 0.81493231499129, stance_ankle: 1.0817138797052124, swing_ankle: 1.0194868231688914, hip_adduction: 0.9101392129287257}
    pd_gains:
      upper_body: {kp: 36.9324853491765, kd: 1.0767516612951575}
      inter_leg: {kp: 28.1057634860754, kd: 0.2739985001742023}
      stance_knee: {kp: 39.580467959076564, kd: 1.2664481523948967}
      swing_knee: {kp: 2.7823811164629975, kd: 0.06908763541875829}
      stance_ankle: {kp: 34.50333914426391, kd: 0.3922212558979674}
      swing_ankle: {kp: 6.877437336215021, kd: 0.400572972554017}
      hip_adduction: {kp: 15.418937460594769, kd: 1.0484709006311874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05353218747864736, phi_a_st: -0.43252039896846506, dphi_b: -0.046598313099240236, dphi_k_st: 0.08821261665670975, dphi_k_sw: -0.0028976783280390992, dphi_a_st: 0.0744873539235892, bias: -0.5099239216702023}
      inter_leg: {phi_t_st: 0.03433536593933893, phi_il: 0.033849976155805116, phi_k_st: 0.028843458885284393, phi_k_sw: -0.1440039204373249, phi_a_st: 0.1553251248697385, dphi_il: -0.2691524149881429, bias: 0.5023924955951522}
      stance_knee: {phi_k_st: -0.0772654523476768, dphi_k_st: 0.2379411175764331, bias: 0.0608296625795631}
      swing_knee: {phi_k_sw: 0.14567205731779087, dphi_k_sw: 0.03739458169706393, bias: -0.1795016623533578}
      stance_ankle: {phi_b: -0.06522328439280017, phi_k_st: -0.012963207031418428, phi_a_st: 0.18754112924094143, phi_a_sw: 0.14679581194372776, dphi_t_st: -0.00660502990934057, dphi_il: -0.020423607275027757, dphi_k_st: -0.1177669662956157, dphi_a_st: 0.025379145678160752, dphi_a_sw: 0.014195449831196671, bias: -0.5701126442999609}
      swing_ankle: {phi_a_sw: 0.050532434556336506, dphi_a_sw: -0.10585731228914023, bias: 0.07923683640152396}
      hip_adduction: {phi_a_st: 0.1739802274242721, dphi_a_st: -0.06315156098055268, phi_roll: 0.05916004926669729, phi_yaw: -0.09394031290124191, phi_add: 0.18536580329402927, dphi_roll: 0.22846938374548806, dphi_yaw: 0.06643462860958214, dphi_add: -0.129464996134349, bias: 0.15710703222055175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.834015005161726, inter_leg: 0.9328952949893461, stance_knee: 0.9911092227557072, swing_knee: 0.8015693176957319, stance_ankle: 1.0774193454700525, swing_ankle: 1.0001009983547564, hip_adduction: 0.9243339678367318}
    pd_gains:
      upper_body: {kp: 36.894836523739485, kd: 1.0346184408583048}
      inter_leg: {kp: 28.104676073477602, kd: 0.25436347435506756}
      stance_knee: {kp: 39.5287371028712, kd: 1.3124177133046688}
      swing_knee: {kp: 2.7696134917140744, kd: 0.07023347230009724}
      stance_ankle: {kp: 34.48725213994564, kd: 0.3873388511000133}
      swing_ankle: {kp: 6.821606191396928, kd: 0.3990515258552689}
      hip_adduction: {kp: 15.399029684319943, kd: 1.0474955608244276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0553777935099844, phi_a_st: -0.4147772320286347, dphi_b: -0.041047264532970404, dphi_k_st: 0.14222541607626543, dphi_k_sw: -0.0006941238103807994, dphi_a_st: 0.08031078908065946, bias: -0.5167236236548982}
      inter_leg: {phi_t_st: 0.025241257391678016, phi_il: 0.06215084194709498, phi_k_st: 0.017671911570391812, phi_k_sw: -0.15945567155313548, phi_a_st: 0.15402058968343327, dphi_il: -0.2548535057108095, bias: 0.5341878227444727}
      stance_knee: {phi_k_st: -0.062272813770901186, dphi_k_st: 0.2299451584518256, bias: 0.07045816925035799}
      swing_knee: {phi_k_sw: 0.17036219402940045, dphi_k_sw: 0.029152655002916607, bias: -0.13403761362078653}
      stance_ankle: {phi_b: -0.0872917863195018, phi_k_st: -0.011166654909738064, phi_a_st: 0.1871808693737569, phi_a_sw: 0.15090991493958664, dphi_t_st: 0.007834813883957428, dphi_il: -0.019713815750706153, dphi_k_st: -0.1151839205081763, dphi_a_st: -0.004380801216339555, dphi_a_sw: 0.04086559567058834, bias: -0.5966245662129428}
      swing_ankle: {phi_a_sw: 0.016499053642853645, dphi_a_sw: -0.14769855350081595, bias: 0.08429188379339257}
      hip_adduction: {phi_a_st: 0.11737053688125118, dphi_a_st: -0.08455596874261234, phi_roll: 0.06355836081374736, phi_yaw: -0.10279897899613255, phi_add: 0.1786112983651075, dphi_roll: 0.22597061151124637, dphi_yaw: 0.08800307562277904, dphi_add: -0.14834608763024662, bias: 0.16116087602621745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8841011944266473, inter_leg: 0.9538386405215372, stance_knee: 0.9958129094665552, swing_knee: 0.8002919297818387, stance_ankle: 1.0930972979883073, swing_ankle: 1.001232524593118, hip_adduction: 0.8886096159246931}
    pd_gains:
      upper_body: {kp: 36.901630856502486, kd: 1.1550046272916892}
      inter_leg: {kp: 28.0903247191806, kd: 0.29688577482139933}
      stance_knee: {kp: 39.53038164366955, kd: 1.2778621942588921}
      swing_knee: {kp: 2.769851872538253, kd: 0.05830645783772207}
      stance_ankle: {kp: 34.469328402137684, kd: 0.3864264664810739}
      swing_ankle: {kp: 6.812959855739707, kd: 0.39508717924719233}
      hip_adduction: {kp: 15.425021158351013, kd: 1.0496867342676952}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06607560523506052, phi_a_st: -0.4577041931274773, dphi_b: -0.03607458503766933, dphi_k_st: 0.12066404521333768, dphi_k_sw: 0.013104957338350074, dphi_a_st: 0.08112026143777477, bias: -0.5066672538959999}
      inter_leg: {phi_t_st: 0.02033722335270478, phi_il: 0.061263807172978864, phi_k_st: 0.05998793439272058, phi_k_sw: -0.14529985431488796, phi_a_st: 0.13864492648113885, dphi_il: -0.2603296939893853, bias: 0.5372117332023506}
      stance_knee: {phi_k_st: -0.09922945077818215, dphi_k_st: 0.23334963496753636, bias: 0.08995418745375781}
      swing_knee: {phi_k_sw: 0.14127180539136608, dphi_k_sw: 0.049364122401257156, bias: -0.1399823856246171}
      stance_ankle: {phi_b: -0.062387258268859, phi_k_st: -0.007798843381553745, phi_a_st: 0.19517946394986344, phi_a_sw: 0.10609939590943526, dphi_t_st: 0.022250628505243827, dphi_il: -0.014287790496512683, dphi_k_st: -0.04097236992727961, dphi_a_st: -0.0014507650193222388, dphi_a_sw: 0.01870870096439844, bias: -0.5878893562755743}
      swing_ankle: {phi_a_sw: 0.05608788344084089, dphi_a_sw: -0.1210837299624216, bias: 0.09366604966847847}
      hip_adduction: {phi_a_st: 0.1867575275295735, dphi_a_st: -0.07312021622189042, phi_roll: 0.05526812842613122, phi_yaw: -0.11058298651027924, phi_add: 0.1770610767814384, dphi_roll: 0.224006691538587, dphi_yaw: 0.08631165879524544, dphi_add: -0.13662803607202328, bias: 0.1844650612935198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8309183610103617, inter_leg: 0.9742736901501141, stance_knee: 0.970091210422587, swing_knee: 0.8137574792296121, stance_ankle: 1.0792344956046944, swing_ankle: 1.0098914770430374, hip_adduction: 0.8998131665285276}
    pd_gains:
      upper_body: {kp: 36.924373961438945, kd: 1.1202692413465987}
      inter_leg: {kp: 28.11748093085209, kd: 0.29926482793822956}
      stance_knee: {kp: 39.57729909402826, kd: 1.3235278283995415}
      swing_knee: {kp: 2.828334312308511, kd: 0.07478962997874433}
      stance_ankle: {kp: 34.49711948962724, kd: 0.390379351021292}
      swing_ankle: {kp: 6.822110202188053, kd: 0.36754618498814995}
      hip_adduction: {kp: 15.417102184880255, kd: 1.050202222332122}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04288265566869121, phi_a_st: -0.44830803232366406, dphi_b: -0.04583390620636222, dphi_k_st: 0.05743304410080695, dphi_k_sw: -0.011749298904921868, dphi_a_st: 0.09498226230223177, bias: -0.5143458854797729}
      inter_leg: {phi_t_st: 0.039793517008017636, phi_il: 0.05255896417028917, phi_k_st: 0.04640016751436715, phi_k_sw: -0.16824618071515313, phi_a_st: 0.13909973025046835, dphi_il: -0.2504660018354633, bias: 0.5359040409284634}
      stance_knee: {phi_k_st: -0.050995633140045876, dphi_k_st: 0.22412523684200036, bias: 0.06846602038347577}
      swing_knee: {phi_k_sw: 0.15452934759586054, dphi_k_sw: 0.029014376280632685, bias: -0.1756055220330421}
      stance_ankle: {phi_b: -0.07851582389417439, phi_k_st: -0.0090651673044776, phi_a_st: 0.14525769279849607, phi_a_sw: 0.15426161527498597, dphi_t_st: -0.005092625467345605, dphi_il: -0.004866704220081492, dphi_k_st: -0.1485638105170298, dphi_a_st: 0.011375062845120423, dphi_a_sw: 0.01899860135391196, bias: -0.6017324110425707}
      swing_ankle: {phi_a_sw: 0.035234191574018095, dphi_a_sw: -0.11336777608271549, bias: 0.06594630673063442}
      hip_adduction: {phi_a_st: 0.13473417998352918, dphi_a_st: -0.06552832902065957, phi_roll: 0.05289401237229185, phi_yaw: -0.10175483090076091, phi_add: 0.1851313459288705, dphi_roll: 0.21558811142631476, dphi_yaw: 0.05234671543734753, dphi_add: -0.15703015474274068, bias: 0.19271684450709176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8977732243565794, inter_leg: 0.9411306035800904, stance_knee: 0.9793784667935742, swing_knee: 0.8153419023155286, stance_ankle: 1.0853471560046053, swing_ankle: 1.0099972191971338, hip_adduction: 0.8509114988147959}
    pd_gains:
      upper_body: {kp: 36.89496099281023, kd: 1.1331833293782918}
      inter_leg: {kp: 28.123321687840573, kd: 0.26039941806528427}
      stance_knee: {kp: 39.578756218596496, kd: 1.3038447030465872}
      swing_knee: {kp: 2.802031353370705, kd: 0.05704359628518139}
      stance_ankle: {kp: 34.458020766616116, kd: 0.37323743604849785}
      swing_ankle: {kp: 6.834621685833653, kd: 0.38520773106459133}
      hip_adduction: {kp: 15.415851381972303, kd: 1.0210730353959192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05077152245572125, phi_a_st: -0.46311791432045424, dphi_b: -0.03466330947845192, dphi_k_st: 0.06239666897488012, dphi_k_sw: 0.005352992105428485, dphi_a_st: 0.06600879341210092, bias: -0.4890694939065709}
      inter_leg: {phi_t_st: 0.028207179549832897, phi_il: 0.055298138597251086, phi_k_st: 0.018861887103171212, phi_k_sw: -0.14557321992114583, phi_a_st: 0.13993652333884243, dphi_il: -0.26551029777382334, bias: 0.5422300084840737}
      stance_knee: {phi_k_st: -0.08695006057882383, dphi_k_st: 0.22539400477472935, bias: 0.05938499218624925}
      swing_knee: {phi_k_sw: 0.13563556975009491, dphi_k_sw: 0.049690703806550884, bias: -0.14335187074654923}
      stance_ankle: {phi_b: -0.05706255039713928, phi_k_st: -0.006030838079415417, phi_a_st: 0.1490388800397754, phi_a_sw: 0.10811458011840287, dphi_t_st: 0.028688779438342336, dphi_il: 0.021654637797295335, dphi_k_st: -0.14002141117015487, dphi_a_st: 0.018656491570386714, dphi_a_sw: 0.020715507026009033, bias: -0.5725667611157458}
      swing_ankle: {phi_a_sw: 0.019464222149566494, dphi_a_sw: -0.11902723679983379, bias: 0.08233194957237333}
      hip_adduction: {phi_a_st: 0.18910402017789893, dphi_a_st: -0.08798452126403514, phi_roll: 0.055829691170559324, phi_yaw: -0.11976043473493589, phi_add: 0.14964780854620205, dphi_roll: 0.22270833683669727, dphi_yaw: 0.04597205362203429, dphi_add: -0.14493515301998347, bias: 0.1955587847330216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8315409709536012, inter_leg: 0.9834803508937449, stance_knee: 1.013313743238779, swing_knee: 0.823478694838212, stance_ankle: 1.0934782629976882, swing_ankle: 1.0146835500027023, hip_adduction: 0.8891919808205396}
    pd_gains:
      upper_body: {kp: 36.90187310845865, kd: 1.1193831076955494}
      inter_leg: {kp: 28.117659362064487, kd: 0.28574873911923804}
      stance_knee: {kp: 39.580080580406594, kd: 1.2693784858214432}
      swing_knee: {kp: 2.8227735625420696, kd: 0.06487026813093624}
      stance_ankle: {kp: 34.47801957425581, kd: 0.3702962634415903}
      swing_ankle: {kp: 6.83698593690428, kd: 0.35134070900749176}
      hip_adduction: {kp: 15.404197901497367, kd: 1.0426108996946246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.052722816477278986, phi_a_st: -0.41942753833233926, dphi_b: -0.03223249909466, dphi_k_st: 0.060054976425275276, dphi_k_sw: -0.016859057134708904, dphi_a_st: 0.0956450831086219, bias: -0.5120834684384513}
      inter_leg: {phi_t_st: 0.03731200359455235, phi_il: 0.06412264063493624, phi_k_st: 0.041935869775435834, phi_k_sw: -0.15443879492443452, phi_a_st: 0.15318987910567222, dphi_il: -0.2634551440504971, bias: 0.5396189332470751}
      stance_knee: {phi_k_st: -0.05694008500325213, dphi_k_st: 0.2038308217129091, bias: 0.08729277333603336}
      swing_knee: {phi_k_sw: 0.17617345217260494, dphi_k_sw: 0.02355785894271559, bias: -0.16941230765273277}
      stance_ankle: {phi_b: -0.07652468897428301, phi_k_st: 0.004195044006239034, phi_a_st: 0.1479243327638116, phi_a_sw: 0.11658256972411273, dphi_t_st: 0.004762928466682804, dphi_il: 0.003781753845334887, dphi_k_st: -0.04400185310584215, dphi_a_st: -0.008459970859369751, dphi_a_sw: -4.400643488004438e-05, bias: -0.5791832050998788}
      swing_ankle: {phi_a_sw: 0.045149135525948667, dphi_a_sw: -0.11852087935599738, bias: 0.07767911201124}
      hip_adduction: {phi_a_st: 0.19780663752770244, dphi_a_st: -0.0647730342544218, phi_roll: 0.0639415271613708, phi_yaw: -0.11913907446813163, phi_add: 0.20683005078914873, dphi_roll: 0.2231531693878783, dphi_yaw: 0.05643843897397326, dphi_add: -0.1345315600833449, bias: 0.17208579156498252}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8863380095782599, inter_leg: 0.9630584088846098, stance_knee: 0.9837153210878944, swing_knee: 0.8110147973092531, stance_ankle: 1.0912792554261614, swing_ankle: 1.0353559532774577, hip_adduction: 0.821439228546821}
    pd_gains:
      upper_body: {kp: 36.928875696642955, kd: 1.1096491350954036}
      inter_leg: {kp: 28.102645738890423, kd: 0.30696288412131767}
      stance_knee: {kp: 39.587902370642034, kd: 1.298276848211922}
      swing_knee: {kp: 2.801846352759056, kd: 0.067372471528188}
      stance_ankle: {kp: 34.486260950583365, kd: 0.40855833926747137}
      swing_ankle: {kp: 6.843568066255934, kd: 0.34615265374639825}
      hip_adduction: {kp: 15.423114574507087, kd: 1.051014834274085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04532086665615586, phi_a_st: -0.4001060986568637, dphi_b: -0.024814038370392227, dphi_k_st: 0.11342228761085715, dphi_k_sw: -4.012825735450051e-05, dphi_a_st: 0.09250787619866804, bias: -0.49644872472962187}
      inter_leg: {phi_t_st: 0.026564856869338536, phi_il: 0.06527016234428376, phi_k_st: 0.005357141125624918, phi_k_sw: -0.12985751321413802, phi_a_st: 0.13228326606615565, dphi_il: -0.22106168269191995, bias: 0.5322154403399607}
      stance_knee: {phi_k_st: -0.07749692892057405, dphi_k_st: 0.20698032230880858, bias: 0.05606714449875006}
      swing_knee: {phi_k_sw: 0.14694329074732665, dphi_k_sw: 0.06073667982271845, bias: -0.18514038473017846}
      stance_ankle: {phi_b: -0.06950399815373942, phi_k_st: -0.014573260350234705, phi_a_st: 0.1465669628500188, phi_a_sw: 0.15029048297918476, dphi_t_st: 0.0054473908362309385, dphi_il: -0.022772821204658494, dphi_k_st: -0.045536150729260455, dphi_a_st: -0.000149297153099256, dphi_a_sw: 0.007413996837850666, bias: -0.5784564523133954}
      swing_ankle: {phi_a_sw: 0.016332828331127456, dphi_a_sw: -0.13876291181154096, bias: 0.0686739138353149}
      hip_adduction: {phi_a_st: 0.1682614395003815, dphi_a_st: -0.05807687224276477, phi_roll: 0.053344458879640795, phi_yaw: -0.10900436328991865, phi_add: 0.16200364771092604, dphi_roll: 0.2202759734693596, dphi_yaw: 0.07432785676449437, dphi_add: -0.11970968169351515, bias: 0.16893964612860973}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8570838932411797, inter_leg: 0.978184923813274, stance_knee: 0.9883119465108481, swing_knee: 0.8136483698835304, stance_ankle: 1.0744915118181853, swing_ankle: 1.0250831554315605, hip_adduction: 0.8725374658977}
    pd_gains:
      upper_body: {kp: 36.92663428657477, kd: 1.1217690240175346}
      inter_leg: {kp: 28.125549984000962, kd: 0.294566614084333}
      stance_knee: {kp: 39.59156075722475, kd: 1.309448813779356}
      swing_knee: {kp: 2.79615040722601, kd: 0.07201128508372628}
      stance_ankle: {kp: 34.48711725056086, kd: 0.37795375955340504}
      swing_ankle: {kp: 6.876255383166772, kd: 0.3413731885891955}
      hip_adduction: {kp: 15.438113614773844, kd: 1.0393853593159836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05540269510179043, phi_a_st: -0.4681503678095309, dphi_b: -0.0454700996472624, dphi_k_st: 0.13112323113533997, dphi_k_sw: -0.004730394785174301, dphi_a_st: 0.06803744321165758, bias: -0.5047626235088805}
      inter_leg: {phi_t_st: 0.031042446194962638, phi_il: 0.027677480141367686, phi_k_st: -0.0026371602656675413, phi_k_sw: -0.1495620042728418, phi_a_st: 0.12302286884599326, dphi_il: -0.22367503998912583, bias: 0.5298557334791264}
      stance_knee: {phi_k_st: -0.07881147711641094, dphi_k_st: 0.23619020082741352, bias: 0.06980192937030308}
      swing_knee: {phi_k_sw: 0.14836388963370734, dphi_k_sw: 0.04397338740414097, bias: -0.15639390699071962}
      stance_ankle: {phi_b: -0.0762923850882679, phi_k_st: -0.00414517238973777, phi_a_st: 0.1381941163058045, phi_a_sw: 0.12639594655891115, dphi_t_st: -0.0018765966619453747, dphi_il: 0.008863785728657463, dphi_k_st: -0.13017069164025344, dphi_a_st: 0.0076305212598744955, dphi_a_sw: 0.01637135574471659, bias: -0.5603074979119975}
      swing_ankle: {phi_a_sw: 0.03412373631209182, dphi_a_sw: -0.11483234631508338, bias: 0.09697092113526287}
      hip_adduction: {phi_a_st: 0.1750525861709729, dphi_a_st: -0.07794640709826782, phi_roll: 0.06152944658309225, phi_yaw: -0.11006708869251294, phi_add: 0.1827887803399241, dphi_roll: 0.2233111092200317, dphi_yaw: 0.05276176689639321, dphi_add: -0.13534978544075996, bias: 0.2200323339565672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8301642635634259, inter_leg: 0.9590764519727737, stance_knee: 0.9861251637865479, swing_knee: 0.8293859468271451, stance_ankle: 1.0784384360989823, swing_ankle: 1.0084167913082565, hip_adduction: 0.9245027251539494}
    pd_gains:
      upper_body: {kp: 36.91191585017244, kd: 1.0475234342417648}
      inter_leg: {kp: 28.10878262038612, kd: 0.28322781087878435}
      stance_knee: {kp: 39.57332863801803, kd: 1.3055562244599277}
      swing_knee: {kp: 2.7754645899105572, kd: 0.07931695090786843}
      stance_ankle: {kp: 34.49445802954354, kd: 0.3870077354283524}
      swing_ankle: {kp: 6.8635661934732255, kd: 0.3692288472600949}
      hip_adduction: {kp: 15.406502100961543, kd: 1.0524272188474042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04644385185159268, phi_a_st: -0.4276936575397814, dphi_b: -0.06138511993332122, dphi_k_st: 0.09331014677908242, dphi_k_sw: 0.0050349114811985875, dphi_a_st: 0.07381946969610331, bias: -0.5166584859605478}
      inter_leg: {phi_t_st: 0.03609445835110142, phi_il: 0.05028073652486362, phi_k_st: 0.02584544162011004, phi_k_sw: -0.16708889475255956, phi_a_st: 0.11040453139654735, dphi_il: -0.2528309976195267, bias: 0.5385666503684461}
      stance_knee: {phi_k_st: -0.07897180543590997, dphi_k_st: 0.2433716675393102, bias: 0.09201292388889365}
      swing_knee: {phi_k_sw: 0.1547734696202661, dphi_k_sw: 0.0561056548139152, bias: -0.1868984509456667}
      stance_ankle: {phi_b: -0.08692391470630767, phi_k_st: 0.0105240818697055, phi_a_st: 0.17181806612623715, phi_a_sw: 0.1153409622380274, dphi_t_st: -0.002985185691809929, dphi_il: -0.001156382216125489, dphi_k_st: -0.14626175626219398, dphi_a_st: 0.012866199074290532, dphi_a_sw: 0.002709767799425202, bias: -0.5874278297957155}
      swing_ankle: {phi_a_sw: 0.020880918467295628, dphi_a_sw: -0.14268849340319592, bias: 0.09667335131557457}
      hip_adduction: {phi_a_st: 0.17773097865653248, dphi_a_st: -0.05845316753334224, phi_roll: 0.05470951701846244, phi_yaw: -0.10653119668602395, phi_add: 0.17080104491660036, dphi_roll: 0.23125393161986116, dphi_yaw: 0.07869050051812052, dphi_add: -0.1251865645745873, bias: 0.18062582194403393}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8491964538238369, inter_leg: 0.9523510354082764, stance_knee: 0.9671929030625044, swing_knee: 0.813936174575084, stance_ankle: 1.0773755332252417, swing_ankle: 1.0123181535501349, hip_adduction: 0.8937205307797416}
    pd_gains:
      upper_body: {kp: 36.934229885066806, kd: 1.0698806523556998}
      inter_leg: {kp: 28.09936802119442, kd: 0.2910495358020943}
      stance_knee: {kp: 39.54857602677566, kd: 1.307238514556505}
      swing_knee: {kp: 2.7992519122931587, kd: 0.06180569426746259}
      stance_ankle: {kp: 34.500132280468705, kd: 0.3886125868031979}
      swing_ankle: {kp: 6.810339105733681, kd: 0.38260511257054103}
      hip_adduction: {kp: 15.393538270484614, kd: 1.0420503134831895}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05080550951149702, phi_a_st: -0.4404657240148049, dphi_b: -0.03706716765391898, dphi_k_st: 0.047067909148468166, dphi_k_sw: -0.009622051035391255, dphi_a_st: 0.08592591739965733, bias: -0.49237867759628334}
      inter_leg: {phi_t_st: 0.07690568590871012, phi_il: 0.03872341740006473, phi_k_st: 0.04454280727515646, phi_k_sw: -0.15060200211067484, phi_a_st: 0.1536232249321676, dphi_il: -0.2591661873702748, bias: 0.5138260290176512}
      stance_knee: {phi_k_st: -0.05868212085495465, dphi_k_st: 0.2117793992828565, bias: 0.059199913098352756}
      swing_knee: {phi_k_sw: 0.1531376743152132, dphi_k_sw: 0.042777751078520186, bias: -0.1385748622808707}
      stance_ankle: {phi_b: -0.07649861369582553, phi_k_st: -0.01039075307925031, phi_a_st: 0.1519828844352795, phi_a_sw: 0.10542249804323346, dphi_t_st: -0.003893931846341422, dphi_il: 0.01588008099793456, dphi_k_st: -0.05960878250879968, dphi_a_st: 0.016643421295865133, dphi_a_sw: 0.031670683182512545, bias: -0.5732932655844265}
      swing_ankle: {phi_a_sw: 0.03990306599479567, dphi_a_sw: -0.1503112432297138, bias: 0.10256106925214975}
      hip_adduction: {phi_a_st: 0.1644625124544227, dphi_a_st: -0.07119929911562878, phi_roll: 0.07062771172824119, phi_yaw: -0.08299088290275328, phi_add: 0.1671102716677652, dphi_roll: 0.22017610958999315, dphi_yaw: 0.0717869214980554, dphi_add: -0.12492546015477159, bias: 0.1774336654856278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8564867333368571, inter_leg: 0.9828413982836122, stance_knee: 0.9944191545351313, swing_knee: 0.8118089845694975, stance_ankle: 1.0735599244326788, swing_ankle: 1.032212190786481, hip_adduction: 0.9067344244865422}
    pd_gains:
      upper_body: {kp: 36.88619518751507, kd: 1.0543555121980193}
      inter_leg: {kp: 28.097763140073393, kd: 0.2928260018049767}
      stance_knee: {kp: 39.533465706294905, kd: 1.2678559466301318}
      swing_knee: {kp: 2.766406791260623, kd: 0.048640851299729046}
      stance_ankle: {kp: 34.49790702036964, kd: 0.3741192692018794}
      swing_ankle: {kp: 6.823720334009296, kd: 0.40370977138092823}
      hip_adduction: {kp: 15.398856530701964, kd: 1.0215901631429063}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05438794977436801, phi_a_st: -0.4178292319467517, dphi_b: -0.04603155713058815, dphi_k_st: 0.05729692314108648, dphi_k_sw: 0.006894974492391975, dphi_a_st: 0.09359599066130204, bias: -0.5111311927923062}
      inter_leg: {phi_t_st: 0.018165541338496502, phi_il: 0.062053415121096925, phi_k_st: 0.03037239990141248, phi_k_sw: -0.14869643519279407, phi_a_st: 0.10395935069863681, dphi_il: -0.2576954634081835, bias: 0.5247661293499101}
      stance_knee: {phi_k_st: -0.09717259880101926, dphi_k_st: 0.22888140940949314, bias: 0.052986862576256906}
      swing_knee: {phi_k_sw: 0.15131435735717075, dphi_k_sw: 0.021067614286820843, bias: -0.17769475967634046}
      stance_ankle: {phi_b: -0.08278919568213927, phi_k_st: -0.008087757072150328, phi_a_st: 0.1835757321374114, phi_a_sw: 0.1576137248930868, dphi_t_st: -0.0015003368318930845, dphi_il: -0.023549243127296064, dphi_k_st: -0.1108290956205101, dphi_a_st: -0.006293675852153456, dphi_a_sw: 0.04450184219851592, bias: -0.6010776233478143}
      swing_ankle: {phi_a_sw: 0.036081784071886766, dphi_a_sw: -0.11736088386193323, bias: 0.07940532484035775}
      hip_adduction: {phi_a_st: 0.11623842833973946, dphi_a_st: -0.04807785173627573, phi_roll: 0.05947005487500059, phi_yaw: -0.10339567596297478, phi_add: 0.15827598110204363, dphi_roll: 0.2367670286510804, dphi_yaw: 0.06051204312691158, dphi_add: -0.13264759136013315, bias: 0.21944255953634065}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8743120868144774, inter_leg: 0.9797058288725617, stance_knee: 0.9935105115048795, swing_knee: 0.8150012896856559, stance_ankle: 1.086762868074292, swing_ankle: 1.0293350763393319, hip_adduction: 0.8089368023039354}
    pd_gains:
      upper_body: {kp: 36.92972703225698, kd: 1.0983635452474834}
      inter_leg: {kp: 28.089201031128972, kd: 0.30597058606137584}
      stance_knee: {kp: 39.580442000165036, kd: 1.2878983960994184}
      swing_knee: {kp: 2.8006931817322, kd: 0.06274211632352729}
      stance_ankle: {kp: 34.481353913780666, kd: 0.41278406057487527}
      swing_ankle: {kp: 6.851611561416958, kd: 0.34897405719051516}
      hip_adduction: {kp: 15.416419556505945, kd: 1.04566270826789}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.046543872881168166, phi_a_st: -0.39597578244798787, dphi_b: -0.017550895218521583, dphi_k_st: 0.1271329048393563, dphi_k_sw: 0.006008630892308791, dphi_a_st: 0.09221955640557639, bias: -0.5060386720133794}
      inter_leg: {phi_t_st: 0.023213564630560395, phi_il: 0.06437186017875177, phi_k_st: 0.017068462919916462, phi_k_sw: -0.12262060046566929, phi_a_st: 0.14469084222737877, dphi_il: -0.22795994518508095, bias: 0.5427871155154721}
      stance_knee: {phi_k_st: -0.07970424834025844, dphi_k_st: 0.21215507261626598, bias: 0.07610836356472309}
      swing_knee: {phi_k_sw: 0.1446280369331849, dphi_k_sw: 0.05689798111088547, bias: -0.19225801781260093}
      stance_ankle: {phi_b: -0.0670945817975235, phi_k_st: 0.005250525332868687, phi_a_st: 0.15405074786977674, phi_a_sw: 0.1600083246200057, dphi_t_st: 0.0018694358312368754, dphi_il: -0.027506258251457628, dphi_k_st: -0.06486631005168637, dphi_a_st: 0.00549410324311393, dphi_a_sw: 0.004804201330786709, bias: -0.5774995204391252}
      swing_ankle: {phi_a_sw: 0.029964382252926452, dphi_a_sw: -0.1339517096249182, bias: 0.0494778310321919}
      hip_adduction: {phi_a_st: 0.1671683570777158, dphi_a_st: -0.05206775522470587, phi_roll: 0.06656351256045959, phi_yaw: -0.10788073151499644, phi_add: 0.16304889858003396, dphi_roll: 0.1972388088013481, dphi_yaw: 0.06576244158843617, dphi_add: -0.12223317849203488, bias: 0.1711745012846971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8528800827118665, inter_leg: 0.9689629902965535, stance_knee: 1.0018966109616534, swing_knee: 0.8129131827000426, stance_ankle: 1.0796759776882543, swing_ankle: 1.011134797997979, hip_adduction: 0.8684966286520142}
    pd_gains:
      upper_body: {kp: 36.915391992999346, kd: 1.0744861779146544}
      inter_leg: {kp: 28.117091440599836, kd: 0.2539795878254937}
      stance_knee: {kp: 39.57633789676266, kd: 1.273232198098575}
      swing_knee: {kp: 2.7575843024881417, kd: 0.07850156683675502}
      stance_ankle: {kp: 34.49848907554355, kd: 0.38240593474375284}
      swing_ankle: {kp: 6.809735711271172, kd: 0.3886096884672515}
      hip_adduction: {kp: 15.40298568525393, kd: 1.0431578198479492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059565566158836916, phi_a_st: -0.4173078171876538, dphi_b: -0.04978588104570575, dphi_k_st: 0.07180200886256669, dphi_k_sw: -0.001938508837492279, dphi_a_st: 0.08824692963892145, bias: -0.5127027015103501}
      inter_leg: {phi_t_st: 0.03410494749975565, phi_il: 0.020090017607027572, phi_k_st: 0.026938977105431656, phi_k_sw: -0.16259488757984736, phi_a_st: 0.1468413869271637, dphi_il: -0.2787785329524691, bias: 0.509324057340303}
      stance_knee: {phi_k_st: -0.08884456800255867, dphi_k_st: 0.209311748404483, bias: 0.0683784396535531}
      swing_knee: {phi_k_sw: 0.157053678752778, dphi_k_sw: 0.03465396625255476, bias: -0.17535352756944425}
      stance_ankle: {phi_b: -0.08496334852401666, phi_k_st: -0.001983011903781473, phi_a_st: 0.18268518753094565, phi_a_sw: 0.14733005272778021, dphi_t_st: -0.005635510738031418, dphi_il: -0.025145033457481057, dphi_k_st: -0.13151592677477733, dphi_a_st: -0.008306224889067997, dphi_a_sw: 0.009444715520540157, bias: -0.5514685456431155}
      swing_ankle: {phi_a_sw: 0.051807058647260894, dphi_a_sw: -0.1306118457988055, bias: 0.06987692744824849}
      hip_adduction: {phi_a_st: 0.17631159316399114, dphi_a_st: -0.04894262101767847, phi_roll: 0.07568005634768708, phi_yaw: -0.08496139475532893, phi_add: 0.17693330939801344, dphi_roll: 0.22580215758692973, dphi_yaw: 0.05093757504706139, dphi_add: -0.11757609801472654, bias: 0.17072908160174582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8800147613857481, inter_leg: 0.9609292464408478, stance_knee: 0.9675765142118639, swing_knee: 0.8097463862246295, stance_ankle: 1.0905551968771552, swing_ankle: 1.0070737592340457, hip_adduction: 0.8296887903936555}
    pd_gains:
      upper_body: {kp: 36.922228454961214, kd: 1.0693279783054233}
      inter_leg: {kp: 28.119452464162254, kd: 0.3168037805142937}
      stance_knee: {kp: 39.5804273658168, kd: 1.2936339915969155}
      swing_knee: {kp: 2.7959695352960074, kd: 0.06387515397982936}
      stance_ankle: {kp: 34.488766118439095, kd: 0.40831211042564}
      swing_ankle: {kp: 6.842918902758297, kd: 0.35186848076032906}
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
      upper_body: {phi_b: 0.05039014192569737, phi_a_st: -0.39538704708282074, dphi_b: -0.0167536226861621, dphi_k_st: 0.12562353398819112, dphi_k_sw: -0.011435659186561952, dphi_a_st: 0.08800098080211771, bias: -0.4930084676324917}
      inter_leg: {phi_t_st: 0.03149832653003551, phi_il: 0.06813234637517482, phi_k_st: 0.006126994708370592, phi_k_sw: -0.12675957080460068, phi_a_st: 0.14758541466998265, dphi_il: -0.25774406135258215, bias: 0.5393483338849904}
      stance_knee: {phi_k_st: -0.07016971794685697, dphi_k_st: 0.21784425146183026, bias: 0.05908618641641735}
      swing_knee: {phi_k_sw: 0.14891615590676383, dphi_k_sw: 0.052852940260920196, bias: -0.13792550836815612}
      stance_ankle: {phi_b: -0.07276431990845879, phi_k_st: -0.004138290695327698, phi_a_st: 0.13495036302224456, phi_a_sw: 0.1600477992949448, dphi_t_st: 0.01668671961047163, dphi_il: 0.017352593293961282, dphi_k_st: -0.048571945681784606, dphi_a_st: 0.018294693539999296, dphi_a_sw: 0.008729143753168144, bias: -0.5718814575402307}
      swing_ankle: {phi_a_sw: 0.024257454422379515, dphi_a_sw: -0.13510551549125513, bias: 0.06892167905765831}
      hip_adduction: {phi_a_st: 0.1614898021064946, dphi_a_st: -0.05657834359888623, phi_roll: 0.06560158092714533, phi_yaw: -0.1110887245838656, phi_add: 0.16590102399139453, dphi_roll: 0.21365252474954483, dphi_yaw: 0.0721883769880843, dphi_add: -0.11949245066053515, bias: 0.20653096144000746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8768356818408055, inter_leg: 0.9557396861464783, stance_knee: 0.9825690808930991, swing_knee: 0.8261301257215088, stance_ankle: 1.0946499471766544, swing_ankle: 1.0018903193504536, hip_adduction: 0.8279909403499373}
    pd_gains:
      upper_body: {kp: 36.92512819233939, kd: 1.157580433205001}
      inter_leg: {kp: 28.095900258604715, kd: 0.315277277175818}
      stance_knee: {kp: 39.58280307575351, kd: 1.306914670751828}
      swing_knee: {kp: 2.7988513766176735, kd: 0.061286858476308353}
      stance_ankle: {kp: 34.48771031203432, kd: 0.41219032333770766}
      swing_ankle: {kp: 6.82895429795445, kd: 0.40118195284324243}
      hip_adduction: {kp: 15.421239127436698, kd: 1.0587124629368898}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.045917233586296756, phi_a_st: -0.4486878075786427, dphi_b: -0.02397742575570831, dphi_k_st: 0.07550410957951195, dphi_k_sw: 0.017586892913351148, dphi_a_st: 0.08750688387423261, bias: -0.5006502451791426}
      inter_leg: {phi_t_st: 0.020412742490468445, phi_il: 0.04042479447924184, phi_k_st: 0.04271967998536006, phi_k_sw: -0.13769071076413594, phi_a_st: 0.1411033384986214, dphi_il: -0.21659703558875412, bias: 0.5268683133753642}
      stance_knee: {phi_k_st: -0.06268357766974465, dphi_k_st: 0.21762284728454254, bias: 0.05241548796945954}
      swing_knee: {phi_k_sw: 0.13990244766900276, dphi_k_sw: 0.06717656880248511, bias: -0.18614880849856233}
      stance_ankle: {phi_b: -0.07093905909228658, phi_k_st: -0.017055745883226812, phi_a_st: 0.13391459932959823, phi_a_sw: 0.15006708021313153, dphi_t_st: 0.029803367807830546, dphi_il: -0.031837039206023814, dphi_k_st: -0.05179349452035701, dphi_a_st: 0.0036381026717611136, dphi_a_sw: 0.001739190215203714, bias: -0.5680745815067846}
      swing_ankle: {phi_a_sw: 0.029472310329874518, dphi_a_sw: -0.12017411252536278, bias: 0.05604527037047449}
      hip_adduction: {phi_a_st: 0.16875312764989703, dphi_a_st: -0.074292106445358, phi_roll: 0.06446958651737343, phi_yaw: -0.10937420238479466, phi_add: 0.16423122254594746, dphi_roll: 0.21738743278321726, dphi_yaw: 0.0625115748086137, dphi_add: -0.12454893897586233, bias: 0.18041238727342604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8563227765402757, inter_leg: 0.9507231927498262, stance_knee: 1.0019732793857201, swing_knee: 0.8124505555879332, stance_ankle: 1.0685742676978023, swing_ankle: 1.0126473459369996, hip_adduction: 0.8417390743548553}
    pd_gains:
      upper_body: {kp: 36.942871376168426, kd: 1.0700663927567802}
      inter_leg: {kp: 28.104633573598015, kd: 0.3074300262828086}
      stance_knee: {kp: 39.57579419003901, kd: 1.3050133233940289}
      swing_knee: {kp: 2.7967499280631936, kd: 0.0669789065280204}
      stance_ankle: {kp: 34.50082329359852, kd: 0.4031112195716123}
      swing_ankle: {kp: 6.8509458916517305, kd: 0.3814827707755544}
      hip_adduction: {kp: 15.389288369818887, kd: 1.041885891527468}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05345041426823951, phi_a_st: -0.4131209270350877, dphi_b: -0.036569695460590336, dphi_k_st: 0.04479734424124313, dphi_k_sw: -0.008110999253029123, dphi_a_st: 0.09467717748387433, bias: -0.48842877981274124}
      inter_leg: {phi_t_st: 0.03342862383181995, phi_il: 0.062183909291076415, phi_k_st: 0.004806502600203314, phi_k_sw: -0.16045094494031126, phi_a_st: 0.14801895392692827, dphi_il: -0.22682088208662812, bias: 0.5410096872324655}
      stance_knee: {phi_k_st: -0.09968898732625635, dphi_k_st: 0.2189315722362174, bias: 0.07704182493032172}
      swing_knee: {phi_k_sw: 0.14996302542095571, dphi_k_sw: 0.04104257759203015, bias: -0.14523121279492116}
      stance_ankle: {phi_b: -0.08100213147612106, phi_k_st: -0.00499654606043308, phi_a_st: 0.15356625117393466, phi_a_sw: 0.14326282933741089, dphi_t_st: -0.011360748318896587, dphi_il: -0.040457325002786676, dphi_k_st: -0.045141946450352355, dphi_a_st: 0.0028784422918786937, dphi_a_sw: 0.028746188861648973, bias: -0.5712546483783083}
      swing_ankle: {phi_a_sw: 0.021043446226120793, dphi_a_sw: -0.11428838167164672, bias: 0.06636356456656481}
      hip_adduction: {phi_a_st: 0.15768056344912504, dphi_a_st: -0.053650221871730526, phi_roll: 0.03573045944731596, phi_yaw: -0.1035634572429319, phi_add: 0.15539797995737858, dphi_roll: 0.2194015560810445, dphi_yaw: 0.07380788877440206, dphi_add: -0.1283218865533816, bias: 0.17456245752583086}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.86537506914421, inter_leg: 0.9580660137581836, stance_knee: 0.9798651882910008, swing_knee: 0.806881736539603, stance_ankle: 1.0936838578434724, swing_ankle: 1.03454545245524, hip_adduction: 0.8179721338729765}
    pd_gains:
      upper_body: {kp: 36.92832666756054, kd: 1.1089284356967881}
      inter_leg: {kp: 28.082601673148886, kd: 0.3150026804424641}
      stance_knee: {kp: 39.58803454170385, kd: 1.3036406839666932}
      swing_knee: {kp: 2.805602251173782, kd: 0.06790441372652675}
      stance_ankle: {kp: 34.48023180831834, kd: 0.40249042102319255}
      swing_ankle: {kp: 6.850177400515787, kd: 0.35025680179419705}
      hip_adduction: {kp: 15.423837324189831, kd: 1.0580817018913553}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0495424453383465, phi_a_st: -0.4045761304048585, dphi_b: -0.014242455137905233, dphi_k_st: 0.12222893969752267, dphi_k_sw: -0.003649333810349803, dphi_a_st: 0.08251446528754652, bias: -0.49130833194556495}
      inter_leg: {phi_t_st: 0.025208052811842237, phi_il: 0.05647018879137889, phi_k_st: 0.009994366834242999, phi_k_sw: -0.13737787644154414, phi_a_st: 0.136748644632212, dphi_il: -0.21972720477457675, bias: 0.5359897291538664}
      stance_knee: {phi_k_st: -0.06780332536511388, dphi_k_st: 0.20612739434155122, bias: 0.06078867387317668}
      swing_knee: {phi_k_sw: 0.1464164041736701, dphi_k_sw: 0.06351738022112666, bias: -0.18425212097784338}
      stance_ankle: {phi_b: -0.06700102347191479, phi_k_st: -0.004881157403848169, phi_a_st: 0.14305303347770124, phi_a_sw: 0.17229375904107577, dphi_t_st: 0.005528940035974943, dphi_il: -0.015599432737674359, dphi_k_st: -0.05142319457293259, dphi_a_st: 0.006768752701952796, dphi_a_sw: 0.01009909842371223, bias: -0.5749096977923173}
      swing_ankle: {phi_a_sw: 0.023383654768486, dphi_a_sw: -0.141814198513973, bias: 0.06808182634310121}
      hip_adduction: {phi_a_st: 0.16612012578201435, dphi_a_st: -0.06268163500718726, phi_roll: 0.06094053554833968, phi_yaw: -0.12055767063081628, phi_add: 0.16174658053770927, dphi_roll: 0.21521418632161246, dphi_yaw: 0.07361620618212536, dphi_add: -0.12616906547611456, bias: 0.1690202202225036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8792769366031432, inter_leg: 0.9720811622654161, stance_knee: 0.9913143241016107, swing_knee: 0.813936174575084, stance_ankle: 1.088160727862812, swing_ankle: 1.0209750339174006, hip_adduction: 0.8385259550626282}
    pd_gains:
      upper_body: {kp: 36.934229885066806, kd: 1.0698806523556998}
      inter_leg: {kp: 28.101634901197798, kd: 0.30909323796000493}
      stance_knee: {kp: 39.585294766932705, kd: 1.296762446323694}
      swing_knee: {kp: 2.8095201390696505, kd: 0.0736339729972149}
      stance_ankle: {kp: 34.500132280468705, kd: 0.4142349044977352}
      swing_ankle: {kp: 6.87751484895627, kd: 0.38260511257054103}
      hip_adduction: {kp: 15.41496529056551, kd: 1.0420503134831895}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05149616856660176, phi_a_st: -0.39829969153554207, dphi_b: -0.03706716765391898, dphi_k_st: 0.047067909148468166, dphi_k_sw: 0.019606572065592093, dphi_a_st: 0.08592591739965733, bias: -0.49490432053253247}
      inter_leg: {phi_t_st: 0.02039032251357915, phi_il: 0.06874818065476808, phi_k_st: 0.012306923303014812, phi_k_sw: -0.12755416544163686, phi_a_st: 0.1536232249321676, dphi_il: -0.22559803249717525, bias: 0.5448354908293442}
      stance_knee: {phi_k_st: -0.07566919841090135, dphi_k_st: 0.2115430878048578, bias: 0.07193231239263828}
      swing_knee: {phi_k_sw: 0.15405453584940318, dphi_k_sw: 0.062438069312419416, bias: -0.19028280865799102}
      stance_ankle: {phi_b: -0.06477313742543551, phi_k_st: 0.0026003424904777524, phi_a_st: 0.15902902064692703, phi_a_sw: 0.1546582675236025, dphi_t_st: 0.007093340113906221, dphi_il: -0.022316327621244834, dphi_k_st: -0.057145754644590686, dphi_a_st: 0.0025026489764743655, dphi_a_sw: 0.002708152927071075, bias: -0.5742922241863185}
      swing_ankle: {phi_a_sw: 0.03990306599479567, dphi_a_sw: -0.12934275702413922, bias: 0.06191998931625631}
      hip_adduction: {phi_a_st: 0.16735784777654342, dphi_a_st: -0.08610425694737743, phi_roll: 0.03972550649563126, phi_yaw: -0.11267802058501365, phi_add: 0.18227943639023692, dphi_roll: 0.22017610958999315, dphi_yaw: 0.0717869214980554, dphi_add: -0.12882904206643417, bias: 0.1774336654856278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8499243827557924, inter_leg: 0.9459381494868178, stance_knee: 0.983410540448064, swing_knee: 0.8002401571017638, stance_ankle: 1.079842671479344, swing_ankle: 1.033438951216888, hip_adduction: 0.8672259397636889}
    pd_gains:
      upper_body: {kp: 36.90779723593608, kd: 1.1124349554288953}
      inter_leg: {kp: 28.129760623363794, kd: 0.2768913301785755}
      stance_knee: {kp: 39.582558476713885, kd: 1.2891762866520167}
      swing_knee: {kp: 2.7728788288498865, kd: 0.06909534613991943}
      stance_ankle: {kp: 34.53407129263901, kd: 0.3786560416809233}
      swing_ankle: {kp: 6.876914588622587, kd: 0.3857538197430705}
      hip_adduction: {kp: 15.395248826228212, kd: 1.03313898414228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05312433960449201, phi_a_st: -0.45600665575433774, dphi_b: -0.03330806156389546, dphi_k_st: 0.0778851657683141, dphi_k_sw: -0.0009291664804440061, dphi_a_st: 0.06949340732731836, bias: -0.49363544306011237}
      inter_leg: {phi_t_st: 0.015214796197488525, phi_il: 0.062128387924356085, phi_k_st: 0.03355603215068466, phi_k_sw: -0.14730052770371593, phi_a_st: 0.110488556828635, dphi_il: -0.2556015566084786, bias: 0.532362221759252}
      stance_knee: {phi_k_st: -0.08134294022331749, dphi_k_st: 0.17562674700004152, bias: 0.09203786448472386}
      swing_knee: {phi_k_sw: 0.14717190387161108, dphi_k_sw: 0.04754032018414672, bias: -0.1690484428188305}
      stance_ankle: {phi_b: -0.05817578376693791, phi_k_st: -0.016971162305518272, phi_a_st: 0.14412890462147213, phi_a_sw: 0.15869445803139368, dphi_t_st: 0.0007786388289651549, dphi_il: -0.025074956394221293, dphi_k_st: -0.11442091517268935, dphi_a_st: 0.0011402486635077955, dphi_a_sw: 0.01512454245796792, bias: -0.5838105995616943}
      swing_ankle: {phi_a_sw: 0.05815523914313573, dphi_a_sw: -0.11221526995126299, bias: 0.07926594672859158}
      hip_adduction: {phi_a_st: 0.1441259058442326, dphi_a_st: -0.053687160981298485, phi_roll: 0.048224614258763884, phi_yaw: -0.07779608581406851, phi_add: 0.139031747233637, dphi_roll: 0.21120282913172825, dphi_yaw: 0.04305820401437999, dphi_add: -0.11610617163731063, bias: 0.15761062983137059}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8339512162073047, inter_leg: 0.952306990070389, stance_knee: 0.9689959959227704, swing_knee: 0.8198769422374655, stance_ankle: 1.0847960318150907, swing_ankle: 1.0089087906687408, hip_adduction: 0.8548870910800641}
    pd_gains:
      upper_body: {kp: 36.92309664901241, kd: 1.1366260279356015}
      inter_leg: {kp: 28.105269963126002, kd: 0.29212578746765605}
      stance_knee: {kp: 39.57401095828291, kd: 1.301762120216627}
      swing_knee: {kp: 2.797185766737173, kd: 0.07645619116578434}
      stance_ankle: {kp: 34.45778248101528, kd: 0.37911038431790395}
      swing_ankle: {kp: 6.826634926256479, kd: 0.37469782183180794}
      hip_adduction: {kp: 15.381247216541167, kd: 1.0233430305139304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05617944672911794, phi_a_st: -0.4656383882326472, dphi_b: -0.018861501484079633, dphi_k_st: 0.1277544430582152, dphi_k_sw: 0.007548627943939082, dphi_a_st: 0.07789631264213857, bias: -0.5134099067875086}
      inter_leg: {phi_t_st: 0.026989323619314644, phi_il: 0.04920568745595068, phi_k_st: 0.012139478300316125, phi_k_sw: -0.15098288867844636, phi_a_st: 0.1409939066358373, dphi_il: -0.27092817158138494, bias: 0.5445775054576034}
      stance_knee: {phi_k_st: -0.07686880577524109, dphi_k_st: 0.2312632081611621, bias: 0.0730889654333368}
      swing_knee: {phi_k_sw: 0.16686534996027294, dphi_k_sw: 0.04883412736219369, bias: -0.14159182474334364}
      stance_ankle: {phi_b: -0.05151217479134846, phi_k_st: -0.0023441497928042227, phi_a_st: 0.157558964578533, phi_a_sw: 0.10953187445036813, dphi_t_st: -0.013627947675845126, dphi_il: -0.008322855291838412, dphi_k_st: -0.15470436967967438, dphi_a_st: 0.006154833047779975, dphi_a_sw: 0.016830441007759864, bias: -0.5576724374001379}
      swing_ankle: {phi_a_sw: 0.02042881132429104, dphi_a_sw: -0.1120919451256146, bias: 0.0805066557143704}
      hip_adduction: {phi_a_st: 0.13953400679441944, dphi_a_st: -0.08712390258811013, phi_roll: 0.04702201819317341, phi_yaw: -0.12095368138934166, phi_add: 0.1841860535078466, dphi_roll: 0.23716632738476656, dphi_yaw: 0.041831389899209336, dphi_add: -0.139967911681169, bias: 0.1819914619377898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8476793933414495, inter_leg: 0.9513565562898478, stance_knee: 1.001247083426521, swing_knee: 0.8503707583796358, stance_ankle: 1.093512655909591, swing_ankle: 1.0119508104251647, hip_adduction: 0.8811068790851985}
    pd_gains:
      upper_body: {kp: 36.91373629631923, kd: 1.102752283564787}
      inter_leg: {kp: 28.13121388819692, kd: 0.28999126237651524}
      stance_knee: {kp: 39.57991417588119, kd: 1.2712934425564224}
      swing_knee: {kp: 2.7686073284006327, kd: 0.05249602253604918}
      stance_ankle: {kp: 34.515766894505695, kd: 0.38808289246269956}
      swing_ankle: {kp: 6.8445656122580365, kd: 0.3797244355624406}
      hip_adduction: {kp: 15.406684144250521, kd: 1.0379580473138892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06579935731602374, phi_a_st: -0.41742129974055886, dphi_b: -0.03661335594025974, dphi_k_st: 0.07362416764705097, dphi_k_sw: -0.00653688640076358, dphi_a_st: 0.09747307707372896, bias: -0.49851306212267665}
      inter_leg: {phi_t_st: 0.005572395609438987, phi_il: 0.02675604147369634, phi_k_st: 0.03295794752604293, phi_k_sw: -0.15959273048019523, phi_a_st: 0.11643704390811935, dphi_il: -0.27381767274448493, bias: 0.5357597716419839}
      stance_knee: {phi_k_st: -0.08476246009380957, dphi_k_st: 0.23264681345364288, bias: 0.09277868023528342}
      swing_knee: {phi_k_sw: 0.18100761071018995, dphi_k_sw: 0.05425480562362842, bias: -0.18725647092494552}
      stance_ankle: {phi_b: -0.06823014052045491, phi_k_st: -0.0010134620580690094, phi_a_st: 0.14969065098092263, phi_a_sw: 0.1386406578111008, dphi_t_st: -0.007864746878209415, dphi_il: -0.025348549172545313, dphi_k_st: -0.05344173396215225, dphi_a_st: -0.0003548882523913858, dphi_a_sw: 0.019624859790888082, bias: -0.5878564962748519}
      swing_ankle: {phi_a_sw: 0.05689460610959826, dphi_a_sw: -0.12332542269425917, bias: 0.07369280992556443}
      hip_adduction: {phi_a_st: 0.14871464882497432, dphi_a_st: -0.05410968738565356, phi_roll: 0.06699034696822494, phi_yaw: -0.08716211498593132, phi_add: 0.18550250900961993, dphi_roll: 0.21353135022579023, dphi_yaw: 0.05040887278600646, dphi_add: -0.12480971013201066, bias: 0.17451197762185452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8459882816721216, inter_leg: 0.954836863091954, stance_knee: 0.9986553079774648, swing_knee: 0.8173776022314413, stance_ankle: 1.0722336517776052, swing_ankle: 1.015733747202299, hip_adduction: 0.9018375354361476}
    pd_gains:
      upper_body: {kp: 36.92310741244076, kd: 1.076802088506481}
      inter_leg: {kp: 28.112382936458978, kd: 0.25547479087250735}
      stance_knee: {kp: 39.589150626714336, kd: 1.257448789749331}
      swing_knee: {kp: 2.7567868716437207, kd: 0.06436756864291934}
      stance_ankle: {kp: 34.49506498341994, kd: 0.3849187891805687}
      swing_ankle: {kp: 6.812228465892672, kd: 0.394933737865312}
      hip_adduction: {kp: 15.412176947120042, kd: 1.040310677677697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05718786181913305, phi_a_st: -0.42805789381234577, dphi_b: -0.0424399301566371, dphi_k_st: 0.06069410105383652, dphi_k_sw: 0.003035276040550235, dphi_a_st: 0.09318590640396697, bias: -0.5076461230683397}
      inter_leg: {phi_t_st: 0.039986623102882694, phi_il: 0.03394959734672806, phi_k_st: 0.03024896633446304, phi_k_sw: -0.14290454307554165, phi_a_st: 0.15254997437325474, dphi_il: -0.27124294003069105, bias: 0.5197409700118443}
      stance_knee: {phi_k_st: -0.05517265676862903, dphi_k_st: 0.21236188766364936, bias: 0.07010077758405889}
      swing_knee: {phi_k_sw: 0.15591271386007355, dphi_k_sw: 0.035558720274881606, bias: -0.17429055340738636}
      stance_ankle: {phi_b: -0.08588838007502628, phi_k_st: 0.00019111577896649992, phi_a_st: 0.1842162485626106, phi_a_sw: 0.15450722480888818, dphi_t_st: -0.0033183945002573283, dphi_il: -0.03125961977210134, dphi_k_st: -0.12334852939458617, dphi_a_st: 0.024071508619144033, dphi_a_sw: -0.0025255819909869104, bias: -0.556235344391562}
      swing_ankle: {phi_a_sw: 0.05262003040755554, dphi_a_sw: -0.10003237253129238, bias: 0.06875704056466285}
      hip_adduction: {phi_a_st: 0.17650709592743372, dphi_a_st: -0.0450710169671746, phi_roll: 0.0516627872490207, phi_yaw: -0.09416699137907696, phi_add: 0.19306863339016353, dphi_roll: 0.23549130565531531, dphi_yaw: 0.07115223269813792, dphi_add: -0.13076481581893853, bias: 0.1918026457466746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9062075206771949, inter_leg: 0.9760242351362042, stance_knee: 0.97984597395006, swing_knee: 0.8243261917229563, stance_ankle: 1.090159053760274, swing_ankle: 1.006738246529528, hip_adduction: 0.881556647309793}
    pd_gains:
      upper_body: {kp: 36.90508820168325, kd: 1.138909869500826}
      inter_leg: {kp: 28.099646641992422, kd: 0.3167965034218424}
      stance_knee: {kp: 39.536762558501245, kd: 1.271699736585503}
      swing_knee: {kp: 2.7985805125614025, kd: 0.06586503568928406}
      stance_ankle: {kp: 34.47663639420393, kd: 0.37467145307588146}
      swing_ankle: {kp: 6.820690967377846, kd: 0.35826069409351297}
      hip_adduction: {kp: 15.41622136760966, kd: 1.025327795701273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05798764181343006, phi_a_st: -0.4475975995541536, dphi_b: -0.027345063981478988, dphi_k_st: 0.03829366728902766, dphi_k_sw: 0.0037019790065068356, dphi_a_st: 0.0860655363340098, bias: -0.5016187560176013}
      inter_leg: {phi_t_st: 0.03196067900938094, phi_il: 0.045930881480571714, phi_k_st: 0.0374289270742952, phi_k_sw: -0.18233756013724872, phi_a_st: 0.1491450832982849, dphi_il: -0.2669335522603666, bias: 0.5391911573566167}
      stance_knee: {phi_k_st: -0.1003139291190738, dphi_k_st: 0.2369570619210246, bias: 0.06924942618714727}
      swing_knee: {phi_k_sw: 0.13944250529428626, dphi_k_sw: 0.0577412698940268, bias: -0.1382047898464011}
      stance_ankle: {phi_b: -0.06380384422563694, phi_k_st: -0.007875378479899126, phi_a_st: 0.14669959828764056, phi_a_sw: 0.10726397505510107, dphi_t_st: -0.024148075964092304, dphi_il: -0.0064767162802575615, dphi_k_st: -0.04580800834098389, dphi_a_st: -0.002270855502709451, dphi_a_sw: 0.027994426544240964, bias: -0.5774142033212062}
      swing_ankle: {phi_a_sw: 0.05516872406347037, dphi_a_sw: -0.13008542694529016, bias: 0.09114799799972782}
      hip_adduction: {phi_a_st: 0.195075902043983, dphi_a_st: -0.07829749468257681, phi_roll: 0.057153347141212084, phi_yaw: -0.11395773826880831, phi_add: 0.15461588985095573, dphi_roll: 0.2196196640192267, dphi_yaw: 0.05329816003462983, dphi_add: -0.16452883006728108, bias: 0.16309490221357795}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8789146293857049, inter_leg: 0.9754726631922891, stance_knee: 0.9856167257716637, swing_knee: 0.8151845908395409, stance_ankle: 1.0839409902882389, swing_ankle: 1.0232274009177231, hip_adduction: 0.8800780493448329}
    pd_gains:
      upper_body: {kp: 36.92198188517218, kd: 1.1025050939102305}
      inter_leg: {kp: 28.11962888790208, kd: 0.2927139934759437}
      stance_knee: {kp: 39.57791504546822, kd: 1.3116103364457905}
      swing_knee: {kp: 2.7910333115403585, kd: 0.06965610493626263}
      stance_ankle: {kp: 34.488073913989766, kd: 0.37971580282314576}
      swing_ankle: {kp: 6.877867328770832, kd: 0.3469433511008771}
      hip_adduction: {kp: 15.43414918310121, kd: 1.0564427975326551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05471333181811289, phi_a_st: -0.46466263501742666, dphi_b: -0.02028671831513461, dphi_k_st: 0.1412562282809576, dphi_k_sw: -0.003024893071202775, dphi_a_st: 0.09192742804856019, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.032787769434508056, phi_il: 0.057396853207674944, phi_k_st: 0.0095004536229285, phi_k_sw: -0.1402075006373375, phi_a_st: 0.13139848708205135, dphi_il: -0.22671816081060142, bias: 0.5322785842323867}
      stance_knee: {phi_k_st: -0.08023516464726109, dphi_k_st: 0.24366281746806892, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.14351470042905784, dphi_k_sw: 0.05181753576569207, bias: -0.15471833135893687}
      stance_ankle: {phi_b: -0.07155755509207494, phi_k_st: -0.0036155534181426165, phi_a_st: 0.13551281273678645, phi_a_sw: 0.15587104136225916, dphi_t_st: -0.001983965830964422, dphi_il: -0.02608431877166549, dphi_k_st: -0.05758005749896262, dphi_a_st: 0.003177106351276394, dphi_a_sw: 0.02562461286729359, bias: -0.5729501340622852}
      swing_ankle: {phi_a_sw: 0.022145415998654123, dphi_a_sw: -0.12384972250149717, bias: 0.07152143446040597}
      hip_adduction: {phi_a_st: 0.17811233792246403, dphi_a_st: -0.05491566222388907, phi_roll: 0.06357308387773473, phi_yaw: -0.10949994785124872, phi_add: 0.1626660555827545, dphi_roll: 0.22054659755974687, dphi_yaw: 0.06449816750337341, dphi_add: -0.13224252528855457, bias: 0.15903044741770184}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8649973710771982, inter_leg: 0.9756919255282263, stance_knee: 0.9984500753652756, swing_knee: 0.8139459019958144, stance_ankle: 1.0826177371450152, swing_ankle: 1.0211017417093926, hip_adduction: 0.8199135846810638}
    pd_gains:
      upper_body: {kp: 36.93981071759766, kd: 1.0579037270834757}
      inter_leg: {kp: 28.11558774779189, kd: 0.2954309000521501}
      stance_knee: {kp: 39.53444809406685, kd: 1.3119546792987373}
      swing_knee: {kp: 2.767797621809749, kd: 0.048442817382395996}
      stance_ankle: {kp: 34.476411176339326, kd: 0.37712295112628946}
      swing_ankle: {kp: 6.872028596224847, kd: 0.37235808483997435}
      hip_adduction: {kp: 15.414978557691883, kd: 1.041043701411349}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05495421573626695, phi_a_st: -0.42740339555475804, dphi_b: -0.0383628885207222, dphi_k_st: 0.14211620206033915, dphi_k_sw: -0.007338557561045808, dphi_a_st: 0.0929525392628344, bias: -0.5105213297788325}
      inter_leg: {phi_t_st: 0.038428975347331015, phi_il: 0.05836366331717, phi_k_st: 0.045443777611616956, phi_k_sw: -0.14676333209238654, phi_a_st: 0.14315880153847274, dphi_il: -0.2741483288393661, bias: 0.5230138242592991}
      stance_knee: {phi_k_st: -0.09301217988244694, dphi_k_st: 0.22706463601468255, bias: 0.08188544182598083}
      swing_knee: {phi_k_sw: 0.1448720577582278, dphi_k_sw: 0.0285881508989868, bias: -0.14719688620578852}
      stance_ankle: {phi_b: -0.08105011586856865, phi_k_st: -0.02578311208823393, phi_a_st: 0.1319117962751004, phi_a_sw: 0.137466063935129, dphi_t_st: 0.001393184196286498, dphi_il: -0.006347314259562557, dphi_k_st: -0.057839062091268725, dphi_a_st: -0.008977098840716907, dphi_a_sw: 0.016742076094116872, bias: -0.5736817779854945}
      swing_ankle: {phi_a_sw: 0.037841004802466924, dphi_a_sw: -0.12547555172108601, bias: 0.10558227249003511}
      hip_adduction: {phi_a_st: 0.17810390767906864, dphi_a_st: -0.07573204160152677, phi_roll: 0.04357568753221986, phi_yaw: -0.10429288669204383, phi_add: 0.15731449580329168, dphi_roll: 0.23165224016693944, dphi_yaw: 0.061075365341881085, dphi_add: -0.13219876227100277, bias: 0.21877265000955362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8877073459669422, inter_leg: 0.9445047499902256, stance_knee: 1.010595657853644, swing_knee: 0.8131597191484655, stance_ankle: 1.0952719457500013, swing_ankle: 1.0160606569426696, hip_adduction: 0.8726663586843697}
    pd_gains:
      upper_body: {kp: 36.926204500149844, kd: 1.1187169305214821}
      inter_leg: {kp: 28.128754356700846, kd: 0.26991358069642213}
      stance_knee: {kp: 39.59068522704786, kd: 1.2682891368395273}
      swing_knee: {kp: 2.7779227914760636, kd: 0.05148060789584094}
      stance_ankle: {kp: 34.522315069382984, kd: 0.37270181876593383}
      swing_ankle: {kp: 6.844615474876127, kd: 0.36950827883207416}
      hip_adduction: {kp: 15.406564724273267, kd: 1.043166014208913}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06539887096060934, phi_a_st: -0.4142846226084788, dphi_b: -0.04700693717137742, dphi_k_st: 0.07677211520427749, dphi_k_sw: -0.003246140593402993, dphi_a_st: 0.09750323679440005, bias: -0.5061556807571326}
      inter_leg: {phi_t_st: 0.007435475594554083, phi_il: 0.022236012709827526, phi_k_st: 0.032894981003360725, phi_k_sw: -0.15698865959701333, phi_a_st: 0.1535297772339743, dphi_il: -0.2675518466590998, bias: 0.5273288884531387}
      stance_knee: {phi_k_st: -0.08997043617802654, dphi_k_st: 0.23946664026818953, bias: 0.0713709660069323}
      swing_knee: {phi_k_sw: 0.15228674779565368, dphi_k_sw: 0.0431881006288382, bias: -0.14073130744911233}
      stance_ankle: {phi_b: -0.06642240994974954, phi_k_st: -0.007556467083504904, phi_a_st: 0.1567650659165845, phi_a_sw: 0.10120450380603209, dphi_t_st: -0.007619102258359847, dphi_il: -0.03307015232197142, dphi_k_st: -0.05626380423508024, dphi_a_st: -0.0021386160746076324, dphi_a_sw: 0.019761480485191392, bias: -0.5580582565096079}
      swing_ankle: {phi_a_sw: 0.041253627286939765, dphi_a_sw: -0.12752515176131596, bias: 0.0863647974581274}
      hip_adduction: {phi_a_st: 0.1688979026289284, dphi_a_st: -0.04209321238960359, phi_roll: 0.06668641405800486, phi_yaw: -0.11289824831967052, phi_add: 0.17959063164606875, dphi_roll: 0.22232217405398788, dphi_yaw: 0.06003139764262398, dphi_add: -0.12139845459474033, bias: 0.14914189035777944}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8622597730934786, inter_leg: 0.981421337096956, stance_knee: 0.9704311150483125, swing_knee: 0.8151845908395409, stance_ankle: 1.0851186782489999, swing_ankle: 1.0092541005438571, hip_adduction: 0.8484802815563731}
    pd_gains:
      upper_body: {kp: 36.92348512363513, kd: 1.1376177391334321}
      inter_leg: {kp: 28.11962888790208, kd: 0.2927139934759437}
      stance_knee: {kp: 39.58228189270023, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8002576282684326, kd: 0.06965610493626263}
      stance_ankle: {kp: 34.490461237947336, kd: 0.37971580282314576}
      swing_ankle: {kp: 6.877867328770832, kd: 0.3469433511008771}
      hip_adduction: {kp: 15.43414918310121, kd: 1.039045976157515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05471333181811289, phi_a_st: -0.4628428966432458, dphi_b: -0.04709742270494563, dphi_k_st: 0.13004198247716478, dphi_k_sw: -0.00013261424200045968, dphi_a_st: 0.06286530671378839, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.02299457453378341, phi_k_st: 0.0095004536229285, phi_k_sw: -0.14587523416433362, phi_a_st: 0.13693767648115376, dphi_il: -0.22671816081060142, bias: 0.5464952458840706}
      stance_knee: {phi_k_st: -0.067065872332617, dphi_k_st: 0.24366281746806892, bias: 0.07395764246795442}
      swing_knee: {phi_k_sw: 0.14351470042905784, dphi_k_sw: 0.04416060455126092, bias: -0.15471833135893687}
      stance_ankle: {phi_b: -0.05610797933717136, phi_k_st: -0.0046516318079903125, phi_a_st: 0.1536021454382834, phi_a_sw: 0.10994608244049577, dphi_t_st: -0.012217191839099103, dphi_il: -0.01077390164524239, dphi_k_st: -0.14517326006864906, dphi_a_st: 0.003177106351276394, dphi_a_sw: 0.019054026076156187, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.019924620678972854, dphi_a_sw: -0.11838383030958087, bias: 0.09775663840937258}
      hip_adduction: {phi_a_st: 0.14011180119883396, dphi_a_st: -0.07962578391626247, phi_roll: 0.04962093490800225, phi_yaw: -0.11187322374820331, phi_add: 0.18192972281474046, dphi_roll: 0.24085366885643558, dphi_yaw: 0.06449816750337341, dphi_add: -0.14531246981933366, bias: 0.17789564125313304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8595431810355052, inter_leg: 0.9686342550173618, stance_knee: 0.9919391332267764, swing_knee: 0.8209373942167036, stance_ankle: 1.0676976406216787, swing_ankle: 1.022048129587839, hip_adduction: 0.902564890008484}
    pd_gains:
      upper_body: {kp: 36.93423353246229, kd: 1.0743321574433404}
      inter_leg: {kp: 28.110789750317178, kd: 0.25041069499829727}
      stance_knee: {kp: 39.588930328329134, kd: 1.2643757254675616}
      swing_knee: {kp: 2.764872537013756, kd: 0.0714395315056167}
      stance_ankle: {kp: 34.488830161024914, kd: 0.3886697506927368}
      swing_ankle: {kp: 6.817849880516893, kd: 0.3898728104299652}
      hip_adduction: {kp: 15.409518004158357, kd: 1.039317028041833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05525097232662387, phi_a_st: -0.4195633196185088, dphi_b: -0.04402543487000892, dphi_k_st: 0.06121660335971301, dphi_k_sw: 0.005862219368431681, dphi_a_st: 0.0951233571369517, bias: -0.5131893280675344}
      inter_leg: {phi_t_st: 0.04280739428636412, phi_il: 0.03547669132941752, phi_k_st: 0.02741497016912505, phi_k_sw: -0.1395497133939842, phi_a_st: 0.15391253191665694, dphi_il: -0.2775374960462976, bias: 0.5124816921183577}
      stance_knee: {phi_k_st: -0.056222038956845626, dphi_k_st: 0.2091844251025728, bias: 0.07096497620568404}
      swing_knee: {phi_k_sw: 0.1505972559057427, dphi_k_sw: 0.04012820299821493, bias: -0.1660305300008014}
      stance_ankle: {phi_b: -0.07308578627602477, phi_k_st: -0.0047111953127748725, phi_a_st: 0.19170877500143765, phi_a_sw: 0.14437035908912765, dphi_t_st: -0.0006392595287556526, dphi_il: -0.026518134139897932, dphi_k_st: -0.1211348270551506, dphi_a_st: 0.03024729192784756, dphi_a_sw: -0.006334311309402214, bias: -0.5532148231008911}
      swing_ankle: {phi_a_sw: 0.055637872111547214, dphi_a_sw: -0.11070758877360347, bias: 0.06572604732957768}
      hip_adduction: {phi_a_st: 0.17699576771840964, dphi_a_st: -0.045948163900027615, phi_roll: 0.03442656060148067, phi_yaw: -0.09469429549702163, phi_add: 0.18345867432328913, dphi_roll: 0.2172746541101756, dphi_yaw: 0.07419008449384146, dphi_add: -0.12746434367834134, bias: 0.18048957463665183}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8852542975865506, inter_leg: 0.9441288443003765, stance_knee: 1.0007419044222396, swing_knee: 0.8197606208226397, stance_ankle: 1.0781538502238552, swing_ankle: 1.017760935116519, hip_adduction: 0.908125010827455}
    pd_gains:
      upper_body: {kp: 36.911970535249935, kd: 1.112692838206935}
      inter_leg: {kp: 28.100766838321164, kd: 0.270481028909228}
      stance_knee: {kp: 39.57820969134464, kd: 1.255134716628166}
      swing_knee: {kp: 2.8130528663969194, kd: 0.06715920156669705}
      stance_ankle: {kp: 34.48433073346644, kd: 0.3770705756964382}
      swing_ankle: {kp: 6.87617950642009, kd: 0.3503620274550637}
      hip_adduction: {kp: 15.415179725790372, kd: 1.0536035722184778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060785239654479815, phi_a_st: -0.4248903910347402, dphi_b: -0.0699685923057074, dphi_k_st: 0.06032248734349259, dphi_k_sw: -0.011822570172120565, dphi_a_st: 0.0680170830443074, bias: -0.5132503455437933}
      inter_leg: {phi_t_st: 0.03772662076563375, phi_il: 0.0718135081710887, phi_k_st: 0.021531459027243682, phi_k_sw: -0.15743030284853174, phi_a_st: 0.1314917534230973, dphi_il: -0.2461385044379592, bias: 0.5245292588241007}
      stance_knee: {phi_k_st: -0.09490411174421699, dphi_k_st: 0.22418402702640985, bias: 0.0787037269372832}
      swing_knee: {phi_k_sw: 0.1455054527711233, dphi_k_sw: 0.03405790943076489, bias: -0.1869074508432184}
      stance_ankle: {phi_b: -0.06803613643983979, phi_k_st: -0.0013687912612518624, phi_a_st: 0.14854912010598373, phi_a_sw: 0.11129860610097302, dphi_t_st: -0.00423053188715732, dphi_il: -0.00606343384945874, dphi_k_st: -0.059128551520607406, dphi_a_st: -0.009402905275296934, dphi_a_sw: 0.013199020121945034, bias: -0.5727929878104513}
      swing_ankle: {phi_a_sw: 0.10107003449842376, dphi_a_sw: -0.12047767381769758, bias: 0.06722434207372238}
      hip_adduction: {phi_a_st: 0.16394671520196896, dphi_a_st: -0.06238862619181311, phi_roll: 0.07108399748462392, phi_yaw: -0.10432836601135406, phi_add: 0.18238041255249424, dphi_roll: 0.23338071978492875, dphi_yaw: 0.05839367734344986, dphi_add: -0.13762237030795085, bias: 0.16630842995432263}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8701295693566296, inter_leg: 0.9743194743415305, stance_knee: 0.9783083157825938, swing_knee: 0.8218924027551454, stance_ankle: 1.0816379082356369, swing_ankle: 1.0187905849681997, hip_adduction: 0.8194277050798212}
    pd_gains:
      upper_body: {kp: 36.93736606943858, kd: 1.1138232208923975}
      inter_leg: {kp: 28.117345483969803, kd: 0.2930786701602837}
      stance_knee: {kp: 39.58602717824784, kd: 1.3181045177087816}
      swing_knee: {kp: 2.7745767558019367, kd: 0.06981041795996212}
      stance_ankle: {kp: 34.48187655488195, kd: 0.38171916515793264}
      swing_ankle: {kp: 6.861610012189455, kd: 0.33848481617554704}
      hip_adduction: {kp: 15.439461807609465, kd: 1.0386038995533713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05189189783712759, phi_a_st: -0.4700348000172402, dphi_b: -0.0324922766589394, dphi_k_st: 0.07989133712112367, dphi_k_sw: -0.0012745207684866514, dphi_a_st: 0.061996207723098516, bias: -0.5014707902016512}
      inter_leg: {phi_t_st: 0.03792910771907999, phi_il: 0.05181817430264827, phi_k_st: 0.014279629989090437, phi_k_sw: -0.1477548557720026, phi_a_st: 0.1347231495796818, dphi_il: -0.22372202469529295, bias: 0.5342909438935087}
      stance_knee: {phi_k_st: -0.05996289109785119, dphi_k_st: 0.2139106297678496, bias: 0.06793271672436436}
      swing_knee: {phi_k_sw: 0.14107892092655402, dphi_k_sw: 0.02861435852039993, bias: -0.15758907998596547}
      stance_ankle: {phi_b: -0.07021602951122852, phi_k_st: -0.001775703584324049, phi_a_st: 0.1486055543634587, phi_a_sw: 0.11616870972451215, dphi_t_st: -0.00833631854597725, dphi_il: -0.007934900285449374, dphi_k_st: -0.05276083846192942, dphi_a_st: -0.003945696573735624, dphi_a_sw: 0.024674560479704344, bias: -0.5681084195523867}
      swing_ankle: {phi_a_sw: 0.02976153430651345, dphi_a_sw: -0.1248735714377355, bias: 0.09196035854570317}
      hip_adduction: {phi_a_st: 0.1789917315540199, dphi_a_st: -0.08155206155245545, phi_roll: 0.0654108742152606, phi_yaw: -0.10935603997861654, phi_add: 0.15910655018432962, dphi_roll: 0.21685437903361884, dphi_yaw: 0.0539046904030729, dphi_add: -0.13340431616094775, bias: 0.22339199838014948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8983265163752083, inter_leg: 0.9695696423422989, stance_knee: 0.9884919837746269, swing_knee: 0.7944696676973046, stance_ankle: 1.1054215176056932, swing_ankle: 1.0159514960326081, hip_adduction: 0.8923196479942739}
    pd_gains:
      upper_body: {kp: 36.91283831774535, kd: 1.1181835603032444}
      inter_leg: {kp: 28.09396319781386, kd: 0.2778506357878168}
      stance_knee: {kp: 39.582160689088056, kd: 1.2974939302576534}
      swing_knee: {kp: 2.798294580914171, kd: 0.06716934395664056}
      stance_ankle: {kp: 34.46046783016351, kd: 0.37005337555359097}
      swing_ankle: {kp: 6.8766323958258155, kd: 0.3743314077025334}
      hip_adduction: {kp: 15.397100541224013, kd: 1.004265793498565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057115315701868, phi_a_st: -0.4680085408534998, dphi_b: -0.03361609082401334, dphi_k_st: 0.11577820577733014, dphi_k_sw: 0.014162196921905254, dphi_a_st: 0.07426629379443783, bias: -0.511789112199342}
      inter_leg: {phi_t_st: 0.03775756428648798, phi_il: 0.07741218118279107, phi_k_st: 0.02509248629667458, phi_k_sw: -0.15613940151619785, phi_a_st: 0.13859835862538702, dphi_il: -0.26104346771065706, bias: 0.5495107766762133}
      stance_knee: {phi_k_st: -0.07717497825556366, dphi_k_st: 0.24254024221977355, bias: 0.09532467514317172}
      swing_knee: {phi_k_sw: 0.14975940115697867, dphi_k_sw: 0.06198102537488144, bias: -0.1668794304891724}
      stance_ankle: {phi_b: -0.06785957231037838, phi_k_st: -0.0139344323079588, phi_a_st: 0.1611674015866384, phi_a_sw: 0.1569972187314494, dphi_t_st: 0.0021208012179922825, dphi_il: 0.012771982453082765, dphi_k_st: -0.10986197010254767, dphi_a_st: -0.012469402374086325, dphi_a_sw: 0.01975282156497084, bias: -0.5557951692870593}
      swing_ankle: {phi_a_sw: 0.05716190474797993, dphi_a_sw: -0.11867277540419319, bias: 0.08281330585853632}
      hip_adduction: {phi_a_st: 0.15713438115912218, dphi_a_st: -0.07453297862070303, phi_roll: 0.0655596453386494, phi_yaw: -0.10319860925508739, phi_add: 0.1495295676766586, dphi_roll: 0.22704715468401274, dphi_yaw: 0.046243416752063796, dphi_add: -0.15949003810964327, bias: 0.15833521643803164}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.907324817826753, inter_leg: 0.9604402008375021, stance_knee: 0.9915301091670052, swing_knee: 0.7996968565896252, stance_ankle: 1.0799214668348078, swing_ankle: 1.0193611563370577, hip_adduction: 0.8697320833781917}
    pd_gains:
      upper_body: {kp: 36.9061764425012, kd: 1.1401836204579479}
      inter_leg: {kp: 28.10139714178602, kd: 0.2638874174735283}
      stance_knee: {kp: 39.572143323096384, kd: 1.298449654166193}
      swing_knee: {kp: 2.7680776565899374, kd: 0.07569214451965108}
      stance_ankle: {kp: 34.45870171584379, kd: 0.37826648983928796}
      swing_ankle: {kp: 6.83287335924539, kd: 0.3899432317968348}
      hip_adduction: {kp: 15.389546926475685, kd: 1.0402429934945774}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054021777056076366, phi_a_st: -0.4642880492414574, dphi_b: -0.042285035489309133, dphi_k_st: 0.06284632755317564, dphi_k_sw: 0.011967366673555288, dphi_a_st: 0.06606662706120969, bias: -0.49032176087074414}
      inter_leg: {phi_t_st: 0.025415271876386918, phi_il: 0.04630084190290585, phi_k_st: 0.02058623798739794, phi_k_sw: -0.17732692407312733, phi_a_st: 0.11003966405611967, dphi_il: -0.2592508165089741, bias: 0.5461625053105243}
      stance_knee: {phi_k_st: -0.09369715193311341, dphi_k_st: 0.2268739151671501, bias: 0.07405481779162149}
      swing_knee: {phi_k_sw: 0.1367220959948982, dphi_k_sw: 0.04403239153168527, bias: -0.18082048451423938}
      stance_ankle: {phi_b: -0.12079653033803431, phi_k_st: -0.020968039627540482, phi_a_st: 0.15186788677058566, phi_a_sw: 0.14462440726265852, dphi_t_st: -0.013436866140742396, dphi_il: 0.002556211530637736, dphi_k_st: -0.1568278406352936, dphi_a_st: -0.0020813066575585248, dphi_a_sw: 0.035682937237350755, bias: -0.5719955942621527}
      swing_ankle: {phi_a_sw: 0.0804817990348986, dphi_a_sw: -0.12351351350363014, bias: 0.07182877067064845}
      hip_adduction: {phi_a_st: 0.1579162178962971, dphi_a_st: -0.06765548396811487, phi_roll: 0.04988233363767466, phi_yaw: -0.10291532611620709, phi_add: 0.15242897938183264, dphi_roll: 0.22782160175598845, dphi_yaw: 0.05127887484231011, dphi_add: -0.14888998647596136, bias: 0.1991858237877547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8963224317885801, inter_leg: 0.9395638866419967, stance_knee: 0.9985609841799371, swing_knee: 0.8126396338079347, stance_ankle: 1.081416792527779, swing_ankle: 1.0335528799557498, hip_adduction: 0.9060345496144065}
    pd_gains:
      upper_body: {kp: 36.920237685951655, kd: 1.0362501203112655}
      inter_leg: {kp: 28.10250555544412, kd: 0.25449329478179805}
      stance_knee: {kp: 39.57675846407125, kd: 1.2678962282999822}
      swing_knee: {kp: 2.7571861710316816, kd: 0.0655071257827327}
      stance_ankle: {kp: 34.53233992742134, kd: 0.3699521023776799}
      swing_ankle: {kp: 6.881380472557752, kd: 0.40483077420910035}
      hip_adduction: {kp: 15.42195230432565, kd: 1.0323485978866285}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.057111373398043494, phi_a_st: -0.41059227451661073, dphi_b: -0.03536832715769152, dphi_k_st: 0.06462835428826745, dphi_k_sw: 0.012797591982682937, dphi_a_st: 0.09504479552926719, bias: -0.5097978332653833}
      inter_leg: {phi_t_st: 0.008345924828335244, phi_il: 0.06817908552853859, phi_k_st: 0.014084037430437898, phi_k_sw: -0.1571802374551829, phi_a_st: 0.13178941050964055, dphi_il: -0.25711766912747563, bias: 0.5257142482764122}
      stance_knee: {phi_k_st: -0.07078953603665199, dphi_k_st: 0.23997099755151935, bias: 0.07561443055736375}
      swing_knee: {phi_k_sw: 0.17875627580747663, dphi_k_sw: 0.017918749001251403, bias: -0.18529799224174043}
      stance_ankle: {phi_b: -0.08924052637612612, phi_k_st: -0.012366484107115472, phi_a_st: 0.1664293731644555, phi_a_sw: 0.10812700533412184, dphi_t_st: 0.0024992779517323, dphi_il: -0.02712894540756503, dphi_k_st: -0.11933470246745173, dphi_a_st: -0.015307877509371733, dphi_a_sw: 0.016151119900967768, bias: -0.6078356769788922}
      swing_ankle: {phi_a_sw: 0.042835651883522126, dphi_a_sw: -0.12402691589247909, bias: 0.07747377321154568}
      hip_adduction: {phi_a_st: 0.11496444175051607, dphi_a_st: -0.06022088663853546, phi_roll: 0.06886155824293395, phi_yaw: -0.10946739964108244, phi_add: 0.18872763246424845, dphi_roll: 0.22212789571444483, dphi_yaw: 0.08672911564092563, dphi_add: -0.15109088736656523, bias: 0.15158233618487557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8812398696192052, inter_leg: 0.9729892513939813, stance_knee: 0.9824347625989438, swing_knee: 0.8215667834006587, stance_ankle: 1.0871189364909186, swing_ankle: 1.0388700200341283, hip_adduction: 0.814473140358753}
    pd_gains:
      upper_body: {kp: 36.89775111439689, kd: 1.1489033006170597}
      inter_leg: {kp: 28.122482123882154, kd: 0.3108097031698235}
      stance_knee: {kp: 39.575410627589434, kd: 1.291571357819026}
      swing_knee: {kp: 2.7953715919204183, kd: 0.05669887125575809}
      stance_ankle: {kp: 34.464792328401316, kd: 0.40531757624426845}
      swing_ankle: {kp: 6.812881455769099, kd: 0.36541005871081017}
      hip_adduction: {kp: 15.41489684632699, kd: 1.0107969270405501}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04772244306602507, phi_a_st: -0.40966328414703096, dphi_b: -0.0249304973835637, dphi_k_st: 0.11247338810871249, dphi_k_sw: -0.0055618788435982495, dphi_a_st: 0.09432066577866606, bias: -0.5019916968900263}
      inter_leg: {phi_t_st: 0.031132212016356194, phi_il: 0.05902941344345531, phi_k_st: 0.02170446961321336, phi_k_sw: -0.1739713256793637, phi_a_st: 0.13781632740419625, dphi_il: -0.24440974299610618, bias: 0.5435150689005951}
      stance_knee: {phi_k_st: -0.10354033389168903, dphi_k_st: 0.2178411390839901, bias: 0.05647643051711365}
      swing_knee: {phi_k_sw: 0.15262106485290083, dphi_k_sw: 0.04993955382147679, bias: -0.17743396265114506}
      stance_ankle: {phi_b: -0.10026996774710314, phi_k_st: -0.0013077603847739343, phi_a_st: 0.14691357438548916, phi_a_sw: 0.1423880794714088, dphi_t_st: 0.03210369954064279, dphi_il: -0.0341636310727998, dphi_k_st: -0.06537339755148, dphi_a_st: 0.00844380513194204, dphi_a_sw: 0.00764610128757455, bias: -0.5736707620010559}
      swing_ankle: {phi_a_sw: 0.10008166422623539, dphi_a_sw: -0.12555664157286825, bias: 0.07126504305332007}
      hip_adduction: {phi_a_st: 0.15910185608321747, dphi_a_st: -0.05475673777542091, phi_roll: 0.08199232817613332, phi_yaw: -0.11631322452969385, phi_add: 0.16506490497383927, dphi_roll: 0.21741055253928998, dphi_yaw: 0.04382801447002695, dphi_add: -0.156448766046391, bias: 0.1982362495919093}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.843160745467714, inter_leg: 0.9306368866151608, stance_knee: 0.9842176028114824, swing_knee: 0.8138893594427978, stance_ankle: 1.083419843458291, swing_ankle: 1.0157915783883518, hip_adduction: 0.8320933241165299}
    pd_gains:
      upper_body: {kp: 36.90539384177531, kd: 1.0403592589951878}
      inter_leg: {kp: 28.091584645396964, kd: 0.25450430684279446}
      stance_knee: {kp: 39.53278984308346, kd: 1.3115113931842974}
      swing_knee: {kp: 2.766900237450584, kd: 0.060079648694616884}
      stance_ankle: {kp: 34.50199108799021, kd: 0.38654374354466764}
      swing_ankle: {kp: 6.826371662213929, kd: 0.3700255938891329}
      hip_adduction: {kp: 15.424051943964603, kd: 1.0351869545870853}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05210763571488715, phi_a_st: -0.4150231915044603, dphi_b: -0.04041936224534506, dphi_k_st: 0.061110076856089254, dphi_k_sw: 0.007564725913345371, dphi_a_st: 0.09587448422885174, bias: -0.5080107206426897}
      inter_leg: {phi_t_st: 0.037571794759790035, phi_il: 0.05136388272131309, phi_k_st: 0.024245832505026665, phi_k_sw: -0.16166123448621608, phi_a_st: 0.16018328441615093, dphi_il: -0.26182951968546764, bias: 0.5243443547889075}
      stance_knee: {phi_k_st: -0.06736082459329037, dphi_k_st: 0.2457343610577933, bias: 0.07553714522185577}
      swing_knee: {phi_k_sw: 0.17831684279750623, dphi_k_sw: 0.03074765577898283, bias: -0.1295198161140109}
      stance_ankle: {phi_b: -0.05420013946460597, phi_k_st: -0.013002802258420432, phi_a_st: 0.18762842872149435, phi_a_sw: 0.15854535395519284, dphi_t_st: -0.004326821490055307, dphi_il: -0.002889264247031204, dphi_k_st: -0.12122721218375106, dphi_a_st: 0.005353827164053276, dphi_a_sw: 0.02886657953946761, bias: -0.5646989561064779}
      swing_ankle: {phi_a_sw: 0.027592580989028257, dphi_a_sw: -0.12253901348872236, bias: 0.08771921376302219}
      hip_adduction: {phi_a_st: 0.13776001350949424, dphi_a_st: -0.049292718872502694, phi_roll: 0.058259242626532926, phi_yaw: -0.1064807568877856, phi_add: 0.19219947567898557, dphi_roll: 0.2144955052661348, dphi_yaw: 0.05684934439023875, dphi_add: -0.1376573291279013, bias: 0.17789910021250174}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8716155624600843, inter_leg: 0.9663383958198049, stance_knee: 0.9801468351195219, swing_knee: 0.8192032505511406, stance_ankle: 1.0869009845339728, swing_ankle: 1.0038111774880183, hip_adduction: 0.889845850558175}
    pd_gains:
      upper_body: {kp: 36.91576852469224, kd: 1.147076203751527}
      inter_leg: {kp: 28.103538154453844, kd: 0.3195005902359064}
      stance_knee: {kp: 39.5347957060021, kd: 1.2662570311799064}
      swing_knee: {kp: 2.7985948540491994, kd: 0.06770041399929919}
      stance_ankle: {kp: 34.48375844094759, kd: 0.3595807945144248}
      swing_ankle: {kp: 6.8197170305715495, kd: 0.35814224378537973}
      hip_adduction: {kp: 15.418407355999314, kd: 1.0239314410343927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055163513564061614, phi_a_st: -0.4487061944511741, dphi_b: -0.025122621791497934, dphi_k_st: 0.041448866174553796, dphi_k_sw: -0.003789161708250076, dphi_a_st: 0.08656074580903414, bias: -0.4962586387037369}
      inter_leg: {phi_t_st: 0.026555000817067843, phi_il: 0.04909937234773052, phi_k_st: 0.03646718822060432, phi_k_sw: -0.1505857296843604, phi_a_st: 0.14531765129655666, dphi_il: -0.2597718430055152, bias: 0.5375160634043484}
      stance_knee: {phi_k_st: -0.10171077439225441, dphi_k_st: 0.23100260112979112, bias: 0.07364536614831646}
      swing_knee: {phi_k_sw: 0.14790352627694298, dphi_k_sw: 0.05185840743784804, bias: -0.16223255370345915}
      stance_ankle: {phi_b: -0.05860023574943077, phi_k_st: -0.012056233137278083, phi_a_st: 0.14045680925758902, phi_a_sw: 0.15872806811589169, dphi_t_st: -0.021019230351765457, dphi_il: 0.014007494450674618, dphi_k_st: -0.05047206044581914, dphi_a_st: -0.011196770138104693, dphi_a_sw: 0.03525286273084573, bias: -0.5710754604592823}
      swing_ankle: {phi_a_sw: 0.049458568770254854, dphi_a_sw: -0.1285113442875645, bias: 0.08651681005889322}
      hip_adduction: {phi_a_st: 0.19314368365987633, dphi_a_st: -0.07787683183689281, phi_roll: 0.056023875665952495, phi_yaw: -0.1135412179368335, phi_add: 0.14919799801371136, dphi_roll: 0.22017527875188658, dphi_yaw: 0.058532089100540925, dphi_add: -0.15298716480748242, bias: 0.1610309399844278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8760753584988176, inter_leg: 0.9646176127542094, stance_knee: 0.9970397883815941, swing_knee: 0.8127300855698559, stance_ankle: 1.0942492569047926, swing_ankle: 1.0292778326451126, hip_adduction: 0.8227015459577576}
    pd_gains:
      upper_body: {kp: 36.92863786881003, kd: 1.1108751809680124}
      inter_leg: {kp: 28.091620754738344, kd: 0.2531092518516252}
      stance_knee: {kp: 39.58826604606975, kd: 1.3046854936629964}
      swing_knee: {kp: 2.757791456409281, kd: 0.07013994926058999}
      stance_ankle: {kp: 34.48906607137507, kd: 0.3897527403793213}
      swing_ankle: {kp: 6.848351877988721, kd: 0.3530237573118102}
      hip_adduction: {kp: 15.408994613944488, kd: 1.0410774389329063}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0566701807526886, phi_a_st: -0.3988358426425847, dphi_b: -0.016735172369549117, dphi_k_st: 0.12282127417681517, dphi_k_sw: 0.006159006876848025, dphi_a_st: 0.08988060565547093, bias: -0.5128962114161867}
      inter_leg: {phi_t_st: 0.03726966186501766, phi_il: 0.030997736667609473, phi_k_st: 0.00790727848908671, phi_k_sw: -0.13387769539534672, phi_a_st: 0.13851574223828073, dphi_il: -0.26750925958959787, bias: 0.516984415795631}
      stance_knee: {phi_k_st: -0.071466679600856, dphi_k_st: 0.2166185051052387, bias: 0.05919034179979216}
      swing_knee: {phi_k_sw: 0.15313681788871053, dphi_k_sw: 0.03632170113124775, bias: -0.17837955744994569}
      stance_ankle: {phi_b: -0.08825696497600308, phi_k_st: -8.108950043577302e-05, phi_a_st: 0.1876406295236765, phi_a_sw: 0.15777251274181064, dphi_t_st: -0.004047231916617274, dphi_il: -0.022487062007863025, dphi_k_st: -0.05008380310356191, dphi_a_st: 0.026437522422440317, dphi_a_sw: -0.0035502915636396954, bias: -0.5759835565534142}
      swing_ankle: {phi_a_sw: 0.0478591910228742, dphi_a_sw: -0.1345919451031396, bias: 0.06610288378747217}
      hip_adduction: {phi_a_st: 0.1679409936130585, dphi_a_st: -0.04451254518347586, phi_roll: 0.06197399104333978, phi_yaw: -0.09146248870396903, phi_add: 0.18913908294622855, dphi_roll: 0.2279213460616744, dphi_yaw: 0.07344808054877641, dphi_add: -0.12270020504417899, bias: 0.18521227121843575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8452522927419323, inter_leg: 0.9424944937505797, stance_knee: 0.974009471455209, swing_knee: 0.8287264518758802, stance_ankle: 1.0969532555464316, swing_ankle: 1.0184695551714764, hip_adduction: 0.8540905513039702}
    pd_gains:
      upper_body: {kp: 36.89409857776416, kd: 1.142576010831027}
      inter_leg: {kp: 28.098858945182705, kd: 0.2963840990033635}
      stance_knee: {kp: 39.52337391700018, kd: 1.3028107102717414}
      swing_knee: {kp: 2.7580615023924953, kd: 0.08071533099560788}
      stance_ankle: {kp: 34.508349746763415, kd: 0.3745993257487874}
      swing_ankle: {kp: 6.838269953457927, kd: 0.3588575144853313}
      hip_adduction: {kp: 15.412438295996104, kd: 1.0595340528251391}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05209964389025515, phi_a_st: -0.42269520425047985, dphi_b: -0.04250190001370278, dphi_k_st: 0.13952107196271885, dphi_k_sw: 0.00683172964576527, dphi_a_st: 0.07631044355368277, bias: -0.5037921881526893}
      inter_leg: {phi_t_st: 0.03259328678886525, phi_il: 0.042442846738374375, phi_k_st: 0.03183245519159477, phi_k_sw: -0.15378555024564378, phi_a_st: 0.1530882693211886, dphi_il: -0.2488051014818362, bias: 0.5364873089356206}
      stance_knee: {phi_k_st: -0.07120364177293342, dphi_k_st: 0.23269680952819455, bias: 0.07146620493432417}
      swing_knee: {phi_k_sw: 0.17741013256237906, dphi_k_sw: 0.04076355737438643, bias: -0.1893073672067649}
      stance_ankle: {phi_b: -0.11866308095090265, phi_k_st: -0.011687742029260996, phi_a_st: 0.19636705664129378, phi_a_sw: 0.14024013739665175, dphi_t_st: 0.008441827639192753, dphi_il: -0.025763284896855886, dphi_k_st: -0.11505304698726661, dphi_a_st: -0.01850867993329094, dphi_a_sw: 0.016478189486491664, bias: -0.5555325896384673}
      swing_ankle: {phi_a_sw: 0.03162309259270173, dphi_a_sw: -0.12894989466262574, bias: 0.062208105286609125}
      hip_adduction: {phi_a_st: 0.13604167753077226, dphi_a_st: -0.07497195219559061, phi_roll: 0.0735821821795111, phi_yaw: -0.10971083767195763, phi_add: 0.18073210925865338, dphi_roll: 0.20608671227417757, dphi_yaw: 0.06514256664513075, dphi_add: -0.14849244525053013, bias: 0.19824841931377218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8753705110210884, inter_leg: 0.9626767703418755, stance_knee: 0.99124036884088, swing_knee: 0.8284076976996354, stance_ankle: 1.0970822787365249, swing_ankle: 1.027907606448788, hip_adduction: 0.822804444677185}
    pd_gains:
      upper_body: {kp: 36.924770556912115, kd: 1.0286706621899417}
      inter_leg: {kp: 28.09064644599169, kd: 0.2970824507389048}
      stance_knee: {kp: 39.520057451197694, kd: 1.3037599273698801}
      swing_knee: {kp: 2.8004178516339384, kd: 0.07100921852429018}
      stance_ankle: {kp: 34.491977498573966, kd: 0.38850823901433207}
      swing_ankle: {kp: 6.833414197626054, kd: 0.3602208592534132}
      hip_adduction: {kp: 15.432477997812448, kd: 1.05242523698806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.051141474942166615, phi_a_st: -0.41547780068774065, dphi_b: -0.011784151691930252, dphi_k_st: 0.12848921847589684, dphi_k_sw: 0.0035467816487143485, dphi_a_st: 0.09021722066943602, bias: -0.49616134114337346}
      inter_leg: {phi_t_st: 0.03499435378466984, phi_il: 0.06802673861612396, phi_k_st: 0.031477685320390164, phi_k_sw: -0.13542142264190823, phi_a_st: 0.15607931432522829, dphi_il: -0.22915492265865176, bias: 0.5324111513507577}
      stance_knee: {phi_k_st: -0.08151502703223355, dphi_k_st: 0.23330552269778987, bias: 0.05633818836949476}
      swing_knee: {phi_k_sw: 0.17492384102549466, dphi_k_sw: 0.06134973747121741, bias: -0.1764780121432949}
      stance_ankle: {phi_b: -0.06296736657893919, phi_k_st: -0.00862431911521443, phi_a_st: 0.16007793208807183, phi_a_sw: 0.16060612894029125, dphi_t_st: -0.004158921807325329, dphi_il: -0.019991346294977758, dphi_k_st: -0.10414105429846697, dphi_a_st: 0.011772932612156657, dphi_a_sw: 0.02383146370075027, bias: -0.5585412804528173}
      swing_ankle: {phi_a_sw: 0.028525986674217643, dphi_a_sw: -0.11324618036370358, bias: 0.07236566668896582}
      hip_adduction: {phi_a_st: 0.12597713835959595, dphi_a_st: -0.05062734126423487, phi_roll: 0.06027773634987635, phi_yaw: -0.10920138207865329, phi_add: 0.16714360142267928, dphi_roll: 0.23727104313045694, dphi_yaw: 0.07309406938263889, dphi_add: -0.11883058933684595, bias: 0.16389198587172427}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.874172929636563, inter_leg: 0.9339263868390401, stance_knee: 0.9907055389727029, swing_knee: 0.8022406833024762, stance_ankle: 1.0785967156088971, swing_ankle: 1.0251977468405957, hip_adduction: 0.8908309566268984}
    pd_gains:
      upper_body: {kp: 36.91588701677301, kd: 1.13817359460925}
      inter_leg: {kp: 28.09336596501998, kd: 0.26951758818064103}
      stance_knee: {kp: 39.53126199150618, kd: 1.294985607954969}
      swing_knee: {kp: 2.762614886119213, kd: 0.06996929698531476}
      stance_ankle: {kp: 34.49652197906749, kd: 0.39870243689491575}
      swing_ankle: {kp: 6.8715708593775355, kd: 0.36231064675355806}
      hip_adduction: {kp: 15.398844315720616, kd: 1.0404792634620483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06137142837094925, phi_a_st: -0.4076128038952925, dphi_b: -0.03357815110650606, dphi_k_st: 0.05507872285683009, dphi_k_sw: -0.003847616987681675, dphi_a_st: 0.10118899828846721, bias: -0.5103333032812644}
      inter_leg: {phi_t_st: 0.015336385177050252, phi_il: 0.08023696302919395, phi_k_st: 0.024433698089393184, phi_k_sw: -0.14683536542229228, phi_a_st: 0.1390252813344399, dphi_il: -0.259863467737521, bias: 0.5219280750285643}
      stance_knee: {phi_k_st: -0.10288336086016277, dphi_k_st: 0.25281997141841656, bias: 0.07615110627397366}
      swing_knee: {phi_k_sw: 0.1758943835413195, dphi_k_sw: 0.023556181770117327, bias: -0.1653461103394126}
      stance_ankle: {phi_b: -0.05421790384165209, phi_k_st: -0.009702571344899267, phi_a_st: 0.18755102917618877, phi_a_sw: 0.1504065057355044, dphi_t_st: -0.0023232163792540335, dphi_il: -0.018055964037502373, dphi_k_st: -0.11663451248317257, dphi_a_st: -0.00972954371647595, dphi_a_sw: 0.02060789770379494, bias: -0.5669369994300153}
      swing_ankle: {phi_a_sw: 0.08774975502612578, dphi_a_sw: -0.12192748882443895, bias: 0.08856899887812289}
      hip_adduction: {phi_a_st: 0.12090813244898119, dphi_a_st: -0.04399017440786614, phi_roll: 0.043105447601475916, phi_yaw: -0.11130837859760623, phi_add: 0.1468334002239906, dphi_roll: 0.2253545460400809, dphi_yaw: 0.08322664568021837, dphi_add: -0.15680034882567326, bias: 0.14284710921728191}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8307774335175976, inter_leg: 0.9630331027759184, stance_knee: 0.9659606222841968, swing_knee: 0.8295594572741994, stance_ankle: 1.0702083734626746, swing_ankle: 1.0053393135267878, hip_adduction: 0.9228871577202353}
    pd_gains:
      upper_body: {kp: 36.89998892068357, kd: 1.1416679478061802}
      inter_leg: {kp: 28.104149704729615, kd: 0.25781281648801285}
      stance_knee: {kp: 39.56672430602881, kd: 1.282244135105947}
      swing_knee: {kp: 2.774184307924245, kd: 0.07744656234140362}
      stance_ankle: {kp: 34.46037678254529, kd: 0.40069745205165086}
      swing_ankle: {kp: 6.858170418716744, kd: 0.37438216023130416}
      hip_adduction: {kp: 15.40564015531581, kd: 1.0281954129622861}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05267514982328303, phi_a_st: -0.42979548674958584, dphi_b: -0.06848673923641944, dphi_k_st: 0.0700465553717507, dphi_k_sw: 0.004818993103999151, dphi_a_st: 0.0658053586166771, bias: -0.5160620974762247}
      inter_leg: {phi_t_st: 0.03194909465058684, phi_il: 0.051876378553869854, phi_k_st: 0.022289008359724027, phi_k_sw: -0.14474381254718638, phi_a_st: 0.10924622813858782, dphi_il: -0.2595688745266526, bias: 0.537797654876776}
      stance_knee: {phi_k_st: -0.07408777791524408, dphi_k_st: 0.23361339688891483, bias: 0.07569533929379474}
      swing_knee: {phi_k_sw: 0.15949561069685214, dphi_k_sw: 0.056000016406112504, bias: -0.18506201736594305}
      stance_ankle: {phi_b: -0.05383889155317394, phi_k_st: -0.030706344063768952, phi_a_st: 0.17040890733005642, phi_a_sw: 0.12264634690885674, dphi_t_st: -0.006537568603108242, dphi_il: 0.018961638136383137, dphi_k_st: -0.15297100966585425, dphi_a_st: 0.014794420592377237, dphi_a_sw: 0.0341250002318091, bias: -0.5645875127313157}
      swing_ankle: {phi_a_sw: 0.02294220465605546, dphi_a_sw: -0.14741326192549495, bias: 0.08855539107939814}
      hip_adduction: {phi_a_st: 0.17664030467452707, dphi_a_st: -0.07462464824372124, phi_roll: 0.05547573463374917, phi_yaw: -0.09955753663713382, phi_add: 0.18105197457842645, dphi_roll: 0.23298110248575585, dphi_yaw: 0.05711932512564905, dphi_add: -0.11658466839647465, bias: 0.18050222475491096}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8790986907265986, inter_leg: 0.9802867620341343, stance_knee: 0.994490953359551, swing_knee: 0.814833006535628, stance_ankle: 1.0886705990457812, swing_ankle: 1.0211686910601352, hip_adduction: 0.8121533000819467}
    pd_gains:
      upper_body: {kp: 36.930343372337575, kd: 1.058646877514125}
      inter_leg: {kp: 28.110598631066246, kd: 0.3106077498517483}
      stance_knee: {kp: 39.590710578210135, kd: 1.2935570903187192}
      swing_knee: {kp: 2.7982341719143977, kd: 0.07292238530041642}
      stance_ankle: {kp: 34.47653467413386, kd: 0.4186489784565031}
      swing_ankle: {kp: 6.84902660072406, kd: 0.3662389777331124}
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
      upper_body: {phi_b: 0.054871294048989855, phi_a_st: -0.4206234151236424, dphi_b: -0.027464871148920992, dphi_k_st: 0.1247336821768154, dphi_k_sw: -0.010415197159650573, dphi_a_st: 0.09464118712477661, bias: -0.5123017429281793}
      inter_leg: {phi_t_st: 0.022253621956420364, phi_il: 0.06539831676605526, phi_k_st: 0.03942189854664716, phi_k_sw: -0.14912758136328202, phi_a_st: 0.15315173936454463, dphi_il: -0.27560956102975387, bias: 0.5145112788098455}
      stance_knee: {phi_k_st: -0.09353759046296536, dphi_k_st: 0.21821920708779466, bias: 0.08744188198183395}
      swing_knee: {phi_k_sw: 0.14309561685480923, dphi_k_sw: 0.036133349353127994, bias: -0.19047118225918575}
      stance_ankle: {phi_b: -0.0610156782788642, phi_k_st: 0.007027322901072416, phi_a_st: 0.13536118668080285, phi_a_sw: 0.11527491545604918, dphi_t_st: 0.0062211353857303765, dphi_il: -0.0002678073218966301, dphi_k_st: -0.05530600397214798, dphi_a_st: 0.010962718344702103, dphi_a_sw: 0.008466791776243234, bias: -0.573838366728029}
      swing_ankle: {phi_a_sw: 0.02814460598426758, dphi_a_sw: -0.12486877848774237, bias: 0.09971985623243636}
      hip_adduction: {phi_a_st: 0.18076294226017003, dphi_a_st: -0.05979326020574045, phi_roll: 0.06588405676506467, phi_yaw: -0.10937151731069918, phi_add: 0.16030307311375191, dphi_roll: 0.23102262957756445, dphi_yaw: 0.0578699534639112, dphi_add: -0.12040859794096681, bias: 0.21329859351749775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8512972580394537, inter_leg: 0.9772922723590504, stance_knee: 0.9968529534039378, swing_knee: 0.8189004712433324, stance_ankle: 1.085209730859226, swing_ankle: 1.0220713558955559, hip_adduction: 0.8337062718107098}
    pd_gains:
      upper_body: {kp: 36.93648417247926, kd: 1.0703576646123352}
      inter_leg: {kp: 28.121530579160773, kd: 0.2975407868118515}
      stance_knee: {kp: 39.57290856095026, kd: 1.3051588012663868}
      swing_knee: {kp: 2.7754690932526622, kd: 0.07713546249864822}
      stance_ankle: {kp: 34.4828747187007, kd: 0.3911421734621295}
      swing_ankle: {kp: 6.875029274094409, kd: 0.37526033048700397}
      hip_adduction: {kp: 15.410614611301398, kd: 1.044736110198022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05914969095833914, phi_a_st: -0.42517218139398166, dphi_b: -0.024771667684623435, dphi_k_st: 0.07882019792549369, dphi_k_sw: -0.006973762733491058, dphi_a_st: 0.09425686311613886, bias: -0.5140189593932801}
      inter_leg: {phi_t_st: 0.04149497961522626, phi_il: 0.06361316652049749, phi_k_st: 0.04525651265614677, phi_k_sw: -0.13892682810174295, phi_a_st: 0.14640126277369953, dphi_il: -0.28007999332118033, bias: 0.5142303642143116}
      stance_knee: {phi_k_st: -0.09159511110725131, dphi_k_st: 0.21158918837959506, bias: 0.08936065301429458}
      swing_knee: {phi_k_sw: 0.14510494726838374, dphi_k_sw: 0.030614554957567652, bias: -0.14486184209032676}
      stance_ankle: {phi_b: -0.07328952692425551, phi_k_st: -0.03242339936045174, phi_a_st: 0.13268079529091334, phi_a_sw: 0.11837755099616899, dphi_t_st: -0.024116300249677043, dphi_il: -0.0011906969266824198, dphi_k_st: -0.06530399824345048, dphi_a_st: 0.01962490842274962, dphi_a_sw: 0.008754442336456718, bias: -0.5707777965468084}
      swing_ankle: {phi_a_sw: 0.04341528360056961, dphi_a_sw: -0.12521545841947, bias: 0.08512995714967313}
      hip_adduction: {phi_a_st: 0.18994905032451853, dphi_a_st: -0.07903855639483356, phi_roll: 0.0374028882741848, phi_yaw: -0.10333609471724108, phi_add: 0.16520702373762297, dphi_roll: 0.2321255508480797, dphi_yaw: 0.06272234569893424, dphi_add: -0.136483781630217, bias: 0.2199432766350798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8796384220387388, inter_leg: 0.9655296292599274, stance_knee: 0.9783787976302466, swing_knee: 0.8179453018112086, stance_ankle: 1.0922819582775225, swing_ankle: 1.032499980768831, hip_adduction: 0.8144080856416686}
    pd_gains:
      upper_body: {kp: 36.927413197665196, kd: 1.1168917249335317}
      inter_leg: {kp: 28.095765181092546, kd: 0.31728988125719426}
      stance_knee: {kp: 39.59430917339009, kd: 1.3004923805522932}
      swing_knee: {kp: 2.802485387231087, kd: 0.0727667061576566}
      stance_ankle: {kp: 34.48993725811719, kd: 0.409797456530488}
      swing_ankle: {kp: 6.851436977017085, kd: 0.3551314222655201}
      hip_adduction: {kp: 15.429353576247646, kd: 1.061076648312747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05134973726590857, phi_a_st: -0.4024190317723631, dphi_b: -0.01448555776813787, dphi_k_st: 0.12725276741307445, dphi_k_sw: -0.0035271605966553455, dphi_a_st: 0.08731938027736788, bias: -0.5026397540612857}
      inter_leg: {phi_t_st: 0.029879311159476823, phi_il: 0.06231269157683205, phi_k_st: 0.00887129986780944, phi_k_sw: -0.13682973127012824, phi_a_st: 0.12948993200255393, dphi_il: -0.22214804087740123, bias: 0.5375069239704807}
      stance_knee: {phi_k_st: -0.07637517664914947, dphi_k_st: 0.21624532642511937, bias: 0.057076931326427306}
      swing_knee: {phi_k_sw: 0.14270308286641623, dphi_k_sw: 0.0630888690919924, bias: -0.18609769547855265}
      stance_ankle: {phi_b: -0.063641051762967, phi_k_st: -0.00738818505182993, phi_a_st: 0.14272475288341213, phi_a_sw: 0.15775244705583333, dphi_t_st: 0.008711495387251817, dphi_il: -0.026164346875586046, dphi_k_st: -0.056117489722313695, dphi_a_st: 0.001980587932911545, dphi_a_sw: 0.00022605775082587196, bias: -0.5742020717558948}
      swing_ankle: {phi_a_sw: 0.024222270551355077, dphi_a_sw: -0.13410635234731763, bias: 0.07012701916462948}
      hip_adduction: {phi_a_st: 0.16688833007935885, dphi_a_st: -0.059288032763519086, phi_roll: 0.05536557633195303, phi_yaw: -0.11100703819665425, phi_add: 0.1665557436870448, dphi_roll: 0.2113114077319102, dphi_yaw: 0.07403527571244742, dphi_add: -0.12728267770347967, bias: 0.1580379908398952}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8744451771985854, inter_leg: 0.9637384616859922, stance_knee: 0.9890143465130967, swing_knee: 0.8115565260117442, stance_ankle: 1.0902815746378092, swing_ankle: 1.0235727906090553, hip_adduction: 0.8212753647312775}
    pd_gains:
      upper_body: {kp: 36.92959554106043, kd: 1.1097014917068175}
      inter_leg: {kp: 28.098361585662115, kd: 0.30522664266871463}
      stance_knee: {kp: 39.58884311688957, kd: 1.3109522030773682}
      swing_knee: {kp: 2.8118437741105113, kd: 0.06664034940548373}
      stance_ankle: {kp: 34.48993685770683, kd: 0.40524753556089654}
      swing_ankle: {kp: 6.849725576014715, kd: 0.35620435331326206}
      hip_adduction: {kp: 15.420291783245016, kd: 1.0611149595449332}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.042652419617291853, phi_a_st: -0.3939248376695252, dphi_b: -0.015273978380744619, dphi_k_st: 0.13196448930552718, dphi_k_sw: -0.0019619955044639214, dphi_a_st: 0.08358024730095147, bias: -0.49584878931561366}
      inter_leg: {phi_t_st: 0.020423744254030735, phi_il: 0.06715101094879354, phi_k_st: 0.006456722013256441, phi_k_sw: -0.1446313498853779, phi_a_st: 0.14156413413360494, dphi_il: -0.21833037004173125, bias: 0.5413391043284407}
      stance_knee: {phi_k_st: -0.07474927810228765, dphi_k_st: 0.21217241663529204, bias: 0.0491671935249908}
      swing_knee: {phi_k_sw: 0.1427365538424626, dphi_k_sw: 0.053599557477890906, bias: -0.19767938095412943}
      stance_ankle: {phi_b: -0.06974824466279529, phi_k_st: -0.0021212415262879367, phi_a_st: 0.13674558473271103, phi_a_sw: 0.15542874221983416, dphi_t_st: 0.008634544361763289, dphi_il: -0.02753019940298534, dphi_k_st: -0.04163693666819806, dphi_a_st: 0.004708205799060434, dphi_a_sw: 0.0035312812347606582, bias: -0.5724231183867011}
      swing_ankle: {phi_a_sw: 0.025716554022728304, dphi_a_sw: -0.1356407561524373, bias: 0.061691008027653156}
      hip_adduction: {phi_a_st: 0.17430197847569703, dphi_a_st: -0.06627494496116106, phi_roll: 0.07132886429394056, phi_yaw: -0.1068694750057136, phi_add: 0.17246238870336547, dphi_roll: 0.21449561521761823, dphi_yaw: 0.07499552011265646, dphi_add: -0.11471341329500005, bias: 0.1601067157212912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.875779429969868, inter_leg: 0.967352375343207, stance_knee: 1.0046905745557355, swing_knee: 0.8144637606656264, stance_ankle: 1.098507804821281, swing_ankle: 1.0015089051399857, hip_adduction: 0.880134018705592}
    pd_gains:
      upper_body: {kp: 36.904834356170795, kd: 1.1494952079618048}
      inter_leg: {kp: 28.103751455135342, kd: 0.29656541777714857}
      stance_knee: {kp: 39.526949247421875, kd: 1.2888103717249413}
      swing_knee: {kp: 2.7968599717860543, kd: 0.06873932119154806}
      stance_ankle: {kp: 34.486612569425965, kd: 0.3868556583954596}
      swing_ankle: {kp: 6.854226772863591, kd: 0.34997540132494803}
      hip_adduction: {kp: 15.416117279452296, kd: 1.032372741252548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04675113288453275, phi_a_st: -0.4513868906075635, dphi_b: -0.028718827010406987, dphi_k_st: 0.07484910178436223, dphi_k_sw: 0.0267672152647497, dphi_a_st: 0.08395919879345538, bias: -0.5117471305573552}
      inter_leg: {phi_t_st: 0.029890186135946416, phi_il: 0.03534458743731157, phi_k_st: 0.044493234060340885, phi_k_sw: -0.15225889779303822, phi_a_st: 0.15686290602417075, dphi_il: -0.2576142860268481, bias: 0.5274279699206814}
      stance_knee: {phi_k_st: -0.09797010351237866, dphi_k_st: 0.2351572831784424, bias: 0.0938173693772516}
      swing_knee: {phi_k_sw: 0.14726231345034776, dphi_k_sw: 0.05205253557739227, bias: -0.1396981131092428}
      stance_ankle: {phi_b: -0.057125626350414606, phi_k_st: -0.009593318672549617, phi_a_st: 0.1424303026944848, phi_a_sw: 0.10220341419238028, dphi_t_st: 0.01754088552671833, dphi_il: 0.0005655539727769188, dphi_k_st: -0.04513502185158899, dphi_a_st: -0.012184051836438912, dphi_a_sw: 0.009213664247377419, bias: -0.5629948339365934}
      swing_ankle: {phi_a_sw: 0.053916406696522624, dphi_a_sw: -0.12141457506324689, bias: 0.09062241283649403}
      hip_adduction: {phi_a_st: 0.1834158309762971, dphi_a_st: -0.06867203991682111, phi_roll: 0.06791014985495698, phi_yaw: -0.10371330331333825, phi_add: 0.21484735363802038, dphi_roll: 0.22296623517844946, dphi_yaw: 0.05591191577010576, dphi_add: -0.13678884615121314, bias: 0.18411813824714882}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8697088346435666, inter_leg: 0.98128070021881, stance_knee: 0.9930181925091358, swing_knee: 0.8170353381108206, stance_ankle: 1.0830915640514966, swing_ankle: 1.0090334832356769, hip_adduction: 0.8796649641821701}
    pd_gains:
      upper_body: {kp: 36.900547217767034, kd: 1.1333672813397633}
      inter_leg: {kp: 28.12012227489947, kd: 0.3066131304083141}
      stance_knee: {kp: 39.576707907188485, kd: 1.3120543630614596}
      swing_knee: {kp: 2.8267023467591397, kd: 0.07061210852797653}
      stance_ankle: {kp: 34.498714441702845, kd: 0.3810693958859345}
      swing_ankle: {kp: 6.864294045235023, kd: 0.3713095615293641}
      hip_adduction: {kp: 15.412976594748745, kd: 1.0220945074483558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05884727531237534, phi_a_st: -0.44528197041824663, dphi_b: -0.027005122616408053, dphi_k_st: 0.05378313158728913, dphi_k_sw: -0.015128020465283006, dphi_a_st: 0.09124927659820374, bias: -0.4929546207863487}
      inter_leg: {phi_t_st: 0.03425514885592825, phi_il: 0.058812629998987245, phi_k_st: 0.028328774072248417, phi_k_sw: -0.153918333490444, phi_a_st: 0.14903855368417385, dphi_il: -0.25637127078155925, bias: 0.5302203659527603}
      stance_knee: {phi_k_st: -0.058958834025676816, dphi_k_st: 0.2024963235402666, bias: 0.054761393820458415}
      swing_knee: {phi_k_sw: 0.14362708104188798, dphi_k_sw: 0.02213779139534781, bias: -0.1437369995687254}
      stance_ankle: {phi_b: -0.06082349948300816, phi_k_st: -0.015414366643417516, phi_a_st: 0.14755084480583175, phi_a_sw: 0.10635048970941603, dphi_t_st: -0.006528299655871889, dphi_il: 0.0023132088744725592, dphi_k_st: -0.10885299758787444, dphi_a_st: 0.01139585837486172, dphi_a_sw: 0.016359767743746454, bias: -0.5557029155788309}
      swing_ankle: {phi_a_sw: 0.03814322238891041, dphi_a_sw: -0.11762249986209256, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.19381545919644863, dphi_a_st: -0.07150009954778162, phi_roll: 0.04534553835534226, phi_yaw: -0.11518339337800058, phi_add: 0.19085468238245235, dphi_roll: 0.2264512948049472, dphi_yaw: 0.054208191354219476, dphi_add: -0.1326024651426215, bias: 0.17531776994876444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8657704859867825, inter_leg: 0.9936643997000169, stance_knee: 0.9827387896231526, swing_knee: 0.8129712370019573, stance_ankle: 1.0888465751130258, swing_ankle: 1.0150088017719006, hip_adduction: 0.880807859984019}
    pd_gains:
      upper_body: {kp: 36.92518567628218, kd: 1.0548715081009319}
      inter_leg: {kp: 28.120089467095006, kd: 0.2883775776651937}
      stance_knee: {kp: 39.53371094584178, kd: 1.301477955952897}
      swing_knee: {kp: 2.770033667095146, kd: 0.052248709663859604}
      stance_ankle: {kp: 34.48324958904859, kd: 0.3804993813061848}
      swing_ankle: {kp: 6.869590683403438, kd: 0.35279805286679766}
      hip_adduction: {kp: 15.402548112267972, kd: 1.0229835783858792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04822156121323248, phi_a_st: -0.4488330780002449, dphi_b: -0.032597633347593406, dphi_k_st: 0.14199649716897508, dphi_k_sw: 0.01583390293597342, dphi_a_st: 0.08283422610207167, bias: -0.5078110761143472}
      inter_leg: {phi_t_st: 0.01176213855796551, phi_il: 0.027161784985170266, phi_k_st: 0.028915766780189783, phi_k_sw: -0.14268769271820878, phi_a_st: 0.1371064933706884, dphi_il: -0.2537464295206911, bias: 0.5231909811897189}
      stance_knee: {phi_k_st: -0.0515410558357185, dphi_k_st: 0.22630134118142683, bias: 0.05607184149207124}
      swing_knee: {phi_k_sw: 0.14824529966709826, dphi_k_sw: 0.03030997283337307, bias: -0.149608868570008}
      stance_ankle: {phi_b: -0.07970087727821139, phi_k_st: -0.01523711967925651, phi_a_st: 0.12603561467598853, phi_a_sw: 0.1387745194143671, dphi_t_st: -0.007671104637241301, dphi_il: 0.002322334456795849, dphi_k_st: -0.1187230502995979, dphi_a_st: 0.0007972593739187291, dphi_a_sw: 0.00938645886609172, bias: -0.5882974042073936}
      swing_ankle: {phi_a_sw: 0.03298519887114093, dphi_a_sw: -0.12853596926614919, bias: 0.12316842755939955}
      hip_adduction: {phi_a_st: 0.1842702745903705, dphi_a_st: -0.08619612243091153, phi_roll: 0.054093732921576015, phi_yaw: -0.09466285509752549, phi_add: 0.16420280581411162, dphi_roll: 0.24208803507797008, dphi_yaw: 0.06563618198914245, dphi_add: -0.13167522627688322, bias: 0.22379795985662812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8418760102663057, inter_leg: 0.9838670612964556, stance_knee: 1.001075326091212, swing_knee: 0.8177888529093165, stance_ankle: 1.0938407982006628, swing_ankle: 1.0030002171558707, hip_adduction: 0.8945507937477171}
    pd_gains:
      upper_body: {kp: 36.942140776251655, kd: 1.1081708391136682}
      inter_leg: {kp: 28.12477899981028, kd: 0.2897851098299072}
      stance_knee: {kp: 39.580570004933655, kd: 1.2703486043407488}
      swing_knee: {kp: 2.8193793132695157, kd: 0.0676164356782698}
      stance_ankle: {kp: 34.4974951785857, kd: 0.35485013757161055}
      swing_ankle: {kp: 6.855472028898393, kd: 0.37567216966831374}
      hip_adduction: {kp: 15.398676491907453, kd: 1.035975423234983}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06109903323376984, phi_a_st: -0.4350183761612871, dphi_b: -0.048322906793887, dphi_k_st: 0.05212770742236154, dphi_k_sw: -0.006031701661738141, dphi_a_st: 0.0924323285613717, bias: -0.5058326495612951}
      inter_leg: {phi_t_st: 0.03372809598201533, phi_il: 0.05977136703252017, phi_k_st: 0.048945582118088464, phi_k_sw: -0.15942840117498638, phi_a_st: 0.13098582472167158, dphi_il: -0.2773734391116827, bias: 0.5275350175578467}
      stance_knee: {phi_k_st: -0.09422552993153414, dphi_k_st: 0.23661625261230362, bias: 0.05472619545713494}
      swing_knee: {phi_k_sw: 0.18781292035495742, dphi_k_sw: 0.047388656396432756, bias: -0.16877737491412842}
      stance_ankle: {phi_b: -0.0646086351616268, phi_k_st: -0.011834863908335212, phi_a_st: 0.13659968741310607, phi_a_sw: 0.14326274770805075, dphi_t_st: -0.00029969837929524727, dphi_il: -0.004196759766063124, dphi_k_st: -0.0464676403450788, dphi_a_st: -0.004666405981503369, dphi_a_sw: 0.017116557932943328, bias: -0.5983348903548037}
      swing_ankle: {phi_a_sw: 0.059120989844164376, dphi_a_sw: -0.1348531687074336, bias: 0.06821285384430513}
      hip_adduction: {phi_a_st: 0.18626176850177392, dphi_a_st: -0.07513450744913609, phi_roll: 0.057320444767088086, phi_yaw: -0.1031058627329214, phi_add: 0.1848341127117726, dphi_roll: 0.22395897140208507, dphi_yaw: 0.048039643094325346, dphi_add: -0.12295973196466853, bias: 0.1709214275429592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8622597730934786, inter_leg: 0.9710408728836744, stance_knee: 0.9889774883554494, swing_knee: 0.8151845908395409, stance_ankle: 1.0839409902882389, swing_ankle: 1.021904416993601, hip_adduction: 0.8800780493448329}
    pd_gains:
      upper_body: {kp: 36.92198188517218, kd: 1.117594717349351}
      inter_leg: {kp: 28.11962888790208, kd: 0.2736365405937209}
      stance_knee: {kp: 39.57475257788166, kd: 1.2942872003048673}
      swing_knee: {kp: 2.7985948540491994, kd: 0.06965610493626263}
      stance_ankle: {kp: 34.45633195726354, kd: 0.3595807945144248}
      swing_ankle: {kp: 6.877294924442453, kd: 0.35814224378537973}
      hip_adduction: {kp: 15.43414918310121, kd: 1.039045976157515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05471333181811289, phi_a_st: -0.46466263501742666, dphi_b: -0.03487479071111717, dphi_k_st: 0.1412562282809576, dphi_k_sw: -0.006332685172561926, dphi_a_st: 0.06875105484709634, bias: -0.5213687119442116}
      inter_leg: {phi_t_st: 0.014735844983460256, phi_il: 0.07740750115193713, phi_k_st: 0.0095004536229285, phi_k_sw: -0.1505857296843604, phi_a_st: 0.13139848708205135, dphi_il: -0.22671816081060142, bias: 0.5322785842323867}
      stance_knee: {phi_k_st: -0.067065872332617, dphi_k_st: 0.17179361921647276, bias: 0.07265702974254908}
      swing_knee: {phi_k_sw: 0.14790352627694298, dphi_k_sw: 0.04535561980219699, bias: -0.15471833135893687}
      stance_ankle: {phi_b: -0.05860023574943077, phi_k_st: -0.013054567892941292, phi_a_st: 0.154452534609708, phi_a_sw: 0.15872806811589169, dphi_t_st: -0.004293732226351266, dphi_il: 0.014007494450674618, dphi_k_st: -0.13070624104295264, dphi_a_st: 0.003177106351276394, dphi_a_sw: 0.004058367910694891, bias: -0.5710754604592823}
      swing_ankle: {phi_a_sw: 0.030119122037318966, dphi_a_sw: -0.12384972250149717, bias: 0.09775663840937258}
      hip_adduction: {phi_a_st: 0.15207269335105417, dphi_a_st: -0.07962578391626247, phi_roll: 0.06357308387773473, phi_yaw: -0.1135412179368335, phi_add: 0.14919799801371136, dphi_roll: 0.22054659755974687, dphi_yaw: 0.05256197018576578, dphi_add: -0.13224252528855457, bias: 0.2208871296127015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8549923496480194, inter_leg: 0.9615952740026853, stance_knee: 1.0021932878718247, swing_knee: 0.8252598249910585, stance_ankle: 1.0826873838704052, swing_ankle: 1.0174664098645478, hip_adduction: 0.8935240641895239}
    pd_gains:
      upper_body: {kp: 36.900893317247, kd: 1.1467918758598972}
      inter_leg: {kp: 28.120982988998485, kd: 0.28724413473880134}
      stance_knee: {kp: 39.56761149872507, kd: 1.3067389479113523}
      swing_knee: {kp: 2.7977914626382234, kd: 0.07777391346046975}
      stance_ankle: {kp: 34.457538394041954, kd: 0.3826338606553191}
      swing_ankle: {kp: 6.819612009326681, kd: 0.36921689289765824}
      hip_adduction: {kp: 15.41955087040317, kd: 1.0376743388521734}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.050099792029009625, phi_a_st: -0.43138171989670915, dphi_b: -0.021934176255243645, dphi_k_st: 0.07790402027975436, dphi_k_sw: -0.011794743460285334, dphi_a_st: 0.06619864822054804, bias: -0.5009498899220829}
      inter_leg: {phi_t_st: 0.0389163799135342, phi_il: 0.06370915734797485, phi_k_st: 0.04345612244524298, phi_k_sw: -0.1774133771428959, phi_a_st: 0.12952493544608143, dphi_il: -0.26830331348731734, bias: 0.5040372996485594}
      stance_knee: {phi_k_st: -0.0911588150007219, dphi_k_st: 0.22022499748991153, bias: 0.07306559441683208}
      swing_knee: {phi_k_sw: 0.14094580929688408, dphi_k_sw: 0.026316800666318772, bias: -0.17674978831367744}
      stance_ankle: {phi_b: -0.1081624645745117, phi_k_st: -0.021879836924534223, phi_a_st: 0.15390761966415575, phi_a_sw: 0.16000445450680098, dphi_t_st: 0.026819361605362215, dphi_il: -0.0003135431589310735, dphi_k_st: -0.0600394645494573, dphi_a_st: 0.015062984579295769, dphi_a_sw: 0.015819377556773633, bias: -0.5726035654893491}
      swing_ankle: {phi_a_sw: 0.04180057143329133, dphi_a_sw: -0.13668693479808278, bias: 0.07319040412548874}
      hip_adduction: {phi_a_st: 0.17493385789460222, dphi_a_st: -0.07226910628464758, phi_roll: 0.04657903567428463, phi_yaw: -0.10797250982961834, phi_add: 0.16145912064396153, dphi_roll: 0.2324830372597358, dphi_yaw: 0.05512117521166039, dphi_add: -0.1558457142289924, bias: 0.2209129160676686}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833228877183464, inter_leg: 0.9475560990098196, stance_knee: 0.9761279987571169, swing_knee: 0.8205562016938062, stance_ankle: 1.0851186782489999, swing_ankle: 1.0092541005438571, hip_adduction: 0.8518721457444618}
    pd_gains:
      upper_body: {kp: 36.91827157684871, kd: 1.14636150401214}
      inter_leg: {kp: 28.101556118997937, kd: 0.29697253190514666}
      stance_knee: {kp: 39.56149927014749, kd: 1.3031844517824303}
      swing_knee: {kp: 2.8002576282684326, kd: 0.07786415518045914}
      stance_ankle: {kp: 34.48558571879301, kd: 0.3836227894432101}
      swing_ankle: {kp: 6.832692048990257, kd: 0.37972848117210745}
      hip_adduction: {kp: 15.388487991061607, kd: 1.0492030429839043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.060477264929559196, phi_a_st: -0.44680848832060627, dphi_b: -0.02276866002837464, dphi_k_st: 0.13004198247716478, dphi_k_sw: 0.006103399030305094, dphi_a_st: 0.08549352707681494, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.0424216813451004, phi_k_st: 0.020699575875537217, phi_k_sw: -0.15251509331924465, phi_a_st: 0.13693767648115376, dphi_il: -0.26551912433906366, bias: 0.5464952458840706}
      stance_knee: {phi_k_st: -0.0694803050433877, dphi_k_st: 0.2288130662719855, bias: 0.07395764246795442}
      swing_knee: {phi_k_sw: 0.16387206932822582, dphi_k_sw: 0.0386149515422779, bias: -0.1796612274984011}
      stance_ankle: {phi_b: -0.11350092121446448, phi_k_st: -0.0046516318079903125, phi_a_st: 0.19886643080188365, phi_a_sw: 0.10994608244049577, dphi_t_st: 0.015396279985935558, dphi_il: -0.01077390164524239, dphi_k_st: -0.14517326006864906, dphi_a_st: 0.011605192337994577, dphi_a_sw: 0.01991543994552513, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.019924620678972854, dphi_a_sw: -0.12794547278340843, bias: 0.08360984640861582}
      hip_adduction: {phi_a_st: 0.14011180119883396, dphi_a_st: -0.08611394749625377, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.18640722153471256, dphi_roll: 0.24085366885643558, dphi_yaw: 0.03964941538139558, dphi_add: -0.14531246981933366, bias: 0.20075395295816514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8289307110747216, inter_leg: 0.9583491159892318, stance_knee: 0.9761279987571169, swing_knee: 0.8220781330898377, stance_ankle: 1.0955405217423257, swing_ankle: 1.067907828655565, hip_adduction: 0.8884539164440655}
    pd_gains:
      upper_body: {kp: 36.91827157684871, kd: 1.1111631569003173}
      inter_leg: {kp: 28.096497411649782, kd: 0.29312096612605043}
      stance_knee: {kp: 39.56149927014749, kd: 1.2650746104406227}
      swing_knee: {kp: 2.81848338376092, kd: 0.06142982280385006}
      stance_ankle: {kp: 34.48558571879301, kd: 0.3707026468122193}
      swing_ankle: {kp: 6.849896188435157, kd: 0.3558841091161923}
      hip_adduction: {kp: 15.413655856095563, kd: 1.0492030429839043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044845728679061225, phi_a_st: -0.42415260067181804, dphi_b: -0.03929255583612558, dphi_k_st: 0.13646704371768684, dphi_k_sw: 0.006103399030305094, dphi_a_st: 0.07878617324499082, bias: -0.517133468693507}
      inter_leg: {phi_t_st: 0.027730139853903667, phi_il: 0.05925516738551552, phi_k_st: 0.032553566529542055, phi_k_sw: -0.15251509331924465, phi_a_st: 0.14161920697131167, dphi_il: -0.2541446505182007, bias: 0.5224650948761235}
      stance_knee: {phi_k_st: -0.09678294036544753, dphi_k_st: 0.22573591492700584, bias: 0.07927708274845009}
      swing_knee: {phi_k_sw: 0.14380364733754653, dphi_k_sw: 0.0386149515422779, bias: -0.1796612274984011}
      stance_ankle: {phi_b: -0.11350092121446448, phi_k_st: -0.007789335607482307, phi_a_st: 0.19886643080188365, phi_a_sw: 0.14115466054559067, dphi_t_st: 0.015396279985935558, dphi_il: 0.007437417861548585, dphi_k_st: -0.05695716778266336, dphi_a_st: 0.006347876320684371, dphi_a_sw: 0.01991543994552513, bias: -0.5830916951168683}
      swing_ankle: {phi_a_sw: 0.0195167949655667, dphi_a_sw: -0.12794547278340843, bias: 0.09701286081335747}
      hip_adduction: {phi_a_st: 0.13665522803288332, dphi_a_st: -0.07235622838708616, phi_roll: 0.05051528421274618, phi_yaw: -0.10896062741545465, phi_add: 0.20672379499308527, dphi_roll: 0.23437239548773697, dphi_yaw: 0.055669063885858586, dphi_add: -0.16270444061029624, bias: 0.17039055290231717}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8392576324492813, inter_leg: 0.9443328978625765, stance_knee: 0.9828387737402551, swing_knee: 0.8243094244794246, stance_ankle: 1.079834415353815, swing_ankle: 1.0138205972459486, hip_adduction: 0.9090342509705828}
    pd_gains:
      upper_body: {kp: 36.93499288280968, kd: 1.1121525868545643}
      inter_leg: {kp: 28.122471363085943, kd: 0.2951440167310366}
      stance_knee: {kp: 39.52916745233359, kd: 1.3185896347752482}
      swing_knee: {kp: 2.771788901031904, kd: 0.06989412879505305}
      stance_ankle: {kp: 34.496089465759056, kd: 0.3609494190142444}
      swing_ankle: {kp: 6.865241678068193, kd: 0.3552123554376628}
      hip_adduction: {kp: 15.40849015136984, kd: 1.04206139413026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05723926443861824, phi_a_st: -0.4130181539864786, dphi_b: -0.04512668467490957, dphi_k_st: 0.12297818628607907, dphi_k_sw: -0.020613883123044463, dphi_a_st: 0.0841561538540932, bias: -0.5065695600013073}
      inter_leg: {phi_t_st: 0.039973348819229516, phi_il: 0.05347687218349588, phi_k_st: 0.043945584395187746, phi_k_sw: -0.14991980443232147, phi_a_st: 0.1348230584873333, dphi_il: -0.2633835082962706, bias: 0.534356134208802}
      stance_knee: {phi_k_st: -0.0652711716924351, dphi_k_st: 0.23490645446479638, bias: 0.045103199388756274}
      swing_knee: {phi_k_sw: 0.17277654844417473, dphi_k_sw: 0.03674128235171224, bias: -0.1853274189376835}
      stance_ankle: {phi_b: -0.0788637763505342, phi_k_st: -0.01515339887007737, phi_a_st: 0.14237804422963657, phi_a_sw: 0.13799445059140036, dphi_t_st: 0.008728674475028324, dphi_il: 0.004520524235953139, dphi_k_st: -0.11014571115674242, dphi_a_st: -0.015841930539820727, dphi_a_sw: 0.020257872677722347, bias: -0.5625674248812139}
      swing_ankle: {phi_a_sw: 0.033255987194231944, dphi_a_sw: -0.11324407220528074, bias: 0.05985009762557526}
      hip_adduction: {phi_a_st: 0.13091135594984754, dphi_a_st: -0.042026055452616826, phi_roll: 0.06326929447611433, phi_yaw: -0.11018422810903968, phi_add: 0.17819024272874945, dphi_roll: 0.23334417700786617, dphi_yaw: 0.05239262026225561, dphi_add: -0.1311522422817787, bias: 0.1686492250622327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8690659002872508, inter_leg: 0.9694746878994281, stance_knee: 0.9899876041791674, swing_knee: 0.8208971724937882, stance_ankle: 1.107183651992998, swing_ankle: 1.0182861860852688, hip_adduction: 0.8762013152558108}
    pd_gains:
      upper_body: {kp: 36.90526272048651, kd: 1.1206027851015474}
      inter_leg: {kp: 28.097149775206027, kd: 0.2827225760426832}
      stance_knee: {kp: 39.5759785425944, kd: 1.2708929268080782}
      swing_knee: {kp: 2.8158344443684467, kd: 0.046915302913994573}
      stance_ankle: {kp: 34.52326133482454, kd: 0.40701199187003473}
      swing_ankle: {kp: 6.850896816684613, kd: 0.35108235669742516}
      hip_adduction: {kp: 15.413874125899534, kd: 1.0582792727648795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0683429115245642, phi_a_st: -0.40342991265529154, dphi_b: -0.025266285056476847, dphi_k_st: 0.0596315583829824, dphi_k_sw: 0.009641567010647265, dphi_a_st: 0.08201266377651063, bias: -0.5151845416551992}
      inter_leg: {phi_t_st: 0.033060519007068405, phi_il: 0.07284101280397942, phi_k_st: 0.014530447837114775, phi_k_sw: -0.129813210075652, phi_a_st: 0.14751494056970565, dphi_il: -0.22579937617468365, bias: 0.546951684064783}
      stance_knee: {phi_k_st: -0.07658412739109038, dphi_k_st: 0.22054159888447522, bias: 0.06519361332612034}
      swing_knee: {phi_k_sw: 0.14498697124804538, dphi_k_sw: 0.04517647960614723, bias: -0.17625233080206593}
      stance_ankle: {phi_b: -0.04847833564097019, phi_k_st: 0.0068304957606100895, phi_a_st: 0.1533289808308202, phi_a_sw: 0.15977147863609625, dphi_t_st: 0.010319414208279368, dphi_il: -0.025241476474441145, dphi_k_st: -0.05482798726187112, dphi_a_st: 0.0028683502325124416, dphi_a_sw: 0.0038750444557039167, bias: -0.5801533717955081}
      swing_ankle: {phi_a_sw: 0.024042048032299628, dphi_a_sw: -0.1352424631002614, bias: 0.06620876212488873}
      hip_adduction: {phi_a_st: 0.15030947071926912, dphi_a_st: -0.05473512285500694, phi_roll: 0.039750271332317316, phi_yaw: -0.10805942565730471, phi_add: 0.18490566101402078, dphi_roll: 0.21619828956219872, dphi_yaw: 0.05250753150099742, dphi_add: -0.1321004262520477, bias: 0.17791221661699463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8469776101172052, inter_leg: 0.9520898070854534, stance_knee: 1.0029517004889736, swing_knee: 0.8456468186043912, stance_ankle: 1.089719448241271, swing_ankle: 1.0249555347251829, hip_adduction: 0.8741695684595302}
    pd_gains:
      upper_body: {kp: 36.93172108569191, kd: 1.072255327435422}
      inter_leg: {kp: 28.100767921359875, kd: 0.2954179339597833}
      stance_knee: {kp: 39.55799692337034, kd: 1.2650380089216224}
      swing_knee: {kp: 2.765341778733579, kd: 0.043576010720078835}
      stance_ankle: {kp: 34.49585814905919, kd: 0.38851526854943}
      swing_ankle: {kp: 6.838558274800309, kd: 0.3907719943410171}
      hip_adduction: {kp: 15.4121242260108, kd: 1.0447724562931309}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06597697002189615, phi_a_st: -0.41127149338284463, dphi_b: -0.05317379758631482, dphi_k_st: 0.04445303174769829, dphi_k_sw: 0.025409499537554264, dphi_a_st: 0.08383336664109534, bias: -0.4988861862117324}
      inter_leg: {phi_t_st: 0.04439134702222465, phi_il: 0.02429174204207574, phi_k_st: 0.04074085827412488, phi_k_sw: -0.15283695457273386, phi_a_st: 0.11767075309553895, dphi_il: -0.2725606569436091, bias: 0.5334782611507002}
      stance_knee: {phi_k_st: -0.08631422434628372, dphi_k_st: 0.23731636080123608, bias: 0.058963089193299664}
      swing_knee: {phi_k_sw: 0.18477841822900581, dphi_k_sw: 0.04756340510549189, bias: -0.18519412655500533}
      stance_ankle: {phi_b: -0.04134196376228224, phi_k_st: -0.00576415128773945, phi_a_st: 0.1543600926265221, phi_a_sw: 0.14885115170011107, dphi_t_st: -0.014896152523151547, dphi_il: -0.026618834811813437, dphi_k_st: -0.1376774526725388, dphi_a_st: 0.02258215202151096, dphi_a_sw: 0.0054520180681223275, bias: -0.590815911731175}
      swing_ankle: {phi_a_sw: 0.05258230689848599, dphi_a_sw: -0.12170105488670849, bias: 0.07448388291853655}
      hip_adduction: {phi_a_st: 0.1484257057154406, dphi_a_st: -0.05431454763783139, phi_roll: 0.042273676573701714, phi_yaw: -0.10908909911140297, phi_add: 0.1853550803725874, dphi_roll: 0.21455140731563102, dphi_yaw: 0.07122599576055878, dphi_add: -0.12400603651284331, bias: 0.1675995856315233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8356332809862269, inter_leg: 0.9850599200941854, stance_knee: 0.9931256859401416, swing_knee: 0.8267978884792838, stance_ankle: 1.0864516243187614, swing_ankle: 1.008841574028537, hip_adduction: 0.896259076908442}
    pd_gains:
      upper_body: {kp: 36.94106652836524, kd: 1.1210607114832403}
      inter_leg: {kp: 28.113851843207044, kd: 0.30080694556456955}
      stance_knee: {kp: 39.58319963493563, kd: 1.309431103257858}
      swing_knee: {kp: 2.826160203533073, kd: 0.06457919965785384}
      stance_ankle: {kp: 34.51066874680908, kd: 0.3576970659417658}
      swing_ankle: {kp: 6.860627157058715, kd: 0.3708179763177805}
      hip_adduction: {kp: 15.414200103423969, kd: 1.039034543420982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.048894091329646124, phi_a_st: -0.43888198856176264, dphi_b: -0.03531959414601658, dphi_k_st: 0.0525713218991191, dphi_k_sw: -0.01724357852028105, dphi_a_st: 0.08135402009307066, bias: -0.514263831543571}
      inter_leg: {phi_t_st: 0.029216239941591185, phi_il: 0.05342351607258853, phi_k_st: 0.04006478966821504, phi_k_sw: -0.16243852495774141, phi_a_st: 0.12473047935300616, dphi_il: -0.25438849836400873, bias: 0.532123669744857}
      stance_knee: {phi_k_st: -0.05851200238351298, dphi_k_st: 0.19958755941436548, bias: 0.055951471775759085}
      swing_knee: {phi_k_sw: 0.17721277644318653, dphi_k_sw: 0.01930686610452564, bias: -0.17230444531405947}
      stance_ankle: {phi_b: -0.07722662204499921, phi_k_st: -0.015544582141405965, phi_a_st: 0.15321284784890904, phi_a_sw: 0.102030427989535, dphi_t_st: 0.006545696138475403, dphi_il: -0.008060671562139512, dphi_k_st: -0.06267835092355807, dphi_a_st: 0.00416432974279227, dphi_a_sw: 0.015700649341323376, bias: -0.5651091725094701}
      swing_ankle: {phi_a_sw: 0.028743956235527515, dphi_a_sw: -0.11639839102637825, bias: 0.06603035989183478}
      hip_adduction: {phi_a_st: 0.19203791227269704, dphi_a_st: -0.06204815349291941, phi_roll: 0.06559278674070958, phi_yaw: -0.10671160771073347, phi_add: 0.19259861351769098, dphi_roll: 0.22539850846995801, dphi_yaw: 0.05590858804276186, dphi_add: -0.13059679526501788, bias: 0.17469278112139539}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8830977731366894, inter_leg: 0.9829125224403951, stance_knee: 0.9934031154044026, swing_knee: 0.8143822573170357, stance_ankle: 1.0888045601553753, swing_ankle: 1.0321268367837553, hip_adduction: 0.8897803593293644}
    pd_gains:
      upper_body: {kp: 36.91718221884609, kd: 1.14215270763055}
      inter_leg: {kp: 28.112032190912476, kd: 0.2970705501183592}
      stance_knee: {kp: 39.57933033567078, kd: 1.294973349992158}
      swing_knee: {kp: 2.8016628826432575, kd: 0.06564040881239286}
      stance_ankle: {kp: 34.44986851015219, kd: 0.3660088314834728}
      swing_ankle: {kp: 6.8776840571127185, kd: 0.39644531206972494}
      hip_adduction: {kp: 15.397556717425848, kd: 1.0369889350762609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06372154025949597, phi_a_st: -0.444509410979745, dphi_b: -0.030987565972483068, dphi_k_st: 0.07004558269485237, dphi_k_sw: 0.0023361375373554868, dphi_a_st: 0.085719892370752, bias: -0.5201447034828615}
      inter_leg: {phi_t_st: 0.014190977427090768, phi_il: 0.042347735559378395, phi_k_st: 0.02357800653103092, phi_k_sw: -0.1420203122675536, phi_a_st: 0.1358103873556151, dphi_il: -0.2612158887283609, bias: 0.54433770296836}
      stance_knee: {phi_k_st: -0.11426312294766558, dphi_k_st: 0.2285575439515575, bias: 0.0991121350368076}
      swing_knee: {phi_k_sw: 0.14863986797355883, dphi_k_sw: 0.040626200211222666, bias: -0.16469751410755212}
      stance_ankle: {phi_b: -0.06221583621237139, phi_k_st: -0.014142283516237976, phi_a_st: 0.15050034009417973, phi_a_sw: 0.14871982886436713, dphi_t_st: 0.0027988687030546513, dphi_il: 0.022285876846491724, dphi_k_st: -0.04932725237288039, dphi_a_st: -0.019263529732096808, dphi_a_sw: 0.0057566191719696505, bias: -0.5717417441561475}
      swing_ankle: {phi_a_sw: 0.06813737859076834, dphi_a_sw: -0.12418934577993015, bias: 0.09983436768341737}
      hip_adduction: {phi_a_st: 0.1939303623727624, dphi_a_st: -0.06961122367826937, phi_roll: 0.04435915946177308, phi_yaw: -0.11154965381086446, phi_add: 0.15144619854958555, dphi_roll: 0.22661786558414623, dphi_yaw: 0.06161299484784998, dphi_add: -0.15309505594855083, bias: 0.19160721198940667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8740437211954232, inter_leg: 0.9900742251675266, stance_knee: 0.9671929030625044, swing_knee: 0.8187183201707516, stance_ankle: 1.096513532990849, swing_ankle: 1.0123181535501349, hip_adduction: 0.8884539164440655}
    pd_gains:
      upper_body: {kp: 36.92323256042649, kd: 1.0629898833688938}
      inter_leg: {kp: 28.115461045210747, kd: 0.281337297306402}
      stance_knee: {kp: 39.54857602677566, kd: 1.2905259496094583}
      swing_knee: {kp: 2.81848338376092, kd: 0.06180569426746259}
      stance_ankle: {kp: 34.477622971656956, kd: 0.37774488345283136}
      swing_ankle: {kp: 6.849896188435157, kd: 0.38806256676617307}
      hip_adduction: {kp: 15.413870637877766, kd: 1.0570504590475909}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05008994432132099, phi_a_st: -0.42415260067181804, dphi_b: -0.033802374893450005, dphi_k_st: 0.13954567413709504, dphi_k_sw: -0.009622051035391255, dphi_a_st: 0.07878617324499082, bias: -0.49237867759628334}
      inter_leg: {phi_t_st: 0.07690568590871012, phi_il: 0.0441728432776192, phi_k_st: 0.04623032807258191, phi_k_sw: -0.15060200211067484, phi_a_st: 0.14928104335944958, dphi_il: -0.24916390953006626, bias: 0.5224650948761235}
      stance_knee: {phi_k_st: -0.09678294036544753, dphi_k_st: 0.22573591492700584, bias: 0.07927708274845009}
      swing_knee: {phi_k_sw: 0.1713286410491447, dphi_k_sw: 0.027866117504145832, bias: -0.17156407277386074}
      stance_ankle: {phi_b: -0.06716212395002916, phi_k_st: 0.00198034678187593, phi_a_st: 0.15205342189522886, phi_a_sw: 0.10261796964211865, dphi_t_st: -0.0028914847642908708, dphi_il: -0.005555631225653455, dphi_k_st: -0.05960878250879968, dphi_a_st: 0.016643421295865133, dphi_a_sw: 0.012440559856093414, bias: -0.5830916951168683}
      swing_ankle: {phi_a_sw: 0.021277902543029855, dphi_a_sw: -0.11907315077239006, bias: 0.07008285227126822}
      hip_adduction: {phi_a_st: 0.1644625124544227, dphi_a_st: -0.06439898881229078, phi_roll: 0.07062771172824119, phi_yaw: -0.10896062741545465, phi_add: 0.20672379499308527, dphi_roll: 0.24317963877808318, dphi_yaw: 0.06147899254387243, dphi_add: -0.13737575050718512, bias: 0.17039055290231717}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8370192407034387, inter_leg: 0.9789526091195275, stance_knee: 0.9917780487814005, swing_knee: 0.8091302259989023, stance_ankle: 1.086680790011524, swing_ankle: 1.0236907068349475, hip_adduction: 0.8424010670860297}
    pd_gains:
      upper_body: {kp: 36.938401528692104, kd: 1.1187662639684084}
      inter_leg: {kp: 28.089005800013755, kd: 0.2939900797195482}
      stance_knee: {kp: 39.576511972095936, kd: 1.3244442494330972}
      swing_knee: {kp: 2.8192308435836697, kd: 0.06265018953639402}
      stance_ankle: {kp: 34.49502369821976, kd: 0.36146137887843516}
      swing_ankle: {kp: 6.875178955670219, kd: 0.38275258267826673}
      hip_adduction: {kp: 15.396988941519611, kd: 1.0410674962141302}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05376768476717054, phi_a_st: -0.44041100338508093, dphi_b: -0.034499915004098575, dphi_k_st: 0.05312101144994562, dphi_k_sw: 0.016779770598311004, dphi_a_st: 0.09849126581756215, bias: -0.4981209081082927}
      inter_leg: {phi_t_st: 0.034447478332752315, phi_il: 0.03823506899692601, phi_k_st: 0.04825974967088196, phi_k_sw: -0.15029927718196429, phi_a_st: 0.13590487873527457, dphi_il: -0.2538003834386071, bias: 0.5091496024534354}
      stance_knee: {phi_k_st: -0.0688708517615011, dphi_k_st: 0.1952081354095035, bias: 0.06061606091956969}
      swing_knee: {phi_k_sw: 0.16503455180306917, dphi_k_sw: 0.027867017776009136, bias: -0.1482552935151396}
      stance_ankle: {phi_b: -0.057520351774776775, phi_k_st: -0.016319459993487384, phi_a_st: 0.15192239023187684, phi_a_sw: 0.10643592786704503, dphi_t_st: -0.0012797728446465578, dphi_il: 0.001341742505348412, dphi_k_st: -0.1406354454438266, dphi_a_st: 0.027745629325033154, dphi_a_sw: 0.014130820016263496, bias: -0.5617664391091947}
      swing_ankle: {phi_a_sw: 0.04154232151501065, dphi_a_sw: -0.1409477904848229, bias: 0.06837049646290427}
      hip_adduction: {phi_a_st: 0.19471637942131234, dphi_a_st: -0.06567487202546407, phi_roll: 0.06978399863178134, phi_yaw: -0.1043695988193587, phi_add: 0.1831574410447665, dphi_roll: 0.2213597460418923, dphi_yaw: 0.05938788438399827, dphi_add: -0.12401194117227855, bias: 0.1734303807359403}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8432471632942564, inter_leg: 0.9597241780036865, stance_knee: 0.9889322941571571, swing_knee: 0.8169760318127987, stance_ankle: 1.0782925558878742, swing_ankle: 1.0141841285755628, hip_adduction: 0.8380446260767566}
    pd_gains:
      upper_body: {kp: 36.93642288944395, kd: 1.0679764029436694}
      inter_leg: {kp: 28.095171123258936, kd: 0.2606133443752984}
      stance_knee: {kp: 39.51983866362619, kd: 1.2728407398783463}
      swing_knee: {kp: 2.8080257987585497, kd: 0.07097315284770678}
      stance_ankle: {kp: 34.49859213771249, kd: 0.3892723829384021}
      swing_ankle: {kp: 6.832907445822911, kd: 0.3850106808674926}
      hip_adduction: {kp: 15.390589942956733, kd: 1.0424311847032193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04752964451226922, phi_a_st: -0.42567055144782606, dphi_b: -0.04023683261153171, dphi_k_st: 0.06261637544756306, dphi_k_sw: 0.02079375362992271, dphi_a_st: 0.08732690195974852, bias: -0.5001679669902247}
      inter_leg: {phi_t_st: 0.040881751386906494, phi_il: 0.036032379685550446, phi_k_st: 0.02401590582033639, phi_k_sw: -0.14430889150559906, phi_a_st: 0.15376364871149234, dphi_il: -0.27710512832732465, bias: 0.5210254366075602}
      stance_knee: {phi_k_st: -0.08641480615326318, dphi_k_st: 0.25318658013086637, bias: 0.07571742813673221}
      swing_knee: {phi_k_sw: 0.1713716110251252, dphi_k_sw: 0.05083145081775651, bias: -0.17702079924906583}
      stance_ankle: {phi_b: -0.10273085647093169, phi_k_st: -0.006941445074854322, phi_a_st: 0.14829352311396538, phi_a_sw: 0.14499237758247366, dphi_t_st: -0.008938376386663508, dphi_il: 0.007883011530190985, dphi_k_st: -0.12831067452852882, dphi_a_st: -0.00032146559916522877, dphi_a_sw: 0.029949920473628683, bias: -0.5996390286658363}
      swing_ankle: {phi_a_sw: 0.03970102623084975, dphi_a_sw: -0.11017624527413307, bias: 0.08361025994492038}
      hip_adduction: {phi_a_st: 0.185253761815552, dphi_a_st: -0.041961077959030396, phi_roll: 0.061100381496185394, phi_yaw: -0.1065941537365451, phi_add: 0.19020694478928452, dphi_roll: 0.2208179970490623, dphi_yaw: 0.07184934437557283, dphi_add: -0.16076439363702802, bias: 0.15258360793387413}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8408510415487477, inter_leg: 0.9406550345618069, stance_knee: 0.9919259759228263, swing_knee: 0.8041214725780715, stance_ankle: 1.0962243064135646, swing_ankle: 1.017785733647413, hip_adduction: 0.8828919264631979}
    pd_gains:
      upper_body: {kp: 36.90194825088916, kd: 1.1340255936036165}
      inter_leg: {kp: 28.09151737965049, kd: 0.2917356789741988}
      stance_knee: {kp: 39.577641364051445, kd: 1.306042088455449}
      swing_knee: {kp: 2.799432406037942, kd: 0.0816321776830381}
      stance_ankle: {kp: 34.48556251556855, kd: 0.38659638419025555}
      swing_ankle: {kp: 6.8371103860811315, kd: 0.37397524023918105}
      hip_adduction: {kp: 15.407698406796419, kd: 1.0521192385599865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05839237682495556, phi_a_st: -0.4114370245841929, dphi_b: -0.0408767886518049, dphi_k_st: 0.13542033736932477, dphi_k_sw: 0.009564348607834023, dphi_a_st: 0.06833871251322286, bias: -0.508160284958952}
      inter_leg: {phi_t_st: 0.023313489717219707, phi_il: 0.04627743996066003, phi_k_st: 0.027414471095947742, phi_k_sw: -0.1564932121031194, phi_a_st: 0.14924346604262695, dphi_il: -0.255129814143425, bias: 0.539112965879193}
      stance_knee: {phi_k_st: -0.06652110561523793, dphi_k_st: 0.22463606759461008, bias: 0.08183625383833888}
      swing_knee: {phi_k_sw: 0.16987393259550987, dphi_k_sw: 0.033541942836401335, bias: -0.18969500857744678}
      stance_ankle: {phi_b: -0.06391125204255735, phi_k_st: 0.002242904561047643, phi_a_st: 0.14633776203936286, phi_a_sw: 0.10957062912926022, dphi_t_st: -0.004886065571814849, dphi_il: -0.008434300908073518, dphi_k_st: -0.10647033956879463, dphi_a_st: -0.010585254281868035, dphi_a_sw: 0.030927528990186734, bias: -0.5558873732589036}
      swing_ankle: {phi_a_sw: 0.0321065172786576, dphi_a_sw: -0.12090649350586734, bias: 0.05586337551260319}
      hip_adduction: {phi_a_st: 0.19121109553844506, dphi_a_st: -0.0708612859102572, phi_roll: 0.0345306056496987, phi_yaw: -0.11315102124778956, phi_add: 0.18579423894572913, dphi_roll: 0.2323171717660959, dphi_yaw: 0.03799776920069487, dphi_add: -0.15315580300171402, bias: 0.188381197050975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9111017547001984, inter_leg: 0.9473544320006282, stance_knee: 0.9947690149120181, swing_knee: 0.8166671694033216, stance_ankle: 1.0849352923850846, swing_ankle: 0.999522841208135, hip_adduction: 0.8425764302283204}
    pd_gains:
      upper_body: {kp: 36.938802779263746, kd: 1.148873287065831}
      inter_leg: {kp: 28.09754663531843, kd: 0.3039385159141296}
      stance_knee: {kp: 39.559758269725386, kd: 1.3227692321629927}
      swing_knee: {kp: 2.8121051668398533, kd: 0.0791258449798755}
      stance_ankle: {kp: 34.47489099774053, kd: 0.3840197850607283}
      swing_ankle: {kp: 6.8283326671182865, kd: 0.3853071012577643}
      hip_adduction: {kp: 15.419344223420683, kd: 1.0116627992762073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05757709321031173, phi_a_st: -0.4283792994579594, dphi_b: -0.036379222183739415, dphi_k_st: 0.0361808722927248, dphi_k_sw: 0.021074693346803695, dphi_a_st: 0.05559236179288999, bias: -0.4948149034118077}
      inter_leg: {phi_t_st: 0.02091056736590358, phi_il: 0.0435352701390711, phi_k_st: 0.036700281498296496, phi_k_sw: -0.17401579323213173, phi_a_st: 0.15084534616136536, dphi_il: -0.2408617336184566, bias: 0.5515115152190221}
      stance_knee: {phi_k_st: -0.06343012212382729, dphi_k_st: 0.21580288053057653, bias: 0.06936559149988719}
      swing_knee: {phi_k_sw: 0.15338223695422049, dphi_k_sw: 0.04046301312879933, bias: -0.1448321908137878}
      stance_ankle: {phi_b: -0.10228995342666229, phi_k_st: -0.00662122372356381, phi_a_st: 0.15569589257158317, phi_a_sw: 0.153662522650455, dphi_t_st: -0.0048756614005803865, dphi_il: -0.013619176680531198, dphi_k_st: -0.05037562157464668, dphi_a_st: 0.0027457858621335388, dphi_a_sw: 0.0271757735807594, bias: -0.589710514447105}
      swing_ankle: {phi_a_sw: 0.04159327961778257, dphi_a_sw: -0.14981321988097568, bias: 0.08213647830318527}
      hip_adduction: {phi_a_st: 0.19202551466591833, dphi_a_st: -0.07822483087788254, phi_roll: 0.03873637357859979, phi_yaw: -0.09690346911252506, phi_add: 0.1615085154224757, dphi_roll: 0.21439732015697155, dphi_yaw: 0.053542454117475394, dphi_add: -0.1631185727800141, bias: 0.17811438901231236}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8279709695873211, inter_leg: 0.9701595648143776, stance_knee: 0.9871517621835412, swing_knee: 0.8224058080346939, stance_ankle: 1.0822662686118198, swing_ankle: 1.011683761805938, hip_adduction: 0.8916428496313021}
    pd_gains:
      upper_body: {kp: 36.92492675726593, kd: 1.1335702916157113}
      inter_leg: {kp: 28.097547513258288, kd: 0.27059449890739373}
      stance_knee: {kp: 39.5824848641225, kd: 1.2899569877979915}
      swing_knee: {kp: 2.7721931039053254, kd: 0.0772908953150438}
      stance_ankle: {kp: 34.45564485926003, kd: 0.39472571339657797}
      swing_ankle: {kp: 6.885841524622041, kd: 0.37093940123696706}
      hip_adduction: {kp: 15.394181924059026, kd: 1.0357358647787098}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06108506961527836, phi_a_st: -0.4616723617666003, dphi_b: -0.03799659799716145, dphi_k_st: 0.07233076025565909, dphi_k_sw: 0.005447931269395216, dphi_a_st: 0.06870495039906704, bias: -0.512384058004125}
      inter_leg: {phi_t_st: 0.03326993675442218, phi_il: 0.036739058731874746, phi_k_st: 0.021306979950642912, phi_k_sw: -0.15415499113704345, phi_a_st: 0.14762927627342012, dphi_il: -0.2682360494475478, bias: 0.5364425885994059}
      stance_knee: {phi_k_st: -0.06485833057183112, dphi_k_st: 0.2389967118488078, bias: 0.06587232576719732}
      swing_knee: {phi_k_sw: 0.14984595985988525, dphi_k_sw: 0.03220711323579412, bias: -0.1561434724405849}
      stance_ankle: {phi_b: -0.05865454319092153, phi_k_st: 0.006780586689420158, phi_a_st: 0.14545524620873843, phi_a_sw: 0.16954944787514634, dphi_t_st: -0.01432650832323963, dphi_il: 0.015315414397578112, dphi_k_st: -0.15328841685203082, dphi_a_st: 0.01847944774190657, dphi_a_sw: 0.03139557203842032, bias: -0.5636282480829977}
      swing_ankle: {phi_a_sw: 0.03405371013280441, dphi_a_sw: -0.12300437985292838, bias: 0.0893420115737028}
      hip_adduction: {phi_a_st: 0.15036452229319056, dphi_a_st: -0.06810261626635232, phi_roll: 0.05459175457208862, phi_yaw: -0.11226387079105685, phi_add: 0.18925612038959264, dphi_roll: 0.23601828788573886, dphi_yaw: 0.06365259313210017, dphi_add: -0.13888581826870242, bias: 0.17080763658595025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8416980605035627, inter_leg: 0.9700159963795089, stance_knee: 0.996161361048623, swing_knee: 0.8141537982943025, stance_ankle: 1.0888680960517003, swing_ankle: 1.013840359561402, hip_adduction: 0.8962718492106818}
    pd_gains:
      upper_body: {kp: 36.931037267791545, kd: 1.070598289671127}
      inter_leg: {kp: 28.111313298814206, kd: 0.26064440546469797}
      stance_knee: {kp: 39.57894121481555, kd: 1.2588232896026998}
      swing_knee: {kp: 2.800642651675322, kd: 0.07544398520929928}
      stance_ankle: {kp: 34.456978480849166, kd: 0.38930545969790004}
      swing_ankle: {kp: 6.830811094747625, kd: 0.3920807306004512}
      hip_adduction: {kp: 15.38194169597375, kd: 1.0383747147992108}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059551010704289566, phi_a_st: -0.4250558405261047, dphi_b: -0.02756289753904583, dphi_k_st: 0.06137369383101508, dphi_k_sw: -0.0016655009488029567, dphi_a_st: 0.08728492876061146, bias: -0.5114351590123788}
      inter_leg: {phi_t_st: 0.03888669039653628, phi_il: 0.04380299361424798, phi_k_st: 0.021254176328943053, phi_k_sw: -0.13876124246939975, phi_a_st: 0.14860981398529668, dphi_il: -0.27139868091034086, bias: 0.5273996387587344}
      stance_knee: {phi_k_st: -0.07903498731878891, dphi_k_st: 0.22804348998090837, bias: 0.0698078308777163}
      swing_knee: {phi_k_sw: 0.15507457494361404, dphi_k_sw: 0.04940968026399486, bias: -0.1767831216474042}
      stance_ankle: {phi_b: -0.09117558989198359, phi_k_st: 0.011276729963639126, phi_a_st: 0.16278351043567948, phi_a_sw: 0.11956602647645714, dphi_t_st: -0.003409856355286172, dphi_il: -0.022046652582088922, dphi_k_st: -0.14040034506884294, dphi_a_st: 0.024528520127059084, dphi_a_sw: 0.012846037915138026, bias: -0.5588605088207371}
      swing_ankle: {phi_a_sw: 0.017487154976274396, dphi_a_sw: -0.11667711154206949, bias: 0.090209726331309}
      hip_adduction: {phi_a_st: 0.14697589399262592, dphi_a_st: -0.049364309531107674, phi_roll: 0.0397644748663876, phi_yaw: -0.08976986012682292, phi_add: 0.19588411869392752, dphi_roll: 0.22525565407367315, dphi_yaw: 0.07670640199646857, dphi_add: -0.14121163323552638, bias: 0.1831288548755926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8717002081039047, inter_leg: 0.9728636274170643, stance_knee: 1.0075434248457973, swing_knee: 0.824746407324043, stance_ankle: 1.07510970961022, swing_ankle: 1.0201091682175099, hip_adduction: 0.8822185064536936}
    pd_gains:
      upper_body: {kp: 36.91515680996645, kd: 1.1199655320005808}
      inter_leg: {kp: 28.12119478498147, kd: 0.2843747144483173}
      stance_knee: {kp: 39.57210477011961, kd: 1.2680329296432546}
      swing_knee: {kp: 2.775037255604824, kd: 0.07296183426672784}
      stance_ankle: {kp: 34.524986306060846, kd: 0.39389247131776284}
      swing_ankle: {kp: 6.85215128308607, kd: 0.3566817541901788}
      hip_adduction: {kp: 15.41069092640402, kd: 1.0532589831683685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06259733255673712, phi_a_st: -0.430186493134955, dphi_b: -0.05234817691445007, dphi_k_st: 0.05411192439947179, dphi_k_sw: 0.006477367076314295, dphi_a_st: 0.07387888872387062, bias: -0.5105116538705418}
      inter_leg: {phi_t_st: 0.03357454305073913, phi_il: 0.05905552898754994, phi_k_st: 0.033954088637301816, phi_k_sw: -0.16597126546634786, phi_a_st: 0.14773071132493143, dphi_il: -0.2650074006153629, bias: 0.537652840222444}
      stance_knee: {phi_k_st: -0.07209515107806244, dphi_k_st: 0.2390435183870263, bias: 0.07871713326003206}
      swing_knee: {phi_k_sw: 0.15160410106344863, dphi_k_sw: 0.04608101015664863, bias: -0.17011484595419185}
      stance_ankle: {phi_b: -0.07148889873319636, phi_k_st: -0.006375023746202754, phi_a_st: 0.154524253431478, phi_a_sw: 0.11395091881784616, dphi_t_st: 0.003075709302485802, dphi_il: 0.016065180991226856, dphi_k_st: -0.1523981029366522, dphi_a_st: -0.00680242974862825, dphi_a_sw: 0.01657145254457897, bias: -0.5844364278175177}
      swing_ankle: {phi_a_sw: 0.023654870570894024, dphi_a_sw: -0.14930812336419472, bias: 0.07150949188254262}
      hip_adduction: {phi_a_st: 0.14364821583155996, dphi_a_st: -0.06707688488067573, phi_roll: 0.061302448983670224, phi_yaw: -0.10488189822560738, phi_add: 0.16563750863568727, dphi_roll: 0.21894287516742894, dphi_yaw: 0.05348932801547097, dphi_add: -0.1350054197835731, bias: 0.16924538394287778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8716155624600843, inter_leg: 0.936577503904331, stance_knee: 0.9943520192214846, swing_knee: 0.7989429446814493, stance_ankle: 1.0759671969714326, swing_ankle: 1.0284142660153692, hip_adduction: 0.8922462872519653}
    pd_gains:
      upper_body: {kp: 36.89325661997132, kd: 1.037118870527953}
      inter_leg: {kp: 28.09804580900801, kd: 0.25405957736751944}
      stance_knee: {kp: 39.529594947064425, kd: 1.2706759960945395}
      swing_knee: {kp: 2.762254808519217, kd: 0.06770041399929919}
      stance_ankle: {kp: 34.50102292675649, kd: 0.3983159903143081}
      swing_ankle: {kp: 6.877294924442453, kd: 0.35814224378537973}
      hip_adduction: {kp: 15.396696985376474, kd: 1.0401528584561908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0540811670625072, phi_a_st: -0.4164930559883093, dphi_b: -0.04631475575368628, dphi_k_st: 0.06179927479049824, dphi_k_sw: -0.003789161708250076, dphi_a_st: 0.09641924981970906, bias: -0.5213687119442116}
      inter_leg: {phi_t_st: 0.020183004922922444, phi_il: 0.07740750115193713, phi_k_st: 0.022985611501294433, phi_k_sw: -0.1505857296843604, phi_a_st: 0.14531765129655666, dphi_il: -0.25507626094866903, bias: 0.5475075540253103}
      stance_knee: {phi_k_st: -0.08228629225314664, dphi_k_st: 0.17179361921647276, bias: 0.09652975827854524}
      swing_knee: {phi_k_sw: 0.17208042767924644, dphi_k_sw: 0.01702545888231603, bias: -0.16223255370345915}
      stance_ankle: {phi_b: -0.09472399103449088, phi_k_st: -0.013054567892941292, phi_a_st: 0.184421611064282, phi_a_sw: 0.15872806811589169, dphi_t_st: 0.001220968416868098, dphi_il: -0.020060277189243712, dphi_k_st: -0.11140129058205779, dphi_a_st: 0.0004999991254762562, dphi_a_sw: 0.004058367910694891, bias: -0.5710754604592823}
      swing_ankle: {phi_a_sw: 0.09185464112862964, dphi_a_sw: -0.12278613890582947, bias: 0.08894344802321667}
      hip_adduction: {phi_a_st: 0.12288198991503381, dphi_a_st: -0.06629377597397831, phi_roll: 0.06369426699602035, phi_yaw: -0.1135412179368335, phi_add: 0.14919799801371136, dphi_roll: 0.22017527875188658, dphi_yaw: 0.08423163041630509, dphi_add: -0.15143834796232622, bias: 0.15194456832139386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8741707297901419, inter_leg: 0.9542401186350777, stance_knee: 0.999212648264753, swing_knee: 0.8062603724589881, stance_ankle: 1.081566037641016, swing_ankle: 1.0175017460079605, hip_adduction: 0.8793231604007762}
    pd_gains:
      upper_body: {kp: 36.895300465017115, kd: 1.149988038437758}
      inter_leg: {kp: 28.113223843427214, kd: 0.3119486169614614}
      stance_knee: {kp: 39.58206255769671, kd: 1.3077272139777139}
      swing_knee: {kp: 2.8212987558994636, kd: 0.07461231485297713}
      stance_ankle: {kp: 34.472739148068996, kd: 0.37456446051323883}
      swing_ankle: {kp: 6.821833764950941, kd: 0.3727544089834745}
      hip_adduction: {kp: 15.422968233306321, kd: 1.0246597107292967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.059479109607534504, phi_a_st: -0.44533348548152646, dphi_b: -0.033114147051281635, dphi_k_st: 0.05019677081934612, dphi_k_sw: 0.00668830268992772, dphi_a_st: 0.06726614447169678, bias: -0.4896757343599345}
      inter_leg: {phi_t_st: 0.02562329838865332, phi_il: 0.038612125522434926, phi_k_st: 0.03190794807749395, phi_k_sw: -0.1700702703546447, phi_a_st: 0.14647174900741453, dphi_il: -0.2397216797379984, bias: 0.5391083036290212}
      stance_knee: {phi_k_st: -0.09147876790779569, dphi_k_st: 0.23504854603989167, bias: 0.0538111015003485}
      swing_knee: {phi_k_sw: 0.14139944408927022, dphi_k_sw: 0.06382146064591133, bias: -0.14757660691276286}
      stance_ankle: {phi_b: -0.09135225672273169, phi_k_st: -0.007182765635650691, phi_a_st: 0.19621132997145407, phi_a_sw: 0.14933494729292934, dphi_t_st: 0.01896050163750045, dphi_il: -0.013600892660925049, dphi_k_st: -0.11324505686962398, dphi_a_st: 0.015972405815628737, dphi_a_sw: 0.027793819101242227, bias: -0.5474538080773969}
      swing_ankle: {phi_a_sw: 0.08157293418332652, dphi_a_sw: -0.11423373978702352, bias: 0.0774584258377073}
      hip_adduction: {phi_a_st: 0.19491951634456223, dphi_a_st: -0.07234860637511736, phi_roll: 0.04343706967258198, phi_yaw: -0.10416756779708929, phi_add: 0.16436081318124007, dphi_roll: 0.2287404844229215, dphi_yaw: 0.03968214735848789, dphi_add: -0.15658398957534805, bias: 0.19700153934929465}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8316860135692506, inter_leg: 0.9860074468777988, stance_knee: 1.0061104520893747, swing_knee: 0.8156981562144738, stance_ankle: 1.0779940549821228, swing_ankle: 1.0085957616273638, hip_adduction: 0.898033728051097}
    pd_gains:
      upper_body: {kp: 36.94604329093239, kd: 1.1211127833060661}
      inter_leg: {kp: 28.122045179296983, kd: 0.30456722105844347}
      stance_knee: {kp: 39.57597627979889, kd: 1.3182200428151754}
      swing_knee: {kp: 2.815377166963947, kd: 0.0658816661118241}
      stance_ankle: {kp: 34.500055877409814, kd: 0.36956580093265295}
      swing_ankle: {kp: 6.86821452282796, kd: 0.3595902763861515}
      hip_adduction: {kp: 15.411646317321582, kd: 1.036951966008929}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05376329691946903, phi_a_st: -0.4319451990948859, dphi_b: -0.04139745874566798, dphi_k_st: 0.05818333385703766, dphi_k_sw: -0.02078149864251293, dphi_a_st: 0.09611404780623954, bias: -0.5075004882890154}
      inter_leg: {phi_t_st: 0.026079957120923723, phi_il: 0.0551295627601324, phi_k_st: 0.04740046990841672, phi_k_sw: -0.16123613579129117, phi_a_st: 0.13353051014867948, dphi_il: -0.25229051148472226, bias: 0.5309811394440722}
      stance_knee: {phi_k_st: -0.062450383622867284, dphi_k_st: 0.20982076614414105, bias: 0.05520281729415729}
      swing_knee: {phi_k_sw: 0.1763671446271538, dphi_k_sw: 0.026411226673476677, bias: -0.16599529092105933}
      stance_ankle: {phi_b: -0.0755600065499801, phi_k_st: -0.009389352742450329, phi_a_st: 0.14595172214548885, phi_a_sw: 0.12151503078962346, dphi_t_st: 0.00491208636897433, dphi_il: 0.0011419695548080414, dphi_k_st: -0.06374122588504577, dphi_a_st: -0.009953170134191267, dphi_a_sw: 0.014970566273744174, bias: -0.5658759966411094}
      swing_ankle: {phi_a_sw: 0.03680896777102314, dphi_a_sw: -0.11989539106988283, bias: 0.06910516828338639}
      hip_adduction: {phi_a_st: 0.20064829348219035, dphi_a_st: -0.07968517095796432, phi_roll: 0.06695029183897429, phi_yaw: -0.10162649988786683, phi_add: 0.20393222529063798, dphi_roll: 0.22372798164256852, dphi_yaw: 0.050332996927809924, dphi_add: -0.12485547066465154, bias: 0.17666990468676155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8542307319356133, inter_leg: 0.9688409612586555, stance_knee: 0.9925203353458635, swing_knee: 0.8267943176272297, stance_ankle: 1.0856388445582417, swing_ankle: 1.0055494592958614, hip_adduction: 0.8210356048413319}
    pd_gains:
      upper_body: {kp: 36.906459089821055, kd: 1.062196969582634}
      inter_leg: {kp: 28.119757346318515, kd: 0.3215391814214597}
      stance_knee: {kp: 39.568241100092834, kd: 1.262603558355147}
      swing_knee: {kp: 2.788195710296661, kd: 0.07701005404819171}
      stance_ankle: {kp: 34.48166918128095, kd: 0.3957459577773337}
      swing_ankle: {kp: 6.824803579729908, kd: 0.3652141382279075}
      hip_adduction: {kp: 15.419115997855698, kd: 1.048279276432893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0584313096931801, phi_a_st: -0.4490539937814117, dphi_b: -0.02914709988051852, dphi_k_st: 0.08467398010767781, dphi_k_sw: -0.010976228127819686, dphi_a_st: 0.08930483701803316, bias: -0.5047582867243054}
      inter_leg: {phi_t_st: 0.023711340991575597, phi_il: 0.04686532711194291, phi_k_st: 0.03433120044145238, phi_k_sw: -0.19133715998049342, phi_a_st: 0.14621784207629965, dphi_il: -0.27175084033561026, bias: 0.5297012886528675}
      stance_knee: {phi_k_st: -0.10350477263502153, dphi_k_st: 0.23485381313585815, bias: 0.07868207002318756}
      swing_knee: {phi_k_sw: 0.13981560172768023, dphi_k_sw: 0.0197882873943248, bias: -0.1452347780370998}
      stance_ankle: {phi_b: -0.05678787329633576, phi_k_st: -0.029657660140952575, phi_a_st: 0.13329717573186595, phi_a_sw: 0.11276383537717509, dphi_t_st: -0.026710622557988638, dphi_il: -0.013430545698051553, dphi_k_st: -0.05803167441977831, dphi_a_st: 0.004528439756670648, dphi_a_sw: 0.0307732459387778, bias: -0.5827711619588054}
      swing_ankle: {phi_a_sw: 0.03166812132574402, dphi_a_sw: -0.1291516278615155, bias: 0.07599713352988946}
      hip_adduction: {phi_a_st: 0.1689354868053019, dphi_a_st: -0.07373132041501977, phi_roll: 0.037840955984945794, phi_yaw: -0.10723468426516959, phi_add: 0.1623197192139234, dphi_roll: 0.22243406671575208, dphi_yaw: 0.056321036275603475, dphi_add: -0.1331988657336569, bias: 0.21405442588246595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8664844716603901, inter_leg: 0.9634613899774226, stance_knee: 0.9875296654960628, swing_knee: 0.8097458413402089, stance_ankle: 1.0843783739612363, swing_ankle: 1.0424984717122132, hip_adduction: 0.8745175221132787}
    pd_gains:
      upper_body: {kp: 36.90442406492643, kd: 1.1326984358517154}
      inter_leg: {kp: 28.110727232021038, kd: 0.3031779908269847}
      stance_knee: {kp: 39.58077111926808, kd: 1.3123237092709015}
      swing_knee: {kp: 2.794493778812386, kd: 0.07066918409004797}
      stance_ankle: {kp: 34.47401032132192, kd: 0.37671317660110587}
      swing_ankle: {kp: 6.819007104704893, kd: 0.37093697901036793}
      hip_adduction: {kp: 15.40348849290615, kd: 1.027138583544514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05840092349624814, phi_a_st: -0.4472031821155498, dphi_b: -0.021316504934824343, dphi_k_st: 0.05364294901555462, dphi_k_sw: 0.007678197873529833, dphi_a_st: 0.05773357352911096, bias: -0.4948439531845342}
      inter_leg: {phi_t_st: 0.028691056646810705, phi_il: 0.04982632557761723, phi_k_st: 0.021692966702891753, phi_k_sw: -0.1522440230418101, phi_a_st: 0.15279263697127402, dphi_il: -0.2664712506665168, bias: 0.5428458081412942}
      stance_knee: {phi_k_st: -0.07960879331123928, dphi_k_st: 0.2150070349899563, bias: 0.05856359430234382}
      swing_knee: {phi_k_sw: 0.14073632709593709, dphi_k_sw: 0.06146550422749974, bias: -0.14786735294453796}
      stance_ankle: {phi_b: -0.062113197279724086, phi_k_st: -0.007327666979129154, phi_a_st: 0.1609858072420746, phi_a_sw: 0.1111491795972978, dphi_t_st: 0.027157412584248725, dphi_il: -0.01705301974451598, dphi_k_st: -0.1034369612961258, dphi_a_st: 0.01972472824167333, dphi_a_sw: 0.034535406757789024, bias: -0.5506653809969358}
      swing_ankle: {phi_a_sw: 0.05823207657247693, dphi_a_sw: -0.12258349642882527, bias: 0.0783809509228326}
      hip_adduction: {phi_a_st: 0.1921125949294969, dphi_a_st: -0.06722508862517129, phi_roll: 0.04905567043216063, phi_yaw: -0.11566361321826983, phi_add: 0.1865965021979876, dphi_roll: 0.22953806062150198, dphi_yaw: 0.0421106890527175, dphi_add: -0.16642876174482574, bias: 0.16808818088212243}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8469805797306418, inter_leg: 0.9671498688017048, stance_knee: 1.0050614503304807, swing_knee: 0.8240620314885837, stance_ankle: 1.088623352058417, swing_ankle: 1.0134679124298667, hip_adduction: 0.8889756667944615}
    pd_gains:
      upper_body: {kp: 36.92173943901486, kd: 1.110017369710582}
      inter_leg: {kp: 28.09936802119442, kd: 0.29762580750001877}
      stance_knee: {kp: 39.57513425198963, kd: 1.2871680499537796}
      swing_knee: {kp: 2.7708761729633173, kd: 0.0736339729972149}
      stance_ankle: {kp: 34.456696298050396, kd: 0.3886125868031979}
      swing_ankle: {kp: 6.880515576806488, kd: 0.366896858012591}
      hip_adduction: {kp: 15.406720415605625, kd: 1.0410471731197686}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05080550951149702, phi_a_st: -0.4633051734135906, dphi_b: -0.045001254016303116, dphi_k_st: 0.07564292623436197, dphi_k_sw: 0.0035921567990511273, dphi_a_st: 0.09052877927887079, bias: -0.5045637474538044}
      inter_leg: {phi_t_st: 0.010178574393149025, phi_il: 0.04452688819381671, phi_k_st: 0.038043856937209054, phi_k_sw: -0.15069228291866196, phi_a_st: 0.14530954031534785, dphi_il: -0.2609549971908767, bias: 0.538478198796164}
      stance_knee: {phi_k_st: -0.08800619020407043, dphi_k_st: 0.23846278654408035, bias: 0.08858164958119179}
      swing_knee: {phi_k_sw: 0.15113167562370497, dphi_k_sw: 0.03459251641995718, bias: -0.1571409015953257}
      stance_ankle: {phi_b: -0.06892452492754964, phi_k_st: -0.0030203303412878173, phi_a_st: 0.14763629451299873, phi_a_sw: 0.14013804590426637, dphi_t_st: -0.012953520255226662, dphi_il: 0.013078689265924445, dphi_k_st: -0.0520707855947171, dphi_a_st: -0.005142703426535868, dphi_a_sw: 0.012653953813254862, bias: -0.5630922741241705}
      swing_ankle: {phi_a_sw: 0.023276825841256957, dphi_a_sw: -0.12796278124766636, bias: 0.07380594074683132}
      hip_adduction: {phi_a_st: 0.15217887906305877, dphi_a_st: -0.0676171794242383, phi_roll: 0.0688501612170542, phi_yaw: -0.07945630061105281, phi_add: 0.18227943639023692, dphi_roll: 0.2146967889639092, dphi_yaw: 0.049073064889307516, dphi_add: -0.14751483408765886, bias: 0.17191218490920013}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8905280922733428, inter_leg: 0.9719661971860662, stance_knee: 0.9904070960945563, swing_knee: 0.8226802876750641, stance_ankle: 1.0841113611494235, swing_ankle: 1.0087418422729117, hip_adduction: 0.8928607566774495}
    pd_gains:
      upper_body: {kp: 36.920788796645766, kd: 1.1133957670061188}
      inter_leg: {kp: 28.118757804027304, kd: 0.26815319879686084}
      stance_knee: {kp: 39.57488822209483, kd: 1.26981732767714}
      swing_knee: {kp: 2.7915975647888036, kd: 0.07106511357270208}
      stance_ankle: {kp: 34.53233308638991, kd: 0.3671914115665086}
      swing_ankle: {kp: 6.862002144084466, kd: 0.37009716470729764}
      hip_adduction: {kp: 15.408841218975393, kd: 1.0399302118301845}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05814970853168085, phi_a_st: -0.43633288985137453, dphi_b: -0.024875338881985603, dphi_k_st: 0.11070489603266631, dphi_k_sw: 0.013193173614987272, dphi_a_st: 0.08761326478207891, bias: -0.5178008945121528}
      inter_leg: {phi_t_st: 0.041016851674671506, phi_il: 0.061031687824968865, phi_k_st: 0.04106426482908562, phi_k_sw: -0.15579039125601374, phi_a_st: 0.12920745521362975, dphi_il: -0.25735814029954907, bias: 0.5251304116209773}
      stance_knee: {phi_k_st: -0.06169365292682233, dphi_k_st: 0.2080641349231359, bias: 0.07324119240237728}
      swing_knee: {phi_k_sw: 0.17756173547998022, dphi_k_sw: 0.05364351600125425, bias: -0.17453762051060392}
      stance_ankle: {phi_b: -0.07394821327527652, phi_k_st: -0.007609226744768452, phi_a_st: 0.1424744866574263, phi_a_sw: 0.11935892561135404, dphi_t_st: -0.006259694776607745, dphi_il: 0.003383327341129042, dphi_k_st: -0.11309454304553547, dphi_a_st: -0.004402090685020668, dphi_a_sw: 0.007026644226304456, bias: -0.5589949038719323}
      swing_ankle: {phi_a_sw: 0.027210659325147497, dphi_a_sw: -0.1200240127737695, bias: 0.08798401093332921}
      hip_adduction: {phi_a_st: 0.20253378416973894, dphi_a_st: -0.08139203052572196, phi_roll: 0.05947151781127014, phi_yaw: -0.09807338169015227, phi_add: 0.20130349242819356, dphi_roll: 0.22055727792602403, dphi_yaw: 0.038325716806558004, dphi_add: -0.14258215816965886, bias: 0.17690544763266144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.865038347729965, inter_leg: 0.9706499996395341, stance_knee: 1.0117154976998028, swing_knee: 0.8105789134959612, stance_ankle: 1.0968582451067816, swing_ankle: 1.0092541005438571, hip_adduction: 0.8843314477464869}
    pd_gains:
      upper_body: {kp: 36.92348512363513, kd: 1.1376177391334321}
      inter_leg: {kp: 28.125072051887578, kd: 0.29697253190514666}
      stance_knee: {kp: 39.578030496162846, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8193628682658973, kd: 0.07052626190314118}
      stance_ankle: {kp: 34.532980676724705, kd: 0.3836227894432101}
      swing_ankle: {kp: 6.855386212341261, kd: 0.37972848117210745}
      hip_adduction: {kp: 15.388487991061607, kd: 1.019424742782092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055417207057129964, phi_a_st: -0.4141380430648116, dphi_b: -0.045338648370823534, dphi_k_st: 0.05507426765221612, dphi_k_sw: -0.00013261424200045968, dphi_a_st: 0.08549352707681494, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.056512399817357666, phi_k_st: 0.036249700079655396, phi_k_sw: -0.15035785030992097, phi_a_st: 0.15097574249082538, dphi_il: -0.26551912433906366, bias: 0.5367808095862105}
      stance_knee: {phi_k_st: -0.10319939177271117, dphi_k_st: 0.2288130662719855, bias: 0.07871307934153736}
      swing_knee: {phi_k_sw: 0.16387206932822582, dphi_k_sw: 0.04499965157850454, bias: -0.14745151377702467}
      stance_ankle: {phi_b: -0.06509238386414803, phi_k_st: -0.006640497488059635, phi_a_st: 0.1536021454382834, phi_a_sw: 0.10994608244049577, dphi_t_st: -0.005541263183103027, dphi_il: -0.01077390164524239, dphi_k_st: -0.0502698650077673, dphi_a_st: 0.011605192337994577, dphi_a_sw: 0.019754206550953213, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.019924620678972854, dphi_a_sw: -0.11838383030958087, bias: 0.07099700968318341}
      hip_adduction: {phi_a_st: 0.14648529521999232, dphi_a_st: -0.06461126936386852, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.18640722153471256, dphi_roll: 0.24085366885643558, dphi_yaw: 0.03964941538139558, dphi_add: -0.13179503376853144, bias: 0.17789564125313304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166755838693276, inter_leg: 0.9683549996455574, stance_knee: 0.9951831606044927, swing_knee: 0.8223592164371542, stance_ankle: 1.0849795347420248, swing_ankle: 1.005197718295046, hip_adduction: 0.8913470652180464}
    pd_gains:
      upper_body: {kp: 36.89870412538566, kd: 1.1389346273442644}
      inter_leg: {kp: 28.098685085253603, kd: 0.3182041541036528}
      stance_knee: {kp: 39.54370528188656, kd: 1.2695981236729876}
      swing_knee: {kp: 2.799303451513912, kd: 0.06143195668962483}
      stance_ankle: {kp: 34.48042702675346, kd: 0.3721196862718443}
      swing_ankle: {kp: 6.822363203849242, kd: 0.36803842548520566}
      hip_adduction: {kp: 15.420489227567622, kd: 1.0263882776523032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05417031813237151, phi_a_st: -0.44839238289561334, dphi_b: -0.021247804681142693, dphi_k_st: 0.03223668117574592, dphi_k_sw: 0.006513269945692045, dphi_a_st: 0.08578776639673659, bias: -0.49848459592501143}
      inter_leg: {phi_t_st: 0.025675822298776983, phi_il: 0.0466362714178569, phi_k_st: 0.044791217244828006, phi_k_sw: -0.18611426544618967, phi_a_st: 0.14439076479338284, dphi_il: -0.2682280701853276, bias: 0.5362767476725181}
      stance_knee: {phi_k_st: -0.1020250441668358, dphi_k_st: 0.22097555405869432, bias: 0.0782357772418075}
      swing_knee: {phi_k_sw: 0.14485991459379494, dphi_k_sw: 0.04604471057015375, bias: -0.15256500974585674}
      stance_ankle: {phi_b: -0.0720083918542931, phi_k_st: -0.006339472356599376, phi_a_st: 0.1377833484543285, phi_a_sw: 0.11520420541858684, dphi_t_st: -0.021021764027705392, dphi_il: -0.008956961724199127, dphi_k_st: -0.053829057093804845, dphi_a_st: -0.005680379374961907, dphi_a_sw: 0.04366720570538834, bias: -0.5749189439947311}
      swing_ankle: {phi_a_sw: 0.04756225718576216, dphi_a_sw: -0.13272307585675133, bias: 0.09059626765722574}
      hip_adduction: {phi_a_st: 0.1958059287938374, dphi_a_st: -0.07932222004535944, phi_roll: 0.053296258669106075, phi_yaw: -0.1013528391130333, phi_add: 0.15585774804395694, dphi_roll: 0.22398647640780453, dphi_yaw: 0.057185886833304986, dphi_add: -0.15485782198760573, bias: 0.17687548590011287}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8824912835474753, inter_leg: 0.9865566021122257, stance_knee: 1.006281027849369, swing_knee: 0.8187183201707516, stance_ankle: 1.0982274861868646, swing_ankle: 1.0033770849175512, hip_adduction: 0.8922001089227647}
    pd_gains:
      upper_body: {kp: 36.9047711620277, kd: 1.1491752805165034}
      inter_leg: {kp: 28.110188327137667, kd: 0.281337297306402}
      stance_knee: {kp: 39.57418458664536, kd: 1.2650746104406227}
      swing_knee: {kp: 2.81848338376092, kd: 0.06479561813405617}
      stance_ankle: {kp: 34.47632863606716, kd: 0.38036219243709346}
      swing_ankle: {kp: 6.822179525309475, kd: 0.3953821908097486}
      hip_adduction: {kp: 15.42157807797608, kd: 1.062898316975117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.044845728679061225, phi_a_st: -0.42415260067181804, dphi_b: -0.042101414957671966, dphi_k_st: 0.06001716801174241, dphi_k_sw: -0.006314956542434824, dphi_a_st: 0.07878617324499082, bias: -0.517133468693507}
      inter_leg: {phi_t_st: 0.013117380904197302, phi_il: 0.05925516738551552, phi_k_st: 0.043394617840367425, phi_k_sw: -0.15475630927391293, phi_a_st: 0.13815311155073376, dphi_il: -0.26027322433714917, bias: 0.5224650948761235}
      stance_knee: {phi_k_st: -0.10167301608041203, dphi_k_st: 0.22573591492700584, bias: 0.09350417791418354}
      swing_knee: {phi_k_sw: 0.1713286410491447, dphi_k_sw: 0.027839191308262762, bias: -0.17156407277386074}
      stance_ankle: {phi_b: -0.06716212395002916, phi_k_st: -0.018350485755673735, phi_a_st: 0.15205342189522886, phi_a_sw: 0.10261796964211865, dphi_t_st: -0.0028914847642908708, dphi_il: -0.005555631225653455, dphi_k_st: -0.04916313448906636, dphi_a_st: -0.004970855015664842, dphi_a_sw: 0.013400737338924888, bias: -0.5664028172385035}
      swing_ankle: {phi_a_sw: 0.050390357344250535, dphi_a_sw: -0.11907315077239006, bias: 0.07008285227126822}
      hip_adduction: {phi_a_st: 0.18542506851902843, dphi_a_st: -0.07389447749952772, phi_roll: 0.06631837354773783, phi_yaw: -0.11024963143404365, phi_add: 0.16545193194252622, dphi_roll: 0.23437239548773697, dphi_yaw: 0.055669063885858586, dphi_add: -0.13668409653644623, bias: 0.1881262937408244}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9030303391551324, inter_leg: 0.9368915803635828, stance_knee: 0.9852660273588668, swing_knee: 0.8209004497569041, stance_ankle: 1.0750853460052912, swing_ankle: 1.0005660927839064, hip_adduction: 0.9022879795317494}
    pd_gains:
      upper_body: {kp: 36.89323430519539, kd: 1.0347151702791144}
      inter_leg: {kp: 28.096538541511105, kd: 0.2515679950238226}
      stance_knee: {kp: 39.527828794155745, kd: 1.2581731730042778}
      swing_knee: {kp: 2.7641426670106024, kd: 0.05797262626022303}
      stance_ankle: {kp: 34.48947185495761, kd: 0.3671846773848494}
      swing_ankle: {kp: 6.814645978875747, kd: 0.3938264262894245}
      hip_adduction: {kp: 15.418838946792373, kd: 1.022881676429232}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.049730854387235505, phi_a_st: -0.4480058039151312, dphi_b: -0.04952329123902465, dphi_k_st: 0.05985404190550895, dphi_k_sw: 0.007925245847134294, dphi_a_st: 0.09246398538105255, bias: -0.5204949343321917}
      inter_leg: {phi_t_st: 0.012943263512365874, phi_il: 0.05950928274519144, phi_k_st: 0.02831159551861555, phi_k_sw: -0.13807926571171536, phi_a_st: 0.14261188672888314, dphi_il: -0.2594595680914908, bias: 0.5338437498458548}
      stance_knee: {phi_k_st: -0.09114762957847354, dphi_k_st: 0.25075815843158444, bias: 0.07853647953956402}
      swing_knee: {phi_k_sw: 0.13245075902107917, dphi_k_sw: 0.01849885724786317, bias: -0.14154974140771395}
      stance_ankle: {phi_b: -0.09204559677675775, phi_k_st: -0.014981701422126882, phi_a_st: 0.14894295122583842, phi_a_sw: 0.1095808832796298, dphi_t_st: -0.02041278851377313, dphi_il: -0.007171529024883987, dphi_k_st: -0.11995382961701323, dphi_a_st: -0.00649768493101341, dphi_a_sw: 0.024796533867490568, bias: -0.6120208541646276}
      swing_ankle: {phi_a_sw: 0.08810949675690775, dphi_a_sw: -0.1372341987588551, bias: 0.07098412189106507}
      hip_adduction: {phi_a_st: 0.11849087412322852, dphi_a_st: -0.04959003860062948, phi_roll: 0.06507174850458342, phi_yaw: -0.07700380666063533, phi_add: 0.18422400958551607, dphi_roll: 0.22715864568000257, dphi_yaw: 0.08564045514929722, dphi_add: -0.14935659723375763, bias: 0.1517133402156865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9129619547909424, inter_leg: 0.9658504032171067, stance_knee: 1.0075869871956245, swing_knee: 0.7956873709325553, stance_ankle: 1.0798056937985558, swing_ankle: 1.0129281159956662, hip_adduction: 0.8710327278228543}
    pd_gains:
      upper_body: {kp: 36.90577772943775, kd: 1.1104169094152365}
      inter_leg: {kp: 28.127542062718867, kd: 0.2864544228935202}
      stance_knee: {kp: 39.58414096845993, kd: 1.267721559151899}
      swing_knee: {kp: 2.795892512391585, kd: 0.050619565966583235}
      stance_ankle: {kp: 34.51908528629802, kd: 0.38108904627413226}
      swing_ankle: {kp: 6.834434191701797, kd: 0.3841036482435317}
      hip_adduction: {kp: 15.421796349812544, kd: 1.049003547217389}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05824038962129327, phi_a_st: -0.4076309244276388, dphi_b: -0.04200026006724216, dphi_k_st: 0.07726927117996533, dphi_k_sw: 0.0029346638769869463, dphi_a_st: 0.08800932541050055, bias: -0.5032212806114622}
      inter_leg: {phi_t_st: 0.021020148421068575, phi_il: 0.023168582083988466, phi_k_st: 0.03380703440556095, phi_k_sw: -0.16758125442236843, phi_a_st: 0.11719144607005608, dphi_il: -0.27137682110925043, bias: 0.5479837293152867}
      stance_knee: {phi_k_st: -0.09106762799745606, dphi_k_st: 0.22743349631103352, bias: 0.0815427304155321}
      swing_knee: {phi_k_sw: 0.18555146712434317, dphi_k_sw: 0.04006736722798721, bias: -0.1832706951941426}
      stance_ankle: {phi_b: -0.10885165576970757, phi_k_st: -0.005331849495867422, phi_a_st: 0.17889380754605452, phi_a_sw: 0.13818679446860377, dphi_t_st: -0.0044479160228433744, dphi_il: 0.017514709465694743, dphi_k_st: -0.07875926332441449, dphi_a_st: -0.0007944620873843386, dphi_a_sw: 0.009547366077131535, bias: -0.5804751747074273}
      swing_ankle: {phi_a_sw: 0.06101866970811119, dphi_a_sw: -0.1256744755713827, bias: 0.0860563209583914}
      hip_adduction: {phi_a_st: 0.13510084782377493, dphi_a_st: -0.055555562890640765, phi_roll: 0.04229747944771484, phi_yaw: -0.09313627699074253, phi_add: 0.19333172880256783, dphi_roll: 0.21369942586039106, dphi_yaw: 0.07869417054763558, dphi_add: -0.12643159520098973, bias: 0.1941859563853429}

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
    learning_rates: {upper_body: 0.8298348806712241, inter_leg: 0.9671498688017048, stance_knee: 0.9753096986659392, swing_knee: 0.8240620314885837, stance_ankle: 1.0773755332252417, swing_ankle: 1.0123420903659897, hip_adduction: 0.8385259550626282}
    pd_gains:
      upper_body: {kp: 36.92173943901486, kd: 1.141188625495099}
      inter_leg: {kp: 28.09936802119442, kd: 0.2693184345225881}
      stance_knee: {kp: 39.56045826536812, kd: 1.307238514556505}
      swing_knee: {kp: 2.766486597950988, kd: 0.0736339729972149}
      stance_ankle: {kp: 34.456696298050396, kd: 0.3886125868031979}
      swing_ankle: {kp: 6.880515576806488, kd: 0.366896858012591}
      hip_adduction: {kp: 15.393538270484614, kd: 1.034976786172274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05080550951149702, phi_a_st: -0.4299327412247811, dphi_b: -0.03706716765391898, dphi_k_st: 0.047067909148468166, dphi_k_sw: 0.0035921567990511273, dphi_a_st: 0.06610012657649257, bias: -0.49490432053253247}
      inter_leg: {phi_t_st: 0.03826437695845405, phi_il: 0.04452688819381671, phi_k_st: 0.03559193054412616, phi_k_sw: -0.15858369970144787, phi_a_st: 0.14530954031534785, dphi_il: -0.2609549971908767, bias: 0.5138260290176512}
      stance_knee: {phi_k_st: -0.05868212085495465, dphi_k_st: 0.21314550348863717, bias: 0.06548007110282006}
      swing_knee: {phi_k_sw: 0.15405453584940318, dphi_k_sw: 0.03459251641995718, bias: -0.1471772629529877}
      stance_ankle: {phi_b: -0.049669303685582665, phi_k_st: -0.008581279837932684, phi_a_st: 0.1519828844352795, phi_a_sw: 0.1431982980841729, dphi_t_st: -0.012953520255226662, dphi_il: 0.004320504996867244, dphi_k_st: -0.13476616164952468, dphi_a_st: 0.015259607340879848, dphi_a_sw: 0.031670683182512545, bias: -0.5630922741241705}
      swing_ankle: {phi_a_sw: 0.03990306599479567, dphi_a_sw: -0.11798593748910839, bias: 0.09197488587979931}
      hip_adduction: {phi_a_st: 0.15217887906305877, dphi_a_st: -0.0676171794242383, phi_roll: 0.04622869063160202, phi_yaw: -0.10410165135923297, phi_add: 0.18227943639023692, dphi_roll: 0.23463222634552236, dphi_yaw: 0.055702400412413804, dphi_add: -0.12882904206643417, bias: 0.1772181026391008}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8760753584988176, inter_leg: 0.9549079114860515, stance_knee: 0.9936415637533912, swing_knee: 0.8081459093255716, stance_ankle: 1.0748264632816047, swing_ankle: 1.0092501985296018, hip_adduction: 0.8227015459577576}
    pd_gains:
      upper_body: {kp: 36.9108789341961, kd: 1.049899211157248}
      inter_leg: {kp: 28.091620754738344, kd: 0.2864674120223742}
      stance_knee: {kp: 39.5708346553373, kd: 1.303959645304061}
      swing_knee: {kp: 2.770971605740215, kd: 0.06635515351327474}
      stance_ankle: {kp: 34.4947301250027, kd: 0.407415600047164}
      swing_ankle: {kp: 6.848351877988721, kd: 0.3530237573118102}
      hip_adduction: {kp: 15.412577536079135, kd: 1.0481820247405078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04755205014141696, phi_a_st: -0.43096684716668776, dphi_b: -0.016735172369549117, dphi_k_st: 0.09201073884740639, dphi_k_sw: 0.001392176633387075, dphi_a_st: 0.07806886475508958, bias: -0.4945794092993742}
      inter_leg: {phi_t_st: 0.030162216653686458, phi_il: 0.05838612561798057, phi_k_st: 0.026030123450292778, phi_k_sw: -0.16556517861732065, phi_a_st: 0.13851574223828073, dphi_il: -0.2500417642908913, bias: 0.5354639537680291}
      stance_knee: {phi_k_st: -0.07644008036061198, dphi_k_st: 0.2166185051052387, bias: 0.08057254730126787}
      swing_knee: {phi_k_sw: 0.15202042465314175, dphi_k_sw: 0.05239305502136844, bias: -0.1837542888171914}
      stance_ankle: {phi_b: -0.06968991860045633, phi_k_st: -0.005474711530903814, phi_a_st: 0.17078388297132557, phi_a_sw: 0.11884811932322019, dphi_t_st: -0.002671323676506175, dphi_il: -0.021581121045112128, dphi_k_st: -0.14583907403907168, dphi_a_st: 0.012032944122619064, dphi_a_sw: 0.002825150131859206, bias: -0.586818922979992}
      swing_ankle: {phi_a_sw: 0.026077813529384798, dphi_a_sw: -0.1345919451031396, bias: 0.06610288378747217}
      hip_adduction: {phi_a_st: 0.1679409936130585, dphi_a_st: -0.056190240222278295, phi_roll: 0.06197399104333978, phi_yaw: -0.11176826010756363, phi_add: 0.16600613840931028, dphi_roll: 0.2331968213176639, dphi_yaw: 0.07439023658539051, dphi_add: -0.12270020504417899, bias: 0.1652279075341829}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8610244820857609, inter_leg: 0.9704229304686355, stance_knee: 0.9878401115740223, swing_knee: 0.8081615440559449, stance_ankle: 1.0782200445401537, swing_ankle: 1.0381165500198786, hip_adduction: 0.8852467609855426}
    pd_gains:
      upper_body: {kp: 36.898442010599176, kd: 1.1314968037001814}
      inter_leg: {kp: 28.115679038543988, kd: 0.30339960272456035}
      stance_knee: {kp: 39.58109257172098, kd: 1.31952298553748}
      swing_knee: {kp: 2.790395439601886, kd: 0.06330308492839663}
      stance_ankle: {kp: 34.47619023801346, kd: 0.3816168654166178}
      swing_ankle: {kp: 6.81936153346606, kd: 0.3724688611093266}
      hip_adduction: {kp: 15.417468240151619, kd: 1.025899930448177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06569919097503671, phi_a_st: -0.44424694434551737, dphi_b: -0.028509667272911772, dphi_k_st: 0.05842394473427479, dphi_k_sw: 0.0025755242209752303, dphi_a_st: 0.06423049338283865, bias: -0.4909510880341089}
      inter_leg: {phi_t_st: 0.03198494504507362, phi_il: 0.04711575358184338, phi_k_st: 0.028446985926137147, phi_k_sw: -0.153182951775796, phi_a_st: 0.14844733114399064, dphi_il: -0.2483527691947176, bias: 0.5460111052279358}
      stance_knee: {phi_k_st: -0.08144951273952743, dphi_k_st: 0.22756426044939929, bias: 0.05923387703950074}
      swing_knee: {phi_k_sw: 0.1483962154936725, dphi_k_sw: 0.060345170129349354, bias: -0.1419163564925127}
      stance_ankle: {phi_b: -0.05924531754669503, phi_k_st: -0.008001967242567909, phi_a_st: 0.15152879377966982, phi_a_sw: 0.10393475597540212, dphi_t_st: 0.04528825175904374, dphi_il: -0.011701769069701192, dphi_k_st: -0.11430094853584533, dphi_a_st: 0.011514795249241745, dphi_a_sw: 0.024330185533973592, bias: -0.5474165153319328}
      swing_ankle: {phi_a_sw: 0.055808142182560624, dphi_a_sw: -0.11918521344464297, bias: 0.08032500804115321}
      hip_adduction: {phi_a_st: 0.1953983317514731, dphi_a_st: -0.0759141304221583, phi_roll: 0.04184745156024515, phi_yaw: -0.11388096884159402, phi_add: 0.19442802497404527, dphi_roll: 0.23277095968867353, dphi_yaw: 0.03538729892058881, dphi_add: -0.15677989866193368, bias: 0.1658302747508746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8384243704074414, inter_leg: 0.98128070021881, stance_knee: 0.9966280305183601, swing_knee: 0.8192032505511406, stance_ankle: 1.0830915640514966, swing_ankle: 1.0038111774880183, hip_adduction: 0.889845850558175}
    pd_gains:
      upper_body: {kp: 36.899751529128324, kd: 1.115868352127229}
      inter_leg: {kp: 28.103538154453844, kd: 0.3195005902359064}
      stance_knee: {kp: 39.576707907188485, kd: 1.2662570311799064}
      swing_knee: {kp: 2.8267023467591397, kd: 0.06573337701967925}
      stance_ankle: {kp: 34.498714441702845, kd: 0.3749470546252944}
      swing_ankle: {kp: 6.8197170305715495, kd: 0.3699673691564399}
      hip_adduction: {kp: 15.418407355999314, kd: 1.0239314410343927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04769617517699648, phi_a_st: -0.4487061944511741, dphi_b: -0.025122621791497934, dphi_k_st: 0.041448866174553796, dphi_k_sw: -0.015128020465283006, dphi_a_st: 0.09124927659820374, bias: -0.5098982815632445}
      inter_leg: {phi_t_st: 0.026555000817067843, phi_il: 0.04909937234773052, phi_k_st: 0.03646718822060432, phi_k_sw: -0.153918333490444, phi_a_st: 0.1322989733682081, dphi_il: -0.2547638927793078, bias: 0.5375160634043484}
      stance_knee: {phi_k_st: -0.10171077439225441, dphi_k_st: 0.2024963235402666, bias: 0.07364536614831646}
      swing_knee: {phi_k_sw: 0.17447895264979094, dphi_k_sw: 0.05185840743784804, bias: -0.14716575390697154}
      stance_ankle: {phi_b: -0.06330310569401695, phi_k_st: -0.015414366643417516, phi_a_st: 0.14755084480583175, phi_a_sw: 0.11035989354867283, dphi_t_st: -0.021019230351765457, dphi_il: 0.0023132088744725592, dphi_k_st: -0.06388631165742929, dphi_a_st: 0.0006061314525812461, dphi_a_sw: 0.016359767743746454, bias: -0.56746561247036}
      swing_ankle: {phi_a_sw: 0.03814322238891041, dphi_a_sw: -0.1285113442875645, bias: 0.06764345447719135}
      hip_adduction: {phi_a_st: 0.19424591636316627, dphi_a_st: -0.07787683183689281, phi_roll: 0.056023875665952495, phi_yaw: -0.10629937172127349, phi_add: 0.1612342535578645, dphi_roll: 0.2264512948049472, dphi_yaw: 0.058532089100540925, dphi_add: -0.15298716480748242, bias: 0.17531776994876444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8494272062812418, inter_leg: 0.9756919255282263, stance_knee: 0.9984500753652756, swing_knee: 0.8174814239796381, stance_ankle: 1.0843193133457885, swing_ankle: 1.014791047018776, hip_adduction: 0.8199135846810638}
    pd_gains:
      upper_body: {kp: 36.93981071759766, kd: 1.0670266293101236}
      inter_leg: {kp: 28.113797387594694, kd: 0.2954309000521501}
      stance_knee: {kp: 39.56359529609178, kd: 1.3119546792987373}
      swing_knee: {kp: 2.7728276887684156, kd: 0.07543290448963022}
      stance_ankle: {kp: 34.483963541737076, kd: 0.3893235030038675}
      swing_ankle: {kp: 6.870878504844652, kd: 0.37235808483997435}
      hip_adduction: {kp: 15.414978557691883, kd: 1.041043701411349}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.054480325757271054, phi_a_st: -0.42740339555475804, dphi_b: -0.02751301642276517, dphi_k_st: 0.07755015131543977, dphi_k_sw: -0.007338557561045808, dphi_a_st: 0.0929525392628344, bias: -0.5105213297788325}
      inter_leg: {phi_t_st: 0.038428975347331015, phi_il: 0.05836366331717, phi_k_st: 0.045443777611616956, phi_k_sw: -0.1423604037821739, phi_a_st: 0.14315880153847274, dphi_il: -0.2741483288393661, bias: 0.5150078638586871}
      stance_knee: {phi_k_st: -0.09301217988244694, dphi_k_st: 0.21098665103108524, bias: 0.08188544182598083}
      swing_knee: {phi_k_sw: 0.1448720577582278, dphi_k_sw: 0.0285881508989868, bias: -0.1415195982797934}
      stance_ankle: {phi_b: -0.07183465696390533, phi_k_st: -0.02578311208823393, phi_a_st: 0.1319117962751004, phi_a_sw: 0.11642800284678254, dphi_t_st: -0.02813988039010197, dphi_il: -0.006347314259562557, dphi_k_st: -0.057839062091268725, dphi_a_st: 0.00988570540825157, dphi_a_sw: 0.016742076094116872, bias: -0.5736817779854945}
      swing_ankle: {phi_a_sw: 0.036537215861312825, dphi_a_sw: -0.12547555172108601, bias: 0.08880297718339013}
      hip_adduction: {phi_a_st: 0.17810390767906864, dphi_a_st: -0.07573204160152677, phi_roll: 0.04357568753221986, phi_yaw: -0.10706055870343578, phi_add: 0.16057721812547812, dphi_roll: 0.23165224016693944, dphi_yaw: 0.06131938540001438, dphi_add: -0.1367293513895067, bias: 0.21877265000955362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.878005756977493, inter_leg: 0.9618848550943718, stance_knee: 0.9867981518720396, swing_knee: 0.811895049117093, stance_ankle: 1.0771724719074869, swing_ankle: 1.0060575125228128, hip_adduction: 0.9189789249096524}
    pd_gains:
      upper_body: {kp: 36.92433497825655, kd: 1.118447191921782}
      inter_leg: {kp: 28.104525641080595, kd: 0.31511756125216606}
      stance_knee: {kp: 39.581548834521975, kd: 1.3068284323646258}
      swing_knee: {kp: 2.80990554809987, kd: 0.06666856676132177}
      stance_ankle: {kp: 34.48601750183904, kd: 0.38745077583630877}
      swing_ankle: {kp: 6.871014009603661, kd: 0.3681305899356573}
      hip_adduction: {kp: 15.41784406079386, kd: 1.046270970707312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056865477279221234, phi_a_st: -0.43331326065533105, dphi_b: -0.07134433488756155, dphi_k_st: 0.125712692932986, dphi_k_sw: 0.005335407604850713, dphi_a_st: 0.09343263312300963, bias: -0.48754067706447546}
      inter_leg: {phi_t_st: 0.037113444604613036, phi_il: 0.056523853125931334, phi_k_st: 0.009895081168647171, phi_k_sw: -0.13743365382221484, phi_a_st: 0.11150836382865176, dphi_il: -0.22216762198231632, bias: 0.5317487490721451}
      stance_knee: {phi_k_st: -0.07599063765652526, dphi_k_st: 0.2123257799082284, bias: 0.06035280854983652}
      swing_knee: {phi_k_sw: 0.14692799626936356, dphi_k_sw: 0.056176976312461664, bias: -0.18786285408682166}
      stance_ankle: {phi_b: -0.06647872190089123, phi_k_st: -0.006381517763042193, phi_a_st: 0.1358681973105457, phi_a_sw: 0.12038052564435649, dphi_t_st: -0.007590035946070847, dphi_il: -0.002715400664686166, dphi_k_st: -0.14230210243203004, dphi_a_st: 0.008660262478706326, dphi_a_sw: 0.008730511591701974, bias: -0.5764091220467089}
      swing_ankle: {phi_a_sw: 0.02881817893228298, dphi_a_sw: -0.12977153199659908, bias: 0.06255178434534091}
      hip_adduction: {phi_a_st: 0.16785663989701002, dphi_a_st: -0.057110978129067805, phi_roll: 0.05393815188299945, phi_yaw: -0.1118054527607881, phi_add: 0.16576685346082418, dphi_roll: 0.20656428209586666, dphi_yaw: 0.07489403508440269, dphi_add: -0.12328719985092047, bias: 0.164468073278483}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8837349063566904, inter_leg: 0.9714808683612296, stance_knee: 0.9995579051631256, swing_knee: 0.813422652638063, stance_ankle: 1.0840129656044526, swing_ankle: 1.0026939703099447, hip_adduction: 0.8880039301702137}
    pd_gains:
      upper_body: {kp: 36.90541472216579, kd: 1.097741619363861}
      inter_leg: {kp: 28.11269453764322, kd: 0.291579225705126}
      stance_knee: {kp: 39.58721831879718, kd: 1.297638144482036}
      swing_knee: {kp: 2.799403614271584, kd: 0.07296891312880044}
      stance_ankle: {kp: 34.49037597062902, kd: 0.4218365781525059}
      swing_ankle: {kp: 6.822835762236663, kd: 0.3965230432298765}
      hip_adduction: {kp: 15.419104348246943, kd: 1.0505931177810948}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.07299438775955379, phi_a_st: -0.39607332341401463, dphi_b: -0.02045315261107617, dphi_k_st: 0.12320443807035099, dphi_k_sw: 0.011038835731289231, dphi_a_st: 0.07857002308980225, bias: -0.5087559507236726}
      inter_leg: {phi_t_st: 0.02280952602679181, phi_il: 0.0412981762783318, phi_k_st: 0.03747621609524162, phi_k_sw: -0.16044837206577803, phi_a_st: 0.13801122677797265, dphi_il: -0.22196578544183423, bias: 0.5415598626661235}
      stance_knee: {phi_k_st: -0.07547424253399657, dphi_k_st: 0.2073704889197345, bias: 0.09914883020897688}
      swing_knee: {phi_k_sw: 0.14561744066025203, dphi_k_sw: 0.06305345858408765, bias: -0.18888703278574523}
      stance_ankle: {phi_b: -0.06272198497677015, phi_k_st: 0.010340817995750864, phi_a_st: 0.15989671324621568, phi_a_sw: 0.152056897224244, dphi_t_st: 0.02634715773770751, dphi_il: -0.01630480451158409, dphi_k_st: -0.0508718571672533, dphi_a_st: 0.007395488496299633, dphi_a_sw: 0.017669867900165823, bias: -0.5632801459171402}
      swing_ankle: {phi_a_sw: 0.02936099791902131, dphi_a_sw: -0.1325521036173561, bias: 0.05849593585059824}
      hip_adduction: {phi_a_st: 0.16224541254446895, dphi_a_st: -0.0550525609191597, phi_roll: 0.07295544463143591, phi_yaw: -0.1148407089643857, phi_add: 0.17297253263303566, dphi_roll: 0.21150222385610024, dphi_yaw: 0.06811034813360864, dphi_add: -0.14104026399408756, bias: 0.1804042401161653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.851909595538993, inter_leg: 0.9693278544327085, stance_knee: 0.999491187662589, swing_knee: 0.8192053518132618, stance_ankle: 1.081668416354536, swing_ankle: 1.0178611589406241, hip_adduction: 0.8186639745505769}
    pd_gains:
      upper_body: {kp: 36.929664437925666, kd: 1.0674491965874988}
      inter_leg: {kp: 28.11043339013155, kd: 0.30464729037351784}
      stance_knee: {kp: 39.56848438658033, kd: 1.3068928622166045}
      swing_knee: {kp: 2.772257593606476, kd: 0.07516529812359726}
      stance_ankle: {kp: 34.47906941398336, kd: 0.3865486941536243}
      swing_ankle: {kp: 6.862753960999241, kd: 0.36286975352438683}
      hip_adduction: {kp: 15.422407263838132, kd: 1.034616409600077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.058833017107323006, phi_a_st: -0.43052445074496704, dphi_b: -0.028349081870570742, dphi_k_st: 0.08332991590727523, dphi_k_sw: -0.0008384701672449965, dphi_a_st: 0.08948250682995046, bias: -0.5122775751548615}
      inter_leg: {phi_t_st: 0.03576561386841689, phi_il: 0.05915115933609652, phi_k_st: 0.03499156690484358, phi_k_sw: -0.14361252433350552, phi_a_st: 0.14636702420918063, dphi_il: -0.2758491062195585, bias: 0.5132680845798819}
      stance_knee: {phi_k_st: -0.09585748918291544, dphi_k_st: 0.21026149232704755, bias: 0.08151168506535766}
      swing_knee: {phi_k_sw: 0.145497498528503, dphi_k_sw: 0.031100779813213207, bias: -0.1432854856168064}
      stance_ankle: {phi_b: -0.07030034311439128, phi_k_st: -0.02759581815961903, phi_a_st: 0.12845179156993422, phi_a_sw: 0.11325830956904852, dphi_t_st: -0.03369456847416392, dphi_il: -0.0013580851883072172, dphi_k_st: -0.04934709598160085, dphi_a_st: 0.006515664594721767, dphi_a_sw: 0.008839734167961088, bias: -0.5670722652223986}
      swing_ankle: {phi_a_sw: 0.03768260697091924, dphi_a_sw: -0.1261137426462525, bias: 0.095397174777793}
      hip_adduction: {phi_a_st: 0.1730232702663132, dphi_a_st: -0.07821887906876124, phi_roll: 0.04305762074383728, phi_yaw: -0.10342047871915494, phi_add: 0.1655473787458204, dphi_roll: 0.23082093308632531, dphi_yaw: 0.0661501912761098, dphi_add: -0.133470455808194, bias: 0.21788740238910892}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8627813999711683, inter_leg: 0.9638528230756784, stance_knee: 1.0204299715533123, swing_knee: 0.8153197470004314, stance_ankle: 1.1037953627940467, swing_ankle: 1.0226582414550858, hip_adduction: 0.894218916355941}
    pd_gains:
      upper_body: {kp: 36.9115226061493, kd: 1.1126867299236278}
      inter_leg: {kp: 28.12839390311006, kd: 0.2831001669852472}
      stance_knee: {kp: 39.58235233692299, kd: 1.2714083449138094}
      swing_knee: {kp: 2.8268603210935854, kd: 0.05598495156083222}
      stance_ankle: {kp: 34.53080172210304, kd: 0.3887125180897632}
      swing_ankle: {kp: 6.855815790016226, kd: 0.36823494213439595}
      hip_adduction: {kp: 15.41587691818808, kd: 1.0207703589912795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0673913220393897, phi_a_st: -0.4157672871731268, dphi_b: -0.04797356274080412, dphi_k_st: 0.04623049506666976, dphi_k_sw: -0.010439646232441833, dphi_a_st: 0.08823068644659791, bias: -0.5117902210951352}
      inter_leg: {phi_t_st: 0.023625107936070283, phi_il: 0.04695597860242019, phi_k_st: 0.043534316819698646, phi_k_sw: -0.1413237248038443, phi_a_st: 0.15611772315170933, dphi_il: -0.27385804194189606, bias: 0.529903798519515}
      stance_knee: {phi_k_st: -0.10552277702036918, dphi_k_st: 0.22890250087305417, bias: 0.07073063865756436}
      swing_knee: {phi_k_sw: 0.18130097335864734, dphi_k_sw: 0.04408868549496779, bias: -0.1644429569273577}
      stance_ankle: {phi_b: -0.06620413511665989, phi_k_st: -0.018256714734049523, phi_a_st: 0.15678146765125506, phi_a_sw: 0.10337149025999241, dphi_t_st: -0.002159531386187583, dphi_il: -0.03478962154267662, dphi_k_st: -0.04611349678792112, dphi_a_st: -0.005020016452219878, dphi_a_sw: 0.021537277870583904, bias: -0.5891287566995786}
      swing_ankle: {phi_a_sw: 0.06740451515082936, dphi_a_sw: -0.1365088194977246, bias: 0.07228512807055555}
      hip_adduction: {phi_a_st: 0.14376171552143452, dphi_a_st: -0.058227241887066794, phi_roll: 0.04356242998476947, phi_yaw: -0.10443534235470008, phi_add: 0.1877753722353378, dphi_roll: 0.21662487172982256, dphi_yaw: 0.04069329096196312, dphi_add: -0.13906003659893676, bias: 0.17463454137979723}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8311800603381594, inter_leg: 0.9603789652931572, stance_knee: 0.9750938709924936, swing_knee: 0.8191546118171893, stance_ankle: 1.089357315586868, swing_ankle: 1.0137401165992561, hip_adduction: 0.8187898364243305}
    pd_gains:
      upper_body: {kp: 36.92226963272321, kd: 1.0746879782137175}
      inter_leg: {kp: 28.085301254942355, kd: 0.28822430232680696}
      stance_knee: {kp: 39.565986839171636, kd: 1.3066286594614298}
      swing_knee: {kp: 2.7675361411966506, kd: 0.07316988421447601}
      stance_ankle: {kp: 34.48411963363656, kd: 0.38696742202686896}
      swing_ankle: {kp: 6.856295256940228, kd: 0.374351240666018}
      hip_adduction: {kp: 15.39880535881152, kd: 1.035695368136329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05196696542642937, phi_a_st: -0.4165255859319426, dphi_b: -0.037128466038348865, dphi_k_st: 0.07898184798925406, dphi_k_sw: 0.004451209629766359, dphi_a_st: 0.09220062826895328, bias: -0.5083966266668091}
      inter_leg: {phi_t_st: 0.0391509759760065, phi_il: 0.04493540163927301, phi_k_st: 0.02389810320636474, phi_k_sw: -0.16453919596400737, phi_a_st: 0.15869065221954254, dphi_il: -0.27007431021703293, bias: 0.5335604838806273}
      stance_knee: {phi_k_st: -0.0969785119425297, dphi_k_st: 0.210829629041476, bias: 0.08000917530288673}
      swing_knee: {phi_k_sw: 0.14963085903297693, dphi_k_sw: 0.028009413392738883, bias: -0.15003747242239113}
      stance_ankle: {phi_b: -0.043833981399686354, phi_k_st: -0.03215759198277923, phi_a_st: 0.1233981703084944, phi_a_sw: 0.15119055186746427, dphi_t_st: -0.009259346211449651, dphi_il: -0.004950077022838969, dphi_k_st: -0.06000135705854216, dphi_a_st: 0.00616553244389338, dphi_a_sw: 0.03195969621363501, bias: -0.565197860898627}
      swing_ankle: {phi_a_sw: 0.037390594918524284, dphi_a_sw: -0.15411589218361957, bias: 0.08595865912239438}
      hip_adduction: {phi_a_st: 0.13754360381809277, dphi_a_st: -0.09279241867141289, phi_roll: 0.04208303031135751, phi_yaw: -0.10251598398466046, phi_add: 0.1798983120241534, dphi_roll: 0.22298670085059455, dphi_yaw: 0.07100717939232318, dphi_add: -0.1353379541711509, bias: 0.21847195314876255}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8789616652405935, inter_leg: 0.9894290152836694, stance_knee: 0.9684915059664454, swing_knee: 0.8046748808135316, stance_ankle: 1.0999679409845082, swing_ankle: 1.015754422397326, hip_adduction: 0.8886621070222163}
    pd_gains:
      upper_body: {kp: 36.919016948418204, kd: 1.0675648735914085}
      inter_leg: {kp: 28.116515150504934, kd: 0.2966170838878007}
      stance_knee: {kp: 39.541699315952926, kd: 1.294891931848072}
      swing_knee: {kp: 2.7984710400050354, kd: 0.05825192435108613}
      stance_ankle: {kp: 34.52568493854864, kd: 0.38824586343712436}
      swing_ankle: {kp: 6.813944212765448, kd: 0.38394741547896427}
      hip_adduction: {kp: 15.42505133046498, kd: 1.057938172140945}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05463052714602897, phi_a_st: -0.4393880709232181, dphi_b: -0.031142878935834666, dphi_k_st: 0.1360175515051608, dphi_k_sw: -0.013194066048062204, dphi_a_st: 0.09383743641881863, bias: -0.49593869380824557}
      inter_leg: {phi_t_st: 0.07115818970668329, phi_il: 0.05177621658101663, phi_k_st: 0.04364754016766799, phi_k_sw: -0.13697186701067354, phi_a_st: 0.1409766326567221, dphi_il: -0.2588251177625191, bias: 0.5219852612122935}
      stance_knee: {phi_k_st: -0.07248932677311756, dphi_k_st: 0.21591125662014718, bias: 0.05720764167566327}
      swing_knee: {phi_k_sw: 0.14936932119774327, dphi_k_sw: 0.030769487861061977, bias: -0.1301967777918719}
      stance_ankle: {phi_b: -0.06611491040306895, phi_k_st: -0.011094722310602972, phi_a_st: 0.13857842882309507, phi_a_sw: 0.1065840846167551, dphi_t_st: -0.021949757832937712, dphi_il: 0.012047390701262303, dphi_k_st: -0.05515612190774895, dphi_a_st: 0.016837399475838108, dphi_a_sw: 0.011057427733796124, bias: -0.5757007946795549}
      swing_ankle: {phi_a_sw: 0.018890056999636376, dphi_a_sw: -0.14393300411659446, bias: 0.0777471547837729}
      hip_adduction: {phi_a_st: 0.17013427170955714, dphi_a_st: -0.08342885396902364, phi_roll: 0.07634066046951064, phi_yaw: -0.083326921245058, phi_add: 0.17047692840781156, dphi_roll: 0.24901306960991598, dphi_yaw: 0.07052002357476649, dphi_add: -0.13224977630649593, bias: 0.19369858838262216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9067180701734405, inter_leg: 0.9475560990098196, stance_knee: 0.9704311150483125, swing_knee: 0.8205562016938062, stance_ankle: 1.0785961252449436, swing_ankle: 1.0092541005438571, hip_adduction: 0.8796649641821701}
    pd_gains:
      upper_body: {kp: 36.902450878868486, kd: 1.1508071078957702}
      inter_leg: {kp: 28.105030121043026, kd: 0.29697253190514666}
      stance_knee: {kp: 39.58228189270023, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8002576282684326, kd: 0.07052626190314118}
      stance_ankle: {kp: 34.50264215878639, kd: 0.3790331721567877}
      swing_ankle: {kp: 6.840325969927516, kd: 0.3821242205250137}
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
      upper_body: {phi_b: 0.05614088982886298, phi_a_st: -0.38386631027260654, dphi_b: -0.02276866002837464, dphi_k_st: 0.13004198247716478, dphi_k_sw: 0.008281590903325625, dphi_a_st: 0.06379109522167302, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.023549054910540122, phi_il: 0.045036123802155485, phi_k_st: 0.03572248911448624, phi_k_sw: -0.17150188077292372, phi_a_st: 0.13693767648115376, dphi_il: -0.26551912433906366, bias: 0.5464952458840706}
      stance_knee: {phi_k_st: -0.0955841255352983, dphi_k_st: 0.2254985092167369, bias: 0.07784525946966074}
      swing_knee: {phi_k_sw: 0.16387206932822582, dphi_k_sw: 0.03763994391831965, bias: -0.17928595205457662}
      stance_ankle: {phi_b: -0.05610797933717136, phi_k_st: -0.0046516318079903125, phi_a_st: 0.18691380889541978, phi_a_sw: 0.10994608244049577, dphi_t_st: -0.012217191839099103, dphi_il: 0.009946938890094235, dphi_k_st: -0.07612632164993798, dphi_a_st: 0.011605192337994577, dphi_a_sw: 0.03840997684270464, bias: -0.5786808602740134}
      swing_ankle: {phi_a_sw: 0.08347161301040645, dphi_a_sw: -0.1286617789380789, bias: 0.07769380651290343}
      hip_adduction: {phi_a_st: 0.13015768633072428, dphi_a_st: -0.053190657550945514, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.1592888181397741, dphi_roll: 0.24085366885643558, dphi_yaw: 0.08461387574365367, dphi_add: -0.14531246981933366, bias: 0.17789564125313304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089567901460726, inter_leg: 0.9786649519070449, stance_knee: 0.9932617309050741, swing_knee: 0.8226589451083252, stance_ankle: 1.0907695661697154, swing_ankle: 1.0024197565902482, hip_adduction: 0.8892718092648105}
    pd_gains:
      upper_body: {kp: 36.90920642400475, kd: 1.1432091168195095}
      inter_leg: {kp: 28.104820316075973, kd: 0.31318950291740444}
      stance_knee: {kp: 39.53190855256568, kd: 1.2739694237638703}
      swing_knee: {kp: 2.7966575345886993, kd: 0.06557552038866829}
      stance_ankle: {kp: 34.475571569972445, kd: 0.38871300698349504}
      swing_ankle: {kp: 6.818756570912556, kd: 0.3668005180510459}
      hip_adduction: {kp: 15.420246230318691, kd: 1.02069746032637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06137472975818954, phi_a_st: -0.45156305070699787, dphi_b: -0.02517078412774574, dphi_k_st: 0.043627359213818225, dphi_k_sw: 0.009580769091663749, dphi_a_st: 0.08724414191780688, bias: -0.49667027043858}
      inter_leg: {phi_t_st: 0.02271534108862376, phi_il: 0.03860997728579779, phi_k_st: 0.038991055372482666, phi_k_sw: -0.18281253692870442, phi_a_st: 0.15467478193917436, dphi_il: -0.251788354182038, bias: 0.5376843709317944}
      stance_knee: {phi_k_st: -0.09273360539712458, dphi_k_st: 0.24711759545891615, bias: 0.07789011858371793}
      swing_knee: {phi_k_sw: 0.14655370179540103, dphi_k_sw: 0.04634915578949623, bias: -0.15141005547256697}
      stance_ankle: {phi_b: -0.06322794183827744, phi_k_st: -0.016314210411016765, phi_a_st: 0.14602471488173785, phi_a_sw: 0.11206804137693528, dphi_t_st: -0.026214368723891584, dphi_il: -0.010943435520535748, dphi_k_st: -0.059293236434257074, dphi_a_st: -0.007967581868294715, dphi_a_sw: 0.050720976440590315, bias: -0.5709465636539156}
      swing_ankle: {phi_a_sw: 0.05264983431747007, dphi_a_sw: -0.13545295368502686, bias: 0.08432596717110535}
      hip_adduction: {phi_a_st: 0.19569749935410177, dphi_a_st: -0.08385564619878878, phi_roll: 0.06244683953717164, phi_yaw: -0.09665287210106668, phi_add: 0.16569635791246617, dphi_roll: 0.21826137401874954, dphi_yaw: 0.06219182923509401, dphi_add: -0.14824686663882677, bias: 0.1709850030669869}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9152767337831189, inter_leg: 0.977339563864982, stance_knee: 0.9921648048160836, swing_knee: 0.8167635435345314, stance_ankle: 1.0812189737728943, swing_ankle: 1.0284486768619705, hip_adduction: 0.8812313142777544}
    pd_gains:
      upper_body: {kp: 36.900560602632126, kd: 1.1038936718407344}
      inter_leg: {kp: 28.096441809467983, kd: 0.2784631910049305}
      stance_knee: {kp: 39.52426028548221, kd: 1.2982332424740406}
      swing_knee: {kp: 2.79198483350465, kd: 0.0696698215094706}
      stance_ankle: {kp: 34.48476311913882, kd: 0.41096106402661}
      swing_ankle: {kp: 6.846659487171636, kd: 0.3826615190590441}
      hip_adduction: {kp: 15.410303926909926, kd: 1.0466261331932918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.06033252637736078, phi_a_st: -0.3782839448424754, dphi_b: -0.019629228315821368, dphi_k_st: 0.05628668413473347, dphi_k_sw: 0.0046746358362819455, dphi_a_st: 0.06394335325131018, bias: -0.49301298076840006}
      inter_leg: {phi_t_st: 0.031315466239037366, phi_il: 0.04823537207902095, phi_k_st: 0.03268184866386097, phi_k_sw: -0.1733164743309987, phi_a_st: 0.10857732447553302, dphi_il: -0.25752278953326957, bias: 0.5506209462752645}
      stance_knee: {phi_k_st: -0.0939107992183537, dphi_k_st: 0.21238938675437938, bias: 0.07135572517774628}
      swing_knee: {phi_k_sw: 0.13980958275871366, dphi_k_sw: 0.06101064816475145, bias: -0.1989441063969693}
      stance_ankle: {phi_b: -0.07124858354462502, phi_k_st: 0.00035074951192400755, phi_a_st: 0.1574312400743418, phi_a_sw: 0.15266278178823042, dphi_t_st: 0.005730882933610812, dphi_il: 0.009721287593342353, dphi_k_st: -0.06612318133672714, dphi_a_st: -0.005098236568826041, dphi_a_sw: -0.003916265716481066, bias: -0.5730634144463778}
      swing_ankle: {phi_a_sw: 0.0825019105006508, dphi_a_sw: -0.13370353673882268, bias: 0.08485230440101622}
      hip_adduction: {phi_a_st: 0.1267383416808482, dphi_a_st: -0.044523941781452456, phi_roll: 0.07197131264007298, phi_yaw: -0.11079628636412416, phi_add: 0.1558458781625009, dphi_roll: 0.22210983796195166, dphi_yaw: 0.06772100928752431, dphi_add: -0.1419764120491511, bias: 0.16732310216268473}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8344606180741758, inter_leg: 0.9706499996395341, stance_knee: 1.0117154976998028, swing_knee: 0.8098506208280226, stance_ankle: 1.0759671969714326, swing_ankle: 1.0178610484662018, hip_adduction: 0.9071163300536534}
    pd_gains:
      upper_body: {kp: 36.91248271179276, kd: 1.1153499862539349}
      inter_leg: {kp: 28.125072051887578, kd: 0.25405957736751944}
      stance_knee: {kp: 39.529594947064425, kd: 1.2706759960945395}
      swing_knee: {kp: 2.8193628682658973, kd: 0.06611673773998356}
      stance_ankle: {kp: 34.50102292675649, kd: 0.3983159903143081}
      swing_ankle: {kp: 6.826190480630797, kd: 0.3977216743420016}
      hip_adduction: {kp: 15.412009001878776, kd: 1.0401528584561908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0540811670625072, phi_a_st: -0.4141380430648116, dphi_b: -0.045338648370823534, dphi_k_st: 0.06179927479049824, dphi_k_sw: 0.0047144132997763545, dphi_a_st: 0.09038858228113791, bias: -0.5123340258728741}
      inter_leg: {phi_t_st: 0.027502725801246835, phi_il: 0.06581313314402107, phi_k_st: 0.036249700079655396, phi_k_sw: -0.13908722362558676, phi_a_st: 0.15097574249082538, dphi_il: -0.25507626094866903, bias: 0.519776803004628}
      stance_knee: {phi_k_st: -0.10319939177271117, dphi_k_st: 0.25030726124655217, bias: 0.07871307934153736}
      swing_knee: {phi_k_sw: 0.1781700064072264, dphi_k_sw: 0.04499965157850454, bias: -0.1653793195911534}
      stance_ankle: {phi_b: -0.09472399103449088, phi_k_st: -0.006640497488059635, phi_a_st: 0.184421611064282, phi_a_sw: 0.15017715177293878, dphi_t_st: -0.005181577722989649, dphi_il: -0.0256187362652054, dphi_k_st: -0.0502698650077673, dphi_a_st: -0.011233007212608758, dphi_a_sw: 0.019754206550953213, bias: -0.608093588596805}
      swing_ankle: {phi_a_sw: 0.05749079476534293, dphi_a_sw: -0.11942150335013069, bias: 0.07603910348368172}
      hip_adduction: {phi_a_st: 0.12288198991503381, dphi_a_st: -0.06461126936386852, phi_roll: 0.042312647035599796, phi_yaw: -0.07958388334707399, phi_add: 0.18779907419895323, dphi_roll: 0.21850608373699842, dphi_yaw: 0.08423163041630509, dphi_add: -0.1491025710847588, bias: 0.15194456832139386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8400553953801874, inter_leg: 0.9668518365614325, stance_knee: 0.9668788535885937, swing_knee: 0.8094487572721466, stance_ankle: 1.0837564108318012, swing_ankle: 1.00974606401821, hip_adduction: 0.8859690252966775}
    pd_gains:
      upper_body: {kp: 36.91291760119949, kd: 1.0586521103662423}
      inter_leg: {kp: 28.101780699048778, kd: 0.2714477187373523}
      stance_knee: {kp: 39.5585723194634, kd: 1.3096220480246057}
      swing_knee: {kp: 2.7680752530537136, kd: 0.07140696840260065}
      stance_ankle: {kp: 34.48351407084536, kd: 0.3807066024134524}
      swing_ankle: {kp: 6.880247505222768, kd: 0.3652750580163616}
      hip_adduction: {kp: 15.40040746384353, kd: 1.0331774047037732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0547455385065663, phi_a_st: -0.46112421392588493, dphi_b: -0.03521515845170364, dphi_k_st: 0.07100360898561457, dphi_k_sw: 0.004093082203275086, dphi_a_st: 0.06776078585797667, bias: -0.5071226511954378}
      inter_leg: {phi_t_st: 0.04526587335855922, phi_il: 0.05006792858039967, phi_k_st: 0.014167676139736272, phi_k_sw: -0.16550355099275765, phi_a_st: 0.15508564010650708, dphi_il: -0.2619357453440693, bias: 0.5305188347100691}
      stance_knee: {phi_k_st: -0.06450414304716064, dphi_k_st: 0.24240045347271733, bias: 0.06969198610189706}
      swing_knee: {phi_k_sw: 0.15137468688441078, dphi_k_sw: 0.03049736591856217, bias: -0.16107721339998465}
      stance_ankle: {phi_b: -0.05394730144348843, phi_k_st: -0.013382058868783048, phi_a_st: 0.15376583100895574, phi_a_sw: 0.15552166422053632, dphi_t_st: 0.000811993555010587, dphi_il: 0.015380910523443566, dphi_k_st: -0.16005508030577464, dphi_a_st: 0.004001379965648538, dphi_a_sw: 0.043902004469995, bias: -0.5649172480847972}
      swing_ankle: {phi_a_sw: 0.023402484340464026, dphi_a_sw: -0.11023767472751037, bias: 0.09266742812728918}
      hip_adduction: {phi_a_st: 0.1536223813413254, dphi_a_st: -0.07179877486198827, phi_roll: 0.04292436152077805, phi_yaw: -0.10912323894482309, phi_add: 0.17728270822020845, dphi_roll: 0.23554748834496425, dphi_yaw: 0.06946471396184943, dphi_add: -0.12913325134910345, bias: 0.17721230105519772}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8380359720680118, inter_leg: 0.9517044322873431, stance_knee: 0.9850456786043855, swing_knee: 0.8200323445834219, stance_ankle: 1.0853354944563933, swing_ankle: 1.0208495693764932, hip_adduction: 0.9061674406796008}
    pd_gains:
      upper_body: {kp: 36.90590505928624, kd: 1.0766479784634084}
      inter_leg: {kp: 28.11815711498113, kd: 0.24918061911184328}
      stance_knee: {kp: 39.517605968681195, kd: 1.309025227634054}
      swing_knee: {kp: 2.7625467462983546, kd: 0.07372511744226545}
      stance_ankle: {kp: 34.506286956166804, kd: 0.37923685506082894}
      swing_ankle: {kp: 6.834499923801423, kd: 0.3943085673738754}
      hip_adduction: {kp: 15.437237910703434, kd: 1.0420545154040268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.056772660531091014, phi_a_st: -0.41016079120915205, dphi_b: -0.03909988652254169, dphi_k_st: 0.1326588407045028, dphi_k_sw: 0.0030383370237693254, dphi_a_st: 0.09220879575114235, bias: -0.5215434224570296}
      inter_leg: {phi_t_st: 0.03538353938046749, phi_il: 0.07178977556384167, phi_k_st: 0.02376243034719417, phi_k_sw: -0.14874960461294917, phi_a_st: 0.1529336331778735, dphi_il: -0.254511420945597, bias: 0.5164837503138572}
      stance_knee: {phi_k_st: -0.06038363339072502, dphi_k_st: 0.20542079218706266, bias: 0.07637846418075425}
      swing_knee: {phi_k_sw: 0.15136921476590273, dphi_k_sw: 0.028298847475979327, bias: -0.1776515205576334}
      stance_ankle: {phi_b: -0.08482744088950353, phi_k_st: -0.015244160023231172, phi_a_st: 0.19383327172846931, phi_a_sw: 0.15205988907648552, dphi_t_st: -0.003751317380454554, dphi_il: -0.00456753448470803, dphi_k_st: -0.11592797711900905, dphi_a_st: -0.008374792138130938, dphi_a_sw: 0.017558189410382126, bias: -0.5666459512700469}
      swing_ankle: {phi_a_sw: 0.05594116358965469, dphi_a_sw: -0.10962999005729385, bias: 0.08305656869397017}
      hip_adduction: {phi_a_st: 0.13404307786299025, dphi_a_st: -0.05031103191100517, phi_roll: 0.07464777539464038, phi_yaw: -0.0938557196807671, phi_add: 0.2004890966353302, dphi_roll: 0.2339928950998499, dphi_yaw: 0.06076480051561237, dphi_add: -0.1530347884672702, bias: 0.17894121468722587}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8285461656000594, inter_leg: 0.959477505655392, stance_knee: 0.9630609746928606, swing_knee: 0.8237120346368045, stance_ankle: 1.0839936445296818, swing_ankle: 1.0060358120359152, hip_adduction: 0.8848257079125234}
    pd_gains:
      upper_body: {kp: 36.91868786006989, kd: 1.1318776986770245}
      inter_leg: {kp: 28.0962955595493, kd: 0.2708723334603066}
      stance_knee: {kp: 39.57170388572875, kd: 1.2974062734003757}
      swing_knee: {kp: 2.768033796824475, kd: 0.07372891591516939}
      stance_ankle: {kp: 34.466034950312455, kd: 0.3904644371533707}
      swing_ankle: {kp: 6.87710547074125, kd: 0.3627724582205744}
      hip_adduction: {kp: 15.400058617593688, kd: 1.037881731279125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04777366495572884, phi_a_st: -0.4700133499007441, dphi_b: -0.03966286627652802, dphi_k_st: 0.07163373372720978, dphi_k_sw: 0.005715499315072248, dphi_a_st: 0.06528892432136792, bias: -0.49652962869043327}
      inter_leg: {phi_t_st: 0.04414930355656907, phi_il: 0.042391103181207423, phi_k_st: 0.01960113337589684, phi_k_sw: -0.15421144565796194, phi_a_st: 0.14298839133033278, dphi_il: -0.25642891234656623, bias: 0.5426905734565609}
      stance_knee: {phi_k_st: -0.07874877585528064, dphi_k_st: 0.24145169758339108, bias: 0.07417511124701905}
      swing_knee: {phi_k_sw: 0.152551917317426, dphi_k_sw: 0.036216873090260684, bias: -0.15895730694354182}
      stance_ankle: {phi_b: -0.0587315178182806, phi_k_st: -0.014423636597992718, phi_a_st: 0.1513735399980782, phi_a_sw: 0.16501849630401302, dphi_t_st: -0.010620632875154558, dphi_il: 0.013619290777208403, dphi_k_st: -0.16320223120363925, dphi_a_st: 0.013302238092703512, dphi_a_sw: 0.025492110791713762, bias: -0.5642495816283063}
      swing_ankle: {phi_a_sw: 0.02195253044457233, dphi_a_sw: -0.12372914825199487, bias: 0.09593154962335633}
      hip_adduction: {phi_a_st: 0.14681071035816692, dphi_a_st: -0.06225521216030136, phi_roll: 0.046132555830216936, phi_yaw: -0.10355429498042078, phi_add: 0.18894223697189919, dphi_roll: 0.23744566566100106, dphi_yaw: 0.04858827087746644, dphi_add: -0.1529014441155221, bias: 0.17366189393882822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8493421368383816, inter_leg: 0.9833289442064106, stance_knee: 0.9918043803335134, swing_knee: 0.8122399440445413, stance_ankle: 1.0952159792082174, swing_ankle: 0.9985186999581018, hip_adduction: 0.9001549340067219}
    pd_gains:
      upper_body: {kp: 36.903278868495946, kd: 1.1558994080912852}
      inter_leg: {kp: 28.107554773234558, kd: 0.29621866571298305}
      stance_knee: {kp: 39.55724884832192, kd: 1.3128390713983082}
      swing_knee: {kp: 2.798621295338425, kd: 0.0673386618565676}
      stance_ankle: {kp: 34.4716158226664, kd: 0.3821716773939197}
      swing_ankle: {kp: 6.825563465648672, kd: 0.3958628248053592}
      hip_adduction: {kp: 15.426293684632837, kd: 1.0682057144169737}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04407724259168216, phi_a_st: -0.4484764046717645, dphi_b: -0.020462898377359574, dphi_k_st: 0.06707968077020393, dphi_k_sw: 0.02141943756430996, dphi_a_st: 0.08823970870365674, bias: -0.5071556108553006}
      inter_leg: {phi_t_st: 0.023839931496724434, phi_il: 0.03795263755041296, phi_k_st: 0.04497977868525792, phi_k_sw: -0.14934952820464834, phi_a_st: 0.141688213581861, dphi_il: -0.2550117725049223, bias: 0.5257383419333193}
      stance_knee: {phi_k_st: -0.05899146535993524, dphi_k_st: 0.22053116613867974, bias: 0.06424058194971344}
      swing_knee: {phi_k_sw: 0.15668281143400814, dphi_k_sw: 0.04647112517669328, bias: -0.1423093348644749}
      stance_ankle: {phi_b: -0.04822611658966123, phi_k_st: -0.013234331445601755, phi_a_st: 0.1470849166231601, phi_a_sw: 0.13972379773160495, dphi_t_st: 0.0018310830512566958, dphi_il: -0.01912450867311889, dphi_k_st: -0.1287159800403617, dphi_a_st: -0.010921353360200748, dphi_a_sw: 0.03368441025672894, bias: -0.5633102908898899}
      swing_ankle: {phi_a_sw: 0.06484415592476131, dphi_a_sw: -0.145594866761754, bias: 0.08781190207781796}
      hip_adduction: {phi_a_st: 0.18005107304331208, dphi_a_st: -0.08399064688646987, phi_roll: 0.057115637499362035, phi_yaw: -0.10765019781985641, phi_add: 0.1820562734671698, dphi_roll: 0.21716212774335206, dphi_yaw: 0.07095045069688116, dphi_add: -0.12214142400568874, bias: 0.18373823187737176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.863444917874831, inter_leg: 0.9706410717909981, stance_knee: 0.9864615981150785, swing_knee: 0.8079818197161202, stance_ankle: 1.0812423620237126, swing_ankle: 1.030898263887784, hip_adduction: 0.8751901853199707}
    pd_gains:
      upper_body: {kp: 36.91607561803736, kd: 1.117973994893986}
      inter_leg: {kp: 28.123749384490697, kd: 0.28873407179917887}
      stance_knee: {kp: 39.59503614286379, kd: 1.30601401903133}
      swing_knee: {kp: 2.7836768254620936, kd: 0.06587707169062304}
      stance_ankle: {kp: 34.4939860576837, kd: 0.37499193102859846}
      swing_ankle: {kp: 6.8783210786681765, kd: 0.3436220716309026}
      hip_adduction: {kp: 15.426934336829449, kd: 1.0405186861141036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0576151516279595, phi_a_st: -0.47462959279434264, dphi_b: -0.038229964755719145, dphi_k_st: 0.1421568641667123, dphi_k_sw: -0.009026112855235958, dphi_a_st: 0.06688639566058206, bias: -0.5036226654200604}
      inter_leg: {phi_t_st: 0.031163134380812484, phi_il: 0.01590285314614387, phi_k_st: 0.01477447913661207, phi_k_sw: -0.14821577738837532, phi_a_st: 0.1369960242836653, dphi_il: -0.23362070726966486, bias: 0.529456299967678}
      stance_knee: {phi_k_st: -0.0575832504503892, dphi_k_st: 0.23979742922362954, bias: 0.08041834342886178}
      swing_knee: {phi_k_sw: 0.14698731506664925, dphi_k_sw: 0.044551272124601644, bias: -0.15908261562741643}
      stance_ankle: {phi_b: -0.07172631553742219, phi_k_st: -0.0046399436766740194, phi_a_st: 0.13454494310948295, phi_a_sw: 0.11962826562029137, dphi_t_st: -0.00025186780303702253, dphi_il: 0.012855778223042073, dphi_k_st: -0.1262789257085873, dphi_a_st: -0.004550267241686787, dphi_a_sw: 0.020665676372455626, bias: -0.5750074535613446}
      swing_ankle: {phi_a_sw: 0.034472698932042405, dphi_a_sw: -0.12640436843322966, bias: 0.08969387007276283}
      hip_adduction: {phi_a_st: 0.1830395688800149, dphi_a_st: -0.07946520257198413, phi_roll: 0.06329671623080223, phi_yaw: -0.11052613095171337, phi_add: 0.18255641308997445, dphi_roll: 0.22471564792599846, dphi_yaw: 0.07474315129729422, dphi_add: -0.13571250774293486, bias: 0.22490729415045632}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8451836849914722, inter_leg: 0.9465058791645381, stance_knee: 1.008033317588907, swing_knee: 0.8479291552871433, stance_ankle: 1.0889004003174099, swing_ankle: 1.0079047594179438, hip_adduction: 0.8769114051654082}
    pd_gains:
      upper_body: {kp: 36.911646935843976, kd: 1.108698519482504}
      inter_leg: {kp: 28.13347646592162, kd: 0.29942749561908566}
      stance_knee: {kp: 39.57598008926527, kd: 1.2697124696956283}
      swing_knee: {kp: 2.77269402901072, kd: 0.05692041740481126}
      stance_ankle: {kp: 34.52611119259607, kd: 0.39266330663674553}
      swing_ankle: {kp: 6.83794209288323, kd: 0.36936419473700544}
      hip_adduction: {kp: 15.406566937231775, kd: 1.0420378943357569}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05755559774413336, phi_a_st: -0.41521391841149347, dphi_b: -0.04571567483366898, dphi_k_st: 0.07764652510541595, dphi_k_sw: 0.0028969118999097295, dphi_a_st: 0.09519449037446732, bias: -0.504088960512686}
      inter_leg: {phi_t_st: 0.008279411275097319, phi_il: 0.022577190287528675, phi_k_st: 0.03710661003064982, phi_k_sw: -0.15234577987357723, phi_a_st: 0.10993504666976014, dphi_il: -0.27687621547134816, bias: 0.535727160389863}
      stance_knee: {phi_k_st: -0.08632343221369614, dphi_k_st: 0.23637394326942476, bias: 0.08695469276894885}
      swing_knee: {phi_k_sw: 0.18542970822151594, dphi_k_sw: 0.0476652741657946, bias: -0.18066823093138057}
      stance_ankle: {phi_b: -0.07528494901921713, phi_k_st: -0.0035324085476966943, phi_a_st: 0.1535163661612202, phi_a_sw: 0.1380152383240152, dphi_t_st: -0.006389551286248487, dphi_il: -0.023438315523121214, dphi_k_st: -0.04855539688015459, dphi_a_st: -0.011261558078753557, dphi_a_sw: 0.011141064143198492, bias: -0.5896658198680118}
      swing_ankle: {phi_a_sw: 0.05241095841764516, dphi_a_sw: -0.13400070947241588, bias: 0.07181758717300545}
      hip_adduction: {phi_a_st: 0.14229554752351573, dphi_a_st: -0.045943156800196366, phi_roll: 0.07125341612955555, phi_yaw: -0.0832018747608586, phi_add: 0.1889333584225793, dphi_roll: 0.21057286117907406, dphi_yaw: 0.04844001891729933, dphi_add: -0.12468601521167436, bias: 0.17670128050525022}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9067180701734405, inter_leg: 0.9754726631922891, stance_knee: 0.9856167257716637, swing_knee: 0.823664804258901, stance_ankle: 1.081069585754363, swing_ankle: 1.0181618812411417, hip_adduction: 0.8796649641821701}
    pd_gains:
      upper_body: {kp: 36.93333133478137, kd: 1.1508071078957702}
      inter_leg: {kp: 28.0954123225288, kd: 0.31248977932237093}
      stance_knee: {kp: 39.52717922948473, kd: 1.2950507501057755}
      swing_knee: {kp: 2.792349170028685, kd: 0.06318721917007972}
      stance_ankle: {kp: 34.488073913989766, kd: 0.3790331721567877}
      swing_ankle: {kp: 6.840325969927516, kd: 0.3821242205250137}
      hip_adduction: {kp: 15.417022109966352, kd: 1.0460451023817954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.04581293663263786, phi_a_st: -0.40868032710161206, dphi_b: -0.02028671831513461, dphi_k_st: 0.05258980539378337, dphi_k_sw: -0.003024893071202775, dphi_a_st: 0.09192742804856019, bias: -0.49811214220328875}
      inter_leg: {phi_t_st: 0.023549054910540122, phi_il: 0.045036123802155485, phi_k_st: 0.03572248911448624, phi_k_sw: -0.1402075006373375, phi_a_st: 0.13816301040993756, dphi_il: -0.22937715581295476, bias: 0.5449554691137051}
      stance_knee: {phi_k_st: -0.08023516464726109, dphi_k_st: 0.21360879186693743, bias: 0.07128844872763812}
      swing_knee: {phi_k_sw: 0.14039824305750043, dphi_k_sw: 0.05181753576569207, bias: -0.18661203309707217}
      stance_ankle: {phi_b: -0.11023664087071096, phi_k_st: -0.006301604530917854, phi_a_st: 0.18691380889541978, phi_a_sw: 0.1447398867004237, dphi_t_st: 0.025564312028147445, dphi_il: 0.009946938890094235, dphi_k_st: -0.05758005749896262, dphi_a_st: 0.002385629193314992, dphi_a_sw: 0.03840997684270464, bias: -0.5786808602740134}
      swing_ankle: {phi_a_sw: 0.022145415998654123, dphi_a_sw: -0.1286617789380789, bias: 0.07152143446040597}
      hip_adduction: {phi_a_st: 0.16002231802983508, dphi_a_st: -0.053190657550945514, phi_roll: 0.07210720647677593, phi_yaw: -0.09140868528788741, phi_add: 0.1592888181397741, dphi_roll: 0.2032951318575909, dphi_yaw: 0.06985395455930996, dphi_add: -0.14248597491773876, bias: 0.19639186187721}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8761794278339392, inter_leg: 0.9387117704948, stance_knee: 0.9970024639153585, swing_knee: 0.7998500261931737, stance_ankle: 1.0947981056507767, swing_ankle: 1.008942780299567, hip_adduction: 0.9084262076066965}
    pd_gains:
      upper_body: {kp: 36.9290130409649, kd: 1.0379394769333854}
      inter_leg: {kp: 28.115588677674126, kd: 0.292859669190308}
      stance_knee: {kp: 39.5227940870895, kd: 1.2570770497854968}
      swing_knee: {kp: 2.8028604958657497, kd: 0.06523369210674983}
      stance_ankle: {kp: 34.52130029773312, kd: 0.3741028391031126}
      swing_ankle: {kp: 6.814277284430205, kd: 0.3959014235009317}
      hip_adduction: {kp: 15.42182393967787, kd: 1.060320636420905}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05643562005258421, phi_a_st: -0.4127315782129267, dphi_b: -0.04707045151085432, dphi_k_st: 0.06639551985273584, dphi_k_sw: -0.01387891886873771, dphi_a_st: 0.08767460202382149, bias: -0.48198578594472297}
      inter_leg: {phi_t_st: 0.024170156870216286, phi_il: 0.04597081108885965, phi_k_st: 0.01610171208320415, phi_k_sw: -0.14581785295117955, phi_a_st: 0.10852228165013231, dphi_il: -0.259462846371929, bias: 0.5258497988724513}
      stance_knee: {phi_k_st: -0.05950622727495561, dphi_k_st: 0.2450170380786198, bias: 0.07685479735896074}
      swing_knee: {phi_k_sw: 0.15682595350826495, dphi_k_sw: 0.01824335215771966, bias: -0.17702760725727149}
      stance_ankle: {phi_b: -0.06431941996207699, phi_k_st: -0.013266603645433275, phi_a_st: 0.1878013269031854, phi_a_sw: 0.10414853948825338, dphi_t_st: -0.008073512524054229, dphi_il: -0.021501035232041065, dphi_k_st: -0.06360032226514165, dphi_a_st: 0.02292922278541558, dphi_a_sw: 0.017738471258571257, bias: -0.5667728270041996}
      swing_ankle: {phi_a_sw: 0.09448780589744042, dphi_a_sw: -0.10377576156459273, bias: 0.0711792344216397}
      hip_adduction: {phi_a_st: 0.12515176444003365, dphi_a_st: -0.06708908909619808, phi_roll: 0.07316107566408059, phi_yaw: -0.07616185685745984, phi_add: 0.1890678675399833, dphi_roll: 0.22181691960093836, dphi_yaw: 0.05605936062641856, dphi_add: -0.1300824647054797, bias: 0.2042687068759687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.835289670247334, inter_leg: 0.9900742251675266, stance_knee: 0.9802281669914643, swing_knee: 0.8133382144800055, stance_ankle: 1.096513532990849, swing_ankle: 1.0123181535501349, hip_adduction: 0.8390556623435819}
    pd_gains:
      upper_body: {kp: 36.92323256042649, kd: 1.0557538455031243}
      inter_leg: {kp: 28.11684750631421, kd: 0.28996151027130546}
      stance_knee: {kp: 39.56244723654445, kd: 1.309049285521493}
      swing_knee: {kp: 2.770571530663285, kd: 0.07366428770493398}
      stance_ankle: {kp: 34.48070801806029, kd: 0.38675711547253294}
      swing_ankle: {kp: 6.810339105733681, kd: 0.38806256676617307}
      hip_adduction: {kp: 15.422065996027909, kd: 1.0385473741453006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05452554788799008, phi_a_st: -0.41885714557964504, dphi_b: -0.033802374893450005, dphi_k_st: 0.13954567413709504, dphi_k_sw: -0.009622051035391255, dphi_a_st: 0.0893637263028612, bias: -0.49237867759628334}
      inter_leg: {phi_t_st: 0.038360645475693914, phi_il: 0.0441728432776192, phi_k_st: 0.04454280727515646, phi_k_sw: -0.1627098380077653, phi_a_st: 0.15005110584627432, dphi_il: -0.2591661873702748, bias: 0.5381966201277965}
      stance_knee: {phi_k_st: -0.06998301468093097, dphi_k_st: 0.2117793992828565, bias: 0.0736481986923092}
      swing_knee: {phi_k_sw: 0.1531376743152132, dphi_k_sw: 0.027866117504145832, bias: -0.1385748622808707}
      stance_ankle: {phi_b: -0.07649861369582553, phi_k_st: -0.01039075307925031, phi_a_st: 0.14829013960485662, phi_a_sw: 0.1521131078552657, dphi_t_st: -0.022091684885034706, dphi_il: 0.01588008099793456, dphi_k_st: -0.13783432506936022, dphi_a_st: 0.016643421295865133, dphi_a_sw: 0.014804516853733116, bias: -0.5732932655844265}
      swing_ankle: {phi_a_sw: 0.021277902543029855, dphi_a_sw: -0.1393377535786514, bias: 0.08744296983727634}
      hip_adduction: {phi_a_st: 0.14073248843173397, dphi_a_st: -0.07119929911562878, phi_roll: 0.07062771172824119, phi_yaw: -0.10398887569397502, phi_add: 0.1671102716677652, dphi_roll: 0.2312682532106512, dphi_yaw: 0.06147899254387243, dphi_add: -0.12492546015477159, bias: 0.17473256320481287}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.903821446805968, inter_leg: 0.9682266101392597, stance_knee: 0.9949278106949971, swing_knee: 0.8165291563809464, stance_ankle: 1.0781175202655076, swing_ankle: 1.0010033924958466, hip_adduction: 0.8820778717661496}
    pd_gains:
      upper_body: {kp: 36.89938710130874, kd: 1.142010031125086}
      inter_leg: {kp: 28.106709324813426, kd: 0.32288906828164066}
      stance_knee: {kp: 39.53207697937008, kd: 1.2752867776432952}
      swing_knee: {kp: 2.7983170634868317, kd: 0.06303482230751764}
      stance_ankle: {kp: 34.48081541465153, kd: 0.37928129575352415}
      swing_ankle: {kp: 6.821058781636517, kd: 0.3580130593979948}
      hip_adduction: {kp: 15.415346866491692, kd: 1.022910917448714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05689431317496973, phi_a_st: -0.4475145002070976, dphi_b: -0.02422294759858577, dphi_k_st: 0.03874131181410708, dphi_k_sw: 0.009971005564846503, dphi_a_st: 0.08607126021587656, bias: -0.493435571768517}
      inter_leg: {phi_t_st: 0.029476624534920004, phi_il: 0.04787624874680114, phi_k_st: 0.03655482230764647, phi_k_sw: -0.1818173652451068, phi_a_st: 0.14760958409700792, dphi_il: -0.26363176026642987, bias: 0.5328318827535261}
      stance_knee: {phi_k_st: -0.09915138049707041, dphi_k_st: 0.23203245811491835, bias: 0.07127696469876206}
      swing_knee: {phi_k_sw: 0.14583685452944212, dphi_k_sw: 0.047362992067764495, bias: -0.14373230996448105}
      stance_ankle: {phi_b: -0.060215023069903825, phi_k_st: -0.004020919995556567, phi_a_st: 0.14265208142664165, phi_a_sw: 0.11129806625083026, dphi_t_st: -0.01248382417895462, dphi_il: -0.0009589050490094986, dphi_k_st: -0.0471686283467639, dphi_a_st: -0.0018133929529716496, dphi_a_sw: 0.036777401635185905, bias: -0.5712556091674112}
      swing_ankle: {phi_a_sw: 0.04808448956458301, dphi_a_sw: -0.12828098343589459, bias: 0.0950435299059676}
      hip_adduction: {phi_a_st: 0.19788423064275631, dphi_a_st: -0.07423487416603453, phi_roll: 0.05754850403237619, phi_yaw: -0.11078242569518351, phi_add: 0.16327310344983656, dphi_roll: 0.22203162606330532, dphi_yaw: 0.04975731622167147, dphi_add: -0.15349729854604344, bias: 0.16674114417351568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8778279580903589, inter_leg: 0.9447610763677405, stance_knee: 0.9692783098406693, swing_knee: 0.8304027116089205, stance_ankle: 1.084656101573086, swing_ankle: 1.010587486158369, hip_adduction: 0.8481688816552462}
    pd_gains:
      upper_body: {kp: 36.925784602772374, kd: 1.1123732301657943}
      inter_leg: {kp: 28.09499885938181, kd: 0.31342213642813604}
      stance_knee: {kp: 39.57535745973879, kd: 1.3028430751740372}
      swing_knee: {kp: 2.7981721098901717, kd: 0.06321406428378219}
      stance_ankle: {kp: 34.48451085913483, kd: 0.38655173610284554}
      swing_ankle: {kp: 6.8464660602509895, kd: 0.354583735696975}
      hip_adduction: {kp: 15.384149866324524, kd: 1.0563138855975374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05010496119374316, phi_a_st: -0.46065223310488274, dphi_b: -0.011540738227755963, dphi_k_st: 0.11882470407982204, dphi_k_sw: -0.0022593007898110986, dphi_a_st: 0.0875012283565365, bias: -0.5153919947256627}
      inter_leg: {phi_t_st: 0.030761120897820207, phi_il: 0.05182218118836263, phi_k_st: 0.007488531402256476, phi_k_sw: -0.15983665927683655, phi_a_st: 0.13148578620869314, dphi_il: -0.21768441140126202, bias: 0.535481862953378}
      stance_knee: {phi_k_st: -0.06836882346452547, dphi_k_st: 0.2252495349347734, bias: 0.05465505286403933}
      swing_knee: {phi_k_sw: 0.14747020171378802, dphi_k_sw: 0.05726078188883904, bias: -0.18265349047038876}
      stance_ankle: {phi_b: -0.05919327550435854, phi_k_st: -0.012757254678824928, phi_a_st: 0.12890392611579335, phi_a_sw: 0.10843099329426517, dphi_t_st: 0.02001499743037393, dphi_il: -0.011386918329493439, dphi_k_st: -0.05075419505300615, dphi_a_st: 0.014874146775562171, dphi_a_sw: 0.010533440464047764, bias: -0.5718673988231855}
      swing_ankle: {phi_a_sw: 0.01879203730549677, dphi_a_sw: -0.1413354246936496, bias: 0.0669320355665989}
      hip_adduction: {phi_a_st: 0.13425852646780564, dphi_a_st: -0.05275602284536884, phi_roll: 0.049493977404915984, phi_yaw: -0.11364840632231359, phi_add: 0.15920490324844497, dphi_roll: 0.2094116651785787, dphi_yaw: 0.04317135848561132, dphi_add: -0.14366833103256557, bias: 0.1661387657269271}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.849013832678155, inter_leg: 0.9926293215861566, stance_knee: 0.9981315625545951, swing_knee: 0.8233093258323841, stance_ankle: 1.0817701448260204, swing_ankle: 1.0190538960552284, hip_adduction: 0.8952284768351038}
    pd_gains:
      upper_body: {kp: 36.93765942053581, kd: 1.076003897719383}
      inter_leg: {kp: 28.123719893630767, kd: 0.29013893075540026}
      stance_knee: {kp: 39.57959844758655, kd: 1.323960803865442}
      swing_knee: {kp: 2.7557390309921352, kd: 0.07309769248667698}
      stance_ankle: {kp: 34.50041632346301, kd: 0.3651269231038539}
      swing_ankle: {kp: 6.860226304292061, kd: 0.3926595782295498}
      hip_adduction: {kp: 15.415015911289585, kd: 1.0370202988356143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055194349477070366, phi_a_st: -0.4401023314956657, dphi_b: -0.04907575802232329, dphi_k_st: 0.04929948966513665, dphi_k_sw: 0.002854184788596174, dphi_a_st: 0.09792564787956466, bias: -0.507977074361802}
      inter_leg: {phi_t_st: 0.03465509237322051, phi_il: 0.06263931579198016, phi_k_st: 0.04373856050643028, phi_k_sw: -0.15125286845180033, phi_a_st: 0.13496003226756154, dphi_il: -0.24451389774764004, bias: 0.5322836764913197}
      stance_knee: {phi_k_st: -0.06285303323841751, dphi_k_st: 0.2122100568739095, bias: 0.056866396911355754}
      swing_knee: {phi_k_sw: 0.18061011669957994, dphi_k_sw: 0.043394400281386365, bias: -0.17005072463550353}
      stance_ankle: {phi_b: -0.0848047061556863, phi_k_st: -0.000554736052949018, phi_a_st: 0.19003012629095925, phi_a_sw: 0.11065404838946383, dphi_t_st: -0.007288623851657075, dphi_il: -0.01319581365745672, dphi_k_st: -0.07600128757350287, dphi_a_st: 0.019048106786900203, dphi_a_sw: -0.00702724205748669, bias: -0.5658715799895732}
      swing_ankle: {phi_a_sw: 0.0439425707610109, dphi_a_sw: -0.1259764124011961, bias: 0.05986956836046503}
      hip_adduction: {phi_a_st: 0.17542040693090644, dphi_a_st: -0.044602733671579284, phi_roll: 0.03446024541379893, phi_yaw: -0.10504841301211933, phi_add: 0.18056100835777672, dphi_roll: 0.22138668939617948, dphi_yaw: 0.0800305898177327, dphi_add: -0.13501178188672608, bias: 0.18953386791968962}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8819035459875433, inter_leg: 0.9881233989777483, stance_knee: 0.9706799847433284, swing_knee: 0.8118412549813394, stance_ankle: 1.0977928109471609, swing_ankle: 1.0050797206338522, hip_adduction: 0.8946350698279074}
    pd_gains:
      upper_body: {kp: 36.92912378758971, kd: 1.0646399942203162}
      inter_leg: {kp: 28.122175691317487, kd: 0.29193775402715927}
      stance_knee: {kp: 39.54862360932657, kd: 1.2675142010999725}
      swing_knee: {kp: 2.7882486628539205, kd: 0.06476337134752697}
      stance_ankle: {kp: 34.49773138923757, kd: 0.39906398019610156}
      swing_ankle: {kp: 6.869490649119542, kd: 0.3927575751601926}
      hip_adduction: {kp: 15.41067817109244, kd: 1.0588915381144632}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.05719408685769516, phi_a_st: -0.4470589975923366, dphi_b: -0.028780304746484204, dphi_k_st: 0.08899864595301255, dphi_k_sw: -0.005842009789632045, dphi_a_st: 0.07034225212540761, bias: -0.49283725877310136}
      inter_leg: {phi_t_st: 0.07413351843186722, phi_il: 0.04439222590793943, phi_k_st: 0.02517187144735887, phi_k_sw: -0.15440620984486975, phi_a_st: 0.14751047026504457, dphi_il: -0.24788252679724423, bias: 0.5256170879723461}
      stance_knee: {phi_k_st: -0.08234113268713328, dphi_k_st: 0.20446669564982595, bias: 0.0784085607664474}
      swing_knee: {phi_k_sw: 0.1504761188414812, dphi_k_sw: 0.03351564368493396, bias: -0.14192817728824234}
      stance_ankle: {phi_b: -0.06937597354402146, phi_k_st: -0.00871943297842199, phi_a_st: 0.14475732521415718, phi_a_sw: 0.11599407672489893, dphi_t_st: -0.018054313190471093, dphi_il: -0.023048672021698264, dphi_k_st: -0.11925514867246995, dphi_a_st: 0.020240167759075813, dphi_a_sw: 0.022366786042845838, bias: -0.5902861040472794}
      swing_ankle: {phi_a_sw: 0.017333204793096704, dphi_a_sw: -0.139460090753364, bias: 0.07049933461844789}
      hip_adduction: {phi_a_st: 0.1684854897748505, dphi_a_st: -0.06031452677139326, phi_roll: 0.06006648075735345, phi_yaw: -0.08019914527733601, phi_add: 0.16300543658859493, dphi_roll: 0.2470884408325354, dphi_yaw: 0.0739093816776092, dphi_add: -0.1276274351158527, bias: 0.15037042520451924}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.833228877183464, inter_leg: 0.9646176127542094, stance_knee: 0.9823540522646166, swing_knee: 0.8205562016938062, stance_ankle: 1.0851186782489999, swing_ankle: 1.0292778326451126, hip_adduction: 0.8227015459577576}
    pd_gains:
      upper_body: {kp: 36.924276364411206, kd: 1.1376177391334321}
      inter_leg: {kp: 28.101556118997937, kd: 0.29697253190514666}
      stance_knee: {kp: 39.58228189270023, kd: 1.3026899878320066}
      swing_knee: {kp: 2.8029924460530036, kd: 0.07052626190314118}
      stance_ankle: {kp: 34.48906607137507, kd: 0.407415600047164}
      swing_ankle: {kp: 6.848351877988721, kd: 0.3530237573118102}
      hip_adduction: {kp: 15.423441954655834, kd: 1.0579553874636984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.055417207057129964, phi_a_st: -0.4628428966432458, dphi_b: -0.016735172369549117, dphi_k_st: 0.13004198247716478, dphi_k_sw: -0.00013261424200045968, dphi_a_st: 0.08939285056898766, bias: -0.5119929129624233}
      inter_leg: {phi_t_st: 0.0342268582705362, phi_il: 0.046994969743637136, phi_k_st: 0.020699575875537217, phi_k_sw: -0.15035785030992097, phi_a_st: 0.13851574223828073, dphi_il: -0.26551912433906366, bias: 0.5464952458840706}
      stance_knee: {phi_k_st: -0.07588922191413756, dphi_k_st: 0.2288130662719855, bias: 0.07395764246795442}
      swing_knee: {phi_k_sw: 0.14715116205701756, dphi_k_sw: 0.06098628421843148, bias: -0.14745151377702467}
      stance_ankle: {phi_b: -0.06968991860045633, phi_k_st: -0.0046516318079903125, phi_a_st: 0.1536021454382834, phi_a_sw: 0.10994608244049577, dphi_t_st: -0.012217191839099103, dphi_il: -0.01077390164524239, dphi_k_st: -0.05008380310356191, dphi_a_st: 0.004761339056053983, dphi_a_sw: 0.006368557471311102, bias: -0.5594496265735108}
      swing_ankle: {phi_a_sw: 0.026077813529384798, dphi_a_sw: -0.1345919451031396, bias: 0.06610288378747217}
      hip_adduction: {phi_a_st: 0.1679409936130585, dphi_a_st: -0.08611394749625377, phi_roll: 0.04962093490800225, phi_yaw: -0.11671091824521548, phi_add: 0.18640722153471256, dphi_roll: 0.21168412712413953, dphi_yaw: 0.03964941538139558, dphi_add: -0.12270020504417899, bias: 0.1652279075341829}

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
checksum: 8a889ee91af45927
