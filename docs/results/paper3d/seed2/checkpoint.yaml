lrwalk_checkpoint: 1
config_hash: 906b25616ffd4258
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 262
generation: 262
evaluations: 39300
generation_rows: 262
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177, 65.729996595543, 66.79296898490274, 66.71304725683002, 66.12556864498984, 66.33956289550835, 66.05675591220214, 65.23276351058985, 66.8571770616396, 65.47696452389442, 65.99098785083626, 66.04888928275736, 66.57283954054502, 65.87377712305135, 66.01527982455137, 67.58094336142284, 67.55263917866407, 66.67749029825214]
previous_elite_fitness: []
elite_generation: [212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 252, 253, 254, 255, 256, 257, 258, 259, 260, 261]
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
    learning_rates: {upper_body: 0.9358813132473408, inter_leg: 1.11576117462507, stance_knee: 1.0022609633335466, swing_knee: 1.0526527083116535, stance_ankle: 0.9788583792585408, swing_ankle: 0.974765577696472, hip_adduction: 1.0267021413097102}
    pd_gains:
      upper_body: {kp: 36.793448370003325, kd: 1.0553462240804994}
      inter_leg: {kp: 28.069298663754626, kd: 0.22932385276643907}
      stance_knee: {kp: 39.61763391035025, kd: 1.2801709688411893}
      swing_knee: {kp: 2.6872674541387505, kd: 0.07632984207210615}
      stance_ankle: {kp: 34.42906361633329, kd: 0.4550149199717264}
      swing_ankle: {kp: 6.728221375649865, kd: 0.4707530528406018}
      hip_adduction: {kp: 15.591672751741239, kd: 1.0967718356936011}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11735561058324463, phi_a_st: 0.09313581209655682, dphi_b: -0.13795965897700174, dphi_k_st: 0.08870156456476933, dphi_k_sw: 0.07561429023823384, dphi_a_st: -0.0774646434983226, bias: -0.2353749626551574}
      inter_leg: {phi_t_st: 0.11856752901434074, phi_il: 0.04766501819912087, phi_k_st: 0.025613524101417963, phi_k_sw: -0.05743569471697509, phi_a_st: -0.0219388981985173, dphi_il: -0.24779846110079448, bias: 0.692706620865507}
      stance_knee: {phi_k_st: -0.1521165875306036, dphi_k_st: 0.03261443660391862, bias: 0.1417503573199764}
      swing_knee: {phi_k_sw: 0.08580600922561867, dphi_k_sw: -0.06783426520574035, bias: -0.08378345832315157}
      stance_ankle: {phi_b: -0.028153646964986047, phi_k_st: -0.06038905259799424, phi_a_st: 0.1654290662849289, phi_a_sw: 0.1221886586794252, dphi_t_st: 0.013593420065519658, dphi_il: 0.04993747201516079, dphi_k_st: -0.16076068287754608, dphi_a_st: 0.018303794037148862, dphi_a_sw: 0.042090904351323045, bias: -0.414800041074624}
      swing_ankle: {phi_a_sw: -0.05207089280922988, dphi_a_sw: -0.014065513129600207, bias: -0.052376911630897485}
      hip_adduction: {phi_a_st: 0.06944169698319055, dphi_a_st: 0.05705369538122825, phi_roll: -0.025548412887351594, phi_yaw: -0.08190658664326263, phi_add: 0.07234670902246859, dphi_roll: 0.3018942065548402, dphi_yaw: 0.06997631898923724, dphi_add: 0.049896922016987456, bias: 0.17211578496403934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9519001785788205, inter_leg: 1.122847462207802, stance_knee: 0.9977688192146835, swing_knee: 1.0416859925419466, stance_ankle: 0.9809493622870746, swing_ankle: 0.955800322681229, hip_adduction: 1.0242864074735656}
    pd_gains:
      upper_body: {kp: 36.79256646707964, kd: 1.0514044837741598}
      inter_leg: {kp: 28.069789161417145, kd: 0.18977145982943414}
      stance_knee: {kp: 39.61552632601412, kd: 1.2657607113638987}
      swing_knee: {kp: 2.689046648361515, kd: 0.05103663602559045}
      stance_ankle: {kp: 34.43461474956194, kd: 0.4572457436235681}
      swing_ankle: {kp: 6.693623712451165, kd: 0.43547077700045306}
      hip_adduction: {kp: 15.57484352841575, kd: 1.0952774182502047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10559745668621243, phi_a_st: 0.08963957187331976, dphi_b: -0.12813243900818927, dphi_k_st: 0.07827967215953126, dphi_k_sw: 0.05651112302734917, dphi_a_st: -0.07795435228649757, bias: -0.22843589483712798}
      inter_leg: {phi_t_st: 0.14698985603948517, phi_il: 0.057699900703606116, phi_k_st: 0.01647564501241967, phi_k_sw: -0.03582140856054902, phi_a_st: 0.015579537025787696, dphi_il: -0.23634309150401472, bias: 0.7094118871526872}
      stance_knee: {phi_k_st: -0.14762003302249765, dphi_k_st: 0.03725342600777355, bias: 0.1440983229166708}
      swing_knee: {phi_k_sw: 0.08807020321731343, dphi_k_sw: -0.08804025964588635, bias: -0.1008627850276515}
      stance_ankle: {phi_b: -0.032717612185346925, phi_k_st: -0.060863422464910236, phi_a_st: 0.17231191089049241, phi_a_sw: 0.13281930262002217, dphi_t_st: 0.021915287586856576, dphi_il: 0.06304883335326925, dphi_k_st: -0.1346929014798839, dphi_a_st: 0.023942487872272877, dphi_a_sw: 0.05297242652901062, bias: -0.405572902243432}
      swing_ankle: {phi_a_sw: -0.05072494319118632, dphi_a_sw: 0.022803475570346222, bias: -0.05529396113784374}
      hip_adduction: {phi_a_st: 0.00784684127165651, dphi_a_st: 0.0993289623970684, phi_roll: -0.019945435156202798, phi_yaw: -0.0702252022346919, phi_add: 0.08166720236429492, dphi_roll: 0.29536717550563274, dphi_yaw: 0.025685085281228027, dphi_add: 0.0474708813235003, bias: 0.14315463219370922}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9557796386544668, inter_leg: 1.1375546462354593, stance_knee: 0.9975588095980406, swing_knee: 0.982510915063531, stance_ankle: 1.0004407511764406, swing_ankle: 0.9591783633507605, hip_adduction: 1.0133135859800055}
    pd_gains:
      upper_body: {kp: 36.800688148895624, kd: 1.0598409360680314}
      inter_leg: {kp: 28.06851868129483, kd: 0.18160146418966133}
      stance_knee: {kp: 39.64446552316598, kd: 1.277887056066555}
      swing_knee: {kp: 2.7037040810818787, kd: 0.03251779670251632}
      stance_ankle: {kp: 34.44895982145683, kd: 0.46955726565649697}
      swing_ankle: {kp: 6.716330767505509, kd: 0.4642983036305481}
      hip_adduction: {kp: 15.531293494704716, kd: 1.1131754301943246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10468872337848865, phi_a_st: 0.0959111200572321, dphi_b: -0.16009896612118515, dphi_k_st: 0.026257275345735402, dphi_k_sw: 0.08626126660835239, dphi_a_st: -0.07457054409070821, bias: -0.21576428137551337}
      inter_leg: {phi_t_st: 0.12426033539984425, phi_il: 0.04423312894459823, phi_k_st: 0.03898931731439906, phi_k_sw: -0.05930626839870356, phi_a_st: -0.010867060103036237, dphi_il: -0.24851920726418716, bias: 0.6911151425131008}
      stance_knee: {phi_k_st: -0.15568607487236477, dphi_k_st: 0.025022094363214207, bias: 0.13745180637131085}
      swing_knee: {phi_k_sw: 0.10048327345791455, dphi_k_sw: -0.06335328702011944, bias: -0.11940314908454457}
      stance_ankle: {phi_b: -0.020695264773712207, phi_k_st: -0.05578338411856256, phi_a_st: 0.2342670667472867, phi_a_sw: 0.11490572042013664, dphi_t_st: 0.03441766910156542, dphi_il: 0.06606333295858513, dphi_k_st: -0.1518058348822959, dphi_a_st: 0.022989328548992854, dphi_a_sw: 0.04854555174199024, bias: -0.414238899612896}
      swing_ankle: {phi_a_sw: -0.02369528639544386, dphi_a_sw: 0.061280923040659616, bias: -0.02582919633218728}
      hip_adduction: {phi_a_st: -0.014595449966471007, dphi_a_st: 0.06856385381097224, phi_roll: 0.0004517568873039983, phi_yaw: -0.08558742525027896, phi_add: 0.11415671846205068, dphi_roll: 0.30089579727802274, dphi_yaw: 0.05726009780956541, dphi_add: 0.043655862245855936, bias: 0.1526949857808223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493191507128518, inter_leg: 1.1021482797395004, stance_knee: 0.9889632906018389, swing_knee: 1.0567430616507292, stance_ankle: 0.9776603242799681, swing_ankle: 0.9767383481861274, hip_adduction: 1.0206833106909168}
    pd_gains:
      upper_body: {kp: 36.780094593761085, kd: 1.0597164191904214}
      inter_leg: {kp: 28.058919225361034, kd: 0.19176696538375576}
      stance_knee: {kp: 39.62289073092526, kd: 1.2682225552780086}
      swing_knee: {kp: 2.6947884677355223, kd: 0.047050684311102486}
      stance_ankle: {kp: 34.423344136907836, kd: 0.4614319452339185}
      swing_ankle: {kp: 6.711767697604735, kd: 0.47591345723460254}
      hip_adduction: {kp: 15.556025298023764, kd: 1.1249906237211074}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1209654232420756, phi_a_st: 0.08302583627533142, dphi_b: -0.14085971980466483, dphi_k_st: 0.08131691058805596, dphi_k_sw: 0.06295282895449596, dphi_a_st: -0.07985704380276792, bias: -0.24132843479846694}
      inter_leg: {phi_t_st: 0.15973085723170094, phi_il: 0.05243675681166149, phi_k_st: 0.023435106331667326, phi_k_sw: -0.03526263512768167, phi_a_st: -0.007065450716948628, dphi_il: -0.2745456470087385, bias: 0.675905209841528}
      stance_knee: {phi_k_st: -0.1438546633507878, dphi_k_st: 0.027873188163650208, bias: 0.1226735341404619}
      swing_knee: {phi_k_sw: 0.08894257960867115, dphi_k_sw: -0.08202210482105708, bias: -0.0821360599661297}
      stance_ankle: {phi_b: -0.016957697051770224, phi_k_st: -0.07242038566448504, phi_a_st: 0.16258274691233945, phi_a_sw: 0.14583397184723268, dphi_t_st: 0.04503867926727995, dphi_il: 0.06180699254232999, dphi_k_st: -0.14517950889400252, dphi_a_st: 0.02322416602442213, dphi_a_sw: 0.055505197206929986, bias: -0.3946793302858546}
      swing_ankle: {phi_a_sw: -0.07069448599356452, dphi_a_sw: 0.04322589785432387, bias: -0.0359289193163915}
      hip_adduction: {phi_a_st: 0.06616499850348831, dphi_a_st: 0.10403353310560477, phi_roll: -0.021333313565636298, phi_yaw: -0.08799456565850483, phi_add: 0.07292931892419129, dphi_roll: 0.3108072147069529, dphi_yaw: 0.05709502542865521, dphi_add: 0.04620937276363167, bias: 0.14538126284080632}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9665885033461967, inter_leg: 1.109753773220356, stance_knee: 1.0084614110050247, swing_knee: 1.060212004352443, stance_ankle: 0.9775090100515503, swing_ankle: 0.9710890859787793, hip_adduction: 1.018512768995453}
    pd_gains:
      upper_body: {kp: 36.839787215568876, kd: 1.0486832804017485}
      inter_leg: {kp: 28.072749370717208, kd: 0.2304632010206092}
      stance_knee: {kp: 39.64368867484667, kd: 1.2826632420056352}
      swing_knee: {kp: 2.7105917009524676, kd: 0.06957513801191985}
      stance_ankle: {kp: 34.450693932766846, kd: 0.46605864333679814}
      swing_ankle: {kp: 6.699146739423279, kd: 0.4575351174125663}
      hip_adduction: {kp: 15.556542906841216, kd: 1.095924551606292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11571349992829062, phi_a_st: 0.0887708697648555, dphi_b: -0.1445593051136872, dphi_k_st: 0.08578492728041094, dphi_k_sw: 0.07836762487138765, dphi_a_st: -0.06863436254303662, bias: -0.2415376928082522}
      inter_leg: {phi_t_st: 0.1371869478028123, phi_il: 0.031177920293125688, phi_k_st: 0.03409528631321996, phi_k_sw: -0.06008294408808865, phi_a_st: 0.01377530771731443, dphi_il: -0.2827824616180117, bias: 0.7076032605378174}
      stance_knee: {phi_k_st: -0.1373259370209781, dphi_k_st: 0.03590501247958376, bias: 0.11127339368240403}
      swing_knee: {phi_k_sw: 0.1012367064444909, dphi_k_sw: -0.052411327961909046, bias: -0.10930096262707502}
      stance_ankle: {phi_b: -0.02409639961372104, phi_k_st: -0.056909531131556154, phi_a_st: 0.16480604857866285, phi_a_sw: 0.12200783273502706, dphi_t_st: 0.013438947025079135, dphi_il: 0.0571764816587029, dphi_k_st: -0.15080057322346838, dphi_a_st: 0.03461655052782658, dphi_a_sw: 0.028986973012685983, bias: -0.41731235797360344}
      swing_ankle: {phi_a_sw: -0.04491542452159546, dphi_a_sw: 0.08170779669042864, bias: -0.03523768776367169}
      hip_adduction: {phi_a_st: 0.05477712348196912, dphi_a_st: 0.10199479950031128, phi_roll: -0.02423874236423799, phi_yaw: -0.06420138571475634, phi_add: 0.07541049877508825, dphi_roll: 0.3179475496363734, dphi_yaw: 0.04842027482884595, dphi_add: 0.02779288408542387, bias: 0.1587085153170558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438906214130962, inter_leg: 1.1146399772992694, stance_knee: 1.0009639396950365, swing_knee: 1.0682953897130976, stance_ankle: 0.9862763865763653, swing_ankle: 0.9806560583619441, hip_adduction: 1.0213947548834525}
    pd_gains:
      upper_body: {kp: 36.75906708847008, kd: 1.0687291698293244}
      inter_leg: {kp: 28.07506076931209, kd: 0.2211276821189841}
      stance_knee: {kp: 39.63638243488029, kd: 1.2808236512414757}
      swing_knee: {kp: 2.70614277646914, kd: 0.06653820052165439}
      stance_ankle: {kp: 34.41080162973307, kd: 0.4589023815720312}
      swing_ankle: {kp: 6.714833256074896, kd: 0.45638199734728274}
      hip_adduction: {kp: 15.582616599352708, kd: 1.1012291785483117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10452812121342277, phi_a_st: 0.0779845132180175, dphi_b: -0.1199530443406099, dphi_k_st: 0.05083191472034776, dphi_k_sw: 0.09099262353232282, dphi_a_st: -0.06955551529473326, bias: -0.23383523720870644}
      inter_leg: {phi_t_st: 0.14773052923962066, phi_il: 0.04384384355196002, phi_k_st: 0.02406662039991418, phi_k_sw: -0.05108865583032143, phi_a_st: 0.008515664503183036, dphi_il: -0.23780960926666014, bias: 0.712022842295417}
      stance_knee: {phi_k_st: -0.14076527959938956, dphi_k_st: 0.04473683468081708, bias: 0.14857622031811069}
      swing_knee: {phi_k_sw: 0.09346530807548728, dphi_k_sw: -0.08851788233076134, bias: -0.098347347096704}
      stance_ankle: {phi_b: -0.028262943525869205, phi_k_st: -0.07190881918924062, phi_a_st: 0.17125310636739627, phi_a_sw: 0.14315663988063734, dphi_t_st: 0.03515667678620264, dphi_il: 0.0779131633185909, dphi_k_st: -0.14878804768582152, dphi_a_st: 0.025283507856422565, dphi_a_sw: 0.041824519830806234, bias: -0.4056520367453176}
      swing_ankle: {phi_a_sw: -0.0666884352061163, dphi_a_sw: 0.06015378936854331, bias: -0.028605397147082566}
      hip_adduction: {phi_a_st: 0.08434981042985953, dphi_a_st: 0.04960070533013782, phi_roll: 0.022746599903559563, phi_yaw: -0.09263159441832801, phi_add: 0.08725294803849538, dphi_roll: 0.30922722939361175, dphi_yaw: 0.05759420153827741, dphi_add: 0.028106446263355116, bias: 0.15397924022022552}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9634568926804375, inter_leg: 1.1430774847942478, stance_knee: 0.9584476327059295, swing_knee: 1.0686049810978309, stance_ankle: 0.9818675583786982, swing_ankle: 0.9759150415403439, hip_adduction: 1.0314788619168198}
    pd_gains:
      upper_body: {kp: 36.79686951220733, kd: 1.074571897658021}
      inter_leg: {kp: 28.102583263510173, kd: 0.2459221860618617}
      stance_knee: {kp: 39.63371014765693, kd: 1.3024279703025317}
      swing_knee: {kp: 2.7084934047760707, kd: 0.05433131737363375}
      stance_ankle: {kp: 34.449000166817996, kd: 0.44712224173557186}
      swing_ankle: {kp: 6.75878897643014, kd: 0.466337966379225}
      hip_adduction: {kp: 15.601414113780628, kd: 1.0881491664685943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1202852996443876, phi_a_st: 0.10124401398380109, dphi_b: -0.13227967809223243, dphi_k_st: 0.04785393120245793, dphi_k_sw: 0.08970997311829851, dphi_a_st: -0.07414697317585665, bias: -0.23191004961083347}
      inter_leg: {phi_t_st: 0.11466615028080868, phi_il: 0.07752633549709632, phi_k_st: 0.0074230568966479485, phi_k_sw: -0.049482631372472136, phi_a_st: -0.017824221406581325, dphi_il: -0.25888557431294523, bias: 0.6871999228467683}
      stance_knee: {phi_k_st: -0.12813714308489366, dphi_k_st: 0.039258233069180797, bias: 0.10782198482550552}
      swing_knee: {phi_k_sw: 0.11134750549529458, dphi_k_sw: -0.06568175598061302, bias: -0.11060096479997628}
      stance_ankle: {phi_b: -0.017901942509029926, phi_k_st: -0.07695378642163661, phi_a_st: 0.2134737267617779, phi_a_sw: 0.15152686896503811, dphi_t_st: 0.02050763937519816, dphi_il: 0.06350423532526633, dphi_k_st: -0.171423734880759, dphi_a_st: 0.01411586663876072, dphi_a_sw: 0.04157062237745743, bias: -0.4002488860693922}
      swing_ankle: {phi_a_sw: -0.0467792656769094, dphi_a_sw: 0.06052440129865, bias: -0.04125650993348232}
      hip_adduction: {phi_a_st: 0.05667839689228708, dphi_a_st: 0.05488723006157426, phi_roll: 0.018535979071638307, phi_yaw: -0.08037929635225803, phi_add: 0.091736557611751, dphi_roll: 0.23361793589837157, dphi_yaw: 0.09205041541279636, dphi_add: 0.039948823691309907, bias: 0.1592834187414906}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9634568926804375, inter_leg: 1.1430774847942478, stance_knee: 0.9584476327059295, swing_knee: 1.0686049810978309, stance_ankle: 0.9818675583786982, swing_ankle: 0.9759150415403439, hip_adduction: 1.0314788619168198}
    pd_gains:
      upper_body: {kp: 36.79686951220733, kd: 1.074571897658021}
      inter_leg: {kp: 28.102583263510173, kd: 0.2459221860618617}
      stance_knee: {kp: 39.63371014765693, kd: 1.3024279703025317}
      swing_knee: {kp: 2.7084934047760707, kd: 0.05433131737363375}
      stance_ankle: {kp: 34.449000166817996, kd: 0.44712224173557186}
      swing_ankle: {kp: 6.75878897643014, kd: 0.466337966379225}
      hip_adduction: {kp: 15.601414113780628, kd: 1.0881491664685943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1202852996443876, phi_a_st: 0.10124401398380109, dphi_b: -0.13227967809223243, dphi_k_st: 0.04785393120245793, dphi_k_sw: 0.08970997311829851, dphi_a_st: -0.07414697317585665, bias: -0.23191004961083347}
      inter_leg: {phi_t_st: 0.11466615028080868, phi_il: 0.07752633549709632, phi_k_st: 0.0074230568966479485, phi_k_sw: -0.049482631372472136, phi_a_st: -0.017824221406581325, dphi_il: -0.25888557431294523, bias: 0.6871999228467683}
      stance_knee: {phi_k_st: -0.12813714308489366, dphi_k_st: 0.039258233069180797, bias: 0.10782198482550552}
      swing_knee: {phi_k_sw: 0.11134750549529458, dphi_k_sw: -0.06568175598061302, bias: -0.11060096479997628}
      stance_ankle: {phi_b: -0.017901942509029926, phi_k_st: -0.07695378642163661, phi_a_st: 0.2134737267617779, phi_a_sw: 0.15152686896503811, dphi_t_st: 0.02050763937519816, dphi_il: 0.06350423532526633, dphi_k_st: -0.171423734880759, dphi_a_st: 0.01411586663876072, dphi_a_sw: 0.04157062237745743, bias: -0.4002488860693922}
      swing_ankle: {phi_a_sw: -0.0467792656769094, dphi_a_sw: 0.06052440129865, bias: -0.04125650993348232}
      hip_adduction: {phi_a_st: 0.05667839689228708, dphi_a_st: 0.05488723006157426, phi_roll: 0.018535979071638307, phi_yaw: -0.08037929635225803, phi_add: 0.091736557611751, dphi_roll: 0.23361793589837157, dphi_yaw: 0.09205041541279636, dphi_add: 0.039948823691309907, bias: 0.1592834187414906}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671980767664207, inter_leg: 1.1440079682615383, stance_knee: 1.009477525428689, swing_knee: 1.064780213681569, stance_ankle: 0.9828562382248585, swing_ankle: 0.9765040221241954, hip_adduction: 1.023541143650281}
    pd_gains:
      upper_body: {kp: 36.758430958522744, kd: 1.054181528934055}
      inter_leg: {kp: 28.047927056328493, kd: 0.21004891174174864}
      stance_knee: {kp: 39.596359853641346, kd: 1.2999079551373522}
      swing_knee: {kp: 2.7009081152613077, kd: 0.056102779694419014}
      stance_ankle: {kp: 34.423320255647376, kd: 0.4559566597515191}
      swing_ankle: {kp: 6.711007233470112, kd: 0.42831802264460267}
      hip_adduction: {kp: 15.584265009576962, kd: 1.099479639198143}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11221294986023136, phi_a_st: 0.10087229691324498, dphi_b: -0.15135803864088623, dphi_k_st: 0.06098114175535428, dphi_k_sw: 0.09062654390974863, dphi_a_st: -0.09408811188370783, bias: -0.234278018721196}
      inter_leg: {phi_t_st: 0.14515052828942498, phi_il: 0.038840819273901046, phi_k_st: 0.035450331464634915, phi_k_sw: -0.0571644563109253, phi_a_st: 0.005673461251559347, dphi_il: -0.2946941554610804, bias: 0.6868183419278149}
      stance_knee: {phi_k_st: -0.14510489636597293, dphi_k_st: 0.01263373719822056, bias: 0.12499884709741711}
      swing_knee: {phi_k_sw: 0.06732778974868225, dphi_k_sw: -0.07857149128661728, bias: -0.08956376846022066}
      stance_ankle: {phi_b: -0.0245070578251504, phi_k_st: -0.0772917035585533, phi_a_st: 0.1508081643297303, phi_a_sw: 0.13548062140929962, dphi_t_st: 0.005111148453904644, dphi_il: 0.0751443066793821, dphi_k_st: -0.17822972381602503, dphi_a_st: 0.01637269019924412, dphi_a_sw: 0.041610965797830336, bias: -0.41158834952069284}
      swing_ankle: {phi_a_sw: -0.06909094231890915, dphi_a_sw: 0.05476755589026963, bias: -0.026371474758917164}
      hip_adduction: {phi_a_st: 0.07438030231040703, dphi_a_st: 0.10265716091133616, phi_roll: 0.003415192579448695, phi_yaw: -0.07622876022392966, phi_add: 0.09825129074303945, dphi_roll: 0.298048095055279, dphi_yaw: 0.06432782339664787, dphi_add: 0.048675502093367184, bias: 0.1353216730385965}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9882357431796917, inter_leg: 1.1464114156601306, stance_knee: 0.9805177118229612, swing_knee: 1.06274265437627, stance_ankle: 0.99745373193584, swing_ankle: 0.9752320160661847, hip_adduction: 1.021973122902653}
    pd_gains:
      upper_body: {kp: 36.77010073455658, kd: 1.0773540933818706}
      inter_leg: {kp: 28.10000599240889, kd: 0.24321197183321344}
      stance_knee: {kp: 39.619687631062305, kd: 1.2813117197938309}
      swing_knee: {kp: 2.708736924294911, kd: 0.061912270258085204}
      stance_ankle: {kp: 34.448152498701354, kd: 0.459379333011905}
      swing_ankle: {kp: 6.673124599142683, kd: 0.42095501914803024}
      hip_adduction: {kp: 15.589984057937023, kd: 1.0954564668324085}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.122469520633553, phi_a_st: 0.08195571395109141, dphi_b: -0.11801019170819942, dphi_k_st: 0.03740853675047622, dphi_k_sw: 0.07507725222257793, dphi_a_st: -0.07765000544662652, bias: -0.25457986711746006}
      inter_leg: {phi_t_st: 0.17055109126028706, phi_il: 0.028728789334870032, phi_k_st: 0.035205736771131056, phi_k_sw: -0.05525464995622414, phi_a_st: -0.008814078514522997, dphi_il: -0.28844852951186023, bias: 0.6877190928548523}
      stance_knee: {phi_k_st: -0.1306606386449112, dphi_k_st: 0.05128674023203233, bias: 0.0987606773867664}
      swing_knee: {phi_k_sw: 0.0952848478318232, dphi_k_sw: -0.06358957400056829, bias: -0.09027423861201163}
      stance_ankle: {phi_b: -0.011279514827511066, phi_k_st: -0.08695735970927854, phi_a_st: 0.14888783724484822, phi_a_sw: 0.1342231295742772, dphi_t_st: 0.030540845133269472, dphi_il: 0.06666495781178028, dphi_k_st: -0.16524281006402772, dphi_a_st: 0.006793795568691685, dphi_a_sw: 0.03356111231258241, bias: -0.3957687700389529}
      swing_ankle: {phi_a_sw: -0.03762396713317125, dphi_a_sw: 0.04868295118776865, bias: -0.034797452519967055}
      hip_adduction: {phi_a_st: 0.055727854244651626, dphi_a_st: 0.10211333205198732, phi_roll: 0.008383183985007099, phi_yaw: -0.11232487580087294, phi_add: 0.09100632318347288, dphi_roll: 0.2875059702949786, dphi_yaw: 0.0371244332344432, dphi_add: 0.025545043258174034, bias: 0.14410074112779242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9348250930145683, inter_leg: 1.1290393233921034, stance_knee: 1.0172285334023368, swing_knee: 1.0581005531965455, stance_ankle: 0.9899303988734082, swing_ankle: 0.9782794162958464, hip_adduction: 1.0408453999814267}
    pd_gains:
      upper_body: {kp: 36.771596762811214, kd: 1.0623936808076275}
      inter_leg: {kp: 28.0966537222308, kd: 0.2484134805070409}
      stance_knee: {kp: 39.628086879517355, kd: 1.2988807485591087}
      swing_knee: {kp: 2.708522840258474, kd: 0.04734262701745751}
      stance_ankle: {kp: 34.434509636782465, kd: 0.454647886211949}
      swing_ankle: {kp: 6.673208705490798, kd: 0.46525336062890715}
      hip_adduction: {kp: 15.588016400003653, kd: 1.1013720806551044}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10345472917373535, phi_a_st: 0.08398086742183479, dphi_b: -0.1334321687274859, dphi_k_st: 0.06704637056622167, dphi_k_sw: 0.08497414543489397, dphi_a_st: -0.07172655443636757, bias: -0.2363917552573096}
      inter_leg: {phi_t_st: 0.11360929225644206, phi_il: 0.08475669575719291, phi_k_st: 0.03248868889167426, phi_k_sw: -0.04803298778291044, phi_a_st: -0.001527072174219817, dphi_il: -0.25282012866192644, bias: 0.6820391966265086}
      stance_knee: {phi_k_st: -0.11564700658253685, dphi_k_st: 0.04169137181812152, bias: 0.12019529310845707}
      swing_knee: {phi_k_sw: 0.08096635947372524, dphi_k_sw: -0.06161451258251527, bias: -0.0904746478869593}
      stance_ankle: {phi_b: -0.020306568637066008, phi_k_st: -0.07069002838726908, phi_a_st: 0.21675966141089636, phi_a_sw: 0.112656055488872, dphi_t_st: 0.03119932284001971, dphi_il: 0.06787911305143919, dphi_k_st: -0.17286530788019094, dphi_a_st: 0.024027971960704275, dphi_a_sw: 0.04298275670004134, bias: -0.4039959159699608}
      swing_ankle: {phi_a_sw: -0.053699503122675074, dphi_a_sw: 0.07663808631860974, bias: -0.022151352739790554}
      hip_adduction: {phi_a_st: 0.05102239308725542, dphi_a_st: 0.07134829251796351, phi_roll: 0.000997606449030364, phi_yaw: -0.10350441617414051, phi_add: 0.08693018364647047, dphi_roll: 0.32026490486722636, dphi_yaw: 0.05127125200202745, dphi_add: 0.055287668403974796, bias: 0.15049083164918223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372421022185651, inter_leg: 1.1278180563884133, stance_knee: 1.011732986474043, swing_knee: 1.063323088787443, stance_ankle: 0.9812448481413479, swing_ankle: 0.9729975218246284, hip_adduction: 1.0400119636894023}
    pd_gains:
      upper_body: {kp: 36.7706596412018, kd: 1.0626961015218839}
      inter_leg: {kp: 28.102848062757374, kd: 0.2520594600361678}
      stance_knee: {kp: 39.635542271220196, kd: 1.2935734355898176}
      swing_knee: {kp: 2.714946118599742, kd: 0.051712764782999535}
      stance_ankle: {kp: 34.43340106613708, kd: 0.45429516906815925}
      swing_ankle: {kp: 6.66631877128839, kd: 0.4726615480623688}
      hip_adduction: {kp: 15.586023210774172, kd: 1.0982609780435777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10811947392554497, phi_a_st: 0.08061717131881978, dphi_b: -0.12915131148249384, dphi_k_st: 0.07162712248564272, dphi_k_sw: 0.08597037336581458, dphi_a_st: -0.07435711930350287, bias: -0.23383862540992228}
      inter_leg: {phi_t_st: 0.11143871241845925, phi_il: 0.08430347514175182, phi_k_st: 0.03507416439903832, phi_k_sw: -0.0462744041808851, phi_a_st: -0.0036658335380625132, dphi_il: -0.25426112974998255, bias: 0.6806520568476458}
      stance_knee: {phi_k_st: -0.11081584470770577, dphi_k_st: 0.03228230436642204, bias: 0.11845002503765642}
      swing_knee: {phi_k_sw: 0.07745504497843402, dphi_k_sw: -0.060373250480592645, bias: -0.08482049522556427}
      stance_ankle: {phi_b: -0.016592142168591933, phi_k_st: -0.0671867190480302, phi_a_st: 0.2134442715705984, phi_a_sw: 0.11975406017996507, dphi_t_st: 0.03158806629706437, dphi_il: 0.07223626815689826, dphi_k_st: -0.16884010389085483, dphi_a_st: 0.019530409614344532, dphi_a_sw: 0.0419600558251504, bias: -0.3986252715009824}
      swing_ankle: {phi_a_sw: -0.046783075099415525, dphi_a_sw: 0.07303784191896177, bias: -0.021976276797454865}
      hip_adduction: {phi_a_st: 0.05707759096588617, dphi_a_st: 0.07613895991755096, phi_roll: 0.0061662506845969805, phi_yaw: -0.10171304242819418, phi_add: 0.09320056947023671, dphi_roll: 0.3209863758405864, dphi_yaw: 0.046079865626754604, dphi_add: 0.05665249126078382, bias: 0.15374639900273135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9754619592642639, inter_leg: 1.1425697603512597, stance_knee: 0.9619702339938296, swing_knee: 1.063986627677586, stance_ankle: 1.0003619434491344, swing_ankle: 0.9424206710995873, hip_adduction: 1.0235927420724438}
    pd_gains:
      upper_body: {kp: 36.75312571345473, kd: 1.040348423688238}
      inter_leg: {kp: 28.081551961548666, kd: 0.24262842098094686}
      stance_knee: {kp: 39.64705665188475, kd: 1.3070565648142622}
      swing_knee: {kp: 2.7018487497536126, kd: 0.047837550468408006}
      stance_ankle: {kp: 34.415510812116224, kd: 0.47655298872447177}
      swing_ankle: {kp: 6.712457270878302, kd: 0.45379729352406434}
      hip_adduction: {kp: 15.588007175769318, kd: 1.1136663962683677}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1168873361929691, phi_a_st: 0.07237635104149762, dphi_b: -0.13047427926083313, dphi_k_st: 0.04254905471381149, dphi_k_sw: 0.09610944906797339, dphi_a_st: -0.10220056485925964, bias: -0.23893438421087124}
      inter_leg: {phi_t_st: 0.12114875622567754, phi_il: 0.03579527463940601, phi_k_st: 0.03969012943465287, phi_k_sw: -0.04737648129334821, phi_a_st: 0.0036352151823158584, dphi_il: -0.23262391731069615, bias: 0.6902594091652742}
      stance_knee: {phi_k_st: -0.13875392764080266, dphi_k_st: 0.083510671993982, bias: 0.12963330543989132}
      swing_knee: {phi_k_sw: 0.05449772538036449, dphi_k_sw: -0.0657010790593848, bias: -0.04875892936514408}
      stance_ankle: {phi_b: -0.019097450103935015, phi_k_st: -0.08664405255925763, phi_a_st: 0.18987622844260235, phi_a_sw: 0.16822976230305026, dphi_t_st: 0.01587757748970241, dphi_il: 0.07996482237234058, dphi_k_st: -0.15344822287698462, dphi_a_st: 0.01597886280731105, dphi_a_sw: 0.08078799954706645, bias: -0.4080878897215355}
      swing_ankle: {phi_a_sw: -0.0424542287614112, dphi_a_sw: 0.058855875712279744, bias: -0.01439260751809395}
      hip_adduction: {phi_a_st: 0.01035125091438502, dphi_a_st: 0.055802435954875176, phi_roll: 0.028086201361977706, phi_yaw: -0.08714624081852974, phi_add: 0.07398800765336257, dphi_roll: 0.28724817461600727, dphi_yaw: 0.037781781455058394, dphi_add: 0.025622170705319507, bias: 0.17020727819045858}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9581967669443984, inter_leg: 1.1016547027250763, stance_knee: 1.010321033703198, swing_knee: 1.0714673007715232, stance_ankle: 0.9807060362939815, swing_ankle: 0.9794181586640018, hip_adduction: 1.0362519136301171}
    pd_gains:
      upper_body: {kp: 36.84524018984584, kd: 1.0822333700655078}
      inter_leg: {kp: 28.090605380115758, kd: 0.25658443905157763}
      stance_knee: {kp: 39.637027189584664, kd: 1.2577407569632852}
      swing_knee: {kp: 2.7297198223422994, kd: 0.053213279489806385}
      stance_ankle: {kp: 34.44773971440437, kd: 0.45492217616375796}
      swing_ankle: {kp: 6.708900211475879, kd: 0.4265537009171797}
      hip_adduction: {kp: 15.577374045214446, kd: 1.0863423852169571}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13603003644892273, phi_a_st: 0.09821998666997704, dphi_b: -0.14423783487058264, dphi_k_st: 0.08308453187942084, dphi_k_sw: 0.08656601561296001, dphi_a_st: -0.08223518571514576, bias: -0.238844551535617}
      inter_leg: {phi_t_st: 0.1644197598934678, phi_il: 0.06475538773717006, phi_k_st: 0.019235180444362773, phi_k_sw: -0.0639281611913077, phi_a_st: -0.00576073993368659, dphi_il: -0.2618695410033843, bias: 0.7299690483178471}
      stance_knee: {phi_k_st: -0.1252339756897254, dphi_k_st: 0.045427314050789994, bias: 0.1229075506740341}
      swing_knee: {phi_k_sw: 0.1088206811620167, dphi_k_sw: -0.0504077402958198, bias: -0.08418217429661977}
      stance_ankle: {phi_b: -0.009551559834087854, phi_k_st: -0.062409324047104774, phi_a_st: 0.21729453260714557, phi_a_sw: 0.13777264794439553, dphi_t_st: 0.030641036187048137, dphi_il: 0.07345903615731954, dphi_k_st: -0.17154060481586206, dphi_a_st: 0.017106077343333248, dphi_a_sw: 0.03255396699803407, bias: -0.40910846556480535}
      swing_ankle: {phi_a_sw: -0.048657599813946156, dphi_a_sw: 0.05748137468370077, bias: -0.019581647506165655}
      hip_adduction: {phi_a_st: 0.07997438203998646, dphi_a_st: 0.05333701421444037, phi_roll: -0.029772747196089883, phi_yaw: -0.10045370547751527, phi_add: 0.09086221540002988, dphi_roll: 0.2789017715258654, dphi_yaw: 0.04959975676333595, dphi_add: 0.05664902760185596, bias: 0.1474175444683959}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9818818798274814, inter_leg: 1.133482857863592, stance_knee: 0.9931086285892307, swing_knee: 1.059883246821875, stance_ankle: 0.9870079005184857, swing_ankle: 0.9670422174979989, hip_adduction: 1.01206172613477}
    pd_gains:
      upper_body: {kp: 36.73324532718454, kd: 1.068096499817863}
      inter_leg: {kp: 28.077757735520247, kd: 0.23623609922013492}
      stance_knee: {kp: 39.61733064616315, kd: 1.2676761263554104}
      swing_knee: {kp: 2.691471144761655, kd: 0.09236977052692592}
      stance_ankle: {kp: 34.438641778569675, kd: 0.47368859680987097}
      swing_ankle: {kp: 6.702300254082292, kd: 0.43327792228742407}
      hip_adduction: {kp: 15.574840283514925, kd: 1.080176134995654}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13243650307966015, phi_a_st: 0.09390000963253367, dphi_b: -0.12814080047064627, dphi_k_st: 0.06819664567154596, dphi_k_sw: 0.09232467985771914, dphi_a_st: -0.06290630956067482, bias: -0.23327099406412816}
      inter_leg: {phi_t_st: 0.15904690867130475, phi_il: 0.0285516281489141, phi_k_st: 0.04440686253532925, phi_k_sw: -0.053211511324668864, phi_a_st: 0.0005526732230316913, dphi_il: -0.26017032037226456, bias: 0.6966332543759655}
      stance_knee: {phi_k_st: -0.13971071206692043, dphi_k_st: 0.03173670311705319, bias: 0.14592152862869762}
      swing_knee: {phi_k_sw: 0.0799265890024983, dphi_k_sw: -0.05978950049688182, bias: -0.08980699690026872}
      stance_ankle: {phi_b: -0.025705856514466618, phi_k_st: -0.07621199412651755, phi_a_st: 0.17567339652395642, phi_a_sw: 0.10936032235181421, dphi_t_st: 0.03271069898155699, dphi_il: 0.07093619664473345, dphi_k_st: -0.13573315633563407, dphi_a_st: 0.005124431552532076, dphi_a_sw: 0.039087723575243066, bias: -0.42607938659755723}
      swing_ankle: {phi_a_sw: -0.0548567961874715, dphi_a_sw: 0.05732184081676385, bias: -0.04491403114152755}
      hip_adduction: {phi_a_st: 0.013934044784985328, dphi_a_st: 0.04131636765799743, phi_roll: -0.015242605180850405, phi_yaw: -0.10720872567367173, phi_add: 0.09108159942264847, dphi_roll: 0.280251151134004, dphi_yaw: 0.05987083482472081, dphi_add: 0.07061768034847483, bias: 0.171010100400046}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9844008890818866, inter_leg: 1.1395143950715878, stance_knee: 0.9935402751235121, swing_knee: 1.057348555669136, stance_ankle: 0.9939495804994264, swing_ankle: 0.9737621302943341, hip_adduction: 1.0137317346176884}
    pd_gains:
      upper_body: {kp: 36.846963906434326, kd: 1.0688974225091377}
      inter_leg: {kp: 28.04986589292469, kd: 0.2455132148040416}
      stance_knee: {kp: 39.61456585254106, kd: 1.2810870205816802}
      swing_knee: {kp: 2.6954246651634275, kd: 0.05723514195596916}
      stance_ankle: {kp: 34.43848418359635, kd: 0.41880096468690875}
      swing_ankle: {kp: 6.702098982585633, kd: 0.43785345335700043}
      hip_adduction: {kp: 15.58351759865125, kd: 1.0729916333052474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1350866301948429, phi_a_st: 0.09396437367828124, dphi_b: -0.13727213669336075, dphi_k_st: 0.055553055903556484, dphi_k_sw: 0.08966573796259829, dphi_a_st: -0.06958974362710742, bias: -0.22815137945342925}
      inter_leg: {phi_t_st: 0.15390380985898588, phi_il: 0.027869326894031193, phi_k_st: 0.03882443288048923, phi_k_sw: -0.056138192061838454, phi_a_st: 0.002391438968049546, dphi_il: -0.2541151899754252, bias: 0.6876129812783732}
      stance_knee: {phi_k_st: -0.17126988150755001, dphi_k_st: 0.03269397857217797, bias: 0.15239018881426605}
      swing_knee: {phi_k_sw: 0.08558200872309443, dphi_k_sw: -0.05772179726749155, bias: -0.08742318638910151}
      stance_ankle: {phi_b: -0.03474097379198684, phi_k_st: -0.08981746149706697, phi_a_st: 0.15725317738796235, phi_a_sw: 0.11969756555633558, dphi_t_st: 0.0375972951325497, dphi_il: 0.07246782816252918, dphi_k_st: -0.13380243777064915, dphi_a_st: 0.002677364540225435, dphi_a_sw: 0.031495689595767845, bias: -0.41278077681966}
      swing_ankle: {phi_a_sw: -0.05571171403336736, dphi_a_sw: 0.0509973075643047, bias: -0.04024546684268738}
      hip_adduction: {phi_a_st: 0.01524342995346816, dphi_a_st: 0.04998895086510124, phi_roll: -0.020748678956773944, phi_yaw: -0.09546358920132347, phi_add: 0.08374082455521169, dphi_roll: 0.29183431176940183, dphi_yaw: 0.034477811191509646, dphi_add: -0.003674735726943804, bias: 0.1707251165679275}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9821008784511636, inter_leg: 1.1282176164395634, stance_knee: 0.9960084059255885, swing_knee: 1.0508699473484882, stance_ankle: 0.975232288477109, swing_ankle: 0.9858548101210877, hip_adduction: 0.9918893901564465}
    pd_gains:
      upper_body: {kp: 36.80004875377725, kd: 1.0616819496578664}
      inter_leg: {kp: 28.09589901828592, kd: 0.2349242328464948}
      stance_knee: {kp: 39.65618909049462, kd: 1.2948636082524236}
      swing_knee: {kp: 2.725604841033541, kd: 0.05172376164490239}
      stance_ankle: {kp: 34.444660171032275, kd: 0.43766680735141217}
      swing_ankle: {kp: 6.670265146435158, kd: 0.43715104312034125}
      hip_adduction: {kp: 15.585328472804767, kd: 1.1041839908445037}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11878996482739017, phi_a_st: 0.07962669901295204, dphi_b: -0.17249786281241855, dphi_k_st: 0.03447471296775095, dphi_k_sw: 0.10168219155521349, dphi_a_st: -0.06765950578357148, bias: -0.24803260276089642}
      inter_leg: {phi_t_st: 0.12217888820383709, phi_il: 0.08181018373902303, phi_k_st: 0.03503305078298828, phi_k_sw: -0.05551965888014335, phi_a_st: 0.02090484286579811, dphi_il: -0.24737008866157162, bias: 0.6820243695745986}
      stance_knee: {phi_k_st: -0.1259220567885715, dphi_k_st: 0.014737982025977927, bias: 0.15561442911340734}
      swing_knee: {phi_k_sw: 0.0951521444483376, dphi_k_sw: -0.04148655619704436, bias: -0.10682282863004083}
      stance_ankle: {phi_b: -0.030308437341872732, phi_k_st: -0.07465521200302906, phi_a_st: 0.20774863163630666, phi_a_sw: 0.15004820384206508, dphi_t_st: 0.038339663437535684, dphi_il: 0.07204102497138287, dphi_k_st: -0.15022368024400382, dphi_a_st: 0.008017118579877372, dphi_a_sw: 0.039541803761462054, bias: -0.40597449217095277}
      swing_ankle: {phi_a_sw: -0.04780228211820546, dphi_a_sw: 0.055523249829121074, bias: -0.03172189405066357}
      hip_adduction: {phi_a_st: 0.05889461358455028, dphi_a_st: 0.034495836432978114, phi_roll: -0.012380394466906176, phi_yaw: -0.10589803431000132, phi_add: 0.08403307533639356, dphi_roll: 0.271906087167794, dphi_yaw: 0.04074269813798367, dphi_add: 0.02839845403683304, bias: 0.15028069045444903}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554708014416998, inter_leg: 1.1346976196113956, stance_knee: 0.9930988328306197, swing_knee: 1.0626840177736112, stance_ankle: 0.9876914741738955, swing_ankle: 0.9747126072403468, hip_adduction: 1.0533077358610412}
    pd_gains:
      upper_body: {kp: 36.852349493486784, kd: 1.0769954723400281}
      inter_leg: {kp: 28.086878014713392, kd: 0.2506328542229131}
      stance_knee: {kp: 39.64102658703722, kd: 1.2609532069288272}
      swing_knee: {kp: 2.691613261557279, kd: 0.053277906869596076}
      stance_ankle: {kp: 34.42993173392512, kd: 0.45051675782729245}
      swing_ankle: {kp: 6.675643895003153, kd: 0.4158292558057926}
      hip_adduction: {kp: 15.561533827979169, kd: 1.0986898751326162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12983719314357237, phi_a_st: 0.08367324758018492, dphi_b: -0.1413248273292772, dphi_k_st: 0.07563412715079183, dphi_k_sw: 0.10729502166325629, dphi_a_st: -0.08604326774861326, bias: -0.21419213724919564}
      inter_leg: {phi_t_st: 0.15984254224725983, phi_il: 0.07152941865372807, phi_k_st: 0.02116361701923674, phi_k_sw: -0.055685154830087014, phi_a_st: 0.016833071179439205, dphi_il: -0.25328868191872783, bias: 0.7307171381438491}
      stance_knee: {phi_k_st: -0.13356888813540088, dphi_k_st: 0.01839689405554649, bias: 0.11443048618903257}
      swing_knee: {phi_k_sw: 0.06274457191423277, dphi_k_sw: -0.06142807245813516, bias: -0.0924250324785108}
      stance_ankle: {phi_b: -0.028621876243519386, phi_k_st: -0.057346987327533246, phi_a_st: 0.1816685383081982, phi_a_sw: 0.11668156995562579, dphi_t_st: 0.05304376734157963, dphi_il: 0.07539405797937968, dphi_k_st: -0.160500606096626, dphi_a_st: 0.011831801374817135, dphi_a_sw: 0.03640969274840324, bias: -0.3915442610086944}
      swing_ankle: {phi_a_sw: -0.06424082732626069, dphi_a_sw: 0.06372603128271814, bias: -0.04249807438491151}
      hip_adduction: {phi_a_st: 0.012958215124068273, dphi_a_st: 0.05207858733673835, phi_roll: -0.0056271641351400906, phi_yaw: -0.09475940548031206, phi_add: 0.07282086389619187, dphi_roll: 0.28678566906099, dphi_yaw: 0.05007723106080114, dphi_add: 0.053398044225336894, bias: 0.16364910477327987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9734889433711239, inter_leg: 1.1156297352143862, stance_knee: 0.9982675173479, swing_knee: 1.0403625385402615, stance_ankle: 0.9867347593920767, swing_ankle: 0.9789405184030692, hip_adduction: 1.014073413153955}
    pd_gains:
      upper_body: {kp: 36.84811070076881, kd: 1.0826149779998515}
      inter_leg: {kp: 28.09339902228054, kd: 0.24184592168568725}
      stance_knee: {kp: 39.63114158449782, kd: 1.280922208117812}
      swing_knee: {kp: 2.7022666199666303, kd: 0.06126048853942719}
      stance_ankle: {kp: 34.43805280964467, kd: 0.4357954525388811}
      swing_ankle: {kp: 6.686650178673714, kd: 0.45160649830353883}
      hip_adduction: {kp: 15.578775855636257, kd: 1.081161229668061}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11412546775609934, phi_a_st: 0.08792180893328794, dphi_b: -0.12702502708441898, dphi_k_st: 0.06447816829711271, dphi_k_sw: 0.09850252262419151, dphi_a_st: -0.078538346159627, bias: -0.22983236069343926}
      inter_leg: {phi_t_st: 0.15129635597401236, phi_il: 0.08561982549104524, phi_k_st: 0.02284754173637435, phi_k_sw: -0.04517890259274576, phi_a_st: 0.019724075947229802, dphi_il: -0.27264412402621646, bias: 0.709657742827877}
      stance_knee: {phi_k_st: -0.15973263141990965, dphi_k_st: 0.07594456925488391, bias: 0.14925913152209527}
      swing_knee: {phi_k_sw: 0.08496075106531197, dphi_k_sw: -0.07658152235195381, bias: -0.09483071448715301}
      stance_ankle: {phi_b: -0.02199672426775758, phi_k_st: -0.06426683537093754, phi_a_st: 0.1586563085541249, phi_a_sw: 0.13752711753623312, dphi_t_st: 0.004521550563744767, dphi_il: 0.07022041453295068, dphi_k_st: -0.14945199902705072, dphi_a_st: 0.004389570656994822, dphi_a_sw: 0.04502247748611543, bias: -0.40692743893945893}
      swing_ankle: {phi_a_sw: -0.040468297574613184, dphi_a_sw: 0.06660364569094927, bias: -0.031255689675889584}
      hip_adduction: {phi_a_st: 0.06856607163833087, dphi_a_st: 0.12721297252683178, phi_roll: -0.02867958686736973, phi_yaw: -0.06134514523465952, phi_add: 0.09031649376504677, dphi_roll: 0.32675809795664224, dphi_yaw: 0.05314593733637328, dphi_add: 0.032753001203015185, bias: 0.16008831143807334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9480910120411787, inter_leg: 1.1328021932160737, stance_knee: 0.9995177141607464, swing_knee: 1.0691301567031106, stance_ankle: 0.9910004962052545, swing_ankle: 0.9802944320739779, hip_adduction: 1.0116783195555006}
    pd_gains:
      upper_body: {kp: 36.828409548528164, kd: 1.082760675968298}
      inter_leg: {kp: 28.046226924674077, kd: 0.2585989587142835}
      stance_knee: {kp: 39.62776139023682, kd: 1.25981890936549}
      swing_knee: {kp: 2.692521076550503, kd: 0.06050581413414428}
      stance_ankle: {kp: 34.3934363681698, kd: 0.42486921894674556}
      swing_ankle: {kp: 6.671450721186663, kd: 0.4239442031537649}
      hip_adduction: {kp: 15.587703196721549, kd: 1.0908379343617187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1508802675302623, phi_a_st: 0.0986041554267746, dphi_b: -0.13774605616318877, dphi_k_st: 0.08470841238478159, dphi_k_sw: 0.0988045742492386, dphi_a_st: -0.09032923411070509, bias: -0.2121456680128771}
      inter_leg: {phi_t_st: 0.148792792765614, phi_il: 0.07280375162240188, phi_k_st: 0.008190193972394873, phi_k_sw: -0.06621662093386646, phi_a_st: 0.023017749355951522, dphi_il: -0.2720304322423086, bias: 0.7251477188162923}
      stance_knee: {phi_k_st: -0.12203002487936596, dphi_k_st: 0.030314502538538686, bias: 0.1038377202765424}
      swing_knee: {phi_k_sw: 0.07412407893412166, dphi_k_sw: -0.05763521037498535, bias: -0.10369997628582188}
      stance_ankle: {phi_b: -0.03934121272335525, phi_k_st: -0.06629408578552343, phi_a_st: 0.1709813588821598, phi_a_sw: 0.12887332839006996, dphi_t_st: 0.03933116501694778, dphi_il: 0.07023968296830442, dphi_k_st: -0.14538499333555618, dphi_a_st: 0.0036181490383628027, dphi_a_sw: 0.04375858440070481, bias: -0.4139157995061802}
      swing_ankle: {phi_a_sw: -0.07209157706461268, dphi_a_sw: 0.06010115154546013, bias: -0.04262114198136104}
      hip_adduction: {phi_a_st: 0.07039999509364728, dphi_a_st: 0.046465731809438894, phi_roll: 0.012776556660350042, phi_yaw: -0.06702018970261375, phi_add: 0.08546488449713383, dphi_roll: 0.2640779537068217, dphi_yaw: 0.06188780230725818, dphi_add: 0.07336539737744488, bias: 0.1693297317366545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9674678475695301, inter_leg: 1.1455703319918487, stance_knee: 0.9814255257048826, swing_knee: 1.0561071387364036, stance_ankle: 1.00362445324657, swing_ankle: 0.9913312581116347, hip_adduction: 1.0101110328030427}
    pd_gains:
      upper_body: {kp: 36.8306231102644, kd: 1.076255806322916}
      inter_leg: {kp: 28.08123550841096, kd: 0.2599245694321849}
      stance_knee: {kp: 39.63854909667365, kd: 1.2374379692335513}
      swing_knee: {kp: 2.705298910601121, kd: 0.09019564424786101}
      stance_ankle: {kp: 34.39623982272416, kd: 0.47059894582484607}
      swing_ankle: {kp: 6.703285446594913, kd: 0.4534013694666568}
      hip_adduction: {kp: 15.577215091558053, kd: 1.100113461741282}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14603754926705936, phi_a_st: 0.08124104634177834, dphi_b: -0.13510214818497746, dphi_k_st: 0.089421475733299, dphi_k_sw: 0.12827570841584102, dphi_a_st: -0.07828238345905608, bias: -0.24422955998812812}
      inter_leg: {phi_t_st: 0.17452925670415162, phi_il: 0.06466298264506012, phi_k_st: 0.0495597237004928, phi_k_sw: -0.05348178719653648, phi_a_st: 0.03834535326258212, dphi_il: -0.2503153033391818, bias: 0.7132118396657992}
      stance_knee: {phi_k_st: -0.1143322760350034, dphi_k_st: 0.04189553988605459, bias: 0.1291919708923432}
      swing_knee: {phi_k_sw: 0.11861578019145502, dphi_k_sw: -0.02380770091739528, bias: -0.07576926655639868}
      stance_ankle: {phi_b: -0.03415847126786479, phi_k_st: -0.08400620730258342, phi_a_st: 0.15860066192582675, phi_a_sw: 0.12572276046667016, dphi_t_st: 0.028769061148208402, dphi_il: 0.06533749834442684, dphi_k_st: -0.16252420951033755, dphi_a_st: 0.00537316604664949, dphi_a_sw: 0.04071570655897965, bias: -0.4095526644049037}
      swing_ankle: {phi_a_sw: -0.10681507829011568, dphi_a_sw: 0.04970452860711712, bias: -0.0066969027449078344}
      hip_adduction: {phi_a_st: 0.04841715628792499, dphi_a_st: 0.03990638692438136, phi_roll: -0.0396599956186579, phi_yaw: -0.08932238768862141, phi_add: 0.051898201255035956, dphi_roll: 0.2551718969045838, dphi_yaw: 0.06401021297166351, dphi_add: 0.015544555878483548, bias: 0.18731593731445884}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9874936239240718, inter_leg: 1.137467849178482, stance_knee: 1.0229740617067695, swing_knee: 1.0649090307022886, stance_ankle: 0.9960668696017432, swing_ankle: 0.984572009969314, hip_adduction: 1.0135320334887032}
    pd_gains:
      upper_body: {kp: 36.85800908747611, kd: 1.0555889177560045}
      inter_leg: {kp: 28.036296768064965, kd: 0.2587576942011045}
      stance_knee: {kp: 39.6279349126474, kd: 1.2521596589880122}
      swing_knee: {kp: 2.707253422107212, kd: 0.09192028176560037}
      stance_ankle: {kp: 34.42877166879622, kd: 0.4713318111016478}
      swing_ankle: {kp: 6.697819472338954, kd: 0.4409500832408271}
      hip_adduction: {kp: 15.577250559712612, kd: 1.093633565897585}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15964876283414048, phi_a_st: 0.08034536020660174, dphi_b: -0.15022566977750826, dphi_k_st: 0.06709484624934971, dphi_k_sw: 0.10386318499100934, dphi_a_st: -0.06415926367531795, bias: -0.24164006311558597}
      inter_leg: {phi_t_st: 0.16436599153158968, phi_il: 0.05905727254774011, phi_k_st: 0.06652257579380895, phi_k_sw: -0.05921285876795882, phi_a_st: 0.02221958326904927, dphi_il: -0.23438055714706574, bias: 0.667765338868116}
      stance_knee: {phi_k_st: -0.12420212081283595, dphi_k_st: 0.005509914968808817, bias: 0.10142859712873781}
      swing_knee: {phi_k_sw: 0.06854376354132118, dphi_k_sw: -0.015389594101120431, bias: -0.0991094076904612}
      stance_ankle: {phi_b: -0.03801151717775725, phi_k_st: -0.0727299271235359, phi_a_st: 0.16720850294232592, phi_a_sw: 0.120502825546431, dphi_t_st: 0.05099578516416292, dphi_il: 0.06340908968324831, dphi_k_st: -0.13945491149845124, dphi_a_st: 0.0157501101402079, dphi_a_sw: 0.043081438892828894, bias: -0.4064713118772264}
      swing_ankle: {phi_a_sw: -0.10880579026358211, dphi_a_sw: 0.06770039645305798, bias: 0.002370025738033056}
      hip_adduction: {phi_a_st: 0.08153850713430828, dphi_a_st: 0.060580274142041646, phi_roll: -0.023069524678155748, phi_yaw: -0.0891515546468859, phi_add: 0.10223819478919156, dphi_roll: 0.25896906371440137, dphi_yaw: 0.06586392034796856, dphi_add: 0.06155472922779753, bias: 0.1723149557356565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344254772325609, inter_leg: 1.1164809097763022, stance_knee: 1.0006709561706224, swing_knee: 1.049291851705572, stance_ankle: 0.9913495118221618, swing_ankle: 0.9511214871945706, hip_adduction: 1.023196313953335}
    pd_gains:
      upper_body: {kp: 36.84351445621465, kd: 1.096026600623825}
      inter_leg: {kp: 28.090982635100715, kd: 0.25269964740940476}
      stance_knee: {kp: 39.65830672029743, kd: 1.2865585156736201}
      swing_knee: {kp: 2.6856301981783623, kd: 0.08513260860314843}
      stance_ankle: {kp: 34.40308527523653, kd: 0.4522187327644444}
      swing_ankle: {kp: 6.667780410372674, kd: 0.46102604966498156}
      hip_adduction: {kp: 15.574581601067063, kd: 1.096884566092157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14535077530240387, phi_a_st: 0.07262296696063189, dphi_b: -0.12237748951430229, dphi_k_st: 0.06908048561029284, dphi_k_sw: 0.0984656401760905, dphi_a_st: -0.08608670222337061, bias: -0.22316006458316273}
      inter_leg: {phi_t_st: 0.14323720316260488, phi_il: 0.05893104539803001, phi_k_st: 0.020932535359399342, phi_k_sw: -0.0508285897164651, phi_a_st: 0.002232456461686556, dphi_il: -0.2739618303834552, bias: 0.7116886763490539}
      stance_knee: {phi_k_st: -0.11210238868970018, dphi_k_st: 0.0494775825971956, bias: 0.11387601850388526}
      swing_knee: {phi_k_sw: 0.07570738280739245, dphi_k_sw: -0.006160770861632137, bias: -0.0693782651734227}
      stance_ankle: {phi_b: -0.035871421745932275, phi_k_st: -0.07625268159617413, phi_a_st: 0.16242049629289762, phi_a_sw: 0.1413183228750979, dphi_t_st: 0.029796542377258862, dphi_il: 0.08512376157811677, dphi_k_st: -0.18313219763782373, dphi_a_st: -0.010897741168665011, dphi_a_sw: 0.03960118466413542, bias: -0.42162380691024637}
      swing_ankle: {phi_a_sw: -0.09241892843911438, dphi_a_sw: 0.037486052659662955, bias: -0.02826543855381445}
      hip_adduction: {phi_a_st: 0.07977054303840073, dphi_a_st: 0.06450462743244513, phi_roll: -0.00821675025182428, phi_yaw: -0.10484652881814029, phi_add: 0.08849190803121183, dphi_roll: 0.26518653648781004, dphi_yaw: 0.0629360110020731, dphi_add: 0.04979533866491728, bias: 0.1736193679389052}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9101688363620278, inter_leg: 1.1407433759911367, stance_knee: 0.9994872852078063, swing_knee: 1.0483821926676453, stance_ankle: 1.006341221144422, swing_ankle: 0.9594393417052891, hip_adduction: 0.9963345950757464}
    pd_gains:
      upper_body: {kp: 36.83353166449228, kd: 1.0829694497766809}
      inter_leg: {kp: 28.071937525142715, kd: 0.27240848351445984}
      stance_knee: {kp: 39.60513366916388, kd: 1.2663531357179203}
      swing_knee: {kp: 2.6902735168830376, kd: 0.08948650741879434}
      stance_ankle: {kp: 34.420876428895404, kd: 0.4483487473960896}
      swing_ankle: {kp: 6.668528453890998, kd: 0.46454087168357505}
      hip_adduction: {kp: 15.56156855433353, kd: 1.1159022488568944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13329962247949995, phi_a_st: 0.10521513660201595, dphi_b: -0.1175858136356286, dphi_k_st: 0.052584979842811456, dphi_k_sw: 0.11185307828754763, dphi_a_st: -0.06491200746581573, bias: -0.2185782223830891}
      inter_leg: {phi_t_st: 0.16787033145292285, phi_il: 0.05997601216493838, phi_k_st: 0.024710101325301242, phi_k_sw: -0.05233970631500616, phi_a_st: 0.007240690481735734, dphi_il: -0.24961378493994243, bias: 0.7191369263669729}
      stance_knee: {phi_k_st: -0.1347869072827305, dphi_k_st: 0.0714172486278313, bias: 0.13414216634988146}
      swing_knee: {phi_k_sw: 0.09185314482503937, dphi_k_sw: -0.0673713608498844, bias: -0.08653319235126544}
      stance_ankle: {phi_b: -0.009711106978950036, phi_k_st: -0.056716324307140464, phi_a_st: 0.1686538286222282, phi_a_sw: 0.14572976733378215, dphi_t_st: 0.046364581135518036, dphi_il: 0.08081812507554656, dphi_k_st: -0.16230871620558804, dphi_a_st: 0.0008854414935796327, dphi_a_sw: 0.05712920971128399, bias: -0.40745282761714113}
      swing_ankle: {phi_a_sw: -0.05448810679978667, dphi_a_sw: 0.022406530443152523, bias: -0.021682977453523898}
      hip_adduction: {phi_a_st: 0.07277812498304803, dphi_a_st: 0.05563779738803513, phi_roll: -0.03419901056552114, phi_yaw: -0.0771370113799548, phi_add: 0.07947337730589134, dphi_roll: 0.3040923583990957, dphi_yaw: 0.0655727714108732, dphi_add: 0.025642303111395162, bias: 0.15170346905795057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9679398739039986, inter_leg: 1.136287809025333, stance_knee: 0.992261044311075, swing_knee: 1.041855719953394, stance_ankle: 0.9694357335830313, swing_ankle: 0.9813608236768364, hip_adduction: 1.0185105416998559}
    pd_gains:
      upper_body: {kp: 36.833490884124046, kd: 1.087863550575544}
      inter_leg: {kp: 28.03003727921999, kd: 0.25662354232186807}
      stance_knee: {kp: 39.62457013001348, kd: 1.2673846743435193}
      swing_knee: {kp: 2.676023332943068, kd: 0.08763593547305135}
      stance_ankle: {kp: 34.44257280738267, kd: 0.4387694921782537}
      swing_ankle: {kp: 6.691243944629605, kd: 0.473534038393208}
      hip_adduction: {kp: 15.62164680584658, kd: 1.092354574320081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1505126696827664, phi_a_st: 0.07946603199583523, dphi_b: -0.1633697708711202, dphi_k_st: 0.07471380173977267, dphi_k_sw: 0.09594496383484993, dphi_a_st: -0.06882512507107696, bias: -0.23778770165470356}
      inter_leg: {phi_t_st: 0.17427861178006973, phi_il: 0.05884374179859561, phi_k_st: 0.028483526913574007, phi_k_sw: -0.06994021880932424, phi_a_st: 0.03798608307669527, dphi_il: -0.2424507739846451, bias: 0.7113460778158499}
      stance_knee: {phi_k_st: -0.12827841546216415, dphi_k_st: 0.02534866651657858, bias: 0.11792969540923758}
      swing_knee: {phi_k_sw: 0.09536251179482766, dphi_k_sw: -0.01987191531834884, bias: -0.08763636705866265}
      stance_ankle: {phi_b: -0.013216423936102551, phi_k_st: -0.06827863713558446, phi_a_st: 0.15982467388205893, phi_a_sw: 0.1260685031056745, dphi_t_st: 0.03852599829253184, dphi_il: 0.0675252652859931, dphi_k_st: -0.1595281520441011, dphi_a_st: -0.011872841795401958, dphi_a_sw: 0.05453486144628527, bias: -0.4065885863732201}
      swing_ankle: {phi_a_sw: -0.04794283703504301, dphi_a_sw: 0.05719263276211595, bias: -0.0409669976098597}
      hip_adduction: {phi_a_st: 0.07124228461978989, dphi_a_st: 0.059837126752465886, phi_roll: -0.00949776124148556, phi_yaw: -0.07465379717462355, phi_add: 0.08503971498523981, dphi_roll: 0.29122739315859614, dphi_yaw: 0.07641620398694708, dphi_add: 0.02493162927395213, bias: 0.16889103573712574}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1449499561550711, stance_knee: 1.0034386899378813, swing_knee: 1.0533777739500834, stance_ankle: 0.9648631000071871, swing_ankle: 0.9585665221968321, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.102506186232712}
      inter_leg: {kp: 28.020161849996114, kd: 0.25214105955639565}
      stance_knee: {kp: 39.63967143401343, kd: 1.265184970845875}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.659532038289155, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.577193503681219, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.060586632794331706, dphi_b: -0.11585754170661933, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.09702548184006551, bias: -0.2186241739255215}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.05955315167594303, phi_k_st: 0.03377995803108643, phi_k_sw: -0.04725597427236128, phi_a_st: 0.025550441964897818, dphi_il: -0.2502585490308702, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.10897461918287259, dphi_k_st: 0.0019579915301790704, bias: 0.12630430420462485}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.018731135258876774, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05898895628318631, phi_a_st: 0.16691182256594303, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.024536503007935032, dphi_il: 0.0868583742407281, dphi_k_st: -0.1567704749121028, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.043850211501241444, bias: -0.40282226777424956}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.050384563136699284, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.055663798871901926, phi_roll: -0.014670737550546903, phi_yaw: -0.0721156482101881, phi_add: 0.07194357399535335, dphi_roll: 0.28583093241216684, dphi_yaw: 0.06311101089607307, dphi_add: 0.06265957676913222, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382647552419322, inter_leg: 1.1353498097661616, stance_knee: 1.0087249557878029, swing_knee: 1.0449698414022033, stance_ankle: 0.9622905438886875, swing_ankle: 0.9630447660398016, hip_adduction: 1.000502812619973}
    pd_gains:
      upper_body: {kp: 36.84659646986125, kd: 1.108414460347585}
      inter_leg: {kp: 28.02053313035942, kd: 0.2561317528304221}
      stance_knee: {kp: 39.63709998654765, kd: 1.2681235578953767}
      swing_knee: {kp: 2.688408149596208, kd: 0.06996361869076874}
      stance_ankle: {kp: 34.42715247485436, kd: 0.45382990509144416}
      swing_ankle: {kp: 6.659680328407846, kd: 0.4395725038555339}
      hip_adduction: {kp: 15.571968014497346, kd: 1.0887494307058065}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12195189311363272, phi_a_st: 0.06684938184273949, dphi_b: -0.11530064923567719, dphi_k_st: 0.04906761606442837, dphi_k_sw: 0.10180022211989681, dphi_a_st: -0.09357744114515484, bias: -0.21671462178292542}
      inter_leg: {phi_t_st: 0.1580421087750499, phi_il: 0.05954984302161427, phi_k_st: 0.03509704380768362, phi_k_sw: -0.04713573674742788, phi_a_st: 0.018826920032483638, dphi_il: -0.24983405600266223, bias: 0.711703372706082}
      stance_knee: {phi_k_st: -0.11537172656230292, dphi_k_st: 0.0050745808519915125, bias: 0.12819461635922502}
      swing_knee: {phi_k_sw: 0.10139279403629264, dphi_k_sw: -0.018523233253474304, bias: -0.1268675890428565}
      stance_ankle: {phi_b: -0.01547889046125745, phi_k_st: -0.06114525079993416, phi_a_st: 0.1708145631918364, phi_a_sw: 0.14365213134740296, dphi_t_st: 0.02461867952566874, dphi_il: 0.09099542709460968, dphi_k_st: -0.1523378769854923, dphi_a_st: 0.013630951636741176, dphi_a_sw: 0.04586937367612845, bias: -0.404917412397873}
      swing_ankle: {phi_a_sw: -0.039093756442840945, dphi_a_sw: 0.05545540692871964, bias: -0.026071851507145333}
      hip_adduction: {phi_a_st: 0.07712576643181383, dphi_a_st: 0.05601381718006107, phi_roll: -0.007847556349070315, phi_yaw: -0.06749167448309043, phi_add: 0.06759922472467907, dphi_roll: 0.2868083500060785, dphi_yaw: 0.06420048005145518, dphi_add: 0.061504546738849204, bias: 0.16608568143194347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247019586360115, inter_leg: 1.108872121994, stance_knee: 0.9797010789552402, swing_knee: 1.0769630738315208, stance_ankle: 0.9621602766199892, swing_ankle: 0.979221553290381, hip_adduction: 1.023974000223945}
    pd_gains:
      upper_body: {kp: 36.83215475999633, kd: 1.0809579726749363}
      inter_leg: {kp: 28.07747609859582, kd: 0.2626173484553251}
      stance_knee: {kp: 39.64022098185651, kd: 1.3124721750444006}
      swing_knee: {kp: 2.6758618022436265, kd: 0.08567884795159667}
      stance_ankle: {kp: 34.4386659099948, kd: 0.4507799757605868}
      swing_ankle: {kp: 6.6902250754084625, kd: 0.4480194998369587}
      hip_adduction: {kp: 15.560702995256689, kd: 1.1194120573713637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1531115690170475, phi_a_st: 0.09620885736739505, dphi_b: -0.1486970938494698, dphi_k_st: 0.09618783884151585, dphi_k_sw: 0.08798610331088758, dphi_a_st: -0.09288125581826234, bias: -0.25179541568537556}
      inter_leg: {phi_t_st: 0.14520828838857527, phi_il: 0.07106182285059251, phi_k_st: 0.003845315685433839, phi_k_sw: -0.06533437295656463, phi_a_st: 0.010239998369316805, dphi_il: -0.24653131573356266, bias: 0.7422977575671663}
      stance_knee: {phi_k_st: -0.12176622693032911, dphi_k_st: 0.06069345365934733, bias: 0.13457477234587809}
      swing_knee: {phi_k_sw: 0.10865595833636582, dphi_k_sw: -0.08943401631343627, bias: -0.0906163165088067}
      stance_ankle: {phi_b: -0.0208324181602486, phi_k_st: -0.06794790453719585, phi_a_st: 0.1961520349757874, phi_a_sw: 0.13892021303779173, dphi_t_st: 0.04242802244980518, dphi_il: 0.0629558756179612, dphi_k_st: -0.1579342377533662, dphi_a_st: -0.00042876917871031696, dphi_a_sw: 0.0468687680361713, bias: -0.39892424754440603}
      swing_ankle: {phi_a_sw: -0.10938797982457256, dphi_a_sw: 0.04612113050710358, bias: -0.015984947667431165}
      hip_adduction: {phi_a_st: 0.021005763926899467, dphi_a_st: 0.11986978554779386, phi_roll: -0.001994475032624055, phi_yaw: -0.09390963196725771, phi_add: 0.09915918050868146, dphi_roll: 0.3113749029330214, dphi_yaw: 0.05447700015050706, dphi_add: 0.059477520880575285, bias: 0.19604060302961862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9060734330506692, inter_leg: 1.135823042540199, stance_knee: 1.003769631356888, swing_knee: 1.0709093286440328, stance_ankle: 0.9870899123639608, swing_ankle: 0.9981432336568481, hip_adduction: 1.0421168884407046}
    pd_gains:
      upper_body: {kp: 36.84893852850961, kd: 1.1086621678009185}
      inter_leg: {kp: 28.093592278157605, kd: 0.2972062526818163}
      stance_knee: {kp: 39.61581699420336, kd: 1.2810841711863383}
      swing_knee: {kp: 2.717096667153628, kd: 0.08734564110434667}
      stance_ankle: {kp: 34.449622148937685, kd: 0.4511396479160634}
      swing_ankle: {kp: 6.690092396065493, kd: 0.42948071916132335}
      hip_adduction: {kp: 15.586309428887517, kd: 1.0527485104749814}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14176792162253798, phi_a_st: 0.08866499016505766, dphi_b: -0.14861467503668555, dphi_k_st: 0.07889108790492552, dphi_k_sw: 0.0690798863285814, dphi_a_st: -0.06301005110518866, bias: -0.2460347607256909}
      inter_leg: {phi_t_st: 0.13372393339998345, phi_il: 0.055073913983617745, phi_k_st: 0.027962698516783256, phi_k_sw: -0.05493594394812206, phi_a_st: 0.02810297606150913, dphi_il: -0.250869255098868, bias: 0.7225771520209465}
      stance_knee: {phi_k_st: -0.1179747041279196, dphi_k_st: 0.06407500209658668, bias: 0.12462615187369461}
      swing_knee: {phi_k_sw: 0.09029061635304605, dphi_k_sw: -0.08066160741751378, bias: -0.13096640111684088}
      stance_ankle: {phi_b: -0.005594373064528648, phi_k_st: -0.04817271404583703, phi_a_st: 0.17679608483754844, phi_a_sw: 0.144971726653822, dphi_t_st: 0.02984784471556024, dphi_il: 0.07800245691002945, dphi_k_st: -0.16952805417684422, dphi_a_st: -0.011515989247491653, dphi_a_sw: 0.047084221207769714, bias: -0.4197995792349071}
      swing_ankle: {phi_a_sw: -0.026293527087823794, dphi_a_sw: 0.008303325352552435, bias: -0.01823820073230952}
      hip_adduction: {phi_a_st: 0.04210297819488613, dphi_a_st: 0.03217219344459721, phi_roll: -0.04114186701634861, phi_yaw: -0.07711080560504134, phi_add: 0.09298086217990015, dphi_roll: 0.2516616652243145, dphi_yaw: 0.050515212803367654, dphi_add: 0.04204023033400894, bias: 0.17277097540911224}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473288196449873, inter_leg: 1.1259669579817637, stance_knee: 1.0135216190611864, swing_knee: 1.045680084766549, stance_ankle: 1.0016383101589574, swing_ankle: 0.9898317573417816, hip_adduction: 1.0101466705726143}
    pd_gains:
      upper_body: {kp: 36.848403326000245, kd: 1.0772004023777288}
      inter_leg: {kp: 28.06541417929169, kd: 0.23144378377721392}
      stance_knee: {kp: 39.59175063723028, kd: 1.295191747207555}
      swing_knee: {kp: 2.6826899765576973, kd: 0.08139792513038711}
      stance_ankle: {kp: 34.3947003567293, kd: 0.4421104908241906}
      swing_ankle: {kp: 6.703657221306698, kd: 0.43739031718014243}
      hip_adduction: {kp: 15.587062229757041, kd: 1.0583553121910956}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13558127956766364, phi_a_st: 0.09051691704384486, dphi_b: -0.15651967901464328, dphi_k_st: 0.08190957323369112, dphi_k_sw: 0.10266282036311121, dphi_a_st: -0.06960509251251298, bias: -0.2315051707095277}
      inter_leg: {phi_t_st: 0.14878116183074747, phi_il: 0.07602496893821806, phi_k_st: 0.033651095296549915, phi_k_sw: -0.07284092858096233, phi_a_st: 0.02587540911154146, dphi_il: -0.27564482221676445, bias: 0.7207317554823758}
      stance_knee: {phi_k_st: -0.10690830555672963, dphi_k_st: 0.028819945709158957, bias: 0.11130513062331614}
      swing_knee: {phi_k_sw: 0.0860065143012863, dphi_k_sw: -0.03309461944218698, bias: -0.14801758159258877}
      stance_ankle: {phi_b: -0.00980657126858688, phi_k_st: -0.04142084661943673, phi_a_st: 0.1548964757658776, phi_a_sw: 0.13007277258514055, dphi_t_st: 0.029204903859696138, dphi_il: 0.06622851212495565, dphi_k_st: -0.1548205062962622, dphi_a_st: -0.0018832134785196127, dphi_a_sw: 0.05244113076711561, bias: -0.402636846907727}
      swing_ankle: {phi_a_sw: -0.046099472373390314, dphi_a_sw: 0.07187941996498173, bias: -0.03657662684055434}
      hip_adduction: {phi_a_st: 0.09442039395577441, dphi_a_st: 0.042509134159330754, phi_roll: -0.00933646263194975, phi_yaw: -0.07315771837926864, phi_add: 0.10877567639484467, dphi_roll: 0.32216577526137347, dphi_yaw: 0.061969296725304726, dphi_add: 0.0509039549001897, bias: 0.16461491343698592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473288196449873, inter_leg: 1.1364312668205356, stance_knee: 1.0135216190611864, swing_knee: 1.0518388502185618, stance_ankle: 1.0016383101589574, swing_ankle: 0.9857286013688548, hip_adduction: 1.0101466705726143}
    pd_gains:
      upper_body: {kp: 36.848403326000245, kd: 1.0772004023777288}
      inter_leg: {kp: 28.06541417929169, kd: 0.23144378377721392}
      stance_knee: {kp: 39.59175063723028, kd: 1.2587153344916677}
      swing_knee: {kp: 2.6826899765576973, kd: 0.06365762675745289}
      stance_ankle: {kp: 34.43608815457262, kd: 0.4439135088149514}
      swing_ankle: {kp: 6.703657221306698, kd: 0.43739031718014243}
      hip_adduction: {kp: 15.587062229757041, kd: 1.084779477683671}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.09051691704384486, dphi_b: -0.1549663579353683, dphi_k_st: 0.06236211206143965, dphi_k_sw: 0.10266282036311121, dphi_a_st: -0.06960509251251298, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.07602496893821806, phi_k_st: 0.033651095296549915, phi_k_sw: -0.07284092858096233, phi_a_st: 0.02587540911154146, dphi_il: -0.29735782285022, bias: 0.7207317554823758}
      stance_knee: {phi_k_st: -0.10690830555672963, dphi_k_st: 0.028819945709158957, bias: 0.11130513062331614}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.03309461944218698, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.00980657126858688, phi_k_st: -0.04142084661943673, phi_a_st: 0.17657058895186506, phi_a_sw: 0.13007277258514055, dphi_t_st: 0.029204903859696138, dphi_il: 0.06622851212495565, dphi_k_st: -0.1548205062962622, dphi_a_st: -0.0018832134785196127, dphi_a_sw: 0.05244113076711561, bias: -0.402636846907727}
      swing_ankle: {phi_a_sw: -0.046099472373390314, dphi_a_sw: 0.023432669824138167, bias: -0.03657662684055434}
      hip_adduction: {phi_a_st: 0.09442039395577441, dphi_a_st: 0.042509134159330754, phi_roll: -0.00933646263194975, phi_yaw: -0.08431320521136652, phi_add: 0.10877567639484467, dphi_roll: 0.28261949785987917, dphi_yaw: 0.061969296725304726, dphi_add: 0.0509039549001897, bias: 0.16461491343698592}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9323231952763151, inter_leg: 1.1540873652525792, stance_knee: 0.9987548169984095, swing_knee: 1.0559856069228393, stance_ankle: 1.0087803747032351, swing_ankle: 0.999028622110144, hip_adduction: 1.0515284394765607}
    pd_gains:
      upper_body: {kp: 36.839994018798876, kd: 1.105432189919714}
      inter_leg: {kp: 28.058238041954304, kd: 0.2574347381230679}
      stance_knee: {kp: 39.62825907207697, kd: 1.2818977741402662}
      swing_knee: {kp: 2.6917855039136134, kd: 0.08401819087920823}
      stance_ankle: {kp: 34.43523154740857, kd: 0.4524220706937311}
      swing_ankle: {kp: 6.649751168787696, kd: 0.4248073850452405}
      hip_adduction: {kp: 15.568886797421692, kd: 1.1369629228461242}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1313936948783863, phi_a_st: 0.05892511124465128, dphi_b: -0.1349420656488979, dphi_k_st: 0.0790975683680902, dphi_k_sw: 0.11190819206749607, dphi_a_st: -0.08707951868076913, bias: -0.23580678690470297}
      inter_leg: {phi_t_st: 0.16229877437770965, phi_il: 0.07728766837601991, phi_k_st: 0.013687260287851926, phi_k_sw: -0.035295752380807364, phi_a_st: -0.012460245508865347, dphi_il: -0.23971770455175898, bias: 0.7174352689147963}
      stance_knee: {phi_k_st: -0.11897740500127638, dphi_k_st: 0.010567163976310976, bias: 0.12438286662261858}
      swing_knee: {phi_k_sw: 0.08956385074546687, dphi_k_sw: -0.08592255983765165, bias: -0.12177160181178683}
      stance_ankle: {phi_b: -0.03220667505795537, phi_k_st: -0.06547987714311858, phi_a_st: 0.18151510674894134, phi_a_sw: 0.12366244407027095, dphi_t_st: 0.02222794122638936, dphi_il: 0.07448309050570183, dphi_k_st: -0.16132061401136466, dphi_a_st: -0.007081664975776532, dphi_a_sw: 0.04171242181429902, bias: -0.40174089735105545}
      swing_ankle: {phi_a_sw: -0.04300645342267819, dphi_a_sw: 0.02682084703394228, bias: -0.017272368971927764}
      hip_adduction: {phi_a_st: 0.09046933781455749, dphi_a_st: 0.07053169640009761, phi_roll: -0.03951224165701628, phi_yaw: -0.08910290720772972, phi_add: 0.055129341233458515, dphi_roll: 0.2836255221559101, dphi_yaw: 0.0631838986464441, dphi_add: 0.041797637296989404, bias: 0.1629967869473877}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280961529004423, inter_leg: 1.147091955925019, stance_knee: 1.0072897492311803, swing_knee: 1.0706043648159596, stance_ankle: 0.9704383639610911, swing_ankle: 0.9851654557835587, hip_adduction: 1.008072576118342}
    pd_gains:
      upper_body: {kp: 36.84473741653753, kd: 1.0979378355012213}
      inter_leg: {kp: 28.06488242209425, kd: 0.22608390156476832}
      stance_knee: {kp: 39.62828704514112, kd: 1.256552833023688}
      swing_knee: {kp: 2.682560800754878, kd: 0.057033443768765096}
      stance_ankle: {kp: 34.44297720366082, kd: 0.43547524452302333}
      swing_ankle: {kp: 6.713631303185693, kd: 0.4177366722388404}
      hip_adduction: {kp: 15.574154474266527, kd: 1.1142809400438327}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14162756223500295, phi_a_st: 0.07357570934778362, dphi_b: -0.13662904538411672, dphi_k_st: 0.08005456075679857, dphi_k_sw: 0.1175950727942537, dphi_a_st: -0.0802651050739753, bias: -0.22995355406096102}
      inter_leg: {phi_t_st: 0.16408190110274726, phi_il: 0.061084313382207836, phi_k_st: 0.03037187427289394, phi_k_sw: -0.05867124112039307, phi_a_st: 0.01641534803380709, dphi_il: -0.270403218577847, bias: 0.7097720421634278}
      stance_knee: {phi_k_st: -0.11542744485459439, dphi_k_st: 0.025911017797223927, bias: 0.11608700759325374}
      swing_knee: {phi_k_sw: 0.08783774215758788, dphi_k_sw: -0.07067198320636206, bias: -0.12708166513922906}
      stance_ankle: {phi_b: -0.006155387633689743, phi_k_st: -0.04596045611185576, phi_a_st: 0.17427300435576087, phi_a_sw: 0.14580788118862045, dphi_t_st: 0.02692397275237865, dphi_il: 0.0655418899232823, dphi_k_st: -0.1579464678683807, dphi_a_st: 0.0004924051695567293, dphi_a_sw: 0.04226790499241528, bias: -0.415990693526923}
      swing_ankle: {phi_a_sw: -0.05206685769918794, dphi_a_sw: 0.023054647731944374, bias: -0.03270067812691078}
      hip_adduction: {phi_a_st: 0.0742471982881076, dphi_a_st: 0.024369249453690303, phi_roll: -0.027016167368598878, phi_yaw: -0.09093580692623235, phi_add: 0.10362791897582768, dphi_roll: 0.2855893501290468, dphi_yaw: 0.05975869618871022, dphi_add: 0.05998422776535437, bias: 0.1621845569451731}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9181697687357756, inter_leg: 1.148850221259568, stance_knee: 1.0120612398763102, swing_knee: 1.0360834903092644, stance_ankle: 0.9909558240293581, swing_ankle: 0.9958358652757269, hip_adduction: 0.989516159301769}
    pd_gains:
      upper_body: {kp: 36.82835714108681, kd: 1.1165272630491159}
      inter_leg: {kp: 27.980898948915865, kd: 0.2673456283712434}
      stance_knee: {kp: 39.599467208281, kd: 1.2648765854042494}
      swing_knee: {kp: 2.706376346649934, kd: 0.06550923950357404}
      stance_ankle: {kp: 34.393502608515426, kd: 0.4697383493143013}
      swing_ankle: {kp: 6.719964504856564, kd: 0.4383507957748501}
      hip_adduction: {kp: 15.575656224207584, kd: 1.0938182746718814}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13954010485125434, phi_a_st: 0.09184981159238101, dphi_b: -0.13957289790647306, dphi_k_st: 0.05608231481065068, dphi_k_sw: 0.08768717153259115, dphi_a_st: -0.05354344543963656, bias: -0.22944301738523615}
      inter_leg: {phi_t_st: 0.14968923012076185, phi_il: 0.05156488304569585, phi_k_st: 0.016903174738214004, phi_k_sw: -0.06599870073501476, phi_a_st: -0.003518177293535171, dphi_il: -0.2766781654718802, bias: 0.7268255808877697}
      stance_knee: {phi_k_st: -0.10742769002017379, dphi_k_st: 0.026637256352671185, bias: 0.10352201396765248}
      swing_knee: {phi_k_sw: 0.08085072104395157, dphi_k_sw: -0.0672541438989835, bias: -0.15597352432607955}
      stance_ankle: {phi_b: -0.01319783923685433, phi_k_st: -0.043356544865283835, phi_a_st: 0.16381348011088862, phi_a_sw: 0.12080861716392124, dphi_t_st: 0.034705001138139326, dphi_il: 0.05241843993017657, dphi_k_st: -0.1667235230802305, dphi_a_st: 0.009039944680110042, dphi_a_sw: 0.04919338258298999, bias: -0.4039527470044026}
      swing_ankle: {phi_a_sw: -0.10199053714049552, dphi_a_sw: 0.009679040840504576, bias: -0.04198858292897207}
      hip_adduction: {phi_a_st: 0.07694314103315777, dphi_a_st: 0.05325723838328473, phi_roll: -0.0041144134389534135, phi_yaw: -0.09915583018018792, phi_add: 0.11373813935478969, dphi_roll: 0.28711827651336824, dphi_yaw: 0.07051357179901903, dphi_add: 0.06571417396642715, bias: 0.17825401575728833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457455708349483, inter_leg: 1.1219645386534123, stance_knee: 0.992701224444242, swing_knee: 1.0472737540967694, stance_ankle: 1.0221774847834721, swing_ankle: 0.9990694511834055, hip_adduction: 1.016182196475208}
    pd_gains:
      upper_body: {kp: 36.85117087376397, kd: 1.0742166163221922}
      inter_leg: {kp: 28.018404478717482, kd: 0.2680226451271609}
      stance_knee: {kp: 39.58678006801768, kd: 1.265597347046558}
      swing_knee: {kp: 2.694090784447716, kd: 0.07396885238701985}
      stance_ankle: {kp: 34.37134129859808, kd: 0.44614072234906244}
      swing_ankle: {kp: 6.686912110254904, kd: 0.4443235797754343}
      hip_adduction: {kp: 15.577427497929554, kd: 1.0840762791876017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.127791690438658, phi_a_st: 0.09819503310557162, dphi_b: -0.14436365637412185, dphi_k_st: 0.07684981170297565, dphi_k_sw: 0.12433753246676131, dphi_a_st: -0.05200516766201776, bias: -0.23511220222230694}
      inter_leg: {phi_t_st: 0.14117120990847531, phi_il: 0.03764227506670338, phi_k_st: 0.040333465538070996, phi_k_sw: -0.06320994971025906, phi_a_st: 0.03427655784073049, dphi_il: -0.28787898657310335, bias: 0.7200338497881946}
      stance_knee: {phi_k_st: -0.10007187794357128, dphi_k_st: 0.04531312550375405, bias: 0.10814851885398565}
      swing_knee: {phi_k_sw: 0.10158190776337499, dphi_k_sw: -0.028446283068394713, bias: -0.1344597960558093}
      stance_ankle: {phi_b: -0.019138950404895404, phi_k_st: -0.05295252474450646, phi_a_st: 0.16201351022128238, phi_a_sw: 0.12483534089981618, dphi_t_st: 0.028758258155813714, dphi_il: 0.0604920080708101, dphi_k_st: -0.12759446166724883, dphi_a_st: -0.002517470774292173, dphi_a_sw: 0.055840768849015905, bias: -0.4055689442945896}
      swing_ankle: {phi_a_sw: -0.09612938409359188, dphi_a_sw: 0.07432853476451455, bias: -0.016447598933132836}
      hip_adduction: {phi_a_st: 0.06268494520264577, dphi_a_st: 0.07011514880251493, phi_roll: -0.0009355303658176144, phi_yaw: -0.07641416437262746, phi_add: 0.0769871084803792, dphi_roll: 0.2792349142516346, dphi_yaw: 0.05630868232315383, dphi_add: 0.06581892630307092, bias: 0.17605646026735622}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322027938587659, inter_leg: 1.1297793654198378, stance_knee: 0.9858442525750803, swing_knee: 1.023134505421379, stance_ankle: 0.9605518162190562, swing_ankle: 1.0040105219557618, hip_adduction: 0.9918614971337141}
    pd_gains:
      upper_body: {kp: 36.861003560069385, kd: 1.1089396999972987}
      inter_leg: {kp: 28.019596533315156, kd: 0.2603326118477394}
      stance_knee: {kp: 39.598693746479675, kd: 1.2934105503226228}
      swing_knee: {kp: 2.669694919025232, kd: 0.08457197483670151}
      stance_ankle: {kp: 34.42784969251146, kd: 0.45156251523933477}
      swing_ankle: {kp: 6.664969428658247, kd: 0.4283235542080783}
      hip_adduction: {kp: 15.603895867851843, kd: 1.1246699683115025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1489295599769354, phi_a_st: 0.06279092560151926, dphi_b: -0.12317863734480243, dphi_k_st: 0.06589507467746639, dphi_k_sw: 0.09124326264278619, dphi_a_st: -0.09016996279142325, bias: -0.2194052427132311}
      inter_leg: {phi_t_st: 0.16149913053772402, phi_il: 0.0667474230696125, phi_k_st: 0.023037328391680864, phi_k_sw: -0.07153218904957909, phi_a_st: -0.011523049781252378, dphi_il: -0.2990265894567161, bias: 0.7337051796133135}
      stance_knee: {phi_k_st: -0.1236596023870789, dphi_k_st: 0.07575653724681723, bias: 0.11654309679905896}
      swing_knee: {phi_k_sw: 0.08410693082445224, dphi_k_sw: -0.05777264591545043, bias: -0.08125932366780325}
      stance_ankle: {phi_b: -0.015750760245275837, phi_k_st: -0.06962972722550197, phi_a_st: 0.1673221433013144, phi_a_sw: 0.1091871235662992, dphi_t_st: 0.03039881809134497, dphi_il: 0.07704426002395348, dphi_k_st: -0.17019471607763423, dphi_a_st: -0.01920877411084993, dphi_a_sw: 0.06320425650511752, bias: -0.3940316963952861}
      swing_ankle: {phi_a_sw: -0.04694123863280594, dphi_a_sw: 0.012314851912157325, bias: -0.03998711505462719}
      hip_adduction: {phi_a_st: 0.07885500998852762, dphi_a_st: 0.0501827308284029, phi_roll: -0.000324168938472944, phi_yaw: -0.08998567517633423, phi_add: 0.10823349283844526, dphi_roll: 0.2862560451469438, dphi_yaw: 0.06688163809898982, dphi_add: 0.04947772238684391, bias: 0.16769686489517946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331989494504735, inter_leg: 1.134228851251973, stance_knee: 0.9892199351116662, swing_knee: 1.0179316129335991, stance_ankle: 0.9682218782334647, swing_ankle: 1.0011795113393462, hip_adduction: 0.9913368009788653}
    pd_gains:
      upper_body: {kp: 36.86132772270096, kd: 1.1122549950412841}
      inter_leg: {kp: 28.020029196780378, kd: 0.24727211539473}
      stance_knee: {kp: 39.603785699941625, kd: 1.2905622842460822}
      swing_knee: {kp: 2.6585322631613715, kd: 0.07723117493134148}
      stance_ankle: {kp: 34.4287092586352, kd: 0.44457670489785567}
      swing_ankle: {kp: 6.673510832593808, kd: 0.42183828190307227}
      hip_adduction: {kp: 15.605834377912101, kd: 1.1320856630358982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14623975725572483, phi_a_st: 0.0726892068509966, dphi_b: -0.11937090902593553, dphi_k_st: 0.06975565016315696, dphi_k_sw: 0.09487598316990951, dphi_a_st: -0.08552166394406026, bias: -0.2174736423089844}
      inter_leg: {phi_t_st: 0.15763675323984702, phi_il: 0.07476694183172757, phi_k_st: 0.009421456923804639, phi_k_sw: -0.06315967282426035, phi_a_st: 0.0031881121032279382, dphi_il: -0.2990846732051794, bias: 0.7420160641478376}
      stance_knee: {phi_k_st: -0.12349401469620265, dphi_k_st: 0.07441068208295488, bias: 0.11587218980907878}
      swing_knee: {phi_k_sw: 0.0772931969729862, dphi_k_sw: -0.062270193654651244, bias: -0.08257857482065308}
      stance_ankle: {phi_b: -0.010849955507185309, phi_k_st: -0.07276627011168509, phi_a_st: 0.17328546429135458, phi_a_sw: 0.10970036315079669, dphi_t_st: 0.03218868460468624, dphi_il: 0.07836445078793038, dphi_k_st: -0.17101489213020532, dphi_a_st: -0.018745825663345553, dphi_a_sw: 0.05576032190186804, bias: -0.3930017565461513}
      swing_ankle: {phi_a_sw: -0.04669218176747507, dphi_a_sw: 0.0027981214833608242, bias: -0.04475011527541763}
      hip_adduction: {phi_a_st: 0.08146170174987803, dphi_a_st: 0.05051481946192954, phi_roll: 2.6758077566546546e-05, phi_yaw: -0.08995667981894773, phi_add: 0.10446900309955058, dphi_roll: 0.2840999720140357, dphi_yaw: 0.06468611798035002, dphi_add: 0.04215342065838633, bias: 0.17444499621254328}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350416252425167, inter_leg: 1.128639425722954, stance_knee: 0.98901492547909, swing_knee: 1.0205799331553405, stance_ankle: 0.9703757282971907, swing_ankle: 1.0012378938256785, hip_adduction: 0.9946552670018757}
    pd_gains:
      upper_body: {kp: 36.871311876715914, kd: 1.1121319283436382}
      inter_leg: {kp: 28.016394849457726, kd: 0.25062601351008884}
      stance_knee: {kp: 39.603747892839245, kd: 1.2975612078033885}
      swing_knee: {kp: 2.661238190934433, kd: 0.07996742518789272}
      stance_ankle: {kp: 34.413368400003414, kd: 0.44285541398109557}
      swing_ankle: {kp: 6.670296015116783, kd: 0.4228982939750971}
      hip_adduction: {kp: 15.605436095084546, kd: 1.1256821415384803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14715203837774257, phi_a_st: 0.0826464963460927, dphi_b: -0.11329805518439616, dphi_k_st: 0.06352575395010275, dphi_k_sw: 0.08807735203209088, dphi_a_st: -0.08711187925027496, bias: -0.21919597021961645}
      inter_leg: {phi_t_st: 0.15923664528898576, phi_il: 0.07027607565925935, phi_k_st: 0.0046900508089183215, phi_k_sw: -0.06425924462679544, phi_a_st: 0.007031847714369674, dphi_il: -0.301265702511216, bias: 0.746328494124192}
      stance_knee: {phi_k_st: -0.12263956520853075, dphi_k_st: 0.07409922955230919, bias: 0.11991088191309032}
      swing_knee: {phi_k_sw: 0.0794615923849305, dphi_k_sw: -0.06029972577620148, bias: -0.08241578405607494}
      stance_ankle: {phi_b: -0.005085769920535742, phi_k_st: -0.0702792690950556, phi_a_st: 0.18313075423045372, phi_a_sw: 0.11963106840632867, dphi_t_st: 0.033264358169533756, dphi_il: 0.07555607718086023, dphi_k_st: -0.17208788544116493, dphi_a_st: -0.011589248898212202, dphi_a_sw: 0.06373172410277637, bias: -0.3854126722285458}
      swing_ankle: {phi_a_sw: -0.04355908722348444, dphi_a_sw: 0.006917051822410374, bias: -0.04136804594377159}
      hip_adduction: {phi_a_st: 0.08250586954552572, dphi_a_st: 0.04451284624874003, phi_roll: 0.005775850877814338, phi_yaw: -0.08368416627054348, phi_add: 0.10219838334904599, dphi_roll: 0.28266122194848003, dphi_yaw: 0.05278452133726741, dphi_add: 0.04139631152400821, bias: 0.1667814222864584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350416252425167, inter_leg: 1.128639425722954, stance_knee: 0.98901492547909, swing_knee: 1.0205799331553405, stance_ankle: 0.9703757282971907, swing_ankle: 1.0012378938256785, hip_adduction: 0.9946552670018757}
    pd_gains:
      upper_body: {kp: 36.871311876715914, kd: 1.1121319283436382}
      inter_leg: {kp: 28.016394849457726, kd: 0.25062601351008884}
      stance_knee: {kp: 39.603747892839245, kd: 1.2975612078033885}
      swing_knee: {kp: 2.661238190934433, kd: 0.07996742518789272}
      stance_ankle: {kp: 34.413368400003414, kd: 0.44285541398109557}
      swing_ankle: {kp: 6.670296015116783, kd: 0.4228982939750971}
      hip_adduction: {kp: 15.605436095084546, kd: 1.1256821415384803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14715203837774257, phi_a_st: 0.0826464963460927, dphi_b: -0.11329805518439616, dphi_k_st: 0.06352575395010275, dphi_k_sw: 0.08807735203209088, dphi_a_st: -0.08711187925027496, bias: -0.21919597021961645}
      inter_leg: {phi_t_st: 0.15923664528898576, phi_il: 0.07027607565925935, phi_k_st: 0.0046900508089183215, phi_k_sw: -0.06425924462679544, phi_a_st: 0.007031847714369674, dphi_il: -0.301265702511216, bias: 0.746328494124192}
      stance_knee: {phi_k_st: -0.12263956520853075, dphi_k_st: 0.07409922955230919, bias: 0.11991088191309032}
      swing_knee: {phi_k_sw: 0.0794615923849305, dphi_k_sw: -0.06029972577620148, bias: -0.08241578405607494}
      stance_ankle: {phi_b: -0.005085769920535742, phi_k_st: -0.0702792690950556, phi_a_st: 0.18313075423045372, phi_a_sw: 0.11963106840632867, dphi_t_st: 0.033264358169533756, dphi_il: 0.07555607718086023, dphi_k_st: -0.17208788544116493, dphi_a_st: -0.011589248898212202, dphi_a_sw: 0.06373172410277637, bias: -0.3854126722285458}
      swing_ankle: {phi_a_sw: -0.04355908722348444, dphi_a_sw: 0.006917051822410374, bias: -0.04136804594377159}
      hip_adduction: {phi_a_st: 0.08250586954552572, dphi_a_st: 0.04451284624874003, phi_roll: 0.005775850877814338, phi_yaw: -0.08368416627054348, phi_add: 0.10219838334904599, dphi_roll: 0.28266122194848003, dphi_yaw: 0.05278452133726741, dphi_add: 0.04139631152400821, bias: 0.1667814222864584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523504810034374, inter_leg: 1.1261123249344103, stance_knee: 0.9918757589999206, swing_knee: 1.02852808033499, stance_ankle: 0.9804951147733227, swing_ankle: 0.9986530216380691, hip_adduction: 1.006442343338467}
    pd_gains:
      upper_body: {kp: 36.86670424103338, kd: 1.1065782701271152}
      inter_leg: {kp: 28.02088747532056, kd: 0.24251220525069841}
      stance_knee: {kp: 39.60785859384281, kd: 1.3009797369889071}
      swing_knee: {kp: 2.6678703064284823, kd: 0.07080344778773856}
      stance_ankle: {kp: 34.41507601465777, kd: 0.4458311263244284}
      swing_ankle: {kp: 6.668010320297815, kd: 0.4217382575023708}
      hip_adduction: {kp: 15.606403482550927, kd: 1.1062767593342433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14318596594604424, phi_a_st: 0.07921638823165628, dphi_b: -0.12162618820628342, dphi_k_st: 0.0608262453910933, dphi_k_sw: 0.07408164924028976, dphi_a_st: -0.09178721757140505, bias: -0.23099846718652942}
      inter_leg: {phi_t_st: 0.16173365118500796, phi_il: 0.0712696366281164, phi_k_st: 0.027501719118770085, phi_k_sw: -0.06250138313449342, phi_a_st: -0.003364168331130408, dphi_il: -0.29903763892696766, bias: 0.7315849539910314}
      stance_knee: {phi_k_st: -0.12603644889068247, dphi_k_st: 0.061710094033011254, bias: 0.12848378289401258}
      swing_knee: {phi_k_sw: 0.08846210593208356, dphi_k_sw: -0.05363364396855334, bias: -0.0713525105901569}
      stance_ankle: {phi_b: -0.0018529073062717382, phi_k_st: -0.07707014832092053, phi_a_st: 0.17682090825431496, phi_a_sw: 0.11444407601349171, dphi_t_st: 0.029891233853058512, dphi_il: 0.06909525343097583, dphi_k_st: -0.17851452856775896, dphi_a_st: -0.012954036341742307, dphi_a_sw: 0.06581246321410716, bias: -0.3885562316833039}
      swing_ankle: {phi_a_sw: -0.03553984232871592, dphi_a_sw: 0.012900892995210213, bias: -0.04537541883462769}
      hip_adduction: {phi_a_st: 0.07690424711337591, dphi_a_st: 0.03160580441161226, phi_roll: 0.019002045350803812, phi_yaw: -0.09240714827071496, phi_add: 0.09726574034240623, dphi_roll: 0.2841699910597449, dphi_yaw: 0.047863304247400935, dphi_add: 0.03637322797384375, bias: 0.1724825862738842}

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
    learning_rates: {upper_body: 0.9516468631238697, inter_leg: 1.1066856294097733, stance_knee: 0.9998820352648101, swing_knee: 1.0636212977301258, stance_ankle: 0.9745723857445755, swing_ankle: 0.9988231649170459, hip_adduction: 1.0179532744160666}
    pd_gains:
      upper_body: {kp: 36.86077113165232, kd: 1.1172912790151321}
      inter_leg: {kp: 28.013915005679443, kd: 0.27594232285347414}
      stance_knee: {kp: 39.60314532247206, kd: 1.2704095526934054}
      swing_knee: {kp: 2.6614662811533583, kd: 0.06767553855630289}
      stance_ankle: {kp: 34.44579167132324, kd: 0.43493567930904203}
      swing_ankle: {kp: 6.677729295197615, kd: 0.4131367853228958}
      hip_adduction: {kp: 15.585368426439114, kd: 1.0520400669205592}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12500647766817852, phi_a_st: 0.06843794244314415, dphi_b: -0.13926941159618544, dphi_k_st: 0.08001441586190183, dphi_k_sw: 0.09967273900549488, dphi_a_st: -0.09676596153336456, bias: -0.2235097086630414}
      inter_leg: {phi_t_st: 0.15425874618088617, phi_il: 0.06492790067899071, phi_k_st: 0.03183896703758707, phi_k_sw: -0.06969471935700616, phi_a_st: 0.036224194633079035, dphi_il: -0.2639104848297877, bias: 0.7136756046205114}
      stance_knee: {phi_k_st: -0.13175186616978068, dphi_k_st: 0.033993155708592925, bias: 0.11338384268895702}
      swing_knee: {phi_k_sw: 0.08470253943693817, dphi_k_sw: -0.06639756419293004, bias: -0.08991152855429492}
      stance_ankle: {phi_b: -0.0038723606269800565, phi_k_st: -0.04422697085871211, phi_a_st: 0.15507535465175137, phi_a_sw: 0.13109380751879376, dphi_t_st: 0.010937393766080581, dphi_il: 0.06530912741576159, dphi_k_st: -0.17924524806234077, dphi_a_st: -0.009118980761411847, dphi_a_sw: 0.05765421663442784, bias: -0.4083120425684967}
      swing_ankle: {phi_a_sw: -0.09959497819163653, dphi_a_sw: 0.08164921433705934, bias: -0.03419676832510461}
      hip_adduction: {phi_a_st: 0.07059786173232438, dphi_a_st: 0.040215952146592585, phi_roll: -0.00548668445023621, phi_yaw: -0.07166049335034251, phi_add: 0.11817390283229989, dphi_roll: 0.2909002400911775, dphi_yaw: 0.058891259449089524, dphi_add: 0.06864243704723935, bias: 0.18125312146603972}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283107796846171, inter_leg: 1.1378620267630766, stance_knee: 1.0099040005724922, swing_knee: 1.0230220586104957, stance_ankle: 0.9739090109380202, swing_ankle: 1.0023501632451746, hip_adduction: 1.0108853904366735}
    pd_gains:
      upper_body: {kp: 36.84981889818493, kd: 1.1264742689379912}
      inter_leg: {kp: 28.024022777380832, kd: 0.24923192680836553}
      stance_knee: {kp: 39.5997387903588, kd: 1.3014124965269227}
      swing_knee: {kp: 2.658332897891978, kd: 0.08127553962883166}
      stance_ankle: {kp: 34.372182372535875, kd: 0.4408915931155929}
      swing_ankle: {kp: 6.6649399279172625, kd: 0.42968266557175433}
      hip_adduction: {kp: 15.59059597648377, kd: 1.1249092399605112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14454518564310379, phi_a_st: 0.08975101385673742, dphi_b: -0.11806053572065364, dphi_k_st: 0.06848008975559476, dphi_k_sw: 0.08471641176587898, dphi_a_st: -0.09180321509046549, bias: -0.21384182617573774}
      inter_leg: {phi_t_st: 0.1556411220936486, phi_il: 0.08577722441763685, phi_k_st: 0.03542984655187093, phi_k_sw: -0.07355432799186401, phi_a_st: 0.04570818379934965, dphi_il: -0.2915438907491276, bias: 0.74864566478501}
      stance_knee: {phi_k_st: -0.1101462416980791, dphi_k_st: 0.07843763012767686, bias: 0.10935636487630489}
      swing_knee: {phi_k_sw: 0.1051958202190053, dphi_k_sw: -0.06725910389780138, bias: -0.0901221143626411}
      stance_ankle: {phi_b: -0.011891396472058901, phi_k_st: -0.0697121491206021, phi_a_st: 0.18135789378592404, phi_a_sw: 0.14028095318591333, dphi_t_st: 0.027873932457474708, dphi_il: 0.0727497265007042, dphi_k_st: -0.11467560991734313, dphi_a_st: -0.019827839715147913, dphi_a_sw: 0.05974653784029044, bias: -0.3833866105183846}
      swing_ankle: {phi_a_sw: -0.04013097833185782, dphi_a_sw: 0.009734430816719103, bias: -0.042765216857774194}
      hip_adduction: {phi_a_st: 0.07658854008762313, dphi_a_st: 0.10978296695669658, phi_roll: -0.006335947809441952, phi_yaw: -0.0775558486811466, phi_add: 0.1061970860853947, dphi_roll: 0.278694052630914, dphi_yaw: 0.04389540380576302, dphi_add: 0.050903103609001514, bias: 0.1620922923873827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561701526530539, inter_leg: 1.1316712818475716, stance_knee: 0.9879225933154338, swing_knee: 1.0303379947456617, stance_ankle: 0.962766750586621, swing_ankle: 0.9805957217047848, hip_adduction: 0.9968864992323074}
    pd_gains:
      upper_body: {kp: 36.85476498954609, kd: 1.0818582883683654}
      inter_leg: {kp: 28.020028896981415, kd: 0.23771016312074114}
      stance_knee: {kp: 39.605823240281914, kd: 1.2641539821240855}
      swing_knee: {kp: 2.6829267343368794, kd: 0.08478673897358378}
      stance_ankle: {kp: 34.44194033472049, kd: 0.4376685069055083}
      swing_ankle: {kp: 6.672501407990443, kd: 0.4417642287717804}
      hip_adduction: {kp: 15.578487422586898, kd: 1.1253001490258785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1366648318557444, phi_a_st: 0.08022553076700986, dphi_b: -0.11305867220193254, dphi_k_st: 0.08718518117582133, dphi_k_sw: 0.10345758724900365, dphi_a_st: -0.06728864755452121, bias: -0.23425621715441694}
      inter_leg: {phi_t_st: 0.14387195637313305, phi_il: 0.03188678607597003, phi_k_st: 0.04570169082183317, phi_k_sw: -0.07815563056049718, phi_a_st: 0.04536377683101466, dphi_il: -0.2801165217943068, bias: 0.7288108893106882}
      stance_knee: {phi_k_st: -0.11999626817067366, dphi_k_st: 0.03518099420544756, bias: 0.12113477664681951}
      swing_knee: {phi_k_sw: 0.08912448877025497, dphi_k_sw: -0.045140761302037986, bias: -0.09123738969386629}
      stance_ankle: {phi_b: -0.006996071334873303, phi_k_st: -0.05024682006356522, phi_a_st: 0.16426747974661698, phi_a_sw: 0.108126309906122, dphi_t_st: 0.011319393328298767, dphi_il: 0.04530874991330868, dphi_k_st: -0.12326573527536423, dphi_a_st: 0.0006862956914642326, dphi_a_sw: 0.05663748708769771, bias: -0.39454380579509096}
      swing_ankle: {phi_a_sw: -0.11333885741361116, dphi_a_sw: 0.01392601698084387, bias: -0.03879372525896523}
      hip_adduction: {phi_a_st: 0.08033237221428331, dphi_a_st: 0.1114956817583926, phi_roll: -0.03141566367732846, phi_yaw: -0.09027798430591459, phi_add: 0.10314463767325237, dphi_roll: 0.3200130064932904, dphi_yaw: 0.04971414318462955, dphi_add: 0.08856927094222888, bias: 0.18799335539884932}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457529861906087, inter_leg: 1.1389070300474586, stance_knee: 1.0259632111749413, swing_knee: 1.045726473877123, stance_ankle: 1.0109102958939542, swing_ankle: 0.972316021449921, hip_adduction: 1.0090933147199002}
    pd_gains:
      upper_body: {kp: 36.85400703325901, kd: 1.082184081931032}
      inter_leg: {kp: 28.072318413587958, kd: 0.24452019018729268}
      stance_knee: {kp: 39.590147449722096, kd: 1.27476961355364}
      swing_knee: {kp: 2.69541753779321, kd: 0.054400284951035174}
      stance_ankle: {kp: 34.44436136890289, kd: 0.4363866710256428}
      swing_ankle: {kp: 6.667407910941843, kd: 0.43033724479735097}
      hip_adduction: {kp: 15.577628367657294, kd: 1.0865857561499404}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14466220165509258, phi_a_st: 0.10043840022107224, dphi_b: -0.13756804904182718, dphi_k_st: 0.08862931470036076, dphi_k_sw: 0.07424923278620647, dphi_a_st: -0.0942652514404085, bias: -0.23382599859017078}
      inter_leg: {phi_t_st: 0.1381875149611035, phi_il: 0.038711177393084516, phi_k_st: 0.0413086530302841, phi_k_sw: -0.04768549818860884, phi_a_st: 0.04193044459202685, dphi_il: -0.2864728532492542, bias: 0.7221006079665874}
      stance_knee: {phi_k_st: -0.09616736922687298, dphi_k_st: 0.023021878120486148, bias: 0.1158327206700391}
      swing_knee: {phi_k_sw: 0.08081139102820331, dphi_k_sw: -0.05464077680505658, bias: -0.1217345960431568}
      stance_ankle: {phi_b: -0.017349156298617847, phi_k_st: -0.03351333663339619, phi_a_st: 0.16106221406477506, phi_a_sw: 0.11165174282542004, dphi_t_st: 0.051071350017260334, dphi_il: 0.06601802706569536, dphi_k_st: -0.13337132150963968, dphi_a_st: -0.005721437529238342, dphi_a_sw: 0.055983654771889706, bias: -0.39734339899493215}
      swing_ankle: {phi_a_sw: -0.04042064255935862, dphi_a_sw: 0.03259911131438526, bias: -0.03797887037043652}
      hip_adduction: {phi_a_st: 0.06897193743611679, dphi_a_st: 0.11788139029695235, phi_roll: -0.029578604066080334, phi_yaw: -0.08130974438205801, phi_add: 0.09002697002659993, dphi_roll: 0.3172949993098048, dphi_yaw: 0.044980084743829134, dphi_add: 0.07368713635724289, bias: 0.1900219458356739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379363690722227, inter_leg: 1.141247596271824, stance_knee: 0.9870942467505859, swing_knee: 1.0534409510047096, stance_ankle: 1.0210905903271117, swing_ankle: 0.9805539198392952, hip_adduction: 1.0117807683121136}
    pd_gains:
      upper_body: {kp: 36.831379327464965, kd: 1.1119372318146403}
      inter_leg: {kp: 28.02482247518265, kd: 0.22373537365983312}
      stance_knee: {kp: 39.582266463725645, kd: 1.2337935970222105}
      swing_knee: {kp: 2.669283046001343, kd: 0.0583863838045066}
      stance_ankle: {kp: 34.41542943202637, kd: 0.44502695833859063}
      swing_ankle: {kp: 6.661361589267369, kd: 0.42269729905537534}
      hip_adduction: {kp: 15.593185617293859, kd: 1.0537308522739508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1308974777260116, phi_a_st: 0.07622709211750067, dphi_b: -0.15797093695374367, dphi_k_st: 0.06969292805786154, dphi_k_sw: 0.10967684798372077, dphi_a_st: -0.04185517011056602, bias: -0.22908195098638692}
      inter_leg: {phi_t_st: 0.15575468493608408, phi_il: 0.08447949981311202, phi_k_st: 0.034533280139140164, phi_k_sw: -0.06283707832811622, phi_a_st: 0.037465381875373883, dphi_il: -0.28353058754369315, bias: 0.696875805350565}
      stance_knee: {phi_k_st: -0.12809121761644862, dphi_k_st: 0.032767172441075125, bias: 0.12692856239681294}
      swing_knee: {phi_k_sw: 0.052724408137215864, dphi_k_sw: -0.07509748411492632, bias: -0.10537100200697057}
      stance_ankle: {phi_b: 0.002593109696630824, phi_k_st: -0.052125777804358155, phi_a_st: 0.1773038305664551, phi_a_sw: 0.11656839525709033, dphi_t_st: 0.01167474488849237, dphi_il: 0.0726223394846117, dphi_k_st: -0.18274403144452223, dphi_a_st: 0.005841760933430255, dphi_a_sw: 0.05229542494351896, bias: -0.3966791257839721}
      swing_ankle: {phi_a_sw: -0.08601060450952747, dphi_a_sw: 0.02577684453935621, bias: -0.04236051505788482}
      hip_adduction: {phi_a_st: 0.09482266113875434, dphi_a_st: 0.13032122041314712, phi_roll: 0.0034591112865553423, phi_yaw: -0.10906036825424827, phi_add: 0.10423159617121582, dphi_roll: 0.3042046179840093, dphi_yaw: 0.0741061344637343, dphi_add: 0.07457619237720706, bias: 0.18580956034119006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204191836088645, inter_leg: 1.1213232482300035, stance_knee: 1.0164285589744912, swing_knee: 1.016357373480105, stance_ankle: 0.9596865431982604, swing_ankle: 1.0020682781905683, hip_adduction: 0.9866775346720643}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.0759569759531624}
      inter_leg: {kp: 28.00984186775618, kd: 0.24923192680836553}
      stance_knee: {kp: 39.58369625885298, kd: 1.3014124965269227}
      swing_knee: {kp: 2.6647292339615714, kd: 0.06016576887016613}
      stance_ankle: {kp: 34.43866318442176, kd: 0.4339231977785264}
      swing_ankle: {kp: 6.669865202566632, kd: 0.42719759830646825}
      hip_adduction: {kp: 15.61060298336301, kd: 1.1249092399605112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236369938505866, phi_a_st: 0.08975101385673742, dphi_b: -0.13195849170087015, dphi_k_st: 0.08893860899103107, dphi_k_sw: 0.08471641176587898, dphi_a_st: -0.09180321509046549, bias: -0.22506407292200056}
      inter_leg: {phi_t_st: 0.1603398144220528, phi_il: 0.07507365190676028, phi_k_st: 0.007693310979631173, phi_k_sw: -0.07975304811061455, phi_a_st: 0.05090263528508951, dphi_il: -0.2915438907491276, bias: 0.74864566478501}
      stance_knee: {phi_k_st: -0.10935404610840739, dphi_k_st: 0.030012749046268893, bias: 0.1081116267415384}
      swing_knee: {phi_k_sw: 0.10055694966469515, dphi_k_sw: -0.06725910389780138, bias: -0.08071601374211382}
      stance_ankle: {phi_b: -0.001424548832687522, phi_k_st: -0.0697121491206021, phi_a_st: 0.1673304572847611, phi_a_sw: 0.11966624483048516, dphi_t_st: 0.026118548196554157, dphi_il: 0.07382158976989932, dphi_k_st: -0.17774054725687083, dphi_a_st: -0.01607372392901562, dphi_a_sw: 0.05974653784029044, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.0971159291295742, dphi_a_sw: 0.02570251821681257, bias: -0.03563349079586839}
      hip_adduction: {phi_a_st: 0.07804304468584126, dphi_a_st: 0.06209761245931186, phi_roll: 0.006114784974135783, phi_yaw: -0.08125977955092772, phi_add: 0.10869399835660715, dphi_roll: 0.278694052630914, dphi_yaw: 0.08296335752365822, dphi_add: 0.03797212122712779, bias: 0.1620922923873827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241346141220239, inter_leg: 1.1440155791181177, stance_knee: 1.024046763836, swing_knee: 1.0682199620046846, stance_ankle: 1.019425094779407, swing_ankle: 0.9784540612273874, hip_adduction: 0.9945593971494165}
    pd_gains:
      upper_body: {kp: 36.83687473790338, kd: 1.076178720460169}
      inter_leg: {kp: 28.022026078140517, kd: 0.26607367136645266}
      stance_knee: {kp: 39.58109654433897, kd: 1.2348187974012812}
      swing_knee: {kp: 2.659220818787179, kd: 0.06312372537687815}
      stance_ankle: {kp: 34.374609470927005, kd: 0.4708498667598839}
      swing_ankle: {kp: 6.665067096158257, kd: 0.42158292620744053}
      hip_adduction: {kp: 15.578875860306649, kd: 1.0847305093524073}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1460589586815672, phi_a_st: 0.08423031621422597, dphi_b: -0.15548214423023796, dphi_k_st: 0.04612356029272044, dphi_k_sw: 0.11251021148974623, dphi_a_st: -0.046853114641305385, bias: -0.23311941309234194}
      inter_leg: {phi_t_st: 0.151688500345657, phi_il: 0.05664971251228898, phi_k_st: 0.004773155598023552, phi_k_sw: -0.07104586666852436, phi_a_st: 0.010739333565634609, dphi_il: -0.26248333758502473, bias: 0.7361328968798324}
      stance_knee: {phi_k_st: -0.09517097348321456, dphi_k_st: 0.025753849537637544, bias: 0.11819000532138543}
      swing_knee: {phi_k_sw: 0.07366911729518831, dphi_k_sw: -0.05229857247820571, bias: -0.09974905723788878}
      stance_ankle: {phi_b: -0.02319084028704188, phi_k_st: -0.051649560361025165, phi_a_st: 0.18644171587083924, phi_a_sw: 0.1292766181587648, dphi_t_st: 0.010577084767339689, dphi_il: 0.06418514892084325, dphi_k_st: -0.1414262433279846, dphi_a_st: -0.009067443956349843, dphi_a_sw: 0.0541909005368115, bias: -0.4063215484036806}
      swing_ankle: {phi_a_sw: -0.05556261702677567, dphi_a_sw: 0.022959219278008026, bias: -0.017379220297104144}
      hip_adduction: {phi_a_st: 0.018887457701348833, dphi_a_st: 0.12783341580664667, phi_roll: 0.0036228693469798827, phi_yaw: -0.07620062904547711, phi_add: 0.09126062621888925, dphi_roll: 0.3092382326291345, dphi_yaw: 0.07358228290271504, dphi_add: 0.08238750166267067, bias: 0.1881238342292003}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9377200408105529, inter_leg: 1.1155963018307908, stance_knee: 0.9994438580131614, swing_knee: 1.0701312294160878, stance_ankle: 1.0225127264035152, swing_ankle: 0.9760194963022134, hip_adduction: 0.9997049166551422}
    pd_gains:
      upper_body: {kp: 36.853388170730184, kd: 1.0745078440209803}
      inter_leg: {kp: 28.02606420426131, kd: 0.23967595322917928}
      stance_knee: {kp: 39.59113327539398, kd: 1.2603349443158716}
      swing_knee: {kp: 2.6754983021621626, kd: 0.08872619038045951}
      stance_ankle: {kp: 34.375213106080544, kd: 0.474118095843313}
      swing_ankle: {kp: 6.673613182413035, kd: 0.4120404103392166}
      hip_adduction: {kp: 15.6052533999444, kd: 1.0882369243891725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.131650227025437, phi_a_st: 0.0870548666915266, dphi_b: -0.14719809992060184, dphi_k_st: 0.07180284807544597, dphi_k_sw: 0.11280581282369387, dphi_a_st: -0.03223975294706366, bias: -0.22046014230110345}
      inter_leg: {phi_t_st: 0.17986585153724285, phi_il: 0.06820379680703362, phi_k_st: 0.03344019038906862, phi_k_sw: -0.06689168173753159, phi_a_st: 0.006230234368888332, dphi_il: -0.3010746207133506, bias: 0.7184545006742458}
      stance_knee: {phi_k_st: -0.11743685665941284, dphi_k_st: 0.03147311449339982, bias: 0.11766726451034525}
      swing_knee: {phi_k_sw: 0.09939369360147955, dphi_k_sw: -0.0764188260838374, bias: -0.1415843586340153}
      stance_ankle: {phi_b: -0.00796771309861378, phi_k_st: -0.05657592277940531, phi_a_st: 0.17578657847970824, phi_a_sw: 0.11564417951670522, dphi_t_st: 0.03720853812225414, dphi_il: 0.06420057032577431, dphi_k_st: -0.1578301799282032, dphi_a_st: -0.00020772319772977086, dphi_a_sw: 0.04577263488743873, bias: -0.4057523143071985}
      swing_ankle: {phi_a_sw: -0.07720928158974136, dphi_a_sw: 0.03071484574990105, bias: -0.027807727548913818}
      hip_adduction: {phi_a_st: 0.08353783359074758, dphi_a_st: 0.03638062734857974, phi_roll: -0.004179642488782941, phi_yaw: -0.08447663721182656, phi_add: 0.10077274571330551, dphi_roll: 0.28840440363345077, dphi_yaw: 0.09342618748658008, dphi_add: 0.058809826511442315, bias: 0.19427686368692088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9293903844763322, inter_leg: 1.134269828845304, stance_knee: 1.0018003122109234, swing_knee: 1.0243366044527225, stance_ankle: 1.0170781187138356, swing_ankle: 1.0026575128025659, hip_adduction: 1.0146367186345495}
    pd_gains:
      upper_body: {kp: 36.85131399801058, kd: 1.0688429721221389}
      inter_leg: {kp: 28.022860811006574, kd: 0.28260751882974866}
      stance_knee: {kp: 39.600802935489575, kd: 1.2708699375658186}
      swing_knee: {kp: 2.703886202495193, kd: 0.047214964264028214}
      stance_ankle: {kp: 34.447632229461675, kd: 0.4356659012714589}
      swing_ankle: {kp: 6.6591285485077165, kd: 0.4212365276327904}
      hip_adduction: {kp: 15.61046740656291, kd: 1.0806957390700334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14940529357176494, phi_a_st: 0.09782478279792305, dphi_b: -0.12104102738379173, dphi_k_st: 0.08309763959101196, dphi_k_sw: 0.08621538616919161, dphi_a_st: -0.07071474777277742, bias: -0.20911074356022769}
      inter_leg: {phi_t_st: 0.15479676127358238, phi_il: 0.049269143964022495, phi_k_st: 0.03449564186757097, phi_k_sw: -0.07851265364436537, phi_a_st: 0.03931685767935344, dphi_il: -0.2893022435579827, bias: 0.7164008671173662}
      stance_knee: {phi_k_st: -0.11630548049820931, dphi_k_st: 0.03317660777274454, bias: 0.1124117758230733}
      swing_knee: {phi_k_sw: 0.09345440108153036, dphi_k_sw: -0.05662302117415729, bias: -0.07577992956947249}
      stance_ankle: {phi_b: 0.0035278235024538904, phi_k_st: -0.04280948252348094, phi_a_st: 0.18592196502330796, phi_a_sw: 0.13669484373504562, dphi_t_st: 0.03549393088444051, dphi_il: 0.06234243084163355, dphi_k_st: -0.11388125495226871, dphi_a_st: -0.013088758948858853, dphi_a_sw: 0.057396425324873636, bias: -0.40144542116608517}
      swing_ankle: {phi_a_sw: -0.03902918548162583, dphi_a_sw: 0.03715136859929198, bias: -0.024408760108521218}
      hip_adduction: {phi_a_st: 0.05904180644679207, dphi_a_st: 0.1089871471575675, phi_roll: -0.025164391528197702, phi_yaw: -0.07094377707879737, phi_add: 0.11949070713269262, dphi_roll: 0.3121776785904977, dphi_yaw: 0.06466282554849206, dphi_add: 0.04698699975759067, bias: 0.15593629681419544}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9149170520644178, inter_leg: 1.121093600787136, stance_knee: 1.0083825719323742, swing_knee: 1.0573654796440288, stance_ankle: 1.019136496487651, swing_ankle: 0.9879695015616005, hip_adduction: 0.9958893692294271}
    pd_gains:
      upper_body: {kp: 36.85797142726242, kd: 1.0697110078410714}
      inter_leg: {kp: 28.024012884678353, kd: 0.23793246866528314}
      stance_knee: {kp: 39.6033140210335, kd: 1.27628790401081}
      swing_knee: {kp: 2.678132648021373, kd: 0.04283692953647272}
      stance_ankle: {kp: 34.36787681008523, kd: 0.4346919407233224}
      swing_ankle: {kp: 6.675660579023921, kd: 0.4390985052763817}
      hip_adduction: {kp: 15.595611357330277, kd: 1.0779429315009081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13685456938260301, phi_a_st: 0.08933988968276432, dphi_b: -0.14554743167260678, dphi_k_st: 0.06564556086568694, dphi_k_sw: 0.11231214820688791, dphi_a_st: -0.05557951801873, bias: -0.2302132341187202}
      inter_leg: {phi_t_st: 0.13997293355086698, phi_il: 0.04498431402292004, phi_k_st: 0.027020104338999675, phi_k_sw: -0.07130363219671107, phi_a_st: 0.06065190144680392, dphi_il: -0.2855767974494679, bias: 0.7081219969095045}
      stance_knee: {phi_k_st: -0.11536061170946385, dphi_k_st: 0.027409620480401662, bias: 0.10430427606615779}
      swing_knee: {phi_k_sw: 0.09440204964928452, dphi_k_sw: -0.050301839067925486, bias: -0.16492750301840242}
      stance_ankle: {phi_b: -0.024159262013095525, phi_k_st: -0.05351425256423913, phi_a_st: 0.1547291241073466, phi_a_sw: 0.11220809035604504, dphi_t_st: 0.047227933444998885, dphi_il: 0.0652972952182146, dphi_k_st: -0.16372873279997038, dphi_a_st: -0.005735268777010366, dphi_a_sw: 0.04362845114177166, bias: -0.41078243120911995}
      swing_ankle: {phi_a_sw: -0.07582311871780616, dphi_a_sw: 0.07554022273239172, bias: -0.02848562858049244}
      hip_adduction: {phi_a_st: 0.0756444970381387, dphi_a_st: 0.029610323439173053, phi_roll: -0.006981023389673385, phi_yaw: -0.07960300607976564, phi_add: 0.10542226725773805, dphi_roll: 0.2984031515485563, dphi_yaw: 0.07350928190842149, dphi_add: 0.06442915881219562, bias: 0.18212456347548636}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306839989183002, inter_leg: 1.1434339034223493, stance_knee: 1.036928600283328, swing_knee: 1.0712308301478795, stance_ankle: 1.022098243177665, swing_ankle: 0.9971858745609208, hip_adduction: 0.9929161025851531}
    pd_gains:
      upper_body: {kp: 36.86814306363892, kd: 1.0731986807325058}
      inter_leg: {kp: 28.011753673170748, kd: 0.24473472647210012}
      stance_knee: {kp: 39.578892018914296, kd: 1.2712760036993958}
      swing_knee: {kp: 2.6952743859131787, kd: 0.047752974176547516}
      stance_ankle: {kp: 34.39856966823499, kd: 0.4196216030290257}
      swing_ankle: {kp: 6.705047930050278, kd: 0.4270360968015518}
      hip_adduction: {kp: 15.60900911960829, kd: 1.1133070322684262}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14916841064626554, phi_a_st: 0.08991301061087298, dphi_b: -0.13504785000893293, dphi_k_st: 0.06572526491696731, dphi_k_sw: 0.08274660584006951, dphi_a_st: -0.07673163880444929, bias: -0.22597469507298007}
      inter_leg: {phi_t_st: 0.14811986767362778, phi_il: 0.07568276016458558, phi_k_st: 0.03665281592956337, phi_k_sw: -0.08370048572380247, phi_a_st: 0.03363366079521665, dphi_il: -0.2868652994872793, bias: 0.7293801109220891}
      stance_knee: {phi_k_st: -0.11023756843255472, dphi_k_st: 0.04287672586656019, bias: 0.09787831222686982}
      swing_knee: {phi_k_sw: 0.0879817798790859, dphi_k_sw: -0.04083940360571582, bias: -0.07876787294688073}
      stance_ankle: {phi_b: 0.001626050954002355, phi_k_st: -0.05962036861075862, phi_a_st: 0.15360940670494813, phi_a_sw: 0.12995863132107935, dphi_t_st: 0.0553553162531922, dphi_il: 0.06365632937483864, dphi_k_st: -0.14242786303334853, dphi_a_st: -0.0008582650340619835, dphi_a_sw: 0.05790517014357486, bias: -0.3911811144512848}
      swing_ankle: {phi_a_sw: -0.04049709779799693, dphi_a_sw: 0.014608130559425815, bias: -0.045578105404352046}
      hip_adduction: {phi_a_st: 0.0974613754803855, dphi_a_st: 0.13566787232482685, phi_roll: -0.013207225318433144, phi_yaw: -0.1021017332513823, phi_add: 0.10388093725484608, dphi_roll: 0.26268432962249494, dphi_yaw: 0.06028135146940719, dphi_add: 0.10164611524364948, bias: 0.18307044878996917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473010861165568, inter_leg: 1.1469281385975876, stance_knee: 0.9839602728252211, swing_knee: 1.053172464997644, stance_ankle: 1.0132948294294288, swing_ankle: 0.980926582107972, hip_adduction: 1.0000630217496373}
    pd_gains:
      upper_body: {kp: 36.862053052008534, kd: 1.0798747274580804}
      inter_leg: {kp: 28.071262005033045, kd: 0.25021283873116684}
      stance_knee: {kp: 39.58895808264914, kd: 1.2697006587862403}
      swing_knee: {kp: 2.7015125102270168, kd: 0.033833758525134566}
      stance_ankle: {kp: 34.45170696061661, kd: 0.4308227748893971}
      swing_ankle: {kp: 6.672963737682768, kd: 0.4233363517787278}
      hip_adduction: {kp: 15.581718024825442, kd: 1.069652202053426}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1373991210544328, phi_a_st: 0.06877099209923082, dphi_b: -0.14162073705202546, dphi_k_st: 0.08607469900893787, dphi_k_sw: 0.08416399643722194, dphi_a_st: -0.06393261962066198, bias: -0.23386374616295386}
      inter_leg: {phi_t_st: 0.1585703625271364, phi_il: 0.06278544625856634, phi_k_st: 0.024152305582505834, phi_k_sw: -0.07188672268974072, phi_a_st: 0.08068677637859899, dphi_il: -0.29283985519537664, bias: 0.7178225940462991}
      stance_knee: {phi_k_st: -0.11932705071309622, dphi_k_st: 0.03441008224358093, bias: 0.11860564949415296}
      swing_knee: {phi_k_sw: 0.09216542067339775, dphi_k_sw: -0.04271955042439532, bias: -0.07553808086789786}
      stance_ankle: {phi_b: 0.004339849138905316, phi_k_st: -0.059757569067232924, phi_a_st: 0.1467603861416713, phi_a_sw: 0.10774512435846723, dphi_t_st: 0.04216932263893378, dphi_il: 0.057169227838289226, dphi_k_st: -0.1482686360331458, dphi_a_st: -0.022445802782426243, dphi_a_sw: 0.05252607469555735, bias: -0.4063636305475511}
      swing_ankle: {phi_a_sw: -0.12707328255503847, dphi_a_sw: 0.0306032823011604, bias: -0.028815316220133304}
      hip_adduction: {phi_a_st: 0.06296938758635635, dphi_a_st: 0.03101011600775762, phi_roll: -0.016605468178741898, phi_yaw: -0.08518110006644447, phi_add: 0.0983405473201924, dphi_roll: 0.27925943038190054, dphi_yaw: 0.06959742919599395, dphi_add: 0.07148599329866409, bias: 0.18283817045974546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457529861906087, inter_leg: 1.1389070300474586, stance_knee: 0.9871042375910464, swing_knee: 1.045726473877123, stance_ankle: 1.0109102958939542, swing_ankle: 0.9779744337794153, hip_adduction: 0.9989553039196587}
    pd_gains:
      upper_body: {kp: 36.82790322031533, kd: 1.082184081931032}
      inter_leg: {kp: 28.00222593114826, kd: 0.22366762925753716}
      stance_knee: {kp: 39.59727997788337, kd: 1.2542923106035657}
      swing_knee: {kp: 2.713818633199458, kd: 0.06411514150005312}
      stance_ankle: {kp: 34.45401509393015, kd: 0.4363866710256428}
      swing_ankle: {kp: 6.67830659154538, kd: 0.43033724479735097}
      hip_adduction: {kp: 15.577628367657294, kd: 1.0572189419217235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14022397956982008, phi_a_st: 0.10043840022107224, dphi_b: -0.13756804904182718, dphi_k_st: 0.08031034045238483, dphi_k_sw: 0.10903268022305136, dphi_a_st: -0.034257289967550834, bias: -0.2339541559089856}
      inter_leg: {phi_t_st: 0.1381875149611035, phi_il: 0.07542145919853069, phi_k_st: 0.023468869718058758, phi_k_sw: -0.04768549818860884, phi_a_st: 0.05261400070041352, dphi_il: -0.28913181251581466, bias: 0.7055802215902446}
      stance_knee: {phi_k_st: -0.09616736922687298, dphi_k_st: 0.07083178964387654, bias: 0.1158327206700391}
      swing_knee: {phi_k_sw: 0.09262627529591802, dphi_k_sw: -0.07697084061553584, bias: -0.08841192385246537}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.04392432824398075, phi_a_st: 0.1800947472771704, phi_a_sw: 0.12045717330399106, dphi_t_st: 0.051071350017260334, dphi_il: 0.06205537200863847, dphi_k_st: -0.13337132150963968, dphi_a_st: -0.005721437529238342, dphi_a_sw: 0.055983654771889706, bias: -0.39734339899493215}
      swing_ankle: {phi_a_sw: -0.08818723661425686, dphi_a_sw: 0.03259911131438526, bias: -0.04046245031295907}
      hip_adduction: {phi_a_st: 0.08307937042304202, dphi_a_st: 0.11788139029695235, phi_roll: -0.013311196659941371, phi_yaw: -0.08130974438205801, phi_add: 0.10679153087997904, dphi_roll: 0.3174858952785763, dphi_yaw: 0.06269155074192531, dphi_add: 0.09188026240258719, bias: 0.1900219458356739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515230825125646, inter_leg: 1.1160987615766589, stance_knee: 1.0289377425227286, swing_knee: 1.0579305911214918, stance_ankle: 1.008303885144792, swing_ankle: 0.972316021449921, hip_adduction: 1.0090933147199002}
    pd_gains:
      upper_body: {kp: 36.85400703325901, kd: 1.0843933159265056}
      inter_leg: {kp: 28.072318413587958, kd: 0.25850298518221165}
      stance_knee: {kp: 39.590147449722096, kd: 1.2624355082241703}
      swing_knee: {kp: 2.6821052658155695, kd: 0.054400284951035174}
      stance_ankle: {kp: 34.45068251501848, kd: 0.4626589128097424}
      swing_ankle: {kp: 6.685723080083506, kd: 0.4263219652561589}
      hip_adduction: {kp: 15.604855016048745, kd: 1.0695076106381365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13052370363720275, phi_a_st: 0.06300210595112318, dphi_b: -0.1593082841906373, dphi_k_st: 0.09115093830051532, dphi_k_sw: 0.10447913593068202, dphi_a_st: -0.0647189348839891, bias: -0.23478247762283624}
      inter_leg: {phi_t_st: 0.14596102409654516, phi_il: 0.06718622989273641, phi_k_st: 0.0413086530302841, phi_k_sw: -0.08706032003092437, phi_a_st: 0.046891958585151224, dphi_il: -0.29595406666795343, bias: 0.7261702623727541}
      stance_knee: {phi_k_st: -0.11026231712211916, dphi_k_st: 0.023021878120486148, bias: 0.1258682959846483}
      swing_knee: {phi_k_sw: 0.08081139102820331, dphi_k_sw: -0.06884812175473355, bias: -0.1217345960431568}
      stance_ankle: {phi_b: -0.023234633919867412, phi_k_st: -0.0564380143209174, phi_a_st: 0.1653878315644427, phi_a_sw: 0.11038711138189272, dphi_t_st: 0.05078338411541217, dphi_il: 0.06601802706569536, dphi_k_st: -0.15825451680366037, dphi_a_st: -0.009918932840224482, dphi_a_sw: 0.06859992092973281, bias: -0.3880429397678145}
      swing_ankle: {phi_a_sw: -0.04998635156991314, dphi_a_sw: 0.08189878922194213, bias: -0.02847310528028734}
      hip_adduction: {phi_a_st: 0.1098685185274506, dphi_a_st: 0.0336439874435334, phi_roll: -0.029578604066080334, phi_yaw: -0.08988418038636105, phi_add: 0.09002697002659993, dphi_roll: 0.3172949993098048, dphi_yaw: 0.07735419902522091, dphi_add: 0.080969779055591, bias: 0.18319678442848525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280487508990909, inter_leg: 1.1068824317947727, stance_knee: 0.9962834321312288, swing_knee: 1.0397197886826655, stance_ankle: 1.0010310374162665, swing_ankle: 0.9806911560974869, hip_adduction: 0.9959178291408821}
    pd_gains:
      upper_body: {kp: 36.83655851567225, kd: 1.1099912356259716}
      inter_leg: {kp: 28.071730531481297, kd: 0.21763781355738995}
      stance_knee: {kp: 39.58927526888692, kd: 1.2353738035620243}
      swing_knee: {kp: 2.659483912324328, kd: 0.052646894155674626}
      stance_ankle: {kp: 34.393659056581846, kd: 0.4844839613319824}
      swing_ankle: {kp: 6.664607045797756, kd: 0.40900305581314306}
      hip_adduction: {kp: 15.599228010280143, kd: 1.0543848377524638}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13619223650514525, phi_a_st: 0.09689857798566984, dphi_b: -0.16679973484244368, dphi_k_st: 0.08758459390919997, dphi_k_sw: 0.11690896746151719, dphi_a_st: -0.03507251492668257, bias: -0.22018629285930086}
      inter_leg: {phi_t_st: 0.13578236592081858, phi_il: 0.07013131129326372, phi_k_st: 0.029043128883642463, phi_k_sw: -0.07700540641789867, phi_a_st: 0.01805069239254769, dphi_il: -0.29502257365064866, bias: 0.7209866227265757}
      stance_knee: {phi_k_st: -0.12304143659653671, dphi_k_st: 0.04247703944803131, bias: 0.10928623559507053}
      swing_knee: {phi_k_sw: 0.09660252568032703, dphi_k_sw: -0.08520429015527184, bias: -0.13132579783934203}
      stance_ankle: {phi_b: -0.00794376639017705, phi_k_st: -0.054888230703202576, phi_a_st: 0.16458634976542333, phi_a_sw: 0.10543196594749513, dphi_t_st: 0.046352942050521234, dphi_il: 0.06940716629912555, dphi_k_st: -0.16137872932704656, dphi_a_st: -0.00703472101297507, dphi_a_sw: 0.04694007515994821, bias: -0.3898708043845286}
      swing_ankle: {phi_a_sw: -0.07838309967061263, dphi_a_sw: 0.023273010389490575, bias: -0.033659880648435225}
      hip_adduction: {phi_a_st: 0.08122365571292743, dphi_a_st: 0.12247118840204832, phi_roll: -0.0024139243544521673, phi_yaw: -0.09965407952072343, phi_add: 0.09885277845681197, dphi_roll: 0.3224824034391503, dphi_yaw: 0.06109101826746094, dphi_add: 0.0644726202668883, bias: 0.20350599946529746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9116475082677876, inter_leg: 1.1371308942801752, stance_knee: 0.9956522113580724, swing_knee: 1.0623901225401813, stance_ankle: 1.0175384196793202, swing_ankle: 1.0006973588525827, hip_adduction: 1.0122082722709607}
    pd_gains:
      upper_body: {kp: 36.86543909400262, kd: 1.1087493158241113}
      inter_leg: {kp: 28.0549098911976, kd: 0.27087381385547543}
      stance_knee: {kp: 39.580866598066244, kd: 1.2422286337346684}
      swing_knee: {kp: 2.6945529937399004, kd: 0.060592279054055224}
      stance_ankle: {kp: 34.39455470004307, kd: 0.44430126130560876}
      swing_ankle: {kp: 6.667839418290407, kd: 0.40778967665167815}
      hip_adduction: {kp: 15.584822432728512, kd: 1.0811082154050147}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14066489170500057, phi_a_st: 0.08014738470836105, dphi_b: -0.15102978912607848, dphi_k_st: 0.07358974532298788, dphi_k_sw: 0.10550082462108483, dphi_a_st: -0.051000319291106794, bias: -0.21453842267635356}
      inter_leg: {phi_t_st: 0.13585836448719138, phi_il: 0.07687606438484125, phi_k_st: 0.022746707798663442, phi_k_sw: -0.06837614002985616, phi_a_st: 0.006510286790321271, dphi_il: -0.29200325005460326, bias: 0.7014622287898575}
      stance_knee: {phi_k_st: -0.09178205749146796, dphi_k_st: 0.04366018200268793, bias: 0.12802658510836776}
      swing_knee: {phi_k_sw: 0.0670138830816537, dphi_k_sw: -0.05709878832875939, bias: -0.15176384136516824}
      stance_ankle: {phi_b: -0.023619747502796707, phi_k_st: -0.061014044323816886, phi_a_st: 0.1755582788395983, phi_a_sw: 0.12265030414730319, dphi_t_st: 0.01421648110000327, dphi_il: 0.04887157279408815, dphi_k_st: -0.14607428821777568, dphi_a_st: -0.009789997897468011, dphi_a_sw: 0.049836902797880944, bias: -0.40848061596754387}
      swing_ankle: {phi_a_sw: -0.0893717990173483, dphi_a_sw: 0.021724131462867956, bias: -0.005355797758686361}
      hip_adduction: {phi_a_st: 0.07630361788758631, dphi_a_st: 0.03405233084763522, phi_roll: -0.009933628343601108, phi_yaw: -0.07960459875964253, phi_add: 0.08594271223902689, dphi_roll: 0.3119490805725788, dphi_yaw: 0.06928452809009006, dphi_add: 0.06491802313129824, bias: 0.19700285976367424}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9541053565115637, inter_leg: 1.127283728162846, stance_knee: 0.9880599704286409, swing_knee: 1.0223073554347335, stance_ankle: 1.0050892864091021, swing_ankle: 1.0020626270850466, hip_adduction: 1.0085594206386308}
    pd_gains:
      upper_body: {kp: 36.84624866787872, kd: 1.1096034110306487}
      inter_leg: {kp: 28.009514747404985, kd: 0.2717494142133895}
      stance_knee: {kp: 39.59230858325732, kd: 1.2574621294607082}
      swing_knee: {kp: 2.6657696673232842, kd: 0.08615377545870694}
      stance_ankle: {kp: 34.4234269874645, kd: 0.4376321280825698}
      swing_ankle: {kp: 6.665143167639944, kd: 0.4246789668563991}
      hip_adduction: {kp: 15.604780286877967, kd: 1.1156332230151427}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15211567894292088, phi_a_st: 0.10059767349454989, dphi_b: -0.124128518049639, dphi_k_st: 0.06377960346437411, dphi_k_sw: 0.07874365233048748, dphi_a_st: -0.08413563290639126, bias: -0.22711973750953432}
      inter_leg: {phi_t_st: 0.1449833299351918, phi_il: 0.06968192040041554, phi_k_st: 0.02393716472248578, phi_k_sw: -0.06536016805961209, phi_a_st: -0.004261314833460021, dphi_il: -0.304898151057663, bias: 0.7273469099703325}
      stance_knee: {phi_k_st: -0.12313418674953733, dphi_k_st: 0.05731277869636766, bias: 0.12807084673730487}
      swing_knee: {phi_k_sw: 0.09054232337996795, dphi_k_sw: -0.0539615021228333, bias: -0.08683153308623924}
      stance_ankle: {phi_b: -0.005792043746227567, phi_k_st: -0.05847835025287088, phi_a_st: 0.16162829020454195, phi_a_sw: 0.10979095274539667, dphi_t_st: 0.033813283261379765, dphi_il: 0.06699700969230678, dphi_k_st: -0.13305824732808313, dphi_a_st: -0.010672773539786663, dphi_a_sw: 0.07568818988224406, bias: -0.38576426421917215}
      swing_ankle: {phi_a_sw: -0.04295129997259232, dphi_a_sw: 0.005727036376424555, bias: -0.051463655593748645}
      hip_adduction: {phi_a_st: 0.07092327778528464, dphi_a_st: 0.11155754726091328, phi_roll: 0.017620976946104778, phi_yaw: -0.07950567173200596, phi_add: 0.11152220596422727, dphi_roll: 0.27851395826069153, dphi_yaw: 0.06310463099941847, dphi_add: 0.029027951981110914, bias: 0.16815659440810837}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9658390396132858, inter_leg: 1.1297220701358024, stance_knee: 0.9801953096861663, swing_knee: 1.049600982160248, stance_ankle: 1.019458714795245, swing_ankle: 1.0151927042779616, hip_adduction: 0.9956956758142935}
    pd_gains:
      upper_body: {kp: 36.851083954605265, kd: 1.0890930777858172}
      inter_leg: {kp: 28.02755713729191, kd: 0.27295133817109263}
      stance_knee: {kp: 39.61414305958217, kd: 1.2694346754159354}
      swing_knee: {kp: 2.6835992920736995, kd: 0.0848198543130093}
      stance_ankle: {kp: 34.429946218983815, kd: 0.4159329336225805}
      swing_ankle: {kp: 6.6702827392053345, kd: 0.44500967635291505}
      hip_adduction: {kp: 15.586863183225676, kd: 1.123370515803104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12512775393097864, phi_a_st: 0.08268237611964568, dphi_b: -0.1083710277112312, dphi_k_st: 0.08442289925962458, dphi_k_sw: 0.0877594119927283, dphi_a_st: -0.06444721925234258, bias: -0.22680588437128582}
      inter_leg: {phi_t_st: 0.1429779829811209, phi_il: 0.03505743135247097, phi_k_st: 0.042161263415632075, phi_k_sw: -0.0668021990719681, phi_a_st: 0.03486107909172253, dphi_il: -0.26733272589090346, bias: 0.7177581993637534}
      stance_knee: {phi_k_st: -0.1166651959299436, dphi_k_st: 0.03234860343775889, bias: 0.1232995300671342}
      swing_knee: {phi_k_sw: 0.09393586364657291, dphi_k_sw: -0.0036255407412595564, bias: -0.12033222648893283}
      stance_ankle: {phi_b: -0.007055598507212457, phi_k_st: -0.04420975522971995, phi_a_st: 0.1621378029564394, phi_a_sw: 0.13760485504971962, dphi_t_st: 0.014623749351537603, dphi_il: 0.047696928683988955, dphi_k_st: -0.11944938132144314, dphi_a_st: -0.0015940892162166018, dphi_a_sw: 0.04717449836171859, bias: -0.3954701180156236}
      swing_ankle: {phi_a_sw: -0.10876990360885633, dphi_a_sw: 0.01138586240787154, bias: -0.03924687636304794}
      hip_adduction: {phi_a_st: 0.0611664458881892, dphi_a_st: 0.04946097350197031, phi_roll: -0.026436195766043703, phi_yaw: -0.09211697680730399, phi_add: 0.10176347331560062, dphi_roll: 0.3169918759093981, dphi_yaw: 0.06603879169320584, dphi_add: 0.09369698616021659, bias: 0.1967471130132212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313650679402005, inter_leg: 1.114589282286214, stance_knee: 0.9957977988165082, swing_knee: 1.0422616177728552, stance_ankle: 1.011222380578872, swing_ankle: 0.9752181091702801, hip_adduction: 0.9982164262519846}
    pd_gains:
      upper_body: {kp: 36.82894139339018, kd: 1.0749630673996493}
      inter_leg: {kp: 28.070129377893636, kd: 0.2702122751254606}
      stance_knee: {kp: 39.58766233075405, kd: 1.2641765336393724}
      swing_knee: {kp: 2.6829726449160796, kd: 0.0716974958013861}
      stance_ankle: {kp: 34.402412620264386, kd: 0.47636933036902973}
      swing_ankle: {kp: 6.675025549955561, kd: 0.424744735162574}
      hip_adduction: {kp: 15.593102622340808, kd: 1.05782200424351}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1341895312010936, phi_a_st: 0.08241283565632151, dphi_b: -0.17357460399852495, dphi_k_st: 0.09290797195021222, dphi_k_sw: 0.10279719567611599, dphi_a_st: -0.060380203986205035, bias: -0.22545963381224654}
      inter_leg: {phi_t_st: 0.15061402801973964, phi_il: 0.07517493035952831, phi_k_st: 0.047648183301797986, phi_k_sw: -0.07733405237147353, phi_a_st: 0.033457535304236105, dphi_il: -0.3113646460596734, bias: 0.7274898917341814}
      stance_knee: {phi_k_st: -0.12681508158570276, dphi_k_st: 0.025940090345961744, bias: 0.11058467145563616}
      swing_knee: {phi_k_sw: 0.09377593621770265, dphi_k_sw: -0.07597011251856794, bias: -0.13318492568144596}
      stance_ankle: {phi_b: -0.0031713869024053085, phi_k_st: -0.05530201024731344, phi_a_st: 0.17537025915998758, phi_a_sw: 0.09660556464124836, dphi_t_st: 0.04350726856806492, dphi_il: 0.07645632741512019, dphi_k_st: -0.15933894112524488, dphi_a_st: 0.004393807761183292, dphi_a_sw: 0.07280061031802995, bias: -0.38989503053853236}
      swing_ankle: {phi_a_sw: -0.08412597226725606, dphi_a_sw: 0.04054023255605971, bias: -0.0458024299835921}
      hip_adduction: {phi_a_st: 0.08778563100424598, dphi_a_st: 0.11870520456197732, phi_roll: -0.0046910813045088285, phi_yaw: -0.08703513380676045, phi_add: 0.10651848546653811, dphi_roll: 0.31371083444272463, dphi_yaw: 0.06581050642435199, dphi_add: 0.0654597628330703, bias: 0.19220040031224314}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.954427175560004, inter_leg: 1.1284288773907876, stance_knee: 1.0296906066263116, swing_knee: 1.0415329573858099, stance_ankle: 1.0239909358145745, swing_ankle: 0.9647593211345312, hip_adduction: 1.0096625999123212}
    pd_gains:
      upper_body: {kp: 36.86304702199772, kd: 1.067442622048868}
      inter_leg: {kp: 28.0751722286364, kd: 0.2506393115086528}
      stance_knee: {kp: 39.595632988599625, kd: 1.2632909207289236}
      swing_knee: {kp: 2.695458386358795, kd: 0.046222580076717056}
      stance_ankle: {kp: 34.370316832585836, kd: 0.4679239998881757}
      swing_ankle: {kp: 6.684919821974304, kd: 0.44079274103410165}
      hip_adduction: {kp: 15.570465893487198, kd: 1.02964014850446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11829153877353031, phi_a_st: 0.08066247373041982, dphi_b: -0.14852694035871847, dphi_k_st: 0.04965165357593859, dphi_k_sw: 0.07074994068784692, dphi_a_st: -0.06790401671633677, bias: -0.23351419381934102}
      inter_leg: {phi_t_st: 0.15459434915502576, phi_il: 0.06338510207883656, phi_k_st: 0.04057489390566035, phi_k_sw: -0.0755136358135048, phi_a_st: 0.041343127891620486, dphi_il: -0.28337130557537915, bias: 0.7239170905932937}
      stance_knee: {phi_k_st: -0.11993431911902536, dphi_k_st: 0.020196690573476145, bias: 0.12433241150509791}
      swing_knee: {phi_k_sw: 0.08076627164783623, dphi_k_sw: -0.06636448218178687, bias: -0.11719344839365366}
      stance_ankle: {phi_b: 0.0013019664268410563, phi_k_st: -0.03715013454315474, phi_a_st: 0.1715702613003555, phi_a_sw: 0.12708463763356218, dphi_t_st: 0.054091686426092786, dphi_il: 0.06813853214701211, dphi_k_st: -0.16624588190093936, dphi_a_st: -0.009128977888083176, dphi_a_sw: 0.0481001052616011, bias: -0.40138027490505856}
      swing_ankle: {phi_a_sw: -0.0503817898027595, dphi_a_sw: 0.08722992949320649, bias: -0.028864236982385733}
      hip_adduction: {phi_a_st: 0.10525527092780151, dphi_a_st: 0.12029212631002635, phi_roll: 0.0026059068964485797, phi_yaw: -0.08592101513219068, phi_add: 0.0835996749651338, dphi_roll: 0.315559509503407, dphi_yaw: 0.040477366964950634, dphi_add: 0.079291774876352, bias: 0.18100233059764614}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332224256476807, inter_leg: 1.1250009331925834, stance_knee: 1.0364662747114997, swing_knee: 1.0339502558302904, stance_ankle: 1.0082563208032773, swing_ankle: 1.0046584594033139, hip_adduction: 1.0016743381075277}
    pd_gains:
      upper_body: {kp: 36.863641478204066, kd: 1.0777042705855964}
      inter_leg: {kp: 28.075355197111033, kd: 0.26353462487731394}
      stance_knee: {kp: 39.584314590796346, kd: 1.229414484321368}
      swing_knee: {kp: 2.6818046444074417, kd: 0.03703733417442153}
      stance_ankle: {kp: 34.47552269465868, kd: 0.4526988203875956}
      swing_ankle: {kp: 6.6633553727698285, kd: 0.41702296818894424}
      hip_adduction: {kp: 15.569500078632668, kd: 1.0329744026406622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1264580185783005, phi_a_st: 0.06930478199425835, dphi_b: -0.13965499501489317, dphi_k_st: 0.09303498818069593, dphi_k_sw: 0.08774902074332601, dphi_a_st: -0.08927145050290711, bias: -0.2308811112457856}
      inter_leg: {phi_t_st: 0.1667424576979061, phi_il: 0.06677460485345575, phi_k_st: 0.02142521465695562, phi_k_sw: -0.09221881576837744, phi_a_st: 0.020266263661567963, dphi_il: -0.29448963133445705, bias: 0.7212902411243162}
      stance_knee: {phi_k_st: -0.1099777119640978, dphi_k_st: 0.027866412385741744, bias: 0.10557121669973242}
      swing_knee: {phi_k_sw: 0.08712730258877975, dphi_k_sw: -0.0616783102269643, bias: -0.09552116207992889}
      stance_ankle: {phi_b: -0.006415488204483137, phi_k_st: -0.0554062895986911, phi_a_st: 0.16413573934110529, phi_a_sw: 0.11991913264789392, dphi_t_st: 0.05903380353699905, dphi_il: 0.0744767770079254, dphi_k_st: -0.14186620683236317, dphi_a_st: -0.015509539631620299, dphi_a_sw: 0.05221945322222712, bias: -0.40544121974375313}
      swing_ankle: {phi_a_sw: -0.04018500831118799, dphi_a_sw: 0.0017922303886567905, bias: -0.04178090428431592}
      hip_adduction: {phi_a_st: 0.11290815903776516, dphi_a_st: 0.12903210325770548, phi_roll: -0.005100866486977357, phi_yaw: -0.09453730742553672, phi_add: 0.1157988015114618, dphi_roll: 0.2518130234456765, dphi_yaw: 0.06263949102084593, dphi_add: 0.08662676180799142, bias: 0.18674835309994378}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463996092878743, inter_leg: 1.1280889136891767, stance_knee: 0.9871042375910464, swing_knee: 1.0672046548272005, stance_ankle: 1.0109102958939542, swing_ankle: 0.9779744337794153, hip_adduction: 0.9929186523465984}
    pd_gains:
      upper_body: {kp: 36.85491952853846, kd: 1.0741861225758296}
      inter_leg: {kp: 28.00222593114826, kd: 0.2620170023797791}
      stance_knee: {kp: 39.59727997788337, kd: 1.2669016665855384}
      swing_knee: {kp: 2.6812341136853304, kd: 0.0832397265802795}
      stance_ankle: {kp: 34.45401509393015, kd: 0.4363866710256428}
      swing_ankle: {kp: 6.667407910941843, kd: 0.43033724479735097}
      hip_adduction: {kp: 15.577628367657294, kd: 1.0795510024082196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14466220165509258, phi_a_st: 0.10043840022107224, dphi_b: -0.13756804904182718, dphi_k_st: 0.06098060584187613, dphi_k_sw: 0.07424923278620647, dphi_a_st: -0.03426437755288104, bias: -0.2304753449658653}
      inter_leg: {phi_t_st: 0.1381875149611035, phi_il: 0.0603908808363778, phi_k_st: 0.030131805905067643, phi_k_sw: -0.04768549818860884, phi_a_st: 0.05261400070041352, dphi_il: -0.27462150901631566, bias: 0.7164266153350459}
      stance_knee: {phi_k_st: -0.09616736922687298, dphi_k_st: 0.07083178964387654, bias: 0.1158327206700391}
      swing_knee: {phi_k_sw: 0.09262627529591802, dphi_k_sw: -0.05464077680505658, bias: -0.08841192385246537}
      stance_ankle: {phi_b: 0.004214655832470753, phi_k_st: -0.0634124799110479, phi_a_st: 0.16106221406477506, phi_a_sw: 0.11165174282542004, dphi_t_st: 0.051071350017260334, dphi_il: 0.06205537200863847, dphi_k_st: -0.12182698249601533, dphi_a_st: 0.003983656495537379, dphi_a_sw: 0.055983654771889706, bias: -0.40491422569482455}
      swing_ankle: {phi_a_sw: -0.11650235024510146, dphi_a_sw: 0.03259911131438526, bias: -0.022508893021071657}
      hip_adduction: {phi_a_st: 0.06897193743611679, dphi_a_st: 0.035180616812257114, phi_roll: -0.013311196659941371, phi_yaw: -0.08130974438205801, phi_add: 0.0716741104222592, dphi_roll: 0.26919126378028696, dphi_yaw: 0.09155620943555845, dphi_add: 0.06222299030923616, bias: 0.1900219458356739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231379381957908, inter_leg: 1.1378620267630766, stance_knee: 0.9971268034091799, swing_knee: 1.0230220586104957, stance_ankle: 1.0148972859972356, swing_ankle: 0.990625059725674, hip_adduction: 1.0108853904366735}
    pd_gains:
      upper_body: {kp: 36.84981889818493, kd: 1.080988900252414}
      inter_leg: {kp: 28.024022777380832, kd: 0.26243991389487853}
      stance_knee: {kp: 39.5997387903588, kd: 1.2582315113276112}
      swing_knee: {kp: 2.658332897891978, kd: 0.08127553962883166}
      stance_ankle: {kp: 34.3750059738448, kd: 0.43682264563630685}
      swing_ankle: {kp: 6.6649399279172625, kd: 0.4354906322562724}
      hip_adduction: {kp: 15.562376874365583, kd: 1.0824627769807589}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15077848211774136, phi_a_st: 0.09788655255231031, dphi_b: -0.1400494436493173, dphi_k_st: 0.08555030965576432, dphi_k_sw: 0.10672030383839076, dphi_a_st: -0.06275060168603484, bias: -0.23381380428221205}
      inter_leg: {phi_t_st: 0.1556411220936486, phi_il: 0.08577722441763685, phi_k_st: 0.036418701286776885, phi_k_sw: -0.07437972056624916, phi_a_st: 0.04570818379934965, dphi_il: -0.30605451632270697, bias: 0.7286313794599186}
      stance_knee: {phi_k_st: -0.091427673700787, dphi_k_st: 0.07843763012767686, bias: 0.09145845177601601}
      swing_knee: {phi_k_sw: 0.1051958202190053, dphi_k_sw: -0.057391316458219314, bias: -0.13764205303748867}
      stance_ankle: {phi_b: -0.011891396472058901, phi_k_st: -0.06325496976904524, phi_a_st: 0.18135789378592404, phi_a_sw: 0.14028095318591333, dphi_t_st: 0.04765037016535133, dphi_il: 0.0727497265007042, dphi_k_st: -0.11467560991734313, dphi_a_st: -0.016534425593923343, dphi_a_sw: 0.06180544359361019, bias: -0.39361851133922043}
      swing_ankle: {phi_a_sw: -0.10440607944621817, dphi_a_sw: 0.08569886658506984, bias: -0.020754196689602024}
      hip_adduction: {phi_a_st: 0.08395289876235539, dphi_a_st: 0.10978296695669658, phi_roll: -0.006335947809441952, phi_yaw: -0.0775558486811466, phi_add: 0.08122186485988638, dphi_roll: 0.2792601892232005, dphi_yaw: 0.06104003750663971, dphi_add: 0.050903103609001514, bias: 0.1556869397676576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9328228677885373, inter_leg: 1.1332100972891177, stance_knee: 1.02996932653534, swing_knee: 1.0294530883140707, stance_ankle: 1.0211496179630655, swing_ankle: 0.9995426249584922, hip_adduction: 0.9986848685403673}
    pd_gains:
      upper_body: {kp: 36.861409345101244, kd: 1.0775434015222294}
      inter_leg: {kp: 28.07247238129042, kd: 0.2504458472685312}
      stance_knee: {kp: 39.591633918250366, kd: 1.2363197649114366}
      swing_knee: {kp: 2.671674999477871, kd: 0.03826425532284369}
      stance_ankle: {kp: 34.470937504648624, kd: 0.4517228985960282}
      swing_ankle: {kp: 6.665045084285507, kd: 0.40544041833358907}
      hip_adduction: {kp: 15.57221309658538, kd: 1.0363635772538955}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1259784828599541, phi_a_st: 0.08434281938166256, dphi_b: -0.14188101650864315, dphi_k_st: 0.0893118593767704, dphi_k_sw: 0.09838824798496601, dphi_a_st: -0.08582989607711292, bias: -0.22808848866501577}
      inter_leg: {phi_t_st: 0.16292449040121634, phi_il: 0.08276207152959093, phi_k_st: 0.026784581019468064, phi_k_sw: -0.0755437974820725, phi_a_st: 0.02742138360894331, dphi_il: -0.29254327823378806, bias: 0.7161652370157371}
      stance_knee: {phi_k_st: -0.10207242857316233, dphi_k_st: 0.02952664648733895, bias: 0.11729521449948217}
      swing_knee: {phi_k_sw: 0.08279495103159043, dphi_k_sw: -0.04284375981927736, bias: -0.0850020704741206}
      stance_ankle: {phi_b: -0.009289251327439638, phi_k_st: -0.057110398873070366, phi_a_st: 0.15702253499294858, phi_a_sw: 0.11382010142851229, dphi_t_st: 0.05308158055369752, dphi_il: 0.07589484450614752, dphi_k_st: -0.13751510031239267, dphi_a_st: -0.011416037684342527, dphi_a_sw: 0.048848760766932016, bias: -0.40598010171202253}
      swing_ankle: {phi_a_sw: -0.04391738624638786, dphi_a_sw: 0.007020126716565592, bias: -0.049562132930962004}
      hip_adduction: {phi_a_st: 0.11144148499310413, dphi_a_st: 0.12663446879205925, phi_roll: 2.3760660455503712e-05, phi_yaw: -0.09248544840777928, phi_add: 0.11401277668689341, dphi_roll: 0.2665929371480881, dphi_yaw: 0.0645362963514922, dphi_add: 0.07807965412209658, bias: 0.19397575064177025}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917647577022194, inter_leg: 1.1378842767503736, stance_knee: 0.99472312110447, swing_knee: 1.0853043197997887, stance_ankle: 1.0158773417229823, swing_ankle: 1.0076262259812057, hip_adduction: 1.0025634905900418}
    pd_gains:
      upper_body: {kp: 36.86117339482462, kd: 1.0770039660343482}
      inter_leg: {kp: 28.058688079751864, kd: 0.2544436430062945}
      stance_knee: {kp: 39.58860266748621, kd: 1.2641634465505498}
      swing_knee: {kp: 2.6945459154876388, kd: 0.0582019283732846}
      stance_ankle: {kp: 34.3815608159188, kd: 0.4410909531423117}
      swing_ankle: {kp: 6.661823836152211, kd: 0.4270982926557495}
      hip_adduction: {kp: 15.579801153860343, kd: 1.0970003074116776}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14670497855984854, phi_a_st: 0.08038864601345933, dphi_b: -0.14630508741606968, dphi_k_st: 0.04890288120652287, dphi_k_sw: 0.10903943445730963, dphi_a_st: -0.10555728703172608, bias: -0.2195657054240409}
      inter_leg: {phi_t_st: 0.15529590002005866, phi_il: 0.057792193518330794, phi_k_st: 0.02998580109149096, phi_k_sw: -0.06812604691414312, phi_a_st: 0.002564299152275455, dphi_il: -0.25764000129822906, bias: 0.730389256909419}
      stance_knee: {phi_k_st: -0.09824571130253769, dphi_k_st: 0.03563722932259695, bias: 0.12252342113670321}
      swing_knee: {phi_k_sw: 0.06452727443258166, dphi_k_sw: -0.05462764002771915, bias: -0.14532216254876815}
      stance_ankle: {phi_b: -0.023518064494852095, phi_k_st: -0.04928630639687398, phi_a_st: 0.16727548325669855, phi_a_sw: 0.11887522387102803, dphi_t_st: 0.04463814567837129, dphi_il: 0.07010997395136251, dphi_k_st: -0.14875035810991474, dphi_a_st: -0.003232828532496511, dphi_a_sw: 0.04761935985128907, bias: -0.403421783385196}
      swing_ankle: {phi_a_sw: -0.09078244486448256, dphi_a_sw: 0.022525019253676264, bias: -0.029484586977420308}
      hip_adduction: {phi_a_st: 0.019285105051738433, dphi_a_st: 0.04600409985505331, phi_roll: 0.00849536170692107, phi_yaw: -0.07745795701322522, phi_add: 0.07710526953831745, dphi_roll: 0.28138681109156216, dphi_yaw: 0.08215427434769222, dphi_add: 0.07138216846563136, bias: 0.20043033090789156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93208213174489, inter_leg: 1.1537762126670186, stance_knee: 0.9857245785738117, swing_knee: 1.0445011595579712, stance_ankle: 0.9997808738209534, swing_ankle: 0.9812040607173743, hip_adduction: 0.9951491738265021}
    pd_gains:
      upper_body: {kp: 36.82402042616446, kd: 1.1099470993059712}
      inter_leg: {kp: 28.071772675774202, kd: 0.22582633508567684}
      stance_knee: {kp: 39.58769429388996, kd: 1.2551169951508707}
      swing_knee: {kp: 2.714241948440927, kd: 0.06843706198631871}
      stance_ankle: {kp: 34.38437661773236, kd: 0.47490322494281084}
      swing_ankle: {kp: 6.67903987411082, kd: 0.4147415285703731}
      hip_adduction: {kp: 15.579834282403388, kd: 1.0601142326724726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13385914943630012, phi_a_st: 0.0683503151264609, dphi_b: -0.14344058428053832, dphi_k_st: 0.07685476765931643, dphi_k_sw: 0.11180507112187883, dphi_a_st: -0.035321169662024525, bias: -0.21213654793550604}
      inter_leg: {phi_t_st: 0.15774862237116968, phi_il: 0.07852674232727684, phi_k_st: 0.036030599905974584, phi_k_sw: -0.0393263902475079, phi_a_st: 0.030196276415254426, dphi_il: -0.28530653372804726, bias: 0.7062553872829034}
      stance_knee: {phi_k_st: -0.13271633763989785, dphi_k_st: 0.035843185052646685, bias: 0.11202164942823703}
      swing_knee: {phi_k_sw: 0.07374112496912397, dphi_k_sw: -0.07995850106456369, bias: -0.11715789004399386}
      stance_ankle: {phi_b: -0.008924839985598426, phi_k_st: -0.046015714753721466, phi_a_st: 0.1740784194010744, phi_a_sw: 0.11571842109730097, dphi_t_st: 0.01898269254293955, dphi_il: 0.051298136166587516, dphi_k_st: -0.1602813466272429, dphi_a_st: 0.009546753756643472, dphi_a_sw: 0.049554773514422695, bias: -0.41422725780368125}
      swing_ankle: {phi_a_sw: -0.08271536682906337, dphi_a_sw: 0.04922740305528528, bias: -0.03601411886013077}
      hip_adduction: {phi_a_st: 0.08996851607665482, dphi_a_st: 0.0466333856185201, phi_roll: -0.0012657301207377987, phi_yaw: -0.10168157797115636, phi_add: 0.13509046840655026, dphi_roll: 0.3148187545272607, dphi_yaw: 0.05896139086433422, dphi_add: 0.06402863341192264, bias: 0.19736135810706912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561701526530539, inter_leg: 1.1478033025258598, stance_knee: 1.0312930369567421, swing_knee: 1.0303379947456617, stance_ankle: 0.962766750586621, swing_ankle: 0.9805957217047848, hip_adduction: 0.9866753399122501}
    pd_gains:
      upper_body: {kp: 36.862401717994636, kd: 1.0849234687556963}
      inter_leg: {kp: 28.011224426765263, kd: 0.23771016312074114}
      stance_knee: {kp: 39.585056241156565, kd: 1.2739775845280068}
      swing_knee: {kp: 2.6987141193315485, kd: 0.05546766914487901}
      stance_ankle: {kp: 34.40515321028385, kd: 0.42144538094132505}
      swing_ankle: {kp: 6.684803680566606, kd: 0.41888878247506944}
      hip_adduction: {kp: 15.605571085284835, kd: 1.1187797533346495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1366648318557444, phi_a_st: 0.0699573860044795, dphi_b: -0.16219715149441363, dphi_k_st: 0.06151973799793628, dphi_k_sw: 0.10345758724900365, dphi_a_st: -0.06850238698515593, bias: -0.22744890470995757}
      inter_leg: {phi_t_st: 0.15140208073870803, phi_il: 0.04298783461903763, phi_k_st: 0.04671904332455578, phi_k_sw: -0.08520468578503783, phi_a_st: 0.04536377683101466, dphi_il: -0.28734937219254403, bias: 0.7288108893106882}
      stance_knee: {phi_k_st: -0.11999626817067366, dphi_k_st: 0.032592427281522375, bias: 0.12350811833177709}
      swing_knee: {phi_k_sw: 0.08284947768862017, dphi_k_sw: -0.045140761302037986, bias: -0.09123738969386629}
      stance_ankle: {phi_b: -0.0037748084514422414, phi_k_st: -0.06036798032445096, phi_a_st: 0.16426747974661698, phi_a_sw: 0.11665942820934151, dphi_t_st: 0.05607619643170237, dphi_il: 0.06435724517743359, dphi_k_st: -0.14337612175818956, dphi_a_st: 0.0006862956914642326, dphi_a_sw: 0.05663748708769771, bias: -0.3935907000212529}
      swing_ankle: {phi_a_sw: -0.049782976265624605, dphi_a_sw: 0.007904882553957437, bias: -0.03879372525896523}
      hip_adduction: {phi_a_st: 0.1046386354489656, dphi_a_st: 0.12723287687089355, phi_roll: -0.010460383847083452, phi_yaw: -0.09345541680180837, phi_add: 0.10607678317349564, dphi_roll: 0.32599344353426213, dphi_yaw: 0.06302140828974415, dphi_add: 0.0720381266770196, bias: 0.16475854647654137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.953688821204025, inter_leg: 1.138616997724357, stance_knee: 0.9879047179067922, swing_knee: 1.0372165449024076, stance_ankle: 1.0149222635747783, swing_ankle: 0.972982128394647, hip_adduction: 0.9890244769994369}
    pd_gains:
      upper_body: {kp: 36.8565702351015, kd: 1.1160838024506028}
      inter_leg: {kp: 27.99510005496659, kd: 0.26889594818792917}
      stance_knee: {kp: 39.59118571914454, kd: 1.2557277600792092}
      swing_knee: {kp: 2.686726763474224, kd: 0.08291040742137738}
      stance_ankle: {kp: 34.457787026280215, kd: 0.43441958516657275}
      swing_ankle: {kp: 6.676654851790598, kd: 0.43918181893344466}
      hip_adduction: {kp: 15.581463214251162, kd: 1.0567385923426345}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.143629512757379, phi_a_st: 0.07121804238948044, dphi_b: -0.14472070013741387, dphi_k_st: 0.07655858452584834, dphi_k_sw: 0.07498170871523041, dphi_a_st: -0.03586516323119326, bias: -0.23589816155740265}
      inter_leg: {phi_t_st: 0.14060850596211624, phi_il: 0.04275417060820672, phi_k_st: 0.014806526383653821, phi_k_sw: -0.06161944895670536, phi_a_st: 0.030075239985621626, dphi_il: -0.29035995196852354, bias: 0.7066393752130692}
      stance_knee: {phi_k_st: -0.1322071423880828, dphi_k_st: 0.03809667388243066, bias: 0.12161409763346082}
      swing_knee: {phi_k_sw: 0.06926190992139279, dphi_k_sw: -0.08213079728555958, bias: -0.0911689316555443}
      stance_ankle: {phi_b: -0.0124631933192307, phi_k_st: -0.05947504727060254, phi_a_st: 0.17107261249388278, phi_a_sw: 0.10853367407081169, dphi_t_st: 0.049467613450657345, dphi_il: 0.057440744252739935, dphi_k_st: -0.16017570664547512, dphi_a_st: 0.006011148206268498, dphi_a_sw: 0.06257072550562587, bias: -0.40429109551281717}
      swing_ankle: {phi_a_sw: -0.12059742470678632, dphi_a_sw: 0.03707807610685743, bias: -0.04218480738049041}
      hip_adduction: {phi_a_st: 0.07965629312855586, dphi_a_st: 0.050113893517253046, phi_roll: -0.015776049252929816, phi_yaw: -0.10743174407241005, phi_add: 0.1052456744810868, dphi_roll: 0.3185303906591091, dphi_yaw: 0.06902730255072342, dphi_add: 0.08650775390053299, bias: 0.20142263321890036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9322324260197075, inter_leg: 1.1139212855178249, stance_knee: 1.0246118446551746, swing_knee: 1.0320005883284238, stance_ankle: 1.0076825818751334, swing_ankle: 0.99815191726228, hip_adduction: 0.9853792561489103}
    pd_gains:
      upper_body: {kp: 36.865010657380054, kd: 1.0757881231634743}
      inter_leg: {kp: 28.074859224646683, kd: 0.23909558967398353}
      stance_knee: {kp: 39.589227327512546, kd: 1.2391359946906602}
      swing_knee: {kp: 2.676534640433023, kd: 0.04745042434677215}
      stance_ankle: {kp: 34.47091290456478, kd: 0.4491617478850096}
      swing_ankle: {kp: 6.672067711009829, kd: 0.4218093636555111}
      hip_adduction: {kp: 15.597368523224231, kd: 1.0344484718492117}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1462041585575633, phi_a_st: 0.07771027775517834, dphi_b: -0.17199765530233657, dphi_k_st: 0.07364002791066888, dphi_k_sw: 0.08522968233306287, dphi_a_st: -0.042424698982066175, bias: -0.22793184508114148}
      inter_leg: {phi_t_st: 0.15703223975173133, phi_il: 0.0669136685360513, phi_k_st: 0.03568543909364284, phi_k_sw: -0.0722201686692737, phi_a_st: 0.01275675923885842, dphi_il: -0.29135764747679577, bias: 0.7172385144990002}
      stance_knee: {phi_k_st: -0.1104611096324931, dphi_k_st: 0.039343932499792934, bias: 0.10944694902772438}
      swing_knee: {phi_k_sw: 0.0757021668072282, dphi_k_sw: -0.07167520001708359, bias: -0.08376137268005084}
      stance_ankle: {phi_b: -0.014349751315512586, phi_k_st: -0.05203375162690371, phi_a_st: 0.17729141288556055, phi_a_sw: 0.10629393027560015, dphi_t_st: 0.04712288110798189, dphi_il: 0.07364927055062073, dphi_k_st: -0.1637186993228663, dphi_a_st: -0.01544959686645911, dphi_a_sw: 0.05503687495734669, bias: -0.39135973209444513}
      swing_ankle: {phi_a_sw: -0.0455837579128825, dphi_a_sw: 0.01282614443843785, bias: -0.03921131840552387}
      hip_adduction: {phi_a_st: 0.0819381800266258, dphi_a_st: 0.13619272698575824, phi_roll: 0.00165346707771869, phi_yaw: -0.08901716895121063, phi_add: 0.1150040932325295, dphi_roll: 0.24935789766291186, dphi_yaw: 0.06523805530642784, dphi_add: 0.053864013730131124, bias: 0.1837418319559588}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311395694019391, inter_leg: 1.1160987615766589, stance_knee: 1.0289377425227286, swing_knee: 1.0494549305621803, stance_ankle: 1.0173342903092473, swing_ankle: 0.9867292820337518, hip_adduction: 1.0009602242425444}
    pd_gains:
      upper_body: {kp: 36.82790322031533, kd: 1.0843933159265056}
      inter_leg: {kp: 28.07100769745634, kd: 0.22366762925753716}
      stance_knee: {kp: 39.59027170303153, kd: 1.2624355082241703}
      swing_knee: {kp: 2.6821052658155695, kd: 0.04740687525149976}
      stance_ankle: {kp: 34.38388634766853, kd: 0.4326690056226429}
      swing_ankle: {kp: 6.685723080083506, kd: 0.41532936638662754}
      hip_adduction: {kp: 15.576599297048148, kd: 1.0572189419217235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13466907111956672, phi_a_st: 0.06300210595112318, dphi_b: -0.14602844916145766, dphi_k_st: 0.09115093830051532, dphi_k_sw: 0.10447913593068202, dphi_a_st: -0.0647189348839891, bias: -0.23478247762283624}
      inter_leg: {phi_t_st: 0.1549863623094051, phi_il: 0.06718622989273641, phi_k_st: 0.023468869718058758, phi_k_sw: -0.0760147986080765, phi_a_st: 0.020536139451401356, dphi_il: -0.28913181251581466, bias: 0.7055802215902446}
      stance_knee: {phi_k_st: -0.13638338470131675, dphi_k_st: 0.04144039119602597, bias: 0.116321755083462}
      swing_knee: {phi_k_sw: 0.06839230174804066, dphi_k_sw: -0.040714324804179455, bias: -0.09845389428580999}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.04392432824398075, phi_a_st: 0.1800947472771704, phi_a_sw: 0.12045717330399106, dphi_t_st: 0.040654427939287946, dphi_il: 0.05373835498078245, dphi_k_st: -0.16477955553542772, dphi_a_st: 0.007909555355041623, dphi_a_sw: 0.05063173606668857, bias: -0.40929465756782774}
      swing_ankle: {phi_a_sw: -0.04998635156991314, dphi_a_sw: 0.03716278981396697, bias: -0.02847310528028734}
      hip_adduction: {phi_a_st: 0.0598153729390304, dphi_a_st: 0.04660381755442207, phi_roll: -0.0026869330775009027, phi_yaw: -0.08988418038636105, phi_add: 0.09854458972001699, dphi_roll: 0.3174858952785763, dphi_yaw: 0.06502207617378686, dphi_add: 0.06098860420632004, bias: 0.19649026469855357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9047611070691142, inter_leg: 1.1183436508630848, stance_knee: 1.0073101631170271, swing_knee: 1.0559895891554458, stance_ankle: 1.004356689019112, swing_ankle: 0.9896192814499732, hip_adduction: 1.0195733500064532}
    pd_gains:
      upper_body: {kp: 36.85575769414348, kd: 1.0603726209462707}
      inter_leg: {kp: 28.060317374464724, kd: 0.23240536256813046}
      stance_knee: {kp: 39.594607909133444, kd: 1.2764794112009228}
      swing_knee: {kp: 2.656435498003553, kd: 0.047467269499893494}
      stance_ankle: {kp: 34.45770212210337, kd: 0.4344243106999916}
      swing_ankle: {kp: 6.670052052274155, kd: 0.4248914357204275}
      hip_adduction: {kp: 15.58311561744864, kd: 1.070624384164972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13445532452290432, phi_a_st: 0.12069283431202267, dphi_b: -0.14146217365927855, dphi_k_st: 0.0686196178783929, dphi_k_sw: 0.11417948551632762, dphi_a_st: -0.06501150975311679, bias: -0.23375242633242355}
      inter_leg: {phi_t_st: 0.13213968265484036, phi_il: 0.07074510218218728, phi_k_st: 0.03179195442338903, phi_k_sw: -0.07566099767496219, phi_a_st: 0.06751600042261754, dphi_il: -0.28655762330722234, bias: 0.7106878417552275}
      stance_knee: {phi_k_st: -0.10683786819267566, dphi_k_st: 0.03928235828659063, bias: 0.08455758644239986}
      swing_knee: {phi_k_sw: 0.09438528344157064, dphi_k_sw: -0.03353528438390931, bias: -0.15448471841739242}
      stance_ankle: {phi_b: -0.02078956653328127, phi_k_st: -0.05555740486099108, phi_a_st: 0.15750259093823304, phi_a_sw: 0.12797737967339382, dphi_t_st: 0.04248808311152509, dphi_il: 0.05711521774048546, dphi_k_st: -0.16673434452611224, dphi_a_st: -0.011049205476167931, dphi_a_sw: 0.030675735133622158, bias: -0.39884484053684455}
      swing_ankle: {phi_a_sw: -0.11301447730188395, dphi_a_sw: 0.0758216989144954, bias: -0.024712916584258726}
      hip_adduction: {phi_a_st: 0.06636445736333668, dphi_a_st: 0.030034526617694107, phi_roll: -0.012121601905884637, phi_yaw: -0.07083121276687195, phi_add: 0.10141313675234301, dphi_roll: 0.2676012619721974, dphi_yaw: 0.07639799634344298, dphi_add: 0.07592434576515884, bias: 0.1729354235763883}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358530669851055, inter_leg: 1.1506391595940562, stance_knee: 0.9893872449004458, swing_knee: 1.049682346334169, stance_ankle: 0.9932572654375313, swing_ankle: 0.9858421723592938, hip_adduction: 1.0056105247866443}
    pd_gains:
      upper_body: {kp: 36.831989074050604, kd: 1.1138887417614984}
      inter_leg: {kp: 28.071159475631912, kd: 0.22907828637765587}
      stance_knee: {kp: 39.59108582130665, kd: 1.255113607782189}
      swing_knee: {kp: 2.706754010941868, kd: 0.05670547252844026}
      stance_ankle: {kp: 34.38685321409604, kd: 0.46993101041717655}
      swing_ankle: {kp: 6.669933044652329, kd: 0.41825723916514407}
      hip_adduction: {kp: 15.568701944079033, kd: 1.0564387315712178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13699815297012513, phi_a_st: 0.07123206700797226, dphi_b: -0.15309124153996378, dphi_k_st: 0.07314502740717317, dphi_k_sw: 0.10609771184996993, dphi_a_st: -0.026484966100645192, bias: -0.21883692434967553}
      inter_leg: {phi_t_st: 0.14894332498024196, phi_il: 0.07774111514114902, phi_k_st: 0.02340432563917861, phi_k_sw: -0.05437218221729512, phi_a_st: 0.008904822372489492, dphi_il: -0.2839992054727756, bias: 0.7087842661579016}
      stance_knee: {phi_k_st: -0.14288997169857637, dphi_k_st: 0.0494790297971455, bias: 0.11017895731071749}
      swing_knee: {phi_k_sw: 0.07116109092666673, dphi_k_sw: -0.07618582763958395, bias: -0.1213662644374647}
      stance_ankle: {phi_b: -0.007662962603725768, phi_k_st: -0.0496829446357174, phi_a_st: 0.17550575289607337, phi_a_sw: 0.1278558348211499, dphi_t_st: 0.026530663321570058, dphi_il: 0.056366487297019, dphi_k_st: -0.1633670974685775, dphi_a_st: 0.01215569221386354, dphi_a_sw: 0.0438505455557127, bias: -0.40857982217468264}
      swing_ankle: {phi_a_sw: -0.08808606863081937, dphi_a_sw: 0.04209861274576093, bias: -0.03467890900876354}
      hip_adduction: {phi_a_st: 0.08349674807789471, dphi_a_st: 0.03974704540621637, phi_roll: -0.004596158258881486, phi_yaw: -0.10712105077328461, phi_add: 0.12772238185189666, dphi_roll: 0.31591763410017554, dphi_yaw: 0.06061568614203074, dphi_add: 0.06557063902344062, bias: 0.20395392881351487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204191836088645, inter_leg: 1.1040450647786322, stance_knee: 0.9783340841847114, swing_knee: 1.0495579513775943, stance_ankle: 1.0139991564946922, swing_ankle: 0.9908285382436793, hip_adduction: 0.9990313156953045}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.081091375830899}
      inter_leg: {kp: 27.998827151875933, kd: 0.27124573306861405}
      stance_knee: {kp: 39.58369625885298, kd: 1.2768654804467}
      swing_knee: {kp: 2.6647292339615714, kd: 0.06016576887016613}
      stance_ankle: {kp: 34.43866318442176, kd: 0.4339231977785264}
      swing_ankle: {kp: 6.669865202566632, kd: 0.42719759830646825}
      hip_adduction: {kp: 15.593648252045131, kd: 1.0829493395256675}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12156124020987587, phi_a_st: 0.07026191055828626, dphi_b: -0.13195849170087015, dphi_k_st: 0.0860713111400406, dphi_k_sw: 0.08974737303122966, dphi_a_st: -0.09278024938599613, bias: -0.24059568027614325}
      inter_leg: {phi_t_st: 0.15458719938218213, phi_il: 0.04175465787894, phi_k_st: 0.033030985549239174, phi_k_sw: -0.07970681915749746, phi_a_st: 0.05090263528508951, dphi_il: -0.2975506201227805, bias: 0.73546329341297}
      stance_knee: {phi_k_st: -0.11590066829116907, dphi_k_st: 0.030012749046268893, bias: 0.1081116267415384}
      swing_knee: {phi_k_sw: 0.08697695703873011, dphi_k_sw: -0.056153344160437504, bias: -0.08645170517754598}
      stance_ankle: {phi_b: 0.001090905278863112, phi_k_st: -0.04338646269666199, phi_a_st: 0.1673304572847611, phi_a_sw: 0.11396761624658701, dphi_t_st: 0.026118548196554157, dphi_il: 0.07382158976989932, dphi_k_st: -0.14433411962983736, dphi_a_st: -0.01607372392901562, dphi_a_sw: 0.057514135935625404, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.11718688263194295, dphi_a_sw: 0.03209096995177757, bias: -0.031462687026638445}
      hip_adduction: {phi_a_st: 0.07804304468584126, dphi_a_st: 0.06209761245931186, phi_roll: -0.013779444498989026, phi_yaw: -0.08578590752324902, phi_add: 0.11316986787357038, dphi_roll: 0.2958203838870334, dphi_yaw: 0.08296335752365822, dphi_add: 0.06285067385056003, bias: 0.1890077695423222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9587847913480289, inter_leg: 1.1378983670365104, stance_knee: 0.980420607505384, swing_knee: 1.0304094619698763, stance_ankle: 0.9634460859238436, swing_ankle: 0.9780727851236272, hip_adduction: 0.9827764063154232}
    pd_gains:
      upper_body: {kp: 36.86092524918837, kd: 1.0854581600424345}
      inter_leg: {kp: 28.01110114006842, kd: 0.23263928567109554}
      stance_knee: {kp: 39.58138240989738, kd: 1.270439244145347}
      swing_knee: {kp: 2.6820212825083036, kd: 0.05502082498225761}
      stance_ankle: {kp: 34.43419545382055, kd: 0.4371981633234051}
      swing_ankle: {kp: 6.7006021504777875, kd: 0.41981240690425803}
      hip_adduction: {kp: 15.5981512122923, kd: 1.1279920328531963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13661795860709053, phi_a_st: 0.07311583946449204, dphi_b: -0.1617619060635439, dphi_k_st: 0.09458462811357446, dphi_k_sw: 0.0868963035240089, dphi_a_st: -0.05283397255554192, bias: -0.2208834548190511}
      inter_leg: {phi_t_st: 0.15371478318897852, phi_il: 0.051398927476994455, phi_k_st: 0.05039901696725309, phi_k_sw: -0.07632277449749762, phi_a_st: 0.052317144319253, dphi_il: -0.2889357074397542, bias: 0.7155488065545}
      stance_knee: {phi_k_st: -0.11365730772819876, dphi_k_st: 0.0310503303995893, bias: 0.11700732399935156}
      swing_knee: {phi_k_sw: 0.0865643508094787, dphi_k_sw: -0.04113062076501291, bias: -0.10272447260100864}
      stance_ankle: {phi_b: 0.0028261848085294004, phi_k_st: -0.06482397867118449, phi_a_st: 0.1674582842696466, phi_a_sw: 0.111993721525536, dphi_t_st: 0.04614057666548463, dphi_il: 0.07715232254952997, dphi_k_st: -0.18281570960301918, dphi_a_st: -0.002521018951768491, dphi_a_sw: 0.06817783843898362, bias: -0.40066533020518247}
      swing_ankle: {phi_a_sw: -0.05313293027108517, dphi_a_sw: 0.082884802054397, bias: -0.03506247225778434}
      hip_adduction: {phi_a_st: 0.08815522619287104, dphi_a_st: 0.11997765537887409, phi_roll: -0.04929911722948072, phi_yaw: -0.09909879734892574, phi_add: 0.10463318339711729, dphi_roll: 0.3286664844181933, dphi_yaw: 0.04638235791432749, dphi_add: 0.08060417338390062, bias: 0.1651075520902834}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283107796846171, inter_leg: 1.1450207554746896, stance_knee: 1.0099040005724922, swing_knee: 1.0536230701196332, stance_ankle: 0.9739090109380202, swing_ankle: 1.0023501632451746, hip_adduction: 1.0108853904366735}
    pd_gains:
      upper_body: {kp: 36.84981889818493, kd: 1.1091214256403497}
      inter_leg: {kp: 28.024022777380832, kd: 0.21679854795939293}
      stance_knee: {kp: 39.5997387903588, kd: 1.2429135973307408}
      swing_knee: {kp: 2.658332897891978, kd: 0.08127553962883166}
      stance_ankle: {kp: 34.372182372535875, kd: 0.447326982792023}
      swing_ankle: {kp: 6.669615594159728, kd: 0.41500715601018145}
      hip_adduction: {kp: 15.60145789136451, kd: 1.0505531125697636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15077848211774136, phi_a_st: 0.08309846942063272, dphi_b: -0.12139405378116538, dphi_k_st: 0.08555030965576432, dphi_k_sw: 0.10892429634171764, dphi_a_st: -0.08179366197331214, bias: -0.21384182617573774}
      inter_leg: {phi_t_st: 0.15538341267034048, phi_il: 0.08706344202542969, phi_k_st: 0.03542984655187093, phi_k_sw: -0.05947978137003995, phi_a_st: 0.04570818379934965, dphi_il: -0.2911098407725436, bias: 0.71442272990612}
      stance_knee: {phi_k_st: -0.1101462416980791, dphi_k_st: 0.07843763012767686, bias: 0.10935636487630489}
      swing_knee: {phi_k_sw: 0.1051958202190053, dphi_k_sw: -0.07140602433504636, bias: -0.10308577827228985}
      stance_ankle: {phi_b: -0.011891396472058901, phi_k_st: -0.07070399764085934, phi_a_st: 0.17806360812418906, phi_a_sw: 0.14028095318591333, dphi_t_st: 0.011995498743429006, dphi_il: 0.0727497265007042, dphi_k_st: -0.17477663248885855, dphi_a_st: 0.0061290091938215946, dphi_a_sw: 0.05000881759448113, bias: -0.3984909508466946}
      swing_ankle: {phi_a_sw: -0.08512040214244698, dphi_a_sw: 0.019937997412767167, bias: -0.042739268977838384}
      hip_adduction: {phi_a_st: 0.07658854008762313, dphi_a_st: 0.10978296695669658, phi_roll: 0.0031558965544799407, phi_yaw: -0.0775558486811466, phi_add: 0.10786801655012428, dphi_roll: 0.31038598244665383, dphi_yaw: 0.07569521845621183, dphi_add: 0.07398142191400148, bias: 0.15923734401301176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332908466449162, inter_leg: 1.1189414756626364, stance_knee: 1.0111067775211513, swing_knee: 1.0675873403968958, stance_ankle: 1.0140630321552073, swing_ankle: 1.0100819407859116, hip_adduction: 1.0096248840061206}
    pd_gains:
      upper_body: {kp: 36.82899601294851, kd: 1.0612626444376752}
      inter_leg: {kp: 28.0284127984008, kd: 0.21679854795939293}
      stance_knee: {kp: 39.59637447065658, kd: 1.2771724903567014}
      swing_knee: {kp: 2.6643802493004314, kd: 0.04625688602811854}
      stance_ankle: {kp: 34.37037333371536, kd: 0.447326982792023}
      swing_ankle: {kp: 6.669615594159728, kd: 0.4408682525842192}
      hip_adduction: {kp: 15.573087375682327, kd: 1.0505531125697636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12678547320407624, phi_a_st: 0.12306252832623425, dphi_b: -0.1545943342719849, dphi_k_st: 0.06897854010898449, dphi_k_sw: 0.10892429634171764, dphi_a_st: -0.05850941634543787, bias: -0.22506507759516753}
      inter_leg: {phi_t_st: 0.1436281938055707, phi_il: 0.05434101548155709, phi_k_st: 0.03354631259814532, phi_k_sw: -0.05947978137003995, phi_a_st: 0.036886116308794015, dphi_il: -0.2875024196501, bias: 0.6997786633793392}
      stance_knee: {phi_k_st: -0.13708397423203145, dphi_k_st: 0.040571676007897586, bias: 0.08625635697652304}
      swing_knee: {phi_k_sw: 0.05547311211536633, dphi_k_sw: -0.0525015769882181, bias: -0.15897947727793815}
      stance_ankle: {phi_b: -0.024327741596020174, phi_k_st: -0.05352136048073409, phi_a_st: 0.1600215018654736, phi_a_sw: 0.10284627209374278, dphi_t_st: 0.052046873127222226, dphi_il: 0.06857090359440714, dphi_k_st: -0.17477663248885855, dphi_a_st: 0.0061290091938215946, dphi_a_sw: 0.05000881759448113, bias: -0.4053535212646312}
      swing_ankle: {phi_a_sw: -0.08512040214244698, dphi_a_sw: 0.019937997412767167, bias: -0.022015774770068667}
      hip_adduction: {phi_a_st: 0.0899817476391777, dphi_a_st: 0.12977593367057227, phi_roll: 0.0031558965544799407, phi_yaw: -0.11549898340149142, phi_add: 0.10721575010669805, dphi_roll: 0.27262885979049584, dphi_yaw: 0.07569521845621183, dphi_add: 0.07929114173090426, bias: 0.17399306273986268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924159381417405, inter_leg: 1.1370228096727106, stance_knee: 0.975949540662346, swing_knee: 1.0501969411006622, stance_ankle: 0.9896681652880732, swing_ankle: 1.0025013051124567, hip_adduction: 1.0180460892353667}
    pd_gains:
      upper_body: {kp: 36.86342751423737, kd: 1.1056058550992556}
      inter_leg: {kp: 28.064438198783336, kd: 0.21990508097872025}
      stance_knee: {kp: 39.57853611326184, kd: 1.2565841207783663}
      swing_knee: {kp: 2.698371224139003, kd: 0.0616458665492153}
      stance_ankle: {kp: 34.393670413637636, kd: 0.43575992517681633}
      swing_ankle: {kp: 6.676652486281576, kd: 0.42266759896669676}
      hip_adduction: {kp: 15.574649102671446, kd: 1.061688519217915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1443598526049262, phi_a_st: 0.07539496665543914, dphi_b: -0.14380155790412633, dphi_k_st: 0.0702567090206028, dphi_k_sw: 0.1027342776322839, dphi_a_st: -0.03232247561577376, bias: -0.21958307788022838}
      inter_leg: {phi_t_st: 0.13733079007735696, phi_il: 0.0629937519101537, phi_k_st: 0.025116782888609076, phi_k_sw: -0.06460261062397174, phi_a_st: 0.007853791639954293, dphi_il: -0.29512058846904166, bias: 0.7019537984051722}
      stance_knee: {phi_k_st: -0.09761833899480991, dphi_k_st: 0.04728957750926226, bias: 0.11779576868261772}
      swing_knee: {phi_k_sw: 0.06627524822399393, dphi_k_sw: -0.07797265656505482, bias: -0.12557126749906736}
      stance_ankle: {phi_b: -0.012049548425811935, phi_k_st: -0.04443351377673163, phi_a_st: 0.18429336802890608, phi_a_sw: 0.11600201164646003, dphi_t_st: 0.006719038399853019, dphi_il: 0.04958718505701598, dphi_k_st: -0.1625916733374015, dphi_a_st: 0.0017629986897411166, dphi_a_sw: 0.046823300004311716, bias: -0.405406348006888}
      swing_ankle: {phi_a_sw: -0.08896426361684823, dphi_a_sw: 0.03026267156366773, bias: -0.037161818091160016}
      hip_adduction: {phi_a_st: 0.08918164343164624, dphi_a_st: 0.044471299555557446, phi_roll: 0.0030620165199124363, phi_yaw: -0.07524394914865426, phi_add: 0.08167068009755973, dphi_roll: 0.3124827368991877, dphi_yaw: 0.05385974116173494, dphi_add: 0.0703088943818999, bias: 0.20013324532124685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.962733433860107, inter_leg: 1.1285011070165327, stance_knee: 0.9826786002128023, swing_knee: 1.05852460109558, stance_ankle: 1.0170605238368087, swing_ankle: 0.9830616052717246, hip_adduction: 1.0023344818626454}
    pd_gains:
      upper_body: {kp: 36.85134118723916, kd: 1.076124270619429}
      inter_leg: {kp: 28.034844355286054, kd: 0.2271885809573666}
      stance_knee: {kp: 39.582646483639984, kd: 1.2616933176928942}
      swing_knee: {kp: 2.684006244484137, kd: 0.0905637802637257}
      stance_ankle: {kp: 34.378925799322786, kd: 0.4637260340075214}
      swing_ankle: {kp: 6.650000906329907, kd: 0.42101808490104137}
      hip_adduction: {kp: 15.570441679540522, kd: 1.0842356450286523}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1286899327599734, phi_a_st: 0.08297756395233143, dphi_b: -0.12287980648627299, dphi_k_st: 0.08426577596206782, dphi_k_sw: 0.09354674214524424, dphi_a_st: -0.03297551894432511, bias: -0.22197617284243523}
      inter_leg: {phi_t_st: 0.13862073041809103, phi_il: 0.05212991765871328, phi_k_st: 0.028771892738972037, phi_k_sw: -0.049345097907347875, phi_a_st: 0.01973015994011918, dphi_il: -0.29794090177852134, bias: 0.7235104858709027}
      stance_knee: {phi_k_st: -0.10905436247013994, dphi_k_st: 0.03664912782460374, bias: 0.12764452079477176}
      swing_knee: {phi_k_sw: 0.08204720133563537, dphi_k_sw: -0.049833936526812304, bias: -0.11146312285438005}
      stance_ankle: {phi_b: -0.0019147454290688965, phi_k_st: -0.05343879764625302, phi_a_st: 0.15306358743186926, phi_a_sw: 0.10104835281336709, dphi_t_st: 0.03114149974049419, dphi_il: 0.059111590399039404, dphi_k_st: -0.1660873623622227, dphi_a_st: -0.010332029821687619, dphi_a_sw: 0.06115720461772989, bias: -0.4067610438638404}
      swing_ankle: {phi_a_sw: -0.049536332884391805, dphi_a_sw: 0.08892870757345733, bias: -0.048022204992258885}
      hip_adduction: {phi_a_st: 0.08062573037368619, dphi_a_st: 0.026475776191597147, phi_roll: -0.009075179376574182, phi_yaw: -0.08379751522537816, phi_add: 0.07954518496429445, dphi_roll: 0.28524516697508057, dphi_yaw: 0.10188714398586239, dphi_add: 0.06161508651687291, bias: 0.19078815351261558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288975014816642, inter_leg: 1.1487083393969726, stance_knee: 0.9959429788877465, swing_knee: 1.0669879404805533, stance_ankle: 0.9752747298631554, swing_ankle: 0.9907040974049766, hip_adduction: 1.0035350367726101}
    pd_gains:
      upper_body: {kp: 36.86891477230822, kd: 1.1015353296905257}
      inter_leg: {kp: 28.005630704170574, kd: 0.24074316178774624}
      stance_knee: {kp: 39.61341171915322, kd: 1.267784600725014}
      swing_knee: {kp: 2.6979272493383357, kd: 0.04147215939294516}
      stance_ankle: {kp: 34.416660262060546, kd: 0.44155403102098983}
      swing_ankle: {kp: 6.70249361497315, kd: 0.4167569889541564}
      hip_adduction: {kp: 15.608375588121946, kd: 1.1113502307539793}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14402943591491243, phi_a_st: 0.07859748457596755, dphi_b: -0.11320809227190039, dphi_k_st: 0.061433996389785556, dphi_k_sw: 0.09442140679027895, dphi_a_st: -0.08977170724496343, bias: -0.23360623392345395}
      inter_leg: {phi_t_st: 0.1600960326914887, phi_il: 0.08057619512648996, phi_k_st: 0.028422866861311666, phi_k_sw: -0.06648398473947326, phi_a_st: -0.015055434806477695, dphi_il: -0.28603290698982, bias: 0.7125975298256553}
      stance_knee: {phi_k_st: -0.11251299445454144, dphi_k_st: 0.0695601317785273, bias: 0.12726118574124937}
      swing_knee: {phi_k_sw: 0.08789210769203774, dphi_k_sw: -0.05530071036082522, bias: -0.06106112645025093}
      stance_ankle: {phi_b: -0.0064160375198224345, phi_k_st: -0.0665163833819026, phi_a_st: 0.14574892455080882, phi_a_sw: 0.11165576314045544, dphi_t_st: 0.05814673150241205, dphi_il: 0.070629961722488, dphi_k_st: -0.13719754332654607, dphi_a_st: -0.014292298333970515, dphi_a_sw: 0.06445221301940776, bias: -0.38123051245028083}
      swing_ankle: {phi_a_sw: -0.03541721046822875, dphi_a_sw: 0.00841654261949293, bias: -0.049719806953028495}
      hip_adduction: {phi_a_st: 0.07936607015324808, dphi_a_st: 0.12763747591068722, phi_roll: 0.025105088188276007, phi_yaw: -0.09498705649967946, phi_add: 0.10227201100372295, dphi_roll: 0.2891499111023535, dphi_yaw: 0.06257906648062253, dphi_add: 0.09146416199146556, bias: 0.18994354445321193}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9314039265924096, inter_leg: 1.1421556961416224, stance_knee: 1.0295858389460864, swing_knee: 1.0742017306763927, stance_ankle: 0.9607107052092226, swing_ankle: 1.003131269400009, hip_adduction: 1.0132306688590875}
    pd_gains:
      upper_body: {kp: 36.85186464026748, kd: 1.0631771060774589}
      inter_leg: {kp: 28.02950929747589, kd: 0.26870173877547715}
      stance_knee: {kp: 39.59687773523429, kd: 1.2588029968523147}
      swing_knee: {kp: 2.658910426064773, kd: 0.086485071777791}
      stance_ankle: {kp: 34.377784063058165, kd: 0.47136790564608755}
      swing_ankle: {kp: 6.670903416580464, kd: 0.4310495538546368}
      hip_adduction: {kp: 15.576978793202693, kd: 1.1135663955278652}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16040665004624885, phi_a_st: 0.0924174438403, dphi_b: -0.12791921205902462, dphi_k_st: 0.08403478765441146, dphi_k_sw: 0.12651480896221287, dphi_a_st: -0.09753606871835634, bias: -0.22692457304675617}
      inter_leg: {phi_t_st: 0.15452732891429408, phi_il: 0.08882121279174623, phi_k_st: 0.009188165185595855, phi_k_sw: -0.06927565449034656, phi_a_st: 0.04902841601771508, dphi_il: -0.261599579246734, bias: 0.7509785354018143}
      stance_knee: {phi_k_st: -0.10699122490879762, dphi_k_st: 0.023231575219503364, bias: 0.11933914673773423}
      swing_knee: {phi_k_sw: 0.10662423886998815, dphi_k_sw: -0.052919348632402566, bias: -0.10212502865298148}
      stance_ankle: {phi_b: -0.025065356241402163, phi_k_st: -0.0742762771522726, phi_a_st: 0.1742448992070657, phi_a_sw: 0.13984344364605067, dphi_t_st: 0.05005212816109878, dphi_il: 0.06992448240857921, dphi_k_st: -0.11451276419895016, dphi_a_st: -0.008213544473162786, dphi_a_sw: 0.04525796970153097, bias: -0.40970019510095795}
      swing_ankle: {phi_a_sw: -0.04787776160532091, dphi_a_sw: 0.06918817937017636, bias: -0.027547426145676193}
      hip_adduction: {phi_a_st: 0.017520607467135494, dphi_a_st: 0.10578185423622602, phi_roll: -0.0071989309979593845, phi_yaw: -0.07656358560842506, phi_add: 0.10378428899275892, dphi_roll: 0.27993559641969046, dphi_yaw: 0.08837117282234376, dphi_add: 0.07524366992938258, bias: 0.18868276741041842}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9561701526530539, inter_leg: 1.1316712818475716, stance_knee: 0.9879225933154338, swing_knee: 1.0303379947456617, stance_ankle: 1.0181035874169857, swing_ankle: 0.9805957217047848, hip_adduction: 0.9981661817477447}
    pd_gains:
      upper_body: {kp: 36.862401717994636, kd: 1.0739618026446576}
      inter_leg: {kp: 28.011224426765263, kd: 0.25235516333538427}
      stance_knee: {kp: 39.585056241156565, kd: 1.2641539821240855}
      swing_knee: {kp: 2.676204988584339, kd: 0.05546766914487901}
      stance_ankle: {kp: 34.40515321028385, kd: 0.4376685069055083}
      swing_ankle: {kp: 6.684803680566606, kd: 0.41888878247506944}
      hip_adduction: {kp: 15.603177224664803, kd: 1.1187797533346495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1366648318557444, phi_a_st: 0.07719507731048719, dphi_b: -0.16219715149441363, dphi_k_st: 0.06151973799793628, dphi_k_sw: 0.10345758724900365, dphi_a_st: -0.05807980786648583, bias: -0.22744890470995757}
      inter_leg: {phi_t_st: 0.15140208073870803, phi_il: 0.07389892648561534, phi_k_st: 0.04671904332455578, phi_k_sw: -0.08520468578503783, phi_a_st: 0.04536377683101466, dphi_il: -0.27941876436936236, bias: 0.7214312593484337}
      stance_knee: {phi_k_st: -0.10663199278887889, dphi_k_st: 0.032592427281522375, bias: 0.10125975795598458}
      swing_knee: {phi_k_sw: 0.08136153494223959, dphi_k_sw: -0.045140761302037986, bias: -0.09123738969386629}
      stance_ankle: {phi_b: -0.0037748084514422414, phi_k_st: -0.06596100285291238, phi_a_st: 0.16426747974661698, phi_a_sw: 0.11665942820934151, dphi_t_st: 0.047596352740191715, dphi_il: 0.06435724517743359, dphi_k_st: -0.17170927290115032, dphi_a_st: -0.00141611566028888, dphi_a_sw: 0.05663748708769771, bias: -0.3935907000212529}
      swing_ankle: {phi_a_sw: -0.049782976265624605, dphi_a_sw: 0.007904882553957437, bias: -0.03879372525896523}
      hip_adduction: {phi_a_st: 0.1046386354489656, dphi_a_st: 0.1114956817583926, phi_roll: -0.03141566367732846, phi_yaw: -0.09547129125547262, phi_add: 0.11556239946445944, dphi_roll: 0.2684228293988796, dphi_yaw: 0.06302140828974415, dphi_add: 0.0720381266770196, bias: 0.19079014243566517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9615099090152054, inter_leg: 1.1120493422686304, stance_knee: 1.0296815174120024, swing_knee: 1.051239030596972, stance_ankle: 1.0137052715315469, swing_ankle: 0.9861608269023652, hip_adduction: 1.003446339639507}
    pd_gains:
      upper_body: {kp: 36.8608884599185, kd: 1.0881818650391715}
      inter_leg: {kp: 28.071817200808578, kd: 0.257769793077}
      stance_knee: {kp: 39.58906668673258, kd: 1.2602391593334652}
      swing_knee: {kp: 2.681296538555223, kd: 0.05306495506517753}
      stance_ankle: {kp: 34.45055155360915, kd: 0.4394937312795717}
      swing_ankle: {kp: 6.673202168059367, kd: 0.4176849728733983}
      hip_adduction: {kp: 15.571382211858404, kd: 1.0660446749781103}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13835183734167814, phi_a_st: 0.06952096100946646, dphi_b: -0.15046931252767123, dphi_k_st: 0.09064252218756291, dphi_k_sw: 0.10344251960452522, dphi_a_st: -0.06573477328418287, bias: -0.22369162866985845}
      inter_leg: {phi_t_st: 0.13994138750017274, phi_il: 0.0689496680166181, phi_k_st: 0.018682434839475053, phi_k_sw: -0.07931781340411471, phi_a_st: 0.04921623008092537, dphi_il: -0.294641874927493, bias: 0.7194734259546167}
      stance_knee: {phi_k_st: -0.11322790916050801, dphi_k_st: 0.033793567020086825, bias: 0.12667021561804548}
      swing_knee: {phi_k_sw: 0.07796224592389095, dphi_k_sw: -0.03924968733236287, bias: -0.10634094074585616}
      stance_ankle: {phi_b: -0.01908053019583626, phi_k_st: -0.050126340096386036, phi_a_st: 0.1632012766835943, phi_a_sw: 0.11940045035503459, dphi_t_st: 0.041965812839753786, dphi_il: 0.06901502587167922, dphi_k_st: -0.15376021531355555, dphi_a_st: -0.017892482623582225, dphi_a_sw: 0.05217351607274604, bias: -0.4125914997416026}
      swing_ankle: {phi_a_sw: -0.054109770638933075, dphi_a_sw: 0.07444423792121474, bias: -0.02449564311511004}
      hip_adduction: {phi_a_st: 0.05375509153430159, dphi_a_st: 0.03488880315468276, phi_roll: -0.012411195934718986, phi_yaw: -0.08911040841818149, phi_add: 0.10071174940741386, dphi_roll: 0.2836098580813221, dphi_yaw: 0.07383526247527833, dphi_add: 0.08702511227422435, bias: 0.18215022452644988}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9562867010270423, inter_leg: 1.1120124349901093, stance_knee: 0.9941993490381319, swing_knee: 1.0428020475460988, stance_ankle: 1.0108726871843314, swing_ankle: 0.9824104660430727, hip_adduction: 0.9973891663914982}
    pd_gains:
      upper_body: {kp: 36.8619539282019, kd: 1.0727154577013582}
      inter_leg: {kp: 28.071759630033977, kd: 0.2536104856767416}
      stance_knee: {kp: 39.587685490287804, kd: 1.2651505274352421}
      swing_knee: {kp: 2.6621244741268475, kd: 0.07209688680098526}
      stance_ankle: {kp: 34.370792419955826, kd: 0.47843926344670495}
      swing_ankle: {kp: 6.678584372000504, kd: 0.42780325768194083}
      hip_adduction: {kp: 15.592699271289424, kd: 1.034439473450647}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14443378732115109, phi_a_st: 0.06283783207289033, dphi_b: -0.1649130361772657, dphi_k_st: 0.04309954292484146, dphi_k_sw: 0.09711562377141908, dphi_a_st: -0.04026713840956249, bias: -0.23970234451282496}
      inter_leg: {phi_t_st: 0.14851886137823922, phi_il: 0.0677043807680198, phi_k_st: 0.02736524573522487, phi_k_sw: -0.07159994169505454, phi_a_st: 0.01989786031498699, dphi_il: -0.2698608750825261, bias: 0.7365264092292055}
      stance_knee: {phi_k_st: -0.12796026852902434, dphi_k_st: 0.04104869117603754, bias: 0.11563858775533502}
      swing_knee: {phi_k_sw: 0.08247651079057121, dphi_k_sw: -0.06414904772647294, bias: -0.09498286862651745}
      stance_ankle: {phi_b: 0.006277110740506662, phi_k_st: -0.051904141175513445, phi_a_st: 0.17331716749264145, phi_a_sw: 0.1009362914130089, dphi_t_st: 0.025796317087860704, dphi_il: 0.0716159785999656, dphi_k_st: -0.16889131635077753, dphi_a_st: -0.010931011967335525, dphi_a_sw: 0.05440046800116847, bias: -0.4058408682170405}
      swing_ankle: {phi_a_sw: -0.08062667056100827, dphi_a_sw: 0.024643462560204717, bias: -0.03337650843382733}
      hip_adduction: {phi_a_st: 0.023754541460916625, dphi_a_st: 0.1202783597590907, phi_roll: -0.001518226476867425, phi_yaw: -0.09324848677113788, phi_add: 0.10832396095509296, dphi_roll: 0.2777373734077116, dphi_yaw: 0.07167827133480725, dphi_add: 0.05634102854219116, bias: 0.18192581254193788}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9541720349725281, inter_leg: 1.1168309926085955, stance_knee: 1.0256227975314196, swing_knee: 1.0634996083290493, stance_ankle: 1.01909680476699, swing_ankle: 0.9885388712503339, hip_adduction: 1.0042029732153441}
    pd_gains:
      upper_body: {kp: 36.86001640139973, kd: 1.0800169859836752}
      inter_leg: {kp: 28.058029729171274, kd: 0.23488855257188895}
      stance_knee: {kp: 39.59013358921475, kd: 1.2648498167743771}
      swing_knee: {kp: 2.6635790271942867, kd: 0.09061965930440766}
      stance_ankle: {kp: 34.374485804002354, kd: 0.47830487830951524}
      swing_ankle: {kp: 6.6908016595705595, kd: 0.4153436168757165}
      hip_adduction: {kp: 15.601121687219306, kd: 1.034521446198965}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1373494190116741, phi_a_st: 0.05689417283968898, dphi_b: -0.14341136325991416, dphi_k_st: 0.06781512560841199, dphi_k_sw: 0.1101675315481496, dphi_a_st: -0.09155558748358957, bias: -0.22332889956518578}
      inter_leg: {phi_t_st: 0.14782610110367253, phi_il: 0.07555539792077758, phi_k_st: 0.024096257232997558, phi_k_sw: -0.07433894440966347, phi_a_st: 0.006674859582556247, dphi_il: -0.3045642031853188, bias: 0.7285280275172987}
      stance_knee: {phi_k_st: -0.1293607998018851, dphi_k_st: 0.04076507946298122, bias: 0.12225096098692984}
      swing_knee: {phi_k_sw: 0.08469443288301888, dphi_k_sw: -0.057564237917411124, bias: -0.10103942512909707}
      stance_ankle: {phi_b: -0.018838690124212853, phi_k_st: -0.0509359976922219, phi_a_st: 0.16202838942331407, phi_a_sw: 0.12361654865199208, dphi_t_st: 0.043286955458302565, dphi_il: 0.07628316402466716, dphi_k_st: -0.1582906095526959, dphi_a_st: -0.009381204146617129, dphi_a_sw: 0.05884271735526231, bias: -0.39647158925067405}
      swing_ankle: {phi_a_sw: -0.0766720911725337, dphi_a_sw: 0.025241123585513354, bias: -0.02443346184074375}
      hip_adduction: {phi_a_st: 0.021587969832659683, dphi_a_st: 0.03096828237405512, phi_roll: -0.007288869717888261, phi_yaw: -0.0881140432919987, phi_add: 0.09712198107091904, dphi_roll: 0.2959837204820355, dphi_yaw: 0.0904030413982061, dphi_add: 0.07532921150908486, bias: 0.18634260490622523}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93332230480056, inter_leg: 1.1481949434430607, stance_knee: 1.0354991236562774, swing_knee: 1.0518745035886965, stance_ankle: 1.018057065529624, swing_ankle: 0.9997978533330025, hip_adduction: 0.996252699582771}
    pd_gains:
      upper_body: {kp: 36.82517106998596, kd: 1.1111184251551667}
      inter_leg: {kp: 28.071198891070626, kd: 0.2594568179626651}
      stance_knee: {kp: 39.58123808532023, kd: 1.236781007665624}
      swing_knee: {kp: 2.6704653470308313, kd: 0.06292836653458828}
      stance_ankle: {kp: 34.47603655913413, kd: 0.4582070751879498}
      swing_ankle: {kp: 6.660124001880172, kd: 0.4114880172552346}
      hip_adduction: {kp: 15.58307400520865, kd: 1.0474854969653673}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12678023057256735, phi_a_st: 0.08934206973016101, dphi_b: -0.1321442299535982, dphi_k_st: 0.06994360920950038, dphi_k_sw: 0.09479202595499615, dphi_a_st: -0.08704818225372245, bias: -0.21937844376558316}
      inter_leg: {phi_t_st: 0.16955610810686222, phi_il: 0.09094404324011501, phi_k_st: 0.028536196616993064, phi_k_sw: -0.09420910613589287, phi_a_st: 0.03269976419764863, dphi_il: -0.290949754749741, bias: 0.7178213663843814}
      stance_knee: {phi_k_st: -0.109003637626442, dphi_k_st: 0.03934346362905601, bias: 0.12771379701513486}
      swing_knee: {phi_k_sw: 0.07963584841399671, dphi_k_sw: -0.04786070341700033, bias: -0.08446869042905795}
      stance_ankle: {phi_b: -0.015698671355045782, phi_k_st: -0.04846929266406362, phi_a_st: 0.16463474460027744, phi_a_sw: 0.11519473208332418, dphi_t_st: 0.013941161239963057, dphi_il: 0.07820364922200344, dphi_k_st: -0.13646537251670085, dphi_a_st: 0.0067615690582088755, dphi_a_sw: 0.057324787788209985, bias: -0.39304958706703547}
      swing_ankle: {phi_a_sw: -0.08247334202573493, dphi_a_sw: 0.02403146911737562, bias: -0.03824203326939618}
      hip_adduction: {phi_a_st: 0.11011615855399418, dphi_a_st: 0.11869534747309314, phi_roll: 0.0016480151150606518, phi_yaw: -0.10251559413069604, phi_add: 0.11776298221656703, dphi_roll: 0.25290232465260415, dphi_yaw: 0.0566545095285488, dphi_add: 0.07549826695188491, bias: 0.19492086669386113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332908466449162, inter_leg: 1.1450207554746896, stance_knee: 0.9863333948301185, swing_knee: 1.0517108421603085, stance_ankle: 1.0127200030065697, swing_ankle: 0.9772195282473352, hip_adduction: 1.0096248840061206}
    pd_gains:
      upper_body: {kp: 36.84868909986226, kd: 1.1091214256403497}
      inter_leg: {kp: 28.06182638442422, kd: 0.21679854795939293}
      stance_knee: {kp: 39.58471042263623, kd: 1.2429135973307408}
      swing_knee: {kp: 2.6755203492994006, kd: 0.05044318977814512}
      stance_ankle: {kp: 34.41936749069, kd: 0.447326982792023}
      swing_ankle: {kp: 6.6841018975098745, kd: 0.4145082467477032}
      hip_adduction: {kp: 15.60145789136451, kd: 1.0896444762571817}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12678547320407624, phi_a_st: 0.10586190804441616, dphi_b: -0.1608757326175901, dphi_k_st: 0.058728226227606206, dphi_k_sw: 0.10892429634171764, dphi_a_st: -0.039155617092166056, bias: -0.22506507759516753}
      inter_leg: {phi_t_st: 0.1720484555051523, phi_il: 0.08706344202542969, phi_k_st: 0.02793379929303236, phi_k_sw: -0.07436752233887955, phi_a_st: 0.036886116308794015, dphi_il: -0.291100003544573, bias: 0.6997786633793392}
      stance_knee: {phi_k_st: -0.13708397423203145, dphi_k_st: 0.04907421877933828, bias: 0.10968808828929429}
      swing_knee: {phi_k_sw: 0.08488813960230882, dphi_k_sw: -0.07140602433504636, bias: -0.08978562604613236}
      stance_ankle: {phi_b: -0.014999091602366494, phi_k_st: -0.05352136048073409, phi_a_st: 0.17806360812418906, phi_a_sw: 0.09587160193718887, dphi_t_st: 0.011995498743429006, dphi_il: 0.06857090359440714, dphi_k_st: -0.15989344227929947, dphi_a_st: 0.0061290091938215946, dphi_a_sw: 0.05000881759448113, bias: -0.3984909508466946}
      swing_ankle: {phi_a_sw: -0.08512040214244698, dphi_a_sw: 0.019937997412767167, bias: -0.015354183891252975}
      hip_adduction: {phi_a_st: 0.06975156602244797, dphi_a_st: 0.045348164500172525, phi_roll: 0.0031558965544799407, phi_yaw: -0.08459473826893409, phi_add: 0.09966056336831519, dphi_roll: 0.31038598244665383, dphi_yaw: 0.053400464918158946, dphi_add: 0.07516296619420634, bias: 0.1894170853080441}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9229745931287942, inter_leg: 1.1070499428322684, stance_knee: 0.985066996912565, swing_knee: 1.0569954389843474, stance_ankle: 1.0245714834641249, swing_ankle: 0.9769017922085349, hip_adduction: 0.9964356867138657}
    pd_gains:
      upper_body: {kp: 36.86404764018883, kd: 1.0675454722391347}
      inter_leg: {kp: 28.01545124849084, kd: 0.2522093351752249}
      stance_knee: {kp: 39.59996242758917, kd: 1.308575984339757}
      swing_knee: {kp: 2.670515618878152, kd: 0.07262924040937645}
      stance_ankle: {kp: 34.37816171839629, kd: 0.4463773647355012}
      swing_ankle: {kp: 6.66665353294584, kd: 0.4182151285876094}
      hip_adduction: {kp: 15.609417250028443, kd: 1.0982941272059132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1339427571152219, phi_a_st: 0.08662705676945358, dphi_b: -0.14281424775385199, dphi_k_st: 0.06348018984457862, dphi_k_sw: 0.11632469994116659, dphi_a_st: -0.08969913600775112, bias: -0.2313153781259573}
      inter_leg: {phi_t_st: 0.1767605242483796, phi_il: 0.07919950916717984, phi_k_st: 0.018497003893658007, phi_k_sw: -0.07129139325415787, phi_a_st: 0.017590715954297037, dphi_il: -0.2991701351178066, bias: 0.741993808420837}
      stance_knee: {phi_k_st: -0.11705728227857115, dphi_k_st: 0.0570931294053373, bias: 0.12475809558667296}
      swing_knee: {phi_k_sw: 0.09765461585096567, dphi_k_sw: -0.07904171746420928, bias: -0.1422508052784006}
      stance_ankle: {phi_b: -0.012134869127480163, phi_k_st: -0.05713970294706637, phi_a_st: 0.17657495334728537, phi_a_sw: 0.11921466432166866, dphi_t_st: 0.04029393896977148, dphi_il: 0.067186334894297, dphi_k_st: -0.1640065592871579, dphi_a_st: 0.001429296864600135, dphi_a_sw: 0.05010017381899868, bias: -0.39117897518216493}
      swing_ankle: {phi_a_sw: -0.07584806270482748, dphi_a_sw: 0.016262030884397365, bias: -0.03056150785535968}
      hip_adduction: {phi_a_st: 0.09115848553090924, dphi_a_st: 0.04088357704027959, phi_roll: 0.0024784398954288745, phi_yaw: -0.09791766573754329, phi_add: 0.10716196947501937, dphi_roll: 0.2844002363832456, dphi_yaw: 0.03969802343219603, dphi_add: 0.03622490811927796, bias: 0.16991887484765053}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9508697724328328, inter_leg: 1.1393101770915708, stance_knee: 1.0142368550812935, swing_knee: 1.0661039956484457, stance_ankle: 0.9808058460048011, swing_ankle: 1.0052475741194729, hip_adduction: 1.0170242341570936}
    pd_gains:
      upper_body: {kp: 36.854945725605006, kd: 1.0587380772067523}
      inter_leg: {kp: 28.03130676385124, kd: 0.27275776640468113}
      stance_knee: {kp: 39.59869856494115, kd: 1.2700987323344726}
      swing_knee: {kp: 2.6592552086310133, kd: 0.07688009454659218}
      stance_ankle: {kp: 34.439398937854826, kd: 0.43167286394828086}
      swing_ankle: {kp: 6.668793628694665, kd: 0.41499919919646516}
      hip_adduction: {kp: 15.603235822193179, kd: 1.0813411445491763}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11039375612163337, phi_a_st: 0.06785231247490457, dphi_b: -0.14216960079215527, dphi_k_st: 0.0855382134599092, dphi_k_sw: 0.0894923568496335, dphi_a_st: -0.0953218860662806, bias: -0.22477325423304342}
      inter_leg: {phi_t_st: 0.14946012895382044, phi_il: 0.08314978414404434, phi_k_st: 0.03450310341439418, phi_k_sw: -0.06018495690673267, phi_a_st: 0.04663699869519975, dphi_il: -0.2996967874541025, bias: 0.7209951627399814}
      stance_knee: {phi_k_st: -0.10225483369939767, dphi_k_st: 0.07874245689105425, bias: 0.11324792225734796}
      swing_knee: {phi_k_sw: 0.10614780614336186, dphi_k_sw: -0.047321779217515285, bias: -0.09099834436072092}
      stance_ankle: {phi_b: -0.01760528559733599, phi_k_st: -0.07881040988497826, phi_a_st: 0.16448510259032648, phi_a_sw: 0.11218526575885263, dphi_t_st: 0.018734144568314764, dphi_il: 0.08664665226352944, dphi_k_st: -0.11237532384942861, dphi_a_st: -0.021968400375896167, dphi_a_sw: 0.06492075886523509, bias: -0.39629419478818606}
      swing_ankle: {phi_a_sw: -0.10457670048967628, dphi_a_sw: 0.08564428932113516, bias: -0.049589489879280135}
      hip_adduction: {phi_a_st: 0.07146932676730992, dphi_a_st: 0.1141815439816255, phi_roll: -0.0069265785537192875, phi_yaw: -0.08483229883785919, phi_add: 0.10370161479757085, dphi_roll: 0.2871505676735218, dphi_yaw: 0.06419038883436314, dphi_add: 0.05024377230973141, bias: 0.1892621368803362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401771044073579, inter_leg: 1.1065650146531676, stance_knee: 0.9832219245393998, swing_knee: 1.0508246184230683, stance_ankle: 0.9821479095365399, swing_ankle: 0.9785614947595966, hip_adduction: 1.0209303704157913}
    pd_gains:
      upper_body: {kp: 36.85651473670445, kd: 1.0790077552938855}
      inter_leg: {kp: 28.01227984835468, kd: 0.22503655380923657}
      stance_knee: {kp: 39.58482843437696, kd: 1.2587274057641442}
      swing_knee: {kp: 2.671115417287933, kd: 0.05436268602604657}
      stance_ankle: {kp: 34.44775042279057, kd: 0.44137182991803886}
      swing_ankle: {kp: 6.684889527257811, kd: 0.41523332556465464}
      hip_adduction: {kp: 15.584938530047994, kd: 1.0846970998966754}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12530659078090686, phi_a_st: 0.10879743016644804, dphi_b: -0.15782606302253938, dphi_k_st: 0.06251432272946965, dphi_k_sw: 0.10032547074693504, dphi_a_st: -0.09130754676214202, bias: -0.2267566351226875}
      inter_leg: {phi_t_st: 0.1677181378010378, phi_il: 0.05714274898144386, phi_k_st: 0.010718031204419136, phi_k_sw: -0.0795345452932774, phi_a_st: 0.02592188825419862, dphi_il: -0.28751785238860933, bias: 0.7291468376431922}
      stance_knee: {phi_k_st: -0.11802625593050041, dphi_k_st: 0.040577915392802186, bias: 0.11066918860053987}
      swing_knee: {phi_k_sw: 0.10533011062427985, dphi_k_sw: -0.058644891030371515, bias: -0.0944373850352522}
      stance_ankle: {phi_b: -0.018311405117712485, phi_k_st: -0.0643136415807813, phi_a_st: 0.17143200852523335, phi_a_sw: 0.11224162965936534, dphi_t_st: 0.03673044137329421, dphi_il: 0.06817636929212874, dphi_k_st: -0.16938861080025974, dphi_a_st: -0.011461878605600656, dphi_a_sw: 0.05568414111143462, bias: -0.39053319137659953}
      swing_ankle: {phi_a_sw: -0.05349814905262641, dphi_a_sw: 0.08933587669194303, bias: -0.007698191036705898}
      hip_adduction: {phi_a_st: 0.07725467668595923, dphi_a_st: 0.05228879179052083, phi_roll: -0.03708379862414525, phi_yaw: -0.07705193907790132, phi_add: 0.13678390754075256, dphi_roll: 0.30820221950874543, dphi_yaw: 0.06259835174841419, dphi_add: 0.04692363337811239, bias: 0.1712054777501939}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524593124204881, inter_leg: 1.1151607793553497, stance_knee: 1.0279160766348017, swing_knee: 1.052845960393952, stance_ankle: 1.0121942650262463, swing_ankle: 0.9874384758885464, hip_adduction: 0.9920054754967063}
    pd_gains:
      upper_body: {kp: 36.85776842678563, kd: 1.0662688658212949}
      inter_leg: {kp: 28.0241380897259, kd: 0.27061161250707444}
      stance_knee: {kp: 39.60844335674122, kd: 1.258618516590237}
      swing_knee: {kp: 2.679147372388734, kd: 0.046880397591552755}
      stance_ankle: {kp: 34.429217227266584, kd: 0.4349630208321852}
      swing_ankle: {kp: 6.6876330350444615, kd: 0.42429645743711353}
      hip_adduction: {kp: 15.577953175145673, kd: 1.0667442877795603}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12953406856415037, phi_a_st: 0.0821892147915685, dphi_b: -0.15592502572683867, dphi_k_st: 0.08603131813470648, dphi_k_sw: 0.08640908651618998, dphi_a_st: -0.06565948559104898, bias: -0.23152768251702543}
      inter_leg: {phi_t_st: 0.13882817105855932, phi_il: 0.06485662926406133, phi_k_st: 0.022008932757094063, phi_k_sw: -0.07595503592000102, phi_a_st: 0.04385211092602832, dphi_il: -0.27609264622688895, bias: 0.7187699428525502}
      stance_knee: {phi_k_st: -0.11965187972318395, dphi_k_st: 0.03614007718425919, bias: 0.12255281443349283}
      swing_knee: {phi_k_sw: 0.08772975522255759, dphi_k_sw: 0.0031761921997687957, bias: -0.11039997063277873}
      stance_ankle: {phi_b: -0.0025271744726281763, phi_k_st: -0.04733919783034921, phi_a_st: 0.1665216994946964, phi_a_sw: 0.12230783476192536, dphi_t_st: 0.01223919488702321, dphi_il: 0.06415165760753208, dphi_k_st: -0.12697510247068378, dphi_a_st: -0.009866432955803053, dphi_a_sw: 0.05228743154907353, bias: -0.3951363807196891}
      swing_ankle: {phi_a_sw: -0.10854653038663224, dphi_a_sw: 0.014954790340493903, bias: -0.027349932486524398}
      hip_adduction: {phi_a_st: 0.05640802024719513, dphi_a_st: 0.053562563879900334, phi_roll: -0.01621966236204941, phi_yaw: -0.07974643102711014, phi_add: 0.09408945578810199, dphi_roll: 0.3213787986767592, dphi_yaw: 0.0795673827896469, dphi_add: 0.09266229654465123, bias: 0.18846438711730878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283817989354831, inter_leg: 1.160374193216725, stance_knee: 0.9847062487476543, swing_knee: 1.0488432053635486, stance_ankle: 0.9948119521424603, swing_ankle: 0.9749339147011498, hip_adduction: 0.9993486565437552}
    pd_gains:
      upper_body: {kp: 36.8226144320832, kd: 1.1222364047750653}
      inter_leg: {kp: 28.06240975529095, kd: 0.21796487471926848}
      stance_knee: {kp: 39.5865666722366, kd: 1.2638376272757186}
      swing_knee: {kp: 2.711702955025759, kd: 0.05319637925214093}
      stance_ankle: {kp: 34.38237760084329, kd: 0.4734519576026624}
      swing_ankle: {kp: 6.6698961795834535, kd: 0.4185427125185047}
      hip_adduction: {kp: 15.586803328102253, kd: 1.0634018637012863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135740385174994, phi_a_st: 0.07121529989057888, dphi_b: -0.14636177443912998, dphi_k_st: 0.08368791332548246, dphi_k_sw: 0.09375894007635081, dphi_a_st: -0.03369847992044474, bias: -0.227548992426013}
      inter_leg: {phi_t_st: 0.15138160054573296, phi_il: 0.07273704213180525, phi_k_st: 0.028711523348093005, phi_k_sw: -0.055896320398875515, phi_a_st: 0.01951175287337567, dphi_il: -0.2790122344451842, bias: 0.700554984357819}
      stance_knee: {phi_k_st: -0.1365549267849241, dphi_k_st: 0.04077042611907398, bias: 0.12424940864372913}
      swing_knee: {phi_k_sw: 0.07158235603436554, dphi_k_sw: -0.07344806362406031, bias: -0.1322366006445607}
      stance_ankle: {phi_b: -0.0172829263063667, phi_k_st: -0.042755930879054146, phi_a_st: 0.17112857625098485, phi_a_sw: 0.11950199499370598, dphi_t_st: 0.019243431048910582, dphi_il: 0.056180968749541406, dphi_k_st: -0.1693019790658352, dphi_a_st: 0.00939574185403565, dphi_a_sw: 0.058045882819247815, bias: -0.4150639906916666}
      swing_ankle: {phi_a_sw: -0.08233219782871842, dphi_a_sw: 0.03772834377357814, bias: -0.04030019427181988}
      hip_adduction: {phi_a_st: 0.0832472648821658, dphi_a_st: 0.04290719651461997, phi_roll: -0.006422836466203365, phi_yaw: -0.11541321203125914, phi_add: 0.12525783586328937, dphi_roll: 0.31755348964571434, dphi_yaw: 0.06366578175319317, dphi_add: 0.05657277443031979, bias: 0.19475809665863048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9384156647572526, inter_leg: 1.1478218776375044, stance_knee: 0.9965493868765263, swing_knee: 1.0439091610192095, stance_ankle: 0.9870426107373355, swing_ankle: 1.0146700341994717, hip_adduction: 0.9880243593221327}
    pd_gains:
      upper_body: {kp: 36.881345454812006, kd: 1.1068443326730815}
      inter_leg: {kp: 28.008679772632565, kd: 0.22880957161800589}
      stance_knee: {kp: 39.60737420514835, kd: 1.2994782542193457}
      swing_knee: {kp: 2.665707646510458, kd: 0.07809338631181839}
      stance_ankle: {kp: 34.40991554074174, kd: 0.4441006157343647}
      swing_ankle: {kp: 6.672826288592929, kd: 0.4233971469630623}
      hip_adduction: {kp: 15.609347107329894, kd: 1.054616774638688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12748347162095547, phi_a_st: 0.080841650353298, dphi_b: -0.1550465710228337, dphi_k_st: 0.08422422246042785, dphi_k_sw: 0.07973712576947153, dphi_a_st: -0.08954321794939192, bias: -0.22241390016000162}
      inter_leg: {phi_t_st: 0.1383247266865012, phi_il: 0.0901774556437433, phi_k_st: 0.03540295747587432, phi_k_sw: -0.0737289988285862, phi_a_st: 0.01801670727867334, dphi_il: -0.29915167376812474, bias: 0.7478239278745963}
      stance_knee: {phi_k_st: -0.1311786291526015, dphi_k_st: 0.0442843754873369, bias: 0.11652813597961245}
      swing_knee: {phi_k_sw: 0.0835136546140549, dphi_k_sw: -0.07828868730856006, bias: -0.13420732048746487}
      stance_ankle: {phi_b: 0.000546350255627966, phi_k_st: -0.06616971096530601, phi_a_st: 0.16362661676155213, phi_a_sw: 0.12049383353963615, dphi_t_st: 0.02104072578433482, dphi_il: 0.06768399375542657, dphi_k_st: -0.1663675410057705, dphi_a_st: 0.004480760729129896, dphi_a_sw: 0.057028126001672654, bias: -0.380112737286677}
      swing_ankle: {phi_a_sw: -0.07636212884585086, dphi_a_sw: 0.013966688464907914, bias: -0.03797780606682387}
      hip_adduction: {phi_a_st: 0.1022809727595534, dphi_a_st: 0.04058677321253264, phi_roll: 0.008936055765606583, phi_yaw: -0.08067940631076805, phi_add: 0.11455548385172584, dphi_roll: 0.27655162083640056, dphi_yaw: 0.046122311233209534, dphi_add: 0.03632998204763658, bias: 0.20389139802813705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9526704878318217, inter_leg: 1.1390230939776946, stance_knee: 0.9935210779662202, swing_knee: 1.0375730364825684, stance_ankle: 1.0125894031663256, swing_ankle: 0.9822351820223029, hip_adduction: 0.9898570582948967}
    pd_gains:
      upper_body: {kp: 36.85579465315624, kd: 1.0811474372206837}
      inter_leg: {kp: 28.07473182039713, kd: 0.24372269759228035}
      stance_knee: {kp: 39.58385829131911, kd: 1.2587677414982053}
      swing_knee: {kp: 2.67130401751543, kd: 0.0741472313221677}
      stance_ankle: {kp: 34.41016633012636, kd: 0.4915130553900721}
      swing_ankle: {kp: 6.68339213547606, kd: 0.4145031625523454}
      hip_adduction: {kp: 15.58963783339503, kd: 1.0555275467230025}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1324660143129503, phi_a_st: 0.07049879261529968, dphi_b: -0.16226414275545117, dphi_k_st: 0.09356476730335488, dphi_k_sw: 0.10626372951985748, dphi_a_st: -0.06743884469549996, bias: -0.22882024294906303}
      inter_leg: {phi_t_st: 0.15042142709556366, phi_il: 0.03950837225657089, phi_k_st: 0.05017220129225531, phi_k_sw: -0.07382246257261713, phi_a_st: 0.044383504129813615, dphi_il: -0.27828080323775006, bias: 0.7278448731130084}
      stance_knee: {phi_k_st: -0.1139716374443608, dphi_k_st: 0.032771694150025066, bias: 0.11718460682476477}
      swing_knee: {phi_k_sw: 0.08369713558058192, dphi_k_sw: -0.08230866308815248, bias: -0.08399477940658291}
      stance_ankle: {phi_b: 0.0007505535855510414, phi_k_st: -0.06197650841167104, phi_a_st: 0.18232161142636538, phi_a_sw: 0.10778475162504628, dphi_t_st: 0.045930172774625744, dphi_il: 0.07779706637340424, dphi_k_st: -0.16775339222847443, dphi_a_st: -0.007253258889313963, dphi_a_sw: 0.06464163775346891, bias: -0.3923583438991176}
      swing_ankle: {phi_a_sw: -0.047091692168558116, dphi_a_sw: 0.019027114567577677, bias: -0.027545452987902702}
      hip_adduction: {phi_a_st: 0.07072176693436484, dphi_a_st: 0.1145938988873675, phi_roll: -0.030865109449814004, phi_yaw: -0.0957258295789288, phi_add: 0.10627634785133158, dphi_roll: 0.3142039993054169, dphi_yaw: 0.04438804636002878, dphi_add: 0.07416951956356527, bias: 0.16894489323713846}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204191836088645, inter_leg: 1.1040450647786322, stance_knee: 0.9924607736581759, swing_knee: 1.0615787648961645, stance_ankle: 1.0129730677324817, swing_ankle: 1.002225173965595, hip_adduction: 0.9990313156953045}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.106530874811743}
      inter_leg: {kp: 28.06090330437457, kd: 0.2679198287901103}
      stance_knee: {kp: 39.58028917096773, kd: 1.2414981462185533}
      swing_knee: {kp: 2.6647292339615714, kd: 0.061280680486825286}
      stance_ankle: {kp: 34.397217571610064, kd: 0.4339231977785264}
      swing_ankle: {kp: 6.672222738534761, kd: 0.42719759830646825}
      hip_adduction: {kp: 15.585302951125794, kd: 1.0539858791656047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236369938505866, phi_a_st: 0.08692329913004188, dphi_b: -0.13195849170087015, dphi_k_st: 0.08893860899103107, dphi_k_sw: 0.0952402655949802, dphi_a_st: -0.09278024938599613, bias: -0.22506407292200056}
      inter_leg: {phi_t_st: 0.1438347022410375, phi_il: 0.06629390452889186, phi_k_st: 0.033030985549239174, phi_k_sw: -0.06793051142063285, phi_a_st: 0.05090263528508951, dphi_il: -0.2975506201227805, bias: 0.7034011134571938}
      stance_knee: {phi_k_st: -0.09470668729393414, dphi_k_st: 0.030012749046268893, bias: 0.12184373926517211}
      swing_knee: {phi_k_sw: 0.10055694966469515, dphi_k_sw: -0.056153344160437504, bias: -0.14916149704200202}
      stance_ankle: {phi_b: -0.012840532144915734, phi_k_st: -0.06489517815710961, phi_a_st: 0.1673304572847611, phi_a_sw: 0.11947488700210131, dphi_t_st: 0.015755828903097537, dphi_il: 0.07382158976989932, dphi_k_st: -0.17774054725687083, dphi_a_st: -0.01607372392901562, dphi_a_sw: 0.055548895277149055, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.09002097344028352, dphi_a_sw: 0.0226739617254247, bias: -0.03563349079586839}
      hip_adduction: {phi_a_st: 0.07828252566635446, dphi_a_st: 0.04104190986799156, phi_roll: 0.0015275473637678025, phi_yaw: -0.08125977955092772, phi_add: 0.10869399835660715, dphi_roll: 0.31260488864976843, dphi_yaw: 0.06430400978435935, dphi_add: 0.05855658560040547, bias: 0.20381039442761162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9297733795564274, inter_leg: 1.1373288929584422, stance_knee: 0.9901377592126387, swing_knee: 1.0496917083379607, stance_ankle: 1.0082058675158267, swing_ankle: 0.9765582395920414, hip_adduction: 1.0051209258150753}
    pd_gains:
      upper_body: {kp: 36.85457206628754, kd: 1.0763475213829732}
      inter_leg: {kp: 28.069258902243746, kd: 0.26958815900763516}
      stance_knee: {kp: 39.59934474652142, kd: 1.272003645650981}
      swing_knee: {kp: 2.645979637634608, kd: 0.06194163973457108}
      stance_ankle: {kp: 34.44977548892769, kd: 0.45061851695085353}
      swing_ankle: {kp: 6.65613208234067, kd: 0.4176814721743905}
      hip_adduction: {kp: 15.593775385285907, kd: 1.085689591731316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13965761566088092, phi_a_st: 0.09357692220611734, dphi_b: -0.15975672848761385, dphi_k_st: 0.08126045733588125, dphi_k_sw: 0.08703429270315784, dphi_a_st: -0.046770251265829545, bias: -0.23416492305456982}
      inter_leg: {phi_t_st: 0.15380572781480775, phi_il: 0.06981394851628767, phi_k_st: 0.028742448645357157, phi_k_sw: -0.07513628291179832, phi_a_st: 0.02317281911973415, dphi_il: -0.2817669264572001, bias: 0.7230809993753684}
      stance_knee: {phi_k_st: -0.09917364866819522, dphi_k_st: 0.08233631860162559, bias: 0.11066836894396666}
      swing_knee: {phi_k_sw: 0.07444650799411187, dphi_k_sw: -0.05100353510607889, bias: -0.08803466345877292}
      stance_ankle: {phi_b: -0.010232589536202626, phi_k_st: -0.07596859583169199, phi_a_st: 0.17751225984453034, phi_a_sw: 0.09788502473018568, dphi_t_st: 0.03827682064807179, dphi_il: 0.06806697812884545, dphi_k_st: -0.10983175995862328, dphi_a_st: 0.0025776000777937764, dphi_a_sw: 0.06064087026485589, bias: -0.4033873328671519}
      swing_ankle: {phi_a_sw: -0.05747724555835981, dphi_a_sw: 0.08878633988377274, bias: -0.02047271174513441}
      hip_adduction: {phi_a_st: 0.06388236683451742, dphi_a_st: 0.11568535392666097, phi_roll: -0.03564982496722843, phi_yaw: -0.08080340804093684, phi_add: 0.09290675425291532, dphi_roll: 0.27785303409334894, dphi_yaw: 0.05704905120447922, dphi_add: 0.07177865763380673, bias: 0.16526880671209757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9712208320555388, inter_leg: 1.1388499201946565, stance_knee: 0.9819977298689215, swing_knee: 1.0534498071854748, stance_ankle: 1.0166771858797983, swing_ankle: 0.974139922090971, hip_adduction: 1.0119597501162876}
    pd_gains:
      upper_body: {kp: 36.850413962952, kd: 1.0826699743518169}
      inter_leg: {kp: 28.062804127627626, kd: 0.2271573597765917}
      stance_knee: {kp: 39.58573282328256, kd: 1.2592890056831627}
      swing_knee: {kp: 2.642609413841934, kd: 0.053023339807069025}
      stance_ankle: {kp: 34.44893136499569, kd: 0.45173590289270427}
      swing_ankle: {kp: 6.675934978330789, kd: 0.41028498248614886}
      hip_adduction: {kp: 15.580245289609136, kd: 1.09178489057166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13163074167924502, phi_a_st: 0.10533583553894664, dphi_b: -0.15657133315651572, dphi_k_st: 0.055735277332226524, dphi_k_sw: 0.09539672995375093, dphi_a_st: -0.04928760080455819, bias: -0.2214505188883471}
      inter_leg: {phi_t_st: 0.16619294370786153, phi_il: 0.05892598789698987, phi_k_st: 0.025390082481376367, phi_k_sw: -0.0831607391409204, phi_a_st: 0.031646805376616134, dphi_il: -0.2810859999336627, bias: 0.7387476607227885}
      stance_knee: {phi_k_st: -0.10254193204663421, dphi_k_st: 0.04900277930206884, bias: 0.10357499870504748}
      swing_knee: {phi_k_sw: 0.08328107837718927, dphi_k_sw: -0.08811783860627652, bias: -0.09404458709046334}
      stance_ankle: {phi_b: -0.016743832466776916, phi_k_st: -0.04942659746757234, phi_a_st: 0.1672883696980609, phi_a_sw: 0.0937264221216012, dphi_t_st: 0.044612871251541474, dphi_il: 0.05064781107357942, dphi_k_st: -0.15843961144677537, dphi_a_st: 0.006273277026234566, dphi_a_sw: 0.04259858682739347, bias: -0.387554896860774}
      swing_ankle: {phi_a_sw: -0.0533374002325276, dphi_a_sw: 0.0757970835667663, bias: -0.02298594254678916}
      hip_adduction: {phi_a_st: 0.06048718945553465, dphi_a_st: 0.055725789639212986, phi_roll: -0.02996691762653126, phi_yaw: -0.08932961463982104, phi_add: 0.0968458235049257, dphi_roll: 0.29982605634094894, dphi_yaw: 0.051464993428730205, dphi_add: 0.07995013409619915, bias: 0.1654492325364179}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279923103501646, inter_leg: 1.15371948761066, stance_knee: 1.0147838912720901, swing_knee: 1.0391151983903513, stance_ankle: 1.016644909445548, swing_ankle: 0.9811445711028082, hip_adduction: 1.0047585155168917}
    pd_gains:
      upper_body: {kp: 36.870625941825004, kd: 1.1120466641868485}
      inter_leg: {kp: 28.08540135441995, kd: 0.22062660525892397}
      stance_knee: {kp: 39.58082898499783, kd: 1.2448493539705259}
      swing_knee: {kp: 2.6611713474846552, kd: 0.06263176801938626}
      stance_ankle: {kp: 34.434553631659156, kd: 0.44238333446153166}
      swing_ankle: {kp: 6.665339614337812, kd: 0.4146490348272561}
      hip_adduction: {kp: 15.584581326522601, kd: 1.0461791992267664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12052967850334179, phi_a_st: 0.08101856558119054, dphi_b: -0.15846820766501768, dphi_k_st: 0.0873185384813605, dphi_k_sw: 0.11765067567563253, dphi_a_st: -0.035579635836729594, bias: -0.2215565809792861}
      inter_leg: {phi_t_st: 0.13999166802683125, phi_il: 0.07729882225260686, phi_k_st: 0.03196060606001152, phi_k_sw: -0.08459417841110103, phi_a_st: 0.00906627187988375, dphi_il: -0.2911771229036922, bias: 0.7410050771756768}
      stance_knee: {phi_k_st: -0.11914309785717642, dphi_k_st: 0.02418079076784828, bias: 0.12146463705130767}
      swing_knee: {phi_k_sw: 0.10235438631338911, dphi_k_sw: -0.049018832217123304, bias: -0.08248685469839204}
      stance_ankle: {phi_b: -0.020480513663371544, phi_k_st: -0.052685491622859154, phi_a_st: 0.15332962373145145, phi_a_sw: 0.12130645735635698, dphi_t_st: 0.03068521759077357, dphi_il: 0.06886298903807539, dphi_k_st: -0.1731447764302414, dphi_a_st: 0.0013195477683365306, dphi_a_sw: 0.04902480427898547, bias: -0.40986149820858864}
      swing_ankle: {phi_a_sw: -0.09259193690685426, dphi_a_sw: 0.02912475821962922, bias: -0.03851637262158469}
      hip_adduction: {phi_a_st: 0.09105139763100199, dphi_a_st: 0.1180871094083235, phi_roll: -0.017335545901853662, phi_yaw: -0.0895487721473491, phi_add: 0.10370548374084329, dphi_roll: 0.32367273353334103, dphi_yaw: 0.05352865624299623, dphi_add: 0.06499654485536968, bias: 0.20410011024703376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9212615629916756, inter_leg: 1.1184394389740644, stance_knee: 0.9952358210945805, swing_knee: 1.0415751955357073, stance_ankle: 1.0102962857127449, swing_ankle: 0.9905865808480526, hip_adduction: 1.005594170239282}
    pd_gains:
      upper_body: {kp: 36.848500315355025, kd: 1.0748059150926281}
      inter_leg: {kp: 28.027052596698482, kd: 0.23388832860332223}
      stance_knee: {kp: 39.58407675414293, kd: 1.2573932411682738}
      swing_knee: {kp: 2.696545617695884, kd: 0.07106057144455347}
      stance_ankle: {kp: 34.379726328528385, kd: 0.48421512758676033}
      swing_ankle: {kp: 6.6668794174458865, kd: 0.42644299940814145}
      hip_adduction: {kp: 15.591479650715621, kd: 1.0886789881392338}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13180016987194557, phi_a_st: 0.09748571787002121, dphi_b: -0.15010415255273665, dphi_k_st: 0.07636040227612315, dphi_k_sw: 0.10759201569643956, dphi_a_st: -0.06050909378105393, bias: -0.22027580995411433}
      inter_leg: {phi_t_st: 0.16490921548281523, phi_il: 0.0646884917998592, phi_k_st: 0.037099163410161104, phi_k_sw: -0.07811200373395838, phi_a_st: -0.009078308222781155, dphi_il: -0.3109062340007921, bias: 0.7302225529996296}
      stance_knee: {phi_k_st: -0.08561957231578697, dphi_k_st: 0.04310638291358192, bias: 0.08533908606404438}
      swing_knee: {phi_k_sw: 0.10146073966470237, dphi_k_sw: -0.05953943629655151, bias: -0.12954680759064544}
      stance_ankle: {phi_b: -0.006509379679631146, phi_k_st: -0.06244499553446228, phi_a_st: 0.17277819932798963, phi_a_sw: 0.10197720055585777, dphi_t_st: 0.053908196710306916, dphi_il: 0.0560184240489016, dphi_k_st: -0.13418897968479324, dphi_a_st: 0.006174917131774711, dphi_a_sw: 0.058076226146504754, bias: -0.3912068061797042}
      swing_ankle: {phi_a_sw: -0.10475254673050778, dphi_a_sw: 0.015075335229881286, bias: -0.02172347974143701}
      hip_adduction: {phi_a_st: 0.09036251020585621, dphi_a_st: 0.03915197326234443, phi_roll: 0.01688381925369361, phi_yaw: -0.08929317628099603, phi_add: 0.08385313537321648, dphi_roll: 0.2692387058540746, dphi_yaw: 0.09919898098868718, dphi_add: 0.05964677905818999, bias: 0.20266181644579767}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9334230916278877, inter_leg: 1.1548238963135395, stance_knee: 0.9812681915831468, swing_knee: 1.0501583682042817, stance_ankle: 1.0072601400891856, swing_ankle: 0.9848976529134109, hip_adduction: 1.0184389225072783}
    pd_gains:
      upper_body: {kp: 36.8265695484614, kd: 1.1102112472711279}
      inter_leg: {kp: 28.005043166052484, kd: 0.2119527310896606}
      stance_knee: {kp: 39.591544695951605, kd: 1.2406241560077418}
      swing_knee: {kp: 2.669928035839055, kd: 0.06876845537366905}
      stance_ankle: {kp: 34.41985787975462, kd: 0.4574053824744883}
      swing_ankle: {kp: 6.678546297673708, kd: 0.4142804504881033}
      hip_adduction: {kp: 15.60200900796428, kd: 1.0580226802870984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12642088204077911, phi_a_st: 0.07712110494385492, dphi_b: -0.1587038275559169, dphi_k_st: 0.06925303113688465, dphi_k_sw: 0.1006042656519503, dphi_a_st: -0.037231390383737864, bias: -0.22554864591333218}
      inter_leg: {phi_t_st: 0.15560762676056006, phi_il: 0.08743708950551181, phi_k_st: 0.02778921999928172, phi_k_sw: -0.0679603604800394, phi_a_st: 0.03601869916774358, dphi_il: -0.29124923448529155, bias: 0.7015245116343745}
      stance_knee: {phi_k_st: -0.13450819364206987, dphi_k_st: 0.04748990334198415, bias: 0.11952315420441824}
      swing_knee: {phi_k_sw: 0.06315890681828944, dphi_k_sw: -0.07923180207837616, bias: -0.10461265493434994}
      stance_ankle: {phi_b: -0.003833567744126453, phi_k_st: -0.05817160507976355, phi_a_st: 0.17598914205980254, phi_a_sw: 0.11103148272622054, dphi_t_st: 0.004199017705826313, dphi_il: 0.0610225095583873, dphi_k_st: -0.17601231117131955, dphi_a_st: 0.008477849521334449, dphi_a_sw: 0.051744275942420405, bias: -0.40213855247328323}
      swing_ankle: {phi_a_sw: -0.09127460067657989, dphi_a_sw: 0.03039015001455605, bias: -0.04188448964478553}
      hip_adduction: {phi_a_st: 0.08420757151246042, dphi_a_st: 0.12765945924504177, phi_roll: 0.003113350420382088, phi_yaw: -0.11118332322944921, phi_add: 0.10779713367006319, dphi_roll: 0.3120598640993578, dphi_yaw: 0.07219936582057956, dphi_add: 0.07391912604280226, bias: 0.19957391827161655}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154152275688864, inter_leg: 1.140661259554905, stance_knee: 1.0289377425227286, swing_knee: 1.0615787648961645, stance_ankle: 1.0138888030117221, swing_ankle: 0.998713141227841, hip_adduction: 1.0014085966129056}
    pd_gains:
      upper_body: {kp: 36.862555760566224, kd: 1.106530874811743}
      inter_leg: {kp: 28.07100769745634, kd: 0.2679198287901103}
      stance_knee: {kp: 39.5895123864895, kd: 1.23586620758988}
      swing_knee: {kp: 2.695236376552888, kd: 0.044351574673968594}
      stance_ankle: {kp: 34.471212229112886, kd: 0.43997258972544623}
      swing_ankle: {kp: 6.672222738534761, kd: 0.4139828115457053}
      hip_adduction: {kp: 15.585302951125794, kd: 1.0804528488184812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14436173100005634, phi_a_st: 0.08155416202286118, dphi_b: -0.15196334654850746, dphi_k_st: 0.08816663374949156, dphi_k_sw: 0.08932430993193219, dphi_a_st: -0.08423128752185985, bias: -0.22744890470995757}
      inter_leg: {phi_t_st: 0.1438347022410375, phi_il: 0.07389892648561534, phi_k_st: 0.030514772898022686, phi_k_sw: -0.08520468578503783, phi_a_st: 0.01648046478617307, dphi_il: -0.2947312149594027, bias: 0.7034011134571938}
      stance_knee: {phi_k_st: -0.10663199278887889, dphi_k_st: 0.032592427281522375, bias: 0.12184373926517211}
      swing_knee: {phi_k_sw: 0.06461575593869129, dphi_k_sw: -0.047160108402177645, bias: -0.14916149704200202}
      stance_ankle: {phi_b: -0.012840532144915734, phi_k_st: -0.05062209124222607, phi_a_st: 0.1644749060869678, phi_a_sw: 0.11947488700210131, dphi_t_st: 0.015755828903097537, dphi_il: 0.07766956856055383, dphi_k_st: -0.13623924275217542, dphi_a_st: -0.011763175641643277, dphi_a_sw: 0.055548895277149055, bias: -0.4016163323664154}
      swing_ankle: {phi_a_sw: -0.045046997449050795, dphi_a_sw: 0.0226739617254247, bias: -0.01698422674355383}
      hip_adduction: {phi_a_st: 0.07828252566635446, dphi_a_st: 0.04104190986799156, phi_roll: -0.001464717775482354, phi_yaw: -0.09345541680180837, phi_add: 0.0845020008293757, dphi_roll: 0.2575353762463035, dphi_yaw: 0.06430400978435935, dphi_add: 0.05855658560040547, bias: 0.19079014243566517}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500074390967702, inter_leg: 1.1341467008375374, stance_knee: 0.9832227180626109, swing_knee: 1.047091640165888, stance_ankle: 1.013922930715382, swing_ankle: 0.9815951962641848, hip_adduction: 0.9968478449243586}
    pd_gains:
      upper_body: {kp: 36.85974299444149, kd: 1.1027218419931235}
      inter_leg: {kp: 28.023892396359557, kd: 0.20864770524721404}
      stance_knee: {kp: 39.603841490122015, kd: 1.2495372059986043}
      swing_knee: {kp: 2.6942904717663105, kd: 0.08089929625466241}
      stance_ankle: {kp: 34.42132566391316, kd: 0.42255892990202454}
      swing_ankle: {kp: 6.669724406691875, kd: 0.44885719668473945}
      hip_adduction: {kp: 15.582894113637748, kd: 1.0406437021626793}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12646907057022175, phi_a_st: 0.07096209203675102, dphi_b: -0.10083732846851508, dphi_k_st: 0.06151488403145521, dphi_k_sw: 0.09627263317548328, dphi_a_st: -0.03968602616221561, bias: -0.23568581003702518}
      inter_leg: {phi_t_st: 0.1396042119819794, phi_il: 0.02404075758214087, phi_k_st: 0.03418808718698912, phi_k_sw: -0.062025000917219145, phi_a_st: 0.03418843005887724, dphi_il: -0.28896947935021555, bias: 0.7126072714621113}
      stance_knee: {phi_k_st: -0.10491916132578934, dphi_k_st: 0.03945001252031641, bias: 0.1230683878562583}
      swing_knee: {phi_k_sw: 0.054407023719566024, dphi_k_sw: -0.07107071702277976, bias: -0.12348292628196157}
      stance_ankle: {phi_b: -0.0008818342778131894, phi_k_st: -0.049401205805285266, phi_a_st: 0.1584988169670603, phi_a_sw: 0.11202867951914534, dphi_t_st: 0.009179727961089349, dphi_il: 0.04944617007147531, dphi_k_st: -0.11582447149345705, dphi_a_st: -0.002950172385119865, dphi_a_sw: 0.056387697466138094, bias: -0.4088570763413778}
      swing_ankle: {phi_a_sw: -0.087584025213424, dphi_a_sw: 0.017992121127027406, bias: -0.045494010886308285}
      hip_adduction: {phi_a_st: 0.05045167322483185, dphi_a_st: 0.12948278871213154, phi_roll: 0.005337302310868512, phi_yaw: -0.08672155789370704, phi_add: 0.1107338736678914, dphi_roll: 0.3147016508375949, dphi_yaw: 0.08156258989986336, dphi_add: 0.07746799502655594, bias: 0.19159972317493099}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154152275688864, inter_leg: 1.1570421260480541, stance_knee: 0.9843569560265317, swing_knee: 1.0615787648961645, stance_ankle: 0.9962389603018402, swing_ankle: 1.002225173965595, hip_adduction: 0.9989553039196587}
    pd_gains:
      upper_body: {kp: 36.86287226991749, kd: 1.106530874811743}
      inter_leg: {kp: 28.06090330437457, kd: 0.2679198287901103}
      stance_knee: {kp: 39.58028917096773, kd: 1.2542923106035657}
      swing_knee: {kp: 2.695236376552888, kd: 0.06411514150005312}
      stance_ankle: {kp: 34.38388634766853, kd: 0.43997258972544623}
      swing_ankle: {kp: 6.672222738534761, kd: 0.41532936638662754}
      hip_adduction: {kp: 15.585302951125794, kd: 1.0572189419217235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14022397956982008, phi_a_st: 0.08155416202286118, dphi_b: -0.14602844916145766, dphi_k_st: 0.07293784470599174, dphi_k_sw: 0.10292393290054415, dphi_a_st: -0.03929209249543557, bias: -0.22175007629140076}
      inter_leg: {phi_t_st: 0.1438347022410375, phi_il: 0.06629390452889186, phi_k_st: 0.023468869718058758, phi_k_sw: -0.052133502833110225, phi_a_st: 0.01648046478617307, dphi_il: -0.28913181251581466, bias: 0.7055802215902446}
      stance_knee: {phi_k_st: -0.13638338470131675, dphi_k_st: 0.04144039119602597, bias: 0.116321755083462}
      swing_knee: {phi_k_sw: 0.06839230174804066, dphi_k_sw: -0.0550140935117288, bias: -0.14916149704200202}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.04392432824398075, phi_a_st: 0.1800947472771704, phi_a_sw: 0.12045717330399106, dphi_t_st: 0.015755828903097537, dphi_il: 0.05543015965919049, dphi_k_st: -0.14544776521950828, dphi_a_st: -0.011763175641643277, dphi_a_sw: 0.055548895277149055, bias: -0.40681326250840555}
      swing_ankle: {phi_a_sw: -0.08818723661425686, dphi_a_sw: 0.0226739617254247, bias: -0.01698422674355383}
      hip_adduction: {phi_a_st: 0.08307937042304202, dphi_a_st: 0.04660381755442207, phi_roll: -0.0026869330775009027, phi_yaw: -0.10581318435870321, phi_add: 0.12812904894599367, dphi_roll: 0.3174858952785763, dphi_yaw: 0.06502207617378686, dphi_add: 0.05855658560040547, bias: 0.19649026469855357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919850720528435, inter_leg: 1.1435465831494127, stance_knee: 1.0023342853576325, swing_knee: 1.0538265300245704, stance_ankle: 1.0136039814355484, swing_ankle: 1.0001692690079595, hip_adduction: 0.986642436677309}
    pd_gains:
      upper_body: {kp: 36.82722471936414, kd: 1.0862716751989798}
      inter_leg: {kp: 28.07797008229423, kd: 0.2723332222600542}
      stance_knee: {kp: 39.5871020367221, kd: 1.2561266347547335}
      swing_knee: {kp: 2.6881299720171525, kd: 0.04977279956207242}
      stance_ankle: {kp: 34.3810794457573, kd: 0.4307426219134458}
      swing_ankle: {kp: 6.678110366173819, kd: 0.419746058736818}
      hip_adduction: {kp: 15.57668068568674, kd: 1.056816074250255}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13119409344058217, phi_a_st: 0.0790468203752704, dphi_b: -0.1683097434476709, dphi_k_st: 0.09266160399379213, dphi_k_sw: 0.10076554086751657, dphi_a_st: -0.06141143221017442, bias: -0.22257512803448937}
      inter_leg: {phi_t_st: 0.15190918936400627, phi_il: 0.05921822437560903, phi_k_st: 0.02712767578854861, phi_k_sw: -0.08470473485902896, phi_a_st: 0.04053835521321824, dphi_il: -0.3183794091292356, bias: 0.7254762820242089}
      stance_knee: {phi_k_st: -0.11977692762242974, dphi_k_st: 0.02977852592089401, bias: 0.10347506539022056}
      swing_knee: {phi_k_sw: 0.08786497802403395, dphi_k_sw: -0.06193671283422664, bias: -0.08081051763846289}
      stance_ankle: {phi_b: -0.003817861312452182, phi_k_st: -0.044715165321689926, phi_a_st: 0.17904881716636026, phi_a_sw: 0.11345320372890856, dphi_t_st: 0.052330191056418125, dphi_il: 0.043189085737397215, dphi_k_st: -0.15905828536245725, dphi_a_st: 0.0026680596222249456, dphi_a_sw: 0.06750966342272419, bias: -0.38790977565549417}
      swing_ankle: {phi_a_sw: -0.11383400107570579, dphi_a_sw: 0.03756049616081067, bias: -0.0362835457263043}
      hip_adduction: {phi_a_st: 0.08731042215595315, dphi_a_st: 0.05806192145967305, phi_roll: -0.008189234387348091, phi_yaw: -0.07997538987835667, phi_add: 0.1161681462448167, dphi_roll: 0.2910313161130054, dphi_yaw: 0.08113256965375483, dphi_add: 0.05976638787259718, bias: 0.19581717834950388}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9586156987242356, inter_leg: 1.1290771397308912, stance_knee: 0.9794350596164368, swing_knee: 1.0199028750209889, stance_ankle: 0.9616117647981596, swing_ankle: 0.9979678533723961, hip_adduction: 0.9779011136238455}
    pd_gains:
      upper_body: {kp: 36.887566037390314, kd: 1.1311013098700289}
      inter_leg: {kp: 28.00301929187096, kd: 0.2300674422504977}
      stance_knee: {kp: 39.61058437882498, kd: 1.3040705674262234}
      swing_knee: {kp: 2.664037451530823, kd: 0.07738166557773937}
      stance_ankle: {kp: 34.414016969280574, kd: 0.4428662673094793}
      swing_ankle: {kp: 6.664451992810864, kd: 0.4280029464915191}
      hip_adduction: {kp: 15.61263706093661, kd: 1.1303213248185615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14070705286702517, phi_a_st: 0.08045099371561797, dphi_b: -0.12496178926508991, dphi_k_st: 0.06682404047454044, dphi_k_sw: 0.08639564434039211, dphi_a_st: -0.059190241205412254, bias: -0.22313764420181445}
      inter_leg: {phi_t_st: 0.1510721125157797, phi_il: 0.06798342557269214, phi_k_st: 0.05850000345035935, phi_k_sw: -0.070597262227817, phi_a_st: 0.007281458869014484, dphi_il: -0.2793078170589491, bias: 0.7293035427133628}
      stance_knee: {phi_k_st: -0.130818975980751, dphi_k_st: 0.07995611979066564, bias: 0.12344847430683403}
      swing_knee: {phi_k_sw: 0.07402897513339499, dphi_k_sw: -0.06805586856559862, bias: -0.08926556690078448}
      stance_ankle: {phi_b: -0.004010712957577924, phi_k_st: -0.0671516757209565, phi_a_st: 0.17404848695202746, phi_a_sw: 0.1195125913410166, dphi_t_st: 0.052026686337221045, dphi_il: 0.0654676626932873, dphi_k_st: -0.17679400815524668, dphi_a_st: -0.0004720555226138004, dphi_a_sw: 0.057169323796077226, bias: -0.38558987055489113}
      swing_ankle: {phi_a_sw: -0.039864040176128525, dphi_a_sw: 0.003696680179038417, bias: -0.03355040773847585}
      hip_adduction: {phi_a_st: 0.08117945766167424, dphi_a_st: 0.039623426396569954, phi_roll: -0.027043914216319378, phi_yaw: -0.1026492416183027, phi_add: 0.10558132808158734, dphi_roll: 0.28395879580960726, dphi_yaw: 0.04642428633381977, dphi_add: 0.06664707892240457, bias: 0.16198830551662272}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309697747535739, inter_leg: 1.1040450647786322, stance_knee: 1.0164285589744912, swing_knee: 1.0458502703160828, stance_ankle: 0.9883472610405478, swing_ankle: 0.9908285382436793, hip_adduction: 0.9990313156953045}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.11768133674973}
      inter_leg: {kp: 28.08449556047401, kd: 0.22172064949288778}
      stance_knee: {kp: 39.589874530448796, kd: 1.24938594825135}
      swing_knee: {kp: 2.6647292339615714, kd: 0.06016576887016613}
      stance_ankle: {kp: 34.43866318442176, kd: 0.4339231977785264}
      swing_ankle: {kp: 6.669865202566632, kd: 0.42719759830646825}
      hip_adduction: {kp: 15.593648252045131, kd: 1.0539858791656047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236369938505866, phi_a_st: 0.07065311838006831, dphi_b: -0.14644850806137003, dphi_k_st: 0.08893860899103107, dphi_k_sw: 0.0952402655949802, dphi_a_st: -0.09278024938599613, bias: -0.22223743761017115}
      inter_leg: {phi_t_st: 0.15557065612863188, phi_il: 0.07511998720258618, phi_k_st: 0.033030985549239174, phi_k_sw: -0.05408230851391722, phi_a_st: 0.026801147159986945, dphi_il: -0.2935922002112372, bias: 0.73546329341297}
      stance_knee: {phi_k_st: -0.13773849322579246, dphi_k_st: 0.041420928383871784, bias: 0.1081116267415384}
      swing_knee: {phi_k_sw: 0.05778973945443988, dphi_k_sw: -0.056153344160437504, bias: -0.11889481103538838}
      stance_ankle: {phi_b: -0.011586956057602283, phi_k_st: -0.053602449246232885, phi_a_st: 0.1673304572847611, phi_a_sw: 0.12022194356997479, dphi_t_st: 0.026118548196554157, dphi_il: 0.05518487703197354, dphi_k_st: -0.16696407681505207, dphi_a_st: 0.007450170819933733, dphi_a_sw: 0.053775668469647306, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.0971159291295742, dphi_a_sw: 0.031403106298506595, bias: -0.03563349079586839}
      hip_adduction: {phi_a_st: 0.07804304468584126, dphi_a_st: 0.06209761245931186, phi_roll: -0.00325462950745918, phi_yaw: -0.10340667534955615, phi_add: 0.10869399835660715, dphi_roll: 0.31782262433102404, dphi_yaw: 0.08296335752365822, dphi_add: 0.062018297593101325, bias: 0.1890077695423222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332908466449162, inter_leg: 1.141246872017322, stance_knee: 0.9868984514118382, swing_knee: 1.0786254230867904, stance_ankle: 1.0127200030065697, swing_ankle: 0.9772195282473352, hip_adduction: 1.0096248840061206}
    pd_gains:
      upper_body: {kp: 36.82899601294851, kd: 1.1091214256403497}
      inter_leg: {kp: 28.027636825300824, kd: 0.2643236321931813}
      stance_knee: {kp: 39.58471042263623, kd: 1.2635780234439236}
      swing_knee: {kp: 2.659266736341758, kd: 0.06660654160189598}
      stance_ankle: {kp: 34.37673566033499, kd: 0.468660304660532}
      swing_ankle: {kp: 6.669615594159728, kd: 0.41500715601018145}
      hip_adduction: {kp: 15.577485032854545, kd: 1.1072209756209996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13427636610267055, phi_a_st: 0.08309846942063272, dphi_b: -0.14213554748629326, dphi_k_st: 0.06897854010898449, dphi_k_sw: 0.11792466522461224, dphi_a_st: -0.0973523857141623, bias: -0.22506507759516753}
      inter_leg: {phi_t_st: 0.15103021892847512, phi_il: 0.08706344202542969, phi_k_st: 0.009069365110080763, phi_k_sw: -0.07493814645260342, phi_a_st: 0.04289786772680129, dphi_il: -0.2597303881768136, bias: 0.7380476809279688}
      stance_knee: {phi_k_st: -0.13708397423203145, dphi_k_st: 0.040571676007897586, bias: 0.12212938776867005}
      swing_knee: {phi_k_sw: 0.05547311211536633, dphi_k_sw: -0.07140602433504636, bias: -0.09519986416087936}
      stance_ankle: {phi_b: -0.022754984930053495, phi_k_st: -0.05352136048073409, phi_a_st: 0.16710541069672813, phi_a_sw: 0.13058951913118125, dphi_t_st: 0.011995498743429006, dphi_il: 0.06857090359440714, dphi_k_st: -0.15456887056461405, dphi_a_st: 0.0061290091938215946, dphi_a_sw: 0.04841728856119071, bias: -0.3984909508466946}
      swing_ankle: {phi_a_sw: -0.04943767400730944, dphi_a_sw: 0.07729986346271443, bias: -0.025406758632528746}
      hip_adduction: {phi_a_st: 0.016688788999754702, dphi_a_st: 0.12977593367057227, phi_roll: 0.0031558965544799407, phi_yaw: -0.11549898340149142, phi_add: 0.0937345230768751, dphi_roll: 0.31038598244665383, dphi_yaw: 0.07569521845621183, dphi_add: 0.08352200514302104, bias: 0.1894170853080441}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309697747535739, inter_leg: 1.1575196311829261, stance_knee: 0.9889503416926437, swing_knee: 1.02852808033499, stance_ankle: 0.9883472610405478, swing_ankle: 0.9770146840482188, hip_adduction: 1.003292353546103}
    pd_gains:
      upper_body: {kp: 36.86670424103338, kd: 1.11768133674973}
      inter_leg: {kp: 28.02088747532056, kd: 0.22172064949288778}
      stance_knee: {kp: 39.589874530448796, kd: 1.2481773817113653}
      swing_knee: {kp: 2.719653834229684, kd: 0.07080344778773856}
      stance_ankle: {kp: 34.41507601465777, kd: 0.4458311263244284}
      swing_ankle: {kp: 6.679383297142974, kd: 0.41381966882672444}
      hip_adduction: {kp: 15.606403482550927, kd: 1.059106365488185}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1430633494833307, phi_a_st: 0.07921638823165628, dphi_b: -0.14644850806137003, dphi_k_st: 0.0770916650053717, dphi_k_sw: 0.10282421773859399, dphi_a_st: -0.09178721757140505, bias: -0.23099846718652942}
      inter_leg: {phi_t_st: 0.15557065612863188, phi_il: 0.0712696366281164, phi_k_st: 0.027501719118770085, phi_k_sw: -0.05408230851391722, phi_a_st: -0.003364168331130408, dphi_il: -0.2935922002112372, bias: 0.7315849539910314}
      stance_knee: {phi_k_st: -0.12603644889068247, dphi_k_st: 0.041420928383871784, bias: 0.12848378289401258}
      swing_knee: {phi_k_sw: 0.08846210593208356, dphi_k_sw: -0.05363364396855334, bias: -0.11889481103538838}
      stance_ankle: {phi_b: -0.006361394673080422, phi_k_st: -0.07707014832092053, phi_a_st: 0.18250573476576873, phi_a_sw: 0.12022194356997479, dphi_t_st: 0.029891233853058512, dphi_il: 0.06909525343097583, dphi_k_st: -0.17851452856775896, dphi_a_st: 0.007450170819933733, dphi_a_sw: 0.06581246321410716, bias: -0.4089987390916613}
      swing_ankle: {phi_a_sw: -0.08572184235509896, dphi_a_sw: 0.012900892995210213, bias: -0.04659204466501364}
      hip_adduction: {phi_a_st: 0.07690424711337591, dphi_a_st: 0.04863637046025799, phi_roll: -0.00325462950745918, phi_yaw: -0.09240714827071496, phi_add: 0.09726574034240623, dphi_roll: 0.2841699910597449, dphi_yaw: 0.047863304247400935, dphi_add: 0.062018297593101325, bias: 0.19652518223917131}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371075245683, inter_leg: 1.1118354010708371, stance_knee: 0.9882529113164094, swing_knee: 1.0677068598362227, stance_ankle: 1.017575714870182, swing_ankle: 1.0083276069713485, hip_adduction: 1.008937045353616}
    pd_gains:
      upper_body: {kp: 36.86559072104682, kd: 1.0748325757121753}
      inter_leg: {kp: 28.019937859975, kd: 0.24320925060152596}
      stance_knee: {kp: 39.596836105314694, kd: 1.2641217643301363}
      swing_knee: {kp: 2.6903772300150184, kd: 0.09156213697527868}
      stance_ankle: {kp: 34.373143624170574, kd: 0.485382384458155}
      swing_ankle: {kp: 6.66082171359915, kd: 0.4460623452155338}
      hip_adduction: {kp: 15.597151054127373, kd: 1.0849008288870166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14068156004545626, phi_a_st: 0.08530718489797748, dphi_b: -0.1413362768850338, dphi_k_st: 0.07556270842719247, dphi_k_sw: 0.11689371305854158, dphi_a_st: -0.0437688054791709, bias: -0.22553768371941427}
      inter_leg: {phi_t_st: 0.13774881746433773, phi_il: 0.07264924102803132, phi_k_st: 0.023298305829143266, phi_k_sw: -0.06413387639138952, phi_a_st: 0.0024585845186159685, dphi_il: -0.28750974045077166, bias: 0.7283806746838967}
      stance_knee: {phi_k_st: -0.12656673090145854, dphi_k_st: 0.049067122912462555, bias: 0.1177064255260695}
      swing_knee: {phi_k_sw: 0.09745040765009602, dphi_k_sw: -0.06724078825603926, bias: -0.14272112437127957}
      stance_ankle: {phi_b: -0.025819773128823054, phi_k_st: -0.05473338804619035, phi_a_st: 0.1733423793428652, phi_a_sw: 0.10537647219815975, dphi_t_st: 0.06318258591243386, dphi_il: 0.05840832138330636, dphi_k_st: -0.16351754140787045, dphi_a_st: 0.0057723846452889735, dphi_a_sw: 0.041872649967686346, bias: -0.4015607753318685}
      swing_ankle: {phi_a_sw: -0.0715890635051111, dphi_a_sw: 0.017894996543922972, bias: -0.026677793636574746}
      hip_adduction: {phi_a_st: 0.07642616599568733, dphi_a_st: 0.04349301432508161, phi_roll: -0.00037460819556309937, phi_yaw: -0.08222660581434488, phi_add: 0.10848526030249833, dphi_roll: 0.2695837092929327, dphi_yaw: 0.09533185383929191, dphi_add: 0.07821062198165066, bias: 0.19185301553922274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234135452916579, inter_leg: 1.1122634678973669, stance_knee: 1.0147571971361908, swing_knee: 1.0775872951612897, stance_ankle: 1.0150194819666662, swing_ankle: 0.9788975206627375, hip_adduction: 1.0036012914084018}
    pd_gains:
      upper_body: {kp: 36.83255960776639, kd: 1.0797979386908658}
      inter_leg: {kp: 28.025213508114316, kd: 0.27291881105600396}
      stance_knee: {kp: 39.597466199227426, kd: 1.2554649708721293}
      swing_knee: {kp: 2.661622282144914, kd: 0.05863201299669913}
      stance_ankle: {kp: 34.38041750385359, kd: 0.4291961918045566}
      swing_ankle: {kp: 6.670593125756266, kd: 0.4149156893220571}
      hip_adduction: {kp: 15.594564356398115, kd: 1.056828904467656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12024613069593808, phi_a_st: 0.04719369208962103, dphi_b: -0.14480187198933644, dphi_k_st: 0.08379889033189544, dphi_k_sw: 0.09083418722460998, dphi_a_st: -0.08557247715588961, bias: -0.21873678916577746}
      inter_leg: {phi_t_st: 0.15452154436854318, phi_il: 0.05499857929080086, phi_k_st: 0.010458328673446003, phi_k_sw: -0.07071536729342952, phi_a_st: 0.037361327911651566, dphi_il: -0.2988679764993781, bias: 0.7430185934091478}
      stance_knee: {phi_k_st: -0.11230687122174035, dphi_k_st: 0.03220008200170553, bias: 0.11753148542141467}
      swing_knee: {phi_k_sw: 0.10833312578324324, dphi_k_sw: -0.05557408797363303, bias: -0.10406003435059108}
      stance_ankle: {phi_b: -0.0262086572639562, phi_k_st: -0.048538655201476565, phi_a_st: 0.15799947507735823, phi_a_sw: 0.13294685278568918, dphi_t_st: 0.04024025715254715, dphi_il: 0.07786869226672054, dphi_k_st: -0.15553044829284807, dphi_a_st: -0.022292146252949757, dphi_a_sw: 0.05075597728314539, bias: -0.42100183522840195}
      swing_ankle: {phi_a_sw: -0.05144060339099813, dphi_a_sw: 0.019800106575677837, bias: -0.022821886368386658}
      hip_adduction: {phi_a_st: 0.015017265448701588, dphi_a_st: 0.12744125464372208, phi_roll: -0.01803909524070279, phi_yaw: -0.0815898898933692, phi_add: 0.1067401386498179, dphi_roll: 0.2820176950721101, dphi_yaw: 0.08283404903974921, dphi_add: 0.08058706978984734, bias: 0.18757465705084841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214396128859723, inter_leg: 1.1524879040092069, stance_knee: 0.9878202560512811, swing_knee: 1.064569924792325, stance_ankle: 1.0108475227566038, swing_ankle: 0.9858242669067221, hip_adduction: 1.0007628860879607}
    pd_gains:
      upper_body: {kp: 36.824746053485285, kd: 1.0767059452289731}
      inter_leg: {kp: 28.025707637380112, kd: 0.25999664946346357}
      stance_knee: {kp: 39.5773303949143, kd: 1.2607246883763146}
      swing_knee: {kp: 2.6989227578563337, kd: 0.0729532642899016}
      stance_ankle: {kp: 34.38216716295503, kd: 0.43955231217956936}
      swing_ankle: {kp: 6.677968343837428, kd: 0.43792894448419023}
      hip_adduction: {kp: 15.558665803039222, kd: 1.054659675029137}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12536525091464237, phi_a_st: 0.09795753669775387, dphi_b: -0.13917726400718244, dphi_k_st: 0.07126598843531091, dphi_k_sw: 0.12238679049425166, dphi_a_st: -0.06490555835343555, bias: -0.23991655260258052}
      inter_leg: {phi_t_st: 0.13301216815878397, phi_il: 0.06752354081803033, phi_k_st: 0.03575008227699808, phi_k_sw: -0.07267069243976669, phi_a_st: -0.004248013495165658, dphi_il: -0.31317827876149534, bias: 0.7219363106901834}
      stance_knee: {phi_k_st: -0.0903264280308307, dphi_k_st: 0.044305182191286076, bias: 0.11195297491984947}
      swing_knee: {phi_k_sw: 0.06186634537296456, dphi_k_sw: -0.05353311160364775, bias: -0.15112949209137025}
      stance_ankle: {phi_b: -0.006580504225701511, phi_k_st: -0.049074443630862136, phi_a_st: 0.17581221249235182, phi_a_sw: 0.09763358738510382, dphi_t_st: 0.041453529872390094, dphi_il: 0.06585247308243411, dphi_k_st: -0.1264233261607767, dphi_a_st: -0.00400354129753649, dphi_a_sw: 0.049150335227645225, bias: -0.3971036959220481}
      swing_ankle: {phi_a_sw: -0.09786790878669772, dphi_a_sw: 0.07673646956946632, bias: -0.011993460975489006}
      hip_adduction: {phi_a_st: 0.0731609299079597, dphi_a_st: 0.10835069491527294, phi_roll: 0.016690281886007737, phi_yaw: -0.07310599580711133, phi_add: 0.11716524823142627, dphi_roll: 0.29184307246917646, dphi_yaw: 0.09992535513104106, dphi_add: 0.05738753976923591, bias: 0.1612027241266832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260273043363364, inter_leg: 1.1473360548246483, stance_knee: 1.0347372637576733, swing_knee: 1.0738285667014489, stance_ankle: 1.0182618375301407, swing_ankle: 0.9998884609417557, hip_adduction: 0.9944441125482566}
    pd_gains:
      upper_body: {kp: 36.86743898341389, kd: 1.0770117498618204}
      inter_leg: {kp: 28.023364307886737, kd: 0.2531667912220965}
      stance_knee: {kp: 39.576488012550925, kd: 1.2763809146187348}
      swing_knee: {kp: 2.6972526055274555, kd: 0.05455226724494763}
      stance_ankle: {kp: 34.40922460890857, kd: 0.42097032918522714}
      swing_ankle: {kp: 6.707882364817392, kd: 0.42122721828359044}
      hip_adduction: {kp: 15.600063073744534, kd: 1.1189417875404886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13862369950319867, phi_a_st: 0.08217795470626503, dphi_b: -0.13214306499167844, dphi_k_st: 0.0602761347103379, dphi_k_sw: 0.0921343548626679, dphi_a_st: -0.06897232072295, bias: -0.22358518717298498}
      inter_leg: {phi_t_st: 0.15036478281184418, phi_il: 0.06706578724066843, phi_k_st: 0.03757522985114922, phi_k_sw: -0.09142954424754778, phi_a_st: 0.03043015726526495, dphi_il: -0.28843668032285885, bias: 0.726579312526093}
      stance_knee: {phi_k_st: -0.11083016495898455, dphi_k_st: 0.028438870273249456, bias: 0.1024737412560851}
      swing_knee: {phi_k_sw: 0.0814668207079298, dphi_k_sw: -0.04771631786623485, bias: -0.07684092855746151}
      stance_ankle: {phi_b: -0.008117439938674573, phi_k_st: -0.0680066022015074, phi_a_st: 0.15676747962988458, phi_a_sw: 0.12359894112383896, dphi_t_st: 0.060711726315832895, dphi_il: 0.061511522907281665, dphi_k_st: -0.13931004603049923, dphi_a_st: 0.0008575453340421832, dphi_a_sw: 0.06167779261608353, bias: -0.38702379643395185}
      swing_ankle: {phi_a_sw: -0.055408540449466734, dphi_a_sw: 0.011510114562892533, bias: -0.04075579127381778}
      hip_adduction: {phi_a_st: 0.10410428510834248, dphi_a_st: 0.125799580718379, phi_roll: -0.014845045706374238, phi_yaw: -0.09671998268959094, phi_add: 0.11217212959481167, dphi_roll: 0.2757566676340821, dphi_yaw: 0.06044608469476899, dphi_add: 0.10242734915049082, bias: 0.18962687205920056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295496450760895, inter_leg: 1.1386752098545339, stance_knee: 0.9865209887804434, swing_knee: 1.0262238623867272, stance_ankle: 1.0159325656303388, swing_ankle: 0.9920347877388818, hip_adduction: 0.9938948137970358}
    pd_gains:
      upper_body: {kp: 36.8570813483912, kd: 1.1056161202295807}
      inter_leg: {kp: 28.021167064475243, kd: 0.23930023911524462}
      stance_knee: {kp: 39.60900641473274, kd: 1.289289397627394}
      swing_knee: {kp: 2.6742958447977583, kd: 0.0430557847618651}
      stance_ankle: {kp: 34.414014262509454, kd: 0.43587188992138143}
      swing_ankle: {kp: 6.666507814984498, kd: 0.4119153713514046}
      hip_adduction: {kp: 15.600619843049678, kd: 1.1167619022741155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14937728856593496, phi_a_st: 0.07332716589931873, dphi_b: -0.11728164723847594, dphi_k_st: 0.0650401036570458, dphi_k_sw: 0.07373295356418348, dphi_a_st: -0.09503296179655954, bias: -0.23022537563001338}
      inter_leg: {phi_t_st: 0.16836934699845857, phi_il: 0.07472730775911329, phi_k_st: 0.03530806782944737, phi_k_sw: -0.06213112030178058, phi_a_st: -0.002763540841561656, dphi_il: -0.28341156047888033, bias: 0.7334885446451491}
      stance_knee: {phi_k_st: -0.12837777703780984, dphi_k_st: 0.06002258470682274, bias: 0.12266721537463167}
      swing_knee: {phi_k_sw: 0.09194816134591291, dphi_k_sw: -0.04286461369546133, bias: -0.06712816963900509}
      stance_ankle: {phi_b: -0.0014716401538609493, phi_k_st: -0.07638351233043139, phi_a_st: 0.1385984356915443, phi_a_sw: 0.11623982763557322, dphi_t_st: 0.054895608959252044, dphi_il: 0.07528444225430536, dphi_k_st: -0.18417818481922765, dphi_a_st: -0.009766108228711316, dphi_a_sw: 0.05856617476874128, bias: -0.38034922824379197}
      swing_ankle: {phi_a_sw: -0.02802741888883116, dphi_a_sw: 0.01084735180838145, bias: -0.041463441876095034}
      hip_adduction: {phi_a_st: 0.07794730878925281, dphi_a_st: 0.02951409859310496, phi_roll: -0.02318251792417502, phi_yaw: -0.08954939917339527, phi_add: 0.09307496082931593, dphi_roll: 0.27885517305172414, dphi_yaw: 0.053365664922519374, dphi_add: 0.1017317189184686, bias: 0.1957168035493956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9155789229236763, inter_leg: 1.1382066113932081, stance_knee: 1.0273592890996381, swing_knee: 1.05778241358688, stance_ankle: 1.0069329756857845, swing_ankle: 1.0078736672513993, hip_adduction: 1.0033033071953157}
    pd_gains:
      upper_body: {kp: 36.85589801096444, kd: 1.0719645113960168}
      inter_leg: {kp: 28.067208545532587, kd: 0.24537566366177466}
      stance_knee: {kp: 39.59129619290137, kd: 1.2767823231548217}
      swing_knee: {kp: 2.693301554198956, kd: 0.06714923811580382}
      stance_ankle: {kp: 34.399611468769145, kd: 0.47168748772388286}
      swing_ankle: {kp: 6.671116246773606, kd: 0.4104940920053041}
      hip_adduction: {kp: 15.615274279743394, kd: 1.077698171804394}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1439213257777181, phi_a_st: 0.0802401621433687, dphi_b: -0.15177716740345368, dphi_k_st: 0.08692614565944229, dphi_k_sw: 0.10897427342594677, dphi_a_st: -0.04077792726915234, bias: -0.21872823133011052}
      inter_leg: {phi_t_st: 0.14261126487524162, phi_il: 0.06735754644676305, phi_k_st: 0.05145343415727523, phi_k_sw: -0.0771083185269576, phi_a_st: 0.008394134620843034, dphi_il: -0.2964397567090427, bias: 0.700845869529493}
      stance_knee: {phi_k_st: -0.12439149379938913, dphi_k_st: 0.041090565944345264, bias: 0.12552117654945713}
      swing_knee: {phi_k_sw: 0.07876899977164462, dphi_k_sw: -0.056568928825588866, bias: -0.1478377098948921}
      stance_ankle: {phi_b: -0.005494738464938898, phi_k_st: -0.04487427024577982, phi_a_st: 0.17280462868843535, phi_a_sw: 0.12144458811355716, dphi_t_st: 0.05333992094506549, dphi_il: 0.062326845536017424, dphi_k_st: -0.15180913133833107, dphi_a_st: -0.006792331853722105, dphi_a_sw: 0.0683183998732788, bias: -0.402582375412271}
      swing_ankle: {phi_a_sw: -0.039891787393663586, dphi_a_sw: 0.08129498119791935, bias: -0.016427214155884558}
      hip_adduction: {phi_a_st: 0.0721872840973575, dphi_a_st: 0.04514423001192189, phi_roll: 0.008627587258378427, phi_yaw: -0.09346565957110856, phi_add: 0.0856830003715128, dphi_roll: 0.30935684351176174, dphi_yaw: 0.057554820107079525, dphi_add: 0.07614800558495165, bias: 0.17120820743677725}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9493283205380837, inter_leg: 1.1572258361447654, stance_knee: 1.0297196436331024, swing_knee: 1.0489308077837987, stance_ankle: 0.9885851930815298, swing_ankle: 0.9655930719181864, hip_adduction: 1.0041672117711768}
    pd_gains:
      upper_body: {kp: 36.85573754378598, kd: 1.1224025303498288}
      inter_leg: {kp: 28.072416513835638, kd: 0.20393233513875578}
      stance_knee: {kp: 39.59558334334989, kd: 1.2522107375253915}
      swing_knee: {kp: 2.692004277143185, kd: 0.04936745180668906}
      stance_ankle: {kp: 34.37985281159424, kd: 0.4712062544883488}
      swing_ankle: {kp: 6.6750688592489, kd: 0.43289043406160477}
      hip_adduction: {kp: 15.60497316259666, kd: 1.095626305805033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13266252199942213, phi_a_st: 0.0676838068611648, dphi_b: -0.15020235838248105, dphi_k_st: 0.08313198505599699, dphi_k_sw: 0.08215697044683655, dphi_a_st: -0.036398285936386734, bias: -0.21800177009165925}
      inter_leg: {phi_t_st: 0.15622480883975384, phi_il: 0.07680420497481191, phi_k_st: 0.03182719639389738, phi_k_sw: -0.053737091886253814, phi_a_st: 0.03853289168247557, dphi_il: -0.2806545183696861, bias: 0.7203604430580139}
      stance_knee: {phi_k_st: -0.1372729446289946, dphi_k_st: 0.025356021092523117, bias: 0.11873542754713294}
      swing_knee: {phi_k_sw: 0.06658653288026026, dphi_k_sw: -0.06285807790701912, bias: -0.121123024789808}
      stance_ankle: {phi_b: -0.006892734450652237, phi_k_st: -0.03386926080777274, phi_a_st: 0.1833972324048529, phi_a_sw: 0.10526360469969293, dphi_t_st: 0.024570184969448933, dphi_il: 0.05075181310941432, dphi_k_st: -0.17374170536677752, dphi_a_st: -0.012803577407036536, dphi_a_sw: 0.049535316528354245, bias: -0.38778677541173556}
      swing_ankle: {phi_a_sw: -0.040032609090183933, dphi_a_sw: 0.07724912707116068, bias: -0.043893343446091825}
      hip_adduction: {phi_a_st: 0.11276992843364503, dphi_a_st: 0.11821504384843223, phi_roll: 0.0022056097071502384, phi_yaw: -0.07912080927053743, phi_add: 0.09445259258465924, dphi_roll: 0.3173598839813279, dphi_yaw: 0.04583002040663553, dphi_add: 0.06380089204693094, bias: 0.1906799759699071}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281121975216551, inter_leg: 1.1427507025670958, stance_knee: 0.9938659670545823, swing_knee: 1.0500209474013331, stance_ankle: 1.0203471360235765, swing_ankle: 1.0103154453531027, hip_adduction: 1.0015420453998665}
    pd_gains:
      upper_body: {kp: 36.857150934908944, kd: 1.0791108584018718}
      inter_leg: {kp: 28.024752217624577, kd: 0.26246928503995165}
      stance_knee: {kp: 39.5850706183219, kd: 1.2712115451671757}
      swing_knee: {kp: 2.6786442444990075, kd: 0.07632804752794839}
      stance_ankle: {kp: 34.428065902565024, kd: 0.4468360938652635}
      swing_ankle: {kp: 6.677819888361969, kd: 0.4433049273290717}
      hip_adduction: {kp: 15.579966851782643, kd: 1.125064984864199}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12804976167518908, phi_a_st: 0.08419934882769688, dphi_b: -0.11419217649775013, dphi_k_st: 0.08174544222348663, dphi_k_sw: 0.11130490234905598, dphi_a_st: -0.06602036092291594, bias: -0.2368750344728727}
      inter_leg: {phi_t_st: 0.16736699219776766, phi_il: 0.05978434934896019, phi_k_st: 0.03135800354813338, phi_k_sw: -0.08200040050351248, phi_a_st: 0.04087681071843053, dphi_il: -0.2915502900685176, bias: 0.7273605331821482}
      stance_knee: {phi_k_st: -0.10778560705102196, dphi_k_st: 0.04011988698377946, bias: 0.0881734687399145}
      swing_knee: {phi_k_sw: 0.08813979503199253, dphi_k_sw: -0.0038198887172078482, bias: -0.1377699099664536}
      stance_ankle: {phi_b: -0.00843088852598624, phi_k_st: -0.05194749810855351, phi_a_st: 0.15571537081925663, phi_a_sw: 0.1132228548314115, dphi_t_st: 0.00040697256105257963, dphi_il: 0.048275690700118154, dphi_k_st: -0.1353487826321808, dphi_a_st: 0.005845996600426594, dphi_a_sw: 0.056388562844240826, bias: -0.3888679374931581}
      swing_ankle: {phi_a_sw: -0.11168419328687297, dphi_a_sw: 0.020961561725389377, bias: -0.011798304461045022}
      hip_adduction: {phi_a_st: 0.06215085187206257, dphi_a_st: 0.04894978972567832, phi_roll: -0.021458286479484032, phi_yaw: -0.07952704966769437, phi_add: 0.10464359602382538, dphi_roll: 0.27426286552690965, dphi_yaw: 0.09232942227858158, dphi_add: 0.06761163153004818, bias: 0.15476121008751376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9430424698291432, inter_leg: 1.1299106673332646, stance_knee: 0.9885961531185327, swing_knee: 1.0738552418481342, stance_ankle: 1.01738035120904, swing_ankle: 0.9858303020166217, hip_adduction: 1.0062531160475663}
    pd_gains:
      upper_body: {kp: 36.847098530266194, kd: 1.0760816392702957}
      inter_leg: {kp: 28.01481397350787, kd: 0.22755507028307367}
      stance_knee: {kp: 39.582521745269524, kd: 1.2657456827624154}
      swing_knee: {kp: 2.688126062017016, kd: 0.08335550104026097}
      stance_ankle: {kp: 34.372080123255735, kd: 0.44919977777239134}
      swing_ankle: {kp: 6.674266188602466, kd: 0.45364573423309795}
      hip_adduction: {kp: 15.574094459490771, kd: 1.0818825892096107}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12574131859792223, phi_a_st: 0.09500949824483121, dphi_b: -0.14262547192026795, dphi_k_st: 0.08298791416283556, dphi_k_sw: 0.09621463729682497, dphi_a_st: -0.029767283748648413, bias: -0.22692146205727412}
      inter_leg: {phi_t_st: 0.1671109143679323, phi_il: 0.06453667728302993, phi_k_st: 0.029061604115410006, phi_k_sw: -0.045469584312610806, phi_a_st: 0.016467848028230727, dphi_il: -0.3047024746070635, bias: 0.7234288552786252}
      stance_knee: {phi_k_st: -0.0995054573587187, dphi_k_st: 0.03141771818466906, bias: 0.11203516582893604}
      swing_knee: {phi_k_sw: 0.07688819368125929, dphi_k_sw: -0.03784914643505813, bias: -0.14416335118119422}
      stance_ankle: {phi_b: 0.008120758893636794, phi_k_st: -0.05332071282808431, phi_a_st: 0.1776758361517013, phi_a_sw: 0.11699970095856409, dphi_t_st: 0.05174083837499463, dphi_il: 0.07028877017633499, dphi_k_st: -0.12260958980938158, dphi_a_st: 0.006492218077585508, dphi_a_sw: 0.047848863145136214, bias: -0.40575319387842956}
      swing_ankle: {phi_a_sw: -0.056314653701585095, dphi_a_sw: 0.08318896058672505, bias: -0.030364145365243532}
      hip_adduction: {phi_a_st: 0.07200145227180618, dphi_a_st: 0.04087530564852308, phi_roll: 0.00863175647515098, phi_yaw: -0.08588837967649843, phi_add: 0.06187613232787406, dphi_roll: 0.29110730014158037, dphi_yaw: 0.10010708671292533, dphi_add: 0.06523187516682388, bias: 0.19705974466352658}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9620453980197772, inter_leg: 1.1376798048463022, stance_knee: 1.0306218289926752, swing_knee: 1.0788836103086665, stance_ankle: 1.0199354382745969, swing_ankle: 0.9699853825141089, hip_adduction: 1.0068957502055884}
    pd_gains:
      upper_body: {kp: 36.85359120265618, kd: 1.0746996661660129}
      inter_leg: {kp: 28.026933872244214, kd: 0.25594440727054896}
      stance_knee: {kp: 39.590897626603095, kd: 1.262173748935672}
      swing_knee: {kp: 2.661837361214026, kd: 0.04516017580550669}
      stance_ankle: {kp: 34.37189176416935, kd: 0.46797623634545865}
      swing_ankle: {kp: 6.6723313490151686, kd: 0.41458115318791183}
      hip_adduction: {kp: 15.563467937294288, kd: 1.1041935050520746}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12640067127037244, phi_a_st: 0.05691126128821182, dphi_b: -0.13958640060866856, dphi_k_st: 0.04245651202330891, dphi_k_sw: 0.11517279775114614, dphi_a_st: -0.10180337621601647, bias: -0.22641916303706672}
      inter_leg: {phi_t_st: 0.14777461056393654, phi_il: 0.057425744717883254, phi_k_st: 0.007865108139369052, phi_k_sw: -0.06966188404869166, phi_a_st: 0.04287086208882268, dphi_il: -0.26880834607391446, bias: 0.7376111816236502}
      stance_knee: {phi_k_st: -0.10471252847272518, dphi_k_st: 0.024328567732665514, bias: 0.11851028268371257}
      swing_knee: {phi_k_sw: 0.1006393945484817, dphi_k_sw: -0.06518006882830293, bias: -0.09348412203422225}
      stance_ankle: {phi_b: -0.02812766627961423, phi_k_st: -0.06432385913401448, phi_a_st: 0.17537607332927402, phi_a_sw: 0.13323092076045265, dphi_t_st: 0.040254723349637436, dphi_il: 0.0680718912134651, dphi_k_st: -0.15757758199098876, dphi_a_st: -0.0016586575575102773, dphi_a_sw: 0.04790837981844913, bias: -0.4136101253528268}
      swing_ankle: {phi_a_sw: -0.051753201192607845, dphi_a_sw: 0.07967183280071526, bias: -0.03461559251506254}
      hip_adduction: {phi_a_st: 0.023909925867147405, dphi_a_st: 0.12587335243743325, phi_roll: 0.00145958531331746, phi_yaw: -0.08765619487739933, phi_add: 0.09695116607042101, dphi_roll: 0.27111446077853923, dphi_yaw: 0.09633730412778298, dphi_add: 0.08364118006766391, bias: 0.19816585709450052}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371601021816903, inter_leg: 1.1040450647786322, stance_knee: 0.9933227906692028, swing_knee: 1.071915471169508, stance_ankle: 1.0129730677324817, swing_ankle: 1.0020682781905683, hip_adduction: 0.9866775346720643}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.0759569759531624}
      inter_leg: {kp: 28.08449556047401, kd: 0.24923192680836553}
      stance_knee: {kp: 39.58369625885298, kd: 1.3014124965269227}
      swing_knee: {kp: 2.6599819081904843, kd: 0.075755584087184}
      stance_ankle: {kp: 34.40913055726485, kd: 0.4408915931155929}
      swing_ankle: {kp: 6.669865202566632, kd: 0.42968266557175433}
      hip_adduction: {kp: 15.61060298336301, kd: 1.1249092399605112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236369938505866, phi_a_st: 0.08975101385673742, dphi_b: -0.11806053572065364, dphi_k_st: 0.08893860899103107, dphi_k_sw: 0.0952402655949802, dphi_a_st: -0.09278024938599613, bias: -0.21920358185589736}
      inter_leg: {phi_t_st: 0.1603398144220528, phi_il: 0.0685028943671246, phi_k_st: 0.007693310979631173, phi_k_sw: -0.07975304811061455, phi_a_st: 0.05090263528508951, dphi_il: -0.2915438907491276, bias: 0.73546329341297}
      stance_knee: {phi_k_st: -0.10935404610840739, dphi_k_st: 0.07889005631687344, bias: 0.11687757689620454}
      swing_knee: {phi_k_sw: 0.07671903310284271, dphi_k_sw: -0.06725910389780138, bias: -0.08645170517754598}
      stance_ankle: {phi_b: -0.011586956057602283, phi_k_st: -0.06489517815710961, phi_a_st: 0.1673304572847611, phi_a_sw: 0.11396761624658701, dphi_t_st: 0.027873932457474708, dphi_il: 0.07382158976989932, dphi_k_st: -0.17774054725687083, dphi_a_st: -0.01607372392901562, dphi_a_sw: 0.057514135935625404, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.0971159291295742, dphi_a_sw: 0.009734430816719103, bias: -0.042765216857774194}
      hip_adduction: {phi_a_st: 0.07804304468584126, dphi_a_st: 0.06209761245931186, phi_roll: 0.006114784974135783, phi_yaw: -0.08125977955092772, phi_add: 0.1061970860853947, dphi_roll: 0.2958203838870334, dphi_yaw: 0.04389540380576302, dphi_add: 0.06285067385056003, bias: 0.1620922923873827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309697747535739, inter_leg: 1.1575196311829261, stance_knee: 0.9889503416926437, swing_knee: 1.0458502703160828, stance_ankle: 0.9883472610405478, swing_ankle: 0.972316021449921, hip_adduction: 1.003292353546103}
    pd_gains:
      upper_body: {kp: 36.82435272001505, kd: 1.11768133674973}
      inter_leg: {kp: 28.06194910454644, kd: 0.24452019018729268}
      stance_knee: {kp: 39.590147449722096, kd: 1.2481773817113653}
      swing_knee: {kp: 2.719653834229684, kd: 0.054400284951035174}
      stance_ankle: {kp: 34.44436136890289, kd: 0.4745960744157364}
      swing_ankle: {kp: 6.701307731036084, kd: 0.4379423993996726}
      hip_adduction: {kp: 15.570492876425787, kd: 1.059106365488185}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1430633494833307, phi_a_st: 0.07316160839693434, dphi_b: -0.1593082841906373, dphi_k_st: 0.0770916650053717, dphi_k_sw: 0.10282421773859399, dphi_a_st: -0.06426074376038873, bias: -0.22223743761017115}
      inter_leg: {phi_t_st: 0.15557065612863188, phi_il: 0.06692717215706574, phi_k_st: 0.0413086530302841, phi_k_sw: -0.08706032003092437, phi_a_st: 0.04193044459202685, dphi_il: -0.2864728532492542, bias: 0.7209628280039329}
      stance_knee: {phi_k_st: -0.13773849322579246, dphi_k_st: 0.041420928383871784, bias: 0.11574632467653777}
      swing_knee: {phi_k_sw: 0.08081139102820331, dphi_k_sw: -0.07250739171243835, bias: -0.11889481103538838}
      stance_ankle: {phi_b: -0.0016823330270819693, phi_k_st: -0.03351333663339619, phi_a_st: 0.18250573476576873, phi_a_sw: 0.11038711138189272, dphi_t_st: 0.05078338411541217, dphi_il: 0.06601802706569536, dphi_k_st: -0.16696407681505207, dphi_a_st: -0.009918932840224482, dphi_a_sw: 0.06859992092973281, bias: -0.4089987390916613}
      swing_ankle: {phi_a_sw: -0.04042064255935862, dphi_a_sw: 0.07884007043352836, bias: -0.043037482505045785}
      hip_adduction: {phi_a_st: 0.0836847474777057, dphi_a_st: 0.11654279581323987, phi_roll: -0.029578604066080334, phi_yaw: -0.10340667534955615, phi_add: 0.09002697002659993, dphi_roll: 0.3172949993098048, dphi_yaw: 0.044980084743829134, dphi_add: 0.07368713635724289, bias: 0.19652518223917131}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523504810034374, inter_leg: 1.1261123249344103, stance_knee: 0.9918757589999206, swing_knee: 1.0546734991606384, stance_ankle: 1.0143328184399576, swing_ankle: 0.9986530216380691, hip_adduction: 0.992115609916178}
    pd_gains:
      upper_body: {kp: 36.828339760981514, kd: 1.0774030483750612}
      inter_leg: {kp: 28.080889681551177, kd: 0.24251220525069841}
      stance_knee: {kp: 39.58597977374315, kd: 1.258167273194598}
      swing_knee: {kp: 2.6678703064284823, kd: 0.07080344778773856}
      stance_ankle: {kp: 34.38911459711602, kd: 0.4458311263244284}
      swing_ankle: {kp: 6.669132247271719, kd: 0.42193506519693896}
      hip_adduction: {kp: 15.606403482550927, kd: 1.1062767593342433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1339162318756581, phi_a_st: 0.08245129609680828, dphi_b: -0.12162618820628342, dphi_k_st: 0.0608262453910933, dphi_k_sw: 0.10193866389961047, dphi_a_st: -0.06911998097128362, bias: -0.23099846718652942}
      inter_leg: {phi_t_st: 0.16173365118500796, phi_il: 0.0712696366281164, phi_k_st: 0.027501719118770085, phi_k_sw: -0.06250138313449342, phi_a_st: -0.003364168331130408, dphi_il: -0.3122864054761891, bias: 0.7315849539910314}
      stance_knee: {phi_k_st: -0.12603644889068247, dphi_k_st: 0.061710094033011254, bias: 0.12848378289401258}
      swing_knee: {phi_k_sw: 0.08846210593208356, dphi_k_sw: -0.05363364396855334, bias: -0.07968789445396142}
      stance_ankle: {phi_b: -0.007918214226535426, phi_k_st: -0.04405881740294905, phi_a_st: 0.17682090825431496, phi_a_sw: 0.1094206529585773, dphi_t_st: 0.04110360664807218, dphi_il: 0.0438896251228795, dphi_k_st: -0.15116558932443727, dphi_a_st: -0.012954036341742307, dphi_a_sw: 0.06581246321410716, bias: -0.3885562316833039}
      swing_ankle: {phi_a_sw: -0.12536026251592872, dphi_a_sw: 0.012900892995210213, bias: -0.04537541883462769}
      hip_adduction: {phi_a_st: 0.07690424711337591, dphi_a_st: 0.056280396666341215, phi_roll: 0.019002045350803812, phi_yaw: -0.09240714827071496, phi_add: 0.12154974179355277, dphi_roll: 0.2814096372231426, dphi_yaw: 0.047863304247400935, dphi_add: 0.06413730713352687, bias: 0.1724825862738842}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.954997303876887, inter_leg: 1.1468616695958838, stance_knee: 1.0082053899763441, swing_knee: 1.0483951635299666, stance_ankle: 0.9750029988608121, swing_ankle: 0.9751929097670652, hip_adduction: 1.0048201349061348}
    pd_gains:
      upper_body: {kp: 36.85806606100532, kd: 1.0882182828393392}
      inter_leg: {kp: 28.008885192247973, kd: 0.2772150272173885}
      stance_knee: {kp: 39.572881732132565, kd: 1.2562917213113796}
      swing_knee: {kp: 2.6715286965900122, kd: 0.05209228561118209}
      stance_ankle: {kp: 34.44648395057646, kd: 0.4223215557934065}
      swing_ankle: {kp: 6.675783815744712, kd: 0.40943659094369955}
      hip_adduction: {kp: 15.600199918385632, kd: 1.0775382563223808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11833533612568355, phi_a_st: 0.06915009171567406, dphi_b: -0.14294630222589816, dphi_k_st: 0.08860915558286343, dphi_k_sw: 0.09652899156209406, dphi_a_st: -0.06339701154633304, bias: -0.245126270906257}
      inter_leg: {phi_t_st: 0.14990468156745548, phi_il: 0.032459379236032815, phi_k_st: 0.02097692058638822, phi_k_sw: -0.08379990020013191, phi_a_st: 0.08212542489879668, dphi_il: -0.2961278375128278, bias: 0.7292350441995579}
      stance_knee: {phi_k_st: -0.12551733446689436, dphi_k_st: 0.0811435486460714, bias: 0.10921049888998596}
      swing_knee: {phi_k_sw: 0.10932456202618054, dphi_k_sw: -0.050998883145286625, bias: -0.09363149886125922}
      stance_ankle: {phi_b: 0.009521811474442272, phi_k_st: -0.06733047766770661, phi_a_st: 0.1642807584969653, phi_a_sw: 0.12116177181355253, dphi_t_st: 0.010657702858029394, dphi_il: 0.07572224401822135, dphi_k_st: -0.14898102593193155, dphi_a_st: -0.015577943146916346, dphi_a_sw: 0.061539497654921484, bias: -0.40086013937519155}
      swing_ankle: {phi_a_sw: -0.113123146693565, dphi_a_sw: 0.03374504373121578, bias: -0.06271162225099795}
      hip_adduction: {phi_a_st: 0.07628360053149291, dphi_a_st: 0.11497846621750463, phi_roll: -0.015704460675886246, phi_yaw: -0.0953319048005136, phi_add: 0.13499100479930007, dphi_roll: 0.2859578648068805, dphi_yaw: 0.05966771848345555, dphi_add: 0.10389799384878719, bias: 0.1871445938844554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920493007947373, inter_leg: 1.1009635882040323, stance_knee: 1.0178506412784802, swing_knee: 1.0714078608852644, stance_ankle: 1.0028231694513736, swing_ankle: 0.9855582321561753, hip_adduction: 1.0090287822656352}
    pd_gains:
      upper_body: {kp: 36.86226246684754, kd: 1.083736733918361}
      inter_leg: {kp: 28.08817824714706, kd: 0.2549464009762143}
      stance_knee: {kp: 39.58196451126002, kd: 1.2492420765813486}
      swing_knee: {kp: 2.6669372846156736, kd: 0.06743987231869183}
      stance_ankle: {kp: 34.440760530681665, kd: 0.4472094750953719}
      swing_ankle: {kp: 6.66823199545723, kd: 0.4331176008728426}
      hip_adduction: {kp: 15.597757479429921, kd: 1.0546821971462972}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12206115090798395, phi_a_st: 0.08249030194070847, dphi_b: -0.13266013115853353, dphi_k_st: 0.08447008140377024, dphi_k_sw: 0.09129490398454441, dphi_a_st: -0.08858103166089626, bias: -0.2264852290052805}
      inter_leg: {phi_t_st: 0.16092011468831963, phi_il: 0.0653539211358807, phi_k_st: 0.03498072211749211, phi_k_sw: -0.07697164043449181, phi_a_st: 0.052675701160553236, dphi_il: -0.29404555913675096, bias: 0.7240895037036321}
      stance_knee: {phi_k_st: -0.10738355646592572, dphi_k_st: 0.03713497817254723, bias: 0.10617970565133632}
      swing_knee: {phi_k_sw: 0.11077210712520469, dphi_k_sw: -0.05347379087448416, bias: -0.08894050385451452}
      stance_ankle: {phi_b: -0.010821166397121981, phi_k_st: -0.06628471563641103, phi_a_st: 0.15908129883975447, phi_a_sw: 0.10518041148079604, dphi_t_st: 0.027180786470897892, dphi_il: 0.07252632764102174, dphi_k_st: -0.18595642120368158, dphi_a_st: -0.02016222966214037, dphi_a_sw: 0.06337648111538026, bias: -0.41220676267753126}
      swing_ankle: {phi_a_sw: -0.09575455208693326, dphi_a_sw: 0.02819338265096303, bias: -0.03296651823254669}
      hip_adduction: {phi_a_st: 0.08012950981375133, dphi_a_st: 0.06384699265167514, phi_roll: -0.012013637954868577, phi_yaw: -0.08089938193253578, phi_add: 0.11561383194680212, dphi_roll: 0.2947261786441509, dphi_yaw: 0.08256842480478377, dphi_add: 0.06310702320697811, bias: 0.19030865948498435}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9533801969182176, inter_leg: 1.1374142374872298, stance_knee: 1.0327027618655973, swing_knee: 1.0772442466819316, stance_ankle: 1.0150856326048336, swing_ankle: 0.9717215858353812, hip_adduction: 1.0000641581564007}
    pd_gains:
      upper_body: {kp: 36.83873836151989, kd: 1.074674403788081}
      inter_leg: {kp: 28.031304417019886, kd: 0.2569931185490843}
      stance_knee: {kp: 39.5962083720693, kd: 1.260256286283002}
      swing_knee: {kp: 2.6663795610057845, kd: 0.04259587070959567}
      stance_ankle: {kp: 34.37889683649654, kd: 0.47582961397292495}
      swing_ankle: {kp: 6.669124755576623, kd: 0.4287682438926477}
      hip_adduction: {kp: 15.569549493436972, kd: 1.1090340196916593}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13296725257788142, phi_a_st: 0.052621755826249436, dphi_b: -0.13159137278771663, dphi_k_st: 0.047918954659204115, dphi_k_sw: 0.11506789601260181, dphi_a_st: -0.10504402875914329, bias: -0.22682622294068333}
      inter_leg: {phi_t_st: 0.15559659420252359, phi_il: 0.056057406048862134, phi_k_st: 0.010559226997564822, phi_k_sw: -0.07511999117924402, phi_a_st: 0.04107433930325933, dphi_il: -0.25405798087353654, bias: 0.736909744498345}
      stance_knee: {phi_k_st: -0.11299719647909298, dphi_k_st: 0.029446575832997954, bias: 0.11776845979876945}
      swing_knee: {phi_k_sw: 0.09926487794926703, dphi_k_sw: -0.06016557150385157, bias: -0.09219200402034462}
      stance_ankle: {phi_b: -0.021267122512602037, phi_k_st: -0.060536870394039426, phi_a_st: 0.16602953062407794, phi_a_sw: 0.13161566191580715, dphi_t_st: 0.03270303701022003, dphi_il: 0.06928152395029714, dphi_k_st: -0.14818494435538873, dphi_a_st: -0.0003721008592368212, dphi_a_sw: 0.04212271710626428, bias: -0.39570366319324063}
      swing_ankle: {phi_a_sw: -0.04999768116950448, dphi_a_sw: 0.07492519944932555, bias: -0.023210313462919532}
      hip_adduction: {phi_a_st: 0.019394889156230107, dphi_a_st: 0.1279709593892753, phi_roll: 0.0017650752482179554, phi_yaw: -0.08582036670967351, phi_add: 0.08205329978427095, dphi_roll: 0.2842092448747772, dphi_yaw: 0.08779445803900833, dphi_add: 0.07914397980744883, bias: 0.19541042962284563}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9457529861906087, inter_leg: 1.1389070300474586, stance_knee: 0.9871042375910464, swing_knee: 1.045726473877123, stance_ankle: 1.0143328184399576, swing_ankle: 0.9779744337794153, hip_adduction: 0.9929186523465984}
    pd_gains:
      upper_body: {kp: 36.828339760981514, kd: 1.0774030483750612}
      inter_leg: {kp: 28.080889681551177, kd: 0.2703701646678326}
      stance_knee: {kp: 39.59727997788337, kd: 1.258167273194598}
      swing_knee: {kp: 2.68094848333931, kd: 0.08241189026200989}
      stance_ankle: {kp: 34.45401509393015, kd: 0.4339368347569247}
      swing_ankle: {kp: 6.667407910941843, kd: 0.43033724479735097}
      hip_adduction: {kp: 15.584639013296963, kd: 1.057893151643859}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1339162318756581, phi_a_st: 0.08245129609680828, dphi_b: -0.13756804904182718, dphi_k_st: 0.06098060584187613, dphi_k_sw: 0.10193866389961047, dphi_a_st: -0.0942652514404085, bias: -0.2339541559089856}
      inter_leg: {phi_t_st: 0.15600240393629855, phi_il: 0.06716053641585881, phi_k_st: 0.02371395225797355, phi_k_sw: -0.04768549818860884, phi_a_st: 0.05261400070041352, dphi_il: -0.27462150901631566, bias: 0.7221006079665874}
      stance_knee: {phi_k_st: -0.09616736922687298, dphi_k_st: 0.029798088457993942, bias: 0.10247218684161565}
      swing_knee: {phi_k_sw: 0.09084175913148906, dphi_k_sw: -0.05464077680505658, bias: -0.07968789445396142}
      stance_ankle: {phi_b: -0.007918214226535426, phi_k_st: -0.0634124799110479, phi_a_st: 0.16106221406477506, phi_a_sw: 0.11165174282542004, dphi_t_st: 0.051071350017260334, dphi_il: 0.0438896251228795, dphi_k_st: -0.15116558932443727, dphi_a_st: 0.004480259189701833, dphi_a_sw: 0.0693445507129989, bias: -0.39734339899493215}
      swing_ankle: {phi_a_sw: -0.11650235024510146, dphi_a_sw: 0.03259911131438526, bias: -0.040393083515966224}
      hip_adduction: {phi_a_st: 0.08554511318566715, dphi_a_st: 0.056280396666341215, phi_roll: -0.012000749997614739, phi_yaw: -0.08130974438205801, phi_add: 0.10679153087997904, dphi_roll: 0.26919126378028696, dphi_yaw: 0.08394216067088862, dphi_add: 0.09188026240258719, bias: 0.1900219458356739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9065578583588252, inter_leg: 1.119803240525044, stance_knee: 1.0079449102504414, swing_knee: 1.0485230019275267, stance_ankle: 0.9908180891909163, swing_ankle: 1.0136726385779022, hip_adduction: 1.0209227731248554}
    pd_gains:
      upper_body: {kp: 36.832467687329675, kd: 1.1200707899392428}
      inter_leg: {kp: 28.024707498482226, kd: 0.2309757801933415}
      stance_knee: {kp: 39.592408572679794, kd: 1.2560335337673743}
      swing_knee: {kp: 2.660050859223226, kd: 0.06066486755690722}
      stance_ankle: {kp: 34.388302517186396, kd: 0.44648165656042355}
      swing_ankle: {kp: 6.667359714182668, kd: 0.4143905750531137}
      hip_adduction: {kp: 15.575161373192495, kd: 1.0517924706778958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14385501862838163, phi_a_st: 0.11795465214044622, dphi_b: -0.14646376599533184, dphi_k_st: 0.07404783565640428, dphi_k_sw: 0.1063350773078413, dphi_a_st: -0.05137149995779461, bias: -0.22368808819615252}
      inter_leg: {phi_t_st: 0.15456577780210742, phi_il: 0.07958044214188115, phi_k_st: 0.03165925706430342, phi_k_sw: -0.06556042228926244, phi_a_st: 0.05998810307645099, dphi_il: -0.28801427951166636, bias: 0.7173824415830994}
      stance_knee: {phi_k_st: -0.12443256808897282, dphi_k_st: 0.04575446555547396, bias: 0.11252591824867408}
      swing_knee: {phi_k_sw: 0.07006675367774624, dphi_k_sw: -0.07955566032408257, bias: -0.1520423169985022}
      stance_ankle: {phi_b: -0.023111218991890576, phi_k_st: -0.0443844359130047, phi_a_st: 0.15573214210746616, phi_a_sw: 0.10063816731971391, dphi_t_st: 0.019353670703806506, dphi_il: 0.04800353717943737, dphi_k_st: -0.16293208986611704, dphi_a_st: 0.004000075498708664, dphi_a_sw: 0.05448713587644724, bias: -0.40698787898008665}
      swing_ankle: {phi_a_sw: -0.10716441507892631, dphi_a_sw: 0.03689245799483853, bias: -0.0193958207434309}
      hip_adduction: {phi_a_st: 0.08625963673268444, dphi_a_st: 0.11978113254691468, phi_roll: -0.0016342783658083817, phi_yaw: -0.11104556146128261, phi_add: 0.12976899412271672, dphi_roll: 0.3197610763754192, dphi_yaw: 0.06854976690705977, dphi_add: 0.07432084309746555, bias: 0.1645002614859156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231379381957908, inter_leg: 1.1373856304646006, stance_knee: 0.9940205821038701, swing_knee: 1.0574154739108252, stance_ankle: 1.0148972859972356, swing_ankle: 0.9817566151755637, hip_adduction: 0.9989553039196587}
    pd_gains:
      upper_body: {kp: 36.85296147593516, kd: 1.080988900252414}
      inter_leg: {kp: 28.01801864228251, kd: 0.23839626183716112}
      stance_knee: {kp: 39.57666048642527, kd: 1.2582315113276112}
      swing_knee: {kp: 2.69847353065938, kd: 0.08439098647706154}
      stance_ankle: {kp: 34.3750059738448, kd: 0.48139673778749165}
      swing_ankle: {kp: 6.677605804948508, kd: 0.4156568461783541}
      hip_adduction: {kp: 15.598682088172364, kd: 1.0805831985450989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13721993396248391, phi_a_st: 0.09788655255231031, dphi_b: -0.14724525557782794, dphi_k_st: 0.07238865663250543, dphi_k_sw: 0.11409213206767052, dphi_a_st: -0.034257289967550834, bias: -0.23381380428221205}
      inter_leg: {phi_t_st: 0.17588701013913793, phi_il: 0.07638992539161642, phi_k_st: 0.028926185605363912, phi_k_sw: -0.07195710152671168, phi_a_st: 0.004134770753407884, dphi_il: -0.30605451632270697, bias: 0.7206110092611328}
      stance_knee: {phi_k_st: -0.091427673700787, dphi_k_st: 0.03922986010109036, bias: 0.09145845177601601}
      swing_knee: {phi_k_sw: 0.0771200776190649, dphi_k_sw: -0.07697084061553584, bias: -0.13764205303748867}
      stance_ankle: {phi_b: -0.0008302364449127636, phi_k_st: -0.0587512263876243, phi_a_st: 0.14607790158400655, phi_a_sw: 0.11057120695749569, dphi_t_st: 0.04530234230739525, dphi_il: 0.06765370422941079, dphi_k_st: -0.1307743102487228, dphi_a_st: -0.0015084445887813057, dphi_a_sw: 0.051585041519222476, bias: -0.39361851133922043}
      swing_ankle: {phi_a_sw: -0.10440607944621817, dphi_a_sw: 0.022322002620954254, bias: -0.020754196689602024}
      hip_adduction: {phi_a_st: 0.08395289876235539, dphi_a_st: 0.03778021701283535, phi_roll: 0.011370537459714752, phi_yaw: -0.08137410550356555, phi_add: 0.10371982258102555, dphi_roll: 0.2903808856880895, dphi_yaw: 0.09626110412015046, dphi_add: 0.06138213739564481, bias: 0.1556869397676576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9193969594593302, inter_leg: 1.1550071431960331, stance_knee: 0.9756512926527738, swing_knee: 1.073838698988848, stance_ankle: 1.0087782560897256, swing_ankle: 1.0002855505100878, hip_adduction: 0.9995614299136901}
    pd_gains:
      upper_body: {kp: 36.86410801990197, kd: 1.0760355999094124}
      inter_leg: {kp: 28.021137539887846, kd: 0.2611589546667877}
      stance_knee: {kp: 39.5717860488486, kd: 1.2662976491554594}
      swing_knee: {kp: 2.689262165273374, kd: 0.04003004719949878}
      stance_ankle: {kp: 34.44474888066028, kd: 0.44545068859609627}
      swing_ankle: {kp: 6.66838254897305, kd: 0.41948033521858225}
      hip_adduction: {kp: 15.603290582501687, kd: 1.0792335425080066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11958200818929351, phi_a_st: 0.0694540162547713, dphi_b: -0.1449843297744532, dphi_k_st: 0.08272976049930533, dphi_k_sw: 0.08350192875919754, dphi_a_st: -0.056866283693140895, bias: -0.23970917496472563}
      inter_leg: {phi_t_st: 0.16036516926562347, phi_il: 0.06655764448076905, phi_k_st: 0.029807198038601393, phi_k_sw: -0.08762554184279714, phi_a_st: 0.03521852032334391, dphi_il: -0.2943687736105166, bias: 0.7206600778710985}
      stance_knee: {phi_k_st: -0.10537169713358993, dphi_k_st: 0.03304321321959193, bias: 0.10029936697378278}
      swing_knee: {phi_k_sw: 0.08454127374456054, dphi_k_sw: -0.05153362164022363, bias: -0.0679729247971867}
      stance_ankle: {phi_b: -0.0010753410614392153, phi_k_st: -0.0401143251327595, phi_a_st: 0.16095377143668338, phi_a_sw: 0.11714504760062494, dphi_t_st: 0.05436438655134403, dphi_il: 0.058251577996524015, dphi_k_st: -0.14535950415034032, dphi_a_st: -0.0072931501591921195, dphi_a_sw: 0.054174313941105175, bias: -0.39925204580470663}
      swing_ankle: {phi_a_sw: -0.11073652701319428, dphi_a_sw: 0.03214912244842607, bias: -0.02496676822794036}
      hip_adduction: {phi_a_st: 0.053938222319513576, dphi_a_st: 0.12614205778771484, phi_roll: -0.0205544772239181, phi_yaw: -0.09183148616333152, phi_add: 0.11019039989947176, dphi_roll: 0.3298767398918346, dphi_yaw: 0.06854307193515626, dphi_add: 0.09859406740750977, bias: 0.1930503536115385}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9530807481461974, inter_leg: 1.1347945569517575, stance_knee: 0.9896553760886003, swing_knee: 1.0573871985736105, stance_ankle: 1.0264879303009533, swing_ankle: 0.9703876120945946, hip_adduction: 1.0001455236503753}
    pd_gains:
      upper_body: {kp: 36.85705192359549, kd: 1.0802912831454707}
      inter_leg: {kp: 28.00095610300362, kd: 0.2631392618240203}
      stance_knee: {kp: 39.60323661695787, kd: 1.254363181350988}
      swing_knee: {kp: 2.680329959936935, kd: 0.048409995786023494}
      stance_ankle: {kp: 34.44829552844297, kd: 0.4339784313251938}
      swing_ankle: {kp: 6.678441878408455, kd: 0.4276688830050872}
      hip_adduction: {kp: 15.571577607732456, kd: 1.1105233077797294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13008080892407983, phi_a_st: 0.06504957655770197, dphi_b: -0.1323897213548348, dphi_k_st: 0.061504579446873105, dphi_k_sw: 0.06816203458328088, dphi_a_st: -0.09656448873302605, bias: -0.23840015456810928}
      inter_leg: {phi_t_st: 0.15495466906771432, phi_il: 0.07972324850243785, phi_k_st: 0.023551953691751656, phi_k_sw: -0.04591268164023521, phi_a_st: 0.045803945891006996, dphi_il: -0.2768964805601525, bias: 0.7258048008737036}
      stance_knee: {phi_k_st: -0.09633654214799581, dphi_k_st: 0.029660856433738232, bias: 0.1166680512920727}
      swing_knee: {phi_k_sw: 0.07809019698767286, dphi_k_sw: -0.051770151016360275, bias: -0.09677144266004045}
      stance_ankle: {phi_b: -0.01771960989067282, phi_k_st: -0.06848837462601136, phi_a_st: 0.16503516459426956, phi_a_sw: 0.11251502478980507, dphi_t_st: 0.03244289323958696, dphi_il: 0.06364332687747601, dphi_k_st: -0.16597684321532175, dphi_a_st: -0.012982031646568833, dphi_a_sw: 0.046699815363818335, bias: -0.39174367230649726}
      swing_ankle: {phi_a_sw: -0.12470244190179794, dphi_a_sw: 0.08985851282179248, bias: -0.04456653773981592}
      hip_adduction: {phi_a_st: 0.06333396036775467, dphi_a_st: 0.1163793504365607, phi_roll: -0.017211138269123405, phi_yaw: -0.08988185378993285, phi_add: 0.09751178535521368, dphi_roll: 0.28803587052617174, dphi_yaw: 0.07993500255950599, dphi_add: 0.08788013504412714, bias: 0.1896776576452024}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.955904086491737, inter_leg: 1.1462127039214869, stance_knee: 1.0224997947266339, swing_knee: 1.0472617196011937, stance_ankle: 1.0185958785396072, swing_ankle: 0.9746138122408252, hip_adduction: 1.0029499466758178}
    pd_gains:
      upper_body: {kp: 36.84737306498221, kd: 1.0797639268800632}
      inter_leg: {kp: 28.03132808255743, kd: 0.2727071254525566}
      stance_knee: {kp: 39.58944739637719, kd: 1.2653466794790091}
      swing_knee: {kp: 2.6746787588560044, kd: 0.04023249437341053}
      stance_ankle: {kp: 34.37656448365785, kd: 0.46890137972896884}
      swing_ankle: {kp: 6.679842088244998, kd: 0.4243905384416475}
      hip_adduction: {kp: 15.58222019578406, kd: 1.1032110643018915}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12639157526989445, phi_a_st: 0.0487318995172796, dphi_b: -0.14798683496055157, dphi_k_st: 0.047630076779908784, dphi_k_sw: 0.10527014214748168, dphi_a_st: -0.0967179278473722, bias: -0.22689051957998224}
      inter_leg: {phi_t_st: 0.1497441937403648, phi_il: 0.060867779164090474, phi_k_st: 0.019575332731282563, phi_k_sw: -0.07497992425767898, phi_a_st: 0.03830724415349445, dphi_il: -0.2990616957579368, bias: 0.729466480342213}
      stance_knee: {phi_k_st: -0.11408899114659442, dphi_k_st: 0.0340950885079908, bias: 0.12439521868246617}
      swing_knee: {phi_k_sw: 0.0995966259022679, dphi_k_sw: -0.06888720642489962, bias: -0.10115684385471821}
      stance_ankle: {phi_b: -0.01345672190111895, phi_k_st: -0.053244303847547, phi_a_st: 0.17321588575070013, phi_a_sw: 0.11852207275506804, dphi_t_st: 0.04216636497465645, dphi_il: 0.07044604216392336, dphi_k_st: -0.16347147391419078, dphi_a_st: -0.013486640546581278, dphi_a_sw: 0.050224461479002516, bias: -0.4130236505098124}
      swing_ankle: {phi_a_sw: -0.044160144333005046, dphi_a_sw: 0.0783983901926588, bias: -0.02274130232201547}
      hip_adduction: {phi_a_st: 0.016143482879007666, dphi_a_st: 0.13087160427934114, phi_roll: -0.013909298579203517, phi_yaw: -0.09296843109929087, phi_add: 0.11334357103311228, dphi_roll: 0.2830103947163622, dphi_yaw: 0.07884258809592909, dphi_add: 0.08459101597522856, bias: 0.19026914793106908}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346333731219206, inter_leg: 1.146638397611442, stance_knee: 1.0401606707809719, swing_knee: 1.0489330217514747, stance_ankle: 1.0220032969256554, swing_ankle: 0.9694664677300575, hip_adduction: 0.9959446600073243}
    pd_gains:
      upper_body: {kp: 36.86884421431301, kd: 1.0842874555303235}
      inter_leg: {kp: 28.017561859651632, kd: 0.2598181735670075}
      stance_knee: {kp: 39.58385755119914, kd: 1.2667578286960088}
      swing_knee: {kp: 2.64160959337323, kd: 0.05502659991626205}
      stance_ankle: {kp: 34.453668708728095, kd: 0.435501296560138}
      swing_ankle: {kp: 6.7069480866961335, kd: 0.41932652380372004}
      hip_adduction: {kp: 15.594656114803737, kd: 1.0993915489157373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13084285566365705, phi_a_st: 0.1006902242047309, dphi_b: -0.16198260395872915, dphi_k_st: 0.06066707803028877, dphi_k_sw: 0.08437905442908761, dphi_a_st: -0.07597787989885832, bias: -0.2273465759097165}
      inter_leg: {phi_t_st: 0.17222110520289197, phi_il: 0.07665957023592958, phi_k_st: 0.024550461824389726, phi_k_sw: -0.08956578153741739, phi_a_st: 0.026923609265149695, dphi_il: -0.2825558389271131, bias: 0.7391814948716341}
      stance_knee: {phi_k_st: -0.10896326752053376, dphi_k_st: 0.040997106249215765, bias: 0.10210173858806999}
      swing_knee: {phi_k_sw: 0.08999546289308655, dphi_k_sw: -0.041974909004073975, bias: -0.07275258493389752}
      stance_ankle: {phi_b: -0.009407664170662943, phi_k_st: -0.05681043239423457, phi_a_st: 0.15401147328685408, phi_a_sw: 0.09666148481568829, dphi_t_st: 0.027357952705216237, dphi_il: 0.06429181034188917, dphi_k_st: -0.14359554728875248, dphi_a_st: -0.0033366292606244034, dphi_a_sw: 0.04065268382414942, bias: -0.3974951500332875}
      swing_ankle: {phi_a_sw: -0.05329169006492549, dphi_a_sw: 0.09139971372573034, bias: -0.035129539207708164}
      hip_adduction: {phi_a_st: 0.0692473091364944, dphi_a_st: 0.12669389018948285, phi_roll: -0.035188493645933475, phi_yaw: -0.08540286966701446, phi_add: 0.10839104545608534, dphi_roll: 0.3092214931737656, dphi_yaw: 0.058227462938543424, dphi_add: 0.0741067426337179, bias: 0.1732004829707701}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9662333381703796, inter_leg: 1.1488209980903046, stance_knee: 0.9834224578677924, swing_knee: 1.0500735446101348, stance_ankle: 1.0061341924468756, swing_ankle: 0.9692904047926566, hip_adduction: 1.0130892832280765}
    pd_gains:
      upper_body: {kp: 36.87910943062062, kd: 1.0748989010766752}
      inter_leg: {kp: 28.058584536013885, kd: 0.23492754320981105}
      stance_knee: {kp: 39.586830016619125, kd: 1.2684187068838768}
      swing_knee: {kp: 2.6476901909368884, kd: 0.050614026872991616}
      stance_ankle: {kp: 34.45476970874146, kd: 0.43315856954185056}
      swing_ankle: {kp: 6.653293694951027, kd: 0.4252385123585318}
      hip_adduction: {kp: 15.613419725306777, kd: 1.071446161594797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1412033365127349, phi_a_st: 0.10125029384622501, dphi_b: -0.12557565912396068, dphi_k_st: 0.042495484751781276, dphi_k_sw: 0.1059237278641875, dphi_a_st: -0.10137054625296398, bias: -0.22139310886328173}
      inter_leg: {phi_t_st: 0.14135141898503578, phi_il: 0.05887596732332166, phi_k_st: 0.026618020237835955, phi_k_sw: -0.07643597971887384, phi_a_st: 0.032081718604389194, dphi_il: -0.28376345416491905, bias: 0.7214904769434874}
      stance_knee: {phi_k_st: -0.09823872488785486, dphi_k_st: 0.047418048726037505, bias: 0.12155745310283995}
      swing_knee: {phi_k_sw: 0.0878636556816227, dphi_k_sw: -0.07361095398155997, bias: -0.10931812990588917}
      stance_ankle: {phi_b: -0.00591624724974033, phi_k_st: -0.050196423513409, phi_a_st: 0.16206353067330329, phi_a_sw: 0.10211437807375338, dphi_t_st: 0.038277978645285725, dphi_il: 0.06107943551984976, dphi_k_st: -0.16390423436137103, dphi_a_st: 0.0025710513375445027, dphi_a_sw: 0.041680459518410706, bias: -0.3877685753373824}
      swing_ankle: {phi_a_sw: -0.0389156165724229, dphi_a_sw: 0.09067186644601467, bias: -0.01612828130441125}
      hip_adduction: {phi_a_st: 0.06467189294686575, dphi_a_st: 0.04602116701550204, phi_roll: -0.002741291812023838, phi_yaw: -0.0866243619321853, phi_add: 0.11578562925973755, dphi_roll: 0.3072454680135442, dphi_yaw: 0.07567211411658643, dphi_add: 0.0788861071786641, bias: 0.18286025074182014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300334842600686, inter_leg: 1.126783608385123, stance_knee: 0.9821482143899509, swing_knee: 1.0515224877660083, stance_ankle: 1.0138888030117221, swing_ankle: 0.998713141227841, hip_adduction: 1.0014085966129056}
    pd_gains:
      upper_body: {kp: 36.85597251297053, kd: 1.0739618026446576}
      inter_leg: {kp: 28.07100769745634, kd: 0.2666803353436457}
      stance_knee: {kp: 39.605823240281914, kd: 1.2685161480819738}
      swing_knee: {kp: 2.6829267343368794, kd: 0.044351574673968594}
      stance_ankle: {kp: 34.471212229112886, kd: 0.45282266823085787}
      swing_ankle: {kp: 6.663305168644459, kd: 0.4417642287717804}
      hip_adduction: {kp: 15.575982262009246, kd: 1.1253001490258785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12984259784100516, phi_a_st: 0.07719507731048719, dphi_b: -0.13789461963122043, dphi_k_st: 0.08357894977715638, dphi_k_sw: 0.0910367276110231, dphi_a_st: -0.06728864755452121, bias: -0.22744890470995757}
      inter_leg: {phi_t_st: 0.14387195637313305, phi_il: 0.07389892648561534, phi_k_st: 0.04570169082183317, phi_k_sw: -0.08520468578503783, phi_a_st: 0.032961334343171965, dphi_il: -0.29095219464005123, bias: 0.7214312593484337}
      stance_knee: {phi_k_st: -0.11231142469279581, dphi_k_st: 0.032592427281522375, bias: 0.11180935652389708}
      swing_knee: {phi_k_sw: 0.08912448877025497, dphi_k_sw: -0.0005175532561199903, bias: -0.11711754596555428}
      stance_ankle: {phi_b: -0.008514406878154782, phi_k_st: -0.05024682006356522, phi_a_st: 0.15250669647875553, phi_a_sw: 0.11665942820934151, dphi_t_st: 0.011319393328298767, dphi_il: 0.07766956856055383, dphi_k_st: -0.13623924275217542, dphi_a_st: -0.012041276012235688, dphi_a_sw: 0.04513935804243151, bias: -0.39454380579509096}
      swing_ankle: {phi_a_sw: -0.11333885741361116, dphi_a_sw: 0.01392601698084387, bias: -0.04214255330472837}
      hip_adduction: {phi_a_st: 0.05525036040392514, dphi_a_st: 0.05251777952635891, phi_roll: -0.001464717775482354, phi_yaw: -0.09027798430591459, phi_add: 0.10314463767325237, dphi_roll: 0.2575353762463035, dphi_yaw: 0.06879814049443206, dphi_add: 0.08442296985068522, bias: 0.18799335539884932}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9538158504302043, inter_leg: 1.126783608385123, stance_knee: 0.9821482143899509, swing_knee: 1.0515224877660083, stance_ankle: 1.0148972859972356, swing_ankle: 1.0108659680099923, hip_adduction: 1.0056617549536513}
    pd_gains:
      upper_body: {kp: 36.85296147593516, kd: 1.0818582883683654}
      inter_leg: {kp: 28.020028896981415, kd: 0.26243991389487853}
      stance_knee: {kp: 39.605823240281914, kd: 1.2582315113276112}
      swing_knee: {kp: 2.69847353065938, kd: 0.06572734180166886}
      stance_ankle: {kp: 34.43262130793204, kd: 0.42890874901316145}
      swing_ankle: {kp: 6.672501407990443, kd: 0.4417642287717804}
      hip_adduction: {kp: 15.562376874365583, kd: 1.0824627769807589}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13071668554258842, phi_a_st: 0.08022553076700986, dphi_b: -0.1400494436493173, dphi_k_st: 0.07238865663250543, dphi_k_sw: 0.0910367276110231, dphi_a_st: -0.06728864755452121, bias: -0.23381380428221205}
      inter_leg: {phi_t_st: 0.14387195637313305, phi_il: 0.03188678607597003, phi_k_st: 0.04570169082183317, phi_k_sw: -0.07815563056049718, phi_a_st: 0.03910541981449599, dphi_il: -0.2801165217943068, bias: 0.7286313794599186}
      stance_knee: {phi_k_st: -0.11231142469279581, dphi_k_st: 0.03922986010109036, bias: 0.12113477664681951}
      swing_knee: {phi_k_sw: 0.0771200776190649, dphi_k_sw: -0.0005175532561199903, bias: -0.11711754596555428}
      stance_ankle: {phi_b: -0.0008302364449127636, phi_k_st: -0.05024682006356522, phi_a_st: 0.14607790158400655, phi_a_sw: 0.13823927564167202, dphi_t_st: 0.011319393328298767, dphi_il: 0.05714478808791853, dphi_k_st: -0.12326573527536423, dphi_a_st: -0.006905776861292183, dphi_a_sw: 0.051585041519222476, bias: -0.39361851133922043}
      swing_ankle: {phi_a_sw: -0.11333885741361116, dphi_a_sw: 0.08569886658506984, bias: -0.020754196689602024}
      hip_adduction: {phi_a_st: 0.05525036040392514, dphi_a_st: 0.05251777952635891, phi_roll: 0.011370537459714752, phi_yaw: -0.08137410550356555, phi_add: 0.10314463767325237, dphi_roll: 0.3200130064932904, dphi_yaw: 0.09626110412015046, dphi_add: 0.08856927094222888, bias: 0.1556869397676576}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9365301109625018, inter_leg: 1.126878619383307, stance_knee: 0.9761921587602292, swing_knee: 1.0678649768097188, stance_ankle: 1.0096915521593417, swing_ankle: 0.9943698292077809, hip_adduction: 1.0049941103473519}
    pd_gains:
      upper_body: {kp: 36.85714935373778, kd: 1.0678746231134626}
      inter_leg: {kp: 28.072886825117198, kd: 0.26255195714698537}
      stance_knee: {kp: 39.6011336311116, kd: 1.266130032360276}
      swing_knee: {kp: 2.6773450436038253, kd: 0.07666604034236206}
      stance_ankle: {kp: 34.36836381199296, kd: 0.45735099586776373}
      swing_ankle: {kp: 6.67251321153544, kd: 0.4257134319627788}
      hip_adduction: {kp: 15.564858873701308, kd: 1.0612237107625295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1257933627556872, phi_a_st: 0.08592833817714039, dphi_b: -0.14047168481985645, dphi_k_st: 0.07823862284131206, dphi_k_sw: 0.08364731300459478, dphi_a_st: -0.05589628812774432, bias: -0.2369529170680897}
      inter_leg: {phi_t_st: 0.1759078671721417, phi_il: 0.06189732587903754, phi_k_st: 0.03592678086524851, phi_k_sw: -0.05776645428844227, phi_a_st: 0.005702204546628505, dphi_il: -0.2932133686785105, bias: 0.7122329253997154}
      stance_knee: {phi_k_st: -0.10790843411543662, dphi_k_st: 0.04140500162108771, bias: 0.11746560632122113}
      swing_knee: {phi_k_sw: 0.08753647875581448, dphi_k_sw: -0.05800853493395826, bias: -0.14986432906338734}
      stance_ankle: {phi_b: -0.0017687591192982223, phi_k_st: -0.04212576331453934, phi_a_st: 0.1842196562359771, phi_a_sw: 0.12169963364878589, dphi_t_st: 0.059330027355150146, dphi_il: 0.0755413879395859, dphi_k_st: -0.15473478273900057, dphi_a_st: 0.002443194357592196, dphi_a_sw: 0.05407030196321541, bias: -0.40310430698357674}
      swing_ankle: {phi_a_sw: -0.10454741868193662, dphi_a_sw: 0.09126828406592274, bias: -0.02095461278768}
      hip_adduction: {phi_a_st: 0.07893507444773201, dphi_a_st: 0.028133280096352572, phi_roll: 0.0002561150752028382, phi_yaw: -0.07716117618190863, phi_add: 0.0689997673109209, dphi_roll: 0.28914144500171934, dphi_yaw: 0.09363767000834405, dphi_add: 0.05052197163892914, bias: 0.1688238868298333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247060526960356, inter_leg: 1.1183647682996658, stance_knee: 0.9905026250837362, swing_knee: 1.0602632227377824, stance_ankle: 1.0188800485135086, swing_ankle: 0.9872931582542576, hip_adduction: 0.9863752351989055}
    pd_gains:
      upper_body: {kp: 36.86081228025993, kd: 1.0714168098954324}
      inter_leg: {kp: 28.02627904443967, kd: 0.23580523670917336}
      stance_knee: {kp: 39.58994510634344, kd: 1.2620366135144792}
      swing_knee: {kp: 2.679219255450652, kd: 0.07992585546414614}
      stance_ankle: {kp: 34.37272228941115, kd: 0.4855164021173245}
      swing_ankle: {kp: 6.67047412875552, kd: 0.416530941904121}
      hip_adduction: {kp: 15.605093207283092, kd: 1.0773982604936032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13528985276174407, phi_a_st: 0.08544301449391384, dphi_b: -0.15074419221756366, dphi_k_st: 0.06877882177288508, dphi_k_sw: 0.12263355883902317, dphi_a_st: -0.030998892167730642, bias: -0.23983494339299977}
      inter_leg: {phi_t_st: 0.18008548856370804, phi_il: 0.08443630461042895, phi_k_st: 0.03374523090976181, phi_k_sw: -0.07289452083714423, phi_a_st: 0.01085903590373073, dphi_il: -0.2968819730788922, bias: 0.724082593390414}
      stance_knee: {phi_k_st: -0.1180599728289608, dphi_k_st: 0.027322710596960318, bias: 0.12355312129284715}
      swing_knee: {phi_k_sw: 0.08826580315476355, dphi_k_sw: -0.07194934901490856, bias: -0.13371855352567}
      stance_ankle: {phi_b: -0.014684363107513861, phi_k_st: -0.061455051664294366, phi_a_st: 0.16944984783307612, phi_a_sw: 0.12194700079263912, dphi_t_st: 0.052992217122201785, dphi_il: 0.06839157195951492, dphi_k_st: -0.16156956705899267, dphi_a_st: 0.0007699007380900249, dphi_a_sw: 0.04750866069028341, bias: -0.40489847899862}
      swing_ankle: {phi_a_sw: -0.07332106495394503, dphi_a_sw: 0.03385520514841363, bias: -0.022041234667643666}
      hip_adduction: {phi_a_st: 0.08547654136082877, dphi_a_st: 0.03738367522027975, phi_roll: -0.007282881456851629, phi_yaw: -0.09206201216951412, phi_add: 0.10623620992403994, dphi_roll: 0.29526462848679363, dphi_yaw: 0.08561620586712665, dphi_add: 0.05936451654750215, bias: 0.18029030667347432}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9266028702280095, inter_leg: 1.1097509297651402, stance_knee: 0.9888893890186335, swing_knee: 1.0451559288637677, stance_ankle: 1.013508672184388, swing_ankle: 0.9864881149420245, hip_adduction: 0.9936973429534598}
    pd_gains:
      upper_body: {kp: 36.85841156453971, kd: 1.1177658860663708}
      inter_leg: {kp: 28.073213403747282, kd: 0.24089670425779763}
      stance_knee: {kp: 39.58893679212435, kd: 1.2657890311927706}
      swing_knee: {kp: 2.653870791200273, kd: 0.06145125204319861}
      stance_ankle: {kp: 34.39232415179744, kd: 0.48026178678782483}
      swing_ankle: {kp: 6.6693082174061935, kd: 0.4175600322426521}
      hip_adduction: {kp: 15.601035502046289, kd: 1.0608141670557623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14615660620442225, phi_a_st: 0.09518186766449316, dphi_b: -0.16983684055533205, dphi_k_st: 0.08134103838106321, dphi_k_sw: 0.098562398209946, dphi_a_st: -0.04467346552740991, bias: -0.22505262933943185}
      inter_leg: {phi_t_st: 0.13474070599089424, phi_il: 0.06664030073249523, phi_k_st: 0.025804291766047687, phi_k_sw: -0.07282236146703835, phi_a_st: 0.017906958518175104, dphi_il: -0.29111424351928145, bias: 0.7040377386895669}
      stance_knee: {phi_k_st: -0.1157354544812762, dphi_k_st: 0.03913541665227436, bias: 0.11752717406520312}
      swing_knee: {phi_k_sw: 0.09167897576264017, dphi_k_sw: -0.07299538576425511, bias: -0.12047688767955292}
      stance_ankle: {phi_b: 0.007467126799802579, phi_k_st: -0.05776070942659675, phi_a_st: 0.17487366764965692, phi_a_sw: 0.10446304388228199, dphi_t_st: 0.037017749177599785, dphi_il: 0.08296264956132579, dphi_k_st: -0.1576865565791634, dphi_a_st: -0.008119154549640309, dphi_a_sw: 0.05494083007006612, bias: -0.3957751720525486}
      swing_ankle: {phi_a_sw: -0.08758633876124063, dphi_a_sw: 0.018206391944852983, bias: -0.04657130424273308}
      hip_adduction: {phi_a_st: 0.09171646760983827, dphi_a_st: 0.11517496169041022, phi_roll: -0.0014982039754843288, phi_yaw: -0.08231954149033727, phi_add: 0.11119284090600867, dphi_roll: 0.3101004120753315, dphi_yaw: 0.05950739522339616, dphi_add: 0.0649746376590119, bias: 0.20658004140640815}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154152275688864, inter_leg: 1.1040450647786322, stance_knee: 0.9945338462062754, swing_knee: 1.071915471169508, stance_ankle: 1.017464865097355, swing_ankle: 0.9908285382436793, hip_adduction: 1.015773015668147}
    pd_gains:
      upper_body: {kp: 36.86758480420666, kd: 1.0707430073619517}
      inter_leg: {kp: 28.068947576921378, kd: 0.2565736261476822}
      stance_knee: {kp: 39.59840729648668, kd: 1.24938594825135}
      swing_knee: {kp: 2.6647292339615714, kd: 0.06016576887016613}
      stance_ankle: {kp: 34.43866318442176, kd: 0.4339231977785264}
      swing_ankle: {kp: 6.669865202566632, kd: 0.42773885506448756}
      hip_adduction: {kp: 15.593648252045131, kd: 1.0539858791656047}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1236369938505866, phi_a_st: 0.10188240161214511, dphi_b: -0.13195849170087015, dphi_k_st: 0.08893860899103107, dphi_k_sw: 0.0952402655949802, dphi_a_st: -0.05566264720099133, bias: -0.22506407292200056}
      inter_leg: {phi_t_st: 0.1438347022410375, phi_il: 0.0685028943671246, phi_k_st: 0.032764300163739886, phi_k_sw: -0.06793051142063285, phi_a_st: 0.02734703893136286, dphi_il: -0.30138457543772273, bias: 0.73546329341297}
      stance_knee: {phi_k_st: -0.09470668729393414, dphi_k_st: 0.04077067193959143, bias: 0.11522115482774001}
      swing_knee: {phi_k_sw: 0.06876313907346604, dphi_k_sw: -0.0550140935117288, bias: -0.14537246892802108}
      stance_ankle: {phi_b: -0.011586956057602283, phi_k_st: -0.042560567605127074, phi_a_st: 0.1673304572847611, phi_a_sw: 0.11396761624658701, dphi_t_st: 0.047832309843339166, dphi_il: 0.0513234993501428, dphi_k_st: -0.14544776521950828, dphi_a_st: -0.01607372392901562, dphi_a_sw: 0.057514135935625404, bias: -0.41166741455625716}
      swing_ankle: {phi_a_sw: -0.10150072375620399, dphi_a_sw: 0.0719583187323628, bias: -0.01698422674355383}
      hip_adduction: {phi_a_st: 0.07804304468584126, dphi_a_st: 0.06209761245931186, phi_roll: -0.013779444498989026, phi_yaw: -0.07985647937701368, phi_add: 0.10869399835660715, dphi_roll: 0.28664562132992233, dphi_yaw: 0.07847752719775418, dphi_add: 0.06285067385056003, bias: 0.1890077695423222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941086494858777, inter_leg: 1.1038298880775672, stance_knee: 0.9978903216689962, swing_knee: 1.043344604763917, stance_ankle: 0.9862700650627565, swing_ankle: 0.9784583338510588, hip_adduction: 1.0016522912811685}
    pd_gains:
      upper_body: {kp: 36.86902846472562, kd: 1.0777955692955739}
      inter_leg: {kp: 28.067374212795087, kd: 0.2184046316998898}
      stance_knee: {kp: 39.583562197602404, kd: 1.2619640897009006}
      swing_knee: {kp: 2.6595179538788902, kd: 0.06305088635303605}
      stance_ankle: {kp: 34.43177460349089, kd: 0.4326356430846814}
      swing_ankle: {kp: 6.669252371415195, kd: 0.4109909257323465}
      hip_adduction: {kp: 15.571506419472433, kd: 1.09114860197816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11760494895332678, phi_a_st: 0.0564412022091733, dphi_b: -0.1504219564660128, dphi_k_st: 0.08767536112134995, dphi_k_sw: 0.0994060114880292, dphi_a_st: -0.038457154197731866, bias: -0.22689235771340233}
      inter_leg: {phi_t_st: 0.14455712164228765, phi_il: 0.07485203290168144, phi_k_st: 0.029247162060367395, phi_k_sw: -0.05882033665770575, phi_a_st: 0.04403764395726904, dphi_il: -0.2636469057039906, bias: 0.7096669737249507}
      stance_knee: {phi_k_st: -0.13233556664725007, dphi_k_st: 0.09269320603863729, bias: 0.11816199322630942}
      swing_knee: {phi_k_sw: 0.11709657099577332, dphi_k_sw: -0.058612061496135674, bias: -0.11827692496669687}
      stance_ankle: {phi_b: -0.007053249851952936, phi_k_st: -0.06365929071544862, phi_a_st: 0.1673213770984132, phi_a_sw: 0.10965610572484549, dphi_t_st: 0.033269938353369964, dphi_il: 0.04606295703864416, dphi_k_st: -0.1740321322050194, dphi_a_st: -0.019091525305811416, dphi_a_sw: 0.06386129975879873, bias: -0.3903400382269788}
      swing_ankle: {phi_a_sw: -0.08532100736932324, dphi_a_sw: 0.024349345403179817, bias: -0.039856260565456325}
      hip_adduction: {phi_a_st: 0.07743375684805788, dphi_a_st: 0.042338134247824184, phi_roll: -0.01966616473079251, phi_yaw: -0.10503620936048877, phi_add: 0.1397802102416941, dphi_roll: 0.3202268972886163, dphi_yaw: 0.05998893329562539, dphi_add: 0.03168101074323791, bias: 0.19173776582884577}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9046967807235443, inter_leg: 1.1115126444633885, stance_knee: 1.003626347880952, swing_knee: 1.0491468057515299, stance_ankle: 1.0125668859022066, swing_ankle: 1.007554870975498, hip_adduction: 0.9862740014784497}
    pd_gains:
      upper_body: {kp: 36.82752546306221, kd: 1.0819512143839272}
      inter_leg: {kp: 28.02738806163062, kd: 0.22985736019199884}
      stance_knee: {kp: 39.59632616285368, kd: 1.2809710234162104}
      swing_knee: {kp: 2.6832516871098577, kd: 0.05702084319981499}
      stance_ankle: {kp: 34.36967619028329, kd: 0.43974772683743085}
      swing_ankle: {kp: 6.668761669699069, kd: 0.43735326136692193}
      hip_adduction: {kp: 15.575493692793833, kd: 1.0826989238591769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1343164423776935, phi_a_st: 0.12404735342549342, dphi_b: -0.14306288597394234, dphi_k_st: 0.09456002281841445, dphi_k_sw: 0.10226855405827932, dphi_a_st: -0.07122168024091169, bias: -0.21935158704848878}
      inter_leg: {phi_t_st: 0.1604894090751251, phi_il: 0.05784609038084068, phi_k_st: 0.032605419470290664, phi_k_sw: -0.07475023105549532, phi_a_st: 0.05061445731850971, dphi_il: -0.28549019962690164, bias: 0.70966938516251}
      stance_knee: {phi_k_st: -0.12658279100132905, dphi_k_st: 0.03818690760639314, bias: 0.1037214977937822}
      swing_knee: {phi_k_sw: 0.09251962877876621, dphi_k_sw: -0.05497313198540383, bias: -0.07304470445345437}
      stance_ankle: {phi_b: -0.023984660457647324, phi_k_st: -0.04141986744249041, phi_a_st: 0.1520495005547139, phi_a_sw: 0.10960909698386154, dphi_t_st: 0.04101889322682675, dphi_il: 0.06117802342598346, dphi_k_st: -0.14672627762988782, dphi_a_st: 0.011795757764665162, dphi_a_sw: 0.0730799950955981, bias: -0.39745332785215415}
      swing_ankle: {phi_a_sw: -0.12594045124444447, dphi_a_sw: 0.040828944324768156, bias: -0.011914199132208264}
      hip_adduction: {phi_a_st: 0.07956648096499104, dphi_a_st: 0.1198529711938841, phi_roll: -0.007780066507623947, phi_yaw: -0.0728367510805624, phi_add: 0.1271786252675011, dphi_roll: 0.2718456706422479, dphi_yaw: 0.07287803824689844, dphi_add: 0.065696537031866, bias: 0.17989805160018607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350769264812141, inter_leg: 1.1409569912703452, stance_knee: 0.9936184053160895, swing_knee: 1.0331042670147919, stance_ankle: 1.0252100948574616, swing_ankle: 0.9992475946157537, hip_adduction: 1.017617835068781}
    pd_gains:
      upper_body: {kp: 36.85786541338082, kd: 1.0602148792168586}
      inter_leg: {kp: 28.061179773259685, kd: 0.276064980103195}
      stance_knee: {kp: 39.577125359165706, kd: 1.2686336429402738}
      swing_knee: {kp: 2.664652026781728, kd: 0.05943222597884276}
      stance_ankle: {kp: 34.40394719063123, kd: 0.44519407334109595}
      swing_ankle: {kp: 6.6721693438751855, kd: 0.4158543965773341}
      hip_adduction: {kp: 15.587779293890616, kd: 1.0945239531466548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1519734513686232, phi_a_st: 0.07514296162972199, dphi_b: -0.1157845139549685, dphi_k_st: 0.07115473294083234, dphi_k_sw: 0.10395506842375263, dphi_a_st: -0.032295559234310975, bias: -0.21913638088357176}
      inter_leg: {phi_t_st: 0.13831875935549037, phi_il: 0.08578346017770275, phi_k_st: 0.01907155484076934, phi_k_sw: -0.06082041135914815, phi_a_st: 0.008025226338637, dphi_il: -0.29119669769403417, bias: 0.7003785986537737}
      stance_knee: {phi_k_st: -0.10597607852058018, dphi_k_st: 0.07510939206310992, bias: 0.1045837892219622}
      swing_knee: {phi_k_sw: 0.06733987721127238, dphi_k_sw: -0.053574285791188524, bias: -0.08810254602108693}
      stance_ankle: {phi_b: -0.02054705230419023, phi_k_st: -0.06916001249299568, phi_a_st: 0.177900591485488, phi_a_sw: 0.13992884673302403, dphi_t_st: 0.013395028627236686, dphi_il: 0.06499217359497987, dphi_k_st: -0.14961203276162305, dphi_a_st: -0.01416829690345322, dphi_a_sw: 0.05286393286471527, bias: -0.39282801936957124}
      swing_ankle: {phi_a_sw: -0.04385725785727385, dphi_a_sw: 0.021627533990507226, bias: -0.027325259580940644}
      hip_adduction: {phi_a_st: 0.07736711732337674, dphi_a_st: 0.041740771428997694, phi_roll: -0.011183066187580387, phi_yaw: -0.0825361995759702, phi_add: 0.07979658794877942, dphi_roll: 0.294781314362979, dphi_yaw: 0.06567910078287056, dphi_add: 0.06175166910280529, bias: 0.15542801105487616}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269793499695022, inter_leg: 1.1231871318741762, stance_knee: 1.0206273828689718, swing_knee: 1.0378221751722572, stance_ankle: 1.0155748389546333, swing_ankle: 0.998805727174239, hip_adduction: 0.9989411088008777}
    pd_gains:
      upper_body: {kp: 36.853811880984146, kd: 1.0751685483485687}
      inter_leg: {kp: 28.075123122679177, kd: 0.2508283579736966}
      stance_knee: {kp: 39.589336859478024, kd: 1.2393065018051186}
      swing_knee: {kp: 2.6876573943758513, kd: 0.05615460977807768}
      stance_ankle: {kp: 34.469133564071136, kd: 0.4492819341349487}
      swing_ankle: {kp: 6.667730628679724, kd: 0.4228949255746299}
      hip_adduction: {kp: 15.571669193603901, kd: 1.0329806098926066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13167794781509987, phi_a_st: 0.07211804370109721, dphi_b: -0.1362092252406905, dphi_k_st: 0.08175336075408181, dphi_k_sw: 0.0819208869340742, dphi_a_st: -0.08014197405569289, bias: -0.21881116690947772}
      inter_leg: {phi_t_st: 0.15047789902706615, phi_il: 0.08129234446445921, phi_k_st: 0.02431254001312272, phi_k_sw: -0.08567963142469529, phi_a_st: 0.04129963074967437, dphi_il: -0.2846103600678389, bias: 0.7292130206942955}
      stance_knee: {phi_k_st: -0.11059684573703754, dphi_k_st: 0.040089534598871136, bias: 0.11895981184804792}
      swing_knee: {phi_k_sw: 0.0798414932552669, dphi_k_sw: -0.046197647154877335, bias: -0.0911382539308969}
      stance_ankle: {phi_b: -0.001933696326518102, phi_k_st: -0.0429499778995219, phi_a_st: 0.16803290452635922, phi_a_sw: 0.12274880735774876, dphi_t_st: 0.05399464756619952, dphi_il: 0.08169381654093268, dphi_k_st: -0.1382443778538183, dphi_a_st: -0.009386596818289905, dphi_a_sw: 0.05620129186336232, bias: -0.3953030384497658}
      swing_ankle: {phi_a_sw: -0.04309722280479102, dphi_a_sw: 0.007047192014809446, bias: -0.0374246174125383}
      hip_adduction: {phi_a_st: 0.09595141832894108, dphi_a_st: 0.13444846310708902, phi_roll: -0.0014154964386532327, phi_yaw: -0.09870380549713398, phi_add: 0.11067415163051797, dphi_roll: 0.2571299222593674, dphi_yaw: 0.059587362180511, dphi_add: 0.08627552606789225, bias: 0.1883963430177631}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9575695215839026, inter_leg: 1.141246872017322, stance_knee: 1.0289018158756975, swing_knee: 1.0494549305621803, stance_ankle: 0.9962389603018402, swing_ankle: 0.982725748940341, hip_adduction: 0.9980617187892452}
    pd_gains:
      upper_body: {kp: 36.844850002239475, kd: 1.1146107375335075}
      inter_leg: {kp: 28.027636825300824, kd: 0.2643236321931813}
      stance_knee: {kp: 39.59027170303153, kd: 1.2542923106035657}
      swing_knee: {kp: 2.659266736341758, kd: 0.0417599636224317}
      stance_ankle: {kp: 34.37673566033499, kd: 0.468660304660532}
      swing_ankle: {kp: 6.67830659154538, kd: 0.41532936638662754}
      hip_adduction: {kp: 15.577485032854545, kd: 1.0572189419217235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14022397956982008, phi_a_st: 0.0717766199727208, dphi_b: -0.14213554748629326, dphi_k_st: 0.08031034045238483, dphi_k_sw: 0.10903268022305136, dphi_a_st: -0.034257289967550834, bias: -0.2282227800309404}
      inter_leg: {phi_t_st: 0.1549863623094051, phi_il: 0.06520901217059567, phi_k_st: 0.009069365110080763, phi_k_sw: -0.07493814645260342, phi_a_st: 0.020536139451401356, dphi_il: -0.28913181251581466, bias: 0.7055802215902446}
      stance_knee: {phi_k_st: -0.11518432652007257, dphi_k_st: 0.04144039119602597, bias: 0.116321755083462}
      swing_knee: {phi_k_sw: 0.06839230174804066, dphi_k_sw: -0.0656536615847561, bias: -0.09519986416087936}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.05897520234097, phi_a_st: 0.1800947472771704, phi_a_sw: 0.13058951913118125, dphi_t_st: 0.04057926980361675, dphi_il: 0.05373835498078245, dphi_k_st: -0.16477955553542772, dphi_a_st: -0.002690774536414868, dphi_a_sw: 0.04841728856119071, bias: -0.40929465756782774}
      swing_ankle: {phi_a_sw: -0.08818723661425686, dphi_a_sw: 0.03716278981396697, bias: -0.04046245031295907}
      hip_adduction: {phi_a_st: 0.08307937042304202, dphi_a_st: 0.126280340687317, phi_roll: 0.001917678555775717, phi_yaw: -0.08599881618715526, phi_add: 0.0937345230768751, dphi_roll: 0.3174858952785763, dphi_yaw: 0.08087445973278963, dphi_add: 0.08352200514302104, bias: 0.19649026469855357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9587503634075306, inter_leg: 1.1162620074302136, stance_knee: 0.9850202534294049, swing_knee: 1.052955993101689, stance_ankle: 1.0154325024576627, swing_ankle: 0.9838873964444699, hip_adduction: 1.0134141645585102}
    pd_gains:
      upper_body: {kp: 36.85520540973223, kd: 1.0682899712940948}
      inter_leg: {kp: 28.074107493358735, kd: 0.24067427412062467}
      stance_knee: {kp: 39.5834895150471, kd: 1.2396724516556274}
      swing_knee: {kp: 2.694711605043249, kd: 0.06234253941914812}
      stance_ankle: {kp: 34.442681474511964, kd: 0.4635728046939381}
      swing_ankle: {kp: 6.69933752761632, kd: 0.415374581472041}
      hip_adduction: {kp: 15.606804049060555, kd: 1.0883098678332488}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14409401451920992, phi_a_st: 0.0813384658096163, dphi_b: -0.14450209497457356, dphi_k_st: 0.08698812829138823, dphi_k_sw: 0.1099818478254562, dphi_a_st: -0.0391241109908133, bias: -0.22953581064266365}
      inter_leg: {phi_t_st: 0.16086217700312913, phi_il: 0.06548397054760072, phi_k_st: 0.03699009479337192, phi_k_sw: -0.057149745814419575, phi_a_st: 0.01816001472274432, dphi_il: -0.2775773689139809, bias: 0.7061120672313828}
      stance_knee: {phi_k_st: -0.09478784653867023, dphi_k_st: 0.018739973698041524, bias: 0.11696237854307968}
      swing_knee: {phi_k_sw: 0.07932462514875337, dphi_k_sw: -0.07379220590067077, bias: -0.1381968821807507}
      stance_ankle: {phi_b: -0.016427126779756378, phi_k_st: -0.03776629513502796, phi_a_st: 0.16381070405286274, phi_a_sw: 0.11456111992676887, dphi_t_st: 0.053605880139248926, dphi_il: 0.0644512063219204, dphi_k_st: -0.14322585724115786, dphi_a_st: -0.02120666316961583, dphi_a_sw: 0.07544338490129186, bias: -0.4100244569663325}
      swing_ankle: {phi_a_sw: -0.04031839869624236, dphi_a_sw: 0.025307306989269147, bias: -0.019618670833802365}
      hip_adduction: {phi_a_st: 0.11327614898851654, dphi_a_st: 0.0407993501923182, phi_roll: 0.008204776777316281, phi_yaw: -0.07750118381350674, phi_add: 0.08216444975356407, dphi_roll: 0.3124962928226895, dphi_yaw: 0.0599356449911022, dphi_add: 0.05401925458165018, bias: 0.19850809743154907}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9596769167103995, inter_leg: 1.1472030381296248, stance_knee: 0.977175825743109, swing_knee: 1.0487439171444453, stance_ankle: 1.015219266355551, swing_ankle: 0.9703783588741136, hip_adduction: 1.004560827349424}
    pd_gains:
      upper_body: {kp: 36.85976728938337, kd: 1.0813882013864073}
      inter_leg: {kp: 27.990590658100068, kd: 0.24492660351684134}
      stance_knee: {kp: 39.57891370897023, kd: 1.2640266449299613}
      swing_knee: {kp: 2.69864352490114, kd: 0.05246504938869743}
      stance_ankle: {kp: 34.4289667358053, kd: 0.44860507192125326}
      swing_ankle: {kp: 6.654433864328744, kd: 0.4174541654219}
      hip_adduction: {kp: 15.605505290547868, kd: 1.0871407328923621}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11644118200457154, phi_a_st: 0.07499967237295445, dphi_b: -0.12193597500760463, dphi_k_st: 0.07539658135537641, dphi_k_sw: 0.09546432934653551, dphi_a_st: -0.10212861607299661, bias: -0.23840502801721886}
      inter_leg: {phi_t_st: 0.13012011458954242, phi_il: 0.0487107760797441, phi_k_st: 0.02865539240866931, phi_k_sw: -0.0673876338716289, phi_a_st: 0.07891574232674747, dphi_il: -0.28748306312641847, bias: 0.7275528878656868}
      stance_knee: {phi_k_st: -0.11538730427685624, dphi_k_st: 0.04310979049752744, bias: 0.11225867312058849}
      swing_knee: {phi_k_sw: 0.09214302157190377, dphi_k_sw: -0.03210763208019741, bias: -0.07696204990767083}
      stance_ankle: {phi_b: -0.012590444287767316, phi_k_st: -0.03994356649393217, phi_a_st: 0.14842648940324646, phi_a_sw: 0.11407703029765556, dphi_t_st: 0.037992060852447, dphi_il: 0.05684203894924936, dphi_k_st: -0.16364178545007196, dphi_a_st: -0.01742534954645184, dphi_a_sw: 0.07147972967049755, bias: -0.4015382762495106}
      swing_ankle: {phi_a_sw: -0.05719160641264362, dphi_a_sw: 0.0870084227628306, bias: -0.02491726370627001}
      hip_adduction: {phi_a_st: 0.05805101532960506, dphi_a_st: 0.11836477970876132, phi_roll: -0.012028461751050424, phi_yaw: -0.08585534988469094, phi_add: 0.10941092994846251, dphi_roll: 0.31532441779871917, dphi_yaw: 0.06437701773291972, dphi_add: 0.05995517800294269, bias: 0.18661309000775064}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9557344133757321, inter_leg: 1.112966290654085, stance_knee: 0.991664760942262, swing_knee: 1.0470964136648495, stance_ankle: 1.027461467282141, swing_ankle: 0.9832255234249888, hip_adduction: 1.00723258334331}
    pd_gains:
      upper_body: {kp: 36.87013825066853, kd: 1.0645666312050563}
      inter_leg: {kp: 28.02121559662178, kd: 0.2384566011107147}
      stance_knee: {kp: 39.59121272175417, kd: 1.267906664180092}
      swing_knee: {kp: 2.681411226588697, kd: 0.0460567133557356}
      stance_ankle: {kp: 34.41454333605897, kd: 0.4276301078579713}
      swing_ankle: {kp: 6.6533122953912835, kd: 0.42244104057261905}
      hip_adduction: {kp: 15.597778771274946, kd: 1.0773845971929503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13256434490066452, phi_a_st: 0.08508941230234777, dphi_b: -0.1442336910663211, dphi_k_st: 0.07008265804247775, dphi_k_sw: 0.1148942782036735, dphi_a_st: -0.09971382024317046, bias: -0.2334660963409449}
      inter_leg: {phi_t_st: 0.13543022690885717, phi_il: 0.060115504497443545, phi_k_st: 0.028934717498654068, phi_k_sw: -0.0767382463703086, phi_a_st: 0.04515743379036787, dphi_il: -0.30164557825484023, bias: 0.7195419874185288}
      stance_knee: {phi_k_st: -0.10705739770934579, dphi_k_st: 0.04873255689189246, bias: 0.11164188300157796}
      swing_knee: {phi_k_sw: 0.09784696349540076, dphi_k_sw: -0.07871102423839367, bias: -0.13696242263199251}
      stance_ankle: {phi_b: 0.003633841426748119, phi_k_st: -0.056662958403285404, phi_a_st: 0.1602695724806249, phi_a_sw: 0.10999611270513092, dphi_t_st: 0.039095970435497146, dphi_il: 0.055639134226272945, dphi_k_st: -0.16107471885486055, dphi_a_st: -0.004048474778790816, dphi_a_sw: 0.051398877206053156, bias: -0.4013116108236156}
      swing_ankle: {phi_a_sw: -0.053681832859487764, dphi_a_sw: 0.08500468490017014, bias: -0.04792375781034566}
      hip_adduction: {phi_a_st: 0.05934495014076864, dphi_a_st: 0.018462847037456032, phi_roll: -0.0009197283296873318, phi_yaw: -0.08906386178523974, phi_add: 0.10329964588927955, dphi_roll: 0.32940605652082905, dphi_yaw: 0.06852217060626045, dphi_add: 0.05789867655352918, bias: 0.18547570676228242}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9512023637558708, inter_leg: 1.136464521456667, stance_knee: 1.0234508563639082, swing_knee: 1.0427885692289263, stance_ankle: 1.0025601290200963, swing_ankle: 0.9739354422260998, hip_adduction: 0.9883828326727641}
    pd_gains:
      upper_body: {kp: 36.846833119384534, kd: 1.0838982031812954}
      inter_leg: {kp: 28.008209495844145, kd: 0.2689916863146102}
      stance_knee: {kp: 39.592195252960025, kd: 1.2604707131140773}
      swing_knee: {kp: 2.6770316656690176, kd: 0.08955464353641251}
      stance_ankle: {kp: 34.451584101938266, kd: 0.4802434030882467}
      swing_ankle: {kp: 6.666202290474395, kd: 0.42212493448281907}
      hip_adduction: {kp: 15.574171614979711, kd: 1.114277940501333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14063683817120545, phi_a_st: 0.05183325487407321, dphi_b: -0.13701246408096576, dphi_k_st: 0.06595991234150074, dphi_k_sw: 0.07945901059435687, dphi_a_st: -0.0943996506184785, bias: -0.22611289015396546}
      inter_leg: {phi_t_st: 0.15253818107239844, phi_il: 0.03562157425451694, phi_k_st: 0.010985329807459827, phi_k_sw: -0.046820899659969724, phi_a_st: 0.03884049833268449, dphi_il: -0.2684122504536174, bias: 0.718994387444628}
      stance_knee: {phi_k_st: -0.12270992393255571, dphi_k_st: 0.036923890240628574, bias: 0.11493812829104098}
      swing_knee: {phi_k_sw: 0.09317363115378041, dphi_k_sw: -0.046875753389674354, bias: -0.09409443499507585}
      stance_ankle: {phi_b: -0.016275908182886826, phi_k_st: -0.07557434469390843, phi_a_st: 0.151367723180809, phi_a_sw: 0.10694329620874753, dphi_t_st: 0.04796900320838012, dphi_il: 0.07484904637141021, dphi_k_st: -0.15252864062673901, dphi_a_st: -0.004830458040210992, dphi_a_sw: 0.054861433559238885, bias: -0.38766204187424913}
      swing_ankle: {phi_a_sw: -0.05903038787436052, dphi_a_sw: 0.04258525080283973, bias: -0.03285716047417198}
      hip_adduction: {phi_a_st: 0.06888983601210213, dphi_a_st: 0.11971348251914966, phi_roll: -0.020069305856266675, phi_yaw: -0.08278188816650475, phi_add: 0.11074619073677894, dphi_roll: 0.2739753484695428, dphi_yaw: 0.07978049888166898, dphi_add: 0.09333326827378183, bias: 0.18914620126803736}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309697747535739, inter_leg: 1.1100603724381084, stance_knee: 0.9927513038976996, swing_knee: 1.0452942455584322, stance_ankle: 1.011003017435666, swing_ankle: 0.976880388434243, hip_adduction: 1.003292353546103}
    pd_gains:
      upper_body: {kp: 36.82435272001505, kd: 1.11768133674973}
      inter_leg: {kp: 28.069178962256995, kd: 0.22172064949288778}
      stance_knee: {kp: 39.589874530448796, kd: 1.267152167655121}
      swing_knee: {kp: 2.6625863934638754, kd: 0.06689988534024117}
      stance_ankle: {kp: 34.3810478296872, kd: 0.4745960744157364}
      swing_ankle: {kp: 6.679383297142974, kd: 0.4226659940300148}
      hip_adduction: {kp: 15.596850772952456, kd: 1.0593673402005095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14472133416283656, phi_a_st: 0.0923990373284687, dphi_b: -0.16510198708964371, dphi_k_st: 0.0770916650053717, dphi_k_sw: 0.09712093033733293, dphi_a_st: -0.03548610514385116, bias: -0.2206296450170013}
      inter_leg: {phi_t_st: 0.15557065612863188, phi_il: 0.07052806442928536, phi_k_st: 0.027661054573008534, phi_k_sw: -0.07494657539893076, phi_a_st: 0.01965727496113806, dphi_il: -0.2935922002112372, bias: 0.7130284819186102}
      stance_knee: {phi_k_st: -0.11575167955767052, dphi_k_st: 0.041420928383871784, bias: 0.11561672085481757}
      swing_knee: {phi_k_sw: 0.09622606025491974, dphi_k_sw: -0.07649903894686066, bias: -0.12874064132355734}
      stance_ankle: {phi_b: -0.002165039602575564, phi_k_st: -0.055900722244413226, phi_a_st: 0.17515150239948443, phi_a_sw: 0.10323314063936641, dphi_t_st: 0.04193554716539875, dphi_il: 0.05518487703197354, dphi_k_st: -0.16696407681505207, dphi_a_st: -0.0065759257041742005, dphi_a_sw: 0.0549291137359162, bias: -0.3925342002805366}
      swing_ankle: {phi_a_sw: -0.09048603121731606, dphi_a_sw: 0.02176798616732247, bias: -0.03662002125021385}
      hip_adduction: {phi_a_st: 0.08256603229243893, dphi_a_st: 0.11918417118627368, phi_roll: -0.005888583175733842, phi_yaw: -0.08690839882350512, phi_add: 0.107096126808076, dphi_roll: 0.31782262433102404, dphi_yaw: 0.06154847002590069, dphi_add: 0.062018297593101325, bias: 0.19652518223917131}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9631087640743553, inter_leg: 1.1268614121615932, stance_knee: 0.9912469423087684, swing_knee: 1.029109479126042, stance_ankle: 0.9564235396139718, swing_ankle: 0.9824913752875838, hip_adduction: 0.9862039026232573}
    pd_gains:
      upper_body: {kp: 36.84966394288192, kd: 1.0829521940245097}
      inter_leg: {kp: 28.007133361425506, kd: 0.24434521139452126}
      stance_knee: {kp: 39.58270285249285, kd: 1.2584046661008625}
      swing_knee: {kp: 2.67665639976569, kd: 0.05412719812454505}
      stance_ankle: {kp: 34.451515641347406, kd: 0.4312850255160399}
      swing_ankle: {kp: 6.692195951106115, kd: 0.43089650747752883}
      hip_adduction: {kp: 15.608565908576011, kd: 1.140910365623808}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13600150349942783, phi_a_st: 0.07394023144832243, dphi_b: -0.16201236937921965, dphi_k_st: 0.08800056476022995, dphi_k_sw: 0.11163640904728446, dphi_a_st: -0.05550767472616095, bias: -0.22146734413639066}
      inter_leg: {phi_t_st: 0.1446959443313296, phi_il: 0.02891084342756632, phi_k_st: 0.035752087659425356, phi_k_sw: -0.08689229880785701, phi_a_st: 0.04441356110757376, dphi_il: -0.27199046295547424, bias: 0.7292234655531382}
      stance_knee: {phi_k_st: -0.10863135110795942, dphi_k_st: 0.0374388865722842, bias: 0.121493194784702}
      swing_knee: {phi_k_sw: 0.07560860296406649, dphi_k_sw: -0.05327820675508685, bias: -0.08205814014073828}
      stance_ankle: {phi_b: -0.004520574326727833, phi_k_st: -0.06530904231752997, phi_a_st: 0.16467576999240965, phi_a_sw: 0.10747002141352653, dphi_t_st: 0.039809647896418186, dphi_il: 0.06668531627867887, dphi_k_st: -0.1772597905213228, dphi_a_st: 0.003219145548435272, dphi_a_sw: 0.05653381896491136, bias: -0.3996722820979052}
      swing_ankle: {phi_a_sw: -0.053454598558267584, dphi_a_sw: 0.07066186186921958, bias: -0.03414103753019106}
      hip_adduction: {phi_a_st: 0.0801116880909627, dphi_a_st: 0.10693767768866674, phi_roll: -0.029812445965466335, phi_yaw: -0.09388519481630793, phi_add: 0.10000095560234941, dphi_roll: 0.3250393270734474, dphi_yaw: 0.043342799728823905, dphi_add: 0.06486287143183625, bias: 0.1570827531654475}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311395694019391, inter_leg: 1.1145766461940956, stance_knee: 1.0035947364081932, swing_knee: 1.0631941382385017, stance_ankle: 0.9801150807509101, swing_ankle: 0.9758754999705767, hip_adduction: 0.9989553039196587}
    pd_gains:
      upper_body: {kp: 36.86000002130831, kd: 1.0741010894642646}
      inter_leg: {kp: 28.008769467205997, kd: 0.26794766775574946}
      stance_knee: {kp: 39.590802125679446, kd: 1.258754872070842}
      swing_knee: {kp: 2.676778081999151, kd: 0.08439098647706154}
      stance_ankle: {kp: 34.437925847859205, kd: 0.48139673778749165}
      swing_ankle: {kp: 6.666961327678226, kd: 0.4156568461783541}
      hip_adduction: {kp: 15.598682088172364, kd: 1.087101024512302}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12110495978430215, phi_a_st: 0.059759138182145254, dphi_b: -0.14059114955196683, dphi_k_st: 0.07378629886362234, dphi_k_sw: 0.09883265052222442, dphi_a_st: -0.034257289967550834, bias: -0.22690603842587115}
      inter_leg: {phi_t_st: 0.17588701013913793, phi_il: 0.06026059649277392, phi_k_st: 0.028926185605363912, phi_k_sw: -0.07710495087535725, phi_a_st: 0.04286582898740106, dphi_il: -0.2720853095999852, bias: 0.7265839014499231}
      stance_knee: {phi_k_st: -0.12184361262821308, dphi_k_st: 0.08284344662366941, bias: 0.11533225434370739}
      swing_knee: {phi_k_sw: 0.0955844084032521, dphi_k_sw: -0.062407627976077504, bias: -0.08603852694631901}
      stance_ankle: {phi_b: -0.005244133870992164, phi_k_st: -0.06527905677414045, phi_a_st: 0.16991275593722668, phi_a_sw: 0.11483645165938679, dphi_t_st: 0.015917589133485878, dphi_il: 0.07461255677981359, dphi_k_st: -0.17744005144274796, dphi_a_st: -0.0015084445887813057, dphi_a_sw: 0.05881325162939743, bias: -0.405067985047872}
      swing_ankle: {phi_a_sw: -0.10425466608553159, dphi_a_sw: 0.022322002620954254, bias: -0.022497304840722696}
      hip_adduction: {phi_a_st: 0.07626220476410701, dphi_a_st: 0.041293297524679674, phi_roll: -0.02199862213858747, phi_yaw: -0.08676059449976059, phi_add: 0.10371982258102555, dphi_roll: 0.2876946872380086, dphi_yaw: 0.060048983347261095, dphi_add: 0.0375727964306979, bias: 0.1865770394301931}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.951895788418366, inter_leg: 1.1394480739601278, stance_knee: 1.0292293561686294, swing_knee: 1.0765457393594973, stance_ankle: 1.011857232309587, swing_ankle: 0.9711216257451369, hip_adduction: 1.0001292864010765}
    pd_gains:
      upper_body: {kp: 36.84262992863866, kd: 1.0715795943350177}
      inter_leg: {kp: 28.021376696373068, kd: 0.2589853748177612}
      stance_knee: {kp: 39.59369600965631, kd: 1.2618799651679304}
      swing_knee: {kp: 2.651319352438736, kd: 0.04495899722317772}
      stance_ankle: {kp: 34.37534276055027, kd: 0.4610521082929949}
      swing_ankle: {kp: 6.665183093064786, kd: 0.41695567254729643}
      hip_adduction: {kp: 15.585881529169292, kd: 1.1038398047232805}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13895743750522901, phi_a_st: 0.05207186681122349, dphi_b: -0.14159570831944274, dphi_k_st: 0.052349598761735644, dphi_k_sw: 0.12784259349458593, dphi_a_st: -0.08959552140926548, bias: -0.22756095580469973}
      inter_leg: {phi_t_st: 0.15512961439090567, phi_il: 0.06189418398575513, phi_k_st: 0.01411005697961071, phi_k_sw: -0.08435294350678933, phi_a_st: 0.030119413011436967, dphi_il: -0.2654613817636865, bias: 0.7404673946365643}
      stance_knee: {phi_k_st: -0.11683644313276191, dphi_k_st: 0.03182660459249349, bias: 0.11766650172853592}
      swing_knee: {phi_k_sw: 0.10269761316854062, dphi_k_sw: -0.06453189986149797, bias: -0.10459901835919172}
      stance_ankle: {phi_b: -0.02318137862259199, phi_k_st: -0.055427024003069855, phi_a_st: 0.17527259430563286, phi_a_sw: 0.12939191994870433, dphi_t_st: 0.04188762947967305, dphi_il: 0.07516986723542354, dphi_k_st: -0.14333046660438378, dphi_a_st: -0.010251168513252716, dphi_a_sw: 0.05011173688711159, bias: -0.406630101881843}
      swing_ankle: {phi_a_sw: -0.03872158809076593, dphi_a_sw: 0.07870834310823802, bias: -0.028869233349509627}
      hip_adduction: {phi_a_st: 0.026429503749251446, dphi_a_st: 0.11694281951176352, phi_roll: -0.001268437424006588, phi_yaw: -0.08719413715144783, phi_add: 0.09527500583210204, dphi_roll: 0.2732835029256651, dphi_yaw: 0.0728184455065652, dphi_add: 0.08198949392641007, bias: 0.18022172126522082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9454986093593575, inter_leg: 1.1074675715766613, stance_knee: 1.0100016096970577, swing_knee: 1.064945488760316, stance_ankle: 1.0022200273435025, swing_ankle: 0.9795992937920095, hip_adduction: 1.012849065546932}
    pd_gains:
      upper_body: {kp: 36.855784266438896, kd: 1.0906017377344666}
      inter_leg: {kp: 28.00965126018408, kd: 0.2678445656804906}
      stance_knee: {kp: 39.56868732002225, kd: 1.2575234540987275}
      swing_knee: {kp: 2.650606111707676, kd: 0.06478124092460981}
      stance_ankle: {kp: 34.44940730460907, kd: 0.41745741640382983}
      swing_ankle: {kp: 6.681157801258686, kd: 0.4134668440604024}
      hip_adduction: {kp: 15.584390754820747, kd: 1.0921026441152406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13806661139987325, phi_a_st: 0.05663598107277034, dphi_b: -0.15690202709840917, dphi_k_st: 0.060432524619403356, dphi_k_sw: 0.10362588582050732, dphi_a_st: -0.03902565977476251, bias: -0.23042976925028505}
      inter_leg: {phi_t_st: 0.15147148541142347, phi_il: 0.07569960344886356, phi_k_st: 0.01871633760484882, phi_k_sw: -0.07579282639052061, phi_a_st: 0.02274994992958302, dphi_il: -0.2735601341919146, bias: 0.7364671082884627}
      stance_knee: {phi_k_st: -0.12237115670501372, dphi_k_st: 0.08897408093989165, bias: 0.10646818681118378}
      swing_knee: {phi_k_sw: 0.09951795239941794, dphi_k_sw: -0.08217036448631543, bias: -0.09148177705973076}
      stance_ankle: {phi_b: -0.011371246942046914, phi_k_st: -0.059124166787471344, phi_a_st: 0.15806080205519352, phi_a_sw: 0.1134122474481783, dphi_t_st: 0.030783200351570596, dphi_il: 0.0668767327224434, dphi_k_st: -0.1732153184851787, dphi_a_st: 0.0006132267092824992, dphi_a_sw: 0.03830347792068956, bias: -0.3964699473227752}
      swing_ankle: {phi_a_sw: -0.09909322627526615, dphi_a_sw: 0.0923939287136367, bias: -0.054534163777114626}
      hip_adduction: {phi_a_st: 0.06950285623056988, dphi_a_st: 0.04042165477643138, phi_roll: -0.03130779449597483, phi_yaw: -0.07643678031341263, phi_add: 0.13348856765490832, dphi_roll: 0.2892355467509227, dphi_yaw: 0.06615094133499283, dphi_add: 0.042538997963246686, bias: 0.1896617937827751}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194151316264004, inter_leg: 1.1077288853817322, stance_knee: 1.0107599502584432, swing_knee: 1.0409885560513148, stance_ankle: 0.9691025015063952, swing_ankle: 1.0049276579419608, hip_adduction: 1.0079699741483665}
    pd_gains:
      upper_body: {kp: 36.8525799428114, kd: 1.1117168748316235}
      inter_leg: {kp: 28.014325721362095, kd: 0.26724253568873835}
      stance_knee: {kp: 39.6004143457307, kd: 1.2798850328572238}
      swing_knee: {kp: 2.6687503225263045, kd: 0.06091406483888355}
      stance_ankle: {kp: 34.37702206195894, kd: 0.4516654444357821}
      swing_ankle: {kp: 6.661669942408713, kd: 0.4223441958558087}
      hip_adduction: {kp: 15.58750287052312, kd: 1.046420693276319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15289389083454907, phi_a_st: 0.09660395737611358, dphi_b: -0.15763050886003413, dphi_k_st: 0.09661014478522055, dphi_k_sw: 0.10584656313867043, dphi_a_st: -0.08478700211349974, bias: -0.21666301711399402}
      inter_leg: {phi_t_st: 0.13535898519708683, phi_il: 0.07813911742466984, phi_k_st: 0.024392893471300924, phi_k_sw: -0.07358435058009737, phi_a_st: 0.024000638468940596, dphi_il: -0.29221437269577927, bias: 0.7048443173434742}
      stance_knee: {phi_k_st: -0.13348652795989097, dphi_k_st: 0.03505773325139986, bias: 0.1117435067793585}
      swing_knee: {phi_k_sw: 0.08752500469059844, dphi_k_sw: -0.05139381895464217, bias: -0.14508834174686122}
      stance_ankle: {phi_b: -0.008267236737941061, phi_k_st: -0.04350673534883391, phi_a_st: 0.16771052487230229, phi_a_sw: 0.1248478779086972, dphi_t_st: 0.026906060472387347, dphi_il: 0.07131298165070137, dphi_k_st: -0.12733860911104106, dphi_a_st: 0.0077346426262104966, dphi_a_sw: 0.0574315340022815, bias: -0.404363939805509}
      swing_ankle: {phi_a_sw: -0.08768884530017348, dphi_a_sw: 0.06942455681527236, bias: -0.03910334520796528}
      hip_adduction: {phi_a_st: 0.08143039607633075, dphi_a_st: 0.110360652994731, phi_roll: -0.0066868128854585636, phi_yaw: -0.07549039363243219, phi_add: 0.12088418326872105, dphi_roll: 0.3247630978712017, dphi_yaw: 0.056272430381150054, dphi_add: 0.06641189882103933, bias: 0.16616341390291822}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9132169604580032, inter_leg: 1.144798692304265, stance_knee: 0.9961305626963789, swing_knee: 1.040240545066695, stance_ankle: 0.995743063502612, swing_ankle: 0.998117420336537, hip_adduction: 1.011575232509306}
    pd_gains:
      upper_body: {kp: 36.82726366569792, kd: 1.1031624169514833}
      inter_leg: {kp: 28.069022669692924, kd: 0.2696027396692454}
      stance_knee: {kp: 39.5817012345613, kd: 1.2489454249674186}
      swing_knee: {kp: 2.711101623189322, kd: 0.056806119969521895}
      stance_ankle: {kp: 34.38575187616266, kd: 0.4835473793697633}
      swing_ankle: {kp: 6.673306176857777, kd: 0.4164760279249585}
      hip_adduction: {kp: 15.580123020105807, kd: 1.048940988793166}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14439457740662803, phi_a_st: 0.081955223297632, dphi_b: -0.15877822777526734, dphi_k_st: 0.08226791030131957, dphi_k_sw: 0.1086264536909591, dphi_a_st: -0.030742411181961946, bias: -0.2196121558570592}
      inter_leg: {phi_t_st: 0.15228980874080444, phi_il: 0.09004841795428259, phi_k_st: 0.023811850179474618, phi_k_sw: -0.07341690703084995, phi_a_st: 0.01893227588172489, dphi_il: -0.2838098701554718, bias: 0.7047940503013712}
      stance_knee: {phi_k_st: -0.08953816730741494, dphi_k_st: 0.04368918853127353, bias: 0.11718976311091436}
      swing_knee: {phi_k_sw: 0.06668486150187664, dphi_k_sw: -0.07235407484811454, bias: -0.13907969010762902}
      stance_ankle: {phi_b: -0.011915846388783895, phi_k_st: -0.04338685620845447, phi_a_st: 0.1648117833699514, phi_a_sw: 0.12927702197284763, dphi_t_st: 0.0161083727428326, dphi_il: 0.049096689874890714, dphi_k_st: -0.16111032531758837, dphi_a_st: -0.012536875919215514, dphi_a_sw: 0.045966310204700996, bias: -0.4119782461648481}
      swing_ankle: {phi_a_sw: -0.08364962651671684, dphi_a_sw: 0.033195822983822, bias: -0.013977538187934277}
      hip_adduction: {phi_a_st: 0.09654873282369049, dphi_a_st: 0.11257639265085981, phi_roll: 0.00928652185398932, phi_yaw: -0.10152447155819459, phi_add: 0.09449560413622889, dphi_roll: 0.3244404215503768, dphi_yaw: 0.058631355981124886, dphi_add: 0.0637802990103843, bias: 0.19837883320600827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9353693330620103, inter_leg: 1.1366416475345036, stance_knee: 1.018280267072009, swing_knee: 1.073182648886082, stance_ankle: 0.9751325539685367, swing_ankle: 0.9774645080039398, hip_adduction: 1.0232391177691695}
    pd_gains:
      upper_body: {kp: 36.851233646679255, kd: 1.0700637833809648}
      inter_leg: {kp: 28.00975048099984, kd: 0.27046653853328334}
      stance_knee: {kp: 39.60238168843685, kd: 1.2755250519177963}
      swing_knee: {kp: 2.659081228649876, kd: 0.06496968746467446}
      stance_ankle: {kp: 34.37347812054133, kd: 0.43275355834909357}
      swing_ankle: {kp: 6.670749369038482, kd: 0.40463491694773274}
      hip_adduction: {kp: 15.591713219449561, kd: 1.0836422609378462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1402339726941806, phi_a_st: 0.057574133998160054, dphi_b: -0.13758916423109896, dphi_k_st: 0.08140367315350693, dphi_k_sw: 0.09667498237540746, dphi_a_st: -0.09465743752795377, bias: -0.21722525247912178}
      inter_leg: {phi_t_st: 0.1599106086349409, phi_il: 0.062300190551753086, phi_k_st: 0.028631782583196243, phi_k_sw: -0.08473238975303746, phi_a_st: 0.04144860822377115, dphi_il: -0.2909515256838559, bias: 0.701815263565054}
      stance_knee: {phi_k_st: -0.12158240246092863, dphi_k_st: 0.07818411772102725, bias: 0.11322590152208682}
      swing_knee: {phi_k_sw: 0.10842400466348569, dphi_k_sw: -0.059736823738655485, bias: -0.08754266834477979}
      stance_ankle: {phi_b: -0.012879365527827997, phi_k_st: -0.07454985643229078, phi_a_st: 0.16979447405764386, phi_a_sw: 0.141694056480573, dphi_t_st: 0.05070883976751178, dphi_il: 0.0706588851065074, dphi_k_st: -0.12875408867907306, dphi_a_st: -0.010957737526922078, dphi_a_sw: 0.05651514749802993, bias: -0.3926060281169654}
      swing_ankle: {phi_a_sw: -0.051299897082512744, dphi_a_sw: 0.08755909335509386, bias: -0.034646541835237875}
      hip_adduction: {phi_a_st: 0.07920707340170074, dphi_a_st: 0.047191237033169325, phi_roll: -0.01997103104446351, phi_yaw: -0.07084718367913542, phi_add: 0.12580051105596038, dphi_roll: 0.28747762680596567, dphi_yaw: 0.05374202301713223, dphi_add: 0.03879400981221893, bias: 0.15318816204523814}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568073490231389, inter_leg: 1.1454131287744105, stance_knee: 0.9945338462062754, swing_knee: 1.0615787648961645, stance_ankle: 1.017464865097355, swing_ankle: 1.002225173965595, hip_adduction: 1.015773015668147}
    pd_gains:
      upper_body: {kp: 36.83116887056112, kd: 1.0715050845381167}
      inter_leg: {kp: 28.026638679184074, kd: 0.23962227453788326}
      stance_knee: {kp: 39.59840729648668, kd: 1.2642571799229123}
      swing_knee: {kp: 2.7101836020225347, kd: 0.049138460654073034}
      stance_ankle: {kp: 34.37812194467182, kd: 0.4307543256520428}
      swing_ankle: {kp: 6.672222738534761, kd: 0.4249956070581706}
      hip_adduction: {kp: 15.606142302849399, kd: 1.0643850783067992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338991612559825, phi_a_st: 0.10188240161214511, dphi_b: -0.1395794427584774, dphi_k_st: 0.04526245608492473, dphi_k_sw: 0.11832848823310592, dphi_a_st: -0.05566264720099133, bias: -0.23548901235298497}
      inter_leg: {phi_t_st: 0.1380359974699256, phi_il: 0.05347525729610213, phi_k_st: 0.032764300163739886, phi_k_sw: -0.07002274663354117, phi_a_st: 0.02734703893136286, dphi_il: -0.2938479886721769, bias: 0.7208289604322248}
      stance_knee: {phi_k_st: -0.09470668729393414, dphi_k_st: 0.04077067193959143, bias: 0.12240520619570643}
      swing_knee: {phi_k_sw: 0.08563731831653151, dphi_k_sw: -0.0550140935117288, bias: -0.10448431106440471}
      stance_ankle: {phi_b: -0.004660135660995781, phi_k_st: -0.04859219213250384, phi_a_st: 0.15279109479343214, phi_a_sw: 0.11086004964127939, dphi_t_st: 0.040487790953029935, dphi_il: 0.0513234993501428, dphi_k_st: -0.16756838437943217, dphi_a_st: -0.016591048678582025, dphi_a_sw: 0.06140270963359044, bias: -0.3937242873042843}
      swing_ankle: {phi_a_sw: -0.10150072375620399, dphi_a_sw: 0.0822594908825339, bias: -0.041132535738851846}
      hip_adduction: {phi_a_st: 0.07828252566635446, dphi_a_st: 0.024370160705792336, phi_roll: -0.006235042031196849, phi_yaw: -0.07985647937701368, phi_add: 0.11524247368391832, dphi_roll: 0.28664562132992233, dphi_yaw: 0.07394071711970081, dphi_add: 0.055664700315858844, bias: 0.18920896450148664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9529598134557478, inter_leg: 1.103398093918653, stance_knee: 0.9852440915572037, swing_knee: 1.0505941864152237, stance_ankle: 1.0260964037879372, swing_ankle: 1.0085534361707478, hip_adduction: 0.9920555517128861}
    pd_gains:
      upper_body: {kp: 36.863252392753836, kd: 1.1035210561601927}
      inter_leg: {kp: 28.025422066674075, kd: 0.2611621294364601}
      stance_knee: {kp: 39.61140596468467, kd: 1.26946654600711}
      swing_knee: {kp: 2.6818370964337004, kd: 0.08576523830833964}
      stance_ankle: {kp: 34.410160119472664, kd: 0.4325780135452822}
      swing_ankle: {kp: 6.6645233578871546, kd: 0.4207374594403747}
      hip_adduction: {kp: 15.574085700992379, kd: 1.058509155597113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12782950064200946, phi_a_st: 0.0803223779389057, dphi_b: -0.16901106184198605, dphi_k_st: 0.07096107947733211, dphi_k_sw: 0.08974328872469137, dphi_a_st: -0.061963215788243556, bias: -0.24205006308520863}
      inter_leg: {phi_t_st: 0.1418656211272611, phi_il: 0.03890319974049761, phi_k_st: 0.023250554096483123, phi_k_sw: -0.07763811001825524, phi_a_st: 0.0355058082407035, dphi_il: -0.28590135796872257, bias: 0.7269699554059096}
      stance_knee: {phi_k_st: -0.10581697916292725, dphi_k_st: 0.02967446662049899, bias: 0.11639358970062136}
      swing_knee: {phi_k_sw: 0.09387631581326888, dphi_k_sw: -0.08196281426043432, bias: -0.11260508940150718}
      stance_ankle: {phi_b: -0.007429169623648148, phi_k_st: -0.061595212444441896, phi_a_st: 0.1466441821400224, phi_a_sw: 0.14016345375804445, dphi_t_st: 0.011150238922355522, dphi_il: 0.04215965426164083, dphi_k_st: -0.1288621348590215, dphi_a_st: -0.010825477336622175, dphi_a_sw: 0.047955448372294436, bias: -0.39074494018068484}
      swing_ankle: {phi_a_sw: -0.09242784250471424, dphi_a_sw: 0.010814555949416778, bias: -0.03635038108732813}
      hip_adduction: {phi_a_st: 0.06644028264667638, dphi_a_st: 0.11943674888803546, phi_roll: 0.0030631170187105407, phi_yaw: -0.09274495927591743, phi_add: 0.10869366546573009, dphi_roll: 0.31542721674062685, dphi_yaw: 0.06316717161420056, dphi_add: 0.08615089281694184, bias: 0.19768993454921535}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324119513124405, inter_leg: 1.1063220756861878, stance_knee: 0.9955363446924194, swing_knee: 1.0402790147027923, stance_ankle: 0.9730556796111444, swing_ankle: 1.0065101229932036, hip_adduction: 1.0031253179465935}
    pd_gains:
      upper_body: {kp: 36.858974579801526, kd: 1.1109823488547192}
      inter_leg: {kp: 28.020089059743203, kd: 0.27092255726589265}
      stance_knee: {kp: 39.6054844963726, kd: 1.2775821132473206}
      swing_knee: {kp: 2.670607911886173, kd: 0.06726631225150567}
      stance_ankle: {kp: 34.375446158961445, kd: 0.4494041320400801}
      swing_ankle: {kp: 6.657003100799456, kd: 0.43511344051578726}
      hip_adduction: {kp: 15.583842663529113, kd: 1.0490743483960083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14934139389722215, phi_a_st: 0.09245951571731555, dphi_b: -0.15391209400902423, dphi_k_st: 0.08962913163063682, dphi_k_sw: 0.10554438076445435, dphi_a_st: -0.0910729278501223, bias: -0.20141505647734395}
      inter_leg: {phi_t_st: 0.14359697317871817, phi_il: 0.07216605953184749, phi_k_st: 0.02962912083503819, phi_k_sw: -0.06650634724799936, phi_a_st: 0.019216967701383987, dphi_il: -0.2887668532388263, bias: 0.7088078935769392}
      stance_knee: {phi_k_st: -0.12770563141012634, dphi_k_st: 0.028730185423589953, bias: 0.11076489561346546}
      swing_knee: {phi_k_sw: 0.08655387938335746, dphi_k_sw: -0.04778409581675151, bias: -0.14286818226758416}
      stance_ankle: {phi_b: -0.010988131544240285, phi_k_st: -0.04545069951435097, phi_a_st: 0.1830941122994478, phi_a_sw: 0.1265370400972412, dphi_t_st: 0.03167709530413436, dphi_il: 0.07101204326910839, dphi_k_st: -0.12356038484620692, dphi_a_st: -0.0031069041380174254, dphi_a_sw: 0.06048278330559586, bias: -0.40438266399443223}
      swing_ankle: {phi_a_sw: -0.0922999789510931, dphi_a_sw: 0.06267860651524315, bias: -0.04430962458993774}
      hip_adduction: {phi_a_st: 0.06954977879664306, dphi_a_st: 0.11100624050592352, phi_roll: 0.0016519006007038807, phi_yaw: -0.07721241364999094, phi_add: 0.12454008767388901, dphi_roll: 0.3165839993867344, dphi_yaw: 0.06125720829034797, dphi_add: 0.06028484324425486, bias: 0.15964965937192088}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346945658382124, inter_leg: 1.144963949196325, stance_knee: 0.9940915546663964, swing_knee: 1.0420114729873415, stance_ankle: 1.0079167781957878, swing_ankle: 0.9723354045122483, hip_adduction: 1.015418158668779}
    pd_gains:
      upper_body: {kp: 36.83392192282568, kd: 1.1107766967883144}
      inter_leg: {kp: 28.018448270923194, kd: 0.22139345157684723}
      stance_knee: {kp: 39.58399972492623, kd: 1.24443411905677}
      swing_knee: {kp: 2.67768180906062, kd: 0.06811209194497357}
      stance_ankle: {kp: 34.429958371009505, kd: 0.4478383641851569}
      swing_ankle: {kp: 6.677503411749299, kd: 0.41341694041972565}
      hip_adduction: {kp: 15.593464985666907, kd: 1.0485698372564851}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12495767805454071, phi_a_st: 0.08915686932718389, dphi_b: -0.15517640292553095, dphi_k_st: 0.07027819747385883, dphi_k_sw: 0.10787119398887197, dphi_a_st: -0.0427638100362578, bias: -0.22489403203871403}
      inter_leg: {phi_t_st: 0.1608828490029343, phi_il: 0.08884671559484639, phi_k_st: 0.02854263873145366, phi_k_sw: -0.056920081988158476, phi_a_st: 0.024862339009859943, dphi_il: -0.2920625206417341, bias: 0.7085520753115934}
      stance_knee: {phi_k_st: -0.13859623636587998, dphi_k_st: 0.04276894636544927, bias: 0.12575932289942351}
      swing_knee: {phi_k_sw: 0.056618796317775076, dphi_k_sw: -0.0716435111390466, bias: -0.11270588447163649}
      stance_ankle: {phi_b: 0.004154106579427809, phi_k_st: -0.05120643172776445, phi_a_st: 0.16989697456513245, phi_a_sw: 0.11752864751969859, dphi_t_st: 0.0103108651862329, dphi_il: 0.06356466833320693, dphi_k_st: -0.17436856177407017, dphi_a_st: 4.285796736687615e-06, dphi_a_sw: 0.053180044468143395, bias: -0.40348013074372935}
      swing_ankle: {phi_a_sw: -0.0888328376471786, dphi_a_sw: 0.016740197453749387, bias: -0.04061982759611509}
      hip_adduction: {phi_a_st: 0.09113609304072862, dphi_a_st: 0.13889318979100018, phi_roll: -0.00045507777160436365, phi_yaw: -0.11731099902030066, phi_add: 0.10715751127655417, dphi_roll: 0.30570681045575393, dphi_yaw: 0.06943682078184396, dphi_add: 0.06729005275045111, bias: 0.18209670402306635}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928181534111825, inter_leg: 1.1130790616927024, stance_knee: 0.9917679455079486, swing_knee: 1.051333211379213, stance_ankle: 1.009217726187801, swing_ankle: 0.9728510405599764, hip_adduction: 1.0013498699182612}
    pd_gains:
      upper_body: {kp: 36.85201191369374, kd: 1.1146759535393311}
      inter_leg: {kp: 28.067417560715768, kd: 0.24026232315850066}
      stance_knee: {kp: 39.59675673266649, kd: 1.2534530723655355}
      swing_knee: {kp: 2.674382844715925, kd: 0.06908435442650618}
      stance_ankle: {kp: 34.39566635167684, kd: 0.4909508773173854}
      swing_ankle: {kp: 6.663967502382907, kd: 0.4308941131356395}
      hip_adduction: {kp: 15.597004172751925, kd: 1.0644356879649364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14308524005581152, phi_a_st: 0.09217446418251375, dphi_b: -0.16012655481945282, dphi_k_st: 0.0703163528052749, dphi_k_sw: 0.10190005537987208, dphi_a_st: -0.04409144398587188, bias: -0.21494563300502542}
      inter_leg: {phi_t_st: 0.1411032178317563, phi_il: 0.07189615500183612, phi_k_st: 0.03744462043533178, phi_k_sw: -0.08251014348494003, phi_a_st: 0.014127120791389235, dphi_il: -0.2871934054095914, bias: 0.7117059859439319}
      stance_knee: {phi_k_st: -0.11429241926908361, dphi_k_st: 0.026744216105662237, bias: 0.11664068782319041}
      swing_knee: {phi_k_sw: 0.1027823800244072, dphi_k_sw: -0.08594391391097446, bias: -0.12476354629613691}
      stance_ankle: {phi_b: -0.005794872107717233, phi_k_st: -0.06153024104693958, phi_a_st: 0.1691935796039501, phi_a_sw: 0.1000239125159955, dphi_t_st: 0.039450626106130524, dphi_il: 0.07916536501005542, dphi_k_st: -0.16487295313418066, dphi_a_st: -0.008485325276805062, dphi_a_sw: 0.06597761900366274, bias: -0.393841073895826}
      swing_ankle: {phi_a_sw: -0.09164510265635686, dphi_a_sw: 0.018159975819388753, bias: -0.034850836725751747}
      hip_adduction: {phi_a_st: 0.07956114474882618, dphi_a_st: 0.12371689256160906, phi_roll: -0.007180260219992103, phi_yaw: -0.09522177952104749, phi_add: 0.10048151543156972, dphi_roll: 0.31509548132113274, dphi_yaw: 0.06605445506627408, dphi_add: 0.0552120747718029, bias: 0.1971296263526607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9154152275688864, inter_leg: 1.15106686084592, stance_knee: 0.9945338462062754, swing_knee: 1.0497751326843137, stance_ankle: 1.017464865097355, swing_ankle: 0.9829662690646295, hip_adduction: 1.015773015668147}
    pd_gains:
      upper_body: {kp: 36.83116887056112, kd: 1.0664061168996362}
      inter_leg: {kp: 28.07100769745634, kd: 0.2679198287901103}
      stance_knee: {kp: 39.590733942944034, kd: 1.2642571799229123}
      swing_knee: {kp: 2.666490921296805, kd: 0.04740687525149976}
      stance_ankle: {kp: 34.37434693695385, kd: 0.43997258972544623}
      swing_ankle: {kp: 6.672222738534761, kd: 0.42773885506448756}
      hip_adduction: {kp: 15.575982262009246, kd: 1.0643850783067992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12984259784100516, phi_a_st: 0.10188240161214511, dphi_b: -0.1466839342147067, dphi_k_st: 0.04998374010136851, dphi_k_sw: 0.10447913593068202, dphi_a_st: -0.09506178376636312, bias: -0.23478247762283624}
      inter_leg: {phi_t_st: 0.1438347022410375, phi_il: 0.06718622989273641, phi_k_st: 0.02237418277013559, phi_k_sw: -0.06793051142063285, phi_a_st: 0.046891958585151224, dphi_il: -0.30138457543772273, bias: 0.7262381094334978}
      stance_knee: {phi_k_st: -0.09470668729393414, dphi_k_st: 0.03773054863507322, bias: 0.1258682959846483}
      swing_knee: {phi_k_sw: 0.06876313907346604, dphi_k_sw: -0.060092660443243635, bias: -0.09845389428580999}
      stance_ankle: {phi_b: -0.023234633919867412, phi_k_st: -0.0564380143209174, phi_a_st: 0.1653878315644427, phi_a_sw: 0.11086004964127939, dphi_t_st: 0.0343111963576552, dphi_il: 0.07131346767154689, dphi_k_st: -0.14544776521950828, dphi_a_st: -0.00043619127675112836, dphi_a_sw: 0.05472229816573129, bias: -0.4087437403568073}
      swing_ankle: {phi_a_sw: -0.04998635156991314, dphi_a_sw: 0.09094395344313441, bias: -0.02847310528028734}
      hip_adduction: {phi_a_st: 0.023746163907946285, dphi_a_st: 0.11774023226868115, phi_roll: -0.006235042031196849, phi_yaw: -0.07985647937701368, phi_add: 0.09854458972001699, dphi_roll: 0.28484838534801454, dphi_yaw: 0.07847752719775418, dphi_add: 0.080969779055591, bias: 0.16211115178945668}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9171141030637016, inter_leg: 1.1478517261851384, stance_knee: 0.9927858076479126, swing_knee: 1.0588356203081657, stance_ankle: 1.0180998385381834, swing_ankle: 1.0051722760536241, hip_adduction: 1.0103760750639676}
    pd_gains:
      upper_body: {kp: 36.85865573888568, kd: 1.1014049354155027}
      inter_leg: {kp: 28.05750701236817, kd: 0.2701020263521001}
      stance_knee: {kp: 39.58839336349817, kd: 1.239315567864761}
      swing_knee: {kp: 2.6863023100200554, kd: 0.05722549000075966}
      stance_ankle: {kp: 34.39615945706423, kd: 0.4379889470339879}
      swing_ankle: {kp: 6.668917325568677, kd: 0.4216849427719294}
      hip_adduction: {kp: 15.59232458282997, kd: 1.076228420515078}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13958213914085657, phi_a_st: 0.08841771768079697, dphi_b: -0.14990482627490212, dphi_k_st: 0.07004891364022682, dphi_k_sw: 0.1056108703468301, dphi_a_st: -0.04014829816722786, bias: -0.21041918994663197}
      inter_leg: {phi_t_st: 0.14541531699092444, phi_il: 0.06537992366526671, phi_k_st: 0.025505981808985098, phi_k_sw: -0.060505089833400666, phi_a_st: 0.011134828584324248, dphi_il: -0.3052624988736924, bias: 0.7097861296293356}
      stance_knee: {phi_k_st: -0.09809538599342542, dphi_k_st: 0.04549782076078657, bias: 0.11443329176863158}
      swing_knee: {phi_k_sw: 0.0703965819396204, dphi_k_sw: -0.054138356080298836, bias: -0.14824388545270523}
      stance_ankle: {phi_b: -0.011496476132136346, phi_k_st: -0.058911905192239704, phi_a_st: 0.18747229713614805, phi_a_sw: 0.1165557598031535, dphi_t_st: 0.020835063478963082, dphi_il: 0.04673321736967466, dphi_k_st: -0.14748922807128115, dphi_a_st: -0.011707894525584775, dphi_a_sw: 0.058113840566648395, bias: -0.39767881960808377}
      swing_ankle: {phi_a_sw: -0.0918015892933224, dphi_a_sw: 0.022182255007893923, bias: -0.021389253808570617}
      hip_adduction: {phi_a_st: 0.0821200812001933, dphi_a_st: 0.0414243764756093, phi_roll: 0.002117315716402357, phi_yaw: -0.07603389183813027, phi_add: 0.08325413869180272, dphi_roll: 0.31850288555795975, dphi_yaw: 0.06605355929838619, dphi_add: 0.059735000210874835, bias: 0.2031040127270325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9309983016207424, inter_leg: 1.1404396279665032, stance_knee: 1.0115136865234422, swing_knee: 1.0351598016398824, stance_ankle: 0.9688926562042529, swing_ankle: 0.9961948646270946, hip_adduction: 1.011632599775301}
    pd_gains:
      upper_body: {kp: 36.84731563780133, kd: 1.062781114712071}
      inter_leg: {kp: 28.02520093746854, kd: 0.27763446589148494}
      stance_knee: {kp: 39.60023501333749, kd: 1.2683245446845797}
      swing_knee: {kp: 2.6662035436352367, kd: 0.08641636688097695}
      stance_ankle: {kp: 34.376095630956286, kd: 0.43397296844657723}
      swing_ankle: {kp: 6.664121953016412, kd: 0.4274728837119759}
      hip_adduction: {kp: 15.591909009713628, kd: 1.080342134729699}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1518329099752042, phi_a_st: 0.09701524054121677, dphi_b: -0.1141916875253402, dphi_k_st: 0.08188723339053341, dphi_k_sw: 0.09752564030287271, dphi_a_st: -0.08243670494555076, bias: -0.20945517104778477}
      inter_leg: {phi_t_st: 0.16355413603939203, phi_il: 0.08562295408987625, phi_k_st: 0.031114157834332797, phi_k_sw: -0.07230959757477315, phi_a_st: 0.056623691915776764, dphi_il: -0.287342250875746, bias: 0.7186136278550244}
      stance_knee: {phi_k_st: -0.10498481131133995, dphi_k_st: 0.0800813140509782, bias: 0.10595198545440337}
      swing_knee: {phi_k_sw: 0.10847316638930254, dphi_k_sw: -0.049430984937192, bias: -0.08659547564132496}
      stance_ankle: {phi_b: -0.01598643455517718, phi_k_st: -0.06741098200380366, phi_a_st: 0.18086731482715487, phi_a_sw: 0.14329865673370132, dphi_t_st: 0.050070462767289624, dphi_il: 0.07804982604828979, dphi_k_st: -0.10367340864447498, dphi_a_st: -0.01078877011216893, dphi_a_sw: 0.06526350118035709, bias: -0.3963748588027351}
      swing_ankle: {phi_a_sw: -0.03926145019040086, dphi_a_sw: 0.06080439769842744, bias: -0.02472632912621939}
      hip_adduction: {phi_a_st: 0.07712629307225302, dphi_a_st: 0.10724142348703804, phi_roll: -0.012083097596298203, phi_yaw: -0.08894680756294235, phi_add: 0.10963762640887273, dphi_roll: 0.2882891851657321, dphi_yaw: 0.06246373184791626, dphi_add: 0.048179465261489474, bias: 0.1725278434965371}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9403781851391189, inter_leg: 1.123789105697203, stance_knee: 0.9901171105213773, swing_knee: 1.059127521312795, stance_ankle: 1.0119384732861059, swing_ankle: 0.9894277966687932, hip_adduction: 0.9992259079452634}
    pd_gains:
      upper_body: {kp: 36.865383178072314, kd: 1.0756642595926125}
      inter_leg: {kp: 28.016679665978966, kd: 0.22761565041723886}
      stance_knee: {kp: 39.589449967398814, kd: 1.2675305413954774}
      swing_knee: {kp: 2.6839319573211142, kd: 0.08354057426990394}
      stance_ankle: {kp: 34.3745287217604, kd: 0.4736786873882286}
      swing_ankle: {kp: 6.6693602690407365, kd: 0.4136848024912746}
      hip_adduction: {kp: 15.592945914270878, kd: 1.0804134070578149}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13800178982421574, phi_a_st: 0.08010112641692672, dphi_b: -0.14838532010770183, dphi_k_st: 0.07867512059398939, dphi_k_sw: 0.11188238147770913, dphi_a_st: -0.029179305445777088, bias: -0.22065214717420692}
      inter_leg: {phi_t_st: 0.18378174281055282, phi_il: 0.07127983950094494, phi_k_st: 0.027646550455682074, phi_k_sw: -0.07708118104957475, phi_a_st: -0.003371571442979734, dphi_il: -0.30362093718195315, bias: 0.7226475434251777}
      stance_knee: {phi_k_st: -0.12111215941310038, dphi_k_st: 0.02985690022884552, bias: 0.12212612675404894}
      swing_knee: {phi_k_sw: 0.09920773901510095, dphi_k_sw: -0.07887103944452455, bias: -0.13634342268270722}
      stance_ankle: {phi_b: -0.008560402976475614, phi_k_st: -0.06665089122918363, phi_a_st: 0.17298124378864943, phi_a_sw: 0.12680978275319146, dphi_t_st: 0.04501058636354438, dphi_il: 0.06175301775160649, dphi_k_st: -0.16856912898177603, dphi_a_st: 0.005988937583732555, dphi_a_sw: 0.04989647089624937, bias: -0.3991416307179296}
      swing_ankle: {phi_a_sw: -0.06253651688425577, dphi_a_sw: 0.022543293251718846, bias: -0.023615579176868903}
      hip_adduction: {phi_a_st: 0.08118237817160574, dphi_a_st: 0.03262042010928715, phi_roll: -0.002586855288698825, phi_yaw: -0.09209311800268374, phi_add: 0.10290483135855298, dphi_roll: 0.2943673636668148, dphi_yaw: 0.09887171610435046, dphi_add: 0.05558906918977512, bias: 0.1948669325625144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9532629550232317, inter_leg: 1.1467453264988394, stance_knee: 0.9907682487581486, swing_knee: 1.0277822189764656, stance_ankle: 0.9835183016736986, swing_ankle: 0.9907049093949081, hip_adduction: 1.0079247307024815}
    pd_gains:
      upper_body: {kp: 36.850338996301126, kd: 1.1033414500925336}
      inter_leg: {kp: 28.017630532552737, kd: 0.24516237135951133}
      stance_knee: {kp: 39.585358766714656, kd: 1.2697374644994004}
      swing_knee: {kp: 2.6332131827406853, kd: 0.04972851318301308}
      stance_ankle: {kp: 34.41206841219952, kd: 0.45038625371118934}
      swing_ankle: {kp: 6.663948511272942, kd: 0.4216681907943866}
      hip_adduction: {kp: 15.586116320702784, kd: 1.1157789211326414}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13626061408333992, phi_a_st: 0.10509999817986664, dphi_b: -0.16371533419820872, dphi_k_st: 0.06302576222283973, dphi_k_sw: 0.07114181537592233, dphi_a_st: -0.08752942600847405, bias: -0.2332667316525592}
      inter_leg: {phi_t_st: 0.17700175812189767, phi_il: 0.05909278375720927, phi_k_st: 0.02968343319233073, phi_k_sw: -0.08113275396759043, phi_a_st: 0.02832767649099825, dphi_il: -0.29422889771381494, bias: 0.7317246023428079}
      stance_knee: {phi_k_st: -0.13383415312053806, dphi_k_st: 0.04440618033714838, bias: 0.11173395165032167}
      swing_knee: {phi_k_sw: 0.07950646968910634, dphi_k_sw: -0.04966354711596997, bias: -0.0915581455356172}
      stance_ankle: {phi_b: -0.00646993514080173, phi_k_st: -0.04928664061869564, phi_a_st: 0.16948476685358133, phi_a_sw: 0.1225383540010895, dphi_t_st: 0.03294236139556939, dphi_il: 0.07233609302432116, dphi_k_st: -0.180513822046535, dphi_a_st: -0.018751659756300422, dphi_a_sw: 0.035096634690290014, bias: -0.38451188195674213}
      swing_ankle: {phi_a_sw: -0.03438445130521834, dphi_a_sw: 0.01958024820311014, bias: -0.048297672934774494}
      hip_adduction: {phi_a_st: 0.07257527144192798, dphi_a_st: 0.04853749730261311, phi_roll: -0.028927198063637305, phi_yaw: -0.0895644592572375, phi_add: 0.09320632926416239, dphi_roll: 0.28876684942005293, dphi_yaw: 0.049387669180736726, dphi_add: 0.07665485725349278, bias: 0.17211606900759407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311395694019391, inter_leg: 1.1493201461119238, stance_knee: 0.9843569560265317, swing_knee: 1.0422628046501345, stance_ankle: 0.9962389603018402, swing_ankle: 0.9817566151755637, hip_adduction: 0.9989553039196587}
    pd_gains:
      upper_body: {kp: 36.83069687647541, kd: 1.1146107375335075}
      inter_leg: {kp: 28.071971770584774, kd: 0.22874110139148135}
      stance_knee: {kp: 39.59027170303153, kd: 1.2542923106035657}
      swing_knee: {kp: 2.713818633199458, kd: 0.06411514150005312}
      stance_ankle: {kp: 34.38388634766853, kd: 0.4732851098971345}
      swing_ankle: {kp: 6.67830659154538, kd: 0.4139828115457053}
      hip_adduction: {kp: 15.585302951125794, kd: 1.05617848930597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1390481278682437, phi_a_st: 0.08155416202286118, dphi_b: -0.15611047199560843, dphi_k_st: 0.08416973145886815, dphi_k_sw: 0.10903268022305136, dphi_a_st: -0.034257289967550834, bias: -0.21995138335087147}
      inter_leg: {phi_t_st: 0.1549863623094051, phi_il: 0.07542145919853069, phi_k_st: 0.023468869718058758, phi_k_sw: -0.07195710152671168, phi_a_st: 0.020536139451401356, dphi_il: -0.28913181251581466, bias: 0.7034011134571938}
      stance_knee: {phi_k_st: -0.13638338470131675, dphi_k_st: 0.03925633851260895, bias: 0.12184373926517211}
      swing_knee: {phi_k_sw: 0.06839230174804066, dphi_k_sw: -0.07345529329678749, bias: -0.125711804804408}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.05062209124222607, phi_a_st: 0.1800947472771704, phi_a_sw: 0.11947488700210131, dphi_t_st: 0.02311891143437676, dphi_il: 0.06765370422941079, dphi_k_st: -0.16123428714784505, dphi_a_st: 0.007909555355041623, dphi_a_sw: 0.05063173606668857, bias: -0.40929465756782774}
      swing_ankle: {phi_a_sw: -0.08818723661425686, dphi_a_sw: 0.03716278981396697, bias: -0.04354208712981302}
      hip_adduction: {phi_a_st: 0.08307937042304202, dphi_a_st: 0.11744825882010355, phi_roll: -0.0026869330775009027, phi_yaw: -0.1070596728148903, phi_add: 0.10371982258102555, dphi_roll: 0.3188768950508762, dphi_yaw: 0.06502207617378686, dphi_add: 0.05855658560040547, bias: 0.19649026469855357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9145746415148057, inter_leg: 1.146703072246762, stance_knee: 1.0289004552187604, swing_knee: 1.0696473971511529, stance_ankle: 1.016868093844441, swing_ankle: 0.9987401763778796, hip_adduction: 1.0135332073285812}
    pd_gains:
      upper_body: {kp: 36.86678738755799, kd: 1.1034690142591765}
      inter_leg: {kp: 28.009488435666025, kd: 0.265686816242542}
      stance_knee: {kp: 39.58461749627477, kd: 1.235434260663625}
      swing_knee: {kp: 2.691450371355163, kd: 0.06855306872670332}
      stance_ankle: {kp: 34.4092637029943, kd: 0.42169284310169686}
      swing_ankle: {kp: 6.6981448792816, kd: 0.41818221141094475}
      hip_adduction: {kp: 15.605515890828611, kd: 1.1161458939104554}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14265096239934177, phi_a_st: 0.08203910729787149, dphi_b: -0.14063589315024985, dphi_k_st: 0.06510993120366476, dphi_k_sw: 0.09604503378358836, dphi_a_st: -0.041109715276560065, bias: -0.21268260688005056}
      inter_leg: {phi_t_st: 0.16427018748648384, phi_il: 0.07192045234212763, phi_k_st: 0.03666941608707431, phi_k_sw: -0.08957213367241756, phi_a_st: 0.014323802471365643, dphi_il: -0.30756142417094584, bias: 0.7247785917537798}
      stance_knee: {phi_k_st: -0.10591785018395534, dphi_k_st: 0.04634548515887209, bias: 0.09584007595631008}
      swing_knee: {phi_k_sw: 0.0785087339061901, dphi_k_sw: -0.05700558934468044, bias: -0.07202575324848173}
      stance_ankle: {phi_b: -0.0016083236893180393, phi_k_st: -0.0628465324838356, phi_a_st: 0.14154307504775104, phi_a_sw: 0.11904865642761285, dphi_t_st: 0.01219099779561929, dphi_il: 0.06404125410793934, dphi_k_st: -0.14072956166647185, dphi_a_st: -0.006138332754924749, dphi_a_sw: 0.053740649239235425, bias: -0.4156126729246462}
      swing_ankle: {phi_a_sw: -0.04368913927723424, dphi_a_sw: 0.006499620640867733, bias: -0.04308189097341451}
      hip_adduction: {phi_a_st: 0.08718440873502345, dphi_a_st: 0.12586065180163028, phi_roll: -0.0037520189054637398, phi_yaw: -0.06525772880154883, phi_add: 0.11751607025535643, dphi_roll: 0.3076698424862294, dphi_yaw: 0.07214993609175617, dphi_add: 0.05972560138422618, bias: 0.2037146885991599}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9249348514105984, inter_leg: 1.1086446758691668, stance_knee: 0.9955004302262109, swing_knee: 1.0399912139422378, stance_ankle: 0.9845184140731047, swing_ankle: 0.981360443778925, hip_adduction: 1.0124984091346814}
    pd_gains:
      upper_body: {kp: 36.85335761508365, kd: 1.116716882651767}
      inter_leg: {kp: 28.021666205641427, kd: 0.22147880287580804}
      stance_knee: {kp: 39.60460642379529, kd: 1.2793002572110952}
      swing_knee: {kp: 2.675459598106551, kd: 0.06439760626930786}
      stance_ankle: {kp: 34.38041192871789, kd: 0.48203309725145316}
      swing_ankle: {kp: 6.678098700476002, kd: 0.43541131918071263}
      hip_adduction: {kp: 15.570087427603232, kd: 1.0511078662210773}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1396412875575724, phi_a_st: 0.07671891423843478, dphi_b: -0.1497968524363693, dphi_k_st: 0.07303209670020877, dphi_k_sw: 0.11821252394857543, dphi_a_st: -0.03281852217608647, bias: -0.224310513056739}
      inter_leg: {phi_t_st: 0.154192452034189, phi_il: 0.06576853251411191, phi_k_st: 0.033052473498431385, phi_k_sw: -0.0679483772752795, phi_a_st: 0.01306678778516172, dphi_il: -0.2824402588202442, bias: 0.7022877944335416}
      stance_knee: {phi_k_st: -0.12799246233189315, dphi_k_st: 0.039582667014561285, bias: 0.11504973758377648}
      swing_knee: {phi_k_sw: 0.05420603026519573, dphi_k_sw: -0.07225278239272309, bias: -0.11658513965403262}
      stance_ankle: {phi_b: -0.008598635750381898, phi_k_st: -0.05202337771806259, phi_a_st: 0.19542257427045912, phi_a_sw: 0.12860441219783428, dphi_t_st: 0.03808167613832937, dphi_il: 0.07444055068068844, dphi_k_st: -0.16811525880506972, dphi_a_st: 0.0019476593239869718, dphi_a_sw: 0.052833127861328294, bias: -0.41310925163355067}
      swing_ankle: {phi_a_sw: -0.08995317561446854, dphi_a_sw: 0.03456848118465519, bias: -0.04763676786832672}
      hip_adduction: {phi_a_st: 0.07093811278114642, dphi_a_st: 0.049318891058156476, phi_roll: -0.004978524564960246, phi_yaw: -0.10085825401131612, phi_add: 0.12701204715352027, dphi_roll: 0.32361359021101166, dphi_yaw: 0.07195473788250321, dphi_add: 0.057799297083324444, bias: 0.162941469096047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270724813294137, inter_leg: 1.1113258551335286, stance_knee: 0.9934025408517442, swing_knee: 1.0485832675651072, stance_ankle: 1.009080887970643, swing_ankle: 0.98427211454827, hip_adduction: 1.0057381739279123}
    pd_gains:
      upper_body: {kp: 36.86391596712501, kd: 1.1092002292935272}
      inter_leg: {kp: 28.0682259316841, kd: 0.24347433324710732}
      stance_knee: {kp: 39.592834553194564, kd: 1.2597759484627373}
      swing_knee: {kp: 2.6583154100175768, kd: 0.06857270099430333}
      stance_ankle: {kp: 34.380305127955594, kd: 0.4674079023707731}
      swing_ankle: {kp: 6.679376557352331, kd: 0.42009124263003317}
      hip_adduction: {kp: 15.597972152454565, kd: 1.038306943618951}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13693129922761782, phi_a_st: 0.09736078761293428, dphi_b: -0.16739769637669846, dphi_k_st: 0.0774783081853083, dphi_k_sw: 0.09391493970569906, dphi_a_st: -0.0896666505314207, bias: -0.23071844070154782}
      inter_leg: {phi_t_st: 0.13781780802318633, phi_il: 0.09291060350653242, phi_k_st: 0.01956521545192945, phi_k_sw: -0.07931036953229206, phi_a_st: 0.05692823847477384, dphi_il: -0.2534850920604687, bias: 0.7147432016370245}
      stance_knee: {phi_k_st: -0.1099007110255222, dphi_k_st: 0.04011194933840192, bias: 0.12146032143412883}
      swing_knee: {phi_k_sw: 0.08717153969392054, dphi_k_sw: -0.08008754227925037, bias: -0.10711954690609134}
      stance_ankle: {phi_b: -0.006728495538070976, phi_k_st: -0.054555844830652137, phi_a_st: 0.17727718297113315, phi_a_sw: 0.12932144682866079, dphi_t_st: 0.03946348931649009, dphi_il: 0.07814203807639414, dphi_k_st: -0.15960918339789085, dphi_a_st: -0.0066128262452344565, dphi_a_sw: 0.053284220422937525, bias: -0.4009468917426448}
      swing_ankle: {phi_a_sw: -0.0489473962827806, dphi_a_sw: 0.08614269010526326, bias: -0.035161910986040844}
      hip_adduction: {phi_a_st: 0.021093793990379674, dphi_a_st: 0.11137305747611442, phi_roll: -0.0005378838966920241, phi_yaw: -0.08839995308866075, phi_add: 0.10618314240961277, dphi_roll: 0.3207245942430225, dphi_yaw: 0.07845188080177197, dphi_add: 0.08176438222974407, bias: 0.1980981693727231}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9104969741400907, inter_leg: 1.1293753719713016, stance_knee: 1.0023811066560455, swing_knee: 1.0566833363757788, stance_ankle: 1.014649655369291, swing_ankle: 1.007417842614388, hip_adduction: 1.0047647749650241}
    pd_gains:
      upper_body: {kp: 36.87344687691454, kd: 1.1043413425159276}
      inter_leg: {kp: 28.06196981096106, kd: 0.26607198559135853}
      stance_knee: {kp: 39.574208216855524, kd: 1.2473138428987494}
      swing_knee: {kp: 2.691447792054777, kd: 0.0662181291917868}
      stance_ankle: {kp: 34.39439830356419, kd: 0.4360035010212209}
      swing_ankle: {kp: 6.672867227056593, kd: 0.41348123524983843}
      hip_adduction: {kp: 15.59313359479002, kd: 1.0668013916428307}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14659159922485143, phi_a_st: 0.08282885041339598, dphi_b: -0.1547013446582225, dphi_k_st: 0.07611159613829585, dphi_k_sw: 0.10363680970092565, dphi_a_st: -0.036280237410835185, bias: -0.21752656602795356}
      inter_leg: {phi_t_st: 0.14041242879514876, phi_il: 0.06614069017589344, phi_k_st: 0.03181461255811782, phi_k_sw: -0.0655349201158147, phi_a_st: 0.007095468849197191, dphi_il: -0.2913717488238425, bias: 0.700673907860497}
      stance_knee: {phi_k_st: -0.09406397295489916, dphi_k_st: 0.040751650680662416, bias: 0.1273958900178714}
      swing_knee: {phi_k_sw: 0.06842518544044367, dphi_k_sw: -0.0643256180392023, bias: -0.1513025094285623}
      stance_ankle: {phi_b: -0.01128447119359071, phi_k_st: -0.05010957210401677, phi_a_st: 0.1682137370946393, phi_a_sw: 0.12484391746897694, dphi_t_st: 0.018830148911651707, dphi_il: 0.048900091211535046, dphi_k_st: -0.1496744905076354, dphi_a_st: -0.019271508941015262, dphi_a_sw: 0.06099492777124371, bias: -0.41234978180027043}
      swing_ankle: {phi_a_sw: -0.09122015986256447, dphi_a_sw: 0.023458510549277313, bias: -0.016874318547596624}
      hip_adduction: {phi_a_st: 0.07035158857737779, dphi_a_st: 0.03419493064370297, phi_roll: 0.005008729700479509, phi_yaw: -0.08771084578494667, phi_add: 0.08271096553174488, dphi_roll: 0.31477471293344017, dphi_yaw: 0.06185668883621754, dphi_add: 0.0686461379755042, bias: 0.21296859485174216}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.954269625546692, inter_leg: 1.1168489643526338, stance_knee: 1.0277107301043331, swing_knee: 1.0423351840966733, stance_ankle: 1.016941014981753, swing_ankle: 0.9863783088800245, hip_adduction: 0.9958407925094014}
    pd_gains:
      upper_body: {kp: 36.85731151305605, kd: 1.0683338168774799}
      inter_leg: {kp: 28.075260524736205, kd: 0.2549215169883843}
      stance_knee: {kp: 39.5944979826869, kd: 1.2607503774462887}
      swing_knee: {kp: 2.6612152067411317, kd: 0.04699420816286427}
      stance_ankle: {kp: 34.374153953192085, kd: 0.4720448940489321}
      swing_ankle: {kp: 6.683215820491305, kd: 0.4325779121836659}
      hip_adduction: {kp: 15.565897439169932, kd: 1.0330463142139834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1258757785467923, phi_a_st: 0.06875812926578873, dphi_b: -0.15136324577969784, dphi_k_st: 0.04583947996848985, dphi_k_sw: 0.11201268177234627, dphi_a_st: -0.09338911709824492, bias: -0.22485507999471244}
      inter_leg: {phi_t_st: 0.14269133144702328, phi_il: 0.06744610481724, phi_k_st: 0.018627816536471054, phi_k_sw: -0.07960917968348696, phi_a_st: 0.0469771698959106, dphi_il: -0.26123240871579273, bias: 0.7265971131400623}
      stance_knee: {phi_k_st: -0.12893693264344394, dphi_k_st: 0.04496344406901354, bias: 0.12043427478153053}
      swing_knee: {phi_k_sw: 0.08372576470608167, dphi_k_sw: -0.05797520340344018, bias: -0.09162956699750437}
      stance_ankle: {phi_b: -0.02537345145895208, phi_k_st: -0.055913370957509846, phi_a_st: 0.16573816268472819, phi_a_sw: 0.11931243917388502, dphi_t_st: 0.03139220211486799, dphi_il: 0.08055903068824632, dphi_k_st: -0.15419961910040897, dphi_a_st: -0.0036715318917524774, dphi_a_sw: 0.047321032467703486, bias: -0.4133918961754317}
      swing_ankle: {phi_a_sw: -0.04713455410978836, dphi_a_sw: 0.08322479891667228, bias: -0.028234167859814575}
      hip_adduction: {phi_a_st: 0.0286955753193389, dphi_a_st: 0.10381717824161366, phi_roll: 0.0062887727276993675, phi_yaw: -0.08580352950891226, phi_add: 0.10141712211580284, dphi_roll: 0.27506869760329183, dphi_yaw: 0.07467055972903307, dphi_add: 0.08013579559694965, bias: 0.17072221605646667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410407907081972, inter_leg: 1.1319303172712323, stance_knee: 1.0030107141043405, swing_knee: 1.057241539249176, stance_ankle: 1.0166736712201532, swing_ankle: 0.9892946744503403, hip_adduction: 1.0040977099640078}
    pd_gains:
      upper_body: {kp: 36.85588989909078, kd: 1.074734917704534}
      inter_leg: {kp: 28.03499087985688, kd: 0.23730527052347264}
      stance_knee: {kp: 39.57479442241031, kd: 1.2675924408216455}
      swing_knee: {kp: 2.702364342774684, kd: 0.08504324506976671}
      stance_ankle: {kp: 34.37283262063062, kd: 0.45609020892527874}
      swing_ankle: {kp: 6.663537066555963, kd: 0.4297774610653404}
      hip_adduction: {kp: 15.569743159432042, kd: 1.0837552749883703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12406191408866342, phi_a_st: 0.10214978442992988, dphi_b: -0.13396672986612676, dphi_k_st: 0.08006094925966532, dphi_k_sw: 0.11080233949261456, dphi_a_st: -0.03636022978956316, bias: -0.23398332147743203}
      inter_leg: {phi_t_st: 0.16848036925099844, phi_il: 0.0534132988705524, phi_k_st: 0.038113563309772024, phi_k_sw: -0.05411274820945106, phi_a_st: 0.00400511573950746, dphi_il: -0.28966713961198676, bias: 0.7344417880549532}
      stance_knee: {phi_k_st: -0.09105530832525867, dphi_k_st: 0.04709379831936809, bias: 0.08454610257784803}
      swing_knee: {phi_k_sw: 0.07665115138667324, dphi_k_sw: -0.05575245042830173, bias: -0.1359228095602475}
      stance_ankle: {phi_b: -0.0070702219217031025, phi_k_st: -0.0615245146048249, phi_a_st: 0.14453046951140186, phi_a_sw: 0.11418967425566198, dphi_t_st: 0.0449874071417346, dphi_il: 0.0755294903980482, dphi_k_st: -0.12794650736130356, dphi_a_st: 0.007366512161833231, dphi_a_sw: 0.0627725031883393, bias: -0.39112870022265733}
      swing_ankle: {phi_a_sw: -0.10164450726875511, dphi_a_sw: 0.0919487530340927, bias: -0.018909715575734943}
      hip_adduction: {phi_a_st: 0.08553105365979617, dphi_a_st: 0.03206222754926155, phi_roll: 0.008104000808828313, phi_yaw: -0.08248426211660538, phi_add: 0.07562520556451943, dphi_roll: 0.2838287657449399, dphi_yaw: 0.09661605146481922, dphi_add: 0.056487311692713996, bias: 0.1599716119250819}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9409702884784791, inter_leg: 1.1159869855494784, stance_knee: 0.9947989281742081, swing_knee: 1.0161332016232065, stance_ankle: 0.9591931106291628, swing_ankle: 1.0157931542504302, hip_adduction: 0.9799266467317156}
    pd_gains:
      upper_body: {kp: 36.88551429032558, kd: 1.1227493001251405}
      inter_leg: {kp: 28.005568213944727, kd: 0.24841480940897862}
      stance_knee: {kp: 39.609458168455994, kd: 1.3039999018143213}
      swing_knee: {kp: 2.65585116786302, kd: 0.05962438763532858}
      stance_ankle: {kp: 34.40686917745876, kd: 0.43970315933365517}
      swing_ankle: {kp: 6.664683638628369, kd: 0.4316491660638938}
      hip_adduction: {kp: 15.608027074348977, kd: 1.1265809093920953}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1467329794016504, phi_a_st: 0.09445032490001065, dphi_b: -0.12069252093940044, dphi_k_st: 0.06385133156225067, dphi_k_sw: 0.08305784401268816, dphi_a_st: -0.08795248595967542, bias: -0.21920605296206577}
      inter_leg: {phi_t_st: 0.15741580570695207, phi_il: 0.07629395988971781, phi_k_st: 0.0030411901591253163, phi_k_sw: -0.08282067872691348, phi_a_st: 0.0027884099851557993, dphi_il: -0.29093280720313286, bias: 0.7542882803637574}
      stance_knee: {phi_k_st: -0.11509520948473771, dphi_k_st: 0.07651565520666434, bias: 0.12285898897115101}
      swing_knee: {phi_k_sw: 0.08259469429626759, dphi_k_sw: -0.07029037048074509, bias: -0.08518132923445977}
      stance_ankle: {phi_b: -0.011002241911420218, phi_k_st: -0.06771344521954893, phi_a_st: 0.18886683600115778, phi_a_sw: 0.11772356213633849, dphi_t_st: 0.028383152869145403, dphi_il: 0.06557849112607361, dphi_k_st: -0.16457391951816389, dphi_a_st: -0.01926971385102952, dphi_a_sw: 0.07494792155000939, bias: -0.378037493197886}
      swing_ankle: {phi_a_sw: -0.03690374313226143, dphi_a_sw: 0.004257582906665539, bias: -0.044812068582498164}
      hip_adduction: {phi_a_st: 0.09565830003662815, dphi_a_st: 0.04986618195229434, phi_roll: 0.013605974500274537, phi_yaw: -0.09125219829107452, phi_add: 0.1116375445659438, dphi_roll: 0.2785135889043264, dphi_yaw: 0.03909623910261325, dphi_add: 0.04374680435212773, bias: 0.16448955118533315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311395694019391, inter_leg: 1.1570421260480541, stance_knee: 0.9827359926167711, swing_knee: 1.0494549305621803, stance_ankle: 1.0220941483960606, swing_ankle: 0.9858489605098655, hip_adduction: 1.0003517023899635}
    pd_gains:
      upper_body: {kp: 36.878385295364566, kd: 1.1146107375335075}
      inter_leg: {kp: 28.06750697158079, kd: 0.22366762925753716}
      stance_knee: {kp: 39.59027170303153, kd: 1.2659114505163136}
      swing_knee: {kp: 2.713818633199458, kd: 0.06411514150005312}
      stance_ankle: {kp: 34.41374422974435, kd: 0.4732851098971345}
      swing_ankle: {kp: 6.67830659154538, kd: 0.4249956070581706}
      hip_adduction: {kp: 15.606142302849399, kd: 1.0572189419217235}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14022397956982008, phi_a_st: 0.0717766199727208, dphi_b: -0.14602844916145766, dphi_k_st: 0.04526245608492473, dphi_k_sw: 0.10903268022305136, dphi_a_st: -0.10327315914772754, bias: -0.22175007629140076}
      inter_leg: {phi_t_st: 0.1380359974699256, phi_il: 0.05347525729610213, phi_k_st: 0.016118554736262614, phi_k_sw: -0.052133502833110225, phi_a_st: 0.04540144338904855, dphi_il: -0.28913181251581466, bias: 0.7055802215902446}
      stance_knee: {phi_k_st: -0.101911362044448, dphi_k_st: 0.04144039119602597, bias: 0.116321755083462}
      swing_knee: {phi_k_sw: 0.08563731831653151, dphi_k_sw: -0.038210167633533236, bias: -0.10448431106440471}
      stance_ankle: {phi_b: -0.010864994249255426, phi_k_st: -0.04859219213250384, phi_a_st: 0.15279109479343214, phi_a_sw: 0.1046937072868964, dphi_t_st: 0.040487790953029935, dphi_il: 0.05373835498078245, dphi_k_st: -0.16477955553542772, dphi_a_st: 0.007909555355041623, dphi_a_sw: 0.05063173606668857, bias: -0.40929465756782774}
      swing_ankle: {phi_a_sw: -0.08818723661425686, dphi_a_sw: 0.0822594908825339, bias: -0.04046245031295907}
      hip_adduction: {phi_a_st: 0.08307937042304202, dphi_a_st: 0.04660381755442207, phi_roll: -0.0026869330775009027, phi_yaw: -0.09427019806260958, phi_add: 0.11524247368391832, dphi_roll: 0.3174858952785763, dphi_yaw: 0.06502207617378686, dphi_add: 0.06098860420632004, bias: 0.19649026469855357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9458880884144555, inter_leg: 1.107704721265673, stance_knee: 0.986437135969539, swing_knee: 1.0734611670041836, stance_ankle: 0.9913217130135189, swing_ankle: 0.9836219126167653, hip_adduction: 1.0187264111495673}
    pd_gains:
      upper_body: {kp: 36.85699862379416, kd: 1.118889390666847}
      inter_leg: {kp: 28.06405760279643, kd: 0.22378492796594807}
      stance_knee: {kp: 39.590637036228784, kd: 1.2470076127897423}
      swing_knee: {kp: 2.66603661177894, kd: 0.06575226737128245}
      stance_ankle: {kp: 34.388695773235455, kd: 0.42714899393878225}
      swing_ankle: {kp: 6.6683328984626815, kd: 0.41605519488957465}
      hip_adduction: {kp: 15.567989718174495, kd: 1.0889094725605304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11885938243075467, phi_a_st: 0.0598034464622044, dphi_b: -0.14604120925259667, dphi_k_st: 0.08325039369850344, dphi_k_sw: 0.09860933896338381, dphi_a_st: -0.10071164726691943, bias: -0.22795577624602237}
      inter_leg: {phi_t_st: 0.14676172318539257, phi_il: 0.06313267447306231, phi_k_st: 0.02766647210729474, phi_k_sw: -0.0723204887264505, phi_a_st: 0.038406993976297786, dphi_il: -0.29407577193341966, bias: 0.7302553763863768}
      stance_knee: {phi_k_st: -0.11800590074112097, dphi_k_st: 0.03476793513427362, bias: 0.11459119533253698}
      swing_knee: {phi_k_sw: 0.06296849384609526, dphi_k_sw: -0.062110461454066325, bias: -0.08634652305514766}
      stance_ankle: {phi_b: -0.009703118076790205, phi_k_st: -0.0530924943451246, phi_a_st: 0.1798879755944402, phi_a_sw: 0.11102572014604492, dphi_t_st: 0.027687053995910656, dphi_il: 0.07329609600274863, dphi_k_st: -0.18361541144375548, dphi_a_st: 0.01111467575805, dphi_a_sw: 0.05055382590415334, bias: -0.405765453312916}
      swing_ankle: {phi_a_sw: -0.07937849732367523, dphi_a_sw: 0.035463516717307776, bias: -0.039228824782228895}
      hip_adduction: {phi_a_st: 0.08146391846748134, dphi_a_st: 0.044149101154970775, phi_roll: -0.01698074224381481, phi_yaw: -0.0751927443707367, phi_add: 0.14162315130873862, dphi_roll: 0.3209493534315726, dphi_yaw: 0.06794649690862654, dphi_add: 0.0347542405755699, bias: 0.18231526422318511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371601021816903, inter_leg: 1.1478033025258598, stance_knee: 0.9933227906692028, swing_knee: 1.0702996901154813, stance_ankle: 0.9596865431982604, swing_ankle: 0.998713141227841, hip_adduction: 0.9981661817477447}
    pd_gains:
      upper_body: {kp: 36.88683174506613, kd: 1.0739618026446576}
      inter_leg: {kp: 28.01636961745945, kd: 0.24923192680836553}
      stance_knee: {kp: 39.579174476796304, kd: 1.3014124965269227}
      swing_knee: {kp: 2.6599819081904843, kd: 0.075755584087184}
      stance_ankle: {kp: 34.40515321028385, kd: 0.42144538094132505}
      swing_ankle: {kp: 6.666118180717136, kd: 0.41888878247506944}
      hip_adduction: {kp: 15.61060298336301, kd: 1.1187797533346495}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14451031992795507, phi_a_st: 0.08975101385673742, dphi_b: -0.13789461963122043, dphi_k_st: 0.06151973799793628, dphi_k_sw: 0.08471641176587898, dphi_a_st: -0.06850238698515593, bias: -0.22744890470995757}
      inter_leg: {phi_t_st: 0.15788123277342828, phi_il: 0.07507365190676028, phi_k_st: 0.030514772898022686, phi_k_sw: -0.07355432799186401, phi_a_st: 0.032961334343171965, dphi_il: -0.28734937219254403, bias: 0.7214312593484337}
      stance_knee: {phi_k_st: -0.10663199278887889, dphi_k_st: 0.032592427281522375, bias: 0.11687757689620454}
      swing_knee: {phi_k_sw: 0.07671903310284271, dphi_k_sw: -0.04340510809820744, bias: -0.08071601374211382}
      stance_ankle: {phi_b: -0.008514406878154782, phi_k_st: -0.06036798032445096, phi_a_st: 0.1888946919466749, phi_a_sw: 0.11665942820934151, dphi_t_st: 0.05607619643170237, dphi_il: 0.07265949370083699, dphi_k_st: -0.14337612175818956, dphi_a_st: -0.019827839715147913, dphi_a_sw: 0.05523656983495079, bias: -0.38859120288123017}
      swing_ankle: {phi_a_sw: -0.04474254497008683, dphi_a_sw: 0.009734430816719103, bias: -0.042765216857774194}
      hip_adduction: {phi_a_st: 0.1046386354489656, dphi_a_st: 0.04619311322745963, phi_roll: -0.010460383847083452, phi_yaw: -0.08865114796758607, phi_add: 0.1061970860853947, dphi_roll: 0.2684228293988796, dphi_yaw: 0.06302140828974415, dphi_add: 0.09785109017151389, bias: 0.1620922923873827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9515230825125646, inter_leg: 1.1454131287744105, stance_knee: 0.9827359926167711, swing_knee: 1.049070092665922, stance_ankle: 1.0220941483960606, swing_ankle: 0.9867292820337518, hip_adduction: 1.0003517023899635}
    pd_gains:
      upper_body: {kp: 36.878385295364566, kd: 1.0843933159265056}
      inter_leg: {kp: 28.07100769745634, kd: 0.25850298518221165}
      stance_knee: {kp: 39.587883147228204, kd: 1.2624355082241703}
      swing_knee: {kp: 2.681351057517535, kd: 0.049138460654073034}
      stance_ankle: {kp: 34.45068251501848, kd: 0.4307543256520428}
      swing_ankle: {kp: 6.685723080083506, kd: 0.4263219652561589}
      hip_adduction: {kp: 15.576599297048148, kd: 1.0695076106381365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13466907111956672, phi_a_st: 0.07595110657775715, dphi_b: -0.1466839342147067, dphi_k_st: 0.09115093830051532, dphi_k_sw: 0.09498177765495493, dphi_a_st: -0.10327315914772754, bias: -0.22000756943674754}
      inter_leg: {phi_t_st: 0.14596102409654516, phi_il: 0.05347525729610213, phi_k_st: 0.016118554736262614, phi_k_sw: -0.0760147986080765, phi_a_st: 0.046891958585151224, dphi_il: -0.2938479886721769, bias: 0.7208289604322248}
      stance_knee: {phi_k_st: -0.11026231712211916, dphi_k_st: 0.04384417190972858, bias: 0.12240520619570643}
      swing_knee: {phi_k_sw: 0.08896702829739919, dphi_k_sw: -0.038210167633533236, bias: -0.09845389428580999}
      stance_ankle: {phi_b: -0.004660135660995781, phi_k_st: -0.04859219213250384, phi_a_st: 0.1653878315644427, phi_a_sw: 0.1046937072868964, dphi_t_st: 0.040654427939287946, dphi_il: 0.05998679842643722, dphi_k_st: -0.16756838437943217, dphi_a_st: -0.016591048678582025, dphi_a_sw: 0.06140270963359044, bias: -0.3937242873042843}
      swing_ankle: {phi_a_sw: -0.05251216877188438, dphi_a_sw: 0.08189878922194213, bias: -0.041132535738851846}
      hip_adduction: {phi_a_st: 0.06259514893925269, dphi_a_st: 0.024370160705792336, phi_roll: -0.009163315283093226, phi_yaw: -0.09427019806260958, phi_add: 0.09854458972001699, dphi_roll: 0.3206894767943373, dphi_yaw: 0.07394071711970081, dphi_add: 0.080969779055591, bias: 0.18920896450148664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9252631515538196, inter_leg: 1.0962562682440784, stance_knee: 1.017983726542906, swing_knee: 1.0724137323205867, stance_ankle: 1.019239174414023, swing_ankle: 0.9836829838513054, hip_adduction: 1.000747417746345}
    pd_gains:
      upper_body: {kp: 36.85982767274282, kd: 1.0793299931748717}
      inter_leg: {kp: 28.07398866502522, kd: 0.2616838834984854}
      stance_knee: {kp: 39.58255949584783, kd: 1.259166809652442}
      swing_knee: {kp: 2.667070339021185, kd: 0.057564813721734595}
      stance_ankle: {kp: 34.452834193469776, kd: 0.4264037853426716}
      swing_ankle: {kp: 6.659275716037353, kd: 0.43529181717670806}
      hip_adduction: {kp: 15.59811156332117, kd: 1.0503410502468962}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12312384945565925, phi_a_st: 0.08975687811193073, dphi_b: -0.1256119729520644, dphi_k_st: 0.08770086047350083, dphi_k_sw: 0.09339521058228159, dphi_a_st: -0.09345957587944075, bias: -0.23008145349835665}
      inter_leg: {phi_t_st: 0.1548740670978663, phi_il: 0.06999829349984263, phi_k_st: 0.040635853904488095, phi_k_sw: -0.09084569618825789, phi_a_st: 0.05229103501418343, dphi_il: -0.29671577983511055, bias: 0.7385056282152369}
      stance_knee: {phi_k_st: -0.10669614475194182, dphi_k_st: 0.026082163268918268, bias: 0.10261220349392003}
      swing_knee: {phi_k_sw: 0.10477102236001465, dphi_k_sw: -0.06268594678187552, bias: -0.0868949731626636}
      stance_ankle: {phi_b: -0.015521865155717646, phi_k_st: -0.06697146009354037, phi_a_st: 0.1661912265797891, phi_a_sw: 0.11549375772031764, dphi_t_st: 0.01973891455904829, dphi_il: 0.0646364129196113, dphi_k_st: -0.17412904162931556, dphi_a_st: -0.010621341662720857, dphi_a_sw: 0.060180253678140554, bias: -0.41174299589496066}
      swing_ankle: {phi_a_sw: -0.0977660942275538, dphi_a_sw: 0.029300462427694237, bias: -0.03579251239639617}
      hip_adduction: {phi_a_st: 0.07844505876476911, dphi_a_st: 0.06535009785030153, phi_roll: -0.012045203800281722, phi_yaw: -0.0794791778215872, phi_add: 0.10852777607210365, dphi_roll: 0.29872099941538016, dphi_yaw: 0.08437249700279745, dphi_add: 0.06803805604940498, bias: 0.18923251315566483}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9325982780087595, inter_leg: 1.1613078319604355, stance_knee: 0.9809498512521627, swing_knee: 1.0498310558250403, stance_ankle: 0.9957807797943794, swing_ankle: 0.9691446496665027, hip_adduction: 1.0059841232394813}
    pd_gains:
      upper_body: {kp: 36.8227504980359, kd: 1.1218102297122878}
      inter_leg: {kp: 28.05627555820034, kd: 0.21443114044710404}
      stance_knee: {kp: 39.5808440756435, kd: 1.2498297695339609}
      swing_knee: {kp: 2.7223908999131674, kd: 0.06968716546717185}
      stance_ankle: {kp: 34.38052878197572, kd: 0.4685906613695488}
      swing_ankle: {kp: 6.686585282921505, kd: 0.415410889260257}
      hip_adduction: {kp: 15.572248778625776, kd: 1.0644269057831077}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1471573857858941, phi_a_st: 0.07077815669009578, dphi_b: -0.15425756442307167, dphi_k_st: 0.08636616952443779, dphi_k_sw: 0.1141734175421699, dphi_a_st: -0.04080790020840006, bias: -0.21867844276926524}
      inter_leg: {phi_t_st: 0.14928981638624017, phi_il: 0.08497783972655126, phi_k_st: 0.029780604203110114, phi_k_sw: -0.04835809131981318, phi_a_st: 0.028626687235629472, dphi_il: -0.28789413799307495, bias: 0.6931788278693395}
      stance_knee: {phi_k_st: -0.14118084399956152, dphi_k_st: 0.041717423015220544, bias: 0.11868428536393087}
      swing_knee: {phi_k_sw: 0.06419452971781091, dphi_k_sw: -0.061654039557456575, bias: -0.11529055116725884}
      stance_ankle: {phi_b: -0.008449438716727273, phi_k_st: -0.050707949468317644, phi_a_st: 0.17620142501035949, phi_a_sw: 0.11260654371489728, dphi_t_st: 0.025649584829695107, dphi_il: 0.06290245402026355, dphi_k_st: -0.16358016251234186, dphi_a_st: 0.011024383778826733, dphi_a_sw: 0.05231197633761118, bias: -0.40522212592971907}
      swing_ankle: {phi_a_sw: -0.09065270882234368, dphi_a_sw: 0.025640253186924235, bias: -0.04419736402893594}
      hip_adduction: {phi_a_st: 0.09501060953567955, dphi_a_st: 0.03579010584475426, phi_roll: -0.0013925136122439545, phi_yaw: -0.10574750464273654, phi_add: 0.11253639589070408, dphi_roll: 0.3157874689750744, dphi_yaw: 0.06773830752214305, dphi_add: 0.06353234961550659, bias: 0.20410482507857344}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262923571865425, inter_leg: 1.1043581511585803, stance_knee: 1.018032554290083, swing_knee: 1.064037215574405, stance_ankle: 1.018050395195447, swing_ankle: 0.9907303075128797, hip_adduction: 0.9952049463220106}
    pd_gains:
      upper_body: {kp: 36.870135140030115, kd: 1.0711472251795613}
      inter_leg: {kp: 28.099668744979773, kd: 0.24969857346493043}
      stance_knee: {kp: 39.578633759844884, kd: 1.2570425989050242}
      swing_knee: {kp: 2.6664234628051062, kd: 0.05964478576282196}
      stance_ankle: {kp: 34.436138779217075, kd: 0.431489031641497}
      swing_ankle: {kp: 6.674663656934776, kd: 0.4280937191368226}
      hip_adduction: {kp: 15.589699526432044, kd: 1.0441669030986276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1268912091765665, phi_a_st: 0.0861476046052363, dphi_b: -0.13027681921072867, dphi_k_st: 0.08368662081320959, dphi_k_sw: 0.09185278554547034, dphi_a_st: -0.08421467300106623, bias: -0.22269470399898694}
      inter_leg: {phi_t_st: 0.15322737371250228, phi_il: 0.07986526828651425, phi_k_st: 0.0318238668791443, phi_k_sw: -0.07246557270846951, phi_a_st: 0.052372265311566156, dphi_il: -0.2984466446926879, bias: 0.7452713525012179}
      stance_knee: {phi_k_st: -0.10806966950806073, dphi_k_st: 0.030503576739776748, bias: 0.11071069263841589}
      swing_knee: {phi_k_sw: 0.1000036597356045, dphi_k_sw: -0.05272455772307279, bias: -0.07850749711716161}
      stance_ankle: {phi_b: -0.016014669110539104, phi_k_st: -0.07371617917583123, phi_a_st: 0.17281647512251153, phi_a_sw: 0.11460727076830929, dphi_t_st: 0.025953747557239493, dphi_il: 0.07425623763529536, dphi_k_st: -0.17987657945847363, dphi_a_st: -0.01397026516548195, dphi_a_sw: 0.059531326195973885, bias: -0.41187478036677494}
      swing_ankle: {phi_a_sw: -0.09193350852845837, dphi_a_sw: 0.024557201441223288, bias: -0.047230949253873736}
      hip_adduction: {phi_a_st: 0.0847784225128471, dphi_a_st: 0.0605647715154604, phi_roll: -0.009540648958283469, phi_yaw: -0.08386329670605694, phi_add: 0.11139125355228559, dphi_roll: 0.30041734945082443, dphi_yaw: 0.0790675494176, dphi_add: 0.06474599964749794, bias: 0.1891731970876135}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9072461666904673, inter_leg: 1.127909417552561, stance_knee: 0.9818318617166651, swing_knee: 1.0482962822669128, stance_ankle: 1.0127874418187026, swing_ankle: 1.0125343483224465, hip_adduction: 1.0235028238492685}
    pd_gains:
      upper_body: {kp: 36.87513925544268, kd: 1.0748080970421985}
      inter_leg: {kp: 28.020737231941503, kd: 0.23586174878482108}
      stance_knee: {kp: 39.59002842163405, kd: 1.27991432660459}
      swing_knee: {kp: 2.654990691555564, kd: 0.04410842160163726}
      stance_ankle: {kp: 34.363255199051466, kd: 0.4317983781818473}
      swing_ankle: {kp: 6.66303477208263, kd: 0.41808774523641884}
      hip_adduction: {kp: 15.571019552469862, kd: 1.0803387839412455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13284295750401767, phi_a_st: 0.12826802765401862, dphi_b: -0.11981837479213522, dphi_k_st: 0.037365314277221326, dphi_k_sw: 0.0925163747879186, dphi_a_st: -0.10458015404888828, bias: -0.21410249261177106}
      inter_leg: {phi_t_st: 0.12995362503739163, phi_il: 0.06228421114152123, phi_k_st: 0.04289659082795698, phi_k_sw: -0.0696515040763469, phi_a_st: 0.052678880085384516, dphi_il: -0.285972489073656, bias: 0.7266836564073798}
      stance_knee: {phi_k_st: -0.11983771325108132, dphi_k_st: 0.051246837267970594, bias: 0.0833177619232234}
      swing_knee: {phi_k_sw: 0.08110240982819156, dphi_k_sw: -0.035517453694268834, bias: -0.1524587489707135}
      stance_ankle: {phi_b: -0.027571649770478206, phi_k_st: -0.037440411625890846, phi_a_st: 0.158714332728619, phi_a_sw: 0.11026313616673399, dphi_t_st: 0.039076589417244886, dphi_il: 0.05940654811589642, dphi_k_st: -0.16684646830068858, dphi_a_st: -0.018098043564259873, dphi_a_sw: 0.027350615145578922, bias: -0.38865498682306276}
      swing_ankle: {phi_a_sw: -0.11296760061052075, dphi_a_sw: 0.07769457740143458, bias: -0.020094767596864745}
      hip_adduction: {phi_a_st: 0.059983709856524584, dphi_a_st: 0.12701879526084944, phi_roll: -0.00684997777316617, phi_yaw: -0.0757559885521662, phi_add: 0.10352742175851531, dphi_roll: 0.31259533668829875, dphi_yaw: 0.07873614738343317, dphi_add: 0.0627222831796992, bias: 0.17423912596263763}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523504810034374, inter_leg: 1.1261123249344103, stance_knee: 1.0099040005724922, swing_knee: 1.02852808033499, stance_ankle: 0.9739090109380202, swing_ankle: 1.0023501632451746, hip_adduction: 1.0108853904366735}
    pd_gains:
      upper_body: {kp: 36.86670424103338, kd: 1.1065782701271152}
      inter_leg: {kp: 28.024022777380832, kd: 0.24251220525069841}
      stance_knee: {kp: 39.60785859384281, kd: 1.3009797369889071}
      swing_knee: {kp: 2.6678703064284823, kd: 0.07080344778773856}
      stance_ankle: {kp: 34.372182372535875, kd: 0.43682264563630685}
      swing_ankle: {kp: 6.6649399279172625, kd: 0.4217382575023708}
      hip_adduction: {kp: 15.59059597648377, kd: 1.1062767593342433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14318596594604424, phi_a_st: 0.09943510157680092, dphi_b: -0.12139405378116538, dphi_k_st: 0.0608262453910933, dphi_k_sw: 0.08768647436682447, dphi_a_st: -0.08179366197331214, bias: -0.21384182617573774}
      inter_leg: {phi_t_st: 0.16173365118500796, phi_il: 0.08577722441763685, phi_k_st: 0.03542984655187093, phi_k_sw: -0.06250138313449342, phi_a_st: 0.04570818379934965, dphi_il: -0.2911098407725436, bias: 0.7315849539910314}
      stance_knee: {phi_k_st: -0.1101462416980791, dphi_k_st: 0.07843763012767686, bias: 0.10935636487630489}
      swing_knee: {phi_k_sw: 0.1051958202190053, dphi_k_sw: -0.05363364396855334, bias: -0.0713525105901569}
      stance_ankle: {phi_b: -0.011891396472058901, phi_k_st: -0.07070399764085934, phi_a_st: 0.17682090825431496, phi_a_sw: 0.11444407601349171, dphi_t_st: 0.04960221365010438, dphi_il: 0.06909525343097583, dphi_k_st: -0.17851452856775896, dphi_a_st: -0.016534425593923343, dphi_a_sw: 0.06180544359361019, bias: -0.3885562316833039}
      swing_ankle: {phi_a_sw: -0.0486687336923877, dphi_a_sw: 0.0631528858842644, bias: -0.04537541883462769}
      hip_adduction: {phi_a_st: 0.07690424711337591, dphi_a_st: 0.03160580441161226, phi_roll: -0.006335947809441952, phi_yaw: -0.09240714827071496, phi_add: 0.09726574034240623, dphi_roll: 0.2883907337008306, dphi_yaw: 0.047863304247400935, dphi_add: 0.050903103609001514, bias: 0.15923734401301176}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9311395694019391, inter_leg: 1.1575196311829261, stance_knee: 0.9889503416926437, swing_knee: 1.0458502703160828, stance_ankle: 1.0221081246946644, swing_ankle: 0.9817566151755637, hip_adduction: 1.003292353546103}
    pd_gains:
      upper_body: {kp: 36.85282365629927, kd: 1.0741010894642646}
      inter_leg: {kp: 28.06194910454644, kd: 0.22172064949288778}
      stance_knee: {kp: 39.589874530448796, kd: 1.264154397678166}
      swing_knee: {kp: 2.676778081999151, kd: 0.06833738387255463}
      stance_ankle: {kp: 34.3810478296872, kd: 0.48139673778749165}
      swing_ankle: {kp: 6.679383297142974, kd: 0.41381966882672444}
      hip_adduction: {kp: 15.570492876425787, kd: 1.0805831985450989}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1430633494833307, phi_a_st: 0.08627919102386677, dphi_b: -0.14644850806137003, dphi_k_st: 0.07378629886362234, dphi_k_sw: 0.11409213206767052, dphi_a_st: -0.034257289967550834, bias: -0.22690603842587115}
      inter_leg: {phi_t_st: 0.17588701013913793, phi_il: 0.07511998720258618, phi_k_st: 0.027661054573008534, phi_k_sw: -0.07195710152671168, phi_a_st: 0.004134770753407884, dphi_il: -0.3032866037329127, bias: 0.7042621147057893}
      stance_knee: {phi_k_st: -0.13773849322579246, dphi_k_st: 0.03514720253455858, bias: 0.11533225434370739}
      swing_knee: {phi_k_sw: 0.0955844084032521, dphi_k_sw: -0.07250739171243835, bias: -0.13877959224010766}
      stance_ankle: {phi_b: -0.004153724649879698, phi_k_st: -0.053602449246232885, phi_a_st: 0.18250573476576873, phi_a_sw: 0.12045717330399106, dphi_t_st: 0.04530234230739525, dphi_il: 0.05518487703197354, dphi_k_st: -0.16477955553542772, dphi_a_st: -0.0015084445887813057, dphi_a_sw: 0.053775668469647306, bias: -0.4089987390916613}
      swing_ankle: {phi_a_sw: -0.07061341879944656, dphi_a_sw: 0.031403106298506595, bias: -0.04659204466501364}
      hip_adduction: {phi_a_st: 0.08637707313844213, dphi_a_st: 0.0367310586133532, phi_roll: -0.00325462950745918, phi_yaw: -0.08676059449976059, phi_add: 0.12361171843341386, dphi_roll: 0.31782262433102404, dphi_yaw: 0.09373159739803699, dphi_add: 0.062018297593101325, bias: 0.1848688965718228}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354691739383834, inter_leg: 1.1516478717682401, stance_knee: 0.9943586042676293, swing_knee: 1.0423118552703292, stance_ankle: 0.9895662216995392, swing_ankle: 0.9727232942486788, hip_adduction: 1.0005221603450272}
    pd_gains:
      upper_body: {kp: 36.82610630440937, kd: 1.1166103206663192}
      inter_leg: {kp: 28.055998481877396, kd: 0.27163982099735223}
      stance_knee: {kp: 39.58817107221097, kd: 1.2531373790936517}
      swing_knee: {kp: 2.671158252445656, kd: 0.07291283933364807}
      stance_ankle: {kp: 34.37071495983971, kd: 0.46523243388227775}
      swing_ankle: {kp: 6.663653814576521, kd: 0.4150423127734183}
      hip_adduction: {kp: 15.573694462482166, kd: 1.0634844320714083}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13922938977337043, phi_a_st: 0.06801274818518845, dphi_b: -0.14642498013714808, dphi_k_st: 0.06546833080167595, dphi_k_sw: 0.10322486870779336, dphi_a_st: -0.031978664022223595, bias: -0.23164598817729648}
      inter_leg: {phi_t_st: 0.16765849975597724, phi_il: 0.07679602634085969, phi_k_st: 0.00886201336672232, phi_k_sw: -0.06631730455720394, phi_a_st: 0.040912873430603604, dphi_il: -0.29522507725074354, bias: 0.7040537793597588}
      stance_knee: {phi_k_st: -0.14725316077277428, dphi_k_st: 0.037649257076606366, bias: 0.12643687652204202}
      swing_knee: {phi_k_sw: 0.10172196032615759, dphi_k_sw: -0.06404730130766727, bias: -0.09174110335001401}
      stance_ankle: {phi_b: -0.010648846192135842, phi_k_st: -0.05319866314160728, phi_a_st: 0.16052020254222435, phi_a_sw: 0.12482315250215822, dphi_t_st: 0.021821474323976423, dphi_il: 0.05890503415791722, dphi_k_st: -0.16599881074149053, dphi_a_st: 0.0048614750906320805, dphi_a_sw: 0.04133694457906227, bias: -0.4055930284859192}
      swing_ankle: {phi_a_sw: -0.04399010684868401, dphi_a_sw: 0.0816683253177436, bias: -0.043268169997189576}
      hip_adduction: {phi_a_st: 0.08270721710772744, dphi_a_st: 0.12477899388542583, phi_roll: -0.0007313228394281428, phi_yaw: -0.10914091437211301, phi_add: 0.12723611140482008, dphi_roll: 0.282329019265496, dphi_yaw: 0.08476647686664625, dphi_add: 0.08879573341348627, bias: 0.1937870434732899}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255188712369851, inter_leg: 1.1126984702451137, stance_knee: 0.9926832766822379, swing_knee: 1.0362550512779485, stance_ankle: 1.0245675824655252, swing_ankle: 0.9838964914984487, hip_adduction: 1.008477171807763}
    pd_gains:
      upper_body: {kp: 36.85324498668287, kd: 1.1119690249195109}
      inter_leg: {kp: 28.0611966821615, kd: 0.27372466561518716}
      stance_knee: {kp: 39.577460652937354, kd: 1.2693958783233803}
      swing_knee: {kp: 2.7008642725015237, kd: 0.06132283212755974}
      stance_ankle: {kp: 34.39858818172553, kd: 0.4929022766426476}
      swing_ankle: {kp: 6.674695073491407, kd: 0.4078788818592385}
      hip_adduction: {kp: 15.579298381063813, kd: 1.0653599780672}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14739841627419842, phi_a_st: 0.08972222191767548, dphi_b: -0.16684487589492875, dphi_k_st: 0.06992178651941745, dphi_k_sw: 0.09408071628237526, dphi_a_st: -0.034679036246217335, bias: -0.2131013296087069}
      inter_leg: {phi_t_st: 0.1509890260646292, phi_il: 0.06838835784013136, phi_k_st: 0.030480940959811017, phi_k_sw: -0.07803075317102036, phi_a_st: 0.028105251499305213, dphi_il: -0.2913022942769747, bias: 0.6997597461543403}
      stance_knee: {phi_k_st: -0.09952619324382257, dphi_k_st: 0.03811114754946349, bias: 0.11162369737205265}
      swing_knee: {phi_k_sw: 0.09148354541168496, dphi_k_sw: -0.053538210430157475, bias: -0.15394309139719442}
      stance_ankle: {phi_b: -0.0012649807941009393, phi_k_st: -0.047905363764440156, phi_a_st: 0.1748349406954442, phi_a_sw: 0.10483452182537949, dphi_t_st: 0.038154956564717374, dphi_il: 0.07672167926464404, dphi_k_st: -0.13706614506005518, dphi_a_st: -0.013468003841687401, dphi_a_sw: 0.058318439608456216, bias: -0.4047776061514841}
      swing_ankle: {phi_a_sw: -0.08984464803544666, dphi_a_sw: 0.02552542949297597, bias: -0.03689144577373666}
      hip_adduction: {phi_a_st: 0.08153410365815157, dphi_a_st: 0.11196672858065039, phi_roll: 0.003289927306214039, phi_yaw: -0.09188495786113729, phi_add: 0.07875728945545149, dphi_roll: 0.30285314669934876, dphi_yaw: 0.06145497707987098, dphi_add: 0.06239804984096904, bias: 0.203763196786063}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9319241918374856, inter_leg: 1.1471027952857296, stance_knee: 0.9849788737054175, swing_knee: 1.0541657692504949, stance_ankle: 1.0235178397676017, swing_ankle: 0.9826053895709604, hip_adduction: 1.0068914544941088}
    pd_gains:
      upper_body: {kp: 36.82734474221844, kd: 1.1096203387230155}
      inter_leg: {kp: 28.01973336689389, kd: 0.25659734305767484}
      stance_knee: {kp: 39.58697644878604, kd: 1.2436912345581521}
      swing_knee: {kp: 2.6773235311937666, kd: 0.0363492866152528}
      stance_ankle: {kp: 34.45787738531308, kd: 0.4505150670098091}
      swing_ankle: {kp: 6.670358167803813, kd: 0.4145268034614438}
      hip_adduction: {kp: 15.594475532434846, kd: 1.0686775218568811}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13917025073071165, phi_a_st: 0.08401787760787635, dphi_b: -0.14181186461279374, dphi_k_st: 0.0702215079102268, dphi_k_sw: 0.11008230563400698, dphi_a_st: -0.05321003435709781, bias: -0.23482032732094313}
      inter_leg: {phi_t_st: 0.16060351620629612, phi_il: 0.09102726728169588, phi_k_st: 0.020355328024627004, phi_k_sw: -0.07073634885111646, phi_a_st: 0.04222112315216136, dphi_il: -0.2929835708450307, bias: 0.7007806860749568}
      stance_knee: {phi_k_st: -0.13544563078622215, dphi_k_st: 0.04394402558390133, bias: 0.11392852439540642}
      swing_knee: {phi_k_sw: 0.052935293236319195, dphi_k_sw: -0.042158829713168394, bias: -0.10127895360513132}
      stance_ankle: {phi_b: -0.026980745804133066, phi_k_st: -0.0662819187265096, phi_a_st: 0.16475529596503805, phi_a_sw: 0.10820105228555588, dphi_t_st: 0.01906220466276368, dphi_il: 0.06646587520445166, dphi_k_st: -0.15457086205873957, dphi_a_st: 0.016201586419563044, dphi_a_sw: 0.06830323353204808, bias: -0.3969098205245308}
      swing_ankle: {phi_a_sw: -0.08960483812550311, dphi_a_sw: 0.08215401539438885, bias: -0.028968150991650992}
      hip_adduction: {phi_a_st: 0.05944181713917081, dphi_a_st: 0.12976744154394784, phi_roll: -0.005777619647009721, phi_yaw: -0.08953337600517224, phi_add: 0.10773136222932825, dphi_roll: 0.29215032032261373, dphi_yaw: 0.0726158836168783, dphi_add: 0.0688604737295634, bias: 0.18035289552999687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299054812006557, inter_leg: 1.1100603724381084, stance_knee: 1.0289018158756975, swing_knee: 1.0786254230867904, stance_ankle: 1.011003017435666, swing_ankle: 0.9753331060393573, hip_adduction: 0.9980617187892452}
    pd_gains:
      upper_body: {kp: 36.844850002239475, kd: 1.0716959162489175}
      inter_leg: {kp: 28.027636825300824, kd: 0.23467886979336808}
      stance_knee: {kp: 39.594631560913925, kd: 1.267152167655121}
      swing_knee: {kp: 2.6625863934638754, kd: 0.06689988534024117}
      stance_ankle: {kp: 34.37673566033499, kd: 0.468660304660532}
      swing_ankle: {kp: 6.669608238071176, kd: 0.4227519757275338}
      hip_adduction: {kp: 15.577485032854545, kd: 1.1072209756209996}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14472133416283656, phi_a_st: 0.05486329269634557, dphi_b: -0.16510198708964371, dphi_k_st: 0.08159087479767708, dphi_k_sw: 0.09712093033733293, dphi_a_st: -0.03949514617190144, bias: -0.2206296450170013}
      inter_leg: {phi_t_st: 0.15103021892847512, phi_il: 0.07052806442928536, phi_k_st: 0.02893414438056495, phi_k_sw: -0.07494657539893076, phi_a_st: 0.01965727496113806, dphi_il: -0.28899723039855196, bias: 0.7130284819186102}
      stance_knee: {phi_k_st: -0.11575167955767052, dphi_k_st: 0.039286276854778486, bias: 0.11561672085481757}
      swing_knee: {phi_k_sw: 0.09622606025491974, dphi_k_sw: -0.0656536615847561, bias: -0.09519986416087936}
      stance_ankle: {phi_b: -0.022754984930053495, phi_k_st: -0.055900722244413226, phi_a_st: 0.16710541069672813, phi_a_sw: 0.13058951913118125, dphi_t_st: 0.04193554716539875, dphi_il: 0.06876073801284023, dphi_k_st: -0.16389993634405672, dphi_a_st: -0.002690774536414868, dphi_a_sw: 0.04841728856119071, bias: -0.3925342002805366}
      swing_ankle: {phi_a_sw: -0.04943767400730944, dphi_a_sw: 0.07729986346271443, bias: -0.03662002125021385}
      hip_adduction: {phi_a_st: 0.016688788999754702, dphi_a_st: 0.126280340687317, phi_roll: 0.001917678555775717, phi_yaw: -0.08690839882350512, phi_add: 0.107096126808076, dphi_roll: 0.31500561454902615, dphi_yaw: 0.06154847002590069, dphi_add: 0.08352200514302104, bias: 0.19995974021179536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9523504810034374, inter_leg: 1.1261123249344103, stance_knee: 0.9918757589999206, swing_knee: 1.02852808033499, stance_ankle: 0.9804951147733227, swing_ankle: 0.9986530216380691, hip_adduction: 1.006442343338467}
    pd_gains:
      upper_body: {kp: 36.86670424103338, kd: 1.1065782701271152}
      inter_leg: {kp: 28.02088747532056, kd: 0.24251220525069841}
      stance_knee: {kp: 39.60785859384281, kd: 1.3009797369889071}
      swing_knee: {kp: 2.6678703064284823, kd: 0.07080344778773856}
      stance_ankle: {kp: 34.41507601465777, kd: 0.4458311263244284}
      swing_ankle: {kp: 6.668010320297815, kd: 0.4217382575023708}
      hip_adduction: {kp: 15.606403482550927, kd: 1.1062767593342433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14318596594604424, phi_a_st: 0.07921638823165628, dphi_b: -0.12162618820628342, dphi_k_st: 0.0608262453910933, dphi_k_sw: 0.07408164924028976, dphi_a_st: -0.09178721757140505, bias: -0.23099846718652942}
      inter_leg: {phi_t_st: 0.16173365118500796, phi_il: 0.0712696366281164, phi_k_st: 0.027501719118770085, phi_k_sw: -0.06250138313449342, phi_a_st: -0.003364168331130408, dphi_il: -0.29903763892696766, bias: 0.7315849539910314}
      stance_knee: {phi_k_st: -0.12603644889068247, dphi_k_st: 0.061710094033011254, bias: 0.12848378289401258}
      swing_knee: {phi_k_sw: 0.08846210593208356, dphi_k_sw: -0.05363364396855334, bias: -0.0713525105901569}
      stance_ankle: {phi_b: -0.0018529073062717382, phi_k_st: -0.07707014832092053, phi_a_st: 0.17682090825431496, phi_a_sw: 0.11444407601349171, dphi_t_st: 0.029891233853058512, dphi_il: 0.06909525343097583, dphi_k_st: -0.17851452856775896, dphi_a_st: -0.012954036341742307, dphi_a_sw: 0.06581246321410716, bias: -0.3885562316833039}
      swing_ankle: {phi_a_sw: -0.03553984232871592, dphi_a_sw: 0.012900892995210213, bias: -0.04537541883462769}
      hip_adduction: {phi_a_st: 0.07690424711337591, dphi_a_st: 0.03160580441161226, phi_roll: 0.019002045350803812, phi_yaw: -0.09240714827071496, phi_add: 0.09726574034240623, dphi_roll: 0.2841699910597449, dphi_yaw: 0.047863304247400935, dphi_add: 0.03637322797384375, bias: 0.1724825862738842}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9538158504302043, inter_leg: 1.1454131287744105, stance_knee: 0.9827359926167711, swing_knee: 1.0515224877660083, stance_ankle: 1.0220941483960606, swing_ankle: 0.9858489605098655, hip_adduction: 0.9968864992323074}
    pd_gains:
      upper_body: {kp: 36.878385295364566, kd: 1.0715050845381167}
      inter_leg: {kp: 28.020028896981415, kd: 0.23962227453788326}
      stance_knee: {kp: 39.587883147228204, kd: 1.2659114505163136}
      swing_knee: {kp: 2.6829267343368794, kd: 0.08478673897358378}
      stance_ankle: {kp: 34.41374422974435, kd: 0.4307543256520428}
      swing_ankle: {kp: 6.654529497094972, kd: 0.4249956070581706}
      hip_adduction: {kp: 15.606142302849399, kd: 1.071476761035984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13071668554258842, phi_a_st: 0.07595110657775715, dphi_b: -0.11305867220193254, dphi_k_st: 0.04526245608492473, dphi_k_sw: 0.09498177765495493, dphi_a_st: -0.10327315914772754, bias: -0.23425621715441694}
      inter_leg: {phi_t_st: 0.1380359974699256, phi_il: 0.05347525729610213, phi_k_st: 0.04570169082183317, phi_k_sw: -0.07815563056049718, phi_a_st: 0.03910541981449599, dphi_il: -0.2801165217943068, bias: 0.7208289604322248}
      stance_knee: {phi_k_st: -0.11231142469279581, dphi_k_st: 0.04384417190972858, bias: 0.12113477664681951}
      swing_knee: {phi_k_sw: 0.08563731831653151, dphi_k_sw: -0.038210167633533236, bias: -0.10448431106440471}
      stance_ankle: {phi_b: -0.006996071334873303, phi_k_st: -0.05024682006356522, phi_a_st: 0.15279109479343214, phi_a_sw: 0.13823927564167202, dphi_t_st: 0.040487790953029935, dphi_il: 0.04530874991330868, dphi_k_st: -0.12326573527536423, dphi_a_st: -0.016591048678582025, dphi_a_sw: 0.04513935804243151, bias: -0.3937242873042843}
      swing_ankle: {phi_a_sw: -0.11333885741361116, dphi_a_sw: 0.0822594908825339, bias: -0.043729356073562556}
      hip_adduction: {phi_a_st: 0.06259514893925269, dphi_a_st: 0.05251777952635891, phi_roll: -0.009163315283093226, phi_yaw: -0.09027798430591459, phi_add: 0.11524247368391832, dphi_roll: 0.3200130064932904, dphi_yaw: 0.06879814049443206, dphi_add: 0.08856927094222888, bias: 0.18920896450148664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590002733117515, inter_leg: 1.1232019367722967, stance_knee: 0.9869473715134799, swing_knee: 1.0552814458353221, stance_ankle: 1.0228385932211652, swing_ankle: 1.0008750900816477, hip_adduction: 0.9883258915715822}
    pd_gains:
      upper_body: {kp: 36.8654285618999, kd: 1.0876253669153897}
      inter_leg: {kp: 28.015903834361616, kd: 0.24743180811535617}
      stance_knee: {kp: 39.60414870136888, kd: 1.2719323912828557}
      swing_knee: {kp: 2.668286928227007, kd: 0.07918902177896431}
      stance_ankle: {kp: 34.429895979803774, kd: 0.4399538929480734}
      swing_ankle: {kp: 6.673750268983584, kd: 0.4374653744548104}
      hip_adduction: {kp: 15.606115751959493, kd: 1.1216195913575369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14366258727926037, phi_a_st: 0.08817310259191319, dphi_b: -0.1096616873381807, dphi_k_st: 0.07886006340975071, dphi_k_sw: 0.06940017352397745, dphi_a_st: -0.09345170663357431, bias: -0.23419335030516883}
      inter_leg: {phi_t_st: 0.14669565343717195, phi_il: 0.032074681468091434, phi_k_st: 0.042111190506374296, phi_k_sw: -0.062230100512407044, phi_a_st: 0.04323641235195996, dphi_il: -0.2800002610858675, bias: 0.7354578726678456}
      stance_knee: {phi_k_st: -0.11034171850930415, dphi_k_st: 0.03850428161396777, bias: 0.12021237836971181}
      swing_knee: {phi_k_sw: 0.08742388794076693, dphi_k_sw: -0.0602557052698539, bias: -0.07156210144478581}
      stance_ankle: {phi_b: -0.014508229722203754, phi_k_st: -0.052396134307986404, phi_a_st: 0.17337718531823995, phi_a_sw: 0.12573883852515316, dphi_t_st: 0.01048350188611388, dphi_il: 0.07013774904840034, dphi_k_st: -0.12384224057328458, dphi_a_st: -0.012011264119154267, dphi_a_sw: 0.06535823710735594, bias: -0.38464756491561125}
      swing_ankle: {phi_a_sw: -0.02385555681437921, dphi_a_sw: 0.007153920923275147, bias: -0.046480762425674706}
      hip_adduction: {phi_a_st: 0.07264680194587984, dphi_a_st: 0.03440510088262992, phi_roll: -0.019893941137804974, phi_yaw: -0.09128014633134932, phi_add: 0.09534740442252475, dphi_roll: 0.3216012058352741, dphi_yaw: 0.04864124937208407, dphi_add: 0.09342571974129422, bias: 0.18771557771533529}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9348267752133762, inter_leg: 1.1321959549210652, stance_knee: 1.0124104337791904, swing_knee: 1.0181974593922023, stance_ankle: 0.9705464176029384, swing_ankle: 0.9837020533165795, hip_adduction: 0.9968230236676607}
    pd_gains:
      upper_body: {kp: 36.85501407657827, kd: 1.0711324757381846}
      inter_leg: {kp: 28.00707229758475, kd: 0.24131422547902445}
      stance_knee: {kp: 39.5945216171067, kd: 1.2573912037935857}
      swing_knee: {kp: 2.6657943606383334, kd: 0.07522216765534406}
      stance_ankle: {kp: 34.36899942134299, kd: 0.4345169408220183}
      swing_ankle: {kp: 6.659789666345721, kd: 0.4133610226415256}
      hip_adduction: {kp: 15.591698856422523, kd: 1.082726723773436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15479594220913193, phi_a_st: 0.0900734069692349, dphi_b: -0.11179219021520316, dphi_k_st: 0.08187001217032357, dphi_k_sw: 0.11570557924154173, dphi_a_st: -0.032768606793940794, bias: -0.23704005719049012}
      inter_leg: {phi_t_st: 0.18315633155421113, phi_il: 0.06450715291156202, phi_k_st: 0.047377489402741044, phi_k_sw: -0.06821501917855055, phi_a_st: -0.0013262779108809027, dphi_il: -0.29882611239411094, bias: 0.7181361531524271}
      stance_knee: {phi_k_st: -0.10728578678232314, dphi_k_st: 0.07524150059868898, bias: 0.10860061816955748}
      swing_knee: {phi_k_sw: 0.10693399351235248, dphi_k_sw: -0.07773881306944126, bias: -0.08632746638117246}
      stance_ankle: {phi_b: -0.01943357025989636, phi_k_st: -0.07060894237134097, phi_a_st: 0.18921227721526968, phi_a_sw: 0.13302721124509448, dphi_t_st: 0.04910088815239051, dphi_il: 0.06252178441730144, dphi_k_st: -0.1594321061973563, dphi_a_st: -0.016954552062395243, dphi_a_sw: 0.046141711585395345, bias: -0.4091981572433928}
      swing_ankle: {phi_a_sw: -0.04496415721796261, dphi_a_sw: 0.019583504853539137, bias: -0.01993414591946966}
      hip_adduction: {phi_a_st: 0.08200734532117518, dphi_a_st: 0.04097149001796917, phi_roll: -0.011504023451441534, phi_yaw: -0.07950025669684103, phi_add: 0.10914861762742627, dphi_roll: 0.2963820472795194, dphi_yaw: 0.09180223955718662, dphi_add: 0.062426170984097154, bias: 0.18635582311627197}

winners:
  {}
winner_tournament_mean:
  {}
checksum: da2b80d2bc3d01d4
