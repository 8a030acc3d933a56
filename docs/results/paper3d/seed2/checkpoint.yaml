lrwalk_checkpoint: 1
config_hash: 906b25616ffd4258
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 312
generation: 312
evaluations: 46800
generation_rows: 312
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177, 65.729996595543, 66.79296898490274, 66.71304725683002, 66.12556864498984, 66.33956289550835, 66.05675591220214, 65.23276351058985, 66.8571770616396, 65.47696452389442, 65.99098785083626, 66.04888928275736, 66.57283954054502, 65.87377712305135, 66.01527982455137, 67.58094336142284, 67.55263917866407, 66.67749029825214, 68.02863825682176, 67.48468327891666, 67.5910978057684, 68.32853504601934, 68.51524949305094, 68.76040131848335, 67.52173712136214, 68.92925981241315, 68.4658906207966, 69.96018737451482, 67.28992359414927, 67.68492206806164, 67.48681929096296, 67.99051471841125, 69.78938582585708, 69.72681919300072, 70.19820011490113, 70.21419098603819, 68.37836666405066, 67.87729556017086, 67.81068372205493, 66.75115197036584, 67.81768735922746, 67.46753868531627, 69.0687074784175, 67.4462504734992, 67.8717180095884, 68.64326382321383, 69.00239115682245, 68.81091466474813, 67.11427867779241, 67.65925510433429, 66.30504101130325, 69.72715410825262, 68.18838389132533, 68.62303294215491, 68.73727311206525, 67.45652242696238, 68.31341397397432, 68.22759586666186, 67.69593010915648, 68.3578971220437, 68.32153193797089, 69.1760633601545, 69.1792377453732, 67.95025065859568, 69.58907456618002, 69.51000599329025, 69.73240948136063, 67.90032117921616]
previous_elite_fitness: []
elite_generation: [262, 263, 264, 265, 266, 267, 268, 269, 270, 271, 272, 273, 274, 275, 276, 277, 278, 279, 280, 281, 282, 283, 284, 285, 286, 287, 288, 289, 290, 291, 292, 293, 294, 295, 296, 297, 298, 299, 300, 301, 302, 303, 304, 305, 306, 307, 308, 309, 310, 311]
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
    learning_rates: {upper_body: 0.932188007102733, inter_leg: 1.1268199743174923, stance_knee: 1.0112557869176637, swing_knee: 1.0320066559714685, stance_ankle: 0.9734777485954039, swing_ankle: 1.0010824222084778, hip_adduction: 1.0151113775057778}
    pd_gains:
      upper_body: {kp: 36.84123501116872, kd: 1.0635862482164078}
      inter_leg: {kp: 28.029393200620863, kd: 0.269869314527385}
      stance_knee: {kp: 39.59328157618825, kd: 1.2727818067945422}
      swing_knee: {kp: 2.6621004971663793, kd: 0.09034235783491204}
      stance_ankle: {kp: 34.37878496395703, kd: 0.4332542614987432}
      swing_ankle: {kp: 6.669481934578034, kd: 0.4197429275030739}
      hip_adduction: {kp: 15.591337264345231, kd: 1.081626464302686}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15355271821364233, phi_a_st: 0.09579179147546174, dphi_b: -0.1119963985823232, dphi_k_st: 0.07892691908758959, dphi_k_sw: 0.09834075904918484, dphi_a_st: -0.07857606562584021, bias: -0.2171830150436621}
      inter_leg: {phi_t_st: 0.16175116234596645, phi_il: 0.08932921748348079, phi_k_st: 0.04189307037999315, phi_k_sw: -0.0712184920886432, phi_a_st: 0.06936016151539023, dphi_il: -0.28571977459251113, bias: 0.7088202410509222}
      stance_knee: {phi_k_st: -0.10296527626304045, dphi_k_st: 0.08648567565782121, bias: 0.0992647687670937}
      swing_knee: {phi_k_sw: 0.10599721576869774, dphi_k_sw: -0.0539960986295814, bias: -0.08919580442644781}
      stance_ankle: {phi_b: -0.022323178938187083, phi_k_st: -0.06969518593645599, phi_a_st: 0.1827655156891438, phi_a_sw: 0.13984245621641334, dphi_t_st: 0.05631481262460319, dphi_il: 0.07916027421727206, dphi_k_st: -0.09918577192090447, dphi_a_st: -0.007260031994986682, dphi_a_sw: 0.06857875186874614, bias: -0.38972929018593916}
      swing_ankle: {phi_a_sw: -0.03486839155415661, dphi_a_sw: 0.051853394288046785, bias: -0.016919292451527245}
      hip_adduction: {phi_a_st: 0.07477175414682104, dphi_a_st: 0.11283331990317906, phi_roll: -0.011081420053426341, phi_yaw: -0.09263234021990721, phi_add: 0.10681075191196823, dphi_roll: 0.2854113768951564, dphi_yaw: 0.05545948634028488, dphi_add: 0.046226810054792386, bias: 0.16508925167034477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324987405592643, inter_leg: 1.144850683352862, stance_knee: 1.0303254255837981, swing_knee: 1.0635665570646757, stance_ankle: 1.0177651990900738, swing_ankle: 0.970631174778373, hip_adduction: 1.0087017096005095}
    pd_gains:
      upper_body: {kp: 36.871793419739575, kd: 1.086771852169466}
      inter_leg: {kp: 28.01767883774543, kd: 0.27102198564966223}
      stance_knee: {kp: 39.58459985571124, kd: 1.2559845334475055}
      swing_knee: {kp: 2.6432428131822747, kd: 0.048629505666858}
      stance_ankle: {kp: 34.460662004220104, kd: 0.4416804313206968}
      swing_ankle: {kp: 6.711326640097331, kd: 0.42767636386512586}
      hip_adduction: {kp: 15.611536727231563, kd: 1.104974253180112}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13767915672021336, phi_a_st: 0.10348424539901767, dphi_b: -0.16492962309645917, dphi_k_st: 0.05884476659628439, dphi_k_sw: 0.10653181236240757, dphi_a_st: -0.06984127320358612, bias: -0.23319921635590296}
      inter_leg: {phi_t_st: 0.14629720753824127, phi_il: 0.06936126394170239, phi_k_st: 0.028220105111813883, phi_k_sw: -0.08923031900906293, phi_a_st: 0.04443042228180405, dphi_il: -0.29374580603464995, bias: 0.735922999738373}
      stance_knee: {phi_k_st: -0.10329605863266159, dphi_k_st: 0.02809867495831827, bias: 0.10741123140661245}
      swing_knee: {phi_k_sw: 0.08280861377230635, dphi_k_sw: -0.038692746080528195, bias: -0.11243737312094026}
      stance_ankle: {phi_b: -0.015124914392463391, phi_k_st: -0.06107359080502093, phi_a_st: 0.15692244354801899, phi_a_sw: 0.10736784188701552, dphi_t_st: 0.030854458395511947, dphi_il: 0.06633169362180201, dphi_k_st: -0.1578790699224127, dphi_a_st: -0.006506521283813332, dphi_a_sw: 0.045112259682026395, bias: -0.3979571902942194}
      swing_ankle: {phi_a_sw: -0.052712906819931, dphi_a_sw: 0.09196046879876689, bias: -0.03672556706687818}
      hip_adduction: {phi_a_st: 0.11412511229858607, dphi_a_st: 0.0330766774656041, phi_roll: -0.032610175642888616, phi_yaw: -0.09287245161968326, phi_add: 0.09058768522553405, dphi_roll: 0.309530814542275, dphi_yaw: 0.06090194418258904, dphi_add: 0.06707673423824476, bias: 0.1768721906968481}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331881217079607, inter_leg: 1.1512481268796537, stance_knee: 1.0340464128618956, swing_knee: 1.0635665570646757, stance_ankle: 1.0196039507420769, swing_ankle: 0.970631174778373, hip_adduction: 1.0087017096005095}
    pd_gains:
      upper_body: {kp: 36.871793419739575, kd: 1.086771852169466}
      inter_leg: {kp: 28.01767883774543, kd: 0.2658904006636565}
      stance_knee: {kp: 39.58459985571124, kd: 1.2559845334475055}
      swing_knee: {kp: 2.6313868466246553, kd: 0.055334110686272135}
      stance_ankle: {kp: 34.454985436984735, kd: 0.43230913631210144}
      swing_ankle: {kp: 6.672454042155353, kd: 0.42413352091122697}
      hip_adduction: {kp: 15.576805688219952, kd: 1.0689433300305609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1339758532223758, phi_a_st: 0.10598942732421934, dphi_b: -0.1525843486439316, dphi_k_st: 0.05884476659628439, dphi_k_sw: 0.10653181236240757, dphi_a_st: -0.06984127320358612, bias: -0.23319921635590296}
      inter_leg: {phi_t_st: 0.14304140183720493, phi_il: 0.0616762957176719, phi_k_st: 0.028220105111813883, phi_k_sw: -0.08923031900906293, phi_a_st: 0.030961032764590276, dphi_il: -0.29374580603464995, bias: 0.7242193571372256}
      stance_knee: {phi_k_st: -0.10555569132068425, dphi_k_st: 0.04188215372836735, bias: 0.10741123140661245}
      swing_knee: {phi_k_sw: 0.08280861377230635, dphi_k_sw: -0.04574983509248985, bias: -0.11243737312094026}
      stance_ankle: {phi_b: -0.014773561609285047, phi_k_st: -0.06107359080502093, phi_a_st: 0.1654485232559074, phi_a_sw: 0.10736784188701552, dphi_t_st: 0.030854458395511947, dphi_il: 0.06318671181337791, dphi_k_st: -0.13926583258447903, dphi_a_st: -0.0004184949396564934, dphi_a_sw: 0.045112259682026395, bias: -0.3942246919630292}
      swing_ankle: {phi_a_sw: -0.056478238833279945, dphi_a_sw: 0.09196046879876689, bias: -0.029100908987399435}
      hip_adduction: {phi_a_st: 0.11412511229858607, dphi_a_st: 0.036814032067215924, phi_roll: -0.014351462812633, phi_yaw: -0.0849346048534511, phi_add: 0.09058768522553405, dphi_roll: 0.309530814542275, dphi_yaw: 0.06090194418258904, dphi_add: 0.06857514690490843, bias: 0.18644967443434313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.918741913594387, inter_leg: 1.1416234920827733, stance_knee: 0.9968640225928999, swing_knee: 1.043855721019173, stance_ankle: 0.9563465921024854, swing_ankle: 0.9828664661170337, hip_adduction: 0.9957241125180648}
    pd_gains:
      upper_body: {kp: 36.851006705575244, kd: 1.0792291328154586}
      inter_leg: {kp: 28.01618200295159, kd: 0.25050105431373915}
      stance_knee: {kp: 39.57957025814965, kd: 1.2700427161124173}
      swing_knee: {kp: 2.6880833685581274, kd: 0.07748460259278736}
      stance_ankle: {kp: 34.455457278243784, kd: 0.4365750127028643}
      swing_ankle: {kp: 6.664995564989954, kd: 0.4356906815644156}
      hip_adduction: {kp: 15.580914721497228, kd: 1.0975101725874268}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1452738420266099, phi_a_st: 0.08821829660713441, dphi_b: -0.16360925269767684, dphi_k_st: 0.08057462443307521, dphi_k_sw: 0.08195363511618889, dphi_a_st: -0.04023710368558169, bias: -0.24058923376398578}
      inter_leg: {phi_t_st: 0.14939703461995826, phi_il: 0.04175321538462941, phi_k_st: 0.027356277798810925, phi_k_sw: -0.0746764657562188, phi_a_st: 0.047107349108181956, dphi_il: -0.2774236730911906, bias: 0.7388220079700609}
      stance_knee: {phi_k_st: -0.10910131728609596, dphi_k_st: 0.02725727086209349, bias: 0.11024629235456407}
      swing_knee: {phi_k_sw: 0.09022131894014698, dphi_k_sw: -0.032953324420085486, bias: -0.0969383064814357}
      stance_ankle: {phi_b: 0.0001622752017538089, phi_k_st: -0.049727937965819737, phi_a_st: 0.1540577609400832, phi_a_sw: 0.10722856868847648, dphi_t_st: 0.02753251722041257, dphi_il: 0.06590324088806612, dphi_k_st: -0.11659906532838404, dphi_a_st: -0.0033876898979895236, dphi_a_sw: 0.04891942979894774, bias: -0.3993715368814719}
      swing_ankle: {phi_a_sw: -0.04774228743345279, dphi_a_sw: 0.08135192783333872, bias: -0.03379736478426817}
      hip_adduction: {phi_a_st: 0.10839831654060389, dphi_a_st: 0.11155716016334494, phi_roll: -0.050467592320362735, phi_yaw: -0.07754445031044264, phi_add: 0.09851165653367017, dphi_roll: 0.3213871764896731, dphi_yaw: 0.06980886947359156, dphi_add: 0.07995094328074187, bias: 0.17007017444710845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341329442559436, inter_leg: 1.141027821268706, stance_knee: 1.032254321239236, swing_knee: 1.0261828065561902, stance_ankle: 1.0037777592528652, swing_ankle: 0.9748206718905927, hip_adduction: 1.016573472737028}
    pd_gains:
      upper_body: {kp: 36.86174935151407, kd: 1.0805407218417322}
      inter_leg: {kp: 28.027534132901526, kd: 0.26440087249950733}
      stance_knee: {kp: 39.58355795853017, kd: 1.25492628930327}
      swing_knee: {kp: 2.704981833614988, kd: 0.04969794380177932}
      stance_ankle: {kp: 34.443670044035294, kd: 0.44817333076584287}
      swing_ankle: {kp: 6.670857225431511, kd: 0.42802839798693654}
      hip_adduction: {kp: 15.576492669543775, kd: 1.085128760593967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1331366677886396, phi_a_st: 0.1057570848426695, dphi_b: -0.12096084268546234, dphi_k_st: 0.09647803768277871, dphi_k_sw: 0.08669933281374956, dphi_a_st: -0.1017482373257764, bias: -0.23032212952299455}
      inter_leg: {phi_t_st: 0.15275975257845564, phi_il: 0.057206372544952803, phi_k_st: 0.025987516124174555, phi_k_sw: -0.08389198069154084, phi_a_st: 0.024552419958710926, dphi_il: -0.2821104853865452, bias: 0.7437276942883272}
      stance_knee: {phi_k_st: -0.11855847905714681, dphi_k_st: 0.028579866156785483, bias: 0.11894427770572906}
      swing_knee: {phi_k_sw: 0.08484322125067414, dphi_k_sw: -0.0191144942906018, bias: -0.09110671796680231}
      stance_ankle: {phi_b: 0.0111399163349053, phi_k_st: -0.0681509744273291, phi_a_st: 0.18024740074952533, phi_a_sw: 0.09556043064038516, dphi_t_st: 0.027219720082082583, dphi_il: 0.06899743126517814, dphi_k_st: -0.11075459959070194, dphi_a_st: 0.001753948354690059, dphi_a_sw: 0.060876770261640956, bias: -0.3805436717906908}
      swing_ankle: {phi_a_sw: -0.10573949924283309, dphi_a_sw: 0.07799335102661636, bias: -0.04107556458032085}
      hip_adduction: {phi_a_st: 0.11129846500873494, dphi_a_st: 0.09536778472614427, phi_roll: -0.02635239599478367, phi_yaw: -0.1015196191502108, phi_add: 0.0933153798331766, dphi_roll: 0.3042815113217503, dphi_yaw: 0.07128885812960004, dphi_add: 0.06795504360636476, bias: 0.18667498522654785}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9330247101488075, inter_leg: 1.1426178004546905, stance_knee: 1.033944900739955, swing_knee: 1.0550240511008884, stance_ankle: 1.0032272495822683, swing_ankle: 0.9782890390106451, hip_adduction: 1.0089494978508966}
    pd_gains:
      upper_body: {kp: 36.87666316286712, kd: 1.0905264100838137}
      inter_leg: {kp: 28.02118450591305, kd: 0.27195296151862114}
      stance_knee: {kp: 39.6083258311296, kd: 1.2585130927872608}
      swing_knee: {kp: 2.662194015813927, kd: 0.08050456329002667}
      stance_ankle: {kp: 34.3778427615608, kd: 0.4265284537860337}
      swing_ankle: {kp: 6.703424873099017, kd: 0.4482963869776058}
      hip_adduction: {kp: 15.568475720263187, kd: 1.0814525214022577}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14530805959624327, phi_a_st: 0.10094744116108963, dphi_b: -0.15416891096090107, dphi_k_st: 0.0316664712094538, dphi_k_sw: 0.1181638851814304, dphi_a_st: -0.08928955170520109, bias: -0.23734033650269123}
      inter_leg: {phi_t_st: 0.12265659768460342, phi_il: 0.06604394552253395, phi_k_st: 0.009281019644886845, phi_k_sw: -0.08026811461882825, phi_a_st: 0.0335592565980781, dphi_il: -0.2737721025738671, bias: 0.7204382039749117}
      stance_knee: {phi_k_st: -0.12503920788620715, dphi_k_st: 0.07548114087506126, bias: 0.12846470579381533}
      swing_knee: {phi_k_sw: 0.08710086895811328, dphi_k_sw: -0.046770242369401985, bias: -0.0878574203999957}
      stance_ankle: {phi_b: 0.0035664274086302334, phi_k_st: -0.060286177834596694, phi_a_st: 0.16911305362113535, phi_a_sw: 0.11641785910121125, dphi_t_st: 0.029487929544406995, dphi_il: 0.06476908542469145, dphi_k_st: -0.1415774920095495, dphi_a_st: -0.004981377604031238, dphi_a_sw: 0.045144808782466565, bias: -0.3975657768413934}
      swing_ankle: {phi_a_sw: -0.05822470206294876, dphi_a_sw: 0.08395603733593233, bias: -0.032702442987998126}
      hip_adduction: {phi_a_st: 0.11604183823335883, dphi_a_st: 0.11523767610139278, phi_roll: -0.020699157806797108, phi_yaw: -0.10465272596551456, phi_add: 0.09471347576998386, dphi_roll: 0.30947650816487676, dphi_yaw: 0.05266182126275977, dphi_add: 0.07596776374625379, bias: 0.1880438647487712}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9270642312195915, inter_leg: 1.1506212060656908, stance_knee: 1.0314834777252153, swing_knee: 1.0629154560883605, stance_ankle: 1.026361110105382, swing_ankle: 0.9858825257694158, hip_adduction: 0.9855294445465783}
    pd_gains:
      upper_body: {kp: 36.86681691084357, kd: 1.0927512033910365}
      inter_leg: {kp: 28.03864604039123, kd: 0.26137105876887495}
      stance_knee: {kp: 39.575554204298605, kd: 1.2812630057883825}
      swing_knee: {kp: 2.6230896785817914, kd: 0.051924164332917015}
      stance_ankle: {kp: 34.45897909251195, kd: 0.43220870910914166}
      swing_ankle: {kp: 6.676681471349532, kd: 0.41771347791664576}
      hip_adduction: {kp: 15.567665427048109, kd: 1.0529039886720233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13746929179914677, phi_a_st: 0.09986624955349023, dphi_b: -0.1423512815630902, dphi_k_st: 0.053540129965039505, dphi_k_sw: 0.11064290661881031, dphi_a_st: -0.06301901148367267, bias: -0.22853571283793703}
      inter_leg: {phi_t_st: 0.15415176448631746, phi_il: 0.05562865952005761, phi_k_st: 0.04600129253217349, phi_k_sw: -0.08978768733650302, phi_a_st: 0.0404400719500855, dphi_il: -0.2924719739979919, bias: 0.7339473458723567}
      stance_knee: {phi_k_st: -0.10876542997045602, dphi_k_st: 0.037863799388318624, bias: 0.1133280752564098}
      swing_knee: {phi_k_sw: 0.08191728564683294, dphi_k_sw: -0.05338005364681927, bias: -0.09747001578031551}
      stance_ankle: {phi_b: -0.01742242748454155, phi_k_st: -0.06957663406794463, phi_a_st: 0.16867363676167776, phi_a_sw: 0.10081661834499299, dphi_t_st: 0.043652894129724076, dphi_il: 0.07016529861155225, dphi_k_st: -0.13829710727670685, dphi_a_st: 0.007642555574454966, dphi_a_sw: 0.045383591259043524, bias: -0.39551863121557473}
      swing_ankle: {phi_a_sw: -0.05154436466131948, dphi_a_sw: 0.07239094708744401, bias: -0.022254440933000597}
      hip_adduction: {phi_a_st: 0.12532628635542356, dphi_a_st: 0.04907436411237503, phi_roll: -0.025661582124354695, phi_yaw: -0.08855213113071947, phi_add: 0.09994909157424953, dphi_roll: 0.3144651767762084, dphi_yaw: 0.047444540059630474, dphi_add: 0.08601927073775223, bias: 0.17981620789701733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467629326146904, inter_leg: 1.1349511279140947, stance_knee: 1.0369330646210544, swing_knee: 1.0684798667647555, stance_ankle: 1.0448124248897075, swing_ankle: 0.9832442353425431, hip_adduction: 0.9898392783845635}
    pd_gains:
      upper_body: {kp: 36.87834503466342, kd: 1.0971995574603328}
      inter_leg: {kp: 28.040558585143515, kd: 0.267622835647547}
      stance_knee: {kp: 39.58601307426371, kd: 1.27194402249691}
      swing_knee: {kp: 2.6282124122989003, kd: 0.05842184788113431}
      stance_ankle: {kp: 34.446000901815495, kd: 0.4683499468209331}
      swing_ankle: {kp: 6.68301184370761, kd: 0.40458435616804833}
      hip_adduction: {kp: 15.585755265201081, kd: 1.0614097258528865}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14837196626392002, phi_a_st: 0.05912076824729774, dphi_b: -0.16455020371064938, dphi_k_st: 0.1046579279510354, dphi_k_sw: 0.0925950544826277, dphi_a_st: -0.04380277300654738, bias: -0.2674687671343974}
      inter_leg: {phi_t_st: 0.16296564566346014, phi_il: 0.06434677240662814, phi_k_st: 0.04475917231839885, phi_k_sw: -0.08313644598162721, phi_a_st: 0.029063794716699853, dphi_il: -0.32161110103762636, bias: 0.733433546594846}
      stance_knee: {phi_k_st: -0.09915236384876583, dphi_k_st: 0.025629854849134763, bias: 0.11638221024809796}
      swing_knee: {phi_k_sw: 0.07822180210782062, dphi_k_sw: -0.04086892513513214, bias: -0.11329307494766777}
      stance_ankle: {phi_b: -0.01874362278027214, phi_k_st: -0.06175948875837103, phi_a_st: 0.17467034337742815, phi_a_sw: 0.10174834489137477, dphi_t_st: 0.045098717830433864, dphi_il: 0.055472532137551794, dphi_k_st: -0.17885710118138146, dphi_a_st: 0.00438964093360187, dphi_a_sw: 0.03378166195756326, bias: -0.40344370376143257}
      swing_ankle: {phi_a_sw: -0.0431247843124053, dphi_a_sw: 0.09811063294939759, bias: -0.016511339262986813}
      hip_adduction: {phi_a_st: 0.1281542504390363, dphi_a_st: 0.022649894185722243, phi_roll: 0.0005698267668148675, phi_yaw: -0.09651516350006492, phi_add: 0.09833336995855295, dphi_roll: 0.3292082497243433, dphi_yaw: 0.0628672091206386, dphi_add: 0.06609269588405794, bias: 0.1840414986430454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.941635251686593, inter_leg: 1.116651169421478, stance_knee: 1.0255475707395862, swing_knee: 1.0632982769655035, stance_ankle: 1.0414547971573047, swing_ankle: 0.9879130530886039, hip_adduction: 0.9923682123106404}
    pd_gains:
      upper_body: {kp: 36.87546594350983, kd: 1.0997646721844363}
      inter_leg: {kp: 28.051015693960494, kd: 0.26785705993531217}
      stance_knee: {kp: 39.578983702788086, kd: 1.2669078099839404}
      swing_knee: {kp: 2.611990180704634, kd: 0.0739913064888414}
      stance_ankle: {kp: 34.43285127945921, kd: 0.4617985962138632}
      swing_ankle: {kp: 6.661474196740283, kd: 0.4073964113251705}
      hip_adduction: {kp: 15.56395027964429, kd: 1.060045511835126}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1555659023092311, phi_a_st: 0.07170160942002549, dphi_b: -0.1521079093771421, dphi_k_st: 0.07301498091596798, dphi_k_sw: 0.10352386685849285, dphi_a_st: -0.03915179502384139, bias: -0.24542916690411157}
      inter_leg: {phi_t_st: 0.1555332649932533, phi_il: 0.07913326244552772, phi_k_st: 0.04211179488447686, phi_k_sw: -0.07778782343698452, phi_a_st: 0.03436389346772426, dphi_il: -0.29830705988706674, bias: 0.7243800521043161}
      stance_knee: {phi_k_st: -0.09409816576563107, dphi_k_st: 0.032101363116113224, bias: 0.10065607878160174}
      swing_knee: {phi_k_sw: 0.06736059242208282, dphi_k_sw: -0.03874949499493745, bias: -0.1115153086193597}
      stance_ankle: {phi_b: -0.028386378945507468, phi_k_st: -0.057814442476250436, phi_a_st: 0.19025370118941048, phi_a_sw: 0.10312141851121003, dphi_t_st: 0.05241758145931124, dphi_il: 0.05821638251463483, dphi_k_st: -0.17219052118815567, dphi_a_st: 0.005213759575148323, dphi_a_sw: 0.039905576732663886, bias: -0.4023912855464692}
      swing_ankle: {phi_a_sw: -0.046346970859935, dphi_a_sw: 0.08442317616515436, bias: -0.02117226424623606}
      hip_adduction: {phi_a_st: 0.12016991309321022, dphi_a_st: 0.02795799327989631, phi_roll: 0.002917731822222996, phi_yaw: -0.09913362263447188, phi_add: 0.10010876279878711, dphi_roll: 0.3321293536138851, dphi_yaw: 0.06963903424997611, dphi_add: 0.08586372717182732, bias: 0.18536730811854743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9305356020196021, inter_leg: 1.1361617886102826, stance_knee: 1.0205660197950457, swing_knee: 1.0413187515770153, stance_ankle: 1.0317719203789266, swing_ankle: 0.9724471893137892, hip_adduction: 1.0073206945334663}
    pd_gains:
      upper_body: {kp: 36.87104235023042, kd: 1.0866040467514735}
      inter_leg: {kp: 28.00635253519312, kd: 0.2606767236333505}
      stance_knee: {kp: 39.578025374887716, kd: 1.2483516874602871}
      swing_knee: {kp: 2.609150008510346, kd: 0.05129288823522192}
      stance_ankle: {kp: 34.4394320448842, kd: 0.43883959796059246}
      swing_ankle: {kp: 6.6533377052466225, kd: 0.42862097490039036}
      hip_adduction: {kp: 15.625097916535399, kd: 1.0696001514388018}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13799304116075048, phi_a_st: 0.11282494438823412, dphi_b: -0.16224980772064318, dphi_k_st: 0.0961318793765347, dphi_k_sw: 0.10583440665326942, dphi_a_st: -0.10651316978050115, bias: -0.22281739997103178}
      inter_leg: {phi_t_st: 0.14990248460457226, phi_il: 0.05862232116345523, phi_k_st: 0.043577559636869136, phi_k_sw: -0.07309440706988629, phi_a_st: 0.02991765350374162, dphi_il: -0.30724617994776826, bias: 0.7315660051796143}
      stance_knee: {phi_k_st: -0.1094416801238874, dphi_k_st: 0.03958441202396386, bias: 0.09981079886027906}
      swing_knee: {phi_k_sw: 0.06554728397281645, dphi_k_sw: -0.024225389562538734, bias: -0.0958281221012914}
      stance_ankle: {phi_b: 0.009842618551485816, phi_k_st: -0.05686838917482948, phi_a_st: 0.1814662851320284, phi_a_sw: 0.1240074278579224, dphi_t_st: 0.019416886437200128, dphi_il: 0.07840180099657679, dphi_k_st: -0.14150162175417436, dphi_a_st: 0.01329445383848577, dphi_a_sw: 0.03744371780036439, bias: -0.3871940326806416}
      swing_ankle: {phi_a_sw: -0.05924354404474112, dphi_a_sw: 0.09005252739862207, bias: -0.03724652777438926}
      hip_adduction: {phi_a_st: 0.12908814112509268, dphi_a_st: 0.12301005086746, phi_roll: -0.024287778793232802, phi_yaw: -0.07942072039082812, phi_add: 0.09277917386067665, dphi_roll: 0.3119676499679243, dphi_yaw: 0.052721519482047535, dphi_add: 0.061840540116312, bias: 0.18607213271934425}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350917504774457, inter_leg: 1.16359627799222, stance_knee: 1.0321732175927398, swing_knee: 1.0341703038561454, stance_ankle: 1.0216360512320195, swing_ankle: 0.9846221710063249, hip_adduction: 1.0148444309731495}
    pd_gains:
      upper_body: {kp: 36.83088794846405, kd: 1.0955602359225898}
      inter_leg: {kp: 28.034933533847457, kd: 0.24300247812336476}
      stance_knee: {kp: 39.59583664935916, kd: 1.247132317141938}
      swing_knee: {kp: 2.6204989371264946, kd: 0.05579535158028753}
      stance_ankle: {kp: 34.44229394332048, kd: 0.43771863077419015}
      swing_ankle: {kp: 6.706869032270948, kd: 0.4060176117752125}
      hip_adduction: {kp: 15.572511788411243, kd: 1.1216798615048749}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14214317123864265, phi_a_st: 0.06408777421795052, dphi_b: -0.1514926082302326, dphi_k_st: 0.0804577164733318, dphi_k_sw: 0.10680551885942396, dphi_a_st: -0.046549520032921565, bias: -0.23423753757624616}
      inter_leg: {phi_t_st: 0.15706276896258314, phi_il: 0.057520916797228434, phi_k_st: 0.023264119230152334, phi_k_sw: -0.08196230486465714, phi_a_st: 0.028230972150450003, dphi_il: -0.30244032164094914, bias: 0.7318712351940183}
      stance_knee: {phi_k_st: -0.11781630371446698, dphi_k_st: 0.04891400368498312, bias: 0.12241622593912721}
      swing_knee: {phi_k_sw: 0.06085492829160126, dphi_k_sw: -0.03223128738387599, bias: -0.10352366005366821}
      stance_ankle: {phi_b: 0.0002519865688206998, phi_k_st: -0.061977156248336565, phi_a_st: 0.1634356115688935, phi_a_sw: 0.08785072502863377, dphi_t_st: 0.03149190625796505, dphi_il: 0.060716405929948786, dphi_k_st: -0.1749907989676521, dphi_a_st: 0.0024517050623046916, dphi_a_sw: 0.04940040434456188, bias: -0.4083449173451929}
      swing_ankle: {phi_a_sw: -0.04582904970797783, dphi_a_sw: 0.0919411542593409, bias: -0.045384518130434086}
      hip_adduction: {phi_a_st: 0.12216760867706077, dphi_a_st: 0.023180133305975008, phi_roll: -0.023645910946009905, phi_yaw: -0.0808217855027937, phi_add: 0.11462805341292512, dphi_roll: 0.31057629209757753, dphi_yaw: 0.05841475945657677, dphi_add: 0.0662092561937215, bias: 0.19693276333216575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9161928114888189, inter_leg: 1.1161336477951365, stance_knee: 1.04717211215154, swing_knee: 1.0585668370509793, stance_ankle: 0.9938821932091805, swing_ankle: 0.9580834433382082, hip_adduction: 0.9726154738363427}
    pd_gains:
      upper_body: {kp: 36.87560564685602, kd: 1.095851879753856}
      inter_leg: {kp: 28.06261544518578, kd: 0.27949918354518016}
      stance_knee: {kp: 39.58306696367441, kd: 1.2423966053582305}
      swing_knee: {kp: 2.6223476539777013, kd: 0.0785137512852962}
      stance_ankle: {kp: 34.43365950482062, kd: 0.4619520552418271}
      swing_ankle: {kp: 6.672000206202016, kd: 0.40089894645833996}
      hip_adduction: {kp: 15.598849785524564, kd: 1.108716973951209}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1562248247088344, phi_a_st: 0.0670889961164746, dphi_b: -0.13739708264375033, dphi_k_st: 0.05814319169516154, dphi_k_sw: 0.09290276007891189, dphi_a_st: -0.07116114799076105, bias: -0.22872507401183512}
      inter_leg: {phi_t_st: 0.16958179019748532, phi_il: 0.06360808707986375, phi_k_st: 0.04601224590037459, phi_k_sw: -0.051135674262373434, phi_a_st: 0.0223607271431626, dphi_il: -0.27687318642049114, bias: 0.7186076254050026}
      stance_knee: {phi_k_st: -0.10823950748336354, dphi_k_st: 0.047846689188071646, bias: 0.1109119533080828}
      swing_knee: {phi_k_sw: 0.1008524143928963, dphi_k_sw: -0.049220815122716956, bias: -0.08110661862362868}
      stance_ankle: {phi_b: -0.010351958044091494, phi_k_st: -0.047255955415993374, phi_a_st: 0.17584765066242206, phi_a_sw: 0.1167752698530754, dphi_t_st: 0.012619236037959936, dphi_il: 0.05395681996504275, dphi_k_st: -0.11199321866356245, dphi_a_st: 0.007368279794854795, dphi_a_sw: 0.03840429765971128, bias: -0.39286955215652486}
      swing_ankle: {phi_a_sw: -0.04388409275590318, dphi_a_sw: -0.0067969408988720476, bias: -0.03003770641784157}
      hip_adduction: {phi_a_st: 0.1273553461033077, dphi_a_st: 0.01803435364404274, phi_roll: -0.024204985114714438, phi_yaw: -0.0864027417380047, phi_add: 0.0869612807787986, dphi_roll: 0.31272577075823726, dphi_yaw: 0.055740271307127935, dphi_add: 0.07379602843132504, bias: 0.17062750195021623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9088389959073641, inter_leg: 1.1619766575788881, stance_knee: 1.0463135288010517, swing_knee: 1.0581834564775205, stance_ankle: 0.9564422805061723, swing_ankle: 0.9856256833500742, hip_adduction: 1.0204558281657812}
    pd_gains:
      upper_body: {kp: 36.87626155761585, kd: 1.0927093918135868}
      inter_leg: {kp: 28.050466010512167, kd: 0.28079049091599323}
      stance_knee: {kp: 39.589268734440694, kd: 1.2664915932046374}
      swing_knee: {kp: 2.6075115158829525, kd: 0.0503167801190276}
      stance_ankle: {kp: 34.393975139341165, kd: 0.43592714382643366}
      swing_ankle: {kp: 6.656878917428871, kd: 0.4028880112796197}
      hip_adduction: {kp: 15.589998795419493, kd: 1.054611170544806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14840999377324993, phi_a_st: 0.07473992908269138, dphi_b: -0.13169286149103704, dphi_k_st: 0.07492094577978027, dphi_k_sw: 0.09316301358875495, dphi_a_st: -0.06985797624977969, bias: -0.226824928451118}
      inter_leg: {phi_t_st: 0.17052467813971575, phi_il: 0.06492405851170692, phi_k_st: 0.030550759588615365, phi_k_sw: -0.048029095279503504, phi_a_st: 0.02906558458055159, dphi_il: -0.26944413185746713, bias: 0.714621765967417}
      stance_knee: {phi_k_st: -0.10303096160607789, dphi_k_st: 0.04487880382842701, bias: 0.10828940190096455}
      swing_knee: {phi_k_sw: 0.08092574694765281, dphi_k_sw: -0.008525228777287933, bias: -0.10515196672215742}
      stance_ankle: {phi_b: -0.006050950648424675, phi_k_st: -0.0480356010784722, phi_a_st: 0.17760665479667095, phi_a_sw: 0.1148009130570376, dphi_t_st: 0.0475859705784632, dphi_il: 0.04964522930168571, dphi_k_st: -0.10618466888442593, dphi_a_st: 0.00901532902109108, dphi_a_sw: 0.03982590635861453, bias: -0.39190817219265855}
      swing_ankle: {phi_a_sw: -0.04483913478747193, dphi_a_sw: 0.06957244666690283, bias: -0.04419587710849331}
      hip_adduction: {phi_a_st: 0.12562499972177066, dphi_a_st: 0.017785304312665545, phi_roll: -0.005814683563315736, phi_yaw: -0.08297431236417901, phi_add: 0.11114945149952885, dphi_roll: 0.31661615828100675, dphi_yaw: 0.05774923468942497, dphi_add: 0.04878268485465555, bias: 0.16643594140847712}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9586304120025455, inter_leg: 1.1219662435988238, stance_knee: 1.040462993133004, swing_knee: 1.0772291309919748, stance_ankle: 1.0311258891661006, swing_ankle: 0.9852223840483583, hip_adduction: 0.9678037517799312}
    pd_gains:
      upper_body: {kp: 36.87961918246046, kd: 1.0889512943253619}
      inter_leg: {kp: 28.050334783932794, kd: 0.2687312554008086}
      stance_knee: {kp: 39.580829323691475, kd: 1.2310074952246448}
      swing_knee: {kp: 2.6687515958826893, kd: 0.07050883652277874}
      stance_ankle: {kp: 34.44489164574213, kd: 0.45779437697472475}
      swing_ankle: {kp: 6.681111846114533, kd: 0.3986142240882723}
      hip_adduction: {kp: 15.619814084273017, kd: 1.0698589420798574}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1403516785303255, phi_a_st: 0.11557719738824886, dphi_b: -0.15349400773359678, dphi_k_st: 0.05916121158390988, dphi_k_sw: 0.10132199780168517, dphi_a_st: -0.029890886454019116, bias: -0.2438177868800581}
      inter_leg: {phi_t_st: 0.1449590286660624, phi_il: 0.048118515243852626, phi_k_st: 0.04232893506581254, phi_k_sw: -0.0872006042962859, phi_a_st: 0.029988083196660936, dphi_il: -0.27857296011939847, bias: 0.7155687687837297}
      stance_knee: {phi_k_st: -0.10222855652669409, dphi_k_st: 0.05086583697396152, bias: 0.10147852163065452}
      swing_knee: {phi_k_sw: 0.06029096416656004, dphi_k_sw: -0.05636447641399359, bias: -0.109362419377739}
      stance_ankle: {phi_b: -0.014731678582655222, phi_k_st: -0.07890018346294583, phi_a_st: 0.14957090716642726, phi_a_sw: 0.09506643605075972, dphi_t_st: 0.05855517602266083, dphi_il: 0.07400989541692238, dphi_k_st: -0.16140226562893803, dphi_a_st: 0.0071041110897897605, dphi_a_sw: 0.030023298763956416, bias: -0.3869629748860169}
      swing_ankle: {phi_a_sw: -0.04985114739742263, dphi_a_sw: 0.09631528324548992, bias: -0.018114665427321635}
      hip_adduction: {phi_a_st: 0.13797910284396564, dphi_a_st: 0.030276724851465535, phi_roll: -0.0059914453844372014, phi_yaw: -0.09300078887992534, phi_add: 0.08534027798158032, dphi_roll: 0.3039238824321618, dphi_yaw: 0.06310860190239224, dphi_add: 0.04967795331397246, bias: 0.17576196586003165}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931303603292345, inter_leg: 1.159938891422419, stance_knee: 1.0378064381656633, swing_knee: 1.0253202726923918, stance_ankle: 1.0362940517524124, swing_ankle: 0.9789303163494744, hip_adduction: 1.0095638365571264}
    pd_gains:
      upper_body: {kp: 36.825718032803934, kd: 1.07825428119188}
      inter_leg: {kp: 28.04393346471722, kd: 0.25138327766211344}
      stance_knee: {kp: 39.58514772164967, kd: 1.2450713340210784}
      swing_knee: {kp: 2.621085299541294, kd: 0.041906223671490765}
      stance_ankle: {kp: 34.42939375461236, kd: 0.4367717967507786}
      swing_ankle: {kp: 6.656926316327154, kd: 0.3944047073246798}
      hip_adduction: {kp: 15.570078736003657, kd: 1.1342508150717319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14022806340180402, phi_a_st: 0.05319536221468414, dphi_b: -0.1580812999129177, dphi_k_st: 0.08724790223638572, dphi_k_sw: 0.10347137239304002, dphi_a_st: -0.0528865011930333, bias: -0.23877289950225802}
      inter_leg: {phi_t_st: 0.14193603138663582, phi_il: 0.06817935441761676, phi_k_st: 0.027420933565021247, phi_k_sw: -0.08564604060808724, phi_a_st: 0.03941070586077394, dphi_il: -0.29890595122883507, bias: 0.7176806747989051}
      stance_knee: {phi_k_st: -0.09092223368003127, dphi_k_st: 0.056601046591250585, bias: 0.09652626074847404}
      swing_knee: {phi_k_sw: 0.048598880727577884, dphi_k_sw: -0.05393502924984637, bias: -0.10555270160603238}
      stance_ankle: {phi_b: -0.015060700652442263, phi_k_st: -0.07305908030912912, phi_a_st: 0.16201965780265723, phi_a_sw: 0.08683190086978292, dphi_t_st: 0.02066797102157384, dphi_il: 0.05801359638083378, dphi_k_st: -0.16491677407696165, dphi_a_st: 0.004687970678261556, dphi_a_sw: 0.04363512851973092, bias: -0.4056019030497542}
      swing_ankle: {phi_a_sw: -0.04797206717241956, dphi_a_sw: 0.10208098910164243, bias: -0.05277715383117189}
      hip_adduction: {phi_a_st: 0.11745772894426061, dphi_a_st: 0.021673931273617, phi_roll: -0.036785732827061886, phi_yaw: -0.08007240683728989, phi_add: 0.08889433653477384, dphi_roll: 0.3247617747329436, dphi_yaw: 0.05294731924251221, dphi_add: 0.06965744453090686, bias: 0.20684032993950327}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9602605953167531, inter_leg: 1.108624798888204, stance_knee: 1.0304188650384498, swing_knee: 1.0546615068792924, stance_ankle: 0.9998660432366907, swing_ankle: 0.9946432195066592, hip_adduction: 0.9705006608840278}
    pd_gains:
      upper_body: {kp: 36.83227106520307, kd: 1.0942980719773627}
      inter_leg: {kp: 28.06753707475489, kd: 0.25199790341357264}
      stance_knee: {kp: 39.57861467032159, kd: 1.2308985014645357}
      swing_knee: {kp: 2.6677274561875692, kd: 0.06130453523096918}
      stance_ankle: {kp: 34.43872971121627, kd: 0.4363503965508872}
      swing_ankle: {kp: 6.683485519552865, kd: 0.4064756585846667}
      hip_adduction: {kp: 15.62349763802579, kd: 1.1159306057588738}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13535409917241384, phi_a_st: 0.04953534463538739, dphi_b: -0.14188057327689743, dphi_k_st: 0.10552484052435662, dphi_k_sw: 0.1400467051875567, dphi_a_st: -0.047917422191473796, bias: -0.2455981037121995}
      inter_leg: {phi_t_st: 0.16757518651377618, phi_il: 0.062470762419215786, phi_k_st: 0.048605886032131916, phi_k_sw: -0.07389837621151701, phi_a_st: 0.04589657142861247, dphi_il: -0.29461106682056987, bias: 0.712725218437091}
      stance_knee: {phi_k_st: -0.1202324386080224, dphi_k_st: 0.031410990193500035, bias: 0.11271803701272126}
      swing_knee: {phi_k_sw: 0.04981365356641411, dphi_k_sw: -0.05553532967800914, bias: -0.10681879099128357}
      stance_ankle: {phi_b: 0.0020524020029534153, phi_k_st: -0.06967173431751843, phi_a_st: 0.17140948857226448, phi_a_sw: 0.11086657859620051, dphi_t_st: 0.024462187920600016, dphi_il: 0.056099850730232756, dphi_k_st: -0.14225022786043562, dphi_a_st: 0.020447346673371815, dphi_a_sw: 0.04436179529894378, bias: -0.39599915530092017}
      swing_ankle: {phi_a_sw: -0.04541588436847868, dphi_a_sw: 0.1006084590044739, bias: -0.05297919137334176}
      hip_adduction: {phi_a_st: 0.12549896033372504, dphi_a_st: 0.003315237820203849, phi_roll: -0.016929173290419677, phi_yaw: -0.09726727652281672, phi_add: 0.073095230760198, dphi_roll: 0.30878415416447635, dphi_yaw: 0.05706360605371833, dphi_add: 0.07974271044141862, bias: 0.18047342896246835}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9576190023125634, inter_leg: 1.1019181883463516, stance_knee: 1.0237784146920537, swing_knee: 1.0567504137721573, stance_ankle: 0.9934097776272712, swing_ankle: 0.99324149108233, hip_adduction: 0.968680942505441}
    pd_gains:
      upper_body: {kp: 36.836865391818094, kd: 1.08643868327693}
      inter_leg: {kp: 28.073172319980703, kd: 0.2531411007750398}
      stance_knee: {kp: 39.58022540599013, kd: 1.2237793571453686}
      swing_knee: {kp: 2.6679810231514476, kd: 0.061221107044870784}
      stance_ankle: {kp: 34.44275225708466, kd: 0.43366106374251934}
      swing_ankle: {kp: 6.692648640319594, kd: 0.40844939732368163}
      hip_adduction: {kp: 15.632607199584644, kd: 1.1142034811430293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13981643328182553, phi_a_st: 0.04718723289217541, dphi_b: -0.1517652137870811, dphi_k_st: 0.10198527883248498, dphi_k_sw: 0.13817529349687438, dphi_a_st: -0.052389525440729764, bias: -0.24822324303772586}
      inter_leg: {phi_t_st: 0.162744653095204, phi_il: 0.06674806173859892, phi_k_st: 0.04360675898913288, phi_k_sw: -0.0816799960314628, phi_a_st: 0.04430427559265685, dphi_il: -0.2797531224326976, bias: 0.7152806437613253}
      stance_knee: {phi_k_st: -0.1149130810012961, dphi_k_st: 0.028881114918166747, bias: 0.12565121262558146}
      swing_knee: {phi_k_sw: 0.052023672900855085, dphi_k_sw: -0.05616317159162386, bias: -0.10011233827821651}
      stance_ankle: {phi_b: 0.003219040465858352, phi_k_st: -0.060098899311144684, phi_a_st: 0.16914331419112305, phi_a_sw: 0.11515896260350972, dphi_t_st: 0.01904996789816757, dphi_il: 0.05539188956957184, dphi_k_st: -0.14362151394567074, dphi_a_st: 0.01867603300954113, dphi_a_sw: 0.04394292744328649, bias: -0.4000795780901828}
      swing_ankle: {phi_a_sw: -0.04654255177310849, dphi_a_sw: 0.11143901536943443, bias: -0.04912976231110402}
      hip_adduction: {phi_a_st: 0.12794441067420864, dphi_a_st: 0.00821551571764649, phi_roll: -0.021479886092178414, phi_yaw: -0.0895623402544809, phi_add: 0.07263864130735641, dphi_roll: 0.31259934302603093, dphi_yaw: 0.05766765615629741, dphi_add: 0.07743442311908626, bias: 0.178989222044852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9327159684560208, inter_leg: 1.1123660572683778, stance_knee: 1.0442896517829803, swing_knee: 1.0488190376317212, stance_ankle: 1.0185930238071097, swing_ankle: 0.9730219464070541, hip_adduction: 1.0218243773353426}
    pd_gains:
      upper_body: {kp: 36.86244660756498, kd: 1.0886307486687505}
      inter_leg: {kp: 28.06478137332922, kd: 0.24639196347817582}
      stance_knee: {kp: 39.60234505905802, kd: 1.239982346864375}
      swing_knee: {kp: 2.656316702529263, kd: 0.04108040247296686}
      stance_ankle: {kp: 34.47929900267487, kd: 0.43153829677779826}
      swing_ankle: {kp: 6.642375549552708, kd: 0.42347737127080526}
      hip_adduction: {kp: 15.613023915331842, kd: 1.136151406295072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13836918236612045, phi_a_st: 0.07557243199795545, dphi_b: -0.17052690178933788, dphi_k_st: 0.084908134123766, dphi_k_sw: 0.1216085350750157, dphi_a_st: -0.03988714079499655, bias: -0.24318520329184765}
      inter_leg: {phi_t_st: 0.18949991036318958, phi_il: 0.04878008620065604, phi_k_st: 0.04439719513007338, phi_k_sw: -0.06797198023914142, phi_a_st: 0.017518674334643897, dphi_il: -0.2994490347378084, bias: 0.7213626597682579}
      stance_knee: {phi_k_st: -0.094287721639273, dphi_k_st: 0.024141101991415427, bias: 0.10017922726770623}
      swing_knee: {phi_k_sw: 0.08245421759461061, dphi_k_sw: -0.027300622214589985, bias: -0.08317821987560242}
      stance_ankle: {phi_b: -0.014967755345032804, phi_k_st: -0.04158376636933514, phi_a_st: 0.18306674373613166, phi_a_sw: 0.10409334627315882, dphi_t_st: 0.053788236517435646, dphi_il: 0.04650997867246379, dphi_k_st: -0.16632902756253795, dphi_a_st: 0.015330292480935336, dphi_a_sw: 0.04043037232180603, bias: -0.3946189933016887}
      swing_ankle: {phi_a_sw: -0.06568579777259373, dphi_a_sw: 0.09180925184535553, bias: -0.016482150826890293}
      hip_adduction: {phi_a_st: 0.13021392933591855, dphi_a_st: 0.0009309618674029413, phi_roll: -0.021435491448652318, phi_yaw: -0.08259443976985606, phi_add: 0.10371238198156411, dphi_roll: 0.29805869096767645, dphi_yaw: 0.06542080084585684, dphi_add: 0.035760525788849806, bias: 0.18319140040113815}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205473070764231, inter_leg: 1.1353004840372924, stance_knee: 1.05597735300459, swing_knee: 1.049198768818881, stance_ankle: 0.9950117372019078, swing_ankle: 0.9996951784501844, hip_adduction: 0.9737089017125912}
    pd_gains:
      upper_body: {kp: 36.835321021599505, kd: 1.082982013182069}
      inter_leg: {kp: 28.059143743253287, kd: 0.2436021489699375}
      stance_knee: {kp: 39.57415013289278, kd: 1.2594858354357916}
      swing_knee: {kp: 2.6139675207290316, kd: 0.04933839508112924}
      stance_ankle: {kp: 34.47585533911296, kd: 0.4398649859692274}
      swing_ankle: {kp: 6.649006691597775, kd: 0.39392268110673606}
      hip_adduction: {kp: 15.584500641382986, kd: 1.1359782715665072}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12985041467205705, phi_a_st: 0.07157893132874443, dphi_b: -0.14455796579533817, dphi_k_st: 0.0446627646376628, dphi_k_sw: 0.12690033922180896, dphi_a_st: -0.053853517471987515, bias: -0.25246140114340687}
      inter_leg: {phi_t_st: 0.16750911272303795, phi_il: 0.07143282615229028, phi_k_st: 0.05948046369349605, phi_k_sw: -0.07047279759205001, phi_a_st: 0.053939329824864934, dphi_il: -0.2876118429860262, bias: 0.7028389856644202}
      stance_knee: {phi_k_st: -0.10012816618166613, dphi_k_st: 0.03292147860287388, bias: 0.1091249864410233}
      swing_knee: {phi_k_sw: 0.04788919033276098, dphi_k_sw: -0.037444406261384976, bias: -0.09286606301689221}
      stance_ankle: {phi_b: -0.006883631200004978, phi_k_st: -0.038395330397405544, phi_a_st: 0.16796880290228738, phi_a_sw: 0.10837169518059254, dphi_t_st: 0.04371903791565407, dphi_il: 0.060667943985346605, dphi_k_st: -0.1646357576431921, dphi_a_st: 0.0034240217442822003, dphi_a_sw: 0.04350623370258054, bias: -0.403373162809927}
      swing_ankle: {phi_a_sw: -0.043566020507666565, dphi_a_sw: 0.10766369481499599, bias: -0.017325332069080743}
      hip_adduction: {phi_a_st: 0.12698245984116227, dphi_a_st: 0.01441763317907651, phi_roll: -0.01624933486147355, phi_yaw: -0.08056285855497951, phi_add: 0.10319344978632869, dphi_roll: 0.30494447966386584, dphi_yaw: 0.06465607312273011, dphi_add: 0.03144278651310685, bias: 0.17874379180748934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92426893521645, inter_leg: 1.107458017144781, stance_knee: 1.0329333467522097, swing_knee: 1.0486715390151689, stance_ankle: 1.0170273211108836, swing_ankle: 0.9992003867587168, hip_adduction: 0.9641853151149969}
    pd_gains:
      upper_body: {kp: 36.83050559507555, kd: 1.0879249628256764}
      inter_leg: {kp: 28.043334533724437, kd: 0.2554363501825059}
      stance_knee: {kp: 39.57960372661506, kd: 1.2654873666845186}
      swing_knee: {kp: 2.6623525855506753, kd: 0.047231927249422524}
      stance_ankle: {kp: 34.479912329095946, kd: 0.4479074596903201}
      swing_ankle: {kp: 6.6721781874658275, kd: 0.4031501827138542}
      hip_adduction: {kp: 15.624557695952783, kd: 1.1357284350512484}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12441432049919589, phi_a_st: 0.04882314466891549, dphi_b: -0.15890599422106622, dphi_k_st: 0.08624988957857099, dphi_k_sw: 0.12053058077903152, dphi_a_st: -0.04178030612487218, bias: -0.25891586638926833}
      inter_leg: {phi_t_st: 0.17589719150442495, phi_il: 0.04246006757352661, phi_k_st: 0.04454120950273369, phi_k_sw: -0.07404629078738179, phi_a_st: 0.004087346026384478, dphi_il: -0.2952231763202341, bias: 0.7233844520823542}
      stance_knee: {phi_k_st: -0.1107756840777852, dphi_k_st: 0.03649308855961093, bias: 0.10773037226957677}
      swing_knee: {phi_k_sw: 0.050573800633332625, dphi_k_sw: -0.05262638266271393, bias: -0.09834870191700636}
      stance_ankle: {phi_b: -0.003798570627598339, phi_k_st: -0.057526599670667984, phi_a_st: 0.17396172645494679, phi_a_sw: 0.09934547491368455, dphi_t_st: 0.041018142157286636, dphi_il: 0.05531656130645699, dphi_k_st: -0.19352657145520755, dphi_a_st: 0.0052357033021279194, dphi_a_sw: 0.04625322305483731, bias: -0.4039129360137793}
      swing_ankle: {phi_a_sw: -0.04470884130558201, dphi_a_sw: 0.11421765365586461, bias: -0.04867292593927361}
      hip_adduction: {phi_a_st: 0.10558364420625896, dphi_a_st: 0.013294535489404206, phi_roll: -0.025081612678248787, phi_yaw: -0.08699717370432711, phi_add: 0.08177968840155725, dphi_roll: 0.29453921426647905, dphi_yaw: 0.041436169113536425, dphi_add: 0.07818776334160639, bias: 0.17720885558440183}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9283243391010823, inter_leg: 1.1521555013240337, stance_knee: 1.0460648504072807, swing_knee: 1.0529291432761179, stance_ankle: 1.0117550780768603, swing_ankle: 0.9719683613121332, hip_adduction: 0.9894901970578978}
    pd_gains:
      upper_body: {kp: 36.861173564699165, kd: 1.099513237459947}
      inter_leg: {kp: 28.04416444991109, kd: 0.2583039955399175}
      stance_knee: {kp: 39.60346355495388, kd: 1.2409248822815941}
      swing_knee: {kp: 2.641718480597719, kd: 0.050475575970382804}
      stance_ankle: {kp: 34.45186588636005, kd: 0.45374612112610213}
      swing_ankle: {kp: 6.637590710628354, kd: 0.4070970767488873}
      hip_adduction: {kp: 15.613805745441207, kd: 1.1418695172417097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14856133836339735, phi_a_st: 0.08188360984461575, dphi_b: -0.15101280850866683, dphi_k_st: 0.05260019420065413, dphi_k_sw: 0.12666955656620782, dphi_a_st: -0.026163170422240728, bias: -0.2363389766080939}
      inter_leg: {phi_t_st: 0.19949340973321594, phi_il: 0.05435413588557963, phi_k_st: 0.08181313393514894, phi_k_sw: -0.07616003249880475, phi_a_st: 0.066431978233492, dphi_il: -0.2909231569393746, bias: 0.7142211386236853}
      stance_knee: {phi_k_st: -0.08786319026668411, dphi_k_st: 0.03461763911695037, bias: 0.10557989499312319}
      swing_knee: {phi_k_sw: 0.07151180931205439, dphi_k_sw: -0.016982452326561804, bias: -0.11116346872179152}
      stance_ankle: {phi_b: -0.02537473613579933, phi_k_st: -0.061160235902031186, phi_a_st: 0.20243643494363903, phi_a_sw: 0.11434915810171951, dphi_t_st: 0.04315587129557104, dphi_il: 0.04652752028341854, dphi_k_st: -0.15852034616253297, dphi_a_st: 0.015451037969543939, dphi_a_sw: 0.03275679531644161, bias: -0.39888281708540063}
      swing_ankle: {phi_a_sw: -0.059508658724637266, dphi_a_sw: 0.08228047918405898, bias: -0.025453697154651348}
      hip_adduction: {phi_a_st: 0.13255865264054126, dphi_a_st: -0.014720893930859562, phi_roll: -0.01580845626953927, phi_yaw: -0.09935783054892273, phi_add: 0.0993142198729292, dphi_roll: 0.2974043701434484, dphi_yaw: 0.06218115043820163, dphi_add: 0.03055095762271848, bias: 0.17790270499364133}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205521286297155, inter_leg: 1.151067387086745, stance_knee: 1.0450981383254667, swing_knee: 1.047401258236444, stance_ankle: 1.0116071130889124, swing_ankle: 0.9631292342050891, hip_adduction: 0.9877149742698395}
    pd_gains:
      upper_body: {kp: 36.85765404037666, kd: 1.1037519756882292}
      inter_leg: {kp: 28.040948762500605, kd: 0.25468221200691155}
      stance_knee: {kp: 39.6090621670359, kd: 1.231372316080862}
      swing_knee: {kp: 2.6456208992617167, kd: 0.05205524129963102}
      stance_ankle: {kp: 34.45425006175146, kd: 0.4544398841816425}
      swing_ankle: {kp: 6.638438554884529, kd: 0.40562585000662366}
      hip_adduction: {kp: 15.619497443980324, kd: 1.1389266935813707}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14595791075837555, phi_a_st: 0.07634894101369674, dphi_b: -0.14940857639939062, dphi_k_st: 0.05665224872781705, dphi_k_sw: 0.1328361433913415, dphi_a_st: -0.020802493979547775, bias: -0.24086739052144723}
      inter_leg: {phi_t_st: 0.2077649272077634, phi_il: 0.04615733725551484, phi_k_st: 0.08466396743128221, phi_k_sw: -0.0798326889785914, phi_a_st: 0.06451041946140637, dphi_il: -0.301449799729299, bias: 0.7163694577281005}
      stance_knee: {phi_k_st: -0.0921134222417889, dphi_k_st: 0.02729395416200777, bias: 0.11126964039218418}
      swing_knee: {phi_k_sw: 0.06995266816528996, dphi_k_sw: -0.025446161637419185, bias: -0.11122741856229759}
      stance_ankle: {phi_b: -0.02333071268259389, phi_k_st: -0.06268305797800426, phi_a_st: 0.19166494357709524, phi_a_sw: 0.112064796537192, dphi_t_st: 0.03975702955287327, dphi_il: 0.0499978766826481, dphi_k_st: -0.15951005324524092, dphi_a_st: 0.012753264087940752, dphi_a_sw: 0.029166142352974392, bias: -0.40885711037903877}
      swing_ankle: {phi_a_sw: -0.06550151291832826, dphi_a_sw: 0.08137705732167884, bias: -0.03309791529962918}
      hip_adduction: {phi_a_st: 0.12638007271462393, dphi_a_st: -0.01024139959303513, phi_roll: -0.021462036935226702, phi_yaw: -0.0942438066032922, phi_add: 0.0979461960838833, dphi_roll: 0.29661613485509003, dphi_yaw: 0.06216588945258648, dphi_add: 0.03817043159084363, bias: 0.17799441531168925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238926072645901, inter_leg: 1.1002679136365667, stance_knee: 1.0542224445228254, swing_knee: 1.0444960627181983, stance_ankle: 1.0101653749992874, swing_ankle: 0.9846772787768338, hip_adduction: 0.9606130093689211}
    pd_gains:
      upper_body: {kp: 36.84089505510545, kd: 1.0847423554662585}
      inter_leg: {kp: 28.044355178091973, kd: 0.24462668062564263}
      stance_knee: {kp: 39.614716458101164, kd: 1.249516089826081}
      swing_knee: {kp: 2.6214041212655768, kd: 0.03598697658973033}
      stance_ankle: {kp: 34.44168366331983, kd: 0.44088204168538514}
      swing_ankle: {kp: 6.6547434143714534, kd: 0.4232213983073343}
      hip_adduction: {kp: 15.62455777333292, kd: 1.1315541214236506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12323248628693063, phi_a_st: 0.0794549145758283, dphi_b: -0.17315267577851692, dphi_k_st: 0.0750284216033929, dphi_k_sw: 0.11033680649877337, dphi_a_st: -0.04891302702571583, bias: -0.23881158263616548}
      inter_leg: {phi_t_st: 0.16012429741907172, phi_il: 0.0445062943545351, phi_k_st: 0.044601304869610156, phi_k_sw: -0.060856089743626635, phi_a_st: 0.06794132675624658, dphi_il: -0.2833711633969655, bias: 0.7224699554130957}
      stance_knee: {phi_k_st: -0.13315519863253145, dphi_k_st: 0.018682375019557797, bias: 0.11469144125100045}
      swing_knee: {phi_k_sw: 0.0769820353980624, dphi_k_sw: -0.0374568558951123, bias: -0.11203341109960198}
      stance_ankle: {phi_b: -0.012305867445825623, phi_k_st: -0.051879284080321206, phi_a_st: 0.17950333391365392, phi_a_sw: 0.10308763611349722, dphi_t_st: 0.048817989931166005, dphi_il: 0.05308305292857486, dphi_k_st: -0.1654942951501086, dphi_a_st: 0.02474977586219476, dphi_a_sw: 0.04603149866033916, bias: -0.38633503147198445}
      swing_ankle: {phi_a_sw: -0.07572565950226971, dphi_a_sw: 0.09108598158527784, bias: -0.048662436790177385}
      hip_adduction: {phi_a_st: 0.12090581433702784, dphi_a_st: -0.0017548090872243779, phi_roll: -0.04490287758018011, phi_yaw: -0.0787308081971703, phi_add: 0.08570842048946675, dphi_roll: 0.2975192011392729, dphi_yaw: 0.0515379545114848, dphi_add: 0.05225006068980733, bias: 0.1810776361918784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204045416640317, inter_leg: 1.1265010370392552, stance_knee: 1.063238888993857, swing_knee: 1.0557346083843113, stance_ankle: 1.0283877778611503, swing_ankle: 0.9880263068787166, hip_adduction: 0.9954679474665167}
    pd_gains:
      upper_body: {kp: 36.843517920043475, kd: 1.0892801263000365}
      inter_leg: {kp: 28.055759599488237, kd: 0.27073773657919803}
      stance_knee: {kp: 39.57099885857251, kd: 1.3250036470432358}
      swing_knee: {kp: 2.619481445629347, kd: 0.05817870377734348}
      stance_ankle: {kp: 34.44580449600265, kd: 0.45182645274006256}
      swing_ankle: {kp: 6.670769613964885, kd: 0.4211679781380486}
      hip_adduction: {kp: 15.614243132161127, kd: 1.107689028941927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1549350091435709, phi_a_st: 0.069836805325549, dphi_b: -0.15273816231801088, dphi_k_st: 0.09749763175589947, dphi_k_sw: 0.11608957731815718, dphi_a_st: -0.057357819832650495, bias: -0.23294718800544356}
      inter_leg: {phi_t_st: 0.18398679367141157, phi_il: 0.026705101548768446, phi_k_st: 0.03728994347979677, phi_k_sw: -0.07077690535965778, phi_a_st: 0.039247689255334096, dphi_il: -0.34409208441866557, bias: 0.7388286464720975}
      stance_knee: {phi_k_st: -0.10837199256809689, dphi_k_st: 0.031856254519785555, bias: 0.108685493809945}
      swing_knee: {phi_k_sw: 0.03649741067814893, dphi_k_sw: -0.0759713868892474, bias: -0.11656177241996227}
      stance_ankle: {phi_b: -0.013957850995046052, phi_k_st: -0.0790262893767073, phi_a_st: 0.21410673489572674, phi_a_sw: 0.10913725004709268, dphi_t_st: 0.04702141748131792, dphi_il: 0.055514039552479515, dphi_k_st: -0.16294141905042805, dphi_a_st: 0.009176361331146955, dphi_a_sw: 0.038349296967637295, bias: -0.39790125268220883}
      swing_ankle: {phi_a_sw: -0.06382957732934696, dphi_a_sw: 0.09408822339710873, bias: -0.053351169111708376}
      hip_adduction: {phi_a_st: 0.11258089414698434, dphi_a_st: 0.12800593617791856, phi_roll: -0.03695392105523779, phi_yaw: -0.06433237984037052, phi_add: 0.07989898158635773, dphi_roll: 0.31534641911182026, dphi_yaw: 0.03509426268292531, dphi_add: 0.034127613991830584, bias: 0.17734789330342535}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9151977036739453, inter_leg: 1.1476053175523722, stance_knee: 1.0381748130915056, swing_knee: 1.055272823239132, stance_ankle: 1.013168930344983, swing_ankle: 0.9629774930021266, hip_adduction: 0.9899103119465302}
    pd_gains:
      upper_body: {kp: 36.863341874653926, kd: 1.090680541429157}
      inter_leg: {kp: 28.036288273450083, kd: 0.2709339335900855}
      stance_knee: {kp: 39.61430177968497, kd: 1.2276108161693529}
      swing_knee: {kp: 2.6270682651713173, kd: 0.0550985465957711}
      stance_ankle: {kp: 34.45587953189552, kd: 0.4441853829876078}
      swing_ankle: {kp: 6.640599109504477, kd: 0.4032989792553294}
      hip_adduction: {kp: 15.6299208422433, kd: 1.1367853428623433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1319772317115298, phi_a_st: 0.07464191349033145, dphi_b: -0.16545929674636314, dphi_k_st: 0.05832202479348945, dphi_k_sw: 0.12875041293269318, dphi_a_st: -0.018003691142574524, bias: -0.23567846212842603}
      inter_leg: {phi_t_st: 0.20186759356254036, phi_il: 0.03217275154518357, phi_k_st: 0.08002561395234907, phi_k_sw: -0.08376691621447788, phi_a_st: 0.053097409208566676, dphi_il: -0.316308140150675, bias: 0.725342804493474}
      stance_knee: {phi_k_st: -0.0886696102217802, dphi_k_st: 0.027240563967997927, bias: 0.09727860058521182}
      swing_knee: {phi_k_sw: 0.06850204415985754, dphi_k_sw: -0.021610271007241735, bias: -0.10863751725860134}
      stance_ankle: {phi_b: -0.026094720922382617, phi_k_st: -0.04928922292831933, phi_a_st: 0.2019096621109642, phi_a_sw: 0.11145729544398461, dphi_t_st: 0.042574287676521744, dphi_il: 0.05907875531082318, dphi_k_st: -0.15943316184051362, dphi_a_st: 0.006876626628045699, dphi_a_sw: 0.03144864467269631, bias: -0.4125125476507911}
      swing_ankle: {phi_a_sw: -0.06733599963422264, dphi_a_sw: 0.09627322625382531, bias: -0.037681836148456514}
      hip_adduction: {phi_a_st: 0.10274871627455998, dphi_a_st: -0.012851755467000594, phi_roll: -0.02368604267423068, phi_yaw: -0.09962562044987575, phi_add: 0.08952371155598003, dphi_roll: 0.3014390874573913, dphi_yaw: 0.06611830311922079, dphi_add: 0.04226704705030504, bias: 0.1885216499315756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9051834036760895, inter_leg: 1.1088060031572136, stance_knee: 1.0442661376653026, swing_knee: 1.0499070504683694, stance_ankle: 1.016286142214244, swing_ankle: 0.9774909703644475, hip_adduction: 0.9961424186081389}
    pd_gains:
      upper_body: {kp: 36.87040644462377, kd: 1.0888617748968268}
      inter_leg: {kp: 28.03191931543588, kd: 0.26561263449115563}
      stance_knee: {kp: 39.61960758007632, kd: 1.2569892299202057}
      swing_knee: {kp: 2.6199934620480474, kd: 0.04143998437233087}
      stance_ankle: {kp: 34.44669269312344, kd: 0.44262139117196486}
      swing_ankle: {kp: 6.640517544261534, kd: 0.4041186969762271}
      hip_adduction: {kp: 15.618319114621439, kd: 1.1323838907480894}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12455258113304339, phi_a_st: 0.08416974445005218, dphi_b: -0.1502924867345991, dphi_k_st: 0.05592760950793218, dphi_k_sw: 0.11616903955559481, dphi_a_st: -0.02847915481351637, bias: -0.24542027218066365}
      inter_leg: {phi_t_st: 0.206318849977657, phi_il: 0.03917266477392385, phi_k_st: 0.07492694101529658, phi_k_sw: -0.08207947621878064, phi_a_st: 0.07372176540448261, dphi_il: -0.31104835406590714, bias: 0.7323991378401796}
      stance_knee: {phi_k_st: -0.13567896649960223, dphi_k_st: 0.015869311140051502, bias: 0.10773997396317943}
      swing_knee: {phi_k_sw: 0.0806057298720196, dphi_k_sw: -0.02946258889490902, bias: -0.10217385065790925}
      stance_ankle: {phi_b: -0.020070015936256028, phi_k_st: -0.059419768634165177, phi_a_st: 0.19472911561436246, phi_a_sw: 0.1003579506069213, dphi_t_st: 0.038455485196743966, dphi_il: 0.050222385783200686, dphi_k_st: -0.16806433697718692, dphi_a_st: 0.027030528802014078, dphi_a_sw: 0.038847138908783246, bias: -0.41109340256077753}
      swing_ankle: {phi_a_sw: -0.06637694265994566, dphi_a_sw: 0.09385290657134697, bias: -0.04276513547408209}
      hip_adduction: {phi_a_st: 0.11276766429949633, dphi_a_st: -0.005555458576221835, phi_roll: -0.04815187090927688, phi_yaw: -0.0876392584825082, phi_add: 0.0856028597850595, dphi_roll: 0.2950068987425615, dphi_yaw: 0.0451392725430113, dphi_add: 0.061006478152469554, bias: 0.17740355070310862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9106797161888018, inter_leg: 1.1522415493904055, stance_knee: 1.0355581250191799, swing_knee: 1.05768105220199, stance_ankle: 1.0227841366480321, swing_ankle: 0.962819350169981, hip_adduction: 1.000873940006497}
    pd_gains:
      upper_body: {kp: 36.86706209324645, kd: 1.0902534206555534}
      inter_leg: {kp: 28.04779858437598, kd: 0.2679303709676858}
      stance_knee: {kp: 39.61267647328652, kd: 1.2393466510187503}
      swing_knee: {kp: 2.6346195591845323, kd: 0.04585971961537445}
      stance_ankle: {kp: 34.45197104048409, kd: 0.4416256665664809}
      swing_ankle: {kp: 6.641626222876864, kd: 0.4034132622619504}
      hip_adduction: {kp: 15.634937941902642, kd: 1.1414905340558978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13436404513657293, phi_a_st: 0.07173156794571865, dphi_b: -0.16605658082200786, dphi_k_st: 0.05454077901194694, dphi_k_sw: 0.12554951438605128, dphi_a_st: -0.02511138815057805, bias: -0.2424449961137518}
      inter_leg: {phi_t_st: 0.19994279650815308, phi_il: 0.032171834186394715, phi_k_st: 0.08621405502163372, phi_k_sw: -0.08619967378206697, phi_a_st: 0.04910362421512593, dphi_il: -0.3198100038916471, bias: 0.7223451259287683}
      stance_knee: {phi_k_st: -0.09421674284305986, dphi_k_st: 0.018859051413862567, bias: 0.09508807646964472}
      swing_knee: {phi_k_sw: 0.06988738575472378, dphi_k_sw: -0.024699228965898604, bias: -0.10822121286417344}
      stance_ankle: {phi_b: -0.02284546067661803, phi_k_st: -0.046168908428785724, phi_a_st: 0.1930203626723641, phi_a_sw: 0.11591075730159606, dphi_t_st: 0.04097105583092046, dphi_il: 0.06224487343276496, dphi_k_st: -0.15774194247163362, dphi_a_st: 0.003637513758459364, dphi_a_sw: 0.034475513118240264, bias: -0.42066770548217153}
      swing_ankle: {phi_a_sw: -0.06778383292229818, dphi_a_sw: 0.09792252132475072, bias: -0.030158858893725337}
      hip_adduction: {phi_a_st: 0.10618990836523588, dphi_a_st: -0.016456531446206183, phi_roll: -0.026216474091978633, phi_yaw: -0.09978068849518071, phi_add: 0.08993943901981234, dphi_roll: 0.2991102191270862, dphi_yaw: 0.05715016336772781, dphi_add: 0.050662768961879795, bias: 0.17733766719179747}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.910592382337283, inter_leg: 1.1526524323550171, stance_knee: 1.0403307971541687, swing_knee: 1.053812730760287, stance_ankle: 1.0089692137231423, swing_ankle: 0.9625270601204264, hip_adduction: 0.9888835651229708}
    pd_gains:
      upper_body: {kp: 36.861254750260215, kd: 1.0950960169930473}
      inter_leg: {kp: 28.035565596757824, kd: 0.2837764804228838}
      stance_knee: {kp: 39.6003474840857, kd: 1.2274546647054163}
      swing_knee: {kp: 2.6307070032937845, kd: 0.04480793329535162}
      stance_ankle: {kp: 34.42134756677579, kd: 0.4399353819416574}
      swing_ankle: {kp: 6.6724604671397225, kd: 0.4040692232814153}
      hip_adduction: {kp: 15.621727274285433, kd: 1.1175525339221375}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13914791634452606, phi_a_st: 0.06323502283065896, dphi_b: -0.15089177659150443, dphi_k_st: 0.06645013071695706, dphi_k_sw: 0.13134044449263718, dphi_a_st: -0.02038419631312626, bias: -0.24043383762155815}
      inter_leg: {phi_t_st: 0.21777415041272588, phi_il: 0.04114579160423813, phi_k_st: 0.08244435757015407, phi_k_sw: -0.06891002142235, phi_a_st: 0.045414593328760446, dphi_il: -0.2886490712467144, bias: 0.7074964070819155}
      stance_knee: {phi_k_st: -0.09552035729232917, dphi_k_st: 0.024239197656967564, bias: 0.09836938733007253}
      swing_knee: {phi_k_sw: 0.0989558186166176, dphi_k_sw: -0.027533871650015477, bias: -0.09248993998547854}
      stance_ankle: {phi_b: -0.019470639603648796, phi_k_st: -0.04632732481568034, phi_a_st: 0.1910294498875474, phi_a_sw: 0.12059829091185337, dphi_t_st: 0.043457602981584055, dphi_il: 0.059794463550305994, dphi_k_st: -0.1772335449974931, dphi_a_st: 0.002315199140403487, dphi_a_sw: 0.03800403488810833, bias: -0.4190862103305429}
      swing_ankle: {phi_a_sw: -0.0767480404087101, dphi_a_sw: 0.09737153265488253, bias: -0.031243682699882522}
      hip_adduction: {phi_a_st: 0.06045060970131408, dphi_a_st: -0.010773336113048768, phi_roll: -0.02641416825783359, phi_yaw: -0.09713314180887077, phi_add: 0.07883432408014594, dphi_roll: 0.28630160335324284, dphi_yaw: 0.06620619237700932, dphi_add: 0.03537443333732156, bias: 0.17964573972787368}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9164116965567909, inter_leg: 1.1333002572424191, stance_knee: 1.032428538386684, swing_knee: 1.0737146663097767, stance_ankle: 1.0422719347920086, swing_ankle: 0.9726662389295263, hip_adduction: 1.0008470347095613}
    pd_gains:
      upper_body: {kp: 36.86557129937928, kd: 1.0665683062187052}
      inter_leg: {kp: 28.038342371224697, kd: 0.2537780350405348}
      stance_knee: {kp: 39.5843093094154, kd: 1.2603484733455375}
      swing_knee: {kp: 2.6171114447099764, kd: 0.04753642405374628}
      stance_ankle: {kp: 34.41069067449682, kd: 0.455120992533124}
      swing_ankle: {kp: 6.628307829633217, kd: 0.3967507483993273}
      hip_adduction: {kp: 15.640459051386681, kd: 1.0789522234794104}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12100692530238755, phi_a_st: 0.08706309652971007, dphi_b: -0.14319650684635696, dphi_k_st: 0.12032955986187097, dphi_k_sw: 0.08772945220317564, dphi_a_st: -0.04363793416519912, bias: -0.23855200425077247}
      inter_leg: {phi_t_st: 0.1886087619971449, phi_il: 0.040458824109850106, phi_k_st: 0.03711012454982182, phi_k_sw: -0.0970993456983253, phi_a_st: -0.010214593872703851, dphi_il: -0.29027774520842325, bias: 0.7426402525646462}
      stance_knee: {phi_k_st: -0.08525585376840081, dphi_k_st: 0.053677187661165277, bias: 0.08956632533473244}
      swing_knee: {phi_k_sw: 0.09250383037016326, dphi_k_sw: -0.03799829317571297, bias: -0.11483992003794424}
      stance_ankle: {phi_b: 0.001741896522189792, phi_k_st: -0.04960363080463825, phi_a_st: 0.20595916383048304, phi_a_sw: 0.08928862808242764, dphi_t_st: 0.04825515814735862, dphi_il: 0.06726246772358162, dphi_k_st: -0.1797309173197586, dphi_a_st: -0.005663975714915125, dphi_a_sw: 0.04762542830999454, bias: -0.40259896875293255}
      swing_ankle: {phi_a_sw: -0.08109508330389625, dphi_a_sw: 0.09070905211580757, bias: -0.06431950216786012}
      hip_adduction: {phi_a_st: 0.11058574864382062, dphi_a_st: -0.010606969085600514, phi_roll: -0.03268828611252871, phi_yaw: -0.09810446432345778, phi_add: 0.08540374345225273, dphi_roll: 0.31599037203229663, dphi_yaw: 0.045407234894736026, dphi_add: 0.01797706171236898, bias: 0.16919006887709015}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9169046807007096, inter_leg: 1.1242273914984329, stance_knee: 1.0508594510161144, swing_knee: 1.0553248230835315, stance_ankle: 1.013552206247204, swing_ankle: 0.9767158000612609, hip_adduction: 0.9968405377258832}
    pd_gains:
      upper_body: {kp: 36.89980330359486, kd: 1.1035995202137827}
      inter_leg: {kp: 28.05065215130166, kd: 0.2932253559832706}
      stance_knee: {kp: 39.59372102573996, kd: 1.2329289672102677}
      swing_knee: {kp: 2.6515059166768524, kd: 0.04262256034718695}
      stance_ankle: {kp: 34.453364013630846, kd: 0.4744298797142639}
      swing_ankle: {kp: 6.682849419553219, kd: 0.40240591128860986}
      hip_adduction: {kp: 15.62359700049749, kd: 1.1408280907781205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14785803650633822, phi_a_st: 0.09167477964390101, dphi_b: -0.18009160153694417, dphi_k_st: 0.06732838614056724, dphi_k_sw: 0.05476129624488355, dphi_a_st: -0.05692911826397866, bias: -0.24803275624234286}
      inter_leg: {phi_t_st: 0.18602669758679435, phi_il: 0.07101293821750006, phi_k_st: 0.0758301953362347, phi_k_sw: -0.08275706315029793, phi_a_st: 0.06532773237970294, dphi_il: -0.31574856196118073, bias: 0.7030094644815317}
      stance_knee: {phi_k_st: -0.11468682919713374, dphi_k_st: 0.021252992238365437, bias: 0.10646097983342726}
      swing_knee: {phi_k_sw: 0.07298175390093391, dphi_k_sw: -0.02811744315411049, bias: -0.13408830676317476}
      stance_ankle: {phi_b: -0.028150815778024484, phi_k_st: -0.04149312170267536, phi_a_st: 0.20356174578690417, phi_a_sw: 0.10414332390103623, dphi_t_st: 0.026683042929009623, dphi_il: 0.03526285481568963, dphi_k_st: -0.14940588024296259, dphi_a_st: 0.02126592428388349, dphi_a_sw: 0.03257257799027647, bias: -0.4184353758574988}
      swing_ankle: {phi_a_sw: -0.04710389626684856, dphi_a_sw: 0.10172771901712774, bias: -0.04281316267845062}
      hip_adduction: {phi_a_st: 0.10824229602082296, dphi_a_st: -0.009015010492044742, phi_roll: -0.023555671826574153, phi_yaw: -0.07295556779030493, phi_add: 0.10621868661496202, dphi_roll: 0.31718803924615585, dphi_yaw: 0.08482912263241223, dphi_add: 0.08044188852228272, bias: 0.1562103432990358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9438806165748326, inter_leg: 1.088948686322434, stance_knee: 1.0537484630650036, swing_knee: 1.0374027727211437, stance_ankle: 1.011065584551834, swing_ankle: 0.9883446550044084, hip_adduction: 0.979165075845135}
    pd_gains:
      upper_body: {kp: 36.85753575969692, kd: 1.0967770567916755}
      inter_leg: {kp: 28.025042582442683, kd: 0.2840713916769608}
      stance_knee: {kp: 39.63399898547767, kd: 1.2454675809070013}
      swing_knee: {kp: 2.635826254607065, kd: 0.03651024006432837}
      stance_ankle: {kp: 34.42170539720258, kd: 0.42349027307125287}
      swing_ankle: {kp: 6.63492606013466, kd: 0.4210137509484659}
      hip_adduction: {kp: 15.62116066068856, kd: 1.1336810789870762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14045946634580134, phi_a_st: 0.0832592943792287, dphi_b: -0.15783505412710064, dphi_k_st: 0.08988146116660559, dphi_k_sw: 0.09077694911304528, dphi_a_st: -0.02864538571057167, bias: -0.24229043102145353}
      inter_leg: {phi_t_st: 0.16422789063782647, phi_il: 0.04905459072608461, phi_k_st: 0.08071970866736014, phi_k_sw: -0.08003258027220755, phi_a_st: 0.029813198005904505, dphi_il: -0.30267510831524924, bias: 0.700704277233884}
      stance_knee: {phi_k_st: -0.0924100192326246, dphi_k_st: 0.010993750864737393, bias: 0.0904763757237386}
      swing_knee: {phi_k_sw: 0.08645950487940329, dphi_k_sw: -0.029059106249591907, bias: -0.08562739961258993}
      stance_ankle: {phi_b: -0.025508031898587046, phi_k_st: -0.031691135595724604, phi_a_st: 0.2155098618109297, phi_a_sw: 0.10413334899270622, dphi_t_st: 0.03368151337822055, dphi_il: 0.04189408029957976, dphi_k_st: -0.17316171669394975, dphi_a_st: 0.0003456173519748671, dphi_a_sw: 0.050996741176320984, bias: -0.4377133312286958}
      swing_ankle: {phi_a_sw: -0.09168981770136807, dphi_a_sw: 0.07954659219965332, bias: -0.027268307920362455}
      hip_adduction: {phi_a_st: 0.06165026906592457, dphi_a_st: -0.008350684441486166, phi_roll: -0.01112059715050896, phi_yaw: -0.08290755284213597, phi_add: 0.06602282096485204, dphi_roll: 0.2972398401380732, dphi_yaw: 0.058225004132137624, dphi_add: 0.03802901305959922, bias: 0.18148076781203618}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9252437824883168, inter_leg: 1.1416426932389847, stance_knee: 1.0444879009295847, swing_knee: 1.0402086305489648, stance_ankle: 1.009937079845167, swing_ankle: 0.9880401826652058, hip_adduction: 0.9609559992435526}
    pd_gains:
      upper_body: {kp: 36.898884842412905, kd: 1.1059562265588518}
      inter_leg: {kp: 28.0372317607453, kd: 0.2940744553686898}
      stance_knee: {kp: 39.59166620935156, kd: 1.2108247453579588}
      swing_knee: {kp: 2.622905998302263, kd: 0.054836918334677444}
      stance_ankle: {kp: 34.46354623405322, kd: 0.46367388143354427}
      swing_ankle: {kp: 6.624603012150205, kd: 0.417724361621893}
      hip_adduction: {kp: 15.625908675209113, kd: 1.1532060172841276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15050183325579244, phi_a_st: 0.08990637489805872, dphi_b: -0.14643620840083502, dphi_k_st: 0.09333867597581741, dphi_k_sw: 0.09229607025027593, dphi_a_st: -0.052782008945266454, bias: -0.20745227994310364}
      inter_leg: {phi_t_st: 0.19839835720994747, phi_il: 0.014915874187448143, phi_k_st: 0.05956909500314186, phi_k_sw: -0.07419539170539977, phi_a_st: 0.07913174967225661, dphi_il: -0.3036684277395285, bias: 0.7273102469756126}
      stance_knee: {phi_k_st: -0.08972513872272833, dphi_k_st: 0.028544998406272937, bias: 0.08528721691848284}
      swing_knee: {phi_k_sw: 0.10400445909090661, dphi_k_sw: -0.04006863553506457, bias: -0.09082862310667933}
      stance_ankle: {phi_b: -0.016478394631150327, phi_k_st: -0.03369749703747484, phi_a_st: 0.20490870071087078, phi_a_sw: 0.11260526453533869, dphi_t_st: 0.0354989492938542, dphi_il: 0.06015046337077833, dphi_k_st: -0.14527022303920561, dphi_a_st: 0.01996991622495499, dphi_a_sw: 0.04319207634435356, bias: -0.4234360611265754}
      swing_ankle: {phi_a_sw: -0.07580121250926208, dphi_a_sw: 0.1203982142571109, bias: -0.026908106045901315}
      hip_adduction: {phi_a_st: 0.06948987237520976, dphi_a_st: -0.0007607950817391145, phi_roll: -0.031158759559892973, phi_yaw: -0.0938329585654261, phi_add: 0.10317328162381444, dphi_roll: 0.2820573899497796, dphi_yaw: 0.06698605067795088, dphi_add: 0.03328097819347983, bias: 0.1535281465920934}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248726272775256, inter_leg: 1.0828180434910042, stance_knee: 1.0517284414471881, swing_knee: 1.0465573322792414, stance_ankle: 1.0001656542498278, swing_ankle: 0.9948048550327029, hip_adduction: 0.9725077926991189}
    pd_gains:
      upper_body: {kp: 36.89493627802756, kd: 1.103230997644548}
      inter_leg: {kp: 28.054136121217965, kd: 0.2976112449015568}
      stance_knee: {kp: 39.581642280341825, kd: 1.2350941243874891}
      swing_knee: {kp: 2.6273236796537467, kd: 0.049800817793873756}
      stance_ankle: {kp: 34.486994505254124, kd: 0.4647382374372508}
      swing_ankle: {kp: 6.628424141368835, kd: 0.3992667566993466}
      hip_adduction: {kp: 15.616643309427696, kd: 1.1445646421647369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16141431504170597, phi_a_st: 0.09052625612818846, dphi_b: -0.150381551109043, dphi_k_st: 0.09960564048569441, dphi_k_sw: 0.09458215516479397, dphi_a_st: -0.03070488612828322, bias: -0.22459201673618837}
      inter_leg: {phi_t_st: 0.18258599054123736, phi_il: 0.01925010726505947, phi_k_st: 0.06814449824610261, phi_k_sw: -0.07132838067596606, phi_a_st: 0.05782296243268262, dphi_il: -0.3150597039319753, bias: 0.7324302478799132}
      stance_knee: {phi_k_st: -0.11320360831775235, dphi_k_st: 0.025562931682557116, bias: 0.094136035166214}
      swing_knee: {phi_k_sw: 0.08445510133818585, dphi_k_sw: -0.044685213298764716, bias: -0.09110366207492378}
      stance_ankle: {phi_b: -0.015959116945715952, phi_k_st: -0.03385473369065178, phi_a_st: 0.19774015733653477, phi_a_sw: 0.10407750925078822, dphi_t_st: 0.0437846453006769, dphi_il: 0.05900102431814872, dphi_k_st: -0.1636777864539631, dphi_a_st: 0.015377892879044334, dphi_a_sw: 0.04709137828461621, bias: -0.4254322960840407}
      swing_ankle: {phi_a_sw: -0.07608781566265974, dphi_a_sw: 0.088460973760418, bias: -0.018017467289400374}
      hip_adduction: {phi_a_st: 0.0644274482339931, dphi_a_st: -0.013017363153183246, phi_roll: -0.009598209203390884, phi_yaw: -0.09542559475923731, phi_add: 0.10146724899847899, dphi_roll: 0.2776530749869531, dphi_yaw: 0.06981684646932194, dphi_add: 0.028349084040046196, bias: 0.1501347440404736}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9242874240268736, inter_leg: 1.0845229072034626, stance_knee: 1.040794986439143, swing_knee: 1.0571261156686718, stance_ankle: 1.0007531823133964, swing_ankle: 0.996380442308179, hip_adduction: 0.9771798526773415}
    pd_gains:
      upper_body: {kp: 36.89530391339281, kd: 1.1039138330965337}
      inter_leg: {kp: 28.0497776246656, kd: 0.2981266252472428}
      stance_knee: {kp: 39.58294523839336, kd: 1.227765203816497}
      swing_knee: {kp: 2.627178653951429, kd: 0.05468908747180835}
      stance_ankle: {kp: 34.48575700803736, kd: 0.4754531911357754}
      swing_ankle: {kp: 6.630578345238756, kd: 0.400101743558621}
      hip_adduction: {kp: 15.614456922765077, kd: 1.1492798502643156}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16117615299535476, phi_a_st: 0.09554773032565862, dphi_b: -0.1573604484476687, dphi_k_st: 0.10772221712991735, dphi_k_sw: 0.09728411589941793, dphi_a_st: -0.0297242873017293, bias: -0.2236432551865179}
      inter_leg: {phi_t_st: 0.17656074612772862, phi_il: 0.01837310472279643, phi_k_st: 0.05981992426482073, phi_k_sw: -0.08129451654967208, phi_a_st: 0.03970131847474484, dphi_il: -0.3176432060346429, bias: 0.7418208945011923}
      stance_knee: {phi_k_st: -0.1173924406081261, dphi_k_st: 0.022995244926073088, bias: 0.08773553602491986}
      swing_knee: {phi_k_sw: 0.08926992606532538, dphi_k_sw: -0.04256882007260761, bias: -0.0915499810445255}
      stance_ankle: {phi_b: -0.016189960271189303, phi_k_st: -0.04313745813622927, phi_a_st: 0.20200822811826016, phi_a_sw: 0.1043876550993771, dphi_t_st: 0.04289054816838701, dphi_il: 0.059114933910170135, dphi_k_st: -0.1683523755744199, dphi_a_st: 0.013831509095782886, dphi_a_sw: 0.04820799055159064, bias: -0.4247383921151365}
      swing_ankle: {phi_a_sw: -0.08014060241691927, dphi_a_sw: 0.08411052377243412, bias: -0.020552352804262163}
      hip_adduction: {phi_a_st: 0.06656274340343658, dphi_a_st: -0.005125621429841581, phi_roll: -0.015784076384935737, phi_yaw: -0.10798360776929133, phi_add: 0.10244140652327882, dphi_roll: 0.2868187728662916, dphi_yaw: 0.06806397057956586, dphi_add: 0.02554232806977958, bias: 0.14276291671143165}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294753953110592, inter_leg: 1.103819740976219, stance_knee: 1.038674979151028, swing_knee: 1.0325328341053137, stance_ankle: 1.0005170777630588, swing_ankle: 0.9849351397237834, hip_adduction: 0.997060354821194}
    pd_gains:
      upper_body: {kp: 36.85564511344581, kd: 1.1062757716573683}
      inter_leg: {kp: 28.02020663227634, kd: 0.2873553726615288}
      stance_knee: {kp: 39.596105614027934, kd: 1.2295459673436997}
      swing_knee: {kp: 2.631359509626674, kd: 0.04499566963663028}
      stance_ankle: {kp: 34.460301634045216, kd: 0.4348613780003063}
      swing_ankle: {kp: 6.642913235525478, kd: 0.42833654424758805}
      hip_adduction: {kp: 15.616142173057552, kd: 1.1396452791294276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14018965123732333, phi_a_st: 0.11861720650188198, dphi_b: -0.17769462563071087, dphi_k_st: 0.053848843581239564, dphi_k_sw: 0.07427967963101605, dphi_a_st: -0.03180305037520618, bias: -0.2550543140777992}
      inter_leg: {phi_t_st: 0.17765731688838138, phi_il: 0.039173190903684596, phi_k_st: 0.05853735905050355, phi_k_sw: -0.07615839826037041, phi_a_st: 0.05724188333717648, dphi_il: -0.3208874314472571, bias: 0.7374377340985806}
      stance_knee: {phi_k_st: -0.09762231454603801, dphi_k_st: 0.022941175277356222, bias: 0.09482448222539543}
      swing_knee: {phi_k_sw: 0.07683943343280572, dphi_k_sw: -0.04653308928158401, bias: -0.09205551959008706}
      stance_ankle: {phi_b: -0.04749578926828623, phi_k_st: -0.03399602356901367, phi_a_st: 0.21561261700198417, phi_a_sw: 0.10352179528788352, dphi_t_st: 0.02749284020526328, dphi_il: 0.026950426326707664, dphi_k_st: -0.14865482309616268, dphi_a_st: 0.03784141389854982, dphi_a_sw: 0.022568751061706166, bias: -0.4398389198606371}
      swing_ankle: {phi_a_sw: -0.04817472128586632, dphi_a_sw: 0.10648906453698895, bias: 0.016301619249550318}
      hip_adduction: {phi_a_st: 0.07036085692668183, dphi_a_st: -0.017382222531915695, phi_roll: -0.010688880738322186, phi_yaw: -0.0895026555468727, phi_add: 0.10567211778666832, dphi_roll: 0.2927266473348545, dphi_yaw: 0.06285561329515565, dphi_add: 0.020454144273446682, bias: 0.17017855367585222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241586985545013, inter_leg: 1.0713564124998785, stance_knee: 1.0670461463471257, swing_knee: 1.0589645102150635, stance_ankle: 1.0002981939143696, swing_ankle: 0.9932536089109514, hip_adduction: 0.9908182758572134}
    pd_gains:
      upper_body: {kp: 36.89606174674882, kd: 1.09279120473777}
      inter_leg: {kp: 28.03695044029576, kd: 0.30346230819195813}
      stance_knee: {kp: 39.573732760674034, kd: 1.2348526672600602}
      swing_knee: {kp: 2.6265936315456444, kd: 0.05478319309329408}
      stance_ankle: {kp: 34.49420324959328, kd: 0.4785809690858048}
      swing_ankle: {kp: 6.624781617034502, kd: 0.41038114748281773}
      hip_adduction: {kp: 15.608247892378772, kd: 1.1458615838135067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16568370900847895, phi_a_st: 0.08988247757884686, dphi_b: -0.1500400129008101, dphi_k_st: 0.10486376071652548, dphi_k_sw: 0.10515781412638028, dphi_a_st: -0.029994162904095675, bias: -0.2145223174655167}
      inter_leg: {phi_t_st: 0.17500258146858721, phi_il: 0.007175262113262198, phi_k_st: 0.05626852100134896, phi_k_sw: -0.08115706552392067, phi_a_st: 0.0429241534982809, dphi_il: -0.3298475491211085, bias: 0.7520935035277505}
      stance_knee: {phi_k_st: -0.11416338155678064, dphi_k_st: 0.025675785328065658, bias: 0.09982003591154985}
      swing_knee: {phi_k_sw: 0.09002780635001656, dphi_k_sw: -0.04030438918685067, bias: -0.0970515916345217}
      stance_ankle: {phi_b: -0.013289232324211208, phi_k_st: -0.048811362667785914, phi_a_st: 0.2048008478592664, phi_a_sw: 0.1145759412469857, dphi_t_st: 0.03709150626816884, dphi_il: 0.05975418018360503, dphi_k_st: -0.16863445109175915, dphi_a_st: 0.02115013908593128, dphi_a_sw: 0.04937728830527247, bias: -0.4290500466785373}
      swing_ankle: {phi_a_sw: -0.08004482747813542, dphi_a_sw: 0.07628767633344405, bias: -0.02680566758901033}
      hip_adduction: {phi_a_st: 0.06763677385515773, dphi_a_st: -0.018680062121937745, phi_roll: -0.003341982695686865, phi_yaw: -0.10168069650130619, phi_add: 0.10502440410960846, dphi_roll: 0.2983407818859141, dphi_yaw: 0.07673241009572351, dphi_add: 0.023270614054728175, bias: 0.14451137523231533}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295363647250826, inter_leg: 1.1073927912707955, stance_knee: 1.0539415213081929, swing_knee: 1.047846327100521, stance_ankle: 1.0158370930401284, swing_ankle: 0.9750137476345205, hip_adduction: 0.9622426586824411}
    pd_gains:
      upper_body: {kp: 36.82982038460062, kd: 1.1169327560900377}
      inter_leg: {kp: 28.06944746869841, kd: 0.29927163741054474}
      stance_knee: {kp: 39.58670166221136, kd: 1.2233293466524948}
      swing_knee: {kp: 2.6277405788604318, kd: 0.0448239998797117}
      stance_ankle: {kp: 34.459561154286476, kd: 0.48330521197207327}
      swing_ankle: {kp: 6.647587609114406, kd: 0.4083235445162357}
      hip_adduction: {kp: 15.619519478454349, kd: 1.142814486715787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12227496806941954, phi_a_st: 0.09309881042797903, dphi_b: -0.18977445935172466, dphi_k_st: 0.058000812433804956, dphi_k_sw: 0.08527184884307913, dphi_a_st: -0.014629025986202462, bias: -0.2684483926494099}
      inter_leg: {phi_t_st: 0.20071543027415018, phi_il: 0.035673018455768375, phi_k_st: 0.07798632390585818, phi_k_sw: -0.07387982568141233, phi_a_st: 0.08519304267214448, dphi_il: -0.31084822155517156, bias: 0.7438651347461811}
      stance_knee: {phi_k_st: -0.08843118852871816, dphi_k_st: 0.007869475805662596, bias: 0.10269832693562125}
      swing_knee: {phi_k_sw: 0.11678148068617838, dphi_k_sw: -0.03846256340423505, bias: -0.09754512130832466}
      stance_ankle: {phi_b: -0.05302937818460023, phi_k_st: -0.04905692984371163, phi_a_st: 0.21536948143879525, phi_a_sw: 0.09437807414900702, dphi_t_st: 0.028462897982048384, dphi_il: 0.03400869495543355, dphi_k_st: -0.1502011368576816, dphi_a_st: 0.026770870674889376, dphi_a_sw: 0.04106921058574717, bias: -0.4202075468099831}
      swing_ankle: {phi_a_sw: -0.07410229389444532, dphi_a_sw: 0.10903712502381416, bias: -0.024949909354208474}
      hip_adduction: {phi_a_st: 0.10971927660853358, dphi_a_st: 0.009594827859541301, phi_roll: -0.037801473386488316, phi_yaw: -0.07942071368897018, phi_add: 0.09924832259459998, dphi_roll: 0.29558067832179313, dphi_yaw: 0.10624687040495671, dphi_add: 0.023187143651944478, bias: 0.17608096705966259}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232228358272466, inter_leg: 1.1053680911184718, stance_knee: 1.0487204986334793, swing_knee: 1.063141140742616, stance_ankle: 1.0257867409359382, swing_ankle: 0.9749454207751239, hip_adduction: 0.9667590660747996}
    pd_gains:
      upper_body: {kp: 36.83780072982267, kd: 1.1064185799395683}
      inter_leg: {kp: 28.074385602722153, kd: 0.30160608451829835}
      stance_knee: {kp: 39.617117737079, kd: 1.2233764474752946}
      swing_knee: {kp: 2.628866464044007, kd: 0.038627937094090965}
      stance_ankle: {kp: 34.45045948931586, kd: 0.48298041760856975}
      swing_ankle: {kp: 6.650853404246462, kd: 0.4081563543631915}
      hip_adduction: {kp: 15.62459932221862, kd: 1.1474280917442685}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11949050920550347, phi_a_st: 0.08958641743550629, dphi_b: -0.19827083197204748, dphi_k_st: 0.05239735648070499, dphi_k_sw: 0.0820890271358096, dphi_a_st: -0.01538683020881944, bias: -0.2742986363225083}
      inter_leg: {phi_t_st: 0.18964322387194435, phi_il: 0.032761969606763586, phi_k_st: 0.07819846503933912, phi_k_sw: -0.06685237312934095, phi_a_st: 0.08136283773844044, dphi_il: -0.31471990162027424, bias: 0.7267974708016014}
      stance_knee: {phi_k_st: -0.09521998223806145, dphi_k_st: 0.007510165566301257, bias: 0.09916306166871833}
      swing_knee: {phi_k_sw: 0.11940256295148828, dphi_k_sw: -0.042955976558520355, bias: -0.10626738266037947}
      stance_ankle: {phi_b: -0.035157024673059714, phi_k_st: -0.05351656108932962, phi_a_st: 0.21334164933785557, phi_a_sw: 0.08574666621890764, dphi_t_st: 0.026420461775115766, dphi_il: 0.03611718980341476, dphi_k_st: -0.15719387158715334, dphi_a_st: 0.02273120671328965, dphi_a_sw: 0.04036930441445327, bias: -0.4206931254792125}
      swing_ankle: {phi_a_sw: -0.07916330513163596, dphi_a_sw: 0.10368810307831745, bias: -0.024987583486298422}
      hip_adduction: {phi_a_st: 0.10129120407643827, dphi_a_st: 0.017318161595952116, phi_roll: -0.04581448503453204, phi_yaw: -0.07611542966752517, phi_add: 0.09586897118134467, dphi_roll: 0.2973594227956232, dphi_yaw: 0.10855169417248417, dphi_add: 0.021039980721945673, bias: 0.17764573945244408}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930104885302975, inter_leg: 1.1397287232279716, stance_knee: 1.0242381170292771, swing_knee: 1.0396237162635997, stance_ankle: 1.0218094576052197, swing_ankle: 1.0051330081402428, hip_adduction: 0.9544127930924303}
    pd_gains:
      upper_body: {kp: 36.90401500171543, kd: 1.1044085080913393}
      inter_leg: {kp: 28.020066204947938, kd: 0.2770641478735013}
      stance_knee: {kp: 39.58825533821191, kd: 1.2126578214192139}
      swing_knee: {kp: 2.6329513637270288, kd: 0.05701471189134794}
      stance_ankle: {kp: 34.444554493365416, kd: 0.4839759337652212}
      swing_ankle: {kp: 6.636224632315625, kd: 0.420499503806394}
      hip_adduction: {kp: 15.616107249189032, kd: 1.1331922669397947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1377391713499371, phi_a_st: 0.07556607071824453, dphi_b: -0.16141623826619825, dphi_k_st: 0.09726899123257429, dphi_k_sw: 0.09770301079109968, dphi_a_st: -0.016612315817593863, bias: -0.25247984673228385}
      inter_leg: {phi_t_st: 0.20838329354776922, phi_il: 0.054578602793624094, phi_k_st: 0.09149694567304754, phi_k_sw: -0.07767007423813888, phi_a_st: 0.05665257749135954, dphi_il: -0.3393352032384448, bias: 0.7202641746542019}
      stance_knee: {phi_k_st: -0.10209335148371337, dphi_k_st: 0.0375174620904942, bias: 0.09482814543361635}
      swing_knee: {phi_k_sw: 0.05903841824899968, dphi_k_sw: -0.037133390276048145, bias: -0.09444653370460156}
      stance_ankle: {phi_b: -0.023996057873609776, phi_k_st: -0.0505182453048621, phi_a_st: 0.2256451578830354, phi_a_sw: 0.11000510477342525, dphi_t_st: 0.03383058923543033, dphi_il: 0.04357351960526829, dphi_k_st: -0.16560402857021492, dphi_a_st: 0.024742985379034323, dphi_a_sw: 0.03228052119633426, bias: -0.403224411322335}
      swing_ankle: {phi_a_sw: -0.0936423167093951, dphi_a_sw: 0.07733377097310885, bias: -0.02671478898233968}
      hip_adduction: {phi_a_st: 0.1174219251070517, dphi_a_st: 0.009938555997842996, phi_roll: -0.033575501079931014, phi_yaw: -0.07694501370873091, phi_add: 0.07820325072412793, dphi_roll: 0.3073156137402937, dphi_yaw: 0.09424864293838392, dphi_add: -0.008756636379255119, bias: 0.18636572571096072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9361951203987011, inter_leg: 1.1093061938668183, stance_knee: 1.0317273157513143, swing_knee: 1.0239639773957205, stance_ankle: 1.0304318238610322, swing_ankle: 0.956980023967708, hip_adduction: 0.9859722682300223}
    pd_gains:
      upper_body: {kp: 36.83685659366875, kd: 1.0873559995410138}
      inter_leg: {kp: 28.05845944932709, kd: 0.30637398297405616}
      stance_knee: {kp: 39.592989974235735, kd: 1.2526265069207085}
      swing_knee: {kp: 2.6335318504953955, kd: 0.04259236806633284}
      stance_ankle: {kp: 34.46957460873135, kd: 0.4541948431516227}
      swing_ankle: {kp: 6.635466615846104, kd: 0.41538271491896006}
      hip_adduction: {kp: 15.618685796892015, kd: 1.1508800324106119}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1087397216383888, phi_a_st: 0.11386210161218503, dphi_b: -0.17615499739564533, dphi_k_st: 0.059595463383924144, dphi_k_sw: 0.06037646132290202, dphi_a_st: -0.0417470415292244, bias: -0.2641845181056023}
      inter_leg: {phi_t_st: 0.1695174069852485, phi_il: 0.002587533476293558, phi_k_st: 0.09044568289025312, phi_k_sw: -0.0721548605954943, phi_a_st: 0.06648050420864401, dphi_il: -0.32452867454096185, bias: 0.7256051243042916}
      stance_knee: {phi_k_st: -0.09144729066241872, dphi_k_st: 0.02562420406024818, bias: 0.09772929341181347}
      swing_knee: {phi_k_sw: 0.10493318738557937, dphi_k_sw: -0.04983933366731755, bias: -0.10618248727800503}
      stance_ankle: {phi_b: -0.03071279919104483, phi_k_st: -0.048376331138073464, phi_a_st: 0.21200423000550023, phi_a_sw: 0.088876078927883, dphi_t_st: 0.027494244888823464, dphi_il: 0.04823633037889053, dphi_k_st: -0.15098753647274485, dphi_a_st: 0.014425059458999726, dphi_a_sw: 0.03208845918964428, bias: -0.4050460326803591}
      swing_ankle: {phi_a_sw: -0.030603875001967113, dphi_a_sw: 0.09735821038279875, bias: -0.01705007892154852}
      hip_adduction: {phi_a_st: 0.09568585890513863, dphi_a_st: 0.02082807496492585, phi_roll: -0.029980548650113355, phi_yaw: -0.09276222835690252, phi_add: 0.10431817087322832, dphi_roll: 0.30567577871265456, dphi_yaw: 0.13005885176204668, dphi_add: 0.011368844694581702, bias: 0.1940249978869299}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9392436529609216, inter_leg: 1.1180455973249297, stance_knee: 1.0468631176866232, swing_knee: 1.0416330072636515, stance_ankle: 1.0308069588900701, swing_ankle: 0.9791921423621239, hip_adduction: 0.9613739281769959}
    pd_gains:
      upper_body: {kp: 36.83634876835783, kd: 1.0959316822190899}
      inter_leg: {kp: 28.06060009588108, kd: 0.2955334837795223}
      stance_knee: {kp: 39.591365208171226, kd: 1.2551412534517958}
      swing_knee: {kp: 2.624022172908545, kd: 0.041804848812625785}
      stance_ankle: {kp: 34.449296448972554, kd: 0.462940071031504}
      swing_ankle: {kp: 6.6553993965588205, kd: 0.414726271308033}
      hip_adduction: {kp: 15.625593453421011, kd: 1.130265706649515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13103948513803895, phi_a_st: 0.08090781388001707, dphi_b: -0.1898675502540162, dphi_k_st: 0.11784768059449384, dphi_k_sw: 0.11525158944853515, dphi_a_st: -0.005995648254706748, bias: -0.25892705202383054}
      inter_leg: {phi_t_st: 0.21464379435784892, phi_il: 0.02748365497419674, phi_k_st: 0.08759014071075731, phi_k_sw: -0.07511655848675798, phi_a_st: 0.03612703404044524, dphi_il: -0.3104403713235582, bias: 0.7131338361353772}
      stance_knee: {phi_k_st: -0.10698880857644341, dphi_k_st: 9.069599063749566e-05, bias: 0.11151268099507707}
      swing_knee: {phi_k_sw: 0.1133374690683913, dphi_k_sw: -0.017401053953802634, bias: -0.10208389909160226}
      stance_ankle: {phi_b: -0.03290384093072718, phi_k_st: -0.04050532982674657, phi_a_st: 0.2141175290093772, phi_a_sw: 0.10650857722050781, dphi_t_st: 0.04113296036023654, dphi_il: 0.03174685676150971, dphi_k_st: -0.12390728265704128, dphi_a_st: 0.027875496995193844, dphi_a_sw: 0.0309496247765637, bias: -0.41257950022337503}
      swing_ankle: {phi_a_sw: -0.07726520438479323, dphi_a_sw: 0.09936120332725608, bias: -0.014420328620409371}
      hip_adduction: {phi_a_st: 0.10409381079138781, dphi_a_st: 0.019431134457549987, phi_roll: -0.0271471756748981, phi_yaw: -0.0950389745950679, phi_add: 0.12162576204613795, dphi_roll: 0.2908235361894747, dphi_yaw: 0.11078465437783584, dphi_add: 0.023371332117443296, bias: 0.2110952186065443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286147615508548, inter_leg: 1.1170259286683428, stance_knee: 1.0409653975653743, swing_knee: 1.0100693352682575, stance_ankle: 1.0298393381206319, swing_ankle: 0.9532391567291044, hip_adduction: 0.9915606225374479}
    pd_gains:
      upper_body: {kp: 36.836539212041146, kd: 1.0911070172027626}
      inter_leg: {kp: 28.071989891687874, kd: 0.2971843469898198}
      stance_knee: {kp: 39.59301386430983, kd: 1.263853281064766}
      swing_knee: {kp: 2.636294780173357, kd: 0.04396500625253793}
      stance_ankle: {kp: 34.48050919246444, kd: 0.45031065239212476}
      swing_ankle: {kp: 6.633769811018949, kd: 0.4109744739920772}
      hip_adduction: {kp: 15.620755822480259, kd: 1.1313755895981852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11015882658112254, phi_a_st: 0.11019437742185052, dphi_b: -0.16115837009393413, dphi_k_st: 0.055244813151551414, dphi_k_sw: 0.07564549445249513, dphi_a_st: -0.0363960460138656, bias: -0.2569598203841436}
      inter_leg: {phi_t_st: 0.16775362084208745, phi_il: 0.0008224623890799973, phi_k_st: 0.10713875811120363, phi_k_sw: -0.07302956154114636, phi_a_st: 0.06952278923114247, dphi_il: -0.33658408591930916, bias: 0.7102216906483279}
      stance_knee: {phi_k_st: -0.09879418077318917, dphi_k_st: 0.016170545615529677, bias: 0.09667601173717064}
      swing_knee: {phi_k_sw: 0.11279041106323903, dphi_k_sw: -0.04543792544291336, bias: -0.10441960834352189}
      stance_ankle: {phi_b: -0.02701553948674089, phi_k_st: -0.04511926296967686, phi_a_st: 0.21219349550858085, phi_a_sw: 0.10269530602810374, dphi_t_st: 0.03493225698973231, dphi_il: 0.05631519621276334, dphi_k_st: -0.146656483967755, dphi_a_st: 0.018250740562349016, dphi_a_sw: 0.03541620713579, bias: -0.41045677135192316}
      swing_ankle: {phi_a_sw: -0.021880577309470788, dphi_a_sw: 0.10219199335954895, bias: -0.010176199074104513}
      hip_adduction: {phi_a_st: 0.09800173322233775, dphi_a_st: 0.023469160156322246, phi_roll: -0.034034946963606795, phi_yaw: -0.08909102547418501, phi_add: 0.10915285111351372, dphi_roll: 0.3063245816872408, dphi_yaw: 0.13886421891269832, dphi_add: 0.019375707007110672, bias: 0.19023220361082796}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926300795422864, inter_leg: 1.1450335503991793, stance_knee: 1.0238415405962225, swing_knee: 1.017270742579295, stance_ankle: 1.0397676884069909, swing_ankle: 0.9868771441196157, hip_adduction: 1.011037556098951}
    pd_gains:
      upper_body: {kp: 36.834043029906276, kd: 1.0800844971975945}
      inter_leg: {kp: 28.010857175633262, kd: 0.3034905055882565}
      stance_knee: {kp: 39.58371047282075, kd: 1.2933475064215971}
      swing_knee: {kp: 2.671080221530856, kd: 0.07209942475950969}
      stance_ankle: {kp: 34.428821515550496, kd: 0.45939607501673424}
      swing_ankle: {kp: 6.6588622815180925, kd: 0.4164656955596185}
      hip_adduction: {kp: 15.623769081958237, kd: 1.1723287733991419}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14866805468703836, phi_a_st: 0.07694001903512884, dphi_b: -0.1524250938457749, dphi_k_st: 0.09954973164588365, dphi_k_sw: 0.11426608238896564, dphi_a_st: -0.03087532350425618, bias: -0.25573667684207557}
      inter_leg: {phi_t_st: 0.21447386549548622, phi_il: 0.05218805591272377, phi_k_st: 0.08106392674110428, phi_k_sw: -0.06871626608714108, phi_a_st: 0.05372936677736956, dphi_il: -0.3152318285304403, bias: 0.7214608834318625}
      stance_knee: {phi_k_st: -0.08840847206311134, dphi_k_st: 0.0327458102739141, bias: 0.10917226028928734}
      swing_knee: {phi_k_sw: 0.11181801584814385, dphi_k_sw: -0.040661317071802476, bias: -0.15891128954736672}
      stance_ankle: {phi_b: -0.045425230878272334, phi_k_st: -0.04823750958213982, phi_a_st: 0.22646996001210873, phi_a_sw: 0.08915038302317259, dphi_t_st: 0.040643706518727916, dphi_il: 0.021254043671088053, dphi_k_st: -0.14590967125465645, dphi_a_st: 0.03696532957437538, dphi_a_sw: 0.025006973295064024, bias: -0.42934219443385896}
      swing_ankle: {phi_a_sw: -0.0412045532368599, dphi_a_sw: 0.0922819550828697, bias: -0.01967182040941797}
      hip_adduction: {phi_a_st: 0.07697488685814219, dphi_a_st: 0.021102592269451045, phi_roll: -0.026469626510096995, phi_yaw: -0.09322664679735294, phi_add: 0.08625561067596288, dphi_roll: 0.29076579938771874, dphi_yaw: 0.09579416806404453, dphi_add: 0.008835566259236337, bias: 0.1943868699945455}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931635299198743, inter_leg: 1.1572304405241844, stance_knee: 1.0418691411166223, swing_knee: 1.0359916434654304, stance_ankle: 1.008629219341995, swing_ankle: 0.9542896112540159, hip_adduction: 0.984620076673114}
    pd_gains:
      upper_body: {kp: 36.83486875672513, kd: 1.0756481434399767}
      inter_leg: {kp: 28.015979107025238, kd: 0.3181224161071758}
      stance_knee: {kp: 39.63604734953661, kd: 1.2278433307970797}
      swing_knee: {kp: 2.6186164565269254, kd: 0.03645916730355631}
      stance_ankle: {kp: 34.45245912049614, kd: 0.4585994523183892}
      swing_ankle: {kp: 6.638618873090026, kd: 0.42409550892261433}
      hip_adduction: {kp: 15.632907737159833, kd: 1.1636660128340408}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1465148545762206, phi_a_st: 0.1087057494693509, dphi_b: -0.16470914984041685, dphi_k_st: 0.08875051567194951, dphi_k_sw: 0.1085482499890831, dphi_a_st: -0.026096555287158704, bias: -0.23930909085413263}
      inter_leg: {phi_t_st: 0.2104251552697532, phi_il: 0.015831162804108147, phi_k_st: 0.07934874466909773, phi_k_sw: -0.08366363633264332, phi_a_st: 0.057533699179875046, dphi_il: -0.3262989253851397, bias: 0.7350722725098715}
      stance_knee: {phi_k_st: -0.09319747864904385, dphi_k_st: 0.0517861331530511, bias: 0.10409614353332143}
      swing_knee: {phi_k_sw: 0.11614085525952812, dphi_k_sw: -0.03564533102761877, bias: -0.11591519331537624}
      stance_ankle: {phi_b: -0.023617015089859833, phi_k_st: -0.058213817418486906, phi_a_st: 0.20909293777429586, phi_a_sw: 0.13961184076557986, dphi_t_st: 0.040643092588783646, dphi_il: 0.04388263434934252, dphi_k_st: -0.14342120493404575, dphi_a_st: 0.018913232654164898, dphi_a_sw: 0.05666655041014319, bias: -0.4069919020097721}
      swing_ankle: {phi_a_sw: -0.038332732005298006, dphi_a_sw: 0.12425713379068902, bias: -0.006621549520729332}
      hip_adduction: {phi_a_st: 0.11171133002813353, dphi_a_st: 0.019410097248420532, phi_roll: -0.025688671994627706, phi_yaw: -0.08522893977113277, phi_add: 0.08228476633728295, dphi_roll: 0.3138676256604134, dphi_yaw: 0.08476892892779032, dphi_add: 0.03498515933713899, bias: 0.18475325743536733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9156571876095252, inter_leg: 1.1077606052887594, stance_knee: 1.0498918894087277, swing_knee: 1.028115573707558, stance_ankle: 1.0304832402695294, swing_ankle: 0.954143214886586, hip_adduction: 0.9804546328228231}
    pd_gains:
      upper_body: {kp: 36.85480326745005, kd: 1.0867122471448765}
      inter_leg: {kp: 28.08682328064104, kd: 0.3020931480551424}
      stance_knee: {kp: 39.62444849312572, kd: 1.2290644866298697}
      swing_knee: {kp: 2.6118973195639135, kd: 0.05876917498468626}
      stance_ankle: {kp: 34.46444471334775, kd: 0.46829521670048924}
      swing_ankle: {kp: 6.6603837606290925, kd: 0.410296232531508}
      hip_adduction: {kp: 15.620780712700938, kd: 1.147861046475721}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14315275649936285, phi_a_st: 0.10366040653113777, dphi_b: -0.14828997221419263, dphi_k_st: 0.045297490171965306, dphi_k_sw: 0.10002522167908749, dphi_a_st: -0.029566447148533914, bias: -0.2542402939799446}
      inter_leg: {phi_t_st: 0.1859552492160089, phi_il: 0.03698926753759591, phi_k_st: 0.058235196422990805, phi_k_sw: -0.07556307072889033, phi_a_st: 0.0818848839547267, dphi_il: -0.3303920039458698, bias: 0.74740698998333}
      stance_knee: {phi_k_st: -0.09445191091914229, dphi_k_st: 0.031248248930028442, bias: 0.10615924495685869}
      swing_knee: {phi_k_sw: 0.12019482640924957, dphi_k_sw: -0.05186181739863084, bias: -0.10085189450781323}
      stance_ankle: {phi_b: -0.024084699447680817, phi_k_st: -0.0698815108468824, phi_a_st: 0.2088779110670493, phi_a_sw: 0.0847977218823116, dphi_t_st: 0.04848801376253778, dphi_il: 0.0517295498803573, dphi_k_st: -0.15319312172854946, dphi_a_st: 0.00879364953766219, dphi_a_sw: 0.03141324035586113, bias: -0.40342530765580464}
      swing_ankle: {phi_a_sw: -0.08406640994998589, dphi_a_sw: 0.11050228290079375, bias: 0.003085523942731193}
      hip_adduction: {phi_a_st: 0.12421571616000747, dphi_a_st: 0.008826059793017574, phi_roll: -0.012560174666121705, phi_yaw: -0.07187669281716694, phi_add: 0.11395037047038788, dphi_roll: 0.2892286341310872, dphi_yaw: 0.13289880639015111, dphi_add: 0.012101699461486528, bias: 0.17814633115477937}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9620127087568477, inter_leg: 1.118625303774048, stance_knee: 1.0491059257468256, swing_knee: 1.0147410017746281, stance_ankle: 1.0176221570404302, swing_ankle: 0.9620704009122624, hip_adduction: 0.951367678935593}
    pd_gains:
      upper_body: {kp: 36.84822522291122, kd: 1.0892624288309243}
      inter_leg: {kp: 28.007498642766315, kd: 0.2641861012251546}
      stance_knee: {kp: 39.62080226399829, kd: 1.2599064717475497}
      swing_knee: {kp: 2.6256213245006506, kd: 0.0476920994919429}
      stance_ankle: {kp: 34.46167986598975, kd: 0.44133612361349805}
      swing_ankle: {kp: 6.629225023582684, kd: 0.395361401635483}
      hip_adduction: {kp: 15.604869279091188, kd: 1.1663619006912513}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14286749824323933, phi_a_st: 0.08843591684118009, dphi_b: -0.16815797080439154, dphi_k_st: 0.08104007317112667, dphi_k_sw: 0.12120129712285889, dphi_a_st: -0.05765677025280045, bias: -0.23028161110218376}
      inter_leg: {phi_t_st: 0.22887386638453994, phi_il: 0.00023887527032009307, phi_k_st: 0.06983079929838036, phi_k_sw: -0.0645825967149096, phi_a_st: 0.06321307396876287, dphi_il: -0.32736204551096265, bias: 0.7440408037414842}
      stance_knee: {phi_k_st: -0.09854140324627643, dphi_k_st: -0.011184659856422342, bias: 0.08603516062170287}
      swing_knee: {phi_k_sw: 0.10858379098003965, dphi_k_sw: -0.05228800740098324, bias: -0.11284881585585774}
      stance_ankle: {phi_b: -0.00768600029526872, phi_k_st: -0.05549969063281929, phi_a_st: 0.21441791472625268, phi_a_sw: 0.08474478424340492, dphi_t_st: 0.06020667778697785, dphi_il: 0.0610813548558053, dphi_k_st: -0.13705284425717879, dphi_a_st: 0.022482355946910386, dphi_a_sw: 0.03447466331724995, bias: -0.3828528063262502}
      swing_ankle: {phi_a_sw: -0.09383867717654638, dphi_a_sw: 0.09879708706742751, bias: -0.025871582323349386}
      hip_adduction: {phi_a_st: 0.1324782411484398, dphi_a_st: 0.026287711640178166, phi_roll: -0.008228852538246007, phi_yaw: -0.07599146781171187, phi_add: 0.09070013191789866, dphi_roll: 0.2671028954037078, dphi_yaw: 0.07372574271713064, dphi_add: 0.023704173455637974, bias: 0.1982895640177926}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9102877005012308, inter_leg: 1.1042715076835088, stance_knee: 1.0485134808452357, swing_knee: 1.0564285301622915, stance_ankle: 1.0146033168249768, swing_ankle: 0.9519410330254198, hip_adduction: 0.987158864614108}
    pd_gains:
      upper_body: {kp: 36.89519979460657, kd: 1.104213179655707}
      inter_leg: {kp: 28.096438286526077, kd: 0.29613990002171225}
      stance_knee: {kp: 39.615042484038405, kd: 1.2499669101836048}
      swing_knee: {kp: 2.6117643754329274, kd: 0.03817588523210421}
      stance_ankle: {kp: 34.45216127466563, kd: 0.4640958816936644}
      swing_ankle: {kp: 6.64114847024014, kd: 0.4080576672358857}
      hip_adduction: {kp: 15.598608503435917, kd: 1.1477656279704334}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1340503910479162, phi_a_st: 0.10377726043127075, dphi_b: -0.17380134339844058, dphi_k_st: 0.10167109144531539, dphi_k_sw: 0.10314791341888167, dphi_a_st: -0.015876867328741898, bias: -0.25695476136334133}
      inter_leg: {phi_t_st: 0.18575134225913328, phi_il: 0.001049276631333286, phi_k_st: 0.06973972188342875, phi_k_sw: -0.09206245524345853, phi_a_st: 0.04391617863991079, dphi_il: -0.3213081362109407, bias: 0.7351835761828407}
      stance_knee: {phi_k_st: -0.09846344256321736, dphi_k_st: 0.020904030226844138, bias: 0.09753829473158511}
      swing_knee: {phi_k_sw: 0.11677264225193301, dphi_k_sw: -0.0564105542091731, bias: -0.0971109160137886}
      stance_ankle: {phi_b: 0.0030025549591927627, phi_k_st: -0.033628297865950514, phi_a_st: 0.20950741764257563, phi_a_sw: 0.0823083873614346, dphi_t_st: 0.046029990055654654, dphi_il: 0.04533212779063033, dphi_k_st: -0.12793933269514274, dphi_a_st: 0.001949325193768425, dphi_a_sw: 0.05091678599728758, bias: -0.4045205018878588}
      swing_ankle: {phi_a_sw: -0.08139796148845559, dphi_a_sw: 0.12200035959534235, bias: -0.007633307247349346}
      hip_adduction: {phi_a_st: 0.09609444604996344, dphi_a_st: -0.0007385139715648942, phi_roll: -0.01020373527777036, phi_yaw: -0.0967570129102228, phi_add: 0.12391232311149852, dphi_roll: 0.2504562481568465, dphi_yaw: 0.14135577969736784, dphi_add: 0.015229800461782919, bias: 0.1868729136680021}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9410021809646539, inter_leg: 1.101120502071666, stance_knee: 1.0279262199201198, swing_knee: 1.0205697232055078, stance_ankle: 1.0208206669660873, swing_ankle: 0.9879444640958819, hip_adduction: 1.0109189843763573}
    pd_gains:
      upper_body: {kp: 36.8511523323776, kd: 1.0862394277944876}
      inter_leg: {kp: 28.098884513038143, kd: 0.293253723171183}
      stance_knee: {kp: 39.62022472784226, kd: 1.2194956151096625}
      swing_knee: {kp: 2.612227248846454, kd: 0.05800979007213131}
      stance_ankle: {kp: 34.44461856197936, kd: 0.4648077073865947}
      swing_ankle: {kp: 6.6175916487131605, kd: 0.42013852132515944}
      hip_adduction: {kp: 15.648550656172171, kd: 1.1282291257788284}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12386485875609497, phi_a_st: 0.11181921003181164, dphi_b: -0.17529292348038028, dphi_k_st: 0.06971444360877879, dphi_k_sw: 0.0990631816875736, dphi_a_st: -0.018583751185004615, bias: -0.26633368672248303}
      inter_leg: {phi_t_st: 0.16427951957445558, phi_il: 0.028878046733860085, phi_k_st: 0.042900796194681116, phi_k_sw: -0.08238421849462119, phi_a_st: 0.07446703131562231, dphi_il: -0.32249197609971886, bias: 0.7672366162981704}
      stance_knee: {phi_k_st: -0.09061100922790188, dphi_k_st: 0.01213673838185135, bias: 0.09235391552814845}
      swing_knee: {phi_k_sw: 0.057460332770905134, dphi_k_sw: -0.05041308404602202, bias: -0.1194565466650209}
      stance_ankle: {phi_b: -0.027624250655553222, phi_k_st: -0.05692037705635234, phi_a_st: 0.21073292203165253, phi_a_sw: 0.07556345992039312, dphi_t_st: 0.04491378936718399, dphi_il: 0.04529421448704686, dphi_k_st: -0.18463086008253948, dphi_a_st: 0.025174224237371992, dphi_a_sw: 0.024460592981298445, bias: -0.4056681073560149}
      swing_ankle: {phi_a_sw: -0.09997631014280452, dphi_a_sw: 0.0985999085854391, bias: -0.012153967494164745}
      hip_adduction: {phi_a_st: 0.10813801353910259, dphi_a_st: 0.002136785004097694, phi_roll: -0.019406265491132394, phi_yaw: -0.0896771296099083, phi_add: 0.09231477385585034, dphi_roll: 0.289571718507849, dphi_yaw: 0.08490719546073494, dphi_add: -0.00801010380145619, bias: 0.16364802281538268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.925622952311727, inter_leg: 1.1198129616394337, stance_knee: 1.025002468540953, swing_knee: 1.0218471124646669, stance_ankle: 1.0195465095089695, swing_ankle: 0.9655388076148756, hip_adduction: 0.9845202983710363}
    pd_gains:
      upper_body: {kp: 36.83167943261869, kd: 1.0734055091817696}
      inter_leg: {kp: 28.05776715025853, kd: 0.30564532526026783}
      stance_knee: {kp: 39.61348915879463, kd: 1.2165944710437095}
      swing_knee: {kp: 2.6552637128756467, kd: 0.035885753798209075}
      stance_ankle: {kp: 34.4219300412779, kd: 0.4705670458229955}
      swing_ankle: {kp: 6.630657513885614, kd: 0.4217174341654459}
      hip_adduction: {kp: 15.623049983983881, kd: 1.1372554941883806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13467578210536502, phi_a_st: 0.09337822477548442, dphi_b: -0.17671377763310595, dphi_k_st: 0.051328852666376136, dphi_k_sw: 0.08628318578120438, dphi_a_st: -0.024404246519300152, bias: -0.26508547717967174}
      inter_leg: {phi_t_st: 0.20762908543302433, phi_il: 0.03936398513934652, phi_k_st: 0.07215805196964188, phi_k_sw: -0.08714176045323199, phi_a_st: 0.07217506519519144, dphi_il: -0.3294174490619888, bias: 0.7471721653588174}
      stance_knee: {phi_k_st: -0.08118721532614238, dphi_k_st: 0.017976231545038225, bias: 0.08716172302359466}
      swing_knee: {phi_k_sw: 0.11039558810674696, dphi_k_sw: -0.03694522451229901, bias: -0.1104195941619153}
      stance_ankle: {phi_b: -0.014510958562769904, phi_k_st: -0.04621967053424239, phi_a_st: 0.20159668265944392, phi_a_sw: 0.12256077804481047, dphi_t_st: 0.04722445789393981, dphi_il: 0.04212643547575398, dphi_k_st: -0.12453520437238545, dphi_a_st: 0.032869030540257624, dphi_a_sw: 0.04081200888502559, bias: -0.3987308324745202}
      swing_ankle: {phi_a_sw: -0.08760199090672252, dphi_a_sw: 0.10413099297953735, bias: -0.009022305274782325}
      hip_adduction: {phi_a_st: 0.10822881861544213, dphi_a_st: -0.008462440492747195, phi_roll: -0.02164039894018643, phi_yaw: -0.08334576902267632, phi_add: 0.09967937548487849, dphi_roll: 0.2844041714275511, dphi_yaw: 0.09081878573557817, dphi_add: 0.03764877168489865, bias: 0.18826567656981852}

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
    learning_rates: {upper_body: 0.9183248969457805, inter_leg: 1.096842391966867, stance_knee: 1.029429613924062, swing_knee: 1.0179095491886805, stance_ankle: 1.0284246071548333, swing_ankle: 0.9632171495291582, hip_adduction: 0.939505043542376}
    pd_gains:
      upper_body: {kp: 36.83058319965219, kd: 1.0874728451146467}
      inter_leg: {kp: 27.99469882546248, kd: 0.3098271311248984}
      stance_knee: {kp: 39.63065475264557, kd: 1.254433620556951}
      swing_knee: {kp: 2.6002587910971466, kd: 0.04620494265355685}
      stance_ankle: {kp: 34.47381895018871, kd: 0.47911489708050803}
      swing_ankle: {kp: 6.678845335474671, kd: 0.3925148628365196}
      hip_adduction: {kp: 15.621403970735448, kd: 1.1391025581778171}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13402800113956603, phi_a_st: 0.06651735309269788, dphi_b: -0.17761187399613193, dphi_k_st: 0.0889840575704645, dphi_k_sw: 0.12086874199490974, dphi_a_st: -0.028366281433852204, bias: -0.2553109187473272}
      inter_leg: {phi_t_st: 0.2261162602119248, phi_il: 0.032087378704672286, phi_k_st: 0.09485337080852956, phi_k_sw: -0.08965542129588974, phi_a_st: 0.05338752593686978, dphi_il: -0.2967895830051643, bias: 0.7282356263127864}
      stance_knee: {phi_k_st: -0.08901915517485307, dphi_k_st: 0.009710154685873109, bias: 0.08444642861702396}
      swing_knee: {phi_k_sw: 0.05236543349788274, dphi_k_sw: -0.006053087881561753, bias: -0.11143772864278044}
      stance_ankle: {phi_b: -0.019747884113127098, phi_k_st: -0.0586025598026166, phi_a_st: 0.2105486957252446, phi_a_sw: 0.08737615825129147, dphi_t_st: 0.053634645297865734, dphi_il: 0.030119496537947328, dphi_k_st: -0.14259697946089833, dphi_a_st: 0.011946334894225662, dphi_a_sw: 0.04238108770791585, bias: -0.39231971758250855}
      swing_ankle: {phi_a_sw: -0.08941083202883385, dphi_a_sw: 0.11715257184914564, bias: -0.025427884308947983}
      hip_adduction: {phi_a_st: 0.10089231507605871, dphi_a_st: 0.016139247505460013, phi_roll: -0.019049935630277827, phi_yaw: -0.09258887231133109, phi_add: 0.0942170809993851, dphi_roll: 0.27380339277398286, dphi_yaw: 0.12735877896359363, dphi_add: 0.01957090282918226, bias: 0.1748981223438391}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9414460848988196, inter_leg: 1.1175343494436756, stance_knee: 1.0187516132846146, swing_knee: 1.0307199259131963, stance_ankle: 1.0303726531615027, swing_ankle: 0.9467729922726004, hip_adduction: 0.9600263405646299}
    pd_gains:
      upper_body: {kp: 36.885356278380634, kd: 1.0806080963948055}
      inter_leg: {kp: 28.04917648662406, kd: 0.27647035251761093}
      stance_knee: {kp: 39.62527934901597, kd: 1.2412449552362075}
      swing_knee: {kp: 2.67688689295054, kd: 0.054169431980343685}
      stance_ankle: {kp: 34.46287013542089, kd: 0.4783658575722809}
      swing_ankle: {kp: 6.641072723671729, kd: 0.4341920294710022}
      hip_adduction: {kp: 15.611753046893133, kd: 1.1622063453344769}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12431627885068805, phi_a_st: 0.1251698365391852, dphi_b: -0.17119361559254379, dphi_k_st: 0.047494443157536086, dphi_k_sw: 0.11086472421295293, dphi_a_st: -0.014630753670426204, bias: -0.2595700790685691}
      inter_leg: {phi_t_st: 0.1678923335757003, phi_il: 0.049783339607300574, phi_k_st: 0.06816673020344943, phi_k_sw: -0.062184016630677914, phi_a_st: 0.04669367534283984, dphi_il: -0.3364643401725422, bias: 0.75463978825853}
      stance_knee: {phi_k_st: -0.08905652595293974, dphi_k_st: -0.012183736984377871, bias: 0.05794557170653601}
      swing_knee: {phi_k_sw: 0.09904140692888638, dphi_k_sw: -0.004355590994276709, bias: -0.1107962508161084}
      stance_ankle: {phi_b: -0.036508501721309886, phi_k_st: -0.04349309521735906, phi_a_st: 0.21798055117348214, phi_a_sw: 0.08382901487563779, dphi_t_st: 0.06767917625287055, dphi_il: 0.03875593776231562, dphi_k_st: -0.13731296412344146, dphi_a_st: 0.022729012046635022, dphi_a_sw: 0.04449320307903006, bias: -0.423819062338925}
      swing_ankle: {phi_a_sw: -0.08799106477189947, dphi_a_sw: 0.11207158276041218, bias: 0.008492650159740971}
      hip_adduction: {phi_a_st: 0.1035194091599747, dphi_a_st: 0.007839186473487789, phi_roll: -0.005506948400253729, phi_yaw: -0.10399985103450238, phi_add: 0.08162922479771614, dphi_roll: 0.2874693288459973, dphi_yaw: 0.08276356445700717, dphi_add: 0.010817791791463438, bias: 0.18939969105869903}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300673718054968, inter_leg: 1.1164175032396606, stance_knee: 1.0792054483307096, swing_knee: 1.021223017466692, stance_ankle: 1.0146545360900021, swing_ankle: 0.9611675316136641, hip_adduction: 0.9959277579547766}
    pd_gains:
      upper_body: {kp: 36.837380118100086, kd: 1.067889955942811}
      inter_leg: {kp: 28.058106530236394, kd: 0.3198892554746738}
      stance_knee: {kp: 39.61046770992189, kd: 1.1969536980534057}
      swing_knee: {kp: 2.6115073255915284, kd: 0.05651867419299539}
      stance_ankle: {kp: 34.468152294377916, kd: 0.442870192516582}
      swing_ankle: {kp: 6.6337313102741025, kd: 0.3860989706952019}
      hip_adduction: {kp: 15.626310426734209, kd: 1.1374845805498113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1340503910479162, phi_a_st: 0.08961044511793542, dphi_b: -0.1760555786931303, dphi_k_st: 0.0653244667437572, dphi_k_sw: 0.11191604499566805, dphi_a_st: -0.015876867328741898, bias: -0.21802543424053492}
      inter_leg: {phi_t_st: 0.22521393116984104, phi_il: 0.011316763143342328, phi_k_st: 0.07783913190158315, phi_k_sw: -0.08595580545275919, phi_a_st: 0.034372785114587134, dphi_il: -0.3334491294341515, bias: 0.75368474325927}
      stance_knee: {phi_k_st: -0.12352900528018701, dphi_k_st: 0.010293259374592412, bias: 0.08693125538404001}
      swing_knee: {phi_k_sw: 0.08080373616588722, dphi_k_sw: -0.05110012408388952, bias: -0.11283003050458926}
      stance_ankle: {phi_b: -0.019863405306487995, phi_k_st: -0.052894096941091824, phi_a_st: 0.20787729330810803, phi_a_sw: 0.1279872345193856, dphi_t_st: 0.04109916232323018, dphi_il: 0.037188534345515015, dphi_k_st: -0.14151451644347912, dphi_a_st: 0.008783781413680738, dphi_a_sw: 0.03469080479954249, bias: -0.38275095944266424}
      swing_ankle: {phi_a_sw: -0.06835258742875301, dphi_a_sw: 0.13449869978054907, bias: -0.006134426440229063}
      hip_adduction: {phi_a_st: 0.09609444604996344, dphi_a_st: 0.03860193744694124, phi_roll: -0.002659416309294952, phi_yaw: -0.057794768122609454, phi_add: 0.11639399926323282, dphi_roll: 0.26297532932343165, dphi_yaw: 0.08429336924652475, dphi_add: 0.030433162227055777, bias: 0.1688611137425093}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9166911269301514, inter_leg: 1.1178294815981686, stance_knee: 1.079455027675491, swing_knee: 1.029007849984002, stance_ankle: 1.0212743591663505, swing_ankle: 0.9669187364252416, hip_adduction: 0.9918339499750024}
    pd_gains:
      upper_body: {kp: 36.836234785710786, kd: 1.08061612196967}
      inter_leg: {kp: 28.063204520360053, kd: 0.3207288978135515}
      stance_knee: {kp: 39.592049197337296, kd: 1.2069349900434214}
      swing_knee: {kp: 2.6673099471171042, kd: 0.02948111070817682}
      stance_ankle: {kp: 34.45458234565845, kd: 0.4306483275277866}
      swing_ankle: {kp: 6.629440034140348, kd: 0.4140925028021393}
      hip_adduction: {kp: 15.619660995456266, kd: 1.1399433723647834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13677933849218094, phi_a_st: 0.08657010058485512, dphi_b: -0.1780726636734792, dphi_k_st: 0.049512918611874526, dphi_k_sw: 0.11084207628674918, dphi_a_st: -0.016426009712715073, bias: -0.25998946631635883}
      inter_leg: {phi_t_st: 0.22451823862806702, phi_il: 0.004306311773897957, phi_k_st: 0.07402473173138849, phi_k_sw: -0.0853966841018132, phi_a_st: 0.06560363643521308, dphi_il: -0.3311758885346613, bias: 0.7473135131613186}
      stance_knee: {phi_k_st: -0.08112488027400695, dphi_k_st: 0.0033538909913217174, bias: 0.08840687974257537}
      swing_knee: {phi_k_sw: 0.075168377149732, dphi_k_sw: -0.02589953362905334, bias: -0.12268551730164584}
      stance_ankle: {phi_b: -0.005102008937779769, phi_k_st: -0.03181844143493066, phi_a_st: 0.19483006521203813, phi_a_sw: 0.1320323295277582, dphi_t_st: 0.05528613473385235, dphi_il: 0.04055593928049186, dphi_k_st: -0.12078112199062824, dphi_a_st: 0.012822747640789271, dphi_a_sw: 0.0323169471168894, bias: -0.4061472312855581}
      swing_ankle: {phi_a_sw: -0.07862703993984882, dphi_a_sw: 0.10870662370825428, bias: -0.012294088778752876}
      hip_adduction: {phi_a_st: 0.092399104358223, dphi_a_st: 0.002902088303678221, phi_roll: -0.017778713147975588, phi_yaw: -0.06615630612481231, phi_add: 0.10042581106757684, dphi_roll: 0.2950258660736404, dphi_yaw: 0.08282322476688261, dphi_add: 0.02797927419538278, bias: 0.17245920877802878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9113145395472562, inter_leg: 1.114674059977256, stance_knee: 1.0498406370440625, swing_knee: 1.013296292515013, stance_ankle: 1.0301435309924492, swing_ankle: 0.9642220329656246, hip_adduction: 1.0068165860577347}
    pd_gains:
      upper_body: {kp: 36.83970340198066, kd: 1.0784066265356638}
      inter_leg: {kp: 27.982933500382586, kd: 0.30464809877918947}
      stance_knee: {kp: 39.59711769633359, kd: 1.203026333846253}
      swing_knee: {kp: 2.689659681275997, kd: 0.06797731658957773}
      stance_ankle: {kp: 34.45157401530835, kd: 0.4728455097155626}
      swing_ankle: {kp: 6.663736956984561, kd: 0.3841901342079618}
      hip_adduction: {kp: 15.608011613933147, kd: 1.139813220732482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14077929956036414, phi_a_st: 0.08081978779592944, dphi_b: -0.18257451713480805, dphi_k_st: 0.05646742056779536, dphi_k_sw: 0.1093401936225034, dphi_a_st: -0.04623113025020887, bias: -0.24702386626355205}
      inter_leg: {phi_t_st: 0.22432109214805857, phi_il: 0.009777232640779194, phi_k_st: 0.07223910276142337, phi_k_sw: -0.10004052890893408, phi_a_st: 0.07638877351883427, dphi_il: -0.33368854930809316, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.07988884584141753, dphi_k_st: -0.0017758442343157282, bias: 0.07841085155801394}
      swing_knee: {phi_k_sw: 0.1141442615801579, dphi_k_sw: -0.05571398444598213, bias: -0.10199146300604454}
      stance_ankle: {phi_b: -0.0008593125443190353, phi_k_st: -0.038710748868161046, phi_a_st: 0.19848488506468626, phi_a_sw: 0.08249415535419487, dphi_t_st: 0.048545974987072575, dphi_il: 0.05603598840713915, dphi_k_st: -0.13851320588094976, dphi_a_st: 0.011983131658383534, dphi_a_sw: 0.027047867822803568, bias: -0.4022487908585415}
      swing_ankle: {phi_a_sw: -0.08934264996257794, dphi_a_sw: 0.10325452998678503, bias: -0.008374197815770437}
      hip_adduction: {phi_a_st: 0.10318879556462189, dphi_a_st: 0.007452918803400372, phi_roll: -0.029030606415912947, phi_yaw: -0.08141189359469869, phi_add: 0.09276570152863316, dphi_roll: 0.29944095029887785, dphi_yaw: 0.09404476607582925, dphi_add: 0.044341430063753705, bias: 0.18626704863786947}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262861965691469, inter_leg: 1.112410386700874, stance_knee: 1.0113999277394088, swing_knee: 1.0211034624681194, stance_ankle: 1.0209774153892166, swing_ankle: 0.9795054592935155, hip_adduction: 0.9867187060822057}
    pd_gains:
      upper_body: {kp: 36.858933665681235, kd: 1.0665955575502555}
      inter_leg: {kp: 28.042661080672254, kd: 0.2755884013831798}
      stance_knee: {kp: 39.60720312231752, kd: 1.2236280430909998}
      swing_knee: {kp: 2.6629044735617327, kd: 0.038745537553355705}
      stance_ankle: {kp: 34.44144930065911, kd: 0.4472060161500081}
      swing_ankle: {kp: 6.64024778749017, kd: 0.42518387737584623}
      hip_adduction: {kp: 15.636163884917515, kd: 1.1372510698237328}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1361167077242675, phi_a_st: 0.08483815097234258, dphi_b: -0.17819006552751307, dphi_k_st: 0.0703158769734222, dphi_k_sw: 0.08287134254606367, dphi_a_st: -0.019921446167446916, bias: -0.2622293080030563}
      inter_leg: {phi_t_st: 0.1954445089459766, phi_il: 0.010356385672207657, phi_k_st: 0.07200056644484763, phi_k_sw: -0.08396887900515264, phi_a_st: 0.07724627644285009, dphi_il: -0.3155462235933395, bias: 0.7378915348958466}
      stance_knee: {phi_k_st: -0.09647524889602085, dphi_k_st: 0.006301931954835043, bias: 0.09525399477956424}
      swing_knee: {phi_k_sw: 0.10119947336181888, dphi_k_sw: -0.03085993389087275, bias: -0.10775597564246951}
      stance_ankle: {phi_b: -0.046636260165864155, phi_k_st: -0.04954597381628818, phi_a_st: 0.20926259261573196, phi_a_sw: 0.11220965809722179, dphi_t_st: 0.05103472150301196, dphi_il: 0.04345843029391041, dphi_k_st: -0.12285139557450539, dphi_a_st: 0.019716632862826752, dphi_a_sw: 0.019106079915205652, bias: -0.39760153146117155}
      swing_ankle: {phi_a_sw: -0.09763215921488733, dphi_a_sw: 0.11495312456549474, bias: -0.01425187113929536}
      hip_adduction: {phi_a_st: 0.0915795763962036, dphi_a_st: -0.006775655621448876, phi_roll: -0.019795462729231196, phi_yaw: -0.09222131033617251, phi_add: 0.09497957021533275, dphi_roll: 0.27450081745350713, dphi_yaw: 0.08684609599091894, dphi_add: 0.04342676057928452, bias: 0.18122894212517546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9746884147650358, inter_leg: 1.1130634757633147, stance_knee: 1.0399691157570823, swing_knee: 1.0183909391806933, stance_ankle: 1.0202150167531603, swing_ankle: 0.9408761586818006, hip_adduction: 0.9905933237083816}
    pd_gains:
      upper_body: {kp: 36.85030566071201, kd: 1.080369054909565}
      inter_leg: {kp: 28.085722757130828, kd: 0.30635300129818355}
      stance_knee: {kp: 39.62680390165195, kd: 1.2174540102036344}
      swing_knee: {kp: 2.6368342990509976, kd: 0.05767308653885027}
      stance_ankle: {kp: 34.471411328705365, kd: 0.485418867891057}
      swing_ankle: {kp: 6.615591511163495, kd: 0.38558212638691586}
      hip_adduction: {kp: 15.645000528872718, kd: 1.15733007356726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14611166647073487, phi_a_st: 0.10230636508830047, dphi_b: -0.21394897379109712, dphi_k_st: 0.06106632065402642, dphi_k_sw: 0.11653042858919738, dphi_a_st: 0.01233799997708695, bias: -0.22532252805401265}
      inter_leg: {phi_t_st: 0.20652783871653202, phi_il: 0.03969461609852011, phi_k_st: 0.08809921160041642, phi_k_sw: -0.09395208650991228, phi_a_st: 0.0802746758799763, dphi_il: -0.30937247369217824, bias: 0.755440388796128}
      stance_knee: {phi_k_st: -0.09331512754557628, dphi_k_st: -0.009754008976088214, bias: 0.08410683588909232}
      swing_knee: {phi_k_sw: 0.06712240391604066, dphi_k_sw: -0.04234680242384669, bias: -0.11542634252532687}
      stance_ankle: {phi_b: -0.017159439026413533, phi_k_st: -0.0499419072349476, phi_a_st: 0.2261933957173216, phi_a_sw: 0.08609875484661977, dphi_t_st: 0.042291602619429026, dphi_il: 0.02901006435787923, dphi_k_st: -0.13799055693410284, dphi_a_st: 0.025571894557711687, dphi_a_sw: 0.026936367297049926, bias: -0.3757582378557999}
      swing_ankle: {phi_a_sw: -0.09721446172976542, dphi_a_sw: 0.11387163575379737, bias: -0.01531529244014601}
      hip_adduction: {phi_a_st: 0.10479238407352598, dphi_a_st: 0.015170828447238842, phi_roll: -0.025968462545434088, phi_yaw: -0.07518626236929067, phi_add: 0.09834499936775518, dphi_roll: 0.28425795473171683, dphi_yaw: 0.06761312909249893, dphi_add: 0.017461953723570324, bias: 0.19650057184818412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9058708322539213, inter_leg: 1.1204403009925235, stance_knee: 1.0450108210309168, swing_knee: 1.007392147266917, stance_ankle: 1.022909130504751, swing_ankle: 0.9622826593055513, hip_adduction: 0.9526201175155072}
    pd_gains:
      upper_body: {kp: 36.83271290798123, kd: 1.0820012644569514}
      inter_leg: {kp: 28.061862012957274, kd: 0.2581891775408127}
      stance_knee: {kp: 39.572420191463785, kd: 1.252498698077284}
      swing_knee: {kp: 2.6232547743708077, kd: 0.04846873720434623}
      stance_ankle: {kp: 34.46731452616802, kd: 0.5038860770376472}
      swing_ankle: {kp: 6.664983364314705, kd: 0.39670934064221086}
      hip_adduction: {kp: 15.628838436268929, kd: 1.171856888215492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13046006376004618, phi_a_st: 0.07531428752454797, dphi_b: -0.16904309388850625, dphi_k_st: 0.08511546164083676, dphi_k_sw: 0.11956191457921045, dphi_a_st: 0.006780404209091996, bias: -0.25119955456335225}
      inter_leg: {phi_t_st: 0.15099343514001728, phi_il: 0.020847649084217483, phi_k_st: 0.08941004162846035, phi_k_sw: -0.10449519106422411, phi_a_st: 0.06883151286219893, dphi_il: -0.3038979181376986, bias: 0.7124724150498442}
      stance_knee: {phi_k_st: -0.0906236052887475, dphi_k_st: 0.00288666424545282, bias: 0.07927804089363585}
      swing_knee: {phi_k_sw: 0.03965400647952497, dphi_k_sw: -0.04912086059115506, bias: -0.10750021165273475}
      stance_ankle: {phi_b: -0.02655848763290093, phi_k_st: -0.04413520975321247, phi_a_st: 0.2049690919392125, phi_a_sw: 0.07313129954638098, dphi_t_st: 0.053815752246068924, dphi_il: 0.025998673819882537, dphi_k_st: -0.17610665924812732, dphi_a_st: 0.016444567493645687, dphi_a_sw: 0.04777995523242089, bias: -0.3878589545683547}
      swing_ankle: {phi_a_sw: -0.07061842742542906, dphi_a_sw: 0.115780000928323, bias: 0.0009208365424004028}
      hip_adduction: {phi_a_st: 0.11792885836838578, dphi_a_st: 0.02241258786504254, phi_roll: -0.02427937575584584, phi_yaw: -0.07149271387973642, phi_add: 0.0969337811066142, dphi_roll: 0.2882144592816277, dphi_yaw: 0.12453926528519499, dphi_add: 0.015480781815084006, bias: 0.2071037615935458}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251463125150354, inter_leg: 1.0935605933714123, stance_knee: 1.0167625979549693, swing_knee: 1.0276056097758928, stance_ankle: 1.0154519767439572, swing_ankle: 0.9729194932456214, hip_adduction: 1.0267218726124911}
    pd_gains:
      upper_body: {kp: 36.850607723172786, kd: 1.0719296636045659}
      inter_leg: {kp: 28.087661260136024, kd: 0.3027480382627686}
      stance_knee: {kp: 39.61272222815847, kd: 1.2626928293593145}
      swing_knee: {kp: 2.614789229720844, kd: 0.04957929190260215}
      stance_ankle: {kp: 34.46788286298614, kd: 0.4767997022701783}
      swing_ankle: {kp: 6.647043444433286, kd: 0.42869653977617256}
      hip_adduction: {kp: 15.631473956665383, kd: 1.1482395349270842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1305944377353694, phi_a_st: 0.12437302399173177, dphi_b: -0.17640035755240627, dphi_k_st: 0.045990677422017456, dphi_k_sw: 0.11879494041399455, dphi_a_st: -0.05128741342711373, bias: -0.22458424786759607}
      inter_leg: {phi_t_st: 0.21732524586739435, phi_il: 0.04714370613776224, phi_k_st: 0.03709593172247745, phi_k_sw: -0.09250675828851063, phi_a_st: 0.03595412138924703, dphi_il: -0.34238907131858104, bias: 0.7504319501193923}
      stance_knee: {phi_k_st: -0.09583864756076904, dphi_k_st: -0.0014665743570230708, bias: 0.09116414203172815}
      swing_knee: {phi_k_sw: 0.12290426124573334, dphi_k_sw: -0.038160180186815745, bias: -0.11577535973755847}
      stance_ankle: {phi_b: -0.025709325614568623, phi_k_st: -0.05347504968752834, phi_a_st: 0.22122930556527032, phi_a_sw: 0.09982424609822291, dphi_t_st: 0.052134835261372095, dphi_il: 0.04020901583428741, dphi_k_st: -0.18309429457985826, dphi_a_st: 0.012272645397202119, dphi_a_sw: 0.034264804373736614, bias: -0.3859030164032985}
      swing_ankle: {phi_a_sw: -0.0836749778798566, dphi_a_sw: 0.11474444642122668, bias: -0.012696161464353893}
      hip_adduction: {phi_a_st: 0.14563433278917243, dphi_a_st: 0.008843053878536256, phi_roll: -0.023381250986388758, phi_yaw: -0.08176109293422638, phi_add: 0.08358588550149768, dphi_roll: 0.2869102174530968, dphi_yaw: 0.05811251534054506, dphi_add: 0.057020808229591, bias: 0.17155041672846602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9344809491763163, inter_leg: 1.0910149686540485, stance_knee: 1.0558387371402504, swing_knee: 1.0234986849518957, stance_ankle: 1.0269360360076436, swing_ankle: 0.9487755600938497, hip_adduction: 1.0279798298635852}
    pd_gains:
      upper_body: {kp: 36.8383230646624, kd: 1.0771400112225638}
      inter_leg: {kp: 28.070387723995136, kd: 0.30529189867939494}
      stance_knee: {kp: 39.611254453997944, kd: 1.206373219477981}
      swing_knee: {kp: 2.698533701166205, kd: 0.06908291592507426}
      stance_ankle: {kp: 34.46151958765612, kd: 0.4787875392607974}
      swing_ankle: {kp: 6.614738783773442, kd: 0.43855205891254667}
      hip_adduction: {kp: 15.605713565241864, kd: 1.1526451015974393}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16354857100261738, phi_a_st: 0.0847863928716357, dphi_b: -0.17693109363816448, dphi_k_st: 0.05670274239958127, dphi_k_sw: 0.11500891879422721, dphi_a_st: -0.008854716499883446, bias: -0.21789630867969204}
      inter_leg: {phi_t_st: 0.2237965081153326, phi_il: 0.05542331638628255, phi_k_st: 0.07679241265056429, phi_k_sw: -0.09083610491995144, phi_a_st: 0.07239575270076001, dphi_il: -0.3275941067914908, bias: 0.7495005421427031}
      stance_knee: {phi_k_st: -0.09107724376604766, dphi_k_st: 0.006351107815049117, bias: 0.08763030666869394}
      swing_knee: {phi_k_sw: 0.12194524842994305, dphi_k_sw: -0.05252339844013508, bias: -0.10272914212849019}
      stance_ankle: {phi_b: -0.0339772171444193, phi_k_st: -0.057025683014773114, phi_a_st: 0.19590114657222485, phi_a_sw: 0.10616601130952352, dphi_t_st: 0.05004653464208593, dphi_il: 0.05497162560236009, dphi_k_st: -0.1351480185584843, dphi_a_st: 0.016741434657449976, dphi_a_sw: 0.025372851566576857, bias: -0.40097109639824563}
      swing_ankle: {phi_a_sw: -0.09541194869741432, dphi_a_sw: 0.10502592158938362, bias: -0.017199629895684077}
      hip_adduction: {phi_a_st: 0.10177456428814063, dphi_a_st: 0.018340388307703473, phi_roll: -0.04591862113864992, phi_yaw: -0.10239340712069461, phi_add: 0.10698969282252575, dphi_roll: 0.3007089522091278, dphi_yaw: 0.0705264531803486, dphi_add: 0.024596324270904444, bias: 0.17306695504607927}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9660521633696779, inter_leg: 1.1198802814556976, stance_knee: 1.02318389960512, swing_knee: 1.0588484864357481, stance_ankle: 1.0239405574241676, swing_ankle: 0.9630512912530329, hip_adduction: 0.965982209302428}
    pd_gains:
      upper_body: {kp: 36.839415941957384, kd: 1.0991599256107092}
      inter_leg: {kp: 28.005663054991953, kd: 0.2560378965607877}
      stance_knee: {kp: 39.59337151645759, kd: 1.2399536777777933}
      swing_knee: {kp: 2.6156431340304893, kd: 0.04822044391871663}
      stance_ankle: {kp: 34.46631386632199, kd: 0.47969496776186404}
      swing_ankle: {kp: 6.621734730803802, kd: 0.4063877588159302}
      hip_adduction: {kp: 15.607688167463666, kd: 1.1683046880769536}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13860562787164413, phi_a_st: 0.08128221088999461, dphi_b: -0.18088070622034316, dphi_k_st: 0.06800946462344726, dphi_k_sw: 0.1145379525934034, dphi_a_st: 0.010925295002801231, bias: -0.24446903308560528}
      inter_leg: {phi_t_st: 0.1626400614179874, phi_il: 0.011843225627606964, phi_k_st: 0.0669823767778182, phi_k_sw: -0.06766153760109879, phi_a_st: 0.07625389668938644, dphi_il: -0.3545752171381238, bias: 0.7718809553568081}
      stance_knee: {phi_k_st: -0.08639582617650113, dphi_k_st: -0.006697103828701156, bias: 0.06237116239933968}
      swing_knee: {phi_k_sw: 0.10343473546055826, dphi_k_sw: -0.04509768428579712, bias: -0.09579835238245961}
      stance_ankle: {phi_b: -0.014380939471093838, phi_k_st: -0.04325096915191237, phi_a_st: 0.2238393425843461, phi_a_sw: 0.07822197995152676, dphi_t_st: 0.0405462886545155, dphi_il: 0.04078057869195799, dphi_k_st: -0.14376099461182498, dphi_a_st: 0.017846859650662645, dphi_a_sw: 0.03580943765312663, bias: -0.3779088186039852}
      swing_ankle: {phi_a_sw: -0.0856271406232527, dphi_a_sw: 0.10441765042362627, bias: 0.0021678618931969713}
      hip_adduction: {phi_a_st: 0.09316180085114399, dphi_a_st: -0.0007653037606561285, phi_roll: -0.017851172390125982, phi_yaw: -0.09903999725435553, phi_add: 0.1024597620484658, dphi_roll: 0.3102010544727162, dphi_yaw: 0.08998410201413568, dphi_add: 0.019773337446833822, bias: 0.1665186386970254}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222794195765621, inter_leg: 1.1195477535464584, stance_knee: 1.068165234320718, swing_knee: 1.0561161231928202, stance_ankle: 1.0290440559386644, swing_ankle: 0.9453550533084475, hip_adduction: 0.9918882322576758}
    pd_gains:
      upper_body: {kp: 36.833479507128494, kd: 1.0806284199827065}
      inter_leg: {kp: 27.982161073570442, kd: 0.3117521979909555}
      stance_knee: {kp: 39.58442173504194, kd: 1.1917728883200092}
      swing_knee: {kp: 2.667007523775158, kd: 0.06234648358918964}
      stance_ankle: {kp: 34.402794944725144, kd: 0.46741851679085955}
      swing_ankle: {kp: 6.668439173139262, kd: 0.4321275903189872}
      hip_adduction: {kp: 15.623468569137783, kd: 1.1474898435847924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1425756891450949, phi_a_st: 0.10137746915633633, dphi_b: -0.18882504018119636, dphi_k_st: 0.057686420882001294, dphi_k_sw: 0.10587581406345681, dphi_a_st: -0.041885630550719345, bias: -0.26066560495754443}
      inter_leg: {phi_t_st: 0.22376050598312938, phi_il: 0.019282797681801647, phi_k_st: 0.0922537720785725, phi_k_sw: -0.06793943306702108, phi_a_st: 0.08231183499093915, dphi_il: -0.33959135077219194, bias: 0.7491174265877346}
      stance_knee: {phi_k_st: -0.09056548803280814, dphi_k_st: 0.008859591706718286, bias: 0.0971964682118748}
      swing_knee: {phi_k_sw: 0.10925858807965885, dphi_k_sw: -0.04560756983304687, bias: -0.10134708265515917}
      stance_ankle: {phi_b: -0.004090896987804678, phi_k_st: -0.043829048313149176, phi_a_st: 0.2011872378025138, phi_a_sw: 0.11699868216334584, dphi_t_st: 0.03503753579596718, dphi_il: 0.044440528691577066, dphi_k_st: -0.1392779518664918, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.05004872802276838, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.08212696328312745, dphi_a_sw: 0.12017815770593471, bias: -0.001856466843215423}
      hip_adduction: {phi_a_st: 0.10874196301526479, dphi_a_st: 0.011043140205167962, phi_roll: -0.017213322532558844, phi_yaw: -0.09815215848884841, phi_add: 0.09741416903505484, dphi_roll: 0.27299752469509986, dphi_yaw: 0.09116742176302872, dphi_add: 0.0037961692657377155, bias: 0.1887640877046056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9565456341284091, inter_leg: 1.0969633001673635, stance_knee: 1.0094431256828584, swing_knee: 1.0309075378746522, stance_ankle: 1.0294032068530834, swing_ankle: 0.9470190590464798, hip_adduction: 0.9864091518954788}
    pd_gains:
      upper_body: {kp: 36.853124068317705, kd: 1.0705849879269602}
      inter_leg: {kp: 28.086425250454674, kd: 0.2981577080933151}
      stance_knee: {kp: 39.612773298637016, kd: 1.2555314018689716}
      swing_knee: {kp: 2.6382656166717253, kd: 0.06314194808094777}
      stance_ankle: {kp: 34.46658326607114, kd: 0.4814606310999901}
      swing_ankle: {kp: 6.614839408116946, kd: 0.4416327249085416}
      hip_adduction: {kp: 15.618333173268455, kd: 1.150456199776704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13961447317938114, phi_a_st: 0.12888125508250325, dphi_b: -0.17217252716985304, dphi_k_st: 0.045835218928249606, dphi_k_sw: 0.10183201810028887, dphi_a_st: 0.008119218118350043, bias: -0.21476473522061362}
      inter_leg: {phi_t_st: 0.22389954452461677, phi_il: 0.03873282679421276, phi_k_st: 0.0871272563054873, phi_k_sw: -0.09890694967786268, phi_a_st: 0.033512284720547875, dphi_il: -0.31686988558249674, bias: 0.7480277080579795}
      stance_knee: {phi_k_st: -0.0926331212687735, dphi_k_st: -0.006058583534857955, bias: 0.09121744283733105}
      swing_knee: {phi_k_sw: 0.11761502943307398, dphi_k_sw: -0.048640994855543636, bias: -0.11907955150917292}
      stance_ankle: {phi_b: -0.020637307538583866, phi_k_st: -0.056603028413219895, phi_a_st: 0.21461963820310914, phi_a_sw: 0.09669942482888617, dphi_t_st: 0.04114264877150328, dphi_il: 0.029981755176861538, dphi_k_st: -0.12778249046715445, dphi_a_st: 0.026017061153474658, dphi_a_sw: 0.025243007430982973, bias: -0.3857318472369312}
      swing_ankle: {phi_a_sw: -0.1072840613910615, dphi_a_sw: 0.12120247394001976, bias: -0.015735418519422017}
      hip_adduction: {phi_a_st: 0.09899437428327995, dphi_a_st: 0.0051921486290622135, phi_roll: -0.032592299647081886, phi_yaw: -0.07596428334303909, phi_add: 0.10893732942280983, dphi_roll: 0.28022838226537955, dphi_yaw: 0.06202255515594995, dphi_add: 0.004338428997264162, bias: 0.17721050990429849}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9223376743753439, inter_leg: 1.1241324788014393, stance_knee: 1.0283675533034469, swing_knee: 1.0359064041018968, stance_ankle: 1.029471572205772, swing_ankle: 0.9594807327052303, hip_adduction: 0.9441622690303714}
    pd_gains:
      upper_body: {kp: 36.83085688034812, kd: 1.0880873577841377}
      inter_leg: {kp: 27.98827861624375, kd: 0.2907622259756008}
      stance_knee: {kp: 39.598723990122515, kd: 1.2550226660690889}
      swing_knee: {kp: 2.6044657846198325, kd: 0.042166086095655156}
      stance_ankle: {kp: 34.460250466975076, kd: 0.47456727874763466}
      swing_ankle: {kp: 6.664667955388628, kd: 0.3966585654423362}
      hip_adduction: {kp: 15.624572607054095, kd: 1.1316883302833691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14328060234308795, phi_a_st: 0.09442886188325376, dphi_b: -0.17817510279280488, dphi_k_st: 0.05261517302241779, dphi_k_sw: 0.08911046305049916, dphi_a_st: -0.02128012872374844, bias: -0.2507948618911553}
      inter_leg: {phi_t_st: 0.21066149793685024, phi_il: 0.031032095668124437, phi_k_st: 0.09195126113245691, phi_k_sw: -0.08941232045198198, phi_a_st: 0.05388953404231578, dphi_il: -0.29630737312661354, bias: 0.7248734703908823}
      stance_knee: {phi_k_st: -0.08959424239206357, dphi_k_st: -0.0028721768846943076, bias: 0.08597303849843774}
      swing_knee: {phi_k_sw: 0.08046732674779115, dphi_k_sw: -0.06414874191298892, bias: -0.11245611364691671}
      stance_ankle: {phi_b: -0.029356719194765853, phi_k_st: -0.04723114247215714, phi_a_st: 0.20871850028848585, phi_a_sw: 0.08527518018813586, dphi_t_st: 0.0619715706388824, dphi_il: 0.052070006044281705, dphi_k_st: -0.17250958619535672, dphi_a_st: 0.018972994453956785, dphi_a_sw: 0.044823193975822316, bias: -0.39296675291955085}
      swing_ankle: {phi_a_sw: -0.09238308868679485, dphi_a_sw: 0.10791688914598915, bias: -0.000905116318503972}
      hip_adduction: {phi_a_st: 0.10138190454939201, dphi_a_st: 0.010227735896606539, phi_roll: -0.01467021817282294, phi_yaw: -0.09237989414042397, phi_add: 0.0891195346804418, dphi_roll: 0.2890764138368059, dphi_yaw: 0.09021451395943145, dphi_add: 0.013962010312346666, bias: 0.1682000092787817}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235434538574699, inter_leg: 1.1073175437766192, stance_knee: 1.0120967253457884, swing_knee: 1.0233905176559646, stance_ankle: 1.0220040546418034, swing_ankle: 0.9652881386162007, hip_adduction: 1.0294565519386478}
    pd_gains:
      upper_body: {kp: 36.88350266046914, kd: 1.080942348841868}
      inter_leg: {kp: 28.047930020726426, kd: 0.3019187527846394}
      stance_knee: {kp: 39.624445270425205, kd: 1.2265401259513402}
      swing_knee: {kp: 2.627184796939767, kd: 0.042661127880965447}
      stance_ankle: {kp: 34.43735893719144, kd: 0.48520188784971063}
      swing_ankle: {kp: 6.638285859058497, kd: 0.4013174084632494}
      hip_adduction: {kp: 15.637479955227725, kd: 1.1394503825656428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12906714560657984, phi_a_st: 0.11238335324274042, dphi_b: -0.17465019800934622, dphi_k_st: 0.054800289956805845, dphi_k_sw: 0.0775394808229637, dphi_a_st: -0.018705744071966506, bias: -0.260950111018224}
      inter_leg: {phi_t_st: 0.16549768773839438, phi_il: -0.0016469699700797256, phi_k_st: 0.05196622360380823, phi_k_sw: -0.0840159905897863, phi_a_st: 0.058017854814177684, dphi_il: -0.3392463100291218, bias: 0.7713192485808977}
      stance_knee: {phi_k_st: -0.08892798939302499, dphi_k_st: -0.0012584184707325214, bias: 0.08693125538404001}
      swing_knee: {phi_k_sw: 0.06328182331339531, dphi_k_sw: -0.04387145835561637, bias: -0.11213690979509462}
      stance_ankle: {phi_b: -0.014486172283306405, phi_k_st: -0.03770989921666399, phi_a_st: 0.20708932642720385, phi_a_sw: 0.10209020813490273, dphi_t_st: 0.046524711356905196, dphi_il: 0.03458039515052156, dphi_k_st: -0.18008046692606267, dphi_a_st: 0.02186478037814226, dphi_a_sw: 0.04390859915829185, bias: -0.40329583744933317}
      swing_ankle: {phi_a_sw: -0.08849329850910725, dphi_a_sw: 0.1105813221728968, bias: -0.01273584558144134}
      hip_adduction: {phi_a_st: 0.14354867591204945, dphi_a_st: 0.013020717048348281, phi_roll: -0.02011687225908041, phi_yaw: -0.09684901489438859, phi_add: 0.08521404483766938, dphi_roll: 0.2844039930196446, dphi_yaw: 0.09283263691808086, dphi_add: 0.062187875209252286, bias: 0.18331424451342257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324159260050555, inter_leg: 1.1304501696761038, stance_knee: 1.082570392472643, swing_knee: 1.0554654070459433, stance_ankle: 1.0218137070580975, swing_ankle: 0.9621175868461076, hip_adduction: 1.022543984940334}
    pd_gains:
      upper_body: {kp: 36.842278218647586, kd: 1.0860816668297533}
      inter_leg: {kp: 27.98706687494775, kd: 0.30464809877918947}
      stance_knee: {kp: 39.594388425322705, kd: 1.2136015917143943}
      swing_knee: {kp: 2.6509815422329486, kd: 0.06797731658957773}
      stance_ankle: {kp: 34.45157401530835, kd: 0.43538589212518763}
      swing_ankle: {kp: 6.672301274316372, kd: 0.42512175181341333}
      hip_adduction: {kp: 15.608011613933147, kd: 1.1392062303728434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14047779470408683, phi_a_st: 0.09135182300646394, dphi_b: -0.18287927714622904, dphi_k_st: 0.06864178122945452, dphi_k_sw: 0.1093401936225034, dphi_a_st: -0.025021881049072776, bias: -0.2520381976432658}
      inter_leg: {phi_t_st: 0.22432109214805857, phi_il: 0.014556270997186574, phi_k_st: 0.07313044692566097, phi_k_sw: -0.10004052890893408, phi_a_st: 0.058667051389938, dphi_il: -0.33079417663468225, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.07988884584141753, dphi_k_st: -0.0017758442343157282, bias: 0.07841085155801394}
      swing_knee: {phi_k_sw: 0.11661793991027154, dphi_k_sw: -0.05571398444598213, bias: -0.10741299159880265}
      stance_ankle: {phi_b: -0.020578567968902478, phi_k_st: -0.044743164055015036, phi_a_st: 0.2046681999168229, phi_a_sw: 0.13044805936405207, dphi_t_st: 0.04755027901105877, dphi_il: 0.05603598840713915, dphi_k_st: -0.12756083591811784, dphi_a_st: 0.011983131658383534, dphi_a_sw: 0.03323371190092578, bias: -0.4022487908585415}
      swing_ankle: {phi_a_sw: -0.09169296566472472, dphi_a_sw: 0.10809330813904354, bias: -0.008374197815770437}
      hip_adduction: {phi_a_st: 0.10512027163244284, dphi_a_st: 0.007452918803400372, phi_roll: -0.013981967189134508, phi_yaw: -0.08264778685814662, phi_add: 0.09276570152863316, dphi_roll: 0.29944095029887785, dphi_yaw: 0.09855873164034906, dphi_add: 0.07238823067629394, bias: 0.17375786988003886}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482264529160316, inter_leg: 1.0921567439402056, stance_knee: 1.0168610901363995, swing_knee: 1.024462785721091, stance_ankle: 1.0215245503935695, swing_ankle: 0.9472093379836376, hip_adduction: 0.9847248917452439}
    pd_gains:
      upper_body: {kp: 36.85302942997357, kd: 1.0792910637547188}
      inter_leg: {kp: 28.073407335364227, kd: 0.3058661676196149}
      stance_knee: {kp: 39.619389253748636, kd: 1.2184160904813495}
      swing_knee: {kp: 2.636950622157057, kd: 0.06559710617936643}
      stance_ankle: {kp: 34.46744029693949, kd: 0.48051985940420894}
      swing_ankle: {kp: 6.61347190287326, kd: 0.4358788170189462}
      hip_adduction: {kp: 15.639045646824087, kd: 1.1578228018273855}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14305386374976445, phi_a_st: 0.12506143841922887, dphi_b: -0.17494126672347793, dphi_k_st: 0.048222209166645914, dphi_k_sw: 0.10800626056043396, dphi_a_st: -0.050291896320030345, bias: -0.22092239431305627}
      inter_leg: {phi_t_st: 0.21730320515111187, phi_il: 0.00987222855725943, phi_k_st: 0.08391254263579524, phi_k_sw: -0.09662396569516976, phi_a_st: 0.07393819251795165, dphi_il: -0.30490211961927066, bias: 0.7508313644944428}
      stance_knee: {phi_k_st: -0.08783308911688392, dphi_k_st: -0.00500165762581312, bias: 0.09301693976246522}
      swing_knee: {phi_k_sw: 0.12597637859076743, dphi_k_sw: -0.051687228642721614, bias: -0.11905672441298318}
      stance_ankle: {phi_b: -0.025602649129174718, phi_k_st: -0.055579643646783736, phi_a_st: 0.21873767984401388, phi_a_sw: 0.09781767522152872, dphi_t_st: 0.04099335993880333, dphi_il: 0.035948476993526914, dphi_k_st: -0.17807879390101466, dphi_a_st: 0.028568313126350192, dphi_a_sw: 0.03092408513022583, bias: -0.38573069627519363}
      swing_ankle: {phi_a_sw: -0.09855483797611343, dphi_a_sw: 0.11607416786485275, bias: -0.019435322441207152}
      hip_adduction: {phi_a_st: 0.10064657072727955, dphi_a_st: 0.0099147595882481, phi_roll: -0.03146425641635205, phi_yaw: -0.07618871268942581, phi_add: 0.10128969300572249, dphi_roll: 0.2909459569538213, dphi_yaw: 0.09253670400948726, dphi_add: 0.013875544927238881, bias: 0.18353070510990066}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9217144428640759, inter_leg: 1.1272281803402917, stance_knee: 1.0383873725085973, swing_knee: 1.021075077344736, stance_ankle: 1.026534396705091, swing_ankle: 0.9740309524680718, hip_adduction: 0.9590058311801654}
    pd_gains:
      upper_body: {kp: 36.838941162591446, kd: 1.0854914148407688}
      inter_leg: {kp: 28.05755091863556, kd: 0.2637896119206817}
      stance_knee: {kp: 39.6343160547405, kd: 1.2006982072102041}
      swing_knee: {kp: 2.6120709801231254, kd: 0.05476632142737214}
      stance_ankle: {kp: 34.461320878113064, kd: 0.4394312661778824}
      swing_ankle: {kp: 6.622275162812856, kd: 0.38450012372836234}
      hip_adduction: {kp: 15.61116567370961, kd: 1.1768609335927018}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15785226258542168, phi_a_st: 0.08843835593026579, dphi_b: -0.18264464656991472, dphi_k_st: 0.06553989633896191, dphi_k_sw: 0.07674355231227536, dphi_a_st: -0.03978459208493124, bias: -0.2203426063076679}
      inter_leg: {phi_t_st: 0.22992007624989932, phi_il: 0.007330960764228293, phi_k_st: 0.07222200017796968, phi_k_sw: -0.05530468281921144, phi_a_st: 0.06271310406956902, dphi_il: -0.3342672413259319, bias: 0.7296619632780287}
      stance_knee: {phi_k_st: -0.10231353432047786, dphi_k_st: -0.021155302380711304, bias: 0.08825710225517432}
      swing_knee: {phi_k_sw: 0.11813420824034908, dphi_k_sw: -0.05547318553520815, bias: -0.10793317624374527}
      stance_ankle: {phi_b: 0.00737157017001955, phi_k_st: -0.04822325710397295, phi_a_st: 0.21123636887526778, phi_a_sw: 0.0693837436823894, dphi_t_st: 0.07292541321817914, dphi_il: 0.04653873521768692, dphi_k_st: -0.1803222697202936, dphi_a_st: 0.007986309566257177, dphi_a_sw: 0.03685456524733851, bias: -0.37941804139815727}
      swing_ankle: {phi_a_sw: -0.07007824338483373, dphi_a_sw: 0.107344662404894, bias: -0.01795925650392151}
      hip_adduction: {phi_a_st: 0.13087899242782092, dphi_a_st: 0.014502552192472658, phi_roll: -0.022266332399716603, phi_yaw: -0.08308953884862666, phi_add: 0.08108634559040094, dphi_roll: 0.27697822261257876, dphi_yaw: 0.09418701407613958, dphi_add: 0.01932485604830475, bias: 0.1682270949484739}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9702480059650461, inter_leg: 1.114279377483223, stance_knee: 1.0264730005563718, swing_knee: 1.0416652965650093, stance_ankle: 1.0204609848312514, swing_ankle: 0.9757890390715963, hip_adduction: 0.9841716368823934}
    pd_gains:
      upper_body: {kp: 36.82890939615257, kd: 1.0849556703422536}
      inter_leg: {kp: 28.06984813802874, kd: 0.3075463768419158}
      stance_knee: {kp: 39.592085949045156, kd: 1.2221348806042132}
      swing_knee: {kp: 2.644663245277122, kd: 0.048398674533585206}
      stance_ankle: {kp: 34.47994487257564, kd: 0.43996013721845645}
      swing_ankle: {kp: 6.641206200092952, kd: 0.4016432776230094}
      hip_adduction: {kp: 15.624273740465881, kd: 1.1583100963641777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12473521701248894, phi_a_st: 0.09975503661578065, dphi_b: -0.1705832342371965, dphi_k_st: 0.05906582200239128, dphi_k_sw: 0.08117910978026202, dphi_a_st: -0.04850142043865765, bias: -0.2484987968881902}
      inter_leg: {phi_t_st: 0.22838183948190297, phi_il: -0.005378603467371502, phi_k_st: 0.08097927664561229, phi_k_sw: -0.0822759351818581, phi_a_st: 0.05760053681928311, dphi_il: -0.3002640510853699, bias: 0.7470037620590269}
      stance_knee: {phi_k_st: -0.07496639282527572, dphi_k_st: -0.003513430431323094, bias: 0.08850300689312045}
      swing_knee: {phi_k_sw: 0.07304975061945196, dphi_k_sw: -0.031020036087316474, bias: -0.1117972687456264}
      stance_ankle: {phi_b: -0.019532820770326486, phi_k_st: -0.051490549028713424, phi_a_st: 0.20156334612117427, phi_a_sw: 0.10991059054097545, dphi_t_st: 0.036607681595206124, dphi_il: 0.050841893440850015, dphi_k_st: -0.17857384728001982, dphi_a_st: 0.01707451117223954, dphi_a_sw: 0.04119665728317187, bias: -0.3832711545879892}
      swing_ankle: {phi_a_sw: -0.07940881107718759, dphi_a_sw: 0.10566057184979602, bias: -0.01741591494601961}
      hip_adduction: {phi_a_st: 0.09819557349610707, dphi_a_st: -0.0016476428934353912, phi_roll: -0.031080688575605617, phi_yaw: -0.06694922013722887, phi_add: 0.10282414865039684, dphi_roll: 0.2831283438088472, dphi_yaw: 0.0967923596326567, dphi_add: 0.06236351251417077, bias: 0.18432980850264058}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269679809694028, inter_leg: 1.1154432758718391, stance_knee: 1.0168610901363995, swing_knee: 1.018228880750927, stance_ankle: 1.030853050243053, swing_ankle: 0.9472093379836376, hip_adduction: 0.9819559940120363}
    pd_gains:
      upper_body: {kp: 36.85405848619936, kd: 1.0763754541391892}
      inter_leg: {kp: 28.08244004136383, kd: 0.3058661676196149}
      stance_knee: {kp: 39.619389253748636, kd: 1.2041960466832338}
      swing_knee: {kp: 2.636789189968297, kd: 0.06170641899605856}
      stance_ankle: {kp: 34.43162842619908, kd: 0.48051985940420894}
      swing_ankle: {kp: 6.61347190287326, kd: 0.4186494816319333}
      hip_adduction: {kp: 15.618918230519844, kd: 1.1394503825656428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12133631086673764, phi_a_st: 0.12506143841922887, dphi_b: -0.18696553500464763, dphi_k_st: 0.048222209166645914, dphi_k_sw: 0.08335178569706117, dphi_a_st: -0.04452558304900296, bias: -0.21996964385796428}
      inter_leg: {phi_t_st: 0.21730320515111187, phi_il: -0.0019545855297985982, phi_k_st: 0.08391254263579524, phi_k_sw: -0.0840159905897863, phi_a_st: 0.03866820919443319, dphi_il: -0.32086914800085986, bias: 0.7508313644944428}
      stance_knee: {phi_k_st: -0.10481568771027831, dphi_k_st: -0.013032794760630868, bias: 0.08887868059175738}
      swing_knee: {phi_k_sw: 0.12597637859076743, dphi_k_sw: -0.0496104923017245, bias: -0.11905672441298318}
      stance_ankle: {phi_b: -0.015734238808246898, phi_k_st: -0.03937824552332617, phi_a_st: 0.21537090140763854, phi_a_sw: 0.07545085585513017, dphi_t_st: 0.04099335993880333, dphi_il: 0.053106041514852785, dphi_k_st: -0.18008046692606267, dphi_a_st: 0.023438082270877143, dphi_a_sw: 0.034325456452040104, bias: -0.38573069627519363}
      swing_ankle: {phi_a_sw: -0.09675604289058845, dphi_a_sw: 0.10691150974981176, bias: -0.008187777629560956}
      hip_adduction: {phi_a_st: 0.14038910345879196, dphi_a_st: 0.012765979391489327, phi_roll: -0.02059198044033586, phi_yaw: -0.07618871268942581, phi_add: 0.10690588532809721, dphi_roll: 0.28507364666409385, dphi_yaw: 0.06235789387546583, dphi_add: 0.015344626504000604, bias: 0.1813418331328702}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214515924595497, inter_leg: 1.1049396250773458, stance_knee: 1.015658051390406, swing_knee: 1.0322255387412875, stance_ankle: 1.0220609234044096, swing_ankle: 0.9538905701843584, hip_adduction: 1.0124121353298672}
    pd_gains:
      upper_body: {kp: 36.835949813993366, kd: 1.0836303634943047}
      inter_leg: {kp: 27.964667929693526, kd: 0.29944808619129315}
      stance_knee: {kp: 39.62227604157616, kd: 1.2182273137584416}
      swing_knee: {kp: 2.6610090418816705, kd: 0.04647517076496983}
      stance_ankle: {kp: 34.44091057008467, kd: 0.4410320917134141}
      swing_ankle: {kp: 6.646136851990598, kd: 0.42432092802285354}
      hip_adduction: {kp: 15.614616345531212, kd: 1.1502795969701753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13205247958261174, phi_a_st: 0.09809353457034424, dphi_b: -0.16569161468618182, dphi_k_st: 0.0540425766018263, dphi_k_sw: 0.06628615001319119, dphi_a_st: -0.014838675860764575, bias: -0.26661542480586814}
      inter_leg: {phi_t_st: 0.22199103466503586, phi_il: 0.04977042507923233, phi_k_st: 0.08389428048634866, phi_k_sw: -0.0845331738506371, phi_a_st: 0.05169886439761873, dphi_il: -0.34124750001486803, bias: 0.7535755221389292}
      stance_knee: {phi_k_st: -0.08798803278032372, dphi_k_st: 0.004357863604698889, bias: 0.08653670165686737}
      swing_knee: {phi_k_sw: 0.09262127831894668, dphi_k_sw: -0.030159787524598164, bias: -0.09397528843141667}
      stance_ankle: {phi_b: -0.019123166692848945, phi_k_st: -0.0322736000436362, phi_a_st: 0.20833989972266603, phi_a_sw: 0.10184466248798998, dphi_t_st: 0.07035935097924496, dphi_il: 0.046891003020507416, dphi_k_st: -0.13939077851769885, dphi_a_st: 0.02532429223566116, dphi_a_sw: 0.036245541090884764, bias: -0.38850919744013396}
      swing_ankle: {phi_a_sw: -0.09667852770660212, dphi_a_sw: 0.10972601783287075, bias: -0.01845934547378552}
      hip_adduction: {phi_a_st: 0.09943454568139742, dphi_a_st: 0.015887011162650552, phi_roll: -0.00757802357954444, phi_yaw: -0.07548045318533754, phi_add: 0.09734702230177608, dphi_roll: 0.28251171669373376, dphi_yaw: 0.09218506772672726, dphi_add: 0.013021308055563665, bias: 0.1713965655638841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9571348890378613, inter_leg: 1.1189532509181286, stance_knee: 1.0152560926779468, swing_knee: 1.0145003587215031, stance_ankle: 1.0227278188462372, swing_ankle: 0.9635000466195732, hip_adduction: 1.029065009940736}
    pd_gains:
      upper_body: {kp: 36.82820862175823, kd: 1.0806667302047244}
      inter_leg: {kp: 27.99268413553241, kd: 0.2914260954696984}
      stance_knee: {kp: 39.60465641620134, kd: 1.2245882921997528}
      swing_knee: {kp: 2.613831499743579, kd: 0.04230291740548099}
      stance_ankle: {kp: 34.440434882645064, kd: 0.4808013107795799}
      swing_ankle: {kp: 6.631681577244776, kd: 0.41305952617831815}
      hip_adduction: {kp: 15.618906351954546, kd: 1.1724500247049223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11954504978562717, phi_a_st: 0.1087739197554255, dphi_b: -0.17399685053175237, dphi_k_st: 0.08902576215726042, dphi_k_sw: 0.09092699314667319, dphi_a_st: -0.03832192553720424, bias: -0.24762427971514925}
      inter_leg: {phi_t_st: 0.219667181717542, phi_il: 0.026315298185265124, phi_k_st: 0.0726197801378891, phi_k_sw: -0.09318894997040071, phi_a_st: 0.07296492090905118, dphi_il: -0.31093880562355325, bias: 0.76059891515095}
      stance_knee: {phi_k_st: -0.08867047113874252, dphi_k_st: -0.010653282312814295, bias: 0.08700197685501725}
      swing_knee: {phi_k_sw: 0.09410575556622149, dphi_k_sw: -0.006184328070682592, bias: -0.11110798471429438}
      stance_ankle: {phi_b: -0.034278281793724545, phi_k_st: -0.043886654084782074, phi_a_st: 0.2026216007134927, phi_a_sw: 0.09617672504494194, dphi_t_st: 0.056729468599805884, dphi_il: 0.054394858236060925, dphi_k_st: -0.12590335767188457, dphi_a_st: 0.012042240805169814, dphi_a_sw: 0.04167397438869206, bias: -0.389132864924647}
      swing_ankle: {phi_a_sw: -0.10634046952886017, dphi_a_sw: 0.11085298511789289, bias: -0.01051081615378117}
      hip_adduction: {phi_a_st: 0.10783765101047198, dphi_a_st: 0.016785330122702877, phi_roll: -0.02333742364707619, phi_yaw: -0.08719997664309828, phi_add: 0.07846590713779711, dphi_roll: 0.2886978444761624, dphi_yaw: 0.1264868903616245, dphi_add: 0.06015709077747022, bias: 0.17364451887003987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219402354779896, inter_leg: 1.1195477535464584, stance_knee: 1.0628514099204185, swing_knee: 1.0561161231928202, stance_ankle: 1.031801200806419, swing_ankle: 0.9453550533084475, hip_adduction: 1.0194026695235423}
    pd_gains:
      upper_body: {kp: 36.83095066000478, kd: 1.0861635142138601}
      inter_leg: {kp: 27.982161073570442, kd: 0.30974932110134484}
      stance_knee: {kp: 39.586926079246055, kd: 1.2035142864742638}
      swing_knee: {kp: 2.6546221639690777, kd: 0.06234648358918964}
      stance_ankle: {kp: 34.43847369696133, kd: 0.4224684954047853}
      swing_ankle: {kp: 6.669934865092546, kd: 0.41532009999088754}
      hip_adduction: {kp: 15.608092795852603, kd: 1.1474898435847924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13990869453049554, phi_a_st: 0.10334086772895845, dphi_b: -0.18431412425976737, dphi_k_st: 0.057686420882001294, dphi_k_sw: 0.11338440415050291, dphi_a_st: -0.03483793274176606, bias: -0.26774369306569673}
      inter_leg: {phi_t_st: 0.22417929016811225, phi_il: 0.019282797681801647, phi_k_st: 0.08445039037904412, phi_k_sw: -0.11281569292562654, phi_a_st: 0.07172803574916686, dphi_il: -0.33959135077219194, bias: 0.766746306012363}
      stance_knee: {phi_k_st: -0.08441163504467142, dphi_k_st: 0.012641318143519039, bias: 0.09571329372572301}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.031479409718542094, bias: -0.08322589061183795}
      stance_ankle: {phi_b: -0.019538528464153545, phi_k_st: -0.043829048313149176, phi_a_st: 0.21144117602833648, phi_a_sw: 0.12896100687444548, dphi_t_st: 0.0422410953539261, dphi_il: 0.04050505745715354, dphi_k_st: -0.11936656925608556, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.041089637679939645, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.07998969735521647, dphi_a_sw: 0.09668721768094829, bias: -0.014092377904052347}
      hip_adduction: {phi_a_st: 0.0982064325919892, dphi_a_st: 0.01571198863419038, phi_roll: -0.017213322532558844, phi_yaw: -0.08310200384204575, phi_add: 0.09196992614450737, dphi_roll: 0.2868928412020099, dphi_yaw: 0.08308150462619357, dphi_add: 0.004810311694653929, bias: 0.15979761907871412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9574251980803565, inter_leg: 1.0978984907870444, stance_knee: 1.0143280679728015, swing_knee: 1.0177134906579257, stance_ankle: 1.018115561303096, swing_ankle: 0.9615520530733517, hip_adduction: 1.016980569583601}
    pd_gains:
      upper_body: {kp: 36.876357527600746, kd: 1.0926326093930314}
      inter_leg: {kp: 27.99081565847297, kd: 0.322447079028034}
      stance_knee: {kp: 39.62581239693687, kd: 1.2187775210732574}
      swing_knee: {kp: 2.6727604195843346, kd: 0.05095384946168184}
      stance_ankle: {kp: 34.4577620285512, kd: 0.48522730090892047}
      swing_ankle: {kp: 6.650282345818066, kd: 0.412198220878627}
      hip_adduction: {kp: 15.606375496688095, kd: 1.1615473590108194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12662919041918397, phi_a_st: 0.06988815017635172, dphi_b: -0.16833000427573724, dphi_k_st: 0.05209092951993723, dphi_k_sw: 0.08128733190709822, dphi_a_st: -0.017376746680056062, bias: -0.26002546968237295}
      inter_leg: {phi_t_st: 0.18273400700504006, phi_il: 0.04387159377202703, phi_k_st: 0.06125272732226311, phi_k_sw: -0.1023619372289003, phi_a_st: 0.047376159954429765, dphi_il: -0.31382780785120784, bias: 0.757734982125823}
      stance_knee: {phi_k_st: -0.08723250079836806, dphi_k_st: 0.007317935647086873, bias: 0.09083835734069243}
      swing_knee: {phi_k_sw: 0.12737036368836832, dphi_k_sw: -0.010681742119068836, bias: -0.12123952038059084}
      stance_ankle: {phi_b: -0.012515858162431701, phi_k_st: -0.055293846592710846, phi_a_st: 0.21332558670826893, phi_a_sw: 0.07273117418094444, dphi_t_st: 0.07387283878114805, dphi_il: 0.04041405869639669, dphi_k_st: -0.13467633495517276, dphi_a_st: 0.010156415773632506, dphi_a_sw: 0.03815702909141984, bias: -0.3978089606397187}
      swing_ankle: {phi_a_sw: -0.07279850658655602, dphi_a_sw: 0.11007998426248132, bias: -0.017925671462607477}
      hip_adduction: {phi_a_st: 0.10838143100184186, dphi_a_st: 0.0025615123821662194, phi_roll: -0.03250555921682064, phi_yaw: -0.0792948157653187, phi_add: 0.10310823576882255, dphi_roll: 0.2872849348607834, dphi_yaw: 0.09095317685414162, dphi_add: 0.00422460353895692, bias: 0.1969955119880532}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222794195765621, inter_leg: 1.116002351206953, stance_knee: 1.0720712956602714, swing_knee: 1.014946835008056, stance_ankle: 1.0290440559386644, swing_ankle: 0.9641588647478255, hip_adduction: 0.9918882322576758}
    pd_gains:
      upper_body: {kp: 36.833479507128494, kd: 1.0796480517145544}
      inter_leg: {kp: 27.994701878461196, kd: 0.2870275612084466}
      stance_knee: {kp: 39.598944353513645, kd: 1.2000686611649156}
      swing_knee: {kp: 2.6100759472507855, kd: 0.0412217205368203}
      stance_ankle: {kp: 34.43669703414901, kd: 0.46741851679085955}
      swing_ankle: {kp: 6.637220653912942, kd: 0.4321275903189872}
      hip_adduction: {kp: 15.624024340229369, kd: 1.1401577872568054}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14611370547199837, phi_a_st: 0.10137746915633633, dphi_b: -0.17666936719152587, dphi_k_st: 0.09912739464530938, dphi_k_sw: 0.10587581406345681, dphi_a_st: -0.03692342892647917, bias: -0.26066560495754443}
      inter_leg: {phi_t_st: 0.18592017424221124, phi_il: 0.016822394635748788, phi_k_st: 0.06875283089070194, phi_k_sw: -0.0920628677870046, phi_a_st: 0.07444165867005557, dphi_il: -0.31490851452753205, bias: 0.7491174265877346}
      stance_knee: {phi_k_st: -0.08627148117582273, dphi_k_st: 0.029971191481764033, bias: 0.09383785751674452}
      swing_knee: {phi_k_sw: 0.10925858807965885, dphi_k_sw: -0.011337997842698507, bias: -0.10134708265515917}
      stance_ankle: {phi_b: -0.004090896987804678, phi_k_st: -0.03895584567647022, phi_a_st: 0.2011872378025138, phi_a_sw: 0.10296619523118669, dphi_t_st: 0.046313692157245116, dphi_il: 0.044440528691577066, dphi_k_st: -0.12200679018026814, dphi_a_st: 0.01218640359711783, dphi_a_sw: 0.04172351838983076, bias: -0.3982757200095065}
      swing_ankle: {phi_a_sw: -0.10356897820077934, dphi_a_sw: 0.10829458099686869, bias: -0.001856466843215423}
      hip_adduction: {phi_a_st: 0.09633130903322407, dphi_a_st: 0.010376915868047995, phi_roll: -0.005611761671234559, phi_yaw: -0.08077297219267607, phi_add: 0.09741416903505484, dphi_roll: 0.2834284779903622, dphi_yaw: 0.12241873509384048, dphi_add: 0.0037961692657377155, bias: 0.1718374066027664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9355439984310918, inter_leg: 1.1231940579440352, stance_knee: 1.0262335342066577, swing_knee: 1.0532536278255893, stance_ankle: 1.0181425646595872, swing_ankle: 0.9709977463002952, hip_adduction: 1.0202326543472826}
    pd_gains:
      upper_body: {kp: 36.840199192700844, kd: 1.0818723026131953}
      inter_leg: {kp: 27.983260152722934, kd: 0.2956029631778799}
      stance_knee: {kp: 39.59170397899315, kd: 1.2137974104996088}
      swing_knee: {kp: 2.6615843730052355, kd: 0.06081576571972798}
      stance_ankle: {kp: 34.43415286288931, kd: 0.4289987533412988}
      swing_ankle: {kp: 6.637365374367816, kd: 0.40915966376410706}
      hip_adduction: {kp: 15.625300402104417, kd: 1.1306005345815695}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12456284620067803, phi_a_st: 0.09307577601362986, dphi_b: -0.18389221308234285, dphi_k_st: 0.05710662790065695, dphi_k_sw: 0.08497359828772123, dphi_a_st: -0.030737443266142812, bias: -0.2665279085198556}
      inter_leg: {phi_t_st: 0.22599272693478636, phi_il: 0.012695318295971592, phi_k_st: 0.07685274604599125, phi_k_sw: -0.11101789114816848, phi_a_st: 0.06445970878959054, dphi_il: -0.3347774991438259, bias: 0.7630857232580684}
      stance_knee: {phi_k_st: -0.08836630004111369, dphi_k_st: 0.011087646105649763, bias: 0.08625032902313194}
      swing_knee: {phi_k_sw: 0.06724785158032119, dphi_k_sw: -0.04862814679202229, bias: -0.0819237661363379}
      stance_ankle: {phi_b: -0.01326185828235508, phi_k_st: -0.047176708043571304, phi_a_st: 0.20531136345506104, phi_a_sw: 0.11800793046102978, dphi_t_st: 0.04643383823300916, dphi_il: 0.04322474901469392, dphi_k_st: -0.1314523775042283, dphi_a_st: 0.011453087793977324, dphi_a_sw: 0.03647749706046909, bias: -0.42115237441490355}
      swing_ankle: {phi_a_sw: -0.07179264704913448, dphi_a_sw: 0.10765963175834964, bias: 0.0024988519054456263}
      hip_adduction: {phi_a_st: 0.11216455580664662, dphi_a_st: 0.02219740331050934, phi_roll: -0.019955039280855208, phi_yaw: -0.08613715197103224, phi_add: 0.08837202063304656, dphi_roll: 0.29108946345897746, dphi_yaw: 0.0865885725614423, dphi_add: 0.008683471476807574, bias: 0.18602196951243452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219820822875288, inter_leg: 1.132437882079215, stance_knee: 1.0480371842702303, swing_knee: 1.0237528723995903, stance_ankle: 1.0309835201049926, swing_ankle: 0.9631166747603821, hip_adduction: 0.948049976492859}
    pd_gains:
      upper_body: {kp: 36.82895997700794, kd: 1.0862094104210753}
      inter_leg: {kp: 27.992369464037868, kd: 0.2596349421373209}
      stance_knee: {kp: 39.64520303788625, kd: 1.2046211350946094}
      swing_knee: {kp: 2.6213049475159798, kd: 0.037851173027313126}
      stance_ankle: {kp: 34.455064075085126, kd: 0.48308766925826063}
      swing_ankle: {kp: 6.672218228319752, kd: 0.3935063126006878}
      hip_adduction: {kp: 15.625237479347982, kd: 1.1759465344017728}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13896265976656016, phi_a_st: 0.09641848217411117, dphi_b: -0.18849667314596513, dphi_k_st: 0.06035530721567604, dphi_k_sw: 0.08101215503485693, dphi_a_st: -0.027482351005771125, bias: -0.21721734516770094}
      inter_leg: {phi_t_st: 0.21103877475241994, phi_il: 0.03020774065061586, phi_k_st: 0.06762474164934644, phi_k_sw: -0.08863880907334126, phi_a_st: 0.06607680993169025, dphi_il: -0.3188999703637354, bias: 0.7251556178436444}
      stance_knee: {phi_k_st: -0.07667794946761775, dphi_k_st: -0.0016135514740089354, bias: 0.08782464582839805}
      swing_knee: {phi_k_sw: 0.10589851519874702, dphi_k_sw: -0.0573272714236707, bias: -0.11100238744540067}
      stance_ankle: {phi_b: -0.025198422639360486, phi_k_st: -0.03938916236473603, phi_a_st: 0.2190723832869005, phi_a_sw: 0.09414027190052779, dphi_t_st: 0.0661634421893196, dphi_il: 0.058055734547400276, dphi_k_st: -0.18012412275547493, dphi_a_st: 0.01651433030949752, dphi_a_sw: 0.03684082123065256, bias: -0.3871993059037368}
      swing_ankle: {phi_a_sw: -0.07046807157913361, dphi_a_sw: 0.10303607044349805, bias: -0.016703259398615923}
      hip_adduction: {phi_a_st: 0.12479806439073561, dphi_a_st: 0.009248315181562678, phi_roll: -0.013852240285754176, phi_yaw: -0.09204465565139061, phi_add: 0.09517685898441129, dphi_roll: 0.28510382012664315, dphi_yaw: 0.09112222756347695, dphi_add: 0.012886378130721146, bias: 0.17015623771463373}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9660521633696779, inter_leg: 1.1174945127478213, stance_knee: 1.02318389960512, swing_knee: 1.0701143510585196, stance_ankle: 1.025488170624234, swing_ankle: 0.9554441650022362, hip_adduction: 0.965982209302428}
    pd_gains:
      upper_body: {kp: 36.85925935801608, kd: 1.0991599256107092}
      inter_leg: {kp: 28.05599940173402, kd: 0.2837898401670388}
      stance_knee: {kp: 39.5956820332374, kd: 1.2399536777777933}
      swing_knee: {kp: 2.6101987886758136, kd: 0.04822044391871663}
      stance_ankle: {kp: 34.46631386632199, kd: 0.47969496776186404}
      swing_ankle: {kp: 6.621734730803802, kd: 0.4063877588159302}
      hip_adduction: {kp: 15.607688167463666, kd: 1.1683046880769536}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13860562787164413, phi_a_st: 0.09806892513618844, dphi_b: -0.18088070622034316, dphi_k_st: 0.05372405961797674, dphi_k_sw: 0.1145379525934034, dphi_a_st: -0.04810120033348482, bias: -0.24446903308560528}
      inter_leg: {phi_t_st: 0.1626400614179874, phi_il: 0.005763774908781586, phi_k_st: 0.0669823767778182, phi_k_sw: -0.06766153760109879, phi_a_st: 0.04761969305929824, dphi_il: -0.3545752171381238, bias: 0.7361981444320735}
      stance_knee: {phi_k_st: -0.10433486390770334, dphi_k_st: -0.006697103828701156, bias: 0.06237116239933968}
      swing_knee: {phi_k_sw: 0.10343473546055826, dphi_k_sw: -0.017981192534444027, bias: -0.10987469928847003}
      stance_ankle: {phi_b: -0.03152111793961041, phi_k_st: -0.03533719289798465, phi_a_st: 0.2238393425843461, phi_a_sw: 0.07822197995152676, dphi_t_st: 0.0405462886545155, dphi_il: 0.04078057869195799, dphi_k_st: -0.14376099461182498, dphi_a_st: 0.017846859650662645, dphi_a_sw: 0.03580943765312663, bias: -0.42192418986851027}
      swing_ankle: {phi_a_sw: -0.09001743200745112, dphi_a_sw: 0.11158898430063444, bias: 0.0021678618931969713}
      hip_adduction: {phi_a_st: 0.13405893928059595, dphi_a_st: 0.03702025194808114, phi_roll: -0.013514065256774508, phi_yaw: -0.09903999725435553, phi_add: 0.08055136591464633, dphi_roll: 0.30464320172467, dphi_yaw: 0.07955022525098615, dphi_add: -0.0034636519449138966, bias: 0.19305425291269235}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358662942657381, inter_leg: 1.1189142470145321, stance_knee: 1.0662024113012691, swing_knee: 1.0660443744876926, stance_ankle: 1.0288571819207184, swing_ankle: 0.9439757870209295, hip_adduction: 1.024608630916683}
    pd_gains:
      upper_body: {kp: 36.836106124298986, kd: 1.089528889469553}
      inter_leg: {kp: 27.991021743453008, kd: 0.301335574443378}
      stance_knee: {kp: 39.58288660876694, kd: 1.2122123770303155}
      swing_knee: {kp: 2.668716996451696, kd: 0.07071091261274808}
      stance_ankle: {kp: 34.43812532452296, kd: 0.4192934876603347}
      swing_ankle: {kp: 6.664683371582413, kd: 0.4178132859949002}
      hip_adduction: {kp: 15.609990797047644, kd: 1.151849340279059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1303400032718371, phi_a_st: 0.10496194256801314, dphi_b: -0.19027777397727083, dphi_k_st: 0.06580191752216616, dphi_k_sw: 0.11683059442801898, dphi_a_st: -0.030691703884709584, bias: -0.2545425702188706}
      inter_leg: {phi_t_st: 0.22653934381515708, phi_il: 0.009295479551437688, phi_k_st: 0.0950762013763995, phi_k_sw: -0.10491504122381673, phi_a_st: 0.07013586567096758, dphi_il: -0.34587395801934123, bias: 0.7627825597536799}
      stance_knee: {phi_k_st: -0.0804451771105336, dphi_k_st: 0.005017550852937841, bias: 0.09821705310873308}
      swing_knee: {phi_k_sw: 0.07008137030424372, dphi_k_sw: -0.03178612551824429, bias: -0.08922035187417976}
      stance_ankle: {phi_b: -0.0072790975692352275, phi_k_st: -0.0369733495467643, phi_a_st: 0.21171004240408609, phi_a_sw: 0.1309930837948369, dphi_t_st: 0.03423607529036887, dphi_il: 0.03797679931461533, dphi_k_st: -0.12646896036876099, dphi_a_st: 0.008458849078657894, dphi_a_sw: 0.037254418355967545, bias: -0.4232042972249339}
      swing_ankle: {phi_a_sw: -0.06688571346240092, dphi_a_sw: 0.0981581191030774, bias: -0.013352800636426142}
      hip_adduction: {phi_a_st: 0.10312876877005216, dphi_a_st: 0.021682200017562242, phi_roll: -0.027228674995395767, phi_yaw: -0.07657583749594489, phi_add: 0.08839252103503485, dphi_roll: 0.29237057873337885, dphi_yaw: 0.08101639643672827, dphi_add: -0.0007149899606467332, bias: 0.16540037997281182}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9705044216437246, inter_leg: 1.1285464079394207, stance_knee: 1.0406008864577645, swing_knee: 1.018155352395513, stance_ankle: 1.024732045783117, swing_ankle: 0.9645271448659278, hip_adduction: 0.9493435641769549}
    pd_gains:
      upper_body: {kp: 36.85302942997357, kd: 1.0792910637547188}
      inter_leg: {kp: 28.055868397380717, kd: 0.26211289109740127}
      stance_knee: {kp: 39.631133257228235, kd: 1.2184160904813495}
      swing_knee: {kp: 2.636950622157057, kd: 0.06559710617936643}
      stance_ankle: {kp: 34.4647455411711, kd: 0.4343179978071481}
      swing_ankle: {kp: 6.616228197419849, kd: 0.38884756740970516}
      hip_adduction: {kp: 15.639045646824087, kd: 1.1717908289560155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1483627400936046, phi_a_st: 0.08932760049726758, dphi_b: -0.18696553500464763, dphi_k_st: 0.05471179063975035, dphi_k_sw: 0.07780418465012683, dphi_a_st: -0.050291896320030345, bias: -0.23198977793410938}
      inter_leg: {phi_t_st: 0.22013508320370326, phi_il: 0.00987222855725943, phi_k_st: 0.06821968931144723, phi_k_sw: -0.09569679626473675, phi_a_st: 0.06548264332647512, dphi_il: -0.32397065588157725, bias: 0.7356978155268459}
      stance_knee: {phi_k_st: -0.08783308911688392, dphi_k_st: -0.004906775787813606, bias: 0.08887868059175738}
      swing_knee: {phi_k_sw: 0.07121994764533086, dphi_k_sw: -0.036412770444792915, bias: -0.10625914795593562}
      stance_ankle: {phi_b: -0.025602649129174718, phi_k_st: -0.055579643646783736, phi_a_st: 0.20583078722230275, phi_a_sw: 0.09127955488020796, dphi_t_st: 0.06798745024996694, dphi_il: 0.04764177582183196, dphi_k_st: -0.18008046692606267, dphi_a_st: 0.028568313126350192, dphi_a_sw: 0.03710540508738064, bias: -0.3784356047365267}
      swing_ankle: {phi_a_sw: -0.09855483797611343, dphi_a_sw: 0.10882531453119602, bias: -0.019435322441207152}
      hip_adduction: {phi_a_st: 0.1257618478188385, dphi_a_st: 0.015665738044186618, phi_roll: -0.017299275157108197, phi_yaw: -0.0735585706808965, phi_add: 0.10128969300572249, dphi_roll: 0.2671539363670971, dphi_yaw: 0.09253670400948726, dphi_add: 0.013875544927238881, bias: 0.18353070510990066}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238993332005849, inter_leg: 1.1138879489793392, stance_knee: 1.0334669686258084, swing_knee: 1.0192166708144563, stance_ankle: 1.0203800675695673, swing_ankle: 0.9840942244945878, hip_adduction: 1.0085314185288408}
    pd_gains:
      upper_body: {kp: 36.84684766700489, kd: 1.0806284199827065}
      inter_leg: {kp: 27.982161073570442, kd: 0.31951849997873205}
      stance_knee: {kp: 39.58442173504194, kd: 1.202392890114138}
      swing_knee: {kp: 2.667007523775158, kd: 0.06234648358918964}
      stance_ankle: {kp: 34.43847369696133, kd: 0.4289608634630876}
      swing_ankle: {kp: 6.631029857691148, kd: 0.3877010475438642}
      hip_adduction: {kp: 15.612093053838453, kd: 1.1474898435847924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13204022614152006, phi_a_st: 0.0919512113302217, dphi_b: -0.18882504018119636, dphi_k_st: 0.05473895042506935, dphi_k_sw: 0.0867177872855619, dphi_a_st: -0.03483793274176606, bias: -0.2170536595547402}
      inter_leg: {phi_t_st: 0.22376050598312938, phi_il: 0.009451375820223559, phi_k_st: 0.0922537720785725, phi_k_sw: -0.048988354795712626, phi_a_st: 0.07330864634370998, dphi_il: -0.32211807544005333, bias: 0.7488707124764796}
      stance_knee: {phi_k_st: -0.11705840001658374, dphi_k_st: 0.03557984413436443, bias: 0.07819130819314456}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.046982250128949035, bias: -0.08322589061183795}
      stance_ankle: {phi_b: -0.02229459807197544, phi_k_st: -0.043829048313149176, phi_a_st: 0.20378399488825918, phi_a_sw: 0.08158356042827365, dphi_t_st: 0.07107103493973146, dphi_il: 0.06084243068032414, dphi_k_st: -0.13109875537256852, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.041089637679939645, bias: -0.37674351402981704}
      swing_ankle: {phi_a_sw: -0.07529498195402932, dphi_a_sw: 0.09530153919091207, bias: -0.021148629819026495}
      hip_adduction: {phi_a_st: 0.10874196301526479, dphi_a_st: 0.01571198863419038, phi_roll: -0.017213322532558844, phi_yaw: -0.08735744132734788, phi_add: 0.083327762001357, dphi_roll: 0.27617765076546785, dphi_yaw: 0.08308150462619357, dphi_add: -0.0002803596686460205, bias: 0.1927505550384881}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9076308111776658, inter_leg: 1.1366373673205303, stance_knee: 1.0546351287215414, swing_knee: 1.0529948154038158, stance_ankle: 1.027069790775428, swing_ankle: 0.9383212430732845, hip_adduction: 1.0261028957693528}
    pd_gains:
      upper_body: {kp: 36.837960576374336, kd: 1.0829227465373594}
      inter_leg: {kp: 27.984824734533127, kd: 0.30423140582561525}
      stance_knee: {kp: 39.58996832393314, kd: 1.2064927550740447}
      swing_knee: {kp: 2.630897163238231, kd: 0.06967611197270582}
      stance_ankle: {kp: 34.39280922093755, kd: 0.433562569710891}
      swing_ankle: {kp: 6.660566331377384, kd: 0.4243776542988406}
      hip_adduction: {kp: 15.610257972439024, kd: 1.1545146987769863}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13403892362285708, phi_a_st: 0.07780066169961226, dphi_b: -0.18390951729649932, dphi_k_st: 0.05418704954884527, dphi_k_sw: 0.10113759376816016, dphi_a_st: -0.04120757130630565, bias: -0.24783894692172745}
      inter_leg: {phi_t_st: 0.22979497710744892, phi_il: 0.008372001110404372, phi_k_st: 0.08574450219647066, phi_k_sw: -0.09966046995555226, phi_a_st: 0.0828360108643735, dphi_il: -0.33793698241218856, bias: 0.7676641366358989}
      stance_knee: {phi_k_st: -0.0867537368596608, dphi_k_st: 0.026118075914253233, bias: 0.0659573428697045}
      swing_knee: {phi_k_sw: 0.11417462100331824, dphi_k_sw: -0.06596886183598488, bias: -0.11141640306219901}
      stance_ankle: {phi_b: -0.018698543662515995, phi_k_st: -0.0329776620098922, phi_a_st: 0.1907191259272684, phi_a_sw: 0.0799969577436101, dphi_t_st: 0.05295288201006936, dphi_il: 0.05396615825576825, dphi_k_st: -0.13688372827470616, dphi_a_st: 0.012009286803930413, dphi_a_sw: 0.027614347548060213, bias: -0.399380912842371}
      swing_ankle: {phi_a_sw: -0.09129698986981709, dphi_a_sw: 0.09855367454942797, bias: -0.0014564139088135588}
      hip_adduction: {phi_a_st: 0.09423978833169527, dphi_a_st: 0.006887433208034368, phi_roll: -0.027073333058181194, phi_yaw: -0.09220990222706836, phi_add: 0.09751015433306742, dphi_roll: 0.30203602297565807, dphi_yaw: 0.09998816273740571, dphi_add: 0.012250859906750922, bias: 0.16220046200708463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.917731470653706, inter_leg: 1.11471424806012, stance_knee: 1.0728002983831022, swing_knee: 1.0214584704610885, stance_ankle: 1.0277145575933613, swing_ankle: 0.9424416492633765, hip_adduction: 0.9967846467055642}
    pd_gains:
      upper_body: {kp: 36.83681219216661, kd: 1.0747778947875049}
      inter_leg: {kp: 28.069059845455946, kd: 0.28561656410625635}
      stance_knee: {kp: 39.62533042749982, kd: 1.1931525125799876}
      swing_knee: {kp: 2.6120258274464896, kd: 0.03869176293609381}
      stance_ankle: {kp: 34.404284216739335, kd: 0.45866363571199176}
      swing_ankle: {kp: 6.6137031203684815, kd: 0.38659245027005396}
      hip_adduction: {kp: 15.64827219726553, kd: 1.159302201289319}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14808271322318442, phi_a_st: 0.09537273950136553, dphi_b: -0.1815649431900725, dphi_k_st: 0.09637025618556215, dphi_k_sw: 0.1060282523583577, dphi_a_st: -0.045115401549751244, bias: -0.26093939724516557}
      inter_leg: {phi_t_st: 0.20479274155532096, phi_il: 0.008663168978548406, phi_k_st: 0.08802195614766115, phi_k_sw: -0.06352955163454502, phi_a_st: 0.07345587095644966, dphi_il: -0.304452013581381, bias: 0.7301041178824741}
      stance_knee: {phi_k_st: -0.08363674175875024, dphi_k_st: -0.01076526172587768, bias: 0.08595943154453772}
      swing_knee: {phi_k_sw: 0.07628568358623515, dphi_k_sw: -0.04399596443334593, bias: -0.09978688240742671}
      stance_ankle: {phi_b: -0.017218947384281983, phi_k_st: -0.04800087017542144, phi_a_st: 0.20888050097480917, phi_a_sw: 0.12255955167810878, dphi_t_st: 0.049287657905447764, dphi_il: 0.03269019406019488, dphi_k_st: -0.1750418408433732, dphi_a_st: 0.00518375313621557, dphi_a_sw: 0.047447534943821895, bias: -0.3943355095527001}
      swing_ankle: {phi_a_sw: -0.08147724357859591, dphi_a_sw: 0.12296127150161225, bias: -0.0038549114944657773}
      hip_adduction: {phi_a_st: 0.10112944924002298, dphi_a_st: 0.014674400388822728, phi_roll: -0.013025645275724411, phi_yaw: -0.07391809282049921, phi_add: 0.09448758919755658, dphi_roll: 0.26817515712412743, dphi_yaw: 0.093118866126252, dphi_add: 0.007287904014183439, bias: 0.19141902232345445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9673697936377296, inter_leg: 1.111770902107562, stance_knee: 1.0175653623807215, swing_knee: 1.0168052798473266, stance_ankle: 1.0327594398995263, swing_ankle: 0.9684273258153434, hip_adduction: 0.9843675017759004}
    pd_gains:
      upper_body: {kp: 36.854040572962084, kd: 1.07505063142945}
      inter_leg: {kp: 28.06725442739867, kd: 0.3138198258529158}
      stance_knee: {kp: 39.60435821946422, kd: 1.2210847640743656}
      swing_knee: {kp: 2.648378909931053, kd: 0.053009931718519664}
      stance_ankle: {kp: 34.444885933268395, kd: 0.4346782605406832}
      swing_ankle: {kp: 6.612784008668817, kd: 0.39487962439937524}
      hip_adduction: {kp: 15.6392144422972, kd: 1.1342865126088995}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12550550151647366, phi_a_st: 0.09713271380348812, dphi_b: -0.21375442125872623, dphi_k_st: 0.049332881624538104, dphi_k_sw: 0.10622723224781576, dphi_a_st: -0.044226828249268255, bias: -0.2180991997067925}
      inter_leg: {phi_t_st: 0.21998213589075893, phi_il: -0.009224626186835155, phi_k_st: 0.08251074537991655, phi_k_sw: -0.10234323002007437, phi_a_st: 0.06264172392100896, dphi_il: -0.2987861251214853, bias: 0.7409970164896891}
      stance_knee: {phi_k_st: -0.09281315782865171, dphi_k_st: -0.009617022883401272, bias: 0.0748602261705661}
      swing_knee: {phi_k_sw: 0.07505696012067176, dphi_k_sw: -0.03267825968099644, bias: -0.1038175906554659}
      stance_ankle: {phi_b: -0.01432001741301447, phi_k_st: -0.04030216354313233, phi_a_st: 0.20139379772812313, phi_a_sw: 0.07080086204371491, dphi_t_st: 0.054190798252661106, dphi_il: 0.05375937246763798, dphi_k_st: -0.17722604906249473, dphi_a_st: 0.030219956077922366, dphi_a_sw: 0.034974468135654, bias: -0.36303643084602616}
      swing_ankle: {phi_a_sw: -0.10112835727180246, dphi_a_sw: 0.11114916515817877, bias: -0.016345521271033444}
      hip_adduction: {phi_a_st: 0.1481592427675181, dphi_a_st: 0.01499989000703093, phi_roll: -0.026067906059251834, phi_yaw: -0.0790546281852878, phi_add: 0.10670630674217699, dphi_roll: 0.296001778375445, dphi_yaw: 0.09674815864303954, dphi_add: 0.006364723978567792, bias: 0.1930257487464319}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9362722298604763, inter_leg: 1.1308222384584745, stance_knee: 1.0785443321427655, swing_knee: 1.0614218117820577, stance_ankle: 1.0149304443971259, swing_ankle: 0.9668015958275228, hip_adduction: 1.024478331725321}
    pd_gains:
      upper_body: {kp: 36.84344333217465, kd: 1.0823832659375634}
      inter_leg: {kp: 27.979468948572844, kd: 0.2938907904487362}
      stance_knee: {kp: 39.59023556260193, kd: 1.2129150142037513}
      swing_knee: {kp: 2.6524355384465124, kd: 0.05464229995028403}
      stance_ankle: {kp: 34.43672525955232, kd: 0.4371775685023446}
      swing_ankle: {kp: 6.669098460690646, kd: 0.4191754233902892}
      hip_adduction: {kp: 15.62839686800273, kd: 1.136651993007659}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14906942578251786, phi_a_st: 0.09350550851548091, dphi_b: -0.17484078961268668, dphi_k_st: 0.06596278735949476, dphi_k_sw: 0.07774881851094038, dphi_a_st: -0.025413609633394812, bias: -0.2372085041990422}
      inter_leg: {phi_t_st: 0.24092166786140826, phi_il: 0.007773464039899916, phi_k_st: 0.0787606732413226, phi_k_sw: -0.08597777281311698, phi_a_st: 0.05525328278945221, dphi_il: -0.3283621344121481, bias: 0.7653102853958494}
      stance_knee: {phi_k_st: -0.07827169155298858, dphi_k_st: 0.0013964847246129806, bias: 0.0626315079850596}
      swing_knee: {phi_k_sw: 0.08594330056066532, dphi_k_sw: -0.01488665833846408, bias: -0.10713019960512085}
      stance_ankle: {phi_b: -0.01827013594572415, phi_k_st: -0.04397690884969993, phi_a_st: 0.20850911800569905, phi_a_sw: 0.12580781421288398, dphi_t_st: 0.05226154937866588, dphi_il: 0.04506744739236317, dphi_k_st: -0.12741677074154972, dphi_a_st: 0.010174652182582396, dphi_a_sw: 0.03597509852123693, bias: -0.39167999234852396}
      swing_ankle: {phi_a_sw: -0.0734606852616481, dphi_a_sw: 0.1067972074756744, bias: -0.0013167939051196874}
      hip_adduction: {phi_a_st: 0.10256619954499985, dphi_a_st: 0.013533386158311863, phi_roll: -0.010352350924196806, phi_yaw: -0.08059790440610856, phi_add: 0.09486612256738985, dphi_roll: 0.28364796182646174, dphi_yaw: 0.09008582598488568, dphi_add: 0.07551634410225479, bias: 0.17394489116034476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9317328022525269, inter_leg: 1.090740670751772, stance_knee: 1.0091626398643874, swing_knee: 1.0320160248626373, stance_ankle: 1.0219927915486284, swing_ankle: 0.9485908009802423, hip_adduction: 0.9841703807978384}
    pd_gains:
      upper_body: {kp: 36.8462784490085, kd: 1.0706683397260934}
      inter_leg: {kp: 28.081923775693973, kd: 0.3025375720347496}
      stance_knee: {kp: 39.61835469015033, kd: 1.2542456278547596}
      swing_knee: {kp: 2.6385133936097565, kd: 0.07804009099195247}
      stance_ankle: {kp: 34.47950309829895, kd: 0.49746173269775434}
      swing_ankle: {kp: 6.5969761689094435, kd: 0.43255251513850584}
      hip_adduction: {kp: 15.616827706329078, kd: 1.1495250209619348}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1626003777601699, phi_a_st: 0.11789893844348974, dphi_b: -0.17111655391566763, dphi_k_st: 0.04149794905842385, dphi_k_sw: 0.11737507950649498, dphi_a_st: -0.0013049651209185737, bias: -0.21907046622864382}
      inter_leg: {phi_t_st: 0.21887868710885816, phi_il: 0.04777671569139515, phi_k_st: 0.07298680067430563, phi_k_sw: -0.10630922054046817, phi_a_st: 0.04535421734633188, dphi_il: -0.3259279618723794, bias: 0.7486876226851815}
      stance_knee: {phi_k_st: -0.08030607549142654, dphi_k_st: -0.004372115628082105, bias: 0.08678308344976979}
      swing_knee: {phi_k_sw: 0.11925733505962234, dphi_k_sw: -0.055479732671935074, bias: -0.1265914042395463}
      stance_ankle: {phi_b: -0.02691715566284985, phi_k_st: -0.0481697285856112, phi_a_st: 0.21311871892556272, phi_a_sw: 0.10130070511994185, dphi_t_st: 0.03627349824812221, dphi_il: 0.04532095936281323, dphi_k_st: -0.14219130473987648, dphi_a_st: 0.038468478432321956, dphi_a_sw: 0.03165631510726888, bias: -0.3988508487532389}
      swing_ankle: {phi_a_sw: -0.09893232226807307, dphi_a_sw: 0.11226209839449645, bias: -0.02869449525202557}
      hip_adduction: {phi_a_st: 0.0934477742680308, dphi_a_st: 0.0075406817419221405, phi_roll: -0.04157876123671571, phi_yaw: -0.0719931660996795, phi_add: 0.10572634297771591, dphi_roll: 0.28233929671574237, dphi_yaw: 0.06784876856594131, dphi_add: 0.009653058677469325, bias: 0.17420144672531757}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9482264529160316, inter_leg: 1.0909656264367853, stance_knee: 1.0203647342722242, swing_knee: 1.0221437255108126, stance_ankle: 1.0193624231579839, swing_ankle: 0.9535487247803958, hip_adduction: 0.9758681586885024}
    pd_gains:
      upper_body: {kp: 36.851240149691776, kd: 1.0763754541391892}
      inter_leg: {kp: 28.08244004136383, kd: 0.30131058708974556}
      stance_knee: {kp: 39.618372065450814, kd: 1.2530177437623888}
      swing_knee: {kp: 2.636789189968297, kd: 0.06170641899605856}
      stance_ankle: {kp: 34.46721663844069, kd: 0.48051985940420894}
      swing_ankle: {kp: 6.61347190287326, kd: 0.4358788170189462}
      hip_adduction: {kp: 15.613291498935252, kd: 1.1510210404684822}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14305386374976445, phi_a_st: 0.12506143841922887, dphi_b: -0.17494126672347793, dphi_k_st: 0.048222209166645914, dphi_k_sw: 0.11272112075213331, dphi_a_st: 0.004794989315682875, bias: -0.22092239431305627}
      inter_leg: {phi_t_st: 0.21730320515111187, phi_il: 0.04785735322055724, phi_k_st: 0.08391254263579524, phi_k_sw: -0.09758123912109803, phi_a_st: 0.04101357003135737, dphi_il: -0.31838232556442075, bias: 0.7508313644944428}
      stance_knee: {phi_k_st: -0.09611486097063703, dphi_k_st: -0.007032988718048038, bias: 0.09301693976246522}
      swing_knee: {phi_k_sw: 0.11898913533305233, dphi_k_sw: -0.05706177179964634, bias: -0.12805528906241737}
      stance_ankle: {phi_b: -0.015734238808246898, phi_k_st: -0.051578202403064606, phi_a_st: 0.21410735666112957, phi_a_sw: 0.09781767522152872, dphi_t_st: 0.04099335993880333, dphi_il: 0.037897897059921956, dphi_k_st: -0.13697505473544774, dphi_a_st: 0.02658158426653936, dphi_a_sw: 0.03092408513022583, bias: -0.38573069627519363}
      swing_ankle: {phi_a_sw: -0.0945426652409013, dphi_a_sw: 0.10623054511793371, bias: -0.02821474987185446}
      hip_adduction: {phi_a_st: 0.09559079624989295, dphi_a_st: 0.0099147595882481, phi_roll: -0.037094126869001334, phi_yaw: -0.07618871268942581, phi_add: 0.10690588532809721, dphi_roll: 0.2815643713227124, dphi_yaw: 0.06640006004128719, dphi_add: 0.0058898772307950644, bias: 0.18179048704773543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280113084560289, inter_leg: 1.1081305855398595, stance_knee: 1.0751821014327632, swing_knee: 1.0161775697887587, stance_ankle: 1.0292619679443762, swing_ankle: 0.9676400359237498, hip_adduction: 0.9896638737039192}
    pd_gains:
      upper_body: {kp: 36.84186626745745, kd: 1.102879786356306}
      inter_leg: {kp: 27.976621247507907, kd: 0.2883582737241688}
      stance_knee: {kp: 39.587060037119834, kd: 1.206034308483707}
      swing_knee: {kp: 2.6118279506728626, kd: 0.04819858127849365}
      stance_ankle: {kp: 34.40162581926268, kd: 0.4648392750747054}
      swing_ankle: {kp: 6.638789897156364, kd: 0.43778797044111606}
      hip_adduction: {kp: 15.616947214974928, kd: 1.13355298673637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14638410532160936, phi_a_st: 0.10345749423578851, dphi_b: -0.17795007110209668, dphi_k_st: 0.09454464490378824, dphi_k_sw: 0.10545229327147644, dphi_a_st: -0.03909203758893529, bias: -0.2676319406881629}
      inter_leg: {phi_t_st: 0.21085533959653427, phi_il: 0.011725725808616586, phi_k_st: 0.06347807328882611, phi_k_sw: -0.06648209522163398, phi_a_st: 0.07438635912798434, dphi_il: -0.32468551059079637, bias: 0.7422224238408033}
      stance_knee: {phi_k_st: -0.08839267119570354, dphi_k_st: 0.032611889069083064, bias: 0.09317637679792634}
      swing_knee: {phi_k_sw: 0.11538116126038557, dphi_k_sw: -0.04514699528692863, bias: -0.10262189051816267}
      stance_ankle: {phi_b: -0.003318240156153793, phi_k_st: -0.0529426759016366, phi_a_st: 0.20300895744578168, phi_a_sw: 0.1163885602628764, dphi_t_st: 0.04177452444752589, dphi_il: 0.0481022608652859, dphi_k_st: -0.1446240092907449, dphi_a_st: 0.0015651010860763131, dphi_a_sw: 0.049829715604680004, bias: -0.39959256775280044}
      swing_ankle: {phi_a_sw: -0.07948930084045573, dphi_a_sw: 0.12300060848026279, bias: -0.0031991838021442377}
      hip_adduction: {phi_a_st: 0.10741706454843056, dphi_a_st: 0.004158523643884667, phi_roll: -0.005926067147999872, phi_yaw: -0.1010135737525851, phi_add: 0.09426453230931808, dphi_roll: 0.26960733322498215, dphi_yaw: 0.0937859007690138, dphi_add: 0.008508406064860318, bias: 0.19393005961604537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9239292113928095, inter_leg: 1.1146078545571312, stance_knee: 1.0512426461951947, swing_knee: 1.0302972012478182, stance_ankle: 1.039212330980199, swing_ankle: 0.9730797881107567, hip_adduction: 1.0022829241236966}
    pd_gains:
      upper_body: {kp: 36.82575257405944, kd: 1.09878030921434}
      inter_leg: {kp: 27.979343614866924, kd: 0.29266412299276773}
      stance_knee: {kp: 39.61421528634917, kd: 1.205560846310028}
      swing_knee: {kp: 2.626316581100262, kd: 0.04738236383003955}
      stance_ankle: {kp: 34.4607689909371, kd: 0.4742569812909414}
      swing_ankle: {kp: 6.672065436179576, kd: 0.4047352147210529}
      hip_adduction: {kp: 15.612972323252878, kd: 1.177254906679271}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12203304095830757, phi_a_st: 0.08109143335334651, dphi_b: -0.19010085970589785, dphi_k_st: 0.060057000717335135, dphi_k_sw: 0.12842206674237755, dphi_a_st: -0.03479290878478479, bias: -0.2599684144591775}
      inter_leg: {phi_t_st: 0.18346494269280694, phi_il: 0.0416893154606834, phi_k_st: 0.04209634563266991, phi_k_sw: -0.055071374667568083, phi_a_st: 0.06827108147902183, dphi_il: -0.3003345865598774, bias: 0.7505645507390747}
      stance_knee: {phi_k_st: -0.08656884781773438, dphi_k_st: 0.026891332624312852, bias: 0.11261549379954215}
      swing_knee: {phi_k_sw: 0.051208772673440386, dphi_k_sw: -0.04844100086473533, bias: -0.10448942161103959}
      stance_ankle: {phi_b: -0.03423629816176824, phi_k_st: -0.05152087620052227, phi_a_st: 0.2103107080927474, phi_a_sw: 0.07956182575607838, dphi_t_st: 0.04746160317380631, dphi_il: 0.03948784977597718, dphi_k_st: -0.17104224061420092, dphi_a_st: 0.013104210334935135, dphi_a_sw: 0.031804126011337495, bias: -0.40225878575707696}
      swing_ankle: {phi_a_sw: -0.07286613738016046, dphi_a_sw: 0.10833391750222131, bias: -0.028223533631038338}
      hip_adduction: {phi_a_st: 0.11045075842485305, dphi_a_st: 0.004674396709902562, phi_roll: -0.03955642760846868, phi_yaw: -0.06360609059191258, phi_add: 0.09752741777528882, dphi_roll: 0.28978052656287867, dphi_yaw: 0.10665125993838938, dphi_add: 0.03485244145067133, bias: 0.2010880360083412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671687589794334, inter_leg: 1.1226131487417053, stance_knee: 1.0274301067128324, swing_knee: 1.0647029882756134, stance_ankle: 1.0267001320685105, swing_ankle: 0.9612847745527008, hip_adduction: 0.9649044709684639}
    pd_gains:
      upper_body: {kp: 36.8512008315852, kd: 1.1071853616082967}
      inter_leg: {kp: 28.05403435766184, kd: 0.280700843891063}
      stance_knee: {kp: 39.59441546268535, kd: 1.2311114879225462}
      swing_knee: {kp: 2.6102759438333565, kd: 0.04596375533165928}
      stance_ankle: {kp: 34.46639007131152, kd: 0.47240694957001417}
      swing_ankle: {kp: 6.619097605631091, kd: 0.39896525441341796}
      hip_adduction: {kp: 15.606273208779204, kd: 1.1711196232972552}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13364357945810088, phi_a_st: 0.09838120700297423, dphi_b: -0.17780019259032548, dphi_k_st: 0.051980366736062954, dphi_k_sw: 0.11407154815490252, dphi_a_st: -0.04071865264064102, bias: -0.24051293423056683}
      inter_leg: {phi_t_st: 0.15942907596490877, phi_il: 0.005522023527826168, phi_k_st: 0.07736757880342834, phi_k_sw: -0.06476315395203236, phi_a_st: 0.048711920095918286, dphi_il: -0.36352375879484194, bias: 0.736589633558668}
      stance_knee: {phi_k_st: -0.09733794119169058, dphi_k_st: -0.009334826218301936, bias: 0.06547842325279103}
      swing_knee: {phi_k_sw: 0.09676484028002225, dphi_k_sw: -0.02645545755161998, bias: -0.109191751260681}
      stance_ankle: {phi_b: -0.03266869385412205, phi_k_st: -0.031661679456971785, phi_a_st: 0.22390349710465524, phi_a_sw: 0.07871556767475613, dphi_t_st: 0.027068763043211964, dphi_il: 0.04207355350028398, dphi_k_st: -0.15012950946353623, dphi_a_st: 0.011854717626054102, dphi_a_sw: 0.03291297799521996, bias: -0.4268559104588598}
      swing_ankle: {phi_a_sw: -0.07938889818206887, dphi_a_sw: 0.11543421838266273, bias: 0.0011361572933227967}
      hip_adduction: {phi_a_st: 0.1320797012893699, dphi_a_st: 0.030817143902174805, phi_roll: -0.02009704176738618, phi_yaw: -0.09416968572609291, phi_add: 0.07730240279320678, dphi_roll: 0.30546823771273485, dphi_yaw: 0.08275289287240291, dphi_add: 0.0035911407550551886, bias: 0.19137202333103925}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211266181290012, inter_leg: 1.1086570849303126, stance_knee: 1.0214489809717178, swing_knee: 1.0169713693961742, stance_ankle: 1.0247921289279756, swing_ankle: 0.9588986453395972, hip_adduction: 1.0109920657441729}
    pd_gains:
      upper_body: {kp: 36.85468983725777, kd: 1.0952240134178657}
      inter_leg: {kp: 27.976380083063518, kd: 0.2858541978678386}
      stance_knee: {kp: 39.58902706141142, kd: 1.2497882601722707}
      swing_knee: {kp: 2.641633312015288, kd: 0.05390645590405915}
      stance_ankle: {kp: 34.460175766208586, kd: 0.4796430346487665}
      swing_ankle: {kp: 6.679003649038704, kd: 0.4350308593443917}
      hip_adduction: {kp: 15.607959295627488, kd: 1.1423943264718797}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12230925780524984, phi_a_st: 0.10859382617484417, dphi_b: -0.18170831657471043, dphi_k_st: 0.05587138824500548, dphi_k_sw: 0.1142633551176634, dphi_a_st: -0.022861990860131635, bias: -0.264339867358096}
      inter_leg: {phi_t_st: 0.22145673709512212, phi_il: 0.05518489940639111, phi_k_st: 0.0735647857747367, phi_k_sw: -0.0937908160830145, phi_a_st: 0.059024515335477486, dphi_il: -0.29265468063557054, bias: 0.7616901702027905}
      stance_knee: {phi_k_st: -0.08595930307783499, dphi_k_st: -0.0055360588144992805, bias: 0.09232905784742478}
      swing_knee: {phi_k_sw: 0.13030393853335404, dphi_k_sw: -0.04079669853069197, bias: -0.09741649118111388}
      stance_ankle: {phi_b: -0.035926648620545905, phi_k_st: -0.05729135073634922, phi_a_st: 0.20999447743678754, phi_a_sw: 0.11228399741459277, dphi_t_st: 0.04032641467538359, dphi_il: 0.035600093768910386, dphi_k_st: -0.18314514840398197, dphi_a_st: 0.03563199009620125, dphi_a_sw: 0.018008402302466663, bias: -0.3908203089566047}
      swing_ankle: {phi_a_sw: -0.09028040585936542, dphi_a_sw: 0.1044478326057592, bias: -0.03221948838888337}
      hip_adduction: {phi_a_st: 0.09455737509110883, dphi_a_st: -0.003098048393959502, phi_roll: -0.02476713984463355, phi_yaw: -0.07182114849703244, phi_add: 0.10467744557306523, dphi_roll: 0.28081646581368686, dphi_yaw: 0.10566718795912641, dphi_add: 0.0038954058249173733, bias: 0.18528873956733363}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255158699840643, inter_leg: 1.1147224475414361, stance_knee: 1.0393278699004014, swing_knee: 1.0175150580582326, stance_ankle: 1.0116704369496103, swing_ankle: 0.9839470261549406, hip_adduction: 1.0076788705718882}
    pd_gains:
      upper_body: {kp: 36.85545326878526, kd: 1.0824387224428893}
      inter_leg: {kp: 27.98679011863588, kd: 0.31440693211057913}
      stance_knee: {kp: 39.61421943197201, kd: 1.1998774203838027}
      swing_knee: {kp: 2.6681063544582213, kd: 0.05123931402237433}
      stance_ankle: {kp: 34.478793019445774, kd: 0.47964976466325887}
      swing_ankle: {kp: 6.625840636737387, kd: 0.39170522789882484}
      hip_adduction: {kp: 15.588300869356507, kd: 1.144890996729509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15567732286426997, phi_a_st: 0.07953911148478461, dphi_b: -0.17252765821019403, dphi_k_st: 0.05677767800836868, dphi_k_sw: 0.09247027119779296, dphi_a_st: -0.05529203870067459, bias: -0.21686821234972958}
      inter_leg: {phi_t_st: 0.21558512557052312, phi_il: 0.0030324961044430852, phi_k_st: 0.05908254126071969, phi_k_sw: -0.05331543070002181, phi_a_st: 0.037300368482913994, dphi_il: -0.31652227529789756, bias: 0.7433333587323602}
      stance_knee: {phi_k_st: -0.12182117829771535, dphi_k_st: 0.038020913389771434, bias: 0.08043218070432336}
      swing_knee: {phi_k_sw: 0.10642623051984292, dphi_k_sw: -0.043261017233287895, bias: -0.09368631447690949}
      stance_ankle: {phi_b: -0.019038119612700577, phi_k_st: -0.03393374723568659, phi_a_st: 0.2075462875958668, phi_a_sw: 0.08369112448581216, dphi_t_st: 0.07542505263940236, dphi_il: 0.05705278983487699, dphi_k_st: -0.13530780618811644, dphi_a_st: 0.02468651826265231, dphi_a_sw: 0.03817010230139445, bias: -0.3682519032772121}
      swing_ankle: {phi_a_sw: -0.0887683413241452, dphi_a_sw: 0.1008753883331098, bias: 0.005344417768940325}
      hip_adduction: {phi_a_st: 0.09007919073185007, dphi_a_st: 0.013468966808512693, phi_roll: -0.018339286873860543, phi_yaw: -0.09616784270416769, phi_add: 0.08662808924405595, dphi_roll: 0.26526432400521194, dphi_yaw: 0.0953924499338662, dphi_add: 0.025847858933545242, bias: 0.19292222623181582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324159260050555, inter_leg: 1.111434238418551, stance_knee: 1.0152911659842425, swing_knee: 1.034640141015732, stance_ankle: 1.0258384817885757, swing_ankle: 0.9669844443662945, hip_adduction: 1.0242851018218542}
    pd_gains:
      upper_body: {kp: 36.84257640985472, kd: 1.0941583369101118}
      inter_leg: {kp: 27.98706687494775, kd: 0.30464809877918947}
      stance_knee: {kp: 39.594388425322705, kd: 1.2085198775306576}
      swing_knee: {kp: 2.608576735261357, kd: 0.06797731658957773}
      stance_ankle: {kp: 34.45157401530835, kd: 0.4738887367007761}
      swing_ankle: {kp: 6.674648906439453, kd: 0.42512175181341333}
      hip_adduction: {kp: 15.608011613933147, kd: 1.1350295280026816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12449412907262108, phi_a_st: 0.09135182300646394, dphi_b: -0.18666348609801253, dphi_k_st: 0.059934861258417446, dphi_k_sw: 0.07255644732699855, dphi_a_st: -0.027736280241423824, bias: -0.26081973075345005}
      inter_leg: {phi_t_st: 0.2197027297931182, phi_il: 0.04851749527073348, phi_k_st: 0.07223910276142337, phi_k_sw: -0.10004052890893408, phi_a_st: 0.07638877351883427, dphi_il: -0.3400433178860038, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.07988884584141753, dphi_k_st: -0.0017758442343157282, bias: 0.07841085155801394}
      swing_knee: {phi_k_sw: 0.10610846148272483, dphi_k_sw: -0.05571398444598213, bias: -0.10741299159880265}
      stance_ankle: {phi_b: -0.020578567968902478, phi_k_st: -0.054440492547694376, phi_a_st: 0.2046681999168229, phi_a_sw: 0.08785914020293441, dphi_t_st: 0.052916193600524505, dphi_il: 0.05603598840713915, dphi_k_st: -0.1255635402805762, dphi_a_st: 0.012909784926241072, dphi_a_sw: 0.028679613900809746, bias: -0.39930874814595313}
      swing_ankle: {phi_a_sw: -0.09169296566472472, dphi_a_sw: 0.10534936261268976, bias: -0.0006041345954754035}
      hip_adduction: {phi_a_st: 0.10454775622007922, dphi_a_st: 0.0071860722338555625, phi_roll: -0.029030606415912947, phi_yaw: -0.07332267629990513, phi_add: 0.09276570152863316, dphi_roll: 0.28144481669556387, dphi_yaw: 0.10179234005127905, dphi_add: 0.01440754215505797, bias: 0.18822297472475147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9584910940912632, inter_leg: 1.114275548497929, stance_knee: 1.0156837880081522, swing_knee: 1.0149212139571928, stance_ankle: 1.0250457401098747, swing_ankle: 0.9641588647478255, hip_adduction: 1.0231635338465697}
    pd_gains:
      upper_body: {kp: 36.842278218647586, kd: 1.0860816668297533}
      inter_leg: {kp: 27.983448434468183, kd: 0.29597248442132607}
      stance_knee: {kp: 39.598944353513645, kd: 1.2136015917143943}
      swing_knee: {kp: 2.6509815422329486, kd: 0.046699701829350404}
      stance_ankle: {kp: 34.430737964236116, kd: 0.44278439751543647}
      swing_ankle: {kp: 6.632395310868715, kd: 0.4226447395107602}
      hip_adduction: {kp: 15.624024340229369, kd: 1.1809448029498453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14611370547199837, phi_a_st: 0.08756492038600923, dphi_b: -0.17666936719152587, dphi_k_st: 0.06864178122945452, dphi_k_sw: 0.08088607330718259, dphi_a_st: -0.03692342892647917, bias: -0.2638425116926191}
      inter_leg: {phi_t_st: 0.2361380025426963, phi_il: 0.022596219912635905, phi_k_st: 0.07313044692566097, phi_k_sw: -0.0808755540371917, phi_a_st: 0.058667051389938, dphi_il: -0.33079417663468225, bias: 0.7594841936451575}
      stance_knee: {phi_k_st: -0.07625631023512573, dphi_k_st: -0.01084106612444602, bias: 0.09440472495382687}
      swing_knee: {phi_k_sw: 0.10396812218837465, dphi_k_sw: -0.010591719042365014, bias: -0.11364224718937577}
      stance_ankle: {phi_b: -0.02887538498578235, phi_k_st: -0.044743164055015036, phi_a_st: 0.20765897130780342, phi_a_sw: 0.10296619523118669, dphi_t_st: 0.05481277696927553, dphi_il: 0.03291549093625717, dphi_k_st: -0.12200679018026814, dphi_a_st: 0.01218640359711783, dphi_a_sw: 0.03323371190092578, bias: -0.389196262126693}
      swing_ankle: {phi_a_sw: -0.10356897820077934, dphi_a_sw: 0.10829458099686869, bias: -0.002971689498987566}
      hip_adduction: {phi_a_st: 0.09633130903322407, dphi_a_st: 0.01570459165041553, phi_roll: -0.013981967189134508, phi_yaw: -0.08264778685814662, phi_add: 0.08883156112714782, dphi_roll: 0.28787253515924066, dphi_yaw: 0.09855873164034906, dphi_add: -0.005266660988504302, bias: 0.1718374066027664}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269679809694028, inter_leg: 1.1154432758718391, stance_knee: 1.0217644997763549, swing_knee: 1.0561161231928202, stance_ankle: 1.031549932588468, swing_ankle: 0.9453550533084475, hip_adduction: 0.9819559940120363}
    pd_gains:
      upper_body: {kp: 36.83828127849875, kd: 1.0727533715476139}
      inter_leg: {kp: 27.982161073570442, kd: 0.3117521979909555}
      stance_knee: {kp: 39.61301688570481, kd: 1.1917728883200092}
      swing_knee: {kp: 2.655254326022266, kd: 0.05015486355478505}
      stance_ankle: {kp: 34.43847369696133, kd: 0.4289608634630876}
      swing_ankle: {kp: 6.668439173139262, kd: 0.4186494816319333}
      hip_adduction: {kp: 15.618918230519844, kd: 1.1394503825656428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13204022614152006, phi_a_st: 0.0919512113302217, dphi_b: -0.18696553500464763, dphi_k_st: 0.054800289956805845, dphi_k_sw: 0.11338440415050291, dphi_a_st: -0.03483793274176606, bias: -0.26774369306569673}
      inter_leg: {phi_t_st: 0.22376050598312938, phi_il: -0.0019545855297985982, phi_k_st: 0.0922537720785725, phi_k_sw: -0.0840159905897863, phi_a_st: 0.07330864634370998, dphi_il: -0.33959135077219194, bias: 0.7450100139559473}
      stance_knee: {phi_k_st: -0.10481568771027831, dphi_k_st: 0.008859591706718286, bias: 0.0971964682118748}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.0496104923017245, bias: -0.08322589061183795}
      stance_ankle: {phi_b: -0.019538528464153545, phi_k_st: -0.043829048313149176, phi_a_st: 0.2024027758042793, phi_a_sw: 0.07545085585513017, dphi_t_st: 0.046524711356905196, dphi_il: 0.053106041514852785, dphi_k_st: -0.13109875537256852, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.034325456452040104, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.07529498195402932, dphi_a_sw: 0.10691150974981176, bias: -0.008187777629560956}
      hip_adduction: {phi_a_st: 0.10874196301526479, dphi_a_st: 0.01571198863419038, phi_roll: -0.02059198044033586, phi_yaw: -0.07830012644148998, phi_add: 0.08521404483766938, dphi_roll: 0.27617765076546785, dphi_yaw: 0.09872568697323855, dphi_add: 0.015344626504000604, bias: 0.16222785665092665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9178390345363402, inter_leg: 1.1136445511980209, stance_knee: 1.0187810471434389, swing_knee: 1.0186663594487182, stance_ankle: 1.0240808603079432, swing_ankle: 0.9772268067895935, hip_adduction: 0.9912717721662015}
    pd_gains:
      upper_body: {kp: 36.83147053690894, kd: 1.0664270229181465}
      inter_leg: {kp: 28.058974353408953, kd: 0.31587753452292755}
      stance_knee: {kp: 39.61966244208561, kd: 1.2221453957349258}
      swing_knee: {kp: 2.6591480475924523, kd: 0.03421466854452639}
      stance_ankle: {kp: 34.412859716161414, kd: 0.4695502909310649}
      swing_ankle: {kp: 6.626966678847383, kd: 0.41377456611464786}
      hip_adduction: {kp: 15.621933698344657, kd: 1.1372810910255537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1337251141271492, phi_a_st: 0.09494133331624252, dphi_b: -0.1741776682932155, dphi_k_st: 0.057007955859997836, dphi_k_sw: 0.08383844297590763, dphi_a_st: -0.028847526550552297, bias: -0.2697957658179505}
      inter_leg: {phi_t_st: 0.20952772576145157, phi_il: 0.04232241446279038, phi_k_st: 0.0756122553867266, phi_k_sw: -0.08459908711791363, phi_a_st: 0.07944060153589658, dphi_il: -0.3322245659796196, bias: 0.7506314064961549}
      stance_knee: {phi_k_st: -0.08582558724998895, dphi_k_st: 0.021399199768833425, bias: 0.09576061704568654}
      swing_knee: {phi_k_sw: 0.11057269347737542, dphi_k_sw: -0.035624798610429484, bias: -0.11024561800779299}
      stance_ankle: {phi_b: -0.016079823964617986, phi_k_st: -0.0504294097639184, phi_a_st: 0.20336336077238107, phi_a_sw: 0.12058810978409092, dphi_t_st: 0.057158907029776884, dphi_il: 0.041329894728161676, dphi_k_st: -0.11958582715094453, dphi_a_st: 0.032748278702424305, dphi_a_sw: 0.03188666991897639, bias: -0.4040619881888998}
      swing_ankle: {phi_a_sw: -0.07839757086750158, dphi_a_sw: 0.10492831920208952, bias: -0.00825762167548999}
      hip_adduction: {phi_a_st: 0.10956883218450376, dphi_a_st: -0.006160287733519566, phi_roll: -0.027222645563401635, phi_yaw: -0.08147521403500448, phi_add: 0.10114798047542455, dphi_roll: 0.28963502577600153, dphi_yaw: 0.09761249766792722, dphi_add: 0.04250477676871352, bias: 0.187476208568522}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9240375395272313, inter_leg: 1.1198257779922416, stance_knee: 1.024105473621129, swing_knee: 1.0092503099214687, stance_ankle: 1.023147094756616, swing_ankle: 0.9413821118711315, hip_adduction: 0.9780158647947029}
    pd_gains:
      upper_body: {kp: 36.83826408689722, kd: 1.0651220529526115}
      inter_leg: {kp: 28.062664990028697, kd: 0.29661642467745253}
      stance_knee: {kp: 39.61107692928926, kd: 1.2533044247257654}
      swing_knee: {kp: 2.6575984017923933, kd: 0.049286286921844016}
      stance_ankle: {kp: 34.47286067218444, kd: 0.43101179438722353}
      swing_ankle: {kp: 6.608663435163276, kd: 0.4208218689384452}
      hip_adduction: {kp: 15.61579759730934, kd: 1.13597678913741}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.160862577489108, phi_a_st: 0.09284128853835266, dphi_b: -0.17733095862591808, dphi_k_st: 0.054296789733613515, dphi_k_sw: 0.08358378077366234, dphi_a_st: -0.04115816910440916, bias: -0.22292231237550647}
      inter_leg: {phi_t_st: 0.20958420330329386, phi_il: 0.05016209752337037, phi_k_st: 0.07224697557209311, phi_k_sw: -0.09742918993577167, phi_a_st: 0.06344076138926501, dphi_il: -0.31653508577605477, bias: 0.7563500716190974}
      stance_knee: {phi_k_st: -0.09567180055874394, dphi_k_st: -0.013353123561676727, bias: 0.08900988005029958}
      swing_knee: {phi_k_sw: 0.12449165588171673, dphi_k_sw: -0.05517779990024732, bias: -0.11631543040086555}
      stance_ankle: {phi_b: -0.03423218847652241, phi_k_st: -0.05501000641246089, phi_a_st: 0.2106409682928658, phi_a_sw: 0.10924064852485464, dphi_t_st: 0.03667705189476843, dphi_il: 0.03610672799068594, dphi_k_st: -0.13205129519612327, dphi_a_st: 0.03194129214598963, dphi_a_sw: 0.030162024648095843, bias: -0.3891699199155889}
      swing_ankle: {phi_a_sw: -0.09740612022776214, dphi_a_sw: 0.10394457734353006, bias: -0.010218145870493293}
      hip_adduction: {phi_a_st: 0.08856642533938924, dphi_a_st: 0.015580333535372522, phi_roll: -0.022892466586127282, phi_yaw: -0.07197791290645643, phi_add: 0.10523366098314937, dphi_roll: 0.28308276387965847, dphi_yaw: 0.09965309472659564, dphi_add: 0.004257232209428857, bias: 0.20008575616211213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9226911937737101, inter_leg: 1.121814965442386, stance_knee: 1.0122281675294733, swing_knee: 1.005822502911899, stance_ankle: 1.0226452547137603, swing_ankle: 0.9798078710211781, hip_adduction: 1.0295401994012692}
    pd_gains:
      upper_body: {kp: 36.86472034842826, kd: 1.0612128162832501}
      inter_leg: {kp: 28.031299489811378, kd: 0.2660590273689335}
      stance_knee: {kp: 39.57856488281816, kd: 1.2321527107577717}
      swing_knee: {kp: 2.6230200705304525, kd: 0.03293665018441818}
      stance_ankle: {kp: 34.43607632830426, kd: 0.449376312483793}
      swing_ankle: {kp: 6.645394903427066, kd: 0.4256012536682144}
      hip_adduction: {kp: 15.636615359719887, kd: 1.1273514345603466}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12711462159413278, phi_a_st: 0.06818567785500479, dphi_b: -0.16946204969506704, dphi_k_st: 0.06765197426269637, dphi_k_sw: 0.08514911029215519, dphi_a_st: 0.0027669105367057363, bias: -0.2685427379820799}
      inter_leg: {phi_t_st: 0.15743053610630456, phi_il: 0.0033725970533150977, phi_k_st: 0.07622557601885013, phi_k_sw: -0.07625656096834299, phi_a_st: 0.10508563103658805, dphi_il: -0.3193661111206675, bias: 0.7518505208646719}
      stance_knee: {phi_k_st: -0.09108895776339135, dphi_k_st: 0.0015920229507510979, bias: 0.09438247047949089}
      swing_knee: {phi_k_sw: 0.09064736937650889, dphi_k_sw: -0.04043814612087361, bias: -0.10534605277096619}
      stance_ankle: {phi_b: -0.04781988664683943, phi_k_st: -0.044673791578346785, phi_a_st: 0.20398747548503668, phi_a_sw: 0.11505148048517144, dphi_t_st: 0.061543363766326784, dphi_il: 0.04336994441918595, dphi_k_st: -0.14465808502453065, dphi_a_st: 0.01655708584288932, dphi_a_sw: 0.022911743039808065, bias: -0.394576094917633}
      swing_ankle: {phi_a_sw: -0.08461377429713034, dphi_a_sw: 0.11601880804406967, bias: -0.00701031752956157}
      hip_adduction: {phi_a_st: 0.11260949936101268, dphi_a_st: 0.019046186366180523, phi_roll: -0.02787658138545841, phi_yaw: -0.08236161141984734, phi_add: 0.08696349786578583, dphi_roll: 0.2728463240975705, dphi_yaw: 0.08016624103863465, dphi_add: 0.05251816635950554, bias: 0.17644872660707123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243908101966096, inter_leg: 1.1241735776806503, stance_knee: 1.0653043593616573, swing_knee: 1.0561606592355255, stance_ankle: 1.0297387121823964, swing_ankle: 0.9699896326939464, hip_adduction: 0.9422737581593998}
    pd_gains:
      upper_body: {kp: 36.839841376471014, kd: 1.0837947022842047}
      inter_leg: {kp: 27.970819112375928, kd: 0.25766067870537657}
      stance_knee: {kp: 39.582257015421234, kd: 1.2049122667338126}
      swing_knee: {kp: 2.6146158488142195, kd: 0.058646607891823396}
      stance_ankle: {kp: 34.472963510875054, kd: 0.44248229860167015}
      swing_ankle: {kp: 6.672382681381885, kd: 0.4185169140504964}
      hip_adduction: {kp: 15.60487570727211, kd: 1.1510783169204217}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1476365817528031, phi_a_st: 0.10067833810835422, dphi_b: -0.18647980161342503, dphi_k_st: 0.06438383784547747, dphi_k_sw: 0.10694811967130852, dphi_a_st: 0.008620875680340217, bias: -0.24244927423111867}
      inter_leg: {phi_t_st: 0.22205750941384492, phi_il: 0.02324653316711688, phi_k_st: 0.08381694721011568, phi_k_sw: -0.10778371494999704, phi_a_st: 0.06894458414706874, dphi_il: -0.31254768193442933, bias: 0.7670620999688633}
      stance_knee: {phi_k_st: -0.07778314916309852, dphi_k_st: 0.013467347766281614, bias: 0.09931424724425578}
      swing_knee: {phi_k_sw: 0.07171979721029234, dphi_k_sw: -0.04348720889487968, bias: -0.0958453406560144}
      stance_ankle: {phi_b: -0.014345229631933099, phi_k_st: -0.03028454874699616, phi_a_st: 0.20799390334378007, phi_a_sw: 0.07308778963249268, dphi_t_st: 0.05122279859761669, dphi_il: 0.045997205338780996, dphi_k_st: -0.1374230565329528, dphi_a_st: 0.02414659164004999, dphi_a_sw: 0.0352403657165378, bias: -0.4140292402315804}
      swing_ankle: {phi_a_sw: -0.0789592575066178, dphi_a_sw: 0.0997420602831611, bias: -0.01834008869369775}
      hip_adduction: {phi_a_st: 0.09761333612789463, dphi_a_st: 0.013543324832789829, phi_roll: -0.0229733552869979, phi_yaw: -0.07580971978911433, phi_add: 0.08825457874328854, dphi_roll: 0.30735533224146466, dphi_yaw: 0.09441217757597296, dphi_add: 0.018763323321141164, bias: 0.16860092040771302}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924700288397016, inter_leg: 1.1095592496577353, stance_knee: 1.0111532621585055, swing_knee: 1.0283412783418484, stance_ankle: 1.0223549259469265, swing_ankle: 0.975347960762124, hip_adduction: 1.0111473223102305}
    pd_gains:
      upper_body: {kp: 36.85842659705986, kd: 1.0750715713951318}
      inter_leg: {kp: 28.039655067595017, kd: 0.32779956710211894}
      stance_knee: {kp: 39.62808077403033, kd: 1.2264795069299275}
      swing_knee: {kp: 2.673839446980043, kd: 0.0521827434807624}
      stance_ankle: {kp: 34.47372129458349, kd: 0.47673105572914276}
      swing_ankle: {kp: 6.637882431066686, kd: 0.44337300733363383}
      hip_adduction: {kp: 15.640774046042036, kd: 1.1358436760652848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13948103156561298, phi_a_st: 0.10604987002457687, dphi_b: -0.16522518432281205, dphi_k_st: 0.06533641108713613, dphi_k_sw: 0.08276167056267852, dphi_a_st: -0.014241872383183201, bias: -0.26024270289509754}
      inter_leg: {phi_t_st: 0.19836297839847913, phi_il: 0.004238037936303415, phi_k_st: 0.05482943799082659, phi_k_sw: -0.07970099385725349, phi_a_st: 0.05524109492504643, dphi_il: -0.33227107569583225, bias: 0.7720047938870874}
      stance_knee: {phi_k_st: -0.07502862536162984, dphi_k_st: 0.043334791361404994, bias: 0.09404321285522062}
      swing_knee: {phi_k_sw: 0.10844508356901207, dphi_k_sw: -0.0390652119768977, bias: -0.1091399098765931}
      stance_ankle: {phi_b: -0.013315546992313956, phi_k_st: -0.03706963456166286, phi_a_st: 0.20838031821394987, phi_a_sw: 0.09562019195623603, dphi_t_st: 0.07100901489189802, dphi_il: 0.039509899891816185, dphi_k_st: -0.13298929922090505, dphi_a_st: 0.03278927309722751, dphi_a_sw: 0.04286560563592687, bias: -0.4026560796306197}
      swing_ankle: {phi_a_sw: -0.08701979463425814, dphi_a_sw: 0.10301532093554505, bias: -0.013295643863111448}
      hip_adduction: {phi_a_st: 0.09104578437616231, dphi_a_st: -0.012575595463019583, phi_roll: -0.01307243152643766, phi_yaw: -0.0969168071351486, phi_add: 0.08785808125039855, dphi_roll: 0.2793346534267089, dphi_yaw: 0.07755414096683726, dphi_add: 0.018254581050151316, bias: 0.18807335867869343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9420578624934601, inter_leg: 1.1190253030471506, stance_knee: 1.066165392753135, swing_knee: 1.0623269467991412, stance_ankle: 1.0206356438583997, swing_ankle: 0.9414964091813798, hip_adduction: 0.9827543999505203}
    pd_gains:
      upper_body: {kp: 36.83554897177219, kd: 1.0820507025496184}
      inter_leg: {kp: 27.983055111926337, kd: 0.30664218577674907}
      stance_knee: {kp: 39.60159593981144, kd: 1.1948525197421318}
      swing_knee: {kp: 2.660324779018869, kd: 0.05305098414005789}
      stance_ankle: {kp: 34.473158754749825, kd: 0.41649447638286813}
      swing_ankle: {kp: 6.664377054585405, kd: 0.40612655076063187}
      hip_adduction: {kp: 15.605485638976164, kd: 1.140290127889903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13488371937271312, phi_a_st: 0.09666959775379251, dphi_b: -0.18576790807912744, dphi_k_st: 0.06033163327769647, dphi_k_sw: 0.10819729538660092, dphi_a_st: -0.03924851258852196, bias: -0.2496361653809408}
      inter_leg: {phi_t_st: 0.22355463040122697, phi_il: 0.0012767848409878653, phi_k_st: 0.09504462598911484, phi_k_sw: -0.07841144937583835, phi_a_st: 0.04490126680750406, dphi_il: -0.3352748407098557, bias: 0.7612662108288443}
      stance_knee: {phi_k_st: -0.08051511614702718, dphi_k_st: 0.01496045779966496, bias: 0.08681933166605804}
      swing_knee: {phi_k_sw: 0.06465802643926277, dphi_k_sw: -0.06078669884193901, bias: -0.08229233343883373}
      stance_ankle: {phi_b: -0.028461527366248657, phi_k_st: -0.047863784177370194, phi_a_st: 0.19095754669183604, phi_a_sw: 0.06381874198706514, dphi_t_st: 0.040678338366047506, dphi_il: 0.020244711570687336, dphi_k_st: -0.13030458637468456, dphi_a_st: 0.008668759337847927, dphi_a_sw: 0.03924773164349385, bias: -0.4095476810496725}
      swing_ankle: {phi_a_sw: -0.07579121675130245, dphi_a_sw: 0.09767666816616537, bias: -0.0015090753446065476}
      hip_adduction: {phi_a_st: 0.10409362369315171, dphi_a_st: 0.004957664181942014, phi_roll: -0.01525679593250753, phi_yaw: -0.08625503587547471, phi_add: 0.09134061468425281, dphi_roll: 0.268066499201237, dphi_yaw: 0.08184090852075558, dphi_add: 0.0006183412767412425, bias: 0.1677080475508465}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9586336655159351, inter_leg: 1.1039066650726344, stance_knee: 1.0217052135120497, swing_knee: 1.034790480710018, stance_ankle: 1.0251936322199473, swing_ankle: 0.9465324917056193, hip_adduction: 1.0162220885821347}
    pd_gains:
      upper_body: {kp: 36.884529698702416, kd: 1.0808947468878944}
      inter_leg: {kp: 28.048101030770518, kd: 0.3076505779583102}
      stance_knee: {kp: 39.614137814190805, kd: 1.2239733599719465}
      swing_knee: {kp: 2.6757994737383934, kd: 0.045715595131639544}
      stance_ankle: {kp: 34.458205309392625, kd: 0.48349500102122317}
      swing_ankle: {kp: 6.639445918847627, kd: 0.44244050787045774}
      hip_adduction: {kp: 15.620040809263367, kd: 1.1430873661085381}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12626206848832475, phi_a_st: 0.1350076250441315, dphi_b: -0.17813030050544093, dphi_k_st: 0.05117531018504311, dphi_k_sw: 0.08198542506973909, dphi_a_st: -0.024405096942579474, bias: -0.25671605402396247}
      inter_leg: {phi_t_st: 0.2088680269335334, phi_il: 0.05500621389827581, phi_k_st: 0.04605128289269617, phi_k_sw: -0.09317323251464169, phi_a_st: 0.043883615183775926, dphi_il: -0.33752440750396573, bias: 0.7542978756768166}
      stance_knee: {phi_k_st: -0.09946604265718179, dphi_k_st: 0.005493956324834335, bias: 0.0869938515647596}
      swing_knee: {phi_k_sw: 0.11950160194258937, dphi_k_sw: -0.03920820115469555, bias: -0.12011045447977457}
      stance_ankle: {phi_b: -0.018467625578540467, phi_k_st: -0.038150597937339735, phi_a_st: 0.20206108762563582, phi_a_sw: 0.10342589219920155, dphi_t_st: 0.06774955254841164, dphi_il: 0.036794668731618824, dphi_k_st: -0.1387659692029292, dphi_a_st: 0.02910697526038468, dphi_a_sw: 0.0477281146883912, bias: -0.40623562281554215}
      swing_ankle: {phi_a_sw: -0.10134351298678501, dphi_a_sw: 0.09113037858447476, bias: -0.009675465643235123}
      hip_adduction: {phi_a_st: 0.10494052991327137, dphi_a_st: 0.01166154751035263, phi_roll: -0.036691099540863255, phi_yaw: -0.10048140414225983, phi_add: 0.11175593079004272, dphi_roll: 0.2760856192392838, dphi_yaw: 0.08915403751593572, dphi_add: 0.007202435555450663, bias: 0.17254297577516317}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280396832780247, inter_leg: 1.1335126235419808, stance_knee: 1.0510525636440726, swing_knee: 1.0479831108904674, stance_ankle: 1.0340816766923686, swing_ankle: 0.9405233111052195, hip_adduction: 1.0091332906035937}
    pd_gains:
      upper_body: {kp: 36.839274880109286, kd: 1.0985174244903817}
      inter_leg: {kp: 27.97860250350679, kd: 0.29339009945432637}
      stance_knee: {kp: 39.601110843235155, kd: 1.2041713109344305}
      swing_knee: {kp: 2.6078708063189406, kd: 0.05612485644057292}
      stance_ankle: {kp: 34.46582479115572, kd: 0.4388728456626819}
      swing_ankle: {kp: 6.666996133024207, kd: 0.40301074054387503}
      hip_adduction: {kp: 15.613686292512734, kd: 1.1428581593814402}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1201996555043124, phi_a_st: 0.07671753881749328, dphi_b: -0.19032492903278553, dphi_k_st: 0.046452860957815964, dphi_k_sw: 0.07661721914759746, dphi_a_st: 0.007764346109444448, bias: -0.23801060188430276}
      inter_leg: {phi_t_st: 0.2298205686606338, phi_il: 0.05567830339814264, phi_k_st: 0.06519960912388921, phi_k_sw: -0.0642154432926381, phi_a_st: 0.08090713863114478, dphi_il: -0.29598031168348177, bias: 0.7642887444449697}
      stance_knee: {phi_k_st: -0.08975991566106538, dphi_k_st: -0.006986940363544289, bias: 0.0904429973626895}
      swing_knee: {phi_k_sw: 0.10846568848983626, dphi_k_sw: -0.05100131913732097, bias: -0.1023238841040299}
      stance_ankle: {phi_b: -0.022558766045310576, phi_k_st: -0.05232270689749609, phi_a_st: 0.21119781395959694, phi_a_sw: 0.08911751475993947, dphi_t_st: 0.046942268358852644, dphi_il: 0.04043701123803449, dphi_k_st: -0.18877131571093597, dphi_a_st: 0.014251269730519872, dphi_a_sw: 0.02401714534418639, bias: -0.40333412635986704}
      swing_ankle: {phi_a_sw: -0.09476013122115119, dphi_a_sw: 0.10827335762815003, bias: -0.007056382207295181}
      hip_adduction: {phi_a_st: 0.10500991451088613, dphi_a_st: 0.012373775217160942, phi_roll: -0.030897679052684274, phi_yaw: -0.07251516308844919, phi_add: 0.09716212191162298, dphi_roll: 0.30328962411771865, dphi_yaw: 0.10274865094266265, dphi_add: 0.021553338831272122, bias: 0.19573221731941087}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.962087848998856, inter_leg: 1.1150276575359193, stance_knee: 1.0178095227627815, swing_knee: 1.0330016549331908, stance_ankle: 1.0273292462199293, swing_ankle: 0.975740422430876, hip_adduction: 0.9981637589239731}
    pd_gains:
      upper_body: {kp: 36.847954506984216, kd: 1.0718677533808791}
      inter_leg: {kp: 27.978110718517712, kd: 0.2966333064862717}
      stance_knee: {kp: 39.57474840266139, kd: 1.2079723452187956}
      swing_knee: {kp: 2.606103022813435, kd: 0.04985108295607797}
      stance_ankle: {kp: 34.45230923980276, kd: 0.4778419009015326}
      swing_ankle: {kp: 6.633177980006782, kd: 0.42989824714424535}
      hip_adduction: {kp: 15.622208048972938, kd: 1.1832623044569153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1442239736904417, phi_a_st: 0.08947195487954746, dphi_b: -0.18261558129551436, dphi_k_st: 0.080808187550271, dphi_k_sw: 0.08453367128662172, dphi_a_st: -0.025123432022713523, bias: -0.25903541391175033}
      inter_leg: {phi_t_st: 0.214676621230304, phi_il: 0.04971260933905736, phi_k_st: 0.03842645676644735, phi_k_sw: -0.062344758766547125, phi_a_st: 0.07354292642528416, dphi_il: -0.3055722577323466, bias: 0.753410616870424}
      stance_knee: {phi_k_st: -0.09758446970935915, dphi_k_st: 0.02344204334694872, bias: 0.09451687159372027}
      swing_knee: {phi_k_sw: 0.10098929047016343, dphi_k_sw: -0.006059015397641835, bias: -0.09666480689107743}
      stance_ankle: {phi_b: -0.041605702519289633, phi_k_st: -0.03702409536418866, phi_a_st: 0.2013424090834842, phi_a_sw: 0.11546271372928635, dphi_t_st: 0.060175959800744805, dphi_il: 0.038536159366195866, dphi_k_st: -0.12205769606318534, dphi_a_st: 0.016852405432645937, dphi_a_sw: 0.03597657743469621, bias: -0.3803450224504044}
      swing_ankle: {phi_a_sw: -0.10595878505615579, dphi_a_sw: 0.10937699942787096, bias: -0.017434600371465228}
      hip_adduction: {phi_a_st: 0.1030061127756954, dphi_a_st: 0.007608582222034232, phi_roll: -0.030590974864584328, phi_yaw: -0.06961820580498995, phi_add: 0.09942012742140899, dphi_roll: 0.28059704935854024, dphi_yaw: 0.11323600405485887, dphi_add: 0.023843078057995487, bias: 0.18929606938966217}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9666769631472129, inter_leg: 1.124280478404949, stance_knee: 1.050156368969699, swing_knee: 1.0561161231928202, stance_ankle: 1.031549932588468, swing_ankle: 0.9516165703621298, hip_adduction: 0.9840200275272512}
    pd_gains:
      upper_body: {kp: 36.83478959828588, kd: 1.1022518566755724}
      inter_leg: {kp: 27.982161073570442, kd: 0.3117521979909555}
      stance_knee: {kp: 39.597247844520616, kd: 1.2120617025026985}
      swing_knee: {kp: 2.608329287434142, kd: 0.04712104334052273}
      stance_ankle: {kp: 34.47258181392131, kd: 0.479884847043945}
      swing_ankle: {kp: 6.668439173139262, kd: 0.40870911935142246}
      hip_adduction: {kp: 15.606819307049205, kd: 1.1395424343255032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13874652214464608, phi_a_st: 0.0919512113302217, dphi_b: -0.18374274663322604, dphi_k_st: 0.053042564181984594, dphi_k_sw: 0.11831895609141314, dphi_a_st: -0.03483793274176606, bias: -0.2475386178694133}
      inter_leg: {phi_t_st: 0.2278996346938238, phi_il: 0.019282797681801647, phi_k_st: 0.0922537720785725, phi_k_sw: -0.08549865003457606, phi_a_st: 0.04667382890651506, dphi_il: -0.3321509843269633, bias: 0.7642326235700561}
      stance_knee: {phi_k_st: -0.10177501442492871, dphi_k_st: 0.008859591706718286, bias: 0.07811636915946353}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.06303842108710625, bias: -0.08322589061183795}
      stance_ankle: {phi_b: -0.019538528464153545, phi_k_st: -0.043835576060500696, phi_a_st: 0.20144366091406146, phi_a_sw: 0.0732006533825032, dphi_t_st: 0.03503753579596718, dphi_il: 0.042094929246058385, dphi_k_st: -0.13109875537256852, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.041089637679939645, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.08911845285728773, dphi_a_sw: 0.09668721768094829, bias: -0.0060574757312353315}
      hip_adduction: {phi_a_st: 0.09953614197607535, dphi_a_st: 0.01571198863419038, phi_roll: -0.017213322532558844, phi_yaw: -0.08698928215943486, phi_add: 0.083327762001357, dphi_roll: 0.29660689837916676, dphi_yaw: 0.09424340017213985, dphi_add: -0.0002803596686460205, bias: 0.1916320472714694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393245605462884, inter_leg: 1.1195477535464584, stance_knee: 1.0720712956602714, swing_knee: 1.014946835008056, stance_ankle: 1.031549932588468, swing_ankle: 0.9453550533084475, hip_adduction: 0.9918882322576758}
    pd_gains:
      upper_body: {kp: 36.83478959828588, kd: 1.1029809688224428}
      inter_leg: {kp: 27.976902616002047, kd: 0.2870275612084466}
      stance_knee: {kp: 39.59556157994413, kd: 1.1917728883200092}
      swing_knee: {kp: 2.667007523775158, kd: 0.0412217205368203}
      stance_ankle: {kp: 34.43847369696133, kd: 0.46741851679085955}
      swing_ankle: {kp: 6.668439173139262, kd: 0.40870911935142246}
      hip_adduction: {kp: 15.623468569137783, kd: 1.1474898435847924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13204022614152006, phi_a_st: 0.10137746915633633, dphi_b: -0.18882504018119636, dphi_k_st: 0.09912739464530938, dphi_k_sw: 0.10587581406345681, dphi_a_st: -0.041885630550719345, bias: -0.26774369306569673}
      inter_leg: {phi_t_st: 0.22376050598312938, phi_il: 0.019282797681801647, phi_k_st: 0.0922537720785725, phi_k_sw: -0.11281569292562654, phi_a_st: 0.07330864634370998, dphi_il: -0.33959135077219194, bias: 0.7642326235700561}
      stance_knee: {phi_k_st: -0.09056548803280814, dphi_k_st: 0.008859591706718286, bias: 0.0971964682118748}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.04560756983304687, bias: -0.08322589061183795}
      stance_ankle: {phi_b: -0.004090896987804678, phi_k_st: -0.043829048313149176, phi_a_st: 0.2024027758042793, phi_a_sw: 0.11799574170007707, dphi_t_st: 0.03503753579596718, dphi_il: 0.03815396049485049, dphi_k_st: -0.13109875537256852, dphi_a_st: 0.003424806454593648, dphi_a_sw: 0.05004872802276838, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.08212696328312745, dphi_a_sw: 0.12017815770593471, bias: -0.001856466843215423}
      hip_adduction: {phi_a_st: 0.10157050757059709, dphi_a_st: 0.01571198863419038, phi_roll: -0.005611761671234559, phi_yaw: -0.08735744132734788, phi_add: 0.09741416903505484, dphi_roll: 0.27299752469509986, dphi_yaw: 0.08308150462619357, dphi_add: 0.0037961692657377155, bias: 0.1887640877046056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9178152716091382, inter_leg: 1.1172973764727019, stance_knee: 1.0641759655145904, swing_knee: 1.0253551388898998, stance_ankle: 1.0132321446993697, swing_ankle: 0.9673185618388317, hip_adduction: 1.0154774983582004}
    pd_gains:
      upper_body: {kp: 36.83178305985471, kd: 1.0858435380036295}
      inter_leg: {kp: 28.047626585993587, kd: 0.30749655138462556}
      stance_knee: {kp: 39.58584441007366, kd: 1.200695747679029}
      swing_knee: {kp: 2.6582823798067445, kd: 0.06788236000437284}
      stance_ankle: {kp: 34.44087917739766, kd: 0.4707242182505564}
      swing_ankle: {kp: 6.6640558789530076, kd: 0.4178656141160448}
      hip_adduction: {kp: 15.626264556571712, kd: 1.1495154116774795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13652161561548232, phi_a_st: 0.1072658509254194, dphi_b: -0.17478929146715705, dphi_k_st: 0.05563889290504632, dphi_k_sw: 0.0822616258013793, dphi_a_st: -0.033244293463301315, bias: -0.271292933031856}
      inter_leg: {phi_t_st: 0.22238383680106222, phi_il: -0.0012475031013285693, phi_k_st: 0.08898173068099731, phi_k_sw: -0.08154795274962849, phi_a_st: 0.06573427567978755, dphi_il: -0.3418339068885158, bias: 0.7486318815153539}
      stance_knee: {phi_k_st: -0.0712892508058447, dphi_k_st: 0.017848002391467173, bias: 0.0966278608013589}
      swing_knee: {phi_k_sw: 0.11313317102792204, dphi_k_sw: -0.042076167042717466, bias: -0.10681770360393422}
      stance_ankle: {phi_b: -0.006573287638803056, phi_k_st: -0.03162186913485363, phi_a_st: 0.20689101880892188, phi_a_sw: 0.12371739658128458, dphi_t_st: 0.03961553101416947, dphi_il: 0.03620445728452197, dphi_k_st: -0.11847406663076523, dphi_a_st: 0.027335702746196885, dphi_a_sw: 0.046243946396318084, bias: -0.3999838592702916}
      swing_ankle: {phi_a_sw: -0.07222215341769725, dphi_a_sw: 0.10575167849802784, bias: -0.01166233570677947}
      hip_adduction: {phi_a_st: 0.09262257785468564, dphi_a_st: -0.009171203402615694, phi_roll: -0.030911601944879182, phi_yaw: -0.08775938758921148, phi_add: 0.0905420761699237, dphi_roll: 0.28685461728211553, dphi_yaw: 0.08908785711806853, dphi_add: 0.04302714843009869, bias: 0.19273777502615014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9241007403852749, inter_leg: 1.1155612797356573, stance_knee: 1.0179288305993242, swing_knee: 1.0241451897874123, stance_ankle: 1.0140238561293617, swing_ankle: 0.9752568070010093, hip_adduction: 0.981784126131322}
    pd_gains:
      upper_body: {kp: 36.861643268338334, kd: 1.1045066274259083}
      inter_leg: {kp: 28.04157152467568, kd: 0.30320992149176185}
      stance_knee: {kp: 39.6093884395476, kd: 1.2259840536453908}
      swing_knee: {kp: 2.662947265812532, kd: 0.036004917243208055}
      stance_ankle: {kp: 34.44424416036541, kd: 0.4618006715485327}
      swing_ankle: {kp: 6.6434437357939915, kd: 0.414384877596323}
      hip_adduction: {kp: 15.621015266862356, kd: 1.1379063609373212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1429262013809272, phi_a_st: 0.09692633943715465, dphi_b: -0.18054187435506788, dphi_k_st: 0.0642919957467587, dphi_k_sw: 0.08849200731129861, dphi_a_st: -0.02246517181203402, bias: -0.2755731687628299}
      inter_leg: {phi_t_st: 0.19316212497826826, phi_il: 0.005818813153247922, phi_k_st: 0.07831628555218248, phi_k_sw: -0.0881677042012038, phi_a_st: 0.09062384742164485, dphi_il: -0.32007622078266584, bias: 0.7320346611082572}
      stance_knee: {phi_k_st: -0.10201230804461583, dphi_k_st: 0.0002881695556517976, bias: 0.09299622255462074}
      swing_knee: {phi_k_sw: 0.10454723364104301, dphi_k_sw: -0.031686503106817865, bias: -0.10911548207527598}
      stance_ankle: {phi_b: -0.010405097822351899, phi_k_st: -0.04706833595843555, phi_a_st: 0.2179073969517809, phi_a_sw: 0.10807809799514563, dphi_t_st: 0.05084649310069293, dphi_il: 0.03267126675042569, dphi_k_st: -0.12020145911408542, dphi_a_st: 0.022478097430039496, dphi_a_sw: 0.02985198305707979, bias: -0.3918602118728448}
      swing_ankle: {phi_a_sw: -0.09272499138586157, dphi_a_sw: 0.11317880348228876, bias: -0.020042910679123917}
      hip_adduction: {phi_a_st: 0.09888507730436367, dphi_a_st: -0.014661852777513092, phi_roll: 0.00018935917293496935, phi_yaw: -0.09532996689737756, phi_add: 0.08979746031240864, dphi_roll: 0.2757748247849556, dphi_yaw: 0.08272459399044625, dphi_add: 0.036401930409887706, bias: 0.18887908583354263}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9287691750676002, inter_leg: 1.141193967829279, stance_knee: 1.0791944098315922, swing_knee: 1.06026729034571, stance_ankle: 1.0222493515747235, swing_ankle: 0.9595850508547474, hip_adduction: 1.0181344658344078}
    pd_gains:
      upper_body: {kp: 36.84594464000978, kd: 1.0826910186614547}
      inter_leg: {kp: 27.985516341632604, kd: 0.29230360009534123}
      stance_knee: {kp: 39.596938486276514, kd: 1.2094295717066184}
      swing_knee: {kp: 2.654610493659915, kd: 0.056172624064771665}
      stance_ankle: {kp: 34.4327955205145, kd: 0.4445929447789782}
      swing_ankle: {kp: 6.6793647042345805, kd: 0.4167709883310501}
      hip_adduction: {kp: 15.630220146943795, kd: 1.1348525812327799}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13547164393825833, phi_a_st: 0.09276979104471975, dphi_b: -0.18357299835952584, dphi_k_st: 0.06449850955520914, dphi_k_sw: 0.08001964395551282, dphi_a_st: -0.029810084551588626, bias: -0.25306918739840234}
      inter_leg: {phi_t_st: 0.22894594546303293, phi_il: 0.026183441296396458, phi_k_st: 0.0662063988712969, phi_k_sw: -0.07632043003937454, phi_a_st: 0.059716775077523744, dphi_il: -0.32881407645167426, bias: 0.7561869541072513}
      stance_knee: {phi_k_st: -0.0784566483153196, dphi_k_st: 0.005514482717417196, bias: 0.06711534793738466}
      swing_knee: {phi_k_sw: 0.09093675217281454, dphi_k_sw: -0.01772747518531767, bias: -0.11768181808638968}
      stance_ankle: {phi_b: -0.019370880702206356, phi_k_st: -0.04894487262448173, phi_a_st: 0.20365532739798306, phi_a_sw: 0.13523744494571657, dphi_t_st: 0.04404247649968179, dphi_il: 0.0473331734919339, dphi_k_st: -0.13306772235164063, dphi_a_st: 0.014625299666399756, dphi_a_sw: 0.02624374258247483, bias: -0.38805531163630147}
      swing_ankle: {phi_a_sw: -0.06014785018017083, dphi_a_sw: 0.10174233268419497, bias: -0.011717096773551363}
      hip_adduction: {phi_a_st: 0.10766720465844051, dphi_a_st: 0.017189745887790313, phi_roll: -0.01257550362839209, phi_yaw: -0.08326023155626319, phi_add: 0.09644734805285549, dphi_roll: 0.286884575129377, dphi_yaw: 0.09660537369694228, dphi_add: 0.07888328462296339, bias: 0.17243502140023503}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269679809694028, inter_leg: 1.112410386700874, stance_knee: 1.0217644997763549, swing_knee: 1.029634446150812, stance_ankle: 1.0209774153892166, swing_ankle: 0.9652881386162007, hip_adduction: 0.9867187060822057}
    pd_gains:
      upper_body: {kp: 36.858933665681235, kd: 1.106859047341001}
      inter_leg: {kp: 28.055868397380717, kd: 0.3019187527846394}
      stance_knee: {kp: 39.59077482959365, kd: 1.2236280430909998}
      swing_knee: {kp: 2.6629044735617327, kd: 0.05015486355478505}
      stance_ankle: {kp: 34.43735893719144, kd: 0.4809083808048554}
      swing_ankle: {kp: 6.644129910363556, kd: 0.4013174084632494}
      hip_adduction: {kp: 15.637479955227725, kd: 1.1394503825656428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1361167077242675, phi_a_st: 0.08483815097234258, dphi_b: -0.1838851350387095, dphi_k_st: 0.06858255705245216, dphi_k_sw: 0.08287134254606367, dphi_a_st: -0.04452558304900296, bias: -0.2613833453043323}
      inter_leg: {phi_t_st: 0.1954445089459766, phi_il: 0.0034893619310061787, phi_k_st: 0.04114579698188604, phi_k_sw: -0.0840159905897863, phi_a_st: 0.07724627644285009, dphi_il: -0.3392463100291218, bias: 0.7378915348958466}
      stance_knee: {phi_k_st: -0.09647524889602085, dphi_k_st: -0.0004254670103187785, bias: 0.09525399477956424}
      swing_knee: {phi_k_sw: 0.09481706045860028, dphi_k_sw: -0.04387145835561637, bias: -0.10775597564246951}
      stance_ankle: {phi_b: -0.014486172283306405, phi_k_st: -0.04954597381628818, phi_a_st: 0.20926259261573196, phi_a_sw: 0.10906893317002309, dphi_t_st: 0.05103472150301196, dphi_il: 0.04044752990236096, dphi_k_st: -0.12285139557450539, dphi_a_st: 0.012127936123498863, dphi_a_sw: 0.034325456452040104, bias: -0.39709769689131824}
      swing_ankle: {phi_a_sw: -0.09763215921488733, dphi_a_sw: 0.1105813221728968, bias: -0.01425187113929536}
      hip_adduction: {phi_a_st: 0.14354867591204945, dphi_a_st: -0.006775655621448876, phi_roll: -0.006367190437601538, phi_yaw: -0.1018160852951072, phi_add: 0.08521404483766938, dphi_roll: 0.2844039930196446, dphi_yaw: 0.09283263691808086, dphi_add: 0.062187875209252286, bias: 0.17931814277898878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9662714713654733, inter_leg: 1.1180434385503495, stance_knee: 1.056250911121616, swing_knee: 1.035674246113861, stance_ankle: 1.0283274316306077, swing_ankle: 0.9664629875229909, hip_adduction: 0.9436109659646029}
    pd_gains:
      upper_body: {kp: 36.828932843544095, kd: 1.0993724706144792}
      inter_leg: {kp: 27.982360561057966, kd: 0.27397186563990156}
      stance_knee: {kp: 39.599998058028945, kd: 1.2474513960829754}
      swing_knee: {kp: 2.6066312660394786, kd: 0.045031791271150465}
      stance_ankle: {kp: 34.457936525873876, kd: 0.4687497785760394}
      swing_ankle: {kp: 6.674304989037315, kd: 0.42701018918507655}
      hip_adduction: {kp: 15.611184356090074, kd: 1.1332809764911802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13963453406725612, phi_a_st: 0.08024912993970884, dphi_b: -0.17549617488563563, dphi_k_st: 0.05166118841919988, dphi_k_sw: 0.08680573189876026, dphi_a_st: -0.04329951270324301, bias: -0.24783252405358938}
      inter_leg: {phi_t_st: 0.21543823730630804, phi_il: 0.03348956299909625, phi_k_st: 0.09399001923051202, phi_k_sw: -0.07560682053527162, phi_a_st: 0.050125907967532614, dphi_il: -0.3205660224017726, bias: 0.7637476419427845}
      stance_knee: {phi_k_st: -0.08954665544763349, dphi_k_st: -0.0021819167506858072, bias: 0.09814512928610354}
      swing_knee: {phi_k_sw: 0.10504064874766343, dphi_k_sw: -0.06357603315670815, bias: -0.10609378013602838}
      stance_ankle: {phi_b: -0.030752216408763855, phi_k_st: -0.04899124775954561, phi_a_st: 0.20986174817634162, phi_a_sw: 0.08852376668094294, dphi_t_st: 0.06679665526650619, dphi_il: 0.030139569853892594, dphi_k_st: -0.18099869137672436, dphi_a_st: 0.006260735872752486, dphi_a_sw: 0.046201291983169995, bias: -0.3863543055835619}
      swing_ankle: {phi_a_sw: -0.0775198894688319, dphi_a_sw: 0.10743932648102492, bias: -0.0010116725876675922}
      hip_adduction: {phi_a_st: 0.1055344468737277, dphi_a_st: 0.01734034807151978, phi_roll: -0.01758797770900461, phi_yaw: -0.09574766755522689, phi_add: 0.09157043306504942, dphi_roll: 0.29047668808320576, dphi_yaw: 0.09329625425996624, dphi_add: 0.010838201650500702, bias: 0.18997315425770045}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9220471642663384, inter_leg: 1.130528337927691, stance_knee: 1.0483567292773925, swing_knee: 1.0273545884320578, stance_ankle: 1.0210891550279693, swing_ankle: 0.9716757155390088, hip_adduction: 0.9491456696183614}
    pd_gains:
      upper_body: {kp: 36.830154877424725, kd: 1.090179649658386}
      inter_leg: {kp: 28.061312150096647, kd: 0.2622565236076203}
      stance_knee: {kp: 39.64109809826235, kd: 1.2050696462513424}
      swing_knee: {kp: 2.6085114561590363, kd: 0.05403742466672229}
      stance_ankle: {kp: 34.47381573382296, kd: 0.44381384440275734}
      swing_ankle: {kp: 6.624692176490364, kd: 0.39609613669822996}
      hip_adduction: {kp: 15.605249542773349, kd: 1.1769169964637438}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14172988859605104, phi_a_st: 0.08949325458269337, dphi_b: -0.19227746831633377, dphi_k_st: 0.0629616206616231, dphi_k_sw: 0.07509607402456063, dphi_a_st: -0.045983552904852475, bias: -0.2187252843649639}
      inter_leg: {phi_t_st: 0.2212886457766837, phi_il: 0.014055496359886437, phi_k_st: 0.06809393475589194, phi_k_sw: -0.05234750795851016, phi_a_st: 0.06863855652646025, dphi_il: -0.3209734069264602, bias: 0.7353608230254773}
      stance_knee: {phi_k_st: -0.10262553483336989, dphi_k_st: -0.01662555534866475, bias: 0.08375311517651592}
      swing_knee: {phi_k_sw: 0.11703615365014515, dphi_k_sw: -0.04852599235615813, bias: -0.10881506529584388}
      stance_ankle: {phi_b: 0.00954317254362045, phi_k_st: -0.029893448680662994, phi_a_st: 0.20967160117693795, phi_a_sw: 0.07654290379020548, dphi_t_st: 0.0754995080128028, dphi_il: 0.05005302014818948, dphi_k_st: -0.17739312936669696, dphi_a_st: 0.016065248490727387, dphi_a_sw: 0.038931007160201876, bias: -0.3847566267590613}
      swing_ankle: {phi_a_sw: -0.07905158283042031, dphi_a_sw: 0.10396740109733135, bias: -0.015057274486992272}
      hip_adduction: {phi_a_st: 0.12557631877400935, dphi_a_st: 0.013765951327701417, phi_roll: -0.021309549267572985, phi_yaw: -0.07408255369603145, phi_add: 0.07383216837890924, dphi_roll: 0.26776792933380905, dphi_yaw: 0.09989146866623799, dphi_add: 0.01191214246009913, bias: 0.1646227167288445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9557668880996326, inter_leg: 1.113908712610145, stance_knee: 1.0226826855916398, swing_knee: 1.0127936026739792, stance_ankle: 1.0147054044463044, swing_ankle: 0.9859548584109699, hip_adduction: 1.030546584243287}
    pd_gains:
      upper_body: {kp: 36.82016311112959, kd: 1.08280691681443}
      inter_leg: {kp: 27.99066647557937, kd: 0.29741960887321156}
      stance_knee: {kp: 39.62913998783914, kd: 1.225558748144265}
      swing_knee: {kp: 2.6062371272298894, kd: 0.05853826076542118}
      stance_ankle: {kp: 34.43057505492024, kd: 0.48025288252383475}
      swing_ankle: {kp: 6.6386806798011895, kd: 0.42387473321358254}
      hip_adduction: {kp: 15.61795483013352, kd: 1.14266261109058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14519088625735171, phi_a_st: 0.09235436369708117, dphi_b: -0.1722516897565993, dphi_k_st: 0.08944174123762334, dphi_k_sw: 0.08650068296925338, dphi_a_st: -0.010388190171148231, bias: -0.26916649601334947}
      inter_leg: {phi_t_st: 0.20671153022348887, phi_il: -0.0059128181911873015, phi_k_st: 0.051349661613682936, phi_k_sw: -0.09315074384653013, phi_a_st: 0.052752503624352756, dphi_il: -0.31423357085564474, bias: 0.7681689264521149}
      stance_knee: {phi_k_st: -0.09394365756363827, dphi_k_st: -0.016920000845669494, bias: 0.07884680007276515}
      swing_knee: {phi_k_sw: 0.061279539117460514, dphi_k_sw: -0.009413027112492341, bias: -0.11558255362234689}
      stance_ankle: {phi_b: -0.03141003210479568, phi_k_st: -0.04926014832333071, phi_a_st: 0.19464786017023417, phi_a_sw: 0.0962366201152936, dphi_t_st: 0.06851824324897529, dphi_il: 0.04258643041831965, dphi_k_st: -0.12713735535218057, dphi_a_st: 0.007136408304396553, dphi_a_sw: 0.03951555318146353, bias: -0.3826856163355835}
      swing_ankle: {phi_a_sw: -0.10653496332851252, dphi_a_sw: 0.09490996974078418, bias: -0.007896049238684434}
      hip_adduction: {phi_a_st: 0.10718308750909772, dphi_a_st: 0.016541994119199398, phi_roll: -0.021925062425619715, phi_yaw: -0.08112371788499038, phi_add: 0.08389436353910025, dphi_roll: 0.28756996028004733, dphi_yaw: 0.08944437567639317, dphi_add: 0.012045012128049213, bias: 0.18384931545425542}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9437194009936529, inter_leg: 1.112192332170947, stance_knee: 1.0618881992019296, swing_knee: 1.0581839782413325, stance_ankle: 1.0366925043942687, swing_ankle: 0.9488246378528138, hip_adduction: 1.0141819839539237}
    pd_gains:
      upper_body: {kp: 36.825627733641596, kd: 1.0821241029990396}
      inter_leg: {kp: 27.98571728769919, kd: 0.31258797318398396}
      stance_knee: {kp: 39.57848552869702, kd: 1.1941410518834568}
      swing_knee: {kp: 2.662982426855259, kd: 0.05732460542189284}
      stance_ankle: {kp: 34.43240886983402, kd: 0.43442854036746475}
      swing_ankle: {kp: 6.670377453871503, kd: 0.40918025514263945}
      hip_adduction: {kp: 15.612470169207935, kd: 1.1473885220765512}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13768646728560316, phi_a_st: 0.08673614805787927, dphi_b: -0.19162516121973533, dphi_k_st: 0.060054805558675525, dphi_k_sw: 0.11664021435844803, dphi_a_st: -0.03647434226858251, bias: -0.2623960388915313}
      inter_leg: {phi_t_st: 0.2236101613307093, phi_il: 0.0210308141867506, phi_k_st: 0.09271302981095443, phi_k_sw: -0.11034708863041974, phi_a_st: 0.06890251812659118, dphi_il: -0.3303530757403568, bias: 0.7609227815695778}
      stance_knee: {phi_k_st: -0.08528633340265968, dphi_k_st: 0.013592204684960987, bias: 0.08650778178040663}
      swing_knee: {phi_k_sw: 0.05816641702566394, dphi_k_sw: -0.03437189882257847, bias: -0.08452141914641136}
      stance_ankle: {phi_b: -0.026026317362241116, phi_k_st: -0.0472737797683799, phi_a_st: 0.1983268907347137, phi_a_sw: 0.11495916158314395, dphi_t_st: 0.02934738527182984, dphi_il: 0.04271362453415566, dphi_k_st: -0.1257099664370369, dphi_a_st: 0.01664411198046469, dphi_a_sw: 0.03832275727538075, bias: -0.40703529704447844}
      swing_ankle: {phi_a_sw: -0.07593741337943524, dphi_a_sw: 0.09621377322070296, bias: -0.018932159262242284}
      hip_adduction: {phi_a_st: 0.10933671954994768, dphi_a_st: 0.014288948255249838, phi_roll: -0.018397434521072828, phi_yaw: -0.08700032104818808, phi_add: 0.08067348739764044, dphi_roll: 0.28445437892513875, dphi_yaw: 0.08553950417462954, dphi_add: 0.001294864523121559, bias: 0.16302439187732432}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324159260050555, inter_leg: 1.116002351206953, stance_knee: 1.0720712956602714, swing_knee: 1.0554654070459433, stance_ankle: 1.0258384817885757, swing_ankle: 0.9444131550099976, hip_adduction: 1.0242851018218542}
    pd_gains:
      upper_body: {kp: 36.84288806336277, kd: 1.1029809688224428}
      inter_leg: {kp: 27.976902616002047, kd: 0.30464809877918947}
      stance_knee: {kp: 39.594388425322705, kd: 1.2000686611649156}
      swing_knee: {kp: 2.689659681275997, kd: 0.06797731658957773}
      stance_ankle: {kp: 34.402794944725144, kd: 0.43538589212518763}
      swing_ankle: {kp: 6.663736956984561, kd: 0.4321275903189872}
      hip_adduction: {kp: 15.608011613933147, kd: 1.1401577872568054}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14077929956036414, phi_a_st: 0.10137746915633633, dphi_b: -0.18090984946307026, dphi_k_st: 0.05351252531653948, dphi_k_sw: 0.10587581406345681, dphi_a_st: -0.041885630550719345, bias: -0.24611387259909226}
      inter_leg: {phi_t_st: 0.22432109214805857, phi_il: 0.014556270997186574, phi_k_st: 0.07223910276142337, phi_k_sw: -0.10004052890893408, phi_a_st: 0.07638877351883427, dphi_il: -0.3203827880503417, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.07988884584141753, dphi_k_st: -0.0017758442343157282, bias: 0.09383785751674452}
      swing_knee: {phi_k_sw: 0.10925858807965885, dphi_k_sw: -0.04560756983304687, bias: -0.10741299159880265}
      stance_ankle: {phi_b: -0.020578567968902478, phi_k_st: -0.050559680038160984, phi_a_st: 0.2046681999168229, phi_a_sw: 0.13044805936405207, dphi_t_st: 0.048545974987072575, dphi_il: 0.044440528691577066, dphi_k_st: -0.1392779518664918, dphi_a_st: 0.011983131658383534, dphi_a_sw: 0.027047867822803568, bias: -0.4022487908585415}
      swing_ankle: {phi_a_sw: -0.09169296566472472, dphi_a_sw: 0.10994146112305864, bias: -0.008374197815770437}
      hip_adduction: {phi_a_st: 0.10157050757059709, dphi_a_st: 0.011043140205167962, phi_roll: -0.029030606415912947, phi_yaw: -0.09815215848884841, phi_add: 0.09741416903505484, dphi_roll: 0.29944095029887785, dphi_yaw: 0.09116742176302872, dphi_add: 0.01440754215505797, bias: 0.1887640877046056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288303326567202, inter_leg: 1.1244332278218696, stance_knee: 1.0192561263146205, swing_knee: 1.0489199032966947, stance_ankle: 1.013460635454761, swing_ankle: 0.9565232289494423, hip_adduction: 1.0279581981081736}
    pd_gains:
      upper_body: {kp: 36.837570429117584, kd: 1.1124977527034612}
      inter_leg: {kp: 28.0483603563743, kd: 0.28964450250684437}
      stance_knee: {kp: 39.599584235836375, kd: 1.2345620485995852}
      swing_knee: {kp: 2.6279754999528158, kd: 0.049372291832231914}
      stance_ankle: {kp: 34.44067842483383, kd: 0.4644437117952057}
      swing_ankle: {kp: 6.641796624389323, kd: 0.4069308704052532}
      hip_adduction: {kp: 15.625166559295534, kd: 1.1311935809600668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12563881069771668, phi_a_st: 0.10958742720071545, dphi_b: -0.17364522206756763, dphi_k_st: 0.05325769996852218, dphi_k_sw: 0.0894328903005555, dphi_a_st: -0.010284269342159074, bias: -0.26309169338833355}
      inter_leg: {phi_t_st: 0.17063228374130174, phi_il: -0.0015309852076349868, phi_k_st: 0.054220655571943645, phi_k_sw: -0.07938682687946816, phi_a_st: 0.07376166020937508, dphi_il: -0.33569878800386105, bias: 0.7464001046030283}
      stance_knee: {phi_k_st: -0.07385798476064503, dphi_k_st: 0.0013932946713654587, bias: 0.09375786154824517}
      swing_knee: {phi_k_sw: 0.11538950625331093, dphi_k_sw: -0.05129043189191439, bias: -0.11620352176426613}
      stance_ankle: {phi_b: -0.004875383667142029, phi_k_st: -0.03230059210637492, phi_a_st: 0.20176478235951661, phi_a_sw: 0.11017012981765159, dphi_t_st: 0.046058247459755675, dphi_il: 0.03189523743887107, dphi_k_st: -0.17592915826775526, dphi_a_st: 0.004695662824740673, dphi_a_sw: 0.03866552531055123, bias: -0.4034622127782744}
      swing_ankle: {phi_a_sw: -0.09292380626173885, dphi_a_sw: 0.112828680787238, bias: -0.010783110712824437}
      hip_adduction: {phi_a_st: 0.14678285500545502, dphi_a_st: 0.011090531204543999, phi_roll: -0.027038376597874263, phi_yaw: -0.07492732758946227, phi_add: 0.08132643566356067, dphi_roll: 0.25321928130149735, dphi_yaw: 0.08866176034183598, dphi_add: 0.059830529374639264, bias: 0.18972993017626183}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247808463417506, inter_leg: 1.1280736707576722, stance_knee: 1.0855457717420989, swing_knee: 1.0629869920002102, stance_ankle: 1.0227004762280365, swing_ankle: 0.9484668615999813, hip_adduction: 1.0206432094085651}
    pd_gains:
      upper_body: {kp: 36.84310978332459, kd: 1.0810500821050615}
      inter_leg: {kp: 27.97451373196967, kd: 0.301893808425645}
      stance_knee: {kp: 39.579879534697604, kd: 1.2018752981170437}
      swing_knee: {kp: 2.649101044842541, kd: 0.03704557033310944}
      stance_ankle: {kp: 34.44832834410574, kd: 0.41701787180712535}
      swing_ankle: {kp: 6.668674819149381, kd: 0.3974761856076419}
      hip_adduction: {kp: 15.630852518924986, kd: 1.1374134589308824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1410636184526952, phi_a_st: 0.09353042800985385, dphi_b: -0.19603526776191613, dphi_k_st: 0.05646848856383414, dphi_k_sw: 0.10898627942422735, dphi_a_st: -0.031149195025387724, bias: -0.2515294624442095}
      inter_leg: {phi_t_st: 0.24094099145978257, phi_il: 0.024537196120750174, phi_k_st: 0.08312812831585294, phi_k_sw: -0.12035204420580409, phi_a_st: 0.05616597268958587, dphi_il: -0.3304863101377117, bias: 0.7688524906146977}
      stance_knee: {phi_k_st: -0.08506611199383615, dphi_k_st: 0.004013371836009044, bias: 0.07258447560177017}
      swing_knee: {phi_k_sw: 0.05934647033969319, dphi_k_sw: -0.032055908348367516, bias: -0.12657270469681575}
      stance_ankle: {phi_b: -0.027593854072723183, phi_k_st: -0.03151530307356485, phi_a_st: 0.21517364321771687, phi_a_sw: 0.1199564088165001, dphi_t_st: 0.054697309229943404, dphi_il: 0.02719978330971967, dphi_k_st: -0.13097779199737838, dphi_a_st: 0.010955381804813516, dphi_a_sw: 0.029577377926053614, bias: -0.38330495922040864}
      swing_ankle: {phi_a_sw: -0.07287719130844708, dphi_a_sw: 0.10339869833105103, bias: -0.02171401669166728}
      hip_adduction: {phi_a_st: 0.10656052452142824, dphi_a_st: 0.020290595885581242, phi_roll: -0.027013467635015796, phi_yaw: -0.08794450503792277, phi_add: 0.07482267650357637, dphi_roll: 0.29231972937899986, dphi_yaw: 0.08963724159788163, dphi_add: 0.07923964855932562, bias: 0.17641214132418173}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269679809694028, inter_leg: 1.1154432758718391, stance_knee: 1.0217644997763549, swing_knee: 1.0587335235339592, stance_ankle: 1.0218137070580975, swing_ankle: 0.9621175868461076, hip_adduction: 1.022543984940334}
    pd_gains:
      upper_body: {kp: 36.83828127849875, kd: 1.0860816668297533}
      inter_leg: {kp: 27.983588818196413, kd: 0.29597248442132607}
      stance_knee: {kp: 39.58952937374563, kd: 1.2041960466832338}
      swing_knee: {kp: 2.6509815422329486, kd: 0.05015486355478505}
      stance_ankle: {kp: 34.43162842619908, kd: 0.44278439751543647}
      swing_ankle: {kp: 6.640320703874864, kd: 0.4226447395107602}
      hip_adduction: {kp: 15.629681759994577, kd: 1.1392062303728434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12133631086673764, phi_a_st: 0.09245014317307201, dphi_b: -0.18696553500464763, dphi_k_st: 0.06864178122945452, dphi_k_sw: 0.08335178569706117, dphi_a_st: -0.025021881049072776, bias: -0.2520381976432658}
      inter_leg: {phi_t_st: 0.2361380025426963, phi_il: 0.022596219912635905, phi_k_st: 0.0765664995179702, phi_k_sw: -0.0840159905897863, phi_a_st: 0.0642616873348514, dphi_il: -0.32086914800085986, bias: 0.7594841936451575}
      stance_knee: {phi_k_st: -0.07625631023512573, dphi_k_st: 0.0019351920518917284, bias: 0.08887868059175738}
      swing_knee: {phi_k_sw: 0.09090208752334175, dphi_k_sw: -0.010591719042365014, bias: -0.11213690979509462}
      stance_ankle: {phi_b: -0.012935029727146415, phi_k_st: -0.03937824552332617, phi_a_st: 0.21537090140763854, phi_a_sw: 0.07545085585513017, dphi_t_st: 0.046524711356905196, dphi_il: 0.048255050188054004, dphi_k_st: -0.12756083591811784, dphi_a_st: 0.023438082270877143, dphi_a_sw: 0.03323371190092578, bias: -0.389196262126693}
      swing_ankle: {phi_a_sw: -0.08606739146740211, dphi_a_sw: 0.10809330813904354, bias: -0.002971689498987566}
      hip_adduction: {phi_a_st: 0.10512027163244284, dphi_a_st: 0.012765979391489327, phi_roll: -0.013981967189134508, phi_yaw: -0.08264778685814662, phi_add: 0.08521404483766938, dphi_roll: 0.28787253515924066, dphi_yaw: 0.09872568697323855, dphi_add: 0.015344626504000604, bias: 0.17375786988003886}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9266617743844094, inter_leg: 1.114711176203897, stance_knee: 1.0729658349429758, swing_knee: 1.0223223685066438, stance_ankle: 1.0265104493126473, swing_ankle: 0.9578482433925445, hip_adduction: 0.9869747186379075}
    pd_gains:
      upper_body: {kp: 36.83339855099316, kd: 1.0946488300666983}
      inter_leg: {kp: 27.975150618983562, kd: 0.285763452915111}
      stance_knee: {kp: 39.60346910508023, kd: 1.2057114577101817}
      swing_knee: {kp: 2.614664262824921, kd: 0.043460630824893556}
      stance_ankle: {kp: 34.40410233528696, kd: 0.469643189232839}
      swing_ankle: {kp: 6.6397901605744325, kd: 0.43574789752523724}
      hip_adduction: {kp: 15.62252934612229, kd: 1.1407889242733324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14414317445018845, phi_a_st: 0.10130029768463276, dphi_b: -0.1708801162470221, dphi_k_st: 0.10257091282091119, dphi_k_sw: 0.10400683788621076, dphi_a_st: -0.041318305447179765, bias: -0.25935277426659825}
      inter_leg: {phi_t_st: 0.21218057920319428, phi_il: 0.006190285424942576, phi_k_st: 0.06557420615075563, phi_k_sw: -0.07539938583306144, phi_a_st: 0.08076287983500252, dphi_il: -0.3145147323324891, bias: 0.7380654617695724}
      stance_knee: {phi_k_st: -0.08438949560005067, dphi_k_st: 0.03841299283339447, bias: 0.0938343750814515}
      swing_knee: {phi_k_sw: 0.10999419042290891, dphi_k_sw: -0.05012944223330276, bias: -0.0997035178676896}
      stance_ankle: {phi_b: -0.00802090375634789, phi_k_st: -0.05312902155810995, phi_a_st: 0.20493253225596247, phi_a_sw: 0.11683259009288453, dphi_t_st: 0.04485007191723817, dphi_il: 0.04056775191483198, dphi_k_st: -0.13741797472567796, dphi_a_st: 0.0067097583882464226, dphi_a_sw: 0.05712261842504639, bias: -0.3955869918027692}
      swing_ankle: {phi_a_sw: -0.08449718919165822, dphi_a_sw: 0.11624291579740327, bias: 0.003577300656645869}
      hip_adduction: {phi_a_st: 0.09774679860276908, dphi_a_st: 0.008369902478963992, phi_roll: -0.015799255959010293, phi_yaw: -0.09034748871909985, phi_add: 0.09318764191337822, dphi_roll: 0.2684849519332561, dphi_yaw: 0.09033655401024886, dphi_add: -0.0011986863591806822, bias: 0.19369353135095047}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9391305090505523, inter_leg: 1.1117369876735017, stance_knee: 1.0176785020944363, swing_knee: 1.0495957894084018, stance_ankle: 1.026482840055595, swing_ankle: 0.9714904679097516, hip_adduction: 1.0001970000211238}
    pd_gains:
      upper_body: {kp: 36.838195994049556, kd: 1.0900276715303314}
      inter_leg: {kp: 27.97058914739079, kd: 0.3173030430369379}
      stance_knee: {kp: 39.584209683458006, kd: 1.1996356993404689}
      swing_knee: {kp: 2.6680990990405364, kd: 0.06509693011087779}
      stance_ankle: {kp: 34.45727537534308, kd: 0.4343786401880684}
      swing_ankle: {kp: 6.671484254016012, kd: 0.39511223934297157}
      hip_adduction: {kp: 15.630164380276872, kd: 1.1502988866696358}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1249373657152731, phi_a_st: 0.08420127676854737, dphi_b: -0.18698322170705894, dphi_k_st: 0.054144499978203385, dphi_k_sw: 0.07989901330095855, dphi_a_st: -0.03913775619029486, bias: -0.2632161052471083}
      inter_leg: {phi_t_st: 0.21973872546979928, phi_il: 0.04682728765992856, phi_k_st: 0.0879114959416054, phi_k_sw: -0.0731296689539546, phi_a_st: 0.06990042221633314, dphi_il: -0.3393774348590394, bias: 0.7671932037436785}
      stance_knee: {phi_k_st: -0.08933115665291162, dphi_k_st: 0.01757452999448334, bias: 0.09703705663584575}
      swing_knee: {phi_k_sw: 0.06092955386709015, dphi_k_sw: -0.04456605257491517, bias: -0.08687489387485663}
      stance_ankle: {phi_b: -0.043600294531169356, phi_k_st: -0.060948656647873384, phi_a_st: 0.2186202498377398, phi_a_sw: 0.11803165736775192, dphi_t_st: 0.0362330891925334, dphi_il: 0.039122958485759404, dphi_k_st: -0.17979468215835614, dphi_a_st: 0.01748372885351833, dphi_a_sw: 0.03868971655722518, bias: -0.39700608265841275}
      swing_ankle: {phi_a_sw: -0.08316692663394615, dphi_a_sw: 0.0978148028726951, bias: -0.011307393577876624}
      hip_adduction: {phi_a_st: 0.10813863522693916, dphi_a_st: 0.01891421003343665, phi_roll: -0.01765835398684746, phi_yaw: -0.09262397783899433, phi_add: 0.07267315403355741, dphi_roll: 0.27228310596936617, dphi_yaw: 0.10234057464344494, dphi_add: -0.006105991097567468, bias: 0.1570477327391099}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189292578455803, inter_leg: 1.1062164682612068, stance_knee: 1.0630912655244549, swing_knee: 1.0625140791584875, stance_ankle: 1.0293533983930996, swing_ankle: 0.9679802391937492, hip_adduction: 0.9457838522404918}
    pd_gains:
      upper_body: {kp: 36.84071407284325, kd: 1.0829752751633452}
      inter_leg: {kp: 27.99828900516806, kd: 0.27813355624755054}
      stance_knee: {kp: 39.597395969512014, kd: 1.2332072478052463}
      swing_knee: {kp: 2.621622590406079, kd: 0.0384609427896464}
      stance_ankle: {kp: 34.45464740598678, kd: 0.47919129063311355}
      swing_ankle: {kp: 6.66628531703801, kd: 0.39277714884726234}
      hip_adduction: {kp: 15.63015904645493, kd: 1.1420827522001473}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14306639706283467, phi_a_st: 0.09579694162842803, dphi_b: -0.17908944021311335, dphi_k_st: 0.06155649540861337, dphi_k_sw: 0.10371570329388642, dphi_a_st: 0.0043979989727193905, bias: -0.2510524958424345}
      inter_leg: {phi_t_st: 0.22707179923072288, phi_il: 0.033769337017346336, phi_k_st: 0.09099260929540007, phi_k_sw: -0.08529531937971593, phi_a_st: 0.045494820728093466, dphi_il: -0.3150259406927368, bias: 0.7110004790973344}
      stance_knee: {phi_k_st: -0.08665413832817545, dphi_k_st: 0.0021000102636563826, bias: 0.0918017420510811}
      swing_knee: {phi_k_sw: 0.07971780088419339, dphi_k_sw: -0.04521674247247663, bias: -0.10170115353817061}
      stance_ankle: {phi_b: -0.012001269929194957, phi_k_st: -0.04695575615654632, phi_a_st: 0.2067339872039061, phi_a_sw: 0.08923413963080948, dphi_t_st: 0.05453892397814, dphi_il: 0.04941733328059522, dphi_k_st: -0.1369819825174866, dphi_a_st: 0.010209875181580485, dphi_a_sw: 0.034689040377356095, bias: -0.3967516821142726}
      swing_ankle: {phi_a_sw: -0.09574188315319043, dphi_a_sw: 0.1028304289926819, bias: 0.009575701867070394}
      hip_adduction: {phi_a_st: 0.09583921003530002, dphi_a_st: -0.0033887851414156895, phi_roll: -0.011706743734613693, phi_yaw: -0.07229734291727354, phi_add: 0.09399069436123873, dphi_roll: 0.2834501212776797, dphi_yaw: 0.09754225220950129, dphi_add: 0.01634418616727835, bias: 0.1589079028288179}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184374315546557, inter_leg: 1.1195906497086408, stance_knee: 1.036961226719783, swing_knee: 1.0397630702210408, stance_ankle: 1.0321941188601658, swing_ankle: 0.9630309716046608, hip_adduction: 0.9536077658522006}
    pd_gains:
      upper_body: {kp: 36.82665083079501, kd: 1.0851271548712642}
      inter_leg: {kp: 27.990732128036996, kd: 0.28411502138719574}
      stance_knee: {kp: 39.601443775238494, kd: 1.2395206440409836}
      swing_knee: {kp: 2.6052402270061306, kd: 0.05483045231812307}
      stance_ankle: {kp: 34.46066060453419, kd: 0.4818652433980156}
      swing_ankle: {kp: 6.672065622781476, kd: 0.40510749679028624}
      hip_adduction: {kp: 15.62423828475647, kd: 1.1348201320300046}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15014139156691247, phi_a_st: 0.09517925736224798, dphi_b: -0.1790271337532943, dphi_k_st: 0.046177947823430474, dphi_k_sw: 0.09052683425082597, dphi_a_st: -0.02777356222299449, bias: -0.26517445739502604}
      inter_leg: {phi_t_st: 0.2218783048344287, phi_il: 0.04036721303319093, phi_k_st: 0.09226297872201568, phi_k_sw: -0.09146708416090787, phi_a_st: 0.044744069320947294, dphi_il: -0.3096994071533691, bias: 0.7264918530962553}
      stance_knee: {phi_k_st: -0.07482688919340263, dphi_k_st: -0.007151991998402718, bias: 0.09451163290505546}
      swing_knee: {phi_k_sw: 0.09128328025985857, dphi_k_sw: -0.04656964159994292, bias: -0.10528653421505296}
      stance_ankle: {phi_b: -0.014638869201047741, phi_k_st: -0.04698661772622776, phi_a_st: 0.20623467733430179, phi_a_sw: 0.0882408622868619, dphi_t_st: 0.06308161144675406, dphi_il: 0.0501856562655216, dphi_k_st: -0.17934945755338116, dphi_a_st: 0.01038277667904352, dphi_a_sw: 0.03720840927043921, bias: -0.3990381281381533}
      swing_ankle: {phi_a_sw: -0.08596940898156123, dphi_a_sw: 0.11001534607529452, bias: 0.0009786952206552063}
      hip_adduction: {phi_a_st: 0.11046930992039315, dphi_a_st: 0.019818466277668242, phi_roll: -0.016389352499240454, phi_yaw: -0.09505531450556545, phi_add: 0.09063907082290687, dphi_roll: 0.2834541328187055, dphi_yaw: 0.10635590998786662, dphi_add: 0.011806024750451727, bias: 0.18514138996158114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931084053487067, inter_leg: 1.1152457134443083, stance_knee: 1.0309398230946807, swing_knee: 1.0032585307815987, stance_ankle: 1.0136503800090102, swing_ankle: 0.9714901911070691, hip_adduction: 0.9949393990258477}
    pd_gains:
      upper_body: {kp: 36.859181472341255, kd: 1.0699525528403222}
      inter_leg: {kp: 28.027966550688777, kd: 0.2788590829685609}
      stance_knee: {kp: 39.58493986294948, kd: 1.2194088868203818}
      swing_knee: {kp: 2.633052408669678, kd: 0.03299628424800904}
      stance_ankle: {kp: 34.48007140005241, kd: 0.42608881788869424}
      swing_ankle: {kp: 6.607911512132862, kd: 0.42555805676062763}
      hip_adduction: {kp: 15.632019349199771, kd: 1.1577718480715042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1300334730322267, phi_a_st: 0.06901917944399907, dphi_b: -0.17931340896517906, dphi_k_st: 0.048243106745062485, dphi_k_sw: 0.0782591299594267, dphi_a_st: -0.01433229300217303, bias: -0.2668682214841514}
      inter_leg: {phi_t_st: 0.16737621814022957, phi_il: 0.009972896569338939, phi_k_st: 0.069267209684883, phi_k_sw: -0.09011244031362285, phi_a_st: 0.08842014768354202, dphi_il: -0.30833002773587354, bias: 0.7399932784162083}
      stance_knee: {phi_k_st: -0.09324267327910205, dphi_k_st: 0.006213638428255444, bias: 0.09652011460102831}
      swing_knee: {phi_k_sw: 0.06895373667019093, dphi_k_sw: -0.04061451444203307, bias: -0.09953152783014418}
      stance_ankle: {phi_b: -0.026624590511620583, phi_k_st: -0.056234154843167815, phi_a_st: 0.21579945132682882, phi_a_sw: 0.08837702475941207, dphi_t_st: 0.05344631725462787, dphi_il: 0.03594645910356135, dphi_k_st: -0.16850506046768798, dphi_a_st: 0.013893248604190727, dphi_a_sw: 0.013825408562358563, bias: -0.3768783488772857}
      swing_ankle: {phi_a_sw: -0.08117316727454953, dphi_a_sw: 0.10802986820417211, bias: -0.011144580166235972}
      hip_adduction: {phi_a_st: 0.113136131618898, dphi_a_st: 0.010018032478705282, phi_roll: -0.028135086953916442, phi_yaw: -0.0708319439459858, phi_add: 0.10692159571803612, dphi_roll: 0.28535465915793273, dphi_yaw: 0.0905949872113981, dphi_add: 0.005365022721463051, bias: 0.1772406845236294}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299275252804463, inter_leg: 1.1137728673358132, stance_knee: 1.0338589942792897, swing_knee: 1.0306422420110506, stance_ankle: 1.0097859592104166, swing_ankle: 0.9688470322242282, hip_adduction: 1.0280646221356489}
    pd_gains:
      upper_body: {kp: 36.83671222691458, kd: 1.0681123866990467}
      inter_leg: {kp: 28.0625236592064, kd: 0.30857430656456275}
      stance_knee: {kp: 39.58797663389982, kd: 1.2063216111522461}
      swing_knee: {kp: 2.616762996656852, kd: 0.05044738132481533}
      stance_ankle: {kp: 34.441548217770084, kd: 0.4817397682827453}
      swing_ankle: {kp: 6.642829351653945, kd: 0.4012865731013516}
      hip_adduction: {kp: 15.637951418389173, kd: 1.1401142434845546}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1301203902019733, phi_a_st: 0.06719244602901393, dphi_b: -0.17575951276528937, dphi_k_st: 0.052705996053098614, dphi_k_sw: 0.0843304598912751, dphi_a_st: -0.03997309461996566, bias: -0.25763124535135923}
      inter_leg: {phi_t_st: 0.16811596906089885, phi_il: -0.007939165467426247, phi_k_st: 0.037347968973982855, phi_k_sw: -0.09017887554850179, phi_a_st: 0.0661855311827564, dphi_il: -0.3375848344723672, bias: 0.7540895058243754}
      stance_knee: {phi_k_st: -0.08409431180192585, dphi_k_st: -0.003298743378437574, bias: 0.09803341634443709}
      swing_knee: {phi_k_sw: 0.09601032180493783, dphi_k_sw: -0.045187865329591875, bias: -0.11694085905684119}
      stance_ankle: {phi_b: -0.02321525553292359, phi_k_st: -0.051675115599532584, phi_a_st: 0.1950422241617114, phi_a_sw: 0.10439768340411215, dphi_t_st: 0.04570311527798343, dphi_il: 0.03687081337688912, dphi_k_st: -0.17641082522892712, dphi_a_st: 0.01886494406030719, dphi_a_sw: 0.03461738685522975, bias: -0.39619258611579095}
      swing_ankle: {phi_a_sw: -0.08879468342392695, dphi_a_sw: 0.1118918392744305, bias: -0.006813896554002797}
      hip_adduction: {phi_a_st: 0.1473435720820264, dphi_a_st: -0.012636135072342874, phi_roll: -0.025514062903383313, phi_yaw: -0.08635544218596906, phi_add: 0.08175637549694637, dphi_roll: 0.2810820537804745, dphi_yaw: 0.09681230217233484, dphi_add: 0.062046752023645256, bias: 0.17136912842071014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172616550637805, inter_leg: 1.1266059974883857, stance_knee: 1.0113999277394088, swing_knee: 1.0211034624681194, stance_ankle: 1.0209774153892166, swing_ankle: 0.9642238778584927, hip_adduction: 0.9454247645497205}
    pd_gains:
      upper_body: {kp: 36.858933665681235, kd: 1.106859047341001}
      inter_leg: {kp: 27.98828944926579, kd: 0.27891724718621724}
      stance_knee: {kp: 39.594548532574485, kd: 1.2236280430909998}
      swing_knee: {kp: 2.604758256997349, kd: 0.04835378866872326}
      stance_ankle: {kp: 34.44189601759045, kd: 0.47830301953938353}
      swing_ankle: {kp: 6.669365953111988, kd: 0.396996082068697}
      hip_adduction: {kp: 15.621456548975384, kd: 1.1372510698237328}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14160939057302052, phi_a_st: 0.08483815097234258, dphi_b: -0.1838851350387095, dphi_k_st: 0.05109625316706688, dphi_k_sw: 0.08287134254606367, dphi_a_st: -0.019921446167446916, bias: -0.25678281379057144}
      inter_leg: {phi_t_st: 0.22037421734327414, phi_il: 0.03599845035067395, phi_k_st: 0.07828562663745861, phi_k_sw: -0.08396887900515264, phi_a_st: 0.07724627644285009, dphi_il: -0.3095928034369448, bias: 0.7378915348958466}
      stance_knee: {phi_k_st: -0.09647524889602085, dphi_k_st: -0.0004254670103187785, bias: 0.08976954368858238}
      swing_knee: {phi_k_sw: 0.10119947336181888, dphi_k_sw: -0.03166063557359358, bias: -0.10775597564246951}
      stance_ankle: {phi_b: -0.01095435472644185, phi_k_st: -0.04540547869899319, phi_a_st: 0.21384811242589993, phi_a_sw: 0.09151727648374541, dphi_t_st: 0.05103472150301196, dphi_il: 0.04044752990236096, dphi_k_st: -0.1784444158970319, dphi_a_st: 0.03011424093830309, dphi_a_sw: 0.043597762094154516, bias: -0.3937580580110509}
      swing_ankle: {phi_a_sw: -0.08898744736883969, dphi_a_sw: 0.1130139352518329, bias: -0.01425187113929536}
      hip_adduction: {phi_a_st: 0.11027726229927559, dphi_a_st: 0.014788014615328523, phi_roll: -0.006367190437601538, phi_yaw: -0.1018160852951072, phi_add: 0.09558379356635001, dphi_roll: 0.2892294763398887, dphi_yaw: 0.09587709032707245, dphi_add: 0.045835915278823455, bias: 0.17729120603621878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9214784421342874, inter_leg: 1.1252077428278355, stance_knee: 1.0213535309596828, swing_knee: 1.0164054958377748, stance_ankle: 1.0275816711007615, swing_ankle: 0.9644939896078605, hip_adduction: 0.985514621532162}
    pd_gains:
      upper_body: {kp: 36.83167288595962, kd: 1.074396644859829}
      inter_leg: {kp: 28.05470218742637, kd: 0.30517347235280007}
      stance_knee: {kp: 39.6216384318736, kd: 1.2127344760885574}
      swing_knee: {kp: 2.6522416360092547, kd: 0.035171365596293684}
      stance_ankle: {kp: 34.42431832143187, kd: 0.47486392295630725}
      swing_ankle: {kp: 6.626355550839076, kd: 0.4278831560488209}
      hip_adduction: {kp: 15.626717308923046, kd: 1.1360727303631317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1363911469160289, phi_a_st: 0.09576120871565368, dphi_b: -0.17346668466549847, dphi_k_st: 0.04639946428514403, dphi_k_sw: 0.08265437694982819, dphi_a_st: -0.02433460915174596, bias: -0.2707640088697548}
      inter_leg: {phi_t_st: 0.21482696216599828, phi_il: 0.03943767612625152, phi_k_st: 0.0652838134331646, phi_k_sw: -0.09714754752279915, phi_a_st: 0.06873312584062048, dphi_il: -0.33192918345418926, bias: 0.7543395707382384}
      stance_knee: {phi_k_st: -0.0755532213352982, dphi_k_st: 0.022086001211023908, bias: 0.08959185656246071}
      swing_knee: {phi_k_sw: 0.11224183790375955, dphi_k_sw: -0.03458616190509425, bias: -0.10304385669385863}
      stance_ankle: {phi_b: -0.016538627391629743, phi_k_st: -0.03892134839815897, phi_a_st: 0.20095537916713052, phi_a_sw: 0.12719876979330855, dphi_t_st: 0.05992289998563129, dphi_il: 0.04997888838835745, dphi_k_st: -0.13119948505625245, dphi_a_st: 0.0347792203265456, dphi_a_sw: 0.037244856979401615, bias: -0.39358405167204324}
      swing_ankle: {phi_a_sw: -0.09104523139400345, dphi_a_sw: 0.10121269960860699, bias: -0.006426887886726853}
      hip_adduction: {phi_a_st: 0.11811395658509974, dphi_a_st: -0.012128821087648723, phi_roll: -0.017338875086029944, phi_yaw: -0.08459339336505568, phi_add: 0.0959810123570314, dphi_roll: 0.2844857754726083, dphi_yaw: 0.09295461809696677, dphi_add: 0.03506206876501789, bias: 0.19500974828866172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9245093215023624, inter_leg: 1.115028772333604, stance_knee: 1.035996223713598, swing_knee: 1.012438393406389, stance_ankle: 1.0163193179096595, swing_ankle: 0.9837526760228994, hip_adduction: 1.006904688682074}
    pd_gains:
      upper_body: {kp: 36.85405531521538, kd: 1.0894927122585818}
      inter_leg: {kp: 27.989035937263477, kd: 0.31864870185911137}
      stance_knee: {kp: 39.61995190093003, kd: 1.2013139888765516}
      swing_knee: {kp: 2.6730527696166155, kd: 0.04501761311769385}
      stance_ankle: {kp: 34.4708053212221, kd: 0.49833665993454024}
      swing_ankle: {kp: 6.633077281648869, kd: 0.3873861780372736}
      hip_adduction: {kp: 15.570288498834035, kd: 1.1505275530681005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14300492919273436, phi_a_st: 0.08099962311200051, dphi_b: -0.15964689670190282, dphi_k_st: 0.053011149200818265, dphi_k_sw: 0.09415013022924314, dphi_a_st: -0.06686257559311155, bias: -0.21497023806167756}
      inter_leg: {phi_t_st: 0.20738222159495878, phi_il: 0.01176006818317162, phi_k_st: 0.06363300297883277, phi_k_sw: -0.05101215104587325, phi_a_st: 0.04161697807650352, dphi_il: -0.32022892246763923, bias: 0.7527089065581677}
      stance_knee: {phi_k_st: -0.11972125276162324, dphi_k_st: 0.04575286261677659, bias: 0.06325345378096674}
      swing_knee: {phi_k_sw: 0.09484659304079404, dphi_k_sw: -0.05280077995710175, bias: -0.09840063858151869}
      stance_ankle: {phi_b: -0.030421567756861823, phi_k_st: -0.032777770338466364, phi_a_st: 0.20567836496943995, phi_a_sw: 0.07614752498372289, dphi_t_st: 0.07063311127710631, dphi_il: 0.05950226296314015, dphi_k_st: -0.12373122874877775, dphi_a_st: 0.020259918738041994, dphi_a_sw: 0.029785922178447482, bias: -0.3825095066889758}
      swing_ankle: {phi_a_sw: -0.08472589376757508, dphi_a_sw: 0.09248574697599922, bias: 0.01164713921872856}
      hip_adduction: {phi_a_st: 0.0943774230485771, dphi_a_st: 0.02145371750715347, phi_roll: -0.00983966703792628, phi_yaw: -0.09723167741669679, phi_add: 0.08344474771074623, dphi_roll: 0.2648309197207797, dphi_yaw: 0.08974037184461785, dphi_add: 0.02231483003989596, bias: 0.19226514978731585}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9698917217501759, inter_leg: 1.1264923790098083, stance_knee: 1.047138674598237, swing_knee: 1.0424995749973986, stance_ankle: 1.0262436291127808, swing_ankle: 0.9695460257159911, hip_adduction: 0.994973915616263}
    pd_gains:
      upper_body: {kp: 36.847331626836635, kd: 1.0789698388171984}
      inter_leg: {kp: 28.07703648473691, kd: 0.310618439083694}
      stance_knee: {kp: 39.58252299536553, kd: 1.2462942012492289}
      swing_knee: {kp: 2.6316821475900922, kd: 0.033118750648897466}
      stance_ankle: {kp: 34.474736989398615, kd: 0.49392512546626816}
      swing_ankle: {kp: 6.660490891085967, kd: 0.39071036202330095}
      hip_adduction: {kp: 15.635807818385926, kd: 1.1655387672114041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14835700004771618, phi_a_st: 0.10023820749789143, dphi_b: -0.2079767691792813, dphi_k_st: 0.04016646339212265, dphi_k_sw: 0.11876310953143676, dphi_a_st: 0.0009289512399893369, bias: -0.23144462544103298}
      inter_leg: {phi_t_st: 0.20016406387695862, phi_il: 0.020820424576791816, phi_k_st: 0.08313585557190402, phi_k_sw: -0.08944665537441375, phi_a_st: 0.074899148834803, dphi_il: -0.30925437993710087, bias: 0.7384371044707413}
      stance_knee: {phi_k_st: -0.12900541413408048, dphi_k_st: 0.0026116900555437925, bias: 0.08444107329365146}
      swing_knee: {phi_k_sw: 0.12424481897915542, dphi_k_sw: -0.04839318171954314, bias: -0.1167081097868216}
      stance_ankle: {phi_b: -0.020606848329685835, phi_k_st: -0.05621654058406084, phi_a_st: 0.20978759699840405, phi_a_sw: 0.07887544646108208, dphi_t_st: 0.039928736355773695, dphi_il: 0.032727650810329474, dphi_k_st: -0.1797916278213812, dphi_a_st: 0.02916679077778779, dphi_a_sw: 0.03284524939696351, bias: -0.37827351271843956}
      swing_ankle: {phi_a_sw: -0.10106307503687224, dphi_a_sw: 0.118110548296161, bias: -0.014601345923123019}
      hip_adduction: {phi_a_st: 0.10470590574703345, dphi_a_st: 0.016778442642147447, phi_roll: -0.030865814606619184, phi_yaw: -0.06892268679330668, phi_add: 0.10620847491530697, dphi_roll: 0.30530584027062824, dphi_yaw: 0.09371066544896288, dphi_add: 0.018499054302101553, bias: 0.18427405049066756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9648299842073369, inter_leg: 1.117967925473456, stance_knee: 1.0761085919417634, swing_knee: 1.0668166638044962, stance_ankle: 1.0274020338799006, swing_ankle: 0.9565006154455453, hip_adduction: 0.9888380582149127}
    pd_gains:
      upper_body: {kp: 36.83223630361297, kd: 1.0971211451913567}
      inter_leg: {kp: 28.055620568718954, kd: 0.291405216447578}
      stance_knee: {kp: 39.59701908802335, kd: 1.210118196744395}
      swing_knee: {kp: 2.6032017871097985, kd: 0.04291147356441246}
      stance_ankle: {kp: 34.4450358007031, kd: 0.487651929443601}
      swing_ankle: {kp: 6.636524896774362, kd: 0.40730626982557466}
      hip_adduction: {kp: 15.607975444494242, kd: 1.141809789745059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13708401017678787, phi_a_st: 0.09301163054890599, dphi_b: -0.17759049354174072, dphi_k_st: 0.058536882880648296, dphi_k_sw: 0.09576613253151005, dphi_a_st: -0.045779324682572245, bias: -0.26642042253661247}
      inter_leg: {phi_t_st: 0.2267509220182782, phi_il: 0.0013661263385043297, phi_k_st: 0.058899732141145786, phi_k_sw: -0.07774310242747329, phi_a_st: 0.04957537894973046, dphi_il: -0.31224773944550505, bias: 0.7614798811770737}
      stance_knee: {phi_k_st: -0.08408592911933686, dphi_k_st: 0.005979716624091903, bias: 0.08817846071107226}
      swing_knee: {phi_k_sw: 0.11830660573345729, dphi_k_sw: -0.06423521662606285, bias: -0.1094449257325076}
      stance_ankle: {phi_b: -0.02600781878631581, phi_k_st: -0.039514937913025495, phi_a_st: 0.1956801188999307, phi_a_sw: 0.1262798909471067, dphi_t_st: 0.0532576652444376, dphi_il: 0.03742447924591318, dphi_k_st: -0.14423839665327914, dphi_a_st: 0.0026103165705014357, dphi_a_sw: 0.05588592242281437, bias: -0.4100890645018774}
      swing_ankle: {phi_a_sw: -0.08047279870179606, dphi_a_sw: 0.10523712698000888, bias: -0.008408242309483803}
      hip_adduction: {phi_a_st: 0.0973082057928852, dphi_a_st: 0.01373190858976747, phi_roll: -0.009469517711057014, phi_yaw: -0.08065122435691496, phi_add: 0.09608957222017821, dphi_roll: 0.25344380829124824, dphi_yaw: 0.08262754501171456, dphi_add: -0.003963355966399039, bias: 0.19704313500529333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307359708821877, inter_leg: 1.1168027478705473, stance_knee: 1.0400361407386647, swing_knee: 1.0140325062432982, stance_ankle: 1.0140580455405312, swing_ankle: 0.9619865038677256, hip_adduction: 1.0165951250860519}
    pd_gains:
      upper_body: {kp: 36.88230645254603, kd: 1.0862872025370596}
      inter_leg: {kp: 27.98638820762244, kd: 0.3099126530380114}
      stance_knee: {kp: 39.604809053452286, kd: 1.1946554325221888}
      swing_knee: {kp: 2.6268259086701238, kd: 0.06034290132219382}
      stance_ankle: {kp: 34.46102518170003, kd: 0.4880572835320589}
      swing_ankle: {kp: 6.626365332034963, kd: 0.440217253072881}
      hip_adduction: {kp: 15.594593693592952, kd: 1.1532835314013534}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12854755247757163, phi_a_st: 0.08735138264294522, dphi_b: -0.17317295774875605, dphi_k_st: 0.0520558805357217, dphi_k_sw: 0.09212824929931993, dphi_a_st: -0.06414395067707561, bias: -0.2647655072555465}
      inter_leg: {phi_t_st: 0.21752149571833876, phi_il: -0.012078877458530146, phi_k_st: 0.05559064757366029, phi_k_sw: -0.09417057317507903, phi_a_st: 0.05771844243409384, dphi_il: -0.33041650566330716, bias: 0.7619430468464048}
      stance_knee: {phi_k_st: -0.1315125752109929, dphi_k_st: -0.03072715087575918, bias: 0.08167239890207652}
      swing_knee: {phi_k_sw: 0.060438212290341436, dphi_k_sw: -0.03704003537262832, bias: -0.09509041234596839}
      stance_ankle: {phi_b: -0.01593975671737985, phi_k_st: -0.04654844395690525, phi_a_st: 0.20935946324213225, phi_a_sw: 0.10789347195199285, dphi_t_st: 0.05295783010571131, dphi_il: 0.061636742061178376, dphi_k_st: -0.1369124384490523, dphi_a_st: -0.006350521398805208, dphi_a_sw: 0.02902540501729293, bias: -0.4022764623947096}
      swing_ankle: {phi_a_sw: -0.09613092547224222, dphi_a_sw: 0.09811091239680403, bias: -0.008057230579574299}
      hip_adduction: {phi_a_st: 0.14691920976917705, dphi_a_st: 0.038725366823567454, phi_roll: -0.020834317284963863, phi_yaw: -0.062264935696532284, phi_add: 0.12622396514806894, dphi_roll: 0.26841660166133097, dphi_yaw: 0.09008977339871727, dphi_add: 0.010998070075789243, bias: 0.1829216832721845}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9116809340335942, inter_leg: 1.1273392487855745, stance_knee: 1.0364164182735298, swing_knee: 1.0405176181105598, stance_ankle: 1.0186436166855335, swing_ankle: 0.9649533026432039, hip_adduction: 0.9573911648469835}
    pd_gains:
      upper_body: {kp: 36.832873064560914, kd: 1.0896051156743993}
      inter_leg: {kp: 27.997420079121174, kd: 0.28199493790762253}
      stance_knee: {kp: 39.57355206885708, kd: 1.2409200729626197}
      swing_knee: {kp: 2.623714113728886, kd: 0.0488522687867721}
      stance_ankle: {kp: 34.45723729259229, kd: 0.4926352750747486}
      swing_ankle: {kp: 6.663594879184081, kd: 0.38380829241191783}
      hip_adduction: {kp: 15.63394701700718, kd: 1.1551559682177135}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1406853508557469, phi_a_st: 0.09320133850553453, dphi_b: -0.16848247371017275, dphi_k_st: 0.04874115879955703, dphi_k_sw: 0.12525771985922576, dphi_a_st: -0.004467243047276964, bias: -0.2526962204179869}
      inter_leg: {phi_t_st: 0.2187744481572666, phi_il: 0.006623538847568655, phi_k_st: 0.0838505687276344, phi_k_sw: -0.10372036696044963, phi_a_st: 0.04821894899865611, dphi_il: -0.3187725466629811, bias: 0.7321548161040605}
      stance_knee: {phi_k_st: -0.0841550061931937, dphi_k_st: 0.004211779449734693, bias: 0.09649909267878908}
      swing_knee: {phi_k_sw: 0.11436993155486029, dphi_k_sw: -0.04921049434469294, bias: -0.11196056403131757}
      stance_ankle: {phi_b: -0.01727623105486567, phi_k_st: -0.0472973277311445, phi_a_st: 0.2155089086007506, phi_a_sw: 0.08833884945261088, dphi_t_st: 0.05339697939608239, dphi_il: 0.049077112467930804, dphi_k_st: -0.1791698670698371, dphi_a_st: 0.025780538481752054, dphi_a_sw: 0.04870140371796445, bias: -0.39424882602730515}
      swing_ankle: {phi_a_sw: -0.0768069756879042, dphi_a_sw: 0.1130496563398532, bias: -0.009992205341333067}
      hip_adduction: {phi_a_st: 0.12128196974121846, dphi_a_st: 0.00991180488954983, phi_roll: -0.03127213504048271, phi_yaw: -0.0686634538581366, phi_add: 0.10990573752800006, dphi_roll: 0.3070756574697113, dphi_yaw: 0.08531677283571737, dphi_add: 0.010027774942752265, bias: 0.1721018697258799}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919553635883816, inter_leg: 1.1191569578807512, stance_knee: 1.0653958689034062, swing_knee: 1.0523169776192247, stance_ankle: 1.0230845232638248, swing_ankle: 0.9574772251665462, hip_adduction: 1.0116201469943642}
    pd_gains:
      upper_body: {kp: 36.82816971025122, kd: 1.0844729939649684}
      inter_leg: {kp: 27.979507705369464, kd: 0.3096691691796515}
      stance_knee: {kp: 39.58471743195242, kd: 1.2090853923835445}
      swing_knee: {kp: 2.654971081636727, kd: 0.06804601868028345}
      stance_ankle: {kp: 34.442843785514576, kd: 0.4230013440528479}
      swing_ankle: {kp: 6.664742013334171, kd: 0.4170564409369298}
      hip_adduction: {kp: 15.602574641145, kd: 1.1465487531468805}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13810478721693914, phi_a_st: 0.10163181364908812, dphi_b: -0.19064848170357418, dphi_k_st: 0.05945870092363262, dphi_k_sw: 0.10701141844190806, dphi_a_st: -0.028038825112094143, bias: -0.25347318230885013}
      inter_leg: {phi_t_st: 0.21511872880513597, phi_il: 0.012203955337526405, phi_k_st: 0.08712775589277177, phi_k_sw: -0.11676995054187847, phi_a_st: 0.06896364406444958, dphi_il: -0.3396633854718637, bias: 0.7651172867223144}
      stance_knee: {phi_k_st: -0.08872092220284591, dphi_k_st: 0.011148688347145119, bias: 0.1023003099709567}
      swing_knee: {phi_k_sw: 0.06942407629562897, dphi_k_sw: -0.03423592538624652, bias: -0.08935203919306846}
      stance_ankle: {phi_b: -0.003896341079332075, phi_k_st: -0.031130026905430288, phi_a_st: 0.21446964678787725, phi_a_sw: 0.12605209855563512, dphi_t_st: 0.03864208437976195, dphi_il: 0.03666556597639844, dphi_k_st: -0.1197434554876041, dphi_a_st: 0.017326904628527928, dphi_a_sw: 0.03267307008731411, bias: -0.4301665236367027}
      swing_ankle: {phi_a_sw: -0.07320145263759784, dphi_a_sw: 0.10472239080969872, bias: -0.01690826048707773}
      hip_adduction: {phi_a_st: 0.09529117951152623, dphi_a_st: 0.010730318369629871, phi_roll: -0.02703308747677354, phi_yaw: -0.07960933477481588, phi_add: 0.09055951700305027, dphi_roll: 0.288384928223796, dphi_yaw: 0.09542577455143036, dphi_add: 0.003180911288274692, bias: 0.16253877106052084}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9654918457134394, inter_leg: 1.1215117638920378, stance_knee: 1.0444166273705107, swing_knee: 1.0675960884223201, stance_ankle: 1.0254126618206503, swing_ankle: 0.9523757842654442, hip_adduction: 0.9692985674529989}
    pd_gains:
      upper_body: {kp: 36.83803370610032, kd: 1.1028113797032923}
      inter_leg: {kp: 28.05016122063735, kd: 0.2873591265897441}
      stance_knee: {kp: 39.590191415936694, kd: 1.209460921581749}
      swing_knee: {kp: 2.6120809349206504, kd: 0.05411612978822255}
      stance_ankle: {kp: 34.46374760604838, kd: 0.4783111634242163}
      swing_ankle: {kp: 6.666021634938046, kd: 0.4239942862988418}
      hip_adduction: {kp: 15.6046271988279, kd: 1.1420583800993447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13229081173919563, phi_a_st: 0.08974947327052347, dphi_b: -0.18316205996391527, dphi_k_st: 0.05360996959599846, dphi_k_sw: 0.12832933396763185, dphi_a_st: -0.051187207216772834, bias: -0.24122861294043416}
      inter_leg: {phi_t_st: 0.23788801080816618, phi_il: 0.013804114270314898, phi_k_st: 0.07376409778189671, phi_k_sw: -0.07742315163991313, phi_a_st: 0.04906293116710212, dphi_il: -0.3244321950955604, bias: 0.7780251598928071}
      stance_knee: {phi_k_st: -0.1046255401451876, dphi_k_st: -0.00857983912410132, bias: 0.0799622288475149}
      swing_knee: {phi_k_sw: 0.11190210479319546, dphi_k_sw: -0.05756013745995945, bias: -0.10442487148765112}
      stance_ankle: {phi_b: -0.03629012220445785, phi_k_st: -0.04340039600399462, phi_a_st: 0.2021715883523203, phi_a_sw: 0.07809135877591075, dphi_t_st: 0.04036350115227467, dphi_il: 0.042176568648141774, dphi_k_st: -0.13760322749045764, dphi_a_st: 0.014557898623401455, dphi_a_sw: 0.03695760943186687, bias: -0.40033376055955294}
      swing_ankle: {phi_a_sw: -0.08896539101871377, dphi_a_sw: 0.09995746536808807, bias: -0.0071520874534374106}
      hip_adduction: {phi_a_st: 0.09815861880302489, dphi_a_st: 0.008715571366016348, phi_roll: -0.019039984290723573, phi_yaw: -0.08762529361176292, phi_add: 0.08857664730988321, dphi_roll: 0.30444512079019254, dphi_yaw: 0.10586314857551611, dphi_add: -0.00736356658541111, bias: 0.19007458496224905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279215341649214, inter_leg: 1.1160241789558571, stance_knee: 1.0224542536678798, swing_knee: 1.0216586180696117, stance_ankle: 1.0252308067056053, swing_ankle: 0.9638194941187954, hip_adduction: 0.9782148490007647}
    pd_gains:
      upper_body: {kp: 36.839477427459585, kd: 1.076992152388221}
      inter_leg: {kp: 28.055100645627338, kd: 0.3049833289423937}
      stance_knee: {kp: 39.622125177833695, kd: 1.2221756039847658}
      swing_knee: {kp: 2.6458253348288667, kd: 0.03767495338656625}
      stance_ankle: {kp: 34.418764591772494, kd: 0.4650881190544016}
      swing_ankle: {kp: 6.629054364797717, kd: 0.4243215908795942}
      hip_adduction: {kp: 15.627271490248711, kd: 1.1429754385303799}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14148274240575415, phi_a_st: 0.09489098601676403, dphi_b: -0.17658474117723993, dphi_k_st: 0.04526514585163116, dphi_k_sw: 0.08539812641480146, dphi_a_st: -0.020974579333630873, bias: -0.2649035900512869}
      inter_leg: {phi_t_st: 0.20075840544642742, phi_il: 0.04265028945321023, phi_k_st: 0.06513858262968003, phi_k_sw: -0.0903458077510453, phi_a_st: 0.07236909295644459, dphi_il: -0.32531485666153326, bias: 0.7429849110844405}
      stance_knee: {phi_k_st: -0.0830318118651883, dphi_k_st: 0.012162117156819467, bias: 0.08554824402334149}
      swing_knee: {phi_k_sw: 0.11566759452278425, dphi_k_sw: -0.03162722808471462, bias: -0.1063918516804041}
      stance_ankle: {phi_b: -0.00806607226967036, phi_k_st: -0.04812893700742687, phi_a_st: 0.2089598690450982, phi_a_sw: 0.1216366433149883, dphi_t_st: 0.053365184594503484, dphi_il: 0.04169176220807941, dphi_k_st: -0.12287456964343144, dphi_a_st: 0.043414490192310105, dphi_a_sw: 0.034668670561623545, bias: -0.40803797305136663}
      swing_ankle: {phi_a_sw: -0.08012879296013134, dphi_a_sw: 0.10222659610662105, bias: -0.00796168848266745}
      hip_adduction: {phi_a_st: 0.09886436160530843, dphi_a_st: -0.014691328428340804, phi_roll: -0.024520501164360185, phi_yaw: -0.0801342382058838, phi_add: 0.10239015244913507, dphi_roll: 0.28239736621541506, dphi_yaw: 0.07754666486875139, dphi_add: 0.029113987490450348, bias: 0.18646085637386678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358060344709895, inter_leg: 1.1177152706092746, stance_knee: 1.0493585539135963, swing_knee: 1.0221437255108126, stance_ankle: 1.0193624231579839, swing_ankle: 0.9641417206530795, hip_adduction: 0.9481825613379832}
    pd_gains:
      upper_body: {kp: 36.83850571111364, kd: 1.0797735702574567}
      inter_leg: {kp: 28.073661241956366, kd: 0.2632586341702762}
      stance_knee: {kp: 39.618372065450814, kd: 1.2469518250760026}
      swing_knee: {kp: 2.6222123455137543, kd: 0.040274880480779165}
      stance_ankle: {kp: 34.466815936807365, kd: 0.49243580940559745}
      swing_ankle: {kp: 6.665021017783991, kd: 0.4360218430697997}
      hip_adduction: {kp: 15.633102831844933, kd: 1.1510210404684822}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16118999007269155, phi_a_st: 0.07188175198630439, dphi_b: -0.17686559365908838, dphi_k_st: 0.044584395407270064, dphi_k_sw: 0.11869921137100808, dphi_a_st: -0.008520449582237988, bias: -0.22053382053175033}
      inter_leg: {phi_t_st: 0.2221072958436263, phi_il: 0.05289162428598898, phi_k_st: 0.08378308225233293, phi_k_sw: -0.10083710397859541, phi_a_st: 0.07009971389016037, dphi_il: -0.32569832154470874, bias: 0.7501625135778}
      stance_knee: {phi_k_st: -0.09041537716881298, dphi_k_st: 0.0073448472184297845, bias: 0.0940621778622876}
      swing_knee: {phi_k_sw: 0.11898913533305233, dphi_k_sw: -0.046588273870355454, bias: -0.10223314036747828}
      stance_ankle: {phi_b: -0.029852089858089167, phi_k_st: -0.04230310281235726, phi_a_st: 0.21410735666112957, phi_a_sw: 0.10841394237694994, dphi_t_st: 0.03710371314101099, dphi_il: 0.037897897059921956, dphi_k_st: -0.1850834632625968, dphi_a_st: 0.029195348688424154, dphi_a_sw: 0.026613315312435895, bias: -0.39377917270923873}
      swing_ankle: {phi_a_sw: -0.08803974037753132, dphi_a_sw: 0.10623054511793371, bias: -0.0014788889863086218}
      hip_adduction: {phi_a_st: 0.10380719779532496, dphi_a_st: 0.011392645725946032, phi_roll: -0.037094126869001334, phi_yaw: -0.0716978419402649, phi_add: 0.10044617675676358, dphi_roll: 0.2815643713227124, dphi_yaw: 0.09440528708807573, dphi_add: 0.014662351144039128, bias: 0.1762980342254398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332389924800455, inter_leg: 1.1150400088261154, stance_knee: 1.0148280652196393, swing_knee: 1.0094366933287338, stance_ankle: 1.0224556135484075, swing_ankle: 0.9390187104150882, hip_adduction: 1.0204160738850514}
    pd_gains:
      upper_body: {kp: 36.8273918775168, kd: 1.0780260925851046}
      inter_leg: {kp: 27.996889706429965, kd: 0.3043599521540964}
      stance_knee: {kp: 39.59399753417643, kd: 1.221490341056429}
      swing_knee: {kp: 2.685908140633077, kd: 0.04976840201639976}
      stance_ankle: {kp: 34.452019738903275, kd: 0.4871224991600567}
      swing_ankle: {kp: 6.6325090612814055, kd: 0.417180516207237}
      hip_adduction: {kp: 15.607144811770064, kd: 1.1833834536478478}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1413153751258406, phi_a_st: 0.08558259177648397, dphi_b: -0.1736176019993582, dphi_k_st: 0.05073911894420659, dphi_k_sw: 0.10456661924081441, dphi_a_st: 0.003757769835370698, bias: -0.25718698296537745}
      inter_leg: {phi_t_st: 0.23277271144365014, phi_il: 0.013786916315331917, phi_k_st: 0.08509003451054384, phi_k_sw: -0.0969356213119318, phi_a_st: 0.07845879837121178, dphi_il: -0.3090936963331894, bias: 0.75047376913576}
      stance_knee: {phi_k_st: -0.08574636042361908, dphi_k_st: -0.006924801631093624, bias: 0.09312779567878703}
      swing_knee: {phi_k_sw: 0.11070976732043256, dphi_k_sw: -0.014447499704860166, bias: -0.10535932457528586}
      stance_ankle: {phi_b: -0.015359055693041836, phi_k_st: -0.05178100783244072, phi_a_st: 0.20571250148773287, phi_a_sw: 0.09401270493145993, dphi_t_st: 0.053373339697469074, dphi_il: 0.03396741364353535, dphi_k_st: -0.12171516193989018, dphi_a_st: 0.00928072186941822, dphi_a_sw: 0.03708310807947011, bias: -0.3980986595150342}
      swing_ankle: {phi_a_sw: -0.10179156150300289, dphi_a_sw: 0.11502240795471433, bias: -0.011215282361079784}
      hip_adduction: {phi_a_st: 0.09783079204453048, dphi_a_st: 0.014552533666668106, phi_roll: -0.0440094045574518, phi_yaw: -0.08342693835700644, phi_add: 0.10059761853449571, dphi_roll: 0.29319704097026866, dphi_yaw: 0.11048758761661429, dphi_add: 0.004516553074601519, bias: 0.1690700145173705}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9688472185128363, inter_leg: 1.1287652936115162, stance_knee: 1.0568947166354024, swing_knee: 1.0757633696009101, stance_ankle: 1.0266044071627303, swing_ankle: 0.9656196378728341, hip_adduction: 0.9952785722243415}
    pd_gains:
      upper_body: {kp: 36.831004695476985, kd: 1.0993577846067106}
      inter_leg: {kp: 28.054077384617532, kd: 0.2890005977018541}
      stance_knee: {kp: 39.59170187698177, kd: 1.1973167374590656}
      swing_knee: {kp: 2.620182637325361, kd: 0.04854103843232914}
      stance_ankle: {kp: 34.48018099858412, kd: 0.45758206651547506}
      swing_ankle: {kp: 6.640314037571905, kd: 0.4237900041158292}
      hip_adduction: {kp: 15.620401638246827, kd: 1.1347750014499864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13905135024502893, phi_a_st: 0.09606718997498422, dphi_b: -0.1829187967690699, dphi_k_st: 0.09920749144208484, dphi_k_sw: 0.1286109061077984, dphi_a_st: -0.04478825252066151, bias: -0.2613188634107592}
      inter_leg: {phi_t_st: 0.23561034315910823, phi_il: 0.01573170577259648, phi_k_st: 0.07980283213577515, phi_k_sw: -0.06308174866527078, phi_a_st: 0.07435502082429392, dphi_il: -0.3368246574975449, bias: 0.7598585336266942}
      stance_knee: {phi_k_st: -0.08882634223296243, dphi_k_st: 0.027312981407726023, bias: 0.08804315965499916}
      swing_knee: {phi_k_sw: 0.10973531271686483, dphi_k_sw: -0.05965476658843935, bias: -0.1123890491481742}
      stance_ankle: {phi_b: -0.0346247406924263, phi_k_st: -0.05089416742236823, phi_a_st: 0.2031884615521819, phi_a_sw: 0.0657503493720117, dphi_t_st: 0.051167298596245206, dphi_il: 0.03983097220016885, dphi_k_st: -0.12554215141529335, dphi_a_st: 0.006783020785937304, dphi_a_sw: 0.06362474689044932, bias: -0.40770693195639696}
      swing_ankle: {phi_a_sw: -0.08514574621872248, dphi_a_sw: 0.11663986224345006, bias: 0.00024335280225324003}
      hip_adduction: {phi_a_st: 0.09842353399865958, dphi_a_st: 0.010834389646011452, phi_roll: -0.012830241643580154, phi_yaw: -0.08831746336972618, phi_add: 0.09415119797543728, dphi_roll: 0.294609041270269, dphi_yaw: 0.10134864321331988, dphi_add: -0.0028009515649432804, bias: 0.18731763399583426}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262799636225063, inter_leg: 1.124403922878059, stance_knee: 1.0137855883029434, swing_knee: 1.013769208498251, stance_ankle: 1.0305193170925544, swing_ankle: 0.9676283816762189, hip_adduction: 1.0260659785218016}
    pd_gains:
      upper_body: {kp: 36.82356466389251, kd: 1.0778652652308336}
      inter_leg: {kp: 28.05921167179069, kd: 0.290091008219549}
      stance_knee: {kp: 39.613922734090835, kd: 1.2207669230484395}
      swing_knee: {kp: 2.610017395284385, kd: 0.0440479322120929}
      stance_ankle: {kp: 34.42386166332566, kd: 0.4754058623138041}
      swing_ankle: {kp: 6.639792772461917, kd: 0.42504367079791316}
      hip_adduction: {kp: 15.624620909971272, kd: 1.1356016140478444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1386094619782242, phi_a_st: 0.08898689284620734, dphi_b: -0.16861016839164633, dphi_k_st: 0.052923627852999006, dphi_k_sw: 0.08502807432357701, dphi_a_st: -0.028301871025071052, bias: -0.2590806415695799}
      inter_leg: {phi_t_st: 0.20736478223103258, phi_il: 0.026313324808431224, phi_k_st: 0.07750085756084046, phi_k_sw: -0.08403314238058832, phi_a_st: 0.07363748419007674, dphi_il: -0.3282255220615669, bias: 0.7575750799084087}
      stance_knee: {phi_k_st: -0.07285452239413498, dphi_k_st: 0.02210832529638672, bias: 0.09330425336351086}
      swing_knee: {phi_k_sw: 0.11165548344504676, dphi_k_sw: -0.0336035737272007, bias: -0.09934923705228874}
      stance_ankle: {phi_b: -0.013638123952265649, phi_k_st: -0.04230297550698283, phi_a_st: 0.2022729217664606, phi_a_sw: 0.10039425006381344, dphi_t_st: 0.05359727299573307, dphi_il: 0.03969869618034814, dphi_k_st: -0.11475879237575726, dphi_a_st: 0.035324602142004016, dphi_a_sw: 0.040983160803363734, bias: -0.38042845638786504}
      swing_ankle: {phi_a_sw: -0.08374600778804309, dphi_a_sw: 0.09972002773975704, bias: -0.01931923644679409}
      hip_adduction: {phi_a_st: 0.11378387821524265, dphi_a_st: 0.001393448410030508, phi_roll: -0.032660398608036, phi_yaw: -0.07764366010898836, phi_add: 0.09424593507469803, dphi_roll: 0.28411012148500947, dphi_yaw: 0.12420575380059848, dphi_add: -0.006998521506518349, bias: 0.19015629761505295}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307391927483314, inter_leg: 1.0932288111148092, stance_knee: 1.0235033659878638, swing_knee: 1.0212320058134814, stance_ankle: 1.0305665393324974, swing_ankle: 0.9489677774390953, hip_adduction: 1.0053633517990082}
    pd_gains:
      upper_body: {kp: 36.84195240456617, kd: 1.089065058059113}
      inter_leg: {kp: 27.9894469080786, kd: 0.2899349781439219}
      stance_knee: {kp: 39.599756546735755, kd: 1.2511624617239363}
      swing_knee: {kp: 2.6437223627409856, kd: 0.03528215050243583}
      stance_ankle: {kp: 34.4672849146944, kd: 0.485633497727361}
      swing_ankle: {kp: 6.657067094765968, kd: 0.3885968822607274}
      hip_adduction: {kp: 15.613449937028859, kd: 1.1495377671119935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14810103903745883, phi_a_st: 0.12509922542240512, dphi_b: -0.1815569846916111, dphi_k_st: 0.053083567149687545, dphi_k_sw: 0.110583838224425, dphi_a_st: -0.008991334296959667, bias: -0.24615810790063136}
      inter_leg: {phi_t_st: 0.21737766120569194, phi_il: 0.007825421734937783, phi_k_st: 0.08853473813617185, phi_k_sw: -0.06605361478653338, phi_a_st: 0.07208178189467004, dphi_il: -0.3318641311586686, bias: 0.7280305602358047}
      stance_knee: {phi_k_st: -0.09453451685489035, dphi_k_st: -0.0021174147778081406, bias: 0.08869126547060063}
      swing_knee: {phi_k_sw: 0.11908007200519567, dphi_k_sw: -0.026539696344824865, bias: -0.1239366046542102}
      stance_ankle: {phi_b: -0.029117222746328827, phi_k_st: -0.03893183655858064, phi_a_st: 0.19549959658064323, phi_a_sw: 0.11640989975510653, dphi_t_st: 0.030500172052628255, dphi_il: 0.02492826431600667, dphi_k_st: -0.13575364953136343, dphi_a_st: 0.030307100900232694, dphi_a_sw: 0.03308285705640833, bias: -0.3708278340950475}
      swing_ankle: {phi_a_sw: -0.10075044493906829, dphi_a_sw: 0.11048991837877423, bias: -0.005733287010547803}
      hip_adduction: {phi_a_st: 0.10109955137344757, dphi_a_st: 0.01360793303992494, phi_roll: -0.04043512692207791, phi_yaw: -0.07834322244177061, phi_add: 0.10836720023406078, dphi_roll: 0.310929937238452, dphi_yaw: 0.06795276495788527, dphi_add: 0.04171134396225547, bias: 0.18093694806351912}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9230193030285353, inter_leg: 1.0976500106247515, stance_knee: 1.0432231692102751, swing_knee: 1.0241429284563774, stance_ankle: 1.0183559099481332, swing_ankle: 0.9644149425457815, hip_adduction: 1.006520228271604}
    pd_gains:
      upper_body: {kp: 36.85802767953472, kd: 1.0684869242450288}
      inter_leg: {kp: 27.98974715844149, kd: 0.27545005961733243}
      stance_knee: {kp: 39.6232479691396, kd: 1.2062202608352912}
      swing_knee: {kp: 2.6149336426925576, kd: 0.04838596021049099}
      stance_ankle: {kp: 34.461555004594175, kd: 0.4855957068741213}
      swing_ankle: {kp: 6.621397641330698, kd: 0.37928069014325827}
      hip_adduction: {kp: 15.584602356780602, kd: 1.170310651560179}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15156296996520544, phi_a_st: 0.08137979830820137, dphi_b: -0.16084238417233235, dphi_k_st: 0.059573485897432964, dphi_k_sw: 0.07768459173887743, dphi_a_st: -0.06076635716751833, bias: -0.21320358276883705}
      inter_leg: {phi_t_st: 0.2121132882737768, phi_il: 0.016186748161010282, phi_k_st: 0.07845794878357779, phi_k_sw: -0.056737895227912304, phi_a_st: 0.04102422020535531, dphi_il: -0.3252119348852041, bias: 0.7338667015716256}
      stance_knee: {phi_k_st: -0.11572022274803088, dphi_k_st: -0.023537911368623782, bias: 0.07889706165740651}
      swing_knee: {phi_k_sw: 0.12243029437990446, dphi_k_sw: -0.04612786622804735, bias: -0.09419387008547103}
      stance_ankle: {phi_b: -0.007072050111541552, phi_k_st: -0.031945458243408345, phi_a_st: 0.20718398964790916, phi_a_sw: 0.08730861227872032, dphi_t_st: 0.038135131115117606, dphi_il: 0.06306562794083813, dphi_k_st: -0.12847902087852886, dphi_a_st: 0.0330075361266548, dphi_a_sw: 0.044552364541041625, bias: -0.3779376511472331}
      swing_ankle: {phi_a_sw: -0.08429470954823551, dphi_a_sw: 0.13701841039177032, bias: -0.01686983794061534}
      hip_adduction: {phi_a_st: 0.1503677465213536, dphi_a_st: 0.011796516466504574, phi_roll: -0.008569066066423811, phi_yaw: -0.08949033580974367, phi_add: 0.08418689307745718, dphi_roll: 0.2688611891533052, dphi_yaw: 0.10647094597093863, dphi_add: 0.009133655677290216, bias: 0.17137267561980746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9193665717525967, inter_leg: 1.0844944433640122, stance_knee: 1.0503637812051596, swing_knee: 1.008670112605817, stance_ankle: 1.0182280136575275, swing_ankle: 0.9632345688694567, hip_adduction: 0.9573365883484135}
    pd_gains:
      upper_body: {kp: 36.83561395570804, kd: 1.0881768839875705}
      inter_leg: {kp: 27.995105186547974, kd: 0.32314365929994887}
      stance_knee: {kp: 39.617719901834754, kd: 1.211376700205365}
      swing_knee: {kp: 2.672791497892925, kd: 0.051218466935023826}
      stance_ankle: {kp: 34.470640853628524, kd: 0.4686645541801337}
      swing_ankle: {kp: 6.631469119409022, kd: 0.41614266795279914}
      hip_adduction: {kp: 15.617681983915515, kd: 1.165598929443033}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14703971938991986, phi_a_st: 0.07476654804452187, dphi_b: -0.17282356418517994, dphi_k_st: 0.057699653816660826, dphi_k_sw: 0.08398406957767197, dphi_a_st: -0.06320565463253962, bias: -0.2646429128969047}
      inter_leg: {phi_t_st: 0.2291276839077394, phi_il: 0.011232259271885113, phi_k_st: 0.05559555255237277, phi_k_sw: -0.03815234123388815, phi_a_st: 0.033821356915629146, dphi_il: -0.31724705492092564, bias: 0.7402149237991617}
      stance_knee: {phi_k_st: -0.08781043767913957, dphi_k_st: 0.0351105190996899, bias: 0.11462888227873261}
      swing_knee: {phi_k_sw: 0.11869689972674094, dphi_k_sw: -0.04839592139283981, bias: -0.10352331237728081}
      stance_ankle: {phi_b: -0.025848460404060247, phi_k_st: -0.053659700049287856, phi_a_st: 0.20718465386939675, phi_a_sw: 0.07987208948559067, dphi_t_st: 0.052197021099109085, dphi_il: 0.05609123227484565, dphi_k_st: -0.13310626877678547, dphi_a_st: 0.007654807499439829, dphi_a_sw: 0.02953953765312848, bias: -0.3768342032194481}
      swing_ankle: {phi_a_sw: -0.07305702018433295, dphi_a_sw: 0.10896937115477807, bias: 0.004434376878673465}
      hip_adduction: {phi_a_st: 0.08790376374651351, dphi_a_st: 0.01973626668429691, phi_roll: -0.0111717210409846, phi_yaw: -0.08971812556009258, phi_add: 0.09422292472776136, dphi_roll: 0.27715448042059226, dphi_yaw: 0.11907282156126538, dphi_add: 0.014150809098058633, bias: 0.19183503222410841}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9153708323523756, inter_leg: 1.1218680454002234, stance_knee: 1.03017308186338, swing_knee: 1.016057093066052, stance_ankle: 1.0250512125881241, swing_ankle: 0.9611328215458302, hip_adduction: 0.9891259768098979}
    pd_gains:
      upper_body: {kp: 36.82792660064424, kd: 1.0884220991976419}
      inter_leg: {kp: 27.97521940483905, kd: 0.270304239820729}
      stance_knee: {kp: 39.602607702867594, kd: 1.2428078384676926}
      swing_knee: {kp: 2.615872628813152, kd: 0.04378207851023148}
      stance_ankle: {kp: 34.463695946125554, kd: 0.4800851269942112}
      swing_ankle: {kp: 6.671649865968053, kd: 0.4299426869481384}
      hip_adduction: {kp: 15.622086341877791, kd: 1.1340910695049253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14072568764662213, phi_a_st: 0.09697252848773592, dphi_b: -0.17263423211842463, dphi_k_st: 0.04342102609266034, dphi_k_sw: 0.1118913150893234, dphi_a_st: -0.02784421412811286, bias: -0.2567230493921812}
      inter_leg: {phi_t_st: 0.22173378564677823, phi_il: 0.009973830244538262, phi_k_st: 0.06848865048438747, phi_k_sw: -0.06491665297791006, phi_a_st: 0.05010005392449644, dphi_il: -0.31040382277105893, bias: 0.7406209243078128}
      stance_knee: {phi_k_st: -0.07969336843859726, dphi_k_st: 0.040751330675200884, bias: 0.08176562712973336}
      swing_knee: {phi_k_sw: 0.08232504171339189, dphi_k_sw: -0.050059745397777036, bias: -0.105629821099103}
      stance_ankle: {phi_b: 0.0033016751430438767, phi_k_st: -0.03794005575746431, phi_a_st: 0.1992554069360901, phi_a_sw: 0.09385386251753798, dphi_t_st: 0.03519214282812301, dphi_il: 0.03701625413723134, dphi_k_st: -0.13666750447740753, dphi_a_st: 0.014864114651946501, dphi_a_sw: 0.05594375707707973, bias: -0.40160452839781946}
      swing_ankle: {phi_a_sw: -0.09137867602596546, dphi_a_sw: 0.11860896988330721, bias: -0.008052868563126623}
      hip_adduction: {phi_a_st: 0.10887399853544077, dphi_a_st: 0.014906514736834707, phi_roll: -0.004228710864801118, phi_yaw: -0.1048770201641945, phi_add: 0.0985447378859107, dphi_roll: 0.27268992408976583, dphi_yaw: 0.09121562352330034, dphi_add: 0.002068220060798108, bias: 0.18049379613266667}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9227799858396052, inter_leg: 1.1160755503748392, stance_knee: 1.0217644997763549, swing_knee: 1.029634446150812, stance_ankle: 1.0176844144902863, swing_ankle: 0.9669844443662945, hip_adduction: 1.0294565519386478}
    pd_gains:
      upper_body: {kp: 36.83828127849875, kd: 1.0727533715476139}
      inter_leg: {kp: 27.979490418517265, kd: 0.3019187527846394}
      stance_knee: {kp: 39.59077482959365, kd: 1.2077237014064455}
      swing_knee: {kp: 2.627184796939767, kd: 0.0523421546022966}
      stance_ankle: {kp: 34.43735893719144, kd: 0.4809083808048554}
      swing_ankle: {kp: 6.674648906439453, kd: 0.40153324184972006}
      hip_adduction: {kp: 15.628317468268252, kd: 1.1394503825656428}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12614905765870804, phi_a_st: 0.07361731895637752, dphi_b: -0.17465019800934622, dphi_k_st: 0.054800289956805845, dphi_k_sw: 0.07255644732699855, dphi_a_st: -0.027736280241423824, bias: -0.2613833453043323}
      inter_leg: {phi_t_st: 0.16549768773839438, phi_il: 0.04851749527073348, phi_k_st: 0.04114579698188604, phi_k_sw: -0.0840159905897863, phi_a_st: 0.06234946052165355, dphi_il: -0.3003165175034631, bias: 0.7528957603316146}
      stance_knee: {phi_k_st: -0.08500233705302825, dphi_k_st: -0.0012584184707325214, bias: 0.08693125538404001}
      swing_knee: {phi_k_sw: 0.10610846148272483, dphi_k_sw: -0.04387145835561637, bias: -0.11213690979509462}
      stance_ankle: {phi_b: -0.014486172283306405, phi_k_st: -0.054440492547694376, phi_a_st: 0.202731101981439, phi_a_sw: 0.08785914020293441, dphi_t_st: 0.046524711356905196, dphi_il: 0.04146452555229211, dphi_k_st: -0.18057929747345258, dphi_a_st: 0.012909784926241072, dphi_a_sw: 0.034325456452040104, bias: -0.39930874814595313}
      swing_ankle: {phi_a_sw: -0.08849329850910725, dphi_a_sw: 0.10534936261268976, bias: -0.0006041345954754035}
      hip_adduction: {phi_a_st: 0.14354867591204945, dphi_a_st: 0.0071860722338555625, phi_roll: -0.029898737984536666, phi_yaw: -0.0848410883073026, phi_add: 0.08521404483766938, dphi_roll: 0.2844039930196446, dphi_yaw: 0.10179234005127905, dphi_add: 0.062187875209252286, bias: 0.18822297472475147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172616550637805, inter_leg: 1.111434238418551, stance_knee: 1.0152911659842425, swing_knee: 1.0360481878945729, stance_ankle: 1.0332614056254095, swing_ankle: 0.9642238778584927, hip_adduction: 1.0051956539090343}
    pd_gains:
      upper_body: {kp: 36.83085739003062, kd: 1.0898884022796496}
      inter_leg: {kp: 27.979490418517265, kd: 0.28386469111217355}
      stance_knee: {kp: 39.594548532574485, kd: 1.2459190337456}
      swing_knee: {kp: 2.604758256997349, kd: 0.04835378866872326}
      stance_ankle: {kp: 34.458997287459894, kd: 0.47830301953938353}
      swing_ankle: {kp: 6.669365953111988, kd: 0.40153324184972006}
      hip_adduction: {kp: 15.628317468268252, kd: 1.1326498267033842}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14160939057302052, phi_a_st: 0.07361731895637752, dphi_b: -0.17854534524051652, dphi_k_st: 0.059934861258417446, dphi_k_sw: 0.07255644732699855, dphi_a_st: -0.027039138780979, bias: -0.26081973075345005}
      inter_leg: {phi_t_st: 0.22037421734327414, phi_il: 0.03599845035067395, phi_k_st: 0.09192652571888336, phi_k_sw: -0.08746181693081445, phi_a_st: 0.05160376654421994, dphi_il: -0.3003165175034631, bias: 0.7539756648685194}
      stance_knee: {phi_k_st: -0.08500233705302825, dphi_k_st: -0.004603085005509119, bias: 0.08976954368858238}
      swing_knee: {phi_k_sw: 0.08222381828345213, dphi_k_sw: -0.05012558801656674, bias: -0.10452134924341976}
      stance_ankle: {phi_b: -0.024534672003557616, phi_k_st: -0.054440492547694376, phi_a_st: 0.21384811242589993, phi_a_sw: 0.09151727648374541, dphi_t_st: 0.06471860668552017, dphi_il: 0.04146452555229211, dphi_k_st: -0.1784444158970319, dphi_a_st: 0.012909784926241072, dphi_a_sw: 0.028679613900809746, bias: -0.39235408510218694}
      swing_ankle: {phi_a_sw: -0.08898744736883969, dphi_a_sw: 0.1130139352518329, bias: -0.0027186932518039456}
      hip_adduction: {phi_a_st: 0.11027726229927559, dphi_a_st: 0.0071860722338555625, phi_roll: -0.022019267959032276, phi_yaw: -0.07332267629990513, phi_add: 0.0919587508278983, dphi_roll: 0.2892294763398887, dphi_yaw: 0.10179234005127905, dphi_add: 0.024380736576342526, bias: 0.18822297472475147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9222794195765621, inter_leg: 1.116002351206953, stance_knee: 1.0720712956602714, swing_knee: 1.014946835008056, stance_ankle: 1.0290440559386644, swing_ankle: 0.9611675316136641, hip_adduction: 0.9959277579547766}
    pd_gains:
      upper_body: {kp: 36.833479507128494, kd: 1.067889955942811}
      inter_leg: {kp: 27.976902616002047, kd: 0.2870275612084466}
      stance_knee: {kp: 39.59556157994413, kd: 1.1969536980534057}
      swing_knee: {kp: 2.6106007059585505, kd: 0.0412217205368203}
      stance_ankle: {kp: 34.402794944725144, kd: 0.442870192516582}
      swing_ankle: {kp: 6.637220653912942, kd: 0.4321275903189872}
      hip_adduction: {kp: 15.60179800369777, kd: 1.156212413101661}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14701486856917123, phi_a_st: 0.10137746915633633, dphi_b: -0.18090984946307026, dphi_k_st: 0.09912739464530938, dphi_k_sw: 0.10587581406345681, dphi_a_st: -0.041885630550719345, bias: -0.26066560495754443}
      inter_leg: {phi_t_st: 0.21206063377363904, phi_il: 0.01010161933924594, phi_k_st: 0.07565927782057315, phi_k_sw: -0.05653016138656326, phi_a_st: 0.034372785114587134, dphi_il: -0.32366657183938835, bias: 0.7349301694415649}
      stance_knee: {phi_k_st: -0.12352900528018701, dphi_k_st: -0.025524368623194495, bias: 0.08236599674388785}
      swing_knee: {phi_k_sw: 0.10925858807965885, dphi_k_sw: -0.04560756983304687, bias: -0.09836680225484892}
      stance_ankle: {phi_b: -0.007862648261900956, phi_k_st: -0.050559680038160984, phi_a_st: 0.20787729330810803, phi_a_sw: 0.08167291075484077, dphi_t_st: 0.046313692157245116, dphi_il: 0.044440528691577066, dphi_k_st: -0.14151451644347912, dphi_a_st: 0.003424806454593648, dphi_a_sw: 0.040058831835628875, bias: -0.3982757200095065}
      swing_ankle: {phi_a_sw: -0.08212696328312745, dphi_a_sw: 0.12017815770593471, bias: -0.001856466843215423}
      hip_adduction: {phi_a_st: 0.1473109231424733, dphi_a_st: 0.011043140205167962, phi_roll: -0.005611761671234559, phi_yaw: -0.057794768122609454, phi_add: 0.09741416903505484, dphi_roll: 0.27299752469509986, dphi_yaw: 0.054918712694594626, dphi_add: 0.0037961692657377155, bias: 0.1887640877046056}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9150558437328189, inter_leg: 1.1282741389659616, stance_knee: 1.0477818733542663, swing_knee: 1.0152478537549146, stance_ankle: 1.0184740040625153, swing_ankle: 0.9599589841293059, hip_adduction: 0.9622262331395807}
    pd_gains:
      upper_body: {kp: 36.83554570507848, kd: 1.0910723350909342}
      inter_leg: {kp: 28.064283319943364, kd: 0.2652302740079038}
      stance_knee: {kp: 39.624721649019875, kd: 1.2099746188733516}
      swing_knee: {kp: 2.6130491039415586, kd: 0.05350759566354392}
      stance_ankle: {kp: 34.46582562303497, kd: 0.4261888131580295}
      swing_ankle: {kp: 6.6285127030743825, kd: 0.398065766036528}
      hip_adduction: {kp: 15.611312605257861, kd: 1.1634472836992877}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1557085955120315, phi_a_st: 0.08784649298733664, dphi_b: -0.18838684474488307, dphi_k_st: 0.06586168932463417, dphi_k_sw: 0.07478003196276561, dphi_a_st: -0.04017297627795802, bias: -0.22142004740031862}
      inter_leg: {phi_t_st: 0.22419725702077706, phi_il: 0.018791954292547465, phi_k_st: 0.07180470619802284, phi_k_sw: -0.04795803271564192, phi_a_st: 0.06526044169224773, dphi_il: -0.3334780555866646, bias: 0.7306879357021069}
      stance_knee: {phi_k_st: -0.10858860787707092, dphi_k_st: -0.022455135669615753, bias: 0.08573789506873841}
      swing_knee: {phi_k_sw: 0.11099672543171774, dphi_k_sw: -0.055864790461266293, bias: -0.11405729430887973}
      stance_ankle: {phi_b: 0.008024532094233981, phi_k_st: -0.03927780280404246, phi_a_st: 0.2026969846236427, phi_a_sw: 0.0784129776955597, dphi_t_st: 0.07209217111361808, dphi_il: 0.043868295954228066, dphi_k_st: -0.1890679809145471, dphi_a_st: 0.008275107837091875, dphi_a_sw: 0.03618065555011177, bias: -0.37852822178089834}
      swing_ankle: {phi_a_sw: -0.07411825202120655, dphi_a_sw: 0.10906460359879594, bias: -0.025502929865507118}
      hip_adduction: {phi_a_st: 0.12879833474189714, dphi_a_st: 0.013952308705466161, phi_roll: -0.02188203511998511, phi_yaw: -0.07682100098562611, phi_add: 0.07840590484837302, dphi_roll: 0.27147135329945554, dphi_yaw: 0.10252612663495303, dphi_add: 0.017866359897928723, bias: 0.1647150838063323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189560764323973, inter_leg: 1.1138879489793392, stance_knee: 1.0334669686258084, swing_knee: 1.0588484864357481, stance_ankle: 1.0203800675695673, swing_ankle: 0.9630512912530329, hip_adduction: 0.9457207871152818}
    pd_gains:
      upper_body: {kp: 36.84684766700489, kd: 1.0778690291771087}
      inter_leg: {kp: 27.984230566917613, kd: 0.31951849997873205}
      stance_knee: {kp: 39.59337151645759, kd: 1.1989224962356135}
      swing_knee: {kp: 2.670390171924468, kd: 0.04381305665171677}
      stance_ankle: {kp: 34.459298333793384, kd: 0.44871026412192977}
      swing_ankle: {kp: 6.631029857691148, kd: 0.3877010475438642}
      hip_adduction: {kp: 15.584419764572063, kd: 1.1431173467796099}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14803799249238717, phi_a_st: 0.07924793217384699, dphi_b: -0.16437329495696895, dphi_k_st: 0.05473895042506935, dphi_k_sw: 0.10911688853777408, dphi_a_st: -0.06406697536692665, bias: -0.2462853561500259}
      inter_leg: {phi_t_st: 0.2197340899153799, phi_il: 0.009451375820223559, phi_k_st: 0.0743651047468124, phi_k_sw: -0.08865566428453459, phi_a_st: 0.0353085812801102, dphi_il: -0.31438540570257106, bias: 0.7718809553568081}
      stance_knee: {phi_k_st: -0.11705840001658374, dphi_k_st: -0.005501945900122978, bias: 0.08207347769653235}
      swing_knee: {phi_k_sw: 0.11074279771760266, dphi_k_sw: -0.04509768428579712, bias: -0.09736787437930705}
      stance_ankle: {phi_b: -0.02229459807197544, phi_k_st: -0.04325096915191237, phi_a_st: 0.20774226831115866, phi_a_sw: 0.07878078609730904, dphi_t_st: 0.07107103493973146, dphi_il: 0.06084243068032414, dphi_k_st: -0.1308465787138105, dphi_a_st: 0.02602778052619962, dphi_a_sw: 0.03287977862695622, bias: -0.37674351402981704}
      swing_ankle: {phi_a_sw: -0.0856271406232527, dphi_a_sw: 0.10441765042362627, bias: 0.0040318905851547265}
      hip_adduction: {phi_a_st: 0.09316180085114399, dphi_a_st: -0.0007653037606561285, phi_roll: -0.013284495578839796, phi_yaw: -0.09526388287185612, phi_add: 0.1024597620484658, dphi_roll: 0.2673969249116736, dphi_yaw: 0.10162054064499362, dphi_add: 0.019773337446833822, bias: 0.1927505550384881}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919881526430261, inter_leg: 1.1285464079394207, stance_knee: 1.0406008864577645, swing_knee: 1.0561161231928202, stance_ankle: 1.031549932588468, swing_ankle: 0.9645271448659278, hip_adduction: 1.023381094262594}
    pd_gains:
      upper_body: {kp: 36.83775076116114, kd: 1.0806284199827065}
      inter_leg: {kp: 27.982161073570442, kd: 0.3117521979909555}
      stance_knee: {kp: 39.631133257228235, kd: 1.1917728883200092}
      swing_knee: {kp: 2.611288311838282, kd: 0.05015486355478505}
      stance_ankle: {kp: 34.43847369696133, kd: 0.4289608634630876}
      swing_ankle: {kp: 6.622546701222147, kd: 0.38884756740970516}
      hip_adduction: {kp: 15.609342316649862, kd: 1.1717908289560155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13204022614152006, phi_a_st: 0.08932760049726758, dphi_b: -0.18696553500464763, dphi_k_st: 0.057686420882001294, dphi_k_sw: 0.07780418465012683, dphi_a_st: -0.03483793274176606, bias: -0.26774369306569673}
      inter_leg: {phi_t_st: 0.22376050598312938, phi_il: 0.019282797681801647, phi_k_st: 0.0922537720785725, phi_k_sw: -0.055169212298713494, phi_a_st: 0.07330864634370998, dphi_il: -0.32397065588157725, bias: 0.7642326235700561}
      stance_knee: {phi_k_st: -0.1002565416133704, dphi_k_st: -0.013032794760630868, bias: 0.08887868059175738}
      swing_knee: {phi_k_sw: 0.06398910194980365, dphi_k_sw: -0.03648525536209883, bias: -0.10625914795593562}
      stance_ankle: {phi_b: 0.005727640398217968, phi_k_st: -0.043829048313149176, phi_a_st: 0.2024027758042793, phi_a_sw: 0.07545085585513017, dphi_t_st: 0.06798745024996694, dphi_il: 0.03815396049485049, dphi_k_st: -0.18008046692606267, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.041089637679939645, bias: -0.3784356047365267}
      swing_ankle: {phi_a_sw: -0.07717666583882093, dphi_a_sw: 0.09668721768094829, bias: -0.01941482184899964}
      hip_adduction: {phi_a_st: 0.10874196301526479, dphi_a_st: 0.012765979391489327, phi_roll: -0.017299275157108197, phi_yaw: -0.08735744132734788, phi_add: 0.08071926511058895, dphi_roll: 0.27617765076546785, dphi_yaw: 0.09872568697323855, dphi_add: 0.01863277855393711, bias: 0.17070931063077308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9393245605462884, inter_leg: 1.1195477535464584, stance_knee: 1.0120967253457884, swing_knee: 1.0561161231928202, stance_ankle: 1.031549932588468, swing_ankle: 0.9453550533084475, hip_adduction: 1.0131509450699145}
    pd_gains:
      upper_body: {kp: 36.83478959828588, kd: 1.0806284199827065}
      inter_leg: {kp: 27.982161073570442, kd: 0.3141701945577526}
      stance_knee: {kp: 39.58442173504194, kd: 1.1917728883200092}
      swing_knee: {kp: 2.667007523775158, kd: 0.06234648358918964}
      stance_ankle: {kp: 34.46745206727323, kd: 0.4289608634630876}
      swing_ankle: {kp: 6.668439173139262, kd: 0.40870911935142246}
      hip_adduction: {kp: 15.639406911916254, kd: 1.1474898435847924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13204022614152006, phi_a_st: 0.0919512113302217, dphi_b: -0.18882504018119636, dphi_k_st: 0.05571820494638473, dphi_k_sw: 0.11338440415050291, dphi_a_st: -0.018705744071966506, bias: -0.260950111018224}
      inter_leg: {phi_t_st: 0.20692917122980495, phi_il: -0.0016469699700797256, phi_k_st: 0.0922537720785725, phi_k_sw: -0.08789361048793574, phi_a_st: 0.058017854814177684, dphi_il: -0.33672621066974956, bias: 0.7713192485808977}
      stance_knee: {phi_k_st: -0.07828726676864668, dphi_k_st: 0.04303486106433102, bias: 0.08705727353836339}
      swing_knee: {phi_k_sw: 0.06328182331339531, dphi_k_sw: -0.03648525536209883, bias: -0.11441443700849466}
      stance_ankle: {phi_b: -0.019538528464153545, phi_k_st: -0.043829048313149176, phi_a_st: 0.2024027758042793, phi_a_sw: 0.10209020813490273, dphi_t_st: 0.03503753579596718, dphi_il: 0.03458039515052156, dphi_k_st: -0.13109875537256852, dphi_a_st: 0.008689007992524535, dphi_a_sw: 0.04390859915829185, bias: -0.4121415946982428}
      swing_ankle: {phi_a_sw: -0.07529498195402932, dphi_a_sw: 0.09465125554632663, bias: -0.01273584558144134}
      hip_adduction: {phi_a_st: 0.10104675891054408, dphi_a_st: 0.01571198863419038, phi_roll: -0.02011687225908041, phi_yaw: -0.09684901489438859, phi_add: 0.09595527009449975, dphi_roll: 0.28031709343485417, dphi_yaw: 0.09561326038270207, dphi_add: 0.019047894243005268, bias: 0.18331424451342257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9104480847775029, inter_leg: 1.1042889669085072, stance_knee: 1.0150289216986323, swing_knee: 1.005893748119042, stance_ankle: 1.0305500245581432, swing_ankle: 0.9751905864053857, hip_adduction: 0.9979574325944939}
    pd_gains:
      upper_body: {kp: 36.841221338416396, kd: 1.069370009099842}
      inter_leg: {kp: 28.037469600430786, kd: 0.3005299280618698}
      stance_knee: {kp: 39.59002872682866, kd: 1.2173666182520804}
      swing_knee: {kp: 2.630884592474337, kd: 0.03315615086832299}
      stance_ankle: {kp: 34.44441671125342, kd: 0.45125544666990286}
      swing_ankle: {kp: 6.663985013940516, kd: 0.42338083363729284}
      hip_adduction: {kp: 15.637267055538976, kd: 1.143965980935165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1291791806971602, phi_a_st: 0.07815414568335542, dphi_b: -0.18030726523744822, dphi_k_st: 0.07551667296036821, dphi_k_sw: 0.08435686341621867, dphi_a_st: -0.04967341507955022, bias: -0.24390922366066153}
      inter_leg: {phi_t_st: 0.16768508413853225, phi_il: 0.00447141246507753, phi_k_st: 0.07768897034870388, phi_k_sw: -0.0681112482393519, phi_a_st: 0.06846751010051776, dphi_il: -0.3295116813611321, bias: 0.7419331020788774}
      stance_knee: {phi_k_st: -0.08063219930231802, dphi_k_st: 0.00734293360421112, bias: 0.08594428242144532}
      swing_knee: {phi_k_sw: 0.12047789867078741, dphi_k_sw: -0.03351013619218672, bias: -0.10280676076957423}
      stance_ankle: {phi_b: -0.04038842452186266, phi_k_st: -0.05422654052706766, phi_a_st: 0.20857680549432617, phi_a_sw: 0.08533827352833454, dphi_t_st: 0.05726593766102197, dphi_il: 0.03427083232614001, dphi_k_st: -0.14738265167551062, dphi_a_st: 0.0179441792206081, dphi_a_sw: 0.024752806205042242, bias: -0.373470230436412}
      swing_ankle: {phi_a_sw: -0.08589366247902015, dphi_a_sw: 0.12326753843696134, bias: -0.00036651516536847714}
      hip_adduction: {phi_a_st: 0.11106580127609451, dphi_a_st: 0.00965475829717738, phi_roll: -0.02422622459215693, phi_yaw: -0.08288412830358323, phi_add: 0.09139001247973903, dphi_roll: 0.2621510193007352, dphi_yaw: 0.08821505285000465, dphi_add: 0.048741852887522565, bias: 0.18389430410300733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324159260050555, inter_leg: 1.11929735307995, stance_knee: 1.0628514099204185, swing_knee: 1.0554654070459433, stance_ankle: 1.031801200806419, swing_ankle: 0.9496633531191817, hip_adduction: 1.0242851018218542}
    pd_gains:
      upper_body: {kp: 36.84288806336277, kd: 1.0861635142138601}
      inter_leg: {kp: 27.98706687494775, kd: 0.30464809877918947}
      stance_knee: {kp: 39.594388425322705, kd: 1.2085198775306576}
      swing_knee: {kp: 2.689659681275997, kd: 0.06212976003698124}
      stance_ankle: {kp: 34.45157401530835, kd: 0.43538589212518763}
      swing_ankle: {kp: 6.663736956984561, kd: 0.41532009999088754}
      hip_adduction: {kp: 15.608092795852603, kd: 1.139813220732482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13990869453049554, phi_a_st: 0.10334086772895845, dphi_b: -0.18666348609801253, dphi_k_st: 0.05351252531653948, dphi_k_sw: 0.11111108574577463, dphi_a_st: -0.03097687056627448, bias: -0.24611387259909226}
      inter_leg: {phi_t_st: 0.22417929016811225, phi_il: 0.006472832405432104, phi_k_st: 0.07223910276142337, phi_k_sw: -0.10847739296615928, phi_a_st: 0.07172803574916686, dphi_il: -0.3357405635509672, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.08441163504467142, dphi_k_st: 0.012641318143519039, bias: 0.09571329372572301}
      swing_knee: {phi_k_sw: 0.11661793991027154, dphi_k_sw: -0.031479409718542094, bias: -0.10741299159880265}
      stance_ankle: {phi_b: -0.014262746643596936, phi_k_st: -0.050849490051422065, phi_a_st: 0.21144117602833648, phi_a_sw: 0.12896100687444548, dphi_t_st: 0.048545974987072575, dphi_il: 0.04050505745715354, dphi_k_st: -0.1255635402805762, dphi_a_st: 0.011983131658383534, dphi_a_sw: 0.027047867822803568, bias: -0.4184224984057075}
      swing_ankle: {phi_a_sw: -0.07998969735521647, dphi_a_sw: 0.10994146112305864, bias: -0.008374197815770437}
      hip_adduction: {phi_a_st: 0.0982064325919892, dphi_a_st: 0.012996543887102866, phi_roll: -0.02230419328427521, phi_yaw: -0.08310200384204575, phi_add: 0.09276570152863316, dphi_roll: 0.29944095029887785, dphi_yaw: 0.08105799509630633, dphi_add: 0.004810311694653929, bias: 0.16564935168520467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9637455108910326, inter_leg: 1.1306995499194303, stance_knee: 1.05369380579528, swing_knee: 1.0788116146042892, stance_ankle: 1.021957136013336, swing_ankle: 0.9498706062172614, hip_adduction: 1.0261957618558561}
    pd_gains:
      upper_body: {kp: 36.848906069014134, kd: 1.08264826482943}
      inter_leg: {kp: 28.04495550393246, kd: 0.30005072568192587}
      stance_knee: {kp: 39.58472699842853, kd: 1.2068019042488123}
      swing_knee: {kp: 2.681358790135344, kd: 0.05461766049476799}
      stance_ankle: {kp: 34.453845912295854, kd: 0.48772733356552717}
      swing_ankle: {kp: 6.6603733611662355, kd: 0.41685207956940523}
      hip_adduction: {kp: 15.60929155521823, kd: 1.1450755198513272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1397148684582091, phi_a_st: 0.09104102275008664, dphi_b: -0.19923149137553073, dphi_k_st: 0.05885568409284561, dphi_k_sw: 0.12262484906465257, dphi_a_st: -0.05406782371420495, bias: -0.2486114798852874}
      inter_leg: {phi_t_st: 0.22330114477892138, phi_il: 0.010738871356562906, phi_k_st: 0.07914272812182857, phi_k_sw: -0.08507113721894395, phi_a_st: 0.04762590302799575, dphi_il: -0.3383437346522012, bias: 0.7598610974231668}
      stance_knee: {phi_k_st: -0.1044149868783823, dphi_k_st: -0.010635264338499307, bias: 0.0823973275825693}
      swing_knee: {phi_k_sw: 0.11582000207984428, dphi_k_sw: -0.05429254232257141, bias: -0.10925642310393668}
      stance_ankle: {phi_b: -0.023334309315438624, phi_k_st: -0.04554674995966367, phi_a_st: 0.1882983727230665, phi_a_sw: 0.12892552787631295, dphi_t_st: 0.04724431724740717, dphi_il: 0.056189025484071106, dphi_k_st: -0.1467459097234292, dphi_a_st: 0.018211621230584743, dphi_a_sw: 0.024241967198911658, bias: -0.41049572793211336}
      swing_ankle: {phi_a_sw: -0.09179980881907701, dphi_a_sw: 0.11510664912801628, bias: -0.0059848517890013575}
      hip_adduction: {phi_a_st: 0.09936779880003521, dphi_a_st: 0.004580019625546118, phi_roll: -0.01622794144936496, phi_yaw: -0.08640373517100122, phi_add: 0.09754388147264478, dphi_roll: 0.2950186070134493, dphi_yaw: 0.09638839360077515, dphi_add: -0.000669144794123078, bias: 0.16058253102718037}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295356987316372, inter_leg: 1.112410386700874, stance_knee: 1.0113999277394088, swing_knee: 1.0211034624681194, stance_ankle: 1.0146545360900021, swing_ankle: 0.9611675316136641, hip_adduction: 0.9959277579547766}
    pd_gains:
      upper_body: {kp: 36.83694373332722, kd: 1.106859047341001}
      inter_leg: {kp: 27.989042727419672, kd: 0.2792062387662402}
      stance_knee: {kp: 39.60720312231752, kd: 1.1969536980534057}
      swing_knee: {kp: 2.6115073255915284, kd: 0.05651867419299539}
      stance_ankle: {kp: 34.44189601759045, kd: 0.442870192516582}
      swing_ankle: {kp: 6.644129910363556, kd: 0.3860989706952019}
      hip_adduction: {kp: 15.621456548975384, kd: 1.156212413101661}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1361167077242675, phi_a_st: 0.07969960364979978, dphi_b: -0.1838851350387095, dphi_k_st: 0.06858255705245216, dphi_k_sw: 0.08287134254606367, dphi_a_st: -0.05946644878093919, bias: -0.21802543424053492}
      inter_leg: {phi_t_st: 0.21664080584878925, phi_il: 0.011316763143342328, phi_k_st: 0.07828562663745861, phi_k_sw: -0.08396887900515264, phi_a_st: 0.07724627644285009, dphi_il: -0.32366657183938835, bias: 0.7378915348958466}
      stance_knee: {phi_k_st: -0.09647524889602085, dphi_k_st: -0.025524368623194495, bias: 0.08236599674388785}
      swing_knee: {phi_k_sw: 0.10119947336181888, dphi_k_sw: -0.05110012408388952, bias: -0.09836680225484892}
      stance_ankle: {phi_b: -0.007862648261900956, phi_k_st: -0.04954597381628818, phi_a_st: 0.20926259261573196, phi_a_sw: 0.09781895865082979, dphi_t_st: 0.04109916232323018, dphi_il: 0.0646407441179782, dphi_k_st: -0.14151451644347912, dphi_a_st: 0.03011424093830309, dphi_a_sw: 0.040058831835628875, bias: -0.38275095944266424}
      swing_ankle: {phi_a_sw: -0.09763215921488733, dphi_a_sw: 0.13449869978054907, bias: -0.01425187113929536}
      hip_adduction: {phi_a_st: 0.1473109231424733, dphi_a_st: -0.006775655621448876, phi_roll: -0.006367190437601538, phi_yaw: -0.1018160852951072, phi_add: 0.09558379356635001, dphi_roll: 0.27450081745350713, dphi_yaw: 0.054918712694594626, dphi_add: 0.045835915278823455, bias: 0.1861011565638545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9218847441211686, inter_leg: 1.1237727383061689, stance_knee: 1.0657479701625154, swing_knee: 1.0458147648690115, stance_ankle: 1.0324600686404752, swing_ankle: 0.9485481758669616, hip_adduction: 0.9861188560845818}
    pd_gains:
      upper_body: {kp: 36.84726322703059, kd: 1.1191941817822282}
      inter_leg: {kp: 28.041760133479425, kd: 0.2759717149391143}
      stance_knee: {kp: 39.594831439616236, kd: 1.2194121423281716}
      swing_knee: {kp: 2.6040607466194263, kd: 0.03688087782616823}
      stance_ankle: {kp: 34.469610453313756, kd: 0.4521836943869185}
      swing_ankle: {kp: 6.63186415571436, kd: 0.41942059994801145}
      hip_adduction: {kp: 15.62739181083818, kd: 1.1469696064473947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1364074775287694, phi_a_st: 0.08561924521776923, dphi_b: -0.18139563605298462, dphi_k_st: 0.05750276644165317, dphi_k_sw: 0.12302129987178778, dphi_a_st: -0.00638327070200561, bias: -0.2733462115279717}
      inter_leg: {phi_t_st: 0.22775355156457255, phi_il: 0.006212647598516391, phi_k_st: 0.08011208547325645, phi_k_sw: -0.0839688346941892, phi_a_st: 0.06791195443232989, dphi_il: -0.3399575187460395, bias: 0.7504846304440441}
      stance_knee: {phi_k_st: -0.08905881049111192, dphi_k_st: -0.003771261344351162, bias: 0.07237664173405733}
      swing_knee: {phi_k_sw: 0.12142320668729815, dphi_k_sw: -0.0553844569624243, bias: -0.11363976459049144}
      stance_ankle: {phi_b: -0.0019954420354800395, phi_k_st: -0.025766304096170027, phi_a_st: 0.20400041964554186, phi_a_sw: 0.1395513100029977, dphi_t_st: 0.03781746611539732, dphi_il: 0.044736681806632254, dphi_k_st: -0.12132463564067072, dphi_a_st: 0.0032978834463838315, dphi_a_sw: 0.05435367861285385, bias: -0.40504815334145283}
      swing_ankle: {phi_a_sw: -0.08488729145623714, dphi_a_sw: 0.10811086682140025, bias: -0.005208558083491834}
      hip_adduction: {phi_a_st: 0.10162793668732405, dphi_a_st: 0.0057881338677207425, phi_roll: -0.019321093334826497, phi_yaw: -0.07385055014475243, phi_add: 0.0935312872010728, dphi_roll: 0.3033835708424242, dphi_yaw: 0.10054868189846337, dphi_add: 0.03208967346606659, bias: 0.1983524156877951}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9295356987316372, inter_leg: 1.112410386700874, stance_knee: 1.0113999277394088, swing_knee: 1.0211034624681194, stance_ankle: 1.0209774153892166, swing_ankle: 0.974209554636237, hip_adduction: 1.0213738609052179}
    pd_gains:
      upper_body: {kp: 36.86158966468928, kd: 1.106859047341001}
      inter_leg: {kp: 28.042661080672254, kd: 0.3029890207642902}
      stance_knee: {kp: 39.60720312231752, kd: 1.2236280430909998}
      swing_knee: {kp: 2.6629044735617327, kd: 0.038745537553355705}
      stance_ankle: {kp: 34.44144930065911, kd: 0.46613267785210455}
      swing_ankle: {kp: 6.64024778749017, kd: 0.41433556803804367}
      hip_adduction: {kp: 15.636163884917515, kd: 1.1299650993584691}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13158954166432515, phi_a_st: 0.07386091518177934, dphi_b: -0.1838851350387095, dphi_k_st: 0.06858255705245216, dphi_k_sw: 0.08287134254606367, dphi_a_st: -0.007889690075491663, bias: -0.2684860164182425}
      inter_leg: {phi_t_st: 0.1954445089459766, phi_il: 0.0034893619310061787, phi_k_st: 0.07828562663745861, phi_k_sw: -0.08396887900515264, phi_a_st: 0.09130862773354786, dphi_il: -0.3155462235933395, bias: 0.7378915348958466}
      stance_knee: {phi_k_st: -0.09647524889602085, dphi_k_st: 0.006301931954835043, bias: 0.09525399477956424}
      swing_knee: {phi_k_sw: 0.10119947336181888, dphi_k_sw: -0.03166063557359358, bias: -0.10775597564246951}
      stance_ankle: {phi_b: -0.046636260165864155, phi_k_st: -0.04954597381628818, phi_a_st: 0.20926259261573196, phi_a_sw: 0.11220965809722179, dphi_t_st: 0.06078096617431041, dphi_il: 0.04044752990236096, dphi_k_st: -0.12285139557450539, dphi_a_st: 0.03011424093830309, dphi_a_sw: 0.019106079915205652, bias: -0.3937580580110509}
      swing_ankle: {phi_a_sw: -0.09763215921488733, dphi_a_sw: 0.11495312456549474, bias: -0.0027107150158244215}
      hip_adduction: {phi_a_st: 0.0915795763962036, dphi_a_st: -0.006775655621448876, phi_roll: -0.006367190437601538, phi_yaw: -0.09222131033617251, phi_add: 0.09558379356635001, dphi_roll: 0.27450081745350713, dphi_yaw: 0.08103377781627155, dphi_add: 0.04342676057928452, bias: 0.1861011565638545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235434538574699, inter_leg: 1.130586362910225, stance_knee: 1.0120967253457884, swing_knee: 1.0233905176559646, stance_ankle: 1.0218137070580975, swing_ankle: 0.9621175868461076, hip_adduction: 1.022543984940334}
    pd_gains:
      upper_body: {kp: 36.842278218647586, kd: 1.0860816668297533}
      inter_leg: {kp: 28.047930020726426, kd: 0.29597248442132607}
      stance_knee: {kp: 39.624445270425205, kd: 1.2136015917143943}
      swing_knee: {kp: 2.6509815422329486, kd: 0.042661127880965447}
      stance_ankle: {kp: 34.46745206727323, kd: 0.48520188784971063}
      swing_ankle: {kp: 6.638285859058497, kd: 0.4226447395107602}
      hip_adduction: {kp: 15.629681759994577, kd: 1.147620106495846}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14047779470408683, phi_a_st: 0.09245014317307201, dphi_b: -0.17308912253127884, dphi_k_st: 0.05571820494638473, dphi_k_sw: 0.08088607330718259, dphi_a_st: -0.025021881049072776, bias: -0.2520381976432658}
      inter_leg: {phi_t_st: 0.2361380025426963, phi_il: -0.0016469699700797256, phi_k_st: 0.05196622360380823, phi_k_sw: -0.0808755540371917, phi_a_st: 0.058667051389938, dphi_il: -0.33672621066974956, bias: 0.7713192485808977}
      stance_knee: {phi_k_st: -0.07625631023512573, dphi_k_st: 0.0019351920518917284, bias: 0.07043782822782174}
      swing_knee: {phi_k_sw: 0.09090208752334175, dphi_k_sw: -0.010591719042365014, bias: -0.11441443700849466}
      stance_ankle: {phi_b: -0.020202214856228872, phi_k_st: -0.044743164055015036, phi_a_st: 0.20479696219623528, phi_a_sw: 0.12973134867456748, dphi_t_st: 0.04755027901105877, dphi_il: 0.03458039515052156, dphi_k_st: -0.1317317054017867, dphi_a_st: 0.02186478037814226, dphi_a_sw: 0.03323371190092578, bias: -0.40329583744933317}
      swing_ankle: {phi_a_sw: -0.08733556625544701, dphi_a_sw: 0.09465125554632663, bias: -0.01273584558144134}
      hip_adduction: {phi_a_st: 0.10104675891054408, dphi_a_st: 0.01570459165041553, phi_roll: -0.02011687225908041, phi_yaw: -0.09684901489438859, phi_add: 0.09901573814477245, dphi_roll: 0.28031709343485417, dphi_yaw: 0.09855873164034906, dphi_add: 0.019047894243005268, bias: 0.18331424451342257}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324159260050555, inter_leg: 1.1304501696761038, stance_knee: 1.0217644997763549, swing_knee: 1.0554654070459433, stance_ankle: 1.0176844144902863, swing_ankle: 0.9652881386162007, hip_adduction: 1.0294565519386478}
    pd_gains:
      upper_body: {kp: 36.83828127849875, kd: 1.0830542923092166}
      inter_leg: {kp: 28.055868397380717, kd: 0.3019187527846394}
      stance_knee: {kp: 39.59077482959365, kd: 1.2085198775306576}
      swing_knee: {kp: 2.627184796939767, kd: 0.06797731658957773}
      stance_ankle: {kp: 34.45157401530835, kd: 0.4809083808048554}
      swing_ankle: {kp: 6.663736956984561, kd: 0.42512175181341333}
      hip_adduction: {kp: 15.637479955227725, kd: 1.139813220732482}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12614905765870804, phi_a_st: 0.0757742158011892, dphi_b: -0.17465019800934622, dphi_k_st: 0.054800289956805845, dphi_k_sw: 0.08335178569706117, dphi_a_st: -0.04452558304900296, bias: -0.24611387259909226}
      inter_leg: {phi_t_st: 0.22432109214805857, phi_il: 0.014556270997186574, phi_k_st: 0.07223910276142337, phi_k_sw: -0.0840159905897863, phi_a_st: 0.07638877351883427, dphi_il: -0.3400433178860038, bias: 0.7727310498213835}
      stance_knee: {phi_k_st: -0.08892798939302499, dphi_k_st: -0.0017758442343157282, bias: 0.08693125538404001}
      swing_knee: {phi_k_sw: 0.11661793991027154, dphi_k_sw: -0.04387145835561637, bias: -0.11213690979509462}
      stance_ankle: {phi_b: -0.014486172283306405, phi_k_st: -0.050849490051422065, phi_a_st: 0.2046681999168229, phi_a_sw: 0.13044805936405207, dphi_t_st: 0.046524711356905196, dphi_il: 0.05603598840713915, dphi_k_st: -0.1255635402805762, dphi_a_st: 0.011983131658383534, dphi_a_sw: 0.034325456452040104, bias: -0.4022487908585415}
      swing_ankle: {phi_a_sw: -0.09169296566472472, dphi_a_sw: 0.1105813221728968, bias: -0.008187777629560956}
      hip_adduction: {phi_a_st: 0.14354867591204945, dphi_a_st: -0.007995417489878899, phi_roll: -0.029030606415912947, phi_yaw: -0.09429680822931517, phi_add: 0.08521404483766938, dphi_roll: 0.29944095029887785, dphi_yaw: 0.09283263691808086, dphi_add: 0.062187875209252286, bias: 0.16564935168520467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9629455767260889, inter_leg: 1.0987609904732158, stance_knee: 1.0476585392914295, swing_knee: 1.0154418753659613, stance_ankle: 1.0225866107338788, swing_ankle: 0.9782547611227167, hip_adduction: 0.9341995099709646}
    pd_gains:
      upper_body: {kp: 36.84683994561433, kd: 1.0964996263914413}
      inter_leg: {kp: 27.98896339308225, kd: 0.29802861236553907}
      stance_knee: {kp: 39.5835456778653, kd: 1.2103471359329856}
      swing_knee: {kp: 2.619223821776702, kd: 0.0393778881941106}
      stance_ankle: {kp: 34.43807522997475, kd: 0.4487992536691645}
      swing_ankle: {kp: 6.673537232551236, kd: 0.41470892901860956}
      hip_adduction: {kp: 15.630084952607923, kd: 1.1389016946543744}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12555968454433378, phi_a_st: 0.06822451592908665, dphi_b: -0.1819169078962779, dphi_k_st: 0.07124757363305426, dphi_k_sw: 0.13196045264814665, dphi_a_st: -0.010872072095976595, bias: -0.27151487898255916}
      inter_leg: {phi_t_st: 0.18578864527027297, phi_il: 0.020871234998974898, phi_k_st: 0.05417999511207024, phi_k_sw: -0.08639273821257665, phi_a_st: 0.09924199478544571, dphi_il: -0.3154701454725338, bias: 0.7463244109210978}
      stance_knee: {phi_k_st: -0.09480280815961177, dphi_k_st: 0.0027816127385994955, bias: 0.09893442619288258}
      swing_knee: {phi_k_sw: 0.0492535673187644, dphi_k_sw: -0.013280817605471344, bias: -0.11214932059483262}
      stance_ankle: {phi_b: -0.020217500126943844, phi_k_st: -0.04969087894323475, phi_a_st: 0.20156431473631703, phi_a_sw: 0.08129356697915908, dphi_t_st: 0.06082752996219547, dphi_il: 0.04473796120816698, dphi_k_st: -0.13516048837124736, dphi_a_st: 0.014610173757234175, dphi_a_sw: 0.0277345687279345, bias: -0.3866435428188678}
      swing_ankle: {phi_a_sw: -0.0613981539141064, dphi_a_sw: 0.10845009977250993, bias: -0.009066257205606592}
      hip_adduction: {phi_a_st: 0.10935810491095367, dphi_a_st: 0.013630327590591216, phi_roll: -0.015456348512941984, phi_yaw: -0.08918818040478273, phi_add: 0.10712834201591577, dphi_roll: 0.2739419265706057, dphi_yaw: 0.06821778415297039, dphi_add: 0.013034071540698475, bias: 0.18731975384067315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243521501424435, inter_leg: 1.1194931097803624, stance_knee: 1.0377309727625719, swing_knee: 1.035261883451985, stance_ankle: 1.013638430783571, swing_ankle: 0.9585365482488468, hip_adduction: 0.9388384847901537}
    pd_gains:
      upper_body: {kp: 36.84075598391825, kd: 1.1021828545157144}
      inter_leg: {kp: 27.990142616318334, kd: 0.27268221291013856}
      stance_knee: {kp: 39.586488353706024, kd: 1.2463303695991192}
      swing_knee: {kp: 2.603164447685916, kd: 0.04843574407286018}
      stance_ankle: {kp: 34.469534230472796, kd: 0.47832814846490074}
      swing_ankle: {kp: 6.672436160092964, kd: 0.4024470274113098}
      hip_adduction: {kp: 15.62292828068992, kd: 1.140694966948399}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14108121686918562, phi_a_st: 0.09735945088461946, dphi_b: -0.1860268026049776, dphi_k_st: 0.051953729731304715, dphi_k_sw: 0.09375328351530356, dphi_a_st: -0.02478000207827919, bias: -0.25953495288561007}
      inter_leg: {phi_t_st: 0.22534711893880544, phi_il: 0.04067609275576723, phi_k_st: 0.08559251761611966, phi_k_sw: -0.09758460261870597, phi_a_st: 0.04967703096730427, dphi_il: -0.3134121898412149, bias: 0.7342785143055272}
      stance_knee: {phi_k_st: -0.08180687207427392, dphi_k_st: -0.007935723985067113, bias: 0.094494728550916}
      swing_knee: {phi_k_sw: 0.07621155162871676, dphi_k_sw: -0.04441400344572802, bias: -0.10894043700512865}
      stance_ankle: {phi_b: -0.03005376216466925, phi_k_st: -0.03988998213752204, phi_a_st: 0.2131110263981005, phi_a_sw: 0.09002008124817595, dphi_t_st: 0.0662869227509051, dphi_il: 0.056316358044640705, dphi_k_st: -0.17630838793875403, dphi_a_st: 0.012182123586723317, dphi_a_sw: 0.03629506697757618, bias: -0.39206603696928677}
      swing_ankle: {phi_a_sw: -0.08737221076778479, dphi_a_sw: 0.10849178220703498, bias: -0.004714069769381714}
      hip_adduction: {phi_a_st: 0.11420489222255041, dphi_a_st: 0.010660475054358975, phi_roll: -0.029756239467678768, phi_yaw: -0.08089892917090889, phi_add: 0.09605965611050514, dphi_roll: 0.2785860545420966, dphi_yaw: 0.09690085017992806, dphi_add: 0.009555301585772847, bias: 0.17827429109803075}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211306643562513, inter_leg: 1.1198958212437276, stance_knee: 1.0174713394554071, swing_knee: 1.0147455219948551, stance_ankle: 1.022406096605758, swing_ankle: 0.9819526785888668, hip_adduction: 0.983551705101622}
    pd_gains:
      upper_body: {kp: 36.86769412844917, kd: 1.1060761231557559}
      inter_leg: {kp: 28.036555797573325, kd: 0.28907044773281054}
      stance_knee: {kp: 39.612394098472066, kd: 1.2247547454574685}
      swing_knee: {kp: 2.6044315611564066, kd: 0.04395944872792996}
      stance_ankle: {kp: 34.44823948438014, kd: 0.48490206491312815}
      swing_ankle: {kp: 6.620507106192492, kd: 0.41795680886272113}
      hip_adduction: {kp: 15.615238732497506, kd: 1.1633734229733386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1289825084748096, phi_a_st: 0.08554036871227068, dphi_b: -0.18243360749790435, dphi_k_st: 0.042491141756269245, dphi_k_sw: 0.08291036482182229, dphi_a_st: -0.024091744864809056, bias: -0.24111857713935442}
      inter_leg: {phi_t_st: 0.15503779478160862, phi_il: 0.008710181499789133, phi_k_st: 0.06211504251972437, phi_k_sw: -0.06894737060561593, phi_a_st: 0.05181871373926382, dphi_il: -0.3286781836970632, bias: 0.7314402238449985}
      stance_knee: {phi_k_st: -0.10579585774038464, dphi_k_st: -0.006316833868323236, bias: 0.08941611021643515}
      swing_knee: {phi_k_sw: 0.09670809779752876, dphi_k_sw: -0.02372587193077272, bias: -0.10766191943896485}
      stance_ankle: {phi_b: -0.025086090352588564, phi_k_st: -0.03985468892421561, phi_a_st: 0.21141253261880608, phi_a_sw: 0.08243626391502155, dphi_t_st: 0.033846694887818454, dphi_il: 0.03749838019749247, dphi_k_st: -0.14466320355453535, dphi_a_st: 0.009720682445088245, dphi_a_sw: 0.02011075743858014, bias: -0.3903290508595012}
      swing_ankle: {phi_a_sw: -0.09054129293800851, dphi_a_sw: 0.1015948760798805, bias: -0.018690044848143787}
      hip_adduction: {phi_a_st: 0.0958804174774253, dphi_a_st: -0.006605803565875191, phi_roll: -0.011906099785227322, phi_yaw: -0.09520791371960696, phi_add: 0.08650990117105155, dphi_roll: 0.2674434128050717, dphi_yaw: 0.0857643928903746, dphi_add: 0.04092679814203326, bias: 0.1863597023231424}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9231364533223233, inter_leg: 1.1044501097559472, stance_knee: 1.046314019406627, swing_knee: 1.0228946789741835, stance_ankle: 1.022855005802125, swing_ankle: 0.9631839113251743, hip_adduction: 0.9929289160694986}
    pd_gains:
      upper_body: {kp: 36.83338461001437, kd: 1.0655570189632206}
      inter_leg: {kp: 27.98552469727955, kd: 0.28345253191135744}
      stance_knee: {kp: 39.60777911237153, kd: 1.1928739853658663}
      swing_knee: {kp: 2.6115613947066803, kd: 0.06038214489190029}
      stance_ankle: {kp: 34.4687909445335, kd: 0.45241667590665896}
      swing_ankle: {kp: 6.623948909013385, kd: 0.3706190305424313}
      hip_adduction: {kp: 15.601930950538058, kd: 1.153461951791752}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1494506374675046, phi_a_st: 0.07502825629268473, dphi_b: -0.1818519383271786, dphi_k_st: 0.08122959563769916, dphi_k_sw: 0.08992712486455347, dphi_a_st: -0.0632962846875208, bias: -0.21879530110083806}
      inter_leg: {phi_t_st: 0.21979041931137788, phi_il: 0.01647880983527056, phi_k_st: 0.07345330483651907, phi_k_sw: -0.06433274214412947, phi_a_st: 0.033215638563285, dphi_il: -0.3220072675123922, bias: 0.7292298424131516}
      stance_knee: {phi_k_st: -0.13211592922040546, dphi_k_st: -0.030570027816327287, bias: 0.0847124350641018}
      swing_knee: {phi_k_sw: 0.12492045128523968, dphi_k_sw: -0.046175798247370316, bias: -0.09716797201332869}
      stance_ankle: {phi_b: -0.017472035676406348, phi_k_st: -0.04933666352262871, phi_a_st: 0.21711347644087203, phi_a_sw: 0.09086979609453, dphi_t_st: 0.026891461316733402, dphi_il: 0.06376611995358886, dphi_k_st: -0.14439470823323566, dphi_a_st: 0.0011300039447894304, dphi_a_sw: 0.03412416666514458, bias: -0.3867303070511429}
      swing_ankle: {phi_a_sw: -0.10455112328792805, dphi_a_sw: 0.1348698175712764, bias: -0.01392108199628814}
      hip_adduction: {phi_a_st: 0.14851712241799125, dphi_a_st: 0.02766410185883435, phi_roll: -0.004942905586338553, phi_yaw: -0.05201236406289656, phi_add: 0.11346504983571196, dphi_roll: 0.2597751689415471, dphi_yaw: 0.06128125538246894, dphi_add: 0.012268722666872456, bias: 0.16936347822900824}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9264905441762099, inter_leg: 1.129456395926346, stance_knee: 1.0513579768512127, swing_knee: 1.0504187418698343, stance_ankle: 1.0182331221462384, swing_ankle: 0.9602971200092685, hip_adduction: 1.0243668253525804}
    pd_gains:
      upper_body: {kp: 36.846075587862835, kd: 1.089347955910815}
      inter_leg: {kp: 27.974686285778137, kd: 0.3118324066837238}
      stance_knee: {kp: 39.57933741563904, kd: 1.2025990883935465}
      swing_knee: {kp: 2.6143003887464182, kd: 0.06487384348005856}
      stance_ankle: {kp: 34.39259315414366, kd: 0.46935535814297846}
      swing_ankle: {kp: 6.653411820058091, kd: 0.437190723922998}
      hip_adduction: {kp: 15.607324989912637, kd: 1.1413885086043434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14024769937899573, phi_a_st: 0.10662798264651002, dphi_b: -0.18322490860560164, dphi_k_st: 0.09717027597850567, dphi_k_sw: 0.11898016595827662, dphi_a_st: 0.0030332674500747753, bias: -0.25846509512446275}
      inter_leg: {phi_t_st: 0.20952807553270975, phi_il: 0.006477198302543594, phi_k_st: 0.0600208920703096, phi_k_sw: -0.058043056868048074, phi_a_st: 0.07173387142316326, dphi_il: -0.32022208538730396, bias: 0.7723756972576201}
      stance_knee: {phi_k_st: -0.09107471489096138, dphi_k_st: -0.00011059166876643692, bias: 0.08898145527725954}
      swing_knee: {phi_k_sw: 0.1164617029833189, dphi_k_sw: -0.054916629789930345, bias: -0.10588856581953178}
      stance_ankle: {phi_b: -0.02274253720843009, phi_k_st: -0.04724783714433463, phi_a_st: 0.19448961579813728, phi_a_sw: 0.12857909767965336, dphi_t_st: 0.04542153717393235, dphi_il: 0.03408779053392272, dphi_k_st: -0.14684073093199296, dphi_a_st: 0.009351224350696036, dphi_a_sw: 0.04480877465277805, bias: -0.4078192879071606}
      swing_ankle: {phi_a_sw: -0.10171924670941374, dphi_a_sw: 0.11828492249088304, bias: -0.004331557995904828}
      hip_adduction: {phi_a_st: 0.1061987778868353, dphi_a_st: -0.0001297756670080221, phi_roll: -0.0010800467919529662, phi_yaw: -0.08797558204273415, phi_add: 0.09740805038157127, dphi_roll: 0.2828250626180182, dphi_yaw: 0.09573492105038926, dphi_add: 0.01153041654168239, bias: 0.15816246803060086}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205334744994328, inter_leg: 1.0874660981679483, stance_knee: 1.0178180131687973, swing_knee: 1.068168837798859, stance_ankle: 1.0125456608723529, swing_ankle: 0.953044070054631, hip_adduction: 0.9456652584157677}
    pd_gains:
      upper_body: {kp: 36.83946002927777, kd: 1.069938605463145}
      inter_leg: {kp: 28.073283674593835, kd: 0.3074590719913162}
      stance_knee: {kp: 39.62651265981573, kd: 1.2008705418110743}
      swing_knee: {kp: 2.624686498298695, kd: 0.06676949374883089}
      stance_ankle: {kp: 34.46832320753841, kd: 0.48043690776474307}
      swing_ankle: {kp: 6.6082601188870225, kd: 0.437313698686654}
      hip_adduction: {kp: 15.60921993513893, kd: 1.1505657805556335}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16630184941367857, phi_a_st: 0.08046183632073303, dphi_b: -0.18091342797936075, dphi_k_st: 0.07417244583713471, dphi_k_sw: 0.10791201337349662, dphi_a_st: 0.01396170746740279, bias: -0.21826507069873663}
      inter_leg: {phi_t_st: 0.2188239089089349, phi_il: 0.05190028396842752, phi_k_st: 0.07044725727582746, phi_k_sw: -0.09897761559158824, phi_a_st: 0.06606905627529494, dphi_il: -0.31067874653740596, bias: 0.7684491887121815}
      stance_knee: {phi_k_st: -0.0805647445575877, dphi_k_st: -0.006042340597634297, bias: 0.09273677296216187}
      swing_knee: {phi_k_sw: 0.12181289745701043, dphi_k_sw: -0.0571528005106658, bias: -0.11873254215639713}
      stance_ankle: {phi_b: -0.03481432919683738, phi_k_st: -0.060618834263123186, phi_a_st: 0.2113937345737426, phi_a_sw: 0.07650837866807828, dphi_t_st: 0.03145846572890343, dphi_il: 0.022305955260931598, dphi_k_st: -0.1378032228939772, dphi_a_st: 0.015957972832033554, dphi_a_sw: 0.03562691678045168, bias: -0.3864398754931219}
      swing_ankle: {phi_a_sw: -0.08106389814532226, dphi_a_sw: 0.1096210468556037, bias: 0.003177048060667013}
      hip_adduction: {phi_a_st: 0.09297290896924955, dphi_a_st: 0.006620305561055557, phi_roll: -0.03854156915412653, phi_yaw: -0.07934882640458474, phi_add: 0.11046706746099548, dphi_roll: 0.2731752367575434, dphi_yaw: 0.07589363100736403, dphi_add: 0.006431131964586109, bias: 0.16504977362440346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.912965259167768, inter_leg: 1.1154208278215003, stance_knee: 1.0588026958750538, swing_knee: 1.0553255466591838, stance_ankle: 1.0273890472143115, swing_ankle: 0.9673464014513183, hip_adduction: 1.022116911839791}
    pd_gains:
      upper_body: {kp: 36.839148409109114, kd: 1.0889199768741566}
      inter_leg: {kp: 27.985326094971658, kd: 0.2607444439762704}
      stance_knee: {kp: 39.60389011324665, kd: 1.2444004979860428}
      swing_knee: {kp: 2.6245324194403983, kd: 0.03519840225125483}
      stance_ankle: {kp: 34.42688205296992, kd: 0.4347542043773999}
      swing_ankle: {kp: 6.673655102665243, kd: 0.4270002308906074}
      hip_adduction: {kp: 15.627594422999637, kd: 1.1485215703506595}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14054174337280936, phi_a_st: 0.07426632737799538, dphi_b: -0.17327369311111906, dphi_k_st: 0.06955540266497215, dphi_k_sw: 0.12086034969356539, dphi_a_st: 0.0018059097856077029, bias: -0.24908796720268242}
      inter_leg: {phi_t_st: 0.23514121733751217, phi_il: 0.025876895787745317, phi_k_st: 0.08197430686767448, phi_k_sw: -0.07427568320113578, phi_a_st: 0.05861467522595889, dphi_il: -0.33262476093144355, bias: 0.720786918310707}
      stance_knee: {phi_k_st: -0.0807670554474472, dphi_k_st: 0.005542674676025136, bias: 0.08149935799742362}
      swing_knee: {phi_k_sw: 0.09559782155101222, dphi_k_sw: -0.046390466714675886, bias: -0.10495915085668554}
      stance_ankle: {phi_b: -0.024269177644606517, phi_k_st: -0.047952299399343076, phi_a_st: 0.20698633704683364, phi_a_sw: 0.13595003307715897, dphi_t_st: 0.045146318404206624, dphi_il: 0.03371719203018893, dphi_k_st: -0.13412230404563374, dphi_a_st: 0.01632046363158957, dphi_a_sw: 0.03120584763601924, bias: -0.38737077596982933}
      swing_ankle: {phi_a_sw: -0.09705328323805744, dphi_a_sw: 0.11046616958126448, bias: 0.004367470364167603}
      hip_adduction: {phi_a_st: 0.10227343605634605, dphi_a_st: 0.019204172585406947, phi_roll: -0.019129042334549876, phi_yaw: -0.0701851980637404, phi_add: 0.10211658836219992, dphi_roll: 0.30723788135993574, dphi_yaw: 0.10075167514104243, dphi_add: 0.010616361102037366, bias: 0.1703673428065832}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.979606363295625, inter_leg: 1.1122957537753795, stance_knee: 1.0416960873250647, swing_knee: 1.0100591151294596, stance_ankle: 1.0163531649581117, swing_ankle: 0.9387431084209549, hip_adduction: 0.9779027674345623}
    pd_gains:
      upper_body: {kp: 36.84889293193776, kd: 1.0854657046672627}
      inter_leg: {kp: 28.073747929503245, kd: 0.3038813943888413}
      stance_knee: {kp: 39.62291406118955, kd: 1.2195692978059005}
      swing_knee: {kp: 2.6495589031213758, kd: 0.06551715477715726}
      stance_ankle: {kp: 34.474149827151884, kd: 0.4263841685258647}
      swing_ankle: {kp: 6.616267288832997, kd: 0.39898275860135984}
      hip_adduction: {kp: 15.636336053922017, kd: 1.1493809153531092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15343030810301742, phi_a_st: 0.10339937687889622, dphi_b: -0.20997842998746102, dphi_k_st: 0.04816794552801505, dphi_k_sw: 0.11200226175110366, dphi_a_st: -0.05287771498460828, bias: -0.2327766767483162}
      inter_leg: {phi_t_st: 0.21006354744371455, phi_il: 0.02117695055298749, phi_k_st: 0.08252689056399479, phi_k_sw: -0.10629180620086819, phi_a_st: 0.08565621362673678, dphi_il: -0.29651379077562173, bias: 0.7308465027629328}
      stance_knee: {phi_k_st: -0.08360976050787475, dphi_k_st: -0.006672850837894848, bias: 0.07792256701385221}
      swing_knee: {phi_k_sw: 0.07506742086720436, dphi_k_sw: -0.04204064159432268, bias: -0.12209500839588486}
      stance_ankle: {phi_b: -0.018592686193520638, phi_k_st: -0.05151312537459714, phi_a_st: 0.21475628530389793, phi_a_sw: 0.0878961222967928, dphi_t_st: 0.04363344753161011, dphi_il: 0.04104698215734207, dphi_k_st: -0.18413733637620017, dphi_a_st: 0.02934209472725491, dphi_a_sw: 0.034750877221321544, bias: -0.3716161789481663}
      swing_ankle: {phi_a_sw: -0.09759771106427992, dphi_a_sw: 0.1138485622525703, bias: -0.02022843689401168}
      hip_adduction: {phi_a_st: 0.09563115415681445, dphi_a_st: 0.017150890615101, phi_roll: -0.03275804927206901, phi_yaw: -0.0759552144148128, phi_add: 0.10125113343537116, dphi_roll: 0.2937761353523406, dphi_yaw: 0.10048459893331117, dphi_add: 0.01527647110750064, bias: 0.1778793281602607}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170665974048603, inter_leg: 1.1158623824117995, stance_knee: 1.0213314349708733, swing_knee: 1.014940762635862, stance_ankle: 1.0264028262872147, swing_ankle: 0.9662490125046955, hip_adduction: 1.0047686662729045}
    pd_gains:
      upper_body: {kp: 36.84215430238874, kd: 1.076977881698191}
      inter_leg: {kp: 27.97755156396336, kd: 0.2894428515218883}
      stance_knee: {kp: 39.5970355203326, kd: 1.208812402347007}
      swing_knee: {kp: 2.6680298371730897, kd: 0.03953219463795746}
      stance_ankle: {kp: 34.44413878126457, kd: 0.44513137724703916}
      swing_ankle: {kp: 6.640739588029698, kd: 0.3802237863288737}
      hip_adduction: {kp: 15.606212475445515, kd: 1.1359620523857492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15068458962982978, phi_a_st: 0.07603532765040331, dphi_b: -0.17618571533200536, dphi_k_st: 0.052811071958561544, dphi_k_sw: 0.11407818057781928, dphi_a_st: -0.05475768232568058, bias: -0.2530801264454867}
      inter_leg: {phi_t_st: 0.22341279186782056, phi_il: 0.007406989656832579, phi_k_st: 0.08946376177359082, phi_k_sw: -0.07385379545203183, phi_a_st: 0.06755541647053082, dphi_il: -0.333105670664201, bias: 0.7447205546079139}
      stance_knee: {phi_k_st: -0.06911497263985503, dphi_k_st: 0.02285457601772198, bias: 0.08287582422534992}
      swing_knee: {phi_k_sw: 0.09513689268776508, dphi_k_sw: -0.041215893379731285, bias: -0.10501660173325876}
      stance_ankle: {phi_b: -0.013313425440015096, phi_k_st: -0.04713911636558836, phi_a_st: 0.20171959836257652, phi_a_sw: 0.08153391630176768, dphi_t_st: 0.06018399791648587, dphi_il: 0.02946919718864821, dphi_k_st: -0.13677502860188587, dphi_a_st: 0.01963258800415547, dphi_a_sw: 0.031528998458567076, bias: -0.37792542125269046}
      swing_ankle: {phi_a_sw: -0.07748495749737179, dphi_a_sw: 0.10765261265053398, bias: -0.005149540587012248}
      hip_adduction: {phi_a_st: 0.09351694238088754, dphi_a_st: 0.025308127830365353, phi_roll: -0.022897628258419823, phi_yaw: -0.07819689501676225, phi_add: 0.0864674541222663, dphi_roll: 0.2804441139535139, dphi_yaw: 0.08708833382602217, dphi_add: 0.042200647671082954, bias: 0.1956861086927081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9587782969158346, inter_leg: 1.1245137560398353, stance_knee: 1.0634587141728429, swing_knee: 1.0730530760760661, stance_ankle: 1.019762596794967, swing_ankle: 0.9522298437367717, hip_adduction: 0.9912545240709055}
    pd_gains:
      upper_body: {kp: 36.84307419988953, kd: 1.1097262155257999}
      inter_leg: {kp: 28.05907610175907, kd: 0.2758982894911327}
      stance_knee: {kp: 39.5939802166864, kd: 1.2115452878039532}
      swing_knee: {kp: 2.608970441199925, kd: 0.05102878914648372}
      stance_ankle: {kp: 34.4762388210687, kd: 0.4805623432634053}
      swing_ankle: {kp: 6.669103831798908, kd: 0.4246662239425573}
      hip_adduction: {kp: 15.608790711002294, kd: 1.1367152104115912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13846320612850135, phi_a_st: 0.09267346901992199, dphi_b: -0.17952235013798806, dphi_k_st: 0.05386607851037686, dphi_k_sw: 0.11652406756287023, dphi_a_st: -0.03796690327448354, bias: -0.2501097962541214}
      inter_leg: {phi_t_st: 0.22742657331971808, phi_il: 0.0060337246323408904, phi_k_st: 0.06231441232864658, phi_k_sw: -0.08639638675997052, phi_a_st: 0.03429874979297401, dphi_il: -0.3315956398825608, bias: 0.7614144037047362}
      stance_knee: {phi_k_st: -0.1031618658514956, dphi_k_st: -0.0034367244926854935, bias: 0.08016025211632247}
      swing_knee: {phi_k_sw: 0.10563812731011428, dphi_k_sw: -0.06121274566506902, bias: -0.11108209466521225}
      stance_ankle: {phi_b: -0.02506286499087485, phi_k_st: -0.03881599252918913, phi_a_st: 0.20811790212814388, phi_a_sw: 0.07279004279479356, dphi_t_st: 0.04746818482805237, dphi_il: 0.03651497783038919, dphi_k_st: -0.14110131168374776, dphi_a_st: 0.01409266497491905, dphi_a_sw: 0.038627107580238844, bias: -0.39792166195156126}
      swing_ankle: {phi_a_sw: -0.08754204768580179, dphi_a_sw: 0.10811451510231335, bias: -0.011237965978059778}
      hip_adduction: {phi_a_st: 0.09545053998755411, dphi_a_st: 0.000690320467528191, phi_roll: -0.02186918742611147, phi_yaw: -0.08785654048301804, phi_add: 0.08806650931212749, dphi_roll: 0.2902595292600104, dphi_yaw: 0.09155519398996255, dphi_add: -0.0023058759399512733, bias: 0.19183851152697953}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294658993700337, inter_leg: 1.091853712423861, stance_knee: 1.0292552042022203, swing_knee: 1.0183929525385542, stance_ankle: 1.0246063503128402, swing_ankle: 0.9598153119155074, hip_adduction: 0.9992708954359971}
    pd_gains:
      upper_body: {kp: 36.83710499191021, kd: 1.07876351981346}
      inter_leg: {kp: 27.969310279417336, kd: 0.27655628833181045}
      stance_knee: {kp: 39.576399552997515, kd: 1.2076977560554385}
      swing_knee: {kp: 2.6078075723376433, kd: 0.0623916963206763}
      stance_ankle: {kp: 34.47033624798443, kd: 0.44609019440734243}
      swing_ankle: {kp: 6.63711844937778, kd: 0.43253563442294085}
      hip_adduction: {kp: 15.592722338124878, kd: 1.138440296651645}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11675394101621393, phi_a_st: 0.07584353976341764, dphi_b: -0.1736671277838888, dphi_k_st: 0.0544398651503563, dphi_k_sw: 0.08959923278894762, dphi_a_st: -0.05438347368442201, bias: -0.21801458479688793}
      inter_leg: {phi_t_st: 0.21863823798343254, phi_il: 0.017607724241546156, phi_k_st: 0.07516736020883737, phi_k_sw: -0.053035307223283326, phi_a_st: 0.03203179062025785, dphi_il: -0.3431535592149762, bias: 0.7520923671118096}
      stance_knee: {phi_k_st: -0.12365983249991773, dphi_k_st: 0.0029272711036730605, bias: 0.08408239450883409}
      swing_knee: {phi_k_sw: 0.13242632964650677, dphi_k_sw: -0.044994327593213174, bias: -0.1065827225455069}
      stance_ankle: {phi_b: -0.02137965124417871, phi_k_st: -0.05194415784485209, phi_a_st: 0.20364513622717928, phi_a_sw: 0.0948568935279409, dphi_t_st: 0.03923583424529465, dphi_il: 0.050308077725554505, dphi_k_st: -0.14404773207917984, dphi_a_st: 0.021900297123806714, dphi_a_sw: 0.03250587145668075, bias: -0.38631809917555676}
      swing_ankle: {phi_a_sw: -0.08447765024344568, dphi_a_sw: 0.10443949255120513, bias: -0.014702112866525152}
      hip_adduction: {phi_a_st: 0.15038760115379374, dphi_a_st: 0.03304253590880082, phi_roll: -2.419155472121277e-05, phi_yaw: -0.057381881285616984, phi_add: 0.11241546450581094, dphi_roll: 0.27121576190957447, dphi_yaw: 0.06298075209691778, dphi_add: 0.059791959393861206, bias: 0.1704058097466589}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188139764877882, inter_leg: 1.1077729080033023, stance_knee: 1.022464921000557, swing_knee: 1.0163621394383389, stance_ankle: 1.0095713858436794, swing_ankle: 0.9855499181315709, hip_adduction: 0.9847860577350946}
    pd_gains:
      upper_body: {kp: 36.882715146707056, kd: 1.0758297338166947}
      inter_leg: {kp: 28.05860987247928, kd: 0.3036152317478114}
      stance_knee: {kp: 39.609547320658244, kd: 1.2162170777130088}
      swing_knee: {kp: 2.6487392787870516, kd: 0.04549471289442207}
      stance_ankle: {kp: 34.46142644317477, kd: 0.47810344740214855}
      swing_ankle: {kp: 6.6324335271566754, kd: 0.42082756632708296}
      hip_adduction: {kp: 15.63974855633792, kd: 1.1410399728372789}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14064811103066985, phi_a_st: 0.09281617590811035, dphi_b: -0.1643370260438999, dphi_k_st: 0.061012180667571525, dphi_k_sw: 0.08101666199442305, dphi_a_st: -0.019163276810884942, bias: -0.26061397934218444}
      inter_leg: {phi_t_st: 0.20076895359437166, phi_il: 0.04247465631370673, phi_k_st: 0.07369503403518965, phi_k_sw: -0.08579729910631062, phi_a_st: 0.0680976774305653, dphi_il: -0.333375864184332, bias: 0.7618052000444513}
      stance_knee: {phi_k_st: -0.08247528152130648, dphi_k_st: 0.022427109789949773, bias: 0.0815463742454699}
      swing_knee: {phi_k_sw: 0.06110130286979421, dphi_k_sw: -0.04002809285585496, bias: -0.11471203337045567}
      stance_ankle: {phi_b: -0.017313806631581222, phi_k_st: -0.04915037066384547, phi_a_st: 0.2128875558998867, phi_a_sw: 0.12308384325674684, dphi_t_st: 0.07422367255780885, dphi_il: 0.034597453674667315, dphi_k_st: -0.13319171788254136, dphi_a_st: 0.025873317432560012, dphi_a_sw: 0.034063769087624624, bias: -0.4078592614464285}
      swing_ankle: {phi_a_sw: -0.09487000255684423, dphi_a_sw: 0.08973257535847756, bias: -0.011729628108447203}
      hip_adduction: {phi_a_st: 0.10563849892358104, dphi_a_st: 0.013481205952364914, phi_roll: -0.022879972733081823, phi_yaw: -0.1027511096740893, phi_add: 0.09150245369370757, dphi_roll: 0.28037579135579344, dphi_yaw: 0.08971265379577975, dphi_add: 0.037976300520421245, bias: 0.19126269425308232}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9687228728205068, inter_leg: 1.1239216587932324, stance_knee: 1.0253461088907374, swing_knee: 1.073263772275148, stance_ankle: 1.0284239158544317, swing_ankle: 0.9495466571281972, hip_adduction: 0.9815027190444277}
    pd_gains:
      upper_body: {kp: 36.857665607221534, kd: 1.0889501457617623}
      inter_leg: {kp: 27.978410460142566, kd: 0.29380512806167075}
      stance_knee: {kp: 39.58923972036423, kd: 1.237173194135096}
      swing_knee: {kp: 2.6094625844345853, kd: 0.04529610025730605}
      stance_ankle: {kp: 34.47236895328029, kd: 0.475482108049515}
      swing_ankle: {kp: 6.637939179449294, kd: 0.4000348058298489}
      hip_adduction: {kp: 15.603582078078004, kd: 1.1656700135944753}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.128444970663546, phi_a_st: 0.09647466172778027, dphi_b: -0.17640793442530084, dphi_k_st: 0.05064514803808569, dphi_k_sw: 0.10269766879723749, dphi_a_st: -0.060754926748366106, bias: -0.26686713243127963}
      inter_leg: {phi_t_st: 0.20415691144278544, phi_il: 0.009168310279502136, phi_k_st: 0.057928865104585024, phi_k_sw: -0.08711847850359386, phi_a_st: 0.04402612578893541, dphi_il: -0.3177756962212605, bias: 0.7535344585086355}
      stance_knee: {phi_k_st: -0.08064245158886335, dphi_k_st: 0.004773288192192509, bias: 0.06552328806656917}
      swing_knee: {phi_k_sw: 0.09618863805383071, dphi_k_sw: -0.014424685455044162, bias: -0.12063112697260348}
      stance_ankle: {phi_b: 0.0008342692966319771, phi_k_st: -0.02217707906328975, phi_a_st: 0.19089015183668165, phi_a_sw: 0.12438723796055862, dphi_t_st: 0.04002213756910238, dphi_il: 0.03151584827885692, dphi_k_st: -0.14085268545084212, dphi_a_st: 0.0074934068307126464, dphi_a_sw: 0.03910712581142165, bias: -0.40270906891858954}
      swing_ankle: {phi_a_sw: -0.09596612130389263, dphi_a_sw: 0.11497288383061684, bias: -0.007815566289234925}
      hip_adduction: {phi_a_st: 0.10613410198530843, dphi_a_st: 0.012211146429238408, phi_roll: -0.010927866440814544, phi_yaw: -0.07383723553042011, phi_add: 0.09201257626527974, dphi_roll: 0.3071892984756685, dphi_yaw: 0.06871376639478709, dphi_add: -0.004199533005979768, bias: 0.19890553677379155}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9660521633696779, inter_leg: 1.1073175437766192, stance_knee: 1.0120967253457884, swing_knee: 1.0701143510585196, stance_ankle: 1.021116566992035, swing_ankle: 0.9554441650022362, hip_adduction: 1.0131509450699145}
    pd_gains:
      upper_body: {kp: 36.88350266046914, kd: 1.0991599256107092}
      inter_leg: {kp: 28.05599940173402, kd: 0.2837898401670388}
      stance_knee: {kp: 39.624445270425205, kd: 1.2399536777777933}
      swing_knee: {kp: 2.6101987886758136, kd: 0.04822044391871663}
      stance_ankle: {kp: 34.46631386632199, kd: 0.47969496776186404}
      swing_ankle: {kp: 6.638285859058497, kd: 0.4063877588159302}
      hip_adduction: {kp: 15.610806186252066, kd: 1.1683046880769536}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13860562787164413, phi_a_st: 0.1262927155344499, dphi_b: -0.17308912253127884, dphi_k_st: 0.05015087614546424, dphi_k_sw: 0.0775394808229637, dphi_a_st: -0.018705744071966506, bias: -0.24446903308560528}
      inter_leg: {phi_t_st: 0.1626400614179874, phi_il: 0.005763774908781586, phi_k_st: 0.0669823767778182, phi_k_sw: -0.09358823855978216, phi_a_st: 0.044316607744327635, dphi_il: -0.33672621066974956, bias: 0.7361981444320735}
      stance_knee: {phi_k_st: -0.09112873608820515, dphi_k_st: -0.0032026040654251535, bias: 0.06237116239933968}
      swing_knee: {phi_k_sw: 0.12247683489665924, dphi_k_sw: -0.017981192534444027, bias: -0.11441443700849466}
      stance_ankle: {phi_b: -0.03152111793961041, phi_k_st: -0.03533719289798465, phi_a_st: 0.2238393425843461, phi_a_sw: 0.10209020813490273, dphi_t_st: 0.06964584317306624, dphi_il: 0.035975227350821336, dphi_k_st: -0.14376099461182498, dphi_a_st: 0.025387675593117203, dphi_a_sw: 0.04390859915829185, bias: -0.40329583744933317}
      swing_ankle: {phi_a_sw: -0.09001743200745112, dphi_a_sw: 0.09465125554632663, bias: -0.014882013510998755}
      hip_adduction: {phi_a_st: 0.10104675891054408, dphi_a_st: 0.03702025194808114, phi_roll: -0.03674989121179845, phi_yaw: -0.09684901489438859, phi_add: 0.08055136591464633, dphi_roll: 0.28031709343485417, dphi_yaw: 0.09561326038270207, dphi_add: -0.0034636519449138966, bias: 0.17949692951662732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.942672903096137, inter_leg: 1.0830007286978436, stance_knee: 1.0217901889316612, swing_knee: 1.0152713969404121, stance_ankle: 1.0194342812880222, swing_ankle: 0.9561142782252807, hip_adduction: 0.9699935313912259}
    pd_gains:
      upper_body: {kp: 36.850362874255445, kd: 1.0742676078356643}
      inter_leg: {kp: 28.071749130049067, kd: 0.29982239476474376}
      stance_knee: {kp: 39.61568354893385, kd: 1.251613194812833}
      swing_knee: {kp: 2.6429462766217213, kd: 0.06454945530356969}
      stance_ankle: {kp: 34.47320794700105, kd: 0.4819119219951677}
      swing_ankle: {kp: 6.609483332249237, kd: 0.4382793834921523}
      hip_adduction: {kp: 15.615925114696912, kd: 1.1520117063753121}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15803777194831917, phi_a_st: 0.13432296135193134, dphi_b: -0.17262612842389485, dphi_k_st: 0.039370849552426965, dphi_k_sw: 0.11237203569947289, dphi_a_st: -0.009340404364114029, bias: -0.21719704327406986}
      inter_leg: {phi_t_st: 0.22543437014191606, phi_il: 0.05050644125922246, phi_k_st: 0.07810361539529036, phi_k_sw: -0.10042920272252245, phi_a_st: 0.036450666086107385, dphi_il: -0.3211752686550199, bias: 0.7442955216825469}
      stance_knee: {phi_k_st: -0.08734924832687717, dphi_k_st: -0.00010103509088940123, bias: 0.09004450119747436}
      swing_knee: {phi_k_sw: 0.1201926724855617, dphi_k_sw: -0.05987711030001037, bias: -0.1301385558020601}
      stance_ankle: {phi_b: -0.023235205444204998, phi_k_st: -0.04345014364467042, phi_a_st: 0.21347005873869296, phi_a_sw: 0.11069735996410926, dphi_t_st: 0.03969636619512508, dphi_il: 0.03798082818826283, dphi_k_st: -0.1275532056862924, dphi_a_st: 0.0224271672898712, dphi_a_sw: 0.023373540899531437, bias: -0.39190632035547507}
      swing_ankle: {phi_a_sw: -0.10146562906905848, dphi_a_sw: 0.10755110516377053, bias: -0.029665349773039723}
      hip_adduction: {phi_a_st: 0.1024553768977325, dphi_a_st: 0.007434497591586881, phi_roll: -0.035315820369845784, phi_yaw: -0.07756353638426523, phi_add: 0.1035146983477401, dphi_roll: 0.27820062968201364, dphi_yaw: 0.06602676890961702, dphi_add: 0.00674879871231187, bias: 0.18384680934926154}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9238993332005849, inter_leg: 1.130586362910225, stance_knee: 1.082570392472643, swing_knee: 1.0587335235339592, stance_ankle: 1.0218137070580975, swing_ankle: 0.9621175868461076, hip_adduction: 1.0085314185288408}
    pd_gains:
      upper_body: {kp: 36.842278218647586, kd: 1.0860816668297533}
      inter_leg: {kp: 27.983448434468183, kd: 0.31951849997873205}
      stance_knee: {kp: 39.62231467311487, kd: 1.202392890114138}
      swing_knee: {kp: 2.6509815422329486, kd: 0.046255558044049155}
      stance_ankle: {kp: 34.467441518933875, kd: 0.44278439751543647}
      swing_ankle: {kp: 6.672301274316372, kd: 0.4226447395107602}
      hip_adduction: {kp: 15.584419764572063, kd: 1.1460559086738225}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14803799249238717, phi_a_st: 0.07924793217384699, dphi_b: -0.16437329495696895, dphi_k_st: 0.05473895042506935, dphi_k_sw: 0.08088607330718259, dphi_a_st: -0.025021881049072776, bias: -0.2520381976432658}
      inter_leg: {phi_t_st: 0.21919107846987462, phi_il: 0.022596219912635905, phi_k_st: 0.058537775909704964, phi_k_sw: -0.048988354795712626, phi_a_st: 0.0353085812801102, dphi_il: -0.33079417663468225, bias: 0.7488707124764796}
      stance_knee: {phi_k_st: -0.11705840001658374, dphi_k_st: 0.0019351920518917284, bias: 0.07043782822782174}
      swing_knee: {phi_k_sw: 0.11074279771760266, dphi_k_sw: -0.046982250128949035, bias: -0.11364224718937577}
      stance_ankle: {phi_b: -0.012935029727146415, phi_k_st: -0.035124619819453584, phi_a_st: 0.20479696219623528, phi_a_sw: 0.08158356042827365, dphi_t_st: 0.07107103493973146, dphi_il: 0.048255050188054004, dphi_k_st: -0.12756083591811784, dphi_a_st: 0.023561468136313955, dphi_a_sw: 0.03323371190092578, bias: -0.389196262126693}
      swing_ankle: {phi_a_sw: -0.06493458620618575, dphi_a_sw: 0.09530153919091207, bias: -0.002971689498987566}
      hip_adduction: {phi_a_st: 0.10512027163244284, dphi_a_st: 0.01570459165041553, phi_roll: -0.013284495578839796, phi_yaw: -0.08264778685814662, phi_add: 0.09901573814477245, dphi_roll: 0.2673969249116736, dphi_yaw: 0.09855873164034906, dphi_add: 0.07238823067629394, bias: 0.1927505550384881}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300673718054968, inter_leg: 1.1025608233554256, stance_knee: 1.0474830482869464, swing_knee: 1.0218471124646669, stance_ankle: 1.0195465095089695, swing_ankle: 0.9611675316136641, hip_adduction: 0.9845202983710363}
    pd_gains:
      upper_body: {kp: 36.83167943261869, kd: 1.067889955942811}
      inter_leg: {kp: 28.05776715025853, kd: 0.30564532526026783}
      stance_knee: {kp: 39.61046770992189, kd: 1.2165944710437095}
      swing_knee: {kp: 2.6115073255915284, kd: 0.035885753798209075}
      stance_ankle: {kp: 34.4219300412779, kd: 0.442870192516582}
      swing_ankle: {kp: 6.630657513885614, kd: 0.4217174341654459}
      hip_adduction: {kp: 15.60179800369777, kd: 1.1372554941883806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13467578210536502, phi_a_st: 0.09337822477548442, dphi_b: -0.17671377763310595, dphi_k_st: 0.07617759549215504, dphi_k_sw: 0.09044881693889151, dphi_a_st: -0.024404246519300152, bias: -0.26508547717967174}
      inter_leg: {phi_t_st: 0.20762908543302433, phi_il: 0.011316763143342328, phi_k_st: 0.07215805196964188, phi_k_sw: -0.08714176045323199, phi_a_st: 0.034372785114587134, dphi_il: -0.3294174490619888, bias: 0.7471721653588174}
      stance_knee: {phi_k_st: -0.12352900528018701, dphi_k_st: 0.017976231545038225, bias: 0.08236599674388785}
      swing_knee: {phi_k_sw: 0.11039558810674696, dphi_k_sw: -0.03694522451229901, bias: -0.1104195941619153}
      stance_ankle: {phi_b: -0.014510958562769904, phi_k_st: -0.04621967053424239, phi_a_st: 0.20159668265944392, phi_a_sw: 0.12256077804481047, dphi_t_st: 0.04722445789393981, dphi_il: 0.0646407441179782, dphi_k_st: -0.14151451644347912, dphi_a_st: 8.894104586338464e-06, dphi_a_sw: 0.04081200888502559, bias: -0.3987308324745202}
      swing_ankle: {phi_a_sw: -0.09657039356305364, dphi_a_sw: 0.13449869978054907, bias: -0.014686762827012562}
      hip_adduction: {phi_a_st: 0.10822881861544213, dphi_a_st: -0.008462440492747195, phi_roll: -0.02164039894018643, phi_yaw: -0.057794768122609454, phi_add: 0.09967937548487849, dphi_roll: 0.26297532932343165, dphi_yaw: 0.054918712694594626, dphi_add: 0.03764877168489865, bias: 0.18826567656981852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9190946847354934, inter_leg: 1.1000915045973485, stance_knee: 1.0517220223272978, swing_knee: 1.0534428619860865, stance_ankle: 1.0310915820211495, swing_ankle: 0.9925490262108336, hip_adduction: 1.022242101198468}
    pd_gains:
      upper_body: {kp: 36.88313514378719, kd: 1.0814818345393173}
      inter_leg: {kp: 27.98437049667393, kd: 0.2890249762676589}
      stance_knee: {kp: 39.59908122072835, kd: 1.228203878560769}
      swing_knee: {kp: 2.691147009546271, kd: 0.0601498061832347}
      stance_ankle: {kp: 34.45913326254959, kd: 0.43616312863861617}
      swing_ankle: {kp: 6.629546467762239, kd: 0.4416224491276975}
      hip_adduction: {kp: 15.60784121530844, kd: 1.1381379776676912}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1377633479435546, phi_a_st: 0.11476795149978505, dphi_b: -0.17010007430073365, dphi_k_st: 0.06437241376846552, dphi_k_sw: 0.1150602531023368, dphi_a_st: 0.001541404191726381, bias: -0.2552706369070825}
      inter_leg: {phi_t_st: 0.2052383297915428, phi_il: -0.005407087936900822, phi_k_st: 0.07077867517602092, phi_k_sw: -0.09759187676623998, phi_a_st: 0.07082836189594365, dphi_il: -0.3244347654387093, bias: 0.7751779134779899}
      stance_knee: {phi_k_st: -0.08674250656024726, dphi_k_st: -0.005866511397145124, bias: 0.09297133301032626}
      swing_knee: {phi_k_sw: 0.11815280811677845, dphi_k_sw: -0.054908868198486865, bias: -0.11874669935469277}
      stance_ankle: {phi_b: -0.02541758692699806, phi_k_st: -0.03983473518036674, phi_a_st: 0.20551937387930708, phi_a_sw: 0.1036548180959135, dphi_t_st: 0.05049182151893975, dphi_il: 0.04973859527914626, dphi_k_st: -0.11903901353139058, dphi_a_st: 0.022278705478366016, dphi_a_sw: 0.02288957121418884, bias: -0.40560552607728617}
      swing_ankle: {phi_a_sw: -0.09036575514079122, dphi_a_sw: 0.08618162822008806, bias: -0.010816826992206785}
      hip_adduction: {phi_a_st: 0.10173467012042334, dphi_a_st: 0.011777365465237787, phi_roll: -0.013009727755682907, phi_yaw: -0.10053765991306149, phi_add: 0.1035106795070118, dphi_roll: 0.29068906085858653, dphi_yaw: 0.09599404773610166, dphi_add: 0.005784131727153179, bias: 0.17190114011813598}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500121142139357, inter_leg: 1.087758146068634, stance_knee: 1.0802464849672309, swing_knee: 1.0270348820851531, stance_ankle: 1.0215396247838524, swing_ankle: 0.9691666145308904, hip_adduction: 0.9892633580796991}
    pd_gains:
      upper_body: {kp: 36.85021621153828, kd: 1.0880691714553836}
      inter_leg: {kp: 27.97584916041396, kd: 0.31285359123674467}
      stance_knee: {kp: 39.61466716464254, kd: 1.2111086742889745}
      swing_knee: {kp: 2.650226396848184, kd: 0.06602609073584652}
      stance_ankle: {kp: 34.422955412124104, kd: 0.4431891487483117}
      swing_ankle: {kp: 6.613271261070741, kd: 0.43527390253343257}
      hip_adduction: {kp: 15.635173976741086, kd: 1.141260526191747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1395796310712374, phi_a_st: 0.09038976905420551, dphi_b: -0.17712745249452602, dphi_k_st: 0.053401029930317846, dphi_k_sw: 0.07752684448141266, dphi_a_st: -0.0197913594893711, bias: -0.24427963470085978}
      inter_leg: {phi_t_st: 0.21675557747355664, phi_il: 0.05077664973231602, phi_k_st: 0.08320280568506644, phi_k_sw: -0.09768861646670561, phi_a_st: 0.0623191353052202, dphi_il: -0.32478528079792063, bias: 0.7619378065038097}
      stance_knee: {phi_k_st: -0.07483188120138541, dphi_k_st: 0.0005315621503288867, bias: 0.07478638195096561}
      swing_knee: {phi_k_sw: 0.12481357384237288, dphi_k_sw: -0.04853700836560752, bias: -0.11828874972616917}
      stance_ankle: {phi_b: -0.021957370251715826, phi_k_st: -0.053774546604233586, phi_a_st: 0.20164701958281847, phi_a_sw: 0.09863713007387086, dphi_t_st: 0.041369385110509936, dphi_il: 0.0485730541280393, dphi_k_st: -0.1193155251705242, dphi_a_st: 0.011384484174408493, dphi_a_sw: 0.022423756337340898, bias: -0.385617871429836}
      swing_ankle: {phi_a_sw: -0.09581014200978896, dphi_a_sw: 0.10585813712653572, bias: -0.017849014045056625}
      hip_adduction: {phi_a_st: 0.09176917420681134, dphi_a_st: 0.009291278801277406, phi_roll: -0.009610972869252004, phi_yaw: -0.06213927834546401, phi_add: 0.10527597455767965, dphi_roll: 0.285332113003187, dphi_yaw: 0.060625445662242906, dphi_add: 0.06573230032701152, bias: 0.17561441132874653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9087809299529473, inter_leg: 1.1185084904556377, stance_knee: 1.0249166830812175, swing_knee: 1.0628261896127904, stance_ankle: 1.0197291757076343, swing_ankle: 0.9671278391711553, hip_adduction: 0.9672081287114229}
    pd_gains:
      upper_body: {kp: 36.85751591708686, kd: 1.1083135893177152}
      inter_leg: {kp: 28.059945501179364, kd: 0.2831891676986708}
      stance_knee: {kp: 39.596574205956244, kd: 1.248178993745877}
      swing_knee: {kp: 2.600585182485806, kd: 0.04861371937679786}
      stance_ankle: {kp: 34.440767266566645, kd: 0.4687088640886599}
      swing_ankle: {kp: 6.623568058667852, kd: 0.41150528613507575}
      hip_adduction: {kp: 15.624589064885697, kd: 1.1371693585249416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13432207960097792, phi_a_st: 0.09067792793455666, dphi_b: -0.19141686847359435, dphi_k_st: 0.06232193031792682, dphi_k_sw: 0.10897939705155948, dphi_a_st: -0.04024710505739362, bias: -0.2592653820367771}
      inter_leg: {phi_t_st: 0.2281401272956683, phi_il: 0.004058463652793797, phi_k_st: 0.0799121011252141, phi_k_sw: -0.06975509434819932, phi_a_st: 0.07205649121144786, dphi_il: -0.3296288567608699, bias: 0.7511230939663259}
      stance_knee: {phi_k_st: -0.11231551319902998, dphi_k_st: 0.013744756856855587, bias: 0.08383449649930114}
      swing_knee: {phi_k_sw: 0.10536355620956152, dphi_k_sw: -0.037844372633212525, bias: -0.10330092789255976}
      stance_ankle: {phi_b: -0.028883817561978466, phi_k_st: -0.04513040128614911, phi_a_st: 0.22374680631326402, phi_a_sw: 0.12421638990689192, dphi_t_st: 0.044850603480736786, dphi_il: 0.03768952159513214, dphi_k_st: -0.14795429133175342, dphi_a_st: 0.022525179645572994, dphi_a_sw: 0.04319870508268676, bias: -0.4195794700833313}
      swing_ankle: {phi_a_sw: -0.089492012522117, dphi_a_sw: 0.1152395173439472, bias: 0.01573917626153852}
      hip_adduction: {phi_a_st: 0.13370130675457476, dphi_a_st: 0.04563599049668125, phi_roll: -0.019188228114422407, phi_yaw: -0.10201520597156204, phi_add: 0.07521865917117368, dphi_roll: 0.30848243216049764, dphi_yaw: 0.07947231425991927, dphi_add: -0.0009861893398880992, bias: 0.19749258705779163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170773180196209, inter_leg: 1.1229754560062755, stance_knee: 1.069722401576421, swing_knee: 1.02921477653651, stance_ankle: 1.0147066838068401, swing_ankle: 0.9564859121574307, hip_adduction: 0.976831097339391}
    pd_gains:
      upper_body: {kp: 36.83671764880013, kd: 1.0795804489082705}
      inter_leg: {kp: 27.97926548262084, kd: 0.29583970311165636}
      stance_knee: {kp: 39.613160524755365, kd: 1.202193057169335}
      swing_knee: {kp: 2.616272898020419, kd: 0.038036081722826576}
      stance_ankle: {kp: 34.44206891084824, kd: 0.4829755950789199}
      swing_ankle: {kp: 6.629521026707861, kd: 0.3854990771550697}
      hip_adduction: {kp: 15.576870453182428, kd: 1.1491789035394384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14881479356163493, phi_a_st: 0.08278695339186982, dphi_b: -0.16615694365644315, dphi_k_st: 0.05309939386765287, dphi_k_sw: 0.10421780036142268, dphi_a_st: -0.06284911887749237, bias: -0.26154176114456645}
      inter_leg: {phi_t_st: 0.21463845179472793, phi_il: 0.015750174410867297, phi_k_st: 0.05140250035337249, phi_k_sw: -0.041500391963348496, phi_a_st: 0.06642176267419792, dphi_il: -0.31413022544586067, bias: 0.7515454197899243}
      stance_knee: {phi_k_st: -0.12200368237874464, dphi_k_st: 0.026941486974719528, bias: 0.07194686537238187}
      swing_knee: {phi_k_sw: 0.09972907699944557, dphi_k_sw: -0.03422661036986684, bias: -0.11196916138752586}
      stance_ankle: {phi_b: -0.00011590219802360292, phi_k_st: -0.03239621148345714, phi_a_st: 0.20865550916114306, phi_a_sw: 0.08165271512984251, dphi_t_st: 0.04771558395116209, dphi_il: 0.04707421066581891, dphi_k_st: -0.12300012658065844, dphi_a_st: 0.013053045979275268, dphi_a_sw: 0.03785584130286911, bias: -0.37721623993016457}
      swing_ankle: {phi_a_sw: -0.08654364479715534, dphi_a_sw: 0.09934698750556276, bias: -0.007012400619279404}
      hip_adduction: {phi_a_st: 0.09259125214326065, dphi_a_st: 0.01582416618901103, phi_roll: -0.013710410100250302, phi_yaw: -0.09094550593489188, phi_add: 0.08892149053543753, dphi_roll: 0.259717196377274, dphi_yaw: 0.08202415947480535, dphi_add: 0.027973570762125487, bias: 0.192817919124512}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9274055616468473, inter_leg: 1.0996329802659417, stance_knee: 1.0325499515233818, swing_knee: 1.0338649697779079, stance_ankle: 1.0354258005667636, swing_ankle: 0.9623882251161775, hip_adduction: 1.009281412080729}
    pd_gains:
      upper_body: {kp: 36.883546826692545, kd: 1.081678543656995}
      inter_leg: {kp: 27.994923436278313, kd: 0.2666065838126857}
      stance_knee: {kp: 39.59213576126996, kd: 1.2477427150760945}
      swing_knee: {kp: 2.6700500033601786, kd: 0.04430652180622242}
      stance_ankle: {kp: 34.45699864253727, kd: 0.4767525862222875}
      swing_ankle: {kp: 6.645872557182906, kd: 0.4435943899376939}
      hip_adduction: {kp: 15.639102263203643, kd: 1.1399136535719228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12648594866153257, phi_a_st: 0.09854616348551201, dphi_b: -0.17117588945798282, dphi_k_st: 0.05703871430210552, dphi_k_sw: 0.07461068981797929, dphi_a_st: -0.017437110568158193, bias: -0.26196938937927217}
      inter_leg: {phi_t_st: 0.22509988649599455, phi_il: 0.04212116187584214, phi_k_st: 0.09618095602012496, phi_k_sw: -0.07597949616937495, phi_a_st: 0.039539104363082826, dphi_il: -0.3169600636427835, bias: 0.7299886530983947}
      stance_knee: {phi_k_st: -0.0720051461604533, dphi_k_st: 0.04648957235577971, bias: 0.09530477450923609}
      swing_knee: {phi_k_sw: 0.07923493112469863, dphi_k_sw: -0.04615127871965005, bias: -0.12431794289746262}
      stance_ankle: {phi_b: -0.018811506040277034, phi_k_st: -0.04771392819865702, phi_a_st: 0.20755865153150121, phi_a_sw: 0.10699733196722343, dphi_t_st: 0.06843844001495572, dphi_il: 0.030064960551549894, dphi_k_st: -0.13065360892110214, dphi_a_st: 0.02344077716149817, dphi_a_sw: 0.044710754823216264, bias: -0.3925869007827163}
      swing_ankle: {phi_a_sw: -0.0903312467606024, dphi_a_sw: 0.090898636572375, bias: -0.008906242523938178}
      hip_adduction: {phi_a_st: 0.11286669286815648, dphi_a_st: 0.00888280055097576, phi_roll: -0.023023458480672276, phi_yaw: -0.09272943972009934, phi_add: 0.09505502660157304, dphi_roll: 0.27550903369299257, dphi_yaw: 0.09367236333523667, dphi_add: 0.01881375187302009, bias: 0.18412430128077767}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9211202362701577, inter_leg: 1.12286901386489, stance_knee: 1.033517138040475, swing_knee: 1.0378994543996567, stance_ankle: 1.0242725521347087, swing_ankle: 0.9587427491511097, hip_adduction: 0.9845422956417325}
    pd_gains:
      upper_body: {kp: 36.830019427247265, kd: 1.084337827515301}
      inter_leg: {kp: 28.0670072916399, kd: 0.281917919503341}
      stance_knee: {kp: 39.601426449317366, kd: 1.2248344668442854}
      swing_knee: {kp: 2.601350895813641, kd: 0.03867390188391143}
      stance_ankle: {kp: 34.462118403754204, kd: 0.4702909199155809}
      swing_ankle: {kp: 6.67288332656094, kd: 0.4158081431184146}
      hip_adduction: {kp: 15.630044379888385, kd: 1.1305537517702982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13378797840628806, phi_a_st: 0.09129423111918174, dphi_b: -0.17587579088867694, dphi_k_st: 0.043933664172007544, dphi_k_sw: 0.08651935198910797, dphi_a_st: -0.019496652645658752, bias: -0.2566508371983997}
      inter_leg: {phi_t_st: 0.22643791287818704, phi_il: 0.008663303277603633, phi_k_st: 0.0899970991328157, phi_k_sw: -0.09660247350392923, phi_a_st: 0.051112375397619765, dphi_il: -0.33598757542443597, bias: 0.7280167368767694}
      stance_knee: {phi_k_st: -0.07818651786733381, dphi_k_st: 0.007933426093265954, bias: 0.09025803513584507}
      swing_knee: {phi_k_sw: 0.0796127052346769, dphi_k_sw: -0.05119787517895501, bias: -0.10689351879058477}
      stance_ankle: {phi_b: -0.028201651970462066, phi_k_st: -0.047853457553501275, phi_a_st: 0.19777775862811528, phi_a_sw: 0.12785067148819906, dphi_t_st: 0.04418054286806816, dphi_il: 0.0398056740773635, dphi_k_st: -0.1737221664053881, dphi_a_st: 0.014755625397621864, dphi_a_sw: 0.05348854958391458, bias: -0.4054944291518718}
      swing_ankle: {phi_a_sw: -0.0705316985197177, dphi_a_sw: 0.10609667041102125, bias: 0.0018371466150215524}
      hip_adduction: {phi_a_st: 0.10892767994538895, dphi_a_st: 0.01346890951366422, phi_roll: -0.013832071393370836, phi_yaw: -0.08175485562403524, phi_add: 0.08616749385069608, dphi_roll: 0.28816716915312335, dphi_yaw: 0.0816601863498004, dphi_add: 0.03867960473725519, bias: 0.15957544483144745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9246151817541416, inter_leg: 1.1290705261093972, stance_knee: 1.039800300876867, swing_knee: 1.0122172522084858, stance_ankle: 1.0238895790580096, swing_ankle: 0.9875417505007121, hip_adduction: 1.0022443331328652}
    pd_gains:
      upper_body: {kp: 36.841832531573736, kd: 1.0987501569616065}
      inter_leg: {kp: 27.987061977553477, kd: 0.2559804096238498}
      stance_knee: {kp: 39.618853385811704, kd: 1.2089708785007225}
      swing_knee: {kp: 2.669103221057179, kd: 0.0489603818791798}
      stance_ankle: {kp: 34.46857779959501, kd: 0.49258827567938446}
      swing_ankle: {kp: 6.634133031504188, kd: 0.3854253491098248}
      hip_adduction: {kp: 15.583450434017251, kd: 1.1758469452932312}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15235928203233717, phi_a_st: 0.08527731235143794, dphi_b: -0.16958302995181918, dphi_k_st: 0.06208820110719624, dphi_k_sw: 0.087592003832767, dphi_a_st: -0.067265316697576, bias: -0.22195392056104318}
      inter_leg: {phi_t_st: 0.22175879413708843, phi_il: 0.0066129361507927765, phi_k_st: 0.06514519518189342, phi_k_sw: -0.05064715444808635, phi_a_st: 0.041913550820316274, dphi_il: -0.319983181577903, bias: 0.7315368680957818}
      stance_knee: {phi_k_st: -0.1010619326510721, dphi_k_st: 0.029309989579451426, bias: 0.09146567438320775}
      swing_knee: {phi_k_sw: 0.10649352053743644, dphi_k_sw: -0.05460359390146764, bias: -0.08873272895289873}
      stance_ankle: {phi_b: 0.009243832075030423, phi_k_st: -0.040644079188124446, phi_a_st: 0.19686905564652435, phi_a_sw: 0.08538143824830674, dphi_t_st: 0.06928341882850751, dphi_il: 0.040609666710872266, dphi_k_st: -0.18585660099308368, dphi_a_st: 0.019234305661527763, dphi_a_sw: 0.032398551262474956, bias: -0.37654824645848056}
      swing_ankle: {phi_a_sw: -0.07740001070520937, dphi_a_sw: 0.10022304704234555, bias: -0.025322091743984053}
      hip_adduction: {phi_a_st: 0.12224418210100318, dphi_a_st: 0.014578141623329847, phi_roll: -0.023416704102166126, phi_yaw: -0.09574622717130667, phi_add: 0.09355370806667569, dphi_roll: 0.2641074507946892, dphi_yaw: 0.10437923092323492, dphi_add: 0.016889342259405984, bias: 0.16441105264133551}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9480745246984631, inter_leg: 1.0992476315324524, stance_knee: 1.0695567962916386, swing_knee: 1.0389152023248953, stance_ankle: 1.0280945925209881, swing_ankle: 0.952721418263729, hip_adduction: 0.9842035026377743}
    pd_gains:
      upper_body: {kp: 36.85848914343615, kd: 1.0834831221638568}
      inter_leg: {kp: 27.971964806327822, kd: 0.3092400616677634}
      stance_knee: {kp: 39.61829010652712, kd: 1.2016500654428923}
      swing_knee: {kp: 2.649293491293622, kd: 0.06953986797688363}
      stance_ankle: {kp: 34.4582616152232, kd: 0.4253841390781041}
      swing_ankle: {kp: 6.674476614235465, kd: 0.44567270285404625}
      hip_adduction: {kp: 15.610957825866345, kd: 1.1419355758429695}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14848826911869262, phi_a_st: 0.105218808374336, dphi_b: -0.17476228459945475, dphi_k_st: 0.06801694846104019, dphi_k_sw: 0.10891291797504764, dphi_a_st: -0.03811600183090094, bias: -0.2178414517330435}
      inter_leg: {phi_t_st: 0.22437576941797163, phi_il: -0.0011196866843978517, phi_k_st: 0.08058515744864449, phi_k_sw: -0.09976270953782106, phi_a_st: 0.07554334614619683, dphi_il: -0.3191520810798596, bias: 0.7702884015008409}
      stance_knee: {phi_k_st: -0.07836435706119474, dphi_k_st: 0.004833944627201042, bias: 0.09594292304755025}
      swing_knee: {phi_k_sw: 0.07609573286962651, dphi_k_sw: -0.05102779239577449, bias: -0.1187919362156035}
      stance_ankle: {phi_b: -0.015286837514706463, phi_k_st: -0.03949433711561481, phi_a_st: 0.21113952794314977, phi_a_sw: 0.1040980394883262, dphi_t_st: 0.04542217939788191, dphi_il: 0.039127191147165154, dphi_k_st: -0.14382631900444773, dphi_a_st: 0.013880232868675055, dphi_a_sw: 0.03490192147043939, bias: -0.3819387577966857}
      swing_ankle: {phi_a_sw: -0.10075826181041923, dphi_a_sw: 0.09454912963923107, bias: -0.018479121658922276}
      hip_adduction: {phi_a_st: 0.09556207561691156, dphi_a_st: 0.017991276050034123, phi_roll: -0.040071795166939816, phi_yaw: -0.0769509845915979, phi_add: 0.08861731532031003, dphi_roll: 0.29467030161030666, dphi_yaw: 0.06513755204213123, dphi_add: 0.016710032735646065, bias: 0.18188203658222862}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385627497148588, inter_leg: 1.1169692192039493, stance_knee: 1.051336236135767, swing_knee: 1.0051699673047279, stance_ankle: 1.0263596681313945, swing_ankle: 0.9690715569449176, hip_adduction: 1.0199311995379183}
    pd_gains:
      upper_body: {kp: 36.84502648704061, kd: 1.1016354175725702}
      inter_leg: {kp: 28.059074259379557, kd: 0.27256576797008136}
      stance_knee: {kp: 39.58785631243289, kd: 1.223001845188989}
      swing_knee: {kp: 2.6376205220402333, kd: 0.040382562679871}
      stance_ankle: {kp: 34.441416870173754, kd: 0.4827052538926121}
      swing_ankle: {kp: 6.6451585894435485, kd: 0.4295148332759456}
      hip_adduction: {kp: 15.635480822964496, kd: 1.1303057571956854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1297529660888366, phi_a_st: 0.07159303767738102, dphi_b: -0.17755502942371137, dphi_k_st: 0.06894350770735141, dphi_k_sw: 0.1179477867930516, dphi_a_st: -0.011661711637188838, bias: -0.24011862061716877}
      inter_leg: {phi_t_st: 0.23271518780223469, phi_il: -0.008868525500205447, phi_k_st: 0.06604459034962314, phi_k_sw: -0.07852051282986734, phi_a_st: 0.09242771261559497, dphi_il: -0.3370098013151659, bias: 0.7483968462670125}
      stance_knee: {phi_k_st: -0.08064905295754621, dphi_k_st: 0.00784219941555812, bias: 0.0784884355563224}
      swing_knee: {phi_k_sw: 0.08311628304846326, dphi_k_sw: -0.027506936678105214, bias: -0.10577690983799405}
      stance_ankle: {phi_b: -0.04734369191233533, phi_k_st: -0.054945814699188196, phi_a_st: 0.210816034004131, phi_a_sw: 0.11333427427382461, dphi_t_st: 0.03493647797823049, dphi_il: 0.04015998692329224, dphi_k_st: -0.14242517125680704, dphi_a_st: 0.011512255113057816, dphi_a_sw: 0.013372637711035647, bias: -0.40969063018055135}
      swing_ankle: {phi_a_sw: -0.07906335855519736, dphi_a_sw: 0.08712446087074546, bias: -0.008144954645503489}
      hip_adduction: {phi_a_st: 0.116344769303184, dphi_a_st: 0.014538616065978541, phi_roll: -0.004463606291080113, phi_yaw: -0.08926289079848972, phi_add: 0.09333735975994872, dphi_roll: 0.27320400038174014, dphi_yaw: 0.08532300151926339, dphi_add: 0.0008084338688781698, bias: 0.18886359812383863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9580215847280267, inter_leg: 1.1079455108061007, stance_knee: 1.0125976810513448, swing_knee: 1.036242449104637, stance_ankle: 1.0246975178860778, swing_ankle: 0.9774334676148136, hip_adduction: 0.9797482756857708}
    pd_gains:
      upper_body: {kp: 36.85953057767711, kd: 1.1029774846909894}
      inter_leg: {kp: 28.047356752240958, kd: 0.31758691569803155}
      stance_knee: {kp: 39.60453770373744, kd: 1.2285586149500074}
      swing_knee: {kp: 2.660215725984071, kd: 0.03982382962890367}
      stance_ankle: {kp: 34.47128015626183, kd: 0.4660200529081454}
      swing_ankle: {kp: 6.6470405876262575, kd: 0.40968773764219135}
      hip_adduction: {kp: 15.609611204682938, kd: 1.1352988602354337}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13606869658608003, phi_a_st: 0.07746913009910286, dphi_b: -0.18626954924354996, dphi_k_st: 0.054491795234284005, dphi_k_sw: 0.08433137087684375, dphi_a_st: -0.024406789604890157, bias: -0.26469061586902903}
      inter_leg: {phi_t_st: 0.19504572020741912, phi_il: 0.0004496832124770019, phi_k_st: 0.05894467672936275, phi_k_sw: -0.07609376333171541, phi_a_st: 0.06992635456640284, dphi_il: -0.33951343276719365, bias: 0.7585281450599498}
      stance_knee: {phi_k_st: -0.10002294838091128, dphi_k_st: -0.005537687237977271, bias: 0.09412271274249207}
      swing_knee: {phi_k_sw: 0.09620440608967988, dphi_k_sw: -0.04363422034558634, bias: -0.10446567365645022}
      stance_ankle: {phi_b: -0.013747657998738012, phi_k_st: -0.033080842670098656, phi_a_st: 0.21255404791043275, phi_a_sw: 0.10858156649619699, dphi_t_st: 0.047437346685468916, dphi_il: 0.03776201520527317, dphi_k_st: -0.11974182905370359, dphi_a_st: 0.02278223565868923, dphi_a_sw: 0.03219077120264417, bias: -0.3961386515280152}
      swing_ankle: {phi_a_sw: -0.10344255292423234, dphi_a_sw: 0.09770923475697135, bias: -0.017701505252337872}
      hip_adduction: {phi_a_st: 0.10260956018762159, dphi_a_st: 0.017773965917917033, phi_roll: -0.009166834902670151, phi_yaw: -0.09490162188114976, phi_add: 0.10083722240733112, dphi_roll: 0.27657564748596836, dphi_yaw: 0.09695429953642556, dphi_add: 0.04675587572159656, bias: 0.1746512468915619}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9271135657748921, inter_leg: 1.1312288247646385, stance_knee: 1.0279012204402544, swing_knee: 1.0414348412161467, stance_ankle: 1.0126503919425784, swing_ankle: 0.9717578649222002, hip_adduction: 0.9825850506158423}
    pd_gains:
      upper_body: {kp: 36.832099239977445, kd: 1.0841517544834351}
      inter_leg: {kp: 27.99156284716757, kd: 0.30498972316763406}
      stance_knee: {kp: 39.593384679333106, kd: 1.2157331285868207}
      swing_knee: {kp: 2.6543291642836717, kd: 0.04582600011751148}
      stance_ankle: {kp: 34.41953659764243, kd: 0.4788416984303358}
      swing_ankle: {kp: 6.632173979626691, kd: 0.39909843561769237}
      hip_adduction: {kp: 15.629946922364406, kd: 1.1363476305962368}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13878940108488308, phi_a_st: 0.09894893284400492, dphi_b: -0.18058617695113857, dphi_k_st: 0.043055675394992575, dphi_k_sw: 0.08119840099709097, dphi_a_st: -0.018701635396365622, bias: -0.2578725352767232}
      inter_leg: {phi_t_st: 0.2052353077298071, phi_il: 0.04760165738138252, phi_k_st: 0.09779894440464712, phi_k_sw: -0.08504780634814356, phi_a_st: 0.059975326731354146, dphi_il: -0.31670535765431523, bias: 0.7459560122953484}
      stance_knee: {phi_k_st: -0.08233486667994974, dphi_k_st: -0.0004654268335574476, bias: 0.08412469506058667}
      swing_knee: {phi_k_sw: 0.11760343755910595, dphi_k_sw: -0.03551280607671143, bias: -0.11260714717763677}
      stance_ankle: {phi_b: -0.011653292755130863, phi_k_st: -0.05153814798047703, phi_a_st: 0.2016431472351198, phi_a_sw: 0.09597994784743978, dphi_t_st: 0.04797269816167298, dphi_il: 0.056338654029073176, dphi_k_st: -0.17616855879555945, dphi_a_st: 0.037839334501661326, dphi_a_sw: 0.04757650188534618, bias: -0.4008566804582912}
      swing_ankle: {phi_a_sw: -0.08445690218150952, dphi_a_sw: 0.1135161000052637, bias: -0.012419958972296304}
      hip_adduction: {phi_a_st: 0.10836633576664018, dphi_a_st: 0.024784923930943614, phi_roll: -0.022751200873385526, phi_yaw: -0.08550933204060093, phi_add: 0.09324655273936028, dphi_roll: 0.2892305321472861, dphi_yaw: 0.09561450720260191, dphi_add: 0.011357881753613467, bias: 0.1835850108900366}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9156609279238951, inter_leg: 1.1080542344531321, stance_knee: 1.0197440544433751, swing_knee: 1.0064569265664751, stance_ankle: 1.0245210186863427, swing_ankle: 0.9604849068478813, hip_adduction: 1.0076547703419272}
    pd_gains:
      upper_body: {kp: 36.83805069324479, kd: 1.082301660515643}
      inter_leg: {kp: 27.99088621723538, kd: 0.3003235854228875}
      stance_knee: {kp: 39.596505558536165, kd: 1.2052728866763758}
      swing_knee: {kp: 2.626579106225087, kd: 0.038179064964105634}
      stance_ankle: {kp: 34.4290152846871, kd: 0.47698560803970264}
      swing_ankle: {kp: 6.658458324880327, kd: 0.37840549451482697}
      hip_adduction: {kp: 15.60820543134429, kd: 1.1398634935524632}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1379263574324169, phi_a_st: 0.07963560705068717, dphi_b: -0.17385055365711952, dphi_k_st: 0.05997934836601197, dphi_k_sw: 0.11106536194741834, dphi_a_st: -0.04226251781343818, bias: -0.24591688516730395}
      inter_leg: {phi_t_st: 0.22544207868794067, phi_il: 0.001310948467726915, phi_k_st: 0.04946523232284092, phi_k_sw: -0.08693954428697956, phi_a_st: 0.07284084959422202, dphi_il: -0.3364902152378127, bias: 0.7524102375236564}
      stance_knee: {phi_k_st: -0.08382341309427087, dphi_k_st: -0.0069584797724006175, bias: 0.08568331761146174}
      swing_knee: {phi_k_sw: 0.1003400932380357, dphi_k_sw: -0.04518867316208139, bias: -0.10097177507071659}
      stance_ankle: {phi_b: -0.006533617106826815, phi_k_st: -0.03326055528930115, phi_a_st: 0.20498441162793338, phi_a_sw: 0.10543583297727874, dphi_t_st: 0.03724483261250898, dphi_il: 0.03273757744728139, dphi_k_st: -0.13823076724704905, dphi_a_st: 0.025632537773565955, dphi_a_sw: 0.0337621214172007, bias: -0.37392371867373086}
      swing_ankle: {phi_a_sw: -0.09439589180099081, dphi_a_sw: 0.10697167352967155, bias: -0.005585247900128005}
      hip_adduction: {phi_a_st: 0.14404373621350686, dphi_a_st: -0.00993975775715589, phi_roll: -0.021883562036830558, phi_yaw: -0.07754919926229376, phi_add: 0.0901588461586421, dphi_roll: 0.3100270187951566, dphi_yaw: 0.09899340401619593, dphi_add: 0.046079445729306286, bias: 0.18026931454200665}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255690792437221, inter_leg: 1.1289852367264424, stance_knee: 1.0828161113219525, swing_knee: 1.0278349685450308, stance_ankle: 1.027384460766844, swing_ankle: 0.9863332351107594, hip_adduction: 1.0276285233586686}
    pd_gains:
      upper_body: {kp: 36.89179594632305, kd: 1.0948785373744698}
      inter_leg: {kp: 27.986174437985902, kd: 0.32275736080882594}
      stance_knee: {kp: 39.623267119909954, kd: 1.2258766826719563}
      swing_knee: {kp: 2.6770478072775967, kd: 0.04286113013638162}
      stance_ankle: {kp: 34.471330400707174, kd: 0.48638531918800504}
      swing_ankle: {kp: 6.679007225360996, kd: 0.44573796860649306}
      hip_adduction: {kp: 15.625063257085873, kd: 1.140667105156203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.131407424857053, phi_a_st: 0.11403956228794557, dphi_b: -0.17170926700486375, dphi_k_st: 0.060632784423028205, dphi_k_sw: 0.08026380811891622, dphi_a_st: -0.01714545260506241, bias: -0.26281148078390415}
      inter_leg: {phi_t_st: 0.25027543153897536, phi_il: 0.032660440892234875, phi_k_st: 0.05429248826462251, phi_k_sw: -0.08898345972550638, phi_a_st: 0.05607465053289503, dphi_il: -0.33744602191098305, bias: 0.7667196423663236}
      stance_knee: {phi_k_st: -0.0769120586040072, dphi_k_st: 0.0400230553268283, bias: 0.0927330833468114}
      swing_knee: {phi_k_sw: 0.08427411293381326, dphi_k_sw: -0.013880977923493167, bias: -0.1159552738781115}
      stance_ankle: {phi_b: -0.008713162683475174, phi_k_st: -0.04651433996930508, phi_a_st: 0.2039468230894933, phi_a_sw: 0.12880087594128584, dphi_t_st: 0.0516213678566554, dphi_il: 0.02760389596293502, dphi_k_st: -0.13144897143136458, dphi_a_st: 0.015595014264191968, dphi_a_sw: 0.04566222907542912, bias: -0.4032534474582734}
      swing_ankle: {phi_a_sw: -0.07494435750276739, dphi_a_sw: 0.0990675190147685, bias: -0.011383138422804877}
      hip_adduction: {phi_a_st: 0.11303235050882747, dphi_a_st: 0.01750816970538219, phi_roll: -0.01717655967860571, phi_yaw: -0.0837686998823724, phi_add: 0.10317928217967301, dphi_roll: 0.28414819601609204, dphi_yaw: 0.10269655815134231, dphi_add: 0.019145851172630544, bias: 0.19114633943410764}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9207277606609748, inter_leg: 1.0998891823990726, stance_knee: 1.0462096475273512, swing_knee: 1.012475521771225, stance_ankle: 1.0225158253058035, swing_ankle: 0.9665947291593902, hip_adduction: 0.9393582836595987}
    pd_gains:
      upper_body: {kp: 36.83926255836167, kd: 1.1091177768033562}
      inter_leg: {kp: 28.006977440248043, kd: 0.29173423782035973}
      stance_knee: {kp: 39.62293177895406, kd: 1.2117718983766688}
      swing_knee: {kp: 2.6247620473963886, kd: 0.038268196444489}
      stance_ankle: {kp: 34.39918032420092, kd: 0.47728085854143204}
      swing_ankle: {kp: 6.676019739867802, kd: 0.43700136936772666}
      hip_adduction: {kp: 15.62154682913629, kd: 1.1387500785746314}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12641439098549084, phi_a_st: 0.08514834194541636, dphi_b: -0.18216303241135315, dphi_k_st: 0.09552373158623527, dphi_k_sw: 0.1250235870938072, dphi_a_st: -0.02823941242054591, bias: -0.2619839045282064}
      inter_leg: {phi_t_st: 0.17368009518314784, phi_il: 0.00551084713508319, phi_k_st: 0.06346367713705114, phi_k_sw: -0.08817417707903584, phi_a_st: 0.07458555338057962, dphi_il: -0.3098458370145472, bias: 0.7543905339519905}
      stance_knee: {phi_k_st: -0.07901793048771226, dphi_k_st: 0.009421657848377627, bias: 0.10090028458343932}
      swing_knee: {phi_k_sw: 0.11519780564561123, dphi_k_sw: -0.016816477178497515, bias: -0.10983956369356777}
      stance_ankle: {phi_b: -0.00683243453962167, phi_k_st: -0.04512496490992761, phi_a_st: 0.2053151203018124, phi_a_sw: 0.11472122371219454, dphi_t_st: 0.05036608876377034, dphi_il: 0.04014524967649808, dphi_k_st: -0.12841044060334364, dphi_a_st: 0.00666806070924067, dphi_a_sw: 0.0412765338647189, bias: -0.4042754832597567}
      swing_ankle: {phi_a_sw: -0.07003523168829079, dphi_a_sw: 0.12023748414940828, bias: -0.01069422001852978}
      hip_adduction: {phi_a_st: 0.12216612246620456, dphi_a_st: 0.008443130255487073, phi_roll: -0.00778744601203973, phi_yaw: -0.09527219921503435, phi_add: 0.08759237059919833, dphi_roll: 0.2746495265329035, dphi_yaw: 0.07932502462373003, dphi_add: 0.01112666496847467, bias: 0.20077695599279907}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9151797330046559, inter_leg: 1.1166403057446965, stance_knee: 1.0599441897759898, swing_knee: 1.058985837102518, stance_ankle: 1.0229184651349363, swing_ankle: 0.9565932792733844, hip_adduction: 1.0196536164433734}
    pd_gains:
      upper_body: {kp: 36.83463762305972, kd: 1.0807806565531035}
      inter_leg: {kp: 27.988130207005497, kd: 0.2552538501440096}
      stance_knee: {kp: 39.59658853922848, kd: 1.2039333986963643}
      swing_knee: {kp: 2.6204988027098546, kd: 0.040870637554638316}
      stance_ankle: {kp: 34.462446547928664, kd: 0.4497594877914277}
      swing_ankle: {kp: 6.671919728181975, kd: 0.3864981002110087}
      hip_adduction: {kp: 15.617037510873969, kd: 1.1409372263439477}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13923764033650182, phi_a_st: 0.0720664205634991, dphi_b: -0.17790826832756038, dphi_k_st: 0.066658771093841, dphi_k_sw: 0.11259060454864322, dphi_a_st: 0.011268129072670892, bias: -0.24261943871876834}
      inter_leg: {phi_t_st: 0.22109146989177814, phi_il: 0.005743541484644463, phi_k_st: 0.07997172505721586, phi_k_sw: -0.09058942499808925, phi_a_st: 0.07461013762437106, dphi_il: -0.31847744902665465, bias: 0.766776501608421}
      stance_knee: {phi_k_st: -0.09195113942920309, dphi_k_st: 0.010690075703241307, bias: 0.08268702288566485}
      swing_knee: {phi_k_sw: 0.11323014144148251, dphi_k_sw: -0.044766941694732845, bias: -0.09431011406214639}
      stance_ankle: {phi_b: -0.011097082641417946, phi_k_st: -0.03442300288914605, phi_a_st: 0.22292710572909602, phi_a_sw: 0.13459967984949517, dphi_t_st: 0.051222675383440976, dphi_il: 0.03399300706037774, dphi_k_st: -0.12893871243548444, dphi_a_st: 0.029494357974930135, dphi_a_sw: 0.0458551162195307, bias: -0.3802246391367437}
      swing_ankle: {phi_a_sw: -0.08415560283151746, dphi_a_sw: 0.1059033307432999, bias: -0.006161903536725261}
      hip_adduction: {phi_a_st: 0.0963665622222183, dphi_a_st: 0.014406609532578482, phi_roll: -0.0195199890182992, phi_yaw: -0.07952009230410315, phi_add: 0.09977120485757614, dphi_roll: 0.3117092185798496, dphi_yaw: 0.08993193586819352, dphi_add: -0.0019268778774811706, bias: 0.15920502252600457}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9280359023112139, inter_leg: 1.089063101225465, stance_knee: 1.016989748753386, swing_knee: 1.0237791716136653, stance_ankle: 1.0328494925015068, swing_ankle: 0.9405835777767717, hip_adduction: 0.9844789600477567}
    pd_gains:
      upper_body: {kp: 36.83829470438826, kd: 1.0856741253601716}
      inter_leg: {kp: 27.989362081777582, kd: 0.30448243240994133}
      stance_knee: {kp: 39.61496914866715, kd: 1.2014352448879917}
      swing_knee: {kp: 2.6323215218086986, kd: 0.059483187731110644}
      stance_ankle: {kp: 34.44187165735797, kd: 0.43987934298993125}
      swing_ankle: {kp: 6.638441462050309, kd: 0.4113901680240433}
      hip_adduction: {kp: 15.626873588866783, kd: 1.1438439938241218}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1507876854752686, phi_a_st: 0.1250477130296536, dphi_b: -0.1679347345952819, dphi_k_st: 0.04797616201109868, dphi_k_sw: 0.11161301418922556, dphi_a_st: 0.0008486001966237396, bias: -0.221680967099171}
      inter_leg: {phi_t_st: 0.2320018476674723, phi_il: -0.004133897278755161, phi_k_st: 0.08915005460807171, phi_k_sw: -0.09068348670286999, phi_a_st: 0.07130258466308169, dphi_il: -0.31190418492053595, bias: 0.7480727867476789}
      stance_knee: {phi_k_st: -0.11062818819467402, dphi_k_st: -0.018414509082269298, bias: 0.08993632021782205}
      swing_knee: {phi_k_sw: 0.12983672374936467, dphi_k_sw: -0.04827831330797913, bias: -0.10230397207382595}
      stance_ankle: {phi_b: -0.011493111466095038, phi_k_st: -0.0393789110723217, phi_a_st: 0.22140046537785968, phi_a_sw: 0.08509382653500726, dphi_t_st: 0.04315023391315086, dphi_il: 0.0318317813022907, dphi_k_st: -0.17914134611468155, dphi_a_st: 0.025922896623520892, dphi_a_sw: 0.03385112070246932, bias: -0.39040326515110524}
      swing_ankle: {phi_a_sw: -0.08152458462907801, dphi_a_sw: 0.11930217984114927, bias: -0.016243023238848103}
      hip_adduction: {phi_a_st: 0.09122241006464833, dphi_a_st: 0.007406162846047738, phi_roll: -0.0277902198876446, phi_yaw: -0.07695523946967439, phi_add: 0.08696747398719204, dphi_roll: 0.27770921318292274, dphi_yaw: 0.06479106315934192, dphi_add: 0.007191637461907967, bias: 0.18392485045795204}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9346474629656504, inter_leg: 1.0987916788883394, stance_knee: 1.010303006732506, swing_knee: 1.0243254256809957, stance_ankle: 1.038295032574282, swing_ankle: 0.9466035069777287, hip_adduction: 0.9865430574521435}
    pd_gains:
      upper_body: {kp: 36.84476734676189, kd: 1.0675289496104108}
      inter_leg: {kp: 28.077708897076263, kd: 0.3090861626811968}
      stance_knee: {kp: 39.62637557991623, kd: 1.24744119934206}
      swing_knee: {kp: 2.635730245250798, kd: 0.07893805978199876}
      stance_ankle: {kp: 34.471423749187885, kd: 0.4727988338533447}
      swing_ankle: {kp: 6.605045459562571, kd: 0.43199104937824484}
      hip_adduction: {kp: 15.62538356548928, kd: 1.1373166074683205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16013861862390094, phi_a_st: 0.12653752052995493, dphi_b: -0.17253952800499353, dphi_k_st: 0.0555688593722444, dphi_k_sw: 0.11245539521642756, dphi_a_st: 0.01237943927246439, bias: -0.22609250620783278}
      inter_leg: {phi_t_st: 0.218419776593342, phi_il: 0.04321220679851655, phi_k_st: 0.08578462610920497, phi_k_sw: -0.0987748343330837, phi_a_st: 0.055761873342002714, dphi_il: -0.3217612596388804, bias: 0.74337129141208}
      stance_knee: {phi_k_st: -0.09532295541841042, dphi_k_st: -0.003996977517234532, bias: 0.09252369010680152}
      swing_knee: {phi_k_sw: 0.12005769150198564, dphi_k_sw: -0.050604843312576316, bias: -0.13748836089176963}
      stance_ankle: {phi_b: -0.021700390747325424, phi_k_st: -0.04831227932661728, phi_a_st: 0.2140767064762802, phi_a_sw: 0.10744179406747084, dphi_t_st: 0.03615621656773408, dphi_il: 0.03936633731785217, dphi_k_st: -0.13101469239922442, dphi_a_st: 0.03385104728466151, dphi_a_sw: 0.03352855151276176, bias: -0.3889642680908749}
      swing_ankle: {phi_a_sw: -0.09763374394454598, dphi_a_sw: 0.10869990394193554, bias: -0.031049409521314568}
      hip_adduction: {phi_a_st: 0.0979119624971621, dphi_a_st: 0.009294387716035983, phi_roll: -0.04418920094813387, phi_yaw: -0.07293910365631705, phi_add: 0.10104030463612167, dphi_roll: 0.282048023915603, dphi_yaw: 0.07459134797497083, dphi_add: 0.0037696017864976587, bias: 0.18306256727545334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268286778521597, inter_leg: 1.114275548497929, stance_knee: 1.0156837880081522, swing_knee: 1.0149212139571928, stance_ankle: 1.0250457401098747, swing_ankle: 0.969994879287825, hip_adduction: 1.0236402563595008}
    pd_gains:
      upper_body: {kp: 36.82253514206008, kd: 1.078603456509775}
      inter_leg: {kp: 27.976173341732466, kd: 0.291910082899874}
      stance_knee: {kp: 39.598944353513645, kd: 1.2228774729000356}
      swing_knee: {kp: 2.6100759472507855, kd: 0.04432996576195957}
      stance_ankle: {kp: 34.43669703414901, kd: 0.43634210735932755}
      swing_ankle: {kp: 6.632395310868715, kd: 0.42005843299387496}
      hip_adduction: {kp: 15.615986516426497, kd: 1.1809448029498453}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14611370547199837, phi_a_st: 0.10598248678646256, dphi_b: -0.17555173356862877, dphi_k_st: 0.05412745609266582, dphi_k_sw: 0.08563610321093018, dphi_a_st: -0.03692342892647917, bias: -0.2638425116926191}
      inter_leg: {phi_t_st: 0.18592017424221124, phi_il: 0.016822394635748788, phi_k_st: 0.08412404520235109, phi_k_sw: -0.08636865506228707, phi_a_st: 0.07444165867005557, dphi_il: -0.31490851452753205, bias: 0.7523130972825841}
      stance_knee: {phi_k_st: -0.0897889831376162, dphi_k_st: 0.001490069729174065, bias: 0.09440472495382687}
      swing_knee: {phi_k_sw: 0.09245350143004705, dphi_k_sw: -0.040542668063829404, bias: -0.11725512363877441}
      stance_ankle: {phi_b: -0.02887538498578235, phi_k_st: -0.03895584567647022, phi_a_st: 0.20765897130780342, phi_a_sw: 0.10585298280870752, dphi_t_st: 0.05481277696927553, dphi_il: 0.03291549093625717, dphi_k_st: -0.12200679018026814, dphi_a_st: 0.020427255925828215, dphi_a_sw: 0.033334874813422684, bias: -0.38594794712014024}
      swing_ankle: {phi_a_sw: -0.08705503410621035, dphi_a_sw: 0.10720505964425008, bias: -0.009701543062060069}
      hip_adduction: {phi_a_st: 0.10218183111580664, dphi_a_st: 0.010376915868047995, phi_roll: -0.03189390033590599, phi_yaw: -0.08077297219267607, phi_add: 0.08078041164054182, dphi_roll: 0.2834284779903622, dphi_yaw: 0.12241873509384048, dphi_add: -0.005266660988504302, bias: 0.18713070450978672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9666769631472129, inter_leg: 1.130586362910225, stance_knee: 1.082570392472643, swing_knee: 1.0587335235339592, stance_ankle: 1.0218137070580975, swing_ankle: 0.9621175868461076, hip_adduction: 1.022543984940334}
    pd_gains:
      upper_body: {kp: 36.8429077496193, kd: 1.1022518566755724}
      inter_leg: {kp: 28.053660031978545, kd: 0.29597248442132607}
      stance_knee: {kp: 39.597247844520616, kd: 1.2120617025026985}
      swing_knee: {kp: 2.6509815422329486, kd: 0.046699701829350404}
      stance_ankle: {kp: 34.430737964236116, kd: 0.479884847043945}
      swing_ankle: {kp: 6.664442621772451, kd: 0.4260887524318008}
      hip_adduction: {kp: 15.629681759994577, kd: 1.1395424343255032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13874652214464608, phi_a_st: 0.09245014317307201, dphi_b: -0.18374274663322604, dphi_k_st: 0.053042564181984594, dphi_k_sw: 0.11831895609141314, dphi_a_st: -0.043343792514347224, bias: -0.2520381976432658}
      inter_leg: {phi_t_st: 0.2361380025426963, phi_il: 0.003517783692756403, phi_k_st: 0.07313044692566097, phi_k_sw: -0.08549865003457606, phi_a_st: 0.058667051389938, dphi_il: -0.3321509843269633, bias: 0.7625521328205018}
      stance_knee: {phi_k_st: -0.07625631023512573, dphi_k_st: 0.0019351920518917284, bias: 0.07811636915946353}
      swing_knee: {phi_k_sw: 0.10749056063995092, dphi_k_sw: -0.06303842108710625, bias: -0.11364224718937577}
      stance_ankle: {phi_b: -0.012935029727146415, phi_k_st: -0.043835576060500696, phi_a_st: 0.20144366091406146, phi_a_sw: 0.0732006533825032, dphi_t_st: 0.042126735847246966, dphi_il: 0.048255050188054004, dphi_k_st: -0.12756083591811784, dphi_a_st: 0.011200142270781045, dphi_a_sw: 0.03323371190092578, bias: -0.40561161739216667}
      swing_ankle: {phi_a_sw: -0.06493458620618575, dphi_a_sw: 0.09804510725540369, bias: -0.0060574757312353315}
      hip_adduction: {phi_a_st: 0.10512027163244284, dphi_a_st: 0.01570459165041553, phi_roll: -0.01213893293853173, phi_yaw: -0.08264778685814662, phi_add: 0.09441081016851682, dphi_roll: 0.29660689837916676, dphi_yaw: 0.09855873164034906, dphi_add: 0.07238823067629394, bias: 0.1916320472714694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9556248785093535, inter_leg: 1.0941285869792572, stance_knee: 1.0210188238969566, swing_knee: 1.020219880360926, stance_ankle: 1.0241693522163917, swing_ankle: 0.9479278335953728, hip_adduction: 0.9862320049968865}
    pd_gains:
      upper_body: {kp: 36.85230109103984, kd: 1.071875192824221}
      inter_leg: {kp: 27.990139875394178, kd: 0.30650410245428644}
      stance_knee: {kp: 39.61198867929082, kd: 1.257159354820822}
      swing_knee: {kp: 2.6498918083888463, kd: 0.06666095099386547}
      stance_ankle: {kp: 34.42561183796931, kd: 0.4403015461677241}
      swing_ankle: {kp: 6.649637063425013, kd: 0.4209793823479383}
      hip_adduction: {kp: 15.617380189332511, kd: 1.1430944787547097}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12105820707163852, phi_a_st: 0.1253058919833868, dphi_b: -0.1800554254627791, dphi_k_st: 0.04201824287932662, dphi_k_sw: 0.11018424546828763, dphi_a_st: -0.05005858411259484, bias: -0.21838234050548527}
      inter_leg: {phi_t_st: 0.21782928580339367, phi_il: 0.05269168673279225, phi_k_st: 0.07320346356179287, phi_k_sw: -0.09371113230542592, phi_a_st: 0.04587136357436658, dphi_il: -0.3192577418550126, bias: 0.746125004024521}
      stance_knee: {phi_k_st: -0.10137595220167245, dphi_k_st: -0.0030676217404357353, bias: 0.08328071838715684}
      swing_knee: {phi_k_sw: 0.12144097072805779, dphi_k_sw: -0.046952360829195836, bias: -0.1312558538880108}
      stance_ankle: {phi_b: -0.01410437044509245, phi_k_st: -0.05491546796611166, phi_a_st: 0.21797705856939306, phi_a_sw: 0.07883878420020271, dphi_t_st: 0.04388977112008336, dphi_il: 0.04972888835798748, dphi_k_st: -0.1884652595758008, dphi_a_st: 0.018051970066446564, dphi_a_sw: 0.03181386683173258, bias: -0.3918848448365515}
      swing_ankle: {phi_a_sw: -0.08711980112915091, dphi_a_sw: 0.1125370251228212, bias: -0.009674012623583772}
      hip_adduction: {phi_a_st: 0.09768802500861005, dphi_a_st: 0.010186188292040974, phi_roll: -0.026550289642658056, phi_yaw: -0.07701010201779672, phi_add: 0.10416320559692127, dphi_roll: 0.28624769569809705, dphi_yaw: 0.06108337365442941, dphi_add: 0.012988764692087169, bias: 0.19276011840406213}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9666769631472129, inter_leg: 1.124280478404949, stance_knee: 1.050156368969699, swing_knee: 1.021223017466692, stance_ankle: 1.025988090982001, swing_ankle: 0.9611675316136641, hip_adduction: 0.9840200275272512}
    pd_gains:
      upper_body: {kp: 36.83694373332722, kd: 1.067889955942811}
      inter_leg: {kp: 27.989042727419672, kd: 0.2792062387662402}
      stance_knee: {kp: 39.597247844520616, kd: 1.2120617025026985}
      swing_knee: {kp: 2.6115073255915284, kd: 0.04712104334052273}
      stance_ankle: {kp: 34.468152294377916, kd: 0.442870192516582}
      swing_ankle: {kp: 6.628659793450691, kd: 0.3860989706952019}
      hip_adduction: {kp: 15.60179800369777, kd: 1.1395424343255032}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13874652214464608, phi_a_st: 0.09361555301636511, dphi_b: -0.1760555786931303, dphi_k_st: 0.07617759549215504, dphi_k_sw: 0.09044881693889151, dphi_a_st: -0.05946644878093919, bias: -0.2475386178694133}
      inter_leg: {phi_t_st: 0.2278996346938238, phi_il: 0.011316763143342328, phi_k_st: 0.07565927782057315, phi_k_sw: -0.08549865003457606, phi_a_st: 0.04667382890651506, dphi_il: -0.3321509843269633, bias: 0.7625521328205018}
      stance_knee: {phi_k_st: -0.10177501442492871, dphi_k_st: -0.0018422755464929668, bias: 0.07811636915946353}
      swing_knee: {phi_k_sw: 0.10749056063995092, dphi_k_sw: -0.05110012408388952, bias: -0.09836680225484892}
      stance_ankle: {phi_b: -0.030860008964826956, phi_k_st: -0.043835576060500696, phi_a_st: 0.20144366091406146, phi_a_sw: 0.08167291075484077, dphi_t_st: 0.04109916232323018, dphi_il: 0.042094929246058385, dphi_k_st: -0.1376842361944562, dphi_a_st: 0.011200142270781045, dphi_a_sw: 0.040058831835628875, bias: -0.40561161739216667}
      swing_ankle: {phi_a_sw: -0.09657039356305364, dphi_a_sw: 0.13449869978054907, bias: -0.014686762827012562}
      hip_adduction: {phi_a_st: 0.1473109231424733, dphi_a_st: 0.03860193744694124, phi_roll: -0.01213893293853173, phi_yaw: -0.057794768122609454, phi_add: 0.11639399926323282, dphi_roll: 0.26297532932343165, dphi_yaw: 0.054918712694594626, dphi_add: -0.005889495295452348, bias: 0.1916320472714694}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.93044571710724, inter_leg: 1.1186889601496, stance_knee: 1.01190951345006, swing_knee: 1.0190154803633642, stance_ankle: 1.0214794708189492, swing_ankle: 0.9676985334443634, hip_adduction: 1.0172799315321992}
    pd_gains:
      upper_body: {kp: 36.822914807457444, kd: 1.0799632287524288}
      inter_leg: {kp: 28.00347867622907, kd: 0.2865298184010125}
      stance_knee: {kp: 39.62380794248159, kd: 1.1982543240820918}
      swing_knee: {kp: 2.674736068051642, kd: 0.05955087361515442}
      stance_ankle: {kp: 34.43631659923513, kd: 0.4771321518955539}
      swing_ankle: {kp: 6.634976204750033, kd: 0.38776831703031434}
      hip_adduction: {kp: 15.58510231337813, kd: 1.1531897841679026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13943767075910485, phi_a_st: 0.07426683743743565, dphi_b: -0.17808993170299015, dphi_k_st: 0.05421949336317944, dphi_k_sw: 0.07102513000265717, dphi_a_st: -0.03317269328815684, bias: -0.21385420906186658}
      inter_leg: {phi_t_st: 0.18665978879552667, phi_il: 0.017066542661517883, phi_k_st: 0.06485582457126035, phi_k_sw: -0.05062284608422191, phi_a_st: 0.04007489600937052, dphi_il: -0.3267007898661097, bias: 0.7570287254430957}
      stance_knee: {phi_k_st: -0.08285480387783857, dphi_k_st: 0.03317986699215784, bias: 0.07277629728310263}
      swing_knee: {phi_k_sw: 0.1121505288499047, dphi_k_sw: -0.04231126381155357, bias: -0.10424928476833355}
      stance_ankle: {phi_b: -0.03973986246302219, phi_k_st: -0.041856610144534796, phi_a_st: 0.2017590331155665, phi_a_sw: 0.07702050586475293, dphi_t_st: 0.071891988030442, dphi_il: 0.037397656183282335, dphi_k_st: -0.13561681480925758, dphi_a_st: 0.01585886214737762, dphi_a_sw: 0.027620354131967985, bias: -0.37928881353050015}
      swing_ankle: {phi_a_sw: -0.07274274446930167, dphi_a_sw: 0.11266288263692256, bias: 0.005953813184082763}
      hip_adduction: {phi_a_st: 0.09369717144064071, dphi_a_st: 0.013752500385113647, phi_roll: -0.03383651928939088, phi_yaw: -0.0851189697682999, phi_add: 0.08279553527861544, dphi_roll: 0.28046810968941815, dphi_yaw: 0.10501436351316705, dphi_add: -0.001133025237840331, bias: 0.20081283144933101}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9593400541669209, inter_leg: 1.097469492173284, stance_knee: 1.0515455916074126, swing_knee: 1.0084009045103326, stance_ankle: 1.0173628749031463, swing_ankle: 0.9572494562963897, hip_adduction: 0.9436392825254241}
    pd_gains:
      upper_body: {kp: 36.83070644507172, kd: 1.0921424947781802}
      inter_leg: {kp: 27.98944395594491, kd: 0.31094652344645}
      stance_knee: {kp: 39.62844519938679, kd: 1.209423663605482}
      swing_knee: {kp: 2.6231746419441255, kd: 0.04286742867098816}
      stance_ankle: {kp: 34.45775761375368, kd: 0.46161470920623143}
      swing_ankle: {kp: 6.6776319419730825, kd: 0.42403143144958305}
      hip_adduction: {kp: 15.618039201278389, kd: 1.1653894336062303}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12685073311459275, phi_a_st: 0.0638014535851386, dphi_b: -0.17628454529734447, dphi_k_st: 0.08969770582663815, dphi_k_sw: 0.12383068091677052, dphi_a_st: -0.027131307960043708, bias: -0.26343902672461317}
      inter_leg: {phi_t_st: 0.18732290658090597, phi_il: 0.0038582516637004037, phi_k_st: 0.051076325966556084, phi_k_sw: -0.0883043337237554, phi_a_st: 0.08329207370578867, dphi_il: -0.28907585797318214, bias: 0.751471992128021}
      stance_knee: {phi_k_st: -0.08553625044314717, dphi_k_st: 0.011695872297912278, bias: 0.11108243654643683}
      swing_knee: {phi_k_sw: 0.051661002620205634, dphi_k_sw: -0.011365416190881501, bias: -0.11795972243246373}
      stance_ankle: {phi_b: -0.015515613509668508, phi_k_st: -0.05645879814074515, phi_a_st: 0.2012768885976736, phi_a_sw: 0.07577548087180783, dphi_t_st: 0.04719261500482989, dphi_il: 0.028778792679810504, dphi_k_st: -0.1381306540142022, dphi_a_st: 0.024359218305065114, dphi_a_sw: 0.050519084711676904, bias: -0.3890367730756028}
      swing_ankle: {phi_a_sw: -0.07933915645983315, dphi_a_sw: 0.11049193345378289, bias: -0.02124522323778017}
      hip_adduction: {phi_a_st: 0.12422213928629744, dphi_a_st: -0.001084421130384169, phi_roll: -0.017600526323674273, phi_yaw: -0.0830510289847858, phi_add: 0.11110772506425401, dphi_roll: 0.2864898796683186, dphi_yaw: 0.11762729791527037, dphi_add: 0.009448273993334047, bias: 0.19695545558109373}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931259468162843, inter_leg: 1.091219285987634, stance_knee: 1.024039237019498, swing_knee: 1.0305769819756692, stance_ankle: 1.019713611313576, swing_ankle: 0.9528012957077449, hip_adduction: 0.9705509153233781}
    pd_gains:
      upper_body: {kp: 36.84596987313313, kd: 1.088478762935944}
      inter_leg: {kp: 28.071563889878142, kd: 0.2981568322325539}
      stance_knee: {kp: 39.62367324719206, kd: 1.2090478349591416}
      swing_knee: {kp: 2.6491644256569433, kd: 0.06267441131660725}
      stance_ankle: {kp: 34.465232247068435, kd: 0.43167427206971115}
      swing_ankle: {kp: 6.606378780458094, kd: 0.4399325738634198}
      hip_adduction: {kp: 15.607463550204907, kd: 1.157676462619031}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15563572048697746, phi_a_st: 0.09957408618575779, dphi_b: -0.17856370264248977, dphi_k_st: 0.052856913002142916, dphi_k_sw: 0.11392102811335775, dphi_a_st: -0.012036246929289503, bias: -0.2254851435912725}
      inter_leg: {phi_t_st: 0.22855021167513986, phi_il: 0.04470260426123668, phi_k_st: 0.08402758669774968, phi_k_sw: -0.10503321660178057, phi_a_st: 0.08248959898928618, dphi_il: -0.32267828939472315, bias: 0.7461732872661087}
      stance_knee: {phi_k_st: -0.08528523873466894, dphi_k_st: -0.0049724506533867004, bias: 0.08178994623434041}
      swing_knee: {phi_k_sw: 0.1208932130170002, dphi_k_sw: -0.056984806571750535, bias: -0.12273005032482197}
      stance_ankle: {phi_b: -0.031220096719630115, phi_k_st: -0.047612918660293005, phi_a_st: 0.20609310443670617, phi_a_sw: 0.11285065329556854, dphi_t_st: 0.040330814133570175, dphi_il: 0.03965629322263621, dphi_k_st: -0.1320600870629681, dphi_a_st: 0.004612909669032247, dphi_a_sw: 0.03544133990378595, bias: -0.40105705954125165}
      swing_ankle: {phi_a_sw: -0.08958972979139479, dphi_a_sw: 0.10933475781599107, bias: -0.010295045196882714}
      hip_adduction: {phi_a_st: 0.09566008480331961, dphi_a_st: 0.007471016402214871, phi_roll: -0.048810240923622045, phi_yaw: -0.07198470058464251, phi_add: 0.09175995372383364, dphi_roll: 0.29465918475262215, dphi_yaw: 0.09984336757818896, dphi_add: 0.01878541277296288, bias: 0.17888474196986204}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9293008130308974, inter_leg: 1.0946583872373776, stance_knee: 1.0188368048262895, swing_knee: 1.0277557105951294, stance_ankle: 1.0188122980433303, swing_ankle: 0.9704286723746808, hip_adduction: 1.0191682827349935}
    pd_gains:
      upper_body: {kp: 36.84464478655341, kd: 1.0656792890955884}
      inter_leg: {kp: 28.075506592947736, kd: 0.2970139894295873}
      stance_knee: {kp: 39.60707866192922, kd: 1.250105340010241}
      swing_knee: {kp: 2.6211876276307304, kd: 0.053203119879513414}
      stance_ankle: {kp: 34.47121548636319, kd: 0.4884762688982647}
      swing_ankle: {kp: 6.642453532750849, kd: 0.4004484490892401}
      hip_adduction: {kp: 15.615472046998073, kd: 1.1410034291383728}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15488297676539306, phi_a_st: 0.12361907646878136, dphi_b: -0.1755206823502013, dphi_k_st: 0.04293508475874197, dphi_k_sw: 0.0921087243531253, dphi_a_st: -0.012409697379173261, bias: -0.2624822549009864}
      inter_leg: {phi_t_st: 0.22534031951102093, phi_il: 0.05022527793037427, phi_k_st: 0.050244276292594994, phi_k_sw: -0.09881703445492843, phi_a_st: 0.06647913202582789, dphi_il: -0.3317645788669304, bias: 0.7473904530916337}
      stance_knee: {phi_k_st: -0.09248761327552402, dphi_k_st: 0.004770508657519682, bias: 0.08726873316222834}
      swing_knee: {phi_k_sw: 0.09392270058845577, dphi_k_sw: -0.04259907491339472, bias: -0.11540159363613915}
      stance_ankle: {phi_b: -0.030396955793781568, phi_k_st: -0.051235034560073126, phi_a_st: 0.20657155162182958, phi_a_sw: 0.11371352777502441, dphi_t_st: 0.04042757609747667, dphi_il: 0.04091516789125262, dphi_k_st: -0.17622624742623122, dphi_a_st: 0.005668107026255389, dphi_a_sw: 0.03863996990686923, bias: -0.39555671779931545}
      swing_ankle: {phi_a_sw: -0.09562343626789485, dphi_a_sw: 0.1087859393408768, bias: -0.014914415569003647}
      hip_adduction: {phi_a_st: 0.10641911788957033, dphi_a_st: 0.008655695236929948, phi_roll: -0.021679061063475575, phi_yaw: -0.06493184267972504, phi_add: 0.08531239099526486, dphi_roll: 0.2787716982374497, dphi_yaw: 0.06554327084395543, dphi_add: 0.06612973184680562, bias: 0.1868587571595145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352406756590902, inter_leg: 1.0919386449314945, stance_knee: 1.0253735379782707, swing_knee: 1.0145908549120226, stance_ankle: 1.0186732945443877, swing_ankle: 0.9466730308383364, hip_adduction: 0.9828072298254278}
    pd_gains:
      upper_body: {kp: 36.852239691380355, kd: 1.0688626782676358}
      inter_leg: {kp: 28.07446561619245, kd: 0.2911698627440257}
      stance_knee: {kp: 39.619058664661445, kd: 1.2335064178860553}
      swing_knee: {kp: 2.607293234077355, kd: 0.03917548078403664}
      stance_ankle: {kp: 34.471683069080164, kd: 0.46650014133020334}
      swing_ankle: {kp: 6.616451305420067, kd: 0.41601534771863935}
      hip_adduction: {kp: 15.632482676476862, kd: 1.1402826534399058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12342916702609574, phi_a_st: 0.12450795782986769, dphi_b: -0.18554637461436863, dphi_k_st: 0.036193359054330396, dphi_k_sw: 0.10745704147128426, dphi_a_st: -0.013717812779110994, bias: -0.2693445714137935}
      inter_leg: {phi_t_st: 0.20392374480861192, phi_il: 0.01891751115156454, phi_k_st: 0.06665298720893487, phi_k_sw: -0.08079355394698244, phi_a_st: 0.04806430958634886, dphi_il: -0.3027993929794872, bias: 0.753619568001958}
      stance_knee: {phi_k_st: -0.08794896764307444, dphi_k_st: -0.008395275239283772, bias: 0.09936403221860622}
      swing_knee: {phi_k_sw: 0.11004267915558193, dphi_k_sw: -0.048527064797813955, bias: -0.11850152849625381}
      stance_ankle: {phi_b: -0.035109922463061126, phi_k_st: -0.0259077377010454, phi_a_st: 0.21782523237670082, phi_a_sw: 0.11135659098033658, dphi_t_st: 0.02603167609591736, dphi_il: 0.043780821574295296, dphi_k_st: -0.1168607460691115, dphi_a_st: 0.022009195076552125, dphi_a_sw: 0.02669134989693312, bias: -0.38087745422235475}
      swing_ankle: {phi_a_sw: -0.09217527097875111, dphi_a_sw: 0.10538806685143913, bias: -0.02920569106849022}
      hip_adduction: {phi_a_st: 0.09390997966865619, dphi_a_st: 0.005113638875749472, phi_roll: -0.03269924039547081, phi_yaw: -0.07624950592615885, phi_add: 0.0815044946153517, dphi_roll: 0.284944650034411, dphi_yaw: 0.05832019915777182, dphi_add: 0.031026671831431752, bias: 0.1882147114479602}

winners:
  {}
winner_tournament_mean:
  {}
checksum: b3862e7169eb1eb5
