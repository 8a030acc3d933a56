lrwalk_checkpoint: 1
config_hash: ca7e692ce6d41d11
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 221
generation: 221
evaluations: 33150
generation_rows: 221
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807]
previous_elite_fitness: []
elite_generation: [171, 172, 173, 174, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220]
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
    learning_rates: {upper_body: 0.9646514946614194, inter_leg: 1.1209442567182133, stance_knee: 0.9360137225962324, swing_knee: 1.0746372993222888, stance_ankle: 1.0633249142504877, swing_ankle: 1.0052846053278917, hip_adduction: 1.0405335133313551}
    pd_gains:
      upper_body: {kp: 36.823751394178004, kd: 1.057743709250595}
      inter_leg: {kp: 28.12931113884388, kd: 0.22252715041776877}
      stance_knee: {kp: 39.636431583571124, kd: 1.2959561642165862}
      swing_knee: {kp: 2.743358432620678, kd: 0.08518817269810906}
      stance_ankle: {kp: 34.323303626080985, kd: 0.5164090902873376}
      swing_ankle: {kp: 6.64760805396087, kd: 0.4579413511841157}
      hip_adduction: {kp: 15.57901261374118, kd: 1.074235210891854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1131667983425443, phi_a_st: 0.09918757673008254, dphi_b: -0.1720248279997813, dphi_k_st: 0.02399348659505394, dphi_k_sw: 0.07180638328399963, dphi_a_st: -0.09861185219097306, bias: -0.26019892294491576}
      inter_leg: {phi_t_st: 0.10980810017534462, phi_il: 0.05759118854913849, phi_k_st: 0.0038535133361138584, phi_k_sw: -0.053623456469211135, phi_a_st: -0.03877506269761234, dphi_il: -0.2410840478537962, bias: 0.6888855872939023}
      stance_knee: {phi_k_st: -0.09894156931032101, dphi_k_st: -0.010771120993935047, bias: 0.10865268285137783}
      swing_knee: {phi_k_sw: 0.11817193119104505, dphi_k_sw: -0.038391709012682566, bias: -0.10122042965155761}
      stance_ankle: {phi_b: 0.0263114854258364, phi_k_st: -0.06366763736704846, phi_a_st: 0.16715616720332496, phi_a_sw: 0.08830342462160697, dphi_t_st: 0.00906702654497441, dphi_il: 0.05548356274838373, dphi_k_st: -0.08999305985836688, dphi_a_st: 0.010197482455663952, dphi_a_sw: 0.039089806827997925, bias: -0.3847371552108728}
      swing_ankle: {phi_a_sw: -0.05957874694611216, dphi_a_sw: -0.006786765397255534, bias: -0.027450056112196485}
      hip_adduction: {phi_a_st: 0.014414657697772481, dphi_a_st: 0.060726963452150354, phi_roll: 0.023183930387864992, phi_yaw: -0.07160177063207913, phi_add: 0.09304262634410411, dphi_roll: 0.28441110665975, dphi_yaw: 0.023312096934983987, dphi_add: 0.007880166616766077, bias: 0.15643267439593483}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309890857807029, inter_leg: 1.1251161479184046, stance_knee: 0.9760174786811087, swing_knee: 1.0507656695116663, stance_ankle: 0.9891818200622252, swing_ankle: 0.9681796922975631, hip_adduction: 1.036220966194295}
    pd_gains:
      upper_body: {kp: 36.85288363267124, kd: 1.0675718488226669}
      inter_leg: {kp: 28.121384406406435, kd: 0.24491929468771323}
      stance_knee: {kp: 39.632778018018705, kd: 1.2851539520787563}
      swing_knee: {kp: 2.7404888927006223, kd: 0.0819459692883849}
      stance_ankle: {kp: 34.4561565948839, kd: 0.512912677585741}
      swing_ankle: {kp: 6.666605066006019, kd: 0.47153206888193894}
      hip_adduction: {kp: 15.593324995914111, kd: 1.0635053556739142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10136138449395479, phi_a_st: 0.08909574075363187, dphi_b: -0.1517874816418783, dphi_k_st: 0.024866785687878586, dphi_k_sw: 0.10143258095006674, dphi_a_st: -0.10306042962365645, bias: -0.25977608387484286}
      inter_leg: {phi_t_st: 0.13528783093744634, phi_il: 0.05232321052566122, phi_k_st: 0.018826240906466903, phi_k_sw: -0.07288989968577463, phi_a_st: -0.038209077508520144, dphi_il: -0.24821561720058527, bias: 0.6921046482047051}
      stance_knee: {phi_k_st: -0.1012963254326516, dphi_k_st: -0.0020623784581822392, bias: 0.09136850171054303}
      swing_knee: {phi_k_sw: 0.13273513269823378, dphi_k_sw: -0.07169926775520527, bias: -0.06955566596182697}
      stance_ankle: {phi_b: 0.03231675107996211, phi_k_st: -0.04878569688420995, phi_a_st: 0.16903273128999918, phi_a_sw: 0.116803011328885, dphi_t_st: -0.008807438674924199, dphi_il: 0.055358094144406844, dphi_k_st: -0.07234657571962506, dphi_a_st: 0.029759621752204153, dphi_a_sw: 0.02894780450542747, bias: -0.4042396218880803}
      swing_ankle: {phi_a_sw: -0.030709062518065575, dphi_a_sw: 0.01850198050045819, bias: -0.03454181177113663}
      hip_adduction: {phi_a_st: 0.02899348731971376, dphi_a_st: 0.05351129472254324, phi_roll: 0.020062027171827413, phi_yaw: -0.0827883901767711, phi_add: 0.08934479689209716, dphi_roll: 0.2622270051643892, dphi_yaw: 0.020462944587301524, dphi_add: 0.021869110910654663, bias: 0.15498875920012342}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374088333589741, inter_leg: 1.1549743967128439, stance_knee: 0.9711876618765647, swing_knee: 1.0554407497645948, stance_ankle: 0.9810416792988442, swing_ankle: 0.9899259608518771, hip_adduction: 1.050637442319883}
    pd_gains:
      upper_body: {kp: 36.84407035006375, kd: 1.0602257718179762}
      inter_leg: {kp: 28.14545773768319, kd: 0.25931993585529184}
      stance_knee: {kp: 39.63294154885913, kd: 1.271516141501644}
      swing_knee: {kp: 2.755790354968803, kd: 0.08326347988018926}
      stance_ankle: {kp: 34.456260695309034, kd: 0.5092890559830561}
      swing_ankle: {kp: 6.655305819230683, kd: 0.4438658553704476}
      hip_adduction: {kp: 15.580837126911259, kd: 1.0540787794787292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1119849671078809, phi_a_st: 0.08409230618855039, dphi_b: -0.15014013674133278, dphi_k_st: 0.022627826696891996, dphi_k_sw: 0.08178296366425128, dphi_a_st: -0.09657415872315708, bias: -0.24235695479758262}
      inter_leg: {phi_t_st: 0.12277625425163319, phi_il: 0.0504466433577889, phi_k_st: 0.02793890240335239, phi_k_sw: -0.07598868952362403, phi_a_st: -0.037146147052139304, dphi_il: -0.2357293423969168, bias: 0.685984391143782}
      stance_knee: {phi_k_st: -0.10073472680383862, dphi_k_st: -0.0016209781228780787, bias: 0.09058181789543848}
      swing_knee: {phi_k_sw: 0.1464304548543729, dphi_k_sw: -0.06968853643051975, bias: -0.07483604094564761}
      stance_ankle: {phi_b: 0.02512822581724555, phi_k_st: -0.07137018230531783, phi_a_st: 0.14869708836764509, phi_a_sw: 0.10747501792202979, dphi_t_st: -0.018838090475027665, dphi_il: 0.059095217067585325, dphi_k_st: -0.05202161214162747, dphi_a_st: 0.03359747556007496, dphi_a_sw: 0.06010054162607848, bias: -0.4124650726892806}
      swing_ankle: {phi_a_sw: -0.03820529315751966, dphi_a_sw: 0.015931465692962523, bias: -0.032998440320843606}
      hip_adduction: {phi_a_st: 0.03053748520456226, dphi_a_st: 0.054326445052879944, phi_roll: -0.0019208303679270756, phi_yaw: -0.07730420584549583, phi_add: 0.09350843304815994, dphi_roll: 0.26378255654327504, dphi_yaw: 0.003773711637533496, dphi_add: 0.01830886657784044, bias: 0.15555399945583734}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561875844037351, inter_leg: 1.1375844923050151, stance_knee: 0.9602608418587004, swing_knee: 1.0536363109213924, stance_ankle: 1.0014459686811157, swing_ankle: 0.9846823361380124, hip_adduction: 1.0282114719005426}
    pd_gains:
      upper_body: {kp: 36.847485877673826, kd: 1.0597103293956747}
      inter_leg: {kp: 28.14252180804121, kd: 0.24558729103903387}
      stance_knee: {kp: 39.58077310090174, kd: 1.2861599570069895}
      swing_knee: {kp: 2.741876051084428, kd: 0.08609623766425911}
      stance_ankle: {kp: 34.46375841902255, kd: 0.5150945531776614}
      swing_ankle: {kp: 6.6841742441303005, kd: 0.47001996286535624}
      hip_adduction: {kp: 15.644215523841186, kd: 1.084278374512575}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10342456370554096, phi_a_st: 0.08459522268848671, dphi_b: -0.1569562501823249, dphi_k_st: 0.023793753485102723, dphi_k_sw: 0.060157839879546905, dphi_a_st: -0.09671493691855512, bias: -0.26563013814104525}
      inter_leg: {phi_t_st: 0.12741494250407842, phi_il: 0.05696273464293713, phi_k_st: 0.03523342479928355, phi_k_sw: -0.0603818191117446, phi_a_st: -0.03892691421477694, dphi_il: -0.24004476281301873, bias: 0.6809871764290965}
      stance_knee: {phi_k_st: -0.08673028567219629, dphi_k_st: -0.007598926130723752, bias: 0.0944471041258554}
      swing_knee: {phi_k_sw: 0.1301834303921023, dphi_k_sw: -0.060532741846091455, bias: -0.07445038732174503}
      stance_ankle: {phi_b: 0.01055637354960096, phi_k_st: -0.061865203953007805, phi_a_st: 0.15571085613661934, phi_a_sw: 0.11941192615038367, dphi_t_st: -0.010799292693696349, dphi_il: 0.05981150094010547, dphi_k_st: -0.0738840356693025, dphi_a_st: 0.013079324195567716, dphi_a_sw: 0.03362957734178707, bias: -0.39830765964912}
      swing_ankle: {phi_a_sw: -0.04461233695664838, dphi_a_sw: 0.01111379114004139, bias: -0.03818938017379458}
      hip_adduction: {phi_a_st: 0.05036152862367433, dphi_a_st: 0.050191471536415094, phi_roll: 0.01946717091602895, phi_yaw: -0.07384142330601244, phi_add: 0.0857567121145677, dphi_roll: 0.2504960538690851, dphi_yaw: 0.08356935728436557, dphi_add: 0.02632735236741287, bias: 0.14156142164838248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561875844037351, inter_leg: 1.1375844923050151, stance_knee: 0.9602608418587004, swing_knee: 1.0536363109213924, stance_ankle: 1.0014459686811157, swing_ankle: 0.9846823361380124, hip_adduction: 1.0282114719005426}
    pd_gains:
      upper_body: {kp: 36.847485877673826, kd: 1.0597103293956747}
      inter_leg: {kp: 28.14252180804121, kd: 0.24558729103903387}
      stance_knee: {kp: 39.58077310090174, kd: 1.2861599570069895}
      swing_knee: {kp: 2.741876051084428, kd: 0.08609623766425911}
      stance_ankle: {kp: 34.46375841902255, kd: 0.5150945531776614}
      swing_ankle: {kp: 6.6841742441303005, kd: 0.47001996286535624}
      hip_adduction: {kp: 15.644215523841186, kd: 1.084278374512575}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10342456370554096, phi_a_st: 0.08459522268848671, dphi_b: -0.1569562501823249, dphi_k_st: 0.023793753485102723, dphi_k_sw: 0.060157839879546905, dphi_a_st: -0.09671493691855512, bias: -0.26563013814104525}
      inter_leg: {phi_t_st: 0.12741494250407842, phi_il: 0.05696273464293713, phi_k_st: 0.03523342479928355, phi_k_sw: -0.0603818191117446, phi_a_st: -0.03892691421477694, dphi_il: -0.24004476281301873, bias: 0.6809871764290965}
      stance_knee: {phi_k_st: -0.08673028567219629, dphi_k_st: -0.007598926130723752, bias: 0.0944471041258554}
      swing_knee: {phi_k_sw: 0.1301834303921023, dphi_k_sw: -0.060532741846091455, bias: -0.07445038732174503}
      stance_ankle: {phi_b: 0.01055637354960096, phi_k_st: -0.061865203953007805, phi_a_st: 0.15571085613661934, phi_a_sw: 0.11941192615038367, dphi_t_st: -0.010799292693696349, dphi_il: 0.05981150094010547, dphi_k_st: -0.0738840356693025, dphi_a_st: 0.013079324195567716, dphi_a_sw: 0.03362957734178707, bias: -0.39830765964912}
      swing_ankle: {phi_a_sw: -0.04461233695664838, dphi_a_sw: 0.01111379114004139, bias: -0.03818938017379458}
      hip_adduction: {phi_a_st: 0.05036152862367433, dphi_a_st: 0.050191471536415094, phi_roll: 0.01946717091602895, phi_yaw: -0.07384142330601244, phi_add: 0.0857567121145677, dphi_roll: 0.2504960538690851, dphi_yaw: 0.08356935728436557, dphi_add: 0.02632735236741287, bias: 0.14156142164838248}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9589381317185617, inter_leg: 1.1362764347388783, stance_knee: 0.9831824264317073, swing_knee: 1.0385346423477697, stance_ankle: 1.0074913999668667, swing_ankle: 0.9771622122846697, hip_adduction: 0.9986433264861247}
    pd_gains:
      upper_body: {kp: 36.82790774091973, kd: 1.0632677647801176}
      inter_leg: {kp: 28.068727499353525, kd: 0.259956554373167}
      stance_knee: {kp: 39.632718040844, kd: 1.2802678231487417}
      swing_knee: {kp: 2.672916134524523, kd: 0.08069036553320762}
      stance_ankle: {kp: 34.38562343961925, kd: 0.5041504436500308}
      swing_ankle: {kp: 6.655227164983095, kd: 0.4442950438803662}
      hip_adduction: {kp: 15.564447761911252, kd: 1.097247915520737}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12371970404989639, phi_a_st: 0.10982818847214146, dphi_b: -0.14515097425443754, dphi_k_st: 0.0397449145800526, dphi_k_sw: 0.07572670211351155, dphi_a_st: -0.09722151801649567, bias: -0.23674015410858637}
      inter_leg: {phi_t_st: 0.10307246329622526, phi_il: 0.04234698905186361, phi_k_st: 0.03167663613994857, phi_k_sw: -0.06821355537075587, phi_a_st: -0.010977236465452466, dphi_il: -0.23170478652132828, bias: 0.6904683640750063}
      stance_knee: {phi_k_st: -0.09871246281237724, dphi_k_st: -0.0030009676559607187, bias: 0.09776210915654264}
      swing_knee: {phi_k_sw: 0.13790883391555167, dphi_k_sw: -0.07562823669927839, bias: -0.08044369987788899}
      stance_ankle: {phi_b: 0.024856449348033834, phi_k_st: -0.04987525708059581, phi_a_st: 0.16149052438580963, phi_a_sw: 0.09700388619823096, dphi_t_st: 0.004352626214348569, dphi_il: 0.053361106964829645, dphi_k_st: -0.02273375811661996, dphi_a_st: 0.05066288168945281, dphi_a_sw: 0.036123607393401, bias: -0.40230441725052524}
      swing_ankle: {phi_a_sw: -0.05510895324356358, dphi_a_sw: 0.03357514212231528, bias: -0.004141644443337501}
      hip_adduction: {phi_a_st: 0.030754156202187473, dphi_a_st: 0.059914253221479224, phi_roll: 0.01494431959886484, phi_yaw: -0.0833982176761284, phi_add: 0.12424325599281082, dphi_roll: 0.21797590065844946, dphi_yaw: 0.023009948500970743, dphi_add: 0.07613246615087878, bias: 0.16722686368263545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335817597638846, inter_leg: 1.1348360251606568, stance_knee: 0.9832915924057644, swing_knee: 1.1030008484044813, stance_ankle: 1.0153042539513641, swing_ankle: 0.9740664222294216, hip_adduction: 1.0056445884545036}
    pd_gains:
      upper_body: {kp: 36.84702585261755, kd: 1.0527143860920734}
      inter_leg: {kp: 28.072686734867805, kd: 0.267398214547861}
      stance_knee: {kp: 39.64024221179434, kd: 1.3072426467919982}
      swing_knee: {kp: 2.680587041365786, kd: 0.08102573350843424}
      stance_ankle: {kp: 34.38119216899607, kd: 0.50327835545209}
      swing_ankle: {kp: 6.648820457540416, kd: 0.45966428434741896}
      hip_adduction: {kp: 15.596922350312312, kd: 1.0947393791692035}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11756913651120725, phi_a_st: 0.11932333513538824, dphi_b: -0.14926432659417346, dphi_k_st: 0.01955573594339823, dphi_k_sw: 0.07665700892454334, dphi_a_st: -0.07216774417914941, bias: -0.2365582769754546}
      inter_leg: {phi_t_st: 0.10872847331798108, phi_il: 0.04850797438636404, phi_k_st: 0.03475731382858609, phi_k_sw: -0.07413083206134284, phi_a_st: -0.06583298491571768, dphi_il: -0.22849864879868279, bias: 0.6777433258621334}
      stance_knee: {phi_k_st: -0.09467012433829401, dphi_k_st: -0.006442076893508352, bias: 0.10059944675738978}
      swing_knee: {phi_k_sw: 0.13819987169539624, dphi_k_sw: -0.08595392935268824, bias: -0.09184878245879878}
      stance_ankle: {phi_b: 0.03262058712525943, phi_k_st: -0.046678124277563154, phi_a_st: 0.1728899443311387, phi_a_sw: 0.09026243654143758, dphi_t_st: 0.0057235611025493235, dphi_il: 0.051261292049178196, dphi_k_st: -0.02907493812126629, dphi_a_st: 0.045600870581678776, dphi_a_sw: 0.031666686623052505, bias: -0.4038402112454578}
      swing_ankle: {phi_a_sw: -0.05511052951286734, dphi_a_sw: 0.03980242602698733, bias: -0.008109464919478145}
      hip_adduction: {phi_a_st: 0.025614543607818938, dphi_a_st: 0.05906183856109487, phi_roll: 0.02171757922406771, phi_yaw: -0.08178120232964475, phi_add: 0.09434543488291372, dphi_roll: 0.2536176567024374, dphi_yaw: 0.031233565275671546, dphi_add: -0.01975757183190231, bias: 0.16600237216125965}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9026932887818996, inter_leg: 1.1393399138119191, stance_knee: 0.951971064938147, swing_knee: 1.0491701396843092, stance_ankle: 1.021196055458758, swing_ankle: 1.0003621331803627, hip_adduction: 1.0284841298769354}
    pd_gains:
      upper_body: {kp: 36.86283339316068, kd: 1.055002991703439}
      inter_leg: {kp: 28.143365950576424, kd: 0.2073726260467756}
      stance_knee: {kp: 39.58370862819655, kd: 1.2907086879829952}
      swing_knee: {kp: 2.685572201825504, kd: 0.08056487190551267}
      stance_ankle: {kp: 34.31714857510255, kd: 0.53620447539833}
      swing_ankle: {kp: 6.663351287732167, kd: 0.4655643904370244}
      hip_adduction: {kp: 15.628370188129981, kd: 1.067801798101035}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09947415662876975, phi_a_st: 0.09789448015803755, dphi_b: -0.15501098043864275, dphi_k_st: 0.0683085109923971, dphi_k_sw: 0.0554446041388046, dphi_a_st: -0.09645526641918616, bias: -0.26754443136011563}
      inter_leg: {phi_t_st: 0.13572745020484736, phi_il: 0.05473463218163259, phi_k_st: 0.03710068964810028, phi_k_sw: -0.05780371784741109, phi_a_st: -0.038492823237811113, dphi_il: -0.2228870920198188, bias: 0.6705371565337421}
      stance_knee: {phi_k_st: -0.08985710872873238, dphi_k_st: -0.029731846473656256, bias: 0.08835998912785394}
      swing_knee: {phi_k_sw: 0.12496555762811658, dphi_k_sw: -0.06811784377844801, bias: -0.06908595736759879}
      stance_ankle: {phi_b: -0.013242613896367673, phi_k_st: -0.06622944026351993, phi_a_st: 0.1460463104834634, phi_a_sw: 0.11499094396470513, dphi_t_st: -0.008318595667944606, dphi_il: 0.06142075988744381, dphi_k_st: -0.09455783517845451, dphi_a_st: -0.005029398658442798, dphi_a_sw: 0.03722691904359108, bias: -0.4220382175111367}
      swing_ankle: {phi_a_sw: -0.046084154877038055, dphi_a_sw: 0.014634343651368708, bias: -0.041507670906188315}
      hip_adduction: {phi_a_st: 0.03444500130803048, dphi_a_st: 0.04429008897877516, phi_roll: 0.002654242268913365, phi_yaw: -0.07033020264859911, phi_add: 0.08830279988362089, dphi_roll: 0.2606299132601319, dphi_yaw: 0.07958670781596275, dphi_add: 0.020068037555825924, bias: 0.14443319691543482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9733497272048044, inter_leg: 1.137252838797601, stance_knee: 0.9761294278707261, swing_knee: 1.0402994533737469, stance_ankle: 0.9953585772771446, swing_ankle: 0.9795967943073345, hip_adduction: 1.037330597345666}
    pd_gains:
      upper_body: {kp: 36.84749688665688, kd: 1.066342851313976}
      inter_leg: {kp: 28.144373102909714, kd: 0.19220208111379786}
      stance_knee: {kp: 39.638081131728136, kd: 1.2950597764121299}
      swing_knee: {kp: 2.6910105342562822, kd: 0.08171453750950783}
      stance_ankle: {kp: 34.339854152748956, kd: 0.5185167381630639}
      swing_ankle: {kp: 6.677232487955256, kd: 0.4640391183663389}
      hip_adduction: {kp: 15.572887339960364, kd: 1.073854604316044}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11259936060724024, phi_a_st: 0.09378970394318913, dphi_b: -0.16615656877556476, dphi_k_st: 0.040830331464439464, dphi_k_sw: 0.05155117847658065, dphi_a_st: -0.08957840242400752, bias: -0.25980583135622326}
      inter_leg: {phi_t_st: 0.13308195046750312, phi_il: 0.05414681011883782, phi_k_st: 0.028068194051925923, phi_k_sw: -0.069518709881351, phi_a_st: -0.053266931304943615, dphi_il: -0.23158103453747741, bias: 0.6783604055877459}
      stance_knee: {phi_k_st: -0.08906392231143394, dphi_k_st: -0.024866510957298416, bias: 0.09268114179274568}
      swing_knee: {phi_k_sw: 0.12286354821277067, dphi_k_sw: -0.05454664366087656, bias: -0.07173221987476847}
      stance_ankle: {phi_b: -0.003178402521264728, phi_k_st: -0.0670751336564842, phi_a_st: 0.15372953149679974, phi_a_sw: 0.11598282692527698, dphi_t_st: -0.007482494095502796, dphi_il: 0.06962230065653681, dphi_k_st: -0.08123829135346865, dphi_a_st: 0.0030203648648391658, dphi_a_sw: 0.03369251706382453, bias: -0.42106694818161255}
      swing_ankle: {phi_a_sw: -0.04271661598227465, dphi_a_sw: 0.003398537605121845, bias: -0.025415954290154866}
      hip_adduction: {phi_a_st: 0.052800871759473934, dphi_a_st: 0.03605663465811167, phi_roll: 0.009315491536389543, phi_yaw: -0.06525302479297419, phi_add: 0.09320174739020397, dphi_roll: 0.26062932829273344, dphi_yaw: 0.09604749911960368, dphi_add: 0.013306895896082064, bias: 0.14937176130818253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405601324633709, inter_leg: 1.151869109956539, stance_knee: 0.9725908742590835, swing_knee: 1.060424131808934, stance_ankle: 1.00813602596735, swing_ankle: 0.985005332094792, hip_adduction: 1.0448863250509752}
    pd_gains:
      upper_body: {kp: 36.836175734523486, kd: 1.0575352589144427}
      inter_leg: {kp: 28.04042741758119, kd: 0.20242781846001318}
      stance_knee: {kp: 39.634894853113366, kd: 1.2912076086812951}
      swing_knee: {kp: 2.718744313098668, kd: 0.0711227125934195}
      stance_ankle: {kp: 34.34083743896361, kd: 0.5154394946567175}
      swing_ankle: {kp: 6.681488241909905, kd: 0.43016075432632794}
      hip_adduction: {kp: 15.58377382225853, kd: 1.0913257779588887}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11385968426835921, phi_a_st: 0.10850243503159838, dphi_b: -0.15387432415148752, dphi_k_st: 0.02263521055854484, dphi_k_sw: 0.0669507897792696, dphi_a_st: -0.10202186319323636, bias: -0.2333241964279327}
      inter_leg: {phi_t_st: 0.11354838063644886, phi_il: 0.042758627458024036, phi_k_st: 0.03147001177007943, phi_k_sw: -0.05129088951001503, phi_a_st: -0.04137311727986363, dphi_il: -0.2353033634593774, bias: 0.6691177819613549}
      stance_knee: {phi_k_st: -0.109959654956144, dphi_k_st: -0.017926886752145797, bias: 0.11962131539671654}
      swing_knee: {phi_k_sw: 0.06835123676752378, dphi_k_sw: -0.055724817938423515, bias: -0.08866737686228213}
      stance_ankle: {phi_b: -0.0060958356156824225, phi_k_st: -0.0780554671971149, phi_a_st: 0.19281673503488783, phi_a_sw: 0.1268381569024814, dphi_t_st: 0.010751923475157181, dphi_il: 0.06577405324875504, dphi_k_st: -0.0823963954642302, dphi_a_st: 0.005656091317902672, dphi_a_sw: 0.05861069911103329, bias: -0.40739310252875305}
      swing_ankle: {phi_a_sw: -0.032432862569082475, dphi_a_sw: 0.01915352175126363, bias: -0.03923488186376198}
      hip_adduction: {phi_a_st: 0.03875474187015776, dphi_a_st: 0.049279144672882746, phi_roll: 0.006386350599359683, phi_yaw: -0.08420479060197798, phi_add: 0.06568425647989927, dphi_roll: 0.24523466943093838, dphi_yaw: 0.017700411976793527, dphi_add: -0.001930356399133026, bias: 0.14463546354764822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8857927739673336, inter_leg: 1.1600300130881016, stance_knee: 0.9486443359350994, swing_knee: 1.042789978363734, stance_ankle: 0.9931299412537279, swing_ankle: 0.978952928668551, hip_adduction: 1.0518763320570825}
    pd_gains:
      upper_body: {kp: 36.840344779527285, kd: 1.06252777850291}
      inter_leg: {kp: 28.04497219755334, kd: 0.2650427785735261}
      stance_knee: {kp: 39.630991800857785, kd: 1.292092062652173}
      swing_knee: {kp: 2.6950787880198694, kd: 0.06622616926102859}
      stance_ankle: {kp: 34.33827732067638, kd: 0.5052823702932617}
      swing_ankle: {kp: 6.6890536467433765, kd: 0.4665045100631664}
      hip_adduction: {kp: 15.569024538153867, kd: 1.073696295143769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09365964617613146, phi_a_st: 0.1146859011799476, dphi_b: -0.15793934333808293, dphi_k_st: 0.06400792319230657, dphi_k_sw: 0.05161349347216531, dphi_a_st: -0.09337130520760288, bias: -0.2692339590609123}
      inter_leg: {phi_t_st: 0.11912700540642282, phi_il: 0.046577471803078495, phi_k_st: 0.020926354377752376, phi_k_sw: -0.05962927264893846, phi_a_st: -0.045820888503790555, dphi_il: -0.23953602210574626, bias: 0.6888550956565794}
      stance_knee: {phi_k_st: -0.09391161920258939, dphi_k_st: -0.028804175642239346, bias: 0.0882973736087477}
      swing_knee: {phi_k_sw: 0.12582895623563162, dphi_k_sw: -0.06509759650137714, bias: -0.06313282053899402}
      stance_ankle: {phi_b: -0.014038998750256115, phi_k_st: -0.07754325072552802, phi_a_st: 0.15771308396670633, phi_a_sw: 0.12415692259072109, dphi_t_st: -0.019070920445107532, dphi_il: 0.05173579224100527, dphi_k_st: -0.07914483690996861, dphi_a_st: 0.004038612562850543, dphi_a_sw: 0.03728132943793484, bias: -0.3989420844751192}
      swing_ankle: {phi_a_sw: -0.03685080005638919, dphi_a_sw: 0.041673117461909985, bias: -0.03146297862927485}
      hip_adduction: {phi_a_st: 0.036469016198568745, dphi_a_st: 0.07874105723393914, phi_roll: 0.014352663191156688, phi_yaw: -0.07733103494051692, phi_add: 0.10601486423059636, dphi_roll: 0.2407901394334909, dphi_yaw: 0.1127197221507028, dphi_add: 0.030741012810740983, bias: 0.1596509964557775}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926314465182957, inter_leg: 1.1602726151042975, stance_knee: 1.012956068835966, swing_knee: 1.0382226758151034, stance_ankle: 1.0108420206591449, swing_ankle: 1.004172565874025, hip_adduction: 1.0550161836658918}
    pd_gains:
      upper_body: {kp: 36.85759130324555, kd: 1.068485539330088}
      inter_leg: {kp: 28.10263865698431, kd: 0.25541983376133337}
      stance_knee: {kp: 39.63195944072205, kd: 1.3025167457980782}
      swing_knee: {kp: 2.7275203630873452, kd: 0.07455557363827264}
      stance_ankle: {kp: 34.433578328368306, kd: 0.5109071148045765}
      swing_ankle: {kp: 6.658310239553128, kd: 0.41604438826691637}
      hip_adduction: {kp: 15.591658205567349, kd: 1.0765760709401493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1077899863424248, phi_a_st: 0.09017774050941584, dphi_b: -0.1548222513053194, dphi_k_st: 0.04917849103197762, dphi_k_sw: 0.07920289921875928, dphi_a_st: -0.0965387796512573, bias: -0.2579456784216265}
      inter_leg: {phi_t_st: 0.10619649202074363, phi_il: 0.0421479269205445, phi_k_st: 0.047580243935146795, phi_k_sw: -0.07320546569031358, phi_a_st: -0.029186276994773944, dphi_il: -0.2743753311310111, bias: 0.6755211381753354}
      stance_knee: {phi_k_st: -0.11200864681823038, dphi_k_st: -0.012021383234072449, bias: 0.09268898891404248}
      swing_knee: {phi_k_sw: 0.09966725027744419, dphi_k_sw: -0.06165457733454451, bias: -0.08781258531933979}
      stance_ankle: {phi_b: -0.011942060849730677, phi_k_st: -0.07334322955324919, phi_a_st: 0.14147695726437623, phi_a_sw: 0.0937088670298524, dphi_t_st: -0.006055759686321598, dphi_il: 0.04906322987645849, dphi_k_st: -0.1107947499479723, dphi_a_st: 0.022356908931291462, dphi_a_sw: 0.05572793154025993, bias: -0.4170207102953733}
      swing_ankle: {phi_a_sw: -0.037991979734260856, dphi_a_sw: 0.011797571606992609, bias: -0.01789114821825283}
      hip_adduction: {phi_a_st: 0.03950955616993185, dphi_a_st: 0.07553006047829378, phi_roll: -0.010406300899527359, phi_yaw: -0.08021367341324909, phi_add: 0.056820747340477595, dphi_roll: 0.24248136392349157, dphi_yaw: 0.018763098316678127, dphi_add: 0.057396317200733606, bias: 0.16051122304529836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9339266167653255, inter_leg: 1.1203802994709795, stance_knee: 0.976508380380861, swing_knee: 1.0570930351177588, stance_ankle: 0.9922653926271685, swing_ankle: 0.9748008778901449, hip_adduction: 1.0537421203640562}
    pd_gains:
      upper_body: {kp: 36.87944352374327, kd: 1.076423505638019}
      inter_leg: {kp: 28.182447136632813, kd: 0.20468681486058946}
      stance_knee: {kp: 39.645606428505936, kd: 1.3008117872886231}
      swing_knee: {kp: 2.7354436862316263, kd: 0.06825019740193057}
      stance_ankle: {kp: 34.443581064261544, kd: 0.4721528282308732}
      swing_ankle: {kp: 6.645622517966767, kd: 0.43783453552362706}
      hip_adduction: {kp: 15.637359524756349, kd: 1.041459665786956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10704404263092515, phi_a_st: 0.11920343283072866, dphi_b: -0.1540633549595897, dphi_k_st: 0.06356915426875558, dphi_k_sw: 0.07239472104284372, dphi_a_st: -0.128348965844889, bias: -0.26736946975509157}
      inter_leg: {phi_t_st: 0.09436074060094464, phi_il: 0.05598522720650055, phi_k_st: 0.03729526925318531, phi_k_sw: -0.08372600113322462, phi_a_st: -0.044216026915070684, dphi_il: -0.2213925561706706, bias: 0.6670885286446349}
      stance_knee: {phi_k_st: -0.09888106827376048, dphi_k_st: -0.010527502362326299, bias: 0.10983587168217882}
      swing_knee: {phi_k_sw: 0.11178718263934087, dphi_k_sw: -0.06030377015872303, bias: -0.07264074826595308}
      stance_ankle: {phi_b: 0.012766365096177179, phi_k_st: -0.06384377304231117, phi_a_st: 0.13342092367482297, phi_a_sw: 0.1221017915378316, dphi_t_st: -0.008623796538357396, dphi_il: 0.06135884630113375, dphi_k_st: -0.06624945787872336, dphi_a_st: 0.009033063891934534, dphi_a_sw: 0.022549303770064706, bias: -0.4045725071070803}
      swing_ankle: {phi_a_sw: -0.04926800584145772, dphi_a_sw: 0.029904631519697182, bias: -0.024770328611899307}
      hip_adduction: {phi_a_st: 0.053350714421936264, dphi_a_st: 0.08169091468200904, phi_roll: 0.008814753830142678, phi_yaw: -0.08178703550069588, phi_add: 0.09053008526836914, dphi_roll: 0.25837469578042355, dphi_yaw: 0.09146780118416312, dphi_add: 0.0403200301395329, bias: 0.15215340321770213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9368884301968318, inter_leg: 1.1201594542986337, stance_knee: 0.9734291707306696, swing_knee: 1.052230667509942, stance_ankle: 0.9979850634753341, swing_ankle: 0.9709734881632311, hip_adduction: 1.0544897642606057}
    pd_gains:
      upper_body: {kp: 36.88268161910582, kd: 1.0696326082783474}
      inter_leg: {kp: 28.063730053204303, kd: 0.20693784405858331}
      stance_knee: {kp: 39.65206721395726, kd: 1.2993305008704257}
      swing_knee: {kp: 2.65535298180433, kd: 0.07286408698788358}
      stance_ankle: {kp: 34.37934726559842, kd: 0.5170918648601319}
      swing_ankle: {kp: 6.646872017413639, kd: 0.44883901372237467}
      hip_adduction: {kp: 15.636024063661448, kd: 1.0351227647547288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10289301996657117, phi_a_st: 0.1147049578910068, dphi_b: -0.15912148951031668, dphi_k_st: 0.06783108140883588, dphi_k_sw: 0.06962209153274686, dphi_a_st: -0.12429394794686364, bias: -0.23894863730340796}
      inter_leg: {phi_t_st: 0.09688705499503171, phi_il: 0.05254853067640093, phi_k_st: 0.0005639272924638037, phi_k_sw: -0.042726903835272986, phi_a_st: -0.04518690777457311, dphi_il: -0.25885690981224435, bias: 0.6979513716267659}
      stance_knee: {phi_k_st: -0.09913633512445975, dphi_k_st: -0.009266795970649404, bias: 0.10655751985010886}
      swing_knee: {phi_k_sw: 0.1430186596620066, dphi_k_sw: -0.047840773536705364, bias: -0.08566345233433352}
      stance_ankle: {phi_b: 0.0048949399353128125, phi_k_st: -0.056093088698341516, phi_a_st: 0.16042969075562497, phi_a_sw: 0.1174032739296109, dphi_t_st: -0.008341254220529061, dphi_il: 0.06889203047805334, dphi_k_st: -0.06513914071813258, dphi_a_st: 0.029534691078375384, dphi_a_sw: 0.024316638298730237, bias: -0.41626344548869737}
      swing_ankle: {phi_a_sw: -0.058482083497050544, dphi_a_sw: 0.0008078274630344733, bias: -0.024897553056800973}
      hip_adduction: {phi_a_st: 0.04785648944854064, dphi_a_st: 0.07255162304875518, phi_roll: 0.00911688202687386, phi_yaw: -0.08628691241065847, phi_add: 0.08907312300102811, dphi_roll: 0.2617217361484942, dphi_yaw: 0.05872930781260408, dphi_add: 0.04167331594862185, bias: 0.14501036860370017}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309341048381357, inter_leg: 1.1559007721344758, stance_knee: 0.9798199453597758, swing_knee: 1.0516331035542252, stance_ankle: 1.017730296052566, swing_ankle: 1.001044297776799, hip_adduction: 1.022376467933462}
    pd_gains:
      upper_body: {kp: 36.865127104764795, kd: 1.0547481487606054}
      inter_leg: {kp: 28.038010471175173, kd: 0.2168868553309055}
      stance_knee: {kp: 39.63956238036749, kd: 1.2941387273021983}
      swing_knee: {kp: 2.7055464980963393, kd: 0.08831347649540822}
      stance_ankle: {kp: 34.467203873446955, kd: 0.5192388566158945}
      swing_ankle: {kp: 6.683843872437264, kd: 0.45314347685283335}
      hip_adduction: {kp: 15.58872571978481, kd: 1.09615938238583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1099987867484185, phi_a_st: 0.09099205483557848, dphi_b: -0.15742643638486006, dphi_k_st: 0.020443908161494384, dphi_k_sw: 0.06840579346807345, dphi_a_st: -0.11504538468651092, bias: -0.2505324857675159}
      inter_leg: {phi_t_st: 0.11594090554700093, phi_il: 0.05002996632728429, phi_k_st: 0.02826415068536956, phi_k_sw: -0.07083746329976677, phi_a_st: -0.04979766434790931, dphi_il: -0.24447227248803588, bias: 0.6824595526605318}
      stance_knee: {phi_k_st: -0.10958256476450476, dphi_k_st: -0.029362679851093462, bias: 0.12051621296948889}
      swing_knee: {phi_k_sw: 0.06533620454067221, dphi_k_sw: -0.0405465526264629, bias: -0.06819723067654157}
      stance_ankle: {phi_b: -0.013278500535092996, phi_k_st: -0.07649513537995845, phi_a_st: 0.21160552285425227, phi_a_sw: 0.12751095545288818, dphi_t_st: 0.015533934883334662, dphi_il: 0.06250490748525774, dphi_k_st: -0.06037612164735264, dphi_a_st: 0.0017850820495817522, dphi_a_sw: 0.07040467044294295, bias: -0.4164534307228332}
      swing_ankle: {phi_a_sw: -0.008007308062624244, dphi_a_sw: 0.00528723818395911, bias: -0.034305080368340256}
      hip_adduction: {phi_a_st: 0.015491659261257687, dphi_a_st: 0.07806202841823277, phi_roll: 0.028289596901573195, phi_yaw: -0.08676971953031623, phi_add: 0.07528615985117044, dphi_roll: 0.27374426568479465, dphi_yaw: 0.02603457212274046, dphi_add: -0.01658475238317198, bias: 0.1354201853021173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9428249237089891, inter_leg: 1.1393209961103505, stance_knee: 0.9696178232773363, swing_knee: 1.0543659807434809, stance_ankle: 1.0067729116307178, swing_ankle: 0.9933048815796878, hip_adduction: 1.068790712778689}
    pd_gains:
      upper_body: {kp: 36.827580010473795, kd: 1.080631268785599}
      inter_leg: {kp: 28.045747050696612, kd: 0.20577945167051803}
      stance_knee: {kp: 39.623623794717375, kd: 1.2991538672084817}
      swing_knee: {kp: 2.7544071743979077, kd: 0.09075875407869952}
      stance_ankle: {kp: 34.448110286219716, kd: 0.5095256813638049}
      swing_ankle: {kp: 6.685683259499714, kd: 0.44724175100125685}
      hip_adduction: {kp: 15.583325136365897, kd: 1.08496292520714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09844964165655161, phi_a_st: 0.0875269369506387, dphi_b: -0.13604314395168848, dphi_k_st: 0.05025997337943087, dphi_k_sw: 0.07829064697520383, dphi_a_st: -0.10901140475514884, bias: -0.24846361612840404}
      inter_leg: {phi_t_st: 0.10796247061226673, phi_il: 0.026127959878707092, phi_k_st: 0.026464698206234864, phi_k_sw: -0.0443954932912549, phi_a_st: -0.027955598994316412, dphi_il: -0.24013192303108005, bias: 0.6787619024118207}
      stance_knee: {phi_k_st: -0.09811482091604065, dphi_k_st: -0.020260192021500232, bias: 0.09520290099838946}
      swing_knee: {phi_k_sw: 0.09369159668757011, dphi_k_sw: -0.04652547119312752, bias: -0.0904383489926799}
      stance_ankle: {phi_b: -0.01355161874478043, phi_k_st: -0.08414569400539021, phi_a_st: 0.1308625236641701, phi_a_sw: 0.09241661829874002, dphi_t_st: 0.0006702521818400926, dphi_il: 0.068912960758384, dphi_k_st: -0.08060372304400899, dphi_a_st: 0.029079193740550447, dphi_a_sw: 0.013011104878239716, bias: -0.421658628518466}
      swing_ankle: {phi_a_sw: -0.028591809702784146, dphi_a_sw: 0.00915826667896956, bias: -0.026550209482642202}
      hip_adduction: {phi_a_st: 0.04322171519401363, dphi_a_st: 0.040227140437540235, phi_roll: 0.0013778250693542026, phi_yaw: -0.08608721904875316, phi_add: 0.08585878810245363, dphi_roll: 0.26102748779539847, dphi_yaw: 0.02793666073128484, dphi_add: 0.05440942185634901, bias: 0.1541437416109587}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9460787576761657, inter_leg: 1.1115140775089378, stance_knee: 0.9685370712636636, swing_knee: 1.0486652085425658, stance_ankle: 0.9922544146093111, swing_ankle: 1.0001183147459694, hip_adduction: 1.0693064096293696}
    pd_gains:
      upper_body: {kp: 36.82490126196597, kd: 1.0674660560013143}
      inter_leg: {kp: 28.046244739567385, kd: 0.2017095114488048}
      stance_knee: {kp: 39.63026275433611, kd: 1.301110290422239}
      swing_knee: {kp: 2.76029047779448, kd: 0.07096513105899264}
      stance_ankle: {kp: 34.446438977308524, kd: 0.5181967473222164}
      swing_ankle: {kp: 6.686300102951, kd: 0.43785323593181263}
      hip_adduction: {kp: 15.637902437980484, kd: 1.0849235903912848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09741346757151675, phi_a_st: 0.1337063562851848, dphi_b: -0.1457243069965021, dphi_k_st: 0.05370351639079968, dphi_k_sw: 0.07136999270324715, dphi_a_st: -0.11200340842489022, bias: -0.2408858182838641}
      inter_leg: {phi_t_st: 0.10650026291008187, phi_il: 0.02774178054879714, phi_k_st: 0.022787703306294933, phi_k_sw: -0.04893726490919504, phi_a_st: -0.049525063922891896, dphi_il: -0.23994249626052844, bias: 0.6720713915522478}
      stance_knee: {phi_k_st: -0.10353338473570628, dphi_k_st: -0.020516000115616634, bias: 0.09356668243382969}
      swing_knee: {phi_k_sw: 0.08482892069834835, dphi_k_sw: -0.05109705937868866, bias: -0.08953898140006306}
      stance_ankle: {phi_b: 0.007926251257396794, phi_k_st: -0.06164857414778474, phi_a_st: 0.12808924251457762, phi_a_sw: 0.09462229124477824, dphi_t_st: -0.005230944425175847, dphi_il: 0.0665949762602056, dphi_k_st: -0.08206324545061214, dphi_a_st: 0.019119701208348574, dphi_a_sw: 0.06376756047127936, bias: -0.4226288336804429}
      swing_ankle: {phi_a_sw: -0.03271759877922284, dphi_a_sw: 0.021002644768096834, bias: -0.020115768214860007}
      hip_adduction: {phi_a_st: 0.04303994751934457, dphi_a_st: 0.07166487702687227, phi_roll: -0.0039622943555540305, phi_yaw: -0.08716264261552871, phi_add: 0.08478699630462944, dphi_roll: 0.25442123316811194, dphi_yaw: 0.030957661612797047, dphi_add: 0.05861949686143947, bias: 0.15240699670372823}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9314406519546659, inter_leg: 1.1231775302896947, stance_knee: 0.9734001051928208, swing_knee: 1.0507230665464369, stance_ankle: 1.0049807020939583, swing_ankle: 0.9952917629566959, hip_adduction: 1.0898750375320585}
    pd_gains:
      upper_body: {kp: 36.82777275087737, kd: 1.0851784469054029}
      inter_leg: {kp: 28.027486727297422, kd: 0.1870703125214466}
      stance_knee: {kp: 39.61490821433566, kd: 1.3066747050092529}
      swing_knee: {kp: 2.7645262078063544, kd: 0.07883017045594339}
      stance_ankle: {kp: 34.43730198311445, kd: 0.5160997754742384}
      swing_ankle: {kp: 6.704376724541222, kd: 0.434878589653279}
      hip_adduction: {kp: 15.576811643587616, kd: 1.0966486929897477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10972302399047261, phi_a_st: 0.08843087504162365, dphi_b: -0.13999662901489898, dphi_k_st: 0.03827340297831351, dphi_k_sw: 0.06796148064380779, dphi_a_st: -0.09676228784482968, bias: -0.2498880384807762}
      inter_leg: {phi_t_st: 0.11037837190731954, phi_il: 0.01646816939391511, phi_k_st: 0.028565660702657425, phi_k_sw: -0.04121360105671475, phi_a_st: -0.009986281384139952, dphi_il: -0.24503535412785504, bias: 0.6874027298069051}
      stance_knee: {phi_k_st: -0.10121711821603188, dphi_k_st: -0.03121188747817373, bias: 0.08944933875254892}
      swing_knee: {phi_k_sw: 0.10516967667163392, dphi_k_sw: -0.04006873643231045, bias: -0.09171811354922395}
      stance_ankle: {phi_b: -0.01012407860233892, phi_k_st: -0.06702201747595038, phi_a_st: 0.12513198398923708, phi_a_sw: 0.09443375398190552, dphi_t_st: 0.00925118854639076, dphi_il: 0.06267600048718881, dphi_k_st: -0.06185917977249427, dphi_a_st: 0.02131780443180388, dphi_a_sw: 0.04064825214284845, bias: -0.4150275651696772}
      swing_ankle: {phi_a_sw: -0.017838232958491403, dphi_a_sw: 0.02201777652660867, bias: -0.008933794422281172}
      hip_adduction: {phi_a_st: 0.04772699109430626, dphi_a_st: 0.06224978058585612, phi_roll: 0.001204490710997313, phi_yaw: -0.07171277332967166, phi_add: 0.09550720632274914, dphi_roll: 0.24533939515617953, dphi_yaw: 0.015074680213249168, dphi_add: 0.04344947589606375, bias: 0.15071849440806181}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9624890272387038, inter_leg: 1.1543520495168489, stance_knee: 0.9847748162481407, swing_knee: 1.0803748888184008, stance_ankle: 1.0113298614409472, swing_ankle: 0.9951063954636604, hip_adduction: 1.0570938301991701}
    pd_gains:
      upper_body: {kp: 36.82719872626634, kd: 1.0580708357760846}
      inter_leg: {kp: 28.046792299632738, kd: 0.20220178578529102}
      stance_knee: {kp: 39.64985740770499, kd: 1.292113337870866}
      swing_knee: {kp: 2.69718232860938, kd: 0.09082596296388626}
      stance_ankle: {kp: 34.43912999377636, kd: 0.4811696724463258}
      swing_ankle: {kp: 6.679727252261116, kd: 0.4476116184362758}
      hip_adduction: {kp: 15.56843469224279, kd: 1.0768691622164055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1253326101616333, phi_a_st: 0.10868871238560923, dphi_b: -0.16449706275888418, dphi_k_st: 0.023165819898197066, dphi_k_sw: 0.06130002764128246, dphi_a_st: -0.12852568403491063, bias: -0.25473995812876266}
      inter_leg: {phi_t_st: 0.12432276885741837, phi_il: 0.039299056528254925, phi_k_st: 0.021755930799796534, phi_k_sw: -0.04348959300188645, phi_a_st: -0.03445149050866191, dphi_il: -0.2572832186894831, bias: 0.6761145169308806}
      stance_knee: {phi_k_st: -0.07936309824488914, dphi_k_st: 0.013859153164958591, bias: 0.07959605328620158}
      swing_knee: {phi_k_sw: 0.10843909007627842, dphi_k_sw: -0.04009238554833327, bias: -0.09100085600648}
      stance_ankle: {phi_b: 0.016933595059666694, phi_k_st: -0.07355792212975823, phi_a_st: 0.1475335320356603, phi_a_sw: 0.10596336614397427, dphi_t_st: 0.005286166641257851, dphi_il: 0.0689631465227459, dphi_k_st: -0.07134399817912618, dphi_a_st: -0.011129959683902381, dphi_a_sw: 0.03203806107487509, bias: -0.3966076028041753}
      swing_ankle: {phi_a_sw: -0.04396415372695827, dphi_a_sw: 0.02508946812790945, bias: -0.02761185770413359}
      hip_adduction: {phi_a_st: 0.018280548694563716, dphi_a_st: 0.061517468093953975, phi_roll: 0.010898046288038855, phi_yaw: -0.0610586419878006, phi_add: 0.06691749055290679, dphi_roll: 0.2409479721040132, dphi_yaw: 0.011861631957014616, dphi_add: 0.06931502819514669, bias: 0.1256356674426766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9549531067140943, inter_leg: 1.1524227111443324, stance_knee: 0.9663621365066204, swing_knee: 1.0870691485286372, stance_ankle: 1.0116285201559745, swing_ankle: 1.0047733257583547, hip_adduction: 1.0662357490284904}
    pd_gains:
      upper_body: {kp: 36.829406747239645, kd: 1.0557410853270814}
      inter_leg: {kp: 28.04453226394748, kd: 0.21200945004212035}
      stance_knee: {kp: 39.64074760994615, kd: 1.2637654198004624}
      swing_knee: {kp: 2.7058235981711736, kd: 0.07280771194980207}
      stance_ankle: {kp: 34.4376044046319, kd: 0.513432943460039}
      swing_ankle: {kp: 6.697632460207906, kd: 0.45920318908975016}
      hip_adduction: {kp: 15.579732005963747, kd: 1.0839116665441246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.117663087805121, phi_a_st: 0.09845153484194209, dphi_b: -0.17096969736147502, dphi_k_st: 0.019837002170131724, dphi_k_sw: 0.06542189403449236, dphi_a_st: -0.07640761156265947, bias: -0.24905693456161404}
      inter_leg: {phi_t_st: 0.11559856569607287, phi_il: 0.0397459360938574, phi_k_st: 0.0405258082998393, phi_k_sw: -0.04863822582913651, phi_a_st: -0.02557631261336569, dphi_il: -0.23447698262079542, bias: 0.6747829492201035}
      stance_knee: {phi_k_st: -0.11454480990426126, dphi_k_st: 0.013723081172890495, bias: 0.11370245088254138}
      swing_knee: {phi_k_sw: 0.1083518171578001, dphi_k_sw: -0.033713960915424376, bias: -0.05287263577329019}
      stance_ankle: {phi_b: -0.010109576897943565, phi_k_st: -0.08195475224486792, phi_a_st: 0.1732991400697079, phi_a_sw: 0.10365549995549231, dphi_t_st: 0.008909411840694131, dphi_il: 0.06524614255202493, dphi_k_st: -0.07215759086931264, dphi_a_st: 0.007058092716901061, dphi_a_sw: 0.03565992390366535, bias: -0.40320857826600914}
      swing_ankle: {phi_a_sw: -0.03278949792695975, dphi_a_sw: 0.015492850043079171, bias: -0.02805951935663049}
      hip_adduction: {phi_a_st: 0.028058782546605376, dphi_a_st: 0.05556244318903018, phi_roll: 0.014985839773160757, phi_yaw: -0.06912113487293953, phi_add: 0.06757320356171524, dphi_roll: 0.2608005424088995, dphi_yaw: 0.06929010413243289, dphi_add: 0.05969543901883281, bias: 0.14386900837493094}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328160466827531, inter_leg: 1.122492007207232, stance_knee: 0.9659745582133766, swing_knee: 1.0349066202740203, stance_ankle: 1.0092421091698298, swing_ankle: 0.9996273842455637, hip_adduction: 1.0797398170273278}
    pd_gains:
      upper_body: {kp: 36.82120758512986, kd: 1.0758168740964769}
      inter_leg: {kp: 28.0407049711907, kd: 0.18308006485985517}
      stance_knee: {kp: 39.623172642274376, kd: 1.3133861793225963}
      swing_knee: {kp: 2.7749412072650075, kd: 0.09379725316170978}
      stance_ankle: {kp: 34.42422119305613, kd: 0.5191660432399792}
      swing_ankle: {kp: 6.7056848099928015, kd: 0.43669672430385154}
      hip_adduction: {kp: 15.579144323669803, kd: 1.0910571089070837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10162241134231086, phi_a_st: 0.0843264393790035, dphi_b: -0.12488175924395815, dphi_k_st: 0.027413626162564653, dphi_k_sw: 0.07697274016723206, dphi_a_st: -0.09489536281180691, bias: -0.24667827217701996}
      inter_leg: {phi_t_st: 0.11813696510415592, phi_il: 0.030402641816684894, phi_k_st: 0.03977412244601898, phi_k_sw: -0.03799911203806434, phi_a_st: -0.008732588197602255, dphi_il: -0.2697082328633417, bias: 0.6760693389572108}
      stance_knee: {phi_k_st: -0.11243947234276494, dphi_k_st: -0.025102044594730533, bias: 0.09787004290252875}
      swing_knee: {phi_k_sw: 0.09135595339512988, dphi_k_sw: -0.037581465223508685, bias: -0.07516655420870803}
      stance_ankle: {phi_b: -0.008002166413319042, phi_k_st: -0.07172740661095411, phi_a_st: 0.11498282126767446, phi_a_sw: 0.08304685572344096, dphi_t_st: 0.010652776276767454, dphi_il: 0.07081946544167098, dphi_k_st: -0.06981299573924363, dphi_a_st: 0.02078167594835329, dphi_a_sw: 0.04044345055584941, bias: -0.415947314395561}
      swing_ankle: {phi_a_sw: -0.030689506569081138, dphi_a_sw: 0.020293161473559595, bias: -0.02074187187233707}
      hip_adduction: {phi_a_st: 0.03267067485071488, dphi_a_st: 0.06814012076964131, phi_roll: 0.010186920982331168, phi_yaw: -0.07681965206205663, phi_add: 0.10906636365865302, dphi_roll: 0.24660530062493555, dphi_yaw: 0.02018078188390679, dphi_add: 0.048340372762874756, bias: 0.1542537932476687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388780632606188, inter_leg: 1.1544277137346888, stance_knee: 0.9507366506843682, swing_knee: 1.0886962695210929, stance_ankle: 0.9937429887177712, swing_ankle: 1.0069131948081607, hip_adduction: 1.0568312268693287}
    pd_gains:
      upper_body: {kp: 36.8338918753092, kd: 1.0590557424065523}
      inter_leg: {kp: 28.036321396635675, kd: 0.21552293041857373}
      stance_knee: {kp: 39.63930576959404, kd: 1.2748013971478644}
      swing_knee: {kp: 2.7148653782853565, kd: 0.07285772377613359}
      stance_ankle: {kp: 34.4458157271313, kd: 0.5218396808130209}
      swing_ankle: {kp: 6.6919938971374915, kd: 0.47158307653458553}
      hip_adduction: {kp: 15.541297055186563, kd: 1.083211234302223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11004005576235243, phi_a_st: 0.10538917296854994, dphi_b: -0.16804601755161747, dphi_k_st: 0.01712336839279864, dphi_k_sw: 0.07064104984215179, dphi_a_st: -0.08636997601311829, bias: -0.25025604918782923}
      inter_leg: {phi_t_st: 0.09670713868517952, phi_il: 0.025569708682084955, phi_k_st: 0.03891334436275074, phi_k_sw: -0.07148499999843137, phi_a_st: -0.04088011619603698, dphi_il: -0.23683121745238367, bias: 0.6866254146467919}
      stance_knee: {phi_k_st: -0.12005411895900063, dphi_k_st: -0.023085106681629396, bias: 0.11752684699037963}
      swing_knee: {phi_k_sw: 0.10773449315382408, dphi_k_sw: -0.023602880012837602, bias: -0.06245592369928423}
      stance_ankle: {phi_b: -0.014310214843870402, phi_k_st: -0.09228338222972364, phi_a_st: 0.17571751926242452, phi_a_sw: 0.09804954339734784, dphi_t_st: -0.007198207726780627, dphi_il: 0.04628167874111282, dphi_k_st: -0.07774546027062984, dphi_a_st: 0.027057606361463683, dphi_a_sw: 0.044402761728196224, bias: -0.40106079846174864}
      swing_ankle: {phi_a_sw: -0.030115234666897247, dphi_a_sw: 0.01720601056500867, bias: -0.03318715339387256}
      hip_adduction: {phi_a_st: 0.059191143049012324, dphi_a_st: 0.08191214868950084, phi_roll: 0.005928399038342165, phi_yaw: -0.0663949510825347, phi_add: 0.06942746767920513, dphi_roll: 0.2547100454413346, dphi_yaw: 0.06943310476832354, dphi_add: 0.06946399865993957, bias: 0.1553550064223369}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9386706310938948, inter_leg: 1.1603910450137518, stance_knee: 0.9560301553572175, swing_knee: 1.086068912093582, stance_ankle: 0.9927885133993403, swing_ankle: 1.007588657495647, hip_adduction: 1.066868260410547}
    pd_gains:
      upper_body: {kp: 36.84065452418972, kd: 1.0662344754402853}
      inter_leg: {kp: 28.03564782282419, kd: 0.21610813321375827}
      stance_knee: {kp: 39.6431334739382, kd: 1.2691212306180375}
      swing_knee: {kp: 2.716723314353052, kd: 0.07270674323751379}
      stance_ankle: {kp: 34.44212071310132, kd: 0.5134896868705819}
      swing_ankle: {kp: 6.689818923107416, kd: 0.4690110910170853}
      hip_adduction: {kp: 15.540976586570876, kd: 1.0768449764546342}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10274715834523176, phi_a_st: 0.1103047908921173, dphi_b: -0.17474126459699432, dphi_k_st: 0.016245777836999542, dphi_k_sw: 0.07535334586356636, dphi_a_st: -0.07696854062884667, bias: -0.2527782369768757}
      inter_leg: {phi_t_st: 0.09067972091001382, phi_il: 0.03426807512585691, phi_k_st: 0.0348769860081103, phi_k_sw: -0.08205571616236793, phi_a_st: -0.04680713211233984, dphi_il: -0.24002971682509344, bias: 0.6914337144881976}
      stance_knee: {phi_k_st: -0.12044657106384477, dphi_k_st: -0.020566886148076186, bias: 0.12087073711358293}
      swing_knee: {phi_k_sw: 0.11504594054936201, dphi_k_sw: -0.030199063812168254, bias: -0.06265386932010074}
      stance_ankle: {phi_b: -0.007193994488072296, phi_k_st: -0.0922474455586459, phi_a_st: 0.17673032403156516, phi_a_sw: 0.09428817595368522, dphi_t_st: -0.010317396948778744, dphi_il: 0.049750066677267106, dphi_k_st: -0.08756017127711221, dphi_a_st: 0.02800119118124927, dphi_a_sw: 0.04191138296228208, bias: -0.40069366353269514}
      swing_ankle: {phi_a_sw: -0.024482029658034504, dphi_a_sw: 0.009573575482668665, bias: -0.04469788492594086}
      hip_adduction: {phi_a_st: 0.05413298336929571, dphi_a_st: 0.08707358527585898, phi_roll: 0.00503505604137322, phi_yaw: -0.06933692767554006, phi_add: 0.07290160017481008, dphi_roll: 0.24804870507507681, dphi_yaw: 0.07355228942769411, dphi_add: 0.06311185849107973, bias: 0.15242090955299648}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930619721501999, inter_leg: 1.1437854584065763, stance_knee: 0.9677002543704206, swing_knee: 1.09277820449705, stance_ankle: 0.9842215971401903, swing_ankle: 0.9981620948385851, hip_adduction: 1.0381380902394362}
    pd_gains:
      upper_body: {kp: 36.83458347191141, kd: 1.038331300513524}
      inter_leg: {kp: 28.04334143016235, kd: 0.22840372774444556}
      stance_knee: {kp: 39.63766503741507, kd: 1.2958670627207687}
      swing_knee: {kp: 2.7057379190354043, kd: 0.06707930252337395}
      stance_ankle: {kp: 34.448379825089965, kd: 0.5412845057804055}
      swing_ankle: {kp: 6.646166954723073, kd: 0.46680666807028265}
      hip_adduction: {kp: 15.57538212439083, kd: 1.0964483182709894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12782504643847487, phi_a_st: 0.09362359276330884, dphi_b: -0.1554259756199501, dphi_k_st: 0.020786357018833954, dphi_k_sw: 0.08328584435893058, dphi_a_st: -0.08498405170843462, bias: -0.24572795685481738}
      inter_leg: {phi_t_st: 0.13151916456570045, phi_il: 0.050563121770997824, phi_k_st: 0.029965615430618497, phi_k_sw: -0.06922108817859758, phi_a_st: -0.01269698246592064, dphi_il: -0.25658379195028935, bias: 0.6877818302503339}
      stance_knee: {phi_k_st: -0.114234753373207, dphi_k_st: 0.03462123416004442, bias: 0.11289035082848821}
      swing_knee: {phi_k_sw: 0.06947662720819231, dphi_k_sw: -0.06515952595822123, bias: -0.0755413618172121}
      stance_ankle: {phi_b: -0.011255689215530357, phi_k_st: -0.07147952640407829, phi_a_st: 0.17426750364819169, phi_a_sw: 0.13210106445790934, dphi_t_st: 0.011716748855195013, dphi_il: 0.055755564339090805, dphi_k_st: -0.0895564486945624, dphi_a_st: 0.030377530582252413, dphi_a_sw: 0.03920985957656518, bias: -0.4120653778722514}
      swing_ankle: {phi_a_sw: -0.04998251426345847, dphi_a_sw: 0.017586648366938736, bias: -0.04306870886821454}
      hip_adduction: {phi_a_st: 0.03503874360590215, dphi_a_st: 0.07962966189839213, phi_roll: 0.01831222791655176, phi_yaw: -0.08101972112327945, phi_add: 0.09310918437570709, dphi_roll: 0.2715220007902833, dphi_yaw: 0.05887316370370878, dphi_add: 0.0404427940045886, bias: 0.1505761906340139}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9540456479039612, inter_leg: 1.1625791239016412, stance_knee: 0.9723901317213541, swing_knee: 1.0463669269306908, stance_ankle: 1.0004763966742036, swing_ankle: 0.9707107488300524, hip_adduction: 1.055616731949586}
    pd_gains:
      upper_body: {kp: 36.84478261247633, kd: 1.0580989234609737}
      inter_leg: {kp: 28.00692876090709, kd: 0.22317589720301206}
      stance_knee: {kp: 39.605277851200796, kd: 1.29842915554887}
      swing_knee: {kp: 2.648928611011618, kd: 0.049455486783668005}
      stance_ankle: {kp: 34.427066489107965, kd: 0.5053426572737808}
      swing_ankle: {kp: 6.680288005930184, kd: 0.43411863761220626}
      hip_adduction: {kp: 15.641074592304061, kd: 1.0940500537615951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.110473561008446, phi_a_st: 0.11087283165540687, dphi_b: -0.1692857952843215, dphi_k_st: 0.04539294511742584, dphi_k_sw: 0.06667955349144261, dphi_a_st: -0.06468193393851665, bias: -0.23529211763205635}
      inter_leg: {phi_t_st: 0.13045561366696826, phi_il: 0.02767573945614342, phi_k_st: 0.025845133080940982, phi_k_sw: -0.03482868858084088, phi_a_st: -0.026316963596728263, dphi_il: -0.24248121937472908, bias: 0.676054225198036}
      stance_knee: {phi_k_st: -0.09968655499855356, dphi_k_st: -0.04097166359867216, bias: 0.12290385868720843}
      swing_knee: {phi_k_sw: 0.10728354266569519, dphi_k_sw: -0.07747936767365193, bias: -0.07234512135401638}
      stance_ankle: {phi_b: -0.030578175467112532, phi_k_st: -0.10593106724471563, phi_a_st: 0.1673522941507528, phi_a_sw: 0.13508102924256948, dphi_t_st: 0.01097266942484464, dphi_il: 0.06681703929846416, dphi_k_st: -0.11942381915489707, dphi_a_st: 0.01253511023959792, dphi_a_sw: 0.07175462384293335, bias: -0.41367010595809645}
      swing_ankle: {phi_a_sw: -0.04849882922573722, dphi_a_sw: 0.04024336233498633, bias: -0.03432447700792478}
      hip_adduction: {phi_a_st: 0.0355547241972347, dphi_a_st: 0.053033009354305057, phi_roll: 0.006736448456350027, phi_yaw: -0.07038407542057398, phi_add: 0.10165436034569175, dphi_roll: 0.2739078504592978, dphi_yaw: 0.07547770988639682, dphi_add: 0.04122693082674184, bias: 0.14007837194063863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9577934366275963, inter_leg: 1.1456818429337792, stance_knee: 0.9582124418950333, swing_knee: 1.0500777791925113, stance_ankle: 1.004900467555257, swing_ankle: 0.9699945377158572, hip_adduction: 1.06782837526735}
    pd_gains:
      upper_body: {kp: 36.847708657713866, kd: 1.0562148555202668}
      inter_leg: {kp: 28.04050460469059, kd: 0.22203523523786745}
      stance_knee: {kp: 39.64697357361464, kd: 1.2941288843019747}
      swing_knee: {kp: 2.732780907486785, kd: 0.04365867037149489}
      stance_ankle: {kp: 34.41812668617082, kd: 0.5013034373398024}
      swing_ankle: {kp: 6.6804241698042635, kd: 0.43629069470557463}
      hip_adduction: {kp: 15.634049869126875, kd: 1.0934871736022358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10095913239357213, phi_a_st: 0.11062284560183511, dphi_b: -0.1735149114893882, dphi_k_st: 0.044751382379498154, dphi_k_sw: 0.08030774386439755, dphi_a_st: -0.0732664525095509, bias: -0.24496362962372828}
      inter_leg: {phi_t_st: 0.12192641662184776, phi_il: 0.018413330060885816, phi_k_st: 0.03410314899888615, phi_k_sw: -0.041647795390949635, phi_a_st: -0.023526423933354173, dphi_il: -0.23902937894175572, bias: 0.6757583055319121}
      stance_knee: {phi_k_st: -0.11684318199523994, dphi_k_st: -0.01956805153983233, bias: 0.1250150647789081}
      swing_knee: {phi_k_sw: 0.11443256445733246, dphi_k_sw: -0.06717251859341826, bias: -0.0723694325363168}
      stance_ankle: {phi_b: -0.009990324668239223, phi_k_st: -0.07249408274249063, phi_a_st: 0.17507049030933775, phi_a_sw: 0.10787892967504614, dphi_t_st: -0.01378894985883115, dphi_il: 0.061717708129420124, dphi_k_st: -0.12357783131058266, dphi_a_st: 0.004383028821801116, dphi_a_sw: 0.025007393400743542, bias: -0.4152239305778464}
      swing_ankle: {phi_a_sw: -0.04306346106403752, dphi_a_sw: 0.004831153389477273, bias: -0.03967999543163849}
      hip_adduction: {phi_a_st: 0.06273794728291308, dphi_a_st: 0.051098854387429504, phi_roll: 0.02170996189586916, phi_yaw: -0.07442215079007722, phi_add: 0.10127539724474167, dphi_roll: 0.271622669029128, dphi_yaw: 0.08598261264845376, dphi_add: 0.07200265524927624, bias: 0.14120635982321458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9785188663747267, inter_leg: 1.1396884044969522, stance_knee: 0.9670373921995079, swing_knee: 1.080380949891889, stance_ankle: 1.0108443448514162, swing_ankle: 0.987431515098906, hip_adduction: 1.0345180448310345}
    pd_gains:
      upper_body: {kp: 36.83249111841945, kd: 1.0595417073453124}
      inter_leg: {kp: 28.052147003439124, kd: 0.1644009573130546}
      stance_knee: {kp: 39.63253965264679, kd: 1.2744292641845398}
      swing_knee: {kp: 2.6394633428933294, kd: 0.0640839507474878}
      stance_ankle: {kp: 34.43581413015592, kd: 0.5099486564602744}
      swing_ankle: {kp: 6.724049071846132, kd: 0.4439352807745233}
      hip_adduction: {kp: 15.594391387362135, kd: 1.0956918458739013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10522661561524103, phi_a_st: 0.11201814816793361, dphi_b: -0.15277188698646965, dphi_k_st: 0.06411881060141227, dphi_k_sw: 0.05915149124661056, dphi_a_st: -0.07260978772943341, bias: -0.24638638618162512}
      inter_leg: {phi_t_st: 0.13306655028359718, phi_il: 0.015757184090396295, phi_k_st: 0.031378407575328233, phi_k_sw: -0.08783008103069116, phi_a_st: -0.02152962006854582, dphi_il: -0.28072478783803667, bias: 0.6960678210690281}
      stance_knee: {phi_k_st: -0.1165419276074967, dphi_k_st: 0.003919320612611751, bias: 0.1284085782968191}
      swing_knee: {phi_k_sw: 0.05790556873911751, dphi_k_sw: -0.02312658400032395, bias: -0.11522774540433553}
      stance_ankle: {phi_b: -0.004791162471235915, phi_k_st: -0.0924778786536329, phi_a_st: 0.14076624232376056, phi_a_sw: 0.10139524556686208, dphi_t_st: 0.004853043155190573, dphi_il: 0.07026037963647225, dphi_k_st: -0.09243214578110301, dphi_a_st: -0.005528978537179525, dphi_a_sw: 0.039043427227105895, bias: -0.41632444192763296}
      swing_ankle: {phi_a_sw: -0.024239954973276998, dphi_a_sw: 0.05516932408094136, bias: -0.045800159690574584}
      hip_adduction: {phi_a_st: 0.0367771886710949, dphi_a_st: 0.04811176429763692, phi_roll: 0.00838841517133991, phi_yaw: -0.07765009433506179, phi_add: 0.09902011636903775, dphi_roll: 0.2735726701211563, dphi_yaw: 0.04721867553767576, dphi_add: 0.03314341668331097, bias: 0.1471184540357986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394031242861575, inter_leg: 1.1294965884046784, stance_knee: 0.9671706024280077, swing_knee: 1.027587432878108, stance_ankle: 0.9899578059834062, swing_ankle: 0.9850398534067206, hip_adduction: 1.011697058825168}
    pd_gains:
      upper_body: {kp: 36.8243929701834, kd: 1.074386959513631}
      inter_leg: {kp: 28.118476634201333, kd: 0.19857478937071837}
      stance_knee: {kp: 39.620188555956325, kd: 1.2903694054576818}
      swing_knee: {kp: 2.7017503795903055, kd: 0.08550180605521855}
      stance_ankle: {kp: 34.46017405039436, kd: 0.5040647221039072}
      swing_ankle: {kp: 6.684213743263617, kd: 0.44311136820369773}
      hip_adduction: {kp: 15.64360499520894, kd: 1.0871371778696381}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.13748772944647925, phi_a_st: 0.09066478404699861, dphi_b: -0.16552508939789193, dphi_k_st: 0.05265016453111108, dphi_k_sw: 0.07644424989945421, dphi_a_st: -0.08671974001744231, bias: -0.24536344698650364}
      inter_leg: {phi_t_st: 0.11075251359056804, phi_il: 0.040285701061610626, phi_k_st: 0.030308874983489557, phi_k_sw: -0.06208496609990548, phi_a_st: -0.020651919399320824, dphi_il: -0.23914647871164807, bias: 0.6862868735244322}
      stance_knee: {phi_k_st: -0.11994234146644157, dphi_k_st: -0.04470401111148668, bias: 0.11691664862522544}
      swing_knee: {phi_k_sw: 0.11789824138239692, dphi_k_sw: -0.07742935442039862, bias: -0.08019077125733572}
      stance_ankle: {phi_b: -0.007993597951089369, phi_k_st: -0.057948752965150715, phi_a_st: 0.16963796725019115, phi_a_sw: 0.1398686672588745, dphi_t_st: 0.01877123404644966, dphi_il: 0.061080819050491314, dphi_k_st: -0.056052634162243944, dphi_a_st: 0.0026422103086780934, dphi_a_sw: 0.02221059414053081, bias: -0.39959625700379514}
      swing_ankle: {phi_a_sw: -0.009102934887475754, dphi_a_sw: 0.03192185856507008, bias: -0.04768810960581459}
      hip_adduction: {phi_a_st: 0.01784557924740084, dphi_a_st: 0.07771959982029969, phi_roll: 0.0004247441682361736, phi_yaw: -0.08063695318795552, phi_add: 0.07447640986973292, dphi_roll: 0.2606229554217797, dphi_yaw: 0.03201805080590298, dphi_add: 0.041771249939133406, bias: 0.1636269440764612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8963424810213302, inter_leg: 1.1494868952738386, stance_knee: 0.9706263984074062, swing_knee: 1.0891088459155502, stance_ankle: 0.9973652513223289, swing_ankle: 0.9833701934565116, hip_adduction: 1.0428820575958324}
    pd_gains:
      upper_body: {kp: 36.83510783034496, kd: 1.0637994063078131}
      inter_leg: {kp: 28.052152354095718, kd: 0.19673713178951943}
      stance_knee: {kp: 39.636323359807086, kd: 1.3085786364153673}
      swing_knee: {kp: 2.727576158839261, kd: 0.08990667325555113}
      stance_ankle: {kp: 34.44689291069276, kd: 0.5140241532284253}
      swing_ankle: {kp: 6.686505479980084, kd: 0.43481733606553946}
      hip_adduction: {kp: 15.646781032068422, kd: 1.0858368151262792}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12464328037990736, phi_a_st: 0.07933434168739088, dphi_b: -0.16045420326945747, dphi_k_st: 0.004791396849955399, dphi_k_sw: 0.05261537889534318, dphi_a_st: -0.07976360569073995, bias: -0.24761404360184028}
      inter_leg: {phi_t_st: 0.11942612574355169, phi_il: 0.05515927405722201, phi_k_st: 0.022117893066399642, phi_k_sw: -0.08633766911396348, phi_a_st: -0.03830071597329955, dphi_il: -0.24009318683851985, bias: 0.70526580942461}
      stance_knee: {phi_k_st: -0.12380087848295862, dphi_k_st: -0.041726245722886815, bias: 0.12494322492483804}
      swing_knee: {phi_k_sw: 0.12736019733670148, dphi_k_sw: -0.04243131170763918, bias: -0.07602161170589276}
      stance_ankle: {phi_b: -0.003272840302823101, phi_k_st: -0.07214468500867542, phi_a_st: 0.14867405520607652, phi_a_sw: 0.10440522969333181, dphi_t_st: -0.005938739684111138, dphi_il: 0.07439205704678654, dphi_k_st: -0.0801833140620546, dphi_a_st: -0.0020757822758812484, dphi_a_sw: 0.021589316001600963, bias: -0.41014236941383847}
      swing_ankle: {phi_a_sw: -0.006238790236248862, dphi_a_sw: 0.00466947490648713, bias: -0.04199984629483279}
      hip_adduction: {phi_a_st: 0.024741764600470152, dphi_a_st: 0.058626119810930605, phi_roll: -0.0042943402660056305, phi_yaw: -0.08483180970096832, phi_add: 0.0821489159251427, dphi_roll: 0.24921217581825048, dphi_yaw: 0.06833507544001034, dphi_add: 0.07689507148581791, bias: 0.1341378459058488}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8906089353525529, inter_leg: 1.1181444500725224, stance_knee: 0.9673216128256554, swing_knee: 1.03634219842828, stance_ankle: 0.9967659985691667, swing_ankle: 0.9873574632678318, hip_adduction: 1.0224985731922873}
    pd_gains:
      upper_body: {kp: 36.823187456770555, kd: 1.0638127940186406}
      inter_leg: {kp: 28.044573310057235, kd: 0.195121751545238}
      stance_knee: {kp: 39.64653830806298, kd: 1.3008202785622704}
      swing_knee: {kp: 2.6959914928646134, kd: 0.06864919749157516}
      stance_ankle: {kp: 34.46385328458854, kd: 0.5203081977697035}
      swing_ankle: {kp: 6.686286811402377, kd: 0.43405351771386463}
      hip_adduction: {kp: 15.645296682400962, kd: 1.0849998814827597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11885218767149566, phi_a_st: 0.08239233298807558, dphi_b: -0.15186599316279997, dphi_k_st: 0.06662629575144706, dphi_k_sw: 0.06965666320589567, dphi_a_st: -0.08434212522555792, bias: -0.245871457643659}
      inter_leg: {phi_t_st: 0.1379173561792167, phi_il: 0.05119314406784472, phi_k_st: 0.04148352709155752, phi_k_sw: -0.08749740063486004, phi_a_st: -0.03444355386523981, dphi_il: -0.24894314652042235, bias: 0.6901135075014349}
      stance_knee: {phi_k_st: -0.11877153008506529, dphi_k_st: -0.04585590643688329, bias: 0.13713496021891017}
      swing_knee: {phi_k_sw: 0.12394421929389243, dphi_k_sw: -0.076970559628848, bias: -0.08560869785688328}
      stance_ankle: {phi_b: -0.009730289102747295, phi_k_st: -0.07269221524000928, phi_a_st: 0.17638539297173245, phi_a_sw: 0.13210533791574394, dphi_t_st: 0.014421300991781716, dphi_il: 0.08200088111796644, dphi_k_st: -0.08803887408561657, dphi_a_st: 0.011632604094986837, dphi_a_sw: 0.03493590963513635, bias: -0.4206710001794157}
      swing_ankle: {phi_a_sw: -0.049452190355577685, dphi_a_sw: 0.039679842433851295, bias: -0.04966816567848978}
      hip_adduction: {phi_a_st: 0.033584549202756345, dphi_a_st: 0.05069167395475174, phi_roll: 0.0006852390860471146, phi_yaw: -0.0772726113056662, phi_add: 0.07501462285190068, dphi_roll: 0.24703968328922793, dphi_yaw: 0.031674142362173856, dphi_add: 0.06380635755185812, bias: 0.1438384946224223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9123170106474175, inter_leg: 1.1563207263614834, stance_knee: 0.9476041962852663, swing_knee: 1.069835452092184, stance_ankle: 1.0110108467129715, swing_ankle: 0.9827405687803269, hip_adduction: 1.0550662912471902}
    pd_gains:
      upper_body: {kp: 36.82584567167095, kd: 1.036589603568709}
      inter_leg: {kp: 28.052099789742357, kd: 0.22323322141223603}
      stance_knee: {kp: 39.63255832472004, kd: 1.272671272681473}
      swing_knee: {kp: 2.6543294621187146, kd: 0.07146529152496657}
      stance_ankle: {kp: 34.41336588302661, kd: 0.5260694484840183}
      swing_ankle: {kp: 6.648563739343716, kd: 0.46335822933977383}
      hip_adduction: {kp: 15.564513124347364, kd: 1.0866790196980198}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11639691126237299, phi_a_st: 0.07215686834403247, dphi_b: -0.16932299562130237, dphi_k_st: 0.06116236418550398, dphi_k_sw: 0.07021214088316302, dphi_a_st: -0.07441322919477317, bias: -0.25206965957869676}
      inter_leg: {phi_t_st: 0.11579453943481141, phi_il: 0.04700418920466207, phi_k_st: 0.023438113897572818, phi_k_sw: -0.05481721814174301, phi_a_st: -0.046437727319540816, dphi_il: -0.25214114492754214, bias: 0.6830683167305668}
      stance_knee: {phi_k_st: -0.13890163569602984, dphi_k_st: -0.004324913866061914, bias: 0.1428985767931645}
      swing_knee: {phi_k_sw: 0.12125083711561563, dphi_k_sw: -0.07158959442460558, bias: -0.06453706074262212}
      stance_ankle: {phi_b: -0.010703628605754658, phi_k_st: -0.094623436091841, phi_a_st: 0.1627629646446719, phi_a_sw: 0.12521585374899072, dphi_t_st: 0.01421467893594951, dphi_il: 0.07868026016280857, dphi_k_st: -0.06700754656702697, dphi_a_st: 0.00700563324105429, dphi_a_sw: 0.024281019382734866, bias: -0.3947080573059975}
      swing_ankle: {phi_a_sw: -0.032811655941273034, dphi_a_sw: 0.018602551288256865, bias: -0.03986623901044842}
      hip_adduction: {phi_a_st: 0.07439589753918756, dphi_a_st: 0.0680687484729806, phi_roll: 0.0015511057890645963, phi_yaw: -0.05929620121236732, phi_add: 0.09477694802193418, dphi_roll: 0.2732082279284288, dphi_yaw: 0.05368911144538119, dphi_add: 0.06273710002829123, bias: 0.14361798846502982}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9514302602584537, inter_leg: 1.1482441890170705, stance_knee: 0.9609550078827864, swing_knee: 1.0486914340130487, stance_ankle: 0.9896648975164849, swing_ankle: 1.0003357959383459, hip_adduction: 1.0382784639767217}
    pd_gains:
      upper_body: {kp: 36.82322329873415, kd: 1.083645381760612}
      inter_leg: {kp: 28.053664380859576, kd: 0.19494772808877908}
      stance_knee: {kp: 39.626097700539084, kd: 1.293967179753748}
      swing_knee: {kp: 2.695545660409009, kd: 0.08797258393297806}
      stance_ankle: {kp: 34.466190535156215, kd: 0.501922762401242}
      swing_ankle: {kp: 6.695920030654635, kd: 0.4275148745900191}
      hip_adduction: {kp: 15.576744916841301, kd: 1.087729366193039}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12248403939465383, phi_a_st: 0.07919415725036683, dphi_b: -0.15872512005239428, dphi_k_st: 0.06284166636935384, dphi_k_sw: 0.08673382948768125, dphi_a_st: -0.07678774483786038, bias: -0.2519237506249678}
      inter_leg: {phi_t_st: 0.1220131619571926, phi_il: 0.027514711314751392, phi_k_st: 0.0373088806605312, phi_k_sw: -0.046928356051421934, phi_a_st: 0.0020709419991848717, dphi_il: -0.24820175090867772, bias: 0.6785652010647613}
      stance_knee: {phi_k_st: -0.11819665656836029, dphi_k_st: -0.0302891365116417, bias: 0.12314074127544432}
      swing_knee: {phi_k_sw: 0.11417136307081226, dphi_k_sw: -0.06646223034147697, bias: -0.08736879588112471}
      stance_ankle: {phi_b: -0.01803111577515825, phi_k_st: -0.06717496705906614, phi_a_st: 0.19476664019208442, phi_a_sw: 0.12834071672588948, dphi_t_st: 0.012810212514900145, dphi_il: 0.06399081725798977, dphi_k_st: -0.09413052998957797, dphi_a_st: 0.016542678314072377, dphi_a_sw: 0.014896200353379623, bias: -0.4165923868656859}
      swing_ankle: {phi_a_sw: -0.04290024277595028, dphi_a_sw: 0.0010075008308190157, bias: -0.036571849194574214}
      hip_adduction: {phi_a_st: 0.03826839350983574, dphi_a_st: 0.08855509329201013, phi_roll: -0.008680814160127549, phi_yaw: -0.06655479833580424, phi_add: 0.08919675032876573, dphi_roll: 0.2580989974831657, dphi_yaw: 0.030522319431410084, dphi_add: 0.04419141564558832, bias: 0.1303789146829175}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456423873888979, inter_leg: 1.1576093148774371, stance_knee: 0.9697664881423105, swing_knee: 1.0642366930192693, stance_ankle: 0.9943047884756256, swing_ankle: 1.0073048901531394, hip_adduction: 1.0473793977366797}
    pd_gains:
      upper_body: {kp: 36.810254931886654, kd: 1.0771357929782122}
      inter_leg: {kp: 28.06232898075463, kd: 0.1799996617467371}
      stance_knee: {kp: 39.6193028395926, kd: 1.3204418951684824}
      swing_knee: {kp: 2.6523113159893015, kd: 0.07877168046734759}
      stance_ankle: {kp: 34.48350965848877, kd: 0.5272191090357987}
      swing_ankle: {kp: 6.701551152096829, kd: 0.4464651741449867}
      hip_adduction: {kp: 15.64739838189012, kd: 1.0682589334277277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11625199895908235, phi_a_st: 0.07410391057754921, dphi_b: -0.17429428937926447, dphi_k_st: 0.06453752847743735, dphi_k_sw: 0.059600337501738224, dphi_a_st: -0.07408818848576722, bias: -0.26371187647285743}
      inter_leg: {phi_t_st: 0.1165097311795796, phi_il: 0.051676692916415926, phi_k_st: 0.010617798472971778, phi_k_sw: -0.047893656068441, phi_a_st: -0.017752243242206554, dphi_il: -0.2827409905385848, bias: 0.6736879897708714}
      stance_knee: {phi_k_st: -0.11815455235111683, dphi_k_st: 0.006426993695257177, bias: 0.13353355334673472}
      swing_knee: {phi_k_sw: 0.04325067410164568, dphi_k_sw: -0.03182716664113959, bias: -0.0742456795246826}
      stance_ankle: {phi_b: -0.009382759140891449, phi_k_st: -0.1060773054656059, phi_a_st: 0.1560421075076059, phi_a_sw: 0.1110917380602672, dphi_t_st: 0.006366225143125876, dphi_il: 0.06531140348407947, dphi_k_st: -0.08274944539031656, dphi_a_st: 0.022419757380894294, dphi_a_sw: 0.02078987791446731, bias: -0.40167043860442075}
      swing_ankle: {phi_a_sw: -0.01604140242559297, dphi_a_sw: 0.025917231858990634, bias: -0.04827535918686401}
      hip_adduction: {phi_a_st: 0.012123827228016202, dphi_a_st: 0.03102947967018839, phi_roll: 0.012008680217645562, phi_yaw: -0.07797755468880405, phi_add: 0.0934563129907304, dphi_roll: 0.243071929879226, dphi_yaw: 0.037189168644310454, dphi_add: 0.03432827145492816, bias: 0.16408986655880745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937500609566355, inter_leg: 1.1588903824730534, stance_knee: 0.9789314749588005, swing_knee: 1.0575795776763401, stance_ankle: 0.9770706746802117, swing_ankle: 1.0037944151793086, hip_adduction: 1.0481390376680448}
    pd_gains:
      upper_body: {kp: 36.81675068546176, kd: 1.0915564398932294}
      inter_leg: {kp: 28.04853734937632, kd: 0.1961738054979544}
      stance_knee: {kp: 39.641237704138774, kd: 1.2702949815579123}
      swing_knee: {kp: 2.6471836307202383, kd: 0.08097397989324076}
      stance_ankle: {kp: 34.44973307301657, kd: 0.48580643088064057}
      swing_ankle: {kp: 6.683724990540403, kd: 0.46309268235366896}
      hip_adduction: {kp: 15.577270641284686, kd: 1.0983176514250206}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10910358310190618, phi_a_st: 0.08673798653232002, dphi_b: -0.1426283427661407, dphi_k_st: 0.05917930834496632, dphi_k_sw: 0.04764868945925566, dphi_a_st: -0.08941198953527868, bias: -0.24604765054066963}
      inter_leg: {phi_t_st: 0.126006581584378, phi_il: 0.041338432915121834, phi_k_st: 0.03356306361947704, phi_k_sw: -0.03852537419657093, phi_a_st: -0.014349402444409895, dphi_il: -0.23135129596303444, bias: 0.6887874643642826}
      stance_knee: {phi_k_st: -0.14895310858821356, dphi_k_st: 0.02450410849922836, bias: 0.13187075673992704}
      swing_knee: {phi_k_sw: 0.0834603686259667, dphi_k_sw: -0.06800893265098892, bias: -0.08472898102671686}
      stance_ankle: {phi_b: -0.039354896437092904, phi_k_st: -0.07507571045478845, phi_a_st: 0.19270292102336262, phi_a_sw: 0.11530809747630302, dphi_t_st: 0.029940164267200222, dphi_il: 0.06739549747405459, dphi_k_st: -0.11465367820791059, dphi_a_st: 0.009196746844961513, dphi_a_sw: 0.0371528120125383, bias: -0.4084245581459222}
      swing_ankle: {phi_a_sw: -0.002909605666454841, dphi_a_sw: 0.03949848416120213, bias: -0.040293612945406336}
      hip_adduction: {phi_a_st: 0.01246868088824917, dphi_a_st: 0.09759940223725495, phi_roll: -0.02116447075619444, phi_yaw: -0.10437638675692895, phi_add: 0.0714899650834768, dphi_roll: 0.26327270810694403, dphi_yaw: 0.06830106799586626, dphi_add: 0.0630597187267654, bias: 0.1422904116599993}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.913989271703966, inter_leg: 1.1558786538474466, stance_knee: 0.9700012359657361, swing_knee: 0.9902448321536871, stance_ankle: 0.9821637551059051, swing_ankle: 1.019725187873678, hip_adduction: 1.0308766366781468}
    pd_gains:
      upper_body: {kp: 36.83697803277736, kd: 1.067861412834745}
      inter_leg: {kp: 28.127647823585562, kd: 0.16709857990570087}
      stance_knee: {kp: 39.623284194284324, kd: 1.2699833098107924}
      swing_knee: {kp: 2.6347974706594974, kd: 0.07302353716756249}
      stance_ankle: {kp: 34.464370706427154, kd: 0.5010299350661847}
      swing_ankle: {kp: 6.64635703432164, kd: 0.4667838744138771}
      hip_adduction: {kp: 15.57054697336499, kd: 1.1011740646160082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09874356094290146, phi_a_st: 0.09989232442722085, dphi_b: -0.15558485984522086, dphi_k_st: 0.06443323932335707, dphi_k_sw: 0.08551251731949229, dphi_a_st: -0.071256480300086, bias: -0.24465816923683878}
      inter_leg: {phi_t_st: 0.1383451884882918, phi_il: 0.05872808242714459, phi_k_st: 0.04418812077871936, phi_k_sw: -0.050521578508973826, phi_a_st: -0.003985410475345676, dphi_il: -0.2602042896413257, bias: 0.6758839434404378}
      stance_knee: {phi_k_st: -0.12439867025564172, dphi_k_st: -0.021432014541155283, bias: 0.12481559262631045}
      swing_knee: {phi_k_sw: 0.1417444314442329, dphi_k_sw: -0.07575632784959724, bias: -0.09235356443090709}
      stance_ankle: {phi_b: -0.009593955471591226, phi_k_st: -0.06084484737618435, phi_a_st: 0.18225658977762413, phi_a_sw: 0.12245442450253526, dphi_t_st: 0.01593838033505497, dphi_il: 0.06953697095952029, dphi_k_st: -0.0933293032339896, dphi_a_st: 0.009023246068452742, dphi_a_sw: 0.02992752267036928, bias: -0.40100257087011276}
      swing_ankle: {phi_a_sw: -0.03637400107296784, dphi_a_sw: 0.038645399394267706, bias: -0.04284036391740364}
      hip_adduction: {phi_a_st: 0.024298901700917096, dphi_a_st: 0.06745624164803944, phi_roll: 0.0053686589659578884, phi_yaw: -0.054950541259313035, phi_add: 0.0790204485320188, dphi_roll: 0.25233389560559444, dphi_yaw: 0.04504020454416303, dphi_add: 0.046429064257172394, bias: 0.16560769118645027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9107397189597543, inter_leg: 1.1648387910980507, stance_knee: 0.9854552907956063, swing_knee: 1.0310851445876668, stance_ankle: 1.0141174153174246, swing_ankle: 0.9868870098319457, hip_adduction: 1.0429920193206357}
    pd_gains:
      upper_body: {kp: 36.843651046659005, kd: 1.060524130034373}
      inter_leg: {kp: 28.12792120043976, kd: 0.20682127630260164}
      stance_knee: {kp: 39.61816636715853, kd: 1.2863191427969058}
      swing_knee: {kp: 2.692820785804733, kd: 0.05981268998536968}
      stance_ankle: {kp: 34.41310273414312, kd: 0.5187326324314938}
      swing_ankle: {kp: 6.6504738710701075, kd: 0.4524721459070279}
      hip_adduction: {kp: 15.569073575134283, kd: 1.0918562874309277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11721715172030223, phi_a_st: 0.09699936198464276, dphi_b: -0.1574178015135616, dphi_k_st: 0.06383967401730678, dphi_k_sw: 0.08839634974989309, dphi_a_st: -0.10668131724885772, bias: -0.25493558403763106}
      inter_leg: {phi_t_st: 0.15658021335822184, phi_il: 0.062177307797963065, phi_k_st: 0.018100744104936506, phi_k_sw: -0.07750682424984193, phi_a_st: -0.03527048477424259, dphi_il: -0.28168044372778805, bias: 0.6919591949731786}
      stance_knee: {phi_k_st: -0.1234017800944226, dphi_k_st: -0.04765367901386321, bias: 0.12536465788775233}
      swing_knee: {phi_k_sw: 0.1362533669371617, dphi_k_sw: -0.08585096602979941, bias: -0.09052142564176388}
      stance_ankle: {phi_b: -0.043418618723004836, phi_k_st: -0.101751257899279, phi_a_st: 0.18153942112216712, phi_a_sw: 0.1300811406579861, dphi_t_st: 0.02126714313986426, dphi_il: 0.06734904349339414, dphi_k_st: -0.09864617085561511, dphi_a_st: -0.0015439786737508308, dphi_a_sw: 0.03673650969903285, bias: -0.42239608762334185}
      swing_ankle: {phi_a_sw: -0.03503074761170228, dphi_a_sw: 0.05752301336103694, bias: -0.022175974152638625}
      hip_adduction: {phi_a_st: 0.020555108100878294, dphi_a_st: 0.05579289089018762, phi_roll: 0.0034687387219234176, phi_yaw: -0.061320190054066095, phi_add: 0.100711465090709, dphi_roll: 0.2691440148562548, dphi_yaw: 0.061528381252997304, dphi_add: 0.013167397786549444, bias: 0.14327374887568314}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9581708529820808, inter_leg: 1.1558786538474466, stance_knee: 0.9644106784081462, swing_knee: 1.0525891572667194, stance_ankle: 0.9821637551059051, swing_ankle: 1.019725187873678, hip_adduction: 1.0333061674596051}
    pd_gains:
      upper_body: {kp: 36.80947668827588, kd: 1.0727610682837367}
      inter_leg: {kp: 28.0588734529955, kd: 0.18401961627308394}
      stance_knee: {kp: 39.62941783138204, kd: 1.281094973560906}
      swing_knee: {kp: 2.6347974706594974, kd: 0.09062769771732078}
      stance_ankle: {kp: 34.449017243384546, kd: 0.4686283178726197}
      swing_ankle: {kp: 6.693841672919791, kd: 0.4667838744138771}
      hip_adduction: {kp: 15.571498860927093, kd: 1.1008465221082153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10771313212219977, phi_a_st: 0.08237527430265269, dphi_b: -0.1369027866560394, dphi_k_st: 0.05891067677907892, dphi_k_sw: 0.07971262235510576, dphi_a_st: -0.07753083807801361, bias: -0.25383597677372755}
      inter_leg: {phi_t_st: 0.12041897130813083, phi_il: 0.052885756602932044, phi_k_st: 0.04418812077871936, phi_k_sw: -0.06166484689716286, phi_a_st: -0.012990220293405918, dphi_il: -0.2602042896413257, bias: 0.6791951923362871}
      stance_knee: {phi_k_st: -0.11637992747305495, dphi_k_st: 0.011753409281697371, bias: 0.12514154692382376}
      swing_knee: {phi_k_sw: 0.062195836544561275, dphi_k_sw: -0.08998434857718862, bias: -0.08694748406693928}
      stance_ankle: {phi_b: -0.009593955471591226, phi_k_st: -0.06708012565698646, phi_a_st: 0.18734596107510115, phi_a_sw: 0.12245442450253526, dphi_t_st: 0.023878018421849542, dphi_il: 0.05822350307283121, dphi_k_st: -0.048560433573198315, dphi_a_st: 0.015394187665838414, dphi_a_sw: 0.03983992549492203, bias: -0.40100257087011276}
      swing_ankle: {phi_a_sw: -0.03637400107296784, dphi_a_sw: 0.030679956850931625, bias: -0.04284036391740364}
      hip_adduction: {phi_a_st: 0.026357527888886113, dphi_a_st: 0.05240164562769085, phi_roll: -0.000958963388748851, phi_yaw: -0.09363555307742155, phi_add: 0.06670921837654778, dphi_roll: 0.2754895868475945, dphi_yaw: 0.04582691378052885, dphi_add: 0.05748901483652103, bias: 0.16560769118645027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9418114109832343, inter_leg: 1.1796375877454264, stance_knee: 0.9903658478774167, swing_knee: 1.0708941800477525, stance_ankle: 0.9898287106594207, swing_ankle: 0.9836402751300367, hip_adduction: 1.045409680176351}
    pd_gains:
      upper_body: {kp: 36.80873796365188, kd: 1.0740491888884225}
      inter_leg: {kp: 28.141507401540125, kd: 0.178892275504082}
      stance_knee: {kp: 39.64169842318218, kd: 1.2636952416575762}
      swing_knee: {kp: 2.6433587919263535, kd: 0.09509221655304595}
      stance_ankle: {kp: 34.43128557909767, kd: 0.5065303162845823}
      swing_ankle: {kp: 6.701636404655795, kd: 0.4544390913794846}
      hip_adduction: {kp: 15.552925976730064, kd: 1.0935832735139341}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08714459697691121, phi_a_st: 0.11350719551537396, dphi_b: -0.16552317043171944, dphi_k_st: 0.06807418447504165, dphi_k_sw: 0.06688399216806135, dphi_a_st: -0.06235460995493849, bias: -0.2866726147866307}
      inter_leg: {phi_t_st: 0.11732612654327244, phi_il: 0.03248550354133063, phi_k_st: 0.033671595215338114, phi_k_sw: -0.07925553589809814, phi_a_st: -0.008879229204251935, dphi_il: -0.288598072525239, bias: 0.7135752539296515}
      stance_knee: {phi_k_st: -0.14656748494395083, dphi_k_st: 0.004921988309000071, bias: 0.14777891251325712}
      swing_knee: {phi_k_sw: 0.13204267635626246, dphi_k_sw: -0.08949163828887656, bias: -0.10244994067364062}
      stance_ankle: {phi_b: -0.02902146579593824, phi_k_st: -0.09280402324426433, phi_a_st: 0.1394172587892293, phi_a_sw: 0.10857152833250246, dphi_t_st: 0.014884336375493076, dphi_il: 0.049702836329306346, dphi_k_st: -0.11081495234365445, dphi_a_st: 0.01784261711329051, dphi_a_sw: 0.04504464201433605, bias: -0.3990153371496773}
      swing_ankle: {phi_a_sw: 0.013530227244932, dphi_a_sw: -0.001387889186809349, bias: -0.02116372320035117}
      hip_adduction: {phi_a_st: 0.004089602616051957, dphi_a_st: 0.028392516474730043, phi_roll: 0.014982693459550157, phi_yaw: -0.0725996963718735, phi_add: 0.09760165499067262, dphi_roll: 0.26749373426071926, dphi_yaw: 0.04619456044111694, dphi_add: 0.04154292871882045, bias: 0.1360151311777157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931216059997844, inter_leg: 1.1563130550296556, stance_knee: 0.9866932334159619, swing_knee: 0.9939230658638035, stance_ankle: 0.9914029420275126, swing_ankle: 0.9854306608662434, hip_adduction: 1.0648077497241}
    pd_gains:
      upper_body: {kp: 36.81353277492741, kd: 1.0761299852261903}
      inter_leg: {kp: 28.077904894865394, kd: 0.20765174492433613}
      stance_knee: {kp: 39.627377388205936, kd: 1.2894517801272727}
      swing_knee: {kp: 2.7030797527190042, kd: 0.08179231859149672}
      stance_ankle: {kp: 34.45290793409394, kd: 0.49060767910351283}
      swing_ankle: {kp: 6.7053016682359425, kd: 0.4593626124854937}
      hip_adduction: {kp: 15.56568916177736, kd: 1.1044421739483106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11623633637835366, phi_a_st: 0.08557914072781643, dphi_b: -0.13454313332911813, dphi_k_st: 0.08446930271192821, dphi_k_sw: 0.07370832174147089, dphi_a_st: -0.08882953699741492, bias: -0.24659265741341527}
      inter_leg: {phi_t_st: 0.11927237705776529, phi_il: 0.03560631336887652, phi_k_st: 0.03469608928017803, phi_k_sw: -0.044261421166940616, phi_a_st: -0.008956267967164434, dphi_il: -0.24840742015641143, bias: 0.7016469228963782}
      stance_knee: {phi_k_st: -0.1418410622847433, dphi_k_st: 0.020460418493792897, bias: 0.1474927180027578}
      swing_knee: {phi_k_sw: 0.08015307532284587, dphi_k_sw: -0.07707031660552026, bias: -0.10032206002584533}
      stance_ankle: {phi_b: -0.02657523838310921, phi_k_st: -0.0608623692222656, phi_a_st: 0.19675270820874136, phi_a_sw: 0.09080973319529485, dphi_t_st: 0.03279012778101387, dphi_il: 0.0532850271831654, dphi_k_st: -0.1381569840363968, dphi_a_st: 0.004638281347601155, dphi_a_sw: 0.04209564389004044, bias: -0.4074165794132624}
      swing_ankle: {phi_a_sw: -0.0396777176726634, dphi_a_sw: 0.04519396381506753, bias: -0.034080276702013926}
      hip_adduction: {phi_a_st: 0.001791683008246619, dphi_a_st: 0.09056948300678644, phi_roll: 0.009000365625236508, phi_yaw: -0.07943368610984314, phi_add: 0.07357250937124082, dphi_roll: 0.2773482933290236, dphi_yaw: 0.04540978942510761, dphi_add: 0.03925276623730383, bias: 0.1700794760034156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9399941727938387, inter_leg: 1.1263294141208946, stance_knee: 0.9949603579431097, swing_knee: 1.0290692649751614, stance_ankle: 0.9756321099016395, swing_ankle: 0.9846549876055485, hip_adduction: 1.031081409512214}
    pd_gains:
      upper_body: {kp: 36.82398899598269, kd: 1.0700401762829284}
      inter_leg: {kp: 28.07982079404726, kd: 0.22083044237341265}
      stance_knee: {kp: 39.61731309524341, kd: 1.2775692362032796}
      swing_knee: {kp: 2.698342355729961, kd: 0.08010379054447914}
      stance_ankle: {kp: 34.44607203298066, kd: 0.48488036641943955}
      swing_ankle: {kp: 6.720714474643224, kd: 0.4649791462487295}
      hip_adduction: {kp: 15.56057907134461, kd: 1.1091838171342063}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1252017056993161, phi_a_st: 0.08948835150393225, dphi_b: -0.13435076232418322, dphi_k_st: 0.07900959589272583, dphi_k_sw: 0.08172917611223146, dphi_a_st: -0.07989875557688221, bias: -0.23203457954404297}
      inter_leg: {phi_t_st: 0.10680172336550701, phi_il: 0.062182410066575364, phi_k_st: 0.044374907031245366, phi_k_sw: -0.04383431365054699, phi_a_st: 0.004843583660052794, dphi_il: -0.25581073907330965, bias: 0.6819241001279581}
      stance_knee: {phi_k_st: -0.15477823063828208, dphi_k_st: 0.030932060941447393, bias: 0.14985149683851237}
      swing_knee: {phi_k_sw: 0.07188761191790696, dphi_k_sw: -0.0740328456506297, bias: -0.07743204736826019}
      stance_ankle: {phi_b: -0.039793864541808895, phi_k_st: -0.06423346413875161, phi_a_st: 0.20436600217174253, phi_a_sw: 0.13567554494345604, dphi_t_st: 0.025432379217751426, dphi_il: 0.06331609079738468, dphi_k_st: -0.13516909000232027, dphi_a_st: 0.016433236648590394, dphi_a_sw: 0.04124227564019775, bias: -0.4210730341324058}
      swing_ankle: {phi_a_sw: -0.05129844216680592, dphi_a_sw: 0.05239995713171432, bias: -0.030709811052219756}
      hip_adduction: {phi_a_st: 0.060535214869714526, dphi_a_st: 0.0763808301308316, phi_roll: 0.0017103732618539225, phi_yaw: -0.0782197540085414, phi_add: 0.09976636679749014, dphi_roll: 0.26470886361011264, dphi_yaw: 0.04175892197088376, dphi_add: 0.05351195956072912, bias: 0.1573138058695465}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943817029306168, inter_leg: 1.1269219917502435, stance_knee: 0.9921733537743695, swing_knee: 1.0298574695774834, stance_ankle: 0.9795995602289707, swing_ankle: 0.9714245196409215, hip_adduction: 1.0316088969267965}
    pd_gains:
      upper_body: {kp: 36.8236370344316, kd: 1.0729803905771065}
      inter_leg: {kp: 28.084125204631697, kd: 0.2263520708922415}
      stance_knee: {kp: 39.615537350404736, kd: 1.2803485642971728}
      swing_knee: {kp: 2.6955090781949305, kd: 0.07805994882381319}
      stance_ankle: {kp: 34.44195722700977, kd: 0.48160578572728924}
      swing_ankle: {kp: 6.714733183194278, kd: 0.4725305529492113}
      hip_adduction: {kp: 15.563656641631026, kd: 1.1104709080660016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12908489078125182, phi_a_st: 0.09198618289958933, dphi_b: -0.13079150314611981, dphi_k_st: 0.08093654658317627, dphi_k_sw: 0.080170083378874, dphi_a_st: -0.07670510936980689, bias: -0.23292861155789524}
      inter_leg: {phi_t_st: 0.11241488358351744, phi_il: 0.06179336789425176, phi_k_st: 0.05043000507966529, phi_k_sw: -0.04555254232523548, phi_a_st: 0.007542885769661193, dphi_il: -0.26453381792578085, bias: 0.6852645286805117}
      stance_knee: {phi_k_st: -0.15751550138822207, dphi_k_st: 0.029993396933825328, bias: 0.15875643080310672}
      swing_knee: {phi_k_sw: 0.0787586878571562, dphi_k_sw: -0.07274662951268891, bias: -0.08397362253379732}
      stance_ankle: {phi_b: -0.030395150896062435, phi_k_st: -0.06057206289280384, phi_a_st: 0.1944524287904777, phi_a_sw: 0.13327744112976714, dphi_t_st: 0.026822732133483223, dphi_il: 0.06441726129137117, dphi_k_st: -0.141072937301187, dphi_a_st: 0.016874632017587786, dphi_a_sw: 0.04196194824325292, bias: -0.4155159257466729}
      swing_ankle: {phi_a_sw: -0.05429790856256628, dphi_a_sw: 0.05396586457268122, bias: -0.033485831562213596}
      hip_adduction: {phi_a_st: 0.06245326983898529, dphi_a_st: 0.0787020146413667, phi_roll: -0.0003626741733551062, phi_yaw: -0.08772725769891554, phi_add: 0.10364011536776453, dphi_roll: 0.2594774855826252, dphi_yaw: 0.039479906713816196, dphi_add: 0.04418983326365602, bias: 0.15535169908691182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9705415866797056, inter_leg: 1.1269219917502435, stance_knee: 0.9921733537743695, swing_knee: 1.0287926340215146, stance_ankle: 0.9917858822391119, swing_ankle: 0.9854306608662434, hip_adduction: 1.0316088969267965}
    pd_gains:
      upper_body: {kp: 36.8236370344316, kd: 1.0732714821898344}
      inter_leg: {kp: 28.077904894865394, kd: 0.1998146026053279}
      stance_knee: {kp: 39.615537350404736, kd: 1.2801569867981066}
      swing_knee: {kp: 2.6955090781949305, kd: 0.07805994882381319}
      stance_ankle: {kp: 34.45108201555625, kd: 0.4614747825635737}
      swing_ankle: {kp: 6.70238130441257, kd: 0.45100522252213043}
      hip_adduction: {kp: 15.56568916177736, kd: 1.1104709080660016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12908489078125182, phi_a_st: 0.09198618289958933, dphi_b: -0.13454313332911813, dphi_k_st: 0.08093654658317627, dphi_k_sw: 0.080170083378874, dphi_a_st: -0.07670510936980689, bias: -0.2325302558912058}
      inter_leg: {phi_t_st: 0.1236311473590771, phi_il: 0.06179336789425176, phi_k_st: 0.04461903108914665, phi_k_sw: -0.04744835500623411, phi_a_st: 0.007542885769661193, dphi_il: -0.24852654344790814, bias: 0.6805675757782944}
      stance_knee: {phi_k_st: -0.15751550138822207, dphi_k_st: 0.032009566531242616, bias: 0.15875643080310672}
      swing_knee: {phi_k_sw: 0.08015307532284587, dphi_k_sw: -0.07274662951268891, bias: -0.08368185203521206}
      stance_ankle: {phi_b: -0.030395150896062435, phi_k_st: -0.0608623692222656, phi_a_st: 0.1944524287904777, phi_a_sw: 0.12618919137910659, dphi_t_st: 0.026822732133483223, dphi_il: 0.06441726129137117, dphi_k_st: -0.1381569840363968, dphi_a_st: 0.015176035183072175, dphi_a_sw: 0.04196194824325292, bias: -0.4256709972838985}
      swing_ankle: {phi_a_sw: -0.0396777176726634, dphi_a_sw: 0.04519396381506753, bias: -0.030967759448807315}
      hip_adduction: {phi_a_st: 0.06245326983898529, dphi_a_st: 0.09056948300678644, phi_roll: -0.010301318991103646, phi_yaw: -0.08772725769891554, phi_add: 0.07357250937124082, dphi_roll: 0.27366159455743605, dphi_yaw: 0.04540978942510761, dphi_add: 0.04418983326365602, bias: 0.15535169908691182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9471407473193922, inter_leg: 1.126451354723638, stance_knee: 0.9966851992426213, swing_knee: 1.0254384601170543, stance_ankle: 0.9753438300085254, swing_ankle: 0.9726081804022768, hip_adduction: 1.0295932240316117}
    pd_gains:
      upper_body: {kp: 36.8237700017896, kd: 1.0796289831340846}
      inter_leg: {kp: 28.08961468733033, kd: 0.22195976899374562}
      stance_knee: {kp: 39.61109587205132, kd: 1.288162241218355}
      swing_knee: {kp: 2.7051911818889356, kd: 0.09201901467561986}
      stance_ankle: {kp: 34.43901796400559, kd: 0.49790075719448235}
      swing_ankle: {kp: 6.704580714504682, kd: 0.4693352790822284}
      hip_adduction: {kp: 15.562480621408316, kd: 1.1133559004218772}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1351757745911398, phi_a_st: 0.0982716696063827, dphi_b: -0.12691881776836983, dphi_k_st: 0.09698534597699678, dphi_k_sw: 0.0757228992652214, dphi_a_st: -0.08172941834934198, bias: -0.2304012992320426}
      inter_leg: {phi_t_st: 0.11506368069551252, phi_il: 0.06747661123200938, phi_k_st: 0.041922375020601185, phi_k_sw: -0.04324051061967607, phi_a_st: 0.00706850937743661, dphi_il: -0.255114849420779, bias: 0.6827605362442777}
      stance_knee: {phi_k_st: -0.1482904049838994, dphi_k_st: 0.03904580505807674, bias: 0.15968671133060727}
      swing_knee: {phi_k_sw: 0.07725948389417173, dphi_k_sw: -0.07389655162379938, bias: -0.08260776951790462}
      stance_ankle: {phi_b: -0.03539731442363332, phi_k_st: -0.06244999578816136, phi_a_st: 0.1993061065119604, phi_a_sw: 0.13316665989857254, dphi_t_st: 0.03568422042419144, dphi_il: 0.06255599776896592, dphi_k_st: -0.14186618575662588, dphi_a_st: 0.016936108147358728, dphi_a_sw: 0.04726256477506404, bias: -0.41330580652477994}
      swing_ankle: {phi_a_sw: -0.04098970410624715, dphi_a_sw: 0.04436927429110687, bias: -0.027967409333183296}
      hip_adduction: {phi_a_st: 0.0584143257707304, dphi_a_st: 0.07428685638241193, phi_roll: -0.004069573498988706, phi_yaw: -0.10071106530410989, phi_add: 0.09279965337636, dphi_roll: 0.27143713932838887, dphi_yaw: 0.04095951137715427, dphi_add: 0.048446672488780415, bias: 0.15299480455784736}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9698827951708165, inter_leg: 1.1099145167097038, stance_knee: 0.948949263125543, swing_knee: 1.0402796707826334, stance_ankle: 0.978106896170699, swing_ankle: 0.9757198873145861, hip_adduction: 1.0305109631527676}
    pd_gains:
      upper_body: {kp: 36.8273022132125, kd: 1.072191780374325}
      inter_leg: {kp: 28.087025909842858, kd: 0.20632493997030235}
      stance_knee: {kp: 39.64030026004331, kd: 1.279196345923672}
      swing_knee: {kp: 2.7167456039710456, kd: 0.05543940023721993}
      stance_ankle: {kp: 34.455753090872754, kd: 0.47623163911438904}
      swing_ankle: {kp: 6.732574864573514, kd: 0.45695484648294543}
      hip_adduction: {kp: 15.5786189965155, kd: 1.1145915032720946}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10518209241307248, phi_a_st: 0.05015217794416283, dphi_b: -0.12066942055184009, dphi_k_st: 0.1004890962892359, dphi_k_sw: 0.07897281410051193, dphi_a_st: -0.09919654960224213, bias: -0.2343384886871496}
      inter_leg: {phi_t_st: 0.127689401724996, phi_il: 0.025223092215863836, phi_k_st: 0.03715559732840582, phi_k_sw: -0.03053365839757395, phi_a_st: -0.006160397315348844, dphi_il: -0.25042391292074534, bias: 0.6938343330157475}
      stance_knee: {phi_k_st: -0.12792273379300576, dphi_k_st: 0.026894467923126424, bias: 0.11591674278971115}
      swing_knee: {phi_k_sw: 0.0712211358933315, dphi_k_sw: -0.08541724478660603, bias: -0.07768110153661262}
      stance_ankle: {phi_b: -0.022093569511458928, phi_k_st: -0.05730573759980846, phi_a_st: 0.20498331888328833, phi_a_sw: 0.06628952593667814, dphi_t_st: 0.03005611001017027, dphi_il: 0.057452556598070116, dphi_k_st: -0.16682523206770955, dphi_a_st: 0.018592145687576514, dphi_a_sw: 0.04264462203124647, bias: -0.41729714248095456}
      swing_ankle: {phi_a_sw: -0.023764181068133196, dphi_a_sw: 0.044446392123754154, bias: -0.02207562683013334}
      hip_adduction: {phi_a_st: 0.005554743724752058, dphi_a_st: 0.10358535961793004, phi_roll: 0.016489557190547902, phi_yaw: -0.07932440454510445, phi_add: 0.07276527903084047, dphi_roll: 0.2775388820769201, dphi_yaw: 0.04978204253804112, dphi_add: 0.039515356871955565, bias: 0.16147861124075277}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9688717806441323, inter_leg: 1.1415065673079332, stance_knee: 0.990336780960562, swing_knee: 1.0448842932456042, stance_ankle: 0.9778092096656117, swing_ankle: 0.9642744308774519, hip_adduction: 1.0298703868583}
    pd_gains:
      upper_body: {kp: 36.836663059068414, kd: 1.0751076276410514}
      inter_leg: {kp: 28.080365178136038, kd: 0.20130164110265306}
      stance_knee: {kp: 39.612604779005, kd: 1.2808834522384647}
      swing_knee: {kp: 2.7129083889794834, kd: 0.060483706733514477}
      stance_ankle: {kp: 34.46938718279638, kd: 0.46346003286393295}
      swing_ankle: {kp: 6.724110578482845, kd: 0.4406131428006451}
      hip_adduction: {kp: 15.53000861277966, kd: 1.0968477664888971}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11052242721076119, phi_a_st: 0.08347384543328955, dphi_b: -0.12885495958639195, dphi_k_st: 0.05832985802051449, dphi_k_sw: 0.08102912179630563, dphi_a_st: -0.07620005759843702, bias: -0.24084243828614668}
      inter_leg: {phi_t_st: 0.12166683118270288, phi_il: 0.02931707942288521, phi_k_st: 0.03118449689477877, phi_k_sw: -0.032976637705470796, phi_a_st: -0.002114134860583614, dphi_il: -0.23250587467926095, bias: 0.6803904455151039}
      stance_knee: {phi_k_st: -0.15593470003838408, dphi_k_st: 0.025331730736412542, bias: 0.14509608067779337}
      swing_knee: {phi_k_sw: 0.10542410266572458, dphi_k_sw: -0.09166190444500995, bias: -0.08744777732321779}
      stance_ankle: {phi_b: -0.024678539942228083, phi_k_st: -0.061803482724030676, phi_a_st: 0.18040262503147783, phi_a_sw: 0.13977378796315737, dphi_t_st: 0.018446776660666193, dphi_il: 0.06082422487399594, dphi_k_st: -0.1611896262866362, dphi_a_st: 0.01567830020306952, dphi_a_sw: 0.05113260248269898, bias: -0.41938375271255585}
      swing_ankle: {phi_a_sw: -0.04339729416488044, dphi_a_sw: 0.05081116353234061, bias: -0.03543368662914611}
      hip_adduction: {phi_a_st: 0.0564833205179441, dphi_a_st: 0.08192422791246193, phi_roll: 0.023411383363722046, phi_yaw: -0.10351484253588945, phi_add: 0.10269203756058659, dphi_roll: 0.30078677932574577, dphi_yaw: 0.07081391131243622, dphi_add: 0.04743768396206459, bias: 0.14229628533402872}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96956101348205, inter_leg: 1.152309671714885, stance_knee: 1.0031617179147456, swing_knee: 1.0454893421908034, stance_ankle: 1.0227939024745902, swing_ankle: 0.9660218015206029, hip_adduction: 1.0306100501705944}
    pd_gains:
      upper_body: {kp: 36.791388016150265, kd: 1.0739283626908318}
      inter_leg: {kp: 28.066889933770717, kd: 0.251104321069348}
      stance_knee: {kp: 39.61366003109229, kd: 1.2758932320378131}
      swing_knee: {kp: 2.707638963462311, kd: 0.06380326640144185}
      stance_ankle: {kp: 34.44487472706568, kd: 0.466654574928748}
      swing_ankle: {kp: 6.714918360967003, kd: 0.4303679175388552}
      hip_adduction: {kp: 15.565693607147875, kd: 1.1014275024912827}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12593374180164701, phi_a_st: 0.08294026648618368, dphi_b: -0.12694458597664385, dphi_k_st: 0.05140034665883637, dphi_k_sw: 0.07772216071728244, dphi_a_st: -0.1105334718893906, bias: -0.23788400535018944}
      inter_leg: {phi_t_st: 0.12221043709729948, phi_il: 0.07935556140288545, phi_k_st: 0.032572006280836494, phi_k_sw: -0.02849463683765219, phi_a_st: 0.028181419176791154, dphi_il: -0.2321150273657099, bias: 0.6708313023525595}
      stance_knee: {phi_k_st: -0.12776552132148614, dphi_k_st: 0.03406967059636884, bias: 0.14996185098455297}
      swing_knee: {phi_k_sw: 0.10940439573365758, dphi_k_sw: -0.058920174752174016, bias: -0.09127044924982987}
      stance_ankle: {phi_b: -0.02568599921788587, phi_k_st: -0.07004678381041378, phi_a_st: 0.19763927612811, phi_a_sw: 0.14501448825540242, dphi_t_st: 0.019608574480381127, dphi_il: 0.07174020398830272, dphi_k_st: -0.14986882703970392, dphi_a_st: 0.023410659554744938, dphi_a_sw: 0.04285717327755211, bias: -0.4158311345655641}
      swing_ankle: {phi_a_sw: -0.054971269175870245, dphi_a_sw: 0.06001861710665392, bias: -0.03572623657427375}
      hip_adduction: {phi_a_st: 0.06961912802871545, dphi_a_st: 0.07220184344798003, phi_roll: 0.02003534037935296, phi_yaw: -0.09461451809261412, phi_add: 0.10143483935304955, dphi_roll: 0.28448477495254826, dphi_yaw: 0.07110421831789147, dphi_add: 0.04440968847809065, bias: 0.1513339206563863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950377625212927, inter_leg: 1.123924611162863, stance_knee: 1.0235520934489748, swing_knee: 1.0614965705199917, stance_ankle: 1.0196131225617702, swing_ankle: 0.9787969943524856, hip_adduction: 1.0311349035492834}
    pd_gains:
      upper_body: {kp: 36.82691352145514, kd: 1.0730737337213958}
      inter_leg: {kp: 28.0465494514231, kd: 0.23750543586526787}
      stance_knee: {kp: 39.62739906368347, kd: 1.280253721590003}
      swing_knee: {kp: 2.700800753133001, kd: 0.07065818051831013}
      stance_ankle: {kp: 34.4383846412321, kd: 0.4536909418145867}
      swing_ankle: {kp: 6.714781580442592, kd: 0.47136263050671734}
      hip_adduction: {kp: 15.548410959561034, kd: 1.094681080983634}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10491514764950374, phi_a_st: 0.09861253256874672, dphi_b: -0.13509977646413018, dphi_k_st: 0.08808109529636363, dphi_k_sw: 0.10632996843647542, dphi_a_st: -0.08032114990286279, bias: -0.23316072352437892}
      inter_leg: {phi_t_st: 0.1531654902247199, phi_il: 0.08602719991264215, phi_k_st: 0.06822124223123997, phi_k_sw: -0.07040659904240962, phi_a_st: 0.020875202685055286, dphi_il: -0.2588148695025543, bias: 0.6896019564857826}
      stance_knee: {phi_k_st: -0.14974917948767433, dphi_k_st: 0.025146363071060863, bias: 0.13895655274811786}
      swing_knee: {phi_k_sw: 0.11225479674687038, dphi_k_sw: -0.047461336460579664, bias: -0.10809253022483441}
      stance_ankle: {phi_b: -0.027397902599314107, phi_k_st: -0.060715133256283194, phi_a_st: 0.20013654959099492, phi_a_sw: 0.1367750250337901, dphi_t_st: 0.024567111104291897, dphi_il: 0.07139995200087702, dphi_k_st: -0.1429809391425818, dphi_a_st: 0.02035642277283411, dphi_a_sw: 0.04771777592834143, bias: -0.4228539829472994}
      swing_ankle: {phi_a_sw: -0.03668269118980631, dphi_a_sw: 0.05162590061937626, bias: -0.031234225815940413}
      hip_adduction: {phi_a_st: 0.07746152034699864, dphi_a_st: 0.07388399802514475, phi_roll: -0.0031831798536194104, phi_yaw: -0.07839617993589579, phi_add: 0.09012422569428041, dphi_roll: 0.2464374274494555, dphi_yaw: 0.06197191003543648, dphi_add: 0.011264508187089666, bias: 0.12284696160057575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630980857520136, inter_leg: 1.1506834677098583, stance_knee: 0.9992695346283861, swing_knee: 1.0529519531810039, stance_ankle: 0.9796598170740688, swing_ankle: 0.972448193002823, hip_adduction: 1.0118001209842118}
    pd_gains:
      upper_body: {kp: 36.814851332499494, kd: 1.083023612026088}
      inter_leg: {kp: 28.094399684132913, kd: 0.22267186802808217}
      stance_knee: {kp: 39.62499299703539, kd: 1.2692067957543665}
      swing_knee: {kp: 2.704913863632418, kd: 0.062397163876874516}
      stance_ankle: {kp: 34.45421366805043, kd: 0.4723223126202889}
      swing_ankle: {kp: 6.720966671748076, kd: 0.45340007771283247}
      hip_adduction: {kp: 15.584018529668658, kd: 1.0834764234823704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1219597866431957, phi_a_st: 0.07424294151806898, dphi_b: -0.1335927199543725, dphi_k_st: 0.10198547996761578, dphi_k_sw: 0.085165903737499, dphi_a_st: -0.06980713537199104, bias: -0.24706605268472615}
      inter_leg: {phi_t_st: 0.11632731710230189, phi_il: 0.015435686501604833, phi_k_st: 0.035458584181266045, phi_k_sw: -0.03969039227705961, phi_a_st: -0.0019849026155618022, dphi_il: -0.2326840859700263, bias: 0.6943333677554192}
      stance_knee: {phi_k_st: -0.16564305622207634, dphi_k_st: 0.04249993520408269, bias: 0.1462623628691207}
      swing_knee: {phi_k_sw: 0.12201090162493847, dphi_k_sw: -0.08181943236186587, bias: -0.09379911904567503}
      stance_ankle: {phi_b: -0.02626251642425363, phi_k_st: -0.07642663357666922, phi_a_st: 0.18445921962991224, phi_a_sw: 0.14438253262380427, dphi_t_st: 0.016350184508445498, dphi_il: 0.06546717521595785, dphi_k_st: -0.1667903602458103, dphi_a_st: 0.009682801388480714, dphi_a_sw: 0.048128173301784094, bias: -0.4047992022443569}
      swing_ankle: {phi_a_sw: -0.06699073330888201, dphi_a_sw: 0.06482051531368209, bias: -0.02811595573249858}
      hip_adduction: {phi_a_st: 0.06259375404612308, dphi_a_st: 0.08307874587058527, phi_roll: 0.008336893008089818, phi_yaw: -0.08490761295419098, phi_add: 0.11786510508945916, dphi_roll: 0.30926216422393576, dphi_yaw: 0.06024924954630605, dphi_add: 0.04395546421210818, bias: 0.14277613666401415}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9351745786508006, inter_leg: 1.1187400496142965, stance_knee: 0.9797122306968763, swing_knee: 1.0246735608960946, stance_ankle: 0.9975343246217993, swing_ankle: 0.9752691726575292, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.780827803232675, kd: 1.0431202377104964}
      inter_leg: {kp: 28.042012711315774, kd: 0.23576950470508812}
      stance_knee: {kp: 39.63420528764956, kd: 1.2961554902900592}
      swing_knee: {kp: 2.693940860926867, kd: 0.054617431289224125}
      stance_ankle: {kp: 34.44510316668504, kd: 0.4660265585717735}
      swing_ankle: {kp: 6.737512523491313, kd: 0.46485141910098804}
      hip_adduction: {kp: 15.571721941048144, kd: 1.1063047275327644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11374896047451455, phi_a_st: 0.08936504036535968, dphi_b: -0.15600601142975878, dphi_k_st: 0.0582494670364102, dphi_k_sw: 0.08077723099252056, dphi_a_st: -0.09141707816059023, bias: -0.24476585410783505}
      inter_leg: {phi_t_st: 0.13840211220114146, phi_il: 0.053665534504569914, phi_k_st: 0.022360570767639074, phi_k_sw: -0.06467594078696283, phi_a_st: -0.009321687802664737, dphi_il: -0.2519454686459423, bias: 0.6956891371015123}
      stance_knee: {phi_k_st: -0.11418159788809583, dphi_k_st: 0.044835155306094686, bias: 0.14048820129070808}
      swing_knee: {phi_k_sw: 0.06985385828673783, dphi_k_sw: -0.057792895529407494, bias: -0.0862936605058319}
      stance_ankle: {phi_b: -1.8458942127190774e-05, phi_k_st: -0.05951826014627939, phi_a_st: 0.1495371079288418, phi_a_sw: 0.13370668598753094, dphi_t_st: 0.0054264672347461955, dphi_il: 0.06829282545408084, dphi_k_st: -0.16940785550808657, dphi_a_st: 0.007378830430027806, dphi_a_sw: 0.06773488563510996, bias: -0.41875241119714807}
      swing_ankle: {phi_a_sw: -0.042755559608070696, dphi_a_sw: 0.06468119578956404, bias: -0.03677504348399808}
      hip_adduction: {phi_a_st: -0.006251072792755477, dphi_a_st: 0.07442572350395936, phi_roll: -0.0188401065132836, phi_yaw: -0.08885324267433443, phi_add: 0.05398556257539642, dphi_roll: 0.3204516612288315, dphi_yaw: 0.0776793641334827, dphi_add: 0.026213766639743674, bias: 0.15409563225778683}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9599915418775191, inter_leg: 1.1215833711951508, stance_knee: 0.9694330268731441, swing_knee: 1.0597530586451591, stance_ankle: 0.9925989779300176, swing_ankle: 0.977059425386226, hip_adduction: 1.0308767903480558}
    pd_gains:
      upper_body: {kp: 36.84753715233582, kd: 1.0859606043276095}
      inter_leg: {kp: 28.067741027871644, kd: 0.24168438484798963}
      stance_knee: {kp: 39.641279367287304, kd: 1.2596981822993305}
      swing_knee: {kp: 2.7216397239701107, kd: 0.05665240703937095}
      stance_ankle: {kp: 34.45366903575811, kd: 0.47289355093844276}
      swing_ankle: {kp: 6.697364989775458, kd: 0.45275036340269226}
      hip_adduction: {kp: 15.576509730264414, kd: 1.1034986454582603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09977847385714778, phi_a_st: 0.09904646521287543, dphi_b: -0.13834494954057192, dphi_k_st: 0.060542054261511144, dphi_k_sw: 0.07494735869963795, dphi_a_st: -0.08634741917977068, bias: -0.240742914544341}
      inter_leg: {phi_t_st: 0.11808820720357321, phi_il: 0.03474506004767305, phi_k_st: 0.03127780109329374, phi_k_sw: -0.05261192343228257, phi_a_st: 0.001304932518559133, dphi_il: -0.23144165839976336, bias: 0.7016105476883224}
      stance_knee: {phi_k_st: -0.13098105383099196, dphi_k_st: 0.04814637681105878, bias: 0.11818128500705935}
      swing_knee: {phi_k_sw: 0.10130900634725798, dphi_k_sw: -0.06712080329893257, bias: -0.08431869267045544}
      stance_ankle: {phi_b: -0.03685354811096769, phi_k_st: -0.06128785196298613, phi_a_st: 0.1735104628467401, phi_a_sw: 0.14691504932206584, dphi_t_st: 0.01523188751162204, dphi_il: 0.06792209721600329, dphi_k_st: -0.153478752823973, dphi_a_st: 0.018137666929631115, dphi_a_sw: 0.047438426469038286, bias: -0.4142718238383511}
      swing_ankle: {phi_a_sw: -0.05354567615967454, dphi_a_sw: 0.044117598297437, bias: -0.04636134431625902}
      hip_adduction: {phi_a_st: -0.0009792740885435141, dphi_a_st: 0.0920775071065194, phi_roll: -0.0028608073957660327, phi_yaw: -0.10752847834689712, phi_add: 0.10325993130591181, dphi_roll: 0.2911567096362271, dphi_yaw: 0.05248612388000135, dphi_add: 0.04306879934631133, bias: 0.13441461731428447}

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
    learning_rates: {upper_body: 0.9234941362599836, inter_leg: 1.1317215777444753, stance_knee: 0.9645046497522741, swing_knee: 1.05914387351946, stance_ankle: 1.0011579590038546, swing_ankle: 0.9596138182106229, hip_adduction: 1.0141592774323804}
    pd_gains:
      upper_body: {kp: 36.839718697741496, kd: 1.0582137991912217}
      inter_leg: {kp: 28.06681410278891, kd: 0.22945769826650012}
      stance_knee: {kp: 39.64297407526559, kd: 1.2814256175094672}
      swing_knee: {kp: 2.722819545539259, kd: 0.07201436803151404}
      stance_ankle: {kp: 34.44971689211954, kd: 0.47316787848245134}
      swing_ankle: {kp: 6.694777562000732, kd: 0.45115930790741665}
      hip_adduction: {kp: 15.582367161193739, kd: 1.11448437739655}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10743579970664685, phi_a_st: 0.09437374383293584, dphi_b: -0.14564216900122945, dphi_k_st: 0.05889514380884842, dphi_k_sw: 0.09510396304725587, dphi_a_st: -0.06957949876892411, bias: -0.22933791943920276}
      inter_leg: {phi_t_st: 0.1275854515198323, phi_il: 0.06645211155296624, phi_k_st: 0.030543435926745813, phi_k_sw: -0.04508604236893851, phi_a_st: -0.01081532759743842, dphi_il: -0.2677884751274123, bias: 0.6888958245738491}
      stance_knee: {phi_k_st: -0.15424185049502231, dphi_k_st: 0.025723948347936988, bias: 0.11129572380951756}
      swing_knee: {phi_k_sw: 0.07008939295008136, dphi_k_sw: -0.08933925844550483, bias: -0.12262171341143112}
      stance_ankle: {phi_b: -0.013290317383104327, phi_k_st: -0.05161617384560177, phi_a_st: 0.21618766443596155, phi_a_sw: 0.07320601818694404, dphi_t_st: 0.013037191801220907, dphi_il: 0.045567548650335306, dphi_k_st: -0.15373645512668707, dphi_a_st: 0.02003789730233685, dphi_a_sw: 0.04874229640825228, bias: -0.41571352870888434}
      swing_ankle: {phi_a_sw: -0.02434504494980596, dphi_a_sw: 0.028253610622939875, bias: -0.027695297885528592}
      hip_adduction: {phi_a_st: 0.036969629542300195, dphi_a_st: 0.07557661223637593, phi_roll: 0.005606741321044586, phi_yaw: -0.0644494351161173, phi_add: 0.07233215651474681, dphi_roll: 0.29533116893760875, dphi_yaw: 0.04323501568374658, dphi_add: 0.04967484859479816, bias: 0.1588123367706858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9647535858574438, inter_leg: 1.109004572366298, stance_knee: 0.9731401807883643, swing_knee: 1.0321711288906668, stance_ankle: 0.9811249364020584, swing_ankle: 0.978024107611864, hip_adduction: 1.02393886668424}
    pd_gains:
      upper_body: {kp: 36.78019970429674, kd: 1.0468276684253568}
      inter_leg: {kp: 28.06738863456304, kd: 0.19301054061372794}
      stance_knee: {kp: 39.62145446463928, kd: 1.290549793083748}
      swing_knee: {kp: 2.686126570841422, kd: 0.07869127893215053}
      stance_ankle: {kp: 34.43921960032169, kd: 0.45593212477289813}
      swing_ankle: {kp: 6.719064164024643, kd: 0.443109507076296}
      hip_adduction: {kp: 15.590128545555581, kd: 1.0671708153456785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10222584594457565, phi_a_st: 0.06674021404370979, dphi_b: -0.14541265884174048, dphi_k_st: 0.04042287428503584, dphi_k_sw: 0.07707884326588121, dphi_a_st: -0.0763570656134818, bias: -0.23261092471467276}
      inter_leg: {phi_t_st: 0.14722033150261563, phi_il: 0.06417765561748824, phi_k_st: 0.03779614223326049, phi_k_sw: -0.060275213143751415, phi_a_st: -0.010313754009520766, dphi_il: -0.2278832214914298, bias: 0.675692338726832}
      stance_knee: {phi_k_st: -0.14794868289426952, dphi_k_st: 0.02782897707475546, bias: 0.13977958783926991}
      swing_knee: {phi_k_sw: 0.056416018658465614, dphi_k_sw: -0.07828747571379922, bias: -0.07571353547376419}
      stance_ankle: {phi_b: -0.03942817295941938, phi_k_st: -0.0703776070855831, phi_a_st: 0.16756372741291894, phi_a_sw: 0.11635265706645256, dphi_t_st: 0.009919453601649739, dphi_il: 0.04916364791253731, dphi_k_st: -0.1331088325362592, dphi_a_st: 0.008213729188390284, dphi_a_sw: 0.03731848541744717, bias: -0.40356340337760493}
      swing_ankle: {phi_a_sw: -0.06915825116289703, dphi_a_sw: 0.05025621734599134, bias: -0.040064751154951186}
      hip_adduction: {phi_a_st: -0.003193198658661753, dphi_a_st: 0.07981489118571089, phi_roll: -0.024557689753159074, phi_yaw: -0.08010459259929864, phi_add: 0.07391953721359568, dphi_roll: 0.2550055236411111, dphi_yaw: 0.055315881216329854, dphi_add: 0.04445559357496564, bias: 0.14595249881472294}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391664788213447, inter_leg: 1.118186926191513, stance_knee: 0.9659857076435565, swing_knee: 1.0359488916554527, stance_ankle: 0.9914957681491754, swing_ankle: 0.97172244816896, hip_adduction: 1.010464040393732}
    pd_gains:
      upper_body: {kp: 36.827456079609966, kd: 1.062407050014098}
      inter_leg: {kp: 28.06610544303152, kd: 0.20666821482819137}
      stance_knee: {kp: 39.6334790399846, kd: 1.2857521464681474}
      swing_knee: {kp: 2.7151156509490284, kd: 0.07840182652575925}
      stance_ankle: {kp: 34.430602479936994, kd: 0.4765051025062333}
      swing_ankle: {kp: 6.729857431625414, kd: 0.4418656093685514}
      hip_adduction: {kp: 15.588170786015251, kd: 1.1229393992809442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10851275941741269, phi_a_st: 0.049208277964663094, dphi_b: -0.1449387997904486, dphi_k_st: 0.03942177988491613, dphi_k_sw: 0.0727423953934305, dphi_a_st: -0.08046481213205006, bias: -0.24394713907534876}
      inter_leg: {phi_t_st: 0.11357499773930602, phi_il: 0.003651962108917553, phi_k_st: 0.032546228393551424, phi_k_sw: -0.057706307376921395, phi_a_st: -0.016349758757969235, dphi_il: -0.21613327759662818, bias: 0.6769988647683518}
      stance_knee: {phi_k_st: -0.16967507836668277, dphi_k_st: 0.04694437852761129, bias: 0.12080230646623154}
      swing_knee: {phi_k_sw: 0.05044331329075675, dphi_k_sw: -0.09180817788980629, bias: -0.07837046795843343}
      stance_ankle: {phi_b: -0.011485338870904875, phi_k_st: -0.07022104287028716, phi_a_st: 0.22046591202568205, phi_a_sw: 0.09039513183142317, dphi_t_st: 0.039483999607666416, dphi_il: 0.03910640047474162, dphi_k_st: -0.13696024692597583, dphi_a_st: 0.007974098689776703, dphi_a_sw: 0.03950819805069112, bias: -0.4099489291760769}
      swing_ankle: {phi_a_sw: -0.03508883057255808, dphi_a_sw: 0.044088221637226754, bias: -0.03611402025618606}
      hip_adduction: {phi_a_st: 0.007197979020193562, dphi_a_st: 0.09115979435910362, phi_roll: -0.019066701184410152, phi_yaw: -0.08540157342394519, phi_add: 0.06361399758667577, dphi_roll: 0.31034768006734303, dphi_yaw: 0.0617763725540141, dphi_add: 0.04446302128164839, bias: 0.1569883542276954}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9476059459558014, inter_leg: 1.1284502722386625, stance_knee: 0.9871557312124242, swing_knee: 1.0315707954989617, stance_ankle: 0.9866428441531532, swing_ankle: 0.9627629901104064, hip_adduction: 1.0389213009387221}
    pd_gains:
      upper_body: {kp: 36.78465753647989, kd: 1.0527551309304077}
      inter_leg: {kp: 28.040907331377444, kd: 0.23710268877091079}
      stance_knee: {kp: 39.63946511858225, kd: 1.2702338332202074}
      swing_knee: {kp: 2.695661102661278, kd: 0.09070693888267892}
      stance_ankle: {kp: 34.45175488371543, kd: 0.4634036560394196}
      swing_ankle: {kp: 6.723097218555469, kd: 0.4693290361055048}
      hip_adduction: {kp: 15.532568222119664, kd: 1.1046457729350094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08976660217745072, phi_a_st: 0.08438017244099254, dphi_b: -0.14373484300844536, dphi_k_st: 0.08797720166545864, dphi_k_sw: 0.07920531832736245, dphi_a_st: -0.08193280423495097, bias: -0.23331631126212277}
      inter_leg: {phi_t_st: 0.13291022970427724, phi_il: 0.05340042652495597, phi_k_st: 0.011562982267972945, phi_k_sw: -0.0378828060809134, phi_a_st: -0.006953286256304047, dphi_il: -0.24441657986521687, bias: 0.6791486328750901}
      stance_knee: {phi_k_st: -0.10039398695266516, dphi_k_st: 0.019599701165670388, bias: 0.09078575500214864}
      swing_knee: {phi_k_sw: 0.10041240585083346, dphi_k_sw: -0.09828207410119477, bias: -0.08939594174226267}
      stance_ankle: {phi_b: -0.019850075204860686, phi_k_st: -0.05107525727366253, phi_a_st: 0.16194061835730966, phi_a_sw: 0.0892652494160658, dphi_t_st: 0.012477312776146093, dphi_il: 0.05835708427422262, dphi_k_st: -0.157305962504279, dphi_a_st: 0.006280317205942283, dphi_a_sw: 0.04099262515480819, bias: -0.4179465737925035}
      swing_ankle: {phi_a_sw: -0.051992728336574756, dphi_a_sw: 0.05756243511736718, bias: -0.02316878772611201}
      hip_adduction: {phi_a_st: 0.03972084739750275, dphi_a_st: 0.0674735954711678, phi_roll: 0.017193469477546585, phi_yaw: -0.08768435306495642, phi_add: 0.09626994585892112, dphi_roll: 0.3038359382043504, dphi_yaw: 0.061994165286431153, dphi_add: 0.02940643282377505, bias: 0.1863340100697537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9206661876449042, inter_leg: 1.1376649713056706, stance_knee: 0.961295121841882, swing_knee: 1.0303808542330428, stance_ankle: 0.9791069001127489, swing_ankle: 0.9810440823417275, hip_adduction: 1.0013655260580703}
    pd_gains:
      upper_body: {kp: 36.838036572997595, kd: 1.0598195275726878}
      inter_leg: {kp: 28.062897365914317, kd: 0.19838713244249137}
      stance_knee: {kp: 39.62422609869796, kd: 1.2916564232367935}
      swing_knee: {kp: 2.7089746659584706, kd: 0.06745760705081155}
      stance_ankle: {kp: 34.44949899122992, kd: 0.468173092764308}
      swing_ankle: {kp: 6.7119596900391345, kd: 0.44837196204613766}
      hip_adduction: {kp: 15.556449652791677, kd: 1.1147250952836696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11183711304907402, phi_a_st: 0.043356225772295094, dphi_b: -0.11771657561044967, dphi_k_st: 0.07009074516486401, dphi_k_sw: 0.09984076603071744, dphi_a_st: -0.08097947895940874, bias: -0.23441736016869053}
      inter_leg: {phi_t_st: 0.12847783700396093, phi_il: 0.03284790612385973, phi_k_st: 0.04801263530013478, phi_k_sw: -0.042655087354951576, phi_a_st: -0.02421130378990912, dphi_il: -0.22515526674407013, bias: 0.6990779479409136}
      stance_knee: {phi_k_st: -0.15580766733424806, dphi_k_st: 0.03852538287905124, bias: 0.11648538741808935}
      swing_knee: {phi_k_sw: 0.07356780568926413, dphi_k_sw: -0.07594342786845633, bias: -0.09200809632067389}
      stance_ankle: {phi_b: -0.015611175351261705, phi_k_st: -0.05996561873966942, phi_a_st: 0.20772574489320583, phi_a_sw: 0.07431767608994386, dphi_t_st: 0.03307240386960504, dphi_il: 0.045286781589152274, dphi_k_st: -0.1624902026463643, dphi_a_st: 0.03114133223677041, dphi_a_sw: 0.04124355630397101, bias: -0.40742862543144187}
      swing_ankle: {phi_a_sw: -0.04013054661966306, dphi_a_sw: 0.03274427412139824, bias: -0.023028423146595298}
      hip_adduction: {phi_a_st: 0.06097791001075723, dphi_a_st: 0.12124539897083471, phi_roll: -0.00016203874197526355, phi_yaw: -0.07118045491320774, phi_add: 0.07629355793590172, dphi_roll: 0.2946634382588561, dphi_yaw: 0.042870352536200515, dphi_add: 0.04813506021562639, bias: 0.1513565641859584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590483599640555, inter_leg: 1.1252212260280694, stance_knee: 1.0022609633335466, swing_knee: 1.0348315206974295, stance_ankle: 0.9788583792585408, swing_ankle: 0.9744093053080937, hip_adduction: 1.0267021413097102}
    pd_gains:
      upper_body: {kp: 36.793448370003325, kd: 1.0545233882566072}
      inter_leg: {kp: 28.069298663754626, kd: 0.18566365805369017}
      stance_knee: {kp: 39.61763391035025, kd: 1.2656874683541532}
      swing_knee: {kp: 2.6872674541387505, kd: 0.07933017102408219}
      stance_ankle: {kp: 34.436740642685216, kd: 0.4550149199717264}
      swing_ankle: {kp: 6.694241003188826, kd: 0.46884665629850203}
      hip_adduction: {kp: 15.586407258754733, kd: 1.0967718356936011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10623681603311533, phi_a_st: 0.09313581209655682, dphi_b: -0.11903942787554832, dphi_k_st: 0.04199112301070171, dphi_k_sw: 0.07561429023823384, dphi_a_st: -0.0774646434983226, bias: -0.24175760889285586}
      inter_leg: {phi_t_st: 0.14940225469723994, phi_il: 0.04766501819912087, phi_k_st: 0.025613524101417963, phi_k_sw: -0.05743569471697509, phi_a_st: -0.019961129972609733, dphi_il: -0.24779846110079448, bias: 0.692706620865507}
      stance_knee: {phi_k_st: -0.1521165875306036, dphi_k_st: 0.03261443660391862, bias: 0.1417503573199764}
      swing_knee: {phi_k_sw: 0.08580600922561867, dphi_k_sw: -0.06783426520574035, bias: -0.08378345832315157}
      stance_ankle: {phi_b: -0.020286442829126942, phi_k_st: -0.056677403329637416, phi_a_st: 0.1654290662849289, phi_a_sw: 0.1221886586794252, dphi_t_st: 0.033355100759050446, dphi_il: 0.04993747201516079, dphi_k_st: -0.13440431608514197, dphi_a_st: 0.015758172146755546, dphi_a_sw: 0.042090904351323045, bias: -0.4083137759040621}
      swing_ankle: {phi_a_sw: -0.05207089280922988, dphi_a_sw: 0.013490952760250214, bias: -0.02921925914012077}
      hip_adduction: {phi_a_st: -0.008612274836788909, dphi_a_st: 0.06708131993875, phi_roll: -0.025548412887351594, phi_yaw: -0.08190658664326263, phi_add: 0.07449702078503986, dphi_roll: 0.3018942065548402, dphi_yaw: 0.05449082542021415, dphi_add: 0.049896922016987456, bias: 0.15555108757857097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9319155797501462, inter_leg: 1.1174872596879968, stance_knee: 0.9728240523333036, swing_knee: 1.0525829495729875, stance_ankle: 1.000812211076963, swing_ankle: 0.9726710653058579, hip_adduction: 1.0047736457165217}
    pd_gains:
      upper_body: {kp: 36.7972393349591, kd: 1.054502809902642}
      inter_leg: {kp: 28.0675026270425, kd: 0.23497395383045738}
      stance_knee: {kp: 39.60945727429608, kd: 1.2569647836969597}
      swing_knee: {kp: 2.7021797986385905, kd: 0.07537225506599268}
      stance_ankle: {kp: 34.43799034022105, kd: 0.4640475295945383}
      swing_ankle: {kp: 6.717535760675907, kd: 0.46455765993375187}
      hip_adduction: {kp: 15.578237355223983, kd: 1.093022965215809}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08506237615333237, phi_a_st: 0.0944143164753261, dphi_b: -0.1576936773670516, dphi_k_st: 0.09268523337163598, dphi_k_sw: 0.08388189793960625, dphi_a_st: -0.1082844708723204, bias: -0.2403544502427088}
      inter_leg: {phi_t_st: 0.13126728550628505, phi_il: 0.028079624080565482, phi_k_st: 0.03876316906628011, phi_k_sw: -0.06545700321816061, phi_a_st: -0.02555239276381321, dphi_il: -0.24170918630126723, bias: 0.6939182227961166}
      stance_knee: {phi_k_st: -0.09734925596419522, dphi_k_st: 0.023154355388129787, bias: 0.10808199232484156}
      swing_knee: {phi_k_sw: 0.09265823277748367, dphi_k_sw: -0.08895789186040565, bias: -0.08054544599221475}
      stance_ankle: {phi_b: -0.02856789805050681, phi_k_st: -0.05769264653032465, phi_a_st: 0.15440527137627502, phi_a_sw: 0.14539251201255404, dphi_t_st: 0.04236964884552295, dphi_il: 0.05835702132781603, dphi_k_st: -0.15277471390709776, dphi_a_st: 0.010885969524698521, dphi_a_sw: 0.0586321461265152, bias: -0.4251062617479022}
      swing_ankle: {phi_a_sw: -0.05722715249891851, dphi_a_sw: -0.012173400254017003, bias: -0.034166038233521226}
      hip_adduction: {phi_a_st: 0.06551792971962062, dphi_a_st: 0.07542118384783089, phi_roll: 0.015148705935992605, phi_yaw: -0.10291848696663573, phi_add: 0.05150281185008493, dphi_roll: 0.26614956611824564, dphi_yaw: 0.06613991524238741, dphi_add: 0.04383511729656188, bias: 0.16925966077601867}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933558563436743, inter_leg: 1.1277274869748637, stance_knee: 0.9527111340063764, swing_knee: 1.0543399202302883, stance_ankle: 1.0001919466082596, swing_ankle: 0.9837751008674693, hip_adduction: 1.024117036684912}
    pd_gains:
      upper_body: {kp: 36.8473741752904, kd: 1.057278541981908}
      inter_leg: {kp: 28.07742141333264, kd: 0.2364595945370128}
      stance_knee: {kp: 39.6467832406587, kd: 1.2817385930573655}
      swing_knee: {kp: 2.7029094370190028, kd: 0.08347215281148218}
      stance_ankle: {kp: 34.44563651771971, kd: 0.4706288882189532}
      swing_ankle: {kp: 6.729112630858968, kd: 0.47035305447948955}
      hip_adduction: {kp: 15.57848576108774, kd: 1.0863247725049616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11022796410651477, phi_a_st: 0.07151074343761527, dphi_b: -0.14682016253838548, dphi_k_st: 0.10260983700086695, dphi_k_sw: 0.08155773922640856, dphi_a_st: -0.06911415148572192, bias: -0.24481254174672953}
      inter_leg: {phi_t_st: 0.12956698034467062, phi_il: 0.019871777493255166, phi_k_st: 0.03816338691778127, phi_k_sw: -0.06410104851359241, phi_a_st: -0.011298124467840955, dphi_il: -0.2513996758361784, bias: 0.6918756523940676}
      stance_knee: {phi_k_st: -0.1287749684713879, dphi_k_st: 0.03403833137086337, bias: 0.1072413113371341}
      swing_knee: {phi_k_sw: 0.10026749497993764, dphi_k_sw: -0.07213505713004262, bias: -0.09879328698017424}
      stance_ankle: {phi_b: -0.02800652922855803, phi_k_st: -0.05911650888306131, phi_a_st: 0.1540934186657747, phi_a_sw: 0.1337212643828137, dphi_t_st: 0.043673886983689805, dphi_il: 0.048269750951637116, dphi_k_st: -0.1461720981150425, dphi_a_st: 0.005021133048431003, dphi_a_sw: 0.049578331564458906, bias: -0.41026237711267205}
      swing_ankle: {phi_a_sw: -0.05003468970515768, dphi_a_sw: 0.05002332986484148, bias: -0.051314503193086176}
      hip_adduction: {phi_a_st: 0.0658732731522807, dphi_a_st: 0.061690322983148776, phi_roll: -0.03146859948147507, phi_yaw: -0.07796936945878295, phi_add: 0.05200404481410241, dphi_roll: 0.293868463858498, dphi_yaw: 0.08183472722252598, dphi_add: 0.03344011989237003, bias: 0.1500765167190588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9655372334008513, inter_leg: 1.1166107637459781, stance_knee: 0.9932010532053818, swing_knee: 1.0566700255940846, stance_ankle: 0.9870499121119569, swing_ankle: 0.9730701441532446, hip_adduction: 1.0138658626606234}
    pd_gains:
      upper_body: {kp: 36.8462628548415, kd: 1.0589528249442945}
      inter_leg: {kp: 28.052813520432217, kd: 0.23286830495233943}
      stance_knee: {kp: 39.60891696046944, kd: 1.2774610419966355}
      swing_knee: {kp: 2.6920152393530423, kd: 0.08468851585496051}
      stance_ankle: {kp: 34.4518865453334, kd: 0.45896794719046996}
      swing_ankle: {kp: 6.72408319649409, kd: 0.4684011951452122}
      hip_adduction: {kp: 15.552801784063119, kd: 1.0987977945200271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11257800314621802, phi_a_st: 0.09086971471999493, dphi_b: -0.1401084973402072, dphi_k_st: 0.08512773049344433, dphi_k_sw: 0.06937272426643395, dphi_a_st: -0.06755439160094842, bias: -0.23586606381083755}
      inter_leg: {phi_t_st: 0.13153478793356824, phi_il: 0.08064067187506038, phi_k_st: 0.033870219791036764, phi_k_sw: -0.029571951973268274, phi_a_st: -0.00622631515351587, dphi_il: -0.24354373626620102, bias: 0.6768838988035926}
      stance_knee: {phi_k_st: -0.1304418330734227, dphi_k_st: 0.030856169787785815, bias: 0.14510101936457304}
      swing_knee: {phi_k_sw: 0.09944516180509942, dphi_k_sw: -0.05284182527688265, bias: -0.09195563422342187}
      stance_ankle: {phi_b: -0.02399560074095982, phi_k_st: -0.05798270490693763, phi_a_st: 0.16432027795210896, phi_a_sw: 0.13368850019083184, dphi_t_st: 0.008964156454406444, dphi_il: 0.04017809514999914, dphi_k_st: -0.1540105681713117, dphi_a_st: 0.018253037306098476, dphi_a_sw: 0.050599659432905814, bias: -0.4175089324195155}
      swing_ankle: {phi_a_sw: -0.05113984869308088, dphi_a_sw: 0.01799621266886305, bias: -0.04249100822295799}
      hip_adduction: {phi_a_st: 0.06035489561903295, dphi_a_st: 0.05583308384023285, phi_roll: -0.024332979152796433, phi_yaw: -0.06664949103196728, phi_add: 0.0726719895098639, dphi_roll: 0.2667429482942331, dphi_yaw: 0.04504611899998247, dphi_add: 0.0301831075352755, bias: 0.15231234934548957}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235408001130828, inter_leg: 1.0921615729106084, stance_knee: 0.9781838693417413, swing_knee: 1.0304940116627401, stance_ankle: 0.973204537129641, swing_ankle: 0.9817801210737858, hip_adduction: 1.029716328573854}
    pd_gains:
      upper_body: {kp: 36.772722315225714, kd: 1.0328021429841585}
      inter_leg: {kp: 28.09543280242713, kd: 0.20413938536092863}
      stance_knee: {kp: 39.64017463470752, kd: 1.2772253486197387}
      swing_knee: {kp: 2.7018024156206217, kd: 0.063306977164818}
      stance_ankle: {kp: 34.42987136744353, kd: 0.46532340271132444}
      swing_ankle: {kp: 6.73800093765378, kd: 0.4467615019070513}
      hip_adduction: {kp: 15.580989363952284, kd: 1.0957715461234503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09825197641453702, phi_a_st: 0.08671177987881508, dphi_b: -0.148805949480639, dphi_k_st: 0.05648039573760155, dphi_k_sw: 0.08188609234444835, dphi_a_st: -0.06937008148938623, bias: -0.23629890056690286}
      inter_leg: {phi_t_st: 0.14944123662955414, phi_il: 0.04576619285746142, phi_k_st: 0.03424869683048697, phi_k_sw: -0.04262865964948487, phi_a_st: 0.0033313090561708715, dphi_il: -0.24106099931994132, bias: 0.6700419970604522}
      stance_knee: {phi_k_st: -0.15813508026088166, dphi_k_st: 0.04296751848512094, bias: 0.1272436589301942}
      swing_knee: {phi_k_sw: 0.046559860521766354, dphi_k_sw: -0.08733120142762604, bias: -0.06928406664215153}
      stance_ankle: {phi_b: 0.0039836095699917725, phi_k_st: -0.0708517877571849, phi_a_st: 0.15192777515338737, phi_a_sw: 0.11674434113707233, dphi_t_st: 0.022757692343027422, dphi_il: 0.05789603842727083, dphi_k_st: -0.16975141446118125, dphi_a_st: 0.0194836753960111, dphi_a_sw: 0.061776395819895906, bias: -0.40054889372503244}
      swing_ankle: {phi_a_sw: -0.059024235336458085, dphi_a_sw: 0.06156596293276015, bias: -0.015557453741756211}
      hip_adduction: {phi_a_st: -0.01192754455091086, dphi_a_st: 0.08987506132788621, phi_roll: 0.016768034133406738, phi_yaw: -0.0871626904510585, phi_add: 0.07628852617670952, dphi_roll: 0.3074828108154718, dphi_yaw: 0.08631006733619279, dphi_add: 0.044929253081653645, bias: 0.14998927833501008}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9439252905919933, inter_leg: 1.1265555039122217, stance_knee: 0.9736853859891202, swing_knee: 1.0603844191281575, stance_ankle: 0.9970472908926526, swing_ankle: 0.9670113755037433, hip_adduction: 1.035280265355932}
    pd_gains:
      upper_body: {kp: 36.782690915666215, kd: 1.0709347419747326}
      inter_leg: {kp: 28.03936527928586, kd: 0.2160094826231915}
      stance_knee: {kp: 39.60083040162804, kd: 1.2794390412526049}
      swing_knee: {kp: 2.7168311722702314, kd: 0.08727061363874425}
      stance_ankle: {kp: 34.45168244246666, kd: 0.4722220143356961}
      swing_ankle: {kp: 6.715343569728547, kd: 0.4685978939557182}
      hip_adduction: {kp: 15.583380876007338, kd: 1.1016182556845089}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09486811252533582, phi_a_st: 0.06524951729157999, dphi_b: -0.14640703533205104, dphi_k_st: 0.08827074844559737, dphi_k_sw: 0.08821484366116707, dphi_a_st: -0.07930445328878483, bias: -0.23615760882590991}
      inter_leg: {phi_t_st: 0.13467431969031293, phi_il: 0.06434305452323683, phi_k_st: 0.021154343406159164, phi_k_sw: -0.06607718034735895, phi_a_st: -0.019443358466485705, dphi_il: -0.26931016645062883, bias: 0.69202145582531}
      stance_knee: {phi_k_st: -0.1260243377978551, dphi_k_st: 0.04007444136853697, bias: 0.11161687125467205}
      swing_knee: {phi_k_sw: 0.09974300944361933, dphi_k_sw: -0.09809401959611733, bias: -0.10320373669729846}
      stance_ankle: {phi_b: -0.02266072707975475, phi_k_st: -0.04385389031237635, phi_a_st: 0.1644030838613806, phi_a_sw: 0.12570673102605737, dphi_t_st: 0.00535069683334183, dphi_il: 0.05490472266948189, dphi_k_st: -0.15459383139574606, dphi_a_st: -0.004914907881595978, dphi_a_sw: 0.013548136167005549, bias: -0.41697400086019865}
      swing_ankle: {phi_a_sw: -0.05073889118230475, dphi_a_sw: -0.012060380131736225, bias: -0.029021919540143614}
      hip_adduction: {phi_a_st: 0.07773070979785168, dphi_a_st: 0.06923554185687943, phi_roll: 0.02563859870514052, phi_yaw: -0.08492145043786296, phi_add: 0.09525271663922265, dphi_roll: 0.2963234358625141, dphi_yaw: 0.05588162961646625, dphi_add: 0.0278749664940854, bias: 0.18000726849955154}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9588095923121549, inter_leg: 1.1610485380160067, stance_knee: 0.9649445567659124, swing_knee: 1.0329854026503416, stance_ankle: 0.9987958194020826, swing_ankle: 0.9810095804713374, hip_adduction: 1.0194031586008026}
    pd_gains:
      upper_body: {kp: 36.832329146696225, kd: 1.0618170896370112}
      inter_leg: {kp: 28.049505092351684, kd: 0.23604266973038066}
      stance_knee: {kp: 39.61918132378572, kd: 1.2878805760101633}
      swing_knee: {kp: 2.695311866427655, kd: 0.06414212358483792}
      stance_ankle: {kp: 34.47008192658633, kd: 0.4628545506612471}
      swing_ankle: {kp: 6.722837796186437, kd: 0.47395085698003003}
      hip_adduction: {kp: 15.594236260696785, kd: 1.1070093892388573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10984374268852702, phi_a_st: 0.09446717670821986, dphi_b: -0.16014609950509773, dphi_k_st: 0.06117871022999745, dphi_k_sw: 0.07705948199040963, dphi_a_st: -0.08001638592178605, bias: -0.24277286686983585}
      inter_leg: {phi_t_st: 0.12113921842268759, phi_il: 0.023896641941596446, phi_k_st: 0.041613858582369094, phi_k_sw: -0.04832371877278355, phi_a_st: 0.007681242266879673, dphi_il: -0.2306514619385286, bias: 0.7073215942031559}
      stance_knee: {phi_k_st: -0.13874163767998132, dphi_k_st: 0.027647829724288867, bias: 0.10976750048059054}
      swing_knee: {phi_k_sw: 0.06839660881298709, dphi_k_sw: -0.061836785755836905, bias: -0.0794558343471467}
      stance_ankle: {phi_b: -0.0350512434835901, phi_k_st: -0.06499941151868463, phi_a_st: 0.16272307735620872, phi_a_sw: 0.13789294409197286, dphi_t_st: 0.03672981475200506, dphi_il: 0.08106570578098424, dphi_k_st: -0.1744889605722836, dphi_a_st: 0.01783528497598196, dphi_a_sw: 0.02368644877660535, bias: -0.4192794368428935}
      swing_ankle: {phi_a_sw: -0.040117753193333584, dphi_a_sw: 0.06368022421903896, bias: -0.031770904008659236}
      hip_adduction: {phi_a_st: 0.004596178741584864, dphi_a_st: 0.07971270460947537, phi_roll: -0.02564533465276607, phi_yaw: -0.0775653828824435, phi_add: 0.05322797224477717, dphi_roll: 0.3172045139982268, dphi_yaw: 0.05759187364579984, dphi_add: 0.04609947569136533, bias: 0.15498960015313504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312089442846131, inter_leg: 1.1157901285854792, stance_knee: 0.9650240252937983, swing_knee: 0.977251641067824, stance_ankle: 0.9763655520637277, swing_ankle: 0.9867036614319094, hip_adduction: 1.0703329733772349}
    pd_gains:
      upper_body: {kp: 36.786172731413025, kd: 1.1008802355686227}
      inter_leg: {kp: 28.068940017602603, kd: 0.19158199294308137}
      stance_knee: {kp: 39.64282378670966, kd: 1.2714427848984011}
      swing_knee: {kp: 2.7056858463968267, kd: 0.052420569946239094}
      stance_ankle: {kp: 34.44127805636959, kd: 0.4571149623501785}
      swing_ankle: {kp: 6.6897080934896005, kd: 0.43661694077181384}
      hip_adduction: {kp: 15.566027608514588, kd: 1.1435267766477606}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09572231558519909, phi_a_st: 0.08882498660915673, dphi_b: -0.1776346053269066, dphi_k_st: 0.06357911648854403, dphi_k_sw: 0.10304323649919653, dphi_a_st: -0.08219497091316921, bias: -0.23838226921661412}
      inter_leg: {phi_t_st: 0.12608837259564432, phi_il: 0.0426768538414451, phi_k_st: 0.02954170527002725, phi_k_sw: -0.061539473246808855, phi_a_st: -0.017094071974954946, dphi_il: -0.27872686488843024, bias: 0.7043858561181071}
      stance_knee: {phi_k_st: -0.11193985270202239, dphi_k_st: 0.02363514618313122, bias: 0.10905995335069128}
      swing_knee: {phi_k_sw: 0.058484710593305414, dphi_k_sw: -0.0651177645665875, bias: -0.09003279700516617}
      stance_ankle: {phi_b: -0.024742264605658742, phi_k_st: -0.05973968425769603, phi_a_st: 0.21931443594386707, phi_a_sw: 0.13844763830994286, dphi_t_st: 0.02626945081577043, dphi_il: 0.05051597454371309, dphi_k_st: -0.17551315524117014, dphi_a_st: 0.005693882845096198, dphi_a_sw: 0.04074280249247345, bias: -0.3860378150940831}
      swing_ankle: {phi_a_sw: -0.0515013360811047, dphi_a_sw: -0.007343967421027234, bias: -0.02852614178692446}
      hip_adduction: {phi_a_st: 0.05494680049478926, dphi_a_st: 0.11104287391892056, phi_roll: 0.007152370807959432, phi_yaw: -0.10839621730772883, phi_add: 0.10205556624347877, dphi_roll: 0.29776442149440613, dphi_yaw: 0.05977488930695591, dphi_add: -0.008672771362874313, bias: 0.17082650108904027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9641813398731494, inter_leg: 1.1143954804552365, stance_knee: 0.9569876307638971, swing_knee: 1.0352017675491711, stance_ankle: 1.0012126494242057, swing_ankle: 0.9844853114331147, hip_adduction: 1.0095845310675702}
    pd_gains:
      upper_body: {kp: 36.80177814763047, kd: 1.0518114156290077}
      inter_leg: {kp: 28.074477651263425, kd: 0.19634224443338652}
      stance_knee: {kp: 39.64705670386782, kd: 1.2771934417335529}
      swing_knee: {kp: 2.703893826483037, kd: 0.07814461847387164}
      stance_ankle: {kp: 34.45512915636369, kd: 0.4680819942212152}
      swing_ankle: {kp: 6.711603683756614, kd: 0.4727729266161032}
      hip_adduction: {kp: 15.573579960939316, kd: 1.0801318004002336}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11513368933033906, phi_a_st: 0.08523639919652566, dphi_b: -0.1505173722570693, dphi_k_st: 0.10404664708767528, dphi_k_sw: 0.08588168086199346, dphi_a_st: -0.10852069405018175, bias: -0.24066936533041075}
      inter_leg: {phi_t_st: 0.13998823362915955, phi_il: 0.02242272422910935, phi_k_st: 0.042878515612409046, phi_k_sw: -0.0587234819704779, phi_a_st: -0.007142508073551368, dphi_il: -0.2532208957453599, bias: 0.6856796205498039}
      stance_knee: {phi_k_st: -0.0922831504024219, dphi_k_st: 0.025705150065459405, bias: 0.10892386958757953}
      swing_knee: {phi_k_sw: 0.07161740903481087, dphi_k_sw: -0.08283188145707064, bias: -0.1010517147727716}
      stance_ankle: {phi_b: -0.015147500696463097, phi_k_st: -0.0598356825681512, phi_a_st: 0.16022724986268483, phi_a_sw: 0.14090138427650026, dphi_t_st: 0.048864446623879725, dphi_il: 0.053835718744849353, dphi_k_st: -0.14590700050266409, dphi_a_st: 0.014942753734043083, dphi_a_sw: 0.06270130869383195, bias: -0.4249076682008351}
      swing_ankle: {phi_a_sw: -0.045906295811724895, dphi_a_sw: 0.05575978211675792, bias: -0.023078507458675925}
      hip_adduction: {phi_a_st: 0.0631453972240727, dphi_a_st: 0.07242030862658559, phi_roll: 0.009018878389931161, phi_yaw: -0.10120747254925877, phi_add: 0.05546663752666611, dphi_roll: 0.29993222250222623, dphi_yaw: 0.0759472213494636, dphi_add: 0.029018783231437188, bias: 0.14360306513909268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9787663094688863, inter_leg: 1.1200971235386148, stance_knee: 1.0000700197621917, swing_knee: 1.0289020106041915, stance_ankle: 0.9834541361770462, swing_ankle: 0.9700582913284794, hip_adduction: 1.0719241063588623}
    pd_gains:
      upper_body: {kp: 36.787053095568034, kd: 1.1021068507575624}
      inter_leg: {kp: 28.07253345000258, kd: 0.20233925253688853}
      stance_knee: {kp: 39.64475356288725, kd: 1.2873348044295738}
      swing_knee: {kp: 2.7059911387939866, kd: 0.05195330101027708}
      stance_ankle: {kp: 34.437977146568905, kd: 0.46097619219714747}
      swing_ankle: {kp: 6.695625017930742, kd: 0.44754455617646477}
      hip_adduction: {kp: 15.585137484505267, kd: 1.138770599624776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0937930892667853, phi_a_st: 0.0936968690539916, dphi_b: -0.11419236391167273, dphi_k_st: 0.0826998303197939, dphi_k_sw: 0.10081763852950133, dphi_a_st: -0.08115898634964407, bias: -0.24322132209530686}
      inter_leg: {phi_t_st: 0.12746604032031517, phi_il: 0.0490380414097097, phi_k_st: 0.028516735435758656, phi_k_sw: -0.05646829247961234, phi_a_st: -0.014784993618147856, dphi_il: -0.26301099596190025, bias: 0.6978849540504758}
      stance_knee: {phi_k_st: -0.16852386559832858, dphi_k_st: 0.014273099791146061, bias: 0.10344109679244001}
      swing_knee: {phi_k_sw: 0.10502443354312865, dphi_k_sw: -0.061458478353008085, bias: -0.08808281647856007}
      stance_ankle: {phi_b: -0.018330612712812732, phi_k_st: -0.06377803843526851, phi_a_st: 0.17735919332117667, phi_a_sw: 0.14467720356358252, dphi_t_st: 0.016987334983068647, dphi_il: 0.053298062223986, dphi_k_st: -0.1770659584588022, dphi_a_st: 0.012692835274241055, dphi_a_sw: 0.04389797356659987, bias: -0.39144825596665334}
      swing_ankle: {phi_a_sw: -0.06744824121859662, dphi_a_sw: -0.012759251900527077, bias: -0.02533234770036027}
      hip_adduction: {phi_a_st: 0.05445774369655739, dphi_a_st: 0.10779536691581078, phi_roll: 0.0037235149283834515, phi_yaw: -0.09535243457863873, phi_add: 0.04805370797193365, dphi_roll: 0.2840027831317993, dphi_yaw: 0.0553507148867242, dphi_add: 0.043723174395579927, bias: 0.16794582908764527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964786686379414, inter_leg: 1.1229342941726967, stance_knee: 0.9604013748191964, swing_knee: 1.032963482503392, stance_ankle: 1.008865437475703, swing_ankle: 0.9755677956159324, hip_adduction: 1.0137308845298425}
    pd_gains:
      upper_body: {kp: 36.833994716923435, kd: 1.044531858205669}
      inter_leg: {kp: 28.05451112254873, kd: 0.1809054893013093}
      stance_knee: {kp: 39.6435637829575, kd: 1.2857209357455093}
      swing_knee: {kp: 2.7217496578295552, kd: 0.055849511737557894}
      stance_ankle: {kp: 34.46798090564699, kd: 0.4727898348870553}
      swing_ankle: {kp: 6.720458120742786, kd: 0.4511205273800452}
      hip_adduction: {kp: 15.584792579691435, kd: 1.0809244647922067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.121505854991504, phi_a_st: 0.09211999441457856, dphi_b: -0.16516290608459808, dphi_k_st: 0.05986792997182618, dphi_k_sw: 0.08215463571868403, dphi_a_st: -0.0946624705727717, bias: -0.2394436017818162}
      inter_leg: {phi_t_st: 0.12529306622109002, phi_il: 0.030709883881379546, phi_k_st: 0.04930392902874056, phi_k_sw: -0.061799167081862845, phi_a_st: -0.007915888866214513, dphi_il: -0.2376018104307713, bias: 0.71357756378026}
      stance_knee: {phi_k_st: -0.13842150570667577, dphi_k_st: 0.02434681554462799, bias: 0.10303875545175738}
      swing_knee: {phi_k_sw: 0.061706478060643014, dphi_k_sw: -0.07977028667963548, bias: -0.105183964214478}
      stance_ankle: {phi_b: -0.02126129444208289, phi_k_st: -0.06387739284144066, phi_a_st: 0.15265438013575772, phi_a_sw: 0.13094828019242713, dphi_t_st: 0.04795224123305769, dphi_il: 0.08351051629511325, dphi_k_st: -0.17394081554296764, dphi_a_st: 0.009709484928383796, dphi_a_sw: 0.0207607970797115, bias: -0.43659893053802845}
      swing_ankle: {phi_a_sw: -0.053552123197563466, dphi_a_sw: 0.0580479318233883, bias: -0.016720391539489503}
      hip_adduction: {phi_a_st: 0.0722552580846096, dphi_a_st: 0.07783942635798298, phi_roll: 0.015070645719496378, phi_yaw: -0.09106587638299798, phi_add: 0.05397306846329126, dphi_roll: 0.2905426729375324, dphi_yaw: 0.08880513803942727, dphi_add: 0.04910013346311705, bias: 0.1540026025905908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9406304721913453, inter_leg: 1.128750254878735, stance_knee: 0.9697503549908182, swing_knee: 0.9784181085215827, stance_ankle: 0.9769387083076072, swing_ankle: 0.9708114067209254, hip_adduction: 1.0668352823783913}
    pd_gains:
      upper_body: {kp: 36.828352052116536, kd: 1.05756712681817}
      inter_leg: {kp: 28.05793968797721, kd: 0.20450019997595523}
      stance_knee: {kp: 39.64048101771186, kd: 1.285290817467266}
      swing_knee: {kp: 2.7054393333788513, kd: 0.04046545221299949}
      stance_ankle: {kp: 34.44588586259995, kd: 0.45788786024073447}
      swing_ankle: {kp: 6.704108010539827, kd: 0.44369636005135316}
      hip_adduction: {kp: 15.557946653270719, kd: 1.1353578270927973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10053803647662221, phi_a_st: 0.09280887195596199, dphi_b: -0.1780108625175533, dphi_k_st: 0.06185233704931991, dphi_k_sw: 0.05940185646795781, dphi_a_st: -0.07488723505321074, bias: -0.2399806103289795}
      inter_leg: {phi_t_st: 0.1298956531478224, phi_il: 0.04726928270310409, phi_k_st: 0.027109888736589958, phi_k_sw: -0.08786617070079808, phi_a_st: -0.017855479587095213, dphi_il: -0.27007576534614025, bias: 0.7067424266684352}
      stance_knee: {phi_k_st: -0.16553652401363259, dphi_k_st: 0.006405890111249599, bias: 0.10547848352675102}
      swing_knee: {phi_k_sw: 0.06431448082923079, dphi_k_sw: -0.0822120711345026, bias: -0.09018049346998464}
      stance_ankle: {phi_b: -0.023936497431349103, phi_k_st: -0.06069342595969075, phi_a_st: 0.21354632494515416, phi_a_sw: 0.08264915703311092, dphi_t_st: 0.033138524877233545, dphi_il: 0.04869566752336511, dphi_k_st: -0.12944655960392254, dphi_a_st: 0.006245936426803489, dphi_a_sw: 0.02874706713162504, bias: -0.3913245968632806}
      swing_ankle: {phi_a_sw: -0.06109250081702069, dphi_a_sw: -0.014067444785374276, bias: -0.026492599122560884}
      hip_adduction: {phi_a_st: 0.04778821064220008, dphi_a_st: 0.10868692229609754, phi_roll: 0.008537721178189631, phi_yaw: -0.0997379757353925, phi_add: 0.11171469621556232, dphi_roll: 0.28609669143924005, dphi_yaw: 0.05072091887238689, dphi_add: -0.014964129730198315, bias: 0.17226443859667698}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335094615916042, inter_leg: 1.0981011157647067, stance_knee: 0.9600991727761378, swing_knee: 1.0525778640420116, stance_ankle: 0.9808588541240846, swing_ankle: 0.9633069095231154, hip_adduction: 1.031278183906862}
    pd_gains:
      upper_body: {kp: 36.77424116292105, kd: 1.0540667999536033}
      inter_leg: {kp: 28.100320359695985, kd: 0.190413672051534}
      stance_knee: {kp: 39.63282149039935, kd: 1.2885287700235108}
      swing_knee: {kp: 2.683293967220893, kd: 0.0724895889647166}
      stance_ankle: {kp: 34.42127138989149, kd: 0.4749369971468191}
      swing_ankle: {kp: 6.7063766717985605, kd: 0.43726300176917277}
      hip_adduction: {kp: 15.575765863304607, kd: 1.1021128292163567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11126465406194698, phi_a_st: 0.07946312116350067, dphi_b: -0.1442911955120918, dphi_k_st: 0.03934259661924499, dphi_k_sw: 0.06011922811787223, dphi_a_st: -0.07731288758879216, bias: -0.25654154374530724}
      inter_leg: {phi_t_st: 0.14032364373775275, phi_il: 0.06271367371338989, phi_k_st: 0.04358933937983331, phi_k_sw: -0.04239321555714815, phi_a_st: -0.025772368428332117, dphi_il: -0.22908333500427963, bias: 0.6851570093434046}
      stance_knee: {phi_k_st: -0.1485333446571307, dphi_k_st: 0.034989117150689995, bias: 0.13531924154135527}
      swing_knee: {phi_k_sw: 0.060712151417727137, dphi_k_sw: -0.08017502925830237, bias: -0.08123880303118042}
      stance_ankle: {phi_b: -0.040234799368798445, phi_k_st: -0.058204783481149186, phi_a_st: 0.19176308243031776, phi_a_sw: 0.12045918748829834, dphi_t_st: 0.005015120816277347, dphi_il: 0.04780504642363503, dphi_k_st: -0.13377220396547163, dphi_a_st: 0.027965751591176223, dphi_a_sw: 0.03183523549169632, bias: -0.4136393916160603}
      swing_ankle: {phi_a_sw: -0.060030179086037416, dphi_a_sw: 0.05468613416302066, bias: -0.033606492189568536}
      hip_adduction: {phi_a_st: 0.009327453270545396, dphi_a_st: 0.11495220342429852, phi_roll: -0.01615949928840559, phi_yaw: -0.08660330957458773, phi_add: 0.13089666296538272, dphi_roll: 0.2568675723137127, dphi_yaw: 0.04652716878684411, dphi_add: 0.0504351139441926, bias: 0.1444360818762549}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9409153556262456, inter_leg: 1.1496884662378248, stance_knee: 0.9672686187441277, swing_knee: 1.0485474353822206, stance_ankle: 0.9621167278649634, swing_ankle: 0.9587245051031891, hip_adduction: 1.0156606909542847}
    pd_gains:
      upper_body: {kp: 36.818042158890385, kd: 1.0641838696974222}
      inter_leg: {kp: 28.06394840861384, kd: 0.24254481845114828}
      stance_knee: {kp: 39.630537869676054, kd: 1.2638146347519759}
      swing_knee: {kp: 2.713232873510824, kd: 0.06884224714632282}
      stance_ankle: {kp: 34.433880904656874, kd: 0.4780783819783811}
      swing_ankle: {kp: 6.716747150686451, kd: 0.4498215149784159}
      hip_adduction: {kp: 15.558153000857683, kd: 1.1252669137225222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0980392298203218, phi_a_st: 0.08606669082005938, dphi_b: -0.13529132049510134, dphi_k_st: 0.07993303328742872, dphi_k_sw: 0.07193322439870753, dphi_a_st: -0.08513422169092888, bias: -0.2310482923911485}
      inter_leg: {phi_t_st: 0.1256702944947087, phi_il: 0.006286108600593963, phi_k_st: 0.03568902158960615, phi_k_sw: -0.034298406809721696, phi_a_st: -0.03189463616495666, dphi_il: -0.24104754656039942, bias: 0.7016107569021671}
      stance_knee: {phi_k_st: -0.12453049396538084, dphi_k_st: 0.04327983120428506, bias: 0.10993486415635087}
      swing_knee: {phi_k_sw: 0.1072386964495385, dphi_k_sw: -0.08254413482602091, bias: -0.08011108256161462}
      stance_ankle: {phi_b: -0.020857148945428245, phi_k_st: -0.0425874134185706, phi_a_st: 0.22664077887709452, phi_a_sw: 0.08523093345329748, dphi_t_st: 0.030175363537009225, dphi_il: 0.04779049091019207, dphi_k_st: -0.14871546287829904, dphi_a_st: 0.0010429965876373988, dphi_a_sw: 0.0554905222555767, bias: -0.399204270060807}
      swing_ankle: {phi_a_sw: -0.03454112446221454, dphi_a_sw: 0.039153399752578366, bias: -0.029547182921808315}
      hip_adduction: {phi_a_st: -0.0002137012676764619, dphi_a_st: 0.08717079092929847, phi_roll: -0.006454211114332016, phi_yaw: -0.07290305695783798, phi_add: 0.07972277089133767, dphi_roll: 0.28568933674038127, dphi_yaw: 0.05099976077070266, dphi_add: 0.013786478363342548, bias: 0.1509509574605599}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9533578049824087, inter_leg: 1.121121617287876, stance_knee: 0.9666116487112714, swing_knee: 1.0400277536988056, stance_ankle: 0.9806395493263026, swing_ankle: 0.9734081319151204, hip_adduction: 1.0324724327284065}
    pd_gains:
      upper_body: {kp: 36.821735629914535, kd: 1.0655655290905033}
      inter_leg: {kp: 28.05964964509051, kd: 0.24207359411176949}
      stance_knee: {kp: 39.62760890054419, kd: 1.270430818511091}
      swing_knee: {kp: 2.68757731216397, kd: 0.0658931012170435}
      stance_ankle: {kp: 34.422550589229765, kd: 0.4410719535006295}
      swing_ankle: {kp: 6.695547454066774, kd: 0.45180988089392915}
      hip_adduction: {kp: 15.559286589048188, kd: 1.1030727890408802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10113293471683144, phi_a_st: 0.08999706148600145, dphi_b: -0.15462338109778873, dphi_k_st: 0.07516939995286208, dphi_k_sw: 0.06752498241513591, dphi_a_st: -0.08194300114102379, bias: -0.2529396039669144}
      inter_leg: {phi_t_st: 0.11350931505220026, phi_il: 0.04396833751333694, phi_k_st: 0.041586298140955255, phi_k_sw: -0.05987369096043739, phi_a_st: 0.022509404456900507, dphi_il: -0.2501206605655022, bias: 0.7032206478268146}
      stance_knee: {phi_k_st: -0.12763347437233208, dphi_k_st: 0.02866263596029685, bias: 0.11986230476266688}
      swing_knee: {phi_k_sw: 0.11303629402013249, dphi_k_sw: -0.07808445781793669, bias: -0.06622256450601466}
      stance_ankle: {phi_b: -0.04335203447250352, phi_k_st: -0.05867365728806323, phi_a_st: 0.15792126159095618, phi_a_sw: 0.13540163367988506, dphi_t_st: 0.017611878078873502, dphi_il: 0.0412234221234309, dphi_k_st: -0.15219394990258972, dphi_a_st: 0.010636689257022968, dphi_a_sw: 0.05511773057735899, bias: -0.4089079105953629}
      swing_ankle: {phi_a_sw: -0.06136813372786699, dphi_a_sw: 0.028044233175909733, bias: -0.02758067955368864}
      hip_adduction: {phi_a_st: 0.0058698722789292815, dphi_a_st: 0.0917117851657553, phi_roll: 0.002568574802496774, phi_yaw: -0.06845280303134516, phi_add: 0.06577889576748447, dphi_roll: 0.2975179594767568, dphi_yaw: 0.05040304421238918, dphi_add: 0.0332831165515665, bias: 0.12119052642532402}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9592094010342292, inter_leg: 1.121205337131538, stance_knee: 0.9727938855568654, swing_knee: 1.0571535559285015, stance_ankle: 0.9883716936769156, swing_ankle: 0.9703764824077937, hip_adduction: 1.0281598123346245}
    pd_gains:
      upper_body: {kp: 36.840492967277854, kd: 1.0875178034254929}
      inter_leg: {kp: 28.07358789057308, kd: 0.24103946804365006}
      stance_knee: {kp: 39.644045617361584, kd: 1.2673763835279421}
      swing_knee: {kp: 2.7312009704957627, kd: 0.06258763860355931}
      stance_ankle: {kp: 34.4559312909197, kd: 0.46854304714590356}
      swing_ankle: {kp: 6.691861675763556, kd: 0.4534845453647778}
      hip_adduction: {kp: 15.572042976574298, kd: 1.1099959982143222}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09470499887218994, phi_a_st: 0.09974553990396058, dphi_b: -0.13165633850328626, dphi_k_st: 0.05181285442050056, dphi_k_sw: 0.08572670518163068, dphi_a_st: -0.08616915491833624, bias: -0.24948588018593365}
      inter_leg: {phi_t_st: 0.11974234197979017, phi_il: 0.038580810564214696, phi_k_st: 0.031146267062356448, phi_k_sw: -0.05236564834883828, phi_a_st: 0.010879483442549638, dphi_il: -0.23206044360533176, bias: 0.7027031254615402}
      stance_knee: {phi_k_st: -0.12132813499360404, dphi_k_st: 0.0545140923920744, bias: 0.12647034980835734}
      swing_knee: {phi_k_sw: 0.10508376993688046, dphi_k_sw: -0.061951832314121, bias: -0.08617606230459789}
      stance_ankle: {phi_b: -0.03371325741813559, phi_k_st: -0.061786725636728365, phi_a_st: 0.17727855465112727, phi_a_sw: 0.14448376150604872, dphi_t_st: 0.013173564533189644, dphi_il: 0.06663757426854583, dphi_k_st: -0.1594071827223883, dphi_a_st: 0.017684685981660835, dphi_a_sw: 0.03759248686055608, bias: -0.41356388433831953}
      swing_ankle: {phi_a_sw: -0.061176307122038746, dphi_a_sw: 0.038314620985854184, bias: -0.04553320250453848}
      hip_adduction: {phi_a_st: -0.005981529391415987, dphi_a_st: 0.09193465081970174, phi_roll: -0.017493715847945762, phi_yaw: -0.10588889575333611, phi_add: 0.10594464924433108, dphi_roll: 0.30116013821648313, dphi_yaw: 0.05137801163275737, dphi_add: 0.040730616720226605, bias: 0.13150531538774612}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9453052012310442, inter_leg: 1.1312274819826618, stance_knee: 0.9706830673399506, swing_knee: 1.04832892533062, stance_ankle: 0.9857000996266613, swing_ankle: 0.9614127313970707, hip_adduction: 1.0217295922917804}
    pd_gains:
      upper_body: {kp: 36.839458704269596, kd: 1.0578219303451153}
      inter_leg: {kp: 28.036083920620737, kd: 0.2075561015414665}
      stance_knee: {kp: 39.62867413394406, kd: 1.2735550342774693}
      swing_knee: {kp: 2.7098435695207836, kd: 0.06839720064810846}
      stance_ankle: {kp: 34.42311236985387, kd: 0.4742472395551675}
      swing_ankle: {kp: 6.708325136938005, kd: 0.4537254994360451}
      hip_adduction: {kp: 15.556992148450782, kd: 1.102179241254371}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0904028100712039, phi_a_st: 0.0906289216946705, dphi_b: -0.15225035042475663, dphi_k_st: 0.08795056931921695, dphi_k_sw: 0.06152030540362821, dphi_a_st: -0.07768388343117769, bias: -0.2485201274362988}
      inter_leg: {phi_t_st: 0.12710084540902328, phi_il: 0.04598606206660377, phi_k_st: 0.04382955391535708, phi_k_sw: -0.03210457476528975, phi_a_st: 0.013926493503787241, dphi_il: -0.29432068034036135, bias: 0.7023799284435239}
      stance_knee: {phi_k_st: -0.12569659091512977, dphi_k_st: 0.039399054459926836, bias: 0.12130183686609369}
      swing_knee: {phi_k_sw: 0.1111106300234247, dphi_k_sw: -0.0792966443326081, bias: -0.09286903426166977}
      stance_ankle: {phi_b: -0.018723002909948622, phi_k_st: -0.06038813365062423, phi_a_st: 0.18438257175611816, phi_a_sw: 0.0685739956567524, dphi_t_st: 0.005190994059534232, dphi_il: 0.03761920819401258, dphi_k_st: -0.1747176140217552, dphi_a_st: 0.0226758339424974, dphi_a_sw: 0.055813218120513465, bias: -0.4115835143327454}
      swing_ankle: {phi_a_sw: -0.058926639613451445, dphi_a_sw: 0.03809741557968419, bias: -0.029312723927090993}
      hip_adduction: {phi_a_st: -0.0003435631213931827, dphi_a_st: 0.1097193836298575, phi_roll: 0.006611208456303329, phi_yaw: -0.09077257067104524, phi_add: 0.07353148393308105, dphi_roll: 0.29036789680737096, dphi_yaw: 0.053063921712433335, dphi_add: 0.048320940307231476, bias: 0.12440930848860374}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9502975402113544, inter_leg: 1.1060437274427113, stance_knee: 0.9684656406192961, swing_knee: 1.0451661823507334, stance_ankle: 0.9779536259439894, swing_ankle: 0.9773897051919386, hip_adduction: 1.036809476424692}
    pd_gains:
      upper_body: {kp: 36.81585470213103, kd: 1.0336230338029138}
      inter_leg: {kp: 28.05552764137376, kd: 0.2049804226735382}
      stance_knee: {kp: 39.614609670943686, kd: 1.310736120171904}
      swing_knee: {kp: 2.714098230790574, kd: 0.06841948713846464}
      stance_ankle: {kp: 34.43617700936138, kd: 0.46567088692497577}
      swing_ankle: {kp: 6.736648031086671, kd: 0.44827161466587373}
      hip_adduction: {kp: 15.576447695246575, kd: 1.0938000761852684}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10220430758220675, phi_a_st: 0.04974744815582617, dphi_b: -0.14681682654107758, dphi_k_st: 0.04487561285053779, dphi_k_sw: 0.06742442929124386, dphi_a_st: -0.0862937092087466, bias: -0.22573724908232268}
      inter_leg: {phi_t_st: 0.1538144159075342, phi_il: 0.0019514087220902391, phi_k_st: 0.036078368735077165, phi_k_sw: -0.03397278762107041, phi_a_st: -0.02470081724134085, dphi_il: -0.24385231758859835, bias: 0.6695475619297901}
      stance_knee: {phi_k_st: -0.1451708879438768, dphi_k_st: 0.03219846083565465, bias: 0.1361718914314885}
      swing_knee: {phi_k_sw: 0.046936052083124465, dphi_k_sw: -0.08150486359887897, bias: -0.06749187180191993}
      stance_ankle: {phi_b: -0.014819630066286992, phi_k_st: -0.07792904714741938, phi_a_st: 0.22869834917766962, phi_a_sw: 0.08695093059988429, dphi_t_st: 0.03671165481848132, dphi_il: 0.0411349333037008, dphi_k_st: -0.1709086879749527, dphi_a_st: 0.017360906805814192, dphi_a_sw: 0.04849358402199753, bias: -0.4044735265892016}
      swing_ankle: {phi_a_sw: -0.0428769134420993, dphi_a_sw: 0.06505648642605251, bias: -0.0218775665590148}
      hip_adduction: {phi_a_st: 0.06764593065084107, dphi_a_st: 0.08509054868093961, phi_roll: 0.020285098873905297, phi_yaw: -0.08131112225313442, phi_add: 0.06990709674030976, dphi_roll: 0.31067542882203053, dphi_yaw: 0.0607852671570364, dphi_add: 0.01829998644980965, bias: 0.14113792560116234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332381384775523, inter_leg: 1.1185214500290572, stance_knee: 0.9719078311163087, swing_knee: 1.058745755621412, stance_ankle: 0.9927134167416576, swing_ankle: 0.9611223702026035, hip_adduction: 1.0313404524278351}
    pd_gains:
      upper_body: {kp: 36.815183052489935, kd: 1.0716112855262885}
      inter_leg: {kp: 28.068109788509304, kd: 0.20750596700116428}
      stance_knee: {kp: 39.6063905020904, kd: 1.2703720624183943}
      swing_knee: {kp: 2.7202429130990615, kd: 0.06406218227392352}
      stance_ankle: {kp: 34.44188609664845, kd: 0.4810654435581705}
      swing_ankle: {kp: 6.718776374756662, kd: 0.4596429283858607}
      hip_adduction: {kp: 15.583421248156558, kd: 1.0786583197055288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09659872257831807, phi_a_st: 0.0653502420991695, dphi_b: -0.13883266189758633, dphi_k_st: 0.06380744462536925, dphi_k_sw: 0.08540801286959764, dphi_a_st: -0.08003751446314909, bias: -0.23641262038798252}
      inter_leg: {phi_t_st: 0.13555225405232607, phi_il: 0.07684920959348925, phi_k_st: 0.022626699916186065, phi_k_sw: -0.0689777363821017, phi_a_st: -0.024057640924899558, dphi_il: -0.2732708487742138, bias: 0.693926767786698}
      stance_knee: {phi_k_st: -0.12995821527295218, dphi_k_st: 0.029384889328509432, bias: 0.10643543126678848}
      swing_knee: {phi_k_sw: 0.06692162942432532, dphi_k_sw: -0.10567786854411225, bias: -0.10403785085183187}
      stance_ankle: {phi_b: -0.029566283213741294, phi_k_st: -0.051424807556502576, phi_a_st: 0.1669311442975102, phi_a_sw: 0.12324847221322345, dphi_t_st: 0.016770783988807093, dphi_il: 0.05050354538480095, dphi_k_st: -0.15503128411720762, dphi_a_st: 0.002636128172071192, dphi_a_sw: 0.003323602401495311, bias: -0.4102802039072127}
      swing_ankle: {phi_a_sw: -0.05483553397793724, dphi_a_sw: -0.008216878213807715, bias: -0.049175555953213504}
      hip_adduction: {phi_a_st: 0.07437435247213002, dphi_a_st: 0.07648104715355447, phi_roll: 0.02673987210327289, phi_yaw: -0.10176465005888963, phi_add: 0.09528818312788712, dphi_roll: 0.3039424995037165, dphi_yaw: 0.06028164273930916, dphi_add: 0.025223850141407156, bias: 0.14091458505886986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356313147682713, inter_leg: 1.1535927099940904, stance_knee: 0.9685036041594415, swing_knee: 1.0460299346537734, stance_ankle: 0.97107853944632, swing_ankle: 0.990238307592261, hip_adduction: 1.02581180433951}
    pd_gains:
      upper_body: {kp: 36.82678362776652, kd: 1.062801464995672}
      inter_leg: {kp: 28.07031565054619, kd: 0.20925014307471984}
      stance_knee: {kp: 39.629584186957636, kd: 1.2963545227823845}
      swing_knee: {kp: 2.717326394834929, kd: 0.08053696485691354}
      stance_ankle: {kp: 34.43659635731883, kd: 0.48564667465578093}
      swing_ankle: {kp: 6.704523290837577, kd: 0.44992139786049434}
      hip_adduction: {kp: 15.536002080289519, kd: 1.117808512274264}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09706805125759331, phi_a_st: 0.04145195088954714, dphi_b: -0.12950146854936698, dphi_k_st: 0.04365685948824721, dphi_k_sw: 0.09875973986196875, dphi_a_st: -0.06915995008532737, bias: -0.23191668377692923}
      inter_leg: {phi_t_st: 0.12294444901712231, phi_il: 0.0077992157468027, phi_k_st: 0.012036759491151877, phi_k_sw: -0.022597658944333385, phi_a_st: -0.025051814568031388, dphi_il: -0.24629970203120546, bias: 0.7207540608342559}
      stance_knee: {phi_k_st: -0.1655939000679443, dphi_k_st: 0.05060435927919203, bias: 0.1289625626110711}
      swing_knee: {phi_k_sw: 0.08498302221237759, dphi_k_sw: -0.07967988158535073, bias: -0.08193460264906804}
      stance_ankle: {phi_b: -0.012576970430556302, phi_k_st: -0.05474409859817998, phi_a_st: 0.21896781396083012, phi_a_sw: 0.09355371757515028, dphi_t_st: 0.033164471676541483, dphi_il: 0.046445199152471514, dphi_k_st: -0.17837958714059668, dphi_a_st: 0.013804387798265857, dphi_a_sw: 0.04530618454452251, bias: -0.3932850309397846}
      swing_ankle: {phi_a_sw: -0.03268705174086449, dphi_a_sw: 0.042889090192771206, bias: -0.011878185761940281}
      hip_adduction: {phi_a_st: 0.07877102584209834, dphi_a_st: 0.09830770304637296, phi_roll: 0.024512010680856528, phi_yaw: -0.07762100013895327, phi_add: 0.061965401912438905, dphi_roll: 0.30967576660666113, dphi_yaw: 0.0632501161544021, dphi_add: 0.016601114764793954, bias: 0.14828034007893176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355682349595661, inter_leg: 1.1222745312726705, stance_knee: 0.9752925502481179, swing_knee: 1.0607772647274727, stance_ankle: 0.9929376012367844, swing_ankle: 0.9691398913595681, hip_adduction: 1.0244206680658463}
    pd_gains:
      upper_body: {kp: 36.81861487000888, kd: 1.0707371565814732}
      inter_leg: {kp: 28.06556191948004, kd: 0.21648620947238262}
      stance_knee: {kp: 39.60313018127379, kd: 1.2773247383127484}
      swing_knee: {kp: 2.7156424021453063, kd: 0.0713534090120442}
      stance_ankle: {kp: 34.45661564082777, kd: 0.47445145376189507}
      swing_ankle: {kp: 6.71598174850165, kd: 0.46362344713047343}
      hip_adduction: {kp: 15.584158351958653, kd: 1.082698320672571}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1032431619612709, phi_a_st: 0.06127361436046009, dphi_b: -0.14394871153918057, dphi_k_st: 0.056263740924227194, dphi_k_sw: 0.08152890907788206, dphi_a_st: -0.07788328675749047, bias: -0.24094444421462613}
      inter_leg: {phi_t_st: 0.1321635661406004, phi_il: 0.05996821945303901, phi_k_st: 0.017785981476781725, phi_k_sw: -0.06606213529528385, phi_a_st: -0.025113992494580167, dphi_il: -0.26908418298186765, bias: 0.6936991221333308}
      stance_knee: {phi_k_st: -0.12764888242951156, dphi_k_st: 0.043660169078834826, bias: 0.11645629634137276}
      swing_knee: {phi_k_sw: 0.07797333781905429, dphi_k_sw: -0.0922411825147247, bias: -0.11171751645749137}
      stance_ankle: {phi_b: -0.021664488179578584, phi_k_st: -0.05269561618638723, phi_a_st: 0.15677028354896066, phi_a_sw: 0.12924559499165642, dphi_t_st: 0.021288198937415556, dphi_il: 0.05444469792154103, dphi_k_st: -0.1495059682778924, dphi_a_st: -0.007033493433574038, dphi_a_sw: 0.025889698746782996, bias: -0.40650270534974886}
      swing_ankle: {phi_a_sw: -0.05194274044830644, dphi_a_sw: -0.014226187514798039, bias: -0.04730702263153305}
      hip_adduction: {phi_a_st: 0.07708923161910412, dphi_a_st: 0.08069099643283045, phi_roll: 0.023273365387830463, phi_yaw: -0.08033382916084089, phi_add: 0.10570235150278069, dphi_roll: 0.29574280409446035, dphi_yaw: 0.05825209628091379, dphi_add: 0.03270827856726508, bias: 0.15476479414694447}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224438667812922, inter_leg: 1.138054889200349, stance_knee: 0.9617256460099278, swing_knee: 1.024127085963013, stance_ankle: 0.9710902979395564, swing_ankle: 0.9920121139081067, hip_adduction: 1.0053308479429868}
    pd_gains:
      upper_body: {kp: 36.83391250598336, kd: 1.0651090945130832}
      inter_leg: {kp: 28.063805109799684, kd: 0.2007384624093706}
      stance_knee: {kp: 39.63911100510961, kd: 1.2842683693721217}
      swing_knee: {kp: 2.7223162122889186, kd: 0.07028983682419086}
      stance_ankle: {kp: 34.455980534313454, kd: 0.47005496365031246}
      swing_ankle: {kp: 6.728728964394114, kd: 0.451258951958161}
      hip_adduction: {kp: 15.555806166220075, kd: 1.1176398481971324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10665570323366412, phi_a_st: 0.049293477614701944, dphi_b: -0.11861107161936872, dphi_k_st: 0.05882976719065441, dphi_k_sw: 0.10279352929618397, dphi_a_st: -0.08574117609298672, bias: -0.2335786732814375}
      inter_leg: {phi_t_st: 0.14087861792043677, phi_il: 0.03304649719134207, phi_k_st: 0.06165438486829436, phi_k_sw: -0.038301203286853616, phi_a_st: -0.034286972087269066, dphi_il: -0.2332135067709912, bias: 0.694104507507751}
      stance_knee: {phi_k_st: -0.15646275983197055, dphi_k_st: 0.0493841243364845, bias: 0.11127074483883648}
      swing_knee: {phi_k_sw: 0.06884690570404503, dphi_k_sw: -0.07359309163372228, bias: -0.08952619102707525}
      stance_ankle: {phi_b: -0.011463478940449802, phi_k_st: -0.056154793897755455, phi_a_st: 0.21408205802894664, phi_a_sw: 0.0761493769652869, dphi_t_st: 0.037113237303069445, dphi_il: 0.047144909546093766, dphi_k_st: -0.15958655426692173, dphi_a_st: 0.012501830071874713, dphi_a_sw: 0.05020847124750225, bias: -0.39744950364947723}
      swing_ankle: {phi_a_sw: -0.045611182912112844, dphi_a_sw: 0.03151611428027807, bias: -0.031025558872360963}
      hip_adduction: {phi_a_st: 0.06163808585943356, dphi_a_st: 0.0995820458115981, phi_roll: 0.0009235005354909819, phi_yaw: -0.0683635346788083, phi_add: 0.07241575143984949, dphi_roll: 0.2943764017228493, dphi_yaw: 0.047947589957865515, dphi_add: 0.045172063581337636, bias: 0.16142161860437015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355398499932124, inter_leg: 1.1344998193261167, stance_knee: 0.9622737593048679, swing_knee: 1.0479695376193072, stance_ankle: 0.9682084544066355, swing_ankle: 0.9802106969857103, hip_adduction: 1.0222677455544138}
    pd_gains:
      upper_body: {kp: 36.827320108353895, kd: 1.0594328737643945}
      inter_leg: {kp: 28.07805489122213, kd: 0.22248910902068827}
      stance_knee: {kp: 39.63744696385512, kd: 1.3063281362007793}
      swing_knee: {kp: 2.712344345596163, kd: 0.08940039770298183}
      stance_ankle: {kp: 34.43467322912664, kd: 0.4727777835831399}
      swing_ankle: {kp: 6.708494776749151, kd: 0.45099533070833425}
      hip_adduction: {kp: 15.54581408371671, kd: 1.1237649689144646}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11187261645671895, phi_a_st: 0.04507269493993435, dphi_b: -0.12031058890750951, dphi_k_st: 0.050638226624478935, dphi_k_sw: 0.08929475605463064, dphi_a_st: -0.07235551776914918, bias: -0.22943080847788958}
      inter_leg: {phi_t_st: 0.13482120352197471, phi_il: 0.021841258419122253, phi_k_st: 0.031274470102985355, phi_k_sw: -0.035061005549961714, phi_a_st: -0.012066226411968755, dphi_il: -0.2503856820234362, bias: 0.7243093888186368}
      stance_knee: {phi_k_st: -0.18400617539804942, dphi_k_st: 0.048209006283504094, bias: 0.12084226744792317}
      swing_knee: {phi_k_sw: 0.08520833869522046, dphi_k_sw: -0.09261233919535161, bias: -0.08151558930429811}
      stance_ankle: {phi_b: -0.006752907026325226, phi_k_st: -0.047076974815116725, phi_a_st: 0.20994398644652423, phi_a_sw: 0.08761461251232897, dphi_t_st: 0.025532895710738007, dphi_il: 0.05348574919619839, dphi_k_st: -0.1824932054342243, dphi_a_st: 0.015230051063116914, dphi_a_sw: 0.04416204405183555, bias: -0.4014773062461441}
      swing_ankle: {phi_a_sw: -0.046189280598465714, dphi_a_sw: 0.038500487101055136, bias: -0.00825077124588933}
      hip_adduction: {phi_a_st: 0.06885376162914002, dphi_a_st: 0.1016224785574805, phi_roll: 0.01748426782459593, phi_yaw: -0.07711280168662445, phi_add: 0.06315303587053298, dphi_roll: 0.3048152982761262, dphi_yaw: 0.05617457784093834, dphi_add: -0.00045641523025939483, bias: 0.16018349874317897}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9472202928959944, inter_leg: 1.1203334819877313, stance_knee: 0.9616689328733274, swing_knee: 1.0656052667420066, stance_ankle: 0.9777412383443767, swing_ankle: 0.9640004483044603, hip_adduction: 1.068622791992643}
    pd_gains:
      upper_body: {kp: 36.83813306476909, kd: 1.0519891160070627}
      inter_leg: {kp: 28.062900823852516, kd: 0.2383942326402318}
      stance_knee: {kp: 39.61379981650024, kd: 1.259821961812912}
      swing_knee: {kp: 2.706669483137732, kd: 0.04350699466747953}
      stance_ankle: {kp: 34.435017283123045, kd: 0.4635041133422964}
      swing_ankle: {kp: 6.741737929448233, kd: 0.4578223453888632}
      hip_adduction: {kp: 15.590820514520727, kd: 1.1328820627568201}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10672064569359639, phi_a_st: 0.09793586332977915, dphi_b: -0.15537180874005296, dphi_k_st: 0.05997265963941475, dphi_k_sw: 0.08272310763835715, dphi_a_st: -0.07725799964070547, bias: -0.24570023427046414}
      inter_leg: {phi_t_st: 0.13429329411015017, phi_il: 0.047225139757342285, phi_k_st: 0.04878097836329182, phi_k_sw: -0.07404631130783586, phi_a_st: -0.018956843539277228, dphi_il: -0.26961566279823057, bias: 0.6993854786071294}
      stance_knee: {phi_k_st: -0.16753063355913353, dphi_k_st: 0.003953144869107669, bias: 0.10599211449323177}
      swing_knee: {phi_k_sw: 0.06788659451787209, dphi_k_sw: -0.08548112923898245, bias: -0.082717058127898}
      stance_ankle: {phi_b: -0.01268383068534054, phi_k_st: -0.06287065118833483, phi_a_st: 0.21017470332074228, phi_a_sw: 0.08712276698514927, dphi_t_st: 0.008698614570899434, dphi_il: 0.03900280381175708, dphi_k_st: -0.12931344444469503, dphi_a_st: 0.01237422774456376, dphi_a_sw: 0.033524319913070845, bias: -0.415554715734239}
      swing_ankle: {phi_a_sw: -0.0673994187933265, dphi_a_sw: -0.0023794620990959595, bias: -0.045719069304774484}
      hip_adduction: {phi_a_st: 0.008833844742056585, dphi_a_st: 0.10285515572179982, phi_roll: -0.002567260523332629, phi_yaw: -0.0992262859811714, phi_add: 0.0941886180155232, dphi_roll: 0.27984305489337735, dphi_yaw: 0.0665738694894413, dphi_add: 0.041948847488579015, bias: 0.17532915715843167}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9638430585646303, inter_leg: 1.130627382907917, stance_knee: 0.9516102340102246, swing_knee: 1.06687929828392, stance_ankle: 0.9964247909275087, swing_ankle: 0.964759540240953, hip_adduction: 1.0230435021355344}
    pd_gains:
      upper_body: {kp: 36.78595617371441, kd: 1.0582487483540446}
      inter_leg: {kp: 28.069173580260344, kd: 0.24225648819303888}
      stance_knee: {kp: 39.61378081809033, kd: 1.2883429760408003}
      swing_knee: {kp: 2.698112375310217, kd: 0.04677599813081752}
      stance_ankle: {kp: 34.44535230863578, kd: 0.4647036063989164}
      swing_ankle: {kp: 6.696353507450849, kd: 0.45119153587363775}
      hip_adduction: {kp: 15.594744111630629, kd: 1.1052731738027157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10523947840720897, phi_a_st: 0.08255204564190409, dphi_b: -0.14431257151914317, dphi_k_st: 0.09247912654186223, dphi_k_sw: 0.06371184194783805, dphi_a_st: -0.07488328065550616, bias: -0.2380518415712563}
      inter_leg: {phi_t_st: 0.11961895901217794, phi_il: 0.05565228777794213, phi_k_st: 0.028143901131724134, phi_k_sw: -0.04351219869542444, phi_a_st: 0.015101466306322621, dphi_il: -0.27057380136736675, bias: 0.6974404482495469}
      stance_knee: {phi_k_st: -0.12475934374310912, dphi_k_st: 0.023504445156928806, bias: 0.11614895937431821}
      swing_knee: {phi_k_sw: 0.10498931486089501, dphi_k_sw: -0.09500760898415749, bias: -0.08827275382286935}
      stance_ankle: {phi_b: -0.03893449928536314, phi_k_st: -0.07632750570120717, phi_a_st: 0.21361081766407897, phi_a_sw: 0.12942427149681374, dphi_t_st: 0.0372580647296074, dphi_il: 0.04589267341397789, dphi_k_st: -0.1530825475568714, dphi_a_st: 0.023827342663109416, dphi_a_sw: 0.033560945071773624, bias: -0.41008760386905235}
      swing_ankle: {phi_a_sw: -0.06349436069250425, dphi_a_sw: 0.053015661646500546, bias: -0.03720763128150742}
      hip_adduction: {phi_a_st: 0.06124003023983266, dphi_a_st: 0.07421832265406726, phi_roll: 0.01492754790130436, phi_yaw: -0.06978281754689367, phi_add: 0.08704295637196068, dphi_roll: 0.24516389025566218, dphi_yaw: 0.05458294060432308, dphi_add: 0.0555523611750072, bias: 0.1571286030058553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630645091221111, inter_leg: 1.1145692559214713, stance_knee: 0.9629718725338718, swing_knee: 1.0385263224276144, stance_ankle: 0.9979304941304001, swing_ankle: 0.9772488013964856, hip_adduction: 1.004454920374316}
    pd_gains:
      upper_body: {kp: 36.79805487663659, kd: 1.0661493819137735}
      inter_leg: {kp: 28.077285196851097, kd: 0.18165748130183687}
      stance_knee: {kp: 39.65243906700492, kd: 1.2884708280134727}
      swing_knee: {kp: 2.6986262544575212, kd: 0.07826623441900475}
      stance_ankle: {kp: 34.44854409689655, kd: 0.46552041101371705}
      swing_ankle: {kp: 6.720235011667487, kd: 0.46325295752066026}
      hip_adduction: {kp: 15.574398126871571, kd: 1.0942493571588756}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12162457368638731, phi_a_st: 0.08900550117943948, dphi_b: -0.15461222645945416, dphi_k_st: 0.09779062496698852, dphi_k_sw: 0.086224673368923, dphi_a_st: -0.11239651960622564, bias: -0.24803105868660655}
      inter_leg: {phi_t_st: 0.13132592222088918, phi_il: 0.022936346535894915, phi_k_st: 0.03636127833280379, phi_k_sw: -0.05317279788526546, phi_a_st: 0.0014559693206226791, dphi_il: -0.2550249160009655, bias: 0.6866327865477196}
      stance_knee: {phi_k_st: -0.10042340599524886, dphi_k_st: 0.02843202120488734, bias: 0.10407525547655178}
      swing_knee: {phi_k_sw: 0.07114675594672358, dphi_k_sw: -0.07511821984960615, bias: -0.09654175039144727}
      stance_ankle: {phi_b: -0.024110170275387505, phi_k_st: -0.06123441578664646, phi_a_st: 0.15119310633266173, phi_a_sw: 0.14311550557069963, dphi_t_st: 0.03805068956576253, dphi_il: 0.05513290094365818, dphi_k_st: -0.15841222856537693, dphi_a_st: 0.011493436405118974, dphi_a_sw: 0.0750899065953086, bias: -0.4237342331111921}
      swing_ankle: {phi_a_sw: -0.053332116636122764, dphi_a_sw: 0.057870816351929685, bias: -0.014752668887911718}
      hip_adduction: {phi_a_st: 0.05790557921599612, dphi_a_st: 0.07199355422445299, phi_roll: 0.006708325697259715, phi_yaw: -0.10219040480570535, phi_add: 0.05484276582140385, dphi_roll: 0.2897488674292712, dphi_yaw: 0.08532580170665183, dphi_add: 0.039546041644507944, bias: 0.13136235200049634}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9462807175147461, inter_leg: 1.120978105204308, stance_knee: 1.0002333945128328, swing_knee: 1.0377465891604882, stance_ankle: 0.9897265282413562, swing_ankle: 0.986769017535784, hip_adduction: 1.025471289469694}
    pd_gains:
      upper_body: {kp: 36.78836708482085, kd: 1.078127368506336}
      inter_leg: {kp: 28.074393823773093, kd: 0.1844891951397207}
      stance_knee: {kp: 39.63450802979607, kd: 1.2742254617137923}
      swing_knee: {kp: 2.698347098576157, kd: 0.07886706556903741}
      stance_ankle: {kp: 34.43320166893261, kd: 0.4631373624522967}
      swing_ankle: {kp: 6.695218196146006, kd: 0.47133265536975133}
      hip_adduction: {kp: 15.58660736292903, kd: 1.1008917011769737}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09641301335732058, phi_a_st: 0.0910736847933638, dphi_b: -0.12250478736570984, dphi_k_st: 0.09838317356954193, dphi_k_sw: 0.10320522145861327, dphi_a_st: -0.07541350154278963, bias: -0.23861419159638422}
      inter_leg: {phi_t_st: 0.15284785404373197, phi_il: 0.05167191331685598, phi_k_st: 0.027837082869014484, phi_k_sw: -0.06377383068284678, phi_a_st: -0.00504534237625813, dphi_il: -0.25493193843779227, bias: 0.6887763422188459}
      stance_knee: {phi_k_st: -0.119567122335766, dphi_k_st: 0.03080716670156732, bias: 0.0899995020460896}
      swing_knee: {phi_k_sw: 0.0841002805634625, dphi_k_sw: -0.06354752524319776, bias: -0.09755947916820258}
      stance_ankle: {phi_b: -0.022231446532797454, phi_k_st: -0.062020862669155435, phi_a_st: 0.16487970082651632, phi_a_sw: 0.13757158240140416, dphi_t_st: 0.03723123888039078, dphi_il: 0.04810803966910883, dphi_k_st: -0.1753419166821435, dphi_a_st: 0.01353340086470178, dphi_a_sw: 0.04522752811338376, bias: -0.43084680421452337}
      swing_ankle: {phi_a_sw: -0.05207675546745942, dphi_a_sw: 0.017281735154211275, bias: -0.025310240669943557}
      hip_adduction: {phi_a_st: -0.010477701910390479, dphi_a_st: 0.06719548657547876, phi_roll: 0.02715750953081348, phi_yaw: -0.11084357734660295, phi_add: 0.06322851911877175, dphi_roll: 0.3084237869301189, dphi_yaw: 0.04651044825687464, dphi_add: 0.045874616375503635, bias: 0.16565045385541402}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9364335099870952, inter_leg: 1.125947822716184, stance_knee: 0.9650838345699967, swing_knee: 1.044599009367359, stance_ankle: 0.9885089955185878, swing_ankle: 0.9713290729814746, hip_adduction: 1.0335820676835115}
    pd_gains:
      upper_body: {kp: 36.824659017330774, kd: 1.071793878441613}
      inter_leg: {kp: 28.06299723361135, kd: 0.22113002933885134}
      stance_knee: {kp: 39.60231241411444, kd: 1.2609590494921403}
      swing_knee: {kp: 2.707828376431287, kd: 0.0790553108719325}
      stance_ankle: {kp: 34.44247480030002, kd: 0.4743200745678781}
      swing_ankle: {kp: 6.739497010309528, kd: 0.45740474891161714}
      hip_adduction: {kp: 15.525588634980762, kd: 1.100373670139017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10283914413637174, phi_a_st: 0.053835542332834496, dphi_b: -0.12788344691876297, dphi_k_st: 0.05901156741230347, dphi_k_sw: 0.08697072971847633, dphi_a_st: -0.063771085863577, bias: -0.23179111169865568}
      inter_leg: {phi_t_st: 0.130925064785039, phi_il: 0.04164482060910965, phi_k_st: 0.049617058805244495, phi_k_sw: -0.06888713600546198, phi_a_st: -0.036496991964423534, dphi_il: -0.24145774383917917, bias: 0.7152167748277549}
      stance_knee: {phi_k_st: -0.1828687070060276, dphi_k_st: 0.0384823520566491, bias: 0.12596316849828515}
      swing_knee: {phi_k_sw: 0.10356244420708999, dphi_k_sw: -0.08137026795342996, bias: -0.08703413605846491}
      stance_ankle: {phi_b: -0.039978386387523115, phi_k_st: -0.0526127802894333, phi_a_st: 0.17925968325455918, phi_a_sw: 0.09198836220204905, dphi_t_st: 0.010387391245552999, dphi_il: 0.051476254959460795, dphi_k_st: -0.1881386686809047, dphi_a_st: -0.0031519017966710446, dphi_a_sw: 0.06200547549087178, bias: -0.40059732841007617}
      swing_ankle: {phi_a_sw: -0.04710166934125021, dphi_a_sw: 0.04621823750565267, bias: -0.013555544932974716}
      hip_adduction: {phi_a_st: 0.06089993111725458, dphi_a_st: 0.09536328499381966, phi_roll: 0.025942992937418273, phi_yaw: -0.07400501691248042, phi_add: 0.0749663888940352, dphi_roll: 0.3021370621799622, dphi_yaw: 0.05520853142218823, dphi_add: 0.0067769562801840615, bias: 0.17481484295092395}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546973973780514, inter_leg: 1.137323197273731, stance_knee: 0.9851829506679385, swing_knee: 0.974759964102601, stance_ankle: 0.9708442812628342, swing_ankle: 0.9810095804713374, hip_adduction: 1.0169722856788244}
    pd_gains:
      upper_body: {kp: 36.77645762031601, kd: 1.0447147082614006}
      inter_leg: {kp: 28.050537642302487, kd: 0.23193325069719478}
      stance_knee: {kp: 39.61918132378572, kd: 1.2961219942868076}
      swing_knee: {kp: 2.718898746959032, kd: 0.06414212358483792}
      stance_ankle: {kp: 34.4748566679398, kd: 0.46749418116124974}
      swing_ankle: {kp: 6.739243368849706, kd: 0.4462623936685936}
      hip_adduction: {kp: 15.587731424720936, kd: 1.0924486382452723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10984374268852702, phi_a_st: 0.09067438083448594, dphi_b: -0.15146614972398542, dphi_k_st: 0.07087920279036573, dphi_k_sw: 0.08932841620833569, dphi_a_st: -0.08866780751826261, bias: -0.2427781664860401}
      inter_leg: {phi_t_st: 0.1446587361590353, phi_il: 0.023896641941596446, phi_k_st: 0.016758386692277572, phi_k_sw: -0.07505463566878535, phi_a_st: -0.0017854937641359541, dphi_il: -0.2306514619385286, bias: 0.7107054354466383}
      stance_knee: {phi_k_st: -0.13874163767998132, dphi_k_st: 0.04693859132288295, bias: 0.12688172374400655}
      swing_knee: {phi_k_sw: 0.06839660881298709, dphi_k_sw: -0.06052201843126563, bias: -0.08374703789699221}
      stance_ankle: {phi_b: -0.029062056170464014, phi_k_st: -0.05979971798115265, phi_a_st: 0.2050340926786028, phi_a_sw: 0.13789294409197286, dphi_t_st: 0.04091328220772639, dphi_il: 0.0721079829206475, dphi_k_st: -0.1744889605722836, dphi_a_st: 0.022466364527134006, dphi_a_sw: 0.044057490610637524, bias: -0.4192794368428935}
      swing_ankle: {phi_a_sw: -0.040117753193333584, dphi_a_sw: 0.06153165170113431, bias: -0.031770904008659236}
      hip_adduction: {phi_a_st: 0.07316097058737075, dphi_a_st: 0.07971270460947537, phi_roll: 0.014347978635480072, phi_yaw: -0.06942840636284023, phi_add: 0.07625327357386885, dphi_roll: 0.2937239275991663, dphi_yaw: 0.07791544858369549, dphi_add: 0.029666427007505738, bias: 0.15777217944723923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454431719049506, inter_leg: 1.147142551317363, stance_knee: 0.9689743640671342, swing_knee: 1.0525194740479784, stance_ankle: 0.971821165771232, swing_ankle: 0.9896929743679991, hip_adduction: 1.0128709279468389}
    pd_gains:
      upper_body: {kp: 36.82087749662307, kd: 1.0594680997537962}
      inter_leg: {kp: 28.07514545341363, kd: 0.2150733160686295}
      stance_knee: {kp: 39.628783338430246, kd: 1.29938730681291}
      swing_knee: {kp: 2.7166090667966563, kd: 0.07084678483970339}
      stance_ankle: {kp: 34.43054524586666, kd: 0.46660573390719157}
      swing_ankle: {kp: 6.723237807305095, kd: 0.44382017274181795}
      hip_adduction: {kp: 15.527920376933997, kd: 1.1136450144802437}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11099144277203751, phi_a_st: 0.047789393822678924, dphi_b: -0.12652345961423817, dphi_k_st: 0.05341436669269125, dphi_k_sw: 0.0983260517551315, dphi_a_st: -0.06576963083434917, bias: -0.23185626455464659}
      inter_leg: {phi_t_st: 0.12649017629001094, phi_il: 0.0055950363675651696, phi_k_st: 0.015034854843174171, phi_k_sw: -0.04069424527632958, phi_a_st: -0.010838877391524173, dphi_il: -0.23389868620291318, bias: 0.7117959780798402}
      stance_knee: {phi_k_st: -0.17031211077782163, dphi_k_st: 0.057328425096345184, bias: 0.12690873549778306}
      swing_knee: {phi_k_sw: 0.08512260722867147, dphi_k_sw: -0.0804077019890841, bias: -0.07462954952492247}
      stance_ankle: {phi_b: -0.010213565883267424, phi_k_st: -0.058484799260085894, phi_a_st: 0.22335752996338934, phi_a_sw: 0.09713243056189497, dphi_t_st: 0.03045710624752922, dphi_il: 0.05257118106875246, dphi_k_st: -0.18492383851534216, dphi_a_st: 0.014611779792494051, dphi_a_sw: 0.04532487835065206, bias: -0.3909183111787991}
      swing_ankle: {phi_a_sw: -0.04432085933961356, dphi_a_sw: 0.04052643066895934, bias: -0.01207304726969405}
      hip_adduction: {phi_a_st: 0.07503611731223464, dphi_a_st: 0.0974468171481928, phi_roll: 0.020382918084860913, phi_yaw: -0.08123670638581981, phi_add: 0.06466896949203295, dphi_roll: 0.3133340680339569, dphi_yaw: 0.0577815879212756, dphi_add: 0.009273636793200587, bias: 0.15186725665147052}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9357446859322874, inter_leg: 1.1382459054695924, stance_knee: 0.9635026280619948, swing_knee: 1.0360031282868387, stance_ankle: 0.9662562643779979, swing_ankle: 0.9759477700857737, hip_adduction: 1.0201493246042541}
    pd_gains:
      upper_body: {kp: 36.82784151663808, kd: 1.0629966716022559}
      inter_leg: {kp: 28.060589001802608, kd: 0.2063252634331845}
      stance_knee: {kp: 39.625217786508905, kd: 1.3064208725139}
      swing_knee: {kp: 2.703856994064817, kd: 0.08120334023174196}
      stance_ankle: {kp: 34.43574936342142, kd: 0.4734179721870423}
      swing_ankle: {kp: 6.714733273621249, kd: 0.4498786082779944}
      hip_adduction: {kp: 15.534177303686837, kd: 1.1319957448141507}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1146527367293976, phi_a_st: 0.05173600173565423, dphi_b: -0.1291969687111075, dphi_k_st: 0.04829463668238791, dphi_k_sw: 0.10607473998209013, dphi_a_st: -0.06604883299556498, bias: -0.2361458857060728}
      inter_leg: {phi_t_st: 0.13498993981070073, phi_il: 0.013338929871888838, phi_k_st: 0.014133557625120046, phi_k_sw: -0.04486199754670192, phi_a_st: -0.019569260040775124, dphi_il: -0.24509722055299857, bias: 0.7153363044848667}
      stance_knee: {phi_k_st: -0.17460958558311174, dphi_k_st: 0.049087524309986696, bias: 0.12016852602837798}
      swing_knee: {phi_k_sw: 0.08127821111656526, dphi_k_sw: -0.08763431298236843, bias: -0.07843957289503231}
      stance_ankle: {phi_b: -0.01638374168221424, phi_k_st: -0.0452738459412268, phi_a_st: 0.21975314144042768, phi_a_sw: 0.0757744416020071, dphi_t_st: 0.026970130004540967, dphi_il: 0.04719411963186301, dphi_k_st: -0.17414140255995728, dphi_a_st: 0.01130983102532524, dphi_a_sw: 0.0391674252131854, bias: -0.38972078892073353}
      swing_ankle: {phi_a_sw: -0.04532506786957978, dphi_a_sw: 0.03604272928084435, bias: -0.012939635613197265}
      hip_adduction: {phi_a_st: 0.07844224078200528, dphi_a_st: 0.10022022820746943, phi_roll: 0.025621107945414463, phi_yaw: -0.0813738525852925, phi_add: 0.06593918362790548, dphi_roll: 0.3116082299135241, dphi_yaw: 0.06852851493459856, dphi_add: 0.0031542328566432597, bias: 0.15560277534448355}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9452862570980208, inter_leg: 1.1244285100845544, stance_knee: 0.9786225944225343, swing_knee: 1.0406915195892468, stance_ankle: 0.9857570931745812, swing_ankle: 0.9641415745331471, hip_adduction: 1.039465819540583}
    pd_gains:
      upper_body: {kp: 36.779312757653024, kd: 1.0628534590574976}
      inter_leg: {kp: 28.031187947892388, kd: 0.2509511437416581}
      stance_knee: {kp: 39.639844608245305, kd: 1.276661089405568}
      swing_knee: {kp: 2.696743864334732, kd: 0.08570100707936884}
      stance_ankle: {kp: 34.43839449620947, kd: 0.459095617164318}
      swing_ankle: {kp: 6.727054122268055, kd: 0.471362409530325}
      hip_adduction: {kp: 15.528279908595968, kd: 1.1056746942140976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09409589551068928, phi_a_st: 0.07442257510396336, dphi_b: -0.13728016367038415, dphi_k_st: 0.08686729106450987, dphi_k_sw: 0.07684613121090725, dphi_a_st: -0.08558231595564132, bias: -0.2343945988986141}
      inter_leg: {phi_t_st: 0.1302763008685676, phi_il: 0.05741268543537759, phi_k_st: 0.009516855217534703, phi_k_sw: -0.040084162967735294, phi_a_st: -0.02655708439070472, dphi_il: -0.239681842248041, bias: 0.6784995345620296}
      stance_knee: {phi_k_st: -0.11448079001247455, dphi_k_st: 0.03683942699991216, bias: 0.08833980421303698}
      swing_knee: {phi_k_sw: 0.09289480167734619, dphi_k_sw: -0.10021180603941243, bias: -0.09239912075262557}
      stance_ankle: {phi_b: -0.01591647607571988, phi_k_st: -0.0563345495055065, phi_a_st: 0.16911929233914616, phi_a_sw: 0.08749261450040671, dphi_t_st: 0.0060613055943691445, dphi_il: 0.057638652160667304, dphi_k_st: -0.16478983484348714, dphi_a_st: 0.0023067137750924925, dphi_a_sw: 0.03514681907353895, bias: -0.41655714884688594}
      swing_ankle: {phi_a_sw: -0.04843338736247893, dphi_a_sw: 0.061151308855545275, bias: -0.03164224547829597}
      hip_adduction: {phi_a_st: 0.04479705315481092, dphi_a_st: 0.062347066223058537, phi_roll: 0.035117628041326246, phi_yaw: -0.09642689657416939, phi_add: 0.10735418785641111, dphi_roll: 0.29286678895786555, dphi_yaw: 0.058461001709407164, dphi_add: 0.03658051131872377, bias: 0.18447475076236505}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329778039202818, inter_leg: 1.136347358529421, stance_knee: 0.9792036996974859, swing_knee: 1.0467880532186133, stance_ankle: 0.9866180040210436, swing_ankle: 0.9758345911689066, hip_adduction: 1.0316747015695462}
    pd_gains:
      upper_body: {kp: 36.772073509612724, kd: 1.0347334787992324}
      inter_leg: {kp: 28.07289024590957, kd: 0.20410538558452343}
      stance_knee: {kp: 39.635941084319114, kd: 1.291514247135295}
      swing_knee: {kp: 2.705506518266533, kd: 0.08237355092359765}
      stance_ankle: {kp: 34.4445094804973, kd: 0.47589656445275974}
      swing_ankle: {kp: 6.742230854991554, kd: 0.4468155573579021}
      hip_adduction: {kp: 15.535226205415666, kd: 1.1039995477762532}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10651217631357197, phi_a_st: 0.06388295541989707, dphi_b: -0.12018607375356831, dphi_k_st: 0.04098296889203132, dphi_k_sw: 0.09664782748490713, dphi_a_st: -0.07585686853243317, bias: -0.2328987678478071}
      inter_leg: {phi_t_st: 0.14247059920742758, phi_il: 0.05960097104743806, phi_k_st: 0.026832519353291444, phi_k_sw: -0.03893427667077195, phi_a_st: 0.0014770615330362887, dphi_il: -0.24431441179808105, bias: 0.6696377092004367}
      stance_knee: {phi_k_st: -0.15068601165468998, dphi_k_st: 0.03603022685181463, bias: 0.13400026778988916}
      swing_knee: {phi_k_sw: 0.053787285971325594, dphi_k_sw: -0.08862095125035237, bias: -0.07095328664401843}
      stance_ankle: {phi_b: -0.052920427091896725, phi_k_st: -0.04571534166517142, phi_a_st: 0.1957170036543844, phi_a_sw: 0.10963570437062972, dphi_t_st: 0.031952003523651816, dphi_il: 0.05555475680417325, dphi_k_st: -0.17424847325283907, dphi_a_st: 0.020153985208799727, dphi_a_sw: 0.04782803221558066, bias: -0.3955708023838002}
      swing_ankle: {phi_a_sw: -0.05710294438150585, dphi_a_sw: 0.05393037858941259, bias: -0.04012875547688229}
      hip_adduction: {phi_a_st: 0.0695997667228681, dphi_a_st: 0.08926364460920456, phi_roll: 0.01566637134102828, phi_yaw: -0.077717096763987, phi_add: 0.06078921552845795, dphi_roll: 0.3014415550618662, dphi_yaw: 0.06578658663511523, dphi_add: 0.04868314263709825, bias: 0.1508507062846888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9760103201732307, inter_leg: 1.1193465070535773, stance_knee: 0.9871628576832046, swing_knee: 1.039669567611302, stance_ankle: 0.976049716794472, swing_ankle: 0.9648788066543184, hip_adduction: 1.0508100492366834}
    pd_gains:
      upper_body: {kp: 36.789616794412176, kd: 1.0521021202944774}
      inter_leg: {kp: 28.05949892048296, kd: 0.22921394514647114}
      stance_knee: {kp: 39.63640543952632, kd: 1.2780272032556184}
      swing_knee: {kp: 2.702045922144979, kd: 0.064971208876538}
      stance_ankle: {kp: 34.43709550084067, kd: 0.45832866026359365}
      swing_ankle: {kp: 6.725141800376442, kd: 0.4410306532831915}
      hip_adduction: {kp: 15.570905196658853, kd: 1.0917744793834079}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.115778755149478, phi_a_st: 0.07667124420828914, dphi_b: -0.15107726529196205, dphi_k_st: 0.08656233096209186, dphi_k_sw: 0.09178930141738295, dphi_a_st: -0.07872998114635461, bias: -0.23451598333293194}
      inter_leg: {phi_t_st: 0.14718034265793492, phi_il: 0.029487143928162072, phi_k_st: 0.04173041693736263, phi_k_sw: -0.03822707449352756, phi_a_st: -0.01842993919704849, dphi_il: -0.2327998723188898, bias: 0.6867066466839844}
      stance_knee: {phi_k_st: -0.12243089001409307, dphi_k_st: -0.035955905701492465, bias: 0.13458405076980803}
      swing_knee: {phi_k_sw: 0.11630185733967614, dphi_k_sw: -0.06395109832556672, bias: -0.0925249437947227}
      stance_ankle: {phi_b: -0.0017880358661521772, phi_k_st: -0.06117836537584482, phi_a_st: 0.15656448504559503, phi_a_sw: 0.13821501653853677, dphi_t_st: 0.02892637817025552, dphi_il: 0.05380170059922888, dphi_k_st: -0.16945468154056498, dphi_a_st: 0.01490908332202739, dphi_a_sw: 0.04594204728745473, bias: -0.4038094705095037}
      swing_ankle: {phi_a_sw: -0.054050414854930215, dphi_a_sw: 0.027458037441038974, bias: -0.020498879693431248}
      hip_adduction: {phi_a_st: -0.006343331922369585, dphi_a_st: 0.08336738076521225, phi_roll: -0.03382434317708233, phi_yaw: -0.07471741800581211, phi_add: 0.05229518944917113, dphi_roll: 0.2892685007007312, dphi_yaw: 0.07496808098198073, dphi_add: 0.03444169299933235, bias: 0.1505186994919082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9659584931272255, inter_leg: 1.116969486622754, stance_knee: 0.9773623325108997, swing_knee: 1.0566700386092853, stance_ankle: 0.998080822852921, swing_ankle: 0.9816609263578228, hip_adduction: 1.0340869250328035}
    pd_gains:
      upper_body: {kp: 36.84804359708839, kd: 1.0834043321345361}
      inter_leg: {kp: 28.07013544247999, kd: 0.23680242862288908}
      stance_knee: {kp: 39.63717039710314, kd: 1.2717143135138156}
      swing_knee: {kp: 2.7251294917283464, kd: 0.05783099097588327}
      stance_ankle: {kp: 34.45769711117975, kd: 0.4679738184085735}
      swing_ankle: {kp: 6.689784978129971, kd: 0.453709231709774}
      hip_adduction: {kp: 15.575456591224786, kd: 1.1111415332349066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0893498031645855, phi_a_st: 0.09474025032190059, dphi_b: -0.12838390316448012, dphi_k_st: 0.057317228999000276, dphi_k_sw: 0.06999617430807083, dphi_a_st: -0.08662847457026254, bias: -0.23567307218850025}
      inter_leg: {phi_t_st: 0.11581495415881748, phi_il: 0.03316700833670415, phi_k_st: 0.031789501158952085, phi_k_sw: -0.03828792303923417, phi_a_st: 0.005187140165349737, dphi_il: -0.2259933379827632, bias: 0.698209644191302}
      stance_knee: {phi_k_st: -0.13621351537138066, dphi_k_st: 0.05066217902341914, bias: 0.12148046070255233}
      swing_knee: {phi_k_sw: 0.09963943398854719, dphi_k_sw: -0.06899210373989798, bias: -0.08303402359384673}
      stance_ankle: {phi_b: -0.04403510450927293, phi_k_st: -0.0572448626205827, phi_a_st: 0.1703975619718912, phi_a_sw: 0.1518311433477831, dphi_t_st: 0.022863779441406072, dphi_il: 0.06567002358296328, dphi_k_st: -0.14477146122880832, dphi_a_st: 0.021365051628590228, dphi_a_sw: 0.04940088093941595, bias: -0.4202608041273074}
      swing_ankle: {phi_a_sw: -0.04760674761127718, dphi_a_sw: 0.044479498563905186, bias: -0.052533778137022084}
      hip_adduction: {phi_a_st: 0.0013123397681070459, dphi_a_st: 0.09310080152892092, phi_roll: -0.016217416762290028, phi_yaw: -0.11209550509279062, phi_add: 0.10248252790699482, dphi_roll: 0.29958199477879527, dphi_yaw: 0.04950359507380941, dphi_add: 0.04549761160789728, bias: 0.12324279187789897}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933558563436743, inter_leg: 1.1220871287398246, stance_knee: 0.9527111340063764, swing_knee: 1.039669567611302, stance_ankle: 0.976049716794472, swing_ankle: 0.9876299570870605, hip_adduction: 1.024117036684912}
    pd_gains:
      upper_body: {kp: 36.83916624373385, kd: 1.0594799744392795}
      inter_leg: {kp: 28.09986792968952, kd: 0.22096199320492765}
      stance_knee: {kp: 39.62244337170047, kd: 1.2827520098384262}
      swing_knee: {kp: 2.683276646684038, kd: 0.08529662043007276}
      stance_ankle: {kp: 34.44331732238766, kd: 0.47181886851913846}
      swing_ankle: {kp: 6.729112630858968, kd: 0.46897360956160894}
      hip_adduction: {kp: 15.570905196658853, kd: 1.1099322351341967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1323000106698469, phi_a_st: 0.07667124420828914, dphi_b: -0.14581238512702688, dphi_k_st: 0.05761173009606875, dphi_k_sw: 0.08464154449076748, dphi_a_st: -0.06911415148572192, bias: -0.23451598333293194}
      inter_leg: {phi_t_st: 0.1344825784872546, phi_il: 0.08695530628893641, phi_k_st: 0.0321745859654993, phi_k_sw: -0.06410104851359241, phi_a_st: -0.023644257469375134, dphi_il: -0.24621874104858374, bias: 0.6740178677475831}
      stance_knee: {phi_k_st: -0.1287749684713879, dphi_k_st: 0.03403833137086337, bias: 0.11519320185793556}
      swing_knee: {phi_k_sw: 0.08784857973560971, dphi_k_sw: -0.06395109832556672, bias: -0.07888068002894473}
      stance_ankle: {phi_b: -0.02800652922855803, phi_k_st: -0.07071045975849798, phi_a_st: 0.15577159502628798, phi_a_sw: 0.13456450196427083, dphi_t_st: 0.026057920714856762, dphi_il: 0.05380170059922888, dphi_k_st: -0.16945468154056498, dphi_a_st: 0.005021133048431003, dphi_a_sw: 0.057713927195428255, bias: -0.41026237711267205}
      swing_ankle: {phi_a_sw: -0.03936665807099773, dphi_a_sw: 0.04504662930502543, bias: -0.020498879693431248}
      hip_adduction: {phi_a_st: 0.025501363894148497, dphi_a_st: 0.061690322983148776, phi_roll: -0.03146859948147507, phi_yaw: -0.07796936945878295, phi_add: 0.05229518944917113, dphi_roll: 0.2892685007007312, dphi_yaw: 0.07496808098198073, dphi_add: 0.04654525698090921, bias: 0.1500765167190588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9329911630194655, inter_leg: 1.1419817233900678, stance_knee: 0.9728641200902675, swing_knee: 1.0265594949806471, stance_ankle: 0.9723411515291567, swing_ankle: 1.0039753575599133, hip_adduction: 0.9908454413328244}
    pd_gains:
      upper_body: {kp: 36.78022599246113, kd: 1.089949740656024}
      inter_leg: {kp: 28.074847882188344, kd: 0.2171324908419889}
      stance_knee: {kp: 39.63701151961659, kd: 1.2872126234894805}
      swing_knee: {kp: 2.708254130385638, kd: 0.0715536917626401}
      stance_ankle: {kp: 34.438786100615964, kd: 0.47229379433387864}
      swing_ankle: {kp: 6.7139550049069365, kd: 0.44845019128057473}
      hip_adduction: {kp: 15.549682337948427, kd: 1.1124916699217011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12390393652891099, phi_a_st: 0.045158133873722514, dphi_b: -0.16141321924039959, dphi_k_st: 0.05347484979143125, dphi_k_sw: 0.08976421333889943, dphi_a_st: -0.08270012453643051, bias: -0.23016767674505}
      inter_leg: {phi_t_st: 0.1224884337287937, phi_il: 0.032045407533668184, phi_k_st: 0.057462164817559155, phi_k_sw: -0.046594858999687905, phi_a_st: -0.03562780656806333, dphi_il: -0.2371415461191544, bias: 0.6886779583023095}
      stance_knee: {phi_k_st: -0.16712301032577334, dphi_k_st: 0.04257936961773211, bias: 0.11454804824851145}
      swing_knee: {phi_k_sw: 0.06856510437631795, dphi_k_sw: -0.08157123325229669, bias: -0.09646748576712359}
      stance_ankle: {phi_b: -0.012149068815577762, phi_k_st: -0.06470887324272603, phi_a_st: 0.16459053255895567, phi_a_sw: 0.07586497856397828, dphi_t_st: 0.01347181521405804, dphi_il: 0.043081500021402555, dphi_k_st: -0.17920153816605044, dphi_a_st: 0.015571461918833187, dphi_a_sw: 0.051540142480106105, bias: -0.41741232068512896}
      swing_ankle: {phi_a_sw: -0.04369420960439613, dphi_a_sw: 0.027587058570278686, bias: -0.023720139516226257}
      hip_adduction: {phi_a_st: 0.07283260232135987, dphi_a_st: 0.08997850827122107, phi_roll: 0.014886868994955593, phi_yaw: -0.07062803076176831, phi_add: 0.05414939857799624, dphi_roll: 0.30066739074655496, dphi_yaw: 0.05646995832282398, dphi_add: 0.01965461449240681, bias: 0.15103809751944478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353840038046164, inter_leg: 1.1341749576624474, stance_knee: 0.9626081724849614, swing_knee: 1.046020108869424, stance_ankle: 0.9835198129060165, swing_ankle: 0.9966751552329668, hip_adduction: 1.0169722856788244}
    pd_gains:
      upper_body: {kp: 36.77645762031601, kd: 1.0845829559548057}
      inter_leg: {kp: 28.091598173553308, kd: 0.19016766203277402}
      stance_knee: {kp: 39.617356725405195, kd: 1.2961219942868076}
      swing_knee: {kp: 2.7069661239891287, kd: 0.06164513554133947}
      stance_ankle: {kp: 34.4748566679398, kd: 0.4744404967940193}
      swing_ankle: {kp: 6.71509580951498, kd: 0.4355855527014893}
      hip_adduction: {kp: 15.575518576207081, kd: 1.102891298971281}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09429190123226176, phi_a_st: 0.09067438083448594, dphi_b: -0.15002424739762155, dphi_k_st: 0.06827448101375515, dphi_k_sw: 0.06779990527495403, dphi_a_st: -0.07801020243485562, bias: -0.25239338405410106}
      inter_leg: {phi_t_st: 0.1446587361590353, phi_il: 0.046819227567034376, phi_k_st: 0.037327433983529335, phi_k_sw: -0.04188939086138357, phi_a_st: -0.016991378973226525, dphi_il: -0.2144246390168079, bias: 0.6890006823143798}
      stance_knee: {phi_k_st: -0.12840958649925474, dphi_k_st: 0.014195444512134402, bias: 0.10715807622954414}
      swing_knee: {phi_k_sw: 0.10340528230420436, dphi_k_sw: -0.0717102086860881, bias: -0.08732394952129757}
      stance_ankle: {phi_b: -0.030993631372842296, phi_k_st: -0.05702815839817175, phi_a_st: 0.18960594836489922, phi_a_sw: 0.07105830020986315, dphi_t_st: 0.04091328220772639, dphi_il: 0.0721079829206475, dphi_k_st: -0.17623181262630255, dphi_a_st: 0.022466364527134006, dphi_a_sw: 0.044057490610637524, bias: -0.41548686117238026}
      swing_ankle: {phi_a_sw: -0.05323280044287704, dphi_a_sw: -0.011438096649602358, bias: -0.043174036277416}
      hip_adduction: {phi_a_st: 0.07316097058737075, dphi_a_st: 0.09331435547011649, phi_roll: 0.010168345262098363, phi_yaw: -0.0895674060486764, phi_add: 0.07625327357386885, dphi_roll: 0.31025416524873584, dphi_yaw: 0.03941672896356078, dphi_add: 0.04562185151582076, bias: 0.1530363152744713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456217053118441, inter_leg: 1.1252212260280694, stance_knee: 0.9626081724849614, swing_knee: 1.046020108869424, stance_ankle: 0.9832166794639291, swing_ankle: 0.9828553719189833, hip_adduction: 1.0247359168575605}
    pd_gains:
      upper_body: {kp: 36.8376457381897, kd: 1.082610796710317}
      inter_leg: {kp: 28.091598173553308, kd: 0.20972761888460675}
      stance_knee: {kp: 39.63164490185755, kd: 1.2656874683541532}
      swing_knee: {kp: 2.6952972478838126, kd: 0.07997224500969884}
      stance_ankle: {kp: 34.436740642685216, kd: 0.4744404967940193}
      swing_ankle: {kp: 6.694241003188826, kd: 0.44093131329281104}
      hip_adduction: {kp: 15.586407258754733, kd: 1.0967718356936011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09429190123226176, phi_a_st: 0.1050384122649588, dphi_b: -0.11903942787554832, dphi_k_st: 0.090830870835262, dphi_k_sw: 0.06779990527495403, dphi_a_st: -0.0774646434983226, bias: -0.25239338405410106}
      inter_leg: {phi_t_st: 0.1248620661885239, phi_il: 0.046819227567034376, phi_k_st: 0.037327433983529335, phi_k_sw: -0.06457411611881018, phi_a_st: -0.016991378973226525, dphi_il: -0.2872867551538582, bias: 0.692706620865507}
      stance_knee: {phi_k_st: -0.13964181969586795, dphi_k_st: 0.014195444512134402, bias: 0.0897940687865347}
      swing_knee: {phi_k_sw: 0.07777017725714797, dphi_k_sw: -0.06783426520574035, bias: -0.09678409715091496}
      stance_ankle: {phi_b: -0.02019018044903994, phi_k_st: -0.05702815839817175, phi_a_st: 0.1654290662849289, phi_a_sw: 0.07105830020986315, dphi_t_st: 0.011315135564593666, dphi_il: 0.05407661554258712, dphi_k_st: -0.17756942926509434, dphi_a_st: 0.015758172146755546, dphi_a_sw: 0.045114170432848544, bias: -0.42544702985216026}
      swing_ankle: {phi_a_sw: -0.05323280044287704, dphi_a_sw: -0.011438096649602358, bias: -0.02921925914012077}
      hip_adduction: {phi_a_st: -0.008612274836788909, dphi_a_st: 0.06708131993875, phi_roll: 0.010168345262098363, phi_yaw: -0.0895674060486764, phi_add: 0.12277782861995715, dphi_roll: 0.31025416524873584, dphi_yaw: 0.03941672896356078, dphi_add: 0.04562185151582076, bias: 0.1684541828306171}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9343580591044178, inter_leg: 1.131289519254829, stance_knee: 0.9819373634200808, swing_knee: 1.0486014179486234, stance_ankle: 0.9829629599596419, swing_ankle: 0.9645067170768081, hip_adduction: 1.004939663507647}
    pd_gains:
      upper_body: {kp: 36.78659761688224, kd: 1.089493379870968}
      inter_leg: {kp: 28.043186650380093, kd: 0.23168716537851683}
      stance_knee: {kp: 39.63171191926661, kd: 1.287951464494051}
      swing_knee: {kp: 2.6984729029805785, kd: 0.08023799299823597}
      stance_ankle: {kp: 34.43303219920088, kd: 0.4793442192170808}
      swing_ankle: {kp: 6.737637811576356, kd: 0.4556188997849058}
      hip_adduction: {kp: 15.540952440636987, kd: 1.1141534521313095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0991597288992675, phi_a_st: 0.0853176256436362, dphi_b: -0.13943580875796183, dphi_k_st: 0.060222463460435346, dphi_k_sw: 0.08248259869986188, dphi_a_st: -0.0803424070597499, bias: -0.2405212848554464}
      inter_leg: {phi_t_st: 0.13452408949225797, phi_il: 0.02312880870873178, phi_k_st: 0.027502816732885477, phi_k_sw: -0.04866360901960313, phi_a_st: -0.027218374960465537, dphi_il: -0.24769004057883498, bias: 0.6920016672667485}
      stance_knee: {phi_k_st: -0.11341673854844803, dphi_k_st: 0.0428842312739785, bias: 0.12534716462455053}
      swing_knee: {phi_k_sw: 0.06990143728585445, dphi_k_sw: -0.069770826949145, bias: -0.08774567873280217}
      stance_ankle: {phi_b: -0.02318495033587827, phi_k_st: -0.03790604974648301, phi_a_st: 0.16476884175314968, phi_a_sw: 0.08936523780908695, dphi_t_st: 0.047212530817560654, dphi_il: 0.0378036438341211, dphi_k_st: -0.168324771168448, dphi_a_st: 0.016673429249230567, dphi_a_sw: 0.041797002295908825, bias: -0.39254335860508593}
      swing_ankle: {phi_a_sw: -0.06553686697920415, dphi_a_sw: 0.06248464617311903, bias: -0.019930669095717498}
      hip_adduction: {phi_a_st: 0.0012448007980978629, dphi_a_st: 0.06850199728077401, phi_roll: 0.03287131594392781, phi_yaw: -0.10082759071120147, phi_add: 0.08339323950918211, dphi_roll: 0.28114781784307596, dphi_yaw: 0.044222512141519406, dphi_add: 0.03567255139782556, bias: 0.17000444287041575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9550940520970259, inter_leg: 1.108275807646576, stance_knee: 0.979258867482891, swing_knee: 1.0307165221776937, stance_ankle: 0.9845522646065629, swing_ankle: 0.9696696373312393, hip_adduction: 1.0175680905767608}
    pd_gains:
      upper_body: {kp: 36.8196479487311, kd: 1.036394993151858}
      inter_leg: {kp: 28.05787112624299, kd: 0.24510379385214112}
      stance_knee: {kp: 39.619076968735435, kd: 1.2893589360886435}
      swing_knee: {kp: 2.6881766255118467, kd: 0.06806182316635564}
      stance_ankle: {kp: 34.43381707842957, kd: 0.4535970910371376}
      swing_ankle: {kp: 6.735289456975116, kd: 0.4528924169013439}
      hip_adduction: {kp: 15.591997566041691, kd: 1.1094175781590085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10189950919114553, phi_a_st: 0.08631326463038531, dphi_b: -0.14971507053697516, dphi_k_st: 0.04380459697144813, dphi_k_sw: 0.06066882987049697, dphi_a_st: -0.07819381524168376, bias: -0.23138126245610996}
      inter_leg: {phi_t_st: 0.12728431674712293, phi_il: 0.045289379579548907, phi_k_st: 0.03962941435706833, phi_k_sw: -0.055726426225948686, phi_a_st: 0.009770701278574769, dphi_il: -0.2298854068671134, bias: 0.6742369539744597}
      stance_knee: {phi_k_st: -0.1301498454950622, dphi_k_st: 0.03138551288092413, bias: 0.13890386742088823}
      swing_knee: {phi_k_sw: 0.10596012871615662, dphi_k_sw: -0.08222179125132316, bias: -0.08160622766284613}
      stance_ankle: {phi_b: -0.0373379992340889, phi_k_st: -0.06455997578538983, phi_a_st: 0.19544016980258191, phi_a_sw: 0.13257615462958158, dphi_t_st: 0.018457373445466302, dphi_il: 0.05808174552069071, dphi_k_st: -0.14739860030259233, dphi_a_st: -0.00487651931629751, dphi_a_sw: 0.04972324766415018, bias: -0.4163784709217736}
      swing_ankle: {phi_a_sw: -0.0749151331522378, dphi_a_sw: 0.03174136287433517, bias: -0.03394755437422411}
      hip_adduction: {phi_a_st: 0.06424998262898383, dphi_a_st: 0.08553478756065848, phi_roll: 0.01933804257771643, phi_yaw: -0.08482751413915883, phi_add: 0.06948849597365987, dphi_roll: 0.2900916524386229, dphi_yaw: 0.05045671281745066, dphi_add: 0.03920267056279164, bias: 0.12504682003033812}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358813132473408, inter_leg: 1.11576117462507, stance_knee: 0.9653168908708559, swing_knee: 1.0526527083116535, stance_ankle: 0.992857532063745, swing_ankle: 0.974765577696472, hip_adduction: 1.0214634896807178}
    pd_gains:
      upper_body: {kp: 36.84664356872673, kd: 1.0553462240804994}
      inter_leg: {kp: 28.05947619756932, kd: 0.22932385276643907}
      stance_knee: {kp: 39.61380903524725, kd: 1.2801709688411893}
      swing_knee: {kp: 2.7003070761237216, kd: 0.07632984207210615}
      stance_ankle: {kp: 34.42906361633329, kd: 0.4557239231670787}
      swing_ankle: {kp: 6.728221375649865, kd: 0.4707530528406018}
      hip_adduction: {kp: 15.591672751741239, kd: 1.0882723503241596}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11735561058324463, phi_a_st: 0.09338903352190195, dphi_b: -0.13795965897700174, dphi_k_st: 0.08870156456476933, dphi_k_sw: 0.07103416955208099, dphi_a_st: -0.06476385446589604, bias: -0.2353749626551574}
      inter_leg: {phi_t_st: 0.11856752901434074, phi_il: 0.086743873456262, phi_k_st: 0.031637560789716086, phi_k_sw: -0.06683374764314985, phi_a_st: -0.0219388981985173, dphi_il: -0.2512477832271996, bias: 0.6893550136065376}
      stance_knee: {phi_k_st: -0.11453751786812652, dphi_k_st: 0.025461566236051433, bias: 0.1114362640705166}
      swing_knee: {phi_k_sw: 0.09141599296445053, dphi_k_sw: -0.05084047410272678, bias: -0.08119447503088502}
      stance_ankle: {phi_b: -0.028153646964986047, phi_k_st: -0.06038905259799424, phi_a_st: 0.18247098305774165, phi_a_sw: 0.12311798533649236, dphi_t_st: 0.013593420065519658, dphi_il: 0.03716865494154826, dphi_k_st: -0.16076068287754608, dphi_a_st: 0.018303794037148862, dphi_a_sw: 0.049056165840746256, bias: -0.414800041074624}
      swing_ankle: {phi_a_sw: -0.06261509861897005, dphi_a_sw: -0.014065513129600207, bias: -0.052376911630897485}
      hip_adduction: {phi_a_st: 0.06944169698319055, dphi_a_st: 0.05705369538122825, phi_roll: 0.00574065730020583, phi_yaw: -0.08783675244429034, phi_add: 0.07234670902246859, dphi_roll: 0.2579452596266698, dphi_yaw: 0.06997631898923724, dphi_add: 0.04125089849895899, bias: 0.17211578496403934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9303794970911649, inter_leg: 1.1192510715044104, stance_knee: 0.9727613904967358, swing_knee: 1.0673685616387911, stance_ankle: 0.9872804134363186, swing_ankle: 0.9598871970493461, hip_adduction: 1.0308891602430983}
    pd_gains:
      upper_body: {kp: 36.848561962699364, kd: 1.0802043640050554}
      inter_leg: {kp: 28.07124089344371, kd: 0.2409541957641723}
      stance_knee: {kp: 39.60836135722014, kd: 1.2567119267717537}
      swing_knee: {kp: 2.7278003673659112, kd: 0.045586997090576585}
      stance_ankle: {kp: 34.44362031343903, kd: 0.4781172422873704}
      swing_ankle: {kp: 6.7014086800958985, kd: 0.43972384730802194}
      hip_adduction: {kp: 15.583738517160949, kd: 1.1013324099267006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0857135135169572, phi_a_st: 0.1054720449065146, dphi_b: -0.1485051018973613, dphi_k_st: 0.05874447399852576, dphi_k_sw: 0.0733035571962725, dphi_a_st: -0.08205387125686074, bias: -0.2377213478163892}
      inter_leg: {phi_t_st: 0.1264662617198166, phi_il: 0.03160613671975846, phi_k_st: 0.047340071174290184, phi_k_sw: -0.06614072178434614, phi_a_st: 0.005287030749645472, dphi_il: -0.24059509791809516, bias: 0.6876458270443311}
      stance_knee: {phi_k_st: -0.12147355371962007, dphi_k_st: 0.05101794277155665, bias: 0.12783103754290126}
      swing_knee: {phi_k_sw: 0.10456184853073151, dphi_k_sw: -0.0635751103761975, bias: -0.08084032796577578}
      stance_ankle: {phi_b: -0.04246444493170867, phi_k_st: -0.05589436155948712, phi_a_st: 0.1668068235604886, phi_a_sw: 0.14409277714639418, dphi_t_st: 0.012941459734292664, dphi_il: 0.0735623657384521, dphi_k_st: -0.14794609912219217, dphi_a_st: -0.005191634370898186, dphi_a_sw: 0.057583636076572, bias: -0.41401178705100994}
      swing_ankle: {phi_a_sw: -0.05945668381963069, dphi_a_sw: -0.02816561276764299, bias: -0.033984886863356295}
      hip_adduction: {phi_a_st: -0.003368745791097725, dphi_a_st: 0.09414240946818708, phi_roll: -0.004822305808811691, phi_yaw: -0.10121072458320476, phi_add: 0.062309780887046265, dphi_roll: 0.3015209620094158, dphi_yaw: 0.05680629599789713, dphi_add: 0.04208348343445818, bias: 0.13878095100277962}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546982875342322, inter_leg: 1.1215901987429537, stance_knee: 0.9776986314140048, swing_knee: 1.027738655929009, stance_ankle: 0.9825533739213511, swing_ankle: 0.9931502908211235, hip_adduction: 1.0276833942362409}
    pd_gains:
      upper_body: {kp: 36.79890476951497, kd: 1.0811517302075577}
      inter_leg: {kp: 28.058669989195593, kd: 0.18776179341725982}
      stance_knee: {kp: 39.62171433001355, kd: 1.2844197658797458}
      swing_knee: {kp: 2.694707030767591, kd: 0.07367639048161459}
      stance_ankle: {kp: 34.43892761723477, kd: 0.4568083014962472}
      swing_ankle: {kp: 6.740242244402539, kd: 0.44388663856759586}
      hip_adduction: {kp: 15.566334382298747, kd: 1.1080226973973506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09993388135289794, phi_a_st: 0.10059606627064775, dphi_b: -0.12525419426441214, dphi_k_st: 0.09221135969789504, dphi_k_sw: 0.11568727423973858, dphi_a_st: -0.08101332964979249, bias: -0.23157720038303334}
      inter_leg: {phi_t_st: 0.1380001085847767, phi_il: 0.052503661612567455, phi_k_st: 0.03836010898818839, phi_k_sw: -0.0508275385783056, phi_a_st: -0.006087022975157729, dphi_il: -0.24604043001563633, bias: 0.6818513903371207}
      stance_knee: {phi_k_st: -0.14959486587847387, dphi_k_st: 0.04799756255192201, bias: 0.09024710801756156}
      swing_knee: {phi_k_sw: 0.08045773938803505, dphi_k_sw: -0.07837540900799567, bias: -0.10079949265647649}
      stance_ankle: {phi_b: -0.029190241678580853, phi_k_st: -0.08347726673028315, phi_a_st: 0.16158720407837035, phi_a_sw: 0.13825865175466132, dphi_t_st: 0.029477493224007483, dphi_il: 0.056061560928303854, dphi_k_st: -0.1481660120604191, dphi_a_st: 0.01417897163492673, dphi_a_sw: 0.04170724980871311, bias: -0.39636646133985765}
      swing_ankle: {phi_a_sw: -0.06120199465599453, dphi_a_sw: 0.053097623859960634, bias: -0.03511633846975961}
      hip_adduction: {phi_a_st: -0.004403150968397721, dphi_a_st: 0.08552135326308669, phi_roll: 0.01343927056078061, phi_yaw: -0.09819316945128548, phi_add: 0.07375410843580077, dphi_roll: 0.3091361388337285, dphi_yaw: 0.04397619882556025, dphi_add: 0.038857728570208624, bias: 0.1632613367977326}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9326202488923825, inter_leg: 1.1260580036548642, stance_knee: 0.942921469128562, swing_knee: 1.0394004564400492, stance_ankle: 0.9869495312314425, swing_ankle: 0.9737391385465685, hip_adduction: 1.0116495851779488}
    pd_gains:
      upper_body: {kp: 36.786471554199565, kd: 1.0886597502199609}
      inter_leg: {kp: 28.03867276993685, kd: 0.24384521164576045}
      stance_knee: {kp: 39.63499982037515, kd: 1.2762685698868592}
      swing_knee: {kp: 2.710114448980491, kd: 0.08181136292822572}
      stance_ankle: {kp: 34.49080824292673, kd: 0.48732398984180936}
      swing_ankle: {kp: 6.715903541392914, kd: 0.457425829713844}
      hip_adduction: {kp: 15.535787583435656, kd: 1.1433606862477714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11519448566357682, phi_a_st: 0.09031494628747003, dphi_b: -0.14550202164883036, dphi_k_st: 0.059357280403109315, dphi_k_sw: 0.07973030297130923, dphi_a_st: -0.0887237794679387, bias: -0.22647318780203046}
      inter_leg: {phi_t_st: 0.1387462862538246, phi_il: 0.024763253562683035, phi_k_st: 0.0357330229005627, phi_k_sw: -0.051798938962613124, phi_a_st: -0.018321794522412505, dphi_il: -0.2569410205067818, bias: 0.6761490352718245}
      stance_knee: {phi_k_st: -0.1148559313817335, dphi_k_st: 0.03325786194285593, bias: 0.1384904842216576}
      swing_knee: {phi_k_sw: 0.11467204730681547, dphi_k_sw: -0.08699006449996353, bias: -0.09290167073494876}
      stance_ankle: {phi_b: -0.02973204897979392, phi_k_st: -0.08598571483759813, phi_a_st: 0.17978765681430656, phi_a_sw: 0.09172443993392379, dphi_t_st: 0.04220439954061021, dphi_il: 0.029788689831423486, dphi_k_st: -0.1556562870245308, dphi_a_st: 0.0036223041130332345, dphi_a_sw: 0.053614128052396695, bias: -0.39565007041045663}
      swing_ankle: {phi_a_sw: -0.05441970781448496, dphi_a_sw: 0.06438428245027639, bias: -0.02451204828629305}
      hip_adduction: {phi_a_st: 0.0019365406608158353, dphi_a_st: 0.07270732096426973, phi_roll: 0.026772977886890842, phi_yaw: -0.10096076480720452, phi_add: 0.08898582082764336, dphi_roll: 0.29060572271212, dphi_yaw: 0.03864850483954677, dphi_add: 0.012960862498645916, bias: 0.16701723012318076}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.961475263976062, inter_leg: 1.1205833566347694, stance_knee: 0.9747059656471939, swing_knee: 1.0685653798095418, stance_ankle: 0.9801642348061534, swing_ankle: 0.9686852461173494, hip_adduction: 1.035954321594862}
    pd_gains:
      upper_body: {kp: 36.81576083379613, kd: 1.089193118817019}
      inter_leg: {kp: 28.06939866799911, kd: 0.2450616371819228}
      stance_knee: {kp: 39.61039468019691, kd: 1.2532612956206681}
      swing_knee: {kp: 2.7192329069146397, kd: 0.051944106007698346}
      stance_ankle: {kp: 34.448585455116984, kd: 0.4709038213807155}
      swing_ankle: {kp: 6.7348492492402965, kd: 0.4528040334099363}
      hip_adduction: {kp: 15.590004942508413, kd: 1.106549471848149}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09812282956494434, phi_a_st: 0.08666024795060018, dphi_b: -0.15066411904775023, dphi_k_st: 0.09879388566705319, dphi_k_sw: 0.08503809530117203, dphi_a_st: -0.08542107289315405, bias: -0.24000909560340014}
      inter_leg: {phi_t_st: 0.12386902140026834, phi_il: 0.0359594994394051, phi_k_st: 0.032770466364751505, phi_k_sw: -0.07265762414328358, phi_a_st: -0.016020111963861217, dphi_il: -0.22762785413389183, bias: 0.6861526563593284}
      stance_knee: {phi_k_st: -0.13511130278251815, dphi_k_st: 0.046502962933651235, bias: 0.11608938779021576}
      swing_knee: {phi_k_sw: 0.10053410493272749, dphi_k_sw: -0.08870766109369525, bias: -0.07989975087105154}
      stance_ankle: {phi_b: -0.03286179221659509, phi_k_st: -0.05652672862293876, phi_a_st: 0.19525739915113402, phi_a_sw: 0.14457570988066804, dphi_t_st: 0.0057965380045566, dphi_il: 0.04888017873809167, dphi_k_st: -0.1521163300837913, dphi_a_st: 0.007882905649509817, dphi_a_sw: 0.0657615616617934, bias: -0.40571566725177705}
      swing_ankle: {phi_a_sw: -0.06089759056474897, dphi_a_sw: -0.010119067645724204, bias: -0.05058199606378033}
      hip_adduction: {phi_a_st: -0.006834444480229915, dphi_a_st: 0.05525137758655999, phi_roll: 0.012361087177598217, phi_yaw: -0.10646817816336654, phi_add: 0.08641031292713022, dphi_roll: 0.25940116225818993, dphi_yaw: 0.059589115212336764, dphi_add: 0.04659147977988153, bias: 0.1383134689389688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933558563436743, inter_leg: 1.1277274869748637, stance_knee: 0.9694330268731441, swing_knee: 1.0543399202302883, stance_ankle: 1.033986543926455, swing_ankle: 0.977059425386226, hip_adduction: 1.024117036684912}
    pd_gains:
      upper_body: {kp: 36.8473741752904, kd: 1.0545875696181657}
      inter_leg: {kp: 28.067741027871644, kd: 0.2364595945370128}
      stance_knee: {kp: 39.62244337170047, kd: 1.2827520098384262}
      swing_knee: {kp: 2.7216397239701107, kd: 0.08529662043007276}
      stance_ankle: {kp: 34.44331732238766, kd: 0.47181886851913846}
      swing_ankle: {kp: 6.697364989775458, kd: 0.46897360956160894}
      hip_adduction: {kp: 15.576509730264414, kd: 1.0769564439740882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09977847385714778, phi_a_st: 0.07151074343761527, dphi_b: -0.13834494954057192, dphi_k_st: 0.060542054261511144, dphi_k_sw: 0.08464154449076748, dphi_a_st: -0.06911415148572192, bias: -0.240742914544341}
      inter_leg: {phi_t_st: 0.11808820720357321, phi_il: 0.03474506004767305, phi_k_st: 0.0321745859654993, phi_k_sw: -0.06410104851359241, phi_a_st: -0.019533421268697247, dphi_il: -0.27281846967155066, bias: 0.7016105476883224}
      stance_knee: {phi_k_st: -0.1287749684713879, dphi_k_st: 0.03403833137086337, bias: 0.11818128500705935}
      swing_knee: {phi_k_sw: 0.10026749497993764, dphi_k_sw: -0.06712080329893257, bias: -0.08431869267045544}
      stance_ankle: {phi_b: -0.03685354811096769, phi_k_st: -0.06128785196298613, phi_a_st: 0.1735104628467401, phi_a_sw: 0.1337212643828137, dphi_t_st: 0.01523188751162204, dphi_il: 0.048269750951637116, dphi_k_st: -0.153478752823973, dphi_a_st: 0.018137666929631115, dphi_a_sw: 0.049578331564458906, bias: -0.4142718238383511}
      swing_ankle: {phi_a_sw: -0.05354567615967454, dphi_a_sw: 0.05002332986484148, bias: -0.04636134431625902}
      hip_adduction: {phi_a_st: -0.0009792740885435141, dphi_a_st: 0.061690322983148776, phi_roll: -0.03146859948147507, phi_yaw: -0.07796936945878295, phi_add: 0.08706340767794037, dphi_roll: 0.2911567096362271, dphi_yaw: 0.05248612388000135, dphi_add: 0.04306879934631133, bias: 0.1500765167190588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524711315741404, inter_leg: 1.1034339506261572, stance_knee: 0.9792851084861822, swing_knee: 1.0417446551654106, stance_ankle: 0.9987958194020826, swing_ankle: 0.977643025472381, hip_adduction: 1.0233084651802713}
    pd_gains:
      upper_body: {kp: 36.832329146696225, kd: 1.0311415016955967}
      inter_leg: {kp: 28.063628487288565, kd: 0.1996396997955882}
      stance_knee: {kp: 39.61925540577203, kd: 1.295479251421638}
      swing_knee: {kp: 2.6911767286594084, kd: 0.06798557889287389}
      stance_ankle: {kp: 34.47008192658633, kd: 0.4628545506612471}
      swing_ankle: {kp: 6.739243368849706, kd: 0.45090504436838097}
      hip_adduction: {kp: 15.587128659470622, kd: 1.0924486382452723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10984374268852702, phi_a_st: 0.08586972565266078, dphi_b: -0.16014609950509773, dphi_k_st: 0.043074856475763756, dphi_k_sw: 0.0664662798832506, dphi_a_st: -0.07824325338519957, bias: -0.2408838701110649}
      inter_leg: {phi_t_st: 0.14750759218469445, phi_il: 0.0607942109252984, phi_k_st: 0.016758386692277572, phi_k_sw: -0.05694650511222571, phi_a_st: -0.0017854937641359541, dphi_il: -0.2306514619385286, bias: 0.7073215942031559}
      stance_knee: {phi_k_st: -0.13874163767998132, dphi_k_st: 0.037467345179373494, bias: 0.1447639494944934}
      swing_knee: {phi_k_sw: 0.0468982198974283, dphi_k_sw: -0.09066422108117664, bias: -0.08374703789699221}
      stance_ankle: {phi_b: -0.046949568742813114, phi_k_st: -0.07520792983775478, phi_a_st: 0.16272307735620872, phi_a_sw: 0.11723037273880949, dphi_t_st: 0.03672981475200506, dphi_il: 0.0556700589972782, dphi_k_st: -0.1744889605722836, dphi_a_st: 0.01658482278158406, dphi_a_sw: 0.02368644877660535, bias: -0.39406640296074863}
      swing_ankle: {phi_a_sw: -0.040117753193333584, dphi_a_sw: 0.06153165170113431, bias: -0.03675456296364767}
      hip_adduction: {phi_a_st: -0.010938138637614428, dphi_a_st: 0.07971270460947537, phi_roll: -0.02564533465276607, phi_yaw: -0.08407040910130185, phi_add: 0.07161938208806987, dphi_roll: 0.297699967331307, dphi_yaw: 0.055744274885127496, dphi_add: 0.04559759777545707, bias: 0.15424981768635715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9693583655385268, inter_leg: 1.111425215448219, stance_knee: 0.9613533770923219, swing_knee: 1.0337748576555639, stance_ankle: 0.9877283295422971, swing_ankle: 0.9766368344972345, hip_adduction: 1.029846054367942}
    pd_gains:
      upper_body: {kp: 36.80506727276429, kd: 1.0560018023392002}
      inter_leg: {kp: 28.054798774893346, kd: 0.2425814772538283}
      stance_knee: {kp: 39.65022057494696, kd: 1.2862980745737904}
      swing_knee: {kp: 2.6979886677068157, kd: 0.07323044294239611}
      stance_ankle: {kp: 34.438114774258125, kd: 0.4681892665629594}
      swing_ankle: {kp: 6.721983596437236, kd: 0.4467332681225657}
      hip_adduction: {kp: 15.594436907648815, kd: 1.089604220268213}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11384587592996859, phi_a_st: 0.0799163809059326, dphi_b: -0.15605013443608234, dphi_k_st: 0.0877084787977688, dphi_k_sw: 0.07992180484792712, dphi_a_st: -0.11212446219104309, bias: -0.2394560750050859}
      inter_leg: {phi_t_st: 0.12038481728194221, phi_il: 0.01606844033042905, phi_k_st: 0.03527996187618686, phi_k_sw: -0.06060354759237538, phi_a_st: -0.03161960179435793, dphi_il: -0.2545773541475444, bias: 0.7003207023093287}
      stance_knee: {phi_k_st: -0.11405861916762963, dphi_k_st: 0.0426930083942702, bias: 0.11598380171607943}
      swing_knee: {phi_k_sw: 0.0968259789821788, dphi_k_sw: -0.08628035456797799, bias: -0.09696537430147494}
      stance_ankle: {phi_b: -0.03669520550616378, phi_k_st: -0.053482510214512335, phi_a_st: 0.18405042357421114, phi_a_sw: 0.14526644301541164, dphi_t_st: 0.010235834270688454, dphi_il: 0.05355187971126509, dphi_k_st: -0.1581346338448441, dphi_a_st: -0.0030124948964075308, dphi_a_sw: 0.0710795508320118, bias: -0.4323126526807243}
      swing_ankle: {phi_a_sw: -0.0553580852899342, dphi_a_sw: 0.07005171109468795, bias: -0.03759822931713257}
      hip_adduction: {phi_a_st: 0.004967392732261995, dphi_a_st: 0.061959917782300936, phi_roll: 0.0036255778526134586, phi_yaw: -0.10613716297240446, phi_add: 0.07344737348562078, dphi_roll: 0.2977476345660609, dphi_yaw: 0.0827613469951406, dphi_add: 0.043145965692549026, bias: 0.17096160479723185}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9303280688136231, inter_leg: 1.1255746345560975, stance_knee: 0.9778725514570765, swing_knee: 1.0277869721869533, stance_ankle: 0.9886177163208764, swing_ankle: 0.9593999297091511, hip_adduction: 1.0236911170535976}
    pd_gains:
      upper_body: {kp: 36.79023810908007, kd: 1.057760784450824}
      inter_leg: {kp: 28.040281993085994, kd: 0.21864031947325724}
      stance_knee: {kp: 39.60328928937069, kd: 1.2826146598386068}
      swing_knee: {kp: 2.70266947612637, kd: 0.06454363053479541}
      stance_ankle: {kp: 34.458744471378765, kd: 0.4685638788248163}
      swing_ankle: {kp: 6.727065926414634, kd: 0.4643856586843302}
      hip_adduction: {kp: 15.590124233812153, kd: 1.101633194457247}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09967831397998411, phi_a_st: 0.06264259029109341, dphi_b: -0.1443259256249511, dphi_k_st: 0.060686780113026716, dphi_k_sw: 0.0764541737336147, dphi_a_st: -0.07698394994457511, bias: -0.22809315445622247}
      inter_leg: {phi_t_st: 0.1335762076181804, phi_il: 0.060464232532530304, phi_k_st: 0.02328632181031446, phi_k_sw: -0.055481169388625025, phi_a_st: -0.027536434966634313, dphi_il: -0.2739089023592274, bias: 0.680012637684934}
      stance_knee: {phi_k_st: -0.10662790396033237, dphi_k_st: 0.03332336462859828, bias: 0.11734435167019851}
      swing_knee: {phi_k_sw: 0.09907059223803617, dphi_k_sw: -0.0978572433082027, bias: -0.10430109454211525}
      stance_ankle: {phi_b: -0.02122472993776095, phi_k_st: -0.051278213229028285, phi_a_st: 0.1671632633425527, phi_a_sw: 0.08048687733954889, dphi_t_st: 0.000813203976524954, dphi_il: 0.05403242135734985, dphi_k_st: -0.1716024675802049, dphi_a_st: -0.002466851003329683, dphi_a_sw: 0.006490393315752511, bias: -0.4269763432173483}
      swing_ankle: {phi_a_sw: -0.05220560490197528, dphi_a_sw: 0.06408077768572265, bias: -0.028562371919274875}
      hip_adduction: {phi_a_st: 0.07315834613748512, dphi_a_st: 0.07051625855547734, phi_roll: 0.02651011147332832, phi_yaw: -0.08786537588805388, phi_add: 0.08951732483618205, dphi_roll: 0.2977837498631959, dphi_yaw: 0.06113679854067716, dphi_add: 0.028268189025699324, bias: 0.17438045690485127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590847381426922, inter_leg: 1.111457747436377, stance_knee: 0.9655742779183837, swing_knee: 1.0595547535343928, stance_ankle: 0.9857754260950818, swing_ankle: 0.974084958443744, hip_adduction: 1.0218514622169734}
    pd_gains:
      upper_body: {kp: 36.83900933107728, kd: 1.051845152823992}
      inter_leg: {kp: 28.068973401028472, kd: 0.24818089213159786}
      stance_knee: {kp: 39.6370410438037, kd: 1.2803973100274366}
      swing_knee: {kp: 2.7247148789745927, kd: 0.05439475253169888}
      stance_ankle: {kp: 34.44212427374713, kd: 0.4790987954260329}
      swing_ankle: {kp: 6.723152887597297, kd: 0.44505075337856703}
      hip_adduction: {kp: 15.569388982676545, kd: 1.1036412969030682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10885539916043765, phi_a_st: 0.09060754819641213, dphi_b: -0.11347110252465334, dphi_k_st: 0.059428385332591364, dphi_k_sw: 0.09628343129957577, dphi_a_st: -0.08829091833545984, bias: -0.24169817764785378}
      inter_leg: {phi_t_st: 0.11027774104988221, phi_il: 0.0365978232591446, phi_k_st: 0.032297188944468216, phi_k_sw: -0.04404462971646762, phi_a_st: 0.0034736419076250627, dphi_il: -0.22562316345830724, bias: 0.6827574819459961}
      stance_knee: {phi_k_st: -0.13098952154732169, dphi_k_st: 0.050339993818345086, bias: 0.11785529184130948}
      swing_knee: {phi_k_sw: 0.09841089733853307, dphi_k_sw: -0.06752297229378229, bias: -0.08961486975099553}
      stance_ankle: {phi_b: -0.014178996757445005, phi_k_st: -0.0645318400295572, phi_a_st: 0.20850068303826988, phi_a_sw: 0.14689524914092117, dphi_t_st: 0.03944221600662259, dphi_il: 0.07055764834559075, dphi_k_st: -0.15657337967715879, dphi_a_st: 0.01952889058173706, dphi_a_sw: 0.04331894631793029, bias: -0.39516150767906033}
      swing_ankle: {phi_a_sw: -0.049526582931157574, dphi_a_sw: 0.04499346914538635, bias: -0.04855297361985555}
      hip_adduction: {phi_a_st: 0.06726901159939468, dphi_a_st: 0.1221117175855631, phi_roll: -0.0012176638808640214, phi_yaw: -0.06611773963960045, phi_add: 0.08170737872321956, dphi_roll: 0.29573416961105264, dphi_yaw: 0.05154432549883553, dphi_add: 0.04964358700239459, bias: 0.15809263186804004}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307921868513189, inter_leg: 1.1291927486212385, stance_knee: 0.9647957258606049, swing_knee: 0.9859408870696098, stance_ankle: 0.9931427857504685, swing_ankle: 0.9645755019291739, hip_adduction: 1.0724252189530767}
    pd_gains:
      upper_body: {kp: 36.826340272910194, kd: 1.0597967887681048}
      inter_leg: {kp: 28.06642660807165, kd: 0.21687210669519846}
      stance_knee: {kp: 39.64775333872291, kd: 1.2863895924464683}
      swing_knee: {kp: 2.710119589262844, kd: 0.05630003724063901}
      stance_ankle: {kp: 34.46032298673623, kd: 0.4538648721512653}
      swing_ankle: {kp: 6.708379001537694, kd: 0.4457788495638822}
      hip_adduction: {kp: 15.562026064843865, kd: 1.146406104049228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10770761237789143, phi_a_st: 0.06602525376430453, dphi_b: -0.17840397001932, dphi_k_st: 0.06584117960774678, dphi_k_sw: 0.059520386786182024, dphi_a_st: -0.07658782152719015, bias: -0.2346728908726518}
      inter_leg: {phi_t_st: 0.13629515675921952, phi_il: 0.0475517066544716, phi_k_st: 0.02018281266544713, phi_k_sw: -0.07358291252509551, phi_a_st: -0.016235547467859858, dphi_il: -0.26110050357770237, bias: 0.690752337778096}
      stance_knee: {phi_k_st: -0.16795905279350787, dphi_k_st: 0.0360636429886799, bias: 0.10420063089485834}
      swing_knee: {phi_k_sw: 0.07479705436157, dphi_k_sw: -0.07751385977292768, bias: -0.1206391295057197}
      stance_ankle: {phi_b: -0.030107201566559307, phi_k_st: -0.04518693446382539, phi_a_st: 0.16738308890812734, phi_a_sw: 0.0810466798871532, dphi_t_st: 0.01498231984843181, dphi_il: 0.05456661609554146, dphi_k_st: -0.1497409627977436, dphi_a_st: -0.01109180381906652, dphi_a_sw: 0.011648826323408214, bias: -0.4098455176688485}
      swing_ankle: {phi_a_sw: -0.05582358794418303, dphi_a_sw: -0.00454145607321388, bias: -0.04550034354150846}
      hip_adduction: {phi_a_st: 0.057057594812120534, dphi_a_st: 0.10773628775212903, phi_roll: 0.025343490736391916, phi_yaw: -0.08800297424039401, phi_add: 0.11036083910334966, dphi_roll: 0.2897708534983597, dphi_yaw: 0.052934069265306714, dphi_add: 0.02361310731099669, bias: 0.14993840386749938}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456217053118441, inter_leg: 1.1252212260280694, stance_knee: 1.0022609633335466, swing_knee: 1.029882774206652, stance_ankle: 0.9975343246217993, swing_ankle: 0.9828553719189833, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.83902792305093, kd: 1.0698373096789782}
      inter_leg: {kp: 28.08063172384987, kd: 0.18566365805369017}
      stance_knee: {kp: 39.636871431538104, kd: 1.2656874683541532}
      swing_knee: {kp: 2.6952972478838126, kd: 0.054617431289224125}
      stance_ankle: {kp: 34.436740642685216, kd: 0.45588765329378206}
      swing_ankle: {kp: 6.694241003188826, kd: 0.46884665629850203}
      hip_adduction: {kp: 15.586407258754733, kd: 1.0967718356936011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09687356758189875, phi_a_st: 0.07249854946043022, dphi_b: -0.11903942787554832, dphi_k_st: 0.090830870835262, dphi_k_sw: 0.07256603654908336, dphi_a_st: -0.0774646434983226, bias: -0.24476585410783505}
      inter_leg: {phi_t_st: 0.14940225469723994, phi_il: 0.053665534504569914, phi_k_st: 0.024375797980090107, phi_k_sw: -0.06457411611881018, phi_a_st: -0.009321687802664737, dphi_il: -0.24779846110079448, bias: 0.704527822693688}
      stance_knee: {phi_k_st: -0.11633183734922851, dphi_k_st: 0.044835155306094686, bias: 0.10929256347860443}
      swing_knee: {phi_k_sw: 0.08580600922561867, dphi_k_sw: -0.06783426520574035, bias: -0.09056779614335583}
      stance_ankle: {phi_b: -0.020286442829126942, phi_k_st: -0.056677403329637416, phi_a_st: 0.1654290662849289, phi_a_sw: 0.13969992294316386, dphi_t_st: 0.033355100759050446, dphi_il: 0.07410865341884386, dphi_k_st: -0.15366927035431488, dphi_a_st: 0.015758172146755546, dphi_a_sw: 0.045114170432848544, bias: -0.42544702985216026}
      swing_ankle: {phi_a_sw: -0.0481975361386156, dphi_a_sw: 0.041368224620681335, bias: -0.02921925914012077}
      hip_adduction: {phi_a_st: -0.008612274836788909, dphi_a_st: 0.07442572350395936, phi_roll: 0.021718663178672354, phi_yaw: -0.09523927790072259, phi_add: 0.06536681993795165, dphi_roll: 0.3018942065548402, dphi_yaw: 0.06302128148758722, dphi_add: 0.053056533943676584, bias: 0.1684541828306171}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9608105347824109, inter_leg: 1.1302385854455905, stance_knee: 0.9791588750565973, swing_knee: 1.0352970332247837, stance_ankle: 0.9772429768902018, swing_ankle: 0.9782123519627698, hip_adduction: 1.0264296381232565}
    pd_gains:
      upper_body: {kp: 36.79393335844065, kd: 1.0362267929318396}
      inter_leg: {kp: 28.06583083894254, kd: 0.2004578619461791}
      stance_knee: {kp: 39.62289047000767, kd: 1.2972449836325617}
      swing_knee: {kp: 2.689161035015054, kd: 0.07762250640244799}
      stance_ankle: {kp: 34.43307345276635, kd: 0.45394514416199205}
      swing_ankle: {kp: 6.744401344144551, kd: 0.44795976086478706}
      hip_adduction: {kp: 15.589241101356842, kd: 1.1182329454873117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10100322566834696, phi_a_st: 0.09399078944083017, dphi_b: -0.14301355833696902, dphi_k_st: 0.0498057149974684, dphi_k_sw: 0.10328691511912422, dphi_a_st: -0.07558740280451733, bias: -0.235426730096079}
      inter_leg: {phi_t_st: 0.1666486907639661, phi_il: 0.0489393206190108, phi_k_st: 0.04659830284564909, phi_k_sw: -0.044873188140690405, phi_a_st: -0.01839814445760265, dphi_il: -0.23587650484127257, bias: 0.7008021482011039}
      stance_knee: {phi_k_st: -0.15467090584673826, dphi_k_st: 0.02751747773544412, bias: 0.13034046357849802}
      swing_knee: {phi_k_sw: 0.07120602153778641, dphi_k_sw: -0.0765130260587985, bias: -0.08670604145843425}
      stance_ankle: {phi_b: -0.014579876110531804, phi_k_st: -0.06354262433118074, phi_a_st: 0.1813019541078151, phi_a_sw: 0.14584456107030985, dphi_t_st: 0.04219510473840772, dphi_il: 0.05620026794390296, dphi_k_st: -0.14920735997522133, dphi_a_st: 0.014628071842510972, dphi_a_sw: 0.04856898078685061, bias: -0.43897175157353835}
      swing_ankle: {phi_a_sw: -0.052975785781238925, dphi_a_sw: 0.01596487529485739, bias: -0.03619281536281292}
      hip_adduction: {phi_a_st: 0.05042696618530114, dphi_a_st: 0.06392214562740028, phi_roll: 0.02128975479819993, phi_yaw: -0.09419468814568406, phi_add: 0.085781533391805, dphi_roll: 0.3163458664106773, dphi_yaw: 0.05515723100533095, dphi_add: 0.045370763273583276, bias: 0.13786570985408061}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269872887403948, inter_leg: 1.1294428723075756, stance_knee: 0.9542155888690947, swing_knee: 0.9749511727766397, stance_ankle: 0.9851524809283021, swing_ankle: 1.001742431222649, hip_adduction: 1.0104210375609741}
    pd_gains:
      upper_body: {kp: 36.84157601148972, kd: 1.087399332269323}
      inter_leg: {kp: 28.094880555032983, kd: 0.21948113028811875}
      stance_knee: {kp: 39.6244812767247, kd: 1.2761896454175368}
      swing_knee: {kp: 2.7087471815638042, kd: 0.060903830591069956}
      stance_ankle: {kp: 34.44266239947022, kd: 0.4782480710402332}
      swing_ankle: {kp: 6.731265343935964, kd: 0.48750366374855697}
      hip_adduction: {kp: 15.548323495186876, kd: 1.0771985953849676}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09222366007002718, phi_a_st: 0.0726578728440157, dphi_b: -0.15069775627316193, dphi_k_st: 0.06383044928523109, dphi_k_sw: 0.08636232347342956, dphi_a_st: -0.0787500568267232, bias: -0.23813132335551127}
      inter_leg: {phi_t_st: 0.1017961733758236, phi_il: 0.06065343875029276, phi_k_st: 0.034222332761633986, phi_k_sw: -0.07298324819098939, phi_a_st: -0.005688183025272779, dphi_il: -0.21315053603874665, bias: 0.7206958094473908}
      stance_knee: {phi_k_st: -0.12327459617559795, dphi_k_st: 0.03195925685276172, bias: 0.12486333115475917}
      swing_knee: {phi_k_sw: 0.10338175524698708, dphi_k_sw: -0.05635945739739291, bias: -0.0843739302552033}
      stance_ankle: {phi_b: -0.0351805134572696, phi_k_st: -0.07652457467188929, phi_a_st: 0.21065596097409434, phi_a_sw: 0.12158376168970472, dphi_t_st: 0.03777004187458735, dphi_il: 0.0670356802040197, dphi_k_st: -0.1530276863062784, dphi_a_st: 0.024308357581886247, dphi_a_sw: 0.05272255489179667, bias: -0.4060793785168579}
      swing_ankle: {phi_a_sw: -0.04922591033174606, dphi_a_sw: 0.05896393208632265, bias: -0.03074857767845987}
      hip_adduction: {phi_a_st: 0.07425223884574952, dphi_a_st: 0.06567409566964885, phi_roll: -0.0011741988136856453, phi_yaw: -0.07290584859450458, phi_add: 0.08988598703166632, dphi_roll: 0.2655237726610783, dphi_yaw: 0.06098920104612124, dphi_add: 0.05416379834905822, bias: 0.15398294407853744}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388135285273815, inter_leg: 1.1617403657999317, stance_knee: 0.9832870154543996, swing_knee: 1.0412247399233787, stance_ankle: 0.9955817994645079, swing_ankle: 0.9760330676782567, hip_adduction: 1.0274345708217414}
    pd_gains:
      upper_body: {kp: 36.83124316183673, kd: 1.049022077817805}
      inter_leg: {kp: 28.04215531356781, kd: 0.24055194839188968}
      stance_knee: {kp: 39.615966404508086, kd: 1.2929720519664514}
      swing_knee: {kp: 2.7190705003767346, kd: 0.0634803414444079}
      stance_ankle: {kp: 34.469856991496876, kd: 0.4616385490541507}
      swing_ankle: {kp: 6.739818302413193, kd: 0.4405162034649761}
      hip_adduction: {kp: 15.583520080899156, kd: 1.092561642799601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1131855517392891, phi_a_st: 0.09317122391604128, dphi_b: -0.161118159079035, dphi_k_st: 0.06583876632452662, dphi_k_sw: 0.0734776026926253, dphi_a_st: -0.08718995489034403, bias: -0.24522074042383424}
      inter_leg: {phi_t_st: 0.15345082393981546, phi_il: 0.016288345662582044, phi_k_st: 0.020089900620334694, phi_k_sw: -0.05542199156901536, phi_a_st: -0.008739742431645117, dphi_il: -0.23854814475847788, bias: 0.6989429204353017}
      stance_knee: {phi_k_st: -0.14261311174709815, dphi_k_st: 0.05470749044666262, bias: 0.1467667135555696}
      swing_knee: {phi_k_sw: 0.06827413407737219, dphi_k_sw: -0.09070104896785976, bias: -0.07664284997459882}
      stance_ankle: {phi_b: -0.023333693817105143, phi_k_st: -0.06435057311682153, phi_a_st: 0.1617436372692521, phi_a_sw: 0.13409329703197984, dphi_t_st: 0.031303870232020733, dphi_il: 0.0778746147624891, dphi_k_st: -0.16798596035189786, dphi_a_st: 0.001434742866966344, dphi_a_sw: 0.019653140647344282, bias: -0.4121734215921525}
      swing_ankle: {phi_a_sw: -0.03935462816751274, dphi_a_sw: 0.06404891764192211, bias: -0.0350212681566476}
      hip_adduction: {phi_a_st: -0.006392178645282784, dphi_a_st: 0.08640734331673246, phi_roll: -0.029502592641744887, phi_yaw: -0.0958306981080034, phi_add: 0.05473343740226351, dphi_roll: 0.31975001941311415, dphi_yaw: 0.08043204661745301, dphi_add: 0.05529780870708442, bias: 0.15094931594535488}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9588095923121549, inter_leg: 1.143183978873495, stance_knee: 0.9420737611612281, swing_knee: 1.038963893336894, stance_ankle: 0.9934857328931593, swing_ankle: 0.972417213227568, hip_adduction: 0.9868547227729089}
    pd_gains:
      upper_body: {kp: 36.85008370798877, kd: 1.0570303787702406}
      inter_leg: {kp: 28.032930387092033, kd: 0.23604266973038066}
      stance_knee: {kp: 39.61893851516513, kd: 1.2878312907322347}
      swing_knee: {kp: 2.7078806445120827, kd: 0.06860461317832824}
      stance_ankle: {kp: 34.48514136068228, kd: 0.4773052819190121}
      swing_ankle: {kp: 6.717931858640274, kd: 0.45594867219081453}
      hip_adduction: {kp: 15.594236260696785, kd: 1.1070093892388573}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11919025778647827, phi_a_st: 0.07292786495245265, dphi_b: -0.14713823089858438, dphi_k_st: 0.05063940747776504, dphi_k_sw: 0.08065539716393214, dphi_a_st: -0.08001638592178605, bias: -0.22248266938568262}
      inter_leg: {phi_t_st: 0.12113921842268759, phi_il: 0.0709700055122026, phi_k_st: 0.03585195730326634, phi_k_sw: -0.06251971340878157, phi_a_st: 0.007681242266879673, dphi_il: -0.2429803739926512, bias: 0.679279436014181}
      stance_knee: {phi_k_st: -0.12391232466479735, dphi_k_st: 0.03455374803914168, bias: 0.10976750048059054}
      swing_knee: {phi_k_sw: 0.1135434593468528, dphi_k_sw: -0.09555555977855151, bias: -0.09134609653281679}
      stance_ankle: {phi_b: -0.029522347317583394, phi_k_st: -0.07734918305730708, phi_a_st: 0.16480999137729965, phi_a_sw: 0.09480851091992273, dphi_t_st: 0.02586774520282835, dphi_il: 0.05228198397774735, dphi_k_st: -0.1610140149942794, dphi_a_st: 0.00204674106514577, dphi_a_sw: 0.044876243985846845, bias: -0.4052555417001773}
      swing_ankle: {phi_a_sw: -0.0490693003951432, dphi_a_sw: 0.047432394846950464, bias: -0.01946835592140077}
      hip_adduction: {phi_a_st: 0.0028661038966807228, dphi_a_st: 0.07348142018772726, phi_roll: 0.01840171292717945, phi_yaw: -0.0775653828824435, phi_add: 0.0541895899034573, dphi_roll: 0.25503460220307855, dphi_yaw: 0.05759187364579984, dphi_add: 0.015977576240151368, bias: 0.15498960015313504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9663141926143728, inter_leg: 1.1105232064718493, stance_knee: 0.9884711368226657, swing_knee: 1.0522284397522081, stance_ankle: 0.9837862166509357, swing_ankle: 0.974587064233298, hip_adduction: 1.0047424837045582}
    pd_gains:
      upper_body: {kp: 36.847567797394895, kd: 1.0615525229827618}
      inter_leg: {kp: 28.047769634708153, kd: 0.24149741465241598}
      stance_knee: {kp: 39.60962767840196, kd: 1.2823690812437203}
      swing_knee: {kp: 2.687494667821454, kd: 0.0858521586976323}
      stance_ankle: {kp: 34.44668335710367, kd: 0.4544979837747451}
      swing_ankle: {kp: 6.723804393239647, kd: 0.466585459229147}
      hip_adduction: {kp: 15.562261535778463, kd: 1.1018308852305347}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11255617916744497, phi_a_st: 0.0913180293431247, dphi_b: -0.1393901424274917, dphi_k_st: 0.0826435772485573, dphi_k_sw: 0.07796027639939664, dphi_a_st: -0.07096541958018465, bias: -0.2336200878332695}
      inter_leg: {phi_t_st: 0.13525542575894123, phi_il: 0.07767499501696931, phi_k_st: 0.0384104943832967, phi_k_sw: -0.03545355791187513, phi_a_st: -0.004631268523046979, dphi_il: -0.24871859743337554, bias: 0.6672234879784212}
      stance_knee: {phi_k_st: -0.12838475639603594, dphi_k_st: 0.02680718684072406, bias: 0.15016367071475895}
      swing_knee: {phi_k_sw: 0.09211963896629896, dphi_k_sw: -0.057016297846670186, bias: -0.09629317748876598}
      stance_ankle: {phi_b: -0.013996720065873082, phi_k_st: -0.057588741773482596, phi_a_st: 0.15532337587067294, phi_a_sw: 0.1398892738762357, dphi_t_st: 0.009951810289521332, dphi_il: 0.0267973744524984, dphi_k_st: -0.1557330119385574, dphi_a_st: 0.019838024281994934, dphi_a_sw: 0.04862793213739923, bias: -0.4152571012041069}
      swing_ankle: {phi_a_sw: -0.05194947884854643, dphi_a_sw: 0.014827852847780234, bias: -0.03726163870240955}
      hip_adduction: {phi_a_st: 0.06255986907263224, dphi_a_st: 0.052039008173037554, phi_roll: -0.01785448336933988, phi_yaw: -0.057509978192506944, phi_add: 0.07201160157031213, dphi_roll: 0.2638114520387223, dphi_yaw: 0.0517479954419479, dphi_add: 0.022992526171090235, bias: 0.15404824531325595}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372409964072532, inter_leg: 1.169541153332161, stance_knee: 0.983824442365138, swing_knee: 1.0439477606432777, stance_ankle: 1.0054530855757349, swing_ankle: 0.9826105832462299, hip_adduction: 1.0177506801932472}
    pd_gains:
      upper_body: {kp: 36.83692604949398, kd: 1.0446180193382981}
      inter_leg: {kp: 28.05921366447089, kd: 0.23002350883229397}
      stance_knee: {kp: 39.607380212968344, kd: 1.2883303828472912}
      swing_knee: {kp: 2.710638019981003, kd: 0.0578619484146665}
      stance_ankle: {kp: 34.457857956013754, kd: 0.4591735097094834}
      swing_ankle: {kp: 6.74464417512932, kd: 0.4377657321012268}
      hip_adduction: {kp: 15.587720166336947, kd: 1.1031636481600142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10715724701990029, phi_a_st: 0.09364621063787819, dphi_b: -0.16422651950006786, dphi_k_st: 0.058319666850440634, dphi_k_sw: 0.08201282836826401, dphi_a_st: -0.08890897811167697, bias: -0.24529940779054354}
      inter_leg: {phi_t_st: 0.1425996799969309, phi_il: 0.02026892884659465, phi_k_st: 0.00812962764690465, phi_k_sw: -0.06387579810947128, phi_a_st: 0.0026937262548195713, dphi_il: -0.2324822250733183, bias: 0.7147494561457881}
      stance_knee: {phi_k_st: -0.13643144270442004, dphi_k_st: 0.044463853647801255, bias: 0.14470449620310935}
      swing_knee: {phi_k_sw: 0.06904773763752328, dphi_k_sw: -0.09276328055567777, bias: -0.07915430081231975}
      stance_ankle: {phi_b: -0.021190144624389527, phi_k_st: -0.0644055917441034, phi_a_st: 0.16775877020393176, phi_a_sw: 0.13374043767972135, dphi_t_st: 0.03942268949322566, dphi_il: 0.08423464391232713, dphi_k_st: -0.17492399222414148, dphi_a_st: 0.003554393158032004, dphi_a_sw: 0.01721192036058328, bias: -0.4263247722528914}
      swing_ankle: {phi_a_sw: -0.03808875496777568, dphi_a_sw: 0.061174097970425674, bias: -0.03852580545757153}
      hip_adduction: {phi_a_st: 0.002725697906929392, dphi_a_st: 0.07845108580155616, phi_roll: -0.021820428703919495, phi_yaw: -0.0988757692609554, phi_add: 0.05533013427838448, dphi_roll: 0.31899448592448343, dphi_yaw: 0.07797544376441083, dphi_add: 0.04736210947353478, bias: 0.16612543935658303}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304497344425201, inter_leg: 1.129600058502897, stance_knee: 1.0005839826510372, swing_knee: 1.0437454615329882, stance_ankle: 0.975309723271484, swing_ankle: 0.9757215118074808, hip_adduction: 1.0271916000983743}
    pd_gains:
      upper_body: {kp: 36.777860207046075, kd: 1.0716156634634013}
      inter_leg: {kp: 28.076465789272607, kd: 0.23373733302837912}
      stance_knee: {kp: 39.63201880568953, kd: 1.284860326897992}
      swing_knee: {kp: 2.72978371823201, kd: 0.053132430508208414}
      stance_ankle: {kp: 34.47268158812612, kd: 0.4562813036178487}
      swing_ankle: {kp: 6.747328048597866, kd: 0.4384801095844635}
      hip_adduction: {kp: 15.526779340821193, kd: 1.1036035455187383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10157688391033586, phi_a_st: 0.0771716805046538, dphi_b: -0.1458893198590909, dphi_k_st: 0.07325882412339262, dphi_k_sw: 0.09329661794749385, dphi_a_st: -0.0907845581173108, bias: -0.2456446774679457}
      inter_leg: {phi_t_st: 0.13844732292381567, phi_il: 0.06342364198640724, phi_k_st: 0.04078356079855103, phi_k_sw: -0.07561323369268504, phi_a_st: -0.009551341216914958, dphi_il: -0.2294454556092412, bias: 0.7146505476777519}
      stance_knee: {phi_k_st: -0.13189925393047, dphi_k_st: 0.026247427568915127, bias: 0.12155969602273621}
      swing_knee: {phi_k_sw: 0.09603094351511564, dphi_k_sw: -0.05652565412800278, bias: -0.1004652471626867}
      stance_ankle: {phi_b: -0.03431234251915656, phi_k_st: -0.07291608017830911, phi_a_st: 0.17462809186126912, phi_a_sw: 0.14035840394007185, dphi_t_st: 0.04356196920809885, dphi_il: 0.07938225494882936, dphi_k_st: -0.1346081593550321, dphi_a_st: 0.025909360974422067, dphi_a_sw: 0.01460629532422244, bias: -0.4024768435786876}
      swing_ankle: {phi_a_sw: -0.04444222479767766, dphi_a_sw: 0.040336762380384715, bias: -0.04015960973830389}
      hip_adduction: {phi_a_st: 0.07753698841487991, dphi_a_st: 0.07528213148683217, phi_roll: 0.012276738001899103, phi_yaw: -0.1182143816677277, phi_add: 0.08252494259879621, dphi_roll: 0.29143531813859175, dphi_yaw: 0.0558638870682156, dphi_add: 0.05159552058613309, bias: 0.14723519965508125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442855510570746, inter_leg: 1.1106015829435527, stance_knee: 0.9951241542886218, swing_knee: 1.0544410974027065, stance_ankle: 0.9899101347997766, swing_ankle: 0.9610381289975717, hip_adduction: 1.027458794882824}
    pd_gains:
      upper_body: {kp: 36.79458971422513, kd: 1.0520972101810848}
      inter_leg: {kp: 28.065463192940253, kd: 0.1766827077920182}
      stance_knee: {kp: 39.640456569867126, kd: 1.2654095354665431}
      swing_knee: {kp: 2.676040975388038, kd: 0.0917401976531787}
      stance_ankle: {kp: 34.43668560032567, kd: 0.45378434555656993}
      swing_ankle: {kp: 6.696472065309749, kd: 0.44248020730758336}
      hip_adduction: {kp: 15.584541909602297, kd: 1.0947567172914776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10237518553219105, phi_a_st: 0.10866216978819597, dphi_b: -0.12285467209627768, dphi_k_st: 0.08769489117735609, dphi_k_sw: 0.09750313319106256, dphi_a_st: -0.08735734474589464, bias: -0.2406773572349002}
      inter_leg: {phi_t_st: 0.15522187684361233, phi_il: 0.04865810350434992, phi_k_st: 0.017676615092424495, phi_k_sw: -0.0655312724729514, phi_a_st: -0.02143719438742875, dphi_il: -0.235157716258617, bias: 0.6835011268709482}
      stance_knee: {phi_k_st: -0.11266939855495475, dphi_k_st: 0.03261261708282954, bias: 0.13130504373352062}
      swing_knee: {phi_k_sw: 0.1198895343419948, dphi_k_sw: -0.09360459584196897, bias: -0.09237076013855401}
      stance_ankle: {phi_b: -0.01150549482754488, phi_k_st: -0.06603312656069692, phi_a_st: 0.17372824273456197, phi_a_sw: 0.13654510819581664, dphi_t_st: 0.033395240244634465, dphi_il: 0.05713452960355751, dphi_k_st: -0.15390965157976366, dphi_a_st: 0.010378506493210161, dphi_a_sw: 0.04216506160546044, bias: -0.4153688718019482}
      swing_ankle: {phi_a_sw: -0.0555929034012912, dphi_a_sw: 0.009165030334349584, bias: -0.02563764893746759}
      hip_adduction: {phi_a_st: 0.05960463227534644, dphi_a_st: 0.0645641123231733, phi_roll: -0.033475720215896426, phi_yaw: -0.06925518358278344, phi_add: 0.06418416575397745, dphi_roll: 0.3023428205949601, dphi_yaw: 0.050450423734451216, dphi_add: 0.04635001652470526, bias: 0.145640075482912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396538320586987, inter_leg: 1.1187400496142965, stance_knee: 0.9987440978103528, swing_knee: 1.0464308228232073, stance_ankle: 0.9975343246217993, swing_ankle: 0.9813095328107702, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.8205693050577, kd: 1.0698373096789782}
      inter_leg: {kp: 28.07441516389779, kd: 0.22336768625424225}
      stance_knee: {kp: 39.63420528764956, kd: 1.2788196358838493}
      swing_knee: {kp: 2.7239827293738794, kd: 0.054617431289224125}
      stance_ankle: {kp: 34.46856730939568, kd: 0.45588765329378206}
      swing_ankle: {kp: 6.737512523491313, kd: 0.46485141910098804}
      hip_adduction: {kp: 15.571721941048144, kd: 1.0946592958481314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10997372216664805, phi_a_st: 0.055630513317852966, dphi_b: -0.1496313148422445, dphi_k_st: 0.05369963923524331, dphi_k_sw: 0.0981332351094487, dphi_a_st: -0.06826843811563206, bias: -0.2352723473691409}
      inter_leg: {phi_t_st: 0.12605452422316024, phi_il: 0.021046567383272374, phi_k_st: 0.02981146532468245, phi_k_sw: -0.035312116340028024, phi_a_st: -0.020156652563633564, dphi_il: -0.23835999998215296, bias: 0.714677354454707}
      stance_knee: {phi_k_st: -0.13462523255416894, dphi_k_st: 0.044835155306094686, bias: 0.10929256347860443}
      swing_knee: {phi_k_sw: 0.08557649287517274, dphi_k_sw: -0.08575270042996126, bias: -0.07435994734292382}
      stance_ankle: {phi_b: -0.009299522041163097, phi_k_st: -0.06849332911304185, phi_a_st: 0.16937174752787187, phi_a_sw: 0.14276341532279058, dphi_t_st: 0.0054264672347461955, dphi_il: 0.04988168573714248, dphi_k_st: -0.15366927035431488, dphi_a_st: 0.016678885689093807, dphi_a_sw: 0.022270721988148168, bias: -0.41875241119714807}
      swing_ankle: {phi_a_sw: -0.0481975361386156, dphi_a_sw: 0.041368224620681335, bias: -0.01483809788557729}
      hip_adduction: {phi_a_st: 0.06801671997813365, dphi_a_st: 0.09481597066174945, phi_roll: 0.016942634270589667, phi_yaw: -0.0784120872477285, phi_add: 0.06242048506231808, dphi_roll: 0.3044302851754073, dphi_yaw: 0.06302128148758722, dphi_add: 0.053056533943676584, bias: 0.1632377544575669}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9677069918927776, inter_leg: 1.1158667413595535, stance_knee: 0.961695920242709, swing_knee: 1.069960353613404, stance_ankle: 0.9864744806102882, swing_ankle: 0.9809191354601527, hip_adduction: 1.0172623289936396}
    pd_gains:
      upper_body: {kp: 36.78865237659393, kd: 1.062238066703859}
      inter_leg: {kp: 28.073854460872898, kd: 0.18523730736604113}
      stance_knee: {kp: 39.64809333572389, kd: 1.2885052146624032}
      swing_knee: {kp: 2.684969080237334, kd: 0.09282877861507627}
      stance_ankle: {kp: 34.452347780240906, kd: 0.4621486918427541}
      swing_ankle: {kp: 6.724952249606379, kd: 0.4714978487654568}
      hip_adduction: {kp: 15.58160356595927, kd: 1.084672297715254}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11243942091299729, phi_a_st: 0.09219281972950379, dphi_b: -0.14392353535477917, dphi_k_st: 0.10887665615908186, dphi_k_sw: 0.08234096449907434, dphi_a_st: -0.09937863855092337, bias: -0.2467811738657833}
      inter_leg: {phi_t_st: 0.12699668838329264, phi_il: 0.07990314858367696, phi_k_st: 0.03074807822486945, phi_k_sw: -0.023042818303911652, phi_a_st: -0.004257017930854109, dphi_il: -0.240785006199691, bias: 0.6890322726262958}
      stance_knee: {phi_k_st: -0.11316823745740558, dphi_k_st: 0.0350557453375758, bias: 0.146862066674559}
      swing_knee: {phi_k_sw: 0.09658985461885551, dphi_k_sw: -0.05313839934628278, bias: -0.10898467321980178}
      stance_ankle: {phi_b: -0.028350069141881193, phi_k_st: -0.05462828542399312, phi_a_st: 0.1445986138497286, phi_a_sw: 0.13830123042580744, dphi_t_st: 0.01711574889059008, dphi_il: 0.04035202025175519, dphi_k_st: -0.15021097562490254, dphi_a_st: 0.01804705536588211, dphi_a_sw: 0.04579517251883158, bias: -0.42241044678795847}
      swing_ankle: {phi_a_sw: -0.04753651707549331, dphi_a_sw: 0.017377618224818103, bias: -0.04906303596011673}
      hip_adduction: {phi_a_st: 0.06924454241975204, dphi_a_st: 0.07715183313097455, phi_roll: -0.028731832787388834, phi_yaw: -0.10121791345548661, phi_add: 0.06128936200914645, dphi_roll: 0.300817984982642, dphi_yaw: 0.09150023870343786, dphi_add: 0.03434449162578612, bias: 0.15278662911876045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9453752167890489, inter_leg: 1.114082148455803, stance_knee: 0.940415084013562, swing_knee: 1.036585201580905, stance_ankle: 0.9922716817299256, swing_ankle: 0.9725018871571658, hip_adduction: 1.0179428856074078}
    pd_gains:
      upper_body: {kp: 36.849192974449, kd: 1.058988491951682}
      inter_leg: {kp: 28.026095332610026, kd: 0.2459656405757231}
      stance_knee: {kp: 39.62195464990085, kd: 1.2714839888046179}
      swing_knee: {kp: 2.717875142995591, kd: 0.06607165870273382}
      stance_ankle: {kp: 34.41499752953899, kd: 0.4381610215446887}
      swing_ankle: {kp: 6.723363201417339, kd: 0.45386852723202803}
      hip_adduction: {kp: 15.559622365056962, kd: 1.1407859204593567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12572398535800575, phi_a_st: 0.08435175211917391, dphi_b: -0.1491000608134372, dphi_k_st: 0.09333468946158015, dphi_k_sw: 0.07145630097914965, dphi_a_st: -0.05484104952896117, bias: -0.22456381150133659}
      inter_leg: {phi_t_st: 0.12451849739196375, phi_il: 0.028620125828823846, phi_k_st: 0.04384137796804213, phi_k_sw: -0.06168493737665228, phi_a_st: -0.016707844328587886, dphi_il: -0.23676224549334055, bias: 0.6723603124980968}
      stance_knee: {phi_k_st: -0.12145413725711443, dphi_k_st: 0.020391072170648044, bias: 0.10718292031521631}
      swing_knee: {phi_k_sw: 0.11406220849223793, dphi_k_sw: -0.06975902276858494, bias: -0.08540762320006984}
      stance_ankle: {phi_b: -0.025539008448333886, phi_k_st: -0.05230287700682704, phi_a_st: 0.18098975278227614, phi_a_sw: 0.09388352003300039, dphi_t_st: 0.02379442950605734, dphi_il: 0.05608439261202108, dphi_k_st: -0.16053883132670876, dphi_a_st: 0.005285299965847966, dphi_a_sw: 0.05568033286217741, bias: -0.4222686127683337}
      swing_ankle: {phi_a_sw: -0.047059774269802145, dphi_a_sw: 0.04579291539071284, bias: -0.0378143403651383}
      hip_adduction: {phi_a_st: 0.006381947803217339, dphi_a_st: 0.08334092211516561, phi_roll: 0.023373814549437148, phi_yaw: -0.06790286255320283, phi_add: 0.049917067092058565, dphi_roll: 0.2894632322130914, dphi_yaw: 0.04713284538193455, dphi_add: 0.019608563805632414, bias: 0.16524266441998692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9402428573588403, inter_leg: 1.1098123874092922, stance_knee: 0.9381456257291164, swing_knee: 1.039756196779783, stance_ankle: 0.9924083710755279, swing_ankle: 0.9687549314634932, hip_adduction: 0.9897710744568459}
    pd_gains:
      upper_body: {kp: 36.84884422142716, kd: 1.0543628037479178}
      inter_leg: {kp: 28.032538448199357, kd: 0.24268817913503807}
      stance_knee: {kp: 39.63942572765294, kd: 1.2817203013151748}
      swing_knee: {kp: 2.7165989983317007, kd: 0.05945899632404278}
      stance_ankle: {kp: 34.48178522291378, kd: 0.47191434215641925}
      swing_ankle: {kp: 6.712918797429148, kd: 0.4505914230799735}
      hip_adduction: {kp: 15.571380470429022, kd: 1.1487840810798688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11518515787687483, phi_a_st: 0.09740727340221117, dphi_b: -0.14228921600999467, dphi_k_st: 0.05296261790875704, dphi_k_sw: 0.08581042869248366, dphi_a_st: -0.05875220104059796, bias: -0.22891521761748554}
      inter_leg: {phi_t_st: 0.12119681027268603, phi_il: 0.05122526081310906, phi_k_st: 0.04208011696539182, phi_k_sw: -0.0681077906374276, phi_a_st: -0.015598641689968957, dphi_il: -0.23990850501592673, bias: 0.6712684375749457}
      stance_knee: {phi_k_st: -0.11896935140001469, dphi_k_st: 0.032094599707317435, bias: 0.10918324536189021}
      swing_knee: {phi_k_sw: 0.10907886353962819, dphi_k_sw: -0.09443167553597454, bias: -0.08595355648673936}
      stance_ankle: {phi_b: -0.034445491474267474, phi_k_st: -0.07228400942364575, phi_a_st: 0.18478117526092835, phi_a_sw: 0.0945519576386554, dphi_t_st: 0.03860964249862517, dphi_il: 0.05001566070371597, dphi_k_st: -0.15242371527483214, dphi_a_st: 0.001241983258931966, dphi_a_sw: 0.05773535376337402, bias: -0.4202215918331973}
      swing_ankle: {phi_a_sw: -0.05362553668611158, dphi_a_sw: 0.04188732042787581, bias: -0.025064538071934598}
      hip_adduction: {phi_a_st: 0.005229751058816757, dphi_a_st: 0.07750647539525164, phi_roll: 0.033132231292367836, phi_yaw: -0.11031986543419117, phi_add: 0.05487169980549124, dphi_roll: 0.29654271745237365, dphi_yaw: 0.042590538153745264, dphi_add: 0.019166744265221154, bias: 0.16640439474910987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375300714124938, inter_leg: 1.128903808790949, stance_knee: 0.9596975603613097, swing_knee: 1.040255432652077, stance_ankle: 0.9631354590416539, swing_ankle: 0.9817772029004119, hip_adduction: 1.017152216054941}
    pd_gains:
      upper_body: {kp: 36.819689770251074, kd: 1.0562829135975662}
      inter_leg: {kp: 28.056990830868248, kd: 0.20932187226539867}
      stance_knee: {kp: 39.642897424063605, kd: 1.302017280706782}
      swing_knee: {kp: 2.6961572227564656, kd: 0.07062064547373006}
      stance_ankle: {kp: 34.43712650012265, kd: 0.47367633142232846}
      swing_ankle: {kp: 6.716512473571596, kd: 0.4479348449934725}
      hip_adduction: {kp: 15.569527485928617, kd: 1.127517991344557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12031262844782104, phi_a_st: 0.06005806838965159, dphi_b: -0.12069440158862506, dphi_k_st: 0.05366052546055865, dphi_k_sw: 0.1015279773376754, dphi_a_st: -0.06650812756724278, bias: -0.23151270373523133}
      inter_leg: {phi_t_st: 0.1241149226747665, phi_il: 0.008061929433268696, phi_k_st: 0.013662345540137295, phi_k_sw: -0.039429461886488465, phi_a_st: -0.017052020594613342, dphi_il: -0.24655408458075578, bias: 0.7037312022335787}
      stance_knee: {phi_k_st: -0.16893948686276675, dphi_k_st: 0.049528750716384816, bias: 0.14616892226842237}
      swing_knee: {phi_k_sw: 0.06877883265718428, dphi_k_sw: -0.08100373782563236, bias: -0.07354622571858697}
      stance_ankle: {phi_b: -0.0070401759244353625, phi_k_st: -0.07066164732664833, phi_a_st: 0.21373176631656293, phi_a_sw: 0.13560918894715185, dphi_t_st: 0.023142845415774903, dphi_il: 0.04908643837873721, dphi_k_st: -0.1817440188336989, dphi_a_st: 0.0057038288012896685, dphi_a_sw: 0.05726955962992112, bias: -0.3988349914647351}
      swing_ankle: {phi_a_sw: -0.036416315237590216, dphi_a_sw: 0.031064395047996612, bias: -0.022908893859800557}
      hip_adduction: {phi_a_st: 0.08952345432747903, dphi_a_st: 0.09468239737607566, phi_roll: 0.018419888754570783, phi_yaw: -0.08136700507963174, phi_add: 0.057451772203738496, dphi_roll: 0.29973238513837475, dphi_yaw: 0.05161912471643802, dphi_add: 0.006669621945922535, bias: 0.16305944228666097}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9690205874891341, inter_leg: 1.1174475313344525, stance_knee: 0.9896711736774725, swing_knee: 1.0583281363580546, stance_ankle: 0.9882788150235038, swing_ankle: 0.971163626930105, hip_adduction: 1.0113513723588712}
    pd_gains:
      upper_body: {kp: 36.850842331971926, kd: 1.0549006164361154}
      inter_leg: {kp: 28.05280925941946, kd: 0.23560917928102515}
      stance_knee: {kp: 39.60254136112389, kd: 1.281199931075055}
      swing_knee: {kp: 2.685699173214224, kd: 0.08483761658756493}
      stance_ankle: {kp: 34.462493838084704, kd: 0.46331238508858263}
      swing_ankle: {kp: 6.726491206925629, kd: 0.4669236116454181}
      hip_adduction: {kp: 15.547758929831847, kd: 1.1003339989898313}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1135398500979044, phi_a_st: 0.08697679609141076, dphi_b: -0.13639124908496622, dphi_k_st: 0.09730977402619359, dphi_k_sw: 0.07100826342273542, dphi_a_st: -0.06437157289670305, bias: -0.2364924309346753}
      inter_leg: {phi_t_st: 0.13000193897705395, phi_il: 0.07980818057079668, phi_k_st: 0.032964117420575006, phi_k_sw: -0.028318186680141015, phi_a_st: -0.016619991990773582, dphi_il: -0.23843594108362648, bias: 0.6763020047657792}
      stance_knee: {phi_k_st: -0.1311316932533233, dphi_k_st: 0.021029100878149347, bias: 0.1518959932723197}
      swing_knee: {phi_k_sw: 0.1011258483689029, dphi_k_sw: -0.0558923037014105, bias: -0.09546908136280977}
      stance_ankle: {phi_b: -0.019308915623384562, phi_k_st: -0.05480140872476534, phi_a_st: 0.170085119504944, phi_a_sw: 0.13648022291490366, dphi_t_st: 0.009611916259759726, dphi_il: 0.03663997800963283, dphi_k_st: -0.1527718867410187, dphi_a_st: 0.009267103742494585, dphi_a_sw: 0.050149584545784394, bias: -0.4171333743126668}
      swing_ankle: {phi_a_sw: -0.05083740789921961, dphi_a_sw: 0.021665811164454978, bias: -0.04014548247127928}
      hip_adduction: {phi_a_st: 0.06690707558670353, dphi_a_st: 0.059317352331763405, phi_roll: -0.023127639430620642, phi_yaw: -0.07506453853730644, phi_add: 0.07252859714108022, dphi_roll: 0.2610554721340759, dphi_yaw: 0.04435113262061222, dphi_add: 0.03273908916574283, bias: 0.1492105652415539}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9469259704585039, inter_leg: 1.106087134495037, stance_knee: 0.9678748993550679, swing_knee: 1.040462592123541, stance_ankle: 0.9881753635983814, swing_ankle: 0.9746755651672292, hip_adduction: 1.0199824119805083}
    pd_gains:
      upper_body: {kp: 36.84330974911043, kd: 1.0370413552501738}
      inter_leg: {kp: 28.069712464112726, kd: 0.19564616102636043}
      stance_knee: {kp: 39.62281646579369, kd: 1.2583209170550205}
      swing_knee: {kp: 2.7103136963671575, kd: 0.051149150785840834}
      stance_ankle: {kp: 34.45263923036398, kd: 0.4680773838035388}
      swing_ankle: {kp: 6.705718412277623, kd: 0.44406229429992045}
      hip_adduction: {kp: 15.575477993078447, kd: 1.0960013129635227}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10848444556680623, phi_a_st: 0.08180239561181883, dphi_b: -0.14411355099857143, dphi_k_st: 0.05420377977909332, dphi_k_sw: 0.05594926312744348, dphi_a_st: -0.06549228999345295, bias: -0.22718108472309798}
      inter_leg: {phi_t_st: 0.11749417405257509, phi_il: 0.03517211477474384, phi_k_st: 0.029909851938303887, phi_k_sw: -0.036993683077368215, phi_a_st: 0.015288735101515091, dphi_il: -0.23644960098643045, bias: 0.7007667117472538}
      stance_knee: {phi_k_st: -0.1306799459164273, dphi_k_st: 0.04484001466568263, bias: 0.11752707939491439}
      swing_knee: {phi_k_sw: 0.09864599285280204, dphi_k_sw: -0.08059754798628826, bias: -0.08101579775242146}
      stance_ankle: {phi_b: -0.03726675185691169, phi_k_st: -0.05663650167204442, phi_a_st: 0.18013460091868225, phi_a_sw: 0.1453163864765866, dphi_t_st: 0.01925549932829881, dphi_il: 0.06518586677167004, dphi_k_st: -0.15515606808293558, dphi_a_st: 0.01694764250601051, dphi_a_sw: 0.049200189101388764, bias: -0.40679106999275744}
      swing_ankle: {phi_a_sw: -0.05070315732228364, dphi_a_sw: 0.0444182170164816, bias: -0.05541367673052046}
      hip_adduction: {phi_a_st: 0.08345147370817693, dphi_a_st: 0.09605973046087712, phi_roll: 0.006896835756717961, phi_yaw: -0.08050409869148512, phi_add: 0.07474099705514278, dphi_roll: 0.3039057312545311, dphi_yaw: 0.047351258693651775, dphi_add: 0.043651885827224714, bias: 0.1640192655586394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94105163889656, inter_leg: 1.1293557661203155, stance_knee: 0.9753457101458939, swing_knee: 1.058129002703537, stance_ankle: 0.9664474447761091, swing_ankle: 0.9701877591408384, hip_adduction: 1.0145451291453755}
    pd_gains:
      upper_body: {kp: 36.81801004342669, kd: 1.0419076334194577}
      inter_leg: {kp: 28.07418823121127, kd: 0.2262453511443102}
      stance_knee: {kp: 39.64332477183903, kd: 1.2955276332554215}
      swing_knee: {kp: 2.704156382500099, kd: 0.039185468304275356}
      stance_ankle: {kp: 34.43315802048452, kd: 0.4583150934334484}
      swing_ankle: {kp: 6.708391529325213, kd: 0.4546096534266461}
      hip_adduction: {kp: 15.55851403334947, kd: 1.1428114301980357}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10253094121063011, phi_a_st: 0.095622248604925, dphi_b: -0.17827363887949677, dphi_k_st: 0.06308746532513049, dphi_k_sw: 0.06458111271407556, dphi_a_st: -0.07034975117894866, bias: -0.22318285568733703}
      inter_leg: {phi_t_st: 0.12476540824635755, phi_il: 0.06382358796556703, phi_k_st: 0.028587863059438907, phi_k_sw: -0.06017681229454884, phi_a_st: -0.006763981563968597, dphi_il: -0.25944867560524415, bias: 0.7014405447148786}
      stance_knee: {phi_k_st: -0.1202008951361835, dphi_k_st: 0.023333620698587302, bias: 0.09811502646309916}
      swing_knee: {phi_k_sw: 0.10083753310238835, dphi_k_sw: -0.0857655126890632, bias: -0.09216117148341998}
      stance_ankle: {phi_b: -0.03229380628980461, phi_k_st: -0.06310483799740392, phi_a_st: 0.22292188311132424, phi_a_sw: 0.12478570832096705, dphi_t_st: 0.020614422358608404, dphi_il: 0.05480649476649111, dphi_k_st: -0.1362767491298676, dphi_a_st: 0.02044026546885354, dphi_a_sw: 0.02719180147841253, bias: -0.38372652778495525}
      swing_ankle: {phi_a_sw: -0.03221946371705342, dphi_a_sw: 0.04143868418924762, bias: -0.027802380612802956}
      hip_adduction: {phi_a_st: 0.033260485078767575, dphi_a_st: 0.08176714125479517, phi_roll: 0.0061634457260374, phi_yaw: -0.09295871561988528, phi_add: 0.10637712976354562, dphi_roll: 0.24488432183753514, dphi_yaw: 0.05063214946210919, dphi_add: -0.01173639645588364, bias: 0.16603972128764072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287476978479697, inter_leg: 1.1330961761024751, stance_knee: 0.9700132688671089, swing_knee: 1.0589954604347618, stance_ankle: 0.9859030828138906, swing_ankle: 0.9649324851783921, hip_adduction: 1.0246126347577789}
    pd_gains:
      upper_body: {kp: 36.81317434969245, kd: 1.0473212699710122}
      inter_leg: {kp: 28.054140294768327, kd: 0.2138162509559938}
      stance_knee: {kp: 39.628974210384925, kd: 1.273452410239357}
      swing_knee: {kp: 2.706410127401484, kd: 0.08253036248222788}
      stance_ankle: {kp: 34.43413619679229, kd: 0.47895473149386836}
      swing_ankle: {kp: 6.726571079739807, kd: 0.46512118455590973}
      hip_adduction: {kp: 15.587453184930299, kd: 1.0859395071142028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11886023722376272, phi_a_st: 0.09718125415822887, dphi_b: -0.11095367209485557, dphi_k_st: 0.09697346033733878, dphi_k_sw: 0.09096008749555469, dphi_a_st: -0.08374301787990014, bias: -0.2377776393533582}
      inter_leg: {phi_t_st: 0.15055417276862232, phi_il: 0.0324833041091819, phi_k_st: 0.030387528228549992, phi_k_sw: -0.04562112838552668, phi_a_st: -0.025478096321502424, dphi_il: -0.272931146630262, bias: 0.6924117684710652}
      stance_knee: {phi_k_st: -0.12358954988504364, dphi_k_st: 0.05299790196168144, bias: 0.12725155638446703}
      swing_knee: {phi_k_sw: 0.07281584760917362, dphi_k_sw: -0.08603763286143865, bias: -0.1078215374467467}
      stance_ankle: {phi_b: -0.010148557814124274, phi_k_st: -0.0478431962355676, phi_a_st: 0.173201331146473, phi_a_sw: 0.11940858786891306, dphi_t_st: 0.025157388757252673, dphi_il: 0.04457357748867744, dphi_k_st: -0.15399816831300966, dphi_a_st: 0.011410678015562982, dphi_a_sw: 0.047289287562678875, bias: -0.41119330758885086}
      swing_ankle: {phi_a_sw: -0.0606352550699223, dphi_a_sw: 0.04050868739080541, bias: -0.051460428234325915}
      hip_adduction: {phi_a_st: 0.05833703485771842, dphi_a_st: 0.07245732855315552, phi_roll: -0.02742693462485848, phi_yaw: -0.06971622347334594, phi_add: 0.06472790255106534, dphi_roll: 0.3064014881451371, dphi_yaw: 0.033945160677348714, dphi_add: 0.031915424782713815, bias: 0.1556224334793049}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328537803593175, inter_leg: 1.1210299936074557, stance_knee: 0.9525073709559668, swing_knee: 1.0497161141959837, stance_ankle: 0.9867979541348935, swing_ankle: 0.9838421193675335, hip_adduction: 1.018725953840552}
    pd_gains:
      upper_body: {kp: 36.84729175666837, kd: 1.0598914814369955}
      inter_leg: {kp: 28.041022690525722, kd: 0.23470432638062858}
      stance_knee: {kp: 39.61908173152197, kd: 1.2905311326785085}
      swing_knee: {kp: 2.6744628517774083, kd: 0.07854195566067604}
      stance_ankle: {kp: 34.446625456368096, kd: 0.4695713796148197}
      swing_ankle: {kp: 6.7322044069685125, kd: 0.46005793237223974}
      hip_adduction: {kp: 15.558104563727735, kd: 1.087647147169732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11361651785745938, phi_a_st: 0.10118796051847039, dphi_b: -0.15227081036000786, dphi_k_st: 0.06683163442970017, dphi_k_sw: 0.07126064953531071, dphi_a_st: -0.06899880614108883, bias: -0.23243003437830362}
      inter_leg: {phi_t_st: 0.13059690063957272, phi_il: 0.07597495160297751, phi_k_st: 0.02613549120324722, phi_k_sw: -0.03013945228600936, phi_a_st: -0.014029820124269465, dphi_il: -0.2516471233401466, bias: 0.6926678555016479}
      stance_knee: {phi_k_st: -0.1334971906327349, dphi_k_st: 0.034014742540211855, bias: 0.12743336703299915}
      swing_knee: {phi_k_sw: 0.1052818703419164, dphi_k_sw: -0.06897507727053812, bias: -0.08589886996822015}
      stance_ankle: {phi_b: -0.02589598555701757, phi_k_st: -0.06369232790607796, phi_a_st: 0.154202764030636, phi_a_sw: 0.143049768492441, dphi_t_st: 0.002905249799557424, dphi_il: 0.04551262517563261, dphi_k_st: -0.1496835960031787, dphi_a_st: 0.005130519052469349, dphi_a_sw: 0.04890917921284086, bias: -0.41911705192960624}
      swing_ankle: {phi_a_sw: -0.05509587908093139, dphi_a_sw: 0.053584924946175845, bias: -0.04544777140256929}
      hip_adduction: {phi_a_st: 0.06667273626105474, dphi_a_st: 0.05098675278030747, phi_roll: -0.011458959358809891, phi_yaw: -0.07144591994005584, phi_add: 0.08707993126589336, dphi_roll: 0.2689949784928006, dphi_yaw: 0.06524203932091993, dphi_add: 0.02191585888770851, bias: 0.15995235646409234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300820287877055, inter_leg: 1.1184790471582813, stance_knee: 0.9489688768674298, swing_knee: 1.0529227410254085, stance_ankle: 0.9877864983790742, swing_ankle: 0.9593560132743925, hip_adduction: 1.0158983138847513}
    pd_gains:
      upper_body: {kp: 36.85196984017144, kd: 1.057866197810084}
      inter_leg: {kp: 28.09707957265514, kd: 0.21889175960312096}
      stance_knee: {kp: 39.62437214541566, kd: 1.272259019424168}
      swing_knee: {kp: 2.7088355921617526, kd: 0.08787966544917072}
      stance_ankle: {kp: 34.44997787920758, kd: 0.46843783661688787}
      swing_ankle: {kp: 6.739931282520121, kd: 0.4691567304394432}
      hip_adduction: {kp: 15.550305180162493, kd: 1.079988452306923}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09184203085136118, phi_a_st: 0.06859582280831768, dphi_b: -0.14534005033535144, dphi_k_st: 0.06193813006661129, dphi_k_sw: 0.07610151384711902, dphi_a_st: -0.06695351356149928, bias: -0.24829784362401347}
      inter_leg: {phi_t_st: 0.1124120781437138, phi_il: 0.0274227592779159, phi_k_st: 0.03256375110185234, phi_k_sw: -0.040561263712012526, phi_a_st: 0.003431430449974773, dphi_il: -0.27831923012530235, bias: 0.6875172422197742}
      stance_knee: {phi_k_st: -0.12865249635517384, dphi_k_st: 0.04441531739269119, bias: 0.11932164515704521}
      swing_knee: {phi_k_sw: 0.10335076654125017, dphi_k_sw: -0.06335566478533192, bias: -0.09000209628795394}
      stance_ankle: {phi_b: -0.013100525489561548, phi_k_st: -0.07908963244176126, phi_a_st: 0.19196102862107078, phi_a_sw: 0.14274195611153787, dphi_t_st: 0.007410197957467646, dphi_il: 0.06740561005675877, dphi_k_st: -0.1527809015187552, dphi_a_st: 0.004288816039142507, dphi_a_sw: 0.04250889569108126, bias: -0.40376915057948837}
      swing_ankle: {phi_a_sw: -0.06643626683949949, dphi_a_sw: 0.06943833768431114, bias: -0.030933649941000355}
      hip_adduction: {phi_a_st: 0.060409300499407764, dphi_a_st: 0.05624748519224057, phi_roll: 0.0018445939216059264, phi_yaw: -0.08541027256695469, phi_add: 0.09225044422598322, dphi_roll: 0.25969996308886767, dphi_yaw: 0.06275257510305939, dphi_add: 0.06007066863362733, bias: 0.15842264245161553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546973973780514, inter_leg: 1.1069795837042322, stance_knee: 0.95944597215844, swing_knee: 0.974759964102601, stance_ankle: 0.9708442812628342, swing_ankle: 0.9744093053080937, hip_adduction: 1.0169722856788244}
    pd_gains:
      upper_body: {kp: 36.7792540141249, kd: 1.0845829559548057}
      inter_leg: {kp: 28.081648852751467, kd: 0.20059856038875726}
      stance_knee: {kp: 39.617356725405195, kd: 1.289564292611858}
      swing_knee: {kp: 2.718898746959032, kd: 0.06164513554133947}
      stance_ankle: {kp: 34.44085911895966, kd: 0.4612187889720368}
      swing_ankle: {kp: 6.729960398079358, kd: 0.4355855527014893}
      hip_adduction: {kp: 15.526160713658413, kd: 1.1067107912158582}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10623681603311533, phi_a_st: 0.09067438083448594, dphi_b: -0.15146614972398542, dphi_k_st: 0.04199112301070171, dphi_k_sw: 0.08932841620833569, dphi_a_st: -0.07801020243485562, bias: -0.24175760889285586}
      inter_leg: {phi_t_st: 0.14881158620209392, phi_il: 0.06454075205943921, phi_k_st: 0.03199847630635766, phi_k_sw: -0.07505463566878535, phi_a_st: -0.008046308777616933, dphi_il: -0.22060954363129234, bias: 0.7107054354466383}
      stance_knee: {phi_k_st: -0.1521165875306036, dphi_k_st: 0.033271261038524264, bias: 0.12688172374400655}
      swing_knee: {phi_k_sw: 0.10340528230420436, dphi_k_sw: -0.080582945320923, bias: -0.08378345832315157}
      stance_ankle: {phi_b: -0.03845306265687751, phi_k_st: -0.05392142135532988, phi_a_st: 0.2050340926786028, phi_a_sw: 0.1221886586794252, dphi_t_st: 0.04091328220772639, dphi_il: 0.04993747201516079, dphi_k_st: -0.1400712384516352, dphi_a_st: 0.022466364527134006, dphi_a_sw: 0.044057490610637524, bias: -0.4083137759040621}
      swing_ankle: {phi_a_sw: -0.06357734067541664, dphi_a_sw: 0.06286069613335285, bias: -0.037336587424786356}
      hip_adduction: {phi_a_st: 0.07316097058737075, dphi_a_st: 0.09331435547011649, phi_roll: 0.014347978635480072, phi_yaw: -0.08190658664326263, phi_add: 0.07625327357386885, dphi_roll: 0.25575432319418984, dphi_yaw: 0.05449082542021415, dphi_add: 0.04763478588795268, bias: 0.1530363152744713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932325666832349, inter_leg: 1.176594876828236, stance_knee: 0.9835345509027676, swing_knee: 1.0493553319983768, stance_ankle: 1.0024334015354743, swing_ankle: 0.9789601476664195, hip_adduction: 1.0246024984243272}
    pd_gains:
      upper_body: {kp: 36.829218295528186, kd: 1.0443160050661}
      inter_leg: {kp: 28.055383646503493, kd: 0.23224718637077976}
      stance_knee: {kp: 39.62239498586392, kd: 1.2904095246526281}
      swing_knee: {kp: 2.7161711743371875, kd: 0.06259564337307809}
      stance_ankle: {kp: 34.46877265029058, kd: 0.4696925579946321}
      swing_ankle: {kp: 6.734971915948039, kd: 0.4456707039366584}
      hip_adduction: {kp: 15.582156082806794, kd: 1.0878001680597034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10350499517843491, phi_a_st: 0.0918951605774336, dphi_b: -0.15571396146030012, dphi_k_st: 0.058355198889791175, dphi_k_sw: 0.07446571197208582, dphi_a_st: -0.0881623069701573, bias: -0.24161901889012397}
      inter_leg: {phi_t_st: 0.14955571646792976, phi_il: 0.019282686070281697, phi_k_st: 0.009688179918433258, phi_k_sw: -0.048860994218608844, phi_a_st: -0.003441157005424533, dphi_il: -0.23255742743897684, bias: 0.709215355991675}
      stance_knee: {phi_k_st: -0.1336378247908796, dphi_k_st: 0.04581196324276465, bias: 0.14573212165268476}
      swing_knee: {phi_k_sw: 0.0676126585286487, dphi_k_sw: -0.09201393616230333, bias: -0.08090029097053315}
      stance_ankle: {phi_b: -0.026362669108478756, phi_k_st: -0.057972970677139496, phi_a_st: 0.15987219808274492, phi_a_sw: 0.1368598306987974, dphi_t_st: 0.030505044887451413, dphi_il: 0.07349437011109318, dphi_k_st: -0.17014858115661055, dphi_a_st: -0.006669498892136487, dphi_a_sw: 0.01954962065736815, bias: -0.4266189429800033}
      swing_ankle: {phi_a_sw: -0.023934588144690083, dphi_a_sw: 0.059041561739519195, bias: -0.03193563218660518}
      hip_adduction: {phi_a_st: -0.007427916768098913, dphi_a_st: 0.07467787771921292, phi_roll: -0.030415582342596188, phi_yaw: -0.09200506765109459, phi_add: 0.05730016427352118, dphi_roll: 0.32071973559542105, dphi_yaw: 0.07473328185208271, dphi_add: 0.051450291831591166, bias: 0.15010666939176565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9356712127835343, inter_leg: 1.1333031123006854, stance_knee: 0.9718575767239117, swing_knee: 1.034321663167106, stance_ankle: 0.9823909643675159, swing_ankle: 0.9767255505082849, hip_adduction: 1.0298677840270314}
    pd_gains:
      upper_body: {kp: 36.78979614922749, kd: 1.0524453539449632}
      inter_leg: {kp: 28.052569812201078, kd: 0.24376662339313265}
      stance_knee: {kp: 39.629731532157855, kd: 1.291455550962816}
      swing_knee: {kp: 2.674468383799516, kd: 0.08257035171156944}
      stance_ankle: {kp: 34.44272484042688, kd: 0.4667091571171865}
      swing_ankle: {kp: 6.722235292725466, kd: 0.4494389442795079}
      hip_adduction: {kp: 15.546863456367696, kd: 1.1237048888116488}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12759246093476442, phi_a_st: 0.057352716611241146, dphi_b: -0.15728531126922016, dphi_k_st: 0.06731720590876379, dphi_k_sw: 0.09583129518999654, dphi_a_st: -0.07043066897092456, bias: -0.21534872886784504}
      inter_leg: {phi_t_st: 0.12463450774868925, phi_il: 0.027209949228897135, phi_k_st: 0.012391514965440291, phi_k_sw: -0.04503883955084966, phi_a_st: -0.012601262725761592, dphi_il: -0.27778493045641833, bias: 0.6938242405137034}
      stance_knee: {phi_k_st: -0.1658302358473015, dphi_k_st: 0.039040599530036545, bias: 0.1525996018558599}
      swing_knee: {phi_k_sw: 0.05597057102612324, dphi_k_sw: -0.0953035790876709, bias: -0.09576844234599215}
      stance_ankle: {phi_b: -0.020388968024365014, phi_k_st: -0.06737007269424337, phi_a_st: 0.1528000035114832, phi_a_sw: 0.12594501516876033, dphi_t_st: 0.015546964147336348, dphi_il: 0.043072629188008665, dphi_k_st: -0.13456143403763715, dphi_a_st: 0.0022496147782986573, dphi_a_sw: 0.04691004882632578, bias: -0.38920057791534557}
      swing_ankle: {phi_a_sw: -0.030158778219553622, dphi_a_sw: 0.05608723282089087, bias: -0.048811682282253056}
      hip_adduction: {phi_a_st: 0.022052325036068778, dphi_a_st: 0.07850329939444547, phi_roll: -0.03960031601050937, phi_yaw: -0.07534184602108028, phi_add: 0.08458043789596649, dphi_roll: 0.27104681177499046, dphi_yaw: 0.06889334848449628, dphi_add: 0.031420973545186734, bias: 0.14422726375599654}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9530846323074746, inter_leg: 1.1143497999251908, stance_knee: 0.9354277827149667, swing_knee: 1.0430015937672021, stance_ankle: 1.0057571755163404, swing_ankle: 0.9713526934334495, hip_adduction: 0.9863284161823479}
    pd_gains:
      upper_body: {kp: 36.84603724148608, kd: 1.0666016862420609}
      inter_leg: {kp: 28.03268059901918, kd: 0.23829432939464373}
      stance_knee: {kp: 39.63254259300115, kd: 1.28122010937436}
      swing_knee: {kp: 2.706671462091259, kd: 0.06564107709880147}
      stance_ankle: {kp: 34.478573998509574, kd: 0.4796229262929956}
      swing_ankle: {kp: 6.720412096635207, kd: 0.4575889569931144}
      hip_adduction: {kp: 15.575914910500982, kd: 1.1369946934044524}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11952910093843293, phi_a_st: 0.09700027872723138, dphi_b: -0.13969222235271073, dphi_k_st: 0.05543328128181881, dphi_k_sw: 0.07965627490997162, dphi_a_st: -0.048108773949860004, bias: -0.22093356300302922}
      inter_leg: {phi_t_st: 0.12017911767055676, phi_il: 0.040186388317755374, phi_k_st: 0.043525363035842306, phi_k_sw: -0.05019523292113459, phi_a_st: -0.015142692940059828, dphi_il: -0.2404970202302379, bias: 0.6820018900086404}
      stance_knee: {phi_k_st: -0.12256429817431175, dphi_k_st: 0.030092643350781177, bias: 0.11043854584431168}
      swing_knee: {phi_k_sw: 0.1135498300193021, dphi_k_sw: -0.09744337345673483, bias: -0.08366624597670799}
      stance_ankle: {phi_b: -0.03501650009959126, phi_k_st: -0.08207258560691696, phi_a_st: 0.17746033825126828, phi_a_sw: 0.09310214249242647, dphi_t_st: 0.041786275643453046, dphi_il: 0.05325154059818574, dphi_k_st: -0.16665025026482624, dphi_a_st: 0.004822528848183793, dphi_a_sw: 0.06666941331233925, bias: -0.4164155262503509}
      swing_ankle: {phi_a_sw: -0.05202806161649535, dphi_a_sw: 0.04558859502950473, bias: -0.02006035205513491}
      hip_adduction: {phi_a_st: 0.006736929001791672, dphi_a_st: 0.07159016621673744, phi_roll: 0.01860798781647647, phi_yaw: -0.10421363995505452, phi_add: 0.04483301845468514, dphi_roll: 0.29206002307711953, dphi_yaw: 0.050155231107437984, dphi_add: 0.018543875474415817, bias: 0.16186040546104127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9664894181657413, inter_leg: 1.1286828403517877, stance_knee: 0.973758598466177, swing_knee: 1.0439809607659805, stance_ankle: 0.9794818193901127, swing_ankle: 0.9659869738672351, hip_adduction: 1.0395853308071779}
    pd_gains:
      upper_body: {kp: 36.838588266721445, kd: 1.0579438795156777}
      inter_leg: {kp: 28.094350605686355, kd: 0.20096201415561485}
      stance_knee: {kp: 39.620040936780555, kd: 1.2817760016769921}
      swing_knee: {kp: 2.713634822749486, kd: 0.07128538062068884}
      stance_ankle: {kp: 34.423800048194536, kd: 0.46374367216031964}
      swing_ankle: {kp: 6.732641653802486, kd: 0.4446860854447186}
      hip_adduction: {kp: 15.589005333019108, kd: 1.0923668462828076}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08752084552165268, phi_a_st: 0.11064718415230548, dphi_b: -0.1489263503681829, dphi_k_st: 0.03770222566018781, dphi_k_sw: 0.07294192537593523, dphi_a_st: -0.07607994890808606, bias: -0.22785824354441142}
      inter_leg: {phi_t_st: 0.1358442203932773, phi_il: 0.050028229487979435, phi_k_st: 0.04506862017497124, phi_k_sw: -0.039553042697832906, phi_a_st: 0.00818691908447169, dphi_il: -0.27027506048752614, bias: 0.6822622960831263}
      stance_knee: {phi_k_st: -0.14582090605490727, dphi_k_st: 0.018100107690821238, bias: 0.14519039420074703}
      swing_knee: {phi_k_sw: 0.06911438504673387, dphi_k_sw: -0.08713189089969109, bias: -0.09617442940530373}
      stance_ankle: {phi_b: -0.04001464811145667, phi_k_st: -0.0829824451866924, phi_a_st: 0.19468013167106624, phi_a_sw: 0.11329625070230316, dphi_t_st: 0.010892326801277661, dphi_il: 0.03891669251036009, dphi_k_st: -0.17476765110150802, dphi_a_st: 0.027291660731796015, dphi_a_sw: 0.03216386945051843, bias: -0.38637324087643526}
      swing_ankle: {phi_a_sw: -0.06155828363725181, dphi_a_sw: 0.04864969386556343, bias: -0.04783871946815595}
      hip_adduction: {phi_a_st: 0.06562526015356074, dphi_a_st: 0.0836255046551181, phi_roll: 0.004416958112037251, phi_yaw: -0.08996292409698319, phi_add: 0.06419595548307251, dphi_roll: 0.300225839305343, dphi_yaw: 0.0412114267336793, dphi_add: 0.047995385380428884, bias: 0.1476662274600842}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96514393321453, inter_leg: 1.1397339330874665, stance_knee: 0.9633885460530486, swing_knee: 1.0326337036042643, stance_ankle: 0.9778099354866933, swing_ankle: 0.9888618281861394, hip_adduction: 1.031599637008362}
    pd_gains:
      upper_body: {kp: 36.77317749424702, kd: 1.0559179021401985}
      inter_leg: {kp: 28.070634539618986, kd: 0.20779563937780418}
      stance_knee: {kp: 39.62486992481091, kd: 1.280158500207191}
      swing_knee: {kp: 2.710952356705506, kd: 0.06661677969292884}
      stance_ankle: {kp: 34.430204235357266, kd: 0.4582030421651423}
      swing_ankle: {kp: 6.717271762625287, kd: 0.4501486563623066}
      hip_adduction: {kp: 15.587684268478961, kd: 1.1189471207956272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10893368287352619, phi_a_st: 0.06903047087512543, dphi_b: -0.13480127303139977, dphi_k_st: 0.04812586246912922, dphi_k_sw: 0.07875459284086969, dphi_a_st: -0.08953883304426985, bias: -0.2342370942050187}
      inter_leg: {phi_t_st: 0.14513707244205598, phi_il: 0.06478170481672545, phi_k_st: 0.033585666303033196, phi_k_sw: -0.04619372001448398, phi_a_st: -0.02368469586128944, dphi_il: -0.21791521518589357, bias: 0.6778314967366976}
      stance_knee: {phi_k_st: -0.15571673902927066, dphi_k_st: 0.034453860168356026, bias: 0.1137786898467864}
      swing_knee: {phi_k_sw: 0.056192149364906116, dphi_k_sw: -0.07673431805072217, bias: -0.08870659192550201}
      stance_ankle: {phi_b: -0.016789294026918446, phi_k_st: -0.055886659089028554, phi_a_st: 0.21718109494688484, phi_a_sw: 0.06485569385814785, dphi_t_st: 0.0119267663327796, dphi_il: 0.0486574860110458, dphi_k_st: -0.15163138974018836, dphi_a_st: 0.007510065343202868, dphi_a_sw: 0.037788786687895266, bias: -0.39832981448178}
      swing_ankle: {phi_a_sw: -0.062393323535343895, dphi_a_sw: 0.044759569946414404, bias: -0.03035853061261511}
      hip_adduction: {phi_a_st: 0.011939591322388865, dphi_a_st: 0.08589064974507112, phi_roll: -0.005150854940372965, phi_yaw: -0.07391094733021995, phi_add: 0.06837583256026214, dphi_roll: 0.28928405761438064, dphi_yaw: 0.044327865761138015, dphi_add: 0.04480660269466526, bias: 0.15559318866262242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333737102605383, inter_leg: 1.1357510893473337, stance_knee: 0.973355120879376, swing_knee: 1.0387123437960668, stance_ankle: 0.9804569486371801, swing_ankle: 0.9816559534983736, hip_adduction: 1.042307503983483}
    pd_gains:
      upper_body: {kp: 36.79876527779081, kd: 1.0851033059991735}
      inter_leg: {kp: 28.057702054632188, kd: 0.2156356947527125}
      stance_knee: {kp: 39.63626519249962, kd: 1.293596728547296}
      swing_knee: {kp: 2.696536989177283, kd: 0.07512663413853296}
      stance_ankle: {kp: 34.43980455075209, kd: 0.4658339955634504}
      swing_ankle: {kp: 6.725744811122361, kd: 0.456167410551502}
      hip_adduction: {kp: 15.56529312843551, kd: 1.1234962804095583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1240266385982895, phi_a_st: 0.05517595969960522, dphi_b: -0.15786893363302712, dphi_k_st: 0.04154250476199398, dphi_k_sw: 0.09837938812319966, dphi_a_st: -0.07609353721050899, bias: -0.22014765719599283}
      inter_leg: {phi_t_st: 0.12167940965943012, phi_il: 0.02025817863528827, phi_k_st: 0.005953851292656609, phi_k_sw: -0.04424580729651422, phi_a_st: -0.006486157337078163, dphi_il: -0.24556504371749008, bias: 0.6893672844164175}
      stance_knee: {phi_k_st: -0.15921141785640408, dphi_k_st: 0.032301017660942455, bias: 0.15144422397497667}
      swing_knee: {phi_k_sw: 0.058324207895781355, dphi_k_sw: -0.09198369824119246, bias: -0.09311641482425355}
      stance_ankle: {phi_b: -0.0047660192114557295, phi_k_st: -0.0791664380227585, phi_a_st: 0.16184855424926983, phi_a_sw: 0.1346945917595778, dphi_t_st: 0.006804430823399133, dphi_il: 0.03880583345354571, dphi_k_st: -0.17850199474648562, dphi_a_st: 0.025933020579615603, dphi_a_sw: 0.05508066675607728, bias: -0.3947992450454949}
      swing_ankle: {phi_a_sw: -0.031937211868892874, dphi_a_sw: 0.037203825582128494, bias: -0.01029590586278083}
      hip_adduction: {phi_a_st: 0.07027550551477195, dphi_a_st: 0.08664733957047026, phi_roll: 0.015185286953741212, phi_yaw: -0.07547141558814376, phi_add: 0.0631570019125926, dphi_roll: 0.29638568080960764, dphi_yaw: 0.04783259164902515, dphi_add: 0.013485758250911218, bias: 0.15093989420844098}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336818312240605, inter_leg: 1.126702393438124, stance_knee: 0.9823325560301928, swing_knee: 1.045458515923973, stance_ankle: 0.9844542700833714, swing_ankle: 0.983537935755863, hip_adduction: 1.009493354780413}
    pd_gains:
      upper_body: {kp: 36.79058858824046, kd: 1.0656851406531953}
      inter_leg: {kp: 28.050073706623678, kd: 0.238607361698128}
      stance_knee: {kp: 39.630556439389714, kd: 1.289490525147664}
      swing_knee: {kp: 2.7010823089194265, kd: 0.0717629314050162}
      stance_ankle: {kp: 34.43176614062809, kd: 0.47317378696488493}
      swing_ankle: {kp: 6.732308497975215, kd: 0.4633540444633856}
      hip_adduction: {kp: 15.538062210032251, kd: 1.1153765290093778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10200882633264018, phi_a_st: 0.08504258696219884, dphi_b: -0.14534911790006677, dphi_k_st: 0.05027305553960699, dphi_k_sw: 0.10238339399719878, dphi_a_st: -0.07088863475818596, bias: -0.23021386855104176}
      inter_leg: {phi_t_st: 0.12025073907616354, phi_il: 0.021689635222057198, phi_k_st: 0.03376500009383317, phi_k_sw: -0.04915023225299714, phi_a_st: -0.02345503099399374, dphi_il: -0.23476231209154574, bias: 0.6933993661472833}
      stance_knee: {phi_k_st: -0.17068377118266054, dphi_k_st: 0.04629371135166491, bias: 0.12332926540959448}
      swing_knee: {phi_k_sw: 0.07185118061078678, dphi_k_sw: -0.07014536289305667, bias: -0.08173605315813082}
      stance_ankle: {phi_b: -0.016153284475432284, phi_k_st: -0.05611146564744004, phi_a_st: 0.16493686186148487, phi_a_sw: 0.08580257082052026, dphi_t_st: 0.04786969701464918, dphi_il: 0.036817224655576006, dphi_k_st: -0.1661659736657264, dphi_a_st: 0.009407124370691605, dphi_a_sw: 0.040768900386063546, bias: -0.3959680252776272}
      swing_ankle: {phi_a_sw: -0.04075892194808309, dphi_a_sw: 0.06504027439242441, bias: -0.022315445046995588}
      hip_adduction: {phi_a_st: 0.07651389093959965, dphi_a_st: 0.09419671128438417, phi_roll: 0.022784201070422026, phi_yaw: -0.08118121692653216, phi_add: 0.06300610020866011, dphi_roll: 0.30870441193027215, dphi_yaw: 0.06335227552101752, dphi_add: 0.017836883047811117, bias: 0.1510469188151194}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9581834711046942, inter_leg: 1.1447910259650458, stance_knee: 0.9571080198414, swing_knee: 1.0319272846227945, stance_ankle: 1.028230836902584, swing_ankle: 0.9761027425677041, hip_adduction: 1.0225270624418688}
    pd_gains:
      upper_body: {kp: 36.82969807696845, kd: 1.0602913838776449}
      inter_leg: {kp: 28.04147726896924, kd: 0.23806842888961466}
      stance_knee: {kp: 39.61706800052033, kd: 1.2916921895924107}
      swing_knee: {kp: 2.69998459698545, kd: 0.06970812947524345}
      stance_ankle: {kp: 34.45226515446007, kd: 0.46958765831068416}
      swing_ankle: {kp: 6.721786458045833, kd: 0.4706521529106007}
      hip_adduction: {kp: 15.596704004848599, kd: 1.1164511847342915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09369816285257201, phi_a_st: 0.07344230242645874, dphi_b: -0.15249267201690347, dphi_k_st: 0.08111172833423677, dphi_k_sw: 0.07244580338234036, dphi_a_st: -0.07670073684277245, bias: -0.23254629917405362}
      inter_leg: {phi_t_st: 0.12114257529315742, phi_il: 0.07230907331431474, phi_k_st: 0.05164576300958015, phi_k_sw: -0.046377953641253335, phi_a_st: 0.003279379800793572, dphi_il: -0.2881579558060577, bias: 0.6868040022021594}
      stance_knee: {phi_k_st: -0.12471912573563801, dphi_k_st: 0.02258695623615109, bias: 0.10298677095585135}
      swing_knee: {phi_k_sw: 0.11055572621077171, dphi_k_sw: -0.06064204368346074, bias: -0.08553918529097021}
      stance_ankle: {phi_b: -0.03577708419301395, phi_k_st: -0.06181524655942397, phi_a_st: 0.16850058549547478, phi_a_sw: 0.11459845885965532, dphi_t_st: 0.025945208515307145, dphi_il: 0.04182197687420697, dphi_k_st: -0.1538236727280553, dphi_a_st: 0.022756385533168836, dphi_a_sw: 0.04031175673710769, bias: -0.4122596417298816}
      swing_ankle: {phi_a_sw: -0.047644145037477485, dphi_a_sw: 0.0659544929032274, bias: -0.039175139631732324}
      hip_adduction: {phi_a_st: 0.0003236766399692236, dphi_a_st: 0.10177305191925577, phi_roll: 0.013035706262415243, phi_yaw: -0.06960445597130999, phi_add: 0.09260487595100224, dphi_roll: 0.25954147021907786, dphi_yaw: 0.058401932781025144, dphi_add: 0.04969845807089475, bias: 0.16063043136982924}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9210834768188901, inter_leg: 1.102759661840565, stance_knee: 0.9916377030324715, swing_knee: 1.036039934907225, stance_ankle: 0.9783116566043635, swing_ankle: 0.9805544058503955, hip_adduction: 1.040798372350407}
    pd_gains:
      upper_body: {kp: 36.77442520865218, kd: 1.0300923945747054}
      inter_leg: {kp: 28.092835749097787, kd: 0.1977243875141884}
      stance_knee: {kp: 39.63668197133363, kd: 1.291172447154211}
      swing_knee: {kp: 2.6998262993134494, kd: 0.060620786860139886}
      stance_ankle: {kp: 34.44572512740073, kd: 0.47827614873805446}
      swing_ankle: {kp: 6.7170674428200945, kd: 0.4600795927884482}
      hip_adduction: {kp: 15.576957678265636, kd: 1.1171423782346421}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09205706081605783, phi_a_st: 0.08171908598609134, dphi_b: -0.14518451882304245, dphi_k_st: 0.04717662642519259, dphi_k_sw: 0.08665551406400497, dphi_a_st: -0.06844780977393353, bias: -0.23170405242154476}
      inter_leg: {phi_t_st: 0.14571325311664352, phi_il: 0.03755734065412525, phi_k_st: 0.030433098072793555, phi_k_sw: -0.03947100905664473, phi_a_st: 0.003475498559527896, dphi_il: -0.21052867819425836, bias: 0.6713970384711332}
      stance_knee: {phi_k_st: -0.15226874972730167, dphi_k_st: -0.037553072032563625, bias: 0.15270311070265372}
      swing_knee: {phi_k_sw: 0.039110467011815975, dphi_k_sw: -0.0611992462505088, bias: -0.07735882465260929}
      stance_ankle: {phi_b: -0.0075474561950785645, phi_k_st: -0.057453849583307307, phi_a_st: 0.19096178145462506, phi_a_sw: 0.1305497840528234, dphi_t_st: 0.028461617255728325, dphi_il: 0.05607504069617967, dphi_k_st: -0.16253864374422652, dphi_a_st: 0.020109573263166772, dphi_a_sw: 0.06119914636209036, bias: -0.39898697731698435}
      swing_ankle: {phi_a_sw: -0.05820278874487552, dphi_a_sw: 0.05727039941045298, bias: -0.023525159857644064}
      hip_adduction: {phi_a_st: 0.08168177574265917, dphi_a_st: 0.09579421420159952, phi_roll: 0.011093532335933217, phi_yaw: -0.08924814959584655, phi_add: 0.07034045645092844, dphi_roll: 0.29722249365001097, dphi_yaw: 0.06916230723740201, dphi_add: 0.049119432036418435, bias: 0.1477553445555426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9817942209164698, inter_leg: 1.1164443976980898, stance_knee: 0.9792815790166451, swing_knee: 1.0617403495797708, stance_ankle: 0.9900157978557664, swing_ankle: 0.9596716828468445, hip_adduction: 1.0443334953561658}
    pd_gains:
      upper_body: {kp: 36.78573124770012, kd: 1.047351655642109}
      inter_leg: {kp: 28.05774572518323, kd: 0.23249730028685847}
      stance_knee: {kp: 39.618113881654274, kd: 1.2649811306269678}
      swing_knee: {kp: 2.675315135295067, kd: 0.07834615038117988}
      stance_ankle: {kp: 34.437759499416956, kd: 0.4510483581041378}
      swing_ankle: {kp: 6.722765134606853, kd: 0.44170593455790125}
      hip_adduction: {kp: 15.587411417078277, kd: 1.0882279626643916}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11749488418862108, phi_a_st: 0.09605121765915464, dphi_b: -0.11265687898036772, dphi_k_st: 0.08789688040438695, dphi_k_sw: 0.09501534208635869, dphi_a_st: -0.0748176935245641, bias: -0.23299586518410467}
      inter_leg: {phi_t_st: 0.1505848570027448, phi_il: 0.03855881770215229, phi_k_st: 0.044829948931129404, phi_k_sw: -0.03714129416681393, phi_a_st: -0.01273413673019886, dphi_il: -0.2340549295613244, bias: 0.6825123299653023}
      stance_knee: {phi_k_st: -0.12111675462327284, dphi_k_st: 0.029511857890008084, bias: 0.13594449775432235}
      swing_knee: {phi_k_sw: 0.10997920050110159, dphi_k_sw: -0.1143855605361554, bias: -0.10021552200955759}
      stance_ankle: {phi_b: -0.00955906087811407, phi_k_st: -0.058530593457411524, phi_a_st: 0.16343032890973813, phi_a_sw: 0.13678240173824463, dphi_t_st: 0.031864088425810774, dphi_il: 0.05776371653210372, dphi_k_st: -0.15526103522486986, dphi_a_st: 0.02825486105306415, dphi_a_sw: 0.04237393090523293, bias: -0.4031733690041626}
      swing_ankle: {phi_a_sw: -0.052709897880206545, dphi_a_sw: 0.0230424214473286, bias: -0.04891184967855686}
      hip_adduction: {phi_a_st: 0.06597711329205226, dphi_a_st: 0.08414028201842176, phi_roll: -0.038738571786580495, phi_yaw: -0.06986308036005638, phi_add: 0.05764800152523165, dphi_roll: 0.297865438800841, dphi_yaw: 0.030092386028792766, dphi_add: 0.03996312156056416, bias: 0.14742114250998306}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590483599640555, inter_leg: 1.1069795837042322, stance_knee: 0.95944597215844, swing_knee: 1.0641491403154215, stance_ankle: 0.9884580935792499, swing_ankle: 0.9662843498195685, hip_adduction: 1.0267021413097102}
    pd_gains:
      upper_body: {kp: 36.7792540141249, kd: 1.0566049672142281}
      inter_leg: {kp: 28.069298663754626, kd: 0.20059856038875726}
      stance_knee: {kp: 39.613382379202925, kd: 1.289564292611858}
      swing_knee: {kp: 2.6872674541387505, kd: 0.07933017102408219}
      stance_ankle: {kp: 34.44085911895966, kd: 0.46757696767772916}
      swing_ankle: {kp: 6.722396818891607, kd: 0.44713442264227987}
      hip_adduction: {kp: 15.593939337716973, kd: 1.0724122231018027}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08904546426416045, phi_a_st: 0.07288771237339338, dphi_b: -0.15422607189853085, dphi_k_st: 0.04199112301070171, dphi_k_sw: 0.07561429023823384, dphi_a_st: -0.08032329884975843, bias: -0.24023873836639542}
      inter_leg: {phi_t_st: 0.14881158620209392, phi_il: 0.06454075205943921, phi_k_st: 0.03199847630635766, phi_k_sw: -0.05743569471697509, phi_a_st: -0.019961129972609733, dphi_il: -0.22060954363129234, bias: 0.6782574865666023}
      stance_knee: {phi_k_st: -0.11760528696103856, dphi_k_st: 0.032918629284394506, bias: 0.11713212187204923}
      swing_knee: {phi_k_sw: 0.09569387072627482, dphi_k_sw: -0.08618328672557707, bias: -0.08378345832315157}
      stance_ankle: {phi_b: -0.03845306265687751, phi_k_st: -0.07537065756002911, phi_a_st: 0.18456271290656592, phi_a_sw: 0.12717337870916257, dphi_t_st: 0.008943957853702026, dphi_il: 0.03969484616526439, dphi_k_st: -0.1597719867320544, dphi_a_st: 0.006021917259669107, dphi_a_sw: 0.06028288242643761, bias: -0.4133228974865426}
      swing_ankle: {phi_a_sw: -0.06168026452712433, dphi_a_sw: 0.04928954206854749, bias: -0.038074850569094126}
      hip_adduction: {phi_a_st: 0.007966716649599274, dphi_a_st: 0.085773846925818, phi_roll: -0.025548412887351594, phi_yaw: -0.08190658664326263, phi_add: 0.07449702078503986, dphi_roll: 0.25575432319418984, dphi_yaw: 0.05449082542021415, dphi_add: 0.04763478588795268, bias: 0.17479195282334747}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9717573624024968, inter_leg: 1.1140875747852232, stance_knee: 0.9831442498088672, swing_knee: 1.0372212948064359, stance_ankle: 0.9719680648153466, swing_ankle: 0.9768048382614062, hip_adduction: 1.0408564141518672}
    pd_gains:
      upper_body: {kp: 36.77949103853855, kd: 1.0537173692285529}
      inter_leg: {kp: 28.060106682021818, kd: 0.19687935046459484}
      stance_knee: {kp: 39.63327603440203, kd: 1.293980544763404}
      swing_knee: {kp: 2.6901499001317215, kd: 0.06232068262858293}
      stance_ankle: {kp: 34.43733074737322, kd: 0.46109314612020175}
      swing_ankle: {kp: 6.733452644969892, kd: 0.4534788763425478}
      hip_adduction: {kp: 15.595486977744693, kd: 1.09979289423747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09791567025336041, phi_a_st: 0.09100838509104231, dphi_b: -0.14608525059532534, dphi_k_st: 0.04517261875723165, dphi_k_sw: 0.08999430093643739, dphi_a_st: -0.07629383361192567, bias: -0.24418961088122537}
      inter_leg: {phi_t_st: 0.15309714468922625, phi_il: 0.0647480050372631, phi_k_st: 0.03858765321648323, phi_k_sw: -0.03124350101576187, phi_a_st: -0.014933435608747485, dphi_il: -0.22312403236708042, bias: 0.6940671221738333}
      stance_knee: {phi_k_st: -0.15592089627369862, dphi_k_st: 0.033034973275166205, bias: 0.14906905659306185}
      swing_knee: {phi_k_sw: 0.11402084069189226, dphi_k_sw: -0.0798466379621727, bias: -0.07827179426047047}
      stance_ankle: {phi_b: -0.010939120591707192, phi_k_st: -0.057175318023605884, phi_a_st: 0.17187614977268684, phi_a_sw: 0.13199598686778763, dphi_t_st: 0.026150942981548256, dphi_il: 0.05646054903305016, dphi_k_st: -0.16649949893980776, dphi_a_st: 0.02117449213660056, dphi_a_sw: 0.04215617914656108, bias: -0.39257238569977315}
      swing_ankle: {phi_a_sw: -0.05508422683482249, dphi_a_sw: 0.03477140065847022, bias: -0.04220293012332184}
      hip_adduction: {phi_a_st: 0.07467746034865243, dphi_a_st: 0.07915034639201439, phi_roll: -0.03515844597129153, phi_yaw: -0.07302133573393842, phi_add: 0.06277990091594852, dphi_roll: 0.29334346154247226, dphi_yaw: 0.031650390105175244, dphi_add: 0.031236169004533788, bias: 0.1509189916985461}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287930666258244, inter_leg: 1.1292430521544081, stance_knee: 0.9626081724849614, swing_knee: 1.046020108869424, stance_ankle: 0.9835198129060165, swing_ankle: 0.9612538689279548, hip_adduction: 1.0188338421556744}
    pd_gains:
      upper_body: {kp: 36.8376457381897, kd: 1.051917475539195}
      inter_leg: {kp: 28.09772247969373, kd: 0.20972761888460675}
      stance_knee: {kp: 39.62439588333201, kd: 1.2702002111092698}
      swing_knee: {kp: 2.7069661239891287, kd: 0.0843319071104264}
      stance_ankle: {kp: 34.4230125475834, kd: 0.4744404967940193}
      swing_ankle: {kp: 6.731952356869351, kd: 0.44093131329281104}
      hip_adduction: {kp: 15.575518576207081, kd: 1.102891298971281}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09429190123226176, phi_a_st: 0.1050384122649588, dphi_b: -0.14002369009979235, dphi_k_st: 0.06827448101375515, dphi_k_sw: 0.06779990527495403, dphi_a_st: -0.07029365372885302, bias: -0.25239338405410106}
      inter_leg: {phi_t_st: 0.11019366336380476, phi_il: 0.0248167267701353, phi_k_st: 0.037327433983529335, phi_k_sw: -0.04188939086138357, phi_a_st: 0.002362123879852191, dphi_il: -0.2777705148673664, bias: 0.6920880543602346}
      stance_knee: {phi_k_st: -0.12891665288382925, dphi_k_st: 0.014195444512134402, bias: 0.10715807622954414}
      swing_knee: {phi_k_sw: 0.07777017725714797, dphi_k_sw: -0.06214227640232595, bias: -0.08732394952129757}
      stance_ankle: {phi_b: -0.016424334570168453, phi_k_st: -0.05702815839817175, phi_a_st: 0.18915688979585263, phi_a_sw: 0.13566076120059048, dphi_t_st: 0.011315135564593666, dphi_il: 0.06949802107084362, dphi_k_st: -0.1482602993925884, dphi_a_st: 0.007319278434056744, dphi_a_sw: 0.04613347174822557, bias: -0.4074623143674471}
      swing_ankle: {phi_a_sw: -0.059668752686755075, dphi_a_sw: 0.06138081215339601, bias: -0.03098093258199482}
      hip_adduction: {phi_a_st: 0.06301009577291079, dphi_a_st: 0.116124116924134, phi_roll: 0.002777698719981722, phi_yaw: -0.07726076067502433, phi_add: 0.08770304228407284, dphi_roll: 0.31025416524873584, dphi_yaw: 0.03941672896356078, dphi_add: 0.04562185151582076, bias: 0.15996811404082184}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9319332808153628, inter_leg: 1.1626796104893822, stance_knee: 0.9822108967016013, swing_knee: 1.0367247380492037, stance_ankle: 0.9985600833810501, swing_ankle: 0.9831278666742074, hip_adduction: 1.0244480846070896}
    pd_gains:
      upper_body: {kp: 36.83006118169108, kd: 1.0412709248728056}
      inter_leg: {kp: 28.048536168781258, kd: 0.2227749246370639}
      stance_knee: {kp: 39.61574497441701, kd: 1.296661303992385}
      swing_knee: {kp: 2.7211936819999507, kd: 0.057068759720806134}
      stance_ankle: {kp: 34.46543380242924, kd: 0.4609806412249449}
      swing_ankle: {kp: 6.729603199926978, kd: 0.44749080686530157}
      hip_adduction: {kp: 15.58610540423103, kd: 1.095704068264761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10905114388838998, phi_a_st: 0.09913591352799069, dphi_b: -0.16320191360315875, dphi_k_st: 0.057502171408225056, dphi_k_sw: 0.0718881487527322, dphi_a_st: -0.08699542947397919, bias: -0.24393016287350108}
      inter_leg: {phi_t_st: 0.14230912790455857, phi_il: 0.019192971463834155, phi_k_st: 0.013169573661964308, phi_k_sw: -0.06490851138675016, phi_a_st: 0.006550480769601305, dphi_il: -0.2326704081508652, bias: 0.7055829848194677}
      stance_knee: {phi_k_st: -0.12674318731084608, dphi_k_st: 0.05093135201854563, bias: 0.14336381963849382}
      swing_knee: {phi_k_sw: 0.07311096733535188, dphi_k_sw: -0.09319024966502201, bias: -0.07450536809728867}
      stance_ankle: {phi_b: -0.027121548677403018, phi_k_st: -0.06960287010840381, phi_a_st: 0.16274992760684462, phi_a_sw: 0.13893227875014932, dphi_t_st: 0.03302825268930638, dphi_il: 0.08689443992024103, dphi_k_st: -0.17859516141033188, dphi_a_st: 0.002990424041079051, dphi_a_sw: 0.022425672665350692, bias: -0.416501872237749}
      swing_ankle: {phi_a_sw: -0.0371005576460385, dphi_a_sw: 0.060451762393399174, bias: -0.025283318758677814}
      hip_adduction: {phi_a_st: -0.011071700917843317, dphi_a_st: 0.08205980371744197, phi_roll: -0.0292368884415834, phi_yaw: -0.09326718285739226, phi_add: 0.0531112195758043, dphi_roll: 0.3149023661757556, dphi_yaw: 0.07951162349383695, dphi_add: 0.03501356379652569, bias: 0.15088422696226728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420154349963822, inter_leg: 1.1252212260280694, stance_knee: 0.9654732559862589, swing_knee: 1.029882774206652, stance_ankle: 0.9832166794639291, swing_ankle: 0.9828553719189833, hip_adduction: 1.0247359168575605}
    pd_gains:
      upper_body: {kp: 36.793448370003325, kd: 1.0570329325902994}
      inter_leg: {kp: 28.061047114053324, kd: 0.18566365805369017}
      stance_knee: {kp: 39.636871431538104, kd: 1.2656874683541532}
      swing_knee: {kp: 2.6952972478838126, kd: 0.07997224500969884}
      stance_ankle: {kp: 34.436740642685216, kd: 0.46097619219714747}
      swing_ankle: {kp: 6.694241003188826, kd: 0.46884665629850203}
      hip_adduction: {kp: 15.562109881230732, kd: 1.0967718356936011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09687356758189875, phi_a_st: 0.09020799995992329, dphi_b: -0.17509018866477583, dphi_k_st: 0.061264422695063325, dphi_k_sw: 0.05846978453228913, dphi_a_st: -0.0774646434983226, bias: -0.24322132209530686}
      inter_leg: {phi_t_st: 0.12746604032031517, phi_il: 0.04766501819912087, phi_k_st: 0.025613524101417963, phi_k_sw: -0.0755514817429374, phi_a_st: -0.00016209311082291018, dphi_il: -0.26301099596190025, bias: 0.7085388254312844}
      stance_knee: {phi_k_st: -0.16852386559832858, dphi_k_st: 0.03261443660391862, bias: 0.10344109679244001}
      swing_knee: {phi_k_sw: 0.05720789642170719, dphi_k_sw: -0.08270867424705466, bias: -0.08808281647856007}
      stance_ankle: {phi_b: -0.020286442829126942, phi_k_st: -0.06377803843526851, phi_a_st: 0.1654290662849289, phi_a_sw: 0.13969992294316386, dphi_t_st: 0.033355100759050446, dphi_il: 0.053727051836074464, dphi_k_st: -0.13508340001894634, dphi_a_st: 0.015758172146755546, dphi_a_sw: 0.03466889956198771, bias: -0.39144825596665334}
      swing_ankle: {phi_a_sw: -0.06744824121859662, dphi_a_sw: 0.013490952760250214, bias: -0.02533234770036027}
      hip_adduction: {phi_a_st: -0.008612274836788909, dphi_a_st: 0.06708131993875, phi_roll: 0.0037235149283834515, phi_yaw: -0.09523927790072259, phi_add: 0.06536681993795165, dphi_roll: 0.3018942065548402, dphi_yaw: 0.0553507148867242, dphi_add: 0.049896922016987456, bias: 0.16794582908764527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94350571117851, inter_leg: 1.1441901686730591, stance_knee: 0.963732118943817, swing_knee: 1.0437130456089172, stance_ankle: 1.000343060051651, swing_ankle: 0.9841919222404889, hip_adduction: 1.0180392016885673}
    pd_gains:
      upper_body: {kp: 36.82569524673809, kd: 1.0714941992179314}
      inter_leg: {kp: 28.06569679469368, kd: 0.2393169157685176}
      stance_knee: {kp: 39.63664544670696, kd: 1.2531333168914154}
      swing_knee: {kp: 2.714036252593947, kd: 0.07561249238480539}
      stance_ankle: {kp: 34.4306840601166, kd: 0.4739396580310754}
      swing_ankle: {kp: 6.722649622533272, kd: 0.4553050195949894}
      hip_adduction: {kp: 15.575012862316015, kd: 1.1205929954696878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10200411879821805, phi_a_st: 0.057264661169609446, dphi_b: -0.141470700290455, dphi_k_st: 0.06667200017328725, dphi_k_sw: 0.10074912087718296, dphi_a_st: -0.07758111501506249, bias: -0.24435750035491172}
      inter_leg: {phi_t_st: 0.11210335631538967, phi_il: -0.0013596391046514075, phi_k_st: 0.011097334627888599, phi_k_sw: -0.03743912682229028, phi_a_st: 0.01157673121510643, dphi_il: -0.23310114789263212, bias: 0.7133980876636004}
      stance_knee: {phi_k_st: -0.17388944523148472, dphi_k_st: 0.046899025410837285, bias: 0.12516463669062813}
      swing_knee: {phi_k_sw: 0.07872693570498929, dphi_k_sw: -0.05854954972726681, bias: -0.08195459800528368}
      stance_ankle: {phi_b: -0.044467872896752886, phi_k_st: -0.05782231447473725, phi_a_st: 0.22230225032609666, phi_a_sw: 0.14423998724438855, dphi_t_st: 0.03803475519499017, dphi_il: 0.06497702621371286, dphi_k_st: -0.18184723461145919, dphi_a_st: 0.02055441806894759, dphi_a_sw: 0.0506689510988277, bias: -0.38916179534251816}
      swing_ankle: {phi_a_sw: -0.042765298088398074, dphi_a_sw: 0.04394673142673366, bias: -0.04199731014032733}
      hip_adduction: {phi_a_st: 0.0016259878828667291, dphi_a_st: 0.09381952897626276, phi_roll: -0.00645648230241151, phi_yaw: -0.07706628940108488, phi_add: 0.05683341096223132, dphi_roll: 0.28857799504063775, dphi_yaw: 0.05555460936081525, dphi_add: 0.04905452211801945, bias: 0.1284121161467443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9629876707919454, inter_leg: 1.1034339506261572, stance_knee: 0.9792851084861822, swing_knee: 1.0417446551654106, stance_ankle: 1.0001919466082596, swing_ankle: 0.9763423929319353, hip_adduction: 1.0302033088669975}
    pd_gains:
      upper_body: {kp: 36.79598747672983, kd: 1.057278541981908}
      inter_leg: {kp: 28.063628487288565, kd: 0.1881427756395393}
      stance_knee: {kp: 39.61925540577203, kd: 1.2817385930573655}
      swing_knee: {kp: 2.6911767286594084, kd: 0.08347215281148218}
      stance_ankle: {kp: 34.4410002978225, kd: 0.4706288882189532}
      swing_ankle: {kp: 6.717193087715024, kd: 0.47035305447948955}
      hip_adduction: {kp: 15.587128659470622, kd: 1.0863247725049616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09712831975750873, phi_a_st: 0.08586972565266078, dphi_b: -0.14682016253838548, dphi_k_st: 0.043074856475763756, dphi_k_sw: 0.0664662798832506, dphi_a_st: -0.07824325338519957, bias: -0.2408838701110649}
      inter_leg: {phi_t_st: 0.12956698034467062, phi_il: 0.0607942109252984, phi_k_st: 0.03591259336039168, phi_k_sw: -0.039812983853390806, phi_a_st: -0.0002291474429997921, dphi_il: -0.21820655790459476, bias: 0.6918756523940676}
      stance_knee: {phi_k_st: -0.09814996918738629, dphi_k_st: 0.037467345179373494, bias: 0.1072413113371341}
      swing_knee: {phi_k_sw: 0.0762268050528223, dphi_k_sw: -0.07213505713004262, bias: -0.09879328698017424}
      stance_ankle: {phi_b: -0.046949568742813114, phi_k_st: -0.07520792983775478, phi_a_st: 0.1540934186657747, phi_a_sw: 0.1423979348991274, dphi_t_st: 0.043673886983689805, dphi_il: 0.054159817476769116, dphi_k_st: -0.15116366257151945, dphi_a_st: 0.009469050161535675, dphi_a_sw: 0.06796908511228826, bias: -0.39406640296074863}
      swing_ankle: {phi_a_sw: -0.05003468970515768, dphi_a_sw: 0.061261036006369785, bias: -0.03675456296364767}
      hip_adduction: {phi_a_st: 0.07122192435645378, dphi_a_st: 0.08016974426569799, phi_roll: 0.01370664034561175, phi_yaw: -0.10265149788583483, phi_add: 0.07161938208806987, dphi_roll: 0.293868463858498, dphi_yaw: 0.08183472722252598, dphi_add: 0.04559759777545707, bias: 0.15424981768635715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546973973780514, inter_leg: 1.137323197273731, stance_knee: 0.9548313331479854, swing_knee: 1.0348315206974295, stance_ankle: 0.9788583792585408, swing_ankle: 0.9966751552329668, hip_adduction: 1.0267021413097102}
    pd_gains:
      upper_body: {kp: 36.77645762031601, kd: 1.0845829559548057}
      inter_leg: {kp: 28.069298663754626, kd: 0.19016766203277402}
      stance_knee: {kp: 39.61763391035025, kd: 1.289564292611858}
      swing_knee: {kp: 2.6872674541387505, kd: 0.07933017102408219}
      stance_ankle: {kp: 34.44085911895966, kd: 0.46749418116124974}
      swing_ankle: {kp: 6.722396818891607, kd: 0.4483654342166403}
      hip_adduction: {kp: 15.593939337716973, kd: 1.1067107912158582}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09821976112842883, phi_a_st: 0.09067438083448594, dphi_b: -0.14190207897696033, dphi_k_st: 0.07087920279036573, dphi_k_sw: 0.07561429023823384, dphi_a_st: -0.07986484051482033, bias: -0.2427781664860401}
      inter_leg: {phi_t_st: 0.14881158620209392, phi_il: 0.06256155649448197, phi_k_st: 0.03199847630635766, phi_k_sw: -0.05743569471697509, phi_a_st: -0.019961129972609733, dphi_il: -0.2144246390168079, bias: 0.7107054354466383}
      stance_knee: {phi_k_st: -0.12840958649925474, dphi_k_st: 0.032918629284394506, bias: 0.12688172374400655}
      swing_knee: {phi_k_sw: 0.05871319422501224, dphi_k_sw: -0.080582945320923, bias: -0.08378345832315157}
      stance_ankle: {phi_b: -0.03845306265687751, phi_k_st: -0.05392142135532988, phi_a_st: 0.2050340926786028, phi_a_sw: 0.1221886586794252, dphi_t_st: 0.04091328220772639, dphi_il: 0.0721079829206475, dphi_k_st: -0.13440431608514197, dphi_a_st: 0.022466364527134006, dphi_a_sw: 0.042090904351323045, bias: -0.4083137759040621}
      swing_ankle: {phi_a_sw: -0.04805285785111981, dphi_a_sw: 0.06286069613335285, bias: -0.037336587424786356}
      hip_adduction: {phi_a_st: 0.07316097058737075, dphi_a_st: 0.09331435547011649, phi_roll: -0.025548412887351594, phi_yaw: -0.06942840636284023, phi_add: 0.07449702078503986, dphi_roll: 0.2937239275991663, dphi_yaw: 0.053567483099093094, dphi_add: 0.029666427007505738, bias: 0.1530363152744713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9239028978854344, inter_leg: 1.1351030638433963, stance_knee: 0.9580466913785997, swing_knee: 1.0534353286648397, stance_ankle: 1.0073032070483097, swing_ankle: 0.959929312316839, hip_adduction: 1.0172194610487206}
    pd_gains:
      upper_body: {kp: 36.81491761641424, kd: 1.0423700333682142}
      inter_leg: {kp: 28.0709958115845, kd: 0.23410564906286166}
      stance_knee: {kp: 39.63830024085332, kd: 1.284220567933202}
      swing_knee: {kp: 2.7229927623405232, kd: 0.036702837924794035}
      stance_ankle: {kp: 34.452204507146746, kd: 0.4742921974833406}
      swing_ankle: {kp: 6.698935691619822, kd: 0.4447794687878777}
      hip_adduction: {kp: 15.57996464790406, kd: 1.099496611658885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09719699448229727, phi_a_st: 0.09423317997909267, dphi_b: -0.15110968090181248, dphi_k_st: 0.09987669490597745, dphi_k_sw: 0.11609391310149175, dphi_a_st: -0.07277292406031546, bias: -0.239597242588041}
      inter_leg: {phi_t_st: 0.1395604533577702, phi_il: 0.061299160437517784, phi_k_st: 0.031070876905904675, phi_k_sw: -0.05783311486894833, phi_a_st: -0.006916194454032407, dphi_il: -0.2657272018450557, bias: 0.695094607852335}
      stance_knee: {phi_k_st: -0.12225536180970002, dphi_k_st: 0.029590409576533132, bias: 0.1135902406358292}
      swing_knee: {phi_k_sw: 0.10994073458064205, dphi_k_sw: -0.09688373355492616, bias: -0.12366108997459865}
      stance_ankle: {phi_b: -0.03406147300682511, phi_k_st: -0.05407727211810337, phi_a_st: 0.21683492346110544, phi_a_sw: 0.1287216355782532, dphi_t_st: 0.012200072377616637, dphi_il: 0.049247911721785616, dphi_k_st: -0.15183626274634973, dphi_a_st: 0.024147589889744924, dphi_a_sw: 0.03900199125400161, bias: -0.4229129628203854}
      swing_ankle: {phi_a_sw: -0.015933883295649078, dphi_a_sw: 0.03658273566787413, bias: -0.04075252702201955}
      hip_adduction: {phi_a_st: 0.035100261762940135, dphi_a_st: 0.0685558663338294, phi_roll: 0.013816956207837666, phi_yaw: -0.06150305610313294, phi_add: 0.08707076241610774, dphi_roll: 0.248349018521365, dphi_yaw: 0.056524688011348106, dphi_add: 0.028265822920854097, bias: 0.1613515359664393}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390686830474126, inter_leg: 1.110355813226137, stance_knee: 0.9727107761966651, swing_knee: 1.0380108181611822, stance_ankle: 0.9915212648509947, swing_ankle: 0.9614872919705474, hip_adduction: 0.9891106318475089}
    pd_gains:
      upper_body: {kp: 36.850781009885836, kd: 1.0560487811446737}
      inter_leg: {kp: 28.06064115059538, kd: 0.239208096236309}
      stance_knee: {kp: 39.64292736769407, kd: 1.2611631594330042}
      swing_knee: {kp: 2.7078425665152466, kd: 0.07435448894280072}
      stance_ankle: {kp: 34.43858124053143, kd: 0.4765025419404591}
      swing_ankle: {kp: 6.7112481574795435, kd: 0.44406446172312136}
      hip_adduction: {kp: 15.57404972741363, kd: 1.095297907417956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12101963998398999, phi_a_st: 0.08813616162322876, dphi_b: -0.14334676745398567, dphi_k_st: 0.09426154749168562, dphi_k_sw: 0.08888096410226312, dphi_a_st: -0.06081538482944088, bias: -0.2527162457920524}
      inter_leg: {phi_t_st: 0.12916241974552534, phi_il: 0.05124106703255835, phi_k_st: 0.037416008100051565, phi_k_sw: -0.059756056077332954, phi_a_st: -0.01583145405294209, dphi_il: -0.24766430597109967, bias: 0.6888827907258188}
      stance_knee: {phi_k_st: -0.12047042939336085, dphi_k_st: 0.04016589496964921, bias: 0.09936020151699623}
      swing_knee: {phi_k_sw: 0.1074540974326367, dphi_k_sw: -0.07492037479374818, bias: -0.0864220265057118}
      stance_ankle: {phi_b: -0.034245927133098104, phi_k_st: -0.07126323644104299, phi_a_st: 0.18751167139847255, phi_a_sw: 0.0963290042425733, dphi_t_st: 0.029804634827341032, dphi_il: 0.05615376584927641, dphi_k_st: -0.1570719838291669, dphi_a_st: 0.006011254777474624, dphi_a_sw: 0.06561403175794477, bias: -0.4116070096878621}
      swing_ankle: {phi_a_sw: -0.057177401608962466, dphi_a_sw: 0.05280545318763266, bias: -0.039236383599631566}
      hip_adduction: {phi_a_st: 0.013089341125989093, dphi_a_st: 0.06800750018222, phi_roll: 0.02459671966623625, phi_yaw: -0.1106148513453289, phi_add: 0.07345268843692794, dphi_roll: 0.2918512937185954, dphi_yaw: 0.04853486942526652, dphi_add: 0.018089618281847082, bias: 0.17144394581884861}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313326625438586, inter_leg: 1.1339630336949795, stance_knee: 0.9517626415433649, swing_knee: 1.0597252403128665, stance_ankle: 0.9694945947781997, swing_ankle: 0.9737879810424768, hip_adduction: 1.0088395027552337}
    pd_gains:
      upper_body: {kp: 36.82239102762964, kd: 1.0690292859121076}
      inter_leg: {kp: 28.070483617875933, kd: 0.22561129164866156}
      stance_knee: {kp: 39.624520467727464, kd: 1.3047834000718606}
      swing_knee: {kp: 2.7147264488702834, kd: 0.08276495021001207}
      stance_ankle: {kp: 34.43520585631995, kd: 0.4707299427609859}
      swing_ankle: {kp: 6.700036914796806, kd: 0.45161986609389315}
      hip_adduction: {kp: 15.541934313202773, kd: 1.0983964060535034}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09886995090015868, phi_a_st: 0.05290489046403481, dphi_b: -0.13983664654579422, dphi_k_st: 0.056926487101672495, dphi_k_sw: 0.10171822215477032, dphi_a_st: -0.07256090473968703, bias: -0.23973144176669112}
      inter_leg: {phi_t_st: 0.12226521675660891, phi_il: 0.019746961245885573, phi_k_st: 0.028714788212275123, phi_k_sw: -0.04056337050206344, phi_a_st: -0.02421036363817257, dphi_il: -0.24043747211007718, bias: 0.7099282148248474}
      stance_knee: {phi_k_st: -0.12559766340648548, dphi_k_st: 0.04020429473728961, bias: 0.12681871391290758}
      swing_knee: {phi_k_sw: 0.10912002455786952, dphi_k_sw: -0.09058626956832116, bias: -0.0665474923226591}
      stance_ankle: {phi_b: -0.023769205704478182, phi_k_st: -0.05041450002854406, phi_a_st: 0.21898858483761688, phi_a_sw: 0.12340854636269834, dphi_t_st: 0.008572011962512324, dphi_il: 0.046190266162050214, dphi_k_st: -0.1837813012494641, dphi_a_st: 0.01890633981865922, dphi_a_sw: 0.040258088436968154, bias: -0.4276122835810416}
      swing_ankle: {phi_a_sw: -0.04339803600643128, dphi_a_sw: 0.036521003047389144, bias: -0.010575043706850216}
      hip_adduction: {phi_a_st: 0.03908657947148561, dphi_a_st: 0.07305870414340307, phi_roll: 0.006078315287194236, phi_yaw: -0.0743043875982715, phi_add: 0.09304322172789782, dphi_roll: 0.25526927997416776, dphi_yaw: 0.060825931640154596, dphi_add: 0.01591559149870466, bias: 0.1652506534094125}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432850159822024, inter_leg: 1.1281497708768218, stance_knee: 0.9505390613796598, swing_knee: 1.0250883724335544, stance_ankle: 0.9760876020230828, swing_ankle: 0.9560786519558933, hip_adduction: 1.041821261936069}
    pd_gains:
      upper_body: {kp: 36.786101836154195, kd: 1.0536799831853945}
      inter_leg: {kp: 28.073725562229793, kd: 0.20770053240553088}
      stance_knee: {kp: 39.64286394807583, kd: 1.2806757210933815}
      swing_knee: {kp: 2.6893450760430544, kd: 0.07195210315722984}
      stance_ankle: {kp: 34.44542574650565, kd: 0.47252973294698225}
      swing_ankle: {kp: 6.725774494517621, kd: 0.44594684684750713}
      hip_adduction: {kp: 15.523529668973419, kd: 1.115779010117172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0885646008501862, phi_a_st: 0.07485524950900994, dphi_b: -0.1234353130509977, dphi_k_st: 0.08766622746025503, dphi_k_sw: 0.10297366275403085, dphi_a_st: -0.07813841241184234, bias: -0.2371055667892247}
      inter_leg: {phi_t_st: 0.1391153286681614, phi_il: 0.06565629173187972, phi_k_st: 0.0562913868505827, phi_k_sw: -0.04897235301602656, phi_a_st: -0.026552790338529076, dphi_il: -0.23133843867620074, bias: 0.6815588207377629}
      stance_knee: {phi_k_st: -0.11957660612841446, dphi_k_st: 0.03420035116132371, bias: 0.11520915091021453}
      swing_knee: {phi_k_sw: 0.09765270575999238, dphi_k_sw: -0.0722810395453102, bias: -0.09567019758487613}
      stance_ankle: {phi_b: -0.021143325215683326, phi_k_st: -0.0542467803968851, phi_a_st: 0.17468743687441068, phi_a_sw: 0.09579740833756327, dphi_t_st: 0.026269547072493384, dphi_il: 0.0506801441884068, dphi_k_st: -0.16759268314658984, dphi_a_st: 0.011053686236307526, dphi_a_sw: 0.03875108210142651, bias: -0.4194337116449142}
      swing_ankle: {phi_a_sw: -0.05007301907124253, dphi_a_sw: 0.03271915325979531, bias: -0.027112946627365526}
      hip_adduction: {phi_a_st: 0.037386704775638796, dphi_a_st: 0.07435755702655336, phi_roll: 0.015638269122087385, phi_yaw: -0.09151643916361152, phi_add: 0.10183187745283705, dphi_roll: 0.29407140235257107, dphi_yaw: 0.05828387515956992, dphi_add: 0.045132785560998936, bias: 0.18384564504386222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9741604219337794, inter_leg: 1.1213946980151481, stance_knee: 0.9994928685091716, swing_knee: 1.0625339904156657, stance_ankle: 0.9797181844349906, swing_ankle: 0.955182882692478, hip_adduction: 1.0099050147230146}
    pd_gains:
      upper_body: {kp: 36.78854508346943, kd: 1.044334806145777}
      inter_leg: {kp: 28.04971676916554, kd: 0.22698223284681782}
      stance_knee: {kp: 39.60228718566019, kd: 1.2759199091440294}
      swing_knee: {kp: 2.6943468958057335, kd: 0.08173203812459498}
      stance_ankle: {kp: 34.43416721731078, kd: 0.45747421634189034}
      swing_ankle: {kp: 6.723627336817967, kd: 0.4450887374570131}
      hip_adduction: {kp: 15.5441985596441, kd: 1.0990504147920699}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11002598683811567, phi_a_st: 0.08562202493958636, dphi_b: -0.12105260841572071, dphi_k_st: 0.08098347024708062, dphi_k_sw: 0.07164279364421804, dphi_a_st: -0.06682063978062061, bias: -0.22497641010646915}
      inter_leg: {phi_t_st: 0.15031824664796797, phi_il: 0.09091353227028842, phi_k_st: 0.025888665191923604, phi_k_sw: -0.0256411827514347, phi_a_st: 0.003330691360795765, dphi_il: -0.23493283711699553, bias: 0.6718216536910282}
      stance_knee: {phi_k_st: -0.12253203118878023, dphi_k_st: 0.041455050211528524, bias: 0.14009678933886116}
      swing_knee: {phi_k_sw: 0.12405408414356135, dphi_k_sw: -0.061160181284825706, bias: -0.09307156833305485}
      stance_ankle: {phi_b: -0.021884109874004264, phi_k_st: -0.05495305624155697, phi_a_st: 0.15841946151621675, phi_a_sw: 0.14150889525845467, dphi_t_st: 0.01775124533911201, dphi_il: 0.05990185921627987, dphi_k_st: -0.15045847058539225, dphi_a_st: 0.022957283515133306, dphi_a_sw: 0.04006961496273711, bias: -0.42162177637117176}
      swing_ankle: {phi_a_sw: -0.05763606080024479, dphi_a_sw: 0.022062962057496246, bias: -0.03907340092691459}
      hip_adduction: {phi_a_st: 0.06093605960851114, dphi_a_st: 0.08599467605697163, phi_roll: -0.024394346688877435, phi_yaw: -0.07319569091808738, phi_add: 0.06446235164319182, dphi_roll: 0.30617771169230357, dphi_yaw: 0.029154477288230896, dphi_add: 0.026814313553646264, bias: 0.14817183275037088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9315320361265783, inter_leg: 1.151072123693709, stance_knee: 0.9718165742300969, swing_knee: 1.0420800945906035, stance_ankle: 0.9736635982695956, swing_ankle: 0.9777106820013375, hip_adduction: 1.041581854107551}
    pd_gains:
      upper_body: {kp: 36.7892008939584, kd: 1.0636069047435301}
      inter_leg: {kp: 28.059543595298724, kd: 0.21782433899130163}
      stance_knee: {kp: 39.626486969970436, kd: 1.3012967870556713}
      swing_knee: {kp: 2.7042125913985644, kd: 0.07499408807159841}
      stance_ankle: {kp: 34.441485713938604, kd: 0.47129001744790144}
      swing_ankle: {kp: 6.7200415117481835, kd: 0.4474941159163776}
      hip_adduction: {kp: 15.530664543018498, kd: 1.1169840532235664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10706495796477915, phi_a_st: 0.043607919025346505, dphi_b: -0.1687579058006001, dphi_k_st: 0.04972791458148701, dphi_k_sw: 0.10345742297799444, dphi_a_st: -0.06177682372368244, bias: -0.22625110573830212}
      inter_leg: {phi_t_st: 0.12126327163575419, phi_il: 0.0055046352262530214, phi_k_st: 0.017037412469831505, phi_k_sw: -0.03174843992485654, phi_a_st: -0.023574765379189084, dphi_il: -0.2393712361217311, bias: 0.6879747497634242}
      stance_knee: {phi_k_st: -0.18710523455017186, dphi_k_st: 0.04905277550745391, bias: 0.1297243089363067}
      swing_knee: {phi_k_sw: 0.07362336806730714, dphi_k_sw: -0.08781334738544141, bias: -0.088499969795245}
      stance_ankle: {phi_b: -0.017997629941150495, phi_k_st: -0.0640938175023766, phi_a_st: 0.22606172286657494, phi_a_sw: 0.0905239379333142, dphi_t_st: 0.030307325689938443, dphi_il: 0.040046194099112704, dphi_k_st: -0.16930716897705236, dphi_a_st: 0.011691799520870348, dphi_a_sw: 0.04484043960718628, bias: -0.39266329374731973}
      swing_ankle: {phi_a_sw: -0.04145691120340261, dphi_a_sw: 0.04179725068982808, bias: -0.017518504838278506}
      hip_adduction: {phi_a_st: 0.07328002759225886, dphi_a_st: 0.09449848499944784, phi_roll: 0.024334814818716875, phi_yaw: -0.08397127985784515, phi_add: 0.06364837931315322, dphi_roll: 0.29677661348542544, dphi_yaw: 0.07437509472494139, dphi_add: 0.017885528268978414, bias: 0.16505620249041644}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9760469192920237, inter_leg: 1.12170730955482, stance_knee: 0.960847942869904, swing_knee: 1.036295221789555, stance_ankle: 0.9849712821813149, swing_ankle: 0.9599253342016075, hip_adduction: 1.0322501307526353}
    pd_gains:
      upper_body: {kp: 36.77543365296766, kd: 1.0494005251052305}
      inter_leg: {kp: 28.071813819883467, kd: 0.19852638987744148}
      stance_knee: {kp: 39.62504441565219, kd: 1.2664321816638189}
      swing_knee: {kp: 2.689397805207369, kd: 0.09254432926178228}
      stance_ankle: {kp: 34.4354186377566, kd: 0.4586696210895319}
      swing_ankle: {kp: 6.726250246360289, kd: 0.4434849587727839}
      hip_adduction: {kp: 15.592560206336973, kd: 1.073109416263378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11362838199273598, phi_a_st: 0.09724845983747801, dphi_b: -0.11466275422986134, dphi_k_st: 0.08930771809228145, dphi_k_sw: 0.08636545935732073, dphi_a_st: -0.07597801860680235, bias: -0.24382584749793543}
      inter_leg: {phi_t_st: 0.15013252566034566, phi_il: 0.03304335049802277, phi_k_st: 0.03228472260060663, phi_k_sw: -0.0521380150152485, phi_a_st: -0.024655558012054404, dphi_il: -0.22279034316106444, bias: 0.6705307700278974}
      stance_knee: {phi_k_st: -0.12204929809337474, dphi_k_st: 0.037151873451057665, bias: 0.14852036583456818}
      swing_knee: {phi_k_sw: 0.11765607479654858, dphi_k_sw: -0.11109294533578856, bias: -0.08996634236804904}
      stance_ankle: {phi_b: -0.0042461781013177335, phi_k_st: -0.07814597255920647, phi_a_st: 0.16231981326628525, phi_a_sw: 0.12450851298905723, dphi_t_st: 0.009866935298509896, dphi_il: 0.05879798416057966, dphi_k_st: -0.1300332345947303, dphi_a_st: 0.018115977503929476, dphi_a_sw: 0.04803539681232202, bias: -0.39750563842829373}
      swing_ankle: {phi_a_sw: -0.05453959671816098, dphi_a_sw: 0.034832814051916024, bias: -0.03419879477021116}
      hip_adduction: {phi_a_st: 0.052218815930919385, dphi_a_st: 0.08549837736923169, phi_roll: -0.022968446424071413, phi_yaw: -0.07400768658041536, phi_add: 0.07282791458998486, dphi_roll: 0.29946571825836005, dphi_yaw: 0.05807506169706943, dphi_add: 0.04460966240385278, bias: 0.1529330554835797}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9605531193065354, inter_leg: 1.1166107637459781, stance_knee: 0.9932010532053818, swing_knee: 1.0393452485159596, stance_ankle: 0.9801180106698264, swing_ankle: 0.9730701441532446, hip_adduction: 1.0236430306848763}
    pd_gains:
      upper_body: {kp: 36.7762440477384, kd: 1.0335991000197557}
      inter_leg: {kp: 28.06654888869148, kd: 0.23286830495233943}
      stance_knee: {kp: 39.60891696046944, kd: 1.2810276765083979}
      swing_knee: {kp: 2.6920152393530423, kd: 0.07567018625060822}
      stance_ankle: {kp: 34.435190866056274, kd: 0.45896794719046996}
      swing_ankle: {kp: 6.734082309799444, kd: 0.4684011951452122}
      hip_adduction: {kp: 15.586041355554146, kd: 1.0987977945200271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10667110380114944, phi_a_st: 0.09086971471999493, dphi_b: -0.1401084973402072, dphi_k_st: 0.08512773049344433, dphi_k_sw: 0.06937272426643395, dphi_a_st: -0.06755439160094842, bias: -0.23586606381083755}
      inter_leg: {phi_t_st: 0.13701339024655043, phi_il: 0.08064067187506038, phi_k_st: 0.03575854156593134, phi_k_sw: -0.029571951973268274, phi_a_st: 0.00789971774029939, dphi_il: -0.22334144289961272, bias: 0.6768838988035926}
      stance_knee: {phi_k_st: -0.1510706721137572, dphi_k_st: 0.030856169787785815, bias: 0.1400907239679853}
      swing_knee: {phi_k_sw: 0.09944516180509942, dphi_k_sw: -0.08476642606269225, bias: -0.09195563422342187}
      stance_ankle: {phi_b: -0.03284130227442999, phi_k_st: -0.05798270490693763, phi_a_st: 0.16432027795210896, phi_a_sw: 0.11424677971862245, dphi_t_st: 0.008964156454406444, dphi_il: 0.06371299138327505, dphi_k_st: -0.14895933450823132, dphi_a_st: 0.00899019202522778, dphi_a_sw: 0.033164929276163366, bias: -0.3943872208071234}
      swing_ankle: {phi_a_sw: -0.06112934087275122, dphi_a_sw: 0.04584539680477544, bias: -0.03590414223637126}
      hip_adduction: {phi_a_st: 0.07105832469497655, dphi_a_st: 0.05583308384023285, phi_roll: -0.024332979152796433, phi_yaw: -0.07954190684393156, phi_add: 0.0728282746339433, dphi_roll: 0.2667429482942331, dphi_yaw: 0.04504611899998247, dphi_add: 0.044763985411284034, bias: 0.15231234934548957}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9426280773100177, inter_leg: 1.1300266672850319, stance_knee: 0.9820437158323359, swing_knee: 1.0302128269123974, stance_ankle: 0.990595371070051, swing_ankle: 0.960747607404719, hip_adduction: 1.0265840499120853}
    pd_gains:
      upper_body: {kp: 36.780025023214804, kd: 1.056302635677772}
      inter_leg: {kp: 28.021807608603673, kd: 0.23779725816490566}
      stance_knee: {kp: 39.64341859293642, kd: 1.2755482804019789}
      swing_knee: {kp: 2.6945684695206995, kd: 0.08042073267296594}
      stance_ankle: {kp: 34.44535811812318, kd: 0.45884192267657004}
      swing_ankle: {kp: 6.7280535263840315, kd: 0.4606917629280702}
      hip_adduction: {kp: 15.528061666536278, kd: 1.1082487262258547}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0942022205539983, phi_a_st: 0.08808883889149353, dphi_b: -0.13404052102452657, dphi_k_st: 0.08108988160304191, dphi_k_sw: 0.08752427206619601, dphi_a_st: -0.0743585414572968, bias: -0.2373151219080606}
      inter_leg: {phi_t_st: 0.13012566615594817, phi_il: 0.07054518636239339, phi_k_st: 0.018459120490180073, phi_k_sw: -0.05692925300535716, phi_a_st: -0.013063335829898728, dphi_il: -0.246479375066213, bias: 0.6675698970521061}
      stance_knee: {phi_k_st: -0.11005874625300145, dphi_k_st: 0.028023150401297048, bias: 0.09177495027405361}
      swing_knee: {phi_k_sw: 0.10096809088141265, dphi_k_sw: -0.09183052994479081, bias: -0.09215664105720359}
      stance_ankle: {phi_b: -0.01117231830866432, phi_k_st: -0.06436250287717174, phi_a_st: 0.1720542222370084, phi_a_sw: 0.09032590203708861, dphi_t_st: 0.016386560772306047, dphi_il: 0.055144672636427944, dphi_k_st: -0.17129036418315075, dphi_a_st: 0.00708082485784282, dphi_a_sw: 0.043235023731497325, bias: -0.41627535118681014}
      swing_ankle: {phi_a_sw: -0.04477388993584093, dphi_a_sw: 0.06659926932979761, bias: -0.0185712807067378}
      hip_adduction: {phi_a_st: 0.023141962186052047, dphi_a_st: 0.07078201374965976, phi_roll: 0.02098192821387096, phi_yaw: -0.07839295856859935, phi_add: 0.10880104581066817, dphi_roll: 0.30119076721113963, dphi_yaw: 0.05752199628343757, dphi_add: 0.03262256964534427, bias: 0.1810675342399189}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166828590942486, inter_leg: 1.1401046485091564, stance_knee: 0.9519310119406397, swing_knee: 1.034006287440089, stance_ankle: 0.9650012909265869, swing_ankle: 0.9929168677616339, hip_adduction: 1.010067183693858}
    pd_gains:
      upper_body: {kp: 36.83567211316802, kd: 1.0604403502158042}
      inter_leg: {kp: 28.072864591569406, kd: 0.2122600788272603}
      stance_knee: {kp: 39.633229071828694, kd: 1.2758095704978367}
      swing_knee: {kp: 2.7227396840815703, kd: 0.07122218348930952}
      stance_ankle: {kp: 34.444942016244596, kd: 0.4721951747304668}
      swing_ankle: {kp: 6.709624244479763, kd: 0.44401219548000653}
      hip_adduction: {kp: 15.554485071324414, kd: 1.1150560537577203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10771873577505515, phi_a_st: 0.061314892891525946, dphi_b: -0.11712469312398047, dphi_k_st: 0.0585695950929788, dphi_k_sw: 0.0836654846207025, dphi_a_st: -0.0876308021486725, bias: -0.23475487726518984}
      inter_leg: {phi_t_st: 0.14059992007527908, phi_il: 0.04374411405682421, phi_k_st: 0.060199689620512115, phi_k_sw: -0.038083240476857586, phi_a_st: -0.02633615035380646, dphi_il: -0.23530303204348554, bias: 0.7027502211742703}
      stance_knee: {phi_k_st: -0.1540686125000274, dphi_k_st: 0.03406936921253875, bias: 0.11059579603963572}
      swing_knee: {phi_k_sw: 0.0686087977390606, dphi_k_sw: -0.07577194661834329, bias: -0.1033529762432066}
      stance_ankle: {phi_b: -0.011443453751575043, phi_k_st: -0.053945800132019, phi_a_st: 0.2132501405494787, phi_a_sw: 0.07252311029809823, dphi_t_st: 0.03779870543047088, dphi_il: 0.03348009733655183, dphi_k_st: -0.14657406037917137, dphi_a_st: 0.020308651637716026, dphi_a_sw: 0.049553635374867455, bias: -0.40000723089379564}
      swing_ankle: {phi_a_sw: -0.04467427307708025, dphi_a_sw: 0.025278289679900312, bias: -0.020048961493911267}
      hip_adduction: {phi_a_st: 0.06571817771156793, dphi_a_st: 0.11715456026832675, phi_roll: 0.0060061150944754355, phi_yaw: -0.06392818477325583, phi_add: 0.06603324310904593, dphi_roll: 0.2905439194154534, dphi_yaw: 0.046022467181115634, dphi_add: 0.049428136599463865, bias: 0.1552950091851546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9377473527197377, inter_leg: 1.1472486801045574, stance_knee: 0.9856685297981866, swing_knee: 1.036502140034292, stance_ankle: 0.9950136744493855, swing_ankle: 0.983255212121541, hip_adduction: 1.0309254819825155}
    pd_gains:
      upper_body: {kp: 36.81953093400011, kd: 1.0622519230921024}
      inter_leg: {kp: 28.064019816233145, kd: 0.21438087687610047}
      stance_knee: {kp: 39.6181699182526, kd: 1.282664807269317}
      swing_knee: {kp: 2.7141123188706784, kd: 0.06306913017173103}
      stance_ankle: {kp: 34.457285597281384, kd: 0.4746855742480991}
      swing_ankle: {kp: 6.725310038410693, kd: 0.4744883720567494}
      hip_adduction: {kp: 15.590529263687909, kd: 1.078364948058747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1026933189874469, phi_a_st: 0.06232466587702136, dphi_b: -0.1438901150459087, dphi_k_st: 0.05503180137388055, dphi_k_sw: 0.08658673431567122, dphi_a_st: -0.07560607043016958, bias: -0.24074135918210957}
      inter_leg: {phi_t_st: 0.13849542195832873, phi_il: 0.06316260922367539, phi_k_st: 0.03927548624761503, phi_k_sw: -0.06235623026262557, phi_a_st: -0.00993360800697712, dphi_il: -0.284317476534314, bias: 0.6865333416880277}
      stance_knee: {phi_k_st: -0.13734054244327804, dphi_k_st: 0.04059764633919676, bias: 0.1023262822559146}
      swing_knee: {phi_k_sw: 0.07041214821528655, dphi_k_sw: -0.09469279545662024, bias: -0.10996191764308588}
      stance_ankle: {phi_b: -0.026067319574208558, phi_k_st: -0.04041745613575617, phi_a_st: 0.16636416333067167, phi_a_sw: 0.12650247233403097, dphi_t_st: 0.019856026169915678, dphi_il: 0.05879849950760202, dphi_k_st: -0.16254477218625787, dphi_a_st: 0.0148775811044746, dphi_a_sw: 0.012732709693511613, bias: -0.4096581640650132}
      swing_ankle: {phi_a_sw: -0.04533089512613327, dphi_a_sw: -0.006757796306093953, bias: -0.04516578050475392}
      hip_adduction: {phi_a_st: 0.009280847593272265, dphi_a_st: 0.07336918613176649, phi_roll: 0.01792753032682353, phi_yaw: -0.09744211014349458, phi_add: 0.09456065958804769, dphi_roll: 0.28902200098710623, dphi_yaw: 0.057809967140755064, dphi_add: 0.0415924545761198, bias: 0.15754770422683514}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371838647937505, inter_leg: 1.1292038391679424, stance_knee: 0.9546124921706778, swing_knee: 1.0562602345033283, stance_ankle: 1.0418615562471611, swing_ankle: 0.9764833143287066, hip_adduction: 1.0316036525667835}
    pd_gains:
      upper_body: {kp: 36.786171203758926, kd: 1.0954788613235462}
      inter_leg: {kp: 28.055369650705554, kd: 0.23921834643156029}
      stance_knee: {kp: 39.648584728072514, kd: 1.286527349386796}
      swing_knee: {kp: 2.69446447766249, kd: 0.08529305369345061}
      stance_ankle: {kp: 34.451503727176735, kd: 0.4745822417150352}
      swing_ankle: {kp: 6.737103603469053, kd: 0.4549141275166934}
      hip_adduction: {kp: 15.55051839328712, kd: 1.113659423576224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10837589701499914, phi_a_st: 0.07962998937013802, dphi_b: -0.14897480310845404, dphi_k_st: 0.05981775103397437, dphi_k_sw: 0.08855259263517433, dphi_a_st: -0.0736917782261531, bias: -0.23180922975774104}
      inter_leg: {phi_t_st: 0.126864029722985, phi_il: 0.08436783081059956, phi_k_st: 0.026683657459548565, phi_k_sw: -0.06507187975078056, phi_a_st: -0.009271761866486117, dphi_il: -0.25475650543314327, bias: 0.6838279287148441}
      stance_knee: {phi_k_st: -0.1283342694670301, dphi_k_st: 0.038096270991172194, bias: 0.12292055539815576}
      swing_knee: {phi_k_sw: 0.06401823852767781, dphi_k_sw: -0.05860314648705828, bias: -0.07917592189576664}
      stance_ankle: {phi_b: -0.023413507471850344, phi_k_st: -0.06535248538018551, phi_a_st: 0.15503058685124543, phi_a_sw: 0.12875566882054088, dphi_t_st: 0.016748782476505613, dphi_il: 0.036863548954517385, dphi_k_st: -0.14135823031652872, dphi_a_st: 0.006117740554828218, dphi_a_sw: 0.03450975327397978, bias: -0.41628698665455527}
      swing_ankle: {phi_a_sw: -0.05600821106093818, dphi_a_sw: 0.07670477224721885, bias: -0.0202358598970293}
      hip_adduction: {phi_a_st: 0.002460044208779715, dphi_a_st: 0.06844082675582898, phi_roll: 0.011210913257294217, phi_yaw: -0.11270254386278086, phi_add: 0.08214825633025172, dphi_roll: 0.2682089980112257, dphi_yaw: 0.06983109296487619, dphi_add: 0.028198411101071463, bias: 0.15672504152197014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9521289814271551, inter_leg: 1.1196350538894104, stance_knee: 0.9792885152335505, swing_knee: 1.037996943177727, stance_ankle: 0.9817572128770087, swing_ankle: 0.9694064693296204, hip_adduction: 1.024343713290338}
    pd_gains:
      upper_body: {kp: 36.81723258846591, kd: 1.0415237415548873}
      inter_leg: {kp: 28.0517561492157, kd: 0.24355602721719802}
      stance_knee: {kp: 39.628228007811984, kd: 1.286138745632394}
      swing_knee: {kp: 2.6933267842689714, kd: 0.07864893352433572}
      stance_ankle: {kp: 34.423588792081325, kd: 0.44113781845345473}
      swing_ankle: {kp: 6.701394094992048, kd: 0.4546654761694132}
      hip_adduction: {kp: 15.591601305094468, kd: 1.102372648545912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09451224353771959, phi_a_st: 0.08908039692103219, dphi_b: -0.15069224412035423, dphi_k_st: 0.04460356377452032, dphi_k_sw: 0.06958587073137905, dphi_a_st: -0.07923759085517766, bias: -0.24561493521824385}
      inter_leg: {phi_t_st: 0.14785861947680595, phi_il: 0.0567087887734735, phi_k_st: 0.03642022560327818, phi_k_sw: -0.03998462913872741, phi_a_st: 0.0151638715667958, dphi_il: -0.24236437269474534, bias: 0.6773879963685937}
      stance_knee: {phi_k_st: -0.15345518911468728, dphi_k_st: 0.029136581102540065, bias: 0.13772384801157816}
      swing_knee: {phi_k_sw: 0.06143537613442524, dphi_k_sw: -0.07315323392667919, bias: -0.08693441998049638}
      stance_ankle: {phi_b: -0.03236551667146588, phi_k_st: -0.07379488118318218, phi_a_st: 0.19199379298558847, phi_a_sw: 0.1266389477118228, dphi_t_st: 0.01720857543591697, dphi_il: 0.04425481859994698, dphi_k_st: -0.15023637769240333, dphi_a_st: 0.004392773261909559, dphi_a_sw: 0.05082170791841642, bias: -0.4015581833400901}
      swing_ankle: {phi_a_sw: -0.06107078143319561, dphi_a_sw: 0.03628437218055281, bias: -0.03324280297050496}
      hip_adduction: {phi_a_st: 0.061041315298142544, dphi_a_st: 0.08867726728351039, phi_roll: 0.0014730808566928368, phi_yaw: -0.08630411333393755, phi_add: 0.07197582539365073, dphi_roll: 0.2906513787085845, dphi_yaw: 0.05091204482521677, dphi_add: 0.05693971059796443, bias: 0.12611946754386247}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9667212562489729, inter_leg: 1.099588875086959, stance_knee: 0.9615244936710674, swing_knee: 1.0404566343487607, stance_ankle: 0.9849761941981391, swing_ankle: 0.9692394787819252, hip_adduction: 1.017618848098432}
    pd_gains:
      upper_body: {kp: 36.77702656742313, kd: 1.0396902930410254}
      inter_leg: {kp: 28.074706702782073, kd: 0.2066912843451181}
      stance_knee: {kp: 39.61187302259365, kd: 1.2909540335523224}
      swing_knee: {kp: 2.688942059979565, kd: 0.0791142432717433}
      stance_ankle: {kp: 34.43842250674307, kd: 0.45775696268457666}
      swing_ankle: {kp: 6.724275393329461, kd: 0.44840577960410705}
      hip_adduction: {kp: 15.584064516643036, kd: 1.0783563423363036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10715447889295558, phi_a_st: 0.0628539712485217, dphi_b: -0.13870272510621565, dphi_k_st: 0.04380364391662554, dphi_k_sw: 0.07547161011583875, dphi_a_st: -0.07150883045124105, bias: -0.24567225748881877}
      inter_leg: {phi_t_st: 0.14251281280979888, phi_il: 0.05274620625760946, phi_k_st: 0.035107703463269496, phi_k_sw: -0.06048505945006604, phi_a_st: -0.02667653354479537, dphi_il: -0.2131710251588487, bias: 0.6739186450362373}
      stance_knee: {phi_k_st: -0.15205724315756564, dphi_k_st: 0.033175052411169165, bias: 0.13804629839728388}
      swing_knee: {phi_k_sw: 0.048049314655805794, dphi_k_sw: -0.07808419308810688, bias: -0.07975577607518061}
      stance_ankle: {phi_b: -0.03782116998794093, phi_k_st: -0.07127033581300785, phi_a_st: 0.1694492141899692, phi_a_sw: 0.12210143767197999, dphi_t_st: 0.006708537966199467, dphi_il: 0.058240737311040125, dphi_k_st: -0.13203379823058659, dphi_a_st: 0.010100109427555482, dphi_a_sw: 0.04860650146021859, bias: -0.4131851045785088}
      swing_ankle: {phi_a_sw: -0.06607378533212663, dphi_a_sw: 0.057085823468826916, bias: -0.042796871181055934}
      hip_adduction: {phi_a_st: 0.0023908236832607243, dphi_a_st: 0.08552850777314627, phi_roll: -0.026695146037574353, phi_yaw: -0.08322768551062372, phi_add: 0.07293892417121078, dphi_roll: 0.2566747253179412, dphi_yaw: 0.047929488872133, dphi_add: 0.0426533435513151, bias: 0.156347929482443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336818312240605, inter_leg: 1.126702393438124, stance_knee: 0.9823325560301928, swing_knee: 1.0464308228232073, stance_ankle: 0.9844542700833714, swing_ankle: 0.9752691726575292, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.83902792305093, kd: 1.0698373096789782}
      inter_leg: {kp: 28.09215357085502, kd: 0.22336768625424225}
      stance_knee: {kp: 39.641290164388195, kd: 1.2788196358838493}
      swing_knee: {kp: 2.7010823089194265, kd: 0.08338509289485478}
      stance_ankle: {kp: 34.43398592573275, kd: 0.4699329416355503}
      swing_ankle: {kp: 6.737512523491313, kd: 0.46485141910098804}
      hip_adduction: {kp: 15.571721941048144, kd: 1.1153765290093778}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10807973254659693, phi_a_st: 0.08504258696219884, dphi_b: -0.14534911790006677, dphi_k_st: 0.0582494670364102, dphi_k_sw: 0.08653776198793403, dphi_a_st: -0.08714686516902853, bias: -0.24508649076800118}
      inter_leg: {phi_t_st: 0.13840211220114146, phi_il: 0.021689635222057198, phi_k_st: 0.03376500009383317, phi_k_sw: -0.06467594078696283, phi_a_st: -0.009321687802664737, dphi_il: -0.23835999998215296, bias: 0.6933993661472833}
      stance_knee: {phi_k_st: -0.11416949368047102, dphi_k_st: 0.044835155306094686, bias: 0.1317701777478542}
      swing_knee: {phi_k_sw: 0.07185118061078678, dphi_k_sw: -0.08575270042996126, bias: -0.09056779614335583}
      stance_ankle: {phi_b: -1.8458942127190774e-05, phi_k_st: -0.03414276973622987, phi_a_st: 0.16493686186148487, phi_a_sw: 0.092445470408129, dphi_t_st: 0.04786969701464918, dphi_il: 0.036817224655576006, dphi_k_st: -0.15366927035431488, dphi_a_st: 0.016678885689093807, dphi_a_sw: 0.04493115657482574, bias: -0.3959680252776272}
      swing_ankle: {phi_a_sw: -0.0481975361386156, dphi_a_sw: 0.041368224620681335, bias: -0.022315445046995588}
      hip_adduction: {phi_a_st: 0.07610522144440271, dphi_a_st: 0.0659487087499842, phi_roll: 0.022784201070422026, phi_yaw: -0.10635185005819565, phi_add: 0.08164507724241753, dphi_roll: 0.28895866865731357, dphi_yaw: 0.06302128148758722, dphi_add: 0.053056533943676584, bias: 0.14031323503687002}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429639690522407, inter_leg: 1.1036433385676316, stance_knee: 0.9606875960041266, swing_knee: 1.0330103249962692, stance_ankle: 0.9809224355942596, swing_ankle: 0.962426314484267, hip_adduction: 1.0218675215843078}
    pd_gains:
      upper_body: {kp: 36.783627519879204, kd: 1.0828065192307492}
      inter_leg: {kp: 28.081790843177345, kd: 0.2011067409264667}
      stance_knee: {kp: 39.63221137016958, kd: 1.2756988681858072}
      swing_knee: {kp: 2.699257920245478, kd: 0.08021880709329121}
      stance_ankle: {kp: 34.43322170288553, kd: 0.46245086652940015}
      swing_ankle: {kp: 6.722257937749706, kd: 0.4686304724494721}
      hip_adduction: {kp: 15.601010172758333, kd: 1.0884669019309112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1005810848876893, phi_a_st: 0.07873447412595955, dphi_b: -0.11323474530030396, dphi_k_st: 0.040735854035787646, dphi_k_sw: 0.07794150413094543, dphi_a_st: -0.07754229908097396, bias: -0.24271097836766725}
      inter_leg: {phi_t_st: 0.15532271926577246, phi_il: 0.04259667390071679, phi_k_st: 0.02306703527457707, phi_k_sw: -0.07008871185673407, phi_a_st: -0.013005863306621138, dphi_il: -0.24552522436160512, bias: 0.6831673347756927}
      stance_knee: {phi_k_st: -0.15592106529303665, dphi_k_st: 0.020897809696234344, bias: 0.1425835688098387}
      swing_knee: {phi_k_sw: 0.06143198177668828, dphi_k_sw: -0.08154651143289292, bias: -0.09695786032029585}
      stance_ankle: {phi_b: -0.030003463245063845, phi_k_st: -0.08365753614817137, phi_a_st: 0.17116187594981144, phi_a_sw: 0.12286122656433984, dphi_t_st: 0.02292513035301015, dphi_il: 0.05260224158346056, dphi_k_st: -0.16803051860985496, dphi_a_st: 0.012434552735987332, dphi_a_sw: 0.04877528174391719, bias: -0.4124291022972389}
      swing_ankle: {phi_a_sw: -0.04668895606432163, dphi_a_sw: 0.022109324750845673, bias: -0.03438054602397817}
      hip_adduction: {phi_a_st: 0.016347884086448425, dphi_a_st: 0.08504619154484569, phi_roll: -0.015607312570100148, phi_yaw: -0.09889098760026505, phi_add: 0.06800481131078889, dphi_roll: 0.25190870291773265, dphi_yaw: 0.042790236621333085, dphi_add: 0.05013453600218873, bias: 0.1503533794121862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9655372334008513, inter_leg: 1.126702393438124, stance_knee: 0.9823325560301928, swing_knee: 1.0566700255940846, stance_ankle: 0.9844542700833714, swing_ankle: 0.9730701441532446, hip_adduction: 1.009493354780413}
    pd_gains:
      upper_body: {kp: 36.79058858824046, kd: 1.0920560115768634}
      inter_leg: {kp: 28.050073706623678, kd: 0.23286830495233943}
      stance_knee: {kp: 39.641290164388195, kd: 1.2774610419966355}
      swing_knee: {kp: 2.6920152393530423, kd: 0.08468851585496051}
      stance_ankle: {kp: 34.4518865453334, kd: 0.45896794719046996}
      swing_ankle: {kp: 6.732308497975215, kd: 0.4633540444633856}
      hip_adduction: {kp: 15.538062210032251, kd: 1.0987977945200271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10086425749580023, phi_a_st: 0.08504258696219884, dphi_b: -0.14534911790006677, dphi_k_st: 0.05778625237789165, dphi_k_sw: 0.08653776198793403, dphi_a_st: -0.08714686516902853, bias: -0.23586606381083755}
      inter_leg: {phi_t_st: 0.13153478793356824, phi_il: 0.08064067187506038, phi_k_st: 0.033870219791036764, phi_k_sw: -0.04915023225299714, phi_a_st: -0.018329610184377967, dphi_il: -0.25276557382770853, bias: 0.6933993661472833}
      stance_knee: {phi_k_st: -0.1304418330734227, dphi_k_st: 0.03280728949421347, bias: 0.1317701777478542}
      swing_knee: {phi_k_sw: 0.09944516180509942, dphi_k_sw: -0.05284182527688265, bias: -0.09195563422342187}
      stance_ankle: {phi_b: -0.02399560074095982, phi_k_st: -0.05798270490693763, phi_a_st: 0.16432027795210896, phi_a_sw: 0.092445470408129, dphi_t_st: 0.04786969701464918, dphi_il: 0.036817224655576006, dphi_k_st: -0.1661659736657264, dphi_a_st: 0.015507443566859281, dphi_a_sw: 0.050599659432905814, bias: -0.3959680252776272}
      swing_ankle: {phi_a_sw: -0.058750981038443575, dphi_a_sw: 0.01799621266886305, bias: -0.04249100822295799}
      hip_adduction: {phi_a_st: 0.06035489561903295, dphi_a_st: 0.0659487087499842, phi_roll: 0.022784201070422026, phi_yaw: -0.10635185005819565, phi_add: 0.0726719895098639, dphi_roll: 0.2667429482942331, dphi_yaw: 0.04504611899998247, dphi_add: 0.0301831075352755, bias: 0.15231234934548957}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9351745786508006, inter_leg: 1.1187400496142965, stance_knee: 0.9626081724849614, swing_knee: 1.046020108869424, stance_ankle: 0.9975343246217993, swing_ankle: 0.9612538689279548, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.83902792305093, kd: 1.0546689148676418}
      inter_leg: {kp: 28.09215357085502, kd: 0.22336768625424225}
      stance_knee: {kp: 39.63420528764956, kd: 1.264231034505961}
      swing_knee: {kp: 2.7069661239891287, kd: 0.054617431289224125}
      stance_ankle: {kp: 34.46856730939568, kd: 0.4744404967940193}
      swing_ankle: {kp: 6.737512523491313, kd: 0.44093131329281104}
      hip_adduction: {kp: 15.571721941048144, kd: 1.0946592958481314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09429190123226176, phi_a_st: 0.1050384122649588, dphi_b: -0.1496313148422445, dphi_k_st: 0.0582494670364102, dphi_k_sw: 0.06779990527495403, dphi_a_st: -0.09141707816059023, bias: -0.24476585410783505}
      inter_leg: {phi_t_st: 0.13840211220114146, phi_il: 0.053665534504569914, phi_k_st: 0.024375797980090107, phi_k_sw: -0.04188939086138357, phi_a_st: -0.016991378973226525, dphi_il: -0.23835999998215296, bias: 0.704527822693688}
      stance_knee: {phi_k_st: -0.13462523255416894, dphi_k_st: 0.014195444512134402, bias: 0.10715807622954414}
      swing_knee: {phi_k_sw: 0.06985385828673783, dphi_k_sw: -0.0717102086860881, bias: -0.09056779614335583}
      stance_ankle: {phi_b: -1.8458942127190774e-05, phi_k_st: -0.06849332911304185, phi_a_st: 0.18960594836489922, phi_a_sw: 0.14276341532279058, dphi_t_st: 0.011315135564593666, dphi_il: 0.03648371415370197, dphi_k_st: -0.15366927035431488, dphi_a_st: 0.025090110396542492, dphi_a_sw: 0.022270721988148168, bias: -0.41548686117238026}
      swing_ankle: {phi_a_sw: -0.05323280044287704, dphi_a_sw: -0.011438096649602358, bias: -0.03677504348399808}
      hip_adduction: {phi_a_st: 0.06360528192006283, dphi_a_st: 0.116124116924134, phi_roll: 0.029245819684607946, phi_yaw: -0.11818148620163436, phi_add: 0.12277782861995715, dphi_roll: 0.31025416524873584, dphi_yaw: 0.06302128148758722, dphi_add: 0.04562185151582076, bias: 0.14571942360872966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276374062387794, inter_leg: 1.1205970903730935, stance_knee: 0.966890122898851, swing_knee: 1.0623968862959126, stance_ankle: 0.9906962051548686, swing_ankle: 0.9820336338320459, hip_adduction: 1.0211855454588765}
    pd_gains:
      upper_body: {kp: 36.84999137328281, kd: 1.0534176423963844}
      inter_leg: {kp: 28.08694556981234, kd: 0.2142338245973255}
      stance_knee: {kp: 39.64234186634538, kd: 1.2770949306847659}
      swing_knee: {kp: 2.7254089554231693, kd: 0.0808418209876114}
      stance_ankle: {kp: 34.43766257177148, kd: 0.4682538075775421}
      swing_ankle: {kp: 6.7311515854962884, kd: 0.4765222326878057}
      hip_adduction: {kp: 15.57465106270906, kd: 1.1089001295561691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10630955269240597, phi_a_st: 0.0998524049578514, dphi_b: -0.14333836060358465, dphi_k_st: 0.06850827768332551, dphi_k_sw: 0.07208524087491741, dphi_a_st: -0.0743235172614949, bias: -0.23621090135203449}
      inter_leg: {phi_t_st: 0.11712339830743947, phi_il: 0.038353792757401445, phi_k_st: 0.035959331040937285, phi_k_sw: -0.051542859117123384, phi_a_st: 0.00953393023114995, dphi_il: -0.2253813901071367, bias: 0.6883050322694326}
      stance_knee: {phi_k_st: -0.13620730663856273, dphi_k_st: 0.04784813677181494, bias: 0.11732337705974807}
      swing_knee: {phi_k_sw: 0.09181253899468297, dphi_k_sw: -0.07520401560651102, bias: -0.0879437195591055}
      stance_ankle: {phi_b: -0.042654046904668286, phi_k_st: -0.057537383899274715, phi_a_st: 0.1897982371634135, phi_a_sw: 0.14377250051050322, dphi_t_st: 0.016892119085546768, dphi_il: 0.06342975636526456, dphi_k_st: -0.15411724627917123, dphi_a_st: 0.019277182708769724, dphi_a_sw: 0.049269056829554125, bias: -0.4098966029356646}
      swing_ankle: {phi_a_sw: -0.05794383510510805, dphi_a_sw: 0.03974871065723709, bias: -0.031138827337979878}
      hip_adduction: {phi_a_st: 0.06672014541852406, dphi_a_st: 0.058353864260803336, phi_roll: -0.0024475106253521663, phi_yaw: -0.08039670811429482, phi_add: 0.09216916964592267, dphi_roll: 0.26636898371519147, dphi_yaw: 0.06042595359853669, dphi_add: 0.051791126839198495, bias: 0.1281805936115467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.944399473712625, inter_leg: 1.1242085761824971, stance_knee: 0.970535112326394, swing_knee: 1.0552331213711503, stance_ankle: 0.989558958862481, swing_ankle: 0.9801192615025989, hip_adduction: 1.0342707883350304}
    pd_gains:
      upper_body: {kp: 36.77630583639604, kd: 1.0859781869586593}
      inter_leg: {kp: 28.03627618131138, kd: 0.2454541429405119}
      stance_knee: {kp: 39.62611977880343, kd: 1.2604046236402235}
      swing_knee: {kp: 2.6873124133769632, kd: 0.08596929901029829}
      stance_ankle: {kp: 34.45382575681133, kd: 0.4659145652652847}
      swing_ankle: {kp: 6.694619010852661, kd: 0.4580824394503076}
      hip_adduction: {kp: 15.530792057984518, kd: 1.1065237322897827}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09557218897543054, phi_a_st: 0.09647680003954781, dphi_b: -0.15259123747244074, dphi_k_st: 0.05828187613884549, dphi_k_sw: 0.0795182871679949, dphi_a_st: -0.07723776454504218, bias: -0.23656021865140506}
      inter_leg: {phi_t_st: 0.11320115345377822, phi_il: 0.0584895879769533, phi_k_st: 0.012698027031731948, phi_k_sw: -0.0407445347068879, phi_a_st: -0.016948547481690463, dphi_il: -0.23672389224612825, bias: 0.6855533385117213}
      stance_knee: {phi_k_st: -0.11588246012435723, dphi_k_st: 0.03899880363174853, bias: 0.11778536724494607}
      swing_knee: {phi_k_sw: 0.10161284920225896, dphi_k_sw: -0.09452007884426751, bias: -0.0855015785049242}
      stance_ankle: {phi_b: -0.03810854038591391, phi_k_st: -0.05403312884929955, phi_a_st: 0.17002415526321168, phi_a_sw: 0.09376226906910079, dphi_t_st: 0.007326290940265169, dphi_il: 0.06431304133525571, dphi_k_st: -0.15511836595259165, dphi_a_st: -0.002477381784610713, dphi_a_sw: 0.04659209268835006, bias: -0.4136684314423318}
      swing_ankle: {phi_a_sw: -0.052491962824294, dphi_a_sw: 0.0394787165064194, bias: -0.04912489285205597}
      hip_adduction: {phi_a_st: 0.030403129744446693, dphi_a_st: 0.07354154471306262, phi_roll: 0.029052547974648273, phi_yaw: -0.09039233142133794, phi_add: 0.09814178210858852, dphi_roll: 0.30195843362124514, dphi_yaw: 0.05588367911759782, dphi_add: 0.027564216943199105, bias: 0.18553669430145342}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9495299915314623, inter_leg: 1.1175556058607374, stance_knee: 0.9693395012603514, swing_knee: 1.0658575080573518, stance_ankle: 0.9804771623003985, swing_ankle: 0.9688085971628947, hip_adduction: 1.0304301178987876}
    pd_gains:
      upper_body: {kp: 36.791820332393954, kd: 1.0568907296231678}
      inter_leg: {kp: 28.070243795166892, kd: 0.18383553086298904}
      stance_knee: {kp: 39.646361633976895, kd: 1.2871205226538518}
      swing_knee: {kp: 2.7174157766892817, kd: 0.040428324850626335}
      stance_ankle: {kp: 34.45651960660748, kd: 0.47504726446432005}
      swing_ankle: {kp: 6.696663854448706, kd: 0.457564049144468}
      hip_adduction: {kp: 15.588547576891987, kd: 1.1063504921752487}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09447842911667106, phi_a_st: 0.09124395906847917, dphi_b: -0.14894488749635376, dphi_k_st: 0.09394425807714926, dphi_k_sw: 0.10600275923797468, dphi_a_st: -0.06309993981272286, bias: -0.23881751761745035}
      inter_leg: {phi_t_st: 0.13369401034148842, phi_il: 0.04407427129932752, phi_k_st: 0.024761444434802063, phi_k_sw: -0.06680405374838691, phi_a_st: 0.009004121290101806, dphi_il: -0.2691290368133146, bias: 0.6942060436975211}
      stance_knee: {phi_k_st: -0.12903672111222297, dphi_k_st: 0.028337140818859543, bias: 0.11480589637640329}
      swing_knee: {phi_k_sw: 0.08479488490437265, dphi_k_sw: -0.08718643948981977, bias: -0.09413995242194174}
      stance_ankle: {phi_b: -0.036492921293734375, phi_k_st: -0.051122689575682806, phi_a_st: 0.21494171186148062, phi_a_sw: 0.15519965241812847, dphi_t_st: 0.006912944665982537, dphi_il: 0.05175911525822207, dphi_k_st: -0.1758133397606911, dphi_a_st: 0.009827699557119486, dphi_a_sw: 0.04501644655835365, bias: -0.42087586879165334}
      swing_ankle: {phi_a_sw: -0.026461229853318276, dphi_a_sw: 0.048604245292769736, bias: -0.03753131202697533}
      hip_adduction: {phi_a_st: -0.016382551296173584, dphi_a_st: 0.06608056384645741, phi_roll: -0.0025401736558221715, phi_yaw: -0.092918048687428, phi_add: 0.06254329125080695, dphi_roll: 0.2485007486373104, dphi_yaw: 0.0659873790549577, dphi_add: 0.04953152562227894, bias: 0.1563115188330137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9381383281895137, inter_leg: 1.1624983462257656, stance_knee: 0.9773110335586155, swing_knee: 1.0518756180774165, stance_ankle: 0.9920394391407581, swing_ankle: 0.9775139125404321, hip_adduction: 1.0109495481091206}
    pd_gains:
      upper_body: {kp: 36.83121831286683, kd: 1.0428483862374118}
      inter_leg: {kp: 28.043717090231823, kd: 0.24308630648033158}
      stance_knee: {kp: 39.63738250164254, kd: 1.3003252525001823}
      swing_knee: {kp: 2.7130968448507957, kd: 0.0590124139410056}
      stance_ankle: {kp: 34.47024919417632, kd: 0.4730681052042625}
      swing_ankle: {kp: 6.735848209675341, kd: 0.46307102756957885}
      hip_adduction: {kp: 15.591521138462147, kd: 1.084013346610532}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10174313131859443, phi_a_st: 0.08140721310269051, dphi_b: -0.14410099060561077, dphi_k_st: 0.06083012846348954, dphi_k_sw: 0.09363118222284827, dphi_a_st: -0.08979465807527749, bias: -0.2513885791247632}
      inter_leg: {phi_t_st: 0.14311239386962046, phi_il: 0.01873781292800809, phi_k_st: 0.011437977764990913, phi_k_sw: -0.057321330713791196, phi_a_st: -0.004175696802137131, dphi_il: -0.25373082186407825, bias: 0.7019133133821068}
      stance_knee: {phi_k_st: -0.1379505930502333, dphi_k_st: 0.03776228968002905, bias: 0.14102376380801915}
      swing_knee: {phi_k_sw: 0.061182365664443294, dphi_k_sw: -0.09039824778708092, bias: -0.07823436920852174}
      stance_ankle: {phi_b: -0.022480005132561428, phi_k_st: -0.03485924632352299, phi_a_st: 0.16653612494268685, phi_a_sw: 0.14281353685985637, dphi_t_st: 0.04153194751476341, dphi_il: 0.07902762344771001, dphi_k_st: -0.15788255915733623, dphi_a_st: 0.021588954907628573, dphi_a_sw: 0.04584634750010222, bias: -0.40946208282835994}
      swing_ankle: {phi_a_sw: -0.03723359860709744, dphi_a_sw: 0.06448201122000398, bias: -0.03639077472653236}
      hip_adduction: {phi_a_st: -0.010364063806829586, dphi_a_st: 0.08272547154933999, phi_roll: -0.028396387333059606, phi_yaw: -0.10857389347287444, phi_add: 0.04792837343518609, dphi_roll: 0.31444691754133614, dphi_yaw: 0.04666764341384082, dphi_add: 0.056561353665282775, bias: 0.15755579155991878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.970837766307328, inter_leg: 1.1046575490599801, stance_knee: 0.984253969756807, swing_knee: 0.9745760145317506, stance_ankle: 0.9729391423852785, swing_ankle: 0.9754520201091137, hip_adduction: 1.0292959697549227}
    pd_gains:
      upper_body: {kp: 36.83013321838758, kd: 1.03256078861196}
      inter_leg: {kp: 28.082387321502775, kd: 0.19020117448452134}
      stance_knee: {kp: 39.64581330436183, kd: 1.284295345470521}
      swing_knee: {kp: 2.713343554889587, kd: 0.05676809197546354}
      stance_ankle: {kp: 34.43254122035439, kd: 0.4593383597296645}
      swing_ankle: {kp: 6.708915799709131, kd: 0.4465672966015469}
      hip_adduction: {kp: 15.55292830933276, kd: 1.106525644095651}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0985273282542089, phi_a_st: 0.0869853556745828, dphi_b: -0.15228901094606462, dphi_k_st: 0.057614764417384355, dphi_k_sw: 0.056808827575960646, dphi_a_st: -0.07795507526111285, bias: -0.2479444549463776}
      inter_leg: {phi_t_st: 0.14429438291714242, phi_il: 0.05493911296032548, phi_k_st: 0.03272847245874672, phi_k_sw: -0.07803976296269385, phi_a_st: 0.015343779807724207, dphi_il: -0.23727139840290867, bias: 0.704154825705329}
      stance_knee: {phi_k_st: -0.15574090076631822, dphi_k_st: -0.004717663242338036, bias: 0.1365803256501719}
      swing_knee: {phi_k_sw: 0.048319291002532905, dphi_k_sw: -0.07138811622354635, bias: -0.09196664996823262}
      stance_ankle: {phi_b: -0.03231233750942725, phi_k_st: -0.07632411891293565, phi_a_st: 0.21121488745264266, phi_a_sw: 0.08885301280745798, dphi_t_st: 0.03428632009101531, dphi_il: 0.060194039517415796, dphi_k_st: -0.136990959792268, dphi_a_st: 0.014436882191466879, dphi_a_sw: 0.03584186288096709, bias: -0.4018384081986545}
      swing_ankle: {phi_a_sw: -0.06829986553928218, dphi_a_sw: 0.05170050269833703, bias: -0.04355226859217635}
      hip_adduction: {phi_a_st: 0.0516885680820631, dphi_a_st: 0.10613886284572384, phi_roll: 0.014429282580817668, phi_yaw: -0.09585729253285394, phi_add: 0.05923058301820938, dphi_roll: 0.2886818625637161, dphi_yaw: 0.05402547760965623, dphi_add: 0.0546403233735136, bias: 0.16710532876480633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.968142200473398, inter_leg: 1.1187238788222655, stance_knee: 0.9809753388259028, swing_knee: 1.055189907054217, stance_ankle: 0.9902262661303144, swing_ankle: 0.9762690214858855, hip_adduction: 1.025429087800493}
    pd_gains:
      upper_body: {kp: 36.78323633085881, kd: 1.0390679997136398}
      inter_leg: {kp: 28.089338747051137, kd: 0.23061340988316806}
      stance_knee: {kp: 39.62852911353822, kd: 1.2849489141779746}
      swing_knee: {kp: 2.6902195170545977, kd: 0.04755542296613663}
      stance_ankle: {kp: 34.46359715027384, kd: 0.4558714070521547}
      swing_ankle: {kp: 6.732299935611263, kd: 0.4624549045601125}
      hip_adduction: {kp: 15.56839740321452, kd: 1.1070555130205466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10608988721582012, phi_a_st: 0.07315001545289611, dphi_b: -0.1499785898884703, dphi_k_st: 0.04744298298670353, dphi_k_sw: 0.07033622882252365, dphi_a_st: -0.07632656775460722, bias: -0.23168343384570264}
      inter_leg: {phi_t_st: 0.1334810780878716, phi_il: 0.058584713524708676, phi_k_st: 0.024272944217996566, phi_k_sw: -0.03604754925411587, phi_a_st: -0.016129372581197697, dphi_il: -0.23930283044722733, bias: 0.7132560133319273}
      stance_knee: {phi_k_st: -0.14828879411298407, dphi_k_st: 0.030837673466767735, bias: 0.10903570327972595}
      swing_knee: {phi_k_sw: 0.05875268387470052, dphi_k_sw: -0.07353940362191103, bias: -0.08969463659805574}
      stance_ankle: {phi_b: -0.03725265292252676, phi_k_st: -0.07908448292775432, phi_a_st: 0.1955032100832616, phi_a_sw: 0.1283027563472996, dphi_t_st: 0.04284402175061286, dphi_il: 0.0688377947166341, dphi_k_st: -0.1620219030652717, dphi_a_st: 0.003216600079379228, dphi_a_sw: 0.022383028122735925, bias: -0.4117177895977684}
      swing_ankle: {phi_a_sw: -0.04810438995005296, dphi_a_sw: 0.05147842798115345, bias: -0.03237243579177735}
      hip_adduction: {phi_a_st: 0.07648686086206793, dphi_a_st: 0.08987567089563644, phi_roll: 0.013664835729978104, phi_yaw: -0.12429394311188294, phi_add: 0.05803894940025741, dphi_roll: 0.3245844319156106, dphi_yaw: 0.051311797758143596, dphi_add: 0.05576997930828619, bias: 0.1702325865074335}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9708424862038327, inter_leg: 1.117316064234857, stance_knee: 0.9732659044431923, swing_knee: 1.0292805823813787, stance_ankle: 0.980224831820179, swing_ankle: 0.9616433668668528, hip_adduction: 1.04494291929642}
    pd_gains:
      upper_body: {kp: 36.781991745073775, kd: 1.0905243963435935}
      inter_leg: {kp: 28.06241410720258, kd: 0.22251439419676838}
      stance_knee: {kp: 39.63744407685766, kd: 1.257634953413481}
      swing_knee: {kp: 2.7091828477923308, kd: 0.08338579431677949}
      stance_ankle: {kp: 34.44724718436332, kd: 0.47020988509653183}
      swing_ankle: {kp: 6.729305771058085, kd: 0.442049617196806}
      hip_adduction: {kp: 15.567963937560469, kd: 1.0893842874998598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1113376567812652, phi_a_st: 0.05646562861982722, dphi_b: -0.11343573603294507, dphi_k_st: 0.04297916653585344, dphi_k_sw: 0.09677098356116641, dphi_a_st: -0.07164003095849351, bias: -0.2412001249396219}
      inter_leg: {phi_t_st: 0.14674012894419625, phi_il: 0.029447288989085094, phi_k_st: 0.008339227324125877, phi_k_sw: -0.044959790376823565, phi_a_st: 0.004700213109019134, dphi_il: -0.23452412865587707, bias: 0.6781163816201391}
      stance_knee: {phi_k_st: -0.1237009580836433, dphi_k_st: 0.037185539438592236, bias: 0.13432039441018423}
      swing_knee: {phi_k_sw: 0.10949405714371618, dphi_k_sw: -0.1108464638218174, bias: -0.09230749789165861}
      stance_ankle: {phi_b: -0.0018618353576090058, phi_k_st: -0.07633520105866233, phi_a_st: 0.14704695150714425, phi_a_sw: 0.13783838247411748, dphi_t_st: 0.005995884469826478, dphi_il: 0.04647565224351343, dphi_k_st: -0.1750619655143147, dphi_a_st: 0.010463999952282354, dphi_a_sw: 0.049258930429189315, bias: -0.41260357313924273}
      swing_ankle: {phi_a_sw: -0.059281637207236115, dphi_a_sw: 0.03579772779475429, bias: -0.012420280764069853}
      hip_adduction: {phi_a_st: 0.07992895618685557, dphi_a_st: 0.08372632621802774, phi_roll: 0.006499156160145535, phi_yaw: -0.0786929501489103, phi_add: 0.07712702836274041, dphi_roll: 0.2997881999935359, dphi_yaw: 0.05267573005636828, dphi_add: 0.025196965700767106, bias: 0.15222711398469713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9782828583342188, inter_leg: 1.1241283358581509, stance_knee: 0.964579606291946, swing_knee: 1.0419159380637786, stance_ankle: 0.9789734388348572, swing_ankle: 0.9639144081996979, hip_adduction: 1.030034568144714}
    pd_gains:
      upper_body: {kp: 36.841761714019555, kd: 1.0469848284220207}
      inter_leg: {kp: 28.05753267062487, kd: 0.2347119491983025}
      stance_knee: {kp: 39.6319212560341, kd: 1.258934181195544}
      swing_knee: {kp: 2.6779454938575538, kd: 0.06589485725953619}
      stance_ankle: {kp: 34.42154757768296, kd: 0.47425709654343046}
      swing_ankle: {kp: 6.717333461781638, kd: 0.43488380831070333}
      hip_adduction: {kp: 15.58571955887089, kd: 1.109293239243677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09480440587152184, phi_a_st: 0.08974655602150797, dphi_b: -0.15206184963432096, dphi_k_st: 0.0593391010421594, dphi_k_sw: 0.07224551229356244, dphi_a_st: -0.08460088448033626, bias: -0.2458788446514593}
      inter_leg: {phi_t_st: 0.14301628449060286, phi_il: 0.03304046609760925, phi_k_st: 0.05092983633763395, phi_k_sw: -0.046445140067946894, phi_a_st: -0.01297760401041595, dphi_il: -0.29455863057490006, bias: 0.6919654749462707}
      stance_knee: {phi_k_st: -0.12852231925547997, dphi_k_st: 0.013515496527407602, bias: 0.12969346679818797}
      swing_knee: {phi_k_sw: 0.08181821435886075, dphi_k_sw: -0.10233651164564939, bias: -0.09560410995731457}
      stance_ankle: {phi_b: -0.028114261413194445, phi_k_st: -0.05871289983592152, phi_a_st: 0.16773535939400253, phi_a_sw: 0.13575503268691638, dphi_t_st: 0.0271672645147484, dphi_il: 0.0590734883053997, dphi_k_st: -0.14981924726894655, dphi_a_st: 0.028083266131615863, dphi_a_sw: 0.0542401226883519, bias: -0.4082946666682943}
      swing_ankle: {phi_a_sw: -0.049264073342453404, dphi_a_sw: -0.01545559920341831, bias: -0.04900111147320255}
      hip_adduction: {phi_a_st: 0.06652757409831477, dphi_a_st: 0.11552562091127792, phi_roll: 0.01037939831490132, phi_yaw: -0.08549234704963926, phi_add: 0.06720800180779911, dphi_roll: 0.3049139040337757, dphi_yaw: 0.022124834244003334, dphi_add: 0.0458758783201282, bias: 0.14521422704199177}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546973973780514, inter_leg: 1.137323197273731, stance_knee: 0.9420737611612281, swing_knee: 1.038963893336894, stance_ankle: 0.9934857328931593, swing_ankle: 0.9966751552329668, hip_adduction: 0.9868547227729089}
    pd_gains:
      upper_body: {kp: 36.77645762031601, kd: 1.0845829559548057}
      inter_leg: {kp: 28.081648852751467, kd: 0.2436520025276407}
      stance_knee: {kp: 39.63524617529496, kd: 1.2776939316704499}
      swing_knee: {kp: 2.7078806445120827, kd: 0.06164513554133947}
      stance_ankle: {kp: 34.4748566679398, kd: 0.4773052819190121}
      swing_ankle: {kp: 6.717931858640274, kd: 0.45594867219081453}
      hip_adduction: {kp: 15.571258958153729, kd: 1.1406680739654116}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09821976112842883, phi_a_st: 0.09067438083448594, dphi_b: -0.15146614972398542, dphi_k_st: 0.07087920279036573, dphi_k_sw: 0.08065539716393214, dphi_a_st: -0.07801020243485562, bias: -0.22248266938568262}
      inter_leg: {phi_t_st: 0.1446587361590353, phi_il: 0.04700465305774632, phi_k_st: 0.03585195730326634, phi_k_sw: -0.06251971340878157, phi_a_st: -0.011414499075346623, dphi_il: -0.2429803739926512, bias: 0.6813359519289107}
      stance_knee: {phi_k_st: -0.12840958649925474, dphi_k_st: 0.03455374803914168, bias: 0.12688172374400655}
      swing_knee: {phi_k_sw: 0.1135434593468528, dphi_k_sw: -0.09555555977855151, bias: -0.09134609653281679}
      stance_ankle: {phi_b: -0.029522347317583394, phi_k_st: -0.07734918305730708, phi_a_st: 0.2050340926786028, phi_a_sw: 0.09480851091992273, dphi_t_st: 0.04091328220772639, dphi_il: 0.0721079829206475, dphi_k_st: -0.16080587231506638, dphi_a_st: 0.00204674106514577, dphi_a_sw: 0.05697925447823109, bias: -0.42015131962762725}
      swing_ankle: {phi_a_sw: -0.04805285785111981, dphi_a_sw: 0.06286069613335285, bias: -0.039927963213081286}
      hip_adduction: {phi_a_st: 0.07316097058737075, dphi_a_st: 0.07348142018772726, phi_roll: 0.014347978635480072, phi_yaw: -0.06942840636284023, phi_add: 0.07625327357386885, dphi_roll: 0.2937239275991663, dphi_yaw: 0.04414462613915495, dphi_add: 0.015977576240151368, bias: 0.1530363152744713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9258863666208988, inter_leg: 1.1220871287398246, stance_knee: 0.9987440978103528, swing_knee: 1.039669567611302, stance_ankle: 0.9975343246217993, swing_ankle: 0.9876299570870605, hip_adduction: 1.0283639501940591}
    pd_gains:
      upper_body: {kp: 36.83902792305093, kd: 1.0594799744392795}
      inter_leg: {kp: 28.09215357085502, kd: 0.22096199320492765}
      stance_knee: {kp: 39.63640543952632, kd: 1.2788196358838493}
      swing_knee: {kp: 2.702045922144979, kd: 0.054617431289224125}
      stance_ankle: {kp: 34.43709550084067, kd: 0.45588765329378206}
      swing_ankle: {kp: 6.711125700212512, kd: 0.46485141910098804}
      hip_adduction: {kp: 15.571721941048144, kd: 1.0946592958481314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10807973254659693, phi_a_st: 0.07667124420828914, dphi_b: -0.1496313148422445, dphi_k_st: 0.05761173009606875, dphi_k_sw: 0.07256603654908336, dphi_a_st: -0.07340769374657344, bias: -0.23451598333293194}
      inter_leg: {phi_t_st: 0.13840211220114146, phi_il: 0.038627607143185916, phi_k_st: 0.024375797980090107, phi_k_sw: -0.06467594078696283, phi_a_st: -0.009321687802664737, dphi_il: -0.24621874104858374, bias: 0.704527822693688}
      stance_knee: {phi_k_st: -0.12243089001409307, dphi_k_st: -0.035955905701492465, bias: 0.1356507178900693}
      swing_knee: {phi_k_sw: 0.08784857973560971, dphi_k_sw: -0.08575270042996126, bias: -0.10979199771140091}
      stance_ankle: {phi_b: -1.8458942127190774e-05, phi_k_st: -0.07071045975849798, phi_a_st: 0.16937174752787187, phi_a_sw: 0.14276341532279058, dphi_t_st: 0.0054264672347461955, dphi_il: 0.05380170059922888, dphi_k_st: -0.15366927035431488, dphi_a_st: 0.016678885689093807, dphi_a_sw: 0.057713927195428255, bias: -0.4038094705095037}
      swing_ankle: {phi_a_sw: -0.0481975361386156, dphi_a_sw: 0.04504662930502543, bias: -0.020498879693431248}
      hip_adduction: {phi_a_st: -0.006343331922369585, dphi_a_st: 0.07442572350395936, phi_roll: -0.029690254525436697, phi_yaw: -0.09996296243008075, phi_add: 0.05398556257539642, dphi_roll: 0.2892685007007312, dphi_yaw: 0.07496808098198073, dphi_add: 0.053056533943676584, bias: 0.14031323503687002}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9760800719581917, inter_leg: 1.112372726391543, stance_knee: 0.9517514639919722, swing_knee: 1.0308825482838313, stance_ankle: 0.9755427128985006, swing_ankle: 0.9783839537274442, hip_adduction: 1.0297904074696729}
    pd_gains:
      upper_body: {kp: 36.791507137045954, kd: 1.0993812399978973}
      inter_leg: {kp: 28.06979185297011, kd: 0.20367661166961987}
      stance_knee: {kp: 39.616461274553856, kd: 1.258727930075982}
      swing_knee: {kp: 2.692452142156732, kd: 0.07008101238842954}
      stance_ankle: {kp: 34.43900932720397, kd: 0.4577281144052916}
      swing_ankle: {kp: 6.7169905156603384, kd: 0.4408245005992935}
      hip_adduction: {kp: 15.585044977166195, kd: 1.0748224496607204}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09816084410969311, phi_a_st: 0.0723546031159057, dphi_b: -0.11287190670956437, dphi_k_st: 0.07956442696364205, dphi_k_sw: 0.08044705371931539, dphi_a_st: -0.08270573296161246, bias: -0.22966576145795958}
      inter_leg: {phi_t_st: 0.15302954232263755, phi_il: 0.0629951688985043, phi_k_st: 0.029912501275814966, phi_k_sw: -0.051287368958759086, phi_a_st: -0.016863330967405266, dphi_il: -0.2190066719117363, bias: 0.688612125857492}
      stance_knee: {phi_k_st: -0.14708060061129352, dphi_k_st: 0.03723662604530429, bias: 0.14502491245990898}
      swing_knee: {phi_k_sw: 0.05718949999861226, dphi_k_sw: -0.07529006446723358, bias: -0.0908450306501614}
      stance_ankle: {phi_b: -0.04569245802623324, phi_k_st: -0.0789167047574226, phi_a_st: 0.17496809828392057, phi_a_sw: 0.11937569155018737, dphi_t_st: 0.01184913759601863, dphi_il: 0.04641400598998137, dphi_k_st: -0.1840007976974243, dphi_a_st: 0.0147777032601339, dphi_a_sw: 0.0413501574125004, bias: -0.42602909844394005}
      swing_ankle: {phi_a_sw: -0.05959397164812492, dphi_a_sw: 0.0519470648881057, bias: -0.038336576708868204}
      hip_adduction: {phi_a_st: 0.05101750996475701, dphi_a_st: 0.07896166844477318, phi_roll: 0.012052326141777628, phi_yaw: -0.09550366407686368, phi_add: 0.04562491333534329, dphi_roll: 0.31656986660178804, dphi_yaw: 0.05710322074108555, dphi_add: 0.04686597957950084, bias: 0.13943241556981104}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9769673138354187, inter_leg: 1.1264536294584593, stance_knee: 0.9854662149303616, swing_knee: 1.0538367110844262, stance_ankle: 0.9810989389911593, swing_ankle: 0.9699300307624934, hip_adduction: 1.0447834369732236}
    pd_gains:
      upper_body: {kp: 36.78483073901974, kd: 1.061010846623973}
      inter_leg: {kp: 28.056550819252166, kd: 0.21995563323874684}
      stance_knee: {kp: 39.63368039757672, kd: 1.265366605657612}
      swing_knee: {kp: 2.676881217605634, kd: 0.08608358661224706}
      stance_ankle: {kp: 34.42776494900606, kd: 0.45653132137306496}
      swing_ankle: {kp: 6.729522075564236, kd: 0.4535523356939945}
      hip_adduction: {kp: 15.580850901409143, kd: 1.0875070679848402}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.1100296150478259, phi_a_st: 0.09540972830672237, dphi_b: -0.12379142272549766, dphi_k_st: 0.09579395463882105, dphi_k_sw: 0.09206753113571277, dphi_a_st: -0.07056602048360058, bias: -0.23769964683648806}
      inter_leg: {phi_t_st: 0.13944579145689717, phi_il: 0.03192116166592773, phi_k_st: 0.039562150436954276, phi_k_sw: -0.03861754068515421, phi_a_st: -0.021138403994146914, dphi_il: -0.22591277748572347, bias: 0.695680463949131}
      stance_knee: {phi_k_st: -0.13397879428785037, dphi_k_st: 0.030875169057214137, bias: 0.13522580523788966}
      swing_knee: {phi_k_sw: 0.11004805241041805, dphi_k_sw: -0.09971034689168762, bias: -0.0997828472872705}
      stance_ankle: {phi_b: -0.013399505383593014, phi_k_st: -0.05967383170644257, phi_a_st: 0.1665621630870093, phi_a_sw: 0.13648099627671686, dphi_t_st: 0.02817176856467423, dphi_il: 0.057940744874804065, dphi_k_st: -0.15845653143365343, dphi_a_st: 0.016550045868550384, dphi_a_sw: 0.041785811615114035, bias: -0.4072046895932498}
      swing_ankle: {phi_a_sw: -0.041893236178395604, dphi_a_sw: 0.031765217512903295, bias: -0.049390653807565264}
      hip_adduction: {phi_a_st: 0.057647191339467774, dphi_a_st: 0.08975020076108237, phi_roll: -0.028234448249392273, phi_yaw: -0.05801761349088533, phi_add: 0.06626471977723747, dphi_roll: 0.30575975613343714, dphi_yaw: 0.02873532262722985, dphi_add: 0.029604473158035022, bias: 0.14457078210676666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9655372334008513, inter_leg: 1.1166107637459781, stance_knee: 0.9932010532053818, swing_knee: 1.0566700255940846, stance_ankle: 0.9870499121119569, swing_ankle: 0.9664968302818464, hip_adduction: 1.009493354780413}
    pd_gains:
      upper_body: {kp: 36.8462628548415, kd: 1.0589528249442945}
      inter_leg: {kp: 28.052813520432217, kd: 0.23286830495233943}
      stance_knee: {kp: 39.641290164388195, kd: 1.289490525147664}
      swing_knee: {kp: 2.6920152393530423, kd: 0.08338509289485478}
      stance_ankle: {kp: 34.4518865453334, kd: 0.4699329416355503}
      swing_ankle: {kp: 6.72408319649409, kd: 0.4684011951452122}
      hip_adduction: {kp: 15.538062210032251, kd: 1.0987977945200271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10086425749580023, phi_a_st: 0.08504258696219884, dphi_b: -0.14534911790006677, dphi_k_st: 0.08512773049344433, dphi_k_sw: 0.06937272426643395, dphi_a_st: -0.08714686516902853, bias: -0.24508649076800118}
      inter_leg: {phi_t_st: 0.13153478793356824, phi_il: 0.08064067187506038, phi_k_st: 0.033870219791036764, phi_k_sw: -0.04915023225299714, phi_a_st: -0.00622631515351587, dphi_il: -0.25276557382770853, bias: 0.6933993661472833}
      stance_knee: {phi_k_st: -0.1304418330734227, dphi_k_st: 0.030856169787785815, bias: 0.14510101936457304}
      swing_knee: {phi_k_sw: 0.07185118061078678, dphi_k_sw: -0.07014536289305667, bias: -0.09195563422342187}
      stance_ankle: {phi_b: -0.02399560074095982, phi_k_st: -0.03414276973622987, phi_a_st: 0.16493686186148487, phi_a_sw: 0.092445470408129, dphi_t_st: 0.04786969701464918, dphi_il: 0.036817224655576006, dphi_k_st: -0.1661659736657264, dphi_a_st: 0.018253037306098476, dphi_a_sw: 0.04493115657482574, bias: -0.4175089324195155}
      swing_ankle: {phi_a_sw: -0.058750981038443575, dphi_a_sw: 0.06504027439242441, bias: -0.022315445046995588}
      hip_adduction: {phi_a_st: 0.06035489561903295, dphi_a_st: 0.0659487087499842, phi_roll: -0.024332979152796433, phi_yaw: -0.10635185005819565, phi_add: 0.08164507724241753, dphi_roll: 0.2667429482942331, dphi_yaw: 0.04852360156482494, dphi_add: 0.03652584016155083, bias: 0.1676438538651136}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338099214259964, inter_leg: 1.113856508612878, stance_knee: 0.9692076070554075, swing_knee: 1.0287719648936458, stance_ankle: 0.9986998569842661, swing_ankle: 0.9721932925767394, hip_adduction: 1.0074571377530823}
    pd_gains:
      upper_body: {kp: 36.775431521079646, kd: 1.0547632942070213}
      inter_leg: {kp: 28.076252878446297, kd: 0.19346723882744574}
      stance_knee: {kp: 39.644220678013, kd: 1.2868327441514997}
      swing_knee: {kp: 2.6849630332020893, kd: 0.039259085832315015}
      stance_ankle: {kp: 34.45476669093087, kd: 0.47309996676492827}
      swing_ankle: {kp: 6.7166952504744755, kd: 0.4618392160984616}
      hip_adduction: {kp: 15.595884642188128, kd: 1.062004902846301}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10316914708527149, phi_a_st: 0.07234690360435335, dphi_b: -0.13446219573352067, dphi_k_st: 0.03726133714127898, dphi_k_sw: 0.11195425141523047, dphi_a_st: -0.07028028852134637, bias: -0.2347646966384084}
      inter_leg: {phi_t_st: 0.12465749688508752, phi_il: 0.06515186155866204, phi_k_st: 0.03587517233914027, phi_k_sw: -0.0623337128377652, phi_a_st: -0.002616650239329237, dphi_il: -0.26318797711327646, bias: 0.6917215367608953}
      stance_knee: {phi_k_st: -0.1452047461428544, dphi_k_st: 0.025156287738137387, bias: 0.11402638006238888}
      swing_knee: {phi_k_sw: 0.10267462012724157, dphi_k_sw: -0.0942154861362098, bias: -0.08433915521863586}
      stance_ankle: {phi_b: -0.019454529673271527, phi_k_st: -0.04758919307391621, phi_a_st: 0.16875539533119557, phi_a_sw: 0.12424697186824855, dphi_t_st: 0.020247662612661397, dphi_il: 0.0562120325865747, dphi_k_st: -0.1349029312438994, dphi_a_st: 0.01741737684144855, dphi_a_sw: 0.0340259987431628, bias: -0.4174763549410545}
      swing_ankle: {phi_a_sw: -0.0581385664099393, dphi_a_sw: 0.05331004723050987, bias: -0.03533700187227257}
      hip_adduction: {phi_a_st: 0.013336069951361221, dphi_a_st: 0.06948396668688143, phi_roll: -0.027135321869821476, phi_yaw: -0.06234694337276801, phi_add: 0.07283518569466095, dphi_roll: 0.2464083772818965, dphi_yaw: 0.05173817817846202, dphi_add: 0.04730405051828174, bias: 0.15445384396727868}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.952098469637873, inter_leg: 1.1179380086076036, stance_knee: 0.9678987082799776, swing_knee: 1.0632830563384295, stance_ankle: 0.982086153626742, swing_ankle: 0.9733822473869805, hip_adduction: 1.0321891115996122}
    pd_gains:
      upper_body: {kp: 36.853420847280944, kd: 1.0852843646680124}
      inter_leg: {kp: 28.06502003141912, kd: 0.23223937508783088}
      stance_knee: {kp: 39.63112606999334, kd: 1.2617870298755738}
      swing_knee: {kp: 2.714250947213606, kd: 0.05130545276671387}
      stance_ankle: {kp: 34.4567606287075, kd: 0.47782193844937837}
      swing_ankle: {kp: 6.693074706031475, kd: 0.4471905591069879}
      hip_adduction: {kp: 15.581466216782896, kd: 1.1083909379042962}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10136527864749435, phi_a_st: 0.09973103164476445, dphi_b: -0.13514943723148876, dphi_k_st: 0.060050098886322484, dphi_k_sw: 0.08256115482787849, dphi_a_st: -0.0910722528496268, bias: -0.24069173349487258}
      inter_leg: {phi_t_st: 0.1186067795059924, phi_il: 0.04022756460447142, phi_k_st: 0.02642590216809965, phi_k_sw: -0.04720940489236621, phi_a_st: 0.0021463293947425856, dphi_il: -0.2424588497540291, bias: 0.6999975352759532}
      stance_knee: {phi_k_st: -0.12979555386987604, dphi_k_st: 0.04992336276351814, bias: 0.11508478485090241}
      swing_knee: {phi_k_sw: 0.10286415494484873, dphi_k_sw: -0.06405341983397389, bias: -0.07782845772136594}
      stance_ankle: {phi_b: -0.03525523371264813, phi_k_st: -0.056939754606643606, phi_a_st: 0.17463503272043296, phi_a_sw: 0.14404370851066184, dphi_t_st: 0.013171004574607847, dphi_il: 0.07564580134120788, dphi_k_st: -0.1488300957189356, dphi_a_st: 0.017483657130636286, dphi_a_sw: 0.05268352522417925, bias: -0.4214518727027579}
      swing_ankle: {phi_a_sw: -0.05203788491523013, dphi_a_sw: 0.03709378314804455, bias: -0.046667686623707245}
      hip_adduction: {phi_a_st: 0.0020519186756317465, dphi_a_st: 0.090843818406148, phi_roll: -0.001075910804579647, phi_yaw: -0.09381993688234562, phi_add: 0.09995952297411521, dphi_roll: 0.2845036083505838, dphi_yaw: 0.05359568230847274, dphi_add: 0.04794732699495813, bias: 0.1316089427412304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9693077512379306, inter_leg: 1.0983184441869907, stance_knee: 0.9744443580361716, swing_knee: 1.0391542174372534, stance_ankle: 0.9868800364469115, swing_ankle: 0.9754965899449154, hip_adduction: 1.026144386484136}
    pd_gains:
      upper_body: {kp: 36.785168729768664, kd: 1.039816477192765}
      inter_leg: {kp: 28.07181995634294, kd: 0.20110323209468078}
      stance_knee: {kp: 39.612810107868896, kd: 1.2864567151645316}
      swing_knee: {kp: 2.693451551023019, kd: 0.06866536500965495}
      stance_ankle: {kp: 34.43562820799647, kd: 0.46840354168980686}
      swing_ankle: {kp: 6.750007570460305, kd: 0.45443095584268134}
      hip_adduction: {kp: 15.584778690871468, kd: 1.1118326899913207}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09618495207975103, phi_a_st: 0.08922839482261836, dphi_b: -0.1359873099771795, dphi_k_st: 0.040329839394712894, dphi_k_sw: 0.06922457047011366, dphi_a_st: -0.08130187928798899, bias: -0.22652178225129893}
      inter_leg: {phi_t_st: 0.1441266800725239, phi_il: 0.062360134697377716, phi_k_st: 0.03547875301701468, phi_k_sw: -0.037884217261339025, phi_a_st: 0.01905680556939608, dphi_il: -0.2338216839209269, bias: 0.6824538437874738}
      stance_knee: {phi_k_st: -0.1476767189616713, dphi_k_st: 0.022685492449391727, bias: 0.13692312994050534}
      swing_knee: {phi_k_sw: 0.06604020732448453, dphi_k_sw: -0.08424572474912036, bias: -0.09698675734160267}
      stance_ankle: {phi_b: -0.04323135637477433, phi_k_st: -0.06655878239655874, phi_a_st: 0.19136884899570394, phi_a_sw: 0.12630277872759885, dphi_t_st: 0.03265966752057604, dphi_il: 0.05789283380490316, dphi_k_st: -0.15076748784284483, dphi_a_st: -0.000262878645144491, dphi_a_sw: 0.05392756227705782, bias: -0.40306166565377893}
      swing_ankle: {phi_a_sw: -0.07626298332282835, dphi_a_sw: 0.04493316587192475, bias: -0.04460243363750965}
      hip_adduction: {phi_a_st: 0.06689735549495644, dphi_a_st: 0.08983718704421378, phi_roll: 0.009327633936088223, phi_yaw: -0.08815480282844093, phi_add: 0.06485520706902079, dphi_roll: 0.2814187223895612, dphi_yaw: 0.051013973207632284, dphi_add: 0.06017616337904983, bias: 0.16823519777560256}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9591931873588333, inter_leg: 1.1080924272222048, stance_knee: 0.9777002020533806, swing_knee: 0.981889404756046, stance_ankle: 0.9671782915636278, swing_ankle: 0.9731220654482827, hip_adduction: 1.064363638528107}
    pd_gains:
      upper_body: {kp: 36.785438943088, kd: 1.0554386835445182}
      inter_leg: {kp: 28.06650872284843, kd: 0.19674241861207278}
      stance_knee: {kp: 39.638941853299556, kd: 1.2969144772214667}
      swing_knee: {kp: 2.707825682363884, kd: 0.050216182589456294}
      stance_ankle: {kp: 34.44376392698384, kd: 0.45960409531807606}
      swing_ankle: {kp: 6.708875587000669, kd: 0.44086849532483474}
      hip_adduction: {kp: 15.556026841316351, kd: 1.0790710609601717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11044658247890723, phi_a_st: 0.07581398274742888, dphi_b: -0.16554158178910608, dphi_k_st: 0.03929041324596282, dphi_k_sw: 0.06360575930424422, dphi_a_st: -0.07794508128459596, bias: -0.2497787104550973}
      inter_leg: {phi_t_st: 0.14549121863396072, phi_il: 0.04280240580631071, phi_k_st: 0.029655454438989433, phi_k_sw: -0.059150702891534505, phi_a_st: -0.01773521376498919, dphi_il: -0.2606207628994714, bias: 0.677730842381126}
      stance_knee: {phi_k_st: -0.16822043618095608, dphi_k_st: 0.004121716514233531, bias: 0.1337004621351305}
      swing_knee: {phi_k_sw: 0.05770796254772982, dphi_k_sw: -0.0840072481650207, bias: -0.08837439476225449}
      stance_ankle: {phi_b: -0.02789560609137875, phi_k_st: -0.06746219120117795, phi_a_st: 0.16250117464346825, phi_a_sw: 0.1205711614790997, dphi_t_st: 0.016010125984077903, dphi_il: 0.052400208444611025, dphi_k_st: -0.144223987756847, dphi_a_st: 0.007421932554324563, dphi_a_sw: 0.04660739217214146, bias: -0.41426789088589683}
      swing_ankle: {phi_a_sw: -0.06042628624225722, dphi_a_sw: 0.04679966025563518, bias: -0.04754336591687192}
      hip_adduction: {phi_a_st: 0.00966123152567636, dphi_a_st: 0.1081975949474712, phi_roll: -0.0022046015078091685, phi_yaw: -0.08361607001820455, phi_add: 0.07038060371585825, dphi_roll: 0.249780062576788, dphi_yaw: 0.06049230422745857, dphi_add: -0.013109901931257932, bias: 0.16898863750366172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9440821469126988, inter_leg: 1.1120550320916045, stance_knee: 0.9483026088295964, swing_knee: 1.037555121572932, stance_ankle: 0.9986599600329573, swing_ankle: 0.9675415031286914, hip_adduction: 0.9906826948752082}
    pd_gains:
      upper_body: {kp: 36.849272636474225, kd: 1.0525299809141737}
      inter_leg: {kp: 28.033494975981547, kd: 0.24134916818142765}
      stance_knee: {kp: 39.636389012441725, kd: 1.279403211158702}
      swing_knee: {kp: 2.704022419365098, kd: 0.06826534934354321}
      stance_ankle: {kp: 34.48889771048974, kd: 0.4734563584276338}
      swing_ankle: {kp: 6.723496545509771, kd: 0.4611674567215457}
      hip_adduction: {kp: 15.576303095702468, kd: 1.1420739792890602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11645930362807633, phi_a_st: 0.08969980409691847, dphi_b: -0.14203913235688959, dphi_k_st: 0.049474670927886044, dphi_k_sw: 0.07840509959350693, dphi_a_st: -0.06301670200803534, bias: -0.22200074400081476}
      inter_leg: {phi_t_st: 0.1173870415210283, phi_il: 0.043209592923050155, phi_k_st: 0.024624948716948515, phi_k_sw: -0.06719971055686003, phi_a_st: -0.012921875627748528, dphi_il: -0.2396705622894019, bias: 0.6788341173554072}
      stance_knee: {phi_k_st: -0.12955256037589793, dphi_k_st: 0.03670672285557874, bias: 0.10103394631576787}
      swing_knee: {phi_k_sw: 0.11261115561289677, dphi_k_sw: -0.09007612547408138, bias: -0.09596684702724677}
      stance_ankle: {phi_b: -0.04000711002574091, phi_k_st: -0.08197339271176493, phi_a_st: 0.1840132420333042, phi_a_sw: 0.09162189091882474, dphi_t_st: 0.039226047378076064, dphi_il: 0.04627636534443751, dphi_k_st: -0.15936991004950513, dphi_a_st: 0.005217483790472249, dphi_a_sw: 0.0549166890226488, bias: -0.4197128990029612}
      swing_ankle: {phi_a_sw: -0.05306133939699779, dphi_a_sw: 0.04635215755218402, bias: -0.023086973220614187}
      hip_adduction: {phi_a_st: 0.007387057269279292, dphi_a_st: 0.06805646073114374, phi_roll: 0.019574836931614242, phi_yaw: -0.10798984561495165, phi_add: 0.056792220834399575, dphi_roll: 0.29559569845704153, dphi_yaw: 0.04290398942007442, dphi_add: 0.013842481415602985, bias: 0.16908561090134283}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9405905739702969, inter_leg: 1.1077196079368483, stance_knee: 0.9474082121678256, swing_knee: 1.0626307531497265, stance_ankle: 0.9974574784273186, swing_ankle: 0.9645473817966953, hip_adduction: 0.9922763504396793}
    pd_gains:
      upper_body: {kp: 36.814875005646705, kd: 1.0514399909174754}
      inter_leg: {kp: 28.033497747687598, kd: 0.24384452437977547}
      stance_knee: {kp: 39.614559493649494, kd: 1.263143703927962}
      swing_knee: {kp: 2.7003999367895566, kd: 0.07030548804881127}
      stance_ankle: {kp: 34.47638600683881, kd: 0.4778281733687264}
      swing_ankle: {kp: 6.736930791879552, kd: 0.45451630598542075}
      hip_adduction: {kp: 15.595161089423238, kd: 1.087871643616386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.12098113984751244, phi_a_st: 0.09086039992573541, dphi_b: -0.1440553675900606, dphi_k_st: 0.09054108005326222, dphi_k_sw: 0.08079549136830437, dphi_a_st: -0.057459528464896215, bias: -0.22111298908945518}
      inter_leg: {phi_t_st: 0.13350900113984376, phi_il: 0.03351166993042809, phi_k_st: 0.03675259542063605, phi_k_sw: -0.06863975767164598, phi_a_st: -0.011466519794377171, dphi_il: -0.2443818644156187, bias: 0.6940494717504125}
      stance_knee: {phi_k_st: -0.12427288859796384, dphi_k_st: 0.03778726371150611, bias: 0.11450344994764891}
      swing_knee: {phi_k_sw: 0.11911819315966997, dphi_k_sw: -0.09071266258309113, bias: -0.09562858761767597}
      stance_ankle: {phi_b: -0.035103604969151644, phi_k_st: -0.0738256784397806, phi_a_st: 0.17786216733548352, phi_a_sw: 0.09094252206522231, dphi_t_st: 0.03103603567991243, dphi_il: 0.05337316047418069, dphi_k_st: -0.16136644680714748, dphi_a_st: 0.0003856320366891154, dphi_a_sw: 0.07359475912109449, bias: -0.41420676698886416}
      swing_ankle: {phi_a_sw: -0.060610718878416306, dphi_a_sw: -0.019258391513444762, bias: -0.017231787938099718}
      hip_adduction: {phi_a_st: 0.011292560222626834, dphi_a_st: 0.07525283943958988, phi_roll: 0.007848996637901347, phi_yaw: -0.10159149246525044, phi_add: 0.07694197536157278, dphi_roll: 0.3005911379996933, dphi_yaw: 0.0573252620131724, dphi_add: 0.007819767422621927, bias: 0.16547540927628915}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9855368005670363, inter_leg: 1.1227149918184676, stance_knee: 0.9867444359484044, swing_knee: 1.054617638359904, stance_ankle: 0.9812217244600979, swing_ankle: 0.9776011326296775, hip_adduction: 1.028537726070155}
    pd_gains:
      upper_body: {kp: 36.84215295925835, kd: 1.0860339084120403}
      inter_leg: {kp: 28.04854265890364, kd: 0.22669650480380857}
      stance_knee: {kp: 39.625601864692854, kd: 1.2695054164510702}
      swing_knee: {kp: 2.6741795330561033, kd: 0.08151521670857398}
      stance_ankle: {kp: 34.430234823919335, kd: 0.45835247984278055}
      swing_ankle: {kp: 6.7236415294208784, kd: 0.45440587902250895}
      hip_adduction: {kp: 15.58031419548956, kd: 1.101776621219879}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.0974963444392428, phi_a_st: 0.11380686460414527, dphi_b: -0.13821403938029322, dphi_k_st: 0.0579553844235139, dphi_k_sw: 0.07756897353713921, dphi_a_st: -0.08098403151976159, bias: -0.22318412288555597}
      inter_leg: {phi_t_st: 0.14040309397796516, phi_il: 0.03654458698611664, phi_k_st: 0.0357811162787986, phi_k_sw: -0.037550737963946194, phi_a_st: -0.012370235501886862, dphi_il: -0.23398414883229304, bias: 0.6990723171223835}
      stance_knee: {phi_k_st: -0.12401154429423053, dphi_k_st: 0.03408192161671788, bias: 0.1352235308612004}
      swing_knee: {phi_k_sw: 0.10594995028978951, dphi_k_sw: -0.07470761673162052, bias: -0.07938221600433314}
      stance_ankle: {phi_b: -0.012983247651336148, phi_k_st: -0.06438153063698512, phi_a_st: 0.1690084890792943, phi_a_sw: 0.1430611340075091, dphi_t_st: 0.027141303407922913, dphi_il: 0.059584547196705154, dphi_k_st: -0.1433153634597616, dphi_a_st: 0.018428648802790364, dphi_a_sw: 0.047195127112643565, bias: -0.3990095510233902}
      swing_ankle: {phi_a_sw: -0.05926371735415629, dphi_a_sw: 0.02941067261252133, bias: -0.04273703267286823}
      hip_adduction: {phi_a_st: -0.004920693436921063, dphi_a_st: 0.08009421920875412, phi_roll: -0.0026049006179747675, phi_yaw: -0.10523245662535262, phi_add: 0.06654573819388723, dphi_roll: 0.3025868361555561, dphi_yaw: 0.05231378357868954, dphi_add: 0.04878870015593024, bias: 0.13543767970996992}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9661294884654871, inter_leg: 1.0953030972866067, stance_knee: 0.9672818961208597, swing_knee: 1.0588889928708152, stance_ankle: 0.9883832781099214, swing_ankle: 0.9833890476270344, hip_adduction: 1.0319318523697347}
    pd_gains:
      upper_body: {kp: 36.85450616896864, kd: 1.0828205657928691}
      inter_leg: {kp: 28.06825202481071, kd: 0.21043094036951823}
      stance_knee: {kp: 39.605270232419855, kd: 1.255643530190474}
      swing_knee: {kp: 2.733531762566333, kd: 0.08586067789336863}
      stance_ankle: {kp: 34.45334838350898, kd: 0.47307943408748065}
      swing_ankle: {kp: 6.727055496556858, kd: 0.44231905721134834}
      hip_adduction: {kp: 15.596951114695708, kd: 1.1013760674626432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10326064503282388, phi_a_st: 0.07311105751357909, dphi_b: -0.1341410647573278, dphi_k_st: 0.04645903090544815, dphi_k_sw: 0.07153248946812613, dphi_a_st: -0.08201797949433817, bias: -0.24328460791635098}
      inter_leg: {phi_t_st: 0.11076271827162072, phi_il: 0.030044133001237417, phi_k_st: 0.030179558932268855, phi_k_sw: -0.052832720262026865, phi_a_st: 0.002714455031505639, dphi_il: -0.24131938276121814, bias: 0.694104511072674}
      stance_knee: {phi_k_st: -0.1512154445807518, dphi_k_st: 0.03271922403352086, bias: 0.13254573503403116}
      swing_knee: {phi_k_sw: 0.10178787899496342, dphi_k_sw: -0.05801482153035648, bias: -0.07606736632440983}
      stance_ankle: {phi_b: -0.0327508826644089, phi_k_st: -0.06013316153740025, phi_a_st: 0.17517595580375728, phi_a_sw: 0.1495944595437875, dphi_t_st: 0.0046973315645019885, dphi_il: 0.07273510740329792, dphi_k_st: -0.15987348677698873, dphi_a_st: 0.007017187800959817, dphi_a_sw: 0.04833368191162714, bias: -0.4115270853956644}
      swing_ankle: {phi_a_sw: -0.0493954893146889, dphi_a_sw: 0.04659651659080501, bias: -0.0496740117376457}
      hip_adduction: {phi_a_st: -0.006244518395904815, dphi_a_st: 0.0863782593656319, phi_roll: -0.0050818979312774425, phi_yaw: -0.09015281003861837, phi_add: 0.07514987844012154, dphi_roll: 0.2553692660045988, dphi_yaw: 0.053732018815069206, dphi_add: 0.0361774691720643, bias: 0.15492625590635392}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546973973780514, inter_leg: 1.133714653653744, stance_knee: 0.9548313331479854, swing_knee: 1.0410512168886468, stance_ankle: 0.9694397852719917, swing_ankle: 0.9813095328107702, hip_adduction: 1.0210563764201093}
    pd_gains:
      upper_body: {kp: 36.8205693050577, kd: 1.0845829559548057}
      inter_leg: {kp: 28.07441516389779, kd: 0.19016766203277402}
      stance_knee: {kp: 39.617356725405195, kd: 1.2961219942868076}
      swing_knee: {kp: 2.718898746959032, kd: 0.0811942746969689}
      stance_ankle: {kp: 34.4413757931285, kd: 0.46749418116124974}
      swing_ankle: {kp: 6.729960398079358, kd: 0.4355855527014893}
      hip_adduction: {kp: 15.537578295818092, kd: 1.1191643159631286}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10997372216664805, phi_a_st: 0.055630513317852966, dphi_b: -0.12201556059763029, dphi_k_st: 0.05369963923524331, dphi_k_sw: 0.08932841620833569, dphi_a_st: -0.06826843811563206, bias: -0.2427781664860401}
      inter_leg: {phi_t_st: 0.1446587361590353, phi_il: 0.021046567383272374, phi_k_st: 0.034534375549499355, phi_k_sw: -0.035312116340028024, phi_a_st: -0.020156652563633564, dphi_il: -0.24264765720680678, bias: 0.7107054354466383}
      stance_knee: {phi_k_st: -0.12840958649925474, dphi_k_st: 0.0412009897556732, bias: 0.12114903429549992}
      swing_knee: {phi_k_sw: 0.08557649287517274, dphi_k_sw: -0.09046597288310396, bias: -0.07435994734292382}
      stance_ankle: {phi_b: -0.030993631372842296, phi_k_st: -0.05392142135532988, phi_a_st: 0.2050340926786028, phi_a_sw: 0.12885505738023373, dphi_t_st: 0.025195784736281996, dphi_il: 0.0721079829206475, dphi_k_st: -0.1400712384516352, dphi_a_st: 0.022466364527134006, dphi_a_sw: 0.04266538552785779, bias: -0.40027557352487403}
      swing_ankle: {phi_a_sw: -0.04805285785111981, dphi_a_sw: 0.06286069613335285, bias: -0.01483809788557729}
      hip_adduction: {phi_a_st: 0.06801671997813365, dphi_a_st: 0.09481597066174945, phi_roll: 0.014347978635480072, phi_yaw: -0.06942840636284023, phi_add: 0.06242048506231808, dphi_roll: 0.3044302851754073, dphi_yaw: 0.053567483099093094, dphi_add: 0.00980950752671644, bias: 0.1530363152744713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9312549417034053, inter_leg: 1.1127116656744658, stance_knee: 0.9721277282139156, swing_knee: 1.0658219701463674, stance_ankle: 0.9871710691744309, swing_ankle: 0.9786018484200913, hip_adduction: 1.0272057327875057}
    pd_gains:
      upper_body: {kp: 36.78192756235099, kd: 1.0531197607948588}
      inter_leg: {kp: 28.052933482680903, kd: 0.20488699993369583}
      stance_knee: {kp: 39.618652985950334, kd: 1.2531825142235478}
      swing_knee: {kp: 2.6892441830830376, kd: 0.060905962778042264}
      stance_ankle: {kp: 34.4392239214582, kd: 0.46415516550206687}
      swing_ankle: {kp: 6.738704312369734, kd: 0.45719302387843896}
      hip_adduction: {kp: 15.587583501601088, kd: 1.0937957978325004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.08770096801576219, phi_a_st: 0.08075913773295884, dphi_b: -0.14383019930280938, dphi_k_st: 0.04355029152337602, dphi_k_sw: 0.08790806094776693, dphi_a_st: -0.08252534886155125, bias: -0.2395855168034188}
      inter_leg: {phi_t_st: 0.11965344594958106, phi_il: 0.055251613372710257, phi_k_st: 0.04047078636039422, phi_k_sw: -0.039326896200439415, phi_a_st: 0.01647406960392412, dphi_il: -0.2282210575859666, bias: 0.6912325139445046}
      stance_knee: {phi_k_st: -0.11387930728859777, dphi_k_st: 0.034399908429932555, bias: 0.12016613559746155}
      swing_knee: {phi_k_sw: 0.08886520510347995, dphi_k_sw: -0.08348953117577432, bias: -0.09739390171415829}
      stance_ankle: {phi_b: -0.029865604127511367, phi_k_st: -0.06742175247391267, phi_a_st: 0.1811293845079799, phi_a_sw: 0.12788199972393896, dphi_t_st: 0.004118672951774589, dphi_il: 0.0636013354770056, dphi_k_st: -0.15866047885555226, dphi_a_st: -0.0030618733459228933, dphi_a_sw: 0.059687869461603336, bias: -0.40917041803950815}
      swing_ankle: {phi_a_sw: -0.06722485645833493, dphi_a_sw: 0.0506719141931916, bias: -0.03485332369862203}
      hip_adduction: {phi_a_st: 0.007389773901960328, dphi_a_st: 0.06571543334884683, phi_roll: 0.01133208900784163, phi_yaw: -0.09826310422294948, phi_add: 0.07707910727311736, dphi_roll: 0.26328951400282924, dphi_yaw: 0.07043502162081915, dphi_add: 0.0542613364363044, bias: 0.17774689395931087}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.959172783419966, inter_leg: 1.1035740232707432, stance_knee: 0.9771351711207179, swing_knee: 1.0422579738860924, stance_ankle: 0.9918692386584943, swing_ankle: 0.9702630302136422, hip_adduction: 1.0223042165921818}
    pd_gains:
      upper_body: {kp: 36.82016027446361, kd: 1.0326763268913046}
      inter_leg: {kp: 28.051367560314137, kd: 0.19929977850359692}
      stance_knee: {kp: 39.60535885988948, kd: 1.278194411076308}
      swing_knee: {kp: 2.718477038203286, kd: 0.07533256457140416}
      stance_ankle: {kp: 34.443273572159335, kd: 0.47579335621739305}
      swing_ankle: {kp: 6.717509543138167, kd: 0.4499143751996694}
      hip_adduction: {kp: 15.583969096260446, kd: 1.0763451440099525}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11329303566593041, phi_a_st: 0.06196463208695864, dphi_b: -0.15122858467723127, dphi_k_st: 0.04318259469725038, dphi_k_sw: 0.08964194731665917, dphi_a_st: -0.0767093935308089, bias: -0.23302984215173678}
      inter_leg: {phi_t_st: 0.14170131237284697, phi_il: 0.05145279507421982, phi_k_st: 0.037346447864527024, phi_k_sw: -0.03249893948242654, phi_a_st: 0.0004827516539575704, dphi_il: -0.2680726382546885, bias: 0.6729967487970147}
      stance_knee: {phi_k_st: -0.14928373862662675, dphi_k_st: 0.03695350972535279, bias: 0.11009607079550512}
      swing_knee: {phi_k_sw: 0.0874474655421686, dphi_k_sw: -0.08325737384192863, bias: -0.10270403515762096}
      stance_ankle: {phi_b: -0.03364756435105854, phi_k_st: -0.07061781239448016, phi_a_st: 0.18482699641508155, phi_a_sw: 0.12758043290821405, dphi_t_st: 0.01260648266475532, dphi_il: 0.07027131166101483, dphi_k_st: -0.15126525810176591, dphi_a_st: -0.0067915238476009745, dphi_a_sw: 0.009228462449587027, bias: -0.411453165678024}
      swing_ankle: {phi_a_sw: -0.0456222525179617, dphi_a_sw: -0.01041219332622919, bias: -0.036699307528280684}
      hip_adduction: {phi_a_st: 0.0612580594636869, dphi_a_st: 0.07595967967385188, phi_roll: 0.019078310422182006, phi_yaw: -0.07376409823993267, phi_add: 0.07939661674723408, dphi_roll: 0.30976647978357696, dphi_yaw: 0.054209832116524755, dphi_add: 0.03461833995707274, bias: 0.15191795397976765}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926013386113422, inter_leg: 1.1259470512635448, stance_knee: 0.9621429399902647, swing_knee: 1.0397878465952586, stance_ankle: 0.972546376283247, swing_ankle: 0.9637163944718867, hip_adduction: 0.9950055971402405}
    pd_gains:
      upper_body: {kp: 36.839385691774446, kd: 1.0500734153674205}
      inter_leg: {kp: 28.08256593080489, kd: 0.20704408698236879}
      stance_knee: {kp: 39.63803198002887, kd: 1.2781120811565965}
      swing_knee: {kp: 2.723972701558947, kd: 0.03926385341686932}
      stance_ankle: {kp: 34.437755686961665, kd: 0.4694717645114725}
      swing_ankle: {kp: 6.722389918482291, kd: 0.44422732384093866}
      hip_adduction: {kp: 15.55245812212919, kd: 1.1169010228545801}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09941365577711683, phi_a_st: 0.0896999920394048, dphi_b: -0.12046279129645675, dphi_k_st: 0.09368328191271824, dphi_k_sw: 0.09960832445193803, dphi_a_st: -0.0873527072351846, bias: -0.22997473091460746}
      inter_leg: {phi_t_st: 0.1309567954496419, phi_il: 0.04274234135417506, phi_k_st: 0.027247302754976926, phi_k_sw: -0.05986129998823454, phi_a_st: -0.019246829847744562, dphi_il: -0.23446909447549777, bias: 0.701419760661112}
      stance_knee: {phi_k_st: -0.1194036209501352, dphi_k_st: 0.04305126792538881, bias: 0.11356249987597715}
      swing_knee: {phi_k_sw: 0.07511183507088148, dphi_k_sw: -0.09553721870226861, bias: -0.09020959373459245}
      stance_ankle: {phi_b: -0.017653012551146197, phi_k_st: -0.06062506066044568, phi_a_st: 0.20916875243178884, phi_a_sw: 0.13373583324071753, dphi_t_st: 0.016702567288341005, dphi_il: 0.04940992043161397, dphi_k_st: -0.1513041943352975, dphi_a_st: 0.023782328146297185, dphi_a_sw: 0.0377003441567586, bias: -0.41850877302696166}
      swing_ankle: {phi_a_sw: -0.027310791534432617, dphi_a_sw: 0.02567942665257099, bias: -0.03512744408781711}
      hip_adduction: {phi_a_st: 0.0693501982802058, dphi_a_st: 0.1221142202712934, phi_roll: 0.002880359784688155, phi_yaw: -0.06543959320829001, phi_add: 0.06652709193357728, dphi_roll: 0.29272896693864, dphi_yaw: 0.040504701091363615, dphi_add: 0.04854657498084529, bias: 0.15087328310487827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93562154932544, inter_leg: 1.1330652429084616, stance_knee: 0.9777443717019602, swing_knee: 1.0413528240740857, stance_ankle: 0.980025520494633, swing_ankle: 0.9823256692636979, hip_adduction: 1.0309793468621151}
    pd_gains:
      upper_body: {kp: 36.77502675966443, kd: 1.041149819178152}
      inter_leg: {kp: 28.076877004663043, kd: 0.19165602481090732}
      stance_knee: {kp: 39.62154516837242, kd: 1.2646510608170036}
      swing_knee: {kp: 2.679083358840087, kd: 0.07455884712701893}
      stance_ankle: {kp: 34.42099535686488, kd: 0.48260314963022355}
      swing_ankle: {kp: 6.737973195750293, kd: 0.4420526146732581}
      hip_adduction: {kp: 15.580081432724654, kd: 1.0915798414728473}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09228892867640646, phi_a_st: 0.0939827806892911, dphi_b: -0.14545915510002955, dphi_k_st: 0.045373403482560956, dphi_k_sw: 0.0651748975311503, dphi_a_st: -0.0756649087495965, bias: -0.23257257712367}
      inter_leg: {phi_t_st: 0.15331843151683883, phi_il: 0.06762944097918862, phi_k_st: 0.04020584471479872, phi_k_sw: -0.03432551959864453, phi_a_st: -0.021069720378227838, dphi_il: -0.2831748273888782, bias: 0.6887205989109926}
      stance_knee: {phi_k_st: -0.14895096303956448, dphi_k_st: 0.011622390533791174, bias: 0.11075738727432442}
      swing_knee: {phi_k_sw: 0.04935397011823633, dphi_k_sw: -0.08553885834166267, bias: -0.07814011264025215}
      stance_ankle: {phi_b: -0.04366778325195741, phi_k_st: -0.061412755200443814, phi_a_st: 0.18759441583617795, phi_a_sw: 0.11603873869301373, dphi_t_st: 0.014920269889672091, dphi_il: 0.04208639030357798, dphi_k_st: -0.1755672850929582, dphi_a_st: 0.01373771437565126, dphi_a_sw: 0.03253921732483246, bias: -0.399210773082117}
      swing_ankle: {phi_a_sw: -0.06331773103957886, dphi_a_sw: 0.054938256180421176, bias: -0.04592961228607937}
      hip_adduction: {phi_a_st: 0.0702569152768081, dphi_a_st: 0.09051785020114952, phi_roll: 0.016508893330145925, phi_yaw: -0.08809843532374924, phi_add: 0.07994035975893272, dphi_roll: 0.29827216897611825, dphi_yaw: 0.05785750985163171, dphi_add: 0.04189865818324731, bias: 0.15533939755759849}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270270377164361, inter_leg: 1.1330318604101164, stance_knee: 0.9508365983216824, swing_knee: 1.058339119009327, stance_ankle: 1.0051900461054284, swing_ankle: 0.9626924935403279, hip_adduction: 1.0294162817909513}
    pd_gains:
      upper_body: {kp: 36.814062234917174, kd: 1.052964188034669}
      inter_leg: {kp: 28.04666519661902, kd: 0.22482400433770516}
      stance_knee: {kp: 39.64273681073474, kd: 1.2759690348233368}
      swing_knee: {kp: 2.7286097189883125, kd: 0.0345220668682821}
      stance_ankle: {kp: 34.45622968992126, kd: 0.46824564322864726}
      swing_ankle: {kp: 6.694237908368821, kd: 0.45144692668837777}
      hip_adduction: {kp: 15.534801134544267, kd: 1.1025747861019008}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09000807377401339, phi_a_st: 0.08298090469880139, dphi_b: -0.14311449270470528, dphi_k_st: 0.085241860555073, dphi_k_sw: 0.0811699585488925, dphi_a_st: -0.06770732685371239, bias: -0.22618495198419716}
      inter_leg: {phi_t_st: 0.1363142564721504, phi_il: 0.061960463911615, phi_k_st: 0.03130692034949525, phi_k_sw: -0.05619619596056584, phi_a_st: -0.011345749139039326, dphi_il: -0.23809085782095454, bias: 0.6886202590312845}
      stance_knee: {phi_k_st: -0.12120764536432006, dphi_k_st: 0.03073844951910881, bias: 0.0923243576074247}
      swing_knee: {phi_k_sw: 0.09762467791216041, dphi_k_sw: -0.08963810621025095, bias: -0.10136291884866473}
      stance_ankle: {phi_b: -0.028338237659856172, phi_k_st: -0.048624317981082826, phi_a_st: 0.21344922237911934, phi_a_sw: 0.11558356229865067, dphi_t_st: 0.02222580878946554, dphi_il: 0.059644714585000105, dphi_k_st: -0.16378923600771184, dphi_a_st: 0.014725537753742895, dphi_a_sw: 0.025607181516708336, bias: -0.4092579667736085}
      swing_ankle: {phi_a_sw: -0.024896633867558714, dphi_a_sw: 0.054722159001029835, bias: -0.04747246610478509}
      hip_adduction: {phi_a_st: 0.02963821236517446, dphi_a_st: 0.06941648387494634, phi_roll: 0.018946103127301977, phi_yaw: -0.06388039852097484, phi_add: 0.10286662634331732, dphi_roll: 0.24744307446777217, dphi_yaw: 0.05972427874195706, dphi_add: 0.024887138290229413, bias: 0.16038597965305576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9370683751362396, inter_leg: 1.1347863148455457, stance_knee: 0.9585886419195108, swing_knee: 1.0323156598716396, stance_ankle: 0.9661494442910186, swing_ankle: 0.9746458040648882, hip_adduction: 1.0180142536864842}
    pd_gains:
      upper_body: {kp: 36.84826802515284, kd: 1.0448076555413945}
      inter_leg: {kp: 28.068072713113267, kd: 0.21384315189397504}
      stance_knee: {kp: 39.636232539377716, kd: 1.29755323154922}
      swing_knee: {kp: 2.7177800639408276, kd: 0.08784389793683914}
      stance_ankle: {kp: 34.436646397386895, kd: 0.47478183536362095}
      swing_ankle: {kp: 6.733597742769856, kd: 0.46927373358929286}
      hip_adduction: {kp: 15.54325644387601, kd: 1.0781811833528012}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11190789065197901, phi_a_st: 0.0695899404807764, dphi_b: -0.14432658998517536, dphi_k_st: 0.04742526651443276, dphi_k_sw: 0.08220703603977839, dphi_a_st: -0.07170767018802146, bias: -0.23747177163033834}
      inter_leg: {phi_t_st: 0.1290964736355191, phi_il: 0.018716365438814744, phi_k_st: 0.02293916873142272, phi_k_sw: -0.06405500033184706, phi_a_st: -0.016023383798044463, dphi_il: -0.28112018964049257, bias: 0.7230950770243947}
      stance_knee: {phi_k_st: -0.17504762820770944, dphi_k_st: 0.03987921202259481, bias: 0.113153483237459}
      swing_knee: {phi_k_sw: 0.10067596623667005, dphi_k_sw: -0.0962743729021374, bias: -0.07855094791539824}
      stance_ankle: {phi_b: -0.006946164468053096, phi_k_st: -0.07586246615565444, phi_a_st: 0.1563243533389467, phi_a_sw: 0.08973366363678, dphi_t_st: 0.010064538438017011, dphi_il: 0.04638665319690466, dphi_k_st: -0.1475987225365022, dphi_a_st: 0.007246306596934377, dphi_a_sw: 0.0457985763229955, bias: -0.4075135264782333}
      swing_ankle: {phi_a_sw: -0.04523058786434741, dphi_a_sw: 0.0519881713653971, bias: -0.013358981247247256}
      hip_adduction: {phi_a_st: 0.02966094852737584, dphi_a_st: 0.097766599110532, phi_roll: 0.022753535957811793, phi_yaw: -0.07963422889091701, phi_add: 0.06328916490463804, dphi_roll: 0.26405000931771966, dphi_yaw: 0.07858447549835813, dphi_add: 0.004465877622661207, bias: 0.14393401633964814}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335204424367157, inter_leg: 1.124686540736235, stance_knee: 0.9636448360447996, swing_knee: 1.046067056439492, stance_ankle: 0.9908847820451637, swing_ankle: 0.9697323246949602, hip_adduction: 1.0307025754256436}
    pd_gains:
      upper_body: {kp: 36.829296989675896, kd: 1.0609792298768248}
      inter_leg: {kp: 28.044305750706634, kd: 0.23875245597000883}
      stance_knee: {kp: 39.64013904140194, kd: 1.2627550991605256}
      swing_knee: {kp: 2.7076102654496315, kd: 0.06190135435908848}
      stance_ankle: {kp: 34.42122472044271, kd: 0.4729958240759826}
      swing_ankle: {kp: 6.713843512383549, kd: 0.4603909742188347}
      hip_adduction: {kp: 15.570157440898416, kd: 1.1436857040817818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11636744182402584, phi_a_st: 0.1084496899055315, dphi_b: -0.1478342897620419, dphi_k_st: 0.04855226218375285, dphi_k_sw: 0.07528714503020204, dphi_a_st: -0.04815209363674457, bias: -0.22098799301021332}
      inter_leg: {phi_t_st: 0.12541975574761488, phi_il: 0.049350446802986114, phi_k_st: 0.035090894167445506, phi_k_sw: -0.06797808408462046, phi_a_st: -0.016724234349644068, dphi_il: -0.2771312479941679, bias: 0.674365360533167}
      stance_knee: {phi_k_st: -0.12393700722791941, dphi_k_st: 0.02069405430374325, bias: 0.10244543563410341}
      swing_knee: {phi_k_sw: 0.11638504308095389, dphi_k_sw: -0.06898364120018693, bias: -0.09601651383619328}
      stance_ankle: {phi_b: -0.03198394465148777, phi_k_st: -0.04712064899899054, phi_a_st: 0.17992382636965, phi_a_sw: 0.07266182364986762, dphi_t_st: 0.011711067178689251, dphi_il: 0.03717430555775568, dphi_k_st: -0.15757417764613324, dphi_a_st: -0.006186328460349206, dphi_a_sw: 0.04670592263849235, bias: -0.4120394409871192}
      swing_ankle: {phi_a_sw: -0.06125155854401486, dphi_a_sw: -0.0024240574625873906, bias: -0.04797828530477122}
      hip_adduction: {phi_a_st: 0.010233765282044963, dphi_a_st: 0.07052976176103509, phi_roll: 0.008572913429190691, phi_yaw: -0.08939159308425493, phi_add: 0.046085015548564125, dphi_roll: 0.2989872623575833, dphi_yaw: 0.035460712487780634, dphi_add: 0.019189925404969808, bias: 0.1694195395114438}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251478939284293, inter_leg: 1.128226301043851, stance_knee: 0.9951648939004912, swing_knee: 1.0343596131293114, stance_ankle: 0.9769022119257256, swing_ankle: 0.9990992921479706, hip_adduction: 0.9907089912804262}
    pd_gains:
      upper_body: {kp: 36.83682590565347, kd: 1.055947611198297}
      inter_leg: {kp: 28.09449708281381, kd: 0.20521763823172492}
      stance_knee: {kp: 39.64038576953183, kd: 1.2830951391479768}
      swing_knee: {kp: 2.694756233935661, kd: 0.06109434944018928}
      stance_ankle: {kp: 34.446427131336854, kd: 0.47196045310414314}
      swing_ankle: {kp: 6.714482796945041, kd: 0.4516126797834535}
      hip_adduction: {kp: 15.568398377088364, kd: 1.1123902567440558}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10416923545425176, phi_a_st: 0.08307066318206033, dphi_b: -0.12429329485775441, dphi_k_st: 0.06044077898712084, dphi_k_sw: 0.0897604123949144, dphi_a_st: -0.0709272708076152, bias: -0.23761577449324187}
      inter_leg: {phi_t_st: 0.14388160615292203, phi_il: 0.04495071556556414, phi_k_st: 0.0395691837870561, phi_k_sw: -0.03007383250728684, phi_a_st: -0.018470894390244727, dphi_il: -0.24466986114524417, bias: 0.6856960101840296}
      stance_knee: {phi_k_st: -0.15700477405265073, dphi_k_st: 0.04479519966894417, bias: 0.10395797452563046}
      swing_knee: {phi_k_sw: 0.08591564116932997, dphi_k_sw: -0.05827299191939968, bias: -0.10782408409683424}
      stance_ankle: {phi_b: -0.015188726496180617, phi_k_st: -0.054175769134257985, phi_a_st: 0.16534083603317895, phi_a_sw: 0.07894551371692868, dphi_t_st: 0.03476880111498519, dphi_il: 0.048749533858592285, dphi_k_st: -0.1518771369254719, dphi_a_st: 0.0036345035436015413, dphi_a_sw: 0.049159351686262516, bias: -0.4139789903294987}
      swing_ankle: {phi_a_sw: -0.049152727625951936, dphi_a_sw: 0.02820627717527088, bias: -0.013960012589979684}
      hip_adduction: {phi_a_st: 0.06521642030861127, dphi_a_st: 0.10814763350894914, phi_roll: -0.03903641196888283, phi_yaw: -0.09763946004227735, phi_add: 0.04258751372904751, dphi_roll: 0.30180507161361314, dphi_yaw: 0.04201565714357804, dphi_add: 0.050810785566127045, bias: 0.1612347296591529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9481287415617458, inter_leg: 1.1217739797449966, stance_knee: 0.9852035638381704, swing_knee: 1.0470442402483628, stance_ankle: 0.9918760619732541, swing_ankle: 0.9620572299058554, hip_adduction: 1.036865450710545}
    pd_gains:
      upper_body: {kp: 36.784329072573456, kd: 1.0632151698159358}
      inter_leg: {kp: 28.03386360505982, kd: 0.24581527923156937}
      stance_knee: {kp: 39.63814440813805, kd: 1.2747628177557646}
      swing_knee: {kp: 2.697395500469361, kd: 0.06433155935849896}
      stance_ankle: {kp: 34.490996435511015, kd: 0.46826599953609405}
      swing_ankle: {kp: 6.719626579705921, kd: 0.4659478340315794}
      hip_adduction: {kp: 15.574510170928198, kd: 1.1114167644657902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.11917825700744092, phi_a_st: 0.08414429740790583, dphi_b: -0.14334714529442308, dphi_k_st: 0.04887128325315944, dphi_k_sw: 0.08147411767279854, dphi_a_st: -0.0714179527444139, bias: -0.24219937694946483}
      inter_leg: {phi_t_st: 0.13616682974919656, phi_il: 0.0692585668818816, phi_k_st: 0.018547969641097454, phi_k_sw: -0.0680938445336125, phi_a_st: -0.018513640993498427, dphi_il: -0.23892513071004512, bias: 0.688072344375956}
      stance_knee: {phi_k_st: -0.11354347167329394, dphi_k_st: 0.028598383705389342, bias: 0.10735246231319173}
      swing_knee: {phi_k_sw: 0.0994969142189481, dphi_k_sw: -0.09139660002164146, bias: -0.09585184012049207}
      stance_ankle: {phi_b: -0.023971354983500198, phi_k_st: -0.05038523613777952, phi_a_st: 0.1617948362918865, phi_a_sw: 0.09335159740808677, dphi_t_st: 0.01155536177895037, dphi_il: 0.04277796374923892, dphi_k_st: -0.1611423233211842, dphi_a_st: 0.01075809887232855, dphi_a_sw: 0.05672996639401007, bias: -0.42122325696137786}
      swing_ankle: {phi_a_sw: -0.05804908751841994, dphi_a_sw: 0.05104882482116962, bias: -0.021380385477011852}
      hip_adduction: {phi_a_st: 0.04029458936224972, dphi_a_st: 0.07246358214542992, phi_roll: 0.0205921962968741, phi_yaw: -0.10747926238498297, phi_add: 0.052754055989693106, dphi_roll: 0.28989849220465086, dphi_yaw: 0.058794684809803065, dphi_add: 0.021092771890174666, bias: 0.1770356479423819}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373379406260267, inter_leg: 1.1230714525735466, stance_knee: 0.9684479986465269, swing_knee: 0.9761749778689285, stance_ankle: 0.9655421843005747, swing_ankle: 0.9775869825327291, hip_adduction: 1.069675809361562}
    pd_gains:
      upper_body: {kp: 36.83576228015387, kd: 1.0520242072532182}
      inter_leg: {kp: 28.05827487423882, kd: 0.2006008504365331}
      stance_knee: {kp: 39.6466831154275, kd: 1.2882115816347173}
      swing_knee: {kp: 2.7094886408157492, kd: 0.05072311424921749}
      stance_ankle: {kp: 34.436884081571115, kd: 0.46261147590529306}
      swing_ankle: {kp: 6.70842417996557, kd: 0.44808271532437544}
      hip_adduction: {kp: 15.561207708223165, kd: 1.1395957685608085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09334404508259744, phi_a_st: 0.09267218765541534, dphi_b: -0.17795990296726438, dphi_k_st: 0.058861766851275824, dphi_k_sw: 0.05395716243649783, dphi_a_st: -0.0752433995456276, bias: -0.24485591817302574}
      inter_leg: {phi_t_st: 0.1288674988937501, phi_il: 0.04978030733972069, phi_k_st: 0.020841408067405903, phi_k_sw: -0.07494613433936669, phi_a_st: -0.0169119609743663, dphi_il: -0.2706086023005539, bias: 0.705586359819087}
      stance_knee: {phi_k_st: -0.16569714680584108, dphi_k_st: 0.0050118930911835415, bias: 0.11059064692977748}
      swing_knee: {phi_k_sw: 0.060471513206802295, dphi_k_sw: -0.08349694149557296, bias: -0.08424071942203867}
      stance_ankle: {phi_b: -0.015239194420070407, phi_k_st: -0.072088963637303, phi_a_st: 0.21609381352837098, phi_a_sw: 0.0866076282857987, dphi_t_st: 0.021350578664049037, dphi_il: 0.06193247966378869, dphi_k_st: -0.13361925597968088, dphi_a_st: 0.0049338091347610165, dphi_a_sw: 0.035708429026940526, bias: -0.3917271219886104}
      swing_ankle: {phi_a_sw: -0.05753259651380914, dphi_a_sw: -0.01143597534482692, bias: -0.029059354220885666}
      hip_adduction: {phi_a_st: 0.05054897448106913, dphi_a_st: 0.10832743595304788, phi_roll: 0.007779105344503366, phi_yaw: -0.10053575988967034, phi_add: 0.10917804601766194, dphi_roll: 0.272993261326666, dphi_yaw: 0.05664752563424641, dphi_add: -0.0065975389073299005, bias: 0.16759058757651807}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524711315741404, inter_leg: 1.1034339506261572, stance_knee: 0.9871628576832046, swing_knee: 1.0582586112111183, stance_ankle: 0.9795716376636248, swing_ankle: 0.977643025472381, hip_adduction: 1.0302033088669975}
    pd_gains:
      upper_body: {kp: 36.789616794412176, kd: 1.0521021202944774}
      inter_leg: {kp: 28.05949892048296, kd: 0.22921394514647114}
      stance_knee: {kp: 39.61925540577203, kd: 1.295479251421638}
      swing_knee: {kp: 2.6774188557227365, kd: 0.06798557889287389}
      stance_ankle: {kp: 34.4410002978225, kd: 0.4687335644340626}
      swing_ankle: {kp: 6.741076199341643, kd: 0.45090504436838097}
      hip_adduction: {kp: 15.588863665972262, kd: 1.1025931153556314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09712831975750873, phi_a_st: 0.08586972565266078, dphi_b: -0.14593311971796633, dphi_k_st: 0.08656233096209186, dphi_k_sw: 0.0664662798832506, dphi_a_st: -0.07824325338519957, bias: -0.2408838701110649}
      inter_leg: {phi_t_st: 0.14718034265793492, phi_il: 0.029487143928162072, phi_k_st: 0.03591259336039168, phi_k_sw: -0.03822707449352756, phi_a_st: -0.0002291474429997921, dphi_il: -0.21820655790459476, bias: 0.675998419480691}
      stance_knee: {phi_k_st: -0.12640806540151803, dphi_k_st: 0.037467345179373494, bias: 0.13458405076980803}
      swing_knee: {phi_k_sw: 0.11630185733967614, dphi_k_sw: -0.10637294761353396, bias: -0.0778983612968214}
      stance_ankle: {phi_b: -0.046949568742813114, phi_k_st: -0.07520792983775478, phi_a_st: 0.18754662696462013, phi_a_sw: 0.11723037273880949, dphi_t_st: 0.02892637817025552, dphi_il: 0.0556700589972782, dphi_k_st: -0.15238931288430965, dphi_a_st: 0.018863225499670132, dphi_a_sw: 0.04594204728745473, bias: -0.40778090858764765}
      swing_ankle: {phi_a_sw: -0.054050414854930215, dphi_a_sw: 0.027458037441038974, bias: -0.03675456296364767}
      hip_adduction: {phi_a_st: 0.07122192435645378, dphi_a_st: 0.08834948282631012, phi_roll: 0.01370664034561175, phi_yaw: -0.07471741800581211, phi_add: 0.07161938208806987, dphi_roll: 0.30228974973006967, dphi_yaw: 0.055744274885127496, dphi_add: 0.03444169299933235, bias: 0.15424981768635715}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344979494997214, inter_leg: 1.1065469126183274, stance_knee: 0.9700764005649899, swing_knee: 1.0699790362552017, stance_ankle: 0.9824676385291704, swing_ankle: 0.9647267059669101, hip_adduction: 1.017694221623444}
    pd_gains:
      upper_body: {kp: 36.812676369520524, kd: 1.048957646346573}
      inter_leg: {kp: 28.058461925856815, kd: 0.23452816891564304}
      stance_knee: {kp: 39.610364972095, kd: 1.2595788709993256}
      swing_knee: {kp: 2.7013092671294876, kd: 0.0704860103578012}
      stance_ankle: {kp: 34.43718709487546, kd: 0.4718752917085642}
      swing_ankle: {kp: 6.7354518548433395, kd: 0.43678078050312574}
      hip_adduction: {kp: 15.582828453248974, kd: 1.0911819072336078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09255023032111316, phi_a_st: 0.08356690478187626, dphi_b: -0.1580433594132893, dphi_k_st: 0.09568322343247415, dphi_k_sw: 0.0821344309072878, dphi_a_st: -0.07261338967106169, bias: -0.2426791858422369}
      inter_leg: {phi_t_st: 0.12277718836189029, phi_il: 0.03664353827927753, phi_k_st: 0.05173916995007658, phi_k_sw: -0.05648197572266297, phi_a_st: -0.025600861391775573, dphi_il: -0.2563921046031532, bias: 0.6879637974286117}
      stance_knee: {phi_k_st: -0.11756874867908068, dphi_k_st: 0.030453492171619384, bias: 0.11194480301615353}
      swing_knee: {phi_k_sw: 0.09935953517985813, dphi_k_sw: -0.0852734076361701, bias: -0.07587679801791121}
      stance_ankle: {phi_b: -0.03810290265050194, phi_k_st: -0.0670728188803325, phi_a_st: 0.18548210439299237, phi_a_sw: 0.13124283044327487, dphi_t_st: 0.00792335975613186, dphi_il: 0.04423271345946928, dphi_k_st: -0.15530586247731837, dphi_a_st: 0.007447356428463193, dphi_a_sw: 0.061074094157548865, bias: -0.41693695690010085}
      swing_ankle: {phi_a_sw: -0.07144102193032953, dphi_a_sw: -0.015734548341084047, bias: -0.03542489444301881}
      hip_adduction: {phi_a_st: 0.0036921487812250076, dphi_a_st: 0.06322463014978728, phi_roll: 0.012366120573610317, phi_yaw: -0.09666965023179469, phi_add: 0.06574878509280326, dphi_roll: 0.2588560225387079, dphi_yaw: 0.06383224207508169, dphi_add: 0.04098843540434821, bias: 0.17949174147434216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9791664919901143, inter_leg: 1.15659346166199, stance_knee: 1.0155228271387184, swing_knee: 1.047965959417242, stance_ankle: 0.9968050182936992, swing_ankle: 0.9902320157411112, hip_adduction: 1.0334896299696543}
    pd_gains:
      upper_body: {kp: 36.83222373814577, kd: 1.0431359240490732}
      inter_leg: {kp: 28.07607064025686, kd: 0.18271615854329723}
      stance_knee: {kp: 39.642420050429536, kd: 1.29686561434403}
      swing_knee: {kp: 2.712974690430064, kd: 0.077865059238245}
      stance_ankle: {kp: 34.439173733287426, kd: 0.45375566231580355}
      swing_ankle: {kp: 6.697718890224051, kd: 0.43590999096412814}
      hip_adduction: {kp: 15.584804567656896, kd: 1.1100863524166602}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.09801016665227344, phi_a_st: 0.09370940364204307, dphi_b: -0.11330544556615221, dphi_k_st: 0.06417681390257717, dphi_k_sw: 0.09772083748430425, dphi_a_st: -0.08785379572202068, bias: -0.23466725966348886}
      inter_leg: {phi_t_st: 0.14200362464509764, phi_il: 0.02010344358085991, phi_k_st: 0.04766833070874611, phi_k_sw: -0.06315731431722907, phi_a_st: -0.0009236229744142903, dphi_il: -0.22490041703955507, bias: 0.6994945850867071}
      stance_knee: {phi_k_st: -0.10962288282365536, dphi_k_st: 0.009343307170716322, bias: 0.14027320102686008}
      swing_knee: {phi_k_sw: 0.07340556301160285, dphi_k_sw: -0.09160696535829993, bias: -0.09614791936233755}
      stance_ankle: {phi_b: -0.02094338353006576, phi_k_st: -0.06077316033892525, phi_a_st: 0.16956024244936338, phi_a_sw: 0.1463976158916775, dphi_t_st: 0.026815617896598157, dphi_il: 0.06257401844075758, dphi_k_st: -0.18582151002307065, dphi_a_st: 0.0062733639046828795, dphi_a_sw: 0.0372694809376718, bias: -0.4263419958174478}
      swing_ankle: {phi_a_sw: -0.05615441978140469, dphi_a_sw: 0.013820674436810019, bias: -0.034108105787621745}
      hip_adduction: {phi_a_st: -0.01005409898528675, dphi_a_st: 0.07841354566002377, phi_roll: -0.030878542563906604, phi_yaw: -0.08965399028541177, phi_add: 0.05855275011964294, dphi_roll: 0.3140848187594226, dphi_yaw: 0.07447351667303247, dphi_add: 0.047642673610998304, bias: 0.15394465549874078}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482235616678734, inter_leg: 1.1306336834872182, stance_knee: 0.9641137328774689, swing_knee: 0.9809689375060668, stance_ankle: 0.9695397632465094, swing_ankle: 0.9770879516910965, hip_adduction: 1.0619962460440804}
    pd_gains:
      upper_body: {kp: 36.83176668528274, kd: 1.0560667847748448}
      inter_leg: {kp: 28.06865143907063, kd: 0.1960827785301072}
      stance_knee: {kp: 39.65357195667506, kd: 1.299876029040788}
      swing_knee: {kp: 2.7134795986432483, kd: 0.04792662614759311}
      stance_ankle: {kp: 34.43966739031147, kd: 0.457456757127125}
      swing_ankle: {kp: 6.70097965575648, kd: 0.45490535306980295}
      hip_adduction: {kp: 15.564238788599576, kd: 1.1459342669467865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 0.10014773276376138, phi_a_st: 0.09847435910167812, dphi_b: -0.18095977432128912, dphi_k_st: 0.06036493032432073, dphi_k_sw: 0.05305587186786949, dphi_a_st: -0.07586122603143196, bias: -0.24544475314872408}
      inter_leg: {phi_t_st: 0.13671717047770907, phi_il: 0.04904405349813916, phi_k_st: 0.028301319561095956, phi_k_sw: -0.06716649351415827, phi_a_st: -0.008995900535153483, dphi_il: -0.26917252782915463, bias: 0.7180610818631954}
      stance_knee: {phi_k_st: -0.16879814029688636, dphi_k_st: -0.0021775649441299954, bias: 0.0982806492619353}
      swing_knee: {phi_k_sw: 0.05398688660813058, dphi_k_sw: -0.08078832530270559, bias: -0.08743364528653971}
      stance_ankle: {phi_b: -0.01689049901168385, phi_k_st: -0.06618635889022932, phi_a_st: 0.21606181421822002, phi_a_sw: 0.08251292510049392, dphi_t_st: 0.021241663507911977, dphi_il: 0.05203442345399189, dphi_k_st: -0.13611187894588075, dphi_a_st: 0.01393377822472191, dphi_a_sw: 0.03656723205684087, bias: -0.38840166005542726}
      swing_ankle: {phi_a_sw: -0.05067622710944702, dphi_a_sw: -0.008598118113249554, bias: -0.028294266140566477}
      hip_adduction: {phi_a_st: 0.04634304756438975, dphi_a_st: 0.09782217884147457, phi_roll: 0.006051249109955985, phi_yaw: -0.10193367081174673, phi_add: 0.11114767398766573, dphi_roll: 0.285804171195423, dphi_yaw: 0.05674465731296335, dphi_add: -0.012790679589607903, bias: 0.16006703240702747}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 9b56ddb32260e5d9
