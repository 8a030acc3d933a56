# tournament candidates: the best of each of the stage's last generations
- generation: 450
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.878828333809136, inter_leg: 0.9930532554359259, stance_knee: 0.9985853342807993, swing_knee: 0.8037623631217011, stance_ankle: 1.096601638809353, swing_ankle: 1.002456687708336, hip_adduction: 0.929291577111671}
    pd_gains:
      upper_body: {kp: 36.93572831796086, kd: 1.0872194291795023}
      inter_leg: {kp: 28.09083255591644, kd: 0.2857192068717885}
      stance_knee: {kp: 39.57863264729069, kd: 1.1897854584629282}
      swing_knee: {kp: 2.7467333301443477, kd: 0.06668989343634638}
      stance_ankle: {kp: 34.49251493041504, kd: 0.3847712897054152}
      swing_ankle: {kp: 6.841108437877584, kd: 0.3992539248915629}
      hip_adduction: {kp: 15.424088998655796, kd: 1.1004751757977185}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09320322859684442, phi_a_st: -0.3342340366304699, dphi_b: -0.04830343913600091, dphi_k_st: 0.07639559948279132, dphi_k_sw: -0.019447681379057065, dphi_a_st: 0.03783505661793492, bias: -0.4789779949877907}
      inter_leg: {phi_t_st: 0.03952118469583857, phi_il: 0.03546023859234395, phi_k_st: 0.05438408039595142, phi_k_sw: -0.18241929746876012, phi_a_st: 0.06573543994870774, dphi_il: -0.2596894282028414, bias: 0.5435934824199281}
      stance_knee: {phi_k_st: -0.08020869138164172, dphi_k_st: 0.19539902498766562, bias: 0.055528614723050596}
      swing_knee: {phi_k_sw: 0.14289401074802843, dphi_k_sw: 0.008236783276492559, bias: -0.16533602579388396}
      stance_ankle: {phi_b: -0.04671287183740276, phi_k_st: 0.004383635257981313, phi_a_st: 0.10447410535829474, phi_a_sw: 0.11963174890864642, dphi_t_st: -0.07286677859482088, dphi_il: -0.005574768270242865, dphi_k_st: -0.014296303894198246, dphi_a_st: -0.020642981076192012, dphi_a_sw: 0.027089097438618554, bias: -0.6076761453589016}
      swing_ankle: {phi_a_sw: -0.0007368269421432058, dphi_a_sw: -0.09178786225793174, bias: 0.053459260901794925}
      hip_adduction: {phi_a_st: 0.1310716416004522, dphi_a_st: -0.015468698908920952, phi_roll: 0.0646371127998271, phi_yaw: -0.08452311918241102, phi_add: 0.16394154790058516, dphi_roll: 0.21080140934326885, dphi_yaw: 0.0365061629223241, dphi_add: -0.026489161508193443, bias: 0.20434331672828415}

- generation: 451
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8851490647769238, inter_leg: 1.0079184389657538, stance_knee: 0.9969022776959513, swing_knee: 0.795726944350391, stance_ankle: 1.0930214849449769, swing_ankle: 1.0659816485727451, hip_adduction: 0.8896603234651927}
    pd_gains:
      upper_body: {kp: 36.926909415035695, kd: 1.0607814155149884}
      inter_leg: {kp: 28.094320140388284, kd: 0.28463721996397995}
      stance_knee: {kp: 39.57066378980015, kd: 1.3258243376749645}
      swing_knee: {kp: 2.7501483162719054, kd: 0.0691926022695079}
      stance_ankle: {kp: 34.48483208899565, kd: 0.3697956373400225}
      swing_ankle: {kp: 6.844483381284766, kd: 0.406535902691991}
      hip_adduction: {kp: 15.419443077460084, kd: 1.0162468060298104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09343513509100898, phi_a_st: -0.3701511696864158, dphi_b: -0.05029317635140883, dphi_k_st: 0.08707889720152409, dphi_k_sw: -0.017269848619485398, dphi_a_st: 0.03963607690490186, bias: -0.47860917952446347}
      inter_leg: {phi_t_st: 0.04560759816695384, phi_il: 0.04131823852672403, phi_k_st: 0.045718125471724026, phi_k_sw: -0.16642845414446836, phi_a_st: 0.08474032379429432, dphi_il: -0.2834172836048753, bias: 0.5422787787106287}
      stance_knee: {phi_k_st: -0.07885085694227507, dphi_k_st: 0.2073811125416038, bias: 0.07451742127007084}
      swing_knee: {phi_k_sw: 0.1363565652865198, dphi_k_sw: 0.020243532261113306, bias: -0.18613240658900523}
      stance_ankle: {phi_b: -0.08354025668435493, phi_k_st: 0.0014365717112160732, phi_a_st: 0.11932690988092262, phi_a_sw: 0.11028115850019313, dphi_t_st: -0.05947464472768446, dphi_il: -0.02578076362684288, dphi_k_st: -0.01574517301109699, dphi_a_st: -0.015583681278903652, dphi_a_sw: 0.027443272342399374, bias: -0.6245837998171572}
      swing_ankle: {phi_a_sw: -0.005814411265025443, dphi_a_sw: -0.08586427897015679, bias: 0.03958825064716327}
      hip_adduction: {phi_a_st: 0.14895255035462956, dphi_a_st: -0.07696712384847328, phi_roll: 0.029431124520442678, phi_yaw: -0.10130916460323901, phi_add: 0.12453445018302495, dphi_roll: 0.2193281382134075, dphi_yaw: 0.0443274086526758, dphi_add: -0.018545972016821007, bias: 0.20151318157302567}

- generation: 452
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8826362453302019, inter_leg: 0.9979790809932415, stance_knee: 1.0009683813676504, swing_knee: 0.7825268020861932, stance_ankle: 1.0859934474838622, swing_ankle: 1.0081195636535234, hip_adduction: 0.9352422158392367}
    pd_gains:
      upper_body: {kp: 36.93913838669607, kd: 1.0780812157540645}
      inter_leg: {kp: 28.08170738682542, kd: 0.30541631243762246}
      stance_knee: {kp: 39.56172217622289, kd: 1.1425135747368687}
      swing_knee: {kp: 2.7374840271155825, kd: 0.06425923774615862}
      stance_ankle: {kp: 34.477326068677804, kd: 0.3910871691063928}
      swing_ankle: {kp: 6.852319547856176, kd: 0.37301954081211247}
      hip_adduction: {kp: 15.397959607559285, kd: 1.050405068626363}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07480576428962028, phi_a_st: -0.3502334939447241, dphi_b: -0.05024905800951854, dphi_k_st: 0.0846952030950655, dphi_k_sw: -0.00766154752683009, dphi_a_st: 0.041316779742994164, bias: -0.4807759203220889}
      inter_leg: {phi_t_st: 0.03263765379662538, phi_il: 0.05125324834903159, phi_k_st: 0.06906035913129464, phi_k_sw: -0.1756253351306551, phi_a_st: 0.08297338188698164, dphi_il: -0.264222069653416, bias: 0.49883318729353776}
      stance_knee: {phi_k_st: -0.07939783046318902, dphi_k_st: 0.21008000391725476, bias: 0.07066418959750229}
      swing_knee: {phi_k_sw: 0.12586348038662293, dphi_k_sw: 0.0266594191353617, bias: -0.16232946687370073}
      stance_ankle: {phi_b: -0.07284006563663324, phi_k_st: 0.014475147667220151, phi_a_st: 0.11511191622270811, phi_a_sw: 0.11527816694913966, dphi_t_st: -0.06895428292877866, dphi_il: -0.01879029624042461, dphi_k_st: -0.019416174519143424, dphi_a_st: -0.012463764140612198, dphi_a_sw: 0.02971824069435522, bias: -0.6191723285528496}
      swing_ankle: {phi_a_sw: -0.021909052327220926, dphi_a_sw: -0.0878701553804761, bias: 0.03893352235118445}
      hip_adduction: {phi_a_st: 0.13544038192614552, dphi_a_st: -0.010542449860018847, phi_roll: 0.06727281289667093, phi_yaw: -0.10553953660075012, phi_add: 0.10121226032316265, dphi_roll: 0.21588832057386195, dphi_yaw: 0.0465460415372402, dphi_add: -0.13518411847250103, bias: 0.22849702174575345}

- generation: 453
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8790050413989344, inter_leg: 1.0052532928098779, stance_knee: 0.9973675688332684, swing_knee: 0.7939434279836929, stance_ankle: 1.082578038340425, swing_ankle: 1.059328041566196, hip_adduction: 0.9713576442320176}
    pd_gains:
      upper_body: {kp: 36.921882352388835, kd: 1.0521320947740636}
      inter_leg: {kp: 28.099548404301995, kd: 0.2788549764127463}
      stance_knee: {kp: 39.58051669312243, kd: 1.2874975269310753}
      swing_knee: {kp: 2.7403823544406327, kd: 0.06949351111499856}
      stance_ankle: {kp: 34.49672329862225, kd: 0.37373696066402257}
      swing_ankle: {kp: 6.854156879949668, kd: 0.40442644231025826}
      hip_adduction: {kp: 15.422377102975064, kd: 1.0690431470584567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10116369904020389, phi_a_st: -0.38163413169742466, dphi_b: -0.0607622923901011, dphi_k_st: 0.09348881974508126, dphi_k_sw: -0.008901587721121488, dphi_a_st: 0.04501306419981163, bias: -0.48424026839266854}
      inter_leg: {phi_t_st: 0.04560272818770642, phi_il: 0.041604471323813605, phi_k_st: 0.048629872070970144, phi_k_sw: -0.16702524124989246, phi_a_st: 0.05888280222458142, dphi_il: -0.2844637393370357, bias: 0.5420097708406874}
      stance_knee: {phi_k_st: -0.043471728684927616, dphi_k_st: 0.2081375693865891, bias: 0.049979859600801035}
      swing_knee: {phi_k_sw: 0.13348049394731043, dphi_k_sw: 0.022232313282794246, bias: -0.18222411091266333}
      stance_ankle: {phi_b: -0.07256338822241881, phi_k_st: 0.009010220025925714, phi_a_st: 0.11013893592221592, phi_a_sw: 0.13696123672678828, dphi_t_st: -0.06380589365264468, dphi_il: -0.007794350286845474, dphi_k_st: -0.042622878543273325, dphi_a_st: -0.031711479620754136, dphi_a_sw: 0.029018909327275095, bias: -0.6296519511878107}
      swing_ankle: {phi_a_sw: 0.01832706226330265, dphi_a_sw: -0.07957530354291524, bias: 0.05538629478029137}
      hip_adduction: {phi_a_st: 0.14980211101194396, dphi_a_st: -0.07710061824661259, phi_roll: 0.05337552315024928, phi_yaw: -0.10090243970920051, phi_add: 0.12751934822708846, dphi_roll: 0.21911740435861193, dphi_yaw: 0.04534371284251655, dphi_add: -0.007890365102663367, bias: 0.1963190307047167}

- generation: 454
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8790050413989344, inter_leg: 1.0052532928098779, stance_knee: 1.000112171911258, swing_knee: 0.7979648044401202, stance_ankle: 1.082578038340425, swing_ankle: 1.068948682836973, hip_adduction: 0.9208877575608472}
    pd_gains:
      upper_body: {kp: 36.921882352388835, kd: 1.0600497898554813}
      inter_leg: {kp: 28.099548404301995, kd: 0.2693075085777573}
      stance_knee: {kp: 39.57973133195308, kd: 1.2966939436292564}
      swing_knee: {kp: 2.7403823544406327, kd: 0.06816135386292294}
      stance_ankle: {kp: 34.4782606228115, kd: 0.37373696066402257}
      swing_ankle: {kp: 6.854156879949668, kd: 0.40442644231025826}
      hip_adduction: {kp: 15.422377102975064, kd: 1.0196804986547714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10116369904020389, phi_a_st: -0.38163413169742466, dphi_b: -0.0607622923901011, dphi_k_st: 0.09348881974508126, dphi_k_sw: -0.012798686915294705, dphi_a_st: 0.03838321835932033, bias: -0.48424026839266854}
      inter_leg: {phi_t_st: 0.04560272818770642, phi_il: 0.04404225130637579, phi_k_st: 0.048629872070970144, phi_k_sw: -0.1578510438010022, phi_a_st: 0.05709321364831774, dphi_il: -0.2839185457977329, bias: 0.5393478380461113}
      stance_knee: {phi_k_st: -0.049015491476659186, dphi_k_st: 0.2081375693865891, bias: 0.06461909080174648}
      swing_knee: {phi_k_sw: 0.13348049394731043, dphi_k_sw: 0.02544323815809226, bias: -0.18222411091266333}
      stance_ankle: {phi_b: -0.07256338822241881, phi_k_st: -0.0028427993688514837, phi_a_st: 0.12440456809084459, phi_a_sw: 0.13951243152467405, dphi_t_st: -0.05004880249821837, dphi_il: -0.001510353966242787, dphi_k_st: 0.014323963515448259, dphi_a_st: -0.03149695238963209, dphi_a_sw: 0.029018909327275095, bias: -0.6291757047999723}
      swing_ankle: {phi_a_sw: 0.017718889870249353, dphi_a_sw: -0.07617321419568979, bias: 0.05538629478029137}
      hip_adduction: {phi_a_st: 0.14980211101194396, dphi_a_st: -0.07710061824661259, phi_roll: 0.05337552315024928, phi_yaw: -0.10049939991412268, phi_add: 0.13194622846803178, dphi_roll: 0.22171992491497636, dphi_yaw: 0.05522496622527245, dphi_add: -0.007890365102663367, bias: 0.191775451883891}

- generation: 455
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8532771824367951, inter_leg: 0.996994405745345, stance_knee: 0.9850879601135722, swing_knee: 0.7824151717664608, stance_ankle: 1.0917061864365991, swing_ankle: 1.0625637191212767, hip_adduction: 0.9517733604709901}
    pd_gains:
      upper_body: {kp: 36.92694422554648, kd: 1.0506512909275487}
      inter_leg: {kp: 28.10802700060994, kd: 0.30794367573261333}
      stance_knee: {kp: 39.570285927597894, kd: 1.3315420514170702}
      swing_knee: {kp: 2.740502532204816, kd: 0.05802320447278499}
      stance_ankle: {kp: 34.46926172880477, kd: 0.35296384761745236}
      swing_ankle: {kp: 6.849106934717404, kd: 0.4139580036599565}
      hip_adduction: {kp: 15.419121753777723, kd: 1.028988476731908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07649232769303577, phi_a_st: -0.3746108590183137, dphi_b: -0.04341799078667439, dphi_k_st: 0.08725687143679493, dphi_k_sw: -0.03090472897995388, dphi_a_st: 0.04400101210573347, bias: -0.4830493867167001}
      inter_leg: {phi_t_st: -0.027319239685198872, phi_il: 0.03295518229631783, phi_k_st: 0.05082158115598757, phi_k_sw: -0.16000167938074114, phi_a_st: 0.08768485400687041, dphi_il: -0.2508649742263591, bias: 0.5003435179670479}
      stance_knee: {phi_k_st: -0.06620140603159133, dphi_k_st: 0.20376383128599226, bias: 0.05863434192085584}
      swing_knee: {phi_k_sw: 0.14660140732045399, dphi_k_sw: 0.02839200468770445, bias: -0.15908774312053975}
      stance_ankle: {phi_b: -0.0750762377026612, phi_k_st: 0.016776584726099712, phi_a_st: 0.10846267801255448, phi_a_sw: 0.10567073493975102, dphi_t_st: -0.06019965557283582, dphi_il: -0.020769074129344808, dphi_k_st: -0.037255337866036874, dphi_a_st: -0.02305697750908685, dphi_a_sw: 0.023814513287262817, bias: -0.6330039582280037}
      swing_ankle: {phi_a_sw: 0.009258498003663723, dphi_a_sw: -0.10315369220375499, bias: 0.03903903186783196}
      hip_adduction: {phi_a_st: 0.12844844416190265, dphi_a_st: -0.02256103155130332, phi_roll: 0.03698785042345567, phi_yaw: -0.0915870884338483, phi_add: 0.13148255882007928, dphi_roll: 0.22456535624595741, dphi_yaw: 0.05453274263523327, dphi_add: -0.017180003554485537, bias: 0.20651117124889476}

- generation: 456
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8942195608298507, inter_leg: 0.9922562138405276, stance_knee: 0.9973394634024355, swing_knee: 0.7909043371406016, stance_ankle: 1.091255507573128, swing_ankle: 1.0562599099181953, hip_adduction: 0.9824023239345828}
    pd_gains:
      upper_body: {kp: 36.932066039855265, kd: 1.067487482334352}
      inter_leg: {kp: 28.09515842614215, kd: 0.3045561635929964}
      stance_knee: {kp: 39.59055067778201, kd: 1.3004288487155444}
      swing_knee: {kp: 2.7497923109260123, kd: 0.05639142109971868}
      stance_ankle: {kp: 34.48396181666348, kd: 0.3668930614883421}
      swing_ankle: {kp: 6.8534009733742565, kd: 0.40428253436492206}
      hip_adduction: {kp: 15.437485642080848, kd: 1.0900557832166606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07618159142403434, phi_a_st: -0.351098948423267, dphi_b: -0.08494861222578023, dphi_k_st: 0.10394251198695957, dphi_k_sw: 0.0012500793753204194, dphi_a_st: 0.03935198641661051, bias: -0.483207744051392}
      inter_leg: {phi_t_st: 0.013952830002267411, phi_il: 0.050919100551107384, phi_k_st: 0.05717521959718888, phi_k_sw: -0.16847227856786792, phi_a_st: 0.06129781482145862, dphi_il: -0.27481218183856093, bias: 0.5491537282767236}
      stance_knee: {phi_k_st: -0.06527943670477038, dphi_k_st: 0.20384005368280803, bias: 0.06611169102723653}
      swing_knee: {phi_k_sw: 0.1253411497971707, dphi_k_sw: 0.0317959930947458, bias: -0.1738525115991944}
      stance_ankle: {phi_b: -0.07224870316403122, phi_k_st: 0.029922462627148802, phi_a_st: 0.11227601984300256, phi_a_sw: 0.08000924647792454, dphi_t_st: -0.016582982044480405, dphi_il: -0.015116572767474579, dphi_k_st: -0.024872501151488913, dphi_a_st: -0.013601344927738679, dphi_a_sw: 0.03258719678953581, bias: -0.6118890819232715}
      swing_ankle: {phi_a_sw: 0.012668702429984354, dphi_a_sw: -0.08625281554881004, bias: 0.04304188456343303}
      hip_adduction: {phi_a_st: 0.13682943756558277, dphi_a_st: -0.06508241036439957, phi_roll: 0.08658364024870893, phi_yaw: -0.1150236507566696, phi_add: 0.1443313483834549, dphi_roll: 0.2149426956506407, dphi_yaw: 0.034355607013091365, dphi_add: -0.04022937622379825, bias: 0.21854048966520753}

- generation: 457
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8890429846527136, inter_leg: 1.0050914546186056, stance_knee: 1.0038172149103137, swing_knee: 0.7971167596940135, stance_ankle: 1.0853422963409032, swing_ankle: 1.023016686566386, hip_adduction: 0.937335029460073}
    pd_gains:
      upper_body: {kp: 36.91673364702067, kd: 1.0557746286276255}
      inter_leg: {kp: 28.10436211914073, kd: 0.2790465208291866}
      stance_knee: {kp: 39.57205223486785, kd: 1.2900544446210205}
      swing_knee: {kp: 2.7602562719937747, kd: 0.05612777415303454}
      stance_ankle: {kp: 34.4423932081034, kd: 0.35271916483547855}
      swing_ankle: {kp: 6.849280153173259, kd: 0.3972433883265816}
      hip_adduction: {kp: 15.428513286028254, kd: 1.0316798001383658}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08569876928248436, phi_a_st: -0.3340318577524956, dphi_b: -0.06620473080320809, dphi_k_st: 0.08082929376598218, dphi_k_sw: -0.004009546216395648, dphi_a_st: -0.003152634658878665, bias: -0.4883925351940675}
      inter_leg: {phi_t_st: -0.0438174819925671, phi_il: 0.03723195042730825, phi_k_st: 0.044242405854939555, phi_k_sw: -0.18507767784968376, phi_a_st: 0.09172659019065975, dphi_il: -0.27120839791121965, bias: 0.5374058108143503}
      stance_knee: {phi_k_st: -0.07306747949256005, dphi_k_st: 0.1874827743827745, bias: 0.052786285097695305}
      swing_knee: {phi_k_sw: 0.1335219590093169, dphi_k_sw: -0.009480930361701391, bias: -0.15185608363231243}
      stance_ankle: {phi_b: -0.06260188254105033, phi_k_st: 0.0026931624959672306, phi_a_st: 0.10601074683827974, phi_a_sw: 0.10725119060521418, dphi_t_st: -0.0627639046754359, dphi_il: -0.01909236415284197, dphi_k_st: -0.0031263492489129767, dphi_a_st: -0.014040737877183226, dphi_a_sw: 0.032264077305034465, bias: -0.6079504688997619}
      swing_ankle: {phi_a_sw: 0.009045353204582461, dphi_a_sw: -0.08593673730009595, bias: 0.02720618952949718}
      hip_adduction: {phi_a_st: 0.14275335332556816, dphi_a_st: -0.010215248090274458, phi_roll: 0.05237411804620279, phi_yaw: -0.10749291061313374, phi_add: 0.14793275123669436, dphi_roll: 0.19477953551165286, dphi_yaw: 0.04126807715526639, dphi_add: -0.016513126896789073, bias: 0.20414461165475825}

- generation: 458
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.880072597966495, inter_leg: 1.011862538326508, stance_knee: 1.02665639049279, swing_knee: 0.7745315171793962, stance_ankle: 1.1116772248417404, swing_ankle: 1.0214918616443425, hip_adduction: 0.9154742403777381}
    pd_gains:
      upper_body: {kp: 36.90569675068584, kd: 1.0602640445601477}
      inter_leg: {kp: 28.107195692509553, kd: 0.310302679273144}
      stance_knee: {kp: 39.577803541576614, kd: 1.3081427662695555}
      swing_knee: {kp: 2.7212933510473354, kd: 0.05911035077616699}
      stance_ankle: {kp: 34.463572471703465, kd: 0.3782373876042376}
      swing_ankle: {kp: 6.841538823713965, kd: 0.4059911229627161}
      hip_adduction: {kp: 15.411573017030252, kd: 1.0767878516338474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08381202528727251, phi_a_st: -0.3519399647358632, dphi_b: -0.06080201779666264, dphi_k_st: 0.08598729559075032, dphi_k_sw: -0.0163819804786808, dphi_a_st: 0.048760898758202914, bias: -0.4824631767527498}
      inter_leg: {phi_t_st: 0.021749008202314103, phi_il: 0.03342726146224856, phi_k_st: 0.06790950729190895, phi_k_sw: -0.1849489845111277, phi_a_st: 0.07822706622155932, dphi_il: -0.27234945628727314, bias: 0.5075060954879372}
      stance_knee: {phi_k_st: -0.0490673824498114, dphi_k_st: 0.19529913320785322, bias: 0.05440546280441732}
      swing_knee: {phi_k_sw: 0.13691211088778601, dphi_k_sw: 0.026934146963760248, bias: -0.15960250150129074}
      stance_ankle: {phi_b: -0.08448654893601998, phi_k_st: 0.004244434557506182, phi_a_st: 0.13465957714475948, phi_a_sw: 0.1303311268709638, dphi_t_st: -0.07092094996485174, dphi_il: -0.04928036126489475, dphi_k_st: 0.021855214756229133, dphi_a_st: -0.0032572486056748912, dphi_a_sw: 0.04009869304855275, bias: -0.6098585219068587}
      swing_ankle: {phi_a_sw: -0.004266340918954471, dphi_a_sw: -0.0915486982378507, bias: 0.026231057004842455}
      hip_adduction: {phi_a_st: 0.14073783935194512, dphi_a_st: -0.07824356457988593, phi_roll: 0.06472173713798576, phi_yaw: -0.1211761839207886, phi_add: 0.1430724553019267, dphi_roll: 0.1909181343578623, dphi_yaw: 0.037289627618761576, dphi_add: -0.1049720697102588, bias: 0.17638034170884406}

- generation: 459
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8659841182112533, inter_leg: 1.0134442263096453, stance_knee: 0.9786462492618544, swing_knee: 0.814938456191577, stance_ankle: 1.0746946344000943, swing_ankle: 1.0058343165111294, hip_adduction: 0.8858927053783772}
    pd_gains:
      upper_body: {kp: 36.92652048488794, kd: 1.081675180643448}
      inter_leg: {kp: 28.08780033264732, kd: 0.29992818460920534}
      stance_knee: {kp: 39.574405000238734, kd: 1.2974933236224409}
      swing_knee: {kp: 2.757403174538608, kd: 0.07238466903816237}
      stance_ankle: {kp: 34.49459237740381, kd: 0.36885033844420123}
      swing_ankle: {kp: 6.857865445943775, kd: 0.40627560336215585}
      hip_adduction: {kp: 15.41347969227208, kd: 1.0762988722720166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08350152256597644, phi_a_st: -0.36928402625563944, dphi_b: -0.027844253906838333, dphi_k_st: 0.09396232222055677, dphi_k_sw: -0.009741155863689918, dphi_a_st: 0.0268022474529553, bias: -0.4936315638079964}
      inter_leg: {phi_t_st: 0.022900801434770232, phi_il: 0.06423768408701463, phi_k_st: 0.042544678740113334, phi_k_sw: -0.16953905876223538, phi_a_st: 0.07519209189851073, dphi_il: -0.27947532961099586, bias: 0.5372348888798868}
      stance_knee: {phi_k_st: -0.08076233604529405, dphi_k_st: 0.21178118456076245, bias: 0.0631652250475554}
      swing_knee: {phi_k_sw: 0.12636943055279812, dphi_k_sw: 0.014621666743737393, bias: -0.15655331720774462}
      stance_ankle: {phi_b: -0.0779536052197716, phi_k_st: -0.00366156592027234, phi_a_st: 0.13165296600077, phi_a_sw: 0.12526206978373972, dphi_t_st: -0.04005829954785257, dphi_il: -0.01716017084979156, dphi_k_st: -0.09545124542309752, dphi_a_st: 0.01022321354274295, dphi_a_sw: 0.018656534551109313, bias: -0.5989302347440624}
      swing_ankle: {phi_a_sw: 0.005653408119275333, dphi_a_sw: -0.1106178421908414, bias: 0.06409835785678195}
      hip_adduction: {phi_a_st: 0.13532392176636843, dphi_a_st: -0.0730410419136614, phi_roll: 0.058621649797524086, phi_yaw: -0.11432466661759687, phi_add: 0.151485437941983, dphi_roll: 0.2320432264248157, dphi_yaw: 0.04900459135305493, dphi_add: -0.012069409503978615, bias: 0.22086928998169292}

- generation: 460
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9000979055222076, inter_leg: 1.0007792199723438, stance_knee: 1.0041373858935079, swing_knee: 0.7918133527504444, stance_ankle: 1.074529659637107, swing_ankle: 1.0524943506248263, hip_adduction: 0.9828842304695391}
    pd_gains:
      upper_body: {kp: 36.916791946355616, kd: 1.0652579624958218}
      inter_leg: {kp: 28.096779463627925, kd: 0.3073317374790373}
      stance_knee: {kp: 39.56303628810622, kd: 1.2997716734448956}
      swing_knee: {kp: 2.7382919538947585, kd: 0.05774320225348188}
      stance_ankle: {kp: 34.47238754421891, kd: 0.36518694003326163}
      swing_ankle: {kp: 6.826854508024937, kd: 0.3858970651801825}
      hip_adduction: {kp: 15.39572816247904, kd: 1.085230998813222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09055537253101965, phi_a_st: -0.37383610360726316, dphi_b: -0.05126356617025966, dphi_k_st: 0.0882474784573999, dphi_k_sw: -0.004020620844022993, dphi_a_st: 0.016196318348494686, bias: -0.46269807646960515}
      inter_leg: {phi_t_st: 0.006958579222257474, phi_il: 0.0529112556410874, phi_k_st: 0.04979320187343378, phi_k_sw: -0.20512806400932804, phi_a_st: 0.07094968451266959, dphi_il: -0.2823228263492276, bias: 0.5357472785870154}
      stance_knee: {phi_k_st: -0.09758551523818383, dphi_k_st: 0.21415703966560012, bias: 0.09498015298750513}
      swing_knee: {phi_k_sw: 0.12986965417862054, dphi_k_sw: 0.026451420566228883, bias: -0.15023560097533478}
      stance_ankle: {phi_b: -0.08330534341910201, phi_k_st: -0.0006673742865117983, phi_a_st: 0.13508870265675332, phi_a_sw: 0.120019821189286, dphi_t_st: -0.05744731469830702, dphi_il: -0.007515427062902665, dphi_k_st: -0.0463386472452996, dphi_a_st: -0.024599197891344432, dphi_a_sw: 0.0205460704827688, bias: -0.6056534104490701}
      swing_ankle: {phi_a_sw: -0.029252992444642953, dphi_a_sw: -0.10999931432122909, bias: 0.030444473562549285}
      hip_adduction: {phi_a_st: 0.14177266708059114, dphi_a_st: -0.08921139457685193, phi_roll: 0.05873604076639012, phi_yaw: -0.10687375152381963, phi_add: 0.13823483039565454, dphi_roll: 0.21227378235020522, dphi_yaw: 0.03233713893359639, dphi_add: 6.754490928611483e-05, bias: 0.21364473384199587}

- generation: 461
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8762847019586824, inter_leg: 1.0056537883016312, stance_knee: 0.9987341274925389, swing_knee: 0.8017512690716345, stance_ankle: 1.0803709562116148, swing_ankle: 1.0018034854460778, hip_adduction: 0.8774697017640349}
    pd_gains:
      upper_body: {kp: 36.93052221387656, kd: 1.0776649652402734}
      inter_leg: {kp: 28.08278294199045, kd: 0.26847262758628404}
      stance_knee: {kp: 39.58008686873569, kd: 1.2968377947279817}
      swing_knee: {kp: 2.722602372581708, kd: 0.06716531443466038}
      stance_ankle: {kp: 34.49636849879396, kd: 0.37184736855275746}
      swing_ankle: {kp: 6.844535698035122, kd: 0.3825288136968124}
      hip_adduction: {kp: 15.413512628268494, kd: 1.0670830512016816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0784065558066458, phi_a_st: -0.3403273127444929, dphi_b: -0.03959542956038386, dphi_k_st: 0.09523007882281925, dphi_k_sw: -0.0006968010108022848, dphi_a_st: 0.04519165619619366, bias: -0.48364976793344583}
      inter_leg: {phi_t_st: 0.017453452114677182, phi_il: 0.038126713958495866, phi_k_st: 0.04118027651757511, phi_k_sw: -0.15213063030110488, phi_a_st: 0.07614251312541322, dphi_il: -0.2836062174962989, bias: 0.5287458375925085}
      stance_knee: {phi_k_st: -0.08148975657843174, dphi_k_st: 0.21578466863214735, bias: 0.06660455120395231}
      swing_knee: {phi_k_sw: 0.13196445173311738, dphi_k_sw: 0.054958771926350736, bias: -0.1452662833360362}
      stance_ankle: {phi_b: -0.08712646030361805, phi_k_st: -0.003242650598336397, phi_a_st: 0.11941865100987581, phi_a_sw: 0.12662632118008801, dphi_t_st: -0.03466616113205752, dphi_il: -0.012916288062237932, dphi_k_st: -0.1029301978543056, dphi_a_st: 0.01021861864857319, dphi_a_sw: 0.02010280105073352, bias: -0.6102616790334857}
      swing_ankle: {phi_a_sw: 0.0044588397284188504, dphi_a_sw: -0.11029345445742873, bias: 0.02103272728424631}
      hip_adduction: {phi_a_st: 0.16033751050557413, dphi_a_st: -0.08687437634331743, phi_roll: 0.04953878815399995, phi_yaw: -0.11643646427491634, phi_add: 0.16228190450293717, dphi_roll: 0.23228481459884043, dphi_yaw: 0.042939726483382484, dphi_add: -0.1060556402227183, bias: 0.2251122035650343}

- generation: 462
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8652006175438928, inter_leg: 1.0156849908120162, stance_knee: 0.979585425170965, swing_knee: 0.7933662186243361, stance_ankle: 1.0849781399185683, swing_ankle: 1.0049647316483636, hip_adduction: 0.8815792003947034}
    pd_gains:
      upper_body: {kp: 36.93261311116583, kd: 1.0704842599617435}
      inter_leg: {kp: 28.093594276508075, kd: 0.26010246467713144}
      stance_knee: {kp: 39.581919260281616, kd: 1.2991265115136672}
      swing_knee: {kp: 2.760590436482219, kd: 0.06664493442047494}
      stance_ankle: {kp: 34.49254747973786, kd: 0.3789894539947382}
      swing_ankle: {kp: 6.873781984785753, kd: 0.3694347030520982}
      hip_adduction: {kp: 15.413316850144602, kd: 1.0857577543638453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08393139469379098, phi_a_st: -0.37057717850022776, dphi_b: -0.04723037970979471, dphi_k_st: 0.09496760309204105, dphi_k_sw: -0.007929244830604958, dphi_a_st: 0.05282002394100492, bias: -0.4918642417706834}
      inter_leg: {phi_t_st: 0.020759780025517916, phi_il: 0.06921094749426299, phi_k_st: 0.03996936358484194, phi_k_sw: -0.14528303170422968, phi_a_st: 0.08268895337655101, dphi_il: -0.27917772821959996, bias: 0.5223033844598662}
      stance_knee: {phi_k_st: -0.06038425936625199, dphi_k_st: 0.21319391090415302, bias: 0.059836052450372136}
      swing_knee: {phi_k_sw: 0.13092084296883613, dphi_k_sw: 0.018270269076176956, bias: -0.15008270019731143}
      stance_ankle: {phi_b: -0.07619052124561704, phi_k_st: -0.01000837640490878, phi_a_st: 0.12450742047349618, phi_a_sw: 0.1301957460700146, dphi_t_st: -0.04928551497032804, dphi_il: -0.0014650779721304547, dphi_k_st: -0.09548237752991713, dphi_a_st: 0.007599516997104826, dphi_a_sw: 0.014082904538616152, bias: -0.6093043703007244}
      swing_ankle: {phi_a_sw: 0.015270109323277218, dphi_a_sw: -0.113611071383055, bias: 0.04436798825776322}
      hip_adduction: {phi_a_st: 0.15706358486426897, dphi_a_st: -0.08426706938596114, phi_roll: 0.06089971648340249, phi_yaw: -0.10763224595473735, phi_add: 0.1580052266382778, dphi_roll: 0.23060054071219888, dphi_yaw: 0.05947009087405271, dphi_add: -0.09588344273588745, bias: 0.22063292363589648}

- generation: 463
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8573921811543518, inter_leg: 1.0155557340028294, stance_knee: 0.9837956223569333, swing_knee: 0.7646505365883198, stance_ankle: 1.101801025084229, swing_ankle: 1.0159741828374955, hip_adduction: 0.9592966894877739}
    pd_gains:
      upper_body: {kp: 36.918297121821894, kd: 1.0770710906739005}
      inter_leg: {kp: 28.092045563817745, kd: 0.29175044689348933}
      stance_knee: {kp: 39.56537789593927, kd: 1.3122216541543525}
      swing_knee: {kp: 2.7386074374825515, kd: 0.05214473118975698}
      stance_ankle: {kp: 34.464740080372316, kd: 0.3708827391695515}
      swing_ankle: {kp: 6.842467234236287, kd: 0.3846456222849961}
      hip_adduction: {kp: 15.401361193143565, kd: 1.0631763435509594}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09195307426910894, phi_a_st: -0.3920515406911339, dphi_b: -0.05009167106104145, dphi_k_st: 0.10297715125720278, dphi_k_sw: 0.000681078728288321, dphi_a_st: 0.03943842385252328, bias: -0.473453948580335}
      inter_leg: {phi_t_st: 0.016764535425735846, phi_il: 0.0533647169797622, phi_k_st: 0.039032950305608334, phi_k_sw: -0.14849291456664193, phi_a_st: 0.0834911746541984, dphi_il: -0.2725876052001588, bias: 0.5077516671280943}
      stance_knee: {phi_k_st: -0.056011313006758504, dphi_k_st: 0.21785297282558105, bias: 0.06660688467797728}
      swing_knee: {phi_k_sw: 0.1472896596767682, dphi_k_sw: 0.01505656143474874, bias: -0.14128084897098395}
      stance_ankle: {phi_b: -0.06803896483853196, phi_k_st: 0.024363096347501556, phi_a_st: 0.13907843340551204, phi_a_sw: 0.12119665434196437, dphi_t_st: -0.06840653062239765, dphi_il: -0.03347312335758486, dphi_k_st: -0.05885506249093248, dphi_a_st: -0.007013581348238538, dphi_a_sw: 0.020560605192089753, bias: -0.6217444973824603}
      swing_ankle: {phi_a_sw: -0.03824707773396262, dphi_a_sw: -0.12057651057315807, bias: 0.04943821080643255}
      hip_adduction: {phi_a_st: 0.1439238776888066, dphi_a_st: -0.07045793684679748, phi_roll: 0.06563055779947934, phi_yaw: -0.09840241395923253, phi_add: 0.1220979993015549, dphi_roll: 0.1956076858730855, dphi_yaw: 0.018722075714361536, dphi_add: -0.11138192507513249, bias: 0.22110291526077672}

- generation: 464
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8523187656054575, inter_leg: 1.008190109030131, stance_knee: 0.9992641778675434, swing_knee: 0.8038918124788301, stance_ankle: 1.0997310870870776, swing_ankle: 1.0500650507772298, hip_adduction: 0.8743315144549487}
    pd_gains:
      upper_body: {kp: 36.91754054161972, kd: 1.0658089182055983}
      inter_leg: {kp: 28.08909541938541, kd: 0.3107115147381455}
      stance_knee: {kp: 39.573548891082886, kd: 1.2967290891627468}
      swing_knee: {kp: 2.756372541885873, kd: 0.06513901947808565}
      stance_ankle: {kp: 34.47159729009516, kd: 0.37144634965330675}
      swing_ankle: {kp: 6.865642955394526, kd: 0.38268746745623405}
      hip_adduction: {kp: 15.404299701758848, kd: 1.0312669212992527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0828902115224152, phi_a_st: -0.3573880932160739, dphi_b: -0.03205632722621704, dphi_k_st: 0.0977178684448701, dphi_k_sw: -0.006634022358760856, dphi_a_st: 0.044958444564493175, bias: -0.47732438613564593}
      inter_leg: {phi_t_st: 0.008640762591537012, phi_il: 0.022917053917884123, phi_k_st: 0.04454316199976262, phi_k_sw: -0.16536840251814985, phi_a_st: 0.0835338125217906, dphi_il: -0.284831482953496, bias: 0.5212411410612747}
      stance_knee: {phi_k_st: -0.051644815069450144, dphi_k_st: 0.22549414371453755, bias: 0.05622731329097873}
      swing_knee: {phi_k_sw: 0.13998000868901614, dphi_k_sw: 0.027701173166014833, bias: -0.14049463018461464}
      stance_ankle: {phi_b: -0.09219014855963337, phi_k_st: 0.003705400689763662, phi_a_st: 0.13185161924392802, phi_a_sw: 0.1291524542949548, dphi_t_st: -0.029912271467545756, dphi_il: -0.013682503046150993, dphi_k_st: -0.10656892999766071, dphi_a_st: 0.009639957877160087, dphi_a_sw: 0.010800261818077691, bias: -0.5930729775958512}
      swing_ankle: {phi_a_sw: -0.0503463743499164, dphi_a_sw: -0.1099766826303122, bias: 0.04111142880354687}
      hip_adduction: {phi_a_st: 0.14832071591235302, dphi_a_st: -0.0866042190716932, phi_roll: 0.06566769477956176, phi_yaw: -0.11436733655760888, phi_add: 0.16475534762259875, dphi_roll: 0.23693894495491247, dphi_yaw: 0.01771231041197773, dphi_add: -0.11036327747742425, bias: 0.2334387204653094}

- generation: 465
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8658197173515186, inter_leg: 1.0103751514989383, stance_knee: 0.98088656693718, swing_knee: 0.8071336566071398, stance_ankle: 1.0962125768766815, swing_ankle: 1.0424854425541912, hip_adduction: 0.9398154057693204}
    pd_gains:
      upper_body: {kp: 36.91847915720946, kd: 1.0672187829656448}
      inter_leg: {kp: 28.09761388248811, kd: 0.27390235396616575}
      stance_knee: {kp: 39.58923142344968, kd: 1.283418666245828}
      swing_knee: {kp: 2.7747490722620562, kd: 0.0621518021374974}
      stance_ankle: {kp: 34.46743938513357, kd: 0.34934504322493004}
      swing_ankle: {kp: 6.853090581291987, kd: 0.37424759175501515}
      hip_adduction: {kp: 15.398548267065143, kd: 1.0692815422242377}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09756150365166744, phi_a_st: -0.38990165804044785, dphi_b: -0.06103860201885406, dphi_k_st: 0.07883276778651502, dphi_k_sw: -0.007518706645423878, dphi_a_st: 0.04664485811868093, bias: -0.48310774884435864}
      inter_leg: {phi_t_st: 0.018714759231007655, phi_il: 0.02924579314914723, phi_k_st: 0.049846024777634376, phi_k_sw: -0.16584879129038357, phi_a_st: 0.07790190216652329, dphi_il: -0.2864608317600077, bias: 0.5315878934425697}
      stance_knee: {phi_k_st: -0.08179338174042441, dphi_k_st: 0.210371441724258, bias: 0.06852865018352981}
      swing_knee: {phi_k_sw: 0.13543577459650408, dphi_k_sw: 0.009966932108400647, bias: -0.1559323412551552}
      stance_ankle: {phi_b: -0.07243810837949158, phi_k_st: 0.003792027621547981, phi_a_st: 0.12549533863606327, phi_a_sw: 0.11848586795536595, dphi_t_st: -0.0404457216869947, dphi_il: -0.02139388489642444, dphi_k_st: -0.09346927589097623, dphi_a_st: -0.0026661965031435043, dphi_a_sw: 0.01832276248023411, bias: -0.5954135753457914}
      swing_ankle: {phi_a_sw: 0.006255298401706583, dphi_a_sw: -0.10829891961439359, bias: 0.038663804301203426}
      hip_adduction: {phi_a_st: 0.14708150698763087, dphi_a_st: -0.08287629764372693, phi_roll: 0.06944854828882488, phi_yaw: -0.10725819840002229, phi_add: 0.11691186819409631, dphi_roll: 0.17870055352557743, dphi_yaw: 0.036485974570007164, dphi_add: -0.1148570721573184, bias: 0.22471883639172038}

- generation: 466
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8775591573685971, inter_leg: 1.0042384054562827, stance_knee: 0.9941740659706939, swing_knee: 0.792907285813825, stance_ankle: 1.0987780347318776, swing_ankle: 1.0404952096990505, hip_adduction: 0.8830757875740891}
    pd_gains:
      upper_body: {kp: 36.93225482933004, kd: 1.084165739253913}
      inter_leg: {kp: 28.07935393399583, kd: 0.27999880489053613}
      stance_knee: {kp: 39.59079782697067, kd: 1.305033065753025}
      swing_knee: {kp: 2.7781724771575163, kd: 0.06618437163558573}
      stance_ankle: {kp: 34.51896311482913, kd: 0.38727111950961507}
      swing_ankle: {kp: 6.845114920755059, kd: 0.37034321285588157}
      hip_adduction: {kp: 15.40624656160318, kd: 1.084155238040354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07440021566062643, phi_a_st: -0.3557683807022556, dphi_b: -0.06895642598683106, dphi_k_st: 0.08539010205751114, dphi_k_sw: -0.021839835792543536, dphi_a_st: 0.0475439443114163, bias: -0.5092916617624704}
      inter_leg: {phi_t_st: 0.007075107599059741, phi_il: 0.02598075389390805, phi_k_st: 0.0305065219688617, phi_k_sw: -0.17824821513453304, phi_a_st: 0.06893851001159744, dphi_il: -0.2809044936522831, bias: 0.5394499271951868}
      stance_knee: {phi_k_st: -0.06635604531781944, dphi_k_st: 0.20737959569487682, bias: 0.06049487609375172}
      swing_knee: {phi_k_sw: 0.12292347742021925, dphi_k_sw: 0.05131239124047412, bias: -0.15476381618450097}
      stance_ankle: {phi_b: -0.08584622871522729, phi_k_st: 0.011124413749686271, phi_a_st: 0.15454357683920522, phi_a_sw: 0.1433671747982558, dphi_t_st: -0.03593254690062431, dphi_il: -0.006190891570704431, dphi_k_st: -0.10068831771394053, dphi_a_st: -0.004577281631524975, dphi_a_sw: 0.021194827622080536, bias: -0.6211538442979848}
      swing_ankle: {phi_a_sw: 0.04717555916691766, dphi_a_sw: -0.09940505426517052, bias: 0.052256733194590684}
      hip_adduction: {phi_a_st: 0.15439894910760085, dphi_a_st: -0.08321391902102304, phi_roll: 0.055929366250020686, phi_yaw: -0.10994679953563427, phi_add: 0.1298190455059375, dphi_roll: 0.2312818000998695, dphi_yaw: 0.06711098800423264, dphi_add: -0.1310253509481164, bias: 0.19018303025737737}

- generation: 467
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8751058909524453, inter_leg: 1.007673264453266, stance_knee: 0.9989026534268665, swing_knee: 0.8021203875856683, stance_ankle: 1.1055963876392085, swing_ankle: 1.0418546600315697, hip_adduction: 0.8860288897843942}
    pd_gains:
      upper_body: {kp: 36.92810523423219, kd: 1.0724163976135825}
      inter_leg: {kp: 28.07398232499918, kd: 0.3100406506971193}
      stance_knee: {kp: 39.58344517788762, kd: 1.3047878037048999}
      swing_knee: {kp: 2.749240383146071, kd: 0.0609440793277839}
      stance_ankle: {kp: 34.46874224230895, kd: 0.37335776942328475}
      swing_ankle: {kp: 6.8800384068378575, kd: 0.3770127589065865}
      hip_adduction: {kp: 15.416481065346336, kd: 1.0816511425997657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0918702614216785, phi_a_st: -0.39341073226188483, dphi_b: -0.0620831006325257, dphi_k_st: 0.08401974728678002, dphi_k_sw: -0.015575689759561783, dphi_a_st: 0.04843140883151036, bias: -0.4899259979130341}
      inter_leg: {phi_t_st: 0.003370389893094818, phi_il: 0.023122646966003923, phi_k_st: 0.031037895901568663, phi_k_sw: -0.16384879483008727, phi_a_st: 0.07828655574078613, dphi_il: -0.2847890736684724, bias: 0.5396612106279022}
      stance_knee: {phi_k_st: -0.06376487902137914, dphi_k_st: 0.21864036773782333, bias: 0.06105482186634392}
      swing_knee: {phi_k_sw: 0.12152549106480956, dphi_k_sw: 0.05377211677381687, bias: -0.14925726349380936}
      stance_ankle: {phi_b: -0.08351671559857146, phi_k_st: 0.011647445963505757, phi_a_st: 0.15841402372448313, phi_a_sw: 0.12518047266977825, dphi_t_st: -0.03733318031098669, dphi_il: -0.010562303048082713, dphi_k_st: -0.1048631769347662, dphi_a_st: -0.001428549414300615, dphi_a_sw: 0.014681918167574144, bias: -0.6183042223435135}
      swing_ankle: {phi_a_sw: 0.04200031920711105, dphi_a_sw: -0.10221972984603377, bias: 0.05288474181651161}
      hip_adduction: {phi_a_st: 0.1590835137599202, dphi_a_st: -0.08655909264648422, phi_roll: 0.047957274500795906, phi_yaw: -0.1106750052337342, phi_add: 0.14809128206918828, dphi_roll: 0.2283975731066449, dphi_yaw: 0.06737403061489425, dphi_add: -0.12868016990680237, bias: 0.19580267949511954}

- generation: 468
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8440639350688272, inter_leg: 1.011032778119401, stance_knee: 0.9787343994377682, swing_knee: 0.8016001714582448, stance_ankle: 1.1030455696256907, swing_ankle: 0.9988543236745194, hip_adduction: 0.8819355175521474}
    pd_gains:
      upper_body: {kp: 36.91899481950103, kd: 1.0833057676663405}
      inter_leg: {kp: 28.089144777461403, kd: 0.32667138096221676}
      stance_knee: {kp: 39.555696834085666, kd: 1.2988130029704301}
      swing_knee: {kp: 2.7564026089087155, kd: 0.05644438835291306}
      stance_ankle: {kp: 34.515501298771014, kd: 0.35496025972378964}
      swing_ankle: {kp: 6.883730056248612, kd: 0.39629789919272496}
      hip_adduction: {kp: 15.397152408171163, kd: 1.0798563169714095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07736365969735856, phi_a_st: -0.3682065013855441, dphi_b: -0.047262684730395584, dphi_k_st: 0.09720434972190385, dphi_k_sw: -0.0041029349651223205, dphi_a_st: 0.0511181591514164, bias: -0.47366451047932645}
      inter_leg: {phi_t_st: 0.031648259060503, phi_il: 0.05604977089525792, phi_k_st: 0.028929879151042847, phi_k_sw: -0.15500230222985065, phi_a_st: 0.10437817611008587, dphi_il: -0.2806251369693129, bias: 0.5543086810143919}
      stance_knee: {phi_k_st: -0.054140197362239774, dphi_k_st: 0.2158904585477951, bias: 0.03662461722392224}
      swing_knee: {phi_k_sw: 0.13889275912838175, dphi_k_sw: 0.011220977254160137, bias: -0.13311986941310072}
      stance_ankle: {phi_b: -0.08222481528417837, phi_k_st: -0.00970016917264511, phi_a_st: 0.19297258999908154, phi_a_sw: 0.12395247267737824, dphi_t_st: -0.04301840665290725, dphi_il: -0.02566963603926982, dphi_k_st: -0.04497332320215174, dphi_a_st: 0.021301231490417485, dphi_a_sw: 0.022170283332189088, bias: -0.5760045195123178}
      swing_ankle: {phi_a_sw: 0.020964632870348013, dphi_a_sw: -0.1364822973531129, bias: 0.042230393947336284}
      hip_adduction: {phi_a_st: 0.15973166479140705, dphi_a_st: -0.0898223123563129, phi_roll: 0.0738751267175648, phi_yaw: -0.11229232124594397, phi_add: 0.16468435393705358, dphi_roll: 0.22289684818967434, dphi_yaw: 0.05679519915845527, dphi_add: -0.11851616030859058, bias: 0.20514452629418345}

- generation: 469
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.85620384294284, inter_leg: 0.9610198970307545, stance_knee: 1.0283669573743666, swing_knee: 0.8111091246247948, stance_ankle: 1.0951785719011968, swing_ankle: 0.9823062423461597, hip_adduction: 0.8651634632123887}
    pd_gains:
      upper_body: {kp: 36.913130346416104, kd: 1.0629001542908083}
      inter_leg: {kp: 28.108053490281577, kd: 0.27117996241105446}
      stance_knee: {kp: 39.550287467888566, kd: 1.3020650690368165}
      swing_knee: {kp: 2.7714892164568883, kd: 0.06639737772952267}
      stance_ankle: {kp: 34.489806475738725, kd: 0.3813517462926157}
      swing_ankle: {kp: 6.861188137279386, kd: 0.37887852782953163}
      hip_adduction: {kp: 15.394572332464211, kd: 1.032560680117551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07341303646101006, phi_a_st: -0.4059300215299346, dphi_b: -0.04280409305574145, dphi_k_st: 0.10392818707784716, dphi_k_sw: 0.007647930595564428, dphi_a_st: 0.0659444618129657, bias: -0.49225619338293725}
      inter_leg: {phi_t_st: 0.006756173056199189, phi_il: -0.0028024799783714126, phi_k_st: 0.03718271029913008, phi_k_sw: -0.1554602415050657, phi_a_st: 0.0869214244068822, dphi_il: -0.2843753076621842, bias: 0.5376900079598012}
      stance_knee: {phi_k_st: -0.05128604896345526, dphi_k_st: 0.21729371029262998, bias: 0.06036336441251313}
      swing_knee: {phi_k_sw: 0.15303930776650573, dphi_k_sw: 0.003803226133402465, bias: -0.16921628323084034}
      stance_ankle: {phi_b: -0.05872002743402997, phi_k_st: 0.026550481507528916, phi_a_st: 0.12305257799561113, phi_a_sw: 0.13505498100446936, dphi_t_st: -0.040208484125573624, dphi_il: -0.009356015525688984, dphi_k_st: -0.09711426938481271, dphi_a_st: 0.01615360899406531, dphi_a_sw: 0.014594562481587452, bias: -0.6021376909307533}
      swing_ankle: {phi_a_sw: 0.009830566262949675, dphi_a_sw: -0.10995881354083115, bias: 0.0324773469260894}
      hip_adduction: {phi_a_st: 0.13619669581272587, dphi_a_st: -0.08280449855947472, phi_roll: 0.05387765814637165, phi_yaw: -0.1192486727398332, phi_add: 0.14515863245250918, dphi_roll: 0.24317035821538538, dphi_yaw: 0.0117809489848078, dphi_add: -0.12241850971374692, bias: 0.22109249431256237}

- generation: 470
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8762248215974625, inter_leg: 1.0304382607154865, stance_knee: 0.9832144064446665, swing_knee: 0.8133822409906484, stance_ankle: 1.0849674280505686, swing_ankle: 0.9880564540505193, hip_adduction: 0.9324850001476659}
    pd_gains:
      upper_body: {kp: 36.9207186464098, kd: 1.0688334373763986}
      inter_leg: {kp: 28.08447420732556, kd: 0.271469882949131}
      stance_knee: {kp: 39.588127796038506, kd: 1.2994666832544493}
      swing_knee: {kp: 2.769682043340378, kd: 0.06955514655525347}
      stance_ankle: {kp: 34.46900573069006, kd: 0.37071090575069376}
      swing_ankle: {kp: 6.887951169308309, kd: 0.3768424041353639}
      hip_adduction: {kp: 15.409580593847606, kd: 1.0705493152424017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06865678173494313, phi_a_st: -0.4039484239129801, dphi_b: -0.025917200490113763, dphi_k_st: 0.08632726219334558, dphi_k_sw: -0.0034398050017860502, dphi_a_st: 0.038620255314499835, bias: -0.488582902504865}
      inter_leg: {phi_t_st: 0.038313632147193716, phi_il: 0.06123124506866255, phi_k_st: 0.03883924285778844, phi_k_sw: -0.14930141261064614, phi_a_st: 0.08534479811105146, dphi_il: -0.27981484720475236, bias: 0.531824727245072}
      stance_knee: {phi_k_st: -0.06529317110475459, dphi_k_st: 0.2321255870882833, bias: 0.07336023900303179}
      swing_knee: {phi_k_sw: 0.14036027080320815, dphi_k_sw: 0.026484435758809946, bias: -0.16150042804122133}
      stance_ankle: {phi_b: -0.08740858337213056, phi_k_st: 0.006781523174546524, phi_a_st: 0.15519871822933234, phi_a_sw: 0.1448662362839531, dphi_t_st: -0.040823605457380376, dphi_il: 0.0022864882976666215, dphi_k_st: -0.10811340530115063, dphi_a_st: -0.004078406273714834, dphi_a_sw: 0.03221810450554825, bias: -0.6091434879882028}
      swing_ankle: {phi_a_sw: 0.04936073918344357, dphi_a_sw: -0.10330992683045102, bias: 0.02381850290693448}
      hip_adduction: {phi_a_st: 0.1315829079362169, dphi_a_st: -0.06870662210890705, phi_roll: 0.06976777150961272, phi_yaw: -0.12312197062416524, phi_add: 0.1714003179096187, dphi_roll: 0.2344742357007565, dphi_yaw: 0.05635730888837656, dphi_add: -0.02878398162221587, bias: 0.22711141199489418}

- generation: 471
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8641933022144613, inter_leg: 1.0295618399343245, stance_knee: 0.9847316921646128, swing_knee: 0.8228210385439402, stance_ankle: 1.0890909648268308, swing_ankle: 1.0665468877038848, hip_adduction: 0.9543999406058135}
    pd_gains:
      upper_body: {kp: 36.916814558969655, kd: 1.0737375287841}
      inter_leg: {kp: 28.0796274722379, kd: 0.3369264050180118}
      stance_knee: {kp: 39.5688976642765, kd: 1.2974121731639279}
      swing_knee: {kp: 2.750713947254736, kd: 0.06261619450750433}
      stance_ankle: {kp: 34.5076812643351, kd: 0.3722948637558636}
      swing_ankle: {kp: 6.889415389778398, kd: 0.37732337198741644}
      hip_adduction: {kp: 15.424848433294358, kd: 1.0671562146129119}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09026123514679248, phi_a_st: -0.3448485608314224, dphi_b: -0.0321186285354774, dphi_k_st: 0.08748214036908927, dphi_k_sw: -0.00434747145021312, dphi_a_st: 0.04971368671487119, bias: -0.49168399315842926}
      inter_leg: {phi_t_st: 0.009486112310174068, phi_il: 0.03439012465129097, phi_k_st: 0.054879092320372524, phi_k_sw: -0.15237090602856604, phi_a_st: 0.08973668020216907, dphi_il: -0.27923660130992795, bias: 0.53205980221893}
      stance_knee: {phi_k_st: -0.04764060464421808, dphi_k_st: 0.21217969114669893, bias: 0.049525059666982764}
      swing_knee: {phi_k_sw: 0.13309640866420705, dphi_k_sw: 0.046548496301493804, bias: -0.13995997621830736}
      stance_ankle: {phi_b: -0.061825450313266736, phi_k_st: 0.0038192221293922943, phi_a_st: 0.14166242706566165, phi_a_sw: 0.11969040945749648, dphi_t_st: -0.055422023188299495, dphi_il: -0.027423470992317088, dphi_k_st: -0.1096975774314715, dphi_a_st: -0.011780712710634808, dphi_a_sw: 0.021700243767181878, bias: -0.6081117351356541}
      swing_ankle: {phi_a_sw: 0.011089547813670424, dphi_a_sw: -0.12551755114647212, bias: 0.04829420097951198}
      hip_adduction: {phi_a_st: 0.13804167239987686, dphi_a_st: -0.09405319074603298, phi_roll: 0.06069215898210671, phi_yaw: -0.12889464797943836, phi_add: 0.1795160428889023, dphi_roll: 0.22837134954492172, dphi_yaw: 0.030229481032917917, dphi_add: -0.12270231635065085, bias: 0.22087050979145195}

- generation: 472
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.869951784335057, inter_leg: 0.9864568980794899, stance_knee: 0.9838917963468166, swing_knee: 0.8020753337631162, stance_ankle: 1.0965830800983085, swing_ankle: 0.9670651218871974, hip_adduction: 0.9212569005557406}
    pd_gains:
      upper_body: {kp: 36.922720488557026, kd: 1.0805909839190797}
      inter_leg: {kp: 28.096521938293503, kd: 0.26188799108666155}
      stance_knee: {kp: 39.582721847864185, kd: 1.2977785612293464}
      swing_knee: {kp: 2.7787289843816185, kd: 0.06121250305507063}
      stance_ankle: {kp: 34.51003904423205, kd: 0.39180148396719333}
      swing_ankle: {kp: 6.880847456790881, kd: 0.36826871262793937}
      hip_adduction: {kp: 15.397306220578582, kd: 1.0263315438069154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08105333493420387, phi_a_st: -0.39386754802009843, dphi_b: -0.05385226878149736, dphi_k_st: 0.1077537356432325, dphi_k_sw: 0.012223926546402112, dphi_a_st: 0.06625721634131468, bias: -0.484141475886962}
      inter_leg: {phi_t_st: 0.015813126349064864, phi_il: -0.005367388855128167, phi_k_st: 0.04980538352936254, phi_k_sw: -0.14886251214315302, phi_a_st: 0.0608657393803341, dphi_il: -0.2826292929556137, bias: 0.514370866823541}
      stance_knee: {phi_k_st: -0.04481989852738002, dphi_k_st: 0.21472033622920556, bias: 0.047008411413918164}
      swing_knee: {phi_k_sw: 0.15007051071803995, dphi_k_sw: 0.030397742863237362, bias: -0.16511445617623732}
      stance_ankle: {phi_b: -0.0822720712249667, phi_k_st: -0.012747863684430908, phi_a_st: 0.13557246013430568, phi_a_sw: 0.1392963894799588, dphi_t_st: -0.04763683982608154, dphi_il: -0.003573750787364425, dphi_k_st: -0.1077787717432743, dphi_a_st: 0.0038864962177345194, dphi_a_sw: 0.016240475094418744, bias: -0.6073307486529794}
      swing_ankle: {phi_a_sw: 0.05158250811106555, dphi_a_sw: -0.10316121452778769, bias: 0.06129840321350189}
      hip_adduction: {phi_a_st: 0.13322665729078959, dphi_a_st: -0.06695804176932761, phi_roll: 0.06347040630020816, phi_yaw: -0.10769069317694666, phi_add: 0.14947283298410755, dphi_roll: 0.24244202206965992, dphi_yaw: 0.04963832770484361, dphi_add: -0.03192209858132976, bias: 0.21413283614895243}

- generation: 473
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8605533568481155, inter_leg: 1.0168749479474688, stance_knee: 1.0307870888116868, swing_knee: 0.8076101344515401, stance_ankle: 1.1040173086434066, swing_ankle: 0.9942727953341323, hip_adduction: 0.8850363683728887}
    pd_gains:
      upper_body: {kp: 36.90542043139294, kd: 1.0942862686808732}
      inter_leg: {kp: 28.10334048228612, kd: 0.26515277883784966}
      stance_knee: {kp: 39.55212641233084, kd: 1.2934451805977174}
      swing_knee: {kp: 2.759966494214894, kd: 0.06582029225850367}
      stance_ankle: {kp: 34.49494177741317, kd: 0.37175082311364216}
      swing_ankle: {kp: 6.841120088309234, kd: 0.38319904957541695}
      hip_adduction: {kp: 15.404878082011038, kd: 1.0617097386232983}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0718575687162316, phi_a_st: -0.4048228301664768, dphi_b: -0.023178104852286312, dphi_k_st: 0.09969536819301156, dphi_k_sw: 0.01676940732218353, dphi_a_st: 0.04675724802343996, bias: -0.488730399693075}
      inter_leg: {phi_t_st: 0.022842295828005316, phi_il: -0.007211359035475736, phi_k_st: 0.0663865937325382, phi_k_sw: -0.1724037294017715, phi_a_st: 0.09959490928771925, dphi_il: -0.2660508192764492, bias: 0.5494915222856711}
      stance_knee: {phi_k_st: -0.04390934502989973, dphi_k_st: 0.2285659024686074, bias: 0.05188160853587336}
      swing_knee: {phi_k_sw: 0.14354514842061097, dphi_k_sw: 0.03506465150413076, bias: -0.1481806696829678}
      stance_ankle: {phi_b: -0.06494089961899646, phi_k_st: 0.015264557183347542, phi_a_st: 0.1584199795494246, phi_a_sw: 0.1360301806110259, dphi_t_st: -0.05658989362048053, dphi_il: 0.0026801452520208643, dphi_k_st: -0.07435427597173282, dphi_a_st: 0.0002676886066786963, dphi_a_sw: 0.026111867061615873, bias: -0.6089804758428048}
      swing_ankle: {phi_a_sw: 0.0246631646299074, dphi_a_sw: -0.1436489175421469, bias: 0.06035002018350895}
      hip_adduction: {phi_a_st: 0.15238333244201704, dphi_a_st: -0.08292002494418285, phi_roll: 0.060155681870059236, phi_yaw: -0.1287260793702732, phi_add: 0.14972967068798998, dphi_roll: 0.23063456436060917, dphi_yaw: 0.06642582039216655, dphi_add: -0.12302574919580041, bias: 0.21018064113142548}

- generation: 474
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8642485523782724, inter_leg: 0.9863769029473927, stance_knee: 0.993457670425949, swing_knee: 0.8194660545862229, stance_ankle: 1.1006532552751158, swing_ankle: 0.9960340690998961, hip_adduction: 0.879341871013355}
    pd_gains:
      upper_body: {kp: 36.910521790757215, kd: 1.0832837887582047}
      inter_leg: {kp: 28.1053801865686, kd: 0.26645200236070105}
      stance_knee: {kp: 39.55750066146628, kd: 1.2974089590676674}
      swing_knee: {kp: 2.7729466712852813, kd: 0.07359013751120964}
      stance_ankle: {kp: 34.513132799520996, kd: 0.3655147477468726}
      swing_ankle: {kp: 6.8657308777597565, kd: 0.39476510380143637}
      hip_adduction: {kp: 15.41454853866034, kd: 1.0350069630880603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07787078563557286, phi_a_st: -0.41123332549626807, dphi_b: -0.032688913158679, dphi_k_st: 0.09006934646155905, dphi_k_sw: -0.0002943217341680117, dphi_a_st: 0.06780363250400552, bias: -0.49617365478416664}
      inter_leg: {phi_t_st: 0.03067830593181501, phi_il: 0.04103175366454106, phi_k_st: 0.04217931237050829, phi_k_sw: -0.14948915965112855, phi_a_st: 0.07156769044628004, dphi_il: -0.2778653932340655, bias: 0.5249423277012716}
      stance_knee: {phi_k_st: -0.0738619607210402, dphi_k_st: 0.1855609250811795, bias: 0.06383254241155924}
      swing_knee: {phi_k_sw: 0.14247871145930752, dphi_k_sw: 0.026441739035311367, bias: -0.13315404552663052}
      stance_ankle: {phi_b: -0.07974035685867963, phi_k_st: -0.0026263511038010336, phi_a_st: 0.1293558563555062, phi_a_sw: 0.1288936217442724, dphi_t_st: -0.03146258308477385, dphi_il: 0.0020411195976707316, dphi_k_st: -0.11621360146065308, dphi_a_st: 0.0032071403676914596, dphi_a_sw: 0.026645308195610243, bias: -0.6094984708259367}
      swing_ankle: {phi_a_sw: 0.0464624793188752, dphi_a_sw: -0.11985755848434772, bias: 0.025859015604424246}
      hip_adduction: {phi_a_st: 0.1250348503255499, dphi_a_st: -0.054941700661525796, phi_roll: 0.06340583631674196, phi_yaw: -0.12324884624144547, phi_add: 0.13506499781310413, dphi_roll: 0.23401590786842355, dphi_yaw: 0.0552231467083306, dphi_add: -0.12497176611157142, bias: 0.22441429599051052}

- generation: 475
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8725967255059657, inter_leg: 1.0054116125477206, stance_knee: 1.0387890892743585, swing_knee: 0.8050460487807716, stance_ankle: 1.0962209203810402, swing_ankle: 0.9694699155283776, hip_adduction: 0.9153846736972}
    pd_gains:
      upper_body: {kp: 36.91194161983332, kd: 1.087006332622104}
      inter_leg: {kp: 28.09880235200609, kd: 0.266468971351812}
      stance_knee: {kp: 39.578611928979015, kd: 1.2868316621419242}
      swing_knee: {kp: 2.7789972028215035, kd: 0.06538919553675611}
      stance_ankle: {kp: 34.524691694817356, kd: 0.3760308644231458}
      swing_ankle: {kp: 6.858143240832667, kd: 0.37637994660149215}
      hip_adduction: {kp: 15.417091366984712, kd: 1.0231530231544186}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06908490852594366, phi_a_st: -0.41445107163509776, dphi_b: -0.030630370050684662, dphi_k_st: 0.09332581151912878, dphi_k_sw: -9.339613088039933e-05, dphi_a_st: 0.07934063759876038, bias: -0.4849837466503357}
      inter_leg: {phi_t_st: 0.01871246230476818, phi_il: -0.010097466465078052, phi_k_st: 0.04591356278740229, phi_k_sw: -0.15026079264841805, phi_a_st: 0.09992396955670269, dphi_il: -0.28265050755985555, bias: 0.5115096461600493}
      stance_knee: {phi_k_st: -0.04284720367466553, dphi_k_st: 0.21335631964900031, bias: 0.04598570132556829}
      swing_knee: {phi_k_sw: 0.1574613806513086, dphi_k_sw: 0.05123576395742565, bias: -0.16399692192261078}
      stance_ankle: {phi_b: -0.08141761531504223, phi_k_st: -0.004258569045313536, phi_a_st: 0.13209016217200584, phi_a_sw: 0.14478818171647861, dphi_t_st: -0.03287516302625483, dphi_il: 0.0009801035994005123, dphi_k_st: -0.1057609056313158, dphi_a_st: -0.0015527836874679657, dphi_a_sw: 0.022789998676397496, bias: -0.6052483674826404}
      swing_ankle: {phi_a_sw: 0.003268274527519057, dphi_a_sw: -0.141774892460383, bias: 0.08225739427293656}
      hip_adduction: {phi_a_st: 0.14686634850864022, dphi_a_st: -0.06703071024122396, phi_roll: 0.05805975120957776, phi_yaw: -0.10930434041679843, phi_add: 0.14280512024829975, dphi_roll: 0.24529013897436275, dphi_yaw: 0.0595143025281652, dphi_add: -0.029915350362151018, bias: 0.2149639880531437}

- generation: 476
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.880697201762781, inter_leg: 0.9980802350521074, stance_knee: 1.0382259632691673, swing_knee: 0.8133876354023688, stance_ankle: 1.092724624943762, swing_ankle: 0.9647089922375619, hip_adduction: 0.9161361307128347}
    pd_gains:
      upper_body: {kp: 36.9148876958007, kd: 1.088382723614919}
      inter_leg: {kp: 28.09996642474644, kd: 0.2548592875358462}
      stance_knee: {kp: 39.58211196790342, kd: 1.2850666025911834}
      swing_knee: {kp: 2.778539683379617, kd: 0.06281952307908123}
      stance_ankle: {kp: 34.52757050775324, kd: 0.37411906586922244}
      swing_ankle: {kp: 6.862149398491947, kd: 0.3774597401005246}
      hip_adduction: {kp: 15.414843679323054, kd: 1.0224896538267425}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06841792455051894, phi_a_st: -0.41661142057566214, dphi_b: -0.031502003521355584, dphi_k_st: 0.09755047220338839, dphi_k_sw: 0.004347103557969896, dphi_a_st: 0.0815764514532344, bias: -0.48458323322146196}
      inter_leg: {phi_t_st: 0.024672669970422983, phi_il: -0.004397690145367824, phi_k_st: 0.04957569404111488, phi_k_sw: -0.1476288336577293, phi_a_st: 0.0990146187482194, dphi_il: -0.2789607013638361, bias: 0.503814467843141}
      stance_knee: {phi_k_st: -0.04818668220249507, dphi_k_st: 0.20754178217472494, bias: 0.04648664446394605}
      swing_knee: {phi_k_sw: 0.15036174923094628, dphi_k_sw: 0.06017734647994951, bias: -0.1614770978586803}
      stance_ankle: {phi_b: -0.08044880455471023, phi_k_st: -0.004090098808307012, phi_a_st: 0.12913919192650128, phi_a_sw: 0.14782719452335036, dphi_t_st: -0.03313751107706812, dphi_il: -0.006662798822296592, dphi_k_st: -0.09836676562301204, dphi_a_st: 0.007421013677251553, dphi_a_sw: 0.02332597776896558, bias: -0.6037862737541776}
      swing_ankle: {phi_a_sw: -0.0049893914622313, dphi_a_sw: -0.14913481192196204, bias: 0.08203381544367397}
      hip_adduction: {phi_a_st: 0.14325810299967534, dphi_a_st: -0.05649881368711658, phi_roll: 0.05137931284734341, phi_yaw: -0.10450662636183754, phi_add: 0.14182361069872756, dphi_roll: 0.24555065066456527, dphi_yaw: 0.06169552516603018, dphi_add: -0.029891319101386826, bias: 0.2181651845791503}

- generation: 477
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8927245157894133, inter_leg: 1.033339884042139, stance_knee: 0.9826369960458726, swing_knee: 0.7821027137501244, stance_ankle: 1.121822510717277, swing_ankle: 0.9759461405852021, hip_adduction: 0.8946411128649377}
    pd_gains:
      upper_body: {kp: 36.942627771786015, kd: 1.0553368356816717}
      inter_leg: {kp: 28.090169065390285, kd: 0.2861794731550533}
      stance_knee: {kp: 39.5768537847165, kd: 1.2896251598705686}
      swing_knee: {kp: 2.781757086015795, kd: 0.07157726128609512}
      stance_ankle: {kp: 34.47947940310885, kd: 0.3857375730769397}
      swing_ankle: {kp: 6.864565008730392, kd: 0.38966314100545296}
      hip_adduction: {kp: 15.41316348495703, kd: 1.0243707332156418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07701629531487748, phi_a_st: -0.4080960622643863, dphi_b: -0.030293808196243836, dphi_k_st: 0.09245573288656474, dphi_k_sw: -0.009625876219681341, dphi_a_st: 0.057434462707158754, bias: -0.48912975080752524}
      inter_leg: {phi_t_st: 0.016172226793663057, phi_il: 0.03387097042528063, phi_k_st: 0.04938502104896268, phi_k_sw: -0.16376164824100237, phi_a_st: 0.08160976000680878, dphi_il: -0.26876079975567113, bias: 0.5288152684247194}
      stance_knee: {phi_k_st: -0.06704595524976693, dphi_k_st: 0.2109974583966695, bias: 0.05415812486458211}
      swing_knee: {phi_k_sw: 0.1479379248616584, dphi_k_sw: 0.05407452377368744, bias: -0.16105578525330186}
      stance_ankle: {phi_b: -0.0721461046034886, phi_k_st: -0.0076083823727868365, phi_a_st: 0.14881251153185185, phi_a_sw: 0.12349921209335576, dphi_t_st: -0.046800241138964346, dphi_il: -0.0019839951363212474, dphi_k_st: -0.10354650504876292, dphi_a_st: -0.0030901097828628455, dphi_a_sw: 0.029003261930578894, bias: -0.6002028640392277}
      swing_ankle: {phi_a_sw: -0.0007228824922478473, dphi_a_sw: -0.13540192264801337, bias: 0.046752386825102195}
      hip_adduction: {phi_a_st: 0.1321277487207383, dphi_a_st: -0.048255329396180914, phi_roll: 0.05510845285039432, phi_yaw: -0.10987239660506969, phi_add: 0.16757322765227275, dphi_roll: 0.2363558852549108, dphi_yaw: 0.06766428579102107, dphi_add: -0.12655959371030193, bias: 0.2435932791893668}

- generation: 478
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.884101139508011, inter_leg: 1.013004158563785, stance_knee: 0.9747389675841441, swing_knee: 0.7693606284611595, stance_ankle: 1.0949495776263987, swing_ankle: 1.0037437858343443, hip_adduction: 0.901143487691474}
    pd_gains:
      upper_body: {kp: 36.93116677908552, kd: 1.0540120064822152}
      inter_leg: {kp: 28.09085486291293, kd: 0.285065612819599}
      stance_knee: {kp: 39.60635847088705, kd: 1.3081485295338078}
      swing_knee: {kp: 2.781052754006619, kd: 0.05692956396100683}
      stance_ankle: {kp: 34.481406470837996, kd: 0.37341809440263646}
      swing_ankle: {kp: 6.859390890491569, kd: 0.4013673176788884}
      hip_adduction: {kp: 15.42118681678894, kd: 1.0295742111513373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06502346162511555, phi_a_st: -0.411885631668943, dphi_b: -0.0313786781289321, dphi_k_st: 0.10053933731788367, dphi_k_sw: -0.006103385711225944, dphi_a_st: 0.0625657369059068, bias: -0.4962060162324088}
      inter_leg: {phi_t_st: 0.03812132387935774, phi_il: 0.044441675701678146, phi_k_st: 0.029855247795749065, phi_k_sw: -0.16425656882012415, phi_a_st: 0.08556303027081336, dphi_il: -0.25938742159788497, bias: 0.5354689001300362}
      stance_knee: {phi_k_st: -0.056745228286374176, dphi_k_st: 0.20365019505416415, bias: 0.04995568090096107}
      swing_knee: {phi_k_sw: 0.14878315178751828, dphi_k_sw: 0.029919437006158036, bias: -0.13818478309573567}
      stance_ankle: {phi_b: -0.08501343821453375, phi_k_st: 0.021776357923916627, phi_a_st: 0.1469924532351746, phi_a_sw: 0.15529470233948653, dphi_t_st: -0.013282407360024853, dphi_il: 0.004303568610746526, dphi_k_st: -0.09474423854127813, dphi_a_st: 0.006958388299664982, dphi_a_sw: 0.02291514340117395, bias: -0.6019073006986368}
      swing_ankle: {phi_a_sw: -0.04764619686800603, dphi_a_sw: -0.11716270054444257, bias: 0.047784068659048835}
      hip_adduction: {phi_a_st: 0.1338536270710069, dphi_a_st: -0.07857628516334804, phi_roll: 0.06711307148289486, phi_yaw: -0.1088062827480294, phi_add: 0.1500126348258304, dphi_roll: 0.23853423832902906, dphi_yaw: 0.05151869017931584, dphi_add: -0.11082213302622265, bias: 0.22391958333748685}

- generation: 479
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8710729030630445, inter_leg: 0.9862446887099275, stance_knee: 0.9796403978052673, swing_knee: 0.8140118793746628, stance_ankle: 1.099914683044022, swing_ankle: 1.004151272802847, hip_adduction: 0.9057815752048167}
    pd_gains:
      upper_body: {kp: 36.93380664697911, kd: 1.0553368356816717}
      inter_leg: {kp: 28.0928589376675, kd: 0.27918988779869436}
      stance_knee: {kp: 39.58472339612773, kd: 1.3022531012379568}
      swing_knee: {kp: 2.7751425947237767, kd: 0.06980369321850839}
      stance_ankle: {kp: 34.48437624728199, kd: 0.3857375730769397}
      swing_ankle: {kp: 6.87183817647573, kd: 0.38966314100545296}
      hip_adduction: {kp: 15.396304128695334, kd: 1.0243707332156418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07779797797475138, phi_a_st: -0.4009546792864625, dphi_b: -0.03205257718558184, dphi_k_st: 0.11373676067533404, dphi_k_sw: 0.008117656925613042, dphi_a_st: 0.06096870598361305, bias: -0.4733843594287408}
      inter_leg: {phi_t_st: 0.016172226793663057, phi_il: -0.009788606569418205, phi_k_st: 0.049705610073662566, phi_k_sw: -0.16508179212165888, phi_a_st: 0.08160976000680878, dphi_il: -0.26181775581600364, bias: 0.5199589487303846}
      stance_knee: {phi_k_st: -0.06621038334586937, dphi_k_st: 0.20559235570764595, bias: 0.05415812486458211}
      swing_knee: {phi_k_sw: 0.1479379248616584, dphi_k_sw: 0.025709401663580062, bias: -0.13742196432715126}
      stance_ankle: {phi_b: -0.08354519890526205, phi_k_st: -0.005099407348015478, phi_a_st: 0.13064062344389193, phi_a_sw: 0.12349921209335576, dphi_t_st: -0.014907052482905568, dphi_il: 0.008492842397502816, dphi_k_st: -0.09160442176352433, dphi_a_st: -0.0012082066535162449, dphi_a_sw: 0.029003261930578894, bias: -0.6079618761640987}
      swing_ankle: {phi_a_sw: 0.05040596079192766, dphi_a_sw: -0.13540192264801337, bias: 0.08635531500310734}
      hip_adduction: {phi_a_st: 0.14259476676568122, dphi_a_st: -0.06614795357894762, phi_roll: 0.0670475290528058, phi_yaw: -0.1094027694281186, phi_add: 0.17429076572307758, dphi_roll: 0.2363558852549108, dphi_yaw: 0.046334710729523616, dphi_add: -0.0222657727036319, bias: 0.21809741196850502}

- generation: 480
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.867658612848776, inter_leg: 1.0296370142283904, stance_knee: 0.9826920990112483, swing_knee: 0.7758604006577238, stance_ankle: 1.092823560069745, swing_ankle: 1.0293795198775073, hip_adduction: 0.896069366154214}
    pd_gains:
      upper_body: {kp: 36.912838169217494, kd: 1.0637180788224145}
      inter_leg: {kp: 28.084546722683633, kd: 0.25828327378529015}
      stance_knee: {kp: 39.560753879554554, kd: 1.2917132039784767}
      swing_knee: {kp: 2.7750521880765673, kd: 0.04805387823502434}
      stance_ankle: {kp: 34.47352078243737, kd: 0.3702917049639762}
      swing_ankle: {kp: 6.871876020319115, kd: 0.3818015386777657}
      hip_adduction: {kp: 15.41219640309384, kd: 1.0263702323078168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0663391430160035, phi_a_st: -0.42872435020514316, dphi_b: -0.025427332317947297, dphi_k_st: 0.10500355184019587, dphi_k_sw: 0.002252800540462329, dphi_a_st: 0.06705144353403131, bias: -0.484749874872521}
      inter_leg: {phi_t_st: 0.02783648459124272, phi_il: -0.0019117670817664478, phi_k_st: 0.04703191978376484, phi_k_sw: -0.15763306994251067, phi_a_st: 0.09316263194983256, dphi_il: -0.2607155467974769, bias: 0.5053115784172703}
      stance_knee: {phi_k_st: -0.08267118505064584, dphi_k_st: 0.18665196629285125, bias: 0.05376876160548144}
      swing_knee: {phi_k_sw: 0.1323868970461522, dphi_k_sw: 0.02777354618068978, bias: -0.1386845588347362}
      stance_ankle: {phi_b: -0.0856496024134018, phi_k_st: -0.0067314408827435866, phi_a_st: 0.16919501251833094, phi_a_sw: 0.13831176345101692, dphi_t_st: -0.024968108671755525, dphi_il: -0.013889218320356223, dphi_k_st: -0.11107942070165783, dphi_a_st: -0.007145043147910099, dphi_a_sw: 0.02224936098060387, bias: -0.5948953808127264}
      swing_ankle: {phi_a_sw: -0.05769487143782513, dphi_a_sw: -0.13102700773563, bias: 0.067300674433389}
      hip_adduction: {phi_a_st: 0.12629691081950659, dphi_a_st: -0.07370920616697536, phi_roll: 0.07012114049190177, phi_yaw: -0.10966631364248353, phi_add: 0.15110589405121058, dphi_roll: 0.23468040160065667, dphi_yaw: 0.05257343884935835, dphi_add: -0.11812726468762676, bias: 0.2167347115964982}

- generation: 481
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8450715290010092, inter_leg: 1.0306472682264942, stance_knee: 0.9904337392396495, swing_knee: 0.7808255797522218, stance_ankle: 1.0950347577337896, swing_ankle: 1.0100579775147973, hip_adduction: 0.8915411637287891}
    pd_gains:
      upper_body: {kp: 36.93460983832684, kd: 1.0645415956564057}
      inter_leg: {kp: 28.084546722683633, kd: 0.26982949690737057}
      stance_knee: {kp: 39.54253935740559, kd: 1.2940411269448644}
      swing_knee: {kp: 2.7765127634870934, kd: 0.0700321341636546}
      stance_ankle: {kp: 34.47352078243737, kd: 0.37246002730039357}
      swing_ankle: {kp: 6.873838552624221, kd: 0.3960696963852474}
      hip_adduction: {kp: 15.425700267726267, kd: 1.0263702323078168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06404680561802949, phi_a_st: -0.3964104021469739, dphi_b: -0.03205765771358972, dphi_k_st: 0.07172478622918836, dphi_k_sw: 0.014338351818092208, dphi_a_st: 0.05241780090500649, bias: -0.494485050716331}
      inter_leg: {phi_t_st: 0.029711890174946177, phi_il: 0.031924130203397474, phi_k_st: 0.03915470519620687, phi_k_sw: -0.15763306994251067, phi_a_st: 0.07874268974494245, dphi_il: -0.2783542079894346, bias: 0.5329757747080242}
      stance_knee: {phi_k_st: -0.06787838383297821, dphi_k_st: 0.19224317846237357, bias: 0.057776929116560606}
      swing_knee: {phi_k_sw: 0.14598378391824338, dphi_k_sw: 0.03392609626199615, bias: -0.16288620324525815}
      stance_ankle: {phi_b: -0.07761748079746121, phi_k_st: 0.010817754103286017, phi_a_st: 0.16919501251833094, phi_a_sw: 0.13831176345101692, dphi_t_st: -0.033311644350474325, dphi_il: -0.0034007826554264984, dphi_k_st: -0.09952319873840602, dphi_a_st: 0.010003700840558013, dphi_a_sw: 0.02224936098060387, bias: -0.6004919324355171}
      swing_ankle: {phi_a_sw: -0.05769487143782513, dphi_a_sw: -0.11591008586475153, bias: 0.04324903099737596}
      hip_adduction: {phi_a_st: 0.13522207146645393, dphi_a_st: -0.07021304860833169, phi_roll: 0.07217587859290288, phi_yaw: -0.11794500676945918, phi_add: 0.1593756589787856, dphi_roll: 0.23468040160065667, dphi_yaw: 0.07685822488612129, dphi_add: -0.11622953559441355, bias: 0.22616775616262885}

- generation: 482
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8614176679880687, inter_leg: 1.0214349016966517, stance_knee: 0.967588723586746, swing_knee: 0.7813153001675747, stance_ankle: 1.086368068944466, swing_ankle: 1.0275487999673103, hip_adduction: 0.9003869150166842}
    pd_gains:
      upper_body: {kp: 36.89976390017389, kd: 1.0475226370685633}
      inter_leg: {kp: 28.104094329688465, kd: 0.2707832745296936}
      stance_knee: {kp: 39.5516572553228, kd: 1.2836535996775804}
      swing_knee: {kp: 2.766063929945601, kd: 0.05325159772328221}
      stance_ankle: {kp: 34.51908753087638, kd: 0.35856623324850545}
      swing_ankle: {kp: 6.8654928470125665, kd: 0.36859338859203367}
      hip_adduction: {kp: 15.419439284419182, kd: 1.0432098016515958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07541225192947486, phi_a_st: -0.3974654997108554, dphi_b: -0.03268735840028157, dphi_k_st: 0.0904656880476085, dphi_k_sw: -0.002722225036800881, dphi_a_st: 0.06389538928410807, bias: -0.4874083716521311}
      inter_leg: {phi_t_st: 0.029939630408676428, phi_il: 0.048408847777755934, phi_k_st: 0.0592425529946027, phi_k_sw: -0.17203314145715287, phi_a_st: 0.09224689521324547, dphi_il: -0.26472427385479197, bias: 0.5262387999581569}
      stance_knee: {phi_k_st: -0.07826539308843407, dphi_k_st: 0.21088636256213117, bias: 0.062461424849320546}
      swing_knee: {phi_k_sw: 0.13466354957000712, dphi_k_sw: 0.03479770301929782, bias: -0.14306960578063105}
      stance_ankle: {phi_b: -0.07642662994815641, phi_k_st: 0.0033320501563377704, phi_a_st: 0.1460360888328502, phi_a_sw: 0.13427166244700547, dphi_t_st: -0.00630133611141537, dphi_il: 0.008153363738591886, dphi_k_st: -0.033544707860157084, dphi_a_st: -0.010878447454538946, dphi_a_sw: 0.01997774115906982, bias: -0.5958044607550824}
      swing_ankle: {phi_a_sw: 0.06057323459991774, dphi_a_sw: -0.11009581700345801, bias: 0.0740401559026998}
      hip_adduction: {phi_a_st: 0.1553392020007757, dphi_a_st: -0.057520907676100595, phi_roll: 0.052654119607623284, phi_yaw: -0.11600086158200673, phi_add: 0.1470909648215516, dphi_roll: 0.2281156363022905, dphi_yaw: 0.028510356159475603, dphi_add: -0.09692684079201176, bias: 0.2140671082912474}

- generation: 483
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8673534160080101, inter_leg: 0.9775699612724313, stance_knee: 0.9767726218309883, swing_knee: 0.8142838559358263, stance_ankle: 1.0911510271712899, swing_ankle: 1.0336117519362218, hip_adduction: 0.8960966940802143}
    pd_gains:
      upper_body: {kp: 36.91724240924459, kd: 1.041303923018231}
      inter_leg: {kp: 28.087618197208243, kd: 0.26359107130290904}
      stance_knee: {kp: 39.55550673811737, kd: 1.2989677659734202}
      swing_knee: {kp: 2.789578949309072, kd: 0.06065883650489424}
      stance_ankle: {kp: 34.491865423556554, kd: 0.3975842778547765}
      swing_ankle: {kp: 6.877812807121994, kd: 0.34959991421408904}
      hip_adduction: {kp: 15.412526396190088, kd: 1.0272421546393624}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06128734137575076, phi_a_st: -0.4051303794580538, dphi_b: -0.018345474367993407, dphi_k_st: 0.10573124941255528, dphi_k_sw: 0.0065739774932798, dphi_a_st: 0.06254986564728014, bias: -0.4646619229742393}
      inter_leg: {phi_t_st: 0.02906409755836071, phi_il: -0.002426679962536577, phi_k_st: 0.05208136052909142, phi_k_sw: -0.1501312023534035, phi_a_st: 0.08666921388970068, dphi_il: -0.2618469190471915, bias: 0.5129677452392813}
      stance_knee: {phi_k_st: -0.08067689142401091, dphi_k_st: 0.18586498363886755, bias: 0.05998172838374584}
      swing_knee: {phi_k_sw: 0.15606454105010917, dphi_k_sw: 0.029210427794083404, bias: -0.16641387359069132}
      stance_ankle: {phi_b: -0.08034260450959356, phi_k_st: -0.0016723082013257434, phi_a_st: 0.12332070130476432, phi_a_sw: 0.09282720269067495, dphi_t_st: -0.009377800888196623, dphi_il: 0.02252175983174491, dphi_k_st: -0.09575714301527471, dphi_a_st: -0.0014960583418590898, dphi_a_sw: 0.02315411499389518, bias: -0.5980880448807694}
      swing_ankle: {phi_a_sw: 0.0565584374126012, dphi_a_sw: -0.12743320095844304, bias: 0.09677875446714526}
      hip_adduction: {phi_a_st: 0.14162903537100857, dphi_a_st: -0.0908683721820407, phi_roll: 0.06408640498391681, phi_yaw: -0.12138193548402201, phi_add: 0.16784881439781874, dphi_roll: 0.23475210043888406, dphi_yaw: 0.04574535103722247, dphi_add: -0.11133195183281804, bias: 0.213722088985015}

- generation: 484
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.883817300648784, inter_leg: 0.9845073184585189, stance_knee: 0.9952497500620158, swing_knee: 0.7691447292678042, stance_ankle: 1.0806528100943065, swing_ankle: 1.020602714001046, hip_adduction: 0.8814333580261743}
    pd_gains:
      upper_body: {kp: 36.93904169303741, kd: 1.047464290667334}
      inter_leg: {kp: 28.098274866354622, kd: 0.29409358911726635}
      stance_knee: {kp: 39.612041472632825, kd: 1.2917344371080877}
      swing_knee: {kp: 2.778771951500886, kd: 0.04512118285907581}
      stance_ankle: {kp: 34.48668505746251, kd: 0.3782824510708492}
      swing_ankle: {kp: 6.86204573113197, kd: 0.39658421771957897}
      hip_adduction: {kp: 15.399504397084215, kd: 1.01183889461409}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06996438781022221, phi_a_st: -0.42082554645853204, dphi_b: -0.035795465492072076, dphi_k_st: 0.08676982079852064, dphi_k_sw: 0.00555184402410974, dphi_a_st: 0.05689866245280956, bias: -0.499085942778944}
      inter_leg: {phi_t_st: 0.024725200477612, phi_il: 0.028435756897575812, phi_k_st: 0.050224019342018505, phi_k_sw: -0.16605744409225087, phi_a_st: 0.13012972824658417, dphi_il: -0.2700695444652383, bias: 0.5378125096703491}
      stance_knee: {phi_k_st: -0.06245888327466252, dphi_k_st: 0.22993283310406484, bias: 0.05403520885404308}
      swing_knee: {phi_k_sw: 0.14645689276068746, dphi_k_sw: 0.029040768185442246, bias: -0.15248508229166727}
      stance_ankle: {phi_b: -0.07471262647664619, phi_k_st: 0.009887191414149525, phi_a_st: 0.15469541976764914, phi_a_sw: 0.145254051180648, dphi_t_st: -0.034869977816745695, dphi_il: -0.023209379983636237, dphi_k_st: -0.08577218312682819, dphi_a_st: 0.014369110928490815, dphi_a_sw: 0.01825363672661698, bias: -0.602622873005524}
      swing_ankle: {phi_a_sw: 0.055391014981694756, dphi_a_sw: -0.0970745823698592, bias: 0.07019595613295876}
      hip_adduction: {phi_a_st: 0.1378497754762814, dphi_a_st: -0.07510758287721749, phi_roll: 0.07426018872645912, phi_yaw: -0.09629374211596774, phi_add: 0.1851145908576596, dphi_roll: 0.22222740952378991, dphi_yaw: 0.03455714467450493, dphi_add: -0.003581705836379451, bias: 0.2110816039351012}

- generation: 485
  genotype: |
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

- generation: 486
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9167025139280819, inter_leg: 1.0398880156353867, stance_knee: 0.9728029671591337, swing_knee: 0.8065286842969686, stance_ankle: 1.0978162656635297, swing_ankle: 0.9894307404140814, hip_adduction: 0.8990743627482606}
    pd_gains:
      upper_body: {kp: 36.90586137745397, kd: 1.0452457359027794}
      inter_leg: {kp: 28.095839479879217, kd: 0.2887844347952786}
      stance_knee: {kp: 39.54065189103983, kd: 1.2943150816397588}
      swing_knee: {kp: 2.7464153218518046, kd: 0.04734174205237107}
      stance_ankle: {kp: 34.47932861396224, kd: 0.37847982596581137}
      swing_ankle: {kp: 6.843688153094539, kd: 0.3635705791768532}
      hip_adduction: {kp: 15.40001044572407, kd: 1.0205745449626369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.04991435557218974, phi_a_st: -0.4206549000205568, dphi_b: -0.034213651760380936, dphi_k_st: 0.10851697146124732, dphi_k_sw: -0.01551067199017949, dphi_a_st: 0.05529696870364788, bias: -0.5184523160438257}
      inter_leg: {phi_t_st: 0.015036252130196803, phi_il: 0.018599183899948118, phi_k_st: 0.06328912425367426, phi_k_sw: -0.17648843816998722, phi_a_st: 0.11856627446097617, dphi_il: -0.26385415355964353, bias: 0.505041057780334}
      stance_knee: {phi_k_st: -0.07153263266641154, dphi_k_st: 0.1816413825290367, bias: 0.05427045458978992}
      swing_knee: {phi_k_sw: 0.14981896412009696, dphi_k_sw: 0.0301895144983835, bias: -0.141956715439998}
      stance_ankle: {phi_b: -0.08109389973563588, phi_k_st: 0.02108275429995083, phi_a_st: 0.16836316982576907, phi_a_sw: 0.13656699169413397, dphi_t_st: -0.032616761744105806, dphi_il: -0.021916545183630058, dphi_k_st: -0.09345154938297481, dphi_a_st: 0.01617498235687352, dphi_a_sw: 0.007758890719777431, bias: -0.6061939584609123}
      swing_ankle: {phi_a_sw: 0.04324388944578317, dphi_a_sw: -0.132615719653442, bias: 0.05199617806449097}
      hip_adduction: {phi_a_st: 0.11498163492935916, dphi_a_st: -0.06300820238885407, phi_roll: 0.06584428545244587, phi_yaw: -0.11321069740396608, phi_add: 0.1590267358812977, dphi_roll: 0.24236714630555936, dphi_yaw: 0.04709329098590871, dphi_add: -0.13777006181900436, bias: 0.20132277498308065}

- generation: 487
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8620552452168744, inter_leg: 1.0049687143980863, stance_knee: 0.9520924694658687, swing_knee: 0.8287699511475074, stance_ankle: 1.0986751375663826, swing_ankle: 1.0535448261308236, hip_adduction: 0.8810476524963384}
    pd_gains:
      upper_body: {kp: 36.92021378925437, kd: 1.1196259747916564}
      inter_leg: {kp: 28.10966942252238, kd: 0.28791305930775557}
      stance_knee: {kp: 39.55066089221895, kd: 1.2914435342168287}
      swing_knee: {kp: 2.77985453324753, kd: 0.047125732362474394}
      stance_ankle: {kp: 34.52946468605645, kd: 0.36592374798074434}
      swing_ankle: {kp: 6.859993876077112, kd: 0.3463748328288102}
      hip_adduction: {kp: 15.41706517040228, kd: 1.032366918007036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.07630935646190112, phi_a_st: -0.41549947481849525, dphi_b: -0.0307679987921997, dphi_k_st: 0.07153365602013036, dphi_k_sw: 0.0026699061783749794, dphi_a_st: 0.07271826818660436, bias: -0.4855613230499725}
      inter_leg: {phi_t_st: 0.035155080053068714, phi_il: 0.036950172604602996, phi_k_st: 0.05890725604614282, phi_k_sw: -0.1742623506218154, phi_a_st: 0.1231492074752255, dphi_il: -0.2845689612520867, bias: 0.53518209174903}
      stance_knee: {phi_k_st: -0.08159893668446014, dphi_k_st: 0.22002209392814642, bias: 0.07641299976615731}
      swing_knee: {phi_k_sw: 0.14039232391626294, dphi_k_sw: 0.05669993077663643, bias: -0.1769030105902781}
      stance_ankle: {phi_b: -0.07621668229075548, phi_k_st: 0.014569738572292639, phi_a_st: 0.15784483355054393, phi_a_sw: 0.11778712769228115, dphi_t_st: 0.009935905806415636, dphi_il: -0.01914134871578267, dphi_k_st: -0.13144146850017013, dphi_a_st: 0.013760939427492045, dphi_a_sw: 0.024080163699068825, bias: -0.5873550352941498}
      swing_ankle: {phi_a_sw: 0.07000334539354432, dphi_a_sw: -0.14153453342044672, bias: 0.08447467732948352}
      hip_adduction: {phi_a_st: 0.1682155605849393, dphi_a_st: -0.06400780868371633, phi_roll: 0.03688375960127015, phi_yaw: -0.13074695059106067, phi_add: 0.16923306638036673, dphi_roll: 0.22323049223549504, dphi_yaw: 0.07221355354605291, dphi_add: -0.11431499136403646, bias: 0.20529947237313997}

- generation: 488
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8670523771873985, inter_leg: 0.9856631056838874, stance_knee: 0.9535732001144277, swing_knee: 0.8234313462296055, stance_ankle: 1.1058906783145852, swing_ankle: 1.0110675534793951, hip_adduction: 0.8793507359919372}
    pd_gains:
      upper_body: {kp: 36.91371588844662, kd: 1.1380954705869346}
      inter_leg: {kp: 28.089018495292905, kd: 0.2970630221433161}
      stance_knee: {kp: 39.55477173050927, kd: 1.2799611156529942}
      swing_knee: {kp: 2.781697450345066, kd: 0.056864214955923205}
      stance_ankle: {kp: 34.53808389292345, kd: 0.3873269292742167}
      swing_ankle: {kp: 6.860008754311846, kd: 0.3882613654839634}
      hip_adduction: {kp: 15.419889320589743, kd: 1.036663022914417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06582327737241102, phi_a_st: -0.40551607869581224, dphi_b: -0.02925270968731298, dphi_k_st: 0.06575167336251322, dphi_k_sw: 0.011599771465831908, dphi_a_st: 0.06828882207220625, bias: -0.4875536051778248}
      inter_leg: {phi_t_st: 0.04950714857600269, phi_il: 0.02289513728622429, phi_k_st: 0.04671954906273965, phi_k_sw: -0.1789514292423213, phi_a_st: 0.12350235404940213, dphi_il: -0.26583985481098577, bias: 0.549640685753353}
      stance_knee: {phi_k_st: -0.047223754865770566, dphi_k_st: 0.21374935500584308, bias: 0.0539962300490585}
      swing_knee: {phi_k_sw: 0.15824914040484211, dphi_k_sw: 0.053455803435019975, bias: -0.17606834028240934}
      stance_ankle: {phi_b: -0.08029501991353667, phi_k_st: 0.002809654592130035, phi_a_st: 0.15644395337631434, phi_a_sw: 0.11758454582151869, dphi_t_st: -0.006599259016650577, dphi_il: -0.019598594272662584, dphi_k_st: -0.12793215257561777, dphi_a_st: 0.001201517560434932, dphi_a_sw: 0.00850191876071805, bias: -0.5967138188807948}
      swing_ankle: {phi_a_sw: 0.07523441850955286, dphi_a_sw: -0.1453244971040254, bias: 0.07661476187304472}
      hip_adduction: {phi_a_st: 0.1191012738439702, dphi_a_st: -0.06723770801298806, phi_roll: 0.0454052285410048, phi_yaw: -0.09007611609297488, phi_add: 0.17559595688423846, dphi_roll: 0.22537037264929322, dphi_yaw: 0.07388623340750713, dphi_add: -0.1369511000367254, bias: 0.21644289607833386}

- generation: 489
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.865250047343783, inter_leg: 0.9873592129420349, stance_knee: 0.9547165629777505, swing_knee: 0.8211474240919395, stance_ankle: 1.0961743248957105, swing_ankle: 1.0136540129530416, hip_adduction: 0.8736289534173197}
    pd_gains:
      upper_body: {kp: 36.91374092765879, kd: 1.1368045820936719}
      inter_leg: {kp: 28.08217353904391, kd: 0.30157890512846075}
      stance_knee: {kp: 39.55496817827755, kd: 1.2767074945585737}
      swing_knee: {kp: 2.7895533477039107, kd: 0.05561851331323771}
      stance_ankle: {kp: 34.547141680644145, kd: 0.3839134378966185}
      swing_ankle: {kp: 6.860982937209729, kd: 0.3976993723695116}
      hip_adduction: {kp: 15.422659364273915, kd: 1.0340621977051103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06923514074540939, phi_a_st: -0.4061605652306371, dphi_b: -0.027410899578295816, dphi_k_st: 0.07003764079326656, dphi_k_sw: 0.006840428737718411, dphi_a_st: 0.06669581416625166, bias: -0.49279434544284206}
      inter_leg: {phi_t_st: 0.05082953016313082, phi_il: 0.027051654260200262, phi_k_st: 0.04532946887079149, phi_k_sw: -0.1766305301820086, phi_a_st: 0.1225172493705789, dphi_il: -0.26895635033391174, bias: 0.5458518811826053}
      stance_knee: {phi_k_st: -0.03861524925795286, dphi_k_st: 0.2146015154008605, bias: 0.058674786776243264}
      swing_knee: {phi_k_sw: 0.1596462022196742, dphi_k_sw: 0.052600569495229565, bias: -0.17626671710947228}
      stance_ankle: {phi_b: -0.0846524540552071, phi_k_st: -0.0002634233670831907, phi_a_st: 0.15606291953116616, phi_a_sw: 0.11633834757347881, dphi_t_st: -0.013602908825725488, dphi_il: -0.01590306392676851, dphi_k_st: -0.12581635862149834, dphi_a_st: -0.00613267128768977, dphi_a_sw: 0.012005676615027334, bias: -0.5988530125473357}
      swing_ankle: {phi_a_sw: 0.07830074535383787, dphi_a_sw: -0.14956631969725886, bias: 0.07920273223900799}
      hip_adduction: {phi_a_st: 0.12418679594588095, dphi_a_st: -0.06095710507766575, phi_roll: 0.05015710252475218, phi_yaw: -0.0924516451820426, phi_add: 0.17981462548499036, dphi_roll: 0.22765884510038692, dphi_yaw: 0.07756567369438212, dphi_add: -0.14166582891079857, bias: 0.22814301264000839}

- generation: 490
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8597898131177625, inter_leg: 0.9859665136898869, stance_knee: 1.0041512430403705, swing_knee: 0.8385061004535165, stance_ankle: 1.0959208384504744, swing_ankle: 1.0075257888220963, hip_adduction: 0.8927010688330567}
    pd_gains:
      upper_body: {kp: 36.926051252438235, kd: 1.1399580959062519}
      inter_leg: {kp: 28.084537262586412, kd: 0.2953674009627863}
      stance_knee: {kp: 39.56894702673462, kd: 1.2876801681446084}
      swing_knee: {kp: 2.770358585911473, kd: 0.05789674537838293}
      stance_ankle: {kp: 34.50397909428265, kd: 0.3775380940275346}
      swing_ankle: {kp: 6.851869478443925, kd: 0.4009861453593973}
      hip_adduction: {kp: 15.41673336191322, kd: 1.0353249054810867}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06625421206709936, phi_a_st: -0.41568628360714177, dphi_b: -0.030915875888598423, dphi_k_st: 0.07748527363015249, dphi_k_sw: 0.022542282590716726, dphi_a_st: 0.06453166496733063, bias: -0.49854345511532966}
      inter_leg: {phi_t_st: 0.05226734818766243, phi_il: 0.02956292107158919, phi_k_st: 0.030368060446290458, phi_k_sw: -0.138847896470751, phi_a_st: 0.13466996504304704, dphi_il: -0.2557653905403251, bias: 0.5516064761888082}
      stance_knee: {phi_k_st: -0.056878422592601736, dphi_k_st: 0.23650893879407764, bias: 0.06429796810078095}
      swing_knee: {phi_k_sw: 0.1590412263008938, dphi_k_sw: 0.024926224773957426, bias: -0.1617950786585285}
      stance_ankle: {phi_b: -0.07598493846819836, phi_k_st: 0.004046324321660727, phi_a_st: 0.15523561191051155, phi_a_sw: 0.1768592858254048, dphi_t_st: -0.02008226654017664, dphi_il: -0.0011093569725815248, dphi_k_st: -0.14129789321955222, dphi_a_st: 0.0005111886761599451, dphi_a_sw: 0.02197071872148422, bias: -0.5931002788990462}
      swing_ankle: {phi_a_sw: 0.063444822040887, dphi_a_sw: -0.10050535057038376, bias: 0.08218813896613103}
      hip_adduction: {phi_a_st: 0.111351882886273, dphi_a_st: -0.040281170059327874, phi_roll: 0.09764704360660063, phi_yaw: -0.09033177069694193, phi_add: 0.1865314211933968, dphi_roll: 0.23867709652297514, dphi_yaw: 0.06534840894912178, dphi_add: -0.14003086432496678, bias: 0.21632572583093154}

- generation: 491
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8617416680049556, inter_leg: 1.007906024839927, stance_knee: 1.004302348348716, swing_knee: 0.805839648094161, stance_ankle: 1.1136686376533618, swing_ankle: 1.0623235740575108, hip_adduction: 0.8976686870615537}
    pd_gains:
      upper_body: {kp: 36.939784809822015, kd: 1.1287063095578822}
      inter_leg: {kp: 28.10622695673341, kd: 0.29432507023829757}
      stance_knee: {kp: 39.574649752871785, kd: 1.2749484617978546}
      swing_knee: {kp: 2.789297774972663, kd: 0.05722526555707169}
      stance_ankle: {kp: 34.49593328603116, kd: 0.38575820960804713}
      swing_ankle: {kp: 6.849293338904491, kd: 0.3968058248062821}
      hip_adduction: {kp: 15.423872127828906, kd: 1.0217584572830158}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06480589733043642, phi_a_st: -0.40575894304675364, dphi_b: -0.0339151062965463, dphi_k_st: 0.0827846176194075, dphi_k_sw: 0.02308695837144257, dphi_a_st: 0.07060111982834741, bias: -0.48069814190004767}
      inter_leg: {phi_t_st: 0.0524778682384754, phi_il: 0.023032992913189214, phi_k_st: 0.07589533024612295, phi_k_sw: -0.14429655815316283, phi_a_st: 0.1338034074935908, dphi_il: -0.26146998598335747, bias: 0.5194110534306111}
      stance_knee: {phi_k_st: -0.0866427669507224, dphi_k_st: 0.2344487485565646, bias: 0.06765243599886857}
      swing_knee: {phi_k_sw: 0.15156715695633743, dphi_k_sw: 0.02974006532824863, bias: -0.15692749599447123}
      stance_ankle: {phi_b: -0.07526236064980993, phi_k_st: 0.004654488543608336, phi_a_st: 0.1639124401436021, phi_a_sw: 0.13368416885662662, dphi_t_st: -0.0199092364307515, dphi_il: -0.0017002081227260445, dphi_k_st: -0.1390743013686336, dphi_a_st: 0.012602861217826647, dphi_a_sw: 0.03119434649508611, bias: -0.5869373611276155}
      swing_ankle: {phi_a_sw: 0.07093469963140947, dphi_a_sw: -0.10578633310361069, bias: 0.06949870962834961}
      hip_adduction: {phi_a_st: 0.11482048174064796, dphi_a_st: -0.03890325884485887, phi_roll: 0.10509956858417144, phi_yaw: -0.09057076673930953, phi_add: 0.1789691642453729, dphi_roll: 0.2709726041191675, dphi_yaw: 0.0643459089376009, dphi_add: -0.1467839072958295, bias: 0.20771128722273988}

- generation: 492
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8670523771873985, inter_leg: 0.9744925228346828, stance_knee: 1.00764325282027, swing_knee: 0.8102622023029732, stance_ankle: 1.104593125016773, swing_ankle: 1.0411642502607354, hip_adduction: 0.8983919428428734}
    pd_gains:
      upper_body: {kp: 36.93687867444093, kd: 1.1239893375535488}
      inter_leg: {kp: 28.1046281213128, kd: 0.2911306191918094}
      stance_knee: {kp: 39.566786996206595, kd: 1.271258212687487}
      swing_knee: {kp: 2.787304986111908, kd: 0.056864214955923205}
      stance_ankle: {kp: 34.48836381903851, kd: 0.35165973425184704}
      swing_ankle: {kp: 6.84891550042702, kd: 0.37009412645926965}
      hip_adduction: {kp: 15.415687491330658, kd: 1.0259952295222123}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.05749618747689421, phi_a_st: -0.4065427890196036, dphi_b: -0.03157140683066375, dphi_k_st: 0.1133227161618241, dphi_k_sw: 0.01783965124906625, dphi_a_st: 0.08037649856417975, bias: -0.5026951574158874}
      inter_leg: {phi_t_st: 0.031480733452539544, phi_il: 0.05341477748040748, phi_k_st: 0.028093137607545123, phi_k_sw: -0.16381870871744747, phi_a_st: 0.13509380427251008, dphi_il: -0.25193919175703244, bias: 0.5547122413499258}
      stance_knee: {phi_k_st: -0.08309343862395734, dphi_k_st: 0.1704551624543185, bias: 0.055545783160253256}
      swing_knee: {phi_k_sw: 0.1553346721645752, dphi_k_sw: 0.02624754142215252, bias: -0.1543948350063085}
      stance_ankle: {phi_b: -0.0636210828780916, phi_k_st: 0.002809654592130035, phi_a_st: 0.15657755784712374, phi_a_sw: 0.1772215836847047, dphi_t_st: -0.04294135114033033, dphi_il: 0.00771047429642019, dphi_k_st: -0.12495047645450733, dphi_a_st: 0.004098920191083433, dphi_a_sw: 0.02747922150071345, bias: -0.6103352524080506}
      swing_ankle: {phi_a_sw: -0.04660265377406467, dphi_a_sw: -0.14110187928546084, bias: 0.07661476187304472}
      hip_adduction: {phi_a_st: 0.16978398881988213, dphi_a_st: -0.05762601823927098, phi_roll: 0.07027930491709047, phi_yaw: -0.09752316955164611, phi_add: 0.16060615587512123, dphi_roll: 0.2259687909288708, dphi_yaw: 0.0696031217891944, dphi_add: -0.13216053010576828, bias: 0.20890288871903326}

- generation: 493
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8574622503163358, inter_leg: 0.9952283698648343, stance_knee: 1.0006704041749435, swing_knee: 0.828784606259599, stance_ankle: 1.0804289264307088, swing_ankle: 1.022238084172822, hip_adduction: 0.8593739624971937}
    pd_gains:
      upper_body: {kp: 36.91193977801889, kd: 1.1563414052702254}
      inter_leg: {kp: 28.107853436640823, kd: 0.28289524146456374}
      stance_knee: {kp: 39.55191648606638, kd: 1.279652576365314}
      swing_knee: {kp: 2.775440025183036, kd: 0.05850975537111133}
      stance_ankle: {kp: 34.536724825970815, kd: 0.3890873915573983}
      swing_ankle: {kp: 6.881497606842385, kd: 0.4028283029226286}
      hip_adduction: {kp: 15.414853205338835, kd: 1.0118139492512017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06668093693444871, phi_a_st: -0.42379987379744277, dphi_b: -0.030877851544116725, dphi_k_st: 0.09140252787317268, dphi_k_sw: 0.006759067617151466, dphi_a_st: 0.06849781838319038, bias: -0.5182911562986446}
      inter_leg: {phi_t_st: 0.018409533918553947, phi_il: 0.028089947974334624, phi_k_st: 0.03236108075990082, phi_k_sw: -0.17405476384903093, phi_a_st: 0.13344149350260617, dphi_il: -0.2629176597205131, bias: 0.5582216638882009}
      stance_knee: {phi_k_st: -0.06950810748082528, dphi_k_st: 0.2358691699588092, bias: 0.052390618320198284}
      swing_knee: {phi_k_sw: 0.15722204817153576, dphi_k_sw: 0.05296357579360208, bias: -0.14420027048207912}
      stance_ankle: {phi_b: -0.08878258412170241, phi_k_st: -0.013089953077551985, phi_a_st: 0.15092811089003852, phi_a_sw: 0.1350959358362836, dphi_t_st: -0.011572023500647247, dphi_il: -0.01561195894384426, dphi_k_st: -0.13394394489874062, dphi_a_st: 0.019828370226114903, dphi_a_sw: 0.015061297344290445, bias: -0.5980204764883276}
      swing_ankle: {phi_a_sw: 0.03903328954321486, dphi_a_sw: -0.1458275311387119, bias: 0.08923056425674038}
      hip_adduction: {phi_a_st: 0.15810574910566338, dphi_a_st: -0.0801606960018969, phi_roll: 0.09454837056767182, phi_yaw: -0.1243708528779069, phi_add: 0.1860363867230848, dphi_roll: 0.2295285467447852, dphi_yaw: 0.04276998870221968, dphi_add: -0.13081067660854623, bias: 0.2219696801434276}

- generation: 494
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8824368217228521, inter_leg: 0.9725961093315441, stance_knee: 1.0065505846696046, swing_knee: 0.825420246120693, stance_ankle: 1.0789233935377374, swing_ankle: 1.0405679649588349, hip_adduction: 0.9005842411411129}
    pd_gains:
      upper_body: {kp: 36.92555371601833, kd: 1.115180765753349}
      inter_leg: {kp: 28.109019706757156, kd: 0.2941265570101702}
      stance_knee: {kp: 39.55355449432204, kd: 1.2552148245621988}
      swing_knee: {kp: 2.786677535846581, kd: 0.042354567791765704}
      stance_ankle: {kp: 34.48404337719301, kd: 0.3761598020251479}
      swing_ankle: {kp: 6.858560869466421, kd: 0.39128539492800196}
      hip_adduction: {kp: 15.423979449144134, kd: 1.023437049175441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.049274083530987355, phi_a_st: -0.429007050477324, dphi_b: -0.03128993101133447, dphi_k_st: 0.11710990604052512, dphi_k_sw: 0.01842604459751139, dphi_a_st: 0.06821921565261854, bias: -0.5083701655590134}
      inter_leg: {phi_t_st: 0.03431997627812995, phi_il: 0.024624167641266948, phi_k_st: 0.044598739097016685, phi_k_sw: -0.1685791806887268, phi_a_st: 0.13581034716054805, dphi_il: -0.237289123868091, bias: 0.5208256419871311}
      stance_knee: {phi_k_st: -0.05289381127633788, dphi_k_st: 0.14923749804660327, bias: 0.06116011503020358}
      swing_knee: {phi_k_sw: 0.13213304512538404, dphi_k_sw: 0.022398174432953607, bias: -0.15144152418846177}
      stance_ankle: {phi_b: -0.09073705707024732, phi_k_st: 0.019461192139292666, phi_a_st: 0.14386551286814864, phi_a_sw: 0.11347938532739577, dphi_t_st: -0.0039865878772436004, dphi_il: -0.042907664002235904, dphi_k_st: -0.13896257123814937, dphi_a_st: 0.008244718103715923, dphi_a_sw: 0.0019987023783061717, bias: -0.6039932133877995}
      swing_ankle: {phi_a_sw: 0.0665724557575165, dphi_a_sw: -0.13906128139824733, bias: 0.06699060815431966}
      hip_adduction: {phi_a_st: 0.17370171636773948, dphi_a_st: -0.07627505342630372, phi_roll: 0.05404243163829988, phi_yaw: -0.13579924661272263, phi_add: 0.1684015091229694, dphi_roll: 0.22999114761899467, dphi_yaw: 0.07038554787190648, dphi_add: -0.14404316023947136, bias: 0.21850122424254242}

- generation: 495
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8753454491387043, inter_leg: 0.9707086495745496, stance_knee: 0.9907356556030518, swing_knee: 0.8387815842928249, stance_ankle: 1.0878273416820232, swing_ankle: 1.040125049529434, hip_adduction: 0.8840283770412417}
    pd_gains:
      upper_body: {kp: 36.94714619984119, kd: 1.1331007890925568}
      inter_leg: {kp: 28.112459449131197, kd: 0.3006535500479853}
      stance_knee: {kp: 39.55552819705579, kd: 1.2742086741879335}
      swing_knee: {kp: 2.798397554266698, kd: 0.05229689373979806}
      stance_ankle: {kp: 34.494941144724535, kd: 0.3775487182317059}
      swing_ankle: {kp: 6.847699020027913, kd: 0.39457566113798614}
      hip_adduction: {kp: 15.41398905169511, kd: 1.0144787954773606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06932335515092944, phi_a_st: -0.4093137353798031, dphi_b: -0.009889255272361196, dphi_k_st: 0.13016268270565096, dphi_k_sw: 0.015411604722470898, dphi_a_st: 0.04732783928038022, bias: -0.4625548539299948}
      inter_leg: {phi_t_st: 0.03992647436985938, phi_il: 0.030635542882323567, phi_k_st: 0.041710419074922414, phi_k_sw: -0.14957342223542158, phi_a_st: 0.129096407361832, dphi_il: -0.2623461606367648, bias: 0.5212725931798315}
      stance_knee: {phi_k_st: -0.06191311203816657, dphi_k_st: 0.2286158059383678, bias: 0.05773530989436981}
      swing_knee: {phi_k_sw: 0.15386803638178462, dphi_k_sw: 0.032791254434900136, bias: -0.15867675086671648}
      stance_ankle: {phi_b: -0.07332351107954126, phi_k_st: 0.013882809119162422, phi_a_st: 0.1387458265130375, phi_a_sw: 0.1256459639967326, dphi_t_st: 0.0026398111454124865, dphi_il: 0.00681641694420306, dphi_k_st: -0.10203128753044674, dphi_a_st: -0.006894477202479581, dphi_a_sw: 0.04033552679647742, bias: -0.5915572610660019}
      swing_ankle: {phi_a_sw: 0.04039901593450193, dphi_a_sw: -0.12325805727362088, bias: 0.093840446939692}
      hip_adduction: {phi_a_st: 0.16974981425866031, dphi_a_st: -0.06209538212693294, phi_roll: 0.06687620897235147, phi_yaw: -0.12786509445307923, phi_add: 0.16299424481147523, dphi_roll: 0.21660685301910992, dphi_yaw: 0.04462648737651529, dphi_add: -0.10202490363273521, bias: 0.21613920371185655}

- generation: 496
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8921241906598312, inter_leg: 0.9767732560857049, stance_knee: 0.9888995065618856, swing_knee: 0.8195738500731226, stance_ankle: 1.1066510920558006, swing_ankle: 1.040129780022304, hip_adduction: 0.8892728501061352}
    pd_gains:
      upper_body: {kp: 36.90912806958576, kd: 1.119944861227287}
      inter_leg: {kp: 28.105633191210654, kd: 0.28385547660464866}
      stance_knee: {kp: 39.56419798818122, kd: 1.2771807000307331}
      swing_knee: {kp: 2.7707861901712065, kd: 0.06542840305453433}
      stance_ankle: {kp: 34.49353391684923, kd: 0.37030629161024425}
      swing_ankle: {kp: 6.8617661107847265, kd: 0.40067792433107813}
      hip_adduction: {kp: 15.421559007972942, kd: 1.0332050303898297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06895797011156089, phi_a_st: -0.41306360625905897, dphi_b: -0.02610498654822333, dphi_k_st: 0.09292781283729996, dphi_k_sw: 0.018645005971788357, dphi_a_st: 0.07345401596742106, bias: -0.5023614457455667}
      inter_leg: {phi_t_st: 0.019765619694241305, phi_il: 0.017406135778520473, phi_k_st: 0.01213184031906186, phi_k_sw: -0.13455380975541373, phi_a_st: 0.14524191034610456, dphi_il: -0.266184443883419, bias: 0.5595126310860621}
      stance_knee: {phi_k_st: -0.08569980635627633, dphi_k_st: 0.22382277255155136, bias: 0.08180390648586179}
      swing_knee: {phi_k_sw: 0.14578240015207425, dphi_k_sw: 0.026948543951815052, bias: -0.18059532732892894}
      stance_ankle: {phi_b: -0.0727046432177418, phi_k_st: -0.01404082827946844, phi_a_st: 0.14130036768653728, phi_a_sw: 0.15510657287314894, dphi_t_st: -0.009521427791606146, dphi_il: -0.017292932693441038, dphi_k_st: -0.12206257378447051, dphi_a_st: 0.005046496260232227, dphi_a_sw: 0.02020960670790102, bias: -0.5772474159750659}
      swing_ankle: {phi_a_sw: 0.03526984443162894, dphi_a_sw: -0.13461229348960901, bias: 0.08101848233604131}
      hip_adduction: {phi_a_st: 0.11479983884068896, dphi_a_st: -0.03982380983494653, phi_roll: 0.054050904172975915, phi_yaw: -0.09335093812850138, phi_add: 0.167085396352397, dphi_roll: 0.23287030974167966, dphi_yaw: 0.0696210191344051, dphi_add: -0.16295217596853176, bias: 0.17201317996525226}

- generation: 497
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8442181389700618, inter_leg: 0.9612976137462278, stance_knee: 0.9865759982281154, swing_knee: 0.8225344315294508, stance_ankle: 1.0732214762178995, swing_ankle: 1.0496995449984743, hip_adduction: 0.8767646219931229}
    pd_gains:
      upper_body: {kp: 36.94572970356566, kd: 1.0381330955268295}
      inter_leg: {kp: 28.110071750671512, kd: 0.2889991902875412}
      stance_knee: {kp: 39.559589089244746, kd: 1.3222597257420572}
      swing_knee: {kp: 2.7745262844744927, kd: 0.06945310148350077}
      stance_ankle: {kp: 34.49299594272625, kd: 0.37956974148391015}
      swing_ankle: {kp: 6.830173628951515, kd: 0.390010292864964}
      hip_adduction: {kp: 15.419018719008118, kd: 1.0341539327245484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06160207224155096, phi_a_st: -0.4169118363854178, dphi_b: -0.02599789265221178, dphi_k_st: 0.11539044550437194, dphi_k_sw: 0.028435090445546957, dphi_a_st: 0.0707412613022219, bias: -0.5066458948457744}
      inter_leg: {phi_t_st: 0.03126025659943271, phi_il: 0.01809152876802446, phi_k_st: 0.04927547148554949, phi_k_sw: -0.1649092028412708, phi_a_st: 0.15219740410484536, dphi_il: -0.2724944723588907, bias: 0.5548785930037455}
      stance_knee: {phi_k_st: -0.05247632543296849, dphi_k_st: 0.2222358261321795, bias: 0.048276330865365806}
      swing_knee: {phi_k_sw: 0.16754334048620378, dphi_k_sw: 0.030946257770353192, bias: -0.13593095904886665}
      stance_ankle: {phi_b: -0.09158118731809528, phi_k_st: 0.009873398580219269, phi_a_st: 0.1347610705122153, phi_a_sw: 0.13046630292298747, dphi_t_st: 0.012071005183075922, dphi_il: 0.016354212458872603, dphi_k_st: -0.11151574261457396, dphi_a_st: 0.022840565059427498, dphi_a_sw: 0.010480303774637122, bias: -0.6093058293513881}
      swing_ankle: {phi_a_sw: 0.03682613828124292, dphi_a_sw: -0.1367682015043945, bias: 0.06689101559801733}
      hip_adduction: {phi_a_st: 0.13554139174629093, dphi_a_st: -0.07614764828053788, phi_roll: 0.06414154353624581, phi_yaw: -0.14080440636769057, phi_add: 0.1652373159144091, dphi_roll: 0.21286851622680247, dphi_yaw: 0.08456197686556297, dphi_add: -0.15113878121002305, bias: 0.21481863058471018}

- generation: 498
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8859356447424507, inter_leg: 0.9841201603069432, stance_knee: 1.0129961827252976, swing_knee: 0.8355262126992513, stance_ankle: 1.0697114803634067, swing_ankle: 1.0180962555943234, hip_adduction: 0.9037139302034354}
    pd_gains:
      upper_body: {kp: 36.91428698957593, kd: 1.1163610620818614}
      inter_leg: {kp: 28.102734550799678, kd: 0.3052944788759387}
      stance_knee: {kp: 39.550589817264914, kd: 1.2787466968101755}
      swing_knee: {kp: 2.8052207022798816, kd: 0.04287612262145149}
      stance_ankle: {kp: 34.51090540292199, kd: 0.37552138201318125}
      swing_ankle: {kp: 6.8336755164635585, kd: 0.3795250421703442}
      hip_adduction: {kp: 15.3970102135265, kd: 1.0357438317115755}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.05537867617782844, phi_a_st: -0.40999533478159944, dphi_b: -0.025086374103093563, dphi_k_st: 0.11618748490176514, dphi_k_sw: 0.01459252539111708, dphi_a_st: 0.06589091451770937, bias: -0.4993572082556382}
      inter_leg: {phi_t_st: 0.028667811822087455, phi_il: 0.039644138344968764, phi_k_st: 0.03887182079801882, phi_k_sw: -0.17842146407683165, phi_a_st: 0.13548511406943195, dphi_il: -0.25978600849721317, bias: 0.530750647066235}
      stance_knee: {phi_k_st: -0.04944441547865194, dphi_k_st: 0.22846551391556064, bias: 0.07370908138983052}
      swing_knee: {phi_k_sw: 0.10947833942423309, dphi_k_sw: 0.03792562500357345, bias: -0.15601227413083774}
      stance_ankle: {phi_b: -0.09656120752416787, phi_k_st: -0.005105584421924287, phi_a_st: 0.15407011323965292, phi_a_sw: 0.14033257782074282, dphi_t_st: 0.020583135273589123, dphi_il: -0.014920750955389757, dphi_k_st: -0.057750307584249524, dphi_a_st: 0.0037776776375850413, dphi_a_sw: 0.0012760934328990056, bias: -0.5847502397925435}
      swing_ankle: {phi_a_sw: 0.041134153840118794, dphi_a_sw: -0.11332405506377313, bias: 0.07724187320711372}
      hip_adduction: {phi_a_st: 0.12886832906743537, dphi_a_st: -0.07502892115290294, phi_roll: 0.06933425157681912, phi_yaw: -0.09257021963257227, phi_add: 0.1763197343024522, dphi_roll: 0.21798184054748446, dphi_yaw: 0.07081571287311617, dphi_add: -0.1444036079060613, bias: 0.17394294042203104}

- generation: 499
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8543900874694436, inter_leg: 1.0140498317001707, stance_knee: 1.0243290166017296, swing_knee: 0.8403367648010713, stance_ankle: 1.0960507353112903, swing_ankle: 1.028027333328402, hip_adduction: 0.9125122946784787}
    pd_gains:
      upper_body: {kp: 36.96969106162892, kd: 1.1153086209758916}
      inter_leg: {kp: 28.1151554332063, kd: 0.29499710294573617}
      stance_knee: {kp: 39.61536849947504, kd: 1.2787270087477514}
      swing_knee: {kp: 2.8045696179640194, kd: 0.047247400728316596}
      stance_ankle: {kp: 34.51110365822755, kd: 0.36157940752799267}
      swing_ankle: {kp: 6.852770393842541, kd: 0.35684061537662054}
      hip_adduction: {kp: 15.413006009905247, kd: 1.0319716053763202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.06875244140543235, phi_a_st: -0.3962161802367388, dphi_b: -0.03806219423131667, dphi_k_st: 0.10117570818844952, dphi_k_sw: 0.005876917838017127, dphi_a_st: 0.07835080212904115, bias: -0.48311075207449095}
      inter_leg: {phi_t_st: 0.0071696528869720074, phi_il: 0.033454758088529955, phi_k_st: 0.026173193419111843, phi_k_sw: -0.14706126221479648, phi_a_st: 0.14745464334804856, dphi_il: -0.28316624649394584, bias: 0.5515951115482243}
      stance_knee: {phi_k_st: -0.06656731353498839, dphi_k_st: 0.2259203852282545, bias: 0.06901401047900506}
      swing_knee: {phi_k_sw: 0.15676186044269164, dphi_k_sw: 0.02855519166563068, bias: -0.1849064548289388}
      stance_ankle: {phi_b: -0.09878090021201986, phi_k_st: -0.00472643709961353, phi_a_st: 0.16926213828113426, phi_a_sw: 0.15266077439532705, dphi_t_st: 0.007065391241976927, dphi_il: 0.0007475253308914325, dphi_k_st: -0.12642518986433426, dphi_a_st: 0.0288147063626013, dphi_a_sw: -0.0009280911236378454, bias: -0.5943556132597078}
      swing_ankle: {phi_a_sw: 0.04849917707932157, dphi_a_sw: -0.12867934406911646, bias: 0.06632345027734346}
      hip_adduction: {phi_a_st: 0.09886494419440173, dphi_a_st: -0.028114963271252038, phi_roll: 0.04987012106026406, phi_yaw: -0.12081382410854458, phi_add: 0.16880092033250366, dphi_roll: 0.2299287311737938, dphi_yaw: 0.06251811166352063, dphi_add: -0.1120314242314708, bias: 0.18326243044052729}

