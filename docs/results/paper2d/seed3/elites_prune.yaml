# tournament candidates: the best of each of the stage's last generations
- generation: 4328
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13638152223079522
    learning_rates: {upper_body: 0.8459000693421332, inter_leg: 0.6036900630028308, stance_knee: 1.1112892584337895, swing_knee: 0.5338009569011612, stance_ankle: 1.065683849360705, swing_ankle: 1.399140849225242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3945241281557454, phi_t_st: 0.5078612585789936, phi_il: -0.429061160119128, phi_k_st: -0.27642724180040945, phi_k_sw: -0.34265542538309246, phi_a_st: 0.23861359729649487, phi_a_sw: 0.6480791575467789, dphi_b: 2.3048275887117575, bias: 0.34783714162421026}
      inter_leg: {phi_t_st: -0.7308667604821958, phi_il: -1.6899920616014226, phi_k_st: -0.3572934856235643, phi_a_st: 0.5285781900942277, phi_a_sw: 0.21945675623304736, dphi_b: 0.5714557671822262, dphi_il: -1.098355220017952, bias: 0.9801027144221206}
      stance_knee: {phi_k_st: -3.0710047230592292, dphi_k_st: -2.156626636413309, bias: 3.115643924207836}
      swing_knee: {phi_b: -0.302305868201559, phi_il: 0.2061977122316498, phi_k_st: 0.15769201246124342, phi_k_sw: -0.25058809243769153, phi_a_st: -0.27426119902365964, dphi_t_st: -0.2558957513731132, dphi_il: -0.3434221659764666, dphi_k_sw: -0.5538619854812407, bias: -0.0819323982772432}
      stance_ankle: {phi_il: 0.38459981242307706, phi_k_st: 0.4374538231830041, phi_k_sw: -0.9645945733859855, phi_a_st: -2.67392396100264, phi_a_sw: 0.6768948465346114, dphi_t_st: 0.5805318744470787, dphi_a_st: -0.7006592002406228, dphi_a_sw: 1.5836361080720873, DS: -0.5398787136206226, bias: 0.20155681257266597}
      swing_ankle: {phi_k_sw: -0.20960492190823288, phi_a_st: -0.20868392802005728, phi_a_sw: -0.3356821031562854, dphi_t_st: 0.26258436339719227, dphi_k_sw: 0.3335120015533426, dphi_a_st: -0.18496126165226381, dphi_a_sw: -0.3825987649094214, DS: -0.39435694629600765, bias: 0.12816299985114538}
    init:
      upper_body: {phi_b: -0.3536711743744126, phi_t_st: 0.17783746717702667, phi_il: -0.2435910133441538, phi_k_st: 0.13415135474608958, phi_k_sw: -0.02103137883580092, phi_a_st: -0.09451946688526963, phi_a_sw: -0.26508135074438605, dphi_b: -0.9291371474630004, bias: 0.28806174082693004}
      inter_leg: {phi_t_st: 0.16137298735595787, phi_il: 0.4266947264228461, phi_k_st: 0.05867874023776834, phi_a_st: -0.07102814555673287, phi_a_sw: 0.2842780949751357, dphi_b: 0.06296749898264258, dphi_il: 0.005492242027473248, bias: -0.150293686235937}
      stance_knee: {phi_k_st: 0.42530966613655913, dphi_k_st: 0.4599672252109102, bias: -0.016367801960618517}
      swing_knee: {phi_b: 0.22373516656901082, phi_il: 0.07981758266837412, phi_k_st: -0.12029500137351047, phi_k_sw: 0.2712484124571598, phi_a_st: 0.1509164565206486, dphi_t_st: 0.040262575207670105, dphi_il: 0.002709913031564401, dphi_k_sw: -0.15161721100110773, bias: 0.21761468473143084}
      stance_ankle: {phi_il: 0.166242240426657, phi_k_st: 0.08172586987998663, phi_k_sw: -0.017780520548557176, phi_a_st: -0.48479322049440915, phi_a_sw: 0.43432836915274875, dphi_t_st: 0.0075952629799744915, dphi_a_st: -0.5962915535662637, dphi_a_sw: -0.3320234036575247, DS: -0.03677045210125696, bias: 0.8057969090263145}
      swing_ankle: {phi_k_sw: 0.1321285237677258, phi_a_st: -0.35122069704168324, phi_a_sw: -0.39925205581143675, dphi_t_st: -0.13590467848452134, dphi_k_sw: 0.23127243735751862, dphi_a_st: 0.3184957222415748, dphi_a_sw: -0.28933473389379083, DS: 0.2859043634519648, bias: 0.7170288248738428}

- generation: 4329
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14353400764749022
    learning_rates: {upper_body: 0.9226479452936457, inter_leg: 0.5991215096994698, stance_knee: 1.145760144105466, swing_knee: 0.5390812122233066, stance_ankle: 0.9985415474751124, swing_ankle: 1.3594434375629088}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4201331906155228, phi_t_st: 0.4785327274973963, phi_il: -0.4558463551881547, phi_k_st: -0.28419000182021636, phi_k_sw: -0.33635279924445627, phi_a_st: 0.23678717691446846, phi_a_sw: 0.6518399919648761, dphi_b: 2.2637709440815157, bias: 0.35476055592815925}
      inter_leg: {phi_t_st: -0.7237288746530119, phi_il: -1.7182032524378703, phi_k_st: -0.3525942414341694, phi_a_st: 0.5237081328616563, phi_a_sw: 0.21339635363383594, dphi_b: 0.5596518805558252, dphi_il: -1.0665062890590873, bias: 0.9731319889807808}
      stance_knee: {phi_k_st: -3.080861114675879, dphi_k_st: -2.1588055045306214, bias: 3.092723143818752}
      swing_knee: {phi_b: -0.3104711242295567, phi_il: 0.21738748993581478, phi_k_st: 0.15254413104943185, phi_k_sw: -0.25077129352653715, phi_a_st: -0.27965773891651863, dphi_t_st: -0.26285506410397175, dphi_il: -0.3262077089608867, dphi_k_sw: -0.5418245719646155, bias: -0.10701559118073431}
      stance_ankle: {phi_il: 0.38874808370011515, phi_k_st: 0.4530802488684875, phi_k_sw: -0.9730215034594689, phi_a_st: -2.674737787867063, phi_a_sw: 0.6037560128122444, dphi_t_st: 0.6310363043157291, dphi_a_st: -0.6973890083935271, dphi_a_sw: 1.5658752308275965, DS: -0.5536181911630251, bias: 0.22797365462545532}
      swing_ankle: {phi_k_sw: -0.2710842815116318, phi_a_st: -0.18258311926617837, phi_a_sw: -0.36129323605165253, dphi_t_st: 0.2762367634764513, dphi_k_sw: 0.3130384574076522, dphi_a_st: -0.17454515595867875, dphi_a_sw: -0.34965209292996363, DS: -0.40372018862849784, bias: 0.16137020139036734}
    init:
      upper_body: {phi_b: -0.37953956709845277, phi_t_st: 0.18571312666530257, phi_il: -0.17537507058823182, phi_k_st: 0.1402646337389563, phi_k_sw: -0.027341513065857755, phi_a_st: -0.10694926064951221, phi_a_sw: -0.2589867884064488, dphi_b: -0.9416291587896541, bias: 0.2757252697606682}
      inter_leg: {phi_t_st: 0.17149367469188226, phi_il: 0.4245490957072578, phi_k_st: 0.05213652775914723, phi_a_st: -0.06203414756130843, phi_a_sw: 0.27990725073201367, dphi_b: 0.07513952258012553, dphi_il: -0.02044969248538817, bias: -0.1611181718547092}
      stance_knee: {phi_k_st: 0.39644158405086843, dphi_k_st: 0.4560786419034322, bias: 0.039997608644808266}
      swing_knee: {phi_b: 0.23129388712881385, phi_il: 0.060860727005789525, phi_k_st: -0.13436192939919034, phi_k_sw: 0.26769864383447495, phi_a_st: 0.1499110875252928, dphi_t_st: 0.04338696060107541, dphi_il: 0.05187693232616071, dphi_k_sw: -0.14505873969804134, bias: 0.23737826696292685}
      stance_ankle: {phi_il: 0.15350256355507924, phi_k_st: 0.11287278737761802, phi_k_sw: -0.045903393628781194, phi_a_st: -0.4716586475340429, phi_a_sw: 0.40158141811582354, dphi_t_st: -0.052410518040668444, dphi_a_st: -0.5993576673905021, dphi_a_sw: -0.3311380030450987, DS: -0.030910881460955487, bias: 0.7204002521155145}
      swing_ankle: {phi_k_sw: 0.11337811519340656, phi_a_st: -0.3025690556662628, phi_a_sw: -0.4104869580642892, dphi_t_st: -0.2048654004910071, dphi_k_sw: 0.2162034376314731, dphi_a_st: 0.36839104239401815, dphi_a_sw: -0.317997445140827, DS: 0.3340522910283424, bias: 0.7113093631491085}

- generation: 4330
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14353400764749022
    learning_rates: {upper_body: 0.9226479452936457, inter_leg: 0.5991215096994698, stance_knee: 1.145760144105466, swing_knee: 0.5390812122233066, stance_ankle: 0.9985415474751124, swing_ankle: 1.3594434375629088}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4201331906155228, phi_t_st: 0.4785327274973963, phi_il: -0.4558463551881547, phi_k_st: -0.28419000182021636, phi_k_sw: -0.33635279924445627, phi_a_st: 0.23678717691446846, phi_a_sw: 0.6518399919648761, dphi_b: 2.2637709440815157, bias: 0.35476055592815925}
      inter_leg: {phi_t_st: -0.7237288746530119, phi_il: -1.7182032524378703, phi_k_st: -0.3525942414341694, phi_a_st: 0.5237081328616563, phi_a_sw: 0.21339635363383594, dphi_b: 0.5596518805558252, dphi_il: -1.0665062890590873, bias: 0.9731319889807808}
      stance_knee: {phi_k_st: -3.080861114675879, dphi_k_st: -2.1588055045306214, bias: 3.092723143818752}
      swing_knee: {phi_b: -0.3104711242295567, phi_il: 0.21738748993581478, phi_k_st: 0.15254413104943185, phi_k_sw: -0.25077129352653715, phi_a_st: -0.27965773891651863, dphi_t_st: -0.26285506410397175, dphi_il: -0.3262077089608867, dphi_k_sw: -0.5418245719646155, bias: -0.10701559118073431}
      stance_ankle: {phi_il: 0.38874808370011515, phi_k_st: 0.4530802488684875, phi_k_sw: -0.9730215034594689, phi_a_st: -2.674737787867063, phi_a_sw: 0.6037560128122444, dphi_t_st: 0.6310363043157291, dphi_a_st: -0.6973890083935271, dphi_a_sw: 1.5658752308275965, DS: -0.5536181911630251, bias: 0.22797365462545532}
      swing_ankle: {phi_k_sw: -0.2710842815116318, phi_a_st: -0.18258311926617837, phi_a_sw: -0.36129323605165253, dphi_t_st: 0.2762367634764513, dphi_k_sw: 0.3130384574076522, dphi_a_st: -0.17454515595867875, dphi_a_sw: -0.34965209292996363, DS: -0.40372018862849784, bias: 0.16137020139036734}
    init:
      upper_body: {phi_b: -0.37953956709845277, phi_t_st: 0.18571312666530257, phi_il: -0.17537507058823182, phi_k_st: 0.1402646337389563, phi_k_sw: -0.027341513065857755, phi_a_st: -0.10694926064951221, phi_a_sw: -0.2589867884064488, dphi_b: -0.9416291587896541, bias: 0.2757252697606682}
      inter_leg: {phi_t_st: 0.17149367469188226, phi_il: 0.4245490957072578, phi_k_st: 0.05213652775914723, phi_a_st: -0.06203414756130843, phi_a_sw: 0.27990725073201367, dphi_b: 0.07513952258012553, dphi_il: -0.02044969248538817, bias: -0.1611181718547092}
      stance_knee: {phi_k_st: 0.39644158405086843, dphi_k_st: 0.4560786419034322, bias: 0.039997608644808266}
      swing_knee: {phi_b: 0.23129388712881385, phi_il: 0.060860727005789525, phi_k_st: -0.13436192939919034, phi_k_sw: 0.26769864383447495, phi_a_st: 0.1499110875252928, dphi_t_st: 0.04338696060107541, dphi_il: 0.05187693232616071, dphi_k_sw: -0.14505873969804134, bias: 0.23737826696292685}
      stance_ankle: {phi_il: 0.15350256355507924, phi_k_st: 0.11287278737761802, phi_k_sw: -0.045903393628781194, phi_a_st: -0.4716586475340429, phi_a_sw: 0.40158141811582354, dphi_t_st: -0.052410518040668444, dphi_a_st: -0.5993576673905021, dphi_a_sw: -0.3311380030450987, DS: -0.030910881460955487, bias: 0.7204002521155145}
      swing_ankle: {phi_k_sw: 0.11337811519340656, phi_a_st: -0.3025690556662628, phi_a_sw: -0.4104869580642892, dphi_t_st: -0.2048654004910071, dphi_k_sw: 0.2162034376314731, dphi_a_st: 0.36839104239401815, dphi_a_sw: -0.317997445140827, DS: 0.3340522910283424, bias: 0.7113093631491085}

- generation: 4331
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14353400764749022
    learning_rates: {upper_body: 0.9226479452936457, inter_leg: 0.5991215096994698, stance_knee: 1.145760144105466, swing_knee: 0.5390812122233066, stance_ankle: 0.9985415474751124, swing_ankle: 1.3594434375629088}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4201331906155228, phi_t_st: 0.4785327274973963, phi_il: -0.4558463551881547, phi_k_st: -0.28419000182021636, phi_k_sw: -0.33635279924445627, phi_a_st: 0.23678717691446846, phi_a_sw: 0.6518399919648761, dphi_b: 2.2637709440815157, bias: 0.35476055592815925}
      inter_leg: {phi_t_st: -0.7237288746530119, phi_il: -1.7182032524378703, phi_k_st: -0.3525942414341694, phi_a_st: 0.5237081328616563, phi_a_sw: 0.21339635363383594, dphi_b: 0.5596518805558252, dphi_il: -1.0665062890590873, bias: 0.9731319889807808}
      stance_knee: {phi_k_st: -3.080861114675879, dphi_k_st: -2.1588055045306214, bias: 3.092723143818752}
      swing_knee: {phi_b: -0.3104711242295567, phi_il: 0.21738748993581478, phi_k_st: 0.15254413104943185, phi_k_sw: -0.25077129352653715, phi_a_st: -0.27965773891651863, dphi_t_st: -0.26285506410397175, dphi_il: -0.3262077089608867, dphi_k_sw: -0.5418245719646155, bias: -0.10701559118073431}
      stance_ankle: {phi_il: 0.38874808370011515, phi_k_st: 0.4530802488684875, phi_k_sw: -0.9730215034594689, phi_a_st: -2.674737787867063, phi_a_sw: 0.6037560128122444, dphi_t_st: 0.6310363043157291, dphi_a_st: -0.6973890083935271, dphi_a_sw: 1.5658752308275965, DS: -0.5536181911630251, bias: 0.22797365462545532}
      swing_ankle: {phi_k_sw: -0.2710842815116318, phi_a_st: -0.18258311926617837, phi_a_sw: -0.36129323605165253, dphi_t_st: 0.2762367634764513, dphi_k_sw: 0.3130384574076522, dphi_a_st: -0.17454515595867875, dphi_a_sw: -0.34965209292996363, DS: -0.40372018862849784, bias: 0.16137020139036734}
    init:
      upper_body: {phi_b: -0.37953956709845277, phi_t_st: 0.18571312666530257, phi_il: -0.17537507058823182, phi_k_st: 0.1402646337389563, phi_k_sw: -0.027341513065857755, phi_a_st: -0.10694926064951221, phi_a_sw: -0.2589867884064488, dphi_b: -0.9416291587896541, bias: 0.2757252697606682}
      inter_leg: {phi_t_st: 0.17149367469188226, phi_il: 0.4245490957072578, phi_k_st: 0.05213652775914723, phi_a_st: -0.06203414756130843, phi_a_sw: 0.27990725073201367, dphi_b: 0.07513952258012553, dphi_il: -0.02044969248538817, bias: -0.1611181718547092}
      stance_knee: {phi_k_st: 0.39644158405086843, dphi_k_st: 0.4560786419034322, bias: 0.039997608644808266}
      swing_knee: {phi_b: 0.23129388712881385, phi_il: 0.060860727005789525, phi_k_st: -0.13436192939919034, phi_k_sw: 0.26769864383447495, phi_a_st: 0.1499110875252928, dphi_t_st: 0.04338696060107541, dphi_il: 0.05187693232616071, dphi_k_sw: -0.14505873969804134, bias: 0.23737826696292685}
      stance_ankle: {phi_il: 0.15350256355507924, phi_k_st: 0.11287278737761802, phi_k_sw: -0.045903393628781194, phi_a_st: -0.4716586475340429, phi_a_sw: 0.40158141811582354, dphi_t_st: -0.052410518040668444, dphi_a_st: -0.5993576673905021, dphi_a_sw: -0.3311380030450987, DS: -0.030910881460955487, bias: 0.7204002521155145}
      swing_ankle: {phi_k_sw: 0.11337811519340656, phi_a_st: -0.3025690556662628, phi_a_sw: -0.4104869580642892, dphi_t_st: -0.2048654004910071, dphi_k_sw: 0.2162034376314731, dphi_a_st: 0.36839104239401815, dphi_a_sw: -0.317997445140827, DS: 0.3340522910283424, bias: 0.7113093631491085}

- generation: 4332
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14353400764749022
    learning_rates: {upper_body: 0.9581029019696122, inter_leg: 0.6332738851553866, stance_knee: 1.145760144105466, swing_knee: 0.5368400501403342, stance_ankle: 0.9985415474751124, swing_ankle: 1.3594434375629088}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4201331906155228, phi_t_st: 0.4785327274973963, phi_il: -0.4558463551881547, phi_k_st: -0.28419000182021636, phi_k_sw: -0.33635279924445627, phi_a_st: 0.22439621560394898, phi_a_sw: 0.6518399919648761, dphi_b: 2.2775176322127098, bias: 0.35476055592815925}
      inter_leg: {phi_t_st: -0.7244359152191435, phi_il: -1.711635287113532, phi_k_st: -0.3525942414341694, phi_a_st: 0.5396896355000599, phi_a_sw: 0.21339635363383594, dphi_b: 0.5596518805558252, dphi_il: -1.0665062890590873, bias: 0.9746742064110402}
      stance_knee: {phi_k_st: -3.080861114675879, dphi_k_st: -2.1588055045306214, bias: 3.092723143818752}
      swing_knee: {phi_b: -0.30332637642208865, phi_il: 0.2007041533780103, phi_k_st: 0.15254413104943185, phi_k_sw: -0.25077129352653715, phi_a_st: -0.27965773891651863, dphi_t_st: -0.26285506410397175, dphi_il: -0.33251972477526975, dphi_k_sw: -0.5418245719646155, bias: -0.10701559118073431}
      stance_ankle: {phi_il: 0.38874808370011515, phi_k_st: 0.4530802488684875, phi_k_sw: -0.945435863737496, phi_a_st: -2.70404280220703, phi_a_sw: 0.6037560128122444, dphi_t_st: 0.622278787285186, dphi_a_st: -0.6973890083935271, dphi_a_sw: 1.5674595096528323, DS: -0.5441254395802819, bias: 0.22923213685457391}
      swing_ankle: {phi_k_sw: -0.2710842815116318, phi_a_st: -0.22214785318260255, phi_a_sw: -0.36129323605165253, dphi_t_st: 0.28462647407912667, dphi_k_sw: 0.3130384574076522, dphi_a_st: -0.22411983664482074, dphi_a_sw: -0.34965209292996363, DS: -0.40372018862849784, bias: 0.16137020139036734}
    init:
      upper_body: {phi_b: -0.37953956709845277, phi_t_st: 0.18571312666530257, phi_il: -0.17537507058823182, phi_k_st: 0.1402646337389563, phi_k_sw: -0.027341513065857755, phi_a_st: -0.08326781404360271, phi_a_sw: -0.2589867884064488, dphi_b: -0.9290135220142067, bias: 0.2757252697606682}
      inter_leg: {phi_t_st: 0.16498847524472235, phi_il: 0.41887869593770793, phi_k_st: 0.05213652775914723, phi_a_st: -0.09784587002668399, phi_a_sw: 0.27990725073201367, dphi_b: 0.07513952258012553, dphi_il: -0.02044969248538817, bias: -0.17205997309412496}
      stance_knee: {phi_k_st: 0.39644158405086843, dphi_k_st: 0.4560786419034322, bias: 0.039997608644808266}
      swing_knee: {phi_b: 0.22829125288120375, phi_il: 0.06644121803353803, phi_k_st: -0.13436192939919034, phi_k_sw: 0.26769864383447495, phi_a_st: 0.1499110875252928, dphi_t_st: 0.04338696060107541, dphi_il: 0.04227363699510815, dphi_k_sw: -0.14505873969804134, bias: 0.23737826696292685}
      stance_ankle: {phi_il: 0.15350256355507924, phi_k_st: 0.11287278737761802, phi_k_sw: -0.02660590700350214, phi_a_st: -0.48851473602177853, phi_a_sw: 0.40158141811582354, dphi_t_st: -0.060864873030192945, dphi_a_st: -0.5993576673905021, dphi_a_sw: -0.3140090981951457, DS: -0.04748540000067446, bias: 0.734306598401169}
      swing_ankle: {phi_k_sw: 0.11337811519340656, phi_a_st: -0.37393317961888584, phi_a_sw: -0.4104869580642892, dphi_t_st: -0.21067271287530523, dphi_k_sw: 0.2162034376314731, dphi_a_st: 0.33042859215752113, dphi_a_sw: -0.317997445140827, DS: 0.3340522910283424, bias: 0.7113093631491085}

- generation: 4333
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1031232055495099
    learning_rates: {upper_body: 0.9177460191605762, inter_leg: 0.6499977790572082, stance_knee: 1.1942595031952061, swing_knee: 0.5304563925724012, stance_ankle: 1.0597014859378604, swing_ankle: 1.357347634995596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.422258174934948, phi_t_st: 0.48164826140765704, phi_il: -0.4565464490342663, phi_k_st: -0.2901823156572023, phi_k_sw: -0.33166331251631026, phi_a_st: 0.21778889961629866, phi_a_sw: 0.6282549987423022, dphi_b: 2.2787351350263574, bias: 0.3441592516972957}
      inter_leg: {phi_t_st: -0.7247247209156313, phi_il: -1.6887644301100484, phi_k_st: -0.36057503514636624, phi_a_st: 0.5390494111919639, phi_a_sw: 0.2114541482361659, dphi_b: 0.5644200068105626, dphi_il: -1.0669473947121106, bias: 0.9831010039171038}
      stance_knee: {phi_k_st: -3.0844488252421502, dphi_k_st: -2.1637041725241826, bias: 3.0905289597247996}
      swing_knee: {phi_b: -0.30553958643577533, phi_il: 0.21529530340736802, phi_k_st: 0.15240944496014405, phi_k_sw: -0.2582432701736988, phi_a_st: -0.2821694179408307, dphi_t_st: -0.254576448010845, dphi_il: -0.32916329619977064, dphi_k_sw: -0.541842620893493, bias: -0.1029627457221031}
      stance_ankle: {phi_il: 0.3615631783301313, phi_k_st: 0.4105606309800561, phi_k_sw: -0.9474806162815446, phi_a_st: -2.686473042135458, phi_a_sw: 0.6337495874013155, dphi_t_st: 0.6153218784627853, dphi_a_st: -0.7081223670647788, dphi_a_sw: 1.574754604363427, DS: -0.5416021268008842, bias: 0.23342304562945004}
      swing_ankle: {phi_k_sw: -0.28152360177028474, phi_a_st: -0.2100726998218945, phi_a_sw: -0.3771107592508004, dphi_t_st: 0.2880075529121445, dphi_k_sw: 0.3253114668729124, dphi_a_st: -0.21009020182693053, dphi_a_sw: -0.34954217074565846, DS: -0.4004453313803639, bias: 0.18399296247924207}
    init:
      upper_body: {phi_b: -0.3556790353421226, phi_t_st: 0.18411899927857225, phi_il: -0.17324424317941123, phi_k_st: 0.14331050164146628, phi_k_sw: -0.02520760950296463, phi_a_st: -0.07803211570044866, phi_a_sw: -0.2776536542762901, dphi_b: -0.9254992084667867, bias: 0.28612078920828765}
      inter_leg: {phi_t_st: 0.163777675293893, phi_il: 0.4393800559054716, phi_k_st: 0.06182578423763565, phi_a_st: -0.10266108207607666, phi_a_sw: 0.29074500604585685, dphi_b: 0.07374955677402328, dphi_il: -0.017642228022788687, bias: -0.15357008330330696}
      stance_knee: {phi_k_st: 0.3919293227569721, dphi_k_st: 0.4545790877982971, bias: 0.03773321185767491}
      swing_knee: {phi_b: 0.22633019722964962, phi_il: 0.08205726363166928, phi_k_st: -0.1327517451280883, phi_k_sw: 0.280258132164585, phi_a_st: 0.15052909489867752, dphi_t_st: 0.03763993386635623, dphi_il: 0.0417456068967742, dphi_k_sw: -0.14686475476425292, bias: 0.24981690862633613}
      stance_ankle: {phi_il: 0.1490625052061282, phi_k_st: 0.03914845702433527, phi_k_sw: -0.03952558980875554, phi_a_st: -0.4903251486572753, phi_a_sw: 0.40309115796887995, dphi_t_st: -0.059792894508993666, dphi_a_st: -0.5944696572020309, dphi_a_sw: -0.30780170296801346, DS: -0.04352668634569631, bias: 0.7312358038455256}
      swing_ankle: {phi_k_sw: 0.1248914226003177, phi_a_st: -0.375722782190496, phi_a_sw: -0.4290328301226153, dphi_t_st: -0.22288735046945005, dphi_k_sw: 0.2214537666372824, dphi_a_st: 0.33929785372333643, dphi_a_sw: -0.331270057073107, DS: 0.33146635007181735, bias: 0.632868290881801}

- generation: 4334
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12101799837108547
    learning_rates: {upper_body: 0.9246303430734497, inter_leg: 0.6050019939558269, stance_knee: 1.1433430627621861, swing_knee: 0.5548016406263314, stance_ankle: 0.9967966352048877, swing_ankle: 1.3681059557606527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4169488910106784, phi_t_st: 0.4885033723450265, phi_il: -0.4531530178870455, phi_k_st: -0.28537676411190943, phi_k_sw: -0.3349608995512312, phi_a_st: 0.24785839268691742, phi_a_sw: 0.6396659076420733, dphi_b: 2.2668125432075827, bias: 0.3418190640336057}
      inter_leg: {phi_t_st: -0.7282825256763782, phi_il: -1.7125969236805392, phi_k_st: -0.3466196371574701, phi_a_st: 0.5176298682786143, phi_a_sw: 0.20785106496905134, dphi_b: 0.5566979137861302, dphi_il: -1.0567099007087972, bias: 0.9773574631693422}
      stance_knee: {phi_k_st: -3.073990417363369, dphi_k_st: -2.1600505806455303, bias: 3.0854369538164703}
      swing_knee: {phi_b: -0.32159772767187944, phi_il: 0.2129178089303907, phi_k_st: 0.1501375212151328, phi_k_sw: -0.24183645441645865, phi_a_st: -0.2746093733425839, dphi_t_st: -0.2682235706123521, dphi_il: -0.3276312003150586, dphi_k_sw: -0.541211861419723, bias: -0.11342268424023086}
      stance_ankle: {phi_il: 0.3860694095807482, phi_k_st: 0.45453069123842516, phi_k_sw: -0.9760883123628277, phi_a_st: -2.6797637470118483, phi_a_sw: 0.6047518747627587, dphi_t_st: 0.6355606740713604, dphi_a_st: -0.7154077609976642, dphi_a_sw: 1.5579842804343296, DS: -0.5676652699181799, bias: 0.21880785775250067}
      swing_ankle: {phi_k_sw: -0.2825775444785555, phi_a_st: -0.1854430112077763, phi_a_sw: -0.37763534583564173, dphi_t_st: 0.2739447114079242, dphi_k_sw: 0.31144811658893423, dphi_a_st: -0.1648336707047002, dphi_a_sw: -0.34528592934461644, DS: -0.39466695533082474, bias: 0.16527747145778307}
    init:
      upper_body: {phi_b: -0.3759963928243792, phi_t_st: 0.1924092286043073, phi_il: -0.16528622074846316, phi_k_st: 0.13551306786594236, phi_k_sw: -0.03176635420686214, phi_a_st: -0.10412488564863498, phi_a_sw: -0.25293959507231123, dphi_b: -0.9239857252962346, bias: 0.2811864091620592}
      inter_leg: {phi_t_st: 0.1635976074527689, phi_il: 0.4236051235807665, phi_k_st: 0.044695765228624035, phi_a_st: -0.06614326359002091, phi_a_sw: 0.285294101867334, dphi_b: 0.08108944893673918, dphi_il: -0.021441742124168103, bias: -0.1686549279993847}
      stance_knee: {phi_k_st: 0.3842502652302147, dphi_k_st: 0.45563039336264577, bias: 0.0597810026794082}
      swing_knee: {phi_b: 0.2292047553038391, phi_il: 0.062435333497493105, phi_k_st: -0.13992489643596134, phi_k_sw: 0.2669594409475481, phi_a_st: 0.16074650808768648, dphi_t_st: 0.048383370013481836, dphi_il: 0.053175320954004276, dphi_k_sw: -0.14668795678511473, bias: 0.2313958922040522}
      stance_ankle: {phi_il: 0.1593348448568654, phi_k_st: 0.10862007900028517, phi_k_sw: -0.04321763307855113, phi_a_st: -0.47069128982832775, phi_a_sw: 0.3873226372144319, dphi_t_st: -0.044331412830467196, dphi_a_st: -0.588476317139767, dphi_a_sw: -0.331664011735532, DS: -0.04850788409889943, bias: 0.7180194293123696}
      swing_ankle: {phi_k_sw: 0.11148990877485208, phi_a_st: -0.3099357854010571, phi_a_sw: -0.41736624685651963, dphi_t_st: -0.20832592121525234, dphi_k_sw: 0.2108768648475426, dphi_a_st: 0.3712433824448629, dphi_a_sw: -0.3268400918540918, DS: 0.32361574276792693, bias: 0.7060414924658107}

- generation: 4335
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09911273216285621
    learning_rates: {upper_body: 0.9198430064094757, inter_leg: 0.6442423416404828, stance_knee: 1.1663473872854235, swing_knee: 0.5342559714032709, stance_ankle: 1.055408179766307, swing_ankle: 1.3680991045503212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4280798944857251, phi_t_st: 0.48166596396783307, phi_il: -0.39633314724698987, phi_k_st: -0.27940164455936234, phi_k_sw: -0.3382824321026109, phi_a_st: 0.2546355474540592, phi_a_sw: 0.6426388642537965, dphi_b: 2.2708542952213273, bias: 0.3480925792287998}
      inter_leg: {phi_t_st: -0.7229545492226918, phi_il: -1.713975084322416, phi_k_st: -0.3616155586203115, phi_a_st: 0.5526359261074936, phi_a_sw: 0.21027010867676685, dphi_b: 0.5665156600178464, dphi_il: -1.064417086521972, bias: 0.9757342714939659}
      stance_knee: {phi_k_st: -3.081421057886996, dphi_k_st: -2.1668193180354063, bias: 3.110157725951726}
      swing_knee: {phi_b: -0.3196035383147929, phi_il: 0.21872607560904653, phi_k_st: 0.1488527006310984, phi_k_sw: -0.2565331373522327, phi_a_st: -0.2919890218122498, dphi_t_st: -0.25729565887307704, dphi_il: -0.3261167560925271, dphi_k_sw: -0.541231463763608, bias: -0.11024590549498413}
      stance_ankle: {phi_il: 0.39448096593290305, phi_k_st: 0.39822391700368515, phi_k_sw: -0.96950081123673, phi_a_st: -2.6937023933787074, phi_a_sw: 0.5850916309881873, dphi_t_st: 0.6320234071470832, dphi_a_st: -0.7092518417083078, dphi_a_sw: 1.5804107963449001, DS: -0.542951392387995, bias: 0.22293248688990713}
      swing_ankle: {phi_k_sw: -0.28095759595173236, phi_a_st: -0.21614478468595988, phi_a_sw: -0.35617709076642107, dphi_t_st: 0.2841211251425645, dphi_k_sw: 0.2919319741616679, dphi_a_st: -0.19937341334604425, dphi_a_sw: -0.348650726932977, DS: -0.4087887657424761, bias: 0.18003926184525446}
    init:
      upper_body: {phi_b: -0.3548309789096071, phi_t_st: 0.18629671769316802, phi_il: -0.2729006827507551, phi_k_st: 0.1326563522017238, phi_k_sw: -0.023059041983228744, phi_a_st: -0.0715333211187723, phi_a_sw: -0.2941869184923164, dphi_b: -0.9342146210814654, bias: 0.27685416414335984}
      inter_leg: {phi_t_st: 0.17197884638978306, phi_il: 0.4261109068004203, phi_k_st: 0.07682754655449503, phi_a_st: -0.07660925703814966, phi_a_sw: 0.2921365858964591, dphi_b: 0.07518124477245156, dphi_il: -0.01638560753963387, bias: -0.16556402871838882}
      stance_knee: {phi_k_st: 0.4092908458408745, dphi_k_st: 0.45466972939809747, bias: -0.039520633407890644}
      swing_knee: {phi_b: 0.23341905074726846, phi_il: 0.05670070640048958, phi_k_st: -0.13744318110812742, phi_k_sw: 0.26582761712285097, phi_a_st: 0.15566715992321806, dphi_t_st: 0.02774091131996325, dphi_il: 0.0006287579958717622, dphi_k_sw: -0.14283012632165584, bias: 0.24659427868446862}
      stance_ankle: {phi_il: 0.14170445651307736, phi_k_st: 0.012918879908836063, phi_k_sw: -0.03162170019833625, phi_a_st: -0.4813269629753768, phi_a_sw: 0.3892560541721575, dphi_t_st: -0.05387713060389575, dphi_a_st: -0.5921075894199906, dphi_a_sw: -0.3116573007386127, DS: -0.0391283461665054, bias: 0.7103973797890069}
      swing_ankle: {phi_k_sw: 0.1338801141863392, phi_a_st: -0.39104846643113844, phi_a_sw: -0.3999137331760813, dphi_t_st: -0.21928867373914315, dphi_k_sw: 0.2093477061524315, dphi_a_st: 0.34059214175090446, dphi_a_sw: -0.3196622026686762, DS: 0.3358671973536422, bias: 0.6372622229886493}

- generation: 4336
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.15806856360297927
    learning_rates: {upper_body: 0.903842680384043, inter_leg: 0.5808008961343176, stance_knee: 1.1485678168690812, swing_knee: 0.5376199027794208, stance_ankle: 0.9999211785642058, swing_ankle: 1.357157732869431}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4080136788927862, phi_t_st: 0.4613733565864554, phi_il: -0.44984225694913926, phi_k_st: -0.25674765900570196, phi_k_sw: -0.3362055352472341, phi_a_st: 0.23116012867699426, phi_a_sw: 0.6349591284971137, dphi_b: 2.2718563090562642, bias: 0.3423378522473711}
      inter_leg: {phi_t_st: -0.7313948424211584, phi_il: -1.6773991890293938, phi_k_st: -0.34717959755399713, phi_a_st: 0.5373413013551173, phi_a_sw: 0.20771541457374798, dphi_b: 0.5740218541236586, dphi_il: -1.0618102804609963, bias: 0.9661889523849908}
      stance_knee: {phi_k_st: -3.0802297071787965, dphi_k_st: -2.177519050497525, bias: 3.1081480457274804}
      swing_knee: {phi_b: -0.30163895716039335, phi_il: 0.20763252667504026, phi_k_st: 0.14934309525990602, phi_k_sw: -0.25225898090306603, phi_a_st: -0.27166959211582486, dphi_t_st: -0.25806148793283534, dphi_il: -0.33485152594816664, dphi_k_sw: -0.5505585040227483, bias: -0.09706393991313106}
      stance_ankle: {phi_il: 0.3970925282551139, phi_k_st: 0.42032210485989635, phi_k_sw: -1.0270847147527105, phi_a_st: -2.6718416496213058, phi_a_sw: 0.5756844576724535, dphi_t_st: 0.6149881334680041, dphi_a_st: -0.6988004702210681, dphi_a_sw: 1.6003697343322176, DS: -0.5350820616454445, bias: 0.21487823513983115}
      swing_ankle: {phi_k_sw: -0.2707952630907141, phi_a_st: -0.21761686774444353, phi_a_sw: -0.36066742875543534, dphi_t_st: 0.27524835591456276, dphi_k_sw: 0.30556859674386455, dphi_a_st: -0.2154982713126986, dphi_a_sw: -0.30676594956799735, DS: -0.37643282403279604, bias: 0.16819794958002846}
    init:
      upper_body: {phi_b: -0.3577433556745712, phi_t_st: 0.1989571791328238, phi_il: -0.17213711166350473, phi_k_st: 0.1745352793408911, phi_k_sw: -0.020892283592057817, phi_a_st: -0.08320833470190346, phi_a_sw: -0.27193236545206717, dphi_b: -0.9080665003975428, bias: 0.2771825608718372}
      inter_leg: {phi_t_st: 0.1652882112295845, phi_il: 0.43648674128580417, phi_k_st: 0.044942956737903, phi_a_st: -0.08383566166333163, phi_a_sw: 0.2931341235679144, dphi_b: 0.06493691244542416, dphi_il: -0.022261833555368007, bias: -0.14556104112245905}
      stance_knee: {phi_k_st: 0.362703764862606, dphi_k_st: 0.3904102953627195, bias: 0.029232996144738628}
      swing_knee: {phi_b: 0.23190620125725836, phi_il: 0.060974023396466855, phi_k_st: -0.14336995505537986, phi_k_sw: 0.26222835122260546, phi_a_st: 0.15855808563881257, dphi_t_st: 0.040086395139394625, dphi_il: 0.04266810282083406, dphi_k_sw: -0.1494645677382764, bias: 0.22744582035464742}
      stance_ankle: {phi_il: 0.13996462574767457, phi_k_st: 0.025665367487370267, phi_k_sw: -0.018021137320477547, phi_a_st: -0.46868577814828116, phi_a_sw: 0.3854851338295886, dphi_t_st: -0.039984512037113076, dphi_a_st: -0.5828704282377758, dphi_a_sw: -0.31965851850806515, DS: -3.224446681457122e-05, bias: 0.734868004810284}
      swing_ankle: {phi_k_sw: 0.08874356196628631, phi_a_st: -0.3612654575665779, phi_a_sw: -0.38140852470142383, dphi_t_st: -0.18753321756603805, dphi_k_sw: 0.22632355353153857, dphi_a_st: 0.3268796762514946, dphi_a_sw: -0.3131668972470146, DS: 0.3468900367014791, bias: 0.7187576542391706}

- generation: 4337
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23368085627238563
    learning_rates: {upper_body: 0.9260905871747632, inter_leg: 0.583108705287136, stance_knee: 1.1506609459120682, swing_knee: 0.5262712791760632, stance_ankle: 1.0006587901879607, swing_ankle: 1.355937794734273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.409394873458728, phi_t_st: 0.4835300710115399, phi_il: -0.44853272086095175, phi_k_st: -0.26366975562662454, phi_k_sw: -0.33812012701321426, phi_a_st: 0.20757615894744572, phi_a_sw: 0.6433788552204974, dphi_b: 2.2644135828363083, bias: 0.3375083016178751}
      inter_leg: {phi_t_st: -0.7233961160419979, phi_il: -1.695822970016987, phi_k_st: -0.34539211464085534, phi_a_st: 0.5392201475403987, phi_a_sw: 0.20922008217327673, dphi_b: 0.5413649050242345, dphi_il: -1.065790373900323, bias: 0.9701239526274168}
      stance_knee: {phi_k_st: -3.076891153301769, dphi_k_st: -2.1716256098008024, bias: 3.1028726181669706}
      swing_knee: {phi_b: -0.30697170127085305, phi_il: 0.20713827041178104, phi_k_st: 0.14839516412319265, phi_k_sw: -0.25205129335740767, phi_a_st: -0.2734696196737587, dphi_t_st: -0.25289161798071963, dphi_il: -0.3334665174253403, dphi_k_sw: -0.5459861568235242, bias: -0.08903846326990864}
      stance_ankle: {phi_il: 0.4011698444461724, phi_k_st: 0.4215979432436104, phi_k_sw: -1.0254503274289297, phi_a_st: -2.6820788650902236, phi_a_sw: 0.604641700151114, dphi_t_st: 0.6187382268601326, dphi_a_st: -0.7081318317272813, dphi_a_sw: 1.5942469039744136, DS: -0.5380115373483051, bias: 0.2192329905145293}
      swing_ankle: {phi_k_sw: -0.27554641675242886, phi_a_st: -0.21460166621201135, phi_a_sw: -0.3666694762448888, dphi_t_st: 0.271295539554146, dphi_k_sw: 0.30748346484330824, dphi_a_st: -0.20620094187464377, dphi_a_sw: -0.30821209599958405, DS: -0.3821300932545252, bias: 0.16718693738518486}
    init:
      upper_body: {phi_b: -0.35307333857615497, phi_t_st: 0.18287238644413556, phi_il: -0.17388908738890166, phi_k_st: 0.1770568530393737, phi_k_sw: -0.018497146304617306, phi_a_st: -0.08075328777897887, phi_a_sw: -0.2730662255322874, dphi_b: -0.9071135171707824, bias: 0.27174047561357917}
      inter_leg: {phi_t_st: 0.15824156108049311, phi_il: 0.4250650717695623, phi_k_st: 0.036994585094713345, phi_a_st: -0.08403680454113056, phi_a_sw: 0.29032239397359083, dphi_b: 0.08505124798686622, dphi_il: -0.01880259944660906, bias: -0.1487079126075804}
      stance_knee: {phi_k_st: 0.388570117159772, dphi_k_st: 0.3866803629482236, bias: 0.030922081582110388}
      swing_knee: {phi_b: 0.2254277136360101, phi_il: 0.05996107811650153, phi_k_st: -0.14382298805531488, phi_k_sw: 0.26524508716446143, phi_a_st: 0.16639274139215712, dphi_t_st: 0.04011645348353087, dphi_il: 0.044520336804585274, dphi_k_sw: -0.1581567037726306, bias: 0.22874279782277634}
      stance_ankle: {phi_il: 0.13580365998678734, phi_k_st: 0.025838320854051307, phi_k_sw: -0.011524837736244386, phi_a_st: -0.45210605276146126, phi_a_sw: 0.4045231460924402, dphi_t_st: -0.04312777385016067, dphi_a_st: -0.5921496836998449, dphi_a_sw: -0.31149032074398025, DS: -8.598632995800436e-05, bias: 0.7354991997295883}
      swing_ankle: {phi_k_sw: 0.09478571177692041, phi_a_st: -0.3635951289322536, phi_a_sw: -0.40510338614985525, dphi_t_st: -0.18059212296812097, dphi_k_sw: 0.2342430828980129, dphi_a_st: 0.3226374679566321, dphi_a_sw: -0.3104117174056117, DS: 0.3569705281512884, bias: 0.7157065568476363}

- generation: 4338
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19016520640709086
    learning_rates: {upper_body: 0.9132209831818984, inter_leg: 0.6064110250998553, stance_knee: 1.1541642153938731, swing_knee: 0.5419684737869291, stance_ankle: 1.0094062396781243, swing_ankle: 1.4292096543906854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4049501969929468, phi_t_st: 0.48360782449341394, phi_il: -0.406499218184322, phi_k_st: -0.2874402910834587, phi_k_sw: -0.33070857818582233, phi_a_st: 0.23450245217743784, phi_a_sw: 0.635646099617323, dphi_b: 2.2710507953600985, bias: 0.33190716257443725}
      inter_leg: {phi_t_st: -0.7225994475164248, phi_il: -1.6926456766690936, phi_k_st: -0.3648438194121734, phi_a_st: 0.5626128351436362, phi_a_sw: 0.19756460184410127, dphi_b: 0.5631922571793813, dphi_il: -1.07570568437441, bias: 0.9771775787103661}
      stance_knee: {phi_k_st: -3.0973116341639133, dphi_k_st: -2.1414979947151873, bias: 3.1091723505438194}
      swing_knee: {phi_b: -0.3037578451035777, phi_il: 0.21734686534519876, phi_k_st: 0.15277103526432595, phi_k_sw: -0.2556710479582166, phi_a_st: -0.29166723028492697, dphi_t_st: -0.2617377684683816, dphi_il: -0.32975046635699895, dphi_k_sw: -0.5489697134883295, bias: -0.08932358972459763}
      stance_ankle: {phi_il: 0.3601350869919727, phi_k_st: 0.38871939584577225, phi_k_sw: -0.9953666861177617, phi_a_st: -2.68648690459307, phi_a_sw: 0.621959701024761, dphi_t_st: 0.628680623969634, dphi_a_st: -0.7058849775980418, dphi_a_sw: 1.5756693116370053, DS: -0.5341044649453326, bias: 0.22716924493089966}
      swing_ankle: {phi_k_sw: -0.27275625623734784, phi_a_st: -0.17553353560539636, phi_a_sw: -0.3523794395967728, dphi_t_st: 0.23686901727799856, dphi_k_sw: 0.32451458156530444, dphi_a_st: -0.16181435855894247, dphi_a_sw: -0.35847201507730486, DS: -0.38218374596170296, bias: 0.15183463891351032}
    init:
      upper_body: {phi_b: -0.35742445562531533, phi_t_st: 0.19394433732859706, phi_il: -0.27148678780596047, phi_k_st: 0.12927968464263426, phi_k_sw: -0.02991452825904292, phi_a_st: -0.10808248257492185, phi_a_sw: -0.2668166430733258, dphi_b: -0.9318117000985436, bias: 0.27844133548236316}
      inter_leg: {phi_t_st: 0.17056815254158508, phi_il: 0.4328945329024161, phi_k_st: 0.07549743677810639, phi_a_st: -0.08410760335153541, phi_a_sw: 0.29020835186594435, dphi_b: 0.06938048940797437, dphi_il: -0.009727767387336366, bias: -0.15749160543577387}
      stance_knee: {phi_k_st: 0.41649029821805444, dphi_k_st: 0.4463903647463639, bias: -0.008337686115105495}
      swing_knee: {phi_b: 0.2300769050136309, phi_il: 0.07900971866160311, phi_k_st: -0.1377913225008654, phi_k_sw: 0.27258429959577896, phi_a_st: 0.15344882183151912, dphi_t_st: 0.05507982117327428, dphi_il: 0.04829995789839714, dphi_k_sw: -0.14128007127197234, bias: 0.23135576851866893}
      stance_ankle: {phi_il: 0.1556420764399983, phi_k_st: -0.013507213242867792, phi_k_sw: -0.006331886267087344, phi_a_st: -0.478395806289772, phi_a_sw: 0.40358889538477527, dphi_t_st: -0.04448781548455067, dphi_a_st: -0.5944894129739202, dphi_a_sw: -0.33404203992492265, DS: -0.040501021313894416, bias: 0.7371822822993463}
      swing_ankle: {phi_k_sw: 0.11679015009211545, phi_a_st: -0.28316158137470027, phi_a_sw: -0.42505025365925175, dphi_t_st: -0.22776960203462515, dphi_k_sw: 0.2311409129725981, dphi_a_st: 0.3475951594371745, dphi_a_sw: -0.31763267651655536, DS: 0.3208327312917839, bias: 0.7185513712244621}

- generation: 4339
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12237181380773718
    learning_rates: {upper_body: 0.8994662278915513, inter_leg: 0.6412797760791874, stance_knee: 1.1456209722114044, swing_knee: 0.5551177729085387, stance_ankle: 1.003591149103672, swing_ankle: 1.3773863440085081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.394623763378809, phi_t_st: 0.4925440944123641, phi_il: -0.4629694369149093, phi_k_st: -0.29202332053549074, phi_k_sw: -0.32617753521978876, phi_a_st: 0.22515150813249302, phi_a_sw: 0.6321869807648032, dphi_b: 2.2673697883725765, bias: 0.34118378170156605}
      inter_leg: {phi_t_st: -0.7391536251127885, phi_il: -1.711675883857746, phi_k_st: -0.3512525309347894, phi_a_st: 0.5465481284861485, phi_a_sw: 0.21374650267646123, dphi_b: 0.5415844817536895, dphi_il: -1.0644396388459965, bias: 0.9707232595883344}
      stance_knee: {phi_k_st: -3.0772184978114994, dphi_k_st: -2.1323483988302843, bias: 3.10461482003626}
      swing_knee: {phi_b: -0.32036251762710694, phi_il: 0.19443004200397745, phi_k_st: 0.15071478726103346, phi_k_sw: -0.2501799816115022, phi_a_st: -0.2801423258863022, dphi_t_st: -0.2676109509044988, dphi_il: -0.31926558105439, dphi_k_sw: -0.5204838989752298, bias: -0.10460849242265616}
      stance_ankle: {phi_il: 0.3912986422771058, phi_k_st: 0.4076641314997695, phi_k_sw: -1.032682612879795, phi_a_st: -2.7068697908727595, phi_a_sw: 0.5718415595243008, dphi_t_st: 0.6180729536965912, dphi_a_st: -0.7208175363196874, dphi_a_sw: 1.5972455628203222, DS: -0.5319239504190918, bias: 0.22321712124852947}
      swing_ankle: {phi_k_sw: -0.24833902242366454, phi_a_st: -0.21600590558224128, phi_a_sw: -0.3427482969756737, dphi_t_st: 0.2685101522312816, dphi_k_sw: 0.3041647584291365, dphi_a_st: -0.21633257842031853, dphi_a_sw: -0.36185430233962457, DS: -0.3789638609686295, bias: 0.17784441846648263}
    init:
      upper_body: {phi_b: -0.36475987473066507, phi_t_st: 0.20960587647875548, phi_il: -0.18053018697550297, phi_k_st: 0.1337056613335376, phi_k_sw: -0.01918764896630066, phi_a_st: -0.05969842060833665, phi_a_sw: -0.25653582774935807, dphi_b: -0.9157674930599577, bias: 0.27602250738725087}
      inter_leg: {phi_t_st: 0.16582974637278083, phi_il: 0.43115687682540743, phi_k_st: 0.05759142886758845, phi_a_st: -0.08670892026826524, phi_a_sw: 0.29319887396338357, dphi_b: 0.0656815400394045, dphi_il: -0.020220085251245832, bias: -0.14648996460434774}
      stance_knee: {phi_k_st: 0.39726928110517784, dphi_k_st: 0.45136970459434994, bias: -0.02058419171888171}
      swing_knee: {phi_b: 0.2283290535248043, phi_il: 0.048140007971096965, phi_k_st: -0.13654222613174988, phi_k_sw: 0.2584951556038848, phi_a_st: 0.1547748210376025, dphi_t_st: 0.05204358444455159, dphi_il: 0.06133162458082379, dphi_k_sw: -0.14951532635853854, bias: 0.2351476072574852}
      stance_ankle: {phi_il: 0.14466638724543135, phi_k_st: 0.039782908715203215, phi_k_sw: -0.02251089903771617, phi_a_st: -0.49249326264336607, phi_a_sw: 0.3856299176962503, dphi_t_st: -0.04516535926466288, dphi_a_st: -0.5929541809437477, dphi_a_sw: -0.31373024212502615, DS: -0.043662972852803676, bias: 0.7202430036329655}
      swing_ankle: {phi_k_sw: 0.12890667684902862, phi_a_st: -0.37815869137878627, phi_a_sw: -0.4221343156271367, dphi_t_st: -0.1825598783322245, dphi_k_sw: 0.21961909571845095, dphi_a_st: 0.3338674786708529, dphi_a_sw: -0.303244942067625, DS: 0.3179051085981176, bias: 0.5877933522369118}

- generation: 4340
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12237181380773718
    learning_rates: {upper_body: 0.8994662278915513, inter_leg: 0.6412797760791874, stance_knee: 1.1456209722114044, swing_knee: 0.5551177729085387, stance_ankle: 1.003591149103672, swing_ankle: 1.3773863440085081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.394623763378809, phi_t_st: 0.4925440944123641, phi_il: -0.4629694369149093, phi_k_st: -0.29202332053549074, phi_k_sw: -0.32617753521978876, phi_a_st: 0.22515150813249302, phi_a_sw: 0.6321869807648032, dphi_b: 2.2673697883725765, bias: 0.34118378170156605}
      inter_leg: {phi_t_st: -0.7391536251127885, phi_il: -1.711675883857746, phi_k_st: -0.3512525309347894, phi_a_st: 0.5465481284861485, phi_a_sw: 0.21374650267646123, dphi_b: 0.5415844817536895, dphi_il: -1.0644396388459965, bias: 0.9707232595883344}
      stance_knee: {phi_k_st: -3.0772184978114994, dphi_k_st: -2.1323483988302843, bias: 3.10461482003626}
      swing_knee: {phi_b: -0.32036251762710694, phi_il: 0.19443004200397745, phi_k_st: 0.15071478726103346, phi_k_sw: -0.2501799816115022, phi_a_st: -0.2801423258863022, dphi_t_st: -0.2676109509044988, dphi_il: -0.31926558105439, dphi_k_sw: -0.5204838989752298, bias: -0.10460849242265616}
      stance_ankle: {phi_il: 0.3912986422771058, phi_k_st: 0.4076641314997695, phi_k_sw: -1.032682612879795, phi_a_st: -2.7068697908727595, phi_a_sw: 0.5718415595243008, dphi_t_st: 0.6180729536965912, dphi_a_st: -0.7208175363196874, dphi_a_sw: 1.5972455628203222, DS: -0.5319239504190918, bias: 0.22321712124852947}
      swing_ankle: {phi_k_sw: -0.24833902242366454, phi_a_st: -0.21600590558224128, phi_a_sw: -0.3427482969756737, dphi_t_st: 0.2685101522312816, dphi_k_sw: 0.3041647584291365, dphi_a_st: -0.21633257842031853, dphi_a_sw: -0.36185430233962457, DS: -0.3789638609686295, bias: 0.17784441846648263}
    init:
      upper_body: {phi_b: -0.36475987473066507, phi_t_st: 0.20960587647875548, phi_il: -0.18053018697550297, phi_k_st: 0.1337056613335376, phi_k_sw: -0.01918764896630066, phi_a_st: -0.05969842060833665, phi_a_sw: -0.25653582774935807, dphi_b: -0.9157674930599577, bias: 0.27602250738725087}
      inter_leg: {phi_t_st: 0.16582974637278083, phi_il: 0.43115687682540743, phi_k_st: 0.05759142886758845, phi_a_st: -0.08670892026826524, phi_a_sw: 0.29319887396338357, dphi_b: 0.0656815400394045, dphi_il: -0.020220085251245832, bias: -0.14648996460434774}
      stance_knee: {phi_k_st: 0.39726928110517784, dphi_k_st: 0.45136970459434994, bias: -0.02058419171888171}
      swing_knee: {phi_b: 0.2283290535248043, phi_il: 0.048140007971096965, phi_k_st: -0.13654222613174988, phi_k_sw: 0.2584951556038848, phi_a_st: 0.1547748210376025, dphi_t_st: 0.05204358444455159, dphi_il: 0.06133162458082379, dphi_k_sw: -0.14951532635853854, bias: 0.2351476072574852}
      stance_ankle: {phi_il: 0.14466638724543135, phi_k_st: 0.039782908715203215, phi_k_sw: -0.02251089903771617, phi_a_st: -0.49249326264336607, phi_a_sw: 0.3856299176962503, dphi_t_st: -0.04516535926466288, dphi_a_st: -0.5929541809437477, dphi_a_sw: -0.31373024212502615, DS: -0.043662972852803676, bias: 0.7202430036329655}
      swing_ankle: {phi_k_sw: 0.12890667684902862, phi_a_st: -0.37815869137878627, phi_a_sw: -0.4221343156271367, dphi_t_st: -0.1825598783322245, dphi_k_sw: 0.21961909571845095, dphi_a_st: 0.3338674786708529, dphi_a_sw: -0.303244942067625, DS: 0.3179051085981176, bias: 0.5877933522369118}

- generation: 4341
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.07627775987346974
    learning_rates: {upper_body: 0.9450844849254945, inter_leg: 0.6379490243445078, stance_knee: 1.1584870309195907, swing_knee: 0.5399937318985212, stance_ankle: 1.0588549651947645, swing_ankle: 1.3912884874344398}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4042270399731271, phi_t_st: 0.4648440146027938, phi_il: -0.4353899246139883, phi_k_st: -0.28946895410915735, phi_k_sw: -0.3143393871043766, phi_a_st: 0.24425536928670802, phi_a_sw: 0.6413945780052279, dphi_b: 2.2755018154453763, bias: 0.32823215789616783}
      inter_leg: {phi_t_st: -0.7363206711585505, phi_il: -1.6981844957752819, phi_k_st: -0.3583993264983277, phi_a_st: 0.5575866269257623, phi_a_sw: 0.21274330587828347, dphi_b: 0.5319888480478522, dphi_il: -1.0761307689787047, bias: 0.9785242114325062}
      stance_knee: {phi_k_st: -3.094312388423248, dphi_k_st: -2.1875442856012226, bias: 3.116346684123293}
      swing_knee: {phi_b: -0.29792822879471265, phi_il: 0.21551118017758017, phi_k_st: 0.14466798728097763, phi_k_sw: -0.2576420838305989, phi_a_st: -0.2665390163430475, dphi_t_st: -0.25624522509930486, dphi_il: -0.3358411037659609, dphi_k_sw: -0.5195536044521334, bias: -0.09962598402851161}
      stance_ankle: {phi_k_st: 0.3883574128194301, phi_k_sw: -1.0138691454159607, phi_a_st: -2.680762642757582, phi_a_sw: 0.6278540404861714, dphi_t_st: 0.628243372003558, dphi_a_st: -0.7114461013786022, dphi_a_sw: 1.5670617066535628, DS: -0.5397565089629868, bias: 0.18470631579168795}
      swing_ankle: {phi_k_sw: -0.2857850332149917, phi_a_st: -0.2189558685204147, phi_a_sw: -0.3390876331587294, dphi_t_st: 0.2537630215441647, dphi_k_sw: 0.3270730914991695, dphi_a_st: -0.19667426167187518, dphi_a_sw: -0.3497564423035878, DS: -0.40500716185101543, bias: 0.16901503442164215}
    init:
      upper_body: {phi_b: -0.38807496261555824, phi_t_st: 0.18130947716989262, phi_il: -0.15980895322954625, phi_k_st: 0.14770622830972227, phi_k_sw: -0.03088631492395948, phi_a_st: -0.11867166461116345, phi_a_sw: -0.268037330516615, dphi_b: -0.9379598365480191, bias: 0.287600870145613}
      inter_leg: {phi_t_st: 0.15832247003859382, phi_il: 0.4285396732596897, phi_k_st: 0.06837144598672529, phi_a_st: -0.07736911751524918, phi_a_sw: 0.2858064856704015, dphi_b: 0.0793711895512259, dphi_il: -0.014852853796687462, bias: -0.15621676045646074}
      stance_knee: {phi_k_st: 0.4383216554544171, dphi_k_st: 0.41726326569570765, bias: 0.0049807698635739445}
      swing_knee: {phi_b: 0.23170471139048612, phi_il: 0.052923847027956654, phi_k_st: -0.14257525558036166, phi_k_sw: 0.2588148463041784, phi_a_st: 0.15732865748872848, dphi_t_st: 0.022852314491951214, dphi_il: 0.05178812758494609, dphi_k_sw: -0.14115589292499564, bias: 0.23469654412263777}
      stance_ankle: {phi_k_st: -0.005905876325834461, phi_k_sw: -0.011755638795694233, phi_a_st: -0.4692039471719047, phi_a_sw: 0.3848438539032525, dphi_t_st: -0.03503440905912897, dphi_a_st: -0.5889969742703831, dphi_a_sw: -0.33055384705664653, DS: -0.00635125124469406, bias: 0.771470278319542}
      swing_ankle: {phi_k_sw: 0.13104289019198062, phi_a_st: -0.36259772295706444, phi_a_sw: -0.41841640175860173, dphi_t_st: -0.18361261265986892, dphi_k_sw: 0.19580412327301275, dphi_a_st: 0.34934380465014203, dphi_a_sw: -0.3224570773504277, DS: 0.32423736378185736, bias: 0.6027123527871053}

- generation: 4342
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12785522989918302
    learning_rates: {upper_body: 0.9061228195141868, inter_leg: 0.642575682158487, stance_knee: 1.1366587075658, swing_knee: 0.5561688146852738, stance_ankle: 1.0098947524388289, swing_ankle: 1.3800348740267803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3987633003537434, phi_t_st: 0.48768047972011846, phi_il: -0.46406458066411516, phi_k_st: -0.2899796870538472, phi_k_sw: -0.32696053899908517, phi_a_st: 0.22979294351989007, phi_a_sw: 0.628310952237893, dphi_b: 2.2589222447357282, bias: 0.3344829476288998}
      inter_leg: {phi_t_st: -0.7356624960062957, phi_il: -1.7065763403591367, phi_k_st: -0.35634981690382617, phi_a_st: 0.5443842154693542, phi_a_sw: 0.21151175643176917, dphi_b: 0.540102892080235, dphi_il: -1.0633853052074114, bias: 0.9732148895651027}
      stance_knee: {phi_k_st: -3.0808872845316433, dphi_k_st: -2.1418328338318293, bias: 3.1038109245021577}
      swing_knee: {phi_b: -0.31528773236693125, phi_il: 0.19598670310006797, phi_k_st: 0.15134917463305636, phi_k_sw: -0.251463313199112, phi_a_st: -0.2777535403510388, dphi_t_st: -0.2650033053893989, dphi_il: -0.3207703045744619, dphi_k_sw: -0.523451527726495, bias: -0.10184691116487145}
      stance_ankle: {phi_il: 0.39459251459363276, phi_k_st: 0.4158844447244025, phi_k_sw: -1.035315156056975, phi_a_st: -2.711601559602648, phi_a_sw: 0.5710451688270469, dphi_t_st: 0.6320647275181078, dphi_a_st: -0.7159897881306043, dphi_a_sw: 1.5909487188277718, DS: -0.5235331668300675, bias: 0.23481079385677642}
      swing_ankle: {phi_k_sw: -0.24249348254706402, phi_a_st: -0.2250714109518201, phi_a_sw: -0.34641478901678746, dphi_t_st: 0.2652067347162888, dphi_k_sw: 0.2940951925824369, dphi_a_st: -0.21906345936699217, dphi_a_sw: -0.3801202069792995, DS: -0.3609730289322873, bias: 0.182349428876175}
    init:
      upper_body: {phi_b: -0.35514699696118374, phi_t_st: 0.21620784434450666, phi_il: -0.18886955602536729, phi_k_st: 0.13438457417539626, phi_k_sw: -0.027864617897159532, phi_a_st: -0.059687944541239414, phi_a_sw: -0.2554313758899229, dphi_b: -0.9257132775548543, bias: 0.27372902738183214}
      inter_leg: {phi_t_st: 0.16765005065587574, phi_il: 0.4278800409416387, phi_k_st: 0.054754656732657475, phi_a_st: -0.08242465339239555, phi_a_sw: 0.29809355577613506, dphi_b: 0.06720631131453611, dphi_il: -0.019567051575965572, bias: -0.14899837124582607}
      stance_knee: {phi_k_st: 0.39059624976499174, dphi_k_st: 0.45164485988818087, bias: -0.021053257718843456}
      swing_knee: {phi_b: 0.2277315837970135, phi_il: 0.04265019047627001, phi_k_st: -0.13399718431552465, phi_k_sw: 0.257594121610378, phi_a_st: 0.1530783533635378, dphi_t_st: 0.05537757068547661, dphi_il: 0.06045938521286474, dphi_k_sw: -0.14914952955450467, bias: 0.23575888900517264}
      stance_ankle: {phi_il: 0.15716900650099128, phi_k_st: 0.037135981571878696, phi_k_sw: -0.021757202410831337, phi_a_st: -0.4920556923552003, phi_a_sw: 0.3856185919135554, dphi_t_st: -0.04204769880003818, dphi_a_st: -0.5973712513859013, dphi_a_sw: -0.31593387396539213, DS: -0.04823783162896683, bias: 0.7160737133338625}
      swing_ankle: {phi_k_sw: 0.12722487293104062, phi_a_st: -0.3725521969995511, phi_a_sw: -0.42893987786022875, dphi_t_st: -0.1779038018838374, dphi_k_sw: 0.22055637432882222, dphi_a_st: 0.3377536261694646, dphi_a_sw: -0.30088754510138865, DS: 0.3334767069948572, bias: 0.5924322370806353}

- generation: 4343
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1457936302273558
    learning_rates: {upper_body: 0.9031864431745008, inter_leg: 0.6416957564257325, stance_knee: 1.1400572338094535, swing_knee: 0.5331978217598166, stance_ankle: 1.0083511917462127, swing_ankle: 1.375602822523892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.387200253771474, phi_t_st: 0.4936718030893743, phi_il: -0.39292836308417606, phi_k_st: -0.2838728261122631, phi_k_sw: -0.33408997309400545, phi_a_st: 0.22580247278403276, phi_a_sw: 0.6172548750330589, dphi_b: 2.2672484816744225, bias: 0.3657324985852514}
      inter_leg: {phi_t_st: -0.716764927394558, phi_il: -1.7149247241392762, phi_k_st: -0.34892052358926895, phi_a_st: 0.5482835641988457, phi_a_sw: 0.19516695843768872, dphi_b: 0.5294743139966801, dphi_il: -1.060030929305259, bias: 0.9673447815961886}
      stance_knee: {phi_k_st: -3.117181980490434, dphi_k_st: -2.170254241394999, bias: 3.10659743243255}
      swing_knee: {phi_b: -0.3227593988919802, phi_il: 0.19345839611515653, phi_k_st: 0.15341216769831956, phi_k_sw: -0.24931407190890748, phi_a_st: -0.26181313817948765, dphi_t_st: -0.2777828290447611, dphi_il: -0.33150800335498853, dphi_k_sw: -0.5148876790451552, bias: -0.10196087478225233}
      stance_ankle: {phi_il: 0.36384327057486754, phi_k_st: 0.4066791443062419, phi_k_sw: -0.9363220356847691, phi_a_st: -2.7040487649189457, phi_a_sw: 0.5793216754550673, dphi_t_st: 0.6161481812942837, dphi_a_st: -0.7092214137992588, dphi_a_sw: 1.5964453873561817, DS: -0.6039996136578906, bias: 0.1857738271193033}
      swing_ankle: {phi_k_sw: -0.3023754082563611, phi_a_st: -0.21253461456317904, phi_a_sw: -0.3548388555761319, dphi_t_st: 0.2676381339862728, dphi_k_sw: 0.3110002581727612, dphi_a_st: -0.2065482607536401, dphi_a_sw: -0.33592462159090947, DS: -0.38171237374227585, bias: 0.17586690324517767}
    init:
      upper_body: {phi_b: -0.3452786993645342, phi_t_st: 0.21232510436793997, phi_il: -0.269735597601619, phi_k_st: 0.1629288780059087, phi_k_sw: -0.03008243611283109, phi_a_st: -0.059968729351046836, phi_a_sw: -0.28769244393478133, dphi_b: -0.9235559664575587, bias: 0.27408567618200796}
      inter_leg: {phi_t_st: 0.17067295350675465, phi_il: 0.4272565935378435, phi_k_st: 0.0566704191136924, phi_a_st: -0.08596341012852181, phi_a_sw: 0.28083899559583114, dphi_b: 0.07286631705467422, dphi_il: -0.035863264823613676, bias: -0.15358794901218742}
      stance_knee: {phi_k_st: 0.3420053802402545, dphi_k_st: 0.44650156171260635, bias: -0.026069607480340637}
      swing_knee: {phi_b: 0.22824928612330628, phi_il: 0.04794690334829743, phi_k_st: -0.1418757734310541, phi_k_sw: 0.2592449259486202, phi_a_st: 0.1476112166406349, dphi_t_st: 0.04957113966193131, dphi_il: 0.038610167749071264, dphi_k_sw: -0.14710484549077354, bias: 0.23844489219120307}
      stance_ankle: {phi_il: 0.14879296760599492, phi_k_st: 0.04096183356497189, phi_k_sw: -0.044374082137821104, phi_a_st: -0.49160254310252594, phi_a_sw: 0.37293121784585415, dphi_t_st: -0.0785552492306267, dphi_a_st: -0.5929899157648925, dphi_a_sw: -0.32766490846867025, DS: -0.047094662938994655, bias: 0.7563077842726319}
      swing_ankle: {phi_k_sw: 0.1115557092531941, phi_a_st: -0.3838700206778413, phi_a_sw: -0.44281092789470067, dphi_t_st: -0.1791439479079288, dphi_k_sw: 0.23660053523146335, dphi_a_st: 0.3452425272042754, dphi_a_sw: -0.27868364818851543, DS: 0.35827137631934297, bias: 0.6959207981063796}

- generation: 4344
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09479043558781247
    learning_rates: {upper_body: 0.9004997094897498, inter_leg: 0.6400623160342482, stance_knee: 1.13976412917298, swing_knee: 0.5542461291123215, stance_ankle: 1.0167169243113756, swing_ankle: 1.3680096136733768}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3880527351204197, phi_t_st: 0.4807978235845827, phi_il: -0.39812675488204485, phi_k_st: -0.29412686185756054, phi_k_sw: -0.3247319134266331, phi_a_st: 0.2347158960983991, phi_a_sw: 0.6423908420006427, dphi_b: 2.258016565543088, bias: 0.34539025167239085}
      inter_leg: {phi_t_st: -0.7323715716632406, phi_il: -1.7090155173140213, phi_k_st: -0.3603759064462214, phi_a_st: 0.5448228144920225, phi_a_sw: 0.210280670066212, dphi_b: 0.5535374616013865, dphi_il: -1.0663188595858664, bias: 0.9731155693127245}
      stance_knee: {phi_k_st: -3.098051179295977, dphi_k_st: -2.139687041162773, bias: 3.107341727831649}
      swing_knee: {phi_b: -0.31454785471039415, phi_il: 0.2131968822233662, phi_k_st: 0.15820304537623012, phi_k_sw: -0.25514241610359345, phi_a_st: -0.28024278192746904, dphi_t_st: -0.26224893256352705, dphi_il: -0.3209084363488933, dphi_k_sw: -0.546461166452387, bias: -0.10449155675459981}
      stance_ankle: {phi_il: 0.3982296905047924, phi_k_st: 0.41766813469163916, phi_k_sw: -1.0401182044326622, phi_a_st: -2.712777831899237, phi_a_sw: 0.5651529728833279, dphi_t_st: 0.6354607216684153, dphi_a_st: -0.7034905590977641, dphi_a_sw: 1.5961903909500483, DS: -0.5958623485365586, bias: 0.2133873713696119}
      swing_ankle: {phi_k_sw: -0.2729206168050549, phi_a_st: -0.18173388065249618, phi_a_sw: -0.34224745011929586, dphi_t_st: 0.22758198636613788, dphi_k_sw: 0.2940742837945114, dphi_a_st: -0.23247727280055233, dphi_a_sw: -0.37040752691138346, DS: -0.3667189787180428, bias: 0.16421538785606962}
    init:
      upper_body: {phi_b: -0.3524404571403504, phi_t_st: 0.22074326354018323, phi_il: -0.2642857402114766, phi_k_st: 0.14686713780645272, phi_k_sw: -0.03379826627597752, phi_a_st: -0.058815558434822064, phi_a_sw: -0.2976398342368217, dphi_b: -0.9220712683564524, bias: 0.2799240854453868}
      inter_leg: {phi_t_st: 0.16611822390703526, phi_il: 0.4240791199745961, phi_k_st: 0.05938739414615739, phi_a_st: -0.08415954451835153, phi_a_sw: 0.289800428548424, dphi_b: 0.060490713610169715, dphi_il: -0.01962006379306088, bias: -0.1402539118274076}
      stance_knee: {phi_k_st: 0.4215506822601252, dphi_k_st: 0.45232396478819104, bias: -0.015537437338130958}
      swing_knee: {phi_b: 0.22314527929354364, phi_il: 0.08065961171626407, phi_k_st: -0.14183805799088497, phi_k_sw: 0.255622612715372, phi_a_st: 0.1549693705289008, dphi_t_st: 0.040853843609487565, dphi_il: 0.06062113254621156, dphi_k_sw: -0.1604627574971487, bias: 0.23670079113854497}
      stance_ankle: {phi_il: 0.17030110028689133, phi_k_st: 0.030945321466124016, phi_k_sw: -0.022083292041123238, phi_a_st: -0.4958312239835297, phi_a_sw: 0.38195213881158063, dphi_t_st: -0.045671717622323846, dphi_a_st: -0.6028567379677843, dphi_a_sw: -0.31422756978934746, DS: -0.046933962489847374, bias: 0.735936518592867}
      swing_ankle: {phi_k_sw: 0.09239831831483479, phi_a_st: -0.3036160806721866, phi_a_sw: -0.43027011668434334, dphi_t_st: -0.2151461912990991, dphi_k_sw: 0.22835867306647012, dphi_a_st: 0.37071409042052333, dphi_a_sw: -0.2963687179147072, DS: 0.3366852089881133, bias: 0.6945669417069537}

- generation: 4345
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09479043558781247
    learning_rates: {upper_body: 0.9004997094897498, inter_leg: 0.6315338833776873, stance_knee: 1.13976412917298, swing_knee: 0.5542461291123215, stance_ankle: 1.0167169243113756, swing_ankle: 1.3680096136733768}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3880527351204197, phi_t_st: 0.4913345727415896, phi_il: -0.39812675488204485, phi_k_st: -0.29412686185756054, phi_k_sw: -0.3247319134266331, phi_a_st: 0.2347158960983991, phi_a_sw: 0.6244879105193001, dphi_b: 2.2611327135656243, bias: 0.34539025167239085}
      inter_leg: {phi_t_st: -0.7417725165234107, phi_il: -1.7090155173140213, phi_k_st: -0.3603759064462214, phi_a_st: 0.5448228144920225, phi_a_sw: 0.210280670066212, dphi_b: 0.5426806652237504, dphi_il: -1.0663188595858664, bias: 0.9731155693127245}
      stance_knee: {phi_k_st: -3.0882911831586304, dphi_k_st: -2.139687041162773, bias: 3.107341727831649}
      swing_knee: {phi_b: -0.3037875267626752, phi_il: 0.2131968822233662, phi_k_st: 0.15820304537623012, phi_k_sw: -0.25514241610359345, phi_a_st: -0.28024278192746904, dphi_t_st: -0.26224893256352705, dphi_il: -0.3209084363488933, dphi_k_sw: -0.546461166452387, bias: -0.09901167622105748}
      stance_ankle: {phi_il: 0.4121314164552573, phi_k_st: 0.41766813469163916, phi_k_sw: -1.0401182044326622, phi_a_st: -2.712777831899237, phi_a_sw: 0.5651529728833279, dphi_t_st: 0.6354607216684153, dphi_a_st: -0.7034905590977641, dphi_a_sw: 1.5961903909500483, DS: -0.5958623485365586, bias: 0.2133873713696119}
      swing_ankle: {phi_k_sw: -0.2729206168050549, phi_a_st: -0.18173388065249618, phi_a_sw: -0.34224745011929586, dphi_t_st: 0.22758198636613788, dphi_k_sw: 0.2940742837945114, dphi_a_st: -0.23247727280055233, dphi_a_sw: -0.37040752691138346, DS: -0.3667189787180428, bias: 0.16421538785606962}
    init:
      upper_body: {phi_b: -0.3524404571403504, phi_t_st: 0.20397040718472845, phi_il: -0.2642857402114766, phi_k_st: 0.14686713780645272, phi_k_sw: -0.03379826627597752, phi_a_st: -0.058815558434822064, phi_a_sw: -0.24958767203370394, dphi_b: -0.921991326698392, bias: 0.2799240854453868}
      inter_leg: {phi_t_st: 0.1643012803667185, phi_il: 0.4240791199745961, phi_k_st: 0.05938739414615739, phi_a_st: -0.08415954451835153, phi_a_sw: 0.289800428548424, dphi_b: 0.06373396662126796, dphi_il: -0.01962006379306088, bias: -0.1402539118274076}
      stance_knee: {phi_k_st: 0.38626410935797084, dphi_k_st: 0.45232396478819104, bias: -0.015537437338130958}
      swing_knee: {phi_b: 0.2367270437805177, phi_il: 0.08065961171626407, phi_k_st: -0.14183805799088497, phi_k_sw: 0.255622612715372, phi_a_st: 0.1549693705289008, dphi_t_st: 0.040853843609487565, dphi_il: 0.06062113254621156, dphi_k_sw: -0.1604627574971487, bias: 0.23569189565918444}
      stance_ankle: {phi_il: 0.13519067509398675, phi_k_st: 0.030945321466124016, phi_k_sw: -0.022083292041123238, phi_a_st: -0.4958312239835297, phi_a_sw: 0.38195213881158063, dphi_t_st: -0.045671717622323846, dphi_a_st: -0.6028567379677843, dphi_a_sw: -0.31422756978934746, DS: -0.046933962489847374, bias: 0.735936518592867}
      swing_ankle: {phi_k_sw: 0.09239831831483479, phi_a_st: -0.3036160806721866, phi_a_sw: -0.43027011668434334, dphi_t_st: -0.2151461912990991, dphi_k_sw: 0.22835867306647012, dphi_a_st: 0.37071409042052333, dphi_a_sw: -0.2963687179147072, DS: 0.3366852089881133, bias: 0.6945669417069537}

- generation: 4346
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1294401222507007
    learning_rates: {upper_body: 0.9074589796010429, inter_leg: 0.6167913792611658, stance_knee: 1.1577187313790709, swing_knee: 0.5410046334418986, stance_ankle: 1.0062835921978566, swing_ankle: 1.3743631627961386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4046125311262163, phi_t_st: 0.47990997409908853, phi_il: -0.4635239731799959, phi_k_st: -0.29647210673832936, phi_k_sw: -0.3466576230147993, phi_a_st: 0.22578511181833202, phi_a_sw: 0.6329152006294444, dphi_b: 2.260637336799014, bias: 0.35352701731214825}
      inter_leg: {phi_t_st: -0.7290802986572263, phi_il: -1.7160984932490233, phi_k_st: -0.347076141189047, phi_a_st: 0.5505860845374927, phi_a_sw: 0.20916829982075716, dphi_b: 0.5405805481746525, dphi_il: -1.0544642588693167, bias: 0.9629817803528411}
      stance_knee: {phi_k_st: -3.082095550017514, dphi_k_st: -2.1470705638991463, bias: 3.102723995240171}
      swing_knee: {phi_b: -0.3051396779876633, phi_il: 0.190513949303617, phi_k_st: 0.14858668409273523, phi_k_sw: -0.2379346336083751, phi_a_st: -0.27780782812315574, dphi_t_st: -0.2516851072340851, dphi_il: -0.3179136853088395, dphi_k_sw: -0.5207251648287528, bias: -0.09195098338030458}
      stance_ankle: {phi_il: 0.3825003848990947, phi_k_st: 0.4147197887865226, phi_k_sw: -1.0306285811180074, phi_a_st: -2.674772153556719, phi_a_sw: 0.6318016499939034, dphi_t_st: 0.5991952556342044, dphi_a_st: -0.7056398024656941, dphi_a_sw: 1.5978611956741402, DS: -0.5349371511847403, bias: 0.2234844577447533}
      swing_ankle: {phi_k_sw: -0.19852056206356883, phi_a_st: -0.1559171088929196, phi_a_sw: -0.3904928485170518, dphi_t_st: 0.28118582208597925, dphi_k_sw: 0.30479524865903607, dphi_a_st: -0.21754424674871858, dphi_a_sw: -0.32128658724742903, DS: -0.4044718763242269, bias: 0.17354216915084747}
    init:
      upper_body: {phi_b: -0.3805181037552317, phi_t_st: 0.22364824517597565, phi_il: -0.18194641099299233, phi_k_st: 0.1571041745743877, phi_k_sw: -0.03369919942320722, phi_a_st: -0.08582723200540499, phi_a_sw: -0.269514146209937, dphi_b: -0.9299567776136648, bias: 0.2789656120134388}
      inter_leg: {phi_t_st: 0.16804743033132233, phi_il: 0.4325510434057232, phi_k_st: 0.04487189483676831, phi_a_st: -0.08936521914538746, phi_a_sw: 0.27537413294702073, dphi_b: 0.06795007201631534, dphi_il: -0.018191659975262845, bias: -0.14349500936697587}
      stance_knee: {phi_k_st: 0.36599368850392056, dphi_k_st: 0.4445656296875285, bias: -0.00020907346661428426}
      swing_knee: {phi_b: 0.23598499087888253, phi_il: 0.06220542148789164, phi_k_st: -0.13509300356298104, phi_k_sw: 0.24807135710009484, phi_a_st: 0.15622399674047338, dphi_t_st: 0.05599795155622176, dphi_il: 0.03920188071582317, dphi_k_sw: -0.14686041127865826, bias: 0.25367232036974147}
      stance_ankle: {phi_il: 0.153845708437721, phi_k_st: 0.013548886433570877, phi_k_sw: -0.02248351652812366, phi_a_st: -0.43410594040537653, phi_a_sw: 0.38825983836784866, dphi_t_st: -0.07414694863312779, dphi_a_st: -0.6068856516897825, dphi_a_sw: -0.31039889789208147, DS: -0.046799293307822926, bias: 0.7195946374168602}
      swing_ankle: {phi_k_sw: 0.11319797549829455, phi_a_st: -0.2764205328472428, phi_a_sw: -0.3863439898226931, dphi_t_st: -0.19400865137527346, dphi_k_sw: 0.233506287245195, dphi_a_st: 0.3624931109742709, dphi_a_sw: -0.3106502718518454, DS: 0.3918219410478167, bias: 0.6085328435161869}

- generation: 4347
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.11159288290802126
    learning_rates: {upper_body: 0.9089678191858364, inter_leg: 0.6292596870715459, stance_knee: 1.1573228673463858, swing_knee: 0.5542871476122667, stance_ankle: 1.0148277208964216, swing_ankle: 1.3885722680996329}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.389047183407081, phi_t_st: 0.5013266509459868, phi_il: -0.4275151513943284, phi_k_st: -0.28669320414841415, phi_k_sw: -0.36468888192341054, phi_a_st: 0.24963747769864042, phi_a_sw: 0.604500345265228, dphi_b: 2.2686602353160907, bias: 0.3380410719061837}
      inter_leg: {phi_t_st: -0.7378444801773036, phi_il: -1.7032903068193725, phi_k_st: -0.35761830381284787, phi_a_st: 0.5399270264338393, phi_a_sw: 0.1900435170835165, dphi_b: 0.5371253724964672, dphi_il: -1.0649749584828394, bias: 0.9682881864687214}
      stance_knee: {phi_k_st: -3.087228612108058, dphi_k_st: -2.121893427679934, bias: 3.107131652811849}
      swing_knee: {phi_b: -0.31896505271697917, phi_il: 0.21025108639607323, phi_k_st: 0.15299840011323732, phi_k_sw: -0.25506217949220694, phi_a_st: -0.2717473386401713, dphi_t_st: -0.2615367401220606, dphi_il: -0.3241292801761892, dphi_k_sw: -0.5426687941084655, bias: -0.11143404108396054}
      stance_ankle: {phi_il: 0.3769129926330867, phi_k_st: 0.42419542082577016, phi_k_sw: -1.0360304484573184, phi_a_st: -2.7102631613170036, phi_a_sw: 0.5631198185860811, dphi_t_st: 0.6372700552917252, dphi_a_st: -0.6862753657176413, dphi_a_sw: 1.584374165857267, DS: -0.5191800538991738, bias: 0.2269350430868464}
      swing_ankle: {phi_k_sw: -0.25817090426572603, phi_a_st: -0.1834882399832049, phi_a_sw: -0.35245866095258066, dphi_t_st: 0.2253454865283113, dphi_k_sw: 0.3127520597768456, dphi_a_st: -0.2341677737382973, dphi_a_sw: -0.37742053128865904, DS: -0.3701300649463286, bias: 0.17271265983571482}
    init:
      upper_body: {phi_b: -0.35627240307393687, phi_t_st: 0.1982672485534789, phi_il: -0.2812472045985412, phi_k_st: 0.14417393316355856, phi_k_sw: -0.021615514846784135, phi_a_st: -0.11557470501738279, phi_a_sw: -0.2600511014215828, dphi_b: -0.919181537797839, bias: 0.2884922742056004}
      inter_leg: {phi_t_st: 0.16655712558260194, phi_il: 0.4306814582947577, phi_k_st: 0.05673216088264427, phi_a_st: -0.08155188643505971, phi_a_sw: 0.2818253310875146, dphi_b: 0.06271870783668271, dphi_il: -0.01639958039305359, bias: -0.1400306457702146}
      stance_knee: {phi_k_st: 0.4188105211760777, dphi_k_st: 0.4528383959942817, bias: -0.039808204979854794}
      swing_knee: {phi_b: 0.22028056620551495, phi_il: 0.08489214351743261, phi_k_st: -0.13381394874046584, phi_k_sw: 0.2621065740492033, phi_a_st: 0.15288675270827615, dphi_t_st: 0.038235685198275866, dphi_il: 0.040088418181260875, dphi_k_sw: -0.16686884300859772, bias: 0.2468267323040275}
      stance_ankle: {phi_il: 0.1579057279236151, phi_k_st: 0.0614703194464539, phi_k_sw: -0.02795031733663241, phi_a_st: -0.4817407050303508, phi_a_sw: 0.3777438385425227, dphi_t_st: -0.04224997762195918, dphi_a_st: -0.6088656146630799, dphi_a_sw: -0.3202211592368798, DS: -0.05482484025417438, bias: 0.7278672745426389}
      swing_ankle: {phi_k_sw: 0.13956338460540588, phi_a_st: -0.37437463962983325, phi_a_sw: -0.4418037922775386, dphi_t_st: -0.20654943746628296, dphi_k_sw: 0.22599806945693085, dphi_a_st: 0.33805961567093884, dphi_a_sw: -0.3006576658013577, DS: 0.33753673418262287, bias: 0.6954908313101855}

- generation: 4348
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08822247974686881
    learning_rates: {upper_body: 0.8976342274042937, inter_leg: 0.6115017685673693, stance_knee: 1.18189929719679, swing_knee: 0.5469022842629608, stance_ankle: 1.0035266267645182, swing_ankle: 1.3706828823129162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4168889334433925, phi_t_st: 0.47766977725301185, phi_il: -0.41357993452953296, phi_k_st: -0.25869968422996126, phi_k_sw: -0.34305232556652354, phi_a_st: 0.23935477030872343, phi_a_sw: 0.6064491516348257, dphi_b: 2.263667329018125, bias: 0.34375493840371796}
      inter_leg: {phi_t_st: -0.7296127995133137, phi_il: -1.7065111810851132, phi_k_st: -0.34939524210535655, phi_a_st: 0.54185596068116, phi_a_sw: 0.2170897423979375, dphi_b: 0.5615481816389201, dphi_il: -1.0650312367173176, bias: 0.9705449496814629}
      stance_knee: {phi_k_st: -3.1072225785175194, dphi_k_st: -2.146101329149969, bias: 3.116123159769235}
      swing_knee: {phi_b: -0.30244548323460013, phi_il: 0.21582263531538592, phi_k_st: 0.1451920793611318, phi_k_sw: -0.24406524362805931, phi_a_st: -0.27404093070800145, dphi_t_st: -0.2719170053137777, dphi_il: -0.3322938618094253, dphi_k_sw: -0.5575849990354976, bias: -0.10564353538091936}
      stance_ankle: {phi_il: 0.3727363988944972, phi_k_st: 0.41368965377846445, phi_k_sw: -1.033909471267471, phi_a_st: -2.7062392782147, phi_a_sw: 0.5606120060469397, dphi_t_st: 0.6026756043561728, dphi_a_st: -0.7322211855247177, dphi_a_sw: 1.5802956812890836, DS: -0.5441591386624747, bias: 0.21763769227723426}
      swing_ankle: {phi_k_sw: -0.24569145439962298, phi_a_st: -0.20398983454553388, phi_a_sw: -0.3777389601977528, dphi_t_st: 0.28046457842616307, dphi_k_sw: 0.29904378064990034, dphi_a_st: -0.2522234577065653, dphi_a_sw: -0.3489496000347325, DS: -0.405054717323282, bias: 0.16340318086658862}
    init:
      upper_body: {phi_b: -0.34405302665408827, phi_t_st: 0.22428373301756555, phi_il: -0.257532598154252, phi_k_st: 0.13308115270937668, phi_k_sw: -0.026769524422282073, phi_a_st: -0.10501241494212125, phi_a_sw: -0.28273344515127097, dphi_b: -0.9367973847208503, bias: 0.27442926201101053}
      inter_leg: {phi_t_st: 0.16847495314716743, phi_il: 0.4264742239461142, phi_k_st: 0.062292943085871064, phi_a_st: -0.08885098664000499, phi_a_sw: 0.2858580399141547, dphi_b: 0.07647575099137602, dphi_il: -0.017225129594402526, bias: -0.1538393126477712}
      stance_knee: {phi_k_st: 0.41041385855525625, dphi_k_st: 0.4592311864566055, bias: 0.02113317905895998}
      swing_knee: {phi_b: 0.24098816776395912, phi_il: 0.06947390618032973, phi_k_st: -0.1386586105462755, phi_k_sw: 0.2555954613022333, phi_a_st: 0.15380464943106112, dphi_t_st: 0.047601451637904635, dphi_il: 0.05672889085119564, dphi_k_sw: -0.1312658968528834, bias: 0.2249881185976818}
      stance_ankle: {phi_il: 0.15529147381123784, phi_k_st: 0.08621038202744447, phi_k_sw: -0.028163914150742007, phi_a_st: -0.4717972515408078, phi_a_sw: 0.38223973553529117, dphi_t_st: -0.03417484783306183, dphi_a_st: -0.5917735218569626, dphi_a_sw: -0.3133397166892332, DS: -0.026494143472562685, bias: 0.6963107473762677}
      swing_ankle: {phi_k_sw: 0.11744462048167846, phi_a_st: -0.3985026009992521, phi_a_sw: -0.437909292954965, dphi_t_st: -0.17848048817981133, dphi_k_sw: 0.19980026912959847, dphi_a_st: 0.3318222321600347, dphi_a_sw: -0.2900835146497375, DS: 0.3305106518134987, bias: 0.582340032764192}

- generation: 4349
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1331363229300147
    learning_rates: {upper_body: 0.8992018838624546, inter_leg: 0.6333291897855619, stance_knee: 1.164313754311305, swing_knee: 0.5711383954715104, stance_ankle: 1.010509813002626, swing_ankle: 1.3749517258611947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4048162969495785, phi_t_st: 0.49288867420340055, phi_il: -0.45746408276759143, phi_k_st: -0.28036453785160553, phi_k_sw: -0.33713564422900183, phi_a_st: 0.2301956246386758, phi_a_sw: 0.6349866671942994, dphi_b: 2.273478853011735, bias: 0.3461691806331671}
      inter_leg: {phi_t_st: -0.7315275463014401, phi_il: -1.7103431812193846, phi_k_st: -0.35795579046531295, phi_a_st: 0.5497366231200069, phi_a_sw: 0.21159440323815262, dphi_b: 0.5373583471591649, dphi_il: -1.0669537315402273, bias: 0.9595270814581146}
      stance_knee: {phi_k_st: -3.0870676724857917, dphi_k_st: -2.150038423854662, bias: 3.105433393470368}
      swing_knee: {phi_b: -0.30639921653602187, phi_il: 0.2102973079661153, phi_k_st: 0.15296596148095795, phi_k_sw: -0.2466176432042177, phi_a_st: -0.28239419114620185, dphi_t_st: -0.2597847517281933, dphi_il: -0.32863335349932055, dphi_k_sw: -0.511235765052593, bias: -0.08961199820436769}
      stance_ankle: {phi_il: 0.37330945723908765, phi_k_st: 0.4096925557783402, phi_k_sw: -0.9491555958811408, phi_a_st: -2.714805711013131, phi_a_sw: 0.5768558292658488, dphi_t_st: 0.6403364857679849, dphi_a_st: -0.7297933564951399, dphi_a_sw: 1.5890352198862938, DS: -0.5434052551721685, bias: 0.1916056782110158}
      swing_ankle: {phi_k_sw: -0.2493942676542172, phi_a_st: -0.17700034537951778, phi_a_sw: -0.34771203474624207, dphi_t_st: 0.27986471757965853, dphi_k_sw: 0.2869801646498313, dphi_a_st: -0.20239271404799858, dphi_a_sw: -0.34324653905946445, DS: -0.35676369576585565, bias: 0.16869035217600536}
    init:
      upper_body: {phi_b: -0.3501400900246552, phi_t_st: 0.11128512418122945, phi_il: -0.18426075407842096, phi_k_st: 0.15272186634829749, phi_k_sw: -0.018883719727502284, phi_a_st: -0.057140106140842875, phi_a_sw: -0.2616596174318404, dphi_b: -0.928486133588127, bias: 0.28371358477842273}
      inter_leg: {phi_t_st: 0.16911665945495136, phi_il: 0.4255645331436873, phi_k_st: 0.05649086495945149, phi_a_st: -0.08065402856287601, phi_a_sw: 0.308358972604639, dphi_b: 0.06573545070333377, dphi_il: -0.0423698542107701, bias: -0.13859458927570417}
      stance_knee: {phi_k_st: 0.41699012840499383, dphi_k_st: 0.4534846489071928, bias: -0.007196206345099009}
      swing_knee: {phi_b: 0.24230062360100085, phi_il: 0.0786910588541918, phi_k_st: -0.138528136058785, phi_k_sw: 0.24941551659557598, phi_a_st: 0.1651179555324584, dphi_t_st: 0.021272169410259934, dphi_il: 0.052465979028126455, dphi_k_sw: -0.14805550818939414, bias: 0.25026468516948186}
      stance_ankle: {phi_il: 0.14844312225383544, phi_k_st: 0.019040887223048576, phi_k_sw: -0.041730242413201946, phi_a_st: -0.4965756865472228, phi_a_sw: 0.391752482027021, dphi_t_st: -0.04515735195631862, dphi_a_st: -0.597978649330886, dphi_a_sw: -0.3208864693150657, DS: -0.02758989209434122, bias: 0.7355615927492695}
      swing_ankle: {phi_k_sw: 0.1335215012956825, phi_a_st: -0.2608583786219577, phi_a_sw: -0.40757592871366016, dphi_t_st: -0.20331487928702754, dphi_k_sw: 0.1995298345816447, dphi_a_st: 0.33063841549550776, dphi_a_sw: -0.284944304089528, DS: 0.36233960508199586, bias: 0.7007041405693418}

- generation: 4350
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13436823006693707
    learning_rates: {upper_body: 0.9056613181485068, inter_leg: 0.6309046556806218, stance_knee: 1.157052911253609, swing_knee: 0.5313147968294654, stance_ankle: 1.0137030179447017, swing_ankle: 1.3770872355181105}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3992800887500951, phi_t_st: 0.49413921500528735, phi_il: -0.4062324789689962, phi_k_st: -0.2875758932196554, phi_k_sw: -0.33996599939519373, phi_a_st: 0.21987619557291777, phi_a_sw: 0.6051689025176571, dphi_b: 2.2633118944458763, bias: 0.3682263258367679}
      inter_leg: {phi_t_st: -0.7215868976506596, phi_il: -1.7143118595178233, phi_k_st: -0.3462956300348219, phi_a_st: 0.5522596459120416, phi_a_sw: 0.208922730384364, dphi_b: 0.5424032775123918, dphi_il: -1.0437885031175897, bias: 0.9729790626806168}
      stance_knee: {phi_k_st: -3.073922726800007, dphi_k_st: -2.127485698812602, bias: 3.113767231040601}
      swing_knee: {phi_b: -0.2989076251230058, phi_il: 0.20131771557475012, phi_k_st: 0.15874694940437317, phi_k_sw: -0.2642014291144539, phi_a_st: -0.27640925542488143, dphi_t_st: -0.26496456742109564, dphi_il: -0.3382021062397671, dphi_k_sw: -0.5118966167160605, bias: -0.10973767247323203}
      stance_ankle: {phi_il: 0.350384587364939, phi_k_st: 0.4174682045266075, phi_k_sw: -1.0459978853560779, phi_a_st: -2.6970036519925813, phi_a_sw: 0.5600210410763163, dphi_a_st: -0.7196025834416462, dphi_a_sw: 1.5896928220876185, DS: -0.6072862060469381, bias: 0.20642500266438663}
      swing_ankle: {phi_k_sw: -0.29229765240505146, phi_a_st: -0.1911633356019928, phi_a_sw: -0.3664108880560932, dphi_t_st: 0.22798834783804225, dphi_k_sw: 0.29920353689304846, dphi_a_st: -0.1918832089591769, dphi_a_sw: -0.38259358657637427, DS: -0.3981609878080827, bias: 0.1576161878783223}
    init:
      upper_body: {phi_b: -0.35346434033184193, phi_t_st: 0.22640658570141875, phi_il: -0.2771084095490151, phi_k_st: 0.1384053402332065, phi_k_sw: -0.04228723983484367, phi_a_st: -0.06710390552756883, phi_a_sw: -0.27927646517680477, dphi_b: -0.925471576333908, bias: 0.2603021685400923}
      inter_leg: {phi_t_st: 0.1612611175092697, phi_il: 0.44185048554030176, phi_k_st: 0.05010486978987535, phi_a_st: -0.09298471738814226, phi_a_sw: 0.2861081891391284, dphi_b: 0.06750905291955009, dphi_il: 6.193368413266072e-05, bias: -0.15554330679964912}
      stance_knee: {phi_k_st: 0.3787821202750598, dphi_k_st: 0.4341254577283438, bias: 0.0213188545009682}
      swing_knee: {phi_b: 0.2265346704086771, phi_il: 0.04942881266515529, phi_k_st: -0.12988468887610605, phi_k_sw: 0.276536661216278, phi_a_st: 0.13673126383519352, dphi_t_st: 0.04438526421027837, dphi_il: 0.03553759340262059, dphi_k_sw: -0.15874861732559767, bias: 0.22786483728233156}
      stance_ankle: {phi_il: 0.16794232730638603, phi_k_st: 0.0572294830607188, phi_k_sw: -0.008724062456348151, phi_a_st: -0.49741509008126, phi_a_sw: 0.39367233367976573, dphi_a_st: -0.6026459168457469, dphi_a_sw: -0.358095418556345, DS: -0.029253984750940015, bias: 0.6962598098418558}
      swing_ankle: {phi_k_sw: 0.10524994715850468, phi_a_st: -0.25414146460010045, phi_a_sw: -0.41139200618044003, dphi_t_st: -0.20427780362757855, dphi_k_sw: 0.18851309620733991, dphi_a_st: 0.3992828468484597, dphi_a_sw: -0.3042320450467206, DS: 0.35023115929115495, bias: 0.715970165772891}

- generation: 4351
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12572416735748076
    learning_rates: {upper_body: 0.9174760421442355, inter_leg: 0.6235862010310198, stance_knee: 1.168414915512489, swing_knee: 0.5610652753163655, stance_ankle: 1.0152590491488573, swing_ankle: 1.3711283136086017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.397648674682544, phi_t_st: 0.5123060397715581, phi_il: -0.4146457025260845, phi_k_st: -0.29896976448795093, phi_k_sw: -0.3281555457460115, phi_a_st: 0.25329051157474664, phi_a_sw: 0.6468925961495425, dphi_b: 2.249134432635395, bias: 0.3402180829138388}
      inter_leg: {phi_t_st: -0.737065449530715, phi_il: -1.6921628369902793, phi_k_st: -0.35651435865795283, phi_a_st: 0.5474953914883346, phi_a_sw: 0.2082457904248412, dphi_b: 0.5410481855208311, dphi_il: -1.044636497476321, bias: 0.9627429192808569}
      stance_knee: {phi_k_st: -3.078503060373302, dphi_k_st: -2.181530645848956, bias: 3.1013313598710543}
      swing_knee: {phi_b: -0.31072852573528076, phi_il: 0.19687296871296098, phi_k_st: 0.15336933216434886, phi_k_sw: -0.2456423857462698, phi_a_st: -0.27915692097090505, dphi_t_st: -0.27123992035094724, dphi_il: -0.3205342543629644, dphi_k_sw: -0.5158909002165806, bias: -0.10829190594592093}
      stance_ankle: {phi_il: 0.39310452709183086, phi_k_st: 0.4181242749204159, phi_k_sw: -1.0440135033294486, phi_a_st: -2.6898273202745266, phi_a_sw: 0.5554951001424815, dphi_t_st: 0.638440808731676, dphi_a_st: -0.7256470343903765, dphi_a_sw: 1.5690366073996824, DS: -0.5990804436364053, bias: 0.1933943646915599}
      swing_ankle: {phi_k_sw: -0.2961308718872352, phi_a_st: -0.19741871182685505, phi_a_sw: -0.3443458429942814, dphi_t_st: 0.24031660851957795, dphi_a_st: -0.23441135583558897, dphi_a_sw: -0.36644494356590057, DS: -0.4242067908426385, bias: 0.1518942628380005}
    init:
      upper_body: {phi_b: -0.37599980148539536, phi_t_st: 0.20692260447550193, phi_il: -0.2694788397964606, phi_k_st: 0.1314807902928345, phi_k_sw: -0.04706354514778809, phi_a_st: -0.05563885803605955, phi_a_sw: -0.24554875579752702, dphi_b: -0.9190051584957891, bias: 0.2783794138055938}
      inter_leg: {phi_t_st: 0.17573945169655936, phi_il: 0.44310423081312855, phi_k_st: 0.06135178636783581, phi_a_st: -0.07520641150452106, phi_a_sw: 0.28810179686406745, dphi_b: 0.059709979052161036, dphi_il: -0.03538913503369128, bias: -0.1677408525406008}
      stance_knee: {phi_k_st: 0.38418724009908434, dphi_k_st: 0.44261502277422604, bias: -0.02730951129070838}
      swing_knee: {phi_b: 0.23726405296940078, phi_il: 0.04915149347475806, phi_k_st: -0.1410455946420598, phi_k_sw: 0.2669418975539167, phi_a_st: 0.15192999929178372, dphi_t_st: 0.013145281364043805, dphi_il: 0.06793317143990668, dphi_k_sw: -0.15635315002144642, bias: 0.23491519549515646}
      stance_ankle: {phi_il: 0.14638465694696598, phi_k_st: 0.04935976651514454, phi_k_sw: -0.03144931140975967, phi_a_st: -0.4960070583795523, phi_a_sw: 0.38155091049697737, dphi_t_st: -0.06845411552790219, dphi_a_st: -0.580599664214753, dphi_a_sw: -0.3295411912282354, DS: -0.039436061703508316, bias: 0.7466364881611673}
      swing_ankle: {phi_k_sw: 0.09997409269221805, phi_a_st: -0.3129169554202525, phi_a_sw: -0.3945631117288046, dphi_t_st: -0.23422390884317215, dphi_a_st: 0.3384266974816401, dphi_a_sw: -0.32069318787441187, DS: 0.3424757038302528, bias: 0.6810572860341754}

- generation: 4352
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.11715195898276369
    learning_rates: {upper_body: 0.9026108374310952, inter_leg: 0.6284255843920717, stance_knee: 1.147292452729548, swing_knee: 0.5298068339510776, stance_ankle: 1.0005330444038487, swing_ankle: 1.3589140063069691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4107139343843813, phi_t_st: 0.4895465205479204, phi_il: -0.39860332496058193, phi_k_st: -0.2882625849765944, phi_k_sw: -0.3219314151252909, phi_a_st: 0.24319355809974263, phi_a_sw: 0.6303701152696108, dphi_b: 2.2611686545877205, bias: 0.3576534481309474}
      inter_leg: {phi_t_st: -0.7148023923791232, phi_il: -1.7122675717830822, phi_k_st: -0.34918946479893126, phi_a_st: 0.542324324333945, phi_a_sw: 0.21575839218999351, dphi_b: 0.5372285192621886, dphi_il: -1.0376446842865181, bias: 0.9610087579402804}
      stance_knee: {phi_k_st: -3.108984522387301, dphi_k_st: -2.1221513434995245, bias: 3.1276021233759104}
      swing_knee: {phi_b: -0.30007025547721017, phi_il: 0.19079181813761034, phi_k_st: 0.15932522024579227, phi_k_sw: -0.23607610408178892, phi_a_st: -0.26857476437931077, dphi_t_st: -0.25592874134728183, dphi_il: -0.34154003375731024, dphi_k_sw: -0.5124609234792455, bias: -0.10129386627192931}
      stance_ankle: {phi_il: 0.4067689136916516, phi_k_st: 0.4106371032201082, phi_k_sw: -1.0519941765072418, phi_a_st: -2.664308954746403, phi_a_sw: 0.6015952614815456, dphi_t_st: 0.5999562996623904, dphi_a_st: -0.7303728094300208, dphi_a_sw: 1.5974591332333719, DS: -0.6187045451332635, bias: 0.1894348256569176}
      swing_ankle: {phi_k_sw: -0.28588850237352587, phi_a_st: -0.17406310817451554, phi_a_sw: -0.36977312386316336, dphi_t_st: 0.292253240302679, dphi_a_st: -0.21671170686841573, dphi_a_sw: -0.38089122580707296, DS: -0.38271936741441803, bias: 0.16770151792284058}
    init:
      upper_body: {phi_b: -0.3787976293368228, phi_t_st: 0.2250920627167788, phi_il: -0.2851834646718934, phi_k_st: 0.16778809410951448, phi_k_sw: -0.015697028061107246, phi_a_st: -0.07062825251875525, phi_a_sw: -0.26508413962620575, dphi_b: -0.9240349363872524, bias: 0.27248448461641556}
      inter_leg: {phi_t_st: 0.16693128929990225, phi_il: 0.45308352465873025, phi_k_st: 0.04550105824438629, phi_a_st: -0.09847432882275275, phi_a_sw: 0.30734389884381175, dphi_b: 0.05763009965478623, dphi_il: 0.003136370206812202, bias: -0.1387358043268442}
      stance_knee: {phi_k_st: 0.4108537122098206, dphi_k_st: 0.4256513431790079, bias: -0.014557355956363541}
      swing_knee: {phi_b: 0.23304471991331596, phi_il: 0.05933408985478267, phi_k_st: -0.13782683161580386, phi_k_sw: 0.24531559064075484, phi_a_st: 0.13392029865697325, dphi_t_st: 0.051341729495503266, dphi_il: 0.04544871695011776, dphi_k_sw: -0.14586147469039432, bias: 0.23024875756301139}
      stance_ankle: {phi_il: 0.18536280206111727, phi_k_st: 0.08294408555652176, phi_k_sw: -0.002010486640806892, phi_a_st: -0.4411563829779531, phi_a_sw: 0.39715156352165154, dphi_t_st: -0.09916661034517912, dphi_a_st: -0.5699402208237272, dphi_a_sw: -0.3567085850095569, DS: -0.038520325329798724, bias: 0.7432684230211741}
      swing_ankle: {phi_k_sw: 0.10967863471980847, phi_a_st: -0.2777468010916177, phi_a_sw: -0.4225902121650709, dphi_t_st: -0.1900048719975037, dphi_a_st: 0.33915538317875515, dphi_a_sw: -0.3215886431524844, DS: 0.31542883849712827, bias: 0.6857476429415549}

- generation: 4353
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0799015765643826
    learning_rates: {upper_body: 0.909994999745585, inter_leg: 0.6277536364365311, stance_knee: 1.1551351732127395, swing_knee: 0.544942931456868, stance_ankle: 0.9945307846846038, swing_ankle: 1.3851792574145372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4053238261092482, phi_t_st: 0.4794318730106837, phi_il: -0.4104506067546145, phi_k_st: -0.29084558949529643, phi_k_sw: -0.32293901715715884, phi_a_st: 0.24527762028064448, phi_a_sw: 0.6429162331454643, dphi_b: 2.2619587016820395, bias: 0.3713819846897234}
      inter_leg: {phi_t_st: -0.7170115966983941, phi_il: -1.7144640112739968, phi_k_st: -0.3465122152484226, phi_a_st: 0.5463073208491831, phi_a_sw: 0.21759121418353278, dphi_b: 0.5473197469872401, dphi_il: -1.0289913358423495, bias: 0.9649706296797365}
      stance_knee: {phi_k_st: -3.0632668554173725, dphi_k_st: -2.1305598011649547, bias: 3.1197419820462433}
      swing_knee: {phi_b: -0.31127669794582746, phi_il: 0.19579743141472278, phi_k_st: 0.15570404985976968, phi_k_sw: -0.2504552990977826, phi_a_st: -0.28936799034865296, dphi_t_st: -0.25285450463864867, dphi_il: -0.34631849705450296, dphi_k_sw: -0.5142167982085245, bias: -0.10404300150300683}
      stance_ankle: {phi_il: 0.3940665268888358, phi_k_st: 0.41339022971595696, phi_k_sw: -1.0257147985179096, phi_a_st: -2.6386248984716123, phi_a_sw: 0.5458410201778122, dphi_t_st: 0.61093203693851, dphi_a_st: -0.6884819848772886, dphi_a_sw: 1.5927205991106663, DS: -0.61178737486092, bias: 0.20910378334800744}
      swing_ankle: {phi_k_sw: -0.2735434653964187, phi_a_st: -0.19610467952998833, phi_a_sw: -0.3684066153189558, dphi_t_st: 0.28707297496164597, dphi_a_st: -0.24770427356032299, dphi_a_sw: -0.40178977195824894, DS: -0.3791457661280641, bias: 0.17292629898523343}
    init:
      upper_body: {phi_b: -0.394182387558447, phi_t_st: 0.22937694008219034, phi_il: -0.28706959922643355, phi_k_st: 0.17071124769775653, phi_k_sw: -0.02481384013680935, phi_a_st: -0.07032254435154625, phi_a_sw: -0.2748211884257699, dphi_b: -0.9155582421621062, bias: 0.27253818978902106}
      inter_leg: {phi_t_st: 0.16659012072766266, phi_il: 0.45447559884661715, phi_k_st: 0.04040215825141367, phi_a_st: -0.08417938695815891, phi_a_sw: 0.3021569055572278, dphi_b: 0.06422364615743112, dphi_il: 0.004516905549581874, bias: -0.16721406984687198}
      stance_knee: {phi_k_st: 0.36287046491127184, dphi_k_st: 0.4298176077014815, bias: 0.006604988010409917}
      swing_knee: {phi_b: 0.22612472595473557, phi_il: 0.05618528087636266, phi_k_st: -0.13565923339492483, phi_k_sw: 0.2710431662423575, phi_a_st: 0.14733366094554243, dphi_t_st: 0.05548561171805933, dphi_il: 0.04020463628794659, dphi_k_sw: -0.14302259873601209, bias: 0.2381525206684007}
      stance_ankle: {phi_il: 0.1471527865360768, phi_k_st: 0.07872917393913896, phi_k_sw: 0.0021958000928190245, phi_a_st: -0.4275068659502402, phi_a_sw: 0.38927532634259265, dphi_t_st: -0.09532755739466098, dphi_a_st: -0.6065995528464304, dphi_a_sw: -0.3803347454102205, DS: -0.03933623343480062, bias: 0.7418251066052348}
      swing_ankle: {phi_k_sw: 0.10728904874694004, phi_a_st: -0.29279039503965565, phi_a_sw: -0.4555053380711588, dphi_t_st: -0.21524279743330413, dphi_a_st: 0.3388963705833643, dphi_a_sw: -0.29889882554249175, DS: 0.36344187757202656, bias: 0.6307900909584484}

- generation: 4354
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08603405281925539
    learning_rates: {upper_body: 0.9149869593623835, inter_leg: 0.6185459901309585, stance_knee: 1.1563859574511313, swing_knee: 0.5555720147283228, stance_ankle: 1.0145375817353155, swing_ankle: 1.3704887414863383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3968594389080475, phi_t_st: 0.48730123947560267, phi_il: -0.4217145242873967, phi_k_st: -0.28827524467990095, phi_k_sw: -0.3273126316005025, phi_a_st: 0.24169593210591606, phi_a_sw: 0.5929286099929425, dphi_b: 2.259927857072207, bias: 0.37030593590904637}
      inter_leg: {phi_t_st: -0.7240320721959013, phi_il: -1.7139228294997726, phi_k_st: -0.34732402501632975, phi_a_st: 0.5470350708902568, phi_a_sw: 0.20602209540495056, dphi_b: 0.5495224418476492, dphi_il: -1.0323053039513352, bias: 0.9801919950472275}
      stance_knee: {phi_k_st: -3.0590451340716096, dphi_k_st: -2.20111350529759, bias: 3.0974502130628485}
      swing_knee: {phi_b: -0.3091042643554274, phi_il: 0.2054511864910167, phi_k_st: 0.15676921668387345, phi_k_sw: -0.24584547103537774, phi_a_st: -0.2958902238320335, dphi_t_st: -0.2536672209389964, dphi_il: -0.3313682410572889, dphi_k_sw: -0.5198455423035304, bias: -0.10656095183928248}
      stance_ankle: {phi_il: 0.3924032677167941, phi_k_st: 0.4318394638537332, phi_k_sw: -1.0230661409819324, phi_a_st: -2.6901124583510034, phi_a_sw: 0.624451967156635, dphi_t_st: 0.6293464071337843, dphi_a_st: -0.7200121680716687, dphi_a_sw: 1.5925652705714683, DS: -0.6106565652751722, bias: 0.19303370400455122}
      swing_ankle: {phi_k_sw: -0.2688277249325457, phi_a_st: -0.1744177608344921, phi_a_sw: -0.37086376620153066, dphi_t_st: 0.2939945945363124, dphi_a_st: -0.24207821480315675, dphi_a_sw: -0.39494794016867263, DS: -0.40907274826311624, bias: 0.13938839346391}
    init:
      upper_body: {phi_b: -0.3945050360246981, phi_t_st: 0.2257688312797027, phi_il: -0.2672103875848473, phi_k_st: 0.16009301633985654, phi_k_sw: -0.025829224572754782, phi_a_st: -0.0712778266573121, phi_a_sw: -0.2380180440893472, dphi_b: -0.9088706707109843, bias: 0.2653161645823959}
      inter_leg: {phi_t_st: 0.17751892211276551, phi_il: 0.43608497230473314, phi_k_st: 0.04458684171919227, phi_a_st: -0.10254766056135452, phi_a_sw: 0.282187421455637, dphi_b: 0.0635895616614225, dphi_il: 0.00224606772409227, bias: -0.15763175224132253}
      stance_knee: {phi_k_st: 0.36445833223567736, dphi_k_st: 0.4885110065599986, bias: 0.015542974343363953}
      swing_knee: {phi_b: 0.2240676310694913, phi_il: 0.07142907710490307, phi_k_st: -0.14065605929215805, phi_k_sw: 0.2728149397251615, phi_a_st: 0.14582320415161948, dphi_t_st: 0.05254873017245446, dphi_il: 0.04557099492737663, dphi_k_sw: -0.15307798419710672, bias: 0.23646567699635085}
      stance_ankle: {phi_il: 0.14742249973282556, phi_k_st: 0.04757053057828917, phi_k_sw: -0.019128895608390425, phi_a_st: -0.4806784064047724, phi_a_sw: 0.39898911726812514, dphi_t_st: -7.439744804375956e-05, dphi_a_st: -0.6141292438511082, dphi_a_sw: -0.37732184233366467, DS: -0.0346058065106194, bias: 0.7237176882698204}
      swing_ankle: {phi_k_sw: 0.11101542482316595, phi_a_st: -0.29472342966489634, phi_a_sw: -0.447858086278589, dphi_t_st: -0.21936780549551174, dphi_a_st: 0.34074102380822696, dphi_a_sw: -0.2952304932926857, DS: 0.30079371277379163, bias: 0.6989355977832006}

- generation: 4355
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09521437744330581
    learning_rates: {upper_body: 0.9259946610597538, inter_leg: 0.6111757721715816, stance_knee: 1.1733761212426235, swing_knee: 0.560416423239627, stance_ankle: 1.0213418895470308, swing_ankle: 1.3601907904697268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4004114048856289, phi_t_st: 0.5159779096923026, phi_il: -0.4284509809253002, phi_k_st: -0.31095726255401956, phi_k_sw: -0.3404432952811548, phi_a_st: 0.2509342246977274, phi_a_sw: 0.6418549730652764, dphi_b: 2.2473513059039023, bias: 0.3385326163543405}
      inter_leg: {phi_t_st: -0.7263872670289542, phi_il: -1.6850066987398935, phi_k_st: -0.36240695042481397, phi_a_st: 0.542455544513787, phi_a_sw: 0.20983963477744727, dphi_b: 0.5558103247042006, dphi_il: -1.0556444834667933, bias: 0.9596040359429044}
      stance_knee: {phi_k_st: -3.0775751847345423, dphi_k_st: -2.13325978828101, bias: 3.099285066102639}
      swing_knee: {phi_b: -0.29809067948249557, phi_il: 0.20045730744995996, phi_k_st: 0.1539307615355965, phi_k_sw: -0.23930489904329094, phi_a_st: -0.29159657072811856, dphi_t_st: -0.2757029003211251, dphi_il: -0.3187138524522228, dphi_k_sw: -0.5246411836990867, bias: -0.11211386863769866}
      stance_ankle: {phi_il: 0.3895608131120472, phi_k_st: 0.41617754483341507, phi_k_sw: -1.0398735772498844, phi_a_st: -2.669782319898456, phi_a_sw: 0.5412595236274345, dphi_t_st: 0.6513729984186, dphi_a_st: -0.7047010112042982, dphi_a_sw: 1.5572298904357738, DS: -0.6279410856993524, bias: 0.19316758947920762}
      swing_ankle: {phi_k_sw: -0.29555676588067525, phi_a_st: -0.19176803242410895, phi_a_sw: -0.3533194763297189, dphi_t_st: 0.24756520651988884, dphi_a_st: -0.2220127858970013, dphi_a_sw: -0.405522049388055, DS: -0.43260423806474174, bias: 0.13872119622420054}
    init:
      upper_body: {phi_b: -0.39960948357854476, phi_t_st: 0.20452203274275332, phi_il: -0.2618436759290842, phi_k_st: 0.12762993019550672, phi_k_sw: -0.04614443277628061, phi_a_st: -0.05171390961655125, phi_a_sw: -0.2788303953585348, dphi_b: -0.9294939181466905, bias: 0.27148009655898486}
      inter_leg: {phi_t_st: 0.18136332790164156, phi_il: 0.44359532871028096, phi_k_st: 0.06325342141867422, phi_a_st: -0.07915812244150035, phi_a_sw: 0.2790629591656929, dphi_b: 0.05684809414471171, dphi_il: -0.036833663339300805, bias: -0.18022700346632742}
      stance_knee: {phi_k_st: 0.3743997183721356, dphi_k_st: 0.44977943652464947, bias: -0.025960462391632324}
      swing_knee: {phi_b: 0.2390936028262504, phi_il: 0.04643969164005919, phi_k_st: -0.13548917651698963, phi_k_sw: 0.2713620161140646, phi_a_st: 0.14728710285804064, dphi_t_st: 0.005057357691904383, dphi_il: 0.07188315225717799, dphi_k_sw: -0.15563783222340988, bias: 0.2401733367845951}
      stance_ankle: {phi_il: 0.1731739035204019, phi_k_st: 0.04333030244889588, phi_k_sw: -0.027046143001115443, phi_a_st: -0.49594084116390946, phi_a_sw: 0.3849307227285834, dphi_t_st: -0.06871601280918689, dphi_a_st: -0.5714460011653045, dphi_a_sw: -0.31983667641378805, DS: -0.03839781173445051, bias: 0.7301203547474953}
      swing_ankle: {phi_k_sw: 0.09798782462913747, phi_a_st: -0.29193756348924826, phi_a_sw: -0.3857889604692031, dphi_t_st: -0.22771426559320207, dphi_a_st: 0.32218193396490064, dphi_a_sw: -0.3148483982246477, DS: 0.33752678437092754, bias: 0.6841585781778199}

- generation: 4356
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08222355356922752
    learning_rates: {upper_body: 0.9185018819979744, inter_leg: 0.6122910684949072, stance_knee: 1.1635717593130743, swing_knee: 0.5664787631088091, stance_ankle: 1.021916277295114, swing_ankle: 1.3724642554630178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3961962352299353, phi_t_st: 0.4832892350698104, phi_il: -0.426109856807131, phi_k_st: -0.3250145629720558, phi_k_sw: -0.3375017896063006, phi_a_st: 0.2423008162198243, phi_a_sw: 0.6566596057854104, dphi_b: 2.263198368780771, bias: 0.33727721628914903}
      inter_leg: {phi_t_st: -0.7257322325655449, phi_il: -1.6835394217019444, phi_k_st: -0.3669850022833169, phi_a_st: 0.5447879889052889, phi_a_sw: 0.2069743214435822, dphi_b: 0.5537794848868297, dphi_il: -1.0595501820620392, bias: 0.9590769554084804}
      stance_knee: {phi_k_st: -3.076377341454975, dphi_k_st: -2.134169166356191, bias: 3.0952013734973414}
      swing_knee: {phi_b: -0.30144041785651743, phi_il: 0.19825741321923712, phi_k_st: 0.15247412982479033, phi_k_sw: -0.24207314023255944, phi_a_st: -0.2804502025647592, dphi_t_st: -0.2769382252690841, dphi_il: -0.3232316408107799, dphi_k_sw: -0.5469054984453134, bias: -0.11163920286562379}
      stance_ankle: {phi_il: 0.39635888100491906, phi_k_st: 0.4004145395968862, phi_k_sw: -1.0405018352986477, phi_a_st: -2.6323687406385536, phi_a_sw: 0.5432343652476894, dphi_t_st: 0.6486293050364107, dphi_a_st: -0.7075168113801558, dphi_a_sw: 1.5948022842683591, DS: -0.6310095969891981, bias: 0.19887745721896458}
      swing_ankle: {phi_k_sw: -0.28271383738777334, phi_a_st: -0.1896563935037997, phi_a_sw: -0.36424661555142723, dphi_t_st: 0.23667608219371788, dphi_a_st: -0.23442333612342642, dphi_a_sw: -0.3992152307689161, DS: -0.4266702073907492, bias: 0.16295779106399616}
    init:
      upper_body: {phi_b: -0.40714689583915065, phi_t_st: 0.2216692118274, phi_il: -0.2791872352540296, phi_k_st: 0.13354284312983944, phi_k_sw: -0.044830980088983355, phi_a_st: -0.048848042582474306, phi_a_sw: -0.25223429411187415, dphi_b: -0.9443768872840625, bias: 0.2662567208443058}
      inter_leg: {phi_t_st: 0.18391678009032358, phi_il: 0.4391478282493284, phi_k_st: 0.060311684825879806, phi_a_st: -0.07728339852983013, phi_a_sw: 0.3006308915729843, dphi_b: 0.058114551123875986, dphi_il: -0.03885017090494243, bias: -0.18412254440970457}
      stance_knee: {phi_k_st: 0.3657921365682534, dphi_k_st: 0.45641507401707004, bias: -0.030056732964326358}
      swing_knee: {phi_b: 0.22003581593833604, phi_il: 0.05034061668754316, phi_k_st: -0.1362287864899477, phi_k_sw: 0.27040298481974956, phi_a_st: 0.1416695893079738, dphi_t_st: 1.4969891556040893e-05, dphi_il: 0.07236134179098686, dphi_k_sw: -0.16072075518220139, bias: 0.24130773112240475}
      stance_ankle: {phi_il: 0.16838925748519548, phi_k_st: 0.08211648493803075, phi_k_sw: -0.036217895922032214, phi_a_st: -0.4224172988227684, phi_a_sw: 0.38517948269246616, dphi_t_st: -0.06912373778156987, dphi_a_st: -0.5804924574440778, dphi_a_sw: -0.3322093421537052, DS: -0.03530603901535617, bias: 0.7358049999605053}
      swing_ankle: {phi_k_sw: 0.10471014836820781, phi_a_st: -0.29328812954903116, phi_a_sw: -0.4166865034816244, dphi_t_st: -0.22530026162975494, dphi_a_st: 0.3306352239273133, dphi_a_sw: -0.2961481475188543, DS: 0.3423818939947939, bias: 0.6698941753157409}

- generation: 4357
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14994705391382004
    learning_rates: {upper_body: 0.8938851352287888, inter_leg: 0.6188644455411736, stance_knee: 1.1655165209242626, swing_knee: 0.5587781492162828, stance_ankle: 1.0223352057123738, swing_ankle: 1.3503566591260974}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.404347486855375, phi_t_st: 0.5176697882840382, phi_il: -0.42801384362925304, phi_k_st: -0.285578077840936, phi_k_sw: -0.34062609165205954, phi_a_st: 0.2420557221403591, phi_a_sw: 0.6213850876503929, dphi_b: 2.242453689236075, bias: 0.3662937726265098}
      inter_leg: {phi_t_st: -0.7296024265639117, phi_il: -1.706723929801396, phi_k_st: -0.34848403683025564, phi_a_st: 0.5451550811575461, phi_a_sw: 0.2092538773838802, dphi_b: 0.5498555250561372, dphi_il: -1.0445399159460067, bias: 0.951741964561306}
      stance_knee: {phi_k_st: -3.117038172163094, dphi_k_st: -2.1793240362897843, bias: 3.148859047188848}
      swing_knee: {phi_b: -0.3091847113700888, phi_il: 0.19875834163198627, phi_k_st: 0.15420354796183786, phi_k_sw: -0.230942562542519, phi_a_st: -0.2718932398111842, dphi_t_st: -0.25135843339265995, dphi_il: -0.3326729316245125, dphi_k_sw: -0.5217160472197286, bias: -0.11163610777532464}
      stance_ankle: {phi_il: 0.3953761817204804, phi_k_st: 0.44038674466211625, phi_k_sw: -1.053361124684304, phi_a_st: -2.696800662429582, phi_a_sw: 0.6296808204355048, dphi_t_st: 0.6271021073861109, dphi_a_st: -0.7303459749294202, dphi_a_sw: 1.583396152609527, DS: -0.6094099591452705, bias: 0.19290369960830323}
      swing_ankle: {phi_k_sw: -0.2831122719130198, phi_a_st: -0.15825843292475042, phi_a_sw: -0.37750812599863587, dphi_t_st: 0.28068327660424647, dphi_a_st: -0.21895444550399484, dphi_a_sw: -0.40499970335627994, DS: -0.3983830353104653, bias: 0.15756409815539293}
    init:
      upper_body: {phi_b: -0.3618065162761617, phi_t_st: 0.23257905635389722, phi_il: -0.2673145249694404, phi_k_st: 0.15787871298949718, phi_k_sw: -0.02100744483658578, phi_a_st: -0.08071189308913279, phi_a_sw: -0.26383835563923347, dphi_b: -0.9174481639082713, bias: 0.2650813074849132}
      inter_leg: {phi_t_st: 0.17543140239707877, phi_il: 0.4462380250961417, phi_k_st: 0.03524449549223717, phi_a_st: -0.10650351491852356, phi_a_sw: 0.28334076553583176, dphi_b: 0.05374087114705546, dphi_il: -0.040537987167990064, bias: -0.136481237407385}
      stance_knee: {phi_k_st: 0.42698188560386896, dphi_k_st: 0.4429983362925963, bias: -0.01269303109696021}
      swing_knee: {phi_b: 0.21948337893964434, phi_il: 0.045733133920083054, phi_k_st: -0.1320251476893645, phi_k_sw: 0.24054754328572187, phi_a_st: 0.12951164602662946, dphi_t_st: 0.05733571396382889, dphi_il: 0.041934814885747095, dphi_k_sw: -0.14691543660959733, bias: 0.2341867244817921}
      stance_ankle: {phi_il: 0.14414834791824083, phi_k_st: 0.053665264256629486, phi_k_sw: 0.006468177589792318, phi_a_st: -0.48816048552503977, phi_a_sw: 0.3938750910322515, dphi_t_st: -0.06925127108182785, dphi_a_st: -0.5622481053925694, dphi_a_sw: -0.3177318585103223, DS: -0.024311879266971648, bias: 0.7256566156592601}
      swing_ankle: {phi_k_sw: 0.1172997335177648, phi_a_st: -0.304367042978972, phi_a_sw: -0.4073339437307898, dphi_t_st: -0.23366915468132926, dphi_a_st: 0.3464394137041252, dphi_a_sw: -0.299057656836165, DS: 0.2863590127511234, bias: 0.6946003352764358}

- generation: 4358
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20790015885323063
    learning_rates: {upper_body: 0.8859830248099778, inter_leg: 0.6169338432186449, stance_knee: 1.139635465817107, swing_knee: 0.5643824085827552, stance_ankle: 1.0168078457163936, swing_ankle: 1.3631439153713056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3976501639506531, phi_t_st: 0.5119509990124492, phi_il: -0.4250637543882321, phi_k_st: -0.3055207232736928, phi_k_sw: -0.32582393773768165, phi_a_st: 0.23251096459404152, phi_a_sw: 0.6227439047305229, dphi_b: 2.2560621594677555, bias: 0.33817524112578673}
      inter_leg: {phi_t_st: -0.7384751827274302, phi_il: -1.7174242915153208, phi_k_st: -0.35055566539707783, phi_a_st: 0.5461857703459707, phi_a_sw: 0.20495576010387587, dphi_b: 0.5534873659850675, dphi_il: -1.0383154130585224, bias: 0.9607826942517314}
      stance_knee: {phi_k_st: -3.092751048617934, dphi_k_st: -2.1331489196762483, bias: 3.0925436278851612}
      swing_knee: {phi_b: -0.30865519297761174, phi_il: 0.18632464794550746, phi_k_st: 0.15532470086928268, phi_k_sw: -0.24524524357718575, phi_a_st: -0.27690107272375747, dphi_t_st: -0.24563603795940128, dphi_il: -0.33838471440180445, dphi_k_sw: -0.5711733747938056, bias: -0.10427401833880655}
      stance_ankle: {phi_il: 0.3907674947947508, phi_k_st: 0.4077607804696698, phi_k_sw: -1.026813954068226, phi_a_st: -2.641518101908565, phi_a_sw: 0.6052253088835992, dphi_t_st: 0.6237811942399611, dphi_a_st: -0.7126138584708898, dphi_a_sw: 1.594876902946877, DS: -0.547291225332807, bias: 0.22131106244417745}
      swing_ankle: {phi_k_sw: -0.295195621594612, phi_a_st: -0.19627305808980336, phi_a_sw: -0.3764185546101524, dphi_t_st: 0.2819422283347857, dphi_a_st: -0.2163417970647142, dphi_a_sw: -0.3909667555436382, DS: -0.4209064323328402, bias: 0.14911622791251347}
    init:
      upper_body: {phi_b: -0.3771282030635766, phi_t_st: 0.21355232799226742, phi_il: -0.27256121063040234, phi_k_st: 0.13719534986662782, phi_k_sw: -0.04172062259104216, phi_a_st: -0.08636939563694743, phi_a_sw: -0.26139093281414744, dphi_b: -0.9294614693717586, bias: 0.2818487167743006}
      inter_leg: {phi_t_st: 0.15702304667215158, phi_il: 0.46080775237319366, phi_k_st: 0.06071298323694127, phi_a_st: -0.08534855531776342, phi_a_sw: 0.28033835695930126, dphi_b: 0.058802859029475546, dphi_il: 0.008580840051095235, bias: -0.16606062082687592}
      stance_knee: {phi_k_st: 0.3951070476628099, dphi_k_st: 0.43406654085377633, bias: -0.02530584251058862}
      swing_knee: {phi_b: 0.23019926644596378, phi_il: 0.0495328933838578, phi_k_st: -0.13464238297801195, phi_k_sw: 0.27045923001375116, phi_a_st: 0.12878318270854955, dphi_t_st: 0.053756665448557145, dphi_il: 0.038652688191044914, dphi_k_sw: -0.1500784470464298, bias: 0.24027129076488535}
      stance_ankle: {phi_il: 0.1502924359549073, phi_k_st: 0.07925920086258609, phi_k_sw: -0.01876254598018357, phi_a_st: -0.42767431723787164, phi_a_sw: 0.38571426921944374, dphi_t_st: -0.06765113508219747, dphi_a_st: -0.5971149300226444, dphi_a_sw: -0.3372965028918216, DS: -0.038057019438698235, bias: 0.7520368635218445}
      swing_ankle: {phi_k_sw: 0.09619007933456224, phi_a_st: -0.3141729392666634, phi_a_sw: -0.42034847316117674, dphi_t_st: -0.21872040373575682, dphi_a_st: 0.3438956221245543, dphi_a_sw: -0.2932514257676062, DS: 0.3366576554828343, bias: 0.7023584265520393}

- generation: 4359
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.05185576642373701
    learning_rates: {upper_body: 0.9204315133508716, inter_leg: 0.6294297889970544, stance_knee: 1.1273986978561037, swing_knee: 0.5495718414671041, stance_ankle: 1.0115705473953012, swing_ankle: 1.3680951144581548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3922874771228864, phi_t_st: 0.5296437244356195, phi_il: -0.43602461629852957, phi_k_st: -0.3054660344791144, phi_k_sw: -0.3103097410949987, phi_a_st: 0.25023692448298906, phi_a_sw: 0.6419765502902293, dphi_b: 2.256882840400523, bias: 0.3407987098057116}
      inter_leg: {phi_t_st: -0.7309238442196897, phi_il: -1.7188345789940875, phi_k_st: -0.34392299249971114, phi_a_st: 0.535416802156422, phi_a_sw: 0.20245148068411398, dphi_b: 0.5514099736079924, dphi_il: -1.044253583931756, bias: 0.9575449557144423}
      stance_knee: {phi_k_st: -3.0619038220496972, dphi_k_st: -2.1281619038971256, bias: 3.097146910826945}
      swing_knee: {phi_b: -0.3035704626990014, phi_il: 0.19570028077453258, phi_k_st: 0.168736401857475, phi_k_sw: -0.25979510373758075, phi_a_st: -0.2794702759480977, dphi_t_st: -0.2479358972934158, dphi_il: -0.3361953914027776, dphi_k_sw: -0.5699778028324364, bias: -0.09850371477729304}
      stance_ankle: {phi_il: 0.3603396084249994, phi_k_st: 0.43696532264026855, phi_k_sw: -1.0736541002151176, phi_a_st: -2.7149485827106914, phi_a_sw: 0.6135364955919391, dphi_t_st: 0.6257918595909865, dphi_a_st: -0.7332089802432636, dphi_a_sw: 1.5858277684169797, DS: -0.5216714519816406, bias: 0.2316472787590833}
      swing_ankle: {phi_k_sw: -0.2729966902004427, phi_a_st: -0.2015855719382098, phi_a_sw: -0.3140833193725359, dphi_t_st: 0.29164964894264545, dphi_a_st: -0.18632889764429522, dphi_a_sw: -0.39690689324996403, DS: -0.3668973044583913, bias: 0.16780754924898436}
    init:
      upper_body: {phi_b: -0.3701487256429081, phi_t_st: 0.19061656771066954, phi_il: -0.2691524228968687, phi_k_st: 0.13614486923699767, phi_k_sw: -0.046212841304460676, phi_a_st: -0.07972654749906899, phi_a_sw: -0.2674928507298605, dphi_b: -0.9077788732637944, bias: 0.2820785547330987}
      inter_leg: {phi_t_st: 0.15329027595643602, phi_il: 0.4396358985920432, phi_k_st: 0.0636289113047414, phi_a_st: -0.08239155803487784, phi_a_sw: 0.2906474683671517, dphi_b: 0.07780720135468885, dphi_il: -0.047274283878356596, bias: -0.15360736157055582}
      stance_knee: {phi_k_st: 0.3563435257133686, dphi_k_st: 0.41385241145143115, bias: -0.039506407459206375}
      swing_knee: {phi_b: 0.2222554512462719, phi_il: 0.05630851116772238, phi_k_st: -0.13838664372132803, phi_k_sw: 0.2792793405445381, phi_a_st: 0.14083757252893828, dphi_t_st: 0.05461893557492993, dphi_il: 0.047754704369240224, dphi_k_sw: -0.13892019255887975, bias: 0.23055952870859664}
      stance_ankle: {phi_il: 0.18383158568461525, phi_k_st: 0.06370558411333778, phi_k_sw: -0.02328205813931336, phi_a_st: -0.510395809645986, phi_a_sw: 0.3949221550343958, dphi_t_st: -0.05705547812623968, dphi_a_st: -0.5814500525620228, dphi_a_sw: -0.34124733638631943, DS: -0.04207806776123974, bias: 0.6884267098941566}
      swing_ankle: {phi_k_sw: 0.11631070357526, phi_a_st: -0.2790262128128166, phi_a_sw: -0.4408159567141493, dphi_t_st: -0.1711042499142195, dphi_a_st: 0.3924456388715578, dphi_a_sw: -0.29433339328096725, DS: 0.3797610222234002, bias: 0.681873645016118}

- generation: 4360
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.05185576642373701
    learning_rates: {upper_body: 0.9204315133508716, inter_leg: 0.6294297889970544, stance_knee: 1.1273986978561037, swing_knee: 0.5495718414671041, stance_ankle: 1.0115705473953012, swing_ankle: 1.3680951144581548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3922874771228864, phi_t_st: 0.5296437244356195, phi_il: -0.43602461629852957, phi_k_st: -0.3054660344791144, phi_k_sw: -0.3103097410949987, phi_a_st: 0.25023692448298906, phi_a_sw: 0.6419765502902293, dphi_b: 2.256882840400523, bias: 0.3407987098057116}
      inter_leg: {phi_t_st: -0.7309238442196897, phi_il: -1.7188345789940875, phi_k_st: -0.34392299249971114, phi_a_st: 0.535416802156422, phi_a_sw: 0.20245148068411398, dphi_b: 0.5514099736079924, dphi_il: -1.044253583931756, bias: 0.9575449557144423}
      stance_knee: {phi_k_st: -3.0619038220496972, dphi_k_st: -2.1281619038971256, bias: 3.097146910826945}
      swing_knee: {phi_b: -0.3035704626990014, phi_il: 0.19570028077453258, phi_k_st: 0.168736401857475, phi_k_sw: -0.25979510373758075, phi_a_st: -0.2794702759480977, dphi_t_st: -0.2479358972934158, dphi_il: -0.3361953914027776, dphi_k_sw: -0.5699778028324364, bias: -0.09850371477729304}
      stance_ankle: {phi_il: 0.3603396084249994, phi_k_st: 0.43696532264026855, phi_k_sw: -1.0736541002151176, phi_a_st: -2.7149485827106914, phi_a_sw: 0.6135364955919391, dphi_t_st: 0.6257918595909865, dphi_a_st: -0.7332089802432636, dphi_a_sw: 1.5858277684169797, DS: -0.5216714519816406, bias: 0.2316472787590833}
      swing_ankle: {phi_k_sw: -0.2729966902004427, phi_a_st: -0.2015855719382098, phi_a_sw: -0.3140833193725359, dphi_t_st: 0.29164964894264545, dphi_a_st: -0.18632889764429522, dphi_a_sw: -0.39690689324996403, DS: -0.3668973044583913, bias: 0.16780754924898436}
    init:
      upper_body: {phi_b: -0.3701487256429081, phi_t_st: 0.19061656771066954, phi_il: -0.2691524228968687, phi_k_st: 0.13614486923699767, phi_k_sw: -0.046212841304460676, phi_a_st: -0.07972654749906899, phi_a_sw: -0.2674928507298605, dphi_b: -0.9077788732637944, bias: 0.2820785547330987}
      inter_leg: {phi_t_st: 0.15329027595643602, phi_il: 0.4396358985920432, phi_k_st: 0.0636289113047414, phi_a_st: -0.08239155803487784, phi_a_sw: 0.2906474683671517, dphi_b: 0.07780720135468885, dphi_il: -0.047274283878356596, bias: -0.15360736157055582}
      stance_knee: {phi_k_st: 0.3563435257133686, dphi_k_st: 0.41385241145143115, bias: -0.039506407459206375}
      swing_knee: {phi_b: 0.2222554512462719, phi_il: 0.05630851116772238, phi_k_st: -0.13838664372132803, phi_k_sw: 0.2792793405445381, phi_a_st: 0.14083757252893828, dphi_t_st: 0.05461893557492993, dphi_il: 0.047754704369240224, dphi_k_sw: -0.13892019255887975, bias: 0.23055952870859664}
      stance_ankle: {phi_il: 0.18383158568461525, phi_k_st: 0.06370558411333778, phi_k_sw: -0.02328205813931336, phi_a_st: -0.510395809645986, phi_a_sw: 0.3949221550343958, dphi_t_st: -0.05705547812623968, dphi_a_st: -0.5814500525620228, dphi_a_sw: -0.34124733638631943, DS: -0.04207806776123974, bias: 0.6884267098941566}
      swing_ankle: {phi_k_sw: 0.11631070357526, phi_a_st: -0.2790262128128166, phi_a_sw: -0.4408159567141493, dphi_t_st: -0.1711042499142195, dphi_a_st: 0.3924456388715578, dphi_a_sw: -0.29433339328096725, DS: 0.3797610222234002, bias: 0.681873645016118}

- generation: 4361
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.05166370711608823
    learning_rates: {upper_body: 0.9229459421839479, inter_leg: 0.628993300461917, stance_knee: 1.1173820019951877, swing_knee: 0.537093673110095, stance_ankle: 1.0116285178036526, swing_ankle: 1.3735595191160312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.387328024746722, phi_t_st: 0.5279015348031821, phi_il: -0.43662760520439553, phi_k_st: -0.31153880668147643, phi_k_sw: -0.30823370869026484, phi_a_st: 0.25114780438164086, phi_a_sw: 0.6496999529461488, dphi_b: 2.2605208927719063, bias: 0.3371489569442237}
      inter_leg: {phi_t_st: -0.7353383298033705, phi_il: -1.7224249161969434, phi_k_st: -0.34190840413034096, phi_a_st: 0.5353386276914515, phi_a_sw: 0.20228675833577497, dphi_b: 0.5502817265783582, dphi_il: -1.0482710159677253, bias: 0.9629554543782397}
      stance_knee: {phi_k_st: -3.0646346768959423, dphi_k_st: -2.134128642499152, bias: 3.0959980051637714}
      swing_knee: {phi_b: -0.3047623967401038, phi_il: 0.19889425470234257, phi_k_st: 0.16682068341410322, phi_k_sw: -0.2629939071677743, phi_a_st: -0.2715618469104187, dphi_t_st: -0.24759125199131402, dphi_il: -0.33440357218533406, dphi_k_sw: -0.570134731954251, bias: -0.10558160427632411}
      stance_ankle: {phi_il: 0.3557749199593184, phi_k_st: 0.4376901146775435, phi_k_sw: -1.0751875684636123, phi_a_st: -2.714827946412013, phi_a_sw: 0.6166936255969516, dphi_t_st: 0.630051886798167, dphi_a_st: -0.7312962493046758, dphi_a_sw: 1.5985834696810046, DS: -0.5179905474229161, bias: 0.24389748696685745}
      swing_ankle: {phi_k_sw: -0.27164482475436724, phi_a_st: -0.20684579787586446, phi_a_sw: -0.31960372692101524, dphi_t_st: 0.29880094180174305, dphi_a_st: -0.18948265079414248, dphi_a_sw: -0.3933527546638229, DS: -0.3736200565680293, bias: 0.1618512508907468}
    init:
      upper_body: {phi_b: -0.3606820522263176, phi_t_st: 0.19221792291586623, phi_il: -0.2700733609990324, phi_k_st: 0.1406812860635022, phi_k_sw: -0.047077970102432455, phi_a_st: -0.0835178200525186, phi_a_sw: -0.27575697578465197, dphi_b: -0.9025180448318497, bias: 0.2813806195793825}
      inter_leg: {phi_t_st: 0.15117434203263794, phi_il: 0.43799388875710016, phi_k_st: 0.063745815712885, phi_a_st: -0.0804032244451915, phi_a_sw: 0.287905252350537, dphi_b: 0.07582089573333627, dphi_il: -0.045075443696456836, bias: -0.15306131454663055}
      stance_knee: {phi_k_st: 0.35529075288419987, dphi_k_st: 0.4260457221455359, bias: -0.05136081261571784}
      swing_knee: {phi_b: 0.2220542363011128, phi_il: 0.05710464068423217, phi_k_st: -0.14147276310760235, phi_k_sw: 0.2812539824052179, phi_a_st: 0.13932244175145803, dphi_t_st: 0.05071783258087533, dphi_il: 0.04259926390549295, dphi_k_sw: -0.1380894566421617, bias: 0.23131747351802337}
      stance_ankle: {phi_il: 0.1866546732027849, phi_k_st: 0.06451743274247755, phi_k_sw: -0.01644522217394326, phi_a_st: -0.5076283217937752, phi_a_sw: 0.40637370631886915, dphi_t_st: -0.05081387783091411, dphi_a_st: -0.5831281633124087, dphi_a_sw: -0.3446069269532671, DS: -0.03986098593882967, bias: 0.6968684699411918}
      swing_ankle: {phi_k_sw: 0.1073967413071091, phi_a_st: -0.2754096397845945, phi_a_sw: -0.4459431638217115, dphi_t_st: -0.17781202210111663, dphi_a_st: 0.39631308811266514, dphi_a_sw: -0.29127328960067816, DS: 0.38115392394708847, bias: 0.6609108959280725}

- generation: 4362
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.055082066534143354
    learning_rates: {upper_body: 0.9172254560166668, inter_leg: 0.6315385466243986, stance_knee: 1.125168806602285, swing_knee: 0.5372853507427147, stance_ankle: 1.0100128213660113, swing_ankle: 1.3696463778950092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3810129588141506, phi_t_st: 0.5267914086559603, phi_il: -0.44142532572004956, phi_k_st: -0.31113084725494816, phi_k_sw: -0.3155466988321811, phi_a_st: 0.25617935655738516, phi_a_sw: 0.6515542569435356, dphi_b: 2.2584800698877543, bias: 0.3399878767040498}
      inter_leg: {phi_t_st: -0.728862319939504, phi_il: -1.7217588032695064, phi_k_st: -0.34093308170439396, phi_a_st: 0.5319914652922793, phi_a_sw: 0.20305729236820194, dphi_b: 0.5491940500017433, dphi_il: -1.044519721364623, bias: 0.9648622436675371}
      stance_knee: {phi_k_st: -3.057555517067138, dphi_k_st: -2.1409480598320507, bias: 3.092516138680714}
      swing_knee: {phi_b: -0.30674166976279665, phi_il: 0.1984866367630197, phi_k_st: 0.16417320624611914, phi_k_sw: -0.26414159018687405, phi_a_st: -0.2731525537450581, dphi_t_st: -0.2489503488456069, dphi_il: -0.33650344804588045, dphi_k_sw: -0.5718484379583675, bias: -0.1033390941998225}
      stance_ankle: {phi_il: 0.35893769139019294, phi_k_st: 0.43983591589388177, phi_k_sw: -1.0723231027992843, phi_a_st: -2.7236686151024982, phi_a_sw: 0.6202297930897579, dphi_t_st: 0.6319816811494452, dphi_a_st: -0.7286295695030945, dphi_a_sw: 1.6056327457882413, DS: -0.5152370112233191, bias: 0.24316721303877797}
      swing_ankle: {phi_k_sw: -0.2615114576943004, phi_a_st: -0.2071633393391674, phi_a_sw: -0.3146753857068315, dphi_t_st: 0.30736627866028693, dphi_a_st: -0.19005762662346845, dphi_a_sw: -0.40794992084586895, DS: -0.37456237180917323, bias: 0.16621782628433882}
    init:
      upper_body: {phi_b: -0.36062760074445516, phi_t_st: 0.1911137518891096, phi_il: -0.2697772817974196, phi_k_st: 0.13484207029047512, phi_k_sw: -0.047536468016371444, phi_a_st: -0.07750807607172941, phi_a_sw: -0.26753424713254476, dphi_b: -0.897808523829595, bias: 0.27707587435755004}
      inter_leg: {phi_t_st: 0.14622478839462985, phi_il: 0.4370689536661812, phi_k_st: 0.06414419050387063, phi_a_st: -0.07686453500796266, phi_a_sw: 0.2868866816729869, dphi_b: 0.07707917252004118, dphi_il: -0.04368846373067067, bias: -0.15925035364006382}
      stance_knee: {phi_k_st: 0.36290627929900143, dphi_k_st: 0.42152860669625025, bias: -0.05596169768542619}
      swing_knee: {phi_b: 0.22039277141118233, phi_il: 0.05864379174815803, phi_k_st: -0.14539316456983106, phi_k_sw: 0.28414868598614207, phi_a_st: 0.137493766549272, dphi_t_st: 0.052256059121177714, dphi_il: 0.043564127314819935, dphi_k_sw: -0.13069572307408323, bias: 0.22782340425660275}
      stance_ankle: {phi_il: 0.1872343320900079, phi_k_st: 0.060589030068526346, phi_k_sw: -0.009022112207197185, phi_a_st: -0.5144042447085385, phi_a_sw: 0.4101626497821051, dphi_t_st: -0.053080926646687225, dphi_a_st: -0.5834213647409786, dphi_a_sw: -0.3510326365831498, DS: -0.03457228138747053, bias: 0.7012770155643641}
      swing_ankle: {phi_k_sw: 0.11240225172764398, phi_a_st: -0.280768786504567, phi_a_sw: -0.44976709810184756, dphi_t_st: -0.18638383081105073, dphi_a_st: 0.4042514671967257, dphi_a_sw: -0.2889607254356663, DS: 0.3820887010387465, bias: 0.6602915240795754}

- generation: 4363
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08076868594912866
    learning_rates: {upper_body: 0.9282493610930915, inter_leg: 0.5985846711643293, stance_knee: 1.178793715017875, swing_knee: 0.5026533943375744, stance_ankle: 1.0144465528123097, swing_ankle: 1.3709919517968228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4480600752925727, phi_t_st: 0.5340049206946366, phi_il: -0.42756474026629626, phi_k_st: -0.2961595319621721, phi_k_sw: -0.33372935566630335, phi_a_st: 0.24405990446804401, phi_a_sw: 0.6183874532461587, dphi_b: 2.255334712738249, bias: 0.3648576564631348}
      inter_leg: {phi_t_st: -0.7259689209539689, phi_il: -1.712493208519243, phi_k_st: -0.3354515403621793, phi_a_st: 0.5384933141016318, phi_a_sw: 0.1948493169852982, dphi_b: 0.5398674759963105, dphi_il: -1.0265280346438765, bias: 0.9406652076876582}
      stance_knee: {phi_k_st: -3.0868677051385602, dphi_k_st: -2.139261152282374, bias: 3.1291844817827767}
      swing_knee: {phi_b: -0.2848886305493252, phi_il: 0.19631305738902038, phi_k_st: 0.1570455418393536, phi_k_sw: -0.2515300554412297, phi_a_st: -0.26517469774229546, dphi_t_st: -0.257029662109082, dphi_il: -0.33990625183959583, dphi_k_sw: -0.5603347567837818, bias: -0.10151381327593154}
      stance_ankle: {phi_il: 0.37787959497326234, phi_k_st: 0.4170751714008769, phi_k_sw: -1.028979666605588, phi_a_st: -2.7163919971389183, phi_a_sw: 0.5610098138207126, dphi_t_st: 0.6208311000715612, dphi_a_st: -0.7207170327792893, dphi_a_sw: 1.5924582830907454, DS: -0.6092513486322901, bias: 0.19201599150670945}
      swing_ankle: {phi_k_sw: -0.2569275924535813, phi_a_sw: -0.37344856338555665, dphi_t_st: 0.2961999773899745, dphi_a_st: -0.21823321744543053, dphi_a_sw: -0.41530820775006616, DS: -0.3247947291215089, bias: 0.14496687782224638}
    init:
      upper_body: {phi_b: -0.3525090755210691, phi_t_st: 0.18665450119668314, phi_il: -0.26115236452694013, phi_k_st: 0.11860842397733626, phi_k_sw: -0.027874043230278023, phi_a_st: -0.09192204870608109, phi_a_sw: -0.26923373714304033, dphi_b: -0.8905461959354019, bias: 0.27688908852568955}
      inter_leg: {phi_t_st: 0.1566136841306207, phi_il: 0.4431369283796925, phi_k_st: 0.038826594569148186, phi_a_st: -0.0790107441515208, phi_a_sw: 0.28945725723227994, dphi_b: 0.06786157987119686, dphi_il: -0.0013831775126334402, bias: -0.14472072212225445}
      stance_knee: {phi_k_st: 0.4038736765705281, dphi_k_st: 0.43427884774521414, bias: -0.011103195351031462}
      swing_knee: {phi_b: 0.24329809660256835, phi_il: 0.059350958484560505, phi_k_st: -0.14004009322539074, phi_k_sw: 0.27785757147240264, phi_a_st: 0.1532955116731809, dphi_t_st: 0.06408893792672458, dphi_il: 0.03849791018017086, dphi_k_sw: -0.15893727877177435, bias: 0.23550739989438274}
      stance_ankle: {phi_il: 0.1628046151302453, phi_k_st: 0.0446307515037702, phi_k_sw: 0.003452072651219214, phi_a_st: -0.49468229645012823, phi_a_sw: 0.3970037746276355, dphi_t_st: -0.08534332200647385, dphi_a_st: -0.6041298295224541, dphi_a_sw: -0.30095144842976457, DS: -0.04010414934441532, bias: 0.6939723997292263}
      swing_ankle: {phi_k_sw: 0.0978451166105744, phi_a_sw: -0.4074370808691465, dphi_t_st: -0.19491744310565287, dphi_a_st: 0.36021898282532266, dphi_a_sw: -0.3130122171003075, DS: 0.3519107670063126, bias: 0.6970093748908148}

- generation: 4364
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1768002635244793
    learning_rates: {upper_body: 0.8769139800964918, inter_leg: 0.6315385466243986, stance_knee: 1.125168806602285, swing_knee: 0.5484160933366545, stance_ankle: 1.0221718938556876, swing_ankle: 1.3696463778950092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3949666185916083, phi_t_st: 0.5267914086559603, phi_il: -0.44142532572004956, phi_k_st: -0.2966967447452759, phi_k_sw: -0.3155466988321811, phi_a_st: 0.25617935655738516, phi_a_sw: 0.6501037203242476, dphi_b: 2.2437439820452028, bias: 0.3399878767040498}
      inter_leg: {phi_t_st: -0.728862319939504, phi_il: -1.7114991017752963, phi_k_st: -0.34093308170439396, phi_a_st: 0.5319914652922793, phi_a_sw: 0.20066288013780684, dphi_b: 0.5602426423346086, dphi_il: -1.0428600733101507, bias: 0.9648622436675371}
      stance_knee: {phi_k_st: -3.0897725255257713, dphi_k_st: -2.13880060409964, bias: 3.1324415836646216}
      swing_knee: {phi_b: -0.30674166976279665, phi_il: 0.17945705049428, phi_k_st: 0.1632920002832735, phi_k_sw: -0.23822332605307142, phi_a_st: -0.2671338344416246, dphi_t_st: -0.25198339919194, dphi_il: -0.34563357463645694, dphi_k_sw: -0.5346967983740374, bias: -0.1033390941998225}
      stance_ankle: {phi_il: 0.35893769139019294, phi_k_st: 0.4233614119478665, phi_k_sw: -1.0723231027992843, phi_a_st: -2.7236686151024982, phi_a_sw: 0.6082114525927477, dphi_t_st: 0.6200669822729634, dphi_a_st: -0.7286295695030945, dphi_a_sw: 1.5745705600519486, DS: -0.547953557000812, bias: 0.24316721303877797}
      swing_ankle: {phi_k_sw: -0.2451128557526861, phi_a_st: -0.2071633393391674, phi_a_sw: -0.3146753857068315, dphi_t_st: 0.30736627866028693, dphi_a_st: -0.21172872158061914, dphi_a_sw: -0.3967091549828917, DS: -0.37456237180917323, bias: 0.16621782628433882}
    init:
      upper_body: {phi_b: -0.3820098944171962, phi_t_st: 0.1911137518891096, phi_il: -0.2697772817974196, phi_k_st: 0.12208803485244185, phi_k_sw: -0.047536468016371444, phi_a_st: -0.07750807607172941, phi_a_sw: -0.2650255774492964, dphi_b: -0.9238543117808253, bias: 0.27707587435755004}
      inter_leg: {phi_t_st: 0.14622478839462985, phi_il: 0.43773516547644026, phi_k_st: 0.06414419050387063, phi_a_st: -0.07686453500796266, phi_a_sw: 0.28381012341059586, dphi_b: 0.06821626789565262, dphi_il: -0.014749067668921523, bias: -0.15925035364006382}
      stance_knee: {phi_k_st: 0.36897011114406764, dphi_k_st: 0.42606194144793247, bias: -0.023738126475880042}
      swing_knee: {phi_b: 0.22039277141118233, phi_il: 0.05379206150292308, phi_k_st: -0.1325807011125239, phi_k_sw: 0.24968751041760628, phi_a_st: 0.1338197989806405, dphi_t_st: 0.053931051915903555, dphi_il: 0.0472650468427934, dphi_k_sw: -0.16093346877584294, bias: 0.22782340425660275}
      stance_ankle: {phi_il: 0.1872343320900079, phi_k_st: 0.07477144081363467, phi_k_sw: -0.009022112207197185, phi_a_st: -0.5144042447085385, phi_a_sw: 0.3821188071680743, dphi_t_st: -0.06373499896711968, dphi_a_st: -0.5834213647409786, dphi_a_sw: -0.35240207205832996, DS: -0.045905391279488554, bias: 0.7012770155643641}
      swing_ankle: {phi_k_sw: 0.09217066379035305, phi_a_st: -0.280768786504567, phi_a_sw: -0.44976709810184756, dphi_t_st: -0.18638383081105073, dphi_a_st: 0.3575029464930173, dphi_a_sw: -0.27863695720285137, DS: 0.3820887010387465, bias: 0.6602915240795754}

- generation: 4365
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.25515881299756854
    learning_rates: {upper_body: 0.9139034801547766, inter_leg: 0.632756390959871, stance_knee: 1.1663092639535262, swing_knee: 0.5568239579759353, stance_ankle: 1.0158576475951713, swing_ankle: 1.3702866920820476}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4076898909747793, phi_t_st: 0.5347446116762166, phi_il: -0.42164438041647667, phi_k_st: -0.2980010900710171, phi_k_sw: -0.31724551255926875, phi_a_st: 0.22128209388702785, phi_a_sw: 0.647802358224551, dphi_b: 2.252696593729702, bias: 0.3361036229125624}
      inter_leg: {phi_t_st: -0.7335367601105515, phi_il: -1.708882405478844, phi_k_st: -0.36158774151003487, phi_a_st: 0.5376940165444732, phi_a_sw: 0.20639552552179696, dphi_b: 0.5525505747617804, dphi_il: -1.044069357310881, bias: 0.953726691807088}
      stance_knee: {phi_k_st: -3.081643277828207, dphi_k_st: -2.1429960289510612, bias: 3.0935897197690956}
      swing_knee: {phi_b: -0.2950047229307278, phi_il: 0.19052710192657138, phi_k_st: 0.15951281809119303, phi_k_sw: -0.2414541319304856, phi_a_st: -0.2718167237012407, dphi_t_st: -0.2584700506889633, dphi_il: -0.3442477032744088, dphi_k_sw: -0.5675398503848569, bias: -0.10635800474283773}
      stance_ankle: {phi_il: 0.39315653058411093, phi_k_st: 0.42409001682995157, phi_k_sw: -1.0256070902105672, phi_a_st: -2.7275104858369454, phi_a_sw: 0.6176991565257165, dphi_t_st: 0.6260348388039958, dphi_a_st: -0.7318830261767586, dphi_a_sw: 1.5779738631270994, DS: -0.5476761385327013, bias: 0.2092501749624749}
      swing_ankle: {phi_k_sw: -0.2569708841483869, phi_a_sw: -0.38371349838052715, dphi_t_st: 0.28621509569882964, dphi_a_st: -0.21731112909719932, dphi_a_sw: -0.39592907909311165, DS: -0.36175439037523227, bias: 0.1486204753025777}
    init:
      upper_body: {phi_b: -0.3467851672327033, phi_t_st: 0.18767905354035394, phi_il: -0.2593249876311724, phi_k_st: 0.11781637074682871, phi_k_sw: -0.038087171224856525, phi_a_st: -0.06544809663864726, phi_a_sw: -0.27611866132781027, dphi_b: -0.945425813285475, bias: 0.28287726365215377}
      inter_leg: {phi_t_st: 0.17480454630822742, phi_il: 0.4630096583263621, phi_k_st: 0.0520101045653845, phi_a_st: -0.09348696665217215, phi_a_sw: 0.2856042701848424, dphi_b: 0.05813029419862007, dphi_il: -0.006966596932676148, bias: -0.1652825368000405}
      stance_knee: {phi_k_st: 0.3666418020821812, dphi_k_st: 0.42630243863520095, bias: -0.06913826839082639}
      swing_knee: {phi_b: 0.22255486171042582, phi_il: 0.04762152795461645, phi_k_st: -0.12756502787134383, phi_k_sw: 0.24659756487664933, phi_a_st: 0.14227551239464234, dphi_t_st: 0.059238656021589745, dphi_il: 0.04260742293709355, dphi_k_sw: -0.1471708103085294, bias: 0.22934972806088638}
      stance_ankle: {phi_il: 0.1447312360778333, phi_k_st: 0.08028648596264185, phi_k_sw: -0.004772657479261478, phi_a_st: -0.5107526808908694, phi_a_sw: 0.40856745858320154, dphi_t_st: -0.07077147866813058, dphi_a_st: -0.5451039798255899, dphi_a_sw: -0.361624590342596, DS: -0.03226506659632435, bias: 0.7108568372787549}
      swing_ankle: {phi_k_sw: 0.09166226161160927, phi_a_sw: -0.4481484275823659, dphi_t_st: -0.2109157765822942, dphi_a_st: 0.3481539035022652, dphi_a_sw: -0.29046226026179833, DS: 0.37128597015309395, bias: 0.7239963064561369}

- generation: 4366
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0968782185936669
    learning_rates: {upper_body: 0.9376779261433897, inter_leg: 0.6304740605712198, stance_knee: 1.1721027138735096, swing_knee: 0.5434997493395199, stance_ankle: 1.0285491822801247, swing_ankle: 1.380686455595005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3997111733267744, phi_t_st: 0.5315978228388429, phi_il: -0.44866809490962806, phi_k_st: -0.3021957060261025, phi_k_sw: -0.3234420729377152, phi_a_st: 0.21947276792744913, phi_a_sw: 0.6387862005246677, dphi_b: 2.2382426728900175, bias: 0.3394194663478731}
      inter_leg: {phi_t_st: -0.7460165547432512, phi_il: -1.7209037694724139, phi_k_st: -0.3452804828555322, phi_a_st: 0.5365884876010338, phi_a_sw: 0.20105410204227037, dphi_b: 0.520693364996829, dphi_il: -1.0397522002872517, bias: 0.9621678860567556}
      stance_knee: {phi_k_st: -3.0863042136971224, dphi_k_st: -2.1391617916333825, bias: 3.1135578491562614}
      swing_knee: {phi_b: -0.29523560571980284, phi_il: 0.19666928385963245, phi_k_st: 0.1532600758183334, phi_k_sw: -0.2511412678771217, phi_a_st: -0.2640411817736641, dphi_t_st: -0.2508854911499968, dphi_il: -0.34121990110993805, dphi_k_sw: -0.5657072200677028, bias: -0.10547709032745567}
      stance_ankle: {phi_il: 0.38667911206394356, phi_k_st: 0.433735461673897, phi_k_sw: -1.0323343066515505, phi_a_st: -2.6363476175676097, phi_a_sw: 0.6270954560228118, dphi_t_st: 0.6496378633636434, dphi_a_st: -0.6961304958759783, dphi_a_sw: 1.5665674197976829, DS: -0.5461314914729737, bias: 0.18386516089810181}
      swing_ankle: {phi_k_sw: -0.2548340859129516, phi_a_sw: -0.37161213493182454, dphi_t_st: 0.30709892143076617, dphi_a_st: -0.18233303620735644, dphi_a_sw: -0.4137968387140055, DS: -0.33703424406677285, bias: 0.15314574085886318}
    init:
      upper_body: {phi_b: -0.38697653422076517, phi_t_st: 0.19182885989189527, phi_il: -0.249988258401027, phi_k_st: 0.10988808237702263, phi_k_sw: -0.04258701598885112, phi_a_st: -0.059197160928691844, phi_a_sw: -0.25697963501979815, dphi_b: -0.9365361634186959, bias: 0.27375907892053664}
      inter_leg: {phi_t_st: 0.15386748101877568, phi_il: 0.43645172028305274, phi_k_st: 0.06557300122399354, phi_a_st: -0.07877285480309344, phi_a_sw: 0.2947790776685134, dphi_b: 0.0674171256897556, dphi_il: -0.04030880940373737, bias: -0.16403693071853648}
      stance_knee: {phi_k_st: 0.3729892310434297, dphi_k_st: 0.4242843878868994, bias: -0.03584001347572364}
      swing_knee: {phi_b: 0.21875082561281034, phi_il: 0.05769050550712184, phi_k_st: -0.12904730380198912, phi_k_sw: 0.25552207886809647, phi_a_st: 0.13354054781866076, dphi_t_st: 0.04345501346520008, dphi_il: 0.03904554204280183, dphi_k_sw: -0.13917057861749252, bias: 0.2335545142156654}
      stance_ankle: {phi_il: 0.15817660099230313, phi_k_st: 0.051073446551590886, phi_k_sw: -0.009148223814036259, phi_a_st: -0.4365966990893455, phi_a_sw: 0.42228188027360425, dphi_t_st: -0.06742898047255663, dphi_a_st: -0.5933005332500617, dphi_a_sw: -0.30257460674339126, DS: -0.03580582818746597, bias: 0.7117506679197729}
      swing_ankle: {phi_k_sw: 0.10365204452064647, phi_a_sw: -0.47029697737644904, dphi_t_st: -0.2026198472915071, dphi_a_st: 0.39868881820275054, dphi_a_sw: -0.29278272395415894, DS: 0.39027839986062524, bias: 0.648578577890416}

- generation: 4367
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0968782185936669
    learning_rates: {upper_body: 0.9376779261433897, inter_leg: 0.6304740605712198, stance_knee: 1.1721027138735096, swing_knee: 0.5434997493395199, stance_ankle: 1.0285491822801247, swing_ankle: 1.380686455595005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3997111733267744, phi_t_st: 0.5315978228388429, phi_il: -0.44866809490962806, phi_k_st: -0.3021957060261025, phi_k_sw: -0.3234420729377152, phi_a_st: 0.21947276792744913, phi_a_sw: 0.6387862005246677, dphi_b: 2.2382426728900175, bias: 0.3394194663478731}
      inter_leg: {phi_t_st: -0.7460165547432512, phi_il: -1.7209037694724139, phi_k_st: -0.3452804828555322, phi_a_st: 0.5365884876010338, phi_a_sw: 0.20105410204227037, dphi_b: 0.520693364996829, dphi_il: -1.0397522002872517, bias: 0.9621678860567556}
      stance_knee: {phi_k_st: -3.0863042136971224, dphi_k_st: -2.1391617916333825, bias: 3.1135578491562614}
      swing_knee: {phi_b: -0.29523560571980284, phi_il: 0.19666928385963245, phi_k_st: 0.1532600758183334, phi_k_sw: -0.2511412678771217, phi_a_st: -0.2640411817736641, dphi_t_st: -0.2508854911499968, dphi_il: -0.34121990110993805, dphi_k_sw: -0.5657072200677028, bias: -0.10547709032745567}
      stance_ankle: {phi_il: 0.38667911206394356, phi_k_st: 0.433735461673897, phi_k_sw: -1.0323343066515505, phi_a_st: -2.6363476175676097, phi_a_sw: 0.6270954560228118, dphi_t_st: 0.6496378633636434, dphi_a_st: -0.6961304958759783, dphi_a_sw: 1.5665674197976829, DS: -0.5461314914729737, bias: 0.18386516089810181}
      swing_ankle: {phi_k_sw: -0.2548340859129516, phi_a_sw: -0.37161213493182454, dphi_t_st: 0.30709892143076617, dphi_a_st: -0.18233303620735644, dphi_a_sw: -0.4137968387140055, DS: -0.33703424406677285, bias: 0.15314574085886318}
    init:
      upper_body: {phi_b: -0.38697653422076517, phi_t_st: 0.19182885989189527, phi_il: -0.249988258401027, phi_k_st: 0.10988808237702263, phi_k_sw: -0.04258701598885112, phi_a_st: -0.059197160928691844, phi_a_sw: -0.25697963501979815, dphi_b: -0.9365361634186959, bias: 0.27375907892053664}
      inter_leg: {phi_t_st: 0.15386748101877568, phi_il: 0.43645172028305274, phi_k_st: 0.06557300122399354, phi_a_st: -0.07877285480309344, phi_a_sw: 0.2947790776685134, dphi_b: 0.0674171256897556, dphi_il: -0.04030880940373737, bias: -0.16403693071853648}
      stance_knee: {phi_k_st: 0.3729892310434297, dphi_k_st: 0.4242843878868994, bias: -0.03584001347572364}
      swing_knee: {phi_b: 0.21875082561281034, phi_il: 0.05769050550712184, phi_k_st: -0.12904730380198912, phi_k_sw: 0.25552207886809647, phi_a_st: 0.13354054781866076, dphi_t_st: 0.04345501346520008, dphi_il: 0.03904554204280183, dphi_k_sw: -0.13917057861749252, bias: 0.2335545142156654}
      stance_ankle: {phi_il: 0.15817660099230313, phi_k_st: 0.051073446551590886, phi_k_sw: -0.009148223814036259, phi_a_st: -0.4365966990893455, phi_a_sw: 0.42228188027360425, dphi_t_st: -0.06742898047255663, dphi_a_st: -0.5933005332500617, dphi_a_sw: -0.30257460674339126, DS: -0.03580582818746597, bias: 0.7117506679197729}
      swing_ankle: {phi_k_sw: 0.10365204452064647, phi_a_sw: -0.47029697737644904, dphi_t_st: -0.2026198472915071, dphi_a_st: 0.39868881820275054, dphi_a_sw: -0.29278272395415894, DS: 0.39027839986062524, bias: 0.648578577890416}

- generation: 4368
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.16276700479797604
    learning_rates: {upper_body: 0.9405540370427329, inter_leg: 0.6286171262744313, stance_knee: 1.1681398046034683, swing_knee: 0.5476965985840945, stance_ankle: 1.027800605842355, swing_ankle: 1.3481355937179107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3963953959052842, phi_t_st: 0.45719903312584026, phi_il: -0.42759731907759185, phi_k_st: -0.29548944578791925, phi_k_sw: -0.3490176009799732, phi_a_st: 0.2305683729610287, phi_a_sw: 0.6316051368280335, dphi_b: 2.2493872148285616, bias: 0.33441950426416794}
      inter_leg: {phi_t_st: -0.7446720508413568, phi_il: -1.723101814084199, phi_k_st: -0.3341632591522773, phi_a_st: 0.5474718833768731, phi_a_sw: 0.20589405158743387, dphi_b: 0.5266013161245381, dphi_il: -1.0293727102686618, bias: 0.9575934073724693}
      stance_knee: {phi_k_st: -3.088872859224518, dphi_k_st: -2.1402122577286873, bias: 3.1134306547109}
      swing_knee: {phi_b: -0.29370472259145713, phi_il: 0.19493739201075463, phi_k_st: 0.15881866239391756, phi_k_sw: -0.24294854880444158, phi_a_st: -0.2611786180381817, dphi_t_st: -0.250289174613587, dphi_il: -0.34448903104293627, dphi_k_sw: -0.5342888106049767, bias: -0.10919875567116653}
      stance_ankle: {phi_il: 0.4143872619050938, phi_k_st: 0.42085541630343043, phi_k_sw: -1.0962121807743523, phi_a_st: -2.612854099891549, phi_a_sw: 0.6190244456870402, dphi_t_st: 0.650036934610634, dphi_a_st: -0.6985044196283371, dphi_a_sw: 1.5647939620414457, DS: -0.5286109498077387, bias: 0.18342194149197122}
      swing_ankle: {phi_k_sw: -0.25686704311425135, phi_a_sw: -0.35765159945978503, dphi_t_st: 0.2937636539060793, dphi_a_st: -0.192800391027599, dphi_a_sw: -0.4172776591160603, DS: -0.33657987884196544, bias: 0.137942529044552}
    init:
      upper_body: {phi_b: -0.3855097947132334, phi_t_st: 0.23790884919193386, phi_il: -0.26622032386613675, phi_k_st: 0.16237176144190807, phi_k_sw: -0.06021598415956646, phi_a_st: -0.08351336653320857, phi_a_sw: -0.24954245885652365, dphi_b: -0.945035946154114, bias: 0.2694390516325404}
      inter_leg: {phi_t_st: 0.15545424908343133, phi_il: 0.43897380453945184, phi_k_st: 0.042011312617052335, phi_a_st: -0.05758692269889524, phi_a_sw: 0.29114684812429514, dphi_b: 0.06394091474535722, dphi_il: -0.0463472390414176, bias: -0.16909369452085654}
      stance_knee: {phi_k_st: 0.35960502608816663, dphi_k_st: 0.42478775711015654, bias: -0.029269552209586616}
      swing_knee: {phi_b: 0.2273435797732774, phi_il: 0.06421631326871534, phi_k_st: -0.13621245150837893, phi_k_sw: 0.2543016668587525, phi_a_st: 0.16194569446994317, dphi_t_st: 0.050666601946329055, dphi_il: 0.023398179077026602, dphi_k_sw: -0.1433327355148704, bias: 0.2288491336848254}
      stance_ankle: {phi_il: 0.15256957144405242, phi_k_st: 0.05432811741460579, phi_k_sw: -0.01124497765562954, phi_a_st: -0.42551839838353095, phi_a_sw: 0.44813664543892334, dphi_t_st: -0.0663831140928753, dphi_a_st: -0.5953876754924315, dphi_a_sw: -0.3085336847269972, DS: -0.016868466582339238, bias: 0.7198725167288823}
      swing_ankle: {phi_k_sw: 0.10123772877822275, phi_a_sw: -0.4619027816707181, dphi_t_st: -0.25516644642850966, dphi_a_st: 0.40227137702507043, dphi_a_sw: -0.32202317223185045, DS: 0.3939996262284662, bias: 0.6478510292349956}

- generation: 4369
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0972174730620036
    learning_rates: {upper_body: 0.9447976033547677, inter_leg: 0.6167930399418609, stance_knee: 1.1650577884525892, swing_knee: 0.5450192307578319, stance_ankle: 1.0357057015187723, swing_ankle: 1.3599498344043084}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3981716322391466, phi_t_st: 0.4549464240592664, phi_il: -0.4259825657248356, phi_k_st: -0.29215099075296347, phi_k_sw: -0.3292576759413599, phi_a_st: 0.23633866726503502, phi_a_sw: 0.6423859732372614, dphi_b: 2.2486557636458393, bias: 0.34720986541808524}
      inter_leg: {phi_t_st: -0.7483709135055996, phi_il: -1.7239816141453155, phi_k_st: -0.353719321173318, phi_a_st: 0.5476891223545459, phi_a_sw: 0.23546888993773374, dphi_b: 0.5555538095010003, dphi_il: -1.038979472794069, bias: 0.9630742676531829}
      stance_knee: {phi_k_st: -3.0870964473588973, dphi_k_st: -2.1520788040056082, bias: 3.1092695021084373}
      swing_knee: {phi_b: -0.3102021322262493, phi_il: 0.18702817158272667, phi_k_st: 0.14758071184721905, phi_k_sw: -0.26460155669858, phi_a_st: -0.260107380324127, dphi_t_st: -0.25401843758315806, dphi_il: -0.34112281088883306, dphi_k_sw: -0.5135257163975175, bias: -0.10108828966625338}
      stance_ankle: {phi_il: 0.37538585451580603, phi_k_st: 0.41530365314151163, phi_k_sw: -1.1074383828694698, phi_a_st: -2.6284188473291374, phi_a_sw: 0.6306847864976967, dphi_t_st: 0.6214127007205155, dphi_a_st: -0.6814762577070025, dphi_a_sw: 1.5698698805654718, DS: -0.5199829486545386, bias: 0.18954261858779176}
      swing_ankle: {phi_k_sw: -0.2746103186068809, phi_a_sw: -0.37346302165528256, dphi_t_st: 0.3123567797008802, dphi_a_st: -0.19415375105298613, dphi_a_sw: -0.4174493203939996, DS: -0.3176041919179247, bias: 0.10868915220521688}
    init:
      upper_body: {phi_b: -0.38229094263805985, phi_t_st: 0.23460495766940795, phi_il: -0.2695421167877073, phi_k_st: 0.1351353229906421, phi_k_sw: -0.058980662233678295, phi_a_st: -0.07880537753483036, phi_a_sw: -0.24946294748016198, dphi_b: -0.9307672384081564, bias: 0.27057828852023513}
      inter_leg: {phi_t_st: 0.14358851827549482, phi_il: 0.4389649365723408, phi_k_st: 0.03021710306966521, phi_a_st: -0.05484319242988438, phi_a_sw: 0.27298453770405057, dphi_b: 0.06692123838700213, dphi_il: -0.031678875709380015, bias: -0.16806331447097553}
      stance_knee: {phi_k_st: 0.3381751994273463, dphi_k_st: 0.4216261885637211, bias: -0.02171441440636399}
      swing_knee: {phi_b: 0.22266090651503764, phi_il: 0.06667394847884407, phi_k_st: -0.1413077338132066, phi_k_sw: 0.27264181432173784, phi_a_st: 0.16626831825358399, dphi_t_st: 0.04835353905318219, dphi_il: 0.03502678930122967, dphi_k_sw: -0.14698318062614074, bias: 0.22925253941450138}
      stance_ankle: {phi_il: 0.15461055782074581, phi_k_st: 0.044706082697266676, phi_k_sw: -0.022695020622077684, phi_a_st: -0.4217590943293876, phi_a_sw: 0.4421850991873313, dphi_t_st: -0.05080417690880973, dphi_a_st: -0.5936304838355723, dphi_a_sw: -0.3138042390373855, DS: -0.05379895950341037, bias: 0.7170236431360334}
      swing_ankle: {phi_k_sw: 0.10251928479534833, phi_a_sw: -0.46811770695257465, dphi_t_st: -0.21595647763274745, dphi_a_st: 0.38190302359771783, dphi_a_sw: -0.31854090588522094, DS: 0.38233383459850073, bias: 0.6724983161225784}

- generation: 4370
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13931443007507974
    learning_rates: {upper_body: 0.8946668555017947, inter_leg: 0.6261225772409432, stance_knee: 1.1837725968754937, swing_knee: 0.514204655777653, stance_ankle: 1.0114013077610586, swing_ankle: 1.3791506687569572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.39841126098146, phi_t_st: 0.4689094229269421, phi_il: -0.43440336377372163, phi_k_st: -0.3060500036908016, phi_k_sw: -0.33664185372632766, phi_a_st: 0.2335497433359754, phi_a_sw: 0.6444149884886416, dphi_b: 2.2647792234365114, bias: 0.3547981012447053}
      inter_leg: {phi_t_st: -0.7434276770292741, phi_il: -1.7106231696504843, phi_k_st: -0.35404260891097616, phi_a_st: 0.5401366272637871, phi_a_sw: 0.2062956413915908, dphi_b: 0.5248040371521863, dphi_il: -1.0540669451739673, bias: 0.9622496420522615}
      stance_knee: {phi_k_st: -3.079307151751639, dphi_k_st: -2.1318820957415388, bias: 3.122064174432133}
      swing_knee: {phi_b: -0.2837271762303278, phi_il: 0.1998920008178648, phi_k_st: 0.16649686627322785, phi_k_sw: -0.25802315923990155, phi_a_st: -0.26194034351717815, dphi_t_st: -0.23829200221123295, dphi_il: -0.3441251892653983, dphi_k_sw: -0.5568117207208262, bias: -0.09727702158095725}
      stance_ankle: {phi_il: 0.3860177523931379, phi_k_st: 0.4453149822820907, phi_k_sw: -1.0382952204219336, phi_a_st: -2.6294743758502355, phi_a_sw: 0.6283535144674516, dphi_t_st: 0.6181094047622623, dphi_a_st: -0.7018479453557511, dphi_a_sw: 1.556267364283541, DS: -0.5558123999484922, bias: 0.18807880435002963}
      swing_ankle: {phi_k_sw: -0.2326792669913856, phi_a_sw: -0.3728753432393158, dphi_t_st: 0.2875191149620808, dphi_a_sw: -0.41851341002046566, DS: -0.3441658448054355, bias: 0.11846451292033781}
    init:
      upper_body: {phi_b: -0.3839949011600846, phi_t_st: 0.21557374055665732, phi_il: -0.2490710447868707, phi_k_st: 0.09945368010005327, phi_k_sw: -0.047640190085729915, phi_a_st: -0.059414965047838275, phi_a_sw: -0.2570731558289916, dphi_b: -0.8981346035780684, bias: 0.2595629869678729}
      inter_leg: {phi_t_st: 0.14055426625720788, phi_il: 0.45165196609004865, phi_k_st: 0.06850642322197965, phi_a_st: -0.07911215307342882, phi_a_sw: 0.2751378463478623, dphi_b: 0.0696574100593108, dphi_il: -0.043705382916347735, bias: -0.16446909705017906}
      stance_knee: {phi_k_st: 0.3706718807301788, dphi_k_st: 0.4176237714978773, bias: -0.032401075432567525}
      swing_knee: {phi_b: 0.22120070302100436, phi_il: 0.06542462955953517, phi_k_st: -0.1090440280047316, phi_k_sw: 0.26606915176921475, phi_a_st: 0.13665630896414965, dphi_t_st: 0.051724057828453296, dphi_il: 0.04101935894781285, dphi_k_sw: -0.16843682409623786, bias: 0.2455767401408115}
      stance_ankle: {phi_il: 0.161973420997173, phi_k_st: 0.05642769436256048, phi_k_sw: -0.022509559267574964, phi_a_st: -0.43792452084887734, phi_a_sw: 0.42415824296370014, dphi_t_st: -0.07012113048417562, dphi_a_st: -0.5989638056441632, dphi_a_sw: -0.3182356744732853, DS: -0.052048574798068625, bias: 0.7151003724933451}
      swing_ankle: {phi_k_sw: 0.09593103729953341, phi_a_sw: -0.44353454622260813, dphi_t_st: -0.19026720410627124, dphi_a_sw: -0.27984589204357296, DS: 0.4015483462878522, bias: 0.6654680537106527}

- generation: 4371
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13931443007507974
    learning_rates: {upper_body: 0.8946668555017947, inter_leg: 0.6261225772409432, stance_knee: 1.1837725968754937, swing_knee: 0.514204655777653, stance_ankle: 1.0114013077610586, swing_ankle: 1.3791506687569572}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.39841126098146, phi_t_st: 0.4689094229269421, phi_il: -0.43440336377372163, phi_k_st: -0.3060500036908016, phi_k_sw: -0.33664185372632766, phi_a_st: 0.2335497433359754, phi_a_sw: 0.6444149884886416, dphi_b: 2.2647792234365114, bias: 0.3547981012447053}
      inter_leg: {phi_t_st: -0.7434276770292741, phi_il: -1.7106231696504843, phi_k_st: -0.35404260891097616, phi_a_st: 0.5401366272637871, phi_a_sw: 0.2062956413915908, dphi_b: 0.5248040371521863, dphi_il: -1.0540669451739673, bias: 0.9622496420522615}
      stance_knee: {phi_k_st: -3.079307151751639, dphi_k_st: -2.1318820957415388, bias: 3.122064174432133}
      swing_knee: {phi_b: -0.2837271762303278, phi_il: 0.1998920008178648, phi_k_st: 0.16649686627322785, phi_k_sw: -0.25802315923990155, phi_a_st: -0.26194034351717815, dphi_t_st: -0.23829200221123295, dphi_il: -0.3441251892653983, dphi_k_sw: -0.5568117207208262, bias: -0.09727702158095725}
      stance_ankle: {phi_il: 0.3860177523931379, phi_k_st: 0.4453149822820907, phi_k_sw: -1.0382952204219336, phi_a_st: -2.6294743758502355, phi_a_sw: 0.6283535144674516, dphi_t_st: 0.6181094047622623, dphi_a_st: -0.7018479453557511, dphi_a_sw: 1.556267364283541, DS: -0.5558123999484922, bias: 0.18807880435002963}
      swing_ankle: {phi_k_sw: -0.2326792669913856, phi_a_sw: -0.3728753432393158, dphi_t_st: 0.2875191149620808, dphi_a_sw: -0.41851341002046566, DS: -0.3441658448054355, bias: 0.11846451292033781}
    init:
      upper_body: {phi_b: -0.3839949011600846, phi_t_st: 0.21557374055665732, phi_il: -0.2490710447868707, phi_k_st: 0.09945368010005327, phi_k_sw: -0.047640190085729915, phi_a_st: -0.059414965047838275, phi_a_sw: -0.2570731558289916, dphi_b: -0.8981346035780684, bias: 0.2595629869678729}
      inter_leg: {phi_t_st: 0.14055426625720788, phi_il: 0.45165196609004865, phi_k_st: 0.06850642322197965, phi_a_st: -0.07911215307342882, phi_a_sw: 0.2751378463478623, dphi_b: 0.0696574100593108, dphi_il: -0.043705382916347735, bias: -0.16446909705017906}
      stance_knee: {phi_k_st: 0.3706718807301788, dphi_k_st: 0.4176237714978773, bias: -0.032401075432567525}
      swing_knee: {phi_b: 0.22120070302100436, phi_il: 0.06542462955953517, phi_k_st: -0.1090440280047316, phi_k_sw: 0.26606915176921475, phi_a_st: 0.13665630896414965, dphi_t_st: 0.051724057828453296, dphi_il: 0.04101935894781285, dphi_k_sw: -0.16843682409623786, bias: 0.2455767401408115}
      stance_ankle: {phi_il: 0.161973420997173, phi_k_st: 0.05642769436256048, phi_k_sw: -0.022509559267574964, phi_a_st: -0.43792452084887734, phi_a_sw: 0.42415824296370014, dphi_t_st: -0.07012113048417562, dphi_a_st: -0.5989638056441632, dphi_a_sw: -0.3182356744732853, DS: -0.052048574798068625, bias: 0.7151003724933451}
      swing_ankle: {phi_k_sw: 0.09593103729953341, phi_a_sw: -0.44353454622260813, dphi_t_st: -0.19026720410627124, dphi_a_sw: -0.27984589204357296, DS: 0.4015483462878522, bias: 0.6654680537106527}

- generation: 4372
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08804055368580956
    learning_rates: {upper_body: 0.9020656991346983, inter_leg: 0.6146426784161628, stance_knee: 1.1845764577620532, swing_knee: 0.5047314868184439, stance_ankle: 1.0032515895419876, swing_ankle: 1.3716394767715032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.400831182474415, phi_t_st: 0.4661539836559186, phi_il: -0.44068470200607784, phi_k_st: -0.30734495215496616, phi_k_sw: -0.34564023481336037, phi_a_st: 0.23673202369815363, phi_a_sw: 0.5813569159818655, dphi_b: 2.264687098327336, bias: 0.34897381769175917}
      inter_leg: {phi_t_st: -0.7455623941792037, phi_il: -1.706920029857513, phi_k_st: -0.3529771214148108, phi_a_st: 0.5370560701005085, phi_a_sw: 0.20521627740588583, dphi_b: 0.5214307617749128, dphi_il: -1.0607584198240108, bias: 0.9610309067922072}
      stance_knee: {phi_k_st: -3.0773096366529202, dphi_k_st: -2.1356714732141775, bias: 3.1046363108392794}
      swing_knee: {phi_b: -0.28237571555176194, phi_il: 0.196417639875552, phi_k_st: 0.16698965726998607, phi_k_sw: -0.25608802235953537, phi_a_st: -0.26616544544232945, dphi_t_st: -0.23520940101377702, dphi_il: -0.34256116770177014, dphi_k_sw: -0.5616422832973598, bias: -0.10374740503304682}
      stance_ankle: {phi_il: 0.3868095844597752, phi_k_st: 0.41496264768882973, phi_k_sw: -1.0404586458902345, phi_a_st: -2.653009628966874, phi_a_sw: 0.6266442925317626, dphi_t_st: 0.6099474314031231, dphi_a_st: -0.7386546868714745, dphi_a_sw: 1.5578271610160246, DS: -0.5557634032061872, bias: 0.21798188000469065}
      swing_ankle: {phi_k_sw: -0.22343734658751702, phi_a_sw: -0.37395442611886776, dphi_t_st: 0.2940857489509749, dphi_a_sw: -0.40198240322252693, DS: -0.33628693974063883, bias: 0.1490847682195632}
    init:
      upper_body: {phi_b: -0.3913004716105492, phi_t_st: 0.21675258063262287, phi_il: -0.24621489184551557, phi_k_st: 0.10206140512451177, phi_k_sw: -0.04495524141230487, phi_a_st: -0.06063279949792676, phi_a_sw: -0.2645787077852252, dphi_b: -0.900244297241873, bias: 0.2587615622985144}
      inter_leg: {phi_t_st: 0.14343705941946214, phi_il: 0.45136827504558197, phi_k_st: 0.06478259292059294, phi_a_st: -0.0725075919223695, phi_a_sw: 0.28395094043705493, dphi_b: 0.06806573212047129, dphi_il: -0.05272541242499882, bias: -0.16105581299943772}
      stance_knee: {phi_k_st: 0.3717285123555804, dphi_k_st: 0.39583779204181163, bias: -0.0724346834943836}
      swing_knee: {phi_b: 0.22099997490228548, phi_il: 0.05901703736720412, phi_k_st: -0.14964383199962164, phi_k_sw: 0.26450512989569375, phi_a_st: 0.12497439707507521, dphi_t_st: 0.04972276978146512, dphi_il: 0.040502930503574425, dphi_k_sw: -0.16866221955452992, bias: 0.23507078492207847}
      stance_ankle: {phi_il: 0.16126253562075762, phi_k_st: 0.06292918856049765, phi_k_sw: -0.024260232175002873, phi_a_st: -0.4193010257589761, phi_a_sw: 0.4248201681041799, dphi_t_st: -0.06533461109613471, dphi_a_st: -0.6211576949473597, dphi_a_sw: -0.3198454342610774, DS: -0.04955800248102229, bias: 0.6599042787270968}
      swing_ankle: {phi_k_sw: 0.09390767842342715, phi_a_sw: -0.4445372484423146, dphi_t_st: -0.1932768783811703, dphi_a_sw: -0.2803517007347253, DS: 0.36206795704694217, bias: 0.6580954842722021}

- generation: 4373
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0775736728023786
    learning_rates: {upper_body: 0.8944181817976351, inter_leg: 0.6154539520782367, stance_knee: 1.1920251633781942, swing_knee: 0.5062765155732735, stance_ankle: 1.0003977220960747, swing_ankle: 1.3831388015502737}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3909040013834844, phi_t_st: 0.4649340307025338, phi_il: -0.43643054822764005, phi_k_st: -0.28558849036221706, phi_k_sw: -0.3412570784352999, phi_a_st: 0.2300654007900128, phi_a_sw: 0.6465837739244997, dphi_b: 2.2697839212715896, bias: 0.3562684810437959}
      inter_leg: {phi_t_st: -0.7496409384636843, phi_il: -1.707856334036598, phi_k_st: -0.35170365201194687, phi_a_st: 0.5416060976872951, phi_a_sw: 0.21038692195052422, dphi_b: 0.521427841150325, dphi_il: -1.059552616831746, bias: 0.9617822411614496}
      stance_knee: {phi_k_st: -3.0752080228361414, dphi_k_st: -2.131770026173491, bias: 3.1031357829825903}
      swing_knee: {phi_b: -0.2829240461408535, phi_il: 0.19853508279252713, phi_k_st: 0.1619042201566159, phi_k_sw: -0.25950740510396453, phi_a_st: -0.25877994239212515, dphi_t_st: -0.23957533221118724, dphi_il: -0.3418456559445614, dphi_k_sw: -0.5635821881494248, bias: -0.1080894154280762}
      stance_ankle: {phi_il: 0.3796684177799923, phi_k_st: 0.41743244351427383, phi_k_sw: -1.0429610735608572, phi_a_st: -2.6354864709906143, phi_a_sw: 0.630568984337714, dphi_t_st: 0.6019909769990367, dphi_a_st: -0.7056348300368694, dphi_a_sw: 1.5618115589570452, DS: -0.5556781741115678, bias: 0.2259161745228876}
      swing_ankle: {phi_k_sw: -0.2313583019671247, phi_a_sw: -0.37609527324447195, dphi_t_st: 0.30511422700959234, dphi_a_sw: -0.4358426225614827, DS: -0.3447590144617681, bias: 0.10779260000046759}
    init:
      upper_body: {phi_b: -0.38278228938362846, phi_t_st: 0.21308926877971024, phi_il: -0.2544188023953951, phi_k_st: 0.10622909206505125, phi_k_sw: -0.04172876322471849, phi_a_st: -0.05738203132310036, phi_a_sw: -0.25876767313696003, dphi_b: -0.897976796131237, bias: 0.25854839123960427}
      inter_leg: {phi_t_st: 0.14108800621686052, phi_il: 0.4526409994877403, phi_k_st: 0.06601406661641149, phi_a_st: -0.07823174239860992, phi_a_sw: 0.2836186690782269, dphi_b: 0.07590203585415134, dphi_il: -0.05311499463856872, bias: -0.1569400907787318}
      stance_knee: {phi_k_st: 0.38051237521524095, dphi_k_st: 0.416114195708365, bias: -0.07411607872848858}
      swing_knee: {phi_b: 0.22284989279492423, phi_il: 0.061636442910359086, phi_k_st: -0.14744522936270807, phi_k_sw: 0.2663208430373901, phi_a_st: 0.13854952613554075, dphi_t_st: 0.0514970752522584, dphi_il: 0.043250481088844286, dphi_k_sw: -0.175286814694896, bias: 0.23132411616848444}
      stance_ankle: {phi_il: 0.1707770313196707, phi_k_st: 0.06116992583001307, phi_k_sw: -0.01996995239151904, phi_a_st: -0.4230631168199502, phi_a_sw: 0.4296886666526947, dphi_t_st: -0.06404470116818123, dphi_a_st: -0.5945545593378072, dphi_a_sw: -0.31088092710904686, DS: -0.05236210003902099, bias: 0.655289994602497}
      swing_ankle: {phi_k_sw: 0.10425079158184455, phi_a_sw: -0.45189364902529344, dphi_t_st: -0.18173251491690734, dphi_a_sw: -0.3091522111773554, DS: 0.36095686534900184, bias: 0.654624594004131}

- generation: 4374
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.06058813775909022
    learning_rates: {upper_body: 0.8933474932081333, inter_leg: 0.6127347255473932, stance_knee: 1.1638784793008692, swing_knee: 0.5137423669858135, stance_ankle: 1.0168878682001246, swing_ankle: 1.3475715008092024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4096862537671968, phi_t_st: 0.45686964882041214, phi_il: -0.436677721826608, phi_k_st: -0.2872077195155379, phi_k_sw: -0.2882824033762374, phi_a_st: 0.2177872904677124, phi_a_sw: 0.5916391539449404, dphi_b: 2.249050301793099, bias: 0.3297538822127874}
      inter_leg: {phi_t_st: -0.7439438623045527, phi_il: -1.7088549937283752, phi_k_st: -0.3573816595389431, phi_a_st: 0.5409147266826074, phi_a_sw: 0.19526558444142827, dphi_b: 0.5308715143329089, dphi_il: -1.0407967764038302, bias: 0.9674832140276848}
      stance_knee: {phi_k_st: -3.076780935856348, dphi_k_st: -2.137930673074902, bias: 3.0943507424839622}
      swing_knee: {phi_b: -0.2782880812000007, phi_il: 0.19608789211993422, phi_k_st: 0.17420170600139445, phi_k_sw: -0.25431329513398876, phi_a_st: -0.25642552620693276, dphi_t_st: -0.2341702800302698, dphi_il: -0.3396293874247575, dphi_k_sw: -0.5533796993980155, bias: -0.10062993457436878}
      stance_ankle: {phi_il: 0.3884896777095121, phi_k_st: 0.44913248272860423, phi_k_sw: -1.0187197028963697, phi_a_st: -2.6290646284871, phi_a_sw: 0.6283020885954451, dphi_t_st: 0.6287165119758547, dphi_a_st: -0.6991081719135424, dphi_a_sw: 1.5507770108987569, DS: -0.5371427035065558, bias: 0.16716063002340859}
      swing_ankle: {phi_k_sw: -0.23885732464807877, phi_a_sw: -0.3723940230310302, dphi_t_st: 0.29002625879735333, dphi_a_sw: -0.4325171198657533, DS: -0.35145445554611665, bias: 0.11797441073293216}
    init:
      upper_body: {phi_b: -0.39533145545332243, phi_t_st: 0.24802068352145212, phi_il: -0.25539766421942794, phi_k_st: 0.09634372819838877, phi_k_sw: -0.051065467016583786, phi_a_st: -0.06336822577026009, phi_a_sw: -0.2727211584558649, dphi_b: -0.9363862975797291, bias: 0.2727198432135049}
      inter_leg: {phi_t_st: 0.13455438420603166, phi_il: 0.4516845446677526, phi_k_st: 0.07135276904943633, phi_a_st: -0.0836617052238862, phi_a_sw: 0.29767690886074566, dphi_b: 0.07213757330484846, dphi_il: -0.026764593683060063, bias: -0.16784090130753887}
      stance_knee: {phi_k_st: 0.379568553578622, dphi_k_st: 0.41868062369436915, bias: -0.04383415572090185}
      swing_knee: {phi_b: 0.22443733416265116, phi_il: 0.06427031715414185, phi_k_st: -0.1113134151427582, phi_k_sw: 0.26268482919451797, phi_a_st: 0.16897097459221083, dphi_t_st: 0.04917503260706498, dphi_il: 0.0529061480397676, dphi_k_sw: -0.1745601741042885, bias: 0.22922517316070512}
      stance_ankle: {phi_il: 0.16638732942925877, phi_k_st: 0.04624485245280282, phi_k_sw: -0.020060707514081094, phi_a_st: -0.445142539775387, phi_a_sw: 0.4167322364102525, dphi_t_st: -0.07278862755716148, dphi_a_st: -0.5984674967230655, dphi_a_sw: -0.320207383224343, DS: -0.04865366357107132, bias: 0.7123836796054007}
      swing_ankle: {phi_k_sw: 0.08565315569644012, phi_a_sw: -0.4413065058575154, dphi_t_st: -0.19862991556825904, dphi_a_sw: -0.3246727024227954, DS: 0.39771034574386355, bias: 0.6605439080836569}

- generation: 4375
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.10866875810634774
    learning_rates: {upper_body: 0.8941235970055452, inter_leg: 0.6251198937515061, stance_knee: 1.1895257047581222, swing_knee: 0.4992495679306916, stance_ankle: 1.0095550549931724, swing_ankle: 1.3828052217243836}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.3859910137964153, phi_t_st: 0.46070781910119624, phi_il: -0.4300266468931068, phi_k_st: -0.2943147899841375, phi_k_sw: -0.3363694018582449, phi_a_st: 0.24014404824820432, phi_a_sw: 0.6417784316031034, dphi_b: 2.258582405824852, bias: 0.3514582791451811}
      inter_leg: {phi_t_st: -0.7532987227219295, phi_il: -1.7061079854130534, phi_k_st: -0.3476837697622799, phi_a_st: 0.5467612384829863, phi_a_sw: 0.2130022098334077, dphi_b: 0.5218969490316895, dphi_il: -1.0558659217295383, bias: 0.9532679819889908}
      stance_knee: {phi_k_st: -3.0747059493435533, dphi_k_st: -2.128019535184625, bias: 3.109521487949727}
      swing_knee: {phi_b: -0.2798447556566438, phi_il: 0.1999379525909826, phi_k_st: 0.16113495578881323, phi_k_sw: -0.2570605258930149, phi_a_st: -0.25150140768719853, dphi_t_st: -0.24128080682282446, dphi_il: -0.34458228711251876, dphi_k_sw: -0.5620548684337258, bias: -0.11152984524320973}
      stance_ankle: {phi_il: 0.3848216472368948, phi_k_st: 0.4260269364069935, phi_k_sw: -1.0344224003821831, phi_a_st: -2.6189763677214173, phi_a_sw: 0.6291543403946487, dphi_t_st: 0.5986207803735843, dphi_a_st: -0.7112855824789747, dphi_a_sw: 1.5649096535036149, DS: -0.5407574243686368, bias: 0.2261708097226949}
      swing_ankle: {phi_k_sw: -0.20820741380388125, phi_a_sw: -0.3847666584227819, dphi_t_st: 0.31188484383142184, dphi_a_sw: -0.4290146602882972, DS: -0.3367244497267021, bias: 0.103385905372051}
    init:
      upper_body: {phi_b: -0.37343250111082504, phi_t_st: 0.214389452361665, phi_il: -0.2509307516771265, phi_k_st: 0.09883456986421761, phi_k_sw: -0.03984256655505794, phi_a_st: -0.06369242679442062, phi_a_sw: -0.26331180688157535, dphi_b: -0.8898729205406103, bias: 0.24877650718202393}
      inter_leg: {phi_t_st: 0.13412908314489166, phi_il: 0.45127700233471474, phi_k_st: 0.06285043468474195, phi_a_st: -0.07721386604953513, phi_a_sw: 0.28591512519450224, dphi_b: 0.0781714950142641, dphi_il: -0.05219784025608345, bias: -0.15508285644418682}
      stance_knee: {phi_k_st: 0.37148578079000855, dphi_k_st: 0.41050005073650153, bias: -0.05924254412802139}
      swing_knee: {phi_b: 0.22455711742174736, phi_il: 0.05887182274859122, phi_k_st: -0.1480990460445546, phi_k_sw: 0.2651469771944248, phi_a_st: 0.1362854390696172, dphi_t_st: 0.043617405598609514, dphi_il: 0.04037166467936121, dphi_k_sw: -0.17997061319944396, bias: 0.2304100313381706}
      stance_ankle: {phi_il: 0.16817207602593204, phi_k_st: 0.06562322130024177, phi_k_sw: -0.02054196908629905, phi_a_st: -0.41951041981665754, phi_a_sw: 0.4359605317001024, dphi_t_st: -0.06661030936984734, dphi_a_st: -0.5979026488004922, dphi_a_sw: -0.31922317903144753, DS: -0.054577356033720666, bias: 0.645818815604982}
      swing_ankle: {phi_k_sw: 0.11380265839154581, phi_a_sw: -0.46361238710481756, dphi_t_st: -0.17536655962617437, dphi_a_sw: -0.3261818439234063, DS: 0.36133736221866003, bias: 0.6632332372060612}

- generation: 4376
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.06058813775909022
    learning_rates: {upper_body: 0.8957805554797945, inter_leg: 0.6138443432529891, stance_knee: 1.177402885094149, swing_knee: 0.5529320871287714, stance_ankle: 1.0160199476988396, swing_ankle: 1.3484318468645107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4096862537671968, phi_t_st: 0.45686964882041214, phi_il: -0.44788830286419995, phi_k_st: -0.2872077195155379, phi_k_sw: -0.3753175014540475, phi_a_st: 0.2177872904677124, phi_a_sw: 0.5916391539449404, dphi_b: 2.249050301793099, bias: 0.3297538822127874}
      inter_leg: {phi_t_st: -0.7411744675493251, phi_il: -1.7088549937283752, phi_k_st: -0.3573816595389431, phi_a_st: 0.5420463068366037, phi_a_sw: 0.19844543316248547, dphi_b: 0.5421116270212949, dphi_il: -1.0474898873194194, bias: 0.9674832140276848}
      stance_knee: {phi_k_st: -3.076780935856348, dphi_k_st: -2.132699917941303, bias: 3.1367208786360563}
      swing_knee: {phi_b: -0.2782880812000007, phi_il: 0.18920745656255494, phi_k_st: 0.16012201219079514, phi_k_sw: -0.25431329513398876, phi_a_st: -0.2545675790651452, dphi_t_st: -0.2262699813378114, dphi_il: -0.3396293874247575, dphi_k_sw: -0.5640961954234593, bias: -0.10394862288642705}
      stance_ankle: {phi_il: 0.3930193041573724, phi_k_st: 0.4405539436118131, phi_k_sw: -1.0341285731082652, phi_a_st: -2.6290646284871, phi_a_sw: 0.6283020885954451, dphi_t_st: 0.6287165119758547, dphi_a_st: -0.6991081719135424, dphi_a_sw: 1.5507770108987569, DS: -0.5371427035065558, bias: 0.1808348663648452}
      swing_ankle: {phi_k_sw: -0.28184342916108013, phi_a_sw: -0.3723940230310302, dphi_t_st: 0.29002625879735333, dphi_a_sw: -0.4190651524479836, DS: -0.35145445554611665, bias: 0.11797441073293216}
    init:
      upper_body: {phi_b: -0.39533145545332243, phi_t_st: 0.24802068352145212, phi_il: -0.236203951008418, phi_k_st: 0.09634372819838877, phi_k_sw: -0.051157735205319424, phi_a_st: -0.06336822577026009, phi_a_sw: -0.2727211584558649, dphi_b: -0.9363862975797291, bias: 0.2727198432135049}
      inter_leg: {phi_t_st: 0.14028796464895993, phi_il: 0.4516845446677526, phi_k_st: 0.07135276904943633, phi_a_st: -0.07322641147616722, phi_a_sw: 0.30138414334497965, dphi_b: 0.07658811089440785, dphi_il: -0.02899259371443422, bias: -0.16784090130753887}
      stance_knee: {phi_k_st: 0.379568553578622, dphi_k_st: 0.4231209138877929, bias: -0.02108486519905465}
      swing_knee: {phi_b: 0.22443733416265116, phi_il: 0.06188996937101331, phi_k_st: -0.10358575513036336, phi_k_sw: 0.26268482919451797, phi_a_st: 0.1583270299555212, dphi_t_st: 0.055178883583350304, dphi_il: 0.0529061480397676, dphi_k_sw: -0.16886038808256248, bias: 0.2431557986333826}
      stance_ankle: {phi_il: 0.17450232398608384, phi_k_st: 0.05510476310612682, phi_k_sw: -0.020071429222989042, phi_a_st: -0.445142539775387, phi_a_sw: 0.4167322364102525, dphi_t_st: -0.07278862755716148, dphi_a_st: -0.5984674967230655, dphi_a_sw: -0.320207383224343, DS: -0.04865366357107132, bias: 0.7287989902289195}
      swing_ankle: {phi_k_sw: 0.07231781807261536, phi_a_sw: -0.4413065058575154, dphi_t_st: -0.19862991556825904, dphi_a_sw: -0.29262914823611164, DS: 0.39771034574386355, bias: 0.6605439080836569}

- generation: 4377
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.22053075649631007
    learning_rates: {upper_body: 0.9194816837618573, inter_leg: 0.6344603337011421, stance_knee: 1.2016233811920956, swing_knee: 0.5257906562835372, stance_ankle: 1.0258218323945694, swing_ankle: 1.3830130490407941}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 1.4232038695594802, phi_t_st: 0.47194440839875584, phi_il: -0.4577880685363787, phi_k_st: -0.29190586236183946, phi_k_sw: -0.33704291662908503, phi_a_st: 0.2320899849844748, phi_a_sw: 0.6399304128801708, dphi_b: 2.283403530961725, bias: 0.3330246245977468}
      inter_leg: {phi_t_st: -0.7479795712434172, phi_il: -1.7187243437600783, phi_k_st: -0.3480858070253607, phi_a_st: 0.5394136821443076, phi_a_sw: 0.206459929341773, dphi_b: 0.5169091187549241, dphi_il: -1.0241815682269308, bias: 0.9561254081440962}
      stance_knee: {phi_k_st: -3.0754023523770364, dphi_k_st: -2.1264066024520463, bias: 3.1037675640201647}
      swing_knee: {phi_b: -0.2940930592145923, phi_il: 0.19810590929709515, phi_k_st: 0.16270377915570297, phi_k_sw: -0.2608563424516622, phi_a_st: -0.260712139949792, dphi_t_st: -0.2395182110875209, dphi_il: -0.34940633901566587, dphi_k_sw: -0.5599898429385294, bias: -0.0954469200303121}
      stance_ankle: {phi_k_st: 0.47212580482935024, phi_k_sw: -1.0356539445853445, phi_a_st: -2.663260100793416, phi_a_sw: 0.6331635249338099, dphi_t_st: 0.6460590280480182, dphi_a_st: -0.7140397917780464, dphi_a_sw: 1.5638723895607354, DS: -0.5649796549996476, bias: 0.23363254944227987}
      swing_ankle: {phi_k_sw: -0.23924219168131125, phi_a_sw: -0.3534850085777953, dphi_t_st: 0.26990054456287205, dphi_a_st: -0.23765595546684468, dphi_a_sw: -0.4374482911404393, DS: -0.3374338499494251, bias: 0.12010215318375685}
    init:
      upper_body: {phi_b: -0.4112075474278372, phi_t_st: 0.21117909559381173, phi_il: -0.2523790693290922, phi_k_st: 0.09423398587391532, phi_k_sw: -0.04855210056875491, phi_a_st: -0.06495581812366114, phi_a_sw: -0.2516110319904702, dphi_b: -0.8988960099943748, bias: 0.2741174436667696}
      inter_leg: {phi_t_st: 0.13456525630925537, phi_il: 0.4399519389679522, phi_k_st: 0.06915858229024395, phi_a_st: -0.06933266738940888, phi_a_sw: 0.2788802276230454, dphi_b: 0.06676339551432717, dphi_il: -0.04523870641305065, bias: -0.1524858125933673}
      stance_knee: {phi_k_st: 0.384395378402465, dphi_k_st: 0.4303004258607865, bias: -0.09543160271531731}
      swing_knee: {phi_b: 0.22419638130093353, phi_il: 0.06898440334655255, phi_k_st: -0.11370860539945513, phi_k_sw: 0.2658502323572154, phi_a_st: 0.13526062192091934, dphi_t_st: 0.05535273388170013, dphi_il: 0.04053423678153002, dphi_k_sw: -0.1650595703669555, bias: 0.23039086616396343}
      stance_ankle: {phi_k_st: 0.06203197596599926, phi_k_sw: -0.0002713744078777242, phi_a_st: -0.42107597386365236, phi_a_sw: 0.4297135798976522, dphi_t_st: -0.09040002332797809, dphi_a_st: -0.5945734070745892, dphi_a_sw: -0.29597929479875557, DS: -0.05626184298688219, bias: 0.6626118485588619}
      swing_ankle: {phi_k_sw: 0.11000918173748683, phi_a_sw: -0.4237982385533139, dphi_t_st: -0.18819532952653142, dphi_a_st: 0.30708417346614947, dphi_a_sw: -0.35147968173902727, DS: 0.3860757282488023, bias: 0.6637751861786497}

