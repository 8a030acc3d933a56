# tournament candidates: the best of each of the stage's last generations
- generation: 575
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0572439812208385
    learning_rates: {upper_body: 1.012730461803947, inter_leg: 0.7926394790187379, stance_knee: 1.0606403128869835, swing_knee: 0.5187471056855545, stance_ankle: 0.9480058728884566, swing_ankle: 0.45707439641709796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6908729537542904, phi_t_st: 0.32522992106973037, phi_il: -0.36319293752814474, phi_k_st: -0.3156212600052486, phi_k_sw: -0.472468523208127, phi_a_st: 0.36812472807155766, dphi_b: 1.9077663164064684, dphi_il: -0.3659959694149745, dphi_k_sw: 0.5848606700095985, bias: 0.6969729090737647}
      inter_leg: {phi_t_st: -0.7159944532657175, phi_il: -1.5765698315250778, phi_k_st: -0.23905419148542584, phi_k_sw: -0.3641445003230243, phi_a_st: 0.5334056496143978, phi_a_sw: 0.18330263884781506, dphi_b: 0.532228272524434, dphi_il: -1.3752218698601983, dphi_k_sw: 0.07954880242107487, DS: -0.08428430555731709, bias: 0.8249042481770172}
      stance_knee: {phi_k_st: -2.7074971412002773, phi_a_st: 0.34436447974621287, dphi_t_st: -0.3482292274000554, dphi_k_st: -2.080400005109364, dphi_a_st: -0.2831125113128236, bias: 2.370385704171411}
      swing_knee: {phi_b: -0.4780525636011931, phi_il: 0.13394372579201483, phi_k_st: 0.05038028659047108, phi_k_sw: -0.24064791513237446, phi_a_st: -0.18768353899297321, phi_a_sw: -0.31992955726278705, dphi_b: 0.17877166765424632, dphi_t_st: -0.3505803780657211, dphi_il: -0.4624446290224297, dphi_k_sw: -0.3841180747110655, dphi_a_st: 0.1184461681652293, dphi_a_sw: -0.15560944106230473, bias: 0.13535214547336002}
      stance_ankle: {phi_k_sw: -0.9348650493618009, phi_a_st: -3.026602610318445, phi_a_sw: 0.5986760112487574, dphi_a_st: -0.3459263848141633, dphi_a_sw: 0.9647761016517941, DS: -0.971262971107483, bias: -0.30401878852456754}
      swing_ankle: {phi_il: -0.07655427759243345, phi_k_st: 0.13667034641067646, phi_a_sw: -0.47011819396020077, dphi_t_st: 0.2716246429913304, dphi_a_st: -0.1346306430848995, dphi_a_sw: -0.5644189177126849, DS: -0.40148127053615834, bias: 0.06698568383354896}
    init:
      upper_body: {phi_b: -1.3124928989750535, phi_t_st: -0.23302701652153635, phi_il: 0.028191007485813963, phi_k_st: 0.10876857315693116, phi_k_sw: 0.49638499377678685, phi_a_st: 0.04305426031610012, dphi_b: 0.7529630095958021, dphi_il: -0.1770759847060798, dphi_k_sw: 0.11810001982247208, bias: -0.2355380831902733}
      inter_leg: {phi_t_st: 0.1135667781162789, phi_il: -0.2349586451859535, phi_k_st: -0.008073829007644175, phi_k_sw: 0.30700672279365177, phi_a_st: 0.024062655721064186, phi_a_sw: -0.11467295152409096, dphi_b: -0.23324838181472268, dphi_il: 0.3009867008601153, dphi_k_sw: 0.20630874804507301, DS: -0.23523078264692773, bias: 0.233854612694011}
      stance_knee: {phi_k_st: 0.4523819403572635, phi_a_st: 0.10088863556486154, dphi_t_st: 0.2432139350829915, dphi_k_st: 0.14371430900378487, dphi_a_st: 0.20928680710587524, bias: -0.14679642835647508}
      swing_knee: {phi_b: 0.1418672691789354, phi_il: -0.16858507627836458, phi_k_st: -0.15447235952244176, phi_k_sw: -0.08377828518840871, phi_a_st: 0.1382747972888531, phi_a_sw: 0.21348827751487234, dphi_b: 0.2964086118976876, dphi_t_st: 0.3156455800945278, dphi_il: 0.003979232648389501, dphi_k_sw: -0.5021897191227607, dphi_a_st: -0.3160654682619304, dphi_a_sw: -0.1571026406896588, bias: 0.10443147920323279}
      stance_ankle: {phi_k_sw: 0.15783666548591913, phi_a_st: 0.16617195872819907, phi_a_sw: 0.3273096548308757, dphi_a_st: -0.5835927543046228, dphi_a_sw: 0.37409483897907425, DS: -0.3004296450413305, bias: 0.827294437065902}
      swing_ankle: {phi_il: -0.11760392033879136, phi_k_st: -0.05074804105541449, phi_a_sw: -0.2994399632817178, dphi_t_st: 0.010098351639847798, dphi_a_st: -0.14925253785333467, dphi_a_sw: -0.13337870925427667, DS: 0.16004218004412177, bias: -0.045535569407991534}

- generation: 576
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9736186960712949
    learning_rates: {upper_body: 1.01074379802595, inter_leg: 0.7855883617846184, stance_knee: 1.0545276414187759, swing_knee: 0.46159837396991554, stance_ankle: 0.8867167850080588, swing_ankle: 0.45022080817603544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6854316892291057, phi_t_st: 0.360181658457879, phi_il: -0.3956573624100271, phi_k_st: -0.32711282037846645, phi_k_sw: -0.4732351240721012, phi_a_st: 0.3659419060417588, dphi_b: 1.9177742224628822, dphi_il: -0.35763554955722926, dphi_k_sw: 0.6071310701589331, bias: 0.7112793730762812}
      inter_leg: {phi_t_st: -0.7280807854864473, phi_il: -1.6016582402282076, phi_k_st: -0.21785127307243307, phi_k_sw: -0.39583337509119376, phi_a_st: 0.5270099214346914, phi_a_sw: 0.1863569789147848, dphi_b: 0.5358022492027437, dphi_il: -1.3781534345314923, dphi_k_sw: 0.0761034002621547, DS: -0.09463231139435901, bias: 0.837353014450254}
      stance_knee: {phi_k_st: -2.7247780569192126, phi_a_st: 0.32880840993452076, dphi_t_st: -0.36210931561063486, dphi_k_st: -2.036938358533363, dphi_a_st: -0.25458064770921873, bias: 2.3898685069684817}
      swing_knee: {phi_b: -0.4748073307542998, phi_il: 0.12816878722890193, phi_k_st: 0.07002393561226034, phi_k_sw: -0.2499415364871695, phi_a_st: -0.18676082447916506, phi_a_sw: -0.31336322444646547, dphi_b: 0.18393688224928736, dphi_t_st: -0.34531531579664715, dphi_il: -0.45759248906889793, dphi_k_sw: -0.38588317708412784, dphi_a_st: 0.12012336717496583, dphi_a_sw: -0.12548212524412677, bias: 0.12099670026928964}
      stance_ankle: {phi_k_sw: -0.9248628715193541, phi_a_st: -3.0127048346158216, phi_a_sw: 0.6426718928958699, dphi_a_st: -0.33294236322165316, dphi_a_sw: 0.9858499149727205, DS: -0.951449034213356, bias: -0.3731826332578135}
      swing_ankle: {phi_il: -0.1049490488407855, phi_k_st: 0.14610490512666238, phi_a_sw: -0.47673321563830784, dphi_t_st: 0.261685552690414, dphi_a_st: -0.1284801442590353, dphi_a_sw: -0.5652549552599997, DS: -0.4045303982017666, bias: 0.0710748299464647}
    init:
      upper_body: {phi_b: -1.2944493009866462, phi_t_st: -0.21409935074930983, phi_il: 0.10905169161895213, phi_k_st: 0.10404593801857702, phi_k_sw: 0.4913731923842162, phi_a_st: 0.019211018956869903, dphi_b: 0.7795507508473318, dphi_il: -0.17492338529564166, dphi_k_sw: 0.14558502846678323, bias: -0.21988720229010664}
      inter_leg: {phi_t_st: 0.11314414037659419, phi_il: -0.23521271445811653, phi_k_st: -0.007935092028582785, phi_k_sw: 0.27562019983732855, phi_a_st: -0.004141290989667158, phi_a_sw: -0.14071862981416958, dphi_b: -0.22172784130294726, dphi_il: 0.3214659965090756, dphi_k_sw: 0.20149422776191692, DS: -0.22655687634126134, bias: 0.2213711541955956}
      stance_knee: {phi_k_st: 0.46041553204989183, phi_a_st: 0.09213558308628142, dphi_t_st: 0.24475797786235617, dphi_k_st: 0.1455708772942552, dphi_a_st: 0.22678036662454654, bias: -0.1554499171527097}
      swing_knee: {phi_b: 0.14037170358845943, phi_il: -0.1564605852217151, phi_k_st: -0.14355435995945764, phi_k_sw: -0.0696463777921794, phi_a_st: 0.13323399016048662, phi_a_sw: 0.21613687524956957, dphi_b: 0.29568459311226425, dphi_t_st: 0.30018184342281756, dphi_il: 0.0013975204458760585, dphi_k_sw: -0.4903611013483288, dphi_a_st: -0.3191041217375028, dphi_a_sw: -0.14462839257933804, bias: 0.10425278493149379}
      stance_ankle: {phi_k_sw: 0.1879996232387408, phi_a_st: 0.16581900685350187, phi_a_sw: 0.2542751764679026, dphi_a_st: -0.5800801949104812, dphi_a_sw: 0.3451302160095824, DS: -0.3579877377473647, bias: 0.8136407255185631}
      swing_ankle: {phi_il: -0.10249769868317725, phi_k_st: -0.0695143647884455, phi_a_sw: -0.29225887476151574, dphi_t_st: 0.019741543367225417, dphi_a_st: -0.14399640682729686, dphi_a_sw: -0.1267454384082073, DS: 0.14745203329665998, bias: -0.045001107661569235}

- generation: 577
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9548331052369804
    learning_rates: {upper_body: 1.0256207896153904, inter_leg: 0.8103782036235683, stance_knee: 1.0557917681263511, swing_knee: 0.5425944236610073, stance_ankle: 0.908502057775317, swing_ankle: 0.4338531556419811}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6908147246014487, phi_t_st: 0.34072231296736943, phi_il: -0.35999377427553714, phi_k_st: -0.34988490488610974, phi_k_sw: -0.4979880118498594, phi_a_st: 0.3718999310929059, dphi_b: 1.9493840382999046, dphi_il: -0.36744399133011485, dphi_k_sw: 0.6232888666159649, bias: 0.6811109983827568}
      inter_leg: {phi_t_st: -0.7215328397600907, phi_il: -1.570472406053905, phi_k_st: -0.24626031751473404, phi_k_sw: -0.4065052459228322, phi_a_st: 0.5374369565793915, phi_a_sw: 0.17865186803876368, dphi_b: 0.5372504505744793, dphi_il: -1.365847952946766, dphi_k_sw: 0.09548487761976654, dphi_a_st: -0.06136655673910783, DS: -0.08553506508267009, bias: 0.8280235258196439}
      stance_knee: {phi_k_st: -2.703653587045832, phi_a_st: 0.349746675005193, dphi_t_st: -0.3351684319769065, dphi_k_st: -2.0372886877655754, bias: 2.3686414010027232}
      swing_knee: {phi_b: -0.489774932408564, phi_il: 0.14164845705789134, phi_k_st: 0.046033516847278876, phi_k_sw: -0.2510589806963072, phi_a_st: -0.18125831995948172, phi_a_sw: -0.3029281512854212, dphi_b: 0.1932043654132033, dphi_t_st: -0.33996798783580684, dphi_il: -0.4531224268758346, dphi_k_sw: -0.38821526078355506, dphi_a_st: 0.11517811431854358, dphi_a_sw: -0.13752020720148797, bias: 0.13601671343634084}
      stance_ankle: {phi_k_sw: -0.8873593093711178, phi_a_st: -3.0386344311424933, phi_a_sw: 0.6508980976373548, dphi_a_st: -0.3317401086078646, dphi_a_sw: 1.001863741040571, DS: -0.9882138824116875, bias: -0.3704413986417564}
      swing_ankle: {phi_il: -0.07812203815603973, phi_k_st: 0.131388626592421, phi_a_sw: -0.4641711237847222, dphi_t_st: 0.26754351985333436, dphi_a_st: -0.11215016893868646, dphi_a_sw: -0.5646840500701157, DS: -0.4017453532896553, bias: 0.06433492832773069}
    init:
      upper_body: {phi_b: -1.302030895800074, phi_t_st: -0.24516022433733306, phi_il: 0.036355162660364, phi_k_st: 0.11344689820237935, phi_k_sw: 0.46534361988649864, phi_a_st: 0.025269061334215904, dphi_b: 0.7645519615183657, dphi_il: -0.16279142637323774, dphi_k_sw: 0.14960383392944154, bias: -0.23509901409538647}
      inter_leg: {phi_t_st: 0.11231890116198288, phi_il: -0.2492871155243669, phi_k_st: 0.0075416363324861384, phi_k_sw: 0.270382204819795, phi_a_st: 0.023778663820057038, phi_a_sw: -0.14113597133774278, dphi_b: -0.24769252186478358, dphi_il: 0.2998169625145426, dphi_k_sw: 0.20839619378461874, dphi_a_st: -0.2192212233380871, DS: -0.23198091458503145, bias: 0.21888043627041603}
      stance_knee: {phi_k_st: 0.47419646542472416, phi_a_st: 0.09162205274967103, dphi_t_st: 0.26012823897113585, dphi_k_st: 0.1389665731130726, bias: -0.1418531146508682}
      swing_knee: {phi_b: 0.14298746235139204, phi_il: -0.18151651972700067, phi_k_st: -0.164795129374302, phi_k_sw: -0.06812999777758573, phi_a_st: 0.14049310014888397, phi_a_sw: 0.21120006179949488, dphi_b: 0.29743826240653026, dphi_t_st: 0.3069160251681745, dphi_il: -0.017477004182926786, dphi_k_sw: -0.49682046503994215, dphi_a_st: -0.32854227538713193, dphi_a_sw: -0.1383757562994028, bias: 0.09991821945850356}
      stance_ankle: {phi_k_sw: 0.1697184510769261, phi_a_st: 0.177235635839134, phi_a_sw: 0.2633411707539182, dphi_a_st: -0.5875398837288422, dphi_a_sw: 0.37689891263877096, DS: -0.29652225597355, bias: 0.7989905622736139}
      swing_ankle: {phi_il: -0.10854559704035319, phi_k_st: -0.040773387012028706, phi_a_sw: -0.2903857853459086, dphi_t_st: 0.010483431033980764, dphi_a_st: -0.1364809188792793, dphi_a_sw: -0.12434795189481433, DS: 0.15890666578062546, bias: -0.00671549983857108}

- generation: 578
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9548331052369804
    learning_rates: {upper_body: 1.0256207896153904, inter_leg: 0.8103782036235683, stance_knee: 1.0557917681263511, swing_knee: 0.5425944236610073, stance_ankle: 0.908502057775317, swing_ankle: 0.4338531556419811}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6908147246014487, phi_t_st: 0.34072231296736943, phi_il: -0.35999377427553714, phi_k_st: -0.34988490488610974, phi_k_sw: -0.4979880118498594, phi_a_st: 0.3718999310929059, dphi_b: 1.9493840382999046, dphi_il: -0.36744399133011485, dphi_k_sw: 0.6232888666159649, bias: 0.6811109983827568}
      inter_leg: {phi_t_st: -0.7215328397600907, phi_il: -1.570472406053905, phi_k_st: -0.24626031751473404, phi_k_sw: -0.4065052459228322, phi_a_st: 0.5374369565793915, phi_a_sw: 0.17865186803876368, dphi_b: 0.5372504505744793, dphi_il: -1.365847952946766, dphi_k_sw: 0.09548487761976654, dphi_a_st: -0.06136655673910783, DS: -0.08553506508267009, bias: 0.8280235258196439}
      stance_knee: {phi_k_st: -2.703653587045832, phi_a_st: 0.349746675005193, dphi_t_st: -0.3351684319769065, dphi_k_st: -2.0372886877655754, bias: 2.3686414010027232}
      swing_knee: {phi_b: -0.489774932408564, phi_il: 0.14164845705789134, phi_k_st: 0.046033516847278876, phi_k_sw: -0.2510589806963072, phi_a_st: -0.18125831995948172, phi_a_sw: -0.3029281512854212, dphi_b: 0.1932043654132033, dphi_t_st: -0.33996798783580684, dphi_il: -0.4531224268758346, dphi_k_sw: -0.38821526078355506, dphi_a_st: 0.11517811431854358, dphi_a_sw: -0.13752020720148797, bias: 0.13601671343634084}
      stance_ankle: {phi_k_sw: -0.8873593093711178, phi_a_st: -3.0386344311424933, phi_a_sw: 0.6508980976373548, dphi_a_st: -0.3317401086078646, dphi_a_sw: 1.001863741040571, DS: -0.9882138824116875, bias: -0.3704413986417564}
      swing_ankle: {phi_il: -0.07812203815603973, phi_k_st: 0.131388626592421, phi_a_sw: -0.4641711237847222, dphi_t_st: 0.26754351985333436, dphi_a_st: -0.11215016893868646, dphi_a_sw: -0.5646840500701157, DS: -0.4017453532896553, bias: 0.06433492832773069}
    init:
      upper_body: {phi_b: -1.302030895800074, phi_t_st: -0.24516022433733306, phi_il: 0.036355162660364, phi_k_st: 0.11344689820237935, phi_k_sw: 0.46534361988649864, phi_a_st: 0.025269061334215904, dphi_b: 0.7645519615183657, dphi_il: -0.16279142637323774, dphi_k_sw: 0.14960383392944154, bias: -0.23509901409538647}
      inter_leg: {phi_t_st: 0.11231890116198288, phi_il: -0.2492871155243669, phi_k_st: 0.0075416363324861384, phi_k_sw: 0.270382204819795, phi_a_st: 0.023778663820057038, phi_a_sw: -0.14113597133774278, dphi_b: -0.24769252186478358, dphi_il: 0.2998169625145426, dphi_k_sw: 0.20839619378461874, dphi_a_st: -0.2192212233380871, DS: -0.23198091458503145, bias: 0.21888043627041603}
      stance_knee: {phi_k_st: 0.47419646542472416, phi_a_st: 0.09162205274967103, dphi_t_st: 0.26012823897113585, dphi_k_st: 0.1389665731130726, bias: -0.1418531146508682}
      swing_knee: {phi_b: 0.14298746235139204, phi_il: -0.18151651972700067, phi_k_st: -0.164795129374302, phi_k_sw: -0.06812999777758573, phi_a_st: 0.14049310014888397, phi_a_sw: 0.21120006179949488, dphi_b: 0.29743826240653026, dphi_t_st: 0.3069160251681745, dphi_il: -0.017477004182926786, dphi_k_sw: -0.49682046503994215, dphi_a_st: -0.32854227538713193, dphi_a_sw: -0.1383757562994028, bias: 0.09991821945850356}
      stance_ankle: {phi_k_sw: 0.1697184510769261, phi_a_st: 0.177235635839134, phi_a_sw: 0.2633411707539182, dphi_a_st: -0.5875398837288422, dphi_a_sw: 0.37689891263877096, DS: -0.29652225597355, bias: 0.7989905622736139}
      swing_ankle: {phi_il: -0.10854559704035319, phi_k_st: -0.040773387012028706, phi_a_sw: -0.2903857853459086, dphi_t_st: 0.010483431033980764, dphi_a_st: -0.1364809188792793, dphi_a_sw: -0.12434795189481433, DS: 0.15890666578062546, bias: -0.00671549983857108}

- generation: 579
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9635538023269479
    learning_rates: {upper_body: 1.0377382918937936, inter_leg: 0.8190493140628, stance_knee: 1.0278525577817734, swing_knee: 0.4347574337111504, stance_ankle: 0.9662355878918811, swing_ankle: 0.42643826093665826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6872520707250074, phi_t_st: 0.33369290468604657, phi_il: -0.39687288723100805, phi_k_st: -0.3479776792391641, phi_k_sw: -0.48175573412023376, phi_a_st: 0.34940855972765106, dphi_b: 1.918449707747638, dphi_il: -0.3671791192300345, dphi_k_sw: 0.5697129328526764, bias: 0.6857865388663158}
      inter_leg: {phi_t_st: -0.7261889687550342, phi_il: -1.6002859696906715, phi_k_st: -0.24864350025638815, phi_k_sw: -0.39526374738557746, phi_a_st: 0.5223845163830756, phi_a_sw: 0.17929453689043395, dphi_b: 0.5161015234484351, dphi_il: -1.3802523325124278, dphi_k_sw: 0.0766506897771507, dphi_a_st: -0.017898073245951808, DS: -0.10405504171079133, bias: 0.8442332277023362}
      stance_knee: {phi_k_st: -2.6961426994882816, phi_a_st: 0.29249888862567613, dphi_t_st: -0.35390947481775287, dphi_k_st: -2.050470616762455, bias: 2.3660022819599797}
      swing_knee: {phi_b: -0.47904086407982277, phi_il: 0.11854734659856503, phi_k_st: 0.06706180555211128, phi_k_sw: -0.24872201202898914, phi_a_st: -0.19877433607295797, phi_a_sw: -0.32847663160759544, dphi_b: 0.17608049374530876, dphi_t_st: -0.364859915348149, dphi_il: -0.45451656453064027, dphi_k_sw: -0.4105565763452708, dphi_a_st: 0.12559234969095534, dphi_a_sw: -0.1223195539118069, bias: 0.12960573802966766}
      stance_ankle: {phi_k_sw: -0.9491169920076725, phi_a_st: -3.016283177509772, phi_a_sw: 0.6413222142878244, dphi_a_st: -0.3290012295383592, dphi_a_sw: 0.9619897132622106, DS: -0.9652231721202855, bias: -0.37749535273455176}
      swing_ankle: {phi_il: -0.07400839329269045, phi_k_st: 0.13026554154600883, phi_a_sw: -0.4697479612710745, dphi_t_st: 0.27423695399954034, dphi_a_st: -0.1350618210034616, dphi_a_sw: -0.5689193824237103, DS: -0.40302708060297154, bias: 0.0701560476329253}
    init:
      upper_body: {phi_b: -1.2508191111507416, phi_t_st: -0.21312007322591955, phi_il: 0.11149087228858073, phi_k_st: 0.09967652904395469, phi_k_sw: 0.46744860869185206, phi_a_st: 0.009316506561114973, dphi_b: 0.7945892273879075, dphi_il: -0.1648558837544994, dphi_k_sw: 0.12006470847316561, bias: -0.2580076792517233}
      inter_leg: {phi_t_st: 0.0979506634310842, phi_il: -0.21969219551563407, phi_k_st: -0.016917246500283853, phi_k_sw: 0.2776469705011187, phi_a_st: 0.02674845604560518, phi_a_sw: -0.14161772800222136, dphi_b: -0.23802470597448722, dphi_il: 0.34076397630219635, dphi_k_sw: 0.2100609762954073, dphi_a_st: -0.20503990453865245, DS: -0.24565131917261174, bias: 0.2295670531831051}
      stance_knee: {phi_k_st: 0.4629239048443351, phi_a_st: 0.05153312311704435, dphi_t_st: 0.2696526506152353, dphi_k_st: 0.15163409183785537, bias: -0.12402514915207252}
      swing_knee: {phi_b: 0.16003653962376796, phi_il: -0.15864859716113422, phi_k_st: -0.1344519276989938, phi_k_sw: -0.07176030603322452, phi_a_st: 0.13071702250293332, phi_a_sw: 0.2053525739523542, dphi_b: 0.29343762954486563, dphi_t_st: 0.3092124187272262, dphi_il: -0.025665885647838445, dphi_k_sw: -0.48728706702906327, dphi_a_st: -0.32180082885703054, dphi_a_sw: -0.15510430332581093, bias: 0.11305823627192246}
      stance_ankle: {phi_k_sw: 0.19215679033967606, phi_a_st: 0.1324014098385518, phi_a_sw: 0.2585274685942549, dphi_a_st: -0.5937897638538235, dphi_a_sw: 0.3670295052606508, DS: -0.3541278331818516, bias: 0.8137173926789237}
      swing_ankle: {phi_il: -0.10525561792841419, phi_k_st: -0.046125921944945365, phi_a_sw: -0.3036005241634847, dphi_t_st: 0.011319524264928427, dphi_a_st: -0.15567862873087476, dphi_a_sw: -0.12984310344513783, DS: 0.1496473670565361, bias: -0.04506983643013075}

- generation: 580
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9986605953635432
    learning_rates: {upper_body: 1.00867442465164, inter_leg: 0.8010327543035152, stance_knee: 1.0534438177447811, swing_knee: 0.5428678082562288, stance_ankle: 0.9705282352057113, swing_ankle: 0.4476214415426598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.692438412367644, phi_t_st: 0.33587888655181714, phi_il: -0.37005642013140966, phi_k_st: -0.34449497285265457, phi_k_sw: -0.4710350109073096, phi_a_st: 0.3645944373622994, dphi_b: 1.938598449303987, dphi_il: -0.3436404055950168, dphi_k_sw: 0.6324747284325639, bias: 0.6878821756052353}
      inter_leg: {phi_t_st: -0.711034123176335, phi_il: -1.5755952807280955, phi_k_st: -0.22730142099660483, phi_k_sw: -0.3928371919997565, phi_a_st: 0.5323631795667831, phi_a_sw: 0.17868107234445374, dphi_b: 0.5310776951757108, dphi_il: -1.3880825968131871, dphi_k_sw: 0.06531007505010603, DS: -0.09224694105139779, bias: 0.8314779812411829}
      stance_knee: {phi_k_st: -2.7069863481669327, phi_a_st: 0.34409801236663007, dphi_t_st: -0.33360779304779503, dphi_k_st: -2.042904822384612, dphi_a_st: -0.24445854181488114, bias: 2.389720409365476}
      swing_knee: {phi_b: -0.4771443001966523, phi_il: 0.12618421223718618, phi_k_st: 0.05992816789210411, phi_k_sw: -0.24449256777049283, phi_a_st: -0.1747588237491055, phi_a_sw: -0.31782377799611117, dphi_t_st: -0.36294056498131605, dphi_il: -0.4529577434026847, dphi_k_sw: -0.38398039217489277, dphi_a_st: 0.11588050449648932, dphi_a_sw: -0.1475623496585363, bias: 0.12395306877743692}
      stance_ankle: {phi_k_sw: -0.8913439556956593, phi_a_st: -3.023912466161034, phi_a_sw: 0.6505113468264907, dphi_a_st: -0.328630668640575, dphi_a_sw: 1.0036548216170051, DS: -0.9557315191460184, bias: -0.3730073329683867}
      swing_ankle: {phi_il: -0.07823884590779279, phi_k_st: 0.13955134525046134, phi_a_sw: -0.46833765885063156, dphi_t_st: 0.26500353812391586, dphi_a_st: -0.11506241761866103, dphi_a_sw: -0.5612400855178922, DS: -0.401479467817327, bias: 0.06293976714063709}
    init:
      upper_body: {phi_b: -1.2995329234221946, phi_t_st: -0.24972913153861928, phi_il: 0.11227161643581335, phi_k_st: 0.10728757815162676, phi_k_sw: 0.5017360269830153, phi_a_st: 0.037355898058653476, dphi_b: 0.761812397220752, dphi_il: -0.17567047101000377, dphi_k_sw: 0.15076751780657133, bias: -0.253605074067439}
      inter_leg: {phi_t_st: 0.11244632916723023, phi_il: -0.2486296861743714, phi_k_st: 0.005085916997041895, phi_k_sw: 0.27130684251236575, phi_a_st: 0.0139021464656995, phi_a_sw: -0.14401144665160706, dphi_b: -0.24005440151881924, dphi_il: 0.3214183934123111, dphi_k_sw: 0.29900074337446086, DS: -0.2366878352878728, bias: 0.23590954425821214}
      stance_knee: {phi_k_st: 0.47856667595522406, phi_a_st: 0.10705809404919114, dphi_t_st: 0.25497106379361373, dphi_k_st: 0.15024867255527913, dphi_a_st: 0.21280760937061063, bias: -0.12751855237886126}
      swing_knee: {phi_b: 0.16372175815989035, phi_il: -0.1620280474533497, phi_k_st: -0.1486908019586426, phi_k_sw: -0.06979463078370951, phi_a_st: 0.10709107953001529, phi_a_sw: 0.20746270543548126, dphi_t_st: 0.31680326720474467, dphi_il: -0.023358610283932962, dphi_k_sw: -0.49403373322030897, dphi_a_st: -0.3346416033614441, dphi_a_sw: -0.13679730258885522, bias: 0.10414098352593786}
      stance_ankle: {phi_k_sw: 0.17836535962325709, phi_a_st: 0.12649925049935937, phi_a_sw: 0.2625736028522387, dphi_a_st: -0.5918426979259691, dphi_a_sw: 0.37629716072824454, DS: -0.35187371116792565, bias: 0.7941354075535131}
      swing_ankle: {phi_il: -0.1116871710976391, phi_k_st: -0.04390192413147083, phi_a_sw: -0.29101416760778287, dphi_t_st: 0.006679532997233011, dphi_a_st: -0.13998078208435108, dphi_a_sw: -0.12914093682806835, DS: 0.1577916107038025, bias: -0.00854631207778822}

- generation: 581
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8726470962195827
    learning_rates: {upper_body: 1.028329194164071, inter_leg: 0.7643519415018634, stance_knee: 1.0640018213479259, swing_knee: 0.43400319435810164, stance_ankle: 0.9438503557706999, swing_ankle: 0.45547132130605256}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6849386143110878, phi_t_st: 0.3299671204269062, phi_il: -0.3942369117555431, phi_k_st: -0.3488763483050425, phi_k_sw: -0.49004043256097307, phi_a_st: 0.3841234833388092, dphi_b: 1.9294007888071039, dphi_il: -0.3671033934068338, dphi_k_sw: 0.5674811533274253, bias: 0.6862514690171103}
      inter_leg: {phi_t_st: -0.7221279703290473, phi_il: -1.600648146155609, phi_k_st: -0.24443471036809356, phi_k_sw: -0.4182010830507874, phi_a_st: 0.5286488576073411, phi_a_sw: 0.18027082442272863, dphi_b: 0.5190548123859664, dphi_il: -1.3790791262843816, dphi_k_sw: 0.07281353401821902, dphi_a_st: -0.014790415569134626, DS: -0.09775135162788483, bias: 0.8533492432352499}
      stance_knee: {phi_k_st: -2.695743927189363, phi_a_st: 0.2900568776613867, dphi_t_st: -0.3516658654665506, dphi_k_st: -2.0459420706601468, bias: 2.3646143865203006}
      swing_knee: {phi_b: -0.48550984686279797, phi_il: 0.11663134827306629, phi_k_st: 0.06932846185553096, phi_k_sw: -0.24786404352058403, phi_a_st: -0.2002821779930925, phi_a_sw: -0.32929752518055305, dphi_b: 0.17347305136392582, dphi_t_st: -0.36022056957429666, dphi_il: -0.4516781828213024, dphi_k_sw: -0.4141524379061861, dphi_a_st: 0.11691842516818833, dphi_a_sw: -0.12258644119516512, bias: 0.13160488325963088}
      stance_ankle: {phi_k_sw: -0.945811964177972, phi_a_st: -3.0066619634865086, phi_a_sw: 0.6571836572667255, dphi_a_st: -0.32563608851256653, dphi_a_sw: 0.945370874176899, DS: -0.9443438163032555, bias: -0.3749590534243829}
      swing_ankle: {phi_il: -0.07529680130563096, phi_k_st: 0.13130958046178723, phi_a_sw: -0.4667994407625649, dphi_t_st: 0.2760293685720579, dphi_a_st: -0.13469316954311983, dphi_a_sw: -0.57038305508599, DS: -0.3957270503591189, bias: 0.06911368796425069}
    init:
      upper_body: {phi_b: -1.3080913787490913, phi_t_st: -0.21326884906906682, phi_il: 0.1037656931412758, phi_k_st: 0.09272040298717715, phi_k_sw: 0.45454612968529934, phi_a_st: 0.012665172849825447, dphi_b: 0.7924178409110281, dphi_il: -0.16776748310871048, dphi_k_sw: 0.11781117597733713, bias: -0.257110728685711}
      inter_leg: {phi_t_st: 0.09837435962418481, phi_il: -0.22217648602077938, phi_k_st: -0.01957930630840666, phi_k_sw: 0.27138445354414586, phi_a_st: 0.02409142075846743, phi_a_sw: -0.14248621788597812, dphi_b: -0.24153930686102, dphi_il: 0.3465814571390559, dphi_k_sw: 0.21251172245614425, dphi_a_st: -0.1978761292826863, DS: -0.23473922129055327, bias: 0.22886915472316663}
      stance_knee: {phi_k_st: 0.46448308875364386, phi_a_st: 0.05220458720793115, dphi_t_st: 0.2791535555641802, dphi_k_st: 0.1235390312853067, bias: -0.12596121870289867}
      swing_knee: {phi_b: 0.14749207426254204, phi_il: -0.1569920308735772, phi_k_st: -0.13631289680914122, phi_k_sw: -0.07286921948606621, phi_a_st: 0.1266182218887005, phi_a_sw: 0.20620565416997189, dphi_b: 0.29371976702441516, dphi_t_st: 0.30574245369203745, dphi_il: -0.02686272751964669, dphi_k_sw: -0.48630549466646816, dphi_a_st: -0.32043093375936466, dphi_a_sw: -0.1574491919922148, bias: 0.1001143803063808}
      stance_ankle: {phi_k_sw: 0.19974892589415708, phi_a_st: 0.12788345083850156, phi_a_sw: 0.25645694018930043, dphi_a_st: -0.5982383925522766, dphi_a_sw: 0.36588886543049537, DS: -0.36948498415480946, bias: 0.8244482345417254}
      swing_ankle: {phi_il: -0.10499202126233265, phi_k_st: -0.04611410206060535, phi_a_sw: -0.29733659011298896, dphi_t_st: 0.012403745152466769, dphi_a_st: -0.15774100629828677, dphi_a_sw: -0.1298312522275698, DS: 0.14844740945515755, bias: -0.04469706738771851}

- generation: 582
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8941865717223272
    learning_rates: {upper_body: 1.0447703355874391, inter_leg: 0.7916137039635368, stance_knee: 1.0515783426026308, swing_knee: 0.5208083369781741, stance_ankle: 0.9543130984916501, swing_ankle: 0.4307209358107177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7108683688986188, phi_t_st: 0.30096094891586656, phi_il: -0.37270272301638424, phi_k_st: -0.3096607601510502, phi_k_sw: -0.5106608640304121, phi_a_st: 0.3803003718492203, dphi_b: 1.9239118343499213, dphi_il: -0.34849726246678764, dphi_k_sw: 0.5687635924290876, bias: 0.7281668593864676}
      inter_leg: {phi_t_st: -0.7166343500755815, phi_il: -1.5954656550554402, phi_k_st: -0.24132192815548437, phi_k_sw: -0.39011468523867293, phi_a_st: 0.518815066904412, phi_a_sw: 0.1810301507767987, dphi_b: 0.5287868305332118, dphi_il: -1.3787421131282331, dphi_k_sw: 0.06315607424134471, DS: -0.10458834015394537, bias: 0.8249700536704774}
      stance_knee: {phi_k_st: -2.7000745893185076, phi_a_st: 0.2783221682499806, dphi_t_st: -0.35040672970869297, dphi_k_st: -2.0451504394105626, bias: 2.389108061045556}
      swing_knee: {phi_b: -0.4813697968601621, phi_il: 0.12743822132041815, phi_k_st: 0.05601849064066032, phi_k_sw: -0.2445758034120031, phi_a_st: -0.17334638778670355, phi_a_sw: -0.3333039655466751, dphi_b: 0.19250091118097917, dphi_t_st: -0.3562975627509741, dphi_il: -0.453058284709288, dphi_k_sw: -0.4108153063966704, dphi_a_st: 0.11888642313818937, dphi_a_sw: -0.1334075301913848, bias: 0.12475724697804252}
      stance_ankle: {phi_k_sw: -0.9359797965897156, phi_a_st: -3.031385351795941, phi_a_sw: 0.6485171552041591, dphi_a_st: -0.32054763957636284, dphi_a_sw: 0.9270353391361027, DS: -0.9475289020313235, bias: -0.3391056067226404}
      swing_ankle: {phi_il: -0.07560008389001384, phi_k_st: 0.16575020754673422, phi_a_sw: -0.4716687306195794, dphi_t_st: 0.2679710548553238, dphi_a_st: -0.1268857354072819, dphi_a_sw: -0.5511342620991542, DS: -0.401295855027128, bias: 0.06249844958543704}
    init:
      upper_body: {phi_b: -1.2875955839042916, phi_t_st: -0.23822737450657153, phi_il: 0.11496134873924177, phi_k_st: 0.11976921121701663, phi_k_sw: 0.520268442927581, phi_a_st: 0.022673957955978104, dphi_b: 0.7916494305488799, dphi_il: -0.1671168513110502, dphi_k_sw: 0.13654677177255228, bias: -0.29541460650115753}
      inter_leg: {phi_t_st: 0.10412490166256827, phi_il: -0.20483712000176274, phi_k_st: -0.01398864737352481, phi_k_sw: 0.2802509219066607, phi_a_st: 0.03021996530137424, phi_a_sw: -0.14756979047255367, dphi_b: -0.23589654546372904, dphi_il: 0.3325382229702661, dphi_k_sw: 0.2777395072509592, DS: -0.24227052827185974, bias: 0.2276542394480855}
      stance_knee: {phi_k_st: 0.45422980901565985, phi_a_st: 0.07114971643089223, dphi_t_st: 0.2521121622474145, dphi_k_st: 0.1500827513455561, bias: -0.15448360267684474}
      swing_knee: {phi_b: 0.14627925722308147, phi_il: -0.16066861364329924, phi_k_st: -0.14996370904163947, phi_k_sw: -0.06821056424466736, phi_a_st: 0.10925213121959407, phi_a_sw: 0.20678341650831394, dphi_b: 0.29278378910578595, dphi_t_st: 0.31305982329506893, dphi_il: -0.0002566830708279716, dphi_k_sw: -0.4880042978504642, dphi_a_st: -0.31698983972188244, dphi_a_sw: -0.15566330805746656, bias: 0.11055255912294415}
      stance_ankle: {phi_k_sw: 0.1794837024517266, phi_a_st: 0.16805660127331645, phi_a_sw: 0.2749386677628925, dphi_a_st: -0.5872522874349981, dphi_a_sw: 0.3741872830717708, DS: -0.3706879287982311, bias: 0.7999543020271597}
      swing_ankle: {phi_il: -0.10377826446444482, phi_k_st: -0.06337678563120264, phi_a_sw: -0.30507057197671467, dphi_t_st: 0.019084467086700762, dphi_a_st: -0.1416782656229701, dphi_a_sw: -0.09628032701963474, DS: 0.1516437271827483, bias: -0.04718539875367686}

- generation: 583
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.972514708668206
    learning_rates: {upper_body: 1.0461579255360856, inter_leg: 0.8301393061427081, stance_knee: 1.0157190999259067, swing_knee: 0.44203929269033226, stance_ankle: 0.9609155985024211, swing_ankle: 0.4164962761029587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6674317359439237, phi_t_st: 0.34495016520895205, phi_il: -0.3949943361667812, phi_k_st: -0.34877123270422516, phi_k_sw: -0.47938468695225506, phi_a_st: 0.354537289609123, dphi_b: 1.9105795393355167, dphi_il: -0.3710336251176809, dphi_k_sw: 0.5676144493016556, bias: 0.6954491091826991}
      inter_leg: {phi_t_st: -0.7225813749167151, phi_il: -1.6020617398602477, phi_k_st: -0.25112830169875616, phi_k_sw: -0.39093797467304225, phi_a_st: 0.5229252902018584, phi_a_sw: 0.17286062259146984, dphi_b: 0.5266270419906582, dphi_il: -1.379338890571349, dphi_k_sw: 0.08475712560160395, dphi_a_st: -0.008662345899971384, DS: -0.09922496886385364, bias: 0.8455713091250053}
      stance_knee: {phi_k_st: -2.706237955656063, phi_a_st: 0.30367515114594695, dphi_t_st: -0.3640051209587258, dphi_k_st: -2.04316626890645, bias: 2.366940133979734}
      swing_knee: {phi_b: -0.48047315963815584, phi_il: 0.1129048430220385, phi_k_st: 0.06947570972590177, phi_k_sw: -0.2508322424749939, phi_a_st: -0.19868151780160173, phi_a_sw: -0.3339452564329768, dphi_b: 0.1677093025988043, dphi_t_st: -0.3648749067500357, dphi_il: -0.4554914323783843, dphi_k_sw: -0.4137968529934944, dphi_a_st: 0.12471928122306838, dphi_a_sw: -0.12534570796492958, bias: 0.1345472035097458}
      stance_ankle: {phi_k_sw: -0.9521155244544515, phi_a_st: -3.0258588001022373, phi_a_sw: 0.6498060967413083, dphi_a_st: -0.34134823017452715, dphi_a_sw: 0.962158491032246, DS: -0.9603327635612537, bias: -0.38402344557403795}
      swing_ankle: {phi_il: -0.07368218453422802, phi_k_st: 0.12863661710372487, phi_a_sw: -0.46960678838172165, dphi_t_st: 0.2770764707296832, dphi_a_st: -0.13585113897065054, dphi_a_sw: -0.5718300325325056, DS: -0.4065547713096737, bias: 0.06769025720243353}
    init:
      upper_body: {phi_b: -1.2406122969812967, phi_t_st: -0.21299239850951981, phi_il: 0.12613263142655323, phi_k_st: 0.11235523855813563, phi_k_sw: 0.47643093715720125, phi_a_st: 0.00851279203790392, dphi_b: 0.7862238437413859, dphi_il: -0.17790144928145193, dphi_k_sw: 0.12920281225638222, bias: -0.25455134775321264}
      inter_leg: {phi_t_st: 0.089977702517333, phi_il: -0.21087009866835432, phi_k_st: -0.0320177764300362, phi_k_sw: 0.2836430365029693, phi_a_st: 0.015076151086729626, phi_a_sw: -0.13141020132712444, dphi_b: -0.24423720829874546, dphi_il: 0.33975560605401356, dphi_k_sw: 0.22036969696125971, dphi_a_st: -0.18427468505039343, DS: -0.24200679678768602, bias: 0.22871761506630583}
      stance_knee: {phi_k_st: 0.4791221388618911, phi_a_st: 0.04409884012789287, dphi_t_st: 0.26432554576238654, dphi_k_st: 0.13831892918472294, bias: -0.1246965486589662}
      swing_knee: {phi_b: 0.1667593689845291, phi_il: -0.15463988237882964, phi_k_st: -0.13445972936350867, phi_k_sw: -0.06724507966824135, phi_a_st: 0.12895618540390544, phi_a_sw: 0.20172217624595484, dphi_b: 0.2955596245169717, dphi_t_st: 0.31602168523941, dphi_il: -0.031183857957449296, dphi_k_sw: -0.4863066251599214, dphi_a_st: -0.32233697212431217, dphi_a_sw: -0.15426935044962645, bias: 0.1107363838656525}
      stance_ankle: {phi_k_sw: 0.17868191873359485, phi_a_st: 0.13247376663017316, phi_a_sw: 0.25882018626484676, dphi_a_st: -0.5967577346063433, dphi_a_sw: 0.3696421075942915, DS: -0.3521765455501674, bias: 0.8041431424293723}
      swing_ankle: {phi_il: -0.10640504656599882, phi_k_st: -0.04607003883218757, phi_a_sw: -0.3035964337251739, dphi_t_st: 0.006650031935532833, dphi_a_st: -0.16151259064299173, dphi_a_sw: -0.1332300038316696, DS: 0.14717904102843848, bias: -0.04152436123488997}

- generation: 584
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.075244968288121
    learning_rates: {upper_body: 1.0386121750773953, inter_leg: 0.7488815356751538, stance_knee: 1.0322794367903814, swing_knee: 0.42926904027037843, stance_ankle: 0.9459834986116757, swing_ankle: 0.4429066371192556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6932309832580723, phi_t_st: 0.33258288384779405, phi_il: -0.39700684616042026, phi_k_st: -0.3454742161919225, phi_k_sw: -0.4830071551255416, phi_a_st: 0.3642366413588563, dphi_b: 1.9487894405892927, dphi_il: -0.3784917253090815, dphi_k_sw: 0.5803674485474176, bias: 0.7024049424139478}
      inter_leg: {phi_t_st: -0.7210835453513116, phi_il: -1.5942214231646088, phi_k_st: -0.2494421968655619, phi_k_sw: -0.3880466526006537, phi_a_st: 0.5332345826145934, phi_a_sw: 0.16255172617584981, dphi_b: 0.5415465451464772, dphi_il: -1.3852164036479104, dphi_k_sw: 0.067108878605604, DS: -0.12894089179502705, bias: 0.8548799163681408}
      stance_knee: {phi_k_st: -2.7077228882035316, phi_a_st: 0.28996756310821653, dphi_t_st: -0.35480626921375236, dphi_k_st: -2.0516448107751666, bias: 2.3776759289440474}
      swing_knee: {phi_b: -0.47764284785776756, phi_il: 0.14388816499100524, phi_k_st: 0.07027130014724618, phi_k_sw: -0.24963885588004725, phi_a_st: -0.19460385058789448, phi_a_sw: -0.3330536772786487, dphi_b: 0.19880637171241292, dphi_t_st: -0.3684289537981745, dphi_il: -0.45204728812915684, dphi_k_sw: -0.41281300046275254, dphi_a_st: 0.11708183477263356, dphi_a_sw: -0.16281396845389215, bias: 0.13185554574373043}
      stance_ankle: {phi_k_sw: -0.959418394590771, phi_a_st: -3.026203876631629, phi_a_sw: 0.6545041362229747, dphi_a_st: -0.3452716655789885, dphi_a_sw: 0.9509620415366354, DS: -0.9733237934889921, bias: -0.32299545063050294}
      swing_ankle: {phi_il: -0.09079549556343244, phi_k_st: 0.12916463393366065, phi_a_sw: -0.46107535221678797, dphi_t_st: 0.2712414984684826, dphi_a_st: -0.13345114919447804, dphi_a_sw: -0.5754467359889933, DS: -0.39720140724751646, bias: 0.06937216630495746}
    init:
      upper_body: {phi_b: -1.3222277368001283, phi_t_st: -0.1944264844772465, phi_il: 0.09489277576775287, phi_k_st: 0.1089446589705457, phi_k_sw: 0.4534851016525381, phi_a_st: 0.02622758620959694, dphi_b: 0.7571946265309831, dphi_il: -0.1605694693343616, dphi_k_sw: 0.1143081139979048, bias: -0.25912072146126663}
      inter_leg: {phi_t_st: 0.11785947270290596, phi_il: -0.2024384724624229, phi_k_st: -0.013928513829289235, phi_k_sw: 0.2669386034981519, phi_a_st: 0.008848731441896393, phi_a_sw: -0.14679859440535253, dphi_b: -0.23971938823120556, dphi_il: 0.3453799918818429, dphi_k_sw: 0.2925263067116795, DS: -0.2100334804244755, bias: 0.23465286899256474}
      stance_knee: {phi_k_st: 0.4385248408577256, phi_a_st: 0.08034342009506999, dphi_t_st: 0.26735222060899977, dphi_k_st: 0.1441397860236671, bias: -0.12592434721525333}
      swing_knee: {phi_b: 0.14040375637415872, phi_il: -0.15806741701704904, phi_k_st: -0.13899864313170887, phi_k_sw: -0.06983864596547115, phi_a_st: 0.13733463603566506, phi_a_sw: 0.20376755817850725, dphi_b: 0.2972126581962557, dphi_t_st: 0.3037935739839473, dphi_il: -0.025135533851675305, dphi_k_sw: -0.49043521157402054, dphi_a_st: -0.3020669339851105, dphi_a_sw: -0.1566315752054041, bias: 0.1018200560166728}
      stance_ankle: {phi_k_sw: 0.14329164550089085, phi_a_st: 0.12747696085215107, phi_a_sw: 0.2733974494519109, dphi_a_st: -0.6134816458566367, dphi_a_sw: 0.35847023838084907, DS: -0.3589586552020187, bias: 0.7905811920218317}
      swing_ankle: {phi_il: -0.09825332124704783, phi_k_st: -0.043826934751315744, phi_a_sw: -0.29960424770128496, dphi_t_st: 0.03364658045976699, dphi_a_st: -0.15204661464124566, dphi_a_sw: -0.12065565044979097, DS: 0.14243306025697744, bias: -0.04565845744470792}

- generation: 585
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.036180114306618
    learning_rates: {upper_body: 1.0408831008816224, inter_leg: 0.8348062946677858, stance_knee: 1.0147818315640733, swing_knee: 0.44838300224792965, stance_ankle: 0.9760507373367934, swing_ankle: 0.41513825867359677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.664321975841399, phi_t_st: 0.34870790323782036, phi_il: -0.38765217003166097, phi_k_st: -0.35645071814470125, phi_k_sw: -0.4825693480432653, phi_a_st: 0.3507836472117465, dphi_b: 1.9129164632934677, dphi_il: -0.37506230950637615, dphi_k_sw: 0.5701520448822507, bias: 0.693816796455595}
      inter_leg: {phi_t_st: -0.7265332799586172, phi_il: -1.5875649337892388, phi_k_st: -0.2510933852068526, phi_k_sw: -0.39031431963296637, phi_a_st: 0.5228586786362874, phi_a_sw: 0.18014964343165674, dphi_b: 0.5178118940100522, dphi_il: -1.3772548273119103, dphi_k_sw: 0.0827941291391678, dphi_a_st: -0.01058727132960654, DS: -0.09797466530313435, bias: 0.8480069020471651}
      stance_knee: {phi_k_st: -2.695668256004819, phi_a_st: 0.308562030279245, dphi_t_st: -0.3627194904618992, dphi_k_st: -2.0496520006198864, bias: 2.3569296544225162}
      swing_knee: {phi_b: -0.48093003541309864, phi_il: 0.11778571075406308, phi_k_st: 0.06966562499797484, phi_k_sw: -0.24876664791421288, phi_a_st: -0.19931558151405618, phi_a_sw: -0.3409818281571709, dphi_b: 0.16798825984414772, dphi_t_st: -0.36287952313863314, dphi_il: -0.45454969913139903, dphi_k_sw: -0.41382123396145765, dphi_a_st: 0.13203414347693873, dphi_a_sw: -0.1310418879015731, bias: 0.12717355369829045}
      stance_ankle: {phi_k_sw: -0.9240092067053692, phi_a_st: -3.0268853366569264, phi_a_sw: 0.6510623785121294, dphi_a_st: -0.3383240471984199, dphi_a_sw: 0.9625964968591539, DS: -0.9781579454597412, bias: -0.3897777149061577}
      swing_ankle: {phi_il: -0.06832781010019812, phi_k_st: 0.13272930511208214, phi_a_sw: -0.4603536044439803, dphi_t_st: 0.2752523327121201, dphi_a_st: -0.13621966205524444, dphi_a_sw: -0.5564929797107075, DS: -0.4110740450368062, bias: 0.0632023240125218}
    init:
      upper_body: {phi_b: -1.2419423162986765, phi_t_st: -0.21600980244369905, phi_il: 0.05836423544211274, phi_k_st: 0.11133289914227835, phi_k_sw: 0.4788969912719814, phi_a_st: -0.004851678577090818, dphi_b: 0.788060666356258, dphi_il: -0.18911767244280514, dphi_k_sw: 0.12824456456198516, bias: -0.24956044193409568}
      inter_leg: {phi_t_st: 0.08609591797122468, phi_il: -0.207848576468105, phi_k_st: -0.02214673007008276, phi_k_sw: 0.2753961663298092, phi_a_st: 0.013642910733540969, phi_a_sw: -0.13498246276401035, dphi_b: -0.22115849016785447, dphi_il: 0.34441967494731573, dphi_k_sw: 0.21473755317085774, dphi_a_st: -0.17699529374677836, DS: -0.24544260109684454, bias: 0.2347941046408193}
      stance_knee: {phi_k_st: 0.46449462380302603, phi_a_st: 0.040913011532004905, dphi_t_st: 0.26339448227919626, dphi_k_st: 0.14563469382339433, bias: -0.12085980235315748}
      swing_knee: {phi_b: 0.16040256255327198, phi_il: -0.15438415444679712, phi_k_st: -0.13490624524788936, phi_k_sw: -0.07265433321937825, phi_a_st: 0.13051707372232466, phi_a_sw: 0.2027187151492732, dphi_b: 0.2986169778109092, dphi_t_st: 0.3125308909022791, dphi_il: -0.028292031247281083, dphi_k_sw: -0.48619552393931376, dphi_a_st: -0.32198445842928836, dphi_a_sw: -0.15927257052000235, bias: 0.11219549675173171}
      stance_ankle: {phi_k_sw: 0.17511836525915633, phi_a_st: 0.13654820864850778, phi_a_sw: 0.24866174004686428, dphi_a_st: -0.5972035672625764, dphi_a_sw: 0.36916210857895004, DS: -0.3782113171262543, bias: 0.8089237990960181}
      swing_ankle: {phi_il: -0.10173303896596736, phi_k_st: -0.05038193550329761, phi_a_sw: -0.2965205692919499, dphi_t_st: 0.004017270952152735, dphi_a_st: -0.15755627444485, dphi_a_sw: -0.0988796952593242, DS: 0.15048211244621781, bias: -0.04209826427729044}

- generation: 586
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9205027458435989
    learning_rates: {upper_body: 1.0314194506336134, inter_leg: 0.8164096976043878, stance_knee: 1.0394115196523537, swing_knee: 0.5179479464857724, stance_ankle: 0.9700420390992612, swing_ankle: 0.4430686254271247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6799847726687167, phi_t_st: 0.3263872677571474, phi_il: -0.4085770146248518, phi_k_st: -0.35277833743203174, phi_k_sw: -0.4754380022511247, phi_a_st: 0.37439853629840253, dphi_b: 1.9373026120082413, dphi_il: -0.35219268135519066, dphi_k_sw: 0.5821471286816934, bias: 0.7128216012568227}
      inter_leg: {phi_t_st: -0.7124546136932866, phi_il: -1.5952883522184385, phi_k_st: -0.2521775193899322, phi_k_sw: -0.39280499435386296, phi_a_st: 0.5232788433154737, phi_a_sw: 0.17551285935000052, dphi_b: 0.5352846647963198, dphi_il: -1.3690901819208376, dphi_k_sw: 0.05303198469669508, DS: -0.0950875012330467, bias: 0.8427877984358125}
      stance_knee: {phi_k_st: -2.711309652937652, phi_a_st: 0.293331833577388, dphi_t_st: -0.33591297289520583, dphi_k_st: -2.035321922911806, bias: 2.390329034894875}
      swing_knee: {phi_b: -0.49639794935869425, phi_il: 0.1310216879966257, phi_k_st: 0.05878940335042287, phi_k_sw: -0.24363778439801212, phi_a_st: -0.19048697243691037, phi_a_sw: -0.3352471971829873, dphi_b: 0.1998539798428151, dphi_t_st: -0.35873193606768033, dphi_il: -0.45423766750434225, dphi_k_sw: -0.40762633464052006, dphi_a_st: 0.11342154709712439, dphi_a_sw: -0.1271119329831043, bias: 0.135052754258214}
      stance_ankle: {phi_k_sw: -0.93932945729518, phi_a_st: -3.020574046277879, phi_a_sw: 0.6436131515214385, dphi_a_st: -0.3511871566916827, dphi_a_sw: 0.9998665959283972, DS: -0.9254702607912235, bias: -0.3821041907683847}
      swing_ankle: {phi_il: -0.07650874775837084, phi_k_st: 0.1663126205358181, phi_a_sw: -0.47190044933858666, dphi_t_st: 0.27459634581270553, dphi_a_st: -0.12773832773701235, dphi_a_sw: -0.578284979203904, DS: -0.39815338846656034, bias: 0.0673983922090268}
    init:
      upper_body: {phi_b: -1.2885487152242883, phi_t_st: -0.20585930765441307, phi_il: 0.10497343835984277, phi_k_st: 0.08415194799726516, phi_k_sw: 0.46109473402779383, phi_a_st: -0.010001128068084657, dphi_b: 0.7999754616049543, dphi_il: -0.1740092049548023, dphi_k_sw: 0.11313483994113112, bias: -0.23732010229690023}
      inter_leg: {phi_t_st: 0.12144469310040569, phi_il: -0.23180063376379006, phi_k_st: -0.02015801329205539, phi_k_sw: 0.27044019220609633, phi_a_st: 0.016456672660947982, phi_a_sw: -0.13533706579896743, dphi_b: -0.22467021639003568, dphi_il: 0.3339258022197321, dphi_k_sw: 0.28309110207788357, DS: -0.25372599509560106, bias: 0.2431106780132249}
      stance_knee: {phi_k_st: 0.4436225376374739, phi_a_st: 0.08763199272608388, dphi_t_st: 0.27492896591386, dphi_k_st: 0.15590928693279235, bias: -0.13206603694676575}
      swing_knee: {phi_b: 0.145472862149303, phi_il: -0.15492179110447857, phi_k_st: -0.14017666297258755, phi_k_sw: -0.0672359387679688, phi_a_st: 0.1392511746070931, phi_a_sw: 0.1987667870898786, dphi_b: 0.2950191019502114, dphi_t_st: 0.3177600511116743, dphi_il: -0.002533042601584663, dphi_k_sw: -0.48272977710037496, dphi_a_st: -0.3398674248113489, dphi_a_sw: -0.1477403225668384, bias: 0.10869770404145233}
      stance_ankle: {phi_k_sw: 0.17218933389222463, phi_a_st: 0.12474056474313823, phi_a_sw: 0.25432342622921944, dphi_a_st: -0.5913991470995297, dphi_a_sw: 0.4077895732285794, DS: -0.34266813001712143, bias: 0.8070080644561567}
      swing_ankle: {phi_il: -0.10434852528677688, phi_k_st: -0.0663190100387218, phi_a_sw: -0.30262679739501225, dphi_t_st: 0.04518349176014038, dphi_a_st: -0.14918259305990791, dphi_a_sw: -0.11969167247175004, DS: 0.14487719879011063, bias: -0.05085354745937369}

- generation: 587
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8939309947186742
    learning_rates: {upper_body: 1.0439596342536472, inter_leg: 0.8206781149706747, stance_knee: 1.0415433958927993, swing_knee: 0.4596000795563092, stance_ankle: 0.9783308674888759, swing_ankle: 0.4145536721759602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6912653745209545, phi_t_st: 0.34537262201707786, phi_il: -0.40575083004456913, phi_k_st: -0.3356283637982082, phi_k_sw: -0.4778709779140882, phi_a_st: 0.38956703490853756, dphi_b: 1.9465327379796575, dphi_il: -0.33780511412188097, dphi_k_sw: 0.5847210373156482, bias: 0.7184777388132602}
      inter_leg: {phi_t_st: -0.7253872312940459, phi_il: -1.5927917467186516, phi_k_st: -0.24625886804250657, phi_k_sw: -0.3981581206862255, phi_a_st: 0.5024634039638882, phi_a_sw: 0.16241019362745726, dphi_b: 0.5091708888579267, dphi_il: -1.3957200927565856, dphi_k_sw: 0.056415495657657265, dphi_a_st: -0.016359742685569133, DS: -0.11785259979984625, bias: 0.8355188358189186}
      stance_knee: {phi_k_st: -2.7096642449594053, phi_a_st: 0.2815973131996791, dphi_t_st: -0.3479492268754509, dphi_k_st: -2.0548149524167734, bias: 2.383050148008845}
      swing_knee: {phi_b: -0.4956402454748433, phi_il: 0.12994690446684803, phi_k_st: 0.0550140881161678, phi_k_sw: -0.26366238981298695, phi_a_st: -0.16345928373338345, phi_a_sw: -0.33618738828895006, dphi_b: 0.1827825664546788, dphi_t_st: -0.37000323861861684, dphi_il: -0.4580742735595076, dphi_k_sw: -0.39817713360831253, dphi_a_st: 0.1156011638591361, dphi_a_sw: -0.12584171374160144, bias: 0.1256538104786019}
      stance_ankle: {phi_k_sw: -0.9390844316959761, phi_a_st: -3.016453932732672, phi_a_sw: 0.6602960562313535, dphi_a_st: -0.33004873068005325, dphi_a_sw: 0.9606294184492671, DS: -0.9654428886145929, bias: -0.3246760996880549}
      swing_ankle: {phi_il: -0.0639035915228911, phi_k_st: 0.1297921586730123, phi_a_sw: -0.46859934875538395, dphi_t_st: 0.2823996296795481, dphi_a_st: -0.13001997939884177, dphi_a_sw: -0.575913401265003, DS: -0.4003801142786332, bias: 0.06825556458484296}
    init:
      upper_body: {phi_b: -1.323021552481791, phi_t_st: -0.2297507092386554, phi_il: 0.11351359282023617, phi_k_st: 0.10211466553030596, phi_k_sw: 0.4495477027052592, phi_a_st: 0.039992538290282514, dphi_b: 0.7951990127357101, dphi_il: -0.1694252354870535, dphi_k_sw: 0.1196348882488242, bias: -0.2751736951928125}
      inter_leg: {phi_t_st: 0.11827036230818336, phi_il: -0.22066947756905064, phi_k_st: -0.02002971129161357, phi_k_sw: 0.29638637941674506, phi_a_st: 0.01907759163692389, phi_a_sw: -0.1504209130717554, dphi_b: -0.23101856293333153, dphi_il: 0.36255026920074684, dphi_k_sw: 0.29081151359479424, dphi_a_st: -0.2110884905402007, DS: -0.250036374403625, bias: 0.23912067735368403}
      stance_knee: {phi_k_st: 0.414395362330141, phi_a_st: 0.07895338318687833, dphi_t_st: 0.2624625266262505, dphi_k_st: 0.15904287876672768, bias: -0.13495268004037986}
      swing_knee: {phi_b: 0.15590608693272345, phi_il: -0.1627401100041077, phi_k_st: -0.1386469796168857, phi_k_sw: -0.08038621290639118, phi_a_st: 0.1082930625058785, phi_a_sw: 0.20328668966837046, dphi_b: 0.29389911203782365, dphi_t_st: 0.3125185529892827, dphi_il: -0.005435963065796552, dphi_k_sw: -0.4872271658321088, dphi_a_st: -0.3351745657814526, dphi_a_sw: -0.14631592101493635, bias: 0.10346439924374466}
      stance_ankle: {phi_k_sw: 0.16716704939763125, phi_a_st: 0.12445284583349003, phi_a_sw: 0.27881402029327096, dphi_a_st: -0.6177088165188008, dphi_a_sw: 0.35260128549760217, DS: -0.3528194432363963, bias: 0.7875529572103805}
      swing_ankle: {phi_il: -0.10853624813145875, phi_k_st: -0.043201374910498636, phi_a_sw: -0.3017615512696927, dphi_t_st: 0.034709546019133966, dphi_a_st: -0.14538985026743162, dphi_a_sw: -0.12469813754331366, DS: 0.14483293155834812, bias: -0.04590584910522946}

- generation: 588
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9160029382202436
    learning_rates: {upper_body: 1.0013436688956343, inter_leg: 0.7917390279727848, stance_knee: 1.0359470207127182, swing_knee: 0.4510539726849143, stance_ankle: 0.9801990065078089, swing_ankle: 0.41740710953492205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6748286960554886, phi_t_st: 0.34491849366814126, phi_il: -0.382397554640734, phi_k_st: -0.34365851684673626, phi_k_sw: -0.4697477526920749, phi_a_st: 0.40062568650124364, dphi_b: 1.915933611801688, dphi_il: -0.3474231434610025, dphi_k_sw: 0.5817792851026738, bias: 0.6934076071524715}
      inter_leg: {phi_t_st: -0.7079553075384701, phi_il: -1.6029062174776807, phi_k_st: -0.2620417642073168, phi_k_sw: -0.38581076456110086, phi_a_st: 0.5189031920386968, phi_a_sw: 0.17833411053500586, dphi_b: 0.511430233060313, dphi_il: -1.3867486731418357, dphi_k_sw: 0.0616211183721209, dphi_a_st: -0.010603463644836386, DS: -0.11000558166894289, bias: 0.8400943211734704}
      stance_knee: {phi_k_st: -2.7162399147567484, phi_a_st: 0.28798371322269567, dphi_t_st: -0.34440349029758666, dphi_k_st: -2.056552667344273, bias: 2.4124749366207947}
      swing_knee: {phi_b: -0.4943888313813026, phi_il: 0.1326307475863528, phi_k_st: 0.06423789293288582, phi_k_sw: -0.2568891406788, phi_a_st: -0.17518721956773986, phi_a_sw: -0.2921038784738409, dphi_b: 0.1842082194032631, dphi_t_st: -0.3549347667213001, dphi_il: -0.4554088800398909, dphi_k_sw: -0.3975433991543307, dphi_a_st: 0.11370307919223548, dphi_a_sw: -0.1506424791233816, bias: 0.13789294986458836}
      stance_ankle: {phi_k_sw: -0.9373774766271242, phi_a_st: -3.025863747424814, phi_a_sw: 0.635612301579995, dphi_a_st: -0.3353706458382258, dphi_a_sw: 0.9910307197690033, DS: -0.9640729327122035, bias: -0.3503171600484088}
      swing_ankle: {phi_il: -0.07161387131445132, phi_k_st: 0.13132136422574806, phi_a_sw: -0.46770878420064144, dphi_t_st: 0.2781571054757124, dphi_a_st: -0.12043931307894319, dphi_a_sw: -0.5768789814457423, DS: -0.39878067393937827, bias: 0.07003226546325128}
    init:
      upper_body: {phi_b: -1.2702944825994646, phi_t_st: -0.2235703576252653, phi_il: 0.05433905628577964, phi_k_st: 0.10343792901147181, phi_k_sw: 0.45931087733085063, phi_a_st: 0.030627961764321948, dphi_b: 0.7839823248340727, dphi_il: -0.14813766462301517, dphi_k_sw: 0.14661860474499602, bias: -0.27257629377723525}
      inter_leg: {phi_t_st: 0.10569132412804688, phi_il: -0.2200209157622055, phi_k_st: -0.024219463715406335, phi_k_sw: 0.2864719093894841, phi_a_st: 0.026480782839715205, phi_a_sw: -0.12517249518586723, dphi_b: -0.24228767471423274, dphi_il: 0.3544229431964241, dphi_k_sw: 0.2802747380640211, dphi_a_st: -0.20863323424806027, DS: -0.25156977700311844, bias: 0.23983554144155034}
      stance_knee: {phi_k_st: 0.45121910276644867, phi_a_st: 0.09068589992831166, dphi_t_st: 0.26800837160359264, dphi_k_st: 0.1309110149169793, bias: -0.16041071875293386}
      swing_knee: {phi_b: 0.15402745413683464, phi_il: -0.15924930419991704, phi_k_st: -0.13594115750321994, phi_k_sw: -0.078837534443189, phi_a_st: 0.11027450164384664, phi_a_sw: 0.21741929939180735, dphi_b: 0.2865235082128629, dphi_t_st: 0.31218085041906246, dphi_il: -0.0073418710054966255, dphi_k_sw: -0.48674898362211816, dphi_a_st: -0.33025712255888956, dphi_a_sw: -0.14565846838314706, bias: 0.1120161160883077}
      stance_ankle: {phi_k_sw: 0.16459948702741162, phi_a_st: 0.12374774762202864, phi_a_sw: 0.28077544794610704, dphi_a_st: -0.6064345971343892, dphi_a_sw: 0.41372843662581615, DS: -0.3431353548592753, bias: 0.8131393483497752}
      swing_ankle: {phi_il: -0.1097390320062491, phi_k_st: -0.04639698048404796, phi_a_sw: -0.2977862349590926, dphi_t_st: 0.019169855974251426, dphi_a_st: -0.14148707104164737, dphi_a_sw: -0.1244082483486907, DS: 0.1419310207727251, bias: -0.03857549978616724}

- generation: 589
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.019493647210915
    learning_rates: {upper_body: 1.0349430404408455, inter_leg: 0.7526910422041933, stance_knee: 1.0437203155619477, swing_knee: 0.4488591545708419, stance_ankle: 0.9651591502565761, swing_ankle: 0.46107369554387134}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6601572922879446, phi_t_st: 0.3386784827787341, phi_il: -0.40623179159439404, phi_k_st: -0.3473924408522472, phi_k_sw: -0.4769629299380063, phi_a_st: 0.37230705222730315, dphi_b: 1.9436149280312023, dphi_il: -0.3783869200163612, dphi_k_sw: 0.5840689301793568, bias: 0.6980298527526166}
      inter_leg: {phi_t_st: -0.708246694448786, phi_il: -1.5793910675717624, phi_k_st: -0.2533635486603361, phi_k_sw: -0.37491260418264194, phi_a_st: 0.5344662423889022, phi_a_sw: 0.16805576611765882, dphi_b: 0.5245078284216942, dphi_il: -1.3860342851127236, dphi_k_sw: 0.05440139386398716, dphi_a_st: -0.005139057830849243, DS: -0.12062552483272265, bias: 0.8450936163046064}
      stance_knee: {phi_k_st: -2.700403243218538, phi_a_st: 0.28262719604252345, dphi_t_st: -0.3468985160563904, dphi_k_st: -2.0238271267128214, bias: 2.411105206727411}
      swing_knee: {phi_b: -0.48285652763046133, phi_il: 0.10536688502201032, phi_k_st: 0.06718584512211123, phi_k_sw: -0.2536173357391444, phi_a_st: -0.17030827291114364, phi_a_sw: -0.34158263876902845, dphi_b: 0.16289186126543617, dphi_t_st: -0.366300374166402, dphi_il: -0.45205238247417723, dphi_k_sw: -0.406633391069571, dphi_a_st: 0.11472677439182337, dphi_a_sw: -0.13960944297415073, bias: 0.12230834697326219}
      stance_ankle: {phi_k_sw: -0.9209922712283286, phi_a_st: -3.0134822582060967, phi_a_sw: 0.6578682177145154, dphi_a_st: -0.36067845871915066, dphi_a_sw: 0.9566889245430191, DS: -0.9307544291296536, bias: -0.32048375875573776}
      swing_ankle: {phi_il: -0.0852717591243409, phi_k_st: 0.1321072672384635, phi_a_sw: -0.4617222518879965, dphi_t_st: 0.27342863965923914, dphi_a_st: -0.12790089637142157, dphi_a_sw: -0.5782553128080816, DS: -0.41100473593131936, bias: 0.0648352239078218}
    init:
      upper_body: {phi_b: -1.2649790037000643, phi_t_st: -0.21154471670636993, phi_il: 0.09432601345436696, phi_k_st: 0.08691918981044931, phi_k_sw: 0.46159785583835694, phi_a_st: 0.02078307157461115, dphi_b: 0.8071961864280931, dphi_il: -0.1581306742118978, dphi_k_sw: 0.1526601599568552, bias: -0.23611554674299107}
      inter_leg: {phi_t_st: 0.11005218602508486, phi_il: -0.2197675252398549, phi_k_st: -0.020134073253722847, phi_k_sw: 0.2646638799205189, phi_a_st: 0.020840630554172863, phi_a_sw: -0.1362125482153951, dphi_b: -0.24500734743702918, dphi_il: 0.3160540735209276, dphi_k_sw: 0.27499228256829467, dphi_a_st: -0.18293923612333837, DS: -0.2070935920718845, bias: 0.24561758379509924}
      stance_knee: {phi_k_st: 0.4483572112812772, phi_a_st: 0.07730581096364929, dphi_t_st: 0.26233628846825674, dphi_k_st: 0.15656882638173744, bias: -0.13717807747444957}
      swing_knee: {phi_b: 0.14686604780426848, phi_il: -0.16691592825842666, phi_k_st: -0.14849901138311014, phi_k_sw: -0.06587971487284507, phi_a_st: 0.11155405262993569, phi_a_sw: 0.19748878053255947, dphi_b: 0.30056295299470737, dphi_t_st: 0.3171014320187452, dphi_il: 0.0020801468615985405, dphi_k_sw: -0.48388741774802857, dphi_a_st: -0.32369769224309786, dphi_a_sw: -0.15183633426011003, bias: 0.09777846617350752}
      stance_ankle: {phi_k_sw: 0.17088899386277873, phi_a_st: 0.11770644967195183, phi_a_sw: 0.2780114479587137, dphi_a_st: -0.6072986642671225, dphi_a_sw: 0.3707392328734016, DS: -0.3379277670475734, bias: 0.7904943720850695}
      swing_ankle: {phi_il: -0.10403561653421398, phi_k_st: -0.04382956767789741, phi_a_sw: -0.29960079882638163, dphi_t_st: 0.037377111360732046, dphi_a_st: -0.1455726089286348, dphi_a_sw: -0.12732543766306753, DS: 0.15107453007157565, bias: -0.04477472819104368}

- generation: 590
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1327647859993384
    learning_rates: {upper_body: 1.0336735311163654, inter_leg: 0.842836044290741, stance_knee: 1.0174488773388373, swing_knee: 0.43953809180815945, stance_ankle: 0.949910170519186, swing_ankle: 0.4458003123508078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7047751374577929, phi_t_st: 0.3354582731040127, phi_il: -0.39148312741669566, phi_k_st: -0.36844266044682994, phi_k_sw: -0.4707167195342586, phi_a_st: 0.3465322993667702, dphi_b: 1.9215979276343704, dphi_il: -0.3870936370619752, dphi_k_sw: 0.5814340617512946, bias: 0.710125796223128}
      inter_leg: {phi_t_st: -0.7073721967428354, phi_il: -1.596486608668843, phi_k_st: -0.2588317696715898, phi_k_sw: -0.39425537638897024, phi_a_st: 0.5213095790237732, phi_a_sw: 0.16545033698674222, dphi_b: 0.5270483989352177, dphi_il: -1.371481644879397, dphi_k_sw: 0.05416145571588878, DS: -0.09384477161113412, bias: 0.8618887473102718}
      stance_knee: {phi_k_st: -2.7045561697374194, phi_a_st: 0.30255833285558525, dphi_t_st: -0.3605317684897142, dphi_k_st: -2.0385839375958046, bias: 2.404004870343182}
      swing_knee: {phi_b: -0.4781908549481735, phi_il: 0.14976719890650944, phi_k_st: 0.07288588183801305, phi_k_sw: -0.24004007959737242, phi_a_st: -0.19271317901512144, phi_a_sw: -0.3396426427433468, dphi_b: 0.17034742766831756, dphi_t_st: -0.3643763859128563, dphi_il: -0.4560195623019844, dphi_k_sw: -0.41133951928442714, dphi_a_st: 0.11880508233743366, dphi_a_sw: -0.13655799420283726, bias: 0.13634900188747176}
      stance_ankle: {phi_k_sw: -0.9195833832035003, phi_a_st: -2.9990543980401174, phi_a_sw: 0.6535984604811335, dphi_a_st: -0.33733781910581695, dphi_a_sw: 0.9913132448187588, DS: -0.9219387555798976, bias: -0.39570299088256583}
      swing_ankle: {phi_il: -0.07968651725536388, phi_k_st: 0.14053201986819036, phi_a_sw: -0.46039789879168985, dphi_t_st: 0.27036409182367405, dphi_a_st: -0.14005810035923913, dphi_a_sw: -0.5722100923778616, DS: -0.4116535956742463, bias: 0.06725827945974139}
    init:
      upper_body: {phi_b: -1.2801547472467747, phi_t_st: -0.20107270748362957, phi_il: 0.10762229755743455, phi_k_st: 0.10653740610019667, phi_k_sw: 0.45762779279084237, phi_a_st: -0.0013464864672640285, dphi_b: 0.8057885247701538, dphi_il: -0.18548597415117368, dphi_k_sw: 0.1109701909225303, bias: -0.2569652594303278}
      inter_leg: {phi_t_st: 0.1171395173227242, phi_il: -0.22094022550255782, phi_k_st: -0.02122588740011216, phi_k_sw: 0.2715305623936081, phi_a_st: 0.015652804496500472, phi_a_sw: -0.14649063962312395, dphi_b: -0.23374072851967517, dphi_il: 0.3263671417140565, dphi_k_sw: 0.26739472666875275, DS: -0.25010378943610323, bias: 0.23559125954774723}
      stance_knee: {phi_k_st: 0.4319288114263262, phi_a_st: 0.04155257641337668, dphi_t_st: 0.25123031337756224, dphi_k_st: 0.1337484830199111, bias: -0.13935544867293925}
      swing_knee: {phi_b: 0.1402584272450785, phi_il: -0.15708657383901162, phi_k_st: -0.1358529157377026, phi_k_sw: -0.06873968075872135, phi_a_st: 0.12847950280532786, phi_a_sw: 0.20370677025323403, dphi_b: 0.29739901663030616, dphi_t_st: 0.30547945051917036, dphi_il: -0.029115809248364502, dphi_k_sw: -0.4862070002487072, dphi_a_st: -0.30300291043462774, dphi_a_sw: -0.1533365466100995, bias: 0.1077637519473605}
      stance_ankle: {phi_k_sw: 0.17902063406248186, phi_a_st: 0.14374247019683445, phi_a_sw: 0.28127337234359195, dphi_a_st: -0.593823651700273, dphi_a_sw: 0.3956391428596333, DS: -0.3418623936891558, bias: 0.7935328998000798}
      swing_ankle: {phi_il: -0.10743142310858458, phi_k_st: -0.055817250993104965, phi_a_sw: -0.29862088095694994, dphi_t_st: 0.023446294773336398, dphi_a_st: -0.16149313261952516, dphi_a_sw: -0.12109228018617879, DS: 0.15484142946232946, bias: -0.04249899997354054}

- generation: 591
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.031500313981344
    learning_rates: {upper_body: 1.0378412575692082, inter_leg: 0.7533546880927928, stance_knee: 1.048778391753003, swing_knee: 0.4684444732348741, stance_ankle: 0.9532390228051926, swing_ankle: 0.4676404640806423}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.675530627695218, phi_t_st: 0.3372832909892195, phi_il: -0.40123153015934, phi_k_st: -0.3616178495588992, phi_k_sw: -0.4953676532208269, phi_a_st: 0.3739766213883722, dphi_b: 1.9318445374306774, dphi_il: -0.3783784379619894, dphi_k_sw: 0.582335262075553, bias: 0.7085364228859482}
      inter_leg: {phi_t_st: -0.7182486633475432, phi_il: -1.5961660928388077, phi_k_st: -0.26277389354020303, phi_k_sw: -0.394071318073719, phi_a_st: 0.5174226324667963, phi_a_sw: 0.16997825745132408, dphi_b: 0.5246361929086949, dphi_il: -1.3904100613419443, dphi_k_sw: 0.059827825053651945, dphi_a_st: -0.007337331784200904, DS: -0.11399320445896435, bias: 0.8506209820906794}
      stance_knee: {phi_k_st: -2.698005071684786, phi_a_st: 0.2799221469219332, dphi_t_st: -0.3430440679557311, dphi_k_st: -2.0327371845919524, bias: 2.410808064816206}
      swing_knee: {phi_b: -0.4823224949610613, phi_il: 0.15145000724002777, phi_k_st: 0.06499805436554854, phi_k_sw: -0.2553838695941967, phi_a_st: -0.19537651905277956, phi_a_sw: -0.3414811473090444, dphi_b: 0.1591955268100829, dphi_t_st: -0.3653550126654148, dphi_il: -0.4544455478248359, dphi_k_sw: -0.40584671494380675, dphi_a_st: 0.11676447932915834, dphi_a_sw: -0.14320583664685133, bias: 0.13522122596158415}
      stance_ankle: {phi_k_sw: -0.9153331881254906, phi_a_st: -3.0196723022653327, phi_a_sw: 0.6248495703146505, dphi_a_st: -0.3521162292726794, dphi_a_sw: 0.995838833378975, DS: -0.9311173126573516, bias: -0.32115072351010204}
      swing_ankle: {phi_il: -0.08638290998981747, phi_k_st: 0.13392795440221716, phi_a_sw: -0.4628483551496994, dphi_t_st: 0.2796319864580693, dphi_a_st: -0.12370155450793298, dphi_a_sw: -0.5732173275151704, DS: -0.41298882844098345, bias: 0.059389612515882255}
    init:
      upper_body: {phi_b: -1.2669973007883681, phi_t_st: -0.19873915560549907, phi_il: 0.08732833407607955, phi_k_st: 0.09470271702402891, phi_k_sw: 0.502177787803035, phi_a_st: 0.027248580851846976, dphi_b: 0.7978241110804849, dphi_il: -0.16292213489938623, dphi_k_sw: 0.14997908196595713, bias: -0.2636960552435801}
      inter_leg: {phi_t_st: 0.1157031758676567, phi_il: -0.22355485140134945, phi_k_st: -0.021136971518110857, phi_k_sw: 0.2811524484375409, phi_a_st: 0.016007118119463804, phi_a_sw: -0.14764592710432212, dphi_b: -0.2406161390369094, dphi_il: 0.3552417304582123, dphi_k_sw: 0.27641539569470064, dphi_a_st: -0.17838338626920003, DS: -0.24979043656295247, bias: 0.2511222726336859}
      stance_knee: {phi_k_st: 0.4468931238760839, phi_a_st: 0.08169856856151393, dphi_t_st: 0.2602927859500113, dphi_k_st: 0.1568780134192626, bias: -0.1444667077898924}
      swing_knee: {phi_b: 0.15079123575501088, phi_il: -0.15478028375472042, phi_k_st: -0.1508267091881114, phi_k_sw: -0.07985013039333422, phi_a_st: 0.1245416289224255, phi_a_sw: 0.20413724204437586, dphi_b: 0.30355323162183245, dphi_t_st: 0.32072635825146895, dphi_il: -0.02834790128691868, dphi_k_sw: -0.4801570130292799, dphi_a_st: -0.3220959744331386, dphi_a_sw: -0.15161968184011557, bias: 0.10667661637368142}
      stance_ankle: {phi_k_sw: 0.1754681420033612, phi_a_st: 0.11438042409128663, phi_a_sw: 0.28130821327423783, dphi_a_st: -0.6181585561028872, dphi_a_sw: 0.387599490395538, DS: -0.3357238465291914, bias: 0.7886624576158395}
      swing_ankle: {phi_il: -0.1056932606608787, phi_k_st: -0.044158515537193174, phi_a_sw: -0.30123461684051206, dphi_t_st: 0.021139185746681985, dphi_a_st: -0.1438109074809743, dphi_a_sw: -0.1168016658471366, DS: 0.14535201470129963, bias: -0.044217765930404135}

- generation: 592
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9088076100055876
    learning_rates: {upper_body: 1.046596031056076, inter_leg: 0.8333214030207968, stance_knee: 1.0443111277151926, swing_knee: 0.4552692760025833, stance_ankle: 0.9606386587179209, swing_ankle: 0.44774139481451025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6742550231073559, phi_t_st: 0.33780563702019356, phi_il: -0.40398156236943183, phi_k_st: -0.33766586545132476, phi_k_sw: -0.48673419076140595, phi_a_st: 0.35758502298124034, dphi_b: 1.958635054123987, dphi_il: -0.40225329246815666, dphi_k_sw: 0.5911042704325323, bias: 0.7072626234654784}
      inter_leg: {phi_t_st: -0.7065186982565238, phi_il: -1.6003684001794978, phi_k_st: -0.24118313379670558, phi_k_sw: -0.3798806480538104, phi_a_st: 0.5082918064471894, phi_a_sw: 0.1916189454180308, dphi_b: 0.5476437240051383, dphi_il: -1.3670145334886077, dphi_k_sw: 0.052314879340293136, DS: -0.12543735667115385, bias: 0.8375934597672438}
      stance_knee: {phi_k_st: -2.7043086077623335, phi_a_st: 0.28655192960025583, dphi_t_st: -0.3545156881232566, dphi_k_st: -2.07272274115053, bias: 2.3840016090866527}
      swing_knee: {phi_b: -0.4963456291514575, phi_il: 0.13181455400619324, phi_k_st: 0.06639300839576512, phi_k_sw: -0.25008926044397817, phi_a_st: -0.19719070104131559, phi_a_sw: -0.3312285182530941, dphi_b: 0.1674549849692909, dphi_t_st: -0.35372571482308096, dphi_il: -0.4616485665503479, dphi_k_sw: -0.396073467355309, dphi_a_st: 0.11426156529210522, dphi_a_sw: -0.1578212183394162, bias: 0.1319824879166028}
      stance_ankle: {phi_k_sw: -0.9173285047740467, phi_a_st: -3.0109339649984626, phi_a_sw: 0.6671329030442206, dphi_a_st: -0.3254748063106374, dphi_a_sw: 0.9749762854965336, DS: -0.9208252229238426, bias: -0.3305836572734085}
      swing_ankle: {phi_il: -0.08158314317911826, phi_k_st: 0.12847337829105582, phi_a_sw: -0.4660646214139634, dphi_t_st: 0.27364980207200407, dphi_a_st: -0.1399388113897005, dphi_a_sw: -0.5699376515721464, DS: -0.3881706981984803, bias: 0.0661398525819215}
    init:
      upper_body: {phi_b: -1.2775370776733843, phi_t_st: -0.23161418568027572, phi_il: 0.1144321722879696, phi_k_st: 0.10779733413069918, phi_k_sw: 0.4498143022847089, phi_a_st: 0.03817482204802031, dphi_b: 0.7757075514205104, dphi_il: -0.18130882229454207, dphi_k_sw: 0.15025850295540552, bias: -0.24695771135273198}
      inter_leg: {phi_t_st: 0.10593898420564037, phi_il: -0.2148767917129703, phi_k_st: -0.017105185272212626, phi_k_sw: 0.27835258849536254, phi_a_st: 0.005354280498668996, phi_a_sw: -0.14294147706437743, dphi_b: -0.2459914458560068, dphi_il: 0.30555154504313753, dphi_k_sw: 0.3119108521860818, DS: -0.2462365125752897, bias: 0.240325674987119}
      stance_knee: {phi_k_st: 0.4663130623265485, phi_a_st: 0.0867230462134123, dphi_t_st: 0.2718091932989952, dphi_k_st: 0.1495089237616429, bias: -0.1319643688188682}
      swing_knee: {phi_b: 0.14765687289961704, phi_il: -0.16146293576784454, phi_k_st: -0.13893261399723336, phi_k_sw: -0.07357258242544037, phi_a_st: 0.13138687328164755, phi_a_sw: 0.20064006607160667, dphi_b: 0.3009471019436258, dphi_t_st: 0.31456207972698835, dphi_il: -0.0049090832389114695, dphi_k_sw: -0.4857168562597163, dphi_a_st: -0.3374142804672918, dphi_a_sw: -0.14549783161124702, bias: 0.11144234174628392}
      stance_ankle: {phi_k_sw: 0.18636795791859878, phi_a_st: 0.1445175389279252, phi_a_sw: 0.2827347011771585, dphi_a_st: -0.6028226375238346, dphi_a_sw: 0.37380021352923776, DS: -0.36369861083500493, bias: 0.7792253782596925}
      swing_ankle: {phi_il: -0.08669435058441366, phi_k_st: -0.05625013695343636, phi_a_sw: -0.3019784553998339, dphi_t_st: 0.033735633000890726, dphi_a_st: -0.16098080972017617, dphi_a_sw: -0.12713036933272429, DS: 0.13400000863277606, bias: -0.03585467709034575}

- generation: 593
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0377280301018235
    learning_rates: {upper_body: 1.0669913133080589, inter_leg: 0.8295560157122551, stance_knee: 1.0471785857228224, swing_knee: 0.4694702397419546, stance_ankle: 0.962513678518502, swing_ankle: 0.43302871791408654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7016581949248468, phi_t_st: 0.331314696786777, phi_il: -0.36022919199491343, phi_k_st: -0.3476722323741501, phi_k_sw: -0.4754285519047796, phi_a_st: 0.39035027546628276, dphi_b: 1.9352827561715409, dphi_il: -0.32512633228444165, dphi_k_sw: 0.6282731944780643, bias: 0.7042094209258486}
      inter_leg: {phi_t_st: -0.7083511124609586, phi_il: -1.590109877077948, phi_k_st: -0.2684029419540166, phi_k_sw: -0.3907220296808048, phi_a_st: 0.5008234191851985, phi_a_sw: 0.1561214507751556, dphi_b: 0.5262225645310642, dphi_il: -1.3755992255500684, dphi_k_sw: 0.05649160526783582, DS: -0.11810475422175905, bias: 0.8737028045353589}
      stance_knee: {phi_k_st: -2.6949955319740084, phi_a_st: 0.2816553277077877, dphi_t_st: -0.33765943133155923, dphi_k_st: -2.0698008728868955, bias: 2.3981708169934652}
      swing_knee: {phi_b: -0.4750478127707513, phi_il: 0.1351811231712221, phi_k_st: 0.06472763951474161, phi_k_sw: -0.2533866769803615, phi_a_st: -0.18052953931470508, phi_a_sw: -0.328223704888313, dphi_b: 0.17852620942776912, dphi_t_st: -0.36000722720400435, dphi_il: -0.45938812617191, dphi_k_sw: -0.4015777458273163, dphi_a_st: 0.1129926198253987, dphi_a_sw: -0.15158501296991608, bias: 0.13317026477941854}
      stance_ankle: {phi_k_sw: -0.9404868509689676, phi_a_st: -3.0195367000675883, phi_a_sw: 0.6609794525182254, dphi_a_st: -0.3133498404410306, dphi_a_sw: 0.9525322281653654, DS: -0.9327952846325538, bias: -0.3458049103639911}
      swing_ankle: {phi_il: -0.0845050446435065, phi_k_st: 0.1335737888160107, phi_a_sw: -0.4650409914400757, dphi_t_st: 0.279219637181109, dphi_a_st: -0.1298882617365543, dphi_a_sw: -0.5723626266722065, DS: -0.4158778526187045, bias: 0.0692520028538434}
    init:
      upper_body: {phi_b: -1.2813226440726107, phi_t_st: -0.21095082508810017, phi_il: 0.025358814459518444, phi_k_st: 0.10602452811111891, phi_k_sw: 0.45522132711935426, phi_a_st: 0.047946145271329316, dphi_b: 0.803095235933131, dphi_il: -0.1396903288722702, dphi_k_sw: 0.15973362838465277, bias: -0.26912450303863555}
      inter_leg: {phi_t_st: 0.10655301716347555, phi_il: -0.1886435303226942, phi_k_st: -0.017577187268896934, phi_k_sw: 0.269043094860242, phi_a_st: -0.000506334283955653, phi_a_sw: -0.1467648538270393, dphi_b: -0.23124293167936327, dphi_il: 0.31932965467327273, dphi_k_sw: 0.30050184929731855, DS: -0.2512600694630113, bias: 0.23320692510994911}
      stance_knee: {phi_k_st: 0.44570608684043306, phi_a_st: 0.11161432454963939, dphi_t_st: 0.24191130286077503, dphi_k_st: 0.17885036291340742, bias: -0.14885821645667208}
      swing_knee: {phi_b: 0.13517987078068133, phi_il: -0.16616170363394137, phi_k_st: -0.1265089877515093, phi_k_sw: -0.07829800779269533, phi_a_st: 0.12091377310571215, phi_a_sw: 0.20688922922210365, dphi_b: 0.2978762878520559, dphi_t_st: 0.3013442344988453, dphi_il: -0.015728155750589935, dphi_k_sw: -0.48939529145126365, dphi_a_st: -0.33695056829688524, dphi_a_sw: -0.14362805945083557, bias: 0.10428996510146918}
      stance_ankle: {phi_k_sw: 0.14977825259318933, phi_a_st: 0.12538215247229972, phi_a_sw: 0.26352727671415305, dphi_a_st: -0.6178793108493602, dphi_a_sw: 0.3777674628152046, DS: -0.32570053815668987, bias: 0.7741493547495462}
      swing_ankle: {phi_il: -0.09357720197514734, phi_k_st: -0.04547145818970807, phi_a_sw: -0.3028073412244292, dphi_t_st: 0.03701048809267721, dphi_a_st: -0.1565635024931286, dphi_a_sw: -0.11899303991128576, DS: 0.1538294299949004, bias: -0.05326850746705981}

- generation: 594
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9740547722858637
    learning_rates: {upper_body: 1.021760469135725, inter_leg: 0.7872402512642465, stance_knee: 1.0243151923787386, swing_knee: 0.4529824369988255, stance_ankle: 0.9448249217243049, swing_ankle: 0.45025575943387397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6973557296368706, phi_t_st: 0.3336142955260182, phi_il: -0.38217786570529255, phi_k_st: -0.3123469073123828, phi_k_sw: -0.47762138530097636, phi_a_st: 0.3901493398248387, dphi_b: 1.9567936837462658, dphi_il: -0.3795324696199553, dphi_k_sw: 0.589781749385817, bias: 0.6984668726830329}
      inter_leg: {phi_t_st: -0.7441198025070626, phi_il: -1.596108506652456, phi_k_st: -0.22367227534026696, phi_k_sw: -0.37844976445861017, phi_a_st: 0.5171137263125319, phi_a_sw: 0.1507913067212874, dphi_b: 0.5412207307368138, dphi_il: -1.3782694878884671, dphi_k_sw: 0.06651160130906056, DS: -0.09555589681296933, bias: 0.862808376223606}
      stance_knee: {phi_k_st: -2.728149241670075, phi_a_st: 0.2744743431552956, dphi_t_st: -0.3611576354956893, dphi_k_st: -2.0253037149258333, bias: 2.3910790483270024}
      swing_knee: {phi_b: -0.4841999801380282, phi_il: 0.12623359768457798, phi_k_st: 0.06730690761374362, phi_k_sw: -0.24490888638733832, phi_a_st: -0.1901576710036255, phi_a_sw: -0.33270081491918596, dphi_b: 0.1760946097018691, dphi_t_st: -0.37291799628292227, dphi_il: -0.48257691497036215, dphi_k_sw: -0.39565067925391506, dphi_a_st: 0.11735586358222962, dphi_a_sw: -0.1587748219087135, bias: 0.13088907400450453}
      stance_ankle: {phi_k_sw: -0.9130303050504973, phi_a_st: -3.0276752205503277, phi_a_sw: 0.6361121168273406, dphi_a_st: -0.32391214944094, dphi_a_sw: 0.9679921555051334, DS: -0.9572949322413654, bias: -0.3212578986168015}
      swing_ankle: {phi_il: -0.07199644056772647, phi_k_st: 0.1332749703582542, phi_a_sw: -0.4569149644716584, dphi_t_st: 0.27012095162956723, dphi_a_st: -0.11790869819736599, dphi_a_sw: -0.5687442119547252, DS: -0.39801756101467406, bias: 0.06323354823476425}
    init:
      upper_body: {phi_b: -1.2985738005361895, phi_t_st: -0.22534030956161613, phi_il: 0.049106281933990845, phi_k_st: 0.12954450115863228, phi_k_sw: 0.4525917323723012, phi_a_st: 0.05036276812804824, dphi_b: 0.7978722458378125, dphi_il: -0.15770077836594995, dphi_k_sw: 0.1378418958927229, bias: -0.24166004616926962}
      inter_leg: {phi_t_st: 0.12052880297890678, phi_il: -0.19341517827965196, phi_k_st: -0.0015596062673441198, phi_k_sw: 0.2583900707830525, phi_a_st: 0.02448131886229791, phi_a_sw: -0.14640634245433762, dphi_b: -0.22872664489519365, dphi_il: 0.3191153474379514, dphi_k_sw: 0.29897736987339785, DS: -0.24948372999652432, bias: 0.22508178129934794}
      stance_knee: {phi_k_st: 0.4368296135375634, phi_a_st: 0.10506085704861076, dphi_t_st: 0.26797355568073733, dphi_k_st: 0.1536572598798314, bias: -0.1384736054299924}
      swing_knee: {phi_b: 0.14773938597392766, phi_il: -0.16564750193241418, phi_k_st: -0.1347210997618672, phi_k_sw: -0.08070906991636176, phi_a_st: 0.12515058607205629, phi_a_sw: 0.19715366442292548, dphi_b: 0.29515125027722483, dphi_t_st: 0.31740388198898223, dphi_il: -0.0334571841947327, dphi_k_sw: -0.4879745091662074, dphi_a_st: -0.3352035679492341, dphi_a_sw: -0.13563726004808244, bias: 0.10857873033190782}
      stance_ankle: {phi_k_sw: 0.18047340055260355, phi_a_st: 0.1464658713024545, phi_a_sw: 0.27254461837542593, dphi_a_st: -0.6258082366779645, dphi_a_sw: 0.37510473224878627, DS: -0.34230432579345443, bias: 0.8073913711827161}
      swing_ankle: {phi_il: -0.09958533035123718, phi_k_st: -0.04087059320284723, phi_a_sw: -0.2932025843733311, dphi_t_st: 0.017815018701860554, dphi_a_st: -0.144770951777265, dphi_a_sw: -0.12063454003271207, DS: 0.14899844854243854, bias: -0.037495565107522416}

- generation: 595
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8948274378818106
    learning_rates: {upper_body: 1.0237776364964075, inter_leg: 0.826916930487231, stance_knee: 1.0382290107967844, swing_knee: 0.46663464798515564, stance_ankle: 0.95516570069868, swing_ankle: 0.4435236770920247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7095723667177907, phi_t_st: 0.3377019619486481, phi_il: -0.3911491266869281, phi_k_st: -0.32087749195726817, phi_k_sw: -0.4687057666675026, phi_a_st: 0.3701271815117843, dphi_b: 1.9446745988832401, dphi_il: -0.36838703816319834, dphi_k_sw: 0.6360280563832881, bias: 0.7006136872553662}
      inter_leg: {phi_t_st: -0.7413685555180896, phi_il: -1.5975023450036092, phi_k_st: -0.23436375475770813, phi_k_sw: -0.3808946695409262, phi_a_st: 0.49866397232820686, phi_a_sw: 0.19497417756510202, dphi_b: 0.5380764813974244, dphi_il: -1.423682304005999, dphi_k_sw: 0.04623020946811019, DS: -0.10094169110396038, bias: 0.8684050584544425}
      stance_knee: {phi_k_st: -2.7098491302863468, phi_a_st: 0.27661511089400787, dphi_t_st: -0.3640580599331858, dphi_k_st: -2.0573439903249224, bias: 2.397136737967072}
      swing_knee: {phi_b: -0.48607043615540807, phi_il: 0.13491738762765726, phi_k_st: 0.06017605909795866, phi_k_sw: -0.24122445230774242, phi_a_st: -0.15915528892161673, phi_a_sw: -0.33522464621705805, dphi_b: 0.20485505574858118, dphi_t_st: -0.35467901537855645, dphi_il: -0.44790132988871567, dphi_k_sw: -0.38447209386389114, dphi_a_st: 0.11253589687911597, dphi_a_sw: -0.15238329539526474, bias: 0.12413628963279207}
      stance_ankle: {phi_k_sw: -0.9283487311498513, phi_a_st: -3.0093160037332183, phi_a_sw: 0.631688581939151, dphi_a_st: -0.31792515405247734, dphi_a_sw: 0.9819098819982325, DS: -0.9184015942020977, bias: -0.336270590311934}
      swing_ankle: {phi_il: -0.08280863746876152, phi_k_st: 0.1346045340279131, phi_a_sw: -0.4670125914892515, dphi_t_st: 0.2733638318561165, dphi_a_st: -0.1151862758603141, dphi_a_sw: -0.5637395861234635, DS: -0.39261507180603245, bias: 0.06685947166550968}
    init:
      upper_body: {phi_b: -1.2572680575223294, phi_t_st: -0.23854300233990075, phi_il: 0.03643869379470005, phi_k_st: 0.13096409393279823, phi_k_sw: 0.46410396680134064, phi_a_st: 0.0480152522955265, dphi_b: 0.7941200188592904, dphi_il: -0.18624369904218793, dphi_k_sw: 0.15668297591597674, bias: -0.2580701313463765}
      inter_leg: {phi_t_st: 0.1183148598192937, phi_il: -0.18586668000856033, phi_k_st: -0.01556418033896145, phi_k_sw: 0.2786686620476396, phi_a_st: -0.001447569288285177, phi_a_sw: -0.1393379065774826, dphi_b: -0.22921323389110362, dphi_il: 0.35395579979516073, dphi_k_sw: 0.31342155017386336, DS: -0.26553274253615905, bias: 0.24005404914391945}
      stance_knee: {phi_k_st: 0.4667133487407345, phi_a_st: 0.09254432370758614, dphi_t_st: 0.2686576232112817, dphi_k_st: 0.1498984244412489, bias: -0.1240135504788933}
      swing_knee: {phi_b: 0.12808507573552214, phi_il: -0.14645524638453095, phi_k_st: -0.12644056545956503, phi_k_sw: -0.07953122191115945, phi_a_st: 0.10499565432154288, phi_a_sw: 0.2057448691906904, dphi_b: 0.2909228057648098, dphi_t_st: 0.3037223697836274, dphi_il: -0.004362337546739106, dphi_k_sw: -0.4957182613944631, dphi_a_st: -0.33508555108759863, dphi_a_sw: -0.1506501194883142, bias: 0.11735603122114588}
      stance_ankle: {phi_k_sw: 0.16963455226972624, phi_a_st: 0.12517833993053556, phi_a_sw: 0.28707885580155545, dphi_a_st: -0.6147146883586475, dphi_a_sw: 0.3735581070515824, DS: -0.36671989986876713, bias: 0.7948154858077067}
      swing_ankle: {phi_il: -0.08320089828559757, phi_k_st: -0.05348890584953497, phi_a_sw: -0.30650325315682575, dphi_t_st: 0.03562918350080615, dphi_a_st: -0.15082827774688376, dphi_a_sw: -0.11301796785403381, DS: 0.14440052872747122, bias: -0.04233800294152598}

- generation: 596
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8954313868300358
    learning_rates: {upper_body: 1.0216185853647126, inter_leg: 0.8229908697109606, stance_knee: 1.0499185293511397, swing_knee: 0.43477314665240396, stance_ankle: 0.9913461692595331, swing_ankle: 0.45475939735594206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6966497381408046, phi_t_st: 0.34205866619935804, phi_il: -0.3715657841634995, phi_k_st: -0.3584627547161102, phi_k_sw: -0.4707937923130617, phi_a_st: 0.39121430155144105, dphi_b: 1.9327281938532024, dphi_il: -0.3819854962426019, dphi_k_sw: 0.5914246501590475, bias: 0.6969649255392264}
      inter_leg: {phi_t_st: -0.7502082311751198, phi_il: -1.5885121536565296, phi_k_st: -0.2468731594187843, phi_k_sw: -0.3885666528693181, phi_a_st: 0.5041640294712416, phi_a_sw: 0.14894409252547194, dphi_b: 0.5350189918501234, dphi_il: -1.3785259785841086, dphi_k_sw: 0.0743595578289294, DS: -0.1117299709854571, bias: 0.868886984586978}
      stance_knee: {phi_k_st: -2.719130637594896, phi_a_st: 0.2819628629100605, dphi_t_st: -0.37191629678231625, dphi_k_st: -2.0226064112468403, bias: 2.3984511517469644}
      swing_knee: {phi_b: -0.4856620376225056, phi_il: 0.1238435895409187, phi_k_st: 0.06013682392994082, phi_k_sw: -0.2422365181963063, phi_a_st: -0.1958716265340866, phi_a_sw: -0.33794360195300266, dphi_b: 0.17693326563351489, dphi_t_st: -0.37163825914089926, dphi_il: -0.47955722625343483, dphi_k_sw: -0.3820647839246592, dphi_a_st: 0.11821053741541797, dphi_a_sw: -0.162230470810426, bias: 0.1357851126427464}
      stance_ankle: {phi_k_sw: -0.9231256645735093, phi_a_st: -3.0164018753713333, phi_a_sw: 0.6414321364998748, dphi_a_st: -0.35631465510001825, dphi_a_sw: 0.9903407335248537, DS: -0.9229285844359653, bias: -0.32302456938678203}
      swing_ankle: {phi_il: -0.07474324986368616, phi_k_st: 0.13320168110145286, phi_a_sw: -0.456158318306428, dphi_t_st: 0.26758354446283744, dphi_a_st: -0.11759743060775019, dphi_a_sw: -0.5676988849235381, DS: -0.39386823127057174, bias: 0.0646771909383403}
    init:
      upper_body: {phi_b: -1.2968921786741228, phi_t_st: -0.19220339547054885, phi_il: 0.05163922624689036, phi_k_st: 0.10624280438284708, phi_k_sw: 0.45558181549290505, phi_a_st: 0.05412567537335538, dphi_b: 0.8001286948244877, dphi_il: -0.15682042172044122, dphi_k_sw: 0.14312484104915665, bias: -0.2260809260734107}
      inter_leg: {phi_t_st: 0.1172895585475938, phi_il: -0.1926008024485446, phi_k_st: -0.010269018308953548, phi_k_sw: 0.24844983434573856, phi_a_st: 0.004460860473665535, phi_a_sw: -0.15512543192058326, dphi_b: -0.23318726235521667, dphi_il: 0.3316399511744963, dphi_k_sw: 0.2859142103096341, DS: -0.25133747630433556, bias: 0.2233463785610634}
      stance_knee: {phi_k_st: 0.4377513295867335, phi_a_st: 0.10362832082874861, dphi_t_st: 0.2623858250027188, dphi_k_st: 0.16003574610908716, bias: -0.13364440304652256}
      swing_knee: {phi_b: 0.1455923568057258, phi_il: -0.16509077364603636, phi_k_st: -0.14936608280288785, phi_k_sw: -0.08079046856985915, phi_a_st: 0.12784545512703566, phi_a_sw: 0.2042361571385561, dphi_b: 0.29474597252923335, dphi_t_st: 0.32064174787214883, dphi_il: -0.03516601619266365, dphi_k_sw: -0.49331145729331904, dphi_a_st: -0.3036682042008446, dphi_a_sw: -0.12981072405302044, bias: 0.11016626639196248}
      stance_ankle: {phi_k_sw: 0.17581335370112167, phi_a_st: 0.15146893474729073, phi_a_sw: 0.280087538260485, dphi_a_st: -0.5838976514009666, dphi_a_sw: 0.3952898027500047, DS: -0.3282293558955714, bias: 0.8135991402458886}
      swing_ankle: {phi_il: -0.0991507038905914, phi_k_st: -0.05821619369808634, phi_a_sw: -0.2893074476204067, dphi_t_st: 0.014248270160458118, dphi_a_st: -0.15015726999161533, dphi_a_sw: -0.12064672639681046, DS: 0.1504451068215288, bias: -0.034587493163579106}

- generation: 597
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0160407322803517
    learning_rates: {upper_body: 1.0526949554109342, inter_leg: 0.8320329380725966, stance_knee: 1.0161242337281453, swing_knee: 0.48050340859091356, stance_ankle: 0.9516350174830631, swing_ankle: 0.4199349124938596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6980448778151866, phi_t_st: 0.31405376824848236, phi_il: -0.40370486484790125, phi_k_st: -0.31199740387626085, phi_k_sw: -0.48125078546073297, phi_a_st: 0.34927544540678956, dphi_b: 1.933567837824287, dphi_il: -0.3723022136117112, dphi_k_sw: 0.5948634629322771, bias: 0.6768695257707837}
      inter_leg: {phi_t_st: -0.7137349726951303, phi_il: -1.5992950560400663, phi_k_st: -0.24334044468329294, phi_k_sw: -0.39442906372710224, phi_a_st: 0.5314845414017166, phi_a_sw: 0.19076704834513136, dphi_b: 0.5466733765891901, dphi_il: -1.3765871217289292, dphi_k_sw: 0.04807694514507355, DS: -0.10004043570887036, bias: 0.8320512720286144}
      stance_knee: {phi_k_st: -2.7175278806383703, phi_a_st: 0.2850238841510308, dphi_t_st: -0.35288866648608874, dphi_k_st: -2.0847832537547726, bias: 2.39686031903025}
      swing_knee: {phi_b: -0.46826831448802353, phi_il: 0.1572626167607794, phi_k_st: 0.07580982550373166, phi_k_sw: -0.2503554889792767, phi_a_st: -0.19612826554477947, phi_a_sw: -0.33609169783167503, dphi_b: 0.17409281480202618, dphi_t_st: -0.37726938568460555, dphi_il: -0.46338034200593053, dphi_k_sw: -0.39643493829037485, dphi_a_st: 0.11911822783029942, dphi_a_sw: -0.16229495910822334, bias: 0.12748583633563432}
      stance_ankle: {phi_k_sw: -0.934553347785452, phi_a_st: -3.0304366962904257, phi_a_sw: 0.6609676797388719, dphi_a_st: -0.3261674600097642, dphi_a_sw: 0.9992779201293028, DS: -0.9514905113780684, bias: -0.394272996795849}
      swing_ankle: {phi_il: -0.0899588448985731, phi_k_st: 0.13139818596786826, phi_a_sw: -0.4643117169993293, dphi_t_st: 0.2679936816791837, dphi_a_st: -0.1321980771906237, dphi_a_sw: -0.5720938848531311, DS: -0.4171109328632693, bias: 0.05952618602635256}
    init:
      upper_body: {phi_b: -1.3002843169286362, phi_t_st: -0.17849508676763257, phi_il: 0.10508932494358694, phi_k_st: 0.12860042118748957, phi_k_sw: 0.43940796893871736, phi_a_st: -0.015577337258555006, dphi_b: 0.7762167667556886, dphi_il: -0.18545909825750295, dphi_k_sw: 0.12766194699447297, bias: -0.2547377477333811}
      inter_leg: {phi_t_st: 0.09797340759091629, phi_il: -0.2102032385244524, phi_k_st: 0.008082270762565756, phi_k_sw: 0.2488814546652843, phi_a_st: 0.009731358616930356, phi_a_sw: -0.145078738051432, dphi_b: -0.2365690112029674, dphi_il: 0.30171735563990726, dphi_k_sw: 0.31484967685442267, DS: -0.25501635355607516, bias: 0.24270782502431706}
      stance_knee: {phi_k_st: 0.4333740417519308, phi_a_st: 0.09203716382705525, dphi_t_st: 0.2736933374441419, dphi_k_st: 0.17178592994431455, bias: -0.1526577042775786}
      swing_knee: {phi_b: 0.1458418063426192, phi_il: -0.15698370477492898, phi_k_st: -0.1284392529904765, phi_k_sw: -0.07256392713365498, phi_a_st: 0.12985215318886165, phi_a_sw: 0.210976473559876, dphi_b: 0.3053669954297144, dphi_t_st: 0.31569793027547316, dphi_il: -0.006096753949662363, dphi_k_sw: -0.4875318987474362, dphi_a_st: -0.33520329417721956, dphi_a_sw: -0.13086912164100334, bias: 0.10906456747254835}
      stance_ankle: {phi_k_sw: 0.1444198346897599, phi_a_st: 0.13975390956739214, phi_a_sw: 0.27805302157694456, dphi_a_st: -0.6051573552270361, dphi_a_sw: 0.3692462793900021, DS: -0.3409522859149632, bias: 0.7759326837009327}
      swing_ankle: {phi_il: -0.09830152791235887, phi_k_st: -0.049993815279393755, phi_a_sw: -0.30548903536788785, dphi_t_st: 0.01501825434724307, dphi_a_st: -0.16740456794923828, dphi_a_sw: -0.12355102442230866, DS: 0.15208278483220836, bias: -0.04098366935910396}

- generation: 598
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9674816595255498
    learning_rates: {upper_body: 1.0565107163409124, inter_leg: 0.819442335878532, stance_knee: 1.0390228119725877, swing_knee: 0.4474701580414888, stance_ankle: 0.9318127801434004, swing_ankle: 0.41943368220554855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6973637638036532, phi_t_st: 0.3313000168492981, phi_il: -0.401746244574987, phi_k_st: -0.3616819727747153, phi_k_sw: -0.4608621799217339, phi_a_st: 0.3993617380735555, dphi_b: 1.9419554710317974, dphi_il: -0.3830320540557211, dphi_k_sw: 0.5909354601642214, bias: 0.6923172291331088}
      inter_leg: {phi_t_st: -0.7396956685340139, phi_il: -1.590602751446953, phi_k_st: -0.23580716555431516, phi_k_sw: -0.3790971734241514, phi_a_st: 0.5330382161326178, phi_a_sw: 0.15552116699194835, dphi_b: 0.5359335768182721, dphi_il: -1.3813301127800652, dphi_k_sw: 0.03238462372573475, DS: -0.11373168875724053, bias: 0.8385156440424119}
      stance_knee: {phi_k_st: -2.7071111921793305, phi_a_st: 0.276967637796144, dphi_t_st: -0.35901144901679816, dphi_k_st: -2.094427370072014, bias: 2.405398665338204}
      swing_knee: {phi_b: -0.48281704603545716, phi_il: 0.1483251348964105, phi_k_st: 0.05567321119699781, phi_k_sw: -0.2581624209395393, phi_a_st: -0.18436172892985642, phi_a_sw: -0.3346183623638925, dphi_b: 0.16154650705920967, dphi_t_st: -0.3600885462774145, dphi_il: -0.4683529049587834, dphi_k_sw: -0.39879596259060013, dphi_a_st: 0.12182820023185174, dphi_a_sw: -0.16368620645056928, bias: 0.13316493659247916}
      stance_ankle: {phi_k_sw: -0.9334646471425991, phi_a_st: -3.0030339740003322, phi_a_sw: 0.6500500005481604, dphi_a_st: -0.32977640157752836, dphi_a_sw: 0.9985951148631097, DS: -0.9505467956022555, bias: -0.30816317956719697}
      swing_ankle: {phi_il: -0.06674802712855717, phi_k_st: 0.12291472103875693, phi_a_sw: -0.46444122879025673, dphi_t_st: 0.2691026965357839, dphi_a_st: -0.1128066195250162, dphi_a_sw: -0.5630148430039058, DS: -0.41464361947733386, bias: 0.06349469086567354}
    init:
      upper_body: {phi_b: -1.279382869243783, phi_t_st: -0.1816870314750575, phi_il: 0.12475056374225992, phi_k_st: 0.09243176287160758, phi_k_sw: 0.4646574600958965, phi_a_st: 0.035856001474775315, dphi_b: 0.7685395563227337, dphi_il: -0.17440254836039518, dphi_k_sw: 0.11988584921835928, bias: -0.24936129370940557}
      inter_leg: {phi_t_st: 0.114922119075048, phi_il: -0.21388064037812926, phi_k_st: -0.014498467457202747, phi_k_sw: 0.25148107995203073, phi_a_st: 0.01101420293197501, phi_a_sw: -0.15530907996604562, dphi_b: -0.23641157772414614, dphi_il: 0.3258482295716476, dphi_k_sw: 0.2809341194253838, DS: -0.24260576558009223, bias: 0.24052325393377227}
      stance_knee: {phi_k_st: 0.4663397800804822, phi_a_st: 0.07612351083446252, dphi_t_st: 0.289437317939291, dphi_k_st: 0.1540465447880063, bias: -0.14212350167626875}
      swing_knee: {phi_b: 0.1432883169491468, phi_il: -0.15446257360815221, phi_k_st: -0.12143004198940191, phi_k_sw: -0.06795660417610887, phi_a_st: 0.12572480182285475, phi_a_sw: 0.20064220902488575, dphi_b: 0.30735880037183855, dphi_t_st: 0.3023530398633059, dphi_il: -0.03395853620031563, dphi_k_sw: -0.4878718922479349, dphi_a_st: -0.33433632015041415, dphi_a_sw: -0.12469313653006457, bias: 0.10875878730620177}
      stance_ankle: {phi_k_sw: 0.15329664012398234, phi_a_st: 0.14251585497586583, phi_a_sw: 0.2796778946030588, dphi_a_st: -0.6161725763614455, dphi_a_sw: 0.3736325791412818, DS: -0.33401378915512353, bias: 0.797022995855152}
      swing_ankle: {phi_il: -0.09044548024007414, phi_k_st: -0.04811112609268986, phi_a_sw: -0.3044575668446152, dphi_t_st: 0.009199898282879086, dphi_a_st: -0.14182741453126887, dphi_a_sw: -0.1279847125578285, DS: 0.14535986104115217, bias: -0.0405397449419575}

- generation: 599
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.000153608451808
    learning_rates: {upper_body: 1.0710536288327086, inter_leg: 0.819877567756055, stance_knee: 1.0486327703562852, swing_knee: 0.4413833612251001, stance_ankle: 1.0025054083415095, swing_ankle: 0.4617482721566659}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.705952838146902, phi_t_st: 0.3130611954011043, phi_il: -0.3812787574511609, phi_k_st: -0.3334056911290795, phi_k_sw: -0.4810019067695007, phi_a_st: 0.35806818551985176, dphi_b: 1.9359655514608973, dphi_il: -0.35583105196368914, dphi_k_sw: 0.5893285384700068, bias: 0.713429056199191}
      inter_leg: {phi_t_st: -0.7294845230665683, phi_il: -1.570476083191399, phi_k_st: -0.231846735145255, phi_k_sw: -0.36829135247707406, phi_a_st: 0.525313170508836, phi_a_sw: 0.15559189073335253, dphi_b: 0.5361323725196987, dphi_il: -1.382612439108544, dphi_k_sw: 0.04781892600846138, DS: -0.10822012744663347, bias: 0.835660339676208}
      stance_knee: {phi_k_st: -2.6829171852354414, phi_a_st: 0.26917287885198343, dphi_t_st: -0.3685859152536563, dphi_k_st: -2.0125992666911765, bias: 2.3993991743414727}
      swing_knee: {phi_b: -0.5027180700053296, phi_il: 0.13986925944943968, phi_k_st: 0.07000213587117148, phi_k_sw: -0.2561879578317341, phi_a_st: -0.20447019434775318, phi_a_sw: -0.3350134975688293, dphi_b: 0.17154979871537093, dphi_t_st: -0.363598744094608, dphi_il: -0.46193624741273637, dphi_k_sw: -0.3994228520665405, dphi_a_st: 0.12215964966742991, dphi_a_sw: -0.15727862163034254, bias: 0.1292056490624752}
      stance_ankle: {phi_k_sw: -0.9207918483419595, phi_a_st: -3.0127386488129657, phi_a_sw: 0.6447474101323791, dphi_a_st: -0.33225143411752617, dphi_a_sw: 0.9577699887035093, DS: -0.9176097442429832, bias: -0.3231683444740344}
      swing_ankle: {phi_il: -0.09742504365804414, phi_k_st: 0.1358623377163882, phi_a_sw: -0.463939059356653, dphi_t_st: 0.2763046469466166, dphi_a_st: -0.13782131927118002, dphi_a_sw: -0.5670769140814741, DS: -0.390729381720193, bias: 0.06656796473560012}
    init:
      upper_body: {phi_b: -1.3016551454274938, phi_t_st: -0.2599279157680792, phi_il: 0.09301361345263388, phi_k_st: 0.10805114011321579, phi_k_sw: 0.4539432732071677, phi_a_st: -0.007251239796229381, dphi_b: 0.7919671055691653, dphi_il: -0.1737486854662822, dphi_k_sw: 0.10105382339719521, bias: -0.2429314764958997}
      inter_leg: {phi_t_st: 0.11104782386625796, phi_il: -0.23440153304434241, phi_k_st: -0.023392252067490595, phi_k_sw: 0.280269617359827, phi_a_st: 0.016143581571000754, phi_a_sw: -0.15236857395934453, dphi_b: -0.22787664160068696, dphi_il: 0.34714358425942016, dphi_k_sw: 0.33188433880898616, DS: -0.26947752440583067, bias: 0.24434583553371725}
      stance_knee: {phi_k_st: 0.47353129402034333, phi_a_st: 0.07964185391378929, dphi_t_st: 0.26910503773380745, dphi_k_st: 0.15289236727818445, bias: -0.1493113062579271}
      swing_knee: {phi_b: 0.15356842139273, phi_il: -0.1690769450990856, phi_k_st: -0.127241969110315, phi_k_sw: -0.07382015188394289, phi_a_st: 0.1333587101217924, phi_a_sw: 0.2077737258400081, dphi_b: 0.2977477306897193, dphi_t_st: 0.2975261047163846, dphi_il: -0.006362671373166268, dphi_k_sw: -0.4773057448326933, dphi_a_st: -0.332532798796583, dphi_a_sw: -0.1397526712220962, bias: 0.10083741317551351}
      stance_ankle: {phi_k_sw: 0.1761088048710073, phi_a_st: 0.155089125300183, phi_a_sw: 0.28518559786015935, dphi_a_st: -0.6190605545316324, dphi_a_sw: 0.3865732912048743, DS: -0.34947027301832484, bias: 0.7783542490630001}
      swing_ankle: {phi_il: -0.13146992179454928, phi_k_st: -0.0434422022730577, phi_a_sw: -0.2990198759696503, dphi_t_st: 0.015071853364748122, dphi_a_st: -0.1644830749749795, dphi_a_sw: -0.11302952487582647, DS: 0.13294311529249153, bias: -0.02258147093197694}

- generation: 600
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9311612615554555
    learning_rates: {upper_body: 1.0352898319263075, inter_leg: 0.8234745800069129, stance_knee: 1.0364328399173242, swing_knee: 0.4059137991137364, stance_ankle: 0.9912989049921009, swing_ankle: 0.4340220472433727}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7054117647604008, phi_t_st: 0.33626931177326547, phi_il: -0.3970855628696575, phi_k_st: -0.33010718467239014, phi_k_sw: -0.48557687706036545, phi_a_st: 0.35899122117144805, dphi_b: 1.9660079467400149, dphi_il: -0.3334791145991675, dphi_k_sw: 0.5879449348292141, bias: 0.6974510669618091}
      inter_leg: {phi_t_st: -0.7385316844723281, phi_il: -1.5887210719975016, phi_k_st: -0.24915663575615332, phi_k_sw: -0.39101163148591617, phi_a_st: 0.5105769787883735, phi_a_sw: 0.20946081427090918, dphi_b: 0.5436069990407919, dphi_il: -1.4277293688271948, DS: -0.11544014733950822, bias: 0.85434209943634}
      stance_knee: {phi_k_st: -2.705535950385435, phi_a_st: 0.27956322116012705, dphi_t_st: -0.3797216529757215, dphi_k_st: -2.0520854031381983, bias: 2.435418343465644}
      swing_knee: {phi_b: -0.48033986805571116, phi_il: 0.13545305566292756, phi_k_st: 0.055348870016641336, phi_k_sw: -0.24024118085095553, phi_a_st: -0.1542384151634238, phi_a_sw: -0.33896992901023715, dphi_b: 0.19463877551004746, dphi_t_st: -0.35581108010488094, dphi_il: -0.4499368547038537, dphi_k_sw: -0.3795377244842851, dphi_a_st: 0.11637979031096293, dphi_a_sw: -0.15132517049664776, bias: 0.13992872204592066}
      stance_ankle: {phi_k_sw: -0.9121725481134865, phi_a_st: -3.0119963257482527, phi_a_sw: 0.6392574604391913, dphi_a_st: -0.3404385955353433, dphi_a_sw: 1.0037576257087086, DS: -0.9058988573240585, bias: -0.3341763726060907}
      swing_ankle: {phi_il: -0.0835518994022915, phi_k_st: 0.13321052049126814, phi_a_sw: -0.46845208529996746, dphi_t_st: 0.2676434793788691, dphi_a_st: -0.12433328326001107, dphi_a_sw: -0.5639211069260645, DS: -0.3879325869073104, bias: 0.06182014323946117}
    init:
      upper_body: {phi_b: -1.2796367997300864, phi_t_st: -0.22772611810870502, phi_il: 0.10521474636195587, phi_k_st: 0.15137746894434995, phi_k_sw: 0.4641378304690707, phi_a_st: -0.01631469258148725, dphi_b: 0.7585264449493218, dphi_il: -0.1680198465355461, dphi_k_sw: 0.11779708190548602, bias: -0.26365733631565375}
      inter_leg: {phi_t_st: 0.10786536151528776, phi_il: -0.1907871966035815, phi_k_st: -0.014781792394520826, phi_k_sw: 0.275072273481478, phi_a_st: 0.013264832478002687, phi_a_sw: -0.14232655749809603, dphi_b: -0.20665140082192382, dphi_il: 0.3559406860256347, DS: -0.24130690114375117, bias: 0.23040499725969862}
      stance_knee: {phi_k_st: 0.44251808020536676, phi_a_st: 0.08942603064809557, dphi_t_st: 0.2702443820733634, dphi_k_st: 0.1563423995946535, bias: -0.1323040564471674}
      swing_knee: {phi_b: 0.13866038971393252, phi_il: -0.1476547541731154, phi_k_st: -0.1280048305875224, phi_k_sw: -0.07666646109236465, phi_a_st: 0.10051833274477026, phi_a_sw: 0.2120254013998009, dphi_b: 0.29481635533870526, dphi_t_st: 0.30968025680396694, dphi_il: -0.00274994485496365, dphi_k_sw: -0.4979662414851343, dphi_a_st: -0.3186290592304778, dphi_a_sw: -0.15302921206892747, bias: 0.10371032055878147}
      stance_ankle: {phi_k_sw: 0.15048581562274382, phi_a_st: 0.12160131939808881, phi_a_sw: 0.29961503648179416, dphi_a_st: -0.6354867772592002, dphi_a_sw: 0.3586835381423359, DS: -0.3682610557552972, bias: 0.8026973905580312}
      swing_ankle: {phi_il: -0.09105020756147554, phi_k_st: -0.05019475308514597, phi_a_sw: -0.305503155189894, dphi_t_st: 0.021587573046261146, dphi_a_st: -0.1496081206969165, dphi_a_sw: -0.12011664641695084, DS: 0.14142100468175153, bias: -0.04125591162315997}

- generation: 601
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.003993657174889
    learning_rates: {upper_body: 1.060618155724437, inter_leg: 0.8445021475977658, stance_knee: 1.0538383140556509, swing_knee: 0.4434308246266014, stance_ankle: 0.9629956806310589, swing_ankle: 0.41237706321974177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7001236491625331, phi_t_st: 0.3275809986405947, phi_il: -0.3754409801351034, phi_k_st: -0.3117781880333614, phi_k_sw: -0.48552164200248377, phi_a_st: 0.376946213260383, dphi_b: 1.9771696225827986, dphi_il: -0.3601028693192349, dphi_k_sw: 0.6300071750342253, bias: 0.733602948744101}
      inter_leg: {phi_t_st: -0.7185788103414606, phi_il: -1.5756587287052033, phi_k_st: -0.24737523389307595, phi_k_sw: -0.3932480067468082, phi_a_st: 0.5483930594106369, phi_a_sw: 0.16664492792773603, dphi_b: 0.547346155624909, dphi_il: -1.3796385080567202, dphi_k_sw: 0.050345269296036756, DS: -0.1264680928311286, bias: 0.8294609652513344}
      stance_knee: {phi_k_st: -2.718880602361109, phi_a_st: 0.27538937084082904, dphi_t_st: -0.37577526212683604, dphi_k_st: -2.0631538311615802, bias: 2.4016381317433346}
      swing_knee: {phi_b: -0.4789405735509618, phi_il: 0.1406084201104765, phi_k_st: 0.07509128169792918, phi_k_sw: -0.24358843024029372, phi_a_st: -0.1936143315071185, phi_a_sw: -0.3426155816067522, dphi_t_st: -0.36042444213226416, dphi_il: -0.46131163878130343, dphi_k_sw: -0.3868768297040388, dphi_a_st: 0.11620469899467725, dphi_a_sw: -0.1518366046031758, bias: 0.12580992833138271}
      stance_ankle: {phi_k_sw: -0.9288347152882561, phi_a_st: -3.0388618453092597, phi_a_sw: 0.6725385055484279, dphi_a_st: -0.33308762110360085, dphi_a_sw: 0.9978715961964989, DS: -0.9049141132576269, bias: -0.3175115786474843}
      swing_ankle: {phi_il: -0.08825008844246471, phi_k_st: 0.1306437906866366, phi_a_sw: -0.4564211653078181, dphi_t_st: 0.27814998887642634, dphi_a_st: -0.1310270904678205, dphi_a_sw: -0.5688538538839328, DS: -0.4131474505274199, bias: 0.06063808059998738}
    init:
      upper_body: {phi_b: -1.2629415210770265, phi_t_st: -0.23165217703594157, phi_il: 0.0844625828626728, phi_k_st: 0.12207163856336364, phi_k_sw: 0.46113380637738033, phi_a_st: -0.03403422240024817, dphi_b: 0.758478404396292, dphi_il: -0.17323077068583806, dphi_k_sw: 0.1667962482599592, bias: -0.2470941621069017}
      inter_leg: {phi_t_st: 0.10278189403931405, phi_il: -0.21983187832457754, phi_k_st: -0.00841332050984027, phi_k_sw: 0.27500305111237666, phi_a_st: 0.016720172642120355, phi_a_sw: -0.14076923478238682, dphi_b: -0.21851924747791693, dphi_il: 0.3334869568978093, dphi_k_sw: 0.30051315491102654, DS: -0.2564620351741019, bias: 0.23298392683912875}
      stance_knee: {phi_k_st: 0.44596817765757724, phi_a_st: 0.07518156248033572, dphi_t_st: 0.25234993243899323, dphi_k_st: 0.20856249232713486, bias: -0.11026081029022775}
      swing_knee: {phi_b: 0.13426566193687267, phi_il: -0.15838309721109559, phi_k_st: -0.1321748784834988, phi_k_sw: -0.07904473724665878, phi_a_st: 0.13211500638911414, phi_a_sw: 0.19775585878817503, dphi_t_st: 0.30771563454322937, dphi_il: -0.024986110700511346, dphi_k_sw: -0.4817263175666725, dphi_a_st: -0.30992162245201504, dphi_a_sw: -0.1360410809547615, bias: 0.10526097949247756}
      stance_ankle: {phi_k_sw: 0.1614871495332122, phi_a_st: 0.13499560323099957, phi_a_sw: 0.2812747799030006, dphi_a_st: -0.5951205858380404, dphi_a_sw: 0.36969924748348, DS: -0.38005756689650033, bias: 0.8112564817351937}
      swing_ankle: {phi_il: -0.1250017966632148, phi_k_st: -0.03581045906419199, phi_a_sw: -0.2913492923489289, dphi_t_st: 0.012064296260306286, dphi_a_st: -0.1660935469697182, dphi_a_sw: -0.12927029599968315, DS: 0.15698250756155888, bias: -0.0434519337352722}

- generation: 602
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9944875359733603
    learning_rates: {upper_body: 1.0690239081858781, inter_leg: 0.8238136236324032, stance_knee: 1.0339444497973338, swing_knee: 0.42903056861088185, stance_ankle: 0.9590673766874119, swing_ankle: 0.4432988962699201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7089265697982445, phi_t_st: 0.3203862843237053, phi_il: -0.3986751953992355, phi_k_st: -0.36228157833316527, phi_k_sw: -0.4824107746588829, phi_a_st: 0.3675441680982395, dphi_b: 1.9605178321874885, dphi_il: -0.3139459403378886, dphi_k_sw: 0.5904423003047639, bias: 0.6948471470184812}
      inter_leg: {phi_t_st: -0.721923392806824, phi_il: -1.591247988022003, phi_k_st: -0.2500544462002044, phi_k_sw: -0.39155832888221037, phi_a_st: 0.5035432708609339, phi_a_sw: 0.16804743002195216, dphi_b: 0.513921340379172, dphi_il: -1.3677573680109856, dphi_k_sw: 0.04408200671651681, DS: -0.10622830995724523, bias: 0.8391095868874167}
      stance_knee: {phi_k_st: -2.728020318489058, phi_a_st: 0.27138415219291667, dphi_t_st: -0.3570774564327689, dphi_k_st: -2.0935326681596997, bias: 2.409570012411994}
      swing_knee: {phi_b: -0.5108814242957188, phi_il: 0.1599868808399247, phi_k_st: 0.06834741930907395, phi_k_sw: -0.23885008111479622, phi_a_st: -0.19127417597572927, phi_a_sw: -0.33622418080399225, dphi_t_st: -0.37226202264973046, dphi_il: -0.466746728820361, dphi_k_sw: -0.3951726613008869, dphi_a_st: 0.11487305727585738, dphi_a_sw: -0.16976810013386212, bias: 0.13677863105280083}
      stance_ankle: {phi_k_sw: -0.8900891051206095, phi_a_st: -3.023767489045832, phi_a_sw: 0.6159869073196113, dphi_a_st: -0.3309416681396812, dphi_a_sw: 1.000168811533833, DS: -0.9239862784457817, bias: -0.39405563531337034}
      swing_ankle: {phi_il: -0.08572919893766, phi_k_st: 0.13219028583592057, phi_a_sw: -0.46107234791158125, dphi_t_st: 0.27230028878183415, dphi_a_st: -0.13362804928140662, dphi_a_sw: -0.5661671515855287, DS: -0.3997042219245488, bias: 0.06587121245812544}
    init:
      upper_body: {phi_b: -1.2666369590746318, phi_t_st: -0.17750509788609778, phi_il: 0.12445620086074316, phi_k_st: 0.07509845190153928, phi_k_sw: 0.45923488026774795, phi_a_st: -6.283743460554821e-05, dphi_b: 0.7656348033385342, dphi_il: -0.1819860529599935, dphi_k_sw: 0.12646694706042608, bias: -0.24653167769357984}
      inter_leg: {phi_t_st: 0.11680178372648276, phi_il: -0.2003891036947682, phi_k_st: -0.011810863149351274, phi_k_sw: 0.271737411929069, phi_a_st: 0.008774061845300201, phi_a_sw: -0.14907725385605491, dphi_b: -0.21525504436979015, dphi_il: 0.35035088313808416, dphi_k_sw: 0.3042282932333695, DS: -0.23965702579680287, bias: 0.22604518393996045}
      stance_knee: {phi_k_st: 0.47654367894135446, phi_a_st: 0.08224767655524456, dphi_t_st: 0.25565622569047614, dphi_k_st: 0.15267013385684283, bias: -0.14349626937900697}
      swing_knee: {phi_b: 0.1633197873043311, phi_il: -0.15776879097915633, phi_k_st: -0.1288065441254715, phi_k_sw: -0.07393346404647212, phi_a_st: 0.12884328620038824, phi_a_sw: 0.20461430844992975, dphi_t_st: 0.3137232450087224, dphi_il: -0.021319433278432835, dphi_k_sw: -0.4780259495546146, dphi_a_st: -0.3343177149811801, dphi_a_sw: -0.13390953322007645, bias: 0.11005907052041278}
      stance_ankle: {phi_k_sw: 0.15399154191114628, phi_a_st: 0.12722361633118573, phi_a_sw: 0.281572086224038, dphi_a_st: -0.5975931537492634, dphi_a_sw: 0.36633063014198214, DS: -0.35267576486041774, bias: 0.785072514025686}
      swing_ankle: {phi_il: -0.09071511869069945, phi_k_st: -0.05454884951069299, phi_a_sw: -0.2965894370717644, dphi_t_st: -0.002881959850802942, dphi_a_st: -0.16626896850039505, dphi_a_sw: -0.12854545226046682, DS: 0.14060445441708574, bias: -0.03300374974412951}

- generation: 603
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9358747372105786
    learning_rates: {upper_body: 1.0512671915547942, inter_leg: 0.7646427674201852, stance_knee: 1.0109749899674176, swing_knee: 0.4412668724631273, stance_ankle: 0.9132513210438337, swing_ankle: 0.4210464850533529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7351149118892648, phi_t_st: 0.34125610314669513, phi_il: -0.4225307813627816, phi_k_st: -0.3234332428721689, phi_k_sw: -0.4664543253965787, phi_a_st: 0.4085843940912521, dphi_b: 1.9222574962208308, dphi_il: -0.3499865199550297, dphi_k_sw: 0.5934846355876335, bias: 0.6895065859664449}
      inter_leg: {phi_t_st: -0.7412675403718336, phi_il: -1.5756913328329067, phi_k_st: -0.2518929963644298, phi_k_sw: -0.40030687115934116, phi_a_st: 0.5444439922166425, phi_a_sw: 0.19439086679638184, dphi_b: 0.5346988331252399, dphi_il: -1.3960279525448394, DS: -0.11440405967842197, bias: 0.8535317092801872}
      stance_knee: {phi_k_st: -2.7134064955528823, phi_a_st: 0.3011273707497762, dphi_t_st: -0.3611590370218761, dphi_k_st: -2.054947845810883, bias: 2.426895393346983}
      swing_knee: {phi_b: -0.482648156994509, phi_il: 0.1408488185661516, phi_k_st: 0.06633981655789682, phi_k_sw: -0.23982992504965442, phi_a_st: -0.1973280173280428, phi_a_sw: -0.33926475205880013, dphi_b: 0.1914485226876242, dphi_t_st: -0.37342169459992414, dphi_il: -0.466515522727163, dphi_k_sw: -0.3767186911924522, dphi_a_st: 0.11846018040561639, dphi_a_sw: -0.15007150237360056, bias: 0.13391744416467138}
      stance_ankle: {phi_k_sw: -0.9295296981227643, phi_a_st: -2.986942272408574, phi_a_sw: 0.6402733815576894, dphi_a_st: -0.3182258781876953, dphi_a_sw: 0.9955260770116601, DS: -0.9634414540250753, bias: -0.40483091613042405}
      swing_ankle: {phi_il: -0.08215363699451748, phi_k_st: 0.12891328632023144, phi_a_sw: -0.4583256598814899, dphi_t_st: 0.26519746106209213, dphi_a_st: -0.10902057909853677, dphi_a_sw: -0.5758511819621164, DS: -0.39061382839253433, bias: 0.06230898787001208}
    init:
      upper_body: {phi_b: -1.2935847508320526, phi_t_st: -0.2094461195352298, phi_il: 0.10417107281000888, phi_k_st: 0.15142633153721033, phi_k_sw: 0.43073554104296874, phi_a_st: 0.033227171324145474, dphi_b: 0.7727294342654727, dphi_il: -0.16488985317647237, dphi_k_sw: 0.11623375164984098, bias: -0.25476472345463563}
      inter_leg: {phi_t_st: 0.11496170273754855, phi_il: -0.21899280789275283, phi_k_st: -0.014372511870608666, phi_k_sw: 0.25984612202561225, phi_a_st: 0.015636619767402535, phi_a_sw: -0.15378962799476673, dphi_b: -0.2420168657958757, dphi_il: 0.31313007574757823, DS: -0.23778423226679496, bias: 0.24216339793318337}
      stance_knee: {phi_k_st: 0.4341309280608328, phi_a_st: 0.10410494490473017, dphi_t_st: 0.28254181470360507, dphi_k_st: 0.12618339970556183, bias: -0.13782603683378658}
      swing_knee: {phi_b: 0.13656241911046021, phi_il: -0.14869269913671634, phi_k_st: -0.12147605233711099, phi_k_sw: -0.08111427935513874, phi_a_st: 0.13626898516237948, phi_a_sw: 0.20628970770153077, dphi_b: 0.2915009411158896, dphi_t_st: 0.3153376155812318, dphi_il: -0.03600349573469728, dphi_k_sw: -0.4979814999719254, dphi_a_st: -0.3401102221375085, dphi_a_sw: -0.1550490832425015, bias: 0.10217366944635596}
      stance_ankle: {phi_k_sw: 0.17071601494959393, phi_a_st: 0.15320018022247378, phi_a_sw: 0.3017321055400653, dphi_a_st: -0.6231070136872959, dphi_a_sw: 0.3674809634630499, DS: -0.36312957934176304, bias: 0.765695491818669}
      swing_ankle: {phi_il: -0.09192484014794901, phi_k_st: -0.05123561500119877, phi_a_sw: -0.2905523612686769, dphi_t_st: 0.023296428061613753, dphi_a_st: -0.14552574783972366, dphi_a_sw: -0.11590830563666663, DS: 0.14073070101748186, bias: -0.04542440370255667}

- generation: 604
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9049635044324671
    learning_rates: {upper_body: 1.0868371408183992, inter_leg: 0.7646600840324762, stance_knee: 1.0134677095556808, swing_knee: 0.44770365380236815, stance_ankle: 0.9284818721681024, swing_ankle: 0.4050090553800935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.703749043808844, phi_t_st: 0.30669462970097683, phi_il: -0.3847527053883856, phi_k_st: -0.30245701558917215, phi_k_sw: -0.4880486216214393, phi_a_st: 0.40699296475563324, dphi_b: 1.9740578716489434, dphi_il: -0.3364600169825166, dphi_k_sw: 0.62380272978455, bias: 0.6816246626577146}
      inter_leg: {phi_t_st: -0.7098163826845306, phi_il: -1.5871986935341773, phi_k_st: -0.25459297080238313, phi_k_sw: -0.37048626002746293, phi_a_st: 0.5282193830775325, phi_a_sw: 0.20044814165514502, dphi_b: 0.5348690053335499, dphi_il: -1.4298173521310789, dphi_k_sw: 0.06724869248036963, DS: -0.11476084897855746, bias: 0.8483990224421495}
      stance_knee: {phi_k_st: -2.7250552780953683, phi_a_st: 0.28108038051362794, dphi_t_st: -0.38402135806496857, dphi_k_st: -2.0454326121027115, bias: 2.43775651180398}
      swing_knee: {phi_b: -0.4793380802332556, phi_il: 0.14139365790430705, phi_k_st: 0.05754204915178957, phi_k_sw: -0.2505554862801896, phi_a_st: -0.20221094462412892, phi_a_sw: -0.3293994645001659, dphi_t_st: -0.3557208581877479, dphi_il: -0.46832397931255587, dphi_k_sw: -0.4046336086103426, dphi_a_st: 0.1256371987104642, dphi_a_sw: -0.1387657862831719, bias: 0.13705561017967174}
      stance_ankle: {phi_k_sw: -0.904432273462288, phi_a_st: -3.0018517492826153, phi_a_sw: 0.6585246868812096, dphi_a_st: -0.32908415610599945, dphi_a_sw: 1.0084799106203646, DS: -0.9659238050466916, bias: -0.3254185785122724}
      swing_ankle: {phi_il: -0.08046597432760451, phi_k_st: 0.1298478166118777, phi_a_sw: -0.46925932076114196, dphi_t_st: 0.2638823302812746, dphi_a_st: -0.11143126457433462, dphi_a_sw: -0.5631402790848392, DS: -0.4089197477931125, bias: 0.06524152110004089}
    init:
      upper_body: {phi_b: -1.2727080324694657, phi_t_st: -0.17117107350344576, phi_il: 0.09799749169347616, phi_k_st: 0.12067051094793374, phi_k_sw: 0.4631538149047857, phi_a_st: 0.010994329073132915, dphi_b: 0.7601157318996195, dphi_il: -0.1736199335460255, dphi_k_sw: 0.16896830101084173, bias: -0.2680298505175003}
      inter_leg: {phi_t_st: 0.10042011778799205, phi_il: -0.2110617079977316, phi_k_st: -0.013203461694003025, phi_k_sw: 0.2816346939113349, phi_a_st: 0.0369747850944176, phi_a_sw: -0.1350953244938675, dphi_b: -0.23029200811294648, dphi_il: 0.35074069220389453, dphi_k_sw: 0.2888792028620788, DS: -0.23449456163915355, bias: 0.22278736157677592}
      stance_knee: {phi_k_st: 0.4483730539998289, phi_a_st: 0.08773539986526624, dphi_t_st: 0.27355480948984073, dphi_k_st: 0.14338187403418864, bias: -0.11888452916249496}
      swing_knee: {phi_b: 0.13536782407411485, phi_il: -0.1628072292931721, phi_k_st: -0.13036562630328377, phi_k_sw: -0.07386794635517031, phi_a_st: 0.13556418860196057, phi_a_sw: 0.2048651771677599, dphi_t_st: 0.3086187860510235, dphi_il: -0.0315653136643766, dphi_k_sw: -0.48181880936927857, dphi_a_st: -0.33999605936587646, dphi_a_sw: -0.1361580866145049, bias: 0.10548663921141622}
      stance_ankle: {phi_k_sw: 0.15757791872337154, phi_a_st: 0.1320852559063409, phi_a_sw: 0.30198966580390857, dphi_a_st: -0.5900426188589648, dphi_a_sw: 0.3916007221434152, DS: -0.3441480060212411, bias: 0.8214427271871915}
      swing_ankle: {phi_il: -0.10807754532940488, phi_k_st: -0.049369844905974666, phi_a_sw: -0.2942007332350564, dphi_t_st: 0.03187624772085758, dphi_a_st: -0.1358414575204938, dphi_a_sw: -0.12104943027404524, DS: 0.14772621728987184, bias: -0.037556837446888744}

- generation: 605
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9169707466028756
    learning_rates: {upper_body: 1.0860307610748567, inter_leg: 0.771014840167253, stance_knee: 1.0149272450248408, swing_knee: 0.4579278007040871, stance_ankle: 0.9294347374589041, swing_ankle: 0.4009344939115519}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7093698386075584, phi_t_st: 0.30761062179279414, phi_il: -0.38716985799399023, phi_k_st: -0.2956966743884518, phi_k_sw: -0.49865950323324326, phi_a_st: 0.407350965056511, dphi_b: 1.9717236409876067, dphi_il: -0.34488233000879903, dphi_k_sw: 0.6205532047837419, bias: 0.6822823423360107}
      inter_leg: {phi_t_st: -0.7157529027109444, phi_il: -1.5784696631114474, phi_k_st: -0.2555935046178221, phi_k_sw: -0.3724423850476994, phi_a_st: 0.5307155278221423, phi_a_sw: 0.20735924009933632, dphi_b: 0.5332924215582951, dphi_il: -1.428928066745909, dphi_k_sw: 0.06578445324183224, DS: -0.11890348699113604, bias: 0.8488748708553004}
      stance_knee: {phi_k_st: -2.724255177473896, phi_a_st: 0.27656896482933346, dphi_t_st: -0.3824995410834213, dphi_k_st: -2.052071744865986, bias: 2.435544847265306}
      swing_knee: {phi_b: -0.4863076285096777, phi_il: 0.13976562072701906, phi_k_st: 0.06129585202033186, phi_k_sw: -0.2484855765136228, phi_a_st: -0.2026371449167345, phi_a_sw: -0.3286327318551087, dphi_t_st: -0.3563438933347962, dphi_il: -0.4680808693938538, dphi_k_sw: -0.4046863279528252, dphi_a_st: 0.12488181994514536, dphi_a_sw: -0.1407604564470657, bias: 0.13855576919105766}
      stance_ankle: {phi_k_sw: -0.9047201872403206, phi_a_st: -3.005705945565256, phi_a_sw: 0.6611337104938771, dphi_a_st: -0.32760153719019625, dphi_a_sw: 1.017083893901908, DS: -0.9631756069194407, bias: -0.3278521962115285}
      swing_ankle: {phi_il: -0.0778416343691095, phi_k_st: 0.12912876683968325, phi_a_sw: -0.46976910645868153, dphi_t_st: 0.26163839498353564, dphi_a_st: -0.10928328858497585, dphi_a_sw: -0.5626912041417806, DS: -0.4060466955720991, bias: 0.06568741830400061}
    init:
      upper_body: {phi_b: -1.2674337755978582, phi_t_st: -0.1728996228532765, phi_il: 0.09377569613657417, phi_k_st: 0.11770476550213685, phi_k_sw: 0.45612175955426887, phi_a_st: 0.01160161496021775, dphi_b: 0.7573569355385439, dphi_il: -0.16954290215425102, dphi_k_sw: 0.16340560367077747, bias: -0.2716063243802273}
      inter_leg: {phi_t_st: 0.09875107424453562, phi_il: -0.2091287207126681, phi_k_st: -0.010437882592816977, phi_k_sw: 0.27506424395631923, phi_a_st: 0.03719432357258908, phi_a_sw: -0.13311305697215917, dphi_b: -0.22777460454049997, dphi_il: 0.35296751577458246, dphi_k_sw: 0.29043947568460626, DS: -0.22902462661130893, bias: 0.22124114109766815}
      stance_knee: {phi_k_st: 0.44493556885302843, phi_a_st: 0.09057219209847095, dphi_t_st: 0.2712799064185733, dphi_k_st: 0.1479125919043614, bias: -0.11273105230156309}
      swing_knee: {phi_b: 0.13125788214717332, phi_il: -0.16144995308288887, phi_k_st: -0.12926337999486653, phi_k_sw: -0.07539041682673342, phi_a_st: 0.13374690992498495, phi_a_sw: 0.2034859044088591, dphi_t_st: 0.31117628903267114, dphi_il: -0.024476020508526264, dphi_k_sw: -0.4849357399055884, dphi_a_st: -0.3396555077923732, dphi_a_sw: -0.13229736420601695, bias: 0.1017223741551842}
      stance_ankle: {phi_k_sw: 0.16197881054764202, phi_a_st: 0.1295345250861204, phi_a_sw: 0.29985240890820214, dphi_a_st: -0.5839264105652291, dphi_a_sw: 0.3953907118397672, DS: -0.34447481919067224, bias: 0.8248285289461605}
      swing_ankle: {phi_il: -0.10706639430681673, phi_k_st: -0.0511967783088022, phi_a_sw: -0.2933013617201286, dphi_t_st: 0.03544282190580325, dphi_a_st: -0.1377802191578007, dphi_a_sw: -0.11935704252874571, DS: 0.14513485480031554, bias: -0.036864807072004076}

- generation: 606
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9115886114008871
    learning_rates: {upper_body: 1.0374888551526162, inter_leg: 0.825749248406756, stance_knee: 1.0330682126799402, swing_knee: 0.46161070005381516, stance_ankle: 0.9065154610176656, swing_ankle: 0.44286535895576046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7030028727329465, phi_t_st: 0.3387199495532897, phi_il: -0.3973105471042849, phi_k_st: -0.285639797608888, phi_k_sw: -0.48473536283329405, phi_a_st: 0.42758937369206074, dphi_b: 1.9433420540074442, dphi_il: -0.3765815439797188, dphi_k_sw: 0.6157193719253239, bias: 0.7112521323652651}
      inter_leg: {phi_t_st: -0.745570313376943, phi_il: -1.597236459494749, phi_k_st: -0.239294921896736, phi_k_sw: -0.3817660680442799, phi_a_st: 0.5546863891822384, phi_a_sw: 0.1718622840163951, dphi_b: 0.5359063034411523, dphi_il: -1.3709889966230426, DS: -0.10625698271155049, bias: 0.8555267097576343}
      stance_knee: {phi_k_st: -2.698546912485307, phi_a_st: 0.2621793651076379, dphi_t_st: -0.3605003804709077, dphi_k_st: -2.041628406859917, bias: 2.403922014883797}
      swing_knee: {phi_b: -0.484356764836929, phi_il: 0.1393273093626137, phi_k_st: 0.055570571026409, phi_k_sw: -0.2387424189721446, phi_a_st: -0.16082622927262297, phi_a_sw: -0.32944784637334307, dphi_b: 0.1872552830440868, dphi_t_st: -0.3460418185056796, dphi_il: -0.4555860540813525, dphi_k_sw: -0.3811133754825875, dphi_a_st: 0.12062459605605494, dphi_a_sw: -0.14739537516779266, bias: 0.13820914162383305}
      stance_ankle: {phi_k_sw: -0.9305258932049523, phi_a_st: -2.993028109196027, phi_a_sw: 0.6359656072052119, dphi_a_st: -0.3228239529361478, dphi_a_sw: 1.0051992193212915, DS: -0.968287278517969, bias: -0.30359142037369363}
      swing_ankle: {phi_il: -0.07750902682531656, phi_k_st: 0.1455973712025959, phi_a_sw: -0.44936435150938886, dphi_t_st: 0.2658923071283133, dphi_a_st: -0.10373940728750489, dphi_a_sw: -0.567439124930892, DS: -0.4068446321291423, bias: 0.050651509486161005}
    init:
      upper_body: {phi_b: -1.2593841871394114, phi_t_st: -0.23621108416959838, phi_il: 0.10840832565584378, phi_k_st: 0.11257194980932494, phi_k_sw: 0.4459846309244199, phi_a_st: 0.025213686038069887, dphi_b: 0.7793349697980542, dphi_il: -0.14744274549830472, dphi_k_sw: 0.15760616126382057, bias: -0.22484348854349992}
      inter_leg: {phi_t_st: 0.10788386799449388, phi_il: -0.19243900653473256, phi_k_st: -0.002839510499411396, phi_k_sw: 0.2547969012446471, phi_a_st: 0.009000367475302687, phi_a_sw: -0.16703664847353608, dphi_b: -0.21981831873194568, dphi_il: 0.329276790912926, DS: -0.2357882599979396, bias: 0.20585733842327886}
      stance_knee: {phi_k_st: 0.44808921863807727, phi_a_st: 0.07389395325584733, dphi_t_st: 0.291597853803946, dphi_k_st: 0.10961732092456317, bias: -0.15495365677143416}
      swing_knee: {phi_b: 0.13503128677741755, phi_il: -0.1680507419683874, phi_k_st: -0.12776602170437967, phi_k_sw: -0.07412646984394551, phi_a_st: 0.10902827891214395, phi_a_sw: 0.2020124321786908, dphi_b: 0.3017663525632095, dphi_t_st: 0.31758203931949647, dphi_il: -0.005938252502344291, dphi_k_sw: -0.49467123186511713, dphi_a_st: -0.33960702214112415, dphi_a_sw: -0.14577254638667173, bias: 0.09754570593435197}
      stance_ankle: {phi_k_sw: 0.14634199026180045, phi_a_st: 0.14471102493495547, phi_a_sw: 0.30074902905812434, dphi_a_st: -0.6249288264872938, dphi_a_sw: 0.3596153391550617, DS: -0.35948770993972745, bias: 0.7748656338992913}
      swing_ankle: {phi_il: -0.09352791415256309, phi_k_st: -0.02947394052553969, phi_a_sw: -0.2943778795680498, dphi_t_st: 0.02546258825173354, dphi_a_st: -0.14428710427878993, dphi_a_sw: -0.13133103017035508, DS: 0.1369070295848285, bias: -0.037594888844037215}

- generation: 607
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9203922260919858
    learning_rates: {upper_body: 1.0487706544224682, inter_leg: 0.8241073511239964, stance_knee: 1.03547828019028, swing_knee: 0.4403998396555456, stance_ankle: 0.9964940006400458, swing_ankle: 0.42921689319824985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7236351478693592, phi_t_st: 0.3354725881807944, phi_il: -0.34898292938210534, phi_k_st: -0.3156861024646972, phi_k_sw: -0.49007705445101324, phi_a_st: 0.39607811820026684, dphi_b: 1.9214451737058458, dphi_il: -0.33301135297487594, dphi_k_sw: 0.5784101646712964, bias: 0.6918094465194665}
      inter_leg: {phi_t_st: -0.7158077515625348, phi_il: -1.5692203183404254, phi_k_st: -0.23957570404734252, phi_k_sw: -0.39807492846865344, phi_a_st: 0.5443731178426102, phi_a_sw: 0.1769559005607175, dphi_b: 0.555407647836854, dphi_il: -1.3882066596064917, DS: -0.10249806791296623, bias: 0.8550398090927716}
      stance_knee: {phi_k_st: -2.708537750769074, phi_a_st: 0.2569152575905729, dphi_t_st: -0.3880265542717256, dphi_k_st: -2.0437828986431796, bias: 2.4042913279096534}
      swing_knee: {phi_b: -0.4824200708418841, phi_il: 0.13454372360832736, phi_k_st: 0.06398556676042914, phi_k_sw: -0.2528146115012066, phi_a_st: -0.19312662990099785, phi_a_sw: -0.327804390026409, dphi_b: 0.19176012315152388, dphi_t_st: -0.36574540509362713, dphi_il: -0.4592367609274102, dphi_k_sw: -0.37215429278243667, dphi_a_st: 0.11574366264392985, dphi_a_sw: -0.14658742529703206, bias: 0.1305499214288142}
      stance_ankle: {phi_k_sw: -0.9340500846563126, phi_a_st: -3.0297005733871556, phi_a_sw: 0.6320687127363361, dphi_a_st: -0.33684504312248087, dphi_a_sw: 0.990397581903851, DS: -0.9750173478144558, bias: -0.39786518614610356}
      swing_ankle: {phi_il: -0.08731069886804044, phi_k_st: 0.1442196694858097, phi_a_sw: -0.4661228400227769, dphi_t_st: 0.27337775108078555, dphi_a_st: -0.11068224384982839, dphi_a_sw: -0.5712214953103192, DS: -0.41722110128474477, bias: 0.04733285086746135}
    init:
      upper_body: {phi_b: -1.2856161435533093, phi_t_st: -0.2121185716793142, phi_il: 0.08923954292980157, phi_k_st: 0.138763452413717, phi_k_sw: 0.45082238982606254, phi_a_st: 0.02702728707367236, dphi_b: 0.7604926021704261, dphi_il: -0.17273115287009091, dphi_k_sw: 0.11022572579678099, bias: -0.2685901043143948}
      inter_leg: {phi_t_st: 0.11998101613633262, phi_il: -0.21287663149179983, phi_k_st: -0.008547042184887294, phi_k_sw: 0.26271422785774956, phi_a_st: 0.011584799145108666, phi_a_sw: -0.14508867773241207, dphi_b: -0.22120692181498167, dphi_il: 0.30745412132681854, DS: -0.262899495297267, bias: 0.2433515295386357}
      stance_knee: {phi_k_st: 0.4552995424067482, phi_a_st: 0.07286503258962769, dphi_t_st: 0.26480809617241646, dphi_k_st: 0.10912701109312915, bias: -0.15392793340026617}
      swing_knee: {phi_b: 0.13522848248081645, phi_il: -0.1542089765696651, phi_k_st: -0.12204568010762315, phi_k_sw: -0.07490431575415879, phi_a_st: 0.12736190621208687, phi_a_sw: 0.20460647774923946, dphi_b: 0.2875390715256452, dphi_t_st: 0.30948519366099264, dphi_il: -0.009143105279684104, dphi_k_sw: -0.48950392266004694, dphi_a_st: -0.34130123936170037, dphi_a_sw: -0.16357967740606102, bias: 0.11125892030428122}
      stance_ankle: {phi_k_sw: 0.16138538312010645, phi_a_st: 0.12020073510757029, phi_a_sw: 0.28912142389652357, dphi_a_st: -0.610048162053196, dphi_a_sw: 0.3972630091993769, DS: -0.34406693425924484, bias: 0.7591778914473072}
      swing_ankle: {phi_il: -0.09535511183054035, phi_k_st: -0.03208744730186527, phi_a_sw: -0.30213786716245167, dphi_t_st: 0.02586098399548273, dphi_a_st: -0.14519725303000655, dphi_a_sw: -0.1264926114216389, DS: 0.15673776840519776, bias: -0.03929277931787668}

- generation: 608
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9234635201271642
    learning_rates: {upper_body: 1.067943905680662, inter_leg: 0.8292280157507902, stance_knee: 1.0398107541279245, swing_knee: 0.44538556219138553, stance_ankle: 1.005444268461323, swing_ankle: 0.428870516617181}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7236644168954245, phi_t_st: 0.329641219222919, phi_il: -0.3555677507080062, phi_k_st: -0.3411607569094692, phi_k_sw: -0.46872790524234537, phi_a_st: 0.4084784899932709, dphi_b: 1.9229960336364984, dphi_il: -0.3278789015127145, dphi_k_sw: 0.5829546419285284, bias: 0.7116058072289662}
      inter_leg: {phi_t_st: -0.717368453076562, phi_il: -1.5717734912960986, phi_k_st: -0.24216533560711034, phi_k_sw: -0.40546391070609217, phi_a_st: 0.5344831499449185, phi_a_sw: 0.18059030604576626, dphi_b: 0.5534412183657118, dphi_il: -1.4246723855514654, dphi_k_sw: 0.06423585804598711, DS: -0.10351408978709435, bias: 0.8515269222368951}
      stance_knee: {phi_k_st: -2.707612247869793, phi_a_st: 0.23660195292415892, dphi_t_st: -0.39567346619236277, dphi_k_st: -2.1071168004368532, bias: 2.404928777037323}
      swing_knee: {phi_b: -0.4829005082161239, phi_il: 0.13440403307384752, phi_k_st: 0.057697740957440104, phi_k_sw: -0.24464413241428465, phi_a_st: -0.18805793163660536, phi_a_sw: -0.32697734685308955, dphi_t_st: -0.3662826014974848, dphi_il: -0.4679629327697124, dphi_k_sw: -0.3743331516960538, dphi_a_st: 0.11577931454319824, dphi_a_sw: -0.14393889438448126, bias: 0.12987146193760904}
      stance_ankle: {phi_k_sw: -0.9193513498887687, phi_a_st: -3.041163968288074, phi_a_sw: 0.6336052998642425, dphi_a_st: -0.340771354819504, dphi_a_sw: 1.0004077128964812, DS: -0.9662687015488559, bias: -0.3386759885521522}
      swing_ankle: {phi_il: -0.08781902338166017, phi_k_st: 0.12284395143754862, phi_a_sw: -0.46645851825218976, dphi_t_st: 0.2707653608343921, dphi_a_st: -0.11294401475712124, dphi_a_sw: -0.5524981065800689, DS: -0.41615702783079034, bias: 0.0632434677680187}
    init:
      upper_body: {phi_b: -1.2831284392370446, phi_t_st: -0.22246670783486472, phi_il: 0.08542040709068632, phi_k_st: 0.07978500494607141, phi_k_sw: 0.4453032524289526, phi_a_st: 0.016370241008794438, dphi_b: 0.7638686487222561, dphi_il: -0.17521396545750922, dphi_k_sw: 0.10733488802856718, bias: -0.2503729181539323}
      inter_leg: {phi_t_st: 0.11657592829208031, phi_il: -0.21695708879523248, phi_k_st: -0.009038238466734882, phi_k_sw: 0.21403813711139938, phi_a_st: 0.00688202077321039, phi_a_sw: -0.13743794083363667, dphi_b: -0.22240269556562517, dphi_il: 0.34452749543753874, dphi_k_sw: 0.29538450510310815, DS: -0.2674852481854668, bias: 0.24156902327528842}
      stance_knee: {phi_k_st: 0.4628268544284142, phi_a_st: 0.09358162045606352, dphi_t_st: 0.27304523381132384, dphi_k_st: 0.14999701646547317, bias: -0.13860739803818206}
      swing_knee: {phi_b: 0.13594986567798303, phi_il: -0.15129086431208527, phi_k_st: -0.11280094622445597, phi_k_sw: -0.08229749255172845, phi_a_st: 0.12381582412175543, phi_a_sw: 0.2071923075857288, dphi_t_st: 0.30852173870399907, dphi_il: -0.02087682657948897, dphi_k_sw: -0.488854941425731, dphi_a_st: -0.32364867222112575, dphi_a_sw: -0.1659305828709136, bias: 0.11015283033760839}
      stance_ankle: {phi_k_sw: 0.15974181046459437, phi_a_st: 0.12116198300801502, phi_a_sw: 0.2952270903320098, dphi_a_st: -0.6148360488672053, dphi_a_sw: 0.395902061020226, DS: -0.3569230407533302, bias: 0.7754841863861395}
      swing_ankle: {phi_il: -0.09417974919369236, phi_k_st: -0.036978025696808435, phi_a_sw: -0.29814431422742144, dphi_t_st: 0.025990385332024208, dphi_a_st: -0.1464296771318873, dphi_a_sw: -0.1180201656126428, DS: 0.15908577969142743, bias: -0.023912567477687163}

- generation: 609
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9814713143005226
    learning_rates: {upper_body: 1.0403819236850758, inter_leg: 0.8268227656050693, stance_knee: 1.027727948545547, swing_knee: 0.46608473117761295, stance_ankle: 0.9623574498901029, swing_ankle: 0.4424759813797732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7381041342642005, phi_t_st: 0.35944248444569715, phi_il: -0.39549041194657714, phi_k_st: -0.266477003659081, phi_k_sw: -0.48954798982753, phi_a_st: 0.41787046904070596, dphi_b: 1.9294085924793825, dphi_il: -0.31298857063315344, dphi_k_sw: 0.6134166327515579, bias: 0.7070271678550213}
      inter_leg: {phi_t_st: -0.7358166006337922, phi_il: -1.5945771509190614, phi_k_st: -0.2417116492516852, phi_k_sw: -0.37754659962553, phi_a_st: 0.560578900079326, phi_a_sw: 0.19548420204871944, dphi_b: 0.5326376861468718, dphi_il: -1.3707125841264385, DS: -0.10609727977133121, bias: 0.8461095905781252}
      stance_knee: {phi_k_st: -2.704947193464152, phi_a_st: 0.28827500728622035, dphi_t_st: -0.35802965827393, dphi_k_st: -2.0364103180380138, bias: 2.4132595913588792}
      swing_knee: {phi_b: -0.4842003499043846, phi_il: 0.1432337731596572, phi_k_st: 0.05277690730170504, phi_k_sw: -0.23579491310673523, phi_a_st: -0.16275576367449565, phi_a_sw: -0.3308392953521817, dphi_b: 0.18604016834371864, dphi_t_st: -0.3436513528559027, dphi_il: -0.44840119435269443, dphi_k_sw: -0.3846328215409445, dphi_a_st: 0.12075519509174551, dphi_a_sw: -0.15335730144521234, bias: 0.13086377011666803}
      stance_ankle: {phi_k_sw: -0.9307294297466728, phi_a_st: -3.001806585013032, phi_a_sw: 0.6359526746171854, dphi_a_st: -0.32931954491321636, dphi_a_sw: 1.0046880829082274, DS: -0.9665996491992341, bias: -0.306853711769209}
      swing_ankle: {phi_il: -0.07937069579824971, phi_k_st: 0.13800368339043054, phi_a_sw: -0.4647185299012177, dphi_t_st: 0.25858395784012833, dphi_a_st: -0.10685462556584727, dphi_a_sw: -0.5646035585584062, DS: -0.4089952998748212, bias: 0.049989591799942744}
    init:
      upper_body: {phi_b: -1.3087412951724848, phi_t_st: -0.24537447486920244, phi_il: 0.08522981020911849, phi_k_st: 0.14408435104632852, phi_k_sw: 0.4333946780617044, phi_a_st: 0.015173413563360962, dphi_b: 0.7790610904077225, dphi_il: -0.18725614258440584, dphi_k_sw: 0.1611522473962377, bias: -0.22977164092301056}
      inter_leg: {phi_t_st: 0.11194968335573598, phi_il: -0.19174077351968835, phi_k_st: -0.01237504772343736, phi_k_sw: 0.25503826365844234, phi_a_st: 0.0022786094720551567, phi_a_sw: -0.15118835511983664, dphi_b: -0.21711196959977302, dphi_il: 0.3255528121046696, DS: -0.23957636310096853, bias: 0.22293347926310414}
      stance_knee: {phi_k_st: 0.45552521225909326, phi_a_st: 0.08258164866675756, dphi_t_st: 0.28286970146026896, dphi_k_st: 0.09913762125603238, bias: -0.15889201328404307}
      swing_knee: {phi_b: 0.1373510983436271, phi_il: -0.16190829824719064, phi_k_st: -0.1291728194028173, phi_k_sw: -0.07508068004071906, phi_a_st: 0.11269572626289119, phi_a_sw: 0.2068735687336653, dphi_b: 0.308385432601287, dphi_t_st: 0.3164440413463277, dphi_il: 0.0014986792215974736, dphi_k_sw: -0.5002595519066846, dphi_a_st: -0.33305827820628303, dphi_a_sw: -0.14271603551466333, bias: 0.10525447829869153}
      stance_ankle: {phi_k_sw: 0.1420902456604384, phi_a_st: 0.1527915580598536, phi_a_sw: 0.29920015315924625, dphi_a_st: -0.6229814554431133, dphi_a_sw: 0.3696506839777189, DS: -0.3650950111856664, bias: 0.7737854089503376}
      swing_ankle: {phi_il: -0.09499342724228313, phi_k_st: -0.03218292406531538, phi_a_sw: -0.28913939770877534, dphi_t_st: 0.03024188890919623, dphi_a_st: -0.14814181296755113, dphi_a_sw: -0.1324616765285923, DS: 0.13638922967647876, bias: -0.03807405035215621}

- generation: 610
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9814713143005226
    learning_rates: {upper_body: 1.0403819236850758, inter_leg: 0.8268227656050693, stance_knee: 1.027727948545547, swing_knee: 0.46608473117761295, stance_ankle: 0.9623574498901029, swing_ankle: 0.4424759813797732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7381041342642005, phi_t_st: 0.35944248444569715, phi_il: -0.39549041194657714, phi_k_st: -0.266477003659081, phi_k_sw: -0.48954798982753, phi_a_st: 0.41787046904070596, dphi_b: 1.9294085924793825, dphi_il: -0.31298857063315344, dphi_k_sw: 0.6134166327515579, bias: 0.7070271678550213}
      inter_leg: {phi_t_st: -0.7358166006337922, phi_il: -1.5945771509190614, phi_k_st: -0.2417116492516852, phi_k_sw: -0.37754659962553, phi_a_st: 0.560578900079326, phi_a_sw: 0.19548420204871944, dphi_b: 0.5326376861468718, dphi_il: -1.3707125841264385, DS: -0.10609727977133121, bias: 0.8461095905781252}
      stance_knee: {phi_k_st: -2.704947193464152, phi_a_st: 0.28827500728622035, dphi_t_st: -0.35802965827393, dphi_k_st: -2.0364103180380138, bias: 2.4132595913588792}
      swing_knee: {phi_b: -0.4842003499043846, phi_il: 0.1432337731596572, phi_k_st: 0.05277690730170504, phi_k_sw: -0.23579491310673523, phi_a_st: -0.16275576367449565, phi_a_sw: -0.3308392953521817, dphi_b: 0.18604016834371864, dphi_t_st: -0.3436513528559027, dphi_il: -0.44840119435269443, dphi_k_sw: -0.3846328215409445, dphi_a_st: 0.12075519509174551, dphi_a_sw: -0.15335730144521234, bias: 0.13086377011666803}
      stance_ankle: {phi_k_sw: -0.9307294297466728, phi_a_st: -3.001806585013032, phi_a_sw: 0.6359526746171854, dphi_a_st: -0.32931954491321636, dphi_a_sw: 1.0046880829082274, DS: -0.9665996491992341, bias: -0.306853711769209}
      swing_ankle: {phi_il: -0.07937069579824971, phi_k_st: 0.13800368339043054, phi_a_sw: -0.4647185299012177, dphi_t_st: 0.25858395784012833, dphi_a_st: -0.10685462556584727, dphi_a_sw: -0.5646035585584062, DS: -0.4089952998748212, bias: 0.049989591799942744}
    init:
      upper_body: {phi_b: -1.3087412951724848, phi_t_st: -0.24537447486920244, phi_il: 0.08522981020911849, phi_k_st: 0.14408435104632852, phi_k_sw: 0.4333946780617044, phi_a_st: 0.015173413563360962, dphi_b: 0.7790610904077225, dphi_il: -0.18725614258440584, dphi_k_sw: 0.1611522473962377, bias: -0.22977164092301056}
      inter_leg: {phi_t_st: 0.11194968335573598, phi_il: -0.19174077351968835, phi_k_st: -0.01237504772343736, phi_k_sw: 0.25503826365844234, phi_a_st: 0.0022786094720551567, phi_a_sw: -0.15118835511983664, dphi_b: -0.21711196959977302, dphi_il: 0.3255528121046696, DS: -0.23957636310096853, bias: 0.22293347926310414}
      stance_knee: {phi_k_st: 0.45552521225909326, phi_a_st: 0.08258164866675756, dphi_t_st: 0.28286970146026896, dphi_k_st: 0.09913762125603238, bias: -0.15889201328404307}
      swing_knee: {phi_b: 0.1373510983436271, phi_il: -0.16190829824719064, phi_k_st: -0.1291728194028173, phi_k_sw: -0.07508068004071906, phi_a_st: 0.11269572626289119, phi_a_sw: 0.2068735687336653, dphi_b: 0.308385432601287, dphi_t_st: 0.3164440413463277, dphi_il: 0.0014986792215974736, dphi_k_sw: -0.5002595519066846, dphi_a_st: -0.33305827820628303, dphi_a_sw: -0.14271603551466333, bias: 0.10525447829869153}
      stance_ankle: {phi_k_sw: 0.1420902456604384, phi_a_st: 0.1527915580598536, phi_a_sw: 0.29920015315924625, dphi_a_st: -0.6229814554431133, dphi_a_sw: 0.3696506839777189, DS: -0.3650950111856664, bias: 0.7737854089503376}
      swing_ankle: {phi_il: -0.09499342724228313, phi_k_st: -0.03218292406531538, phi_a_sw: -0.28913939770877534, dphi_t_st: 0.03024188890919623, dphi_a_st: -0.14814181296755113, dphi_a_sw: -0.1324616765285923, DS: 0.13638922967647876, bias: -0.03807405035215621}

- generation: 611
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9756993923713598
    learning_rates: {upper_body: 1.0479887473108762, inter_leg: 0.823030006776005, stance_knee: 1.0350269444482911, swing_knee: 0.4726375321010025, stance_ankle: 0.9017393263495441, swing_ankle: 0.44511567358308485}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7068195056212931, phi_t_st: 0.36022207722873806, phi_il: -0.3939881857810243, phi_k_st: -0.2652313488256226, phi_k_sw: -0.4930538162565747, phi_a_st: 0.425006940556477, dphi_b: 1.9353404822612923, dphi_il: -0.3188121974337534, dphi_k_sw: 0.6099993802967615, bias: 0.7090479554841097}
      inter_leg: {phi_t_st: -0.7380911301613575, phi_il: -1.6017203135520062, phi_k_st: -0.24752010278477135, phi_k_sw: -0.37305647575552886, phi_a_st: 0.5599657650573129, phi_a_sw: 0.19270837378903044, dphi_b: 0.5386163480692456, dphi_il: -1.3674567412065828, DS: -0.10835487836670167, bias: 0.8571498750033844}
      stance_knee: {phi_k_st: -2.7003348334381734, phi_a_st: 0.2925232250643199, dphi_t_st: -0.3591944404842402, dphi_k_st: -2.037198357682322, bias: 2.4216005100768214}
      swing_knee: {phi_b: -0.48423348823488405, phi_il: 0.14452270048886048, phi_k_st: 0.05871443970649353, phi_k_sw: -0.2343714823518499, phi_a_st: -0.1655303811625575, phi_a_sw: -0.33359320185446734, dphi_b: 0.18757696972581228, dphi_t_st: -0.3453808345330896, dphi_il: -0.457139357902295, dphi_k_sw: -0.3892977241014112, dphi_a_st: 0.11502922682411432, dphi_a_sw: -0.14536430382382393, bias: 0.12795384119677344}
      stance_ankle: {phi_k_sw: -0.9337862343315528, phi_a_st: -3.002692493130445, phi_a_sw: 0.630119121220103, dphi_a_st: -0.32669326119650416, dphi_a_sw: 0.9982810757092234, DS: -0.9626832209000623, bias: -0.3064590682265176}
      swing_ankle: {phi_il: -0.08013504514012537, phi_k_st: 0.14529356565541288, phi_a_sw: -0.45571866561465535, dphi_t_st: 0.2639059652804155, dphi_a_st: -0.10749969806187079, dphi_a_sw: -0.5659413230049227, DS: -0.4002743455368193, bias: 0.0497199486658601}
    init:
      upper_body: {phi_b: -1.2542689387406654, phi_t_st: -0.25439567052552364, phi_il: 0.0901418763850834, phi_k_st: 0.14947341094675093, phi_k_sw: 0.45796115328045656, phi_a_st: 0.01672781353835448, dphi_b: 0.7860217739302285, dphi_il: -0.19424671835749324, dphi_k_sw: 0.14942032310745634, bias: -0.2372411087777438}
      inter_leg: {phi_t_st: 0.11523748847512912, phi_il: -0.19983886984722352, phi_k_st: -0.011836371547929199, phi_k_sw: 0.2540532411679141, phi_a_st: 0.008340780538071567, phi_a_sw: -0.15042318142939903, dphi_b: -0.2159136680729515, dphi_il: 0.32302192001564023, DS: -0.24181651050306904, bias: 0.205488876757488}
      stance_knee: {phi_k_st: 0.4556015777826098, phi_a_st: 0.0767480165167352, dphi_t_st: 0.2874186710122678, dphi_k_st: 0.10662083592604411, bias: -0.15542629072786782}
      swing_knee: {phi_b: 0.13095015651413566, phi_il: -0.16860697847550646, phi_k_st: -0.12127111062238285, phi_k_sw: -0.06924998245930601, phi_a_st: 0.11263278327686325, phi_a_sw: 0.20998360459344453, dphi_b: 0.30403804217766395, dphi_t_st: 0.32106598375134576, dphi_il: -0.004219985187055783, dphi_k_sw: -0.49769089920793375, dphi_a_st: -0.33775654065896443, dphi_a_sw: -0.15417385667412226, bias: 0.10058699817152772}
      stance_ankle: {phi_k_sw: 0.14674544177728277, phi_a_st: 0.14296935353973617, phi_a_sw: 0.30148369571634825, dphi_a_st: -0.6167369296957167, dphi_a_sw: 0.37522655961958334, DS: -0.3589323894864072, bias: 0.7701758046516645}
      swing_ankle: {phi_il: -0.09526509728903965, phi_k_st: -0.027772757632907152, phi_a_sw: -0.29679962284762457, dphi_t_st: 0.022339390781959317, dphi_a_st: -0.1488480507638428, dphi_a_sw: -0.12932753839115196, DS: 0.13877249903258373, bias: -0.03663736875312017}

- generation: 612
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.92701625215351
    learning_rates: {upper_body: 1.0600088858779397, inter_leg: 0.8393454614778745, stance_knee: 1.0109284041705515, swing_knee: 0.4719049514230279, stance_ankle: 0.9418212428301954, swing_ankle: 0.40441990169476355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6854775631383283, phi_t_st: 0.3530366994107189, phi_il: -0.40832906127447804, phi_k_st: -0.3391004754888612, phi_k_sw: -0.49510188095778424, phi_a_st: 0.3730451692384061, dphi_b: 1.9970558708247592, dphi_il: -0.4020710050023717, dphi_k_sw: 0.6469638530661911, bias: 0.7006059262601997}
      inter_leg: {phi_t_st: -0.7095889703453507, phi_il: -1.5993754811083365, phi_k_st: -0.22417404657894643, phi_k_sw: -0.38975454603564286, phi_a_st: 0.5383816007229473, phi_a_sw: 0.21028542766615804, dphi_b: 0.5290336958899586, dphi_il: -1.4401701558066697, DS: -0.11758658390478632, bias: 0.8255743244747679}
      stance_knee: {phi_k_st: -2.696694953457182, phi_a_st: 0.2977082204139965, dphi_t_st: -0.36335428571115813, dphi_k_st: -2.058189280035101, bias: 2.3746051694563417}
      swing_knee: {phi_b: -0.4789588837351907, phi_il: 0.14810463586271866, phi_k_st: 0.06543368067509936, phi_k_sw: -0.23783435658858731, phi_a_st: -0.15803624722080548, phi_a_sw: -0.338662937146724, dphi_t_st: -0.3741342304702825, dphi_il: -0.4605004227151489, dphi_k_sw: -0.38367836334690303, dphi_a_st: 0.1184418562280423, dphi_a_sw: -0.15279966830453878, bias: 0.12999065135446947}
      stance_ankle: {phi_k_sw: -0.9080797245284417, phi_a_st: -3.0328131956891577, phi_a_sw: 0.6445342045437226, dphi_a_st: -0.3193369122716416, dphi_a_sw: 1.0050536855574896, DS: -0.890707879804465, bias: -0.3321460093555658}
      swing_ankle: {phi_il: -0.08815056475287654, phi_k_st: 0.13334988536931502, phi_a_sw: -0.4687332150263489, dphi_t_st: 0.26925524029222075, dphi_a_st: -0.1222060381020185, dphi_a_sw: -0.5635794209645338, DS: -0.4082687688785566, bias: 0.05232759199561687}
    init:
      upper_body: {phi_b: -1.273232081713328, phi_t_st: -0.21697550215133737, phi_il: 0.09024215198081849, phi_k_st: 0.11913166217987874, phi_k_sw: 0.4590460767121015, phi_a_st: -0.03651054611199593, dphi_b: 0.7254238025299451, dphi_il: -0.1875515982413571, dphi_k_sw: 0.18218313385395501, bias: -0.24993061006285464}
      inter_leg: {phi_t_st: 0.11327067566502125, phi_il: -0.1851715289133026, phi_k_st: -0.013202809629000495, phi_k_sw: 0.22435234051815842, phi_a_st: -0.009887199743117778, phi_a_sw: -0.15679469966579185, dphi_b: -0.22931642847406902, dphi_il: 0.3286714672712721, DS: -0.2630894665210315, bias: 0.22801534548655056}
      stance_knee: {phi_k_st: 0.4259361663820651, phi_a_st: 0.09148137466576246, dphi_t_st: 0.2911753575216325, dphi_k_st: 0.16772440858510176, bias: -0.11503129713136075}
      swing_knee: {phi_b: 0.13413691091488014, phi_il: -0.14149070639461403, phi_k_st: -0.12644055338859225, phi_k_sw: -0.06357463913813552, phi_a_st: 0.10668585294051193, phi_a_sw: 0.19771514279692295, dphi_t_st: 0.3055721037504831, dphi_il: -0.005067154615786874, dphi_k_sw: -0.500443010645664, dphi_a_st: -0.3397905047321447, dphi_a_sw: -0.14709757804282733, bias: 0.1040630798839413}
      stance_ankle: {phi_k_sw: 0.18042236657508787, phi_a_st: 0.16845305725253448, phi_a_sw: 0.28322749245048184, dphi_a_st: -0.6055638848084449, dphi_a_sw: 0.38024727313412005, DS: -0.3710986708853684, bias: 0.8062256285492801}
      swing_ankle: {phi_il: -0.11235788785866252, phi_k_st: -0.04838240477732623, phi_a_sw: -0.2834502554406642, dphi_t_st: 0.009694192301437303, dphi_a_st: -0.14296814319061865, dphi_a_sw: -0.12405448120275671, DS: 0.14358229668813874, bias: -0.05125168099850336}

- generation: 613
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9317339415212745
    learning_rates: {upper_body: 1.069827997367726, inter_leg: 0.8425681305437392, stance_knee: 1.0138379562653885, swing_knee: 0.4671844451290233, stance_ankle: 0.9453655775079599, swing_ankle: 0.4028576036215516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6749058207972944, phi_t_st: 0.3552375319104472, phi_il: -0.4123195560511594, phi_k_st: -0.3479959482163463, phi_k_sw: -0.49146304782077205, phi_a_st: 0.37773949586577305, dphi_b: 2.0057076315411795, dphi_il: -0.4133572350079307, dphi_k_sw: 0.6376584438731802, bias: 0.6995747828768809}
      inter_leg: {phi_t_st: -0.7099290146135774, phi_il: -1.6038732536844944, phi_k_st: -0.22017049900567265, phi_k_sw: -0.38651865417690934, phi_a_st: 0.5366249184815621, phi_a_sw: 0.20691683455742604, dphi_b: 0.5259793220341744, dphi_il: -1.4385373395086027, DS: -0.12445543452028274, bias: 0.8165141525620515}
      stance_knee: {phi_k_st: -2.6938489673081305, phi_a_st: 0.2939083881483924, dphi_t_st: -0.3753248387357245, dphi_k_st: -2.055802961921767, bias: 2.374498769253787}
      swing_knee: {phi_b: -0.4781794193677374, phi_il: 0.15055187792152744, phi_k_st: 0.06281723425000638, phi_k_sw: -0.23808997997963233, phi_a_st: -0.16001327933913634, phi_a_sw: -0.33925067669108333, dphi_t_st: -0.3753775389122756, dphi_il: -0.46108008606555756, dphi_k_sw: -0.38192394023136944, dphi_a_st: 0.1143241826346877, dphi_a_sw: -0.15177617341688426, bias: 0.12803529115882084}
      stance_ankle: {phi_k_sw: -0.9090103254203823, phi_a_st: -3.031612621582814, phi_a_sw: 0.646328337729581, dphi_a_st: -0.3140624659766242, dphi_a_sw: 1.0088680842960125, DS: -0.8872664331139679, bias: -0.32792034017021454}
      swing_ankle: {phi_il: -0.08844033011455807, phi_k_st: 0.13356554757037775, phi_a_sw: -0.4676001979588264, dphi_t_st: 0.2678588950736674, dphi_a_st: -0.1204953815971802, dphi_a_sw: -0.5621574102025895, DS: -0.4066613120703048, bias: 0.05148095901270541}
    init:
      upper_body: {phi_b: -1.2786920752490958, phi_t_st: -0.21569159408256638, phi_il: 0.09198345184365742, phi_k_st: 0.11480641689922905, phi_k_sw: 0.45683665057501355, phi_a_st: -0.042040569273026296, dphi_b: 0.7262759085280112, dphi_il: -0.1922625353900535, dphi_k_sw: 0.18080958077721, bias: -0.24128173257939953}
      inter_leg: {phi_t_st: 0.11041172818816267, phi_il: -0.19168032042023952, phi_k_st: -0.006575484977751213, phi_k_sw: 0.22606949189382577, phi_a_st: -0.008288683714593265, phi_a_sw: -0.15822762188880415, dphi_b: -0.22780693591956122, dphi_il: 0.32526546172153553, DS: -0.2611330752996713, bias: 0.22823986528646278}
      stance_knee: {phi_k_st: 0.42611452251546916, phi_a_st: 0.08842151649495127, dphi_t_st: 0.28730582201227206, dphi_k_st: 0.17779061987818098, bias: -0.12065161197673624}
      swing_knee: {phi_b: 0.13427523704082386, phi_il: -0.14039710884137482, phi_k_st: -0.12816341783481242, phi_k_sw: -0.06683517463915607, phi_a_st: 0.10457395174774384, phi_a_sw: 0.1989292801174994, dphi_t_st: 0.30462838367425443, dphi_il: -0.008326705578539526, dphi_k_sw: -0.5053992054325566, dphi_a_st: -0.33705797972512996, dphi_a_sw: -0.14654568765265163, bias: 0.10332807677996032}
      stance_ankle: {phi_k_sw: 0.17401790476502246, phi_a_st: 0.17307371709054842, phi_a_sw: 0.2745118118333272, dphi_a_st: -0.5973094680747969, dphi_a_sw: 0.3803514656554434, DS: -0.3639057031517886, bias: 0.8080802933529924}
      swing_ankle: {phi_il: -0.11083050692251131, phi_k_st: -0.049564555517562364, phi_a_sw: -0.28063154646068533, dphi_t_st: 0.010634516991087773, dphi_a_st: -0.1426238688672966, dphi_a_sw: -0.1225528299771385, DS: 0.14459666892875073, bias: -0.05068809080259309}

- generation: 614
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.037894553427948
    learning_rates: {upper_body: 1.0674776849832721, inter_leg: 0.826085267848789, stance_knee: 1.0131095975639248, swing_knee: 0.45423240692306827, stance_ankle: 0.9364302773027646, swing_ankle: 0.4034020528716748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6911131969975806, phi_t_st: 0.33225827122197976, phi_il: -0.4252628847648436, phi_k_st: -0.2840123550413895, phi_k_sw: -0.4808076943760996, phi_a_st: 0.41132421871920366, dphi_b: 1.9327426381372224, dphi_il: -0.3986083709721266, dphi_k_sw: 0.6497890304579169, bias: 0.7378307767594293}
      inter_leg: {phi_t_st: -0.7642672471592367, phi_il: -1.5850415034720853, phi_k_st: -0.24091321828620635, phi_k_sw: -0.3881189678395112, phi_a_st: 0.5412055781825174, phi_a_sw: 0.19901800857847823, dphi_b: 0.5230317394079714, dphi_il: -1.375002835625443, DS: -0.11931486292262876, bias: 0.8293254264452241}
      stance_knee: {phi_k_st: -2.721060567372257, phi_a_st: 0.2610320965445524, dphi_t_st: -0.3689776307173031, dphi_k_st: -2.0310585282805924, bias: 2.405854461102084}
      swing_knee: {phi_b: -0.5117166290492318, phi_il: 0.14399732981544436, phi_k_st: 0.057423312911545704, phi_k_sw: -0.2398673041829777, phi_a_st: -0.16030805105857396, phi_a_sw: -0.3298148765155321, dphi_t_st: -0.3758644029312589, dphi_il: -0.46985807845333777, dphi_k_sw: -0.39808429519957794, dphi_a_st: 0.12025931638739402, dphi_a_sw: -0.14410307156526952, bias: 0.1185438709665633}
      stance_ankle: {phi_k_sw: -0.9396304213781845, phi_a_st: -2.9847905932370256, phi_a_sw: 0.6187691804917131, dphi_a_st: -0.326709402513272, dphi_a_sw: 1.013040785279847, DS: -0.9613992773198755, bias: -0.3302360958181304}
      swing_ankle: {phi_il: -0.08564139216246125, phi_k_st: 0.12822859395799355, phi_a_sw: -0.44524967342695954, dphi_t_st: 0.2630689357415995, dphi_a_st: -0.10724769268116068, dphi_a_sw: -0.5648682770091377, DS: -0.39527306365993986, bias: 0.04676549883532431}
    init:
      upper_body: {phi_b: -1.2610316829618966, phi_t_st: -0.2329208573397065, phi_il: 0.08920377166182475, phi_k_st: 0.12089540033275337, phi_k_sw: 0.4561955804672382, phi_a_st: 0.018826422362065214, dphi_b: 0.7672116495476077, dphi_il: -0.19194493453689612, dphi_k_sw: 0.17239749022330503, bias: -0.30182510871523294}
      inter_leg: {phi_t_st: 0.12030720502497388, phi_il: -0.2178566138690776, phi_k_st: 0.005595981684212943, phi_k_sw: 0.21489693231215753, phi_a_st: 0.008365621089735289, phi_a_sw: -0.1543281881984691, dphi_b: -0.2280237762937973, dphi_il: 0.3253146383673355, DS: -0.22567682130889488, bias: 0.2281031777746821}
      stance_knee: {phi_k_st: 0.4700660476852446, phi_a_st: 0.06236439256044336, dphi_t_st: 0.29497067640807934, dphi_k_st: 0.0953642904652667, bias: -0.1541017229384304}
      swing_knee: {phi_b: 0.15598093110971561, phi_il: -0.1588667251049806, phi_k_st: -0.11209331446338769, phi_k_sw: -0.06936185912082526, phi_a_st: 0.1147001318126639, phi_a_sw: 0.20282630034703023, dphi_t_st: 0.3206460938646862, dphi_il: -0.03762632997921667, dphi_k_sw: -0.4823066824467012, dphi_a_st: -0.33760813091087305, dphi_a_sw: -0.15549694070021658, bias: 0.11349609867245651}
      stance_ankle: {phi_k_sw: 0.14366012806084544, phi_a_st: 0.10900555433187342, phi_a_sw: 0.2775733789248661, dphi_a_st: -0.6051822415575121, dphi_a_sw: 0.38163890418993135, DS: -0.3861606494291142, bias: 0.7956738477487889}
      swing_ankle: {phi_il: -0.093689834240667, phi_k_st: -0.0578659696797678, phi_a_sw: -0.29314537615343766, dphi_t_st: 0.0291948761917494, dphi_a_st: -0.1531580393580136, dphi_a_sw: -0.12853690249887545, DS: 0.14124238305141734, bias: -0.041528190402988455}

- generation: 615
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9021728200960527
    learning_rates: {upper_body: 1.0683382296700705, inter_leg: 0.8386741312637067, stance_knee: 1.0160470872021823, swing_knee: 0.46175785293422333, stance_ankle: 0.9197694078582301, swing_ankle: 0.40527001573203136}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.689634975415146, phi_t_st: 0.3491947559412725, phi_il: -0.40297313861011164, phi_k_st: -0.3513639817518039, phi_k_sw: -0.48805368004578725, phi_a_st: 0.4090297800010099, dphi_b: 1.9408579695319566, dphi_il: -0.39603386605020613, dphi_k_sw: 0.6280160208271679, bias: 0.7027478574311439}
      inter_leg: {phi_t_st: -0.7104480318030042, phi_il: -1.5854129247177522, phi_k_st: -0.20981564357013965, phi_k_sw: -0.38756046980552705, phi_a_st: 0.5523686526472535, phi_a_sw: 0.2124563635207614, dphi_b: 0.5181225856134402, dphi_il: -1.4364402587650218, DS: -0.12241972608954396, bias: 0.8183970345294728}
      stance_knee: {phi_k_st: -2.695560796611258, phi_a_st: 0.2811128253613744, dphi_t_st: -0.37875548260593433, dphi_k_st: -2.061107370874864, bias: 2.3908084874517916}
      swing_knee: {phi_b: -0.5118181425234976, phi_il: 0.14113013334917643, phi_k_st: 0.05970781309631518, phi_k_sw: -0.2333116980330374, phi_a_st: -0.16062188968295465, phi_a_sw: -0.336833310492915, dphi_t_st: -0.3764652408578656, dphi_il: -0.4613142063494468, dphi_k_sw: -0.394565621578817, dphi_a_st: 0.11127368029870821, dphi_a_sw: -0.15036145763888434, bias: 0.11394384083422468}
      stance_ankle: {phi_k_sw: -0.9324995227678481, phi_a_st: -3.0316677487314454, phi_a_sw: 0.613100720029165, dphi_a_st: -0.3169577736056308, dphi_a_sw: 1.004642576076119, DS: -0.9606629165981009, bias: -0.32747493341553663}
      swing_ankle: {phi_il: -0.08997854794058087, phi_k_st: 0.13263933521971225, phi_a_sw: -0.4665532432872713, dphi_t_st: 0.26257986648416326, dphi_a_st: -0.10387100904287654, dphi_a_sw: -0.5673217501701122, DS: -0.4061172182237914, bias: 0.04673570472676215}
    init:
      upper_body: {phi_b: -1.2635386462299305, phi_t_st: -0.2120036358730073, phi_il: 0.0959988356184872, phi_k_st: 0.12828233386527904, phi_k_sw: 0.4596162625166988, phi_a_st: 0.024401711386214543, dphi_b: 0.7651845180448895, dphi_il: -0.19188883487687317, dphi_k_sw: 0.1818689752538161, bias: -0.24102174912456015}
      inter_leg: {phi_t_st: 0.10674403722322698, phi_il: -0.2227487070021202, phi_k_st: -2.972993194257957e-05, phi_k_sw: 0.22349189380251633, phi_a_st: 0.006290055213413045, phi_a_sw: -0.1448499470150292, dphi_b: -0.22445475785620106, dphi_il: 0.3254115721115512, DS: -0.2602318645082997, bias: 0.228359982525152}
      stance_knee: {phi_k_st: 0.4192241595870226, phi_a_st: 0.08059701517184772, dphi_t_st: 0.2882262743646752, dphi_k_st: 0.1835100601085462, bias: -0.1081119348616878}
      swing_knee: {phi_b: 0.15741218234867163, phi_il: -0.15309911672419893, phi_k_st: -0.1293834499176608, phi_k_sw: -0.06773437581121139, phi_a_st: 0.10461557006917653, phi_a_sw: 0.19985734034059993, dphi_t_st: 0.3073708117049132, dphi_il: -0.0066114102074179195, dphi_k_sw: -0.4785882977490839, dphi_a_st: -0.33728942957298197, dphi_a_sw: -0.15202746587717925, bias: 0.11064233745602044}
      stance_ankle: {phi_k_sw: 0.14355211010788477, phi_a_st: 0.18224145561164223, phi_a_sw: 0.26898116856357307, dphi_a_st: -0.6098989120701247, dphi_a_sw: 0.3831229511089272, DS: -0.37633639371382477, bias: 0.8146088571729441}
      swing_ankle: {phi_il: -0.10804187090072918, phi_k_st: -0.04950546292809772, phi_a_sw: -0.2789130034316585, dphi_t_st: 0.02624804645288273, dphi_a_st: -0.152662446819555, dphi_a_sw: -0.1313768292435467, DS: 0.14717580453028878, bias: -0.040968712955024626}

- generation: 616
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0044956970529275
    learning_rates: {upper_body: 1.0368307704652997, inter_leg: 0.8208626532546929, stance_knee: 1.0100487446677944, swing_knee: 0.4674761958122605, stance_ankle: 0.9857884041619184, swing_ankle: 0.46452330369770584}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6934791008311134, phi_t_st: 0.35901175006857244, phi_il: -0.40080838641807304, phi_k_st: -0.3410159699970555, phi_k_sw: -0.4695976240542009, phi_a_st: 0.42811573626772453, dphi_b: 1.9031158952444691, dphi_il: -0.40445462514234704, dphi_k_sw: 0.6453910683622329, bias: 0.7018048155523936}
      inter_leg: {phi_t_st: -0.7230485033772442, phi_il: -1.5909481204193776, phi_k_st: -0.2668474861455067, phi_k_sw: -0.3821706987651472, phi_a_st: 0.5508449279126578, phi_a_sw: 0.17179905391096037, dphi_b: 0.512957672162707, dphi_il: -1.3999112470896198, DS: -0.1262055298673689, bias: 0.8440560034285304}
      stance_knee: {phi_k_st: -2.6942824060409176, phi_a_st: 0.24894482911754454, dphi_t_st: -0.3496286725756573, dphi_k_st: -2.0608172542673286, bias: 2.399796256379022}
      swing_knee: {phi_b: -0.5218318164459312, phi_il: 0.1427691676608945, phi_k_st: 0.0568325677480142, phi_k_sw: -0.23498291322677806, phi_a_st: -0.1545142077189928, phi_a_sw: -0.33587035913333657, dphi_t_st: -0.3643626328523039, dphi_il: -0.45124051192117864, dphi_k_sw: -0.38261788971988536, dphi_a_st: 0.12295692638776921, dphi_a_sw: -0.1371486518539782, bias: 0.1327871895251635}
      stance_ankle: {phi_k_sw: -0.9068437214294361, phi_a_st: -2.996294733392081, phi_a_sw: 0.6282059854721441, dphi_a_st: -0.3229541862865992, dphi_a_sw: 0.996328061338255, DS: -0.8981139284882304, bias: -0.3163535476805815}
      swing_ankle: {phi_il: -0.07605825543538193, phi_k_st: 0.14509507165812172, phi_a_sw: -0.469099470664213, dphi_t_st: 0.2833491580449011, dphi_a_st: -0.10490660180847626, dphi_a_sw: -0.5647340865688572, DS: -0.39193371079698464, bias: 0.06349845624597444}
    init:
      upper_body: {phi_b: -1.2587432551942734, phi_t_st: -0.24373617470585882, phi_il: 0.13001491962121442, phi_k_st: 0.11521428408467144, phi_k_sw: 0.46099574060757775, phi_a_st: 0.024495198751328065, dphi_b: 0.7882730331577387, dphi_il: -0.2092345989266637, dphi_k_sw: 0.1776585616187456, bias: -0.26785249352493085}
      inter_leg: {phi_t_st: 0.0812959273061802, phi_il: -0.21103396289264176, phi_k_st: -0.052474657465450054, phi_k_sw: 0.2536532736827472, phi_a_st: 0.002389139298623496, phi_a_sw: -0.16458836708355176, dphi_b: -0.2541809643431344, dphi_il: 0.3430494139537896, DS: -0.2400464950169602, bias: 0.23164049127191524}
      stance_knee: {phi_k_st: 0.4329227072154064, phi_a_st: 0.03322765880522541, dphi_t_st: 0.29312886366472085, dphi_k_st: 0.17128835639601483, bias: -0.16871447703470496}
      swing_knee: {phi_b: 0.17094690216099706, phi_il: -0.16503784544322045, phi_k_st: -0.12265200593896028, phi_k_sw: -0.06621641176427905, phi_a_st: 0.10361862764841634, phi_a_sw: 0.19603260017126564, dphi_t_st: 0.29319100693326905, dphi_il: -0.009700976210697501, dphi_k_sw: -0.4998697441425034, dphi_a_st: -0.3316778371828467, dphi_a_sw: -0.1504294664705612, bias: 0.10146767543279743}
      stance_ankle: {phi_k_sw: 0.18390991805557685, phi_a_st: 0.11400470747788818, phi_a_sw: 0.3029438560336895, dphi_a_st: -0.5759816793900818, dphi_a_sw: 0.3725723639637646, DS: -0.355111049594976, bias: 0.7641235726185055}
      swing_ankle: {phi_il: -0.11116923618063633, phi_k_st: -0.029245560197212393, phi_a_sw: -0.28251676596250924, dphi_t_st: 0.0185569252523972, dphi_a_st: -0.13802524919260958, dphi_a_sw: -0.1287693038382091, DS: 0.13807680141966186, bias: -0.03438024404224025}

- generation: 617
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9123664241466655
    learning_rates: {upper_body: 1.0686496112162764, inter_leg: 0.8491123859902827, stance_knee: 1.0126864068316006, swing_knee: 0.4672209028489655, stance_ankle: 0.9176017063938604, swing_ankle: 0.40791059965823734}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6807963144425722, phi_t_st: 0.35820644157835724, phi_il: -0.39456217871993243, phi_k_st: -0.351102799976571, phi_k_sw: -0.4954096714718191, phi_a_st: 0.4002064847787298, dphi_b: 1.9324605718318644, dphi_il: -0.3993899351890469, dphi_k_sw: 0.6285323732488542, bias: 0.7051159285243048}
      inter_leg: {phi_t_st: -0.6985906632390771, phi_il: -1.5820449318935943, phi_k_st: -0.2081758967633942, phi_k_sw: -0.3849039760561773, phi_a_st: 0.5481578752689118, phi_a_sw: 0.2173213866911394, dphi_b: 0.5153092550255857, dphi_il: -1.4362380836221962, DS: -0.12121790642160973, bias: 0.8113159646673795}
      stance_knee: {phi_k_st: -2.695730352054317, phi_a_st: 0.2820235154560335, dphi_t_st: -0.3812623258421649, dphi_k_st: -2.0645078988287833, bias: 2.388268746620614}
      swing_knee: {phi_b: -0.5126157122260168, phi_il: 0.14387003003591614, phi_k_st: 0.057104127998152635, phi_k_sw: -0.2344032109188062, phi_a_st: -0.1603521210848475, phi_a_sw: -0.33764173753730453, dphi_t_st: -0.3744555421556763, dphi_il: -0.46367817597246663, dphi_k_sw: -0.3951832048418544, dphi_a_st: 0.11061638894074573, dphi_a_sw: -0.14862362190557402, bias: 0.11182362122510575}
      stance_ankle: {phi_k_sw: -0.9309408923176259, phi_a_st: -3.039308775707688, phi_a_sw: 0.6107166427381281, dphi_a_st: -0.31395476552021573, dphi_a_sw: 0.9955866018589231, DS: -0.9595459809654509, bias: -0.32663119637015153}
      swing_ankle: {phi_il: -0.08739323966567991, phi_k_st: 0.1324023353107791, phi_a_sw: -0.46832950394578754, dphi_t_st: 0.26517244734227935, dphi_a_st: -0.10341877651718558, dphi_a_sw: -0.5685887056951422, DS: -0.4061289329302353, bias: 0.050201717586484854}
    init:
      upper_body: {phi_b: -1.2655518207016259, phi_t_st: -0.2084453805487648, phi_il: 0.09950182152877012, phi_k_st: 0.11938267404662067, phi_k_sw: 0.4556708432787269, phi_a_st: 0.022855319974432627, dphi_b: 0.7592543071439398, dphi_il: -0.19101089981435423, dphi_k_sw: 0.1930388858757818, bias: -0.24200792788053888}
      inter_leg: {phi_t_st: 0.11139780557674872, phi_il: -0.22565331878641626, phi_k_st: -0.004321992519858372, phi_k_sw: 0.22909269474831725, phi_a_st: -0.0022464421059547705, phi_a_sw: -0.1436623669550549, dphi_b: -0.22613950164892313, dphi_il: 0.3311487636191211, DS: -0.24923985663749837, bias: 0.2297897690170748}
      stance_knee: {phi_k_st: 0.41885796186893653, phi_a_st: 0.08384338011615486, dphi_t_st: 0.2899119159394363, dphi_k_st: 0.18731779426436565, bias: -0.10361772178072567}
      swing_knee: {phi_b: 0.1586190326125107, phi_il: -0.15553845188720966, phi_k_st: -0.12904581975360352, phi_k_sw: -0.06640075277087606, phi_a_st: 0.1083961266893064, phi_a_sw: 0.1977097579267533, dphi_t_st: 0.30871883598049044, dphi_il: -0.007672442188219382, dphi_k_sw: -0.47803303181488116, dphi_a_st: -0.3353595458464293, dphi_a_sw: -0.15314606236200415, bias: 0.10540164344454728}
      stance_ankle: {phi_k_sw: 0.1455112600039853, phi_a_st: 0.17899697497082498, phi_a_sw: 0.2726991609391789, dphi_a_st: -0.6010368641755459, dphi_a_sw: 0.38638850103149874, DS: -0.3832534738196967, bias: 0.8151201226247976}
      swing_ankle: {phi_il: -0.11029638156092508, phi_k_st: -0.049728595307459496, phi_a_sw: -0.279220976811105, dphi_t_st: 0.02957053744765412, dphi_a_st: -0.15021323682539126, dphi_a_sw: -0.13115421444605288, DS: 0.14599973223695692, bias: -0.040474414348912656}

- generation: 618
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9838365223742561
    learning_rates: {upper_body: 1.072888400821076, inter_leg: 0.8242872354255963, stance_knee: 1.0175955431826897, swing_knee: 0.4190765172910063, stance_ankle: 0.8903086275603068, swing_ankle: 0.4069119573248807}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.704688903141713, phi_t_st: 0.3603058952144795, phi_il: -0.39357464522871677, phi_k_st: -0.28930222005038697, phi_k_sw: -0.5022163573157503, phi_a_st: 0.4055810278859107, dphi_b: 1.9429182214126923, dphi_il: -0.392758610870198, dphi_k_sw: 0.576688674626992, bias: 0.7082251513578951}
      inter_leg: {phi_t_st: -0.7680469449915591, phi_il: -1.5645146392656484, phi_k_st: -0.20561391101684878, phi_k_sw: -0.3874420102904461, phi_a_st: 0.536568778847562, phi_a_sw: 0.1733723990127511, dphi_b: 0.5294014830790938, dphi_il: -1.434059813278357, DS: -0.11898285229740235, bias: 0.8144725843856768}
      stance_knee: {phi_k_st: -2.6914690878816665, phi_a_st: 0.2898826026964965, dphi_t_st: -0.3789561532710871, dphi_k_st: -2.0605258623785536, bias: 2.384084951420692}
      swing_knee: {phi_b: -0.4905332387974246, phi_il: 0.14122715141992725, phi_k_st: 0.0720438544057476, phi_k_sw: -0.2365123076911446, phi_a_st: -0.1508986269769854, phi_a_sw: -0.3328693289975996, dphi_t_st: -0.3821203261860027, dphi_il: -0.4558860869400453, dphi_k_sw: -0.37789467294153783, dphi_a_st: 0.10965609802510831, dphi_a_sw: -0.15152719986129778, bias: 0.11381924434560459}
      stance_ankle: {phi_k_sw: -0.9179516765159255, phi_a_st: -3.017106144894556, phi_a_sw: 0.601551590062037, dphi_a_st: -0.3148882891876477, dphi_a_sw: 1.00965109108166, DS: -0.978661033955343, bias: -0.3302060850375022}
      swing_ankle: {phi_il: -0.07818443888971455, phi_k_st: 0.14512704259237186, phi_a_sw: -0.4687820637430035, dphi_t_st: 0.26521408601340385, dphi_a_st: -0.10789234583873074, dphi_a_sw: -0.5662486332810084, DS: -0.3992589085882825, bias: 0.05098214455389024}
    init:
      upper_body: {phi_b: -1.26376713207604, phi_t_st: -0.21390418877503387, phi_il: 0.09713832161806114, phi_k_st: 0.11371139955587584, phi_k_sw: 0.4514914157206785, phi_a_st: 0.015584875473106346, dphi_b: 0.7572452741989417, dphi_il: -0.19535874955502544, dphi_k_sw: 0.1082105785111679, bias: -0.24046894359668575}
      inter_leg: {phi_t_st: 0.12146143861457712, phi_il: -0.21393610696625767, phi_k_st: -0.004570998078570526, phi_k_sw: 0.2244474769212703, phi_a_st: -0.007755832710025697, phi_a_sw: -0.16522632509728905, dphi_b: -0.23308579837100007, dphi_il: 0.33868026484742286, DS: -0.2472166201059821, bias: 0.22979460256816614}
      stance_knee: {phi_k_st: 0.4153146621724262, phi_a_st: 0.07967670807455549, dphi_t_st: 0.2935055263140657, dphi_k_st: 0.1896649275166783, bias: -0.10232479740963889}
      swing_knee: {phi_b: 0.13654086981937016, phi_il: -0.1497749884599709, phi_k_st: -0.11836057420901862, phi_k_sw: -0.06603039070524462, phi_a_st: 0.11522430043886234, phi_a_sw: 0.19817426369070537, dphi_t_st: 0.31459155861781224, dphi_il: -0.011245319952738888, dphi_k_sw: -0.5034199459240984, dphi_a_st: -0.32917514369975887, dphi_a_sw: -0.14957025643907942, bias: 0.10500533747731244}
      stance_ankle: {phi_k_sw: 0.15344689583228893, phi_a_st: 0.10447469933952196, phi_a_sw: 0.26736293968908276, dphi_a_st: -0.6457018701568039, dphi_a_sw: 0.37164775141365675, DS: -0.3783408406826485, bias: 0.8160997458532635}
      swing_ankle: {phi_il: -0.10385503278547589, phi_k_st: -0.02373593048087728, phi_a_sw: -0.27798756391828117, dphi_t_st: 0.027176479060602172, dphi_a_st: -0.15517491814821627, dphi_a_sw: -0.12927060035009041, DS: 0.1424785768449674, bias: -0.03949043201718764}

- generation: 619
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8947999126421893
    learning_rates: {upper_body: 1.0747510818376473, inter_leg: 0.8504196663290456, stance_knee: 1.015210264764552, swing_knee: 0.4734024022741516, stance_ankle: 0.9797308805696691, swing_ankle: 0.5059167470419776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6796819571886854, phi_t_st: 0.3308746507843593, phi_il: -0.3962319977086678, phi_k_st: -0.2958341740333634, phi_k_sw: -0.49346461786627477, phi_a_st: 0.4046263291079644, dphi_b: 1.933731862829553, dphi_il: -0.3967282116688839, dphi_k_sw: 0.6179512905368642, bias: 0.7086700052931305}
      inter_leg: {phi_t_st: -0.7006199329005638, phi_il: -1.581224792582723, phi_k_st: -0.21383397917537117, phi_k_sw: -0.3829772786785144, phi_a_st: 0.5457001354039102, phi_a_sw: 0.18023815765380666, dphi_b: 0.5122258131655565, dphi_il: -1.4373855808470595, DS: -0.1290668943786224, bias: 0.8208737719314523}
      stance_knee: {phi_k_st: -2.7190224570093076, phi_a_st: 0.26708121001323665, dphi_t_st: -0.381655549832025, dphi_k_st: -2.031788439689999, bias: 2.3826213286202065}
      swing_knee: {phi_b: -0.518459604774307, phi_il: 0.14546497510291828, phi_k_st: 0.06282591679072186, phi_k_sw: -0.23951534808712538, phi_a_st: -0.15868216285706294, phi_a_sw: -0.3407756500081567, dphi_t_st: -0.3763124296516907, dphi_il: -0.46959490520093616, dphi_k_sw: -0.3938346012382583, dphi_a_st: 0.11298784923941887, dphi_a_sw: -0.14416977478257212, bias: 0.1368078325294962}
      stance_ankle: {phi_k_sw: -0.937793495473757, phi_a_st: -3.04221546184279, phi_a_sw: 0.6492500916799333, dphi_a_st: -0.33468272310468766, dphi_a_sw: 1.0089631624628626, DS: -0.9633591239102208, bias: -0.3165760610005701}
      swing_ankle: {phi_il: -0.07414684056919765, phi_k_st: 0.12902172880430274, phi_a_sw: -0.4704516941775794, dphi_t_st: 0.2599953962028297, dphi_a_st: -0.11716779477317772, dphi_a_sw: -0.5631111936861255, DS: -0.4127410727682304, bias: 0.04112042941095947}
    init:
      upper_body: {phi_b: -1.2627031252776972, phi_t_st: -0.2380636126523843, phi_il: 0.11711833037272162, phi_k_st: 0.09648322764602368, phi_k_sw: 0.45167665709652816, phi_a_st: 0.021177714171007847, dphi_b: 0.7614985593247265, dphi_il: -0.19332647254481794, dphi_k_sw: 0.20167054384268643, bias: -0.24342607214667564}
      inter_leg: {phi_t_st: 0.10077887621555226, phi_il: -0.23107349266002336, phi_k_st: -0.008171486915473036, phi_k_sw: 0.22870608439501713, phi_a_st: -0.005397850561432227, phi_a_sw: -0.18604876307495027, dphi_b: -0.22819368344078464, dphi_il: 0.33052675886034427, DS: -0.2422259753431438, bias: 0.24676881575612092}
      stance_knee: {phi_k_st: 0.48307449627593735, phi_a_st: 0.06123499482012421, dphi_t_st: 0.2878014163855546, dphi_k_st: 0.10452825303901779, bias: -0.09817710686344112}
      swing_knee: {phi_b: 0.15715865127499234, phi_il: -0.13743077993233918, phi_k_st: -0.13195252133048171, phi_k_sw: -0.06479757556436223, phi_a_st: 0.11292149629808713, phi_a_sw: 0.200445735216899, dphi_t_st: 0.3142843701557571, dphi_il: -0.03623843303247526, dphi_k_sw: -0.4774603213957446, dphi_a_st: -0.33606019117769287, dphi_a_sw: -0.15698052639096674, bias: 0.09680284974281317}
      stance_ankle: {phi_k_sw: 0.13748741210415702, phi_a_st: 0.08987341414162164, phi_a_sw: 0.32899565652190205, dphi_a_st: -0.5921000493721867, dphi_a_sw: 0.381874422217495, DS: -0.3802136724789142, bias: 0.7776227219789226}
      swing_ankle: {phi_il: -0.10701463409801572, phi_k_st: -0.05924712827227621, phi_a_sw: -0.27680248835786325, dphi_t_st: 0.043775436723435514, dphi_a_st: -0.13159968898528784, dphi_a_sw: -0.12463478806944514, DS: 0.14387138627201404, bias: -0.028378264080793112}

- generation: 620
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9776713060170461
    learning_rates: {upper_body: 1.006615514962009, inter_leg: 0.800007108044978, stance_knee: 1.0148813210654344, swing_knee: 0.48112325523447635, stance_ankle: 0.923463194222163, swing_ankle: 0.40960984527400557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6853226048471495, phi_t_st: 0.3393677340861467, phi_il: -0.3894674436391089, phi_k_st: -0.3526782262245845, phi_k_sw: -0.47058314449505073, phi_a_st: 0.4086611984719801, dphi_b: 1.9552313332007045, dphi_il: -0.3913757541151834, dphi_k_sw: 0.6532086541614259, bias: 0.7426969866497711}
      inter_leg: {phi_t_st: -0.7181860094988818, phi_il: -1.58132696549395, phi_k_st: -0.2700530538719479, phi_k_sw: -0.38658839905482967, phi_a_st: 0.5350648903791017, phi_a_sw: 0.17056575782293967, dphi_b: 0.508994142832576, dphi_il: -1.3956512101067025, DS: -0.12501662413786793, bias: 0.8689287596020766}
      stance_knee: {phi_k_st: -2.694776599910534, phi_a_st: 0.2676530309069071, dphi_t_st: -0.37840765906618457, dphi_k_st: -2.0670338652472116, bias: 2.3942820787259804}
      swing_knee: {phi_b: -0.4907396713320318, phi_il: 0.14063544892283886, phi_k_st: 0.05365433404281323, phi_k_sw: -0.23506376182777303, phi_a_sw: -0.3327941907918184, dphi_t_st: -0.3809250896850694, dphi_il: -0.4565113910136034, dphi_k_sw: -0.3885253886749838, dphi_a_st: 0.13232902264896648, dphi_a_sw: -0.1375310966470777, bias: 0.1332820213423194}
      stance_ankle: {phi_k_sw: -0.9140410316800397, phi_a_st: -3.025853446778157, phi_a_sw: 0.6165094297696081, dphi_a_st: -0.32188501708036893, dphi_a_sw: 0.9956272173454127, DS: -0.9469531880006009, bias: -0.29850314888342544}
      swing_ankle: {phi_il: -0.0825865725751699, phi_k_st: 0.1305523250452802, phi_a_sw: -0.4677858161985754, dphi_t_st: 0.26523495853403817, dphi_a_st: -0.10839960296884889, dphi_a_sw: -0.5634480447599692, DS: -0.4104970273486337, bias: 0.05858372516160034}
    init:
      upper_body: {phi_b: -1.2587849788447567, phi_t_st: -0.22653499329895982, phi_il: 0.0845424639343902, phi_k_st: 0.1176091985597098, phi_k_sw: 0.44098289183834466, phi_a_st: 0.015789368068657862, dphi_b: 0.7615915805939687, dphi_il: -0.20359662977607762, dphi_k_sw: 0.17571566729719823, bias: -0.29384063392312876}
      inter_leg: {phi_t_st: 0.06954500826565843, phi_il: -0.22271247169934824, phi_k_st: -0.04713864216605438, phi_k_sw: 0.22533327464905076, phi_a_st: -0.014537428903769066, phi_a_sw: -0.18930972309208952, dphi_b: -0.2542794110931584, dphi_il: 0.3399493698816135, DS: -0.257540329754724, bias: 0.25012723835757805}
      stance_knee: {phi_k_st: 0.4331958955445829, phi_a_st: 0.09578018348984647, dphi_t_st: 0.29486818190619296, dphi_k_st: 0.16184336490779602, bias: -0.1258563242912316}
      swing_knee: {phi_b: 0.13755022502759093, phi_il: -0.14026907807798097, phi_k_st: -0.11665448332330779, phi_k_sw: -0.06103997785064624, phi_a_sw: 0.20190048719274883, dphi_t_st: 0.3037685155878248, dphi_il: 0.005830824448868893, dphi_k_sw: -0.49524844043131544, dphi_a_st: -0.33611890907778724, dphi_a_sw: -0.1488781748147863, bias: 0.10033540562469498}
      stance_ankle: {phi_k_sw: 0.1575600802017249, phi_a_st: 0.14327760858423744, phi_a_sw: 0.3030230244717095, dphi_a_st: -0.6312684391186473, dphi_a_sw: 0.3731999173095635, DS: -0.34594137228189964, bias: 0.7774097759368029}
      swing_ankle: {phi_il: -0.10986868617409368, phi_k_st: -0.06444652224738695, phi_a_sw: -0.27790747101732766, dphi_t_st: 0.02939729284568252, dphi_a_st: -0.15298535328978266, dphi_a_sw: -0.12952609680231433, DS: 0.1406553539025034, bias: -0.03926531973804605}

- generation: 621
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0139351614444545
    learning_rates: {upper_body: 1.0555017249857466, inter_leg: 0.8459790309331229, stance_knee: 1.0730370973023842, swing_knee: 0.4814805671774513, stance_ankle: 0.9927860778317097, swing_ankle: 0.39138034881366524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6923346906458756, phi_t_st: 0.3332227089061537, phi_il: -0.4032357680138486, phi_k_st: -0.3415710248509587, phi_k_sw: -0.4510840303172831, phi_a_st: 0.3860682293851285, dphi_b: 1.9532264490626758, dphi_il: -0.39742314666521217, dphi_k_sw: 0.6461125384506362, bias: 0.6905790486561404}
      inter_leg: {phi_t_st: -0.7592742618583607, phi_il: -1.579618599877659, phi_k_st: -0.25806546320259094, phi_k_sw: -0.38766456516786485, phi_a_st: 0.5658654457177142, phi_a_sw: 0.18821084544077865, dphi_b: 0.5130285998131555, dphi_il: -1.3795627850834085, DS: -0.1225797616547155, bias: 0.8141977166882791}
      stance_knee: {phi_k_st: -2.707986126338643, dphi_t_st: -0.3397500472903877, dphi_k_st: -2.0480445029020737, bias: 2.426295532033124}
      swing_knee: {phi_b: -0.5186443442922035, phi_il: 0.14236134507716092, phi_k_st: 0.0622730068385548, phi_k_sw: -0.23889900669033912, phi_a_st: -0.19347113084549628, phi_a_sw: -0.317052039405911, dphi_t_st: -0.36508812714696215, dphi_il: -0.45434388255574576, dphi_k_sw: -0.3730030180948784, dphi_a_st: 0.12686123311119601, dphi_a_sw: -0.15186112746908464, bias: 0.13676611399259117}
      stance_ankle: {phi_k_sw: -0.9008809789135978, phi_a_st: -2.985464944925366, phi_a_sw: 0.6234914779128954, dphi_a_st: -0.33090995021225184, dphi_a_sw: 0.9948675068263015, DS: -0.9827712413869129, bias: -0.32075175220051516}
      swing_ankle: {phi_il: -0.07859358367271425, phi_k_st: 0.14461772409592197, phi_a_sw: -0.4707536065312985, dphi_t_st: 0.28420058540335474, dphi_a_st: -0.11594547751833734, dphi_a_sw: -0.5599237269178423, DS: -0.403166477449718, bias: 0.06187692395669378}
    init:
      upper_body: {phi_b: -1.2600648223114144, phi_t_st: -0.22689003280506778, phi_il: 0.1254619347272569, phi_k_st: 0.11686458359144863, phi_k_sw: 0.42731223382526745, phi_a_st: -0.030893649728579248, dphi_b: 0.7731015553428654, dphi_il: -0.14025664036244198, dphi_k_sw: 0.1636219645440875, bias: -0.2712537840004116}
      inter_leg: {phi_t_st: 0.11740691831113917, phi_il: -0.22004819805066136, phi_k_st: -0.061638309539984545, phi_k_sw: 0.2601028955046274, phi_a_st: -0.009477831765889616, phi_a_sw: -0.18628081105781624, dphi_b: -0.24914929879235914, dphi_il: 0.3447529485739127, DS: -0.27003188604757744, bias: 0.23800977884693533}
      stance_knee: {phi_k_st: 0.48669824150075436, dphi_t_st: 0.2753076885553671, dphi_k_st: 0.08556411357571735, bias: -0.13321956985058891}
      swing_knee: {phi_b: 0.16227949339836906, phi_il: -0.15546532727014117, phi_k_st: -0.12896646372247972, phi_k_sw: -0.06659813577686119, phi_a_st: 0.14168062326243336, phi_a_sw: 0.20548588411530216, dphi_t_st: 0.2908060716140608, dphi_il: 0.00443963098199766, dphi_k_sw: -0.4948505797819075, dphi_a_st: -0.3323045216448409, dphi_a_sw: -0.14287607506563108, bias: 0.10718375075920361}
      stance_ankle: {phi_k_sw: 0.14831143372332836, phi_a_st: 0.11459360946461178, phi_a_sw: 0.3043505698342584, dphi_a_st: -0.6366570369287006, dphi_a_sw: 0.3829860118955677, DS: -0.34242396841352135, bias: 0.7830855651191692}
      swing_ankle: {phi_il: -0.10529667489033612, phi_k_st: -0.028111938620042604, phi_a_sw: -0.27739357412204724, dphi_t_st: 0.013141198065610937, dphi_a_st: -0.1303805674411537, dphi_a_sw: -0.13524569091894673, DS: 0.13178708017610993, bias: -0.040548778935739375}

- generation: 622
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0265246602617881
    learning_rates: {upper_body: 1.0785237566203834, inter_leg: 0.7897387168764561, stance_knee: 1.023086626048404, swing_knee: 0.44858515669836524, stance_ankle: 0.9036583179070975, swing_ankle: 0.4874443141373917}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.672889417431053, phi_t_st: 0.34735458761027704, phi_il: -0.40367554885701074, phi_k_st: -0.29388901125678957, phi_k_sw: -0.47697384734413195, phi_a_st: 0.3905631130882178, dphi_b: 1.9419944746765827, dphi_il: -0.3808103684590949, dphi_k_sw: 0.6276866439162099, bias: 0.7111678478236386}
      inter_leg: {phi_t_st: -0.7031805789569436, phi_il: -1.5766060535164508, phi_k_st: -0.2299699270159273, phi_k_sw: -0.39920898711315733, phi_a_st: 0.5588413019568645, phi_a_sw: 0.1698353612385582, dphi_b: 0.5261721658426901, dphi_il: -1.3779774127358995, DS: -0.1288918109810492, bias: 0.8389172077039474}
      stance_knee: {phi_k_st: -2.6856331231573733, phi_a_st: 0.26789395152159157, dphi_k_st: -2.063006275381198, bias: 2.4208890181554996}
      swing_knee: {phi_b: -0.5174315846195261, phi_il: 0.1486224163950175, phi_k_st: 0.049512683834744935, phi_k_sw: -0.24219651675838233, phi_a_st: -0.190680200180281, phi_a_sw: -0.33999864008817293, dphi_t_st: -0.3775268077161398, dphi_il: -0.4454579696510485, dphi_k_sw: -0.3808395514204895, dphi_a_st: 0.11832310056679747, dphi_a_sw: -0.15745433159289712, bias: 0.13563893950042313}
      stance_ankle: {phi_k_sw: -0.9110676604206741, phi_a_st: -3.0342952964323353, phi_a_sw: 0.6267753178499863, dphi_a_st: -0.3292212609070982, dphi_a_sw: 0.9959746170796001, DS: -0.9974842933894531, bias: -0.32468144964395246}
      swing_ankle: {phi_il: -0.0907915879110959, phi_k_st: 0.15382851175919468, phi_a_sw: -0.46571105519930445, dphi_t_st: 0.2856038614649046, dphi_a_st: -0.09860019784965694, dphi_a_sw: -0.5558410210961245, DS: -0.4021715084241027, bias: 0.06738532011812856}
    init:
      upper_body: {phi_b: -1.2546939559332488, phi_t_st: -0.23044719789534157, phi_il: 0.108668735047434, phi_k_st: 0.10753062119563267, phi_k_sw: 0.4450933917765938, phi_a_st: -0.03334150377357641, dphi_b: 0.73845453035333, dphi_il: -0.155187802857363, dphi_k_sw: 0.2042833473230399, bias: -0.2723859329208868}
      inter_leg: {phi_t_st: 0.12072786336517217, phi_il: -0.21785464084441716, phi_k_st: -0.010003826703240778, phi_k_sw: 0.212069790569466, phi_a_st: 0.004607044934651194, phi_a_sw: -0.180534715733425, dphi_b: -0.23888640579628065, dphi_il: 0.31717850600937864, DS: -0.23606273128667252, bias: 0.20633361238563286}
      stance_knee: {phi_k_st: 0.45555220146601433, phi_a_st: 0.10945155982262772, dphi_k_st: 0.1661304505131285, bias: -0.1699289442399975}
      swing_knee: {phi_b: 0.17856078191411148, phi_il: -0.13822643495261633, phi_k_st: -0.12776350559592287, phi_k_sw: -0.06211268051609242, phi_a_st: 0.14496299312611774, phi_a_sw: 0.20300896972705945, dphi_t_st: 0.3026078476753235, dphi_il: 0.0031180038302057104, dphi_k_sw: -0.5058025162490157, dphi_a_st: -0.3272563053023056, dphi_a_sw: -0.15040099660472858, bias: 0.11194516073437333}
      stance_ankle: {phi_k_sw: 0.14872747132890052, phi_a_st: 0.15187642735513002, phi_a_sw: 0.29292359920175204, dphi_a_st: -0.5765947750906237, dphi_a_sw: 0.3831522440568232, DS: -0.3367405076729504, bias: 0.7829302078518815}
      swing_ankle: {phi_il: -0.10963204647207535, phi_k_st: -0.021094030315393114, phi_a_sw: -0.29524072015067027, dphi_t_st: 0.024921276864517165, dphi_a_st: -0.1443626810492051, dphi_a_sw: -0.12586492962449658, DS: 0.12782687260908027, bias: -0.04247508148847642}

- generation: 623
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.936631621580436
    learning_rates: {upper_body: 1.0273618899092043, inter_leg: 0.8375793390764675, stance_knee: 1.0786236065013342, swing_knee: 0.4858091138527639, stance_ankle: 0.9389888847302548, swing_ankle: 0.4856732599843433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6906378671630222, phi_t_st: 0.34969067732279807, phi_il: -0.384360422552765, phi_k_st: -0.3405754463386588, phi_k_sw: -0.4715655170061227, phi_a_st: 0.4210726118048318, dphi_b: 1.945696233883056, dphi_il: -0.3751335706521934, dphi_k_sw: 0.6408169260940566, bias: 0.6928414854013826}
      inter_leg: {phi_t_st: -0.7597079286201506, phi_il: -1.5709032442842836, phi_k_st: -0.22437189657425674, phi_k_sw: -0.38442394804969715, phi_a_st: 0.5628507764287808, phi_a_sw: 0.1921417244628258, dphi_b: 0.5176472226682449, dphi_il: -1.3649605982524804, DS: -0.11988470232648445, bias: 0.8119075831942679}
      stance_knee: {phi_k_st: -2.7063489345285694, dphi_t_st: -0.336021085828033, dphi_k_st: -2.049638091048521, bias: 2.430522318845829}
      swing_knee: {phi_b: -0.5164409286373649, phi_il: 0.1537899238623267, phi_k_st: 0.06041276372576174, phi_k_sw: -0.2406877356775279, phi_a_st: -0.1498882660571491, phi_a_sw: -0.3152259000599739, dphi_t_st: -0.36327338275571314, dphi_il: -0.45635563744005614, dphi_k_sw: -0.3730125080645807, dphi_a_st: 0.1268687087514164, dphi_a_sw: -0.15633927304333403, bias: 0.12720184114390048}
      stance_ankle: {phi_k_sw: -0.9016920819388462, phi_a_st: -2.9864642209339647, phi_a_sw: 0.6260528412475664, dphi_a_st: -0.32125637375116284, dphi_a_sw: 0.9960746277054444, DS: -0.9855535085327504, bias: -0.3088629258969773}
      swing_ankle: {phi_il: -0.07928726137521142, phi_k_st: 0.14456295516496448, phi_a_sw: -0.45454440547906594, dphi_t_st: 0.2818774787493353, dphi_a_st: -0.10071825360913389, dphi_a_sw: -0.5571393652610477, DS: -0.4029059530123419, bias: 0.05991251482709036}
    init:
      upper_body: {phi_b: -1.2603677725914875, phi_t_st: -0.2528025874122661, phi_il: 0.09951222259403042, phi_k_st: 0.1214975478007794, phi_k_sw: 0.4337468378040138, phi_a_st: -0.006676880386650079, dphi_b: 0.7731707886630531, dphi_il: -0.15565996231925844, dphi_k_sw: 0.17222498504547318, bias: -0.2605314502595888}
      inter_leg: {phi_t_st: 0.11153138106480562, phi_il: -0.22158925276201413, phi_k_st: -0.018402209150716397, phi_k_sw: 0.21411890880871617, phi_a_st: -0.011452493352248756, phi_a_sw: -0.18866360355595047, dphi_b: -0.252961491556799, dphi_il: 0.30993745028615727, DS: -0.26489987976125595, bias: 0.24004812096518138}
      stance_knee: {phi_k_st: 0.48892834674002283, dphi_t_st: 0.27792990048175514, dphi_k_st: 0.08001589211431515, bias: -0.1292773945577655}
      swing_knee: {phi_b: 0.1613156446991972, phi_il: -0.1404771298410595, phi_k_st: -0.11884554506030008, phi_k_sw: -0.06755495909901167, phi_a_st: 0.10016743616995323, phi_a_sw: 0.20181589128129337, dphi_t_st: 0.29085222881673056, dphi_il: -0.008883827428060596, dphi_k_sw: -0.5021782722066975, dphi_a_st: -0.33070364549417347, dphi_a_sw: -0.14663004802518337, bias: 0.10196437848947673}
      stance_ankle: {phi_k_sw: 0.14403994254875044, phi_a_st: 0.11931976456972633, phi_a_sw: 0.30454138830933397, dphi_a_st: -0.6364593342794923, dphi_a_sw: 0.3848994424564262, DS: -0.3422829189101869, bias: 0.7813717749409956}
      swing_ankle: {phi_il: -0.10510536897130496, phi_k_st: -0.02614589722708351, phi_a_sw: -0.29078103217322043, dphi_t_st: 0.011011475234018405, dphi_a_st: -0.1313941400178034, dphi_a_sw: -0.12802987232189303, DS: 0.12782709722793653, bias: -0.03489335852214274}

- generation: 624
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0013968100154917
    learning_rates: {upper_body: 1.0901091114685146, inter_leg: 0.8477720459285009, stance_knee: 1.0233074616313838, swing_knee: 0.46130666738973525, stance_ankle: 0.9018107977356455, swing_ankle: 0.5031059462458882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.695100660508837, phi_t_st: 0.34765478908464253, phi_il: -0.3858421531951415, phi_k_st: -0.3290202951328195, phi_k_sw: -0.48196974744061943, phi_a_st: 0.43112928505014997, dphi_b: 1.939866677324481, dphi_il: -0.37993854010961836, dphi_k_sw: 0.6316835844749741, bias: 0.6989851598480912}
      inter_leg: {phi_t_st: -0.721841044181425, phi_il: -1.5717333079237128, phi_k_st: -0.24209490815677237, phi_k_sw: -0.3879880095940355, phi_a_st: 0.5535202256874222, phi_a_sw: 0.17721599108675562, dphi_b: 0.519308931853862, dphi_il: -1.4341977396883225, DS: -0.12136531412643094, bias: 0.8141556665347824}
      stance_knee: {phi_k_st: -2.7014723280022106, dphi_t_st: -0.4068444022210915, dphi_k_st: -2.04356007267235, bias: 2.3957940244975466}
      swing_knee: {phi_b: -0.5131546054955229, phi_il: 0.13353112778206844, phi_k_st: 0.07738211096312345, phi_k_sw: -0.22995666194050604, phi_a_st: -0.15485565528335724, phi_a_sw: -0.31607947010765075, dphi_t_st: -0.3896832495697134, dphi_il: -0.46254177162235915, dphi_k_sw: -0.3793497422635998, dphi_a_st: 0.12784911844598526, dphi_a_sw: -0.1306301959535805, bias: 0.13970537033710276}
      stance_ankle: {phi_k_sw: -0.9118871438713251, phi_a_st: -3.0044286879229145, phi_a_sw: 0.6170116295247974, dphi_a_st: -0.32271068213914306, dphi_a_sw: 1.0108298294926203, DS: -0.9889022763706518, bias: -0.33380518984813495}
      swing_ankle: {phi_il: -0.07721760703297734, phi_k_st: 0.163624673499153, phi_a_sw: -0.46463781350234523, dphi_t_st: 0.27131856021993506, dphi_a_st: -0.11608188189603211, dphi_a_sw: -0.5561247284266284, DS: -0.39870249924648404, bias: 0.05820072709086387}
    init:
      upper_body: {phi_b: -1.260654352797382, phi_t_st: -0.25863524772834223, phi_il: 0.1062779600627639, phi_k_st: 0.11956030909027206, phi_k_sw: 0.4367497536844728, phi_a_st: 0.004429613471176385, dphi_b: 0.7817544000185073, dphi_il: -0.20303889446044002, dphi_k_sw: 0.1935953759804735, bias: -0.27089804235373105}
      inter_leg: {phi_t_st: 0.07726499918216127, phi_il: -0.2145287609856213, phi_k_st: -0.0042674279752566244, phi_k_sw: 0.2196632682106108, phi_a_st: -0.012962810152061395, phi_a_sw: -0.1791723685007328, dphi_b: -0.23949266007839698, dphi_il: 0.3337458420910645, DS: -0.265624180426361, bias: 0.2330037248554313}
      stance_knee: {phi_k_st: 0.4862573010356078, dphi_t_st: 0.26040622031042954, dphi_k_st: 0.08528838520170622, bias: -0.10788904477080223}
      swing_knee: {phi_b: 0.17187984187975042, phi_il: -0.15137506995736497, phi_k_st: -0.11843964142407412, phi_k_sw: -0.060302310948853945, phi_a_st: 0.12126120593257181, phi_a_sw: 0.20725420323019386, dphi_t_st: 0.3145488942421981, dphi_il: -0.03698261543979845, dphi_k_sw: -0.4996307057444612, dphi_a_st: -0.33053045584431723, dphi_a_sw: -0.15237000507723159, bias: 0.09835838812060493}
      stance_ankle: {phi_k_sw: 0.1808818133217296, phi_a_st: 0.10982327081392193, phi_a_sw: 0.31680978984293606, dphi_a_st: -0.648255709380785, dphi_a_sw: 0.386430535161901, DS: -0.3592723749805059, bias: 0.7762093749047201}
      swing_ankle: {phi_il: -0.10867063350102822, phi_k_st: -0.020196266536320385, phi_a_sw: -0.282962558862541, dphi_t_st: 0.04290367760910641, dphi_a_st: -0.12730047276485285, dphi_a_sw: -0.12426976405607948, DS: 0.14320612441087166, bias: -0.047846763211872874}

