# tournament candidates: the best of each of the stage's last generations
- generation: 4227
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.34200298774623883
    learning_rates: {upper_body: 0.9605064152301434, inter_leg: 0.51459698516457, stance_knee: 0.9461465471328548, swing_knee: 0.31088043428450185, stance_ankle: 0.7380877580798907, swing_ankle: 0.11023692226868198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5653721905321745, phi_il: -0.6099269895587474, phi_k_st: -0.431818094173703, phi_k_sw: -0.17100618500157005, phi_a_sw: 0.3424431540125412, dphi_b: 1.7478859408719116, dphi_t_st: 0.2642870489969956, dphi_k_sw: 0.810123713556444, dphi_a_st: 0.2976794111809744, DS: -0.2368863869775502, bias: 0.5633317818776844}
      inter_leg: {phi_t_st: -0.6554601759016572, phi_il: -1.8009117733677473, phi_k_st: -0.19099260090209494, phi_k_sw: -0.32925667338253467, phi_a_sw: 0.34779908019863287, dphi_b: 0.5176897574490097, dphi_t_st: -0.4743007506555442, dphi_il: -1.6516168621495806, bias: 1.007172946369489}
      stance_knee: {phi_k_st: -2.2544126137280593, dphi_k_st: -2.4657582944562115, DS: -0.2503448911460025, bias: 2.0244982674038052}
      swing_knee: {phi_k_st: -0.10857127049128593, phi_k_sw: 0.0009100976128112241, phi_a_sw: 0.20111712988734176, dphi_t_st: -0.26271709895713297, dphi_il: -0.2647859552599578, dphi_k_sw: -0.48844102849384513, DS: 0.1365592910836184, bias: 0.11546632736938783}
      stance_ankle: {phi_k_st: 0.3576399618250292, phi_k_sw: -1.3248711682275882, phi_a_st: -3.225139050608958, phi_a_sw: 0.6375058203153695, dphi_a_st: -0.502864791338532, dphi_a_sw: 0.3055310879457802, DS: -0.3536735433841914, bias: -0.19993642957066957}
      swing_ankle: {phi_il: 0.24812658141697727, phi_k_st: 0.11546897967466982, phi_k_sw: -0.31668759063359075, phi_a_sw: -0.374881422597796, dphi_t_st: -0.23501950758357948, dphi_a_sw: -0.2250049119299758, DS: -0.08945167330891957, bias: -0.17094528584347105}
    init:
      upper_body: {phi_b: -0.17093790700989248, phi_il: 0.10776826663185472, phi_k_st: -0.047724717565712144, phi_k_sw: -0.01059404617400865, phi_a_sw: 0.2194321225299183, dphi_b: -0.3222213314048624, dphi_t_st: 0.015889865206511346, dphi_k_sw: 0.17968713235744682, dphi_a_st: 0.18975853859959305, DS: 0.037775794484223385, bias: 0.1587344374620709}
      inter_leg: {phi_t_st: -0.08083040507405258, phi_il: 0.19550734700466543, phi_k_st: -0.261868671806056, phi_k_sw: 0.006542108034926284, phi_a_sw: -0.05743674471136886, dphi_b: -0.21774253789034057, dphi_t_st: 0.34758786352734855, dphi_il: 0.2511059411895051, bias: 0.4180037492658881}
      stance_knee: {phi_k_st: 0.25725624618540494, dphi_k_st: 0.1567383401835885, DS: 0.3659138421091682, bias: 0.3648629169250593}
      swing_knee: {phi_k_st: 0.11371114462703001, phi_k_sw: -0.09464180980476682, phi_a_sw: -0.009696746836909752, dphi_t_st: 0.09359805843421731, dphi_il: -0.20107367783983995, dphi_k_sw: -0.4339735293006798, DS: -0.09087270231040989, bias: -0.3374863475149751}
      stance_ankle: {phi_k_st: 0.0731830472977797, phi_k_sw: 0.2737716019689498, phi_a_st: 0.5698334613278347, phi_a_sw: 0.00614532152861999, dphi_a_st: -0.5385425660342216, dphi_a_sw: -0.050269341574873276, DS: -0.34875262509092964, bias: 0.361410043221819}
      swing_ankle: {phi_il: 0.21846401770959928, phi_k_st: 0.11132749610303422, phi_k_sw: -0.10168520284309121, phi_a_sw: 0.08016096104702558, dphi_t_st: 0.04345669217543341, dphi_a_sw: -0.342605652771071, DS: 0.18177234764012232, bias: -0.05205962894563333}

- generation: 4228
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3920071309492067
    learning_rates: {upper_body: 0.953968185562567, inter_leg: 0.5128895560530893, stance_knee: 0.9441671423565355, swing_knee: 0.31325981611783693, stance_ankle: 0.7838446621945037, swing_ankle: 0.09822044754601279}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5518715879984661, phi_il: -0.6555932460852384, phi_k_st: -0.4187209906418565, phi_k_sw: -0.16819456739168903, phi_a_sw: 0.3383480643153479, dphi_b: 1.757398206497566, dphi_t_st: 0.25495780195212747, dphi_k_sw: 0.8694078129758506, dphi_a_st: 0.2905960264176904, DS: -0.22715172740253026, bias: 0.5747364872153796}
      inter_leg: {phi_t_st: -0.653431031303356, phi_il: -1.8037314424196174, phi_k_st: -0.18359705188066597, phi_k_sw: -0.3310132090107399, phi_a_sw: 0.36472395411526337, dphi_b: 0.5320778803627884, dphi_t_st: -0.47567860033871745, dphi_il: -1.6543295198859582, bias: 1.010782099856059}
      stance_knee: {phi_k_st: -2.222191057672504, dphi_k_st: -2.4830452856825302, DS: -0.2203601427042757, bias: 2.058770033413718}
      swing_knee: {phi_k_st: -0.1101984789033867, phi_k_sw: 0.00880675791229298, phi_a_sw: 0.19573821434732638, dphi_t_st: -0.26533323189283736, dphi_il: -0.26932803542251, dphi_k_sw: -0.496939089302964, DS: 0.12926998318587965, bias: 0.11247277691440198}
      stance_ankle: {phi_k_st: 0.35094364442885223, phi_k_sw: -1.3147960115368387, phi_a_st: -3.1859302543147687, phi_a_sw: 0.635210794025816, dphi_a_st: -0.4900297454311302, dphi_a_sw: 0.2842582865906645, DS: -0.3431478207008399, bias: -0.20902017280194207}
      swing_ankle: {phi_il: 0.24472818868985205, phi_k_st: 0.11391254760060322, phi_k_sw: -0.30959985740587864, phi_a_sw: -0.37411930269774657, dphi_t_st: -0.2349150827898829, dphi_a_sw: -0.22782785492728477, DS: -0.08896556147161386, bias: -0.17187697843463293}
    init:
      upper_body: {phi_b: -0.16430018803174246, phi_il: 0.08761382557494614, phi_k_st: -0.057569698139927745, phi_k_sw: -0.03250854861267964, phi_a_sw: 0.23656525735482814, dphi_b: -0.3202452105701951, dphi_t_st: 0.0008455255153673315, dphi_k_sw: 0.19359115035013652, dphi_a_st: 0.21911588868505244, DS: 0.0430292252705027, bias: 0.19151314197691705}
      inter_leg: {phi_t_st: -0.0893513651840034, phi_il: 0.1925392559307633, phi_k_st: -0.2473277681096137, phi_k_sw: 0.001793793310570686, phi_a_sw: -0.05181173521231958, dphi_b: -0.2246734454723556, dphi_t_st: 0.35772264416785543, dphi_il: 0.24469131432144528, bias: 0.41192953811821764}
      stance_knee: {phi_k_st: 0.23293085557489174, dphi_k_st: 0.19151130889793264, DS: 0.3636201254493064, bias: 0.3469999258971411}
      swing_knee: {phi_k_st: 0.11730197002654676, phi_k_sw: -0.08755310119530915, phi_a_sw: -0.008389341694679643, dphi_t_st: 0.08774377101844151, dphi_il: -0.19725581133797326, dphi_k_sw: -0.4141526773183949, DS: -0.06811875298556858, bias: -0.3168819461553343}
      stance_ankle: {phi_k_st: 0.07108435986352797, phi_k_sw: 0.30003944189427184, phi_a_st: 0.5763127891511308, phi_a_sw: 0.004828705731203852, dphi_a_st: -0.6273743264629731, dphi_a_sw: -0.057974280860073724, DS: -0.3399276918359919, bias: 0.36423666227779294}
      swing_ankle: {phi_il: 0.21407062890038425, phi_k_st: 0.11022198443659055, phi_k_sw: -0.09625147193364433, phi_a_sw: 0.08135642755187453, dphi_t_st: 0.04227200544839444, dphi_a_sw: -0.33622409177355467, DS: 0.18031600371331813, bias: -0.05160333580843504}

- generation: 4229
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.44989539121097344
    learning_rates: {upper_body: 0.9679206619557433, inter_leg: 0.5180324272347238, stance_knee: 0.9440615910761261, swing_knee: 0.34172609141588584, stance_ankle: 0.7795653955201648, swing_ankle: 0.07738503970922775}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6351414937310254, phi_il: -0.6464408147092147, phi_k_st: -0.39607828940814127, phi_k_sw: -0.1633677021185899, phi_a_sw: 0.30980970252604595, dphi_b: 1.7216679327286093, dphi_t_st: 0.2951510755626931, dphi_k_sw: 0.8755171065667371, dphi_a_st: 0.30844188505229897, DS: -0.22373823472089943, bias: 0.5808296434934616}
      inter_leg: {phi_t_st: -0.6649829178696653, phi_il: -1.8267064568445655, phi_k_st: -0.1894244075307748, phi_k_sw: -0.3396733917357126, phi_a_sw: 0.3587475375637385, dphi_b: 0.5282345607205399, dphi_t_st: -0.47158793907903857, dphi_il: -1.6582983656129837, bias: 1.0145626729711912}
      stance_knee: {phi_k_st: -2.2468148193281046, dphi_k_st: -2.4595725485604523, DS: -0.22697799726216927, bias: 2.0454164885494004}
      swing_knee: {phi_k_st: -0.1168903963485918, phi_k_sw: -0.0005484942304257356, phi_a_sw: 0.2084210188674305, dphi_t_st: -0.2659092620767307, dphi_il: -0.2627804653237125, dphi_k_sw: -0.49319452560773114, DS: 0.1316504070006732, bias: 0.11477780021726293}
      stance_ankle: {phi_k_st: 0.35454601470386715, phi_k_sw: -1.2938522779591062, phi_a_st: -3.2144567728068734, phi_a_sw: 0.6287944661809146, dphi_a_st: -0.5080094978954302, dphi_a_sw: 0.32482816336157333, DS: -0.3581664518226169, bias: -0.20824802415841487}
      swing_ankle: {phi_il: 0.2499996311736066, phi_k_st: 0.11475445716202945, phi_k_sw: -0.3105458627014396, phi_a_sw: -0.37398041921887726, dphi_t_st: -0.2334645983170649, dphi_a_sw: -0.22530080904635136, DS: -0.08870617173696503, bias: -0.1710492191860599}
    init:
      upper_body: {phi_b: -0.174630682857242, phi_il: 0.13953685456917564, phi_k_st: -0.06926965626334919, phi_k_sw: -0.01268291181238828, phi_a_sw: 0.23234121406485123, dphi_b: -0.3018387995515219, dphi_t_st: 0.09258884080363666, dphi_k_sw: 0.22543893274399238, dphi_a_st: 0.21484981744600248, DS: 0.03642453015554055, bias: 0.183803449612452}
      inter_leg: {phi_t_st: -0.08631326849637125, phi_il: 0.19882177673726226, phi_k_st: -0.2620148047085871, phi_k_sw: 0.0017435757334639873, phi_a_sw: -0.04853130650682945, dphi_b: -0.20670183616670254, dphi_t_st: 0.3557017484120625, dphi_il: 0.24423380969902062, bias: 0.4289569762897195}
      stance_knee: {phi_k_st: 0.23985317291619873, dphi_k_st: 0.17211503836614536, DS: 0.352449132344242, bias: 0.3395590171229234}
      swing_knee: {phi_k_st: 0.1121470814932497, phi_k_sw: -0.1001099599745527, phi_a_sw: 0.0022100178294923328, dphi_t_st: 0.08406010794012134, dphi_il: -0.2046517334247045, dphi_k_sw: -0.41807533261119556, DS: -0.06643259614829167, bias: -0.311184597547208}
      stance_ankle: {phi_k_st: 0.09496021871907129, phi_k_sw: 0.2902544266935424, phi_a_st: 0.5631963615003511, phi_a_sw: 0.01464426585469742, dphi_a_st: -0.5575724564285639, dphi_a_sw: -0.06745382442369478, DS: -0.3433044437526392, bias: 0.3860938983947618}
      swing_ankle: {phi_il: 0.21887985176753513, phi_k_st: 0.11227838582706534, phi_k_sw: -0.09593104513407785, phi_a_sw: 0.078780234923041, dphi_t_st: 0.04642827909630752, dphi_a_sw: -0.34073853513202607, DS: 0.179812077215643, bias: -0.05688470386945587}

- generation: 4230
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.47355080255762755
    learning_rates: {upper_body: 0.9741647653289941, inter_leg: 0.5164646400115158, stance_knee: 0.938005358669905, swing_knee: 0.33482054367644554, stance_ankle: 0.7791455277923856, swing_ankle: 0.08236788096665944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6334909832238251, phi_il: -0.646322563164967, phi_k_st: -0.39187097580693353, phi_k_sw: -0.1618208783494158, phi_a_sw: 0.3071174584259545, dphi_b: 1.7266532787368594, dphi_t_st: 0.29410122727362553, dphi_k_sw: 0.8695718610503699, dphi_a_st: 0.31221858784951106, DS: -0.22782825581480312, bias: 0.5883420041983842}
      inter_leg: {phi_t_st: -0.6632663560979775, phi_il: -1.827305057233092, phi_k_st: -0.1932238906759968, phi_k_sw: -0.33881701755637733, phi_a_sw: 0.357378000553869, dphi_b: 0.5263945985351889, dphi_t_st: -0.4741403202557597, dphi_il: -1.6600405835960326, bias: 1.0182100577776971}
      stance_knee: {phi_k_st: -2.249267986169648, dphi_k_st: -2.457831639249828, DS: -0.2307347482313038, bias: 2.0447043743105797}
      swing_knee: {phi_k_st: -0.11633906382220567, phi_k_sw: -0.0029048636423314577, phi_a_sw: 0.2068902155060692, dphi_t_st: -0.26211857345320533, dphi_il: -0.264234923722009, dphi_k_sw: -0.49308764275624944, DS: 0.13482901439570338, bias: 0.11560113467621758}
      stance_ankle: {phi_k_st: 0.354708295348103, phi_k_sw: -1.2966136335477685, phi_a_st: -3.2187906280411327, phi_a_sw: 0.6282812824442691, dphi_a_st: -0.5091143362379367, DS: -0.3579795018323159, bias: -0.21293872454177373}
      swing_ankle: {phi_il: 0.24963928862036402, phi_k_st: 0.11492035169739592, phi_k_sw: -0.31049673708089437, phi_a_sw: -0.37375929295774596, dphi_t_st: -0.2336095441115275, dphi_a_sw: -0.2259563747935954, DS: -0.08822768803230759, bias: -0.17133009426956525}
    init:
      upper_body: {phi_b: -0.16908287606020342, phi_il: 0.13866427950744817, phi_k_st: -0.07559363205561337, phi_k_sw: -0.009245754620290541, phi_a_sw: 0.23625006599825096, dphi_b: -0.3034944170984897, dphi_t_st: 0.09267546956328382, dphi_k_sw: 0.2194511343856939, dphi_a_st: 0.21760415243671427, DS: 0.033492306522511374, bias: 0.1905432198611851}
      inter_leg: {phi_t_st: -0.08746836184230003, phi_il: 0.19858222901124933, phi_k_st: -0.2647362946050242, phi_k_sw: 0.0030252095165500033, phi_a_sw: -0.050853182482976426, dphi_b: -0.20959547949779408, dphi_t_st: 0.3570218619134151, dphi_il: 0.24680156124939626, bias: 0.4275185100745017}
      stance_knee: {phi_k_st: 0.2406237859628649, dphi_k_st: 0.16844776514000892, DS: 0.3507766522746878, bias: 0.34046849423686637}
      swing_knee: {phi_k_st: 0.11249537504011817, phi_k_sw: -0.1025628029598173, phi_a_sw: 0.0012018254755835505, dphi_t_st: 0.07952933518189428, dphi_il: -0.20474848087906652, dphi_k_sw: -0.4166432319727597, DS: -0.06567747532136083, bias: -0.3092497073691216}
      stance_ankle: {phi_k_st: 0.09435019236997354, phi_k_sw: 0.2854071878497778, phi_a_st: 0.5623034885958766, phi_a_sw: 0.013518077196772432, dphi_a_st: -0.5673442042373651, DS: -0.33726541016247247, bias: 0.381293009191093}
      swing_ankle: {phi_il: 0.21888854557875095, phi_k_st: 0.11281703147471665, phi_k_sw: -0.09581381360552635, phi_a_sw: 0.07843459016320384, dphi_t_st: 0.045643363923956716, dphi_a_sw: -0.34063008024264374, DS: 0.17969922510234082, bias: -0.05672533265557081}

- generation: 4231
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4764260693260862
    learning_rates: {upper_body: 0.9737300909731726, inter_leg: 0.5230547578989748, stance_knee: 0.9393845735313009, swing_knee: 0.34773605893964815, stance_ankle: 0.7852036920507796, swing_ankle: 0.0862730715790245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6389522881812444, phi_il: -0.6530658364181585, phi_k_st: -0.4051967061535202, phi_k_sw: -0.16072607597839889, phi_a_sw: 0.3042080325720689, dphi_b: 1.7240168733390644, dphi_t_st: 0.2989707486780803, dphi_k_sw: 0.8710653832236717, dphi_a_st: 0.30268975149139365, DS: -0.2320871039011885, bias: 0.5653891028766824}
      inter_leg: {phi_t_st: -0.6700442922869907, phi_il: -1.8246418832059454, phi_k_st: -0.190184878924395, phi_k_sw: -0.34696925027429176, phi_a_sw: 0.3648342526291913, dphi_b: 0.527518270812628, dphi_t_st: -0.47185603648032276, dphi_il: -1.6614596908057857, bias: 1.0131395588165735}
      stance_knee: {phi_k_st: -2.2478039630623705, dphi_k_st: -2.445886884733967, DS: -0.22382749689865522, bias: 2.0432801522598174}
      swing_knee: {phi_k_st: -0.11655110383704224, phi_k_sw: -0.000582185063279162, phi_a_sw: 0.2064521890197607, dphi_t_st: -0.264949952570034, dphi_il: -0.260543765786349, dphi_k_sw: -0.4904090000577117, DS: 0.1297790104683831, bias: 0.11524667528815753}
      stance_ankle: {phi_k_st: 0.351442220041605, phi_k_sw: -1.290371680866647, phi_a_st: -3.2225792546414707, phi_a_sw: 0.6290584783589994, dphi_a_st: -0.5117159645446785, dphi_a_sw: 0.32385989292292694, DS: -0.3632674337466198, bias: -0.20729827477995744}
      swing_ankle: {phi_il: 0.25046324181865975, phi_k_st: 0.11499763959410286, phi_k_sw: -0.3098079291400366, phi_a_sw: -0.37298490223335434, dphi_t_st: -0.23260793376196207, dphi_a_sw: -0.22619185236498915, DS: -0.08744389506133055, bias: -0.17106312190951603}
    init:
      upper_body: {phi_b: -0.1849626864743107, phi_il: 0.1324424676493125, phi_k_st: -0.061279807777272086, phi_k_sw: 0.005252043067306233, phi_a_sw: 0.22450942265084448, dphi_b: -0.3023837995943462, dphi_t_st: 0.09937657547703979, dphi_k_sw: 0.22838488015088398, dphi_a_st: 0.2165226146573329, DS: 0.041953102236934124, bias: 0.19020437489588157}
      inter_leg: {phi_t_st: -0.0863792101199771, phi_il: 0.1999667982657927, phi_k_st: -0.2601375810161818, phi_k_sw: 0.008149317956978193, phi_a_sw: -0.05424788898335891, dphi_b: -0.2062753547318807, dphi_t_st: 0.3572441118132157, dphi_il: 0.24243204303237523, bias: 0.4266939758519969}
      stance_knee: {phi_k_st: 0.24350983767637666, dphi_k_st: 0.1693307222807458, DS: 0.3412025360571692, bias: 0.33928684255553115}
      swing_knee: {phi_k_st: 0.11337917223478079, phi_k_sw: -0.10172792462566314, phi_a_sw: 9.217117365401505e-05, dphi_t_st: 0.08245943524229789, dphi_il: -0.2047828310972533, dphi_k_sw: -0.42063961698584384, DS: -0.06726908551210288, bias: -0.3106962330179224}
      stance_ankle: {phi_k_st: 0.09966017648145188, phi_k_sw: 0.2853733665145756, phi_a_st: 0.5610868768723593, phi_a_sw: 0.011253130831159353, dphi_a_st: -0.5512240968978459, dphi_a_sw: -0.06694233032616563, DS: -0.3435469774096307, bias: 0.38253258018995756}
      swing_ankle: {phi_il: 0.21847447779861315, phi_k_st: 0.11265383945209811, phi_k_sw: -0.0955503854103458, phi_a_sw: 0.07798104768453766, dphi_t_st: 0.04650880056170083, dphi_a_sw: -0.34050010187700286, DS: 0.1797331844883619, bias: -0.05694795114450481}

- generation: 4232
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.31667270877745335
    learning_rates: {upper_body: 0.9697122575925885, inter_leg: 0.48605413940351333, stance_knee: 0.9699237337847265, swing_knee: 0.33737111256189195, stance_ankle: 0.7632975396068652, swing_ankle: 0.07450855674458975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6112700880537645, phi_il: -0.6068243423158104, phi_k_st: -0.42132841452813447, phi_k_sw: -0.18155832161962962, phi_a_sw: 0.32213147525059077, dphi_b: 1.7256309842039093, dphi_t_st: 0.2692112244757798, dphi_k_sw: 0.812420768815518, dphi_a_st: 0.3125511330443287, DS: -0.2477500958821251, bias: 0.574297877477889}
      inter_leg: {phi_t_st: -0.6509257542645392, phi_il: -1.8161659450742893, phi_k_st: -0.16167825065500904, phi_k_sw: -0.3419440553480379, phi_a_sw: 0.35987914519166486, dphi_b: 0.5248894945346092, dphi_t_st: -0.4738085650974025, dphi_il: -1.6521823063230514, bias: 1.0104988176329257}
      stance_knee: {phi_k_st: -2.2453462262718724, dphi_k_st: -2.4501426830842163, DS: -0.2090223758508415, bias: 2.039499332840133}
      swing_knee: {phi_k_st: -0.11926084191645907, phi_k_sw: -0.002838887749991469, phi_a_sw: 0.2106510954124155, dphi_t_st: -0.26582949427758806, dphi_il: -0.2668151001378227, dphi_k_sw: -0.49068292748471315, DS: 0.1410323257662613, bias: 0.11166700142539893}
      stance_ankle: {phi_k_st: 0.38965830913334354, phi_k_sw: -1.3116024313152526, phi_a_st: -3.1786016767251866, phi_a_sw: 0.6305912119780888, dphi_a_st: -0.5123493035470749, dphi_a_sw: 0.31494407877562397, DS: -0.35954482052898984, bias: -0.20144693398196584}
      swing_ankle: {phi_il: 0.2500912376035314, phi_k_st: 0.11482542207549953, phi_k_sw: -0.3090582116570589, phi_a_sw: -0.37282158542412636, dphi_t_st: -0.23127287230712487, dphi_a_sw: -0.2256727750248356, DS: -0.0891588088672374, bias: -0.17435636613229752}
    init:
      upper_body: {phi_b: -0.13647916017792266, phi_il: 0.11225058512126398, phi_k_st: -0.0620335192752243, phi_k_sw: -0.04296315841374249, phi_a_sw: 0.22086827694594052, dphi_b: -0.3057439482131226, dphi_t_st: -0.007666808201744908, dphi_k_sw: 0.15432028657607524, dphi_a_st: 0.2109951651075715, DS: 0.047760611912422556, bias: 0.16651329259455117}
      inter_leg: {phi_t_st: -0.07736616123082876, phi_il: 0.1909644644356981, phi_k_st: -0.2507231590606384, phi_k_sw: -0.0032469035916746413, phi_a_sw: -0.047684829169008354, dphi_b: -0.21744413419800454, dphi_t_st: 0.3579645545958156, dphi_il: 0.23968180500189612, bias: 0.43013355145211213}
      stance_knee: {phi_k_st: 0.23038807265409034, dphi_k_st: 0.17290766854463227, DS: 0.35262699715304235, bias: 0.3548033363309316}
      swing_knee: {phi_k_st: 0.11317046614388479, phi_k_sw: -0.08866865081297552, phi_a_sw: -0.0034959166926742265, dphi_t_st: 0.08489914722915265, dphi_il: -0.19939858753216402, dphi_k_sw: -0.42463574093657186, DS: -0.0823932817953728, bias: -0.33547145107394827}
      stance_ankle: {phi_k_st: 0.0918671461037306, phi_k_sw: 0.30539602253041304, phi_a_st: 0.5853645111686496, phi_a_sw: -0.010472157984420109, dphi_a_st: -0.5394520541744315, dphi_a_sw: -0.06007263414113844, DS: -0.2902897118578164, bias: 0.35400177331862565}
      swing_ankle: {phi_il: 0.2183072825811793, phi_k_st: 0.11238047507902198, phi_k_sw: -0.0933128256481357, phi_a_sw: 0.08087175013690824, dphi_t_st: 0.04701730087514556, dphi_a_sw: -0.3414004985663197, DS: 0.17993152642447474, bias: -0.05265328966866239}

- generation: 4233
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4043713651335079
    learning_rates: {upper_body: 0.964558660888051, inter_leg: 0.554744530726758, stance_knee: 0.9468045157474592, swing_knee: 0.34610638240725405, stance_ankle: 0.7328547227781598, swing_ankle: 0.10756380004551537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6430607894671405, phi_il: -0.6458312125735614, phi_k_st: -0.4012792568803551, phi_k_sw: -0.16160776215722994, phi_a_sw: 0.321467593928218, dphi_b: 1.7429688235109764, dphi_t_st: 0.283829989739374, dphi_k_sw: 0.8065135728590218, dphi_a_st: 0.30238175942521056, DS: -0.22685466496945997, bias: 0.5981120573394954}
      inter_leg: {phi_t_st: -0.6483974324200794, phi_il: -1.8007655117014394, phi_k_st: -0.18979985962145787, phi_k_sw: -0.3366666041505061, phi_a_sw: 0.3466866709836488, dphi_b: 0.5262292103282173, dphi_t_st: -0.4815316931240312, dphi_il: -1.6555948364878608, bias: 1.009610442672188}
      stance_knee: {phi_k_st: -2.225571298273489, dphi_k_st: -2.4872693954926484, DS: -0.23136459609672155, bias: 2.0393765275580344}
      swing_knee: {phi_k_st: -0.11109605209897161, phi_k_sw: -0.005256162897108526, phi_a_sw: 0.2103396090218254, dphi_t_st: -0.2588967434560882, dphi_il: -0.26922020641215205, dphi_k_sw: -0.49153309900652215, DS: 0.13126087946763962, bias: 0.11653655231166986}
      stance_ankle: {phi_k_sw: -1.3151100591314315, phi_a_st: -3.2087143266703593, phi_a_sw: 0.6175678447737109, dphi_a_st: -0.5186664863089382, dphi_a_sw: 0.29658595246248864, DS: -0.3453684841688693, bias: -0.19882043631393242}
      swing_ankle: {phi_il: 0.24829741065027358, phi_k_st: 0.11819500629403239, phi_k_sw: -0.3074723137436719, phi_a_sw: -0.37583096030501345, dphi_t_st: -0.23282471014211614, dphi_a_sw: -0.22695650157577554, DS: -0.08957703235052102, bias: -0.17288134204258326}
    init:
      upper_body: {phi_b: -0.17391324547330764, phi_il: 0.1400046626825474, phi_k_st: -0.07175279703723196, phi_k_sw: -0.06818096591752912, phi_a_sw: 0.23107506800276087, dphi_b: -0.31043074748697963, dphi_t_st: -0.0068733785743537315, dphi_k_sw: 0.18035587571084843, dphi_a_st: 0.203906011554955, DS: 0.03255714466602797, bias: 0.15899403041198876}
      inter_leg: {phi_t_st: -0.07863109335670242, phi_il: 0.1921421439308981, phi_k_st: -0.2655870704777446, phi_k_sw: -0.0009572149218460288, phi_a_sw: -0.03882512655720873, dphi_b: -0.2150885946517049, dphi_t_st: 0.3609133459506767, dphi_il: 0.23378974511117748, bias: 0.42277991490141054}
      stance_knee: {phi_k_st: 0.2448379985362486, dphi_k_st: 0.16853105533050564, DS: 0.3456339608845704, bias: 0.365085768790048}
      swing_knee: {phi_k_st: 0.12309871717193137, phi_k_sw: -0.0957638043630484, phi_a_sw: -0.006292910920106302, dphi_t_st: 0.08100649427699745, dphi_il: -0.20046825101693763, dphi_k_sw: -0.42296729855403525, DS: -0.07714075948922845, bias: -0.30874004725473514}
      stance_ankle: {phi_k_sw: 0.309660143758893, phi_a_st: 0.5749081320415743, phi_a_sw: -0.0037426809537950325, dphi_a_st: -0.5355815718251888, dphi_a_sw: -0.04724520101823478, DS: -0.29854135541798366, bias: 0.3870949202293625}
      swing_ankle: {phi_il: 0.21959332354679922, phi_k_st: 0.11051345759169363, phi_k_sw: -0.096365416028495, phi_a_sw: 0.08317262712231233, dphi_t_st: 0.04464387743165627, dphi_a_sw: -0.3461618929869292, DS: 0.1807102875728783, bias: -0.05148646060576423}

- generation: 4234
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.32858046704238764
    learning_rates: {upper_body: 0.9610974735161915, inter_leg: 0.4849991842538746, stance_knee: 0.9677006990322755, swing_knee: 0.34470462852845546, stance_ankle: 0.7620198095475172, swing_ankle: 0.0644617494437839}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.609657315428284, phi_il: -0.5999239978809509, phi_k_st: -0.4183674533321271, phi_k_sw: -0.18087922713124588, phi_a_sw: 0.32216401908730835, dphi_b: 1.7283795832833133, dphi_t_st: 0.2653393934628432, dphi_k_sw: 0.8273913465126436, dphi_a_st: 0.3193429752646769, DS: -0.24288763462799112, bias: 0.570165468388296}
      inter_leg: {phi_t_st: -0.6493846507305704, phi_il: -1.816963217601487, phi_k_st: -0.15723203269341263, phi_k_sw: -0.34093043959479674, phi_a_sw: 0.36030139158759455, dphi_b: 0.5290428145296852, dphi_t_st: -0.46636150104641527, dphi_il: -1.6483884155508697, bias: 1.0092782731005314}
      stance_knee: {phi_k_st: -2.2484601111669127, dphi_k_st: -2.4504621867165564, DS: -0.19945421253083223, bias: 2.0406151372443184}
      swing_knee: {phi_k_st: -0.12104013254332782, phi_k_sw: -0.0015111304153265811, phi_a_sw: 0.21089263102873665, dphi_t_st: -0.26770365939224644, dphi_il: -0.26436398964611896, dphi_k_sw: -0.49686297573801763, DS: 0.13923661828429204, bias: 0.10926778255209268}
      stance_ankle: {phi_k_st: 0.40200152688799284, phi_k_sw: -1.3162878046126618, phi_a_st: -3.1741715335556875, phi_a_sw: 0.6393801655084675, dphi_a_st: -0.5040943800086923, dphi_a_sw: 0.3155784880521138, DS: -0.3681548565300733, bias: -0.1971217597331003}
      swing_ankle: {phi_il: 0.2498463656597277, phi_k_st: 0.11456104062295544, phi_k_sw: -0.30843361179148715, phi_a_sw: -0.3722395555083978, dphi_t_st: -0.23039136484057293, dphi_a_sw: -0.22556696815952826, DS: -0.08834294185847393, bias: -0.17415781915630385}
    init:
      upper_body: {phi_b: -0.13733552626695697, phi_il: 0.10864967742452092, phi_k_st: -0.06154044068804897, phi_k_sw: -0.04525779772323384, phi_a_sw: 0.21251067518236158, dphi_b: -0.3033697072166322, dphi_t_st: -0.016888397831878756, dphi_k_sw: 0.14699151776662514, dphi_a_st: 0.21259416008345672, DS: 0.04180852161209848, bias: 0.16653860224920206}
      inter_leg: {phi_t_st: -0.0796504446194526, phi_il: 0.18956645965219027, phi_k_st: -0.2528746992668699, phi_k_sw: -0.005654989874494844, phi_a_sw: -0.05087080878073267, dphi_b: -0.21336899952067553, dphi_t_st: 0.3566553470067945, dphi_il: 0.24415219277988726, bias: 0.4256841156900667}
      stance_knee: {phi_k_st: 0.23175858067938654, dphi_k_st: 0.17453105350147297, DS: 0.3613636361448886, bias: 0.34831879857004944}
      swing_knee: {phi_k_st: 0.11435865921110511, phi_k_sw: -0.08824214189815018, phi_a_sw: -0.0033808628564611634, dphi_t_st: 0.08672929473088177, dphi_il: -0.19678670771369805, dphi_k_sw: -0.42572570055167946, DS: -0.08260499617297333, bias: -0.333569672047072}
      stance_ankle: {phi_k_st: 0.09204578900281413, phi_k_sw: 0.29920661891283384, phi_a_st: 0.5965388500045894, phi_a_sw: -0.01279431392811743, dphi_a_st: -0.5503101276308316, dphi_a_sw: -0.06325188764514533, DS: -0.28822726141399485, bias: 0.3614424943927111}
      swing_ankle: {phi_il: 0.21860521705484004, phi_k_st: 0.11307514194277712, phi_k_sw: -0.09293066469053804, phi_a_sw: 0.08150614551647631, dphi_t_st: 0.04643713029700663, dphi_a_sw: -0.3417265226017772, DS: 0.17896364755798372, bias: -0.05305735200186791}

- generation: 4235
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4148539508529659
    learning_rates: {upper_body: 0.9598580584777074, inter_leg: 0.5193804969423175, stance_knee: 0.9226296433349733, swing_knee: 0.3345135203714879, stance_ankle: 0.7116964825094443, swing_ankle: 0.1193599730895654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6512694358290037, phi_il: -0.6486043558849259, phi_k_st: -0.4323782763927055, phi_k_sw: -0.1547185142355571, phi_a_sw: 0.33385332572433823, dphi_b: 1.7063806064612068, dphi_t_st: 0.2810376808517531, dphi_k_sw: 0.8423171457822819, dphi_a_st: 0.29248544054029924, DS: -0.23057326353383542, bias: 0.579152747947697}
      inter_leg: {phi_t_st: -0.6478556850355744, phi_il: -1.815870320925035, phi_k_st: -0.16951458250203866, phi_k_sw: -0.3351009534236742, phi_a_sw: 0.35799645520224743, dphi_b: 0.5271547351492931, dphi_t_st: -0.46556809732461013, dphi_il: -1.6638510463212, bias: 1.0119162378811073}
      stance_knee: {phi_k_st: -2.2427867939281585, dphi_k_st: -2.485682977051075, DS: -0.23698707115188294, bias: 2.032414050507975}
      swing_knee: {phi_k_st: -0.10622727689007457, phi_k_sw: 0.004453804251510626, phi_a_sw: 0.20606997863853047, dphi_t_st: -0.260873035242003, dphi_il: -0.2596970282780029, dphi_k_sw: -0.4874727355840453, DS: 0.14056136554901766, bias: 0.11953303857810198}
      stance_ankle: {phi_k_st: 0.38728599345550774, phi_k_sw: -1.3182272802171828, phi_a_st: -3.2259278661550983, phi_a_sw: 0.630214511993031, dphi_a_st: -0.49291380126366047, dphi_a_sw: 0.29799228342144973, DS: -0.34387669675930665, bias: -0.21570999306311608}
      swing_ankle: {phi_il: 0.2478845442002349, phi_k_st: 0.11498213191273783, phi_k_sw: -0.312180916066347, phi_a_sw: -0.37485171995116795, dphi_t_st: -0.23063589647644636, dphi_a_sw: -0.22498906539446015, DS: -0.08996057397250021, bias: -0.17173458982535714}
    init:
      upper_body: {phi_b: -0.1810339171784819, phi_il: 0.12344863854428818, phi_k_st: -0.04832577888768476, phi_k_sw: -0.0008003591217544928, phi_a_sw: 0.21741735164805995, dphi_b: -0.2665094778922245, dphi_t_st: 0.003556106147346855, dphi_k_sw: 0.16055479190293528, dphi_a_st: 0.17941137353161601, DS: 0.02093736147944573, bias: 0.1627495561991139}
      inter_leg: {phi_t_st: -0.07591460308478772, phi_il: 0.19593051364426567, phi_k_st: -0.26216476384738124, phi_k_sw: -0.004489620285376282, phi_a_sw: -0.03414153258010778, dphi_b: -0.21340942421162326, dphi_t_st: 0.36694030385738763, dphi_il: 0.24558190862818474, bias: 0.4258626693835483}
      stance_knee: {phi_k_st: 0.2383222081562305, dphi_k_st: 0.1669789229324486, DS: 0.33339216262492183, bias: 0.37273738307693943}
      swing_knee: {phi_k_st: 0.1180302192479884, phi_k_sw: -0.07818368027152882, phi_a_sw: -0.0008603952090101131, dphi_t_st: 0.08316673531475954, dphi_il: -0.19542932135231517, dphi_k_sw: -0.437011533371751, DS: -0.0883821946930029, bias: -0.30167707420251627}
      stance_ankle: {phi_k_st: 0.08659366467454006, phi_k_sw: 0.30836370368007937, phi_a_st: 0.5598808593620259, phi_a_sw: -0.013190379861655246, dphi_a_st: -0.5219599763215597, dphi_a_sw: -0.04136261662797205, DS: -0.31373246642523345, bias: 0.3550470776156273}
      swing_ankle: {phi_il: 0.2197127567067489, phi_k_st: 0.11156090694836927, phi_k_sw: -0.09582254050565671, phi_a_sw: 0.0800022471700637, dphi_t_st: 0.045639734926157374, dphi_a_sw: -0.3400884234540313, DS: 0.1819880268370936, bias: -0.05339174867723779}

- generation: 4236
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4513689469030495
    learning_rates: {upper_body: 0.9514901905036749, inter_leg: 0.49088558832927237, stance_knee: 0.9277802269497487, swing_knee: 0.3658240481020118, stance_ankle: 0.72532722534582, swing_ankle: 0.10670043773788539}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5681144431340241, phi_il: -0.6548572315567602, phi_k_st: -0.4301900774853892, phi_k_sw: -0.1520659128755139, phi_a_sw: 0.3346985610550304, dphi_b: 1.6974190635345385, dphi_t_st: 0.27280573394209995, dphi_k_sw: 0.8355398760001927, dphi_a_st: 0.2881921868368345, DS: -0.23173545235148207, bias: 0.582188465845018}
      inter_leg: {phi_t_st: -0.6644119503117005, phi_il: -1.8224134634949272, phi_k_st: -0.18896075437583928, phi_k_sw: -0.3313360400978757, phi_a_sw: 0.36092254583426664, dphi_b: 0.5091503287084087, dphi_t_st: -0.4660957892247526, dphi_il: -1.6588898418539333, bias: 1.0084122751991993}
      stance_knee: {phi_k_st: -2.2473159074463402, dphi_k_st: -2.4826931565527333, DS: -0.23049029438288407, bias: 2.0321536530720885}
      swing_knee: {phi_k_st: -0.1123290214627349, phi_k_sw: -0.0005144216497325685, phi_a_sw: 0.2036474249233477, dphi_t_st: -0.2623520043217411, dphi_il: -0.2749693628954652, dphi_k_sw: -0.48297834567088105, DS: 0.1340330285083689, bias: 0.11955034843936514}
      stance_ankle: {phi_k_st: 0.3828306200436294, phi_k_sw: -1.3042073351259418, phi_a_st: -3.2040319869442917, phi_a_sw: 0.6277520426241161, dphi_a_st: -0.49423810976780946, dphi_a_sw: 0.29219415531560694, DS: -0.345089903651553, bias: -0.20272762877607275}
      swing_ankle: {phi_il: 0.24782171742556683, phi_k_st: 0.11490388287737209, phi_k_sw: -0.31316718331927546, phi_a_sw: -0.37446632712122657, dphi_t_st: -0.23110937154562408, dphi_a_sw: -0.2274136120777617, DS: -0.09027820991542224, bias: -0.17142221052538656}
    init:
      upper_body: {phi_b: -0.16457725426804515, phi_il: 0.13172005627672745, phi_k_st: -0.03998004135590087, phi_k_sw: -0.06230247024685723, phi_a_sw: 0.23220775651020842, dphi_b: -0.25645099822721806, dphi_t_st: 0.004754058910207278, dphi_k_sw: 0.1679643438365231, dphi_a_st: 0.17473344221522846, DS: 0.023401388547784986, bias: 0.16617862232473118}
      inter_leg: {phi_t_st: -0.09702052203257555, phi_il: 0.19504374508969613, phi_k_st: -0.26478746905417705, phi_k_sw: -0.004903788553458279, phi_a_sw: -0.030459744450829027, dphi_b: -0.21490333254536192, dphi_t_st: 0.3684859303241868, dphi_il: 0.24779352548915498, bias: 0.42416298715652934}
      stance_knee: {phi_k_st: 0.2378480302467208, dphi_k_st: 0.16621918520970927, DS: 0.33265492266271957, bias: 0.388897124495108}
      swing_knee: {phi_k_st: 0.11217255161505044, phi_k_sw: -0.08382030049143284, phi_a_sw: 0.0016648880203573072, dphi_t_st: 0.09111555860933856, dphi_il: -0.20318376193756324, dphi_k_sw: -0.4191348505155621, DS: -0.0738945369102294, bias: -0.3072824828249147}
      stance_ankle: {phi_k_st: 0.10578429967318043, phi_k_sw: 0.28508738830741964, phi_a_st: 0.5724855120134887, phi_a_sw: -0.01180252763017446, dphi_a_st: -0.6384045336500259, dphi_a_sw: -0.04026384332325892, DS: -0.31451956774464895, bias: 0.34976218166190176}
      swing_ankle: {phi_il: 0.21990994203306252, phi_k_st: 0.11120167574110121, phi_k_sw: -0.09575133082538027, phi_a_sw: 0.08052316793755114, dphi_t_st: 0.04670907662058723, dphi_a_sw: -0.34038714061307124, DS: 0.18158818895543233, bias: -0.05190895782639162}

- generation: 4237
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4513689469030495
    learning_rates: {upper_body: 0.9514901905036749, inter_leg: 0.49088558832927237, stance_knee: 0.9277802269497487, swing_knee: 0.3658240481020118, stance_ankle: 0.72532722534582, swing_ankle: 0.10670043773788539}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5681144431340241, phi_il: -0.6548572315567602, phi_k_st: -0.4301900774853892, phi_k_sw: -0.1520659128755139, phi_a_sw: 0.3346985610550304, dphi_b: 1.6974190635345385, dphi_t_st: 0.27280573394209995, dphi_k_sw: 0.8355398760001927, dphi_a_st: 0.2881921868368345, DS: -0.23173545235148207, bias: 0.582188465845018}
      inter_leg: {phi_t_st: -0.6644119503117005, phi_il: -1.8224134634949272, phi_k_st: -0.18896075437583928, phi_k_sw: -0.3313360400978757, phi_a_sw: 0.36092254583426664, dphi_b: 0.5091503287084087, dphi_t_st: -0.4660957892247526, dphi_il: -1.6588898418539333, bias: 1.0084122751991993}
      stance_knee: {phi_k_st: -2.2473159074463402, dphi_k_st: -2.4826931565527333, DS: -0.23049029438288407, bias: 2.0321536530720885}
      swing_knee: {phi_k_st: -0.1123290214627349, phi_k_sw: -0.0005144216497325685, phi_a_sw: 0.2036474249233477, dphi_t_st: -0.2623520043217411, dphi_il: -0.2749693628954652, dphi_k_sw: -0.48297834567088105, DS: 0.1340330285083689, bias: 0.11955034843936514}
      stance_ankle: {phi_k_st: 0.3828306200436294, phi_k_sw: -1.3042073351259418, phi_a_st: -3.2040319869442917, phi_a_sw: 0.6277520426241161, dphi_a_st: -0.49423810976780946, dphi_a_sw: 0.29219415531560694, DS: -0.345089903651553, bias: -0.20272762877607275}
      swing_ankle: {phi_il: 0.24782171742556683, phi_k_st: 0.11490388287737209, phi_k_sw: -0.31316718331927546, phi_a_sw: -0.37446632712122657, dphi_t_st: -0.23110937154562408, dphi_a_sw: -0.2274136120777617, DS: -0.09027820991542224, bias: -0.17142221052538656}
    init:
      upper_body: {phi_b: -0.16457725426804515, phi_il: 0.13172005627672745, phi_k_st: -0.03998004135590087, phi_k_sw: -0.06230247024685723, phi_a_sw: 0.23220775651020842, dphi_b: -0.25645099822721806, dphi_t_st: 0.004754058910207278, dphi_k_sw: 0.1679643438365231, dphi_a_st: 0.17473344221522846, DS: 0.023401388547784986, bias: 0.16617862232473118}
      inter_leg: {phi_t_st: -0.09702052203257555, phi_il: 0.19504374508969613, phi_k_st: -0.26478746905417705, phi_k_sw: -0.004903788553458279, phi_a_sw: -0.030459744450829027, dphi_b: -0.21490333254536192, dphi_t_st: 0.3684859303241868, dphi_il: 0.24779352548915498, bias: 0.42416298715652934}
      stance_knee: {phi_k_st: 0.2378480302467208, dphi_k_st: 0.16621918520970927, DS: 0.33265492266271957, bias: 0.388897124495108}
      swing_knee: {phi_k_st: 0.11217255161505044, phi_k_sw: -0.08382030049143284, phi_a_sw: 0.0016648880203573072, dphi_t_st: 0.09111555860933856, dphi_il: -0.20318376193756324, dphi_k_sw: -0.4191348505155621, DS: -0.0738945369102294, bias: -0.3072824828249147}
      stance_ankle: {phi_k_st: 0.10578429967318043, phi_k_sw: 0.28508738830741964, phi_a_st: 0.5724855120134887, phi_a_sw: -0.01180252763017446, dphi_a_st: -0.6384045336500259, dphi_a_sw: -0.04026384332325892, DS: -0.31451956774464895, bias: 0.34976218166190176}
      swing_ankle: {phi_il: 0.21990994203306252, phi_k_st: 0.11120167574110121, phi_k_sw: -0.09575133082538027, phi_a_sw: 0.08052316793755114, dphi_t_st: 0.04670907662058723, dphi_a_sw: -0.34038714061307124, DS: 0.18158818895543233, bias: -0.05190895782639162}

- generation: 4238
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.35129581914520286
    learning_rates: {upper_body: 0.9766196260322533, inter_leg: 0.48690460223924337, stance_knee: 0.9095266844048481, swing_knee: 0.3394893847564604, stance_ankle: 0.7001488161581075, swing_ankle: 0.08504511670820021}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6037753681548623, phi_il: -0.6431594539486679, phi_k_st: -0.431915306002551, phi_k_sw: -0.22477611640584388, phi_a_sw: 0.3298125865739017, dphi_b: 1.7593645206323347, dphi_t_st: 0.27971045944059025, dphi_k_sw: 0.8047909688972358, dphi_a_st: 0.26745087797921624, DS: -0.24161700942283104, bias: 0.5861993072319946}
      inter_leg: {phi_t_st: -0.6725609347596772, phi_il: -1.8298791972724011, phi_k_st: -0.1858920991680032, phi_k_sw: -0.3349452644022884, phi_a_sw: 0.3578791599288724, dphi_b: 0.5254476638871074, dphi_t_st: -0.46589650198728255, dphi_il: -1.6490474179757988, bias: 1.0123253171496616}
      stance_knee: {phi_k_st: -2.2237416931363296, dphi_k_st: -2.476076895877382, DS: -0.208637073877132, bias: 2.0429141461402605}
      swing_knee: {phi_k_st: -0.10733942782270328, phi_k_sw: 0.0017368110744421321, phi_a_sw: 0.20738489586068842, dphi_t_st: -0.2556485755144974, dphi_il: -0.27077191667628037, dphi_k_sw: -0.4844108204466939, DS: 0.1351296289010458, bias: 0.11205706725376623}
      stance_ankle: {phi_k_st: 0.3881764364990937, phi_k_sw: -1.301075885862553, phi_a_st: -3.2198830160441494, phi_a_sw: 0.6471219226216361, dphi_a_st: -0.4997714314964995, dphi_a_sw: 0.29237316507463834, DS: -0.3493700539173033, bias: -0.2209891346157638}
      swing_ankle: {phi_il: 0.2469770978287463, phi_k_st: 0.1146228926352732, phi_k_sw: -0.31002643282481585, phi_a_sw: -0.37223342432010365, dphi_t_st: -0.2357744149676101, dphi_a_sw: -0.22476619376004045, DS: -0.09057091535906601, bias: -0.17047788091087632}
    init:
      upper_body: {phi_b: -0.18251118576166664, phi_il: 0.12179145493721887, phi_k_st: -0.048472774735885946, phi_k_sw: -0.03254501424597176, phi_a_sw: 0.20533513169470916, dphi_b: -0.3073974625800596, dphi_t_st: -0.006696958306367863, dphi_k_sw: 0.1703086349016744, dphi_a_st: 0.16696345328367393, DS: 0.050143028109592785, bias: 0.1635839803208237}
      inter_leg: {phi_t_st: -0.08452055926689434, phi_il: 0.19029419432829334, phi_k_st: -0.2693430004534311, phi_k_sw: -0.004924513161750481, phi_a_sw: -0.0668080625526817, dphi_b: -0.23380006609963647, dphi_t_st: 0.36449245201757374, dphi_il: 0.2518215564597208, bias: 0.41795511409400615}
      stance_knee: {phi_k_st: 0.2753483745089167, dphi_k_st: 0.14186639836389778, DS: 0.3451579471891088, bias: 0.37247382270470447}
      swing_knee: {phi_k_st: 0.11893760427781, phi_k_sw: -0.08015862846586476, phi_a_sw: -0.0060265214057204025, dphi_t_st: 0.07338073878561006, dphi_il: -0.20764616252961376, dphi_k_sw: -0.4174152670391027, DS: -0.06919498594366597, bias: -0.34355315180433127}
      stance_ankle: {phi_k_st: 0.08750398454820155, phi_k_sw: 0.3159235344653285, phi_a_st: 0.5776810408551935, phi_a_sw: 0.017558262384853446, dphi_a_st: -0.5161084729368896, dphi_a_sw: -0.04134755799466246, DS: -0.302127170290625, bias: 0.3909991468373316}
      swing_ankle: {phi_il: 0.21642598800830293, phi_k_st: 0.11466953040761764, phi_k_sw: -0.09329712814872233, phi_a_sw: 0.07934607041719033, dphi_t_st: 0.043585605701342046, dphi_a_sw: -0.3399414543448319, DS: 0.17822956765085607, bias: -0.056539575736572055}

- generation: 4239
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4207382631969442
    learning_rates: {upper_body: 0.9582747735039562, inter_leg: 0.5097776577955185, stance_knee: 0.9402961982035314, swing_knee: 0.34211025691164254, stance_ankle: 0.7180569208506684, swing_ankle: 0.08037585375609946}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6573626197471525, phi_il: -0.6367574814121645, phi_k_st: -0.4259338161808635, phi_k_sw: -0.19561526133804044, phi_a_sw: 0.32678861802013714, dphi_b: 1.739274624745327, dphi_t_st: 0.2874179609129212, dphi_k_sw: 0.8817614272840765, dphi_a_st: 0.2693542678243017, DS: -0.22294997676014994, bias: 0.5827900788239292}
      inter_leg: {phi_t_st: -0.6761685046502223, phi_il: -1.8267703245209412, phi_k_st: -0.1841436182148471, phi_k_sw: -0.3321692296184919, phi_a_sw: 0.3610420275900989, dphi_b: 0.5252532325657614, dphi_t_st: -0.4714952766593711, dphi_il: -1.6627752699903728, bias: 1.0029753122760112}
      stance_knee: {phi_k_st: -2.2491556178411027, dphi_k_st: -2.4714253797930414, DS: -0.21127980133499563, bias: 2.054136859281423}
      swing_knee: {phi_k_st: -0.1042146665376121, phi_k_sw: 0.0009490812733749262, phi_a_sw: 0.2051774554921493, dphi_t_st: -0.25674113029454426, dphi_il: -0.2752273418259896, dphi_k_sw: -0.4874607952176442, DS: 0.14013853746290245, bias: 0.11589698549869668}
      stance_ankle: {phi_k_st: 0.3936486423683763, phi_k_sw: -1.3040130071198002, phi_a_st: -3.220873548501102, phi_a_sw: 0.6330373803753349, dphi_a_st: -0.4902555262264699, dphi_a_sw: 0.32577236221233324, DS: -0.3514537250493372, bias: -0.19044747652304483}
      swing_ankle: {phi_il: 0.24808165265061546, phi_k_st: 0.11474378631739456, phi_k_sw: -0.30946440679939885, phi_a_sw: -0.3738741894392446, dphi_t_st: -0.2351621900689406, dphi_a_sw: -0.22184907832066283, DS: -0.09129029633105637, bias: -0.17344786848376118}
    init:
      upper_body: {phi_b: -0.16969669663037876, phi_il: 0.1208979775955581, phi_k_st: -0.058156216539602235, phi_k_sw: -0.03624029836834345, phi_a_sw: 0.22550671274040715, dphi_b: -0.30329745216144305, dphi_t_st: -0.008925865373594986, dphi_k_sw: 0.22138236916248133, dphi_a_st: 0.19113861793942177, DS: 0.042640314182116806, bias: 0.17673039838700896}
      inter_leg: {phi_t_st: -0.0799760823015429, phi_il: 0.2013928632382602, phi_k_st: -0.2646922237844037, phi_k_sw: -0.009434431448276215, phi_a_sw: -0.06848665331258093, dphi_b: -0.2379887279150049, dphi_t_st: 0.3667399495680817, dphi_il: 0.24419989952073343, bias: 0.4350546747191551}
      stance_knee: {phi_k_st: 0.24493681474392556, dphi_k_st: 0.14377015411310934, DS: 0.3854867667883936, bias: 0.3466527170104478}
      swing_knee: {phi_k_st: 0.1209724948659247, phi_k_sw: -0.08031600935335823, phi_a_sw: -0.005025904626159295, dphi_t_st: 0.08560313598515658, dphi_il: -0.20273150384484662, dphi_k_sw: -0.43747281665007126, DS: -0.07911310291100035, bias: -0.3365929093716664}
      stance_ankle: {phi_k_st: 0.0838951671330262, phi_k_sw: 0.30903451283477, phi_a_st: 0.5790922872766927, phi_a_sw: -0.019088651073875636, dphi_a_st: -0.6294741426486948, dphi_a_sw: -0.05012388157087388, DS: -0.3258134107523965, bias: 0.36745031661186606}
      swing_ankle: {phi_il: 0.21995373644236596, phi_k_st: 0.11418084586298648, phi_k_sw: -0.093363386748623, phi_a_sw: 0.0819034698802084, dphi_t_st: 0.04490400959466463, dphi_a_sw: -0.3408723931824717, DS: 0.18056058000215086, bias: -0.0531235079835208}

- generation: 4240
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.48549955759542707
    learning_rates: {upper_body: 0.9766196260322533, inter_leg: 0.48690460223924337, stance_knee: 0.9146851384802906, swing_knee: 0.34142021558553615, stance_ankle: 0.7001488161581075, swing_ankle: 0.08504511670820021}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6037753681548623, phi_il: -0.6403963263478915, phi_k_st: -0.431915306002551, phi_k_sw: -0.15220996844853815, phi_a_sw: 0.3298125865739017, dphi_b: 1.7252244011764193, dphi_t_st: 0.2792161269514654, dphi_k_sw: 0.9003222852902738, dphi_a_st: 0.2661777775331144, DS: -0.23765492534569727, bias: 0.5861993072319946}
      inter_leg: {phi_t_st: -0.6725609347596772, phi_il: -1.8181102291929023, phi_k_st: -0.18366312327294548, phi_k_sw: -0.3415171023411907, phi_a_sw: 0.35670602933876794, dphi_t_st: -0.4683238214149004, dphi_il: -1.6490474179757988, bias: 1.0051916315432687}
      stance_knee: {phi_k_st: -2.234713557376441, dphi_k_st: -2.4804429122821054, DS: -0.208637073877132, bias: 2.0393057495862297}
      swing_knee: {phi_k_st: -0.10733942782270328, phi_k_sw: -0.0029792746026789034, phi_a_sw: 0.19076345136433207, dphi_t_st: -0.25901795390520965, dphi_il: -0.27703625093089096, dphi_k_sw: -0.491962209237838, DS: 0.12976764303865032, bias: 0.11325569145791847}
      stance_ankle: {phi_k_st: 0.38395426015638884, phi_k_sw: -1.3052755142453498, phi_a_st: -3.2261298027399294, phi_a_sw: 0.6246400707167603, dphi_a_st: -0.49679100200469606, dphi_a_sw: 0.32717588128343233, DS: -0.3405928665255512, bias: -0.2209891346157638}
      swing_ankle: {phi_il: 0.24693818336078846, phi_k_st: 0.1146228926352732, phi_k_sw: -0.31137662878095285, phi_a_sw: -0.37224641492795046, dphi_t_st: -0.23498780872551772, dphi_a_sw: -0.22552407431789054, DS: -0.09173644343317025, bias: -0.1710143653693241}
    init:
      upper_body: {phi_b: -0.18251118576166664, phi_il: 0.11614630304011826, phi_k_st: -0.048472774735885946, phi_k_sw: -0.007782418839926728, phi_a_sw: 0.20533513169470916, dphi_b: -0.3107710720613925, dphi_t_st: -0.002857536277655136, dphi_k_sw: 0.1918166743197383, dphi_a_st: 0.18423012726746923, DS: 0.044611242270102415, bias: 0.1635839803208237}
      inter_leg: {phi_t_st: -0.08452055926689434, phi_il: 0.1956747095852775, phi_k_st: -0.26752366088193735, phi_k_sw: -0.0072854410368189786, phi_a_sw: -0.044766371045874005, dphi_t_st: 0.3665082185453934, dphi_il: 0.2518215564597208, bias: 0.4298742099931432}
      stance_knee: {phi_k_st: 0.2660789965575981, dphi_k_st: 0.14152851076895173, DS: 0.3451579471891088, bias: 0.3782028417070383}
      swing_knee: {phi_k_st: 0.11893760427781, phi_k_sw: -0.08274394505122698, phi_a_sw: -0.014701271501140319, dphi_t_st: 0.08735396394473337, dphi_il: -0.1980568475295633, dphi_k_sw: -0.42591869921080855, DS: -0.06220506288706626, bias: -0.3090927785141559}
      stance_ankle: {phi_k_st: 0.09328211784945097, phi_k_sw: 0.3091793305892545, phi_a_st: 0.5557472956816738, phi_a_sw: -0.014317648928312316, dphi_a_st: -0.6217073291328407, dphi_a_sw: -0.05376733361307809, DS: -0.30972607561278975, bias: 0.3909991468373316}
      swing_ankle: {phi_il: 0.21544546105139734, phi_k_st: 0.11466953040761764, phi_k_sw: -0.09773950049473239, phi_a_sw: 0.07973151386071065, dphi_t_st: 0.044640314238227834, dphi_a_sw: -0.33978277566244386, DS: 0.17975228609136287, bias: -0.055412375986735644}

- generation: 4241
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.49383636863225994
    learning_rates: {upper_body: 0.962592278552927, inter_leg: 0.48616547630014006, stance_knee: 0.9335491775002958, swing_knee: 0.3636119099603008, stance_ankle: 0.75287729142417, swing_ankle: 0.08974204914834061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6211935280960472, phi_il: -0.6534372124894088, phi_k_st: -0.4225963864908259, phi_k_sw: -0.21214783226784378, phi_a_sw: 0.32780629720341947, dphi_b: 1.7510121651650195, dphi_k_sw: 0.8707973005772089, dphi_a_st: 0.3321341467554564, DS: -0.19098093559243381, bias: 0.5840318400046978}
      inter_leg: {phi_t_st: -0.6484027519158622, phi_il: -1.8246664949034994, phi_k_st: -0.18243627765207965, phi_k_sw: -0.33841475809313715, phi_a_sw: 0.35868941400738075, dphi_b: 0.542319471243895, dphi_t_st: -0.4730184674564944, dphi_il: -1.6665176713118879, bias: 1.004725355461662}
      stance_knee: {phi_k_st: -2.2283724007775487, dphi_k_st: -2.4314283447402087, DS: -0.2090967507553553, bias: 2.023206289024151}
      swing_knee: {phi_k_st: -0.10488374589764436, phi_k_sw: 0.0011032406713165025, phi_a_sw: 0.20788419166459066, dphi_t_st: -0.2668291119147009, dphi_il: -0.2671645952043202, dphi_k_sw: -0.4795857482436364, DS: 0.12976375091479986, bias: 0.11526863591835826}
      stance_ankle: {phi_k_st: 0.3877725498648081, phi_k_sw: -1.3316161520524428, phi_a_st: -3.2190502685605518, phi_a_sw: 0.6486878215400399, dphi_a_st: -0.5141133098723562, dphi_a_sw: 0.29943194553486185, DS: -0.349632176677176, bias: -0.19221849247655326}
      swing_ankle: {phi_il: 0.24779290870570692, phi_k_st: 0.11425445654658595, phi_k_sw: -0.3083393660758517, phi_a_sw: -0.3733592552584304, dphi_t_st: -0.23493437279086604, dphi_a_sw: -0.22758711648578078, DS: -0.09163651638289733, bias: -0.17094690528531403}
    init:
      upper_body: {phi_b: -0.12582541203042083, phi_il: 0.1492473789889625, phi_k_st: -0.04076470627486349, phi_k_sw: -0.00993450006633688, phi_a_sw: 0.21044162352330711, dphi_b: -0.2969986084886327, dphi_k_sw: 0.22881486421696054, dphi_a_st: 0.20922352446943218, DS: 0.04581835648059591, bias: 0.1760890978379741}
      inter_leg: {phi_t_st: -0.07032099369200653, phi_il: 0.19403175637055775, phi_k_st: -0.27030101343781215, phi_k_sw: 0.00556395773701208, phi_a_sw: -0.07011076980566282, dphi_b: -0.20645554307685723, dphi_t_st: 0.349868216443803, dphi_il: 0.2599725079567084, bias: 0.4283299104388226}
      stance_knee: {phi_k_st: 0.2816517995097267, dphi_k_st: 0.1738364651909842, DS: 0.3749409179442611, bias: 0.37242887080618436}
      swing_knee: {phi_k_st: 0.10787642933706315, phi_k_sw: -0.07663213324088877, phi_a_sw: -0.007275761186988966, dphi_t_st: 0.08658234075047555, dphi_il: -0.20813856280969792, dphi_k_sw: -0.4189809903754666, DS: -0.07175872875816325, bias: -0.33514318987788766}
      stance_ankle: {phi_k_st: 0.09264361110930752, phi_k_sw: 0.2917749664237657, phi_a_st: 0.5936069515911475, phi_a_sw: -0.014893883459477794, dphi_a_st: -0.6420679915037838, dphi_a_sw: -0.038562499580166436, DS: -0.3096978435367628, bias: 0.399251922058028}
      swing_ankle: {phi_il: 0.21911775642894768, phi_k_st: 0.11387624810977856, phi_k_sw: -0.09371612995747261, phi_a_sw: 0.0815507104635648, dphi_t_st: 0.04483549841994798, dphi_a_sw: -0.3414875301236936, DS: 0.1799073937853732, bias: -0.051347369463423664}

- generation: 4242
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.479180046376204
    learning_rates: {upper_body: 0.9639204449264568, inter_leg: 0.48920740242054644, stance_knee: 0.9299294302218691, swing_knee: 0.372010884166022, stance_ankle: 0.7553164107506654, swing_ankle: 0.0879048470315565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.626223005242067, phi_il: -0.6537151214608034, phi_k_st: -0.42694143983988003, phi_k_sw: -0.21068132452695237, phi_a_sw: 0.32328632754868925, dphi_b: 1.7437730127877815, dphi_k_sw: 0.8643738103704678, dphi_a_st: 0.33534677201978225, DS: -0.1867046757880573, bias: 0.5875074557393365}
      inter_leg: {phi_t_st: -0.645991484817901, phi_il: -1.823492355980183, phi_k_st: -0.181841089892747, phi_k_sw: -0.3388423017769934, phi_a_sw: 0.36074969583746685, dphi_b: 0.540542572562835, dphi_t_st: -0.47417240297407054, dphi_il: -1.6635933236149152, bias: 1.00689905904954}
      stance_knee: {phi_k_st: -2.2266675566661926, dphi_k_st: -2.428979110111986, DS: -0.20890382054902487, bias: 2.021617358285225}
      swing_knee: {phi_k_st: -0.10343273419857531, phi_k_sw: 0.0032538993187239376, phi_a_sw: 0.20712840954971448, dphi_t_st: -0.26875593415616955, dphi_il: -0.26847115223331236, dphi_k_sw: -0.4795808081910223, DS: 0.1306319340831035, bias: 0.11736103168363281}
      stance_ankle: {phi_k_st: 0.39099573447926644, phi_k_sw: -1.3298748028460368, phi_a_st: -3.2175941983674137, phi_a_sw: 0.6528857577496502, dphi_a_st: -0.5115310479905338, dphi_a_sw: 0.3036341585153706, DS: -0.35887300006253897, bias: -0.18797062991889393}
      swing_ankle: {phi_il: 0.24808663073407708, phi_k_st: 0.11447792154354175, phi_k_sw: -0.3082336699069933, phi_a_sw: -0.3729537669879826, dphi_t_st: -0.23543420957311892, dphi_a_sw: -0.22726745233965126, DS: -0.09179000495768655, bias: -0.17039547964219698}
    init:
      upper_body: {phi_b: -0.13215118678452772, phi_il: 0.14180517299007533, phi_k_st: -0.045098550251016174, phi_k_sw: -0.007088002047258027, phi_a_sw: 0.20460401938392314, dphi_b: -0.29990357025436404, dphi_k_sw: 0.2320227375529132, dphi_a_st: 0.2033431784214824, DS: 0.04701464838704208, bias: 0.17769197345897259}
      inter_leg: {phi_t_st: -0.07760497380330249, phi_il: 0.19317896853857322, phi_k_st: -0.2722911046901907, phi_k_sw: 0.010253619702013307, phi_a_sw: -0.0727983011397582, dphi_b: -0.20785749672854686, dphi_t_st: 0.349130505140415, dphi_il: 0.25773925749260035, bias: 0.42648955879909906}
      stance_knee: {phi_k_st: 0.27944299929529615, dphi_k_st: 0.17692697772054153, DS: 0.3754431480226079, bias: 0.3739898795382791}
      swing_knee: {phi_k_st: 0.10641230584244671, phi_k_sw: -0.07483216071700868, phi_a_sw: -0.007018142346252691, dphi_t_st: 0.08706964336854663, dphi_il: -0.2068354047109994, dphi_k_sw: -0.4181887041751706, DS: -0.07261199530419085, bias: -0.33560120506007807}
      stance_ankle: {phi_k_st: 0.09459727199107947, phi_k_sw: 0.28959788725874214, phi_a_st: 0.5890060665971926, phi_a_sw: -0.0138894033998951, dphi_a_st: -0.6467321110104194, dphi_a_sw: -0.041807292660105626, DS: -0.3157813486432835, bias: 0.3999250293561017}
      swing_ankle: {phi_il: 0.2193147715468486, phi_k_st: 0.11302672170926409, phi_k_sw: -0.09380094565333938, phi_a_sw: 0.08202509155113696, dphi_t_st: 0.044880619271152396, dphi_a_sw: -0.34154712979251334, DS: 0.17960417830191555, bias: -0.051638142763178914}

- generation: 4243
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.46663239948929736
    learning_rates: {upper_body: 0.9589523699541695, inter_leg: 0.4913519509224063, stance_knee: 0.9222511289397752, swing_knee: 0.3702725919368225, stance_ankle: 0.762122598061522, swing_ankle: 0.09439017760019604}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6267041335618528, phi_il: -0.6477538921592351, phi_k_st: -0.4268219674835388, phi_k_sw: -0.20916282650699422, phi_a_sw: 0.32189953611577427, dphi_b: 1.7455194276255377, dphi_k_sw: 0.8653955777791135, dphi_a_st: 0.34916483251540253, DS: -0.18596825096597733, bias: 0.5911274064815221}
      inter_leg: {phi_t_st: -0.6519156117389105, phi_il: -1.8267927445163754, phi_k_st: -0.1792408928839416, phi_k_sw: -0.33956742731292494, phi_a_sw: 0.3552176155142852, dphi_b: 0.540560106610968, dphi_t_st: -0.4755026281428853, dphi_il: -1.6629065688404405, bias: 1.006998489710744}
      stance_knee: {phi_k_st: -2.2244959783169884, dphi_k_st: -2.4226471783694246, DS: -0.20530739637276602, bias: 2.0243658169331775}
      swing_knee: {phi_k_st: -0.1023707597020512, phi_k_sw: 0.004051899160890535, phi_a_sw: 0.20929195114254096, dphi_t_st: -0.2687239689141196, dphi_il: -0.2690032876497488, dphi_k_sw: -0.48008441660501755, DS: 0.12706076165260266, bias: 0.1188562653341882}
      stance_ankle: {phi_k_st: 0.3909395247595922, phi_k_sw: -1.3288217211297586, phi_a_st: -3.218157819895984, phi_a_sw: 0.6521182555862074, dphi_a_st: -0.5123421050482125, dphi_a_sw: 0.30686942493637637, DS: -0.35529814605440807, bias: -0.18922368766422298}
      swing_ankle: {phi_il: 0.24832458390227838, phi_k_st: 0.11449453531806233, phi_k_sw: -0.3087738357053377, phi_a_sw: -0.3735037976620351, dphi_t_st: -0.2362901703371256, dphi_a_sw: -0.2273144544320879, DS: -0.0914229850544122, bias: -0.17099298373980412}
    init:
      upper_body: {phi_b: -0.1317438258826352, phi_il: 0.14522211635862903, phi_k_st: -0.05473243148849271, phi_k_sw: -0.003339759855968872, phi_a_sw: 0.2130797142504702, dphi_b: -0.2941367257660179, dphi_k_sw: 0.22815151481206022, dphi_a_st: 0.1995221615806768, DS: 0.0456180147043715, bias: 0.18279142357362987}
      inter_leg: {phi_t_st: -0.078113798150862, phi_il: 0.1952791897279727, phi_k_st: -0.274402529873158, phi_k_sw: 0.010034831268424055, phi_a_sw: -0.07283734358784927, dphi_b: -0.20938529298894804, dphi_t_st: 0.3489102823169725, dphi_il: 0.2537277653780475, bias: 0.42633652437524006}
      stance_knee: {phi_k_st: 0.28258120375328405, dphi_k_st: 0.17200901805172863, DS: 0.37185101879779303, bias: 0.37271132205346186}
      swing_knee: {phi_k_st: 0.11075303731384879, phi_k_sw: -0.07478223379494942, phi_a_sw: -0.005337768398131327, dphi_t_st: 0.08734369582069729, dphi_il: -0.203623539153523, dphi_k_sw: -0.41799191061228097, DS: -0.06942140299932814, bias: -0.33524943815108754}
      stance_ankle: {phi_k_st: 0.09307282093111723, phi_k_sw: 0.2843409771026548, phi_a_st: 0.5927257977615842, phi_a_sw: -0.016160415756342347, dphi_a_st: -0.6502856890173673, dphi_a_sw: -0.036009957014017824, DS: -0.31636706916533053, bias: 0.39958521304879735}
      swing_ankle: {phi_il: 0.21935979632187236, phi_k_st: 0.11274077939461596, phi_k_sw: -0.09417000033206335, phi_a_sw: 0.08209464613105158, dphi_t_st: 0.045704979948426386, dphi_a_sw: -0.3412429028878578, DS: 0.17960013451676252, bias: -0.05148867922479347}

- generation: 4244
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.41232436021143715
    learning_rates: {upper_body: 0.9469559448669861, inter_leg: 0.4884561338743069, stance_knee: 0.9313427967563691, swing_knee: 0.35161727719899954, stance_ankle: 0.731843333755428, swing_ankle: 0.0667322192918652}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6616296040016836, phi_il: -0.6349015141716094, phi_k_st: -0.4312285463664072, phi_k_sw: -0.22789251738064276, phi_a_sw: 0.311346915866625, dphi_b: 1.7427467881882726, dphi_k_sw: 0.8079181898320899, dphi_a_st: 0.26499733943489295, DS: -0.17519367693301302, bias: 0.5675032047429827}
      inter_leg: {phi_t_st: -0.6429487713534162, phi_il: -1.8033649138042476, phi_k_st: -0.18704403526042632, phi_k_sw: -0.3425338488074215, phi_a_sw: 0.35442731074616163, dphi_b: 0.5297986323972935, dphi_t_st: -0.458998488376024, dphi_il: -1.6631533903493636, bias: 1.014201207484972}
      stance_knee: {phi_k_st: -2.2361815310386732, dphi_k_st: -2.4401487158121857, DS: -0.2245185435171143, bias: 2.03953869887595}
      swing_knee: {phi_k_st: -0.12051993945745641, phi_k_sw: 0.007625667282901037, phi_a_sw: 0.21021813674412093, dphi_t_st: -0.25920227815552915, dphi_il: -0.2757544340630132, dphi_k_sw: -0.4858583212331703, DS: 0.1314414022585859, bias: 0.111040810973832}
      stance_ankle: {phi_k_st: 0.3874045623060371, phi_k_sw: -1.3267928301764567, phi_a_st: -3.220694509878403, phi_a_sw: 0.6436865245533672, dphi_a_st: -0.4820999534572812, dphi_a_sw: 0.30180774464755117, DS: -0.3370749206132391, bias: -0.200271732142498}
      swing_ankle: {phi_il: 0.24778202298830002, phi_k_st: 0.11619661038154003, phi_k_sw: -0.3085383959758273, phi_a_sw: -0.3717483620082817, dphi_t_st: -0.23558359194026335, dphi_a_sw: -0.22738352504557188, DS: -0.09096594739348891, bias: -0.1704252825558566}
    init:
      upper_body: {phi_b: -0.1930207167154159, phi_il: 0.11251352540980546, phi_k_st: -0.0457264850540461, phi_k_sw: -0.031444112962691936, phi_a_sw: 0.2255428287637116, dphi_b: -0.307238711793093, dphi_k_sw: 0.18449197087278663, dphi_a_st: 0.18330512667374377, DS: 0.04244744098062633, bias: 0.17704466374514552}
      inter_leg: {phi_t_st: -0.07416444592204746, phi_il: 0.19653116506647877, phi_k_st: -0.2710874048991572, phi_k_sw: 0.017052913483635634, phi_a_sw: -0.05729840990965655, dphi_b: -0.22084690328079826, dphi_t_st: 0.3570446374415101, dphi_il: 0.26422392118844296, bias: 0.4260410719778542}
      stance_knee: {phi_k_st: 0.23090705567726202, dphi_k_st: 0.17141224607887476, DS: 0.3238328676203238, bias: 0.3534741904019257}
      swing_knee: {phi_k_st: 0.11214766224986916, phi_k_sw: -0.07489185263352877, phi_a_sw: 0.001432535468206392, dphi_t_st: 0.0852778204110858, dphi_il: -0.2004902521409704, dphi_k_sw: -0.42536902056177595, DS: -0.07349263586932887, bias: -0.34775114703968824}
      stance_ankle: {phi_k_st: 0.09198054627041428, phi_k_sw: 0.29766411221471023, phi_a_st: 0.5752200101400622, phi_a_sw: 0.01852657892594067, dphi_a_st: -0.6249034484999808, dphi_a_sw: -0.03996388060165724, DS: -0.30584846759860085, bias: 0.4061225744808437}
      swing_ankle: {phi_il: 0.22064362512596186, phi_k_st: 0.11010027586299832, phi_k_sw: -0.09475874067420396, phi_a_sw: 0.07888582405883865, dphi_t_st: 0.0434993384026808, dphi_a_sw: -0.34106516924997143, DS: 0.17734581342096747, bias: -0.054289815557837386}

- generation: 4245
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4718606127867076
    learning_rates: {upper_body: 0.9433240926047035, inter_leg: 0.48096847128647396, stance_knee: 0.9347297410016634, swing_knee: 0.35037642372040523, stance_ankle: 0.7329097988907382, swing_ankle: 0.09004556209263975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6679945070968005, phi_il: -0.6350867583387089, phi_k_st: -0.4532580229738117, phi_k_sw: -0.2290860048734279, phi_a_sw: 0.3186967758198062, dphi_b: 1.7499158952302314, dphi_k_sw: 0.8033009068687376, dphi_a_st: 0.25744973904889656, DS: -0.182559636261763, bias: 0.5760904322951959}
      inter_leg: {phi_t_st: -0.6439176517877451, phi_il: -1.8048720172808335, phi_k_st: -0.1900333153841211, phi_k_sw: -0.34395069891869773, phi_a_sw: 0.3655556591163328, dphi_b: 0.5266785052416486, dphi_t_st: -0.4757135203400599, dphi_il: -1.6595639073731505, bias: 1.0120618506560115}
      stance_knee: {phi_k_st: -2.237835412468878, dphi_k_st: -2.4379268468683506, DS: -0.22384374664371542, bias: 2.037718212743633}
      swing_knee: {phi_k_st: -0.12249587586267977, phi_k_sw: -0.004481768592420289, phi_a_sw: 0.20463430431777596, dphi_t_st: -0.25942194422258036, dphi_il: -0.27490527737937875, dphi_k_sw: -0.47978988497028174, DS: 0.1311134848473473, bias: 0.11101525635003173}
      stance_ankle: {phi_k_st: 0.38364597172346965, phi_k_sw: -1.3023011361019365, phi_a_st: -3.2182922258831868, phi_a_sw: 0.6265213684509235, dphi_a_st: -0.4894293376107762, dphi_a_sw: 0.3030443003444417, DS: -0.3351717547714069, bias: -0.20824811942717375}
      swing_ankle: {phi_il: 0.24706763952639257, phi_k_st: 0.11397252032164377, phi_k_sw: -0.3073670338126979, phi_a_sw: -0.3719511521689464, dphi_t_st: -0.23321755710244796, dphi_a_sw: -0.22696010421891025, DS: -0.09317535555306525, bias: -0.17042461969712475}
    init:
      upper_body: {phi_b: -0.192917820424078, phi_il: 0.11330376591999748, phi_k_st: -0.04715178397260649, phi_k_sw: -0.04087878105340047, phi_a_sw: 0.23358409443990097, dphi_b: -0.3076093270395809, dphi_k_sw: 0.18265719235099298, dphi_a_st: 0.17529843217071123, DS: 0.05936047798516044, bias: 0.17283648931291176}
      inter_leg: {phi_t_st: -0.0723289948824343, phi_il: 0.19357762663704153, phi_k_st: -0.2717514594634905, phi_k_sw: 0.01894970262906647, phi_a_sw: -0.07634698911518631, dphi_b: -0.21887737611015368, dphi_t_st: 0.3452473070697622, dphi_il: 0.2649298350351009, bias: 0.42936899949347446}
      stance_knee: {phi_k_st: 0.25223313055038726, dphi_k_st: 0.17689097956210226, DS: 0.3193363449985616, bias: 0.37540038826956595}
      swing_knee: {phi_k_st: 0.10866421680396322, phi_k_sw: -0.1025519720116676, phi_a_sw: 0.0005761715128527697, dphi_t_st: 0.08569640861118011, dphi_il: -0.20181672015222715, dphi_k_sw: -0.42093062229225986, DS: -0.07548761279097944, bias: -0.3477551589059616}
      stance_ankle: {phi_k_st: 0.0718181287605644, phi_k_sw: 0.3166857885558174, phi_a_st: 0.5790278151612802, phi_a_sw: -0.020827833098562683, dphi_a_st: -0.6153366481377675, dphi_a_sw: -0.0507507308028775, DS: -0.3049771268933493, bias: 0.3582258976789797}
      swing_ankle: {phi_il: 0.22056815083358858, phi_k_st: 0.11228276474586554, phi_k_sw: -0.09502346194355872, phi_a_sw: 0.07893126182930556, dphi_t_st: 0.04595653624400859, dphi_a_sw: -0.3417534275945281, DS: 0.17975424720665495, bias: -0.05489929795194859}

- generation: 4246
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.30912042671121176
    learning_rates: {upper_body: 0.9496023495910998, inter_leg: 0.5013623673759249, stance_knee: 0.9483894664330316, swing_knee: 0.34757855718311076, stance_ankle: 0.7340428578795516, swing_ankle: 0.0732287668484884}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6272547653539395, phi_il: -0.6545797198636703, phi_k_st: -0.4051886320830406, phi_k_sw: -0.20809285765534616, phi_a_sw: 0.3265424989115849, dphi_b: 1.7503321452410523, dphi_k_sw: 0.8248886302326607, dphi_a_st: 0.29284497699394463, DS: -0.17709862179611752, bias: 0.5608384724769143}
      inter_leg: {phi_t_st: -0.6414823078969278, phi_il: -1.819529110303412, phi_k_st: -0.1583093407696824, phi_k_sw: -0.34134724063918115, phi_a_sw: 0.3657494671507561, dphi_b: 0.5246827168155437, dphi_t_st: -0.47230010693282454, dphi_il: -1.6530504349726143, bias: 1.0150986117047403}
      stance_knee: {phi_k_st: -2.2244423219757317, dphi_k_st: -2.484287131736002, DS: -0.20858187088198576, bias: 2.0270010172711808}
      swing_knee: {phi_k_st: -0.11943008488089682, phi_k_sw: -0.000643333867043799, phi_a_sw: 0.2072741781320801, dphi_t_st: -0.2656115432781173, dphi_il: -0.27356013846300625, dphi_k_sw: -0.4896972174940573, DS: 0.12697495839635198, bias: 0.10598962666567288}
      stance_ankle: {phi_k_st: 0.360393807087411, phi_k_sw: -1.3094329956647262, phi_a_st: -3.2237734867966026, phi_a_sw: 0.6469326201867983, dphi_a_st: -0.4991386170862494, dphi_a_sw: 0.28400158420591926, DS: -0.37209105164303946, bias: -0.22128425986897376}
      swing_ankle: {phi_il: 0.247103353351686, phi_k_st: 0.11435583012404232, phi_k_sw: -0.31061316372118675, phi_a_sw: -0.3715888492019598, dphi_t_st: -0.23539581517546748, dphi_a_sw: -0.2261114053502466, DS: -0.0911767669198485, bias: -0.1727792057955141}
    init:
      upper_body: {phi_b: -0.16399708494161538, phi_il: 0.125373864610276, phi_k_st: -0.0482048177143217, phi_k_sw: -0.060412154603903576, phi_a_sw: 0.2153133190920846, dphi_b: -0.30378659523158413, dphi_k_sw: 0.18681603970257502, dphi_a_st: 0.17332316777618395, DS: 0.0428936335843794, bias: 0.16632868784277874}
      inter_leg: {phi_t_st: -0.0825787975680021, phi_il: 0.19450331459188874, phi_k_st: -0.2461775922586914, phi_k_sw: 0.010137219212034629, phi_a_sw: -0.06429883272265734, dphi_b: -0.22273335779073394, dphi_t_st: 0.3411989279703696, dphi_il: 0.23958688227395644, bias: 0.4225871964740751}
      stance_knee: {phi_k_st: 0.24011230444116496, dphi_k_st: 0.16813686993444565, DS: 0.3394879087957325, bias: 0.354892128599525}
      swing_knee: {phi_k_st: 0.12077387401620332, phi_k_sw: -0.07663105099930195, phi_a_sw: 0.0047441551795011075, dphi_t_st: 0.08262536035250545, dphi_il: -0.20475790609877342, dphi_k_sw: -0.4365265331485205, DS: -0.08612792122602407, bias: -0.3549279101730028}
      stance_ankle: {phi_k_st: 0.09897828303927717, phi_k_sw: 0.3198761395913174, phi_a_st: 0.5823634421403001, phi_a_sw: -0.017300325493886083, dphi_a_st: -0.5312510287140231, dphi_a_sw: -0.049753939859497234, DS: -0.3128944814145108, bias: 0.357833896761766}
      swing_ankle: {phi_il: 0.21985694723275973, phi_k_st: 0.11363543686114308, phi_k_sw: -0.09270114182913178, phi_a_sw: 0.07766458027900214, dphi_t_st: 0.04493283518144055, dphi_a_sw: -0.3416470589876856, DS: 0.18084186499546798, bias: -0.05156291984941085}

- generation: 4247
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3298698391794166
    learning_rates: {upper_body: 0.9278089628162322, inter_leg: 0.4835158724447403, stance_knee: 0.9468393839439078, swing_knee: 0.35424879954418714, stance_ankle: 0.7230900649173989, swing_ankle: 0.06164826905917964}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6614828552604084, phi_il: -0.6298411016203027, phi_k_st: -0.4310795027811096, phi_k_sw: -0.22786598933573282, phi_a_sw: 0.31119594572871795, dphi_b: 1.7555230491010847, dphi_k_sw: 0.8088797208548685, dphi_a_st: 0.26452960351856913, DS: -0.18426095946739196, bias: 0.5751428039632542}
      inter_leg: {phi_t_st: -0.6443448423523727, phi_il: -1.8221464041054152, phi_k_st: -0.18290765890265986, phi_k_sw: -0.336175384842726, phi_a_sw: 0.376767242406262, dphi_b: 0.5592564727251206, dphi_t_st: -0.47328099714357025, dphi_il: -1.6616447785245578, bias: 1.0187564708454573}
      stance_knee: {phi_k_st: -2.2319615208897545, dphi_k_st: -2.4438300589826696, DS: -0.21346472111038306, bias: 2.034528318090636}
      swing_knee: {phi_k_st: -0.10513874151257736, phi_k_sw: 0.005305381949770342, phi_a_sw: 0.20711493474114187, dphi_t_st: -0.25486552206552326, dphi_il: -0.28104974819447787, dphi_k_sw: -0.4837484975534526, DS: 0.12723426018315387, bias: 0.11010973170062281}
      stance_ankle: {phi_k_st: 0.387989485166365, phi_k_sw: -1.3330703810175142, phi_a_st: -3.2227191804617843, phi_a_sw: 0.6406393675288016, dphi_a_st: -0.4816224840631817, dphi_a_sw: 0.30426461809102984, DS: -0.3394380471862414, bias: -0.17414340328963143}
      swing_ankle: {phi_il: 0.2482477662014258, phi_k_st: 0.11449991024077831, phi_k_sw: -0.3097233112163832, phi_a_sw: -0.37181927900278045, dphi_t_st: -0.2345779507423464, dphi_a_sw: -0.22801401973013452, DS: -0.0911124311113171, bias: -0.17017558724516968}
    init:
      upper_body: {phi_b: -0.1882359219228401, phi_il: 0.10808212903530305, phi_k_st: -0.04335775433696756, phi_k_sw: -0.018170575077791906, phi_a_sw: 0.2032848471347006, dphi_b: -0.3099746805491891, dphi_k_sw: 0.1784596399287203, dphi_a_st: 0.1785508430923741, DS: 0.048577451189369215, bias: 0.16695266678061885}
      inter_leg: {phi_t_st: -0.07532114585241985, phi_il: 0.19736995316823164, phi_k_st: -0.2727460372786746, phi_k_sw: 0.011161773846805398, phi_a_sw: -0.028119096696232, dphi_b: -0.20083836393961094, dphi_t_st: 0.3729564289713767, dphi_il: 0.26805006975168155, bias: 0.4237507554108755}
      stance_knee: {phi_k_st: 0.2301023567917563, dphi_k_st: 0.18797515096962444, DS: 0.36970776907467656, bias: 0.3804208919099946}
      swing_knee: {phi_k_st: 0.11612469196648964, phi_k_sw: -0.07185356887960498, phi_a_sw: -0.007052761391012935, dphi_t_st: 0.08756036355935459, dphi_il: -0.20139002865231898, dphi_k_sw: -0.42650042082098477, DS: -0.08364061233744227, bias: -0.34869806518715457}
      stance_ankle: {phi_k_st: 0.09446287045819667, phi_k_sw: 0.2920185134839946, phi_a_st: 0.5772762096825824, phi_a_sw: 0.015614652187533436, dphi_a_st: -0.6262124929413475, dphi_a_sw: -0.04717137288118989, DS: -0.31159636538466545, bias: 0.37196609615558607}
      swing_ankle: {phi_il: 0.21497264415694148, phi_k_st: 0.10975197290205095, phi_k_sw: -0.09455008903911052, phi_a_sw: 0.07890040171461248, dphi_t_st: 0.04413550075711416, dphi_a_sw: -0.3421235464661203, DS: 0.17706753396982913, bias: -0.054266150506083646}

- generation: 4248
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.33751622733634756
    learning_rates: {upper_body: 0.9276105189345117, inter_leg: 0.4809608972154063, stance_knee: 0.9478909070746019, swing_knee: 0.35279219832150643, stance_ankle: 0.723817235759739, swing_ankle: 0.07054262745509557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6672974028617358, phi_il: -0.6256307988665751, phi_k_st: -0.43275941809133506, phi_k_sw: -0.221497573767275, phi_a_sw: 0.3079427700670228, dphi_b: 1.7564908911687922, dphi_k_sw: 0.8202756091294106, dphi_a_st: 0.2604360249056835, DS: -0.18249148447591088, bias: 0.5767554416944648}
      inter_leg: {phi_t_st: -0.64175277092263, phi_il: -1.8239174323392304, phi_k_st: -0.18332905619125764, phi_k_sw: -0.334522759070767, phi_a_sw: 0.37446533339486815, dphi_b: 0.5555762579232985, dphi_t_st: -0.47449448165246544, dphi_il: -1.6567248142601543, bias: 1.0149228129407526}
      stance_knee: {phi_k_st: -2.224195344635337, dphi_k_st: -2.4525631302295063, DS: -0.2179846042543948, bias: 2.0330705673442866}
      swing_knee: {phi_k_st: -0.10488941626169851, phi_k_sw: 0.007337122864742281, phi_a_sw: 0.20598814593399825, dphi_t_st: -0.25296449516957104, dphi_il: -0.28257257740198305, dphi_k_sw: -0.4830473562147006, DS: 0.12795325820587794, bias: 0.10834054363035603}
      stance_ankle: {phi_k_st: 0.39217239774737034, phi_k_sw: -1.327556815119497, phi_a_st: -3.2232879962328567, phi_a_sw: 0.6387682183221419, dphi_a_st: -0.48387361270975965, dphi_a_sw: 0.29606578423542507, DS: -0.34532898267881795, bias: -0.17363398832900018}
      swing_ankle: {phi_il: 0.24811065488056958, phi_k_st: 0.114305512921737, phi_k_sw: -0.30957767825484195, phi_a_sw: -0.37168273265644414, dphi_t_st: -0.23495269893902168, dphi_a_sw: -0.22777230097382006, DS: -0.09137880513461871, bias: -0.17057881548791756}
    init:
      upper_body: {phi_b: -0.19386877328695054, phi_il: 0.10986361731269512, phi_k_st: -0.044671308934048325, phi_k_sw: -0.019504756858449896, phi_a_sw: 0.20009997439753907, dphi_b: -0.3138689716917008, dphi_k_sw: 0.17457601764003097, dphi_a_st: 0.17192666213241836, DS: 0.05210232815682752, bias: 0.168667445814137}
      inter_leg: {phi_t_st: -0.07537709023366837, phi_il: 0.19817345029289007, phi_k_st: -0.27536228930296847, phi_k_sw: 0.013324587629544738, phi_a_sw: -0.02765847149597869, dphi_b: -0.20328083891504903, dphi_t_st: 0.37341517592179574, dphi_il: 0.26638815933344434, bias: 0.424945215278568}
      stance_knee: {phi_k_st: 0.23066386988429108, dphi_k_st: 0.18732349143575788, DS: 0.37062058688649996, bias: 0.38035231768281325}
      swing_knee: {phi_k_st: 0.1134677969218946, phi_k_sw: -0.07380800501617257, phi_a_sw: -0.0056633951046951726, dphi_t_st: 0.08870394782098631, dphi_il: -0.2024105278587437, dphi_k_sw: -0.4288254112184959, DS: -0.0821194024813721, bias: -0.3515565467380812}
      stance_ankle: {phi_k_st: 0.09139603879510104, phi_k_sw: 0.2919239205175521, phi_a_st: 0.5801843841592564, phi_a_sw: 0.021353394264761804, dphi_a_st: -0.6260292931916368, dphi_a_sw: -0.04547276166874294, DS: -0.3097954356242389, bias: 0.372182248304918}
      swing_ankle: {phi_il: 0.2150445298757137, phi_k_st: 0.10978384959523176, phi_k_sw: -0.09450354616091598, phi_a_sw: 0.07883970497250951, dphi_t_st: 0.044557217336504175, dphi_a_sw: -0.34207029568543035, DS: 0.17622290382023378, bias: -0.05500392947269317}

- generation: 4249
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3417418625392895
    learning_rates: {upper_body: 0.9317442472128297, inter_leg: 0.473856751413302, stance_knee: 0.9176880674789095, swing_knee: 0.35337852491999183, stance_ankle: 0.7229273625262269, swing_ankle: 0.09760654564183723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6258340310318313, phi_il: -0.641193013712755, phi_k_st: -0.4440689648911651, phi_k_sw: -0.2251756869863588, phi_a_sw: 0.3095098846038138, dphi_b: 1.7601108173542888, dphi_k_sw: 0.8115333451954813, dphi_a_st: 0.3544261782620032, DS: -0.17476897044850906, bias: 0.5631156748522971}
      inter_leg: {phi_t_st: -0.6486477809476867, phi_il: -1.8215381997869304, phi_k_st: -0.18991714713616192, phi_k_sw: -0.32980117675120896, phi_a_sw: 0.36164600903530947, dphi_b: 0.5212811848296347, dphi_t_st: -0.46298844220200747, dphi_il: -1.642995381211399, bias: 1.0154781450379724}
      stance_knee: {phi_k_st: -2.227701071153751, dphi_k_st: -2.422603002786219, DS: -0.2489496402255653, bias: 2.0268059157888083}
      swing_knee: {phi_k_st: -0.12433668462870943, phi_k_sw: 0.0010367346712807967, phi_a_sw: 0.20680172987126472, dphi_t_st: -0.2646741440941468, dphi_il: -0.25978801119171974, dphi_k_sw: -0.496267295589971, DS: 0.12391295561473797, bias: 0.11576758463842342}
      stance_ankle: {phi_k_st: 0.3707592438538687, phi_k_sw: -1.2951684519883995, phi_a_st: -3.2141308241119724, phi_a_sw: 0.6511538789183879, dphi_a_st: -0.49653028151970374, dphi_a_sw: 0.28151539283930155, DS: -0.33256219905968176, bias: -0.18784691974571704}
      swing_ankle: {phi_il: 0.24583700428907498, phi_k_st: 0.11496309090782975, phi_k_sw: -0.3089158743253196, phi_a_sw: -0.3726842396171189, dphi_t_st: -0.236955729125148, dphi_a_sw: -0.22743368940690714, DS: -0.09165396158062347, bias: -0.1713096701751391}
    init:
      upper_body: {phi_b: -0.13232401959154644, phi_il: 0.1449226309867447, phi_k_st: -0.042097320255192465, phi_k_sw: -0.010662607040922496, phi_a_sw: 0.23221362700104226, dphi_b: -0.2957781914526318, dphi_k_sw: 0.17522620652140516, dphi_a_st: 0.21679172663902394, DS: 0.042833910492860394, bias: 0.17238775566335263}
      inter_leg: {phi_t_st: -0.06810576743760235, phi_il: 0.19979063413805126, phi_k_st: -0.27062180925287627, phi_k_sw: 0.011768380914655062, phi_a_sw: -0.03381850754022228, dphi_b: -0.2294896196790882, dphi_t_st: 0.33835099440719, dphi_il: 0.24469182737123465, bias: 0.4380881173472491}
      stance_knee: {phi_k_st: 0.2480507498270626, dphi_k_st: 0.1767052660292163, DS: 0.3446249878943137, bias: 0.36776623001994063}
      swing_knee: {phi_k_st: 0.11346071859822503, phi_k_sw: -0.07143347782307008, phi_a_sw: 0.009894740418703259, dphi_t_st: 0.09153056943636895, dphi_il: -0.2021080167771489, dphi_k_sw: -0.4321945971440118, DS: -0.07448633485777663, bias: -0.30505107715949425}
      stance_ankle: {phi_k_st: 0.07832336504613996, phi_k_sw: 0.3131658712974934, phi_a_st: 0.584451435490233, phi_a_sw: -0.028045289949288062, dphi_a_st: -0.6430989720216922, dphi_a_sw: -0.04770896108192223, DS: -0.31326894890464274, bias: 0.40680827409572845}
      swing_ankle: {phi_il: 0.2211303757357885, phi_k_st: 0.10901866473647989, phi_k_sw: -0.09492824435012366, phi_a_sw: 0.08314241902524915, dphi_t_st: 0.04731906951849307, dphi_a_sw: -0.3354780712866657, DS: 0.17848022299415997, bias: -0.05076996127208317}

- generation: 4250
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4270024790921289
    learning_rates: {upper_body: 0.9112418276884628, inter_leg: 0.4988114450853464, stance_knee: 0.9617620932758464, swing_knee: 0.3885779960675393, stance_ankle: 0.7417084204497914, swing_ankle: 0.08863225554803221}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6655148928522556, phi_il: -0.6503581853759606, phi_k_st: -0.4191518255384969, phi_k_sw: -0.23269339228780092, phi_a_sw: 0.35257137307176395, dphi_b: 1.7529307762078892, dphi_k_sw: 0.8204722019435294, dphi_a_st: 0.2757710605614122, DS: -0.1757802253265597, bias: 0.5727811420764265}
      inter_leg: {phi_t_st: -0.6385417159773858, phi_il: -1.8232193413755542, phi_k_st: -0.17985472304520472, phi_k_sw: -0.3480739500566735, phi_a_sw: 0.36741680660797343, dphi_b: 0.5190912044188832, dphi_t_st: -0.4792695944372914, dphi_il: -1.6512996930030464, bias: 1.0045389075140894}
      stance_knee: {phi_k_st: -2.233841877154484, dphi_k_st: -2.472439732150645, DS: -0.22947905058397555, bias: 2.072830408056274}
      swing_knee: {phi_k_st: -0.1103157054301346, phi_k_sw: 0.004878763492741949, phi_a_sw: 0.212273125028969, dphi_t_st: -0.26409845751508576, dphi_il: -0.25943143109940126, dphi_k_sw: -0.48019088309402613, DS: 0.13409125351114878, bias: 0.11049504321271991}
      stance_ankle: {phi_k_st: 0.3613261294334127, phi_k_sw: -1.2990726499021652, phi_a_st: -3.2386430198421152, phi_a_sw: 0.6551567985765592, dphi_a_st: -0.4916781420275206, DS: -0.3321609928010145, bias: -0.22138221870464067}
      swing_ankle: {phi_il: 0.2481504163616347, phi_k_st: 0.11405642972995644, phi_k_sw: -0.309195443834686, phi_a_sw: -0.370621293802882, dphi_t_st: -0.23509625429455375, dphi_a_sw: -0.22680772498339097, DS: -0.09183227431240988, bias: -0.17071669723320196}
    init:
      upper_body: {phi_b: -0.17555208636633618, phi_il: 0.1334530215130208, phi_k_st: -0.036810878704193355, phi_k_sw: -0.027921110067300005, phi_a_sw: 0.20780438316288072, dphi_b: -0.3027442177962375, dphi_k_sw: 0.15647190993632676, dphi_a_st: 0.19017755623523871, DS: 0.03893954324058169, bias: 0.17705281795660197}
      inter_leg: {phi_t_st: -0.07457796902764086, phi_il: 0.18866660299031748, phi_k_st: -0.23462573049820226, phi_k_sw: 0.023339146519888297, phi_a_sw: -0.0829390412722168, dphi_b: -0.22435896049632434, dphi_t_st: 0.3504915968747069, dphi_il: 0.2680639280255473, bias: 0.4180382883940287}
      stance_knee: {phi_k_st: 0.27804605551161793, dphi_k_st: 0.1460410251241949, DS: 0.39103903316541344, bias: 0.3460337360616051}
      swing_knee: {phi_k_st: 0.11656409341762275, phi_k_sw: -0.08234447461021735, phi_a_sw: 0.005543719325218448, dphi_t_st: 0.07893995328639504, dphi_il: -0.2102752112851678, dphi_k_sw: -0.4189200397342728, DS: -0.08520270070938868, bias: -0.3446486432703295}
      stance_ankle: {phi_k_st: 0.09693362217194217, phi_k_sw: 0.31984601317363737, phi_a_st: 0.567346604585956, phi_a_sw: -0.01569708118483059, dphi_a_st: -0.5153947734690645, DS: -0.30955803213272637, bias: 0.3719229740404055}
      swing_ankle: {phi_il: 0.21462325336167817, phi_k_st: 0.1114622316030033, phi_k_sw: -0.09472513309361766, phi_a_sw: 0.07880064816606755, dphi_t_st: 0.04682759201153358, dphi_a_sw: -0.34298969591174183, DS: 0.1795052508668274, bias: -0.05444375960459648}

- generation: 4251
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3078622949622878
    learning_rates: {upper_body: 0.929222923386311, inter_leg: 0.4805675868415628, stance_knee: 0.9242219715944918, swing_knee: 0.3532748560508322, stance_ankle: 0.7305329136478912, swing_ankle: 0.07673431073724514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6268154347939057, phi_il: -0.635426944849181, phi_k_st: -0.4503894013808304, phi_k_sw: -0.2027464713266655, phi_a_sw: 0.30341201761675124, dphi_b: 1.75983139023151, dphi_k_sw: 0.8074476051785646, dphi_a_st: 0.3411530955602295, DS: -0.17398413173826988, bias: 0.5638310467990395}
      inter_leg: {phi_t_st: -0.6389134740062075, phi_il: -1.815899221893824, phi_k_st: -0.19752712382192125, phi_k_sw: -0.34705176356998646, phi_a_sw: 0.35332499157983543, dphi_b: 0.5278612139157822, dphi_t_st: -0.47719182031709706, dphi_il: -1.6427101358572485, bias: 1.0124270262738515}
      stance_knee: {phi_k_st: -2.220437855689386, dphi_k_st: -2.4269903328611724, DS: -0.24812748725749048, bias: 2.02195227303888}
      swing_knee: {phi_k_st: -0.10598735222525746, phi_k_sw: 0.002467252101792548, phi_a_sw: 0.2126935572063536, dphi_t_st: -0.2653399149625913, dphi_il: -0.2615332136841327, dphi_k_sw: -0.4964566614280676, DS: 0.12740377211366197, bias: 0.10870325199179633}
      stance_ankle: {phi_k_st: 0.3746232464146548, phi_k_sw: -1.2982060359053595, phi_a_st: -3.220443149650793, phi_a_sw: 0.6482061802263456, dphi_a_st: -0.49331261110072117, dphi_a_sw: 0.27914835183383385, DS: -0.33391777890303115, bias: -0.1914285566095537}
      swing_ankle: {phi_il: 0.24717761199540797, phi_k_st: 0.11375424229059694, phi_k_sw: -0.30928793312209985, phi_a_sw: -0.37275146430587236, dphi_t_st: -0.23681349791579162, dphi_a_sw: -0.2280390144683751, DS: -0.09100509984689228, bias: -0.17169760429444328}
    init:
      upper_body: {phi_b: -0.13158612758198512, phi_il: 0.13927709780338296, phi_k_st: -0.05133918307040623, phi_k_sw: -0.011488227246337206, phi_a_sw: 0.22417422500304268, dphi_b: -0.29002631201750717, dphi_k_sw: 0.17193052151909022, dphi_a_st: 0.21257109310906647, DS: 0.07744468735836071, bias: 0.1732160491746182}
      inter_leg: {phi_t_st: -0.07106966374038799, phi_il: 0.1773099486356638, phi_k_st: -0.27439692403745614, phi_k_sw: 0.008098771420603789, phi_a_sw: -0.028301627774317897, dphi_b: -0.21179726394349868, dphi_t_st: 0.3406357755874652, dphi_il: 0.247272922005305, bias: 0.4362672627455679}
      stance_knee: {phi_k_st: 0.26905271803084696, dphi_k_st: 0.18018916311860456, DS: 0.34461620449801, bias: 0.3659894293667243}
      swing_knee: {phi_k_st: 0.1263445926352643, phi_k_sw: -0.07048513404886596, phi_a_sw: 0.00023134625032373324, dphi_t_st: 0.08992037012919553, dphi_il: -0.19810829415905654, dphi_k_sw: -0.43240763611591904, DS: -0.07746172975087852, bias: -0.3474774866133482}
      stance_ankle: {phi_k_st: 0.08123653128435535, phi_k_sw: 0.3133756182377626, phi_a_st: 0.5752765875607369, phi_a_sw: -0.018168702775427585, dphi_a_st: -0.6473534809849579, dphi_a_sw: -0.0591757848087008, DS: -0.2881708851117444, bias: 0.40801044404942394}
      swing_ankle: {phi_il: 0.2207718813190882, phi_k_st: 0.11003396953387745, phi_k_sw: -0.09556958372921483, phi_a_sw: 0.08281032933873068, dphi_t_st: 0.04765111551211703, dphi_a_sw: -0.34121216866270515, DS: 0.17803124652626665, bias: -0.0500249425105363}

- generation: 4252
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.31897860424808827
    learning_rates: {upper_body: 0.9323100494863328, inter_leg: 0.4743427148269236, stance_knee: 0.899674113332897, swing_knee: 0.35111758081803485, stance_ankle: 0.72918165065293, swing_ankle: 0.09776132916356489}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6225228086596633, phi_il: -0.641903232558364, phi_k_st: -0.44616825000504917, phi_k_sw: -0.2317260602830468, phi_a_sw: 0.30200113810114143, dphi_b: 1.7619856291674354, dphi_k_sw: 0.8008117125021625, dphi_a_st: 0.3537368596965039, DS: -0.16933905668240126, bias: 0.5582630006813412}
      inter_leg: {phi_t_st: -0.6487070077255874, phi_il: -1.8216119237076347, phi_k_st: -0.19195526105765937, phi_k_sw: -0.3336087509941541, phi_a_sw: 0.36003430902938127, dphi_b: 0.5179626781961616, dphi_t_st: -0.4607170578032453, dphi_il: -1.6423310730482665, bias: 1.0164832393667964}
      stance_knee: {phi_k_st: -2.2321773455185103, dphi_k_st: -2.4175549971527697, DS: -0.2431131133112197, bias: 2.024562935023465}
      swing_knee: {phi_k_st: -0.12264770501633881, phi_k_sw: 0.0028747343482658245, phi_a_sw: 0.20368003326866568, dphi_t_st: -0.26135333400326266, dphi_il: -0.26098514053760596, dphi_k_sw: -0.49880923186847853, DS: 0.12360080787306264, bias: 0.11654347991753464}
      stance_ankle: {phi_k_st: 0.36568367113474703, phi_k_sw: -1.2980144202549473, phi_a_st: -3.2193317721323824, phi_a_sw: 0.6532552240330787, dphi_a_st: -0.48663694995038803, dphi_a_sw: 0.2720977697952995, DS: -0.333679059663028, bias: -0.18210246224792015}
      swing_ankle: {phi_il: 0.24554010060911496, phi_k_st: 0.11540651388107899, phi_k_sw: -0.30892920519241157, phi_a_sw: -0.3725642022526432, dphi_t_st: -0.23748918193304086, dphi_a_sw: -0.22688154904081378, DS: -0.091251046412517, bias: -0.17221852580901115}
    init:
      upper_body: {phi_b: -0.11917604333120321, phi_il: 0.1419012030151107, phi_k_st: -0.044208648590364594, phi_k_sw: -0.00927611520118841, phi_a_sw: 0.22384497093756808, dphi_b: -0.2934009988621004, dphi_k_sw: 0.16749620964239306, dphi_a_st: 0.2140950505408099, DS: 0.046848188501882, bias: 0.17476621851055307}
      inter_leg: {phi_t_st: -0.06979822536697342, phi_il: 0.1968414067246343, phi_k_st: -0.26920068782784023, phi_k_sw: 0.009830108484752386, phi_a_sw: -0.03753163655660354, dphi_b: -0.23232779508367035, dphi_t_st: 0.3402252831136022, dphi_il: 0.24387512923463087, bias: 0.4412935958166822}
      stance_knee: {phi_k_st: 0.2428848516861451, dphi_k_st: 0.182811376651437, DS: 0.34133110854120385, bias: 0.36383388756848467}
      swing_knee: {phi_k_st: 0.11257148638099584, phi_k_sw: -0.06987734353259628, phi_a_sw: 0.015051181837586466, dphi_t_st: 0.09490615137041086, dphi_il: -0.20517263334323826, dphi_k_sw: -0.4341653544641176, DS: -0.07343952635544328, bias: -0.3015873561919644}
      stance_ankle: {phi_k_st: 0.08434586200223203, phi_k_sw: 0.3162951496985483, phi_a_st: 0.5855124469622063, phi_a_sw: -0.02163889999565926, dphi_a_st: -0.6356867835158821, dphi_a_sw: -0.04090878310639588, DS: -0.3233927508342008, bias: 0.40942625905402874}
      swing_ankle: {phi_il: 0.220659416207995, phi_k_st: 0.10914127888090458, phi_k_sw: -0.09520459106782764, phi_a_sw: 0.08287518499347123, dphi_t_st: 0.04762160092200574, dphi_a_sw: -0.33602809257152727, DS: 0.17798235218608027, bias: -0.05045307688634026}

- generation: 4253
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3242679464224275
    learning_rates: {upper_body: 0.9376183361791871, inter_leg: 0.47639676653342244, stance_knee: 0.9131508242096413, swing_knee: 0.36410141761778314, stance_ankle: 0.7325125324517346, swing_ankle: 0.0778008499573529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6482794196411032, phi_il: -0.6444519541079267, phi_k_st: -0.4369471598881877, phi_k_sw: -0.22039618182500048, phi_a_sw: 0.31071139359392597, dphi_b: 1.7692201576414954, dphi_k_sw: 0.8208786630742978, dphi_a_st: 0.35894472490139073, DS: -0.17233260719519614, bias: 0.5648383607440509}
      inter_leg: {phi_t_st: -0.6451631940267422, phi_il: -1.8207889432718023, phi_k_st: -0.19142268675976806, phi_k_sw: -0.3271210990480563, phi_a_sw: 0.36177786965850633, dphi_b: 0.5190308240794917, dphi_t_st: -0.4725084666451972, dphi_il: -1.6405198398524048, bias: 1.0140658863014145}
      stance_knee: {phi_k_st: -2.220134537080947, dphi_k_st: -2.4222011659012246, DS: -0.22360210273026193, bias: 2.0311479429997146}
      swing_knee: {phi_k_st: -0.11284579521002099, phi_k_sw: 0.0006129176211890344, phi_a_sw: 0.2051873157185682, dphi_t_st: -0.2642892300988488, dphi_il: -0.27333660949427097, dphi_k_sw: -0.49806321678554616, DS: 0.13422952943940772, bias: 0.11789066213633431}
      stance_ankle: {phi_k_st: 0.3900598248406808, phi_k_sw: -1.3287591200186593, phi_a_st: -3.2203613558840614, phi_a_sw: 0.6595047067162668, dphi_a_st: -0.47976920088460195, dphi_a_sw: 0.28347933347721965, DS: -0.3315359969630077, bias: -0.1834799675006806}
      swing_ankle: {phi_il: 0.2460903788705633, phi_k_st: 0.11412489610075079, phi_k_sw: -0.3082219693999325, phi_a_sw: -0.37238574465504265, dphi_t_st: -0.23646049969758093, dphi_a_sw: -0.2280700723356052, DS: -0.09056245749341806, bias: -0.17194921037944108}
    init:
      upper_body: {phi_b: -0.20847463601160285, phi_il: 0.14848062068699244, phi_k_st: -0.043836021930211334, phi_k_sw: -0.0013185002425888763, phi_a_sw: 0.23493430104372506, dphi_b: -0.2980860293228333, dphi_k_sw: 0.15558428597103133, dphi_a_st: 0.21371318734815017, DS: 0.04440819054635052, bias: 0.17635675358009684}
      inter_leg: {phi_t_st: -0.06623999699828508, phi_il: 0.19687204030189073, phi_k_st: -0.27011433253000067, phi_k_sw: 0.011782734245816563, phi_a_sw: -0.03737626053126624, dphi_b: -0.21912919364280642, dphi_t_st: 0.3686649479990175, dphi_il: 0.2451358572741753, bias: 0.42497081152675004}
      stance_knee: {phi_k_st: 0.2525002153141656, dphi_k_st: 0.18345152245664506, DS: 0.34428924738341615, bias: 0.36721153180024446}
      swing_knee: {phi_k_st: 0.11400080444784252, phi_k_sw: -0.07018214297489818, phi_a_sw: 0.008172177622210324, dphi_t_st: 0.09426225356869959, dphi_il: -0.19881053737897506, dphi_k_sw: -0.4303060801572895, DS: -0.07421322285910201, bias: -0.30635661265675734}
      stance_ankle: {phi_k_st: 0.10353228876462149, phi_k_sw: 0.2789027652625773, phi_a_st: 0.5929584760301112, phi_a_sw: -0.03018105184624412, dphi_a_st: -0.6187163103298048, dphi_a_sw: -0.031923746940003134, DS: -0.3196765282456624, bias: 0.37145252841642884}
      swing_ankle: {phi_il: 0.2209854915949592, phi_k_st: 0.10935302280017245, phi_k_sw: -0.09611925876092232, phi_a_sw: 0.08270801750462585, dphi_t_st: 0.04760583511954348, dphi_a_sw: -0.33590785078617874, DS: 0.1774875137128701, bias: -0.04994731940865298}

- generation: 4254
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3351800028092543
    learning_rates: {upper_body: 0.9349825165394067, inter_leg: 0.46586013308480606, stance_knee: 0.9476933202860561, swing_knee: 0.34464379848938453, stance_ankle: 0.71467492155676, swing_ankle: 0.09397214256404972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6426702037549321, phi_il: -0.6418649827674606, phi_k_st: -0.44649450711531485, phi_k_sw: -0.2271623062237807, phi_a_sw: 0.30487407355949336, dphi_b: 1.7755840072439935, dphi_k_sw: 0.8129433623016692, dphi_a_st: 0.27824189650142084, DS: -0.18487033622953025, bias: 0.5603092686029517}
      inter_leg: {phi_t_st: -0.6484740101491064, phi_il: -1.8213777378198923, phi_k_st: -0.1748452138116777, phi_k_sw: -0.35149539634928423, phi_a_sw: 0.35805095374392837, dphi_b: 0.5259018968974294, dphi_t_st: -0.468009512782514, dphi_il: -1.6658120335194293, bias: 1.0132365657350972}
      stance_knee: {phi_k_st: -2.2226915213834637, dphi_k_st: -2.4315083957865795, DS: -0.2123682522650444, bias: 1.9972078989772883}
      swing_knee: {phi_k_st: -0.12042303826471566, phi_k_sw: 0.003026858930108006, phi_a_sw: 0.20411985051569842, dphi_t_st: -0.2661748553596824, dphi_il: -0.2681981238605558, dphi_k_sw: -0.5005736815332099, DS: 0.13125793792826632, bias: 0.11516664407350255}
      stance_ankle: {phi_k_st: 0.37198076792627116, phi_k_sw: -1.293479555970267, phi_a_st: -3.2057642946330396, phi_a_sw: 0.6556202880098329, dphi_a_st: -0.47793180551993414, dphi_a_sw: 0.27843204117476994, DS: -0.33315842876470725, bias: -0.18137600501114393}
      swing_ankle: {phi_il: 0.24347756843499044, phi_k_st: 0.1136675379211661, phi_k_sw: -0.3104483309954669, phi_a_sw: -0.37098778645881, dphi_t_st: -0.23504618142809944, dphi_a_sw: -0.2260202436438905, DS: -0.09042600853834279, bias: -0.17185370455475213}
    init:
      upper_body: {phi_b: -0.1267412052080196, phi_il: 0.1475575526685458, phi_k_st: -0.03702567827650544, phi_k_sw: -0.01195653750063239, phi_a_sw: 0.23335098423356904, dphi_b: -0.2904089502791036, dphi_k_sw: 0.16980384842046617, dphi_a_st: 0.1765131961352441, DS: 0.04245288489283506, bias: 0.17464624553742408}
      inter_leg: {phi_t_st: -0.06867580712701188, phi_il: 0.19340122197982174, phi_k_st: -0.2616880218265394, phi_k_sw: 0.017849691811463703, phi_a_sw: -0.05069366633639776, dphi_b: -0.2303686274175651, dphi_t_st: 0.3699551175389686, dphi_il: 0.2536171533155991, bias: 0.43726856487155985}
      stance_knee: {phi_k_st: 0.24755968358927233, dphi_k_st: 0.17106949437404498, DS: 0.3665175020379872, bias: 0.36962104533071793}
      swing_knee: {phi_k_st: 0.10929652034332529, phi_k_sw: -0.07144543231632365, phi_a_sw: -0.008767329155910634, dphi_t_st: 0.09531317636326382, dphi_il: -0.19813411920607088, dphi_k_sw: -0.4432749215376553, DS: -0.08137423852847671, bias: -0.30645632479896073}
      stance_ankle: {phi_k_st: 0.08809630568337545, phi_k_sw: 0.31218880716567293, phi_a_st: 0.5919449473284589, phi_a_sw: -0.030954951316838713, dphi_a_st: -0.6352665338369305, dphi_a_sw: -0.04403909415347425, DS: -0.3271999242669317, bias: 0.399853464901436}
      swing_ankle: {phi_il: 0.2203781761075682, phi_k_st: 0.10916562808586407, phi_k_sw: -0.09583543756839252, phi_a_sw: 0.07661625572106835, dphi_t_st: 0.04546503611749233, dphi_a_sw: -0.3425207569041181, DS: 0.17835978513763057, bias: -0.049867859882362864}

- generation: 4255
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29544674574158536
    learning_rates: {upper_body: 0.9521891939172156, inter_leg: 0.47085551300014883, stance_knee: 0.9301281136077637, swing_knee: 0.3700035194031612, stance_ankle: 0.7177518092061866, swing_ankle: 0.09738123158763123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6289563667949125, phi_il: -0.6381243719933803, phi_k_st: -0.43962406036479196, phi_k_sw: -0.22516273532079814, phi_a_sw: 0.29897764876393523, dphi_b: 1.766478100692997, dphi_k_sw: 0.8182726551585711, dphi_a_st: 0.3038145072399689, DS: -0.16515106716517058, bias: 0.5668776891819626}
      inter_leg: {phi_t_st: -0.6421420181657546, phi_il: -1.82055292652887, phi_k_st: -0.18593721663723525, phi_k_sw: -0.3468741589696904, phi_a_sw: 0.3662211666641776, dphi_b: 0.531670853650571, dphi_t_st: -0.46326592806771105, dphi_il: -1.6325776060289896, bias: 1.0212210041691618}
      stance_knee: {phi_k_st: -2.239836914567512, dphi_k_st: -2.435790273258559, DS: -0.2242265688757527, bias: 2.025693277480622}
      swing_knee: {phi_k_st: -0.12387911080721511, phi_k_sw: 0.004766661664541389, phi_a_sw: 0.21260121277493077, dphi_t_st: -0.25318707817301034, dphi_il: -0.2609903962791325, dphi_k_sw: -0.49751850498661027, DS: 0.1337429392192691, bias: 0.11063019106626934}
      stance_ankle: {phi_k_st: 0.36938070581556776, phi_k_sw: -1.2981911630761598, phi_a_st: -3.2029630439155627, phi_a_sw: 0.658509322206359, dphi_a_st: -0.486795083383057, dphi_a_sw: 0.25242121742083345, DS: -0.32521286778604186, bias: -0.2058764689498801}
      swing_ankle: {phi_il: 0.2481521831867181, phi_k_st: 0.11499052927169288, phi_k_sw: -0.30883058684236264, phi_a_sw: -0.3718330768979573, dphi_t_st: -0.23242084799326343, dphi_a_sw: -0.22747748679100838, DS: -0.08958038092440007, bias: -0.1714214509344094}
    init:
      upper_body: {phi_b: -0.13733641746938363, phi_il: 0.1483813499916313, phi_k_st: -0.03765787917433234, phi_k_sw: -0.023050155669388665, phi_a_sw: 0.2391270186456174, dphi_b: -0.2933825142867115, dphi_k_sw: 0.17668098907914914, dphi_a_st: 0.1831859286816522, DS: 0.029070152493398244, bias: 0.1738555465410763}
      inter_leg: {phi_t_st: -0.0643776782679065, phi_il: 0.19063866116529793, phi_k_st: -0.26431455175202556, phi_k_sw: 0.016986781402409327, phi_a_sw: -0.0806864555208622, dphi_b: -0.22325265100190889, dphi_t_st: 0.32984497100398424, dphi_il: 0.24179295933222736, bias: 0.4330844845644558}
      stance_knee: {phi_k_st: 0.296588506322592, dphi_k_st: 0.19508714525623072, DS: 0.38844231079805275, bias: 0.37137908048809537}
      swing_knee: {phi_k_st: 0.11392052892561239, phi_k_sw: -0.06378550396469142, phi_a_sw: 0.016195248476489794, dphi_t_st: 0.0795150474343745, dphi_il: -0.20423374946222148, dphi_k_sw: -0.4268988022433888, DS: -0.05927693866774471, bias: -0.30610105458249115}
      stance_ankle: {phi_k_st: 0.0834089833033147, phi_k_sw: 0.3226188877251431, phi_a_st: 0.5806905908644687, phi_a_sw: -0.04054965109467814, dphi_a_st: -0.6297601434130861, dphi_a_sw: -0.04386333329504316, DS: -0.3375320148205605, bias: 0.3782255243387457}
      swing_ankle: {phi_il: 0.2210380168912087, phi_k_st: 0.11480108694056218, phi_k_sw: -0.09679732329640696, phi_a_sw: 0.08309292540416534, dphi_t_st: 0.04555771597319219, dphi_a_sw: -0.33549222590490224, DS: 0.18178181822347655, bias: -0.05059904014667157}

- generation: 4256
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3269114034335898
    learning_rates: {upper_body: 0.9486016400331436, inter_leg: 0.5132343392208153, stance_knee: 0.9407423838306066, swing_knee: 0.3403388011379968, stance_ankle: 0.7476002494259294, swing_ankle: 0.09201135687724514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.637750298316456, phi_il: -0.6602277455316012, phi_k_st: -0.4515286684438652, phi_k_sw: -0.2211087319065202, phi_a_sw: 0.3435743341989488, dphi_b: 1.745267729283716, dphi_k_sw: 0.7985811610181035, dphi_a_st: 0.29864669330342575, DS: -0.1665620191056549, bias: 0.5612822652611209}
      inter_leg: {phi_t_st: -0.6389946488821714, phi_il: -1.8154038261570387, phi_k_st: -0.1908787838235521, phi_k_sw: -0.33435415442004696, phi_a_sw: 0.3602161244962361, dphi_b: 0.5214349023941308, dphi_t_st: -0.480046813084435, dphi_il: -1.6447590778730097, bias: 1.021461899655527}
      stance_knee: {phi_k_st: -2.2230928069975917, dphi_k_st: -2.4316908357373226, DS: -0.24639938874853468, bias: 2.0231428344048936}
      swing_knee: {phi_k_st: -0.11688254259996184, phi_k_sw: -0.003862367982947434, phi_a_sw: 0.2086226929744759, dphi_t_st: -0.26863400480136335, dphi_il: -0.25468318826120256, dphi_k_sw: -0.4796611706606294, DS: 0.13619706431365708, bias: 0.11584459309264715}
      stance_ankle: {phi_k_st: 0.37174629843984724, phi_k_sw: -1.3115134716940626, phi_a_st: -3.2190002966591567, phi_a_sw: 0.6562569741167309, dphi_a_st: -0.4832353965101429, dphi_a_sw: 0.2962276947927189, DS: -0.3441047720038337, bias: -0.18464611873497574}
      swing_ankle: {phi_il: 0.24586362966073239, phi_k_st: 0.11289876303600782, phi_k_sw: -0.3090294673944615, phi_a_sw: -0.3742743318010857, dphi_t_st: -0.23389967454558877, dphi_a_sw: -0.22761272498412272, DS: -0.0901763403754666, bias: -0.1719633267107465}
    init:
      upper_body: {phi_b: -0.20295282033545828, phi_il: 0.1319616675227204, phi_k_st: -0.025548200732707926, phi_k_sw: -0.021306514851658465, phi_a_sw: 0.18474475828158618, dphi_b: -0.2910915159320821, dphi_k_sw: 0.19054941995099703, dphi_a_st: 0.1878175063761262, DS: 0.04740861389656364, bias: 0.17987151515978136}
      inter_leg: {phi_t_st: -0.07641259728398725, phi_il: 0.19743626451136298, phi_k_st: -0.27092017284355346, phi_k_sw: 0.013588755145485139, phi_a_sw: -0.038692565236784104, dphi_b: -0.21985813475440982, dphi_t_st: 0.37343022407530274, dphi_il: 0.24068442334447895, bias: 0.44845836134906125}
      stance_knee: {phi_k_st: 0.2525385150105469, dphi_k_st: 0.1817738192300474, DS: 0.3506881924404249, bias: 0.36329680371098566}
      swing_knee: {phi_k_st: 0.10892819380153422, phi_k_sw: -0.06560176513142509, phi_a_sw: -0.000897177396777124, dphi_t_st: 0.07576409864072274, dphi_il: -0.19703419156753182, dphi_k_sw: -0.4244191867352515, DS: -0.05362794445273862, bias: -0.30280385756049827}
      stance_ankle: {phi_k_st: 0.08363902121025246, phi_k_sw: 0.29418959611924433, phi_a_st: 0.5747996250436508, phi_a_sw: -0.030186128587631148, dphi_a_st: -0.4917244780521359, dphi_a_sw: -0.06402981822296033, DS: -0.28865414309587845, bias: 0.42042549180953137}
      swing_ankle: {phi_il: 0.22124654196425664, phi_k_st: 0.11072868879151108, phi_k_sw: -0.09559210644251537, phi_a_sw: 0.08334008175492219, dphi_t_st: 0.04496332101096808, dphi_a_sw: -0.3408022761062389, DS: 0.18037671031283292, bias: -0.049595776891010024}

- generation: 4257
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3269114034335898
    learning_rates: {upper_body: 0.9392496824773428, inter_leg: 0.5132343392208153, stance_knee: 0.9407423838306066, swing_knee: 0.34154158440929605, stance_ankle: 0.7476002494259294, swing_ankle: 0.09252381371531582}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.637750298316456, phi_il: -0.6444383463701957, phi_k_st: -0.4190443182365314, phi_k_sw: -0.22827894986670022, phi_a_sw: 0.3435743341989488, dphi_b: 1.745267729283716, dphi_k_sw: 0.8135135174036473, dphi_a_st: 0.29864669330342575, DS: -0.1665620191056549, bias: 0.5612822652611209}
      inter_leg: {phi_t_st: -0.6449961527397897, phi_il: -1.8233508087641093, phi_k_st: -0.1903726001715589, phi_k_sw: -0.35335981094062874, phi_a_sw: 0.3602161244962361, dphi_b: 0.5287590089110157, dphi_t_st: -0.47702625917552993, dphi_il: -1.6447590778730097, bias: 1.0183237345082283}
      stance_knee: {phi_k_st: -2.219729957893964, dphi_k_st: -2.4316908357373226, DS: -0.24639938874853468, bias: 2.0231428344048936}
      swing_knee: {phi_k_st: -0.11769671118762343, phi_k_sw: -0.003862367982947434, phi_a_sw: 0.2086226929744759, dphi_t_st: -0.263211120984409, dphi_il: -0.2710122549284987, dphi_k_sw: -0.4796611706606294, DS: 0.1303720094968233, bias: 0.11584459309264715}
      stance_ankle: {phi_k_st: 0.37174629843984724, phi_k_sw: -1.294736628552103, phi_a_st: -3.2043570564916757, phi_a_sw: 0.6602797614946571, dphi_a_st: -0.4832353965101429, dphi_a_sw: 0.2734597383320836, DS: -0.3441047720038337, bias: -0.18497843044838294}
      swing_ankle: {phi_il: 0.2443187319763644, phi_k_st: 0.11392346707371935, phi_k_sw: -0.3078832842910362, phi_a_sw: -0.37125267958628433, dphi_t_st: -0.23555477585726933, dphi_a_sw: -0.22794073510800714, DS: -0.0901763403754666, bias: -0.1719633267107465}
    init:
      upper_body: {phi_b: -0.20295282033545828, phi_il: 0.15940102841893103, phi_k_st: -0.03991603951507844, phi_k_sw: -0.01617271600906376, phi_a_sw: 0.18474475828158618, dphi_b: -0.2910915159320821, dphi_k_sw: 0.1487354524754276, dphi_a_st: 0.1878175063761262, DS: 0.04740861389656364, bias: 0.17987151515978136}
      inter_leg: {phi_t_st: -0.06545582451159832, phi_il: 0.1991035363464235, phi_k_st: -0.26979860296223546, phi_k_sw: 0.01618699711671144, phi_a_sw: -0.038692565236784104, dphi_b: -0.23286900847318973, dphi_t_st: 0.36873772148711603, dphi_il: 0.24068442334447895, bias: 0.4212669231298978}
      stance_knee: {phi_k_st: 0.2516388836278356, dphi_k_st: 0.1817738192300474, DS: 0.3506881924404249, bias: 0.36329680371098566}
      swing_knee: {phi_k_st: 0.11110312860355688, phi_k_sw: -0.06560176513142509, phi_a_sw: -0.000897177396777124, dphi_t_st: 0.09116280866093476, dphi_il: -0.19810497808550354, dphi_k_sw: -0.4244191867352515, DS: -0.07882366876186754, bias: -0.30280385756049827}
      stance_ankle: {phi_k_st: 0.08363902121025246, phi_k_sw: 0.3086637989912406, phi_a_st: 0.5936580400130431, phi_a_sw: -0.03413863654795357, dphi_a_st: -0.4917244780521359, dphi_a_sw: -0.02643590282663207, DS: -0.28865414309587845, bias: 0.37498989312994635}
      swing_ankle: {phi_il: 0.2205817129761028, phi_k_st: 0.10862735608715102, phi_k_sw: -0.09627681300364771, phi_a_sw: 0.07677915823780718, dphi_t_st: 0.04892249798782085, dphi_a_sw: -0.34206179763671335, DS: 0.18037671031283292, bias: -0.049595776891010024}

- generation: 4258
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5278038730486958
    learning_rates: {upper_body: 0.9085645145598907, inter_leg: 0.4484931090313617, stance_knee: 0.946973684181334, swing_knee: 0.3722710896809336, stance_ankle: 0.6976494871593593, swing_ankle: 0.11782067654847607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6246048660863963, phi_il: -0.6346238968748187, phi_k_st: -0.4299953698292257, phi_k_sw: -0.216817179701971, phi_a_sw: 0.2976324967010105, dphi_b: 1.7548636118329428, dphi_k_sw: 0.81032049321809, dphi_a_st: 0.3656624511650304, DS: -0.17474161568301855, bias: 0.574392654980835}
      inter_leg: {phi_t_st: -0.6478276351039447, phi_il: -1.8253916265745642, phi_k_st: -0.18631725096578466, phi_k_sw: -0.34000116848964806, phi_a_sw: 0.36320498107576543, dphi_b: 0.5152999660821737, dphi_t_st: -0.47560335556999267, dphi_il: -1.664456688507893, bias: 1.0136854278139427}
      stance_knee: {phi_k_st: -2.2156529051154505, dphi_k_st: -2.4307542816483183, DS: -0.2270619983708952, bias: 1.9928831016473467}
      swing_knee: {phi_k_st: -0.11814812939649197, phi_k_sw: -0.0011039745376385571, phi_a_sw: 0.2134456147650567, dphi_t_st: -0.26168710066400225, dphi_il: -0.2571952321915856, dphi_k_sw: -0.5007799982277109, DS: 0.1330607848815056, bias: 0.12040183968048579}
      stance_ankle: {phi_k_st: 0.3632955778842107, phi_k_sw: -1.292182268400628, phi_a_st: -3.226597491677637, phi_a_sw: 0.6629429818583388, dphi_a_st: -0.49138967856835314, dphi_a_sw: 0.2828334449486708, DS: -0.32632764051880786, bias: -0.1849103993055416}
      swing_ankle: {phi_il: 0.24786526656524935, phi_k_st: 0.11566611459599482, phi_k_sw: -0.3099120795519541, phi_a_sw: -0.37289789424597725, dphi_t_st: -0.23762318595220427, dphi_a_sw: -0.22791443700505085, DS: -0.08938374949005719, bias: -0.17425918025767145}
    init:
      upper_body: {phi_b: -0.14040559106022987, phi_il: 0.14869573623193594, phi_k_st: -0.028974118636943366, phi_k_sw: -0.0035843247339260266, phi_a_sw: 0.22267717784368532, dphi_b: -0.2856782020730978, dphi_k_sw: 0.1364843827743228, dphi_a_st: 0.2214533893462042, DS: 0.048208464361727425, bias: 0.17665053864582353}
      inter_leg: {phi_t_st: -0.0580271752813851, phi_il: 0.19759440998494615, phi_k_st: -0.2718196082842261, phi_k_sw: 0.012614671820766839, phi_a_sw: -0.052188596571322673, dphi_b: -0.2165168760230764, dphi_t_st: 0.3618584362518321, dphi_il: 0.24637582106434183, bias: 0.43909358569553}
      stance_knee: {phi_k_st: 0.232972152127337, dphi_k_st: 0.14937512965551322, DS: 0.34046821615067874, bias: 0.35889819678611423}
      swing_knee: {phi_k_st: 0.11529709697787204, phi_k_sw: -0.0666049596335811, phi_a_sw: 0.010363469035674507, dphi_t_st: 0.0977181869031391, dphi_il: -0.2071514760932318, dphi_k_sw: -0.4343307537692907, DS: -0.07371544462151648, bias: -0.2993850966472835}
      stance_ankle: {phi_k_st: 0.073018664827942, phi_k_sw: 0.3109107067577085, phi_a_st: 0.5982925632198463, phi_a_sw: -0.026553122121021483, dphi_a_st: -0.6544764928984372, dphi_a_sw: -0.04673015557775287, DS: -0.3184065769053621, bias: 0.39680241949030304}
      swing_ankle: {phi_il: 0.21864653058320072, phi_k_st: 0.11028576225299105, phi_k_sw: -0.09453253073254993, phi_a_sw: 0.08304857803583807, dphi_t_st: 0.047081916591768, dphi_a_sw: -0.33616885591814166, DS: 0.17759210581489326, bias: -0.05092368908450908}

- generation: 4259
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2635036506324503
    learning_rates: {upper_body: 0.9279675430065005, inter_leg: 0.43776878065156294, stance_knee: 0.9323566296265167, swing_knee: 0.3628011099154861, stance_ankle: 0.7414898561522074, swing_ankle: 0.06924107352292602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6560293250971478, phi_il: -0.6395968877620043, phi_k_st: -0.43424690379305614, phi_k_sw: -0.2142201002690484, phi_a_sw: 0.3061454333300151, dphi_b: 1.7577026811563334, dphi_k_sw: 0.8018601553087865, dphi_a_st: 0.3482936798183769, DS: -0.1810740771112062, bias: 0.5603487398473185}
      inter_leg: {phi_t_st: -0.6405798649584831, phi_il: -1.8192284863517862, phi_k_st: -0.1949501516676726, phi_k_sw: -0.3400209475454049, phi_a_sw: 0.3658827007748336, dphi_b: 0.5185575417643418, dphi_t_st: -0.44895988652150104, dphi_il: -1.6563902161323067, bias: 1.0174626164103313}
      stance_knee: {phi_k_st: -2.2394366507996297, dphi_k_st: -2.438391782709236, DS: -0.24828112859201373, bias: 2.0006144808810293}
      swing_knee: {phi_k_st: -0.12279052985186889, phi_k_sw: 0.002893179856247406, phi_a_sw: 0.21640646233394054, dphi_t_st: -0.2634760731838893, dphi_il: -0.2752099123997029, dphi_k_sw: -0.5019308319857197, DS: 0.13638950619473583, bias: 0.11222879857298301}
      stance_ankle: {phi_k_st: 0.3790280124615685, phi_k_sw: -1.3076762636499362, phi_a_st: -3.1979707957732377, phi_a_sw: 0.6508848620500178, dphi_a_st: -0.4863619820648707, dphi_a_sw: 0.27915070030994377, DS: -0.3333140241228005, bias: -0.19062946305469167}
      swing_ankle: {phi_il: 0.2445957610896595, phi_k_st: 0.11555819068893039, phi_k_sw: -0.3107297356265941, phi_a_sw: -0.3724628455141858, dphi_t_st: -0.2355139183840562, dphi_a_sw: -0.2266526659928257, DS: -0.09218788397232941, bias: -0.17228431388268461}
    init:
      upper_body: {phi_b: -0.20251710103149276, phi_il: 0.16197224345736766, phi_k_st: -0.03728821371057532, phi_k_sw: 0.004092523207284782, phi_a_sw: 0.23245917955942133, dphi_b: -0.2843863286912445, dphi_k_sw: 0.1708653033460454, dphi_a_st: 0.23071938255373944, DS: 0.045568959004564244, bias: 0.1897820826433716}
      inter_leg: {phi_t_st: -0.05939280518793214, phi_il: 0.1967658128075759, phi_k_st: -0.27056981911390326, phi_k_sw: 0.016485487176062328, phi_a_sw: -0.042405122208169416, dphi_b: -0.21889121309829218, dphi_t_st: 0.3849934639948465, dphi_il: 0.24115812296069353, bias: 0.44364898653589707}
      stance_knee: {phi_k_st: 0.26683033890917685, dphi_k_st: 0.17057668399577097, DS: 0.33059666903701557, bias: 0.36358196089256345}
      swing_knee: {phi_k_st: 0.11535487186722795, phi_k_sw: -0.07187432608954517, phi_a_sw: 0.019613389367004, dphi_t_st: 0.08992972411334636, dphi_il: -0.20517657396768202, dphi_k_sw: -0.4331801067392409, DS: -0.06966472606892696, bias: -0.30581285668073444}
      stance_ankle: {phi_k_st: 0.07565700031487929, phi_k_sw: 0.2898315634489729, phi_a_st: 0.6002212396079412, phi_a_sw: -0.017781022340088132, dphi_a_st: -0.637714583860787, dphi_a_sw: -0.05736539430016478, DS: -0.3234520822123396, bias: 0.4113772299377074}
      swing_ankle: {phi_il: 0.22057705254668902, phi_k_st: 0.11162504843782901, phi_k_sw: -0.09671278821407293, phi_a_sw: 0.08357687863737581, dphi_t_st: 0.0490118586484632, dphi_a_sw: -0.33585322204461304, DS: 0.17763165896660646, bias: -0.049599747508123494}

- generation: 4260
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2870447370171288
    learning_rates: {upper_body: 0.9282461789073834, inter_leg: 0.4809143724200694, stance_knee: 0.9320311094550594, swing_knee: 0.3690215013316473, stance_ankle: 0.7340038592119361, swing_ankle: 0.057274779141493926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6245625054605213, phi_il: -0.6418927611726214, phi_k_st: -0.42670340612611324, phi_k_sw: -0.22499525853362268, phi_a_sw: 0.35314110612096783, dphi_b: 1.743740150564632, dphi_k_sw: 0.8104797092723942, dphi_a_st: 0.31231143715034204, DS: -0.1879090932149757, bias: 0.545474600295768}
      inter_leg: {phi_t_st: -0.6454241188429001, phi_il: -1.820927405244691, phi_k_st: -0.18727231180624335, phi_k_sw: -0.3162091370346843, phi_a_sw: 0.35404778480255084, dphi_t_st: -0.4704799882788553, dphi_il: -1.666167150929505, bias: 1.0106908560255208}
      stance_knee: {phi_k_st: -2.2396234964961876, dphi_k_st: -2.4291292841836234, DS: -0.2276245116971174, bias: 2.032861355089195}
      swing_knee: {phi_k_st: -0.11393525986040047, phi_k_sw: 0.0018187127656368448, phi_a_sw: 0.2068304935794418, dphi_t_st: -0.2637431423197419, dphi_il: -0.25910484403619166, dphi_k_sw: -0.47949070937228616, DS: 0.12165509002018975, bias: 0.11154020216365533}
      stance_ankle: {phi_k_st: 0.3682380812870949, phi_k_sw: -1.307995340150034, phi_a_st: -3.232757704288942, phi_a_sw: 0.6595806375209368, dphi_a_st: -0.4937219804081543, dphi_a_sw: 0.2707733155751913, DS: -0.3344931027187599, bias: -0.19960185223186913}
      swing_ankle: {phi_il: 0.24758997801736532, phi_k_st: 0.11412905264858657, phi_k_sw: -0.309015781103818, phi_a_sw: -0.37276524984938575, dphi_t_st: -0.23575671313585647, dphi_a_sw: -0.2278681030179724, DS: -0.08952685375984806, bias: -0.17035654305461334}
    init:
      upper_body: {phi_b: -0.13186364100799763, phi_il: 0.15063517189983575, phi_k_st: -0.03238802711289019, phi_k_sw: -0.00983296561092267, phi_a_sw: 0.1949211121470421, dphi_b: -0.2954948654103944, dphi_k_sw: 0.17956758878332227, dphi_a_st: 0.20254378152566738, DS: 0.02109856044998352, bias: 0.1710041497418016}
      inter_leg: {phi_t_st: -0.07036559387164858, phi_il: 0.1915518198004159, phi_k_st: -0.2641614444055542, phi_k_sw: 0.00803594080109363, phi_a_sw: -0.05306370364943695, dphi_t_st: 0.33490170943811054, dphi_il: 0.25344735534817997, bias: 0.4390890394774563}
      stance_knee: {phi_k_st: 0.26662913191449594, dphi_k_st: 0.18629167852747386, DS: 0.3615759092640857, bias: 0.3618106064994064}
      swing_knee: {phi_k_st: 0.1070158681831804, phi_k_sw: -0.06616543890365163, phi_a_sw: -0.0008506217089307874, dphi_t_st: 0.08843279848581852, dphi_il: -0.19912803395980955, dphi_k_sw: -0.42913293497040156, DS: -0.08387549345648995, bias: -0.33360127548431856}
      stance_ankle: {phi_k_st: 0.08149329337088915, phi_k_sw: 0.2973263303084983, phi_a_st: 0.5838507248989893, phi_a_sw: -0.030164050693436206, dphi_a_st: -0.4844891920274464, dphi_a_sw: -0.031492311489935754, DS: -0.329885561828803, bias: 0.41152178106627413}
      swing_ankle: {phi_il: 0.21699563076131023, phi_k_st: 0.10805003678964177, phi_k_sw: -0.09599060562848481, phi_a_sw: 0.08164531127091909, dphi_t_st: 0.04769824167867547, dphi_a_sw: -0.3424075108368446, DS: 0.17998895687606584, bias: -0.050028783481410564}

- generation: 4261
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.41301401166962975
    learning_rates: {upper_body: 0.9202777437548815, inter_leg: 0.4533125593738241, stance_knee: 0.9174612198352672, swing_knee: 0.35854213135721563, stance_ankle: 0.7003606098802397, swing_ankle: 0.117057421202296}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6349935506940811, phi_il: -0.6394335971476783, phi_k_st: -0.43412955696700484, phi_k_sw: -0.2266570098480633, phi_a_sw: 0.30656923274003595, dphi_b: 1.7585902268977305, dphi_k_sw: 0.8080881338504228, DS: -0.19011383705426518, bias: 0.5669197119476652}
      inter_leg: {phi_t_st: -0.643627576363192, phi_il: -1.8253539090366364, phi_k_st: -0.17807273516554364, phi_k_sw: -0.34526595182023, phi_a_sw: 0.3562333212755557, dphi_b: 0.5205195775342001, dphi_t_st: -0.45826036206784027, dphi_il: -1.6526125315740101, bias: 1.017556449445389}
      stance_knee: {phi_k_st: -2.2181497626413695, dphi_k_st: -2.437345315351866, DS: -0.2370728856761835, bias: 2.0229386939459646}
      swing_knee: {phi_k_st: -0.12438182763415913, phi_k_sw: 0.0015347420054215547, phi_a_sw: 0.21415350169330036, dphi_t_st: -0.26066557508293414, dphi_il: -0.2685865928077351, dphi_k_sw: -0.4978266170837346, DS: 0.13296310125926641, bias: 0.1153336537080475}
      stance_ankle: {phi_k_st: 0.36544059632706444, phi_k_sw: -1.3104296396678499, phi_a_st: -3.2247663565159472, phi_a_sw: 0.6404303814253361, dphi_a_st: -0.4845914755253689, dphi_a_sw: 0.28301402031364103, DS: -0.3418509688525624, bias: -0.20323468654351043}
      swing_ankle: {phi_il: 0.24294678858279692, phi_k_st: 0.11649506190020432, phi_k_sw: -0.3084586993906752, phi_a_sw: -0.37232525955947116, dphi_t_st: -0.23571843150105365, dphi_a_sw: -0.2290221767841522, DS: -0.09265218764254798, bias: -0.17056604074140952}
    init:
      upper_body: {phi_b: -0.1223922407635422, phi_il: 0.12995324320872761, phi_k_st: -0.020942306601410696, phi_k_sw: -0.0059024153440227645, phi_a_sw: 0.23087497387813308, dphi_b: -0.31138699114768553, dphi_k_sw: 0.1397238710708322, DS: 0.03009514205282652, bias: 0.15890593733312852}
      inter_leg: {phi_t_st: -0.07791559649680116, phi_il: 0.1954413488839317, phi_k_st: -0.2704868114494559, phi_k_sw: 0.009769282858514947, phi_a_sw: -0.038088929534924765, dphi_b: -0.20991560113329216, dphi_t_st: 0.3312913582058204, dphi_il: 0.24856104483519523, bias: 0.4398826292701998}
      stance_knee: {phi_k_st: 0.22292445583459236, dphi_k_st: 0.16243905976864187, DS: 0.34887119369683084, bias: 0.3727105530520992}
      swing_knee: {phi_k_st: 0.11300778870359615, phi_k_sw: -0.0713708187561158, phi_a_sw: 0.014592403047648368, dphi_t_st: 0.08330223984210738, dphi_il: -0.19431478555585668, dphi_k_sw: -0.4372714344523524, DS: -0.06931084872267994, bias: -0.30260952050044543}
      stance_ankle: {phi_k_st: 0.07819058973916983, phi_k_sw: 0.2999154862325545, phi_a_st: 0.5986319618340796, phi_a_sw: -0.030767480524171446, dphi_a_st: -0.6417613006649766, dphi_a_sw: -0.04956122999487982, DS: -0.3001217154639872, bias: 0.37552915006757137}
      swing_ankle: {phi_il: 0.220891004087407, phi_k_st: 0.10939716173821672, phi_k_sw: -0.09616865657862493, phi_a_sw: 0.0820802072357051, dphi_t_st: 0.04748728867981836, dphi_a_sw: -0.33572043037619037, DS: 0.1786341393514473, bias: -0.05133816229555873}

- generation: 4262
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.503896624373663
    learning_rates: {upper_body: 0.9194385351074749, inter_leg: 0.4534319935280406, stance_knee: 0.9150884138252369, swing_knee: 0.3564700006214197, stance_ankle: 0.6975652904903001, swing_ankle: 0.1135114982425334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.634373023583303, phi_il: -0.6474958642749185, phi_k_st: -0.427768991948672, phi_k_sw: -0.22962541605153725, phi_a_sw: 0.30439475757721496, dphi_b: 1.756211984455245, dphi_k_sw: 0.807394250918781, DS: -0.19197830172001842, bias: 0.5647546403926851}
      inter_leg: {phi_t_st: -0.6472367346576795, phi_il: -1.8260479587936416, phi_k_st: -0.1765094339456602, phi_k_sw: -0.34565194269009625, phi_a_sw: 0.35229611146121, dphi_b: 0.522014376059277, dphi_t_st: -0.45817943916286696, dphi_il: -1.6559973466050755, bias: 1.019452999637725}
      stance_knee: {phi_k_st: -2.2201514032967515, dphi_k_st: -2.439530757607788, DS: -0.23905644290131908, bias: 2.021545191849848}
      swing_knee: {phi_k_st: -0.12463094710383404, phi_k_sw: 0.0005190681080069898, phi_a_sw: 0.21270378878303156, dphi_t_st: -0.2608361338978742, dphi_il: -0.2679527829452257, dphi_k_sw: -0.4957974598084897, DS: 0.13336591412827306, bias: 0.11735122713753628}
      stance_ankle: {phi_k_st: 0.36411324835109765, phi_k_sw: -1.3072961337028692, phi_a_st: -3.2241270945551017, phi_a_sw: 0.6439080232253682, dphi_a_st: -0.4874570966551248, dphi_a_sw: 0.28170674489163283, DS: -0.3382204942440298, bias: -0.20485067389748188}
      swing_ankle: {phi_il: 0.2431578388733948, phi_k_st: 0.11577204680740948, phi_k_sw: -0.308041834135579, phi_a_sw: -0.3721665633553273, dphi_t_st: -0.23596891116491178, dphi_a_sw: -0.22881515895680074, DS: -0.09301962145560652, bias: -0.16982697767423893}
    init:
      upper_body: {phi_b: -0.1223201574436736, phi_il: 0.13479230687099678, phi_k_st: -0.023707218479918735, phi_k_sw: -0.006276603202613897, phi_a_sw: 0.22932439950651512, dphi_b: -0.3114386318708983, dphi_k_sw: 0.13618778906750148, DS: 0.030584911977698175, bias: 0.15826610160547058}
      inter_leg: {phi_t_st: -0.08297142207076373, phi_il: 0.19493469062752877, phi_k_st: -0.27217249184627934, phi_k_sw: 0.009724190000489108, phi_a_sw: -0.038857571218128294, dphi_b: -0.21175341394126945, dphi_t_st: 0.3372404140898863, dphi_il: 0.2547535222846722, bias: 0.4403819943763628}
      stance_knee: {phi_k_st: 0.22212219164284258, dphi_k_st: 0.17054340856880276, DS: 0.3434816804094743, bias: 0.3776241088221272}
      swing_knee: {phi_k_st: 0.11152651273519007, phi_k_sw: -0.07208652913827363, phi_a_sw: 0.016740519252105176, dphi_t_st: 0.08468415821216407, dphi_il: -0.19637946932365585, dphi_k_sw: -0.437638571388248, DS: -0.07341666671372929, bias: -0.3056709160719869}
      stance_ankle: {phi_k_st: 0.07593608498461496, phi_k_sw: 0.2970777882710954, phi_a_st: 0.6006288243235268, phi_a_sw: -0.029312771647178926, dphi_a_st: -0.6416863877629289, dphi_a_sw: -0.051431615817034655, DS: -0.3021148934524663, bias: 0.3757021929378664}
      swing_ankle: {phi_il: 0.22207428352131459, phi_k_st: 0.10950362034875603, phi_k_sw: -0.09709606646162598, phi_a_sw: 0.08309261439289771, dphi_t_st: 0.047661101443749125, dphi_a_sw: -0.33641206130070994, DS: 0.1782115169846606, bias: -0.052078696013902886}

- generation: 4263
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.40877600131287634
    learning_rates: {upper_body: 0.9207785880689786, inter_leg: 0.4571775783590852, stance_knee: 0.9209791706781397, swing_knee: 0.37131013227309906, stance_ankle: 0.7628745059048906, swing_ankle: 0.10826240567586086}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6141567800360996, phi_il: -0.6479275057615677, phi_k_st: -0.4247687259128523, phi_k_sw: -0.2169052114465688, phi_a_sw: 0.35740296366863167, dphi_b: 1.7643272902756382, dphi_k_sw: 0.8058367242863408, dphi_a_st: 0.3056503545580683, DS: -0.18407152669470214, bias: 0.5598838573043193}
      inter_leg: {phi_t_st: -0.6344191291891293, phi_il: -1.8175881475544866, phi_k_st: -0.18712975493092346, phi_k_sw: -0.3426567429157517, phi_a_sw: 0.3579660817587368, dphi_b: 0.5203158456192317, dphi_t_st: -0.4569948329945583, dphi_il: -1.655795862370555, bias: 1.0218656397414256}
      stance_knee: {phi_k_st: -2.220646284435879, dphi_k_st: -2.4261582885862345, DS: -0.23432924369810354, bias: 2.0268556275954475}
      swing_knee: {phi_k_st: -0.12886936899728077, phi_k_sw: 0.00348130466807183, phi_a_sw: 0.20651401205553907, dphi_t_st: -0.2659692712192658, dphi_il: -0.26984374491286045, dphi_k_sw: -0.4815227235226091, DS: 0.12762178394976814, bias: 0.11235517402015864}
      stance_ankle: {phi_k_st: 0.3787756973913556, phi_k_sw: -1.3045840662476706, phi_a_st: -3.203088793148173, phi_a_sw: 0.6574362262738496, dphi_a_st: -0.49468648941185095, DS: -0.3529471776713625, bias: -0.19267112233745445}
      swing_ankle: {phi_il: 0.24627654338502078, phi_k_st: 0.11778616955052683, phi_k_sw: -0.31059033054046253, phi_a_sw: -0.3708103705986122, dphi_t_st: -0.23818909915992043, dphi_a_sw: -0.22804513264628046, DS: -0.09351700827051804, bias: -0.169985903144933}
    init:
      upper_body: {phi_b: -0.12611356627579848, phi_il: 0.11864206648669229, phi_k_st: -0.03595560298260729, phi_k_sw: -0.0183400120482819, phi_a_sw: 0.16020148251044375, dphi_b: -0.3020474317139112, dphi_k_sw: 0.1556705161764135, dphi_a_st: 0.18047917985276904, DS: 0.05051013238797618, bias: 0.15734214886302364}
      inter_leg: {phi_t_st: -0.06276575911688692, phi_il: 0.2003969674057689, phi_k_st: -0.28128687361775356, phi_k_sw: 0.011497980132255371, phi_a_sw: -0.053065130424049645, dphi_b: -0.21910908588544817, dphi_t_st: 0.3315270749116617, dphi_il: 0.245324220155794, bias: 0.44354551091872607}
      stance_knee: {phi_k_st: 0.22636501905812798, dphi_k_st: 0.18855654086764392, DS: 0.33622566689741507, bias: 0.37531080514557247}
      swing_knee: {phi_k_st: 0.11480631731089634, phi_k_sw: -0.06380023696391555, phi_a_sw: 0.017504509436214503, dphi_t_st: 0.09485827053575419, dphi_il: -0.19186469972129555, dphi_k_sw: -0.42275293796986374, DS: -0.06543674672264702, bias: -0.3032183391329693}
      stance_ankle: {phi_k_st: 0.08484007258851597, phi_k_sw: 0.29603085953980934, phi_a_st: 0.5949879748093104, phi_a_sw: -0.02061483521639161, dphi_a_st: -0.6490405905748683, DS: -0.3059321105728861, bias: 0.3757014439138817}
      swing_ankle: {phi_il: 0.21654594656414006, phi_k_st: 0.1081937709192069, phi_k_sw: -0.09545542607403185, phi_a_sw: 0.08355705914609995, dphi_t_st: 0.04859894305101328, dphi_a_sw: -0.33545670178940673, DS: 0.17741792521681746, bias: -0.051732672589323646}

- generation: 4264
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3480309417383155
    learning_rates: {upper_body: 0.9630240194047921, inter_leg: 0.46978868230600096, stance_knee: 0.9588058867705957, swing_knee: 0.35957312661496843, stance_ankle: 0.708459408083593, swing_ankle: 0.10425768170253315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6059928353357995, phi_il: -0.635451786359036, phi_k_st: -0.4366945345644698, phi_k_sw: -0.2194824271711231, phi_a_sw: 0.2629880275870289, dphi_b: 1.7696607271140035, dphi_k_sw: 0.8248951450412579, dphi_a_st: 0.31009564671000395, DS: -0.16892340424282049, bias: 0.5503158491797959}
      inter_leg: {phi_t_st: -0.6334022810652397, phi_il: -1.8320131093928596, phi_k_st: -0.19822999718359235, phi_k_sw: -0.3268468958111919, phi_a_sw: 0.367183720186226, dphi_b: 0.5379325146690159, dphi_t_st: -0.45503041026234026, dphi_il: -1.6544313492317781, bias: 1.0141786499009082}
      stance_knee: {phi_k_st: -2.240292753378926, dphi_k_st: -2.4376854716586895, DS: -0.24537985404790646, bias: 2.027494579289245}
      swing_knee: {phi_k_st: -0.13056972337571604, phi_k_sw: 0.006189981623513172, phi_a_sw: 0.21181707526773375, dphi_t_st: -0.2492669163278747, dphi_il: -0.2694989444365933, dphi_k_sw: -0.48861686860261366, DS: 0.12265507164241334, bias: 0.11681220519574034}
      stance_ankle: {phi_k_st: 0.3644296645867532, phi_k_sw: -1.3019735054267076, phi_a_st: -3.2086565259623288, phi_a_sw: 0.6510528039693273, dphi_a_st: -0.4970544045169585, DS: -0.34114090976500294, bias: -0.19896996804069952}
      swing_ankle: {phi_il: 0.24626971523840405, phi_k_st: 0.11143354952510111, phi_k_sw: -0.3087380334252575, phi_a_sw: -0.3729606791855275, dphi_t_st: -0.238796655966123, dphi_a_sw: -0.22851249798512902, DS: -0.09380134761118131, bias: -0.17171898426894316}
    init:
      upper_body: {phi_b: -0.13829334210861619, phi_il: 0.12439687176162602, phi_k_st: -0.031077207762832574, phi_k_sw: -0.016702866864042598, phi_a_sw: 0.23971158850134086, dphi_b: -0.28468550952059163, dphi_k_sw: 0.1806037277553411, dphi_a_st: 0.14640471877981018, DS: 0.04509672267220502, bias: 0.19203235747227035}
      inter_leg: {phi_t_st: -0.06203903255630224, phi_il: 0.19163792792348353, phi_k_st: -0.27933024473412094, phi_k_sw: 0.007589329225805131, phi_a_sw: -0.04811952547023081, dphi_b: -0.22347056883138436, dphi_t_st: 0.3688573727411991, dphi_il: 0.25235892579149505, bias: 0.43186344470027027}
      stance_knee: {phi_k_st: 0.28774747713937054, dphi_k_st: 0.19622770062677328, DS: 0.3561679295571572, bias: 0.35108248513762336}
      swing_knee: {phi_k_st: 0.11898237072851692, phi_k_sw: -0.06586089778427791, phi_a_sw: 0.006262464376878134, dphi_t_st: 0.08502476479646283, dphi_il: -0.1972391669121156, dphi_k_sw: -0.42441072729804313, DS: -0.08013819571538079, bias: -0.300920291175257}
      stance_ankle: {phi_k_st: 0.08164044103206809, phi_k_sw: 0.3037782201930998, phi_a_st: 0.5825858776009373, phi_a_sw: -0.028999852948121498, dphi_a_st: -0.4849757194292529, DS: -0.32235925868580323, bias: 0.39410593932570953}
      swing_ankle: {phi_il: 0.2181453511882848, phi_k_st: 0.10800771340910668, phi_k_sw: -0.09634918879743595, phi_a_sw: 0.08230617580798028, dphi_t_st: 0.047161540193868416, dphi_a_sw: -0.33523780983209933, DS: 0.17682101849995535, bias: -0.049492704172278836}

- generation: 4265
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.34183001611080344
    learning_rates: {upper_body: 0.9694144029317071, inter_leg: 0.4947441743951881, stance_knee: 0.9140268810354991, swing_knee: 0.36479760976973385, stance_ankle: 0.7207033872505743, swing_ankle: 0.10572384763215131}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6564793512846931, phi_il: -0.6325555986491501, phi_k_st: -0.4299800505553923, phi_k_sw: -0.25703216413715785, phi_a_sw: 0.26586062772279523, dphi_b: 1.7872887068951817, dphi_k_sw: 0.8171707882734636, DS: -0.1843994639082876, bias: 0.5823205984346275}
      inter_leg: {phi_t_st: -0.6472121829382351, phi_il: -1.8307026954090513, phi_k_st: -0.18567133346019907, phi_k_sw: -0.3159416939117762, phi_a_sw: 0.3706901559865112, dphi_b: 0.5340556961578226, dphi_t_st: -0.45993472415276404, dphi_il: -1.64814025962813, bias: 1.0078319477581532}
      stance_knee: {phi_k_st: -2.229491341468595, dphi_k_st: -2.439175872790185, DS: -0.2298723918911564, bias: 2.020098392854085}
      swing_knee: {phi_k_st: -0.11392306004486329, phi_k_sw: 0.003244174877665067, phi_a_sw: 0.2076934900413566, dphi_t_st: -0.2634231230113856, dphi_il: -0.26966988294588967, dphi_k_sw: -0.4969695894554394, DS: 0.12852864120591503, bias: 0.11704103427610385}
      stance_ankle: {phi_k_st: 0.36176932168213793, phi_k_sw: -1.3021923278365684, phi_a_st: -3.215363631055307, phi_a_sw: 0.6449749765482662, dphi_a_st: -0.47742636189140786, dphi_a_sw: 0.2813558445427985, DS: -0.3339869773628018, bias: -0.18996513718585883}
      swing_ankle: {phi_il: 0.24139614934399573, phi_k_st: 0.11637736286751693, phi_k_sw: -0.30939095986359594, phi_a_sw: -0.37334559210537593, dphi_t_st: -0.2368064333982003, dphi_a_sw: -0.22883433886355709, DS: -0.09127053205326122, bias: -0.16956836303885486}
    init:
      upper_body: {phi_b: -0.12208182924208637, phi_il: 0.14169122530807332, phi_k_st: -0.01310799390592548, phi_k_sw: -0.006075925245146222, phi_a_sw: 0.24747640773444307, dphi_b: -0.2765384504156109, dphi_k_sw: 0.16755546461919799, DS: 0.02059249685177711, bias: 0.16221437609584088}
      inter_leg: {phi_t_st: -0.07431340982835964, phi_il: 0.185876794390567, phi_k_st: -0.26070528612891625, phi_k_sw: 0.0034815815477992557, phi_a_sw: -0.05337200247665127, dphi_b: -0.21747131353069446, dphi_t_st: 0.31438827215117043, dphi_il: 0.2468429736794485, bias: 0.4258101286478984}
      stance_knee: {phi_k_st: 0.21754374171104418, dphi_k_st: 0.19380774725518388, DS: 0.34301792435639883, bias: 0.36996607248087443}
      swing_knee: {phi_k_st: 0.11400964351970554, phi_k_sw: -0.07444898923415369, phi_a_sw: 0.0016323837449475735, dphi_t_st: 0.08537546840098677, dphi_il: -0.19906709901628078, dphi_k_sw: -0.4333360786250571, DS: -0.0720688575940984, bias: -0.30431772180204186}
      stance_ankle: {phi_k_st: 0.08546320213359078, phi_k_sw: 0.30055285146746025, phi_a_st: 0.5818438777680461, phi_a_sw: -0.023807980389884114, dphi_a_st: -0.6325726103270467, dphi_a_sw: -0.05409696934542889, DS: -0.32669388824206214, bias: 0.3729461294302352}
      swing_ankle: {phi_il: 0.21903519917918995, phi_k_st: 0.11363765853648085, phi_k_sw: -0.09657710720475206, phi_a_sw: 0.08064840018654484, dphi_t_st: 0.049309237316446285, dphi_a_sw: -0.3366354947534275, DS: 0.17738001037745912, bias: -0.05032035181180465}

- generation: 4266
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3788480695879168
    learning_rates: {upper_body: 0.9193409858942918, inter_leg: 0.4817450485674736, stance_knee: 0.9105103226456872, swing_knee: 0.3652997557452951, stance_ankle: 0.7115108092466674, swing_ankle: 0.08666947540262318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6150416462517594, phi_il: -0.6439017980564354, phi_k_st: -0.44588045079915395, phi_k_sw: -0.22737819285988284, phi_a_sw: 0.2668923731238996, dphi_b: 1.7837358785149227, dphi_k_sw: 0.8012741105723202, dphi_a_st: 0.2989953868570399, DS: -0.19098218360832558, bias: 0.5523959437630894}
      inter_leg: {phi_t_st: -0.6563459369041009, phi_il: -1.8288190456750872, phi_k_st: -0.19382324073673832, phi_k_sw: -0.3213949418778119, phi_a_sw: 0.35973325924317934, dphi_b: 0.537959141762628, dphi_t_st: -0.46023770446880596, dphi_il: -1.6565795687243294, bias: 1.0124694867056667}
      stance_knee: {phi_k_st: -2.2484251537930366, dphi_k_st: -2.446526220586137, DS: -0.2060893122735519, bias: 2.0343471153179373}
      swing_knee: {phi_k_st: -0.12807827247839945, phi_k_sw: 0.006189738290202192, phi_a_sw: 0.2068478207677831, dphi_t_st: -0.2623387086124031, dphi_il: -0.2659303186440388, dphi_k_sw: -0.5053320993977116, DS: 0.1257565783479328, bias: 0.11285072388446679}
      stance_ankle: {phi_k_st: 0.3544620446138908, phi_k_sw: -1.311331122698827, phi_a_st: -3.2121426817511396, phi_a_sw: 0.6629553498457159, dphi_a_st: -0.47506581688857846, DS: -0.34725177013697994, bias: -0.19501488280935922}
      swing_ankle: {phi_il: 0.24288334146549473, phi_k_st: 0.11267449202916364, phi_k_sw: -0.3121167674486748, phi_a_sw: -0.36934957705746707, dphi_t_st: -0.2355560419446528, dphi_a_sw: -0.22792923226613424, DS: -0.09193000709322452, bias: -0.17097469411701435}
    init:
      upper_body: {phi_b: -0.11290032982678726, phi_il: 0.14834229811059185, phi_k_st: -0.06104816543206145, phi_k_sw: 0.006895882432193062, phi_a_sw: 0.25269646640925253, dphi_b: -0.2969904588850262, dphi_k_sw: 0.18002322794678963, dphi_a_st: 0.17046724011852207, DS: 0.032164336582711416, bias: 0.1742085511023438}
      inter_leg: {phi_t_st: -0.06521469929629678, phi_il: 0.1797689362135546, phi_k_st: -0.2771506239040394, phi_k_sw: 0.0036142407306782895, phi_a_sw: -0.05131760197507931, dphi_b: -0.22892343278824745, dphi_t_st: 0.32535196685123674, dphi_il: 0.26099790173194376, bias: 0.43248169886461413}
      stance_knee: {phi_k_st: 0.2533204035903999, dphi_k_st: 0.15941141711787865, DS: 0.3477030579597015, bias: 0.3674591771157108}
      swing_knee: {phi_k_st: 0.11084930298811192, phi_k_sw: -0.06343525617765614, phi_a_sw: -0.004448566855763404, dphi_t_st: 0.09019410555990631, dphi_il: -0.19916481059385255, dphi_k_sw: -0.4325088635398846, DS: -0.08146729444370594, bias: -0.3032024328730131}
      stance_ankle: {phi_k_st: 0.08013545539643317, phi_k_sw: 0.2942741415029439, phi_a_st: 0.5627270078578734, phi_a_sw: -0.047065573421930046, dphi_a_st: -0.6324842965128571, DS: -0.30284319304825197, bias: 0.3707153826357391}
      swing_ankle: {phi_il: 0.2220982833363926, phi_k_st: 0.10866205201046682, phi_k_sw: -0.09406708802870076, phi_a_sw: 0.08005349655216158, dphi_t_st: 0.04896094315018204, dphi_a_sw: -0.33594474582594913, DS: 0.17655697433129536, bias: -0.04962010216599487}

- generation: 4267
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.43483888416797717
    learning_rates: {upper_body: 0.9175359311831778, inter_leg: 0.4901713131733162, stance_knee: 0.9115485689069022, swing_knee: 0.35928728173528773, stance_ankle: 0.7097519194150747, swing_ankle: 0.10592642689549676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6331274864713532, phi_il: -0.6313786941299951, phi_k_st: -0.43441650411061755, phi_k_sw: -0.23029224116643507, phi_a_sw: 0.2909386265431288, dphi_b: 1.7895772261109657, dphi_k_sw: 0.8095742284981611, dphi_a_st: 0.29686240868396624, DS: -0.1806023293398327, bias: 0.5360600165185067}
      inter_leg: {phi_t_st: -0.6415132706550839, phi_il: -1.826711927803938, phi_k_st: -0.19114362800412582, phi_k_sw: -0.318730689616141, phi_a_sw: 0.3705770012448219, dphi_b: 0.5388439508149474, dphi_t_st: -0.45714536261531724, dphi_il: -1.6578555304436315, bias: 1.0085784748010826}
      stance_knee: {phi_k_st: -2.24277531787526, dphi_k_st: -2.447709021039916, DS: -0.2425135151911006, bias: 2.029975700653008}
      swing_knee: {phi_k_st: -0.11878282856732815, phi_k_sw: 0.0006540180916620229, phi_a_sw: 0.2011793999932541, dphi_t_st: -0.2610353247586463, dphi_il: -0.26824899584373496, dphi_k_sw: -0.497192179917512, DS: 0.12737008065629696, bias: 0.12109057412612627}
      stance_ankle: {phi_k_st: 0.3763543251538593, phi_k_sw: -1.2855968207181745, phi_a_st: -3.2108490493415887, phi_a_sw: 0.6606049783962965, dphi_a_st: -0.48033712870993645, DS: -0.34364606579126394, bias: -0.1941094540408131}
      swing_ankle: {phi_il: 0.24212123561052956, phi_k_st: 0.11378958440407747, phi_k_sw: -0.30872892687241704, phi_a_sw: -0.3736044182243405, dphi_t_st: -0.23491371020806642, dphi_a_sw: -0.2302311710921333, DS: -0.09067854931703377, bias: -0.1695276295969885}
    init:
      upper_body: {phi_b: -0.11544839490744106, phi_il: 0.12141275433084917, phi_k_st: -0.021111772503000684, phi_k_sw: 0.006400590906679219, phi_a_sw: 0.2397129844625913, dphi_b: -0.28296425405359993, dphi_k_sw: 0.18506809871781774, dphi_a_st: 0.2079611162980398, DS: 0.018508156562501703, bias: 0.16881686639377613}
      inter_leg: {phi_t_st: -0.07377229381852012, phi_il: 0.18491662205163428, phi_k_st: -0.28703068927022013, phi_k_sw: 0.006875323592315918, phi_a_sw: -0.04062460703299659, dphi_b: -0.21787102559761423, dphi_t_st: 0.37364793368188987, dphi_il: 0.2483630790015329, bias: 0.43986096671701064}
      stance_knee: {phi_k_st: 0.23821739491892588, dphi_k_st: 0.18889525606223026, DS: 0.3511702331827625, bias: 0.367202059930758}
      swing_knee: {phi_k_st: 0.12378782878030287, phi_k_sw: -0.07114320438157515, phi_a_sw: 0.012136797178551784, dphi_t_st: 0.09154220265314769, dphi_il: -0.1999181176846751, dphi_k_sw: -0.42779219642435456, DS: -0.07459193893762169, bias: -0.3018185183101402}
      stance_ankle: {phi_k_st: 0.07444590496683548, phi_k_sw: 0.3066124249685307, phi_a_st: 0.583813531591215, phi_a_sw: -0.02899906707217451, dphi_a_st: -0.6487094975321422, DS: -0.3033746639199558, bias: 0.3621632402634379}
      swing_ankle: {phi_il: 0.22063604075112941, phi_k_st: 0.10947128824763872, phi_k_sw: -0.09519889364589428, phi_a_sw: 0.08230595273007801, dphi_t_st: 0.05088320935127261, dphi_a_sw: -0.3354238330698484, DS: 0.18075558253636145, bias: -0.049791194517677606}

- generation: 4268
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3911124741320428
    learning_rates: {upper_body: 0.9647990912218327, inter_leg: 0.4634986751774221, stance_knee: 0.9004240824418008, swing_knee: 0.35734536681518225, stance_ankle: 0.7702543629066785, swing_ankle: 0.11283809444708293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6241194948353608, phi_il: -0.632675720518016, phi_k_st: -0.452968605768221, phi_k_sw: -0.2519101613252904, phi_a_sw: 0.28024758288604784, dphi_b: 1.7878834260579726, dphi_k_sw: 0.8167527648029227, dphi_a_st: 0.2922274678973776, DS: -0.17888843165618032, bias: 0.5656277714742732}
      inter_leg: {phi_t_st: -0.6421317356428284, phi_il: -1.8239067024247178, phi_k_st: -0.19023446419630802, phi_k_sw: -0.33868761654853013, phi_a_sw: 0.3639995460027408, dphi_b: 0.5162879870648005, dphi_t_st: -0.4610359199223101, dphi_il: -1.6517889228073017, bias: 1.014788805304559}
      stance_knee: {phi_k_st: -2.2296096651817328, dphi_k_st: -2.432663284813448, DS: -0.23041839508949974, bias: 2.0337536866890114}
      swing_knee: {phi_k_st: -0.12371602134566498, phi_k_sw: 0.013303664647314454, phi_a_sw: 0.20608587933854408, dphi_t_st: -0.2595207524134733, dphi_il: -0.24800404412000102, dphi_k_sw: -0.5002124804093265, DS: 0.13093270065215495, bias: 0.12416198619632766}
      stance_ankle: {phi_k_st: 0.36377471902312525, phi_k_sw: -1.303965804640636, phi_a_st: -3.207392816707533, phi_a_sw: 0.6323746102875222, dphi_a_st: -0.5091248170848358, DS: -0.3492877442140937, bias: -0.18572854892981222}
      swing_ankle: {phi_il: 0.2413948208414307, phi_k_st: 0.11227104163593768, phi_k_sw: -0.311469684054071, phi_a_sw: -0.374771986362992, dphi_t_st: -0.23699213306240122, dphi_a_sw: -0.22739906040556782, DS: -0.0897841273600135, bias: -0.17102194823043004}
    init:
      upper_body: {phi_b: -0.131268047996381, phi_il: 0.11193493032615999, phi_k_st: -0.05967152104553826, phi_k_sw: -0.009507776325495465, phi_a_sw: 0.25675939493470457, dphi_b: -0.29772612121024056, dphi_k_sw: 0.16019225857816105, dphi_a_st: 0.22090457251457057, DS: 0.045315411716704175, bias: 0.15932732817560916}
      inter_leg: {phi_t_st: -0.07426691637192938, phi_il: 0.18781015770489373, phi_k_st: -0.27336396619432035, phi_k_sw: 0.008623777280244504, phi_a_sw: -0.07307988208624074, dphi_b: -0.23882921004994198, dphi_t_st: 0.33016727483691094, dphi_il: 0.24861592844725455, bias: 0.4396746590495572}
      stance_knee: {phi_k_st: 0.26450519004017686, dphi_k_st: 0.1848814293197624, DS: 0.3316679635112686, bias: 0.349733264376052}
      swing_knee: {phi_k_st: 0.11158509600065868, phi_k_sw: -0.07331085665437624, phi_a_sw: 0.013389996089556733, dphi_t_st: 0.08622083097929183, dphi_il: -0.21475094865180505, dphi_k_sw: -0.42237694021202943, DS: -0.07149549865316751, bias: -0.30086238380818653}
      stance_ankle: {phi_k_st: 0.08913798735156904, phi_k_sw: 0.29478936878787215, phi_a_st: 0.5729054328752301, phi_a_sw: -0.025482414604955497, dphi_a_st: -0.6561723524161515, DS: -0.2976218263615569, bias: 0.3737263940202976}
      swing_ankle: {phi_il: 0.2200904346377967, phi_k_st: 0.108441467135301, phi_k_sw: -0.09680128189416906, phi_a_sw: 0.08202370912705756, dphi_t_st: 0.048788182859163136, dphi_a_sw: -0.33595453640989653, DS: 0.1806233844873553, bias: -0.04936273365113649}

- generation: 4269
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5473549064254496
    learning_rates: {upper_body: 0.9226242181603556, inter_leg: 0.4408317482506199, stance_knee: 0.915150600793253, swing_knee: 0.3735240558461874, stance_ankle: 0.7391413410988211, swing_ankle: 0.07645957227623444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6215920680931089, phi_il: -0.6290440498086115, phi_k_st: -0.43356602345149625, phi_k_sw: -0.2368443605704779, phi_a_sw: 0.26419155682236034, dphi_b: 1.7805124148222409, dphi_k_sw: 0.8323619410609107, dphi_a_st: 0.3038331032685563, DS: -0.19148961347002913, bias: 0.5489184337335212}
      inter_leg: {phi_t_st: -0.6536396161814352, phi_il: -1.8230164817356476, phi_k_st: -0.19275282294500248, phi_k_sw: -0.3149957826174972, phi_a_sw: 0.3600726523005546, dphi_b: 0.5351074453426206, dphi_t_st: -0.46606441682087507, dphi_il: -1.6575464106999405, bias: 1.0289303794079465}
      stance_knee: {phi_k_st: -2.245655858084201, dphi_k_st: -2.4357714901729572, DS: -0.2420028883006295, bias: 2.024160143082076}
      swing_knee: {phi_k_st: -0.11820683690356257, phi_k_sw: -0.001262364372281262, phi_a_sw: 0.2237874470981439, dphi_t_st: -0.26367560969771725, dphi_il: -0.2752399328384842, dphi_k_sw: -0.5064882342214247, DS: 0.13530441673014543, bias: 0.11707367967540884}
      stance_ankle: {phi_k_st: 0.3528605641525129, phi_k_sw: -1.303719054738827, phi_a_st: -3.20789621497742, phi_a_sw: 0.6503223935024327, dphi_a_st: -0.479875163539746, DS: -0.33756447336640794, bias: -0.19597668041919716}
      swing_ankle: {phi_il: 0.24313122523809189, phi_k_st: 0.11286785894369787, phi_k_sw: -0.31252030240992706, phi_a_sw: -0.3723017493311719, dphi_t_st: -0.23588546639759542, dphi_a_sw: -0.23040291443829683, DS: -0.09183402575417449, bias: -0.1706216983452071}
    init:
      upper_body: {phi_b: -0.11665710896911066, phi_il: 0.1264646329985598, phi_k_st: -0.015049205939261857, phi_k_sw: -0.026715047217098137, phi_a_sw: 0.24225233806407845, dphi_b: -0.26808955609366547, dphi_k_sw: 0.1776931560029103, dphi_a_st: 0.18435621434894126, DS: 0.023008653160187645, bias: 0.17663103727747406}
      inter_leg: {phi_t_st: -0.06410716277384224, phi_il: 0.1856042834884679, phi_k_st: -0.28057281486684027, phi_k_sw: 0.009019944455112335, phi_a_sw: -0.047342689805779395, dphi_b: -0.2281798717257035, dphi_t_st: 0.3231342113415821, dphi_il: 0.2569655849132414, bias: 0.4372695492175747}
      stance_knee: {phi_k_st: 0.26199914193143387, dphi_k_st: 0.19764511267777068, DS: 0.3489596730764242, bias: 0.374278956465964}
      swing_knee: {phi_k_st: 0.11349508144424608, phi_k_sw: -0.07218868285734084, phi_a_sw: 0.009258620105836295, dphi_t_st: 0.08636565800670948, dphi_il: -0.20220769865856433, dphi_k_sw: -0.43272494870991324, DS: -0.06393680448813628, bias: -0.30320480452174586}
      stance_ankle: {phi_k_st: 0.08135014748510898, phi_k_sw: 0.2982305822513514, phi_a_st: 0.5846083776874501, phi_a_sw: -0.05128393415799102, dphi_a_st: -0.6416572304019528, DS: -0.33583819110586016, bias: 0.37303045622771897}
      swing_ankle: {phi_il: 0.22213149919186279, phi_k_st: 0.10793739958061178, phi_k_sw: -0.09389235222364295, phi_a_sw: 0.08058471791540717, dphi_t_st: 0.050016427471246815, dphi_a_sw: -0.33534479722240423, DS: 0.17831954166026598, bias: -0.049477907361618036}

- generation: 4270
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3853330533228806
    learning_rates: {upper_body: 0.9543319576434717, inter_leg: 0.475942576255528, stance_knee: 0.9163173837344772, swing_knee: 0.3492399273220229, stance_ankle: 0.7222819866848229, swing_ankle: 0.11105676579216146}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6130814573232084, phi_il: -0.643682007896386, phi_k_st: -0.4268039968642709, phi_k_sw: -0.20815994445947833, phi_a_sw: 0.2784855747873582, dphi_b: 1.7907125710475993, dphi_k_sw: 0.8176373785506306, dphi_a_st: 0.30482267135491414, DS: -0.17928636162136347, bias: 0.5550286376502215}
      inter_leg: {phi_t_st: -0.634444945080162, phi_il: -1.8273348315068378, phi_k_st: -0.1894191940106252, phi_k_sw: -0.3197991660048438, phi_a_sw: 0.3531508159569544, dphi_b: 0.5377850461074397, dphi_t_st: -0.4599499497259747, dphi_il: -1.6545646567524213, bias: 1.0267959495154986}
      stance_knee: {phi_k_st: -2.2424864741454495, dphi_k_st: -2.441318349223933, DS: -0.24101603073758177, bias: 2.0201894854048117}
      swing_knee: {phi_k_st: -0.13044723516917403, phi_k_sw: -0.0011854664720147205, phi_a_sw: 0.20971989072029892, dphi_t_st: -0.26360980699623404, dphi_il: -0.2699020277095651, dphi_k_sw: -0.5037090364598366, DS: 0.12743486661943945, bias: 0.11278592181630562}
      stance_ankle: {phi_k_sw: -1.3058267843701081, phi_a_st: -3.202403673605339, phi_a_sw: 0.6604147572041884, dphi_a_st: -0.5110658841624195, DS: -0.3415723919043165, bias: -0.1842256697953107}
      swing_ankle: {phi_il: 0.24583572133201684, phi_k_st: 0.11806800129052467, phi_k_sw: -0.30957019789359824, phi_a_sw: -0.373898525698587, dphi_t_st: -0.2356270889059073, dphi_a_sw: -0.23045526992752136, DS: -0.08992135771644656, bias: -0.1721575664787334}
    init:
      upper_body: {phi_b: -0.12239001087692511, phi_il: 0.11215375510320422, phi_k_st: -0.015396085618120345, phi_k_sw: 0.006434174252452295, phi_a_sw: 0.2547354187243479, dphi_b: -0.29288384517080857, dphi_k_sw: 0.1797915731367779, dphi_a_st: 0.2093205333377542, DS: 0.034190779948216884, bias: 0.1613355463031832}
      inter_leg: {phi_t_st: -0.0795718323495838, phi_il: 0.18102222261479547, phi_k_st: -0.2702659849031605, phi_k_sw: 0.004411375090994121, phi_a_sw: -0.053051720327036464, dphi_b: -0.21253686274133016, dphi_t_st: 0.3401634426035782, dphi_il: 0.25991415059885725, bias: 0.4395812975886938}
      stance_knee: {phi_k_st: 0.2378693677881901, dphi_k_st: 0.19072776678282946, DS: 0.34109670364718486, bias: 0.3762032600730881}
      swing_knee: {phi_k_st: 0.10821510755113146, phi_k_sw: -0.07340571202018906, phi_a_sw: 0.00570579516309891, dphi_t_st: 0.08106132429420082, dphi_il: -0.19393973248929555, dphi_k_sw: -0.43441257220965357, DS: -0.0814407379712432, bias: -0.29971892101881853}
      stance_ankle: {phi_k_sw: 0.29844059685263596, phi_a_st: 0.5830380267259808, phi_a_sw: -0.02513282965394086, dphi_a_st: -0.6574584761549439, DS: -0.3301937194520274, bias: 0.3688805885763114}
      swing_ankle: {phi_il: 0.21947873526125547, phi_k_st: 0.11379615766644068, phi_k_sw: -0.09446592977674816, phi_a_sw: 0.08207653629110269, dphi_t_st: 0.05085601088656432, dphi_a_sw: -0.3366605563736412, DS: 0.17694718953460462, bias: -0.047293429356528256}

- generation: 4271
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.40009633115119003
    learning_rates: {upper_body: 0.9253892691849065, inter_leg: 0.4772913058281077, stance_knee: 0.9115708375553326, swing_knee: 0.385882018345156, stance_ankle: 0.7364824601310739, swing_ankle: 0.09965625501369728}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6081266622590336, phi_il: -0.6359868133065766, phi_k_st: -0.4226521169308607, phi_k_sw: -0.25592269835651776, phi_a_sw: 0.27339444463416024, dphi_b: 1.757520103250499, dphi_k_sw: 0.8111241987709089, dphi_a_st: 0.2910201336085537, DS: -0.19652600405045745, bias: 0.5586521502803703}
      inter_leg: {phi_t_st: -0.6445797966781632, phi_il: -1.827501096749763, phi_k_st: -0.1893661618266796, phi_k_sw: -0.31886890449026883, phi_a_sw: 0.35638269088653735, dphi_b: 0.5381934367712861, dphi_t_st: -0.459572983525204, dphi_il: -1.6517942078912915, bias: 1.024327490024911}
      stance_knee: {phi_k_st: -2.244731989227028, dphi_k_st: -2.4123326592503926, DS: -0.23719272659949633, bias: 2.0254263049611887}
      swing_knee: {phi_k_st: -0.13315398826020158, phi_k_sw: 0.0019987582637281767, phi_a_sw: 0.21502551346355858, dphi_t_st: -0.2700293857622315, dphi_il: -0.26652713163489494, dphi_k_sw: -0.5003211580553719, DS: 0.1274142694351704, bias: 0.11399282743315849}
      stance_ankle: {phi_k_sw: -1.3098499773678405, phi_a_st: -3.2195271858158447, phi_a_sw: 0.6675324110945069, dphi_a_st: -0.5118581000128233, DS: -0.3442764270480422, bias: -0.18257680858312914}
      swing_ankle: {phi_il: 0.24608989736793357, phi_k_st: 0.1182399362962454, phi_k_sw: -0.3134815361571242, phi_a_sw: -0.3740254418760449, dphi_t_st: -0.23586334181243404, dphi_a_sw: -0.23346688804682209, DS: -0.09105754828631461, bias: -0.17188907823393942}
    init:
      upper_body: {phi_b: -0.12346052301758892, phi_il: 0.1156820754388913, phi_k_st: -0.013670663721831806, phi_k_sw: -0.019871722563942013, phi_a_sw: 0.25554125882271883, dphi_b: -0.31964773065422664, dphi_k_sw: 0.18208365474099025, dphi_a_st: 0.19266884295398198, DS: 0.028469954342801633, bias: 0.16023847459565818}
      inter_leg: {phi_t_st: -0.0797342322886481, phi_il: 0.17745653965572505, phi_k_st: -0.28253209203218116, phi_k_sw: 0.0014253460255458702, phi_a_sw: -0.05360723254245076, dphi_b: -0.21828123290576573, dphi_t_st: 0.32516430878729213, dphi_il: 0.2597775686993181, bias: 0.4388851694190185}
      stance_knee: {phi_k_st: 0.24109412169871725, dphi_k_st: 0.189606756146931, DS: 0.3531505334637025, bias: 0.3739432500281115}
      swing_knee: {phi_k_st: 0.10703116322624305, phi_k_sw: -0.0707598911960228, phi_a_sw: 0.01826526083413058, dphi_t_st: 0.08239923860716578, dphi_il: -0.2012377156864199, dphi_k_sw: -0.4341376516885367, DS: -0.08116430915493979, bias: -0.3003225387540276}
      stance_ankle: {phi_k_sw: 0.297119057607206, phi_a_st: 0.5586926225944566, phi_a_sw: -0.02882102923145604, dphi_a_st: -0.6562977014521901, DS: -0.3361734594913815, bias: 0.3727244248395955}
      swing_ankle: {phi_il: 0.2192708506663434, phi_k_st: 0.11357080984066907, phi_k_sw: -0.09362950790658796, phi_a_sw: 0.08428313429865669, dphi_t_st: 0.048961496964822944, dphi_a_sw: -0.34233497951665237, DS: 0.17854018853510983, bias: -0.047515544531799105}

- generation: 4272
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.511526690937239
    learning_rates: {upper_body: 0.9647797744912474, inter_leg: 0.4633637873506606, stance_knee: 0.8687384195070055, swing_knee: 0.3743147165458109, stance_ankle: 0.718096537714011, swing_ankle: 0.10842919587564175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6212623544154283, phi_il: -0.6397815373953526, phi_k_st: -0.4444304978287504, phi_k_sw: -0.2586280686763275, phi_a_sw: 0.26793756080335906, dphi_b: 1.776938122188442, dphi_k_sw: 0.7904517627592468, dphi_a_st: 0.29559556976713225, DS: -0.19024046977588063, bias: 0.5320210252382661}
      inter_leg: {phi_t_st: -0.6505341644186662, phi_il: -1.8188817188908055, phi_k_st: -0.18737940035383527, phi_k_sw: -0.3619434983446075, phi_a_sw: 0.35196277907662926, dphi_b: 0.5334819912590691, dphi_t_st: -0.46497118636333507, dphi_il: -1.6564762080914608, bias: 1.0239322307434018}
      stance_knee: {phi_k_st: -2.2511561226219423, dphi_k_st: -2.4267849682571563, DS: -0.2318995604192004, bias: 2.0463421960608184}
      swing_knee: {phi_k_st: -0.12089875826216788, phi_k_sw: 0.0020958218246097723, phi_a_sw: 0.20524349533487615, dphi_t_st: -0.263797710721962, dphi_il: -0.263893312685002, dphi_k_sw: -0.4785821759855882, DS: 0.13060186853309133, bias: 0.1143413993471165}
      stance_ankle: {phi_k_st: 0.34794683873661647, phi_k_sw: -1.2977651577915568, phi_a_st: -3.224970458483886, phi_a_sw: 0.6420971972687688, dphi_a_st: -0.5136233655771899, DS: -0.3648142260573147, bias: -0.21135654437921683}
      swing_ankle: {phi_il: 0.24354961947255893, phi_k_st: 0.1148692331556987, phi_k_sw: -0.31340724647614776, phi_a_sw: -0.3724922798038393, dphi_t_st: -0.23354623747325332, dphi_a_sw: -0.2304016299001684, DS: -0.0916054965636572, bias: -0.17057163216965196}
    init:
      upper_body: {phi_b: -0.12335298611026914, phi_il: 0.13719133914791445, phi_k_st: -0.01089080994592415, phi_k_sw: -0.004462634060063226, phi_a_sw: 0.2287729479057838, dphi_b: -0.2728523596088428, dphi_k_sw: 0.17615548980390308, dphi_a_st: 0.20078758386087397, DS: 0.037989088810770746, bias: 0.1742214875194934}
      inter_leg: {phi_t_st: -0.06238772460017764, phi_il: 0.19930313218579687, phi_k_st: -0.28111788307450397, phi_k_sw: 0.026635746772827415, phi_a_sw: -0.03172243543714974, dphi_b: -0.2301031232541963, dphi_t_st: 0.32405590249308236, dphi_il: 0.25221190075987654, bias: 0.44358703784691883}
      stance_knee: {phi_k_st: 0.26731902572926464, dphi_k_st: 0.1760332870591474, DS: 0.3465570009935157, bias: 0.3841758495692144}
      swing_knee: {phi_k_st: 0.10991504301157848, phi_k_sw: -0.0737527945384139, phi_a_sw: 0.0034330485285700785, dphi_t_st: 0.08952103067712336, dphi_il: -0.20018192473746413, dphi_k_sw: -0.4353505480460059, DS: -0.06848513364747837, bias: -0.30523985552948674}
      stance_ankle: {phi_k_st: 0.0852997030886611, phi_k_sw: 0.29577277178395206, phi_a_st: 0.6140860412761181, phi_a_sw: -0.020530352380277606, dphi_a_st: -0.6342812374860852, DS: -0.29984327278128303, bias: 0.38841336074296146}
      swing_ankle: {phi_il: 0.22210437819743034, phi_k_st: 0.10680935763483995, phi_k_sw: -0.09413114391200529, phi_a_sw: 0.08054559207145283, dphi_t_st: 0.0482125108048881, dphi_a_sw: -0.3339784353195516, DS: 0.178958947277482, bias: -0.05078086792695054}

- generation: 4273
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4149672076686408
    learning_rates: {upper_body: 0.9626405251971147, inter_leg: 0.4231962739870138, stance_knee: 0.9163254028960852, swing_knee: 0.3736118346446865, stance_ankle: 0.7429744950108127, swing_ankle: 0.12256591080403903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6198037448859233, phi_il: -0.6556054516140827, phi_k_st: -0.4327192728697278, phi_k_sw: -0.24189689727954172, phi_a_sw: 0.26467639624161937, dphi_b: 1.7433479374362864, dphi_k_sw: 0.836391576258972, dphi_a_st: 0.3010592390819755, DS: -0.21426030838808158, bias: 0.5455456349922517}
      inter_leg: {phi_t_st: -0.6572598298720261, phi_il: -1.8209343524653654, phi_k_st: -0.1899410771672531, phi_k_sw: -0.3075010416129307, phi_a_sw: 0.35555282351629397, dphi_b: 0.5374088763621842, dphi_t_st: -0.47049942815633183, dphi_il: -1.6591406671046418, bias: 1.0121348594016386}
      stance_knee: {phi_k_st: -2.233573022016389, dphi_k_st: -2.4414366558740976, DS: -0.23294076488006848, bias: 2.015825052371007}
      swing_knee: {phi_k_st: -0.11577252341171987, phi_k_sw: 0.01046037810104115, phi_a_sw: 0.22238239705899118, dphi_t_st: -0.2670983944232006, dphi_il: -0.26835954302705595, dphi_k_sw: -0.5060057081709926, DS: 0.13217066754700402, bias: 0.11408784319370734}
      stance_ankle: {phi_k_st: 0.35482708495287396, phi_k_sw: -1.2930788227824002, phi_a_st: -3.210493996287182, phi_a_sw: 0.6615642618636911, dphi_a_st: -0.47745142099149274, DS: -0.3353896035617083, bias: -0.20491619566238303}
      swing_ankle: {phi_il: 0.24179237841033271, phi_k_st: 0.11240738481169436, phi_k_sw: -0.30948907748361065, phi_a_sw: -0.3713948087656771, dphi_t_st: -0.23794344418960317, dphi_a_sw: -0.22922463103001414, DS: -0.09056905707700676, bias: -0.1705559756612573}
    init:
      upper_body: {phi_b: -0.11702914467678464, phi_il: 0.1108166640444501, phi_k_st: -0.04454398559117706, phi_k_sw: -0.02884351642734987, phi_a_sw: 0.23044333110180465, dphi_b: -0.3338572807128383, dphi_k_sw: 0.16703936950467832, dphi_a_st: 0.1925352281417675, DS: 0.027960440464535934, bias: 0.17492884509511739}
      inter_leg: {phi_t_st: -0.0804595422794696, phi_il: 0.18029129001217178, phi_k_st: -0.2777176820295138, phi_k_sw: 0.0008315829387821323, phi_a_sw: -0.043784441156676075, dphi_b: -0.22414889111357272, dphi_t_st: 0.31957591222890763, dphi_il: 0.22794687815102277, bias: 0.4562089710545253}
      stance_knee: {phi_k_st: 0.2536817557176891, dphi_k_st: 0.21519347476027914, DS: 0.3652030216941273, bias: 0.38017266403548094}
      swing_knee: {phi_k_st: 0.11520904898027529, phi_k_sw: -0.06601131018717948, phi_a_sw: 0.02148069938357367, dphi_t_st: 0.06549855902361587, dphi_il: -0.20413012786750226, dphi_k_sw: -0.43101746589861784, DS: -0.06286223788210445, bias: -0.3015203368707869}
      stance_ankle: {phi_k_st: 0.06709365407419818, phi_k_sw: 0.2928291497068145, phi_a_st: 0.5647931550419097, phi_a_sw: -0.049497846387295916, dphi_a_st: -0.6464676075522479, DS: -0.3418983755576024, bias: 0.37889736589156825}
      swing_ankle: {phi_il: 0.22208158945453557, phi_k_st: 0.10899012151934283, phi_k_sw: -0.09423158100011525, phi_a_sw: 0.080906401070437, dphi_t_st: 0.05108698791531591, dphi_a_sw: -0.3362117641317968, DS: 0.18077804941646047, bias: -0.04797266813278429}

- generation: 4274
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4804908503372037
    learning_rates: {upper_body: 0.9537834244268693, inter_leg: 0.485876467596215, stance_knee: 0.8940938493059114, swing_knee: 0.37604104591868415, stance_ankle: 0.72425266190104, swing_ankle: 0.07678596333642548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6144791363072883, phi_il: -0.6379260190317386, phi_k_st: -0.4377926242192071, phi_k_sw: -0.23179571762219553, phi_a_sw: 0.25961339530988203, dphi_b: 1.7837854473040686, dphi_k_sw: 0.8339115636800993, dphi_a_st: 0.28390199004970024, DS: -0.1739348131101851, bias: 0.559996462915954}
      inter_leg: {phi_t_st: -0.635789146591546, phi_il: -1.8180518957730532, phi_k_st: -0.19421535206857732, phi_k_sw: -0.31013368502177063, phi_a_sw: 0.34864239836669514, dphi_b: 0.5373633376962843, dphi_t_st: -0.4614143475026076, dphi_il: -1.6574786687178646, bias: 1.021108427702129}
      stance_knee: {phi_k_st: -2.2383623461341227, dphi_k_st: -2.4390348811265468, DS: -0.24051717978715803, bias: 2.0242994363369884}
      swing_knee: {phi_k_st: -0.11730979146178855, phi_k_sw: 0.001342137052129163, phi_a_sw: 0.21966543581262155, dphi_t_st: -0.26744774306327207, dphi_il: -0.27310519373048514, dphi_k_sw: -0.5053405138749879, DS: 0.13659541028482672, bias: 0.11197048971201234}
      stance_ankle: {phi_k_st: 0.35485452849601046, phi_k_sw: -1.3044401765321545, phi_a_st: -3.2018701370318166, phi_a_sw: 0.6575221579292267, dphi_a_st: -0.4806221002449422, DS: -0.3232925387855364, bias: -0.1896821066286131}
      swing_ankle: {phi_il: 0.24216669926150058, phi_k_st: 0.11702692591635787, phi_k_sw: -0.3092099389080542, phi_a_sw: -0.3725711879928994, dphi_t_st: -0.23586906693966844, dphi_a_sw: -0.23359166452963076, DS: -0.08924690252175116, bias: -0.17278921840572506}
    init:
      upper_body: {phi_b: -0.11974794252847638, phi_il: 0.13586736687060458, phi_k_st: -0.006353261838983087, phi_k_sw: -0.02823729952741132, phi_a_sw: 0.24677612196298732, dphi_b: -0.29127740094100607, dphi_k_sw: 0.17852775207757374, dphi_a_st: 0.1878540352376022, DS: 0.01053024822094186, bias: 0.1743639564144316}
      inter_leg: {phi_t_st: -0.08065195628837736, phi_il: 0.18256706682505375, phi_k_st: -0.2777605675041173, phi_k_sw: 0.017185596115311425, phi_a_sw: -0.03371200668654965, dphi_b: -0.21807358697548476, dphi_t_st: 0.32779838039234105, dphi_il: 0.26097293767145796, bias: 0.4260727494679032}
      stance_knee: {phi_k_st: 0.25981793705734507, dphi_k_st: 0.18896810916460213, DS: 0.3375355316862337, bias: 0.38398151627790933}
      swing_knee: {phi_k_st: 0.11065500707095012, phi_k_sw: -0.07519388923286466, phi_a_sw: 0.007876466512241777, dphi_t_st: 0.0881580437759026, dphi_il: -0.20088347856830824, dphi_k_sw: -0.4332134500082023, DS: -0.06529528969587868, bias: -0.2989358141777701}
      stance_ankle: {phi_k_st: 0.08568707673206939, phi_k_sw: 0.30145980655711113, phi_a_st: 0.5997304745156512, phi_a_sw: -0.05704752677180801, dphi_a_st: -0.6412287902761449, DS: -0.3336129408934266, bias: 0.38176133519594063}
      swing_ankle: {phi_il: 0.22193358464288546, phi_k_st: 0.1134497240887578, phi_k_sw: -0.09629644367319126, phi_a_sw: 0.0799100914051067, dphi_t_st: 0.05035298760561317, dphi_a_sw: -0.3419493347326485, DS: 0.1777192805384662, bias: -0.04817608301837448}

- generation: 4275
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5360291344826137
    learning_rates: {upper_body: 0.9735715905149842, inter_leg: 0.4650255328331798, stance_knee: 0.9463215486497639, swing_knee: 0.3774256528220289, stance_ankle: 0.7405147718973266, swing_ankle: 0.12503144730131666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.616396830812332, phi_il: -0.6197546270316032, phi_k_st: -0.4386022245079103, phi_k_sw: -0.21695982430660318, phi_a_sw: 0.2706503035046622, dphi_b: 1.7875138317106847, dphi_k_sw: 0.8467887538102851, dphi_a_st: 0.3003679012086088, DS: -0.21948750307744158, bias: 0.5380152411379369}
      inter_leg: {phi_t_st: -0.6601726290037973, phi_il: -1.8240632278710014, phi_k_st: -0.19403668611481853, phi_k_sw: -0.3087418952408975, phi_a_sw: 0.35945243247192304, dphi_b: 0.536760048527991, dphi_t_st: -0.47344945948632355, dphi_il: -1.657831995459407, bias: 1.011464483530256}
      stance_knee: {phi_k_st: -2.2592417691995617, dphi_k_st: -2.4259967316186737, DS: -0.2288215079483343, bias: 2.027077935396731}
      swing_knee: {phi_k_st: -0.12117673511046365, phi_k_sw: -0.0007066836570696226, phi_a_sw: 0.20252404518113304, dphi_t_st: -0.2548119358763954, dphi_il: -0.2602327632340018, dphi_k_sw: -0.48205616554136965, DS: 0.13655806205736795, bias: 0.12353001269087216}
      stance_ankle: {phi_k_st: 0.3783053819145983, phi_k_sw: -1.2859082726851805, phi_a_st: -3.225050669115766, phi_a_sw: 0.6653191412325915, dphi_a_st: -0.47645961236655016, DS: -0.34515992928019484, bias: -0.18649531619053383}
      swing_ankle: {phi_il: 0.2450884530079261, phi_k_st: 0.11231334559849279, phi_k_sw: -0.30860411867015136, phi_a_sw: -0.3703486764192475, dphi_t_st: -0.2384053257782692, dphi_a_sw: -0.23014755560725256, DS: -0.09105011223501218, bias: -0.1721114095410438}
    init:
      upper_body: {phi_b: -0.12374690166078947, phi_il: 0.1125541920767529, phi_k_st: -0.043362027735782994, phi_k_sw: -0.020763884845042515, phi_a_sw: 0.2642044811507761, dphi_b: -0.3027088516452712, dphi_k_sw: 0.18311016544682143, dphi_a_st: 0.19544135953654787, DS: 0.029826445736577934, bias: 0.17905558856092307}
      inter_leg: {phi_t_st: -0.08084409392409808, phi_il: 0.18507619442891943, phi_k_st: -0.27273727958438093, phi_k_sw: 0.010339751893454237, phi_a_sw: -0.04503451882976949, dphi_b: -0.23215277437530427, dphi_t_st: 0.31648824411842, dphi_il: 0.2282931433054024, bias: 0.45673788287864414}
      stance_knee: {phi_k_st: 0.2582695383278203, dphi_k_st: 0.17684015290308466, DS: 0.3565841967178878, bias: 0.3886371008034138}
      swing_knee: {phi_k_st: 0.11759309472211385, phi_k_sw: -0.05714044309048387, phi_a_sw: 0.009997517494453993, dphi_t_st: 0.08815750120883692, dphi_il: -0.1974000751507015, dphi_k_sw: -0.4258822546948864, DS: -0.060733016447755944, bias: -0.3033768237775882}
      stance_ankle: {phi_k_st: 0.09900108795032103, phi_k_sw: 0.29016585005838585, phi_a_st: 0.6158541986733929, phi_a_sw: -0.04528102862923974, dphi_a_st: -0.6233867362540522, DS: -0.3445677540637922, bias: 0.37341973628004577}
      swing_ankle: {phi_il: 0.21711323488818113, phi_k_st: 0.1078483705759298, phi_k_sw: -0.09402878777478041, phi_a_sw: 0.08173223139609882, dphi_t_st: 0.049258005133082976, dphi_a_sw: -0.336286590343042, DS: 0.18044370220406783, bias: -0.05062333574079976}

- generation: 4276
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.41843062807118914
    learning_rates: {upper_body: 0.9628533010078364, inter_leg: 0.48071531442078, stance_knee: 0.932101249204657, swing_knee: 0.35626108064371986, stance_ankle: 0.7391414376633575, swing_ankle: 0.0784392724968847}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6545235232998983, phi_il: -0.6423047286803326, phi_k_st: -0.4308200850251029, phi_k_sw: -0.22930991612696042, phi_a_sw: 0.2613370621860089, dphi_b: 1.791844756722865, dphi_k_sw: 0.8147770532856882, dphi_a_st: 0.28939036597691475, DS: -0.18328620443144322, bias: 0.5431484301528389}
      inter_leg: {phi_t_st: -0.6461011833403563, phi_il: -1.8256608430133519, phi_k_st: -0.19286813342273657, phi_k_sw: -0.304537970249271, phi_a_sw: 0.35862754742275477, dphi_b: 0.5425851025589021, dphi_t_st: -0.4563599162765726, dphi_il: -1.6252242375765833, bias: 1.0149171419643037}
      stance_knee: {phi_k_st: -2.234900247792599, dphi_k_st: -2.4526688800223946, DS: -0.2557201811415324, bias: 2.012096882674375}
      swing_knee: {phi_k_st: -0.11721376244750038, phi_k_sw: 0.0005563551153039375, phi_a_sw: 0.20225189692016382, dphi_t_st: -0.26929986524989596, dphi_il: -0.2653295782057859, dphi_k_sw: -0.5073338280210705, DS: 0.12958728762646854, bias: 0.1277872878669431}
      stance_ankle: {phi_k_st: 0.35847654110324023, phi_k_sw: -1.3117753104430614, phi_a_st: -3.2235257221213667, phi_a_sw: 0.6326374235000525, dphi_a_st: -0.4909517142016885, DS: -0.34605292558640505, bias: -0.19114252130131698}
      swing_ankle: {phi_il: 0.2483366238088459, phi_k_st: 0.11258212822532014, phi_k_sw: -0.3083458452877968, phi_a_sw: -0.36979358795301204, dphi_t_st: -0.23714372648663076, dphi_a_sw: -0.2307744906692546, DS: -0.09238744232834134, bias: -0.1714404568578002}
    init:
      upper_body: {phi_b: -0.2079063754058423, phi_il: 0.12236019388613278, phi_k_st: -0.017039737512816143, phi_k_sw: 0.006140790477347022, phi_a_sw: 0.23249617402628017, dphi_b: -0.3085578857605079, dphi_k_sw: 0.17437582824059505, dphi_a_st: 0.1861239649917105, DS: 0.014788299465399606, bias: 0.16248714560074706}
      inter_leg: {phi_t_st: -0.07844352271035597, phi_il: 0.19189333848769197, phi_k_st: -0.2893284394945096, phi_k_sw: 0.0025412274010384655, phi_a_sw: -0.04758442377238097, dphi_b: -0.20219772178962708, dphi_t_st: 0.33180521911052224, dphi_il: 0.24913412051553346, bias: 0.426050378236585}
      stance_knee: {phi_k_st: 0.266668325387282, dphi_k_st: 0.2115015248708554, DS: 0.3632107698486458, bias: 0.32571765258827257}
      swing_knee: {phi_k_st: 0.10901289899995602, phi_k_sw: -0.0656114657830331, phi_a_sw: 0.013276894456487956, dphi_t_st: 0.08490875113231659, dphi_il: -0.2085829910971185, dphi_k_sw: -0.43689766212507974, DS: -0.07966704789202388, bias: -0.30437584906787146}
      stance_ankle: {phi_k_st: 0.09508536742494496, phi_k_sw: 0.27472683685090826, phi_a_st: 0.5851737676437812, phi_a_sw: -0.01595344040184856, dphi_a_st: -0.4823609068910175, DS: -0.3294942027158209, bias: 0.3907814980231681}
      swing_ankle: {phi_il: 0.21772403768090368, phi_k_st: 0.10859506548020054, phi_k_sw: -0.09756115935643338, phi_a_sw: 0.07984104982346142, dphi_t_st: 0.050199181126084236, dphi_a_sw: -0.3375120966038265, DS: 0.17508904566201589, bias: -0.04988186005410971}

