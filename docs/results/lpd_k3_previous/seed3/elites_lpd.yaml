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
    t_init: 0.6929202900674258
    learning_rates: {upper_body: 0.12062147858513811, inter_leg: 0.2300785276357997, stance_knee: 0.03361902212702245, swing_knee: 0.08505925160619676, stance_ankle: 0.26888276355785734, swing_ankle: 0.23580438474662752}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9708757962686723, dphi_b: 0.8423978454793843, bias: 0.4023703130252855}
      inter_leg: {phi_il: -1.5928391634984649, dphi_il: -0.6115941300292724, bias: 0.8046638304561612}
      stance_knee: {phi_k_st: -2.018160471090897, dphi_k_st: -3.376674044159659, bias: 2.094143778189826}
      swing_knee: {phi_k_sw: -0.0377126812453139, dphi_k_sw: -0.23661353116427206, bias: 0.12094882328065776}
      stance_ankle: {phi_a_st: -2.5120159570440386, dphi_a_st: -0.025257175185293287, bias: -0.4371058612755193}
      swing_ankle: {phi_a_sw: -0.275800906778353, dphi_a_sw: -0.13478951560019772, bias: 0.05181050163731501}
    init:
      upper_body: {phi_b: -0.7914536561145199, dphi_b: 0.24736215079241455, bias: 0.2993449671338981}
      inter_leg: {phi_il: 0.036586988905961335, dphi_il: -0.015967831504182496, bias: -0.07166075025508604}
      stance_knee: {phi_k_st: 0.02771693451892441, dphi_k_st: 0.19408036375221766, bias: 0.6159888112802626}
      swing_knee: {phi_k_sw: -0.2014194520390557, dphi_k_sw: 0.4283115977597508, bias: 0.07868038650483372}
      stance_ankle: {phi_a_st: -0.007917526706819436, dphi_a_st: 0.2989359242960098, bias: 0.17935844090362763}
      swing_ankle: {phi_a_sw: -0.026608731648287635, dphi_a_sw: -0.083253386083375, bias: 0.1290078911366231}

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
    t_init: 0.5158048658417289
    learning_rates: {upper_body: 0.0645930418456607, inter_leg: 0.1240598648369283, stance_knee: 0.3136682299338603, swing_knee: 0.07275178389916988, stance_ankle: 0.29865950330586416, swing_ankle: 0.02191718551117697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9873080616253265, dphi_b: 0.9085843167889527, bias: 0.44195297859763577}
      inter_leg: {phi_il: -1.5989749792297125, dphi_il: -0.6158196587520377, bias: 0.804012364832039}
      stance_knee: {phi_k_st: -2.0412257334200685, dphi_k_st: -3.376933292454069, bias: 2.1210631522245973}
      swing_knee: {phi_k_sw: -0.034606407797757366, dphi_k_sw: -0.22347131567724865, bias: 0.11444733837641764}
      stance_ankle: {phi_a_st: -2.5434463250648913, dphi_a_st: -0.07550936845735866, bias: -0.462287449873632}
      swing_ankle: {phi_a_sw: -0.2493394329414152, dphi_a_sw: -0.13353408520999244, bias: 0.07506416636990264}
    init:
      upper_body: {phi_b: -0.8116958395778808, dphi_b: 0.3090171255227805, bias: 0.3674002597117945}
      inter_leg: {phi_il: 0.035308682911108676, dphi_il: -0.025423763132696345, bias: -0.08362388032842322}
      stance_knee: {phi_k_st: -0.003965226764116472, dphi_k_st: 0.214421732686704, bias: 0.5877473580631296}
      swing_knee: {phi_k_sw: -0.21772926906432552, dphi_k_sw: 0.4156142096991008, bias: 0.10605579707953353}
      stance_ankle: {phi_a_st: 0.009673129344245412, dphi_a_st: 0.33122168982149547, bias: 0.13653996785267947}
      swing_ankle: {phi_a_sw: -0.007069414310538658, dphi_a_sw: -0.07410399593711223, bias: 0.05113636462720908}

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
    t_init: 0.5218113274171533
    learning_rates: {upper_body: 0.0810705920135401, inter_leg: 0.35235444811970035, stance_knee: 0.1731482385888535, swing_knee: 0.015390131385276097, stance_ankle: 0.1376698978058587, swing_ankle: 0.04224713743378894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9733891526451038, dphi_b: 0.8775549976410829, bias: 0.3988654363560622}
      inter_leg: {phi_il: -1.6013746502739645, dphi_il: -0.638406901194073, bias: 0.8026716408700603}
      stance_knee: {phi_k_st: -2.02610328983675, dphi_k_st: -3.3944708353596162, bias: 2.1026064753348988}
      swing_knee: {phi_k_sw: -0.03614815249258405, dphi_k_sw: -0.21970566939506778, bias: 0.12704969347121703}
      stance_ankle: {phi_a_st: -2.4902810578368237, dphi_a_st: -0.04757748609232748, bias: -0.4362891250558775}
      swing_ankle: {phi_a_sw: -0.27217074706612693, dphi_a_sw: -0.1397360496975179, bias: 0.07152109845650732}
    init:
      upper_body: {phi_b: -0.7967312923716966, dphi_b: 0.27481367441772586, bias: 0.29809281817006533}
      inter_leg: {phi_il: 0.0680528548649651, dphi_il: -0.008778111465966201, bias: -0.0896759920699439}
      stance_knee: {phi_k_st: 0.014362451403753116, dphi_k_st: 0.20053142707136398, bias: 0.6175054164736866}
      swing_knee: {phi_k_sw: -0.20076088870603692, dphi_k_sw: 0.4161933634847481, bias: 0.0777609626622202}
      stance_ankle: {phi_a_st: -0.001654446250969388, dphi_a_st: 0.32104888404833226, bias: 0.14851715648560446}
      swing_ankle: {phi_a_sw: -0.029662721860503387, dphi_a_sw: -0.08460579546095348, bias: 0.12591210450632584}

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
    t_init: 0.5109143591538585
    learning_rates: {upper_body: 0.06510620843124909, inter_leg: 0.3245863323017688, stance_knee: 0.15002990669003652, swing_knee: 0.05782488591616549, stance_ankle: 0.16432674706148775, swing_ankle: 0.0977334408316751}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9745440026532672, dphi_b: 0.8770514644712305, bias: 0.3978186872831677}
      inter_leg: {phi_il: -1.59194286840486, dphi_il: -0.6359640436390709, bias: 0.7874531433473}
      stance_knee: {phi_k_st: -2.0272683051630644, dphi_k_st: -3.390121586773788, bias: 2.101380759398482}
      swing_knee: {phi_k_sw: -0.03633368921274031, dphi_k_sw: -0.2165021685841036, bias: 0.1265487049081876}
      stance_ankle: {phi_a_st: -2.5051067649986627, dphi_a_st: -0.04958963153997366, bias: -0.4394697490234108}
      swing_ankle: {phi_a_sw: -0.2649544789451689, dphi_a_sw: -0.13913034616632658, bias: 0.06859694227670989}
    init:
      upper_body: {phi_b: -0.7977355351539954, dphi_b: 0.27432162253928816, bias: 0.30231844824139964}
      inter_leg: {phi_il: 0.09513433469890306, dphi_il: 0.015086525908546925, bias: -0.11439694930575336}
      stance_knee: {phi_k_st: 0.026640661455214827, dphi_k_st: 0.2029055888131636, bias: 0.6257347731786524}
      swing_knee: {phi_k_sw: -0.19771468708169598, dphi_k_sw: 0.41667068091469395, bias: 0.07931872916222252}
      stance_ankle: {phi_a_st: -0.008400678105769815, dphi_a_st: 0.325800514300054, bias: 0.1431415834207526}
      swing_ankle: {phi_a_sw: -0.030438672067953608, dphi_a_sw: -0.08228048580387527, bias: 0.13682594226902706}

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
    t_init: 0.4332594418939836
    learning_rates: {upper_body: 0.09154732080657157, inter_leg: 0.40218048750941426, stance_knee: 0.03496184902940205, swing_knee: 0.12658574985861226, stance_ankle: 0.11897685002069995, swing_ankle: 0.039887460785232844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9762189253450163, dphi_b: 0.8706637803507007, bias: 0.40282863753587356}
      inter_leg: {phi_il: -1.6215968112573758, dphi_il: -0.6574127836001751, bias: 0.7984031723618603}
      stance_knee: {phi_k_st: -2.021454191454385, dphi_k_st: -3.3978398870600635, bias: 2.099122875749424}
      swing_knee: {phi_k_sw: -0.04306101996271848, dphi_k_sw: -0.2141758172930825, bias: 0.12213608459962358}
      stance_ankle: {phi_a_st: -2.491722527739661, dphi_a_st: -0.03752531073592593, bias: -0.4288875184441083}
      swing_ankle: {phi_a_sw: -0.19681466123769234, dphi_a_sw: -0.13939904837937953, bias: 0.07141715674024428}
    init:
      upper_body: {phi_b: -0.7963637423218473, dphi_b: 0.27526597229691063, bias: 0.304177992187725}
      inter_leg: {phi_il: 0.054979337050772854, dphi_il: 0.0170907152800635, bias: -0.07682313677971622}
      stance_knee: {phi_k_st: 0.021538989985838742, dphi_k_st: 0.22416187709474641, bias: 0.5894493813263019}
      swing_knee: {phi_k_sw: -0.15185452834227284, dphi_k_sw: 0.4462497755614678, bias: 0.08065822189187126}
      stance_ankle: {phi_a_st: 0.013151620658660655, dphi_a_st: 0.315474715922031, bias: 0.1506001208871926}
      swing_ankle: {phi_a_sw: 0.05844691285532907, dphi_a_sw: -0.08589899326961914, bias: 0.1287504257911393}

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
    t_init: 0.5160864831218355
    learning_rates: {upper_body: 0.15690217109342192, inter_leg: 0.10414734449757435, stance_knee: 0.2537780725740584, swing_knee: 0.1831505219165946, stance_ankle: 0.06523806657456564, swing_ankle: 0.21856791099887177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9710264710212726, dphi_b: 0.8441160809710129, bias: 0.4055499153601291}
      inter_leg: {phi_il: -1.5928100247191934, dphi_il: -0.6227458771356045, bias: 0.8149956192693375}
      stance_knee: {phi_k_st: -2.0658036225448964, dphi_k_st: -3.343094808632207, bias: 2.117987701826797}
      swing_knee: {phi_k_sw: -0.05554601259489053, dphi_k_sw: -0.21149518212155213, bias: 0.10541427278824389}
      stance_ankle: {phi_a_st: -2.492395281436247, dphi_a_st: -0.00022887380876035566, bias: -0.43635654125914636}
      swing_ankle: {phi_a_sw: -0.22268047341605138, dphi_a_sw: -0.15851893843996098, bias: 0.0784717307636939}
    init:
      upper_body: {phi_b: -0.6985705836214374, dphi_b: 0.23674054572359626, bias: 0.31075569947232384}
      inter_leg: {phi_il: 0.024868752531409574, dphi_il: 0.02743751890627795, bias: -0.09704866957155237}
      stance_knee: {phi_k_st: 0.019194337172577257, dphi_k_st: 0.16994418094594518, bias: 0.6119409057469058}
      swing_knee: {phi_k_sw: -0.15654725900219899, dphi_k_sw: 0.44426172728872615, bias: 0.09571656320997798}
      stance_ankle: {phi_a_st: 0.02450561144447163, dphi_a_st: 0.2988054199792724, bias: 0.18389735917390823}
      swing_ankle: {phi_a_sw: 0.04209201112888154, dphi_a_sw: -0.12486432938259803, bias: 0.11951772514361227}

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
    t_init: 0.5594098998097778
    learning_rates: {upper_body: 0.13585903707024707, inter_leg: 0.051916635941725194, stance_knee: 0.24811458666089106, swing_knee: 0.16239294430947698, stance_ankle: 0.1352916493028628, swing_ankle: 0.19590410020897894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9689732845914978, dphi_b: 0.8460446493169046, bias: 0.4057536908583056}
      inter_leg: {phi_il: -1.5944867848585607, dphi_il: -0.6229788965009402, bias: 0.815714170977662}
      stance_knee: {phi_k_st: -2.050058533816569, dphi_k_st: -3.359299516353802, bias: 2.1248696444702184}
      swing_knee: {phi_k_sw: -0.053228269360176016, dphi_k_sw: -0.1967281818938087, bias: 0.09141065892051915}
      stance_ankle: {phi_a_st: -2.500035743499469, dphi_a_st: -0.010106818412604721, bias: -0.4328980910818341}
      swing_ankle: {phi_a_sw: -0.22603369636413334, dphi_a_sw: -0.15998469785138772, bias: 0.06977284004091094}
    init:
      upper_body: {phi_b: -0.7074730008660102, dphi_b: 0.23967773568357909, bias: 0.30763163634268864}
      inter_leg: {phi_il: 0.026848852349903328, dphi_il: 0.02969559712337946, bias: -0.09093586981052901}
      stance_knee: {phi_k_st: 0.019601847723555305, dphi_k_st: 0.17740487811094, bias: 0.614471622942668}
      swing_knee: {phi_k_sw: -0.17349650342165387, dphi_k_sw: 0.4426733745673259, bias: 0.10818695704768921}
      stance_ankle: {phi_a_st: 0.02545358754561412, dphi_a_st: 0.2983974863744656, bias: 0.18289264948535552}
      swing_ankle: {phi_a_sw: 0.04850780484589775, dphi_a_sw: -0.12659600026299772, bias: 0.10634023057380318}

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
    t_init: 0.44144206909654743
    learning_rates: {upper_body: 0.0803824080722452, inter_leg: 0.04881914811890225, stance_knee: 0.31151541116945364, swing_knee: 0.19026247424517598, stance_ankle: 0.35606731610394177, swing_ankle: 0.20444813539943602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9666420274901869, dphi_b: 0.8678845082704493, bias: 0.4069738736602509}
      inter_leg: {phi_il: -1.600661836615888, dphi_il: -0.6162229990026794, bias: 0.8086948881598421}
      stance_knee: {phi_k_st: -2.028448873829029, dphi_k_st: -3.4031277464858816, bias: 2.0633084426494035}
      swing_knee: {phi_k_sw: -0.01848948152107814, dphi_k_sw: -0.23626970872203248, bias: 0.09989182681630898}
      stance_ankle: {phi_a_st: -2.3974540968205753, dphi_a_st: -0.07665763614749724, bias: -0.39669358025734974}
      swing_ankle: {phi_a_sw: -0.22897410378267158, dphi_a_sw: -0.10138506262227953, bias: 0.054923823331204026}
    init:
      upper_body: {phi_b: -0.8226640374552018, dphi_b: 0.27551814065960806, bias: 0.30356218891328496}
      inter_leg: {phi_il: 0.0640581488750213, dphi_il: 0.06520058760984776, bias: -0.0793343039649992}
      stance_knee: {phi_k_st: -0.03385318537599524, dphi_k_st: 0.17002039597753923, bias: 0.55597793848691}
      swing_knee: {phi_k_sw: -0.1862533147050734, dphi_k_sw: 0.4523155479569966, bias: 0.11708316460863977}
      stance_ankle: {phi_a_st: 0.0748976320414893, dphi_a_st: 0.36246528179407594, bias: 0.16184297955884414}
      swing_ankle: {phi_a_sw: -0.013204427718617802, dphi_a_sw: -0.04821280749789993, bias: 0.15312412832328123}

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
    t_init: 0.6093644066415539
    learning_rates: {upper_body: 0.20564048711552446, inter_leg: 0.12148518912279252, stance_knee: 0.38924597514988224, swing_knee: 0.021165350361672615, stance_ankle: 0.037517016659179045, swing_ankle: 0.1292388042087278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.003324534052593, dphi_b: 0.819276272972861, bias: 0.4555864407136175}
      inter_leg: {phi_il: -1.5670115643738627, dphi_il: -0.6307654906824889, bias: 0.8082789082287032}
      stance_knee: {phi_k_st: -2.0928810997896607, dphi_k_st: -3.40594342179715, bias: 2.1266687389797077}
      swing_knee: {phi_k_sw: -0.04463658273774658, dphi_k_sw: -0.2249062484838035, bias: 0.12462794341345161}
      stance_ankle: {phi_a_st: -2.492599093916986, dphi_a_st: -0.048401201836027315, bias: -0.4477698828536467}
      swing_ankle: {phi_a_sw: -0.2166994713372457, dphi_a_sw: -0.12944596278008508, bias: 0.059596187892770755}
    init:
      upper_body: {phi_b: -0.7100151677543985, dphi_b: 0.282735193087799, bias: 0.30384743020588123}
      inter_leg: {phi_il: 0.04843673987908133, dphi_il: 0.01684864780415203, bias: -0.0818872496091636}
      stance_knee: {phi_k_st: 0.07171434417428182, dphi_k_st: 0.20098807722668807, bias: 0.5889152428613904}
      swing_knee: {phi_k_sw: -0.1913111433593986, dphi_k_sw: 0.4379739515022103, bias: 0.07678309583698897}
      stance_ankle: {phi_a_st: 0.008907092431064826, dphi_a_st: 0.31862614303947046, bias: 0.15473723662261496}
      swing_ankle: {phi_a_sw: 0.029671982069088512, dphi_a_sw: -0.07954555705547273, bias: 0.13666510346134345}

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
    t_init: 0.513511554400871
    learning_rates: {upper_body: 0.019026499297873256, inter_leg: 0.09938335773508075, stance_knee: 0.27002796167958254, swing_knee: 0.22538320275802687, stance_ankle: 0.27634150740887903, swing_ankle: 0.13578334010811477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9705238212808638, dphi_b: 0.8490326126435659, bias: 0.4061243897947771}
      inter_leg: {phi_il: -1.6047632665367684, dphi_il: -0.6199921263136736, bias: 0.798157984015805}
      stance_knee: {phi_k_st: -2.066795794506378, dphi_k_st: -3.4295009673625647, bias: 2.115541023415887}
      swing_knee: {phi_k_sw: -0.03287604447481563, dphi_k_sw: -0.19139204137504845, bias: 0.13405250865599533}
      stance_ankle: {phi_a_st: -2.4941879709176433, dphi_a_st: -0.08014592652110272, bias: -0.4632222748210693}
      swing_ankle: {phi_a_sw: -0.26216796913575624, dphi_a_sw: -0.12618063658508843, bias: 0.07345764213390321}
    init:
      upper_body: {phi_b: -0.7983746684212583, dphi_b: 0.24550965025267518, bias: 0.28498833489985925}
      inter_leg: {phi_il: 0.05300483144110794, dphi_il: -0.030026546197090234, bias: -0.06412105078643215}
      stance_knee: {phi_k_st: 0.02339866307011411, dphi_k_st: 0.16021660206521104, bias: 0.5733572110788783}
      swing_knee: {phi_k_sw: -0.1513790745848914, dphi_k_sw: 0.4662006307253608, bias: 0.09859680387912674}
      stance_ankle: {phi_a_st: 0.037895430991688406, dphi_a_st: 0.24437382763599086, bias: 0.20387809382975294}
      swing_ankle: {phi_a_sw: 0.04147097384821737, dphi_a_sw: -0.10192049159626293, bias: 0.13520103149760454}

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
    t_init: 0.38001157442670347
    learning_rates: {upper_body: 0.1446574833345572, inter_leg: 0.07493483210383917, stance_knee: 0.38772795002026683, swing_knee: 0.10859216153870617, stance_ankle: 0.16274680207928666, swing_ankle: 0.07846335660143514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9693491965449895, dphi_b: 0.8829058819152718, bias: 0.4063174940117515}
      inter_leg: {phi_il: -1.6081969208563383, dphi_il: -0.6302292798366264, bias: 0.8245947089005892}
      stance_knee: {phi_k_st: -2.0680356552070975, dphi_k_st: -3.3842287494684955, bias: 2.1013839745790728}
      swing_knee: {phi_k_sw: -0.0453193460520547, dphi_k_sw: -0.23488149877312206, bias: 0.1122346318975592}
      stance_ankle: {phi_a_st: -2.470764204640768, dphi_a_st: -0.0479125854561654, bias: -0.47582658249325244}
      swing_ankle: {phi_a_sw: -0.26876051723141886, dphi_a_sw: -0.14891478994318805, bias: 0.04616344048170253}
    init:
      upper_body: {phi_b: -0.7779721754461328, dphi_b: 0.27886860787784895, bias: 0.3257200299405392}
      inter_leg: {phi_il: 0.05161874004002288, dphi_il: 0.008120779098894934, bias: -0.09635482587676207}
      stance_knee: {phi_k_st: -0.020086332604768865, dphi_k_st: 0.1712659960252777, bias: 0.5365365149768838}
      swing_knee: {phi_k_sw: -0.12765790797591797, dphi_k_sw: 0.4417463993734549, bias: 0.10512355912426155}
      stance_ankle: {phi_a_st: 0.00199079688560331, dphi_a_st: 0.22892846931181401, bias: 0.15483252625312585}
      swing_ankle: {phi_a_sw: -0.034520115423444825, dphi_a_sw: -0.1262619412765891, bias: 0.08448557804143585}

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
    t_init: 0.5494065955416569
    learning_rates: {upper_body: 0.17917163153645177, inter_leg: 0.34148779608212587, stance_knee: 0.008411314752179017, swing_knee: 0.042122692759842865, stance_ankle: 0.2491013752206557, swing_ankle: 0.12195234483216072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9730292163879665, dphi_b: 0.888711306820259, bias: 0.4034471526580574}
      inter_leg: {phi_il: -1.5553708644984456, dphi_il: -0.6487657880304997, bias: 0.7870779087405589}
      stance_knee: {phi_k_st: -2.051712318762095, dphi_k_st: -3.420998093499571, bias: 2.0996875194147173}
      swing_knee: {phi_k_sw: -0.036704193114726065, dphi_k_sw: -0.2208917722681852, bias: 0.1214970406812705}
      stance_ankle: {phi_a_st: -2.4852832830632714, dphi_a_st: -0.08016469712291902, bias: -0.36352664091140247}
      swing_ankle: {phi_a_sw: -0.28178077818703456, dphi_a_sw: -0.10386996614933831, bias: 0.049992192715813656}
    init:
      upper_body: {phi_b: -0.8216141177487103, dphi_b: 0.29492500457141513, bias: 0.29179840437492865}
      inter_leg: {phi_il: 0.02133991405328248, dphi_il: -0.012148965172626772, bias: -0.09744267305102951}
      stance_knee: {phi_k_st: -0.0060638536578396, dphi_k_st: 0.13039171668302718, bias: 0.6654267582155677}
      swing_knee: {phi_k_sw: -0.19806746638335293, dphi_k_sw: 0.43479134461939334, bias: 0.07519710246885583}
      stance_ankle: {phi_a_st: 0.02817746642505414, dphi_a_st: 0.23489935118067642, bias: 0.2015395415966451}
      swing_ankle: {phi_a_sw: -0.015237567646399088, dphi_a_sw: -0.0943532743331846, bias: 0.08468979597293012}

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
    t_init: 0.41972449963145564
    learning_rates: {upper_body: 0.15984881629937847, inter_leg: 0.07032919762508652, stance_knee: 0.46793053860698813, swing_knee: 0.15127537586092885, stance_ankle: 0.008629205706559978, swing_ankle: 0.18561539452600515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9893783104173979, dphi_b: 0.8336362535485115, bias: 0.4197114469060071}
      inter_leg: {phi_il: -1.5716502418693845, dphi_il: -0.6160958193524126, bias: 0.7968258523820533}
      stance_knee: {phi_k_st: -2.0245469826558335, dphi_k_st: -3.460798450025077, bias: 2.095241589220817}
      swing_knee: {phi_k_sw: -0.04232728477110791, dphi_k_sw: -0.2531565980612894, bias: 0.11752143247289576}
      stance_ankle: {phi_a_st: -2.5135047715589356, dphi_a_st: -0.03760669033892448, bias: -0.41906296642992963}
      swing_ankle: {phi_a_sw: -0.23753937530095318, dphi_a_sw: -0.07545909535044736, bias: 0.030488702341419392}
    init:
      upper_body: {phi_b: -0.7634804212223661, dphi_b: 0.23511521599161947, bias: 0.30575828039918296}
      inter_leg: {phi_il: 0.004112955487543477, dphi_il: 0.0016701654803067782, bias: -0.1276297474487797}
      stance_knee: {phi_k_st: -0.08559036909274571, dphi_k_st: 0.14345170904195548, bias: 0.554667276518297}
      swing_knee: {phi_k_sw: -0.13865037990382467, dphi_k_sw: 0.42876898943573405, bias: 0.09210861763799913}
      stance_ankle: {phi_a_st: 0.057070937881890785, dphi_a_st: 0.1646610824008659, bias: 0.19141434088312181}
      swing_ankle: {phi_a_sw: 0.042243818638212215, dphi_a_sw: -0.1469819559678179, bias: 0.06364049811500405}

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
    t_init: 0.4386746754659833
    learning_rates: {upper_body: 0.04993264010145471, inter_leg: 0.03417015008116228, stance_knee: 0.013207189970322952, swing_knee: 0.08759986537875204, stance_ankle: 0.045876253078799445, swing_ankle: 0.023863159763458354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9836607740015676, dphi_b: 0.8923494439924996, bias: 0.4126710297207194}
      inter_leg: {phi_il: -1.5748971311016202, dphi_il: -0.6096619551071808, bias: 0.7945525917623603}
      stance_knee: {phi_k_st: -2.0597635266627914, dphi_k_st: -3.4214416321684964, bias: 2.0861050543814437}
      swing_knee: {phi_k_sw: -0.04235918827678874, dphi_k_sw: -0.20637006557625107, bias: 0.12903740008837009}
      stance_ankle: {phi_a_st: -2.515067858561431, dphi_a_st: -0.03284520800101965, bias: -0.4623988218224844}
      swing_ankle: {phi_a_sw: -0.22275294113108113, dphi_a_sw: -0.11773936843855295, bias: 0.04897098135241246}
    init:
      upper_body: {phi_b: -0.8261830040097121, dphi_b: 0.2875231742891502, bias: 0.30532833110839414}
      inter_leg: {phi_il: 0.007928437951985466, dphi_il: 0.0032780841135415044, bias: -0.06627893787694086}
      stance_knee: {phi_k_st: -0.06033158655741909, dphi_k_st: 0.13075069117160523, bias: 0.5492374305281967}
      swing_knee: {phi_k_sw: -0.18501325777233302, dphi_k_sw: 0.4527669191057241, bias: 0.08031594213178532}
      stance_ankle: {phi_a_st: 0.040173569402612075, dphi_a_st: 0.16996407072363384, bias: 0.12957274574495548}
      swing_ankle: {phi_a_sw: 0.017706614357141638, dphi_a_sw: -0.08798793793690035, bias: 0.06932262515532321}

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
    t_init: 0.5136198373097798
    learning_rates: {upper_body: 0.11621176738677597, inter_leg: 0.06942515899824407, stance_knee: 0.36929072484575604, swing_knee: 0.03459272066111495, stance_ankle: 0.21836431178418142, swing_ankle: 0.024522156540953924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9486369371247807, dphi_b: 0.838165656238693, bias: 0.3918772036889949}
      inter_leg: {phi_il: -1.6070170565523754, dphi_il: -0.6268588514845553, bias: 0.7988868019478907}
      stance_knee: {phi_k_st: -2.0351020863769724, dphi_k_st: -3.507847564973979, bias: 2.082213709723241}
      swing_knee: {phi_k_sw: -0.046039159747536536, dphi_k_sw: -0.24248059385258078, bias: 0.12691400583700324}
      stance_ankle: {phi_a_st: -2.514995722415628, dphi_a_st: -0.04026878636538824, bias: -0.43880306807766833}
      swing_ankle: {phi_a_sw: -0.2333844245140718, dphi_a_sw: -0.08690993540362685, bias: 0.052437781358170454}
    init:
      upper_body: {phi_b: -0.8483106431566637, dphi_b: 0.24534961299231767, bias: 0.3287608066380295}
      inter_leg: {phi_il: 0.0572844921102496, dphi_il: 0.024125978925768874, bias: -0.10286336958368346}
      stance_knee: {phi_k_st: -0.046513007903634294, dphi_k_st: 0.21166988039259574, bias: 0.5966577066957305}
      swing_knee: {phi_k_sw: -0.18692562000871396, dphi_k_sw: 0.42597677225042585, bias: 0.08508532439658009}
      stance_ankle: {phi_a_st: 0.07201400195134394, dphi_a_st: 0.17215021451326407, bias: 0.1274942727714347}
      swing_ankle: {phi_a_sw: 0.04425001852751001, dphi_a_sw: -0.13033936010820915, bias: 0.10657960347313937}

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
    t_init: 0.5252672202085417
    learning_rates: {upper_body: 0.06373244815702953, inter_leg: 0.051629180885594414, stance_knee: 0.19846318331720397, swing_knee: 0.16841370655984006, stance_ankle: 0.25044524845684096, swing_ankle: 0.2680280228275674}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9747413626669995, dphi_b: 0.8974567391101835, bias: 0.40452925358248715}
      inter_leg: {phi_il: -1.596341689286324, dphi_il: -0.6557713842238608, bias: 0.8126612425007957}
      stance_knee: {phi_k_st: -2.05304047621129, dphi_k_st: -3.4397140131446435, bias: 2.07212075536265}
      swing_knee: {phi_k_sw: -0.04895078422797627, dphi_k_sw: -0.20126384935886743, bias: 0.1224984036120077}
      stance_ankle: {phi_a_st: -2.4935982909351155, dphi_a_st: -0.018492349248904767, bias: -0.43487254626437166}
      swing_ankle: {phi_a_sw: -0.21728033179977907, dphi_a_sw: -0.09165402118307336, bias: 0.05192264052733475}
    init:
      upper_body: {phi_b: -0.7405158022749257, dphi_b: 0.26344914162942634, bias: 0.3054750175371678}
      inter_leg: {phi_il: 0.040871964103167305, dphi_il: 0.004156654807382696, bias: -0.06046427164445876}
      stance_knee: {phi_k_st: 0.00836017288728007, dphi_k_st: 0.10277354857137044, bias: 0.5703850885702169}
      swing_knee: {phi_k_sw: -0.14440278198228332, dphi_k_sw: 0.44220669678696095, bias: 0.08524829051766153}
      stance_ankle: {phi_a_st: 0.003742613740993405, dphi_a_st: 0.12581879715588054, bias: 0.1469727493508004}
      swing_ankle: {phi_a_sw: 0.019041227147892865, dphi_a_sw: -0.12278111724680096, bias: 0.14870840040193076}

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
    t_init: 0.4409330464586765
    learning_rates: {upper_body: 0.12279479896813261, inter_leg: 0.045411424406395645, stance_knee: 0.2427534465493742, swing_knee: 0.21878552613774013, stance_ankle: 0.06795803953784983, swing_ankle: 0.23505771639387074}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.994742183747734, dphi_b: 0.9287325706581909, bias: 0.41240701026965715}
      inter_leg: {phi_il: -1.576393013212897, dphi_il: -0.6551994577080729, bias: 0.7967327589531127}
      stance_knee: {phi_k_st: -2.060042946501621, dphi_k_st: -3.3991396442304995, bias: 2.1423075175805235}
      swing_knee: {phi_k_sw: -0.03355274959450139, dphi_k_sw: -0.2111908041167081, bias: 0.11781467061666456}
      stance_ankle: {phi_a_st: -2.525988836295944, dphi_a_st: -0.05066690856452269, bias: -0.4662311944285014}
      swing_ankle: {phi_a_sw: -0.24604358370573884, dphi_a_sw: -0.11857652625887384, bias: 0.0495146523218233}
    init:
      upper_body: {phi_b: -0.8039735016347321, dphi_b: 0.29241795630501327, bias: 0.2663282527566851}
      inter_leg: {phi_il: 0.008752174757505258, dphi_il: -0.005643858944988442, bias: -0.06645236413560862}
      stance_knee: {phi_k_st: -0.060652872446481716, dphi_k_st: 0.10214751399933555, bias: 0.640177670298197}
      swing_knee: {phi_k_sw: -0.22112018216166338, dphi_k_sw: 0.437134938029497, bias: 0.09733286522512634}
      stance_ankle: {phi_a_st: 0.03473613002155716, dphi_a_st: 0.14619370257212388, bias: 0.11523642553783468}
      swing_ankle: {phi_a_sw: 0.019285424342795003, dphi_a_sw: -0.11571737959247633, bias: 0.0829862421346797}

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
    t_init: 0.4675446753421233
    learning_rates: {upper_body: 0.17183650606059686, inter_leg: 0.11150691873642825, stance_knee: 0.2430802867672841, swing_knee: 0.07895912497823047, stance_ankle: 0.07780167196194675, swing_ankle: 0.24446590925282455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9902075937373002, dphi_b: 0.8137869000453465, bias: 0.4073003424329032}
      inter_leg: {phi_il: -1.6048238579216827, dphi_il: -0.6500821855973958, bias: 0.8157790869596048}
      stance_knee: {phi_k_st: -2.0269081688009596, dphi_k_st: -3.380194511948799, bias: 2.038704612110967}
      swing_knee: {phi_k_sw: -0.06644845985124015, dphi_k_sw: -0.22639932111904726, bias: 0.13490586627315887}
      stance_ankle: {phi_a_st: -2.5128688932600114, dphi_a_st: -0.06020196520543439, bias: -0.42308789377710937}
      swing_ankle: {phi_a_sw: -0.2518802930312736, dphi_a_sw: -0.1647737201131082, bias: 0.0680596772338082}
    init:
      upper_body: {phi_b: -0.7695942141822595, dphi_b: 0.2457016387409851, bias: 0.3009049661026003}
      inter_leg: {phi_il: 0.033387135465862444, dphi_il: -0.023545273878826316, bias: -0.1094978840011853}
      stance_knee: {phi_k_st: -0.03903905942660854, dphi_k_st: 0.16380165761425003, bias: 0.6609657174820417}
      swing_knee: {phi_k_sw: -0.15113837069134334, dphi_k_sw: 0.42118618046427697, bias: 0.11280595966671854}
      stance_ankle: {phi_a_st: 0.07082819091874626, dphi_a_st: 0.18389797827135881, bias: 0.19336167791585943}
      swing_ankle: {phi_a_sw: -0.002330701161395665, dphi_a_sw: -0.09773277311441908, bias: 0.10791879147268113}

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
    t_init: 0.5704214085929558
    learning_rates: {upper_body: 0.06476144594147688, inter_leg: 0.07488972625651709, stance_knee: 0.23341137933168657, swing_knee: 0.049426651897861315, stance_ankle: 0.05542680468872077, swing_ankle: 0.12987289210665226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9937268934998066, dphi_b: 0.8261379712294785, bias: 0.4223689317263926}
      inter_leg: {phi_il: -1.5978843505963367, dphi_il: -0.6053571069154436, bias: 0.7899570596586258}
      stance_knee: {phi_k_st: -2.10775947411624, dphi_k_st: -3.4453395253506547, bias: 2.1221819906382726}
      swing_knee: {phi_k_sw: -0.07002768881706463, dphi_k_sw: -0.2043065640436971, bias: 0.13919227284692764}
      stance_ankle: {phi_a_st: -2.511728613464958, dphi_a_st: -0.012441868049575281, bias: -0.4174186637226951}
      swing_ankle: {phi_a_sw: -0.2520349464233127, dphi_a_sw: -0.09061937743641671, bias: 0.04570585635192581}
    init:
      upper_body: {phi_b: -0.8049445061381179, dphi_b: 0.24532037380003377, bias: 0.2546308726917047}
      inter_leg: {phi_il: -0.037540477232106, dphi_il: 0.005999533194027017, bias: -0.09971858116014723}
      stance_knee: {phi_k_st: 0.04116383465066137, dphi_k_st: 0.1355508614000134, bias: 0.500805314095727}
      swing_knee: {phi_k_sw: -0.16861817040108598, dphi_k_sw: 0.437882395408407, bias: 0.08408285898059062}
      stance_ankle: {phi_a_st: 0.03985152246727256, dphi_a_st: 0.14898560389452106, bias: 0.18337280297177283}
      swing_ankle: {phi_a_sw: 0.02389555463564438, dphi_a_sw: -0.12831707707291012, bias: 0.0779360138500617}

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
    t_init: 0.5153047777625331
    learning_rates: {upper_body: 0.059252112752801116, inter_leg: 0.0504397275953397, stance_knee: 0.19402236919136623, swing_knee: 0.07845814873876482, stance_ankle: 0.0840058983208106, swing_ankle: 0.1758336120990892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.988669330251446, dphi_b: 0.8271945206438722, bias: 0.4210305700631172}
      inter_leg: {phi_il: -1.6020902967779336, dphi_il: -0.6105840272047779, bias: 0.7904737425132189}
      stance_knee: {phi_k_st: -2.1064295834319235, dphi_k_st: -3.445279106481601, bias: 2.126758285135848}
      swing_knee: {phi_k_sw: -0.0684398955177549, dphi_k_sw: -0.20944452167816202, bias: 0.13821251458763184}
      stance_ankle: {phi_a_st: -2.5126665463469626, dphi_a_st: -0.013950668274855098, bias: -0.4114027665719337}
      swing_ankle: {phi_a_sw: -0.2598521564454093, dphi_a_sw: -0.085301212985731, bias: 0.046301183012691906}
    init:
      upper_body: {phi_b: -0.8050537568068031, dphi_b: 0.238234454515814, bias: 0.2552411658717584}
      inter_leg: {phi_il: -0.03707881279620224, dphi_il: 0.004316194953810012, bias: -0.1041663364964915}
      stance_knee: {phi_k_st: 0.05203011366304879, dphi_k_st: 0.13101261539084783, bias: 0.5024007760138897}
      swing_knee: {phi_k_sw: -0.16668120207378337, dphi_k_sw: 0.43898200490138256, bias: 0.08288837035753635}
      stance_ankle: {phi_a_st: 0.03550365445348058, dphi_a_st: 0.15971479032887445, bias: 0.17423537129927694}
      swing_ankle: {phi_a_sw: 0.0348150653875845, dphi_a_sw: -0.12070504687643117, bias: 0.07754062016938473}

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
    t_init: 0.636794948045203
    learning_rates: {upper_body: 0.20866583233780908, inter_leg: 0.008560084772881324, stance_knee: 0.2851518832789267, swing_knee: 0.19088986261137603, stance_ankle: 0.07574888802202541, swing_ankle: 0.07680612503509673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.992946307476308, dphi_b: 0.8153754568637516, bias: 0.409798429885887}
      inter_leg: {phi_il: -1.5941170915722573, dphi_il: -0.6053967025277447, bias: 0.7953605712024345}
      stance_knee: {phi_k_st: -2.102107431837005, dphi_k_st: -3.4466744348631533, bias: 2.1112131811541506}
      swing_knee: {phi_k_sw: -0.03384207592872787, dphi_k_sw: -0.19762682460002132, bias: 0.13217077597080626}
      stance_ankle: {phi_a_st: -2.5193513285931677, dphi_a_st: -0.04838658072692302, bias: -0.47774321838213063}
      swing_ankle: {phi_a_sw: -0.24258017472651028, dphi_a_sw: -0.13635010751446808, bias: 0.05248361099310881}
    init:
      upper_body: {phi_b: -0.8220614042788709, dphi_b: 0.26746852018901746, bias: 0.24627114549877024}
      inter_leg: {phi_il: 0.04304377360253082, dphi_il: 0.006127017969667055, bias: -0.12076762498801606}
      stance_knee: {phi_k_st: -0.06983842605153137, dphi_k_st: 0.10941408452963503, bias: 0.540359228280936}
      swing_knee: {phi_k_sw: -0.1653524944997623, dphi_k_sw: 0.45997414274172566, bias: 0.08151499459770858}
      stance_ankle: {phi_a_st: 0.002580799394843844, dphi_a_st: 0.3365567320685305, bias: 0.14310118877432268}
      swing_ankle: {phi_a_sw: 0.03003262430008812, dphi_a_sw: -0.08769145338939341, bias: 0.08353691544311011}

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
    t_init: 0.5573476375986504
    learning_rates: {upper_body: 0.10579957407523992, inter_leg: 0.13302230219690936, stance_knee: 0.5356922110289677, swing_knee: 0.09518072729037097, stance_ankle: 0.3086894126724933, swing_ankle: 0.1926743483767611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9948451475243368, dphi_b: 0.8153639528694909, bias: 0.4187827202556856}
      inter_leg: {phi_il: -1.5844994982821634, dphi_il: -0.6056476455064287, bias: 0.7894089636545397}
      stance_knee: {phi_k_st: -2.1075816258755005, dphi_k_st: -3.4491468363340676, bias: 2.0998994785167837}
      swing_knee: {phi_k_sw: -0.047290400367602584, dphi_k_sw: -0.19441068053608207, bias: 0.1453932486639537}
      stance_ankle: {phi_a_st: -2.5316142709530385, dphi_a_st: -0.00905183055285457, bias: -0.41333404437149146}
      swing_ankle: {phi_a_sw: -0.2499976723800508, dphi_a_sw: -0.1132797790501311, bias: 0.03702344654874153}
    init:
      upper_body: {phi_b: -0.7285055059692948, dphi_b: 0.24354931318323025, bias: 0.29880957634587546}
      inter_leg: {phi_il: 0.025357777140610386, dphi_il: 0.0062975969150146, bias: -0.10000085132105571}
      stance_knee: {phi_k_st: 0.03658488531726816, dphi_k_st: 0.11885683980037078, bias: 0.7008490106032291}
      swing_knee: {phi_k_sw: -0.13636281001520786, dphi_k_sw: 0.4092604814577279, bias: 0.09140956776679558}
      stance_ankle: {phi_a_st: 0.0758723627707983, dphi_a_st: 0.15022859167318442, bias: 0.18976474117368472}
      swing_ankle: {phi_a_sw: 0.023826705024342035, dphi_a_sw: -0.11091533642321033, bias: 0.03733912458464591}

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
    t_init: 0.47793168294822036
    learning_rates: {upper_body: 0.2429819683286622, inter_leg: 0.0870805013542788, stance_knee: 0.2319501484872192, swing_knee: 0.16778781355924255, stance_ankle: 0.1146318334873544, swing_ankle: 0.10559808770029218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9853206671541502, dphi_b: 0.8118391364368664, bias: 0.4385370647453332}
      inter_leg: {phi_il: -1.5994302647315437, dphi_il: -0.6411644517304665, bias: 0.8259773374134467}
      stance_knee: {phi_k_st: -2.054583497086177, dphi_k_st: -3.517771185001377, bias: 2.105155752615403}
      swing_knee: {phi_k_sw: -0.044921881011149176, dphi_k_sw: -0.22200643646258358, bias: 0.1302286871800803}
      stance_ankle: {phi_a_st: -2.5091981124708322, dphi_a_st: -0.0263916880838267, bias: -0.40991994135433185}
      swing_ankle: {phi_a_sw: -0.22512586666151713, dphi_a_sw: -0.1042818608115986, bias: 0.058198875043914584}
    init:
      upper_body: {phi_b: -0.8061069504408912, dphi_b: 0.2642315811392296, bias: 0.29155635848575195}
      inter_leg: {phi_il: -0.04724573569743452, dphi_il: 0.048105454519167035, bias: -0.09761332748099259}
      stance_knee: {phi_k_st: 0.09557216826785096, dphi_k_st: 0.23564667825253593, bias: 0.5932737673840769}
      swing_knee: {phi_k_sw: -0.12341525878307123, dphi_k_sw: 0.3830972050637205, bias: 0.06412199631009413}
      stance_ankle: {phi_a_st: 0.017689376958996923, dphi_a_st: 0.17268179435542713, bias: 0.206401788540592}
      swing_ankle: {phi_a_sw: 0.043394471154982725, dphi_a_sw: -0.12004000226898748, bias: 0.07773171148059788}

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
    t_init: 0.41502265104075836
    learning_rates: {upper_body: 0.22769535333088758, inter_leg: 0.08950478209110957, stance_knee: 0.3959868643753947, swing_knee: 0.271057421831034, stance_ankle: 0.03370314172684419, swing_ankle: 0.07867169627805538}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9934323962673215, dphi_b: 0.7947477514132575, bias: 0.41739564317525724}
      inter_leg: {phi_il: -1.5892720472040789, dphi_il: -0.6028718723278873, bias: 0.8211256998535087}
      stance_knee: {phi_k_st: -2.0326432411358444, dphi_k_st: -3.4617829141341177, bias: 2.0911510256814876}
      swing_knee: {phi_k_sw: -0.03243979438611305, dphi_k_sw: -0.1741074609807452, bias: 0.1263297864697484}
      stance_ankle: {phi_a_st: -2.530517102232037, dphi_a_st: -0.03781998984354472, bias: -0.4739104964909425}
      swing_ankle: {phi_a_sw: -0.21521589653409243, dphi_a_sw: -0.11399138413275832, bias: 0.051776885321836344}
    init:
      upper_body: {phi_b: -0.8159332982624076, dphi_b: 0.25419021596185754, bias: 0.2996617022783622}
      inter_leg: {phi_il: 0.03253221546816433, dphi_il: 0.026954657398516206, bias: -0.0843743072791435}
      stance_knee: {phi_k_st: -0.0607589905279043, dphi_k_st: 0.12142945749289033, bias: 0.5541504446913438}
      swing_knee: {phi_k_sw: -0.18762510406284483, dphi_k_sw: 0.4259019901430149, bias: 0.08967633862243174}
      stance_ankle: {phi_a_st: 0.07370294625099476, dphi_a_st: 0.1713984215104029, bias: 0.13981569588675882}
      swing_ankle: {phi_a_sw: 0.03154427923459737, dphi_a_sw: -0.10460302720105077, bias: 0.08278680532388524}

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
    t_init: 0.5282971266597966
    learning_rates: {upper_body: 0.025776830645259666, inter_leg: 0.14487783587283415, stance_knee: 0.2512061929682359, swing_knee: 0.2114366094283066, stance_ankle: 0.42809269088139906, swing_ankle: 0.08314382184030095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9858519144807216, dphi_b: 0.7849680479236297, bias: 0.43743105723803466}
      inter_leg: {phi_il: -1.6053346946821236, dphi_il: -0.6477580068639447, bias: 0.8374003410666258}
      stance_knee: {phi_k_st: -2.050734520185994, dphi_k_st: -3.5217545395780707, bias: 2.0911316639153705}
      swing_knee: {phi_k_sw: -0.030543980284618712, dphi_k_sw: -0.2211492298384858, bias: 0.1366165494577349}
      stance_ankle: {phi_a_st: -2.4946664140316215, dphi_a_st: -0.027485082933570857, bias: -0.4081188075422636}
      swing_ankle: {phi_a_sw: -0.22540923554669193, dphi_a_sw: -0.10954826757623343, bias: 0.0543433653096331}
    init:
      upper_body: {phi_b: -0.805765916700149, dphi_b: 0.2654321595119111, bias: 0.29178633638964396}
      inter_leg: {phi_il: 0.04409152347361716, dphi_il: 0.05401057408365659, bias: -0.04800600895246839}
      stance_knee: {phi_k_st: 0.08374155737925243, dphi_k_st: 0.2280479705492155, bias: 0.5941494103396586}
      swing_knee: {phi_k_sw: -0.21022864403451355, dphi_k_sw: 0.3937129951057718, bias: 0.08621227234386131}
      stance_ankle: {phi_a_st: 0.006362021779988793, dphi_a_st: 0.1861504880366382, bias: 0.20804688845632976}
      swing_ankle: {phi_a_sw: 0.03719698241389416, dphi_a_sw: -0.11543758086896085, bias: 0.144735182822921}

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
    t_init: 0.5617905843963658
    learning_rates: {upper_body: 0.006197431665180619, inter_leg: 0.05310282098797044, stance_knee: 0.23126772411632315, swing_knee: 0.15412620436467855, stance_ankle: 0.0031056968722530318, swing_ankle: 0.013181366618090828}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9753465636127714, dphi_b: 0.8862302588716059, bias: 0.42082711527751987}
      inter_leg: {phi_il: -1.5876680468459863, dphi_il: -0.6122166197133119, bias: 0.8202302216896732}
      stance_knee: {phi_k_st: -2.0467680318429244, dphi_k_st: -3.4850350939438868, bias: 2.086018976950103}
      swing_knee: {phi_k_sw: -0.029635118022619752, dphi_k_sw: -0.1840881730003573, bias: 0.13038213040116112}
      stance_ankle: {phi_a_st: -2.5334519869297414, dphi_a_st: -0.041777757410725855, bias: -0.4065900822822671}
      swing_ankle: {phi_a_sw: -0.20845868810503168, dphi_a_sw: -0.11324519635512476, bias: 0.05009152436946315}
    init:
      upper_body: {phi_b: -0.8088549891764258, dphi_b: 0.28957342130212116, bias: 0.30424182302490854}
      inter_leg: {phi_il: -0.04609092056455455, dphi_il: 0.0033603568777165107, bias: -0.12808978901832732}
      stance_knee: {phi_k_st: 0.00814997733157541, dphi_k_st: 0.17221444804205832, bias: 0.5740447445088483}
      swing_knee: {phi_k_sw: -0.19583265958650461, dphi_k_sw: 0.3855950636182019, bias: 0.0789897309558462}
      stance_ankle: {phi_a_st: 0.07466270254005332, dphi_a_st: 0.17962373993993053, bias: 0.13568898715834618}
      swing_ankle: {phi_a_sw: 0.034714715697219393, dphi_a_sw: -0.09380303965261472, bias: 0.07746102715112733}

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
    t_init: 0.5608093348272005
    learning_rates: {upper_body: 0.05839517040672572, inter_leg: 0.0023434138195851037, stance_knee: 0.2025052017530768, swing_knee: 0.18602080299106208, stance_ankle: 0.008407264061872246, swing_ankle: 0.03406159041712877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9718241491820662, dphi_b: 0.8878065218389392, bias: 0.4187737290462733}
      inter_leg: {phi_il: -1.587344591005481, dphi_il: -0.6121190371993903, bias: 0.8202424245481447}
      stance_knee: {phi_k_st: -2.0399412279141687, dphi_k_st: -3.4903974390972796, bias: 2.083949119152189}
      swing_knee: {phi_k_sw: -0.03711572336457271, dphi_k_sw: -0.1812794213274184, bias: 0.12011251516062414}
      stance_ankle: {phi_a_st: -2.5328526032438745, dphi_a_st: -0.042143218824192044, bias: -0.4067545873543893}
      swing_ankle: {phi_a_sw: -0.2076546602986576, dphi_a_sw: -0.11273769211781524, bias: 0.04846649902442548}
    init:
      upper_body: {phi_b: -0.80994748971252, dphi_b: 0.286993156671187, bias: 0.30563932445562325}
      inter_leg: {phi_il: -0.04613266237657767, dphi_il: 0.0031984870665374347, bias: -0.12823076601068578}
      stance_knee: {phi_k_st: 0.016464912233800935, dphi_k_st: 0.18049474584443465, bias: 0.568015516764113}
      swing_knee: {phi_k_sw: -0.18630232472313232, dphi_k_sw: 0.37116032799262527, bias: 0.0666428089232271}
      stance_ankle: {phi_a_st: 0.07456677085435967, dphi_a_st: 0.17937869022962377, bias: 0.13493630777276228}
      swing_ankle: {phi_a_sw: 0.03613847250845681, dphi_a_sw: -0.09399410474652459, bias: 0.07728311204932319}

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
    t_init: 0.28456899164644545
    learning_rates: {upper_body: 0.14454283052527694, inter_leg: 0.0491528127614025, stance_knee: 0.27114839293137877, swing_knee: 0.013060018167033335, stance_ankle: 0.09403405690154779, swing_ankle: 0.08740297433292489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9697222709647632, dphi_b: 0.8277513980057664, bias: 0.4290872575738192}
      inter_leg: {phi_il: -1.5761918959650818, dphi_il: -0.615012055696468, bias: 0.8081299255487712}
      stance_knee: {phi_k_st: -2.0130656299106238, dphi_k_st: -3.3938861223170567, bias: 2.094602557387922}
      swing_knee: {phi_k_sw: -0.03197763333954651, dphi_k_sw: -0.2348841600497562, bias: 0.13420142057209122}
      stance_ankle: {phi_a_st: -2.510252045985465, dphi_a_st: -0.06031748237246347, bias: -0.4007196746285531}
      swing_ankle: {phi_a_sw: -0.20830504182876786, dphi_a_sw: -0.1115009701403934, bias: 0.0571987251861089}
    init:
      upper_body: {phi_b: -0.72942587102207, dphi_b: 0.2521100799751708, bias: 0.23544876509018223}
      inter_leg: {phi_il: -0.0005458008223817863, dphi_il: 0.024955332032890833, bias: -0.07823462923580221}
      stance_knee: {phi_k_st: -0.030973402345594363, dphi_k_st: 0.16955902174721513, bias: 0.568168310048909}
      swing_knee: {phi_k_sw: -0.18613849050672202, dphi_k_sw: 0.4152208710214831, bias: 0.05629635328547164}
      stance_ankle: {phi_a_st: 0.03213369851591951, dphi_a_st: 0.19742555398688424, bias: 0.18467394085171365}
      swing_ankle: {phi_a_sw: 0.023138150790189896, dphi_a_sw: -0.1084840257706662, bias: 0.10770026409298077}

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
    t_init: 0.5317470064410444
    learning_rates: {upper_body: 0.2151323846025044, inter_leg: 0.059703388456779, stance_knee: 0.36349241828419804, swing_knee: 0.19310677080137795, stance_ankle: 0.03196327604623475, swing_ankle: 0.1455966093727532}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9819710218535801, dphi_b: 0.8232017881181777, bias: 0.4297399617021438}
      inter_leg: {phi_il: -1.5828500518271709, dphi_il: -0.6191935819473171, bias: 0.8062774930917022}
      stance_knee: {phi_k_st: -2.0259637685732708, dphi_k_st: -3.504019261951221, bias: 2.1008388299132426}
      swing_knee: {phi_k_sw: -0.03495915796156737, dphi_k_sw: -0.2276894270284522, bias: 0.14098485436050257}
      stance_ankle: {phi_a_st: -2.509202688077834, dphi_a_st: -0.040000829998587235, bias: -0.420614739644224}
      swing_ankle: {phi_a_sw: -0.21278209304377804, dphi_a_sw: -0.10191596445370085, bias: 0.06102553478932658}
    init:
      upper_body: {phi_b: -0.7321242247443545, dphi_b: 0.24250775547489695, bias: 0.30052323043030466}
      inter_leg: {phi_il: -0.038812929591245424, dphi_il: 0.03027145995749562, bias: -0.11031797187046374}
      stance_knee: {phi_k_st: 0.004325857022851541, dphi_k_st: 0.21731584003526067, bias: 0.5592011834288022}
      swing_knee: {phi_k_sw: -0.10383057356401373, dphi_k_sw: 0.4210214695439777, bias: 0.12168947992611041}
      stance_ankle: {phi_a_st: 0.019807968669923494, dphi_a_st: 0.184140886326597, bias: 0.2041497317666537}
      swing_ankle: {phi_a_sw: 0.021718709499941834, dphi_a_sw: -0.13685304365451387, bias: 0.03225872130213726}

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
    t_init: 0.3436266031489459
    learning_rates: {upper_body: 0.18970086681744536, inter_leg: 0.2843266791050153, stance_knee: 0.03451782626175639, swing_knee: 0.03904823810052283, stance_ankle: 0.17955480044680536, swing_ankle: 0.1858278055214644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9874433159394851, dphi_b: 0.8396639854927828, bias: 0.44368696361382104}
      inter_leg: {phi_il: -1.5451101144719024, dphi_il: -0.6285115238442031, bias: 0.8117683289797378}
      stance_knee: {phi_k_st: -2.067273162947346, dphi_k_st: -3.3552001880092575, bias: 2.1435465739726633}
      swing_knee: {phi_k_sw: -0.05264810565847205, dphi_k_sw: -0.1888686620339722, bias: 0.15310483410620176}
      stance_ankle: {phi_a_st: -2.487745033116443, dphi_a_st: -0.015147321749528181, bias: -0.395759715554151}
      swing_ankle: {phi_a_sw: -0.21315330081832598, dphi_a_sw: -0.0948684268339139, bias: 0.07205216223834555}
    init:
      upper_body: {phi_b: -0.7337759028168866, dphi_b: 0.22518739121485512, bias: 0.31652448615290735}
      inter_leg: {phi_il: 0.028909014142765675, dphi_il: 0.03176835847504036, bias: -0.09819233745839215}
      stance_knee: {phi_k_st: -0.0225777015997835, dphi_k_st: 0.15993350884514512, bias: 0.6507555786069698}
      swing_knee: {phi_k_sw: -0.1509907157190008, dphi_k_sw: 0.4103359857495689, bias: 0.1486728018768805}
      stance_ankle: {phi_a_st: 0.06244570423134996, dphi_a_st: 0.16929631859397007, bias: 0.17434463919576546}
      swing_ankle: {phi_a_sw: 0.04300991369620586, dphi_a_sw: -0.08137818123568644, bias: 0.12112019458200074}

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
    t_init: 0.3436266031489459
    learning_rates: {upper_body: 0.18970086681744536, inter_leg: 0.2843266791050153, stance_knee: 0.28672054586726486, swing_knee: 0.07353994799746391, stance_ankle: 0.17955480044680536, swing_ankle: 0.07632544707447818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9874433159394851, dphi_b: 0.8196949498530554, bias: 0.44368696361382104}
      inter_leg: {phi_il: -1.5700748925836192, dphi_il: -0.6285115238442031, bias: 0.8117683289797378}
      stance_knee: {phi_k_st: -2.067273162947346, dphi_k_st: -3.3747376867363545, bias: 2.1435465739726633}
      swing_knee: {phi_k_sw: -0.05264810565847205, dphi_k_sw: -0.23088433393256996, bias: 0.15310483410620176}
      stance_ankle: {phi_a_st: -2.487745033116443, dphi_a_st: -0.015147321749528181, bias: -0.395759715554151}
      swing_ankle: {phi_a_sw: -0.21315330081832598, dphi_a_sw: -0.0948684268339139, bias: 0.07205216223834555}
    init:
      upper_body: {phi_b: -0.7337759028168866, dphi_b: 0.2212338954255704, bias: 0.31652448615290735}
      inter_leg: {phi_il: 0.013886404707705562, dphi_il: 0.03176835847504036, bias: -0.09819233745839215}
      stance_knee: {phi_k_st: -0.0225777015997835, dphi_k_st: 0.06284383058073714, bias: 0.6507555786069698}
      swing_knee: {phi_k_sw: -0.1509907157190008, dphi_k_sw: 0.41381807982901725, bias: 0.1486728018768805}
      stance_ankle: {phi_a_st: 0.06244570423134996, dphi_a_st: 0.16929631859397007, bias: 0.17434463919576546}
      swing_ankle: {phi_a_sw: 0.04300991369620586, dphi_a_sw: -0.08137818123568644, bias: 0.12112019458200074}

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
    t_init: 0.3404743384115532
    learning_rates: {upper_body: 0.01657588278063399, inter_leg: 0.06783015193220004, stance_knee: 0.5439973042704263, swing_knee: 0.06348682870874127, stance_ankle: 0.09595138928048044, swing_ankle: 0.0637683357210983}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9747439506466381, dphi_b: 0.809722679985767, bias: 0.43432281714385335}
      inter_leg: {phi_il: -1.575808418763248, dphi_il: -0.5978009798669232, bias: 0.8286400810996786}
      stance_knee: {phi_k_st: -2.0221454627020163, dphi_k_st: -3.5017477907940786, bias: 2.093281727332943}
      swing_knee: {phi_k_sw: -0.050486337394025624, dphi_k_sw: -0.2264013311973079, bias: 0.12064860315515996}
      stance_ankle: {phi_a_st: -2.51426960767902, dphi_a_st: -0.0626181515091582, bias: -0.39832885774960586}
      swing_ankle: {phi_a_sw: -0.2269564557852345, dphi_a_sw: -0.06794769467537456, bias: 0.04850979464256243}
    init:
      upper_body: {phi_b: -0.7476095303208853, dphi_b: 0.27967690379821036, bias: 0.32900871462178155}
      inter_leg: {phi_il: 0.014648967696382591, dphi_il: 0.011308930070587036, bias: -0.07720596987055056}
      stance_knee: {phi_k_st: -0.10827753391719247, dphi_k_st: 0.12122452132795075, bias: 0.5816757018993844}
      swing_knee: {phi_k_sw: -0.12487321263792936, dphi_k_sw: 0.3836529906889397, bias: 0.0694069541551569}
      stance_ankle: {phi_a_st: 0.035064108714127136, dphi_a_st: 0.1986144604795972, bias: 0.22029302803458697}
      swing_ankle: {phi_a_sw: 0.035320584010241365, dphi_a_sw: -0.08611302436779829, bias: 0.14315356786418373}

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
    t_init: 0.3412578160321852
    learning_rates: {upper_body: 0.022352805587646962, inter_leg: 0.05226016933768621, stance_knee: 0.1353622081963577, swing_knee: 0.17355042018282146, stance_ankle: 0.3148099507074839, swing_ankle: 0.08046189718765705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9898354487463403, dphi_b: 0.8448797817702881, bias: 0.43276243797853287}
      inter_leg: {phi_il: -1.5761080384753057, dphi_il: -0.6042801552452888, bias: 0.8088017758509177}
      stance_knee: {phi_k_st: -2.0600440636102486, dphi_k_st: -3.5050601722742174, bias: 2.0697867789533793}
      swing_knee: {phi_k_sw: -0.045709252372341094, dphi_k_sw: -0.21199764219447303, bias: 0.12841844852298945}
      stance_ankle: {phi_a_st: -2.5029644002482474, dphi_a_st: -0.047796059607894084, bias: -0.3655573625436605}
      swing_ankle: {phi_a_sw: -0.19495949859090583, dphi_a_sw: -0.11520949220547416, bias: 0.05764167486244435}
    init:
      upper_body: {phi_b: -0.7333812073178567, dphi_b: 0.23438789110178646, bias: 0.23966203787193419}
      inter_leg: {phi_il: -0.03766645315431722, dphi_il: 0.017883426616902988, bias: -0.07579189117116934}
      stance_knee: {phi_k_st: 0.07729142459471111, dphi_k_st: 0.20835391999370723, bias: 0.5690573235013711}
      swing_knee: {phi_k_sw: -0.11017007016243567, dphi_k_sw: 0.38306393674737377, bias: 0.056839089654200696}
      stance_ankle: {phi_a_st: 0.02103609824077051, dphi_a_st: 0.2127905710379839, bias: 0.19739687713498094}
      swing_ankle: {phi_a_sw: 0.023495593616575043, dphi_a_sw: -0.10999326914646237, bias: 0.10903609514461517}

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
    t_init: 0.28146977282927416
    learning_rates: {upper_body: 0.10534096561103472, inter_leg: 0.10366880133029993, stance_knee: 0.10260454263958112, swing_knee: 0.005923622878186072, stance_ankle: 0.020899740558703504, swing_ankle: 0.06541686400432917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9765835260218102, dphi_b: 0.8449840254009129, bias: 0.4343003703718317}
      inter_leg: {phi_il: -1.6001683617720166, dphi_il: -0.588223374748299, bias: 0.8104942514266807}
      stance_knee: {phi_k_st: -2.048364316851236, dphi_k_st: -3.508377551032561, bias: 2.045873332776026}
      swing_knee: {phi_k_sw: -0.03158999928366119, dphi_k_sw: -0.21204738267986345, bias: 0.1369179109314773}
      stance_ankle: {phi_a_st: -2.447098423303211, dphi_a_st: -0.03580603464407392, bias: -0.3988196465719677}
      swing_ankle: {phi_a_sw: -0.28230757304278153, dphi_a_sw: -0.1036899028903031, bias: 0.04947389710937013}
    init:
      upper_body: {phi_b: -0.7345142679615038, dphi_b: 0.2267225046803627, bias: 0.3103755405228758}
      inter_leg: {phi_il: -0.0372367192342398, dphi_il: 0.02928999991796461, bias: -0.06931383104867879}
      stance_knee: {phi_k_st: 0.023178804463628137, dphi_k_st: 0.15360025083833856, bias: 0.5773566994878608}
      swing_knee: {phi_k_sw: -0.18647922180840845, dphi_k_sw: 0.3859606637940991, bias: 0.1235253427344194}
      stance_ankle: {phi_a_st: 0.055794182209036425, dphi_a_st: 0.19654456714752577, bias: 0.13773183425499202}
      swing_ankle: {phi_a_sw: 0.0632994087945759, dphi_a_sw: -0.11070283182798436, bias: 0.10535789656924452}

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
    t_init: 0.40840943339378855
    learning_rates: {upper_body: 0.04141718199387161, inter_leg: 0.037779071139658296, stance_knee: 0.26171730481101463, swing_knee: 0.1451862322775298, stance_ankle: 0.050078145585386424, swing_ankle: 0.1486320411152487}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9902577776021283, dphi_b: 0.8086069056116546, bias: 0.4372355051865959}
      inter_leg: {phi_il: -1.577538429731644, dphi_il: -0.6281016447648219, bias: 0.8305251451075918}
      stance_knee: {phi_k_st: -2.018233611563713, dphi_k_st: -3.496164977670173, bias: 2.0567136127464187}
      swing_knee: {phi_k_sw: -0.05381857238213217, dphi_k_sw: -0.23748468816787416, bias: 0.12426549794627124}
      stance_ankle: {phi_a_st: -2.5200430513645307, dphi_a_st: -0.027015986436961806, bias: -0.36582495577857826}
      swing_ankle: {phi_a_sw: -0.19657412095081228, dphi_a_sw: -0.11918507028430278, bias: 0.05243725607247956}
    init:
      upper_body: {phi_b: -0.7327410057820223, dphi_b: 0.2807033623388463, bias: 0.32834404540575535}
      inter_leg: {phi_il: -0.0377177157073825, dphi_il: 0.018924632777793788, bias: -0.07942903248540924}
      stance_knee: {phi_k_st: 0.0849756427383149, dphi_k_st: 0.19390909909597953, bias: 0.5251163230293012}
      swing_knee: {phi_k_sw: -0.1641425875430418, dphi_k_sw: 0.38383959817760593, bias: 0.0709103749759439}
      stance_ankle: {phi_a_st: 0.03307717541503238, dphi_a_st: 0.1665609153280544, bias: 0.1973610367643794}
      swing_ankle: {phi_a_sw: 0.02449350454489667, dphi_a_sw: -0.11656573993634352, bias: 0.10842697742912046}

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
    t_init: 0.293951460738197
    learning_rates: {upper_body: 0.03746569627929939, inter_leg: 0.08469622836623537, stance_knee: 0.4829001019393542, swing_knee: 0.11565448899631355, stance_ankle: 0.01240174096202952, swing_ankle: 0.02580034059420616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9796993282165841, dphi_b: 0.8458087163817033, bias: 0.43798129812426556}
      inter_leg: {phi_il: -1.5767978182500408, dphi_il: -0.6316185355284192, bias: 0.8221204235273373}
      stance_knee: {phi_k_st: -2.0384407616405387, dphi_k_st: -3.507663780065805, bias: 2.056860896730735}
      swing_knee: {phi_k_sw: -0.052768030679249615, dphi_k_sw: -0.2169479265050705, bias: 0.11540121963182016}
      stance_ankle: {phi_a_st: -2.502769253246702, dphi_a_st: -0.027049038097136862, bias: -0.40341337967228813}
      swing_ankle: {phi_a_sw: -0.1937021483797138, dphi_a_sw: -0.11523452712058069, bias: 0.058235596265268696}
    init:
      upper_body: {phi_b: -0.7493665948121415, dphi_b: 0.23374665355818422, bias: 0.331705088426398}
      inter_leg: {phi_il: 0.02198349624570379, dphi_il: 0.02182682841312863, bias: -0.07574725779184578}
      stance_knee: {phi_k_st: -0.15130152742210004, dphi_k_st: 0.1890338668714734, bias: 0.5292335133295012}
      swing_knee: {phi_k_sw: -0.13494316809086238, dphi_k_sw: 0.3861863289740138, bias: 0.0667432862956129}
      stance_ankle: {phi_a_st: 0.020635055257395438, dphi_a_st: 0.16473063173922123, bias: 0.22132554686294237}
      swing_ankle: {phi_a_sw: 0.02093926657145842, dphi_a_sw: -0.10951808824213793, bias: 0.10833627364576057}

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
    t_init: 0.4235789358168183
    learning_rates: {upper_body: 0.05194119977811, inter_leg: 0.06949616141264908, stance_knee: 0.36580228426129624, swing_knee: 0.2532174108390295, stance_ankle: 0.03169910265105241, swing_ankle: 0.11688773658025058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9707868216805716, dphi_b: 0.8067625979258359, bias: 0.4295892800951203}
      inter_leg: {phi_il: -1.6070996982756807, dphi_il: -0.590108181602878, bias: 0.8098468082275909}
      stance_knee: {phi_k_st: -2.0583189164606264, dphi_k_st: -3.390353726820051, bias: 2.142520530438223}
      swing_knee: {phi_k_sw: -0.046125100723973696, dphi_k_sw: -0.24008757236910244, bias: 0.1296038310591372}
      stance_ankle: {phi_a_st: -2.536916214150833, dphi_a_st: -0.07738031928346623, bias: -0.40828201614891696}
      swing_ankle: {phi_a_sw: -0.22083337389722055, dphi_a_sw: -0.09632875802070655, bias: 0.044327251020961925}
    init:
      upper_body: {phi_b: -0.7408091487926467, dphi_b: 0.28427747763823025, bias: 0.24563652584951848}
      inter_leg: {phi_il: -0.023723668769230155, dphi_il: 0.0034631560467105246, bias: -0.07037783658155498}
      stance_knee: {phi_k_st: 0.07421584561788006, dphi_k_st: 0.18072047123878737, bias: 0.6219147217871603}
      swing_knee: {phi_k_sw: -0.18368992790127686, dphi_k_sw: 0.4168091493003712, bias: 0.062317990613181995}
      stance_ankle: {phi_a_st: 0.05193588142640484, dphi_a_st: 0.1846559129631353, bias: 0.23126078476267745}
      swing_ankle: {phi_a_sw: 0.050642820411286336, dphi_a_sw: -0.13394259465050196, bias: 0.14060341000118753}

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
    t_init: 0.277426171003582
    learning_rates: {upper_body: 0.05760377645893283, inter_leg: 0.052477928510786316, stance_knee: 0.47014072316449185, swing_knee: 0.16702774589215746, stance_ankle: 0.05453890465542574, swing_ankle: 0.07508426631070012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9815126417486956, dphi_b: 0.7893330698661586, bias: 0.4382365332909932}
      inter_leg: {phi_il: -1.5763986088311366, dphi_il: -0.6364770649111582, bias: 0.8279418283364777}
      stance_knee: {phi_k_st: -2.057690353781077, dphi_k_st: -3.5151790330498054, bias: 2.1365849106649857}
      swing_knee: {phi_k_sw: -0.042377804517086635, dphi_k_sw: -0.23717673212025422, bias: 0.1167400551863625}
      stance_ankle: {phi_a_st: -2.509765142122403, dphi_a_st: -0.031148490254538082, bias: -0.3947320231113504}
      swing_ankle: {phi_a_sw: -0.19578422518596683, dphi_a_sw: -0.10325256733274328, bias: 0.06278593295795938}
    init:
      upper_body: {phi_b: -0.7959238663574859, dphi_b: 0.24237835969415628, bias: 0.3311027475364603}
      inter_leg: {phi_il: 0.011937613689575386, dphi_il: 0.014745074484742262, bias: -0.07059182501312415}
      stance_knee: {phi_k_st: -0.06896226294259764, dphi_k_st: 0.18347905425589192, bias: 0.6137454704263469}
      swing_knee: {phi_k_sw: -0.12675292335875216, dphi_k_sw: 0.38797483974593194, bias: 0.08712352808129133}
      stance_ankle: {phi_a_st: 0.03751055791631585, dphi_a_st: 0.16918504514082847, bias: 0.18505079955300358}
      swing_ankle: {phi_a_sw: 0.022007376704993902, dphi_a_sw: -0.15914815761549422, bias: 0.14400285734659343}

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
    t_init: 0.3748682807773867
    learning_rates: {upper_body: 0.2543273454609792, inter_leg: 0.18522029413884186, stance_knee: 0.21647526630532543, swing_knee: 0.023477502305492958, stance_ankle: 0.07413185807435832, swing_ankle: 0.08937116056103192}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0021008100350557, dphi_b: 0.7930639655682808, bias: 0.43126266354712106}
      inter_leg: {phi_il: -1.5795356399152232, dphi_il: -0.657521346686567, bias: 0.7950283797469859}
      stance_knee: {phi_k_st: -2.1110703759734264, dphi_k_st: -3.5211397686140407, bias: 2.0808945855786587}
      swing_knee: {phi_k_sw: -0.03847462935403136, dphi_k_sw: -0.22835865994819607, bias: 0.10969754005081683}
      stance_ankle: {phi_a_st: -2.5112966715044416, dphi_a_st: -0.025954043603299535, bias: -0.4143472235127228}
      swing_ankle: {phi_a_sw: -0.2281640232425004, dphi_a_sw: -0.12488623848737733, bias: 0.07533335391973994}
    init:
      upper_body: {phi_b: -0.7621492926095053, dphi_b: 0.24892869516636626, bias: 0.3472659643614223}
      inter_leg: {phi_il: 0.012872917221029272, dphi_il: 0.0028346094085007923, bias: -0.07890306133566005}
      stance_knee: {phi_k_st: -0.023394789481678974, dphi_k_st: 0.018017944032244625, bias: 0.6340061923395487}
      swing_knee: {phi_k_sw: -0.1184991959226185, dphi_k_sw: 0.41236204801444926, bias: 0.08010051687028814}
      stance_ankle: {phi_a_st: 0.04718508652122952, dphi_a_st: 0.15793117889951014, bias: 0.18791811568664837}
      swing_ankle: {phi_a_sw: 0.042804512791375815, dphi_a_sw: -0.08805489535968512, bias: 0.11938303478578097}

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
    t_init: 0.5423183707508833
    learning_rates: {upper_body: 0.08800417561784095, inter_leg: 0.022617900297359755, stance_knee: 0.10319980873216754, swing_knee: 0.13955627626351247, stance_ankle: 0.12371386788259425, swing_ankle: 0.20628189474573388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9846662943654403, dphi_b: 0.7712759476334339, bias: 0.43231405164251724}
      inter_leg: {phi_il: -1.6035651501659907, dphi_il: -0.600184951129927, bias: 0.8327256602671449}
      stance_knee: {phi_k_st: -2.0196652699682756, dphi_k_st: -3.4832516686757278, bias: 2.0873877557832703}
      swing_knee: {phi_k_sw: -0.049543906054955726, dphi_k_sw: -0.2389014576043398, bias: 0.10883056635155697}
      stance_ankle: {phi_a_st: -2.5037666932116815, dphi_a_st: -0.04641056888432486, bias: -0.4074373803753972}
      swing_ankle: {phi_a_sw: -0.22371464526244406, dphi_a_sw: -0.11791300619534502, bias: 0.04326555614935361}
    init:
      upper_body: {phi_b: -0.7366638721125819, dphi_b: 0.26803552098322386, bias: 0.20666299023448662}
      inter_leg: {phi_il: -0.034511267153672816, dphi_il: 0.014672329857122855, bias: -0.0867426876081753}
      stance_knee: {phi_k_st: -0.1016026244170583, dphi_k_st: 0.17756264261020555, bias: 0.5881635689748321}
      swing_knee: {phi_k_sw: -0.13373245125546968, dphi_k_sw: 0.38475148350970606, bias: 0.06285214092836656}
      stance_ankle: {phi_a_st: 0.012016017762874545, dphi_a_st: 0.1885650649983354, bias: 0.18312671533144168}
      swing_ankle: {phi_a_sw: 0.044834028544572496, dphi_a_sw: -0.10563800202102513, bias: 0.13818690409591666}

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
    t_init: 0.4842364534386589
    learning_rates: {upper_body: 0.11998674932216173, inter_leg: 0.030284448164627113, stance_knee: 0.098468115017094, swing_knee: 0.0068987840734696555, stance_ankle: 0.027229517345806586, swing_ankle: 0.06540037423077802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9797237804982704, dphi_b: 0.7577739498610705, bias: 0.435894276828893}
      inter_leg: {phi_il: -1.6126795366933362, dphi_il: -0.63869775429175, bias: 0.8328544408408323}
      stance_knee: {phi_k_st: -2.042293118524603, dphi_k_st: -3.384102639247696, bias: 2.1150910020794864}
      swing_knee: {phi_k_sw: -0.04477013998821879, dphi_k_sw: -0.2541563518702718, bias: 0.12337408593342424}
      stance_ankle: {phi_a_st: -2.513811160195294, dphi_a_st: -0.031362623994555756, bias: -0.39409883013737407}
      swing_ankle: {phi_a_sw: -0.21192104115805094, dphi_a_sw: -0.10544317033220235, bias: 0.05239401324859715}
    init:
      upper_body: {phi_b: -0.7956696523782394, dphi_b: 0.2565777334333294, bias: 0.32735670432975983}
      inter_leg: {phi_il: -0.025398178088424206, dphi_il: 0.013356177968691173, bias: -0.07144309614045766}
      stance_knee: {phi_k_st: 0.09733500842286501, dphi_k_st: 0.1701232797183407, bias: 0.5785204252516896}
      swing_knee: {phi_k_sw: -0.11002106804555585, dphi_k_sw: 0.41178437901025644, bias: 0.07515067800255441}
      stance_ankle: {phi_a_st: 0.03455574648246617, dphi_a_st: 0.21433447482775503, bias: 0.23298024341415852}
      swing_ankle: {phi_a_sw: 0.04057343855116341, dphi_a_sw: -0.0985412821563485, bias: 0.14341732565530402}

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
    t_init: 0.46580241493877467
    learning_rates: {upper_body: 0.06834356121073132, inter_leg: 0.0864933546878369, stance_knee: 0.14406434440646587, swing_knee: 0.1756329304782347, stance_ankle: 0.1432279331088488, swing_ankle: 0.17401348327020172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9851681038250509, dphi_b: 0.809885195466804, bias: 0.426335532200321}
      inter_leg: {phi_il: -1.5914409239745053, dphi_il: -0.6425612158165059, bias: 0.8177695414560406}
      stance_knee: {phi_k_st: -2.01773166386819, dphi_k_st: -3.491111007475466, bias: 2.052761061824593}
      swing_knee: {phi_k_sw: -0.04926326633178958, dphi_k_sw: -0.24262259888253712, bias: 0.1280309598510564}
      stance_ankle: {phi_a_st: -2.4862892284040488, dphi_a_st: -0.06993789143287725, bias: -0.40408926254343974}
      swing_ankle: {phi_a_sw: -0.2206749184863428, dphi_a_sw: -0.10489300922810696, bias: 0.041239643137828616}
    init:
      upper_body: {phi_b: -0.7986328239042589, dphi_b: 0.25805632393327044, bias: 0.3255749476213418}
      inter_leg: {phi_il: -0.004932527973197883, dphi_il: 0.021720095924947176, bias: -0.05919506930584612}
      stance_knee: {phi_k_st: -0.10396877016152502, dphi_k_st: 0.21531827772844003, bias: 0.5919460398653094}
      swing_knee: {phi_k_sw: -0.12623133309025528, dphi_k_sw: 0.37721995071293263, bias: 0.07108445681988415}
      stance_ankle: {phi_a_st: 0.05075286181747558, dphi_a_st: 0.2296938958762406, bias: 0.23100191224886057}
      swing_ankle: {phi_a_sw: 0.05012651755421039, dphi_a_sw: -0.1410911795541106, bias: 0.08981519983544785}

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
    t_init: 0.27162440883886146
    learning_rates: {upper_body: 0.011228670948645797, inter_leg: 0.1383419258564375, stance_knee: 0.098468115017094, swing_knee: 0.0032527523576671297, stance_ankle: 0.14601216752147303, swing_ankle: 0.06628220437874084}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9798493041619498, dphi_b: 0.8153324571342664, bias: 0.435894276828893}
      inter_leg: {phi_il: -1.6126795366933362, dphi_il: -0.639233360308001, bias: 0.8356360089337985}
      stance_knee: {phi_k_st: -2.008786920752105, dphi_k_st: -3.4885359185474316, bias: 2.063991236723921}
      swing_knee: {phi_k_sw: -0.04477013998821879, dphi_k_sw: -0.2541563518702718, bias: 0.13626087166684436}
      stance_ankle: {phi_a_st: -2.4917253474659216, dphi_a_st: -0.07175533142899264, bias: -0.4127186998768303}
      swing_ankle: {phi_a_sw: -0.23451125450765029, dphi_a_sw: -0.08961699175715387, bias: 0.05239401324859715}
    init:
      upper_body: {phi_b: -0.7530204930154649, dphi_b: 0.26701921571611376, bias: 0.32735670432975983}
      inter_leg: {phi_il: -0.025398178088424206, dphi_il: 0.020348969242300907, bias: -0.09490369037677655}
      stance_knee: {phi_k_st: -0.051719638670509056, dphi_k_st: 0.1395147100281894, bias: 0.47048524157913624}
      swing_knee: {phi_k_sw: -0.11002106804555585, dphi_k_sw: 0.41178437901025644, bias: 0.1474729677877398}
      stance_ankle: {phi_a_st: 0.028043186356177162, dphi_a_st: 0.19862628891792866, bias: 0.2011716455564488}
      swing_ankle: {phi_a_sw: 0.03349802903906696, dphi_a_sw: -0.15109529394564486, bias: 0.14341732565530402}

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
    t_init: 0.5423954089030486
    learning_rates: {upper_body: 0.06907988183554314, inter_leg: 0.11371234393120717, stance_knee: 0.12472379367787827, swing_knee: 0.1641204026459671, stance_ankle: 0.05170283145797501, swing_ankle: 0.23987540513507577}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9843194082195528, dphi_b: 0.8114226947370531, bias: 0.45139162024036383}
      inter_leg: {phi_il: -1.5994451949017767, dphi_il: -0.6051257365085324, bias: 0.8230600732292435}
      stance_knee: {phi_k_st: -2.0099160510046543, dphi_k_st: -3.491654559153834, bias: 2.074343663355625}
      swing_knee: {phi_k_sw: -0.07011543146713138, dphi_k_sw: -0.24682067292418952, bias: 0.13845953899344576}
      stance_ankle: {phi_a_st: -2.488637655334174, dphi_a_st: -0.06144446184574462, bias: -0.42569383119690146}
      swing_ankle: {phi_a_sw: -0.20826165269667107, dphi_a_sw: -0.0729628945593127, bias: 0.05790200805867661}
    init:
      upper_body: {phi_b: -0.7351644865745236, dphi_b: 0.219749237194009, bias: 0.33470872157464937}
      inter_leg: {phi_il: -0.05936237820207898, dphi_il: 0.01683786072498578, bias: -0.062142176573433}
      stance_knee: {phi_k_st: -0.04285416872491295, dphi_k_st: 0.03640851782493309, bias: 0.47522676033014605}
      swing_knee: {phi_k_sw: -0.11807404791077948, dphi_k_sw: 0.39261532519624653, bias: 0.1593799344455736}
      stance_ankle: {phi_a_st: 0.0539400796542457, dphi_a_st: 0.21507398662075516, bias: 0.18503874691153244}
      swing_ankle: {phi_a_sw: 0.04588765090534247, dphi_a_sw: -0.07543855508736233, bias: 0.08966634792420541}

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
    t_init: 0.42167754939381835
    learning_rates: {upper_body: 0.12407100901156073, inter_leg: 0.1957365585809023, stance_knee: 0.25188799707734816, swing_knee: 0.04326938894368978, stance_ankle: 0.18536902970850522, swing_ankle: 0.2701240140715343}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9757553507775514, dphi_b: 0.8161079295557409, bias: 0.43608467409577967}
      inter_leg: {phi_il: -1.5925155658673582, dphi_il: -0.6378246197386535, bias: 0.8439940543532293}
      stance_knee: {phi_k_st: -2.004143241417085, dphi_k_st: -3.5064708473310895, bias: 2.0759493926270993}
      swing_knee: {phi_k_sw: -0.04727123040852581, dphi_k_sw: -0.24378009404157613, bias: 0.13852850328251384}
      stance_ankle: {phi_a_st: -2.4994203305385687, dphi_a_st: -0.04301486420057072, bias: -0.4223294030874315}
      swing_ankle: {phi_a_sw: -0.18949559550319633, dphi_a_sw: -0.09805868076996993, bias: 0.04317573754737371}
    init:
      upper_body: {phi_b: -0.7516993431445285, dphi_b: 0.2530216425957116, bias: 0.3286166707071875}
      inter_leg: {phi_il: 0.034066607766301174, dphi_il: 0.00960146267829317, bias: -0.08626522209473482}
      stance_knee: {phi_k_st: -0.06459856821415173, dphi_k_st: 0.19183657965155274, bias: 0.5726508570279333}
      swing_knee: {phi_k_sw: -0.12051118753831842, dphi_k_sw: 0.3706708529050881, bias: 0.08350434981665357}
      stance_ankle: {phi_a_st: 0.03684089892242787, dphi_a_st: 0.20232422031743547, bias: 0.1969453007637426}
      swing_ankle: {phi_a_sw: 0.02289449576354861, dphi_a_sw: -0.1510824290587886, bias: 0.09234731364853893}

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
    t_init: 0.4259333735582242
    learning_rates: {upper_body: 0.03491062186346256, inter_leg: 0.09568764417232126, stance_knee: 0.2360884774857323, swing_knee: 0.2146075244581715, stance_ankle: 0.2034527192582389, swing_ankle: 0.0847570293428535}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9832730589193674, dphi_b: 0.8107935712461031, bias: 0.4340635070889344}
      inter_leg: {phi_il: -1.580203039656842, dphi_il: -0.6345385151315238, bias: 0.8186006482959881}
      stance_knee: {phi_k_st: -1.9934234244258981, dphi_k_st: -3.5185837244188884, bias: 2.0999197540596937}
      swing_knee: {phi_k_sw: -0.06863857733502648, dphi_k_sw: -0.22137526007144803, bias: 0.13093601981784583}
      stance_ankle: {phi_a_st: -2.476690493730904, dphi_a_st: -0.044673196503564966, bias: -0.3927182641022915}
      swing_ankle: {phi_a_sw: -0.22131795758132122, dphi_a_sw: -0.061660987280633246, bias: 0.05071445383877284}
    init:
      upper_body: {phi_b: -0.7632558032440445, dphi_b: 0.2631250800039337, bias: 0.3238294788596054}
      inter_leg: {phi_il: 0.04915322518528836, dphi_il: 0.012596239462112833, bias: -0.06439213890564913}
      stance_knee: {phi_k_st: -0.04671257393815331, dphi_k_st: 0.1760983779478265, bias: 0.591223773307396}
      swing_knee: {phi_k_sw: -0.10882613693321966, dphi_k_sw: 0.39137803018002437, bias: 0.07294389849435354}
      stance_ankle: {phi_a_st: 0.08805738718830824, dphi_a_st: 0.2088451344924138, bias: 0.2308127727599955}
      swing_ankle: {phi_a_sw: 0.027124146653892414, dphi_a_sw: -0.07148175159679487, bias: 0.15062273785561972}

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
    t_init: 0.37009314626449963
    learning_rates: {upper_body: 0.12938940524688508, inter_leg: 0.05307857811712199, stance_knee: 0.07246432086084767, swing_knee: 0.22631442066183194, stance_ankle: 0.08681513007924221, swing_ankle: 0.009577605117489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9746019766100892, dphi_b: 0.7767713271158588, bias: 0.43735478778179143}
      inter_leg: {phi_il: -1.5907553616330867, dphi_il: -0.649192726753635, bias: 0.841393158877662}
      stance_knee: {phi_k_st: -2.0043363721811223, dphi_k_st: -3.484324844783712, bias: 2.0646618522433444}
      swing_knee: {phi_k_sw: -0.04588866692067767, dphi_k_sw: -0.21977834130034074, bias: 0.10997623122210046}
      stance_ankle: {phi_a_st: -2.4978093848371845, dphi_a_st: -0.0432851642504266, bias: -0.4216608970358669}
      swing_ankle: {phi_a_sw: -0.2340218114826669, dphi_a_sw: -0.09617091774049799, bias: 0.04062422955269902}
    init:
      upper_body: {phi_b: -0.7326161237550416, dphi_b: 0.2537755131913305, bias: 0.30773664812882}
      inter_leg: {phi_il: 0.03701833528752761, dphi_il: -0.003541514750391838, bias: -0.08106279595090445}
      stance_knee: {phi_k_st: -0.06447590461224256, dphi_k_st: 0.18740785370452148, bias: 0.5770788550259819}
      swing_knee: {phi_k_sw: -0.06894363570389545, dphi_k_sw: 0.39552026072613294, bias: 0.06982441293488811}
      stance_ankle: {phi_a_st: 0.02574161724799203, dphi_a_st: 0.2126759479982112, bias: 0.19944058965216724}
      swing_ankle: {phi_a_sw: 0.03900445082152149, dphi_a_sw: -0.07776613403310974, bias: 0.08275933622150904}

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
    t_init: 0.3601081233212423
    learning_rates: {upper_body: 0.23565567600011314, inter_leg: 0.01086579351586097, stance_knee: 0.095860473797973, swing_knee: 0.011175681808505311, stance_ankle: 0.08034457841060084, swing_ankle: 0.029030423719370334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.979036632152081, dphi_b: 0.7830976847438992, bias: 0.42328969829966506}
      inter_leg: {phi_il: -1.5907334771977906, dphi_il: -0.6492420989784334, bias: 0.8422418322036384}
      stance_knee: {phi_k_st: -2.0754042377577204, dphi_k_st: -3.5111675881262983, bias: 2.089050169393626}
      swing_knee: {phi_k_sw: -0.07677260689506889, dphi_k_sw: -0.24547733772804012, bias: 0.10998828707360317}
      stance_ankle: {phi_a_st: -2.495213186396474, dphi_a_st: -0.04251402502576637, bias: -0.41427214340763}
      swing_ankle: {phi_a_sw: -0.2338740620063573, dphi_a_sw: -0.07877228587907271, bias: 0.040730117163049986}
    init:
      upper_body: {phi_b: -0.725017749184978, dphi_b: 0.2430487702919545, bias: 0.34443356306362893}
      inter_leg: {phi_il: 0.03675233617520294, dphi_il: -0.0037476144161184173, bias: -0.08124783747360875}
      stance_knee: {phi_k_st: -0.2410433168690562, dphi_k_st: 0.0230480612327347, bias: 0.5611777626789988}
      swing_knee: {phi_k_sw: -0.1326848279273625, dphi_k_sw: 0.36909272039252305, bias: 0.06803853775428065}
      stance_ankle: {phi_a_st: 0.026571243360140023, dphi_a_st: 0.21709090127625794, bias: 0.21744876671321717}
      swing_ankle: {phi_a_sw: 0.03830020118439741, dphi_a_sw: -0.08006313929506419, bias: 0.08166604668805609}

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
    t_init: 0.3208121355558077
    learning_rates: {upper_body: 0.33517997372318475, inter_leg: 0.09197647179136725, stance_knee: 0.23643829737324357, swing_knee: 0.005079462403281014, stance_ankle: 0.1697538475290632, swing_ankle: 0.11414112747710245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9838958607856778, dphi_b: 0.8117222420210832, bias: 0.42718499771825524}
      inter_leg: {phi_il: -1.6191091851166504, dphi_il: -0.6399467734907833, bias: 0.8429974196529046}
      stance_knee: {phi_k_st: -2.029379292207567, dphi_k_st: -3.5447167691209844, bias: 2.098482171713989}
      swing_knee: {phi_k_sw: -0.06886191008558339, dphi_k_sw: -0.2242674153303465, bias: 0.11486564559059297}
      stance_ankle: {phi_a_st: -2.4731583466658735, dphi_a_st: -0.03526545931353986, bias: -0.4298190294343403}
      swing_ankle: {phi_a_sw: -0.22304430630159766, dphi_a_sw: -0.05682244352313909, bias: 0.04918088260024848}
    init:
      upper_body: {phi_b: -0.7963927667021965, dphi_b: 0.2688364587114422, bias: 0.32712303350926303}
      inter_leg: {phi_il: -0.02510389007261209, dphi_il: 0.02406570748209617, bias: -0.05645855659000217}
      stance_knee: {phi_k_st: -0.2632084225135061, dphi_k_st: 0.14214186666894105, bias: 0.600043366640317}
      swing_knee: {phi_k_sw: -0.10889305565846732, dphi_k_sw: 0.4265721746064934, bias: 0.08782938339823806}
      stance_ankle: {phi_a_st: 0.09076896387637984, dphi_a_st: 0.1338650090181859, bias: 0.1988522656650016}
      swing_ankle: {phi_a_sw: 0.02406593305490271, dphi_a_sw: -0.08207492635571663, bias: 0.1543184553718727}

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
    t_init: 0.38990895555408495
    learning_rates: {upper_body: 0.02217296838787008, inter_leg: 0.11170122299392542, stance_knee: 0.19877576544323672, swing_knee: 0.034369847628804975, stance_ankle: 0.1506972117491956, swing_ankle: 0.026930719452194385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.9845174159777978, dphi_b: 0.8102917870296887, bias: 0.43941347163899463}
      inter_leg: {phi_il: -1.5941223928712367, dphi_il: -0.678506654444253, bias: 0.847120226743232}
      stance_knee: {phi_k_st: -2.047343390851389, dphi_k_st: -3.520749965436043, bias: 2.078194289254626}
      swing_knee: {phi_k_sw: -0.061088566026152966, dphi_k_sw: -0.24125299576885598, bias: 0.1210100115708556}
      stance_ankle: {phi_a_st: -2.4833581131042317, dphi_a_st: -0.06753784384736211, bias: -0.41519653312149185}
      swing_ankle: {phi_a_sw: -0.2316124626333141, dphi_a_sw: -0.07983988889284924, bias: 0.04572522049378481}
    init:
      upper_body: {phi_b: -0.7553529671016987, dphi_b: 0.2529506882147805, bias: 0.2343924825885488}
      inter_leg: {phi_il: -0.0263869506015304, dphi_il: 0.012037591832893886, bias: -0.07378378937440543}
      stance_knee: {phi_k_st: -0.25977115406815593, dphi_k_st: 0.04202576628272059, bias: 0.5557524434271113}
      swing_knee: {phi_k_sw: -0.1183163780910013, dphi_k_sw: 0.3847223616774223, bias: 0.06874605479018116}
      stance_ankle: {phi_a_st: 0.07521667428182338, dphi_a_st: 0.23484000103558753, bias: 0.21675099446420437}
      swing_ankle: {phi_a_sw: 0.05552239937951036, dphi_a_sw: -0.18093545523375693, bias: 0.10516323276356737}

