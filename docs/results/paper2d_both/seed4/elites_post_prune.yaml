# tournament candidates: the best of each of the stage's last generations
- generation: 4427
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4974576404542376
    learning_rates: {upper_body: 0.8203353136164128, inter_leg: 0.3795649172089257, stance_knee: 0.8875286608049036, swing_knee: 0.3384219388563306, stance_ankle: 0.6413341196021749, swing_ankle: 0.09539725043378529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.627210471673117, phi_il: -0.5873042714068429, phi_k_st: -0.36918927987377176, phi_k_sw: -0.2922408708309363, phi_a_sw: 0.2518318698210704, dphi_b: 1.8041941441204385, dphi_k_sw: 0.8655680995374516, dphi_a_st: 0.23355049254631965, DS: -0.15338666363750242, bias: 0.5589768263546236}
      inter_leg: {phi_t_st: -0.6727995759662179, phi_il: -1.8175488789929675, phi_k_st: -0.22602138108117095, phi_k_sw: -0.3335778813246659, phi_a_sw: 0.3880923096220139, dphi_b: 0.5304913700403573, dphi_t_st: -0.4527006023541648, dphi_il: -1.6550565242119553, bias: 1.0244673790623173}
      stance_knee: {phi_k_st: -2.1973933306913955, dphi_k_st: -2.5128957453061007, DS: -0.1341153361143132, bias: 2.098725181288454}
      swing_knee: {phi_k_st: -0.1085796854968006, phi_k_sw: 0.012538121470796974, phi_a_sw: 0.2189288636469224, dphi_t_st: -0.28858268974226775, dphi_il: -0.27091643286437594, dphi_k_sw: -0.4973835696159093, DS: 0.1351475454792774, bias: 0.08694820804670643}
      stance_ankle: {phi_k_st: 0.30648551248381956, phi_k_sw: -1.3286588877281749, phi_a_st: -3.2024395391954186, phi_a_sw: 0.6871439937765814, dphi_a_st: -0.4311375795611413, DS: -0.38082571530842746, bias: -0.21540032478526094}
      swing_ankle: {phi_il: 0.24356401712729484, phi_k_st: 0.11959357003871579, phi_k_sw: -0.312583808719455, phi_a_sw: -0.35821152827443564, dphi_t_st: -0.23801157926127448, dphi_a_sw: -0.22636597339194045, DS: -0.0922757046607704, bias: -0.16355814022521004}
    init:
      upper_body: {phi_b: -0.052710028801655734, phi_il: 0.16132512171741675, phi_k_st: -0.007956525987140018, phi_k_sw: -0.006214244669236523, phi_a_sw: 0.25160670076177616, dphi_b: -0.3261483862946662, dphi_k_sw: 0.22726335126074412, dphi_a_st: 0.164605317422237, DS: -0.029872678374375985, bias: 0.12043914209750547}
      inter_leg: {phi_t_st: -0.07213964790992831, phi_il: 0.19972733023126754, phi_k_st: -0.2939099356950826, phi_k_sw: -0.0017941390277464555, phi_a_sw: -0.017295535263097947, dphi_b: -0.20734067296217787, dphi_t_st: 0.3399788116007783, dphi_il: 0.2053426764614252, bias: 0.4547213312255983}
      stance_knee: {phi_k_st: 0.18576491611922022, dphi_k_st: 0.21026651714689948, DS: 0.3445938765929631, bias: 0.33279229025290175}
      swing_knee: {phi_k_st: 0.1221096207322669, phi_k_sw: -0.09025591596008008, phi_a_sw: 0.03564169048983806, dphi_t_st: 0.09372928703147879, dphi_il: -0.17709237546142, dphi_k_sw: -0.3987921015576811, DS: -0.05672685468708205, bias: -0.31215998201741835}
      stance_ankle: {phi_k_st: 0.095965882331211, phi_k_sw: 0.3273838850672192, phi_a_st: 0.6262451560915248, phi_a_sw: -0.056442307504296706, dphi_a_st: -0.5974187779167439, DS: -0.3066799344420941, bias: 0.36377129077923304}
      swing_ankle: {phi_il: 0.2214135475571246, phi_k_st: 0.1179234736585716, phi_k_sw: -0.10101442891221285, phi_a_sw: 0.07545581707970529, dphi_t_st: 0.051863572271050165, dphi_a_sw: -0.32828712368288976, DS: 0.17707969793756412, bias: -0.04767987366701171}

- generation: 4428
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.33415004526686953
    learning_rates: {upper_body: 0.92968555694414, inter_leg: 0.36349572014493714, stance_knee: 0.8722416282617056, swing_knee: 0.3715466572867608, stance_ankle: 0.6148469659167414, swing_ankle: 0.08910474625039334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6345124044277533, phi_il: -0.5873768292685387, phi_k_st: -0.3929795804579786, phi_k_sw: -0.31397427455545834, phi_a_sw: 0.20318777433041982, dphi_b: 1.7257532294482716, dphi_k_sw: 0.8924254950652017, dphi_a_st: 0.2453423975834003, DS: -0.17024777896703897, bias: 0.5447231646193353}
      inter_leg: {phi_t_st: -0.6680175142620182, phi_il: -1.8153222770817543, phi_k_st: -0.22375245356547255, phi_k_sw: -0.3215333519289317, phi_a_sw: 0.3870628410760626, dphi_b: 0.5272855584443312, dphi_t_st: -0.4480969950747828, dphi_il: -1.6601151521315678, bias: 1.0193947679861266}
      stance_knee: {phi_k_st: -2.1944864026060866, dphi_k_st: -2.5036513170223786, DS: -0.13032999337199425, bias: 2.0985685133201026}
      swing_knee: {phi_k_st: -0.11055393616759247, phi_k_sw: 0.005464267835604129, phi_a_sw: 0.21997934907233568, dphi_t_st: -0.2844419066096571, dphi_il: -0.26534637907132874, dphi_k_sw: -0.4902475464511691, DS: 0.12753746247484068, bias: 0.09581519529826761}
      stance_ankle: {phi_k_st: 0.34333205602351763, phi_k_sw: -1.3273783977205311, phi_a_st: -3.199622854723226, phi_a_sw: 0.6828319830277146, dphi_a_st: -0.3748832240966894, DS: -0.3993565314085617, bias: -0.20704877191301346}
      swing_ankle: {phi_il: 0.24471064073837967, phi_k_st: 0.12405551593327889, phi_k_sw: -0.3082472886584306, phi_a_sw: -0.36027057260291173, dphi_t_st: -0.24016707634086784, dphi_a_sw: -0.22575042435278445, DS: -0.09092396065406594, bias: -0.16319161783240047}
    init:
      upper_body: {phi_b: -0.048767910883673216, phi_il: 0.1351451943834392, phi_k_st: -0.03371180201948814, phi_k_sw: -0.013754722885869168, phi_a_sw: 0.26184238917210245, dphi_b: -0.2568665036473661, dphi_k_sw: 0.2809802804296684, dphi_a_st: 0.17823221682777274, DS: -0.003069190135288333, bias: 0.1416566874340191}
      inter_leg: {phi_t_st: -0.06207680009846198, phi_il: 0.18457928463625195, phi_k_st: -0.30768123351369653, phi_k_sw: 0.00814239491250228, phi_a_sw: -0.017207763042490734, dphi_b: -0.21391501847309205, dphi_t_st: 0.3383629133930418, dphi_il: 0.19912464432781854, bias: 0.44621430964503744}
      stance_knee: {phi_k_st: 0.2040512254596143, dphi_k_st: 0.22365082248710624, DS: 0.35505162421779146, bias: 0.3170311113844833}
      swing_knee: {phi_k_st: 0.12052197289897207, phi_k_sw: -0.06903616446978723, phi_a_sw: 0.02556453741152637, dphi_t_st: 0.09709303905683284, dphi_il: -0.17134514397723138, dphi_k_sw: -0.42369961498264763, DS: -0.049723443049706974, bias: -0.30439248467640795}
      stance_ankle: {phi_k_st: 0.09145903466349618, phi_k_sw: 0.31502606599258187, phi_a_st: 0.6461581517449042, phi_a_sw: -0.06629025701301795, dphi_a_st: -0.6054286036098022, DS: -0.2879931210770972, bias: 0.3630730972618984}
      swing_ankle: {phi_il: 0.2227244970056278, phi_k_st: 0.10980695041433043, phi_k_sw: -0.10107857100702888, phi_a_sw: 0.07467524060335427, dphi_t_st: 0.05241755243066085, dphi_a_sw: -0.3222146171890918, DS: 0.17870131083861115, bias: -0.0480714948841111}

- generation: 4429
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1856911855043101
    learning_rates: {upper_body: 0.8885163411285716, inter_leg: 0.3836020294857372, stance_knee: 0.8199123089690472, swing_knee: 0.3842912643509916, stance_ankle: 0.6377278240367157, swing_ankle: 0.1189835735352648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6116962083205124, phi_il: -0.5896013622550286, phi_k_st: -0.3847981324485002, phi_k_sw: -0.26389702840180346, phi_a_sw: 0.255830843312196, dphi_b: 1.7192099583547753, dphi_k_sw: 0.8760675637088994, dphi_a_st: 0.24723380489001612, DS: -0.14679224720479384, bias: 0.5470686416385101}
      inter_leg: {phi_t_st: -0.6802861611021814, phi_il: -1.818548423171094, phi_k_st: -0.20856579551916096, phi_k_sw: -0.3082180664328035, phi_a_sw: 0.3971798709709913, dphi_b: 0.5277367304471985, dphi_t_st: -0.44158849783743837, dphi_il: -1.6515889997415785, bias: 1.0111785123490142}
      stance_knee: {phi_k_st: -2.1886710983602335, dphi_k_st: -2.4816014823709875, DS: -0.12909698354558888, bias: 2.0815375561018366}
      swing_knee: {phi_k_st: -0.11481146024578107, phi_k_sw: 0.006118743803328313, phi_a_sw: 0.22383263289429423, dphi_t_st: -0.27747139823318995, dphi_il: -0.27513781895532896, dphi_k_sw: -0.5070025406091293, DS: 0.1294961842445612, bias: 0.09410531556198176}
      stance_ankle: {phi_k_st: 0.35060987505461433, phi_k_sw: -1.3245583443634745, phi_a_st: -3.2069153362631373, phi_a_sw: 0.6899806617106761, dphi_a_st: -0.4160790955360697, DS: -0.43375296409122555, bias: -0.2261874895907227}
      swing_ankle: {phi_il: 0.24192442462367997, phi_k_st: 0.12331617485911266, phi_k_sw: -0.31250981027324015, phi_a_sw: -0.3592070084976538, dphi_t_st: -0.23765297502525104, dphi_a_sw: -0.22702278230390127, DS: -0.09115098290891814, bias: -0.1642445943253978}
    init:
      upper_body: {phi_b: -0.039824183903473365, phi_il: 0.13117195549401997, phi_k_st: -0.014418734072257706, phi_k_sw: -0.029386376039083176, phi_a_sw: 0.2688436354279331, dphi_b: -0.33525273675206174, dphi_k_sw: 0.2619656321896807, dphi_a_st: 0.19040837144701944, DS: -0.020890350079866088, bias: 0.1259140368375593}
      inter_leg: {phi_t_st: -0.06253573873367209, phi_il: 0.19005088141171878, phi_k_st: -0.30507768034520627, phi_k_sw: 0.005171469470799869, phi_a_sw: -0.01915350978211122, dphi_b: -0.21587532267259263, dphi_t_st: 0.348366597924999, dphi_il: 0.20593151118309072, bias: 0.4428382110859424}
      stance_knee: {phi_k_st: 0.2158349016458918, dphi_k_st: 0.21554901744132468, DS: 0.3798712377881387, bias: 0.2888436216119653}
      swing_knee: {phi_k_st: 0.12109154877260543, phi_k_sw: -0.0601620583972115, phi_a_sw: 0.031734130260810456, dphi_t_st: 0.09823149672114381, dphi_il: -0.1864275276400998, dphi_k_sw: -0.43200666840771135, DS: -0.07382458263306957, bias: -0.31064305075578325}
      stance_ankle: {phi_k_st: 0.08542933979287286, phi_k_sw: 0.3095236631739004, phi_a_st: 0.62076180813631, phi_a_sw: -0.059550299461980746, dphi_a_st: -0.6010827365675295, DS: -0.2868866226498533, bias: 0.3428243073318618}
      swing_ankle: {phi_il: 0.22103018885667658, phi_k_st: 0.11123993177254501, phi_k_sw: -0.10131906440043657, phi_a_sw: 0.07438034759568635, dphi_t_st: 0.04945857300440587, dphi_a_sw: -0.3232248503452484, DS: 0.1818105224925122, bias: -0.049372278510889524}

- generation: 4430
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4675581737493362
    learning_rates: {upper_body: 0.9235206764705902, inter_leg: 0.3923484613488835, stance_knee: 0.8280557548894559, swing_knee: 0.3801355389604174, stance_ankle: 0.6374595578979502, swing_ankle: 0.12603305831932252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.659904574668878, phi_il: -0.5900028668662208, phi_k_st: -0.36539806113519435, phi_k_sw: -0.30802686828196657, phi_a_sw: 0.20807200919509733, dphi_b: 1.7995382526862695, dphi_k_sw: 0.8840268616153846, dphi_a_st: 0.24092430537041332, DS: -0.14101573734627545, bias: 0.5449323485726767}
      inter_leg: {phi_t_st: -0.6676993742206419, phi_il: -1.8360261765633135, phi_k_st: -0.20999849129405504, phi_k_sw: -0.3137487144298484, phi_a_sw: 0.38895280416525374, dphi_b: 0.530671528152296, dphi_t_st: -0.4600533019559649, dphi_il: -1.655859829609071, bias: 1.0144123186237277}
      stance_knee: {phi_k_st: -2.185494939153712, dphi_k_st: -2.5249367538304783, DS: -0.11994175906496367, bias: 2.102800561084162}
      swing_knee: {phi_k_st: -0.10930131115223969, phi_k_sw: 0.00661792264054799, phi_a_sw: 0.23062869751231113, dphi_t_st: -0.2840974204178552, dphi_il: -0.27012010376307244, dphi_k_sw: -0.4893290615349758, DS: 0.12342234364986829, bias: 0.08278616036894866}
      stance_ankle: {phi_k_st: 0.3288105987981723, phi_k_sw: -1.3242066177617073, phi_a_st: -3.1753564777890246, phi_a_sw: 0.7144270449836345, dphi_a_st: -0.38186512817862894, DS: -0.413734066190655, bias: -0.21017493093959486}
      swing_ankle: {phi_il: 0.24059585063517888, phi_k_st: 0.12369142653704912, phi_k_sw: -0.3167974128480506, phi_a_sw: -0.35641549735668393, dphi_t_st: -0.2378164092398031, dphi_a_sw: -0.22105182777158155, DS: -0.09016627973531924, bias: -0.16726073901459199}
    init:
      upper_body: {phi_b: -0.1101796669207943, phi_il: 0.16127339003066068, phi_k_st: -0.0033463559134790342, phi_k_sw: -0.004194942285466683, phi_a_sw: 0.23730547267432286, dphi_b: -0.33197928971213947, dphi_k_sw: 0.2956228689402283, dphi_a_st: 0.15189252076741297, DS: -0.030147678367403008, bias: 0.14300477641438983}
      inter_leg: {phi_t_st: -0.06288338606056244, phi_il: 0.18517650816628495, phi_k_st: -0.30798380088637173, phi_k_sw: 0.0074756267687995336, phi_a_sw: -0.018517773824519704, dphi_b: -0.2253879988438348, dphi_t_st: 0.33855751640828996, dphi_il: 0.20377917286977693, bias: 0.4406364263212206}
      stance_knee: {phi_k_st: 0.14573037430753094, dphi_k_st: 0.211330713476022, DS: 0.37375673633197865, bias: 0.3129738114934033}
      swing_knee: {phi_k_st: 0.12188305087968031, phi_k_sw: -0.061619021232806555, phi_a_sw: 0.03875453785752425, dphi_t_st: 0.12133350193267428, dphi_il: -0.17471425263154333, dphi_k_sw: -0.4182003621823908, DS: -0.07363435228717047, bias: -0.32149800805554424}
      stance_ankle: {phi_k_st: 0.06679738885143376, phi_k_sw: 0.3114292715232123, phi_a_st: 0.6378298464012665, phi_a_sw: -0.05660619775454637, dphi_a_st: -0.5965953450415372, DS: -0.2800715627128959, bias: 0.33228019883383786}
      swing_ankle: {phi_il: 0.2211607755680714, phi_k_st: 0.11034796272773525, phi_k_sw: -0.0983732575861284, phi_a_sw: 0.07775368417886688, dphi_t_st: 0.053944519020604466, dphi_a_sw: -0.32785341318176575, DS: 0.1794245767391689, bias: -0.03672038050990676}

- generation: 4431
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4005140194237853
    learning_rates: {upper_body: 0.8860487511885372, inter_leg: 0.3850040088172378, stance_knee: 0.8580744296862959, swing_knee: 0.3236170161657184, stance_ankle: 0.6415116162364491, swing_ankle: 0.11863843096916661}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.674880048911191, phi_il: -0.5686062274736061, phi_k_st: -0.3798700384856183, phi_k_sw: -0.3131739178279087, phi_a_sw: 0.24327408551925345, dphi_b: 1.7527389639602422, dphi_k_sw: 0.8771861533839223, dphi_a_st: 0.24621202895178207, DS: -0.14438718806032402, bias: 0.5522785551908002}
      inter_leg: {phi_t_st: -0.6728706558609673, phi_il: -1.8316236817484455, phi_k_st: -0.2111587194154067, phi_k_sw: -0.31521951425325007, phi_a_sw: 0.39623397133962424, dphi_b: 0.526977733889728, dphi_t_st: -0.4444568407502619, dphi_il: -1.6631691228394072, bias: 1.0220164680661479}
      stance_knee: {phi_k_st: -2.1808864270746264, dphi_k_st: -2.5265340389695914, DS: -0.12509005138771187, bias: 2.0910143098347507}
      swing_knee: {phi_k_st: -0.10792090322228125, phi_k_sw: 0.006197499856613189, phi_a_sw: 0.22367257803938806, dphi_t_st: -0.28269866993114995, dphi_il: -0.2742418683516264, dphi_k_sw: -0.4960814569271735, DS: 0.12936510385995312, bias: 0.08924523503555498}
      stance_ankle: {phi_k_st: 0.34448586664908026, phi_k_sw: -1.3279834532117893, phi_a_st: -3.209039768041224, phi_a_sw: 0.6942144597633093, dphi_a_st: -0.4343400556943204, DS: -0.433079849172486, bias: -0.23048044825403105}
      swing_ankle: {phi_il: 0.242660897373687, phi_k_st: 0.11858277872992418, phi_k_sw: -0.313823730402923, phi_a_sw: -0.35914005939536736, dphi_t_st: -0.2401925260085396, dphi_a_sw: -0.22535419357143355, DS: -0.09462687986705934, bias: -0.16440477593692418}
    init:
      upper_body: {phi_b: -0.11220123297391646, phi_il: 0.16455463123799569, phi_k_st: 0.013622230629892765, phi_k_sw: 0.004112267798676772, phi_a_sw: 0.24918421252729114, dphi_b: -0.27972129993553035, dphi_k_sw: 0.2664073671929454, dphi_a_st: 0.1877611104522091, DS: -0.020068747791115147, bias: 0.11248008911829785}
      inter_leg: {phi_t_st: -0.06482428401144993, phi_il: 0.16812161270512296, phi_k_st: -0.30275402359551795, phi_k_sw: 0.013269734504236023, phi_a_sw: -0.002102981329282954, dphi_b: -0.21750723672775615, dphi_t_st: 0.34891529731447074, dphi_il: 0.244972515218644, bias: 0.46006192817077013}
      stance_knee: {phi_k_st: 0.1328314827348282, dphi_k_st: 0.2312702121044966, DS: 0.38675614708102385, bias: 0.33313002755228244}
      swing_knee: {phi_k_st: 0.11746493169098063, phi_k_sw: -0.062296460366828205, phi_a_sw: 0.005454449897170031, dphi_t_st: 0.09561800722516337, dphi_il: -0.1858163893446979, dphi_k_sw: -0.3981502803640207, DS: -0.0696692247045446, bias: -0.32032510487957244}
      stance_ankle: {phi_k_st: 0.09039653793723396, phi_k_sw: 0.28978665023096317, phi_a_st: 0.6311831828255746, phi_a_sw: -0.0637572390176044, dphi_a_st: -0.5990506382344392, DS: -0.2874888964829496, bias: 0.3441908551369316}
      swing_ankle: {phi_il: 0.22137851833052585, phi_k_st: 0.11874565383724946, phi_k_sw: -0.10080435710550685, phi_a_sw: 0.07491483487754667, dphi_t_st: 0.060197745034542595, dphi_a_sw: -0.32191826463660095, DS: 0.18004047680222504, bias: -0.04676043765581527}

- generation: 4432
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5003424110365243
    learning_rates: {upper_body: 0.911253671450051, inter_leg: 0.36516890748621483, stance_knee: 0.8569789090240689, swing_knee: 0.3332851791417007, stance_ankle: 0.6515749496674414, swing_ankle: 0.11087498983441212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6078634785544925, phi_il: -0.5706966606134644, phi_k_st: -0.37232104824756207, phi_k_sw: -0.2930460123225876, phi_a_sw: 0.19717728159571887, dphi_b: 1.7994620354834563, dphi_k_sw: 0.8733773486419362, dphi_a_st: 0.24094800472129094, DS: -0.1757184673774136, bias: 0.5737925510798432}
      inter_leg: {phi_t_st: -0.680957545564449, phi_il: -1.8233617094648737, phi_k_st: -0.2266332099602238, phi_k_sw: -0.31329172571749647, phi_a_sw: 0.3950318052282613, dphi_b: 0.5295623313511534, dphi_t_st: -0.45401777105965585, dphi_il: -1.6619364444668459, bias: 1.02186227370104}
      stance_knee: {phi_k_st: -2.198525283417973, dphi_k_st: -2.533413376167438, DS: -0.11418079741534763, bias: 2.0924274837431445}
      swing_knee: {phi_k_st: -0.11604298745311772, phi_k_sw: 0.0033131187724701086, phi_a_sw: 0.22306043151312718, dphi_t_st: -0.2792546019489377, dphi_il: -0.2724291583394993, dphi_k_sw: -0.4990630675520886, DS: 0.11232184968466516, bias: 0.08604693555756195}
      stance_ankle: {phi_k_st: 0.340728708266768, phi_k_sw: -1.3221885165987124, phi_a_st: -3.186562065010599, phi_a_sw: 0.7014397263478086, dphi_a_st: -0.4407435336918061, DS: -0.4013634364043538, bias: -0.2114697452821363}
      swing_ankle: {phi_il: 0.24218228950428916, phi_k_st: 0.11867570197994928, phi_k_sw: -0.3112551895173056, phi_a_sw: -0.36145806693064053, dphi_t_st: -0.23754740885751105, dphi_a_sw: -0.2238951842380303, DS: -0.0918432488292902, bias: -0.16369457021189177}
    init:
      upper_body: {phi_b: -0.03778118102720577, phi_il: 0.13666380984770538, phi_k_st: 0.002493956847427252, phi_k_sw: -0.006774825106767783, phi_a_sw: 0.25352753122517285, dphi_b: -0.30584803518507986, dphi_k_sw: 0.2605822880628876, dphi_a_st: 0.1829878452934652, DS: -0.004189770155802629, bias: 0.11032991817686325}
      inter_leg: {phi_t_st: -0.07160036123001369, phi_il: 0.18614549596649343, phi_k_st: -0.2951851459196622, phi_k_sw: 0.008862429497138485, phi_a_sw: -0.0027775703711309225, dphi_b: -0.21525991273258913, dphi_t_st: 0.3416951519580745, dphi_il: 0.19609054878070054, bias: 0.4551726559772441}
      stance_knee: {phi_k_st: 0.1900243822871065, dphi_k_st: 0.21118209327427195, DS: 0.39193614872693, bias: 0.308661051144453}
      swing_knee: {phi_k_st: 0.11318637108447607, phi_k_sw: -0.06008580194315258, phi_a_sw: 0.0350545827074288, dphi_t_st: 0.10040390809173284, dphi_il: -0.1690520722624997, dphi_k_sw: -0.39703955850761335, DS: -0.06192577742556354, bias: -0.32451666398643625}
      stance_ankle: {phi_k_st: 0.062354809318130276, phi_k_sw: 0.31224314959143196, phi_a_st: 0.6354867004142666, phi_a_sw: -0.0669711762147922, dphi_a_st: -0.5912570649565267, DS: -0.289693696225336, bias: 0.36498808778748976}
      swing_ankle: {phi_il: 0.22128842811148666, phi_k_st: 0.11600608574548127, phi_k_sw: -0.10309718772243871, phi_a_sw: 0.07442295232891213, dphi_t_st: 0.051411579612810704, dphi_a_sw: -0.3288780272383616, DS: 0.18393060394311417, bias: -0.045775852514023704}

- generation: 4433
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3680874138116586
    learning_rates: {upper_body: 0.8865622639337428, inter_leg: 0.3871666642541367, stance_knee: 0.8558949693824669, swing_knee: 0.3266061051918543, stance_ankle: 0.635595544220133, swing_ankle: 0.11850634683849119}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6715098901996137, phi_il: -0.5720764321115475, phi_k_st: -0.38038073023802654, phi_k_sw: -0.31445890971631274, phi_a_sw: 0.2540975022153511, dphi_b: 1.7416616226155688, dphi_k_sw: 0.8746198908826811, dphi_a_st: 0.24822942988942764, DS: -0.14027879256952283, bias: 0.545028852646918}
      inter_leg: {phi_t_st: -0.671738189030347, phi_il: -1.8313461756446618, phi_k_st: -0.21056017378680092, phi_k_sw: -0.31555398388542144, phi_a_sw: 0.39864768417952584, dphi_b: 0.5262361464542548, dphi_t_st: -0.4450138481140127, dphi_il: -1.6618294269390697, bias: 1.015291389965929}
      stance_knee: {phi_k_st: -2.1843958213540517, dphi_k_st: -2.5304314956783083, DS: -0.11589106821364713, bias: 2.0917552714368672}
      swing_knee: {phi_k_st: -0.11087531688937491, phi_k_sw: 0.0034775723672531545, phi_a_sw: 0.2222519703850545, dphi_t_st: -0.28272174724244054, dphi_il: -0.2765439699004334, dphi_k_sw: -0.49595719132659843, DS: 0.12947356646848698, bias: 0.08892731406544674}
      stance_ankle: {phi_k_st: 0.34750689423676734, phi_k_sw: -1.332627481331202, phi_a_st: -3.208817921827582, phi_a_sw: 0.6979101476991161, dphi_a_st: -0.4303882958598062, DS: -0.4327821266447482, bias: -0.23615341148381838}
      swing_ankle: {phi_il: 0.24291388929029836, phi_k_st: 0.11813110587846185, phi_k_sw: -0.31521877670894277, phi_a_sw: -0.35771377056603637, dphi_t_st: -0.23974385553145863, dphi_a_sw: -0.22467014340625688, DS: -0.09412459625153338, bias: -0.16457274270201477}
    init:
      upper_body: {phi_b: -0.11653742718479117, phi_il: 0.15472037461002758, phi_k_st: 0.01486855357195843, phi_k_sw: 0.017599952183433465, phi_a_sw: 0.24841008712643028, dphi_b: -0.28703594322462045, dphi_k_sw: 0.2535007383467443, dphi_a_st: 0.1914257065668854, DS: -0.014928929668951398, bias: 0.10673391084740232}
      inter_leg: {phi_t_st: -0.062233699709555265, phi_il: 0.16789613398644881, phi_k_st: -0.30376999990458253, phi_k_sw: 0.016054681790946115, phi_a_sw: -0.006010894564300167, dphi_b: -0.21673462572051874, dphi_t_st: 0.3494743045269902, dphi_il: 0.24490387308156342, bias: 0.4584501254768318}
      stance_knee: {phi_k_st: 0.1380158688038239, dphi_k_st: 0.22758026754197835, DS: 0.3887800700963963, bias: 0.3298433188303894}
      swing_knee: {phi_k_st: 0.11747500404682494, phi_k_sw: -0.06061727020132216, phi_a_sw: 0.006222816959667036, dphi_t_st: 0.09882897550364204, dphi_il: -0.186001348221353, dphi_k_sw: -0.39711575746995104, DS: -0.07208784487370883, bias: -0.31827071754240266}
      stance_ankle: {phi_k_st: 0.09283679025588616, phi_k_sw: 0.29093793194254935, phi_a_st: 0.6300329814648591, phi_a_sw: -0.06446201722191386, dphi_a_st: -0.5990097728818692, DS: -0.2800424943008188, bias: 0.35134426989018}
      swing_ankle: {phi_il: 0.22082564822186376, phi_k_st: 0.11819056566767745, phi_k_sw: -0.101295279430277, phi_a_sw: 0.07438329438855026, dphi_t_st: 0.060329005095282814, dphi_a_sw: -0.32120589627035123, DS: 0.18025806308728756, bias: -0.046860636736690324}

- generation: 4434
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4554007070768876
    learning_rates: {upper_body: 0.8973529319447932, inter_leg: 0.37851574892943507, stance_knee: 0.8863527773142482, swing_knee: 0.388784887474845, stance_ankle: 0.6679061689428722, swing_ankle: 0.12604676755351832}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6588303636414448, phi_il: -0.5839425244596067, phi_k_st: -0.3730485446288851, phi_k_sw: -0.31705413681130873, phi_a_sw: 0.21409048166687783, dphi_b: 1.823189322684425, dphi_k_sw: 0.8688868626887931, dphi_a_st: 0.23071158700548497, DS: -0.15629064867075315, bias: 0.5271299539888791}
      inter_leg: {phi_t_st: -0.684702811942802, phi_il: -1.8215015514050277, phi_k_st: -0.2156592836060376, phi_k_sw: -0.3046989497023514, phi_a_sw: 0.39426314199766854, dphi_b: 0.5292612576870183, dphi_t_st: -0.44718720184843214, dphi_il: -1.6632450627901194, bias: 1.0208744071136748}
      stance_knee: {phi_k_st: -2.1980437682194025, dphi_k_st: -2.494708435683637, DS: -0.11449980075629132, bias: 2.0819084331357236}
      swing_knee: {phi_k_st: -0.10591471985982263, phi_k_sw: 0.011598512716698641, phi_a_sw: 0.2172882957428925, dphi_t_st: -0.2732926512995722, dphi_il: -0.2721338906483297, dphi_k_sw: -0.49671191939167414, DS: 0.13407262586796617, bias: 0.08698404112557648}
      stance_ankle: {phi_k_st: 0.3199528566084498, phi_k_sw: -1.3313195225688361, phi_a_st: -3.1821033280118978, phi_a_sw: 0.6952044461213536, dphi_a_st: -0.35794523604594075, DS: -0.3915144380494984, bias: -0.21236073465179067}
      swing_ankle: {phi_il: 0.24034358807800046, phi_k_st: 0.12097238525934266, phi_k_sw: -0.3151077619027782, phi_a_sw: -0.3549823055448002, dphi_t_st: -0.2384130870108303, dphi_a_sw: -0.2283537992002785, DS: -0.09033358215260762, bias: -0.16311271833184632}
    init:
      upper_body: {phi_b: -0.11379765250324436, phi_il: 0.16704001074669778, phi_k_st: -0.016518445137319263, phi_k_sw: -0.0007294654674841236, phi_a_sw: 0.2584235407896418, dphi_b: -0.30574554009151433, dphi_k_sw: 0.2742592686265721, dphi_a_st: 0.1621619721203371, DS: -0.03725446884802759, bias: 0.13359345430789563}
      inter_leg: {phi_t_st: -0.07256412030678291, phi_il: 0.18636835685603464, phi_k_st: -0.2942653117680842, phi_k_sw: 0.010357650912291712, phi_a_sw: -0.0013445343850312494, dphi_b: -0.21532487887816337, dphi_t_st: 0.3372571988099362, dphi_il: 0.20419051977942895, bias: 0.4429210679677726}
      stance_knee: {phi_k_st: 0.1795805393796765, dphi_k_st: 0.20112530618011412, DS: 0.3824019277950766, bias: 0.2866836194773953}
      swing_knee: {phi_k_st: 0.12351946044408549, phi_k_sw: -0.08812524841478, phi_a_sw: 0.0395359655052595, dphi_t_st: 0.11163722016288555, dphi_il: -0.17819837012364023, dphi_k_sw: -0.3971926006009972, DS: -0.08310474196861627, bias: -0.32110955447465656}
      stance_ankle: {phi_k_st: 0.07864391850809498, phi_k_sw: 0.3123959075581667, phi_a_st: 0.6290572039989957, phi_a_sw: -0.06057240356491884, dphi_a_st: -0.6092267367548634, DS: -0.3119876067739101, bias: 0.36519244804561707}
      swing_ankle: {phi_il: 0.22071227185792613, phi_k_st: 0.11761327171113348, phi_k_sw: -0.09924548244329696, phi_a_sw: 0.07950061767581758, dphi_t_st: 0.048397808031954925, dphi_a_sw: -0.3228669134220681, DS: 0.18153926083944869, bias: -0.04605008958277375}

- generation: 4435
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5074545527912993
    learning_rates: {upper_body: 0.8953669953037513, inter_leg: 0.37091463509367545, stance_knee: 0.8672857662031727, swing_knee: 0.34434529819951637, stance_ankle: 0.6451617800419467, swing_ankle: 0.13867694325943958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6274827510679672, phi_il: -0.5654534989287664, phi_k_st: -0.37567799242383415, phi_k_sw: -0.2984138068039211, phi_a_sw: 0.26458444541121123, dphi_b: 1.8248878558600248, dphi_k_sw: 0.8705403205948915, dphi_a_st: 0.3024733782433354, DS: -0.16981349995065367, bias: 0.5665984027251836}
      inter_leg: {phi_t_st: -0.6674098845129988, phi_il: -1.8201698237097073, phi_k_st: -0.22022556081833666, phi_k_sw: -0.3273343259836097, phi_a_sw: 0.39514996040337974, dphi_b: 0.5261621753362287, dphi_t_st: -0.4447094008317228, dphi_il: -1.6456868181833955, bias: 1.0219305130572987}
      stance_knee: {phi_k_st: -2.1970430092169932, dphi_k_st: -2.445773856799933, DS: -0.11550246471554658, bias: 2.1125490622886747}
      swing_knee: {phi_k_st: -0.11687314429516633, phi_k_sw: 0.0036659109559257935, phi_a_sw: 0.23120572459853758, dphi_t_st: -0.2776764970268127, dphi_il: -0.27169823462325104, dphi_k_sw: -0.4932477384451034, DS: 0.11195150491690253, bias: 0.08625533424929406}
      stance_ankle: {phi_k_st: 0.34243865558190756, phi_k_sw: -1.3109386472005908, phi_a_st: -3.1854094300344875, phi_a_sw: 0.7013136968611408, dphi_a_st: -0.36717933289770693, DS: -0.4249077833984402, bias: -0.21732560355891148}
      swing_ankle: {phi_il: 0.24144004647415687, phi_k_st: 0.12087982245814355, phi_k_sw: -0.3122226559291202, phi_a_sw: -0.3606908652234522, dphi_t_st: -0.2377347767515454, dphi_a_sw: -0.2240331500418665, DS: -0.09014367806872775, bias: -0.16237724731286718}
    init:
      upper_body: {phi_b: -0.034022856630687985, phi_il: 0.1711505679947654, phi_k_st: 0.0052168849711415975, phi_k_sw: 0.005225856101256923, phi_a_sw: 0.23490801993169838, dphi_b: -0.3024830756950297, dphi_k_sw: 0.2585420790944484, dphi_a_st: 0.12732629087478708, DS: 0.0041390807336585955, bias: 0.10991830373582995}
      inter_leg: {phi_t_st: -0.06145244119371955, phi_il: 0.18459723086959526, phi_k_st: -0.3046594689530521, phi_k_sw: -0.001746354733672899, phi_a_sw: -0.020881836915619394, dphi_b: -0.21218908176373177, dphi_t_st: 0.3349435314435732, dphi_il: 0.20651000438784017, bias: 0.4535998548793221}
      stance_knee: {phi_k_st: 0.18890528915724902, dphi_k_st: 0.2103649840621264, DS: 0.39270585204930114, bias: 0.33010404513376884}
      swing_knee: {phi_k_st: 0.11435889326193234, phi_k_sw: -0.06457691863511432, phi_a_sw: 0.03156117578801464, dphi_t_st: 0.09837967148332542, dphi_il: -0.16713517277839215, dphi_k_sw: -0.3950600699422352, DS: -0.05942389175635857, bias: -0.31118268168209434}
      stance_ankle: {phi_k_st: 0.06466227119611638, phi_k_sw: 0.2802989696039277, phi_a_st: 0.6257735161936555, phi_a_sw: -0.06038111716634919, dphi_a_st: -0.5978968494665052, DS: -0.2828305887452268, bias: 0.36951610031946663}
      swing_ankle: {phi_il: 0.22113131250848017, phi_k_st: 0.11753683318786697, phi_k_sw: -0.10351938812363903, phi_a_sw: 0.07569223306240724, dphi_t_st: 0.053163012374224584, dphi_a_sw: -0.3293077904361043, DS: 0.17961866012251987, bias: -0.04924594666599428}

- generation: 4436
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.37724152000024963
    learning_rates: {upper_body: 0.889017155745335, inter_leg: 0.35989902010757646, stance_knee: 0.8577810453456353, swing_knee: 0.35717019990467236, stance_ankle: 0.6198243970657531, swing_ankle: 0.11260805854166614}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.658080265848714, phi_il: -0.5752316887278371, phi_k_st: -0.36540944422090504, phi_k_sw: -0.30570054856764844, phi_a_sw: 0.1971267546142131, dphi_b: 1.7946136544765516, dphi_k_sw: 0.8631367757087438, dphi_a_st: 0.22991474057861688, DS: -0.1526850245513607, bias: 0.5598502815604514}
      inter_leg: {phi_t_st: -0.6917066769836457, phi_il: -1.8204879934471088, phi_k_st: -0.22154867933743405, phi_k_sw: -0.3129483509960704, phi_a_sw: 0.39055853841706895, dphi_b: 0.5247758040680078, dphi_t_st: -0.4454621135588181, dphi_il: -1.6631190887886977, bias: 1.0186774041710658}
      stance_knee: {phi_k_st: -2.1860289662228545, dphi_k_st: -2.496759204489603, DS: -0.13806917019467835, bias: 2.0869517267502635}
      swing_knee: {phi_k_st: -0.1174398286784605, phi_k_sw: 0.013045168713974625, phi_a_sw: 0.22005735778283614, dphi_t_st: -0.281441642438255, dphi_il: -0.26774233320046953, dphi_k_sw: -0.5014271157781482, DS: 0.12338593205520439, bias: 0.08484345123229213}
      stance_ankle: {phi_k_st: 0.3389874117695654, phi_k_sw: -1.3278165632600594, phi_a_st: -3.1992484868066726, phi_a_sw: 0.694466231547497, dphi_a_st: -0.44365937512576037, DS: -0.42266744635876075, bias: -0.2281360481964497}
      swing_ankle: {phi_il: 0.24256826532858647, phi_k_st: 0.11879074365298627, phi_k_sw: -0.3166020427804845, phi_a_sw: -0.3617436096190408, dphi_t_st: -0.2360890454219067, dphi_a_sw: -0.22465313862925534, DS: -0.09390874494006331, bias: -0.1643192905818162}
    init:
      upper_body: {phi_b: -0.05600207465103218, phi_il: 0.1693594627996966, phi_k_st: 0.004054989895073954, phi_k_sw: -0.0071568444219551495, phi_a_sw: 0.2602974472463651, dphi_b: -0.3252972877901225, dphi_k_sw: 0.27142640640033766, dphi_a_st: 0.20089804526376223, DS: -0.030195196513224075, bias: 0.13043613243893967}
      inter_leg: {phi_t_st: -0.07329802130208644, phi_il: 0.18224689528392196, phi_k_st: -0.29118615187526903, phi_k_sw: 0.012661540900292359, phi_a_sw: -0.021067867623206084, dphi_b: -0.2145478389630904, dphi_t_st: 0.33685709167957456, dphi_il: 0.19606312736126336, bias: 0.44303370792977476}
      stance_knee: {phi_k_st: 0.17894226239988237, dphi_k_st: 0.19450751386747706, DS: 0.3661803486021555, bias: 0.2995201191189153}
      swing_knee: {phi_k_st: 0.11325129488622503, phi_k_sw: -0.08455433446278629, phi_a_sw: 0.03498318935793859, dphi_t_st: 0.09833968991006796, dphi_il: -0.1702475282330433, dphi_k_sw: -0.43505550413318195, DS: -0.06896898838075335, bias: -0.324599983995523}
      stance_ankle: {phi_k_st: 0.0741326947536695, phi_k_sw: 0.31015345058101185, phi_a_st: 0.6505238777390154, phi_a_sw: -0.06728064118380847, dphi_a_st: -0.5897022359847486, DS: -0.28574946245040334, bias: 0.35607053849924397}
      swing_ankle: {phi_il: 0.22364333015831317, phi_k_st: 0.11796609945484715, phi_k_sw: -0.09908087258927252, phi_a_sw: 0.07406132888264542, dphi_t_st: 0.05168445282807472, dphi_a_sw: -0.3286942571872348, DS: 0.18231199744982166, bias: -0.04869076617947463}

- generation: 4437
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4141754450956446
    learning_rates: {upper_body: 0.8890090130585773, inter_leg: 0.34567343606371775, stance_knee: 0.8568476238663244, swing_knee: 0.3589167074393721, stance_ankle: 0.6035979148852852, swing_ankle: 0.11397622940516974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6261768921475124, phi_il: -0.5708215075368687, phi_k_st: -0.3623613208860073, phi_k_sw: -0.3052041774980602, phi_a_sw: 0.2216897589707521, dphi_b: 1.8108798650884717, dphi_k_sw: 0.8771017933866199, dphi_a_st: 0.22903689240730368, DS: -0.14661680054763265, bias: 0.571127562619909}
      inter_leg: {phi_t_st: -0.6757639496561751, phi_il: -1.8219732943941807, phi_k_st: -0.20294759877255433, phi_k_sw: -0.3276467815527529, phi_a_sw: 0.39601807189441024, dphi_b: 0.5263436009909037, dphi_t_st: -0.4412514798908875, dphi_il: -1.6476083025479502, bias: 1.0174034419511864}
      stance_knee: {phi_k_st: -2.179627699780784, dphi_k_st: -2.4503579211054176, DS: -0.14037933239310976, bias: 2.0823636189393118}
      swing_knee: {phi_k_st: -0.12007849000380867, phi_k_sw: 0.014189638051384897, phi_a_sw: 0.21794389531828134, dphi_t_st: -0.2827801459145752, dphi_il: -0.2691744294368691, dphi_k_sw: -0.4924623465549233, DS: 0.1236514322327939, bias: 0.09057770567769104}
      stance_ankle: {phi_k_st: 0.338000519780664, phi_k_sw: -1.326353205250168, phi_a_st: -3.199091248129447, phi_a_sw: 0.68788812719784, dphi_a_st: -0.444710768241867, DS: -0.41873497332975357, bias: -0.229621047475131}
      swing_ankle: {phi_il: 0.2384475235850177, phi_k_st: 0.12093922082553114, phi_k_sw: -0.31595947281409625, phi_a_sw: -0.36264501901386054, dphi_t_st: -0.2371159330402607, dphi_a_sw: -0.22413891400918384, DS: -0.08747456304103342, bias: -0.16418296235264543}
    init:
      upper_body: {phi_b: -0.040385540199389745, phi_il: 0.17011175710640225, phi_k_st: 0.009003988048413932, phi_k_sw: -0.006886061845440799, phi_a_sw: 0.26895305903983896, dphi_b: -0.32467812246641975, dphi_k_sw: 0.2547161906585882, dphi_a_st: 0.21250098764388012, DS: -0.03005376592127154, bias: 0.11223244303899586}
      inter_leg: {phi_t_st: -0.06759695885333847, phi_il: 0.1899008226055752, phi_k_st: -0.30923675940692785, phi_k_sw: 0.0017420105957084166, phi_a_sw: -0.022296706107555145, dphi_b: -0.21583348523981377, dphi_t_st: 0.3354965648273608, dphi_il: 0.20235265752582854, bias: 0.4412744105642169}
      stance_knee: {phi_k_st: 0.17188436073960933, dphi_k_st: 0.20020832407781722, DS: 0.3717278450780055, bias: 0.3030033273330231}
      swing_knee: {phi_k_st: 0.11081734025906677, phi_k_sw: -0.07905156986899589, phi_a_sw: 0.03587277508975942, dphi_t_st: 0.09757925835558615, dphi_il: -0.17200682669872625, dphi_k_sw: -0.39784505998982544, DS: -0.07035137999556948, bias: -0.3254718275023638}
      stance_ankle: {phi_k_st: 0.07206332525945928, phi_k_sw: 0.3097043446469827, phi_a_st: 0.6501946825384178, phi_a_sw: -0.06311282869444286, dphi_a_st: -0.5895343128043172, DS: -0.28404399153520254, bias: 0.35847292781818074}
      swing_ankle: {phi_il: 0.21853738866093433, phi_k_st: 0.11606265135032302, phi_k_sw: -0.0978222607673363, phi_a_sw: 0.0748680671042534, dphi_t_st: 0.05237444975681447, dphi_a_sw: -0.3286990759800128, DS: 0.17718524707950653, bias: -0.049411327823245935}

- generation: 4438
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3682244946338231
    learning_rates: {upper_body: 0.8035053127426647, inter_leg: 0.3778680869432779, stance_knee: 0.8555817845181842, swing_knee: 0.31956956198759573, stance_ankle: 0.6399560408152057, swing_ankle: 0.1401272120176312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6166580600734586, phi_il: -0.5651348933453759, phi_k_st: -0.36426778088720185, phi_k_sw: -0.28277459786959824, phi_a_sw: 0.21925840358780388, dphi_b: 1.7137992897803496, dphi_k_sw: 0.8754073940690199, dphi_a_st: 0.23053793477604864, DS: -0.16022520735633308, bias: 0.5576907904556514}
      inter_leg: {phi_t_st: -0.6789717794160365, phi_il: -1.8283977262514544, phi_k_st: -0.21524050737455308, phi_k_sw: -0.3083397305305927, phi_a_sw: 0.39511770773885363, dphi_b: 0.5294623187513868, dphi_t_st: -0.44455629872159547, dphi_il: -1.6584872728411324, bias: 1.018464006576512}
      stance_knee: {phi_k_st: -2.1952066674342627, dphi_k_st: -2.4433656648784416, DS: -0.11264081867862456, bias: 2.108118502532126}
      swing_knee: {phi_k_st: -0.11042845807034662, phi_k_sw: 0.003010659957768382, phi_a_sw: 0.2372107504580346, dphi_t_st: -0.27934023939262514, dphi_il: -0.26833603924480864, dphi_k_sw: -0.4980152433229309, DS: 0.12435739782280512, bias: 0.09425389687281759}
      stance_ankle: {phi_k_st: 0.31285110326215765, phi_k_sw: -1.3232573511154575, phi_a_st: -3.1823850933985707, phi_a_sw: 0.6959997720652337, dphi_a_st: -0.3861475132364743, DS: -0.4401775508087194, bias: -0.22257761952234612}
      swing_ankle: {phi_il: 0.24132677612990952, phi_k_st: 0.12164778260152985, phi_k_sw: -0.3117819235092601, phi_a_sw: -0.3569350881130265, dphi_t_st: -0.24128292625719794, dphi_a_sw: -0.2245648520449985, DS: -0.09270485118434035, bias: -0.16158021116355403}
    init:
      upper_body: {phi_b: -0.03189134322676321, phi_il: 0.13908402641201542, phi_k_st: 0.014884887097409203, phi_k_sw: 0.006968242659980865, phi_a_sw: 0.25469765466517497, dphi_b: -0.28618175714995325, dphi_k_sw: 0.2476696224325049, dphi_a_st: 0.18919316281542992, DS: 0.011607853542795487, bias: 0.08718146660966816}
      inter_leg: {phi_t_st: -0.07364221819493816, phi_il: 0.1691526636404134, phi_k_st: -0.2959275102647768, phi_k_sw: 0.022907985410950703, phi_a_sw: -0.0026600534673378775, dphi_b: -0.2166682128166009, dphi_t_st: 0.3368862019440479, dphi_il: 0.2063554060413236, bias: 0.4422596468649394}
      stance_knee: {phi_k_st: 0.1898626897890346, dphi_k_st: 0.22422355617883635, DS: 0.3805835744766068, bias: 0.3288391976721089}
      swing_knee: {phi_k_st: 0.10830627772385491, phi_k_sw: -0.06980227328923427, phi_a_sw: 0.02991286027204288, dphi_t_st: 0.11175779377059242, dphi_il: -0.17151090208215683, dphi_k_sw: -0.4036617497271916, DS: -0.07156802961767542, bias: -0.3169958351810202}
      stance_ankle: {phi_k_st: 0.0933936557388467, phi_k_sw: 0.2892792222732895, phi_a_st: 0.6590396844097394, phi_a_sw: -0.08036740415680774, dphi_a_st: -0.6069702091551945, DS: -0.28855186638217567, bias: 0.3263477915653705}
      swing_ankle: {phi_il: 0.22217803929652827, phi_k_st: 0.11875105901500732, phi_k_sw: -0.09830612216151118, phi_a_sw: 0.07861105296987553, dphi_t_st: 0.05294482540058702, dphi_a_sw: -0.32161468928227993, DS: 0.18291135809820033, bias: -0.05006063678625107}

- generation: 4439
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3919652097684729
    learning_rates: {upper_body: 0.9334590720333981, inter_leg: 0.3696724032785128, stance_knee: 0.8602140015893589, swing_knee: 0.3527575419145531, stance_ankle: 0.644686476150999, swing_ankle: 0.06363190831441518}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.622766713071495, phi_il: -0.57284910627421, phi_k_st: -0.3707646584976491, phi_k_sw: -0.2662213842677486, phi_a_sw: 0.2219401451458183, dphi_b: 1.8289678316268807, dphi_k_sw: 0.8854808588481597, dphi_a_st: 0.2403938304675686, DS: -0.1787015597676602, bias: 0.5215763239152496}
      inter_leg: {phi_t_st: -0.6764888333569904, phi_il: -1.8172099261232308, phi_k_st: -0.21967882383163734, phi_k_sw: -0.3161539386227294, phi_a_sw: 0.3872210400365569, dphi_b: 0.5344336234438438, dphi_t_st: -0.44527687270918365, dphi_il: -1.6682034619960235, bias: 1.0210414175924118}
      stance_knee: {phi_k_st: -2.176301860944867, dphi_k_st: -2.527023957048565, DS: -0.12003326885869059, bias: 2.1094645899443845}
      swing_knee: {phi_k_st: -0.10446855741753211, phi_k_sw: 0.01500786075291677, phi_a_sw: 0.2375486418215124, dphi_t_st: -0.27908565433423393, dphi_il: -0.2698013118670642, dphi_k_sw: -0.4952523393449042, DS: 0.1340257569145078, bias: 0.0829926930152552}
      stance_ankle: {phi_k_st: 0.33995635553109754, phi_k_sw: -1.3007260084385237, phi_a_st: -3.183622391838905, phi_a_sw: 0.726106617647906, dphi_a_st: -0.44327139621494005, DS: -0.41225145618125597, bias: -0.20809761153193318}
      swing_ankle: {phi_il: 0.24058601826780848, phi_k_st: 0.12123354256140163, phi_k_sw: -0.3116500572207489, phi_a_sw: -0.3618968608037394, dphi_t_st: -0.23832445605473285, dphi_a_sw: -0.22439512192574876, DS: -0.09462230221033265, bias: -0.16299242246851547}
    init:
      upper_body: {phi_b: -0.04360287035432999, phi_il: 0.1442034735558494, phi_k_st: 0.004871273875609171, phi_k_sw: -0.01157749488286561, phi_a_sw: 0.2590134386263119, dphi_b: -0.3123578931187723, dphi_k_sw: 0.2794454090116432, dphi_a_st: 0.19266988995054934, DS: 0.04983370420419328, bias: 0.12158508332620663}
      inter_leg: {phi_t_st: -0.06504802032827443, phi_il: 0.20383816060917348, phi_k_st: -0.2888387001626886, phi_k_sw: 0.004905352213034689, phi_a_sw: -0.009023983297060006, dphi_b: -0.21623791337895368, dphi_t_st: 0.3315060316995836, dphi_il: 0.23427681960850696, bias: 0.44037006460142253}
      stance_knee: {phi_k_st: 0.12791893738076396, dphi_k_st: 0.2227831018836556, DS: 0.35392961518684124, bias: 0.31619791555819843}
      swing_knee: {phi_k_st: 0.11922100486774799, phi_k_sw: -0.06827444632441654, phi_a_sw: 0.04221233423257272, dphi_t_st: 0.10594786096421631, dphi_il: -0.17607513480594061, dphi_k_sw: -0.413828925655848, DS: -0.07336486782966757, bias: -0.3130854597590039}
      stance_ankle: {phi_k_st: 0.06710784122878288, phi_k_sw: 0.29714239491108596, phi_a_st: 0.6642216083174138, phi_a_sw: -0.047855981980012605, dphi_a_st: -0.6033310061538574, DS: -0.2767725635821886, bias: 0.3706017152757286}
      swing_ankle: {phi_il: 0.21837085309652407, phi_k_st: 0.11829892993322737, phi_k_sw: -0.10130049165017047, phi_a_sw: 0.07447228714168694, dphi_t_st: 0.05190811088375024, dphi_a_sw: -0.32812727530324837, DS: 0.1868278075114961, bias: -0.046884525160169534}

- generation: 4440
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5132163669301245
    learning_rates: {upper_body: 0.8613365005119303, inter_leg: 0.37031192548799635, stance_knee: 0.860181168781206, swing_knee: 0.3257907553790632, stance_ankle: 0.6345704084247272, swing_ankle: 0.12384154122935738}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6491591318859928, phi_il: -0.568431853465082, phi_k_st: -0.3781142145757978, phi_k_sw: -0.2787641931201918, phi_a_sw: 0.21850415445448398, dphi_b: 1.7854668037428711, dphi_k_sw: 0.8620298463492848, dphi_a_st: 0.24228809422891112, DS: -0.17315319637234278, bias: 0.5596005010240873}
      inter_leg: {phi_t_st: -0.6788782408014328, phi_il: -1.820346113744608, phi_k_st: -0.22862731237088846, phi_k_sw: -0.3122613613646873, phi_a_sw: 0.406302370246722, dphi_b: 0.5313231006365006, dphi_t_st: -0.44713341291887365, dphi_il: -1.6527691753366285, bias: 1.0190941640028692}
      stance_knee: {phi_k_st: -2.2107650554916947, dphi_k_st: -2.44688031538995, DS: -0.12990100639654364, bias: 2.08938882842035}
      swing_knee: {phi_k_st: -0.12017749574015572, phi_k_sw: 0.004005495120951788, phi_a_sw: 0.21635918557272835, dphi_t_st: -0.2799176785808001, dphi_il: -0.2738990144321412, dphi_k_sw: -0.49447770120115186, DS: 0.11057051943403441, bias: 0.09897586446853177}
      stance_ankle: {phi_k_st: 0.3053728019429107, phi_k_sw: -1.2970494596881916, phi_a_st: -3.19212827818056, phi_a_sw: 0.7155730328188357, dphi_a_st: -0.4426423814000523, DS: -0.4379579633571847, bias: -0.22355727586408647}
      swing_ankle: {phi_il: 0.23958157448259998, phi_k_st: 0.11931336604255513, phi_k_sw: -0.31214646972934396, phi_a_sw: -0.35720865981086414, dphi_t_st: -0.2400659315280598, dphi_a_sw: -0.2246323085695993, DS: -0.09245034453063493, bias: -0.16170049571284612}
    init:
      upper_body: {phi_b: -0.057467072437630766, phi_il: 0.16616649690206553, phi_k_st: -0.0016950556152946872, phi_k_sw: -0.022247591757654887, phi_a_sw: 0.25122269440755085, dphi_b: -0.3403426274949666, dphi_k_sw: 0.25891957970878554, dphi_a_st: 0.18917221486965846, DS: -0.038556491737115874, bias: 0.12016294802452875}
      inter_leg: {phi_t_st: -0.07236650928328704, phi_il: 0.20517865960325746, phi_k_st: -0.29475659382334546, phi_k_sw: 0.023979809399112196, phi_a_sw: -0.00792675390241696, dphi_b: -0.22262090519086547, dphi_t_st: 0.32972919038386683, dphi_il: 0.20388977414193102, bias: 0.4579025180998626}
      stance_knee: {phi_k_st: 0.1720024742586492, dphi_k_st: 0.23153104384132672, DS: 0.39649804046774284, bias: 0.3011788483989987}
      swing_knee: {phi_k_st: 0.11081412886565611, phi_k_sw: -0.06816511315067778, phi_a_sw: 0.036337176551939715, dphi_t_st: 0.10132624124393277, dphi_il: -0.1676198038356035, dphi_k_sw: -0.4109435050609128, DS: -0.06305016544994693, bias: -0.2988554435653925}
      stance_ankle: {phi_k_st: 0.08957356595371987, phi_k_sw: 0.27533455952427943, phi_a_st: 0.6434216472199873, phi_a_sw: -0.05729158136629092, dphi_a_st: -0.5919593933884616, DS: -0.2877182854692763, bias: 0.32745791919604944}
      swing_ankle: {phi_il: 0.21775031927767877, phi_k_st: 0.11933359250927562, phi_k_sw: -0.10509491607919272, phi_a_sw: 0.0780068372917047, dphi_t_st: 0.05109517624330237, dphi_a_sw: -0.32933721559881013, DS: 0.18586512859046028, bias: -0.051140569829426975}

- generation: 4441
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.29558392848378995
    learning_rates: {upper_body: 0.8896887106485747, inter_leg: 0.370773577830873, stance_knee: 0.8628730264364889, swing_knee: 0.31512457025497453, stance_ankle: 0.6529150411526958, swing_ankle: 0.09878245280395934}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.603974616939908, phi_il: -0.5941319867323409, phi_k_st: -0.380910886574463, phi_k_sw: -0.2774475450532459, phi_a_sw: 0.22091777599880086, dphi_b: 1.802069907896567, dphi_k_sw: 0.8751333222643439, dphi_a_st: 0.24334718277835637, DS: -0.16280869288234764, bias: 0.564894162263482}
      inter_leg: {phi_t_st: -0.6783723347545471, phi_il: -1.8263036275460638, phi_k_st: -0.20993352399785215, phi_k_sw: -0.3199969843896632, phi_a_sw: 0.39631008968345466, dphi_b: 0.5401784450010205, dphi_t_st: -0.44836224419109766, dphi_il: -1.6508004415848436, bias: 1.0172017761499257}
      stance_knee: {phi_k_st: -2.187155746545758, dphi_k_st: -2.532205901966043, DS: -0.11391628934563028, bias: 2.1111383095578904}
      swing_knee: {phi_k_st: -0.1239937345036245, phi_k_sw: 0.006642864135990233, phi_a_sw: 0.22378905718496453, dphi_t_st: -0.2771666322476919, dphi_il: -0.2764470388997484, dphi_k_sw: -0.4953877618407763, DS: 0.12203508006664633, bias: 0.0937143919260826}
      stance_ankle: {phi_k_st: 0.31141956473061644, phi_k_sw: -1.3182412413806406, phi_a_st: -3.187139202630276, phi_a_sw: 0.6986864296784253, dphi_a_st: -0.4285338439202798, DS: -0.4196159865410981, bias: -0.20851164168041558}
      swing_ankle: {phi_il: 0.2388790230153144, phi_k_st: 0.11815583713200252, phi_k_sw: -0.3135977103867106, phi_a_sw: -0.3549874912380299, dphi_t_st: -0.238492510545805, dphi_a_sw: -0.22496003375391815, DS: -0.09270665396650349, bias: -0.1615790703540521}
    init:
      upper_body: {phi_b: -0.046666128518393336, phi_il: 0.15991060857106215, phi_k_st: -0.001425639347685515, phi_k_sw: -0.022872462956861128, phi_a_sw: 0.2578706467348822, dphi_b: -0.39063966891936686, dphi_k_sw: 0.2842597211393452, dphi_a_st: 0.1856843992616712, DS: -0.039936000557518316, bias: 0.11032503021009198}
      inter_leg: {phi_t_st: -0.06626885773479092, phi_il: 0.17093206504594247, phi_k_st: -0.314826724078461, phi_k_sw: 0.008123932046016405, phi_a_sw: -0.003554425030994017, dphi_b: -0.20419934706864537, dphi_t_st: 0.3265094241589954, dphi_il: 0.215374344298447, bias: 0.4585995479275479}
      stance_knee: {phi_k_st: 0.17203807373995753, dphi_k_st: 0.18838969584333304, DS: 0.3548169946122274, bias: 0.31213771905775267}
      swing_knee: {phi_k_st: 0.1122884956472055, phi_k_sw: -0.06594831101111426, phi_a_sw: 0.03225420786970856, dphi_t_st: 0.10020134169518603, dphi_il: -0.163506225946749, dphi_k_sw: -0.4140731093989045, DS: -0.058875925992473446, bias: -0.3080344932512939}
      stance_ankle: {phi_k_st: 0.04361127513833336, phi_k_sw: 0.2829638799882611, phi_a_st: 0.6402958628322883, phi_a_sw: -0.07740221438283584, dphi_a_st: -0.6026731541683017, DS: -0.2739314195167325, bias: 0.36980608954892763}
      swing_ankle: {phi_il: 0.21748364419772426, phi_k_st: 0.11691294502885864, phi_k_sw: -0.10234474035523872, phi_a_sw: 0.07838136795161789, dphi_t_st: 0.05401356216845507, dphi_a_sw: -0.32089145428503224, DS: 0.18474222910833563, bias: -0.051785507258273786}

- generation: 4442
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4242112954944939
    learning_rates: {upper_body: 0.9562309807429212, inter_leg: 0.37743211888005823, stance_knee: 0.8684942229876571, swing_knee: 0.3474447917661822, stance_ankle: 0.6628276701481364, swing_ankle: 0.11992650204408087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6623460525237002, phi_il: -0.562652627261908, phi_k_st: -0.38078508330039024, phi_k_sw: -0.2812426140708433, phi_a_sw: 0.1995847244213255, dphi_b: 1.7953791625739317, dphi_k_sw: 0.8543738095411295, dphi_a_st: 0.2261906920285784, DS: -0.17680791429744275, bias: 0.5186083636996557}
      inter_leg: {phi_t_st: -0.6811723895397925, phi_il: -1.8253411426386787, phi_k_st: -0.21171000158722267, phi_k_sw: -0.31468246917870757, phi_a_sw: 0.39387349430314444, dphi_b: 0.5376997045032373, dphi_t_st: -0.44664931705898775, dphi_il: -1.6592729566373752, bias: 1.0116984696676519}
      stance_knee: {phi_k_st: -2.21435533737384, dphi_k_st: -2.454360547767274, DS: -0.12695743981497343, bias: 2.099109152332753}
      swing_knee: {phi_k_st: -0.1136333546122799, phi_k_sw: 0.021765684220049108, phi_a_sw: 0.23207054968527854, dphi_t_st: -0.2774516951969206, dphi_il: -0.2802868871363261, dphi_k_sw: -0.5018581682735146, DS: 0.11766690508816523, bias: 0.07986915250184211}
      stance_ankle: {phi_k_st: 0.339997872213692, phi_k_sw: -1.345951688749261, phi_a_st: -3.189091118784225, phi_a_sw: 0.7184584787411147, dphi_a_st: -0.3744627589151199, DS: -0.43467671533706453, bias: -0.19708794224085294}
      swing_ankle: {phi_il: 0.24336785947110082, phi_k_st: 0.12202150604696493, phi_k_sw: -0.316337220290973, phi_a_sw: -0.35522196489077146, dphi_t_st: -0.23642145728590222, dphi_a_sw: -0.22530982344996314, DS: -0.0941961067881324, bias: -0.1613052703705502}
    init:
      upper_body: {phi_b: -0.1389141667041974, phi_il: 0.14873294399217699, phi_k_st: 0.008230172291123878, phi_k_sw: -0.021400355867632143, phi_a_sw: 0.24839944586739715, dphi_b: -0.2996120631529814, dphi_k_sw: 0.2561759185869687, dphi_a_st: 0.16594896359862374, DS: 0.0005807465008676833, bias: 0.12435460431855605}
      inter_leg: {phi_t_st: -0.066061282781195, phi_il: 0.1911316268881537, phi_k_st: -0.30443179681768306, phi_k_sw: 0.007710535246111123, phi_a_sw: -0.012704224938730814, dphi_b: -0.19695400409777533, dphi_t_st: 0.3542816345139454, dphi_il: 0.20970083117792984, bias: 0.44424718197828067}
      stance_knee: {phi_k_st: 0.19839445026768934, dphi_k_st: 0.22987031890742596, DS: 0.41760704681567856, bias: 0.27717360417808895}
      swing_knee: {phi_k_st: 0.11728446091213969, phi_k_sw: -0.07885429791097008, phi_a_sw: 0.031308029487542396, dphi_t_st: 0.11084744327530272, dphi_il: -0.1800168440739971, dphi_k_sw: -0.3975836530931203, DS: -0.06870047339785819, bias: -0.31525544549541357}
      stance_ankle: {phi_k_st: 0.0764370335729497, phi_k_sw: 0.3088124829505896, phi_a_st: 0.6436748574547566, phi_a_sw: -0.06271722839224668, dphi_a_st: -0.6000648672820927, DS: -0.28156047115938093, bias: 0.35428218085150215}
      swing_ankle: {phi_il: 0.22206364563773973, phi_k_st: 0.11985292997359091, phi_k_sw: -0.10218754814056794, phi_a_sw: 0.07760495161962436, dphi_t_st: 0.04967599990293832, dphi_a_sw: -0.3207479644523663, DS: 0.18715372426175664, bias: -0.05106870490890312}

- generation: 4443
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.35901371931025206
    learning_rates: {upper_body: 0.9388931037721552, inter_leg: 0.37939689542525523, stance_knee: 0.8584081294207826, swing_knee: 0.33612674766347284, stance_ankle: 0.6623344844713667, swing_ankle: 0.14850397748431496}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.65278500275899, phi_il: -0.5846852532786657, phi_k_st: -0.3772970008682715, phi_k_sw: -0.27391959726032306, phi_a_sw: 0.21427689152607074, dphi_b: 1.799603109060104, dphi_k_sw: 0.8830890724637817, dphi_a_st: 0.24384700248678665, DS: -0.15108080746468602, bias: 0.5575850243422822}
      inter_leg: {phi_t_st: -0.6776764608426948, phi_il: -1.8219001796945895, phi_k_st: -0.21664487749359546, phi_k_sw: -0.31841268964804703, phi_a_sw: 0.3851465588552043, dphi_b: 0.5292012456507341, dphi_t_st: -0.4421090680702446, dphi_il: -1.6479718729221153, bias: 1.0201974682323525}
      stance_knee: {phi_k_st: -2.215838385924762, dphi_k_st: -2.4345237254065966, DS: -0.09984207102479932, bias: 2.1226061963542677}
      swing_knee: {phi_k_st: -0.12044685080091885, phi_k_sw: 0.028274052194551043, phi_a_sw: 0.2312231731858406, dphi_t_st: -0.28070214868957233, dphi_il: -0.27471585830727274, dphi_k_sw: -0.4886285120541404, DS: 0.12008366578121282, bias: 0.10082053360285585}
      stance_ankle: {phi_k_st: 0.3466253921803781, phi_k_sw: -1.325655799810999, phi_a_st: -3.1902473941910654, phi_a_sw: 0.7177752077073837, dphi_a_st: -0.43870429771892533, DS: -0.42535461602418184, bias: -0.22200406139444498}
      swing_ankle: {phi_il: 0.24134613031512794, phi_k_st: 0.119149183782554, phi_k_sw: -0.3081621161158864, phi_a_sw: -0.3584501188811559, dphi_t_st: -0.23999793147018358, dphi_a_sw: -0.22584608309083487, DS: -0.09429682434617809, bias: -0.16213213565240506}
    init:
      upper_body: {phi_b: -0.13935257559729486, phi_il: 0.12568068833081503, phi_k_st: 0.003423901604240772, phi_k_sw: -0.005629514517096165, phi_a_sw: 0.27464460762317877, dphi_b: -0.38298758586657966, dphi_k_sw: 0.25393355225807107, dphi_a_st: 0.18329926822119677, DS: -0.022312877381452906, bias: 0.11329545505624447}
      inter_leg: {phi_t_st: -0.06599738910669731, phi_il: 0.19656982019155778, phi_k_st: -0.29213330700349865, phi_k_sw: 0.004626612196520615, phi_a_sw: -0.0018401010468803716, dphi_b: -0.21117779037504653, dphi_t_st: 0.36282882873016187, dphi_il: 0.20875502596363588, bias: 0.4373719734301192}
      stance_knee: {phi_k_st: 0.1971995839111094, dphi_k_st: 0.22240159869385812, DS: 0.39370670158121135, bias: 0.3084295859124219}
      swing_knee: {phi_k_st: 0.10901882397552047, phi_k_sw: -0.08376180228935368, phi_a_sw: 0.029811748623956753, dphi_t_st: 0.11154409101505483, dphi_il: -0.18541883716659047, dphi_k_sw: -0.4062243203232157, DS: -0.06344802811361622, bias: -0.29850889444866785}
      stance_ankle: {phi_k_st: 0.07699264058135576, phi_k_sw: 0.31830340524154127, phi_a_st: 0.6474972241334356, phi_a_sw: -0.048139800542939856, dphi_a_st: -0.6046199484237678, DS: -0.2925869596403645, bias: 0.32399040586543376}
      swing_ankle: {phi_il: 0.22352340879712573, phi_k_st: 0.11532049987498845, phi_k_sw: -0.10000374742011281, phi_a_sw: 0.07722005928206709, dphi_t_st: 0.05286134957048595, dphi_a_sw: -0.3270549181622051, DS: 0.17640077878762128, bias: -0.043972972169694556}

- generation: 4444
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4562866928826812
    learning_rates: {upper_body: 0.8548731502480345, inter_leg: 0.38691949279187793, stance_knee: 0.8571440508342641, swing_knee: 0.3484436897108638, stance_ankle: 0.6387331780728377, swing_ankle: 0.1228737587732511}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6314071454144405, phi_il: -0.5635800002538649, phi_k_st: -0.37543040076259465, phi_k_sw: -0.2827928540372065, phi_a_sw: 0.20774756780590756, dphi_b: 1.7843703101107984, dphi_k_sw: 0.8523574676462494, dphi_a_st: 0.24384563433393708, DS: -0.17807111586354327, bias: 0.5568400041719429}
      inter_leg: {phi_t_st: -0.6717101727211291, phi_il: -1.8368887123654887, phi_k_st: -0.21653412860395332, phi_k_sw: -0.3189341844579642, phi_a_sw: 0.3936918947852571, dphi_b: 0.5410549927802535, dphi_t_st: -0.44498920560418886, dphi_il: -1.6641580147513795, bias: 1.0178651332724427}
      stance_knee: {phi_k_st: -2.1957217976022236, dphi_k_st: -2.4522465478398363, DS: -0.12265430941452062, bias: 2.0930502175707817}
      swing_knee: {phi_k_st: -0.11387785993116675, phi_k_sw: 0.021377405804854883, phi_a_sw: 0.23048439269261453, dphi_t_st: -0.2775139111429827, dphi_il: -0.28485416371210137, dphi_k_sw: -0.501374466676739, DS: 0.11115680504430352, bias: 0.08154670374941664}
      stance_ankle: {phi_k_st: 0.3087799681292853, phi_k_sw: -1.3293346474430072, phi_a_st: -3.1932248943428103, phi_a_sw: 0.6767850948015625, dphi_a_st: -0.44495212790139754, DS: -0.4113730118435069, bias: -0.20950327922180634}
      swing_ankle: {phi_il: 0.23758819553665936, phi_k_st: 0.12007685190470163, phi_k_sw: -0.3131998868909033, phi_a_sw: -0.3551117507213513, dphi_t_st: -0.23798775544849302, dphi_a_sw: -0.22483016260029337, DS: -0.09380656904842508, bias: -0.1611533990520081}
    init:
      upper_body: {phi_b: -0.05915838293252837, phi_il: 0.15535347610168318, phi_k_st: -0.007413765307245481, phi_k_sw: -0.027335217079717346, phi_a_sw: 0.25817068658657816, dphi_b: -0.28785211458377497, dphi_k_sw: 0.2554975007328587, dphi_a_st: 0.19847178009054578, DS: -0.0405278371202511, bias: 0.12785433520917813}
      inter_leg: {phi_t_st: -0.07339297518938176, phi_il: 0.1969368365444795, phi_k_st: -0.3130496634350787, phi_k_sw: 0.002706068309122127, phi_a_sw: -0.0077787378996545505, dphi_b: -0.19734282147094387, dphi_t_st: 0.353203305807847, dphi_il: 0.1986680087373142, bias: 0.4580075064978338}
      stance_knee: {phi_k_st: 0.19930348679702514, dphi_k_st: 0.2278334526167887, DS: 0.4045780760804825, bias: 0.2746353016411134}
      swing_knee: {phi_k_st: 0.11322787719426056, phi_k_sw: -0.0788888842578304, phi_a_sw: 0.028981299302751857, dphi_t_st: 0.09982523993853717, dphi_il: -0.18525313519388856, dphi_k_sw: -0.3980319699849155, DS: -0.06358978449178494, bias: -0.317362821956346}
      stance_ankle: {phi_k_st: 0.06531618373089049, phi_k_sw: 0.27641899948756266, phi_a_st: 0.6444891508261946, phi_a_sw: -0.07486058445427139, dphi_a_st: -0.6001209308295978, DS: -0.2729420980480903, bias: 0.37851337502836696}
      swing_ankle: {phi_il: 0.2203926807584435, phi_k_st: 0.11647375339480708, phi_k_sw: -0.10248694748988087, phi_a_sw: 0.07709831383794645, dphi_t_st: 0.04832358300411125, dphi_a_sw: -0.3273502928495743, DS: 0.18693443104674387, bias: -0.05247690228622907}

- generation: 4445
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.39322066815344936
    learning_rates: {upper_body: 0.8980218476046445, inter_leg: 0.35318347169117303, stance_knee: 0.8497678283598877, swing_knee: 0.3384761264095237, stance_ankle: 0.6765650963556723, swing_ankle: 0.09988012025579893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6224180827271453, phi_il: -0.5977941101854454, phi_k_st: -0.3699961947016498, phi_k_sw: -0.2760115847019623, phi_a_sw: 0.20336383521410298, dphi_b: 1.8178479483517982, dphi_k_sw: 0.8825937481971906, dphi_a_st: 0.2513659456085092, DS: -0.156361586933001, bias: 0.5786243803792728}
      inter_leg: {phi_t_st: -0.6828529936597801, phi_il: -1.8284542925436646, phi_k_st: -0.21867639913770992, phi_k_sw: -0.3060237948656104, phi_a_sw: 0.39381500564122945, dphi_b: 0.5324285551864163, dphi_t_st: -0.46521992977166693, dphi_il: -1.658747979767366, bias: 1.0256869004685893}
      stance_knee: {phi_k_st: -2.1967164719082555, dphi_k_st: -2.4657453566224175, DS: -0.10873463321427598, bias: 2.106420418116841}
      swing_knee: {phi_k_st: -0.1101691316493315, phi_k_sw: 0.0014080447440228132, phi_a_sw: 0.22385360141797458, dphi_t_st: -0.27853623120378895, dphi_il: -0.26192436508431466, dphi_k_sw: -0.4926095269228772, DS: 0.11966887080685432, bias: 0.08351477179173653}
      stance_ankle: {phi_k_st: 0.34031740909817215, phi_k_sw: -1.310723536232662, phi_a_st: -3.202413486050743, phi_a_sw: 0.6966534212896514, dphi_a_st: -0.42328424308351015, DS: -0.4180802704107356, bias: -0.2136639024372907}
      swing_ankle: {phi_il: 0.24047939358474302, phi_k_st: 0.12029045093737857, phi_k_sw: -0.31202410443858214, phi_a_sw: -0.36266780953929034, dphi_t_st: -0.23824641935132695, dphi_a_sw: -0.2265618912802434, DS: -0.09438505269217619, bias: -0.16326930454264027}
    init:
      upper_body: {phi_b: -0.046194476865121396, phi_il: 0.17561868922715362, phi_k_st: -0.05609214279611157, phi_k_sw: -0.0078001545299119695, phi_a_sw: 0.27027986379400515, dphi_b: -0.38142974962709836, dphi_k_sw: 0.2552330157711755, dphi_a_st: 0.18520841808879182, DS: 0.0273684847643565, bias: 0.1123595797605928}
      inter_leg: {phi_t_st: -0.06955018237079422, phi_il: 0.16108908992516097, phi_k_st: -0.28380022043220154, phi_k_sw: 0.019607985760532638, phi_a_sw: -0.013089028262435007, dphi_b: -0.2119623254334384, dphi_t_st: 0.33633417530973425, dphi_il: 0.20735307135705647, bias: 0.46230848747980846}
      stance_knee: {phi_k_st: 0.1602967763430692, dphi_k_st: 0.2216606754280506, DS: 0.3977120178630195, bias: 0.302233922174865}
      swing_knee: {phi_k_st: 0.10303829243529536, phi_k_sw: -0.05983348355884072, phi_a_sw: 0.03571958610368525, dphi_t_st: 0.11161111687622859, dphi_il: -0.17850431000483963, dphi_k_sw: -0.41071165961302947, DS: -0.06743126202874417, bias: -0.31280857661702083}
      stance_ankle: {phi_k_st: 0.06452847019852904, phi_k_sw: 0.31180349210350383, phi_a_st: 0.639200796122863, phi_a_sw: -0.07726644070619633, dphi_a_st: -0.5954392334271227, DS: -0.282752533445011, bias: 0.31883058469202663}
      swing_ankle: {phi_il: 0.22024514364416298, phi_k_st: 0.11794752070293042, phi_k_sw: -0.10411023824315817, phi_a_sw: 0.07604850103294211, dphi_t_st: 0.05032700094624783, dphi_a_sw: -0.32034498146434726, DS: 0.18528326373183995, bias: -0.04608540940814104}

- generation: 4446
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.5075186862486868
    learning_rates: {upper_body: 0.950263969183638, inter_leg: 0.37176158439474455, stance_knee: 0.8479852751369737, swing_knee: 0.354444045382741, stance_ankle: 0.6666978909565031, swing_ankle: 0.11971169425783894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6470436783805378, phi_il: -0.5616147985372422, phi_k_st: -0.35417921699907967, phi_k_sw: -0.2753542603374831, phi_a_sw: 0.21612367217046585, dphi_b: 1.835490529860112, dphi_k_sw: 0.881279224546671, dphi_a_st: 0.24365641752909287, DS: -0.1666871186776302, bias: 0.5204436567930513}
      inter_leg: {phi_t_st: -0.6813724114464864, phi_il: -1.8299510460478725, phi_k_st: -0.21252053842065713, phi_k_sw: -0.3189800376432183, phi_a_sw: 0.3944512388167285, dphi_b: 0.5425739555068333, dphi_t_st: -0.44311372861662807, dphi_il: -1.6532790055245334, bias: 1.0258931297895373}
      stance_knee: {phi_k_st: -2.2009684691078144, dphi_k_st: -2.462397643275568, DS: -0.11487031298249377, bias: 2.1010559154358295}
      swing_knee: {phi_k_st: -0.10624333485225672, phi_k_sw: 0.015183733525964749, phi_a_sw: 0.2361527835060592, dphi_t_st: -0.2899389365487042, dphi_il: -0.28162439661649596, dphi_k_sw: -0.5018380767076822, DS: 0.12186672199438595, bias: 0.08263139370680424}
      stance_ankle: {phi_k_st: 0.33770097237533786, phi_k_sw: -1.3160177197095089, phi_a_st: -3.201915042338916, phi_a_sw: 0.7003452933589369, dphi_a_st: -0.3850984543474314, DS: -0.41523865503465673, bias: -0.2163204907071491}
      swing_ankle: {phi_il: 0.240852736555982, phi_k_st: 0.12198253627289665, phi_k_sw: -0.31334234664205285, phi_a_sw: -0.36235077641414226, dphi_t_st: -0.23798827714949933, dphi_a_sw: -0.22142690810000476, DS: -0.09125331513035811, bias: -0.16458865349377835}
    init:
      upper_body: {phi_b: -0.03259635002222297, phi_il: 0.1320782211213669, phi_k_st: 0.018870903441636368, phi_k_sw: -0.011715988298264857, phi_a_sw: 0.27322163431226626, dphi_b: -0.3098715850265189, dphi_k_sw: 0.25318407905018087, dphi_a_st: 0.18796352420959284, DS: 0.005240125968860562, bias: 0.1135585885752672}
      inter_leg: {phi_t_st: -0.06509009620469283, phi_il: 0.16566356827770454, phi_k_st: -0.3134632297365712, phi_k_sw: 0.005228373224585116, phi_a_sw: -0.00880926395984957, dphi_b: -0.1933518558862787, dphi_t_st: 0.33270387648184324, dphi_il: 0.20130307976811102, bias: 0.44072707294828745}
      stance_knee: {phi_k_st: 0.11469687505363726, dphi_k_st: 0.2158004276176993, DS: 0.41104096370810006, bias: 0.30222981852083847}
      swing_knee: {phi_k_st: 0.10969043703484586, phi_k_sw: -0.08152771900557422, phi_a_sw: 0.04533623283611653, dphi_t_st: 0.10381793171278066, dphi_il: -0.1861528545404199, dphi_k_sw: -0.42496059883998194, DS: -0.07261889904329794, bias: -0.3155676015534374}
      stance_ankle: {phi_k_st: 0.07431004743390379, phi_k_sw: 0.3326507900061485, phi_a_st: 0.6359439807301862, phi_a_sw: -0.07303229205223294, dphi_a_st: -0.6132374638074194, DS: -0.27654590775760185, bias: 0.3556360694128618}
      swing_ankle: {phi_il: 0.22135995403780825, phi_k_st: 0.11905774991482396, phi_k_sw: -0.10191441546345374, phi_a_sw: 0.07434368279176749, dphi_t_st: 0.051900709825760394, dphi_a_sw: -0.3191366668812139, DS: 0.17991851893496652, bias: -0.04730052237113416}

- generation: 4447
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.6149751120934238
    learning_rates: {upper_body: 0.932361782169282, inter_leg: 0.3667558655214528, stance_knee: 0.8511463214107282, swing_knee: 0.3471583940119562, stance_ankle: 0.6689933505650165, swing_ankle: 0.14198041341532272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.63903960349529, phi_il: -0.5952973867577082, phi_k_st: -0.3683240385584818, phi_k_sw: -0.28067601386978375, phi_a_sw: 0.24437226175146548, dphi_b: 1.8097113083201035, dphi_k_sw: 0.9024205712503547, dphi_a_st: 0.25375672606425803, DS: -0.16915327939340116, bias: 0.5449551638780961}
      inter_leg: {phi_t_st: -0.6728899602152165, phi_il: -1.8176681181450116, phi_k_st: -0.2251334708504511, phi_k_sw: -0.3079784478316028, phi_a_sw: 0.3919979486816399, dphi_b: 0.5485905540386807, dphi_t_st: -0.44564284699796103, dphi_il: -1.6580640948906828, bias: 1.023643750109355}
      stance_knee: {phi_k_st: -2.1944566466648783, dphi_k_st: -2.529315663247711, DS: -0.11415562719700029, bias: 2.109579889924802}
      swing_knee: {phi_k_st: -0.1261977745821994, phi_k_sw: 0.016216497054999557, phi_a_sw: 0.24202600623704612, dphi_t_st: -0.28759920626817587, dphi_il: -0.27378148078748926, dphi_k_sw: -0.5003077941763393, DS: 0.11942296008944302, bias: 0.08569855211310734}
      stance_ankle: {phi_k_st: 0.33185148203085685, phi_k_sw: -1.318266925465224, phi_a_st: -3.207342993226075, phi_a_sw: 0.7199784019489047, dphi_a_st: -0.4419127537665543, DS: -0.4287767940651088, bias: -0.21953155375974628}
      swing_ankle: {phi_il: 0.2408264764440218, phi_k_st: 0.12266681780654157, phi_k_sw: -0.3120584726585847, phi_a_sw: -0.3619082928605064, dphi_t_st: -0.2378500340875169, dphi_a_sw: -0.2228153381497575, DS: -0.09463074339545093, bias: -0.1653914484122988}
    init:
      upper_body: {phi_b: -0.12064273327261485, phi_il: 0.16607342218988913, phi_k_st: -0.06417194781200537, phi_k_sw: -0.03661347217339679, phi_a_sw: 0.2699177594095376, dphi_b: -0.3317764046648144, dphi_k_sw: 0.28180790026402824, dphi_a_st: 0.1742361175179372, DS: 0.005408456591053714, bias: 0.13184348333282642}
      inter_leg: {phi_t_st: -0.07313936812838452, phi_il: 0.19680686106907588, phi_k_st: -0.29983193296222427, phi_k_sw: 0.01924358964005846, phi_a_sw: -0.0136339361515191, dphi_b: -0.20284682503957718, dphi_t_st: 0.35394212732145547, dphi_il: 0.20987184711133297, bias: 0.464710129219091}
      stance_knee: {phi_k_st: 0.11070923663720374, dphi_k_st: 0.1857961230634487, DS: 0.38777891928487035, bias: 0.332786050952139}
      swing_knee: {phi_k_st: 0.10759185139590038, phi_k_sw: -0.06894835230056383, phi_a_sw: 0.03604032655282181, dphi_t_st: 0.10467204933045027, dphi_il: -0.17494497255313665, dphi_k_sw: -0.4266410473725312, DS: -0.06065653864221657, bias: -0.3125439718453548}
      stance_ankle: {phi_k_st: 0.06833561330630118, phi_k_sw: 0.3163615196816835, phi_a_st: 0.6437110514232987, phi_a_sw: -0.04935335366076292, dphi_a_st: -0.5842978153260694, DS: -0.2807437646425424, bias: 0.35407544859216283}
      swing_ankle: {phi_il: 0.2203002243290016, phi_k_st: 0.11848670203783615, phi_k_sw: -0.10784803132911887, phi_a_sw: 0.07577014688215422, dphi_t_st: 0.05114628485912119, dphi_a_sw: -0.31921294261702693, DS: 0.18636463656387584, bias: -0.04772404913121865}

- generation: 4448
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.417455954247872
    learning_rates: {upper_body: 0.948360061350487, inter_leg: 0.40387743478279314, stance_knee: 0.8481728903054019, swing_knee: 0.31591923892451557, stance_ankle: 0.6489286719663904, swing_ankle: 0.09800125845605077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6115682586593592, phi_il: -0.5970744185165723, phi_k_st: -0.3788027836478035, phi_k_sw: -0.2678419087617295, phi_a_sw: 0.19949509973648247, dphi_b: 1.8356684395223377, dphi_k_sw: 0.9019672669080792, dphi_a_st: 0.23408993314522902, DS: -0.1894150511572224, bias: 0.569930382556207}
      inter_leg: {phi_t_st: -0.6663383222955755, phi_il: -1.8290975437115755, phi_k_st: -0.23375996683282843, phi_k_sw: -0.3090117657095938, phi_a_sw: 0.39384137027441285, dphi_b: 0.524748399545212, dphi_t_st: -0.44166982115681863, dphi_il: -1.6580342505031573, bias: 1.021178958312532}
      stance_knee: {phi_k_st: -2.2143601575086564, dphi_k_st: -2.462208007732744, DS: -0.12280487375598269, bias: 2.0908667278125033}
      swing_knee: {phi_k_st: -0.12218523184129763, phi_k_sw: 0.02130593657105333, phi_a_sw: 0.2343584377330565, dphi_t_st: -0.2957710286729732, dphi_il: -0.2903290674748424, dphi_k_sw: -0.49734271913462413, DS: 0.11727653797115092, bias: 0.09650371872569134}
      stance_ankle: {phi_k_st: 0.31370352180927785, phi_k_sw: -1.3135777057810936, phi_a_st: -3.184327878234044, phi_a_sw: 0.6752945316708502, dphi_a_st: -0.3834432261265948, DS: -0.42126791690860765, bias: -0.20723947324774944}
      swing_ankle: {phi_il: 0.24060416605976553, phi_k_st: 0.12203099389984806, phi_k_sw: -0.307382229221093, phi_a_sw: -0.36180015041335345, dphi_t_st: -0.2388120766796454, dphi_a_sw: -0.22112731350160827, DS: -0.09203578906243322, bias: -0.16100506340985382}
    init:
      upper_body: {phi_b: -0.05147503573203972, phi_il: 0.1795916035253355, phi_k_st: -0.0018340022422150973, phi_k_sw: 0.0033314976793720683, phi_a_sw: 0.2683120202639555, dphi_b: -0.3190335612254276, dphi_k_sw: 0.2428917809341526, dphi_a_st: 0.21721589772889519, DS: -0.0026542928003122253, bias: 0.11813590763941825}
      inter_leg: {phi_t_st: -0.04883298728344199, phi_il: 0.1929112905793291, phi_k_st: -0.2874810790552936, phi_k_sw: 0.005946172230917209, phi_a_sw: -0.013061176325669674, dphi_b: -0.21186688560389258, dphi_t_st: 0.35701630290598796, dphi_il: 0.2112986071625824, bias: 0.43591893911086754}
      stance_knee: {phi_k_st: 0.11660978199757266, dphi_k_st: 0.23993823605202355, DS: 0.4102737394003433, bias: 0.28481547346618985}
      swing_knee: {phi_k_st: 0.10811725664946875, phi_k_sw: -0.08032126760926478, phi_a_sw: 0.04734564599186034, dphi_t_st: 0.10711998212510558, dphi_il: -0.1818470917566359, dphi_k_sw: -0.4263536313763288, DS: -0.06575316733491564, bias: -0.299105182946476}
      stance_ankle: {phi_k_st: 0.04033756094670568, phi_k_sw: 0.31292904274189104, phi_a_st: 0.6455988152421042, phi_a_sw: -0.07772598405658752, dphi_a_st: -0.6184641879705418, DS: -0.2670764195240828, bias: 0.36436324305944123}
      swing_ankle: {phi_il: 0.22223172484229256, phi_k_st: 0.11893171827863984, phi_k_sw: -0.1003273800814201, phi_a_sw: 0.07359644135540862, dphi_t_st: 0.05104530347447234, dphi_a_sw: -0.31678061971485305, DS: 0.18480750822527084, bias: -0.04827960584297061}

- generation: 4449
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.40996700507564365
    learning_rates: {upper_body: 0.9476700928352664, inter_leg: 0.3956566599227581, stance_knee: 0.8495481978569018, swing_knee: 0.3159700023575066, stance_ankle: 0.6468575116802953, swing_ankle: 0.09043348730321557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6538936622171678, phi_il: -0.5876876085558089, phi_k_st: -0.3820588050020347, phi_k_sw: -0.26909885331395145, phi_a_sw: 0.202151272235366, dphi_b: 1.8040068107097758, dphi_k_sw: 0.9046302956438526, dphi_a_st: 0.24081033622733183, DS: -0.19301441518202603, bias: 0.5678187710997135}
      inter_leg: {phi_t_st: -0.6679600616724078, phi_il: -1.8283260954691332, phi_k_st: -0.23512873081959046, phi_k_sw: -0.3081859093427261, phi_a_sw: 0.3925990432105634, dphi_b: 0.5224302476929804, dphi_t_st: -0.44372052381378047, dphi_il: -1.657519963849465, bias: 1.02289963588227}
      stance_knee: {phi_k_st: -2.213406449024469, dphi_k_st: -2.46300645406655, DS: -0.12294432050797702, bias: 2.0995982408975924}
      swing_knee: {phi_k_st: -0.12214036062176199, phi_k_sw: 0.022789054441715143, phi_a_sw: 0.23685648124725484, dphi_t_st: -0.2803012468967158, dphi_il: -0.27497637528755775, dphi_k_sw: -0.4995642428393034, DS: 0.12014869696576791, bias: 0.09553072521318567}
      stance_ankle: {phi_k_st: 0.3172299911141604, phi_k_sw: -1.300309448625826, phi_a_st: -3.1893982240404597, phi_a_sw: 0.6739143320532774, dphi_a_st: -0.3783239983949071, DS: -0.42114810011955034, bias: -0.2104714397809086}
      swing_ankle: {phi_il: 0.23992502594844878, phi_k_st: 0.12207390698624412, phi_k_sw: -0.30817444551653383, phi_a_sw: -0.3572212513631352, dphi_t_st: -0.2382947102044985, dphi_a_sw: -0.22566531932285064, DS: -0.09373738850272817, bias: -0.16342271882528323}
    init:
      upper_body: {phi_b: -0.056522518731130456, phi_il: 0.18545460260819924, phi_k_st: -0.002362586026052266, phi_k_sw: -0.0007002730906974447, phi_a_sw: 0.2512362784858304, dphi_b: -0.3054251528624802, dphi_k_sw: 0.2368001854027406, dphi_a_st: 0.18608444117128872, DS: -0.004738129984072859, bias: 0.12552234472403206}
      inter_leg: {phi_t_st: -0.051883195011719854, phi_il: 0.19159554598370335, phi_k_st: -0.2879604803319706, phi_k_sw: 0.006309643457959957, phi_a_sw: -0.012611869086700327, dphi_b: -0.2122158196652787, dphi_t_st: 0.3556480341306105, dphi_il: 0.21151434045619646, bias: 0.43479458176675173}
      stance_knee: {phi_k_st: 0.19635380230535923, dphi_k_st: 0.21831111887488716, DS: 0.4146775349908863, bias: 0.28372719360328047}
      swing_knee: {phi_k_st: 0.10630931162181309, phi_k_sw: -0.0801484595348289, phi_a_sw: 0.03192217090039988, dphi_t_st: 0.12116031390413698, dphi_il: -0.15965273462689566, dphi_k_sw: -0.4253309216791973, DS: -0.06812495737776711, bias: -0.2994449580867234}
      stance_ankle: {phi_k_st: 0.03663411543446479, phi_k_sw: 0.33275196354017644, phi_a_st: 0.6403181323004956, phi_a_sw: -0.07861357598918245, dphi_a_st: -0.6094300213761935, DS: -0.266028230420087, bias: 0.3624583469120995}
      swing_ankle: {phi_il: 0.22058456211831495, phi_k_st: 0.11800183326129894, phi_k_sw: -0.10008091342764738, phi_a_sw: 0.0793410630213697, dphi_t_st: 0.04672766440704601, dphi_a_sw: -0.32111772050326326, DS: 0.17700853806643188, bias: -0.050319423881709444}

- generation: 4450
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4004385847660812
    learning_rates: {upper_body: 0.9479108682971276, inter_leg: 0.35883062467720805, stance_knee: 0.8569508649313781, swing_knee: 0.3137786693541133, stance_ankle: 0.6611641637166414, swing_ankle: 0.1027863455930676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6356651515217635, phi_il: -0.6161125069551031, phi_k_st: -0.3737685627882721, phi_k_sw: -0.2820092930321957, phi_a_sw: 0.19913773608427593, dphi_b: 1.7817797683100451, dphi_k_sw: 0.892990194397077, dphi_a_st: 0.2224616438373116, DS: -0.18263167444578687, bias: 0.5483921220383486}
      inter_leg: {phi_t_st: -0.6654475500513035, phi_il: -1.8298780770326963, phi_k_st: -0.23693121175657575, phi_k_sw: -0.31012441887502157, phi_a_sw: 0.4012361753409537, dphi_b: 0.5427439743668522, dphi_t_st: -0.44814830456408566, dphi_il: -1.6582628907888475, bias: 1.024000693982986}
      stance_knee: {phi_k_st: -2.220612472371438, dphi_k_st: -2.4689939612784797, DS: -0.12113835407314931, bias: 2.11648932362086}
      swing_knee: {phi_k_st: -0.12425751713361334, phi_k_sw: 0.02237043424037676, phi_a_sw: 0.23788356340176006, dphi_t_st: -0.28561433593982827, dphi_il: -0.2922789128850994, dphi_k_sw: -0.4955918261593366, DS: 0.12015661770206541, bias: 0.09986010442062637}
      stance_ankle: {phi_k_st: 0.34672764153246477, phi_k_sw: -1.3127328004596106, phi_a_st: -3.187225516440088, phi_a_sw: 0.677785193696762, dphi_a_st: -0.43473232335043166, DS: -0.4198277051474728, bias: -0.20188114947494554}
      swing_ankle: {phi_il: 0.2404698431525919, phi_k_st: 0.12067267947477558, phi_k_sw: -0.308204729646621, phi_a_sw: -0.3628507927767256, dphi_t_st: -0.23827180538022139, dphi_a_sw: -0.2213277660726698, DS: -0.08999126982028273, bias: -0.1649342482133489}
    init:
      upper_body: {phi_b: -0.1171774221632671, phi_il: 0.15166482381873367, phi_k_st: -0.011306077076520225, phi_k_sw: -0.001464704203073112, phi_a_sw: 0.2507369840254874, dphi_b: -0.33143786660119284, dphi_k_sw: 0.23116920773821578, dphi_a_st: 0.15503390171019427, DS: -0.04331096690251819, bias: 0.13711692611415244}
      inter_leg: {phi_t_st: -0.05267703876398761, phi_il: 0.19322028545117342, phi_k_st: -0.28657541468721015, phi_k_sw: 0.006848403163015554, phi_a_sw: -0.014072810949048739, dphi_b: -0.1900184613161488, dphi_t_st: 0.3377235153263882, dphi_il: 0.21094151831653113, bias: 0.45270745419435054}
      stance_knee: {phi_k_st: 0.19883043463191427, dphi_k_st: 0.23357837787863509, DS: 0.4091680365255956, bias: 0.2954834845599458}
      swing_knee: {phi_k_st: 0.11618512898719062, phi_k_sw: -0.08105515296621497, phi_a_sw: 0.02145870132421976, dphi_t_st: 0.11972786450909216, dphi_il: -0.18013934962485226, dphi_k_sw: -0.4170904123164516, DS: -0.06518086589048676, bias: -0.29920367725078145}
      stance_ankle: {phi_k_st: 0.07642008649704261, phi_k_sw: 0.3133210470742944, phi_a_st: 0.6322043013729528, phi_a_sw: -0.07538688079906426, dphi_a_st: -0.5975164390935976, DS: -0.26285796343805096, bias: 0.365439513900659}
      swing_ankle: {phi_il: 0.21902234363245454, phi_k_st: 0.11592597109027088, phi_k_sw: -0.09988078583634546, phi_a_sw: 0.07550711285854486, dphi_t_st: 0.047688532662002174, dphi_a_sw: -0.31671840637858356, DS: 0.17869493235850273, bias: -0.04803497581574525}

- generation: 4451
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3302840546125915
    learning_rates: {upper_body: 0.9526267349474088, inter_leg: 0.3651689329923623, stance_knee: 0.8592086182215473, swing_knee: 0.32801210882458076, stance_ankle: 0.6488883414293596, swing_ankle: 0.13026616896772097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6466145547646394, phi_il: -0.5704268575723125, phi_k_st: -0.37820066402850727, phi_k_sw: -0.3324820570066882, phi_a_sw: 0.221177878948626, dphi_b: 1.8326299953820293, dphi_k_sw: 0.8613073976258967, dphi_a_st: 0.24540738382566357, DS: -0.1680696067231422, bias: 0.5731132064865221}
      inter_leg: {phi_t_st: -0.6779640456034378, phi_il: -1.8207222579435909, phi_k_st: -0.21658524156843942, phi_k_sw: -0.31832929891977524, phi_a_sw: 0.3901318343099792, dphi_b: 0.5229161312155245, dphi_t_st: -0.4464995084831507, dphi_il: -1.665824621127349, bias: 1.0269021594952026}
      stance_knee: {phi_k_st: -2.2126614057640803, dphi_k_st: -2.528856916487851, DS: -0.12563423472043062, bias: 2.083736705021144}
      swing_knee: {phi_k_st: -0.12566183109603568, phi_k_sw: 0.013515388677149867, phi_a_sw: 0.23888453677127763, dphi_t_st: -0.2885539892674029, dphi_il: -0.28038858324996146, dphi_k_sw: -0.5056314449373874, DS: 0.11901168350454004, bias: 0.08621603771671933}
      stance_ankle: {phi_k_st: 0.343595607603417, phi_k_sw: -1.31075238075103, phi_a_st: -3.2085346318562356, phi_a_sw: 0.6762777876918749, dphi_a_st: -0.44007122549108835, DS: -0.45142166860473465, bias: -0.20550768501715572}
      swing_ankle: {phi_il: 0.23952717059489878, phi_k_st: 0.12334842052334204, phi_k_sw: -0.314583330911003, phi_a_sw: -0.36222399095641655, dphi_t_st: -0.2394033454791212, dphi_a_sw: -0.22493158886659287, DS: -0.09578802903201396, bias: -0.16734293378164927}
    init:
      upper_body: {phi_b: -0.06726952886558513, phi_il: 0.18508578275629692, phi_k_st: -0.054530595983315965, phi_k_sw: 0.0011085051245482967, phi_a_sw: 0.24902037526510065, dphi_b: -0.32924392857437396, dphi_k_sw: 0.25064742223757397, dphi_a_st: 0.20564338736101467, DS: 0.00599241593362833, bias: 0.09304404911162203}
      inter_leg: {phi_t_st: -0.061263435373836814, phi_il: 0.19848026878317504, phi_k_st: -0.31775650417079604, phi_k_sw: 0.0030525597427656583, phi_a_sw: -0.004211702758447344, dphi_b: -0.2083843206765534, dphi_t_st: 0.33577227856771985, dphi_il: 0.20143851037128718, bias: 0.46307507135366305}
      stance_knee: {phi_k_st: 0.11520613198941622, dphi_k_st: 0.18943034485185165, DS: 0.3833785934507191, bias: 0.28738400926334}
      swing_knee: {phi_k_st: 0.11842341243657206, phi_k_sw: -0.07269063025074707, phi_a_sw: 0.02107509116924329, dphi_t_st: 0.10919481126170429, dphi_il: -0.176280667999081, dphi_k_sw: -0.42376741968233456, DS: -0.06016335376892353, bias: -0.3324786246347708}
      stance_ankle: {phi_k_st: 0.07282073570303416, phi_k_sw: 0.3268201763267526, phi_a_st: 0.6454218221689612, phi_a_sw: -0.07203378827836412, dphi_a_st: -0.6029392510373504, DS: -0.27163325530228105, bias: 0.35193793113259103}
      swing_ankle: {phi_il: 0.21665609976409797, phi_k_st: 0.11891471925525296, phi_k_sw: -0.101319876957203, phi_a_sw: 0.07349081917019838, dphi_t_st: 0.04756947092517817, dphi_a_sw: -0.3206553706960968, DS: 0.18747558337745812, bias: -0.048611498781173025}

- generation: 4452
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4254042763658315
    learning_rates: {upper_body: 0.8684232963635882, inter_leg: 0.3619096586572606, stance_knee: 0.8355461561536001, swing_knee: 0.32757014452149097, stance_ankle: 0.662134106285357, swing_ankle: 0.0954784520698029}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.617754730026641, phi_il: -0.5885855507602104, phi_k_st: -0.37813641272420356, phi_k_sw: -0.2860908051877434, phi_a_sw: 0.23047278256783424, dphi_b: 1.8004498863285845, dphi_k_sw: 0.8613835586877554, dphi_a_st: 0.21893533628576323, DS: -0.18400012320752812, bias: 0.5485024164917821}
      inter_leg: {phi_t_st: -0.6814319520750332, phi_il: -1.831103293745628, phi_k_st: -0.20616498543228223, phi_k_sw: -0.32445734817123656, phi_a_sw: 0.3913276603305931, dphi_b: 0.5230053913285305, dphi_t_st: -0.44548871666653717, dphi_il: -1.6658529974944198, bias: 1.0229997898324246}
      stance_knee: {phi_k_st: -2.205854897389295, dphi_k_st: -2.4581060770502474, DS: -0.12157289529350863, bias: 2.1201951847287743}
      swing_knee: {phi_k_st: -0.13099504177394453, phi_k_sw: 0.028787677238504734, phi_a_sw: 0.22695249334857603, dphi_t_st: -0.2938548564101361, dphi_il: -0.28041996551566223, dphi_k_sw: -0.505844405053832, DS: 0.12130534117180368, bias: 0.07895849241707595}
      stance_ankle: {phi_k_st: 0.30717533266159536, phi_k_sw: -1.3076043161612416, phi_a_st: -3.187296419534302, phi_a_sw: 0.6928171390176058, dphi_a_st: -0.37337623197996384, DS: -0.4156169154272191, bias: -0.2078323309932343}
      swing_ankle: {phi_il: 0.23846240789114753, phi_k_st: 0.12180063564854976, phi_k_sw: -0.3062664769218769, phi_a_sw: -0.3638353215139236, dphi_t_st: -0.23927020751618108, dphi_a_sw: -0.22536357379803842, DS: -0.09502526843304326, bias: -0.16096794254189675}
    init:
      upper_body: {phi_b: -0.1447502729598222, phi_il: 0.14836678629296085, phi_k_st: -0.04360287448949937, phi_k_sw: -0.019057254493777848, phi_a_sw: 0.26358044638096884, dphi_b: -0.3620356751111806, dphi_k_sw: 0.27466890086465834, dphi_a_st: 0.1782419596836198, DS: 0.014877939923026346, bias: 0.13155143881637196}
      inter_leg: {phi_t_st: -0.06774208108095124, phi_il: 0.18782037875091037, phi_k_st: -0.3195151953131867, phi_k_sw: 0.011602430974596196, phi_a_sw: -0.011584273797537218, dphi_b: -0.21308046359865304, dphi_t_st: 0.35090195756756715, dphi_il: 0.2028863601627536, bias: 0.4346449013873928}
      stance_knee: {phi_k_st: 0.17169782367904907, dphi_k_st: 0.22022989692184583, DS: 0.4071380693886594, bias: 0.32083651044631545}
      swing_knee: {phi_k_st: 0.11655896811231034, phi_k_sw: -0.080476248695626, phi_a_sw: 0.02892655085635527, dphi_t_st: 0.1051699752379044, dphi_il: -0.18756068539224038, dphi_k_sw: -0.4224550091627392, DS: -0.0704997223622981, bias: -0.3154618819160175}
      stance_ankle: {phi_k_st: 0.03653716278860542, phi_k_sw: 0.3411741546542463, phi_a_st: 0.6398280868287968, phi_a_sw: -0.05707417699108684, dphi_a_st: -0.6077724494618681, DS: -0.30141510569148755, bias: 0.37287836526744644}
      swing_ankle: {phi_il: 0.21997517330968072, phi_k_st: 0.12087941345471917, phi_k_sw: -0.10168821911043582, phi_a_sw: 0.07851501270741859, dphi_t_st: 0.05036193729890564, dphi_a_sw: -0.32078585672399695, DS: 0.17638782068389414, bias: -0.0504990561527584}

- generation: 4453
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4353605745061062
    learning_rates: {upper_body: 0.8702275193525018, inter_leg: 0.3634277766328336, stance_knee: 0.8533556347354422, swing_knee: 0.3562317395154553, stance_ankle: 0.6568694160480358, swing_ankle: 0.09039238174678622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6535628138665677, phi_il: -0.5904500114206985, phi_k_st: -0.3876104269309141, phi_k_sw: -0.28083391421663156, phi_a_sw: 0.2136730099942287, dphi_b: 1.7803015757368998, dphi_k_sw: 0.8608397671627182, dphi_a_st: 0.22024642542492542, DS: -0.18587868746037015, bias: 0.5422271484162009}
      inter_leg: {phi_t_st: -0.6833521683041082, phi_il: -1.8321888812120783, phi_k_st: -0.22641752609939536, phi_k_sw: -0.31503928161023886, phi_a_sw: 0.39258690797302914, dphi_b: 0.5251552617784431, dphi_t_st: -0.44505930588139936, dphi_il: -1.6527381136857608, bias: 1.018857804192788}
      stance_knee: {phi_k_st: -2.2114124717741706, dphi_k_st: -2.4519689429885623, DS: -0.11996741326890682, bias: 2.113580539112492}
      swing_knee: {phi_k_st: -0.12227132412216078, phi_k_sw: 0.026788647933560547, phi_a_sw: 0.23195339050646396, dphi_t_st: -0.2823617948097725, dphi_il: -0.2801801371503061, dphi_k_sw: -0.4991316126884737, DS: 0.12334405224878271, bias: 0.09996643115717327}
      stance_ankle: {phi_k_st: 0.31241738013635356, phi_k_sw: -1.3008414031715818, phi_a_st: -3.180707659494994, phi_a_sw: 0.6953164648311178, dphi_a_st: -0.43904399481341083, DS: -0.40715915277101344, bias: -0.19754583707730738}
      swing_ankle: {phi_il: 0.23776667322051767, phi_k_st: 0.12430485827993784, phi_k_sw: -0.3069785508624507, phi_a_sw: -0.35782286226787713, dphi_t_st: -0.23655906153287504, dphi_a_sw: -0.22611615152106093, DS: -0.09417700286765895, bias: -0.1664197836220461}
    init:
      upper_body: {phi_b: -0.030769592708381324, phi_il: 0.14200453164117988, phi_k_st: -0.0016920402178293176, phi_k_sw: -0.04102354220408145, phi_a_sw: 0.2580701092475267, dphi_b: -0.3604513484290761, dphi_k_sw: 0.2869899408989987, dphi_a_st: 0.18676517570165987, DS: 0.02411411112153697, bias: 0.14437236900203887}
      inter_leg: {phi_t_st: -0.06759731153490717, phi_il: 0.19902732521655814, phi_k_st: -0.29163469224390515, phi_k_sw: 0.006819225977175597, phi_a_sw: -0.013212873936619768, dphi_b: -0.21550723169449967, dphi_t_st: 0.3538789259353027, dphi_il: 0.207445382749031, bias: 0.455607450488794}
      stance_knee: {phi_k_st: 0.18816289744458234, dphi_k_st: 0.24861441951670038, DS: 0.40489988979325087, bias: 0.28299740350576585}
      swing_knee: {phi_k_st: 0.11100207942338333, phi_k_sw: -0.07881910801177229, phi_a_sw: 0.030276830682204745, dphi_t_st: 0.1253004065393601, dphi_il: -0.18916294751049792, dphi_k_sw: -0.414075457916947, DS: -0.06627514524480052, bias: -0.29868449813690484}
      stance_ankle: {phi_k_st: 0.07559219717277783, phi_k_sw: 0.3332026532380526, phi_a_st: 0.6331588398648996, phi_a_sw: -0.05057202254759132, dphi_a_st: -0.5975876438367697, DS: -0.24754539107767165, bias: 0.3496462891703873}
      swing_ankle: {phi_il: 0.21883862842846155, phi_k_st: 0.11913974052582482, phi_k_sw: -0.10289619969157793, phi_a_sw: 0.07885529743544786, dphi_t_st: 0.045494810794242176, dphi_a_sw: -0.32898991989290716, DS: 0.18689679193988715, bias: -0.05153739163927793}

- generation: 4454
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.45642076572296764
    learning_rates: {upper_body: 0.8895318137732061, inter_leg: 0.3710418603922269, stance_knee: 0.8595352520527799, swing_knee: 0.33716920507194426, stance_ankle: 0.6489076287357545, swing_ankle: 0.0976507950415745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.612380554955484, phi_il: -0.5933779936303858, phi_k_st: -0.3859031927670028, phi_k_sw: -0.26949424390811255, phi_a_sw: 0.2129647011554198, dphi_b: 1.8015528618431267, dphi_k_sw: 0.9187681966014212, dphi_a_st: 0.24513387652533353, DS: -0.1833145298497522, bias: 0.5585502333853201}
      inter_leg: {phi_t_st: -0.6752211205052733, phi_il: -1.8306044958784822, phi_k_st: -0.21490965588063726, phi_k_sw: -0.3111901066374458, phi_a_sw: 0.3911206694715797, dphi_b: 0.5223073213713625, dphi_t_st: -0.4471538931564421, dphi_il: -1.6620681617560997, bias: 1.0327852429477438}
      stance_knee: {phi_k_st: -2.215373975642418, dphi_k_st: -2.516565709284136, DS: -0.11666090767567923, bias: 2.127896200436804}
      swing_knee: {phi_k_st: -0.12101402038281593, phi_k_sw: 0.020412924687828647, phi_a_sw: 0.22640732474764658, dphi_t_st: -0.2802934505835413, dphi_il: -0.27335704475799394, dphi_k_sw: -0.5010414885126435, DS: 0.11235110941182819, bias: 0.08355102430941062}
      stance_ankle: {phi_k_st: 0.31075393057523, phi_k_sw: -1.2974772825564085, phi_a_st: -3.1904595594714076, phi_a_sw: 0.737187897607373, dphi_a_st: -0.3883210414713251, DS: -0.40849111247506203, bias: -0.21088856062976102}
      swing_ankle: {phi_il: 0.23932478099918778, phi_k_st: 0.11531544576640845, phi_k_sw: -0.3109834777780411, phi_a_sw: -0.3602108240045135, dphi_t_st: -0.23743861007766073, dphi_a_sw: -0.22454268665267776, DS: -0.09380932856292334, bias: -0.15896089226847607}
    init:
      upper_body: {phi_b: -0.128403022977355, phi_il: 0.13680734583831014, phi_k_st: -0.007204212333850952, phi_k_sw: -0.017812944367651132, phi_a_sw: 0.24579498955364787, dphi_b: -0.3441648660177944, dphi_k_sw: 0.2687923902450974, dphi_a_st: 0.18563665724860925, DS: 0.017227209457621677, bias: 0.12716228001971155}
      inter_leg: {phi_t_st: -0.06818594901252034, phi_il: 0.16605883004572514, phi_k_st: -0.3093482773915755, phi_k_sw: -0.0009677276878557307, phi_a_sw: -0.0108184992740333, dphi_b: -0.21117921866071718, dphi_t_st: 0.3511370867519976, dphi_il: 0.20578681238849877, bias: 0.45397111307951604}
      stance_knee: {phi_k_st: 0.19968023538309618, dphi_k_st: 0.16966142595578862, DS: 0.410409433841532, bias: 0.3318696886737589}
      swing_knee: {phi_k_st: 0.10639783797766475, phi_k_sw: -0.07862903154877553, phi_a_sw: 0.027638273916787227, dphi_t_st: 0.12069280670635402, dphi_il: -0.19147144396688406, dphi_k_sw: -0.4251254801895176, DS: -0.059573525197446964, bias: -0.316905184748399}
      stance_ankle: {phi_k_st: 0.04683318596719495, phi_k_sw: 0.3289881446794508, phi_a_st: 0.6401479090800708, phi_a_sw: -0.04745185856237407, dphi_a_st: -0.5876646246839131, DS: -0.2906635888826312, bias: 0.35948337433751615}
      swing_ankle: {phi_il: 0.22131741946764202, phi_k_st: 0.11490753529661635, phi_k_sw: -0.10081267779006779, phi_a_sw: 0.07486832132479236, dphi_t_st: 0.05179110135748116, dphi_a_sw: -0.3210890188789366, DS: 0.17983308704439324, bias: -0.04805731573541045}

- generation: 4455
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4200153148569707
    learning_rates: {upper_body: 0.9478469134530702, inter_leg: 0.3549536911637628, stance_knee: 0.8695069520470524, swing_knee: 0.32656701640403357, stance_ankle: 0.6509077434383005, swing_ankle: 0.11383110433291029}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.643761721452564, phi_il: -0.5676994660906476, phi_k_st: -0.37938290666725505, phi_k_sw: -0.29271106928180235, phi_a_sw: 0.218496633423251, dphi_b: 1.8322193098065944, dphi_k_sw: 0.9066659527157754, dphi_a_st: 0.22357408442827068, DS: -0.15702159941343286, bias: 0.5672378854641184}
      inter_leg: {phi_t_st: -0.6680672901700075, phi_il: -1.8256633755787368, phi_k_st: -0.21677372936646913, phi_k_sw: -0.30956895275336155, phi_a_sw: 0.3853166224784153, dphi_b: 0.5381291621800912, dphi_t_st: -0.44630643732087183, dphi_il: -1.655906797384962, bias: 1.018776389701165}
      stance_knee: {phi_k_st: -2.1911754537415424, dphi_k_st: -2.5380697116052744, DS: -0.11176962651107693, bias: 2.088139897151555}
      swing_knee: {phi_k_st: -0.12857632301379543, phi_k_sw: 0.027569114665038284, phi_a_sw: 0.23758080794571462, dphi_t_st: -0.28762574306602784, dphi_il: -0.2823851730758626, dphi_k_sw: -0.5025731041687086, DS: 0.12379812645288274, bias: 0.08146981022165745}
      stance_ankle: {phi_k_st: 0.31096820008443643, phi_k_sw: -1.3175307050442226, phi_a_st: -3.2269975124299246, phi_a_sw: 0.6922440041849137, dphi_a_st: -0.4396223412949967, DS: -0.4044289181794879, bias: -0.21701027113526627}
      swing_ankle: {phi_il: 0.23815609778362942, phi_k_st: 0.12436623721400093, phi_k_sw: -0.30684050615134634, phi_a_sw: -0.355398731956063, dphi_t_st: -0.23641917642912746, dphi_a_sw: -0.22613604763014325, DS: -0.09274916203228907, bias: -0.1656614492065134}
    init:
      upper_body: {phi_b: -0.031758264421449425, phi_il: 0.11419275711577466, phi_k_st: -0.01229509728866109, phi_k_sw: -0.027090533459937963, phi_a_sw: 0.25336191052874407, dphi_b: -0.3228797496689834, dphi_k_sw: 0.2605424274074617, dphi_a_st: 0.19113681663206233, DS: -0.03189329866052722, bias: 0.13817201774606494}
      inter_leg: {phi_t_st: -0.054072587280196996, phi_il: 0.19021215062841892, phi_k_st: -0.3184530385733269, phi_k_sw: 0.006309874632143381, phi_a_sw: -0.0017077072371197105, dphi_b: -0.20859334906274735, dphi_t_st: 0.3560652525379051, dphi_il: 0.21168524269522998, bias: 0.46362173313912597}
      stance_knee: {phi_k_st: 0.20569270433292872, dphi_k_st: 0.17193600629721925, DS: 0.4099807290129514, bias: 0.29251276985053637}
      swing_knee: {phi_k_st: 0.12280487839025744, phi_k_sw: -0.08230269800375482, phi_a_sw: 0.01896185537404287, dphi_t_st: 0.10574579303125864, dphi_il: -0.17955506283255201, dphi_k_sw: -0.4139998020095905, DS: -0.05964584641528654, bias: -0.3239483109573094}
      stance_ankle: {phi_k_st: 0.03912724734944967, phi_k_sw: 0.31641545294828827, phi_a_st: 0.6571373048946545, phi_a_sw: -0.045803920889130344, dphi_a_st: -0.604152385375694, DS: -0.27387117063885, bias: 0.3558784113054063}
      swing_ankle: {phi_il: 0.22077325494310754, phi_k_st: 0.11852832339918526, phi_k_sw: -0.1003181443250945, phi_a_sw: 0.07786803775790707, dphi_t_st: 0.044469637293304436, dphi_a_sw: -0.32176290400970564, DS: 0.17739151379951948, bias: -0.05096946691364738}

- generation: 4456
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3483473248571592
    learning_rates: {upper_body: 0.9328330882277346, inter_leg: 0.3557914310708836, stance_knee: 0.8645678021726192, swing_knee: 0.3634230133788407, stance_ankle: 0.6307474061890359, swing_ankle: 0.1134574891295557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6327600200080272, phi_il: -0.5814790733059548, phi_k_st: -0.36487241445991925, phi_k_sw: -0.27813607326955353, phi_a_sw: 0.21857720920897625, dphi_b: 1.779581800333157, dphi_k_sw: 0.8579342297604389, dphi_a_st: 0.22898785219394444, DS: -0.17110811616151728, bias: 0.562673921081123}
      inter_leg: {phi_t_st: -0.6741818689121273, phi_il: -1.8303788634895122, phi_k_st: -0.223641559173084, phi_k_sw: -0.3111387327634794, phi_a_sw: 0.39261807703234536, dphi_b: 0.5385536992216554, dphi_t_st: -0.44482872740340806, dphi_il: -1.6549850533492694, bias: 1.0158056400230995}
      stance_knee: {phi_k_st: -2.210657990746852, dphi_k_st: -2.542461087413407, DS: -0.11466679656383627, bias: 2.108411703003881}
      swing_knee: {phi_k_st: -0.12738067138820164, phi_k_sw: 0.025695636267177194, phi_a_sw: 0.24236100902618615, dphi_t_st: -0.28595943383836475, dphi_il: -0.28372834114669443, dphi_k_sw: -0.5019104128500376, DS: 0.12301018172501849, bias: 0.09770537506296703}
      stance_ankle: {phi_k_st: 0.3064216752842542, phi_k_sw: -1.3027502655612275, phi_a_st: -3.191009710990206, phi_a_sw: 0.6796712381541617, dphi_a_st: -0.3969168281026932, DS: -0.41149115542371023, bias: -0.21127732186586415}
      swing_ankle: {phi_il: 0.24012889319376376, phi_k_st: 0.12283397294236059, phi_k_sw: -0.3068318321197003, phi_a_sw: -0.35731924905133355, dphi_t_st: -0.2365440503080914, dphi_a_sw: -0.22239568418635983, DS: -0.0934617881848879, bias: -0.16498053132664975}
    init:
      upper_body: {phi_b: -0.02681099235109699, phi_il: 0.1393125690492654, phi_k_st: -0.07577208846319486, phi_k_sw: -0.037781888059144994, phi_a_sw: 0.26482626388258396, dphi_b: -0.3592967361662991, dphi_k_sw: 0.24496084557007772, dphi_a_st: 0.2016387451949295, DS: -0.03275882029772412, bias: 0.1334696462554258}
      inter_leg: {phi_t_st: -0.07807919753952075, phi_il: 0.17345507866813856, phi_k_st: -0.2904430857356334, phi_k_sw: -0.004278100357452357, phi_a_sw: -0.010650964082853239, dphi_b: -0.1900780372505207, dphi_t_st: 0.3327161992870018, dphi_il: 0.20868452197079712, bias: 0.4552037850662523}
      stance_knee: {phi_k_st: 0.18146387727766347, dphi_k_st: 0.1884306352169697, DS: 0.4006348083906088, bias: 0.2968320559969593}
      swing_knee: {phi_k_st: 0.11338053890121594, phi_k_sw: -0.07583187729820864, phi_a_sw: 0.030237503543634275, dphi_t_st: 0.11379477120047411, dphi_il: -0.178080769500597, dphi_k_sw: -0.4300307661895021, DS: -0.06656029575512364, bias: -0.3025422454323422}
      stance_ankle: {phi_k_st: 0.051002258681729834, phi_k_sw: 0.33751164528264255, phi_a_st: 0.6421269896248388, phi_a_sw: -0.07962546134929292, dphi_a_st: -0.5909683257191569, DS: -0.24980107381354305, bias: 0.34273889102726723}
      swing_ankle: {phi_il: 0.22172483972717397, phi_k_st: 0.1215740760310984, phi_k_sw: -0.10205399562047728, phi_a_sw: 0.07902503775812322, dphi_t_st: 0.050454814422072954, dphi_a_sw: -0.3184506373893162, DS: 0.17450088193967048, bias: -0.046857957399056814}

- generation: 4457
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3077487007879953
    learning_rates: {upper_body: 0.8693708348665703, inter_leg: 0.35221636402352413, stance_knee: 0.8495559105619066, swing_knee: 0.31996421143258397, stance_ankle: 0.6463551605330601, swing_ankle: 0.08694695767924325}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6514680707798943, phi_il: -0.574196218414484, phi_k_st: -0.3797665634901941, phi_k_sw: -0.3054057835024108, phi_a_sw: 0.22391207212239833, dphi_b: 1.8269213157337238, dphi_k_sw: 0.8941992334255464, dphi_a_st: 0.2556265472036455, DS: -0.15475559504465072, bias: 0.5613904977441627}
      inter_leg: {phi_t_st: -0.6682944028240252, phi_il: -1.8331170736989966, phi_k_st: -0.21582394655233747, phi_k_sw: -0.3144456666858157, phi_a_sw: 0.3964813918965837, dphi_b: 0.5351701977193184, dphi_t_st: -0.4396693865623766, dphi_il: -1.6541021597238754, bias: 1.01812462268174}
      stance_knee: {phi_k_st: -2.1922635051128214, dphi_k_st: -2.446770450303058, DS: -0.11226350940371002, bias: 2.1023169902222842}
      swing_knee: {phi_k_st: -0.12457764018935805, phi_k_sw: 0.0316339202547937, phi_a_sw: 0.23416276531259012, dphi_t_st: -0.2871213101031665, dphi_il: -0.2823066650745516, dphi_k_sw: -0.4983198658677844, DS: 0.11450550302593346, bias: 0.08509767015032203}
      stance_ankle: {phi_k_st: 0.31972467216683065, phi_k_sw: -1.3018871190561252, phi_a_st: -3.2053508218042785, phi_a_sw: 0.6947716295428172, dphi_a_st: -0.445544789266972, DS: -0.3997341730857113, bias: -0.20502997415473895}
      swing_ankle: {phi_il: 0.2368847790253546, phi_k_st: 0.1253571052451414, phi_k_sw: -0.30651874758396325, phi_a_sw: -0.35649420237842755, dphi_t_st: -0.23690237047454632, dphi_a_sw: -0.22575081352948004, DS: -0.09220777947947345, bias: -0.16812105889472334}
    init:
      upper_body: {phi_b: -0.020682399963471806, phi_il: 0.18335060802021647, phi_k_st: -0.008843746452792265, phi_k_sw: -0.021099263235895307, phi_a_sw: 0.24726355510162, dphi_b: -0.3232685512228555, dphi_k_sw: 0.28744187619168365, dphi_a_st: 0.1481638778279886, DS: -0.018759359196159796, bias: 0.150169744885058}
      inter_leg: {phi_t_st: -0.06960602981014646, phi_il: 0.16588353466831507, phi_k_st: -0.3169960380506734, phi_k_sw: 0.0037535919895428553, phi_a_sw: -0.009270234233263836, dphi_b: -0.2036335550341586, dphi_t_st: 0.3584979450242757, dphi_il: 0.2067516247141546, bias: 0.4512182151009104}
      stance_knee: {phi_k_st: 0.19881646662621003, dphi_k_st: 0.23742761022555264, DS: 0.4167583460837641, bias: 0.3074686508365729}
      swing_knee: {phi_k_st: 0.12380217988854732, phi_k_sw: -0.08327839901859191, phi_a_sw: 0.02686018903829665, dphi_t_st: 0.0989899430111634, dphi_il: -0.19159109363505528, dphi_k_sw: -0.4189128166693215, DS: -0.07262400975542156, bias: -0.3131681387406532}
      stance_ankle: {phi_k_st: 0.043471379625119204, phi_k_sw: 0.33148956547973224, phi_a_st: 0.6521819869050745, phi_a_sw: -0.053743272496522214, dphi_a_st: -0.5996352269873929, DS: -0.2566813653853496, bias: 0.39048241204611195}
      swing_ankle: {phi_il: 0.2175087191621843, phi_k_st: 0.12105950685416644, phi_k_sw: -0.10041047128144258, phi_a_sw: 0.07467195458012396, dphi_t_st: 0.050148822028963806, dphi_a_sw: -0.32944634194495287, DS: 0.1778030751531177, bias: -0.04922048504164653}

- generation: 4458
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4279295830085936
    learning_rates: {upper_body: 0.8810037323084372, inter_leg: 0.3498915806738157, stance_knee: 0.8612918874165217, swing_knee: 0.34266161684354546, stance_ankle: 0.6558024893078932, swing_ankle: 0.10408853520231938}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6445546671170288, phi_il: -0.5969024595039418, phi_k_st: -0.3525728601496186, phi_k_sw: -0.3049673284502746, phi_a_sw: 0.20438228653010176, dphi_b: 1.8458686542259297, dphi_k_sw: 0.9106926217151029, dphi_a_st: 0.23772633680185448, DS: -0.17731976884066653, bias: 0.5420420285037129}
      inter_leg: {phi_t_st: -0.6629661720246819, phi_il: -1.8302732828284138, phi_k_st: -0.22057717851031883, phi_k_sw: -0.31478457705500873, phi_a_sw: 0.39206031192383617, dphi_b: 0.5394983719044995, dphi_t_st: -0.4466445267354549, dphi_il: -1.6632393543119626, bias: 1.022279007276173}
      stance_knee: {phi_k_st: -2.2124953637976836, dphi_k_st: -2.5264732162316497, DS: -0.1207340340947643, bias: 2.1086292814147694}
      swing_knee: {phi_k_st: -0.12166097824968661, phi_k_sw: 0.019173476031419633, phi_a_sw: 0.24705194714697823, dphi_t_st: -0.2747079863896242, dphi_il: -0.27755864050877926, dphi_k_sw: -0.4983739967703914, DS: 0.12161528533826718, bias: 0.09133467824976799}
      stance_ankle: {phi_k_st: 0.29404714598062337, phi_k_sw: -1.2988210714649848, phi_a_st: -3.189583993309708, phi_a_sw: 0.6865940070591738, dphi_a_st: -0.3875327156094735, DS: -0.411811745137315, bias: -0.21709312569219344}
      swing_ankle: {phi_il: 0.24030871893449884, phi_k_st: 0.12190726328660195, phi_k_sw: -0.3098990383470157, phi_a_sw: -0.3548819293010202, dphi_t_st: -0.2349111388571907, dphi_a_sw: -0.22765138796821696, DS: -0.08712103215895065, bias: -0.16729135819721552}
    init:
      upper_body: {phi_b: -0.11511470542708384, phi_il: 0.13856845444973914, phi_k_st: -0.07080226763627653, phi_k_sw: -0.027134084454748526, phi_a_sw: 0.23255308738318461, dphi_b: -0.31809861955124175, dphi_k_sw: 0.24364395650871642, dphi_a_st: 0.17846070823432816, DS: 0.002708577675943703, bias: 0.1413778656907471}
      inter_leg: {phi_t_st: -0.06257177134312998, phi_il: 0.19654663971940967, phi_k_st: -0.3035038537485492, phi_k_sw: 0.006150702402546424, phi_a_sw: -0.011568003232654438, dphi_b: -0.19234128495236938, dphi_t_st: 0.35569983877053346, dphi_il: 0.20668473033129237, bias: 0.4522201944149853}
      stance_knee: {phi_k_st: 0.11097574504680546, dphi_k_st: 0.1795189253687147, DS: 0.4147498531732259, bias: 0.294215820112956}
      swing_knee: {phi_k_st: 0.11068666331344691, phi_k_sw: -0.07702455485811151, phi_a_sw: 0.03684719133978197, dphi_t_st: 0.10357449742896484, dphi_il: -0.17816716867997373, dphi_k_sw: -0.4129528255525525, DS: -0.06722425620413575, bias: -0.30088718790540947}
      stance_ankle: {phi_k_st: 0.04381404364427034, phi_k_sw: 0.2977074746674712, phi_a_st: 0.6361604105626288, phi_a_sw: -0.0532964374603081, dphi_a_st: -0.5869547166612706, DS: -0.30810009618319256, bias: 0.35661162256208584}
      swing_ankle: {phi_il: 0.21952291618767727, phi_k_st: 0.12133164069664308, phi_k_sw: -0.10224085210998429, phi_a_sw: 0.07648547202211618, dphi_t_st: 0.05027913985125244, dphi_a_sw: -0.32767298799296385, DS: 0.18324222791587794, bias: -0.04877705688911154}

- generation: 4459
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.46204648943732346
    learning_rates: {upper_body: 0.8793268810268507, inter_leg: 0.34864179128582773, stance_knee: 0.8678648175275542, swing_knee: 0.33912870265189554, stance_ankle: 0.6687476761652967, swing_ankle: 0.10375542767636405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6388175838074612, phi_il: -0.5764426104998467, phi_k_st: -0.39023291110879493, phi_k_sw: -0.2762858667383626, phi_a_sw: 0.21283901517005074, dphi_b: 1.835503481859378, dphi_k_sw: 0.9236245291256192, dphi_a_st: 0.24876425736237895, DS: -0.17756643878503323, bias: 0.5416645478818778}
      inter_leg: {phi_t_st: -0.6768056883893968, phi_il: -1.8393207910712353, phi_k_st: -0.21883520145381108, phi_k_sw: -0.31562568724631024, phi_a_sw: 0.39362379061927316, dphi_b: 0.537579238778259, dphi_t_st: -0.4515739723972304, dphi_il: -1.6607609721271808, bias: 1.0237988913653329}
      stance_knee: {phi_k_st: -2.1818773556580253, dphi_k_st: -2.527435202720493, DS: -0.1120173802542237, bias: 2.1112434407463034}
      swing_knee: {phi_k_st: -0.13109900907674973, phi_k_sw: 0.017111510233046193, phi_a_sw: 0.2462278258577738, dphi_t_st: -0.27800440185707037, dphi_il: -0.27972023330724766, dphi_k_sw: -0.497628368948748, DS: 0.11033813513963374, bias: 0.08358067798421351}
      stance_ankle: {phi_k_st: 0.2988782034791557, phi_k_sw: -1.313879688678032, phi_a_st: -3.194672829403241, phi_a_sw: 0.6680005190675311, dphi_a_st: -0.38766132924586283, DS: -0.40477413121835154, bias: -0.2129431876999444}
      swing_ankle: {phi_il: 0.23981983543433233, phi_k_st: 0.1227939928897586, phi_k_sw: -0.3100982764625718, phi_a_sw: -0.355944890906145, dphi_t_st: -0.23811849165645138, dphi_a_sw: -0.2218895383711384, DS: -0.09354764090203452, bias: -0.16953814660308836}
    init:
      upper_body: {phi_b: -0.1186980247298451, phi_il: 0.16937770749131603, phi_k_st: -0.005209583454783064, phi_k_sw: -0.026554988801230535, phi_a_sw: 0.2529227853704256, dphi_b: -0.30715452617246436, dphi_k_sw: 0.2678471099654502, dphi_a_st: 0.2049108529479921, DS: 0.0022596221253914925, bias: 0.13581246961373664}
      inter_leg: {phi_t_st: -0.0725374347154093, phi_il: 0.1677193177564561, phi_k_st: -0.32104221141761163, phi_k_sw: 0.0051296773186338355, phi_a_sw: -0.00800309472537121, dphi_b: -0.19356014025320695, dphi_t_st: 0.32840891573625536, dphi_il: 0.20279402492063173, bias: 0.4514796346595101}
      stance_knee: {phi_k_st: 0.21819640594517137, dphi_k_st: 0.18775989659393522, DS: 0.33690968248242276, bias: 0.29952239753983617}
      swing_knee: {phi_k_st: 0.11765231987146635, phi_k_sw: -0.0746934858235812, phi_a_sw: 0.034423702498856824, dphi_t_st: 0.1094858698150645, dphi_il: -0.18016125882784398, dphi_k_sw: -0.4093481419531152, DS: -0.05008847691938295, bias: -0.32748075663353016}
      stance_ankle: {phi_k_st: 0.044397463550045264, phi_k_sw: 0.3158639337056762, phi_a_st: 0.6478816120391763, phi_a_sw: -0.07497141080712237, dphi_a_st: -0.5870093333725053, DS: -0.3061611869810072, bias: 0.35582788988811376}
      swing_ankle: {phi_il: 0.218695493177053, phi_k_st: 0.12166162843568547, phi_k_sw: -0.10233750160585944, phi_a_sw: 0.07636818864227216, dphi_t_st: 0.049776891367130184, dphi_a_sw: -0.3208451749540068, DS: 0.17439204231432492, bias: -0.04845462648099868}

- generation: 4460
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4279295830085936
    learning_rates: {upper_body: 0.8706271167084535, inter_leg: 0.3674353360405096, stance_knee: 0.8456249757338327, swing_knee: 0.34266161684354546, stance_ankle: 0.6333027754646852, swing_ankle: 0.13347654061849445}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.64795238997768, phi_il: -0.5863348164909942, phi_k_st: -0.38937403928094205, phi_k_sw: -0.3049673284502746, phi_a_sw: 0.20974189175566793, dphi_b: 1.8458686542259297, dphi_k_sw: 0.8461573206696886, dphi_a_st: 0.20491254516585614, DS: -0.17050972179041216, bias: 0.5420420285037129}
      inter_leg: {phi_t_st: -0.6629661720246819, phi_il: -1.8312853899330817, phi_k_st: -0.22057717851031883, phi_k_sw: -0.31961921532506915, phi_a_sw: 0.3884343147925665, dphi_b: 0.5399439693512762, dphi_t_st: -0.44671059065051705, dphi_il: -1.66452312319735, bias: 1.022279007276173}
      stance_knee: {phi_k_st: -2.2124953637976836, dphi_k_st: -2.5264732162316497, DS: -0.0984609912785957, bias: 2.1069487801558657}
      swing_knee: {phi_k_st: -0.12298422358961153, phi_k_sw: 0.02231843065751258, phi_a_sw: 0.24043743131281792, dphi_t_st: -0.2747079863896242, dphi_il: -0.2714772051423421, dphi_k_sw: -0.4983739967703914, DS: 0.12161528533826718, bias: 0.101059064748467}
      stance_ankle: {phi_k_st: 0.3140675891311193, phi_k_sw: -1.2988210714649848, phi_a_st: -3.189583993309708, phi_a_sw: 0.6666294534545074, dphi_a_st: -0.3875327156094735, DS: -0.4040468444014996, bias: -0.21709312569219344}
      swing_ankle: {phi_il: 0.24030871893449884, phi_k_st: 0.12190726328660195, phi_k_sw: -0.31491049572989727, phi_a_sw: -0.3548819293010202, dphi_t_st: -0.2362576268808506, dphi_a_sw: -0.22765138796821696, DS: -0.08712103215895065, bias: -0.16729135819721552}
    init:
      upper_body: {phi_b: -0.11012497115466433, phi_il: 0.14660013297745433, phi_k_st: -0.019784176614205593, phi_k_sw: -0.027134084454748526, phi_a_sw: 0.2569232337278551, dphi_b: -0.31809861955124175, dphi_k_sw: 0.2519930418178709, dphi_a_st: 0.18027576470971604, DS: -0.028189291296437408, bias: 0.1413778656907471}
      inter_leg: {phi_t_st: -0.06257177134312998, phi_il: 0.17570309939849654, phi_k_st: -0.3035038537485492, phi_k_sw: 0.0029924857439609545, phi_a_sw: -0.011110159652029645, dphi_b: -0.21040521426061223, dphi_t_st: 0.33415440698768595, dphi_il: 0.21575482474797997, bias: 0.4522201944149853}
      stance_knee: {phi_k_st: 0.11097574504680546, dphi_k_st: 0.1795189253687147, DS: 0.3949576918880653, bias: 0.2959621126434098}
      swing_knee: {phi_k_st: 0.11032771940171272, phi_k_sw: -0.08673247576956361, phi_a_sw: 0.033665528131633836, dphi_t_st: 0.10357449742896484, dphi_il: -0.19036883778334757, dphi_k_sw: -0.4129528255525525, DS: -0.06722425620413575, bias: -0.3012843174531572}
      stance_ankle: {phi_k_st: 0.05333136638137841, phi_k_sw: 0.2977074746674712, phi_a_st: 0.6361604105626288, phi_a_sw: -0.07723331122922052, dphi_a_st: -0.5869547166612706, DS: -0.25040270177096857, bias: 0.35661162256208584}
      swing_ankle: {phi_il: 0.21952291618767727, phi_k_st: 0.12133164069664308, phi_k_sw: -0.10805658211621605, phi_a_sw: 0.07648547202211618, dphi_t_st: 0.04682898851923506, dphi_a_sw: -0.32767298799296385, DS: 0.18324222791587794, bias: -0.04877705688911154}

- generation: 4461
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4657904515093214
    learning_rates: {upper_body: 0.8663620885505906, inter_leg: 0.3487420467574625, stance_knee: 0.8448931200545511, swing_knee: 0.3188037438429954, stance_ankle: 0.627675401863455, swing_ankle: 0.09040136172797521}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6441654971143473, phi_il: -0.592955343988327, phi_k_st: -0.3979988815739529, phi_k_sw: -0.3066302097147421, phi_a_sw: 0.2106247453420843, dphi_b: 1.7919223795539356, dphi_k_sw: 0.8598113679985115, dphi_a_st: 0.2673052807646216, DS: -0.19387730812536516, bias: 0.5407660813376702}
      inter_leg: {phi_t_st: -0.6646855267282965, phi_il: -1.8329007150518555, phi_k_st: -0.2277173685895419, phi_k_sw: -0.3212759238390858, phi_a_sw: 0.3882175230946555, dphi_b: 0.5369284637299105, dphi_t_st: -0.448481396112907, dphi_il: -1.6678717073583849, bias: 1.025325798818093}
      stance_knee: {phi_k_st: -2.2095148512606797, dphi_k_st: -2.526154751159521, DS: -0.1047928437802542, bias: 2.107010977491147}
      swing_knee: {phi_k_st: -0.12350854713836212, phi_k_sw: 0.02317093177492171, phi_a_sw: 0.24005196034350582, dphi_t_st: -0.2734263071513663, dphi_il: -0.2797637522929981, dphi_k_sw: -0.5037263413031282, DS: 0.1269134175278012, bias: 0.10046200693122768}
      stance_ankle: {phi_k_st: 0.31093009029994806, phi_k_sw: -1.3014305075429433, phi_a_st: -3.1906409941730827, phi_a_sw: 0.6639563363976779, dphi_a_st: -0.39786858378211964, DS: -0.4017194536149248, bias: -0.21948617897620912}
      swing_ankle: {phi_il: 0.24095940761634102, phi_k_st: 0.12246395703664531, phi_k_sw: -0.30609477570660854, phi_a_sw: -0.3621705435001422, dphi_t_st: -0.23731740169879179, dphi_a_sw: -0.2286781294512787, DS: -0.08633130601030256, bias: -0.1610484796947565}
    init:
      upper_body: {phi_b: -0.10762902531728058, phi_il: 0.12815073764057172, phi_k_st: -0.024006807163362696, phi_k_sw: -0.024695567588640527, phi_a_sw: 0.25080815494861886, dphi_b: -0.3639970469406059, dphi_k_sw: 0.25186336960454997, dphi_a_st: 0.15769402021846737, DS: 0.02260752804589168, bias: 0.14758167166963546}
      inter_leg: {phi_t_st: -0.06191863268718274, phi_il: 0.17673181275641536, phi_k_st: -0.2924455419921384, phi_k_sw: 0.002469975978307496, phi_a_sw: -0.011275395640106912, dphi_b: -0.1891810163651987, dphi_t_st: 0.33228067587680865, dphi_il: 0.20812207306788452, bias: 0.45112536241841483}
      stance_knee: {phi_k_st: 0.11503567326673615, dphi_k_st: 0.18086864697190028, DS: 0.4057431635354367, bias: 0.29327728204666825}
      swing_knee: {phi_k_st: 0.10776674851792166, phi_k_sw: -0.08774811160601442, phi_a_sw: 0.036451114182821695, dphi_t_st: 0.10222982019158805, dphi_il: -0.18520537745794505, dphi_k_sw: -0.4106275073560484, DS: -0.06952229283962373, bias: -0.3037359825422628}
      stance_ankle: {phi_k_st: 0.0400874110674621, phi_k_sw: 0.29950427093080584, phi_a_st: 0.6339282622303138, phi_a_sw: -0.07945310184722039, dphi_a_st: -0.5904688760218537, DS: -0.25060809414425395, bias: 0.3565912843226075}
      swing_ankle: {phi_il: 0.22071648005722017, phi_k_st: 0.12155105332078098, phi_k_sw: -0.1018502618221977, phi_a_sw: 0.08009526871328944, dphi_t_st: 0.05150813239106541, dphi_a_sw: -0.3274554803162511, DS: 0.18392598296953794, bias: -0.04525478019221317}

- generation: 4462
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4657904515093214
    learning_rates: {upper_body: 0.8663620885505906, inter_leg: 0.3487420467574625, stance_knee: 0.8448931200545511, swing_knee: 0.3188037438429954, stance_ankle: 0.627675401863455, swing_ankle: 0.09040136172797521}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6441654971143473, phi_il: -0.592955343988327, phi_k_st: -0.3979988815739529, phi_k_sw: -0.3066302097147421, phi_a_sw: 0.2106247453420843, dphi_b: 1.7919223795539356, dphi_k_sw: 0.8598113679985115, dphi_a_st: 0.2673052807646216, DS: -0.19387730812536516, bias: 0.5407660813376702}
      inter_leg: {phi_t_st: -0.6646855267282965, phi_il: -1.8329007150518555, phi_k_st: -0.2277173685895419, phi_k_sw: -0.3212759238390858, phi_a_sw: 0.3882175230946555, dphi_b: 0.5369284637299105, dphi_t_st: -0.448481396112907, dphi_il: -1.6678717073583849, bias: 1.025325798818093}
      stance_knee: {phi_k_st: -2.2095148512606797, dphi_k_st: -2.526154751159521, DS: -0.1047928437802542, bias: 2.107010977491147}
      swing_knee: {phi_k_st: -0.12350854713836212, phi_k_sw: 0.02317093177492171, phi_a_sw: 0.24005196034350582, dphi_t_st: -0.2734263071513663, dphi_il: -0.2797637522929981, dphi_k_sw: -0.5037263413031282, DS: 0.1269134175278012, bias: 0.10046200693122768}
      stance_ankle: {phi_k_st: 0.31093009029994806, phi_k_sw: -1.3014305075429433, phi_a_st: -3.1906409941730827, phi_a_sw: 0.6639563363976779, dphi_a_st: -0.39786858378211964, DS: -0.4017194536149248, bias: -0.21948617897620912}
      swing_ankle: {phi_il: 0.24095940761634102, phi_k_st: 0.12246395703664531, phi_k_sw: -0.30609477570660854, phi_a_sw: -0.3621705435001422, dphi_t_st: -0.23731740169879179, dphi_a_sw: -0.2286781294512787, DS: -0.08633130601030256, bias: -0.1610484796947565}
    init:
      upper_body: {phi_b: -0.10762902531728058, phi_il: 0.12815073764057172, phi_k_st: -0.024006807163362696, phi_k_sw: -0.024695567588640527, phi_a_sw: 0.25080815494861886, dphi_b: -0.3639970469406059, dphi_k_sw: 0.25186336960454997, dphi_a_st: 0.15769402021846737, DS: 0.02260752804589168, bias: 0.14758167166963546}
      inter_leg: {phi_t_st: -0.06191863268718274, phi_il: 0.17673181275641536, phi_k_st: -0.2924455419921384, phi_k_sw: 0.002469975978307496, phi_a_sw: -0.011275395640106912, dphi_b: -0.1891810163651987, dphi_t_st: 0.33228067587680865, dphi_il: 0.20812207306788452, bias: 0.45112536241841483}
      stance_knee: {phi_k_st: 0.11503567326673615, dphi_k_st: 0.18086864697190028, DS: 0.4057431635354367, bias: 0.29327728204666825}
      swing_knee: {phi_k_st: 0.10776674851792166, phi_k_sw: -0.08774811160601442, phi_a_sw: 0.036451114182821695, dphi_t_st: 0.10222982019158805, dphi_il: -0.18520537745794505, dphi_k_sw: -0.4106275073560484, DS: -0.06952229283962373, bias: -0.3037359825422628}
      stance_ankle: {phi_k_st: 0.0400874110674621, phi_k_sw: 0.29950427093080584, phi_a_st: 0.6339282622303138, phi_a_sw: -0.07945310184722039, dphi_a_st: -0.5904688760218537, DS: -0.25060809414425395, bias: 0.3565912843226075}
      swing_ankle: {phi_il: 0.22071648005722017, phi_k_st: 0.12155105332078098, phi_k_sw: -0.1018502618221977, phi_a_sw: 0.08009526871328944, dphi_t_st: 0.05150813239106541, dphi_a_sw: -0.3274554803162511, DS: 0.18392598296953794, bias: -0.04525478019221317}

- generation: 4463
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.46451526385133723
    learning_rates: {upper_body: 0.8741142387303488, inter_leg: 0.3741964709244358, stance_knee: 0.8383900618423864, swing_knee: 0.3077213893581616, stance_ankle: 0.6370207311611606, swing_ankle: 0.11229643814422526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.665576922210943, phi_il: -0.5728796465019841, phi_k_st: -0.37875211561864036, phi_k_sw: -0.28293790181588, phi_a_sw: 0.19239975922075314, dphi_b: 1.841124434691064, dphi_k_sw: 0.9294885888812799, dphi_a_st: 0.24312671132307276, DS: -0.17914575169693728, bias: 0.5446897973648537}
      inter_leg: {phi_t_st: -0.6722402174251322, phi_il: -1.8229844803436326, phi_k_st: -0.2248319087870592, phi_k_sw: -0.31275601407055137, phi_a_sw: 0.3858809177363246, dphi_b: 0.5445074480821571, dphi_t_st: -0.4497705727382136, dphi_il: -1.664982746539391, bias: 1.010985174160774}
      stance_knee: {phi_k_st: -2.2001373845764576, dphi_k_st: -2.524646551688923, DS: -0.11056844910215191, bias: 2.1062832037389954}
      swing_knee: {phi_k_st: -0.1172555734213685, phi_k_sw: 0.028868555865694506, phi_a_sw: 0.241154718657626, dphi_t_st: -0.27719630312274124, dphi_il: -0.2866908922905528, dphi_k_sw: -0.5026304273682031, DS: 0.1243157610034716, bias: 0.08986742285437688}
      stance_ankle: {phi_k_st: 0.2917679736229226, phi_k_sw: -1.3130073230683146, phi_a_st: -3.191688438990481, phi_a_sw: 0.6957118958844621, dphi_a_st: -0.37565854271527754, DS: -0.4061855994549282, bias: -0.22327514933532486}
      swing_ankle: {phi_il: 0.2414576089302652, phi_k_st: 0.1236873688072206, phi_k_sw: -0.30622348945304906, phi_a_sw: -0.362449373065352, dphi_t_st: -0.2374386602839108, dphi_a_sw: -0.22355183414421667, DS: -0.09457862280942884, bias: -0.16854545004059934}
    init:
      upper_body: {phi_b: -0.05340290012694485, phi_il: 0.17479489492287076, phi_k_st: -0.01919421559663339, phi_k_sw: -0.036533407534800263, phi_a_sw: 0.25058860207924843, dphi_b: -0.30419954826800594, dphi_k_sw: 0.26245012633639153, dphi_a_st: 0.18600555457048334, DS: 0.01323801656885808, bias: 0.14322958897874505}
      inter_leg: {phi_t_st: -0.07811631742197087, phi_il: 0.20488479213447305, phi_k_st: -0.2945413928984361, phi_k_sw: -5.066022984521589e-06, phi_a_sw: -0.01795158297897755, dphi_b: -0.18294084567795252, dphi_t_st: 0.34384947870272387, dphi_il: 0.20724786788802033, bias: 0.4530983418790215}
      stance_knee: {phi_k_st: 0.2239463342960825, dphi_k_st: 0.19464868075740982, DS: 0.3244098029839337, bias: 0.2956096202237713}
      swing_knee: {phi_k_st: 0.10889674550078994, phi_k_sw: -0.07243155980820198, phi_a_sw: 0.028005776206100307, dphi_t_st: 0.0976555346798968, dphi_il: -0.20361594802995361, dphi_k_sw: -0.4124730501236649, DS: -0.07111116833314177, bias: -0.2983485430172724}
      stance_ankle: {phi_k_st: 0.04545016897908724, phi_k_sw: 0.31211579504751985, phi_a_st: 0.6378166175701951, phi_a_sw: -0.05639496081813941, dphi_a_st: -0.5997563332970082, DS: -0.26890114571865453, bias: 0.35045641876513234}
      swing_ankle: {phi_il: 0.22120653454348932, phi_k_st: 0.1207976913822658, phi_k_sw: -0.10262996110920039, phi_a_sw: 0.0792816076772279, dphi_t_st: 0.05079932219807166, dphi_a_sw: -0.318618827368206, DS: 0.17471106147690524, bias: -0.04872482793648139}

- generation: 4464
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.37667612088214836
    learning_rates: {upper_body: 0.9228705187548634, inter_leg: 0.3816731709079718, stance_knee: 0.8679538239993134, swing_knee: 0.36166285945989635, stance_ankle: 0.6532697706487145, swing_ankle: 0.09745367721824702}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.648570937752568, phi_il: -0.5823004999026558, phi_k_st: -0.38066579962329344, phi_k_sw: -0.29476301672794647, phi_a_sw: 0.21947723295043392, dphi_b: 1.837030952790117, dphi_k_sw: 0.8565507593003834, dphi_a_st: 0.26751740760803655, DS: -0.1763932461959731, bias: 0.5388613646147916}
      inter_leg: {phi_t_st: -0.6660254522901402, phi_il: -1.8307293973462886, phi_k_st: -0.21002618007921406, phi_k_sw: -0.3169928157611611, phi_a_sw: 0.3942440836846765, dphi_b: 0.5425997049070209, dphi_t_st: -0.45568164116316523, dphi_il: -1.6559507952960013, bias: 1.017854713069115}
      stance_knee: {phi_k_st: -2.198514485072402, dphi_k_st: -2.43958851706044, DS: -0.1194408044071693, bias: 2.1194319420003325}
      swing_knee: {phi_k_st: -0.12767562617669595, phi_k_sw: 0.034707297281237975, phi_a_sw: 0.2337243044812884, dphi_t_st: -0.2777840462102001, dphi_il: -0.27858185704401606, dphi_k_sw: -0.49801334906274186, DS: 0.12155332613358012, bias: 0.0843068252681846}
      stance_ankle: {phi_k_st: 0.31344879586728647, phi_k_sw: -1.3065145520194867, phi_a_st: -3.2022450922607253, phi_a_sw: 0.6941005142057735, dphi_a_st: -0.37739814430493307, DS: -0.40793085738535373, bias: -0.20059598565507697}
      swing_ankle: {phi_il: 0.23794989061345723, phi_k_st: 0.12397039467095289, phi_k_sw: -0.30546065190243105, phi_a_sw: -0.35753044905195586, dphi_t_st: -0.23483310425923876, dphi_a_sw: -0.22663898773236352, DS: -0.09688865564449683, bias: -0.1679494336593186}
    init:
      upper_body: {phi_b: -0.02537324485338412, phi_il: 0.17234544633997403, phi_k_st: 0.004797879880329401, phi_k_sw: -0.02091956297301028, phi_a_sw: 0.2659159897081671, dphi_b: -0.31646491707226204, dphi_k_sw: 0.24223860410204656, dphi_a_st: 0.14580316103199908, DS: -0.006245498722412286, bias: 0.12263354752837251}
      inter_leg: {phi_t_st: -0.061313546614838656, phi_il: 0.20841455955819108, phi_k_st: -0.32210351223216627, phi_k_sw: 0.009914426152376012, phi_a_sw: -0.006494467550141495, dphi_b: -0.19868055067431944, dphi_t_st: 0.33948343598873343, dphi_il: 0.20758079978952276, bias: 0.46030536751624596}
      stance_knee: {phi_k_st: 0.1933684020277795, dphi_k_st: 0.23272587832159514, DS: 0.3613545240344878, bias: 0.2893234708835183}
      swing_knee: {phi_k_st: 0.12326813844591174, phi_k_sw: -0.07783728862671195, phi_a_sw: 0.03306724132271957, dphi_t_st: 0.09890178802554826, dphi_il: -0.190091051133965, dphi_k_sw: -0.4197263572088924, DS: -0.07105608355897931, bias: -0.3267565807466237}
      stance_ankle: {phi_k_st: 0.04252125079032759, phi_k_sw: 0.2946957861112056, phi_a_st: 0.6407173910420632, phi_a_sw: -0.0599002325949051, dphi_a_st: -0.5909091564191729, DS: -0.2906110451052097, bias: 0.34051169327565445}
      swing_ankle: {phi_il: 0.21786924514330008, phi_k_st: 0.11753664867951019, phi_k_sw: -0.10103132010679729, phi_a_sw: 0.0807626077814431, dphi_t_st: 0.0470557331748694, dphi_a_sw: -0.33017253870246066, DS: 0.18858208265490892, bias: -0.04692256455869566}

- generation: 4465
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.30464946215015043
    learning_rates: {upper_body: 0.8621668177806417, inter_leg: 0.347261406762608, stance_knee: 0.8587029396508562, swing_knee: 0.35221332458332566, stance_ankle: 0.6408696083583758, swing_ankle: 0.1134316161133612}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6528125085220493, phi_il: -0.601305467381101, phi_k_st: -0.38502875690259375, phi_k_sw: -0.30427388421827106, phi_a_sw: 0.21503567680728444, dphi_b: 1.803064309784508, dphi_k_sw: 0.8521422984737848, dphi_a_st: 0.2623930253922448, DS: -0.18504456314965406, bias: 0.5403957547155461}
      inter_leg: {phi_t_st: -0.661313431019359, phi_il: -1.8272379207725074, phi_k_st: -0.227076360520772, phi_k_sw: -0.3169883757566959, phi_a_sw: 0.39753408893174996, dphi_b: 0.5437483612901985, dphi_t_st: -0.44467436141625194, dphi_il: -1.668738584103228, bias: 1.0249026881409058}
      stance_knee: {phi_k_st: -2.2095795007815524, dphi_k_st: -2.5189071573835125, DS: -0.10881327282662555, bias: 2.1203793266779836}
      swing_knee: {phi_k_st: -0.11930788492586794, phi_k_sw: 0.02582842045373807, phi_a_sw: 0.2365510879171469, dphi_t_st: -0.26902874105798047, dphi_il: -0.2773470497504417, dphi_k_sw: -0.49933414997623854, DS: 0.11702962106412847, bias: 0.07620753864103742}
      stance_ankle: {phi_k_st: 0.30838705743986616, phi_k_sw: -1.3173878717258485, phi_a_st: -3.192665738236937, phi_a_sw: 0.6839166168891834, dphi_a_st: -0.39002134409886396, DS: -0.3928707185757007, bias: -0.20028913293845063}
      swing_ankle: {phi_il: 0.2413966268041581, phi_k_st: 0.12240558040045771, phi_k_sw: -0.3047489117474467, phi_a_sw: -0.3614380884961085, dphi_t_st: -0.23699668058340406, dphi_a_sw: -0.22106914995863924, DS: -0.09664055174478849, bias: -0.16695077436645486}
    init:
      upper_body: {phi_b: -0.12681147993219208, phi_il: 0.16425678241620956, phi_k_st: -0.019469193507262395, phi_k_sw: -0.011881565421183633, phi_a_sw: 0.25101520071021555, dphi_b: -0.36345179059486227, dphi_k_sw: 0.2533842410270655, dphi_a_st: 0.20535653854330796, DS: -0.007987529863912515, bias: 0.15729771192651673}
      inter_leg: {phi_t_st: -0.061368929243948996, phi_il: 0.20031335450080529, phi_k_st: -0.29307540258721115, phi_k_sw: 0.0056585804546525585, phi_a_sw: -0.008407382277455914, dphi_b: -0.1920234893327174, dphi_t_st: 0.34799938563934496, dphi_il: 0.1960044469675279, bias: 0.45653266654670965}
      stance_knee: {phi_k_st: 0.13718690080909018, dphi_k_st: 0.18354573584029096, DS: 0.412756061036794, bias: 0.3015507373136703}
      swing_knee: {phi_k_st: 0.1074360397796017, phi_k_sw: -0.08774780436770861, phi_a_sw: 0.024129175809341517, dphi_t_st: 0.10156049876499973, dphi_il: -0.18224703441248455, dphi_k_sw: -0.41090660532611584, DS: -0.058112688963819784, bias: -0.3308109859756984}
      stance_ankle: {phi_k_st: 0.040452129416254805, phi_k_sw: 0.3265235736029972, phi_a_st: 0.6522444366590384, phi_a_sw: -0.060608593514754984, dphi_a_st: -0.5750544860993547, DS: -0.30166461930170957, bias: 0.33151533100793645}
      swing_ankle: {phi_il: 0.21933813808516922, phi_k_st: 0.12042710037465079, phi_k_sw: -0.10132882444912178, phi_a_sw: 0.07958284343853354, dphi_t_st: 0.05382455578770905, dphi_a_sw: -0.3192279019612385, DS: 0.18941942417372945, bias: -0.048156273741682486}

- generation: 4466
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2348342667045773
    learning_rates: {upper_body: 0.8491320589855889, inter_leg: 0.37758686964379595, stance_knee: 0.8698178974088775, swing_knee: 0.32782916870125994, stance_ankle: 0.6518558601775143, swing_ankle: 0.12422677537084673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.641639164257789, phi_il: -0.5854209234540781, phi_k_st: -0.40139641676355686, phi_k_sw: -0.28521420688984106, phi_a_sw: 0.2176973633781095, dphi_b: 1.8254234129374955, dphi_k_sw: 0.8420990962569713, dphi_a_st: 0.25262944088637895, DS: -0.21157382550309786, bias: 0.56167658198379}
      inter_leg: {phi_t_st: -0.6679854462397302, phi_il: -1.8245752527425432, phi_k_st: -0.2187310980841019, phi_k_sw: -0.32251450908985535, phi_a_sw: 0.39738998342364384, dphi_b: 0.5397729366010331, dphi_t_st: -0.4427950556133074, dphi_il: -1.6668297505737966, bias: 1.0135532079293013}
      stance_knee: {phi_k_st: -2.2312952713128094, dphi_k_st: -2.5238935213612406, DS: -0.12367293918415745, bias: 2.130818571780914}
      swing_knee: {phi_k_st: -0.12281580459363883, phi_k_sw: 0.018602922992084554, phi_a_sw: 0.2350599683624951, dphi_t_st: -0.2804632987047119, dphi_il: -0.2813356842500344, dphi_k_sw: -0.5028705362646898, DS: 0.11773364913679027, bias: 0.08636189466591043}
      stance_ankle: {phi_k_st: 0.30786328469691887, phi_k_sw: -1.2880430791621904, phi_a_st: -3.1925162181411886, phi_a_sw: 0.696529790194922, dphi_a_st: -0.3923865302188657, DS: -0.4001939215804757, bias: -0.21502100421348705}
      swing_ankle: {phi_il: 0.2377872401779067, phi_k_st: 0.12263343231728022, phi_k_sw: -0.3054094071698447, phi_a_sw: -0.35690006386713363, dphi_t_st: -0.23714383669604766, dphi_a_sw: -0.22847362130712265, DS: -0.08809113362647235, bias: -0.16193642374826867}
    init:
      upper_body: {phi_b: -0.1080725088051527, phi_il: 0.1730510742475105, phi_k_st: -0.011861260866045886, phi_k_sw: -0.011067219972436221, phi_a_sw: 0.25596094470559694, dphi_b: -0.2994364217882186, dphi_k_sw: 0.2611371087856025, dphi_a_st: 0.1780032455054527, DS: 0.035895949419553874, bias: 0.11502394355035854}
      inter_leg: {phi_t_st: -0.0592108185351893, phi_il: 0.1970631672331769, phi_k_st: -0.3064152083639454, phi_k_sw: 0.0016308492844897102, phi_a_sw: -0.013392717841417531, dphi_b: -0.19302365476719344, dphi_t_st: 0.35386220904406185, dphi_il: 0.20496293486271042, bias: 0.451168693345682}
      stance_knee: {phi_k_st: 0.20702601581745397, dphi_k_st: 0.1725711414155646, DS: 0.36505424559809113, bias: 0.28519558418193003}
      swing_knee: {phi_k_st: 0.10761690102401306, phi_k_sw: -0.08973816859842786, phi_a_sw: 0.032170111038973444, dphi_t_st: 0.10041520309928358, dphi_il: -0.18456462741101473, dphi_k_sw: -0.4104331516047084, DS: -0.06947752209493147, bias: -0.30886778726730746}
      stance_ankle: {phi_k_st: 0.04958903302052659, phi_k_sw: 0.31984877029987496, phi_a_st: 0.632974878029907, phi_a_sw: -0.0674073471847967, dphi_a_st: -0.5896285569151648, DS: -0.24142009786208618, bias: 0.34454192764510905}
      swing_ankle: {phi_il: 0.21992368455153, phi_k_st: 0.11911646269145695, phi_k_sw: -0.10115226383419028, phi_a_sw: 0.08123365539588595, dphi_t_st: 0.04930900880562133, dphi_a_sw: -0.32726539119748227, DS: 0.18293890447710187, bias: -0.0461999756208336}

- generation: 4467
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.513714850146936
    learning_rates: {upper_body: 0.9464385400251896, inter_leg: 0.35083855259842617, stance_knee: 0.8653979395666054, swing_knee: 0.3503691294670995, stance_ankle: 0.6667021863890372, swing_ankle: 0.11233771106646957}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.657791589147114, phi_il: -0.6105029954803918, phi_k_st: -0.3991795641343295, phi_k_sw: -0.2839488955432821, phi_a_sw: 0.21580863761611963, dphi_b: 1.832849164750635, dphi_k_sw: 0.920710749048068, dphi_a_st: 0.24291195876617822, DS: -0.18834288570127908, bias: 0.5318282588881795}
      inter_leg: {phi_t_st: -0.6646988179846555, phi_il: -1.8399798556713665, phi_k_st: -0.2158695933200765, phi_k_sw: -0.309120494783889, phi_a_sw: 0.3922158631308345, dphi_b: 0.5421447363899918, dphi_t_st: -0.4384830719615834, dphi_il: -1.6673252215849899, bias: 1.0222851585104027}
      stance_knee: {phi_k_st: -2.2166279505579465, dphi_k_st: -2.526523589196875, DS: -0.13998534311068378, bias: 2.0957665576511313}
      swing_knee: {phi_k_st: -0.11808655072771777, phi_k_sw: 0.02489057184491549, phi_a_sw: 0.24295937701208475, dphi_t_st: -0.2756816134308169, dphi_il: -0.28026537490705605, dphi_k_sw: -0.4912589234897569, DS: 0.12351161098571735, bias: 0.08865070309542436}
      stance_ankle: {phi_k_st: 0.2973285883683288, phi_k_sw: -1.3251661387967362, phi_a_st: -3.2107629234908646, phi_a_sw: 0.6954583575896149, dphi_a_st: -0.3901305710473182, DS: -0.4083313435161899, bias: -0.19815489290600521}
      swing_ankle: {phi_il: 0.23492712921452502, phi_k_st: 0.12381863102671627, phi_k_sw: -0.3074060150749749, phi_a_sw: -0.362395542037524, dphi_t_st: -0.23797153496542778, dphi_a_sw: -0.2283333210307561, DS: -0.08884574874596428, bias: -0.16711110120179476}
    init:
      upper_body: {phi_b: -0.11913607211789909, phi_il: 0.12994310037496962, phi_k_st: -0.0026987260539516156, phi_k_sw: 0.002513389579410618, phi_a_sw: 0.2529910317938779, dphi_b: -0.29647794221214413, dphi_k_sw: 0.2823679179641517, dphi_a_st: 0.1995627526442716, DS: -0.003176815809241706, bias: 0.1307397203853681}
      inter_leg: {phi_t_st: -0.05594219566899078, phi_il: 0.21338644134101467, phi_k_st: -0.3187774484632889, phi_k_sw: 0.00917847544002979, phi_a_sw: -0.0026267886566129573, dphi_b: -0.18701223400086178, dphi_t_st: 0.3529559065111756, dphi_il: 0.2029681946941978, bias: 0.4572310698266899}
      stance_knee: {phi_k_st: 0.20156933568585925, dphi_k_st: 0.1797590025452808, DS: 0.35597808507175266, bias: 0.3208414101901268}
      swing_knee: {phi_k_st: 0.10742758269466293, phi_k_sw: -0.08964648132823888, phi_a_sw: 0.036963633672222974, dphi_t_st: 0.11261017758667026, dphi_il: -0.19014964285784228, dphi_k_sw: -0.4188078333052858, DS: -0.06329180801201675, bias: -0.30022911967314186}
      stance_ankle: {phi_k_st: 0.04805350442527625, phi_k_sw: 0.334859933273146, phi_a_st: 0.6459423435718786, phi_a_sw: -0.05289353236668475, dphi_a_st: -0.6006265922611077, DS: -0.3111214215917415, bias: 0.35604754837680375}
      swing_ankle: {phi_il: 0.221201269343389, phi_k_st: 0.11851824511893133, phi_k_sw: -0.1035294579984455, phi_a_sw: 0.08116692046590539, dphi_t_st: 0.05307137945298487, dphi_a_sw: -0.3314103142594416, DS: 0.18275731076924698, bias: -0.050774192150832995}

- generation: 4468
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3399703003784691
    learning_rates: {upper_body: 0.9608109092347449, inter_leg: 0.36270271490977013, stance_knee: 0.8618517850995526, swing_knee: 0.3499638940681945, stance_ankle: 0.6395013651209709, swing_ankle: 0.12311242004000322}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6274708478777438, phi_il: -0.6025324788289463, phi_k_st: -0.40144524418645655, phi_k_sw: -0.29166667319000633, phi_a_sw: 0.18354060973772554, dphi_b: 1.839723839204273, dphi_k_sw: 0.8940166664884982, dphi_a_st: 0.2435600742220015, DS: -0.1936809958723343, bias: 0.5536182798301649}
      inter_leg: {phi_t_st: -0.6818692159130356, phi_il: -1.8293541499918486, phi_k_st: -0.2175063292609527, phi_k_sw: -0.31698246016453646, phi_a_sw: 0.3816215603482945, dphi_b: 0.5437438781107296, dphi_t_st: -0.4348267922846783, dphi_il: -1.6601956411593175, bias: 1.0242315668293664}
      stance_knee: {phi_k_st: -2.2119556208437747, dphi_k_st: -2.4529223472286397, DS: -0.1428476948896707, bias: 2.0955818846874976}
      swing_knee: {phi_k_st: -0.12367627218340693, phi_k_sw: 0.028599578629304342, phi_a_sw: 0.24251811997167802, dphi_t_st: -0.2800249407675579, dphi_il: -0.278925194152451, dphi_k_sw: -0.4941413785979327, DS: 0.12000328279155381, bias: 0.09550616031857835}
      stance_ankle: {phi_k_st: 0.30449082554628126, phi_k_sw: -1.3228180345786873, phi_a_st: -3.212757212483147, phi_a_sw: 0.6995951661354554, dphi_a_st: -0.40433329715440997, DS: -0.40638463559538196, bias: -0.20656652550656746}
      swing_ankle: {phi_il: 0.23791717349203065, phi_k_st: 0.12424932059485037, phi_k_sw: -0.3076481172699053, phi_a_sw: -0.35765682090325734, dphi_t_st: -0.237314466804476, dphi_a_sw: -0.22824078545335058, DS: -0.0844066835441557, bias: -0.16566178458289205}
    init:
      upper_body: {phi_b: -0.086666825027169, phi_il: 0.14121451397883697, phi_k_st: -0.003019606302783503, phi_k_sw: -0.009662574844096324, phi_a_sw: 0.24168392065465155, dphi_b: -0.2992296381594959, dphi_k_sw: 0.2580095156367725, dphi_a_st: 0.17301942968887293, DS: -0.017014468990755302, bias: 0.11578454709750907}
      inter_leg: {phi_t_st: -0.06725288148342416, phi_il: 0.1717315848544081, phi_k_st: -0.32000776088822946, phi_k_sw: 0.008052069647812974, phi_a_sw: -0.015162909666045749, dphi_b: -0.1902694997891039, dphi_t_st: 0.35225137153097186, dphi_il: 0.2049544297151315, bias: 0.4556319069379696}
      stance_knee: {phi_k_st: 0.2026985539503261, dphi_k_st: 0.24515413578838416, DS: 0.35151415825085897, bias: 0.29150577450758763}
      swing_knee: {phi_k_st: 0.10995155391739261, phi_k_sw: -0.0733795871281864, phi_a_sw: 0.03796501898866137, dphi_t_st: 0.11274625333052467, dphi_il: -0.19319721744666873, dphi_k_sw: -0.41877836410347136, DS: -0.06586390197823859, bias: -0.30465482083581485}
      stance_ankle: {phi_k_st: 0.041996201822246955, phi_k_sw: 0.3048154314284061, phi_a_st: 0.653702321309928, phi_a_sw: -0.05288792548133147, dphi_a_st: -0.5983916353513121, DS: -0.3169137388933388, bias: 0.35813791531320344}
      swing_ankle: {phi_il: 0.21894129239180146, phi_k_st: 0.1191367325303295, phi_k_sw: -0.10421262008889484, phi_a_sw: 0.07929755081221443, dphi_t_st: 0.05196764200672689, dphi_a_sw: -0.3304414195096041, DS: 0.1840240918355566, bias: -0.048123647602691194}

- generation: 4469
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.39850051159132627
    learning_rates: {upper_body: 0.9526964338319543, inter_leg: 0.3616808104435264, stance_knee: 0.8561780245933047, swing_knee: 0.3701385030056998, stance_ankle: 0.6539807516256757, swing_ankle: 0.12915209315901963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.639639095378495, phi_il: -0.6030910460536405, phi_k_st: -0.391548728396834, phi_k_sw: -0.28018695657726495, phi_a_sw: 0.18117869211913915, dphi_b: 1.8412951954894543, dphi_k_sw: 0.9097550251836362, dphi_a_st: 0.23892209627238312, DS: -0.19354552812402712, bias: 0.5444560269341632}
      inter_leg: {phi_t_st: -0.6709661671510994, phi_il: -1.8327465545319572, phi_k_st: -0.21972512551753004, phi_k_sw: -0.3099070151081078, phi_a_sw: 0.3840781811879205, dphi_b: 0.5378106407020082, dphi_t_st: -0.4560364874820317, dphi_il: -1.6566665895118624, bias: 1.035858750351601}
      stance_knee: {phi_k_st: -2.2102207181440594, dphi_k_st: -2.528078608713599, DS: -0.11131911749693395, bias: 2.1234977820832963}
      swing_knee: {phi_k_st: -0.1227374530330303, phi_k_sw: 0.01837573479096905, phi_a_sw: 0.23715855503456496, dphi_t_st: -0.2767971732176588, dphi_il: -0.277649323251274, dphi_k_sw: -0.4939879527932765, DS: 0.11345127378378426, bias: 0.08323764277296354}
      stance_ankle: {phi_k_st: 0.3133374920297027, phi_k_sw: -1.3206433651365714, phi_a_st: -3.2052357426864226, phi_a_sw: 0.6902360921770158, dphi_a_st: -0.3987553032268068, DS: -0.3920932525813249, bias: -0.21616191895481154}
      swing_ankle: {phi_il: 0.23872790520396917, phi_k_st: 0.1219052081191234, phi_k_sw: -0.3056064152501853, phi_a_sw: -0.3549535908026012, dphi_t_st: -0.23633432147902547, dphi_a_sw: -0.22697430139725683, DS: -0.08941640009684589, bias: -0.16685161372568386}
    init:
      upper_body: {phi_b: -0.1056656778130728, phi_il: 0.12650827223201946, phi_k_st: -0.018823711941609044, phi_k_sw: -0.036799549178023805, phi_a_sw: 0.24046774255524467, dphi_b: -0.3051257423625291, dphi_k_sw: 0.2708439582533408, dphi_a_st: 0.1626062525620192, DS: -0.0168079965499165, bias: 0.135720167641131}
      inter_leg: {phi_t_st: -0.05510335654896308, phi_il: 0.20293692350110007, phi_k_st: -0.32317691554546935, phi_k_sw: 0.005701801369251963, phi_a_sw: -0.012397159247228956, dphi_b: -0.1911041013707646, dphi_t_st: 0.3301389353049418, dphi_il: 0.2001997902864181, bias: 0.45505140176197983}
      stance_knee: {phi_k_st: 0.12299576130275336, dphi_k_st: 0.18537754551799038, DS: 0.3405644343645627, bias: 0.2626177398051738}
      swing_knee: {phi_k_st: 0.11285443501358378, phi_k_sw: -0.0828190966104631, phi_a_sw: 0.026932548447819532, dphi_t_st: 0.11120285226981264, dphi_il: -0.18675728868169564, dphi_k_sw: -0.41711341383057954, DS: -0.039872528292587785, bias: -0.32981773469450126}
      stance_ankle: {phi_k_st: 0.04178684575491456, phi_k_sw: 0.3002720703369882, phi_a_st: 0.6528179984341693, phi_a_sw: -0.0731474177028313, dphi_a_st: -0.6015242701036728, DS: -0.30372309886486176, bias: 0.34348373602320903}
      swing_ankle: {phi_il: 0.2202583998632315, phi_k_st: 0.11606830828106661, phi_k_sw: -0.10037637036463683, phi_a_sw: 0.07713004776230253, dphi_t_st: 0.050220611614978344, dphi_a_sw: -0.3277916257033906, DS: 0.18318480878784468, bias: -0.052327679019246315}

- generation: 4470
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4172703000576219
    learning_rates: {upper_body: 0.9533314375964522, inter_leg: 0.3480308648194984, stance_knee: 0.8689236828212689, swing_knee: 0.3457595253898907, stance_ankle: 0.6415255833538898, swing_ankle: 0.11746956037440123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6165821567504512, phi_il: -0.5667501600395505, phi_k_st: -0.39106604042109855, phi_k_sw: -0.2808578523719815, phi_a_sw: 0.20677533639099396, dphi_b: 1.843440426050258, dphi_k_sw: 0.9330276964065064, dphi_a_st: 0.24840914449380105, DS: -0.18740843444510813, bias: 0.5438675767880435}
      inter_leg: {phi_t_st: -0.6640690844201526, phi_il: -1.8316575127844021, phi_k_st: -0.2087385967130429, phi_k_sw: -0.31138587538878887, phi_a_sw: 0.39235282752604506, dphi_b: 0.5430495314522038, dphi_t_st: -0.4368995655200724, dphi_il: -1.668520689079459, bias: 1.0212737104183711}
      stance_knee: {phi_k_st: -2.19562640256215, dphi_k_st: -2.5344970435429786, DS: -0.12779982763915557, bias: 2.096360118446786}
      swing_knee: {phi_k_st: -0.11376790988492763, phi_k_sw: 0.03048837492500973, phi_a_sw: 0.2412017724809813, dphi_t_st: -0.27710403600263006, dphi_il: -0.2795782934820882, dphi_k_sw: -0.5053721742175709, DS: 0.10973959352781525, bias: 0.08537681158295927}
      stance_ankle: {phi_k_st: 0.30492592618033265, phi_k_sw: -1.3304169035328142, phi_a_st: -3.1978041266159276, phi_a_sw: 0.6828314184623041, dphi_a_st: -0.37834915939397357, DS: -0.4007548698118596, bias: -0.1962932244069052}
      swing_ankle: {phi_il: 0.2406100260447551, phi_k_st: 0.12195183276533213, phi_k_sw: -0.30683648366840555, phi_a_sw: -0.35657209298479675, dphi_t_st: -0.23737274761673702, dphi_a_sw: -0.22702620172058424, DS: -0.08831886939743694, bias: -0.16703759645878763}
    init:
      upper_body: {phi_b: -0.09198267027427193, phi_il: 0.10913849491111681, phi_k_st: -0.005948124259186775, phi_k_sw: -0.05514780323777853, phi_a_sw: 0.2490752089847881, dphi_b: -0.3106569178858156, dphi_k_sw: 0.25123921964947826, dphi_a_st: 0.19666245965533044, DS: 0.0011437015279547238, bias: 0.12186291353447412}
      inter_leg: {phi_t_st: -0.055977883632251826, phi_il: 0.17355795054836465, phi_k_st: -0.32568129215283775, phi_k_sw: 0.003340232206166738, phi_a_sw: -0.021055805591821568, dphi_b: -0.19728135594599513, dphi_t_st: 0.3314061155731175, dphi_il: 0.2003037977498487, bias: 0.44524610972521433}
      stance_knee: {phi_k_st: 0.09381610630902626, dphi_k_st: 0.1867118631348922, DS: 0.34499842770517414, bias: 0.2998561510570994}
      swing_knee: {phi_k_st: 0.10888883151858698, phi_k_sw: -0.07426996532175799, phi_a_sw: 0.02931547604701139, dphi_t_st: 0.11992186636004228, dphi_il: -0.18732709631772718, dphi_k_sw: -0.3997124995069335, DS: -0.05273212906472631, bias: -0.33692531100315026}
      stance_ankle: {phi_k_st: 0.05986378850801117, phi_k_sw: 0.3519881662654668, phi_a_st: 0.6414591967756691, phi_a_sw: -0.0600288486591737, dphi_a_st: -0.5922927749582233, DS: -0.320898313213658, bias: 0.36935988180174506}
      swing_ankle: {phi_il: 0.21920246934122375, phi_k_st: 0.1204317101500532, phi_k_sw: -0.0995672565716568, phi_a_sw: 0.07716872736851589, dphi_t_st: 0.05254674604174382, dphi_a_sw: -0.32785845278335185, DS: 0.18386414322729563, bias: -0.048244100800754}

- generation: 4471
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2753550567916964
    learning_rates: {upper_body: 0.8739888677630959, inter_leg: 0.3608007084483646, stance_knee: 0.8642534800733053, swing_knee: 0.36105207918161913, stance_ankle: 0.6549482893720964, swing_ankle: 0.10480666107399061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6204273330372128, phi_il: -0.5709808424970331, phi_k_st: -0.3892947026218695, phi_k_sw: -0.2779727081867372, phi_a_sw: 0.18715525446259057, dphi_b: 1.8580800651655383, dphi_k_sw: 0.9169621574450678, dphi_a_st: 0.29063112145189185, DS: -0.19034352166940002, bias: 0.5582015219609274}
      inter_leg: {phi_t_st: -0.6646988179846555, phi_il: -1.8378083791830486, phi_k_st: -0.22056382014562173, phi_k_sw: -0.3108265883250302, phi_a_sw: 0.38723605031868763, dphi_b: 0.5481103138130413, dphi_t_st: -0.4378016809501638, dphi_il: -1.6676076172130019, bias: 1.0228128263892582}
      stance_knee: {phi_k_st: -2.1973970250071027, dphi_k_st: -2.520417815737773, DS: -0.12526307862150957, bias: 2.1018103398867933}
      swing_knee: {phi_k_st: -0.12282999079864079, phi_k_sw: 0.022796377343282624, phi_a_sw: 0.23717247030203722, dphi_t_st: -0.2736043564715747, dphi_il: -0.28145285705258305, dphi_k_sw: -0.48973206739510894, DS: 0.1258142245338343, bias: 0.0936856771095724}
      stance_ankle: {phi_k_st: 0.308197528371906, phi_k_sw: -1.3240960523254348, phi_a_st: -3.218820893109177, phi_a_sw: 0.6781652694907766, dphi_a_st: -0.3880239310975941, DS: -0.4077012655156011, bias: -0.197157463058915}
      swing_ankle: {phi_il: 0.23492712921452502, phi_k_st: 0.12423376930162996, phi_k_sw: -0.3057768182333983, phi_a_sw: -0.35885908604516276, dphi_t_st: -0.23675233867608667, dphi_a_sw: -0.226656349052643, DS: -0.09780381903981232, bias: -0.16332377052572578}
    init:
      upper_body: {phi_b: -0.0881513024325931, phi_il: 0.14501689962621356, phi_k_st: -0.023589311665734518, phi_k_sw: -0.03315545049081042, phi_a_sw: 0.2500435542941823, dphi_b: -0.28717319817886033, dphi_k_sw: 0.28707457426226574, dphi_a_st: 0.14566255463363273, DS: -0.020936317989247548, bias: 0.14186412373219107}
      inter_leg: {phi_t_st: -0.05594219566899078, phi_il: 0.17023569904961414, phi_k_st: -0.3204503825034336, phi_k_sw: 0.007241810378879012, phi_a_sw: -0.018054369207222302, dphi_b: -0.19060832117339954, dphi_t_st: 0.3326851963308274, dphi_il: 0.19722583400223268, bias: 0.45121830629438164}
      stance_knee: {phi_k_st: 0.09244306406397572, dphi_k_st: 0.18591573450050564, DS: 0.35202269196646246, bias: 0.3115797293997358}
      swing_knee: {phi_k_st: 0.1147730250268813, phi_k_sw: -0.08272611482149202, phi_a_sw: 0.025219880994934486, dphi_t_st: 0.11703684969480826, dphi_il: -0.18514763992404587, dphi_k_sw: -0.409442520764114, DS: -0.06805951016310628, bias: -0.30451200759426944}
      stance_ankle: {phi_k_st: 0.055961574250180966, phi_k_sw: 0.32301147296133625, phi_a_st: 0.6530592661186377, phi_a_sw: -0.08096939930778778, dphi_a_st: -0.5995161593979598, DS: -0.31261985155410754, bias: 0.34614844741520473}
      swing_ankle: {phi_il: 0.221201269343389, phi_k_st: 0.11752693597264177, phi_k_sw: -0.1016608072392845, phi_a_sw: 0.08113095217050567, dphi_t_st: 0.04914951019261468, dphi_a_sw: -0.3257241628440142, DS: 0.18942382782966205, bias: -0.04621763105861046}

- generation: 4472
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.4263659170973492
    learning_rates: {upper_body: 0.8664253905837134, inter_leg: 0.35592167164045263, stance_knee: 0.8586339128849829, swing_knee: 0.3587552607396033, stance_ankle: 0.6560009146280626, swing_ankle: 0.11778294018376485}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6131783482385882, phi_il: -0.5752546592765067, phi_k_st: -0.3996332985717271, phi_k_sw: -0.29945794015047045, phi_a_sw: 0.17498888794536005, dphi_b: 1.8560659076721893, dphi_k_sw: 0.9057323796407443, dphi_a_st: 0.2862394584179088, DS: -0.18722110055455404, bias: 0.5646752508175408}
      inter_leg: {phi_t_st: -0.661771069973182, phi_il: -1.837775499197251, phi_k_st: -0.22200939965727018, phi_k_sw: -0.3146268052366034, phi_a_sw: 0.38762256215153035, dphi_b: 0.5460610445309619, dphi_t_st: -0.44680882899146857, dphi_il: -1.6582218363025565, bias: 1.0395935349168917}
      stance_knee: {phi_k_st: -2.1847078095709334, dphi_k_st: -2.5144306396074816, DS: -0.11006733309474132, bias: 2.1032558885552244}
      swing_knee: {phi_k_st: -0.1249666875036315, phi_k_sw: 0.02268579815255653, phi_a_sw: 0.23746721447486044, dphi_t_st: -0.28318611282907574, dphi_il: -0.2806470178168304, dphi_k_sw: -0.4922464955777524, DS: 0.12496585795717453, bias: 0.09381290655816679}
      stance_ankle: {phi_k_st: 0.31529726848639994, phi_k_sw: -1.3217023905760594, phi_a_st: -3.218318670203831, phi_a_sw: 0.6820250211012614, dphi_a_st: -0.38936437427130705, DS: -0.4031936183923906, bias: -0.20191023736578592}
      swing_ankle: {phi_il: 0.2423934612972349, phi_k_st: 0.12384049766771295, phi_k_sw: -0.3071103723181396, phi_a_sw: -0.3588322916593161, dphi_t_st: -0.23523489381045745, dphi_a_sw: -0.22573534223548655, DS: -0.08900324987318564, bias: -0.16358288170031773}
    init:
      upper_body: {phi_b: -0.08704874915845066, phi_il: 0.14222935367049877, phi_k_st: -0.029606636453997203, phi_k_sw: -0.004957689884464745, phi_a_sw: 0.243942929273862, dphi_b: -0.2861485567986624, dphi_k_sw: 0.2835389634175036, dphi_a_st: 0.1508558024578819, DS: -0.02858830404009, bias: 0.13764041679469133}
      inter_leg: {phi_t_st: -0.05891430079509681, phi_il: 0.16990020084090088, phi_k_st: -0.31826047026579746, phi_k_sw: 0.006449226831332798, phi_a_sw: -0.019207524944719064, dphi_b: -0.1943290124290893, dphi_t_st: 0.3532152730121353, dphi_il: 0.1983399483616622, bias: 0.44531539002632703}
      stance_knee: {phi_k_st: 0.22435762021718175, dphi_k_st: 0.18379446384908266, DS: 0.35178875777781177, bias: 0.3142720813065288}
      swing_knee: {phi_k_st: 0.10954897515228885, phi_k_sw: -0.08291478674120431, phi_a_sw: 0.02357385692677951, dphi_t_st: 0.09338777683410203, dphi_il: -0.18263604800521666, dphi_k_sw: -0.4095258391958204, DS: -0.06879588407903495, bias: -0.3065231556220307}
      stance_ankle: {phi_k_st: 0.03139253276120636, phi_k_sw: 0.31647597548025763, phi_a_st: 0.6616344282720974, phi_a_sw: -0.08583938980103126, dphi_a_st: -0.5993340032060214, DS: -0.31721409260519057, bias: 0.34402605689627774}
      swing_ankle: {phi_il: 0.22167750724198998, phi_k_st: 0.1170021202525643, phi_k_sw: -0.101419419858714, phi_a_sw: 0.08141674066168317, dphi_t_st: 0.044069716712995595, dphi_a_sw: -0.325314405026167, DS: 0.1842058757228481, bias: -0.04560616285407525}

- generation: 4473
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.36155737376914693
    learning_rates: {upper_body: 0.9670720966375386, inter_leg: 0.35295656677305115, stance_knee: 0.8679918398071127, swing_knee: 0.34452996345362596, stance_ankle: 0.647030023320421, swing_ankle: 0.11950487552203312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.616088136382858, phi_il: -0.6173026016238388, phi_k_st: -0.3812787449587607, phi_k_sw: -0.30856702324347257, phi_a_sw: 0.21112225961235756, dphi_b: 1.843810540626692, dphi_k_sw: 0.8893186894478831, dphi_a_st: 0.25646845339892177, DS: -0.1943256005795589, bias: 0.5517516007717606}
      inter_leg: {phi_t_st: -0.6601795790633918, phi_il: -1.832992628384059, phi_k_st: -0.21120724957972045, phi_k_sw: -0.31628652862151196, phi_a_sw: 0.3937792262323662, dphi_b: 0.5402690009979384, dphi_t_st: -0.43336952126229233, dphi_il: -1.6657072137340292, bias: 1.0214912391213964}
      stance_knee: {phi_k_st: -2.204384836402363, dphi_k_st: -2.4528663230105945, DS: -0.10539296990115381, bias: 2.092591264973212}
      swing_knee: {phi_k_st: -0.12094421109560263, phi_k_sw: 0.02386567435893231, phi_a_sw: 0.23347789427463211, dphi_t_st: -0.2837246782465435, dphi_il: -0.27484115812437054, dphi_k_sw: -0.48663986714709045, DS: 0.10230205322993736, bias: 0.07802236905179191}
      stance_ankle: {phi_k_st: 0.3089090084859735, phi_k_sw: -1.3218890535912733, phi_a_st: -3.195891494076907, phi_a_sw: 0.6935360937552227, dphi_a_st: -0.3920612707934635, DS: -0.40507638502416127, bias: -0.22839284281902006}
      swing_ankle: {phi_il: 0.23766184889316008, phi_k_st: 0.12200393407920311, phi_k_sw: -0.3083328535896554, phi_a_sw: -0.3552268983968565, dphi_t_st: -0.2362300888906673, dphi_a_sw: -0.22913658264845382, DS: -0.08505979083790996, bias: -0.1678804534873773}
    init:
      upper_body: {phi_b: -0.1297852693774624, phi_il: 0.14562547545839913, phi_k_st: 0.016662175693082083, phi_k_sw: -0.012523096585890021, phi_a_sw: 0.25576426941799774, dphi_b: -0.30018958738252277, dphi_k_sw: 0.2689048474893242, dphi_a_st: 0.198347222324351, DS: 0.013294248429629762, bias: 0.135495998928838}
      inter_leg: {phi_t_st: -0.05820614147014544, phi_il: 0.172840170394985, phi_k_st: -0.3305433040300029, phi_k_sw: 0.005424773456016157, phi_a_sw: -0.016159253756949626, dphi_b: -0.19555731227207906, dphi_t_st: 0.328022099152316, dphi_il: 0.20237275532382346, bias: 0.45556597220935896}
      stance_knee: {phi_k_st: 0.19491897531230065, dphi_k_st: 0.23480928621788247, DS: 0.3709820591081776, bias: 0.3146637379904249}
      swing_knee: {phi_k_st: 0.11170928347720539, phi_k_sw: -0.06794194722124221, phi_a_sw: 0.03659999506534966, dphi_t_st: 0.09343528367152772, dphi_il: -0.19844783795314444, dphi_k_sw: -0.40754813374067467, DS: -0.052701929381871904, bias: -0.33002839786102955}
      stance_ankle: {phi_k_st: 0.03677021745716263, phi_k_sw: 0.3414761262336907, phi_a_st: 0.6236447895610034, phi_a_sw: -0.06282673492839652, dphi_a_st: -0.5851981774679744, DS: -0.32377153957304144, bias: 0.35574989238277993}
      swing_ankle: {phi_il: 0.21949624801348458, phi_k_st: 0.1196096811783772, phi_k_sw: -0.10160532197603453, phi_a_sw: 0.07930988534626884, dphi_t_st: 0.04934584729467488, dphi_a_sw: -0.3299797301507105, DS: 0.18401861268656133, bias: -0.048199053546226264}

- generation: 4474
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3697605919937382
    learning_rates: {upper_body: 0.9636655192709761, inter_leg: 0.3613737600083283, stance_knee: 0.8716756581894444, swing_knee: 0.3477641824981008, stance_ankle: 0.6495270383698454, swing_ankle: 0.10596916324637515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6116367019936255, phi_il: -0.5968690624360153, phi_k_st: -0.38428900241511016, phi_k_sw: -0.30298139334635726, phi_a_sw: 0.22252085065837038, dphi_b: 1.8504889558419813, dphi_k_sw: 0.8687789721513289, dphi_a_st: 0.25056524460632, DS: -0.1959342783820889, bias: 0.5704680531102904}
      inter_leg: {phi_t_st: -0.6630595275880132, phi_il: -1.8293317043171273, phi_k_st: -0.21162618682432985, phi_k_sw: -0.3131650881723623, phi_a_sw: 0.3961251507258613, dphi_b: 0.5399917874753987, dphi_t_st: -0.4433619878731842, dphi_il: -1.6698110218362385, bias: 1.026883806765291}
      stance_knee: {phi_k_st: -2.2001122814201652, dphi_k_st: -2.5299242194674942, DS: -0.10699422054034667, bias: 2.100825193799899}
      swing_knee: {phi_k_st: -0.11961655982575181, phi_k_sw: 0.027273260179325513, phi_a_sw: 0.23784229586091518, dphi_t_st: -0.2798850655656781, dphi_il: -0.2759227660165576, dphi_k_sw: -0.49786414937467227, DS: 0.10676958092099031, bias: 0.08707671548920153}
      stance_ankle: {phi_k_st: 0.31481057510326854, phi_k_sw: -1.3288694226933842, phi_a_st: -3.1836474713264766, phi_a_sw: 0.6982118798340269, dphi_a_st: -0.38947288220590914, DS: -0.40524628651833133, bias: -0.234180148600319}
      swing_ankle: {phi_il: 0.2454289156228405, phi_k_st: 0.12158298692010239, phi_k_sw: -0.3092664234862539, phi_a_sw: -0.35452374104050577, dphi_t_st: -0.23557849699223643, dphi_a_sw: -0.22863913136827835, DS: -0.08588277317883554, bias: -0.16852429712566994}
    init:
      upper_body: {phi_b: -0.1327022708500717, phi_il: 0.14951241681862698, phi_k_st: 0.007502122079375587, phi_k_sw: -0.009237317522362301, phi_a_sw: 0.25382084823031204, dphi_b: -0.2959197009375235, dphi_k_sw: 0.24909349857939422, dphi_a_st: 0.14812752515766325, DS: 0.013389903053993077, bias: 0.12540211508832347}
      inter_leg: {phi_t_st: -0.05674108530334397, phi_il: 0.1698693474093068, phi_k_st: -0.3254006654369045, phi_k_sw: 0.009570127349794918, phi_a_sw: -0.0075821070708088755, dphi_b: -0.18697507486205098, dphi_t_st: 0.35585788010033076, dphi_il: 0.20368372631572093, bias: 0.44839437032763707}
      stance_knee: {phi_k_st: 0.19575495342578636, dphi_k_st: 0.16767020882586808, DS: 0.3785805338076979, bias: 0.317383058269721}
      swing_knee: {phi_k_st: 0.11402017104588119, phi_k_sw: -0.06850447612422533, phi_a_sw: 0.02604866424536685, dphi_t_st: 0.11114573714494347, dphi_il: -0.19509206940551968, dphi_k_sw: -0.4038134574934798, DS: -0.04550394234976639, bias: -0.33356047859907384}
      stance_ankle: {phi_k_st: 0.052257720229613745, phi_k_sw: 0.33775079072959674, phi_a_st: 0.6391332120931597, phi_a_sw: -0.06370582243279352, dphi_a_st: -0.5944768355627211, DS: -0.3271480483820253, bias: 0.35635446732431036}
      swing_ankle: {phi_il: 0.21866836388387403, phi_k_st: 0.11989010008663947, phi_k_sw: -0.10163734793263016, phi_a_sw: 0.0795584619104222, dphi_t_st: 0.04965223176138555, dphi_a_sw: -0.32929565132652205, DS: 0.18441490843586097, bias: -0.04752651068500861}

- generation: 4475
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3497939063495076
    learning_rates: {upper_body: 0.8699194215959981, inter_leg: 0.3621166936880698, stance_knee: 0.8588450795815814, swing_knee: 0.3415285413488376, stance_ankle: 0.6414452111438892, swing_ankle: 0.10546197847346549}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6205288332906471, phi_il: -0.5730024214805929, phi_k_st: -0.39442161302440193, phi_k_sw: -0.28937937623941107, phi_a_sw: 0.21316588106912662, dphi_b: 1.8387373474251196, dphi_k_sw: 0.9501651580844106, dphi_a_st: 0.2594963643874088, DS: -0.18596755114920102, bias: 0.5621087324114311}
      inter_leg: {phi_t_st: -0.6574443389520359, phi_il: -1.8255080786562408, phi_k_st: -0.2188845030931444, phi_k_sw: -0.3138770119881647, phi_a_sw: 0.38749544451424595, dphi_b: 0.5413037362882779, dphi_t_st: -0.44559099128395074, dphi_il: -1.660253013617215, bias: 1.0362969489350842}
      stance_knee: {phi_k_st: -2.186650667793463, dphi_k_st: -2.5497333847800947, DS: -0.11655604100169893, bias: 2.108468143511892}
      swing_knee: {phi_k_st: -0.11945586663638219, phi_k_sw: 0.015094930189005037, phi_a_sw: 0.23221535802180035, dphi_t_st: -0.2763648101586714, dphi_il: -0.28680924957688, dphi_k_sw: -0.5091913976444586, DS: 0.11026414066145067, bias: 0.08515712424130822}
      stance_ankle: {phi_k_st: 0.2972583096611338, phi_k_sw: -1.316136668661422, phi_a_st: -3.228179963319715, phi_a_sw: 0.6988412127600826, dphi_a_st: -0.37948361788020013, DS: -0.41859654235274946, bias: -0.20150794212379555}
      swing_ankle: {phi_il: 0.2421795159993661, phi_k_st: 0.12371816355095112, phi_k_sw: -0.30510182441973116, phi_a_sw: -0.35659541211953183, dphi_t_st: -0.2364098753679532, dphi_a_sw: -0.22604582834949294, DS: -0.08792244892688252, bias: -0.16515138716761785}
    init:
      upper_body: {phi_b: -0.0979765291289951, phi_il: 0.14754503182764955, phi_k_st: -0.006662179903012771, phi_k_sw: -0.005040078635777072, phi_a_sw: 0.2527497756414067, dphi_b: -0.30223105623545043, dphi_k_sw: 0.2584592035865984, dphi_a_st: 0.18350538448657863, DS: -0.024401997432589004, bias: 0.1354673016185861}
      inter_leg: {phi_t_st: -0.06627375623091096, phi_il: 0.2092514000271092, phi_k_st: -0.32079428887141465, phi_k_sw: 0.007611852189558749, phi_a_sw: -0.01781822758864912, dphi_b: -0.1916256969311396, dphi_t_st: 0.33139952774081527, dphi_il: 0.19720763340557126, bias: 0.44032408789560484}
      stance_knee: {phi_k_st: 0.20974024231376318, dphi_k_st: 0.19040725642853823, DS: 0.3529623615919491, bias: 0.3183280017159751}
      swing_knee: {phi_k_st: 0.11099873037506346, phi_k_sw: -0.0773180081464779, phi_a_sw: 0.031134178991522897, dphi_t_st: 0.12209845138538904, dphi_il: -0.17532421417213992, dphi_k_sw: -0.4048331567366321, DS: -0.05271785752539641, bias: -0.33123900494480013}
      stance_ankle: {phi_k_st: 0.05983061212984889, phi_k_sw: 0.3232058637136703, phi_a_st: 0.6622459783531006, phi_a_sw: -0.050648904122866635, dphi_a_st: -0.5824190274706798, DS: -0.3184095541394231, bias: 0.34430294092720437}
      swing_ankle: {phi_il: 0.22066221904513156, phi_k_st: 0.11986651585879919, phi_k_sw: -0.10230802718004389, phi_a_sw: 0.07921871193149192, dphi_t_st: 0.04675848205641299, dphi_a_sw: -0.3274556078432372, DS: 0.184066414783155, bias: -0.04746695183248821}

- generation: 4476
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3007312633223218
    learning_rates: {upper_body: 0.9715867822517351, inter_leg: 0.3725411195268527, stance_knee: 0.8677024736369121, swing_knee: 0.3440860290062993, stance_ankle: 0.6727460778523666, swing_ankle: 0.10439210712214068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.653762850210809, phi_il: -0.608963246447808, phi_k_st: -0.37927413728828013, phi_k_sw: -0.31649596458331036, phi_a_sw: 0.21645196684041013, dphi_b: 1.8164682303534572, dphi_k_sw: 0.8973062383169245, dphi_a_st: 0.2527709500536825, DS: -0.19580173429839742, bias: 0.5583745228987766}
      inter_leg: {phi_t_st: -0.6634006603227858, phi_il: -1.8396511514721914, phi_k_st: -0.21745853699031414, phi_k_sw: -0.31515769375927327, phi_a_sw: 0.38675532638917526, dphi_b: 0.5498314430661856, dphi_t_st: -0.4468293564719133, dphi_il: -1.666577275607179, bias: 1.0240138385409348}
      stance_knee: {phi_k_st: -2.2041694090334008, dphi_k_st: -2.5115370609793497, DS: -0.10872032002321333, bias: 2.084809600249789}
      swing_knee: {phi_k_st: -0.12267939352303031, phi_k_sw: 0.025410402107335153, phi_a_sw: 0.23589400702061894, dphi_t_st: -0.28791131566552797, dphi_il: -0.27824826443424416, dphi_k_sw: -0.4961767671001147, DS: 0.12484436032203196, bias: 0.09241764915945228}
      stance_ankle: {phi_k_st: 0.32379116839009026, phi_k_sw: -1.3248531581015173, phi_a_st: -3.2281969066399805, phi_a_sw: 0.6802572821360086, dphi_a_st: -0.384027877816376, DS: -0.4128398314797655, bias: -0.19808795057852563}
      swing_ankle: {phi_il: 0.23855760561697287, phi_k_st: 0.12400858541471523, phi_k_sw: -0.30527572680626375, phi_a_sw: -0.35428011913254986, dphi_t_st: -0.23699990437219895, dphi_a_sw: -0.22801392540631402, DS: -0.08497841274611723, bias: -0.1646911943327626}
    init:
      upper_body: {phi_b: -0.0889165920911691, phi_il: 0.14140313211206137, phi_k_st: -0.003271494431002488, phi_k_sw: -0.007419937221943049, phi_a_sw: 0.25675815754899456, dphi_b: -0.31403866890719895, dphi_k_sw: 0.28588737934003605, dphi_a_st: 0.1763239501751038, DS: 0.007457395529650559, bias: 0.13596129808450141}
      inter_leg: {phi_t_st: -0.059602615733957434, phi_il: 0.20947927968587005, phi_k_st: -0.30958156132589254, phi_k_sw: 0.006102139082954953, phi_a_sw: -0.019736865823467793, dphi_b: -0.19522546604938018, dphi_t_st: 0.35774696067745426, dphi_il: 0.19821887685995554, bias: 0.46695467787980555}
      stance_knee: {phi_k_st: 0.1943498557863593, dphi_k_st: 0.18455390644689076, DS: 0.3542031170183791, bias: 0.29214460163140155}
      swing_knee: {phi_k_st: 0.1022506900368494, phi_k_sw: -0.08624506441309318, phi_a_sw: 0.041437433599981775, dphi_t_st: 0.09595893851836301, dphi_il: -0.17788454340052962, dphi_k_sw: -0.41299885758917687, DS: -0.06765480724651646, bias: -0.31020112120856025}
      stance_ankle: {phi_k_st: 0.03536010046281288, phi_k_sw: 0.3263957504513108, phi_a_st: 0.6654862061624718, phi_a_sw: -0.09203229288723763, dphi_a_st: -0.6097609002807979, DS: -0.3231966853384817, bias: 0.3445823349178533}
      swing_ankle: {phi_il: 0.2192323046298359, phi_k_st: 0.11857893907175338, phi_k_sw: -0.10078192391629581, phi_a_sw: 0.07973812734561941, dphi_t_st: 0.049485339244833094, dphi_a_sw: -0.3301026945304032, DS: 0.1836349129995536, bias: -0.0455841770054567}

