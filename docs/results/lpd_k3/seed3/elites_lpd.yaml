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
    t_init: 0.9080093837686364
    learning_rates: {upper_body: 0.16792158973285073, inter_leg: 0.012239143259572434, stance_knee: 0.4112047758437737, swing_knee: 0.05926726915436282, stance_ankle: 0.10836965539868335, swing_ankle: 0.22502068124111615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5305168483455833, dphi_b: 3.212412609708912, bias: 1.0675174499150306}
      inter_leg: {phi_il: -2.081401739407331, dphi_il: -1.0097972631613428, bias: 1.2070337355175818}
      stance_knee: {phi_k_st: -1.768262119086821, dphi_k_st: -3.6889983955987553, bias: 1.8162873808991677}
      swing_knee: {phi_k_sw: -0.04316272720506553, dphi_k_sw: -0.31498068737891344, bias: 0.037552065350917783}
      stance_ankle: {phi_a_st: -3.8164533406797987, dphi_a_st: -0.024071495584009856, bias: -0.3993502861421871}
      swing_ankle: {phi_a_sw: -0.7763230926173948, dphi_a_sw: -0.5934380732383435, bias: 0.07006150691811448}
    init:
      upper_body: {phi_b: 0.8841266660688359, dphi_b: 1.3993203316911342, bias: 0.7607692891695321}
      inter_leg: {phi_il: 0.031133393177899933, dphi_il: 0.15275873994471983, bias: 0.04070760684169054}
      stance_knee: {phi_k_st: -0.816253548521488, dphi_k_st: 0.7935644390795209, bias: 1.180417897684276}
      swing_knee: {phi_k_sw: -0.4554976557631114, dphi_k_sw: 0.8900845276972003, bias: 0.5540260802354581}
      stance_ankle: {phi_a_st: 0.6069816595000248, dphi_a_st: -0.8990880978289347, bias: 0.44757780979421335}
      swing_ankle: {phi_a_sw: -0.8714604368103617, dphi_a_sw: 0.035015105240936456, bias: 0.07542280066819912}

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
    t_init: 0.8710440968794425
    learning_rates: {upper_body: 0.03672612116554565, inter_leg: 0.04998797312517251, stance_knee: 0.2881100946334041, swing_knee: 0.05190358849760787, stance_ankle: 0.0723532495918757, swing_ankle: 0.15385964083783019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5443646389020926, dphi_b: 3.2089348748479054, bias: 1.043375326595265}
      inter_leg: {phi_il: -2.096009466402137, dphi_il: -1.0277068994377518, bias: 1.2022390175634647}
      stance_knee: {phi_k_st: -1.7530091252397317, dphi_k_st: -3.6812167079052833, bias: 1.8619177183864335}
      swing_knee: {phi_k_sw: -0.03333035431402257, dphi_k_sw: -0.3037588834690604, bias: 0.052080164496623796}
      stance_ankle: {phi_a_st: -3.7733893970604435, dphi_a_st: -0.07218859907221273, bias: -0.3968926187120922}
      swing_ankle: {phi_a_sw: -0.775858107820546, dphi_a_sw: -0.6258589039837633, bias: 0.08624048516271904}
    init:
      upper_body: {phi_b: 0.8839982996092313, dphi_b: 1.398197881775165, bias: 0.7519466878817376}
      inter_leg: {phi_il: -0.016056435824723575, dphi_il: -0.007518581440160334, bias: 0.01664495824997513}
      stance_knee: {phi_k_st: -0.8673630604947529, dphi_k_st: 0.8029155341189821, bias: 1.231081734244957}
      swing_knee: {phi_k_sw: -0.45883382346602636, dphi_k_sw: 0.9294052437880428, bias: 0.5399117243594278}
      stance_ankle: {phi_a_st: 0.577662990770307, dphi_a_st: -0.890333024979416, bias: 0.4191415889481042}
      swing_ankle: {phi_a_sw: -0.8545120208987381, dphi_a_sw: -0.027244380977224907, bias: 0.0697598239700341}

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
    t_init: 0.8438339829050832
    learning_rates: {upper_body: 0.027697587204034917, inter_leg: 0.11426188981825397, stance_knee: 0.07897731093213478, swing_knee: 0.04087500584465247, stance_ankle: 0.004041011636838939, swing_ankle: 0.1559841910900262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5458651345983487, dphi_b: 3.2370357549826756, bias: 1.08225874542236}
      inter_leg: {phi_il: -2.0647522675114445, dphi_il: -1.0418164504194096, bias: 1.223093392817256}
      stance_knee: {phi_k_st: -1.829582810997246, dphi_k_st: -3.6802724765406767, bias: 1.8528265042732048}
      swing_knee: {phi_k_sw: -0.032395446159716706, dphi_k_sw: -0.3259028783180667, bias: 0.05729445921647468}
      stance_ankle: {phi_a_st: -3.839217461326226, dphi_a_st: -0.02250279401432962, bias: -0.376780543368646}
      swing_ankle: {phi_a_sw: -0.8370804796742198, dphi_a_sw: -0.6120056177313732, bias: 0.12351953249308703}
    init:
      upper_body: {phi_b: 0.8831327206439694, dphi_b: 1.3891477365055198, bias: 0.7545848321789254}
      inter_leg: {phi_il: 0.018606417979784188, dphi_il: 0.16793829304048086, bias: 0.04927398395819832}
      stance_knee: {phi_k_st: -0.945067464121725, dphi_k_st: 0.7968243905238075, bias: 1.2762398434022117}
      swing_knee: {phi_k_sw: -0.4562221162077625, dphi_k_sw: 0.9380653949664393, bias: 0.5420687185360284}
      stance_ankle: {phi_a_st: 0.5887990275712734, dphi_a_st: -0.8684692096836989, bias: 0.39673857584823385}
      swing_ankle: {phi_a_sw: -0.8268521848383436, dphi_a_sw: 0.05817832757616383, bias: 0.09525919956903199}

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
    t_init: 0.9043134784420064
    learning_rates: {upper_body: 0.20366903941863648, inter_leg: 0.01036906144415237, stance_knee: 0.36401584495230316, swing_knee: 0.027487422370655157, stance_ankle: 0.04392012021060288, swing_ankle: 0.015007581156807906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4823882969046527, dphi_b: 3.240281448761584, bias: 1.0368208756792385}
      inter_leg: {phi_il: -2.0556597280565403, dphi_il: -1.0428758746492581, bias: 1.2202650742142445}
      stance_knee: {phi_k_st: -1.804370605780893, dphi_k_st: -3.626803342559078, bias: 1.8439057260561682}
      swing_knee: {phi_k_sw: -0.027837922058086946, dphi_k_sw: -0.33588896686190006, bias: 0.053846637001900455}
      stance_ankle: {phi_a_st: -3.769722759617261, dphi_a_st: -0.03041235216032625, bias: -0.3867973376006178}
      swing_ankle: {phi_a_sw: -0.8385581903569028, dphi_a_sw: -0.6196959559364263, bias: 0.07316253299208059}
    init:
      upper_body: {phi_b: 0.9101003529324113, dphi_b: 1.364013466380745, bias: 0.7409800165486243}
      inter_leg: {phi_il: 0.021513668798369003, dphi_il: 0.16558099144634073, bias: 0.03546010874413628}
      stance_knee: {phi_k_st: -0.9573746981028969, dphi_k_st: 0.7563764813290498, bias: 1.2068738431619923}
      swing_knee: {phi_k_sw: -0.44972762269720234, dphi_k_sw: 0.9187380140223292, bias: 0.5358733565439948}
      stance_ankle: {phi_a_st: 0.5884457348429448, dphi_a_st: -0.8569480527751527, bias: 0.39715204145537164}
      swing_ankle: {phi_a_sw: -0.8263040349367872, dphi_a_sw: 0.04215134942759712, bias: 0.0673956240695632}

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
    t_init: 0.9471786045381053
    learning_rates: {upper_body: 0.031769278488185476, inter_leg: 0.007424925295921175, stance_knee: 0.026598189579390426, swing_knee: 0.04967845224985611, stance_ankle: 0.022775071936761843, swing_ankle: 0.10090612372209713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.549569370283542, dphi_b: 3.230037253325953, bias: 1.0807265204507421}
      inter_leg: {phi_il: -2.144859773031328, dphi_il: -1.049066023538057, bias: 1.2253903595180569}
      stance_knee: {phi_k_st: -1.7526834116996826, dphi_k_st: -3.4944801559585565, bias: 1.8462172876120286}
      swing_knee: {phi_k_sw: -0.03317508143630089, dphi_k_sw: -0.31687347080099565, bias: 0.05963970568604657}
      stance_ankle: {phi_a_st: -3.7874551742112037, dphi_a_st: -0.03548514156646617, bias: -0.37727544853268685}
      swing_ankle: {phi_a_sw: -0.8178994111439769, dphi_a_sw: -0.74057365471944, bias: 0.09220770905793425}
    init:
      upper_body: {phi_b: 0.887349758545699, dphi_b: 1.3956260375371674, bias: 0.7553556857503761}
      inter_leg: {phi_il: 0.016380271182479363, dphi_il: 0.1662860778083933, bias: 0.04408311001499931}
      stance_knee: {phi_k_st: -0.9051838289659159, dphi_k_st: 0.7861999572658765, bias: 1.2694755769613701}
      swing_knee: {phi_k_sw: -0.45834243344804837, dphi_k_sw: 0.9317124761503967, bias: 0.5396322603516341}
      stance_ankle: {phi_a_st: 0.5436738148400724, dphi_a_st: -0.8856555590074998, bias: 0.39704347154472974}
      swing_ankle: {phi_a_sw: -0.8662565989723301, dphi_a_sw: -0.06652943297475218, bias: 0.1092028040790874}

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
    t_init: 0.8800997280843735
    learning_rates: {upper_body: 0.17751308301990254, inter_leg: 0.20680681685395533, stance_knee: 0.15555852450779356, swing_knee: 0.11382315022020446, stance_ankle: 0.04055669113450304, swing_ankle: 0.017237801484771623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.517659789020626, dphi_b: 3.2032312255673956, bias: 1.083676157408315}
      inter_leg: {phi_il: -2.1617520309240623, dphi_il: -1.0167012199643242, bias: 1.2141737103663504}
      stance_knee: {phi_k_st: -1.8229245587583816, dphi_k_st: -3.69656729133836, bias: 1.8242462552506828}
      swing_knee: {phi_k_sw: -0.04530611405918888, dphi_k_sw: -0.3186530906091697, bias: 0.07692214970574451}
      stance_ankle: {phi_a_st: -3.837574200399276, dphi_a_st: -0.03341054439149216, bias: -0.3788660425136826}
      swing_ankle: {phi_a_sw: -0.7341189894824992, dphi_a_sw: -0.6354436694436589, bias: 0.09420401264804018}
    init:
      upper_body: {phi_b: 0.8906509555894083, dphi_b: 1.3793290504034181, bias: 0.7533193905610671}
      inter_leg: {phi_il: 0.06174104867631014, dphi_il: 0.007542164717099952, bias: 0.06313893718333201}
      stance_knee: {phi_k_st: -0.958761694107863, dphi_k_st: 0.8155708016287508, bias: 1.20425088970958}
      swing_knee: {phi_k_sw: -0.4253499691145748, dphi_k_sw: 0.9143265542918113, bias: 0.5529219046324052}
      stance_ankle: {phi_a_st: 0.5899014504992945, dphi_a_st: -0.8927977314772189, bias: 0.4024613395607444}
      swing_ankle: {phi_a_sw: -0.803589574359388, dphi_a_sw: 0.006117608037505351, bias: 0.14087067572522208}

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
    t_init: 0.9234231447723159
    learning_rates: {upper_body: 0.1564699489967277, inter_leg: 0.15457610829810617, stance_knee: 0.14989503859462625, swing_knee: 0.09306557261308684, stance_ankle: 0.11061027386280019, swing_ankle: 0.005426009305121202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5152951176459752, dphi_b: 3.2054523732895186, bias: 1.083910847293464}
      inter_leg: {phi_il: -2.1667444009455656, dphi_il: -1.0173950096523179, bias: 1.21631311953008}
      stance_knee: {phi_k_st: -1.8134123784614848, dphi_k_st: -3.706357144172216, bias: 1.828403886899932}
      swing_knee: {phi_k_sw: -0.043977841441027926, dphi_k_sw: -0.31019028862096576, bias: 0.06889683586717825}
      stance_ankle: {phi_a_st: -3.843820806199457, dphi_a_st: -0.04148644681017658, bias: -0.37603852046613173}
      swing_ankle: {phi_a_sw: -0.7342118646132343, dphi_a_sw: -0.6354842669819288, bias: 0.09396307709867852}
    init:
      upper_body: {phi_b: 0.8803979698311944, dphi_b: 1.3827118357752486, bias: 0.7497213818522035}
      inter_leg: {phi_il: 0.0676365794331202, dphi_il: 0.014265345768816587, bias: 0.08133913025680456}
      stance_knee: {phi_k_st: -0.9585155021745768, dphi_k_st: 0.8200780799171418, bias: 1.2057797879369516}
      swing_knee: {phi_k_sw: -0.43506339074113054, dphi_k_sw: 0.9134162871853355, bias: 0.5600685472907561}
      stance_ankle: {phi_a_st: 0.5906764864804734, dphi_a_st: -0.8931312453931037, bias: 0.40163991995076803}
      swing_ankle: {phi_a_sw: -0.8034118743706122, dphi_a_sw: 0.006069645476739992, bias: 0.14050569506336918}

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
    t_init: 0.9333479604955667
    learning_rates: {upper_body: 0.15112396953733237, inter_leg: 0.2530477123854592, stance_knee: 0.1153900340198794, swing_knee: 0.1560577348582391, stance_ankle: 0.03437757587894038, swing_ankle: 0.03638359428761932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5012601680304174, dphi_b: 3.191273489108849, bias: 1.0268727148674057}
      inter_leg: {phi_il: -2.1609650688015996, dphi_il: -0.9888645945363547, bias: 1.2065787467995137}
      stance_knee: {phi_k_st: -1.8274845538992779, dphi_k_st: -3.694946099798262, bias: 1.8370894055633384}
      swing_knee: {phi_k_sw: -0.05926205184441183, dphi_k_sw: -0.31977808990136486, bias: 0.07048997430698647}
      stance_ankle: {phi_a_st: -3.838851105426237, dphi_a_st: -0.032418984818303194, bias: -0.3833329837999531}
      swing_ankle: {phi_a_sw: -0.8395982559226002, dphi_a_sw: -0.6356700297462035, bias: 0.08944942170311225}
    init:
      upper_body: {phi_b: 0.8953016572061733, dphi_b: 1.383157475937029, bias: 0.7617041212089052}
      inter_leg: {phi_il: 0.03477354131565295, dphi_il: 0.05296675789800913, bias: 0.051592698983157596}
      stance_knee: {phi_k_st: -0.906304912372691, dphi_k_st: 0.8278924888672875, bias: 1.206291763488345}
      swing_knee: {phi_k_sw: -0.42353148503027666, dphi_k_sw: 0.9396946529870767, bias: 0.545626275907099}
      stance_ankle: {phi_a_st: 0.5952287626085095, dphi_a_st: -0.8642817875332518, bias: 0.39748411323723304}
      swing_ankle: {phi_a_sw: -0.8457090884997426, dphi_a_sw: 0.08276551176557363, bias: 0.11074030153008377}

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
    t_init: 0.9611564606749611
    learning_rates: {upper_body: 0.05559760191778089, inter_leg: 0.06073492252680858, stance_knee: 0.014593902836259177, swing_knee: 0.01445962372435446, stance_ankle: 0.03132032836215344, swing_ankle: 0.03354958605318889}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4921960501321117, dphi_b: 3.2054523732895186, bias: 1.0478049824594478}
      inter_leg: {phi_il: -2.1667444009455656, dphi_il: -0.9775602871995338, bias: 1.2179826172575927}
      stance_knee: {phi_k_st: -1.8134123784614848, dphi_k_st: -3.6944338529452003, bias: 1.828403886899932}
      swing_knee: {phi_k_sw: -0.043977841441027926, dphi_k_sw: -0.3228264369299588, bias: 0.05648064455754066}
      stance_ankle: {phi_a_st: -3.843820806199457, dphi_a_st: -0.04148644681017658, bias: -0.381542112775405}
      swing_ankle: {phi_a_sw: -0.7342118646132343, dphi_a_sw: -0.6354842669819288, bias: 0.09564314115677008}
    init:
      upper_body: {phi_b: 0.8870077913746691, dphi_b: 1.3827118357752486, bias: 0.7513481757431109}
      inter_leg: {phi_il: 0.0676365794331202, dphi_il: 0.09290639634116521, bias: 0.042897619695033806}
      stance_knee: {phi_k_st: -0.9585155021745768, dphi_k_st: 0.8187408687688896, bias: 1.2057797879369516}
      swing_knee: {phi_k_sw: -0.43506339074113054, dphi_k_sw: 0.9182551632488543, bias: 0.5306251060782293}
      stance_ankle: {phi_a_st: 0.5906764864804734, dphi_a_st: -0.8931312453931037, bias: 0.39107030033366724}
      swing_ankle: {phi_a_sw: -0.8034118743706122, dphi_a_sw: 0.006069645476739992, bias: 0.10932423015692615}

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
    t_init: 0.8249744223713937
    learning_rates: {upper_body: 0.19630408907465582, inter_leg: 0.2093806138678438, stance_knee: 0.5050994045602335, swing_knee: 0.047090359616890856, stance_ankle: 0.011672125631911463, swing_ankle: 0.03471060203423687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5278892875469232, dphi_b: 3.2063186357788442, bias: 1.0326448337050564}
      inter_leg: {phi_il: -2.1783654896964038, dphi_il: -1.0154571043580025, bias: 1.2168581338753481}
      stance_knee: {phi_k_st: -1.8293322074019485, dphi_k_st: -3.682217541578795, bias: 1.8890176126421092}
      swing_knee: {phi_k_sw: -0.047653083307497526, dphi_k_sw: -0.33173665284475845, bias: 0.055197630507254056}
      stance_ankle: {phi_a_st: -3.8441691160351743, dphi_a_st: -0.01954179204731529, bias: -0.3799745835918925}
      swing_ankle: {phi_a_sw: -0.8028148826006206, dphi_a_sw: -0.638009681963077, bias: 0.09362316259423537}
    init:
      upper_body: {phi_b: 0.8935809346453629, dphi_b: 1.419515578052046, bias: 0.7171807961951949}
      inter_leg: {phi_il: 0.03396380238624791, dphi_il: 0.16428390250101144, bias: 0.06032013647166476}
      stance_knee: {phi_k_st: -0.9109989833957842, dphi_k_st: 0.8010228600878885, bias: 1.237356712966176}
      swing_knee: {phi_k_sw: -0.4403431851058411, dphi_k_sw: 0.9065885144452668, bias: 0.5452660282171519}
      stance_ankle: {phi_a_st: 0.591602877773946, dphi_a_st: -0.8718480251317129, bias: 0.40356702953323353}
      swing_ankle: {phi_a_sw: -0.8808248152035758, dphi_a_sw: 0.01232507111481718, bias: 0.1394424282291207}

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
    t_init: 0.9969076853104994
    learning_rates: {upper_body: 0.042201333835698907, inter_leg: 0.3678044318375606, stance_knee: 0.08099050962011382, swing_knee: 0.038765064915799896, stance_ankle: 0.1052294174453417, swing_ankle: 0.010211604547953411}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4912783112684287, dphi_b: 3.206430894543389, bias: 1.0701212186056375}
      inter_leg: {phi_il: -2.0656344861817, dphi_il: -0.933890617355198, bias: 1.1698672421458716}
      stance_knee: {phi_k_st: -1.8355409678042327, dphi_k_st: -3.6925699146765787, bias: 1.8274673873720908}
      swing_knee: {phi_k_sw: -0.029711958633596082, dphi_k_sw: -0.32725170040892737, bias: 0.05368129170914655}
      stance_ankle: {phi_a_st: -3.851643252543228, dphi_a_st: -0.008613542681273473, bias: -0.3797823205804678}
      swing_ankle: {phi_a_sw: -0.8453518733944768, dphi_a_sw: -0.6223306990190879, bias: 0.117839324166865}
    init:
      upper_body: {phi_b: 0.8786958476621781, dphi_b: 1.3883802509104692, bias: 0.7468165740935191}
      inter_leg: {phi_il: -0.010346905400204005, dphi_il: 0.10647511216755493, bias: 0.032173203143820335}
      stance_knee: {phi_k_st: -0.8885301994694007, dphi_k_st: 0.7810353229394448, bias: 1.1624172339050933}
      swing_knee: {phi_k_sw: -0.45736631240801795, dphi_k_sw: 0.9034202557146723, bias: 0.5410107024832566}
      stance_ankle: {phi_a_st: 0.6064655798807392, dphi_a_st: -0.8486859930988835, bias: 0.39739053246933764}
      swing_ankle: {phi_a_sw: -0.829522393441412, dphi_a_sw: 0.02361985664211557, bias: 0.09421643409262302}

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
    t_init: 1.0174407533575658
    learning_rates: {upper_body: 0.21414854723869128, inter_leg: 0.07708734316987835, stance_knee: 0.21407281583319224, swing_knee: 0.021683720156968758, stance_ankle: 0.02899790354874696, swing_ankle: 0.12690636117556212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5029482517250223, dphi_b: 3.1986204534207543, bias: 1.0764285376599148}
      inter_leg: {phi_il: -2.1568278744818317, dphi_il: -1.0236819750398927, bias: 1.2424554329195292}
      stance_knee: {phi_k_st: -1.8165422306126415, dphi_k_st: -3.680135449402921, bias: 1.8068610338102673}
      swing_knee: {phi_k_sw: -0.036281902378897, dphi_k_sw: -0.30813865157444825, bias: 0.06940737630329112}
      stance_ankle: {phi_a_st: -3.7818385116024977, dphi_a_st: -0.04395612094186074, bias: -0.38221123132961066}
      swing_ankle: {phi_a_sw: -0.7171326464640161, dphi_a_sw: -0.6342069148953627, bias: 0.055970495446855485}
    init:
      upper_body: {phi_b: 0.8882161098958299, dphi_b: 1.3857540516240523, bias: 0.7252551170243859}
      inter_leg: {phi_il: 0.06689641709220541, dphi_il: 0.01002252856634807, bias: 0.05718754641498189}
      stance_knee: {phi_k_st: -0.9573226940963683, dphi_k_st: 0.8098242742086297, bias: 1.2156517121848598}
      swing_knee: {phi_k_sw: -0.4553707470783837, dphi_k_sw: 0.9190387785529807, bias: 0.5615223011164355}
      stance_ankle: {phi_a_st: 0.535869975766541, dphi_a_st: -0.8949841227239694, bias: 0.41704459721732073}
      swing_ankle: {phi_a_sw: -0.787104404673799, dphi_a_sw: 0.000838251193175242, bias: 0.1117328080887536}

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
    t_init: 1.0779331139743777
    learning_rates: {upper_body: 0.0003302562487933619, inter_leg: 0.0797627916451234, stance_knee: 0.00016927792928599084, swing_knee: 0.05049242822414917, stance_ankle: 0.05484678564416842, swing_ankle: 0.1370651988769061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5029311884889953, dphi_b: 3.181912698591084, bias: 1.0713909611085124}
      inter_leg: {phi_il: -2.164338669100448, dphi_il: -1.021643841956283, bias: 1.24143166615827}
      stance_knee: {phi_k_st: -1.795016988443859, dphi_k_st: -3.688569153595283, bias: 1.823736980769668}
      swing_knee: {phi_k_sw: -0.02271148674820642, dphi_k_sw: -0.30690984891727335, bias: 0.06973431853667354}
      stance_ankle: {phi_a_st: -3.835406897107893, dphi_a_st: -0.03666825979074623, bias: -0.37847274479752924}
      swing_ankle: {phi_a_sw: -0.6819991885617197, dphi_a_sw: -0.7191581659108379, bias: 0.09924522070742026}
    init:
      upper_body: {phi_b: 0.8882245491773607, dphi_b: 1.3813427573731514, bias: 0.7521719402501464}
      inter_leg: {phi_il: 0.06064929034851349, dphi_il: 0.01318280336147487, bias: 0.05783095482888794}
      stance_knee: {phi_k_st: -0.8887218626395961, dphi_k_st: 0.838822240743045, bias: 1.1840646400751194}
      swing_knee: {phi_k_sw: -0.42911844973880553, dphi_k_sw: 0.9195159899077181, bias: 0.5625592285726613}
      stance_ankle: {phi_a_st: 0.5865889832496909, dphi_a_st: -0.8945703198299713, bias: 0.40408961891360234}
      swing_ankle: {phi_a_sw: -0.7894060930482858, dphi_a_sw: -0.0674117859823811, bias: 0.13735238527684387}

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
    t_init: 0.9145565755802856
    learning_rates: {upper_body: 0.23395038758592016, inter_leg: 0.13117947247762826, stance_knee: 0.12087614914289699, swing_knee: 0.06517494100644212, stance_ankle: 0.004478731687503415, swing_ankle: 0.0579714571953419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5015972235704238, dphi_b: 3.170699577008813, bias: 1.0493141181818633}
      inter_leg: {phi_il: -2.0985074455448345, dphi_il: -1.0536751961358646, bias: 1.2368889008036485}
      stance_knee: {phi_k_st: -1.7381898779223897, dphi_k_st: -3.69060391866689, bias: 1.820964438948944}
      swing_knee: {phi_k_sw: -0.010297566556978761, dphi_k_sw: -0.3277512009417465, bias: 0.05538750165854511}
      stance_ankle: {phi_a_st: -3.8319976083393614, dphi_a_st: -0.02874931903209954, bias: -0.3805102403778697}
      swing_ankle: {phi_a_sw: -0.8220830379692883, dphi_a_sw: -0.5774766094286119, bias: 0.0752005151421248}
    init:
      upper_body: {phi_b: 0.8802858645248391, dphi_b: 1.3639527886553582, bias: 0.7547831336485563}
      inter_leg: {phi_il: -0.027457097791412255, dphi_il: 0.1754841008294347, bias: 0.030481456228697832}
      stance_knee: {phi_k_st: -0.9880947823052346, dphi_k_st: 0.8325293926129855, bias: 1.1376940446346517}
      swing_knee: {phi_k_sw: -0.44971647499183176, dphi_k_sw: 0.900062048622888, bias: 0.5397339798159929}
      stance_ankle: {phi_a_st: 0.5966196243546834, dphi_a_st: -0.9089596143000237, bias: 0.4059973933396702}
      swing_ankle: {phi_a_sw: -0.8872611328896938, dphi_a_sw: 0.014874470351347037, bias: 0.10193948927162573}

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
    t_init: 0.883330577284302
    learning_rates: {upper_body: 0.2605530987892274, inter_leg: 0.04706020325659734, stance_knee: 0.30175671591302683, swing_knee: 0.032641302138737255, stance_ankle: 0.010793892999941539, swing_ankle: 0.0778224321520391}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.498011123398486, dphi_b: 3.203068213042819, bias: 1.1021954566346879}
      inter_leg: {phi_il: -2.0513017013773305, dphi_il: -1.03114522888591, bias: 1.235871988100839}
      stance_knee: {phi_k_st: -1.779610569337877, dphi_k_st: -3.680975268969389, bias: 1.771886139397782}
      swing_knee: {phi_k_sw: -0.03312720787519669, dphi_k_sw: -0.32428493361552113, bias: 0.06549142696064773}
      stance_ankle: {phi_a_st: -3.7799467311906376, dphi_a_st: -0.04374169480148645, bias: -0.37963539003127317}
      swing_ankle: {phi_a_sw: -0.7347122867905681, dphi_a_sw: -0.6378334907820546, bias: 0.0474637925116727}
    init:
      upper_body: {phi_b: 0.8925249360371884, dphi_b: 1.4433811117179112, bias: 0.722681775366514}
      inter_leg: {phi_il: 0.028006252630944202, dphi_il: -0.005104083536907233, bias: 0.030014093450687566}
      stance_knee: {phi_k_st: -0.9125120577775571, dphi_k_st: 0.8089156626623188, bias: 1.1465987806384912}
      swing_knee: {phi_k_sw: -0.4583134724027048, dphi_k_sw: 0.8975350984770628, bias: 0.543734157503}
      stance_ankle: {phi_a_st: 0.5372512348508529, dphi_a_st: -0.8904313338416534, bias: 0.3914355229102363}
      swing_ankle: {phi_a_sw: -0.8389997399842528, dphi_a_sw: 0.007420383872087721, bias: 0.10818206378082532}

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
    t_init: 0.894668819129792
    learning_rates: {upper_body: 0.23395038758592016, inter_leg: 0.09614999551107122, stance_knee: 0.2678273938833663, swing_knee: 0.06517494100644212, stance_ankle: 0.004478731687503415, swing_ankle: 0.0579714571953419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5015972235704238, dphi_b: 3.170699577008813, bias: 1.040073700557442}
      inter_leg: {phi_il: -2.1713543517625475, dphi_il: -1.0536751961358646, bias: 1.2299710336572618}
      stance_knee: {phi_k_st: -1.828419497573672, dphi_k_st: -3.6736407759524083, bias: 1.8415907651153411}
      swing_knee: {phi_k_sw: -0.010297566556978761, dphi_k_sw: -0.30888991441557123, bias: 0.05538750165854511}
      stance_ankle: {phi_a_st: -3.8319976083393614, dphi_a_st: -0.02874931903209954, bias: -0.3761873456088946}
      swing_ankle: {phi_a_sw: -0.8237304977526403, dphi_a_sw: -0.635331619329734, bias: 0.0752005151421248}
    init:
      upper_body: {phi_b: 0.8802858645248391, dphi_b: 1.3639527886553582, bias: 0.7552272326967719}
      inter_leg: {phi_il: 0.047338383521055336, dphi_il: 0.1754841008294347, bias: 0.025377438071136932}
      stance_knee: {phi_k_st: -0.8777634934884164, dphi_k_st: 0.7816852869845974, bias: 1.1477940597974543}
      swing_knee: {phi_k_sw: -0.44971647499183176, dphi_k_sw: 0.9159154081475579, bias: 0.5397339798159929}
      stance_ankle: {phi_a_st: 0.5966196243546834, dphi_a_st: -0.9089596143000237, bias: 0.3993411948551}
      swing_ankle: {phi_a_sw: -0.8893409329636021, dphi_a_sw: -0.0007760699428048046, bias: 0.10193948927162573}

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
    t_init: 0.8949059071263379
    learning_rates: {upper_body: 0.21794037766506036, inter_leg: 0.2704369314544519, stance_knee: 0.40132506510273225, swing_knee: 0.005740067115835249, stance_ankle: 0.13837373207027193, swing_ankle: 0.24327848779143596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5087524770682375, dphi_b: 3.2228713160038804, bias: 1.049392920863097}
      inter_leg: {phi_il: -2.1592979433882378, dphi_il: -1.0428306572211645, bias: 1.2125326544432318}
      stance_knee: {phi_k_st: -1.7881047864210848, dphi_k_st: -3.6980728934915654, bias: 1.7851920580259522}
      swing_knee: {phi_k_sw: -0.023314891516158617, dphi_k_sw: -0.3085233037680362, bias: 0.06514441894258342}
      stance_ankle: {phi_a_st: -3.8374743219474627, dphi_a_st: -0.03264707289550718, bias: -0.3725387616335584}
      swing_ankle: {phi_a_sw: -0.7203384112306166, dphi_a_sw: -0.6178822924390136, bias: 0.08220269580835365}
    init:
      upper_body: {phi_b: 0.8904237363503668, dphi_b: 1.3930585380165499, bias: 0.6958021967605195}
      inter_leg: {phi_il: -0.014848053290111869, dphi_il: 0.00031671079863883345, bias: 0.02860827795356565}
      stance_knee: {phi_k_st: -0.9285412045057708, dphi_k_st: 0.7934935594500075, bias: 1.2145773068577521}
      swing_knee: {phi_k_sw: -0.42415348694595423, dphi_k_sw: 0.8808945515594746, bias: 0.564724710992676}
      stance_ankle: {phi_a_st: 0.6179175760131941, dphi_a_st: -0.8935968355223646, bias: 0.41278441295316887}
      swing_ankle: {phi_a_sw: -0.8505482898266872, dphi_a_sw: -0.03024393763875083, bias: 0.10165628904440342}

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
    t_init: 0.9630698861326819
    learning_rates: {upper_body: 0.19551561305379273, inter_leg: 0.030510774266719394, stance_knee: 0.21009462143945457, swing_knee: 0.07957794076820311, stance_ankle: 0.09430100743114836, swing_ankle: 0.08514044836357144}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5116038192471937, dphi_b: 3.2038756591353748, bias: 1.0287723575262182}
      inter_leg: {phi_il: -2.1661440739640745, dphi_il: -1.0553792766219379, bias: 1.2397977897197252}
      stance_knee: {phi_k_st: -1.844563580361365, dphi_k_st: -3.6756814939874745, bias: 1.84881266564422}
      swing_knee: {phi_k_sw: -0.008827366772613858, dphi_k_sw: -0.3024903407018212, bias: 0.05468627821023591}
      stance_ankle: {phi_a_st: -3.8027199647187477, dphi_a_st: -0.042977389480112926, bias: -0.3760412799091812}
      swing_ankle: {phi_a_sw: -0.8181431877401031, dphi_a_sw: -0.6361999819094004, bias: 0.07149118564775814}
    init:
      upper_body: {phi_b: 0.8734732269339748, dphi_b: 1.394729594382602, bias: 0.7667275760220028}
      inter_leg: {phi_il: 0.0438844027974519, dphi_il: 0.1749434654737058, bias: 0.009656300897358956}
      stance_knee: {phi_k_st: -0.9501412680134078, dphi_k_st: 0.7656734013684099, bias: 1.1633176510058085}
      swing_knee: {phi_k_sw: -0.45209776275558866, dphi_k_sw: 0.9160330054212908, bias: 0.5342661294000142}
      stance_ankle: {phi_a_st: 0.5968392767521317, dphi_a_st: -0.8836429214930307, bias: 0.39525773083270466}
      swing_ankle: {phi_a_sw: -0.8812362199799282, dphi_a_sw: 0.0009673069682529436, bias: 0.09919645794916683}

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
    t_init: 0.8948791212929386
    learning_rates: {upper_body: 0.031240595428573513, inter_leg: 0.070144687602747, stance_knee: 0.20198549665130927, swing_knee: 0.08143910683425995, stance_ankle: 0.2357440812940512, swing_ankle: 0.1529516243458224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.505955705714355, dphi_b: 3.1885981848751155, bias: 1.040007401647607}
      inter_leg: {phi_il: -2.16663867408786, dphi_il: -1.0348088026748585, bias: 1.230064378423831}
      stance_knee: {phi_k_st: -1.7910072816115206, dphi_k_st: -3.7576767271028615, bias: 1.8231534027272445}
      swing_knee: {phi_k_sw: -0.037066577903889536, dphi_k_sw: -0.3276771849406251, bias: 0.05727253480841496}
      stance_ankle: {phi_a_st: -3.8194216643146484, dphi_a_st: -0.023683918765715732, bias: -0.3781591881001375}
      swing_ankle: {phi_a_sw: -0.825060134206169, dphi_a_sw: -0.7479044267105898, bias: 0.08485261519961583}
    init:
      upper_body: {phi_b: 0.8836669715248163, dphi_b: 1.4373106791317198, bias: 0.755192976629943}
      inter_leg: {phi_il: 0.05932600558585339, dphi_il: -0.007924189189616626, bias: 0.026411870028869047}
      stance_knee: {phi_k_st: -0.9264532399918546, dphi_k_st: 0.8024994156448751, bias: 1.3289028151329534}
      swing_knee: {phi_k_sw: -0.4573464860113387, dphi_k_sw: 0.9217656328656091, bias: 0.5669891055619766}
      stance_ankle: {phi_a_st: 0.6156387041565898, dphi_a_st: -0.8716460505493968, bias: 0.3991763457866208}
      swing_ankle: {phi_a_sw: -0.8881079542389132, dphi_a_sw: -0.03955729348393367, bias: 0.1068559447563826}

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
    t_init: 0.9842132981399498
    learning_rates: {upper_body: 0.014921875366680727, inter_leg: 0.17135745136140126, stance_knee: 0.2076299586339116, swing_knee: 0.10362686611723619, stance_ankle: 0.10173449705382215, swing_ankle: 0.040109626851808904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.515386484144976, dphi_b: 3.2088631894869613, bias: 1.0636821616458023}
      inter_leg: {phi_il: -2.1758251021485404, dphi_il: -1.0231372805100392, bias: 1.2152857514873279}
      stance_knee: {phi_k_st: -1.7541412132539167, dphi_k_st: -3.6316663301416776, bias: 1.856903884277972}
      swing_knee: {phi_k_sw: -0.03166831336121954, dphi_k_sw: -0.30715553728989725, bias: 0.06612324665032239}
      stance_ankle: {phi_a_st: -3.8209939264474264, dphi_a_st: -0.03908105833671244, bias: -0.35699367161474066}
      swing_ankle: {phi_a_sw: -0.6869701705435086, dphi_a_sw: -0.6347481464516347, bias: 0.08567104673622243}
    init:
      upper_body: {phi_b: 0.9085405721545691, dphi_b: 1.4490798500366362, bias: 0.7581654438097625}
      inter_leg: {phi_il: 0.03776715359737065, dphi_il: -0.004212348543690343, bias: 0.03375073256827798}
      stance_knee: {phi_k_st: -0.965816874078797, dphi_k_st: 0.7450436529164269, bias: 1.1708033360067345}
      swing_knee: {phi_k_sw: -0.4299839645605152, dphi_k_sw: 0.9098609029179896, bias: 0.5609460262119349}
      stance_ankle: {phi_a_st: 0.5903695949507856, dphi_a_st: -0.9081991437305516, bias: 0.39998901373312423}
      swing_ankle: {phi_a_sw: -0.7881926513400754, dphi_a_sw: 0.007512354132697551, bias: 0.1071469379392464}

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
    t_init: 0.8659399567582631
    learning_rates: {upper_body: 0.10140281680231017, inter_leg: 0.25722247565899403, stance_knee: 0.36034242249698056, swing_knee: 0.05201558304166635, stance_ankle: 0.2032827025605592, swing_ankle: 0.3036568597811992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5150093560743785, dphi_b: 3.1840089341915796, bias: 1.0457868947669333}
      inter_leg: {phi_il: -2.1016701269823566, dphi_il: -1.0168087369454508, bias: 1.2453331291805652}
      stance_knee: {phi_k_st: -1.8387607783738853, dphi_k_st: -3.6529658789723882, bias: 1.8767695516083418}
      swing_knee: {phi_k_sw: -0.03161586810547534, dphi_k_sw: -0.30611682519698097, bias: 0.050646157642302576}
      stance_ankle: {phi_a_st: -3.7773520755547088, dphi_a_st: -0.02217136544683747, bias: -0.35277729299899296}
      swing_ankle: {phi_a_sw: -0.8219586355404126, dphi_a_sw: -0.6274086731988091, bias: 0.06729421221299926}
    init:
      upper_body: {phi_b: 0.8987001740269304, dphi_b: 1.4336468223002088, bias: 0.7816441426642241}
      inter_leg: {phi_il: -0.011826890631582671, dphi_il: -0.00247192672922012, bias: 0.02960602170544615}
      stance_knee: {phi_k_st: -0.9132976927690836, dphi_k_st: 0.8107865164969408, bias: 1.2919441807877208}
      swing_knee: {phi_k_sw: -0.4528220816300274, dphi_k_sw: 0.9205789109235303, bias: 0.5474931742681008}
      stance_ankle: {phi_a_st: 0.6046751714759165, dphi_a_st: -0.8597848768982664, bias: 0.3705768438019318}
      swing_ankle: {phi_a_sw: -0.8368354885234995, dphi_a_sw: -0.007293595523150809, bias: 0.13231403519471652}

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
    t_init: 1.0010775846477575
    learning_rates: {upper_body: 0.044605120018164406, inter_leg: 0.23785205562997894, stance_knee: 0.03615481846050622, swing_knee: 0.05348831337209855, stance_ankle: 0.3158434331296199, swing_ankle: 0.31457194094467533}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5086093182930078, dphi_b: 3.1920700678834324, bias: 1.0477810647460413}
      inter_leg: {phi_il: -2.189104258962047, dphi_il: -1.045653461833942, bias: 1.2254440657278816}
      stance_knee: {phi_k_st: -1.8049937928980628, dphi_k_st: -3.6903126189045388, bias: 1.8442138826800893}
      swing_knee: {phi_k_sw: -0.018666079108302487, dphi_k_sw: -0.3220485910958393, bias: 0.05868711991156861}
      stance_ankle: {phi_a_st: -3.788757860417782, dphi_a_st: -0.04497521344920762, bias: -0.3579462848290753}
      swing_ankle: {phi_a_sw: -0.791714679778797, dphi_a_sw: -0.6109217726428519, bias: 0.08373909780278481}
    init:
      upper_body: {phi_b: 0.8849415255028634, dphi_b: 1.4424265096641145, bias: 0.7753594433177957}
      inter_leg: {phi_il: 0.05296207174735407, dphi_il: 0.020787469122111546, bias: 0.030129306128001968}
      stance_knee: {phi_k_st: -0.9457570604160186, dphi_k_st: 0.8073861897139101, bias: 1.3131034994237405}
      swing_knee: {phi_k_sw: -0.44138316000030037, dphi_k_sw: 0.9166973047657943, bias: 0.5464447700902624}
      stance_ankle: {phi_a_st: 0.5956997565531169, dphi_a_st: -0.8802526037254114, bias: 0.38631848656097595}
      swing_ankle: {phi_a_sw: -0.8350984814208552, dphi_a_sw: -0.03905077511516027, bias: 0.09073652784155271}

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
    t_init: 0.8694101055660708
    learning_rates: {upper_body: 0.11834944923115331, inter_leg: 0.13183266813407976, stance_knee: 0.272771153768832, swing_knee: 0.043528226310906075, stance_ankle: 0.07227568708040841, swing_ankle: 0.11288702609859036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.516849086617845, dphi_b: 3.1885981848751155, bias: 1.043504014979956}
      inter_leg: {phi_il: -2.1703482185704432, dphi_il: -1.0348088026748585, bias: 1.2432832256233735}
      stance_knee: {phi_k_st: -1.7853932715585845, dphi_k_st: -3.683271889939373, bias: 1.8088363209237273}
      swing_knee: {phi_k_sw: -0.018753681921112743, dphi_k_sw: -0.30542390028658095, bias: 0.06815092922078025}
      stance_ankle: {phi_a_st: -3.773833665398265, dphi_a_st: -0.040892466245360415, bias: -0.3854950339768963}
      swing_ankle: {phi_a_sw: -0.6757932498241894, dphi_a_sw: -0.5568048072049534, bias: 0.10260003798952042}
    init:
      upper_body: {phi_b: 0.8780170159153489, dphi_b: 1.4373106791317198, bias: 0.7326382139354561}
      inter_leg: {phi_il: 0.01149369500446534, dphi_il: -0.007924189189616626, bias: 0.05284421430325944}
      stance_knee: {phi_k_st: -0.9444327307661071, dphi_k_st: 0.7790890373048877, bias: 1.206636725360789}
      swing_knee: {phi_k_sw: -0.4270529811456186, dphi_k_sw: 0.8858246259129304, bias: 0.5573317962445602}
      stance_ankle: {phi_a_st: 0.5168501991878557, dphi_a_st: -0.8864773799656865, bias: 0.3954355534202041}
      swing_ankle: {phi_a_sw: -0.7897137788144831, dphi_a_sw: 0.029670104737836295, bias: 0.12146521220485416}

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
    t_init: 0.7766686570620498
    learning_rates: {upper_body: 0.04109700879189529, inter_leg: 0.04244815582704664, stance_knee: 0.15781289210196575, swing_knee: 0.1234327694787227, stance_ankle: 0.33745999611630745, swing_ankle: 0.15894814164906468}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5146689974702, dphi_b: 3.1945639690277945, bias: 1.0649278250411676}
      inter_leg: {phi_il: -2.1840170416542812, dphi_il: -1.050936911547482, bias: 1.2656041685990733}
      stance_knee: {phi_k_st: -1.78375742057947, dphi_k_st: -3.6822885328174966, bias: 1.8747909145869281}
      swing_knee: {phi_k_sw: -0.02345764048010482, dphi_k_sw: -0.32872289106758595, bias: 0.05595595010850461}
      stance_ankle: {phi_a_st: -3.8082719523280892, dphi_a_st: -0.007823521329905592, bias: -0.3538862843757994}
      swing_ankle: {phi_a_sw: -0.8066045090645986, dphi_a_sw: -0.6798005789589668, bias: 0.09681348519811737}
    init:
      upper_body: {phi_b: 0.9096367197652491, dphi_b: 1.4360040160268295, bias: 0.7593931593848301}
      inter_leg: {phi_il: 0.049341228819425445, dphi_il: 0.00726508094265889, bias: 0.07172709106335376}
      stance_knee: {phi_k_st: -0.9273012111098728, dphi_k_st: 0.7644633379374078, bias: 1.2860402420653518}
      swing_knee: {phi_k_sw: -0.4267082439242557, dphi_k_sw: 0.9236752126267581, bias: 0.5661013773186236}
      stance_ankle: {phi_a_st: 0.5831614333039924, dphi_a_st: -0.9001493075755913, bias: 0.4009712891666512}
      swing_ankle: {phi_a_sw: -0.9128081615239838, dphi_a_sw: 0.018931843999731048, bias: 0.09012006055742088}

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
    t_init: 0.9444116852216881
    learning_rates: {upper_body: 0.1550278818805676, inter_leg: 0.3873702264738293, stance_knee: 0.4383792730752293, swing_knee: 0.12609168399273502, stance_ankle: 0.04223783963892723, swing_ankle: 0.01900384617559384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5353228084604942, dphi_b: 3.1917041988452723, bias: 1.0504549441677329}
      inter_leg: {phi_il: -2.140220343010647, dphi_il: -1.09578890424231, bias: 1.2311711002473318}
      stance_knee: {phi_k_st: -1.8619778369865094, dphi_k_st: -3.6692544100038513, bias: 1.8483257215887314}
      swing_knee: {phi_k_sw: -0.025980548188812423, dphi_k_sw: -0.27845625688833514, bias: 0.06203467624088797}
      stance_ankle: {phi_a_st: -3.826086227874567, dphi_a_st: -0.02208756359881913, bias: -0.3505958241989773}
      swing_ankle: {phi_a_sw: -0.8072645805649592, dphi_a_sw: -0.5675790193872904, bias: 0.06574814209067635}
    init:
      upper_body: {phi_b: 0.9001276953888009, dphi_b: 1.3679330559301355, bias: 0.7392653139594862}
      inter_leg: {phi_il: 0.04195036582767822, dphi_il: 0.0934117014906159, bias: 0.04924906811536413}
      stance_knee: {phi_k_st: -0.9245989983320452, dphi_k_st: 0.8214567018613421, bias: 1.3562200517666507}
      swing_knee: {phi_k_sw: -0.4351040729815991, dphi_k_sw: 0.9015359660888865, bias: 0.5502247775273789}
      stance_ankle: {phi_a_st: 0.5821996807850509, dphi_a_st: -0.8596681730757642, bias: 0.3864815335773684}
      swing_ankle: {phi_a_sw: -0.8937791760678692, dphi_a_sw: 0.016893499745525363, bias: 0.131330140295024}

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
    t_init: 1.0772208435090416
    learning_rates: {upper_body: 0.05060493108028645, inter_leg: 0.41248627703109686, stance_knee: 0.30648960363018707, swing_knee: 0.1476938270688331, stance_ankle: 0.08254332906211848, swing_ankle: 0.05202833809445008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5152435876522548, dphi_b: 3.1972261253818166, bias: 1.0615192349962757}
      inter_leg: {phi_il: -2.2153908922595185, dphi_il: -1.0194510627518993, bias: 1.2538327588837317}
      stance_knee: {phi_k_st: -1.8066253739489757, dphi_k_st: -3.6837035186522606, bias: 1.8372474551305902}
      swing_knee: {phi_k_sw: -0.055143970658471125, dphi_k_sw: -0.31434997871137466, bias: 0.0665195076220325}
      stance_ankle: {phi_a_st: -3.824532320125395, dphi_a_st: -0.034340709560237465, bias: -0.3530887518143059}
      swing_ankle: {phi_a_sw: -0.8410269689954353, dphi_a_sw: -0.5572243002704803, bias: 0.09678650268303904}
    init:
      upper_body: {phi_b: 0.8787532740485731, dphi_b: 1.4426791512793788, bias: 0.7591642606557814}
      inter_leg: {phi_il: 0.03863273679980631, dphi_il: 0.14412802011060497, bias: 0.0702531007503027}
      stance_knee: {phi_k_st: -0.8614773013449081, dphi_k_st: 0.8381219100726299, bias: 1.2864560182510294}
      swing_knee: {phi_k_sw: -0.4229835878828123, dphi_k_sw: 0.902835653461295, bias: 0.5427494853406339}
      stance_ankle: {phi_a_st: 0.5837198853175334, dphi_a_st: -0.8940575275806506, bias: 0.40520480137761633}
      swing_ankle: {phi_a_sw: -0.9065306713351187, dphi_a_sw: 0.027415687478824325, bias: 0.0929157245775129}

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
    t_init: 0.9660107716161773
    learning_rates: {upper_body: 0.09832076287764362, inter_leg: 0.06096313166841151, stance_knee: 0.27372103541861353, swing_knee: 0.21735039249816082, stance_ankle: 0.31344760063844446, swing_ankle: 0.07726234814668595}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.50301275919933, dphi_b: 3.221364648424862, bias: 1.073815117928651}
      inter_leg: {phi_il: -2.092020531930592, dphi_il: -1.0493297882309893, bias: 1.2413279743402217}
      stance_knee: {phi_k_st: -1.8253703381431765, dphi_k_st: -3.6326314579631247, bias: 1.847706685326636}
      swing_knee: {phi_k_sw: -0.034790829263344, dphi_k_sw: -0.3117643376456531, bias: 0.062213591438043364}
      stance_ankle: {phi_a_st: -3.800090175527775, dphi_a_st: -0.02507728409032265, bias: -0.3453589281131371}
      swing_ankle: {phi_a_sw: -0.822321379937769, dphi_a_sw: -0.5800332473090557, bias: 0.08595684897323513}
    init:
      upper_body: {phi_b: 0.8660941562510707, dphi_b: 1.4183144033863608, bias: 0.7164304663204859}
      inter_leg: {phi_il: -0.03101663026036114, dphi_il: 0.006723282501937272, bias: 0.05365276343873314}
      stance_knee: {phi_k_st: -0.9225275525949111, dphi_k_st: 0.8033360418029563, bias: 1.194975766658254}
      swing_knee: {phi_k_sw: -0.4239824519210257, dphi_k_sw: 0.9279701844773596, bias: 0.5394934977170754}
      stance_ankle: {phi_a_st: 0.6143030224745393, dphi_a_st: -0.9115869862803426, bias: 0.36964930643485927}
      swing_ankle: {phi_a_sw: -0.872511017764032, dphi_a_sw: 0.02998418836563535, bias: 0.09007080043608104}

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
    t_init: 0.9466151257810281
    learning_rates: {upper_body: 0.19793332557849294, inter_leg: 0.29696573398229725, stance_knee: 0.11188171224754834, swing_knee: 0.11762749381095436, stance_ankle: 0.12606638471460224, swing_ankle: 0.05974964510383683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.490276358217086, dphi_b: 3.184053583704151, bias: 1.045365810923414}
      inter_leg: {phi_il: -2.097250488613805, dphi_il: -1.0132608967445877, bias: 1.2129744168725762}
      stance_knee: {phi_k_st: -1.7654191625357816, dphi_k_st: -3.668066129994297, bias: 1.8467755116340603}
      swing_knee: {phi_k_sw: -0.012647811747416214, dphi_k_sw: -0.30054476064642055, bias: 0.06504878133595635}
      stance_ankle: {phi_a_st: -3.8087448669898576, dphi_a_st: -0.055865014954800035, bias: -0.34599245984069626}
      swing_ankle: {phi_a_sw: -0.807370057185327, dphi_a_sw: -0.5564965011119045, bias: 0.10841581445198399}
    init:
      upper_body: {phi_b: 0.8789627171172373, dphi_b: 1.4364635325236714, bias: 0.7732043587217019}
      inter_leg: {phi_il: -0.06154735695225458, dphi_il: 0.061632486515112064, bias: 0.060506095175753574}
      stance_knee: {phi_k_st: -0.8837671022746089, dphi_k_st: 0.7633473837947805, bias: 1.1949507751528725}
      swing_knee: {phi_k_sw: -0.44067722368791323, dphi_k_sw: 0.8787224871962908, bias: 0.5359726070355236}
      stance_ankle: {phi_a_st: 0.5848574923021548, dphi_a_st: -0.9062091153404909, bias: 0.37552371600115503}
      swing_ankle: {phi_a_sw: -0.851500835347529, dphi_a_sw: 0.02619292796026255, bias: 0.11667063791281179}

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
    t_init: 0.8501849248394133
    learning_rates: {upper_body: 0.08662025483823427, inter_leg: 0.23834050995275688, stance_knee: 0.030754715026671417, swing_knee: 0.008488118113135832, stance_ankle: 0.3162519871178982, swing_ankle: 0.2277341780313763}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.482114803191748, dphi_b: 3.1990114955125386, bias: 1.0502701602782267}
      inter_leg: {phi_il: -2.1533238512588215, dphi_il: -1.0686714453141783, bias: 1.2264186778235735}
      stance_knee: {phi_k_st: -1.7883303334381608, dphi_k_st: -3.6367146951383362, bias: 1.835773878142269}
      swing_knee: {phi_k_sw: -0.02620180325189927, dphi_k_sw: -0.3216154440768472, bias: 0.06439779416293068}
      stance_ankle: {phi_a_st: -3.804652197912265, dphi_a_st: -0.031509269678575084, bias: -0.39561461959064664}
      swing_ankle: {phi_a_sw: -0.7876253006840133, dphi_a_sw: -0.5541812376023125, bias: 0.11634517900316459}
    init:
      upper_body: {phi_b: 0.8550277786183658, dphi_b: 1.4446264567181533, bias: 0.7261602136037852}
      inter_leg: {phi_il: 0.022753920975306194, dphi_il: 0.056932720870693246, bias: 0.007252750522644531}
      stance_knee: {phi_k_st: -0.9160269531837139, dphi_k_st: 0.8013243320155615, bias: 1.3263036784489124}
      swing_knee: {phi_k_sw: -0.4283388426440246, dphi_k_sw: 0.9165269854730843, bias: 0.5071671825143257}
      stance_ankle: {phi_a_st: 0.5968266710426353, dphi_a_st: -0.9193178930794415, bias: 0.33090174523779714}
      swing_ankle: {phi_a_sw: -0.8635840951130576, dphi_a_sw: 0.02184871070329194, bias: 0.09479021787520277}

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
    t_init: 0.8804480391769434
    learning_rates: {upper_body: 0.020540653710925644, inter_leg: 0.1478312296019273, stance_knee: 0.09566096082187762, swing_knee: 0.18098007724677706, stance_ankle: 0.34050590339146974, swing_ankle: 0.28159077272711885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5069315282658209, dphi_b: 3.2017122163351406, bias: 1.0375183384324755}
      inter_leg: {phi_il: -2.2068026170678534, dphi_il: -1.0713275485389866, bias: 1.251520915609579}
      stance_knee: {phi_k_st: -1.7905651520366967, dphi_k_st: -3.675711431909329, bias: 1.828771265813212}
      swing_knee: {phi_k_sw: -0.024991467410084043, dphi_k_sw: -0.3078477921985042, bias: 0.06370032691109197}
      stance_ankle: {phi_a_st: -3.7786559130562676, dphi_a_st: -0.048395978487618715, bias: -0.377408529424717}
      swing_ankle: {phi_a_sw: -0.7903682139575438, dphi_a_sw: -0.5420587228039131, bias: 0.13697051469000046}
    init:
      upper_body: {phi_b: 0.8743632214914155, dphi_b: 1.4496174981989283, bias: 0.7144059920530413}
      inter_leg: {phi_il: 0.023213559352490844, dphi_il: -0.004972570874995467, bias: 0.07835429259870177}
      stance_knee: {phi_k_st: -0.8399547701907035, dphi_k_st: 0.7729909618569817, bias: 1.2264718628371767}
      swing_knee: {phi_k_sw: -0.4366254560258961, dphi_k_sw: 0.924064059817419, bias: 0.5229070316392577}
      stance_ankle: {phi_a_st: 0.6388683200157109, dphi_a_st: -0.7972787787670889, bias: 0.33157252843153645}
      swing_ankle: {phi_a_sw: -0.7770420484584388, dphi_a_sw: 0.047849379088874266, bias: 0.08201666537994366}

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
    t_init: 0.96949678862006
    learning_rates: {upper_body: 0.027569658730981765, inter_leg: 0.0210460026689087, stance_knee: 0.10973182685004029, swing_knee: 0.09509636861738904, stance_ankle: 0.5363715349197185, swing_ankle: 0.42632957956700135}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5143726395691552, dphi_b: 3.1877184914901293, bias: 1.0452592378256773}
      inter_leg: {phi_il: -2.141919679405192, dphi_il: -1.0223546672889825, bias: 1.2305631226632734}
      stance_knee: {phi_k_st: -1.7611493010349357, dphi_k_st: -3.652561297568559, bias: 1.811361488877897}
      swing_knee: {phi_k_sw: -0.04542535710895653, dphi_k_sw: -0.31620404490533893, bias: 0.042678182434169216}
      stance_ankle: {phi_a_st: -3.791040820428939, dphi_a_st: -0.015755861777267594, bias: -0.3924002877110116}
      swing_ankle: {phi_a_sw: -0.7310430794501236, dphi_a_sw: -0.5495198166624417, bias: 0.10914546910036818}
    init:
      upper_body: {phi_b: 0.889142779143958, dphi_b: 1.432914684424536, bias: 0.7303101538091106}
      inter_leg: {phi_il: -0.0043798030411653435, dphi_il: 0.05263422780506855, bias: 0.011111669417171581}
      stance_knee: {phi_k_st: -0.9041742962896766, dphi_k_st: 0.7512686619371516, bias: 1.3416791038869644}
      swing_knee: {phi_k_sw: -0.44756922987754366, dphi_k_sw: 0.859215374273891, bias: 0.5125538987784715}
      stance_ankle: {phi_a_st: 0.5998632943481818, dphi_a_st: -0.8817024383466795, bias: 0.33170932513796936}
      swing_ankle: {phi_a_sw: -0.8263514745834213, dphi_a_sw: 0.03564250012479705, bias: 0.06642063822573607}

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
    t_init: 0.9721994662438807
    learning_rates: {upper_body: 0.15383455298636464, inter_leg: 0.15947064227094634, stance_knee: 0.3714846003334621, swing_knee: 0.1501536436309666, stance_ankle: 0.255190972593982, swing_ankle: 0.033758270306899374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5110751609709943, dphi_b: 3.1944181231090543, bias: 1.0387469733956154}
      inter_leg: {phi_il: -2.1653985646436826, dphi_il: -1.063637312364858, bias: 1.2373842137986362}
      stance_knee: {phi_k_st: -1.772958861393534, dphi_k_st: -3.6379018472737465, bias: 1.8427963911163951}
      swing_knee: {phi_k_sw: -0.002380104846499976, dphi_k_sw: -0.30702150183112886, bias: 0.049151534389697764}
      stance_ankle: {phi_a_st: -3.8183602849520972, dphi_a_st: -0.03164297131170377, bias: -0.35625457512095327}
      swing_ankle: {phi_a_sw: -0.7265598622298414, dphi_a_sw: -0.6211692724645466, bias: 0.15284013390574636}
    init:
      upper_body: {phi_b: 0.8913075658953762, dphi_b: 1.461180939764841, bias: 0.7516984171060263}
      inter_leg: {phi_il: 0.049580871966009264, dphi_il: -0.004001184365938049, bias: 0.005894972959311276}
      stance_knee: {phi_k_st: -0.9101755133962703, dphi_k_st: 0.735768147650046, bias: 1.2094842920836497}
      swing_knee: {phi_k_sw: -0.43474777679920945, dphi_k_sw: 0.9188854200388176, bias: 0.5006506448893835}
      stance_ankle: {phi_a_st: 0.5764776302202815, dphi_a_st: -0.93658331320013, bias: 0.41675731315395986}
      swing_ankle: {phi_a_sw: -0.8340755131032211, dphi_a_sw: -0.003873945560932145, bias: 0.10984781431511427}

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
    t_init: 1.0002174761538587
    learning_rates: {upper_body: 0.3583455672904335, inter_leg: 0.6003205234831789, stance_knee: 0.3843101970651228, swing_knee: 0.25469140808110635, stance_ankle: 0.18907934195971987, swing_ankle: 0.052119628896550155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5237778276925884, dphi_b: 3.1706449569559365, bias: 1.019000739584566}
      inter_leg: {phi_il: -2.0912716070346637, dphi_il: -1.0738750434165396, bias: 1.1949207536086068}
      stance_knee: {phi_k_st: -1.8077518296350013, dphi_k_st: -3.646041844440444, bias: 1.8597539143261308}
      swing_knee: {phi_k_sw: -0.05711289487259562, dphi_k_sw: -0.3127882920049424, bias: 0.06322276683808707}
      stance_ankle: {phi_a_st: -3.8359811055331967, dphi_a_st: -0.018146297170350958, bias: -0.2886006871975595}
      swing_ankle: {phi_a_sw: -0.7854529363748687, dphi_a_sw: -0.5603909125856295, bias: 0.09815876090312523}
    init:
      upper_body: {phi_b: 0.8492520066968299, dphi_b: 1.3722383578266302, bias: 0.806394954594145}
      inter_leg: {phi_il: -0.04515841806644471, dphi_il: 0.020612284720113665, bias: 0.06304456559141026}
      stance_knee: {phi_k_st: -0.8467969541649577, dphi_k_st: 0.7828140833477454, bias: 1.1936952373863359}
      swing_knee: {phi_k_sw: -0.44613185231495006, dphi_k_sw: 0.8878115925999192, bias: 0.5255992336006361}
      stance_ankle: {phi_a_st: 0.5656323463561985, dphi_a_st: -0.9233335823931337, bias: 0.4130891323160628}
      swing_ankle: {phi_a_sw: -0.8382490676578644, dphi_a_sw: 0.02462572734187664, bias: 0.08452315195812546}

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
    t_init: 1.0491662158176385
    learning_rates: {upper_body: 0.03757074833776144, inter_leg: 0.34001693665836635, stance_knee: 0.20878846241849675, swing_knee: 0.017899470558932942, stance_ankle: 0.16741677053655504, swing_ankle: 0.15927099560113395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5156355235203127, dphi_b: 3.177482915767254, bias: 1.020453158669557}
      inter_leg: {phi_il: -2.2258763316781525, dphi_il: -1.0641147805372655, bias: 1.2695018503961437}
      stance_knee: {phi_k_st: -1.7874664173483594, dphi_k_st: -3.6019151624710983, bias: 1.8302293790911146}
      swing_knee: {phi_k_sw: -0.025672486127193795, dphi_k_sw: -0.29431777713546703, bias: 0.0550232008829778}
      stance_ankle: {phi_a_st: -3.767267241101088, dphi_a_st: -0.0669651176247693, bias: -0.3668256332033547}
      swing_ankle: {phi_a_sw: -0.8551894745844321, dphi_a_sw: -0.5944842646074933, bias: 0.09093921575468272}
    init:
      upper_body: {phi_b: 0.8764689920374991, dphi_b: 1.4459745462527724, bias: 0.745557724295829}
      inter_leg: {phi_il: 0.06761961952998506, dphi_il: 0.026541650343555906, bias: 0.09330385232883248}
      stance_knee: {phi_k_st: -0.8407330573809988, dphi_k_st: 0.7834856535467624, bias: 1.2305327351532254}
      swing_knee: {phi_k_sw: -0.4423761214333384, dphi_k_sw: 0.8862225293151458, bias: 0.5550649920945259}
      stance_ankle: {phi_a_st: 0.6132597974249868, dphi_a_st: -0.896572425457907, bias: 0.3876577599941355}
      swing_ankle: {phi_a_sw: -0.8751876236876246, dphi_a_sw: 0.0008578990331759133, bias: 0.10935540778860735}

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
    t_init: 0.9567767462049235
    learning_rates: {upper_body: 0.12993717080819275, inter_leg: 0.4193766235273937, stance_knee: 0.035756206273737115, swing_knee: 0.04659515825193366, stance_ankle: 0.1322426022853086, swing_ankle: 0.3113038055935127}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4985742616179276, dphi_b: 3.1829624162074914, bias: 1.0519602127467838}
      inter_leg: {phi_il: -2.1925104874106762, dphi_il: -1.0582916156737383, bias: 1.2668828953442641}
      stance_knee: {phi_k_st: -1.7586053935803714, dphi_k_st: -3.6455130051936697, bias: 1.8479829758679631}
      swing_knee: {phi_k_sw: -0.03975391604001256, dphi_k_sw: -0.3188832655229379, bias: 0.059896188123547925}
      stance_ankle: {phi_a_st: -3.795551507528601, dphi_a_st: -0.04423342756277532, bias: -0.3500763699744086}
      swing_ankle: {phi_a_sw: -0.7614582198426372, dphi_a_sw: -0.5762982481738581, bias: 0.10484231432945237}
    init:
      upper_body: {phi_b: 0.90379723752715, dphi_b: 1.4584846869534465, bias: 0.7271703593493228}
      inter_leg: {phi_il: 0.029147255479122593, dphi_il: 0.0006072411996319764, bias: 0.11611123649204377}
      stance_knee: {phi_k_st: -0.8884044501905325, dphi_k_st: 0.754182533898439, bias: 1.2343600131502892}
      swing_knee: {phi_k_sw: -0.4245063052000483, dphi_k_sw: 0.917279679071589, bias: 0.560707196483178}
      stance_ankle: {phi_a_st: 0.577750998090791, dphi_a_st: -0.9257654355923235, bias: 0.4165147848785001}
      swing_ankle: {phi_a_sw: -0.8125844031865047, dphi_a_sw: 0.05339203565044765, bias: 0.06163046166210755}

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
    t_init: 1.1311755606267533
    learning_rates: {upper_body: 0.005402256266293544, inter_leg: 0.17967832917944487, stance_knee: 0.32852085143385834, swing_knee: 0.025276342082775047, stance_ankle: 0.22115521828408316, swing_ankle: 0.3737681883962766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5011676047726037, dphi_b: 3.183730652947155, bias: 1.0377085396271517}
      inter_leg: {phi_il: -2.1340479133936223, dphi_il: -1.0617176889153288, bias: 1.2700227819067613}
      stance_knee: {phi_k_st: -1.7869183662731338, dphi_k_st: -3.647591639501899, bias: 1.8395288179672378}
      swing_knee: {phi_k_sw: -0.03740709352464028, dphi_k_sw: -0.2960961318386777, bias: 0.05737128270534682}
      stance_ankle: {phi_a_st: -3.769836517294811, dphi_a_st: -0.014528432756338725, bias: -0.36641254656326083}
      swing_ankle: {phi_a_sw: -0.8416897003359565, dphi_a_sw: -0.5142140135600114, bias: 0.12457600790806297}
    init:
      upper_body: {phi_b: 0.8835559962267421, dphi_b: 1.4317409979139364, bias: 0.7346830427425366}
      inter_leg: {phi_il: -0.029802301714759546, dphi_il: 0.023792280686231043, bias: 0.07247962000032553}
      stance_knee: {phi_k_st: -0.8905829547376044, dphi_k_st: 0.7649869874485887, bias: 1.311887965162247}
      swing_knee: {phi_k_sw: -0.43483275254541737, dphi_k_sw: 0.8561570489923451, bias: 0.5553035423876481}
      stance_ankle: {phi_a_st: 0.5727478271615704, dphi_a_st: -0.8800193627789952, bias: 0.4603602707699645}
      swing_ankle: {phi_a_sw: -0.9193100904189467, dphi_a_sw: 0.08832068179832762, bias: 0.11735736130447792}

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
    t_init: 0.9567767462049235
    learning_rates: {upper_body: 0.02771145016242444, inter_leg: 0.0938338034934394, stance_knee: 0.035756206273737115, swing_knee: 0.04659515825193366, stance_ankle: 0.1322426022853086, swing_ankle: 0.3113038055935127}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.531921121564735, dphi_b: 3.1829624162074914, bias: 1.0519602127467838}
      inter_leg: {phi_il: -2.158000617839317, dphi_il: -1.0582916156737383, bias: 1.2668828953442641}
      stance_knee: {phi_k_st: -1.7586053935803714, dphi_k_st: -3.6455130051936697, bias: 1.8172943032100168}
      swing_knee: {phi_k_sw: -0.03975391604001256, dphi_k_sw: -0.3011034955938445, bias: 0.06752801457284707}
      stance_ankle: {phi_a_st: -3.795551507528601, dphi_a_st: -0.05361023786346062, bias: -0.3500763699744086}
      swing_ankle: {phi_a_sw: -0.7355120414153836, dphi_a_sw: -0.5762982481738581, bias: 0.10484231432945237}
    init:
      upper_body: {phi_b: 0.8886115920761272, dphi_b: 1.4584846869534465, bias: 0.7271703593493228}
      inter_leg: {phi_il: 0.050740797609655434, dphi_il: 0.0006072411996319764, bias: 0.11611123649204377}
      stance_knee: {phi_k_st: -0.8884044501905325, dphi_k_st: 0.754182533898439, bias: 1.3382678937508363}
      swing_knee: {phi_k_sw: -0.4245063052000483, dphi_k_sw: 0.8516922319575226, bias: 0.5804904315333328}
      stance_ankle: {phi_a_st: 0.577750998090791, dphi_a_st: -0.9019360853419448, bias: 0.4165147848785001}
      swing_ankle: {phi_a_sw: -0.8319735414066126, dphi_a_sw: 0.05339203565044765, bias: 0.06163046166210755}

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
    t_init: 0.850125356436037
    learning_rates: {upper_body: 0.21963819998819772, inter_leg: 0.4189732783196598, stance_knee: 0.05821589241177971, swing_knee: 0.16749793039961525, stance_ankle: 0.31572654575527787, swing_ankle: 0.11871661141967475}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5098294796488756, dphi_b: 3.1903579784003315, bias: 1.023342701612718}
      inter_leg: {phi_il: -2.203719746304421, dphi_il: -1.0637604401116059, bias: 1.2735647111173427}
      stance_knee: {phi_k_st: -1.7879971497771296, dphi_k_st: -3.641181344801111, bias: 1.815815437827716}
      swing_knee: {phi_k_sw: -0.0399725126150055, dphi_k_sw: -0.27999575797578824, bias: 0.061573994259486585}
      stance_ankle: {phi_a_st: -3.739018909635566, dphi_a_st: -0.010296660490741964, bias: -0.332019297226345}
      swing_ankle: {phi_a_sw: -0.8725995261715561, dphi_a_sw: -0.5317779572444109, bias: 0.10225978614637084}
    init:
      upper_body: {phi_b: 0.8559957754139647, dphi_b: 1.453419252091869, bias: 0.7150593470214677}
      inter_leg: {phi_il: 0.009601750522743265, dphi_il: -0.015050787745515128, bias: 0.05891676200747523}
      stance_knee: {phi_k_st: -0.8945314769450494, dphi_k_st: 0.822985723596066, bias: 1.3318010724515212}
      swing_knee: {phi_k_sw: -0.42371877732253094, dphi_k_sw: 0.9521200879524708, bias: 0.5380234906365335}
      stance_ankle: {phi_a_st: 0.6205063057215333, dphi_a_st: -0.9193420650689268, bias: 0.434721849219953}
      swing_ankle: {phi_a_sw: -0.8466465532785412, dphi_a_sw: 0.014205058834710203, bias: 0.10152088853706938}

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
    t_init: 1.04536499416545
    learning_rates: {upper_body: 0.03237416673290257, inter_leg: 0.43307823866855694, stance_knee: 0.30732373110359595, swing_knee: 0.08504690139246895, stance_ankle: 0.22641319692309628, swing_ankle: 0.40131348738893335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5155951117200857, dphi_b: 3.1849174329972003, bias: 1.0265190735854524}
      inter_leg: {phi_il: -2.2697678044089504, dphi_il: -1.0673303337240756, bias: 1.283383414981024}
      stance_knee: {phi_k_st: -1.7731075328038046, dphi_k_st: -3.663586228010268, bias: 1.82574714753623}
      swing_knee: {phi_k_sw: -0.03212528882315649, dphi_k_sw: -0.2817973520067749, bias: 0.0644261047518432}
      stance_ankle: {phi_a_st: -3.7689487312898775, dphi_a_st: -0.07943140236984636, bias: -0.3509032230723756}
      swing_ankle: {phi_a_sw: -0.8386316081049633, dphi_a_sw: -0.5396756600248329, bias: 0.13880871194968591}
    init:
      upper_body: {phi_b: 0.8773783044222325, dphi_b: 1.367129228957401, bias: 0.7568048837996277}
      inter_leg: {phi_il: -0.03857634562850166, dphi_il: -0.012161407110422493, bias: 0.05908817413249927}
      stance_knee: {phi_k_st: -0.8786793035021581, dphi_k_st: 0.7847368692554616, bias: 1.2490204751211087}
      swing_knee: {phi_k_sw: -0.4454821868954053, dphi_k_sw: 0.9131801183976026, bias: 0.5334613379221914}
      stance_ankle: {phi_a_st: 0.5216482532527198, dphi_a_st: -0.8909551211716579, bias: 0.4967816316853334}
      swing_ankle: {phi_a_sw: -0.8409013216881165, dphi_a_sw: 0.046033409941410766, bias: 0.12320530664224101}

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
    t_init: 1.0616436783649155
    learning_rates: {upper_body: 0.12528609629244497, inter_leg: 0.17967832917944487, stance_knee: 0.2761441374637938, swing_knee: 0.08104405737138373, stance_ankle: 0.010190662950178925, swing_ankle: 0.3245643372558374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5325047299783907, dphi_b: 3.205036342727866, bias: 1.048856107684451}
      inter_leg: {phi_il: -2.19353551096043, dphi_il: -1.0807562240909339, bias: 1.2361112822970963}
      stance_knee: {phi_k_st: -1.7869183662731338, dphi_k_st: -3.670496179935368, bias: 1.769866067047276}
      swing_knee: {phi_k_sw: -0.058417088822436423, dphi_k_sw: -0.2960961318386777, bias: 0.07041116988680879}
      stance_ankle: {phi_a_st: -3.7889898240360314, dphi_a_st: -0.04792540018846084, bias: -0.31765147310660563}
      swing_ankle: {phi_a_sw: -0.8148799381167384, dphi_a_sw: -0.5142140135600114, bias: 0.07843549207671616}
    init:
      upper_body: {phi_b: 0.8834124006084011, dphi_b: 1.4752326291791376, bias: 0.7237320277871406}
      inter_leg: {phi_il: 0.014612391026322877, dphi_il: 0.006249524782819427, bias: 0.11622933481133572}
      stance_knee: {phi_k_st: -0.8905829547376044, dphi_k_st: 0.8083861875847713, bias: 1.2343599699601844}
      swing_knee: {phi_k_sw: -0.41658589417686964, dphi_k_sw: 0.8561570489923451, bias: 0.5840797859979981}
      stance_ankle: {phi_a_st: 0.5801377526641258, dphi_a_st: -0.8512288795506661, bias: 0.39937841454603257}
      swing_ankle: {phi_a_sw: -0.8306739108414948, dphi_a_sw: 0.08832068179832762, bias: 0.04382639595852114}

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
    t_init: 0.9305844955151197
    learning_rates: {upper_body: 0.024986448478207912, inter_leg: 0.13513517688595422, stance_knee: 0.3592573263762239, swing_knee: 0.10001409769131678, stance_ankle: 0.18788865353879022, swing_ankle: 0.39994488119386745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5152616772103638, dphi_b: 3.185091362674356, bias: 1.009493273001901}
      inter_leg: {phi_il: -2.2673586640450765, dphi_il: -1.0798525102054193, bias: 1.2187830662508239}
      stance_knee: {phi_k_st: -1.74546882513255, dphi_k_st: -3.66919268735019, bias: 1.8292291865926809}
      swing_knee: {phi_k_sw: -0.026328281710079483, dphi_k_sw: -0.2816553248442789, bias: 0.06331703337678365}
      stance_ankle: {phi_a_st: -3.7810515204376838, dphi_a_st: -0.06627964898099716, bias: -0.39453915239351267}
      swing_ankle: {phi_a_sw: -0.8407309936206303, dphi_a_sw: -0.5793661017516635, bias: 0.11518597820616215}
    init:
      upper_body: {phi_b: 0.8779726769172737, dphi_b: 1.3680270449404865, bias: 0.7336569141542436}
      inter_leg: {phi_il: -0.026873683408991857, dphi_il: 0.03752273607976749, bias: 0.0684700101560373}
      stance_knee: {phi_k_st: -0.8886430088442138, dphi_k_st: 0.7630851839076519, bias: 1.2683670869211194}
      swing_knee: {phi_k_sw: -0.43906442800507556, dphi_k_sw: 0.912996616637739, bias: 0.5341079884077683}
      stance_ankle: {phi_a_st: 0.6342212814401617, dphi_a_st: -0.9016610782783627, bias: 0.4189209122550635}
      swing_ankle: {phi_a_sw: -0.8429292011049851, dphi_a_sw: 0.05099553622396081, bias: 0.13244541657709347}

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
    t_init: 0.9660482786280058
    learning_rates: {upper_body: 0.1940067432233034, inter_leg: 0.4862893545253898, stance_knee: 0.0434210436457986, swing_knee: 0.062148428362225824, stance_ankle: 0.27561749079207065, swing_ankle: 0.4422656652350004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5205413433615982, dphi_b: 3.18791045779804, bias: 1.037913806562133}
      inter_leg: {phi_il: -2.178085314093079, dphi_il: -1.060310297084875, bias: 1.2027166210048186}
      stance_knee: {phi_k_st: -1.7770872271761622, dphi_k_st: -3.6646954274394896, bias: 1.8209183507861197}
      swing_knee: {phi_k_sw: -0.03418893054177628, dphi_k_sw: -0.30624395378512, bias: 0.0577240260515857}
      stance_ankle: {phi_a_st: -3.7898498053584317, dphi_a_st: -0.05037092312322512, bias: -0.3729231790078021}
      swing_ankle: {phi_a_sw: -0.6487905177931386, dphi_a_sw: -0.5528179065305157, bias: 0.08377232895405826}
    init:
      upper_body: {phi_b: 0.8892624478600744, dphi_b: 1.4525377065682392, bias: 0.7413043681628172}
      inter_leg: {phi_il: 0.057131182277281485, dphi_il: -0.036561030037759075, bias: 0.13889460716103152}
      stance_knee: {phi_k_st: -0.8741219785566977, dphi_k_st: 0.7853430937768688, bias: 1.3344095520748789}
      swing_knee: {phi_k_sw: -0.4246569452280225, dphi_k_sw: 0.8585703926689779, bias: 0.5289753403668567}
      stance_ankle: {phi_a_st: 0.5811892687226324, dphi_a_st: -0.8975127703186436, bias: 0.5054013865391966}
      swing_ankle: {phi_a_sw: -0.8412912752640263, dphi_a_sw: 0.07202903058232288, bias: 0.18962554369185808}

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
    t_init: 0.9708553004636038
    learning_rates: {upper_body: 0.034484849945005724, inter_leg: 0.09378024371080966, stance_knee: 0.10867568430520183, swing_knee: 0.10933507266885284, stance_ankle: 0.1780583513718642, swing_ankle: 0.01013691163620093}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.498341838195141, dphi_b: 3.1860499326348033, bias: 1.0551000485829702}
      inter_leg: {phi_il: -2.1397800100930056, dphi_il: -1.0713633897428767, bias: 1.2782064492149747}
      stance_knee: {phi_k_st: -1.7926686574859625, dphi_k_st: -3.6695556503964246, bias: 1.8419712541691584}
      swing_knee: {phi_k_sw: -0.03339552466663524, dphi_k_sw: -0.34130390156498136, bias: 0.057135634009128494}
      stance_ankle: {phi_a_st: -3.761433509477496, dphi_a_st: 0.007605749966001937, bias: -0.34212983748614634}
      swing_ankle: {phi_a_sw: -0.7457723510618277, dphi_a_sw: -0.5741300248998953, bias: 0.09761236283258437}
    init:
      upper_body: {phi_b: 0.8970387782968953, dphi_b: 1.4588715750661203, bias: 0.7406751628027431}
      inter_leg: {phi_il: 0.04729418029390034, dphi_il: -0.004125624571185848, bias: 0.03490091466554756}
      stance_knee: {phi_k_st: -0.8968004228583294, dphi_k_st: 0.7550154118993089, bias: 1.4011367150864054}
      swing_knee: {phi_k_sw: -0.46176935012080417, dphi_k_sw: 0.9288810426858203, bias: 0.5464247378596893}
      stance_ankle: {phi_a_st: 0.5084760177305467, dphi_a_st: -0.870557583759381, bias: 0.4884595958822696}
      swing_ankle: {phi_a_sw: -0.8423591187758751, dphi_a_sw: 0.04997776232869751, bias: 0.11117778950058055}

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
    t_init: 0.9440977869633671
    learning_rates: {upper_body: 0.02361238238278683, inter_leg: 0.2989174025482167, stance_knee: 0.14753615420297572, swing_knee: 0.05229619203483352, stance_ankle: 0.022372041537432257, swing_ankle: 0.4548475661632043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.49857327880794, dphi_b: 3.1843086411294146, bias: 1.0522458372641332}
      inter_leg: {phi_il: -2.1607590142169526, dphi_il: -1.0639682111641318, bias: 1.2641879437025925}
      stance_knee: {phi_k_st: -1.7511318114122323, dphi_k_st: -3.662380119907161, bias: 1.8350157137412213}
      swing_knee: {phi_k_sw: -0.034201236841076565, dphi_k_sw: -0.33773292379088543, bias: 0.05898952609227563}
      stance_ankle: {phi_a_st: -3.766294238177585, dphi_a_st: -0.0161563681039633, bias: -0.3450670891562278}
      swing_ankle: {phi_a_sw: -0.7013445643037031, dphi_a_sw: -0.5697094296450532, bias: 0.07509472613444858}
    init:
      upper_body: {phi_b: 0.9013743417955783, dphi_b: 1.4586788200292047, bias: 0.7278369424434015}
      inter_leg: {phi_il: 0.03863833448456251, dphi_il: 0.019232253322474146, bias: -0.04413896917625185}
      stance_knee: {phi_k_st: -0.8854867292197544, dphi_k_st: 0.7558815286860603, bias: 1.3818333074280773}
      swing_knee: {phi_k_sw: -0.4549913824021134, dphi_k_sw: 0.928578665488382, bias: 0.547550249006968}
      stance_ankle: {phi_a_st: 0.5115115411052119, dphi_a_st: -0.9382816102907199, bias: 0.4379709102806238}
      swing_ankle: {phi_a_sw: -0.84622863193354, dphi_a_sw: 0.07586480277310342, bias: 0.05793459260989266}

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
    t_init: 0.8591210039486601
    learning_rates: {upper_body: 0.08006025980413285, inter_leg: 0.511704260430693, stance_knee: 0.11079692176070086, swing_knee: 0.1581082527587042, stance_ankle: 0.025968709430265982, swing_ankle: 0.23799585270098086}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5265140986549917, dphi_b: 3.1836357984740955, bias: 1.022152365130236}
      inter_leg: {phi_il: -2.1160991376378306, dphi_il: -1.0219614337363638, bias: 1.2085610033601968}
      stance_knee: {phi_k_st: -1.792611630253399, dphi_k_st: -3.665738217260198, bias: 1.8470594295122509}
      swing_knee: {phi_k_sw: -0.03541845392452771, dphi_k_sw: -0.2833664299623867, bias: 0.050890601296306966}
      stance_ankle: {phi_a_st: -3.765020985503628, dphi_a_st: -0.02005289039022519, bias: -0.3438258599212887}
      swing_ankle: {phi_a_sw: -0.7103802090412384, dphi_a_sw: -0.5808818660684307, bias: 0.06979074162182851}
    init:
      upper_body: {phi_b: 0.8790172462751462, dphi_b: 1.4594965639021387, bias: 0.7630049838599644}
      inter_leg: {phi_il: 0.024460427807375142, dphi_il: -0.022165072673930832, bias: 0.0842712953754291}
      stance_knee: {phi_k_st: -0.904683350621311, dphi_k_st: 0.8156885258752196, bias: 1.2361269542097313}
      swing_knee: {phi_k_sw: -0.45866485682722147, dphi_k_sw: 0.9445608647151568, bias: 0.5578724891370631}
      stance_ankle: {phi_a_st: 0.5130080725588615, dphi_a_st: -0.9314211665131649, bias: 0.46521471057579256}
      swing_ankle: {phi_a_sw: -0.8477424019711786, dphi_a_sw: 0.040604287494683214, bias: 0.055573503040973776}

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
    t_init: 0.957609553929736
    learning_rates: {upper_body: 0.08281813841636886, inter_leg: 0.09864502525279421, stance_knee: 0.16661450630347996, swing_knee: 0.06944954830179191, stance_ankle: 0.02558436020275224, swing_ankle: 0.17660091443137566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5145048228985072, dphi_b: 3.2258192329357787, bias: 1.0232857801319097}
      inter_leg: {phi_il: -2.2612031699977635, dphi_il: -1.078735318633003, bias: 1.2737400977814708}
      stance_knee: {phi_k_st: -1.7990763777954668, dphi_k_st: -3.670348473680203, bias: 1.8189518501490054}
      swing_knee: {phi_k_sw: -0.05661220390602745, dphi_k_sw: -0.2879366860595133, bias: 0.06405380144653072}
      stance_ankle: {phi_a_st: -3.7555655137640707, dphi_a_st: -0.08335053592911566, bias: -0.34669105374792525}
      swing_ankle: {phi_a_sw: -0.7521510757119493, dphi_a_sw: -0.6069638375104022, bias: 0.0972100277986404}
    init:
      upper_body: {phi_b: 0.8804973761466998, dphi_b: 1.4600215779869996, bias: 0.7554903075537456}
      inter_leg: {phi_il: -0.03587071001204117, dphi_il: -0.012731488509559564, bias: 0.07112000004948021}
      stance_knee: {phi_k_st: -0.9420726333315422, dphi_k_st: 0.7683185854994361, bias: 1.3185367660898253}
      swing_knee: {phi_k_sw: -0.46061361623976843, dphi_k_sw: 0.9440050333420608, bias: 0.5699877752259974}
      stance_ankle: {phi_a_st: 0.6467659988886094, dphi_a_st: -0.9175858000879031, bias: 0.4395135419578635}
      swing_ankle: {phi_a_sw: -0.8925129816575582, dphi_a_sw: -0.021249098926786746, bias: 0.06287692742718276}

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
    t_init: 0.9136555347211728
    learning_rates: {upper_body: 0.13781800344472644, inter_leg: 0.3835696686494023, stance_knee: 0.11152207235278588, swing_knee: 0.1843509006026506, stance_ankle: 0.12865870006034053, swing_ankle: 0.018947073276066664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4915620995149306, dphi_b: 3.192623649590277, bias: 1.0411717094210164}
      inter_leg: {phi_il: -2.1615456635062005, dphi_il: -1.1305907255571674, bias: 1.286454356298617}
      stance_knee: {phi_k_st: -1.7960500822870988, dphi_k_st: -3.662609527001395, bias: 1.8405238374816482}
      swing_knee: {phi_k_sw: -0.039841062058151334, dphi_k_sw: -0.3180942325435844, bias: 0.05423147179574138}
      stance_ankle: {phi_a_st: -3.75560288952238, dphi_a_st: 0.007914090592712218, bias: -0.32606215929001514}
      swing_ankle: {phi_a_sw: -0.6695929899397561, dphi_a_sw: -0.5915054772996764, bias: 0.06968735201196347}
    init:
      upper_body: {phi_b: 0.9059266889032097, dphi_b: 1.4501406877281247, bias: 0.7373555627694992}
      inter_leg: {phi_il: -0.03630902642585777, dphi_il: 0.002936771799174346, bias: 0.07069917578735696}
      stance_knee: {phi_k_st: -0.8845459392488279, dphi_k_st: 0.7682704287732967, bias: 1.2234708953293583}
      swing_knee: {phi_k_sw: -0.42429013425338546, dphi_k_sw: 0.9349699845556934, bias: 0.5409207057687385}
      stance_ankle: {phi_a_st: 0.49942183970068643, dphi_a_st: -0.8787195278284785, bias: 0.46626741920281045}
      swing_ankle: {phi_a_sw: -0.8152457267021669, dphi_a_sw: -0.003939746513945402, bias: 0.05324183084730125}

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
    t_init: 0.9136555347211728
    learning_rates: {upper_body: 0.13781800344472644, inter_leg: 0.09864502525279421, stance_knee: 0.16661450630347996, swing_knee: 0.1843509006026506, stance_ankle: 0.12865870006034053, swing_ankle: 0.17660091443137566}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5145048228985072, dphi_b: 3.192623649590277, bias: 1.0411717094210164}
      inter_leg: {phi_il: -2.1615456635062005, dphi_il: -1.078735318633003, bias: 1.2737400977814708}
      stance_knee: {phi_k_st: -1.7990763777954668, dphi_k_st: -3.670348473680203, bias: 1.8189518501490054}
      swing_knee: {phi_k_sw: -0.039841062058151334, dphi_k_sw: -0.3180942325435844, bias: 0.06405380144653072}
      stance_ankle: {phi_a_st: -3.75560288952238, dphi_a_st: 0.007914090592712218, bias: -0.34669105374792525}
      swing_ankle: {phi_a_sw: -0.6695929899397561, dphi_a_sw: -0.5915054772996764, bias: 0.06968735201196347}
    init:
      upper_body: {phi_b: 0.8804973761466998, dphi_b: 1.4501406877281247, bias: 0.7373555627694992}
      inter_leg: {phi_il: -0.03630902642585777, dphi_il: -0.012731488509559564, bias: 0.07112000004948021}
      stance_knee: {phi_k_st: -0.9420726333315422, dphi_k_st: 0.7683185854994361, bias: 1.3185367660898253}
      swing_knee: {phi_k_sw: -0.42429013425338546, dphi_k_sw: 0.9349699845556934, bias: 0.5699877752259974}
      stance_ankle: {phi_a_st: 0.49942183970068643, dphi_a_st: -0.8787195278284785, bias: 0.4395135419578635}
      swing_ankle: {phi_a_sw: -0.8152457267021669, dphi_a_sw: -0.003939746513945402, bias: 0.05324183084730125}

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
    t_init: 0.8635982680540446
    learning_rates: {upper_body: 0.04100716309739172, inter_leg: 0.3306128478395176, stance_knee: 0.08800280848546208, swing_knee: 0.08634634386763529, stance_ankle: 0.07804930402006977, swing_ankle: 0.519567019616014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4986184443491677, dphi_b: 3.2220810493547427, bias: 1.0401431920430015}
      inter_leg: {phi_il: -2.148626092586079, dphi_il: -1.1002586796658194, bias: 1.2976573672067944}
      stance_knee: {phi_k_st: -1.781600399826096, dphi_k_st: -3.655822274426449, bias: 1.8519586732003541}
      swing_knee: {phi_k_sw: -0.05216368340128677, dphi_k_sw: -0.31794449763841137, bias: 0.0597202993558937}
      stance_ankle: {phi_a_st: -3.696052871028302, dphi_a_st: -0.06461213610081581, bias: -0.2889978383034968}
      swing_ankle: {phi_a_sw: -0.7265131355056883, dphi_a_sw: -0.6283041693486717, bias: 0.14772945230647683}
    init:
      upper_body: {phi_b: 0.8964234866205398, dphi_b: 1.4642356589557823, bias: 0.7305054638667758}
      inter_leg: {phi_il: -0.05359014020890385, dphi_il: 0.040473114905925686, bias: 0.009676301935278013}
      stance_knee: {phi_k_st: -0.8939826658422064, dphi_k_st: 0.7789854966579214, bias: 1.2524525751850721}
      swing_knee: {phi_k_sw: -0.43414963752945807, dphi_k_sw: 0.9291578639614003, bias: 0.5489746600410101}
      stance_ankle: {phi_a_st: 0.6318857664786264, dphi_a_st: -0.9104330159049746, bias: 0.4836108186288126}
      swing_ankle: {phi_a_sw: -0.8514512497993743, dphi_a_sw: -0.01382793369740099, bias: 0.0469978337932144}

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
    t_init: 0.9748628454349889
    learning_rates: {upper_body: 0.08419946692566109, inter_leg: 0.25063045394795136, stance_knee: 0.1296275270266738, swing_knee: 0.16268592106580385, stance_ankle: 0.06935557069514643, swing_ankle: 0.32305831311847916}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5266947978402807, dphi_b: 3.203767014230029, bias: 1.0287306262370828}
      inter_leg: {phi_il: -2.176062684413289, dphi_il: -1.1323931195687782, bias: 1.2425626219640644}
      stance_knee: {phi_k_st: -1.81261659428697, dphi_k_st: -3.6804624333134717, bias: 1.8130619125539118}
      swing_knee: {phi_k_sw: -0.05706668133632942, dphi_k_sw: -0.2821629832872535, bias: 0.07377147351045915}
      stance_ankle: {phi_a_st: -3.746678250154075, dphi_a_st: -0.04321983448807278, bias: -0.3480768944311221}
      swing_ankle: {phi_a_sw: -0.8241989749802109, dphi_a_sw: -0.5806849865605896, bias: 0.0731382490520008}
    init:
      upper_body: {phi_b: 0.8812865130165014, dphi_b: 1.456964654938305, bias: 0.7532120918958969}
      inter_leg: {phi_il: -0.07500622206689962, dphi_il: 0.026842948887778478, bias: 0.10515307794476321}
      stance_knee: {phi_k_st: -0.942114808118146, dphi_k_st: 0.7981368400745825, bias: 1.3251740968975771}
      swing_knee: {phi_k_sw: -0.42601661600340557, dphi_k_sw: 0.9732583607115197, bias: 0.5765808796654559}
      stance_ankle: {phi_a_st: 0.49984314503769717, dphi_a_st: -0.9179732039522841, bias: 0.43897215402550904}
      swing_ankle: {phi_a_sw: -0.7844087035343267, dphi_a_sw: -0.02540846481545208, bias: 0.08320711680096925}

