# tournament candidates: the best of each of the stage's last generations
- generation: 450
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.37935647526217475
    learning_rates: {upper_body: 0.057156422941764, inter_leg: 0.1876900955521445, stance_knee: 0.17694971527801928, swing_knee: 0.01538625587742256, stance_ankle: 0.022553633614500503, swing_ankle: 0.17048394376516338}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0177824584367448, dphi_b: 0.6196042976583773, bias: 0.43928419062968077}
      inter_leg: {phi_il: -1.7992685863385576, dphi_il: -0.8445028579341428, bias: 0.9280781948515503}
      stance_knee: {phi_k_st: -1.893951454873766, dphi_k_st: -3.176511471019947, bias: 1.9249630716086832}
      swing_knee: {phi_k_sw: -0.1124643999623991, dphi_k_sw: -0.14975897178510753, bias: 0.16716720590831885}
      stance_ankle: {phi_a_st: -3.1075379427208967, dphi_a_st: -0.03143767056197457, bias: -0.3857232206095103}
      swing_ankle: {phi_a_sw: -0.22370088829292575, dphi_a_sw: -0.1368624728854056, bias: 0.09166948940170172}
    init:
      upper_body: {phi_b: 0.29975650860704445, dphi_b: 0.23388880812575782, bias: 0.017777272393078573}
      inter_leg: {phi_il: 0.2678359362568253, dphi_il: -0.24149541246145248, bias: 0.36271476847009493}
      stance_knee: {phi_k_st: -0.6758101397016437, dphi_k_st: -1.3199373852968708, bias: 0.6095382122746509}
      swing_knee: {phi_k_sw: -0.34786429897859716, dphi_k_sw: -0.44170712718409616, bias: -0.20865597664925473}
      stance_ankle: {phi_a_st: -1.8984646407745727, dphi_a_st: 0.08454794734993347, bias: -0.28497117243423403}
      swing_ankle: {phi_a_sw: -0.06084484119103771, dphi_a_sw: -0.674613499141204, bias: -0.201966002222411}

- generation: 451
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.34827798164231033
    learning_rates: {upper_body: 0.11812947552176357, inter_leg: 0.22185985615080112, stance_knee: 0.16539434560353863, swing_knee: 0.01703951664767179, stance_ankle: 0.12063590527131093, swing_ankle: 0.1046366796817897}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0037260683953577, dphi_b: 0.6265741526320806, bias: 0.4333318886376011}
      inter_leg: {phi_il: -1.8010340599547456, dphi_il: -0.8568877671431924, bias: 0.9230474844211067}
      stance_knee: {phi_k_st: -1.9007986110401371, dphi_k_st: -3.1832816602489835, bias: 1.925528799296324}
      swing_knee: {phi_k_sw: -0.11264587107891003, dphi_k_sw: -0.14961444872564236, bias: 0.16746570504335767}
      stance_ankle: {phi_a_st: -3.105863768761933, dphi_a_st: -0.026164180861921762, bias: -0.3825085863906804}
      swing_ankle: {phi_a_sw: -0.21772445567873636, dphi_a_sw: -0.1411180372068207, bias: 0.0964432875710017}
    init:
      upper_body: {phi_b: 0.2903551949852655, dphi_b: 0.2461821503688464, bias: 0.024975700698390058}
      inter_leg: {phi_il: 0.26362413201894536, dphi_il: -0.24725605360118214, bias: 0.3501856430752058}
      stance_knee: {phi_k_st: -0.6751188614158644, dphi_k_st: -1.3058117745388624, bias: 0.5864666161728226}
      swing_knee: {phi_k_sw: -0.3481957260500223, dphi_k_sw: -0.4422527936220239, bias: -0.20870596836543673}
      stance_ankle: {phi_a_st: -1.8939499327697662, dphi_a_st: 0.0887014513001198, bias: -0.27738664686329073}
      swing_ankle: {phi_a_sw: -0.062177153167678294, dphi_a_sw: -0.6710794598767582, bias: -0.19547237079863936}

- generation: 452
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.03933141664563393
    learning_rates: {upper_body: 0.026632147683813934, inter_leg: 0.16825920703320113, stance_knee: 0.06879666885906578, swing_knee: 0.2104346272854139, stance_ankle: 0.2978885488104689, swing_ankle: 0.16537819877277188}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9928286056049488, dphi_b: 0.6383239872392527, bias: 0.4526296894650572}
      inter_leg: {phi_il: -1.7886575477543611, dphi_il: -0.856498169871564, bias: 0.9654260578355334}
      stance_knee: {phi_k_st: -1.8949431290407273, dphi_k_st: -3.1309633412583007, bias: 1.9338861792556916}
      swing_knee: {phi_k_sw: -0.1249983268425044, dphi_k_sw: -0.23047251938574928, bias: 0.16793783477701701}
      stance_ankle: {phi_a_st: -3.1569735594292694, dphi_a_st: -0.016164154621720047, bias: -0.3512783326356387}
      swing_ankle: {phi_a_sw: -0.21417844991356552, dphi_a_sw: -0.17703198439162388, bias: 0.09145602742150273}
    init:
      upper_body: {phi_b: 0.281091712306242, dphi_b: 0.25064404475838264, bias: 0.017057539618696518}
      inter_leg: {phi_il: 0.16689656881344875, dphi_il: -0.24156132408051287, bias: 0.301351965363272}
      stance_knee: {phi_k_st: -0.7227056710977168, dphi_k_st: -1.3385181480299027, bias: 0.5843540818841076}
      swing_knee: {phi_k_sw: -0.38986866288402355, dphi_k_sw: -0.43337856844478745, bias: -0.2146073380771964}
      stance_ankle: {phi_a_st: -2.0115328541196327, dphi_a_st: 0.08205859929523049, bias: -0.2575912018837607}
      swing_ankle: {phi_a_sw: -0.0535435116048961, dphi_a_sw: -0.6959334098991842, bias: -0.18957435786249166}

- generation: 453
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.36447313830184114
    learning_rates: {upper_body: 0.011198724225730074, inter_leg: 0.21494582896289077, stance_knee: 0.10489093488934684, swing_knee: 0.07224210415114103, stance_ankle: 0.09369462921428753, swing_ankle: 0.07129516220838089}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.995252793428989, dphi_b: 0.6338125332333534, bias: 0.4396242401229449}
      inter_leg: {phi_il: -1.798735182415036, dphi_il: -0.7672046910749215, bias: 0.9214815545351214}
      stance_knee: {phi_k_st: -1.899092617332416, dphi_k_st: -3.179011086771569, bias: 1.927560815076841}
      swing_knee: {phi_k_sw: -0.15142153417002868, dphi_k_sw: -0.15061816961413832, bias: 0.20185267921992797}
      stance_ankle: {phi_a_st: -3.1086351498318483, dphi_a_st: 0.002697446094065587, bias: -0.38778269638885654}
      swing_ankle: {phi_a_sw: -0.22865335057789665, dphi_a_sw: -0.14043593453926786, bias: 0.10434631612821002}
    init:
      upper_body: {phi_b: 0.33021000123675137, dphi_b: 0.24910147947300057, bias: 0.018501760063365073}
      inter_leg: {phi_il: 0.2814053177157465, dphi_il: -0.249288813703734, bias: 0.34958093280457336}
      stance_knee: {phi_k_st: -0.7159486298826114, dphi_k_st: -1.3165785933036214, bias: 0.6085507772585923}
      swing_knee: {phi_k_sw: -0.40135499433472926, dphi_k_sw: -0.43754580960700556, bias: -0.23356171456436778}
      stance_ankle: {phi_a_st: -1.90659130037767, dphi_a_st: 0.1586681460362373, bias: -0.29032418037031255}
      swing_ankle: {phi_a_sw: -0.059661614908008316, dphi_a_sw: -0.672700459414355, bias: -0.17462318462729726}

- generation: 454
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2820802477464034
    learning_rates: {upper_body: 0.09356500374054677, inter_leg: 0.23015674921690302, stance_knee: 0.23460945129151464, swing_knee: 0.05222731326534465, stance_ankle: 0.33094941131388517, swing_ankle: 0.16886982224293107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.027400701710488, dphi_b: 0.6363167615212885, bias: 0.43782923236510224}
      inter_leg: {phi_il: -1.805508341926612, dphi_il: -0.8689474721073795, bias: 0.9339231008218655}
      stance_knee: {phi_k_st: -1.873632534966116, dphi_k_st: -3.1322321514883558, bias: 1.9381522904043162}
      swing_knee: {phi_k_sw: -0.1264300620451432, dphi_k_sw: -0.2424140314860532, bias: 0.16891697233297281}
      stance_ankle: {phi_a_st: -3.0812352813909385, dphi_a_st: -0.022787992054776385, bias: -0.38045111665221826}
      swing_ankle: {phi_a_sw: -0.2411164059772318, dphi_a_sw: -0.1603223116964875, bias: 0.09783494650723472}
    init:
      upper_body: {phi_b: 0.29870442642553924, dphi_b: 0.2443863748701053, bias: 0.017772246881246827}
      inter_leg: {phi_il: 0.19192174747259727, dphi_il: -0.2208947789825902, bias: 0.41615980090449706}
      stance_knee: {phi_k_st: -0.6559762522429363, dphi_k_st: -1.2782882086380871, bias: 0.591412564770419}
      swing_knee: {phi_k_sw: -0.39206480056630594, dphi_k_sw: -0.43157533876430776, bias: -0.21196333820489674}
      stance_ankle: {phi_a_st: -1.8804047308134426, dphi_a_st: 0.11763111587733746, bias: -0.28147553966327565}
      swing_ankle: {phi_a_sw: -0.0679378113243705, dphi_a_sw: -0.6566935782804046, bias: -0.23693921710892374}

- generation: 455
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.018868571002684263
    learning_rates: {upper_body: 0.05730578279494994, inter_leg: 0.18563279903922114, stance_knee: 0.23193582543830715, swing_knee: 0.08504444329756636, stance_ankle: 0.2302331175068097, swing_ankle: 0.14446623472117093}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0007512670684244, dphi_b: 0.6294608460949749, bias: 0.4458694535639573}
      inter_leg: {phi_il: -1.846990366576204, dphi_il: -0.7736643217811585, bias: 0.9362754628832752}
      stance_knee: {phi_k_st: -1.9158925857667002, dphi_k_st: -3.1226342679529573, bias: 1.951524944386378}
      swing_knee: {phi_k_sw: -0.13147096822881782, dphi_k_sw: -0.15768895390296397, bias: 0.17348082531850412}
      stance_ankle: {phi_a_st: -2.9745318022200227, dphi_a_st: -0.047608969763614326, bias: -0.35899534898750063}
      swing_ankle: {phi_a_sw: -0.20776143946321193, dphi_a_sw: -0.1511435053753164, bias: 0.11134961727895731}
    init:
      upper_body: {phi_b: 0.33031174758283544, dphi_b: 0.2517967551254939, bias: 0.017685853654607748}
      inter_leg: {phi_il: 0.28703405611978, dphi_il: -0.2756277210088788, bias: 0.4188062767052946}
      stance_knee: {phi_k_st: -0.7353330739581679, dphi_k_st: -1.317904750771009, bias: 0.5858622120172945}
      swing_knee: {phi_k_sw: -0.37637288819988407, dphi_k_sw: -0.44556149652199006, bias: -0.21186205131316113}
      stance_ankle: {phi_a_st: -2.0252588586509863, dphi_a_st: 0.08393801128813254, bias: -0.19072421705882903}
      swing_ankle: {phi_a_sw: -0.02182615693420068, dphi_a_sw: -0.6947035339625399, bias: -0.22542131451481925}

- generation: 456
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5444358518456452
    learning_rates: {upper_body: 0.1526679793517897, inter_leg: 0.0341860552270342, stance_knee: 0.24205069866028556, swing_knee: 0.12910529163556073, stance_ankle: 0.24209164995514754, swing_ankle: 0.12782698006611104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9865374506988791, dphi_b: 0.6203684983768111, bias: 0.44147882845410413}
      inter_leg: {phi_il: -1.7806874811938116, dphi_il: -0.8356333274005128, bias: 0.9521243409917266}
      stance_knee: {phi_k_st: -1.8902121429870693, dphi_k_st: -3.128713522604768, bias: 1.9378780736401617}
      swing_knee: {phi_k_sw: -0.13959589159525984, dphi_k_sw: -0.13247205726724576, bias: 0.19220769330802728}
      stance_ankle: {phi_a_st: -2.9680021435146657, dphi_a_st: -0.010710994862893505, bias: -0.3590052334119695}
      swing_ankle: {phi_a_sw: -0.20717787890339512, dphi_a_sw: -0.12953672028552926, bias: 0.08278291387123662}
    init:
      upper_body: {phi_b: 0.2877074420444845, dphi_b: 0.2431831978724283, bias: 0.002455269939214204}
      inter_leg: {phi_il: 0.16398008497352645, dphi_il: -0.2539826290792052, bias: 0.37629795516767417}
      stance_knee: {phi_k_st: -0.7271873847943592, dphi_k_st: -1.3366706156997943, bias: 0.5725669343270594}
      swing_knee: {phi_k_sw: -0.36902189719328976, dphi_k_sw: -0.4442059837486243, bias: -0.25973015013060785}
      stance_ankle: {phi_a_st: -2.0223990675587946, dphi_a_st: 0.17594704401207342, bias: -0.25518161328750827}
      swing_ankle: {phi_a_sw: -0.036609866724538635, dphi_a_sw: -0.6840602255017455, bias: -0.17633335277846335}

- generation: 457
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.04365627804351534
    learning_rates: {upper_body: 0.005909155314852907, inter_leg: 0.1002847288515728, stance_knee: 0.20004444960357193, swing_knee: 0.14234858070862072, stance_ankle: 0.41054622245799344, swing_ankle: 0.09783575613060884}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0237096395255296, dphi_b: 0.6212341346289914, bias: 0.44994725332698904}
      inter_leg: {phi_il: -1.8022408597472217, dphi_il: -0.7941263728283288, bias: 0.9342200037571915}
      stance_knee: {phi_k_st: -1.8961882781023651, dphi_k_st: -3.089721287717476, bias: 1.9090416403917236}
      swing_knee: {phi_k_sw: -0.14307681745148856, dphi_k_sw: -0.14756754523909116, bias: 0.16155957387800898}
      stance_ankle: {phi_a_st: -3.0311529562235577, dphi_a_st: 0.018604759602768858, bias: -0.41580117024298907}
      swing_ankle: {phi_a_sw: -0.2328251606804231, dphi_a_sw: -0.14184460374506952, bias: 0.09880654925246335}
    init:
      upper_body: {phi_b: 0.3022744539653986, dphi_b: 0.23782767330097823, bias: 0.016368261367832274}
      inter_leg: {phi_il: 0.2611650068800219, dphi_il: -0.24934038250526602, bias: 0.42253673953686605}
      stance_knee: {phi_k_st: -0.7152819154176072, dphi_k_st: -1.3293674504968591, bias: 0.5502412606625856}
      swing_knee: {phi_k_sw: -0.3832686112340825, dphi_k_sw: -0.4524076218386966, bias: -0.18801098605877156}
      stance_ankle: {phi_a_st: -1.9827584955894049, dphi_a_st: 0.1700549896796507, bias: -0.2415823715510566}
      swing_ankle: {phi_a_sw: -0.0325528241268583, dphi_a_sw: -0.6909531684382652, bias: -0.21034000241542414}

- generation: 458
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.39680410524759774
    learning_rates: {upper_body: 0.13624432299614342, inter_leg: 0.220565373661772, stance_knee: 0.36212471563000953, swing_knee: 0.1747934528579844, stance_ankle: 0.4297473541232196, swing_ankle: 0.4758207958216586}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0315047404668047, dphi_b: 0.6242374302863347, bias: 0.4384192664044175}
      inter_leg: {phi_il: -1.8151482994170727, dphi_il: -0.9087826578060879, bias: 0.9333791712400645}
      stance_knee: {phi_k_st: -1.896685546910535, dphi_k_st: -3.094511769218003, bias: 1.9049651939645496}
      swing_knee: {phi_k_sw: -0.13865305525627922, dphi_k_sw: -0.1514089652644734, bias: 0.158082433061511}
      stance_ankle: {phi_a_st: -3.048023345766323, dphi_a_st: -0.04304401799421034, bias: -0.3528113276678034}
      swing_ankle: {phi_a_sw: -0.19637697151973188, dphi_a_sw: -0.1471717947656171, bias: 0.0759137240316291}
    init:
      upper_body: {phi_b: 0.29599631121493164, dphi_b: 0.23644986920322858, bias: 0.008045305093047099}
      inter_leg: {phi_il: 0.262743383307771, dphi_il: -0.22481236153103143, bias: 0.2907093552886547}
      stance_knee: {phi_k_st: -0.674967398682017, dphi_k_st: -1.3449442769872184, bias: 0.5847415424683642}
      swing_knee: {phi_k_sw: -0.3607239831881986, dphi_k_sw: -0.4403595297982989, bias: -0.20393587073401576}
      stance_ankle: {phi_a_st: -1.982029142060231, dphi_a_st: 0.0971389481450773, bias: -0.2569117971542718}
      swing_ankle: {phi_a_sw: -0.05197421424605847, dphi_a_sw: -0.652936813548997, bias: -0.20803116171236338}

- generation: 459
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3340457152000434
    learning_rates: {upper_body: 0.25265312283280367, inter_leg: 0.0538936877810163, stance_knee: 0.06672063542654391, swing_knee: 0.0839568845600255, stance_ankle: 0.17564985643854097, swing_ankle: 0.22374085949885514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0084489527314975, dphi_b: 0.6198968034918849, bias: 0.4405383845274596}
      inter_leg: {phi_il: -1.787166424727311, dphi_il: -0.8376258318838773, bias: 0.9420705153750576}
      stance_knee: {phi_k_st: -1.86477778319064, dphi_k_st: -3.1302455454923965, bias: 1.8982975638326898}
      swing_knee: {phi_k_sw: -0.1338513608878129, dphi_k_sw: -0.14344834275319687, bias: 0.1524613318373926}
      stance_ankle: {phi_a_st: -2.9679700757816625, dphi_a_st: -0.04649041315863335, bias: -0.3737386000843328}
      swing_ankle: {phi_a_sw: -0.2078380966611587, dphi_a_sw: -0.126922557325523, bias: 0.07684132662127405}
    init:
      upper_body: {phi_b: 0.3114351591399191, dphi_b: 0.24603836482044367, bias: 0.013312819786796293}
      inter_leg: {phi_il: 0.16182872297110903, dphi_il: -0.253002370292244, bias: 0.2791106947791167}
      stance_knee: {phi_k_st: -0.610355455371022, dphi_k_st: -1.3062866461835978, bias: 0.6227765470363618}
      swing_knee: {phi_k_sw: -0.39181409053415023, dphi_k_sw: -0.45304438625008425, bias: -0.21622942999262973}
      stance_ankle: {phi_a_st: -2.038340244067584, dphi_a_st: 0.057260053201191805, bias: -0.2584751201913272}
      swing_ankle: {phi_a_sw: -0.06209392649449003, dphi_a_sw: -0.6774000887667136, bias: -0.18275089855858015}

- generation: 460
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5166863271988795
    learning_rates: {upper_body: 0.4083610558877199, inter_leg: 0.007847008849920283, stance_knee: 0.29075739877573686, swing_knee: 0.20764526991796603, stance_ankle: 0.16754647275990725, swing_ankle: 0.1365119490605016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0332789491008691, dphi_b: 0.6272753940931277, bias: 0.4853849599845971}
      inter_leg: {phi_il: -1.7795960661106585, dphi_il: -0.8407983274959993, bias: 0.9534280139152467}
      stance_knee: {phi_k_st: -1.874744029264982, dphi_k_st: -3.130025197911001, bias: 1.929924671572257}
      swing_knee: {phi_k_sw: -0.14044892986037052, dphi_k_sw: -0.139396308014493, bias: 0.153836756050167}
      stance_ankle: {phi_a_st: -2.9754275682409377, dphi_a_st: -0.04780011637182701, bias: -0.37444410961627683}
      swing_ankle: {phi_a_sw: -0.20320391709035784, dphi_a_sw: -0.15362451894414147, bias: 0.08639119678459709}
    init:
      upper_body: {phi_b: 0.2901242399288647, dphi_b: 0.20009435720703694, bias: 0.007292440402751548}
      inter_leg: {phi_il: 0.164486284889205, dphi_il: -0.25097566407767485, bias: 0.3785418891649693}
      stance_knee: {phi_k_st: -0.7453294064546703, dphi_k_st: -1.3360621368098957, bias: 0.5163848480326345}
      swing_knee: {phi_k_sw: -0.3509387369086414, dphi_k_sw: -0.4279969928105184, bias: -0.23188602863153174}
      stance_ankle: {phi_a_st: -1.9830975423070967, dphi_a_st: 0.04659275750790244, bias: -0.2432989155143772}
      swing_ankle: {phi_a_sw: -0.120631707978989, dphi_a_sw: -0.6788075454751257, bias: -0.17691957025665567}

- generation: 461
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.500351929757281
    learning_rates: {upper_body: 0.20746158861984812, inter_leg: 0.06750240942313643, stance_knee: 0.32179666969878307, swing_knee: 0.08911786641549732, stance_ankle: 0.3061883056335743, swing_ankle: 0.09319200555853668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0126925693783122, dphi_b: 0.6168995679066878, bias: 0.4639562959950098}
      inter_leg: {phi_il: -1.7839765729645618, dphi_il: -0.8463710999901917, bias: 0.970052619131529}
      stance_knee: {phi_k_st: -1.9134402023256993, dphi_k_st: -3.1449478206139623, bias: 1.9656026243128046}
      swing_knee: {phi_k_sw: -0.13517332568024257, dphi_k_sw: -0.1823793629374056, bias: 0.1497784403049253}
      stance_ankle: {phi_a_st: -2.9379296494723697, dphi_a_st: 0.00416584961539704, bias: -0.3701944662470047}
      swing_ankle: {phi_a_sw: -0.22072360733233543, dphi_a_sw: -0.1189436697147061, bias: 0.07291622518206195}
    init:
      upper_body: {phi_b: 0.27061597836998386, dphi_b: 0.23823917192002275, bias: 0.03798400617999557}
      inter_leg: {phi_il: 0.15820727901895967, dphi_il: -0.2521883539537983, bias: 0.2908611097638019}
      stance_knee: {phi_k_st: -0.7291470584797053, dphi_k_st: -1.2862197077330466, bias: 0.5981471485060041}
      swing_knee: {phi_k_sw: -0.3331324885223708, dphi_k_sw: -0.451041236919848, bias: -0.23732970970246486}
      stance_ankle: {phi_a_st: -1.983515035405841, dphi_a_st: 0.1918953932009655, bias: -0.2760829539889241}
      swing_ankle: {phi_a_sw: -0.10338070247242546, dphi_a_sw: -0.6614048252562992, bias: -0.17480677987484003}

- generation: 462
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3875766041705381
    learning_rates: {upper_body: 0.17688214236440097, inter_leg: 0.10878069152384513, stance_knee: 0.13247045276130717, swing_knee: 0.17976142158991032, stance_ankle: 0.12316797217652353, swing_ankle: 0.3600039786977708}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9996967726378703, dphi_b: 0.6306463875633459, bias: 0.4638895842046872}
      inter_leg: {phi_il: -1.8281078010929706, dphi_il: -0.7912956481237423, bias: 0.9526823279928861}
      stance_knee: {phi_k_st: -1.8747385818210676, dphi_k_st: -3.1902163298460366, bias: 1.9257743199947899}
      swing_knee: {phi_k_sw: -0.13611208582761408, dphi_k_sw: -0.19289121944365356, bias: 0.16361874924098324}
      stance_ankle: {phi_a_st: -2.9909539176307036, dphi_a_st: -0.02783982092474427, bias: -0.35582727778681966}
      swing_ankle: {phi_a_sw: -0.194611094486709, dphi_a_sw: -0.11275504802494438, bias: 0.07809338760116426}
    init:
      upper_body: {phi_b: 0.3127476247107675, dphi_b: 0.2871895800647024, bias: 0.0073094836836321226}
      inter_leg: {phi_il: 0.28634730338619024, dphi_il: -0.23266829065000363, bias: 0.3636831049721037}
      stance_knee: {phi_k_st: -0.6144452690503418, dphi_k_st: -1.3263535610430568, bias: 0.5720551794934875}
      swing_knee: {phi_k_sw: -0.37532470412316665, dphi_k_sw: -0.4716283029517939, bias: -0.2553154500453823}
      stance_ankle: {phi_a_st: -1.9865925432660556, dphi_a_st: 0.06256005927011361, bias: -0.2558938186376874}
      swing_ankle: {phi_a_sw: -0.016124855160457904, dphi_a_sw: -0.7170879940529887, bias: -0.12643863266270983}

- generation: 463
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.31123367952602865
    learning_rates: {upper_body: 0.1885870265492362, inter_leg: 0.3789399965355622, stance_knee: 0.3562314794224256, swing_knee: 0.16112477262402852, stance_ankle: 0.19783787143372494, swing_ankle: 0.3215375741874864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0151890247835536, dphi_b: 0.6319688953893634, bias: 0.44580484303912293}
      inter_leg: {phi_il: -1.7857160718056908, dphi_il: -0.8358828283113147, bias: 0.9362416924932768}
      stance_knee: {phi_k_st: -1.8713492419377291, dphi_k_st: -3.1983585661532747, bias: 1.899864884249387}
      swing_knee: {phi_k_sw: -0.1387552510075709, dphi_k_sw: -0.13233472687199554, bias: 0.17332097289672152}
      stance_ankle: {phi_a_st: -3.0442390673233244, dphi_a_st: 0.012750777728178633, bias: -0.3540155540908356}
      swing_ankle: {phi_a_sw: -0.19582897509840078, dphi_a_sw: -0.12660863220175514, bias: 0.07229577456048661}
    init:
      upper_body: {phi_b: 0.283711990029264, dphi_b: 0.25673548204853425, bias: 0.028180861174826502}
      inter_leg: {phi_il: 0.23699702207174156, dphi_il: -0.22696339226796952, bias: 0.24266185748285685}
      stance_knee: {phi_k_st: -0.7054784525732665, dphi_k_st: -1.3424881008301242, bias: 0.6404056005399447}
      swing_knee: {phi_k_sw: -0.3860862003246803, dphi_k_sw: -0.4583602803085479, bias: -0.2817198647890878}
      stance_ankle: {phi_a_st: -1.9401134179455335, dphi_a_st: 0.1722868664709651, bias: -0.27817703201441885}
      swing_ankle: {phi_a_sw: 0.007816109134005274, dphi_a_sw: -0.7090625094636973, bias: -0.15095384384053653}

- generation: 464
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.286341902772565
    learning_rates: {upper_body: 0.19866018159152876, inter_leg: 0.30271434706892375, stance_knee: 0.2693106392952466, swing_knee: 0.03295475627044489, stance_ankle: 0.02317042136534007, swing_ankle: 0.16244421285154065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0421775553391057, dphi_b: 0.6309763201257044, bias: 0.46921544821258193}
      inter_leg: {phi_il: -1.7961786820477663, dphi_il: -0.805306964302948, bias: 0.9465358839994117}
      stance_knee: {phi_k_st: -1.8740274358352815, dphi_k_st: -3.153901486540204, bias: 1.8980386459718108}
      swing_knee: {phi_k_sw: -0.10319787286906155, dphi_k_sw: -0.16469876889629287, bias: 0.15188177567572927}
      stance_ankle: {phi_a_st: -2.9858629699724175, dphi_a_st: 0.01937968965805949, bias: -0.3642521475583561}
      swing_ankle: {phi_a_sw: -0.1962603305438757, dphi_a_sw: -0.16047068079258223, bias: 0.07830923182389933}
    init:
      upper_body: {phi_b: 0.287918092655986, dphi_b: 0.2703235351022, bias: -0.024230163814233943}
      inter_leg: {phi_il: 0.16706164766512632, dphi_il: -0.23327116176211574, bias: 0.388041173061274}
      stance_knee: {phi_k_st: -0.6378394842659751, dphi_k_st: -1.340747110162887, bias: 0.6073173545947209}
      swing_knee: {phi_k_sw: -0.3337334820865678, dphi_k_sw: -0.4470395721015351, bias: -0.21152261228556454}
      stance_ankle: {phi_a_st: -1.975648345901538, dphi_a_st: 0.18782867187820537, bias: -0.26231240906973474}
      swing_ankle: {phi_a_sw: -0.008023157330164553, dphi_a_sw: -0.6583302808727354, bias: -0.18465743717164856}

- generation: 465
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.49265644951555637
    learning_rates: {upper_body: 0.13685944101085287, inter_leg: 0.15180415724188684, stance_knee: 0.017480949414600613, swing_knee: 0.12289417853454253, stance_ankle: 0.1986875235564176, swing_ankle: 0.1668056950171415}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9989918268432685, dphi_b: 0.594652916842992, bias: 0.47181894139150415}
      inter_leg: {phi_il: -1.7985144641680348, dphi_il: -0.7884942547026991, bias: 0.9353351725569783}
      stance_knee: {phi_k_st: -1.8809500893583495, dphi_k_st: -3.1037147561536718, bias: 1.9337112131915655}
      swing_knee: {phi_k_sw: -0.12818350605419732, dphi_k_sw: -0.15825347611355398, bias: 0.18026436204531812}
      stance_ankle: {phi_a_st: -3.0711262692555246, dphi_a_st: -0.06553265524501031, bias: -0.37751283118794754}
      swing_ankle: {phi_a_sw: -0.2152174955701665, dphi_a_sw: -0.09920802197402, bias: 0.09097137294648934}
    init:
      upper_body: {phi_b: 0.29529210038383474, dphi_b: 0.23369408982782897, bias: -0.011552660606082503}
      inter_leg: {phi_il: 0.14943978586768314, dphi_il: -0.24250099313929055, bias: 0.3104235532632031}
      stance_knee: {phi_k_st: -0.5986933152684378, dphi_k_st: -1.3328442518971246, bias: 0.5716481594460412}
      swing_knee: {phi_k_sw: -0.39656650556169776, dphi_k_sw: -0.4035074380913924, bias: -0.27062785548562623}
      stance_ankle: {phi_a_st: -1.9391172809695991, dphi_a_st: -0.009214848299069663, bias: -0.2384279443179224}
      swing_ankle: {phi_a_sw: -0.013964617906636029, dphi_a_sw: -0.6690065829281191, bias: -0.24148305756529453}

- generation: 466
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.38874686689902704
    learning_rates: {upper_body: 0.22973567900812725, inter_leg: 0.008146354171977848, stance_knee: 0.01570170886090957, swing_knee: 0.017515644748899203, stance_ankle: 0.366918021974567, swing_ankle: 0.43992822778123947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0016904575630123, dphi_b: 0.608468987549615, bias: 0.4472189347266347}
      inter_leg: {phi_il: -1.7979755526949015, dphi_il: -0.7152915384442424, bias: 0.9122609431790897}
      stance_knee: {phi_k_st: -1.8931124130137116, dphi_k_st: -3.152602859078723, bias: 1.9197848094448666}
      swing_knee: {phi_k_sw: -0.12520350335525546, dphi_k_sw: -0.15842822213727614, bias: 0.17972579202428737}
      stance_ankle: {phi_a_st: -3.0643964893465987, dphi_a_st: 0.013155861154998992, bias: -0.3565411706389231}
      swing_ankle: {phi_a_sw: -0.24993762872797995, dphi_a_sw: -0.08905301618808939, bias: 0.08942396363551279}
    init:
      upper_body: {phi_b: 0.29217470356926484, dphi_b: 0.23106797990684258, bias: -0.019511028466527258}
      inter_leg: {phi_il: 0.1494059439476736, dphi_il: -0.233031565415736, bias: 0.32009247260216084}
      stance_knee: {phi_k_st: -0.731442772615269, dphi_k_st: -1.2830447102231886, bias: 0.6014765782117585}
      swing_knee: {phi_k_sw: -0.37231057582195015, dphi_k_sw: -0.4059040341654161, bias: -0.2709093615032613}
      stance_ankle: {phi_a_st: -1.9407738030954884, dphi_a_st: 0.18659703800645536, bias: -0.26155267070627314}
      swing_ankle: {phi_a_sw: -0.01521096832059661, dphi_a_sw: -0.6945729775047169, bias: -0.19915352338993805}

- generation: 467
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.299506435810903
    learning_rates: {upper_body: 0.24488438635060447, inter_leg: 0.23007284770016326, stance_knee: 0.14220848769169342, swing_knee: 0.09681397934845469, stance_ankle: 0.09891820751775868, swing_ankle: 0.26002841486764955}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0186349050111212, dphi_b: 0.5753634213977455, bias: 0.46542708136079425}
      inter_leg: {phi_il: -1.8301520816165044, dphi_il: -0.8046208588078815, bias: 0.9369157441639172}
      stance_knee: {phi_k_st: -1.8747363649248692, dphi_k_st: -3.1528741133994767, bias: 1.8862850235984157}
      swing_knee: {phi_k_sw: -0.12293381864891763, dphi_k_sw: -0.15931396230955486, bias: 0.1778501638725841}
      stance_ankle: {phi_a_st: -3.0515390942341707, dphi_a_st: -0.07205845294384514, bias: -0.3945734040582718}
      swing_ankle: {phi_a_sw: -0.19597531571709295, dphi_a_sw: -0.11042190167583507, bias: 0.06471880326215977}
    init:
      upper_body: {phi_b: 0.3164902292600979, dphi_b: 0.2736582706641634, bias: -0.02093825874734475}
      inter_leg: {phi_il: 0.15977813454612078, dphi_il: -0.2329804319462959, bias: 0.3926733526162272}
      stance_knee: {phi_k_st: -0.6615642829926717, dphi_k_st: -1.3225310440047362, bias: 0.6056678915206939}
      swing_knee: {phi_k_sw: -0.3676596988388209, dphi_k_sw: -0.38997000749461136, bias: -0.23903202416686822}
      stance_ankle: {phi_a_st: -1.9012767962841828, dphi_a_st: 0.14287411032585062, bias: -0.25395957745579595}
      swing_ankle: {phi_a_sw: -0.024808933674968354, dphi_a_sw: -0.6748656082073536, bias: -0.22779876452671804}

- generation: 468
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3375537159180548
    learning_rates: {upper_body: 0.1681942477785589, inter_leg: 0.14890823332483724, stance_knee: 0.056807302077794, swing_knee: 0.17785491095445347, stance_ankle: 0.026561261842213246, swing_ankle: 0.13996364972856928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0349764629931413, dphi_b: 0.6110720976902686, bias: 0.47211836906509436}
      inter_leg: {phi_il: -1.8351110609666108, dphi_il: -0.7805797666763947, bias: 0.9158982369938323}
      stance_knee: {phi_k_st: -1.8550643803627416, dphi_k_st: -3.1509412862218826, bias: 1.9156695150077492}
      swing_knee: {phi_k_sw: -0.11569029890799723, dphi_k_sw: -0.15043874402350735, bias: 0.17268264837296204}
      stance_ankle: {phi_a_st: -3.0234332335919145, dphi_a_st: 0.013075047909782665, bias: -0.35812869366771444}
      swing_ankle: {phi_a_sw: -0.2417071092268802, dphi_a_sw: -0.09517221832727578, bias: 0.07871498805559005}
    init:
      upper_body: {phi_b: 0.30141704947185255, dphi_b: 0.21685090334949933, bias: 0.009751791634131606}
      inter_leg: {phi_il: 0.23665282790113143, dphi_il: -0.26018159864575763, bias: 0.3156435327403769}
      stance_knee: {phi_k_st: -0.6481304575906777, dphi_k_st: -1.2779698631757912, bias: 0.6029541952521569}
      swing_knee: {phi_k_sw: -0.3664569060395891, dphi_k_sw: -0.39215718237490493, bias: -0.2663281556562951}
      stance_ankle: {phi_a_st: -2.0338690380147795, dphi_a_st: 0.1860876335820637, bias: -0.26074963208576907}
      swing_ankle: {phi_a_sw: 0.028657568708768275, dphi_a_sw: -0.6875833152384433, bias: -0.21328214678877683}

- generation: 469
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2331870980590668
    learning_rates: {upper_body: 0.2538948257992726, inter_leg: 0.07983006283200703, stance_knee: 0.006211315405687937, swing_knee: 0.1355876728641769, stance_ankle: 0.5085277200371363, swing_ankle: 0.46534134907153024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.010281078593583, dphi_b: 0.6334486011642803, bias: 0.4301089905654019}
      inter_leg: {phi_il: -1.8130642229065972, dphi_il: -0.829052045416811, bias: 0.9381057699447809}
      stance_knee: {phi_k_st: -1.8443958150209603, dphi_k_st: -3.105501793852102, bias: 1.9028070221390305}
      swing_knee: {phi_k_sw: -0.10470363649097593, dphi_k_sw: -0.1728113611730632, bias: 0.1796203827745469}
      stance_ankle: {phi_a_st: -3.0135359968923203, dphi_a_st: 0.03847265020281529, bias: -0.3939107024812351}
      swing_ankle: {phi_a_sw: -0.22315724497379152, dphi_a_sw: -0.16395959007394642, bias: 0.08466136833453146}
    init:
      upper_body: {phi_b: 0.3128095837235002, dphi_b: 0.2632484810736308, bias: -0.029261530190984625}
      inter_leg: {phi_il: 0.17138769431845752, dphi_il: -0.2253313089216467, bias: 0.30893284323475634}
      stance_knee: {phi_k_st: -0.7049550574548045, dphi_k_st: -1.3417668335103432, bias: 0.6054693486333246}
      swing_knee: {phi_k_sw: -0.33193894890919273, dphi_k_sw: -0.47215876435613585, bias: -0.2778752703799995}
      stance_ankle: {phi_a_st: -2.0141419950007307, dphi_a_st: 0.1864547191213493, bias: -0.23840581981063716}
      swing_ankle: {phi_a_sw: 0.09902081234625146, dphi_a_sw: -0.7033281259125772, bias: -0.2510002497486922}

- generation: 470
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3375537159180548
    learning_rates: {upper_body: 0.1681942477785589, inter_leg: 0.14890823332483724, stance_knee: 0.006211315405687937, swing_knee: 0.11905112098171697, stance_ankle: 0.5085277200371363, swing_ankle: 0.13996364972856928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0349764629931413, dphi_b: 0.6334486011642803, bias: 0.4301089905654019}
      inter_leg: {phi_il: -1.8292332913286797, dphi_il: -0.829052045416811, bias: 0.9158982369938323}
      stance_knee: {phi_k_st: -1.8443958150209603, dphi_k_st: -3.105501793852102, bias: 1.890092667966448}
      swing_knee: {phi_k_sw: -0.12002682690498742, dphi_k_sw: -0.1728113611730632, bias: 0.1796203827745469}
      stance_ankle: {phi_a_st: -3.0135359968923203, dphi_a_st: 0.026469267568123168, bias: -0.3939107024812351}
      swing_ankle: {phi_a_sw: -0.22315724497379152, dphi_a_sw: -0.16395959007394642, bias: 0.07871498805559005}
    init:
      upper_body: {phi_b: 0.30141704947185255, dphi_b: 0.2632484810736308, bias: -0.029261530190984625}
      inter_leg: {phi_il: 0.16100177656549355, dphi_il: -0.2253313089216467, bias: 0.3156435327403769}
      stance_knee: {phi_k_st: -0.7049550574548045, dphi_k_st: -1.3417668335103432, bias: 0.6101326160933592}
      swing_knee: {phi_k_sw: -0.36879129156329515, dphi_k_sw: -0.47215876435613585, bias: -0.2778752703799995}
      stance_ankle: {phi_a_st: -2.0141419950007307, dphi_a_st: 0.15851019084204868, bias: -0.23840581981063716}
      swing_ankle: {phi_a_sw: 0.09902081234625146, dphi_a_sw: -0.7033281259125772, bias: -0.21328214678877683}

- generation: 471
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.777365120894766
    learning_rates: {upper_body: 0.259949736151708, inter_leg: 0.17866155171141462, stance_knee: 0.011202124515282172, swing_knee: 0.02333383354542882, stance_ankle: 0.2519796643256834, swing_ankle: 0.09742301326068564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9766226504833889, dphi_b: 0.6461912787700158, bias: 0.4136572635891574}
      inter_leg: {phi_il: -1.8180897498095003, dphi_il: -0.8086192259403975, bias: 0.9423786138196347}
      stance_knee: {phi_k_st: -1.8722575698431616, dphi_k_st: -3.100153776543281, bias: 1.9222363641048115}
      swing_knee: {phi_k_sw: -0.1318031706962742, dphi_k_sw: -0.16584368652916207, bias: 0.17267727446836784}
      stance_ankle: {phi_a_st: -2.946075453132108, dphi_a_st: -0.03687052595294893, bias: -0.3537909737841144}
      swing_ankle: {phi_a_sw: -0.23466859320808825, dphi_a_sw: -0.12679066379321155, bias: 0.06709628699946858}
    init:
      upper_body: {phi_b: 0.27690366152408374, dphi_b: 0.24829239148504945, bias: 0.017950796366252728}
      inter_leg: {phi_il: 0.22293696668840018, dphi_il: -0.26554406870481034, bias: 0.3976060349039878}
      stance_knee: {phi_k_st: -0.6383075884480672, dphi_k_st: -1.35545157190065, bias: 0.6065703711388859}
      swing_knee: {phi_k_sw: -0.3713002518235992, dphi_k_sw: -0.44640729454720485, bias: -0.28281496070820256}
      stance_ankle: {phi_a_st: -1.881914050013596, dphi_a_st: -0.09091207721788591, bias: -0.23434620839578163}
      swing_ankle: {phi_a_sw: -0.010791110406295053, dphi_a_sw: -0.6511883040026573, bias: -0.0937950523474678}

- generation: 472
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6690073933351284
    learning_rates: {upper_body: 0.21052164666800605, inter_leg: 0.05304682030625009, stance_knee: 0.05609697882954663, swing_knee: 0.16596108701654141, stance_ankle: 0.1790213896825042, swing_ankle: 0.11614248711855427}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.015192609109077, dphi_b: 0.5567477714457771, bias: 0.42449376935155614}
      inter_leg: {phi_il: -1.8295607338099127, dphi_il: -0.8010477874535152, bias: 0.9342353881674154}
      stance_knee: {phi_k_st: -1.8672106001711448, dphi_k_st: -3.1825400902803915, bias: 1.9223566376758634}
      swing_knee: {phi_k_sw: -0.12199519118561658, dphi_k_sw: -0.17399912545555893, bias: 0.16244851665110124}
      stance_ankle: {phi_a_st: -3.08539581122661, dphi_a_st: -0.003021834743310581, bias: -0.3988948129788551}
      swing_ankle: {phi_a_sw: -0.2508973287064359, dphi_a_sw: -0.1239306643508904, bias: 0.06614216507711564}
    init:
      upper_body: {phi_b: 0.27752729485155264, dphi_b: 0.26499035725601017, bias: 0.028643784431989117}
      inter_leg: {phi_il: 0.1609653603202336, dphi_il: -0.22400256048007716, bias: 0.3733970727493171}
      stance_knee: {phi_k_st: -0.6421511323790309, dphi_k_st: -1.32916525436011, bias: 0.609600006130629}
      swing_knee: {phi_k_sw: -0.3729112721765341, dphi_k_sw: -0.43815437825689835, bias: -0.253377427663818}
      stance_ankle: {phi_a_st: -1.9271246707980731, dphi_a_st: 0.13669521627517542, bias: -0.26633650468366793}
      swing_ankle: {phi_a_sw: 0.04845608601532762, dphi_a_sw: -0.6627280823050615, bias: -0.17984304518876731}

- generation: 473
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6918254178415177
    learning_rates: {upper_body: 0.22620594809683242, inter_leg: 0.41004209546621406, stance_knee: 0.0006899995979941023, swing_knee: 0.1260466154136098, stance_ankle: 0.14420167779095194, swing_ankle: 0.1348956237754306}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0352963491173404, dphi_b: 0.6174475590112031, bias: 0.441243324148884}
      inter_leg: {phi_il: -1.8095725014092765, dphi_il: -0.830330952228468, bias: 0.937223462492045}
      stance_knee: {phi_k_st: -1.8899162518208077, dphi_k_st: -3.191275209020998, bias: 1.92734946183788}
      swing_knee: {phi_k_sw: -0.09550255048016801, dphi_k_sw: -0.17791210075453864, bias: 0.15834959207957428}
      stance_ankle: {phi_a_st: -2.965470872962952, dphi_a_st: -0.058511772102497195, bias: -0.4009863382174812}
      swing_ankle: {phi_a_sw: -0.21981038614464407, dphi_a_sw: -0.11796579616321373, bias: 0.07175258119051094}
    init:
      upper_body: {phi_b: 0.2773738879706759, dphi_b: 0.2829170508347656, bias: -0.00806543051100948}
      inter_leg: {phi_il: 0.22726035342495046, dphi_il: -0.19750994658968352, bias: 0.3871347673710432}
      stance_knee: {phi_k_st: -0.6303532396783371, dphi_k_st: -1.322557541066461, bias: 0.6299445740490786}
      swing_knee: {phi_k_sw: -0.335569703790994, dphi_k_sw: -0.38893917778226506, bias: -0.2321975586034572}
      stance_ankle: {phi_a_st: -1.8932990517781445, dphi_a_st: -0.09158319994920142, bias: -0.22465469590838302}
      swing_ankle: {phi_a_sw: 0.07913252119634333, dphi_a_sw: -0.6993618498562522, bias: -0.21425823546312334}

- generation: 474
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.07010523336169358
    learning_rates: {upper_body: 0.2837723734219635, inter_leg: 0.49457523209332355, stance_knee: 0.051089072585895186, swing_knee: 0.05295977623159731, stance_ankle: 0.19867571245262314, swing_ankle: 0.08775351209864389}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9976762384292632, dphi_b: 0.6574750175666342, bias: 0.4106034550254368}
      inter_leg: {phi_il: -1.8393047091728365, dphi_il: -0.7306624331661162, bias: 0.9088870294095566}
      stance_knee: {phi_k_st: -1.8786536268309257, dphi_k_st: -3.17927387777244, bias: 1.9272956365294664}
      swing_knee: {phi_k_sw: -0.10850287560456495, dphi_k_sw: -0.1692340746259502, bias: 0.15291111289482207}
      stance_ankle: {phi_a_st: -2.9935535577711336, dphi_a_st: -0.009484911469799403, bias: -0.3887111012256388}
      swing_ankle: {phi_a_sw: -0.29354619495563394, dphi_a_sw: -0.12932891961140158, bias: 0.08005359953329565}
    init:
      upper_body: {phi_b: 0.26690448243202664, dphi_b: 0.22826789446550275, bias: 0.017593821252061038}
      inter_leg: {phi_il: 0.311304139082042, dphi_il: -0.2785061360012659, bias: 0.3473087526802856}
      stance_knee: {phi_k_st: -0.5825341635788801, dphi_k_st: -1.3225451890411632, bias: 0.6294383818056648}
      swing_knee: {phi_k_sw: -0.3471580804720278, dphi_k_sw: -0.44263977326946957, bias: -0.20052869382949987}
      stance_ankle: {phi_a_st: -1.974547918328584, dphi_a_st: 0.1695363620342829, bias: -0.23127685196379133}
      swing_ankle: {phi_a_sw: 0.0702372536019308, dphi_a_sw: -0.6594120649695339, bias: -0.1935214033163382}

- generation: 475
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1313084306984233
    learning_rates: {upper_body: 0.2837723734219635, inter_leg: 0.34385524271194795, stance_knee: 0.0034129491240326992, swing_knee: 0.008928852592876832, stance_ankle: 0.19867571245262314, swing_ankle: 0.23517220401503147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0308327412479577, dphi_b: 0.6574750175666342, bias: 0.4106034550254368}
      inter_leg: {phi_il: -1.839911855297581, dphi_il: -0.7306624331661162, bias: 0.9088870294095566}
      stance_knee: {phi_k_st: -1.8786536268309257, dphi_k_st: -3.191435742080508, bias: 1.9272956365294664}
      swing_knee: {phi_k_sw: -0.09833459468983938, dphi_k_sw: -0.18765076731886454, bias: 0.15291111289482207}
      stance_ankle: {phi_a_st: -2.9546862991243716, dphi_a_st: -0.041956978996284144, bias: -0.3887111012256388}
      swing_ankle: {phi_a_sw: -0.22808687686557946, dphi_a_sw: -0.12932891961140158, bias: 0.07981099781365517}
    init:
      upper_body: {phi_b: 0.26021738284723456, dphi_b: 0.22826789446550275, bias: 0.017593821252061038}
      inter_leg: {phi_il: 0.22502178357789918, dphi_il: -0.2785061360012659, bias: 0.3473087526802856}
      stance_knee: {phi_k_st: -0.5825341635788801, dphi_k_st: -1.3228057209780462, bias: 0.6294383818056648}
      swing_knee: {phi_k_sw: -0.34341911756655147, dphi_k_sw: -0.39540141941073154, bias: -0.20052869382949987}
      stance_ankle: {phi_a_st: -1.9008578597396004, dphi_a_st: -0.09093322133527766, bias: -0.23127685196379133}
      swing_ankle: {phi_a_sw: 0.06217872695306961, dphi_a_sw: -0.6594120649695339, bias: -0.20186385663980252}

- generation: 476
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7692255383836909
    learning_rates: {upper_body: 0.38853005356795484, inter_leg: 0.42262323395384077, stance_knee: 0.015618842049078492, swing_knee: 0.030072015793314276, stance_ankle: 0.07619203761984093, swing_ankle: 0.030785285409703655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9702426012009097, dphi_b: 0.6513793214045096, bias: 0.4005374752025132}
      inter_leg: {phi_il: -1.8167816137140582, dphi_il: -0.8340764816996862, bias: 0.9267417133808831}
      stance_knee: {phi_k_st: -1.8954325331008632, dphi_k_st: -3.1897819511276744, bias: 1.9296884196042086}
      swing_knee: {phi_k_sw: -0.101251229273224, dphi_k_sw: -0.18561315847793736, bias: 0.15120255546704783}
      stance_ankle: {phi_a_st: -3.0031682600947933, dphi_a_st: -0.03291114706753398, bias: -0.3688684518389781}
      swing_ankle: {phi_a_sw: -0.24512023705673183, dphi_a_sw: -0.07596376343488966, bias: 0.07372169403730873}
    init:
      upper_body: {phi_b: 0.2751949119920687, dphi_b: 0.24724174777339183, bias: 0.044392247024593816}
      inter_leg: {phi_il: 0.22275974825607983, dphi_il: -0.24024969558465292, bias: 0.3892912662873178}
      stance_knee: {phi_k_st: -0.62896743797257, dphi_k_st: -1.3219648365434478, bias: 0.6312552121658268}
      swing_knee: {phi_k_sw: -0.32800473550881865, dphi_k_sw: -0.3985597391902907, bias: -0.2524937398971095}
      stance_ankle: {phi_a_st: -1.9727142308627998, dphi_a_st: 0.1808007714217058, bias: -0.19298577974160847}
      swing_ankle: {phi_a_sw: 0.04557295480045598, dphi_a_sw: -0.699513121774293, bias: -0.19955968023164475}

- generation: 477
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.980364796686286
    learning_rates: {upper_body: 0.23942630344043386, inter_leg: 0.30560291674729273, stance_knee: 0.052781790774631375, swing_knee: 0.22791143480078563, stance_ankle: 0.041370229994036806, swing_ankle: 0.10896444318395733}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9992455173083761, dphi_b: 0.6252306989919602, bias: 0.40321950021578123}
      inter_leg: {phi_il: -1.8302325566000663, dphi_il: -0.8437061663664724, bias: 0.8970434556526727}
      stance_knee: {phi_k_st: -1.8772369361444021, dphi_k_st: -3.177677982683314, bias: 1.8995651831179194}
      swing_knee: {phi_k_sw: -0.10695400264218509, dphi_k_sw: -0.18505686937451335, bias: 0.1716885326298914}
      stance_ankle: {phi_a_st: -3.0787910135787344, dphi_a_st: -0.03106183969409287, bias: -0.3967098480750632}
      swing_ankle: {phi_a_sw: -0.2631028306622026, dphi_a_sw: -0.1167445606782496, bias: 0.09576622523859186}
    init:
      upper_body: {phi_b: 0.2540509136456851, dphi_b: 0.23266427704219078, bias: -0.03470080451502797}
      inter_leg: {phi_il: 0.2545954656944831, dphi_il: -0.32287566516832844, bias: 0.3982778711525459}
      stance_knee: {phi_k_st: -0.6530010860323813, dphi_k_st: -1.3328572373953782, bias: 0.6127820574623443}
      swing_knee: {phi_k_sw: -0.36955900150064425, dphi_k_sw: -0.3977619054333415, bias: -0.19421454092289506}
      stance_ankle: {phi_a_st: -1.9137046204743433, dphi_a_st: -0.07359264451421597, bias: -0.227855413377587}
      swing_ankle: {phi_a_sw: -0.007773976651491978, dphi_a_sw: -0.6644600051642263, bias: -0.15811046609780965}

- generation: 478
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8407059500009563
    learning_rates: {upper_body: 0.1896005203701884, inter_leg: 0.16695125131808367, stance_knee: 0.030405496320772253, swing_knee: 0.2946438579457262, stance_ankle: 0.17287817621874488, swing_ankle: 0.17554910686124958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9772699792067849, dphi_b: 0.6403442682187357, bias: 0.4144223812497962}
      inter_leg: {phi_il: -1.8158847798459739, dphi_il: -0.8505377757828779, bias: 0.950145664861493}
      stance_knee: {phi_k_st: -1.8790850369862022, dphi_k_st: -3.17738710529692, bias: 1.8947199312322913}
      swing_knee: {phi_k_sw: -0.11630602679800882, dphi_k_sw: -0.17948334950408312, bias: 0.16169609214064584}
      stance_ankle: {phi_a_st: -2.9682235721391677, dphi_a_st: -0.0116767205228624, bias: -0.3507591251975206}
      swing_ankle: {phi_a_sw: -0.271896379243357, dphi_a_sw: -0.12021701353402484, bias: 0.0878881473796409}
    init:
      upper_body: {phi_b: 0.2879677045842779, dphi_b: 0.23457004432267548, bias: 0.01403275342667106}
      inter_leg: {phi_il: 0.27575003298541584, dphi_il: -0.2549839090438913, bias: 0.41493399108182455}
      stance_knee: {phi_k_st: -0.6522471476016195, dphi_k_st: -1.343145417231374, bias: 0.6182920129736826}
      swing_knee: {phi_k_sw: -0.3682574790969758, dphi_k_sw: -0.38842655384109376, bias: -0.2723758276789871}
      stance_ankle: {phi_a_st: -1.8777336684085564, dphi_a_st: -0.0698438471778628, bias: -0.26365598982966965}
      swing_ankle: {phi_a_sw: -0.011614052773285173, dphi_a_sw: -0.6403863124154413, bias: -0.15513827920407716}

- generation: 479
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20656178798158137
    learning_rates: {upper_body: 0.21525667415678973, inter_leg: 0.1389667825541762, stance_knee: 0.02237903298065727, swing_knee: 0.043552103712625925, stance_ankle: 0.0548763981089896, swing_ankle: 0.0917222694718459}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9864079640218525, dphi_b: 0.6250117370124701, bias: 0.4110372942796334}
      inter_leg: {phi_il: -1.8265306013379285, dphi_il: -0.8325342076660719, bias: 0.9245230851989762}
      stance_knee: {phi_k_st: -1.8716666987491501, dphi_k_st: -3.1833671235367214, bias: 1.9175519742536062}
      swing_knee: {phi_k_sw: -0.10049329339837298, dphi_k_sw: -0.21230175315100647, bias: 0.16018972013306906}
      stance_ankle: {phi_a_st: -2.9138710191517454, dphi_a_st: -0.007638111607001879, bias: -0.3419530882863468}
      swing_ankle: {phi_a_sw: -0.2622999812139856, dphi_a_sw: -0.13029722378771613, bias: 0.11054811966381}
    init:
      upper_body: {phi_b: 0.2719776531839614, dphi_b: 0.24241949999717327, bias: 0.007974997640023308}
      inter_leg: {phi_il: 0.2589721471899509, dphi_il: -0.3249100049740091, bias: 0.4170721457768276}
      stance_knee: {phi_k_st: -0.6331791938969444, dphi_k_st: -1.3406815256739693, bias: 0.6245209108973997}
      swing_knee: {phi_k_sw: -0.3166797847697262, dphi_k_sw: -0.370957653131247, bias: -0.26956307887266495}
      stance_ankle: {phi_a_st: -2.0171328145421126, dphi_a_st: 0.21811072948648366, bias: -0.27571088516268905}
      swing_ankle: {phi_a_sw: 0.005205143950701279, dphi_a_sw: -0.6501497286270596, bias: -0.17137716796354324}

- generation: 480
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8288894153500429
    learning_rates: {upper_body: 0.20694578655061618, inter_leg: 0.12270307252799639, stance_knee: 0.025845880714034423, swing_knee: 0.15458109585910665, stance_ankle: 0.0009232978905985914, swing_ankle: 0.050687264325414295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0212044845400206, dphi_b: 0.6056068970067034, bias: 0.4285476683967007}
      inter_leg: {phi_il: -1.884605731468252, dphi_il: -0.7950951291119546, bias: 0.93981062232885}
      stance_knee: {phi_k_st: -1.8785000394347509, dphi_k_st: -3.176698709680294, bias: 1.9078550145833033}
      swing_knee: {phi_k_sw: -0.12467364341691162, dphi_k_sw: -0.1878867259510075, bias: 0.16046680790093312}
      stance_ankle: {phi_a_st: -2.8249278784836416, dphi_a_st: -0.008503973750473674, bias: -0.35114604051083526}
      swing_ankle: {phi_a_sw: -0.22926888934473358, dphi_a_sw: -0.0951671678413479, bias: 0.07749814458955864}
    init:
      upper_body: {phi_b: 0.294896914307152, dphi_b: 0.1680728439921559, bias: -0.0055916515920746875}
      inter_leg: {phi_il: 0.2558158921032787, dphi_il: -0.3335250055617676, bias: 0.4161490837431284}
      stance_knee: {phi_k_st: -0.6498288006693396, dphi_k_st: -1.343691510514237, bias: 0.6250130030760634}
      swing_knee: {phi_k_sw: -0.36548744033399083, dphi_k_sw: -0.4277025868351785, bias: -0.27426748462623335}
      stance_ankle: {phi_a_st: -2.005998849876274, dphi_a_st: 0.12511275337435224, bias: -0.26297478635831106}
      swing_ankle: {phi_a_sw: 0.0209594290135772, dphi_a_sw: -0.7044999259288662, bias: -0.21084860773173925}

- generation: 481
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.006306133693947
    learning_rates: {upper_body: 0.28651187111854287, inter_leg: 0.5920278808391396, stance_knee: 0.084280113245559, swing_knee: 0.012278979053191197, stance_ankle: 0.14758528003782917, swing_ankle: 0.27474485212277944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.984874262640876, dphi_b: 0.6369082301618306, bias: 0.38311826080747335}
      inter_leg: {phi_il: -1.9289744539930052, dphi_il: -0.7548145627456587, bias: 0.900293864809572}
      stance_knee: {phi_k_st: -1.8887134790109874, dphi_k_st: -3.161969256052713, bias: 1.8978869213204945}
      swing_knee: {phi_k_sw: -0.10651797526893408, dphi_k_sw: -0.187003048432688, bias: 0.162737918409747}
      stance_ankle: {phi_a_st: -2.982096175223948, dphi_a_st: -0.0023322582991752144, bias: -0.38520361822122756}
      swing_ankle: {phi_a_sw: -0.2693146065724198, dphi_a_sw: -0.0687645657134291, bias: 0.09654531422944873}
    init:
      upper_body: {phi_b: 0.27421438557905814, dphi_b: 0.30965102326885446, bias: 0.005409277977827398}
      inter_leg: {phi_il: 0.21991557494850905, dphi_il: -0.19768861957789324, bias: 0.4372913294498636}
      stance_knee: {phi_k_st: -0.6432682535323758, dphi_k_st: -1.333200649534171, bias: 0.6255865005878519}
      swing_knee: {phi_k_sw: -0.35154385602116955, dphi_k_sw: -0.3931956191657022, bias: -0.23316314931638585}
      stance_ankle: {phi_a_st: -1.9420687218143395, dphi_a_st: 0.22597030886571864, bias: -0.26242155499301234}
      swing_ankle: {phi_a_sw: 0.01909250879582652, dphi_a_sw: -0.6609240106943852, bias: -0.17309583471308934}

- generation: 482
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8768487189476637
    learning_rates: {upper_body: 0.12718534514344534, inter_leg: 0.24820894332120907, stance_knee: 0.02052432845764465, swing_knee: 0.2053703419858022, stance_ankle: 0.24518886145808821, swing_ankle: 0.15112241277936672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9897907156321063, dphi_b: 0.6108784877842892, bias: 0.43446642205672015}
      inter_leg: {phi_il: -1.8033035188997408, dphi_il: -0.814644612318113, bias: 0.97366175560097}
      stance_knee: {phi_k_st: -1.8715470064974837, dphi_k_st: -3.1772684224937215, bias: 1.9341822538328224}
      swing_knee: {phi_k_sw: -0.12814800172731475, dphi_k_sw: -0.18162156563849408, bias: 0.14507906486946784}
      stance_ankle: {phi_a_st: -2.9644487147932055, dphi_a_st: -0.024998645863126494, bias: -0.39922410379392886}
      swing_ankle: {phi_a_sw: -0.2773136769526945, dphi_a_sw: -0.13215026864637275, bias: 0.07827964794918169}
    init:
      upper_body: {phi_b: 0.276818917536221, dphi_b: 0.2682582376686471, bias: 0.008967634476440915}
      inter_leg: {phi_il: 0.29558258378237445, dphi_il: -0.24744079972848418, bias: 0.4614487964606786}
      stance_knee: {phi_k_st: -0.6510944365570782, dphi_k_st: -1.3414329959262223, bias: 0.6095947796527212}
      swing_knee: {phi_k_sw: -0.36856746082368563, dphi_k_sw: -0.441869475072889, bias: -0.21545256338517302}
      stance_ankle: {phi_a_st: -1.8662528634011972, dphi_a_st: 0.1965507426227943, bias: -0.2378523152739633}
      swing_ankle: {phi_a_sw: -0.016677966331142383, dphi_a_sw: -0.6266490893016281, bias: -0.14816902826156983}

- generation: 483
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0570877754166672
    learning_rates: {upper_body: 0.22063964734770852, inter_leg: 0.1371674892238019, stance_knee: 0.03998623892611665, swing_knee: 0.10253090171830226, stance_ankle: 0.42045096988744585, swing_ankle: 0.1418458814671715}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9502059324453971, dphi_b: 0.6094753444885095, bias: 0.38378261228591526}
      inter_leg: {phi_il: -1.8322246029095939, dphi_il: -0.7828102885525269, bias: 0.9353278463770338}
      stance_knee: {phi_k_st: -1.8678677653573112, dphi_k_st: -3.187006936926619, bias: 1.9203870953016626}
      swing_knee: {phi_k_sw: -0.12500123894401272, dphi_k_sw: -0.18915017218374414, bias: 0.1582058079545935}
      stance_ankle: {phi_a_st: -2.95792628254211, dphi_a_st: -0.03234443846345289, bias: -0.35148105697589827}
      swing_ankle: {phi_a_sw: -0.2752225383142076, dphi_a_sw: -0.12135985231575344, bias: 0.08933725737204717}
    init:
      upper_body: {phi_b: 0.2709852076186354, dphi_b: 0.2243262118213472, bias: 0.02336403334294815}
      inter_leg: {phi_il: 0.2615872007146725, dphi_il: -0.27479882060324873, bias: 0.41345220027939805}
      stance_knee: {phi_k_st: -0.6204789334183995, dphi_k_st: -1.2806873545520971, bias: 0.6276299037633181}
      swing_knee: {phi_k_sw: -0.3640318113814065, dphi_k_sw: -0.39379678147747854, bias: -0.19572216728438843}
      stance_ankle: {phi_a_st: -1.9522575313456456, dphi_a_st: -0.08230515766810245, bias: -0.2650107119338009}
      swing_ankle: {phi_a_sw: -0.013384063537665771, dphi_a_sw: -0.6722174782222226, bias: -0.17128035339449077}

- generation: 484
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0570877754166672
    learning_rates: {upper_body: 0.22063964734770852, inter_leg: 0.2053679502830094, stance_knee: 0.2095832156054943, swing_knee: 0.10253090171830226, stance_ankle: 0.42045096988744585, swing_ankle: 0.1171520418041069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9502059324453971, dphi_b: 0.5533899302541204, bias: 0.38378261228591526}
      inter_leg: {phi_il: -1.8058629477622195, dphi_il: -0.7994219128301379, bias: 0.9353278463770338}
      stance_knee: {phi_k_st: -1.874335809807555, dphi_k_st: -3.187006936926619, bias: 1.9203870953016626}
      swing_knee: {phi_k_sw: -0.12598655426463912, dphi_k_sw: -0.18915017218374414, bias: 0.1582058079545935}
      stance_ankle: {phi_a_st: -2.95792628254211, dphi_a_st: -0.03234443846345289, bias: -0.34163108142744136}
      swing_ankle: {phi_a_sw: -0.25729498127835476, dphi_a_sw: -0.0847293944868952, bias: 0.08176136735924741}
    init:
      upper_body: {phi_b: 0.2709852076186354, dphi_b: 0.20549520791218226, bias: 0.02336403334294815}
      inter_leg: {phi_il: 0.29396611540338263, dphi_il: -0.20417132016767034, bias: 0.41345220027939805}
      stance_knee: {phi_k_st: -0.6157145827023864, dphi_k_st: -1.2806873545520971, bias: 0.6276299037633181}
      swing_knee: {phi_k_sw: -0.3698119450216851, dphi_k_sw: -0.39379678147747854, bias: -0.19572216728438843}
      stance_ankle: {phi_a_st: -1.9522575313456456, dphi_a_st: -0.08230515766810245, bias: -0.23646013961415205}
      swing_ankle: {phi_a_sw: -0.024309231884192265, dphi_a_sw: -0.6383529367472526, bias: -0.14932527092878342}

- generation: 485
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.915745843155706
    learning_rates: {upper_body: 0.29296864756731095, inter_leg: 0.1274469652746327, stance_knee: 0.07637619435724935, swing_knee: 0.08542105322577477, stance_ankle: 0.3041015982944486, swing_ankle: 0.16939841635708705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9973415063746222, dphi_b: 0.6287728307474635, bias: 0.43907985040578934}
      inter_leg: {phi_il: -1.8396044704973626, dphi_il: -0.8186163096122087, bias: 0.971404069525037}
      stance_knee: {phi_k_st: -1.8965791390360047, dphi_k_st: -3.180334193524202, bias: 1.925633793627998}
      swing_knee: {phi_k_sw: -0.13034434365711153, dphi_k_sw: -0.1802508516753663, bias: 0.1789865813665518}
      stance_ankle: {phi_a_st: -2.9429858308131287, dphi_a_st: -0.040426244398563724, bias: -0.3596708339640184}
      swing_ankle: {phi_a_sw: -0.2769591748225956, dphi_a_sw: -0.11636903543453576, bias: 0.07765860995289413}
    init:
      upper_body: {phi_b: 0.2773776461231502, dphi_b: 0.23258593374619072, bias: 0.002229298596665711}
      inter_leg: {phi_il: 0.31815423521897246, dphi_il: -0.2088418257385432, bias: 0.4704167578617556}
      stance_knee: {phi_k_st: -0.6260070853416357, dphi_k_st: -1.3493589601358322, bias: 0.6192853818576022}
      swing_knee: {phi_k_sw: -0.36196523641494055, dphi_k_sw: -0.4108531620680745, bias: -0.21055622525210432}
      stance_ankle: {phi_a_st: -1.8735444373214896, dphi_a_st: -0.038699529949467196, bias: -0.2552576310701375}
      swing_ankle: {phi_a_sw: -0.021033875808743406, dphi_a_sw: -0.6292773108277976, bias: -0.14906190202770414}

- generation: 486
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7614744701150912
    learning_rates: {upper_body: 0.15786402849529257, inter_leg: 0.03880715596961967, stance_knee: 0.07434899877340367, swing_knee: 0.1119225633363378, stance_ankle: 0.2428760673175185, swing_ankle: 0.07443640920364603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9966275180516867, dphi_b: 0.6551379010483916, bias: 0.4527481422804477}
      inter_leg: {phi_il: -1.837080201742021, dphi_il: -0.7715401104480594, bias: 0.9326824323296352}
      stance_knee: {phi_k_st: -1.901847443583447, dphi_k_st: -3.1769749988717804, bias: 1.9259268725466583}
      swing_knee: {phi_k_sw: -0.14405946684769078, dphi_k_sw: -0.17714845552210634, bias: 0.17903714566480397}
      stance_ankle: {phi_a_st: -2.9364243162463315, dphi_a_st: -0.1178066356631503, bias: -0.3578041477885617}
      swing_ankle: {phi_a_sw: -0.2291090673822656, dphi_a_sw: -0.10555696475438194, bias: 0.08102005108601645}
    init:
      upper_body: {phi_b: 0.2785586153287818, dphi_b: 0.249949211222481, bias: -0.0004558232812610576}
      inter_leg: {phi_il: 0.2685918679296977, dphi_il: -0.2830637403631156, bias: 0.41434272859419546}
      stance_knee: {phi_k_st: -0.6261104345091069, dphi_k_st: -1.3575221845253589, bias: 0.6206227558109357}
      swing_knee: {phi_k_sw: -0.3658411289052092, dphi_k_sw: -0.40973517348252614, bias: -0.21296098396593807}
      stance_ankle: {phi_a_st: -1.868119705892803, dphi_a_st: -0.11044810333645594, bias: -0.26229518799906837}
      swing_ankle: {phi_a_sw: 0.017880765442332504, dphi_a_sw: -0.710082462379252, bias: -0.15091484984771367}

- generation: 487
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0017362455772807
    learning_rates: {upper_body: 0.12162701440451236, inter_leg: 0.17049076185952042, stance_knee: 0.37068127776787446, swing_knee: 0.02990591365988824, stance_ankle: 0.20730118883137316, swing_ankle: 0.17175119982809986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9857550231286626, dphi_b: 0.5882790824586794, bias: 0.41032629540964344}
      inter_leg: {phi_il: -1.782825485450105, dphi_il: -0.800572147244793, bias: 0.9043943130607339}
      stance_knee: {phi_k_st: -1.8832768249168472, dphi_k_st: -3.170170462096313, bias: 1.9278846885121723}
      swing_knee: {phi_k_sw: -0.11315296652504096, dphi_k_sw: -0.17768816414225824, bias: 0.17032672983527586}
      stance_ankle: {phi_a_st: -2.9980320138961325, dphi_a_st: 0.035158946857037805, bias: -0.3216385685443704}
      swing_ankle: {phi_a_sw: -0.26503543383923467, dphi_a_sw: -0.1137675859790147, bias: 0.0876462453901959}
    init:
      upper_body: {phi_b: 0.30821274164504464, dphi_b: 0.188042389309154, bias: 0.028293034713329453}
      inter_leg: {phi_il: 0.25802168108471346, dphi_il: -0.2676357627829055, bias: 0.45027042777361387}
      stance_knee: {phi_k_st: -0.6257150642434938, dphi_k_st: -1.29887816463919, bias: 0.6436515409014364}
      swing_knee: {phi_k_sw: -0.3754796251011203, dphi_k_sw: -0.4346108026473412, bias: -0.3005687283251574}
      stance_ankle: {phi_a_st: -1.8843577886874143, dphi_a_st: 0.19921509076339045, bias: -0.2563019577842056}
      swing_ankle: {phi_a_sw: 0.013084541149969266, dphi_a_sw: -0.6464614477633378, bias: -0.15180605191338017}

- generation: 488
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1156640284968584
    learning_rates: {upper_body: 0.07726578180287205, inter_leg: 0.06990593134222811, stance_knee: 0.0693836966642688, swing_knee: 0.11405347884092273, stance_ankle: 0.35039236012943126, swing_ankle: 0.062053672041864516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0025021042534275, dphi_b: 0.652288753417878, bias: 0.4304218743727955}
      inter_leg: {phi_il: -1.8721902461671658, dphi_il: -0.8135529423608047, bias: 0.9321532777570077}
      stance_knee: {phi_k_st: -1.8935535308008604, dphi_k_st: -3.1711957098550534, bias: 1.9158763452529926}
      swing_knee: {phi_k_sw: -0.14143821628565112, dphi_k_sw: -0.17891735107892034, bias: 0.16113344369258398}
      stance_ankle: {phi_a_st: -2.977024601106376, dphi_a_st: -0.0025845635539871008, bias: -0.3340262860252994}
      swing_ankle: {phi_a_sw: -0.24406642271017248, dphi_a_sw: -0.12005830864057063, bias: 0.08093981454235182}
    init:
      upper_body: {phi_b: 0.2758583583845139, dphi_b: 0.25848853849247627, bias: 0.010392123794818225}
      inter_leg: {phi_il: 0.20239706044990993, dphi_il: -0.20987502214725542, bias: 0.4189788075680056}
      stance_knee: {phi_k_st: -0.6226496002081232, dphi_k_st: -1.3579376667562233, bias: 0.601504801073091}
      swing_knee: {phi_k_sw: -0.35365409632314965, dphi_k_sw: -0.4118428803315249, bias: -0.2690764654053279}
      stance_ankle: {phi_a_st: -1.9012819558768204, dphi_a_st: 0.11396594727091648, bias: -0.2701404925904686}
      swing_ankle: {phi_a_sw: -0.029207430270068307, dphi_a_sw: -0.6373208710000982, bias: -0.15222623249122308}

- generation: 489
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1156640284968584
    learning_rates: {upper_body: 0.30686814924340516, inter_leg: 0.19049540574978185, stance_knee: 0.09477156735827698, swing_knee: 0.19524590533396596, stance_ankle: 0.35039236012943126, swing_ankle: 0.062053672041864516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0025021042534275, dphi_b: 0.6182086404122408, bias: 0.4304218743727955}
      inter_leg: {phi_il: -1.8575335619587112, dphi_il: -0.7981022665331753, bias: 0.9321532777570077}
      stance_knee: {phi_k_st: -1.8935535308008604, dphi_k_st: -3.1711957098550534, bias: 1.942255554104156}
      swing_knee: {phi_k_sw: -0.09986287135865148, dphi_k_sw: -0.17891735107892034, bias: 0.17911364446377367}
      stance_ankle: {phi_a_st: -2.9989716315461656, dphi_a_st: 0.035584104911142694, bias: -0.38142957997498855}
      swing_ankle: {phi_a_sw: -0.2741266155700019, dphi_a_sw: -0.10968341060601407, bias: 0.08832424116893983}
    init:
      upper_body: {phi_b: 0.2758583583845139, dphi_b: 0.18300258906600653, bias: 0.010392123794818225}
      inter_leg: {phi_il: 0.21229330361318946, dphi_il: -0.22829000875866673, bias: 0.4189788075680056}
      stance_knee: {phi_k_st: -0.6226496002081232, dphi_k_st: -1.3579376667562233, bias: 0.6034688603391221}
      swing_knee: {phi_k_sw: -0.3260895848074131, dphi_k_sw: -0.4118428803315249, bias: -0.30653187566852413}
      stance_ankle: {phi_a_st: -1.8760709584513378, dphi_a_st: 0.20396145900486815, bias: -0.2567588817072757}
      swing_ankle: {phi_a_sw: -0.012053564964110709, dphi_a_sw: -0.6566439218918069, bias: -0.1913510086695528}

- generation: 490
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0168207781842324
    learning_rates: {upper_body: 0.07675970843734994, inter_leg: 0.24464425154513633, stance_knee: 0.11014624296472898, swing_knee: 0.2114274414809783, stance_ankle: 0.1418880680313504, swing_ankle: 0.012788134732113151}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9945391401246424, dphi_b: 0.6193123269712744, bias: 0.41519547892295244}
      inter_leg: {phi_il: -1.8533710708232614, dphi_il: -0.8328239155367212, bias: 0.9607865470663662}
      stance_knee: {phi_k_st: -1.873762772225668, dphi_k_st: -3.1743992843022633, bias: 1.9188694524710752}
      swing_knee: {phi_k_sw: -0.10643572127876215, dphi_k_sw: -0.19077653289465846, bias: 0.1793238764717579}
      stance_ankle: {phi_a_st: -3.0422494159117646, dphi_a_st: 0.035289275426948194, bias: -0.3673017184380068}
      swing_ankle: {phi_a_sw: -0.28086284379807497, dphi_a_sw: -0.12177073528442513, bias: 0.07538686183611731}
    init:
      upper_body: {phi_b: 0.27775164975153827, dphi_b: 0.19385856469900295, bias: 0.029771962123439914}
      inter_leg: {phi_il: 0.23697960781280758, dphi_il: -0.24561910456293373, bias: 0.4965806655190487}
      stance_knee: {phi_k_st: -0.6336951161945908, dphi_k_st: -1.3437900635865132, bias: 0.6354742875904171}
      swing_knee: {phi_k_sw: -0.32554201608780303, dphi_k_sw: -0.42487116061744323, bias: -0.3103552222874712}
      stance_ankle: {phi_a_st: -1.8095297149903455, dphi_a_st: 0.20317246099691824, bias: -0.2558016231391904}
      swing_ankle: {phi_a_sw: -0.008659495833244437, dphi_a_sw: -0.6631560900435551, bias: -0.21650281729590645}

- generation: 491
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8375851458563776
    learning_rates: {upper_body: 0.3150860070864571, inter_leg: 0.0360927764721709, stance_knee: 0.04639790319978986, swing_knee: 0.21447402345327213, stance_ankle: 0.09531463387649819, swing_ankle: 0.06366347098282282}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.983076922761864, dphi_b: 0.6244870163254641, bias: 0.4349870731709095}
      inter_leg: {phi_il: -1.8428089703244444, dphi_il: -0.8011570502400466, bias: 0.9589618763665716}
      stance_knee: {phi_k_st: -1.8897013084777121, dphi_k_st: -3.176888470897019, bias: 1.9270972792771544}
      swing_knee: {phi_k_sw: -0.12790379095341747, dphi_k_sw: -0.18163038046738267, bias: 0.1610255121855906}
      stance_ankle: {phi_a_st: -2.993535280655918, dphi_a_st: 0.01647511138541476, bias: -0.33929814426772303}
      swing_ankle: {phi_a_sw: -0.2648911166010716, dphi_a_sw: -0.13724342045278798, bias: 0.08220202659423106}
    init:
      upper_body: {phi_b: 0.23216633881822604, dphi_b: 0.2609448728266221, bias: 0.004732303999199642}
      inter_leg: {phi_il: 0.2373711331891765, dphi_il: -0.22279061932750557, bias: 0.38822725381870027}
      stance_knee: {phi_k_st: -0.5886170367575945, dphi_k_st: -1.3576859135996306, bias: 0.6079910010959262}
      swing_knee: {phi_k_sw: -0.38325266348544146, dphi_k_sw: -0.4311464510649365, bias: -0.21436368883438098}
      stance_ankle: {phi_a_st: -1.897163748275258, dphi_a_st: 0.12369616932417672, bias: -0.25875403195753977}
      swing_ankle: {phi_a_sw: -0.0008138773015171362, dphi_a_sw: -0.6516378147889688, bias: -0.17579036947894078}

- generation: 492
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9691702995319913
    learning_rates: {upper_body: 0.05937855357416049, inter_leg: 0.17255620105077585, stance_knee: 0.08061187403253339, swing_knee: 0.3286107934002053, stance_ankle: 0.050666671364691954, swing_ankle: 0.10007221341557176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9639558686794035, dphi_b: 0.5968067677069729, bias: 0.41145194818756436}
      inter_leg: {phi_il: -1.7922633055336317, dphi_il: -0.8136011156411466, bias: 0.9453316898357386}
      stance_knee: {phi_k_st: -1.8909290055465637, dphi_k_st: -3.1749528226802863, bias: 1.938151928035808}
      swing_knee: {phi_k_sw: -0.1577964242287615, dphi_k_sw: -0.185157580137636, bias: 0.1680544915509307}
      stance_ankle: {phi_a_st: -2.929014473141206, dphi_a_st: 0.012515822053254511, bias: -0.37329529868783823}
      swing_ankle: {phi_a_sw: -0.23496895855279412, dphi_a_sw: -0.11822699071095065, bias: 0.08318525658156177}
    init:
      upper_body: {phi_b: 0.3073759109834646, dphi_b: 0.17904533771798942, bias: 0.020354379411073573}
      inter_leg: {phi_il: 0.2745213469557007, dphi_il: -0.20966965887129008, bias: 0.3612451972296875}
      stance_knee: {phi_k_st: -0.6426387641349066, dphi_k_st: -1.372482333149182, bias: 0.6062113785138721}
      swing_knee: {phi_k_sw: -0.3562660415745828, dphi_k_sw: -0.4066871495185612, bias: -0.2888977301300161}
      stance_ankle: {phi_a_st: -1.8632680914532778, dphi_a_st: 0.20522896283003325, bias: -0.19759245645369228}
      swing_ankle: {phi_a_sw: 0.013463638803974616, dphi_a_sw: -0.6723807972483785, bias: -0.17958113718021626}

- generation: 493
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7624015848012388
    learning_rates: {upper_body: 0.3736647138248932, inter_leg: 0.2612582790738662, stance_knee: 0.13133319005286936, swing_knee: 0.00013363646502167342, stance_ankle: 0.15908088132135145, swing_ankle: 0.34408338248200776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9894793598853128, dphi_b: 0.6124748543127377, bias: 0.4103083645120886}
      inter_leg: {phi_il: -1.847483735264773, dphi_il: -0.843895363838738, bias: 0.9563338940033961}
      stance_knee: {phi_k_st: -1.878699702189891, dphi_k_st: -3.1850234073718906, bias: 1.934823974286261}
      swing_knee: {phi_k_sw: -0.12781712832294714, dphi_k_sw: -0.1925681008201152, bias: 0.16487323198671416}
      stance_ankle: {phi_a_st: -2.98252841722297, dphi_a_st: 0.010890385035933437, bias: -0.33791357683159345}
      swing_ankle: {phi_a_sw: -0.20132753469909045, dphi_a_sw: -0.12507539968274453, bias: 0.11503283575909772}
    init:
      upper_body: {phi_b: 0.2410975453563149, dphi_b: 0.2019426137714198, bias: -0.003996543861615701}
      inter_leg: {phi_il: 0.17844145065968228, dphi_il: -0.21791879373327527, bias: 0.3838430182059518}
      stance_knee: {phi_k_st: -0.6364752700388937, dphi_k_st: -1.285383437159565, bias: 0.6139390610410784}
      swing_knee: {phi_k_sw: -0.38100440489211607, dphi_k_sw: -0.39760184607982285, bias: -0.22205263765697764}
      stance_ankle: {phi_a_st: -1.8968711881828095, dphi_a_st: 0.1807943665221723, bias: -0.26188613698190766}
      swing_ankle: {phi_a_sw: -0.004061520653196437, dphi_a_sw: -0.6705584615469194, bias: -0.18936152940244236}

- generation: 494
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0939708334113438
    learning_rates: {upper_body: 0.10785957443309385, inter_leg: 0.058818726383161615, stance_knee: 0.031002726311895212, swing_knee: 0.34675362639502094, stance_ankle: 0.03469622921659539, swing_ankle: 0.2362988187566524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.980745288269762, dphi_b: 0.6059563052183367, bias: 0.41554131180675213}
      inter_leg: {phi_il: -1.8419637538633642, dphi_il: -0.8552223302021248, bias: 0.963169427859727}
      stance_knee: {phi_k_st: -1.879157711365433, dphi_k_st: -3.171048898251795, bias: 1.9425260410715817}
      swing_knee: {phi_k_sw: -0.13782219324286335, dphi_k_sw: -0.1474768600798259, bias: 0.16864201449416827}
      stance_ankle: {phi_a_st: -3.012777487814433, dphi_a_st: 0.0029885307292368767, bias: -0.37998613921439905}
      swing_ankle: {phi_a_sw: -0.24066371570152895, dphi_a_sw: -0.12849972574060498, bias: 0.085986651673456}
    init:
      upper_body: {phi_b: 0.29553108710629267, dphi_b: 0.17692391920754275, bias: 0.016171440661156302}
      inter_leg: {phi_il: 0.25218170811603247, dphi_il: -0.2996981546346117, bias: 0.4696832630058591}
      stance_knee: {phi_k_st: -0.6205950659069995, dphi_k_st: -1.3382212319471578, bias: 0.6368037595074034}
      swing_knee: {phi_k_sw: -0.33469616579921885, dphi_k_sw: -0.3711337335635886, bias: -0.3051619785010321}
      stance_ankle: {phi_a_st: -1.8408980047456813, dphi_a_st: 0.23412227042891856, bias: -0.21932575163675302}
      swing_ankle: {phi_a_sw: 0.029112741564487885, dphi_a_sw: -0.677243277117787, bias: -0.16574853101074194}

- generation: 495
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9747424140759071
    learning_rates: {upper_body: 0.3369594046825301, inter_leg: 0.04484959998630805, stance_knee: 0.05794032777726786, swing_knee: 0.08205944477026067, stance_ankle: 0.12430966759628592, swing_ankle: 0.2602631092191143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0202174281506586, dphi_b: 0.6232006403598498, bias: 0.4164761216481521}
      inter_leg: {phi_il: -1.8381190166372539, dphi_il: -0.8485447986149564, bias: 0.9667355379890702}
      stance_knee: {phi_k_st: -1.8748141559378257, dphi_k_st: -3.124482853339798, bias: 1.9203143344243074}
      swing_knee: {phi_k_sw: -0.11775743118684655, dphi_k_sw: -0.19873731414167572, bias: 0.1666197800579208}
      stance_ankle: {phi_a_st: -3.004936393585142, dphi_a_st: -0.019631277486588702, bias: -0.3381423793248417}
      swing_ankle: {phi_a_sw: -0.26486699757351945, dphi_a_sw: -0.12944574615392526, bias: 0.09019461501142992}
    init:
      upper_body: {phi_b: 0.175351309139964, dphi_b: 0.1848122449457885, bias: 0.04094670635594586}
      inter_leg: {phi_il: 0.2175138257633994, dphi_il: -0.22086043812079162, bias: 0.39246755648710874}
      stance_knee: {phi_k_st: -0.6336986308310253, dphi_k_st: -1.3787487148449138, bias: 0.6443444754802256}
      swing_knee: {phi_k_sw: -0.3679325422236637, dphi_k_sw: -0.40279376140098916, bias: -0.31786776892416474}
      stance_ankle: {phi_a_st: -1.9141593460473603, dphi_a_st: -0.0457289400044765, bias: -0.24544156459437616}
      swing_ankle: {phi_a_sw: -0.02236822710219899, dphi_a_sw: -0.6482204513551506, bias: -0.11420225817477715}

- generation: 496
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9747424140759071
    learning_rates: {upper_body: 0.3369594046825301, inter_leg: 0.04484959998630805, stance_knee: 0.04839654236825545, swing_knee: 0.08205944477026067, stance_ankle: 0.4242878294193595, swing_ankle: 0.2602631092191143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9814691631993457, dphi_b: 0.6232006403598498, bias: 0.46066151165661046}
      inter_leg: {phi_il: -1.8381190166372539, dphi_il: -0.8084143415784011, bias: 0.9667355379890702}
      stance_knee: {phi_k_st: -1.8714302197218982, dphi_k_st: -3.178596436237992, bias: 1.9203143344243074}
      swing_knee: {phi_k_sw: -0.1468293774626235, dphi_k_sw: -0.17528061695494834, bias: 0.1666197800579208}
      stance_ankle: {phi_a_st: -3.004936393585142, dphi_a_st: -0.019631277486588702, bias: -0.3313045141215115}
      swing_ankle: {phi_a_sw: -0.24901172711128902, dphi_a_sw: -0.14647242794467535, bias: 0.12143430839001677}
    init:
      upper_body: {phi_b: 0.28240690797420814, dphi_b: 0.1848122449457885, bias: -0.0018467200591796074}
      inter_leg: {phi_il: 0.2175138257633994, dphi_il: -0.20148729637534013, bias: 0.39246755648710874}
      stance_knee: {phi_k_st: -0.6396267940885231, dphi_k_st: -1.281255493699813, bias: 0.6443444754802256}
      swing_knee: {phi_k_sw: -0.36737521155955843, dphi_k_sw: -0.4181977438044261, bias: -0.31786776892416474}
      stance_ankle: {phi_a_st: -1.9141593460473603, dphi_a_st: -0.0457289400044765, bias: -0.21945740703399308}
      swing_ankle: {phi_a_sw: 0.0191761471623135, dphi_a_sw: -0.6122204274949358, bias: -0.1770639187062202}

- generation: 497
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9388141872732803
    learning_rates: {upper_body: 0.3369594046825301, inter_leg: 0.3088129244408043, stance_knee: 0.04839654236825545, swing_knee: 0.08303140654138509, stance_ankle: 0.4242878294193595, swing_ankle: 0.29371614772395765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9814691631993457, dphi_b: 0.6363131920832639, bias: 0.4108717887173463}
      inter_leg: {phi_il: -1.8381190166372539, dphi_il: -0.8084143415784011, bias: 0.9478472045341755}
      stance_knee: {phi_k_st: -1.888086130399534, dphi_k_st: -3.1855154942774275, bias: 1.9203143344243074}
      swing_knee: {phi_k_sw: -0.1468293774626235, dphi_k_sw: -0.20611995207096662, bias: 0.1666197800579208}
      stance_ankle: {phi_a_st: -3.004936393585142, dphi_a_st: 0.019199483564586516, bias: -0.3313045141215115}
      swing_ankle: {phi_a_sw: -0.24901172711128902, dphi_a_sw: -0.14647242794467535, bias: 0.12143430839001677}
    init:
      upper_body: {phi_b: 0.28240690797420814, dphi_b: 0.27081090416710724, bias: 0.022198703942668277}
      inter_leg: {phi_il: 0.2175138257633994, dphi_il: -0.20148729637534013, bias: 0.4788974834292775}
      stance_knee: {phi_k_st: -0.629148270000529, dphi_k_st: -1.2803887449942148, bias: 0.6443444754802256}
      swing_knee: {phi_k_sw: -0.36737521155955843, dphi_k_sw: -0.40998334647126855, bias: -0.31786776892416474}
      stance_ankle: {phi_a_st: -1.9141593460473603, dphi_a_st: 0.11895884922198278, bias: -0.21945740703399308}
      swing_ankle: {phi_a_sw: 0.0191761471623135, dphi_a_sw: -0.6122204274949358, bias: -0.1770639187062202}

- generation: 498
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.7813272508926967
    learning_rates: {upper_body: 0.36157395738014664, inter_leg: 0.0009877018167088192, stance_knee: 0.20824423879416248, swing_knee: 0.04855284287169381, stance_ankle: 0.30598400217947386, swing_ankle: 0.016986363245580033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.0016123120973222, dphi_b: 0.6639043805666046, bias: 0.4184603788133037}
      inter_leg: {phi_il: -1.877981646228106, dphi_il: -0.8419071874548348, bias: 0.9521729257050445}
      stance_knee: {phi_k_st: -1.8852805814234306, dphi_k_st: -3.13003269787537, bias: 1.9333681904337052}
      swing_knee: {phi_k_sw: -0.1200075442049918, dphi_k_sw: -0.25649225120626445, bias: 0.16533810233974067}
      stance_ankle: {phi_a_st: -2.954557029601354, dphi_a_st: 0.016209164123181876, bias: -0.3411490464011572}
      swing_ankle: {phi_a_sw: -0.21990907416924374, dphi_a_sw: -0.14667385978543054, bias: 0.08842723784853578}
    init:
      upper_body: {phi_b: 0.1685721522001522, dphi_b: 0.27361275551623054, bias: 0.026373898535279577}
      inter_leg: {phi_il: 0.2088810235173101, dphi_il: -0.215264348351131, bias: 0.3470399890181824}
      stance_knee: {phi_k_st: -0.6289540885123412, dphi_k_st: -1.3989518205132323, bias: 0.6154233194492328}
      swing_knee: {phi_k_sw: -0.37278234098904517, dphi_k_sw: -0.42718004018882966, bias: -0.2219630369870522}
      stance_ankle: {phi_a_st: -1.9299038355721219, dphi_a_st: 0.11792657003135638, bias: -0.24207158923485214}
      swing_ankle: {phi_a_sw: -0.014827821381422197, dphi_a_sw: -0.6346936373895513, bias: -0.11508510824379922}

- generation: 499
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0021209516987808
    learning_rates: {upper_body: 0.5197965372071556, inter_leg: 0.2921756487847214, stance_knee: 0.022470110115907826, swing_knee: 0.031983035749060446, stance_ankle: 0.19281662402870697, swing_ankle: 0.0987354476758072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.9724236804511712, dphi_b: 0.6191002590256216, bias: 0.44479324603366377}
      inter_leg: {phi_il: -1.8770946438255418, dphi_il: -0.8393041284946935, bias: 0.9968181471495965}
      stance_knee: {phi_k_st: -1.880304383577659, dphi_k_st: -3.1264325618890307, bias: 1.9270502600536867}
      swing_knee: {phi_k_sw: -0.12076942862742404, dphi_k_sw: -0.20851739950362752, bias: 0.18156082397678378}
      stance_ankle: {phi_a_st: -2.9458239387077523, dphi_a_st: 0.02031166581128481, bias: -0.34336899840087987}
      swing_ankle: {phi_a_sw: -0.24471597646131948, dphi_a_sw: -0.13073070006472273, bias: 0.10108324225275343}
    init:
      upper_body: {phi_b: 0.14694699603008, dphi_b: 0.25033500233993744, bias: 0.09652662854641227}
      inter_leg: {phi_il: 0.20822925189768393, dphi_il: -0.2651007004277401, bias: 0.352100900659767}
      stance_knee: {phi_k_st: -0.6233914000757402, dphi_k_st: -1.3773559033337768, bias: 0.621888739694479}
      swing_knee: {phi_k_sw: -0.38109335914941317, dphi_k_sw: -0.3938441888237253, bias: -0.21683307435423416}
      stance_ankle: {phi_a_st: -1.9247883952000084, dphi_a_st: 0.2377291284827459, bias: -0.23983927616751027}
      swing_ankle: {phi_a_sw: 0.02194104440764067, dphi_a_sw: -0.634861803746578, bias: -0.11957457401852965}

