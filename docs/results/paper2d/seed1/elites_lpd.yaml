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
    t_init: 1.4939509399801256
    learning_rates: {upper_body: 0.23803601008008468, inter_leg: 0.056110640270986126, stance_knee: 0.13006135140630848, swing_knee: 0.15573623702321288, stance_ankle: 0.25770064240237744, swing_ankle: 0.03804364095527163}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4849671781390932, dphi_b: 0.5194095797069772, bias: -0.38145287150715435}
      inter_leg: {phi_il: -1.997342735786458, dphi_il: 0.4475502647740275, bias: 0.6165115919003641}
      stance_knee: {phi_k_st: -3.4824131078287053, dphi_k_st: -2.514528227158281, bias: 2.548588321018749}
      swing_knee: {phi_k_sw: -1.3635929313698438, dphi_k_sw: -0.35736762177864045, bias: 0.25957568601412273}
      stance_ankle: {phi_a_st: -1.9763359771824316, dphi_a_st: -0.09709704714920564, bias: -1.7042816409575772}
      swing_ankle: {phi_a_sw: -0.8420172934011448, dphi_a_sw: 0.10435772095536665, bias: -0.3921671427835538}
    init:
      upper_body: {phi_b: 0.30942047136975176, dphi_b: 0.7641385670393017, bias: 0.1876648583098609}
      inter_leg: {phi_il: 1.5157388456478242, dphi_il: -1.8018904280787906, bias: 1.329806872494348}
      stance_knee: {phi_k_st: -0.8981482966864692, dphi_k_st: -0.21036017428330547, bias: 1.1419153800001325}
      swing_knee: {phi_k_sw: 0.39108209587552495, dphi_k_sw: -0.6711645086851246, bias: -0.5845312862766157}
      stance_ankle: {phi_a_st: 0.14046473718079802, dphi_a_st: -0.4568712166131867, bias: 0.5294293142875244}
      swing_ankle: {phi_a_sw: 0.46923508858664, dphi_a_sw: -0.9899646746171686, bias: 0.9040948920521155}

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
    t_init: 1.4121770284705426
    learning_rates: {upper_body: 0.33366876472070744, inter_leg: 0.08654508028527308, stance_knee: 0.3983031382101461, swing_knee: 0.09253633123084075, stance_ankle: 0.14716000582134367, swing_ankle: 0.12307447380703974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7222832651339735, dphi_b: 0.48252789444902644, bias: -0.33939922055008975}
      inter_leg: {phi_il: -1.9740556352576697, dphi_il: 0.4970867060579165, bias: 0.6323726917211386}
      stance_knee: {phi_k_st: -3.350785556498974, dphi_k_st: -2.635461051651126, bias: 2.606030916527782}
      swing_knee: {phi_k_sw: -1.2685678306223145, dphi_k_sw: -0.3682448483551212, bias: 0.2510279419262158}
      stance_ankle: {phi_a_st: -1.955340563354097, dphi_a_st: -0.12110706619356648, bias: -1.7171690958715886}
      swing_ankle: {phi_a_sw: -0.8442636587795614, dphi_a_sw: 0.10319691816410392, bias: -0.3916796979713549}
    init:
      upper_body: {phi_b: 0.16471529693946826, dphi_b: 0.7435639324088259, bias: 0.14640362872275894}
      inter_leg: {phi_il: 1.5255962309168183, dphi_il: -1.8149882916084517, bias: 1.3205344884744639}
      stance_knee: {phi_k_st: -0.9705115067226519, dphi_k_st: -0.614737753076755, bias: 1.1128673839733667}
      swing_knee: {phi_k_sw: 0.4403383545900233, dphi_k_sw: -0.6668381410140162, bias: -0.540001544329787}
      stance_ankle: {phi_a_st: 0.1668544191037302, dphi_a_st: -0.472484207262775, bias: 0.5589260680775278}
      swing_ankle: {phi_a_sw: 0.4763927177475284, dphi_a_sw: -0.9857437777923727, bias: 0.901459422334244}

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
    t_init: 1.4397976626991857
    learning_rates: {upper_body: 0.22853742244971378, inter_leg: 0.0991856234757099, stance_knee: 0.3618937996198228, swing_knee: 0.04896633780859885, stance_ankle: 0.1008531462095769, swing_ankle: 0.04340787171959447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6788671261165122, dphi_b: 0.5208722218105503, bias: -0.4132513854294995}
      inter_leg: {phi_il: -1.9851886133416548, dphi_il: 0.4811169625179545, bias: 0.6346246304727852}
      stance_knee: {phi_k_st: -3.2306553860716187, dphi_k_st: -2.5223427244735857, bias: 2.61526160094165}
      swing_knee: {phi_k_sw: -1.2905948317317777, dphi_k_sw: -0.3713887579735601, bias: 0.25394127022472035}
      stance_ankle: {phi_a_st: -1.95756951228943, dphi_a_st: -0.18505864900355365, bias: -1.736659794848089}
      swing_ankle: {phi_a_sw: -0.8259102299164423, dphi_a_sw: 0.0954173355313753, bias: -0.3697831146062119}
    init:
      upper_body: {phi_b: 0.17918351379610434, dphi_b: 0.8051721367763544, bias: 0.15644813460872234}
      inter_leg: {phi_il: 1.517181324263189, dphi_il: -1.8003138626447612, bias: 1.3258521293489276}
      stance_knee: {phi_k_st: -0.9229829525251768, dphi_k_st: -0.7011093010287902, bias: 1.213087631249564}
      swing_knee: {phi_k_sw: 0.46704307942926837, dphi_k_sw: -0.674222453306111, bias: -0.5784420900252553}
      stance_ankle: {phi_a_st: 0.09599834948712253, dphi_a_st: -0.4289403207986134, bias: 0.6776600218731526}
      swing_ankle: {phi_a_sw: 0.38350691966842193, dphi_a_sw: -0.9903616917005431, bias: 0.8967822648287384}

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
    t_init: 1.5010716462115334
    learning_rates: {upper_body: 0.28327882255156345, inter_leg: 0.10127602199219271, stance_knee: 0.3572725209151417, swing_knee: 0.03133718157154084, stance_ankle: 0.16642613417975677, swing_ankle: 0.08571509428853516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5235891272260356, dphi_b: 0.5197550579358645, bias: -0.287651828361295}
      inter_leg: {phi_il: -1.9904524721520345, dphi_il: 0.4520904542745505, bias: 0.6305894588292762}
      stance_knee: {phi_k_st: -3.507598863917132, dphi_k_st: -2.6410287027406607, bias: 2.5575939205746123}
      swing_knee: {phi_k_sw: -1.284785455623839, dphi_k_sw: -0.36431885465964303, bias: 0.28354525672356773}
      stance_ankle: {phi_a_st: -1.996329341426593, dphi_a_st: -0.11402974146974976, bias: -1.7132381501551388}
      swing_ankle: {phi_a_sw: -0.8288794846785509, dphi_a_sw: 0.10005976028946423, bias: -0.3896333698701464}
    init:
      upper_body: {phi_b: 0.27048083012122315, dphi_b: 0.7695212621781821, bias: 0.17699415226522425}
      inter_leg: {phi_il: 1.4917388994808174, dphi_il: -1.7989708070593269, bias: 1.3320350250965727}
      stance_knee: {phi_k_st: -0.7332148403828737, dphi_k_st: -0.25664404158143184, bias: 1.162764858361335}
      swing_knee: {phi_k_sw: 0.4225261713034773, dphi_k_sw: -0.6663600426199506, bias: -0.543155015717087}
      stance_ankle: {phi_a_st: 0.0885640333585544, dphi_a_st: -0.4970910360197998, bias: 0.4992820819935707}
      swing_ankle: {phi_a_sw: 0.39011488114005816, dphi_a_sw: -0.9916898016834547, bias: 0.9042498582333036}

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
    t_init: 1.4782974222122296
    learning_rates: {upper_body: 0.32166087880279426, inter_leg: 0.09155326678581763, stance_knee: 0.5478502636464567, swing_knee: 0.0288725688453424, stance_ankle: 0.18335240841016653, swing_ankle: 0.03323041490881007}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7264184371149882, dphi_b: 0.4448354519627198, bias: -0.37410691674837826}
      inter_leg: {phi_il: -1.9789777202199583, dphi_il: 0.45736972704796824, bias: 0.6214833495780108}
      stance_knee: {phi_k_st: -3.376384925661621, dphi_k_st: -2.4682387400334607, bias: 2.7353625345916237}
      swing_knee: {phi_k_sw: -1.2866611642957615, dphi_k_sw: -0.3657933597928936, bias: 0.27364713204958024}
      stance_ankle: {phi_a_st: -1.9647624820579905, dphi_a_st: -0.12002926150676754, bias: -1.6827618675014824}
      swing_ankle: {phi_a_sw: -0.8183091399247474, dphi_a_sw: 0.10213992447287942, bias: -0.3780289675252788}
    init:
      upper_body: {phi_b: 0.14076777339502664, dphi_b: 0.7469157091796409, bias: 0.40454628768329176}
      inter_leg: {phi_il: 1.5323687722467394, dphi_il: -1.8127749174088805, bias: 1.3230556824456663}
      stance_knee: {phi_k_st: -0.9733604803760774, dphi_k_st: -0.4951996435770407, bias: 1.2096615113986053}
      swing_knee: {phi_k_sw: 0.4604835132465321, dphi_k_sw: -0.668799396247272, bias: -0.5526831086772579}
      stance_ankle: {phi_a_st: 0.17386317778094706, dphi_a_st: -0.46978676381546164, bias: 0.49613228869065157}
      swing_ankle: {phi_a_sw: 0.3886773977134649, dphi_a_sw: -0.9993121522918431, bias: 0.8969032578601827}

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
    t_init: 1.4444279894180057
    learning_rates: {upper_body: 0.31422823170498004, inter_leg: 0.10127602199219271, stance_knee: 0.3572725209151417, swing_knee: 0.053396431386857075, stance_ankle: 0.16642613417975677, swing_ankle: 0.08571509428853516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7369470560820663, dphi_b: 0.5197550579358645, bias: -0.287651828361295}
      inter_leg: {phi_il: -1.9904524721520345, dphi_il: 0.4213806735218248, bias: 0.6305894588292762}
      stance_knee: {phi_k_st: -3.507598863917132, dphi_k_st: -2.740238845018795, bias: 2.5575939205746123}
      swing_knee: {phi_k_sw: -1.2177129339695623, dphi_k_sw: -0.3613240546078018, bias: 0.28354525672356773}
      stance_ankle: {phi_a_st: -1.996329341426593, dphi_a_st: -0.11402974146974976, bias: -1.7309914921321021}
      swing_ankle: {phi_a_sw: -0.8288794846785509, dphi_a_sw: 0.10005976028946423, bias: -0.3896333698701464}
    init:
      upper_body: {phi_b: 0.20962286355375662, dphi_b: 0.7695212621781821, bias: 0.17699415226522425}
      inter_leg: {phi_il: 1.4917388994808174, dphi_il: -1.6384556735758014, bias: 1.3320350250965727}
      stance_knee: {phi_k_st: -0.7332148403828737, dphi_k_st: -0.28325548269926193, bias: 1.162764858361335}
      swing_knee: {phi_k_sw: 0.3977635124669742, dphi_k_sw: -0.6214294299390567, bias: -0.543155015717087}
      stance_ankle: {phi_a_st: 0.0885640333585544, dphi_a_st: -0.4970910360197998, bias: 0.5583309352423871}
      swing_ankle: {phi_a_sw: 0.39011488114005816, dphi_a_sw: -0.9916898016834547, bias: 0.9042498582333036}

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
    t_init: 1.3955299971252533
    learning_rates: {upper_body: 0.367357336680122, inter_leg: 0.04041778180216441, stance_knee: 1.0576535745107445, swing_knee: 0.07178152802022374, stance_ankle: 0.12980997749331633, swing_ankle: 0.013914832556804261}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5822899945214657, dphi_b: 0.3908625291219786, bias: -0.3911685513869389}
      inter_leg: {phi_il: -2.0331987338820148, dphi_il: 0.3916046278303782, bias: 0.6345347819403134}
      stance_knee: {phi_k_st: -3.5282129197255188, dphi_k_st: -2.9135026401326143, bias: 2.554214041716549}
      swing_knee: {phi_k_sw: -1.2093929361228901, dphi_k_sw: -0.38658311593440753, bias: 0.27797221445335996}
      stance_ankle: {phi_a_st: -1.98901796169966, dphi_a_st: -0.12936158687741928, bias: -1.7565934720549718}
      swing_ankle: {phi_a_sw: -0.8422782799735835, dphi_a_sw: 0.10153207045571229, bias: -0.388267415384981}
    init:
      upper_body: {phi_b: 0.24565102056246527, dphi_b: 0.8053820015178997, bias: 0.29493891957850216}
      inter_leg: {phi_il: 1.4736252484323555, dphi_il: -1.6483303846724264, bias: 1.311704397943855}
      stance_knee: {phi_k_st: -0.8729751406885515, dphi_k_st: -0.30596925275062586, bias: 1.1779614844190223}
      swing_knee: {phi_k_sw: 0.41955285995274094, dphi_k_sw: -0.6238572769252348, bias: -0.5494626476019837}
      stance_ankle: {phi_a_st: 0.2552669192977921, dphi_a_st: -0.5394003859752454, bias: 0.5772157749555205}
      swing_ankle: {phi_a_sw: 0.45119261713784875, dphi_a_sw: -0.9648680245718663, bias: 0.889812612481093}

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
    t_init: 1.523998074874699
    learning_rates: {upper_body: 0.33810695571308674, inter_leg: 0.3327122485554593, stance_knee: 0.3174870842010556, swing_knee: 0.1559532302995255, stance_ankle: 0.024516276165128296, swing_ankle: 0.03981530447187803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5095659511675747, dphi_b: 0.4842452444724297, bias: -0.3731690939036888}
      inter_leg: {phi_il: -1.959241015242384, dphi_il: 0.38768969159593875, bias: 0.5734398351508723}
      stance_knee: {phi_k_st: -3.5033831229251744, dphi_k_st: -2.580267411123216, bias: 2.448751627497983}
      swing_knee: {phi_k_sw: -1.3197885832464278, dphi_k_sw: -0.3474668259455987, bias: 0.2817439030181695}
      stance_ankle: {phi_a_st: -1.989221675316293, dphi_a_st: -0.16949040907076926, bias: -1.7792016342497396}
      swing_ankle: {phi_a_sw: -0.8392440229467677, dphi_a_sw: 0.10437326022297486, bias: -0.39245340738502915}
    init:
      upper_body: {phi_b: 0.2570115243828123, dphi_b: 0.7323631087306097, bias: 0.27970744002812836}
      inter_leg: {phi_il: 1.5345066762434394, dphi_il: -1.8174468446308083, bias: 1.3036230981019232}
      stance_knee: {phi_k_st: -0.8752712125910084, dphi_k_st: -0.3265244864375873, bias: 1.1880351944167955}
      swing_knee: {phi_k_sw: 0.4385704229050001, dphi_k_sw: -0.7102245242842062, bias: -0.583117092822842}
      stance_ankle: {phi_a_st: 0.1616283138741036, dphi_a_st: -0.46392513679464326, bias: 0.608234243578446}
      swing_ankle: {phi_a_sw: 0.47204829497293355, dphi_a_sw: -0.9975378673269543, bias: 0.8982959543872763}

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
    t_init: 1.4663769073955455
    learning_rates: {upper_body: 0.39729318952575693, inter_leg: 0.02243409999583837, stance_knee: 1.1440878767853886, swing_knee: 0.007806844658218265, stance_ankle: 0.485043126280227, swing_ankle: 0.023329817738450873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5017244212383443, dphi_b: 0.43318690811544214, bias: -0.37555828703601957}
      inter_leg: {phi_il: -1.977233199307352, dphi_il: 0.3771538742268289, bias: 0.6611711722527129}
      stance_knee: {phi_k_st: -3.4660769754899556, dphi_k_st: -2.691005473231591, bias: 2.599953029457036}
      swing_knee: {phi_k_sw: -1.3320761100620404, dphi_k_sw: -0.34820106216222435, bias: 0.24207134481077394}
      stance_ankle: {phi_a_st: -1.9779645083239703, dphi_a_st: -0.15521873773341252, bias: -1.7204058783346983}
      swing_ankle: {phi_a_sw: -0.8198548383465437, dphi_a_sw: 0.10732400349120944, bias: -0.388104629729018}
    init:
      upper_body: {phi_b: 0.31963646419113523, dphi_b: 0.7556803121690058, bias: 0.2651727222153241}
      inter_leg: {phi_il: 1.471562592798139, dphi_il: -1.6263772721795224, bias: 1.3225261304369365}
      stance_knee: {phi_k_st: -0.8805077505987325, dphi_k_st: -0.19490669388235862, bias: 1.160934412598987}
      swing_knee: {phi_k_sw: 0.45636655706711426, dphi_k_sw: -0.6971357310597561, bias: -0.5891903430562785}
      stance_ankle: {phi_a_st: 0.12655020772520545, dphi_a_st: -0.47936550237148684, bias: 0.6126497762438593}
      swing_ankle: {phi_a_sw: 0.4095703126013461, dphi_a_sw: -1.0001399269504556, bias: 0.8896436811739225}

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
    t_init: 1.4339453302470184
    learning_rates: {upper_body: 0.2556156650022126, inter_leg: 0.17825085497793353, stance_knee: 0.38782128395032317, swing_knee: 0.2592751755266168, stance_ankle: 0.1835398929867782, swing_ankle: 0.040768763431188675}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4163615357497445, dphi_b: 0.48142245864415606, bias: -0.3615751547992348}
      inter_leg: {phi_il: -1.986762450706129, dphi_il: 0.5050431186360406, bias: 0.6609497022793418}
      stance_knee: {phi_k_st: -3.5295501301175847, dphi_k_st: -2.685940048766668, bias: 2.502781362332754}
      swing_knee: {phi_k_sw: -1.324307060663954, dphi_k_sw: -0.37715161409350534, bias: 0.2661925375437074}
      stance_ankle: {phi_a_st: -1.9286529883223844, dphi_a_st: -0.11592860317557706, bias: -1.666499619789287}
      swing_ankle: {phi_a_sw: -0.8473821150162539, dphi_a_sw: 0.09399269876574069, bias: -0.3882878098309596}
    init:
      upper_body: {phi_b: 0.2536237023896191, dphi_b: 0.756613372247972, bias: 0.277591694585915}
      inter_leg: {phi_il: 1.4932238224364782, dphi_il: -1.8018291337319987, bias: 1.3172323864052546}
      stance_knee: {phi_k_st: -0.889436837465413, dphi_k_st: -0.6032838577867374, bias: 1.1715593666297135}
      swing_knee: {phi_k_sw: 0.45132680522875107, dphi_k_sw: -0.671416527120494, bias: -0.5922901004012662}
      stance_ankle: {phi_a_st: 0.13590968795419295, dphi_a_st: -0.5216677523596, bias: 0.5402235080736753}
      swing_ankle: {phi_a_sw: 0.4739262837543226, dphi_a_sw: -0.985892180987501, bias: 0.86284536393819}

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
    t_init: 1.3964831460512581
    learning_rates: {upper_body: 0.4508974266127575, inter_leg: 0.03609750703013325, stance_knee: 1.1724027329985458, swing_knee: 0.10496239920722886, stance_ankle: 0.41187085775808496, swing_ankle: 0.11470177866166631}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4643103158196937, dphi_b: 0.4214278877088743, bias: -0.34495226977093074}
      inter_leg: {phi_il: -1.9735374624026731, dphi_il: 0.37846061852639595, bias: 0.6621367942502819}
      stance_knee: {phi_k_st: -3.4054763372813945, dphi_k_st: -2.657174817181244, bias: 2.6881488028950065}
      swing_knee: {phi_k_sw: -1.332310091226512, dphi_k_sw: -0.3451007313454321, bias: 0.24262644846503986}
      stance_ankle: {phi_a_st: -2.011836680476488, dphi_a_st: -0.16157561985501812, bias: -1.7384983447240057}
      swing_ankle: {phi_a_sw: -0.8148301227133153, dphi_a_sw: 0.10686489050150606, bias: -0.3769695283914673}
    init:
      upper_body: {phi_b: 0.36066497419349985, dphi_b: 0.7325569248358539, bias: 0.26707178543142784}
      inter_leg: {phi_il: 1.4712933900279102, dphi_il: -1.6242664684655264, bias: 1.3243635498884554}
      stance_knee: {phi_k_st: -0.9478365068999084, dphi_k_st: -0.18413404745204182, bias: 1.104571057724785}
      swing_knee: {phi_k_sw: 0.45830985586609047, dphi_k_sw: -0.6928222116385038, bias: -0.5788974929089312}
      stance_ankle: {phi_a_st: 0.13719619399002317, dphi_a_st: -0.43310180853376024, bias: 0.6030063782699218}
      swing_ankle: {phi_a_sw: 0.41464179572086346, dphi_a_sw: -1.0016719510116274, bias: 0.8994034328975347}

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
    t_init: 1.3995766284305016
    learning_rates: {upper_body: 0.3360993515669691, inter_leg: 0.0441253444412853, stance_knee: 0.3858344483447438, swing_knee: 0.35203229423024884, stance_ankle: 0.14759984136244764, swing_ankle: 0.11620289531878565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7202768519229208, dphi_b: 0.5043399517058726, bias: -0.3726092836191874}
      inter_leg: {phi_il: -1.9912531882751654, dphi_il: 0.4185466150929756, bias: 0.6564777970200372}
      stance_knee: {phi_k_st: -3.484350302991935, dphi_k_st: -2.7753891804679824, bias: 2.4656245207521827}
      swing_knee: {phi_k_sw: -1.3251589194679694, dphi_k_sw: -0.3833228944019262, bias: 0.26321363819633115}
      stance_ankle: {phi_a_st: -1.9709180587381143, dphi_a_st: -0.10547898631807798, bias: -1.6644732839050065}
      swing_ankle: {phi_a_sw: -0.8495184092681317, dphi_a_sw: 0.09239867234729851, bias: -0.3816702506668163}
    init:
      upper_body: {phi_b: 0.22336799408981214, dphi_b: 0.7995227428885929, bias: 0.27701346165157853}
      inter_leg: {phi_il: 1.49434199375496, dphi_il: -1.6383121192809234, bias: 1.3011278936795694}
      stance_knee: {phi_k_st: -0.8838878925808931, dphi_k_st: -0.26592251465166983, bias: 1.1685868535818862}
      swing_knee: {phi_k_sw: 0.4350269901503399, dphi_k_sw: -0.6631284542896153, bias: -0.5189714152604524}
      stance_ankle: {phi_a_st: 0.1357658688911197, dphi_a_st: -0.5218696564078222, bias: 0.5469359544502623}
      swing_ankle: {phi_a_sw: 0.4764328601760106, dphi_a_sw: -0.9885743446816303, bias: 0.9035157181038321}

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
    t_init: 1.433546547644364
    learning_rates: {upper_body: 0.43673794989648346, inter_leg: 0.16804905936952785, stance_knee: 0.3174806525012669, swing_knee: 0.16173073896262558, stance_ankle: 0.29375568957803744, swing_ankle: 0.12123388250330791}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4380676905586707, dphi_b: 0.49103987636032703, bias: -0.36257833834367315}
      inter_leg: {phi_il: -1.9948260304430323, dphi_il: 0.3931000418187356, bias: 0.6564945799449297}
      stance_knee: {phi_k_st: -3.5553848285525267, dphi_k_st: -2.7316951290122344, bias: 2.5938831568147553}
      swing_knee: {phi_k_sw: -1.2904421963082067, dphi_k_sw: -0.3452481458796843, bias: 0.28586318098258906}
      stance_ankle: {phi_a_st: -1.9990222187725142, dphi_a_st: -0.11241848416296875, bias: -1.7731578208117162}
      swing_ankle: {phi_a_sw: -0.8579659069866643, dphi_a_sw: 0.08674645906397603, bias: -0.39867965006473444}
    init:
      upper_body: {phi_b: 0.2596342967072724, dphi_b: 0.7621558460489429, bias: 0.23459781118361508}
      inter_leg: {phi_il: 1.4827017393359991, dphi_il: -1.6381128751231255, bias: 1.2937430436329975}
      stance_knee: {phi_k_st: -0.8699257417296717, dphi_k_st: -0.29599933433970055, bias: 1.1869377991287906}
      swing_knee: {phi_k_sw: 0.44744556117586387, dphi_k_sw: -0.7060268951274316, bias: -0.5037918920217482}
      stance_ankle: {phi_a_st: 0.16720963619359502, dphi_a_st: -0.5175315945762304, bias: 0.49316526654147963}
      swing_ankle: {phi_a_sw: 0.4790078111091782, dphi_a_sw: -0.975877187756873, bias: 0.8929418627118013}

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
    t_init: 1.4889170336960758
    learning_rates: {upper_body: 0.4623699883499395, inter_leg: 0.17728717329178809, stance_knee: 0.01956934855266443, swing_knee: 0.18568638252063402, stance_ankle: 0.02801069301791405, swing_ankle: 0.09845413892540927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4449339699785713, dphi_b: 0.5184084367942877, bias: -0.33047584685015197}
      inter_leg: {phi_il: -2.0200075732242975, dphi_il: 0.38594120756101763, bias: 0.6612457581859167}
      stance_knee: {phi_k_st: -3.466484690333288, dphi_k_st: -2.7526996524954916, bias: 2.595925878654985}
      swing_knee: {phi_k_sw: -1.2772553731063365, dphi_k_sw: -0.3678520709570179, bias: 0.2518205138370846}
      stance_ankle: {phi_a_st: -1.9520386766766582, dphi_a_st: -0.22202369428813415, bias: -1.7001433153310606}
      swing_ankle: {phi_a_sw: -0.8242850182721718, dphi_a_sw: 0.09725096541619083, bias: -0.3875773754544858}
    init:
      upper_body: {phi_b: 0.2732416635637771, dphi_b: 0.771403701530692, bias: 0.4190565741779123}
      inter_leg: {phi_il: 1.4736219753814468, dphi_il: -1.6529600817865904, bias: 1.2887517396588815}
      stance_knee: {phi_k_st: -0.8414223074450983, dphi_k_st: -0.2446274954897661, bias: 1.194531028510021}
      swing_knee: {phi_k_sw: 0.4508079062877804, dphi_k_sw: -0.6884284741160159, bias: -0.5804123829049141}
      stance_ankle: {phi_a_st: 0.10463797978511587, dphi_a_st: -0.4218895539573979, bias: 0.5125383898870205}
      swing_ankle: {phi_a_sw: 0.3557747261389962, dphi_a_sw: -0.9782823230728498, bias: 0.9034800909055554}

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
    t_init: 1.4449134409001887
    learning_rates: {upper_body: 0.219547185708645, inter_leg: 0.03706388343490282, stance_knee: 0.45654659932611763, swing_knee: 0.14205424496416663, stance_ankle: 0.06303607587243315, swing_ankle: 0.046108291737527785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7249171863242987, dphi_b: 0.4607951135366907, bias: -0.3857424684747994}
      inter_leg: {phi_il: -1.988746626971976, dphi_il: 0.3805504465987321, bias: 0.641565531722621}
      stance_knee: {phi_k_st: -3.5026646892511883, dphi_k_st: -2.7630882679933872, bias: 2.6979384294846835}
      swing_knee: {phi_k_sw: -1.2947324523476418, dphi_k_sw: -0.3587054320572256, bias: 0.26785976978097664}
      stance_ankle: {phi_a_st: -1.9808450706063425, dphi_a_st: -0.06010938668680123, bias: -1.722545996420046}
      swing_ankle: {phi_a_sw: -0.8126685241841956, dphi_a_sw: 0.10125930174708882, bias: -0.39526069552619303}
    init:
      upper_body: {phi_b: 0.1438479371507779, dphi_b: 0.7421274562327096, bias: 0.2807374086176668}
      inter_leg: {phi_il: 1.5140587858683692, dphi_il: -1.6483720750438156, bias: 1.3105391680028162}
      stance_knee: {phi_k_st: -0.8831569500060447, dphi_k_st: -0.5986280208961469, bias: 1.208343591442507}
      swing_knee: {phi_k_sw: 0.4930016689807717, dphi_k_sw: -0.6944781312048101, bias: -0.5152870288876016}
      stance_ankle: {phi_a_st: 0.12708291353145698, dphi_a_st: -0.42688046710137567, bias: 0.6262546847830721}
      swing_ankle: {phi_a_sw: 0.41575078557971146, dphi_a_sw: -0.9850420860029783, bias: 0.9050351112158267}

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
    t_init: 1.3914980276300593
    learning_rates: {upper_body: 0.21616874206546666, inter_leg: 0.08143014021834577, stance_knee: 0.43701213286062907, swing_knee: 0.1847112432237321, stance_ankle: 0.038815185756126, swing_ankle: 0.00795679239294083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.572904096541918, dphi_b: 0.45323357371373585, bias: -0.3631468545277273}
      inter_leg: {phi_il: -2.024921337652377, dphi_il: 0.38137684195528526, bias: 0.643544637877429}
      stance_knee: {phi_k_st: -3.5297298146550187, dphi_k_st: -2.775283303363224, bias: 2.7103339955772356}
      swing_knee: {phi_k_sw: -1.2971733180126657, dphi_k_sw: -0.38183139357765583, bias: 0.2773203821595814}
      stance_ankle: {phi_a_st: -1.950197111933494, dphi_a_st: -0.20813793570214262, bias: -1.7210959316721854}
      swing_ankle: {phi_a_sw: -0.8127766090519455, dphi_a_sw: 0.10150248967509473, bias: -0.3947806962007775}
    init:
      upper_body: {phi_b: 0.347026547508745, dphi_b: 0.7565481666027745, bias: 0.17603878870313566}
      inter_leg: {phi_il: 1.5091674477542014, dphi_il: -1.6323940437400113, bias: 1.3178905037743696}
      stance_knee: {phi_k_st: -0.8777485638924296, dphi_k_st: -0.6177616601387744, bias: 1.2076937280329432}
      swing_knee: {phi_k_sw: 0.5087862702971039, dphi_k_sw: -0.6853824697921507, bias: -0.5730257155075474}
      stance_ankle: {phi_a_st: 0.10906351946681042, dphi_a_st: -0.4579517012594099, bias: 0.6281741828989457}
      swing_ankle: {phi_a_sw: 0.41599328879367464, dphi_a_sw: -0.9846128957316328, bias: 0.9044986583961737}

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
    t_init: 1.434048081800046
    learning_rates: {upper_body: 0.48890480308713036, inter_leg: 0.018351024117677472, stance_knee: 0.05878906410596607, swing_knee: 0.09076640070727465, stance_ankle: 0.08148028595799209, swing_ankle: 0.02265899263309805}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.397684062173291, dphi_b: 0.4516915908162713, bias: -0.3147988132030984}
      inter_leg: {phi_il: -1.9684818516318814, dphi_il: 0.3907778090644697, bias: 0.6623820344311724}
      stance_knee: {phi_k_st: -3.5063704793695254, dphi_k_st: -2.730826364445901, bias: 2.5916473693211137}
      swing_knee: {phi_k_sw: -1.2735051192546254, dphi_k_sw: -0.3566252332352291, bias: 0.24654792656318897}
      stance_ankle: {phi_a_st: -1.9730199103558645, dphi_a_st: -0.1419416669710596, bias: -1.7019567297711211}
      swing_ankle: {phi_a_sw: -0.8180295450638371, dphi_a_sw: 0.09493963405379105, bias: -0.40679346386135845}
    init:
      upper_body: {phi_b: 0.2852167704205166, dphi_b: 0.768917342215404, bias: 0.39300863933098074}
      inter_leg: {phi_il: 1.5378875986825888, dphi_il: -1.6523901593522656, bias: 1.2879115655754585}
      stance_knee: {phi_k_st: -0.8067435546128663, dphi_k_st: -0.3287809044667755, bias: 1.137283315481703}
      swing_knee: {phi_k_sw: 0.44373521830805784, dphi_k_sw: -0.685345182406002, bias: -0.5949432375145063}
      stance_ankle: {phi_a_st: 0.12761453266317285, dphi_a_st: -0.5126067839739405, bias: 0.5151914974111808}
      swing_ankle: {phi_a_sw: 0.352316288575885, dphi_a_sw: -0.9891204993385174, bias: 0.8867287868154168}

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
    t_init: 1.4500308701991051
    learning_rates: {upper_body: 0.08317734096092884, inter_leg: 0.04424133567376733, stance_knee: 0.4732674654043189, swing_knee: 0.05715466165970247, stance_ankle: 0.1023683407379494, swing_ankle: 0.09167825318216842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6179402345092624, dphi_b: 0.5102097563134997, bias: -0.3850054271784734}
      inter_leg: {phi_il: -1.9885503405228926, dphi_il: 0.3823259454422153, bias: 0.6658095636340486}
      stance_knee: {phi_k_st: -3.482229802203775, dphi_k_st: -2.776486250016718, bias: 2.6060753495764666}
      swing_knee: {phi_k_sw: -1.2837637450078923, dphi_k_sw: -0.3788941830064333, bias: 0.2409074671454833}
      stance_ankle: {phi_a_st: -1.9964814248684495, dphi_a_st: -0.1842846571256616, bias: -1.7223470862379187}
      swing_ankle: {phi_a_sw: -0.8538657484526481, dphi_a_sw: 0.10533459981212923, bias: -0.3818343346476543}
    init:
      upper_body: {phi_b: 0.36852058245713953, dphi_b: 0.8089024681720289, bias: 0.3010542222202851}
      inter_leg: {phi_il: 1.5107155992525996, dphi_il: -1.6510979963066865, bias: 1.2876659772003352}
      stance_knee: {phi_k_st: -0.8495622713253861, dphi_k_st: -0.6187580471854648, bias: 1.10928342975395}
      swing_knee: {phi_k_sw: 0.4484237484213929, dphi_k_sw: -0.681701570331424, bias: -0.5863284917964733}
      stance_ankle: {phi_a_st: 0.12590839979550367, dphi_a_st: -0.4630600318454927, bias: 0.62314792762269}
      swing_ankle: {phi_a_sw: 0.4327815525941334, dphi_a_sw: -0.9818321666425784, bias: 0.9029808403214172}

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
    t_init: 1.4279760362803793
    learning_rates: {upper_body: 0.6689646599577949, inter_leg: 0.004739365081322833, stance_knee: 0.29732007077616707, swing_knee: 0.018436258091206692, stance_ankle: 0.14575020286519635, swing_ankle: 0.04943875727442597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7135578304607204, dphi_b: 0.5226139558403686, bias: -0.39916016804263976}
      inter_leg: {phi_il: -1.977449234645098, dphi_il: 0.38585601905189526, bias: 0.6591155884181382}
      stance_knee: {phi_k_st: -3.444850332139354, dphi_k_st: -2.7461645147900438, bias: 2.5747730208692223}
      swing_knee: {phi_k_sw: -1.2835259951304845, dphi_k_sw: -0.38186797964509755, bias: 0.229719152933826}
      stance_ankle: {phi_a_st: -1.9720964567412689, dphi_a_st: -0.22580336066640946, bias: -1.7370271182268326}
      swing_ankle: {phi_a_sw: -0.8155302765861375, dphi_a_sw: 0.09686224970434626, bias: -0.39939865681336767}
    init:
      upper_body: {phi_b: 0.39889460939909027, dphi_b: 0.8112487423005011, bias: 0.2816437422328037}
      inter_leg: {phi_il: 1.5667226136690648, dphi_il: -1.6553694770162322, bias: 1.288779398157058}
      stance_knee: {phi_k_st: -0.8175584303723876, dphi_k_st: -0.5785421346749635, bias: 1.161083751026301}
      swing_knee: {phi_k_sw: 0.44653792664770003, dphi_k_sw: -0.6843108237040937, bias: -0.5963598812252129}
      stance_ankle: {phi_a_st: 0.12551306286679934, dphi_a_st: -0.41134613871597764, bias: 0.6023649329048752}
      swing_ankle: {phi_a_sw: 0.37928160719037346, dphi_a_sw: -0.9847857086949585, bias: 0.9046977562972469}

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
    t_init: 1.4937144902832369
    learning_rates: {upper_body: 0.770418843090258, inter_leg: 0.12164757574058024, stance_knee: 0.4325402525083487, swing_knee: 0.16090360723070876, stance_ankle: 0.16232055934167453, swing_ankle: 0.0133218150899716}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5843238088249147, dphi_b: 0.4603512541612163, bias: -0.36445885376568343}
      inter_leg: {phi_il: -1.9925499135844829, dphi_il: 0.36269720493437974, bias: 0.6549899672212083}
      stance_knee: {phi_k_st: -3.328306833201744, dphi_k_st: -2.442723259304175, bias: 2.5513376824414555}
      swing_knee: {phi_k_sw: -1.2858935581308144, dphi_k_sw: -0.38256635268605166, bias: 0.24412498476063527}
      stance_ankle: {phi_a_st: -1.943184514871673, dphi_a_st: -0.25002608914799745, bias: -1.8525590364547038}
      swing_ankle: {phi_a_sw: -0.8009123725963039, dphi_a_sw: 0.09950905217639254, bias: -0.3788264990737605}
    init:
      upper_body: {phi_b: 0.34269852035475146, dphi_b: 0.7111035027623146, bias: 0.24395186412748043}
      inter_leg: {phi_il: 1.5175749874111573, dphi_il: -1.616985491664975, bias: 1.2985835553185994}
      stance_knee: {phi_k_st: -1.0054821115940453, dphi_k_st: -0.3801804373508519, bias: 1.1399783492076982}
      swing_knee: {phi_k_sw: 0.44868856983959343, dphi_k_sw: -0.6944938154986128, bias: -0.5755717667854046}
      stance_ankle: {phi_a_st: 0.10216344966520272, dphi_a_st: -0.43561794036628115, bias: 0.47113843503750186}
      swing_ankle: {phi_a_sw: 0.4137723364259498, dphi_a_sw: -0.9883216340858457, bias: 0.9107224737806259}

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
    t_init: 1.4375335111195235
    learning_rates: {upper_body: 0.7734765795290596, inter_leg: 0.0374576999325392, stance_knee: 0.23798491113379688, swing_knee: 0.04618787049527727, stance_ankle: 0.10856622013214061, swing_ankle: 0.030229484682344356}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5478176874672618, dphi_b: 0.6010469564967376, bias: -0.3677352809829635}
      inter_leg: {phi_il: -1.9709793213059117, dphi_il: 0.40168949011058863, bias: 0.6533275601387447}
      stance_knee: {phi_k_st: -3.3271368312725986, dphi_k_st: -2.7373543635198048, bias: 2.5470488734937153}
      swing_knee: {phi_k_sw: -1.3073115554845205, dphi_k_sw: -0.37683871610456104, bias: 0.28649924765099677}
      stance_ankle: {phi_a_st: -1.9443462133080631, dphi_a_st: -0.2088742571133528, bias: -1.7023670207133128}
      swing_ankle: {phi_a_sw: -0.8301882244962467, dphi_a_sw: 0.1019884235678378, bias: -0.42631844181458756}
    init:
      upper_body: {phi_b: 0.251538980444308, dphi_b: 0.8767142579409767, bias: 0.23078031715473987}
      inter_leg: {phi_il: 1.5499516911034976, dphi_il: -1.6332975211187877, bias: 1.298124640130512}
      stance_knee: {phi_k_st: -0.9604168185237083, dphi_k_st: -0.6312443215511908, bias: 1.1196808992315228}
      swing_knee: {phi_k_sw: 0.5125780046855472, dphi_k_sw: -0.6716425844143543, bias: -0.5931236438181194}
      stance_ankle: {phi_a_st: 0.10625713850559923, dphi_a_st: -0.46035328324049296, bias: 0.6580724577003535}
      swing_ankle: {phi_a_sw: 0.3676507294059008, dphi_a_sw: -0.982781984162798, bias: 0.8870668231473844}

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
    t_init: 1.478729299829142
    learning_rates: {upper_body: 0.20015632237196682, inter_leg: 0.10615858557001795, stance_knee: 0.2589951556689197, swing_knee: 0.2775410128183568, stance_ankle: 0.24565744415907576, swing_ankle: 0.007597939978819787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5034668415236527, dphi_b: 0.4573963809753498, bias: -0.41135395260863356}
      inter_leg: {phi_il: -1.9774938315152792, dphi_il: 0.4048595802653309, bias: 0.6426847127448078}
      stance_knee: {phi_k_st: -3.5173531558384754, dphi_k_st: -2.738912522602824, bias: 2.526026323435788}
      swing_knee: {phi_k_sw: -1.2591640183245176, dphi_k_sw: -0.3856225995919147, bias: 0.23818404103482127}
      stance_ankle: {phi_a_st: -1.9653124885775042, dphi_a_st: -0.1859338027473396, bias: -1.683316009435791}
      swing_ankle: {phi_a_sw: -0.8128998521178565, dphi_a_sw: 0.10208422735498943, bias: -0.3869824065232184}
    init:
      upper_body: {phi_b: 0.23764638923861786, dphi_b: 0.7347074126096854, bias: 0.3010774454602518}
      inter_leg: {phi_il: 1.572256330211174, dphi_il: -1.6282319750893608, bias: 1.2881541429780214}
      stance_knee: {phi_k_st: -0.8342567925354556, dphi_k_st: -0.2827265545365338, bias: 1.1608590887589876}
      swing_knee: {phi_k_sw: 0.45096785864212374, dphi_k_sw: -0.6792096298487846, bias: -0.5763024441891494}
      stance_ankle: {phi_a_st: 0.12259942305497878, dphi_a_st: -0.47703751088899515, bias: 0.6270734080916895}
      swing_ankle: {phi_a_sw: 0.4185534202996463, dphi_a_sw: -0.9855615968808875, bias: 0.8983224159268933}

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
    t_init: 1.4745017177117021
    learning_rates: {upper_body: 0.7412328551443108, inter_leg: 0.09262805140632614, stance_knee: 0.3379032894017498, swing_knee: 0.017650313421353675, stance_ankle: 0.02045359582701925, swing_ankle: 0.06834180097688693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5793529084005191, dphi_b: 0.5596899519990847, bias: -0.39051442415654697}
      inter_leg: {phi_il: -1.9801419480777513, dphi_il: 0.3843563099778595, bias: 0.6509142229355169}
      stance_knee: {phi_k_st: -3.479656454590332, dphi_k_st: -2.73870200932509, bias: 2.701573668999013}
      swing_knee: {phi_k_sw: -1.3035319067518945, dphi_k_sw: -0.38202499817455476, bias: 0.24750679883429325}
      stance_ankle: {phi_a_st: -1.961730900623466, dphi_a_st: -0.24603107627089443, bias: -1.8688199265782957}
      swing_ankle: {phi_a_sw: -0.8185409210878197, dphi_a_sw: 0.10252662115511597, bias: -0.3942694585475796}
    init:
      upper_body: {phi_b: 0.3917705407817905, dphi_b: 0.7291838707236503, bias: 0.264750806249463}
      inter_leg: {phi_il: 1.5620553600878406, dphi_il: -1.6582761714603806, bias: 1.3211551571736486}
      stance_knee: {phi_k_st: -0.9369501543366707, dphi_k_st: -0.2628405138363246, bias: 1.1268802196540717}
      swing_knee: {phi_k_sw: 0.4391004247409799, dphi_k_sw: -0.683760426254708, bias: -0.5936988543543004}
      stance_ankle: {phi_a_st: 0.12363078701113954, dphi_a_st: -0.479687638531792, bias: 0.5138820930631222}
      swing_ankle: {phi_a_sw: 0.4010432647374776, dphi_a_sw: -0.9798733550919924, bias: 0.910395758230221}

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
    t_init: 1.3799215226377548
    learning_rates: {upper_body: 0.7234284567600252, inter_leg: 0.048265168914826906, stance_knee: 0.30260059719598464, swing_knee: 0.12152272594717811, stance_ankle: 0.2432696542933948, swing_ankle: 0.10062264463707796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6469824387321528, dphi_b: 0.5392639569841575, bias: -0.3595931745577664}
      inter_leg: {phi_il: -1.9760206711393642, dphi_il: 0.382485282227783, bias: 0.6438898299107405}
      stance_knee: {phi_k_st: -3.47263929210739, dphi_k_st: -2.684400565498594, bias: 2.6039478538438954}
      swing_knee: {phi_k_sw: -1.309192314579753, dphi_k_sw: -0.38957832148513716, bias: 0.22780729713665993}
      stance_ankle: {phi_a_st: -1.9665962068566476, dphi_a_st: -0.24790497464070257, bias: -1.7504755285313103}
      swing_ankle: {phi_a_sw: -0.8049980565321352, dphi_a_sw: 0.09932841414579577, bias: -0.3968828228364561}
    init:
      upper_body: {phi_b: 0.3491319988766251, dphi_b: 0.9176242096327794, bias: 0.2604878761169245}
      inter_leg: {phi_il: 1.567647556701958, dphi_il: -1.6298647366602768, bias: 1.311800037901363}
      stance_knee: {phi_k_st: -0.9108985614840995, dphi_k_st: -0.29883297217706895, bias: 1.142171676970776}
      swing_knee: {phi_k_sw: 0.457537411043351, dphi_k_sw: -0.6798675751984086, bias: -0.5926819177475166}
      stance_ankle: {phi_a_st: 0.1386609561048386, dphi_a_st: -0.3875167698737242, bias: 0.6544220850955557}
      swing_ankle: {phi_a_sw: 0.41874490142440157, dphi_a_sw: -1.00529863388176, bias: 0.9054066924014106}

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
    t_init: 1.3965604173077377
    learning_rates: {upper_body: 0.8133133822565687, inter_leg: 0.042666216265517067, stance_knee: 0.16982522033382336, swing_knee: 0.2970940915023872, stance_ankle: 0.03190213432818996, swing_ankle: 0.06597554839927808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.570940184149682, dphi_b: 0.44110764520742685, bias: -0.41972353388633876}
      inter_leg: {phi_il: -1.9824579640640263, dphi_il: 0.3969019856755161, bias: 0.649000778977724}
      stance_knee: {phi_k_st: -3.4832090761078023, dphi_k_st: -2.7465534748208733, bias: 2.5060502262490623}
      swing_knee: {phi_k_sw: -1.2806446559136826, dphi_k_sw: -0.3685754787851471, bias: 0.24251717689011684}
      stance_ankle: {phi_a_st: -1.9507905100360596, dphi_a_st: -0.18358091973108398, bias: -1.853297134386765}
      swing_ankle: {phi_a_sw: -0.8173240577593088, dphi_a_sw: 0.10106277584994816, bias: -0.39642105165003205}
    init:
      upper_body: {phi_b: 0.20142721244482442, dphi_b: 0.8731328258446068, bias: 0.2435231979092091}
      inter_leg: {phi_il: 1.5764310011471447, dphi_il: -1.62830273409591, bias: 1.2913348654996033}
      stance_knee: {phi_k_st: -0.9648974916075489, dphi_k_st: -0.2775258556232273, bias: 1.1823250462713994}
      swing_knee: {phi_k_sw: 0.45090270189164183, dphi_k_sw: -0.6668882203073945, bias: -0.5763507615257285}
      stance_ankle: {phi_a_st: 0.14162160527948991, dphi_a_st: -0.4945748794502941, bias: 0.5323770600409713}
      swing_ankle: {phi_a_sw: 0.41381381086151603, dphi_a_sw: -0.9961278005046591, bias: 0.9084413957910965}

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
    t_init: 1.3930477228878282
    learning_rates: {upper_body: 0.047028662554266576, inter_leg: 0.05197508709691596, stance_knee: 0.19570977855117808, swing_knee: 0.23674635903068142, stance_ankle: 0.42699945815407164, swing_ankle: 0.04329765220081059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6341083392971238, dphi_b: 0.5172908317174004, bias: -0.4474608434745037}
      inter_leg: {phi_il: -1.9831543352340704, dphi_il: 0.39413731314690365, bias: 0.6413463141706919}
      stance_knee: {phi_k_st: -3.595965723625836, dphi_k_st: -2.7609002642556013, bias: 2.52326414723237}
      swing_knee: {phi_k_sw: -1.2500280146239457, dphi_k_sw: -0.3970969767394356, bias: 0.25799019490924335}
      stance_ankle: {phi_a_st: -1.9204627986417977, dphi_a_st: -0.18696883813250723, bias: -1.6301478143271597}
      swing_ankle: {phi_a_sw: -0.820351502109026, dphi_a_sw: 0.10751821931279741, bias: -0.39460831786970924}
    init:
      upper_body: {phi_b: 0.343770070928617, dphi_b: 0.7522996777037224, bias: 0.3141279874360534}
      inter_leg: {phi_il: 1.5656485008943475, dphi_il: -1.6503035037920022, bias: 1.2912040047789843}
      stance_knee: {phi_k_st: -0.818737587937296, dphi_k_st: -0.2745607333947397, bias: 1.2060447158578675}
      swing_knee: {phi_k_sw: 0.433797106973435, dphi_k_sw: -0.6484414669996665, bias: -0.5928547476810423}
      stance_ankle: {phi_a_st: 0.12654484823489037, dphi_a_st: -0.4752673678840587, bias: 0.5849434696607605}
      swing_ankle: {phi_a_sw: 0.40687229777385736, dphi_a_sw: -0.9790225617032847, bias: 0.8861157142419244}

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
    t_init: 1.4231840428580447
    learning_rates: {upper_body: 0.7632580516728782, inter_leg: 0.2713443029694973, stance_knee: 0.21847947889566127, swing_knee: 0.07572912538521956, stance_ankle: 0.3007752808591132, swing_ankle: 0.04424551957420156}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5918527600966592, dphi_b: 0.5652937374919418, bias: -0.35943954793365984}
      inter_leg: {phi_il: -1.9852681677302961, dphi_il: 0.3459971747153381, bias: 0.5903628786583704}
      stance_knee: {phi_k_st: -3.461517537079375, dphi_k_st: -2.774791677617944, bias: 2.61108846467626}
      swing_knee: {phi_k_sw: -1.2708009443291715, dphi_k_sw: -0.38751602382203165, bias: 0.23202148446463416}
      stance_ankle: {phi_a_st: -1.992367686201363, dphi_a_st: -0.1838058783298684, bias: -1.6570137442058865}
      swing_ankle: {phi_a_sw: -0.8083889600839567, dphi_a_sw: 0.10001938824746029, bias: -0.39313935851337284}
    init:
      upper_body: {phi_b: 0.4371301300067009, dphi_b: 0.9060044034506416, bias: 0.1844902035524603}
      inter_leg: {phi_il: 1.5766344843770908, dphi_il: -1.6384168380751727, bias: 1.3274420115278256}
      stance_knee: {phi_k_st: -0.9084787798645699, dphi_k_st: -0.5549183923558119, bias: 1.1307586192730523}
      swing_knee: {phi_k_sw: 0.43804510450861134, dphi_k_sw: -0.6673122368196143, bias: -0.584252670713739}
      stance_ankle: {phi_a_st: 0.05364851855535425, dphi_a_st: -0.41682441152550986, bias: 0.538415762933439}
      swing_ankle: {phi_a_sw: 0.4222559918714022, dphi_a_sw: -1.006652317952131, bias: 0.9055509145366767}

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
    t_init: 1.485182374200755
    learning_rates: {upper_body: 0.6926096164551654, inter_leg: 0.016636244645996348, stance_knee: 0.36201508567637725, swing_knee: 0.13933650500267908, stance_ankle: 0.050772015492335426, swing_ankle: 0.10174945125552148}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4012653154648322, dphi_b: 0.4488826716167112, bias: -0.2901150195554475}
      inter_leg: {phi_il: -1.9736601996197602, dphi_il: 0.40841640522904515, bias: 0.6433032719485857}
      stance_knee: {phi_k_st: -3.480513532245316, dphi_k_st: -2.7003207408882988, bias: 2.5843836435124685}
      swing_knee: {phi_k_sw: -1.2761024731621835, dphi_k_sw: -0.3769609459793079, bias: 0.2251059645217685}
      stance_ankle: {phi_a_st: -1.961689321369691, dphi_a_st: -0.2347656439002762, bias: -1.8750348429388948}
      swing_ankle: {phi_a_sw: -0.8018909410645645, dphi_a_sw: 0.11270390632164483, bias: -0.39284328839485266}
    init:
      upper_body: {phi_b: 0.24935975333483565, dphi_b: 0.7075397453356482, bias: 0.3132798630972694}
      inter_leg: {phi_il: 1.573941504562272, dphi_il: -1.6300270378427002, bias: 1.3095522031286713}
      stance_knee: {phi_k_st: -0.8340276560287018, dphi_k_st: -0.2938358922836009, bias: 1.1616722630816987}
      swing_knee: {phi_k_sw: 0.45014796225456866, dphi_k_sw: -0.666777554958846, bias: -0.5994884737540419}
      stance_ankle: {phi_a_st: 0.1321425243417665, dphi_a_st: -0.4202978980645731, bias: 0.550544158967012}
      swing_ankle: {phi_a_sw: 0.4083131644825476, dphi_a_sw: -1.0091268137286231, bias: 0.907121946359703}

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
    t_init: 1.4551835300499443
    learning_rates: {upper_body: 0.1373535333975811, inter_leg: 0.06826256651035706, stance_knee: 0.4255503989718452, swing_knee: 0.3585841843443792, stance_ankle: 0.11336032555065144, swing_ankle: 0.070167056674162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4771913856163306, dphi_b: 0.5403342198078238, bias: -0.4216080961158651}
      inter_leg: {phi_il: -2.0300516680959415, dphi_il: 0.38838918967822356, bias: 0.6177503103303478}
      stance_knee: {phi_k_st: -3.456880601907468, dphi_k_st: -2.690167265004673, bias: 2.7108071626511774}
      swing_knee: {phi_k_sw: -1.31270705231668, dphi_k_sw: -0.38623541115993626, bias: 0.27074913990250665}
      stance_ankle: {phi_a_st: -2.0312820786829247, dphi_a_st: -0.19126746363858543, bias: -1.7814845717120833}
      swing_ankle: {phi_a_sw: -0.8161725520845572, dphi_a_sw: 0.10850382740767398, bias: -0.3942194692101701}
    init:
      upper_body: {phi_b: 0.36969113695344546, dphi_b: 0.8312309168383409, bias: 0.30521090781604104}
      inter_leg: {phi_il: 1.493267121894416, dphi_il: -1.6675786721834762, bias: 1.3179403412580875}
      stance_knee: {phi_k_st: -0.901185047672572, dphi_k_st: -0.2752214507448238, bias: 1.2319753977272663}
      swing_knee: {phi_k_sw: 0.48571870489699465, dphi_k_sw: -0.6668684335484575, bias: -0.6409397080167976}
      stance_ankle: {phi_a_st: 0.1320560367546934, dphi_a_st: -0.4499801996616635, bias: 0.6604127973737522}
      swing_ankle: {phi_a_sw: 0.36173818651585216, dphi_a_sw: -0.979224617207185, bias: 0.899371083177137}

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
    t_init: 1.4455463198142318
    learning_rates: {upper_body: 0.2621284304167889, inter_leg: 0.016124382785279577, stance_knee: 0.2844220268536196, swing_knee: 0.10784481414553686, stance_ankle: 0.09272405210840504, swing_ankle: 0.11257701360240199}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6535127625014863, dphi_b: 0.5369231167599914, bias: -0.43010276458976227}
      inter_leg: {phi_il: -1.9828564155883006, dphi_il: 0.39380721068094404, bias: 0.6468285945244671}
      stance_knee: {phi_k_st: -3.432171583339618, dphi_k_st: -2.7419755964716055, bias: 2.6097744183315084}
      swing_knee: {phi_k_sw: -1.2981573537235296, dphi_k_sw: -0.3684537209497406, bias: 0.24855209918653054}
      stance_ankle: {phi_a_st: -1.9695324582727018, dphi_a_st: -0.18894845381230688, bias: -1.7333209189945284}
      swing_ankle: {phi_a_sw: -0.8118969985504314, dphi_a_sw: 0.09735115179915195, bias: -0.40159371910333996}
    init:
      upper_body: {phi_b: 0.33957490768437293, dphi_b: 0.776420314223608, bias: 0.31498426516089745}
      inter_leg: {phi_il: 1.5652393817643377, dphi_il: -1.6503059849073736, bias: 1.3136443434005214}
      stance_knee: {phi_k_st: -0.956282467792953, dphi_k_st: -0.2697335009315059, bias: 1.162347466267302}
      swing_knee: {phi_k_sw: 0.41786923669474385, dphi_k_sw: -0.6726724540746202, bias: -0.5952039365302799}
      stance_ankle: {phi_a_st: 0.12371361621577864, dphi_a_st: -0.46515472778986394, bias: 0.6578495277382848}
      swing_ankle: {phi_a_sw: 0.4091347114081099, dphi_a_sw: -0.9807488706192204, bias: 0.8988375848598447}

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
    t_init: 1.4455463198142318
    learning_rates: {upper_body: 0.2621284304167889, inter_leg: 0.016124382785279577, stance_knee: 0.2844220268536196, swing_knee: 0.10784481414553686, stance_ankle: 0.09272405210840504, swing_ankle: 0.11257701360240199}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6535127625014863, dphi_b: 0.5369231167599914, bias: -0.43010276458976227}
      inter_leg: {phi_il: -1.9828564155883006, dphi_il: 0.39380721068094404, bias: 0.6468285945244671}
      stance_knee: {phi_k_st: -3.432171583339618, dphi_k_st: -2.7419755964716055, bias: 2.6097744183315084}
      swing_knee: {phi_k_sw: -1.2981573537235296, dphi_k_sw: -0.3684537209497406, bias: 0.24855209918653054}
      stance_ankle: {phi_a_st: -1.9695324582727018, dphi_a_st: -0.18894845381230688, bias: -1.7333209189945284}
      swing_ankle: {phi_a_sw: -0.8118969985504314, dphi_a_sw: 0.09735115179915195, bias: -0.40159371910333996}
    init:
      upper_body: {phi_b: 0.33957490768437293, dphi_b: 0.776420314223608, bias: 0.31498426516089745}
      inter_leg: {phi_il: 1.5652393817643377, dphi_il: -1.6503059849073736, bias: 1.3136443434005214}
      stance_knee: {phi_k_st: -0.956282467792953, dphi_k_st: -0.2697335009315059, bias: 1.162347466267302}
      swing_knee: {phi_k_sw: 0.41786923669474385, dphi_k_sw: -0.6726724540746202, bias: -0.5952039365302799}
      stance_ankle: {phi_a_st: 0.12371361621577864, dphi_a_st: -0.46515472778986394, bias: 0.6578495277382848}
      swing_ankle: {phi_a_sw: 0.4091347114081099, dphi_a_sw: -0.9807488706192204, bias: 0.8988375848598447}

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
    t_init: 1.428049992589876
    learning_rates: {upper_body: 0.2598460986622507, inter_leg: 0.05303147905821465, stance_knee: 0.16259913555830824, swing_knee: 0.06068218827388161, stance_ankle: 0.10801739294081118, swing_ankle: 0.02292865028503227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.479803727875896, dphi_b: 0.5273547469231644, bias: -0.41451880809667735}
      inter_leg: {phi_il: -1.962063193720126, dphi_il: 0.34488464914034156, bias: 0.6241565141276113}
      stance_knee: {phi_k_st: -3.4567289402123587, dphi_k_st: -2.700056756345661, bias: 2.5567823299176915}
      swing_knee: {phi_k_sw: -1.3188333318073056, dphi_k_sw: -0.3734858667025416, bias: 0.1960371931938768}
      stance_ankle: {phi_a_st: -1.9798713421148022, dphi_a_st: -0.22952814747644984, bias: -1.6334274327993614}
      swing_ankle: {phi_a_sw: -0.7991751007185286, dphi_a_sw: 0.10743447910565913, bias: -0.38653548948337124}
    init:
      upper_body: {phi_b: 0.3693200817794315, dphi_b: 0.8535766902810705, bias: 0.3261194539375684}
      inter_leg: {phi_il: 1.5636798460031174, dphi_il: -1.6216531050545329, bias: 1.3181650190678569}
      stance_knee: {phi_k_st: -0.9676334294523294, dphi_k_st: -0.2592112779014225, bias: 1.1859662463870095}
      swing_knee: {phi_k_sw: 0.5598300090733599, dphi_k_sw: -0.6661241040576522, bias: -0.5471568749769956}
      stance_ankle: {phi_a_st: 0.15743871078942706, dphi_a_st: -0.4368986009276917, bias: 0.6102610914917095}
      swing_ankle: {phi_a_sw: 0.40149271696525257, dphi_a_sw: -0.9835681477507304, bias: 0.8968348245332888}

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
    t_init: 1.4703556979571895
    learning_rates: {upper_body: 0.7085018733058513, inter_leg: 0.017409374184096715, stance_knee: 0.3939392393058112, swing_knee: 0.1876137032948405, stance_ankle: 0.14995772369345198, swing_ankle: 0.04256074741548623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.624946869522092, dphi_b: 0.4276304554472675, bias: -0.3312325954557054}
      inter_leg: {phi_il: -1.970970315512628, dphi_il: 0.36498469299319286, bias: 0.6063238109108896}
      stance_knee: {phi_k_st: -3.2778725881282345, dphi_k_st: -2.7983048497563443, bias: 2.5520760399600473}
      swing_knee: {phi_k_sw: -1.3108881078162233, dphi_k_sw: -0.42788921111477907, bias: 0.23966764906793012}
      stance_ankle: {phi_a_st: -2.0092702226380172, dphi_a_st: -0.1786758172334237, bias: -1.6815764735912342}
      swing_ankle: {phi_a_sw: -0.8108042283868687, dphi_a_sw: 0.09798758664793278, bias: -0.39767895102653766}
    init:
      upper_body: {phi_b: 0.46400879162743847, dphi_b: 0.755182781607819, bias: 0.2065674547286629}
      inter_leg: {phi_il: 1.567777915219569, dphi_il: -1.619645231637713, bias: 1.3256833051929389}
      stance_knee: {phi_k_st: -0.9695293499228833, dphi_k_st: -0.27264162698711, bias: 1.115048254180724}
      swing_knee: {phi_k_sw: 0.5110766650398378, dphi_k_sw: -0.6860502518991252, bias: -0.5640297944064276}
      stance_ankle: {phi_a_st: 0.13560235081584254, dphi_a_st: -0.48097533347594207, bias: 0.5420027942173302}
      swing_ankle: {phi_a_sw: 0.3944234011658754, dphi_a_sw: -0.976794928154178, bias: 0.8885745800761}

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
    t_init: 1.4368156458946997
    learning_rates: {upper_body: 0.18739183911632956, inter_leg: 0.056865595026625415, stance_knee: 0.5694695967084878, swing_knee: 0.09305120151289409, stance_ankle: 0.2995598511909731, swing_ankle: 0.11479956309603825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.599078886621907, dphi_b: 0.5779987538560202, bias: -0.36064360319052163}
      inter_leg: {phi_il: -2.003110995070091, dphi_il: 0.3424241904434363, bias: 0.6508161654605675}
      stance_knee: {phi_k_st: -3.5211477501309303, dphi_k_st: -2.6504294400589097, bias: 2.611673970431834}
      swing_knee: {phi_k_sw: -1.2606888219005368, dphi_k_sw: -0.3690871526455955, bias: 0.23471980255549754}
      stance_ankle: {phi_a_st: -1.9881035581812687, dphi_a_st: -0.15460458572621655, bias: -1.7396549484066621}
      swing_ankle: {phi_a_sw: -0.8316332712656115, dphi_a_sw: 0.09947286560925056, bias: -0.418255939686036}
    init:
      upper_body: {phi_b: 0.363546711912564, dphi_b: 0.831105385749315, bias: 0.273549039540196}
      inter_leg: {phi_il: 1.5256428077270658, dphi_il: -1.6136585458718136, bias: 1.3210734022514121}
      stance_knee: {phi_k_st: -0.936720455674713, dphi_k_st: -0.5205424147823449, bias: 1.1586312412836066}
      swing_knee: {phi_k_sw: 0.4503048834119671, dphi_k_sw: -0.6681866966271828, bias: -0.5716039206665894}
      stance_ankle: {phi_a_st: 0.11829348113310749, dphi_a_st: -0.5179025227807271, bias: 0.640545881262488}
      swing_ankle: {phi_a_sw: 0.4272716677493426, dphi_a_sw: -1.00779967854225, bias: 0.9087622482437137}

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
    t_init: 1.5395192500043122
    learning_rates: {upper_body: 0.7833988778821037, inter_leg: 0.09361559923326311, stance_knee: 0.4271923683761172, swing_knee: 0.11965066172662225, stance_ankle: 0.07612503518387465, swing_ankle: 0.07370345609605672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.8097472325959216, dphi_b: 0.43294138280841565, bias: -0.36149131869782947}
      inter_leg: {phi_il: -2.0155586125583613, dphi_il: 0.3461903783946241, bias: 0.6454651872527752}
      stance_knee: {phi_k_st: -3.3475439369224884, dphi_k_st: -2.646120237767869, bias: 2.6768463115071146}
      swing_knee: {phi_k_sw: -1.2810514903625483, dphi_k_sw: -0.3575541566573989, bias: 0.28284211167634044}
      stance_ankle: {phi_a_st: -1.9700108479907679, dphi_a_st: -0.17556199029331385, bias: -1.8749106237562034}
      swing_ankle: {phi_a_sw: -0.7995584419592483, dphi_a_sw: 0.10030437257037733, bias: -0.38656287467402284}
    init:
      upper_body: {phi_b: 0.47276195316989295, dphi_b: 0.9498632962398411, bias: 0.2900315123105935}
      inter_leg: {phi_il: 1.5190637449489592, dphi_il: -1.6083874098271111, bias: 1.2799256537994197}
      stance_knee: {phi_k_st: -0.9245842652400841, dphi_k_st: -0.5475477827520716, bias: 1.1512154073215333}
      swing_knee: {phi_k_sw: 0.46557572788615503, dphi_k_sw: -0.693347691683176, bias: -0.558960202149561}
      stance_ankle: {phi_a_st: 0.11904987069804698, dphi_a_st: -0.5001048893868263, bias: 0.5086074782058003}
      swing_ankle: {phi_a_sw: 0.4211281562584744, dphi_a_sw: -0.9706258276753525, bias: 0.8940774580601364}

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
    t_init: 1.5074770890180822
    learning_rates: {upper_body: 0.4555274048132328, inter_leg: 0.07697974336712082, stance_knee: 0.4774356924536248, swing_knee: 0.10563500687584285, stance_ankle: 0.2933570764776264, swing_ankle: 0.15287773418006514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.620539744907789, dphi_b: 0.5286229422318106, bias: -0.3266566671017549}
      inter_leg: {phi_il: -1.9460229526175188, dphi_il: 0.3204909869202543, bias: 0.6431380717463027}
      stance_knee: {phi_k_st: -3.474595315966533, dphi_k_st: -2.6463661342709326, bias: 2.4677426414204593}
      swing_knee: {phi_k_sw: -1.2930606716407835, dphi_k_sw: -0.3719812659407818, bias: 0.2701612535222514}
      stance_ankle: {phi_a_st: -1.9004819688102395, dphi_a_st: -0.2106117901479743, bias: -1.7153231922330827}
      swing_ankle: {phi_a_sw: -0.8176316006112769, dphi_a_sw: 0.10537140828603472, bias: -0.44315988641413917}
    init:
      upper_body: {phi_b: 0.3403014256183345, dphi_b: 0.8237345931322692, bias: 0.28588123943578003}
      inter_leg: {phi_il: 1.551440737417971, dphi_il: -1.6223258880159754, bias: 1.3137505363843929}
      stance_knee: {phi_k_st: -0.9187126330515443, dphi_k_st: -0.20678797002475868, bias: 1.2592513436979802}
      swing_knee: {phi_k_sw: 0.4303835950538961, dphi_k_sw: -0.6642290521295194, bias: -0.5686378790214256}
      stance_ankle: {phi_a_st: 0.07732402616825959, dphi_a_st: -0.4482975725382825, bias: 0.6771930079147838}
      swing_ankle: {phi_a_sw: 0.4148072045038186, dphi_a_sw: -0.9618059649721297, bias: 0.9077416401278854}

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
    t_init: 1.476386965279724
    learning_rates: {upper_body: 0.04012910246648021, inter_leg: 0.04907172088148657, stance_knee: 0.40085240128168803, swing_knee: 0.12188911186399734, stance_ankle: 0.047274291252827505, swing_ankle: 0.06533930360592276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6375522994343525, dphi_b: 0.44128304662955375, bias: -0.4584946680347751}
      inter_leg: {phi_il: -1.96308219148196, dphi_il: 0.405031872201393, bias: 0.6330372197812901}
      stance_knee: {phi_k_st: -3.348003091421391, dphi_k_st: -2.7243738907540256, bias: 2.671242539589055}
      swing_knee: {phi_k_sw: -1.2779728256381548, dphi_k_sw: -0.44303697045218976, bias: 0.2701654534241358}
      stance_ankle: {phi_a_st: -1.974043695032457, dphi_a_st: -0.20385754329121475, bias: -1.7456826790214435}
      swing_ankle: {phi_a_sw: -0.8418863887859086, dphi_a_sw: 0.09894475933560172, bias: -0.3635649525193786}
    init:
      upper_body: {phi_b: 0.3396710124149993, dphi_b: 0.935164891433664, bias: 0.36662436959438605}
      inter_leg: {phi_il: 1.564549383912673, dphi_il: -1.6514426774114295, bias: 1.3442445762959756}
      stance_knee: {phi_k_st: -0.9878387501878763, dphi_k_st: -0.28240158159603496, bias: 1.1512234691423333}
      swing_knee: {phi_k_sw: 0.4759442998978954, dphi_k_sw: -0.6999803432722675, bias: -0.5780920103873949}
      stance_ankle: {phi_a_st: 0.12271601305181207, dphi_a_st: -0.43099135133729677, bias: 0.6453576386813179}
      swing_ankle: {phi_a_sw: 0.4173635707826372, dphi_a_sw: -0.9763435578095062, bias: 0.9029194690729487}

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
    t_init: 1.4283693625797833
    learning_rates: {upper_body: 0.7552555571386472, inter_leg: 0.15372133445205793, stance_knee: 0.4166783251794201, swing_knee: 0.297228899080622, stance_ankle: 0.0593063585560121, swing_ankle: 0.06511223781045529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6270940840724555, dphi_b: 0.6365232443818485, bias: -0.44518357115712665}
      inter_leg: {phi_il: -1.9753762292779244, dphi_il: 0.33937221748570146, bias: 0.6539842860554266}
      stance_knee: {phi_k_st: -3.2921652117905564, dphi_k_st: -2.6936033302114164, bias: 2.5489053339993664}
      swing_knee: {phi_k_sw: -1.2977629071815586, dphi_k_sw: -0.36478641593149463, bias: 0.2531876958245862}
      stance_ankle: {phi_a_st: -1.9496211313344312, dphi_a_st: -0.18309202340397013, bias: -1.7087509590984495}
      swing_ankle: {phi_a_sw: -0.7895155078056072, dphi_a_sw: 0.10208223881528397, bias: -0.39847344675184754}
    init:
      upper_body: {phi_b: 0.46670834604966877, dphi_b: 0.7250437150466869, bias: 0.3300071093546482}
      inter_leg: {phi_il: 1.547631431482654, dphi_il: -1.622381181731899, bias: 1.308659520396605}
      stance_knee: {phi_k_st: -0.9706901273440051, dphi_k_st: -0.5181447800863321, bias: 1.1402692814289024}
      swing_knee: {phi_k_sw: 0.43971953290756727, dphi_k_sw: -0.6696688978595937, bias: -0.5652218319303459}
      stance_ankle: {phi_a_st: 0.0787676237137247, dphi_a_st: -0.4854002285403957, bias: 0.6722964832050673}
      swing_ankle: {phi_a_sw: 0.37712509081927664, dphi_a_sw: -1.0151985418862868, bias: 0.8789273192522012}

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
    t_init: 1.4132068477004123
    learning_rates: {upper_body: 0.4577307340012545, inter_leg: 0.057520801653582525, stance_knee: 0.25971003439612805, swing_knee: 0.09044285842136182, stance_ankle: 0.2529176175447028, swing_ankle: 0.021200286963488246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6481405179642992, dphi_b: 0.5182524377868952, bias: -0.3629885356768529}
      inter_leg: {phi_il: -1.9853446546370208, dphi_il: 0.3452884772770331, bias: 0.6686830938760441}
      stance_knee: {phi_k_st: -3.3115824310987483, dphi_k_st: -2.7013989105207576, bias: 2.6571494602507943}
      swing_knee: {phi_k_sw: -1.285824176254616, dphi_k_sw: -0.43134876008094136, bias: 0.28301482003201656}
      stance_ankle: {phi_a_st: -1.9702542282590918, dphi_a_st: -0.18447435870249104, bias: -1.78404669014472}
      swing_ankle: {phi_a_sw: -0.8144063232359694, dphi_a_sw: 0.10309970524718738, bias: -0.38806215778209885}
    init:
      upper_body: {phi_b: 0.4021573729853711, dphi_b: 0.9506515325147766, bias: 0.36878562394435616}
      inter_leg: {phi_il: 1.5442636120334865, dphi_il: -1.6389723569760806, bias: 1.2610223622981043}
      stance_knee: {phi_k_st: -0.9565940292125136, dphi_k_st: -0.4619656940105924, bias: 1.2054207317172907}
      swing_knee: {phi_k_sw: 0.45778082973616263, dphi_k_sw: -0.6935509770690262, bias: -0.5700646603045719}
      stance_ankle: {phi_a_st: 0.12432865286195585, dphi_a_st: -0.4807528262470494, bias: 0.6682304413187494}
      swing_ankle: {phi_a_sw: 0.4062269871097393, dphi_a_sw: -0.9837758515329686, bias: 0.8739434407657901}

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
    t_init: 1.3987612798952715
    learning_rates: {upper_body: 0.4412095155980302, inter_leg: 0.11428228282611987, stance_knee: 0.48739000612111233, swing_knee: 0.06475286654895596, stance_ankle: 0.1377155129888741, swing_ankle: 0.18168905699311227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7273910538660642, dphi_b: 0.5998732526789712, bias: -0.40395634083942844}
      inter_leg: {phi_il: -1.9467547738683773, dphi_il: 0.39043546338221147, bias: 0.6533590284163667}
      stance_knee: {phi_k_st: -3.521243678127964, dphi_k_st: -2.763779222403193, bias: 2.6713395200660783}
      swing_knee: {phi_k_sw: -1.2699059608636774, dphi_k_sw: -0.44303697045218976, bias: 0.2614441845059467}
      stance_ankle: {phi_a_st: -1.974043695032457, dphi_a_st: -0.21912723240795182, bias: -1.7566398369896188}
      swing_ankle: {phi_a_sw: -0.8162379953088773, dphi_a_sw: 0.10253768259560712, bias: -0.4467134034343497}
    init:
      upper_body: {phi_b: 0.4070991938362211, dphi_b: 0.77197944920156, bias: 0.32732519823249295}
      inter_leg: {phi_il: 1.6110400694208267, dphi_il: -1.659871514497334, bias: 1.284521927511789}
      stance_knee: {phi_k_st: -0.883720446775581, dphi_k_st: -0.3263527590427834, bias: 1.2758831962976862}
      swing_knee: {phi_k_sw: 0.4158238135135373, dphi_k_sw: -0.6999803432722675, bias: -0.5568812580273818}
      stance_ankle: {phi_a_st: 0.12271601305181207, dphi_a_st: -0.4605549468000982, bias: 0.6595822352820663}
      swing_ankle: {phi_a_sw: 0.3794682409052571, dphi_a_sw: -0.9563775531001143, bias: 0.9045695889571619}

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
    t_init: 1.4731798736420867
    learning_rates: {upper_body: 0.3449377500296958, inter_leg: 0.11428228282611987, stance_knee: 0.280253330684014, swing_knee: 0.06475286654895596, stance_ankle: 0.15499134929576155, swing_ankle: 0.06533930360592276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6255681891767473, dphi_b: 0.5182524377868952, bias: -0.44251290712256997}
      inter_leg: {phi_il: -1.9558668506153452, dphi_il: 0.3729132402622296, bias: 0.6377038953748172}
      stance_knee: {phi_k_st: -3.3115824310987483, dphi_k_st: -2.763779222403193, bias: 2.671242539589055}
      swing_knee: {phi_k_sw: -1.2804179294378386, dphi_k_sw: -0.43516853382572346, bias: 0.2745632456796146}
      stance_ankle: {phi_a_st: -2.017542608671071, dphi_a_st: -0.21936657518536942, bias: -1.756846302791056}
      swing_ankle: {phi_a_sw: -0.8208669560667052, dphi_a_sw: 0.10309970524718738, bias: -0.3836504071080513}
    init:
      upper_body: {phi_b: 0.45718407937184014, dphi_b: 0.9506515325147766, bias: 0.32900094232309357}
      inter_leg: {phi_il: 1.5822619828240585, dphi_il: -1.6686659358224667, bias: 1.3335091374543024}
      stance_knee: {phi_k_st: -0.9565940292125136, dphi_k_st: -0.3263527590427834, bias: 1.1512234691423333}
      swing_knee: {phi_k_sw: 0.46733581666960644, dphi_k_sw: -0.7188823755218862, bias: -0.5751011390259054}
      stance_ankle: {phi_a_st: 0.1341124552682742, dphi_a_st: -0.4491995927703796, bias: 0.6721987390493139}
      swing_ankle: {phi_a_sw: 0.4294942416787015, dphi_a_sw: -0.9837758515329686, bias: 0.8665734598962271}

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
    t_init: 1.4432292075422117
    learning_rates: {upper_body: 0.4577307340012545, inter_leg: 0.11428228282611987, stance_knee: 0.48739000612111233, swing_knee: 0.06475286654895596, stance_ankle: 0.1377155129888741, swing_ankle: 0.007907424304818847}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.8264068481811049, dphi_b: 0.44707866412395664, bias: -0.4354444864194308}
      inter_leg: {phi_il: -1.973286717294295, dphi_il: 0.3499532780015374, bias: 0.6251870913065068}
      stance_knee: {phi_k_st: -3.330814869094454, dphi_k_st: -2.7013989105207576, bias: 2.6571494602507943}
      swing_knee: {phi_k_sw: -1.2815700198123638, dphi_k_sw: -0.44303697045218976, bias: 0.2655569924980622}
      stance_ankle: {phi_a_st: -1.9862606772253228, dphi_a_st: -0.18447435870249104, bias: -1.6481817757719641}
      swing_ankle: {phi_a_sw: -0.8431610160857237, dphi_a_sw: 0.10253768259560712, bias: -0.4467134034343497}
    init:
      upper_body: {phi_b: 0.4606301154140314, dphi_b: 0.9511033875094748, bias: 0.3447860540367335}
      inter_leg: {phi_il: 1.5373113360224504, dphi_il: -1.6357783001057435, bias: 1.3196646256415052}
      stance_knee: {phi_k_st: -0.8916037271898005, dphi_k_st: -0.4619656940105924, bias: 1.2054207317172907}
      swing_knee: {phi_k_sw: 0.4402227542611518, dphi_k_sw: -0.6999803432722675, bias: -0.5693210746911294}
      stance_ankle: {phi_a_st: 0.15268697891835176, dphi_a_st: -0.4807528262470494, bias: 0.5409017297576784}
      swing_ankle: {phi_a_sw: 0.390351940380808, dphi_a_sw: -0.9563775531001143, bias: 0.9045695889571619}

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
    t_init: 1.468358740192774
    learning_rates: {upper_body: 0.14581845958457512, inter_leg: 0.14230428237429343, stance_knee: 0.5232157237305336, swing_knee: 0.025362322371617937, stance_ankle: 0.14999084641083868, swing_ankle: 0.22641376356356618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.649356753523126, dphi_b: 0.595916339623095, bias: -0.4750366009022714}
      inter_leg: {phi_il: -1.9570786071903665, dphi_il: 0.3805496735967642, bias: 0.6481349436932066}
      stance_knee: {phi_k_st: -3.2810128916077916, dphi_k_st: -2.7126382680594854, bias: 2.6829948458051183}
      swing_knee: {phi_k_sw: -1.2610730111634845, dphi_k_sw: -0.4445678518594694, bias: 0.26721998859140794}
      stance_ankle: {phi_a_st: -2.0202100025180383, dphi_a_st: -0.2507281818659124, bias: -1.7090915985871638}
      swing_ankle: {phi_a_sw: -0.8416161537721046, dphi_a_sw: 0.10579586925205495, bias: -0.40763190011849376}
    init:
      upper_body: {phi_b: 0.3839946784242672, dphi_b: 0.7287243322469531, bias: 0.2674822814469191}
      inter_leg: {phi_il: 1.6204339219381374, dphi_il: -1.6377243923615026, bias: 1.3318134205675585}
      stance_knee: {phi_k_st: -0.9139900803671267, dphi_k_st: -0.35498702981166025, bias: 1.1764095738787779}
      swing_knee: {phi_k_sw: 0.43626074929645353, dphi_k_sw: -0.6888631910083987, bias: -0.5634197211564324}
      stance_ankle: {phi_a_st: 0.1514996217937812, dphi_a_st: -0.44223497330186473, bias: 0.6719256623095812}
      swing_ankle: {phi_a_sw: 0.4039678119498909, dphi_a_sw: -0.9648199579234712, bias: 0.8910115990015458}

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
    t_init: 1.3956752862070179
    learning_rates: {upper_body: 0.24635542405773866, inter_leg: 0.21327274802110202, stance_knee: 0.11934300348520133, swing_knee: 0.10027854407642026, stance_ankle: 0.15117783466870033, swing_ankle: 0.021642051606891904}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5699515142222635, dphi_b: 0.5939734740810207, bias: -0.4183334143980568}
      inter_leg: {phi_il: -1.9575624837053645, dphi_il: 0.3534179211935966, bias: 0.6163204784089816}
      stance_knee: {phi_k_st: -3.3096623135295413, dphi_k_st: -2.6459205954458933, bias: 2.552613514281954}
      swing_knee: {phi_k_sw: -1.274210669864428, dphi_k_sw: -0.4262065971717742, bias: 0.28001793029288846}
      stance_ankle: {phi_a_st: -1.93402392406386, dphi_a_st: -0.20730210137158728, bias: -1.7566291089119699}
      swing_ankle: {phi_a_sw: -0.8472670191913858, dphi_a_sw: 0.10583349523329993, bias: -0.4015439293777901}
    init:
      upper_body: {phi_b: 0.45508743387685935, dphi_b: 0.7572758723382834, bias: 0.33626219458254714}
      inter_leg: {phi_il: 1.5547790528354706, dphi_il: -1.6234953481741161, bias: 1.2943997429430325}
      stance_knee: {phi_k_st: -0.9448606928616334, dphi_k_st: -0.4652724343546934, bias: 1.14370128758289}
      swing_knee: {phi_k_sw: 0.4549927531781717, dphi_k_sw: -0.6910224574841853, bias: -0.5653716347814226}
      stance_ankle: {phi_a_st: 0.15127663532490143, dphi_a_st: -0.4335454853140666, bias: 0.6495445882703696}
      swing_ankle: {phi_a_sw: 0.38863963017543784, dphi_a_sw: -0.9882269987360418, bias: 0.8954067338125055}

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
    t_init: 1.4745338296078405
    learning_rates: {upper_body: 0.25359888893803373, inter_leg: 0.36864429705027935, stance_knee: 0.3621726942845036, swing_knee: 0.21198359984015785, stance_ankle: 0.06960740263262266, swing_ankle: 0.06492688893228521}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5648186382668354, dphi_b: 0.47855520508402555, bias: -0.47214429266474384}
      inter_leg: {phi_il: -1.9461362404646771, dphi_il: 0.3174750965011114, bias: 0.6466300487704014}
      stance_knee: {phi_k_st: -3.5746500413874083, dphi_k_st: -2.7321725683036058, bias: 2.6215685172051666}
      swing_knee: {phi_k_sw: -1.2725958812899714, dphi_k_sw: -0.4126902764886505, bias: 0.24723576997078073}
      stance_ankle: {phi_a_st: -2.0023654095280548, dphi_a_st: -0.20969600068960367, bias: -1.6223127933827153}
      swing_ankle: {phi_a_sw: -0.8326132223575362, dphi_a_sw: 0.09854908630631347, bias: -0.3666042593247943}
    init:
      upper_body: {phi_b: 0.4691391950049612, dphi_b: 0.9586052712699175, bias: 0.3585641337770388}
      inter_leg: {phi_il: 1.6331539695271196, dphi_il: -1.6601895284185593, bias: 1.282644650236116}
      stance_knee: {phi_k_st: -0.8465004558534457, dphi_k_st: -0.29300706282024697, bias: 1.1833587387346245}
      swing_knee: {phi_k_sw: 0.42953135837739886, dphi_k_sw: -0.7564134739450609, bias: -0.5690618641925966}
      stance_ankle: {phi_a_st: 0.12218472509198863, dphi_a_st: -0.44401368827805726, bias: 0.5397113670223751}
      swing_ankle: {phi_a_sw: 0.4012427575776877, dphi_a_sw: -0.981503710212417, bias: 0.9001178048787185}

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
    t_init: 1.4405229560903763
    learning_rates: {upper_body: 0.01875387519209425, inter_leg: 0.014923629984597175, stance_knee: 0.41281725400147207, swing_knee: 0.31225304792542447, stance_ankle: 0.03568596522110637, swing_ankle: 0.0601644307996655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.6316151990307601, dphi_b: 0.6076709483317493, bias: -0.4421279680924031}
      inter_leg: {phi_il: -1.9572219444802401, dphi_il: 0.3721926428325848, bias: 0.6273068374102845}
      stance_knee: {phi_k_st: -3.5488250585658556, dphi_k_st: -2.742569181905321, bias: 2.6591470952727225}
      swing_knee: {phi_k_sw: -1.2814289364736142, dphi_k_sw: -0.35585114025436454, bias: 0.24603262974309045}
      stance_ankle: {phi_a_st: -1.9695007258166122, dphi_a_st: -0.19835289103072712, bias: -1.7408894652674674}
      swing_ankle: {phi_a_sw: -0.7990689458547787, dphi_a_sw: 0.10428682162508429, bias: -0.40700351051393235}
    init:
      upper_body: {phi_b: 0.44038332677269565, dphi_b: 0.7604267099017389, bias: 0.32783683546803366}
      inter_leg: {phi_il: 1.5781344916369833, dphi_il: -1.6658375419669287, bias: 1.3193770503722153}
      stance_knee: {phi_k_st: -0.8854151065490574, dphi_k_st: -0.4044943235624211, bias: 1.166287497623544}
      swing_knee: {phi_k_sw: 0.39761450709811386, dphi_k_sw: -0.6619567760271475, bias: -0.5322914532751657}
      stance_ankle: {phi_a_st: 0.15587162875928984, dphi_a_st: -0.42707428079976023, bias: 0.6463890698630322}
      swing_ankle: {phi_a_sw: 0.3979404151768384, dphi_a_sw: -0.9504697593676212, bias: 0.8805011711619253}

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
    t_init: 1.3666937106224233
    learning_rates: {upper_body: 0.4414272738595051, inter_leg: 0.07510836849779036, stance_knee: 0.4408054790983458, swing_knee: 0.3148540294296141, stance_ankle: 0.23393620516790797, swing_ankle: 0.030008290459555338}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5978321116397283, dphi_b: 0.4259091599192564, bias: -0.46668462511814557}
      inter_leg: {phi_il: -1.9579905002817641, dphi_il: 0.33327536539816116, bias: 0.6428814723502068}
      stance_knee: {phi_k_st: -3.5223603025385826, dphi_k_st: -2.749888967342414, bias: 2.5931947851956494}
      swing_knee: {phi_k_sw: -1.2733477348928242, dphi_k_sw: -0.44624761966907234, bias: 0.25562695818289977}
      stance_ankle: {phi_a_st: -2.0162024818605673, dphi_a_st: -0.20094687277235945, bias: -1.7060541811233951}
      swing_ankle: {phi_a_sw: -0.8353500093216475, dphi_a_sw: 0.09988647879548844, bias: -0.37934023347274426}
    init:
      upper_body: {phi_b: 0.4121211218735983, dphi_b: 0.9210365307897963, bias: 0.3833510645326774}
      inter_leg: {phi_il: 1.5601018646634754, dphi_il: -1.65000496256399, bias: 1.2843120919586883}
      stance_knee: {phi_k_st: -0.9349464211348532, dphi_k_st: -0.322479065633454, bias: 1.1498165252401507}
      swing_knee: {phi_k_sw: 0.43987820557432505, dphi_k_sw: -0.750314360704329, bias: -0.5738427192398255}
      stance_ankle: {phi_a_st: 0.12767014971336346, dphi_a_st: -0.4790918762812343, bias: 0.6984235519872317}
      swing_ankle: {phi_a_sw: 0.40417104459081354, dphi_a_sw: -0.9819012435670889, bias: 0.8645540173079568}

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
    t_init: 1.4404024408170897
    learning_rates: {upper_body: 0.3404004616134596, inter_leg: 0.33538418404733583, stance_knee: 0.19369028905202745, swing_knee: 0.25375404600102197, stance_ankle: 0.06579646187706667, swing_ankle: 0.11885202451108079}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.7238169295118946, dphi_b: 0.49812604216677225, bias: -0.39172457560623625}
      inter_leg: {phi_il: -1.9308247326931098, dphi_il: 0.3442689073707465, bias: 0.6616382641014944}
      stance_knee: {phi_k_st: -3.2926989799790767, dphi_k_st: -2.663603108879996, bias: 2.659795094924986}
      swing_knee: {phi_k_sw: -1.2530039985908754, dphi_k_sw: -0.3515961258799724, bias: 0.2726082106827802}
      stance_ankle: {phi_a_st: -1.9257259060536855, dphi_a_st: -0.19933792088911023, bias: -1.5535179413921554}
      swing_ankle: {phi_a_sw: -0.8006561699372233, dphi_a_sw: 0.09988751984256139, bias: -0.402606621064695}
    init:
      upper_body: {phi_b: 0.409990686037471, dphi_b: 0.9984176368408418, bias: 0.3398734454039447}
      inter_leg: {phi_il: 1.5783670589422403, dphi_il: -1.6793592583075423, bias: 1.299074649516818}
      stance_knee: {phi_k_st: -0.8810266951646563, dphi_k_st: -0.4040724713294473, bias: 1.2317966810741057}
      swing_knee: {phi_k_sw: 0.43645414777116714, dphi_k_sw: -0.6750210248464913, bias: -0.5681866938770103}
      stance_ankle: {phi_a_st: 0.1252599350889117, dphi_a_st: -0.43369003096425063, bias: 0.5683077710821571}
      swing_ankle: {phi_a_sw: 0.4057887919605675, dphi_a_sw: -0.9782394437992413, bias: 0.8903297886509802}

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
    t_init: 1.431643596737763
    learning_rates: {upper_body: 0.3191281130637498, inter_leg: 0.0006343121260727891, stance_knee: 0.4824548194340646, swing_knee: 0.23654952734481052, stance_ankle: 0.019508105435133857, swing_ankle: 0.01297139334180019}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.552651127466608, dphi_b: 0.3970680389571416, bias: -0.4349097964707311}
      inter_leg: {phi_il: -1.9393192917492004, dphi_il: 0.30316470319638933, bias: 0.6299229335734158}
      stance_knee: {phi_k_st: -3.37979894927507, dphi_k_st: -2.6720534621698047, bias: 2.677305685965363}
      swing_knee: {phi_k_sw: -1.277760528435098, dphi_k_sw: -0.44341974957405506, bias: 0.25618139497341486}
      stance_ankle: {phi_a_st: -1.9394191623740293, dphi_a_st: -0.23962916922286492, bias: -1.7422376914996163}
      swing_ankle: {phi_a_sw: -0.8227096993872032, dphi_a_sw: 0.10300470329588327, bias: -0.39848342688379856}
    init:
      upper_body: {phi_b: 0.4139575256239614, dphi_b: 0.927008874946087, bias: 0.3367442139778844}
      inter_leg: {phi_il: 1.6178939092956839, dphi_il: -1.6416320035034502, bias: 1.2857804047994772}
      stance_knee: {phi_k_st: -0.9143016942440884, dphi_k_st: -0.45813267965360777, bias: 1.1642052747957434}
      swing_knee: {phi_k_sw: 0.45159240261921413, dphi_k_sw: -0.6852372351177284, bias: -0.5152457840316091}
      stance_ankle: {phi_a_st: 0.13330195805763814, dphi_a_st: -0.45622672469521036, bias: 0.6635585974008793}
      swing_ankle: {phi_a_sw: 0.4124514154084229, dphi_a_sw: -0.984484431795891, bias: 0.8942793319555283}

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
    t_init: 1.5194751967062117
    learning_rates: {upper_body: 0.3087205260013269, inter_leg: 0.11369256484567702, stance_knee: 0.41013658687539123, swing_knee: 0.02311568026028131, stance_ankle: 0.14886059242443184, swing_ankle: 0.16689926386376075}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.5705030488149887, dphi_b: 0.6239629837369445, bias: -0.4245391020563705}
      inter_leg: {phi_il: -1.9314084690628301, dphi_il: 0.30568827921855624, bias: 0.6957528897241947}
      stance_knee: {phi_k_st: -3.4312337385932254, dphi_k_st: -2.695349420481814, bias: 2.7162510516777916}
      swing_knee: {phi_k_sw: -1.2756433295180771, dphi_k_sw: -0.43792979644229524, bias: 0.23851489168687107}
      stance_ankle: {phi_a_st: -1.9972839759724594, dphi_a_st: -0.24834833897733827, bias: -1.748477810179948}
      swing_ankle: {phi_a_sw: -0.8217678797292001, dphi_a_sw: 0.11778212845450149, bias: -0.3975855069299723}
    init:
      upper_body: {phi_b: 0.4729977040073907, dphi_b: 0.8626841976310708, bias: 0.35030126461826877}
      inter_leg: {phi_il: 1.5806864508945266, dphi_il: -1.6446986519655462, bias: 1.2815426889293722}
      stance_knee: {phi_k_st: -0.9350605316839972, dphi_k_st: -0.40140558109489083, bias: 1.1726068662499984}
      swing_knee: {phi_k_sw: 0.4517794836520511, dphi_k_sw: -0.719793272716433, bias: -0.5541084346355113}
      stance_ankle: {phi_a_st: 0.09697923556362323, dphi_a_st: -0.45960075709908016, bias: 0.6662230473886571}
      swing_ankle: {phi_a_sw: 0.43245748918876936, dphi_a_sw: -0.997107168248262, bias: 0.8693073559933538}

