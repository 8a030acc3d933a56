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
    t_init: 0.6728881444478427
    learning_rates: {upper_body: 0.0448174201610962, inter_leg: 0.2601059447858516, stance_knee: 0.7660426698940125, swing_knee: 0.21035611049171574, stance_ankle: 0.059550821710417395, swing_ankle: 0.04464623642402735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3371008955606623, dphi_b: 1.6097275795089185, bias: 0.5282426731088223}
      inter_leg: {phi_il: -1.7727142444465045, dphi_il: -0.4321570898610977, bias: 0.7914395012952239}
      stance_knee: {phi_k_st: -1.8921312994841777, dphi_k_st: -2.4168784646732506, bias: 1.9499733939188255}
      swing_knee: {phi_k_sw: 0.03552782763313904, dphi_k_sw: -0.02547445141358021, bias: 0.00781463762439246}
      stance_ankle: {phi_a_st: -2.7958669959530016, dphi_a_st: 0.032329899562371464, bias: -0.4920037481433014}
      swing_ankle: {phi_a_sw: -0.5738876801314412, dphi_a_sw: -0.22644536018042388, bias: 0.02473181616705025}
    init:
      upper_body: {phi_b: -0.8650228173072928, dphi_b: -0.2654912577325572, bias: 0.029932175331172876}
      inter_leg: {phi_il: -0.4584150204637622, dphi_il: 0.036448858336494416, bias: 0.07793708453359738}
      stance_knee: {phi_k_st: 0.2181028843776648, dphi_k_st: 0.5983719458596787, bias: -0.007989188806790663}
      swing_knee: {phi_k_sw: 0.3006873836821032, dphi_k_sw: 0.196845994292046, bias: 0.16694106933855582}
      stance_ankle: {phi_a_st: -0.10375022733983327, dphi_a_st: -0.4603412797672305, bias: 0.38428464022778985}
      swing_ankle: {phi_a_sw: -0.1250829171092087, dphi_a_sw: -0.6112676103354235, bias: 0.4508349785855825}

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
    t_init: 0.5609042703622528
    learning_rates: {upper_body: 0.15315317879962892, inter_leg: 0.2628029935734915, stance_knee: 0.6276503411827359, swing_knee: 0.2398107630242758, stance_ankle: 0.27163243452055735, swing_ankle: 0.30842568845996726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3259108523205818, dphi_b: 1.649101047905212, bias: 0.5226523972664204}
      inter_leg: {phi_il: -1.7668500021206968, dphi_il: -0.344234655795838, bias: 0.7535272882940762}
      stance_knee: {phi_k_st: -1.9584947572745126, dphi_k_st: -2.6063731119036944, bias: 1.9860958184783344}
      swing_knee: {phi_k_sw: 0.03922187655594162, dphi_k_sw: -0.06141880897551878, bias: 0.019071686244338703}
      stance_ankle: {phi_a_st: -2.7818162314881, dphi_a_st: 0.022606733395744216, bias: -0.4976457866817173}
      swing_ankle: {phi_a_sw: -0.5940853959272624, dphi_a_sw: -0.17866698429113517, bias: 0.007054307055293073}
    init:
      upper_body: {phi_b: -1.014407078638255, dphi_b: -0.2954141572892634, bias: 0.036656333392039435}
      inter_leg: {phi_il: -0.3834233161395669, dphi_il: 0.013698448547904533, bias: -0.006577689410059588}
      stance_knee: {phi_k_st: 0.15103769179982166, dphi_k_st: 0.7317817658955222, bias: 0.05908207765415414}
      swing_knee: {phi_k_sw: 0.3065642532163019, dphi_k_sw: 0.19194390662972588, bias: 0.12558873124336695}
      stance_ankle: {phi_a_st: -0.10883360232112954, dphi_a_st: -0.45186148149094774, bias: 0.44303410826142703}
      swing_ankle: {phi_a_sw: 0.016406175144929907, dphi_a_sw: -0.6140246933788299, bias: 0.3894170951763303}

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
    t_init: 0.6107087193518985
    learning_rates: {upper_body: 0.013990781136008858, inter_leg: 0.23384733307544747, stance_knee: 0.7674672597109423, swing_knee: 0.2480094733287438, stance_ankle: 0.07354794276841939, swing_ankle: 0.15490143003833615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3280665835851138, dphi_b: 1.609644452915468, bias: 0.527158537679358}
      inter_leg: {phi_il: -1.7639288891763694, dphi_il: -0.430391865375108, bias: 0.7858884288658191}
      stance_knee: {phi_k_st: -2.0709061445679793, dphi_k_st: -2.444560062046806, bias: 2.0580805922544227}
      swing_knee: {phi_k_sw: 0.03747000109275926, dphi_k_sw: -0.027600816710197956, bias: 0.00955962555674101}
      stance_ankle: {phi_a_st: -2.79853418183863, dphi_a_st: 0.039971574369944925, bias: -0.4932179045901363}
      swing_ankle: {phi_a_sw: -0.5852124272520345, dphi_a_sw: -0.22133851219041223, bias: -0.009108814922599785}
    init:
      upper_body: {phi_b: -0.9843420353170745, dphi_b: -0.26487880091498245, bias: 0.029360142164520157}
      inter_leg: {phi_il: -0.4597588971362846, dphi_il: 0.059463082097769626, bias: 0.07409321930047265}
      stance_knee: {phi_k_st: 0.21227979926142182, dphi_k_st: 0.5516162248150499, bias: 0.011915056298383481}
      swing_knee: {phi_k_sw: 0.281180797407097, dphi_k_sw: 0.2542779218517131, bias: 0.11357286433756869}
      stance_ankle: {phi_a_st: -0.10411895122300496, dphi_a_st: -0.45711962564145053, bias: 0.38061882703659394}
      swing_ankle: {phi_a_sw: -0.10820885465269556, dphi_a_sw: -0.6119521984515931, bias: 0.3625042969485122}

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
    t_init: 0.6849670673184807
    learning_rates: {upper_body: 0.07327820066149054, inter_leg: 0.20531438149783415, stance_knee: 0.30051898503183533, swing_knee: 0.25803725863023286, stance_ankle: 0.27592965816855664, swing_ankle: 0.0029618312448870254}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2945904964884807, dphi_b: 1.6664693833070716, bias: 0.564054072685061}
      inter_leg: {phi_il: -1.7823657906410797, dphi_il: -0.3640707779631409, bias: 0.802742964098741}
      stance_knee: {phi_k_st: -2.055587191111378, dphi_k_st: -2.603063510568597, bias: 2.051532205415985}
      swing_knee: {phi_k_sw: -0.0026004698135754355, dphi_k_sw: -0.021371692303357843, bias: 0.011381233602563968}
      stance_ankle: {phi_a_st: -2.7947616650766123, dphi_a_st: 0.011673740768515642, bias: -0.4244477342634527}
      swing_ankle: {phi_a_sw: -0.5912805883217545, dphi_a_sw: -0.22278778817300685, bias: 0.008246828804245586}
    init:
      upper_body: {phi_b: -0.9569941730912013, dphi_b: -0.3110956939244853, bias: 0.03506370626829618}
      inter_leg: {phi_il: -0.35579106053419224, dphi_il: 0.04456663335875232, bias: 0.025386763475080412}
      stance_knee: {phi_k_st: 0.3181045147192631, dphi_k_st: 0.7818381290824664, bias: -0.00887690978855707}
      swing_knee: {phi_k_sw: 0.3848229041247705, dphi_k_sw: 0.2558585691373038, bias: 0.12689218054191623}
      stance_ankle: {phi_a_st: -0.12621060951847587, dphi_a_st: -0.46940158913364094, bias: 0.3595402985185615}
      swing_ankle: {phi_a_sw: -0.03249387372683135, dphi_a_sw: -0.6111699667983903, bias: 0.46724510145791415}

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
    t_init: 0.5297368434124862
    learning_rates: {upper_body: 0.17173860147783662, inter_leg: 0.1853656602662153, stance_knee: 0.5841134833468172, swing_knee: 0.2736644213355406, stance_ankle: 0.4886384759039408, swing_ankle: 0.1435167880768861}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3163007419575665, dphi_b: 1.6793070634432108, bias: 0.5781633188124649}
      inter_leg: {phi_il: -1.8149704792495513, dphi_il: -0.2963601543341093, bias: 0.7896886183437167}
      stance_knee: {phi_k_st: -1.9862791730099219, dphi_k_st: -2.535101209980573, bias: 2.0018412542393027}
      swing_knee: {phi_k_sw: 0.02478552985344781, dphi_k_sw: -0.023749390356546538, bias: 0.01936690400696096}
      stance_ankle: {phi_a_st: -2.7734278433070187, dphi_a_st: 0.07655379866240036, bias: -0.4658970750531682}
      swing_ankle: {phi_a_sw: -0.5833229296477729, dphi_a_sw: -0.2631824280298457, bias: 0.0011314982605874135}
    init:
      upper_body: {phi_b: -1.0400305710949538, dphi_b: -0.3236273041799506, bias: 0.04684800114399787}
      inter_leg: {phi_il: -0.4143399671702902, dphi_il: -0.05734228924739891, bias: 0.07485812961355026}
      stance_knee: {phi_k_st: 0.16781924106442092, dphi_k_st: 0.8091124308418594, bias: 0.010609640922347192}
      swing_knee: {phi_k_sw: 0.3280592616948439, dphi_k_sw: 0.22099283430146544, bias: 0.13231608893762906}
      stance_ankle: {phi_a_st: -0.18089189838857367, dphi_a_st: -0.43740392933491806, bias: 0.4024973894426445}
      swing_ankle: {phi_a_sw: -0.02047234963682599, dphi_a_sw: -0.5907884954632154, bias: 0.45130203768521443}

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
    t_init: 0.6297112072922811
    learning_rates: {upper_body: 0.11930465770076755, inter_leg: 0.024605925699704455, stance_knee: 0.8042338037484122, swing_knee: 0.2563492071907682, stance_ankle: 0.09369644132551484, swing_ankle: 0.16311009111304908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3196975637131574, dphi_b: 1.652778613689171, bias: 0.5488743585554522}
      inter_leg: {phi_il: -1.7884705796818288, dphi_il: -0.360943637559735, bias: 0.7767824048768682}
      stance_knee: {phi_k_st: -2.0456715403844443, dphi_k_st: -2.7620157691611036, bias: 2.0863220569643715}
      swing_knee: {phi_k_sw: 0.022811594600693375, dphi_k_sw: -0.07361206481187144, bias: 0.006387028123750017}
      stance_ankle: {phi_a_st: -2.7462174202571994, dphi_a_st: 0.017455154936820195, bias: -0.41035350070218807}
      swing_ankle: {phi_a_sw: -0.5818310359295812, dphi_a_sw: -0.24318399604911684, bias: 0.02943012013264161}
    init:
      upper_body: {phi_b: -1.0093787084279218, dphi_b: -0.281560461184235, bias: 0.040590988160797696}
      inter_leg: {phi_il: -0.3335752154254442, dphi_il: 0.05278839916484896, bias: 0.028965757189606277}
      stance_knee: {phi_k_st: 0.3288708827241379, dphi_k_st: 0.783314542719384, bias: 0.08109461508817854}
      swing_knee: {phi_k_sw: 0.339189408939252, dphi_k_sw: 0.23627611077540386, bias: 0.1284450772998072}
      stance_ankle: {phi_a_st: -0.16751062502986203, dphi_a_st: -0.4499135910285358, bias: 0.3610557858073128}
      swing_ankle: {phi_a_sw: -0.033916765996905296, dphi_a_sw: -0.6832586659926378, bias: 0.4713403988151414}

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
    t_init: 0.5099591440146639
    learning_rates: {upper_body: 0.012197890727973816, inter_leg: 0.35180188372944765, stance_knee: 0.5295116853074386, swing_knee: 0.3878849185119796, stance_ankle: 0.2831370942095402, swing_ankle: 0.175998029424842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2908661349546218, dphi_b: 1.6688803373627716, bias: 0.543223561341013}
      inter_leg: {phi_il: -1.7715610509917445, dphi_il: -0.3266479538612877, bias: 0.7816494211991223}
      stance_knee: {phi_k_st: -2.040231653845652, dphi_k_st: -2.488364126586803, bias: 2.048024703367517}
      swing_knee: {phi_k_sw: 0.02983952508969036, dphi_k_sw: -0.03514717200492376, bias: 0.0019337663116998599}
      stance_ankle: {phi_a_st: -2.7402481127792457, dphi_a_st: 0.0664872567395654, bias: -0.5306956561395234}
      swing_ankle: {phi_a_sw: -0.5641878969602501, dphi_a_sw: -0.20729980342262538, bias: 0.020995675518588826}
    init:
      upper_body: {phi_b: -0.9629181438943336, dphi_b: -0.267349924834741, bias: 0.04044262456471469}
      inter_leg: {phi_il: -0.41058003250011527, dphi_il: 0.02017086505624545, bias: -0.031236266637863275}
      stance_knee: {phi_k_st: 0.22952293625745301, dphi_k_st: 0.8224135147843028, bias: -0.025695925684560077}
      swing_knee: {phi_k_sw: 0.323843389977056, dphi_k_sw: 0.2330951471743416, bias: 0.14402992004764667}
      stance_ankle: {phi_a_st: -0.13837321280804013, dphi_a_st: -0.4534407352273312, bias: 0.40544169291828297}
      swing_ankle: {phi_a_sw: -0.10448064423458564, dphi_a_sw: -0.6111390849049494, bias: 0.4760631686871877}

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
    t_init: 0.6297112072922811
    learning_rates: {upper_body: 0.012197890727973816, inter_leg: 0.008873197890685088, stance_knee: 0.5295116853074386, swing_knee: 0.2563492071907682, stance_ankle: 0.09369644132551484, swing_ankle: 0.16311009111304908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3055573894293178, dphi_b: 1.6688803373627716, bias: 0.5253747719008585}
      inter_leg: {phi_il: -1.7715610509917445, dphi_il: -0.360943637559735, bias: 0.7696461212207496}
      stance_knee: {phi_k_st: -2.040231653845652, dphi_k_st: -2.7620157691611036, bias: 2.048024703367517}
      swing_knee: {phi_k_sw: 0.02983952508969036, dphi_k_sw: -0.07361206481187144, bias: 0.014493218296494269}
      stance_ankle: {phi_a_st: -2.7402481127792457, dphi_a_st: 0.0664872567395654, bias: -0.5000743159753287}
      swing_ankle: {phi_a_sw: -0.5641878969602501, dphi_a_sw: -0.20729980342262538, bias: 0.02943012013264161}
    init:
      upper_body: {phi_b: -0.9487183165611712, dphi_b: -0.267349924834741, bias: 0.022775504223639532}
      inter_leg: {phi_il: -0.41058003250011527, dphi_il: 0.05278839916484896, bias: 0.006801085617563728}
      stance_knee: {phi_k_st: 0.22952293625745301, dphi_k_st: 0.783314542719384, bias: -0.025695925684560077}
      swing_knee: {phi_k_sw: 0.323843389977056, dphi_k_sw: 0.23627611077540386, bias: 0.13106792140077}
      stance_ankle: {phi_a_st: -0.13837321280804013, dphi_a_st: -0.4534407352273312, bias: 0.41412925582761967}
      swing_ankle: {phi_a_sw: -0.10448064423458564, dphi_a_sw: -0.6111390849049494, bias: 0.4713403988151414}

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
    t_init: 0.6297112072922811
    learning_rates: {upper_body: 0.03893290124904965, inter_leg: 0.008873197890685088, stance_knee: 0.45965185816982396, swing_knee: 0.10927900367417989, stance_ankle: 0.45845974358636915, swing_ankle: 0.16759881316263958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3055573894293178, dphi_b: 1.6688803373627716, bias: 0.5253747719008585}
      inter_leg: {phi_il: -1.7715610509917445, dphi_il: -0.360943637559735, bias: 0.7696461212207496}
      stance_knee: {phi_k_st: -2.040231653845652, dphi_k_st: -2.5436356379751177, bias: 2.0971979198737603}
      swing_knee: {phi_k_sw: 0.02983952508969036, dphi_k_sw: -0.06562870539729941, bias: 0.014493218296494269}
      stance_ankle: {phi_a_st: -2.7402481127792457, dphi_a_st: 0.0664872567395654, bias: -0.5000743159753287}
      swing_ankle: {phi_a_sw: -0.5792968024804392, dphi_a_sw: -0.2650501020010858, bias: 0.026513533644802557}
    init:
      upper_body: {phi_b: -0.9487183165611712, dphi_b: -0.267349924834741, bias: 0.022775504223639532}
      inter_leg: {phi_il: -0.41058003250011527, dphi_il: 0.05278839916484896, bias: 0.006801085617563728}
      stance_knee: {phi_k_st: 0.22952293625745301, dphi_k_st: 0.8877798247620364, bias: 0.09274457154262186}
      swing_knee: {phi_k_sw: 0.323843389977056, dphi_k_sw: 0.16318281166305731, bias: 0.13106792140077}
      stance_ankle: {phi_a_st: -0.13837321280804013, dphi_a_st: -0.4534407352273312, bias: 0.41412925582761967}
      swing_ankle: {phi_a_sw: -0.017662802784556474, dphi_a_sw: -0.6706371505943909, bias: 0.47330121060676134}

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
    t_init: 0.5272756555775565
    learning_rates: {upper_body: 0.013778198652594845, inter_leg: 0.037112034429787374, stance_knee: 0.42010050936505483, swing_knee: 0.08893295592631513, stance_ankle: 0.32498691960191584, swing_ankle: 0.03136289412371525}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3247277392179981, dphi_b: 1.6715441689776132, bias: 0.566233432497146}
      inter_leg: {phi_il: -1.8415871119353158, dphi_il: -0.2597021770980327, bias: 0.7949535804349538}
      stance_knee: {phi_k_st: -2.000880829640467, dphi_k_st: -2.641661905339124, bias: 2.0258098867870884}
      swing_knee: {phi_k_sw: 0.03629742986440017, dphi_k_sw: -0.026726780189347127, bias: 0.012107616009439898}
      stance_ankle: {phi_a_st: -2.8076195432391224, dphi_a_st: 0.03412292410320496, bias: -0.5164265410434632}
      swing_ankle: {phi_a_sw: -0.5850313411884237, dphi_a_sw: -0.2451292676472779, bias: 0.01732034420252558}
    init:
      upper_body: {phi_b: -0.9561733110652059, dphi_b: -0.2736186294008748, bias: 0.058749558952545446}
      inter_leg: {phi_il: -0.42207801632480574, dphi_il: -0.0622608026612682, bias: 0.011551851175251161}
      stance_knee: {phi_k_st: 0.23072561638316694, dphi_k_st: 0.9379913349188835, bias: -0.09188794336416188}
      swing_knee: {phi_k_sw: 0.3610657612508399, dphi_k_sw: 0.1757531641492389, bias: 0.1383706760238979}
      stance_ankle: {phi_a_st: -0.06700621478802382, dphi_a_st: -0.4651688843364923, bias: 0.430531188905781}
      swing_ankle: {phi_a_sw: -0.06534937507409455, dphi_a_sw: -0.6742847891613942, bias: 0.48228165957078484}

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
    t_init: 0.6174331866006926
    learning_rates: {upper_body: 0.28080041611576395, inter_leg: 0.12594985738682407, stance_knee: 0.4543827734097531, swing_knee: 0.2872675934395489, stance_ankle: 0.1618648848210357, swing_ankle: 0.1562378439973693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2967876654422534, dphi_b: 1.662470564849815, bias: 0.5517656840668218}
      inter_leg: {phi_il: -1.7566893301633273, dphi_il: -0.35888098821763914, bias: 0.7756196742140162}
      stance_knee: {phi_k_st: -2.038766915166571, dphi_k_st: -2.63818671428503, bias: 2.0543374431242705}
      swing_knee: {phi_k_sw: 0.028904955186109495, dphi_k_sw: -0.014657824962452009, bias: 0.013185173616406488}
      stance_ankle: {phi_a_st: -2.742684240056762, dphi_a_st: 0.06631556037502133, bias: -0.43055781167948903}
      swing_ankle: {phi_a_sw: -0.5915297737224626, dphi_a_sw: -0.24968925027985417, bias: 0.03320017255849926}
    init:
      upper_body: {phi_b: -0.9401047312722459, dphi_b: -0.27731300307256784, bias: 0.07368324831252804}
      inter_leg: {phi_il: -0.3662281350089436, dphi_il: -0.048411925731016894, bias: 0.011594363181513552}
      stance_knee: {phi_k_st: 0.3004340420491034, dphi_k_st: 0.7462028511562985, bias: 0.09801538330893828}
      swing_knee: {phi_k_sw: 0.3281326056037873, dphi_k_sw: 0.20685257394655435, bias: 0.133043518348313}
      stance_ankle: {phi_a_st: -0.16426669042685899, dphi_a_st: -0.4940947016938337, bias: 0.405983692919209}
      swing_ankle: {phi_a_sw: -0.0834097974621292, dphi_a_sw: -0.6717877141503649, bias: 0.4784961905080383}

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
    t_init: 0.5627478421527731
    learning_rates: {upper_body: 0.29542675363116866, inter_leg: 0.12031053808663651, stance_knee: 0.6819700864887047, swing_knee: 0.06513066454238155, stance_ankle: 0.3940392193095507, swing_ankle: 0.032191590225262426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3210571609562007, dphi_b: 1.6291728745131469, bias: 0.5671416588262809}
      inter_leg: {phi_il: -1.806510676305816, dphi_il: -0.315362048173408, bias: 0.7629140967431542}
      stance_knee: {phi_k_st: -1.8491227883210895, dphi_k_st: -2.66863026314041, bias: 1.8748633278091285}
      swing_knee: {phi_k_sw: 0.03391779038591501, dphi_k_sw: -0.044329294985422873, bias: 0.025238594373935382}
      stance_ankle: {phi_a_st: -2.872213758898545, dphi_a_st: 0.018625126031838482, bias: -0.48540374053288365}
      swing_ankle: {phi_a_sw: -0.5889564703079961, dphi_a_sw: -0.24958934575590663, bias: 0.01754252474789539}
    init:
      upper_body: {phi_b: -1.017221218861341, dphi_b: -0.3086688065453876, bias: 0.07354338790216919}
      inter_leg: {phi_il: -0.31249092451888144, dphi_il: -0.016452379838609178, bias: 0.025872083899755767}
      stance_knee: {phi_k_st: 0.27859096765841596, dphi_k_st: 0.9791424349977262, bias: -0.0069918612630692975}
      swing_knee: {phi_k_sw: 0.3650103443952896, dphi_k_sw: 0.17583327429183357, bias: 0.12039235093925611}
      stance_ankle: {phi_a_st: -0.15675112102192768, dphi_a_st: -0.4282722848173436, bias: 0.3877821291387969}
      swing_ankle: {phi_a_sw: -0.0651170130962412, dphi_a_sw: -0.6845391992936466, bias: 0.48231374515528197}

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
    t_init: 0.5455369032382971
    learning_rates: {upper_body: 0.11566030621839389, inter_leg: 0.20400145508661563, stance_knee: 0.5466223427802879, swing_knee: 0.010867228365052856, stance_ankle: 0.496334531721212, swing_ankle: 0.04353340247916263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3235510811923905, dphi_b: 1.6069805342276136, bias: 0.5978398048280417}
      inter_leg: {phi_il: -1.7999649692778716, dphi_il: -0.30366922320915274, bias: 0.7837963357862112}
      stance_knee: {phi_k_st: -1.9795832158766433, dphi_k_st: -2.656076594482183, bias: 2.022420831673675}
      swing_knee: {phi_k_sw: 0.0362802199889835, dphi_k_sw: -0.029138708333973067, bias: 0.03445465978414713}
      stance_ankle: {phi_a_st: -2.6427197542709293, dphi_a_st: 0.04359436646266498, bias: -0.5779129790731903}
      swing_ankle: {phi_a_sw: -0.5876821338431268, dphi_a_sw: -0.2521008059796922, bias: 0.0004456759630180686}
    init:
      upper_body: {phi_b: -0.9554685511048588, dphi_b: -0.2951936698169405, bias: 0.08127623805731307}
      inter_leg: {phi_il: -0.3292051270923482, dphi_il: -0.027563215422734853, bias: -0.012021411627075899}
      stance_knee: {phi_k_st: 0.31200893874117475, dphi_k_st: 0.8483184618861039, bias: -0.004771571575918083}
      swing_knee: {phi_k_sw: 0.3597787692456687, dphi_k_sw: 0.17331180889070505, bias: 0.11056485688167506}
      stance_ankle: {phi_a_st: -0.03972778875353143, dphi_a_st: -0.4846824246108609, bias: 0.46084197064032906}
      swing_ankle: {phi_a_sw: -0.06232080829250272, dphi_a_sw: -0.6898204685262562, bias: 0.45523623873217006}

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
    t_init: 0.6157500272511905
    learning_rates: {upper_body: 0.04477789462791924, inter_leg: 0.05106235614804758, stance_knee: 0.4847625807107793, swing_knee: 0.3056651037074255, stance_ankle: 0.49683199885149026, swing_ankle: 0.13979637667906958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2986763699060315, dphi_b: 1.630207639688185, bias: 0.5771977427356567}
      inter_leg: {phi_il: -1.8464487284528697, dphi_il: -0.32448476667310827, bias: 0.7784036930204458}
      stance_knee: {phi_k_st: -1.8460880186741326, dphi_k_st: -2.7280351542247026, bias: 1.9137347745701734}
      swing_knee: {phi_k_sw: 0.019442614798602535, dphi_k_sw: 0.031224643095934392, bias: 0.025351402222865048}
      stance_ankle: {phi_a_st: -2.720124088711692, dphi_a_st: 0.004727848586270643, bias: -0.6088874477088089}
      swing_ankle: {phi_a_sw: -0.6066150375638725, dphi_a_sw: -0.2488210260267161, bias: 0.011177600701027739}
    init:
      upper_body: {phi_b: -0.9384542232895999, dphi_b: -0.2869316532199483, bias: 0.04783013692994578}
      inter_leg: {phi_il: -0.4177606427714214, dphi_il: -0.037557987798607514, bias: 0.049746093356967835}
      stance_knee: {phi_k_st: 0.2513186377297637, dphi_k_st: 0.9505145749198055, bias: -0.009628026148321991}
      swing_knee: {phi_k_sw: 0.380753731389991, dphi_k_sw: 0.19027081195428788, bias: 0.1457008649809116}
      stance_ankle: {phi_a_st: -0.12879742270248476, dphi_a_st: -0.46654490662472975, bias: 0.44399651821398306}
      swing_ankle: {phi_a_sw: -0.03247709070612548, dphi_a_sw: -0.6816472159875662, bias: 0.4818966859913235}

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
    t_init: 0.45458893820938545
    learning_rates: {upper_body: 0.0012411724693109083, inter_leg: 0.13579645169525398, stance_knee: 0.6527164644409575, swing_knee: 0.07935088932328935, stance_ankle: 0.32269637416676633, swing_ankle: 0.03702456151174609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3235379307757078, dphi_b: 1.606945956634008, bias: 0.5728410003564095}
      inter_leg: {phi_il: -1.7972866692066798, dphi_il: -0.30448767296692836, bias: 0.7735163185516367}
      stance_knee: {phi_k_st: -1.9371259405889074, dphi_k_st: -2.6709211555191783, bias: 1.9790210857537656}
      swing_knee: {phi_k_sw: 0.031387375551362964, dphi_k_sw: -0.016341443016191434, bias: 0.021462715995995082}
      stance_ankle: {phi_a_st: -2.64291869996634, dphi_a_st: 0.06288528244709465, bias: -0.5561859643752743}
      swing_ankle: {phi_a_sw: -0.5868101118834406, dphi_a_sw: -0.24564233935713337, bias: 0.0009626465034195031}
    init:
      upper_body: {phi_b: -0.9554695167327939, dphi_b: -0.2950537289510975, bias: 0.06645593987273146}
      inter_leg: {phi_il: -0.33647866976931573, dphi_il: -0.03294818593266601, bias: 0.04240992768982737}
      stance_knee: {phi_k_st: 0.2570577608955017, dphi_k_st: 0.8631526437211783, bias: 0.03508493963730576}
      swing_knee: {phi_k_sw: 0.36209759895778143, dphi_k_sw: 0.17137096300323304, bias: 0.13076254277654809}
      stance_ankle: {phi_a_st: -0.03640784157844873, dphi_a_st: -0.4771278841338737, bias: 0.46788724608563437}
      swing_ankle: {phi_a_sw: -0.06255396228425097, dphi_a_sw: -0.6745506943143567, bias: 0.45564521217851833}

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
    t_init: 0.48561607004371804
    learning_rates: {upper_body: 0.06895804401319237, inter_leg: 0.20024051671643334, stance_knee: 0.7622196546730206, swing_knee: 0.005692407913621449, stance_ankle: 0.4580949232952555, swing_ankle: 0.025208127282851468}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3237919874931263, dphi_b: 1.6194150155072395, bias: 0.5712062027795247}
      inter_leg: {phi_il: -1.7816883825212908, dphi_il: -0.37695684460562395, bias: 0.7631722010241264}
      stance_knee: {phi_k_st: -1.9973106739317978, dphi_k_st: -2.666980602818835, bias: 1.9937846372955805}
      swing_knee: {phi_k_sw: 0.020859385306602588, dphi_k_sw: -0.026318427412574424, bias: 0.031472491897069556}
      stance_ankle: {phi_a_st: -2.880728107822295, dphi_a_st: -0.027956509512263385, bias: -0.4970401913982916}
      swing_ankle: {phi_a_sw: -0.59694183081349, dphi_a_sw: -0.2434048570774664, bias: 0.0037967863998658036}
    init:
      upper_body: {phi_b: -0.9449572829898543, dphi_b: -0.2898925649362994, bias: 0.07244398389402332}
      inter_leg: {phi_il: -0.3423611004564712, dphi_il: -0.08443914035324851, bias: 0.010486072023626029}
      stance_knee: {phi_k_st: 0.3347892081935821, dphi_k_st: 0.8439180566317107, bias: -0.02135093114703062}
      swing_knee: {phi_k_sw: 0.31469315791565994, dphi_k_sw: 0.17458510798705132, bias: 0.13164266434249958}
      stance_ankle: {phi_a_st: -0.180015068491125, dphi_a_st: -0.4638623231141866, bias: 0.40930404460926495}
      swing_ankle: {phi_a_sw: -0.012490400688903098, dphi_a_sw: -0.6970297246770706, bias: 0.47640531139549497}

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
    t_init: 0.48561607004371804
    learning_rates: {upper_body: 0.09997321525786364, inter_leg: 0.20024051671643334, stance_knee: 0.8170192502031666, swing_knee: 0.11817687849895513, stance_ankle: 0.4580949232952555, swing_ankle: 0.06814876561693202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2876516223947343, dphi_b: 1.612439427946629, bias: 0.5712062027795247}
      inter_leg: {phi_il: -1.7606844178853502, dphi_il: -0.34778349318655244, bias: 0.7631722010241264}
      stance_knee: {phi_k_st: -1.954063136188934, dphi_k_st: -2.7257111589165968, bias: 1.9937846372955805}
      swing_knee: {phi_k_sw: 0.020859385306602588, dphi_k_sw: -0.026318427412574424, bias: 0.031472491897069556}
      stance_ankle: {phi_a_st: -2.880728107822295, dphi_a_st: 0.032711606137634575, bias: -0.4970401913982916}
      swing_ankle: {phi_a_sw: -0.5793285524861681, dphi_a_sw: -0.24074010169928872, bias: 0.007944597982824684}
    init:
      upper_body: {phi_b: -0.9287032370764994, dphi_b: -0.29270798171565715, bias: 0.07244398389402332}
      inter_leg: {phi_il: -0.35934358299465435, dphi_il: -0.13851177624323227, bias: 0.010486072023626029}
      stance_knee: {phi_k_st: 0.2135517380521749, dphi_k_st: 0.7512198798416898, bias: -0.02135093114703062}
      swing_knee: {phi_k_sw: 0.31469315791565994, dphi_k_sw: 0.17458510798705132, bias: 0.13164266434249958}
      stance_ankle: {phi_a_st: -0.180015068491125, dphi_a_st: -0.47170679714757846, bias: 0.40930404460926495}
      swing_ankle: {phi_a_sw: -0.028757408767244565, dphi_a_sw: -0.6790641664616928, bias: 0.4598879747957838}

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
    t_init: 0.48561607004371804
    learning_rates: {upper_body: 0.09997321525786364, inter_leg: 0.20024051671643334, stance_knee: 0.8170192502031666, swing_knee: 0.11817687849895513, stance_ankle: 0.4580949232952555, swing_ankle: 0.06814876561693202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2876516223947343, dphi_b: 1.612439427946629, bias: 0.5712062027795247}
      inter_leg: {phi_il: -1.7606844178853502, dphi_il: -0.34778349318655244, bias: 0.7631722010241264}
      stance_knee: {phi_k_st: -1.954063136188934, dphi_k_st: -2.7257111589165968, bias: 1.9937846372955805}
      swing_knee: {phi_k_sw: 0.020859385306602588, dphi_k_sw: -0.026318427412574424, bias: 0.031472491897069556}
      stance_ankle: {phi_a_st: -2.880728107822295, dphi_a_st: 0.032711606137634575, bias: -0.4970401913982916}
      swing_ankle: {phi_a_sw: -0.5793285524861681, dphi_a_sw: -0.24074010169928872, bias: 0.007944597982824684}
    init:
      upper_body: {phi_b: -0.9287032370764994, dphi_b: -0.29270798171565715, bias: 0.07244398389402332}
      inter_leg: {phi_il: -0.35934358299465435, dphi_il: -0.13851177624323227, bias: 0.010486072023626029}
      stance_knee: {phi_k_st: 0.2135517380521749, dphi_k_st: 0.7512198798416898, bias: -0.02135093114703062}
      swing_knee: {phi_k_sw: 0.31469315791565994, dphi_k_sw: 0.17458510798705132, bias: 0.13164266434249958}
      stance_ankle: {phi_a_st: -0.180015068491125, dphi_a_st: -0.47170679714757846, bias: 0.40930404460926495}
      swing_ankle: {phi_a_sw: -0.028757408767244565, dphi_a_sw: -0.6790641664616928, bias: 0.4598879747957838}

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
    t_init: 0.6125267526777681
    learning_rates: {upper_body: 0.029628138897906914, inter_leg: 0.3825658246318084, stance_knee: 0.7480417039731644, swing_knee: 0.285745009722209, stance_ankle: 0.5706627631409827, swing_ankle: 0.003964085512771887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2904169092888074, dphi_b: 1.6681825282125489, bias: 0.5729260770060232}
      inter_leg: {phi_il: -1.8004285568255123, dphi_il: -0.3590684610054381, bias: 0.7776867200803543}
      stance_knee: {phi_k_st: -1.9028203088081936, dphi_k_st: -2.6851980348505036, bias: 1.9063185672582614}
      swing_knee: {phi_k_sw: 0.00455132287030662, dphi_k_sw: -0.011485760402337805, bias: 0.01824594879454491}
      stance_ankle: {phi_a_st: -2.855255522922628, dphi_a_st: 0.020572476079996443, bias: -0.43535562645478254}
      swing_ankle: {phi_a_sw: -0.5950020231176273, dphi_a_sw: -0.25112079769646406, bias: 0.0027079278662677413}
    init:
      upper_body: {phi_b: -0.9225765632316861, dphi_b: -0.28888001312635875, bias: 0.06531173571264222}
      inter_leg: {phi_il: -0.3848965143190027, dphi_il: -0.03487667319737508, bias: 0.06588417604686786}
      stance_knee: {phi_k_st: 0.2751295205046118, dphi_k_st: 0.8048894226045714, bias: 0.02983295998181537}
      swing_knee: {phi_k_sw: 0.3732207795059581, dphi_k_sw: 0.2426011581644996, bias: 0.12704437536135108}
      stance_ankle: {phi_a_st: -0.18386037114312137, dphi_a_st: -0.5771137841595045, bias: 0.4320151265746019}
      swing_ankle: {phi_a_sw: -0.031075417022595392, dphi_a_sw: -0.6948218152190168, bias: 0.4611903252259818}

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
    t_init: 0.4821846653477557
    learning_rates: {upper_body: 0.06534918885253321, inter_leg: 0.02621276496225541, stance_knee: 0.5262105630907167, swing_knee: 0.14956698004138105, stance_ankle: 0.4240966773115818, swing_ankle: 0.23389679163234814}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3043975626499837, dphi_b: 1.6675612925725876, bias: 0.544428057087886}
      inter_leg: {phi_il: -1.7979125927591055, dphi_il: -0.29581726139898207, bias: 0.7482682688471254}
      stance_knee: {phi_k_st: -2.0694706657732294, dphi_k_st: -2.729078350028735, bias: 2.052588851119967}
      swing_knee: {phi_k_sw: 0.03181846185875695, dphi_k_sw: -0.035282407336973284, bias: 0.021875356241541015}
      stance_ankle: {phi_a_st: -2.8957251874611893, dphi_a_st: -0.0186898658549039, bias: -0.49142093420921995}
      swing_ankle: {phi_a_sw: -0.6018579806252816, dphi_a_sw: -0.22440464580689934, bias: -0.007560531927925381}
    init:
      upper_body: {phi_b: -0.9509711126093344, dphi_b: -0.23868875389554206, bias: 0.06406937810691907}
      inter_leg: {phi_il: -0.329646802203412, dphi_il: -0.03888128573905369, bias: -0.005008229536442849}
      stance_knee: {phi_k_st: 0.3690164665336807, dphi_k_st: 0.725928531320997, bias: -0.033441156809783594}
      swing_knee: {phi_k_sw: 0.35140384176148187, dphi_k_sw: 0.18459872981802164, bias: 0.12672118957989192}
      stance_ankle: {phi_a_st: -0.2753110009553456, dphi_a_st: -0.5722297899071982, bias: 0.46618072565500596}
      swing_ankle: {phi_a_sw: -0.03626726083090865, dphi_a_sw: -0.6895610537958711, bias: 0.48133116960593975}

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
    t_init: 0.4314732965425935
    learning_rates: {upper_body: 0.05378422856294178, inter_leg: 0.2143325006837744, stance_knee: 0.6451061753213033, swing_knee: 0.15312187075210887, stance_ankle: 0.3847304863253779, swing_ankle: 0.06995441580383154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.279951864781188, dphi_b: 1.666255558648289, bias: 0.5870553587836189}
      inter_leg: {phi_il: -1.7930148310828167, dphi_il: -0.32660907243438075, bias: 0.7577123325385274}
      stance_knee: {phi_k_st: -1.9256865390595352, dphi_k_st: -2.355812507317171, bias: 1.9384502812374342}
      swing_knee: {phi_k_sw: 0.011213009555885264, dphi_k_sw: -0.02872476395256833, bias: 0.03349186128702814}
      stance_ankle: {phi_a_st: -2.8971168531935745, dphi_a_st: 0.025456717053389158, bias: -0.5112303988780492}
      swing_ankle: {phi_a_sw: -0.597532841619161, dphi_a_sw: -0.26579956077316247, bias: 0.0030236715618741717}
    init:
      upper_body: {phi_b: -0.9165239258283089, dphi_b: -0.22997809206192824, bias: 0.06000756634019487}
      inter_leg: {phi_il: -0.33753336334540335, dphi_il: -0.011789794690440412, bias: -0.021486945538337448}
      stance_knee: {phi_k_st: 0.37312410575042126, dphi_k_st: 0.7170224833517918, bias: 0.12348964073687468}
      swing_knee: {phi_k_sw: 0.36792044602211604, dphi_k_sw: 0.1692046252885094, bias: 0.12880544796698354}
      stance_ankle: {phi_a_st: -0.12227004955796361, dphi_a_st: -0.4453514782140279, bias: 0.4885215995043846}
      swing_ankle: {phi_a_sw: -0.04920613154718202, dphi_a_sw: -0.6983010937161804, bias: 0.47361411294402733}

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
    t_init: 0.5889188598544464
    learning_rates: {upper_body: 0.12297040311413496, inter_leg: 0.31207917865587226, stance_knee: 0.6822824079903997, swing_knee: 0.021614741549053296, stance_ankle: 0.3152287598818382, swing_ankle: 0.055537868706067244}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2959484766484881, dphi_b: 1.6618252864737273, bias: 0.5914602262726949}
      inter_leg: {phi_il: -1.8070078649652672, dphi_il: -0.30745613642062924, bias: 0.8125121145962763}
      stance_knee: {phi_k_st: -1.959299979584992, dphi_k_st: -2.68593740624603, bias: 1.9941540130489057}
      swing_knee: {phi_k_sw: 0.01795735994119059, dphi_k_sw: -0.038444792656822505, bias: 0.01833529904830212}
      stance_ankle: {phi_a_st: -2.8409011394962214, dphi_a_st: -0.010630170529102149, bias: -0.4686641466740984}
      swing_ankle: {phi_a_sw: -0.5863792003309382, dphi_a_sw: -0.2236932139337491, bias: -0.003094995974601095}
    init:
      upper_body: {phi_b: -0.9196542811317743, dphi_b: -0.22579471166466228, bias: 0.024015791389282736}
      inter_leg: {phi_il: -0.2917318273264121, dphi_il: 0.0004427356994216049, bias: -0.030722710586987518}
      stance_knee: {phi_k_st: 0.35246802064859817, dphi_k_st: 0.7890295980178904, bias: 0.19392616890655923}
      swing_knee: {phi_k_sw: 0.3874157661512252, dphi_k_sw: 0.20463428733889258, bias: 0.12245580091636449}
      stance_ankle: {phi_a_st: -0.172267402278704, dphi_a_st: -0.45423506107294215, bias: 0.4220254816386192}
      swing_ankle: {phi_a_sw: 0.0010130631161206329, dphi_a_sw: -0.6723154581634991, bias: 0.4654247183658116}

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
    t_init: 0.47321623615986175
    learning_rates: {upper_body: 0.2363655331714851, inter_leg: 0.22797944774426024, stance_knee: 0.7888328248564581, swing_knee: 0.03020656814079315, stance_ankle: 0.16283586989195964, swing_ankle: 0.025667389959683602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.272626372706439, dphi_b: 1.5981981693357175, bias: 0.5520146706962771}
      inter_leg: {phi_il: -1.7772121089097135, dphi_il: -0.3840841124331579, bias: 0.7732142666090991}
      stance_knee: {phi_k_st: -1.894349523579466, dphi_k_st: -2.705177007461672, bias: 1.979223893452705}
      swing_knee: {phi_k_sw: 0.024829457254879596, dphi_k_sw: -0.0362361039943965, bias: 0.015678261000445705}
      stance_ankle: {phi_a_st: -2.8453175741381442, dphi_a_st: -0.018541163979803394, bias: -0.4627692545119546}
      swing_ankle: {phi_a_sw: -0.5443242704437181, dphi_a_sw: -0.2526100825321666, bias: 0.028835611495269413}
    init:
      upper_body: {phi_b: -0.9341960944679888, dphi_b: -0.30260825718535733, bias: 0.0437493750107454}
      inter_leg: {phi_il: -0.31232287735020786, dphi_il: -0.060344627627636344, bias: -0.00021422057492163568}
      stance_knee: {phi_k_st: 0.2896176539753095, dphi_k_st: 0.7763458209448024, bias: 0.08029576434804206}
      swing_knee: {phi_k_sw: 0.36486783276065765, dphi_k_sw: 0.1789612725585368, bias: 0.11868591964686281}
      stance_ankle: {phi_a_st: -0.35551162563327104, dphi_a_st: -0.5747079156715743, bias: 0.5382856174064099}
      swing_ankle: {phi_a_sw: -0.0277191260385135, dphi_a_sw: -0.6858939593543807, bias: 0.48335407250182316}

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
    t_init: 0.5582606053974477
    learning_rates: {upper_body: 0.15562256029210464, inter_leg: 0.3222900797997715, stance_knee: 0.6340721780774832, swing_knee: 0.14433830258531052, stance_ankle: 0.326790391936281, swing_ankle: 0.027430140798553094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2943172260510092, dphi_b: 1.647270789675353, bias: 0.5577876804214732}
      inter_leg: {phi_il: -1.783398259727928, dphi_il: -0.2955362414450927, bias: 0.7773452288054427}
      stance_knee: {phi_k_st: -1.9284097577070787, dphi_k_st: -2.721212813433663, bias: 1.9608735631355276}
      swing_knee: {phi_k_sw: 0.03418814224463201, dphi_k_sw: -0.019335875828456854, bias: 0.013803690351988598}
      stance_ankle: {phi_a_st: -2.8456034192912676, dphi_a_st: -0.0021657322241036966, bias: -0.4531169657415823}
      swing_ankle: {phi_a_sw: -0.5927233965610964, dphi_a_sw: -0.22232252581613515, bias: -0.0025767522802314564}
    init:
      upper_body: {phi_b: -0.9305621220128135, dphi_b: -0.2343418381296187, bias: 0.056811930570147794}
      inter_leg: {phi_il: -0.2907158542148154, dphi_il: -0.012146022474244527, bias: 0.05784360584421763}
      stance_knee: {phi_k_st: 0.3548918120738644, dphi_k_st: 0.8449908442201368, bias: -0.052911652717036295}
      swing_knee: {phi_k_sw: 0.392002297094345, dphi_k_sw: 0.18013285684609606, bias: 0.12082188787195941}
      stance_ankle: {phi_a_st: -0.18635575524594852, dphi_a_st: -0.4723123408742819, bias: 0.442960661396621}
      swing_ankle: {phi_a_sw: -0.021927965277769135, dphi_a_sw: -0.6735540643202075, bias: 0.4625422994053415}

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
    t_init: 0.5609966976496648
    learning_rates: {upper_body: 0.20591051837161783, inter_leg: 0.12704176472182138, stance_knee: 0.6469938314155497, swing_knee: 0.10335176963293798, stance_ankle: 0.2043361786632973, swing_ankle: 0.11961537641667305}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.325664592633453, dphi_b: 1.6792782650830165, bias: 0.5951216395533374}
      inter_leg: {phi_il: -1.7917043050416852, dphi_il: -0.31462135939381175, bias: 0.7700132042638635}
      stance_knee: {phi_k_st: -2.0413196418068025, dphi_k_st: -2.7288396872829352, bias: 2.081570938160871}
      swing_knee: {phi_k_sw: 0.032841364269847344, dphi_k_sw: -0.04273232676515099, bias: 0.019770845336356854}
      stance_ankle: {phi_a_st: -2.8753564920527945, dphi_a_st: 0.002924460871582839, bias: -0.49943508892623006}
      swing_ankle: {phi_a_sw: -0.5924901198778602, dphi_a_sw: -0.22439262083603526, bias: -0.009766788125033538}
    init:
      upper_body: {phi_b: -0.967778430528007, dphi_b: -0.22263411816281375, bias: 0.02774220678327609}
      inter_leg: {phi_il: -0.3289018823461725, dphi_il: 0.0017722588600878055, bias: 0.01614889479717798}
      stance_knee: {phi_k_st: 0.31253002279102016, dphi_k_st: 0.7597466998022858, bias: -0.09495308132420945}
      swing_knee: {phi_k_sw: 0.36752957668077435, dphi_k_sw: 0.2075762989024971, bias: 0.12594807419565163}
      stance_ankle: {phi_a_st: -0.3391073307876364, dphi_a_st: -0.5447883869994455, bias: 0.4383812236793982}
      swing_ankle: {phi_a_sw: -0.06387604646422324, dphi_a_sw: -0.6689594703694658, bias: 0.4740566684070646}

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
    t_init: 0.5475380625527141
    learning_rates: {upper_body: 0.08368464157500222, inter_leg: 0.05096629057226018, stance_knee: 0.7769337628912534, swing_knee: 0.00046228920679612304, stance_ankle: 0.14861351288448896, swing_ankle: 0.14342528143305935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2610982208393209, dphi_b: 1.6455769989392297, bias: 0.5473559675012025}
      inter_leg: {phi_il: -1.8043301389625352, dphi_il: -0.32411801240035076, bias: 0.7735199219646179}
      stance_knee: {phi_k_st: -2.003854402919454, dphi_k_st: -2.6802395702773407, bias: 2.0130481695840112}
      swing_knee: {phi_k_sw: 0.03019949559742069, dphi_k_sw: -0.023399022365913524, bias: 0.03692687929836663}
      stance_ankle: {phi_a_st: -2.926978701082509, dphi_a_st: 0.0028131031033096715, bias: -0.4558717766129571}
      swing_ankle: {phi_a_sw: -0.5819079746132485, dphi_a_sw: -0.2661325526217174, bias: 0.0029479742385077235}
    init:
      upper_body: {phi_b: -0.933199786006164, dphi_b: -0.26472610870673874, bias: 0.033930312788929606}
      inter_leg: {phi_il: -0.2916823708662724, dphi_il: 0.044553673518361585, bias: 0.0023294655628398144}
      stance_knee: {phi_k_st: 0.45823116852468737, dphi_k_st: 0.6819404240594709, bias: 0.16565948806025016}
      swing_knee: {phi_k_sw: 0.35858571191437155, dphi_k_sw: 0.1692915269401041, bias: 0.13086520855965542}
      stance_ankle: {phi_a_st: -0.3503362482198411, dphi_a_st: -0.486440091587827, bias: 0.5273232694917486}
      swing_ankle: {phi_a_sw: -0.016218278992284518, dphi_a_sw: -0.6963724125923823, bias: 0.47042907577323845}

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
    t_init: 0.5919889001672962
    learning_rates: {upper_body: 0.08371519049991008, inter_leg: 0.06336910681250393, stance_knee: 0.5592049449589147, swing_knee: 0.13490280306430097, stance_ankle: 0.2830163777415173, swing_ankle: 0.19092277451326936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.299669353405177, dphi_b: 1.6458933914014156, bias: 0.5570803011483532}
      inter_leg: {phi_il: -1.8102662915031769, dphi_il: -0.3298131956268799, bias: 0.7769590171707479}
      stance_knee: {phi_k_st: -1.8361464239292442, dphi_k_st: -2.6833953785522464, bias: 1.8778637572313295}
      swing_knee: {phi_k_sw: 0.03863166848794353, dphi_k_sw: -0.02568860356725693, bias: 0.024883798798065255}
      stance_ankle: {phi_a_st: -2.8444758529945413, dphi_a_st: -0.002043798015572398, bias: -0.5304196307314211}
      swing_ankle: {phi_a_sw: -0.602916363430594, dphi_a_sw: -0.24466097157735464, bias: 0.0040788762545701865}
    init:
      upper_body: {phi_b: -0.9517177196724074, dphi_b: -0.32970175167062354, bias: 0.05720470159060817}
      inter_leg: {phi_il: -0.3368907245676038, dphi_il: 0.044195202177677875, bias: 0.0048722576247407865}
      stance_knee: {phi_k_st: 0.29252592115288356, dphi_k_st: 0.7355447138163476, bias: 0.14661031997633153}
      swing_knee: {phi_k_sw: 0.3615350779637263, dphi_k_sw: 0.17346541709891863, bias: 0.13924891018645957}
      stance_ankle: {phi_a_st: -0.3257887102611481, dphi_a_st: -0.5353974693276831, bias: 0.4930506218592054}
      swing_ankle: {phi_a_sw: -0.07699293342731074, dphi_a_sw: -0.668118673547593, bias: 0.44953245504876976}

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
    t_init: 0.5793445702600988
    learning_rates: {upper_body: 0.056661381359598334, inter_leg: 0.005593773959747431, stance_knee: 0.5900509284815376, swing_knee: 0.24356946754559305, stance_ankle: 0.26844550757322205, swing_ankle: 0.09271233999735376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.301926134032103, dphi_b: 1.64870656730041, bias: 0.5529555959952253}
      inter_leg: {phi_il: -1.81003183726616, dphi_il: -0.32954640214472863, bias: 0.777100788933814}
      stance_knee: {phi_k_st: -1.850464560345852, dphi_k_st: -2.676914214098124, bias: 1.885247084289559}
      swing_knee: {phi_k_sw: 0.027724481194573193, dphi_k_sw: -0.020422851316315663, bias: 0.0044531500010449206}
      stance_ankle: {phi_a_st: -2.8560206600127294, dphi_a_st: -0.004225499966429451, bias: -0.5298569703389712}
      swing_ankle: {phi_a_sw: -0.6066291374887498, dphi_a_sw: -0.24839069570324623, bias: 0.006515427838116186}
    init:
      upper_body: {phi_b: -0.9486426182623535, dphi_b: -0.3266513780604117, bias: 0.058863870015578586}
      inter_leg: {phi_il: -0.3368815976980412, dphi_il: 0.0438756618741957, bias: 0.0053705344271761084}
      stance_knee: {phi_k_st: 0.348463998252291, dphi_k_st: 0.7371942697602101, bias: 0.14244444496348083}
      swing_knee: {phi_k_sw: 0.34568376521847144, dphi_k_sw: 0.14684567635788298, bias: 0.13871556590535195}
      stance_ankle: {phi_a_st: -0.3401490661446791, dphi_a_st: -0.5267420303544765, bias: 0.5127119347275372}
      swing_ankle: {phi_a_sw: -0.07782948411562413, dphi_a_sw: -0.6654404826705036, bias: 0.4449612819774641}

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
    t_init: 0.5793445702600988
    learning_rates: {upper_body: 0.056661381359598334, inter_leg: 0.005593773959747431, stance_knee: 0.5900509284815376, swing_knee: 0.24356946754559305, stance_ankle: 0.26844550757322205, swing_ankle: 0.09271233999735376}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.301926134032103, dphi_b: 1.64870656730041, bias: 0.5529555959952253}
      inter_leg: {phi_il: -1.81003183726616, dphi_il: -0.32954640214472863, bias: 0.777100788933814}
      stance_knee: {phi_k_st: -1.850464560345852, dphi_k_st: -2.676914214098124, bias: 1.885247084289559}
      swing_knee: {phi_k_sw: 0.027724481194573193, dphi_k_sw: -0.020422851316315663, bias: 0.0044531500010449206}
      stance_ankle: {phi_a_st: -2.8560206600127294, dphi_a_st: -0.004225499966429451, bias: -0.5298569703389712}
      swing_ankle: {phi_a_sw: -0.6066291374887498, dphi_a_sw: -0.24839069570324623, bias: 0.006515427838116186}
    init:
      upper_body: {phi_b: -0.9486426182623535, dphi_b: -0.3266513780604117, bias: 0.058863870015578586}
      inter_leg: {phi_il: -0.3368815976980412, dphi_il: 0.0438756618741957, bias: 0.0053705344271761084}
      stance_knee: {phi_k_st: 0.348463998252291, dphi_k_st: 0.7371942697602101, bias: 0.14244444496348083}
      swing_knee: {phi_k_sw: 0.34568376521847144, dphi_k_sw: 0.14684567635788298, bias: 0.13871556590535195}
      stance_ankle: {phi_a_st: -0.3401490661446791, dphi_a_st: -0.5267420303544765, bias: 0.5127119347275372}
      swing_ankle: {phi_a_sw: -0.07782948411562413, dphi_a_sw: -0.6654404826705036, bias: 0.4449612819774641}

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
    t_init: 0.5543531157509666
    learning_rates: {upper_body: 0.04676574302551935, inter_leg: 0.20341169675705315, stance_knee: 0.800464921947349, swing_knee: 0.11731559536964023, stance_ankle: 0.5249395342266496, swing_ankle: 0.11292246756597807}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3048822950121002, dphi_b: 1.6414604294238588, bias: 0.5557479996825534}
      inter_leg: {phi_il: -1.7902945336244889, dphi_il: -0.3663744180254518, bias: 0.7727781573293345}
      stance_knee: {phi_k_st: -1.9485257650718806, dphi_k_st: -2.7042422162838533, bias: 1.9324992435054926}
      swing_knee: {phi_k_sw: -0.009409421098466196, dphi_k_sw: -0.05823911516208744, bias: 0.04388239951463958}
      stance_ankle: {phi_a_st: -2.881668882135461, dphi_a_st: 0.024526625211720967, bias: -0.44372399530802775}
      swing_ankle: {phi_a_sw: -0.5128428181430885, dphi_a_sw: -0.2508715396221964, bias: -0.016701317298077733}
    init:
      upper_body: {phi_b: -0.9600173490430302, dphi_b: -0.32660271126606527, bias: 0.046780392791615555}
      inter_leg: {phi_il: -0.325187492451902, dphi_il: 0.04902759871561282, bias: 0.020016516814001448}
      stance_knee: {phi_k_st: 0.3345875856374176, dphi_k_st: 0.6278902690523294, bias: 0.10943222384594163}
      swing_knee: {phi_k_sw: 0.3438869494794503, dphi_k_sw: 0.1679375055725473, bias: 0.136978196259005}
      stance_ankle: {phi_a_st: -0.3265399862868491, dphi_a_st: -0.48119202354916535, bias: 0.39313490570074344}
      swing_ankle: {phi_a_sw: 0.005810486233327606, dphi_a_sw: -0.6973064910313355, bias: 0.47006340643903355}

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
    t_init: 0.5883918670369823
    learning_rates: {upper_body: 0.12299302753802761, inter_leg: 0.4241652118853356, stance_knee: 0.565725174014558, swing_knee: 0.021941213515376715, stance_ankle: 0.42917863702282777, swing_ankle: 0.11808332724445206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2599123135407801, dphi_b: 1.665978823261738, bias: 0.5625721159034222}
      inter_leg: {phi_il: -1.7509962917269397, dphi_il: -0.36481130105365733, bias: 0.7893845662455344}
      stance_knee: {phi_k_st: -1.9658410260512953, dphi_k_st: -2.7152077127241636, bias: 1.9817240103407778}
      swing_knee: {phi_k_sw: -0.009705545056090859, dphi_k_sw: -0.06298422042077831, bias: 0.011504517351344525}
      stance_ankle: {phi_a_st: -2.8637851177736495, dphi_a_st: 0.0286231798454841, bias: -0.43263991913429156}
      swing_ankle: {phi_a_sw: -0.5129493190923672, dphi_a_sw: -0.1995679264819428, bias: -0.0035979405024605996}
    init:
      upper_body: {phi_b: -0.929307119472513, dphi_b: -0.2546721677288507, bias: 0.03913825045200386}
      inter_leg: {phi_il: -0.3464439246918454, dphi_il: 0.04612555534765349, bias: -0.04292955302494333}
      stance_knee: {phi_k_st: 0.2888677305389937, dphi_k_st: 0.6234928898545894, bias: 0.16036541461066647}
      swing_knee: {phi_k_sw: 0.33812010259101594, dphi_k_sw: 0.16884062135494268, bias: 0.11436746486696087}
      stance_ankle: {phi_a_st: -0.2234263089705496, dphi_a_st: -0.4606920136073872, bias: 0.5103059636922271}
      swing_ankle: {phi_a_sw: 0.015980758528906666, dphi_a_sw: -0.7124257950796171, bias: 0.45955821026008603}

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
    t_init: 0.5883918670369823
    learning_rates: {upper_body: 0.12299302753802761, inter_leg: 0.4241652118853356, stance_knee: 0.565725174014558, swing_knee: 0.021941213515376715, stance_ankle: 0.42917863702282777, swing_ankle: 0.11808332724445206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2599123135407801, dphi_b: 1.665978823261738, bias: 0.5625721159034222}
      inter_leg: {phi_il: -1.7509962917269397, dphi_il: -0.36481130105365733, bias: 0.7893845662455344}
      stance_knee: {phi_k_st: -1.9658410260512953, dphi_k_st: -2.7152077127241636, bias: 1.9817240103407778}
      swing_knee: {phi_k_sw: -0.009705545056090859, dphi_k_sw: -0.06298422042077831, bias: 0.011504517351344525}
      stance_ankle: {phi_a_st: -2.8637851177736495, dphi_a_st: 0.0286231798454841, bias: -0.43263991913429156}
      swing_ankle: {phi_a_sw: -0.5129493190923672, dphi_a_sw: -0.1995679264819428, bias: -0.0035979405024605996}
    init:
      upper_body: {phi_b: -0.929307119472513, dphi_b: -0.2546721677288507, bias: 0.03913825045200386}
      inter_leg: {phi_il: -0.3464439246918454, dphi_il: 0.04612555534765349, bias: -0.04292955302494333}
      stance_knee: {phi_k_st: 0.2888677305389937, dphi_k_st: 0.6234928898545894, bias: 0.16036541461066647}
      swing_knee: {phi_k_sw: 0.33812010259101594, dphi_k_sw: 0.16884062135494268, bias: 0.11436746486696087}
      stance_ankle: {phi_a_st: -0.2234263089705496, dphi_a_st: -0.4606920136073872, bias: 0.5103059636922271}
      swing_ankle: {phi_a_sw: 0.015980758528906666, dphi_a_sw: -0.7124257950796171, bias: 0.45955821026008603}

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
    t_init: 0.5505385777103363
    learning_rates: {upper_body: 0.2841555342745865, inter_leg: 0.2853831041339416, stance_knee: 0.681218011013509, swing_knee: 0.11097939915778643, stance_ankle: 0.4328686930936782, swing_ankle: 0.024864828877058535}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.309215256399307, dphi_b: 1.642632206300102, bias: 0.5541998852087443}
      inter_leg: {phi_il: -1.776863910093083, dphi_il: -0.31559965720215155, bias: 0.7646338561747588}
      stance_knee: {phi_k_st: -1.8964823937486757, dphi_k_st: -2.7184054864280807, bias: 1.9365959739360228}
      swing_knee: {phi_k_sw: 0.04537537897821316, dphi_k_sw: -0.007211642009401318, bias: 0.011916098429823548}
      stance_ankle: {phi_a_st: -2.8928035725184285, dphi_a_st: -0.03392076325674933, bias: -0.493082423184075}
      swing_ankle: {phi_a_sw: -0.5971660614405072, dphi_a_sw: -0.23691895130655066, bias: -0.010923801524342323}
    init:
      upper_body: {phi_b: -0.9488449195194513, dphi_b: -0.32477225845512964, bias: 0.023435894845147815}
      inter_leg: {phi_il: -0.3315762748572834, dphi_il: -0.02488223425208653, bias: 0.010052278507268066}
      stance_knee: {phi_k_st: 0.27599641298055316, dphi_k_st: 0.8558616546011745, bias: 0.04834820392317053}
      swing_knee: {phi_k_sw: 0.40258246187111313, dphi_k_sw: 0.16131020120013462, bias: 0.12200227140469529}
      stance_ankle: {phi_a_st: -0.255946690967004, dphi_a_st: -0.46537210155576253, bias: 0.5099190965160733}
      swing_ankle: {phi_a_sw: -0.018176219711742537, dphi_a_sw: -0.6713501200379038, bias: 0.47444218073134237}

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
    t_init: 0.5215389881048682
    learning_rates: {upper_body: 0.03846881726687496, inter_leg: 0.22427998968643265, stance_knee: 0.6065637559987201, swing_knee: 0.15069728575367813, stance_ankle: 0.3917095804788612, swing_ankle: 0.028559445526406543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2637513439874026, dphi_b: 1.6482109088797732, bias: 0.555640857282898}
      inter_leg: {phi_il: -1.792061461384267, dphi_il: -0.3580504569787237, bias: 0.7801844513607837}
      stance_knee: {phi_k_st: -1.9395436856860182, dphi_k_st: -2.66832005773785, bias: 1.983057141460458}
      swing_knee: {phi_k_sw: -0.0017085347982342368, dphi_k_sw: -0.021148636485292693, bias: 0.025503434967274086}
      stance_ankle: {phi_a_st: -2.862361281360039, dphi_a_st: 0.04787205982883028, bias: -0.44176955863163764}
      swing_ankle: {phi_a_sw: -0.583225674143231, dphi_a_sw: -0.24970986388268285, bias: -0.004678992400621355}
    init:
      upper_body: {phi_b: -0.9359148499617823, dphi_b: -0.3310017923371329, bias: 0.0458317015300642}
      inter_leg: {phi_il: -0.24296844845288296, dphi_il: 0.048478528472709496, bias: 0.0054405872975820686}
      stance_knee: {phi_k_st: 0.4032377052799174, dphi_k_st: 0.6528807572649062, bias: 0.1360018972792295}
      swing_knee: {phi_k_sw: 0.3517716801974217, dphi_k_sw: 0.22008502140163, bias: 0.11263719480983875}
      stance_ankle: {phi_a_st: -0.3564929825395103, dphi_a_st: -0.4444272553346772, bias: 0.3828164454151161}
      swing_ankle: {phi_a_sw: -0.008298759420016955, dphi_a_sw: -0.6994767376615074, bias: 0.4683246476889579}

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
    t_init: 0.5215389881048682
    learning_rates: {upper_body: 0.03846881726687496, inter_leg: 0.22427998968643265, stance_knee: 0.6065637559987201, swing_knee: 0.15069728575367813, stance_ankle: 0.3917095804788612, swing_ankle: 0.028559445526406543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2637513439874026, dphi_b: 1.6482109088797732, bias: 0.555640857282898}
      inter_leg: {phi_il: -1.792061461384267, dphi_il: -0.3580504569787237, bias: 0.7801844513607837}
      stance_knee: {phi_k_st: -1.9395436856860182, dphi_k_st: -2.66832005773785, bias: 1.983057141460458}
      swing_knee: {phi_k_sw: -0.0017085347982342368, dphi_k_sw: -0.021148636485292693, bias: 0.025503434967274086}
      stance_ankle: {phi_a_st: -2.862361281360039, dphi_a_st: 0.04787205982883028, bias: -0.44176955863163764}
      swing_ankle: {phi_a_sw: -0.583225674143231, dphi_a_sw: -0.24970986388268285, bias: -0.004678992400621355}
    init:
      upper_body: {phi_b: -0.9359148499617823, dphi_b: -0.3310017923371329, bias: 0.0458317015300642}
      inter_leg: {phi_il: -0.24296844845288296, dphi_il: 0.048478528472709496, bias: 0.0054405872975820686}
      stance_knee: {phi_k_st: 0.4032377052799174, dphi_k_st: 0.6528807572649062, bias: 0.1360018972792295}
      swing_knee: {phi_k_sw: 0.3517716801974217, dphi_k_sw: 0.22008502140163, bias: 0.11263719480983875}
      stance_ankle: {phi_a_st: -0.3564929825395103, dphi_a_st: -0.4444272553346772, bias: 0.3828164454151161}
      swing_ankle: {phi_a_sw: -0.008298759420016955, dphi_a_sw: -0.6994767376615074, bias: 0.4683246476889579}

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
    t_init: 0.6062334264715656
    learning_rates: {upper_body: 0.0626445679911371, inter_leg: 0.26992066152026295, stance_knee: 0.5282354519755308, swing_knee: 0.11931123663340784, stance_ankle: 0.3642100444155108, swing_ankle: 0.10258414600149277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2674223927639814, dphi_b: 1.6495456956361922, bias: 0.5499072158466572}
      inter_leg: {phi_il: -1.7840894078072382, dphi_il: -0.3778914699686268, bias: 0.7909425871698412}
      stance_knee: {phi_k_st: -1.927199792380606, dphi_k_st: -2.73034886734332, bias: 1.9892711754317765}
      swing_knee: {phi_k_sw: -0.002448996208291774, dphi_k_sw: -0.06216933500853242, bias: 0.016505543806234882}
      stance_ankle: {phi_a_st: -2.8706480394055216, dphi_a_st: 0.03930167592527506, bias: -0.4348650805025678}
      swing_ankle: {phi_a_sw: -0.607220131759698, dphi_a_sw: -0.252841946560338, bias: -0.0076164704595668995}
    init:
      upper_body: {phi_b: -0.9396850734689047, dphi_b: -0.3351685335229654, bias: 0.0431142003609563}
      inter_leg: {phi_il: -0.23578455847156254, dphi_il: 0.06013137207900592, bias: 0.009826394665563908}
      stance_knee: {phi_k_st: 0.4377310879431242, dphi_k_st: 0.8464529162563911, bias: 0.15381289563180214}
      swing_knee: {phi_k_sw: 0.35444076607438, dphi_k_sw: 0.16974822284030375, bias: 0.10099752718627608}
      stance_ankle: {phi_a_st: -0.35266066741375063, dphi_a_st: -0.4162692090202312, bias: 0.3513799370001498}
      swing_ankle: {phi_a_sw: -0.05482224346707529, dphi_a_sw: -0.6999596274484219, bias: 0.4526962561307028}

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
    t_init: 0.6062334264715656
    learning_rates: {upper_body: 0.0626445679911371, inter_leg: 0.26992066152026295, stance_knee: 0.5282354519755308, swing_knee: 0.11931123663340784, stance_ankle: 0.3642100444155108, swing_ankle: 0.10258414600149277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2674223927639814, dphi_b: 1.6495456956361922, bias: 0.5499072158466572}
      inter_leg: {phi_il: -1.7840894078072382, dphi_il: -0.3778914699686268, bias: 0.7909425871698412}
      stance_knee: {phi_k_st: -1.927199792380606, dphi_k_st: -2.73034886734332, bias: 1.9892711754317765}
      swing_knee: {phi_k_sw: -0.002448996208291774, dphi_k_sw: -0.06216933500853242, bias: 0.016505543806234882}
      stance_ankle: {phi_a_st: -2.8706480394055216, dphi_a_st: 0.03930167592527506, bias: -0.4348650805025678}
      swing_ankle: {phi_a_sw: -0.607220131759698, dphi_a_sw: -0.252841946560338, bias: -0.0076164704595668995}
    init:
      upper_body: {phi_b: -0.9396850734689047, dphi_b: -0.3351685335229654, bias: 0.0431142003609563}
      inter_leg: {phi_il: -0.23578455847156254, dphi_il: 0.06013137207900592, bias: 0.009826394665563908}
      stance_knee: {phi_k_st: 0.4377310879431242, dphi_k_st: 0.8464529162563911, bias: 0.15381289563180214}
      swing_knee: {phi_k_sw: 0.35444076607438, dphi_k_sw: 0.16974822284030375, bias: 0.10099752718627608}
      stance_ankle: {phi_a_st: -0.35266066741375063, dphi_a_st: -0.4162692090202312, bias: 0.3513799370001498}
      swing_ankle: {phi_a_sw: -0.05482224346707529, dphi_a_sw: -0.6999596274484219, bias: 0.4526962561307028}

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
    t_init: 0.6062334264715656
    learning_rates: {upper_body: 0.0626445679911371, inter_leg: 0.3512391886950228, stance_knee: 0.7118517881026061, swing_knee: 0.020939566048954222, stance_ankle: 0.3642100444155108, swing_ankle: 0.05219242970436435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2674223927639814, dphi_b: 1.6495456956361922, bias: 0.5499072158466572}
      inter_leg: {phi_il: -1.7840894078072382, dphi_il: -0.3778914699686268, bias: 0.7978658135318928}
      stance_knee: {phi_k_st: -1.956591896496964, dphi_k_st: -2.692673049723456, bias: 1.9830298515058151}
      swing_knee: {phi_k_sw: -0.002448996208291774, dphi_k_sw: -0.06216933500853242, bias: 0.02769216074258127}
      stance_ankle: {phi_a_st: -3.0093804606662196, dphi_a_st: 0.03930167592527506, bias: -0.44486600745453997}
      swing_ankle: {phi_a_sw: -0.607220131759698, dphi_a_sw: -0.252841946560338, bias: -0.015190353462469577}
    init:
      upper_body: {phi_b: -0.9396850734689047, dphi_b: -0.3351685335229654, bias: 0.0431142003609563}
      inter_leg: {phi_il: -0.23578455847156254, dphi_il: 0.06013137207900592, bias: 0.012736640555216925}
      stance_knee: {phi_k_st: 0.49289544104868466, dphi_k_st: 0.6938291596427383, bias: -0.005497804957765546}
      swing_knee: {phi_k_sw: 0.35444076607438, dphi_k_sw: 0.16974822284030375, bias: 0.13394325557549758}
      stance_ankle: {phi_a_st: -0.26419790560179623, dphi_a_st: -0.4162692090202312, bias: 0.33207124869106}
      swing_ankle: {phi_a_sw: -0.05482224346707529, dphi_a_sw: -0.6999596274484219, bias: 0.46240989961794904}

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
    t_init: 0.5702260539382357
    learning_rates: {upper_body: 0.18349174523404493, inter_leg: 0.06397558545140954, stance_knee: 0.696876732036534, swing_knee: 0.16307585335217284, stance_ankle: 0.1727821879332832, swing_ankle: 0.004050222239757714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2817445936757075, dphi_b: 1.6799240329551501, bias: 0.5378923134999269}
      inter_leg: {phi_il: -1.754476095374764, dphi_il: -0.36479799500426424, bias: 0.8092639616371369}
      stance_knee: {phi_k_st: -2.033524170607427, dphi_k_st: -2.6816948383593555, bias: 2.078507272550247}
      swing_knee: {phi_k_sw: 0.06659011757433858, dphi_k_sw: -0.05585646518122131, bias: -0.014955656186775971}
      stance_ankle: {phi_a_st: -2.863243992569942, dphi_a_st: -0.0034700697016670327, bias: -0.4584810386297475}
      swing_ankle: {phi_a_sw: -0.6068243998145049, dphi_a_sw: -0.23493504150028885, bias: -0.01526337737588478}
    init:
      upper_body: {phi_b: -0.9489729973162577, dphi_b: -0.23228765147595287, bias: 0.044472246368569765}
      inter_leg: {phi_il: -0.373673546334273, dphi_il: 0.065010743399731, bias: -0.03502264215804191}
      stance_knee: {phi_k_st: 0.4835975619740895, dphi_k_st: 0.8591855989376871, bias: 0.11800302503437508}
      swing_knee: {phi_k_sw: 0.357989417659007, dphi_k_sw: 0.11593956903669175, bias: 0.11397681555077445}
      stance_ankle: {phi_a_st: -0.32100276453744675, dphi_a_st: -0.5056982578510453, bias: 0.5676655111548607}
      swing_ankle: {phi_a_sw: -0.06590785138649256, dphi_a_sw: -0.6881941250812165, bias: 0.48216015255203115}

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
    t_init: 0.5651538008485917
    learning_rates: {upper_body: 0.15626421541086558, inter_leg: 0.053831560646792, stance_knee: 0.7244648177583943, swing_knee: 0.14519461232023795, stance_ankle: 0.29492898918918065, swing_ankle: 0.14202559020751093}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2663314517394393, dphi_b: 1.675860583284217, bias: 0.5329191854217791}
      inter_leg: {phi_il: -1.760491953386588, dphi_il: -0.3795379287767096, bias: 0.7746373659898174}
      stance_knee: {phi_k_st: -1.8489161417476736, dphi_k_st: -2.749157388694466, bias: 1.8881076480795}
      swing_knee: {phi_k_sw: 0.029599935290051862, dphi_k_sw: -0.030472791255731487, bias: 0.008002313741608775}
      stance_ankle: {phi_a_st: -2.872129013486049, dphi_a_st: 0.020630910604942838, bias: -0.48821718999264035}
      swing_ankle: {phi_a_sw: -0.5748238727426896, dphi_a_sw: -0.21911032918968248, bias: -0.03174745940933674}
    init:
      upper_body: {phi_b: -0.9299596933992023, dphi_b: -0.22623487163048278, bias: 0.07017466327344672}
      inter_leg: {phi_il: -0.33357237703127157, dphi_il: 0.06418931657847894, bias: 0.010034230894764573}
      stance_knee: {phi_k_st: 0.6945213663169202, dphi_k_st: 0.7058547024563898, bias: -0.08074147624806677}
      swing_knee: {phi_k_sw: 0.37870518463638686, dphi_k_sw: 0.22240732301608032, bias: 0.12188731084190439}
      stance_ankle: {phi_a_st: -0.32417604061468186, dphi_a_st: -0.4793063483585527, bias: 0.4088821220315786}
      swing_ankle: {phi_a_sw: -0.03156693751100413, dphi_a_sw: -0.6911570888015299, bias: 0.5045646152736186}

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
    t_init: 0.6042931593032684
    learning_rates: {upper_body: 0.18213382369207837, inter_leg: 0.1771096859930359, stance_knee: 0.450759547401281, swing_knee: 0.09524987611248677, stance_ankle: 0.36074175761912647, swing_ankle: 0.08396939860921547}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.270066039105537, dphi_b: 1.648588174566901, bias: 0.5483270814376544}
      inter_leg: {phi_il: -1.809372298859784, dphi_il: -0.3608036787322354, bias: 0.8060748438625899}
      stance_knee: {phi_k_st: -1.9983379872195175, dphi_k_st: -2.679713766161802, bias: 2.024104904984731}
      swing_knee: {phi_k_sw: 0.031201456072201254, dphi_k_sw: -0.013082294801934975, bias: 0.02397354924585555}
      stance_ankle: {phi_a_st: -2.726853751105805, dphi_a_st: 0.0007466681574962667, bias: -0.49722891001850233}
      swing_ankle: {phi_a_sw: -0.5994362453973354, dphi_a_sw: -0.2332148408128443, bias: -0.01423429908177952}
    init:
      upper_body: {phi_b: -0.9259725050497871, dphi_b: -0.3354423188339938, bias: 0.06002802967888249}
      inter_leg: {phi_il: -0.39713460551370866, dphi_il: 0.040498825404314785, bias: 0.03903331104731782}
      stance_knee: {phi_k_st: 0.6951338643457052, dphi_k_st: 0.8447785611697451, bias: 0.00013784320399442586}
      swing_knee: {phi_k_sw: 0.37273946531191193, dphi_k_sw: 0.2204548102601935, bias: 0.13014544086994848}
      stance_ankle: {phi_a_st: -0.18635548710970765, dphi_a_st: -0.5310607510320119, bias: 0.29675243087684744}
      swing_ankle: {phi_a_sw: -0.06719034959037959, dphi_a_sw: -0.7098547951993534, bias: 0.4964607253825629}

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
    t_init: 0.5847818763068787
    learning_rates: {upper_body: 0.1288595793011371, inter_leg: 0.32078175234048145, stance_knee: 0.5464299342429263, swing_knee: 0.15729715484067566, stance_ankle: 0.41670664922262063, swing_ankle: 0.07639275407197248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2599751138056943, dphi_b: 1.6543265948324908, bias: 0.525581367819213}
      inter_leg: {phi_il: -1.7353338065205581, dphi_il: -0.3749588357128877, bias: 0.7587948950772649}
      stance_knee: {phi_k_st: -1.9981102359523235, dphi_k_st: -2.7793594507596526, bias: 2.048046183666185}
      swing_knee: {phi_k_sw: 0.007903317706417841, dphi_k_sw: -0.0579511512658438, bias: 0.021528080045238176}
      stance_ankle: {phi_a_st: -3.037969990573418, dphi_a_st: 0.03301253521551156, bias: -0.4673781468942194}
      swing_ankle: {phi_a_sw: -0.6091630711466507, dphi_a_sw: -0.24157469827786834, bias: -0.010219978312487023}
    init:
      upper_body: {phi_b: -0.8774294543111912, dphi_b: -0.3349796017321767, bias: 0.06755705612542104}
      inter_leg: {phi_il: -0.39167011710754146, dphi_il: 0.03971347487717236, bias: 0.026101042722286305}
      stance_knee: {phi_k_st: 0.42975453791849916, dphi_k_st: 0.7079066215691333, bias: -0.04734213534455492}
      swing_knee: {phi_k_sw: 0.37588105268859356, dphi_k_sw: 0.1766587326904275, bias: 0.1404232460718692}
      stance_ankle: {phi_a_st: -0.24987487954530652, dphi_a_st: -0.5664063908799944, bias: 0.3483155404578853}
      swing_ankle: {phi_a_sw: -0.05032481542469169, dphi_a_sw: -0.7073542868462857, bias: 0.4635266794097699}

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
    t_init: 0.5847818763068787
    learning_rates: {upper_body: 0.1288595793011371, inter_leg: 0.32078175234048145, stance_knee: 0.5464299342429263, swing_knee: 0.15729715484067566, stance_ankle: 0.41670664922262063, swing_ankle: 0.07639275407197248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2599751138056943, dphi_b: 1.6543265948324908, bias: 0.525581367819213}
      inter_leg: {phi_il: -1.7353338065205581, dphi_il: -0.3749588357128877, bias: 0.7587948950772649}
      stance_knee: {phi_k_st: -1.9981102359523235, dphi_k_st: -2.7793594507596526, bias: 2.048046183666185}
      swing_knee: {phi_k_sw: 0.007903317706417841, dphi_k_sw: -0.0579511512658438, bias: 0.021528080045238176}
      stance_ankle: {phi_a_st: -3.037969990573418, dphi_a_st: 0.03301253521551156, bias: -0.4673781468942194}
      swing_ankle: {phi_a_sw: -0.6091630711466507, dphi_a_sw: -0.24157469827786834, bias: -0.010219978312487023}
    init:
      upper_body: {phi_b: -0.8774294543111912, dphi_b: -0.3349796017321767, bias: 0.06755705612542104}
      inter_leg: {phi_il: -0.39167011710754146, dphi_il: 0.03971347487717236, bias: 0.026101042722286305}
      stance_knee: {phi_k_st: 0.42975453791849916, dphi_k_st: 0.7079066215691333, bias: -0.04734213534455492}
      swing_knee: {phi_k_sw: 0.37588105268859356, dphi_k_sw: 0.1766587326904275, bias: 0.1404232460718692}
      stance_ankle: {phi_a_st: -0.24987487954530652, dphi_a_st: -0.5664063908799944, bias: 0.3483155404578853}
      swing_ankle: {phi_a_sw: -0.05032481542469169, dphi_a_sw: -0.7073542868462857, bias: 0.4635266794097699}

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
    t_init: 0.5847818763068787
    learning_rates: {upper_body: 0.1288595793011371, inter_leg: 0.32078175234048145, stance_knee: 0.6828011579843908, swing_knee: 0.024723989514450345, stance_ankle: 0.41670664922262063, swing_ankle: 0.05962503688796876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.261724464921008, dphi_b: 1.6543265948324908, bias: 0.5763592806353355}
      inter_leg: {phi_il: -1.6857163867182974, dphi_il: -0.37274529730800254, bias: 0.791950219491811}
      stance_knee: {phi_k_st: -1.921005076651479, dphi_k_st: -2.7793594507596526, bias: 1.916514156009504}
      swing_knee: {phi_k_sw: 0.051749130242174896, dphi_k_sw: -0.061061920003489326, bias: 0.01257113046521036}
      stance_ankle: {phi_a_st: -3.037969990573418, dphi_a_st: 0.052231178175805776, bias: -0.4673781468942194}
      swing_ankle: {phi_a_sw: -0.5915285863766129, dphi_a_sw: -0.24157469827786834, bias: -0.02786263167355983}
    init:
      upper_body: {phi_b: -0.978126589448587, dphi_b: -0.3349796017321767, bias: 0.04139961398825952}
      inter_leg: {phi_il: -0.2956987437115753, dphi_il: 0.04071345583810039, bias: 0.037387868579124864}
      stance_knee: {phi_k_st: 0.7001586103641696, dphi_k_st: 0.7079066215691333, bias: -0.09732488387772173}
      swing_knee: {phi_k_sw: 0.38432288061545705, dphi_k_sw: 0.1601548073945483, bias: 0.11529548626161448}
      stance_ankle: {phi_a_st: -0.24987487954530652, dphi_a_st: -0.49498371003209063, bias: 0.3483155404578853}
      swing_ankle: {phi_a_sw: -0.07159788354832408, dphi_a_sw: -0.7073542868462857, bias: 0.47459679015222933}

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
    t_init: 0.4992518339402866
    learning_rates: {upper_body: 0.21141167897489116, inter_leg: 0.10703185769068954, stance_knee: 0.3691144451785292, swing_knee: 0.20026251181420066, stance_ankle: 0.5623170339082401, swing_ankle: 0.03731180055866912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2852401265379751, dphi_b: 1.6672249642474184, bias: 0.5528999689313684}
      inter_leg: {phi_il: -1.7710632669998365, dphi_il: -0.3747537716673248, bias: 0.7990146931140204}
      stance_knee: {phi_k_st: -1.93350487223406, dphi_k_st: -2.618280846860595, bias: 1.9856698278737237}
      swing_knee: {phi_k_sw: 0.02161373844043459, dphi_k_sw: -0.020063983591015924, bias: 0.0013660399832037418}
      stance_ankle: {phi_a_st: -2.6713810322756153, dphi_a_st: 0.030402069671942956, bias: -0.503759023554313}
      swing_ankle: {phi_a_sw: -0.575375793477539, dphi_a_sw: -0.2325710427101024, bias: -0.005415364767353924}
    init:
      upper_body: {phi_b: -0.9139872280192666, dphi_b: -0.3239292402705602, bias: 0.04676090844755976}
      inter_leg: {phi_il: -0.32962648460868715, dphi_il: 0.045894921983767045, bias: 0.026670425946282914}
      stance_knee: {phi_k_st: 0.6693536131050619, dphi_k_st: 0.8254946360690514, bias: -0.01389127379584747}
      swing_knee: {phi_k_sw: 0.38789984170895747, dphi_k_sw: 0.2269367333314913, bias: 0.13911453103212107}
      stance_ankle: {phi_a_st: -0.24788625523775432, dphi_a_st: -0.5951882128407028, bias: 0.37444947492380437}
      swing_ankle: {phi_a_sw: -0.04384645360745098, dphi_a_sw: -0.7072657805322977, bias: 0.4813734138187265}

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
    t_init: 0.6020866816298507
    learning_rates: {upper_body: 0.19386855112017132, inter_leg: 0.10068779356503799, stance_knee: 0.503210306534242, swing_knee: 0.08016683012846232, stance_ankle: 0.6041241507069732, swing_ankle: 0.16833839679223472}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2809445497197907, dphi_b: 1.6373314308371274, bias: 0.5428158587486642}
      inter_leg: {phi_il: -1.7416334625207344, dphi_il: -0.3840008369182097, bias: 0.7954894456314721}
      stance_knee: {phi_k_st: -1.9000054319824022, dphi_k_st: -2.6448522930856524, bias: 1.9767368590553593}
      swing_knee: {phi_k_sw: 0.031890800959977275, dphi_k_sw: -0.058813305294506825, bias: 0.011413047690557567}
      stance_ankle: {phi_a_st: -2.7646409845707853, dphi_a_st: 0.07657806130957034, bias: -0.4567559057094508}
      swing_ankle: {phi_a_sw: -0.5988511681560839, dphi_a_sw: -0.2557873352224238, bias: -0.017311758163013845}
    init:
      upper_body: {phi_b: -0.9160343002634662, dphi_b: -0.3284728378221965, bias: 0.06350300474251931}
      inter_leg: {phi_il: -0.33674610182091946, dphi_il: 0.04595219238667097, bias: 0.027493010947534858}
      stance_knee: {phi_k_st: 0.6939167484643605, dphi_k_st: 0.848328822376703, bias: 0.021949778787309658}
      swing_knee: {phi_k_sw: 0.39937631884465685, dphi_k_sw: 0.15877285632989033, bias: 0.13276150865224967}
      stance_ankle: {phi_a_st: -0.22776404416285814, dphi_a_st: -0.5667775119249158, bias: 0.2578280894525675}
      swing_ankle: {phi_a_sw: -0.02060911779730753, dphi_a_sw: -0.6916419761006057, bias: 0.4846338055534016}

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
    t_init: 0.5705708144300002
    learning_rates: {upper_body: 0.16528914126877614, inter_leg: 0.3306324453059694, stance_knee: 0.38333335352983905, swing_knee: 0.15567137208863113, stance_ankle: 0.42194664739929005, swing_ankle: 0.029058163535775207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2930736661611855, dphi_b: 1.623302105078077, bias: 0.5469875692561487}
      inter_leg: {phi_il: -1.7507780194605849, dphi_il: -0.34966307682290293, bias: 0.7918340546658407}
      stance_knee: {phi_k_st: -1.9521907311748157, dphi_k_st: -2.6279220228027373, bias: 1.9486082270966651}
      swing_knee: {phi_k_sw: 0.026137633545191438, dphi_k_sw: -0.07676461187983202, bias: 0.03707525603891829}
      stance_ankle: {phi_a_st: -2.6593576321642503, dphi_a_st: 0.011323668521117103, bias: -0.5210892020092127}
      swing_ankle: {phi_a_sw: -0.5368599525321238, dphi_a_sw: -0.24295510343709378, bias: -0.01683181220456483}
    init:
      upper_body: {phi_b: -0.9819998740313527, dphi_b: -0.3478159174837334, bias: 0.0007168638224776692}
      inter_leg: {phi_il: -0.42087387103738083, dphi_il: 0.06414963739936234, bias: 0.026875576459042025}
      stance_knee: {phi_k_st: 0.6656237857459739, dphi_k_st: 0.9217241266488367, bias: 0.01455456186697976}
      swing_knee: {phi_k_sw: 0.3859231545319139, dphi_k_sw: 0.16456210334829818, bias: 0.12843488174577028}
      stance_ankle: {phi_a_st: -0.24226033086674287, dphi_a_st: -0.544717269114307, bias: 0.32058898458009705}
      swing_ankle: {phi_a_sw: -0.03471845937868677, dphi_a_sw: -0.7026346464099968, bias: 0.47699030832992023}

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
    t_init: 0.5055023399954138
    learning_rates: {upper_body: 0.09693235788846469, inter_leg: 0.5712388348186039, stance_knee: 0.6178773470133373, swing_knee: 0.1936744786212253, stance_ankle: 0.5268141529093556, swing_ankle: 0.0577684946540777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.301941639616755, dphi_b: 1.6316380236675991, bias: 0.493206030654456}
      inter_leg: {phi_il: -1.7964889624549647, dphi_il: -0.38404881672301455, bias: 0.8090214418749652}
      stance_knee: {phi_k_st: -1.972744242416332, dphi_k_st: -2.6617917793268746, bias: 2.0024806221775773}
      swing_knee: {phi_k_sw: 0.032096837757215, dphi_k_sw: -0.06363648578613204, bias: 0.0072725702232305425}
      stance_ankle: {phi_a_st: -2.6573864567750167, dphi_a_st: -0.02747719475356096, bias: -0.39763629274917106}
      swing_ankle: {phi_a_sw: -0.5396695257580124, dphi_a_sw: -0.23512686335205288, bias: -0.02707093687098469}
    init:
      upper_body: {phi_b: -0.9845445311079845, dphi_b: -0.35517352462247015, bias: 0.055170963584069976}
      inter_leg: {phi_il: -0.3785479418057543, dphi_il: 0.05236344481320236, bias: -0.005089713366256479}
      stance_knee: {phi_k_st: 0.6799345887531507, dphi_k_st: 0.775206807678765, bias: 0.09334000811877391}
      swing_knee: {phi_k_sw: 0.36767795946768306, dphi_k_sw: 0.2489154796774833, bias: 0.09506095208100337}
      stance_ankle: {phi_a_st: -0.2078773301187416, dphi_a_st: -0.5690454235000022, bias: 0.2880990521699396}
      swing_ankle: {phi_a_sw: -0.03527297143922997, dphi_a_sw: -0.6834257518875716, bias: 0.4862048525381613}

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
    t_init: 0.4031680368656949
    learning_rates: {upper_body: 0.14566575842112736, inter_leg: 0.4977622462752393, stance_knee: 0.3478554800389113, swing_knee: 0.2717974779381988, stance_ankle: 0.4970162539739269, swing_ankle: 0.08310418271074758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3123255435185868, dphi_b: 1.6330967124133182, bias: 0.5463029909104858}
      inter_leg: {phi_il: -1.7317401658633167, dphi_il: -0.35323971811290333, bias: 0.784145687564463}
      stance_knee: {phi_k_st: -1.9814275811919781, dphi_k_st: -2.664272380480342, bias: 2.0178913966828262}
      swing_knee: {phi_k_sw: 0.06206807706116483, dphi_k_sw: -0.011892740680929596, bias: 0.020935474441789833}
      stance_ankle: {phi_a_st: -2.7661636303725388, dphi_a_st: 0.05831089331038259, bias: -0.42545799220351066}
      swing_ankle: {phi_a_sw: -0.5951222829474027, dphi_a_sw: -0.235238715199976, bias: -0.02045299760172813}
    init:
      upper_body: {phi_b: -0.9194149300744116, dphi_b: -0.3455055377587056, bias: 0.057117057054557996}
      inter_leg: {phi_il: -0.24436871196704407, dphi_il: 0.07013701491560252, bias: 0.05802716744164047}
      stance_knee: {phi_k_st: 0.4908780219863194, dphi_k_st: 0.8611731925985363, bias: 0.05974047428404521}
      swing_knee: {phi_k_sw: 0.34998919127851635, dphi_k_sw: 0.22663410231573589, bias: 0.11564964002038015}
      stance_ankle: {phi_a_st: -0.27557645811802256, dphi_a_st: -0.5340157915112425, bias: 0.2780126933232382}
      swing_ankle: {phi_a_sw: -0.00981352410380821, dphi_a_sw: -0.7127351604615503, bias: 0.48919230664593105}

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
    t_init: 0.599312382500461
    learning_rates: {upper_body: 0.11595221544761301, inter_leg: 0.14641693775660067, stance_knee: 1.0132542364173263, swing_knee: 0.06510795520719559, stance_ankle: 0.31674475148201914, swing_ankle: 0.12437976511521288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3031671743712694, dphi_b: 1.6413937962639082, bias: 0.539376718801066}
      inter_leg: {phi_il: -1.7202330794250822, dphi_il: -0.3861115169945531, bias: 0.7961312621074758}
      stance_knee: {phi_k_st: -2.0135236202876916, dphi_k_st: -2.772458322098981, bias: 1.995822821814702}
      swing_knee: {phi_k_sw: 0.048636085222225345, dphi_k_sw: -0.016358690704208347, bias: 0.03591127097748795}
      stance_ankle: {phi_a_st: -2.9064064499028217, dphi_a_st: 0.03464807734836943, bias: -0.48522297626647676}
      swing_ankle: {phi_a_sw: -0.5999739088660889, dphi_a_sw: -0.2365782565578185, bias: -0.00102033373078614}
    init:
      upper_body: {phi_b: -0.9126842138857879, dphi_b: -0.3421188342366172, bias: 0.019035142370206024}
      inter_leg: {phi_il: -0.32893170111906966, dphi_il: 0.026356643191760912, bias: 0.023830407427985274}
      stance_knee: {phi_k_st: 0.7326959441057901, dphi_k_st: 0.623823527762259, bias: -0.07124011520776036}
      swing_knee: {phi_k_sw: 0.37727178685313023, dphi_k_sw: 0.15447379335075842, bias: 0.1188298528716052}
      stance_ankle: {phi_a_st: -0.30341325962083204, dphi_a_st: -0.5163547411649139, bias: 0.308987714529961}
      swing_ankle: {phi_a_sw: -0.05389245670225799, dphi_a_sw: -0.7101397788570473, bias: 0.47040603142941706}

