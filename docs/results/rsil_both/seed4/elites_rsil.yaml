# tournament candidates: the best of each of the stage's last generations
- generation: 2950
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2567346659983617
    learning_rates: {upper_body: 1.0657544301428588, inter_leg: 1.2288034069714273, stance_knee: 1.1806221975584181, swing_knee: 0.6895298725234831, stance_ankle: 0.9192901430153833, swing_ankle: 1.1593947253112733}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0324951859930958, phi_k_st: -0.11303909383629639, phi_k_sw: -0.33927579180760314, dphi_b: 1.6374993813985057, bias: 0.3370249916269232}
      inter_leg: {phi_t_st: -0.6455887665816207, phi_il: -1.6408849161445533, phi_k_st: -0.587570141819228, phi_a_sw: 0.7462351486243286, dphi_b: 0.30618820843627836, dphi_il: -1.4824478980471958, bias: 0.9600378259432949}
      stance_knee: {phi_k_st: -2.0959294094772445, dphi_k_st: -2.4453424695644137, bias: 2.1201089131818622}
      swing_knee: {phi_k_st: 0.045938916813509686, phi_k_sw: -0.17206780109062797, dphi_t_st: -0.37112755555727234, dphi_il: -0.5109357111609164, dphi_k_sw: -0.41881075452433614, bias: 0.012724617417472892}
      stance_ankle: {phi_k_sw: -0.6324423016688118, phi_a_st: -2.9279606434488246, phi_a_sw: 0.4177962208807084, dphi_a_st: 0.11503921475002808, DS: -0.6378864051261384, bias: -0.0827000708589341}
      swing_ankle: {phi_a_sw: -0.6980890769307204, dphi_t_st: 0.17372286806291365, dphi_a_sw: -0.6627112150364223, DS: -0.5069896847610983, bias: 0.22667165929665548}
    init:
      upper_body: {phi_b: 0.011341171458110774, phi_k_st: 0.1642996220347295, phi_k_sw: -0.09288240856157923, dphi_b: -0.40794954712219406, bias: -0.18146465978074974}
      inter_leg: {phi_t_st: -0.09026423538190806, phi_il: -0.10455637518970445, phi_k_st: -0.02227516413110396, phi_a_sw: -0.28400834000701974, dphi_b: 0.021530162847281493, dphi_il: 0.0466170541985354, bias: 0.1858246816558017}
      stance_knee: {phi_k_st: -0.1603631467539356, dphi_k_st: 0.660957862124116, bias: 0.18839239313875017}
      swing_knee: {phi_k_st: -0.010264420950646273, phi_k_sw: 0.021013675807775294, dphi_t_st: -0.07599538766875677, dphi_il: 0.2823850717626031, dphi_k_sw: -0.28176456605707556, bias: -0.38682599683670815}
      stance_ankle: {phi_k_sw: 0.2189737509548548, phi_a_st: 0.7785221399032773, phi_a_sw: -0.12319449862866996, dphi_a_st: -0.7458178300734414, DS: 0.09564535999582569, bias: -0.16988271246781647}
      swing_ankle: {phi_a_sw: -0.24782797242767693, dphi_t_st: -0.5292120865515209, dphi_a_sw: -0.1074432447035423, DS: 0.06646090573880051, bias: 0.18030413623778102}

- generation: 2951
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3571499485703724
    learning_rates: {upper_body: 1.066399140374926, inter_leg: 1.2287138654385297, stance_knee: 1.1234077823416369, swing_knee: 0.6984254876752497, stance_ankle: 0.8991732546918665, swing_ankle: 1.1528518976462465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0369137050238995, phi_k_st: -0.13494383392748974, phi_k_sw: -0.30361253592514104, dphi_b: 1.6266101727704967, bias: 0.3320068353006966}
      inter_leg: {phi_t_st: -0.5871884045468972, phi_il: -1.652407586765288, phi_k_st: -0.5841705078895447, phi_a_sw: 0.7872929758660446, dphi_b: 0.2763817508578514, dphi_il: -1.499050737642457, bias: 0.9997668559270751}
      stance_knee: {phi_k_st: -2.090458365172514, dphi_k_st: -2.4309209949845827, bias: 2.1304278429428405}
      swing_knee: {phi_k_st: 0.054328776872843355, phi_k_sw: -0.16400339810464667, dphi_t_st: -0.3669866233719972, dphi_il: -0.5305964235117907, dphi_k_sw: -0.45620828422998055, bias: 0.018788466859942815}
      stance_ankle: {phi_k_sw: -0.615066768155902, phi_a_st: -2.9210284073591235, phi_a_sw: 0.39798279461417174, dphi_a_st: 0.11785087890988823, DS: -0.6593591389589754, bias: -0.058952611901714864}
      swing_ankle: {phi_a_sw: -0.7252167820308748, dphi_t_st: 0.17670478290433086, dphi_a_sw: -0.7145152765963522, DS: -0.4667944595401577, bias: 0.2390304406301334}
    init:
      upper_body: {phi_b: 0.0018722623422464265, phi_k_st: 0.15609007625773286, phi_k_sw: -0.05113734687953175, dphi_b: -0.4062030603399959, bias: -0.17989565567885746}
      inter_leg: {phi_t_st: -0.07023164761856428, phi_il: -0.04920316082826558, phi_k_st: -0.02186825103818221, phi_a_sw: -0.31152327134206764, dphi_b: 0.04047618563951667, dphi_il: 0.1093388752967234, bias: 0.13462790933974403}
      stance_knee: {phi_k_st: -0.07822993435792856, dphi_k_st: 0.6837771884796584, bias: 0.18471063301232363}
      swing_knee: {phi_k_st: -0.00012658184984362295, phi_k_sw: 0.024891021180897213, dphi_t_st: -0.06687366431192569, dphi_il: 0.2568257209884235, dphi_k_sw: -0.2882885876344163, bias: -0.3908325961262936}
      stance_ankle: {phi_k_sw: 0.23245231301311642, phi_a_st: 0.7619372201427241, phi_a_sw: -0.11004863912682276, dphi_a_st: -0.7367631633465512, DS: 0.06330924633880378, bias: -0.21746302390286382}
      swing_ankle: {phi_a_sw: -0.2068420648242433, dphi_t_st: -0.5501481183346443, dphi_a_sw: -0.09099430949833354, DS: 0.09725149445074968, bias: 0.1446876946503731}

- generation: 2952
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.24456682143498432
    learning_rates: {upper_body: 1.0618901561964567, inter_leg: 1.2266041033259067, stance_knee: 1.1704384748963388, swing_knee: 0.7571462358432832, stance_ankle: 0.8975261170386483, swing_ankle: 1.1706527316560418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0486558257775214, phi_k_st: -0.11662363580979486, phi_k_sw: -0.33053874112035275, dphi_b: 1.6378648471279365, bias: 0.32395272979220957}
      inter_leg: {phi_t_st: -0.6522952611778144, phi_il: -1.6614527618977253, phi_k_st: -0.5108316027663604, phi_a_sw: 0.7457211703720615, dphi_b: 0.22401739531323903, dphi_il: -1.5059486112160207, bias: 0.9784145398997383}
      stance_knee: {phi_k_st: -2.1005537748688394, dphi_k_st: -2.42466786316044, bias: 2.1388813637330086}
      swing_knee: {phi_k_st: 0.04726810152239681, phi_k_sw: -0.1723138947036575, dphi_t_st: -0.3688551523711252, dphi_il: -0.5075172086637053, dphi_k_sw: -0.4351389904174256, bias: 0.004696747845085688}
      stance_ankle: {phi_k_sw: -0.6110842684296756, phi_a_st: -2.930013022213134, phi_a_sw: 0.4078500206787412, dphi_a_st: 0.12436596015404175, DS: -0.6506285472961522, bias: -0.10418481395652665}
      swing_ankle: {phi_a_sw: -0.7105419939300147, dphi_t_st: 0.1928003812421597, dphi_a_sw: -0.7123530082372792, DS: -0.5094263909485903, bias: 0.217217550477755}
    init:
      upper_body: {phi_b: -0.015403339606894828, phi_k_st: 0.19405448317986776, phi_k_sw: -0.059202265876821064, dphi_b: -0.40086388592993294, bias: -0.2010279131116562}
      inter_leg: {phi_t_st: -0.10222762384942383, phi_il: -0.041175594097642244, phi_k_st: 0.05235725990014439, phi_a_sw: -0.32570608765386494, dphi_b: 0.01563431783070279, dphi_il: 0.07401226450715223, bias: 0.14567066109846538}
      stance_knee: {phi_k_st: -0.09437789196912308, dphi_k_st: 0.6820752862493494, bias: 0.193315051745101}
      swing_knee: {phi_k_st: 0.06835174458949783, phi_k_sw: 0.019307531638212413, dphi_t_st: -0.06865512797225977, dphi_il: 0.2667294439224833, dphi_k_sw: -0.3090300361792586, bias: -0.38101811543426645}
      stance_ankle: {phi_k_sw: 0.2363525179869053, phi_a_st: 0.7742210895305222, phi_a_sw: -0.12678788252227025, dphi_a_st: -0.7157649612958501, DS: 0.06839292842014441, bias: -0.22668674171169376}
      swing_ankle: {phi_a_sw: -0.23712932743563603, dphi_t_st: -0.5708395774012137, dphi_a_sw: -0.11678529646340433, DS: 0.06789741676071702, bias: 0.14378686990049558}

- generation: 2953
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23738502384694263
    learning_rates: {upper_body: 1.0701443700935975, inter_leg: 1.2321437044129027, stance_knee: 1.169938149632505, swing_knee: 0.7051643573854514, stance_ankle: 0.9337098015898501, swing_ankle: 1.1308721174891374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0449775399706833, phi_k_st: -0.11521381987442522, phi_k_sw: -0.3087936743859208, dphi_b: 1.6493719355918532, bias: 0.3152228645539354}
      inter_leg: {phi_t_st: -0.6110122357744426, phi_il: -1.6463504324817502, phi_k_st: -0.5713041030124746, phi_a_sw: 0.7818230141217952, dphi_b: 0.2859741859729822, dphi_il: -1.4905826279782595, bias: 0.9966030518165173}
      stance_knee: {phi_k_st: -2.0927028177198657, dphi_k_st: -2.3849939713557227, bias: 2.1206228588225344}
      swing_knee: {phi_k_st: 0.055023583573071744, phi_k_sw: -0.1829811315269736, dphi_t_st: -0.36120858597760847, dphi_il: -0.516682267018308, dphi_k_sw: -0.4335977533612846, bias: 0.01011714870768079}
      stance_ankle: {phi_k_sw: -0.6183845258315898, phi_a_st: -2.94328496234437, phi_a_sw: 0.4086890026054348, dphi_a_st: 0.13901952285172917, DS: -0.6706062406579191, bias: -0.10305686325552912}
      swing_ankle: {phi_a_sw: -0.7170170437948735, dphi_t_st: 0.171898275786932, dphi_a_sw: -0.7151557899801844, DS: -0.47405146562928385, bias: 0.2267915170595524}
    init:
      upper_body: {phi_b: -0.006945842856901946, phi_k_st: 0.16720720633134828, phi_k_sw: -0.08629690765105105, dphi_b: -0.4130733623729959, bias: -0.19711722238935267}
      inter_leg: {phi_t_st: -0.09600306457286752, phi_il: -0.03374388912062706, phi_k_st: 0.0030298842346828878, phi_a_sw: -0.31574558389247687, dphi_b: 0.06759658251320368, dphi_il: 0.07547093176407621, bias: 0.19570901367127794}
      stance_knee: {phi_k_st: -0.19258493640735763, dphi_k_st: 0.6543063005603663, bias: 0.17082716222511327}
      swing_knee: {phi_k_st: 0.014051449518422627, phi_k_sw: -0.00394543135918389, dphi_t_st: -0.08062316659602184, dphi_il: 0.28248802631684017, dphi_k_sw: -0.31517331033570956, bias: -0.39834836232963533}
      stance_ankle: {phi_k_sw: 0.2457227292619372, phi_a_st: 0.7724925229472198, phi_a_sw: -0.13133705556161843, dphi_a_st: -0.7396250187007345, DS: 0.05760497312214924, bias: -0.23986786307833471}
      swing_ankle: {phi_a_sw: -0.23038168946286178, dphi_t_st: -0.5807697551432973, dphi_a_sw: -0.06686067596803058, DS: 0.06975926149301193, bias: 0.1306947153069068}

- generation: 2954
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1729551655558178
    learning_rates: {upper_body: 1.062776517357915, inter_leg: 1.2256037896994392, stance_knee: 1.1557638683407632, swing_knee: 0.7640147224830625, stance_ankle: 0.8953576799080911, swing_ankle: 1.1650025189325264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0394364964746778, phi_k_st: -0.11868834662638754, phi_k_sw: -0.3350870108735562, dphi_b: 1.6341925926051692, bias: 0.33093177227896986}
      inter_leg: {phi_t_st: -0.6563902674648578, phi_il: -1.6721312799028996, phi_k_st: -0.5161954982762568, phi_a_sw: 0.7389358786458977, dphi_b: 0.22040635822603072, dphi_il: -1.5054438769965004, bias: 0.9712089306283056}
      stance_knee: {phi_k_st: -2.098480183176822, dphi_k_st: -2.4174619571096168, bias: 2.142526213531318}
      swing_knee: {phi_k_st: 0.044057495458739014, phi_k_sw: -0.17196209501004375, dphi_t_st: -0.368991302804352, dphi_il: -0.5075724766800004, dphi_k_sw: -0.4319459837629306, bias: 0.011419202784952717}
      stance_ankle: {phi_k_sw: -0.609443705910448, phi_a_st: -2.9370357577990593, phi_a_sw: 0.41289951950472736, dphi_a_st: 0.12783589862069566, DS: -0.646673009916336, bias: -0.10135294655729687}
      swing_ankle: {phi_a_sw: -0.7142222096303894, dphi_t_st: 0.19330710216294916, dphi_a_sw: -0.7239344070213174, DS: -0.5106149415890721, bias: 0.21000960683525802}
    init:
      upper_body: {phi_b: -0.01368795824959782, phi_k_st: 0.19942996725978085, phi_k_sw: -0.06308349693194253, dphi_b: -0.40542733771755496, bias: -0.20507918944842904}
      inter_leg: {phi_t_st: -0.10955827671655503, phi_il: -0.0337994033225301, phi_k_st: 0.0553772468724045, phi_a_sw: -0.3247383821613273, dphi_b: 0.02359240432819011, dphi_il: 0.07293137580720038, bias: 0.1501952386134576}
      stance_knee: {phi_k_st: -0.09424194507616017, dphi_k_st: 0.6829628158275609, bias: 0.2072814866094378}
      swing_knee: {phi_k_st: 0.06607487931861641, phi_k_sw: 0.02932701282861714, dphi_t_st: -0.0714596730873732, dphi_il: 0.2651492975063508, dphi_k_sw: -0.3071472245416674, bias: -0.3842861130805315}
      stance_ankle: {phi_k_sw: 0.2407207229100111, phi_a_st: 0.7701006492450501, phi_a_sw: -0.12377086638974844, dphi_a_st: -0.716651393244845, DS: 0.0624859423244437, bias: -0.22736503159338392}
      swing_ankle: {phi_a_sw: -0.23751623151375223, dphi_t_st: -0.5669044086497066, dphi_a_sw: -0.11133033409805336, DS: 0.06985218088805599, bias: 0.14021141045916505}

- generation: 2955
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.28425425030625
    learning_rates: {upper_body: 1.060407982903232, inter_leg: 1.2343801725980104, stance_knee: 1.1397515878830853, swing_knee: 0.7656215430213956, stance_ankle: 0.9528648303212495, swing_ankle: 1.119760895390856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0595008681865559, phi_k_st: -0.1416102153055486, phi_k_sw: -0.31877332801365194, dphi_b: 1.6483588091030932, bias: 0.32014908314296464}
      inter_leg: {phi_t_st: -0.6577654025388486, phi_il: -1.6453156991380216, phi_k_st: -0.5602742776038272, phi_a_sw: 0.7752001660163983, dphi_b: 0.27566814611671986, dphi_il: -1.535690062543848, bias: 0.9814801670417517}
      stance_knee: {phi_k_st: -2.0970297478293904, dphi_k_st: -2.3992716021963103, bias: 2.127032000770131}
      swing_knee: {phi_k_st: 0.04317770957298939, phi_k_sw: -0.18412807488676083, dphi_t_st: -0.3681061443303445, dphi_il: -0.5238392713736515, dphi_k_sw: -0.46595301802219136, bias: 0.014951727714693445}
      stance_ankle: {phi_k_sw: -0.5976519870109182, phi_a_st: -2.9416681203575608, phi_a_sw: 0.38436389856897196, dphi_a_st: 0.11975452883319225, DS: -0.6584136339414324, bias: -0.06022504401084802}
      swing_ankle: {phi_a_sw: -0.704437855538615, dphi_t_st: 0.2003936959639794, dphi_a_sw: -0.7258376051290841, DS: -0.4785010168748775, bias: 0.23185497594767632}
    init:
      upper_body: {phi_b: 0.05598412971849159, phi_k_st: 0.16578403310416087, phi_k_sw: -0.06389172965656718, dphi_b: -0.39572210154698373, bias: -0.2048093240631288}
      inter_leg: {phi_t_st: -0.07670406239800791, phi_il: -0.03441227512714547, phi_k_st: -0.021636590488003767, phi_a_sw: -0.32150917061879347, dphi_b: 0.053384383497717916, dphi_il: 0.10589831291982188, bias: 0.15141865200977875}
      stance_knee: {phi_k_st: -0.2050291354572429, dphi_k_st: 0.68810627672985, bias: 0.18026564463622427}
      swing_knee: {phi_k_st: 0.023865164435868287, phi_k_sw: 0.018681217173551704, dphi_t_st: -0.06803177689894713, dphi_il: 0.2384634926505763, dphi_k_sw: -0.29007786498332133, bias: -0.3882666541085042}
      stance_ankle: {phi_k_sw: 0.21729912171886584, phi_a_st: 0.7675503383091614, phi_a_sw: -0.11278618014918287, dphi_a_st: -0.7325934529351815, DS: 0.0580513885680467, bias: -0.21033798018865427}
      swing_ankle: {phi_a_sw: -0.22157177059385172, dphi_t_st: -0.6029479641217406, dphi_a_sw: -0.07704012497952853, DS: 0.1071702978288374, bias: 0.1384397578697178}

- generation: 2956
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20578566155122743
    learning_rates: {upper_body: 1.0327541289657567, inter_leg: 1.1957559273823157, stance_knee: 1.1402128965391942, swing_knee: 0.7757190668827851, stance_ankle: 0.8952351296446555, swing_ankle: 1.1673638260911072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.058243274324888, phi_k_st: -0.09373697718481837, phi_k_sw: -0.34179612978693485, dphi_b: 1.6447213585114335, bias: 0.30060656744000075}
      inter_leg: {phi_t_st: -0.611212958065342, phi_il: -1.651106433730362, phi_k_st: -0.5161180613070755, phi_a_sw: 0.7617128064308683, dphi_b: 0.2355062054157256, dphi_il: -1.5289798537477588, bias: 0.9344683493752182}
      stance_knee: {phi_k_st: -2.1193470780354877, dphi_k_st: -2.4290920471869053, bias: 2.1106906309470723}
      swing_knee: {phi_k_st: 0.03611744543302655, phi_k_sw: -0.1822189689750374, dphi_t_st: -0.38482355058347323, dphi_il: -0.5188264102222993, dphi_k_sw: -0.4333930238691543, bias: 0.00785749634978911}
      stance_ankle: {phi_k_sw: -0.6431287402297076, phi_a_st: -2.9322815032159486, phi_a_sw: 0.4102054395821846, dphi_a_st: 0.09777369011237912, DS: -0.6843804293064955, bias: -0.06660509031001154}
      swing_ankle: {phi_a_sw: -0.7085858957494984, dphi_t_st: 0.18399180010180752, dphi_a_sw: -0.7080437228321591, DS: -0.5227502880308116, bias: 0.2281590606519105}
    init:
      upper_body: {phi_b: -0.006653199129793889, phi_k_st: 0.1807126733200135, phi_k_sw: -0.05790584730085698, dphi_b: -0.3982460369184934, bias: -0.21285372816335094}
      inter_leg: {phi_t_st: -0.06800204271986587, phi_il: -0.04389987709504449, phi_k_st: 0.05514650507278677, phi_a_sw: -0.32836085057431924, dphi_b: 0.007561659091743664, dphi_il: 0.09135590127507555, bias: 0.223880411370628}
      stance_knee: {phi_k_st: -0.11643037871930709, dphi_k_st: 0.7181115871219885, bias: 0.17512101209240644}
      swing_knee: {phi_k_st: 0.052698213727858205, phi_k_sw: 0.021405820428738, dphi_t_st: -0.07345567531004284, dphi_il: 0.3035279402344715, dphi_k_sw: -0.31046865662630746, bias: -0.40847009074146223}
      stance_ankle: {phi_k_sw: 0.22948357085284857, phi_a_st: 0.7637702343583079, phi_a_sw: -0.14139811202180644, dphi_a_st: -0.7380261371148978, DS: 0.07280399004267649, bias: -0.19947776255697655}
      swing_ankle: {phi_a_sw: -0.2185015076433474, dphi_t_st: -0.5592338280646311, dphi_a_sw: -0.11199224980620848, DS: 0.06667179333572702, bias: 0.1475805071912251}

- generation: 2957
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3419683169216515
    learning_rates: {upper_body: 1.037717273795523, inter_leg: 1.1989736090636112, stance_knee: 1.1528542253693126, swing_knee: 0.6855662057759878, stance_ankle: 0.9302331299355764, swing_ankle: 1.1541479893923676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.024280331905057, phi_k_st: -0.11603848044037093, phi_k_sw: -0.33167707500544175, dphi_b: 1.631320602508731, bias: 0.31912822534799956}
      inter_leg: {phi_t_st: -0.6164031463299966, phi_il: -1.6341861914659233, phi_k_st: -0.5620279018212141, phi_a_sw: 0.7876271565419382, dphi_b: 0.23101992458872148, dphi_il: -1.5193462780256521, bias: 0.93736593302294}
      stance_knee: {phi_k_st: -2.0961263406283557, dphi_k_st: -2.446961296971457, bias: 2.110642935222417}
      swing_knee: {phi_k_st: 0.061096323583819674, phi_k_sw: -0.1660354734243277, dphi_t_st: -0.36915358206953947, dphi_il: -0.5193198234289315, dphi_k_sw: -0.48507560190096527, bias: 0.008898803383159737}
      stance_ankle: {phi_k_sw: -0.6015227429827296, phi_a_st: -2.925713978830078, phi_a_sw: 0.40030112192784356, dphi_a_st: 0.10557644552590888, DS: -0.6724662069762672, bias: -0.10390243976176246}
      swing_ankle: {phi_a_sw: -0.7381575762620467, dphi_t_st: 0.19157078064704033, dphi_a_sw: -0.7316430663386276, DS: -0.4908505058891729, bias: 0.2474840013558784}
    init:
      upper_body: {phi_b: -0.012057322554395029, phi_k_st: 0.15572309605712578, phi_k_sw: -0.01673399921322368, dphi_b: -0.4070309264093751, bias: -0.19790139293504813}
      inter_leg: {phi_t_st: -0.0686683966691962, phi_il: -0.04543054241114575, phi_k_st: -0.022802120619404835, phi_a_sw: -0.2793706810372928, dphi_b: 0.018498206092587437, dphi_il: 0.08916985185248862, bias: 0.23920137149052287}
      stance_knee: {phi_k_st: -0.08405379817462413, dphi_k_st: 0.6463867864405006, bias: 0.17576563814847437}
      swing_knee: {phi_k_st: 0.0014809891636607662, phi_k_sw: 0.018252651259921593, dphi_t_st: -0.05780622622727626, dphi_il: 0.27676460494180977, dphi_k_sw: -0.29459546768999156, bias: -0.39193000768717684}
      stance_ankle: {phi_k_sw: 0.22233608635633648, phi_a_st: 0.7566645501991953, phi_a_sw: -0.1269632629303934, dphi_a_st: -0.7418845408754161, DS: 0.053117984629357795, bias: -0.24139824952698694}
      swing_ankle: {phi_a_sw: -0.21199814167102543, dphi_t_st: -0.5451954337914305, dphi_a_sw: -0.09542965094785143, DS: 0.07975695888690619, bias: 0.1970994186371723}

- generation: 2958
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12846124492830358
    learning_rates: {upper_body: 1.0396294032482583, inter_leg: 1.2475773616233354, stance_knee: 1.148311781571891, swing_knee: 0.7867916875030978, stance_ankle: 0.8945575766340125, swing_ankle: 1.1721956255608839}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0428613786471435, phi_k_st: -0.13154228232558157, phi_k_sw: -0.31362141951069894, dphi_b: 1.6504181350681675, bias: 0.3031116919135003}
      inter_leg: {phi_t_st: -0.6208190141021135, phi_il: -1.6578290980116301, phi_k_st: -0.4816980402551059, phi_a_sw: 0.7801528401859136, dphi_b: 0.28692168285144276, dphi_il: -1.505201497299387, bias: 0.9373256262149169}
      stance_knee: {phi_k_st: -2.0822497956468338, dphi_k_st: -2.392512548105291, bias: 2.1148908380776783}
      swing_knee: {phi_k_st: 0.03692128914066154, phi_k_sw: -0.18223022272783557, dphi_t_st: -0.3584033003974234, dphi_il: -0.5120883836140503, dphi_k_sw: -0.4792029099953704, bias: 0.004994372451117578}
      stance_ankle: {phi_k_sw: -0.6527769928000537, phi_a_st: -2.9426353720970373, phi_a_sw: 0.38957324327339854, dphi_a_st: 0.11068998444678836, DS: -0.6930591070179998, bias: -0.1059928956063176}
      swing_ankle: {phi_a_sw: -0.7275834792382728, dphi_t_st: 0.17046947527962256, dphi_a_sw: -0.7282364404156109, DS: -0.47439829682377516, bias: 0.25324849272953304}
    init:
      upper_body: {phi_b: -0.013094259861751209, phi_k_st: 0.1686104689115977, phi_k_sw: -0.07953766279468608, dphi_b: -0.41655903503431935, bias: -0.20672826839920896}
      inter_leg: {phi_t_st: -0.06878186165155967, phi_il: -0.03709771634417807, phi_k_st: 0.042833969422793015, phi_a_sw: -0.2874002857911364, dphi_b: 0.08006563718659154, dphi_il: 0.04295100420570651, bias: 0.2464958185926015}
      stance_knee: {phi_k_st: -0.060545575087596316, dphi_k_st: 0.6712140672543508, bias: 0.16882534271159572}
      swing_knee: {phi_k_st: 0.06356164099620967, phi_k_sw: 0.018629691071202673, dphi_t_st: -0.0896074644940298, dphi_il: 0.2964171931466115, dphi_k_sw: -0.31002232265709523, bias: -0.39747885647957987}
      stance_ankle: {phi_k_sw: 0.21520088279907168, phi_a_st: 0.7698808896278871, phi_a_sw: -0.12969186309473735, dphi_a_st: -0.7534128095077006, DS: 0.06726127397815095, bias: -0.20632522178947457}
      swing_ankle: {phi_a_sw: -0.20720819965668166, dphi_t_st: -0.608173581083398, dphi_a_sw: -0.07400663867159547, DS: 0.08821803959979108, bias: 0.20569179466879167}

- generation: 2959
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12846124492830358
    learning_rates: {upper_body: 1.1053948349123515, inter_leg: 1.2475773616233354, stance_knee: 1.1596476618047638, swing_knee: 0.6961361981515426, stance_ankle: 0.8945575766340125, swing_ankle: 1.1721956255608839}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0428613786471435, phi_k_st: -0.14961191882494818, phi_k_sw: -0.3072454826319075, dphi_b: 1.6243944720929635, bias: 0.34020708298808156}
      inter_leg: {phi_t_st: -0.6242195685943309, phi_il: -1.6578290980116301, phi_k_st: -0.5234599954205098, phi_a_sw: 0.7723117538336955, dphi_b: 0.28692168285144276, dphi_il: -1.5174643743894796, bias: 0.9781405080544929}
      stance_knee: {phi_k_st: -2.0947541419531643, dphi_k_st: -2.436692651185241, bias: 2.131144084674993}
      swing_knee: {phi_k_st: 0.04205094277060479, phi_k_sw: -0.18211005199455324, dphi_t_st: -0.3584033003974234, dphi_il: -0.5120883836140503, dphi_k_sw: -0.4081516741248829, bias: 0.004994372451117578}
      stance_ankle: {phi_k_sw: -0.6527769928000537, phi_a_st: -2.944480638458175, phi_a_sw: 0.40978920344746234, dphi_a_st: 0.11800317500892579, DS: -0.6930591070179998, bias: -0.1059928956063176}
      swing_ankle: {phi_a_sw: -0.7275834792382728, dphi_t_st: 0.19980575548006385, dphi_a_sw: -0.7282364404156109, DS: -0.5025619991068511, bias: 0.23342510081370318}
    init:
      upper_body: {phi_b: -0.013094259861751209, phi_k_st: 0.15554191453805885, phi_k_sw: -0.050117795939131064, dphi_b: -0.4138982445208695, bias: -0.18480604565432013}
      inter_leg: {phi_t_st: -0.0768161419336354, phi_il: -0.03709771634417807, phi_k_st: -0.00573013803813919, phi_a_sw: -0.30766538163408674, dphi_b: 0.08006563718659154, dphi_il: -0.0058914233205008305, bias: 0.13443115714262696}
      stance_knee: {phi_k_st: -0.08252527345331659, dphi_k_st: 0.7277747159386401, bias: 0.19308376230869392}
      swing_knee: {phi_k_st: 0.07446096661311788, phi_k_sw: -0.004448035224033036, dphi_t_st: -0.0896074644940298, dphi_il: 0.2964171931466115, dphi_k_sw: -0.28795681558569397, bias: -0.39747885647957987}
      stance_ankle: {phi_k_sw: 0.21520088279907168, phi_a_st: 0.7290320290453004, phi_a_sw: -0.13958453902998255, dphi_a_st: -0.7318770706670228, DS: 0.06726127397815095, bias: -0.20632522178947457}
      swing_ankle: {phi_a_sw: -0.20720819965668166, dphi_t_st: -0.6005882657739319, dphi_a_sw: -0.07400663867159547, DS: 0.11543024037917773, bias: 0.15573944446604948}

- generation: 2960
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12846124492830358
    learning_rates: {upper_body: 1.1053948349123515, inter_leg: 1.2475773616233354, stance_knee: 1.1596476618047638, swing_knee: 0.6961361981515426, stance_ankle: 0.8945575766340125, swing_ankle: 1.1721956255608839}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0428613786471435, phi_k_st: -0.14961191882494818, phi_k_sw: -0.3072454826319075, dphi_b: 1.6243944720929635, bias: 0.34020708298808156}
      inter_leg: {phi_t_st: -0.6242195685943309, phi_il: -1.6578290980116301, phi_k_st: -0.5234599954205098, phi_a_sw: 0.7723117538336955, dphi_b: 0.28692168285144276, dphi_il: -1.5174643743894796, bias: 0.9781405080544929}
      stance_knee: {phi_k_st: -2.0947541419531643, dphi_k_st: -2.436692651185241, bias: 2.131144084674993}
      swing_knee: {phi_k_st: 0.04205094277060479, phi_k_sw: -0.18211005199455324, dphi_t_st: -0.3584033003974234, dphi_il: -0.5120883836140503, dphi_k_sw: -0.4081516741248829, bias: 0.004994372451117578}
      stance_ankle: {phi_k_sw: -0.6527769928000537, phi_a_st: -2.944480638458175, phi_a_sw: 0.40978920344746234, dphi_a_st: 0.11800317500892579, DS: -0.6930591070179998, bias: -0.1059928956063176}
      swing_ankle: {phi_a_sw: -0.7275834792382728, dphi_t_st: 0.19980575548006385, dphi_a_sw: -0.7282364404156109, DS: -0.5025619991068511, bias: 0.23342510081370318}
    init:
      upper_body: {phi_b: -0.013094259861751209, phi_k_st: 0.15554191453805885, phi_k_sw: -0.050117795939131064, dphi_b: -0.4138982445208695, bias: -0.18480604565432013}
      inter_leg: {phi_t_st: -0.0768161419336354, phi_il: -0.03709771634417807, phi_k_st: -0.00573013803813919, phi_a_sw: -0.30766538163408674, dphi_b: 0.08006563718659154, dphi_il: -0.0058914233205008305, bias: 0.13443115714262696}
      stance_knee: {phi_k_st: -0.08252527345331659, dphi_k_st: 0.7277747159386401, bias: 0.19308376230869392}
      swing_knee: {phi_k_st: 0.07446096661311788, phi_k_sw: -0.004448035224033036, dphi_t_st: -0.0896074644940298, dphi_il: 0.2964171931466115, dphi_k_sw: -0.28795681558569397, bias: -0.39747885647957987}
      stance_ankle: {phi_k_sw: 0.21520088279907168, phi_a_st: 0.7290320290453004, phi_a_sw: -0.13958453902998255, dphi_a_st: -0.7318770706670228, DS: 0.06726127397815095, bias: -0.20632522178947457}
      swing_ankle: {phi_a_sw: -0.20720819965668166, dphi_t_st: -0.6005882657739319, dphi_a_sw: -0.07400663867159547, DS: 0.11543024037917773, bias: 0.15573944446604948}

- generation: 2961
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29778906687899226
    learning_rates: {upper_body: 1.0624238333479685, inter_leg: 1.2250646644112768, stance_knee: 1.161415439170255, swing_knee: 0.7854785091449247, stance_ankle: 0.9696383685223594, swing_ankle: 1.1172234280533166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0257587360375364, phi_k_st: -0.10905220469730001, phi_k_sw: -0.33943777048571205, dphi_b: 1.6289025963459696, bias: 0.3292164050620909}
      inter_leg: {phi_t_st: -0.6299085632734898, phi_il: -1.6590926209153614, phi_k_st: -0.5213735178589052, phi_a_sw: 0.7673083114007558, dphi_b: 0.3205058892826539, dphi_il: -1.562989943690271, bias: 0.9836877251871751}
      stance_knee: {phi_k_st: -2.122892870092382, dphi_k_st: -2.422678980890151, bias: 2.142764325842895}
      swing_knee: {phi_k_st: 0.05538051583356491, phi_k_sw: -0.1695062863319822, dphi_t_st: -0.3593110539252927, dphi_il: -0.5100946536379812, dphi_k_sw: -0.4271805239450709, bias: 0.00901674534189608}
      stance_ankle: {phi_k_sw: -0.6025653161643729, phi_a_st: -2.923877035896172, phi_a_sw: 0.41615688209587975, dphi_a_st: 0.13024983799838505, DS: -0.6614249196174194, bias: -0.10278028005015705}
      swing_ankle: {phi_a_sw: -0.7478923644797825, dphi_t_st: 0.18407962636352626, dphi_a_sw: -0.7324654824823353, DS: -0.5012599118759391, bias: 0.20885753621728065}
    init:
      upper_body: {phi_b: -0.010185749986265211, phi_k_st: 0.17497549720165162, phi_k_sw: -0.021751760214431762, dphi_b: -0.3943791860775789, bias: -0.1989334055658557}
      inter_leg: {phi_t_st: -0.07589040130876308, phi_il: -0.08362755887896756, phi_k_st: -0.027751501633468522, phi_a_sw: -0.2507354252654642, dphi_b: 0.06884552664773723, dphi_il: 0.08707169019993682, bias: 0.1892684424024073}
      stance_knee: {phi_k_st: -0.08128731993144073, dphi_k_st: 0.6524224938491383, bias: 0.20593462002911847}
      swing_knee: {phi_k_st: 0.05410547235995618, phi_k_sw: 0.03824764279065989, dphi_t_st: -0.05215696479717743, dphi_il: 0.2620163535430036, dphi_k_sw: -0.3300750969847478, bias: -0.3880423656920241}
      stance_ankle: {phi_k_sw: 0.24835780174338562, phi_a_st: 0.7522129159147638, phi_a_sw: -0.11572127432370714, dphi_a_st: -0.7535130810036332, DS: 0.0646124443241319, bias: -0.2584116131422587}
      swing_ankle: {phi_a_sw: -0.21269757944936338, dphi_t_st: -0.5849151285193291, dphi_a_sw: -0.09918336412497723, DS: 0.08386357303831664, bias: 0.14062721088106062}

- generation: 2962
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.32766964801313536
    learning_rates: {upper_body: 1.0600832350244647, inter_leg: 1.2254377089272686, stance_knee: 1.169642036192883, swing_knee: 0.7794527491765129, stance_ankle: 0.8959003359356992, swing_ankle: 1.1466137222574537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0447680630779481, phi_k_st: -0.14041554297345837, phi_k_sw: -0.31316661721562244, dphi_b: 1.6481026720607668, bias: 0.3189833106559822}
      inter_leg: {phi_t_st: -0.6165071144911556, phi_il: -1.6690813042772485, phi_k_st: -0.555442036927865, phi_a_sw: 0.7819681437016773, dphi_b: 0.2575503480781689, dphi_il: -1.5241802669536229, bias: 0.9862309385280413}
      stance_knee: {phi_k_st: -2.1359911209795825, dphi_k_st: -2.3939145642288553, bias: 2.1304930909031206}
      swing_knee: {phi_k_st: 0.04663605941384157, phi_k_sw: -0.1729297317113879, dphi_t_st: -0.35250526949492794, dphi_il: -0.5121717308474177, dphi_k_sw: -0.46970366246408124, bias: 0.0028853056238988574}
      stance_ankle: {phi_k_sw: -0.6330639926155077, phi_a_st: -2.941620725015111, phi_a_sw: 0.4227037384980024, dphi_a_st: 0.11489087197891835, DS: -0.6659221642640488, bias: -0.10604172299335579}
      swing_ankle: {phi_a_sw: -0.7320926018646793, dphi_t_st: 0.13312101122258513, dphi_a_sw: -0.7015658409834709, DS: -0.49350625657133645, bias: 0.22249991394644345}
    init:
      upper_body: {phi_b: 0.07338011398842093, phi_k_st: 0.15838045804266776, phi_k_sw: -0.09898629049659984, dphi_b: -0.4132208230283248, bias: -0.19155685537310616}
      inter_leg: {phi_t_st: -0.12328863070842973, phi_il: -0.05571493271147153, phi_k_st: 0.025802184439220943, phi_a_sw: -0.24846845690183375, dphi_b: 0.04597222463759979, dphi_il: 0.08384509833043405, bias: 0.19073998757448857}
      stance_knee: {phi_k_st: -0.05866748942092332, dphi_k_st: 0.6989320589502132, bias: 0.19946867058757273}
      swing_knee: {phi_k_st: 0.0569049708921233, phi_k_sw: 0.020804621298007198, dphi_t_st: -0.057205449382528355, dphi_il: 0.3000003052445826, dphi_k_sw: -0.2935079975117387, bias: -0.38140170636449205}
      stance_ankle: {phi_k_sw: 0.23372962457158625, phi_a_st: 0.7489672234224792, phi_a_sw: -0.10539524357898954, dphi_a_st: -0.7628676047384974, DS: 0.061665527417608036, bias: -0.25453500500717724}
      swing_ankle: {phi_a_sw: -0.20516671569811146, dphi_t_st: -0.6083470325915818, dphi_a_sw: -0.14058999890107512, DS: 0.0905713950520006, bias: 0.13609058256729364}

- generation: 2963
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14364484500068703
    learning_rates: {upper_body: 1.065154322634069, inter_leg: 1.226849629142197, stance_knee: 1.1745660421773765, swing_knee: 0.6879922616991426, stance_ankle: 0.9164941031250263, swing_ankle: 1.1249534248436277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0253502667614263, phi_k_st: -0.11205500593240772, phi_k_sw: -0.3268580272422066, dphi_b: 1.6397338739221472, bias: 0.34165888866592087}
      inter_leg: {phi_t_st: -0.6324694906808951, phi_il: -1.6593996170180265, phi_k_st: -0.521013401025981, phi_a_sw: 0.7553429591485158, dphi_b: 0.2748851967411641, dphi_il: -1.5470463700208055, bias: 0.98413527040683}
      stance_knee: {phi_k_st: -2.1247618673955793, dphi_k_st: -2.418803431836616, bias: 2.1358447363820146}
      swing_knee: {phi_k_st: 0.04922424480214112, phi_k_sw: -0.16831316581633932, dphi_t_st: -0.35837072515040125, dphi_il: -0.5107162969850924, dphi_k_sw: -0.42821705939916255, bias: 0.013165331923735868}
      stance_ankle: {phi_k_sw: -0.6696149064919952, phi_a_st: -2.9413569455959157, phi_a_sw: 0.3888306305421289, dphi_a_st: 0.11853245256801255, DS: -0.6529047540231411, bias: -0.11200432105044497}
      swing_ankle: {phi_a_sw: -0.7437629758828485, dphi_t_st: 0.17648611900560654, dphi_a_sw: -0.7242500670751996, DS: -0.5048616906695707, bias: 0.2272095328840421}
    init:
      upper_body: {phi_b: -0.02191779660115039, phi_k_st: 0.17417239976766832, phi_k_sw: -0.035373530243513265, dphi_b: -0.3929743110181848, bias: -0.2007528904775209}
      inter_leg: {phi_t_st: -0.085004764538966, phi_il: -0.09164583575373533, phi_k_st: -0.024418680372861844, phi_a_sw: -0.26604838593707625, dphi_b: 0.01761805988271337, dphi_il: 0.08690755341227913, bias: 0.17349360791285492}
      stance_knee: {phi_k_st: -0.08263105969859103, dphi_k_st: 0.6530056914976932, bias: 0.19307836049924634}
      swing_knee: {phi_k_st: 0.0534606209756389, phi_k_sw: -0.020500922949858003, dphi_t_st: -0.04625032819861467, dphi_il: 0.26468109922895355, dphi_k_sw: -0.32453865925054337, bias: -0.38393419625619374}
      stance_ankle: {phi_k_sw: 0.2274790212989592, phi_a_st: 0.7588794136229193, phi_a_sw: -0.1488637534248498, dphi_a_st: -0.7502631843520597, DS: 0.06719102326087459, bias: -0.25936755066083933}
      swing_ankle: {phi_a_sw: -0.2143367957395241, dphi_t_st: -0.5985238558577826, dphi_a_sw: -0.11091059423490102, DS: 0.08141642717125079, bias: 0.19134532441664198}

- generation: 2964
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2867575133595968
    learning_rates: {upper_body: 1.0882407002138414, inter_leg: 1.1935418246742582, stance_knee: 1.144451089686508, swing_knee: 0.7785969819359563, stance_ankle: 0.9715453718288514, swing_ankle: 1.182669089681543}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0214553413802876, phi_k_st: -0.11362631498886973, phi_k_sw: -0.3208312622250509, dphi_b: 1.630655678362262, bias: 0.3155856090811863}
      inter_leg: {phi_t_st: -0.6160383054633968, phi_il: -1.651223276494926, phi_k_st: -0.5661277684319114, phi_a_sw: 0.778540478988511, dphi_b: 0.22442744621162147, dphi_il: -1.5443894043379667, bias: 0.9915120165631267}
      stance_knee: {phi_k_st: -2.1053499729150023, dphi_k_st: -2.3890997017177047, bias: 2.129964182310038}
      swing_knee: {phi_k_st: 0.05038071938112444, phi_k_sw: -0.17924525506871639, dphi_t_st: -0.3791229881413312, dphi_il: -0.514729442209801, dphi_k_sw: -0.477483790667949, bias: -0.004636886528915148}
      stance_ankle: {phi_k_sw: -0.6199927568682208, phi_a_st: -2.941425275942764, phi_a_sw: 0.4091268159054448, dphi_a_st: 0.11790482101054006, DS: -0.6662863751552361, bias: -0.06514469804553685}
      swing_ankle: {phi_a_sw: -0.7140754655642744, dphi_t_st: 0.17486570925270242, dphi_a_sw: -0.7056849477051387, DS: -0.525599454074971, bias: 0.2347148317197447}
    init:
      upper_body: {phi_b: 0.004141423949867824, phi_k_st: 0.17632802090043487, phi_k_sw: -0.05210624855747468, dphi_b: -0.4389167644331534, bias: -0.23402627247017818}
      inter_leg: {phi_t_st: -0.07403390615648667, phi_il: -0.014654799607958801, phi_k_st: 0.012225863070403433, phi_a_sw: -0.3025673823833138, dphi_b: 0.007471637234261426, dphi_il: 0.08290569554851811, bias: 0.17655262227873045}
      stance_knee: {phi_k_st: -0.19131248280146348, dphi_k_st: 0.6529672877800288, bias: 0.17002857180924497}
      swing_knee: {phi_k_st: 0.028352592999653432, phi_k_sw: -0.001384952264165881, dphi_t_st: -0.08367359070440808, dphi_il: 0.2892131760827705, dphi_k_sw: -0.2827019245879691, bias: -0.39684651872167215}
      stance_ankle: {phi_k_sw: 0.26998589942654877, phi_a_st: 0.7471389534441594, phi_a_sw: -0.13156559985295949, dphi_a_st: -0.7608869935902166, DS: 0.0544974170794697, bias: -0.203455685242911}
      swing_ankle: {phi_a_sw: -0.186085823349296, dphi_t_st: -0.5876813099240067, dphi_a_sw: -0.07838388094740702, DS: 0.05793989192871805, bias: 0.22108958313731875}

- generation: 2965
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.34004050635686467
    learning_rates: {upper_body: 1.0619548901911833, inter_leg: 1.2026922583975945, stance_knee: 1.1833412063597841, swing_knee: 0.7055505686475377, stance_ankle: 0.9764147024298663, swing_ankle: 1.1570096074153904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0285026235474841, phi_k_st: -0.11881175879269981, phi_k_sw: -0.32103860527378364, dphi_b: 1.6389787837899021, bias: 0.32228555215370935}
      inter_leg: {phi_t_st: -0.6634934891312123, phi_il: -1.6622509512033652, phi_k_st: -0.5148115123852303, phi_a_sw: 0.7717564966758824, dphi_b: 0.2755345281946706, dphi_il: -1.5655069680680507, bias: 0.980090049229266}
      stance_knee: {phi_k_st: -2.1370320441382344, dphi_k_st: -2.414589870517521, bias: 2.1420255060733333}
      swing_knee: {phi_k_st: 0.04261663245136869, phi_k_sw: -0.1659263803422561, dphi_t_st: -0.35375515722196493, dphi_il: -0.5022682923968239, dphi_k_sw: -0.42420867502061305, bias: 0.011263897502119976}
      stance_ankle: {phi_k_sw: -0.6699628409541504, phi_a_st: -2.94351229696768, phi_a_sw: 0.4014737107610375, dphi_a_st: 0.11113618870934434, DS: -0.6781238806828036, bias: -0.11832822238469795}
      swing_ankle: {phi_a_sw: -0.7416605348614551, dphi_t_st: 0.18066146717621448, dphi_a_sw: -0.7242339919859595, DS: -0.50808497438584, bias: 0.22874383501572648}
    init:
      upper_body: {phi_b: -0.03012278346603065, phi_k_st: 0.18127043207907706, phi_k_sw: -0.03847517432615931, dphi_b: -0.4005011044077923, bias: -0.24066811859360648}
      inter_leg: {phi_t_st: -0.07800970693989638, phi_il: -0.025779539226673268, phi_k_st: -0.023924983032024547, phi_a_sw: -0.27391898825607364, dphi_b: 0.017739189184814718, dphi_il: 0.08332500343739738, bias: 0.18039082626457187}
      stance_knee: {phi_k_st: -0.10047385479460386, dphi_k_st: 0.658192660487429, bias: 0.1911179402818253}
      swing_knee: {phi_k_st: 0.030481077202893413, phi_k_sw: 6.579131209508669e-05, dphi_t_st: -0.04265848916899925, dphi_il: 0.26728325007217846, dphi_k_sw: -0.3360334604097494, bias: -0.3880920489238541}
      stance_ankle: {phi_k_sw: 0.23406423495681827, phi_a_st: 0.763221856503562, phi_a_sw: -0.13596809022822062, dphi_a_st: -0.741294643887254, DS: 0.04197858451194577, bias: -0.2550151435355417}
      swing_ankle: {phi_a_sw: -0.2219110139776394, dphi_t_st: -0.5879140168163111, dphi_a_sw: -0.10424541738407278, DS: 0.08207571001711383, bias: 0.2006511564783719}

- generation: 2966
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.27494594996759336
    learning_rates: {upper_body: 1.043770518740517, inter_leg: 1.2236315127304256, stance_knee: 1.1602474560280565, swing_knee: 0.7777770758314358, stance_ankle: 0.9633444538841412, swing_ankle: 1.162053572359611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0321441808689937, phi_k_st: -0.09330099475931115, phi_k_sw: -0.33322428820571864, dphi_b: 1.6400903473186736, bias: 0.3201451527474564}
      inter_leg: {phi_t_st: -0.6333112188997027, phi_il: -1.665060416818914, phi_k_st: -0.4978874427525191, phi_a_sw: 0.7909909662696983, dphi_b: 0.28998831637687317, dphi_il: -1.567558887990981, bias: 0.9277222624376232}
      stance_knee: {phi_k_st: -2.1055307008811357, dphi_k_st: -2.3701032098977253, bias: 2.137731587282276}
      swing_knee: {phi_k_st: 0.04767598184675453, phi_k_sw: -0.1733266916748933, dphi_t_st: -0.3754693299816885, dphi_il: -0.49944352340577985, dphi_k_sw: -0.4547768664419553, bias: 0.007475392729152444}
      stance_ankle: {phi_k_sw: -0.5958638164392326, phi_a_st: -2.9394237096618587, phi_a_sw: 0.3959723417086309, dphi_a_st: 0.12781436642945285, DS: -0.6501752983392355, bias: -0.1095553010578021}
      swing_ankle: {phi_a_sw: -0.7412548721089165, dphi_t_st: 0.16764807094076553, dphi_a_sw: -0.7281733891029426, DS: -0.4922220683163856, bias: 0.23736395082726963}
    init:
      upper_body: {phi_b: 0.023963677294221348, phi_k_st: 0.1662986619487303, phi_k_sw: -0.044130068572708604, dphi_b: -0.39172384798474735, bias: -0.19428643175963858}
      inter_leg: {phi_t_st: -0.07161600287663447, phi_il: -0.0898681019610194, phi_k_st: -0.023533640438195023, phi_a_sw: -0.3002696679029922, dphi_b: 0.06735484918424518, dphi_il: 0.07988303120229326, bias: 0.15718818244728122}
      stance_knee: {phi_k_st: -0.04489461176202995, dphi_k_st: 0.6345813472982118, bias: 0.21583432605313596}
      swing_knee: {phi_k_st: 0.05270376346209773, phi_k_sw: 0.047192339705228445, dphi_t_st: -0.08768750163898482, dphi_il: 0.27942343224196514, dphi_k_sw: -0.3118762226395698, bias: -0.37472279659899316}
      stance_ankle: {phi_k_sw: 0.2746678751257285, phi_a_st: 0.7612206486453952, phi_a_sw: -0.129122051835634, dphi_a_st: -0.7486226577382192, DS: 0.05202225998037992, bias: -0.25551681310153085}
      swing_ankle: {phi_a_sw: -0.23387339999903958, dphi_t_st: -0.5938212016394486, dphi_a_sw: -0.10980144975997005, DS: 0.07857756246654314, bias: 0.16304470789549144}

- generation: 2967
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3670414255607216
    learning_rates: {upper_body: 1.0327444669197545, inter_leg: 1.2032972980137557, stance_knee: 1.1539703260468164, swing_knee: 0.7768734845048547, stance_ankle: 0.9753090968557254, swing_ankle: 1.1743422581948202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0480853516619402, phi_k_st: -0.11176661408413685, phi_k_sw: -0.32023068200327265, dphi_b: 1.6298921949294827, bias: 0.323203284805808}
      inter_leg: {phi_t_st: -0.6512704844707221, phi_il: -1.6531810901290036, phi_k_st: -0.54006877227741, phi_a_sw: 0.7875343803529807, dphi_b: 0.27581680354466687, dphi_il: -1.5694304819508285, bias: 0.9376877481923167}
      stance_knee: {phi_k_st: -2.1179145298870545, dphi_k_st: -2.4234449431835157, bias: 2.133364891285514}
      swing_knee: {phi_k_st: 0.04879818581879425, phi_k_sw: -0.1611984162498066, dphi_t_st: -0.3543771802663389, dphi_il: -0.5205537165850356, dphi_k_sw: -0.42547200011486813, bias: 0.008724417144139315}
      stance_ankle: {phi_k_sw: -0.6655873305263922, phi_a_st: -2.945030877763847, phi_a_sw: 0.40836879125160436, dphi_a_st: 0.14089449152486724, DS: -0.6714758606671104, bias: -0.12475194581362191}
      swing_ankle: {phi_a_sw: -0.7093265313278635, dphi_t_st: 0.16957484907540538, dphi_a_sw: -0.721057279009363, DS: -0.5167403832931907, bias: 0.22647303909120267}
    init:
      upper_body: {phi_b: -0.0015610986052929654, phi_k_st: 0.179979074279982, phi_k_sw: -0.03631442008893785, dphi_b: -0.40057177718428416, bias: -0.23448520334998896}
      inter_leg: {phi_t_st: -0.07228910700556151, phi_il: -0.041439672748873974, phi_k_st: 0.00990443538973692, phi_a_sw: -0.2706740862382288, dphi_b: 0.014815838401945437, dphi_il: 0.07533216589668358, bias: 0.1486263933569458}
      stance_knee: {phi_k_st: -0.10004506411269226, dphi_k_st: 0.6510294695570169, bias: 0.22684795984765066}
      swing_knee: {phi_k_st: 0.05936740186623658, phi_k_sw: -0.00041052888748650606, dphi_t_st: -0.04547392881684445, dphi_il: 0.25466581787513426, dphi_k_sw: -0.32800666562826536, bias: -0.38679075870020546}
      stance_ankle: {phi_k_sw: 0.2408771080551081, phi_a_st: 0.7623234158745334, phi_a_sw: -0.11268012452406595, dphi_a_st: -0.7520600184410842, DS: 0.040735267906146046, bias: -0.2568983716826022}
      swing_ankle: {phi_a_sw: -0.2409470620535792, dphi_t_st: -0.5913498212740123, dphi_a_sw: -0.12237976274606731, DS: 0.07221525802496416, bias: 0.20150075331013448}

- generation: 2968
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.35366193723190065
    learning_rates: {upper_body: 1.1121611511120222, inter_leg: 1.231995172639814, stance_knee: 1.1459518855207385, swing_knee: 0.7748925917938155, stance_ankle: 0.9347684401693526, swing_ankle: 1.1701060171903563}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0376376087538006, phi_k_st: -0.0966121270463413, phi_k_sw: -0.31952615481233676, dphi_b: 1.645090199124959, bias: 0.3274193976101817}
      inter_leg: {phi_t_st: -0.6082758440250641, phi_il: -1.6554452677285885, phi_k_st: -0.5154421597681899, phi_a_sw: 0.7517377361452783, dphi_b: 0.3179935473795642, dphi_il: -1.574094984769404, bias: 0.9798511020067767}
      stance_knee: {phi_k_st: -2.123367699397921, dphi_k_st: -2.4132367530604077, bias: 2.1469252017680214}
      swing_knee: {phi_k_st: 0.05730215910422838, phi_k_sw: -0.16794507144084903, dphi_t_st: -0.37009600399570725, dphi_il: -0.5028586651511754, dphi_k_sw: -0.3958148564131696, bias: -6.103506116822161e-05}
      stance_ankle: {phi_k_sw: -0.6247370946985947, phi_a_st: -2.9380389649610175, phi_a_sw: 0.4119871008899473, dphi_a_st: 0.12349208132339384, DS: -0.6530830866753402, bias: -0.11256979488443473}
      swing_ankle: {phi_a_sw: -0.7590833711542397, dphi_t_st: 0.1731385176989851, dphi_a_sw: -0.7289308628206829, DS: -0.49668296995430367, bias: 0.23612687034592217}
    init:
      upper_body: {phi_b: 0.08442672419359923, phi_k_st: 0.15953547306069013, phi_k_sw: -0.06573756361867453, dphi_b: -0.39676446684622474, bias: -0.19644757996643217}
      inter_leg: {phi_t_st: -0.07958765013280905, phi_il: -0.05418161623420244, phi_k_st: -0.020280928911096258, phi_a_sw: -0.27987906386720507, dphi_b: 0.04139986355080738, dphi_il: 0.08482528161495632, bias: 0.12300710634246347}
      stance_knee: {phi_k_st: -0.09303799626452683, dphi_k_st: 0.6352655500832325, bias: 0.22101288861217916}
      swing_knee: {phi_k_st: 0.03846893600136257, phi_k_sw: 0.03473806805231283, dphi_t_st: -0.07647521083945413, dphi_il: 0.26882976145783394, dphi_k_sw: -0.2856374545114418, bias: -0.3997359661158199}
      stance_ankle: {phi_k_sw: 0.2527391665250856, phi_a_st: 0.7565871729731475, phi_a_sw: -0.11257585220839933, dphi_a_st: -0.799753585433223, DS: 0.061253892973091834, bias: -0.2757893872820914}
      swing_ankle: {phi_a_sw: -0.22111438600270397, dphi_t_st: -0.5945909636092083, dphi_a_sw: -0.0945320477486612, DS: 0.08214112408618042, bias: 0.18631317944320022}

- generation: 2969
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.36586671730032877
    learning_rates: {upper_body: 1.065020353910945, inter_leg: 1.21515582422662, stance_knee: 1.1765480880166133, swing_knee: 0.7064509928574805, stance_ankle: 0.9834951583077954, swing_ankle: 1.1412389514416292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0116483427236118, phi_k_st: -0.1258909806324352, phi_k_sw: -0.324426565970251, dphi_b: 1.6357841960218222, bias: 0.3310557152402303}
      inter_leg: {phi_t_st: -0.6659500965994728, phi_il: -1.668740783914563, phi_k_st: -0.5194653714057379, phi_a_sw: 0.76649593529658, dphi_b: 0.25923793503131465, dphi_il: -1.5646118090289074, bias: 0.9768558640199595}
      stance_knee: {phi_k_st: -2.116695873349491, dphi_k_st: -2.411587660403789, bias: 2.150769525318148}
      swing_knee: {phi_k_st: 0.048605122843147, phi_k_sw: -0.17535908730879346, dphi_t_st: -0.3501972837005145, dphi_il: -0.5155121996232785, dphi_k_sw: -0.42550106358471534, bias: 0.012404323766969086}
      stance_ankle: {phi_k_sw: -0.6706957515610806, phi_a_st: -2.9397613826420335, phi_a_sw: 0.39552291800984835, dphi_a_st: 0.11872788689630433, DS: -0.6739730382341067, bias: -0.1123037009287611}
      swing_ankle: {phi_a_sw: -0.742742220037469, dphi_t_st: 0.18850468229043782, dphi_a_sw: -0.7134505257775634, DS: -0.5188970024134362, bias: 0.22961171560476595}
    init:
      upper_body: {phi_b: 0.005798646133246044, phi_k_st: 0.17539182742231987, phi_k_sw: -0.029477846317078334, dphi_b: -0.4314188505961142, bias: -0.20438854131033796}
      inter_leg: {phi_t_st: -0.07730293116894012, phi_il: -0.023797745602705717, phi_k_st: -0.035732121794217045, phi_a_sw: -0.25103760923061846, dphi_b: 0.0527134060452212, dphi_il: 0.09239896483757679, bias: 0.18499273971103888}
      stance_knee: {phi_k_st: -0.10915389159933143, dphi_k_st: 0.6554334572387959, bias: 0.20382076632288848}
      swing_knee: {phi_k_st: 0.04200083076269706, phi_k_sw: -0.0028932044879983903, dphi_t_st: -0.04332921273729183, dphi_il: 0.2751246253213598, dphi_k_sw: -0.3316524475890756, bias: -0.382209344973284}
      stance_ankle: {phi_k_sw: 0.2318646526047294, phi_a_st: 0.767740889703657, phi_a_sw: -0.13399720708901486, dphi_a_st: -0.7396355550097917, DS: 0.037310710676770054, bias: -0.2542736185219503}
      swing_ankle: {phi_a_sw: -0.2169118143254225, dphi_t_st: -0.5914658019802671, dphi_a_sw: -0.0915909372289339, DS: 0.09131381788035234, bias: 0.16009001536229256}

- generation: 2970
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3675846645946714
    learning_rates: {upper_body: 1.1059045147170727, inter_leg: 1.2361356791381446, stance_knee: 1.1455257543319672, swing_knee: 0.6696792039834628, stance_ankle: 0.9540934168515235, swing_ankle: 1.1718147302587505}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0132195754201663, phi_k_st: -0.1269419299528824, phi_k_sw: -0.30980767588294245, dphi_b: 1.646509853588954, bias: 0.3045994452238507}
      inter_leg: {phi_t_st: -0.672642652584135, phi_il: -1.671271345670641, phi_k_st: -0.516670517196458, phi_a_sw: 0.7476735398025447, dphi_b: 0.31567442966652626, dphi_il: -1.5588269119137592, bias: 0.9601249799491921}
      stance_knee: {phi_k_st: -2.107172618246986, dphi_k_st: -2.433031864728483, bias: 2.1435249309570645}
      swing_knee: {phi_k_st: 0.04413100477026495, phi_k_sw: -0.17604982659060087, dphi_t_st: -0.3470593714533396, dphi_il: -0.49118478151851036, dphi_k_sw: -0.3952559912813985, bias: 0.008657795301873248}
      stance_ankle: {phi_k_sw: -0.6224662734245507, phi_a_st: -2.937422154038928, phi_a_sw: 0.41943487435000193, dphi_a_st: 0.12220646307209838, DS: -0.6681469372407228, bias: -0.07369041485596341}
      swing_ankle: {phi_a_sw: -0.7247194635149343, dphi_t_st: 0.17856590044669668, dphi_a_sw: -0.7196764266618441, DS: -0.5062677867536602, bias: 0.2292622564288833}
    init:
      upper_body: {phi_b: -0.038688338326553086, phi_k_st: 0.18615083339732985, phi_k_sw: -0.10010779758453034, dphi_b: -0.39607827612092844, bias: -0.20034499270613415}
      inter_leg: {phi_t_st: -0.0900614483933181, phi_il: -0.028979973594015874, phi_k_st: -0.021309596345188284, phi_a_sw: -0.2714241764664074, dphi_b: 0.04073031913810257, dphi_il: 0.08188124935045003, bias: 0.21630714284040786}
      stance_knee: {phi_k_st: -0.11017947878932048, dphi_k_st: 0.6385956697243454, bias: 0.22428610557983503}
      swing_knee: {phi_k_st: 0.032849801750421286, phi_k_sw: -0.002693328505077639, dphi_t_st: -0.04192033867236618, dphi_il: 0.27870402090154855, dphi_k_sw: -0.285371173625619, bias: -0.3820812418474792}
      stance_ankle: {phi_k_sw: 0.27044663556620585, phi_a_st: 0.762586293803914, phi_a_sw: -0.13680306752585925, dphi_a_st: -0.7973302215363938, DS: 0.04108380115549158, bias: -0.23102762518417785}
      swing_ankle: {phi_a_sw: -0.17617386929093834, dphi_t_st: -0.5930551288804539, dphi_a_sw: -0.08180832055325635, DS: 0.08251974846327557, bias: 0.19657065074691338}

- generation: 2971
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.36586671730032877
    learning_rates: {upper_body: 1.065020353910945, inter_leg: 1.21515582422662, stance_knee: 1.1598704716263015, swing_knee: 0.6646058362054273, stance_ankle: 0.9834951583077954, swing_ankle: 1.1412389514416292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0116483427236118, phi_k_st: -0.09870833286868211, phi_k_sw: -0.3383572803988827, dphi_b: 1.6620777620233322, bias: 0.3125492662902026}
      inter_leg: {phi_t_st: -0.6441422074059217, phi_il: -1.661112411495759, phi_k_st: -0.5194653714057379, phi_a_sw: 0.753095239446032, dphi_b: 0.25560816279978177, dphi_il: -1.5600101209105177, bias: 0.987758891165032}
      stance_knee: {phi_k_st: -2.116695873349491, dphi_k_st: -2.408949942752713, bias: 2.153015979389957}
      swing_knee: {phi_k_st: 0.05337109659526847, phi_k_sw: -0.19153593041386377, dphi_t_st: -0.3501972837005145, dphi_il: -0.5155121996232785, dphi_k_sw: -0.42550106358471534, bias: 0.013273298931473098}
      stance_ankle: {phi_k_sw: -0.664297226592376, phi_a_st: -2.957549127682864, phi_a_sw: 0.39552291800984835, dphi_a_st: 0.11848178432944456, DS: -0.6781487824991884, bias: -0.07812235577320852}
      swing_ankle: {phi_a_sw: -0.742742220037469, dphi_t_st: 0.1704419886104689, dphi_a_sw: -0.7240707695821456, DS: -0.5135836200615886, bias: 0.23517282451915955}
    init:
      upper_body: {phi_b: 0.005798646133246044, phi_k_st: 0.17444984503472707, phi_k_sw: -0.08418508882186644, dphi_b: -0.40978933193725486, bias: -0.19442767478223333}
      inter_leg: {phi_t_st: -0.08011678826027169, phi_il: -0.03176451618750283, phi_k_st: -0.035732121794217045, phi_a_sw: -0.26712507740110963, dphi_b: 0.08577002202756151, dphi_il: 0.0755596661587631, bias: 0.17572402445903407}
      stance_knee: {phi_k_st: -0.10915389159933143, dphi_k_st: 0.6338206045894359, bias: 0.22129568481250528}
      swing_knee: {phi_k_st: 0.051586116180543415, phi_k_sw: 0.05958275180408705, dphi_t_st: -0.04332921273729183, dphi_il: 0.2751246253213598, dphi_k_sw: -0.3316524475890756, bias: -0.36827161067673014}
      stance_ankle: {phi_k_sw: 0.2144471653141501, phi_a_st: 0.7377126589246914, phi_a_sw: -0.13399720708901486, dphi_a_st: -0.7365980486902891, DS: 0.05201943219158857, bias: -0.22086049026288374}
      swing_ankle: {phi_a_sw: -0.2169118143254225, dphi_t_st: -0.625683791865318, dphi_a_sw: -0.10041326560327293, DS: 0.089678350483833, bias: 0.18436038693039414}

- generation: 2972
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2265180975326942
    learning_rates: {upper_body: 1.1260984374611087, inter_leg: 1.165801387331704, stance_knee: 1.1588546830553492, swing_knee: 0.6741638564501258, stance_ankle: 0.9522548105167855, swing_ankle: 1.1412389514416292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0552182328622515, phi_k_st: -0.11808638267906603, phi_k_sw: -0.3035473260193897, dphi_b: 1.6486464315700478, bias: 0.3488141222457954}
      inter_leg: {phi_t_st: -0.6238229314682258, phi_il: -1.668740783914563, phi_k_st: -0.5194653714057379, phi_a_sw: 0.76649593529658, dphi_b: 0.25923793503131465, dphi_il: -1.5781624951587894, bias: 0.9768558640199595}
      stance_knee: {phi_k_st: -2.116695873349491, dphi_k_st: -2.419133472807752, bias: 2.150769525318148}
      swing_knee: {phi_k_st: 0.03591127106386485, phi_k_sw: -0.16526674446890488, dphi_t_st: -0.36727780026769197, dphi_il: -0.515651297529965, dphi_k_sw: -0.42550106358471534, bias: 0.014764065432255438}
      stance_ankle: {phi_k_sw: -0.6706957515610806, phi_a_st: -2.92793126320085, phi_a_sw: 0.39552291800984835, dphi_a_st: 0.11270433424541346, DS: -0.6739730382341067, bias: -0.07452614009250444}
      swing_ankle: {phi_a_sw: -0.7368475325954782, dphi_t_st: 0.1857887137967845, dphi_a_sw: -0.6930003942361531, DS: -0.5143943540486341, bias: 0.23677993063574307}
    init:
      upper_body: {phi_b: 0.010699194503979216, phi_k_st: 0.18330217382427028, phi_k_sw: -0.09744343427858213, dphi_b: -0.40911586128304933, bias: -0.22018354605005433}
      inter_leg: {phi_t_st: -0.08923137218589025, phi_il: -0.023797745602705717, phi_k_st: -0.035732121794217045, phi_a_sw: -0.25103760923061846, dphi_b: 0.0527134060452212, dphi_il: 0.09106289356955506, bias: 0.18499273971103888}
      stance_knee: {phi_k_st: -0.10915389159933143, dphi_k_st: 0.6324177418843983, bias: 0.20382076632288848}
      swing_knee: {phi_k_st: 0.03254582425111496, phi_k_sw: -0.0011317220021245088, dphi_t_st: -0.0847812631680379, dphi_il: 0.250538144891504, dphi_k_sw: -0.3316524475890756, bias: -0.38262521178995557}
      stance_ankle: {phi_k_sw: 0.2318646526047294, phi_a_st: 0.7571920732081059, phi_a_sw: -0.13399720708901486, dphi_a_st: -0.8082460686216114, DS: 0.037310710676770054, bias: -0.22021103292016808}
      swing_ankle: {phi_a_sw: -0.2165474348332434, dphi_t_st: -0.589219462570186, dphi_a_sw: -0.10829981450645006, DS: 0.077158040049559, bias: 0.19655734951642556}

- generation: 2973
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20229280534607763
    learning_rates: {upper_body: 1.1142006671749909, inter_leg: 1.2149239940162315, stance_knee: 1.178894469911775, swing_knee: 0.7893039173295365, stance_ankle: 0.9726880822207875, swing_ankle: 1.164940153332548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0306292233957144, phi_k_st: -0.10077648662744261, phi_k_sw: -0.3202622095028549, dphi_b: 1.6555946918942137, bias: 0.3482702677055175}
      inter_leg: {phi_t_st: -0.6152507908846659, phi_il: -1.66631322384202, phi_k_st: -0.5206120195644363, phi_a_sw: 0.7615742436220464, dphi_b: 0.276573752642101, dphi_il: -1.5574505485827332, bias: 0.9922215828629684}
      stance_knee: {phi_k_st: -2.1197259055862268, dphi_k_st: -2.402763236752299, bias: 2.1528742233851785}
      swing_knee: {phi_k_st: 0.05726903677136672, phi_k_sw: -0.1772529892984871, dphi_t_st: -0.37145372628928613, dphi_il: -0.5121936271110674, dphi_k_sw: -0.4718091464289747, bias: 0.013259483725549696}
      stance_ankle: {phi_k_sw: -0.6480132284332889, phi_a_st: -2.9395959612990454, phi_a_sw: 0.39833257140404454, dphi_a_st: 0.11286439747198973, DS: -0.6772785462890285, bias: -0.103396536262023}
      swing_ankle: {phi_a_sw: -0.7439243319793782, dphi_t_st: 0.17799914893390595, dphi_a_sw: -0.7228196609187337, DS: -0.5078157139628329, bias: 0.24056499781451673}
    init:
      upper_body: {phi_b: -0.01915870270780209, phi_k_st: 0.13880095345018423, phi_k_sw: -0.034786309160148236, dphi_b: -0.411929841106272, bias: -0.1692064278112472}
      inter_leg: {phi_t_st: -0.12410202124106484, phi_il: -0.02687078764350461, phi_k_st: -0.007446826872755169, phi_a_sw: -0.3145660018913885, dphi_b: 0.09010498456394657, dphi_il: 0.10917296085300193, bias: 0.12995938579018113}
      stance_knee: {phi_k_st: -0.09191447580728948, dphi_k_st: 0.6783803730024729, bias: 0.19634215528645307}
      swing_knee: {phi_k_st: 0.04905615416963698, phi_k_sw: -0.0045112685452442895, dphi_t_st: -0.09970560096970067, dphi_il: 0.2756583256806461, dphi_k_sw: -0.27782452711428784, bias: -0.3636309433713702}
      stance_ankle: {phi_k_sw: 0.2165445506530221, phi_a_st: 0.7332085587702402, phi_a_sw: -0.13564530259658414, dphi_a_st: -0.7325681470777335, DS: 0.04542308381466384, bias: -0.2818332026425203}
      swing_ankle: {phi_a_sw: -0.24915207619200008, dphi_t_st: -0.6246846599448764, dphi_a_sw: -0.09271609867035577, DS: 0.06944305788646486, bias: 0.169342666867013}

- generation: 2974
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29629835804008847
    learning_rates: {upper_body: 1.0667723317428888, inter_leg: 1.1706815485197546, stance_knee: 1.156876687635066, swing_knee: 0.722012295498907, stance_ankle: 0.9811786703833411, swing_ankle: 1.1631155192877656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0118662340207951, phi_k_st: -0.11053126836715312, phi_k_sw: -0.29791282125666074, dphi_b: 1.6517018528720357, bias: 0.30913280362886597}
      inter_leg: {phi_t_st: -0.6461863695636508, phi_il: -1.66732610880661, phi_k_st: -0.5267789377211834, phi_a_sw: 0.7679274809477393, dphi_b: 0.25583869694660255, dphi_il: -1.572881363594459, bias: 0.996461063179321}
      stance_knee: {phi_k_st: -2.1322009095786445, dphi_k_st: -2.4433816546966214, bias: 2.131360215625268}
      swing_knee: {phi_k_st: 0.05337297423543304, phi_k_sw: -0.16859706542213188, dphi_t_st: -0.35911998384175864, dphi_il: -0.5183881548995755, dphi_k_sw: -0.4701243273177276, bias: 0.006158061933519713}
      stance_ankle: {phi_k_sw: -0.6552558723064428, phi_a_st: -2.938674801170294, phi_a_sw: 0.3851271182595867, dphi_a_st: 0.11555388180148776, DS: -0.670573197294151, bias: -0.07893444897491232}
      swing_ankle: {phi_a_sw: -0.7381799288060391, dphi_t_st: 0.18048915731815776, dphi_a_sw: -0.7310889395256436, DS: -0.5050219086778699, bias: 0.2416377828088472}
    init:
      upper_body: {phi_b: 0.015224414674628896, phi_k_st: 0.19694380580222898, phi_k_sw: -0.09777334989533323, dphi_b: -0.4240929839767752, bias: -0.19168290980128222}
      inter_leg: {phi_t_st: -0.08067290515658428, phi_il: -0.023356640285318347, phi_k_st: -0.0346349848604402, phi_a_sw: -0.24553637931797373, dphi_b: 0.056208364611666894, dphi_il: 0.0797435999711674, bias: 0.15940610372885453}
      stance_knee: {phi_k_st: -0.06284325062484178, dphi_k_st: 0.6570443279985849, bias: 0.18473472493663967}
      swing_knee: {phi_k_st: 0.05086618837304356, phi_k_sw: 0.008698295820491656, dphi_t_st: -0.03687763206427503, dphi_il: 0.28000000963058186, dphi_k_sw: -0.2746270033402766, bias: -0.3828631917488168}
      stance_ankle: {phi_k_sw: 0.22272665920656068, phi_a_st: 0.7552161749690722, phi_a_sw: -0.12489790267863606, dphi_a_st: -0.7754575165437005, DS: 0.07180370772503479, bias: -0.22094332759004734}
      swing_ankle: {phi_a_sw: -0.2111603992836006, dphi_t_st: -0.6068066299239782, dphi_a_sw: -0.09984351336022977, DS: 0.07358527536703321, bias: 0.14997251360832212}

- generation: 2975
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29629835804008847
    learning_rates: {upper_body: 1.1053406360747406, inter_leg: 1.1706815485197546, stance_knee: 1.1437852514997298, swing_knee: 0.722012295498907, stance_ankle: 0.9623691153889953, swing_ankle: 1.126223111162885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0118662340207951, phi_k_st: -0.11100736677234142, phi_k_sw: -0.3307242254197381, dphi_b: 1.6289413958235968, bias: 0.30913280362886597}
      inter_leg: {phi_t_st: -0.5970125443053029, phi_il: -1.66732610880661, phi_k_st: -0.5267789377211834, phi_a_sw: 0.7525376450321041, dphi_b: 0.2773565044697547, dphi_il: -1.5481227850081776, bias: 0.996461063179321}
      stance_knee: {phi_k_st: -2.1322009095786445, dphi_k_st: -2.4433816546966214, bias: 2.131360215625268}
      swing_knee: {phi_k_st: 0.05337297423543304, phi_k_sw: -0.17612487685480183, dphi_t_st: -0.35911998384175864, dphi_il: -0.5183881548995755, dphi_k_sw: -0.4748490983352574, bias: 0.006158061933519713}
      stance_ankle: {phi_k_sw: -0.65144495535723, phi_a_st: -2.9430066759591296, phi_a_sw: 0.3851271182595867, dphi_a_st: 0.13016103109548746, DS: -0.6633222206700338, bias: -0.11264996455706021}
      swing_ankle: {phi_a_sw: -0.7688988996760645, dphi_t_st: 0.18048915731815776, dphi_a_sw: -0.7101630874380805, DS: -0.5130660899248782, bias: 0.2609858933318982}
    init:
      upper_body: {phi_b: 0.015224414674628896, phi_k_st: 0.1335408736346294, phi_k_sw: -0.03456983889510244, dphi_b: -0.41475742189871645, bias: -0.19168290980128222}
      inter_leg: {phi_t_st: -0.12736980355804675, phi_il: -0.023356640285318347, phi_k_st: -0.0346349848604402, phi_a_sw: -0.3280975803632569, dphi_b: 0.0715282757392003, dphi_il: 0.07037793731835187, bias: 0.15940610372885453}
      stance_knee: {phi_k_st: -0.06284325062484178, dphi_k_st: 0.6570443279985849, bias: 0.18473472493663967}
      swing_knee: {phi_k_st: 0.05086618837304356, phi_k_sw: 0.02459232234909538, dphi_t_st: -0.03687763206427503, dphi_il: 0.28000000963058186, dphi_k_sw: -0.27279853035779983, bias: -0.3828631917488168}
      stance_ankle: {phi_k_sw: 0.20685801478488222, phi_a_st: 0.7453035163461585, phi_a_sw: -0.12489790267863606, dphi_a_st: -0.8022482534592748, DS: 0.08092303725854941, bias: -0.28197113757272635}
      swing_ankle: {phi_a_sw: -0.21849605390002055, dphi_t_st: -0.6068066299239782, dphi_a_sw: -0.11458687717784335, DS: 0.047116656420868624, bias: 0.166986784029587}

- generation: 2976
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3283473835994259
    learning_rates: {upper_body: 1.1221606883537947, inter_leg: 1.2236231476873167, stance_knee: 1.1640036371378029, swing_knee: 0.7092213121492723, stance_ankle: 0.8919209660300029, swing_ankle: 1.1468149243290366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0424132872707232, phi_k_st: -0.1372727559947029, phi_k_sw: -0.32050648179355873, dphi_b: 1.6312419947161303, bias: 0.3230818384568824}
      inter_leg: {phi_t_st: -0.642630473214061, phi_il: -1.6474987537849923, phi_k_st: -0.5002615775389668, phi_a_sw: 0.7493374206234741, dphi_b: 0.2525633646250878, dphi_il: -1.550033314724238, bias: 0.9878542141907677}
      stance_knee: {phi_k_st: -2.1221016968069955, dphi_k_st: -2.4407299013691195, bias: 2.1336687836298456}
      swing_knee: {phi_k_st: 0.046055057015985924, phi_k_sw: -0.19314172639591015, dphi_t_st: -0.35515400438362965, dphi_il: -0.5324697338475153, dphi_k_sw: -0.4742696595108889, bias: 0.011727394884104632}
      stance_ankle: {phi_k_sw: -0.6609475391093821, phi_a_st: -2.951253226381093, phi_a_sw: 0.3972288443207105, dphi_a_st: 0.12343460591465397, DS: -0.6865322145625975, bias: -0.08945441506715966}
      swing_ankle: {phi_a_sw: -0.7649862704857189, dphi_t_st: 0.18715881994125827, dphi_a_sw: -0.6972407680462512, DS: -0.5164334148456413, bias: 0.25305751597175047}
    init:
      upper_body: {phi_b: 0.09039835310160108, phi_k_st: 0.1493951195698531, phi_k_sw: -0.028173053414376058, dphi_b: -0.4402446532002958, bias: -0.20235349154456198}
      inter_leg: {phi_t_st: -0.09257923538730037, phi_il: -0.007486121439782972, phi_k_st: -0.049152138949385846, phi_a_sw: -0.31035280237756513, dphi_b: 0.07834943785803586, dphi_il: 0.06059620489008907, bias: 0.18681024532878823}
      stance_knee: {phi_k_st: -0.09417529614666552, dphi_k_st: 0.6414781516056575, bias: 0.19629119532435896}
      swing_knee: {phi_k_st: 0.06221680975329604, phi_k_sw: 0.06510926822226112, dphi_t_st: -0.09963100076050545, dphi_il: 0.2785900695297168, dphi_k_sw: -0.27484056466299145, bias: -0.38253443991003294}
      stance_ankle: {phi_k_sw: 0.22729126900920374, phi_a_st: 0.7324699041381175, phi_a_sw: -0.1533959280554105, dphi_a_st: -0.7298797061859129, DS: 0.049748313713470736, bias: -0.26448936859346084}
      swing_ankle: {phi_a_sw: -0.26103435240521433, dphi_t_st: -0.6493538256901986, dphi_a_sw: -0.10009501926499698, DS: 0.07585462684605954, bias: 0.16112851855085863}

- generation: 2977
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2120794622560246
    learning_rates: {upper_body: 1.0583812122606475, inter_leg: 1.2440874295697355, stance_knee: 1.1764991480997293, swing_knee: 0.7327690908482962, stance_ankle: 0.9732315482411564, swing_ankle: 1.132384162818272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0397689397305283, phi_k_st: -0.11026236116230333, phi_k_sw: -0.3341914239589206, dphi_b: 1.644803277143078, bias: 0.31248742197104734}
      inter_leg: {phi_t_st: -0.6477156428239046, phi_il: -1.6604210887634199, phi_k_st: -0.5294790288040229, phi_a_sw: 0.7560830817421432, dphi_b: 0.26929015238201615, dphi_il: -1.5612131955720925, bias: 1.0113934591005995}
      stance_knee: {phi_k_st: -2.137510971556516, dphi_k_st: -2.448930776896249, bias: 2.151737070765017}
      swing_knee: {phi_k_st: 0.04741215316308973, phi_k_sw: -0.17609248877271655, dphi_t_st: -0.36217157126695726, dphi_il: -0.5050628064691346, dphi_k_sw: -0.47021761324554595, bias: 0.005855062513088768}
      stance_ankle: {phi_k_sw: -0.6398813409919143, phi_a_st: -2.9494377677399943, phi_a_sw: 0.42609183494559444, dphi_a_st: 0.09950292605621307, DS: -0.6719930270407543, bias: -0.081243086254444}
      swing_ankle: {phi_a_sw: -0.7423227521654069, dphi_t_st: 0.17835671472822562, dphi_a_sw: -0.7124458534907009, DS: -0.5042707731293425, bias: 0.24874753706889277}
    init:
      upper_body: {phi_b: 0.06031844651947869, phi_k_st: 0.1350154065327032, phi_k_sw: -0.04798176709921411, dphi_b: -0.4180603555466841, bias: -0.20243854895027238}
      inter_leg: {phi_t_st: -0.0886585246235872, phi_il: -0.02483496547131307, phi_k_st: -0.04016633893488078, phi_a_sw: -0.3246094230153205, dphi_b: 0.06565860264547532, dphi_il: 0.09314067586475279, bias: 0.19990802573075012}
      stance_knee: {phi_k_st: -0.05358058687150907, dphi_k_st: 0.6438683972509414, bias: 0.19125642171578638}
      swing_knee: {phi_k_st: 0.04172183809201159, phi_k_sw: 0.003573245560121033, dphi_t_st: -0.035507267000636986, dphi_il: 0.2836967051952221, dphi_k_sw: -0.2781230809774085, bias: -0.3870797798310355}
      stance_ankle: {phi_k_sw: 0.2168868795267046, phi_a_st: 0.7585368233798777, phi_a_sw: -0.11647515958576353, dphi_a_st: -0.7185388758711266, DS: 0.0745877823451137, bias: -0.22298971617650937}
      swing_ankle: {phi_a_sw: -0.22549869256091656, dphi_t_st: -0.6116868326585925, dphi_a_sw: -0.10924095373877295, DS: 0.04729341036067912, bias: 0.1448070902282193}

- generation: 2978
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20166245229216453
    learning_rates: {upper_body: 1.0984145978964301, inter_leg: 1.2209546599471628, stance_knee: 1.1665163554146416, swing_knee: 0.7667010634559734, stance_ankle: 0.9143204382054965, swing_ankle: 1.1810266616651162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0438377310516915, phi_k_st: -0.11874671938594418, phi_k_sw: -0.31801848242294645, dphi_b: 1.6402394782054983, bias: 0.2966951354443945}
      inter_leg: {phi_t_st: -0.6343961622469928, phi_il: -1.6843656411397958, phi_k_st: -0.502515034525721, phi_a_sw: 0.7335757982895712, dphi_b: 0.23863920595028137, dphi_il: -1.5535564871571095, bias: 0.9793610724483078}
      stance_knee: {phi_k_st: -2.083504182439035, dphi_k_st: -2.421969636659358, bias: 2.126296537299044}
      swing_knee: {phi_k_st: 0.04123686962492398, phi_k_sw: -0.18190820799201646, dphi_t_st: -0.3589148455183412, dphi_il: -0.5117882427433562, dphi_k_sw: -0.46973023995413354, bias: 0.01268548878946077}
      stance_ankle: {phi_k_sw: -0.6844631602782892, phi_a_st: -2.938673073673335, phi_a_sw: 0.38467765224244876, dphi_a_st: 0.12158657642286708, DS: -0.6496566658807235, bias: -0.10574168330194356}
      swing_ankle: {phi_a_sw: -0.7552444311563541, dphi_t_st: 0.16137166235083142, dphi_a_sw: -0.6916100849937595, DS: -0.5279692824731205, bias: 0.24202021692110398}
    init:
      upper_body: {phi_b: 0.08904998737351584, phi_k_st: 0.14694685931108936, phi_k_sw: -0.10377227251519225, dphi_b: -0.4524526040706126, bias: -0.18441369737727284}
      inter_leg: {phi_t_st: -0.08039097262663084, phi_il: -0.043164610053199735, phi_k_st: -0.03972257849165125, phi_a_sw: -0.2969948571235657, dphi_b: 0.0593151049538431, dphi_il: 0.05171617332555903, bias: 0.18710675818884123}
      stance_knee: {phi_k_st: -0.057134647740586644, dphi_k_st: 0.6418215113597052, bias: 0.20040794925254968}
      swing_knee: {phi_k_st: 0.02611989823141432, phi_k_sw: -0.013827475693097733, dphi_t_st: -0.08706654541756466, dphi_il: 0.2683744159973224, dphi_k_sw: -0.26803251481428014, bias: -0.402732507461267}
      stance_ankle: {phi_k_sw: 0.22579406481879108, phi_a_st: 0.7338456299945343, phi_a_sw: -0.14800021802129595, dphi_a_st: -0.7169459894316377, DS: 0.0638911818486104, bias: -0.2745232299537263}
      swing_ankle: {phi_a_sw: -0.23470002550429422, dphi_t_st: -0.6468489152721921, dphi_a_sw: -0.11098230376159975, DS: 0.09230686313705189, bias: 0.15314134799744636}

- generation: 2979
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2521283258593488
    learning_rates: {upper_body: 1.1041498021509586, inter_leg: 1.1748133959492102, stance_knee: 1.1357298002090233, swing_knee: 0.7954294397902585, stance_ankle: 0.9975407283582225, swing_ankle: 1.2019979111798276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0481105892478308, phi_k_st: -0.12427552282153961, phi_k_sw: -0.293699914005526, dphi_b: 1.6421217268492123, bias: 0.3413381262406828}
      inter_leg: {phi_t_st: -0.647146753714925, phi_il: -1.6727844997583161, phi_k_st: -0.541593807466973, phi_a_sw: 0.7500439342448917, dphi_b: 0.2454544250542787, dphi_il: -1.5578873467746421, bias: 1.0093274322109973}
      stance_knee: {phi_k_st: -2.1077534550416392, dphi_k_st: -2.4493069517519492, bias: 2.1261527812437366}
      swing_knee: {phi_k_st: 0.05275570767932802, phi_k_sw: -0.1698922189178903, dphi_t_st: -0.34950890029268883, dphi_il: -0.5148673101972941, dphi_k_sw: -0.46449755417809296, bias: 0.009776010378559684}
      stance_ankle: {phi_k_sw: -0.6544859285514966, phi_a_st: -2.950175033568568, phi_a_sw: 0.38640452429373173, dphi_a_st: 0.1136411675219679, DS: -0.6555663397297412, bias: -0.10451879279824876}
      swing_ankle: {phi_a_sw: -0.7667283453582788, dphi_t_st: 0.17693824630330707, dphi_a_sw: -0.7037158385141166, DS: -0.5267456839212852, bias: 0.22979990442178985}
    init:
      upper_body: {phi_b: 0.08231518459901821, phi_k_st: 0.14074007999470753, phi_k_sw: -0.025222860962049228, dphi_b: -0.4197303379987583, bias: -0.18854430906085642}
      inter_leg: {phi_t_st: -0.09747468834312371, phi_il: -0.01285246353296103, phi_k_st: -0.03284785538219142, phi_a_sw: -0.33891042205838545, dphi_b: 0.06840218729540493, dphi_il: 0.07188960635408866, bias: 0.16014109364923546}
      stance_knee: {phi_k_st: -0.08730331230151499, dphi_k_st: 0.6512586537919944, bias: 0.21409860010114867}
      swing_knee: {phi_k_st: 0.05156401304618713, phi_k_sw: 0.010712153273471121, dphi_t_st: -0.031310986484510195, dphi_il: 0.27404262622886, dphi_k_sw: -0.2825341332219813, bias: -0.38657282539898297}
      stance_ankle: {phi_k_sw: 0.24078676174966493, phi_a_st: 0.7453590563323482, phi_a_sw: -0.1612801927610864, dphi_a_st: -0.8011859581940115, DS: 0.057024203450900326, bias: -0.27175830176347127}
      swing_ankle: {phi_a_sw: -0.22249403072265225, dphi_t_st: -0.6162716881416864, dphi_a_sw: -0.10184257420307624, DS: 0.09514055162532574, bias: 0.1753007613243437}

- generation: 2980
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2721155052297238
    learning_rates: {upper_body: 1.1110228547470051, inter_leg: 1.165279053772018, stance_knee: 1.1775782161669122, swing_knee: 0.7742127371052515, stance_ankle: 0.9946553464881809, swing_ankle: 1.1739363026593312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0247066608879907, phi_k_st: -0.11365205423213973, phi_k_sw: -0.3088508103780035, dphi_b: 1.6579621742040178, bias: 0.31187763190921136}
      inter_leg: {phi_t_st: -0.6588667804439334, phi_il: -1.676431724654322, phi_k_st: -0.5093784023766932, phi_a_sw: 0.7228911161608523, dphi_b: 0.2499202686176282, dphi_il: -1.5536001783014997, bias: 0.9679986519226056}
      stance_knee: {phi_k_st: -2.134342902447651, dphi_k_st: -2.4256041256962035, bias: 2.1686922236192046}
      swing_knee: {phi_k_st: 0.05034815625583019, phi_k_sw: -0.18236890586744908, dphi_t_st: -0.35198036785283693, dphi_il: -0.4951943658662154, dphi_k_sw: -0.47258945431119326, bias: 0.008987925208642916}
      stance_ankle: {phi_k_sw: -0.6803654446875271, phi_a_st: -2.9419079082674466, phi_a_sw: 0.38028157808091967, dphi_a_st: 0.12195615417303476, DS: -0.6766166622338676, bias: -0.07784072696752183}
      swing_ankle: {phi_a_sw: -0.7350541657634029, dphi_t_st: 0.15265569964359407, dphi_a_sw: -0.713099318599211, DS: -0.5325578500429597, bias: 0.23273489859531873}
    init:
      upper_body: {phi_b: -0.019265692350487546, phi_k_st: 0.15779502663530012, phi_k_sw: -0.09922041704215895, dphi_b: -0.402731988711857, bias: -0.2059277335323908}
      inter_leg: {phi_t_st: -0.07425398720044889, phi_il: -0.04444554861718077, phi_k_st: -0.03388998336825112, phi_a_sw: -0.28861393954640097, dphi_b: 0.05234292987718591, dphi_il: 0.04684946803699964, bias: 0.17549255451669007}
      stance_knee: {phi_k_st: -0.058329746575520765, dphi_k_st: 0.6299320242620048, bias: 0.18991042204522454}
      swing_knee: {phi_k_st: 0.02787719675656802, phi_k_sw: -0.021627674520811407, dphi_t_st: -0.09376439816814124, dphi_il: 0.28093494316882256, dphi_k_sw: -0.2644438451007641, bias: -0.38443918454284154}
      stance_ankle: {phi_k_sw: 0.23283425518422696, phi_a_st: 0.7388651456381946, phi_a_sw: -0.14868750476981626, dphi_a_st: -0.7133465949896287, DS: 0.07399119784446229, bias: -0.21632802377236626}
      swing_ankle: {phi_a_sw: -0.22100774914435992, dphi_t_st: -0.632789885483506, dphi_a_sw: -0.11564353314804249, DS: 0.0933460817235486, bias: 0.17195087640723616}

- generation: 2981
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3933407251561561
    learning_rates: {upper_body: 1.0819048176537456, inter_leg: 1.2176921700901544, stance_knee: 1.1744443698985985, swing_knee: 0.7698671414181383, stance_ankle: 0.8911263509318817, swing_ankle: 1.1546228600184312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0275820617113376, phi_k_st: -0.12975991382145283, phi_k_sw: -0.3044469914230235, dphi_b: 1.639852523639006, bias: 0.3202308342099542}
      inter_leg: {phi_t_st: -0.6488884454489615, phi_il: -1.6865228763311217, phi_k_st: -0.539607974899137, phi_a_sw: 0.7646199249563653, dphi_b: 0.285091992349429, dphi_il: -1.5468435155930065, bias: 1.0082120017297176}
      stance_knee: {phi_k_st: -2.1217120421941535, dphi_k_st: -2.4318380118313803, bias: 2.1301820724464395}
      swing_knee: {phi_k_st: 0.061541480436993506, phi_k_sw: -0.16895470831031328, dphi_t_st: -0.36594305687016415, dphi_il: -0.5316842788513023, dphi_k_sw: -0.4777971256714834, bias: 0.009457017823294719}
      stance_ankle: {phi_k_sw: -0.6931442315614997, phi_a_st: -2.9185720952740386, phi_a_sw: 0.38102530230689524, dphi_a_st: 0.11982274307508867, DS: -0.6650261986278779, bias: -0.12326955864268918}
      swing_ankle: {phi_a_sw: -0.7466913460131417, dphi_t_st: 0.14923252022882272, dphi_a_sw: -0.6891488872807499, DS: -0.4641999367956794, bias: 0.2322684737806858}
    init:
      upper_body: {phi_b: 0.003208244634799977, phi_k_st: 0.15834593945384762, phi_k_sw: -0.0505531637331775, dphi_b: -0.38747201614709753, bias: -0.18990992968877365}
      inter_leg: {phi_t_st: -0.06713225774376846, phi_il: -0.04024980261638148, phi_k_st: -0.049531389137910053, phi_a_sw: -0.2528197975854548, dphi_b: 0.08279988603964075, dphi_il: 0.07438596950338319, bias: 0.17576541266862927}
      stance_knee: {phi_k_st: -0.08798691270460185, dphi_k_st: 0.6572556763803966, bias: 0.19895608409185137}
      swing_knee: {phi_k_st: 0.04891928731039685, phi_k_sw: 0.0139145265599997, dphi_t_st: -0.08936704935511026, dphi_il: 0.26854561961791606, dphi_k_sw: -0.2790984689353633, bias: -0.39255306555976366}
      stance_ankle: {phi_k_sw: 0.2256452198296433, phi_a_st: 0.7589571674111785, phi_a_sw: -0.13235504834486658, dphi_a_st: -0.717451269775988, DS: 0.07163061005469062, bias: -0.2808260153174139}
      swing_ankle: {phi_a_sw: -0.22654746348291296, dphi_t_st: -0.6421970005158517, dphi_a_sw: -0.14454489202421755, DS: 0.05780295999297841, bias: 0.19299817872356415}

- generation: 2982
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3366713466590547
    learning_rates: {upper_body: 1.1174927736013902, inter_leg: 1.225794722737513, stance_knee: 1.1914078899581537, swing_knee: 0.7242842924534809, stance_ankle: 1.0116191697001495, swing_ankle: 1.1423638522512671}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0230600436352848, phi_k_st: -0.1116426881214786, phi_k_sw: -0.32905950668212963, dphi_b: 1.6505254865355148, bias: 0.30368159860273936}
      inter_leg: {phi_t_st: -0.6561154956247905, phi_il: -1.6425007011378705, phi_k_st: -0.5511250239241929, phi_a_sw: 0.7445048178800715, dphi_b: 0.22833186074174958, dphi_il: -1.5504245037440805, bias: 0.9852991187592538}
      stance_knee: {phi_k_st: -2.1298988873184963, dphi_k_st: -2.429847864221862, bias: 2.1689942821048067}
      swing_knee: {phi_k_st: 0.05396567137400363, phi_k_sw: -0.15853084707789605, dphi_t_st: -0.35512652145054496, dphi_il: -0.5235654054560093, dphi_k_sw: -0.47531548350128333, bias: 0.008602631206074018}
      stance_ankle: {phi_k_sw: -0.6597300155793443, phi_a_st: -2.908380452280975, phi_a_sw: 0.4016880611677216, dphi_a_st: 0.10643712983524743, DS: -0.6435950298114909, bias: -0.08135430849150424}
      swing_ankle: {phi_a_sw: -0.7465700187927247, dphi_t_st: 0.19170646540972983, dphi_a_sw: -0.70000001061949, DS: -0.5289637218863398, bias: 0.24666666840619378}
    init:
      upper_body: {phi_b: -0.017955200384803856, phi_k_st: 0.1634285812238748, phi_k_sw: -0.03201059155346561, dphi_b: -0.4246411489734716, bias: -0.2072983259916249}
      inter_leg: {phi_t_st: -0.06868453705616165, phi_il: -0.020273219258381485, phi_k_st: -0.062191339901485, phi_a_sw: -0.2678582075078336, dphi_b: 0.056049957421948036, dphi_il: 0.08925569018450893, bias: 0.14779752506211127}
      stance_knee: {phi_k_st: -0.05973340045149049, dphi_k_st: 0.695237889012676, bias: 0.2181055013322284}
      swing_knee: {phi_k_st: 0.04570758057994668, phi_k_sw: 0.003206228327469986, dphi_t_st: -0.06341480452337465, dphi_il: 0.2669503862415265, dphi_k_sw: -0.26459120670341024, bias: -0.36927825184653434}
      stance_ankle: {phi_k_sw: 0.2148282611512713, phi_a_st: 0.7405765355842713, phi_a_sw: -0.12250228124966996, dphi_a_st: -0.8023447795189521, DS: 0.06089594734613691, bias: -0.27288603481897705}
      swing_ankle: {phi_a_sw: -0.22010829375228408, dphi_t_st: -0.6277270918089058, dphi_a_sw: -0.11555417992086378, DS: 0.03885523121794454, bias: 0.16933003345932426}

- generation: 2983
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2929926326380386
    learning_rates: {upper_body: 1.07863197091227, inter_leg: 1.1799702615275973, stance_knee: 1.1433093706208677, swing_knee: 0.7819320978610704, stance_ankle: 0.8917899275236055, swing_ankle: 1.1628329895584844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0290491818989993, phi_k_st: -0.10528870814582715, phi_k_sw: -0.35314912893163297, dphi_b: 1.6424236076709187, bias: 0.33123937730538233}
      inter_leg: {phi_t_st: -0.616804033389034, phi_il: -1.6585943617298027, phi_k_st: -0.5061146211105051, phi_a_sw: 0.752776219300673, dphi_b: 0.27143469092133315, dphi_il: -1.5483316555516033, bias: 0.9629332827399564}
      stance_knee: {phi_k_st: -2.0983773003490547, dphi_k_st: -2.395595959604944, bias: 2.1455946470126084}
      swing_knee: {phi_k_st: 0.05202781072447075, phi_k_sw: -0.18760279969317945, dphi_t_st: -0.356530599007935, dphi_il: -0.5350193358075512, dphi_k_sw: -0.47050979693913325, bias: 0.0235305857349272}
      stance_ankle: {phi_k_sw: -0.670312400118231, phi_a_st: -2.977325115862747, phi_a_sw: 0.40336610991487587, dphi_a_st: 0.12409718478280925, DS: -0.6627019965986132, bias: -0.07276603369070733}
      swing_ankle: {phi_a_sw: -0.7337518411002207, dphi_t_st: 0.19478687868473318, dphi_a_sw: -0.6985120934321282, DS: -0.5040091974062336, bias: 0.24457870250851485}
    init:
      upper_body: {phi_b: -0.009170328608514437, phi_k_st: 0.19166915323602063, phi_k_sw: -0.07352648781268765, dphi_b: -0.43146327850987976, bias: -0.196796851281887}
      inter_leg: {phi_t_st: -0.07522765832220239, phi_il: -0.016686455210946523, phi_k_st: -0.024925141223646103, phi_a_sw: -0.3300045196369102, dphi_b: 0.0664090482813226, dphi_il: 0.13193008760474634, bias: 0.18587406992261069}
      stance_knee: {phi_k_st: -0.0901636232971799, dphi_k_st: 0.6420980046422502, bias: 0.21514025689405325}
      swing_knee: {phi_k_st: 0.034155843608873644, phi_k_sw: 0.05264390944785282, dphi_t_st: -0.08208462766650201, dphi_il: 0.26076975147397297, dphi_k_sw: -0.2596760852540626, bias: -0.4054718414674349}
      stance_ankle: {phi_k_sw: 0.2316926887390945, phi_a_st: 0.7313011022571212, phi_a_sw: -0.15734083680812577, dphi_a_st: -0.7798555763637475, DS: 0.0626006402866593, bias: -0.2808260627061764}
      swing_ankle: {phi_a_sw: -0.2600045302760626, dphi_t_st: -0.6226945518995805, dphi_a_sw: -0.12404929469769903, DS: 0.05547519136557548, bias: 0.19178999146724995}

- generation: 2984
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.24167031396876304
    learning_rates: {upper_body: 1.0705899143347755, inter_leg: 1.1757948787603254, stance_knee: 1.1462120412977723, swing_knee: 0.7241536817741192, stance_ankle: 0.9023892413185884, swing_ankle: 1.1797683997541195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0480243534543388, phi_k_st: -0.10436149194353402, phi_k_sw: -0.34716301254114734, dphi_b: 1.6327781414735687, bias: 0.3276149807666113}
      inter_leg: {phi_t_st: -0.6124553639473841, phi_il: -1.6568864322209382, phi_k_st: -0.4894430114319438, phi_a_sw: 0.7818912870570144, dphi_b: 0.2566468312736468, dphi_il: -1.5751994131584657, bias: 0.9708157980287335}
      stance_knee: {phi_k_st: -2.1496076492615384, dphi_k_st: -2.4225776225905262, bias: 2.1498529742517745}
      swing_knee: {phi_k_st: 0.05658301613828504, phi_k_sw: -0.1864002587499819, dphi_t_st: -0.341307277338871, dphi_il: -0.5265131573137243, dphi_k_sw: -0.4648486938031659, bias: 0.004820275839301907}
      stance_ankle: {phi_k_sw: -0.676421864364833, phi_a_st: -2.934286816832645, phi_a_sw: 0.40375722048761387, dphi_a_st: 0.10006140247093967, DS: -0.6706187597323069, bias: -0.08054230934130152}
      swing_ankle: {phi_a_sw: -0.7388996634495776, dphi_t_st: 0.18461096496069235, dphi_a_sw: -0.6995578578485088, DS: -0.5047203963937584, bias: 0.2441774588064135}
    init:
      upper_body: {phi_b: 0.0025357572872826972, phi_k_st: 0.19111730619872533, phi_k_sw: -0.03186400367163494, dphi_b: -0.4310890890406233, bias: -0.1786560355924065}
      inter_leg: {phi_t_st: -0.11148291239363914, phi_il: -0.015067384402187363, phi_k_st: -0.02178209867798788, phi_a_sw: -0.3228319341704326, dphi_b: 0.07747001383367376, dphi_il: 0.07499734528093915, bias: 0.20063536842634055}
      stance_knee: {phi_k_st: -0.11400831943893351, dphi_k_st: 0.6834728967160577, bias: 0.2073028397734299}
      swing_knee: {phi_k_st: 0.058507084386227315, phi_k_sw: 0.0548500145984171, dphi_t_st: -0.03261933467391529, dphi_il: 0.2691718495746854, dphi_k_sw: -0.2777673077725178, bias: -0.3806554799291455}
      stance_ankle: {phi_k_sw: 0.21641735740362497, phi_a_st: 0.7432691331716925, phi_a_sw: -0.15990735156923447, dphi_a_st: -0.7046532622264925, DS: 0.07263177415070175, bias: -0.27409516335098233}
      swing_ankle: {phi_a_sw: -0.20866108924239699, dphi_t_st: -0.6390747819471826, dphi_a_sw: -0.12741921439820542, DS: 0.03499156335598295, bias: 0.19714227391786387}

- generation: 2985
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.28945814341556514
    learning_rates: {upper_body: 1.0719851914143315, inter_leg: 1.212186228637761, stance_knee: 1.1649884307538922, swing_knee: 0.7819390190492931, stance_ankle: 0.9975705902061176, swing_ankle: 1.1389627241239184}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0250854050392064, phi_k_st: -0.1143246045600619, phi_k_sw: -0.34065975168914847, dphi_b: 1.6441910547203133, bias: 0.30905982085083467}
      inter_leg: {phi_t_st: -0.6480762173094667, phi_il: -1.6751654811819687, phi_k_st: -0.48392134198446235, phi_a_sw: 0.7370092929255477, dphi_b: 0.28349370187030953, dphi_il: -1.5604215934082102, bias: 1.0009935349304755}
      stance_knee: {phi_k_st: -2.141577017734906, dphi_k_st: -2.405472132189726, bias: 2.1669677511252945}
      swing_knee: {phi_k_st: 0.059221539882867075, phi_k_sw: -0.17667959850320095, dphi_t_st: -0.3740333643352467, dphi_il: -0.5349737732210066, dphi_k_sw: -0.4693028176649873, bias: 0.0022216756607639694}
      stance_ankle: {phi_k_sw: -0.66004052647506, phi_a_st: -2.953775537818122, phi_a_sw: 0.415387964680361, dphi_a_st: 0.11071046130344414, DS: -0.6929031931939864, bias: -0.09761121395797458}
      swing_ankle: {phi_a_sw: -0.7368716618614793, dphi_t_st: 0.18780616594376717, dphi_a_sw: -0.6983064506789175, DS: -0.48589124200779016, bias: 0.22552783463972764}
    init:
      upper_body: {phi_b: 0.0032865275511173376, phi_k_st: 0.14380939986109936, phi_k_sw: -0.016621161084703108, dphi_b: -0.40019125166413894, bias: -0.18093781874235942}
      inter_leg: {phi_t_st: -0.0523959124908205, phi_il: 0.002019201251410569, phi_k_st: -0.045559190269293386, phi_a_sw: -0.3350418754048197, dphi_b: 0.09773326883568928, dphi_il: 0.08083463080127928, bias: 0.2025660526708968}
      stance_knee: {phi_k_st: -0.04787216915769367, dphi_k_st: 0.6624505171927088, bias: 0.17361279966618762}
      swing_knee: {phi_k_st: 0.0280355337184564, phi_k_sw: -0.005236076926289909, dphi_t_st: -0.054959360059681696, dphi_il: 0.28789439538712314, dphi_k_sw: -0.2794247376994441, bias: -0.39805905542335873}
      stance_ankle: {phi_k_sw: 0.22373901156689543, phi_a_st: 0.7639524284031131, phi_a_sw: -0.0988833765550249, dphi_a_st: -0.7078028002503911, DS: 0.06357574804471641, bias: -0.2744226903663642}
      swing_ankle: {phi_a_sw: -0.20930998260089317, dphi_t_st: -0.6146205794144208, dphi_a_sw: -0.12401623751480217, DS: 0.04001384005535985, bias: 0.18248037494925695}

- generation: 2986
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.39413946246928977
    learning_rates: {upper_body: 1.0884093489475415, inter_leg: 1.1679385246349456, stance_knee: 1.155236793860057, swing_knee: 0.7736279120393607, stance_ankle: 0.8932309605022508, swing_ankle: 1.1762136309986864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0326172825393576, phi_k_st: -0.09749127645408817, phi_k_sw: -0.349147984052507, dphi_b: 1.6439842320409601, bias: 0.32957474722728264}
      inter_leg: {phi_t_st: -0.6114274739979209, phi_il: -1.6545689195672482, phi_k_st: -0.5051259336621237, phi_a_sw: 0.7542845387890214, dphi_b: 0.27732074324707867, dphi_il: -1.5431482366574825, bias: 0.9497006431601296}
      stance_knee: {phi_k_st: -2.1001811574675906, dphi_k_st: -2.396963749953693, bias: 2.1386484074137266}
      swing_knee: {phi_k_st: 0.05404999878561975, phi_k_sw: -0.1825815210984961, dphi_t_st: -0.3499948424239118, dphi_il: -0.5441986882278013, dphi_k_sw: -0.46838632704176725, bias: 0.03498638782820601}
      stance_ankle: {phi_k_sw: -0.6773230473430015, phi_a_st: -2.9718869911612713, phi_a_sw: 0.4038079760749314, dphi_a_st: 0.12195096324782582, DS: -0.6679148885305988, bias: -0.07201146369942063}
      swing_ankle: {phi_a_sw: -0.7441125925162249, dphi_t_st: 0.19930942706213156, dphi_a_sw: -0.7002833907656376, DS: -0.5122709060376326, bias: 0.24292048586902748}
    init:
      upper_body: {phi_b: -0.016826601342702842, phi_k_st: 0.18661716579559354, phi_k_sw: -0.0719305538571314, dphi_b: -0.4245152957925038, bias: -0.20157811360146152}
      inter_leg: {phi_t_st: -0.07407107498319139, phi_il: -0.02766487906922758, phi_k_st: -0.01872821248185044, phi_a_sw: -0.33214725239188936, dphi_b: 0.06084442116194141, dphi_il: 0.15340113421245757, bias: 0.1958632420148884}
      stance_knee: {phi_k_st: -0.08260532402559755, dphi_k_st: 0.6371403570862404, bias: 0.20757370676487563}
      swing_knee: {phi_k_st: 0.03508036150546886, phi_k_sw: 0.051592133051168006, dphi_t_st: -0.08291827189146506, dphi_il: 0.2525705976191007, dphi_k_sw: -0.2642348787303573, bias: -0.4002256607334651}
      stance_ankle: {phi_k_sw: 0.23017496463148776, phi_a_st: 0.7185896344894129, phi_a_sw: -0.15090549192192027, dphi_a_st: -0.7649931520537393, DS: 0.0663874989587456, bias: -0.29640497782453323}
      swing_ankle: {phi_a_sw: -0.2603758127230807, dphi_t_st: -0.6261679591762032, dphi_a_sw: -0.11087698225632733, DS: 0.045520507934157246, bias: 0.1910403194190549}

- generation: 2987
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17363262240566935
    learning_rates: {upper_body: 1.1105171610438052, inter_leg: 1.1686960505777342, stance_knee: 1.165176188051883, swing_knee: 0.731201934194837, stance_ankle: 0.9814814141835554, swing_ankle: 1.135902412440009}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.054190971234776, phi_k_st: -0.09084645909658809, phi_k_sw: -0.32135888572615473, dphi_b: 1.6061926124274055, bias: 0.3037620186437363}
      inter_leg: {phi_t_st: -0.6365944362629793, phi_il: -1.6781588291912064, phi_k_st: -0.5261739506943356, phi_a_sw: 0.7370667308420548, dphi_b: 0.27551850589269494, dphi_il: -1.5415001368533168, bias: 1.0006981819867027}
      stance_knee: {phi_k_st: -2.128773022091526, dphi_k_st: -2.409477201454488, bias: 2.169330313460239}
      swing_knee: {phi_k_st: 0.04372609527656475, phi_k_sw: -0.18119919599811707, dphi_t_st: -0.3533963970880391, dphi_il: -0.5303315340288599, dphi_k_sw: -0.48303407149576144, bias: 0.023390980144584014}
      stance_ankle: {phi_k_sw: -0.6560933481073044, phi_a_st: -2.95271735753757, phi_a_sw: 0.40561504706193185, dphi_a_st: 0.12224900084390387, DS: -0.6814277710296565, bias: -0.08878075953687856}
      swing_ankle: {phi_a_sw: -0.7346231186063908, dphi_t_st: 0.18884055395281588, dphi_a_sw: -0.6935093952897279, DS: -0.5042055358936555, bias: 0.2640271458593205}
    init:
      upper_body: {phi_b: -0.0018546461802901345, phi_k_st: 0.18147319616022964, phi_k_sw: -0.04642101343095009, dphi_b: -0.41145567701344976, bias: -0.196151146769696}
      inter_leg: {phi_t_st: -0.08207390957927602, phi_il: 0.005241912180723387, phi_k_st: -0.02578999471080604, phi_a_sw: -0.3375630714374299, dphi_b: 0.08896924905952709, dphi_il: 0.0747732443459582, bias: 0.19297107960382576}
      stance_knee: {phi_k_st: -0.0820859205888826, dphi_k_st: 0.6359559544946038, bias: 0.20349628099247802}
      swing_knee: {phi_k_st: 0.0554427966291687, phi_k_sw: 0.044911391287790065, dphi_t_st: -0.08505042119185581, dphi_il: 0.26262782847643074, dphi_k_sw: -0.2690861660265373, bias: -0.402205284601117}
      stance_ankle: {phi_k_sw: 0.2310210364188854, phi_a_st: 0.7687239303813523, phi_a_sw: -0.15604109455942194, dphi_a_st: -0.8022782771271303, DS: 0.06635711505301134, bias: -0.2606334430404677}
      swing_ankle: {phi_a_sw: -0.2605992795029167, dphi_t_st: -0.6107604449561533, dphi_a_sw: -0.13072490032768425, DS: 0.03941279733103042, bias: 0.2231425107133585}

- generation: 2988
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17363262240566935
    learning_rates: {upper_body: 1.1105171610438052, inter_leg: 1.1686960505777342, stance_knee: 1.165176188051883, swing_knee: 0.731201934194837, stance_ankle: 0.9814814141835554, swing_ankle: 1.135902412440009}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.054190971234776, phi_k_st: -0.09084645909658809, phi_k_sw: -0.32135888572615473, dphi_b: 1.6061926124274055, bias: 0.3037620186437363}
      inter_leg: {phi_t_st: -0.6365944362629793, phi_il: -1.6781588291912064, phi_k_st: -0.5261739506943356, phi_a_sw: 0.7370667308420548, dphi_b: 0.27551850589269494, dphi_il: -1.5415001368533168, bias: 1.0006981819867027}
      stance_knee: {phi_k_st: -2.128773022091526, dphi_k_st: -2.409477201454488, bias: 2.169330313460239}
      swing_knee: {phi_k_st: 0.04372609527656475, phi_k_sw: -0.18119919599811707, dphi_t_st: -0.3533963970880391, dphi_il: -0.5303315340288599, dphi_k_sw: -0.48303407149576144, bias: 0.023390980144584014}
      stance_ankle: {phi_k_sw: -0.6560933481073044, phi_a_st: -2.95271735753757, phi_a_sw: 0.40561504706193185, dphi_a_st: 0.12224900084390387, DS: -0.6814277710296565, bias: -0.08878075953687856}
      swing_ankle: {phi_a_sw: -0.7346231186063908, dphi_t_st: 0.18884055395281588, dphi_a_sw: -0.6935093952897279, DS: -0.5042055358936555, bias: 0.2640271458593205}
    init:
      upper_body: {phi_b: -0.0018546461802901345, phi_k_st: 0.18147319616022964, phi_k_sw: -0.04642101343095009, dphi_b: -0.41145567701344976, bias: -0.196151146769696}
      inter_leg: {phi_t_st: -0.08207390957927602, phi_il: 0.005241912180723387, phi_k_st: -0.02578999471080604, phi_a_sw: -0.3375630714374299, dphi_b: 0.08896924905952709, dphi_il: 0.0747732443459582, bias: 0.19297107960382576}
      stance_knee: {phi_k_st: -0.0820859205888826, dphi_k_st: 0.6359559544946038, bias: 0.20349628099247802}
      swing_knee: {phi_k_st: 0.0554427966291687, phi_k_sw: 0.044911391287790065, dphi_t_st: -0.08505042119185581, dphi_il: 0.26262782847643074, dphi_k_sw: -0.2690861660265373, bias: -0.402205284601117}
      stance_ankle: {phi_k_sw: 0.2310210364188854, phi_a_st: 0.7687239303813523, phi_a_sw: -0.15604109455942194, dphi_a_st: -0.8022782771271303, DS: 0.06635711505301134, bias: -0.2606334430404677}
      swing_ankle: {phi_a_sw: -0.2605992795029167, dphi_t_st: -0.6107604449561533, dphi_a_sw: -0.13072490032768425, DS: 0.03941279733103042, bias: 0.2231425107133585}

- generation: 2989
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.38047203089249393
    learning_rates: {upper_body: 1.0597082821607684, inter_leg: 1.160146289450761, stance_knee: 1.1554409744672554, swing_knee: 0.7910361551251796, stance_ankle: 0.9885535636402908, swing_ankle: 1.1686176519009979}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.035425957215667, phi_k_st: -0.08252233702492576, phi_k_sw: -0.3401670542765717, dphi_b: 1.6475624442700139, bias: 0.32407433312180983}
      inter_leg: {phi_t_st: -0.6093411697593981, phi_il: -1.6540582534545347, phi_k_st: -0.4969914269933192, phi_a_sw: 0.7634936198350681, dphi_b: 0.27774299774784517, dphi_il: -1.5486122176832395, bias: 0.9704161766607704}
      stance_knee: {phi_k_st: -2.141566269901691, dphi_k_st: -2.3818257580727953, bias: 2.1663993258207332}
      swing_knee: {phi_k_st: 0.05251695819797506, phi_k_sw: -0.19007547448369366, dphi_t_st: -0.35779201486015033, dphi_il: -0.5279874980271336, dphi_k_sw: -0.46418834568315354, bias: 0.021029113049965038}
      stance_ankle: {phi_k_sw: -0.6637175769503822, phi_a_st: -2.959472606534722, phi_a_sw: 0.41416692866614896, dphi_a_st: 0.11051653556010811, DS: -0.6847848281659373, bias: -0.11083383092162934}
      swing_ankle: {phi_a_sw: -0.7314771415320194, dphi_t_st: 0.190104755433006, dphi_a_sw: -0.7015319644465, DS: -0.5110151583493184, bias: 0.22950768926955653}
    init:
      upper_body: {phi_b: 0.009826000425389725, phi_k_st: 0.18144145497840283, phi_k_sw: -0.020309837662651934, dphi_b: -0.3850993239769359, bias: -0.1926191942573028}
      inter_leg: {phi_t_st: -0.10047978666986569, phi_il: -0.01969084235132938, phi_k_st: -0.035242442048437246, phi_a_sw: -0.3497377060285446, dphi_b: 0.08671605300113767, dphi_il: 0.06963328238270286, bias: 0.19505502404303265}
      stance_knee: {phi_k_st: -0.03746260508896357, dphi_k_st: 0.631077712546452, bias: 0.1677480343254771}
      swing_knee: {phi_k_st: 0.03227720129488551, phi_k_sw: 0.04510751776172017, dphi_t_st: -0.0972284104853374, dphi_il: 0.2938700840323304, dphi_k_sw: -0.2738221796045678, bias: -0.4106781080406925}
      stance_ankle: {phi_k_sw: 0.21778368549708813, phi_a_st: 0.7635053664043487, phi_a_sw: -0.09493724150758433, dphi_a_st: -0.7149186185090176, DS: 0.04571580925872338, bias: -0.28526215851123987}
      swing_ankle: {phi_a_sw: -0.20133699578099387, dphi_t_st: -0.6134900891350932, dphi_a_sw: -0.1390192472248365, DS: 0.040482856456740775, bias: 0.19133072611333216}

- generation: 2990
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.28938019357275474
    learning_rates: {upper_body: 1.1121081967162652, inter_leg: 1.2236467470568917, stance_knee: 1.1396401159370286, swing_knee: 0.7185809774373991, stance_ankle: 0.8728135240990152, swing_ankle: 1.1347785707487226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0474477465208698, phi_k_st: -0.10889699905656824, phi_k_sw: -0.32151290456674025, dphi_b: 1.636211759732817, bias: 0.3164076336542721}
      inter_leg: {phi_t_st: -0.6216489325245564, phi_il: -1.6815991299072428, phi_k_st: -0.5098776020905855, phi_a_sw: 0.7652339156034792, dphi_b: 0.2522796874909021, dphi_il: -1.5889018721071924, bias: 0.9993414463974939}
      stance_knee: {phi_k_st: -2.130216395460463, dphi_k_st: -2.4161326599439312, bias: 2.156682295745369}
      swing_knee: {phi_k_st: 0.06347254098326507, phi_k_sw: -0.1941470508053015, dphi_t_st: -0.3723201729046452, dphi_il: -0.5329861211932918, dphi_k_sw: -0.45613374954149327, bias: 0.0017677045858216613}
      stance_ankle: {phi_k_sw: -0.6326162876560623, phi_a_st: -2.9413656638904007, phi_a_sw: 0.3714095522997127, dphi_a_st: 0.11940903659431344, DS: -0.6868595993007431, bias: -0.09077963373397378}
      swing_ankle: {phi_a_sw: -0.7445429946301678, dphi_t_st: 0.1755893668699861, dphi_a_sw: -0.6935013572436718, DS: -0.5002484388726625, bias: 0.2311011203720511}
    init:
      upper_body: {phi_b: -0.0002738252490832715, phi_k_st: 0.1881159387503668, phi_k_sw: -0.05198399739734992, dphi_b: -0.40351232200492615, bias: -0.20813837346824554}
      inter_leg: {phi_t_st: -0.08622057399040613, phi_il: 0.006067064257769157, phi_k_st: -0.03094324710166114, phi_a_sw: -0.34529783150176074, dphi_b: 0.05945103057739604, dphi_il: 0.09516498791209739, bias: 0.20890539260590624}
      stance_knee: {phi_k_st: -0.1131394050289975, dphi_k_st: 0.6532254150451776, bias: 0.1819106378763456}
      swing_knee: {phi_k_st: 0.02674147717829463, phi_k_sw: 0.056431060018863936, dphi_t_st: -0.06464369742406356, dphi_il: 0.26992938027841457, dphi_k_sw: -0.2750841620969239, bias: -0.41464755577599366}
      stance_ankle: {phi_k_sw: 0.2216015523304323, phi_a_st: 0.7424774200291944, phi_a_sw: -0.12137897497631485, dphi_a_st: -0.7853132390511758, DS: 0.05889245777777875, bias: -0.2656644745844432}
      swing_ankle: {phi_a_sw: -0.18733338337503025, dphi_t_st: -0.6182947660617643, dphi_a_sw: -0.1285033558312694, DS: 0.04365656983923801, bias: 0.1845735074511546}

- generation: 2991
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.34467444254065005
    learning_rates: {upper_body: 1.0838123105629933, inter_leg: 1.1651434776151537, stance_knee: 1.1514165812826627, swing_knee: 0.7217673689956545, stance_ankle: 0.8819469283285929, swing_ankle: 1.1394363184762886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0218245116122444, phi_k_st: -0.10616621854462248, phi_k_sw: -0.3369345282154363, dphi_b: 1.6319606580393398, bias: 0.30782075137799647}
      inter_leg: {phi_t_st: -0.6180476587115159, phi_il: -1.689368326081299, phi_k_st: -0.4786311609381218, phi_a_sw: 0.7491445889822334, dphi_b: 0.2724557214705978, dphi_il: -1.536389248121539, bias: 0.9793442862671182}
      stance_knee: {phi_k_st: -2.1333940591355214, dphi_k_st: -2.4030458090560582, bias: 2.1493156711912937}
      swing_knee: {phi_k_st: 0.049936989798072706, phi_k_sw: -0.17541192159826494, dphi_t_st: -0.352016022159026, dphi_il: -0.5235745484069191, dphi_k_sw: -0.47224726292659747, bias: 0.004901537897062723}
      stance_ankle: {phi_k_sw: -0.6754535111358793, phi_a_st: -2.924988614590756, phi_a_sw: 0.4035102948680098, dphi_a_st: 0.11332702134259064, DS: -0.6858153843330035, bias: -0.08749535237721065}
      swing_ankle: {phi_a_sw: -0.7318297710249456, dphi_t_st: 0.18605391467775945, dphi_a_sw: -0.7015397805302512, DS: -0.5037256490600226, bias: 0.25804866890374717}
    init:
      upper_body: {phi_b: 0.011184421663416037, phi_k_st: 0.13802037515979979, phi_k_sw: -0.017149757317907573, dphi_b: -0.4182951873487582, bias: -0.18547013583943336}
      inter_leg: {phi_t_st: -0.07833853639869763, phi_il: -0.04204855650829372, phi_k_st: -0.06531343085082858, phi_a_sw: -0.32156800124285734, dphi_b: 0.08951283787026211, dphi_il: 0.11868256588384281, bias: 0.21812473069548588}
      stance_knee: {phi_k_st: -0.11968961692803883, dphi_k_st: 0.6568144711581654, bias: 0.21080761257377068}
      swing_knee: {phi_k_st: 0.016135576493456233, phi_k_sw: 0.04437636901043824, dphi_t_st: -0.03557688512667952, dphi_il: 0.30616697382991453, dphi_k_sw: -0.2785933222104396, bias: -0.4118126186131875}
      stance_ankle: {phi_k_sw: 0.2473958212449671, phi_a_st: 0.7543194035239517, phi_a_sw: -0.14984594722391306, dphi_a_st: -0.7857074907302273, DS: 0.08453904960974527, bias: -0.27173137135984204}
      swing_ankle: {phi_a_sw: -0.21711070567999508, dphi_t_st: -0.6158490729632592, dphi_a_sw: -0.12433950817689077, DS: 0.058358926953643635, bias: 0.19449644410011355}

- generation: 2992
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3990844445257809
    learning_rates: {upper_body: 1.1031875678082368, inter_leg: 1.2344772346267534, stance_knee: 1.143063858777818, swing_knee: 0.7169736072598331, stance_ankle: 0.8725619453851572, swing_ankle: 1.142509302447592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0276997309356466, phi_k_st: -0.11979258460232796, phi_k_sw: -0.31991358046159046, dphi_b: 1.6669982950938096, bias: 0.3072317351101627}
      inter_leg: {phi_t_st: -0.6146010485499602, phi_il: -1.6390704564300185, phi_k_st: -0.5070674866640447, phi_a_sw: 0.7472324159116303, dphi_b: 0.2532757238316662, dphi_il: -1.6047777152962244, bias: 1.0152230342087567}
      stance_knee: {phi_k_st: -2.1195757996530364, dphi_k_st: -2.429371004917942, bias: 2.159868357443678}
      swing_knee: {phi_k_st: 0.06418676460289688, phi_k_sw: -0.1608780488391537, dphi_t_st: -0.34400781800474756, dphi_il: -0.5413927412869228, dphi_k_sw: -0.46747397106589755, bias: 0.005706864770505047}
      stance_ankle: {phi_k_sw: -0.6199956421143857, phi_a_st: -2.940067794385655, phi_a_sw: 0.3867904518625276, dphi_a_st: 0.12004994909293737, DS: -0.6963657185248464, bias: -0.08433909286993048}
      swing_ankle: {phi_a_sw: -0.7398958992407126, dphi_t_st: 0.19035995338856884, dphi_a_sw: -0.7111375284644194, DS: -0.4943212974384329, bias: 0.23276645375601407}
    init:
      upper_body: {phi_b: 0.0015542293710769008, phi_k_st: 0.18034382507292843, phi_k_sw: -0.036397780987683565, dphi_b: -0.3939188253951903, bias: -0.21013805183159534}
      inter_leg: {phi_t_st: -0.10545834086909978, phi_il: -0.017445148932816686, phi_k_st: -0.04050592386228024, phi_a_sw: -0.3741594086630346, dphi_b: 0.05975790592673876, dphi_il: 0.09328623259961465, bias: 0.20709644974609775}
      stance_knee: {phi_k_st: -0.09374540272869815, dphi_k_st: 0.6363853669000857, bias: 0.1696837895219833}
      swing_knee: {phi_k_st: 0.02289870472221577, phi_k_sw: -0.0012113754984536874, dphi_t_st: -0.08828009369297449, dphi_il: 0.29512950999226023, dphi_k_sw: -0.2711949487825166, bias: -0.41341384468219156}
      stance_ankle: {phi_k_sw: 0.21649751260532946, phi_a_st: 0.7632582971461738, phi_a_sw: -0.13111078010999455, dphi_a_st: -0.7814027253554545, DS: 0.053166614218200424, bias: -0.2755481873958968}
      swing_ankle: {phi_a_sw: -0.19774366136275678, dphi_t_st: -0.6356028811482589, dphi_a_sw: -0.1359359687496211, DS: 0.07672709306032761, bias: 0.1714904146682637}

- generation: 2993
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17426644615866532
    learning_rates: {upper_body: 1.106999970668152, inter_leg: 1.235183306784908, stance_knee: 1.1617752602324798, swing_knee: 0.7227089127967219, stance_ankle: 0.8838189186930391, swing_ankle: 1.1247335920220576}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0454093004678655, phi_k_st: -0.12561816543170357, phi_k_sw: -0.32669155934015687, dphi_b: 1.670054840792136, bias: 0.33746905587713544}
      inter_leg: {phi_t_st: -0.6244931181764132, phi_il: -1.656170067178345, phi_k_st: -0.4736110368017975, phi_a_sw: 0.743556475997662, dphi_b: 0.26682753039045837, dphi_il: -1.540618874179618, bias: 0.986002776974199}
      stance_knee: {phi_k_st: -2.1399257209991553, dphi_k_st: -2.3904094055437533, bias: 2.168754796891676}
      swing_knee: {phi_k_st: 0.06812408474202748, phi_k_sw: -0.1884318852584208, dphi_t_st: -0.356633619233651, dphi_il: -0.5384839085155382, dphi_k_sw: -0.4766339629012249, bias: 0.002113311362015215}
      stance_ankle: {phi_k_sw: -0.6754510640445693, phi_a_st: -2.94738807951765, phi_a_sw: 0.4014404552515165, dphi_a_st: 0.1292261473644628, DS: -0.6881524381475288, bias: -0.08389445325307462}
      swing_ankle: {phi_a_sw: -0.7668470094830976, dphi_t_st: 0.1932750302441922, dphi_a_sw: -0.7066883150664669, DS: -0.4957392416926262, bias: 0.24772993126382348}
    init:
      upper_body: {phi_b: -0.015339429032335102, phi_k_st: 0.17868817931140166, phi_k_sw: -0.0525023195430848, dphi_b: -0.38883942422524304, bias: -0.16062966328476955}
      inter_leg: {phi_t_st: -0.055811949566815316, phi_il: 0.021969012952409005, phi_k_st: -0.0608310380062777, phi_a_sw: -0.31371478872997555, dphi_b: 0.10561260066296711, dphi_il: 0.07195600834423158, bias: 0.17287495359648833}
      stance_knee: {phi_k_st: -0.07785072338547329, dphi_k_st: 0.6599254470073262, bias: 0.21960118712074264}
      swing_knee: {phi_k_st: 0.02652037255130261, phi_k_sw: -0.006701539130290694, dphi_t_st: -0.04079244083531316, dphi_il: 0.3045218011772357, dphi_k_sw: -0.28722108307837174, bias: -0.3976338293787345}
      stance_ankle: {phi_k_sw: 0.22677670005685907, phi_a_st: 0.7509160024624438, phi_a_sw: -0.16140883936953426, dphi_a_st: -0.7155036870773964, DS: 0.045237363921294474, bias: -0.25817011316054306}
      swing_ankle: {phi_a_sw: -0.24880031453650767, dphi_t_st: -0.6250229826333138, dphi_a_sw: -0.13264428444619877, DS: 0.08050280110171683, bias: 0.16576744321873663}

- generation: 2994
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.37616264101604685
    learning_rates: {upper_body: 1.075381979429345, inter_leg: 1.1612384594016791, stance_knee: 1.1776422137521458, swing_knee: 0.717250058745243, stance_ankle: 0.9580428515783322, swing_ankle: 1.161380481639773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0171412163564277, phi_k_st: -0.08395878083485084, phi_k_sw: -0.34310527587279654, dphi_b: 1.6567641108006732, bias: 0.3220032961004653}
      inter_leg: {phi_t_st: -0.5794479601609415, phi_il: -1.6439486025461096, phi_k_st: -0.5180087636373983, phi_a_sw: 0.7458524314870647, dphi_b: 0.24365194007663624, dphi_il: -1.6193848278649792, bias: 0.9774173673333602}
      stance_knee: {phi_k_st: -2.160508237956556, dphi_k_st: -2.3959897433424424, bias: 2.162936114458605}
      swing_knee: {phi_k_st: 0.06410180153141268, phi_k_sw: -0.17505377801350172, dphi_t_st: -0.36499282186942456, dphi_il: -0.5444441225035356, dphi_k_sw: -0.4722649711461578, bias: 0.01798605305706566}
      stance_ankle: {phi_k_sw: -0.6649864773742906, phi_a_st: -2.9493958619200553, phi_a_sw: 0.38701191502590504, dphi_a_st: 0.10802917359377368, DS: -0.6741448176081238, bias: -0.08464201767447134}
      swing_ankle: {phi_a_sw: -0.7365238229092153, dphi_t_st: 0.18752805325505723, dphi_a_sw: -0.7042999657252735, DS: -0.5075273122435042, bias: 0.23369052196974643}
    init:
      upper_body: {phi_b: -0.003954395089993977, phi_k_st: 0.1820061853355233, phi_k_sw: -0.019729497826964003, dphi_b: -0.3803610745488636, bias: -0.1852041541186047}
      inter_leg: {phi_t_st: -0.10096767673679873, phi_il: -0.02853124510513569, phi_k_st: -0.05160309883742908, phi_a_sw: -0.31401156853852746, dphi_b: 0.06545748064489988, dphi_il: 0.0752641282895774, bias: 0.187610079584405}
      stance_knee: {phi_k_st: -0.07419659593112186, dphi_k_st: 0.6541887233669129, bias: 0.19034076905961933}
      swing_knee: {phi_k_st: 0.02872462925961529, phi_k_sw: 0.03649702948052371, dphi_t_st: -0.09612962977037892, dphi_il: 0.29505923390801597, dphi_k_sw: -0.2739805184588811, bias: -0.4118894469373132}
      stance_ankle: {phi_k_sw: 0.23228201980364507, phi_a_st: 0.7684045932538736, phi_a_sw: -0.14813147065984225, dphi_a_st: -0.7123393181897937, DS: 0.09333954417098297, bias: -0.27987920694664875}
      swing_ankle: {phi_a_sw: -0.20064626158721605, dphi_t_st: -0.61182447535644, dphi_a_sw: -0.13184069539612933, DS: 0.061799959891758724, bias: 0.17101962901951062}

- generation: 2995
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19503464535915258
    learning_rates: {upper_body: 1.085333026726486, inter_leg: 1.2435032722311377, stance_knee: 1.160636174860951, swing_knee: 0.7318048654354848, stance_ankle: 0.884489282256189, swing_ankle: 1.1477241847925224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0021295541894157, phi_k_st: -0.12026397247850346, phi_k_sw: -0.33992029146235814, dphi_b: 1.6517354204359591, bias: 0.32485642295690265}
      inter_leg: {phi_t_st: -0.6309328548957824, phi_il: -1.656071310403532, phi_k_st: -0.4787880888914679, phi_a_sw: 0.7464831206929365, dphi_b: 0.28092039420588194, dphi_il: -1.5349660925339026, bias: 0.9730619572459444}
      stance_knee: {phi_k_st: -2.1431137399875255, dphi_k_st: -2.3794798761437943, bias: 2.1606872358757894}
      swing_knee: {phi_k_st: 0.06838163634286233, phi_k_sw: -0.18378867444254893, dphi_t_st: -0.357426548380211, dphi_il: -0.5405204371531336, dphi_k_sw: -0.4852427598502844, bias: 0.004916330919232483}
      stance_ankle: {phi_k_sw: -0.6787710163341344, phi_a_st: -2.9486155770271862, phi_a_sw: 0.4059471498442291, dphi_a_st: 0.13595831630401053, DS: -0.6951244647314956, bias: -0.09583651503077764}
      swing_ankle: {phi_a_sw: -0.7611321963844315, dphi_t_st: 0.19250092054186882, dphi_a_sw: -0.7015474656745777, DS: -0.4979708862074819, bias: 0.25033796285904875}
    init:
      upper_body: {phi_b: 0.026386768479587753, phi_k_st: 0.1808221020289027, phi_k_sw: -0.05382181444455455, dphi_b: -0.4060062977193842, bias: -0.15669919925384734}
      inter_leg: {phi_t_st: -0.09495312646751859, phi_il: 0.01446631895490295, phi_k_st: -0.04278149467988465, phi_a_sw: -0.3134098557293509, dphi_b: 0.09649817427362055, dphi_il: 0.07217506326346286, bias: 0.193021563504238}
      stance_knee: {phi_k_st: -0.07633701637042041, dphi_k_st: 0.6488254962849891, bias: 0.2147425225512068}
      swing_knee: {phi_k_st: 0.025896054564895177, phi_k_sw: -0.0014158196069949495, dphi_t_st: -0.048313121218866245, dphi_il: 0.31040437024916023, dphi_k_sw: -0.28228523610278644, bias: -0.4265320112619554}
      stance_ankle: {phi_k_sw: 0.23127378502553755, phi_a_st: 0.7479351179368461, phi_a_sw: -0.1556079451091649, dphi_a_st: -0.7222900528577135, DS: 0.05869679453671681, bias: -0.27699865403167195}
      swing_ankle: {phi_a_sw: -0.24390198852874606, dphi_t_st: -0.6244793005604442, dphi_a_sw: -0.13013252496291283, DS: 0.07930348085185446, bias: 0.16643535876109636}

- generation: 2996
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3104345680388983
    learning_rates: {upper_body: 1.0584263190449228, inter_leg: 1.1517830698903198, stance_knee: 1.168890344324634, swing_knee: 0.7082566534057467, stance_ankle: 0.978090570516337, swing_ankle: 1.1661643085404418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0536700754822903, phi_k_st: -0.08347338352593525, phi_k_sw: -0.3367118294810569, dphi_b: 1.6498146914821659, bias: 0.31085618054468983}
      inter_leg: {phi_t_st: -0.591971906565324, phi_il: -1.6545951940350525, phi_k_st: -0.47948408905459394, phi_a_sw: 0.7461972066558554, dphi_b: 0.278028041309495, dphi_il: -1.569335502993863, bias: 0.983908699703095}
      stance_knee: {phi_k_st: -2.151597931461878, dphi_k_st: -2.398830759623933, bias: 2.170508038447673}
      swing_knee: {phi_k_st: 0.06035133794407201, phi_k_sw: -0.16917596126960077, dphi_t_st: -0.35537191029421156, dphi_il: -0.548265126491665, dphi_k_sw: -0.4401991928038412, bias: 0.016817600269238092}
      stance_ankle: {phi_k_sw: -0.6766739954371511, phi_a_st: -2.9632071097122203, phi_a_sw: 0.3792810109242079, dphi_a_st: 0.12344049406603425, DS: -0.6752847095451447, bias: -0.08921627274849762}
      swing_ankle: {phi_a_sw: -0.7357636472480193, dphi_t_st: 0.17894113590439722, dphi_a_sw: -0.7324386041797862, DS: -0.49566476501543505, bias: 0.20135402920334597}
    init:
      upper_body: {phi_b: 0.011390125321692588, phi_k_st: 0.18419906098659028, phi_k_sw: -0.010741022283801405, dphi_b: -0.3813490911487597, bias: -0.1937111447479986}
      inter_leg: {phi_t_st: -0.11098687499451636, phi_il: -0.029394983181008423, phi_k_st: -0.047425025473276844, phi_a_sw: -0.30794504301311526, dphi_b: 0.1165842574101019, dphi_il: 0.06827616979880703, bias: 0.17597095396515317}
      stance_knee: {phi_k_st: -0.0346917407742119, dphi_k_st: 0.6470424760438204, bias: 0.18481159269466785}
      swing_knee: {phi_k_st: 0.01660618307615185, phi_k_sw: 0.04169879996221064, dphi_t_st: -0.09074358786974696, dphi_il: 0.2812772470551599, dphi_k_sw: -0.256880705691126, bias: -0.4164343320239649}
      stance_ankle: {phi_k_sw: 0.23470806547738868, phi_a_st: 0.7553831478777627, phi_a_sw: -0.14449738219926545, dphi_a_st: -0.7044334420389207, DS: 0.09639357277960843, bias: -0.23932604116725187}
      swing_ankle: {phi_a_sw: -0.18788199257937732, dphi_t_st: -0.6188613644241707, dphi_a_sw: -0.13748884620585336, DS: 0.04582348820752464, bias: 0.15976085839851545}

- generation: 2997
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2739184374855037
    learning_rates: {upper_body: 1.0881536815051291, inter_leg: 1.1644279185817894, stance_knee: 1.15339014690274, swing_knee: 0.7346680950535324, stance_ankle: 0.8837119450509433, swing_ankle: 1.1341793081718705}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0009005829157491, phi_k_st: -0.11001068979077004, phi_k_sw: -0.30076029666577214, dphi_b: 1.654298857340953, bias: 0.32451503216355565}
      inter_leg: {phi_t_st: -0.6152478601236665, phi_il: -1.6572342149853523, phi_k_st: -0.4904272732618514, phi_a_sw: 0.7503790354135071, dphi_b: 0.25631187073162703, dphi_il: -1.539561769195951, bias: 0.9643859280592104}
      stance_knee: {phi_k_st: -2.1192793540294295, dphi_k_st: -2.395421504071873, bias: 2.1604379205992696}
      swing_knee: {phi_k_st: 0.06356380671038601, phi_k_sw: -0.18755132348500375, dphi_t_st: -0.3569373594677209, dphi_il: -0.5183998500560226, dphi_k_sw: -0.47031218703849503, bias: -0.002168851543091761}
      stance_ankle: {phi_k_sw: -0.6539981509208177, phi_a_st: -2.9518822081842515, phi_a_sw: 0.4072951358386611, dphi_a_st: 0.1159007772133941, DS: -0.6969904106827092, bias: -0.10089407833928156}
      swing_ankle: {phi_a_sw: -0.7282950167574836, dphi_t_st: 0.18562560064060518, dphi_a_sw: -0.6923078018029825, DS: -0.4999225968117426, bias: 0.2515164086198347}
    init:
      upper_body: {phi_b: 0.028108270737409513, phi_k_st: 0.18095555854460774, phi_k_sw: -0.056610101590232574, dphi_b: -0.39553238188781875, bias: -0.16325917494120606}
      inter_leg: {phi_t_st: -0.11249202138057278, phi_il: 0.016760202340001588, phi_k_st: -0.030989801414857528, phi_a_sw: -0.31065259691422564, dphi_b: 0.07316817052140545, dphi_il: 0.07177300040202271, bias: 0.19792102527546587}
      stance_knee: {phi_k_st: -0.06383345965953038, dphi_k_st: 0.6643688282751549, bias: 0.1752837048085826}
      swing_knee: {phi_k_st: 0.021515389512050443, phi_k_sw: 0.0005589214906679997, dphi_t_st: -0.04527500819845176, dphi_il: 0.2921595116753476, dphi_k_sw: -0.2799710312927078, bias: -0.3847331437070797}
      stance_ankle: {phi_k_sw: 0.2310231370931848, phi_a_st: 0.7609499719349986, phi_a_sw: -0.15101054374266662, dphi_a_st: -0.7844984940470883, DS: 0.05838502750031259, bias: -0.274830603010738}
      swing_ankle: {phi_a_sw: -0.20362252180364948, dphi_t_st: -0.6095393130476775, dphi_a_sw: -0.13031592929472796, DS: 0.07815035793050645, bias: 0.1628485891271665}

- generation: 2998
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.35305509411733776
    learning_rates: {upper_body: 1.0458466289333226, inter_leg: 1.1378961962742862, stance_knee: 1.1194610980667212, swing_knee: 0.7019604253592853, stance_ankle: 0.893130922722702, swing_ankle: 1.1370600701634304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0589312787064327, phi_k_st: -0.12108962743753224, phi_k_sw: -0.31331774452340866, dphi_b: 1.6501642750390944, bias: 0.3120743605038051}
      inter_leg: {phi_t_st: -0.6063133255526463, phi_il: -1.6676009342423703, phi_k_st: -0.48496002042215125, phi_a_sw: 0.766612101992916, dphi_b: 0.22706934757918135, dphi_il: -1.5940872806775264, bias: 0.9625673927285602}
      stance_knee: {phi_k_st: -2.134546576295974, dphi_k_st: -2.3555735796237394, bias: 2.1797942498744525}
      swing_knee: {phi_k_st: 0.06494842196447996, phi_k_sw: -0.18525840747106667, dphi_t_st: -0.3624551548350978, dphi_il: -0.525100832377273, dphi_k_sw: -0.48385252543035406, bias: 0.008634501806990894}
      stance_ankle: {phi_k_sw: -0.664675623223103, phi_a_st: -2.9608273548714332, phi_a_sw: 0.41543435311648763, dphi_a_st: 0.12882774910944125, DS: -0.6680136836889543, bias: -0.09589784867346386}
      swing_ankle: {phi_a_sw: -0.744725855905884, dphi_t_st: 0.1813550310141776, dphi_a_sw: -0.7034596670792631, DS: -0.48307998921372114, bias: 0.2409283693720152}
    init:
      upper_body: {phi_b: -0.04256094178842636, phi_k_st: 0.14377442911784977, phi_k_sw: -0.06389397199461018, dphi_b: -0.425866928568966, bias: -0.205215186301583}
      inter_leg: {phi_t_st: -0.051673242537931235, phi_il: 0.007460149953543706, phi_k_st: -0.040190068763248474, phi_a_sw: -0.31886847711250077, dphi_b: 0.0665755309421693, dphi_il: 0.09140620564004466, bias: 0.1909970946197258}
      stance_knee: {phi_k_st: -0.0554843473866194, dphi_k_st: 0.6354093753766364, bias: 0.17426587855006562}
      swing_knee: {phi_k_st: 0.00531822834146979, phi_k_sw: 0.012783084748879608, dphi_t_st: -0.0376077521571271, dphi_il: 0.2945820358016635, dphi_k_sw: -0.2938336587338002, bias: -0.4100739729243057}
      stance_ankle: {phi_k_sw: 0.22463008159102038, phi_a_st: 0.7550550409635848, phi_a_sw: -0.13337081003372406, dphi_a_st: -0.7088352045546628, DS: 0.07593681481427564, bias: -0.27833497410409364}
      swing_ankle: {phi_a_sw: -0.21554718108992463, dphi_t_st: -0.6206011315489117, dphi_a_sw: -0.11154214348543293, DS: 0.08490804289349768, bias: 0.17194816331966029}

- generation: 2999
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lrwalk_rsil
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4210042533571047
    learning_rates: {upper_body: 1.0549388272214664, inter_leg: 1.1678862656260107, stance_knee: 1.1715383158720678, swing_knee: 0.727331867839999, stance_ankle: 0.9814647741356851, swing_ankle: 1.1551846557765353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.0462158150344185, phi_k_st: -0.12051457317687612, phi_k_sw: -0.33998388246460676, dphi_b: 1.641454964311991, bias: 0.3143809996323655}
      inter_leg: {phi_t_st: -0.6189988357926629, phi_il: -1.662379773373075, phi_k_st: -0.4768347862435919, phi_a_sw: 0.72188654191493, dphi_b: 0.2826407060506699, dphi_il: -1.5859026161720327, bias: 0.9833504787707393}
      stance_knee: {phi_k_st: -2.135652947054865, dphi_k_st: -2.4128142667616337, bias: 2.1583341967733043}
      swing_knee: {phi_k_st: 0.06433390128721446, phi_k_sw: -0.17747594398807004, dphi_t_st: -0.37374931537888656, dphi_il: -0.5326652897537242, dphi_k_sw: -0.4794883671660303, bias: 0.003317545541671637}
      stance_ankle: {phi_k_sw: -0.6462878819876458, phi_a_st: -2.948908320804827, phi_a_sw: 0.4106516978689402, dphi_a_st: 0.12855847762637831, DS: -0.6818657075844949, bias: -0.10718898924896411}
      swing_ankle: {phi_a_sw: -0.7251284513796468, dphi_t_st: 0.17838641844037018, dphi_a_sw: -0.6894940638678487, DS: -0.5031975388343154, bias: 0.20412165948004923}
    init:
      upper_body: {phi_b: 0.005249695358288621, phi_k_st: 0.1487524984704118, phi_k_sw: 0.0023712418121199343, dphi_b: -0.3829022669908172, bias: -0.20472597844982232}
      inter_leg: {phi_t_st: -0.15081779216394856, phi_il: 0.000706407470128944, phi_k_st: -0.050153667500403065, phi_a_sw: -0.31578440604421854, dphi_b: 0.0912563637445048, dphi_il: 0.090113126167307, bias: 0.2124799721199666}
      stance_knee: {phi_k_st: -0.05232658132450653, dphi_k_st: 0.6628041433544456, bias: 0.16483623298008684}
      swing_knee: {phi_k_st: 0.013726644032535514, phi_k_sw: -0.002953570510207384, dphi_t_st: -0.09065546382690369, dphi_il: 0.2907040111662116, dphi_k_sw: -0.29219040763319787, bias: -0.4049894512432538}
      stance_ankle: {phi_k_sw: 0.22938401128139932, phi_a_st: 0.7360853242019388, phi_a_sw: -0.14570193016909086, dphi_a_st: -0.7011723074079179, DS: 0.0793306293802043, bias: -0.2903132787839551}
      swing_ankle: {phi_a_sw: -0.2207153730870899, dphi_t_st: -0.6198068875014895, dphi_a_sw: -0.12127051583360898, DS: 0.07454615072166569, bias: 0.17993007183324064}

