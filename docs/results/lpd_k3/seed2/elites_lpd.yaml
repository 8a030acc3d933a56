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
    t_init: 0.7547964157465222
    learning_rates: {upper_body: 0.5097939302368044, inter_leg: 0.3091272038363165, stance_knee: 0.11635415660696118, swing_knee: 0.04755433477539889, stance_ankle: 0.04180568748261097, swing_ankle: 0.14486092554523053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2520457973900443, dphi_b: 2.316233922880221, bias: 0.8288095301054391}
      inter_leg: {phi_il: -2.0166263492249255, dphi_il: -0.731162368688619, bias: 1.1143422459673025}
      stance_knee: {phi_k_st: -2.386817787239541, dphi_k_st: -2.35662613170784, bias: 2.4696653721275035}
      swing_knee: {phi_k_sw: 0.008715500242185368, dphi_k_sw: -0.26989083376717765, bias: 0.0917559810333221}
      stance_ankle: {phi_a_st: -2.9528065270648276, dphi_a_st: -0.0620849702003071, bias: -0.46712446351342124}
      swing_ankle: {phi_a_sw: -0.2962067676068986, dphi_a_sw: -0.14224388122717177, bias: 0.04589666903810352}
    init:
      upper_body: {phi_b: 0.010845679561512823, dphi_b: 0.42637375199124244, bias: 0.03370198603640527}
      inter_leg: {phi_il: 0.10957802265556889, dphi_il: -0.4607363517222222, bias: -0.038767911580399175}
      stance_knee: {phi_k_st: -0.28508975386354796, dphi_k_st: 0.727311413694546, bias: 0.4663976402009383}
      swing_knee: {phi_k_sw: 0.25348834226242206, dphi_k_sw: 0.4458918795930586, bias: -0.07996462870747563}
      stance_ankle: {phi_a_st: -0.34437620153297815, dphi_a_st: -0.24835967324922603, bias: 0.22096076592862846}
      swing_ankle: {phi_a_sw: -0.287074941250162, dphi_a_sw: -0.22510524506506185, bias: -0.012751256645197046}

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
    t_init: 0.7960986014687471
    learning_rates: {upper_body: 0.08619081272631846, inter_leg: 0.2604322453983258, stance_knee: 0.48254317665604723, swing_knee: 0.11908742633370861, stance_ankle: 0.020121700786964743, swing_ankle: 0.23111214946606592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2726819053379166, dphi_b: 2.3163405726449753, bias: 0.8447666005041135}
      inter_leg: {phi_il: -2.057728650290707, dphi_il: -0.6032234693307919, bias: 1.0768124941120152}
      stance_knee: {phi_k_st: -2.433540099842835, dphi_k_st: -2.403928364556609, bias: 2.488681468928344}
      swing_knee: {phi_k_sw: 0.012280104430839399, dphi_k_sw: -0.2768587557561416, bias: 0.09793878406855884}
      stance_ankle: {phi_a_st: -2.8687193095102606, dphi_a_st: -0.04638538107545906, bias: -0.48085863653822875}
      swing_ankle: {phi_a_sw: -0.2658097180711741, dphi_a_sw: -0.11108695530376021, bias: 0.07043605171149728}
    init:
      upper_body: {phi_b: 0.017554408873410532, dphi_b: 0.4377627743371676, bias: -0.0013182181623883592}
      inter_leg: {phi_il: 0.09738761407678971, dphi_il: -0.5299067991936818, bias: -0.03684297327525922}
      stance_knee: {phi_k_st: -0.2692170331165915, dphi_k_st: 0.6713506487177894, bias: 0.480365173555184}
      swing_knee: {phi_k_sw: 0.2564584112520434, dphi_k_sw: 0.45182582048497877, bias: -0.1330796445098289}
      stance_ankle: {phi_a_st: -0.1943080405196047, dphi_a_st: -0.04179476776154501, bias: 0.2276027755555699}
      swing_ankle: {phi_a_sw: -0.28129793555972243, dphi_a_sw: -0.1367596979155977, bias: -0.03387745218096396}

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
    t_init: 0.854607247091232
    learning_rates: {upper_body: 0.38745483366141376, inter_leg: 0.3563405830800372, stance_knee: 0.47448331338176813, swing_knee: 0.17000446792565022, stance_ankle: 0.050664604263129465, swing_ankle: 0.10090035837671099}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2587954941028578, dphi_b: 2.2416858555824795, bias: 0.848033764366082}
      inter_leg: {phi_il: -2.0213609279472116, dphi_il: -0.6269590439641517, bias: 1.0852345108330665}
      stance_knee: {phi_k_st: -2.4396653417597385, dphi_k_st: -2.3948211157767205, bias: 2.475044099880471}
      swing_knee: {phi_k_sw: -0.009949411585664671, dphi_k_sw: -0.22897869966783801, bias: 0.11569532206500234}
      stance_ankle: {phi_a_st: -2.9440444997873945, dphi_a_st: -0.06184535975993491, bias: -0.45460246533398124}
      swing_ankle: {phi_a_sw: -0.315538075078296, dphi_a_sw: -0.048192398918420754, bias: 0.05061294059438846}
    init:
      upper_body: {phi_b: -0.0017217571344115344, dphi_b: 0.41379428500597526, bias: -0.012037419662800655}
      inter_leg: {phi_il: 0.013530787502815802, dphi_il: -0.49601086588365034, bias: -0.22048846078300838}
      stance_knee: {phi_k_st: -0.22253640455382717, dphi_k_st: 0.7319347528352786, bias: 0.43825702756137586}
      swing_knee: {phi_k_sw: 0.2585147899118, dphi_k_sw: 0.3434115981890929, bias: -0.12372918598042032}
      stance_ankle: {phi_a_st: -0.3924748326288125, dphi_a_st: -0.25461431275550667, bias: 0.2239699645218624}
      swing_ankle: {phi_a_sw: -0.3079366263706167, dphi_a_sw: -0.05665071084429963, bias: 0.020498669012117495}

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
    t_init: 0.886855390273756
    learning_rates: {upper_body: 0.0399576332021676, inter_leg: 0.3638752402425644, stance_knee: 0.14373480462153848, swing_knee: 0.07417055737532166, stance_ankle: 0.021407150234120882, swing_ankle: 0.3118645020464865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2643246892875448, dphi_b: 2.3124225622056165, bias: 0.8299208449124063}
      inter_leg: {phi_il: -1.9988420473028201, dphi_il: -0.6816586081040529, bias: 1.1091818762589483}
      stance_knee: {phi_k_st: -2.387948194105627, dphi_k_st: -2.363776787824721, bias: 2.48093823921413}
      swing_knee: {phi_k_sw: -0.00701812929390633, dphi_k_sw: -0.27549452380339956, bias: 0.09641688376057514}
      stance_ankle: {phi_a_st: -2.897073372554761, dphi_a_st: -0.048414743665631796, bias: -0.4646415567142639}
      swing_ankle: {phi_a_sw: -0.3237424341140782, dphi_a_sw: -0.13765325345047105, bias: 0.04981036417412414}
    init:
      upper_body: {phi_b: 0.025415074951752745, dphi_b: 0.440493004080481, bias: 0.015403439963939952}
      inter_leg: {phi_il: 0.07859721535845116, dphi_il: -0.5519523528944114, bias: -0.042959115139950585}
      stance_knee: {phi_k_st: -0.28311788028836454, dphi_k_st: 0.7210500120817117, bias: 0.4681051633529871}
      swing_knee: {phi_k_sw: 0.2553921821995037, dphi_k_sw: 0.44432080762469733, bias: -0.07028724094834503}
      stance_ankle: {phi_a_st: -0.3381284735647871, dphi_a_st: -0.040217603761892366, bias: 0.21965975416460723}
      swing_ankle: {phi_a_sw: -0.28703055264864635, dphi_a_sw: -0.21118432289712322, bias: 0.015804428295196966}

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
    t_init: 0.7855466277001445
    learning_rates: {upper_body: 0.14800337007011147, inter_leg: 0.3941534923403382, stance_knee: 0.07351510842222247, swing_knee: 0.11610602741347219, stance_ankle: 0.028942487335529576, swing_ankle: 0.15049497706924753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2658169107959922, dphi_b: 2.323446193746306, bias: 0.8281215274401607}
      inter_leg: {phi_il: -2.027554643548161, dphi_il: -0.680102895598128, bias: 1.0722875843991593}
      stance_knee: {phi_k_st: -2.392139842102376, dphi_k_st: -2.2854330159398866, bias: 2.463361636610958}
      swing_knee: {phi_k_sw: -0.00504256305878346, dphi_k_sw: -0.2627281911773455, bias: 0.09352803728385632}
      stance_ankle: {phi_a_st: -3.0143379078607673, dphi_a_st: -0.06389701942002016, bias: -0.4849239624244124}
      swing_ankle: {phi_a_sw: -0.2961223472570095, dphi_a_sw: -0.13865133876217411, bias: 0.061498226419547254}
    init:
      upper_body: {phi_b: 0.025065894391284853, dphi_b: 0.4327419688020497, bias: -0.004089488687103457}
      inter_leg: {phi_il: 0.09245810098325433, dphi_il: -0.5517716161442857, bias: -0.21146945419069177}
      stance_knee: {phi_k_st: -0.2852774197277645, dphi_k_st: 0.6268310349995245, bias: 0.480595145967332}
      swing_knee: {phi_k_sw: 0.25585851373984714, dphi_k_sw: 0.44801508005992646, bias: -0.13545775281615757}
      stance_ankle: {phi_a_st: -0.3630226378113048, dphi_a_st: -0.17927075123645447, bias: 0.25574234216344266}
      swing_ankle: {phi_a_sw: -0.2906484375648525, dphi_a_sw: -0.23006452162268526, bias: -0.0091978027944132}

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
    t_init: 0.7657521879637128
    learning_rates: {upper_body: 0.2264683026688601, inter_leg: 0.35331763098722063, stance_knee: 0.1364817648921655, swing_knee: 0.13432529071120164, stance_ankle: 0.003581969234221726, swing_ankle: 0.12822825881596078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.264694029739027, dphi_b: 2.314323223256395, bias: 0.8293263460006614}
      inter_leg: {phi_il: -1.968497973190338, dphi_il: -0.6835634942891269, bias: 1.122053911000895}
      stance_knee: {phi_k_st: -2.3946721372031976, dphi_k_st: -2.3692476286723685, bias: 2.4905617049947932}
      swing_knee: {phi_k_sw: -0.006916978209474829, dphi_k_sw: -0.2754281529390296, bias: 0.0863474317072445}
      stance_ankle: {phi_a_st: -2.863828456785318, dphi_a_st: -0.0637353425585013, bias: -0.46417681912347014}
      swing_ankle: {phi_a_sw: -0.30214981721495104, dphi_a_sw: -0.13615974579252033, bias: 0.062304832210885626}
    init:
      upper_body: {phi_b: 0.02648221756566577, dphi_b: 0.4408390050062815, bias: 0.014602468827405958}
      inter_leg: {phi_il: 0.08434321039047596, dphi_il: -0.5597458676559384, bias: -0.13433971623884328}
      stance_knee: {phi_k_st: -0.283237964759999, dphi_k_st: 0.7181778718963138, bias: 0.4688060819182463}
      swing_knee: {phi_k_sw: 0.25687582791446395, dphi_k_sw: 0.4390425993844035, bias: -0.13847216416905317}
      stance_ankle: {phi_a_st: -0.1693026260079317, dphi_a_st: -0.17956875973443823, bias: 0.21854580676940216}
      swing_ankle: {phi_a_sw: -0.2820009211868157, dphi_a_sw: -0.22640467211362378, bias: -0.013778826162355217}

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
    t_init: 0.7664919934946682
    learning_rates: {upper_body: 0.1820748451945364, inter_leg: 0.43858417352324636, stance_knee: 0.15643174478598687, swing_knee: 0.20112257336174647, stance_ankle: 0.071723007594915, swing_ankle: 0.1609177097307865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2671423435393434, dphi_b: 2.3186122035181196, bias: 0.856087762797365}
      inter_leg: {phi_il: -2.0898609919261344, dphi_il: -0.7495839054344196, bias: 1.0882401939018362}
      stance_knee: {phi_k_st: -2.41107952272449, dphi_k_st: -2.399994460323908, bias: 2.4446625288707677}
      swing_knee: {phi_k_sw: -0.008091860469472708, dphi_k_sw: -0.2833469343362378, bias: 0.07878862371433393}
      stance_ankle: {phi_a_st: -2.8659547284836346, dphi_a_st: -0.03764520525458903, bias: -0.45043775978574047}
      swing_ankle: {phi_a_sw: -0.3022407690157534, dphi_a_sw: -0.1404025200811056, bias: 0.07592209862672779}
    init:
      upper_body: {phi_b: 0.012604112262053328, dphi_b: 0.4345931009610118, bias: 0.017821656240415863}
      inter_leg: {phi_il: 0.02282114275658213, dphi_il: -0.5768871875375368, bias: -0.17838780692711978}
      stance_knee: {phi_k_st: -0.27475901937151365, dphi_k_st: 0.7088428967573905, bias: 0.5067467628101285}
      swing_knee: {phi_k_sw: 0.2592240215075333, dphi_k_sw: 0.452863881136104, bias: -0.1465964533533105}
      stance_ankle: {phi_a_st: -0.1397334061524388, dphi_a_st: -0.04731951792696405, bias: 0.2207101094743631}
      swing_ankle: {phi_a_sw: -0.28230156834290726, dphi_a_sw: -0.2363247234827437, bias: -0.010436045617986296}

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
    t_init: 0.887257379719412
    learning_rates: {upper_body: 0.5361232543820493, inter_leg: 0.23204872287479442, stance_knee: 0.5165839043675763, swing_knee: 0.11610602741347219, stance_ankle: 0.34900334967956315, swing_ankle: 0.15049497706924753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.288969237031714, dphi_b: 2.331980306547719, bias: 0.8281215274401607}
      inter_leg: {phi_il: -2.0263417078618002, dphi_il: -0.680102895598128, bias: 1.055052319041119}
      stance_knee: {phi_k_st: -2.408856897106586, dphi_k_st: -2.3695822054980775, bias: 2.4710718087860815}
      swing_knee: {phi_k_sw: -0.010524926302732215, dphi_k_sw: -0.224424709015975, bias: 0.09646895927116703}
      stance_ankle: {phi_a_st: -2.9465541505256794, dphi_a_st: -0.0608000833333684, bias: -0.4753613698324251}
      swing_ankle: {phi_a_sw: -0.3326815049288488, dphi_a_sw: -0.04872309946334393, bias: 0.08760673042305202}
    init:
      upper_body: {phi_b: 0.03484896456912489, dphi_b: 0.3983174478219338, bias: -0.004089488687103457}
      inter_leg: {phi_il: -0.018037335418796287, dphi_il: -0.5517716161442857, bias: -0.23240038858422268}
      stance_knee: {phi_k_st: -0.37059812573850676, dphi_k_st: 0.6651428387324612, bias: 0.42381198578000717}
      swing_knee: {phi_k_sw: 0.256891881741859, dphi_k_sw: 0.33584832437753975, bias: -0.0826512509457505}
      stance_ankle: {phi_a_st: -0.4387302276896655, dphi_a_st: -0.03430526335981995, bias: 0.21548142088983008}
      swing_ankle: {phi_a_sw: -0.30795223446611847, dphi_a_sw: -0.1776777985058592, bias: 0.048482160608726295}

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
    t_init: 0.9305758997765868
    learning_rates: {upper_body: 0.5377659965372504, inter_leg: 0.21245773548287344, stance_knee: 0.4217335432020915, swing_knee: 0.014098353026391286, stance_ankle: 0.41247283762780995, swing_ankle: 0.06709276509404438}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2582507506481608, dphi_b: 2.299679473033094, bias: 0.8184303776824803}
      inter_leg: {phi_il: -2.027950988861421, dphi_il: -0.6776221312216689, bias: 1.0480639491682573}
      stance_knee: {phi_k_st: -2.401245666437662, dphi_k_st: -2.4195783552194574, bias: 2.4886111990393256}
      swing_knee: {phi_k_sw: -0.010080995519005145, dphi_k_sw: -0.22460301866614707, bias: 0.09626365995506272}
      stance_ankle: {phi_a_st: -2.939077931704974, dphi_a_st: -0.06371438679268454, bias: -0.4970719249419217}
      swing_ankle: {phi_a_sw: -0.3360139092160904, dphi_a_sw: -0.04283617799143647, bias: 0.09096368666073486}
    init:
      upper_body: {phi_b: 0.025348053724754613, dphi_b: 0.40988525717111196, bias: -0.015977137088590797}
      inter_leg: {phi_il: -0.01691517339410973, dphi_il: -0.557319808129284, bias: -0.23571229057422957}
      stance_knee: {phi_k_st: -0.35129147295794605, dphi_k_st: 0.6999081159310958, bias: 0.43506257044591945}
      swing_knee: {phi_k_sw: 0.25600520212513306, dphi_k_sw: 0.3371052522326729, bias: -0.08320144951325772}
      stance_ankle: {phi_a_st: -0.48009613313890004, dphi_a_st: -0.05245544120183051, bias: 0.2320117119102363}
      swing_ankle: {phi_a_sw: -0.30662203230632856, dphi_a_sw: -0.1786771250893948, bias: 0.04773160613823819}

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
    t_init: 0.6577476472792223
    learning_rates: {upper_body: 0.10419256472681288, inter_leg: 0.44629670026579144, stance_knee: 0.11912264846598089, swing_knee: 0.01698792338643816, stance_ankle: 0.05444410893490366, swing_ankle: 0.09537839421879996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2602096616308103, dphi_b: 2.2870165158659415, bias: 0.8585968099975877}
      inter_leg: {phi_il: -2.0543856564272627, dphi_il: -0.7017272303823536, bias: 1.1046293639123679}
      stance_knee: {phi_k_st: -2.398129535663715, dphi_k_st: -2.318894961454638, bias: 2.477641331756131}
      swing_knee: {phi_k_sw: -0.011699988401423392, dphi_k_sw: -0.2621584213086903, bias: 0.09579187085866196}
      stance_ankle: {phi_a_st: -2.8951089669153593, dphi_a_st: -0.04765052154489122, bias: -0.4626636793268748}
      swing_ankle: {phi_a_sw: -0.26466262761799564, dphi_a_sw: -0.1326281214238607, bias: 0.06377004950552707}
    init:
      upper_body: {phi_b: 0.04084428905190208, dphi_b: 0.44455154040549727, bias: 0.04326361344111087}
      inter_leg: {phi_il: -0.07753337119482046, dphi_il: -0.4264379065785068, bias: -0.11665062299043494}
      stance_knee: {phi_k_st: -0.2732487169617907, dphi_k_st: 0.7097302354828092, bias: 0.4822215670925876}
      swing_knee: {phi_k_sw: 0.21987535372865313, dphi_k_sw: 0.4545469701826315, bias: -0.08766230217293731}
      stance_ankle: {phi_a_st: -0.3410536975341619, dphi_a_st: -0.0707707024766034, bias: 0.2187439562260484}
      swing_ankle: {phi_a_sw: -0.2660346228646823, dphi_a_sw: -0.23714119366127775, bias: -0.032525086539945285}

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
    t_init: 0.8073450240043345
    learning_rates: {upper_body: 0.09971565402282087, inter_leg: 0.4667149897741414, stance_knee: 0.0825371267382996, swing_knee: 0.033468535455272425, stance_ankle: 0.0032250415427320656, swing_ankle: 0.11062267286972284}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2747223309297546, dphi_b: 2.2743960018347464, bias: 0.8252611225451935}
      inter_leg: {phi_il: -2.0529666630748657, dphi_il: -0.7030260130015624, bias: 1.0430952508829903}
      stance_knee: {phi_k_st: -2.3968764817567036, dphi_k_st: -2.3222798654734746, bias: 2.4593538134775415}
      swing_knee: {phi_k_sw: -0.007414659164644389, dphi_k_sw: -0.2609718950737249, bias: 0.0995780459975847}
      stance_ankle: {phi_a_st: -2.8952622208651713, dphi_a_st: -0.046511209358015435, bias: -0.49923833416126745}
      swing_ankle: {phi_a_sw: -0.2508185560684147, dphi_a_sw: -0.11910200419203187, bias: 0.07307177487383809}
    init:
      upper_body: {phi_b: 0.03522261121417932, dphi_b: 0.38400709707086006, bias: -0.005418198838889514}
      inter_leg: {phi_il: -0.09446511782148721, dphi_il: -0.39920666236943125, bias: -0.10014092508970111}
      stance_knee: {phi_k_st: -0.28428909745221154, dphi_k_st: 0.7128114044689229, bias: 0.47973750688297784}
      swing_knee: {phi_k_sw: 0.25744414262071663, dphi_k_sw: 0.4509110141186525, bias: -0.07420674558447574}
      stance_ankle: {phi_a_st: -0.3413252426143685, dphi_a_st: -0.07002516219387298, bias: 0.2186819078408401}
      swing_ankle: {phi_a_sw: -0.26283503696560995, dphi_a_sw: -0.2099574903304516, bias: 0.03145353795607526}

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
    t_init: 0.8426236996155325
    learning_rates: {upper_body: 0.14520197650307115, inter_leg: 0.4748314432615862, stance_knee: 0.4604824269649341, swing_knee: 0.02691650778293743, stance_ankle: 0.07532681263044926, swing_ankle: 0.14659576610000014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2821323728051335, dphi_b: 2.3057898921667257, bias: 0.850553321048005}
      inter_leg: {phi_il: -1.9711659773655825, dphi_il: -0.7325424553457884, bias: 1.0305098705165994}
      stance_knee: {phi_k_st: -2.4860743556612976, dphi_k_st: -2.245061083521871, bias: 2.519856358919784}
      swing_knee: {phi_k_sw: -0.007653083789923582, dphi_k_sw: -0.2627223505790768, bias: 0.10518624547649705}
      stance_ankle: {phi_a_st: -2.8940134013110836, dphi_a_st: -0.07029150145658004, bias: -0.4959857331511715}
      swing_ankle: {phi_a_sw: -0.24307738642671317, dphi_a_sw: -0.12340928866610389, bias: 0.07496434001748047}
    init:
      upper_body: {phi_b: 0.03916585423240727, dphi_b: 0.4108584528645327, bias: 0.038522185034226435}
      inter_leg: {phi_il: 0.08844174314326184, dphi_il: -0.35864963113534104, bias: -0.14331312016826891}
      stance_knee: {phi_k_st: -0.3195816800270925, dphi_k_st: 0.7288303420148718, bias: 0.4660720273200239}
      swing_knee: {phi_k_sw: 0.2570995428517576, dphi_k_sw: 0.44942103960349583, bias: -0.07482774628907131}
      stance_ankle: {phi_a_st: -0.34316535333336795, dphi_a_st: -0.18319619207548016, bias: 0.21720997183847654}
      swing_ankle: {phi_a_sw: -0.26804258881671417, dphi_a_sw: -0.21572295356759918, bias: 0.02132793611458949}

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
    t_init: 0.8548930717231165
    learning_rates: {upper_body: 0.03215051382516021, inter_leg: 0.019020941648836623, stance_knee: 0.1784964404291927, swing_knee: 0.13648521205338177, stance_ankle: 0.11923066382127542, swing_ankle: 0.0182562839054162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2368629635023798, dphi_b: 2.320982624382495, bias: 0.834312948216051}
      inter_leg: {phi_il: -2.016342157326132, dphi_il: -0.7019792759017307, bias: 1.111156141837575}
      stance_knee: {phi_k_st: -2.4106457882879933, dphi_k_st: -2.3081270785919883, bias: 2.432837256747808}
      swing_knee: {phi_k_sw: -0.016253816385856316, dphi_k_sw: -0.25525342561784875, bias: 0.08300116097130428}
      stance_ankle: {phi_a_st: -2.9136643074871467, dphi_a_st: -0.04361218311834411, bias: -0.4372693492612043}
      swing_ankle: {phi_a_sw: -0.26253669192718526, dphi_a_sw: -0.13127041413678162, bias: 0.04814759735761928}
    init:
      upper_body: {phi_b: 0.00010465776593412057, dphi_b: 0.43221560845020146, bias: 0.022845917665140967}
      inter_leg: {phi_il: -0.0862390291603021, dphi_il: -0.40636225002133397, bias: -0.13374601262003202}
      stance_knee: {phi_k_st: -0.2661102378237126, dphi_k_st: 0.7176296046505793, bias: 0.4408565573251723}
      swing_knee: {phi_k_sw: 0.21249871940191525, dphi_k_sw: 0.4547457818125631, bias: -0.08561526617657392}
      stance_ankle: {phi_a_st: -0.2929509000892431, dphi_a_st: -0.07219078035805489, bias: 0.22176129242121723}
      swing_ankle: {phi_a_sw: -0.2699623556292418, dphi_a_sw: -0.23815916252251368, bias: 0.04677881976572462}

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
    t_init: 0.8548930717231165
    learning_rates: {upper_body: 0.11790705016180604, inter_leg: 0.019020941648836623, stance_knee: 0.1784964404291927, swing_knee: 0.13136393324540035, stance_ankle: 0.09634114579689643, swing_ankle: 0.03483719442928114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.274792252589035, dphi_b: 2.320982624382495, bias: 0.834312948216051}
      inter_leg: {phi_il: -2.016342157326132, dphi_il: -0.703077453625162, bias: 1.111156141837575}
      stance_knee: {phi_k_st: -2.3844455978028374, dphi_k_st: -2.3081270785919883, bias: 2.432837256747808}
      swing_knee: {phi_k_sw: -0.010954076012246745, dphi_k_sw: -0.2259643601404506, bias: 0.08300116097130428}
      stance_ankle: {phi_a_st: -2.9136643074871467, dphi_a_st: -0.04361218311834411, bias: -0.4372693492612043}
      swing_ankle: {phi_a_sw: -0.2865848370696007, dphi_a_sw: -0.13127041413678162, bias: 0.052071104125981454}
    init:
      upper_body: {phi_b: 0.00547810000273357, dphi_b: 0.43221560845020146, bias: 0.022845917665140967}
      inter_leg: {phi_il: -0.0862390291603021, dphi_il: -0.46588093866298314, bias: -0.13374601262003202}
      stance_knee: {phi_k_st: -0.2783948691339278, dphi_k_st: 0.7176296046505793, bias: 0.4408565573251723}
      swing_knee: {phi_k_sw: 0.24516491982406444, dphi_k_sw: 0.3679338356684974, bias: -0.08561526617657392}
      stance_ankle: {phi_a_st: -0.2929509000892431, dphi_a_st: -0.07219078035805489, bias: 0.22176129242121723}
      swing_ankle: {phi_a_sw: -0.27049789903314136, dphi_a_sw: -0.23815916252251368, bias: 0.05806535377404462}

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
    t_init: 0.8497610937171578
    learning_rates: {upper_body: 0.029009599464091703, inter_leg: 0.3793227422735138, stance_knee: 0.034928557610488686, swing_knee: 0.08797095811933757, stance_ankle: 0.29102696427786334, swing_ankle: 0.04895483018149997}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2793285994596901, dphi_b: 2.254813642173881, bias: 0.8563945316829914}
      inter_leg: {phi_il: -2.0582388091435853, dphi_il: -0.6913539192244516, bias: 1.1187036485985768}
      stance_knee: {phi_k_st: -2.383692531108159, dphi_k_st: -2.3224573701399787, bias: 2.454513289126258}
      swing_knee: {phi_k_sw: 0.01580760306590807, dphi_k_sw: -0.2273962221950737, bias: 0.10829519788212677}
      stance_ankle: {phi_a_st: -2.8911327571072407, dphi_a_st: -0.04009414057889791, bias: -0.5356154593177068}
      swing_ankle: {phi_a_sw: -0.25908091750591383, dphi_a_sw: -0.13280913978819203, bias: 0.049166901447983996}
    init:
      upper_body: {phi_b: -0.015067120952896699, dphi_b: 0.3724388105126001, bias: 0.024443606382545925}
      inter_leg: {phi_il: -0.056075855868919236, dphi_il: -0.41831581402137, bias: -0.09779757450348237}
      stance_knee: {phi_k_st: -0.2795417936501781, dphi_k_st: 0.7162312171621128, bias: 0.48142674538412106}
      swing_knee: {phi_k_sw: 0.25163559391089246, dphi_k_sw: 0.3703700743372581, bias: -0.10294170249505902}
      stance_ankle: {phi_a_st: -0.3413648164737611, dphi_a_st: -0.0657768574563391, bias: 0.21674991195154733}
      swing_ankle: {phi_a_sw: -0.27578329718369526, dphi_a_sw: -0.21639063167874062, bias: 0.05439394641787706}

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
    t_init: 0.9440166298546309
    learning_rates: {upper_body: 0.11806940926563418, inter_leg: 0.021926275421476064, stance_knee: 0.3763736083071207, swing_knee: 0.03646032692698599, stance_ankle: 0.14168603932666102, swing_ankle: 0.034683126678044796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2648397575891168, dphi_b: 2.2742868425969034, bias: 0.8347843127448884}
      inter_leg: {phi_il: -2.0700719438424837, dphi_il: -0.7032122164088433, bias: 1.1070200238801866}
      stance_knee: {phi_k_st: -2.3844455978028374, dphi_k_st: -2.2712028836465628, bias: 2.4520522033594165}
      swing_knee: {phi_k_sw: -0.010954076012246745, dphi_k_sw: -0.22574039362711557, bias: 0.09829639664910236}
      stance_ankle: {phi_a_st: -2.909526952654955, dphi_a_st: -0.033812985802624505, bias: -0.5050711605064299}
      swing_ankle: {phi_a_sw: -0.26033110373753654, dphi_a_sw: -0.13110191003251445, bias: 0.052071104125981454}
    init:
      upper_body: {phi_b: 0.005093720666962108, dphi_b: 0.38389709531627036, bias: -0.003364655352438852}
      inter_leg: {phi_il: -0.04218339835061002, dphi_il: -0.38217120417521117, bias: -0.04918942580154688}
      stance_knee: {phi_k_st: -0.2783948691339278, dphi_k_st: 0.7451169791614942, bias: 0.447089414424899}
      swing_knee: {phi_k_sw: 0.24516491982406444, dphi_k_sw: 0.3697714839000994, bias: -0.0716369102763582}
      stance_ankle: {phi_a_st: -0.2665867361685523, dphi_a_st: -0.06994661966362281, bias: 0.19752321288220365}
      swing_ankle: {phi_a_sw: -0.27448133839351097, dphi_a_sw: -0.23725240686559262, bias: 0.05806535377404462}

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
    t_init: 0.9421226647394638
    learning_rates: {upper_body: 0.02274563114939801, inter_leg: 0.13965742004869638, stance_knee: 0.11711714065247261, swing_knee: 0.05241509655359835, stance_ankle: 0.08089354980970404, swing_ankle: 0.03611590854591421}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2779902127438096, dphi_b: 2.276716987152131, bias: 0.8380488461413818}
      inter_leg: {phi_il: -2.1044070452221817, dphi_il: -0.7030258832732329, bias: 1.1121232863995343}
      stance_knee: {phi_k_st: -2.394487001712086, dphi_k_st: -2.295432174928006, bias: 2.44031928184535}
      swing_knee: {phi_k_sw: 0.009801550632986138, dphi_k_sw: -0.22599861186964013, bias: 0.09517438364822611}
      stance_ankle: {phi_a_st: -2.9156101911522034, dphi_a_st: -0.038455582208010555, bias: -0.43824602889796477}
      swing_ankle: {phi_a_sw: -0.2994497416199231, dphi_a_sw: -0.12000086125666155, bias: 0.05238137378612329}
    init:
      upper_body: {phi_b: 0.0028690084399846383, dphi_b: 0.4068513332332478, bias: 0.034872137051317635}
      inter_leg: {phi_il: -0.12057804812367058, dphi_il: -0.38214723664753064, bias: -0.04732782230630027}
      stance_knee: {phi_k_st: -0.2855139626023693, dphi_k_st: 0.7121869630624891, bias: 0.4527428283364214}
      swing_knee: {phi_k_sw: 0.2590884078913955, dphi_k_sw: 0.3692192494228669, bias: -0.07082358401073308}
      stance_ankle: {phi_a_st: -0.29180999609066477, dphi_a_st: -0.02455167465307339, bias: 0.20943228877739678}
      swing_ankle: {phi_a_sw: -0.2851247915936299, dphi_a_sw: -0.21987595970422547, bias: 0.057289921327963476}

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
    t_init: 0.7502498372252373
    learning_rates: {upper_body: 0.042274582847968235, inter_leg: 0.4105028840057042, stance_knee: 0.1733522702714352, swing_knee: 0.24626469936757886, stance_ankle: 0.0957004644319325, swing_ankle: 0.21151600781626267}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2608351793554662, dphi_b: 2.3214751960106192, bias: 0.820993875215438}
      inter_leg: {phi_il: -2.0508031229875083, dphi_il: -0.7705339638151293, bias: 1.0894969553636635}
      stance_knee: {phi_k_st: -2.410309661011168, dphi_k_st: -2.3412149566134155, bias: 2.425576257486924}
      swing_knee: {phi_k_sw: -0.0834034289866913, dphi_k_sw: -0.23315774209883922, bias: 0.0941600436774494}
      stance_ankle: {phi_a_st: -2.864856621400743, dphi_a_st: -0.032313529596921714, bias: -0.5220409385307068}
      swing_ankle: {phi_a_sw: -0.3103269816023545, dphi_a_sw: -0.028831689849240973, bias: 0.06802444224904425}
    init:
      upper_body: {phi_b: -0.019656163571390516, dphi_b: 0.4044302076308586, bias: 0.015496881501629494}
      inter_leg: {phi_il: 0.0008956610099602191, dphi_il: -0.43288142331074, bias: -0.0590314922226425}
      stance_knee: {phi_k_st: -0.31495919519223053, dphi_k_st: 0.7685953957729779, bias: 0.45921147439308646}
      swing_knee: {phi_k_sw: 0.22388656176244617, dphi_k_sw: 0.45866857880610357, bias: -0.07582213443023639}
      stance_ankle: {phi_a_st: -0.32803431042000053, dphi_a_st: -0.009284486081456798, bias: 0.20930375217604}
      swing_ankle: {phi_a_sw: -0.2734135782540697, dphi_a_sw: -0.05999007575504616, bias: 0.025074240528988014}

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
    t_init: 0.8144116089871302
    learning_rates: {upper_body: 0.009154900468349596, inter_leg: 0.42273834480179334, stance_knee: 0.19344314503160545, swing_knee: 0.21755436867740788, stance_ankle: 0.09028655744904518, swing_ankle: 0.24338252649396477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2599387287745516, dphi_b: 2.321447369630218, bias: 0.820867995792764}
      inter_leg: {phi_il: -2.026564790244738, dphi_il: -0.775546576829529, bias: 1.0786389109275147}
      stance_knee: {phi_k_st: -2.395818701252938, dphi_k_st: -2.3484004226513084, bias: 2.4415610104872187}
      swing_knee: {phi_k_sw: -0.07766420799688875, dphi_k_sw: -0.22518234576956145, bias: 0.08927231750857552}
      stance_ankle: {phi_a_st: -2.866625166313628, dphi_a_st: -0.03518702361754569, bias: -0.5258775932571373}
      swing_ankle: {phi_a_sw: -0.3212473381609802, dphi_a_sw: -0.01747087861909387, bias: 0.06318122472466588}
    init:
      upper_body: {phi_b: -0.019548200766647483, dphi_b: 0.4049462623537332, bias: 0.01566000391512295}
      inter_leg: {phi_il: -0.006409379917524942, dphi_il: -0.4579287551673897, bias: -0.0677884277571243}
      stance_knee: {phi_k_st: -0.30648502346665657, dphi_k_st: 0.7655708436933949, bias: 0.47738217109616565}
      swing_knee: {phi_k_sw: 0.22092730070673283, dphi_k_sw: 0.45171092337596697, bias: -0.08716512154550006}
      stance_ankle: {phi_a_st: -0.3338485668812862, dphi_a_st: -0.008975371812108269, bias: 0.20513998002569886}
      swing_ankle: {phi_a_sw: -0.25128882272622316, dphi_a_sw: -0.0552512429316054, bias: 0.02766260278813277}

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
    t_init: 0.7865605406529107
    learning_rates: {upper_body: 0.008826922426848235, inter_leg: 0.41358520807160093, stance_knee: 0.035694673684331164, swing_knee: 0.03809869245790695, stance_ankle: 0.14394537458452247, swing_ankle: 0.09801726552292397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.260271221924506, dphi_b: 2.298632507344579, bias: 0.823506965865282}
      inter_leg: {phi_il: -2.0682916779107634, dphi_il: -0.7356998155083416, bias: 1.086637646804348}
      stance_knee: {phi_k_st: -2.4022830899706458, dphi_k_st: -2.337566397282054, bias: 2.4398090391732623}
      swing_knee: {phi_k_sw: -0.08243456614351925, dphi_k_sw: -0.23287899225110942, bias: 0.11437131004773927}
      stance_ankle: {phi_a_st: -2.9245369508207024, dphi_a_st: -0.038223809014957234, bias: -0.512475394073599}
      swing_ankle: {phi_a_sw: -0.31934957765386485, dphi_a_sw: -0.03312973357654599, bias: 0.05470620417539251}
    init:
      upper_body: {phi_b: -0.015896287946005408, dphi_b: 0.4234591073891736, bias: 0.0168428887448552}
      inter_leg: {phi_il: 0.04950371261158722, dphi_il: -0.4016680356399962, bias: -0.10957139298220368}
      stance_knee: {phi_k_st: -0.32544340537806904, dphi_k_st: 0.747576242622504, bias: 0.46270730520657044}
      swing_knee: {phi_k_sw: 0.21958230869869402, dphi_k_sw: 0.36477637884382086, bias: -0.10454954047780905}
      stance_ankle: {phi_a_st: -0.2978522859806204, dphi_a_st: 0.009942705951815428, bias: 0.2061118484085132}
      swing_ankle: {phi_a_sw: -0.2728614805091714, dphi_a_sw: -0.08142830911847593, bias: 0.018821485345876823}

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
    t_init: 0.9499313862109956
    learning_rates: {upper_body: 0.0765683610531061, inter_leg: 0.05167814582403093, stance_knee: 0.14154417327201116, swing_knee: 0.04179499571283232, stance_ankle: 0.06063482626625111, swing_ankle: 0.19288794176539123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.261979446401449, dphi_b: 2.271080874299541, bias: 0.8382560586352708}
      inter_leg: {phi_il: -1.9667431216111182, dphi_il: -0.7141727641031552, bias: 1.1149005489993635}
      stance_knee: {phi_k_st: -2.4012058719287905, dphi_k_st: -2.3838794568219086, bias: 2.4502529827688604}
      swing_knee: {phi_k_sw: -0.03000182842774679, dphi_k_sw: -0.22445334080089846, bias: 0.10318142824361264}
      stance_ankle: {phi_a_st: -2.8604561998995925, dphi_a_st: -0.0338711113474572, bias: -0.49794575761702575}
      swing_ankle: {phi_a_sw: -0.2565349356285608, dphi_a_sw: -0.05853170432232408, bias: 0.03844589743272375}
    init:
      upper_body: {phi_b: -0.015943397777144368, dphi_b: 0.3882724887665159, bias: 0.05377156108489209}
      inter_leg: {phi_il: 0.08671525625867897, dphi_il: -0.4540471909416921, bias: -0.14308217743274962}
      stance_knee: {phi_k_st: -0.2935725491662994, dphi_k_st: 0.713789601819477, bias: 0.46133107845432964}
      swing_knee: {phi_k_sw: 0.2451544481192382, dphi_k_sw: 0.4516149951174652, bias: -0.07557851679073145}
      stance_ankle: {phi_a_st: -0.17523110957994834, dphi_a_st: -0.053592314670268155, bias: 0.26194125825883013}
      swing_ankle: {phi_a_sw: -0.27059028756384335, dphi_a_sw: -0.03653540261481697, bias: 0.02916128295831668}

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
    t_init: 0.8799821205195829
    learning_rates: {upper_body: 0.3026211204757733, inter_leg: 0.12285441981875156, stance_knee: 0.12139082144282475, swing_knee: 0.09911192472034323, stance_ankle: 0.15729660071379387, swing_ankle: 0.16263857193722833}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2590759883978457, dphi_b: 2.2773467183039786, bias: 0.8362139390918327}
      inter_leg: {phi_il: -1.9751409111918596, dphi_il: -0.7174290013726459, bias: 1.1381559709600046}
      stance_knee: {phi_k_st: -2.406308092549533, dphi_k_st: -2.370926164263822, bias: 2.436233027222041}
      swing_knee: {phi_k_sw: -0.0038014133653978908, dphi_k_sw: -0.22130805058369452, bias: 0.090030010640306}
      stance_ankle: {phi_a_st: -2.9078420642889338, dphi_a_st: -0.02717766835149373, bias: -0.43593900490427134}
      swing_ankle: {phi_a_sw: -0.25764597935538125, dphi_a_sw: -0.06332480934898137, bias: 0.057066464423037415}
    init:
      upper_body: {phi_b: 0.006760384260758545, dphi_b: 0.35719692452799273, bias: 0.05408087353771419}
      inter_leg: {phi_il: 0.06760451283584265, dphi_il: -0.4649991422427111, bias: -0.14406607972469992}
      stance_knee: {phi_k_st: -0.2847576943645828, dphi_k_st: 0.7265856095055102, bias: 0.4757283016940506}
      swing_knee: {phi_k_sw: 0.27190224344703073, dphi_k_sw: 0.45775590601906435, bias: -0.057801169893870824}
      stance_ankle: {phi_a_st: -0.2968486954658976, dphi_a_st: -0.056975420893804765, bias: 0.21726699244097672}
      swing_ankle: {phi_a_sw: -0.263316871632398, dphi_a_sw: -0.029304099224170425, bias: 0.028049001873712925}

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
    t_init: 0.931458477657864
    learning_rates: {upper_body: 0.08070666478583124, inter_leg: 0.10279639088127235, stance_knee: 0.1028532232818368, swing_knee: 0.021756987149396338, stance_ankle: 0.04697441543225837, swing_ankle: 0.1580053706763262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.260213307865929, dphi_b: 2.280740741474358, bias: 0.8352654001178048}
      inter_leg: {phi_il: -1.9796040477573984, dphi_il: -0.7107931568163188, bias: 1.1189712905907425}
      stance_knee: {phi_k_st: -2.409316558270929, dphi_k_st: -2.3681788661989316, bias: 2.4380779330943905}
      swing_knee: {phi_k_sw: -0.0288185858519814, dphi_k_sw: -0.22188513508009883, bias: 0.10290044335734672}
      stance_ankle: {phi_a_st: -2.8582455625415175, dphi_a_st: -0.02443973587145483, bias: -0.4366603919029339}
      swing_ankle: {phi_a_sw: -0.27252823293081657, dphi_a_sw: -0.057766327677612056, bias: 0.03319983054027026}
    init:
      upper_body: {phi_b: 0.00734228132464447, dphi_b: 0.35495948182757714, bias: 0.052366847398813844}
      inter_leg: {phi_il: 0.07064584260649662, dphi_il: -0.45484707583712, bias: -0.14572076867146802}
      stance_knee: {phi_k_st: -0.27036958479964357, dphi_k_st: 0.7287262009012891, bias: 0.46797107590626524}
      swing_knee: {phi_k_sw: 0.2459873462463039, dphi_k_sw: 0.4598809754312685, bias: -0.07639000288270767}
      stance_ankle: {phi_a_st: -0.1795390542080045, dphi_a_st: -0.05794340672643772, bias: 0.2181015169821179}
      swing_ankle: {phi_a_sw: -0.2618046669861205, dphi_a_sw: -0.03895075013756864, bias: 0.024473946585323817}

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
    t_init: 0.8276257258798518
    learning_rates: {upper_body: 0.18174160418618412, inter_leg: 0.2943208717934315, stance_knee: 0.0007267724292284385, swing_knee: 0.11524004709105645, stance_ankle: 0.33543350299825553, swing_ankle: 0.20213030216908073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2529068163143555, dphi_b: 2.279416332776102, bias: 0.8626891999424346}
      inter_leg: {phi_il: -2.04247844040161, dphi_il: -0.7169975762430632, bias: 1.138079772094973}
      stance_knee: {phi_k_st: -2.3953161712382465, dphi_k_st: -2.384737651094785, bias: 2.443598630042216}
      swing_knee: {phi_k_sw: -0.03005041574943184, dphi_k_sw: -0.24916911158847507, bias: 0.10289484944164148}
      stance_ankle: {phi_a_st: -2.8529550427482033, dphi_a_st: -0.003045574610996374, bias: -0.45636040301404784}
      swing_ankle: {phi_a_sw: -0.2981254650708525, dphi_a_sw: -0.11333006231859771, bias: 0.04505635851923431}
    init:
      upper_body: {phi_b: 0.014416270122916396, dphi_b: 0.4339739261714416, bias: 0.0445091644723093}
      inter_leg: {phi_il: -0.09404841655234, dphi_il: -0.46341904038892084, bias: -0.1026565532203681}
      stance_knee: {phi_k_st: -0.29427050125117277, dphi_k_st: 0.7231573788146646, bias: 0.4642373981009888}
      swing_knee: {phi_k_sw: 0.2417703810098858, dphi_k_sw: 0.37839561580049763, bias: -0.0984101911496165}
      stance_ankle: {phi_a_st: -0.1838855111778352, dphi_a_st: -0.09174464562495145, bias: 0.29405038023410107}
      swing_ankle: {phi_a_sw: -0.30762361227901525, dphi_a_sw: -0.20296082997024648, bias: 0.06748800955908622}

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
    t_init: 0.7597493106412919
    learning_rates: {upper_body: 0.07758894113422458, inter_leg: 0.1547403896010994, stance_knee: 0.44711929162647956, swing_knee: 0.05972607425452782, stance_ankle: 0.05852615738439919, swing_ankle: 0.31247389244885626}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2700487389240185, dphi_b: 2.278556285292013, bias: 0.8206810388874801}
      inter_leg: {phi_il: -1.9611410745050826, dphi_il: -0.7294871600911786, bias: 1.1196244560201771}
      stance_knee: {phi_k_st: -2.393524736670772, dphi_k_st: -2.2793691433954146, bias: 2.443739786677602}
      swing_knee: {phi_k_sw: -0.029829504478799212, dphi_k_sw: -0.22557653519672238, bias: 0.10510412379263157}
      stance_ankle: {phi_a_st: -2.9152266129072335, dphi_a_st: -0.03900285496972497, bias: -0.4693835379989207}
      swing_ankle: {phi_a_sw: -0.3276097653550733, dphi_a_sw: -0.06928309797206206, bias: 0.06332739739899887}
    init:
      upper_body: {phi_b: 0.00045371323524098783, dphi_b: 0.37930163279256346, bias: 0.03454224032228337}
      inter_leg: {phi_il: 0.09419417502454311, dphi_il: -0.4398810746509041, bias: -0.09068549039474548}
      stance_knee: {phi_k_st: -0.26781004571575007, dphi_k_st: 0.7069185461890739, bias: 0.4683335367891919}
      swing_knee: {phi_k_sw: 0.2409731228435038, dphi_k_sw: 0.45042303038403825, bias: -0.06645206301796609}
      stance_ankle: {phi_a_st: -0.274383335427902, dphi_a_st: -0.07674708259620548, bias: 0.21182285357654262}
      swing_ankle: {phi_a_sw: -0.27544199293713956, dphi_a_sw: -0.037035135432559964, bias: 0.04837474185034987}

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
    t_init: 0.8591965558234227
    learning_rates: {upper_body: 0.08354799442820224, inter_leg: 0.040051554977513955, stance_knee: 0.0971803289863236, swing_knee: 0.16389306648872912, stance_ankle: 0.05733027112557944, swing_ankle: 0.008098274937538064}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2553209237602507, dphi_b: 2.3077857680588933, bias: 0.8487088725618955}
      inter_leg: {phi_il: -1.9512074932569743, dphi_il: -0.7198915925540569, bias: 1.1018078115524035}
      stance_knee: {phi_k_st: -2.3979205859335866, dphi_k_st: -2.303797537859476, bias: 2.4371140634079147}
      swing_knee: {phi_k_sw: -0.023606367392462285, dphi_k_sw: -0.23520665212709965, bias: 0.09009351507651409}
      stance_ankle: {phi_a_st: -2.910294849026757, dphi_a_st: -0.041542560836304365, bias: -0.47972650956657575}
      swing_ankle: {phi_a_sw: -0.2926471012583657, dphi_a_sw: -0.16191537583685114, bias: 0.057390965471482674}
    init:
      upper_body: {phi_b: 0.009063693072873505, dphi_b: 0.4302626954444251, bias: 0.05936739567403808}
      inter_leg: {phi_il: 0.06588967330436789, dphi_il: -0.39187623943480965, bias: -0.1662653215324676}
      stance_knee: {phi_k_st: -0.2779537993285608, dphi_k_st: 0.6969896830507305, bias: 0.46935146725130367}
      swing_knee: {phi_k_sw: 0.2838666866602108, dphi_k_sw: 0.44854467239232826, bias: -0.08279057512052179}
      stance_ankle: {phi_a_st: -0.2809746339633543, dphi_a_st: -0.0716132890316094, bias: 0.26057789900816797}
      swing_ankle: {phi_a_sw: -0.26812076572017407, dphi_a_sw: -0.22979981339944647, bias: 0.0348374063033801}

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
    t_init: 0.7732801319551557
    learning_rates: {upper_body: 0.28307921134045083, inter_leg: 0.08326163371754185, stance_knee: 0.036008097151682475, swing_knee: 0.1819467567772437, stance_ankle: 0.026077580217888842, swing_ankle: 0.09312696220343986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2832152849611362, dphi_b: 2.2955731661697234, bias: 0.8695862870755695}
      inter_leg: {phi_il: -1.9768021362756196, dphi_il: -0.7097416668127379, bias: 1.1319106047968888}
      stance_knee: {phi_k_st: -2.3993671981390197, dphi_k_st: -2.3866993306139475, bias: 2.4392273986685407}
      swing_knee: {phi_k_sw: -0.015358948174300993, dphi_k_sw: -0.22041105899046215, bias: 0.08715525199525577}
      stance_ankle: {phi_a_st: -2.9076324019862745, dphi_a_st: -0.02342222244300169, bias: -0.4810885392420942}
      swing_ankle: {phi_a_sw: -0.3055924698792501, dphi_a_sw: -0.09274557102208604, bias: 0.07934685750327765}
    init:
      upper_body: {phi_b: 0.029342324738635073, dphi_b: 0.5028644622696207, bias: 0.039417455476487284}
      inter_leg: {phi_il: 0.06244228625736431, dphi_il: -0.4675517393971552, bias: -0.1083753917554098}
      stance_knee: {phi_k_st: -0.27600138923087747, dphi_k_st: 0.7423772258067471, bias: 0.46043364031555034}
      swing_knee: {phi_k_sw: 0.2881956575060133, dphi_k_sw: 0.4760599557692044, bias: -0.06962935701509741}
      stance_ankle: {phi_a_st: -0.27158179038447633, dphi_a_st: -0.006668344589798583, bias: 0.26080837099187903}
      swing_ankle: {phi_a_sw: -0.290691863583197, dphi_a_sw: -0.2141696422121239, bias: 0.08228712196713543}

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
    t_init: 0.8790970288562828
    learning_rates: {upper_body: 0.11653655402269722, inter_leg: 0.02982996189764242, stance_knee: 0.12991503336207577, swing_knee: 0.054055560117983174, stance_ankle: 0.12094036977442707, swing_ankle: 0.026962950735758794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2301707443017933, dphi_b: 2.2950070043530166, bias: 0.8157902586930582}
      inter_leg: {phi_il: -1.9603928687165832, dphi_il: -0.7248740690515483, bias: 1.0972581123892131}
      stance_knee: {phi_k_st: -2.3859356197691364, dphi_k_st: -2.2847844733146436, bias: 2.4394990434453176}
      swing_knee: {phi_k_sw: -0.01852816179641363, dphi_k_sw: -0.23331635239654977, bias: 0.09434779165200499}
      stance_ankle: {phi_a_st: -2.895363485978587, dphi_a_st: -0.04330224508894221, bias: -0.46572000278980485}
      swing_ankle: {phi_a_sw: -0.2586787422502045, dphi_a_sw: -0.12950010018581892, bias: 0.0576143780259724}
    init:
      upper_body: {phi_b: -0.017857061247277692, dphi_b: 0.4254171538964444, bias: -0.008351993747030158}
      inter_leg: {phi_il: 0.05593056035721585, dphi_il: -0.3889380415907052, bias: -0.13597416434463572}
      stance_knee: {phi_k_st: -0.32749093586334016, dphi_k_st: 0.7072785201082458, bias: 0.4625377380425807}
      swing_knee: {phi_k_sw: 0.2672158692908919, dphi_k_sw: 0.4463736964881351, bias: -0.07615392069395964}
      stance_ankle: {phi_a_st: -0.35175739484425583, dphi_a_st: -0.07559118937610684, bias: 0.2615642686713031}
      swing_ankle: {phi_a_sw: -0.27194351440296494, dphi_a_sw: -0.25585776936917964, bias: 0.03667436663132207}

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
    t_init: 0.7820826408481755
    learning_rates: {upper_body: 0.07583909451566856, inter_leg: 0.06133345902231542, stance_knee: 0.4822332927872476, swing_knee: 0.10302742011330503, stance_ankle: 0.06151974647008087, swing_ankle: 0.07148412376110488}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2277472885593703, dphi_b: 2.302400327451238, bias: 0.8178272231542976}
      inter_leg: {phi_il: -1.9840697544691506, dphi_il: -0.7209680755571982, bias: 1.0950141185439068}
      stance_knee: {phi_k_st: -2.3777568749470888, dphi_k_st: -2.287704130131393, bias: 2.4299091308551337}
      swing_knee: {phi_k_sw: -0.027391391680384236, dphi_k_sw: -0.23189317143628846, bias: 0.08764672512820236}
      stance_ankle: {phi_a_st: -2.898358989214725, dphi_a_st: -0.03806612232444204, bias: -0.4689265471061474}
      swing_ankle: {phi_a_sw: -0.2640302803008026, dphi_a_sw: -0.1285142848665631, bias: 0.05712314156218961}
    init:
      upper_body: {phi_b: -0.02461323616206659, dphi_b: 0.42067780027552343, bias: -0.013905012665019536}
      inter_leg: {phi_il: 0.08265808345973838, dphi_il: -0.3874187320976049, bias: -0.14034089314175174}
      stance_knee: {phi_k_st: -0.29332239126746756, dphi_k_st: 0.6997022069726427, bias: 0.48337048194469034}
      swing_knee: {phi_k_sw: 0.26457294823654753, dphi_k_sw: 0.44224777092109707, bias: -0.079824315036981}
      stance_ankle: {phi_a_st: -0.3559246780057056, dphi_a_st: -0.07178659106427675, bias: 0.26623163202589306}
      swing_ankle: {phi_a_sw: -0.2700704490785484, dphi_a_sw: -0.25536801157831424, bias: 0.03707010338107704}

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
    t_init: 0.7411137255457203
    learning_rates: {upper_body: 0.02221010525154618, inter_leg: 0.1030876169588003, stance_knee: 0.1832161043458384, swing_knee: 0.0992304931677325, stance_ankle: 0.07862741032514149, swing_ankle: 0.219082188260952}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.240602480299798, dphi_b: 2.240054259252272, bias: 0.8187026781213979}
      inter_leg: {phi_il: -1.9626914566053733, dphi_il: -0.7005655144908833, bias: 1.1086447699772175}
      stance_knee: {phi_k_st: -2.374933583445009, dphi_k_st: -2.3896295881698726, bias: 2.431693297735682}
      swing_knee: {phi_k_sw: -0.01969641382890035, dphi_k_sw: -0.23641078307726038, bias: 0.08466871304022718}
      stance_ankle: {phi_a_st: -2.9508908181563176, dphi_a_st: -0.06074066216037794, bias: -0.4800448664201326}
      swing_ankle: {phi_a_sw: -0.24541107463977752, dphi_a_sw: -0.08594243200208533, bias: 0.06548046947451552}
    init:
      upper_body: {phi_b: -0.025220344393501022, dphi_b: 0.37430935226449624, bias: -0.0025338521084172097}
      inter_leg: {phi_il: 0.07161339420866947, dphi_il: -0.393293686795886, bias: -0.17311771351071564}
      stance_knee: {phi_k_st: -0.2707341808330535, dphi_k_st: 0.7314722752340567, bias: 0.46856857119907086}
      swing_knee: {phi_k_sw: 0.27186845286313516, dphi_k_sw: 0.4491863198491576, bias: -0.07721308195281763}
      stance_ankle: {phi_a_st: -0.2889081422429871, dphi_a_st: -0.04912228742248079, bias: 0.24859960231322603}
      swing_ankle: {phi_a_sw: -0.28043523619222926, dphi_a_sw: -0.20107670319339502, bias: 0.07103831463247334}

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
    t_init: 0.8390838766035783
    learning_rates: {upper_body: 0.14182060228856608, inter_leg: 0.08494776721013118, stance_knee: 0.002668715004991336, swing_knee: 0.23177738684266788, stance_ankle: 0.012803712648306952, swing_ankle: 0.1097569924727099}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2785390704211552, dphi_b: 2.3021698018445362, bias: 0.8614063069784682}
      inter_leg: {phi_il: -1.9509071258258088, dphi_il: -0.7283731050339884, bias: 1.1309643498337012}
      stance_knee: {phi_k_st: -2.3994082924254965, dphi_k_st: -2.32222429202066, bias: 2.4490319839111687}
      swing_knee: {phi_k_sw: -0.031092608537130452, dphi_k_sw: -0.2044712109880932, bias: 0.07379883824273341}
      stance_ankle: {phi_a_st: -2.910693772236741, dphi_a_st: -0.030626595221029684, bias: -0.48179949027925784}
      swing_ankle: {phi_a_sw: -0.29367720793737145, dphi_a_sw: -0.04448437439492477, bias: 0.08288823133845286}
    init:
      upper_body: {phi_b: 0.036564830614965, dphi_b: 0.4955663426134691, bias: 0.01739744058360026}
      inter_leg: {phi_il: 0.08250809017939437, dphi_il: -0.44888256812543575, bias: -0.11577286181421748}
      stance_knee: {phi_k_st: -0.2754111428626113, dphi_k_st: 0.6361683544077676, bias: 0.47150648275738244}
      swing_knee: {phi_k_sw: 0.31324416619475925, dphi_k_sw: 0.4974817072223887, bias: -0.04830938613605172}
      stance_ankle: {phi_a_st: -0.27033711501318036, dphi_a_st: -0.06727037224887393, bias: 0.25880490698661873}
      swing_ankle: {phi_a_sw: -0.28970796330021364, dphi_a_sw: -0.033116495734952726, bias: 0.08853006482600635}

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
    t_init: 0.791090923187268
    learning_rates: {upper_body: 0.11579477199763233, inter_leg: 0.04199009932498976, stance_knee: 0.29810013649538003, swing_knee: 0.1897111758517755, stance_ankle: 0.13222539466625788, swing_ankle: 0.22537631049799264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.251558275889934, dphi_b: 2.2820568956257707, bias: 0.8314684538870842}
      inter_leg: {phi_il: -1.9437262663433637, dphi_il: -0.7102726621050183, bias: 1.1105321227465272}
      stance_knee: {phi_k_st: -2.4005151441992, dphi_k_st: -2.2864921906389806, bias: 2.4429310724044697}
      swing_knee: {phi_k_sw: -0.08991610633489278, dphi_k_sw: -0.1990835480012305, bias: 0.11327685919656941}
      stance_ankle: {phi_a_st: -2.928831699260549, dphi_a_st: -0.027579826362335576, bias: -0.5059060878537217}
      swing_ankle: {phi_a_sw: -0.2538369802321701, dphi_a_sw: -0.12107186306179557, bias: 0.03889866971505662}
    init:
      upper_body: {phi_b: -0.008114884442587521, dphi_b: 0.38935953524716904, bias: 0.09957750190882068}
      inter_leg: {phi_il: 0.1217833576212778, dphi_il: -0.426172085282168, bias: -0.09445732332333677}
      stance_knee: {phi_k_st: -0.2929703522669913, dphi_k_st: 0.7251954800695726, bias: 0.4088036046935992}
      swing_knee: {phi_k_sw: 0.2202540883169569, dphi_k_sw: 0.44330509703819787, bias: -0.10673119420382102}
      stance_ankle: {phi_a_st: -0.26176618142211117, dphi_a_st: -0.01106680818542968, bias: 0.19961498534562358}
      swing_ankle: {phi_a_sw: -0.2830838590318666, dphi_a_sw: -0.11032994968552338, bias: 0.03910549495230724}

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
    t_init: 0.7434237000414587
    learning_rates: {upper_body: 0.15489924566694926, inter_leg: 0.10276435755904025, stance_knee: 0.17575737151728965, swing_knee: 0.15802839501400381, stance_ankle: 0.05199199628451252, swing_ankle: 0.24577957608990164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.265979302934468, dphi_b: 2.254664133127456, bias: 0.8334912233028635}
      inter_leg: {phi_il: -1.9807963251558296, dphi_il: -0.720139454432319, bias: 1.1081738688296012}
      stance_knee: {phi_k_st: -2.3845507188437796, dphi_k_st: -2.334306021005429, bias: 2.456374473429051}
      swing_knee: {phi_k_sw: -0.09051762778249442, dphi_k_sw: -0.21834208813442677, bias: 0.09176041851072554}
      stance_ankle: {phi_a_st: -2.9011206028586396, dphi_a_st: -0.03261587703434888, bias: -0.48677848223194203}
      swing_ankle: {phi_a_sw: -0.3237068983435464, dphi_a_sw: -0.13204028729256417, bias: 0.08255356843603065}
    init:
      upper_body: {phi_b: -0.026551863868940387, dphi_b: 0.36595446632314244, bias: 0.036529861930860635}
      inter_leg: {phi_il: 0.09991493316021058, dphi_il: -0.4646764636773228, bias: -0.18355445936246276}
      stance_knee: {phi_k_st: -0.30326381746756825, dphi_k_st: 0.7008980140847579, bias: 0.4665600655454574}
      swing_knee: {phi_k_sw: 0.23078303091619198, dphi_k_sw: 0.45071075342529726, bias: -0.08507217960625102}
      stance_ankle: {phi_a_st: -0.3580547042221332, dphi_a_st: -0.03877569339618749, bias: 0.272748882341812}
      swing_ankle: {phi_a_sw: -0.28293621237960354, dphi_a_sw: -0.25840716191425595, bias: 0.06525621609549366}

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
    t_init: 0.8865247167174024
    learning_rates: {upper_body: 0.03516392895872418, inter_leg: 0.03814839314583317, stance_knee: 0.15448859376478713, swing_knee: 0.06628183322288718, stance_ankle: 0.06738956314047274, swing_ankle: 0.2041534129424022}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2431618630224666, dphi_b: 2.2503400391839015, bias: 0.8441632305123625}
      inter_leg: {phi_il: -1.950654497789428, dphi_il: -0.7347374382666859, bias: 1.1207402340888124}
      stance_knee: {phi_k_st: -2.382814963192895, dphi_k_st: -2.272961310917219, bias: 2.4799834444732536}
      swing_knee: {phi_k_sw: -0.020657535439803917, dphi_k_sw: -0.2221287155546209, bias: 0.09349518888586673}
      stance_ankle: {phi_a_st: -2.8929594412960147, dphi_a_st: -0.0354199788196637, bias: -0.4839544380630388}
      swing_ankle: {phi_a_sw: -0.2524827202499135, dphi_a_sw: -0.127355081741056, bias: 0.05924100953962895}
    init:
      upper_body: {phi_b: -0.03198432071415758, dphi_b: 0.38948219255083744, bias: 0.04279923039350948}
      inter_leg: {phi_il: 0.08033139250728832, dphi_il: -0.4112946798821036, bias: -0.0891551361613709}
      stance_knee: {phi_k_st: -0.29925457052650434, dphi_k_st: 0.7282880874986231, bias: 0.4683696677792144}
      swing_knee: {phi_k_sw: 0.24500358543477568, dphi_k_sw: 0.4550751970537206, bias: -0.08486557016441641}
      stance_ankle: {phi_a_st: -0.3516531676749917, dphi_a_st: -0.036499303843786426, bias: 0.278716268386618}
      swing_ankle: {phi_a_sw: -0.23653012500605702, dphi_a_sw: -0.25210593849055635, bias: 0.10162829525793686}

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
    t_init: 0.8493260082906621
    learning_rates: {upper_body: 0.0008464008692664615, inter_leg: 0.02753851154752321, stance_knee: 0.23623999065246715, swing_knee: 0.19527727672188916, stance_ankle: 0.09248162992214685, swing_ankle: 0.10319500468225079}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.251599272055528, dphi_b: 2.2596429087911813, bias: 0.8314320632495901}
      inter_leg: {phi_il: -1.9554478436089833, dphi_il: -0.7273186393003501, bias: 1.109825429824083}
      stance_knee: {phi_k_st: -2.399286407553811, dphi_k_st: -2.292693191154419, bias: 2.4474955060608354}
      swing_knee: {phi_k_sw: -0.09171929678340245, dphi_k_sw: -0.2300046181470478, bias: 0.10040251553422722}
      stance_ankle: {phi_a_st: -2.928716805786185, dphi_a_st: -0.028268519479040518, bias: -0.4740247335430417}
      swing_ankle: {phi_a_sw: -0.31276310322273543, dphi_a_sw: -0.13843676251133938, bias: 0.04558080201247483}
    init:
      upper_body: {phi_b: -0.008158147669265274, dphi_b: 0.38970274587512, bias: 0.09960563272474399}
      inter_leg: {phi_il: 0.07543169013447806, dphi_il: -0.41382721539094175, bias: -0.09515744275907227}
      stance_knee: {phi_k_st: -0.2928934129941416, dphi_k_st: 0.7210367312705104, bias: 0.47066858482623597}
      swing_knee: {phi_k_sw: 0.24002034669828784, dphi_k_sw: 0.4083870284237166, bias: -0.0741719078436967}
      stance_ankle: {phi_a_st: -0.2591698882583415, dphi_a_st: -0.009923178680120822, bias: 0.2630113703351355}
      swing_ankle: {phi_a_sw: -0.2679968152124825, dphi_a_sw: -0.150499342730869, bias: 0.0367419256445341}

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
    t_init: 0.8753121476103927
    learning_rates: {upper_body: 0.07202176102973343, inter_leg: 0.021248540224344623, stance_knee: 0.20751899758023362, swing_knee: 0.054995258219444655, stance_ankle: 0.11974120795675014, swing_ankle: 0.13112543681069788}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2650781416189807, dphi_b: 2.240438980260418, bias: 0.832673209042188}
      inter_leg: {phi_il: -1.943728262671169, dphi_il: -0.7255369108086172, bias: 1.1123048271520501}
      stance_knee: {phi_k_st: -2.381128460544386, dphi_k_st: -2.3043095474081836, bias: 2.429848002741566}
      swing_knee: {phi_k_sw: -0.031224037316454917, dphi_k_sw: -0.24260228287017702, bias: 0.0732326395476384}
      stance_ankle: {phi_a_st: -2.8995233724080083, dphi_a_st: -0.03000282408660621, bias: -0.504486357161427}
      swing_ankle: {phi_a_sw: -0.2956451624961886, dphi_a_sw: -0.15653517186887675, bias: 0.05785816870464018}
    init:
      upper_body: {phi_b: -0.02815143118690658, dphi_b: 0.3500499504667399, bias: 0.09447219359130617}
      inter_leg: {phi_il: 0.12056813561240899, dphi_il: -0.45264706994160603, bias: -0.09572791974153923}
      stance_knee: {phi_k_st: -0.3112562932530993, dphi_k_st: 0.7334334367154409, bias: 0.47477605149980207}
      swing_knee: {phi_k_sw: 0.2610448098582882, dphi_k_sw: 0.46518770664584086, bias: -0.05652628571420308}
      stance_ankle: {phi_a_st: -0.2760809105290558, dphi_a_st: -0.014399338973553963, bias: 0.20447796564227222}
      swing_ankle: {phi_a_sw: -0.2605888258920608, dphi_a_sw: -0.25227337848341447, bias: 0.03529722495098496}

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
    t_init: 0.8726758163606112
    learning_rates: {upper_body: 0.4827688067158383, inter_leg: 0.16758452576615923, stance_knee: 0.03518212521128121, swing_knee: 0.17422413514160973, stance_ankle: 0.028953112471778078, swing_ankle: 0.24117377182806207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2553014078891271, dphi_b: 2.2335344183336874, bias: 0.8062831046589923}
      inter_leg: {phi_il: -1.9554767853369985, dphi_il: -0.7271877517325408, bias: 1.1013688612514274}
      stance_knee: {phi_k_st: -2.4333949098579195, dphi_k_st: -2.2418097165058986, bias: 2.4475958952063186}
      swing_knee: {phi_k_sw: -0.026622987264378936, dphi_k_sw: -0.24661348504447225, bias: 0.09005014118990262}
      stance_ankle: {phi_a_st: -2.898698778250706, dphi_a_st: -0.0332844416334043, bias: -0.49990418911366374}
      swing_ankle: {phi_a_sw: -0.27724608528918426, dphi_a_sw: -0.14124465403300893, bias: 0.05591276938829203}
    init:
      upper_body: {phi_b: -0.018158951111632106, dphi_b: 0.47091897134588623, bias: 0.07453376307761714}
      inter_leg: {phi_il: 0.12081226651783285, dphi_il: -0.46939329216392367, bias: -0.22288850527006376}
      stance_knee: {phi_k_st: -0.2993232549992604, dphi_k_st: 0.6936131829053722, bias: 0.45530466590480567}
      swing_knee: {phi_k_sw: 0.24690037338390708, dphi_k_sw: 0.45088693511318106, bias: -0.06352234030714103}
      stance_ankle: {phi_a_st: -0.2758749422876394, dphi_a_st: -0.0476614898777686, bias: 0.2688075531937256}
      swing_ankle: {phi_a_sw: -0.2941854312880247, dphi_a_sw: -0.2441097986711374, bias: 0.049417485472681606}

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
    t_init: 0.7965829746002432
    learning_rates: {upper_body: 0.18159831859455217, inter_leg: 0.17755137426921824, stance_knee: 0.004925210993081644, swing_knee: 0.15173703495456553, stance_ankle: 0.14643949552087565, swing_ankle: 0.1522172974047441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2266217076491097, dphi_b: 2.3616889957646126, bias: 0.8317044462371516}
      inter_leg: {phi_il: -1.9669513539302548, dphi_il: -0.6939604379809461, bias: 1.1242896588745706}
      stance_knee: {phi_k_st: -2.3958271281949495, dphi_k_st: -2.323233818846838, bias: 2.4248485523156402}
      swing_knee: {phi_k_sw: -0.03954604837840062, dphi_k_sw: -0.21256748934930753, bias: 0.0968201522009742}
      stance_ankle: {phi_a_st: -2.803123313642133, dphi_a_st: -0.03838723634206015, bias: -0.4909668699821398}
      swing_ankle: {phi_a_sw: -0.29876532480480006, dphi_a_sw: -0.09419422008846486, bias: 0.06807259916831661}
    init:
      upper_body: {phi_b: -0.015950914982486637, dphi_b: 0.45280192626393684, bias: 0.0036962839583985626}
      inter_leg: {phi_il: 0.08319647832695647, dphi_il: -0.4844941328406345, bias: -0.20687310413856064}
      stance_knee: {phi_k_st: -0.2703388998814171, dphi_k_st: 0.6321577395570326, bias: 0.4682369651192038}
      swing_knee: {phi_k_sw: 0.28703665946053303, dphi_k_sw: 0.4784785784707032, bias: -0.09499972150882219}
      stance_ankle: {phi_a_st: -0.16225821573566088, dphi_a_st: -0.03801616479521568, bias: 0.24355884101758674}
      swing_ankle: {phi_a_sw: -0.2739347350357779, dphi_a_sw: -0.07954521639562358, bias: 0.03999805839282536}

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
    t_init: 0.7924978769675095
    learning_rates: {upper_body: 0.09814271621151308, inter_leg: 0.09739799329175328, stance_knee: 0.22540644891037545, swing_knee: 0.07873504091327704, stance_ankle: 1.8078884824548197e-05, swing_ankle: 0.11090804592214477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2756263716748844, dphi_b: 2.3020349818010213, bias: 0.8402027047795263}
      inter_leg: {phi_il: -1.9479032072255413, dphi_il: -0.7111474808388771, bias: 1.10362465494946}
      stance_knee: {phi_k_st: -2.4656671371300423, dphi_k_st: -2.2706838970082024, bias: 2.454473911851614}
      swing_knee: {phi_k_sw: -0.08156797026847334, dphi_k_sw: -0.21375061154834832, bias: 0.09352696732834684}
      stance_ankle: {phi_a_st: -2.8818828176293882, dphi_a_st: -0.022018287744632947, bias: -0.5184690394724644}
      swing_ankle: {phi_a_sw: -0.3069830396260451, dphi_a_sw: -0.06568244711918515, bias: 0.06082085767122453}
    init:
      upper_body: {phi_b: -0.044918550315066676, dphi_b: 0.4451906317899742, bias: 0.10446187893041677}
      inter_leg: {phi_il: 0.1296052440239647, dphi_il: -0.4487700058838472, bias: -0.1264231474592662}
      stance_knee: {phi_k_st: -0.15561021640587827, dphi_k_st: 0.7031764676954978, bias: 0.4580911940218146}
      swing_knee: {phi_k_sw: 0.23866471856234872, dphi_k_sw: 0.4489428005030451, bias: -0.10541816492445286}
      stance_ankle: {phi_a_st: -0.35817682184883454, dphi_a_st: -0.08110266163202456, bias: 0.2686552953744022}
      swing_ankle: {phi_a_sw: -0.27463289633973587, dphi_a_sw: -0.027890588576982622, bias: 0.05751379395465522}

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
    t_init: 0.9415502055731103
    learning_rates: {upper_body: 0.09888535224320882, inter_leg: 0.029188155890992287, stance_knee: 0.4211130632836568, swing_knee: 0.050089891401809715, stance_ankle: 0.21535398546544754, swing_ankle: 0.18652816547195866}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2260144428294735, dphi_b: 2.2668902188970423, bias: 0.8148522297803884}
      inter_leg: {phi_il: -1.975043481237683, dphi_il: -0.7149224237203535, bias: 1.109158352366275}
      stance_knee: {phi_k_st: -2.428802040080901, dphi_k_st: -2.2344495770432795, bias: 2.4595432979430396}
      swing_knee: {phi_k_sw: -0.036953942382247876, dphi_k_sw: -0.2414083769890334, bias: 0.10409457461182671}
      stance_ankle: {phi_a_st: -2.8871519764803772, dphi_a_st: -0.030666915407313148, bias: -0.5055674837800357}
      swing_ankle: {phi_a_sw: -0.26086407368224307, dphi_a_sw: -0.1648922100540957, bias: 0.08267646529343263}
    init:
      upper_body: {phi_b: -0.024089335357810493, dphi_b: 0.38789300872328675, bias: 0.004201157006271668}
      inter_leg: {phi_il: 0.08672739988888001, dphi_il: -0.45349879938761567, bias: -0.12780305504098433}
      stance_knee: {phi_k_st: -0.22334711851236946, dphi_k_st: 0.6867285553367202, bias: 0.5296222272841513}
      swing_knee: {phi_k_sw: 0.24108991447513642, dphi_k_sw: 0.44327679551635935, bias: -0.06591206094536083}
      stance_ankle: {phi_a_st: -0.37088902131896634, dphi_a_st: -0.09047276985510487, bias: 0.2657522342507262}
      swing_ankle: {phi_a_sw: -0.28227996128503, dphi_a_sw: -0.24461311257412238, bias: 0.061749503571421054}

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
    t_init: 0.8770127019977896
    learning_rates: {upper_body: 0.08201267987718183, inter_leg: 0.12857669222324095, stance_knee: 0.11231511240106797, swing_knee: 0.033795434722970585, stance_ankle: 0.28657087162133965, swing_ankle: 0.04527175603739239}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2557745693290543, dphi_b: 2.2344914096718647, bias: 0.8666226784762634}
      inter_leg: {phi_il: -1.9359679073335692, dphi_il: -0.728537723750704, bias: 1.1112486232293635}
      stance_knee: {phi_k_st: -2.3938344763493364, dphi_k_st: -2.3115989538551496, bias: 2.451734675440718}
      swing_knee: {phi_k_sw: -0.046788485529660764, dphi_k_sw: -0.25327987760104786, bias: 0.09651555452872683}
      stance_ankle: {phi_a_st: -2.934333195209338, dphi_a_st: -0.02693169831748208, bias: -0.5049865717481136}
      swing_ankle: {phi_a_sw: -0.31103050371171503, dphi_a_sw: -0.020349218440006263, bias: 0.06789181389550171}
    init:
      upper_body: {phi_b: -0.006846728790495502, dphi_b: 0.4561548610852568, bias: 0.024330045713229876}
      inter_leg: {phi_il: 0.1436566539199608, dphi_il: -0.32618345872830223, bias: -0.20864609443169885}
      stance_knee: {phi_k_st: -0.2792609467755165, dphi_k_st: 0.7154199920711457, bias: 0.44303701556582475}
      swing_knee: {phi_k_sw: 0.2312545652208326, dphi_k_sw: 0.4389130069883771, bias: -0.06274901391572907}
      stance_ankle: {phi_a_st: -0.28191784459491376, dphi_a_st: -0.0818970685552514, bias: 0.23353858603739722}
      swing_ankle: {phi_a_sw: -0.2894620553735928, dphi_a_sw: -0.04163697676371417, bias: 0.03281363687688052}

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
    t_init: 0.7898033865959481
    learning_rates: {upper_body: 0.18346498794554114, inter_leg: 0.07985741733635733, stance_knee: 0.17764593374247856, swing_knee: 0.01386179768594864, stance_ankle: 0.2343224059226997, swing_ankle: 0.17843531417079542}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2344553494739348, dphi_b: 2.39621447927685, bias: 0.8529934844044829}
      inter_leg: {phi_il: -1.9514992714800352, dphi_il: -0.7278229569256233, bias: 1.1209454058872597}
      stance_knee: {phi_k_st: -2.350593553912752, dphi_k_st: -2.23642162492378, bias: 2.4035338374592996}
      swing_knee: {phi_k_sw: -0.04764724166876521, dphi_k_sw: -0.22514245178522552, bias: 0.1054025885779727}
      stance_ankle: {phi_a_st: -2.894316914640227, dphi_a_st: -0.05124570944116525, bias: -0.5012049528118353}
      swing_ankle: {phi_a_sw: -0.3161333099194103, dphi_a_sw: -0.1517334947419374, bias: 0.08196667616491687}
    init:
      upper_body: {phi_b: -0.020473631106491134, dphi_b: 0.4688445207092398, bias: 0.09540167905087872}
      inter_leg: {phi_il: 0.11840598043821726, dphi_il: -0.4474292277020634, bias: -0.10329929082358039}
      stance_knee: {phi_k_st: -0.3041465846264406, dphi_k_st: 0.6745583357426296, bias: 0.45090663414031495}
      swing_knee: {phi_k_sw: 0.212971967910876, dphi_k_sw: 0.46412121972918935, bias: -0.10782272482880562}
      stance_ankle: {phi_a_st: -0.3886474325738871, dphi_a_st: -0.027795382270390696, bias: 0.22372418648027506}
      swing_ankle: {phi_a_sw: -0.3074467111813753, dphi_a_sw: -0.28884901000494695, bias: 0.060498999065506764}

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
    t_init: 0.8613074247255555
    learning_rates: {upper_body: 0.12412382133898164, inter_leg: 0.052022009437131256, stance_knee: 0.20276581895126755, swing_knee: 0.037014384932585825, stance_ankle: 0.13775144672522766, swing_ankle: 0.07538403182832697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2330469106636879, dphi_b: 2.298523592890494, bias: 0.8128263919944696}
      inter_leg: {phi_il: -1.9510714160273317, dphi_il: -0.7290314666648113, bias: 1.1080003928557804}
      stance_knee: {phi_k_st: -2.3949240108408145, dphi_k_st: -2.313245490494795, bias: 2.485795445512994}
      swing_knee: {phi_k_sw: -0.08054519415397246, dphi_k_sw: -0.1720189896760204, bias: 0.12113682913840607}
      stance_ankle: {phi_a_st: -2.9156409886578065, dphi_a_st: -0.039866104053199646, bias: -0.5091259539486231}
      swing_ankle: {phi_a_sw: -0.26952586474706597, dphi_a_sw: -0.10262899855923235, bias: 0.050977008387160495}
    init:
      upper_body: {phi_b: -0.03132490993528893, dphi_b: 0.4417846518570189, bias: -0.0018228824221778726}
      inter_leg: {phi_il: 0.07719468142007244, dphi_il: -0.38727932880623955, bias: -0.2030442074451967}
      stance_knee: {phi_k_st: -0.25805268480135934, dphi_k_st: 0.630991285516488, bias: 0.4095885889215179}
      swing_knee: {phi_k_sw: 0.21287338457029803, dphi_k_sw: 0.40093465431353914, bias: -0.05627577918412358}
      stance_ankle: {phi_a_st: -0.25833024130196897, dphi_a_st: -0.03841421155768875, bias: 0.2258159908434714}
      swing_ankle: {phi_a_sw: -0.3066212853358254, dphi_a_sw: -0.08015463788016844, bias: 0.042286611194123795}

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
    t_init: 0.8613074247255555
    learning_rates: {upper_body: 0.12412382133898164, inter_leg: 0.052022009437131256, stance_knee: 0.20276581895126755, swing_knee: 0.037014384932585825, stance_ankle: 0.13775144672522766, swing_ankle: 0.07538403182832697}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2330469106636879, dphi_b: 2.298523592890494, bias: 0.8128263919944696}
      inter_leg: {phi_il: -1.9510714160273317, dphi_il: -0.7290314666648113, bias: 1.1080003928557804}
      stance_knee: {phi_k_st: -2.3949240108408145, dphi_k_st: -2.313245490494795, bias: 2.485795445512994}
      swing_knee: {phi_k_sw: -0.08054519415397246, dphi_k_sw: -0.1720189896760204, bias: 0.12113682913840607}
      stance_ankle: {phi_a_st: -2.9156409886578065, dphi_a_st: -0.039866104053199646, bias: -0.5091259539486231}
      swing_ankle: {phi_a_sw: -0.26952586474706597, dphi_a_sw: -0.10262899855923235, bias: 0.050977008387160495}
    init:
      upper_body: {phi_b: -0.03132490993528893, dphi_b: 0.4417846518570189, bias: -0.0018228824221778726}
      inter_leg: {phi_il: 0.07719468142007244, dphi_il: -0.38727932880623955, bias: -0.2030442074451967}
      stance_knee: {phi_k_st: -0.25805268480135934, dphi_k_st: 0.630991285516488, bias: 0.4095885889215179}
      swing_knee: {phi_k_sw: 0.21287338457029803, dphi_k_sw: 0.40093465431353914, bias: -0.05627577918412358}
      stance_ankle: {phi_a_st: -0.25833024130196897, dphi_a_st: -0.03841421155768875, bias: 0.2258159908434714}
      swing_ankle: {phi_a_sw: -0.3066212853358254, dphi_a_sw: -0.08015463788016844, bias: 0.042286611194123795}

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
    t_init: 0.8382200149229044
    learning_rates: {upper_body: 0.05817258586603989, inter_leg: 0.3283436436473293, stance_knee: 0.004540281023088741, swing_knee: 0.10580075787154088, stance_ankle: 0.3996242068975391, swing_ankle: 0.1774817143427719}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2700973451931088, dphi_b: 2.233890086702531, bias: 0.8641355954541342}
      inter_leg: {phi_il: -1.9338836509789799, dphi_il: -0.7092376204796772, bias: 1.087403602250138}
      stance_knee: {phi_k_st: -2.3741726129647107, dphi_k_st: -2.327445945031102, bias: 2.462824135961184}
      swing_knee: {phi_k_sw: -0.05105126878679759, dphi_k_sw: -0.21890138721321464, bias: 0.10763573283527335}
      stance_ankle: {phi_a_st: -2.7721713409973705, dphi_a_st: -0.027823440960033568, bias: -0.5240363994037789}
      swing_ankle: {phi_a_sw: -0.33753082808642937, dphi_a_sw: -0.09326664721573756, bias: 0.07714219978949403}
    init:
      upper_body: {phi_b: -0.06389569482749563, dphi_b: 0.4582899535943145, bias: -0.026485745032776342}
      inter_leg: {phi_il: 0.15257304660549414, dphi_il: -0.3978649980232087, bias: -0.1944527592987459}
      stance_knee: {phi_k_st: -0.29216813091594357, dphi_k_st: 0.6167795943465251, bias: 0.4123689398740734}
      swing_knee: {phi_k_sw: 0.24319338271625676, dphi_k_sw: 0.4802673123148165, bias: -0.06687570844173175}
      stance_ankle: {phi_a_st: -0.16332842257045194, dphi_a_st: -0.0063741516607478815, bias: 0.25878576584450047}
      swing_ankle: {phi_a_sw: -0.28050062301045586, dphi_a_sw: -0.07509448283452197, bias: 0.04997553336541666}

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
    t_init: 0.8026390873623599
    learning_rates: {upper_body: 0.02930042978427399, inter_leg: 0.008032080519538649, stance_knee: 0.44817919401390865, swing_knee: 0.07833888046580219, stance_ankle: 0.16569211168642478, swing_ankle: 0.13495769585950865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2745142188841025, dphi_b: 2.289672154652095, bias: 0.86466644807584}
      inter_leg: {phi_il: -1.9585765836574947, dphi_il: -0.6950472128124183, bias: 1.120446569579466}
      stance_knee: {phi_k_st: -2.3942891322637623, dphi_k_st: -2.3366447764659894, bias: 2.4537019733441876}
      swing_knee: {phi_k_sw: -0.05568581951019165, dphi_k_sw: -0.23915825783938294, bias: 0.09461432829571809}
      stance_ankle: {phi_a_st: -2.900420442830981, dphi_a_st: -0.05505059266647008, bias: -0.4965687785975612}
      swing_ankle: {phi_a_sw: -0.3081460061769662, dphi_a_sw: -0.14532177473292116, bias: 0.056327706472725794}
    init:
      upper_body: {phi_b: -0.056814210258786135, dphi_b: 0.38008752394387635, bias: 0.02674260959880481}
      inter_leg: {phi_il: 0.07167217663567603, dphi_il: -0.48422095326754255, bias: -0.11839127618631684}
      stance_knee: {phi_k_st: -0.26675458563582055, dphi_k_st: 0.6381335681206137, bias: 0.48728249301317506}
      swing_knee: {phi_k_sw: 0.220395555812604, dphi_k_sw: 0.43832555676888024, bias: -0.07631741324981493}
      stance_ankle: {phi_a_st: -0.24418872275416012, dphi_a_st: -0.044365830210469054, bias: 0.24209601090431807}
      swing_ankle: {phi_a_sw: -0.26065496894201073, dphi_a_sw: -0.2823507948568369, bias: 0.028500952821125157}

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
    t_init: 0.9400239471841566
    learning_rates: {upper_body: 0.19309328678891197, inter_leg: 0.19029296268271514, stance_knee: 0.008035398264430532, swing_knee: 0.0810415556347793, stance_ankle: 0.09526839868887538, swing_ankle: 0.11874076328257945}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2470209541898578, dphi_b: 2.2845698884338885, bias: 0.8679688536220709}
      inter_leg: {phi_il: -1.9123072204257394, dphi_il: -0.719810359349352, bias: 1.1101634356732202}
      stance_knee: {phi_k_st: -2.3930135876163705, dphi_k_st: -2.3478522421746226, bias: 2.4686081919890492}
      swing_knee: {phi_k_sw: -0.06924229460465789, dphi_k_sw: -0.21311611713887604, bias: 0.11343334288518356}
      stance_ankle: {phi_a_st: -2.8941697537040207, dphi_a_st: -0.03088031743901275, bias: -0.5033638325383742}
      swing_ankle: {phi_a_sw: -0.33895560750439013, dphi_a_sw: -0.07110616892781188, bias: 0.07765207092497833}
    init:
      upper_body: {phi_b: -0.028045645676849806, dphi_b: 0.5211295217338685, bias: 0.02119070183240929}
      inter_leg: {phi_il: 0.13021182460822986, dphi_il: -0.4729602588194928, bias: -0.2163253635111837}
      stance_knee: {phi_k_st: -0.23248938628693683, dphi_k_st: 0.6481410241253771, bias: 0.45774446506399097}
      swing_knee: {phi_k_sw: 0.24228471870984924, dphi_k_sw: 0.4615691312003023, bias: -0.057448790599903175}
      stance_ankle: {phi_a_st: -0.2874542699230278, dphi_a_st: -0.04476152053805661, bias: 0.21484453038728252}
      swing_ankle: {phi_a_sw: -0.32833445557773, dphi_a_sw: -0.0749252205617894, bias: 0.03059192408666361}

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
    t_init: 0.7484398554129696
    learning_rates: {upper_body: 0.18892034032612978, inter_leg: 0.06198590832005973, stance_knee: 0.5211235171376848, swing_knee: 0.35829670194306523, stance_ankle: 0.1604905165263839, swing_ankle: 0.16148479546264072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2375458731714484, dphi_b: 2.281072492706217, bias: 0.8333059713262824}
      inter_leg: {phi_il: -1.927107711715892, dphi_il: -0.7081809339198898, bias: 1.1087070781444932}
      stance_knee: {phi_k_st: -2.379299707864215, dphi_k_st: -2.350635394674015, bias: 2.4387003401431437}
      swing_knee: {phi_k_sw: -0.04108546457791846, dphi_k_sw: -0.20137698959957534, bias: 0.0898561789484521}
      stance_ankle: {phi_a_st: -2.896091055202252, dphi_a_st: -0.03227712566209211, bias: -0.4828631160760357}
      swing_ankle: {phi_a_sw: -0.3170342841582766, dphi_a_sw: -0.08025180202406784, bias: 0.06388721219051327}
    init:
      upper_body: {phi_b: -0.007141047767151999, dphi_b: 0.372963944246616, bias: 0.009515856602799163}
      inter_leg: {phi_il: 0.13704705384985927, dphi_il: -0.4232125262769801, bias: -0.20715900224419456}
      stance_knee: {phi_k_st: -0.27003043803489707, dphi_k_st: 0.6060791031248286, bias: 0.44576453086182244}
      swing_knee: {phi_k_sw: 0.2703885367825505, dphi_k_sw: 0.47540631134165745, bias: -0.04037802488658993}
      stance_ankle: {phi_a_st: -0.27604832876434804, dphi_a_st: -0.05099310404837251, bias: 0.25637467466346026}
      swing_ankle: {phi_a_sw: -0.2969666535889083, dphi_a_sw: -0.06701763945181467, bias: 0.024439221166519438}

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
    t_init: 0.9581035062348782
    learning_rates: {upper_body: 0.13705058895046857, inter_leg: 0.11507755588332355, stance_knee: 0.03449842741930537, swing_knee: 0.030002443146688387, stance_ankle: 0.017774483222910926, swing_ankle: 0.2593897731057434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.238352869656241, dphi_b: 2.2684557895508135, bias: 0.8673689816943376}
      inter_leg: {phi_il: -1.9550495717870173, dphi_il: -0.7101242074681626, bias: 1.131481045322929}
      stance_knee: {phi_k_st: -2.394702551319258, dphi_k_st: -2.356349125001098, bias: 2.4625088500595784}
      swing_knee: {phi_k_sw: -0.050368897503226887, dphi_k_sw: -0.2148311306565268, bias: 0.10155339966770217}
      stance_ankle: {phi_a_st: -2.896629780559746, dphi_a_st: -0.041297873131718586, bias: -0.5046398155162108}
      swing_ankle: {phi_a_sw: -0.2996614074305862, dphi_a_sw: -0.1686502994602824, bias: 0.061889241126632105}
    init:
      upper_body: {phi_b: -0.031595887720173146, dphi_b: 0.38247502706235054, bias: 0.02155789434395926}
      inter_leg: {phi_il: 0.07165971490180906, dphi_il: -0.44330341622926567, bias: -0.20478551373448187}
      stance_knee: {phi_k_st: -0.26858378883513123, dphi_k_st: 0.655812884372685, bias: 0.48643566416587186}
      swing_knee: {phi_k_sw: 0.23036638804313161, dphi_k_sw: 0.46645073112483865, bias: -0.08866766936795865}
      stance_ankle: {phi_a_st: -0.2900236483446965, dphi_a_st: -0.040135944822385985, bias: 0.22772694253564632}
      swing_ankle: {phi_a_sw: -0.27825644865885296, dphi_a_sw: -0.2874762586706091, bias: 0.02453348128144942}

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
    t_init: 0.8180265870489546
    learning_rates: {upper_body: 0.06391461936935885, inter_leg: 0.22802409543063962, stance_knee: 0.08093193528745915, swing_knee: 0.16096204356424412, stance_ankle: 0.2505394507807008, swing_ankle: 0.20177623042413748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.2749400416316814, dphi_b: 2.2624142485688745, bias: 0.8675060243689924}
      inter_leg: {phi_il: -1.944009545819349, dphi_il: -0.7363876008465168, bias: 1.1305388344068201}
      stance_knee: {phi_k_st: -2.4006337235926294, dphi_k_st: -2.3488368309756624, bias: 2.479034914673276}
      swing_knee: {phi_k_sw: -0.05690902148751423, dphi_k_sw: -0.19651686736074084, bias: 0.11197800387719116}
      stance_ankle: {phi_a_st: -2.91570461470621, dphi_a_st: -0.008894209919329599, bias: -0.5020916215947246}
      swing_ankle: {phi_a_sw: -0.32947126299979373, dphi_a_sw: -0.12727251980434928, bias: 0.07653879079186728}
    init:
      upper_body: {phi_b: -0.04939200596089171, dphi_b: 0.36845615738357335, bias: 0.03868514632369592}
      inter_leg: {phi_il: 0.0687056716507562, dphi_il: -0.44711794287897616, bias: -0.20531854569151695}
      stance_knee: {phi_k_st: -0.24540066859822998, dphi_k_st: 0.6510455438718167, bias: 0.46826241249141837}
      swing_knee: {phi_k_sw: 0.2447953010936536, dphi_k_sw: 0.4562142879257566, bias: -0.05745630340514778}
      stance_ankle: {phi_a_st: -0.2884937586247407, dphi_a_st: 0.0007388289532412099, bias: 0.21749293411010778}
      swing_ankle: {phi_a_sw: -0.3234840002286927, dphi_a_sw: -0.30098693272054045, bias: 0.018933083213759642}

