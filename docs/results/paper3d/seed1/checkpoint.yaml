lrwalk_checkpoint: 1
config_hash: 5db4d6061de250bf
config_file_hash: 56a7db63b0c1822b
run_seed: 1
stage: 1
stage_generation: 224
generation: 724
evaluations: 108600
generation_rows: 724
stage_started: true
elite_fitness: [79.71881470369524, 80.15453111876496, 78.78000583158898, 80.25205634670311, 78.43298574631933, 79.66745726425769, 78.83158845435973, 78.95889196202734, 78.89435441209338, 79.14410756245613, 78.48503745316894, 79.52023917681089, 79.14555784651866, 81.01887131386326, 79.73755868340662, 80.8140001894188, 78.61966339421092, 79.99528070686749, 79.85577569457199, 78.88062176829985, 80.20644930885744, 79.80494371364016, 80.5516442277291, 78.98523179791434, 78.98721966573547, 79.1616551708599, 79.51994879406848, 81.92054267598247, 79.52127658233822, 79.90105691528943, 79.97065320227199, 80.25283855728334, 79.94779423828943, 81.26969847864265, 80.60980006314404, 79.98871412071287, 81.09510751323384, 80.23424059686394, 80.28848903515265, 82.9217476773087, 80.00517686331258, 80.82636513251532, 81.22152964992983, 79.79177416107474, 81.82654932477725, 82.36177900171998, 79.01064722887928, 79.49769715007898, 78.92523876868341, 78.72971474671962, 80.08730247616604, 81.33866701187301, 80.80424080880621, 81.59635535489511, 79.84346920137175, 80.2307805642507, 79.8379248799657, 78.77393566828678, 80.30506415407953, 78.55563173700571, 79.9797847445465, 79.36557222280017, 79.95897228423676, 80.72267339458658, 81.10494430992696, 80.6711062978576, 79.99757527179585, 78.5375453093476, 80.06883940823566, 78.85004995862973, 78.93665288627598, 80.42527382510201, 78.8476516340935, 79.32336833566524, 81.48275169031281, 79.94108730328057, 79.02064020548715, 79.53615048582921, 78.626010205142, 79.56718404354194, 79.18788062458296, 78.51265036028049, 78.17492799121473, 78.39219735368636, 80.00404662766697, 80.92241136226866, 80.53473244960644, 79.8500997915494, 78.88785510498742, 79.62131444283536, 79.13903647190689, 78.3058032460234, 78.16281183738674, 79.98167537841583, 79.23529681796717, 79.70746571827875, 78.72046853143156, 78.74611433014361, 79.82010964696244, 79.2118997612861, 77.703644538039, 78.32935171672153, 77.65964165958606, 78.45982314143404, 78.31691457042452, 79.38413594888983, 78.97363380632362, 79.23433007566007, 78.29763286124165, 80.08395596527059, 78.74702851023103, 80.17625942915922, 80.93816888728055, 80.36472859560378, 80.32119418480787, 79.12234017059751, 78.61089824630808, 79.5036332771116, 79.37656404315038, 78.29720620022391, 77.5127032730278, 77.77504408278558, 78.76196500250578, 76.54179534736993, 78.51732553419167, 78.81319063703725, 78.33116203972452, 79.76676321068942, 77.70830811840186, 78.9663827571088, 80.4664625062201, 80.89576637055723, 79.44248953791826, 79.87931494034034, 79.63217857739872, 76.93756316875925, 77.7928339928281, 81.67457565700606, 78.45677873520489, 79.07479599805511, 80.05843896223091, 79.12114869419821, 78.84492439446916, 78.06810260749675, 77.83188158257109, 81.78575345222595, 78.0508741191838, 77.66633400047745, 79.48801705299933, 79.69853618834446, 79.55446714565412, 81.64376685999746, 80.7279878271961, 81.02391445325296, 79.91544719455821, 79.85195884877642, 79.04256112872056, 79.3386777618844, 80.59513451231156, 79.08065935047887, 81.53993275488976, 78.93864002716768, 79.3064473240852, 80.24895094680502, 78.40123766294442, 79.25965017159363, 78.01648896929677, 79.23195416070165, 78.54548272529708, 79.24809410326482, 78.78874428907929, 79.03530905768466, 79.84209097931, 78.82990687737791, 79.37042553200111, 80.05193711343149, 79.8682828389651, 79.06678259506491, 80.41740810717445, 77.89269416361451, 81.12513585031324, 80.70794368916637, 77.22877840328336, 81.83638235412134, 81.45270309763428, 79.47154979810516, 78.79094660027152, 79.27831648726996, 79.38346289993918, 80.34305732640834, 80.6721556433226, 79.4176494355412, 80.20852329244825, 79.85946921857396, 80.21185325831355, 78.86417926969726, 79.13040724180956, 78.65534817888357, 79.53809974429959, 78.64866561405503, 79.47672601659563, 79.30101185055116, 79.15811346056263, 77.89757644955115, 79.18914811600492, 77.22887060393074, 79.50658118936222, 78.92513440272961, 79.60395049199359, 77.95372742259902, 79.17359362857071, 78.76788024832942, 80.26079621824017, 79.41002321289282, 78.40648279993863, 78.40644146386622, 77.67665098001596, 78.64153562112381, 80.4028900383522, 78.62840453836961, 77.76581229692277, 77.83482338018052, 78.95927573852279, 78.66904731070376]
previous_elite_fitness: [74.52721545681207, 74.1203385838553, 75.04396232075368, 73.63802379185377, 72.46914564615585, 72.80832117250733, 71.70882564914483, 73.85189358329653, 73.62302880249854, 73.4207271250586, 72.95392556352401, 75.67078536932588, 76.07362419084018, 74.27467493329095, 75.12015139599349, 74.91665578338777, 76.61286297726573, 78.07978306033968, 75.26065237421209, 77.32538316122115, 75.74982030649733, 76.59297993651349, 77.99287682062212, 78.30297845083017, 76.66069006073171, 77.35125593258803, 77.66003473060304, 77.26025508964939, 78.03378621234963, 77.08391337210176, 77.94781611803586, 78.65884762264469, 77.78782895582614, 78.10550440653802, 78.16920536615699, 76.57767595921919, 79.17999402334044, 79.39894391453763, 78.08078466143876, 78.82927771367551, 78.1866741518756, 77.545236710103, 78.40729785066358, 78.32771960290161, 78.3686345498795, 78.86539803502882, 79.17665031719186, 80.92835765851424, 78.91161379769368, 78.85934052492591]
elite_generation: [674, 675, 676, 677, 678, 679, 680, 681, 682, 683, 684, 685, 686, 687, 688, 689, 690, 691, 692, 693, 694, 695, 696, 697, 698, 699, 700, 701, 702, 703, 704, 705, 706, 707, 708, 709, 710, 711, 712, 713, 714, 715, 716, 717, 718, 719, 720, 721, 722, 723]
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
    learning_rates: {upper_body: 0.9382689544375367, inter_leg: 0.978792713539324, stance_knee: 0.8993761272383929, swing_knee: 0.9093945427992215, stance_ankle: 1.0349445849631518, swing_ankle: 0.9694450165545766, hip_adduction: 0.9772704347956868}
    pd_gains:
      upper_body: {kp: 36.94311080299767, kd: 1.172974995257917}
      inter_leg: {kp: 28.15684119885493, kd: 0.21064495900872848}
      stance_knee: {kp: 39.61330945369314, kd: 1.2682984744911616}
      swing_knee: {kp: 2.7766122574614527, kd: 0.05279165181536121}
      stance_ankle: {kp: 34.38138984114636, kd: 0.3983341077746169}
      swing_ankle: {kp: 6.813842243990721, kd: 0.3004941432414612}
      hip_adduction: {kp: 15.321477437217379, kd: 1.0782098452102429}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09278908654124021, phi_a_st: -0.4900658344179148, dphi_b: -0.074296277579698, dphi_k_st: 0.16778532840984103, dphi_k_sw: 0.01718018492280605, dphi_a_st: 0.07374891677416621, bias: -0.4568128702610195}
      inter_leg: {phi_t_st: 0.1439262066613063, phi_il: 0.05623368851699536, phi_k_st: 0.04440437399240834, phi_k_sw: -0.15189987601309332, phi_a_st: 0.21575570328054958, dphi_il: -0.35644403490953275, bias: 0.6171379678178954}
      stance_knee: {phi_k_st: -0.12139562003491144, dphi_k_st: 0.24442275780721398, bias: 0.10924136205068977}
      swing_knee: {phi_k_sw: 0.21572614052473907, dphi_k_sw: 0.06521318091983365, bias: -0.253985088076518}
      stance_ankle: {phi_b: -0.06704525710641113, phi_k_st: -0.01133381946142102, phi_a_st: 0.16398103559311092, phi_a_sw: 0.046600301718994167, dphi_t_st: 0.03257911327191612, dphi_il: -0.019405024158443723, dphi_k_st: -0.07212712390673423, dphi_a_st: 0.024886688579257264, dphi_a_sw: 0.010198722052970753, bias: -0.5358131836089437}
      swing_ankle: {phi_a_sw: -0.05197731335374551, dphi_a_sw: -0.15920255055134241, bias: 0.03116949129496046}
      hip_adduction: {phi_a_st: 0.2962341132981884, dphi_a_st: -0.09254150485196558, phi_roll: 0.079368365571991, phi_yaw: -0.08480328454369682, phi_add: 0.20157014475140597, dphi_roll: 0.20460237761595473, dphi_yaw: 0.07372804793375032, dphi_add: -0.08298323670846572, bias: 0.19037361956058077}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382689544375367, inter_leg: 0.978792713539324, stance_knee: 0.8993761272383929, swing_knee: 0.9038929806730902, stance_ankle: 1.0349445849631518, swing_ankle: 0.9694450165545766, hip_adduction: 0.9772704347956868}
    pd_gains:
      upper_body: {kp: 36.94311080299767, kd: 1.1716888093211784}
      inter_leg: {kp: 28.141343327184686, kd: 0.25153256442309085}
      stance_knee: {kp: 39.61330945369314, kd: 1.3129705405642358}
      swing_knee: {kp: 2.81510645955757, kd: 0.05279165181536121}
      stance_ankle: {kp: 34.38138984114636, kd: 0.41332424536072465}
      swing_ankle: {kp: 6.813842243990721, kd: 0.2904065471982047}
      hip_adduction: {kp: 15.321477437217379, kd: 1.0744892323163882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10133292337161091, phi_a_st: -0.4900658344179148, dphi_b: -0.07009800979463907, dphi_k_st: 0.16778532840984103, dphi_k_sw: 0.01718018492280605, dphi_a_st: 0.07374891677416621, bias: -0.4793555847822346}
      inter_leg: {phi_t_st: 0.1411535672713382, phi_il: 0.05843710588014736, phi_k_st: 0.04440437399240834, phi_k_sw: -0.12694820019696276, phi_a_st: 0.21872433083693055, dphi_il: -0.34954238903952023, bias: 0.6099440445686899}
      stance_knee: {phi_k_st: -0.10683762954316597, dphi_k_st: 0.24442275780721398, bias: 0.10924136205068977}
      swing_knee: {phi_k_sw: 0.21572614052473907, dphi_k_sw: 0.06521318091983365, bias: -0.21978857576243072}
      stance_ankle: {phi_b: -0.06704525710641113, phi_k_st: -0.01133381946142102, phi_a_st: 0.16398103559311092, phi_a_sw: 0.046600301718994167, dphi_t_st: 0.020099317424525295, dphi_il: -0.050065629453550385, dphi_k_st: -0.05892597630426081, dphi_a_st: 0.02743073942347198, dphi_a_sw: 0.010198722052970753, bias: -0.5355418748634153}
      swing_ankle: {phi_a_sw: -0.05197731335374551, dphi_a_sw: -0.15920255055134241, bias: 0.04275035807183435}
      hip_adduction: {phi_a_st: 0.32472111067424214, dphi_a_st: -0.09254150485196558, phi_roll: 0.09146752973976316, phi_yaw: -0.09107144003688718, phi_add: 0.21682075904540626, dphi_roll: 0.20460237761595473, dphi_yaw: 0.08715921271234849, dphi_add: -0.09418182814130394, bias: 0.1971873017589558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280710245575486, inter_leg: 0.9580532671640087, stance_knee: 0.9120612448013659, swing_knee: 0.9230773635873251, stance_ankle: 1.0358758583451946, swing_ankle: 0.9665727352265093, hip_adduction: 0.9874464541018708}
    pd_gains:
      upper_body: {kp: 36.9355776151291, kd: 1.1649206996750912}
      inter_leg: {kp: 28.159450005650008, kd: 0.2541614513134603}
      stance_knee: {kp: 39.617972009594894, kd: 1.2610844580379832}
      swing_knee: {kp: 2.809021083267274, kd: 0.0656223584726472}
      stance_ankle: {kp: 34.38019076418758, kd: 0.3805384149034588}
      swing_ankle: {kp: 6.816132616117152, kd: 0.2952150379650049}
      hip_adduction: {kp: 15.315676968031012, kd: 1.0859950650536465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09959967810771632, phi_a_st: -0.4966642848836704, dphi_b: -0.06746549444384457, dphi_k_st: 0.13981236829121846, dphi_k_sw: 0.03620876527692546, dphi_a_st: 0.07859747907251644, bias: -0.4603094677725772}
      inter_leg: {phi_t_st: 0.1342869052732772, phi_il: 0.0728230328617549, phi_k_st: 0.06819520590296815, phi_k_sw: -0.15468922382406136, phi_a_st: 0.2151942779427872, dphi_il: -0.36081045806753703, bias: 0.5989385228840052}
      stance_knee: {phi_k_st: -0.11458931778463342, dphi_k_st: 0.2435962357285285, bias: 0.10170208394994705}
      swing_knee: {phi_k_sw: 0.22051682621713367, dphi_k_sw: 0.06625482392947377, bias: -0.25493563319050744}
      stance_ankle: {phi_b: -0.052969230325325856, phi_k_st: -0.011693765684510414, phi_a_st: 0.16476019043107362, phi_a_sw: 0.04908394194509359, dphi_t_st: 0.022878001493586136, dphi_il: -0.014190278753968767, dphi_k_st: -0.06893180089759687, dphi_a_st: 0.021401989702040707, dphi_a_sw: 0.019492117312251943, bias: -0.5297777375428948}
      swing_ankle: {phi_a_sw: -0.072373290506173, dphi_a_sw: -0.15544994404278178, bias: 0.02801023632566455}
      hip_adduction: {phi_a_st: 0.30649260885639, dphi_a_st: -0.06339745003394733, phi_roll: 0.08522093334927983, phi_yaw: -0.10983137605744829, phi_add: 0.20144456670418556, dphi_roll: 0.18784393311559994, dphi_yaw: 0.0693110145789865, dphi_add: -0.05730792275217541, bias: 0.2022489550153558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.945252743020778, inter_leg: 0.9691547517955831, stance_knee: 0.9116537428714302, swing_knee: 0.9107570136162305, stance_ankle: 1.010504307102523, swing_ankle: 1.0106985536175233, hip_adduction: 0.9886744885024705}
    pd_gains:
      upper_body: {kp: 36.97151824854855, kd: 1.163766398896955}
      inter_leg: {kp: 28.146176547229615, kd: 0.21361671222971687}
      stance_knee: {kp: 39.66569860783252, kd: 1.2723711494991112}
      swing_knee: {kp: 2.764938212463002, kd: 0.07441030191053884}
      stance_ankle: {kp: 34.35981433947744, kd: 0.3972503142275375}
      swing_ankle: {kp: 6.821959114323262, kd: 0.3284149751040982}
      hip_adduction: {kp: 15.329997231617277, kd: 1.074213547415945}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10303376598103191, phi_a_st: -0.4872535653602669, dphi_b: -0.05489465945946796, dphi_k_st: 0.1519173632650224, dphi_k_sw: 0.022634825775270536, dphi_a_st: 0.06911186831294358, bias: -0.4758920169934135}
      inter_leg: {phi_t_st: 0.11266224312524396, phi_il: 0.047780885581888054, phi_k_st: 0.04139230213689746, phi_k_sw: -0.15219001232740884, phi_a_st: 0.20844001657007788, dphi_il: -0.39804982797540023, bias: 0.609892914662755}
      stance_knee: {phi_k_st: -0.10600418282718124, dphi_k_st: 0.1942820160793947, bias: 0.11487743761471346}
      swing_knee: {phi_k_sw: 0.20569503775037987, dphi_k_sw: 0.08144908390491282, bias: -0.22724624749815156}
      stance_ankle: {phi_b: -0.07377510371668558, phi_k_st: 0.0033428448755455226, phi_a_st: 0.17351889989590588, phi_a_sw: 0.05910131077451805, dphi_t_st: 0.041238189434178875, dphi_il: -0.03641593996405348, dphi_k_st: -0.06624710440972546, dphi_a_st: 0.038275141676752396, dphi_a_sw: 0.007491085569765244, bias: -0.5434888389192574}
      swing_ankle: {phi_a_sw: -0.040870475801558045, dphi_a_sw: -0.1673859304295112, bias: 0.03216056109556026}
      hip_adduction: {phi_a_st: 0.3254161967299641, dphi_a_st: -0.0697667140142589, phi_roll: 0.08622932949965643, phi_yaw: -0.10656913205587416, phi_add: 0.20087456507333673, dphi_roll: 0.17643357221230693, dphi_yaw: 0.08082298478761772, dphi_add: -0.06122559135917933, bias: 0.21464678553420916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9323337660127305, inter_leg: 0.9698506709277894, stance_knee: 0.8971893898923975, swing_knee: 0.8549825730150388, stance_ankle: 1.0100038331406913, swing_ankle: 0.9969348203252395, hip_adduction: 0.9789699242772261}
    pd_gains:
      upper_body: {kp: 36.93800802295135, kd: 1.130902365205243}
      inter_leg: {kp: 28.162427437981858, kd: 0.22237641701920519}
      stance_knee: {kp: 39.66800271810404, kd: 1.2913222363253523}
      swing_knee: {kp: 2.7700451157501824, kd: 0.051505944571443966}
      stance_ankle: {kp: 34.386177060818994, kd: 0.4003921111949007}
      swing_ankle: {kp: 6.808356315345045, kd: 0.2859222345529431}
      hip_adduction: {kp: 15.320307078855938, kd: 1.0760756522711004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1031748237262986, phi_a_st: -0.47584790996596454, dphi_b: -0.049504899532598325, dphi_k_st: 0.14201889303931037, dphi_k_sw: 0.030622893625781373, dphi_a_st: 0.07960436905833053, bias: -0.43574511613904365}
      inter_leg: {phi_t_st: 0.0997599094812646, phi_il: 0.07699413640218616, phi_k_st: 0.047743392404623296, phi_k_sw: -0.14840660338927492, phi_a_st: 0.2127756503371591, dphi_il: -0.36383297735157116, bias: 0.5989632532491385}
      stance_knee: {phi_k_st: -0.11556864005521174, dphi_k_st: 0.22755362917783653, bias: 0.1081276650373124}
      swing_knee: {phi_k_sw: 0.2194788786492678, dphi_k_sw: 0.09180077625121978, bias: -0.25617044762538543}
      stance_ankle: {phi_b: -0.06626291639291418, phi_k_st: -0.01534272664820462, phi_a_st: 0.16932022627228252, phi_a_sw: 0.04928811288585122, dphi_t_st: 0.03439647832345578, dphi_il: -0.030709249621610632, dphi_k_st: -0.06759501636342945, dphi_a_st: 0.03342676925989065, dphi_a_sw: 0.01777170867495183, bias: -0.5445537750940784}
      swing_ankle: {phi_a_sw: -0.043873865374330044, dphi_a_sw: -0.15228137736394518, bias: 0.03201821022776579}
      hip_adduction: {phi_a_st: 0.3304622431504062, dphi_a_st: -0.07994241339118742, phi_roll: 0.07512097346222846, phi_yaw: -0.09109909745908024, phi_add: 0.19934803629129974, dphi_roll: 0.20859567963996237, dphi_yaw: 0.07040784410423791, dphi_add: -0.058968085736994726, bias: 0.20632066563818346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9289135362985756, inter_leg: 0.9736999643817312, stance_knee: 0.9140623983460001, swing_knee: 0.9160238849870351, stance_ankle: 1.0232342645455335, swing_ankle: 1.0016856416266635, hip_adduction: 0.9767096551027414}
    pd_gains:
      upper_body: {kp: 36.94788485479403, kd: 1.1488628356017982}
      inter_leg: {kp: 28.14748908385516, kd: 0.2640116641320743}
      stance_knee: {kp: 39.61401217771194, kd: 1.2818934588865871}
      swing_knee: {kp: 2.797681884004677, kd: 0.07337056025889262}
      stance_ankle: {kp: 34.359862733663995, kd: 0.39518588667741855}
      swing_ankle: {kp: 6.820735660060008, kd: 0.32968790423088884}
      hip_adduction: {kp: 15.304654093632639, kd: 1.077606385410075}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10269197601923548, phi_a_st: -0.4822110817990873, dphi_b: -0.05624240633482093, dphi_k_st: 0.15378319819961234, dphi_k_sw: 0.028600335751567403, dphi_a_st: 0.08063248724947994, bias: -0.43490783425321416}
      inter_leg: {phi_t_st: 0.09224490366606392, phi_il: 0.05439285142719068, phi_k_st: 0.02446770920779333, phi_k_sw: -0.1562127150978179, phi_a_st: 0.20113524773486569, dphi_il: -0.38978992992202083, bias: 0.6149869921569806}
      stance_knee: {phi_k_st: -0.10693206391739705, dphi_k_st: 0.24465293948206787, bias: 0.11369023062964949}
      swing_knee: {phi_k_sw: 0.21274260969940487, dphi_k_sw: 0.07863312729091726, bias: -0.23019265596265528}
      stance_ankle: {phi_b: -0.07169466391083877, phi_k_st: -0.02402899567635798, phi_a_st: 0.17463501140960094, phi_a_sw: 0.04819476103893018, dphi_t_st: 0.03767281987186911, dphi_il: -0.024499945167783088, dphi_k_st: -0.06834829825876854, dphi_a_st: 0.03787754841542981, dphi_a_sw: 0.006842740177373668, bias: -0.5217829159201772}
      swing_ankle: {phi_a_sw: -0.040221936537823744, dphi_a_sw: -0.1609673967303289, bias: 0.0732121612731083}
      hip_adduction: {phi_a_st: 0.32812154357413104, dphi_a_st: -0.06970535829836524, phi_roll: 0.07310323382143369, phi_yaw: -0.09807784163178519, phi_add: 0.19734455345116317, dphi_roll: 0.2045304427115477, dphi_yaw: 0.05802982715112794, dphi_add: -0.02311053883385935, bias: 0.17429622193514885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253440224748385, inter_leg: 0.9787369316235319, stance_knee: 0.9023255232487284, swing_knee: 0.8490987888608557, stance_ankle: 1.0175151913824056, swing_ankle: 1.0052767303130328, hip_adduction: 0.9813345510177628}
    pd_gains:
      upper_body: {kp: 36.941402326785486, kd: 1.1174277418910101}
      inter_leg: {kp: 28.172422972746247, kd: 0.224338895714478}
      stance_knee: {kp: 39.67477836216851, kd: 1.2920438244157264}
      swing_knee: {kp: 2.7749238140559735, kd: 0.054014315076562784}
      stance_ankle: {kp: 34.391633590753266, kd: 0.39567057216112855}
      swing_ankle: {kp: 6.810623227637017, kd: 0.2947706954741085}
      hip_adduction: {kp: 15.317817248503028, kd: 1.0706952881533431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09842694388131198, phi_a_st: -0.4798387576509583, dphi_b: -0.03879761556340995, dphi_k_st: 0.15018585799078724, dphi_k_sw: 0.024922079800100194, dphi_a_st: 0.08115643322948281, bias: -0.44229764665554616}
      inter_leg: {phi_t_st: 0.10028021981080376, phi_il: 0.08348897840765412, phi_k_st: 0.05731619719926751, phi_k_sw: -0.1543710846436789, phi_a_st: 0.21641366416317495, dphi_il: -0.37005653756919654, bias: 0.5969995157085788}
      stance_knee: {phi_k_st: -0.11202604703588724, dphi_k_st: 0.2187623508046274, bias: 0.11363942021936953}
      swing_knee: {phi_k_sw: 0.21902377265415246, dphi_k_sw: 0.07850975399315593, bias: -0.26851273363084177}
      stance_ankle: {phi_b: -0.07461207625953814, phi_k_st: -0.030640179533234238, phi_a_st: 0.16366284468833867, phi_a_sw: 0.033074974863908216, dphi_t_st: 0.026320499703740674, dphi_il: -0.0379215993322532, dphi_k_st: -0.06427735192507006, dphi_a_st: 0.04105299290550533, dphi_a_sw: 0.012088268846425864, bias: -0.5336027842250258}
      swing_ankle: {phi_a_sw: -0.048900423416475686, dphi_a_sw: -0.15323226201326898, bias: 0.053185811523832865}
      hip_adduction: {phi_a_st: 0.3347857726518708, dphi_a_st: -0.07885233191277391, phi_roll: 0.0760416927451341, phi_yaw: -0.08821246050538571, phi_add: 0.19273235632822736, dphi_roll: 0.21433917059439644, dphi_yaw: 0.06384179018776671, dphi_add: -0.054608350155754166, bias: 0.20515887649467104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932248410586216, inter_leg: 0.9721209881986337, stance_knee: 0.9037612071162636, swing_knee: 0.8756811882944758, stance_ankle: 1.0213294053063524, swing_ankle: 0.987021658330615, hip_adduction: 0.9442749090884942}
    pd_gains:
      upper_body: {kp: 36.92121344157781, kd: 1.1710202366281035}
      inter_leg: {kp: 28.155528936437943, kd: 0.2464325433772283}
      stance_knee: {kp: 39.65414835853916, kd: 1.2713472606883838}
      swing_knee: {kp: 2.8045623519465055, kd: 0.055115121261559125}
      stance_ankle: {kp: 34.375041660004094, kd: 0.40754857811485246}
      swing_ankle: {kp: 6.81828438358817, kd: 0.28804827764336705}
      hip_adduction: {kp: 15.333009092797893, kd: 1.0846544259683244}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10073273048259927, phi_a_st: -0.49814581992269064, dphi_b: -0.05206563205518696, dphi_k_st: 0.137627801486134, dphi_k_sw: 0.030011329699457856, dphi_a_st: 0.05161879130128446, bias: -0.448437137563058}
      inter_leg: {phi_t_st: 0.11307022971711031, phi_il: 0.06994451121942426, phi_k_st: 0.0388473445608731, phi_k_sw: -0.1457778082196354, phi_a_st: 0.19088622001546235, dphi_il: -0.3544541692881923, bias: 0.5711883075476827}
      stance_knee: {phi_k_st: -0.11394594496814642, dphi_k_st: 0.2554851431318764, bias: 0.11336475339777748}
      swing_knee: {phi_k_sw: 0.20333297148647003, dphi_k_sw: 0.06819605520567586, bias: -0.24403335776299823}
      stance_ankle: {phi_b: -0.09378903773634249, phi_k_st: -0.027790744488447122, phi_a_st: 0.1758563727534383, phi_a_sw: 0.04491495642461388, dphi_t_st: 0.04254510258480853, dphi_il: -0.02689369755341904, dphi_k_st: -0.07955354267497408, dphi_a_st: 0.03689436007849847, dphi_a_sw: 0.011763516531437264, bias: -0.5388149856946366}
      swing_ankle: {phi_a_sw: -0.0731008062564309, dphi_a_sw: -0.13035733976715644, bias: 0.029450243545522715}
      hip_adduction: {phi_a_st: 0.3404542299777748, dphi_a_st: -0.0957664335855967, phi_roll: 0.06564749946022416, phi_yaw: -0.0881662481851084, phi_add: 0.18598394545872687, dphi_roll: 0.20654051716622945, dphi_yaw: 0.0817967031698924, dphi_add: -0.05043916210358738, bias: 0.16858031494097106}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554784678627962, inter_leg: 0.95745029440362, stance_knee: 0.9346950655678645, swing_knee: 0.8715215818319532, stance_ankle: 1.023104400598734, swing_ankle: 0.9937451629840174, hip_adduction: 0.9289248052240012}
    pd_gains:
      upper_body: {kp: 36.933010197736635, kd: 1.1766858906246664}
      inter_leg: {kp: 28.1470643493741, kd: 0.21111683406321105}
      stance_knee: {kp: 39.654351177707944, kd: 1.2638562878283697}
      swing_knee: {kp: 2.811233788551632, kd: 0.06205597030158594}
      stance_ankle: {kp: 34.37993654782736, kd: 0.3920570428421639}
      swing_ankle: {kp: 6.826057394798285, kd: 0.30997068955010004}
      hip_adduction: {kp: 15.294486551472762, kd: 1.0734260680167715}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10005089985509899, phi_a_st: -0.5020166977142683, dphi_b: -0.070118133546156, dphi_k_st: 0.15076639531487154, dphi_k_sw: 0.02903144865011154, dphi_a_st: 0.06082025058829455, bias: -0.4388606140498791}
      inter_leg: {phi_t_st: 0.13490772535230736, phi_il: 0.06620390723544306, phi_k_st: 0.03684090910105018, phi_k_sw: -0.14547716350271195, phi_a_st: 0.20522642947531225, dphi_il: -0.3254103390436482, bias: 0.5867592534678423}
      stance_knee: {phi_k_st: -0.12655756679141153, dphi_k_st: 0.24359764429822184, bias: 0.11450658294015202}
      swing_knee: {phi_k_sw: 0.22027449651227135, dphi_k_sw: 0.07260705332395564, bias: -0.241082390442253}
      stance_ankle: {phi_b: -0.07056092330266918, phi_k_st: -0.01802128151670495, phi_a_st: 0.15270864489586103, phi_a_sw: 0.058501588409594435, dphi_t_st: 0.04172091767157394, dphi_il: -0.01568510518500941, dphi_k_st: -0.08796321057498416, dphi_a_st: 0.021509871463208943, dphi_a_sw: 0.020375574697966737, bias: -0.5224303785821628}
      swing_ankle: {phi_a_sw: -0.07736455093757104, dphi_a_sw: -0.1482440150996757, bias: 0.03125139356178401}
      hip_adduction: {phi_a_st: 0.3326428394037808, dphi_a_st: -0.08017891432599973, phi_roll: 0.10523239681567655, phi_yaw: -0.09889742640542193, phi_add: 0.20550156710968615, dphi_roll: 0.18929641399160402, dphi_yaw: 0.08478830998223479, dphi_add: -0.053677632465645275, bias: 0.21825813796158391}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312781884580564, inter_leg: 0.9749115864281556, stance_knee: 0.9102852148912592, swing_knee: 0.9018455932606441, stance_ankle: 1.0107412040056092, swing_ankle: 0.9637396423331536, hip_adduction: 0.9268425919357947}
    pd_gains:
      upper_body: {kp: 36.94386166371938, kd: 1.1040611788601107}
      inter_leg: {kp: 28.147231303126325, kd: 0.21976986229584475}
      stance_knee: {kp: 39.663377240031124, kd: 1.267818098051176}
      swing_knee: {kp: 2.8062262021473194, kd: 0.06972188090156171}
      stance_ankle: {kp: 34.36818529584095, kd: 0.3828437012401703}
      swing_ankle: {kp: 6.81287542965136, kd: 0.3200736132884772}
      hip_adduction: {kp: 15.31584130770212, kd: 1.0968619024593238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09718378671801467, phi_a_st: -0.5005433231511504, dphi_b: -0.03691393545793513, dphi_k_st: 0.15597101281200923, dphi_k_sw: 0.023406867567064685, dphi_a_st: 0.06810326007348969, bias: -0.46781959550909147}
      inter_leg: {phi_t_st: 0.13225400539745355, phi_il: 0.085465348717714, phi_k_st: 0.028111289745126604, phi_k_sw: -0.1475257869023835, phi_a_st: 0.22774966001767133, dphi_il: -0.3527797765195218, bias: 0.6124300391168563}
      stance_knee: {phi_k_st: -0.11350355108520811, dphi_k_st: 0.2268682148770831, bias: 0.10917784093170574}
      swing_knee: {phi_k_sw: 0.22507737494575009, dphi_k_sw: 0.06567113615313747, bias: -0.23130695019826877}
      stance_ankle: {phi_b: -0.0745454419169686, phi_k_st: -0.02377537651047894, phi_a_st: 0.17761133465225112, phi_a_sw: 0.037829397477431234, dphi_t_st: 0.013729873245763705, dphi_il: -0.040861161107384976, dphi_k_st: -0.04487476328917433, dphi_a_st: 0.024288039877030692, dphi_a_sw: 0.008634648763460545, bias: -0.5305702868149085}
      swing_ankle: {phi_a_sw: -0.05852285174412959, dphi_a_sw: -0.14560613562728164, bias: 0.05885706695242335}
      hip_adduction: {phi_a_st: 0.3234747296232103, dphi_a_st: -0.07473953330952263, phi_roll: 0.07678112134100461, phi_yaw: -0.09584256158074478, phi_add: 0.19003323966457433, dphi_roll: 0.1951981749217553, dphi_yaw: 0.060424079452333926, dphi_add: -0.04453585240600427, bias: 0.20541660120109925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312781884580564, inter_leg: 0.9749115864281556, stance_knee: 0.9102852148912592, swing_knee: 0.9018455932606441, stance_ankle: 1.0107412040056092, swing_ankle: 0.9637396423331536, hip_adduction: 0.9268425919357947}
    pd_gains:
      upper_body: {kp: 36.94386166371938, kd: 1.1040611788601107}
      inter_leg: {kp: 28.147231303126325, kd: 0.21976986229584475}
      stance_knee: {kp: 39.663377240031124, kd: 1.267818098051176}
      swing_knee: {kp: 2.8062262021473194, kd: 0.06972188090156171}
      stance_ankle: {kp: 34.36818529584095, kd: 0.3828437012401703}
      swing_ankle: {kp: 6.81287542965136, kd: 0.3200736132884772}
      hip_adduction: {kp: 15.31584130770212, kd: 1.0968619024593238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09718378671801467, phi_a_st: -0.5005433231511504, dphi_b: -0.03691393545793513, dphi_k_st: 0.15597101281200923, dphi_k_sw: 0.023406867567064685, dphi_a_st: 0.06810326007348969, bias: -0.46781959550909147}
      inter_leg: {phi_t_st: 0.13225400539745355, phi_il: 0.085465348717714, phi_k_st: 0.028111289745126604, phi_k_sw: -0.1475257869023835, phi_a_st: 0.22774966001767133, dphi_il: -0.3527797765195218, bias: 0.6124300391168563}
      stance_knee: {phi_k_st: -0.11350355108520811, dphi_k_st: 0.2268682148770831, bias: 0.10917784093170574}
      swing_knee: {phi_k_sw: 0.22507737494575009, dphi_k_sw: 0.06567113615313747, bias: -0.23130695019826877}
      stance_ankle: {phi_b: -0.0745454419169686, phi_k_st: -0.02377537651047894, phi_a_st: 0.17761133465225112, phi_a_sw: 0.037829397477431234, dphi_t_st: 0.013729873245763705, dphi_il: -0.040861161107384976, dphi_k_st: -0.04487476328917433, dphi_a_st: 0.024288039877030692, dphi_a_sw: 0.008634648763460545, bias: -0.5305702868149085}
      swing_ankle: {phi_a_sw: -0.05852285174412959, dphi_a_sw: -0.14560613562728164, bias: 0.05885706695242335}
      hip_adduction: {phi_a_st: 0.3234747296232103, dphi_a_st: -0.07473953330952263, phi_roll: 0.07678112134100461, phi_yaw: -0.09584256158074478, phi_add: 0.19003323966457433, dphi_roll: 0.1951981749217553, dphi_yaw: 0.060424079452333926, dphi_add: -0.04453585240600427, bias: 0.20541660120109925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312781884580564, inter_leg: 0.9766107943827802, stance_knee: 0.9088394104103275, swing_knee: 0.8476223009108418, stance_ankle: 1.028908452631462, swing_ankle: 0.9637396423331536, hip_adduction: 0.9268425919357947}
    pd_gains:
      upper_body: {kp: 36.95118086248322, kd: 1.1216451197079897}
      inter_leg: {kp: 28.147231303126325, kd: 0.24579339622242438}
      stance_knee: {kp: 39.663377240031124, kd: 1.267818098051176}
      swing_knee: {kp: 2.797279979463878, kd: 0.06011328967891577}
      stance_ankle: {kp: 34.36818529584095, kd: 0.3828437012401703}
      swing_ankle: {kp: 6.817228515174099, kd: 0.3200736132884772}
      hip_adduction: {kp: 15.317654275907811, kd: 1.093718871434942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09298655805348874, phi_a_st: -0.5005433231511504, dphi_b: -0.03691393545793513, dphi_k_st: 0.15597101281200923, dphi_k_sw: 0.023406867567064685, dphi_a_st: 0.06810326007348969, bias: -0.46781959550909147}
      inter_leg: {phi_t_st: 0.13225400539745355, phi_il: 0.085465348717714, phi_k_st: 0.04681167626845331, phi_k_sw: -0.15098511689461488, phi_a_st: 0.22774966001767133, dphi_il: -0.3527797765195218, bias: 0.617184952517762}
      stance_knee: {phi_k_st: -0.11535620845596946, dphi_k_st: 0.2245284316872382, bias: 0.10917784093170574}
      swing_knee: {phi_k_sw: 0.22067314670161936, dphi_k_sw: 0.06578889096373926, bias: -0.27668803799838043}
      stance_ankle: {phi_b: -0.0620450860464949, phi_k_st: -0.02377537651047894, phi_a_st: 0.160142111811492, phi_a_sw: 0.03914459567703625, dphi_t_st: 0.013729873245763705, dphi_il: -0.040861161107384976, dphi_k_st: -0.04487476328917433, dphi_a_st: 0.01621409244853929, dphi_a_sw: 0.008634648763460545, bias: -0.5305702868149085}
      swing_ankle: {phi_a_sw: -0.05926224889301161, dphi_a_sw: -0.15242540917300995, bias: 0.05885706695242335}
      hip_adduction: {phi_a_st: 0.3234747296232103, dphi_a_st: -0.09917926668158847, phi_roll: 0.0681266710992119, phi_yaw: -0.08493194482978218, phi_add: 0.1908053514620894, dphi_roll: 0.1951981749217553, dphi_yaw: 0.06586608332926072, dphi_add: -0.04453585240600427, bias: 0.17141068016515798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341866637203085, inter_leg: 0.9682429641016921, stance_knee: 0.9078928872290866, swing_knee: 0.8431900490424735, stance_ankle: 1.0206293639305397, swing_ankle: 0.9663388814905836, hip_adduction: 0.9199365415728585}
    pd_gains:
      upper_body: {kp: 36.94522318321963, kd: 1.114165525724289}
      inter_leg: {kp: 28.14626020052605, kd: 0.2381491844363937}
      stance_knee: {kp: 39.66084293977906, kd: 1.2673348701232543}
      swing_knee: {kp: 2.8004446654748874, kd: 0.06340102264944822}
      stance_ankle: {kp: 34.36121689898317, kd: 0.3777918506963565}
      swing_ankle: {kp: 6.810481996262636, kd: 0.31435809887215077}
      hip_adduction: {kp: 15.316077591232176, kd: 1.0999586527664889}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0886103412111733, phi_a_st: -0.5049237570658904, dphi_b: -0.04655447290498991, dphi_k_st: 0.1560511822851187, dphi_k_sw: 0.024151777582277455, dphi_a_st: 0.06615691425218242, bias: -0.4694740104695676}
      inter_leg: {phi_t_st: 0.1351248559800433, phi_il: 0.08014611743340008, phi_k_st: 0.049536809354561354, phi_k_sw: -0.15170979355912456, phi_a_st: 0.226524094511928, dphi_il: -0.35325169430676234, bias: 0.6151816160564658}
      stance_knee: {phi_k_st: -0.12066129476577882, dphi_k_st: 0.22337720771467695, bias: 0.1082865225418146}
      swing_knee: {phi_k_sw: 0.22163892528157847, dphi_k_sw: 0.06198666444596936, bias: -0.2791272299095638}
      stance_ankle: {phi_b: -0.06751753468714994, phi_k_st: -0.019940919116743058, phi_a_st: 0.1605662651668682, phi_a_sw: 0.037352973136877236, dphi_t_st: 0.019088538670522442, dphi_il: -0.03523069190299865, dphi_k_st: -0.04319278037731526, dphi_a_st: 0.01964464286513029, dphi_a_sw: 0.014356346111997795, bias: -0.5317425597317156}
      swing_ankle: {phi_a_sw: -0.06010096463549406, dphi_a_sw: -0.15038770996242407, bias: 0.05798894139576298}
      hip_adduction: {phi_a_st: 0.32331260518772953, dphi_a_st: -0.09851583218962413, phi_roll: 0.0676363994893101, phi_yaw: -0.07486627640484643, phi_add: 0.19776402466339374, dphi_roll: 0.19946320303650225, dphi_yaw: 0.06787347067841769, dphi_add: -0.03993806980576882, bias: 0.17349060108994982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304028138889411, inter_leg: 0.9742557603667928, stance_knee: 0.9244448995532444, swing_knee: 0.8372892947946108, stance_ankle: 1.0377178118589514, swing_ankle: 0.9587273123349732, hip_adduction: 0.9199674817624959}
    pd_gains:
      upper_body: {kp: 36.95130575040529, kd: 1.179554339206616}
      inter_leg: {kp: 28.14318614200168, kd: 0.24200146831232994}
      stance_knee: {kp: 39.659829305903905, kd: 1.283475473858515}
      swing_knee: {kp: 2.8036200911363633, kd: 0.03914844046981057}
      stance_ankle: {kp: 34.374260834299186, kd: 0.3869159736808291}
      swing_ankle: {kp: 6.805402850544773, kd: 0.27944560388602974}
      hip_adduction: {kp: 15.327038753214175, kd: 1.095972925847455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10743693567352854, phi_a_st: -0.4749997067131368, dphi_b: -0.060598727331714425, dphi_k_st: 0.14341624596034147, dphi_k_sw: 0.018066126219924032, dphi_a_st: 0.07979739726659071, bias: -0.4359192862520296}
      inter_leg: {phi_t_st: 0.12276417082278922, phi_il: 0.09109720656355647, phi_k_st: 0.04936899985827823, phi_k_sw: -0.13629792856692946, phi_a_st: 0.22069747713271298, dphi_il: -0.3494033673439154, bias: 0.6070308284959011}
      stance_knee: {phi_k_st: -0.10181833025198668, dphi_k_st: 0.24098432482149004, bias: 0.10642011088636655}
      swing_knee: {phi_k_sw: 0.21816558374285938, dphi_k_sw: 0.0818408345323249, bias: -0.24487079392501127}
      stance_ankle: {phi_b: -0.0623669516984557, phi_k_st: 0.015296207676876545, phi_a_st: 0.17031840968074488, phi_a_sw: 0.0385479963726161, dphi_t_st: 0.009623193430668187, dphi_il: -0.036777184118880334, dphi_k_st: -0.04252869174129648, dphi_a_st: 0.022244964743177286, dphi_a_sw: 0.009997164037076187, bias: -0.555697526634213}
      swing_ankle: {phi_a_sw: -0.06696655411709686, dphi_a_sw: -0.14905931024509003, bias: 0.0374996525139085}
      hip_adduction: {phi_a_st: 0.31648044107827344, dphi_a_st: -0.07953189075369335, phi_roll: 0.07868012674825024, phi_yaw: -0.08630241219661108, phi_add: 0.20472711307623948, dphi_roll: 0.2191097713330558, dphi_yaw: 0.043568333215086734, dphi_add: -0.049491622133461234, bias: 0.21597707572327163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9424628179667315, inter_leg: 0.9678767678850102, stance_knee: 0.8963134952402086, swing_knee: 0.86356022463349, stance_ankle: 1.0309685788298562, swing_ankle: 0.9831670396946481, hip_adduction: 0.9036409964251215}
    pd_gains:
      upper_body: {kp: 36.929603563328016, kd: 1.1074845029800344}
      inter_leg: {kp: 28.142652222687673, kd: 0.2298496332562383}
      stance_knee: {kp: 39.65594235256672, kd: 1.2665267044707795}
      swing_knee: {kp: 2.8004382829302004, kd: 0.05146296318254016}
      stance_ankle: {kp: 34.39890823314671, kd: 0.40656360142573184}
      swing_ankle: {kp: 6.799027015134872, kd: 0.29498670084871714}
      hip_adduction: {kp: 15.304772400409545, kd: 1.0981275192934432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11950253369118102, phi_a_st: -0.4740270056584688, dphi_b: -0.04270737562234507, dphi_k_st: 0.1568526009446547, dphi_k_sw: 0.019251645701951904, dphi_a_st: 0.080006189217207, bias: -0.44777744757587346}
      inter_leg: {phi_t_st: 0.10580527854672928, phi_il: 0.08721509441229378, phi_k_st: 0.05697993208943541, phi_k_sw: -0.1547244106860395, phi_a_st: 0.22786793907448447, dphi_il: -0.35749466441405364, bias: 0.6045423840395127}
      stance_knee: {phi_k_st: -0.11102652598376833, dphi_k_st: 0.21131770848903594, bias: 0.11795686775701728}
      swing_knee: {phi_k_sw: 0.22757376861112155, dphi_k_sw: 0.059211197758971754, bias: -0.2304739255440646}
      stance_ankle: {phi_b: -0.07009544931347667, phi_k_st: 0.021843137927574318, phi_a_st: 0.17149625891377804, phi_a_sw: 0.06685534825501024, dphi_t_st: 0.037055635787187687, dphi_il: -0.04258049663151213, dphi_k_st: -0.04492856713466274, dphi_a_st: 0.037578591442007564, dphi_a_sw: 0.013837579922021741, bias: -0.5656219652534901}
      swing_ankle: {phi_a_sw: -0.08499704348127742, dphi_a_sw: -0.16721709256043812, bias: 0.06531483209151429}
      hip_adduction: {phi_a_st: 0.2957952896370362, dphi_a_st: -0.060071023443974456, phi_roll: 0.08921272573110853, phi_yaw: -0.08880501279556777, phi_add: 0.20253950711221375, dphi_roll: 0.15847101347509154, dphi_yaw: 0.07680104732745793, dphi_add: -0.03301780032084024, bias: 0.1968922645744069}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9409776015208816, inter_leg: 0.9852179029534129, stance_knee: 0.9251583722670127, swing_knee: 0.8842325001552351, stance_ankle: 1.0255726316176315, swing_ankle: 0.9808878268156436, hip_adduction: 0.9438374045486709}
    pd_gains:
      upper_body: {kp: 36.96792017497401, kd: 1.0968481975888351}
      inter_leg: {kp: 28.131850417970675, kd: 0.22547956172137784}
      stance_knee: {kp: 39.66680318124148, kd: 1.3050627075336798}
      swing_knee: {kp: 2.8075242282935626, kd: 0.05530105522210166}
      stance_ankle: {kp: 34.36166708238576, kd: 0.3879623169324763}
      swing_ankle: {kp: 6.815762297030256, kd: 0.32008442223398353}
      hip_adduction: {kp: 15.295274887298682, kd: 1.0803839299876703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1132303548891504, phi_a_st: -0.4933832800587442, dphi_b: -0.05063543845955513, dphi_k_st: 0.13624700456486755, dphi_k_sw: 0.0246426287166956, dphi_a_st: 0.0716648588005922, bias: -0.4423887867002309}
      inter_leg: {phi_t_st: 0.11514024307005112, phi_il: 0.08789884700597021, phi_k_st: 0.02219019059973836, phi_k_sw: -0.14650701215521894, phi_a_st: 0.21975933695228705, dphi_il: -0.33546291888529417, bias: 0.6133322505964114}
      stance_knee: {phi_k_st: -0.1194236051556421, dphi_k_st: 0.22976077971165362, bias: 0.11126078227972198}
      swing_knee: {phi_k_sw: 0.23097586989332516, dphi_k_sw: 0.05984355694619523, bias: -0.23698340001933035}
      stance_ankle: {phi_b: -0.07402192274096749, phi_k_st: -0.020702750885944483, phi_a_st: 0.1868201350786705, phi_a_sw: 0.060399438468512916, dphi_t_st: 0.020339817490466598, dphi_il: -0.03985365991538839, dphi_k_st: -0.09838895077282803, dphi_a_st: 0.027236138190971773, dphi_a_sw: 0.015883521078498164, bias: -0.5177169101219034}
      swing_ankle: {phi_a_sw: -0.07006359358560096, dphi_a_sw: -0.14305508224596364, bias: 0.05267201029653501}
      hip_adduction: {phi_a_st: 0.31225526771942747, dphi_a_st: -0.07195196060047718, phi_roll: 0.09446488466687404, phi_yaw: -0.09875325961431954, phi_add: 0.19058731593400882, dphi_roll: 0.2069557660790298, dphi_yaw: 0.07666095889705525, dphi_add: -0.05586094692183544, bias: 0.2106449614775869}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238192912646233, inter_leg: 1.0003871834032334, stance_knee: 0.9243816077080254, swing_knee: 0.8892611140595509, stance_ankle: 1.014794949261297, swing_ankle: 0.9883042997567387, hip_adduction: 0.9198376082866493}
    pd_gains:
      upper_body: {kp: 36.94121728912423, kd: 1.1794792934253724}
      inter_leg: {kp: 28.154683336599224, kd: 0.1982396215962383}
      stance_knee: {kp: 39.65768917684065, kd: 1.2833746982943721}
      swing_knee: {kp: 2.7815353513209997, kd: 0.07712905556877352}
      stance_ankle: {kp: 34.40147102081764, kd: 0.4123320045535039}
      swing_ankle: {kp: 6.81600600055822, kd: 0.29926089622701035}
      hip_adduction: {kp: 15.295661065598216, kd: 1.0895051158244125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1452115635323493, phi_a_st: -0.4793430576011084, dphi_b: -0.06653566022593717, dphi_k_st: 0.1658400375919825, dphi_k_sw: 0.02245895248077478, dphi_a_st: 0.09692335501167462, bias: -0.4329852500621402}
      inter_leg: {phi_t_st: 0.09303589540947423, phi_il: 0.08351332139857451, phi_k_st: 0.014523919980100993, phi_k_sw: -0.1397844748340042, phi_a_st: 0.22183092708811275, dphi_il: -0.3648657729804416, bias: 0.6063322979966481}
      stance_knee: {phi_k_st: -0.11065131663106023, dphi_k_st: 0.22548653803169288, bias: 0.10933690612581295}
      swing_knee: {phi_k_sw: 0.22721507249320777, dphi_k_sw: 0.06607519607039185, bias: -0.24980973747901783}
      stance_ankle: {phi_b: -0.06916647122385502, phi_k_st: 0.013620122169570432, phi_a_st: 0.17225511346816727, phi_a_sw: 0.06389309485090057, dphi_t_st: 0.04970140145435916, dphi_il: -0.036428572283564345, dphi_k_st: -0.06496675595484633, dphi_a_st: 0.006633159094782426, dphi_a_sw: 0.014324050682012597, bias: -0.5606379313266089}
      swing_ankle: {phi_a_sw: -0.06777566592308829, dphi_a_sw: -0.1724148897251039, bias: 0.049470529069832264}
      hip_adduction: {phi_a_st: 0.3344864941878728, dphi_a_st: -0.09014928064697923, phi_roll: 0.08100751364311529, phi_yaw: -0.07112346260456057, phi_add: 0.17820777735771848, dphi_roll: 0.20290810473554277, dphi_yaw: 0.04860675171579197, dphi_add: -0.03862235423859665, bias: 0.2141080079688887}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9617472409607944, inter_leg: 0.9699911812652481, stance_knee: 0.9088766691413366, swing_knee: 0.8878521483280121, stance_ankle: 1.0087835307097766, swing_ankle: 0.9846536381752251, hip_adduction: 0.9319497851849506}
    pd_gains:
      upper_body: {kp: 36.958500681670486, kd: 1.1814030566211942}
      inter_leg: {kp: 28.138144544020516, kd: 0.2169921510887305}
      stance_knee: {kp: 39.64753924662058, kd: 1.2561176036938122}
      swing_knee: {kp: 2.814849433617471, kd: 0.04659822610573365}
      stance_ankle: {kp: 34.406097274976744, kd: 0.4111495274706038}
      swing_ankle: {kp: 6.811159332906778, kd: 0.29797469791951786}
      hip_adduction: {kp: 15.317925790484162, kd: 1.082733989196966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1084812940425889, phi_a_st: -0.4781561587003351, dphi_b: -0.036922933952625484, dphi_k_st: 0.17927499349134213, dphi_k_sw: 0.018558300054671514, dphi_a_st: 0.08162382949026167, bias: -0.43317744008424947}
      inter_leg: {phi_t_st: 0.11137925543102947, phi_il: 0.08518465646474652, phi_k_st: 0.022033494209165616, phi_k_sw: -0.1449913618912205, phi_a_st: 0.2285292869291514, dphi_il: -0.3627504737989708, bias: 0.6080860203247721}
      stance_knee: {phi_k_st: -0.1274209014084809, dphi_k_st: 0.25014037996334276, bias: 0.123503594442172}
      swing_knee: {phi_k_sw: 0.22214201147322502, dphi_k_sw: 0.08039695611612563, bias: -0.23388871101317082}
      stance_ankle: {phi_b: -0.07966980581208971, phi_k_st: -0.0393629462895639, phi_a_st: 0.19521760192520177, phi_a_sw: 0.05121439676619549, dphi_t_st: 0.023891879944002426, dphi_il: -0.05246656228392349, dphi_k_st: -0.07352145075245403, dphi_a_st: 0.03233801839109443, dphi_a_sw: 0.019689439180674402, bias: -0.5067958843377578}
      swing_ankle: {phi_a_sw: -0.06680031816396985, dphi_a_sw: -0.17676703625983062, bias: 0.0587892918663433}
      hip_adduction: {phi_a_st: 0.29265716363174327, dphi_a_st: -0.06347255735478627, phi_roll: 0.07185916067181555, phi_yaw: -0.09269986014905224, phi_add: 0.18756091584013315, dphi_roll: 0.20554335906256144, dphi_yaw: 0.0953798651472658, dphi_add: -0.045136771926682646, bias: 0.20529726691543332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9112806135018683, inter_leg: 0.9675218777364607, stance_knee: 0.9090780705135807, swing_knee: 0.8566790613600143, stance_ankle: 1.0377494365810658, swing_ankle: 0.9610101506133875, hip_adduction: 0.9377821996789396}
    pd_gains:
      upper_body: {kp: 36.95813370034795, kd: 1.1811884982419294}
      inter_leg: {kp: 28.152784455657905, kd: 0.2338709855074682}
      stance_knee: {kp: 39.66007595175307, kd: 1.2630493995516792}
      swing_knee: {kp: 2.816223292242301, kd: 0.03360417374189928}
      stance_ankle: {kp: 34.38007632367843, kd: 0.3741285014721899}
      swing_ankle: {kp: 6.808088487259766, kd: 0.27364904774884197}
      hip_adduction: {kp: 15.317889072214033, kd: 1.0898065674125526}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10595105843433208, phi_a_st: -0.5003707336152693, dphi_b: -0.04740906608917257, dphi_k_st: 0.16293989129441405, dphi_k_sw: 0.024180838531257087, dphi_a_st: 0.07247951023114503, bias: -0.43944094783763055}
      inter_leg: {phi_t_st: 0.106159905516171, phi_il: 0.08189708608041468, phi_k_st: 0.05275184243562837, phi_k_sw: -0.15815614880128773, phi_a_st: 0.2047188484148826, dphi_il: -0.36005108763636934, bias: 0.6046216473861169}
      stance_knee: {phi_k_st: -0.10929027110957884, dphi_k_st: 0.23939835273877988, bias: 0.10273578718083724}
      swing_knee: {phi_k_sw: 0.21137536154300293, dphi_k_sw: 0.06897350721338949, bias: -0.24848426829436382}
      stance_ankle: {phi_b: -0.06008737231003396, phi_k_st: 0.007958109122915653, phi_a_st: 0.1727213107024322, phi_a_sw: 0.028771093650868936, dphi_t_st: 0.01657140846495835, dphi_il: -0.04543668385913383, dphi_k_st: -0.03812133236852256, dphi_a_st: 0.022767064435613906, dphi_a_sw: 0.023759648113736955, bias: -0.558675451504395}
      swing_ankle: {phi_a_sw: -0.08011813026648569, dphi_a_sw: -0.1673259033198108, bias: 0.05300610536917335}
      hip_adduction: {phi_a_st: 0.3031491122026177, dphi_a_st: -0.07199505903971722, phi_roll: 0.08845657395881036, phi_yaw: -0.10358751929818932, phi_add: 0.20279018716446962, dphi_roll: 0.22125766150939688, dphi_yaw: 0.06841394612582098, dphi_add: -0.04657893695888625, bias: 0.2145926111476728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9672477043417406, inter_leg: 0.9690524418888745, stance_knee: 0.9152980143537446, swing_knee: 0.9031272944082219, stance_ankle: 1.0290873161616851, swing_ankle: 1.024565845367801, hip_adduction: 0.9346378259690536}
    pd_gains:
      upper_body: {kp: 36.94623342409478, kd: 1.175833793155921}
      inter_leg: {kp: 28.13565665458993, kd: 0.21355864944717703}
      stance_knee: {kp: 39.65913067441672, kd: 1.2468735647198264}
      swing_knee: {kp: 2.8132262277833138, kd: 0.05316474616407576}
      stance_ankle: {kp: 34.406864144668816, kd: 0.4189928112915468}
      swing_ankle: {kp: 6.805409132690625, kd: 0.3001035485236044}
      hip_adduction: {kp: 15.290575877721293, kd: 1.0812296679947877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11379542188156401, phi_a_st: -0.4881415540731828, dphi_b: -0.033166870359502075, dphi_k_st: 0.15214881890908902, dphi_k_sw: 0.037494149360834714, dphi_a_st: 0.07470458546358788, bias: -0.44181193165268384}
      inter_leg: {phi_t_st: 0.10462952429882404, phi_il: 0.08910557662193758, phi_k_st: 0.025399866840913714, phi_k_sw: -0.1336436931536803, phi_a_st: 0.21274413660301053, dphi_il: -0.3631837622624351, bias: 0.6046447783522272}
      stance_knee: {phi_k_st: -0.11550427689703817, dphi_k_st: 0.24615877894795327, bias: 0.1059310643850558}
      swing_knee: {phi_k_sw: 0.22997937105722618, dphi_k_sw: 0.08665401970845557, bias: -0.23901655260807764}
      stance_ankle: {phi_b: -0.07368381530244392, phi_k_st: -0.051717382817613254, phi_a_st: 0.17563924940388412, phi_a_sw: 0.06560529896696093, dphi_t_st: 0.03919441565358433, dphi_il: -0.03334420531932189, dphi_k_st: -0.0612065664088111, dphi_a_st: 0.023018667448518805, dphi_a_sw: 0.010707130278743518, bias: -0.507053834613855}
      swing_ankle: {phi_a_sw: -0.06903339040459988, dphi_a_sw: -0.14928613631668608, bias: 0.06944547987117929}
      hip_adduction: {phi_a_st: 0.32829380255310714, dphi_a_st: -0.10373379566424418, phi_roll: 0.07009475644117895, phi_yaw: -0.07207029331221747, phi_add: 0.19587185312818542, dphi_roll: 0.1845157755985516, dphi_yaw: 0.08975072392221793, dphi_add: -0.06291109783510934, bias: 0.2151759825415767}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287478065159607, inter_leg: 0.9733395617963388, stance_knee: 0.9247912083975894, swing_knee: 0.8717216639753325, stance_ankle: 1.019524273289225, swing_ankle: 0.966432716505916, hip_adduction: 0.9294619350318292}
    pd_gains:
      upper_body: {kp: 36.94668819195455, kd: 1.1857367994812151}
      inter_leg: {kp: 28.1392413168128, kd: 0.23060264130716412}
      stance_knee: {kp: 39.66260322595225, kd: 1.3057307401386677}
      swing_knee: {kp: 2.8069028698449543, kd: 0.039728434504437214}
      stance_ankle: {kp: 34.38725843784629, kd: 0.3991598969243687}
      swing_ankle: {kp: 6.805370011993153, kd: 0.32088923435548494}
      hip_adduction: {kp: 15.334378788765331, kd: 1.0814441840741835}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11805336149145298, phi_a_st: -0.4630657334672194, dphi_b: -0.0536677706423883, dphi_k_st: 0.1568473000838456, dphi_k_sw: 0.02732751011896568, dphi_a_st: 0.08294621988015734, bias: -0.41888223081510273}
      inter_leg: {phi_t_st: 0.10696501113141987, phi_il: 0.07858177464510493, phi_k_st: 0.02645723557819412, phi_k_sw: -0.1531514058799935, phi_a_st: 0.2087408432337878, dphi_il: -0.369315216794282, bias: 0.6132820251623937}
      stance_knee: {phi_k_st: -0.10674746569717794, dphi_k_st: 0.22379958085654897, bias: 0.11062762765803003}
      swing_knee: {phi_k_sw: 0.21392520031263207, dphi_k_sw: 0.08984600921452608, bias: -0.24123422978449918}
      stance_ankle: {phi_b: -0.04232905069240584, phi_k_st: -0.02179019914381562, phi_a_st: 0.17636882272830753, phi_a_sw: 0.05349182183025353, dphi_t_st: 0.025934924257614695, dphi_il: -0.03527916504052969, dphi_k_st: -0.056138046439815126, dphi_a_st: 0.020500303673926693, dphi_a_sw: 0.01841443120158669, bias: -0.49789799091916337}
      swing_ankle: {phi_a_sw: -0.07663078228006175, dphi_a_sw: -0.16321332198837088, bias: 0.03839144843100202}
      hip_adduction: {phi_a_st: 0.28005658231455366, dphi_a_st: -0.06250172812839172, phi_roll: 0.0749718799911556, phi_yaw: -0.0795353663859592, phi_add: 0.18240385517648341, dphi_roll: 0.222781355519797, dphi_yaw: 0.08022551841837741, dphi_add: -0.03921897440105741, bias: 0.1923811821563269}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9503836965750486, inter_leg: 0.9616856771767306, stance_knee: 0.9116042849597001, swing_knee: 0.8843680660393454, stance_ankle: 1.0483532250256926, swing_ankle: 0.9539847691045826, hip_adduction: 0.9162659234640708}
    pd_gains:
      upper_body: {kp: 36.94817861372459, kd: 1.1578943486259767}
      inter_leg: {kp: 28.11969234367943, kd: 0.24287893111445363}
      stance_knee: {kp: 39.66397831174602, kd: 1.2533910205714935}
      swing_knee: {kp: 2.812745327394255, kd: 0.06298724998795023}
      stance_ankle: {kp: 34.38453315699887, kd: 0.3693540809374269}
      swing_ankle: {kp: 6.789850759290584, kd: 0.28579013740657694}
      hip_adduction: {kp: 15.301540485978812, kd: 1.0864997425519434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12124267765459217, phi_a_st: -0.4608910910440413, dphi_b: -0.03941855300253926, dphi_k_st: 0.12643265805239398, dphi_k_sw: 0.014421786032898305, dphi_a_st: 0.07806638692629075, bias: -0.4317495621051665}
      inter_leg: {phi_t_st: 0.0852635680200652, phi_il: 0.07945364438586457, phi_k_st: 0.03778291850720895, phi_k_sw: -0.14207945961399865, phi_a_st: 0.22525304662343343, dphi_il: -0.3591278998272016, bias: 0.5986732784225811}
      stance_knee: {phi_k_st: -0.115668510801775, dphi_k_st: 0.23150825652336052, bias: 0.09968923135066209}
      swing_knee: {phi_k_sw: 0.21148664331638012, dphi_k_sw: 0.0599859780501653, bias: -0.23957390436679488}
      stance_ankle: {phi_b: -0.06080565681608902, phi_k_st: -0.01986220886178155, phi_a_st: 0.2102917982225022, phi_a_sw: 0.06970054231783893, dphi_t_st: 0.02428760965105671, dphi_il: -0.042386005103462354, dphi_k_st: -0.035588988346279875, dphi_a_st: 0.008839011306765274, dphi_a_sw: 0.026625992638550425, bias: -0.5039986672383161}
      swing_ankle: {phi_a_sw: -0.06087083557553252, dphi_a_sw: -0.16181485798610093, bias: 0.048329887102458065}
      hip_adduction: {phi_a_st: 0.3150039760957107, dphi_a_st: -0.09262042658897587, phi_roll: 0.09949554261346814, phi_yaw: -0.08996557155819172, phi_add: 0.20666573002412314, dphi_roll: 0.2204441431793077, dphi_yaw: 0.07711973907927097, dphi_add: -0.04746166546263145, bias: 0.18305140340376075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8999909451178948, inter_leg: 0.9624389920974852, stance_knee: 0.9139493969741328, swing_knee: 0.8798385327014987, stance_ankle: 0.9965825557736091, swing_ankle: 0.9532190454228137, hip_adduction: 0.9329546161539674}
    pd_gains:
      upper_body: {kp: 36.94831996054797, kd: 1.1702944205324972}
      inter_leg: {kp: 28.12531345381149, kd: 0.2360971740762554}
      stance_knee: {kp: 39.66512436812214, kd: 1.252069302334439}
      swing_knee: {kp: 2.8133696232831356, kd: 0.06133909530940642}
      stance_ankle: {kp: 34.38921851217949, kd: 0.41010857060819633}
      swing_ankle: {kp: 6.802528470153108, kd: 0.27967427231783887}
      hip_adduction: {kp: 15.297930734858033, kd: 1.093948060218465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10893086998130924, phi_a_st: -0.470014765213248, dphi_b: -0.04117990864829214, dphi_k_st: 0.12587014317036255, dphi_k_sw: 0.01934453454668109, dphi_a_st: 0.08544362730237925, bias: -0.4384996958246069}
      inter_leg: {phi_t_st: 0.08235401009105486, phi_il: 0.08594497077645026, phi_k_st: 0.039588519205630404, phi_k_sw: -0.14312164283789106, phi_a_st: 0.21692913041941, dphi_il: -0.34488178687492177, bias: 0.6000153808056118}
      stance_knee: {phi_k_st: -0.12346586109744759, dphi_k_st: 0.2393917728004758, bias: 0.10498989620012142}
      swing_knee: {phi_k_sw: 0.23502566580510176, dphi_k_sw: 0.08610285557602522, bias: -0.25455608204681085}
      stance_ankle: {phi_b: -0.061172294889250425, phi_k_st: -0.027736387659820283, phi_a_st: 0.1961244410548074, phi_a_sw: 0.04599297889005284, dphi_t_st: 0.03170331235457783, dphi_il: -0.04284934250973661, dphi_k_st: -0.037324553792260184, dphi_a_st: 0.012264647287961129, dphi_a_sw: 0.022623193983270694, bias: -0.5120008563620935}
      swing_ankle: {phi_a_sw: -0.06076521278810246, dphi_a_sw: -0.15059037789021762, bias: 0.02926839167871526}
      hip_adduction: {phi_a_st: 0.3275273139879965, dphi_a_st: -0.08837163120605003, phi_roll: 0.10110000952906215, phi_yaw: -0.12245651155770591, phi_add: 0.20386050629036626, dphi_roll: 0.2131605439103521, dphi_yaw: 0.08121181238048357, dphi_add: -0.04508692356936551, bias: 0.2173430084962394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8999909451178948, inter_leg: 0.9838865492225388, stance_knee: 0.9196872572909347, swing_knee: 0.8798385327014987, stance_ankle: 0.9965825557736091, swing_ankle: 0.9911379813866382, hip_adduction: 0.9212325517604985}
    pd_gains:
      upper_body: {kp: 36.94748493019586, kd: 1.1702944205324972}
      inter_leg: {kp: 28.145915909672105, kd: 0.2360971740762554}
      stance_knee: {kp: 39.66512436812214, kd: 1.2802348605620595}
      swing_knee: {kp: 2.8133696232831356, kd: 0.06133909530940642}
      stance_ankle: {kp: 34.385742655961046, kd: 0.4062867723709455}
      swing_ankle: {kp: 6.792139306599959, kd: 0.29493517441556627}
      hip_adduction: {kp: 15.297930734858033, kd: 1.098835185735366}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12124469141845526, phi_a_st: -0.470014765213248, dphi_b: -0.04117990864829214, dphi_k_st: 0.15049584290121992, dphi_k_sw: 0.01934453454668109, dphi_a_st: 0.08544362730237925, bias: -0.4384996958246069}
      inter_leg: {phi_t_st: 0.09564677281354317, phi_il: 0.06598215407064018, phi_k_st: 0.039588519205630404, phi_k_sw: -0.14312164283789106, phi_a_st: 0.2040293367035899, dphi_il: -0.3756498054359263, bias: 0.6000153808056118}
      stance_knee: {phi_k_st: -0.12346586109744759, dphi_k_st: 0.22991616473433993, bias: 0.10957121307424507}
      swing_knee: {phi_k_sw: 0.21680634084468886, dphi_k_sw: 0.07222494732283703, bias: -0.25455608204681085}
      stance_ankle: {phi_b: -0.061172294889250425, phi_k_st: -0.027736387659820283, phi_a_st: 0.1888831115334288, phi_a_sw: 0.06396892418739658, dphi_t_st: 0.035043146740115105, dphi_il: -0.04284934250973661, dphi_k_st: -0.020812819090091073, dphi_a_st: 0.017499066044139748, dphi_a_sw: 0.010268698455515046, bias: -0.5120008563620935}
      swing_ankle: {phi_a_sw: -0.06130869942696291, dphi_a_sw: -0.16160303135496346, bias: 0.02926839167871526}
      hip_adduction: {phi_a_st: 0.3275273139879965, dphi_a_st: -0.08837163120605003, phi_roll: 0.10110000952906215, phi_yaw: -0.11053505834661066, phi_add: 0.20386050629036626, dphi_roll: 0.2131605439103521, dphi_yaw: 0.08167604645624389, dphi_add: -0.04508692356936551, bias: 0.21073012123624324}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9055516962231702, inter_leg: 0.955942073927563, stance_knee: 0.9133284589191238, swing_knee: 0.8661124793347992, stance_ankle: 0.993140933354661, swing_ankle: 0.9845308483768002, hip_adduction: 0.9354340915553089}
    pd_gains:
      upper_body: {kp: 36.955269829446245, kd: 1.1906836147733506}
      inter_leg: {kp: 28.153921712274435, kd: 0.24558655092070317}
      stance_knee: {kp: 39.66372935801618, kd: 1.2788860403427418}
      swing_knee: {kp: 2.807585191133228, kd: 0.0586499792125168}
      stance_ankle: {kp: 34.36888760866114, kd: 0.36608711446168785}
      swing_ankle: {kp: 6.792019241863326, kd: 0.2893679774972639}
      hip_adduction: {kp: 15.299422033876061, kd: 1.1016324103645023}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11245251913234279, phi_a_st: -0.4673020517684528, dphi_b: -0.04767953577618716, dphi_k_st: 0.1445143503949665, dphi_k_sw: 0.023507499568096224, dphi_a_st: 0.09035861425290977, bias: -0.44565216422370035}
      inter_leg: {phi_t_st: 0.11607494790754948, phi_il: 0.07998217554074147, phi_k_st: 0.04022637671884256, phi_k_sw: -0.1406630909960853, phi_a_st: 0.2081455731790781, dphi_il: -0.35971093165528795, bias: 0.5962676847610879}
      stance_knee: {phi_k_st: -0.10495464518276058, dphi_k_st: 0.22775154584038756, bias: 0.10898030787071862}
      swing_knee: {phi_k_sw: 0.21146341234525534, dphi_k_sw: 0.07045615036837799, bias: -0.25782046215726967}
      stance_ankle: {phi_b: -0.05507268589487751, phi_k_st: -0.027603583808043702, phi_a_st: 0.18247153425037355, phi_a_sw: 0.06472738003144388, dphi_t_st: 0.03697678533563954, dphi_il: -0.04624674696084268, dphi_k_st: -0.05963623805355474, dphi_a_st: 0.019767896462385325, dphi_a_sw: -0.0025667922220995757, bias: -0.5069050996679696}
      swing_ankle: {phi_a_sw: -0.07378810016145972, dphi_a_sw: -0.1606323940419895, bias: 0.05027167334160515}
      hip_adduction: {phi_a_st: 0.32781746726641153, dphi_a_st: -0.08166763555399655, phi_roll: 0.1042504059953033, phi_yaw: -0.1088930406162782, phi_add: 0.20573611286579954, dphi_roll: 0.2191434530300433, dphi_yaw: 0.07797587099659875, dphi_add: -0.04593825116983063, bias: 0.20427197723026894}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401751412013046, inter_leg: 0.9548194890831523, stance_knee: 0.8869092721989721, swing_knee: 0.8995177445469053, stance_ankle: 1.0206987933874359, swing_ankle: 1.0031182299471069, hip_adduction: 0.9277101371698729}
    pd_gains:
      upper_body: {kp: 36.96109072591176, kd: 1.1858422573317964}
      inter_leg: {kp: 28.152305826254555, kd: 0.21791676901077253}
      stance_knee: {kp: 39.66469794063244, kd: 1.3004432417296927}
      swing_knee: {kp: 2.805049368255085, kd: 0.06575836553489436}
      stance_ankle: {kp: 34.37252432002634, kd: 0.4198350867973375}
      swing_ankle: {kp: 6.790763798860237, kd: 0.2944375524510259}
      hip_adduction: {kp: 15.30415760876641, kd: 1.0838421480126177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1325370125401527, phi_a_st: -0.4690533539215457, dphi_b: -0.036936775089547944, dphi_k_st: 0.15063126103085173, dphi_k_sw: 0.012252267835056861, dphi_a_st: 0.0651234966140063, bias: -0.42810726948280725}
      inter_leg: {phi_t_st: 0.10807652069471384, phi_il: 0.07658439168401793, phi_k_st: 0.04216286320108442, phi_k_sw: -0.1327919409831685, phi_a_st: 0.20560639582739132, dphi_il: -0.3552367064513384, bias: 0.594633639353085}
      stance_knee: {phi_k_st: -0.11384988953457519, dphi_k_st: 0.2278187642858621, bias: 0.10994417847681881}
      swing_knee: {phi_k_sw: 0.20725727826801674, dphi_k_sw: 0.05957959798015035, bias: -0.24211193475475523}
      stance_ankle: {phi_b: -0.06755732125257805, phi_k_st: -0.03870791402175657, phi_a_st: 0.1703845293570543, phi_a_sw: 0.018184421000747526, dphi_t_st: 0.03133026804377475, dphi_il: -0.042796756046342144, dphi_k_st: -0.05785632240584612, dphi_a_st: 0.00537974606820615, dphi_a_sw: -0.0002626286510016685, bias: -0.5299967699011039}
      swing_ankle: {phi_a_sw: -0.040522891162253584, dphi_a_sw: -0.164064536553476, bias: 0.05076118074349755}
      hip_adduction: {phi_a_st: 0.32735994669191415, dphi_a_st: -0.053491186086778525, phi_roll: 0.07520972603496302, phi_yaw: -0.08562909822238027, phi_add: 0.20350936102081857, dphi_roll: 0.18148658976955803, dphi_yaw: 0.08259263072552797, dphi_add: -0.03839277030316142, bias: 0.19593813023401088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401751412013046, inter_leg: 0.9548194890831523, stance_knee: 0.9127975564767628, swing_knee: 0.865076105427818, stance_ankle: 1.0206987933874359, swing_ankle: 1.0031182299471069, hip_adduction: 0.9363271628455548}
    pd_gains:
      upper_body: {kp: 36.943208395018296, kd: 1.1858422573317964}
      inter_leg: {kp: 28.13636223297366, kd: 0.21791676901077253}
      stance_knee: {kp: 39.66469794063244, kd: 1.2662106574964744}
      swing_knee: {kp: 2.821579908114189, kd: 0.06575836553489436}
      stance_ankle: {kp: 34.3927440094703, kd: 0.4420431496113221}
      swing_ankle: {kp: 6.790763798860237, kd: 0.31501335827935373}
      hip_adduction: {kp: 15.30415760876641, kd: 1.0796699093334219}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1325370125401527, phi_a_st: -0.4690533539215457, dphi_b: -0.036936775089547944, dphi_k_st: 0.1360205969377199, dphi_k_sw: 0.012252267835056861, dphi_a_st: 0.0651234966140063, bias: -0.42810726948280725}
      inter_leg: {phi_t_st: 0.10807652069471384, phi_il: 0.07658439168401793, phi_k_st: 0.023726259908322778, phi_k_sw: -0.16157222403296118, phi_a_st: 0.20560639582739132, dphi_il: -0.3552367064513384, bias: 0.5938381386619486}
      stance_knee: {phi_k_st: -0.11384988953457519, dphi_k_st: 0.2278187642858621, bias: 0.10994417847681881}
      swing_knee: {phi_k_sw: 0.21071970316174563, dphi_k_sw: 0.05957959798015035, bias: -0.24211193475475523}
      stance_ankle: {phi_b: -0.07912102354695556, phi_k_st: -0.022350308384343327, phi_a_st: 0.1698031960607572, phi_a_sw: 0.018184421000747526, dphi_t_st: 0.03883062660245603, dphi_il: -0.042796756046342144, dphi_k_st: -0.05785632240584612, dphi_a_st: 0.00537974606820615, dphi_a_sw: -0.0002626286510016685, bias: -0.5299967699011039}
      swing_ankle: {phi_a_sw: -0.040522891162253584, dphi_a_sw: -0.1328677447472406, bias: 0.05242147520314486}
      hip_adduction: {phi_a_st: 0.32735994669191415, dphi_a_st: -0.053491186086778525, phi_roll: 0.08036042753029393, phi_yaw: -0.09185255781107135, phi_add: 0.18358973924617003, dphi_roll: 0.18148658976955803, dphi_yaw: 0.08259263072552797, dphi_add: -0.03839277030316142, bias: 0.19593813023401088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9006523445436367, inter_leg: 0.9533244604097564, stance_knee: 0.9351153993924441, swing_knee: 0.8448322611672744, stance_ankle: 1.0481000256903106, swing_ankle: 1.0131897367167044, hip_adduction: 0.9376429076069037}
    pd_gains:
      upper_body: {kp: 36.95259796710571, kd: 1.14859858674457}
      inter_leg: {kp: 28.164913150204963, kd: 0.22648899383351445}
      stance_knee: {kp: 39.66738792000841, kd: 1.2725667028634595}
      swing_knee: {kp: 2.810650766637875, kd: 0.054206095434887885}
      stance_ankle: {kp: 34.379361573374254, kd: 0.4149552308794529}
      swing_ankle: {kp: 6.821564795792057, kd: 0.2797788109769612}
      hip_adduction: {kp: 15.301808905826025, kd: 1.0750942973598745}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12810517758850978, phi_a_st: -0.46621892685222593, dphi_b: -0.05230277110377674, dphi_k_st: 0.17145743514350043, dphi_k_sw: 0.016585212163820563, dphi_a_st: 0.06748559226948199, bias: -0.4207443893517466}
      inter_leg: {phi_t_st: 0.1233563943857874, phi_il: 0.0897215058641133, phi_k_st: 0.043260916757761156, phi_k_sw: -0.15326874834102586, phi_a_st: 0.22642800463735202, dphi_il: -0.33943583189314447, bias: 0.6089688648855411}
      stance_knee: {phi_k_st: -0.1216525840843718, dphi_k_st: 0.21497159826901416, bias: 0.1051722686831106}
      swing_knee: {phi_k_sw: 0.2190340505642408, dphi_k_sw: 0.0692806520034671, bias: -0.2527263867446089}
      stance_ankle: {phi_b: -0.07178060536878533, phi_k_st: -0.0412594872719919, phi_a_st: 0.17489482598260764, phi_a_sw: 0.02979313988375046, dphi_t_st: 0.045274778354600725, dphi_il: -0.023572691911635767, dphi_k_st: -0.07489713980002631, dphi_a_st: 0.01223225874173909, dphi_a_sw: 0.016119880338055146, bias: -0.5037119555401512}
      swing_ankle: {phi_a_sw: -0.07515264442471312, dphi_a_sw: -0.12849040666366485, bias: 0.04477227981077445}
      hip_adduction: {phi_a_st: 0.32559227810668306, dphi_a_st: -0.07914055760476689, phi_roll: 0.06251187416326914, phi_yaw: -0.0788452944119865, phi_add: 0.21050659235971375, dphi_roll: 0.18666955437199176, dphi_yaw: 0.08819894809706957, dphi_add: -0.029420194473195303, bias: 0.19916908223270005}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211690222710334, inter_leg: 0.9482439697844909, stance_knee: 0.901604898262976, swing_knee: 0.8651582247690555, stance_ankle: 1.0250612904131198, swing_ankle: 1.0048428926556512, hip_adduction: 0.9588759171781935}
    pd_gains:
      upper_body: {kp: 36.92760965452446, kd: 1.1730196082465212}
      inter_leg: {kp: 28.12663782157522, kd: 0.22916619363291657}
      stance_knee: {kp: 39.70022322661694, kd: 1.2781771437136347}
      swing_knee: {kp: 2.800523346130745, kd: 0.039651036862785725}
      stance_ankle: {kp: 34.37611433906557, kd: 0.4324734024986029}
      swing_ankle: {kp: 6.805857909192158, kd: 0.31975871741547135}
      hip_adduction: {kp: 15.343397829763223, kd: 1.0792621212139268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13618926489342045, phi_a_st: -0.4710962372653402, dphi_b: -0.03273707337880041, dphi_k_st: 0.13757336615485186, dphi_k_sw: 0.008120723122947844, dphi_a_st: 0.08394978896975216, bias: -0.4155850230492951}
      inter_leg: {phi_t_st: 0.07976855469062975, phi_il: 0.07140926635936133, phi_k_st: 0.01827157777729703, phi_k_sw: -0.17128438640249138, phi_a_st: 0.2079855770356334, dphi_il: -0.35976798315791036, bias: 0.5953994265398579}
      stance_knee: {phi_k_st: -0.10697692067295349, dphi_k_st: 0.22217530620240913, bias: 0.10821229960176634}
      swing_knee: {phi_k_sw: 0.21523048848541138, dphi_k_sw: 0.06688427339349338, bias: -0.25034711728211456}
      stance_ankle: {phi_b: -0.07886835473362686, phi_k_st: -0.017645988785845477, phi_a_st: 0.16711869371807314, phi_a_sw: 0.027472388053767605, dphi_t_st: 0.06036253872117547, dphi_il: -0.06910308880290415, dphi_k_st: -0.04274368333899778, dphi_a_st: 0.004544078015989186, dphi_a_sw: 0.006131267011703959, bias: -0.5147372357940335}
      swing_ankle: {phi_a_sw: -0.05124785491864152, dphi_a_sw: -0.13581629106621274, bias: 0.08337062225687872}
      hip_adduction: {phi_a_st: 0.31703756986500664, dphi_a_st: -0.04701613721542428, phi_roll: 0.06556826650860628, phi_yaw: -0.08186066430284993, phi_add: 0.20903132684039116, dphi_roll: 0.18457129806346145, dphi_yaw: 0.09073216772799586, dphi_add: -0.02867584447256395, bias: 0.19807969709885948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9412043957931565, inter_leg: 0.9573010688535111, stance_knee: 0.912013486785825, swing_knee: 0.8673589215714167, stance_ankle: 1.0512761272587983, swing_ankle: 0.96394708509741, hip_adduction: 0.9418351135443872}
    pd_gains:
      upper_body: {kp: 36.940936241031665, kd: 1.1504337700670888}
      inter_leg: {kp: 28.16333213362197, kd: 0.25771868617020394}
      stance_knee: {kp: 39.68838194813725, kd: 1.2945608905262165}
      swing_knee: {kp: 2.7933800778262157, kd: 0.07564290314373434}
      stance_ankle: {kp: 34.37632370623182, kd: 0.41041556184748634}
      swing_ankle: {kp: 6.8123003812222525, kd: 0.31073376137797365}
      hip_adduction: {kp: 15.341427061173464, kd: 1.0902288817510766}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14422343260892034, phi_a_st: -0.4710198744661203, dphi_b: -0.050678899653247005, dphi_k_st: 0.1313373849510512, dphi_k_sw: -0.001374971198226147, dphi_a_st: 0.09208827796619486, bias: -0.42441855098865167}
      inter_leg: {phi_t_st: 0.13263654358812474, phi_il: 0.13245397266174067, phi_k_st: 0.02394896460708739, phi_k_sw: -0.14252099468805401, phi_a_st: 0.230888521757946, dphi_il: -0.35397967766985616, bias: 0.6036635016972456}
      stance_knee: {phi_k_st: -0.12596006589721143, dphi_k_st: 0.20435009353240863, bias: 0.12365945176448358}
      swing_knee: {phi_k_sw: 0.22135006618807254, dphi_k_sw: 0.07261383237549142, bias: -0.25039643405812667}
      stance_ankle: {phi_b: -0.06749221174586599, phi_k_st: -0.029333743640021146, phi_a_st: 0.17426634420058298, phi_a_sw: 0.026247701191712023, dphi_t_st: 0.02212224963917589, dphi_il: -0.06433658254395928, dphi_k_st: -0.02670884526229509, dphi_a_st: 0.031655023021874035, dphi_a_sw: 0.005146251455342077, bias: -0.5031298217436985}
      swing_ankle: {phi_a_sw: -0.07000140655693647, dphi_a_sw: -0.14059760512860464, bias: 0.05181301495327976}
      hip_adduction: {phi_a_st: 0.30332599809381516, dphi_a_st: -0.0565343397751373, phi_roll: 0.07208528331423673, phi_yaw: -0.10134324905920555, phi_add: 0.2153693422474611, dphi_roll: 0.1922379269284499, dphi_yaw: 0.07816017973562628, dphi_add: -0.04277437361509265, bias: 0.18480129936100945}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9522180448657842, inter_leg: 0.9504144172643828, stance_knee: 0.9077599003716761, swing_knee: 0.8899785602911701, stance_ankle: 1.0566464745421356, swing_ankle: 0.9680103354452152, hip_adduction: 0.9399415920522056}
    pd_gains:
      upper_body: {kp: 36.96066604100682, kd: 1.1837664859508854}
      inter_leg: {kp: 28.157786377921123, kd: 0.2422653547393627}
      stance_knee: {kp: 39.68714327997455, kd: 1.2999795661463316}
      swing_knee: {kp: 2.8211238878912743, kd: 0.07212233411888713}
      stance_ankle: {kp: 34.38522485684083, kd: 0.4188367902757566}
      swing_ankle: {kp: 6.799267340762334, kd: 0.28090243101997275}
      hip_adduction: {kp: 15.338217813043537, kd: 1.0727077193343901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13228403896826413, phi_a_st: -0.475464355113331, dphi_b: -0.06509740278067538, dphi_k_st: 0.13610345844668842, dphi_k_sw: 0.0008253631360887201, dphi_a_st: 0.0835103563278076, bias: -0.4172715424992596}
      inter_leg: {phi_t_st: 0.13431502079221685, phi_il: 0.1368657912884479, phi_k_st: 0.0362086566702709, phi_k_sw: -0.18024089755205575, phi_a_st: 0.226531822773166, dphi_il: -0.3503954727408459, bias: 0.5948287132394446}
      stance_knee: {phi_k_st: -0.11204130362629082, dphi_k_st: 0.23531732455696489, bias: 0.12402228159604574}
      swing_knee: {phi_k_sw: 0.20895539923802225, dphi_k_sw: 0.08804068807067665, bias: -0.240175644446275}
      stance_ankle: {phi_b: -0.054154609972199855, phi_k_st: -0.00869078310131813, phi_a_st: 0.17760918558978603, phi_a_sw: 0.012037612274429215, dphi_t_st: 0.01567143315415051, dphi_il: -0.03634337264403904, dphi_k_st: -0.04624121048699152, dphi_a_st: 0.038257924378281905, dphi_a_sw: 0.0041058286112116696, bias: -0.512993417789797}
      swing_ankle: {phi_a_sw: -0.06644410078180034, dphi_a_sw: -0.13210546930945638, bias: 0.05378701048181184}
      hip_adduction: {phi_a_st: 0.31241123676690147, dphi_a_st: -0.05651724352590628, phi_roll: 0.07326460445540009, phi_yaw: -0.07435621163566382, phi_add: 0.21175288251591343, dphi_roll: 0.18276161176724096, dphi_yaw: 0.08692516178853724, dphi_add: -0.05795528497498037, bias: 0.20012950625230297}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9127977170039844, inter_leg: 0.9675671653273198, stance_knee: 0.9236322399409778, swing_knee: 0.829036582660384, stance_ankle: 1.0543183627389687, swing_ankle: 0.9696561442593558, hip_adduction: 0.9289281509471297}
    pd_gains:
      upper_body: {kp: 36.9218567846975, kd: 1.1695068612320367}
      inter_leg: {kp: 28.108461147743878, kd: 0.24915020067404337}
      stance_knee: {kp: 39.650503648405206, kd: 1.2935572481594892}
      swing_knee: {kp: 2.80523982139171, kd: 0.0674491869803501}
      stance_ankle: {kp: 34.37385219781781, kd: 0.39880596565931264}
      swing_ankle: {kp: 6.779003141497204, kd: 0.28479360759543}
      hip_adduction: {kp: 15.342540087232635, kd: 1.0472606459169753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14180769828554518, phi_a_st: -0.4816927962378892, dphi_b: -0.05134276936358601, dphi_k_st: 0.13735322449029108, dphi_k_sw: 0.019784218228471498, dphi_a_st: 0.07083300703312846, bias: -0.419205728086789}
      inter_leg: {phi_t_st: 0.11885096884199872, phi_il: 0.13631301730381953, phi_k_st: 0.013155104630022136, phi_k_sw: -0.1495531954281738, phi_a_st: 0.21216438934313353, dphi_il: -0.3429463777188148, bias: 0.6071064403127967}
      stance_knee: {phi_k_st: -0.13049242258356794, dphi_k_st: 0.20892544293251664, bias: 0.12400703713243019}
      swing_knee: {phi_k_sw: 0.221017007494249, dphi_k_sw: 0.08005647363502386, bias: -0.2358802781816268}
      stance_ankle: {phi_b: -0.04745554075973213, phi_k_st: -0.008154137189224007, phi_a_st: 0.16813633213173956, phi_a_sw: 0.027966797948868506, dphi_t_st: 0.03316299751628507, dphi_il: -0.04317793999952549, dphi_k_st: -0.038689534429175096, dphi_a_st: 0.01475489115708226, dphi_a_sw: 0.016497113627271198, bias: -0.500423769598145}
      swing_ankle: {phi_a_sw: -0.06853313264578682, dphi_a_sw: -0.15740262279826314, bias: 0.07702583492297538}
      hip_adduction: {phi_a_st: 0.3076985088977632, dphi_a_st: -0.07392575123292236, phi_roll: 0.06691494249585865, phi_yaw: -0.09175002810313508, phi_add: 0.20259535214617078, dphi_roll: 0.18992290492302852, dphi_yaw: 0.0906514153634772, dphi_add: -0.05277304177435885, bias: 0.20196927653509114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263586262700834, inter_leg: 0.9670358468877089, stance_knee: 0.9113972421627933, swing_knee: 0.8659308393941529, stance_ankle: 1.0388105704263368, swing_ankle: 0.9729109785459358, hip_adduction: 0.9443076369777265}
    pd_gains:
      upper_body: {kp: 36.95085920212362, kd: 1.1849052077008169}
      inter_leg: {kp: 28.168209636724853, kd: 0.24746239673001974}
      stance_knee: {kp: 39.652222656105884, kd: 1.2881392521646713}
      swing_knee: {kp: 2.804525328587277, kd: 0.07617053353209652}
      stance_ankle: {kp: 34.38779713066187, kd: 0.418273359464503}
      swing_ankle: {kp: 6.803970789138174, kd: 0.2893765520010675}
      hip_adduction: {kp: 15.348840361199604, kd: 1.098099508398038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1433356492099972, phi_a_st: -0.4669547995933068, dphi_b: -0.04263577017970578, dphi_k_st: 0.14194337632775125, dphi_k_sw: -0.004387026284056581, dphi_a_st: 0.0577193962548808, bias: -0.4294227177724998}
      inter_leg: {phi_t_st: 0.12693525346274787, phi_il: 0.10625302797936514, phi_k_st: 0.02013601504585267, phi_k_sw: -0.152215234998106, phi_a_st: 0.23449525087490736, dphi_il: -0.35241256561982376, bias: 0.6044850448646072}
      stance_knee: {phi_k_st: -0.10746112275886759, dphi_k_st: 0.1986186666936971, bias: 0.12792798390809973}
      swing_knee: {phi_k_sw: 0.21974548245930386, dphi_k_sw: 0.08615788036404042, bias: -0.24824366712384896}
      stance_ankle: {phi_b: -0.05602449205936798, phi_k_st: -0.033521851445195636, phi_a_st: 0.1907396628597933, phi_a_sw: 0.03665902125496849, dphi_t_st: 0.011860130731891365, dphi_il: -0.06310244549407494, dphi_k_st: -0.03061334616064496, dphi_a_st: 0.002706321042035567, dphi_a_sw: 0.011680084926645346, bias: -0.5025786787644645}
      swing_ankle: {phi_a_sw: -0.04140935990451958, dphi_a_sw: -0.16621730853641498, bias: 0.05356993534362671}
      hip_adduction: {phi_a_st: 0.30850544143605785, dphi_a_st: -0.06631839696850925, phi_roll: 0.09053822779244455, phi_yaw: -0.10683264356013254, phi_add: 0.21480194828642754, dphi_roll: 0.19780397157884363, dphi_yaw: 0.0858020926857824, dphi_add: -0.05105547251472654, bias: 0.19111034867724003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9208258876187408, inter_leg: 0.9468330616127866, stance_knee: 0.9298630006310237, swing_knee: 0.8695390248849604, stance_ankle: 1.0582564205511926, swing_ankle: 1.0062234984432843, hip_adduction: 0.9404063244048833}
    pd_gains:
      upper_body: {kp: 36.925219236341775, kd: 1.177948040942181}
      inter_leg: {kp: 28.16857200718712, kd: 0.25124957547029086}
      stance_knee: {kp: 39.64365987835303, kd: 1.2816800080280937}
      swing_knee: {kp: 2.7960676669256097, kd: 0.06842522542940324}
      stance_ankle: {kp: 34.37107522611175, kd: 0.42844757568313596}
      swing_ankle: {kp: 6.774865590828792, kd: 0.28751625978767736}
      hip_adduction: {kp: 15.338356946695392, kd: 1.0473334129089258}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13458737879123459, phi_a_st: -0.4713567460578368, dphi_b: -0.05830055141017493, dphi_k_st: 0.14108178938461055, dphi_k_sw: -0.002029215792917956, dphi_a_st: 0.0792860269383231, bias: -0.43722646777969865}
      inter_leg: {phi_t_st: 0.1268347209732851, phi_il: 0.1523240127599901, phi_k_st: 0.01899798675478958, phi_k_sw: -0.1652083495957877, phi_a_st: 0.21023603332607121, dphi_il: -0.35938686976166623, bias: 0.611083328634631}
      stance_knee: {phi_k_st: -0.12891318945360508, dphi_k_st: 0.20949831223512794, bias: 0.11718511530969229}
      swing_knee: {phi_k_sw: 0.22049163063509597, dphi_k_sw: 0.08063682710054539, bias: -0.2387331197269644}
      stance_ankle: {phi_b: -0.06162923017345988, phi_k_st: -0.031228263423981183, phi_a_st: 0.18723925641371938, phi_a_sw: 0.01883535524487999, dphi_t_st: 0.038956061712432107, dphi_il: -0.04338189226905057, dphi_k_st: -0.05877056789377672, dphi_a_st: 0.021276817577390805, dphi_a_sw: 0.022665745510588364, bias: -0.4965415444872882}
      swing_ankle: {phi_a_sw: -0.06826200612041104, dphi_a_sw: -0.15052737530906554, bias: 0.08003578646698091}
      hip_adduction: {phi_a_st: 0.3069428578398166, dphi_a_st: -0.07003570107069991, phi_roll: 0.0889502184306123, phi_yaw: -0.09819199712332179, phi_add: 0.19440690457900295, dphi_roll: 0.19579568378225828, dphi_yaw: 0.0781877151193379, dphi_add: -0.0548846695274233, bias: 0.20201938044004397}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9495612078218006, inter_leg: 0.9553320372093188, stance_knee: 0.9171703841524605, swing_knee: 0.8930896277307191, stance_ankle: 1.0312086030817342, swing_ankle: 1.0144321802718237, hip_adduction: 0.9298074534598991}
    pd_gains:
      upper_body: {kp: 36.939733304800804, kd: 1.1474426332710272}
      inter_leg: {kp: 28.13314996432916, kd: 0.25679995445844894}
      stance_knee: {kp: 39.687097841377074, kd: 1.3159601760649788}
      swing_knee: {kp: 2.8098504778718025, kd: 0.08717271411567262}
      stance_ankle: {kp: 34.35603722749402, kd: 0.3955385803894425}
      swing_ankle: {kp: 6.804829187284397, kd: 0.3042689053067318}
      hip_adduction: {kp: 15.328893562387186, kd: 1.1020508996906564}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12837588753889842, phi_a_st: -0.46871544191411124, dphi_b: -0.03420588916239435, dphi_k_st: 0.1341543066604543, dphi_k_sw: 0.011967749096179866, dphi_a_st: 0.08324796111019205, bias: -0.4366394008865659}
      inter_leg: {phi_t_st: 0.11468506691884262, phi_il: 0.13236134631683374, phi_k_st: 0.03773739029811471, phi_k_sw: -0.16901757264583858, phi_a_st: 0.23714740784251043, dphi_il: -0.353563953834421, bias: 0.5938748827090371}
      stance_knee: {phi_k_st: -0.11941904470513713, dphi_k_st: 0.20691890824226683, bias: 0.11965896077689353}
      swing_knee: {phi_k_sw: 0.21366992831468934, dphi_k_sw: 0.10009548981446387, bias: -0.23004799703791629}
      stance_ankle: {phi_b: -0.06437616773013707, phi_k_st: -0.024566535131149855, phi_a_st: 0.18158105042844477, phi_a_sw: 0.03380849905133741, dphi_t_st: 0.01102807219873127, dphi_il: -0.04456605050980246, dphi_k_st: -0.08811875010518742, dphi_a_st: 0.024327197104217855, dphi_a_sw: 0.0027444638506709694, bias: -0.5323525436057909}
      swing_ankle: {phi_a_sw: -0.042509424181924854, dphi_a_sw: -0.12475259318676066, bias: 0.06828204259204887}
      hip_adduction: {phi_a_st: 0.2838118169776571, dphi_a_st: -0.05365479928542762, phi_roll: 0.07132109110440356, phi_yaw: -0.11080440546397094, phi_add: 0.18499677445137483, dphi_roll: 0.20891312991180916, dphi_yaw: 0.05837146210662664, dphi_add: -0.04478759625070644, bias: 0.2152077800589665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9453834194512473, inter_leg: 0.9574524832237019, stance_knee: 0.9138325428967492, swing_knee: 0.8884895247703314, stance_ankle: 1.0360819159633974, swing_ankle: 1.0045712599557806, hip_adduction: 0.9335467425212769}
    pd_gains:
      upper_body: {kp: 36.93859025567202, kd: 1.1488364245278622}
      inter_leg: {kp: 28.134916410973098, kd: 0.2630236436616793}
      stance_knee: {kp: 39.69017656288415, kd: 1.319030241100094}
      swing_knee: {kp: 2.8158611292388596, kd: 0.08991544310770368}
      stance_ankle: {kp: 34.35613418373517, kd: 0.39245313508328067}
      swing_ankle: {kp: 6.802778085376209, kd: 0.29386239092800875}
      hip_adduction: {kp: 15.323952762150398, kd: 1.102781659807901}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12869793885978684, phi_a_st: -0.4682416258584765, dphi_b: -0.03423308999431923, dphi_k_st: 0.12894956845207237, dphi_k_sw: 0.014514804724839767, dphi_a_st: 0.08010471622305235, bias: -0.42596715215648556}
      inter_leg: {phi_t_st: 0.1164452177212397, phi_il: 0.12786919017224896, phi_k_st: 0.0320846300317561, phi_k_sw: -0.16212979828901977, phi_a_st: 0.2414569799641651, dphi_il: -0.3607000595233311, bias: 0.5874271888252873}
      stance_knee: {phi_k_st: -0.1160814939718231, dphi_k_st: 0.20918271292651944, bias: 0.12482282388881352}
      swing_knee: {phi_k_sw: 0.21369688049546148, dphi_k_sw: 0.1022374868970739, bias: -0.23190107654033773}
      stance_ankle: {phi_b: -0.06836167655611079, phi_k_st: -0.02155788060283416, phi_a_st: 0.18646590711575983, phi_a_sw: 0.025980125373984038, dphi_t_st: 0.01634570776822455, dphi_il: -0.056480079280856514, dphi_k_st: -0.07692619855424286, dphi_a_st: 0.018641967790867096, dphi_a_sw: 0.00492128351076954, bias: -0.528741640967714}
      swing_ankle: {phi_a_sw: -0.04539436922792849, dphi_a_sw: -0.12163974550652837, bias: 0.060659952890961266}
      hip_adduction: {phi_a_st: 0.27543556936321767, dphi_a_st: -0.06072507545878762, phi_roll: 0.0664331063650542, phi_yaw: -0.1104343712878076, phi_add: 0.18021161949127432, dphi_roll: 0.20584878224164233, dphi_yaw: 0.06565022372978274, dphi_add: -0.04483165739567684, bias: 0.2123445760661296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380990305853399, inter_leg: 0.9563851992155159, stance_knee: 0.912514296169651, swing_knee: 0.8875339744994701, stance_ankle: 1.0333236966404242, swing_ankle: 1.0048681169999554, hip_adduction: 0.9428013755086923}
    pd_gains:
      upper_body: {kp: 36.95697900396868, kd: 1.127043820514749}
      inter_leg: {kp: 28.132718222076516, kd: 0.25933274306907156}
      stance_knee: {kp: 39.6956398431777, kd: 1.3181665986846918}
      swing_knee: {kp: 2.801038194793274, kd: 0.05966971190949514}
      stance_ankle: {kp: 34.35703296553074, kd: 0.38891033187275625}
      swing_ankle: {kp: 6.800010806243999, kd: 0.29383224339814645}
      hip_adduction: {kp: 15.317348970748979, kd: 1.1037364495158384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1286742405292885, phi_a_st: -0.45408940234513345, dphi_b: -0.03395196121918705, dphi_k_st: 0.1352884958236178, dphi_k_sw: 0.009915409731710522, dphi_a_st: 0.07368695904920582, bias: -0.42957743123878483}
      inter_leg: {phi_t_st: 0.11853243837150612, phi_il: 0.13867229428236638, phi_k_st: 0.042919345754104235, phi_k_sw: -0.14969816122489477, phi_a_st: 0.23734199180759877, dphi_il: -0.3805578933893139, bias: 0.5912774605735063}
      stance_knee: {phi_k_st: -0.11423452449286885, dphi_k_st: 0.21998698099632497, bias: 0.12478435476790344}
      swing_knee: {phi_k_sw: 0.21167563181870458, dphi_k_sw: 0.10091784902251048, bias: -0.2312403699808778}
      stance_ankle: {phi_b: -0.06709369099535774, phi_k_st: -0.010567769186578382, phi_a_st: 0.186663353908421, phi_a_sw: 0.026322515604844172, dphi_t_st: 0.010635717231829968, dphi_il: -0.05645945580819813, dphi_k_st: -0.054296251816153565, dphi_a_st: 0.02102387499281931, dphi_a_sw: 0.008713423931341868, bias: -0.5310397236983613}
      swing_ankle: {phi_a_sw: -0.017025259739528793, dphi_a_sw: -0.1386585853366022, bias: 0.05921240909155434}
      hip_adduction: {phi_a_st: 0.31700216809459836, dphi_a_st: -0.061935402659343955, phi_roll: 0.06938046074886757, phi_yaw: -0.09640014033579722, phi_add: 0.1800309920690959, dphi_roll: 0.20040635596655004, dphi_yaw: 0.06730705192239682, dphi_add: -0.03219437695686314, bias: 0.21670746295254126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9142465078731052, inter_leg: 0.9628075208390546, stance_knee: 0.9233904106155523, swing_knee: 0.9016645644906328, stance_ankle: 1.0291507215100193, swing_ankle: 0.9752137972263195, hip_adduction: 0.9495669973140688}
    pd_gains:
      upper_body: {kp: 36.93091852214219, kd: 1.1459592555717433}
      inter_leg: {kp: 28.146394822122577, kd: 0.24525947615883611}
      stance_knee: {kp: 39.67689992040325, kd: 1.275907349528157}
      swing_knee: {kp: 2.8154403555777257, kd: 0.08717271411567262}
      stance_ankle: {kp: 34.37806073815844, kd: 0.4002014106506402}
      swing_ankle: {kp: 6.778694000727534, kd: 0.2962799932613744}
      hip_adduction: {kp: 15.347270907358872, kd: 1.0892503363176296}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13527297593119544, phi_a_st: -0.4627903662385753, dphi_b: -0.06634930620567227, dphi_k_st: 0.13432696149444448, dphi_k_sw: 0.019978054064150135, dphi_a_st: 0.09055100272050422, bias: -0.4416187585319253}
      inter_leg: {phi_t_st: 0.11468506691884262, phi_il: 0.13390845925747635, phi_k_st: 0.01018269816026906, phi_k_sw: -0.14368817187068456, phi_a_st: 0.24384750188226909, dphi_il: -0.35657619638315885, bias: 0.6169368320305322}
      stance_knee: {phi_k_st: -0.13037463168335733, dphi_k_st: 0.21024929013953855, bias: 0.13002747129812406}
      swing_knee: {phi_k_sw: 0.20919370136571294, dphi_k_sw: 0.07219101300540488, bias: -0.25013887857655637}
      stance_ankle: {phi_b: -0.07521364895036947, phi_k_st: -0.04263527914272538, phi_a_st: 0.1733900187776661, phi_a_sw: 0.043965737985835814, dphi_t_st: 0.02385740520246591, dphi_il: -0.050748844404251675, dphi_k_st: -0.04803756353950604, dphi_a_st: 0.026432302080457465, dphi_a_sw: 0.012016547726468482, bias: -0.5219961806305956}
      swing_ankle: {phi_a_sw: -0.08413761522862817, dphi_a_sw: -0.1866307732722341, bias: 0.03872561765940676}
      hip_adduction: {phi_a_st: 0.3325684744719625, dphi_a_st: -0.057231341114215205, phi_roll: 0.07132109110440356, phi_yaw: -0.09766098836446689, phi_add: 0.18935086516715338, dphi_roll: 0.18402312277933877, dphi_yaw: 0.06300141010262117, dphi_add: -0.03597113108606248, bias: 0.21965326548243538}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9187692066198131, inter_leg: 0.9610821736676415, stance_knee: 0.9275871565492226, swing_knee: 0.8681134860338197, stance_ankle: 1.0366240185935411, swing_ankle: 1.021753024896775, hip_adduction: 0.9327173673830637}
    pd_gains:
      upper_body: {kp: 36.9324455215948, kd: 1.2038945067094013}
      inter_leg: {kp: 28.133209346820955, kd: 0.2738031150126398}
      stance_knee: {kp: 39.67342030227118, kd: 1.272185273664206}
      swing_knee: {kp: 2.78938701439933, kd: 0.0779828393926804}
      stance_ankle: {kp: 34.35484420938838, kd: 0.3947274584363316}
      swing_ankle: {kp: 6.7963946910244095, kd: 0.2793261885708838}
      hip_adduction: {kp: 15.315548091835861, kd: 1.1117311015197076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13973937421872457, phi_a_st: -0.45131469508612004, dphi_b: -0.026352685031593062, dphi_k_st: 0.14742342985222642, dphi_k_sw: -0.02354454608000118, dphi_a_st: 0.10371808109294543, bias: -0.4275522401468652}
      inter_leg: {phi_t_st: 0.12640709627951482, phi_il: 0.08224838312261973, phi_k_st: 0.050336981295819566, phi_k_sw: -0.14746281761286545, phi_a_st: 0.1975939284339774, dphi_il: -0.38221221088541213, bias: 0.5857943367364562}
      stance_knee: {phi_k_st: -0.12319628262472782, dphi_k_st: 0.23041001718287982, bias: 0.1199902840272763}
      swing_knee: {phi_k_sw: 0.2172262963226472, dphi_k_sw: 0.1100176100619374, bias: -0.25407809852148916}
      stance_ankle: {phi_b: -0.07015126359465819, phi_k_st: -0.03181269556222221, phi_a_st: 0.18930426696337777, phi_a_sw: 0.021454915726604434, dphi_t_st: 0.01998653322947503, dphi_il: -0.05533154359467138, dphi_k_st: -0.05169821265565469, dphi_a_st: -0.0020783213803340856, dphi_a_sw: 0.011253994663420547, bias: -0.5265823474746819}
      swing_ankle: {phi_a_sw: -0.012667837595929822, dphi_a_sw: -0.1397394874930308, bias: 0.06588266524942873}
      hip_adduction: {phi_a_st: 0.31827788134999235, dphi_a_st: -0.07128189421194174, phi_roll: 0.07117761761616298, phi_yaw: -0.08132207726776502, phi_add: 0.18451928228104206, dphi_roll: 0.19866403136487132, dphi_yaw: 0.06833162294988718, dphi_add: -0.030533935245863276, bias: 0.2159769464378199}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233850288679978, inter_leg: 0.9962425019325462, stance_knee: 0.9141525404121683, swing_knee: 0.8985463856139297, stance_ankle: 1.032396832516166, swing_ankle: 0.9987232114398518, hip_adduction: 0.9493543652310834}
    pd_gains:
      upper_body: {kp: 36.95478027299511, kd: 1.1917497478383574}
      inter_leg: {kp: 28.169800631315898, kd: 0.24519214781340434}
      stance_knee: {kp: 39.67229736827461, kd: 1.2646250003649737}
      swing_knee: {kp: 2.816106180829883, kd: 0.05795168093903197}
      stance_ankle: {kp: 34.384494303243095, kd: 0.42401701372296474}
      swing_ankle: {kp: 6.8409492663242, kd: 0.2880727993463776}
      hip_adduction: {kp: 15.35545435569452, kd: 1.099320003558028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1260137305965457, phi_a_st: -0.4637340562615138, dphi_b: -0.03762845976552749, dphi_k_st: 0.1367158019684794, dphi_k_sw: 0.005019617249743268, dphi_a_st: 0.07488103191066198, bias: -0.4475609476261065}
      inter_leg: {phi_t_st: 0.13018999152094315, phi_il: 0.14192847620641227, phi_k_st: 0.052360374672337257, phi_k_sw: -0.16484015572417451, phi_a_st: 0.19909397621344882, dphi_il: -0.3802419521365864, bias: 0.5868253520545432}
      stance_knee: {phi_k_st: -0.11318476274173744, dphi_k_st: 0.20750967264151937, bias: 0.13061499469465276}
      swing_knee: {phi_k_sw: 0.22089352087594594, dphi_k_sw: 0.10278483932088847, bias: -0.26716303963502636}
      stance_ankle: {phi_b: -0.07269508120514095, phi_k_st: -0.014329625028613105, phi_a_st: 0.19024274988962137, phi_a_sw: 0.024900066091597776, dphi_t_st: 0.036103335378277944, dphi_il: -0.054525807726821404, dphi_k_st: -0.04504576118598297, dphi_a_st: 0.014594738030050364, dphi_a_sw: 0.008411455238287142, bias: -0.5369979843563327}
      swing_ankle: {phi_a_sw: -0.07536406267095147, dphi_a_sw: -0.16297579845901466, bias: 0.05555083877612463}
      hip_adduction: {phi_a_st: 0.32249137714637144, dphi_a_st: -0.054890344202452944, phi_roll: 0.06182506005222388, phi_yaw: -0.09396421603295832, phi_add: 0.19687560178384142, dphi_roll: 0.19003021298215317, dphi_yaw: 0.07465533442135683, dphi_add: -0.03232161412075559, bias: 0.21176567182818182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327225811112051, inter_leg: 0.9629224399129115, stance_knee: 0.9320862070091727, swing_knee: 0.8797243637910258, stance_ankle: 1.0272178709696285, swing_ankle: 1.0119964824059617, hip_adduction: 0.9579145647589746}
    pd_gains:
      upper_body: {kp: 36.956674445606254, kd: 1.1472564830326684}
      inter_leg: {kp: 28.124954348042728, kd: 0.23921839661906025}
      stance_knee: {kp: 39.70792776097623, kd: 1.2453011593862808}
      swing_knee: {kp: 2.803336937908399, kd: 0.06814544672167476}
      stance_ankle: {kp: 34.370409257569314, kd: 0.4157523313857298}
      swing_ankle: {kp: 6.801270456706506, kd: 0.29001072805097733}
      hip_adduction: {kp: 15.347145018069645, kd: 1.0778415127602936}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12628689973700968, phi_a_st: -0.4670176154847498, dphi_b: -0.04588893620022859, dphi_k_st: 0.1397471791266772, dphi_k_sw: 0.008789761883772116, dphi_a_st: 0.09030179819859951, bias: -0.4275090947911673}
      inter_leg: {phi_t_st: 0.12412142834705804, phi_il: 0.13666941723496662, phi_k_st: 0.034168527283405865, phi_k_sw: -0.14688372612656186, phi_a_st: 0.24258929371658702, dphi_il: -0.35405161751402175, bias: 0.5906918666254817}
      stance_knee: {phi_k_st: -0.121053260291757, dphi_k_st: 0.20541496554763508, bias: 0.12183559479343699}
      swing_knee: {phi_k_sw: 0.22871695044198323, dphi_k_sw: 0.10667427613602455, bias: -0.27709016399197123}
      stance_ankle: {phi_b: -0.05095095479152858, phi_k_st: -0.012708192941985691, phi_a_st: 0.17723118625339035, phi_a_sw: 0.040160435911699384, dphi_t_st: -0.008005558602144629, dphi_il: -0.0601015999981885, dphi_k_st: -0.06481564562654361, dphi_a_st: 0.011479191778520678, dphi_a_sw: 0.008429716707642502, bias: -0.5318958941926288}
      swing_ankle: {phi_a_sw: -0.023855858559806528, dphi_a_sw: -0.13722186527945007, bias: 0.06429697260502017}
      hip_adduction: {phi_a_st: 0.3015580361863981, dphi_a_st: -0.06253113838580535, phi_roll: 0.05385377329536764, phi_yaw: -0.09256967325702924, phi_add: 0.1942310068350908, dphi_roll: 0.1875222412849612, dphi_yaw: 0.06382218160207608, dphi_add: -0.04437057536941019, bias: 0.2082568819225855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364972952913494, inter_leg: 0.9521459187242053, stance_knee: 0.8960195678411591, swing_knee: 0.8999757575257374, stance_ankle: 1.0710176871208326, swing_ankle: 1.013256527869799, hip_adduction: 0.9141873567861769}
    pd_gains:
      upper_body: {kp: 36.94112023741079, kd: 1.2004431924338324}
      inter_leg: {kp: 28.15558829942726, kd: 0.2304743820422369}
      stance_knee: {kp: 39.67310743423247, kd: 1.3141220364425696}
      swing_knee: {kp: 2.8041390605357166, kd: 0.06872228364389761}
      stance_ankle: {kp: 34.39663408453289, kd: 0.4020793359572129}
      swing_ankle: {kp: 6.804928497311871, kd: 0.3124209208758229}
      hip_adduction: {kp: 15.360964008834356, kd: 1.0715480696320776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1362042688759681, phi_a_st: -0.4572269436954754, dphi_b: -0.031770647789627696, dphi_k_st: 0.17969181844733836, dphi_k_sw: -0.007502283450050069, dphi_a_st: 0.07962524403755496, bias: -0.42936882982910385}
      inter_leg: {phi_t_st: 0.1266409576253987, phi_il: 0.14797137066630456, phi_k_st: 0.03963811920204864, phi_k_sw: -0.15567512721640622, phi_a_st: 0.2497316620042869, dphi_il: -0.383632063340127, bias: 0.5839053511753521}
      stance_knee: {phi_k_st: -0.11255525630158458, dphi_k_st: 0.23680633151525313, bias: 0.11669637554702514}
      swing_knee: {phi_k_sw: 0.22938341136335483, dphi_k_sw: 0.09525233487560453, bias: -0.22446388008915258}
      stance_ankle: {phi_b: -0.06382078469047175, phi_k_st: -0.024913246233634095, phi_a_st: 0.18542313983458733, phi_a_sw: 0.03883083940221379, dphi_t_st: 0.04544060810042478, dphi_il: -0.05585007515936232, dphi_k_st: -0.05526762006316239, dphi_a_st: -0.006874547659921025, dphi_a_sw: 0.010616035420621877, bias: -0.5241182093604201}
      swing_ankle: {phi_a_sw: -0.009959934952545378, dphi_a_sw: -0.15254672088723314, bias: 0.05682955358673871}
      hip_adduction: {phi_a_st: 0.3266302811708319, dphi_a_st: -0.07544873135145264, phi_roll: 0.09016732555363109, phi_yaw: -0.07732537756141629, phi_add: 0.20362301636875368, dphi_roll: 0.17979219114664705, dphi_yaw: 0.05319863422537495, dphi_add: -0.03393724854053677, bias: 0.2237133619562487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9602944209069216, inter_leg: 0.9673754110015602, stance_knee: 0.8968419070338741, swing_knee: 0.9004891368903392, stance_ankle: 1.0342298526761846, swing_ankle: 0.9995920958327397, hip_adduction: 0.9271705835014526}
    pd_gains:
      upper_body: {kp: 36.91305927441729, kd: 1.1634506320662588}
      inter_leg: {kp: 28.13386618941094, kd: 0.25469593216511727}
      stance_knee: {kp: 39.67289607272752, kd: 1.2782676508129789}
      swing_knee: {kp: 2.8035672628358705, kd: 0.07108709670984331}
      stance_ankle: {kp: 34.35105905691208, kd: 0.39389776210631067}
      swing_ankle: {kp: 6.803035428828285, kd: 0.3024124243389427}
      hip_adduction: {kp: 15.325219494092927, kd: 1.0702416523736866}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13039744858909164, phi_a_st: -0.4480807754159326, dphi_b: -0.051210785343931996, dphi_k_st: 0.15873443431383585, dphi_k_sw: 0.002240346325682782, dphi_a_st: 0.08207982813041526, bias: -0.44367667105516245}
      inter_leg: {phi_t_st: 0.1170841050574699, phi_il: 0.10204862035069409, phi_k_st: 0.058955268400842566, phi_k_sw: -0.16768175592685336, phi_a_st: 0.18107929969498945, dphi_il: -0.3503295185492958, bias: 0.5876633069837345}
      stance_knee: {phi_k_st: -0.11656643457265928, dphi_k_st: 0.2545868261396277, bias: 0.11733087812151889}
      swing_knee: {phi_k_sw: 0.22940390092550822, dphi_k_sw: 0.09169514910338067, bias: -0.27787741168102786}
      stance_ankle: {phi_b: -0.08592934388325574, phi_k_st: -0.040407360889813164, phi_a_st: 0.15683833206352635, phi_a_sw: 0.04284934820134602, dphi_t_st: 0.026096525294046418, dphi_il: -0.04551460119411645, dphi_k_st: -0.0419852795899228, dphi_a_st: 0.020026203616685896, dphi_a_sw: 0.005860161456744477, bias: -0.5323983102286567}
      swing_ankle: {phi_a_sw: -0.06347395829834704, dphi_a_sw: -0.14552595135037244, bias: 0.051510069847812597}
      hip_adduction: {phi_a_st: 0.3195524900337274, dphi_a_st: -0.0751454112081567, phi_roll: 0.07720451796590334, phi_yaw: -0.0725437761775166, phi_add: 0.22653986116613567, dphi_roll: 0.19753249417660096, dphi_yaw: 0.08246903644179104, dphi_add: -0.04049484882237268, bias: 0.2147806877271775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92590338935617, inter_leg: 0.974669012422559, stance_knee: 0.9432901665291663, swing_knee: 0.8694026647532274, stance_ankle: 1.0306475227355125, swing_ankle: 1.0047507262197652, hip_adduction: 0.9570006278803738}
    pd_gains:
      upper_body: {kp: 36.959322448935644, kd: 1.1149913152115807}
      inter_leg: {kp: 28.133830831317507, kd: 0.275555670198865}
      stance_knee: {kp: 39.72103911770298, kd: 1.246576443610098}
      swing_knee: {kp: 2.793363915537769, kd: 0.08600842903749087}
      stance_ankle: {kp: 34.3673820475742, kd: 0.41224321494148775}
      swing_ankle: {kp: 6.803056738148517, kd: 0.3260489709547126}
      hip_adduction: {kp: 15.350161402129004, kd: 1.0795198968826576}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1518193606214437, phi_a_st: -0.45965124023451503, dphi_b: -0.05368256262666566, dphi_k_st: 0.16399160364887033, dphi_k_sw: -0.0018333975700855262, dphi_a_st: 0.10491508410777535, bias: -0.41606422128654336}
      inter_leg: {phi_t_st: 0.12585380898007176, phi_il: 0.13622092640350114, phi_k_st: 0.03112119955360105, phi_k_sw: -0.14777398581074538, phi_a_st: 0.23625564839779326, dphi_il: -0.36737682810717925, bias: 0.6039195932534442}
      stance_knee: {phi_k_st: -0.12569447145019605, dphi_k_st: 0.21885592448882052, bias: 0.12825219839903973}
      swing_knee: {phi_k_sw: 0.21648706533169448, dphi_k_sw: 0.10868922572853539, bias: -0.23534860391677037}
      stance_ankle: {phi_b: -0.05187972163247117, phi_k_st: -0.014486715164738335, phi_a_st: 0.19191046313966711, phi_a_sw: 0.036819308607692294, dphi_t_st: 0.041409146902572566, dphi_il: -0.05301401697010752, dphi_k_st: -0.04370740956244559, dphi_a_st: -0.0007773696839639471, dphi_a_sw: 0.019508100378948796, bias: -0.5213087329669746}
      swing_ankle: {phi_a_sw: 0.00026172230869086577, dphi_a_sw: -0.1145929357555145, bias: 0.06098007906616379}
      hip_adduction: {phi_a_st: 0.31083130537923137, dphi_a_st: -0.07740456760506124, phi_roll: 0.06255637926742222, phi_yaw: -0.09176275810862736, phi_add: 0.17013528531213332, dphi_roll: 0.1951134949227074, dphi_yaw: 0.06080087717549599, dphi_add: -0.05605567108368446, bias: 0.21747814997141507}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211199932730388, inter_leg: 0.9711122214998302, stance_knee: 0.9366293232580656, swing_knee: 0.8651690988092694, stance_ankle: 1.033905256873549, swing_ankle: 0.9977230161335728, hip_adduction: 0.955703330310003}
    pd_gains:
      upper_body: {kp: 36.95971325321501, kd: 1.1186277379000213}
      inter_leg: {kp: 28.13214166463918, kd: 0.2762599790506783}
      stance_knee: {kp: 39.71454350369308, kd: 1.2382479663736898}
      swing_knee: {kp: 2.800592726480611, kd: 0.0836116394625369}
      stance_ankle: {kp: 34.37567026038973, kd: 0.4137509690146441}
      swing_ankle: {kp: 6.800061381614072, kd: 0.32441350607956126}
      hip_adduction: {kp: 15.348053491345782, kd: 1.083447713734317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1559532529763142, phi_a_st: -0.4538613812673415, dphi_b: -0.051168770551674535, dphi_k_st: 0.16784865131896495, dphi_k_sw: -0.006216954366540604, dphi_a_st: 0.10606655870551189, bias: -0.4206328896839237}
      inter_leg: {phi_t_st: 0.12463550872633102, phi_il: 0.14227135920306727, phi_k_st: 0.037754106049901495, phi_k_sw: -0.14091765417048358, phi_a_st: 0.2370011489526885, dphi_il: -0.36421256077812014, bias: 0.5996733554516888}
      stance_knee: {phi_k_st: -0.1239582206170924, dphi_k_st: 0.21542919691564494, bias: 0.1328859921777077}
      swing_knee: {phi_k_sw: 0.21852505604434547, dphi_k_sw: 0.10766467315119209, bias: -0.23752061159437948}
      stance_ankle: {phi_b: -0.049344233435478974, phi_k_st: -0.018375311463093024, phi_a_st: 0.1914459417995927, phi_a_sw: 0.040314618254279816, dphi_t_st: 0.03465891570590664, dphi_il: -0.04944833580216918, dphi_k_st: -0.04384539832524734, dphi_a_st: 0.00044567782956088245, dphi_a_sw: 0.02140772706175222, bias: -0.5145932762898439}
      swing_ankle: {phi_a_sw: -0.001428538863387745, dphi_a_sw: -0.10433868004887442, bias: 0.0592560441246066}
      hip_adduction: {phi_a_st: 0.310140435889087, dphi_a_st: -0.0701130958458501, phi_roll: 0.06315866591319122, phi_yaw: -0.09426943203209288, phi_add: 0.16847326256722914, dphi_roll: 0.1993414457191559, dphi_yaw: 0.05686073027200665, dphi_add: -0.05741527845797593, bias: 0.21849331109310893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9310985352439458, inter_leg: 0.9579182253621615, stance_knee: 0.882752804475861, swing_knee: 0.8945076383679237, stance_ankle: 1.029924711417967, swing_ankle: 1.0210564097849077, hip_adduction: 0.9158642320366207}
    pd_gains:
      upper_body: {kp: 36.937654160649075, kd: 1.1052017448069724}
      inter_leg: {kp: 28.157323906562123, kd: 0.27508407041311767}
      stance_knee: {kp: 39.730415150900185, kd: 1.2469894825028658}
      swing_knee: {kp: 2.792256351764772, kd: 0.07245082876956509}
      stance_ankle: {kp: 34.359712238730175, kd: 0.4301679553087084}
      swing_ankle: {kp: 6.813131357769295, kd: 0.28683253759543614}
      hip_adduction: {kp: 15.324116223537269, kd: 1.0670133269885453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13643236755753638, phi_a_st: -0.4506832806849888, dphi_b: -0.044608289980558095, dphi_k_st: 0.15304739657253333, dphi_k_sw: 0.0067218179171285395, dphi_a_st: 0.08569666443076107, bias: -0.44172495952932267}
      inter_leg: {phi_t_st: 0.12111180354424164, phi_il: 0.09289970755274457, phi_k_st: 0.04846841726195451, phi_k_sw: -0.15581678037705124, phi_a_st: 0.22867227470449814, dphi_il: -0.35084054479807536, bias: 0.5927171194605568}
      stance_knee: {phi_k_st: -0.13119378841919221, dphi_k_st: 0.21621062861778323, bias: 0.12968351136558184}
      swing_knee: {phi_k_sw: 0.23345255628959805, dphi_k_sw: 0.11451146541543998, bias: -0.23037989306755394}
      stance_ankle: {phi_b: -0.06394858379883181, phi_k_st: -0.012407287247523147, phi_a_st: 0.16037359180931682, phi_a_sw: 0.05546129513561595, dphi_t_st: 0.023711300531985495, dphi_il: -0.06364891761927127, dphi_k_st: -0.04592125954897365, dphi_a_st: 0.015254396443929953, dphi_a_sw: -0.005659617607381186, bias: -0.5374718098070818}
      swing_ankle: {phi_a_sw: 0.006179858808575531, dphi_a_sw: -0.16178923081558616, bias: 0.0768968266860746}
      hip_adduction: {phi_a_st: 0.294965116997769, dphi_a_st: -0.04461119062003608, phi_roll: 0.07871653890706604, phi_yaw: -0.0920513762277149, phi_add: 0.1980633904085602, dphi_roll: 0.19160910187511157, dphi_yaw: 0.044502613658896614, dphi_add: -0.031947196662042585, bias: 0.2257530988728885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257348180461182, inter_leg: 0.9713022641486632, stance_knee: 0.9400938973611512, swing_knee: 0.8780645017542024, stance_ankle: 1.0361496246827429, swing_ankle: 0.9926714015775956, hip_adduction: 0.9390638977421936}
    pd_gains:
      upper_body: {kp: 36.92629121967044, kd: 1.1661907357675176}
      inter_leg: {kp: 28.131686123674598, kd: 0.26650320328539545}
      stance_knee: {kp: 39.70293472073966, kd: 1.2399278864058623}
      swing_knee: {kp: 2.798923372186388, kd: 0.05659770992819021}
      stance_ankle: {kp: 34.33548156664898, kd: 0.37936981280268556}
      swing_ankle: {kp: 6.806081633024827, kd: 0.28330898664985266}
      hip_adduction: {kp: 15.33503758231706, kd: 1.0814852391924512}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1397985940509316, phi_a_st: -0.45780559765364354, dphi_b: -0.043084739499173415, dphi_k_st: 0.162788278129918, dphi_k_sw: -0.008422758879650452, dphi_a_st: 0.08224643838773728, bias: -0.41370690456204107}
      inter_leg: {phi_t_st: 0.12066056134456704, phi_il: 0.13820501427000068, phi_k_st: 0.03467638933487349, phi_k_sw: -0.14321181830287355, phi_a_st: 0.22177333189069348, dphi_il: -0.36893378776494135, bias: 0.5946823201376039}
      stance_knee: {phi_k_st: -0.11744734825849462, dphi_k_st: 0.22450885986967045, bias: 0.12378799105018906}
      swing_knee: {phi_k_sw: 0.21406504271931423, dphi_k_sw: 0.12327866638603738, bias: -0.277083282292829}
      stance_ankle: {phi_b: -0.05147820620076943, phi_k_st: -0.02096433701970123, phi_a_st: 0.14967067366311454, phi_a_sw: 0.04866825737699381, dphi_t_st: 0.028586559088546026, dphi_il: -0.04255856253717344, dphi_k_st: -0.05871645011549327, dphi_a_st: 0.029383365288168355, dphi_a_sw: 0.012874454078163653, bias: -0.5203621996827326}
      swing_ankle: {phi_a_sw: -0.07860339430794726, dphi_a_sw: -0.16547475547819562, bias: 0.07240023547410342}
      hip_adduction: {phi_a_st: 0.31302624592609885, dphi_a_st: -0.07690297362478866, phi_roll: 0.07859446148792172, phi_yaw: -0.09653630875681458, phi_add: 0.2144948476397718, dphi_roll: 0.22452429690032277, dphi_yaw: 0.07041930185176598, dphi_add: -0.021795174225985637, bias: 0.22757965999245705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9461985454503918, inter_leg: 0.9635889868783523, stance_knee: 0.8738806644136836, swing_knee: 0.899000513700086, stance_ankle: 1.0483050859133933, swing_ankle: 1.0062286954684863, hip_adduction: 0.9731582001720096}
    pd_gains:
      upper_body: {kp: 36.93685595579699, kd: 1.1112993925943602}
      inter_leg: {kp: 28.14275285662829, kd: 0.26538288575164015}
      stance_knee: {kp: 39.695638968619136, kd: 1.307090000908004}
      swing_knee: {kp: 2.794473607681738, kd: 0.06893191432485632}
      stance_ankle: {kp: 34.36745333098831, kd: 0.39928229578540525}
      swing_ankle: {kp: 6.7719804498187814, kd: 0.31412071091707455}
      hip_adduction: {kp: 15.36187266159364, kd: 1.0518563610859666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15481246280475588, phi_a_st: -0.46904122640515067, dphi_b: -0.06355593648458813, dphi_k_st: 0.1585325490691055, dphi_k_sw: 0.016121166761707738, dphi_a_st: 0.10270032848843999, bias: -0.406716072101446}
      inter_leg: {phi_t_st: 0.10893282946215657, phi_il: 0.16194901836146508, phi_k_st: 0.022520195774797795, phi_k_sw: -0.1430892717598456, phi_a_st: 0.2479201332252849, dphi_il: -0.37323998235369493, bias: 0.5848659370008502}
      stance_knee: {phi_k_st: -0.11081420588391275, dphi_k_st: 0.2660720389928703, bias: 0.11278483217649264}
      swing_knee: {phi_k_sw: 0.22535761215360264, dphi_k_sw: 0.11117219027562801, bias: -0.24184988019386125}
      stance_ankle: {phi_b: -0.0578374780337376, phi_k_st: -0.015795067909204298, phi_a_st: 0.1616437510287056, phi_a_sw: 0.033400627549474746, dphi_t_st: 0.02895987546499896, dphi_il: -0.05842649225747777, dphi_k_st: -0.06518844933568929, dphi_a_st: 0.03475143689112498, dphi_a_sw: 0.017078174522344974, bias: -0.5197099988406618}
      swing_ankle: {phi_a_sw: -0.04046031577321562, dphi_a_sw: -0.09910221083468004, bias: 0.07394125516514095}
      hip_adduction: {phi_a_st: 0.32377533631982397, dphi_a_st: -0.08428368661536303, phi_roll: 0.06253342963339101, phi_yaw: -0.09904826612141285, phi_add: 0.18168983258190843, dphi_roll: 0.21561391555963347, dphi_yaw: 0.0656685496403086, dphi_add: -0.02895488513003464, bias: 0.22576448195603788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206692743811427, inter_leg: 0.9366270932906526, stance_knee: 0.9115139259825815, swing_knee: 0.8878676569787759, stance_ankle: 1.072645158869854, swing_ankle: 1.0233400399119152, hip_adduction: 0.9450154160046653}
    pd_gains:
      upper_body: {kp: 36.95394838986341, kd: 1.165616389512489}
      inter_leg: {kp: 28.13149519300974, kd: 0.2519661232005975}
      stance_knee: {kp: 39.671760875067356, kd: 1.3058539421509114}
      swing_knee: {kp: 2.8168201311149894, kd: 0.05377566040853803}
      stance_ankle: {kp: 34.38979345774263, kd: 0.4106397076581463}
      swing_ankle: {kp: 6.816123941619578, kd: 0.2854574128801177}
      hip_adduction: {kp: 15.380517419068202, kd: 1.0701000107472327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12098221481554691, phi_a_st: -0.4285410963594393, dphi_b: -0.05322512308142659, dphi_k_st: 0.14172993790304153, dphi_k_sw: -0.009716286498290637, dphi_a_st: 0.10153702858290918, bias: -0.4323965038373059}
      inter_leg: {phi_t_st: 0.11685405258668971, phi_il: 0.10407588988970579, phi_k_st: 0.032783575698175194, phi_k_sw: -0.15291703750641547, phi_a_st: 0.16032035142764592, dphi_il: -0.3609162018286868, bias: 0.5881776853783699}
      stance_knee: {phi_k_st: -0.12358901704062089, dphi_k_st: 0.2383317598202482, bias: 0.1382653579515601}
      swing_knee: {phi_k_sw: 0.215997138166074, dphi_k_sw: 0.11837802918425307, bias: -0.2602434267358496}
      stance_ankle: {phi_b: -0.06322150526878928, phi_k_st: -0.017510223216791878, phi_a_st: 0.1782447232794599, phi_a_sw: 0.04883100355990398, dphi_t_st: 0.016381861543643197, dphi_il: -0.03873816488816497, dphi_k_st: -0.05604676536009797, dphi_a_st: 0.0022356015340991076, dphi_a_sw: 0.01481192544893236, bias: -0.5417383044518334}
      swing_ankle: {phi_a_sw: 0.009767575456500727, dphi_a_sw: -0.14024510370047175, bias: 0.03353954377658713}
      hip_adduction: {phi_a_st: 0.3319042483988889, dphi_a_st: -0.03733860438084376, phi_roll: 0.08771080818285538, phi_yaw: -0.078604576859446, phi_add: 0.19235306421761023, dphi_roll: 0.18275938166513298, dphi_yaw: 0.06871208134690913, dphi_add: -0.058463313892747365, bias: 0.194353133032258}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493443807419374, inter_leg: 0.9564975699875251, stance_knee: 0.8940686459350665, swing_knee: 0.8747553401373885, stance_ankle: 1.044914482080535, swing_ankle: 1.0079764526311354, hip_adduction: 0.9476380017836624}
    pd_gains:
      upper_body: {kp: 36.96516934007362, kd: 1.1658729144363593}
      inter_leg: {kp: 28.128401299948337, kd: 0.23829211659025948}
      stance_knee: {kp: 39.67599618598672, kd: 1.3076355122271466}
      swing_knee: {kp: 2.8021930953144807, kd: 0.062275687253510764}
      stance_ankle: {kp: 34.398257141212056, kd: 0.4193221012307985}
      swing_ankle: {kp: 6.853316116730093, kd: 0.2765226322817547}
      hip_adduction: {kp: 15.31013712980581, kd: 1.077058726957153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14071397883849732, phi_a_st: -0.4218667854120132, dphi_b: -0.05559243094228149, dphi_k_st: 0.1242425273420281, dphi_k_sw: -0.019761396944182195, dphi_a_st: 0.11296984462128573, bias: -0.4146879939050972}
      inter_leg: {phi_t_st: 0.1103155507881037, phi_il: 0.10316774094070834, phi_k_st: 0.0225100299397532, phi_k_sw: -0.16720629522358707, phi_a_st: 0.1564324511096285, dphi_il: -0.3659877258268126, bias: 0.5997722289626031}
      stance_knee: {phi_k_st: -0.12433223109771575, dphi_k_st: 0.21862642065260665, bias: 0.1265383517491014}
      swing_knee: {phi_k_sw: 0.20951133357177618, dphi_k_sw: 0.10613502087942216, bias: -0.2470230814592105}
      stance_ankle: {phi_b: -0.05719155764401988, phi_k_st: -0.00099189854116968, phi_a_st: 0.16948219119021699, phi_a_sw: 0.018402329066197497, dphi_t_st: 0.029847284424038313, dphi_il: -0.03980352166298736, dphi_k_st: -0.04058810272535386, dphi_a_st: 0.01217353276748086, dphi_a_sw: 0.0018085060165090473, bias: -0.5213027323856061}
      swing_ankle: {phi_a_sw: -0.06925980226340658, dphi_a_sw: -0.14930779199719502, bias: 0.04556469137394789}
      hip_adduction: {phi_a_st: 0.3062027496137594, dphi_a_st: -0.08079025564384602, phi_roll: 0.05234479364938979, phi_yaw: -0.10144387967465737, phi_add: 0.19138499987683466, dphi_roll: 0.1963279479332552, dphi_yaw: 0.05635845901238811, dphi_add: -0.05196953212484803, bias: 0.20821266686482304}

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
    learning_rates: {upper_body: 0.9431050233358897, inter_leg: 0.9396338127515735, stance_knee: 0.898171591108134, swing_knee: 0.9150250619517446, stance_ankle: 1.0196828918200311, swing_ankle: 1.012867765903794, hip_adduction: 0.9310117170977992}
    pd_gains:
      upper_body: {kp: 36.94069659709561, kd: 1.1744856755163153}
      inter_leg: {kp: 28.162894785219553, kd: 0.28657525119397215}
      stance_knee: {kp: 39.707755678020476, kd: 1.3003061876353024}
      swing_knee: {kp: 2.8007245610946883, kd: 0.08519747918749011}
      stance_ankle: {kp: 34.42456650964002, kd: 0.3745671159537675}
      swing_ankle: {kp: 6.7989063843874495, kd: 0.27813165659167294}
      hip_adduction: {kp: 15.357184765332782, kd: 1.0597829316882552}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1506290908004442, phi_a_st: -0.41056787647588533, dphi_b: -0.046089956830463165, dphi_k_st: 0.16880119483406827, dphi_k_sw: 0.004865584874184054, dphi_a_st: 0.052032000843770354, bias: -0.3941071242846916}
      inter_leg: {phi_t_st: 0.11347672212129013, phi_il: 0.13184512101534254, phi_k_st: 0.02345303756665039, phi_k_sw: -0.14487133285734982, phi_a_st: 0.17380680914433333, dphi_il: -0.36521249457819505, bias: 0.5700854050163567}
      stance_knee: {phi_k_st: -0.12249185275975397, dphi_k_st: 0.21255663328014573, bias: 0.11821139883417717}
      swing_knee: {phi_k_sw: 0.1621073379498023, dphi_k_sw: 0.11819044084877407, bias: -0.2509113590457751}
      stance_ankle: {phi_b: -0.05428622491852155, phi_k_st: -0.008613870889365122, phi_a_st: 0.14132242120012956, phi_a_sw: 0.03986930115305286, dphi_t_st: 0.006333306018512679, dphi_il: -0.0697027603241624, dphi_k_st: -0.03958076407996998, dphi_a_st: 0.03138907042311539, dphi_a_sw: 0.005399428493311185, bias: -0.5376885902634251}
      swing_ankle: {phi_a_sw: 0.0056067587045155395, dphi_a_sw: -0.14545400230751665, bias: 0.06277567694568578}
      hip_adduction: {phi_a_st: 0.3056464643582876, dphi_a_st: -0.07689663760733219, phi_roll: 0.08492924740957698, phi_yaw: -0.11315220649365072, phi_add: 0.2228158535431404, dphi_roll: 0.17114597085999975, dphi_yaw: 0.05774859088265035, dphi_add: -0.06739743525912335, bias: 0.1806010654669605}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238862406666921, inter_leg: 0.9651224963280769, stance_knee: 0.9011908987742459, swing_knee: 0.8823970364721304, stance_ankle: 1.0928308583854813, swing_ankle: 1.0272257406196175, hip_adduction: 0.9218064903787421}
    pd_gains:
      upper_body: {kp: 36.942394649843955, kd: 1.1074580788192963}
      inter_leg: {kp: 28.153840883651963, kd: 0.2905956847854043}
      stance_knee: {kp: 39.69548948645579, kd: 1.312032866363088}
      swing_knee: {kp: 2.807993949632194, kd: 0.07682143472425307}
      stance_ankle: {kp: 34.32456550322161, kd: 0.4122112937535882}
      swing_ankle: {kp: 6.793517000856816, kd: 0.3178135197567343}
      hip_adduction: {kp: 15.314932306715294, kd: 1.0756985021072372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14209094751903484, phi_a_st: -0.49424104706869876, dphi_b: -0.05050498760390259, dphi_k_st: 0.13754847079421786, dphi_k_sw: -0.015302483680524642, dphi_a_st: 0.07364928786315957, bias: -0.4243967013467276}
      inter_leg: {phi_t_st: 0.10915310594019624, phi_il: 0.13168304874390416, phi_k_st: 0.03804817638679857, phi_k_sw: -0.15987603260548372, phi_a_st: 0.24104842942877933, dphi_il: -0.3628267931093224, bias: 0.6081073116964802}
      stance_knee: {phi_k_st: -0.12197813938770949, dphi_k_st: 0.27520799397298035, bias: 0.09838433224786702}
      swing_knee: {phi_k_sw: 0.22491094379607748, dphi_k_sw: 0.11553343650055091, bias: -0.24145403629331808}
      stance_ankle: {phi_b: -0.0631366373648792, phi_k_st: -0.0015382019239976548, phi_a_st: 0.15535789686584808, phi_a_sw: 0.06986011342672155, dphi_t_st: 0.038324048133697323, dphi_il: -0.04545719305509671, dphi_k_st: -0.03542920744672799, dphi_a_st: 0.002317129280954424, dphi_a_sw: -0.0028459910543081734, bias: -0.509124695172939}
      swing_ankle: {phi_a_sw: -0.06954135605719979, dphi_a_sw: -0.11658202482570816, bias: 0.0566265563179992}
      hip_adduction: {phi_a_st: 0.31228182396125337, dphi_a_st: -0.08474228282534664, phi_roll: 0.0698437609923642, phi_yaw: -0.10455177887152227, phi_add: 0.1941981683686615, dphi_roll: 0.20053690170010968, dphi_yaw: 0.05451211628749597, dphi_add: -0.022545729806208305, bias: 0.19965056947958376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.929891751390335, inter_leg: 0.9362421278069942, stance_knee: 0.9066993324465297, swing_knee: 0.8861149513335547, stance_ankle: 1.0674770706123948, swing_ankle: 1.000813763621253, hip_adduction: 0.975306150034248}
    pd_gains:
      upper_body: {kp: 36.936207429339646, kd: 1.1753003495300105}
      inter_leg: {kp: 28.14882632911108, kd: 0.2809646379455992}
      stance_knee: {kp: 39.6850632247645, kd: 1.2434363757667763}
      swing_knee: {kp: 2.804989266210957, kd: 0.053196405607941345}
      stance_ankle: {kp: 34.36822537693459, kd: 0.4213139495937815}
      swing_ankle: {kp: 6.792438071326291, kd: 0.2733208775769958}
      hip_adduction: {kp: 15.374454112990234, kd: 1.0753512449560567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14817670679803188, phi_a_st: -0.4377165518480812, dphi_b: -0.04388081145679398, dphi_k_st: 0.15625698484528144, dphi_k_sw: -0.0027147282874504836, dphi_a_st: 0.07938215481062046, bias: -0.40953604691734835}
      inter_leg: {phi_t_st: 0.12442316137373137, phi_il: 0.15438034070507978, phi_k_st: 0.0567342681935147, phi_k_sw: -0.11508809881035556, phi_a_st: 0.23495305255011684, dphi_il: -0.3898171353293912, bias: 0.5841271709400732}
      stance_knee: {phi_k_st: -0.1180012985654152, dphi_k_st: 0.21909704546281086, bias: 0.12232270059476066}
      swing_knee: {phi_k_sw: 0.22499725966980993, dphi_k_sw: 0.11057797336770975, bias: -0.23810738578096105}
      stance_ankle: {phi_b: -0.045378042964424326, phi_k_st: -0.00748475470675488, phi_a_st: 0.16785972338274652, phi_a_sw: 0.03845602323143373, dphi_t_st: 0.034726171356336884, dphi_il: -0.06089748671384239, dphi_k_st: -0.04993659784775928, dphi_a_st: 0.0218746308684207, dphi_a_sw: 0.012556072349765739, bias: -0.5274404343258019}
      swing_ankle: {phi_a_sw: -0.0034415877377348895, dphi_a_sw: -0.12164521826977492, bias: 0.09443053783923773}
      hip_adduction: {phi_a_st: 0.31131705256067155, dphi_a_st: -0.08527620885847882, phi_roll: 0.11193609183472304, phi_yaw: -0.06451929854441361, phi_add: 0.21872023894864193, dphi_roll: 0.2033449872954382, dphi_yaw: 0.04979235219378311, dphi_add: -0.019139010119715548, bias: 0.2174909456632908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311827305984066, inter_leg: 0.9680958460317354, stance_knee: 0.906559219222554, swing_knee: 0.8932604330272448, stance_ankle: 1.0311689929629304, swing_ankle: 1.0039561365970793, hip_adduction: 0.965358086084386}
    pd_gains:
      upper_body: {kp: 36.93024006300161, kd: 1.1689225588178374}
      inter_leg: {kp: 28.136299419444896, kd: 0.27322692621710576}
      stance_knee: {kp: 39.6146153144258, kd: 1.2350055510652647}
      swing_knee: {kp: 2.8029582841047564, kd: 0.048489721682658984}
      stance_ankle: {kp: 34.32872449147014, kd: 0.38788864238952614}
      swing_ankle: {kp: 6.798778682325806, kd: 0.28940864634094643}
      hip_adduction: {kp: 15.310612791239535, kd: 1.07819350521186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1462586560730329, phi_a_st: -0.48186530941738104, dphi_b: -0.05638348946943338, dphi_k_st: 0.15981541571603142, dphi_k_sw: 0.003671963694574615, dphi_a_st: 0.083629860777222, bias: -0.43083239335551704}
      inter_leg: {phi_t_st: 0.12392268636090671, phi_il: 0.14799285578332813, phi_k_st: 0.04610252419666401, phi_k_sw: -0.122439849490758, phi_a_st: 0.17287482926585107, dphi_il: -0.34655985682983875, bias: 0.585073382141651}
      stance_knee: {phi_k_st: -0.12193678118321466, dphi_k_st: 0.2241595441427676, bias: 0.11957250486308661}
      swing_knee: {phi_k_sw: 0.2106739768302939, dphi_k_sw: 0.11486383556467586, bias: -0.23971722081246308}
      stance_ankle: {phi_b: -0.06733216284085884, phi_k_st: -0.013141968441840002, phi_a_st: 0.15543135481350664, phi_a_sw: 0.0622567564014713, dphi_t_st: 0.04333881078093109, dphi_il: -0.07503607889106258, dphi_k_st: -0.03950691239913115, dphi_a_st: 0.009090281014615008, dphi_a_sw: 0.006430677001204522, bias: -0.5225296138692842}
      swing_ankle: {phi_a_sw: -0.029851761291604113, dphi_a_sw: -0.16175243941535342, bias: 0.0441101685103831}
      hip_adduction: {phi_a_st: 0.3174426170905156, dphi_a_st: -0.07926570452912997, phi_roll: 0.09384557029030467, phi_yaw: -0.09975310822398747, phi_add: 0.21927337053592771, dphi_roll: 0.19381017825376656, dphi_yaw: 0.08170422097602406, dphi_add: -0.022615287102736338, bias: 0.22082714309854143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281232984821043, inter_leg: 0.9703813293556883, stance_knee: 0.9018047824824237, swing_knee: 0.8674260892359515, stance_ankle: 1.0510442503309636, swing_ankle: 1.0122265417937155, hip_adduction: 0.971335857499567}
    pd_gains:
      upper_body: {kp: 36.933909521607745, kd: 1.1741369112146034}
      inter_leg: {kp: 28.133370594179016, kd: 0.27659759001497775}
      stance_knee: {kp: 39.67882922251318, kd: 1.3205318544594213}
      swing_knee: {kp: 2.8039352051771735, kd: 0.0671225124500104}
      stance_ankle: {kp: 34.42670173397391, kd: 0.4089360637377857}
      swing_ankle: {kp: 6.8042006215653075, kd: 0.2862768456516017}
      hip_adduction: {kp: 15.38251108894745, kd: 1.0725926828507037}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1515799666666003, phi_a_st: -0.4132157693194142, dphi_b: -0.041092719159722735, dphi_k_st: 0.16407222690207757, dphi_k_sw: 0.007901757615383727, dphi_a_st: 0.03760193169370474, bias: -0.4036597412881249}
      inter_leg: {phi_t_st: 0.11518076583369817, phi_il: 0.14412890623112676, phi_k_st: 0.03546057176707545, phi_k_sw: -0.13995711020107726, phi_a_st: 0.18425925278649435, dphi_il: -0.36869274027980803, bias: 0.5714672746328386}
      stance_knee: {phi_k_st: -0.13491153684233498, dphi_k_st: 0.2194803003370188, bias: 0.1252935072469618}
      swing_knee: {phi_k_sw: 0.2261623474710505, dphi_k_sw: 0.10348478059016655, bias: -0.24117805407586668}
      stance_ankle: {phi_b: -0.07355894056915442, phi_k_st: -0.006852469395235236, phi_a_st: 0.16988642378250915, phi_a_sw: 0.02498839532231477, dphi_t_st: 0.006784571789607375, dphi_il: -0.08073526036625009, dphi_k_st: -0.051497733168398764, dphi_a_st: 0.018794477065755388, dphi_a_sw: 0.0007025455932720228, bias: -0.5412157836618757}
      swing_ankle: {phi_a_sw: -0.0033579913050024316, dphi_a_sw: -0.14052135640141913, bias: 0.046788512043513454}
      hip_adduction: {phi_a_st: 0.3110745958138561, dphi_a_st: -0.07802196120666914, phi_roll: 0.07810810980383606, phi_yaw: -0.08445235818004648, phi_add: 0.21607743593003348, dphi_roll: 0.1684030145506886, dphi_yaw: 0.05828904823431784, dphi_add: -0.056955683368869574, bias: 0.1799833042719827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304614217130297, inter_leg: 0.9622456892260096, stance_knee: 0.9117098068514072, swing_knee: 0.9119881131682447, stance_ankle: 1.039137727527742, swing_ankle: 0.9930708474491202, hip_adduction: 0.9369079928751648}
    pd_gains:
      upper_body: {kp: 36.952623268351566, kd: 1.1771114645443683}
      inter_leg: {kp: 28.12434140946158, kd: 0.22240652020310925}
      stance_knee: {kp: 39.68869139940525, kd: 1.3075331395488967}
      swing_knee: {kp: 2.7880442188896932, kd: 0.06592799149112837}
      stance_ankle: {kp: 34.33995343089552, kd: 0.39732867462715965}
      swing_ankle: {kp: 6.816550397310774, kd: 0.32279735454208386}
      hip_adduction: {kp: 15.377974616478776, kd: 1.075660688939735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15370618200201838, phi_a_st: -0.42213571762202, dphi_b: -0.06570853809266908, dphi_k_st: 0.1605249143699835, dphi_k_sw: -0.009524989189177293, dphi_a_st: 0.07464000702881217, bias: -0.40834498097915695}
      inter_leg: {phi_t_st: 0.0966901219010894, phi_il: 0.14867049662764345, phi_k_st: 0.03398331085803352, phi_k_sw: -0.17532219718894887, phi_a_st: 0.17413275746702783, dphi_il: -0.3769350894689678, bias: 0.5921010406955964}
      stance_knee: {phi_k_st: -0.12271422959567732, dphi_k_st: 0.19269490183865862, bias: 0.10234060891838775}
      swing_knee: {phi_k_sw: 0.23887734915903444, dphi_k_sw: 0.12181403683151576, bias: -0.23544731757790038}
      stance_ankle: {phi_b: -0.06104197866789465, phi_k_st: 0.0011957525761070774, phi_a_st: 0.16574272587523228, phi_a_sw: 0.044843611664039905, dphi_t_st: 0.028482170756238264, dphi_il: -0.0762951162657811, dphi_k_st: -0.05221610325991462, dphi_a_st: 0.033273298630874165, dphi_a_sw: 0.03069282583639501, bias: -0.5296289896045736}
      swing_ankle: {phi_a_sw: 0.010575432484304561, dphi_a_sw: -0.14342295397643756, bias: 0.060169385472825326}
      hip_adduction: {phi_a_st: 0.32269116843038154, dphi_a_st: -0.09121045545007744, phi_roll: 0.07089532724255201, phi_yaw: -0.08760173136460658, phi_add: 0.20976409961587336, dphi_roll: 0.19244292988525702, dphi_yaw: 0.04395337665290607, dphi_add: -0.06338891855707476, bias: 0.23404283749248586}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932644058369383, inter_leg: 0.9734114057294647, stance_knee: 0.8656706135137014, swing_knee: 0.90481620853164, stance_ankle: 1.0826619355837543, swing_ankle: 0.9976506021584485, hip_adduction: 0.9787847036998508}
    pd_gains:
      upper_body: {kp: 36.946872574135455, kd: 1.162210989101046}
      inter_leg: {kp: 28.138245758263125, kd: 0.2590471926811613}
      stance_knee: {kp: 39.6588535427958, kd: 1.2267057884384356}
      swing_knee: {kp: 2.813438897738822, kd: 0.07472802346425146}
      stance_ankle: {kp: 34.39925089802058, kd: 0.41665689001962947}
      swing_ankle: {kp: 6.800109737102056, kd: 0.30273853826301417}
      hip_adduction: {kp: 15.368402484325406, kd: 1.0772461029423337}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13452608550421571, phi_a_st: -0.46715485561096926, dphi_b: -0.03394850386743977, dphi_k_st: 0.12330437277790335, dphi_k_sw: 0.0008697474274669908, dphi_a_st: 0.057518423888862864, bias: -0.4155363715784099}
      inter_leg: {phi_t_st: 0.12514885757652258, phi_il: 0.07340248305697551, phi_k_st: 0.014853125242607401, phi_k_sw: -0.16981699912344222, phi_a_st: 0.2455402772902581, dphi_il: -0.3596480890536605, bias: 0.5919849746511997}
      stance_knee: {phi_k_st: -0.11097290780878574, dphi_k_st: 0.22910659189085497, bias: 0.11404156299071631}
      swing_knee: {phi_k_sw: 0.22448719241228754, dphi_k_sw: 0.10810437686920002, bias: -0.26131197113119503}
      stance_ankle: {phi_b: -0.058552121716553475, phi_k_st: -0.00898781164146637, phi_a_st: 0.17365365388436163, phi_a_sw: 0.047528879627677816, dphi_t_st: 0.009805969902101268, dphi_il: -0.07400243166146778, dphi_k_st: -0.06900404899220815, dphi_a_st: 0.004264734667214927, dphi_a_sw: 0.01890984989447353, bias: -0.5133310089042827}
      swing_ankle: {phi_a_sw: -0.0713849603913994, dphi_a_sw: -0.12402430412032803, bias: 0.07253985961644766}
      hip_adduction: {phi_a_st: 0.31741260123051146, dphi_a_st: -0.06325268930893738, phi_roll: 0.0893989773626096, phi_yaw: -0.11027571252670644, phi_add: 0.22008736889761693, dphi_roll: 0.22080561446978583, dphi_yaw: 0.07072446737320492, dphi_add: -0.04075216928731691, bias: 0.21353679659485095}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9400687161179421, inter_leg: 0.9701745614463502, stance_knee: 0.9035335392066342, swing_knee: 0.8879596665726858, stance_ankle: 1.0275300853694076, swing_ankle: 0.9974225471977299, hip_adduction: 0.939573119537689}
    pd_gains:
      upper_body: {kp: 36.92972594473238, kd: 1.1712881131584039}
      inter_leg: {kp: 28.15387653716662, kd: 0.23544160848407034}
      stance_knee: {kp: 39.65111233248586, kd: 1.2896116463959066}
      swing_knee: {kp: 2.7997577492830255, kd: 0.08107190468065262}
      stance_ankle: {kp: 34.378899373179884, kd: 0.38350565882813165}
      swing_ankle: {kp: 6.811792107537255, kd: 0.2689004323956657}
      hip_adduction: {kp: 15.369679432398776, kd: 1.0735743559507684}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14020193461303873, phi_a_st: -0.45575858471828795, dphi_b: -0.044528046559528425, dphi_k_st: 0.1686057700532386, dphi_k_sw: 0.0070517625986789845, dphi_a_st: 0.07121847229359635, bias: -0.4231881373308264}
      inter_leg: {phi_t_st: 0.12373267480163339, phi_il: 0.13246811721249496, phi_k_st: 0.02709827443512351, phi_k_sw: -0.1702529018025873, phi_a_st: 0.22602264189553167, dphi_il: -0.3472504080229387, bias: 0.5996447540278015}
      stance_knee: {phi_k_st: -0.10664016030844095, dphi_k_st: 0.25465980881538636, bias: 0.1280792391009931}
      swing_knee: {phi_k_sw: 0.19536251843729152, dphi_k_sw: 0.121162262584368, bias: -0.22347202581951522}
      stance_ankle: {phi_b: -0.06800580069348856, phi_k_st: -0.013055832697188224, phi_a_st: 0.15682265278104376, phi_a_sw: 0.02458523092706097, dphi_t_st: 0.020690928864805724, dphi_il: -0.07243253404517305, dphi_k_st: -0.04617388618032738, dphi_a_st: -0.003195227810623548, dphi_a_sw: 0.010272216295172873, bias: -0.5417950718964187}
      swing_ankle: {phi_a_sw: 0.016364175119390877, dphi_a_sw: -0.15508826416044927, bias: 0.03380025090087421}
      hip_adduction: {phi_a_st: 0.316101002994635, dphi_a_st: -0.07266735893849435, phi_roll: 0.07387862784579256, phi_yaw: -0.06637564141114727, phi_add: 0.2224439543716649, dphi_roll: 0.19552320802328174, dphi_yaw: 0.06232261935643196, dphi_add: -0.027041292301588853, bias: 0.19977019900919185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9685166972125945, inter_leg: 0.947902248881542, stance_knee: 0.905426758583712, swing_knee: 0.8775421790481264, stance_ankle: 1.0301546632909448, swing_ankle: 1.0000252111301686, hip_adduction: 0.9693749563928334}
    pd_gains:
      upper_body: {kp: 36.94180769909794, kd: 1.1545410950423751}
      inter_leg: {kp: 28.16730886692654, kd: 0.2588873315432682}
      stance_knee: {kp: 39.685239125417176, kd: 1.2963663218907908}
      swing_knee: {kp: 2.7954464218996002, kd: 0.0881441239425288}
      stance_ankle: {kp: 34.37926487049827, kd: 0.41051487083607524}
      swing_ankle: {kp: 6.802878183963043, kd: 0.2832536228690419}
      hip_adduction: {kp: 15.358908671193728, kd: 1.0621984272365148}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1296153991171441, phi_a_st: -0.48680522910842056, dphi_b: -0.02332641643276542, dphi_k_st: 0.1642746276648074, dphi_k_sw: 0.0035599605145784597, dphi_a_st: 0.04595141451793146, bias: -0.4342281711577064}
      inter_leg: {phi_t_st: 0.12432706393885562, phi_il: 0.12361348966457308, phi_k_st: 0.04358681865557644, phi_k_sw: -0.1583503054339102, phi_a_st: 0.1747215622902557, dphi_il: -0.35485969200568407, bias: 0.5733326079412104}
      stance_knee: {phi_k_st: -0.12638195396519422, dphi_k_st: 0.2270624736582588, bias: 0.10057284562355585}
      swing_knee: {phi_k_sw: 0.21310662416111237, dphi_k_sw: 0.10421804601623169, bias: -0.22511081100815092}
      stance_ankle: {phi_b: -0.06408846856394121, phi_k_st: 0.0035541561747127895, phi_a_st: 0.15688736629160105, phi_a_sw: 0.057864088765608473, dphi_t_st: 0.0422610840924358, dphi_il: -0.05097169025497207, dphi_k_st: -0.009399480710949079, dphi_a_st: 0.006194425758365209, dphi_a_sw: 0.007606382757053207, bias: -0.49296084942957674}
      swing_ankle: {phi_a_sw: -0.08142335370460879, dphi_a_sw: -0.1603623737910671, bias: 0.053674015242872755}
      hip_adduction: {phi_a_st: 0.3107517045482089, dphi_a_st: -0.08444636682578867, phi_roll: 0.07018256223735496, phi_yaw: -0.09227585944649484, phi_add: 0.17046734591672705, dphi_roll: 0.1906058723862353, dphi_yaw: 0.04936260044752599, dphi_add: -0.04566378317104526, bias: 0.2314318978140777}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329467148126218, inter_leg: 0.9632611955568137, stance_knee: 0.8413395434204249, swing_knee: 0.9052797011230023, stance_ankle: 1.0423648079214234, swing_ankle: 1.0024142978217352, hip_adduction: 0.9216270755389099}
    pd_gains:
      upper_body: {kp: 36.91931008659138, kd: 1.0941108806786188}
      inter_leg: {kp: 28.132182243892334, kd: 0.2186406343019933}
      stance_knee: {kp: 39.68544441732524, kd: 1.2923120364127823}
      swing_knee: {kp: 2.790629919611412, kd: 0.09131429857827793}
      stance_ankle: {kp: 34.36062912411709, kd: 0.3933561347429158}
      swing_ankle: {kp: 6.8158610480835, kd: 0.32332349695854706}
      hip_adduction: {kp: 15.330637212478731, kd: 1.088925677793806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14808514858656843, phi_a_st: -0.4727952217655542, dphi_b: -0.0652457036309877, dphi_k_st: 0.13460780890801474, dphi_k_sw: -0.004609865856831369, dphi_a_st: 0.0757735950109802, bias: -0.4062842987955285}
      inter_leg: {phi_t_st: 0.09935069454910331, phi_il: 0.11238203477592058, phi_k_st: 0.0453450172627539, phi_k_sw: -0.17762077026267328, phi_a_st: 0.25182189281788653, dphi_il: -0.3789432851930335, bias: 0.6058757085286032}
      stance_knee: {phi_k_st: -0.12238047178624374, dphi_k_st: 0.19269936079831865, bias: 0.09925404961359412}
      swing_knee: {phi_k_sw: 0.23758757069211797, dphi_k_sw: 0.13998054387959463, bias: -0.2389425260102053}
      stance_ankle: {phi_b: -0.07178805143134526, phi_k_st: 0.00021303022634144159, phi_a_st: 0.1775406500172629, phi_a_sw: 0.059442222559793166, dphi_t_st: 0.0246607092305254, dphi_il: -0.07671559967035556, dphi_k_st: -0.05339376400988287, dphi_a_st: 0.024825559014984372, dphi_a_sw: 0.02433705724050052, bias: -0.48965564183368865}
      swing_ankle: {phi_a_sw: -0.042705202683574375, dphi_a_sw: -0.17358011101889617, bias: 0.06322471826794651}
      hip_adduction: {phi_a_st: 0.32654427025464494, dphi_a_st: -0.09149863331309463, phi_roll: 0.08318411371160973, phi_yaw: -0.0975458997705211, phi_add: 0.19205934176909786, dphi_roll: 0.2028596613669871, dphi_yaw: 0.04528826255072846, dphi_add: -0.069510592864854, bias: 0.2348739026169129}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306565754534797, inter_leg: 0.9694522345605391, stance_knee: 0.9185096179545225, swing_knee: 0.8577121922463892, stance_ankle: 1.0878502411811624, swing_ankle: 0.9808542629768927, hip_adduction: 0.9433674349196595}
    pd_gains:
      upper_body: {kp: 36.93863895252517, kd: 1.1634369513539113}
      inter_leg: {kp: 28.125604953676085, kd: 0.27182102822517457}
      stance_knee: {kp: 39.65905067455562, kd: 1.3308635258866854}
      swing_knee: {kp: 2.7964875857741465, kd: 0.061424337273593956}
      stance_ankle: {kp: 34.34677262497025, kd: 0.37493045153380844}
      swing_ankle: {kp: 6.814214602444026, kd: 0.28421079359652085}
      hip_adduction: {kp: 15.371167372215172, kd: 1.074188014963683}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11750508128600293, phi_a_st: -0.4600878693349785, dphi_b: -0.03417371048764992, dphi_k_st: 0.13989630073128712, dphi_k_sw: -0.024927059093297194, dphi_a_st: 0.08887744592419612, bias: -0.4209527796798388}
      inter_leg: {phi_t_st: 0.10976335716585732, phi_il: 0.16041633594852286, phi_k_st: 0.015446514154000085, phi_k_sw: -0.1539440731935491, phi_a_st: 0.2337230571388453, dphi_il: -0.36436258353561085, bias: 0.5813560784233345}
      stance_knee: {phi_k_st: -0.12389554226750486, dphi_k_st: 0.22818912626373572, bias: 0.11013010497050105}
      swing_knee: {phi_k_sw: 0.21483758004808115, dphi_k_sw: 0.10571358267433291, bias: -0.28312129945350833}
      stance_ankle: {phi_b: -0.06609602339939653, phi_k_st: 0.009717781805854819, phi_a_st: 0.1725446037462349, phi_a_sw: 0.05952783645814316, dphi_t_st: 0.027549700657562546, dphi_il: -0.058894610073814566, dphi_k_st: -0.052572145732059095, dphi_a_st: 0.00791206012188633, dphi_a_sw: -0.0036167584142147748, bias: -0.5174021020155012}
      swing_ankle: {phi_a_sw: -0.062206198789798155, dphi_a_sw: -0.15123147174036827, bias: 0.07037041197603748}
      hip_adduction: {phi_a_st: 0.3193034471747722, dphi_a_st: -0.08622114644814527, phi_roll: 0.06560082947321504, phi_yaw: -0.1255545864475168, phi_add: 0.17252377541522643, dphi_roll: 0.19029846706904233, dphi_yaw: 0.04670700819806418, dphi_add: -0.011952561901865682, bias: 0.23828075185344577}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364488254717698, inter_leg: 0.974784913349265, stance_knee: 0.9155311102046958, swing_knee: 0.8742414951208466, stance_ankle: 1.0663134482243597, swing_ankle: 0.9971212958532254, hip_adduction: 0.9405253680016864}
    pd_gains:
      upper_body: {kp: 36.94670653626781, kd: 1.1725390095147195}
      inter_leg: {kp: 28.1439986753865, kd: 0.2699404771752706}
      stance_knee: {kp: 39.65597704971283, kd: 1.2429450105173618}
      swing_knee: {kp: 2.804801619686376, kd: 0.06437806298151057}
      stance_ankle: {kp: 34.41338541707089, kd: 0.38010343728613244}
      swing_ankle: {kp: 6.813010146297796, kd: 0.2835370230252394}
      hip_adduction: {kp: 15.385335535394997, kd: 1.0838114974865345}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11432105581149754, phi_a_st: -0.45999104049171646, dphi_b: -0.048177768080939085, dphi_k_st: 0.12316622879953346, dphi_k_sw: -0.018629881024594546, dphi_a_st: 0.08267867125249087, bias: -0.4212651666679188}
      inter_leg: {phi_t_st: 0.11966840390091059, phi_il: 0.14967557934551765, phi_k_st: 0.036530289349211764, phi_k_sw: -0.1548809024561112, phi_a_st: 0.17164247629598733, dphi_il: -0.37780655264426616, bias: 0.5866612583917113}
      stance_knee: {phi_k_st: -0.12259754648492617, dphi_k_st: 0.22906647561295984, bias: 0.13307809637486612}
      swing_knee: {phi_k_sw: 0.22671581806956462, dphi_k_sw: 0.11024238977224297, bias: -0.2789021419478508}
      stance_ankle: {phi_b: -0.05567968772780214, phi_k_st: -0.006634566060942697, phi_a_st: 0.18082421495675982, phi_a_sw: 0.05104964146202158, dphi_t_st: 0.015191489449281727, dphi_il: -0.06527273927867103, dphi_k_st: -0.05212233955050038, dphi_a_st: 4.555333179304035e-05, dphi_a_sw: 0.0018515122898562879, bias: -0.518888567963311}
      swing_ankle: {phi_a_sw: 0.01784994977178194, dphi_a_sw: -0.16780934213645188, bias: 0.06573527095167925}
      hip_adduction: {phi_a_st: 0.30829858915568925, dphi_a_st: -0.08021629476282635, phi_roll: 0.0903636267312288, phi_yaw: -0.08713259174611435, phi_add: 0.18674407404567092, dphi_roll: 0.18402031225471152, dphi_yaw: 0.07039143860668191, dphi_add: -0.015072896485445707, bias: 0.2219498656725527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.922377684299519, inter_leg: 0.9599508340022345, stance_knee: 0.8887802683207476, swing_knee: 0.8814959269502617, stance_ankle: 1.0471211026301335, swing_ankle: 1.010539456833647, hip_adduction: 0.9311625159368405}
    pd_gains:
      upper_body: {kp: 36.93194566621489, kd: 1.107709117421326}
      inter_leg: {kp: 28.144422330400417, kd: 0.2778241456594863}
      stance_knee: {kp: 39.698773289412756, kd: 1.2640532002923193}
      swing_knee: {kp: 2.80111958068911, kd: 0.0475156659529001}
      stance_ankle: {kp: 34.33031420994164, kd: 0.421875924321282}
      swing_ankle: {kp: 6.797619470942522, kd: 0.3007637271449061}
      hip_adduction: {kp: 15.353721322750449, kd: 1.0763564212354084}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14267744240952962, phi_a_st: -0.48233615090378706, dphi_b: -0.062113474233048444, dphi_k_st: 0.12039337082920698, dphi_k_sw: -0.02358941888226215, dphi_a_st: 0.11395941225190032, bias: -0.4191889322054533}
      inter_leg: {phi_t_st: 0.1120552393068742, phi_il: 0.13428586445852422, phi_k_st: 0.030713683194437704, phi_k_sw: -0.1778310219392541, phi_a_st: 0.2329184889145352, dphi_il: -0.37583715748891705, bias: 0.5954111985112238}
      stance_knee: {phi_k_st: -0.11980721552199809, dphi_k_st: 0.22123158101003806, bias: 0.09960581247048082}
      swing_knee: {phi_k_sw: 0.2281638330294284, dphi_k_sw: 0.10923587045542964, bias: -0.2352157701439235}
      stance_ankle: {phi_b: -0.05678912504292047, phi_k_st: -0.0041052667198803305, phi_a_st: 0.1536628019507123, phi_a_sw: 0.03112428097204225, dphi_t_st: 0.031334115900639614, dphi_il: -0.035859750189958774, dphi_k_st: -0.04747308847637008, dphi_a_st: 0.017128599194366444, dphi_a_sw: 0.003676028844198217, bias: -0.5192392826320104}
      swing_ankle: {phi_a_sw: -0.0714103667511545, dphi_a_sw: -0.1644411377514005, bias: 0.05329853143373595}
      hip_adduction: {phi_a_st: 0.2994749223696217, dphi_a_st: -0.09737981398343287, phi_roll: 0.0808275432503574, phi_yaw: -0.05712006616025222, phi_add: 0.2285314583641788, dphi_roll: 0.18548121319484126, dphi_yaw: 0.08307118342726662, dphi_add: -0.03289103739158009, bias: 0.20448057533477584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311827305984066, inter_leg: 0.9574901577167132, stance_knee: 0.9096588466298187, swing_knee: 0.8775955652360219, stance_ankle: 1.0748026634235972, swing_ankle: 1.0039561365970793, hip_adduction: 0.972389684313589}
    pd_gains:
      upper_body: {kp: 36.93024006300161, kd: 1.1689225588178374}
      inter_leg: {kp: 28.13541872531617, kd: 0.27774108398339903}
      stance_knee: {kp: 39.686627346201, kd: 1.3119197592613778}
      swing_knee: {kp: 2.8029582841047564, kd: 0.05878142619068297}
      stance_ankle: {kp: 34.36935277586261, kd: 0.3960528903202732}
      swing_ankle: {kp: 6.8065562610359835, kd: 0.2829784709973636}
      hip_adduction: {kp: 15.369940466518086, kd: 1.07819350521186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13884586380798902, phi_a_st: -0.46139481791451886, dphi_b: -0.043320308357617965, dphi_k_st: 0.16009159654013466, dphi_k_sw: 0.00010964384186597925, dphi_a_st: 0.05437494163954352, bias: -0.4174206136710663}
      inter_leg: {phi_t_st: 0.11774542286391465, phi_il: 0.14799285578332813, phi_k_st: 0.031196250692555123, phi_k_sw: -0.122439849490758, phi_a_st: 0.2359114178029643, dphi_il: -0.3904737555244392, bias: 0.5908780963580881}
      stance_knee: {phi_k_st: -0.11966895015532063, dphi_k_st: 0.22844104333718912, bias: 0.12224217086968268}
      swing_knee: {phi_k_sw: 0.22255710992063724, dphi_k_sw: 0.12003086080527936, bias: -0.2393884146126921}
      stance_ankle: {phi_b: -0.07228329472121117, phi_k_st: -0.009730844835612087, phi_a_st: 0.16557482627209008, phi_a_sw: 0.04929502490178128, dphi_t_st: 0.03769808577334129, dphi_il: -0.058646674334931384, dphi_k_st: -0.05177182216620473, dphi_a_st: 0.02371900321921844, dphi_a_sw: 0.007268923708930385, bias: -0.5338278858074447}
      swing_ankle: {phi_a_sw: 0.0018881027588326777, dphi_a_sw: -0.12201314036881243, bias: 0.08366938284566981}
      hip_adduction: {phi_a_st: 0.321178458043383, dphi_a_st: -0.0833802639367174, phi_roll: 0.10179218112523042, phi_yaw: -0.08059113670447943, phi_add: 0.21927337053592771, dphi_roll: 0.2069045747623618, dphi_yaw: 0.0719359456865589, dphi_add: -0.027002577696169233, bias: 0.22082714309854143}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.916770521772431, inter_leg: 0.9658273831463379, stance_knee: 0.9123821855362502, swing_knee: 0.8876820387134624, stance_ankle: 1.0822972968282387, swing_ankle: 0.9958804509169882, hip_adduction: 0.9545295639515343}
    pd_gains:
      upper_body: {kp: 36.93125332577813, kd: 1.1597448022483923}
      inter_leg: {kp: 28.14132202680746, kd: 0.25213573010356516}
      stance_knee: {kp: 39.66293100343661, kd: 1.2382386957494251}
      swing_knee: {kp: 2.7980813719433333, kd: 0.05992053222207967}
      stance_ankle: {kp: 34.36953727733667, kd: 0.4348163384340164}
      swing_ankle: {kp: 6.806412068150934, kd: 0.2725105911288137}
      hip_adduction: {kp: 15.362105539332857, kd: 1.0807587752537784}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14729291453522167, phi_a_st: -0.4710245892152113, dphi_b: -0.03786985595159553, dphi_k_st: 0.1307971897690561, dphi_k_sw: -0.004230790231229854, dphi_a_st: 0.0823377530275202, bias: -0.4026155409169057}
      inter_leg: {phi_t_st: 0.13271023997845918, phi_il: 0.15897497536184207, phi_k_st: 0.013184630093787649, phi_k_sw: -0.16293019482661777, phi_a_st: 0.15781664039481622, dphi_il: -0.3784006104122471, bias: 0.5876633262546339}
      stance_knee: {phi_k_st: -0.11524971947435558, dphi_k_st: 0.2365369367378368, bias: 0.1394516426009301}
      swing_knee: {phi_k_sw: 0.22203615444040592, dphi_k_sw: 0.11486976181665744, bias: -0.28254116727602696}
      stance_ankle: {phi_b: -0.06161068731312182, phi_k_st: -0.013914311547289747, phi_a_st: 0.17918199622291706, phi_a_sw: 0.03348920588546744, dphi_t_st: 0.01571494431068327, dphi_il: -0.052320096738853225, dphi_k_st: -0.052694632955252806, dphi_a_st: 0.013394920455543384, dphi_a_sw: 0.015532333502338899, bias: -0.5258739496469279}
      swing_ankle: {phi_a_sw: -0.07165841113956535, dphi_a_sw: -0.17502861881215798, bias: 0.06845569493460671}
      hip_adduction: {phi_a_st: 0.3270811279359364, dphi_a_st: -0.06836198693877076, phi_roll: 0.07507430203538978, phi_yaw: -0.10725230233970336, phi_add: 0.22391080678082842, dphi_roll: 0.21918329111677776, dphi_yaw: 0.0640381433253284, dphi_add: -0.03358059766147296, bias: 0.18096677217305465}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401508879593661, inter_leg: 0.9779400763577201, stance_knee: 0.8922278953220799, swing_knee: 0.8848094878674008, stance_ankle: 1.0577728780028206, swing_ankle: 1.0068553895547632, hip_adduction: 0.9630570105226879}
    pd_gains:
      upper_body: {kp: 36.97484824054478, kd: 1.1689461719274192}
      inter_leg: {kp: 28.156104978975552, kd: 0.28356657568540783}
      stance_knee: {kp: 39.68912304569102, kd: 1.3085519588824344}
      swing_knee: {kp: 2.809136152303847, kd: 0.0603595490574987}
      stance_ankle: {kp: 34.40914656440752, kd: 0.37295360796304766}
      swing_ankle: {kp: 6.796051907232956, kd: 0.28294831951089316}
      hip_adduction: {kp: 15.375991465549333, kd: 1.0749197263269217}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14151567774756635, phi_a_st: -0.4234475490608478, dphi_b: -0.03771148578480537, dphi_k_st: 0.1376814630033122, dphi_k_sw: -0.010675385295299412, dphi_a_st: 0.0872512972344663, bias: -0.41942862218919363}
      inter_leg: {phi_t_st: 0.12461415974965186, phi_il: 0.14233081628909353, phi_k_st: 0.02329660323791013, phi_k_sw: -0.1503919888954665, phi_a_st: 0.23675968346455464, dphi_il: -0.37054307870464415, bias: 0.596489590420488}
      stance_knee: {phi_k_st: -0.1253460561824545, dphi_k_st: 0.20139798263012085, bias: 0.11095311876975295}
      swing_knee: {phi_k_sw: 0.21779692626008418, dphi_k_sw: 0.03141668196648613, bias: -0.24131584879285764}
      stance_ankle: {phi_b: -0.06245874637968677, phi_k_st: -0.007168029336679888, phi_a_st: 0.16358193823334566, phi_a_sw: 0.044234741682080275, dphi_t_st: 0.02375806896067624, dphi_il: -0.07066190481563737, dphi_k_st: -0.05001582341452645, dphi_a_st: 0.03100727682147713, dphi_a_sw: 0.010387326446679232, bias: -0.5297874116868038}
      swing_ankle: {phi_a_sw: 0.003866944295300894, dphi_a_sw: -0.14274330782316336, bias: 0.0608884134828276}
      hip_adduction: {phi_a_st: 0.3114751722339164, dphi_a_st: -0.0901779509233142, phi_roll: 0.06911404250995265, phi_yaw: -0.1039000317282789, phi_add: 0.19654535906542497, dphi_roll: 0.19747833224429998, dphi_yaw: 0.05279462985406422, dphi_add: -0.033503357336800176, bias: 0.19598486191109638}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9301874808829026, inter_leg: 0.946279532644936, stance_knee: 0.9094022725007513, swing_knee: 0.8651153311453945, stance_ankle: 1.0476119698300477, swing_ankle: 1.0093281859480026, hip_adduction: 0.9623000609772808}
    pd_gains:
      upper_body: {kp: 36.92458480781289, kd: 1.179189398764615}
      inter_leg: {kp: 28.12977948931976, kd: 0.2865922042584084}
      stance_knee: {kp: 39.687771137864196, kd: 1.2363320788977294}
      swing_knee: {kp: 2.8071900065424376, kd: 0.04049102389936171}
      stance_ankle: {kp: 34.42719198921838, kd: 0.4114773564999039}
      swing_ankle: {kp: 6.801104255003013, kd: 0.29441391068113926}
      hip_adduction: {kp: 15.376042328848348, kd: 1.0658088300539108}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14125053087575912, phi_a_st: -0.47585308379599783, dphi_b: -0.061392919257011166, dphi_k_st: 0.16405774854509936, dphi_k_sw: 0.013708790207096283, dphi_a_st: 0.11082117924669906, bias: -0.43487227210452595}
      inter_leg: {phi_t_st: 0.11511031327760174, phi_il: 0.13898255461690162, phi_k_st: 0.040931266676489116, phi_k_sw: -0.13897224400217684, phi_a_st: 0.18024111329004655, dphi_il: -0.3683543556384755, bias: 0.56667793899566}
      stance_knee: {phi_k_st: -0.12270368970086994, dphi_k_st: 0.2181990116665575, bias: 0.10513624882467293}
      swing_knee: {phi_k_sw: 0.22535720229216363, dphi_k_sw: 0.11150621418267806, bias: -0.24670546623273273}
      stance_ankle: {phi_b: -0.06349430225008482, phi_k_st: 0.0025021500474379267, phi_a_st: 0.1533036157787774, phi_a_sw: 0.0530526398876013, dphi_t_st: -0.003655652497162562, dphi_il: -0.07099809275858657, dphi_k_st: -0.04350675538556106, dphi_a_st: 0.02635114704829125, dphi_a_sw: 0.0056280841497291295, bias: -0.5226901684423102}
      swing_ankle: {phi_a_sw: 0.010027995257307538, dphi_a_sw: -0.12517398505763616, bias: 0.05696941856453969}
      hip_adduction: {phi_a_st: 0.3290218636018828, dphi_a_st: -0.08690096389541996, phi_roll: 0.07736202593288195, phi_yaw: -0.10710510541412993, phi_add: 0.16243579204070374, dphi_roll: 0.17930609005298573, dphi_yaw: 0.09027141770046351, dphi_add: -0.04510594239801452, bias: 0.18447022007345215}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9684018041606778, inter_leg: 0.953633773769881, stance_knee: 0.9047443800619254, swing_knee: 0.9177773618550564, stance_ankle: 1.0255172931137944, swing_ankle: 1.016875695084932, hip_adduction: 0.9524855856236414}
    pd_gains:
      upper_body: {kp: 36.95269678841931, kd: 1.1755135084540371}
      inter_leg: {kp: 28.158662391667324, kd: 0.26544572509088926}
      stance_knee: {kp: 39.66266454657878, kd: 1.3078215319298652}
      swing_knee: {kp: 2.8203178723088826, kd: 0.0629930644396575}
      stance_ankle: {kp: 34.40589552011246, kd: 0.39034544011201533}
      swing_ankle: {kp: 6.788551898277003, kd: 0.2874795358119789}
      hip_adduction: {kp: 15.337276520137866, kd: 1.0763859588288651}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12471546083309028, phi_a_st: -0.4542033744310577, dphi_b: -0.06338816598119755, dphi_k_st: 0.12864545476353426, dphi_k_sw: -0.011917206187812075, dphi_a_st: 0.03967999323877458, bias: -0.42552690482537464}
      inter_leg: {phi_t_st: 0.14163661262058547, phi_il: 0.12711885664297248, phi_k_st: 0.038564681492438115, phi_k_sw: -0.14728462750974225, phi_a_st: 0.23141246780391236, dphi_il: -0.36513350308761033, bias: 0.5845722336977743}
      stance_knee: {phi_k_st: -0.11881798794366003, dphi_k_st: 0.2429766784139246, bias: 0.12257202682594244}
      swing_knee: {phi_k_sw: 0.22809399426845817, dphi_k_sw: 0.12565124431300476, bias: -0.2250683010536781}
      stance_ankle: {phi_b: -0.057509190743325424, phi_k_st: -0.0271175588762504, phi_a_st: 0.15637614114323925, phi_a_sw: 0.045883439378134515, dphi_t_st: 0.015154399669684331, dphi_il: -0.061971023858705614, dphi_k_st: -0.05236280311551546, dphi_a_st: 0.013645715588273741, dphi_a_sw: 0.02225795595458311, bias: -0.49478044603968613}
      swing_ankle: {phi_a_sw: -0.03540282029214166, dphi_a_sw: -0.1522721266809458, bias: 0.05799367964574417}
      hip_adduction: {phi_a_st: 0.30330356032904054, dphi_a_st: -0.09476049549501779, phi_roll: 0.09967941310497151, phi_yaw: -0.07701214499104331, phi_add: 0.21362032689624003, dphi_roll: 0.20946439538432537, dphi_yaw: 0.06148811360014732, dphi_add: -0.057512936680907754, bias: 0.2136966625925649}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627444302099708, inter_leg: 0.9451237451637947, stance_knee: 0.9133995530419716, swing_knee: 0.883611109471424, stance_ankle: 1.0325517624468619, swing_ankle: 1.000263079762677, hip_adduction: 0.9475850606821339}
    pd_gains:
      upper_body: {kp: 36.94599007385768, kd: 1.1057754590476563}
      inter_leg: {kp: 28.142532284656976, kd: 0.2657041379527243}
      stance_knee: {kp: 39.65311226707507, kd: 1.303017351623662}
      swing_knee: {kp: 2.8218818298304296, kd: 0.06952776549565587}
      stance_ankle: {kp: 34.407653524602026, kd: 0.39824035403837665}
      swing_ankle: {kp: 6.81734281167429, kd: 0.3098901074928755}
      hip_adduction: {kp: 15.383082784934478, kd: 1.0774770486581269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11627846856084671, phi_a_st: -0.42824468248759434, dphi_b: -0.046992313103750655, dphi_k_st: 0.1395280499331541, dphi_k_sw: -0.015698725872634354, dphi_a_st: 0.08082043145883985, bias: -0.41083331917665245}
      inter_leg: {phi_t_st: 0.11298864044954136, phi_il: 0.1566838555592532, phi_k_st: 0.05969731387940548, phi_k_sw: -0.13758101857644695, phi_a_st: 0.17329795407391285, dphi_il: -0.369395979491939, bias: 0.5893215388418329}
      stance_knee: {phi_k_st: -0.12345091976230266, dphi_k_st: 0.22849148025842136, bias: 0.12332946782247109}
      swing_knee: {phi_k_sw: 0.2323032366377115, dphi_k_sw: 0.12108250268404107, bias: -0.2785906609584028}
      stance_ankle: {phi_b: -0.06404581883082584, phi_k_st: -0.0303024673243801, phi_a_st: 0.1781696417879119, phi_a_sw: 0.03410529716973007, dphi_t_st: 0.01503399148642852, dphi_il: -0.04658667500979672, dphi_k_st: -0.06214980341898329, dphi_a_st: -0.00527727316527824, dphi_a_sw: 0.0005729304703639727, bias: -0.5261902558942201}
      swing_ankle: {phi_a_sw: -0.049830260318176944, dphi_a_sw: -0.1557874648191577, bias: 0.03006870760282743}
      hip_adduction: {phi_a_st: 0.33056325866643854, dphi_a_st: -0.08403853733319837, phi_roll: 0.08711063242241361, phi_yaw: -0.07808856373077809, phi_add: 0.1885318166236714, dphi_roll: 0.18421736230699173, dphi_yaw: 0.07195655656292009, dphi_add: -0.06431664512128814, bias: 0.21726610262987409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199796478155581, inter_leg: 0.9376792981418394, stance_knee: 0.894283564591088, swing_knee: 0.8855707852833378, stance_ankle: 1.0811255143214182, swing_ankle: 1.0253451863573837, hip_adduction: 0.957536750574267}
    pd_gains:
      upper_body: {kp: 36.94890948014957, kd: 1.1610122272121621}
      inter_leg: {kp: 28.150154686798178, kd: 0.24936816813368168}
      stance_knee: {kp: 39.65226480780826, kd: 1.249778847643965}
      swing_knee: {kp: 2.8050937124894, kd: 0.07143951163447598}
      stance_ankle: {kp: 34.34816670071733, kd: 0.3870059994399374}
      swing_ankle: {kp: 6.836282158825363, kd: 0.2791051257000083}
      hip_adduction: {kp: 15.38310830024918, kd: 1.069466905586793}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1421572872044854, phi_a_st: -0.4270628342892724, dphi_b: -0.032370382753075466, dphi_k_st: 0.1362501835143066, dphi_k_sw: -0.0218893812158808, dphi_a_st: 0.07233562766802001, bias: -0.4234213643295043}
      inter_leg: {phi_t_st: 0.1330589808063667, phi_il: 0.1396868590525062, phi_k_st: 0.06177701890568535, phi_k_sw: -0.1627212331843759, phi_a_st: 0.24010615170255417, dphi_il: -0.3689364927884606, bias: 0.5922016472566609}
      stance_knee: {phi_k_st: -0.10817365746798827, dphi_k_st: 0.20475422030916193, bias: 0.10449559324923931}
      swing_knee: {phi_k_sw: 0.2192186153924533, dphi_k_sw: 0.11507394001231513, bias: -0.23266232887025706}
      stance_ankle: {phi_b: -0.04842999994454553, phi_k_st: -0.0007237261824894117, phi_a_st: 0.1682316260940435, phi_a_sw: 0.05391503647887177, dphi_t_st: 0.024201906149189174, dphi_il: -0.048703701364763874, dphi_k_st: -0.03236426210912278, dphi_a_st: 0.013011235738020793, dphi_a_sw: 0.010785793179451011, bias: -0.5281888844560279}
      swing_ankle: {phi_a_sw: -0.09126127784913755, dphi_a_sw: -0.16723946155347658, bias: 0.060246589951316015}
      hip_adduction: {phi_a_st: 0.2997101639939865, dphi_a_st: -0.09149057315141221, phi_roll: 0.04044075385637124, phi_yaw: -0.10354544996976632, phi_add: 0.18891992588047954, dphi_roll: 0.18272175798324447, dphi_yaw: 0.04970675743057656, dphi_add: -0.02534343842157101, bias: 0.2321763305523616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9435751584520061, inter_leg: 0.938151316642968, stance_knee: 0.9182543425196721, swing_knee: 0.8838877030253346, stance_ankle: 1.065106155219913, swing_ankle: 1.0203939836856633, hip_adduction: 0.946120597446381}
    pd_gains:
      upper_body: {kp: 36.95029628237293, kd: 1.17441975225529}
      inter_leg: {kp: 28.1397417187874, kd: 0.24927778783731727}
      stance_knee: {kp: 39.65227856855977, kd: 1.3024150143065294}
      swing_knee: {kp: 2.821488206224266, kd: 0.07986516070124612}
      stance_ankle: {kp: 34.403247420446036, kd: 0.3869879229154288}
      swing_ankle: {kp: 6.81597738762279, kd: 0.27094692292741}
      hip_adduction: {kp: 15.390580580995712, kd: 1.077990996858928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1243790909899686, phi_a_st: -0.42996419573416955, dphi_b: -0.04617427397580246, dphi_k_st: 0.1416963637802708, dphi_k_sw: -0.012823667989335997, dphi_a_st: 0.07746050306444588, bias: -0.42507797705299466}
      inter_leg: {phi_t_st: 0.11110069975532534, phi_il: 0.16734844746411237, phi_k_st: 0.02487054403922669, phi_k_sw: -0.15618304722295362, phi_a_st: 0.17345396047324202, dphi_il: -0.3621023730493013, bias: 0.588172530149778}
      stance_knee: {phi_k_st: -0.12504595021392567, dphi_k_st: 0.22946141134814738, bias: 0.1272142750719268}
      swing_knee: {phi_k_sw: 0.22444277479515554, dphi_k_sw: 0.1214071198118917, bias: -0.25497389827131167}
      stance_ankle: {phi_b: -0.05627168148499808, phi_k_st: -0.015666908793831577, phi_a_st: 0.18103161010453006, phi_a_sw: 0.0427700649927968, dphi_t_st: 0.011037073357215875, dphi_il: -0.051035467351214545, dphi_k_st: -0.049143977801478764, dphi_a_st: -0.004844870063940822, dphi_a_sw: 0.031820234724319434, bias: -0.525290416712471}
      swing_ankle: {phi_a_sw: 0.013596145697973645, dphi_a_sw: -0.17969894165744715, bias: 0.03494765444960396}
      hip_adduction: {phi_a_st: 0.30543440558507334, dphi_a_st: -0.0780718320354027, phi_roll: 0.09478894711344205, phi_yaw: -0.085773143784028, phi_add: 0.18503163455264796, dphi_roll: 0.18199237628267945, dphi_yaw: 0.06708298330270579, dphi_add: -0.05893663773875342, bias: 0.21348396918612514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9376898898848552, inter_leg: 0.9429464689365434, stance_knee: 0.8723074996473869, swing_knee: 0.8867896986972879, stance_ankle: 1.033007894995617, swing_ankle: 0.9924786099950719, hip_adduction: 0.9698022771251317}
    pd_gains:
      upper_body: {kp: 36.927579116107246, kd: 1.1097951614018828}
      inter_leg: {kp: 28.12642436583443, kd: 0.24209683493017184}
      stance_knee: {kp: 39.647419902166924, kd: 1.3104393339511686}
      swing_knee: {kp: 2.8117953154920476, kd: 0.05283402870089635}
      stance_ankle: {kp: 34.325823061154715, kd: 0.4069695256144358}
      swing_ankle: {kp: 6.818246829855133, kd: 0.28081031872043083}
      hip_adduction: {kp: 15.32911140118868, kd: 1.0800100120809735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11421816120127483, phi_a_st: -0.455014096690025, dphi_b: -0.04881109768304458, dphi_k_st: 0.15812741731530486, dphi_k_sw: 0.0008909725278310274, dphi_a_st: 0.06512912464020046, bias: -0.4198470788840726}
      inter_leg: {phi_t_st: 0.1252748647536983, phi_il: 0.12735038940697999, phi_k_st: 0.02622261581806439, phi_k_sw: -0.1564664044537156, phi_a_st: 0.23510549873003042, dphi_il: -0.3573234011284323, bias: 0.6034769078102351}
      stance_knee: {phi_k_st: -0.12538652978898238, dphi_k_st: 0.22843484742715434, bias: 0.09482184955823193}
      swing_knee: {phi_k_sw: 0.2414574457795099, dphi_k_sw: 0.14070865591486417, bias: -0.288163551272881}
      stance_ankle: {phi_b: -0.05837851864390273, phi_k_st: 0.02168564820587489, phi_a_st: 0.1429176476789352, phi_a_sw: 0.029455531298724177, dphi_t_st: 0.02754972438883279, dphi_il: -0.05943557572407573, dphi_k_st: -0.06926593246303114, dphi_a_st: 0.014368717438551434, dphi_a_sw: 0.02242040840032477, bias: -0.551998903812194}
      swing_ankle: {phi_a_sw: -0.04397088543528171, dphi_a_sw: -0.1657933340716551, bias: 0.07350604827423}
      hip_adduction: {phi_a_st: 0.29748623993624895, dphi_a_st: -0.08846218631881848, phi_roll: 0.0809261898105746, phi_yaw: -0.08483692599728176, phi_add: 0.18342196550894416, dphi_roll: 0.21723915673613778, dphi_yaw: 0.06431814875570208, dphi_add: -0.03643426551686022, bias: 0.224653142806504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.913134849868527, inter_leg: 0.9327371625787333, stance_knee: 0.9215717277749884, swing_knee: 0.8930220768963812, stance_ankle: 1.0652381284544161, swing_ankle: 1.0080815604233087, hip_adduction: 0.9498649484686235}
    pd_gains:
      upper_body: {kp: 36.93731133959195, kd: 1.0969934992836772}
      inter_leg: {kp: 28.126697450961085, kd: 0.2617893127690764}
      stance_knee: {kp: 39.65955923387176, kd: 1.3058519755985176}
      swing_knee: {kp: 2.812572187760972, kd: 0.07374108512351675}
      stance_ankle: {kp: 34.377667824724504, kd: 0.42320241331697245}
      swing_ankle: {kp: 6.807274759193693, kd: 0.3013394675316017}
      hip_adduction: {kp: 15.358494072048112, kd: 1.0789334745570835}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11973848099201673, phi_a_st: -0.47310091567286233, dphi_b: -0.06050853341986364, dphi_k_st: 0.14146283743050686, dphi_k_sw: -0.0117001377793584, dphi_a_st: 0.0760417770279649, bias: -0.4105457879294332}
      inter_leg: {phi_t_st: 0.12476845950631921, phi_il: 0.10896466944074733, phi_k_st: 0.041625373405742704, phi_k_sw: -0.16183307858463838, phi_a_st: 0.24023205235343942, dphi_il: -0.35241467584354647, bias: 0.6097746074971008}
      stance_knee: {phi_k_st: -0.1290959646293073, dphi_k_st: 0.2387265851291991, bias: 0.12735305539865413}
      swing_knee: {phi_k_sw: 0.2256928771783974, dphi_k_sw: 0.1127062114504519, bias: -0.2508339540744896}
      stance_ankle: {phi_b: -0.05034639743160457, phi_k_st: -0.013328746648154862, phi_a_st: 0.17740597938456304, phi_a_sw: 0.05915423957485243, dphi_t_st: 0.02741239546173145, dphi_il: -0.03885946255092346, dphi_k_st: -0.05304485847576428, dphi_a_st: 0.014864236700704492, dphi_a_sw: -0.005268535658080636, bias: -0.5230263886692145}
      swing_ankle: {phi_a_sw: -0.01653476290996883, dphi_a_sw: -0.12476124659246138, bias: 0.03374102874101575}
      hip_adduction: {phi_a_st: 0.3608806726332851, dphi_a_st: -0.07092812921740661, phi_roll: 0.09046560888499029, phi_yaw: -0.06440522697346902, phi_add: 0.1723102820774353, dphi_roll: 0.2101096449382123, dphi_yaw: 0.06855689776553234, dphi_add: -0.02339080994836187, bias: 0.22219379180986468}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335572956253493, inter_leg: 0.9761482971955717, stance_knee: 0.8913281389487699, swing_knee: 0.884908029920331, stance_ankle: 1.05366053705537, swing_ankle: 1.0148104167431005, hip_adduction: 0.940032527910079}
    pd_gains:
      upper_body: {kp: 36.96490383653562, kd: 1.1715998603984652}
      inter_leg: {kp: 28.131126656394766, kd: 0.24333965175607083}
      stance_knee: {kp: 39.67799219220765, kd: 1.3087908506458392}
      swing_knee: {kp: 2.7972353087022235, kd: 0.05697224165893187}
      stance_ankle: {kp: 34.40229672957238, kd: 0.38114812679779686}
      swing_ankle: {kp: 6.79199496467237, kd: 0.27615709629111845}
      hip_adduction: {kp: 15.318192508889165, kd: 1.0824249934103816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16049759523784118, phi_a_st: -0.42393882111015474, dphi_b: -0.05129766467920812, dphi_k_st: 0.15877298429466577, dphi_k_sw: 0.004470637587790249, dphi_a_st: 0.0884625179352603, bias: -0.415948523210336}
      inter_leg: {phi_t_st: 0.12160188971862826, phi_il: 0.10126128050106778, phi_k_st: 0.019885953731153316, phi_k_sw: -0.14984518068333097, phi_a_st: 0.17348976046240344, dphi_il: -0.3582871401821659, bias: 0.6029243105543027}
      stance_knee: {phi_k_st: -0.12633529251497705, dphi_k_st: 0.2117619218275278, bias: 0.12516259074962602}
      swing_knee: {phi_k_sw: 0.21535430065384004, dphi_k_sw: 0.11700690678169232, bias: -0.24645836621969075}
      stance_ankle: {phi_b: -0.05558319223363747, phi_k_st: 0.004210249903542108, phi_a_st: 0.16465313629726516, phi_a_sw: 0.025627389198794412, dphi_t_st: 0.03193662317896732, dphi_il: -0.07196926641895549, dphi_k_st: -0.04324159117702045, dphi_a_st: 0.03622252541444625, dphi_a_sw: 0.0037989448325539904, bias: -0.540881289890603}
      swing_ankle: {phi_a_sw: 0.008197919425061992, dphi_a_sw: -0.14546757908467625, bias: 0.05277807141810123}
      hip_adduction: {phi_a_st: 0.3058086400521602, dphi_a_st: -0.08928783527786462, phi_roll: 0.045255198040873426, phi_yaw: -0.10704416740755382, phi_add: 0.21788107803039597, dphi_roll: 0.19133773394704293, dphi_yaw: 0.05908366060360268, dphi_add: -0.0523999651950117, bias: 0.2080771460279837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328571527810817, inter_leg: 0.9612041786216936, stance_knee: 0.9173666738034215, swing_knee: 0.880043550462633, stance_ankle: 1.0422158151384473, swing_ankle: 0.9952777621412446, hip_adduction: 0.9167233293643825}
    pd_gains:
      upper_body: {kp: 36.966234560653476, kd: 1.1131867678215241}
      inter_leg: {kp: 28.130651806291937, kd: 0.2578513218764406}
      stance_knee: {kp: 39.67021617622614, kd: 1.2508143085683654}
      swing_knee: {kp: 2.812103845309075, kd: 0.04998237800999118}
      stance_ankle: {kp: 34.363879680623185, kd: 0.38603450198607225}
      swing_ankle: {kp: 6.821353980211584, kd: 0.29275854604374824}
      hip_adduction: {kp: 15.31338813847085, kd: 1.0915356037265769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1441673823816216, phi_a_st: -0.45599170264376004, dphi_b: -0.08093133226408872, dphi_k_st: 0.1329165607174443, dphi_k_sw: -0.015898739584493275, dphi_a_st: 0.1110691342551976, bias: -0.42129479834070177}
      inter_leg: {phi_t_st: 0.12941408148864153, phi_il: 0.12674632922084114, phi_k_st: 0.03451215139898769, phi_k_sw: -0.1725523575562681, phi_a_st: 0.19180291977819527, dphi_il: -0.3641426171761704, bias: 0.5938534152217411}
      stance_knee: {phi_k_st: -0.11536750965602961, dphi_k_st: 0.19563022744370445, bias: 0.09685223793282277}
      swing_knee: {phi_k_sw: 0.23597878272107822, dphi_k_sw: 0.10367095859830518, bias: -0.28677563721959093}
      stance_ankle: {phi_b: -0.0499970874977701, phi_k_st: 0.013711970611318068, phi_a_st: 0.14816351607167538, phi_a_sw: 0.022231564784814944, dphi_t_st: 0.03302126411997548, dphi_il: -0.05247642831964101, dphi_k_st: -0.04047186961539208, dphi_a_st: -0.002533036912797198, dphi_a_sw: -0.006685406492508333, bias: -0.5318862923562954}
      swing_ankle: {phi_a_sw: -0.042329966662433, dphi_a_sw: -0.14864315911007692, bias: 0.05450552956775412}
      hip_adduction: {phi_a_st: 0.3107951288037258, dphi_a_st: -0.08680799270996532, phi_roll: 0.05442212845480065, phi_yaw: -0.1141559038481775, phi_add: 0.17702845798141376, dphi_roll: 0.19249334799323511, dphi_yaw: 0.07899145314098296, dphi_add: -0.025240674742640003, bias: 0.2130225425650133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9480037368466449, inter_leg: 0.9661287417551574, stance_knee: 0.9001228615765499, swing_knee: 0.8910578289582538, stance_ankle: 1.0269845274210858, swing_ankle: 0.9966532386253072, hip_adduction: 0.9530234927936639}
    pd_gains:
      upper_body: {kp: 36.93508042805318, kd: 1.1695001405647596}
      inter_leg: {kp: 28.144082661517107, kd: 0.28024198373684045}
      stance_knee: {kp: 39.61486011638049, kd: 1.296254762230235}
      swing_knee: {kp: 2.8024883697113907, kd: 0.06493284193445677}
      stance_ankle: {kp: 34.4172709617919, kd: 0.41563789974598514}
      swing_ankle: {kp: 6.795300619647568, kd: 0.31832934119119205}
      hip_adduction: {kp: 15.302109836697113, kd: 1.0817614642908906}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15059870260199917, phi_a_st: -0.46937929957269353, dphi_b: -0.02788779010931058, dphi_k_st: 0.1481885308800437, dphi_k_sw: -0.008097294511100483, dphi_a_st: 0.06403555562353538, bias: -0.4147036001519034}
      inter_leg: {phi_t_st: 0.12259688115242375, phi_il: 0.10804837177175482, phi_k_st: 0.024333740019472656, phi_k_sw: -0.12154628871844468, phi_a_st: 0.23379406216808424, dphi_il: -0.3723558352108129, bias: 0.5788874633639781}
      stance_knee: {phi_k_st: -0.12829941855206825, dphi_k_st: 0.22210070484116584, bias: 0.12360369064826088}
      swing_knee: {phi_k_sw: 0.22399070313753966, dphi_k_sw: 0.11989387370050028, bias: -0.23111045406049918}
      stance_ankle: {phi_b: -0.05954630009517578, phi_k_st: -0.002641289298793394, phi_a_st: 0.17834225382208754, phi_a_sw: 0.053156146804201485, dphi_t_st: 0.023251054517616762, dphi_il: -0.07167139085295637, dphi_k_st: -0.0335446903646817, dphi_a_st: 0.0298587322948909, dphi_a_sw: 0.013476560888370577, bias: -0.523847534586575}
      swing_ankle: {phi_a_sw: 0.018872756696844243, dphi_a_sw: -0.16209105137950722, bias: 0.08598135649262666}
      hip_adduction: {phi_a_st: 0.2925525893924595, dphi_a_st: -0.08932967833922485, phi_roll: 0.0823603674261937, phi_yaw: -0.06807269416103778, phi_add: 0.21647602107813094, dphi_roll: 0.18599788938176143, dphi_yaw: 0.06029094686760452, dphi_add: -0.019415078228564635, bias: 0.22053227822950136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246475084068745, inter_leg: 0.9652816319079831, stance_knee: 0.9082035970662727, swing_knee: 0.8844417311213689, stance_ankle: 1.0308272734869806, swing_ankle: 1.0273202526470218, hip_adduction: 0.9794131576134544}
    pd_gains:
      upper_body: {kp: 36.914267642569804, kd: 1.1680541332628238}
      inter_leg: {kp: 28.142696527412248, kd: 0.2584687357745559}
      stance_knee: {kp: 39.66998657575299, kd: 1.2914987912652742}
      swing_knee: {kp: 2.800817176658178, kd: 0.06481598239041216}
      stance_ankle: {kp: 34.373059816036765, kd: 0.4306161676834203}
      swing_ankle: {kp: 6.807021553541009, kd: 0.27401697614687565}
      hip_adduction: {kp: 15.36778345883994, kd: 1.0684578735620331}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13561879899971785, phi_a_st: -0.4310688658682281, dphi_b: -0.06747193874596602, dphi_k_st: 0.1606946315688281, dphi_k_sw: -0.014030585981328931, dphi_a_st: 0.08431386728651431, bias: -0.41043778318725377}
      inter_leg: {phi_t_st: 0.11752586437696153, phi_il: 0.1509686925961673, phi_k_st: 0.019299094248868255, phi_k_sw: -0.1186135190890886, phi_a_st: 0.24017139188274583, dphi_il: -0.34191825992917146, bias: 0.5942983862380964}
      stance_knee: {phi_k_st: -0.1163751448765075, dphi_k_st: 0.22561463840537102, bias: 0.14663015117392408}
      swing_knee: {phi_k_sw: 0.22389266769578267, dphi_k_sw: 0.10674095004032359, bias: -0.24242321076341394}
      stance_ankle: {phi_b: -0.05757994035060773, phi_k_st: -0.01527473409095291, phi_a_st: 0.16914665438652068, phi_a_sw: 0.041285550357318644, dphi_t_st: 0.015590349465442816, dphi_il: -0.062208689299323855, dphi_k_st: -0.05179938927997562, dphi_a_st: 0.012433495429332014, dphi_a_sw: -0.009617276817977503, bias: -0.526078757396673}
      swing_ankle: {phi_a_sw: -0.03362255898554188, dphi_a_sw: -0.1558322494636679, bias: 0.0516197023876655}
      hip_adduction: {phi_a_st: 0.30391617840123214, dphi_a_st: -0.08505563974742208, phi_roll: 0.08897123852755628, phi_yaw: -0.07191089039087063, phi_add: 0.17546518106290018, dphi_roll: 0.19238320706537526, dphi_yaw: 0.06674534946508517, dphi_add: -0.029027527944295927, bias: 0.18773620438433403}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9459399495443277, inter_leg: 0.9564975699875251, stance_knee: 0.8940686459350665, swing_knee: 0.883611109471424, stance_ankle: 1.044914482080535, swing_ankle: 1.024601954024151, hip_adduction: 0.9476380017836624}
    pd_gains:
      upper_body: {kp: 36.96516934007362, kd: 1.1658729144363593}
      inter_leg: {kp: 28.142532284656976, kd: 0.23829211659025948}
      stance_knee: {kp: 39.67599618598672, kd: 1.303017351623662}
      swing_knee: {kp: 2.8218818298304296, kd: 0.062275687253510764}
      stance_ankle: {kp: 34.398257141212056, kd: 0.39216673983237593}
      swing_ankle: {kp: 6.853316116730093, kd: 0.2765226322817547}
      hip_adduction: {kp: 15.31013712980581, kd: 1.077058726957153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11627846856084671, phi_a_st: -0.4218667854120132, dphi_b: -0.05559243094228149, dphi_k_st: 0.1395280499331541, dphi_k_sw: -0.015698725872634354, dphi_a_st: 0.08082043145883985, bias: -0.42112990225327834}
      inter_leg: {phi_t_st: 0.1103155507881037, phi_il: 0.1566838555592532, phi_k_st: 0.0225100299397532, phi_k_sw: -0.15326092833274746, phi_a_st: 0.1564324511096285, dphi_il: -0.3627650755749971, bias: 0.5997722289626031}
      stance_knee: {phi_k_st: -0.12345091976230266, dphi_k_st: 0.22849148025842136, bias: 0.1265383517491014}
      swing_knee: {phi_k_sw: 0.20951133357177618, dphi_k_sw: 0.10613502087942216, bias: -0.26082608751151887}
      stance_ankle: {phi_b: -0.05719155764401988, phi_k_st: -0.010768400738124463, phi_a_st: 0.1781696417879119, phi_a_sw: 0.045930946275196394, dphi_t_st: 0.01503399148642852, dphi_il: -0.03980352166298736, dphi_k_st: -0.054538122048239414, dphi_a_st: 0.01217353276748086, dphi_a_sw: 0.0018085060165090473, bias: -0.5213027323856061}
      swing_ankle: {phi_a_sw: 0.015186016078028467, dphi_a_sw: -0.14930779199719502, bias: 0.04556469137394789}
      hip_adduction: {phi_a_st: 0.3062027496137594, dphi_a_st: -0.08079025564384602, phi_roll: 0.08711063242241361, phi_yaw: -0.10144387967465737, phi_add: 0.19175588772553315, dphi_roll: 0.1963279479332552, dphi_yaw: 0.05635845901238811, dphi_add: -0.05196953212484803, bias: 0.20821266686482304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373078675205581, inter_leg: 0.9499778113105326, stance_knee: 0.8950254792207392, swing_knee: 0.8693818417164397, stance_ankle: 1.0442847211074016, swing_ankle: 0.9910102898039747, hip_adduction: 0.9471125797873411}
    pd_gains:
      upper_body: {kp: 36.93701101893181, kd: 1.1592833062562407}
      inter_leg: {kp: 28.138715422676785, kd: 0.2405973935004721}
      stance_knee: {kp: 39.686458871855834, kd: 1.2286101389805724}
      swing_knee: {kp: 2.7882880144321205, kd: 0.08280199918158546}
      stance_ankle: {kp: 34.365104336403384, kd: 0.39349799874911906}
      swing_ankle: {kp: 6.800929974651259, kd: 0.2939015765294459}
      hip_adduction: {kp: 15.364260970996733, kd: 1.0768372500699013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14655460553718636, phi_a_st: -0.4849333348735645, dphi_b: -0.050526351024992276, dphi_k_st: 0.15663307092369258, dphi_k_sw: 0.008831407115061932, dphi_a_st: 0.0652877120974512, bias: -0.4292851187961208}
      inter_leg: {phi_t_st: 0.1272424617499683, phi_il: 0.14187753368192016, phi_k_st: 0.03816528251253293, phi_k_sw: -0.1611299819392109, phi_a_st: 0.22473694563259725, dphi_il: -0.3532482652618468, bias: 0.5864491743998445}
      stance_knee: {phi_k_st: -0.10010987796534779, dphi_k_st: 0.22432254417211203, bias: 0.09767092208539534}
      swing_knee: {phi_k_sw: 0.21037674830452746, dphi_k_sw: 0.11776479672571269, bias: -0.22464553438290996}
      stance_ankle: {phi_b: -0.07077092525237237, phi_k_st: -0.003619376041744656, phi_a_st: 0.16042385623260227, phi_a_sw: 0.03499911318165638, dphi_t_st: 0.04249840893911342, dphi_il: -0.07374341556631382, dphi_k_st: -0.05169238777739164, dphi_a_st: 0.004917065429524337, dphi_a_sw: 0.011330090214774206, bias: -0.5261504691423338}
      swing_ankle: {phi_a_sw: -0.0688324684554875, dphi_a_sw: -0.12475575177837317, bias: 0.04418688524100889}
      hip_adduction: {phi_a_st: 0.31116262493987235, dphi_a_st: -0.07554699780623048, phi_roll: 0.0960437874565761, phi_yaw: -0.10135001487390678, phi_add: 0.21614141976875453, dphi_roll: 0.1807716411490225, dphi_yaw: 0.08121677487581086, dphi_add: -0.008912322205027263, bias: 0.20032963554872418}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9522782866360142, inter_leg: 0.9636547525248207, stance_knee: 0.8951161607773497, swing_knee: 0.8954554376160628, stance_ankle: 1.0698754328979003, swing_ankle: 1.0329525904191856, hip_adduction: 0.9481447698315499}
    pd_gains:
      upper_body: {kp: 36.94195277002548, kd: 1.1718880972240933}
      inter_leg: {kp: 28.131743330289837, kd: 0.26169476007473}
      stance_knee: {kp: 39.66133503501791, kd: 1.296548727214314}
      swing_knee: {kp: 2.800848830545908, kd: 0.06783555688825903}
      stance_ankle: {kp: 34.40784003877514, kd: 0.38074622194259}
      swing_ankle: {kp: 6.793315851140424, kd: 0.2923024564443884}
      hip_adduction: {kp: 15.310074613678399, kd: 1.068345601985149}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14757722951759455, phi_a_st: -0.459920000746382, dphi_b: -0.05319965299463556, dphi_k_st: 0.1345558976473297, dphi_k_sw: -0.004526902105569596, dphi_a_st: 0.07934242681550992, bias: -0.431704699221238}
      inter_leg: {phi_t_st: 0.10790427509995114, phi_il: 0.0934128670586374, phi_k_st: 0.021046965576815613, phi_k_sw: -0.16286071356434206, phi_a_st: 0.15312132368285505, dphi_il: -0.36013688102798747, bias: 0.5823074517705042}
      stance_knee: {phi_k_st: -0.1265596562456074, dphi_k_st: 0.22052557642903875, bias: 0.11698586681112726}
      swing_knee: {phi_k_sw: 0.21154100598113323, dphi_k_sw: 0.12904780506514263, bias: -0.24033607520459466}
      stance_ankle: {phi_b: -0.05421483226960215, phi_k_st: 0.009129039535573341, phi_a_st: 0.17554685050581417, phi_a_sw: 0.036819639249623184, dphi_t_st: 0.015421875537162044, dphi_il: -0.06427243324990245, dphi_k_st: -0.04490766778527766, dphi_a_st: 0.012037787984863962, dphi_a_sw: 0.0054829748754893085, bias: -0.5244066681979781}
      swing_ankle: {phi_a_sw: 0.0073559227597794295, dphi_a_sw: -0.15248860522551705, bias: 0.05325829379876479}
      hip_adduction: {phi_a_st: 0.30495681451831036, dphi_a_st: -0.07851609177387761, phi_roll: 0.09607709040544112, phi_yaw: -0.08241050880977915, phi_add: 0.2222479084051205, dphi_roll: 0.2039918251704644, dphi_yaw: 0.06964307564417001, dphi_add: -0.033826452507763026, bias: 0.21119656852324462}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9552576268392428, inter_leg: 0.9435754064732768, stance_knee: 0.9415056427702118, swing_knee: 0.8786456492729883, stance_ankle: 1.0414463795133544, swing_ankle: 1.0090616761551272, hip_adduction: 0.9611060310068926}
    pd_gains:
      upper_body: {kp: 36.95961306333695, kd: 1.1116910931725354}
      inter_leg: {kp: 28.14718162441422, kd: 0.2645947791257479}
      stance_knee: {kp: 39.68755472983064, kd: 1.3078530938930948}
      swing_knee: {kp: 2.7964926361061866, kd: 0.0695836234571589}
      stance_ankle: {kp: 34.3640839926994, kd: 0.4037310027212014}
      swing_ankle: {kp: 6.769769702259578, kd: 0.3156816520436618}
      hip_adduction: {kp: 15.330071124603455, kd: 1.0610461741235586}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13860709087186884, phi_a_st: -0.46765630434984407, dphi_b: -0.03964945688994892, dphi_k_st: 0.16547998362313138, dphi_k_sw: -0.006487495062684505, dphi_a_st: 0.10576535100258833, bias: -0.40938848769191694}
      inter_leg: {phi_t_st: 0.1198856656959661, phi_il: 0.15647842286397357, phi_k_st: 0.052459210674237935, phi_k_sw: -0.13949170204952918, phi_a_st: 0.24843978722819401, dphi_il: -0.3678015512827448, bias: 0.5839922553339771}
      stance_knee: {phi_k_st: -0.11518020722788072, dphi_k_st: 0.2736845271973785, bias: 0.12689525258869996}
      swing_knee: {phi_k_sw: 0.23007575494553886, dphi_k_sw: 0.12051782081961872, bias: -0.28019873496823144}
      stance_ankle: {phi_b: -0.06394632651000823, phi_k_st: -0.023518867469713763, phi_a_st: 0.17505513523549424, phi_a_sw: 0.03129353016294117, dphi_t_st: 0.019883754536948822, dphi_il: -0.03845903156531536, dphi_k_st: -0.06405123034619062, dphi_a_st: 0.013711458295415193, dphi_a_sw: 0.0009703113749333237, bias: -0.5298698028644803}
      swing_ankle: {phi_a_sw: -0.04895379072773914, dphi_a_sw: -0.15973746722963708, bias: 0.06880286424997788}
      hip_adduction: {phi_a_st: 0.3286879337333069, dphi_a_st: -0.08239979962579969, phi_roll: 0.06640221896602931, phi_yaw: -0.06931885089154255, phi_add: 0.1923368738941913, dphi_roll: 0.1739571171890138, dphi_yaw: 0.07132419151534242, dphi_add: -0.03585587645720462, bias: 0.2204531197129724}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9210006765008637, inter_leg: 0.9339838924662929, stance_knee: 0.905803121986796, swing_knee: 0.9058024311723069, stance_ankle: 1.0189139456897367, swing_ankle: 1.0034739052318253, hip_adduction: 0.9755322111448427}
    pd_gains:
      upper_body: {kp: 36.944667402103676, kd: 1.1584027696149313}
      inter_leg: {kp: 28.131604674469774, kd: 0.279961288290884}
      stance_knee: {kp: 39.67948950868145, kd: 1.2405138930678932}
      swing_knee: {kp: 2.8135397083217137, kd: 0.06424014317040781}
      stance_ankle: {kp: 34.36759798920421, kd: 0.38671749134133737}
      swing_ankle: {kp: 6.801751761973548, kd: 0.27814384089552496}
      hip_adduction: {kp: 15.368649328437577, kd: 1.0747326459557809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15088531783790185, phi_a_st: -0.45953677921426705, dphi_b: -0.03458057653769562, dphi_k_st: 0.15836778211263802, dphi_k_sw: 0.0009404691650111625, dphi_a_st: 0.05287251816481703, bias: -0.42108391015324564}
      inter_leg: {phi_t_st: 0.11884296964447694, phi_il: 0.13646365754907847, phi_k_st: 0.05355718099600305, phi_k_sw: -0.15038213681657528, phi_a_st: 0.23391445523418955, dphi_il: -0.38032723031830823, bias: 0.5672242757471095}
      stance_knee: {phi_k_st: -0.11642729700177826, dphi_k_st: 0.22172079681287318, bias: 0.11714415627401385}
      swing_knee: {phi_k_sw: 0.22219998244210046, dphi_k_sw: 0.10724125148824534, bias: -0.24079370342909784}
      stance_ankle: {phi_b: -0.05869592570949356, phi_k_st: -0.017430437296430592, phi_a_st: 0.17771858853490546, phi_a_sw: 0.04154513425773468, dphi_t_st: -0.0008123655344670867, dphi_il: -0.062966984414979, dphi_k_st: -0.04951840856787334, dphi_a_st: 0.02945892107076682, dphi_a_sw: 0.026458260530403024, bias: -0.5175804475819986}
      swing_ankle: {phi_a_sw: 0.0018270351347182585, dphi_a_sw: -0.1675054512484246, bias: 0.07527928792915113}
      hip_adduction: {phi_a_st: 0.3106469622240379, dphi_a_st: -0.08852495996670849, phi_roll: 0.10029330728930413, phi_yaw: -0.10636253788127877, phi_add: 0.21467981563733743, dphi_roll: 0.18631310555408556, dphi_yaw: 0.042779968963891336, dphi_add: -0.06892084551569008, bias: 0.20460202256259447}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9541859618776326, inter_leg: 0.9503552355532425, stance_knee: 0.9122895499765808, swing_knee: 0.9141306031331164, stance_ankle: 1.0379911452685573, swing_ankle: 0.9999304269614011, hip_adduction: 0.9676099600328907}
    pd_gains:
      upper_body: {kp: 36.93817379986417, kd: 1.1741774094758346}
      inter_leg: {kp: 28.133314886989258, kd: 0.27717183913848414}
      stance_knee: {kp: 39.69315054451997, kd: 1.2973871228779965}
      swing_knee: {kp: 2.787232489360793, kd: 0.07731361213336069}
      stance_ankle: {kp: 34.37482345863426, kd: 0.3845587567684665}
      swing_ankle: {kp: 6.777336437196699, kd: 0.2711452177614507}
      hip_adduction: {kp: 15.370141419309954, kd: 1.0662667876904663}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14588369722350775, phi_a_st: -0.48269023868653316, dphi_b: -0.043555168146731126, dphi_k_st: 0.15957910367892558, dphi_k_sw: 0.007458744116042297, dphi_a_st: 0.042865216145202646, bias: -0.4090560267998103}
      inter_leg: {phi_t_st: 0.11785021780986984, phi_il: 0.10260859098065456, phi_k_st: 0.045580767172900195, phi_k_sw: -0.1487653780780822, phi_a_st: 0.23507715865627632, dphi_il: -0.3625629878010519, bias: 0.5907205171828751}
      stance_knee: {phi_k_st: -0.12347208434869204, dphi_k_st: 0.23066509174664804, bias: 0.12961888596627003}
      swing_knee: {phi_k_sw: 0.20393918126451935, dphi_k_sw: 0.11533261642280113, bias: -0.24193404669254975}
      stance_ankle: {phi_b: -0.05576949177920299, phi_k_st: -0.013301053803463523, phi_a_st: 0.15463205128975066, phi_a_sw: 0.028021659918259237, dphi_t_st: 0.03860655681324223, dphi_il: -0.056383751953650835, dphi_k_st: -0.018478708778449843, dphi_a_st: 0.02624283934843756, dphi_a_sw: 0.005935697450293799, bias: -0.5133288844185125}
      swing_ankle: {phi_a_sw: -0.07371676047914054, dphi_a_sw: -0.13384435782560183, bias: 0.0402815101546069}
      hip_adduction: {phi_a_st: 0.3256055754592458, dphi_a_st: -0.07454088122104749, phi_roll: 0.10167150703795748, phi_yaw: -0.09186960091311025, phi_add: 0.17001252977050613, dphi_roll: 0.18326533801270364, dphi_yaw: 0.04514616351588922, dphi_add: -0.054597506273802, bias: 0.19912881754753048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429676533078617, inter_leg: 0.9486818763280666, stance_knee: 0.9337026659940799, swing_knee: 0.8792083854111714, stance_ankle: 1.0876556863505882, swing_ankle: 1.0069824614597145, hip_adduction: 0.9627598920937879}
    pd_gains:
      upper_body: {kp: 36.953884441824584, kd: 1.104863936559248}
      inter_leg: {kp: 28.14633071138717, kd: 0.27322004415292656}
      stance_knee: {kp: 39.70105160327975, kd: 1.2411318041509432}
      swing_knee: {kp: 2.7989371153462708, kd: 0.07326474810582023}
      stance_ankle: {kp: 34.399010744453676, kd: 0.3955946724061423}
      swing_ankle: {kp: 6.763514274833936, kd: 0.3172794239149834}
      hip_adduction: {kp: 15.359072201917497, kd: 1.080247387568359}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13554251484385138, phi_a_st: -0.4506853759288414, dphi_b: -0.03581634806704312, dphi_k_st: 0.1710049717929297, dphi_k_sw: 0.010756862018708842, dphi_a_st: 0.07792633311191123, bias: -0.41370572326695026}
      inter_leg: {phi_t_st: 0.12253444828729942, phi_il: 0.16142752394663845, phi_k_st: 0.05655888386583291, phi_k_sw: -0.14563706959391418, phi_a_st: 0.23841850285513927, dphi_il: -0.38367404260835464, bias: 0.5868954528848708}
      stance_knee: {phi_k_st: -0.11718072499401136, dphi_k_st: 0.280655997860013, bias: 0.1243395345845547}
      swing_knee: {phi_k_sw: 0.23177959409378981, dphi_k_sw: 0.12722834010980244, bias: -0.28050922283632246}
      stance_ankle: {phi_b: -0.059309057441134905, phi_k_st: -0.03220796611457275, phi_a_st: 0.13820631350801144, phi_a_sw: 0.04359877701386208, dphi_t_st: 0.016977650544371205, dphi_il: -0.05326294811883822, dphi_k_st: -0.06672514542858038, dphi_a_st: 0.021705948832264878, dphi_a_sw: 0.0046079824753765194, bias: -0.5110165350776813}
      swing_ankle: {phi_a_sw: -0.050943112728016764, dphi_a_sw: -0.1616290873612995, bias: 0.0674072175272615}
      hip_adduction: {phi_a_st: 0.32759783767843026, dphi_a_st: -0.08976916735015257, phi_roll: 0.0653801372145802, phi_yaw: -0.09464704307749548, phi_add: 0.1905424260757975, dphi_roll: 0.1654425644984339, dphi_yaw: 0.07137022663937696, dphi_add: -0.017325396265166618, bias: 0.21155426655692303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627444302099708, inter_leg: 0.9451237451637947, stance_knee: 0.8477712360987465, swing_knee: 0.9070384201143874, stance_ankle: 1.0454609945809852, swing_ankle: 1.000263079762677, hip_adduction: 0.9664672154025719}
    pd_gains:
      upper_body: {kp: 36.920888960515335, kd: 1.1057754590476563}
      inter_leg: {kp: 28.13546601653151, kd: 0.2657041379527243}
      stance_knee: {kp: 39.69133991715402, kd: 1.29175907440563}
      swing_knee: {kp: 2.79588356751941, kd: 0.08425927888835302}
      stance_ankle: {kp: 34.346471162922434, kd: 0.39190444243199085}
      swing_ankle: {kp: 6.767649076866935, kd: 0.3231099983428745}
      hip_adduction: {kp: 15.334282236466219, kd: 1.062230039408395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15203871787442666, phi_a_st: -0.46900757300339524, dphi_b: -0.06321280135146137, dphi_k_st: 0.16780220307605012, dphi_k_sw: -0.012182530092745518, dphi_a_st: 0.07037609602111092, bias: -0.4104901954802007}
      inter_leg: {phi_t_st: 0.12296412909842863, phi_il: 0.11295901261960592, phi_k_st: 0.05969731387940548, phi_k_sw: -0.17527895257059814, phi_a_st: 0.24109672268816923, dphi_il: -0.369395979491939, bias: 0.6000318489043054}
      stance_knee: {phi_k_st: -0.1220865915505245, dphi_k_st: 0.2738907275738056, bias: 0.12332946782247109}
      swing_knee: {phi_k_sw: 0.2375833240801638, dphi_k_sw: 0.1369881462420062, bias: -0.2353458422074736}
      stance_ankle: {phi_b: -0.06910291148930774, phi_k_st: -0.008150303043455483, phi_a_st: 0.1711964621201035, phi_a_sw: 0.05462938985848424, dphi_t_st: 0.018740320495713374, dphi_il: -0.07358362105054304, dphi_k_st: -0.04692836428901246, dphi_a_st: 0.01455642937596481, dphi_a_sw: 0.0005729304703639727, bias: -0.5268692043906289}
      swing_ankle: {phi_a_sw: -0.049830260318176944, dphi_a_sw: -0.1668071916301007, bias: 0.068877790191018}
      hip_adduction: {phi_a_st: 0.323623247479806, dphi_a_st: -0.0890620964146417, phi_roll: 0.06944684351150958, phi_yaw: -0.07808856373077809, phi_add: 0.18918327698072834, dphi_roll: 0.1699395577078819, dphi_yaw: 0.04611090675819229, dphi_add: -0.03341481759430007, bias: 0.21726610262987409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9381307033908312, inter_leg: 0.9422942740701574, stance_knee: 0.8674394509495319, swing_knee: 0.8642694938082629, stance_ankle: 1.0384822205003557, swing_ankle: 1.0000980911437618, hip_adduction: 0.9673243109914615}
    pd_gains:
      upper_body: {kp: 36.926968845631116, kd: 1.1642245466519316}
      inter_leg: {kp: 28.13281410760642, kd: 0.27343692054639457}
      stance_knee: {kp: 39.68725198703145, kd: 1.239950695487423}
      swing_knee: {kp: 2.801466750812176, kd: 0.05595914526420445}
      stance_ankle: {kp: 34.33093000741033, kd: 0.3868886495102821}
      swing_ankle: {kp: 6.824900754020779, kd: 0.291556381798465}
      hip_adduction: {kp: 15.329945737635812, kd: 1.079319860502879}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10862325391730358, phi_a_st: -0.46019397554041974, dphi_b: -0.04038531317430614, dphi_k_st: 0.15411117273805047, dphi_k_sw: 0.013800873474845472, dphi_a_st: 0.06972864101222548, bias: -0.41141346998143263}
      inter_leg: {phi_t_st: 0.12097358579001986, phi_il: 0.13360793505807494, phi_k_st: 0.028637547368132812, phi_k_sw: -0.12160674545370419, phi_a_st: 0.2262306189056545, dphi_il: -0.3666940289818657, bias: 0.5808865714978159}
      stance_knee: {phi_k_st: -0.12174664736357127, dphi_k_st: 0.22889080744587031, bias: 0.09694125500482711}
      swing_knee: {phi_k_sw: 0.23042517005382973, dphi_k_sw: 0.10564411188342031, bias: -0.24022529206115753}
      stance_ankle: {phi_b: -0.062114219697802724, phi_k_st: -0.005689068733305678, phi_a_st: 0.1597154659681945, phi_a_sw: 0.04550563424009385, dphi_t_st: 0.02233108251522122, dphi_il: -0.06403933091097391, dphi_k_st: -0.05400834991519249, dphi_a_st: 0.009864610709800437, dphi_a_sw: 0.021781139696918892, bias: -0.5345135145729281}
      swing_ankle: {phi_a_sw: -0.003699427903748376, dphi_a_sw: -0.16897726015807782, bias: 0.07913960498370462}
      hip_adduction: {phi_a_st: 0.30842881055923543, dphi_a_st: -0.08281453707767297, phi_roll: 0.07493429141295843, phi_yaw: -0.06734995383626571, phi_add: 0.2203100560729903, dphi_roll: 0.2069293834877254, dphi_yaw: 0.06873719000470918, dphi_add: -0.02187556094983119, bias: 0.2307960910335757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390574440730662, inter_leg: 0.9595724852306691, stance_knee: 0.9100988820732396, swing_knee: 0.8863753000930263, stance_ankle: 1.0319450355070983, swing_ankle: 0.9934724452256014, hip_adduction: 0.9611863959907303}
    pd_gains:
      upper_body: {kp: 36.950059586216845, kd: 1.1684213420869987}
      inter_leg: {kp: 28.14395930940373, kd: 0.2870934834834649}
      stance_knee: {kp: 39.66024023516818, kd: 1.2900136430151716}
      swing_knee: {kp: 2.795361070671422, kd: 0.08164982377551078}
      stance_ankle: {kp: 34.4026956291914, kd: 0.4350115239849182}
      swing_ankle: {kp: 6.765507227467304, kd: 0.3176641850458093}
      hip_adduction: {kp: 15.299542531810255, kd: 1.0858051599982352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14404371853147713, phi_a_st: -0.46365566753723203, dphi_b: -0.04703177065185094, dphi_k_st: 0.15240908778038245, dphi_k_sw: -0.0005231937899791896, dphi_a_st: 0.06135637925460093, bias: -0.4214048985690117}
      inter_leg: {phi_t_st: 0.12451573795264143, phi_il: 0.09747409977859164, phi_k_st: 0.028408723497092888, phi_k_sw: -0.13776554216493983, phi_a_st: 0.23462692012203526, dphi_il: -0.36947881449274594, bias: 0.5953647925664793}
      stance_knee: {phi_k_st: -0.10930645975384184, dphi_k_st: 0.22248382254052534, bias: 0.12738231270952405}
      swing_knee: {phi_k_sw: 0.23402829588331509, dphi_k_sw: 0.1249681969250081, bias: -0.22995299916882345}
      stance_ankle: {phi_b: -0.05195425581094932, phi_k_st: -0.007632804881800375, phi_a_st: 0.1679448608052215, phi_a_sw: 0.06493219546721349, dphi_t_st: -0.0281958137019454, dphi_il: -0.0691160264025114, dphi_k_st: -0.03788030015873945, dphi_a_st: 0.031207211685282912, dphi_a_sw: 0.008788971895539932, bias: -0.5466743805180885}
      swing_ankle: {phi_a_sw: 0.0156300978166027, dphi_a_sw: -0.13336248371663545, bias: 0.06740172849453104}
      hip_adduction: {phi_a_st: 0.30046451375204863, dphi_a_st: -0.08935413427510255, phi_roll: 0.08157889859005527, phi_yaw: -0.11543561978042811, phi_add: 0.17630182743286424, dphi_roll: 0.1902819553173194, dphi_yaw: 0.07599666609210809, dphi_add: -0.011009741846000749, bias: 0.23319538433328227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9688169284657709, inter_leg: 0.967760152999177, stance_knee: 0.8855932363627197, swing_knee: 0.9156272319603619, stance_ankle: 1.029717109582159, swing_ankle: 1.0115812984024137, hip_adduction: 0.9329922639228551}
    pd_gains:
      upper_body: {kp: 36.935009353590765, kd: 1.172312692244775}
      inter_leg: {kp: 28.136789052041895, kd: 0.26185041879712023}
      stance_knee: {kp: 39.634277104965506, kd: 1.2870730224899865}
      swing_knee: {kp: 2.8048091133767588, kd: 0.05623530102351283}
      stance_ankle: {kp: 34.37476145667597, kd: 0.412516005099512}
      swing_ankle: {kp: 6.804994548649897, kd: 0.27973783645065414}
      hip_adduction: {kp: 15.314170680673714, kd: 1.083772323591219}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13253209999272278, phi_a_st: -0.4329083248349321, dphi_b: -0.02837703867410518, dphi_k_st: 0.16109592559588554, dphi_k_sw: -0.011791080632635113, dphi_a_st: 0.07871694704085112, bias: -0.4317672413762527}
      inter_leg: {phi_t_st: 0.12231669572760404, phi_il: 0.1435711683744602, phi_k_st: 0.02442800010451824, phi_k_sw: -0.12161196812465375, phi_a_st: 0.23728074892454734, dphi_il: -0.3587511394194401, bias: 0.5907223831481698}
      stance_knee: {phi_k_st: -0.1315663174657026, dphi_k_st: 0.2283263344130012, bias: 0.13181692256480249}
      swing_knee: {phi_k_sw: 0.16920773895294064, dphi_k_sw: 0.12152291726195884, bias: -0.21917425372008364}
      stance_ankle: {phi_b: -0.05499209648222006, phi_k_st: -0.006458046399082261, phi_a_st: 0.16898028835578466, phi_a_sw: 0.035808743154875665, dphi_t_st: 0.03227850394323084, dphi_il: -0.06154368717127382, dphi_k_st: -0.05646702407993912, dphi_a_st: 0.022156455481804678, dphi_a_sw: 0.027882417811062425, bias: -0.49759050225127366}
      swing_ankle: {phi_a_sw: -0.028916966929696086, dphi_a_sw: -0.16007969624440002, bias: 0.04336419032526566}
      hip_adduction: {phi_a_st: 0.302024277674004, dphi_a_st: -0.0949109573872113, phi_roll: 0.07469779839813584, phi_yaw: -0.07565112489591476, phi_add: 0.21890325021558982, dphi_roll: 0.18682903558712474, dphi_yaw: 0.08640722307439258, dphi_add: -0.05858801558219876, bias: 0.21555153744394595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9566962242949154, inter_leg: 0.9699932534128161, stance_knee: 0.9162169429830498, swing_knee: 0.8936889050777748, stance_ankle: 1.052188094495545, swing_ankle: 1.0075530546769653, hip_adduction: 0.9763764489413573}
    pd_gains:
      upper_body: {kp: 36.95813683068332, kd: 1.1663211564396994}
      inter_leg: {kp: 28.141946079907772, kd: 0.2254003419627952}
      stance_knee: {kp: 39.68608476401279, kd: 1.3259985435577002}
      swing_knee: {kp: 2.809638853110987, kd: 0.04721841685899899}
      stance_ankle: {kp: 34.33352569987912, kd: 0.39783809600587117}
      swing_ankle: {kp: 6.8308991413906135, kd: 0.28555033281148223}
      hip_adduction: {kp: 15.373636572525628, kd: 1.0803168047661735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12403840149505649, phi_a_st: -0.42293272941901155, dphi_b: -0.040929463073496056, dphi_k_st: 0.1467880609889471, dphi_k_sw: -0.004422238498612085, dphi_a_st: 0.0709517016785155, bias: -0.40116455147769564}
      inter_leg: {phi_t_st: 0.12083565387509569, phi_il: 0.15814341041980462, phi_k_st: 0.03129180594168811, phi_k_sw: -0.15327284667057273, phi_a_st: 0.16351785405221014, dphi_il: -0.35784015086165766, bias: 0.5882661014962061}
      stance_knee: {phi_k_st: -0.10422645517432216, dphi_k_st: 0.25317876640395776, bias: 0.11955094044243389}
      swing_knee: {phi_k_sw: 0.21262581415865106, dphi_k_sw: 0.10968390935184694, bias: -0.2580054187795915}
      stance_ankle: {phi_b: -0.06306498111799581, phi_k_st: -0.02071035666263129, phi_a_st: 0.1313898223997363, phi_a_sw: 0.02362087288116475, dphi_t_st: 0.008686073374714914, dphi_il: -0.03491201302461026, dphi_k_st: -0.08195033566014162, dphi_a_st: 0.030967385088266103, dphi_a_sw: 0.022717610607625043, bias: -0.5172246927604329}
      swing_ankle: {phi_a_sw: 0.01694083633888003, dphi_a_sw: -0.14076197909853222, bias: 0.03320387384609101}
      hip_adduction: {phi_a_st: 0.3209699770347435, dphi_a_st: -0.041077679648855975, phi_roll: 0.07541781348018255, phi_yaw: -0.05709844643156468, phi_add: 0.2295084840833609, dphi_roll: 0.18301015266274037, dphi_yaw: 0.06184871000114771, dphi_add: -0.049861621957022054, bias: 0.23138358942040715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627444302099708, inter_leg: 0.9614740370705038, stance_knee: 0.9042195793528132, swing_knee: 0.8747553401373885, stance_ankle: 1.0845231620763496, swing_ankle: 1.000263079762677, hip_adduction: 0.9476380017836624}
    pd_gains:
      upper_body: {kp: 36.95507151700831, kd: 1.1057754590476563}
      inter_leg: {kp: 28.128401299948337, kd: 0.2657041379527243}
      stance_knee: {kp: 39.6969833224343, kd: 1.3076355122271466}
      swing_knee: {kp: 2.8021930953144807, kd: 0.07712748302860176}
      stance_ankle: {kp: 34.37074200934415, kd: 0.4259060427557057}
      swing_ankle: {kp: 6.851189282821372, kd: 0.31748185411737423}
      hip_adduction: {kp: 15.31013712980581, kd: 1.0755255726417379}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13650681867111997, phi_a_st: -0.46427339721360134, dphi_b: -0.05559243094228149, dphi_k_st: 0.16780220307605012, dphi_k_sw: -0.015714919325216792, dphi_a_st: 0.10180009090801784, bias: -0.4146879939050972}
      inter_leg: {phi_t_st: 0.1103155507881037, phi_il: 0.15475269547348908, phi_k_st: 0.05969731387940548, phi_k_sw: -0.13758101857644695, phi_a_st: 0.24109672268816923, dphi_il: -0.36106703139265023, bias: 0.5848970611875172}
      stance_knee: {phi_k_st: -0.11417276322087776, dphi_k_st: 0.26855484129536655, bias: 0.10798863239823922}
      swing_knee: {phi_k_sw: 0.21899688040847873, dphi_k_sw: 0.12002036113117928, bias: -0.2470230814592105}
      stance_ankle: {phi_b: -0.05719155764401988, phi_k_st: -0.013943260535967542, phi_a_st: 0.16948219119021699, phi_a_sw: 0.03410529716973007, dphi_t_st: 0.018740320495713374, dphi_il: -0.05232808612372555, dphi_k_st: -0.06808218500990981, dphi_a_st: 0.01455642937596481, dphi_a_sw: 0.0005729304703639727, bias: -0.5152435787980701}
      swing_ankle: {phi_a_sw: -0.08221155254905897, dphi_a_sw: -0.1557874648191577, bias: 0.068877790191018}
      hip_adduction: {phi_a_st: 0.33877841162874367, dphi_a_st: -0.08403853733319837, phi_roll: 0.06944684351150958, phi_yaw: -0.07808856373077809, phi_add: 0.19629010801931274, dphi_roll: 0.1699395577078819, dphi_yaw: 0.07195655656292009, dphi_add: -0.017837821943330046, bias: 0.20821266686482304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149895864008413, inter_leg: 0.9253475406132585, stance_knee: 0.9083305367579142, swing_knee: 0.9133209590449974, stance_ankle: 1.057789091917004, swing_ankle: 1.0075156396688743, hip_adduction: 0.9495578870797419}
    pd_gains:
      upper_body: {kp: 36.95185910026263, kd: 1.1006503955669085}
      inter_leg: {kp: 28.140076827259435, kd: 0.2530548254775807}
      stance_knee: {kp: 39.69264792682606, kd: 1.2506973245455713}
      swing_knee: {kp: 2.818655128516765, kd: 0.05995597755681468}
      stance_ankle: {kp: 34.37798261465381, kd: 0.42154350183131273}
      swing_ankle: {kp: 6.81294125900126, kd: 0.29728851425688163}
      hip_adduction: {kp: 15.384978728393536, kd: 1.0753793367925009}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11654087790876438, phi_a_st: -0.46166882851178204, dphi_b: -0.04980964789448273, dphi_k_st: 0.14734473667706038, dphi_k_sw: -0.0017222252460799403, dphi_a_st: 0.07197857618302837, bias: -0.42826332029302366}
      inter_leg: {phi_t_st: 0.12402787502652671, phi_il: 0.10450954311768566, phi_k_st: 0.0349464384990463, phi_k_sw: -0.15610915004321427, phi_a_st: 0.24131619457510797, dphi_il: -0.38722186475731507, bias: 0.617401858000146}
      stance_knee: {phi_k_st: -0.14484194599124645, dphi_k_st: 0.24234829168879538, bias: 0.1355047379514116}
      swing_knee: {phi_k_sw: 0.22547435961187617, dphi_k_sw: 0.09692779502167806, bias: -0.29803187629298383}
      stance_ankle: {phi_b: -0.05426939739942594, phi_k_st: 0.018324418637175113, phi_a_st: 0.13528719290026808, phi_a_sw: 0.015947434745384945, dphi_t_st: 0.031093200649625667, dphi_il: -0.047450312509671466, dphi_k_st: -0.06684260817426652, dphi_a_st: -0.0015496868742842095, dphi_a_sw: 0.014706563966180329, bias: -0.5393721587242066}
      swing_ankle: {phi_a_sw: -0.009150899745709734, dphi_a_sw: -0.1452733323601825, bias: 0.04351685150148098}
      hip_adduction: {phi_a_st: 0.34551627484590575, dphi_a_st: -0.022020263690079356, phi_roll: 0.05272644351631167, phi_yaw: -0.07722330117882842, phi_add: 0.18212845570010988, dphi_roll: 0.1810094142819699, dphi_yaw: 0.08544682080951066, dphi_add: -0.07080460278596176, bias: 0.21774004191438112}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356418346790742, inter_leg: 0.9451237451637947, stance_knee: 0.9096588466298187, swing_knee: 0.884152840720022, stance_ankle: 1.0748026634235972, swing_ankle: 1.000263079762677, hip_adduction: 0.9414570801492054}
    pd_gains:
      upper_body: {kp: 36.95301323812699, kd: 1.11256934010022}
      inter_leg: {kp: 28.13541872531617, kd: 0.257254977730884}
      stance_knee: {kp: 39.68773251033151, kd: 1.3060472019100118}
      swing_knee: {kp: 2.7895995916405374, kd: 0.05878142619068297}
      stance_ankle: {kp: 34.33925428948781, kd: 0.39824035403837665}
      swing_ankle: {kp: 6.8065562610359835, kd: 0.3098901074928755}
      hip_adduction: {kp: 15.369940466518086, kd: 1.062230039408395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13650681867111997, phi_a_st: -0.4694293758233053, dphi_b: -0.03510882902627719, dphi_k_st: 0.16780220307605012, dphi_k_sw: -0.012182530092745518, dphi_a_st: 0.10180009090801784, bias: -0.4174206136710663}
      inter_leg: {phi_t_st: 0.11774542286391465, phi_il: 0.15131289011849192, phi_k_st: 0.05969731387940548, phi_k_sw: -0.1339127367404122, phi_a_st: 0.22543430574644682, dphi_il: -0.3732621578180885, bias: 0.5848970611875172}
      stance_knee: {phi_k_st: -0.11417276322087776, dphi_k_st: 0.22844104333718912, bias: 0.12332946782247109}
      swing_knee: {phi_k_sw: 0.2323032366377115, dphi_k_sw: 0.12003086080527936, bias: -0.23805265432788275}
      stance_ankle: {phi_b: -0.07228329472121117, phi_k_st: -0.020421823446070884, phi_a_st: 0.14112231179244977, phi_a_sw: 0.03410529716973007, dphi_t_st: 0.018740320495713374, dphi_il: -0.04658667500979672, dphi_k_st: -0.04839999697639618, dphi_a_st: 0.02371900321921844, dphi_a_sw: 0.007268923708930385, bias: -0.5338278858074447}
      swing_ankle: {phi_a_sw: -0.04659109606471083, dphi_a_sw: -0.1708599768921572, bias: 0.068877790191018}
      hip_adduction: {phi_a_st: 0.33056325866643854, dphi_a_st: -0.07988502863509261, phi_roll: 0.09528221820413536, phi_yaw: -0.08059113670447943, phi_add: 0.1885318166236714, dphi_roll: 0.1699395577078819, dphi_yaw: 0.07195655656292009, dphi_add: -0.03341481759430007, bias: 0.21726610262987409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346098915062363, inter_leg: 0.9590127179860262, stance_knee: 0.897374364079411, swing_knee: 0.8777669936057537, stance_ankle: 1.0390506321974462, swing_ankle: 1.0100497451710602, hip_adduction: 0.9205610460194857}
    pd_gains:
      upper_body: {kp: 36.925925973219, kd: 1.1077135492061603}
      inter_leg: {kp: 28.150242170931403, kd: 0.26962197112553793}
      stance_knee: {kp: 39.69905126151471, kd: 1.2602858354139788}
      swing_knee: {kp: 2.800317896963981, kd: 0.05224543334944188}
      stance_ankle: {kp: 34.33877624098731, kd: 0.41484030867450966}
      swing_ankle: {kp: 6.7934674636611305, kd: 0.298723422203811}
      hip_adduction: {kp: 15.35867483864263, kd: 1.0803454811700115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1388252840552138, phi_a_st: -0.4821967748437781, dphi_b: -0.062062486795363976, dphi_k_st: 0.12384057645953564, dphi_k_sw: -0.019567873768121573, dphi_a_st: 0.11220987691615596, bias: -0.4151247990385554}
      inter_leg: {phi_t_st: 0.11132209840346202, phi_il: 0.13445672243212964, phi_k_st: 0.03247986049522095, phi_k_sw: -0.164700731733434, phi_a_st: 0.23713348284487812, dphi_il: -0.37671541468602826, bias: 0.5918839207153511}
      stance_knee: {phi_k_st: -0.11517856727817082, dphi_k_st: 0.21761254185983264, bias: 0.09918028668031835}
      swing_knee: {phi_k_sw: 0.21898200915469487, dphi_k_sw: 0.1115138303116804, bias: -0.2421000300348665}
      stance_ankle: {phi_b: -0.056984669276656734, phi_k_st: -0.009833655794305117, phi_a_st: 0.13783907605419166, phi_a_sw: 0.03824778505821955, dphi_t_st: 0.023784292065075378, dphi_il: -0.036776602177926575, dphi_k_st: -0.04629234460724651, dphi_a_st: 0.007931852792309685, dphi_a_sw: 0.0008329354270439752, bias: -0.5260229189831814}
      swing_ankle: {phi_a_sw: -0.06727360213447507, dphi_a_sw: -0.1523860192502993, bias: 0.05535888241026298}
      hip_adduction: {phi_a_st: 0.3048808160632113, dphi_a_st: -0.08216314836053251, phi_roll: 0.08613241081449462, phi_yaw: -0.0628207562547293, phi_add: 0.22935506665205008, dphi_roll: 0.1926136747417228, dphi_yaw: 0.0867545242248599, dphi_add: -0.02717104197865425, bias: 0.21001674926513364}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281601656843695, inter_leg: 0.972419538151796, stance_knee: 0.9167096314724693, swing_knee: 0.8907627306987246, stance_ankle: 1.0446539450072716, swing_ankle: 1.005500382649367, hip_adduction: 0.9648306203829927}
    pd_gains:
      upper_body: {kp: 36.944451547796284, kd: 1.163196659608822}
      inter_leg: {kp: 28.134084123237162, kd: 0.27092259338686925}
      stance_knee: {kp: 39.648214088042785, kd: 1.2250161585710995}
      swing_knee: {kp: 2.7945113369364694, kd: 0.04945530193837285}
      stance_ankle: {kp: 34.39983237278312, kd: 0.40898079437351154}
      swing_ankle: {kp: 6.7948859089451465, kd: 0.28538084620214976}
      hip_adduction: {kp: 15.37580722972286, kd: 1.1067026324522258}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14724536776806108, phi_a_st: -0.4819082110684621, dphi_b: -0.06162739009719631, dphi_k_st: 0.12196704217381406, dphi_k_sw: -0.0016407695934410075, dphi_a_st: 0.09259144354706716, bias: -0.4181742894132623}
      inter_leg: {phi_t_st: 0.13977034769203855, phi_il: 0.14125672063269304, phi_k_st: 0.02676890906901215, phi_k_sw: -0.14867515936439632, phi_a_st: 0.17548446708993387, dphi_il: -0.3699214680272072, bias: 0.592206451402315}
      stance_knee: {phi_k_st: -0.13574647981589133, dphi_k_st: 0.22160808666583628, bias: 0.11152221006310255}
      swing_knee: {phi_k_sw: 0.21692156504506177, dphi_k_sw: 0.11486146382017345, bias: -0.24847846063334778}
      stance_ankle: {phi_b: -0.06239810799491737, phi_k_st: 0.02284843508285467, phi_a_st: 0.13377625645244415, phi_a_sw: 0.02518177027930571, dphi_t_st: 0.04646680182071995, dphi_il: -0.06079214391025266, dphi_k_st: -0.07281688627618538, dphi_a_st: -0.0009586629009103748, dphi_a_sw: 0.01135650893605595, bias: -0.5240332582053723}
      swing_ankle: {phi_a_sw: -0.06320878375706873, dphi_a_sw: -0.12318154754334551, bias: 0.07107799699362133}
      hip_adduction: {phi_a_st: 0.3191799054936811, dphi_a_st: -0.0850989776468363, phi_roll: 0.06367930605589231, phi_yaw: -0.10325183431478929, phi_add: 0.23062884075754392, dphi_roll: 0.18506930968721277, dphi_yaw: 0.08091387455022898, dphi_add: -0.04625957987646876, bias: 0.23417884583045753}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9695482916336794, inter_leg: 0.9578850826158081, stance_knee: 0.9147702654554604, swing_knee: 0.9115680790566622, stance_ankle: 1.0229390395145923, swing_ankle: 1.0039561610998915, hip_adduction: 0.9257044176927152}
    pd_gains:
      upper_body: {kp: 36.938684276217295, kd: 1.1639815757648262}
      inter_leg: {kp: 28.166995106015726, kd: 0.2602067299760896}
      stance_knee: {kp: 39.631433151053734, kd: 1.2375195848725542}
      swing_knee: {kp: 2.799630313284394, kd: 0.06365212441035091}
      stance_ankle: {kp: 34.37737668131138, kd: 0.40657930606604403}
      swing_ankle: {kp: 6.806997362783212, kd: 0.2740314933941043}
      hip_adduction: {kp: 15.36253902117467, kd: 1.0805970045490951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14938480103601157, phi_a_st: -0.45572175228038597, dphi_b: -0.02297097601368086, dphi_k_st: 0.12835894107060467, dphi_k_sw: -0.013184718728956143, dphi_a_st: 0.04665208671561835, bias: -0.40934531287246256}
      inter_leg: {phi_t_st: 0.14378402362643575, phi_il: 0.1291574137190218, phi_k_st: 0.036379792996931476, phi_k_sw: -0.15346947933221877, phi_a_st: 0.23321080944432798, dphi_il: -0.35831134219203403, bias: 0.5868326144929218}
      stance_knee: {phi_k_st: -0.13258630971768315, dphi_k_st: 0.23864686899880846, bias: 0.13062038863582137}
      swing_knee: {phi_k_sw: 0.21805383258118488, dphi_k_sw: 0.10873668208950617, bias: -0.27906786401640793}
      stance_ankle: {phi_b: -0.05814702409055788, phi_k_st: -0.016287048175162435, phi_a_st: 0.13707232841557096, phi_a_sw: 0.03853208136377237, dphi_t_st: 0.01573250111092498, dphi_il: -0.06855423135310709, dphi_k_st: -0.05476587128124442, dphi_a_st: 0.01482542700409624, dphi_a_sw: 0.02310146531560932, bias: -0.49389237094883753}
      swing_ankle: {phi_a_sw: -0.0692669687132735, dphi_a_sw: -0.1569369798926918, bias: 0.040743750955222514}
      hip_adduction: {phi_a_st: 0.3235116857825463, dphi_a_st: -0.0875715506326155, phi_roll: 0.07278223043033412, phi_yaw: -0.10878894516079796, phi_add: 0.2181024363071608, dphi_roll: 0.21967905060579218, dphi_yaw: 0.05225109312967917, dphi_add: -0.05675740756845303, bias: 0.22192918591496935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413823143379886, inter_leg: 0.972915055688509, stance_knee: 0.9151827938333449, swing_knee: 0.8612893332290834, stance_ankle: 1.0667117490241103, swing_ankle: 0.9890539973755831, hip_adduction: 0.9754203073833959}
    pd_gains:
      upper_body: {kp: 36.93451696810274, kd: 1.1620426663345342}
      inter_leg: {kp: 28.13024301098081, kd: 0.2756421472919364}
      stance_knee: {kp: 39.662822919979384, kd: 1.2422630409092772}
      swing_knee: {kp: 2.803451211564951, kd: 0.055279693226388704}
      stance_ankle: {kp: 34.36326791606861, kd: 0.37281409540903865}
      swing_ankle: {kp: 6.809769582926536, kd: 0.29439308860565744}
      hip_adduction: {kp: 15.37778247884412, kd: 1.0770408342284101}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10871624656069628, phi_a_st: -0.46165376825468035, dphi_b: -0.03384261317312847, dphi_k_st: 0.13419296438600678, dphi_k_sw: 0.0066383998840465405, dphi_a_st: 0.07939607211933794, bias: -0.40588392939873763}
      inter_leg: {phi_t_st: 0.12399274192850666, phi_il: 0.1511750538858596, phi_k_st: 0.05021310520957264, phi_k_sw: -0.16026099517404363, phi_a_st: 0.23330021009642107, dphi_il: -0.3853369862909307, bias: 0.5844414707412211}
      stance_knee: {phi_k_st: -0.13397772064036972, dphi_k_st: 0.2326676277238772, bias: 0.12875480720355442}
      swing_knee: {phi_k_sw: 0.2213035165524461, dphi_k_sw: 0.10820455135597289, bias: -0.2388599929045099}
      stance_ankle: {phi_b: -0.0680474094685014, phi_k_st: 0.005638219212352904, phi_a_st: 0.1593434825388823, phi_a_sw: 0.0428267626877111, dphi_t_st: 0.043093832498369206, dphi_il: -0.07112322537990813, dphi_k_st: -0.0550794863968376, dphi_a_st: 0.012807252034274012, dphi_a_sw: 0.0055056406523498296, bias: -0.5242713862155589}
      swing_ankle: {phi_a_sw: 0.008980063521073561, dphi_a_sw: -0.12333367394253127, bias: 0.071678258238428}
      hip_adduction: {phi_a_st: 0.3295565266037055, dphi_a_st: -0.08798407585030295, phi_roll: 0.06126889265018546, phi_yaw: -0.06316115267561884, phi_add: 0.17008481516190135, dphi_roll: 0.18946489228362143, dphi_yaw: 0.055571295784637736, dphi_add: -0.00726284893728388, bias: 0.228024411890393}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230868817492855, inter_leg: 0.9742086264702767, stance_knee: 0.9104455999656694, swing_knee: 0.8539793197623073, stance_ankle: 1.0907313012601896, swing_ankle: 0.9845246114862657, hip_adduction: 0.9408133921376047}
    pd_gains:
      upper_body: {kp: 36.9398889890377, kd: 1.1663587413134673}
      inter_leg: {kp: 28.122915705981317, kd: 0.26350152587247583}
      stance_knee: {kp: 39.673327066892284, kd: 1.3364585010014716}
      swing_knee: {kp: 2.7982762772217766, kd: 0.06625382069343917}
      stance_ankle: {kp: 34.35221240333074, kd: 0.3634968555556729}
      swing_ankle: {kp: 6.818238326406819, kd: 0.2907842414545997}
      hip_adduction: {kp: 15.372666119790065, kd: 1.0824507504671164}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1074312150439734, phi_a_st: -0.45550907535835633, dphi_b: -0.03213865037912873, dphi_k_st: 0.1367455556028821, dphi_k_sw: -0.01642616351576722, dphi_a_st: 0.07372508689995318, bias: -0.4187448036749834}
      inter_leg: {phi_t_st: 0.11604906664570315, phi_il: 0.15591704139794213, phi_k_st: 0.02556404644023281, phi_k_sw: -0.14582501431061168, phi_a_st: 0.23409519366578965, dphi_il: -0.3693848727676419, bias: 0.5886261018466195}
      stance_knee: {phi_k_st: -0.1252282305368176, dphi_k_st: 0.22770846860592364, bias: 0.10873723078586868}
      swing_knee: {phi_k_sw: 0.22206483297204152, dphi_k_sw: 0.10923365080427518, bias: -0.2836558819855911}
      stance_ankle: {phi_b: -0.05501017912734961, phi_k_st: 0.013372923285911748, phi_a_st: 0.17700429924936184, phi_a_sw: 0.06278982732152096, dphi_t_st: 0.02426503253173333, dphi_il: -0.06276286625146942, dphi_k_st: -0.04337187291313815, dphi_a_st: 0.0194636035696854, dphi_a_sw: 0.008360484007144316, bias: -0.5104800722196312}
      swing_ankle: {phi_a_sw: -0.06094798821398121, dphi_a_sw: -0.15044089305208103, bias: 0.08180928169325888}
      hip_adduction: {phi_a_st: 0.3199671149353152, dphi_a_st: -0.08255012885881641, phi_roll: 0.06955672080766302, phi_yaw: -0.11363770009621252, phi_add: 0.17054133662876714, dphi_roll: 0.19325669000051424, dphi_yaw: 0.04004678268470908, dphi_add: -0.0009724285727076079, bias: 0.23799238586854804}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9285357086514097, inter_leg: 0.9559422028992736, stance_knee: 0.8770258256284241, swing_knee: 0.8821393597061888, stance_ankle: 1.0362301437756785, swing_ankle: 0.9974365018507111, hip_adduction: 0.9187765283073543}
    pd_gains:
      upper_body: {kp: 36.92864641345196, kd: 1.1081508118936412}
      inter_leg: {kp: 28.150773381630167, kd: 0.27792698514562514}
      stance_knee: {kp: 39.64768476834109, kd: 1.3044756762406085}
      swing_knee: {kp: 2.8102403362884316, kd: 0.048860175295123986}
      stance_ankle: {kp: 34.33066901218712, kd: 0.3940836443960818}
      swing_ankle: {kp: 6.805624218788823, kd: 0.297981028633539}
      hip_adduction: {kp: 15.357388658610203, kd: 1.0768714648905138}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14282573187993217, phi_a_st: -0.4568353149862123, dphi_b: -0.04246984739668496, dphi_k_st: 0.15579439929426744, dphi_k_sw: -0.0014219446976553574, dphi_a_st: 0.07081525065068715, bias: -0.4242295397183858}
      inter_leg: {phi_t_st: 0.1239459622355428, phi_il: 0.1293088970904114, phi_k_st: 0.03309287353334869, phi_k_sw: -0.17124573846921767, phi_a_st: 0.24284411143076215, dphi_il: -0.36422858698780647, bias: 0.5895359593742047}
      stance_knee: {phi_k_st: -0.11250138593994123, dphi_k_st: 0.22262531600276483, bias: 0.0968663150174265}
      swing_knee: {phi_k_sw: 0.2413000537593919, dphi_k_sw: 0.13952386426790106, bias: -0.2815285082022725}
      stance_ankle: {phi_b: -0.07557471609996677, phi_k_st: 0.003858618383825483, phi_a_st: 0.15470759988155738, phi_a_sw: 0.031459876604065413, dphi_t_st: 0.02368636783093172, dphi_il: -0.05609392748782735, dphi_k_st: -0.03569984938556782, dphi_a_st: 0.014291196240242311, dphi_a_sw: 0.01911126932899984, bias: -0.524944319969231}
      swing_ankle: {phi_a_sw: -0.06229692834265339, dphi_a_sw: -0.16664260171523707, bias: 0.06779239448159836}
      hip_adduction: {phi_a_st: 0.3096460054717973, dphi_a_st: -0.08423712932088478, phi_roll: 0.08513949258583851, phi_yaw: -0.08559143745582992, phi_add: 0.23770650451322653, dphi_roll: 0.22824292188814763, dphi_yaw: 0.07637549543519793, dphi_add: -0.026785497325684856, bias: 0.20008790313120223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9508703490748501, inter_leg: 0.9615405898834092, stance_knee: 0.8625508822458597, swing_knee: 0.8831626648078795, stance_ankle: 1.0333557560075326, swing_ankle: 1.0236191738104201, hip_adduction: 0.978828848930607}
    pd_gains:
      upper_body: {kp: 36.95029669287639, kd: 1.165124189037424}
      inter_leg: {kp: 28.143516753612516, kd: 0.24048740197896784}
      stance_knee: {kp: 39.66847266194674, kd: 1.2994257964226148}
      swing_knee: {kp: 2.7995033612367295, kd: 0.04810660894733889}
      stance_ankle: {kp: 34.375007368275405, kd: 0.3892799323215031}
      swing_ankle: {kp: 6.851877581743736, kd: 0.30171396528535693}
      hip_adduction: {kp: 15.31052873749601, kd: 1.0757041262901792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1383522423862608, phi_a_st: -0.4785667644101869, dphi_b: -0.0640677961030554, dphi_k_st: 0.14968049843561015, dphi_k_sw: -0.017564831826262523, dphi_a_st: 0.05692934406758775, bias: -0.4043512690342829}
      inter_leg: {phi_t_st: 0.10690851633267845, phi_il: 0.1282317448687532, phi_k_st: 0.03354192051980609, phi_k_sw: -0.16789521080069406, phi_a_st: 0.15642431525611394, dphi_il: -0.349981166065953, bias: 0.5872390393846493}
      stance_knee: {phi_k_st: -0.12749271200921317, dphi_k_st: 0.24513710415642992, bias: 0.13778467206879755}
      swing_knee: {phi_k_sw: 0.22315804700486444, dphi_k_sw: 0.10704753085640713, bias: -0.251531426830807}
      stance_ankle: {phi_b: -0.06663067420499813, phi_k_st: -0.004695332910686303, phi_a_st: 0.15407738753205116, phi_a_sw: 0.05732448437489961, dphi_t_st: 0.027487536621304043, dphi_il: -0.05885242188443813, dphi_k_st: -0.07153679338077873, dphi_a_st: 0.005953080130062445, dphi_a_sw: -0.0025410885469834216, bias: -0.5270558530205331}
      swing_ankle: {phi_a_sw: 0.0114323732893358, dphi_a_sw: -0.15003851370832721, bias: 0.06840992482221162}
      hip_adduction: {phi_a_st: 0.3147847491576242, dphi_a_st: -0.07118444744192139, phi_roll: 0.08817797379235583, phi_yaw: -0.10344596189789537, phi_add: 0.18512245753076598, dphi_roll: 0.22594581372559727, dphi_yaw: 0.06599034081763178, dphi_add: -0.03428501768602997, bias: 0.19150700897254866}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194142238495623, inter_leg: 0.9519602044858864, stance_knee: 0.896328642796728, swing_knee: 0.8810269459275614, stance_ankle: 1.0510904331169377, swing_ankle: 1.0050034571950377, hip_adduction: 0.9551344962511243}
    pd_gains:
      upper_body: {kp: 36.97024908060855, kd: 1.0977760213994132}
      inter_leg: {kp: 28.161529665337145, kd: 0.23089760527124858}
      stance_knee: {kp: 39.702521224842535, kd: 1.24512191561904}
      swing_knee: {kp: 2.8055747698037212, kd: 0.0826995820979464}
      stance_ankle: {kp: 34.350735218222844, kd: 0.4241681795173493}
      swing_ankle: {kp: 6.828189010557985, kd: 0.262627060653874}
      hip_adduction: {kp: 15.348094744431393, kd: 1.0754342787853124}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1471947507877439, phi_a_st: -0.46966476554858927, dphi_b: -0.04341219185113669, dphi_k_st: 0.14612545503618468, dphi_k_sw: -0.011356447040391217, dphi_a_st: 0.07699066273304865, bias: -0.41814609209943127}
      inter_leg: {phi_t_st: 0.12371219080721846, phi_il: 0.08238366512560312, phi_k_st: 0.051106060423500015, phi_k_sw: -0.16419827502204656, phi_a_st: 0.24279006350492616, dphi_il: -0.3640839172441551, bias: 0.5959672529584951}
      stance_knee: {phi_k_st: -0.11811256958594243, dphi_k_st: 0.2019936307081045, bias: 0.10564557105739475}
      swing_knee: {phi_k_sw: 0.21920740349488804, dphi_k_sw: 0.03552351762486702, bias: -0.2240697681887811}
      stance_ankle: {phi_b: -0.05944573615104256, phi_k_st: -0.017958389317589807, phi_a_st: 0.11658405509303375, phi_a_sw: 0.056396193747742795, dphi_t_st: 0.03097974583708386, dphi_il: -0.05199504969028692, dphi_k_st: -0.035420749652787346, dphi_a_st: 0.016653061328749046, dphi_a_sw: 0.0059838808122479326, bias: -0.5185691479160309}
      swing_ankle: {phi_a_sw: -0.09739381719331662, dphi_a_sw: -0.15570173326745226, bias: 0.053038258086929205}
      hip_adduction: {phi_a_st: 0.31228086927764664, dphi_a_st: -0.08286371838429678, phi_roll: 0.04506375936186147, phi_yaw: -0.10355209895026192, phi_add: 0.19587654028499196, dphi_roll: 0.19586574665953982, dphi_yaw: 0.043825916101664406, dphi_add: -0.02127831592694978, bias: 0.225259570572449}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238111817496225, inter_leg: 0.9602518891420561, stance_knee: 0.9390812958467988, swing_knee: 0.8791982865355372, stance_ankle: 1.0272610031205058, swing_ankle: 1.0276622028118227, hip_adduction: 0.9480562088854144}
    pd_gains:
      upper_body: {kp: 36.960504347264056, kd: 1.0993809046163596}
      inter_leg: {kp: 28.145486076309357, kd: 0.2612906879851325}
      stance_knee: {kp: 39.69865971155283, kd: 1.3021384770156144}
      swing_knee: {kp: 2.8064774071443317, kd: 0.06082130675196898}
      stance_ankle: {kp: 34.3619628873048, kd: 0.3993423633544947}
      swing_ankle: {kp: 6.855025733799371, kd: 0.32084689013322776}
      hip_adduction: {kp: 15.311227555035124, kd: 1.0656422076841137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13616764711889487, phi_a_st: -0.4689154994099874, dphi_b: -0.052010217479808114, dphi_k_st: 0.14978044738120014, dphi_k_sw: -0.02536712054612894, dphi_a_st: 0.07409367494882084, bias: -0.4152741511264086}
      inter_leg: {phi_t_st: 0.1234921827969468, phi_il: 0.09524771230741037, phi_k_st: 0.019861662555562213, phi_k_sw: -0.16637861376289254, phi_a_st: 0.24057995815829847, dphi_il: -0.36741532575142977, bias: 0.5878239222975521}
      stance_knee: {phi_k_st: -0.11154115833299201, dphi_k_st: 0.2681062555896916, bias: 0.1097053836124028}
      swing_knee: {phi_k_sw: 0.235253154245214, dphi_k_sw: 0.118426541134543, bias: -0.24420172232362022}
      stance_ankle: {phi_b: -0.05230539553508456, phi_k_st: -0.013451029462065256, phi_a_st: 0.16816727044295676, phi_a_sw: 0.06443632481344037, dphi_t_st: 0.03546532875419174, dphi_il: -0.043621936630394834, dphi_k_st: -0.06496793504083288, dphi_a_st: 0.020339461475938764, dphi_a_sw: -0.008710300515149498, bias: -0.5229798916382726}
      swing_ankle: {phi_a_sw: -0.08734686609876495, dphi_a_sw: -0.15672182736578905, bias: 0.07014571899900833}
      hip_adduction: {phi_a_st: 0.3277712009045587, dphi_a_st: -0.0797448561587577, phi_roll: 0.07229423024769963, phi_yaw: -0.10652044206529757, phi_add: 0.197735169155265, dphi_roll: 0.1939938609031443, dphi_yaw: 0.04713175359655468, dphi_add: -0.022104673245456702, bias: 0.2064556285316522}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170320618372542, inter_leg: 0.957506758143331, stance_knee: 0.909236342118755, swing_knee: 0.912948314928231, stance_ankle: 1.0476581504063323, swing_ankle: 0.9969089859304859, hip_adduction: 0.9207073557929963}
    pd_gains:
      upper_body: {kp: 36.97702264720764, kd: 1.1060874579007873}
      inter_leg: {kp: 28.164883995977622, kd: 0.2553986418822813}
      stance_knee: {kp: 39.71822250853285, kd: 1.3090382247409365}
      swing_knee: {kp: 2.8119105764848413, kd: 0.07865746100256601}
      stance_ankle: {kp: 34.373624569096975, kd: 0.37409134715282494}
      swing_ankle: {kp: 6.793996337498212, kd: 0.279379629701701}
      hip_adduction: {kp: 15.357216654813605, kd: 1.0796355251049863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14164422977669783, phi_a_st: -0.467837219532668, dphi_b: -0.04064328268518031, dphi_k_st: 0.16598424835271397, dphi_k_sw: -0.012175361048232284, dphi_a_st: 0.05602626953854981, bias: -0.4236868099418323}
      inter_leg: {phi_t_st: 0.13107929986683073, phi_il: 0.14610869093336823, phi_k_st: 0.03364006260882824, phi_k_sw: -0.14733924969502155, phi_a_st: 0.18471849712356284, dphi_il: -0.38085208203161364, bias: 0.5737204487310086}
      stance_knee: {phi_k_st: -0.1265368360673626, dphi_k_st: 0.19239537878991242, bias: 0.1300227545185902}
      swing_knee: {phi_k_sw: 0.2358708223854283, dphi_k_sw: 0.11299705489263004, bias: -0.2303766547023116}
      stance_ankle: {phi_b: -0.038433847599409744, phi_k_st: -0.027313081222933737, phi_a_st: 0.15174518341115575, phi_a_sw: 0.05078832924986774, dphi_t_st: 0.0035065556310445727, dphi_il: -0.059960281404940655, dphi_k_st: -0.04084948183723654, dphi_a_st: 0.040231015435974654, dphi_a_sw: -0.00322351827717466, bias: -0.4998333037969824}
      swing_ankle: {phi_a_sw: -0.04268099815326907, dphi_a_sw: -0.14480193841859415, bias: 0.06076549027959881}
      hip_adduction: {phi_a_st: 0.31667108683912804, dphi_a_st: -0.07836511185371914, phi_roll: 0.05706612208194352, phi_yaw: -0.10715234720737685, phi_add: 0.22061967240769198, dphi_roll: 0.19024821963547608, dphi_yaw: 0.0776415573091875, dphi_add: -0.06509745791337361, bias: 0.21269311333557386}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9562123163624541, inter_leg: 0.9567523201918163, stance_knee: 0.9015673362112995, swing_knee: 0.8775604335678137, stance_ankle: 1.0446759560648031, swing_ankle: 0.9959152895831543, hip_adduction: 0.972509718471872}
    pd_gains:
      upper_body: {kp: 36.93605651673473, kd: 1.108456347047999}
      inter_leg: {kp: 28.140945732268793, kd: 0.25640806292454205}
      stance_knee: {kp: 39.69717767389698, kd: 1.3081743381896311}
      swing_knee: {kp: 2.7906191325902148, kd: 0.06299828118354371}
      stance_ankle: {kp: 34.32370753178075, kd: 0.39282159963433005}
      swing_ankle: {kp: 6.787579838852613, kd: 0.2980897444964265}
      hip_adduction: {kp: 15.326171267354223, kd: 1.0689315272407165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14389496837127252, phi_a_st: -0.48273145281935304, dphi_b: -0.05160446297795858, dphi_k_st: 0.1606567441513534, dphi_k_sw: 0.004863172668359419, dphi_a_st: 0.11479509669012039, bias: -0.42742814365303394}
      inter_leg: {phi_t_st: 0.12269627944018983, phi_il: 0.13227351179080635, phi_k_st: 0.0452698866099716, phi_k_sw: -0.16048936228235933, phi_a_st: 0.16545663102074396, dphi_il: -0.3652823967325332, bias: 0.6073236281277434}
      stance_knee: {phi_k_st: -0.12118443705678632, dphi_k_st: 0.21987006687481286, bias: 0.12932316515742545}
      swing_knee: {phi_k_sw: 0.2240027836024039, dphi_k_sw: 0.11325847228825302, bias: -0.24227848572367058}
      stance_ankle: {phi_b: -0.055248983560387925, phi_k_st: 0.006878629333358009, phi_a_st: 0.18594956338170768, phi_a_sw: 0.05335474138884782, dphi_t_st: 0.04397122077460299, dphi_il: -0.043982739751291175, dphi_k_st: -0.04184056436855404, dphi_a_st: 0.004650363482100996, dphi_a_sw: 0.0021601380865017093, bias: -0.5122014783220221}
      swing_ankle: {phi_a_sw: -0.072731279148566, dphi_a_sw: -0.1282484765826, bias: 0.047723367132083305}
      hip_adduction: {phi_a_st: 0.3195216266119682, dphi_a_st: -0.07095621639343208, phi_roll: 0.08875321400631307, phi_yaw: -0.10476541789290393, phi_add: 0.1912352529394237, dphi_roll: 0.1919705408498859, dphi_yaw: 0.05420800295111894, dphi_add: -0.044142427956262546, bias: 0.23707539477647802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9278051912764775, inter_leg: 0.9690321451928059, stance_knee: 0.9231135393049208, swing_knee: 0.8940402680804819, stance_ankle: 1.0839744785062164, swing_ankle: 0.9953891379181299, hip_adduction: 0.9425465434468336}
    pd_gains:
      upper_body: {kp: 36.934151458334085, kd: 1.1682789732625178}
      inter_leg: {kp: 28.148024407161728, kd: 0.2698853554683742}
      stance_knee: {kp: 39.663203166755245, kd: 1.2213607518558658}
      swing_knee: {kp: 2.813741266816903, kd: 0.05981016658834635}
      stance_ankle: {kp: 34.40344541000573, kd: 0.4111412801902186}
      swing_ankle: {kp: 6.805416406708022, kd: 0.2849185513457259}
      hip_adduction: {kp: 15.358107076735774, kd: 1.082751680867637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10604985133373972, phi_a_st: -0.47271376511182456, dphi_b: -0.042240640492047024, dphi_k_st: 0.1206272207215431, dphi_k_sw: 0.0060616883900213225, dphi_a_st: 0.08344406918241556, bias: -0.4181332982865667}
      inter_leg: {phi_t_st: 0.1302427219854518, phi_il: 0.1551662673982952, phi_k_st: 0.03947095651627484, phi_k_sw: -0.14353068731416238, phi_a_st: 0.2488790356477025, dphi_il: -0.3564107049358372, bias: 0.6025295280941353}
      stance_knee: {phi_k_st: -0.13724986670612405, dphi_k_st: 0.23542701000838603, bias: 0.13415379490171048}
      swing_knee: {phi_k_sw: 0.232393084198087, dphi_k_sw: 0.11355334505458112, bias: -0.26253048253686045}
      stance_ankle: {phi_b: -0.06175525950800756, phi_k_st: -0.015469042954456506, phi_a_st: 0.13622379020653097, phi_a_sw: 0.028668428938993875, dphi_t_st: 0.021433368608583626, dphi_il: -0.054405206829815575, dphi_k_st: -0.07430212898322967, dphi_a_st: 0.01839817410943225, dphi_a_sw: 0.022106494845702897, bias: -0.5115604326557102}
      swing_ankle: {phi_a_sw: -0.06538043559230165, dphi_a_sw: -0.15602065233881732, bias: 0.0701226617198715}
      hip_adduction: {phi_a_st: 0.3263188880911112, dphi_a_st: -0.07559725196231083, phi_roll: 0.0685985037643978, phi_yaw: -0.09776799854489657, phi_add: 0.22264280826622226, dphi_roll: 0.2211404465438451, dphi_yaw: 0.060932040351136946, dphi_add: -0.016103696670900725, bias: 0.21831616508967594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9539263694485195, inter_leg: 0.9580570137737116, stance_knee: 0.9169598093284956, swing_knee: 0.8801152115881835, stance_ankle: 1.036473329168128, swing_ankle: 0.9929920822192366, hip_adduction: 0.9734897492033154}
    pd_gains:
      upper_body: {kp: 36.945070800046935, kd: 1.1116302351874574}
      inter_leg: {kp: 28.136285471558008, kd: 0.25556493696793897}
      stance_knee: {kp: 39.683920509103665, kd: 1.2556082766066268}
      swing_knee: {kp: 2.7954519883481765, kd: 0.04933628344161701}
      stance_ankle: {kp: 34.36196842138406, kd: 0.39633776937531395}
      swing_ankle: {kp: 6.813325471838686, kd: 0.29378716829007645}
      hip_adduction: {kp: 15.311828402945206, kd: 1.0820269720274238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14349739546328544, phi_a_st: -0.4606154277269597, dphi_b: -0.06560329933855823, dphi_k_st: 0.12987998982730128, dphi_k_sw: -0.015714919325216792, dphi_a_st: 0.09811816817646736, bias: -0.41719634973568176}
      inter_leg: {phi_t_st: 0.1349959693590238, phi_il: 0.13169570362477234, phi_k_st: 0.036489637064018504, phi_k_sw: -0.1637904619650958, phi_a_st: 0.22508342729395203, dphi_il: -0.3659877258268126, bias: 0.5940248058082447}
      stance_knee: {phi_k_st: -0.12433223109771575, dphi_k_st: 0.19014406782242316, bias: 0.0995460813688904}
      swing_knee: {phi_k_sw: 0.2273205947126821, dphi_k_sw: 0.10596825865147945, bias: -0.2470230814592105}
      stance_ankle: {phi_b: -0.04632600182481664, phi_k_st: -0.007578289974282942, phi_a_st: 0.15042515660629546, phi_a_sw: 0.03204084258938805, dphi_t_st: 0.027616374384905093, dphi_il: -0.05232808612372555, dphi_k_st: -0.037791585392220314, dphi_a_st: 0.0008601039557191567, dphi_a_sw: 0.0018085060165090473, bias: -0.5341563622751229}
      swing_ankle: {phi_a_sw: 0.006573767109670635, dphi_a_sw: -0.14930779199719502, bias: 0.05458952021332567}
      hip_adduction: {phi_a_st: 0.33877841162874367, dphi_a_st: -0.08079025564384602, phi_roll: 0.08295840984594895, phi_yaw: -0.10144387967465737, phi_add: 0.1725109032891018, dphi_roll: 0.22572600769435747, dphi_yaw: 0.076179083953656, dphi_add: -0.05884432139518189, bias: 0.20821266686482304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921950667133678, inter_leg: 0.9368797712898957, stance_knee: 0.9145432211508415, swing_knee: 0.8715799600408034, stance_ankle: 1.064838590902031, swing_ankle: 1.009761870206327, hip_adduction: 0.962821697020922}
    pd_gains:
      upper_body: {kp: 36.94473095819471, kd: 1.1728910781315505}
      inter_leg: {kp: 28.135221103305327, kd: 0.2731906003942093}
      stance_knee: {kp: 39.68590450643564, kd: 1.2404207037706616}
      swing_knee: {kp: 2.805104153989003, kd: 0.05295143725048326}
      stance_ankle: {kp: 34.358384948678136, kd: 0.4193729475261524}
      swing_ankle: {kp: 6.818057618457894, kd: 0.27479034932739443}
      hip_adduction: {kp: 15.379231138674593, kd: 1.074235882102052}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1172287129863907, phi_a_st: -0.46270475988945187, dphi_b: -0.05649370420341071, dphi_k_st: 0.16055553066909156, dphi_k_sw: 0.0047682586936467165, dphi_a_st: 0.07361777023896084, bias: -0.42479759035434317}
      inter_leg: {phi_t_st: 0.12650701238990414, phi_il: 0.13723778648292478, phi_k_st: 0.05279804186653421, phi_k_sw: -0.16285475047600287, phi_a_st: 0.2326251564052497, dphi_il: -0.3915526233563744, bias: 0.6152355166539047}
      stance_knee: {phi_k_st: -0.13246164830358123, dphi_k_st: 0.21140833903109335, bias: 0.13553943775786292}
      swing_knee: {phi_k_sw: 0.22681944038039864, dphi_k_sw: 0.10767326869219504, bias: -0.23299066333344515}
      stance_ankle: {phi_b: -0.0702893539271262, phi_k_st: -0.009368568371190024, phi_a_st: 0.16623845319073163, phi_a_sw: 0.021721929332050312, dphi_t_st: 0.044448208477158684, dphi_il: -0.03335352894223246, dphi_k_st: -0.05677813504425958, dphi_a_st: 0.0024162335563527324, dphi_a_sw: 0.017436606704672158, bias: -0.5418592528086291}
      swing_ankle: {phi_a_sw: 0.005600693634242528, dphi_a_sw: -0.1308454787057206, bias: 0.0810364822434016}
      hip_adduction: {phi_a_st: 0.35776190299635097, dphi_a_st: -0.03225552429290177, phi_roll: 0.10399655510309318, phi_yaw: -0.060816228121573765, phi_add: 0.18161486024702317, dphi_roll: 0.2166358138820925, dphi_yaw: 0.07935770630481989, dphi_add: -0.021537908173679045, bias: 0.2195907690533817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283873323597972, inter_leg: 0.981942756371433, stance_knee: 0.9145153881724711, swing_knee: 0.872112129476712, stance_ankle: 1.0977465129744775, swing_ankle: 0.9952247511886799, hip_adduction: 0.9744160088306246}
    pd_gains:
      upper_body: {kp: 36.93724164517933, kd: 1.1560451636201479}
      inter_leg: {kp: 28.11600087986646, kd: 0.2690573794271878}
      stance_knee: {kp: 39.698818709829865, kd: 1.337934973997865}
      swing_knee: {kp: 2.7971015168416438, kd: 0.058549167261736736}
      stance_ankle: {kp: 34.356211037448865, kd: 0.42973600438790244}
      swing_ankle: {kp: 6.816366473793002, kd: 0.2903130788465006}
      hip_adduction: {kp: 15.363838819993699, kd: 1.0855943166154907}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1111947782165863, phi_a_st: -0.461046962003064, dphi_b: -0.04452037559135922, dphi_k_st: 0.1260918458691227, dphi_k_sw: -0.014984664502176117, dphi_a_st: 0.07723207937734536, bias: -0.4255316799786718}
      inter_leg: {phi_t_st: 0.10877767384576634, phi_il: 0.0881510616438169, phi_k_st: 0.02753146772865732, phi_k_sw: -0.16251842977261644, phi_a_st: 0.23484524467797988, dphi_il: -0.3632083206959914, bias: 0.5923658841095193}
      stance_knee: {phi_k_st: -0.12173154552476864, dphi_k_st: 0.23489968332941336, bias: 0.11707346628516017}
      swing_knee: {phi_k_sw: 0.22297058061562708, dphi_k_sw: 0.10679014443235085, bias: -0.2403990713656627}
      stance_ankle: {phi_b: -0.07133447199484594, phi_k_st: 0.0013159120844813525, phi_a_st: 0.17422057539293334, phi_a_sw: 0.046720255346255825, dphi_t_st: 0.03236703895366891, dphi_il: -0.05559184359443138, dphi_k_st: -0.06419906067126994, dphi_a_st: 0.004052243574668884, dphi_a_sw: -0.005929669959872513, bias: -0.5181201389796977}
      swing_ankle: {phi_a_sw: -0.03699911697856564, dphi_a_sw: -0.1567098784597256, bias: 0.03604245511970977}
      hip_adduction: {phi_a_st: 0.32617306469668383, dphi_a_st: -0.06858170130825567, phi_roll: 0.06486087034589431, phi_yaw: -0.11268562780085598, phi_add: 0.17968144823030024, dphi_roll: 0.2277636673695748, dphi_yaw: 0.05715287849344057, dphi_add: -0.0434773201063328, bias: 0.2137951847053711}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238344590273874, inter_leg: 0.9558092748053648, stance_knee: 0.906999490791508, swing_knee: 0.8938976501599079, stance_ankle: 1.045758001911523, swing_ankle: 0.9972690161756855, hip_adduction: 0.9687683847709763}
    pd_gains:
      upper_body: {kp: 36.94363031736914, kd: 1.1044250680049679}
      inter_leg: {kp: 28.144055480858302, kd: 0.2607638445201725}
      stance_knee: {kp: 39.67661259413224, kd: 1.2866847009283404}
      swing_knee: {kp: 2.8065455507699877, kd: 0.0771156191478868}
      stance_ankle: {kp: 34.368504659564636, kd: 0.4240216099645743}
      swing_ankle: {kp: 6.815989673436184, kd: 0.31797178822442795}
      hip_adduction: {kp: 15.314339229901538, kd: 1.084090220417033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1466963216388305, phi_a_st: -0.46193387304360733, dphi_b: -0.058801359567055476, dphi_k_st: 0.1286965325544504, dphi_k_sw: -0.01248257109080384, dphi_a_st: 0.09264643030356708, bias: -0.4238627129977613}
      inter_leg: {phi_t_st: 0.13410419202818757, phi_il: 0.10929357467992908, phi_k_st: 0.030544792367547348, phi_k_sw: -0.16823156112075735, phi_a_st: 0.22348873270480685, dphi_il: -0.37560381144574756, bias: 0.592662162624504}
      stance_knee: {phi_k_st: -0.10222819310948658, dphi_k_st: 0.19335411841642783, bias: 0.13152221612415055}
      swing_knee: {phi_k_sw: 0.24278061846644836, dphi_k_sw: 0.10959583493346008, bias: -0.28886064403985356}
      stance_ankle: {phi_b: -0.06119003788165399, phi_k_st: -0.003780771982786088, phi_a_st: 0.15367448269442793, phi_a_sw: 0.03553919513478095, dphi_t_st: -0.0297317315577271, dphi_il: -0.06309344397812139, dphi_k_st: -0.04838112723099835, dphi_a_st: 0.026154686862469103, dphi_a_sw: -0.013574431529585446, bias: -0.5320149601046668}
      swing_ankle: {phi_a_sw: -0.03882755596751117, dphi_a_sw: -0.14383332104064037, bias: 0.052622603937453896}
      hip_adduction: {phi_a_st: 0.31436344740942135, dphi_a_st: -0.08278282098786086, phi_roll: 0.06257388810167372, phi_yaw: -0.11484426339474213, phi_add: 0.1753891048298734, dphi_roll: 0.1918805239791221, dphi_yaw: 0.05978915615446921, dphi_add: -0.03604446167146798, bias: 0.20616341508606617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93417341550659, inter_leg: 0.954447219338727, stance_knee: 0.8941820517439275, swing_knee: 0.8663908851309559, stance_ankle: 1.0432819365413695, swing_ankle: 1.0133136955578024, hip_adduction: 0.9695121749272211}
    pd_gains:
      upper_body: {kp: 36.96406442180934, kd: 1.1637823039702493}
      inter_leg: {kp: 28.1404484201527, kd: 0.2733087963991056}
      stance_knee: {kp: 39.680693184021806, kd: 1.2419640032265096}
      swing_knee: {kp: 2.811405112571238, kd: 0.05068409072112355}
      stance_ankle: {kp: 34.38937012175437, kd: 0.38739674999047446}
      swing_ankle: {kp: 6.787827095413155, kd: 0.2902661137900432}
      hip_adduction: {kp: 15.332249095348638, kd: 1.0816877070579272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1409847480439774, phi_a_st: -0.48464637706002306, dphi_b: -0.06342145130960151, dphi_k_st: 0.1558751915841938, dphi_k_sw: -0.014858041152900337, dphi_a_st: 0.11020651182640165, bias: -0.40719362370233514}
      inter_leg: {phi_t_st: 0.12455406787157557, phi_il: 0.13895551595167843, phi_k_st: 0.028000232882096007, phi_k_sw: -0.15427914041117907, phi_a_st: 0.1501717482146476, dphi_il: -0.36701360307227926, bias: 0.5828600475477917}
      stance_knee: {phi_k_st: -0.12983791179317103, dphi_k_st: 0.208263648240765, bias: 0.09702873733235728}
      swing_knee: {phi_k_sw: 0.20821435402140276, dphi_k_sw: 0.1121241316093456, bias: -0.24065081928065224}
      stance_ankle: {phi_b: -0.06734678830264168, phi_k_st: 0.004527064831792951, phi_a_st: 0.1710038328496814, phi_a_sw: 0.015900537167687745, dphi_t_st: 0.02410526868258367, dphi_il: -0.057752726032205166, dphi_k_st: -0.04440415646307252, dphi_a_st: 0.013128858472251582, dphi_a_sw: 0.006616072182448725, bias: -0.5158340070170271}
      swing_ankle: {phi_a_sw: -0.07202207771093481, dphi_a_sw: -0.1239105811437842, bias: 0.04326217139513636}
      hip_adduction: {phi_a_st: 0.3073972752051484, dphi_a_st: -0.07627506406599865, phi_roll: 0.0536106904042759, phi_yaw: -0.10766552581548833, phi_add: 0.16941921231329515, dphi_roll: 0.18481122410702547, dphi_yaw: 0.07363459895990922, dphi_add: -0.04970641855980309, bias: 0.20711720365465575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927269325112622, inter_leg: 0.9615314005925395, stance_knee: 0.898574998844457, swing_knee: 0.8802551920599694, stance_ankle: 1.0419514701169663, swing_ankle: 0.9917608881279789, hip_adduction: 0.9204894793591828}
    pd_gains:
      upper_body: {kp: 36.97184136579565, kd: 1.0982962203535906}
      inter_leg: {kp: 28.135987591194205, kd: 0.24327722915077477}
      stance_knee: {kp: 39.70588919124089, kd: 1.2535711673851082}
      swing_knee: {kp: 2.817003127268402, kd: 0.05045613205933993}
      stance_ankle: {kp: 34.35963329221924, kd: 0.3993339477111829}
      swing_ankle: {kp: 6.809363012366698, kd: 0.28603959124923867}
      hip_adduction: {kp: 15.348337620841654, kd: 1.0873125814458253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14479594977710514, phi_a_st: -0.4608154302958233, dphi_b: -0.07573627054731265, dphi_k_st: 0.1406212923951061, dphi_k_sw: -0.004401597641112041, dphi_a_st: 0.09462384210158113, bias: -0.4168706069563005}
      inter_leg: {phi_t_st: 0.13088135327681055, phi_il: 0.12183954469462378, phi_k_st: 0.030933725038129387, phi_k_sw: -0.16549473770696974, phi_a_st: 0.23257528999352836, dphi_il: -0.37757410815673675, bias: 0.5954011324112964}
      stance_knee: {phi_k_st: -0.12377370500284894, dphi_k_st: 0.20962597154930854, bias: 0.0949921657363017}
      swing_knee: {phi_k_sw: 0.20596037416529603, dphi_k_sw: 0.04568539902918073, bias: -0.23392390200846944}
      stance_ankle: {phi_b: -0.05230328488831976, phi_k_st: 0.014814272302699816, phi_a_st: 0.14720495799184077, phi_a_sw: 0.02816569854963045, dphi_t_st: 0.027795075998175992, dphi_il: -0.0627164991708776, dphi_k_st: -0.032227360564390725, dphi_a_st: 0.00339025844521784, dphi_a_sw: -0.00594056007533963, bias: -0.5174702728536433}
      swing_ankle: {phi_a_sw: -0.04164882662766127, dphi_a_sw: -0.15115613653188498, bias: 0.048535264249427286}
      hip_adduction: {phi_a_st: 0.2962086347120811, dphi_a_st: -0.08055566155905082, phi_roll: 0.06317972183791495, phi_yaw: -0.10210128083065256, phi_add: 0.17219549480261098, dphi_roll: 0.18006197446312372, dphi_yaw: 0.08418233803566649, dphi_add: -0.039623687302096505, bias: 0.22588355413124653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567809819403721, inter_leg: 0.959254227305397, stance_knee: 0.9138897395052804, swing_knee: 0.8847998722037935, stance_ankle: 1.074861279454515, swing_ankle: 1.0235857219171682, hip_adduction: 0.9761051720153859}
    pd_gains:
      upper_body: {kp: 36.9561913511448, kd: 1.163027319752821}
      inter_leg: {kp: 28.146765248366563, kd: 0.22618886865891202}
      stance_knee: {kp: 39.66014516297131, kd: 1.3024733372773358}
      swing_knee: {kp: 2.8154702022249256, kd: 0.06517738556985363}
      stance_ankle: {kp: 34.40932335077138, kd: 0.3827560307985138}
      swing_ankle: {kp: 6.8181216711922765, kd: 0.29196319091003153}
      hip_adduction: {kp: 15.37801420707958, kd: 1.071458718124976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12006337363503658, phi_a_st: -0.42200820767543074, dphi_b: -0.04262891560248688, dphi_k_st: 0.13358270782746812, dphi_k_sw: -0.017693958372104975, dphi_a_st: 0.07783059420724044, bias: -0.4265009647783944}
      inter_leg: {phi_t_st: 0.12213768859923813, phi_il: 0.1532519748630875, phi_k_st: 0.035208782968155085, phi_k_sw: -0.14336547623097176, phi_a_st: 0.1623412597613745, dphi_il: -0.35888540377548106, bias: 0.5846454484978483}
      stance_knee: {phi_k_st: -0.12825010977765894, dphi_k_st: 0.25300571376736364, bias: 0.12507420053548915}
      swing_knee: {phi_k_sw: 0.22488549862575707, dphi_k_sw: 0.10686586412535914, bias: -0.2561936703519453}
      stance_ankle: {phi_b: -0.059338293232661064, phi_k_st: -0.01764975631836963, phi_a_st: 0.1342374606751312, phi_a_sw: 0.04176543519464129, dphi_t_st: 0.013205938051005997, dphi_il: -0.04986140132077646, dphi_k_st: -0.050867358812916735, dphi_a_st: 0.016373936701342573, dphi_a_sw: 0.004245450201820135, bias: -0.5260235502857828}
      swing_ankle: {phi_a_sw: 0.018435596493279326, dphi_a_sw: -0.15931079058805267, bias: 0.06298936647053754}
      hip_adduction: {phi_a_st: 0.30786382781164495, dphi_a_st: -0.046056829438675895, phi_roll: 0.09650688265369786, phi_yaw: -0.06142718330497003, phi_add: 0.2217237641363703, dphi_roll: 0.2178324301527184, dphi_yaw: 0.06985500923623598, dphi_add: -0.04629706860277011, bias: 0.22467629532047217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928010054221363, inter_leg: 0.951557026321672, stance_knee: 0.906559219222554, swing_knee: 0.8884544638939517, stance_ankle: 1.0391592646313266, swing_ankle: 1.0048986386537346, hip_adduction: 0.965358086084386}
    pd_gains:
      upper_body: {kp: 36.94499924820592, kd: 1.173841309458854}
      inter_leg: {kp: 28.122957472442163, kd: 0.27322692621710576}
      stance_knee: {kp: 39.6864347870848, kd: 1.2350055510652647}
      swing_knee: {kp: 2.794777692933494, kd: 0.06517738556985363}
      stance_ankle: {kp: 34.32872449147014, kd: 0.3827560307985138}
      swing_ankle: {kp: 6.798778682325806, kd: 0.28940864634094643}
      hip_adduction: {kp: 15.335546411311853, kd: 1.0685147180972214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14186410315263492, phi_a_st: -0.48186530941738104, dphi_b: -0.0635816428452504, dphi_k_st: 0.15981541571603142, dphi_k_sw: 0.003671963694574615, dphi_a_st: 0.07877198153776396, bias: -0.4265009647783944}
      inter_leg: {phi_t_st: 0.11456062743950761, phi_il: 0.14059546368219353, phi_k_st: 0.020121408792753422, phi_k_sw: -0.1561577880054389, phi_a_st: 0.1623412597613745, dphi_il: -0.3625154713733338, bias: 0.5846454484978483}
      stance_knee: {phi_k_st: -0.12825010977765894, dphi_k_st: 0.2241595441427676, bias: 0.09999437447113041}
      swing_knee: {phi_k_sw: 0.2106739768302939, dphi_k_sw: 0.12685073873774144, bias: -0.24442432436199996}
      stance_ankle: {phi_b: -0.06509498270912631, phi_k_st: -0.01764975631836963, phi_a_st: 0.15543135481350664, phi_a_sw: 0.0622567564014713, dphi_t_st: 0.012977969380342274, dphi_il: -0.056828438579170644, dphi_k_st: -0.050867358812916735, dphi_a_st: 0.016373936701342573, dphi_a_sw: 0.006430677001204522, bias: -0.5260235502857828}
      swing_ankle: {phi_a_sw: 0.009589231310596313, dphi_a_sw: -0.15931079058805267, bias: 0.06298936647053754}
      hip_adduction: {phi_a_st: 0.3174426170905156, dphi_a_st: -0.0810679267651369, phi_roll: 0.09384557029030467, phi_yaw: -0.09975310822398747, phi_add: 0.17061966049860147, dphi_roll: 0.18418305632256066, dphi_yaw: 0.06985500923623598, dphi_add: -0.033435477763622844, bias: 0.24080467082074594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364817294297987, inter_leg: 0.9539281582300303, stance_knee: 0.9138693982824714, swing_knee: 0.8827466860975521, stance_ankle: 1.0737309260556203, swing_ankle: 1.0052377030241635, hip_adduction: 0.9372526187107393}
    pd_gains:
      upper_body: {kp: 36.94878721818174, kd: 1.1082982417380622}
      inter_leg: {kp: 28.138616079039462, kd: 0.253969965021258}
      stance_knee: {kp: 39.68686388766624, kd: 1.3112857977005374}
      swing_knee: {kp: 2.794474979002085, kd: 0.0674782877681055}
      stance_ankle: {kp: 34.34179952833742, kd: 0.3850334727452878}
      swing_ankle: {kp: 6.8166111588559755, kd: 0.2865086891216605}
      hip_adduction: {kp: 15.384033855894486, kd: 1.0737288145249675}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1459818027738898, phi_a_st: -0.46817658063347456, dphi_b: -0.05080429822705252, dphi_k_st: 0.1519913964965943, dphi_k_sw: -0.00011155912033316808, dphi_a_st: 0.059236433335114615, bias: -0.4121439953418971}
      inter_leg: {phi_t_st: 0.11024495769652225, phi_il: 0.15006254576603817, phi_k_st: 0.03145381613199909, phi_k_sw: -0.12995122511278867, phi_a_st: 0.22337387534424696, dphi_il: -0.37095632382973837, bias: 0.5904361492787322}
      stance_knee: {phi_k_st: -0.12404797980838153, dphi_k_st: 0.2286330046510826, bias: 0.10266505357214949}
      swing_knee: {phi_k_sw: 0.22701031238216066, dphi_k_sw: 0.11435931549414685, bias: -0.24216278912726968}
      stance_ankle: {phi_b: -0.06947246351363569, phi_k_st: -0.028467735885517313, phi_a_st: 0.14392685827157814, phi_a_sw: 0.04817719775382896, dphi_t_st: 0.008347559804346141, dphi_il: -0.05588866280083649, dphi_k_st: -0.042949888446708634, dphi_a_st: 0.024225311546867006, dphi_a_sw: -0.0067671586503581654, bias: -0.5277942812617101}
      swing_ankle: {phi_a_sw: -0.05630696872805313, dphi_a_sw: -0.17199833367675485, bias: 0.0613796517098388}
      hip_adduction: {phi_a_st: 0.32346951599740015, dphi_a_st: -0.08988436973535431, phi_roll: 0.08801707087604572, phi_yaw: -0.07081051943853686, phi_add: 0.23226839530645044, dphi_roll: 0.18532143949968335, dphi_yaw: 0.08298064844886242, dphi_add: -0.03300865017303368, bias: 0.2177808576958526}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9689439202832103, inter_leg: 0.9425585322546248, stance_knee: 0.9418711043565751, swing_knee: 0.8846993472105572, stance_ankle: 1.0323459879370467, swing_ankle: 1.0088732264037383, hip_adduction: 0.9658574952387854}
    pd_gains:
      upper_body: {kp: 36.95343002277114, kd: 1.1081609493824485}
      inter_leg: {kp: 28.15147602725962, kd: 0.2641840201183392}
      stance_knee: {kp: 39.696831686790475, kd: 1.3069895002750114}
      swing_knee: {kp: 2.798372022138564, kd: 0.0715113469921266}
      stance_ankle: {kp: 34.38388363088609, kd: 0.40733100184005855}
      swing_ankle: {kp: 6.765749618062647, kd: 0.3118621372753604}
      hip_adduction: {kp: 15.331699455736747, kd: 1.0600299276642076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13543611812410503, phi_a_st: -0.47040765876339435, dphi_b: -0.032286895735150506, dphi_k_st: 0.16774964860301822, dphi_k_sw: -0.010472246395428856, dphi_a_st: 0.1004376737041698, bias: -0.41114853473376123}
      inter_leg: {phi_t_st: 0.1294964372948827, phi_il: 0.1538249427947339, phi_k_st: 0.06014744731633652, phi_k_sw: -0.13302324209299743, phi_a_st: 0.24015048019570978, dphi_il: -0.36828165665336415, bias: 0.5860104106955099}
      stance_knee: {phi_k_st: -0.11436080445569552, dphi_k_st: 0.27763877023664546, bias: 0.12096222637884255}
      swing_knee: {phi_k_sw: 0.23506953886171825, dphi_k_sw: 0.1194496664011775, bias: -0.28068825209648174}
      stance_ankle: {phi_b: -0.06966509528478676, phi_k_st: -0.022397907265147968, phi_a_st: 0.17240353486371793, phi_a_sw: 0.03745043826263031, dphi_t_st: 0.020118552664665876, dphi_il: -0.045140925303454066, dphi_k_st: -0.0623462958248093, dphi_a_st: 0.009715800285567861, dphi_a_sw: 0.0009274009765603159, bias: -0.5378794572614716}
      swing_ankle: {phi_a_sw: -0.055509786699582606, dphi_a_sw: -0.15289273591915611, bias: 0.06381300379906191}
      hip_adduction: {phi_a_st: 0.33351945021426327, dphi_a_st: -0.08702212361610026, phi_roll: 0.0589662324907825, phi_yaw: -0.0789080314284105, phi_add: 0.18828061104972849, dphi_roll: 0.17129091081876258, dphi_yaw: 0.06606540844186619, dphi_add: -0.03158000173249863, bias: 0.2127553027725858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9220297698429666, inter_leg: 0.9691716484861516, stance_knee: 0.9008892964275238, swing_knee: 0.86768489259737, stance_ankle: 1.067067482099513, swing_ankle: 0.9993758048656928, hip_adduction: 0.9673802676885614}
    pd_gains:
      upper_body: {kp: 36.93059370617673, kd: 1.1044777239915282}
      inter_leg: {kp: 28.142737396418575, kd: 0.26421221988316573}
      stance_knee: {kp: 39.682717157569314, kd: 1.3021004224373085}
      swing_knee: {kp: 2.8062538210378096, kd: 0.0566016612204003}
      stance_ankle: {kp: 34.33180838209052, kd: 0.38928739714518024}
      swing_ankle: {kp: 6.795488180154884, kd: 0.30062912224698934}
      hip_adduction: {kp: 15.307047952423142, kd: 1.0608837979619883}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1564185111728926, phi_a_st: -0.42969114159843896, dphi_b: -0.051316121992857316, dphi_k_st: 0.1338331048551838, dphi_k_sw: -0.0011798377560705703, dphi_a_st: 0.10430319060089571, bias: -0.41237162201203714}
      inter_leg: {phi_t_st: 0.1077169027052502, phi_il: 0.08631845527159906, phi_k_st: 0.031174454308626122, phi_k_sw: -0.16238273556278252, phi_a_st: 0.17544121932012258, dphi_il: -0.36421723761768826, bias: 0.5883240088145472}
      stance_knee: {phi_k_st: -0.11673560458857085, dphi_k_st: 0.23302866380928397, bias: 0.09932735239612017}
      swing_knee: {phi_k_sw: 0.22152581253410958, dphi_k_sw: 0.1116821106529494, bias: -0.23837418538987787}
      stance_ankle: {phi_b: -0.06445188909858895, phi_k_st: -0.010807247484581152, phi_a_st: 0.19010200459654938, phi_a_sw: 0.05579475558959393, dphi_t_st: 0.04943713139622005, dphi_il: -0.04188147631306358, dphi_k_st: -0.049059106366106345, dphi_a_st: 0.013527820701749356, dphi_a_sw: 0.01269673924629741, bias: -0.5156161195372729}
      swing_ankle: {phi_a_sw: -0.02963089115024493, dphi_a_sw: -0.12339329465577167, bias: 0.0505452147594406}
      hip_adduction: {phi_a_st: 0.3369017420120269, dphi_a_st: -0.06855056508279302, phi_roll: 0.07045927437447586, phi_yaw: -0.10381169163251804, phi_add: 0.1918638922398896, dphi_roll: 0.18191171905310674, dphi_yaw: 0.07801235170407878, dphi_add: -0.03795716751338558, bias: 0.24281711047214966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9362247639647835, inter_leg: 0.9680077435756411, stance_knee: 0.9104226779113622, swing_knee: 0.8781486077565688, stance_ankle: 1.0901755968939026, swing_ankle: 1.0022383015731562, hip_adduction: 0.9493840838339211}
    pd_gains:
      upper_body: {kp: 36.93781015654608, kd: 1.1684279537943638}
      inter_leg: {kp: 28.14305227077414, kd: 0.27048940130227145}
      stance_knee: {kp: 39.66140462523891, kd: 1.241511388107611}
      swing_knee: {kp: 2.7968053635708667, kd: 0.06469841606459392}
      stance_ankle: {kp: 34.41119211613871, kd: 0.38246502818634065}
      swing_ankle: {kp: 6.805145019001721, kd: 0.274692127958311}
      hip_adduction: {kp: 15.36607077543551, kd: 1.0736593533676675}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14852669948527591, phi_a_st: -0.45495987374520785, dphi_b: -0.04028684299641329, dphi_k_st: 0.1305406277323023, dphi_k_sw: -0.002667950735367431, dphi_a_st: 0.07250088314878232, bias: -0.41113656860970343}
      inter_leg: {phi_t_st: 0.12828353183915872, phi_il: 0.15763634553991862, phi_k_st: 0.038098361191588305, phi_k_sw: -0.1595228952705361, phi_a_st: 0.17342124902108866, dphi_il: -0.37609218118131743, bias: 0.5900426111179561}
      stance_knee: {phi_k_st: -0.12949235959919236, dphi_k_st: 0.22929101772523028, bias: 0.1277707188590711}
      swing_knee: {phi_k_sw: 0.2119370181992289, dphi_k_sw: 0.10696520814023126, bias: -0.2808835036929912}
      stance_ankle: {phi_b: -0.06227203719169214, phi_k_st: -0.015403435298891495, phi_a_st: 0.1367887367021844, phi_a_sw: 0.04003124700207724, dphi_t_st: 0.016258886795288637, dphi_il: -0.06377270148066348, dphi_k_st: -0.05485784380564441, dphi_a_st: 0.013819356267059194, dphi_a_sw: 0.010896449039370698, bias: -0.5121821616955539}
      swing_ankle: {phi_a_sw: -0.06685283063198139, dphi_a_sw: -0.17386747134413172, bias: 0.06793679447238529}
      hip_adduction: {phi_a_st: 0.32052290097924774, dphi_a_st: -0.06905945650126463, phi_roll: 0.07963306027769118, phi_yaw: -0.09760999647327799, phi_add: 0.22217168133230297, dphi_roll: 0.22730965428744904, dphi_yaw: 0.07389735357013155, dphi_add: -0.01632980533862297, bias: 0.21876758402975888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917952860591436, inter_leg: 0.9571787815188032, stance_knee: 0.8972347804610415, swing_knee: 0.8812835973875892, stance_ankle: 1.0454187950449225, swing_ankle: 0.9988644869613427, hip_adduction: 0.923345378227514}
    pd_gains:
      upper_body: {kp: 36.94252322462244, kd: 1.1138627130812666}
      inter_leg: {kp: 28.156520588358152, kd: 0.2769614118884058}
      stance_knee: {kp: 39.69940771752467, kd: 1.2507867647798623}
      swing_knee: {kp: 2.816613413538563, kd: 0.04328450509617983}
      stance_ankle: {kp: 34.377215257661, kd: 0.3762682893059224}
      swing_ankle: {kp: 6.795004985518865, kd: 0.2929065345285805}
      hip_adduction: {kp: 15.353508441223942, kd: 1.0806380955942292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13189835232049077, phi_a_st: -0.4709715006826764, dphi_b: -0.03505757818630928, dphi_k_st: 0.12556392571945335, dphi_k_sw: -0.014354486524838301, dphi_a_st: 0.10428044239043868, bias: -0.42195200564210683}
      inter_leg: {phi_t_st: 0.09663266637794234, phi_il: 0.13438579555668032, phi_k_st: 0.030968177314475778, phi_k_sw: -0.14884006747234654, phi_a_st: 0.24939139439468264, dphi_il: -0.3812079491177082, bias: 0.5909636532509761}
      stance_knee: {phi_k_st: -0.12196544971407824, dphi_k_st: 0.2222657992444867, bias: 0.12616086581034028}
      swing_knee: {phi_k_sw: 0.22512096933061135, dphi_k_sw: 0.11173850301137274, bias: -0.23507493472476787}
      stance_ankle: {phi_b: -0.06054123845242809, phi_k_st: -0.02328170096732083, phi_a_st: 0.1358640135701095, phi_a_sw: 0.04286298393280625, dphi_t_st: 0.019155136918865022, dphi_il: -0.06342596373477491, dphi_k_st: -0.043977077824666214, dphi_a_st: 0.010299384530442013, dphi_a_sw: 0.02818983800190789, bias: -0.4969174427798691}
      swing_ankle: {phi_a_sw: 0.0004313598409705277, dphi_a_sw: -0.16648161149137367, bias: 0.06010559579034559}
      hip_adduction: {phi_a_st: 0.31005525019748587, dphi_a_st: -0.08766418169871029, phi_roll: 0.07916843236314516, phi_yaw: -0.05346166850779083, phi_add: 0.22237184643563607, dphi_roll: 0.1869327461571691, dphi_yaw: 0.07393110202898066, dphi_add: -0.05685754817857135, bias: 0.21475040304922813}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9185955295079014, inter_leg: 0.9627430097193792, stance_knee: 0.9122293685703637, swing_knee: 0.8892346158986116, stance_ankle: 1.0328370916286822, swing_ankle: 1.0046300713590988, hip_adduction: 0.9540692263690436}
    pd_gains:
      upper_body: {kp: 36.9486219460436, kd: 1.107562993108754}
      inter_leg: {kp: 28.14622682271504, kd: 0.2522688635293787}
      stance_knee: {kp: 39.66502114345755, kd: 1.2542713656237088}
      swing_knee: {kp: 2.8112172404545053, kd: 0.05169976276881535}
      stance_ankle: {kp: 34.3569544692198, kd: 0.4288038157068019}
      swing_ankle: {kp: 6.76263407413062, kd: 0.30277617984837507}
      hip_adduction: {kp: 15.305427079919303, kd: 1.0825207973680246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13351811200078523, phi_a_st: -0.4619640162225257, dphi_b: -0.06860532438705567, dphi_k_st: 0.1453066078567574, dphi_k_sw: -0.0078046296944507074, dphi_a_st: 0.10366470193355654, bias: -0.4160841320354864}
      inter_leg: {phi_t_st: 0.13335784917633253, phi_il: 0.10930014374941835, phi_k_st: 0.029837714420147408, phi_k_sw: -0.14325387788839303, phi_a_st: 0.22877252230310907, dphi_il: -0.36889837626414734, bias: 0.587351685980555}
      stance_knee: {phi_k_st: -0.10910307208614488, dphi_k_st: 0.21655059111395286, bias: 0.09665604799730505}
      swing_knee: {phi_k_sw: 0.22569551650003639, dphi_k_sw: 0.1188668550689387, bias: -0.280430018056786}
      stance_ankle: {phi_b: -0.047383460007767594, phi_k_st: 0.014016844633497103, phi_a_st: 0.15000803465238194, phi_a_sw: 0.027872922419582915, dphi_t_st: -0.028368403341595086, dphi_il: -0.07054295490612164, dphi_k_st: -0.048406328665243595, dphi_a_st: 0.02319584711994926, dphi_a_sw: 0.007625331081910037, bias: -0.537044338393713}
      swing_ankle: {phi_a_sw: 0.005156600186236215, dphi_a_sw: -0.14661803940037454, bias: 0.06692473898694498}
      hip_adduction: {phi_a_st: 0.32028025137399624, dphi_a_st: -0.08472950543940873, phi_roll: 0.05565621591435796, phi_yaw: -0.10982640459251888, phi_add: 0.17451609183153022, dphi_roll: 0.18730415018797936, dphi_yaw: 0.060420395099637564, dphi_add: -0.028984811199893216, bias: 0.20239418734302325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307605619700676, inter_leg: 0.9393227078406401, stance_knee: 0.9002176285031016, swing_knee: 0.916447718294309, stance_ankle: 1.0252364692444789, swing_ankle: 1.0065181932695224, hip_adduction: 0.9598186705651658}
    pd_gains:
      upper_body: {kp: 36.94770337214108, kd: 1.170959190236585}
      inter_leg: {kp: 28.13700882894206, kd: 0.28375922138221416}
      stance_knee: {kp: 39.65163042322113, kd: 1.2479138856527383}
      swing_knee: {kp: 2.7759847716204438, kd: 0.06191794161358871}
      stance_ankle: {kp: 34.37047007333773, kd: 0.41936660453360824}
      swing_ankle: {kp: 6.810987524481493, kd: 0.2770189232677739}
      hip_adduction: {kp: 15.38547405560388, kd: 1.084867763095723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11885444449671989, phi_a_st: -0.4619522337308393, dphi_b: -0.0453703874853007, dphi_k_st: 0.15079655924769225, dphi_k_sw: -0.014020629962427155, dphi_a_st: 0.04852677218017673, bias: -0.43617479701660344}
      inter_leg: {phi_t_st: 0.12161630312368074, phi_il: 0.11064538076996379, phi_k_st: 0.03501347139050953, phi_k_sw: -0.14850267596294825, phi_a_st: 0.24048185073110173, dphi_il: -0.3694538163261768, bias: 0.5881183668138568}
      stance_knee: {phi_k_st: -0.13097155307953634, dphi_k_st: 0.24152276891699392, bias: 0.13198858992217988}
      swing_knee: {phi_k_sw: 0.21817289632345102, dphi_k_sw: 0.12914104273867186, bias: -0.22605187623620734}
      stance_ankle: {phi_b: -0.058257634005535235, phi_k_st: -0.012182803093209476, phi_a_st: 0.12860528038168278, phi_a_sw: 0.013253086549663649, dphi_t_st: 0.027736355672746824, dphi_il: -0.037564153561607964, dphi_k_st: -0.05897031579704622, dphi_a_st: 0.006706809816186203, dphi_a_sw: 0.011914041113288532, bias: -0.5048223849359643}
      swing_ankle: {phi_a_sw: -0.007779999411559474, dphi_a_sw: -0.15665360237025056, bias: 0.04379429898065526}
      hip_adduction: {phi_a_st: 0.35314114702651195, dphi_a_st: -0.08247366067550656, phi_roll: 0.08551603716272085, phi_yaw: -0.1106043768770266, phi_add: 0.18461820037007132, dphi_roll: 0.19066357072404827, dphi_yaw: 0.08195360608177105, dphi_add: -0.06296395286824, bias: 0.19660411845859996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204439351097231, inter_leg: 0.9592491267071249, stance_knee: 0.8999458913754099, swing_knee: 0.9032165962025335, stance_ankle: 1.0234252196694062, swing_ankle: 0.9888733878617987, hip_adduction: 0.9281360158038119}
    pd_gains:
      upper_body: {kp: 36.93843457603699, kd: 1.1602900139483885}
      inter_leg: {kp: 28.163559915685706, kd: 0.2629119349486356}
      stance_knee: {kp: 39.71295827066891, kd: 1.3058426979894513}
      swing_knee: {kp: 2.810145534037803, kd: 0.07419046910241953}
      stance_ankle: {kp: 34.377491746589335, kd: 0.38129691392756104}
      swing_ankle: {kp: 6.80169639708647, kd: 0.28757879307145956}
      hip_adduction: {kp: 15.357369576098362, kd: 1.0815878853159848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13360131685404095, phi_a_st: -0.45996201262854786, dphi_b: -0.0341900457336304, dphi_k_st: 0.16120089735109275, dphi_k_sw: -0.012513033959819318, dphi_a_st: 0.049383436292554865, bias: -0.4109745924120975}
      inter_leg: {phi_t_st: 0.14319625948155587, phi_il: 0.13234569274990268, phi_k_st: 0.03362154759491607, phi_k_sw: -0.15325990936989545, phi_a_st: 0.17495111541211442, dphi_il: -0.3866942915494849, bias: 0.5762751703457794}
      stance_knee: {phi_k_st: -0.1259748673696629, dphi_k_st: 0.2191577273807172, bias: 0.1288922204189039}
      swing_knee: {phi_k_sw: 0.16805914647526565, dphi_k_sw: 0.11420311177783965, bias: -0.24401465259543925}
      stance_ankle: {phi_b: -0.06199513972000557, phi_k_st: -0.03429521716770204, phi_a_st: 0.13849929924788387, phi_a_sw: 0.03957952901710156, dphi_t_st: 0.005937016210337106, dphi_il: -0.0648852456507422, dphi_k_st: -0.021105535860399413, dphi_a_st: 0.031212378547350865, dphi_a_sw: 0.018336714671397965, bias: -0.5054563543987431}
      swing_ankle: {phi_a_sw: 0.00980966346562299, dphi_a_sw: -0.15750358320370741, bias: 0.06335285366172096}
      hip_adduction: {phi_a_st: 0.31244603063574633, dphi_a_st: -0.0882504724432066, phi_roll: 0.07826716682508182, phi_yaw: -0.11737325695942383, phi_add: 0.22339803208393377, dphi_roll: 0.1882198139259306, dphi_yaw: 0.07136675986475095, dphi_add: -0.06574974393765655, bias: 0.2130413054520951}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224134122979252, inter_leg: 0.9719625833069336, stance_knee: 0.8944591143286114, swing_knee: 0.9177122849113781, stance_ankle: 1.081893288361461, swing_ankle: 1.0132067741479358, hip_adduction: 0.9823356786066006}
    pd_gains:
      upper_body: {kp: 36.932054415967265, kd: 1.170187719520157}
      inter_leg: {kp: 28.138636269804202, kd: 0.28293467350129103}
      stance_knee: {kp: 39.663605695270064, kd: 1.2850771111918722}
      swing_knee: {kp: 2.8083809353464173, kd: 0.07426715854376871}
      stance_ankle: {kp: 34.36764156035365, kd: 0.42371252155543465}
      swing_ankle: {kp: 6.80823735570418, kd: 0.26902335745797595}
      hip_adduction: {kp: 15.370157765506288, kd: 1.06463020802747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13196249986380681, phi_a_st: -0.47344980239270246, dphi_b: -0.06226756927886697, dphi_k_st: 0.15469398410814159, dphi_k_sw: -0.004659878462360093, dphi_a_st: 0.0426220701200156, bias: -0.41324647402048265}
      inter_leg: {phi_t_st: 0.1212980252897437, phi_il: 0.08889744864336581, phi_k_st: 0.03642695397361431, phi_k_sw: -0.1419643655547275, phi_a_st: 0.15675026555370386, dphi_il: -0.3782465132524921, bias: 0.5914880196032413}
      stance_knee: {phi_k_st: -0.11948459963806725, dphi_k_st: 0.222446598626132, bias: 0.14222413237010526}
      swing_knee: {phi_k_sw: 0.21981198745985128, dphi_k_sw: 0.11911442374642466, bias: -0.2379235757626653}
      stance_ankle: {phi_b: -0.07254725705838344, phi_k_st: -0.011560597141765248, phi_a_st: 0.16787850922010936, phi_a_sw: 0.05497699303668355, dphi_t_st: 0.036283921021258124, dphi_il: -0.05869438881576737, dphi_k_st: -0.056815396484051275, dphi_a_st: 0.01686185137515089, dphi_a_sw: -0.005760482363065145, bias: -0.4994710470376207}
      swing_ankle: {phi_a_sw: -0.02921924243843952, dphi_a_sw: -0.1300646135092011, bias: 0.04767881480467368}
      hip_adduction: {phi_a_st: 0.31484910540565697, dphi_a_st: -0.06701305758003023, phi_roll: 0.0862786179464725, phi_yaw: -0.12476953713775155, phi_add: 0.17401411508890938, dphi_roll: 0.21722972782089398, dphi_yaw: 0.05055387862931157, dphi_add: -0.02798469381954445, bias: 0.2021573740577398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.966964441525933, inter_leg: 0.9500198414178281, stance_knee: 0.8981992741029627, swing_knee: 0.9134495228535129, stance_ankle: 1.0332718452439265, swing_ankle: 0.9919394090474006, hip_adduction: 0.9667195666289139}
    pd_gains:
      upper_body: {kp: 36.93532318608949, kd: 1.1609430285972242}
      inter_leg: {kp: 28.176968240765657, kd: 0.26538909243237113}
      stance_knee: {kp: 39.635266838380716, kd: 1.2911896060094954}
      swing_knee: {kp: 2.791571397643635, kd: 0.08239531802645148}
      stance_ankle: {kp: 34.36839072420594, kd: 0.40889756140712763}
      swing_ankle: {kp: 6.807597720547645, kd: 0.28053244700872176}
      hip_adduction: {kp: 15.372805327362991, kd: 1.0934846875797324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12084162064760437, phi_a_st: -0.45709554743378916, dphi_b: -0.04407933352785471, dphi_k_st: 0.17323176626530604, dphi_k_sw: -0.010224639340200252, dphi_a_st: 0.044506962030539575, bias: -0.4109390304701911}
      inter_leg: {phi_t_st: 0.14655179018547657, phi_il: 0.10155175322192767, phi_k_st: 0.0320326334068568, phi_k_sw: -0.1546068547201281, phi_a_st: 0.2218867923941863, dphi_il: -0.3554316836145208, bias: 0.589024897633822}
      stance_knee: {phi_k_st: -0.11876013485745937, dphi_k_st: 0.2257083029599277, bias: 0.12837217851563457}
      swing_knee: {phi_k_sw: 0.17006457783019494, dphi_k_sw: 0.10477508622882933, bias: -0.22815959246419573}
      stance_ankle: {phi_b: -0.05357647943666549, phi_k_st: -0.007540777938136655, phi_a_st: 0.15123636412823133, phi_a_sw: 0.03196414877637947, dphi_t_st: 0.03336228623726103, dphi_il: -0.0664860050720866, dphi_k_st: -0.014751493873651126, dphi_a_st: 0.0024725479050122295, dphi_a_sw: 0.011150506166674354, bias: -0.4968602574894982}
      swing_ankle: {phi_a_sw: -0.019915405539113376, dphi_a_sw: -0.14233206311076493, bias: 0.04636251932944883}
      hip_adduction: {phi_a_st: 0.2987300532925251, dphi_a_st: -0.0822073204132875, phi_roll: 0.06854368145665796, phi_yaw: -0.10591881667981093, phi_add: 0.21233665938110874, dphi_roll: 0.18125280518396625, dphi_yaw: 0.051412913057214106, dphi_add: -0.00990542326403967, bias: 0.215888080288581}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192188214057364, inter_leg: 0.9584968653735371, stance_knee: 0.8991575138909436, swing_knee: 0.882140870881643, stance_ankle: 1.056708426244251, swing_ankle: 1.003756590059718, hip_adduction: 0.9600932810935611}
    pd_gains:
      upper_body: {kp: 36.9712578011248, kd: 1.1021367327024085}
      inter_leg: {kp: 28.15067993195581, kd: 0.2240274806480654}
      stance_knee: {kp: 39.69968985876225, kd: 1.2485484701971699}
      swing_knee: {kp: 2.807785064429778, kd: 0.07639463472188002}
      stance_ankle: {kp: 34.34465928899285, kd: 0.4213949590822764}
      swing_ankle: {kp: 6.8288081120236805, kd: 0.2726631319594097}
      hip_adduction: {kp: 15.350259513595661, kd: 1.0759399848819653}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14304253669992373, phi_a_st: -0.4677238311475343, dphi_b: -0.03786445398797207, dphi_k_st: 0.1427709704116959, dphi_k_sw: -0.006459898177348877, dphi_a_st: 0.07795553834000897, bias: -0.4129275126825558}
      inter_leg: {phi_t_st: 0.12501181427070165, phi_il: 0.0881045636667454, phi_k_st: 0.0556527983039559, phi_k_sw: -0.16313058755799748, phi_a_st: 0.23564005887635334, dphi_il: -0.3674411131905781, bias: 0.597977718243925}
      stance_knee: {phi_k_st: -0.1170515386036621, dphi_k_st: 0.20573784079101987, bias: 0.10627200476890607}
      swing_knee: {phi_k_sw: 0.2171513452516921, dphi_k_sw: 0.03988387163876277, bias: -0.22704189328352967}
      stance_ankle: {phi_b: -0.053220656242094065, phi_k_st: -0.011628620637704605, phi_a_st: 0.11986110464042582, phi_a_sw: 0.05254331041517631, dphi_t_st: 0.028211795422060065, dphi_il: -0.05090516549791719, dphi_k_st: -0.037503934686359305, dphi_a_st: 0.014484628091712467, dphi_a_sw: 0.004584603553890617, bias: -0.520541984492158}
      swing_ankle: {phi_a_sw: -0.09037418356210758, dphi_a_sw: -0.15157540758771793, bias: 0.052243265853112314}
      hip_adduction: {phi_a_st: 0.30582083839775265, dphi_a_st: -0.08283065512887423, phi_roll: 0.04606137089884392, phi_yaw: -0.10278212113681544, phi_add: 0.1910417673694012, dphi_roll: 0.1937652957696288, dphi_yaw: 0.05004423835151916, dphi_add: -0.02585282633818389, bias: 0.22683374463655198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9159669977343267, inter_leg: 0.9539472114531455, stance_knee: 0.9014281413957373, swing_knee: 0.9024134630914201, stance_ankle: 1.0397946843872483, swing_ankle: 0.9913913694886988, hip_adduction: 0.9464503992487302}
    pd_gains:
      upper_body: {kp: 36.93933872911761, kd: 1.1233704471576844}
      inter_leg: {kp: 28.137726515118153, kd: 0.23475334391349542}
      stance_knee: {kp: 39.649911057427126, kd: 1.2765053415780019}
      swing_knee: {kp: 2.796855135985342, kd: 0.045377453944691094}
      stance_ankle: {kp: 34.357711619188166, kd: 0.40064265241984925}
      swing_ankle: {kp: 6.805509210527199, kd: 0.27284570125600716}
      hip_adduction: {kp: 15.37563197387756, kd: 1.1045392398399765}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1098285780160877, phi_a_st: -0.4549212964379369, dphi_b: -0.04894271490578088, dphi_k_st: 0.14719935788386357, dphi_k_sw: -0.00464751523742198, dphi_a_st: 0.0644290112735763, bias: -0.42797392496384795}
      inter_leg: {phi_t_st: 0.1235369925653851, phi_il: 0.11948279230551558, phi_k_st: 0.04281381072874037, phi_k_sw: -0.16626782779973234, phi_a_st: 0.24365887277571932, dphi_il: -0.3786445210500846, bias: 0.5886864595843326}
      stance_knee: {phi_k_st: -0.10876297654882411, dphi_k_st: 0.2503767292295728, bias: 0.12587762961170842}
      swing_knee: {phi_k_sw: 0.18208536298936773, dphi_k_sw: 0.12085516907593026, bias: -0.2943556356255458}
      stance_ankle: {phi_b: -0.06910928422163401, phi_k_st: 0.020188791728289208, phi_a_st: 0.1646615920382154, phi_a_sw: 0.02097333813179794, dphi_t_st: 0.02540425798585434, dphi_il: -0.06422252978617898, dphi_k_st: -0.04409188433530284, dphi_a_st: 0.0036789580956037345, dphi_a_sw: 0.012062965609280055, bias: -0.5373749810660514}
      swing_ankle: {phi_a_sw: -0.006761736020958578, dphi_a_sw: -0.138706503712151, bias: 0.041757734621521124}
      hip_adduction: {phi_a_st: 0.3143610055311555, dphi_a_st: -0.07146709782597935, phi_roll: 0.08211892501323446, phi_yaw: -0.05960575511535335, phi_add: 0.17726741766489232, dphi_roll: 0.1963073087823005, dphi_yaw: 0.07811096417911827, dphi_add: -0.0692171950841858, bias: 0.20002547433328244}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233900255227281, inter_leg: 0.9683898107115955, stance_knee: 0.9141067868759739, swing_knee: 0.8763897543502761, stance_ankle: 1.051001578722441, swing_ankle: 1.0060900360332339, hip_adduction: 0.9823457675823178}
    pd_gains:
      upper_body: {kp: 36.96261511394004, kd: 1.0969166939816581}
      inter_leg: {kp: 28.13313384405712, kd: 0.2580721133495889}
      stance_knee: {kp: 39.69358131147233, kd: 1.3113631056957482}
      swing_knee: {kp: 2.8056299211520543, kd: 0.05981757052312192}
      stance_ankle: {kp: 34.37117222066669, kd: 0.421801689284558}
      swing_ankle: {kp: 6.815252679965147, kd: 0.2801952147784719}
      hip_adduction: {kp: 15.384985240083651, kd: 1.0788924542106204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.116718006224636, phi_a_st: -0.4622534767091776, dphi_b: -0.049412169233211414, dphi_k_st: 0.1583760443887607, dphi_k_sw: 0.005242753356557838, dphi_a_st: 0.0741593506803943, bias: -0.4010629891575138}
      inter_leg: {phi_t_st: 0.11392453882685721, phi_il: 0.11131308120097695, phi_k_st: 0.039049187439884524, phi_k_sw: -0.1636799859175083, phi_a_st: 0.2338833358363481, dphi_il: -0.3590325516009165, bias: 0.5951776680009004}
      stance_knee: {phi_k_st: -0.10712574996022327, dphi_k_st: 0.2513676349595937, bias: 0.13424709044639835}
      swing_knee: {phi_k_sw: 0.22195493590578108, dphi_k_sw: 0.09873649095949434, bias: -0.2517342637535574}
      stance_ankle: {phi_b: -0.07057486517539319, phi_k_st: 0.010801712411329404, phi_a_st: 0.1330395401340325, phi_a_sw: 0.027537248581493857, dphi_t_st: 0.024840276076437098, dphi_il: -0.03924438311584212, dphi_k_st: -0.07877208404155425, dphi_a_st: -0.005795989775057086, dphi_a_sw: 0.014146318509927746, bias: -0.5447327777484708}
      swing_ankle: {phi_a_sw: 0.018067688571345306, dphi_a_sw: -0.15012619720298195, bias: 0.04117255185641848}
      hip_adduction: {phi_a_st: 0.3539714127767726, dphi_a_st: -0.03795407513348346, phi_roll: 0.0940990339648416, phi_yaw: -0.06883966949269771, phi_add: 0.21981497801217806, dphi_roll: 0.18085275107766743, dphi_yaw: 0.08307341647023846, dphi_add: -0.044306622677080305, bias: 0.21762107660566732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352216878057587, inter_leg: 0.9762062566885871, stance_knee: 0.9050239943625522, swing_knee: 0.881383925282252, stance_ankle: 1.034950492507692, swing_ankle: 0.9850109153794883, hip_adduction: 0.9324332952573571}
    pd_gains:
      upper_body: {kp: 36.93200024229337, kd: 1.1692878076920221}
      inter_leg: {kp: 28.127529674543457, kd: 0.23655831832280785}
      stance_knee: {kp: 39.662575464613525, kd: 1.3310292505468901}
      swing_knee: {kp: 2.797033791088789, kd: 0.08130936960999065}
      stance_ankle: {kp: 34.35464622357815, kd: 0.3691967569658841}
      swing_ankle: {kp: 6.807658028527187, kd: 0.264192980028054}
      hip_adduction: {kp: 15.373091193227141, kd: 1.080916297999286}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10808455386276557, phi_a_st: -0.45591461159537205, dphi_b: -0.03223146878951334, dphi_k_st: 0.164567009122505, dphi_k_sw: 0.008712981926499198, dphi_a_st: 0.061468571964092, bias: -0.41326852126091196}
      inter_leg: {phi_t_st: 0.11732789321912308, phi_il: 0.12309438964567536, phi_k_st: 0.01431474474183699, phi_k_sw: -0.1518763768883832, phi_a_st: 0.22611434186990068, dphi_il: -0.35346583342264815, bias: 0.5903192019357172}
      stance_knee: {phi_k_st: -0.10128789245602299, dphi_k_st: 0.2367350169060732, bias: 0.13149809782518804}
      swing_knee: {phi_k_sw: 0.18397352266351952, dphi_k_sw: 0.11289928035382985, bias: -0.22529214584350044}
      stance_ankle: {phi_b: -0.059443838014303474, phi_k_st: 0.01703615637343516, phi_a_st: 0.18828500738984577, phi_a_sw: 0.036235621097970204, dphi_t_st: 0.031491095738364304, dphi_il: -0.06030661320213156, dphi_k_st: -0.04494052188909279, dphi_a_st: 0.01271673912863431, dphi_a_sw: 0.017090462413677645, bias: -0.5264289111973453}
      swing_ankle: {phi_a_sw: 0.024509459620182382, dphi_a_sw: -0.1474039316008526, bias: 0.04036609909113409}
      hip_adduction: {phi_a_st: 0.3216918433820813, dphi_a_st: -0.07895867903402988, phi_roll: 0.08062709147739562, phi_yaw: -0.06424774447118048, phi_add: 0.22268045709732537, dphi_roll: 0.19555696286410612, dphi_yaw: 0.044469767413191266, dphi_add: -0.008835931140271886, bias: 0.24483857651223087}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567809819403721, inter_leg: 0.9574901577167132, stance_knee: 0.9138897395052804, swing_knee: 0.8765498211411713, stance_ankle: 1.0748026634235972, swing_ankle: 1.001853110883525, hip_adduction: 0.9761051720153859}
    pd_gains:
      upper_body: {kp: 36.9561913511448, kd: 1.163027319752821}
      inter_leg: {kp: 28.146765248366563, kd: 0.257254977730884}
      stance_knee: {kp: 39.674671384486686, kd: 1.3237145673272201}
      swing_knee: {kp: 2.7895995916405374, kd: 0.05878142619068297}
      stance_ankle: {kp: 34.33925428948781, kd: 0.3967428603525874}
      swing_ankle: {kp: 6.8065562610359835, kd: 0.281112146108798}
      hip_adduction: {kp: 15.369940466518086, kd: 1.07739922480622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13884586380798902, phi_a_st: -0.46139481791451886, dphi_b: -0.05543390409047514, dphi_k_st: 0.14811969498156802, dphi_k_sw: 0.00010964384186597925, dphi_a_st: 0.07783059420724044, bias: -0.40226344871733394}
      inter_leg: {phi_t_st: 0.12213768859923813, phi_il: 0.15131289011849192, phi_k_st: 0.031196250692555123, phi_k_sw: -0.15086477911074853, phi_a_st: 0.22543430574644682, dphi_il: -0.3732621578180885, bias: 0.5896662886954326}
      stance_knee: {phi_k_st: -0.11791755917690494, dphi_k_st: 0.25300571376736364, bias: 0.1257336231306126}
      swing_knee: {phi_k_sw: 0.22255710992063724, dphi_k_sw: 0.12003086080527936, bias: -0.23805265432788275}
      stance_ankle: {phi_b: -0.06267837451997867, phi_k_st: -0.02008168962154423, phi_a_st: 0.14112231179244977, phi_a_sw: 0.028577976766351893, dphi_t_st: 0.013205938051005997, dphi_il: -0.04287061864432955, dphi_k_st: -0.08150104532308136, dphi_a_st: 0.02371900321921844, dphi_a_sw: 0.007268923708930385, bias: -0.515317281827966}
      swing_ankle: {phi_a_sw: -0.04659109606471083, dphi_a_sw: -0.1380470391293572, bias: 0.03442240681311222}
      hip_adduction: {phi_a_st: 0.321178458043383, dphi_a_st: -0.07988502863509261, phi_roll: 0.09073340259790008, phi_yaw: -0.06142718330497003, phi_add: 0.2284036442592939, dphi_roll: 0.18213711911362532, dphi_yaw: 0.0719359456865589, dphi_add: -0.027002577696169233, bias: 0.22467629532047217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385583409351437, inter_leg: 0.9651365704943092, stance_knee: 0.9147702654554604, swing_knee: 0.8821572829528818, stance_ankle: 1.030241932024698, swing_ankle: 1.0033285237034288, hip_adduction: 0.9448953115430794}
    pd_gains:
      upper_body: {kp: 36.93917333636936, kd: 1.1691051588627148}
      inter_leg: {kp: 28.141898104171357, kd: 0.2703978571113741}
      stance_knee: {kp: 39.66026740606007, kd: 1.2375195848725542}
      swing_knee: {kp: 2.8011777726687512, kd: 0.0794263854200286}
      stance_ankle: {kp: 34.373239923617355, kd: 0.3923282704752801}
      swing_ankle: {kp: 6.806186078568189, kd: 0.2679617485010176}
      hip_adduction: {kp: 15.372807652471637, kd: 1.0805970045490951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13679901484143364, phi_a_st: -0.45572175228038597, dphi_b: -0.04609848590318397, dphi_k_st: 0.12835894107060467, dphi_k_sw: 0.000660969404266824, dphi_a_st: 0.06810440662494491, bias: -0.4249042733455866}
      inter_leg: {phi_t_st: 0.11843558635746125, phi_il: 0.1355624476802669, phi_k_st: 0.036902797253583766, phi_k_sw: -0.14741388759804488, phi_a_st: 0.22352977628438753, dphi_il: -0.351514659985844, bias: 0.5868326144929218}
      stance_knee: {phi_k_st: -0.10452473419891165, dphi_k_st: 0.22964424040402076, bias: 0.12986619730542062}
      swing_knee: {phi_k_sw: 0.21805383258118488, dphi_k_sw: 0.12214356857676566, bias: -0.2201923870979508}
      stance_ankle: {phi_b: -0.06826493321414867, phi_k_st: -0.016287048175162435, phi_a_st: 0.16078468605805224, phi_a_sw: 0.03853208136377237, dphi_t_st: 0.01573250111092498, dphi_il: -0.06083489029323517, dphi_k_st: -0.05476587128124442, dphi_a_st: 0.002133839017428867, dphi_a_sw: 0.016075527953744412, bias: -0.5188062025768037}
      swing_ankle: {phi_a_sw: -0.0692669687132735, dphi_a_sw: -0.14960496348295568, bias: 0.06901699720619342}
      hip_adduction: {phi_a_st: 0.3235116857825463, dphi_a_st: -0.07065601235275928, phi_roll: 0.07655262567169395, phi_yaw: -0.0624469019030952, phi_add: 0.2181024363071608, dphi_roll: 0.21967905060579218, dphi_yaw: 0.07023333140365132, dphi_add: -0.014112810562650537, bias: 0.20271446285203684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9687188212402171, inter_leg: 0.9413548013145099, stance_knee: 0.8977465460036264, swing_knee: 0.8885292878022129, stance_ankle: 1.0335314532915487, swing_ankle: 1.0034589055673246, hip_adduction: 0.9727938987151601}
    pd_gains:
      upper_body: {kp: 36.95457819591397, kd: 1.1587029667427236}
      inter_leg: {kp: 28.15826884255787, kd: 0.2718370933471665}
      stance_knee: {kp: 39.72426230451753, kd: 1.3119742161515546}
      swing_knee: {kp: 2.793962251591788, kd: 0.06748668261429731}
      stance_ankle: {kp: 34.3758102487251, kd: 0.37681805347465586}
      swing_ankle: {kp: 6.793578011523837, kd: 0.278672866751809}
      hip_adduction: {kp: 15.36347466898075, kd: 1.0594772614169157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13528008361796695, phi_a_st: -0.4655654252414821, dphi_b: -0.034341517078683784, dphi_k_st: 0.16579314812353638, dphi_k_sw: -0.012727887233195845, dphi_a_st: 0.0494201655323402, bias: -0.39809036799316133}
      inter_leg: {phi_t_st: 0.1233713432540371, phi_il: 0.12345182834422368, phi_k_st: 0.039120660625465445, phi_k_sw: -0.15072230021453883, phi_a_st: 0.16737179496683213, dphi_il: -0.3757634453695335, bias: 0.577014932645373}
      stance_knee: {phi_k_st: -0.11352865665548387, dphi_k_st: 0.27761773087206576, bias: 0.120584820482751}
      swing_knee: {phi_k_sw: 0.16456032437003748, dphi_k_sw: 0.11969999372877833, bias: -0.23858298649119936}
      stance_ankle: {phi_b: -0.06665460666270877, phi_k_st: -0.04382335382181298, phi_a_st: 0.13784474945753464, phi_a_sw: 0.02914400351809339, dphi_t_st: 0.012591597192138862, dphi_il: -0.04297964611787286, dphi_k_st: -0.030605115944815017, dphi_a_st: 0.011622015317919246, dphi_a_sw: -7.803188229184028e-05, bias: -0.5341839041022741}
      swing_ankle: {phi_a_sw: -0.05250763919434015, dphi_a_sw: -0.16564147452369649, bias: 0.06553057444532256}
      hip_adduction: {phi_a_st: 0.3211953962961948, dphi_a_st: -0.08659550153192216, phi_roll: 0.07003255809234225, phi_yaw: -0.08347809927325482, phi_add: 0.22559369820005715, dphi_roll: 0.1695970510225448, dphi_yaw: 0.07214384855475048, dphi_add: -0.0696737349501407, bias: 0.22028072687691128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9223875296826941, inter_leg: 0.9681881545442109, stance_knee: 0.8705700418832896, swing_knee: 0.8880387449511329, stance_ankle: 1.0723617192993036, swing_ankle: 1.0260093120356972, hip_adduction: 0.9804404584381838}
    pd_gains:
      upper_body: {kp: 36.97689932366552, kd: 1.100111061482652}
      inter_leg: {kp: 28.149421901490122, kd: 0.21587175427081653}
      stance_knee: {kp: 39.66375279100364, kd: 1.2465489953145856}
      swing_knee: {kp: 2.8072256395373754, kd: 0.06820140138348343}
      stance_ankle: {kp: 34.372825906072535, kd: 0.42982417107611287}
      swing_ankle: {kp: 6.816207768584319, kd: 0.2978276053329803}
      hip_adduction: {kp: 15.366775101812285, kd: 1.073422571230412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13466422599288244, phi_a_st: -0.4748681518772797, dphi_b: -0.02786062692582191, dphi_k_st: 0.1458632981226091, dphi_k_sw: -0.004259261955857005, dphi_a_st: 0.07673147230646638, bias: -0.419987332456587}
      inter_leg: {phi_t_st: 0.1266737351735475, phi_il: 0.09852973774070817, phi_k_st: 0.055374186165129624, phi_k_sw: -0.16110958687068935, phi_a_st: 0.1481968943787844, dphi_il: -0.35319616990256997, bias: 0.5769065729933707}
      stance_knee: {phi_k_st: -0.11878738175992021, dphi_k_st: 0.23826416951560103, bias: 0.1356855015240298}
      swing_knee: {phi_k_sw: 0.22231461429846433, dphi_k_sw: 0.04631163298401414, bias: -0.24822560741707483}
      stance_ankle: {phi_b: -0.04908304108390306, phi_k_st: -0.020282152336996685, phi_a_st: 0.17903803064433307, phi_a_sw: 0.05607642451557538, dphi_t_st: 0.02482023127154901, dphi_il: -0.0575455855707872, dphi_k_st: -0.037206272730254585, dphi_a_st: 0.019386291140737942, dphi_a_sw: 0.008046067660187095, bias: -0.5223352048778777}
      swing_ankle: {phi_a_sw: -0.08838334696400259, dphi_a_sw: -0.11539689574548091, bias: 0.04654367778379535}
      hip_adduction: {phi_a_st: 0.3106527641466899, dphi_a_st: -0.08292629434132953, phi_roll: 0.048558118402732026, phi_yaw: -0.10640139602983387, phi_add: 0.17237290541058706, dphi_roll: 0.2003720772878223, dphi_yaw: 0.0548673653186699, dphi_add: -0.026926879938020103, bias: 0.22535263006754241}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385642762038907, inter_leg: 0.9527918173878752, stance_knee: 0.9199313262429464, swing_knee: 0.8978024858699103, stance_ankle: 1.036473329168128, swing_ankle: 0.9982105397627008, hip_adduction: 0.9734897492033154}
    pd_gains:
      upper_body: {kp: 36.95198847832082, kd: 1.1116302351874574}
      inter_leg: {kp: 28.12641695026705, kd: 0.24978446081193392}
      stance_knee: {kp: 39.652394978714476, kd: 1.3026017384963777}
      swing_knee: {kp: 2.78713871612403, kd: 0.05050049499017843}
      stance_ankle: {kp: 34.360469061126786, kd: 0.39633776937531395}
      swing_ankle: {kp: 6.805466829292124, kd: 0.28546982332471266}
      hip_adduction: {kp: 15.329629354598628, kd: 1.1104496344225276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11303355768492256, phi_a_st: -0.4606154277269597, dphi_b: -0.05025286800260716, dphi_k_st: 0.1537383443285778, dphi_k_sw: -0.0012192893876849134, dphi_a_st: 0.06568094819277463, bias: -0.41328499238919564}
      inter_leg: {phi_t_st: 0.14025671190719446, phi_il: 0.13169570362477234, phi_k_st: 0.03307660325036588, phi_k_sw: -0.13647100094967635, phi_a_st: 0.23855899298173378, dphi_il: -0.36274861191407803, bias: 0.6018966701300893}
      stance_knee: {phi_k_st: -0.12384939313863401, dphi_k_st: 0.22718300545886386, bias: 0.0995460813688904}
      swing_knee: {phi_k_sw: 0.2414174178794337, dphi_k_sw: 0.09975594375891073, bias: -0.3014320901471652}
      stance_ankle: {phi_b: -0.06482783048247946, phi_k_st: 0.02384618785047838, phi_a_st: 0.15042515660629546, phi_a_sw: 0.026620664889010492, dphi_t_st: 0.0417464419004893, dphi_il: -0.061081038103247866, dphi_k_st: -0.06616041219468025, dphi_a_st: 0.010854739106273489, dphi_a_sw: 0.023111946082370945, bias: -0.5369417507733449}
      swing_ankle: {phi_a_sw: -0.04504566396367291, dphi_a_sw: -0.1688460862743354, bias: 0.06120038231872803}
      hip_adduction: {phi_a_st: 0.3038251491195463, dphi_a_st: -0.09354866724458503, phi_roll: 0.07809172060845515, phi_yaw: -0.0911409345199309, phi_add: 0.17896182781904538, dphi_roll: 0.22572600769435747, dphi_yaw: 0.06811894596735225, dphi_add: -0.06554363602459727, bias: 0.2030847883044212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93310120738116, inter_leg: 0.9631060282420645, stance_knee: 0.8998721881491045, swing_knee: 0.8678960299547237, stance_ankle: 1.040851755687259, swing_ankle: 1.0063029937879486, hip_adduction: 0.9394639562763474}
    pd_gains:
      upper_body: {kp: 36.926564955786716, kd: 1.1663449195340867}
      inter_leg: {kp: 28.153416843968866, kd: 0.2736036649288988}
      stance_knee: {kp: 39.7015156080927, kd: 1.2916983091911187}
      swing_knee: {kp: 2.8012762297662404, kd: 0.05530567281192087}
      stance_ankle: {kp: 34.36953617079573, kd: 0.3881672743077799}
      swing_ankle: {kp: 6.802479024106419, kd: 0.2991100664785072}
      hip_adduction: {kp: 15.368173391604504, kd: 1.08064576202444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13316333813820222, phi_a_st: -0.4879766534724481, dphi_b: -0.059098492003422605, dphi_k_st: 0.1167377352061393, dphi_k_sw: 0.001481635130260496, dphi_a_st: 0.11964609321354504, bias: -0.42200298534995184}
      inter_leg: {phi_t_st: 0.11466168847310307, phi_il: 0.12804346380097176, phi_k_st: 0.03887595482934284, phi_k_sw: -0.16478819484278942, phi_a_st: 0.2353793032170871, dphi_il: -0.3765720920483334, bias: 0.5942434934474988}
      stance_knee: {phi_k_st: -0.11852873519853975, dphi_k_st: 0.24154891515081772, bias: 0.1279542820126431}
      swing_knee: {phi_k_sw: 0.22284994617508538, dphi_k_sw: 0.12034362280243827, bias: -0.2193319534709877}
      stance_ankle: {phi_b: -0.06691157992793177, phi_k_st: 0.0026358844623564142, phi_a_st: 0.15288684405641395, phi_a_sw: 0.03894794844648097, dphi_t_st: 0.01829114480318518, dphi_il: -0.03404287563238534, dphi_k_st: -0.04472418308180718, dphi_a_st: -0.0016407334418376946, dphi_a_sw: -0.0025902161213015406, bias: -0.5441720394865419}
      swing_ankle: {phi_a_sw: 0.010421429902941585, dphi_a_sw: -0.15265973342967631, bias: 0.055738691994577705}
      hip_adduction: {phi_a_st: 0.30127447588041445, dphi_a_st: -0.08118642989117845, phi_roll: 0.08280399595688652, phi_yaw: -0.05287134714643198, phi_add: 0.2231876105056856, dphi_roll: 0.1970947134961507, dphi_yaw: 0.08069580060185054, dphi_add: -0.020419547220955632, bias: 0.2010885328184544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213410798351211, inter_leg: 0.9509730194632178, stance_knee: 0.9185871143078885, swing_knee: 0.893623890959994, stance_ankle: 1.067283297902532, swing_ankle: 0.9953102424570688, hip_adduction: 0.9714027036061542}
    pd_gains:
      upper_body: {kp: 36.96149445479951, kd: 1.1108298955831897}
      inter_leg: {kp: 28.148879548420144, kd: 0.24955731856246888}
      stance_knee: {kp: 39.67957238701479, kd: 1.2985354810822205}
      swing_knee: {kp: 2.8035481124766037, kd: 0.05500833493956334}
      stance_ankle: {kp: 34.364789280514174, kd: 0.4175487869744732}
      swing_ankle: {kp: 6.801233149554155, kd: 0.30781797999824245}
      hip_adduction: {kp: 15.344322038859335, kd: 1.0668535150909115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1368880035365595, phi_a_st: -0.4709152452680796, dphi_b: -0.05340213196602993, dphi_k_st: 0.14707318693453988, dphi_k_sw: -0.014525845985495734, dphi_a_st: 0.10787542855146712, bias: -0.41563622100664777}
      inter_leg: {phi_t_st: 0.13189637827211237, phi_il: 0.15569054492841175, phi_k_st: 0.05542103446321707, phi_k_sw: -0.13918255703991192, phi_a_st: 0.23545128853982225, dphi_il: -0.37570045210350256, bias: 0.5939389210709121}
      stance_knee: {phi_k_st: -0.12630217924035744, dphi_k_st: 0.22242120612514862, bias: 0.09735631566086854}
      swing_knee: {phi_k_sw: 0.23399767478078068, dphi_k_sw: 0.12443876450343735, bias: -0.27902545120986144}
      stance_ankle: {phi_b: -0.06815090529730217, phi_k_st: 0.01957768321452076, phi_a_st: 0.15868361565502534, phi_a_sw: 0.02950839916788226, dphi_t_st: 0.04699481468150204, dphi_il: -0.04987032591003928, dphi_k_st: -0.06784433070270762, dphi_a_st: 0.01839622283987899, dphi_a_sw: -0.0027871883645024073, bias: -0.5222004571973156}
      swing_ankle: {phi_a_sw: -0.006718470269559306, dphi_a_sw: -0.12203182155059276, bias: 0.07372052145034705}
      hip_adduction: {phi_a_st: 0.3185273340402242, dphi_a_st: -0.08354278834383785, phi_roll: 0.05083902963036198, phi_yaw: -0.06518409792557434, phi_add: 0.1800152266936801, dphi_roll: 0.17564741938243106, dphi_yaw: 0.0683212426265848, dphi_add: -0.06760464279724314, bias: 0.21353859866932845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311827305984066, inter_leg: 0.9680958460317354, stance_knee: 0.906559219222554, swing_knee: 0.8730331403972919, stance_ankle: 1.0311689929629304, swing_ankle: 1.0039561365970793, hip_adduction: 0.972389684313589}
    pd_gains:
      upper_body: {kp: 36.93024006300161, kd: 1.107453405922661}
      inter_leg: {kp: 28.135925403393486, kd: 0.2669371086746824}
      stance_knee: {kp: 39.6864347870848, kd: 1.293438447214063}
      swing_knee: {kp: 2.8029582841047564, kd: 0.048489721682658984}
      stance_ankle: {kp: 34.32872449147014, kd: 0.4176406686858737}
      swing_ankle: {kp: 6.785478024924801, kd: 0.28940864634094643}
      hip_adduction: {kp: 15.3243592767153, kd: 1.07819350521186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15192833263603753, phi_a_st: -0.48186530941738104, dphi_b: -0.030053054313282798, dphi_k_st: 0.16471627033190045, dphi_k_sw: -0.012803276809896512, dphi_a_st: 0.083629860777222, bias: -0.41980985701512924}
      inter_leg: {phi_t_st: 0.12277905775329029, phi_il: 0.14799285578332813, phi_k_st: 0.04610252419666401, phi_k_sw: -0.122439849490758, phi_a_st: 0.2359114178029643, dphi_il: -0.34655985682983875, bias: 0.585073382141651}
      stance_knee: {phi_k_st: -0.12193678118321466, dphi_k_st: 0.22459293340896125, bias: 0.09999437447113041}
      swing_knee: {phi_k_sw: 0.2106739768302939, dphi_k_sw: 0.12104758557551197, bias: -0.23971722081246308}
      stance_ankle: {phi_b: -0.06733216284085884, phi_k_st: -0.013141968441840002, phi_a_st: 0.15543135481350664, phi_a_sw: 0.0622567564014713, dphi_t_st: 0.04333881078093109, dphi_il: -0.056828438579170644, dphi_k_st: -0.053479543414335945, dphi_a_st: 0.03439372413175334, dphi_a_sw: 0.006430677001204522, bias: -0.5225296138692842}
      swing_ankle: {phi_a_sw: -0.07052946933619214, dphi_a_sw: -0.1257095177697992, bias: 0.07928710948888351}
      hip_adduction: {phi_a_st: 0.3174426170905156, dphi_a_st: -0.0833802639367174, phi_roll: 0.09384557029030467, phi_yaw: -0.09975310822398747, phi_add: 0.21927337053592771, dphi_roll: 0.19381017825376656, dphi_yaw: 0.08170422097602406, dphi_add: -0.046382167147530816, bias: 0.24080467082074594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9417700705300541, inter_leg: 0.9395781100325031, stance_knee: 0.9152411560406339, swing_knee: 0.8605321659139261, stance_ankle: 1.0980046845395675, swing_ankle: 1.0286009020678875, hip_adduction: 0.9422254148467238}
    pd_gains:
      upper_body: {kp: 36.95329880217073, kd: 1.1716938207338299}
      inter_leg: {kp: 28.133396758341593, kd: 0.26886714837979675}
      stance_knee: {kp: 39.67389316321046, kd: 1.3380336125144332}
      swing_knee: {kp: 2.8082989862419305, kd: 0.05197590918723828}
      stance_ankle: {kp: 34.343784775822506, kd: 0.39332606015337057}
      swing_ankle: {kp: 6.81171036477032, kd: 0.29794332838609716}
      hip_adduction: {kp: 15.373406119102656, kd: 1.0779680748489224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11665691874794827, phi_a_st: -0.42676269977098474, dphi_b: -0.05113267118413295, dphi_k_st: 0.13265243623370068, dphi_k_sw: -0.017160789630575914, dphi_a_st: 0.07864380475444727, bias: -0.42085608205928093}
      inter_leg: {phi_t_st: 0.11507318079361115, phi_il: 0.15926051476344216, phi_k_st: 0.024273999006076602, phi_k_sw: -0.15627534884480243, phi_a_st: 0.23975597593567274, dphi_il: -0.3660679882375092, bias: 0.5835753557026001}
      stance_knee: {phi_k_st: -0.12385312517512623, dphi_k_st: 0.23495910113644375, bias: 0.11181294793063329}
      swing_knee: {phi_k_sw: 0.2329733992615906, dphi_k_sw: 0.11666688447608005, bias: -0.2770323655037024}
      stance_ankle: {phi_b: -0.05356955260907768, phi_k_st: 0.012817946582287897, phi_a_st: 0.1760837298975825, phi_a_sw: 0.04331747900474263, dphi_t_st: 0.022056681067042953, dphi_il: -0.06510279797447349, dphi_k_st: -0.053550842272043216, dphi_a_st: -0.0005651093322416416, dphi_a_sw: 0.014729779457119589, bias: -0.5226025740487795}
      swing_ankle: {phi_a_sw: -0.06044471132734863, dphi_a_sw: -0.1466534384490249, bias: 0.08000972635618811}
      hip_adduction: {phi_a_st: 0.30276806092551045, dphi_a_st: -0.07701099048443003, phi_roll: 0.0688478949983393, phi_yaw: -0.11827018899302962, phi_add: 0.18235175964825287, dphi_roll: 0.19016232188070412, dphi_yaw: 0.047058235710445526, dphi_add: -0.06732654545081466, bias: 0.24028466884801447}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9494004875811142, inter_leg: 0.9640960119073398, stance_knee: 0.8973886598568923, swing_knee: 0.8912626196030782, stance_ankle: 1.0337496930020709, swing_ankle: 1.0034899023685104, hip_adduction: 0.9515442618191907}
    pd_gains:
      upper_body: {kp: 36.94342540707831, kd: 1.1785744334414916}
      inter_leg: {kp: 28.136666663657998, kd: 0.2857367987401805}
      stance_knee: {kp: 39.66680161416254, kd: 1.2972877032033714}
      swing_knee: {kp: 2.7989953657701974, kd: 0.0838277080096648}
      stance_ankle: {kp: 34.41290401695392, kd: 0.424171575414184}
      swing_ankle: {kp: 6.7689113219948, kd: 0.3083340416067871}
      hip_adduction: {kp: 15.30793396080647, kd: 1.0769685966248732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15005571540403176, phi_a_st: -0.4669892612177231, dphi_b: -0.053449062698248596, dphi_k_st: 0.1532908633719143, dphi_k_sw: 0.0020813569083228587, dphi_a_st: 0.06367744137902756, bias: -0.41892443863049494}
      inter_leg: {phi_t_st: 0.1322046554916463, phi_il: 0.10201920640466951, phi_k_st: 0.025705579956231215, phi_k_sw: -0.13260400940405218, phi_a_st: 0.23806530972077714, dphi_il: -0.3755822593168397, bias: 0.6005132228642003}
      stance_knee: {phi_k_st: -0.11563766709045228, dphi_k_st: 0.22200326740497953, bias: 0.12434267517962493}
      swing_knee: {phi_k_sw: 0.2284802204495827, dphi_k_sw: 0.1227535255179958, bias: -0.23119294479452873}
      stance_ankle: {phi_b: -0.054590142652504045, phi_k_st: -0.013344485754691406, phi_a_st: 0.1601593193537759, phi_a_sw: 0.0638719236800458, dphi_t_st: -0.026381564965246372, dphi_il: -0.07317837901411049, dphi_k_st: -0.05388866018534492, dphi_a_st: 0.02270007153943014, dphi_a_sw: 0.00948219284852369, bias: -0.5385273622849747}
      swing_ankle: {phi_a_sw: 0.018528828655825107, dphi_a_sw: -0.12549738067840688, bias: 0.06848340867912134}
      hip_adduction: {phi_a_st: 0.29686796387232356, dphi_a_st: -0.09263021185414454, phi_roll: 0.07869944590015875, phi_yaw: -0.11210250699038848, phi_add: 0.18557717368259097, dphi_roll: 0.18503880750851737, dphi_yaw: 0.06200717794615025, dphi_add: -0.01159948136937452, bias: 0.23246512973883526}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299763637072106, inter_leg: 0.9702095305820386, stance_knee: 0.9181556190328921, swing_knee: 0.9058643303162265, stance_ankle: 1.0562173531799033, swing_ankle: 0.9956374490920227, hip_adduction: 0.9444877711557165}
    pd_gains:
      upper_body: {kp: 36.94405069028801, kd: 1.1589849930750855}
      inter_leg: {kp: 28.138337836974387, kd: 0.22996996954836676}
      stance_knee: {kp: 39.6457908726399, kd: 1.2295367657243683}
      swing_knee: {kp: 2.8082110089901358, kd: 0.06722280120164666}
      stance_ankle: {kp: 34.40037738948898, kd: 0.40401355202715916}
      swing_ankle: {kp: 6.811887279834441, kd: 0.2713890653724915}
      hip_adduction: {kp: 15.365585679188115, kd: 1.1157848055146862}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11836083451849493, phi_a_st: -0.477294092506924, dphi_b: -0.029390025612985454, dphi_k_st: 0.12485414182723716, dphi_k_sw: -0.005116891471983958, dphi_a_st: 0.08978159300050147, bias: -0.4170401811817151}
      inter_leg: {phi_t_st: 0.12280738830601907, phi_il: 0.07396275801473051, phi_k_st: 0.02682978137608818, phi_k_sw: -0.14542232675508332, phi_a_st: 0.2464425751161614, dphi_il: -0.37262386597990127, bias: 0.5906218793989467}
      stance_knee: {phi_k_st: -0.13038714141355012, dphi_k_st: 0.2271202043298007, bias: 0.10827767475924148}
      swing_knee: {phi_k_sw: 0.23244076019394005, dphi_k_sw: 0.10557135734837814, bias: -0.26506986769005814}
      stance_ankle: {phi_b: -0.044668735924714834, phi_k_st: 0.02281902112388906, phi_a_st: 0.13361865337179493, phi_a_sw: 0.03291058747268154, dphi_t_st: 0.025863396754219434, dphi_il: -0.06764565103470034, dphi_k_st: -0.0692026184081209, dphi_a_st: 0.007292572238849991, dphi_a_sw: 0.01118116880287533, bias: -0.5159227928230756}
      swing_ankle: {phi_a_sw: -0.06313853872789925, dphi_a_sw: -0.17625772949898028, bias: 0.05638074468376461}
      hip_adduction: {phi_a_st: 0.32759883534265527, dphi_a_st: -0.07032006231405, phi_roll: 0.05442070907846244, phi_yaw: -0.08986492166236668, phi_add: 0.22316951458172493, dphi_roll: 0.21667906201974244, dphi_yaw: 0.06469772589425428, dphi_add: -0.02738607137359442, bias: 0.21748730408296602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9677740682159655, inter_leg: 0.9578638790178258, stance_knee: 0.9338649060972265, swing_knee: 0.8821428202708413, stance_ankle: 1.0254242895586207, swing_ankle: 0.9937374474527573, hip_adduction: 0.9702577389548801}
    pd_gains:
      upper_body: {kp: 36.9426224040879, kd: 1.1068129140389098}
      inter_leg: {kp: 28.14851501616255, kd: 0.21795003832504206}
      stance_knee: {kp: 39.70527952374061, kd: 1.2517093052799362}
      swing_knee: {kp: 2.79479973349537, kd: 0.07627121304018686}
      stance_ankle: {kp: 34.340889138348096, kd: 0.4187470098459247}
      swing_ankle: {kp: 6.772210324676474, kd: 0.26824304131288934}
      hip_adduction: {kp: 15.327335514686919, kd: 1.074917858084355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1385180871834939, phi_a_st: -0.4674802928004801, dphi_b: -0.03111784543533464, dphi_k_st: 0.14408310525990187, dphi_k_sw: -0.008161251939861893, dphi_a_st: 0.10104379119899388, bias: -0.4108154986054074}
      inter_leg: {phi_t_st: 0.11983760449783033, phi_il: 0.15756226956271435, phi_k_st: 0.054417111504015056, phi_k_sw: -0.16279451565380954, phi_a_st: 0.24082830313539078, dphi_il: -0.3676614660564275, bias: 0.578092276778864}
      stance_knee: {phi_k_st: -0.11609868109461352, dphi_k_st: 0.2650974508646806, bias: 0.10795309991947757}
      swing_knee: {phi_k_sw: 0.22828476768124142, dphi_k_sw: 0.0407167388278374, bias: -0.2201409108862507}
      stance_ankle: {phi_b: -0.05920029310847353, phi_k_st: -0.029040450186734536, phi_a_st: 0.12125837365144183, phi_a_sw: 0.026952956358229124, dphi_t_st: 0.02285368910410933, dphi_il: -0.04894583296910482, dphi_k_st: -0.05970793245761226, dphi_a_st: 0.02096097699956802, dphi_a_sw: 0.009898689958632497, bias: -0.5271291812021281}
      swing_ankle: {phi_a_sw: -0.08582754436175857, dphi_a_sw: -0.16344444048726456, bias: 0.056709274644169486}
      hip_adduction: {phi_a_st: 0.31859195365705145, dphi_a_st: -0.08225944345243186, phi_roll: 0.048799111587268844, phi_yaw: -0.06538285473671654, phi_add: 0.18427604262537486, dphi_roll: 0.18673582712569553, dphi_yaw: 0.07267861775841253, dphi_add: -0.033867394056473314, bias: 0.21602004761371335}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9487917280412693, inter_leg: 0.9635227370247385, stance_knee: 0.9107868104132611, swing_knee: 0.8951030189624591, stance_ankle: 1.095299113771863, swing_ankle: 1.0056529747413065, hip_adduction: 0.952673696647808}
    pd_gains:
      upper_body: {kp: 36.94145045732047, kd: 1.1739033746579928}
      inter_leg: {kp: 28.14515424341518, kd: 0.24618427378462127}
      stance_knee: {kp: 39.65351330400207, kd: 1.236250649174674}
      swing_knee: {kp: 2.8028819389868485, kd: 0.06482073561349398}
      stance_ankle: {kp: 34.413727558052855, kd: 0.3843111590843521}
      swing_ankle: {kp: 6.8157874594159376, kd: 0.27182329612346}
      hip_adduction: {kp: 15.38690614991678, kd: 1.0767739792037956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11353008017037138, phi_a_st: -0.44920761188744057, dphi_b: -0.05655489361184521, dphi_k_st: 0.1258350876477185, dphi_k_sw: 0.0033928529893660635, dphi_a_st: 0.07576460158357713, bias: -0.4350868237840819}
      inter_leg: {phi_t_st: 0.11611938506090799, phi_il: 0.15297437279091028, phi_k_st: 0.01915035893461916, phi_k_sw: -0.1479510224353295, phi_a_st: 0.18079228910917983, dphi_il: -0.3657985082060018, bias: 0.5879318090876582}
      stance_knee: {phi_k_st: -0.12256899137209026, dphi_k_st: 0.22319339386081943, bias: 0.1311074699008618}
      swing_knee: {phi_k_sw: 0.21748738887334235, dphi_k_sw: 0.10406640864964617, bias: -0.29046083119351307}
      stance_ankle: {phi_b: -0.04957269437910963, phi_k_st: -0.008176539162523784, phi_a_st: 0.1416083724116811, phi_a_sw: 0.04029222365406837, dphi_t_st: 0.013675684435232245, dphi_il: -0.06275251821578935, dphi_k_st: -0.05503795875264892, dphi_a_st: 0.0053709253967438916, dphi_a_sw: 0.017257678203237585, bias: -0.5269473698880125}
      swing_ankle: {phi_a_sw: -0.06474452928323729, dphi_a_sw: -0.16439587983106665, bias: 0.06755195755142385}
      hip_adduction: {phi_a_st: 0.3066026202739357, dphi_a_st: -0.08101002140207594, phi_roll: 0.09372680487951104, phi_yaw: -0.092003449175286, phi_add: 0.22026221524911424, dphi_roll: 0.1818170351853776, dphi_yaw: 0.07573165413496921, dphi_add: -0.06502129571772396, bias: 0.2103916732834602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9459399495443277, inter_leg: 0.9666652593502024, stance_knee: 0.9133995530419716, swing_knee: 0.883611109471424, stance_ankle: 1.0271505284728597, swing_ankle: 0.9962490845733792, hip_adduction: 0.9475850606821339}
    pd_gains:
      upper_body: {kp: 36.935934989323556, kd: 1.1715490578748495}
      inter_leg: {kp: 28.142532284656976, kd: 0.2791486130263652}
      stance_knee: {kp: 39.65311226707507, kd: 1.2915596301970593}
      swing_knee: {kp: 2.784908319659455, kd: 0.0777118164557832}
      stance_ankle: {kp: 34.36824361979098, kd: 0.39216673983237593}
      swing_ankle: {kp: 6.770712513660966, kd: 0.2740026282473514}
      hip_adduction: {kp: 15.36569755402065, kd: 1.0774770486581269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11627846856084671, phi_a_st: -0.42824468248759434, dphi_b: -0.046992313103750655, dphi_k_st: 0.16197620497759033, dphi_k_sw: -0.012689462539776843, dphi_a_st: 0.08082043145883985, bias: -0.42112990225327834}
      inter_leg: {phi_t_st: 0.11298864044954136, phi_il: 0.10149811257608805, phi_k_st: 0.032513392703856635, phi_k_sw: -0.14782898241998146, phi_a_st: 0.17329795407391285, dphi_il: -0.3741988404248759, bias: 0.5893215388418329}
      stance_knee: {phi_k_st: -0.12345091976230266, dphi_k_st: 0.22849148025842136, bias: 0.13364984354304033}
      swing_knee: {phi_k_sw: 0.23223343784745915, dphi_k_sw: 0.1162555083254637, bias: -0.22903680570752744}
      stance_ankle: {phi_b: -0.049837531176735186, phi_k_st: -0.010768400738124463, phi_a_st: 0.16823695161542115, phi_a_sw: 0.03331804132535632, dphi_t_st: 0.01503399148642852, dphi_il: -0.046354645419648635, dphi_k_st: -0.054538122048239414, dphi_a_st: 0.01838140489653394, dphi_a_sw: 0.014279509076886174, bias: -0.5261902558942201}
      swing_ankle: {phi_a_sw: -0.027207125016422713, dphi_a_sw: -0.17115553371755748, bias: 0.04255636423139967}
      hip_adduction: {phi_a_st: 0.30541006808641996, dphi_a_st: -0.07822260416746969, phi_roll: 0.08711063242241361, phi_yaw: -0.08275683852081879, phi_add: 0.1756128037494957, dphi_roll: 0.18872698370390226, dphi_yaw: 0.05092533745398278, dphi_add: -0.06431664512128814, bias: 0.21555344252681807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9237413223460105, inter_leg: 0.9739548218727778, stance_knee: 0.9002138194074735, swing_knee: 0.8822704529451694, stance_ankle: 1.093384956226135, swing_ankle: 1.0079764526311354, hip_adduction: 0.9383918914732867}
    pd_gains:
      upper_body: {kp: 36.94056129250637, kd: 1.1091150784687085}
      inter_leg: {kp: 28.123332864534845, kd: 0.26811589101803734}
      stance_knee: {kp: 39.66510359834056, kd: 1.2556082766066268}
      swing_knee: {kp: 2.7954519883481765, kd: 0.06397136542763579}
      stance_ankle: {kp: 34.32966982046596, kd: 0.37241772396852085}
      swing_ankle: {kp: 6.814668369588842, kd: 0.2888289325476207}
      hip_adduction: {kp: 15.356042489319972, kd: 1.0772683475919456}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14071397883849732, phi_a_st: -0.45815648865482317, dphi_b: -0.06113651363722834, dphi_k_st: 0.13544305148005137, dphi_k_sw: -0.019761396944182195, dphi_a_st: 0.08310132623368997, bias: -0.4196050016744584}
      inter_leg: {phi_t_st: 0.11605769170038165, phi_il: 0.13169570362477234, phi_k_st: 0.01917637298787301, phi_k_sw: -0.15671592250427158, phi_a_st: 0.23978671160654424, dphi_il: -0.3735177390218398, bias: 0.5927882546534852}
      stance_knee: {phi_k_st: -0.11728748727898454, dphi_k_st: 0.23193661691835532, bias: 0.11315456509290368}
      swing_knee: {phi_k_sw: 0.21716834417397987, dphi_k_sw: 0.11220317498323765, bias: -0.2367270620565178}
      stance_ankle: {phi_b: -0.05919640061140055, phi_k_st: -0.00099189854116968, phi_a_st: 0.18049059569644565, phi_a_sw: 0.05343556972853129, dphi_t_st: 0.025499098083774138, dphi_il: -0.03980352166298736, dphi_k_st: -0.045454374755118376, dphi_a_st: 0.011529533418721826, dphi_a_sw: 0.003568163890972684, bias: -0.5191634886999147}
      swing_ankle: {phi_a_sw: -0.06925980226340658, dphi_a_sw: -0.15660272731471572, bias: 0.07495305824969387}
      hip_adduction: {phi_a_st: 0.31980779124636327, dphi_a_st: -0.08822613799463977, phi_roll: 0.06414670926704974, phi_yaw: -0.11606049422752367, phi_add: 0.2333975366011152, dphi_roll: 0.19095365436051387, dphi_yaw: 0.076179083953656, dphi_add: -0.011256152684366787, bias: 0.20722762029585534}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192271875798476, inter_leg: 0.9591300404852444, stance_knee: 0.9146858371043555, swing_knee: 0.8757634301891285, stance_ankle: 1.0866037157855273, swing_ankle: 0.9861255128884246, hip_adduction: 0.9522427372248793}
    pd_gains:
      upper_body: {kp: 36.94029378680378, kd: 1.172820996341261}
      inter_leg: {kp: 28.128874313282644, kd: 0.266384350654692}
      stance_knee: {kp: 39.693440336760254, kd: 1.3334173942008396}
      swing_knee: {kp: 2.7996447329885505, kd: 0.06656793902697491}
      stance_ankle: {kp: 34.363106771134596, kd: 0.3808493476576172}
      swing_ankle: {kp: 6.846759168475144, kd: 0.31863007141309135}
      hip_adduction: {kp: 15.368223776232243, kd: 1.0746179130002464}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10822276902325866, phi_a_st: -0.458662833847561, dphi_b: -0.035076713445578334, dphi_k_st: 0.14779240269512456, dphi_k_sw: -0.018954466970535353, dphi_a_st: 0.07292312600398487, bias: -0.4187762484948826}
      inter_leg: {phi_t_st: 0.1092629411101104, phi_il: 0.10169300810043451, phi_k_st: 0.015280241283474646, phi_k_sw: -0.16820788194073602, phi_a_st: 0.16189416160650238, dphi_il: -0.35798743872199335, bias: 0.5836631359382184}
      stance_knee: {phi_k_st: -0.12846572973895468, dphi_k_st: 0.22510509719443414, bias: 0.11388534900841275}
      swing_knee: {phi_k_sw: 0.21457341182702017, dphi_k_sw: 0.12107529664240718, bias: -0.24611585493212487}
      stance_ankle: {phi_b: -0.054927811932500945, phi_k_st: 0.009360232261006044, phi_a_st: 0.163513967261947, phi_a_sw: 0.06173614294283721, dphi_t_st: 0.03629915721699454, dphi_il: -0.07177694159557171, dphi_k_st: -0.04765401278700368, dphi_a_st: 0.019383707988065962, dphi_a_sw: -0.002076191476615103, bias: -0.5155847930018063}
      swing_ankle: {phi_a_sw: -0.05699759524536578, dphi_a_sw: -0.16170730596635507, bias: 0.06392648401103491}
      hip_adduction: {phi_a_st: 0.3331948891651944, dphi_a_st: -0.07482788580387491, phi_roll: 0.06767166364140102, phi_yaw: -0.09993383325781934, phi_add: 0.19418102522069985, dphi_roll: 0.180276901053535, dphi_yaw: 0.0505229535231847, dphi_add: -0.006640562831853266, bias: 0.2098181973515701}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9097515691541744, inter_leg: 0.939948267305721, stance_knee: 0.872202369803135, swing_knee: 0.8836664469136474, stance_ankle: 1.0740535190670826, swing_ankle: 1.0010454070081087, hip_adduction: 0.9596255336480453}
    pd_gains:
      upper_body: {kp: 36.953984792550365, kd: 1.1660566213159562}
      inter_leg: {kp: 28.145501339064058, kd: 0.2706383969305197}
      stance_knee: {kp: 39.662520950223, kd: 1.3247594265549656}
      swing_knee: {kp: 2.795023633253762, kd: 0.06513348834801243}
      stance_ankle: {kp: 34.37831285401759, kd: 0.3931947944832184}
      swing_ankle: {kp: 6.808854683335062, kd: 0.3006740470178438}
      hip_adduction: {kp: 15.33807700804794, kd: 1.0718259532432985}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13932909198898422, phi_a_st: -0.4819206157808881, dphi_b: -0.03385789561039299, dphi_k_st: 0.1432940333257461, dphi_k_sw: -0.008138847813567536, dphi_a_st: 0.057060827709857535, bias: -0.41117804156213095}
      inter_leg: {phi_t_st: 0.12346185696810195, phi_il: 0.09955250323213319, phi_k_st: 0.019750198472701562, phi_k_sw: -0.15039811945332374, phi_a_st: 0.15564670962720095, dphi_il: -0.3514784317341183, bias: 0.5808309289618632}
      stance_knee: {phi_k_st: -0.1183930570411717, dphi_k_st: 0.27197556113604493, bias: 0.13627095880449888}
      swing_knee: {phi_k_sw: 0.2322858321073699, dphi_k_sw: 0.11033991313760984, bias: -0.27853192956856565}
      stance_ankle: {phi_b: -0.07144523805495893, phi_k_st: -0.015344241729210069, phi_a_st: 0.17876811457942565, phi_a_sw: 0.05697100119115993, dphi_t_st: 0.016132704312893948, dphi_il: -0.04851445455609829, dphi_k_st: -0.06954404326627482, dphi_a_st: 0.021682373010876645, dphi_a_sw: -0.004217978267463513, bias: -0.5273290110217356}
      swing_ankle: {phi_a_sw: -0.05422577688501852, dphi_a_sw: -0.13451614100616138, bias: 0.06420097898571693}
      hip_adduction: {phi_a_st: 0.3144370441548596, dphi_a_st: -0.08557105086571416, phi_roll: 0.08020779748142662, phi_yaw: -0.08453538438720344, phi_add: 0.1722422052825299, dphi_roll: 0.20619915217694137, dphi_yaw: 0.06965128655235116, dphi_add: -0.03957376356745668, bias: 0.1891361058083353}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570669153097762, inter_leg: 0.9621171493269639, stance_knee: 0.8997031064825121, swing_knee: 0.8897250934640385, stance_ankle: 1.0831489102607184, swing_ankle: 1.0321688810680985, hip_adduction: 0.9470096432867599}
    pd_gains:
      upper_body: {kp: 36.941831392785836, kd: 1.16578326017455}
      inter_leg: {kp: 28.12472113174932, kd: 0.2401317565407664}
      stance_knee: {kp: 39.67229300351758, kd: 1.3275937148640462}
      swing_knee: {kp: 2.8125870934222448, kd: 0.05150285592621139}
      stance_ankle: {kp: 34.3990866532366, kd: 0.42042913161342843}
      swing_ankle: {kp: 6.818319002700777, kd: 0.32074614172960003}
      hip_adduction: {kp: 15.378938749399092, kd: 1.079748456070573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16104629790419364, phi_a_st: -0.41830118893398865, dphi_b: -0.033245439497918784, dphi_k_st: 0.15398860937933556, dphi_k_sw: -0.006112463627910348, dphi_a_st: 0.07560661828807902, bias: -0.41113953521534735}
      inter_leg: {phi_t_st: 0.11585069124216776, phi_il: 0.10801364253698535, phi_k_st: 0.016945922185601467, phi_k_sw: -0.145963507203295, phi_a_st: 0.15820825605768296, dphi_il: -0.36070366591919406, bias: 0.6102085822029382}
      stance_knee: {phi_k_st: -0.1064510535493687, dphi_k_st: 0.2570036885383082, bias: 0.09922609662271273}
      swing_knee: {phi_k_sw: 0.21967536940920832, dphi_k_sw: 0.1197070143971048, bias: -0.24178210238337325}
      stance_ankle: {phi_b: -0.057439630233841035, phi_k_st: -0.006320065556298795, phi_a_st: 0.15807172789090723, phi_a_sw: 0.06775710135129304, dphi_t_st: 0.006369264455707822, dphi_il: -0.04344809701268167, dphi_k_st: -0.0758090981193521, dphi_a_st: 0.026441972013815998, dphi_a_sw: 0.00614083925652154, bias: -0.5171790279483863}
      swing_ankle: {phi_a_sw: 0.0223997321337741, dphi_a_sw: -0.1358507401972456, bias: 0.03706938103708047}
      hip_adduction: {phi_a_st: 0.33951028758507634, dphi_a_st: -0.05027421054388994, phi_roll: 0.07480197091034828, phi_yaw: -0.06716892074355166, phi_add: 0.22534551210002823, dphi_roll: 0.19060659971645003, dphi_yaw: 0.05864386689076674, dphi_add: -0.059644958294771615, bias: 0.22365010170504213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9278278226742951, inter_leg: 0.9362116274066963, stance_knee: 0.9084554328885435, swing_knee: 0.8751747064302431, stance_ankle: 1.0716848085196948, swing_ankle: 1.0068262843788502, hip_adduction: 0.96987672637561}
    pd_gains:
      upper_body: {kp: 36.93053952661866, kd: 1.1747951219051311}
      inter_leg: {kp: 28.133431913374313, kd: 0.27830383394103814}
      stance_knee: {kp: 39.68589691639731, kd: 1.2416729830006665}
      swing_knee: {kp: 2.807320073275918, kd: 0.06073076860344554}
      stance_ankle: {kp: 34.37317381288402, kd: 0.4110062174681933}
      swing_ankle: {kp: 6.7876446881912464, kd: 0.27883270863403714}
      hip_adduction: {kp: 15.368799360982464, kd: 1.0779303697907323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15197594357253255, phi_a_st: -0.43543040347331496, dphi_b: -0.037662335049364046, dphi_k_st: 0.15761423609839678, dphi_k_sw: 0.00151742412450425, dphi_a_st: 0.06772327986645911, bias: -0.4090359464285684}
      inter_leg: {phi_t_st: 0.1220301447805761, phi_il: 0.15352723445471808, phi_k_st: 0.05345697326109049, phi_k_sw: -0.12061771307714918, phi_a_st: 0.2382277135707077, dphi_il: -0.3951405906447863, bias: 0.5899150835427347}
      stance_knee: {phi_k_st: -0.12294930710456828, dphi_k_st: 0.22679841610281115, bias: 0.12707328777070603}
      swing_knee: {phi_k_sw: 0.22338085641436164, dphi_k_sw: 0.11113042715601888, bias: -0.23520179215577858}
      stance_ankle: {phi_b: -0.053839042600353375, phi_k_st: -0.010224928009023087, phi_a_st: 0.1621609010403568, phi_a_sw: 0.044388818189693306, dphi_t_st: 0.03911340929757885, dphi_il: -0.057916202392345635, dphi_k_st: -0.05305553859417392, dphi_a_st: 0.033840207725635216, dphi_a_sw: 0.02123840448210258, bias: -0.5204955464229659}
      swing_ankle: {phi_a_sw: 4.792740702150018e-05, dphi_a_sw: -0.12015537938203921, bias: 0.08212605036818003}
      hip_adduction: {phi_a_st: 0.30468783022913565, dphi_a_st: -0.08220872616543408, phi_roll: 0.09950721203767218, phi_yaw: -0.06758707894201085, phi_add: 0.22127387092872475, dphi_roll: 0.2100111931945403, dphi_yaw: 0.05457538480157929, dphi_add: -0.023781558581709217, bias: 0.21874580609258407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385642762038907, inter_leg: 0.9527918173878752, stance_knee: 0.8977380324407124, swing_knee: 0.9115680790566622, stance_ankle: 1.036473329168128, swing_ankle: 0.9982105397627008, hip_adduction: 0.9734897492033154}
    pd_gains:
      upper_body: {kp: 36.92383172692333, kd: 1.1116302351874574}
      inter_leg: {kp: 28.12641695026705, kd: 0.2406094014116665}
      stance_knee: {kp: 39.652394978714476, kd: 1.2977170513104297}
      swing_knee: {kp: 2.799630313284394, kd: 0.05356123138315904}
      stance_ankle: {kp: 34.37737668131138, kd: 0.39633776937531395}
      swing_ankle: {kp: 6.801892766428973, kd: 0.2784705554989288}
      hip_adduction: {kp: 15.329629354598628, kd: 1.0670213054143876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11303355768492256, phi_a_st: -0.457192084118359, dphi_b: -0.02297097601368086, dphi_k_st: 0.1537383443285778, dphi_k_sw: -0.013184718728956143, dphi_a_st: 0.06302729491709583, bias: -0.41653636931501886}
      inter_leg: {phi_t_st: 0.14378402362643575, phi_il: 0.1291574137190218, phi_k_st: 0.03307660325036588, phi_k_sw: -0.15346947933221877, phi_a_st: 0.23855899298173378, dphi_il: -0.35831134219203403, bias: 0.6061598461480551}
      stance_knee: {phi_k_st: -0.12257144591291869, dphi_k_st: 0.23864686899880846, bias: 0.0995460813688904}
      swing_knee: {phi_k_sw: 0.167203357775067, dphi_k_sw: 0.10873668208950617, bias: -0.28383469905123654}
      stance_ankle: {phi_b: -0.05814702409055788, phi_k_st: -0.005503558805641083, phi_a_st: 0.15042515660629546, phi_a_sw: 0.038243238407138176, dphi_t_st: 0.034693411931328515, dphi_il: -0.061081038103247866, dphi_k_st: -0.014781556651886176, dphi_a_st: 0.014517056200139008, dphi_a_sw: 0.02310146531560932, bias: -0.49389237094883753}
      swing_ankle: {phi_a_sw: -0.04504566396367291, dphi_a_sw: -0.1569369798926918, bias: 0.06899458983222355}
      hip_adduction: {phi_a_st: 0.3021625605572612, dphi_a_st: -0.08704050123599334, phi_roll: 0.07809172060845515, phi_yaw: -0.10878894516079796, phi_add: 0.22020143175733511, dphi_roll: 0.18842325864758394, dphi_yaw: 0.06811894596735225, dphi_add: -0.04221661407733337, bias: 0.2159625057829585}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356418346790742, inter_leg: 0.9680846785672226, stance_knee: 0.8903689935479259, swing_knee: 0.8765498211411713, stance_ankle: 1.0748026634235972, swing_ankle: 1.001853110883525, hip_adduction: 0.9718233253934755}
    pd_gains:
      upper_body: {kp: 36.93982061517992, kd: 1.17731417576697}
      inter_leg: {kp: 28.134022940661602, kd: 0.2817654636701255}
      stance_knee: {kp: 39.68773251033151, kd: 1.3119197592613778}
      swing_knee: {kp: 2.7895995916405374, kd: 0.05878142619068297}
      stance_ankle: {kp: 34.423260884931146, kd: 0.3960528903202732}
      swing_ankle: {kp: 6.800642633661627, kd: 0.2829784709973636}
      hip_adduction: {kp: 15.376431897806068, kd: 1.0675138538382516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13884586380798902, phi_a_st: -0.46139481791451886, dphi_b: -0.05543390409047514, dphi_k_st: 0.15834737969604204, dphi_k_sw: 0.006476605097708973, dphi_a_st: 0.05437494163954352, bias: -0.39992789640266624}
      inter_leg: {phi_t_st: 0.11683785801994352, phi_il: 0.1438970653259938, phi_k_st: 0.027865355266239063, phi_k_sw: -0.1339127367404122, phi_a_st: 0.22543430574644682, dphi_il: -0.3732621578180885, bias: 0.5908780963580881}
      stance_knee: {phi_k_st: -0.11791755917690494, dphi_k_st: 0.22844104333718912, bias: 0.10591281875268692}
      swing_knee: {phi_k_sw: 0.22255710992063724, dphi_k_sw: 0.10618935908073732, bias: -0.24258478667788824}
      stance_ankle: {phi_b: -0.07407857472327828, phi_k_st: -0.0044760023577069975, phi_a_st: 0.171848766096469, phi_a_sw: 0.04929502490178128, dphi_t_st: 0.01617677925297864, dphi_il: -0.058646674334931384, dphi_k_st: -0.04683207557677128, dphi_a_st: 0.023237994844052527, dphi_a_sw: 0.007268923708930385, bias: -0.5338278858074447}
      swing_ankle: {phi_a_sw: -0.04659109606471083, dphi_a_sw: -0.1708599768921572, bias: 0.06111508863199248}
      hip_adduction: {phi_a_st: 0.30421715874939975, dphi_a_st: -0.07988502863509261, phi_roll: 0.09528221820413536, phi_yaw: -0.0827345911381348, phi_add: 0.21114037101822497, dphi_roll: 0.18006049200241184, dphi_yaw: 0.0719359456865589, dphi_add: -0.027002577696169233, bias: 0.2247400095118786}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194621204821587, inter_leg: 0.9459414878775453, stance_knee: 0.9242234479989409, swing_knee: 0.8969246802813418, stance_ankle: 1.071685108321713, swing_ankle: 0.9953767317176204, hip_adduction: 0.9369791021352606}
    pd_gains:
      upper_body: {kp: 36.94550531977791, kd: 1.1738722723999133}
      inter_leg: {kp: 28.13298190646415, kd: 0.26156741625321034}
      stance_knee: {kp: 39.6636766726553, kd: 1.3067800740667181}
      swing_knee: {kp: 2.786876315849212, kd: 0.05095149944309968}
      stance_ankle: {kp: 34.4154475007446, kd: 0.4096157854286876}
      swing_ankle: {kp: 6.79625502611023, kd: 0.29553205515491504}
      hip_adduction: {kp: 15.330957049811493, kd: 1.0748505454506792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11153146820211564, phi_a_st: -0.46730717252216875, dphi_b: -0.043148678178526356, dphi_k_st: 0.15035785507806476, dphi_k_sw: -0.02028329867089317, dphi_a_st: 0.06533145892821157, bias: -0.4102449795171535}
      inter_leg: {phi_t_st: 0.13905785469277385, phi_il: 0.11881635161048112, phi_k_st: 0.0497816829102861, phi_k_sw: -0.13861940348024196, phi_a_st: 0.15922225445622135, dphi_il: -0.3743566749618925, bias: 0.581510284553027}
      stance_knee: {phi_k_st: -0.12941504514501012, dphi_k_st: 0.2404139680581284, bias: 0.10375935109257999}
      swing_knee: {phi_k_sw: 0.22020177860359924, dphi_k_sw: 0.12783388072292548, bias: -0.2942196933948998}
      stance_ankle: {phi_b: -0.05770081886366521, phi_k_st: 0.030805168958325704, phi_a_st: 0.14400902724448644, phi_a_sw: 0.05355649925305693, dphi_t_st: -0.001122050126592087, dphi_il: -0.048945268696978295, dphi_k_st: -0.04548032322591619, dphi_a_st: 0.014377720169525357, dphi_a_sw: -0.0005619927680772965, bias: -0.5436396354175951}
      swing_ankle: {phi_a_sw: 0.013447581201460612, dphi_a_sw: -0.14974955432885784, bias: 0.06901032966608976}
      hip_adduction: {phi_a_st: 0.3273715911487417, dphi_a_st: -0.09023537555673716, phi_roll: 0.0602791427611434, phi_yaw: -0.08711857426484634, phi_add: 0.22313571195043358, dphi_roll: 0.21512246410449817, dphi_yaw: 0.07519938910954933, dphi_add: -0.03223030640899636, bias: 0.20692642961577368}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9303778590980529, inter_leg: 0.948997030087784, stance_knee: 0.9055624154798175, swing_knee: 0.8696650884379961, stance_ankle: 1.0432339088860905, swing_ankle: 1.0059321313732523, hip_adduction: 0.9735930747796154}
    pd_gains:
      upper_body: {kp: 36.93963814221545, kd: 1.1133450174985118}
      inter_leg: {kp: 28.129993504995376, kd: 0.2718886981612909}
      stance_knee: {kp: 39.68347827490001, kd: 1.2423692824670691}
      swing_knee: {kp: 2.793549469353485, kd: 0.04850385427431999}
      stance_ankle: {kp: 34.32912529621645, kd: 0.3836751601584988}
      swing_ankle: {kp: 6.795040356986248, kd: 0.2910742270081389}
      hip_adduction: {kp: 15.316358071335934, kd: 1.069918097392175}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.150964887944001, phi_a_st: -0.4796232467087251, dphi_b: -0.04822160604198857, dphi_k_st: 0.1626788510828786, dphi_k_sw: 0.008621349857386754, dphi_a_st: 0.11326320116192193, bias: -0.4259631053184803}
      inter_leg: {phi_t_st: 0.12635782991134692, phi_il: 0.13591972132362795, phi_k_st: 0.0490093659442217, phi_k_sw: -0.15282438783222224, phi_a_st: 0.17151488728202693, dphi_il: -0.3657597371852036, bias: 0.5842930654864941}
      stance_knee: {phi_k_st: -0.13036668209070773, dphi_k_st: 0.22659850754248523, bias: 0.09759156023664103}
      swing_knee: {phi_k_sw: 0.20909722771385503, dphi_k_sw: 0.10761804882789422, bias: -0.2433190801490117}
      stance_ankle: {phi_b: -0.06844538268476207, phi_k_st: -0.016464961108374747, phi_a_st: 0.15539619930742182, phi_a_sw: 0.06215548558079784, dphi_t_st: 0.04183948778830813, dphi_il: -0.0519974491551938, dphi_k_st: -0.041484100296719555, dphi_a_st: 0.011733773546741322, dphi_a_sw: 0.0018359303030948612, bias: -0.5256278080073067}
      swing_ankle: {phi_a_sw: -0.06661375943657487, dphi_a_sw: -0.12406902357699941, bias: 0.04587072363943741}
      hip_adduction: {phi_a_st: 0.3132787041785542, dphi_a_st: -0.07383334286367689, phi_roll: 0.09412027058115278, phi_yaw: -0.10344578217622873, phi_add: 0.16739968189172497, dphi_roll: 0.1847030946275715, dphi_yaw: 0.07233905252603728, dphi_add: -0.047559998961302294, bias: 0.2423498996919148}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9159071959234523, inter_leg: 0.956016475289479, stance_knee: 0.9153361339684613, swing_knee: 0.8796782730697282, stance_ankle: 1.0434567491145517, swing_ankle: 0.9892719063910674, hip_adduction: 0.9369347388959169}
    pd_gains:
      upper_body: {kp: 36.97470066610642, kd: 1.1045708135585288}
      inter_leg: {kp: 28.1375609878808, kd: 0.2506954874159037}
      stance_knee: {kp: 39.68859784595806, kd: 1.3182667329362603}
      swing_knee: {kp: 2.8090548578523733, kd: 0.0555887226193099}
      stance_ankle: {kp: 34.36349196790673, kd: 0.39624915001338346}
      swing_ankle: {kp: 6.8083286728493615, kd: 0.2774897301597143}
      hip_adduction: {kp: 15.309435056957435, kd: 1.0791207502617397}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14230166207386674, phi_a_st: -0.46372007649338864, dphi_b: -0.07265487917017531, dphi_k_st: 0.13427915998037204, dphi_k_sw: -0.010735229044916535, dphi_a_st: 0.09759576189172998, bias: -0.42725882968589707}
      inter_leg: {phi_t_st: 0.13882949366773045, phi_il: 0.14914545340202942, phi_k_st: 0.032611676694936906, phi_k_sw: -0.16875559635791051, phi_a_st: 0.19819340741298536, dphi_il: -0.38541186552314066, bias: 0.583192875585876}
      stance_knee: {phi_k_st: -0.11718875928652063, dphi_k_st: 0.22090927672921332, bias: 0.11063755655349636}
      swing_knee: {phi_k_sw: 0.2203320492852842, dphi_k_sw: 0.1147124731816491, bias: -0.23820730107472585}
      stance_ankle: {phi_b: -0.05142249074168737, phi_k_st: -0.03191170398549199, phi_a_st: 0.1460494654908064, phi_a_sw: 0.04123946254309273, dphi_t_st: 0.025418676075302515, dphi_il: -0.06282688779497848, dphi_k_st: -0.038694440049870035, dphi_a_st: 0.0184357818896154, dphi_a_sw: -7.376432475149786e-05, bias: -0.5307135687072266}
      swing_ankle: {phi_a_sw: -0.046029235707370664, dphi_a_sw: -0.1765646211591143, bias: 0.0441974922292159}
      hip_adduction: {phi_a_st: 0.31569851661292886, dphi_a_st: -0.08848994355299478, phi_roll: 0.10058923477044364, phi_yaw: -0.11048301790134671, phi_add: 0.2261357200884146, dphi_roll: 0.1753913766749923, dphi_yaw: 0.06411772131618902, dphi_add: -0.03741484871258161, bias: 0.21973101510085927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9226955882656115, inter_leg: 0.9637186531852648, stance_knee: 0.9212255123982666, swing_knee: 0.8893203884488738, stance_ankle: 1.0449449823251669, swing_ankle: 1.0225117143911548, hip_adduction: 0.9290169510644721}
    pd_gains:
      upper_body: {kp: 36.96987071826669, kd: 1.1722876947538923}
      inter_leg: {kp: 28.124558394550313, kd: 0.26724912981354065}
      stance_knee: {kp: 39.66478479452281, kd: 1.250981025391409}
      swing_knee: {kp: 2.806237607237719, kd: 0.07258472258482916}
      stance_ankle: {kp: 34.41265551846359, kd: 0.38273233138496743}
      swing_ankle: {kp: 6.803352474634272, kd: 0.29503537042976485}
      hip_adduction: {kp: 15.341537142912655, kd: 1.0667244241063392}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12863357499798614, phi_a_st: -0.4616017295755583, dphi_b: -0.06064378350665195, dphi_k_st: 0.1341585428888181, dphi_k_sw: -0.01812408365408816, dphi_a_st: 0.07909150209062889, bias: -0.42230811292742515}
      inter_leg: {phi_t_st: 0.1300714601871551, phi_il: 0.12184464086718352, phi_k_st: 0.02491292204842316, phi_k_sw: -0.16403524200750225, phi_a_st: 0.19260092754538638, dphi_il: -0.3705246821849187, bias: 0.5992651100202616}
      stance_knee: {phi_k_st: -0.13099921300518452, dphi_k_st: 0.1862024632849357, bias: 0.11928606353465473}
      swing_knee: {phi_k_sw: 0.22326056319343066, dphi_k_sw: 0.12245895978549397, bias: -0.24492285693271743}
      stance_ankle: {phi_b: -0.06105624682879206, phi_k_st: -0.014014435923710522, phi_a_st: 0.13389597297270778, phi_a_sw: 0.02796010745767392, dphi_t_st: 0.024852937507924833, dphi_il: -0.05770766692091677, dphi_k_st: -0.05748091578322018, dphi_a_st: 0.013333190088445671, dphi_a_sw: 0.005557717145358694, bias: -0.5361614347198516}
      swing_ankle: {phi_a_sw: -0.04531662610117675, dphi_a_sw: -0.16190091117216873, bias: 0.06964606854931965}
      hip_adduction: {phi_a_st: 0.31672907101710573, dphi_a_st: -0.08993925242463983, phi_roll: 0.054958307412896694, phi_yaw: -0.11545311169002635, phi_add: 0.17920374917068502, dphi_roll: 0.21851658630158352, dphi_yaw: 0.0809029993742786, dphi_add: -0.03306856929337814, bias: 0.2142418373990407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172639241712398, inter_leg: 0.958723426053653, stance_knee: 0.9059596732034612, swing_knee: 0.8812718497830201, stance_ankle: 1.0115296423080724, swing_ankle: 0.9910339253080606, hip_adduction: 0.9525613103217054}
    pd_gains:
      upper_body: {kp: 36.94083711790446, kd: 1.164893990704711}
      inter_leg: {kp: 28.16047640681913, kd: 0.25320468881412217}
      stance_knee: {kp: 39.65957155049285, kd: 1.244758740629209}
      swing_knee: {kp: 2.7985591354941373, kd: 0.059316047232828045}
      stance_ankle: {kp: 34.41122206557909, kd: 0.3892443225773018}
      swing_ankle: {kp: 6.800003414006202, kd: 0.27756609600047377}
      hip_adduction: {kp: 15.357894004786145, kd: 1.0726234931541712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1496292889395345, phi_a_st: -0.4566417443559461, dphi_b: -0.0344126032842361, dphi_k_st: 0.16726568296446798, dphi_k_sw: -0.009395894788951394, dphi_a_st: 0.046066452191031435, bias: -0.40666206709829883}
      inter_leg: {phi_t_st: 0.13173385207474242, phi_il: 0.14702290314527217, phi_k_st: 0.03323751414472498, phi_k_sw: -0.15376996457475098, phi_a_st: 0.17209923810300382, dphi_il: -0.3730460375784676, bias: 0.5688740253897535}
      stance_knee: {phi_k_st: -0.12727454102140476, dphi_k_st: 0.21948384242014615, bias: 0.12496075280607596}
      swing_knee: {phi_k_sw: 0.16832040091695163, dphi_k_sw: 0.11127209113348047, bias: -0.28528109692727005}
      stance_ankle: {phi_b: -0.060565132242227156, phi_k_st: -0.02714703963577065, phi_a_st: 0.13522030900496515, phi_a_sw: 0.04914553840284575, dphi_t_st: 0.011453939454763185, dphi_il: -0.06678143449992475, dphi_k_st: -0.022961772231693402, dphi_a_st: 0.008238736570313524, dphi_a_sw: 0.017523712404667557, bias: -0.5137716398335661}
      swing_ankle: {phi_a_sw: -0.08155205590930358, dphi_a_sw: -0.16706589814316852, bias: 0.06280134938434412}
      hip_adduction: {phi_a_st: 0.32213632004369136, dphi_a_st: -0.08280344746962304, phi_roll: 0.08426975256437208, phi_yaw: -0.10871029819075176, phi_add: 0.22183118499262236, dphi_roll: 0.21806166921122702, dphi_yaw: 0.0675982081920245, dphi_add: -0.015977821190432458, bias: 0.21194378763276178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385642762038907, inter_leg: 0.9527918173878752, stance_knee: 0.8679267775827785, swing_knee: 0.883559929600825, stance_ankle: 1.030241932024698, swing_ankle: 0.9982105397627008, hip_adduction: 0.9448953115430794}
    pd_gains:
      upper_body: {kp: 36.92383172692333, kd: 1.1116302351874574}
      inter_leg: {kp: 28.12641695026705, kd: 0.2406094014116665}
      stance_knee: {kp: 39.65697545130739, kd: 1.2901363812690634}
      swing_knee: {kp: 2.8101888615039914, kd: 0.05356123138315904}
      stance_ankle: {kp: 34.32966982046596, kd: 0.39633776937531395}
      swing_ankle: {kp: 6.806186078568189, kd: 0.2679617485010176}
      hip_adduction: {kp: 15.329629354598628, kd: 1.0772683475919456}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11303355768492256, phi_a_st: -0.455153541050715, dphi_b: -0.04609848590318397, dphi_k_st: 0.16700797941085208, dphi_k_sw: -0.0012192893876849134, dphi_a_st: 0.06810440662494491, bias: -0.4196050016744584}
      inter_leg: {phi_t_st: 0.11920767729411648, phi_il: 0.1355624476802669, phi_k_st: 0.03307660325036588, phi_k_sw: -0.16824432538417444, phi_a_st: 0.22352977628438753, dphi_il: -0.351514659985844, bias: 0.5934864864307225}
      stance_knee: {phi_k_st: -0.12257144591291869, dphi_k_st: 0.24998978501992705, bias: 0.0995460813688904}
      swing_knee: {phi_k_sw: 0.2414174178794337, dphi_k_sw: 0.12214356857676566, bias: -0.2201923870979508}
      stance_ankle: {phi_b: -0.06826493321414867, phi_k_st: -0.005351925729549655, phi_a_st: 0.16078468605805224, phi_a_sw: 0.03204084258938805, dphi_t_st: 0.027616374384905093, dphi_il: -0.07367286201901181, dphi_k_st: -0.0429336115279725, dphi_a_st: 0.014517056200139008, dphi_a_sw: 0.023111946082370945, bias: -0.5414752400869651}
      swing_ankle: {phi_a_sw: -0.04504566396367291, dphi_a_sw: -0.1688460862743354, bias: 0.06899458983222355}
      hip_adduction: {phi_a_st: 0.3038251491195463, dphi_a_st: -0.07524306413453374, phi_roll: 0.08202657171210458, phi_yaw: -0.0624469019030952, phi_add: 0.18403509643375213, dphi_roll: 0.19560884986614802, dphi_yaw: 0.06811894596735225, dphi_add: -0.014112810562650537, bias: 0.20271446285203684}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219408548836763, inter_leg: 0.9641705302409066, stance_knee: 0.9018191200563811, swing_knee: 0.8990550969133203, stance_ankle: 1.0567940365687858, swing_ankle: 1.0185036408130386, hip_adduction: 0.9456198332912921}
    pd_gains:
      upper_body: {kp: 36.94233392164591, kd: 1.1670155852924693}
      inter_leg: {kp: 28.13184813026058, kd: 0.23709779767454556}
      stance_knee: {kp: 39.6564963470863, kd: 1.3069321565311278}
      swing_knee: {kp: 2.8001977090303716, kd: 0.08010951898469912}
      stance_ankle: {kp: 34.39816826995463, kd: 0.4223147271043916}
      swing_ankle: {kp: 6.8506851105550535, kd: 0.2882740267735544}
      hip_adduction: {kp: 15.355842121740231, kd: 1.067470188312794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10583601702563712, phi_a_st: -0.463962480699836, dphi_b: -0.057803227166993904, dphi_k_st: 0.15089441151258914, dphi_k_sw: 0.0002981658504685004, dphi_a_st: 0.07165491541723588, bias: -0.4185120709136762}
      inter_leg: {phi_t_st: 0.12804435649702103, phi_il: 0.07330333431826411, phi_k_st: 0.02969908737959811, phi_k_sw: -0.14741510004369293, phi_a_st: 0.25218792939271706, dphi_il: -0.35976430528991354, bias: 0.6011466203718321}
      stance_knee: {phi_k_st: -0.13682400662880503, dphi_k_st: 0.26877195559195605, bias: 0.1029238220627728}
      swing_knee: {phi_k_sw: 0.23042467914118991, dphi_k_sw: 0.11645034989945405, bias: -0.26167062046530803}
      stance_ankle: {phi_b: -0.04911944417698758, phi_k_st: -0.01588128327593747, phi_a_st: 0.16918200409534007, phi_a_sw: 0.06148161465117256, dphi_t_st: 0.027348338765822655, dphi_il: -0.06879037871660669, dphi_k_st: -0.0739014460384674, dphi_a_st: 0.008070014590719947, dphi_a_sw: 0.009142612564157958, bias: -0.5182934407086712}
      swing_ankle: {phi_a_sw: -0.08494172069700315, dphi_a_sw: -0.11167675683092493, bias: 0.0767412437074165}
      hip_adduction: {phi_a_st: 0.3262305675288828, dphi_a_st: -0.08205205091069369, phi_roll: 0.07682453563876046, phi_yaw: -0.10723684899939193, phi_add: 0.2217152594036823, dphi_roll: 0.20686630886919966, dphi_yaw: 0.07770681783574737, dphi_add: -0.015024804377108764, bias: 0.21332357819686976}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9140315795453223, inter_leg: 0.9391479641240941, stance_knee: 0.9458396040783834, swing_knee: 0.888916341325809, stance_ankle: 1.0304734099692106, swing_ankle: 0.9936119257486576, hip_adduction: 0.9486875046357345}
    pd_gains:
      upper_body: {kp: 36.95471731151311, kd: 1.1094454122233175}
      inter_leg: {kp: 28.146969946297936, kd: 0.2619021027001642}
      stance_knee: {kp: 39.683039418085116, kd: 1.2416210997597508}
      swing_knee: {kp: 2.7907733859980146, kd: 0.05898793914811536}
      stance_ankle: {kp: 34.36933997663115, kd: 0.39406491599673066}
      swing_ankle: {kp: 6.800771277947077, kd: 0.30209977376055586}
      hip_adduction: {kp: 15.33115388817662, kd: 1.1045492542764883}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1327597498846666, phi_a_st: -0.468172460654516, dphi_b: -0.03424690919412291, dphi_k_st: 0.17326355654414033, dphi_k_sw: -0.007774184858926817, dphi_a_st: 0.06791618404519577, bias: -0.40953268262086356}
      inter_leg: {phi_t_st: 0.13838339670856897, phi_il: 0.12063646118408228, phi_k_st: 0.06446931094821227, phi_k_sw: -0.13907500623049762, phi_a_st: 0.24302322568891097, dphi_il: -0.3737228097541185, bias: 0.597626031544259}
      stance_knee: {phi_k_st: -0.10791187490457294, dphi_k_st: 0.27578984233767967, bias: 0.11798017544271609}
      swing_knee: {phi_k_sw: 0.23069571553014886, dphi_k_sw: 0.12466204528939795, bias: -0.2779624409252919}
      stance_ankle: {phi_b: -0.06133785700366176, phi_k_st: -0.02837560053542063, phi_a_st: 0.17116608547293138, phi_a_sw: 0.019448489865099047, dphi_t_st: 0.017342875715401822, dphi_il: -0.05766086934658447, dphi_k_st: -0.046162286487785004, dphi_a_st: 0.016343184602775403, dphi_a_sw: 0.008201262862174905, bias: -0.5250217515046881}
      swing_ankle: {phi_a_sw: -0.0094137522988941, dphi_a_sw: -0.12507946029054046, bias: 0.06985108647093478}
      hip_adduction: {phi_a_st: 0.3248223387201424, dphi_a_st: -0.08019511257287183, phi_roll: 0.07270875314983567, phi_yaw: -0.07623116327290129, phi_add: 0.17454927497226444, dphi_roll: 0.17235261518274453, dphi_yaw: 0.0820025765922153, dphi_add: -0.03680305868338481, bias: 0.19785205036702697}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9156808893477145, inter_leg: 0.9665709965009808, stance_knee: 0.8727217190053517, swing_knee: 0.8887093609707803, stance_ankle: 1.0793310726151784, swing_ankle: 0.9999418306977652, hip_adduction: 0.9728232647332193}
    pd_gains:
      upper_body: {kp: 36.93024896514525, kd: 1.1651805437166771}
      inter_leg: {kp: 28.136274089312067, kd: 0.2525963452629423}
      stance_knee: {kp: 39.65934932352961, kd: 1.302901091542008}
      swing_knee: {kp: 2.8177592407668013, kd: 0.07019995200554821}
      stance_ankle: {kp: 34.37730942458143, kd: 0.4217018758247527}
      swing_ankle: {kp: 6.81214225859087, kd: 0.2790990942217863}
      hip_adduction: {kp: 15.35768943008954, kd: 1.0825394353778364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12592996372495696, phi_a_st: -0.4766505695423347, dphi_b: -0.060189850829946316, dphi_k_st: 0.16533727489453207, dphi_k_sw: -0.016105465187957836, dphi_a_st: 0.0635442285298462, bias: -0.4194373521511302}
      inter_leg: {phi_t_st: 0.13551837497860825, phi_il: 0.10399036534597149, phi_k_st: 0.03548000177166006, phi_k_sw: -0.16219167698658687, phi_a_st: 0.1731166528335728, dphi_il: -0.3567383587433202, bias: 0.5760156589389487}
      stance_knee: {phi_k_st: -0.1109019392618096, dphi_k_st: 0.2158353965192326, bias: 0.13132299344253007}
      swing_knee: {phi_k_sw: 0.22368834395030954, dphi_k_sw: 0.11055332808755892, bias: -0.2469018673311968}
      stance_ankle: {phi_b: -0.05551034505675719, phi_k_st: -0.011148493221022288, phi_a_st: 0.13461437590400785, phi_a_sw: 0.03819110460350132, dphi_t_st: 0.037069576483880685, dphi_il: -0.05928529174420531, dphi_k_st: -0.0612398001992998, dphi_a_st: 0.011238790808744823, dphi_a_sw: 0.020630212225404638, bias: -0.514302920849067}
      swing_ankle: {phi_a_sw: -0.03462302802524106, dphi_a_sw: -0.16247487958890666, bias: 0.06971089586205026}
      hip_adduction: {phi_a_st: 0.31397374085424357, dphi_a_st: -0.07680070919077042, phi_roll: 0.0782161360505669, phi_yaw: -0.10404480372446552, phi_add: 0.22174863478183238, dphi_roll: 0.20758467501694328, dphi_yaw: 0.07858241934235348, dphi_add: -0.061266413710259975, bias: 0.21774276587058514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.908170503587494, inter_leg: 0.9744853465278367, stance_knee: 0.9204986774185324, swing_knee: 0.8811653938174034, stance_ankle: 1.0338931980925077, swing_ankle: 0.9981202353195379, hip_adduction: 0.9417398722397048}
    pd_gains:
      upper_body: {kp: 36.957114968720184, kd: 1.117269733601202}
      inter_leg: {kp: 28.127875316827833, kd: 0.2551564860605076}
      stance_knee: {kp: 39.69335739769276, kd: 1.2354370108497026}
      swing_knee: {kp: 2.8062145068610174, kd: 0.04991180555537445}
      stance_ankle: {kp: 34.352767693330485, kd: 0.399621276101669}
      swing_ankle: {kp: 6.81722025956352, kd: 0.2802541969285004}
      hip_adduction: {kp: 15.316143555273046, kd: 1.11319334511368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11013389919903355, phi_a_st: -0.46306435474592683, dphi_b: -0.054198566172767394, dphi_k_st: 0.14707036044656951, dphi_k_sw: -0.01958355990317266, dphi_a_st: 0.05803784539028483, bias: -0.4209911512801812}
      inter_leg: {phi_t_st: 0.1381362010408854, phi_il: 0.14174738224084968, phi_k_st: 0.03240414183462285, phi_k_sw: -0.13867228693137362, phi_a_st: 0.18892958354371925, dphi_il: -0.3743446456192209, bias: 0.5868862270653062}
      stance_knee: {phi_k_st: -0.11951939057187126, dphi_k_st: 0.21982455545671187, bias: 0.10136737151709008}
      swing_knee: {phi_k_sw: 0.23259883552782046, dphi_k_sw: 0.10875784355746745, bias: -0.2968856409310127}
      stance_ankle: {phi_b: -0.061328340294834534, phi_k_st: 0.016097558961887484, phi_a_st: 0.17783491242546923, phi_a_sw: 0.015904208733049194, dphi_t_st: 0.0442089054610112, dphi_il: -0.060729920317197046, dphi_k_st: -0.044316771334564894, dphi_a_st: 0.013482412888830739, dphi_a_sw: -0.006387914560718375, bias: -0.5303531951833461}
      swing_ankle: {phi_a_sw: -0.009012194185123197, dphi_a_sw: -0.15411186895887974, bias: 0.05759781205389223}
      hip_adduction: {phi_a_st: 0.3283750897647524, dphi_a_st: -0.08348211155937521, phi_roll: 0.045628692594194296, phi_yaw: -0.11086969393324432, phi_add: 0.17334541050346566, dphi_roll: 0.17798388402412169, dphi_yaw: 0.06676169584054573, dphi_add: -0.036607588793518706, bias: 0.20081935007868973}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385387016442129, inter_leg: 0.9563200416651606, stance_knee: 0.8982523851106351, swing_knee: 0.8839429158781333, stance_ankle: 1.0269913752503432, swing_ankle: 1.0063374944964405, hip_adduction: 0.9490849874123385}
    pd_gains:
      upper_body: {kp: 36.93714574559278, kd: 1.1720501117701199}
      inter_leg: {kp: 28.1588583812901, kd: 0.23870815121846864}
      stance_knee: {kp: 39.65887926671612, kd: 1.2915254720670364}
      swing_knee: {kp: 2.7994035357305376, kd: 0.0806851288396784}
      stance_ankle: {kp: 34.37653680736011, kd: 0.39322638041124}
      swing_ankle: {kp: 6.8046937804764625, kd: 0.27248450591125567}
      hip_adduction: {kp: 15.370279976341042, kd: 1.083736217535043}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13091631556732694, phi_a_st: -0.4629326679588976, dphi_b: -0.048358019739381475, dphi_k_st: 0.16419942345719102, dphi_k_sw: 0.007271564048917455, dphi_a_st: 0.06606363875348292, bias: -0.43094897965140366}
      inter_leg: {phi_t_st: 0.11842119208655713, phi_il: 0.13902153468707557, phi_k_st: 0.04723119669486271, phi_k_sw: -0.16168467567152925, phi_a_st: 0.2278498512752275, dphi_il: -0.34678257028308485, bias: 0.5921156335719311}
      stance_knee: {phi_k_st: -0.10802834874484911, dphi_k_st: 0.2579215715153112, bias: 0.13837974584543064}
      swing_knee: {phi_k_sw: 0.18728675403861825, dphi_k_sw: 0.12288454285878485, bias: -0.22656289310881428}
      stance_ankle: {phi_b: -0.07300593131878183, phi_k_st: -0.0032937977107297877, phi_a_st: 0.15924312772738333, phi_a_sw: 0.03040933110202525, dphi_t_st: 0.029767481975378162, dphi_il: -0.07531361331629247, dphi_k_st: -0.0420705627537834, dphi_a_st: 0.003523173090123673, dphi_a_sw: 0.020118737118465457, bias: -0.5349733080181879}
      swing_ankle: {phi_a_sw: 0.018666271971666943, dphi_a_sw: -0.14501785865902542, bias: 0.04085222097337697}
      hip_adduction: {phi_a_st: 0.3143028559189574, dphi_a_st: -0.07671810183477212, phi_roll: 0.08699105761914808, phi_yaw: -0.0629247253095448, phi_add: 0.22209092391155053, dphi_roll: 0.19337941324193098, dphi_yaw: 0.06959323478626504, dphi_add: -0.0154412737309047, bias: 0.2017891786628948}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203417672491592, inter_leg: 0.9596207451415963, stance_knee: 0.9088744428756489, swing_knee: 0.8716066524090382, stance_ankle: 1.074021514892247, swing_ankle: 1.0287608331323752, hip_adduction: 0.9489274771396017}
    pd_gains:
      upper_body: {kp: 36.94977148179593, kd: 1.1564056496670794}
      inter_leg: {kp: 28.124896281839717, kd: 0.23744889471238467}
      stance_knee: {kp: 39.69711374145883, kd: 1.3042516584535853}
      swing_knee: {kp: 2.8013045540258927, kd: 0.0585412453343985}
      stance_ankle: {kp: 34.33268682265751, kd: 0.39595495298372485}
      swing_ankle: {kp: 6.817823155761696, kd: 0.26591284336221255}
      hip_adduction: {kp: 15.304867567613492, kd: 1.0785428721903878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12606542381058178, phi_a_st: -0.47236788737056423, dphi_b: -0.04563991800624516, dphi_k_st: 0.13942484246686476, dphi_k_sw: -0.009147905281972743, dphi_a_st: 0.07771188351992171, bias: -0.3931213881414322}
      inter_leg: {phi_t_st: 0.121483514958114, phi_il: 0.10181118371893291, phi_k_st: 0.028777186800668736, phi_k_sw: -0.15433010155338273, phi_a_st: 0.15588291276636213, dphi_il: -0.3528624570791952, bias: 0.5857942560060678}
      stance_knee: {phi_k_st: -0.10632708241749246, dphi_k_st: 0.25763707802860425, bias: 0.11911400476225383}
      swing_knee: {phi_k_sw: 0.2210802792247614, dphi_k_sw: 0.11576681832209518, bias: -0.2527322439492472}
      stance_ankle: {phi_b: -0.06295800240575965, phi_k_st: -0.01571504372517619, phi_a_st: 0.1664420423336877, phi_a_sw: 0.06058035190641455, dphi_t_st: 0.03776506744172895, dphi_il: -0.0359486977404131, dphi_k_st: -0.07457457233946048, dphi_a_st: 0.015475808010514838, dphi_a_sw: 0.025686194359586034, bias: -0.5138701479770248}
      swing_ankle: {phi_a_sw: 0.012194626956511816, dphi_a_sw: -0.12459885832096974, bias: 0.03198350682546462}
      hip_adduction: {phi_a_st: 0.33834479432668285, dphi_a_st: -0.09388128083883074, phi_roll: 0.07127249227040625, phi_yaw: -0.06073070308609296, phi_add: 0.19882529939380117, dphi_roll: 0.1998853578571228, dphi_yaw: 0.05027106263264719, dphi_add: -0.04385726467760942, bias: 0.23258082658337284}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9563176775391473, inter_leg: 0.9581659693902845, stance_knee: 0.8984081418962587, swing_knee: 0.873723572709414, stance_ankle: 1.0551386221435788, swing_ankle: 1.005392416216022, hip_adduction: 0.9454134195118087}
    pd_gains:
      upper_body: {kp: 36.962150628202906, kd: 1.1711522865117656}
      inter_leg: {kp: 28.138309343246906, kd: 0.2309423586536661}
      stance_knee: {kp: 39.661878140086536, kd: 1.312343384875358}
      swing_knee: {kp: 2.800404956813915, kd: 0.06719015333725885}
      stance_ankle: {kp: 34.39696618231273, kd: 0.4152972159029354}
      swing_ankle: {kp: 6.846689433314236, kd: 0.28041567432105896}
      hip_adduction: {kp: 15.311935690641462, kd: 1.0803998080442752}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1396763361800456, phi_a_st: -0.42834920011131555, dphi_b: -0.053340372716297574, dphi_k_st: 0.1192278571727682, dphi_k_sw: -0.019745014294587648, dphi_a_st: 0.11005382192218925, bias: -0.4146553004499343}
      inter_leg: {phi_t_st: 0.10632540964322604, phi_il: 0.09826155324424478, phi_k_st: 0.021679881293725646, phi_k_sw: -0.16771975314779447, phi_a_st: 0.15071090940625656, dphi_il: -0.3690948410944, bias: 0.5940621219014327}
      stance_knee: {phi_k_st: -0.12588454262552637, dphi_k_st: 0.21861442934444783, bias: 0.12999028270925192}
      swing_knee: {phi_k_sw: 0.21311972904311494, dphi_k_sw: 0.10769516915830421, bias: -0.24492661308587366}
      stance_ankle: {phi_b: -0.05949501765053079, phi_k_st: 0.0006516616724691533, phi_a_st: 0.1740923915849822, phi_a_sw: 0.011670267919564145, dphi_t_st: 0.03851905953959402, dphi_il: -0.040718593275360364, dphi_k_st: -0.036568469045059504, dphi_a_st: 0.010884417194635494, dphi_a_sw: 0.0003665211413193942, bias: -0.5181531076737428}
      swing_ankle: {phi_a_sw: -0.06750612068222239, dphi_a_sw: -0.14239477985369445, bias: 0.04618579381009119}
      hip_adduction: {phi_a_st: 0.309258094427486, dphi_a_st: -0.0780102523109087, phi_roll: 0.05504860513709278, phi_yaw: -0.10781288972813041, phi_add: 0.2003977092570965, dphi_roll: 0.1992747060849423, dphi_yaw: 0.057044397834865285, dphi_add: -0.06565303414752802, bias: 0.2098578053182679}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353264480114714, inter_leg: 0.9740723828342001, stance_knee: 0.9047133509330277, swing_knee: 0.8793250181264506, stance_ankle: 1.0479412222107987, swing_ankle: 1.0103700558581261, hip_adduction: 0.9505815503351815}
    pd_gains:
      upper_body: {kp: 36.94032866459248, kd: 1.1703594634270238}
      inter_leg: {kp: 28.11847905457189, kd: 0.2718491001442175}
      stance_knee: {kp: 39.67144193591141, kd: 1.3017741740590751}
      swing_knee: {kp: 2.807227806624934, kd: 0.06343774694422467}
      stance_ankle: {kp: 34.400363473813165, kd: 0.37317467311514047}
      swing_ankle: {kp: 6.79053097411084, kd: 0.2843953004781949}
      hip_adduction: {kp: 15.38109401534249, kd: 1.085325130959102}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1462755787069693, phi_a_st: -0.4251403379538302, dphi_b: -0.04815639119998511, dphi_k_st: 0.16012165033988957, dphi_k_sw: -0.003076974362765697, dphi_a_st: 0.08161894461653707, bias: -0.39894590049309436}
      inter_leg: {phi_t_st: 0.12091885703237575, phi_il: 0.13456156737474592, phi_k_st: 0.0254590405788198, phi_k_sw: -0.15853451742337907, phi_a_st: 0.1904418820998971, dphi_il: -0.37608530602526324, bias: 0.5924340733500292}
      stance_knee: {phi_k_st: -0.12114286292292953, dphi_k_st: 0.21293639684735544, bias: 0.12044004813732764}
      swing_knee: {phi_k_sw: 0.21673465546267007, dphi_k_sw: 0.12453898688414314, bias: -0.24164642856241397}
      stance_ankle: {phi_b: -0.062044654507278994, phi_k_st: -0.0049464327304960636, phi_a_st: 0.1736260099963186, phi_a_sw: 0.04983317714616028, dphi_t_st: 0.003836909789622102, dphi_il: -0.07444029682701167, dphi_k_st: -0.053618894170991534, dphi_a_st: 0.03451118064676128, dphi_a_sw: 0.006579962610808502, bias: -0.5303941926472245}
      swing_ankle: {phi_a_sw: 0.010389517608099575, dphi_a_sw: -0.14018502997400517, bias: 0.05041371994649835}
      hip_adduction: {phi_a_st: 0.30795732914064655, dphi_a_st: -0.08012040008272255, phi_roll: 0.07591649532179671, phi_yaw: -0.07217987314387357, phi_add: 0.2082796959463122, dphi_roll: 0.18788664117726495, dphi_yaw: 0.05130141633512013, dphi_add: -0.04708741394078754, bias: 0.1786555100990818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9284109221811545, inter_leg: 0.9648304112951208, stance_knee: 0.8424732069296584, swing_knee: 0.8637845323411171, stance_ankle: 1.0449151696554526, swing_ankle: 1.008074379685638, hip_adduction: 0.9293307102078281}
    pd_gains:
      upper_body: {kp: 36.919136942203224, kd: 1.0986121473656125}
      inter_leg: {kp: 28.13562255136912, kd: 0.2810245085943356}
      stance_knee: {kp: 39.678180597766755, kd: 1.288732739226834}
      swing_knee: {kp: 2.7932032925765333, kd: 0.08116671040876139}
      stance_ankle: {kp: 34.351639640882965, kd: 0.39489685296588134}
      swing_ankle: {kp: 6.803296874028847, kd: 0.32478911591606585}
      hip_adduction: {kp: 15.33132058699389, kd: 1.0821228216809404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.146440526323447, phi_a_st: -0.4227852818442752, dphi_b: -0.05830635283112538, dphi_k_st: 0.1336795859310437, dphi_k_sw: -0.011411060733061655, dphi_a_st: 0.04002338067455461, bias: -0.42122054946705995}
      inter_leg: {phi_t_st: 0.09450200591721439, phi_il: 0.1422940955073844, phi_k_st: 0.025025254640765795, phi_k_sw: -0.14172766503583709, phi_a_st: 0.175528145140358, dphi_il: -0.3804377773642267, bias: 0.573943487537659}
      stance_knee: {phi_k_st: -0.11874277696568439, dphi_k_st: 0.20805532408976612, bias: 0.12895420424901016}
      swing_knee: {phi_k_sw: 0.23173565949084468, dphi_k_sw: 0.09971240620326156, bias: -0.2371627465437564}
      stance_ankle: {phi_b: -0.06136815773336569, phi_k_st: -0.0075721178776488604, phi_a_st: 0.1802915745266466, phi_a_sw: 0.032614723327538196, dphi_t_st: -0.01345514669698636, dphi_il: -0.07854197548446792, dphi_k_st: -0.04028114039420369, dphi_a_st: 0.026559117452701102, dphi_a_sw: -0.0006685919430362923, bias: -0.5315361411214392}
      swing_ankle: {phi_a_sw: -0.035074387657328204, dphi_a_sw: -0.17517070093752715, bias: 0.057363251876425436}
      hip_adduction: {phi_a_st: 0.3009105571384309, dphi_a_st: -0.08649564602639852, phi_roll: 0.08019642021267485, phi_yaw: -0.08851684927305171, phi_add: 0.20777963485004414, dphi_roll: 0.17238725625669074, dphi_yaw: 0.05837981721292073, dphi_add: -0.07325398446561829, bias: 0.18303922993511645}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9613736395555029, inter_leg: 0.9600727895336255, stance_knee: 0.8992529588173456, swing_knee: 0.8755064061990637, stance_ankle: 1.0713742569252707, swing_ankle: 1.0250949368054447, hip_adduction: 0.9727146387666483}
    pd_gains:
      upper_body: {kp: 36.93432744248485, kd: 1.1601624592805893}
      inter_leg: {kp: 28.142532284656976, kd: 0.2483129958998019}
      stance_knee: {kp: 39.69781211938157, kd: 1.303017351623662}
      swing_knee: {kp: 2.8218818298304296, kd: 0.061693482051252996}
      stance_ankle: {kp: 34.35841952567424, kd: 0.39216673983237593}
      swing_ankle: {kp: 6.792642939801703, kd: 0.2740026282473514}
      hip_adduction: {kp: 15.383082784934478, kd: 1.0843911444058465}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1430284958109664, phi_a_st: -0.42452871816998966, dphi_b: -0.046992313103750655, dphi_k_st: 0.14106615296465305, dphi_k_sw: -0.01864941748286647, dphi_a_st: 0.06595121774829249, bias: -0.42112990225327834}
      inter_leg: {phi_t_st: 0.10583424473841566, phi_il: 0.1566838555592532, phi_k_st: 0.02382434212888814, phi_k_sw: -0.1616838830671987, phi_a_st: 0.17329795407391285, dphi_il: -0.3643276702092275, bias: 0.5893215388418329}
      stance_knee: {phi_k_st: -0.12021992892895095, dphi_k_st: 0.23488798834048347, bias: 0.13364984354304033}
      swing_knee: {phi_k_sw: 0.22756727258180134, dphi_k_sw: 0.1162555083254637, bias: -0.23739543690890783}
      stance_ankle: {phi_b: -0.049837531176735186, phi_k_st: -0.010768400738124463, phi_a_st: 0.18178276051137535, phi_a_sw: 0.045930946275196394, dphi_t_st: 0.030773736119224803, dphi_il: -0.048211638517673315, dphi_k_st: -0.054538122048239414, dphi_a_st: 0.012189768523392718, dphi_a_sw: 0.022736992543355334, bias: -0.5261902558942201}
      swing_ankle: {phi_a_sw: -0.03580391731372736, dphi_a_sw: -0.17115553371755748, bias: 0.04262329769832841}
      hip_adduction: {phi_a_st: 0.31138644971838747, dphi_a_st: -0.066052670528033, phi_roll: 0.07471388314270264, phi_yaw: -0.08275683852081879, phi_add: 0.19175588772553315, dphi_roll: 0.18421736230699173, dphi_yaw: 0.055451970997639675, dphi_add: -0.06431664512128814, bias: 0.2145937264257689}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253714039075814, inter_leg: 0.9472271729873105, stance_knee: 0.898524421960626, swing_knee: 0.8920820539997935, stance_ankle: 1.07569685543866, swing_ankle: 1.0027934744825582, hip_adduction: 0.9467424323670494}
    pd_gains:
      upper_body: {kp: 36.94344979512002, kd: 1.1681281453585062}
      inter_leg: {kp: 28.120652286557053, kd: 0.26116766016287185}
      stance_knee: {kp: 39.66373622743442, kd: 1.2958577452082627}
      swing_knee: {kp: 2.797558600509315, kd: 0.054799006554790655}
      stance_ankle: {kp: 34.405612661962145, kd: 0.37878280707389905}
      swing_ankle: {kp: 6.799592246306606, kd: 0.287051630807261}
      hip_adduction: {kp: 15.339413462128144, kd: 1.0685166841689544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16197567119476522, phi_a_st: -0.4589895059543892, dphi_b: -0.06509136645551329, dphi_k_st: 0.13374572572085974, dphi_k_sw: -9.304879353066054e-05, dphi_a_st: 0.0705816944410438, bias: -0.42191187637800426}
      inter_leg: {phi_t_st: 0.12658538805694797, phi_il: 0.10274646701391385, phi_k_st: 0.01479357489184624, phi_k_sw: -0.15061112525000364, phi_a_st: 0.23481939275077546, dphi_il: -0.3954346635467638, bias: 0.5831966136618978}
      stance_knee: {phi_k_st: -0.11568808621672326, dphi_k_st: 0.2377218736713335, bias: 0.12455418444137197}
      swing_knee: {phi_k_sw: 0.221201244573566, dphi_k_sw: 0.1174663399178476, bias: -0.23981992595450935}
      stance_ankle: {phi_b: -0.058206609102536375, phi_k_st: -0.01919340166116038, phi_a_st: 0.15141100606190883, phi_a_sw: 0.0436278989905158, dphi_t_st: 0.034137388984599545, dphi_il: -0.049824934688857014, dphi_k_st: -0.046164279925910046, dphi_a_st: 0.011480633557808586, dphi_a_sw: 0.004822705268270243, bias: -0.5229772216291949}
      swing_ankle: {phi_a_sw: 0.0004762300762531993, dphi_a_sw: -0.16083199257614902, bias: 0.08733432350253523}
      hip_adduction: {phi_a_st: 0.3083139412913678, dphi_a_st: -0.08145045506428196, phi_roll: 0.09483235813606791, phi_yaw: -0.09359436243248638, phi_add: 0.2290791302570344, dphi_roll: 0.20581509112315316, dphi_yaw: 0.04944331066253645, dphi_add: -0.031810377514150896, bias: 0.21734980578225893}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222086535245638, inter_leg: 0.9565216354737426, stance_knee: 0.8471084985192893, swing_knee: 0.9125417788925112, stance_ankle: 1.044090612902154, swing_ankle: 0.9891413294389989, hip_adduction: 0.9261855351844065}
    pd_gains:
      upper_body: {kp: 36.919484886906396, kd: 1.1008152846970645}
      inter_leg: {kp: 28.141556988590718, kd: 0.23525588779388956}
      stance_knee: {kp: 39.685912978314356, kd: 1.2851835494586692}
      swing_knee: {kp: 2.7936935363504136, kd: 0.08741265926337947}
      stance_ankle: {kp: 34.34491685689692, kd: 0.3876191019121835}
      swing_ankle: {kp: 6.820360553800574, kd: 0.32304029503825815}
      hip_adduction: {kp: 15.334957564925444, kd: 1.0870168390137027}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1569650606247612, phi_a_st: -0.4694250789620208, dphi_b: -0.06162944099411318, dphi_k_st: 0.12482319665193944, dphi_k_sw: -0.004336864893581839, dphi_a_st: 0.07718094955963636, bias: -0.40725912405649717}
      inter_leg: {phi_t_st: 0.09172475218245604, phi_il: 0.11904089238494148, phi_k_st: 0.034179363791049626, phi_k_sw: -0.17931438829333757, phi_a_st: 0.24600969192359867, dphi_il: -0.3759567476618047, bias: 0.5951813248656788}
      stance_knee: {phi_k_st: -0.1317003474076816, dphi_k_st: 0.2100733645975182, bias: 0.09945626102953592}
      swing_knee: {phi_k_sw: 0.2396034660868184, dphi_k_sw: 0.1297178727368128, bias: -0.2398551518167697}
      stance_ankle: {phi_b: -0.07452369670377607, phi_k_st: -0.005922099266901673, phi_a_st: 0.17244520273152003, phi_a_sw: 0.0635204953218969, dphi_t_st: 0.026851019972379153, dphi_il: -0.07648543490464302, dphi_k_st: -0.034407469803906035, dphi_a_st: 0.04018257635088632, dphi_a_sw: 0.023638368425341765, bias: -0.48202847841424096}
      swing_ankle: {phi_a_sw: -0.03768221478582779, dphi_a_sw: -0.16729224050565353, bias: 0.06684303809005497}
      hip_adduction: {phi_a_st: 0.31928708296532204, dphi_a_st: -0.09333165622000947, phi_roll: 0.07394643626385661, phi_yaw: -0.09095998792451943, phi_add: 0.18768596539130802, dphi_roll: 0.21240544489190205, dphi_yaw: 0.04725970384986578, dphi_add: -0.08029779004217495, bias: 0.2322984140400902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9213581885222, inter_leg: 0.9406851000595805, stance_knee: 0.9104298797592899, swing_knee: 0.8787577975182049, stance_ankle: 1.0610985651865386, swing_ankle: 1.012156048974254, hip_adduction: 0.9414958339471639}
    pd_gains:
      upper_body: {kp: 36.945116758557496, kd: 1.094447769895404}
      inter_leg: {kp: 28.129652767173553, kd: 0.25730421869278935}
      stance_knee: {kp: 39.68566976444482, kd: 1.2385207689107212}
      swing_knee: {kp: 2.8137872775684536, kd: 0.058314138015168056}
      stance_ankle: {kp: 34.36911606967194, kd: 0.422094443843407}
      swing_ankle: {kp: 6.781999264480553, kd: 0.27771029402617137}
      hip_adduction: {kp: 15.377872942622188, kd: 1.083527627805041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12270110931738618, phi_a_st: -0.46301386095503944, dphi_b: -0.04298426423100884, dphi_k_st: 0.1501418916985151, dphi_k_sw: -0.002051371423737605, dphi_a_st: 0.0742347712055846, bias: -0.42501971429751656}
      inter_leg: {phi_t_st: 0.11546939347713402, phi_il: 0.12073834515048613, phi_k_st: 0.04318569586983672, phi_k_sw: -0.119638557482286, phi_a_st: 0.2487122603177772, dphi_il: -0.3863682612921938, bias: 0.5844465843750023}
      stance_knee: {phi_k_st: -0.13182114748622045, dphi_k_st: 0.2453116078930402, bias: 0.1256819012758625}
      swing_knee: {phi_k_sw: 0.22767311780426805, dphi_k_sw: 0.11032592921805293, bias: -0.3014833363890466}
      stance_ankle: {phi_b: -0.04764538819473151, phi_k_st: -0.003941773614075862, phi_a_st: 0.1585383147692753, phi_a_sw: 0.02163394219115887, dphi_t_st: 0.022318411986354064, dphi_il: -0.059619890131418066, dphi_k_st: -0.05369263884287543, dphi_a_st: 0.0358870044903043, dphi_a_sw: -0.0057347501344608785, bias: -0.5153067918238772}
      swing_ankle: {phi_a_sw: 0.012079291520581703, dphi_a_sw: -0.13710467578742164, bias: 0.03456481037942703}
      hip_adduction: {phi_a_st: 0.3158231420121357, dphi_a_st: -0.025038289384508892, phi_roll: 0.058369713879917455, phi_yaw: -0.07006000659139126, phi_add: 0.18730877633711268, dphi_roll: 0.20132899122416162, dphi_yaw: 0.04408984224023701, dphi_add: -0.020167767770828064, bias: 0.22015993894734837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9502114222248961, inter_leg: 0.9609711534848862, stance_knee: 0.9005492634037446, swing_knee: 0.8871588135149053, stance_ankle: 1.0306071397701095, swing_ankle: 0.9934400104540864, hip_adduction: 0.9413193281340271}
    pd_gains:
      upper_body: {kp: 36.943557589225016, kd: 1.107517899392701}
      inter_leg: {kp: 28.13303186647636, kd: 0.22811373573857047}
      stance_knee: {kp: 39.685901272345696, kd: 1.3020007635391193}
      swing_knee: {kp: 2.7999054851121254, kd: 0.04633814546249574}
      stance_ankle: {kp: 34.37215652029795, kd: 0.39977924603464166}
      swing_ankle: {kp: 6.8548959341053175, kd: 0.31009423254252155}
      hip_adduction: {kp: 15.373520800063046, kd: 1.089633969320787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13934376861172096, phi_a_st: -0.4520655067945807, dphi_b: -0.038911325334835004, dphi_k_st: 0.14832178520579042, dphi_k_sw: -0.0014146377054302297, dphi_a_st: 0.07360868315981806, bias: -0.42025253983389965}
      inter_leg: {phi_t_st: 0.11012860257385153, phi_il: 0.12442804594728725, phi_k_st: 0.029640135510546808, phi_k_sw: -0.16588793061505247, phi_a_st: 0.22335589557373908, dphi_il: -0.35773456140005355, bias: 0.5920671087533119}
      stance_knee: {phi_k_st: -0.1221674141070172, dphi_k_st: 0.2483480534166471, bias: 0.09446268834189238}
      swing_knee: {phi_k_sw: 0.17183565925084046, dphi_k_sw: 0.11840980343038193, bias: -0.2450076463038125}
      stance_ankle: {phi_b: -0.05910809885763725, phi_k_st: -0.013983895963741836, phi_a_st: 0.15793929129274092, phi_a_sw: 0.030645704919561433, dphi_t_st: 0.033923662387558305, dphi_il: -0.05802573519475362, dphi_k_st: -0.07186843490796603, dphi_a_st: 0.012996408200251944, dphi_a_sw: -0.002079713949272775, bias: -0.5373488850169088}
      swing_ankle: {phi_a_sw: 0.0030168023680807766, dphi_a_sw: -0.14801820860855355, bias: 0.06159696119895693}
      hip_adduction: {phi_a_st: 0.3182256314990664, dphi_a_st: -0.08434928121077495, phi_roll: 0.0751584594863191, phi_yaw: -0.06339472473777527, phi_add: 0.1986637561147695, dphi_roll: 0.19771775654591292, dphi_yaw: 0.06685943589352873, dphi_add: -0.04885052853048237, bias: 0.20510077269550928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9117648139226272, inter_leg: 0.9246881996316563, stance_knee: 0.8971380335926521, swing_knee: 0.8801292784818318, stance_ankle: 1.060954321498296, swing_ankle: 1.0025061351886428, hip_adduction: 0.951709232842002}
    pd_gains:
      upper_body: {kp: 36.95137198436055, kd: 1.0927103798055897}
      inter_leg: {kp: 28.154328401945584, kd: 0.22584085650866806}
      stance_knee: {kp: 39.69628234671767, kd: 1.2569600838589332}
      swing_knee: {kp: 2.813896136695363, kd: 0.07385887865623418}
      stance_ankle: {kp: 34.34712273544861, kd: 0.42553846889585845}
      swing_ankle: {kp: 6.835281421672024, kd: 0.27631830784851485}
      hip_adduction: {kp: 15.352427241257491, kd: 1.0825826703987762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12591464171288919, phi_a_st: -0.46975211994326943, dphi_b: -0.04448335991763286, dphi_k_st: 0.14870912568122255, dphi_k_sw: -0.0041301857259800085, dphi_a_st: 0.08252419387939242, bias: -0.42487386712349745}
      inter_leg: {phi_t_st: 0.12608261790420425, phi_il: 0.1136088556860972, phi_k_st: 0.05469423288911352, phi_k_sw: -0.1738439003357054, phi_a_st: 0.2424479152601226, dphi_il: -0.36427969007522254, bias: 0.603407258623566}
      stance_knee: {phi_k_st: -0.12069155665975417, dphi_k_st: 0.20313528354956667, bias: 0.10600019028746586}
      swing_knee: {phi_k_sw: 0.2144438428587993, dphi_k_sw: 0.10913737965124486, bias: -0.23753189114663179}
      stance_ankle: {phi_b: -0.04011535392371775, phi_k_st: -0.01631101736888072, phi_a_st: 0.14537539184270476, phi_a_sw: 0.014284418772207635, dphi_t_st: 0.02097603206412217, dphi_il: -0.05019812321509856, dphi_k_st: -0.03457727927596186, dphi_a_st: 0.009978776459222783, dphi_a_sw: 0.013529096712284689, bias: -0.5353588701115727}
      swing_ankle: {phi_a_sw: -0.010317699250388047, dphi_a_sw: -0.1263155498826119, bias: 0.03252262451643411}
      hip_adduction: {phi_a_st: 0.2931808504637903, dphi_a_st: -0.029036728356500313, phi_roll: 0.05417252484188648, phi_yaw: -0.0739844470445887, phi_add: 0.1950537177231351, dphi_roll: 0.18766434804818, dphi_yaw: 0.04918046654076707, dphi_add: -0.024754101609159848, bias: 0.22896305272115053}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9266974493499301, inter_leg: 0.951557026321672, stance_knee: 0.9198556577959566, swing_knee: 0.8730331403972919, stance_ankle: 1.0605553494851183, swing_ankle: 1.0048986386537346, hip_adduction: 0.946405513845354}
    pd_gains:
      upper_body: {kp: 36.92903798781197, kd: 1.1649750440203677}
      inter_leg: {kp: 28.136299419444896, kd: 0.23644355451667845}
      stance_knee: {kp: 39.6864347870848, kd: 1.2350055510652647}
      swing_knee: {kp: 2.81221953424739, kd: 0.0652153670391452}
      stance_ankle: {kp: 34.39935534633291, kd: 0.41102792475426564}
      swing_ankle: {kp: 6.798778682325806, kd: 0.28940864634094643}
      hip_adduction: {kp: 15.363606848852948, kd: 1.112555790646463}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1462586560730329, phi_a_st: -0.47729908645902575, dphi_b: -0.040103361096542625, dphi_k_st: 0.15981541571603142, dphi_k_sw: -0.00026279669844022843, dphi_a_st: 0.10726180628044285, bias: -0.43083239335551704}
      inter_leg: {phi_t_st: 0.13114243500294223, phi_il: 0.14059546368219353, phi_k_st: 0.04610252419666401, phi_k_sw: -0.1460434716025951, phi_a_st: 0.2474699375267917, dphi_il: -0.36972571031043794, bias: 0.5893753142907467}
      stance_knee: {phi_k_st: -0.13076130745407832, dphi_k_st: 0.2241595441427676, bias: 0.09999437447113041}
      swing_knee: {phi_k_sw: 0.2106739768302939, dphi_k_sw: 0.10961964513526065, bias: -0.26083072634185567}
      stance_ankle: {phi_b: -0.049828851088650976, phi_k_st: 0.022602934943220635, phi_a_st: 0.15543135481350664, phi_a_sw: 0.02653912525716609, dphi_t_st: 0.04333881078093109, dphi_il: -0.06461626675412607, dphi_k_st: -0.03950691239913115, dphi_a_st: 0.009090281014615008, dphi_a_sw: 0.006430677001204522, bias: -0.5197238641376786}
      swing_ankle: {phi_a_sw: -0.06327372568440803, dphi_a_sw: -0.1667727528604506, bias: 0.06469779956842411}
      hip_adduction: {phi_a_st: 0.32506361062312117, dphi_a_st: -0.0698992285755489, phi_roll: 0.05824633115395677, phi_yaw: -0.09306592819364949, phi_add: 0.17061966049860147, dphi_roll: 0.21697628875322555, dphi_yaw: 0.08170422097602406, dphi_add: -0.038587797527902264, bias: 0.21225481514789943}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9284940204539214, inter_leg: 0.9572764075885315, stance_knee: 0.9069341883457874, swing_knee: 0.8854547257748648, stance_ankle: 1.069175700331166, swing_ankle: 0.9966518090321651, hip_adduction: 0.9449271387081724}
    pd_gains:
      upper_body: {kp: 36.97309861583417, kd: 1.1025605921400687}
      inter_leg: {kp: 28.140763467101863, kd: 0.25270512942797724}
      stance_knee: {kp: 39.686857611824436, kd: 1.2541891311220168}
      swing_knee: {kp: 2.793079978832526, kd: 0.06175067193361757}
      stance_ankle: {kp: 34.348403938755446, kd: 0.40390645398188996}
      swing_ankle: {kp: 6.803822665695299, kd: 0.2969378321694957}
      hip_adduction: {kp: 15.368895180376366, kd: 1.0849292762773792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1363732915155064, phi_a_st: -0.45786281948586305, dphi_b: -0.07347026375573185, dphi_k_st: 0.1281337069016738, dphi_k_sw: 0.00272845973871371, dphi_a_st: 0.055968080922050335, bias: -0.4152492315432827}
      inter_leg: {phi_t_st: 0.11988098789427744, phi_il: 0.127785906463606, phi_k_st: 0.029056133015611635, phi_k_sw: -0.16217687009874254, phi_a_st: 0.22183386422418028, dphi_il: -0.3804116862785962, bias: 0.5958747832646932}
      stance_knee: {phi_k_st: -0.12006578317275038, dphi_k_st: 0.23389698610331972, bias: 0.10380932133294195}
      swing_knee: {phi_k_sw: 0.22108808614625008, dphi_k_sw: 0.10950645874585416, bias: -0.2913454228293027}
      stance_ankle: {phi_b: -0.0809042210035381, phi_k_st: -0.019914176628649468, phi_a_st: 0.14428132354494716, phi_a_sw: 0.05019469896416142, dphi_t_st: 0.026677110119820158, dphi_il: -0.06493187021753642, dphi_k_st: -0.04990220090133159, dphi_a_st: 0.007210245090043234, dphi_a_sw: -0.0077924508159462605, bias: -0.5289476820870712}
      swing_ankle: {phi_a_sw: -0.054954095877261154, dphi_a_sw: -0.1693580659988779, bias: 0.05643337782040656}
      hip_adduction: {phi_a_st: 0.32181903133401085, dphi_a_st: -0.08867973921304215, phi_roll: 0.061225552434928554, phi_yaw: -0.10541446641459747, phi_add: 0.1755731162312129, dphi_roll: 0.18667595053281993, dphi_yaw: 0.07309840714675073, dphi_add: -0.018285603376170703, bias: 0.20335529572780348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390935050558227, inter_leg: 0.9698955415400908, stance_knee: 0.9109798811087846, swing_knee: 0.8880629086992906, stance_ankle: 1.0366115385846333, swing_ankle: 1.002708815633377, hip_adduction: 0.969842719991243}
    pd_gains:
      upper_body: {kp: 36.93172306575966, kd: 1.1689077971082458}
      inter_leg: {kp: 28.143842087911217, kd: 0.2683954461422615}
      stance_knee: {kp: 39.61893461478968, kd: 1.2985770263069945}
      swing_knee: {kp: 2.7987104746627063, kd: 0.07037272119777563}
      stance_ankle: {kp: 34.34242130548146, kd: 0.42129104721294686}
      swing_ankle: {kp: 6.793254489226236, kd: 0.2751032173949101}
      hip_adduction: {kp: 15.307366422656598, kd: 1.079297260147297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.16136588092128581, phi_a_st: -0.42920350580465905, dphi_b: -0.028782530732197862, dphi_k_st: 0.16451988832987477, dphi_k_sw: -0.01041364301025936, dphi_a_st: 0.08641511770147503, bias: -0.41823482299825476}
      inter_leg: {phi_t_st: 0.1299797710807066, phi_il: 0.15127181328363343, phi_k_st: 0.06308391725850751, phi_k_sw: -0.12581932418755612, phi_a_st: 0.23421840917623432, dphi_il: -0.3494994487671633, bias: 0.5878406126949202}
      stance_knee: {phi_k_st: -0.12274973278538552, dphi_k_st: 0.22860653804420722, bias: 0.11756607058546047}
      swing_knee: {phi_k_sw: 0.2232384572263419, dphi_k_sw: 0.12712742885608547, bias: -0.212909315821139}
      stance_ankle: {phi_b: -0.07283841586496864, phi_k_st: -0.010971497649750458, phi_a_st: 0.16137741943317038, phi_a_sw: 0.05133445525787635, dphi_t_st: 0.01832983275368992, dphi_il: -0.07438933400731826, dphi_k_st: -0.05623538584198325, dphi_a_st: 0.039104650756635106, dphi_a_sw: 0.02043224562941113, bias: -0.5174557700777727}
      swing_ankle: {phi_a_sw: -0.03069261149433888, dphi_a_sw: -0.16061588302817179, bias: 0.07725996179982843}
      hip_adduction: {phi_a_st: 0.3068847853761533, dphi_a_st: -0.08589449260127088, phi_roll: 0.09902863189430988, phi_yaw: -0.07070512367711289, phi_add: 0.20894767964319627, dphi_roll: 0.18717883443545685, dphi_yaw: 0.07083038632413091, dphi_add: -0.019780712580854492, bias: 0.21237110775388374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338191763975868, inter_leg: 0.9667993269344768, stance_knee: 0.9087742401582052, swing_knee: 0.8856846735548857, stance_ankle: 1.0637163938363752, swing_ankle: 0.9852814538873148, hip_adduction: 0.9760761357848965}
    pd_gains:
      upper_body: {kp: 36.950770217594425, kd: 1.1677094194520883}
      inter_leg: {kp: 28.150360809611044, kd: 0.23098739423438422}
      stance_knee: {kp: 39.68093945553331, kd: 1.321068139037946}
      swing_knee: {kp: 2.8101313477337553, kd: 0.07124791466909439}
      stance_ankle: {kp: 34.32868186717154, kd: 0.4042350942817986}
      swing_ankle: {kp: 6.809554850743032, kd: 0.2783378475547742}
      hip_adduction: {kp: 15.366470405534573, kd: 1.1089494416500885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13167320041264094, phi_a_st: -0.4172581928146471, dphi_b: -0.03252992295797639, dphi_k_st: 0.1508504194156197, dphi_k_sw: 0.0035579223627678278, dphi_a_st: 0.08334168336066204, bias: -0.40843385087544126}
      inter_leg: {phi_t_st: 0.1292464312981619, phi_il: 0.14986712492478707, phi_k_st: 0.030088771298390726, phi_k_sw: -0.14594995348060152, phi_a_st: 0.2521707195718029, dphi_il: -0.3721605726294209, bias: 0.5894250287750741}
      stance_knee: {phi_k_st: -0.1279927257881628, dphi_k_st: 0.23150779237273122, bias: 0.12278054226993199}
      swing_knee: {phi_k_sw: 0.21588865721959363, dphi_k_sw: 0.11266962528161273, bias: -0.26290513021421014}
      stance_ankle: {phi_b: -0.06509054930158444, phi_k_st: -0.02453722054362147, phi_a_st: 0.1279732235840031, phi_a_sw: 0.02500240527681238, dphi_t_st: 0.021080374585130107, dphi_il: -0.04610878488052022, dphi_k_st: -0.06808912175038487, dphi_a_st: 0.02011116784976299, dphi_a_sw: 0.018090050559140647, bias: -0.5132907811153199}
      swing_ankle: {phi_a_sw: 0.013281817142103802, dphi_a_sw: -0.16410798143204836, bias: 0.06814630883829764}
      hip_adduction: {phi_a_st: 0.3247647451472922, dphi_a_st: -0.07745322892586153, phi_roll: 0.06330436969589487, phi_yaw: -0.06016849909650764, phi_add: 0.2197489740238931, dphi_roll: 0.21992354256325236, dphi_yaw: 0.06651392265923911, dphi_add: -0.03700819062273468, bias: 0.21648510031225027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9443633707365294, inter_leg: 0.9657688782449487, stance_knee: 0.90483838770815, swing_knee: 0.8895482517024914, stance_ankle: 1.0536948571908016, swing_ankle: 1.0093651033664477, hip_adduction: 0.9725556899455072}
    pd_gains:
      upper_body: {kp: 36.941817927500395, kd: 1.1665238757185612}
      inter_leg: {kp: 28.149736080398565, kd: 0.275064069753049}
      stance_knee: {kp: 39.67027027853425, kd: 1.2967502286876083}
      swing_knee: {kp: 2.8049833047247192, kd: 0.04896974166405533}
      stance_ankle: {kp: 34.327972829301935, kd: 0.39914641186137806}
      swing_ankle: {kp: 6.812106745351579, kd: 0.3130114073378977}
      hip_adduction: {kp: 15.300622094956518, kd: 1.0802972654501926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13781754951100095, phi_a_st: -0.46046302351152474, dphi_b: -0.04108203411687165, dphi_k_st: 0.1485144772087214, dphi_k_sw: -0.00863401925159439, dphi_a_st: 0.058089583022307795, bias: -0.4059968918828539}
      inter_leg: {phi_t_st: 0.131373486814703, phi_il: 0.1622684552339006, phi_k_st: 0.03227156496438164, phi_k_sw: -0.13730960852453133, phi_a_st: 0.22779694242032192, dphi_il: -0.3737589286231382, bias: 0.5998131074866665}
      stance_knee: {phi_k_st: -0.10709539165201018, dphi_k_st: 0.2536795913389722, bias: 0.13364905057082882}
      swing_knee: {phi_k_sw: 0.21839896432766984, dphi_k_sw: 0.10381597353711997, bias: -0.2366807879306407}
      stance_ankle: {phi_b: -0.05422481426942241, phi_k_st: -0.020066855969974998, phi_a_st: 0.13395397163080702, phi_a_sw: 0.025810386911156023, dphi_t_st: -0.042184354753669426, dphi_il: -0.048158425966354564, dphi_k_st: -0.04553278567674888, dphi_a_st: 0.026035935806314643, dphi_a_sw: 0.014901157594196362, bias: -0.5423549125068979}
      swing_ankle: {phi_a_sw: 0.011282297190974684, dphi_a_sw: -0.14665060353280643, bias: 0.07861567193821561}
      hip_adduction: {phi_a_st: 0.3018341211012107, dphi_a_st: -0.05433088334817461, phi_roll: 0.0930562503294136, phi_yaw: -0.07277226388986847, phi_add: 0.1853115925147375, dphi_roll: 0.19101095740572427, dphi_yaw: 0.05701210227070365, dphi_add: -0.04806572938262697, bias: 0.22696266440438154}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385642762038907, inter_leg: 0.9614740370705038, stance_knee: 0.8679267775827785, swing_knee: 0.8747553401373885, stance_ankle: 1.036473329168128, swing_ankle: 0.9982105397627008, hip_adduction: 0.9476380017836624}
    pd_gains:
      upper_body: {kp: 36.945070800046935, kd: 1.1658729144363593}
      inter_leg: {kp: 28.12641695026705, kd: 0.23829211659025948}
      stance_knee: {kp: 39.6969833224343, kd: 1.3026017384963777}
      swing_knee: {kp: 2.8021930953144807, kd: 0.05356123138315904}
      stance_ankle: {kp: 34.32966982046596, kd: 0.4259060427557057}
      swing_ankle: {kp: 6.822083694680288, kd: 0.31748185411737423}
      hip_adduction: {kp: 15.31013712980581, kd: 1.0755255726417379}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15930771791790596, phi_a_st: -0.4606154277269597, dphi_b: -0.04143774438232939, dphi_k_st: 0.15013602189601852, dphi_k_sw: -0.015714919325216792, dphi_a_st: 0.06302729491709583, bias: -0.4146879939050972}
      inter_leg: {phi_t_st: 0.1103155507881037, phi_il: 0.13169570362477234, phi_k_st: 0.0225100299397532, phi_k_sw: -0.1637904619650958, phi_a_st: 0.1564324511096285, dphi_il: -0.36274861191407803, bias: 0.603395190802078}
      stance_knee: {phi_k_st: -0.12257144591291869, dphi_k_st: 0.26855484129536655, bias: 0.10798863239823922}
      swing_knee: {phi_k_sw: 0.2414174178794337, dphi_k_sw: 0.12002036113117928, bias: -0.28383469905123654}
      stance_ankle: {phi_b: -0.05719155764401988, phi_k_st: -0.013943260535967542, phi_a_st: 0.15042515660629546, phi_a_sw: 0.05985168786021342, dphi_t_st: 0.035003461842509256, dphi_il: -0.05232808612372555, dphi_k_st: -0.06616041219468025, dphi_a_st: 0.014517056200139008, dphi_a_sw: 0.023111946082370945, bias: -0.5152435787980701}
      swing_ankle: {phi_a_sw: -0.08221155254905897, dphi_a_sw: -0.1688460862743354, bias: 0.06899458983222355}
      hip_adduction: {phi_a_st: 0.3038251491195463, dphi_a_st: -0.08460136709346502, phi_roll: 0.07809172060845515, phi_yaw: -0.10654220664365399, phi_add: 0.19629010801931274, dphi_roll: 0.22572600769435747, dphi_yaw: 0.05034566105430227, dphi_add: -0.04221661407733337, bias: 0.22565531240614128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302866138111671, inter_leg: 0.9363808220688369, stance_knee: 0.8786959703072763, swing_knee: 0.8750805969739677, stance_ankle: 1.0360725543230818, swing_ankle: 1.00455219033988, hip_adduction: 0.974516369402845}
    pd_gains:
      upper_body: {kp: 36.92597391300907, kd: 1.1108746976785628}
      inter_leg: {kp: 28.130679850200472, kd: 0.23792744090070395}
      stance_knee: {kp: 39.6850837358481, kd: 1.2353729242717226}
      swing_knee: {kp: 2.804113942801187, kd: 0.05709100340302983}
      stance_ankle: {kp: 34.371285724227015, kd: 0.40876907662993867}
      swing_ankle: {kp: 6.78204348971666, kd: 0.2676205113713477}
      hip_adduction: {kp: 15.31038417235694, kd: 1.0781712843067157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14950685271398156, phi_a_st: -0.45730470433866843, dphi_b: -0.06412134546784987, dphi_k_st: 0.16216332668130495, dphi_k_sw: -0.01302660822717273, dphi_a_st: 0.07586067299169771, bias: -0.4117031953868209}
      inter_leg: {phi_t_st: 0.11166698523617953, phi_il: 0.15489033224589285, phi_k_st: 0.05947541542033666, phi_k_sw: -0.16474769783421528, phi_a_st: 0.2439595245859874, dphi_il: -0.3823523409219885, bias: 0.5839543816317305}
      stance_knee: {phi_k_st: -0.12451480015231775, dphi_k_st: 0.22588903492165913, bias: 0.09940783173007656}
      swing_knee: {phi_k_sw: 0.23649934792627028, dphi_k_sw: 0.12093862928738319, bias: -0.24161407372824717}
      stance_ankle: {phi_b: -0.06302997875837459, phi_k_st: -0.008069680241625798, phi_a_st: 0.16254379791023832, phi_a_sw: 0.02441799625423452, dphi_t_st: 0.034261523426437165, dphi_il: -0.03811266030944088, dphi_k_st: -0.05502572955423929, dphi_a_st: 0.022826247062997844, dphi_a_sw: 0.025806497405037158, bias: -0.5451137235499118}
      swing_ankle: {phi_a_sw: 0.00415244384078927, dphi_a_sw: -0.1459852311899019, bias: 0.07268910047170757}
      hip_adduction: {phi_a_st: 0.30829125006935254, dphi_a_st: -0.0811285193740495, phi_roll: 0.10646308183735514, phi_yaw: -0.10556163185445616, phi_add: 0.1929570327664897, dphi_roll: 0.2093243766729592, dphi_yaw: 0.05065291059110001, dphi_add: -0.021589321532320658, bias: 0.2264778734610989}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224669841796375, inter_leg: 0.9512961021824412, stance_knee: 0.9211424849026298, swing_knee: 0.8981946427679565, stance_ankle: 1.0641413189195998, swing_ankle: 1.0105157420101778, hip_adduction: 0.9289362502721205}
    pd_gains:
      upper_body: {kp: 36.928382109997216, kd: 1.105051282338144}
      inter_leg: {kp: 28.127461805082227, kd: 0.24703849152760668}
      stance_knee: {kp: 39.69464308285041, kd: 1.2308115445633379}
      swing_knee: {kp: 2.7866669202079457, kd: 0.04877449892471392}
      stance_ankle: {kp: 34.34998403218747, kd: 0.4261168566237377}
      swing_ankle: {kp: 6.814733305252612, kd: 0.2994367763456458}
      hip_adduction: {kp: 15.33991293849311, kd: 1.1105225771568115}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11134349352272396, phi_a_st: -0.4662811449301247, dphi_b: -0.05072513986495836, dphi_k_st: 0.14484528610714523, dphi_k_sw: -0.0058109230245494674, dphi_a_st: 0.11474157265082072, bias: -0.41180065083042516}
      inter_leg: {phi_t_st: 0.14014803213943225, phi_il: 0.12194643611278379, phi_k_st: 0.040511201114466044, phi_k_sw: -0.1569942689101691, phi_a_st: 0.2417949142081629, dphi_il: -0.3734168767544654, bias: 0.5966256890317992}
      stance_knee: {phi_k_st: -0.11882149452068659, dphi_k_st: 0.21254179378222335, bias: 0.09682571978120173}
      swing_knee: {phi_k_sw: 0.22028981816842572, dphi_k_sw: 0.11147512814666224, bias: -0.3097815298095673}
      stance_ankle: {phi_b: -0.06346032954672726, phi_k_st: -0.007543396784698276, phi_a_st: 0.1771174253745213, phi_a_sw: 0.02890668769394669, dphi_t_st: 0.041913281933836366, dphi_il: -0.04244960431970611, dphi_k_st: -0.03747001243330269, dphi_a_st: 0.013985515123822775, dphi_a_sw: -0.003958823576154622, bias: -0.5436675319676793}
      swing_ankle: {phi_a_sw: -0.06271110518423599, dphi_a_sw: -0.13813735075870542, bias: 0.06357065300175165}
      hip_adduction: {phi_a_st: 0.2960257303616491, dphi_a_st: -0.0897798036569154, phi_roll: 0.07504483666301769, phi_yaw: -0.06349560572068301, phi_add: 0.2360344452510196, dphi_roll: 0.1971463439154161, dphi_yaw: 0.07707322610600391, dphi_add: -0.07109362006749735, bias: 0.19997738274378263}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570633731274137, inter_leg: 0.9564214899923226, stance_knee: 0.8734578396068492, swing_knee: 0.8748502000956929, stance_ankle: 1.027173101967444, swing_ankle: 0.9941852917814176, hip_adduction: 0.9305161494158144}
    pd_gains:
      upper_body: {kp: 36.94438249426478, kd: 1.1176466686791107}
      inter_leg: {kp: 28.12761638114879, kd: 0.23094384615788754}
      stance_knee: {kp: 39.683703990112114, kd: 1.3097290833302568}
      swing_knee: {kp: 2.8096821600428186, kd: 0.04914460596822482}
      stance_ankle: {kp: 34.33170205292051, kd: 0.3986296049771681}
      swing_ankle: {kp: 6.855224089816022, kd: 0.29218890088557614}
      hip_adduction: {kp: 15.31404580874672, kd: 1.0805611776966921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1460561045013366, phi_a_st: -0.4532807912647924, dphi_b: -0.06040355590528434, dphi_k_st: 0.15809319401924254, dphi_k_sw: -0.01762285112699248, dphi_a_st: 0.09669890272840131, bias: -0.4269371877253819}
      inter_leg: {phi_t_st: 0.10204995110200162, phi_il: 0.1279988875971511, phi_k_st: 0.03265634410434708, phi_k_sw: -0.16497534750003578, phi_a_st: 0.18892165848155143, dphi_il: -0.37738002502312584, bias: 0.5953146895352541}
      stance_knee: {phi_k_st: -0.11697328072433474, dphi_k_st: 0.2250438089430666, bias: 0.09754736050896912}
      swing_knee: {phi_k_sw: 0.2257796959772169, dphi_k_sw: 0.10259283347067288, bias: -0.252661267987873}
      stance_ankle: {phi_b: -0.051325125494780216, phi_k_st: 0.02075615630661709, phi_a_st: 0.15459902064377598, phi_a_sw: 0.02176732963722109, dphi_t_st: 0.02630423533509683, dphi_il: -0.05925770662294563, dphi_k_st: -0.03586574308484508, dphi_a_st: 0.0073585358258801215, dphi_a_sw: -0.003382776480589738, bias: -0.5410452088301557}
      swing_ankle: {phi_a_sw: -0.048760550884046475, dphi_a_sw: -0.13862531983675047, bias: 0.049045138700454856}
      hip_adduction: {phi_a_st: 0.31805979730391915, dphi_a_st: -0.08621739044850743, phi_roll: 0.06530583602786098, phi_yaw: -0.09781353519880517, phi_add: 0.1727818805960302, dphi_roll: 0.2297594553838964, dphi_yaw: 0.07690254883682844, dphi_add: -0.06272476657678427, bias: 0.21214127181883663}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341237948777261, inter_leg: 0.9680846785672226, stance_knee: 0.8477712360987465, swing_knee: 0.9070384201143874, stance_ankle: 1.0454609945809852, swing_ankle: 0.9952329755025551, hip_adduction: 0.9228200879563128}
    pd_gains:
      upper_body: {kp: 36.93982061517992, kd: 1.098100994941041}
      inter_leg: {kp: 28.13546601653151, kd: 0.2817654636701255}
      stance_knee: {kp: 39.67731493192007, kd: 1.29175907440563}
      swing_knee: {kp: 2.806570442770867, kd: 0.08425927888835302}
      stance_ankle: {kp: 34.346471162922434, kd: 0.39190444243199085}
      swing_ankle: {kp: 6.8151392204720285, kd: 0.29309235235734055}
      hip_adduction: {kp: 15.376431897806068, kd: 1.0675138538382516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15203871787442666, phi_a_st: -0.46900757300339524, dphi_b: -0.03996624311690211, dphi_k_st: 0.14732227190265412, dphi_k_sw: -0.004764355894046437, dphi_a_st: 0.04434287233379939, bias: -0.4104901954802007}
      inter_leg: {phi_t_st: 0.10023926624514705, phi_il: 0.1438970653259938, phi_k_st: 0.027865355266239063, phi_k_sw: -0.17527895257059814, phi_a_st: 0.2475323870154363, dphi_il: -0.3783695903305567, bias: 0.6000318489043054}
      stance_knee: {phi_k_st: -0.1220865915505245, dphi_k_st: 0.199061296163655, bias: 0.13087273983443354}
      swing_knee: {phi_k_sw: 0.2375833240801638, dphi_k_sw: 0.10618935908073732, bias: -0.2353458422074736}
      stance_ankle: {phi_b: -0.07407857472327828, phi_k_st: -0.0044760023577069975, phi_a_st: 0.17618912295357128, phi_a_sw: 0.03820013869640847, dphi_t_st: 0.026030336982207053, dphi_il: -0.07358362105054304, dphi_k_st: -0.04692836428901246, dphi_a_st: 0.0345755882027483, dphi_a_sw: 0.023651564163152443, bias: -0.4830496629670317}
      swing_ankle: {phi_a_sw: 0.0013464120024233956, dphi_a_sw: -0.1668071916301007, bias: 0.05049464132193211}
      hip_adduction: {phi_a_st: 0.323623247479806, dphi_a_st: -0.0890620964146417, phi_roll: 0.08352044292114767, phi_yaw: -0.09473479098496052, phi_add: 0.18918327698072834, dphi_roll: 0.20844137072835636, dphi_yaw: 0.05639078332491867, dphi_add: -0.07217455094222656, bias: 0.2339552962460231}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.929695416181935, inter_leg: 0.9543620410139916, stance_knee: 0.8478648491631666, swing_knee: 0.904576792772857, stance_ankle: 1.0409602009789463, swing_ankle: 0.9966053105449244, hip_adduction: 0.9169631065845271}
    pd_gains:
      upper_body: {kp: 36.915157471009444, kd: 1.0992162321045367}
      inter_leg: {kp: 28.141340106638008, kd: 0.22351244511187504}
      stance_knee: {kp: 39.687962576070674, kd: 1.2879837890098693}
      swing_knee: {kp: 2.787630156362619, kd: 0.08394091000226743}
      stance_ankle: {kp: 34.35264720144886, kd: 0.3868549064306599}
      swing_ankle: {kp: 6.812216531334627, kd: 0.32447905871635657}
      hip_adduction: {kp: 15.325338608074276, kd: 1.0840048344768605}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14788277155790402, phi_a_st: -0.4641660198044442, dphi_b: -0.0646504339513591, dphi_k_st: 0.1401837849291847, dphi_k_sw: -0.008217869566836048, dphi_a_st: 0.06529466361983481, bias: -0.41123324740005335}
      inter_leg: {phi_t_st: 0.1042552769752867, phi_il: 0.10861820529581222, phi_k_st: 0.04022719946502048, phi_k_sw: -0.16866410203680612, phi_a_st: 0.257248801499086, dphi_il: -0.3775726311856505, bias: 0.6039373902793376}
      stance_knee: {phi_k_st: -0.11091034950261328, dphi_k_st: 0.2006429568212883, bias: 0.0971364581693141}
      swing_knee: {phi_k_sw: 0.2394175277543366, dphi_k_sw: 0.13854209435373488, bias: -0.23799454846447582}
      stance_ankle: {phi_b: -0.06993648784764137, phi_k_st: -0.013177446137110794, phi_a_st: 0.18120876033985417, phi_a_sw: 0.05826025501923036, dphi_t_st: 0.030985115452044108, dphi_il: -0.06924297442815963, dphi_k_st: -0.051333989419093035, dphi_a_st: 0.0402369571280779, dphi_a_sw: 0.021874773931898604, bias: -0.49126745659222437}
      swing_ankle: {phi_a_sw: -0.035523208795114516, dphi_a_sw: -0.17392366452949953, bias: 0.0716347449501799}
      hip_adduction: {phi_a_st: 0.32513966869129296, dphi_a_st: -0.09331444775629191, phi_roll: 0.07971925068648854, phi_yaw: -0.09692911265989444, phi_add: 0.18250968550956737, dphi_roll: 0.20542924496108228, dphi_yaw: 0.043286836393111316, dphi_add: -0.07542663943952899, bias: 0.23745563209342152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204945710032698, inter_leg: 0.936854726591481, stance_knee: 0.9175330905079474, swing_knee: 0.9086891228260813, stance_ankle: 1.0534570632993694, swing_ankle: 1.0038208267426039, hip_adduction: 0.953504007675828}
    pd_gains:
      upper_body: {kp: 36.94189864720418, kd: 1.0914538677029362}
      inter_leg: {kp: 28.135653439965466, kd: 0.2500639409828665}
      stance_knee: {kp: 39.69425328365883, kd: 1.2463813369653949}
      swing_knee: {kp: 2.8146968703912165, kd: 0.06795248224672618}
      stance_ankle: {kp: 34.371857039236794, kd: 0.41652309551064587}
      swing_ankle: {kp: 6.814427165376434, kd: 0.2975972919961193}
      hip_adduction: {kp: 15.38494742380142, kd: 1.0839546528527335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11543077933298823, phi_a_st: -0.46046133774392534, dphi_b: -0.06286561896472517, dphi_k_st: 0.14986285114865872, dphi_k_sw: -0.013859694067355524, dphi_a_st: 0.07361013240022636, bias: -0.42674190875972606}
      inter_leg: {phi_t_st: 0.11807945617909137, phi_il: 0.11023537783240005, phi_k_st: 0.040205417040672375, phi_k_sw: -0.16000556038428412, phi_a_st: 0.24814294573566723, dphi_il: -0.3877048705981568, bias: 0.6067357881026036}
      stance_knee: {phi_k_st: -0.13540355776325783, dphi_k_st: 0.24193275394493488, bias: 0.13603504054010204}
      swing_knee: {phi_k_sw: 0.2265996680028917, dphi_k_sw: 0.10538708346901605, bias: -0.27934811945404137}
      stance_ankle: {phi_b: -0.05207469428541739, phi_k_st: 0.010963212142011116, phi_a_st: 0.13262635219903832, phi_a_sw: 0.02558131209361761, dphi_t_st: 0.015149917534545669, dphi_il: -0.04008378828119423, dphi_k_st: -0.05968439543862633, dphi_a_st: 0.004513243114070678, dphi_a_sw: 0.009785128388303789, bias: -0.5383011031189414}
      swing_ankle: {phi_a_sw: -0.008951599844911815, dphi_a_sw: -0.1340804480089511, bias: 0.036481339264567585}
      hip_adduction: {phi_a_st: 0.35054160604208756, dphi_a_st: -0.023163983918471232, phi_roll: 0.0544991759959403, phi_yaw: -0.07440134333584604, phi_add: 0.17899807291561104, dphi_roll: 0.17603729293289183, dphi_yaw: 0.08396727032697561, dphi_add: -0.06990447122449289, bias: 0.22082943749933173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941622381137048, inter_leg: 0.9631823524596682, stance_knee: 0.9176308392614253, swing_knee: 0.8793993473959717, stance_ankle: 1.0729584405142136, swing_ankle: 1.0075848282467736, hip_adduction: 0.9497838922113614}
    pd_gains:
      upper_body: {kp: 36.9538090572899, kd: 1.1799628795803268}
      inter_leg: {kp: 28.150908161983924, kd: 0.25173188499065513}
      stance_knee: {kp: 39.691503908282115, kd: 1.3131165467672647}
      swing_knee: {kp: 2.783243165436216, kd: 0.058261062668079525}
      stance_ankle: {kp: 34.40791018634051, kd: 0.39510303830663235}
      swing_ankle: {kp: 6.807053512087488, kd: 0.275467414406729}
      hip_adduction: {kp: 15.365818249085528, kd: 1.0867179673481209}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13876975979488906, phi_a_st: -0.46172003375057, dphi_b: -0.04501243753726829, dphi_k_st: 0.12586770698904787, dphi_k_sw: 0.0017851374132546941, dphi_a_st: 0.06149210483515182, bias: -0.4003333616200293}
      inter_leg: {phi_t_st: 0.11517096490783148, phi_il: 0.1453197743604682, phi_k_st: 0.03582669532608345, phi_k_sw: -0.13078998762826638, phi_a_st: 0.22228178528775377, dphi_il: -0.3797392907027687, bias: 0.5846216896913975}
      stance_knee: {phi_k_st: -0.1218615579833902, dphi_k_st: 0.23211790111039415, bias: 0.10406545649189008}
      swing_knee: {phi_k_sw: 0.22483674382957516, dphi_k_sw: 0.1268724312788471, bias: -0.2331017567296042}
      stance_ankle: {phi_b: -0.07265252439620055, phi_k_st: -0.014890255544145314, phi_a_st: 0.1434206932821072, phi_a_sw: 0.03116008932776204, dphi_t_st: 0.0069549784524689795, dphi_il: -0.0587190290969394, dphi_k_st: -0.05687170626788072, dphi_a_st: 0.02477034666528384, dphi_a_sw: 0.01908189143208745, bias: -0.5373278350361094}
      swing_ankle: {phi_a_sw: -0.053748032683456404, dphi_a_sw: -0.1680458727507322, bias: 0.06729772826659505}
      hip_adduction: {phi_a_st: 0.324978478206012, dphi_a_st: -0.08210690595257593, phi_roll: 0.07601028757586699, phi_yaw: -0.0779030646941774, phi_add: 0.2240099180656168, dphi_roll: 0.21301890481638935, dphi_yaw: 0.06718437123005273, dphi_add: -0.016691550731382312, bias: 0.22157125291389926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.91683315734994, inter_leg: 0.9582889788844702, stance_knee: 0.8986625995865674, swing_knee: 0.8837208563975878, stance_ankle: 1.0363379548743132, swing_ankle: 1.0063846742583529, hip_adduction: 0.9289018845094938}
    pd_gains:
      upper_body: {kp: 36.91882760912958, kd: 1.1056666285906196}
      inter_leg: {kp: 28.145086879886335, kd: 0.2682101827876544}
      stance_knee: {kp: 39.699259332149765, kd: 1.2562913601560917}
      swing_knee: {kp: 2.7905821994062605, kd: 0.04653463336405015}
      stance_ankle: {kp: 34.33308544577815, kd: 0.42108746046705176}
      swing_ankle: {kp: 6.796866828285741, kd: 0.29994105536556737}
      hip_adduction: {kp: 15.351615095226112, kd: 1.078160367566981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13592660061823186, phi_a_st: -0.4830005672801315, dphi_b: -0.057647948973826066, dphi_k_st: 0.12881045417128612, dphi_k_sw: -0.02214028137283737, dphi_a_st: 0.11752041490749893, bias: -0.422774151439186}
      inter_leg: {phi_t_st: 0.12216414620065588, phi_il: 0.1371602952672443, phi_k_st: 0.029801405043340605, phi_k_sw: -0.17656136372828538, phi_a_st: 0.2468021848206062, dphi_il: -0.37623487606506056, bias: 0.5849873826390367}
      stance_knee: {phi_k_st: -0.12668192910136528, dphi_k_st: 0.21745156892432055, bias: 0.09294557565382813}
      swing_knee: {phi_k_sw: 0.22347130194413414, dphi_k_sw: 0.11435918671054018, bias: -0.2345586504128653}
      stance_ankle: {phi_b: -0.06812144188027064, phi_k_st: 0.010069379330314146, phi_a_st: 0.14628762166216133, phi_a_sw: 0.03337285297330601, dphi_t_st: 0.027753218983479953, dphi_il: -0.038631195314964326, dphi_k_st: -0.039556249996450916, dphi_a_st: 0.007014864147515867, dphi_a_sw: 0.006807232603890137, bias: -0.5215599139978608}
      swing_ankle: {phi_a_sw: -0.0744498808700978, dphi_a_sw: -0.15605396524097964, bias: 0.056188722519287956}
      hip_adduction: {phi_a_st: 0.30812760176550064, dphi_a_st: -0.08122417502624985, phi_roll: 0.07114016976609124, phi_yaw: -0.06343934608599686, phi_add: 0.22820877136424902, dphi_roll: 0.18758899528402115, dphi_yaw: 0.07351081691666556, dphi_add: -0.019143537662680586, bias: 0.21174639435630607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9126617793044549, inter_leg: 0.9778037542053755, stance_knee: 0.8583097273538345, swing_knee: 0.8954326164408163, stance_ankle: 1.0835724207203636, swing_ankle: 1.0207681268367736, hip_adduction: 0.9783531480695855}
    pd_gains:
      upper_body: {kp: 36.94850631204918, kd: 1.1633248212870702}
      inter_leg: {kp: 28.13844109627762, kd: 0.2604473417654865}
      stance_knee: {kp: 39.665405648585384, kd: 1.3106084560503022}
      swing_knee: {kp: 2.8048592273378663, kd: 0.07117730664718674}
      stance_ankle: {kp: 34.37642289010516, kd: 0.41693204121143274}
      swing_ankle: {kp: 6.81273476405258, kd: 0.2908798177721778}
      hip_adduction: {kp: 15.368407251593423, kd: 1.0851271272174852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1363650841611817, phi_a_st: -0.47537373245270964, dphi_b: -0.06960417308997359, dphi_k_st: 0.14347646375541082, dphi_k_sw: -0.003939518822518895, dphi_a_st: 0.05372196812133098, bias: -0.41416308395003465}
      inter_leg: {phi_t_st: 0.11927393742380087, phi_il: 0.1065317135825123, phi_k_st: 0.024462939175019804, phi_k_sw: -0.162094295752412, phi_a_st: 0.15852477357171968, dphi_il: -0.35257954607007924, bias: 0.5928753536947048}
      stance_knee: {phi_k_st: -0.11419762794694027, dphi_k_st: 0.23553304084149163, bias: 0.1385922714331505}
      swing_knee: {phi_k_sw: 0.2213926157787604, dphi_k_sw: 0.10934354904521076, bias: -0.24018276494987464}
      stance_ankle: {phi_b: -0.06507992142878065, phi_k_st: -0.012462495760464348, phi_a_st: 0.17273687200549884, phi_a_sw: 0.05784601390054279, dphi_t_st: 0.038932046676748475, dphi_il: -0.059802589471870976, dphi_k_st: -0.06000051489463047, dphi_a_st: 0.018143684645611738, dphi_a_sw: -0.0005408704251785479, bias: -0.5301951744170946}
      swing_ankle: {phi_a_sw: -0.03611291816655612, dphi_a_sw: -0.13630101091443256, bias: 0.044731855555343654}
      hip_adduction: {phi_a_st: 0.31311106107162867, dphi_a_st: -0.06649950960823407, phi_roll: 0.08936065802260236, phi_yaw: -0.11043891129279793, phi_add: 0.1747065282109684, dphi_roll: 0.22149038077605915, dphi_yaw: 0.0644916698949578, dphi_add: -0.036603082224364425, bias: 0.19320176346120393}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9186844149433413, inter_leg: 0.9409980342896722, stance_knee: 0.8659795697102118, swing_knee: 0.883611109471424, stance_ankle: 1.0801495704945945, swing_ankle: 1.0269187874375914, hip_adduction: 0.9475850606821339}
    pd_gains:
      upper_body: {kp: 36.936262065606606, kd: 1.1632035751504906}
      inter_leg: {kp: 28.142532284656976, kd: 0.2483129958998019}
      stance_knee: {kp: 39.6602799230751, kd: 1.303017351623662}
      swing_knee: {kp: 2.8048851746742076, kd: 0.06838228311485547}
      stance_ankle: {kp: 34.407653524602026, kd: 0.4208121190194835}
      swing_ankle: {kp: 6.807764064976878, kd: 0.2740026282473514}
      hip_adduction: {kp: 15.383082784934478, kd: 1.0774770486581269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13834700441652442, phi_a_st: -0.47645194230720184, dphi_b: -0.06786481152986981, dphi_k_st: 0.14173918285549425, dphi_k_sw: -0.015698725872634354, dphi_a_st: 0.056372847204979856, bias: -0.41061847496559023}
      inter_leg: {phi_t_st: 0.1207341351575614, phi_il: 0.10399013912918971, phi_k_st: 0.019445139928254366, phi_k_sw: -0.16032781150810696, phi_a_st: 0.17329795407391285, dphi_il: -0.35384288740654074, bias: 0.5893215388418329}
      stance_knee: {phi_k_st: -0.1121747994077794, dphi_k_st: 0.22849148025842136, bias: 0.13320695310740038}
      swing_knee: {phi_k_sw: 0.22197551505714025, dphi_k_sw: 0.1162555083254637, bias: -0.2467124090201798}
      stance_ankle: {phi_b: -0.06009674848616566, phi_k_st: -0.010768400738124463, phi_a_st: 0.1781696417879119, phi_a_sw: 0.05750255620810482, dphi_t_st: 0.033252546538942204, dphi_il: -0.046354645419648635, dphi_k_st: -0.056524495426468944, dphi_a_st: 0.01411097090269988, dphi_a_sw: 0.022736992543355334, bias: -0.5261902558942201}
      swing_ankle: {phi_a_sw: 0.015186016078028467, dphi_a_sw: -0.17115553371755748, bias: 0.048073136076550144}
      hip_adduction: {phi_a_st: 0.3171215509385195, dphi_a_st: -0.06982328000449495, phi_roll: 0.08711063242241361, phi_yaw: -0.08275683852081879, phi_add: 0.19175588772553315, dphi_roll: 0.18421736230699173, dphi_yaw: 0.06569713764550775, dphi_add: -0.027693817400921368, bias: 0.21555344252681807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299617198161306, inter_leg: 0.9488684759935548, stance_knee: 0.9145847754956304, swing_knee: 0.8810386516079746, stance_ankle: 1.0585293463215657, swing_ankle: 0.9990583400599519, hip_adduction: 0.9436234644457597}
    pd_gains:
      upper_body: {kp: 36.94926531433304, kd: 1.1028891015859998}
      inter_leg: {kp: 28.127774037260373, kd: 0.25382448752078673}
      stance_knee: {kp: 39.671889966763935, kd: 1.2416247934256874}
      swing_knee: {kp: 2.791160282459007, kd: 0.046137067086284934}
      stance_ankle: {kp: 34.364819935992706, kd: 0.40263570772561447}
      swing_ankle: {kp: 6.803617727561422, kd: 0.2885816254913949}
      hip_adduction: {kp: 15.314210781779995, kd: 1.1090999405038908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11271988034008869, phi_a_st: -0.4670368614823138, dphi_b: -0.07620665015224351, dphi_k_st: 0.15091207390030076, dphi_k_sw: -0.007608095156554827, dphi_a_st: 0.09771880001774391, bias: -0.41377694988435826}
      inter_leg: {phi_t_st: 0.146898107585816, phi_il: 0.11936012567523431, phi_k_st: 0.022097462127194222, phi_k_sw: -0.1651760271236184, phi_a_st: 0.24782946399212735, dphi_il: -0.37564064392330276, bias: 0.598234005957226}
      stance_knee: {phi_k_st: -0.12794028478747235, dphi_k_st: 0.23410911686145203, bias: 0.1015639439726295}
      swing_knee: {phi_k_sw: 0.23229883646647498, dphi_k_sw: 0.10661613583283157, bias: -0.2992870347972583}
      stance_ankle: {phi_b: -0.03846577034309766, phi_k_st: 0.025589249633211242, phi_a_st: 0.15023055288070067, phi_a_sw: 0.02963819960508691, dphi_t_st: 0.03231983670954802, dphi_il: -0.061524643979470925, dphi_k_st: -0.04200976513180687, dphi_a_st: 0.016602481947312345, dphi_a_sw: 0.009271870019326688, bias: -0.5421159076253314}
      swing_ankle: {phi_a_sw: -0.04381496746803055, dphi_a_sw: -0.15507872374704382, bias: 0.055626881072954215}
      hip_adduction: {phi_a_st: 0.3284774044398406, dphi_a_st: -0.08927411161960505, phi_roll: 0.05620807958932719, phi_yaw: -0.11233802212318465, phi_add: 0.17558088678578723, dphi_roll: 0.18164842280039561, dphi_yaw: 0.07349158013522862, dphi_add: -0.06495338254106692, bias: 0.20805967091761732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302448028318483, inter_leg: 0.9342661232538344, stance_knee: 0.910914551960888, swing_knee: 0.87775135441753, stance_ankle: 1.0695398098723785, swing_ankle: 1.0032124413116883, hip_adduction: 0.9701091489751809}
    pd_gains:
      upper_body: {kp: 36.93538900783176, kd: 1.1728551750804923}
      inter_leg: {kp: 28.13597260848265, kd: 0.276134686147884}
      stance_knee: {kp: 39.69280409915775, kd: 1.2430751698492915}
      swing_knee: {kp: 2.805552820026262, kd: 0.057909610167672744}
      stance_ankle: {kp: 34.37887423841853, kd: 0.4186425949600642}
      swing_ankle: {kp: 6.781802619785835, kd: 0.27777814581694826}
      hip_adduction: {kp: 15.370527215728288, kd: 1.0783476492599469}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15172619287995226, phi_a_st: -0.4312804531226408, dphi_b: -0.03847039312105436, dphi_k_st: 0.1620190022479395, dphi_k_sw: 0.009644296732217426, dphi_a_st: 0.07557720056617542, bias: -0.41428024703756006}
      inter_leg: {phi_t_st: 0.12794256431323076, phi_il: 0.14475177713221388, phi_k_st: 0.05770814488414612, phi_k_sw: -0.11920527474042487, phi_a_st: 0.23636800101435643, dphi_il: -0.39767250252825387, bias: 0.5846549227628328}
      stance_knee: {phi_k_st: -0.12499793732225788, dphi_k_st: 0.21890957407626738, bias: 0.12922572267869123}
      swing_knee: {phi_k_sw: 0.2286112056742304, dphi_k_sw: 0.11119846413398173, bias: -0.2313367521523892}
      stance_ankle: {phi_b: -0.061336809126950366, phi_k_st: -0.009746563143734958, phi_a_st: 0.17081128042349594, phi_a_sw: 0.04381144754361536, dphi_t_st: 0.04374344375378233, dphi_il: -0.05900558002784879, dphi_k_st: -0.04473394067106204, dphi_a_st: 0.020158292845624884, dphi_a_sw: 0.025058058337034676, bias: -0.5307236592212977}
      swing_ankle: {phi_a_sw: -0.0042233960469538374, dphi_a_sw: -0.1268665539368836, bias: 0.08394652383957951}
      hip_adduction: {phi_a_st: 0.30942984435855436, dphi_a_st: -0.08663479546914404, phi_roll: 0.10869823323203043, phi_yaw: -0.06742577119523538, phi_add: 0.21914568675449952, dphi_roll: 0.2011472018848731, dphi_yaw: 0.045395039928782695, dphi_add: -0.019135591469115802, bias: 0.2148060137950615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279712552895796, inter_leg: 0.9741668677691959, stance_knee: 0.9242844209253588, swing_knee: 0.8827856666821828, stance_ankle: 1.0369770740773534, swing_ankle: 1.0000320349381633, hip_adduction: 0.9468799362795484}
    pd_gains:
      upper_body: {kp: 36.938103015102364, kd: 1.1585023006323563}
      inter_leg: {kp: 28.13370031819183, kd: 0.27193875259072153}
      stance_knee: {kp: 39.666846884303915, kd: 1.3277190123929465}
      swing_knee: {kp: 2.8031377245902784, kd: 0.05935407923809172}
      stance_ankle: {kp: 34.35981254052769, kd: 0.3956148644702717}
      swing_ankle: {kp: 6.821010434337642, kd: 0.28801864168461483}
      hip_adduction: {kp: 15.318156554082316, kd: 1.0799103871060536}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11844366066814672, phi_a_st: -0.4621484532957698, dphi_b: -0.07925983864603331, dphi_k_st: 0.13536077262903543, dphi_k_sw: -0.015818439222469807, dphi_a_st: 0.0940875371083839, bias: -0.4267196694082644}
      inter_leg: {phi_t_st: 0.12359724897008748, phi_il: 0.15705436712422952, phi_k_st: 0.036032595276758186, phi_k_sw: -0.1545253529154695, phi_a_st: 0.23711152162559845, dphi_il: -0.36259833965490645, bias: 0.5954411789350939}
      stance_knee: {phi_k_st: -0.1253556387984691, dphi_k_st: 0.18965739539588694, bias: 0.08996672744957518}
      swing_knee: {phi_k_sw: 0.21939164688962562, dphi_k_sw: 0.10523520104853004, bias: -0.2886722968540895}
      stance_ankle: {phi_b: -0.05454671798396735, phi_k_st: 0.004248786536787944, phi_a_st: 0.15593469449312594, phi_a_sw: 0.037643177889961674, dphi_t_st: 0.025471351268390514, dphi_il: -0.05732944385048632, dphi_k_st: -0.04138395270998696, dphi_a_st: 0.01941924003110447, dphi_a_sw: 0.015062155101190886, bias: -0.5171417533238258}
      swing_ankle: {phi_a_sw: -0.06824984204638188, dphi_a_sw: -0.14834907663230834, bias: 0.07371229330157593}
      hip_adduction: {phi_a_st: 0.3234083333961036, dphi_a_st: -0.08252333804651443, phi_roll: 0.054318323941836236, phi_yaw: -0.12262644052176151, phi_add: 0.16653277183393603, dphi_roll: 0.19188209858430944, dphi_yaw: 0.0792648112941631, dphi_add: -0.0014174589710635298, bias: 0.19803674383764452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394705510155964, inter_leg: 0.9803161303241239, stance_knee: 0.9309069331673364, swing_knee: 0.8974445880894103, stance_ankle: 1.0542911140545235, swing_ankle: 0.9951687247153016, hip_adduction: 0.9420441394080523}
    pd_gains:
      upper_body: {kp: 36.94481103380791, kd: 1.1681632839883664}
      inter_leg: {kp: 28.13703321655652, kd: 0.23447526641957403}
      stance_knee: {kp: 39.65697199273071, kd: 1.2248479402699202}
      swing_knee: {kp: 2.806047377748243, kd: 0.06719156190224038}
      stance_ankle: {kp: 34.39899618183871, kd: 0.41718645783473424}
      swing_ankle: {kp: 6.804298523148428, kd: 0.2842510311447613}
      hip_adduction: {kp: 15.3651121530782, kd: 1.1146540440461703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1138770050055898, phi_a_st: -0.47381221639951226, dphi_b: -0.03697615086349022, dphi_k_st: 0.11880738101004089, dphi_k_sw: 0.000889080098527045, dphi_a_st: 0.0858517603117587, bias: -0.42118980482791507}
      inter_leg: {phi_t_st: 0.12267164750723925, phi_il: 0.07601769831822472, phi_k_st: 0.02796243735779782, phi_k_sw: -0.14531525965125464, phi_a_st: 0.25292441933081466, dphi_il: -0.3720139786578796, bias: 0.585916015328456}
      stance_knee: {phi_k_st: -0.13830982927540178, dphi_k_st: 0.22898734835215293, bias: 0.10853724724875048}
      swing_knee: {phi_k_sw: 0.2332540253900041, dphi_k_sw: 0.11201286982584109, bias: -0.25957659187594234}
      stance_ankle: {phi_b: -0.04018807325351985, phi_k_st: 0.02202250559617751, phi_a_st: 0.1401229220486477, phi_a_sw: 0.0334143826055051, dphi_t_st: 0.01695784017695292, dphi_il: -0.06138630384334293, dphi_k_st: -0.0583566541846822, dphi_a_st: 0.006449375036630864, dphi_a_sw: 0.007149802766245366, bias: -0.5170989529689917}
      swing_ankle: {phi_a_sw: -0.0653943227026247, dphi_a_sw: -0.16938582228459742, bias: 0.07046622466264021}
      hip_adduction: {phi_a_st: 0.3195253537604411, dphi_a_st: -0.06653121343582058, phi_roll: 0.06251764733701827, phi_yaw: -0.09721222313217427, phi_add: 0.2218246630839188, dphi_roll: 0.21390057035168905, dphi_yaw: 0.07373541020462608, dphi_add: -0.04137455258337319, bias: 0.20706589567580233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9586405359393473, inter_leg: 0.967412062631681, stance_knee: 0.9176439490215745, swing_knee: 0.8936343814483306, stance_ankle: 1.0523521706359649, swing_ankle: 1.006458086911086, hip_adduction: 0.9732587524830223}
    pd_gains:
      upper_body: {kp: 36.95488837690083, kd: 1.164707307996872}
      inter_leg: {kp: 28.149249884375383, kd: 0.21995025804519525}
      stance_knee: {kp: 39.6704641979137, kd: 1.3156222391320165}
      swing_knee: {kp: 2.8095346755704824, kd: 0.050680255145136646}
      stance_ankle: {kp: 34.33381456182571, kd: 0.38920504219786567}
      swing_ankle: {kp: 6.814383767811312, kd: 0.28591725488813624}
      hip_adduction: {kp: 15.379470153783823, kd: 1.0803665796176887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11775244381575257, phi_a_st: -0.4208607913470658, dphi_b: -0.04226165634442901, dphi_k_st: 0.14789045055091726, dphi_k_sw: 5.787837358227181e-06, dphi_a_st: 0.07677147697772506, bias: -0.3955765164691107}
      inter_leg: {phi_t_st: 0.11452707406728867, phi_il: 0.15885250047959995, phi_k_st: 0.03492173240817123, phi_k_sw: -0.15540101532766815, phi_a_st: 0.16209163296181497, dphi_il: -0.36244740116771046, bias: 0.5894763529623928}
      stance_knee: {phi_k_st: -0.10830642096780205, dphi_k_st: 0.2514994215976224, bias: 0.1274338779946534}
      swing_knee: {phi_k_sw: 0.21492245520676148, dphi_k_sw: 0.10834800595212452, bias: -0.2579174330289848}
      stance_ankle: {phi_b: -0.05159779631407847, phi_k_st: -0.02789460587209455, phi_a_st: 0.14222885898388296, phi_a_sw: 0.03326589019894686, dphi_t_st: 0.01763711973793221, dphi_il: -0.04416120714771028, dphi_k_st: -0.08747001446280944, dphi_a_st: 0.0071239393617124145, dphi_a_sw: 0.01907978966320974, bias: -0.5060961042621818}
      swing_ankle: {phi_a_sw: 0.014684430466000072, dphi_a_sw: -0.15053767308354657, bias: 0.03574344213037328}
      hip_adduction: {phi_a_st: 0.3167676910362402, dphi_a_st: -0.04477656207935005, phi_roll: 0.08678052197148647, phi_yaw: -0.06694997330080892, phi_add: 0.224017383970073, dphi_roll: 0.18133423847780325, dphi_yaw: 0.05540804987732688, dphi_add: -0.048080959065725425, bias: 0.22281699102204586}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9537002340318238, inter_leg: 0.9698944362513452, stance_knee: 0.8937463641957437, swing_knee: 0.8904003958060366, stance_ankle: 1.0439318025087303, swing_ankle: 1.025097874128251, hip_adduction: 0.9706474844449438}
    pd_gains:
      upper_body: {kp: 36.92562299310622, kd: 1.149292088784411}
      inter_leg: {kp: 28.15359000030835, kd: 0.28796631395323824}
      stance_knee: {kp: 39.698541726035124, kd: 1.2939711870581319}
      swing_knee: {kp: 2.799217777804779, kd: 0.0919384514372454}
      stance_ankle: {kp: 34.35010813915909, kd: 0.4203983233239363}
      swing_ankle: {kp: 6.767026491291592, kd: 0.31045743249831115}
      hip_adduction: {kp: 15.30905800396635, kd: 1.0850690153435556}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1554941542439981, phi_a_st: -0.45480170821032606, dphi_b: -0.05545659928884285, dphi_k_st: 0.15084816717275365, dphi_k_sw: 0.0012419114330749857, dphi_a_st: 0.06825123370917299, bias: -0.4188024159159926}
      inter_leg: {phi_t_st: 0.10975351722033416, phi_il: 0.09603219794947197, phi_k_st: 0.02855794251821123, phi_k_sw: -0.16300816455003292, phi_a_st: 0.23015771923868142, dphi_il: -0.3627281636716687, bias: 0.5990628157859731}
      stance_knee: {phi_k_st: -0.11294424063373143, dphi_k_st: 0.23674129775415917, bias: 0.13723363573798897}
      swing_knee: {phi_k_sw: 0.2422445274891946, dphi_k_sw: 0.0997253113136812, bias: -0.237755142457367}
      stance_ankle: {phi_b: -0.04357908418286799, phi_k_st: -0.005783865732000778, phi_a_st: 0.18962922777427782, phi_a_sw: 0.055458408663908706, dphi_t_st: -0.031212785410545653, dphi_il: -0.06879108017086065, dphi_k_st: -0.06314361120599556, dphi_a_st: 0.025236780915422353, dphi_a_sw: 0.0022590512221703123, bias: -0.5402693149480494}
      swing_ankle: {phi_a_sw: 0.006963940937873266, dphi_a_sw: -0.16111478732989296, bias: 0.04394340643783215}
      hip_adduction: {phi_a_st: 0.3249359705371874, dphi_a_st: -0.09649457834697214, phi_roll: 0.08355970328426177, phi_yaw: -0.10432161560949312, phi_add: 0.18587404551940453, dphi_roll: 0.2142671397401171, dphi_yaw: 0.05728745181090004, dphi_add: -0.00839315416688216, bias: 0.21998206001719808}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346475315016931, inter_leg: 0.982631603795823, stance_knee: 0.9059817977556387, swing_knee: 0.8839277755703953, stance_ankle: 1.0595309718985633, swing_ankle: 1.0096884147773906, hip_adduction: 0.9467997041706526}
    pd_gains:
      upper_body: {kp: 36.949392916684566, kd: 1.1773266114330347}
      inter_leg: {kp: 28.130607422948543, kd: 0.2806738999508518}
      stance_knee: {kp: 39.675758908624694, kd: 1.3103396440730266}
      swing_knee: {kp: 2.8114609711344962, kd: 0.0602451469754513}
      stance_ankle: {kp: 34.40166911167619, kd: 0.39110364308450873}
      swing_ankle: {kp: 6.803828895048629, kd: 0.289631430202}
      hip_adduction: {kp: 15.376267483229018, kd: 1.0772535344511143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14905516369585356, phi_a_st: -0.4147765098422709, dphi_b: -0.04365959182142354, dphi_k_st: 0.15826711579579375, dphi_k_sw: -0.013416611320294569, dphi_a_st: 0.08398104732914517, bias: -0.40540374281651814}
      inter_leg: {phi_t_st: 0.10690371121347708, phi_il: 0.14271612565573077, phi_k_st: 0.03105726230334223, phi_k_sw: -0.15374581752690017, phi_a_st: 0.1850606642100894, dphi_il: -0.373862395923194, bias: 0.5963304531845762}
      stance_knee: {phi_k_st: -0.1187979484373018, dphi_k_st: 0.22052956786825864, bias: 0.12422357782732563}
      swing_knee: {phi_k_sw: 0.22083225735535925, dphi_k_sw: 0.12066838402873059, bias: -0.2383766403941336}
      stance_ankle: {phi_b: -0.058417227349382435, phi_k_st: -0.011884656822358307, phi_a_st: 0.17927440271477915, phi_a_sw: 0.051332092608501245, dphi_t_st: 0.009366914787209777, dphi_il: -0.08006793499611752, dphi_k_st: -0.04808528490514255, dphi_a_st: 0.039713039433870306, dphi_a_sw: 0.0052333613721314235, bias: -0.5388586158407672}
      swing_ankle: {phi_a_sw: 0.004632540706198896, dphi_a_sw: -0.1434776080511917, bias: 0.05650708357038158}
      hip_adduction: {phi_a_st: 0.30681296776791467, dphi_a_st: -0.09152684352952997, phi_roll: 0.07218889125792684, phi_yaw: -0.0819694256567813, phi_add: 0.209436775304603, dphi_roll: 0.19425928565696504, dphi_yaw: 0.05629645223829356, dphi_add: -0.051817706360492016, bias: 0.19504180325915063}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336344832561805, inter_leg: 0.9813467603671585, stance_knee: 0.9022411871776719, swing_knee: 0.8676073962503186, stance_ankle: 1.0455656415220884, swing_ankle: 1.0070740252278065, hip_adduction: 0.9470534178854362}
    pd_gains:
      upper_body: {kp: 36.943475691739344, kd: 1.168289181186005}
      inter_leg: {kp: 28.139451916987845, kd: 0.2876811890736989}
      stance_knee: {kp: 39.66567491948658, kd: 1.3386064036133118}
      swing_knee: {kp: 2.7970966550406313, kd: 0.08251149803366913}
      stance_ankle: {kp: 34.353843370405905, kd: 0.42550250023096065}
      swing_ankle: {kp: 6.804117492796619, kd: 0.30682946350405627}
      hip_adduction: {kp: 15.301454945561614, kd: 1.078699330181888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10478401858408437, phi_a_st: -0.4498784274196348, dphi_b: -0.03081013108631096, dphi_k_st: 0.1373076291349989, dphi_k_sw: -0.016511275199919323, dphi_a_st: 0.06119728699819283, bias: -0.4200092304728062}
      inter_leg: {phi_t_st: 0.13390180722407535, phi_il: 0.09854035212299354, phi_k_st: 0.013951651369430086, phi_k_sw: -0.15832903903989587, phi_a_st: 0.23192243121831205, dphi_il: -0.37550488881464683, bias: 0.6049574658732328}
      stance_knee: {phi_k_st: -0.10064872141308638, dphi_k_st: 0.2146380361938837, bias: 0.12220059458469432}
      swing_knee: {phi_k_sw: 0.21863035563129438, dphi_k_sw: 0.09977988261460505, bias: -0.23359552866252106}
      stance_ankle: {phi_b: -0.0625574417797295, phi_k_st: 0.00452091678991293, phi_a_st: 0.17439153461594412, phi_a_sw: 0.04757433316328388, dphi_t_st: 0.02748671849434355, dphi_il: -0.05370350635117831, dphi_k_st: -0.048546216410353754, dphi_a_st: 0.024258565164908538, dphi_a_sw: 0.009297937238425072, bias: -0.5192430159841394}
      swing_ankle: {phi_a_sw: 0.011852218647540356, dphi_a_sw: -0.12869858181087537, bias: 0.06385312462707757}
      hip_adduction: {phi_a_st: 0.3164498170067969, dphi_a_st: -0.07649341336780474, phi_roll: 0.06788866129274035, phi_yaw: -0.11267544276881424, phi_add: 0.16834093169414077, dphi_roll: 0.18444729732096352, dphi_yaw: 0.057568014392707714, dphi_add: -0.0044864183555901925, bias: 0.22017980736703321}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277208259143892, inter_leg: 0.9409980342896722, stance_knee: 0.9133995530419716, swing_knee: 0.9070384201143874, stance_ankle: 1.0454609945809852, swing_ankle: 0.9952329755025551, hip_adduction: 0.9475850606821339}
    pd_gains:
      upper_body: {kp: 36.920888960515335, kd: 1.167649877998566}
      inter_leg: {kp: 28.13546601653151, kd: 0.2483129958998019}
      stance_knee: {kp: 39.65311226707507, kd: 1.303017351623662}
      swing_knee: {kp: 2.7890984386202677, kd: 0.06952776549565587}
      stance_ankle: {kp: 34.346471162922434, kd: 0.39216673983237593}
      swing_ankle: {kp: 6.81734281167429, kd: 0.3231099983428745}
      hip_adduction: {kp: 15.383082784934478, kd: 1.0774770486581269}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.15203871787442666, phi_a_st: -0.42824468248759434, dphi_b: -0.046992313103750655, dphi_k_st: 0.13139059146206414, dphi_k_sw: -0.004764355894046437, dphi_a_st: 0.07037609602111092, bias: -0.4104901954802007}
      inter_leg: {phi_t_st: 0.11298864044954136, phi_il: 0.1566838555592532, phi_k_st: 0.0372042630035404, phi_k_sw: -0.15326092833274746, phi_a_st: 0.2475323870154363, dphi_il: -0.3783695903305567, bias: 0.5893215388418329}
      stance_knee: {phi_k_st: -0.1220865915505245, dphi_k_st: 0.199061296163655, bias: 0.09612729561347182}
      swing_knee: {phi_k_sw: 0.2375833240801638, dphi_k_sw: 0.1162555083254637, bias: -0.26082608751151887}
      stance_ankle: {phi_b: -0.049837531176735186, phi_k_st: -0.008150303043455483, phi_a_st: 0.17618912295357128, phi_a_sw: 0.05462938985848424, dphi_t_st: 0.01503399148642852, dphi_il: -0.046354645419648635, dphi_k_st: -0.04692836428901246, dphi_a_st: -0.00527727316527824, dphi_a_sw: 0.022736992543355334, bias: -0.4830496629670317}
      swing_ankle: {phi_a_sw: 0.015186016078028467, dphi_a_sw: -0.1668071916301007, bias: 0.03006870760282743}
      hip_adduction: {phi_a_st: 0.31138644971838747, dphi_a_st: -0.07822260416746969, phi_roll: 0.08711063242241361, phi_yaw: -0.08275683852081879, phi_add: 0.19175588772553315, dphi_roll: 0.18421736230699173, dphi_yaw: 0.06569713764550775, dphi_add: -0.06431664512128814, bias: 0.2339552962460231}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523465562500982, inter_leg: 0.9729983154724315, stance_knee: 0.919829426926423, swing_knee: 0.8902688722747674, stance_ankle: 1.061729626328843, swing_ankle: 1.0045436043360716, hip_adduction: 0.9845503619157157}
    pd_gains:
      upper_body: {kp: 36.95793841425691, kd: 1.1601255617619806}
      inter_leg: {kp: 28.144225463740156, kd: 0.22628032228989875}
      stance_knee: {kp: 39.67293315286285, kd: 1.3204419388954525}
      swing_knee: {kp: 2.82127944161149, kd: 0.052596510693655014}
      stance_ankle: {kp: 34.34030680699563, kd: 0.3940118160536025}
      swing_ankle: {kp: 6.816985767644668, kd: 0.28526673901262833}
      hip_adduction: {kp: 15.377095766467137, kd: 1.0816698610197977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11255392722575489, phi_a_st: -0.42045490675830866, dphi_b: -0.04319702588434623, dphi_k_st: 0.15724717782839986, dphi_k_sw: 0.0048949402480722055, dphi_a_st: 0.0760698523464032, bias: -0.40222149145075364}
      inter_leg: {phi_t_st: 0.1257872432369812, phi_il: 0.15528177865517276, phi_k_st: 0.04205794427129003, phi_k_sw: -0.152954217728245, phi_a_st: 0.171456972317036, dphi_il: -0.3549327383540653, bias: 0.5978156182665547}
      stance_knee: {phi_k_st: -0.10598412527106063, dphi_k_st: 0.24987460370615058, bias: 0.12499749278504002}
      swing_knee: {phi_k_sw: 0.21224572907205166, dphi_k_sw: 0.10735462816240453, bias: -0.2605578122763824}
      stance_ankle: {phi_b: -0.0648201272270004, phi_k_st: -0.024851026525937774, phi_a_st: 0.1368002347289087, phi_a_sw: 0.03366758275242726, dphi_t_st: 0.01789052118483027, dphi_il: -0.04056636951951238, dphi_k_st: -0.08906237011420495, dphi_a_st: 0.024966836566375918, dphi_a_sw: 0.017477804079191462, bias: -0.5209146788011009}
      swing_ankle: {phi_a_sw: 0.014314335761615605, dphi_a_sw: -0.1406164348348845, bias: 0.027791708860844477}
      hip_adduction: {phi_a_st: 0.3190772311538595, dphi_a_st: -0.050255650706868604, phi_roll: 0.093782871960468, phi_yaw: -0.05854285487944115, phi_add: 0.2150471291088606, dphi_roll: 0.1807927154358124, dphi_yaw: 0.058483434882774396, dphi_add: -0.03567860167703308, bias: 0.22850682673571546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9277208259143892, inter_leg: 0.9595130026106957, stance_knee: 0.8477712360987465, swing_knee: 0.8644868053827209, stance_ankle: 1.0454609945809852, swing_ankle: 0.9952329755025551, hip_adduction: 0.9228200879563128}
    pd_gains:
      upper_body: {kp: 36.920888960515335, kd: 1.17731417576697}
      inter_leg: {kp: 28.13546601653151, kd: 0.2817654636701255}
      stance_knee: {kp: 39.69133991715402, kd: 1.323522602192503}
      swing_knee: {kp: 2.7890984386202677, kd: 0.06725790663225918}
      stance_ankle: {kp: 34.423260884931146, kd: 0.39190444243199085}
      swing_ankle: {kp: 6.8151392204720285, kd: 0.29309235235734055}
      hip_adduction: {kp: 15.376431897806068, kd: 1.0859216128111342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14807706090948178, phi_a_st: -0.46900757300339524, dphi_b: -0.03996624311690211, dphi_k_st: 0.14732227190265412, dphi_k_sw: 0.006476605097708973, dphi_a_st: 0.07037609602111092, bias: -0.39992789640266624}
      inter_leg: {phi_t_st: 0.10023926624514705, phi_il: 0.11295901261960592, phi_k_st: 0.027865355266239063, phi_k_sw: -0.14435768672880603, phi_a_st: 0.2475323870154363, dphi_il: -0.3783695903305567, bias: 0.5714723682606665}
      stance_knee: {phi_k_st: -0.1220865915505245, dphi_k_st: 0.199061296163655, bias: 0.09612729561347182}
      swing_knee: {phi_k_sw: 0.2375833240801638, dphi_k_sw: 0.1369881462420062, bias: -0.24258478667788824}
      stance_ankle: {phi_b: -0.07407857472327828, phi_k_st: -0.0044760023577069975, phi_a_st: 0.17618912295357128, phi_a_sw: 0.03820013869640847, dphi_t_st: -0.0007619033039022172, dphi_il: -0.07358362105054304, dphi_k_st: -0.04683207557677128, dphi_a_st: 0.0345755882027483, dphi_a_sw: 0.023651564163152443, bias: -0.5409078581931815}
      swing_ankle: {phi_a_sw: 0.0013464120024233956, dphi_a_sw: -0.1668071916301007, bias: 0.05049464132193211}
      hip_adduction: {phi_a_st: 0.323623247479806, dphi_a_st: -0.08050932896356934, phi_roll: 0.07716007136643031, phi_yaw: -0.09473479098496052, phi_add: 0.21114037101822497, dphi_roll: 0.20844137072835636, dphi_yaw: 0.04611090675819229, dphi_add: -0.07217455094222656, bias: 0.1800541284088914}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356980832697477, inter_leg: 0.9611475625925804, stance_knee: 0.8995364301730301, swing_knee: 0.8946684043201357, stance_ankle: 1.078974220231898, swing_ankle: 1.0247359775587797, hip_adduction: 0.9452902908319495}
    pd_gains:
      upper_body: {kp: 36.93955507098521, kd: 1.17775821931167}
      inter_leg: {kp: 28.13733578974994, kd: 0.2626688020690648}
      stance_knee: {kp: 39.66560911949213, kd: 1.3053372612528553}
      swing_knee: {kp: 2.8137358478865093, kd: 0.0654746071679506}
      stance_ankle: {kp: 34.4091869013084, kd: 0.3770657254078415}
      swing_ankle: {kp: 6.790365431781252, kd: 0.286580751473835}
      hip_adduction: {kp: 15.327255700995105, kd: 1.0714988505149925}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14204923772298167, phi_a_st: -0.46327307152693176, dphi_b: -0.06281072301812245, dphi_k_st: 0.13832500521541286, dphi_k_sw: -0.017202684836552688, dphi_a_st: 0.07305275575814438, bias: -0.42932103600263605}
      inter_leg: {phi_t_st: 0.11164065425225661, phi_il: 0.09580932295567406, phi_k_st: 0.025852208307815188, phi_k_sw: -0.14430274948063485, phi_a_st: 0.16883112361416452, dphi_il: -0.3701048042826434, bias: 0.5851615622517888}
      stance_knee: {phi_k_st: -0.12983756615105163, dphi_k_st: 0.232605648863981, bias: 0.12499001215981066}
      swing_knee: {phi_k_sw: 0.22034007619003296, dphi_k_sw: 0.12731268355208403, bias: -0.2527367963431207}
      stance_ankle: {phi_b: -0.05634084964392174, phi_k_st: -0.02026210591671976, phi_a_st: 0.15754956500139097, phi_a_sw: 0.03054575993250002, dphi_t_st: 0.011657381155396714, dphi_il: -0.05681065413970217, dphi_k_st: -0.05513929173745659, dphi_a_st: 0.01548514287960893, dphi_a_sw: 0.01002100704737119, bias: -0.531351039249498}
      swing_ankle: {phi_a_sw: 0.0013989232686894386, dphi_a_sw: -0.15827421822581528, bias: 0.059677632404859}
      hip_adduction: {phi_a_st: 0.3037884448087356, dphi_a_st: -0.08625798820861115, phi_roll: 0.09551089672430532, phi_yaw: -0.09370475096218586, phi_add: 0.22365968735562017, dphi_roll: 0.22278969327456347, dphi_yaw: 0.06419465461441325, dphi_add: -0.031215751925009576, bias: 0.2223946287736044}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9264396306626725, inter_leg: 0.9719975854597239, stance_knee: 0.8990719249406177, swing_knee: 0.877147687143009, stance_ankle: 1.046235478587232, swing_ankle: 1.0061909415391488, hip_adduction: 0.9476768249179233}
    pd_gains:
      upper_body: {kp: 36.94569384168832, kd: 1.1777429657569736}
      inter_leg: {kp: 28.125119002546786, kd: 0.25936821875126503}
      stance_knee: {kp: 39.67645648863172, kd: 1.3056463650129315}
      swing_knee: {kp: 2.8012100710884944, kd: 0.06525074745347104}
      stance_ankle: {kp: 34.40212908700863, kd: 0.37895457505390945}
      swing_ankle: {kp: 6.797966260772598, kd: 0.2820877977988652}
      hip_adduction: {kp: 15.336334999818817, kd: 1.0712866164399248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.14089158246393546, phi_a_st: -0.41586394215672867, dphi_b: -0.07048250128513071, dphi_k_st: 0.161873816579372, dphi_k_sw: -0.006336124803675877, dphi_a_st: 0.0744756945891162, bias: -0.3982711581223457}
      inter_leg: {phi_t_st: 0.1212038837140343, phi_il: 0.10073115487770554, phi_k_st: 0.022590425257320024, phi_k_sw: -0.1476853980195826, phi_a_st: 0.18498027186048488, dphi_il: -0.37261519273839494, bias: 0.5912989633801424}
      stance_knee: {phi_k_st: -0.13402023721632303, dphi_k_st: 0.2351470093941505, bias: 0.13078157698965256}
      swing_knee: {phi_k_sw: 0.2198220041946125, dphi_k_sw: 0.13269587264584187, bias: -0.25509850428365993}
      stance_ankle: {phi_b: -0.05801510805769534, phi_k_st: -0.00908730133616758, phi_a_st: 0.17496884018847716, phi_a_sw: 0.051618368696900056, dphi_t_st: 0.0057774743319213735, dphi_il: -0.05543229805756203, dphi_k_st: -0.05657162251964144, dphi_a_st: 0.018348037721819, dphi_a_sw: 0.0073637371655521575, bias: -0.5215256358155473}
      swing_ankle: {phi_a_sw: 0.00965774284288582, dphi_a_sw: -0.15057147697365528, bias: 0.06546127687171124}
      hip_adduction: {phi_a_st: 0.29985641866968926, dphi_a_st: -0.07862979689077568, phi_roll: 0.07910084694354232, phi_yaw: -0.0831269543321168, phi_add: 0.22644057071668514, dphi_roll: 0.21370242386883512, dphi_yaw: 0.05057254665299502, dphi_add: -0.04711400210804696, bias: 0.1853155999705721}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9627444302099708, inter_leg: 0.9451237451637947, stance_knee: 0.9404078524575279, swing_knee: 0.884152840720022, stance_ankle: 1.0325517624468619, swing_ankle: 1.000263079762677, hip_adduction: 0.9664672154025719}
    pd_gains:
      upper_body: {kp: 36.95507151700831, kd: 1.1057754590476563}
      inter_leg: {kp: 28.14530513813668, kd: 0.2657041379527243}
      stance_knee: {kp: 39.695854881899976, kd: 1.3060472019100118}
      swing_knee: {kp: 2.79588356751941, kd: 0.06845681832712042}
      stance_ankle: {kp: 34.37074200934415, kd: 0.39824035403837665}
      swing_ankle: {kp: 6.767649076866935, kd: 0.3098901074928755}
      hip_adduction: {kp: 15.334282236466219, kd: 1.062230039408395}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13650681867111997, phi_a_st: -0.4694293758233053, dphi_b: -0.03510882902627719, dphi_k_st: 0.16780220307605012, dphi_k_sw: -0.012182530092745518, dphi_a_st: 0.10180009090801784, bias: -0.41083331917665245}
      inter_leg: {phi_t_st: 0.12296412909842863, phi_il: 0.15475269547348908, phi_k_st: 0.05969731387940548, phi_k_sw: -0.13758101857644695, phi_a_st: 0.24109672268816923, dphi_il: -0.369395979491939, bias: 0.5848970611875172}
      stance_knee: {phi_k_st: -0.11417276322087776, dphi_k_st: 0.2738907275738056, bias: 0.12332946782247109}
      swing_knee: {phi_k_sw: 0.2323032366377115, dphi_k_sw: 0.12108250268404107, bias: -0.2785906609584028}
      stance_ankle: {phi_b: -0.06404581883082584, phi_k_st: -0.0303024673243801, phi_a_st: 0.1711964621201035, phi_a_sw: 0.03410529716973007, dphi_t_st: 0.018740320495713374, dphi_il: -0.04658667500979672, dphi_k_st: -0.06214980341898329, dphi_a_st: 0.01455642937596481, dphi_a_sw: 0.0005729304703639727, bias: -0.5268692043906289}
      swing_ankle: {phi_a_sw: -0.049830260318176944, dphi_a_sw: -0.1557874648191577, bias: 0.068877790191018}
      hip_adduction: {phi_a_st: 0.33056325866643854, dphi_a_st: -0.08403853733319837, phi_roll: 0.06944684351150958, phi_yaw: -0.07808856373077809, phi_add: 0.1885318166236714, dphi_roll: 0.1699395577078819, dphi_yaw: 0.07195655656292009, dphi_add: -0.03341481759430007, bias: 0.21726610262987409}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9633740465818916, inter_leg: 0.9669135897064177, stance_knee: 0.8952832891595356, swing_knee: 0.9106015476575428, stance_ankle: 1.0235825769635334, swing_ankle: 1.0063197182450245, hip_adduction: 0.9236917653052649}
    pd_gains:
      upper_body: {kp: 36.932407837516855, kd: 1.1636762567850043}
      inter_leg: {kp: 28.13350405708788, kd: 0.26569129979382244}
      stance_knee: {kp: 39.61028649301263, kd: 1.2924711387535623}
      swing_knee: {kp: 2.800652395787505, kd: 0.08744979930981005}
      stance_ankle: {kp: 34.34780977055327, kd: 0.4208698667048923}
      swing_ankle: {kp: 6.793631200860413, kd: 0.2787038962003758}
      hip_adduction: {kp: 15.372984765321714, kd: 1.086963680624574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12644646824161052, phi_a_st: -0.4612683529897339, dphi_b: -0.03515310487062116, dphi_k_st: 0.15805723490966486, dphi_k_sw: -0.016744094166616687, dphi_a_st: 0.0900678301654865, bias: -0.4160052777943117}
      inter_leg: {phi_t_st: 0.14184065449009234, phi_il: 0.13583867052013046, phi_k_st: 0.0352791922889446, phi_k_sw: -0.11633840329359027, phi_a_st: 0.23428675142670263, dphi_il: -0.3461800495859743, bias: 0.5778323042959502}
      stance_knee: {phi_k_st: -0.12469840435353731, dphi_k_st: 0.2396990018817491, bias: 0.12402410906532299}
      swing_knee: {phi_k_sw: 0.21937445095701408, dphi_k_sw: 0.10799096119723177, bias: -0.223040812262894}
      stance_ankle: {phi_b: -0.07124634509687519, phi_k_st: -0.014564938762750092, phi_a_st: 0.17365196602087435, phi_a_sw: 0.04432053028959032, dphi_t_st: 0.015866436776275264, dphi_il: -0.07178310397911208, dphi_k_st: -0.050970164602193106, dphi_a_st: 0.032252071991339185, dphi_a_sw: 0.022667741228533433, bias: -0.5276679522087452}
      swing_ankle: {phi_a_sw: -0.0325598287149294, dphi_a_sw: -0.16539763710336883, bias: 0.08429153405979746}
      hip_adduction: {phi_a_st: 0.30701497292732316, dphi_a_st: -0.08670981359381107, phi_roll: 0.06999761194938464, phi_yaw: -0.10164104827058475, phi_add: 0.20985573033851096, dphi_roll: 0.1889317049845589, dphi_yaw: 0.08096313825928604, dphi_add: -0.06346400641648481, bias: 0.21702206897563664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306679511304422, inter_leg: 0.9565416174115307, stance_knee: 0.8978589653761765, swing_knee: 0.8831008830196565, stance_ankle: 1.063351200259213, swing_ankle: 1.0068307256933526, hip_adduction: 0.9252048240401578}
    pd_gains:
      upper_body: {kp: 36.973250745172365, kd: 1.0949746893523802}
      inter_leg: {kp: 28.144574683726184, kd: 0.23295558129713878}
      stance_knee: {kp: 39.696314179833266, kd: 1.2558177490337759}
      swing_knee: {kp: 2.7929890334138294, kd: 0.05497141723189454}
      stance_ankle: {kp: 34.35062296711321, kd: 0.42005665897709793}
      swing_ankle: {kp: 6.824034453457116, kd: 0.26956560688668774}
      hip_adduction: {kp: 15.348304052165714, kd: 1.080942926564688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1447493767389447, phi_a_st: -0.460854393066104, dphi_b: -0.05401317650434165, dphi_k_st: 0.13811091895649433, dphi_k_sw: -0.01990580120391445, dphi_a_st: 0.09008342249297922, bias: -0.4165076776921054}
      inter_leg: {phi_t_st: 0.11559349897473692, phi_il: 0.13365782914246283, phi_k_st: 0.037468299790400186, phi_k_sw: -0.17094300169474322, phi_a_st: 0.23837996886508236, dphi_il: -0.3721442344396804, bias: 0.5949430011517473}
      stance_knee: {phi_k_st: -0.11238628316126395, dphi_k_st: 0.21735201865227896, bias: 0.09971194337801738}
      swing_knee: {phi_k_sw: 0.2145504475272283, dphi_k_sw: 0.04501294798039489, bias: -0.23750464634438803}
      stance_ankle: {phi_b: -0.06945167472942679, phi_k_st: -0.021236056563104504, phi_a_st: 0.1555647861802148, phi_a_sw: 0.050641198538214395, dphi_t_st: 0.03685750805743923, dphi_il: -0.05946911926707504, dphi_k_st: -0.03235657523560628, dphi_a_st: 0.022006176528499025, dphi_a_sw: -0.002197854408161386, bias: -0.5241264981499845}
      swing_ankle: {phi_a_sw: -0.08837616579586126, dphi_a_sw: -0.1600570186118618, bias: 0.041508641294449734}
      hip_adduction: {phi_a_st: 0.3052018276362419, dphi_a_st: -0.08004109977973252, phi_roll: 0.08785301680455478, phi_yaw: -0.06600302178381477, phi_add: 0.23567544112466668, dphi_roll: 0.18885478425569688, dphi_yaw: 0.049397036739088435, dphi_add: -0.03464645141797254, bias: 0.2110763438815037}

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
checksum: 9ee4f2e1e0c6aa38
