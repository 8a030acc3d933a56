lrwalk_checkpoint: 1
config_hash: 906b25616ffd4258
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 246
generation: 246
evaluations: 36900
generation_rows: 246
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177, 65.729996595543]
previous_elite_fitness: []
elite_generation: [196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245]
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
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1378915531920963, stance_knee: 1.0110874949762167, swing_knee: 1.0533777739500834, stance_ankle: 1.0141374002945216, swing_ankle: 0.9585665221968321, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.103160975915329}
      inter_leg: {kp: 28.022581509863155, kd: 0.24194402376570456}
      stance_knee: {kp: 39.60929627694562, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.08157582586153207}
      stance_ankle: {kp: 34.38807253717026, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.659532038289155, kd: 0.4575096058210496}
      hip_adduction: {kp: 15.61915626899806, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.060586632794331706, dphi_b: -0.11811620124190184, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.09702548184006551, bias: -0.2186241739255215}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.04725597427236128, phi_a_st: 0.026758891208650184, dphi_il: -0.2484064150296961, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13587091660469194, dphi_k_st: 0.02501644475169897, bias: 0.13403450602082376}
      swing_knee: {phi_k_sw: 0.08990366631923069, dphi_k_sw: -0.021210433771672872, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05898895628318631, phi_a_st: 0.16691182256594303, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.04488848231675763, dphi_il: 0.0868583742407281, dphi_k_st: -0.1567704749121028, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.023432669824138167, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.06955016275816527, dphi_a_st: 0.055663798871901926, phi_roll: -0.014670737550546903, phi_yaw: -0.07180293662422144, phi_add: 0.07194357399535335, dphi_roll: 0.28583093241216684, dphi_yaw: 0.06311101089607307, dphi_add: 0.0707880378029742, bias: 0.1452978033518511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9226571144466957, inter_leg: 1.1367806280986705, stance_knee: 0.9640774732854261, swing_knee: 1.071417525229066, stance_ankle: 1.0013071933037117, swing_ankle: 0.9637174701183824, hip_adduction: 1.002230195046342}
    pd_gains:
      upper_body: {kp: 36.826653248961534, kd: 1.0762422658536823}
      inter_leg: {kp: 28.07603372209929, kd: 0.26149413672026195}
      stance_knee: {kp: 39.61395684266249, kd: 1.2513049743918636}
      swing_knee: {kp: 2.697103136159861, kd: 0.08587945650953606}
      stance_ankle: {kp: 34.44650317798692, kd: 0.4221777065056772}
      swing_ankle: {kp: 6.663630810568193, kd: 0.4635248029652218}
      hip_adduction: {kp: 15.589940172326257, kd: 1.094396946955359}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10215872978707215, phi_a_st: 0.10200753938653266, dphi_b: -0.13534106134997728, dphi_k_st: 0.0872136454769637, dphi_k_sw: 0.11857065995790542, dphi_a_st: -0.05551567261366041, bias: -0.2424574756547217}
      inter_leg: {phi_t_st: 0.16798324216586963, phi_il: 0.08960795056299192, phi_k_st: 0.011135003925577704, phi_k_sw: -0.0735134162347968, phi_a_st: 0.011149269578843952, dphi_il: -0.2435607402885035, bias: 0.720362138474026}
      stance_knee: {phi_k_st: -0.14144666592836175, dphi_k_st: 0.06529238785410506, bias: 0.12980005136987763}
      swing_knee: {phi_k_sw: 0.08619792663809653, dphi_k_sw: -0.08424393609709044, bias: -0.08919840076562531}
      stance_ankle: {phi_b: -0.03400560950265954, phi_k_st: -0.0780974770628729, phi_a_st: 0.17618384113363328, phi_a_sw: 0.12107370202771661, dphi_t_st: 0.042271819538853936, dphi_il: 0.05770992651660001, dphi_k_st: -0.18178349218889062, dphi_a_st: -0.004319210945712795, dphi_a_sw: 0.051008041796531296, bias: -0.39172794429063734}
      swing_ankle: {phi_a_sw: -0.055437112502788176, dphi_a_sw: 0.05140459551346075, bias: -0.013095793010684482}
      hip_adduction: {phi_a_st: 0.05544722926073441, dphi_a_st: 0.017904700242091766, phi_roll: -0.024279647809972858, phi_yaw: -0.08774132224403598, phi_add: 0.10061718736472519, dphi_roll: 0.2761592823073765, dphi_yaw: 0.08249285457588686, dphi_add: 0.01989466705075319, bias: 0.1580815438713309}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300784906878289, inter_leg: 1.1476363006412076, stance_knee: 0.9785582195234719, swing_knee: 1.0560167536383795, stance_ankle: 0.9677539274729515, swing_ankle: 0.9722049393543873, hip_adduction: 1.0214130015026879}
    pd_gains:
      upper_body: {kp: 36.830999062554234, kd: 1.097922609456956}
      inter_leg: {kp: 28.08121466659363, kd: 0.2613765837917168}
      stance_knee: {kp: 39.63756886168037, kd: 1.265778358522268}
      swing_knee: {kp: 2.6971972769509525, kd: 0.08737537148531456}
      stance_ankle: {kp: 34.450894262879046, kd: 0.44393446031094086}
      swing_ankle: {kp: 6.678820906781177, kd: 0.42329741826981293}
      hip_adduction: {kp: 15.559119116687636, kd: 1.1100172193546687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14118299375237817, phi_a_st: 0.10601682575380172, dphi_b: -0.10823072794372221, dphi_k_st: 0.04853005862032297, dphi_k_sw: 0.09771678077101474, dphi_a_st: -0.06649922923589308, bias: -0.21009337633680514}
      inter_leg: {phi_t_st: 0.18152607574378465, phi_il: 0.05646880544986191, phi_k_st: 0.01175446116078317, phi_k_sw: -0.05356683716661639, phi_a_st: 0.004451364349258575, dphi_il: -0.2330615920919336, bias: 0.7038751297381717}
      stance_knee: {phi_k_st: -0.1389897148994675, dphi_k_st: 0.057132970801654984, bias: 0.1154293256371708}
      swing_knee: {phi_k_sw: 0.09369190358570498, dphi_k_sw: -0.07951248868627003, bias: -0.08110398685429553}
      stance_ankle: {phi_b: 0.010061926887283624, phi_k_st: -0.052046852839553605, phi_a_st: 0.16835038143594655, phi_a_sw: 0.12754800820537482, dphi_t_st: 0.02895101050077696, dphi_il: 0.06943449361687182, dphi_k_st: -0.16490199274151182, dphi_a_st: -0.0010121428743622763, dphi_a_sw: 0.056733875563595285, bias: -0.41152599555081015}
      swing_ankle: {phi_a_sw: -0.050803258218718575, dphi_a_sw: 0.03107837719507288, bias: -0.01954913558999256}
      hip_adduction: {phi_a_st: 0.0600826034632446, dphi_a_st: 0.1208379743011735, phi_roll: -0.03307943583234606, phi_yaw: -0.09713604580768433, phi_add: 0.09966174908843227, dphi_roll: 0.2995708229164094, dphi_yaw: 0.05835130759443501, dphi_add: 0.04942039551546625, bias: 0.16033698479486186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9701823662532666, inter_leg: 1.1469194923378387, stance_knee: 0.9663925089838412, swing_knee: 1.0689925729777892, stance_ankle: 0.9965901781745556, swing_ankle: 0.9937685899540302, hip_adduction: 1.0166347664356663}
    pd_gains:
      upper_body: {kp: 36.85247561878929, kd: 1.0762494391763113}
      inter_leg: {kp: 28.0674606463635, kd: 0.25029032022163966}
      stance_knee: {kp: 39.635488289748686, kd: 1.262406194487658}
      swing_knee: {kp: 2.6872968125687353, kd: 0.09253761007528645}
      stance_ankle: {kp: 34.46096984687847, kd: 0.4680276564261682}
      swing_ankle: {kp: 6.715325562147847, kd: 0.4575708481498212}
      hip_adduction: {kp: 15.574316545302773, kd: 1.0573553696702742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10787177557293957, phi_a_st: 0.09140095443959807, dphi_b: -0.14527703194683347, dphi_k_st: 0.10232611785791881, dphi_k_sw: 0.09469696420446934, dphi_a_st: -0.12624405805944408, bias: -0.22572477153161477}
      inter_leg: {phi_t_st: 0.14580098110358006, phi_il: 0.05211205999510279, phi_k_st: 0.02196374123932343, phi_k_sw: -0.061755550962950746, phi_a_st: 0.023834946684388236, dphi_il: -0.25437324989095256, bias: 0.741987029841619}
      stance_knee: {phi_k_st: -0.12901505906170788, dphi_k_st: 0.007804318520484632, bias: 0.10078793482383189}
      swing_knee: {phi_k_sw: 0.0678325915893143, dphi_k_sw: -0.028319955358388153, bias: -0.10474133320412812}
      stance_ankle: {phi_b: -0.0472377303152003, phi_k_st: -0.041952586521754834, phi_a_st: 0.2010233794966001, phi_a_sw: 0.13487919056878234, dphi_t_st: 0.06971738513111783, dphi_il: 0.07832667673172997, dphi_k_st: -0.19499258718966753, dphi_a_st: 0.005158941025347381, dphi_a_sw: 0.05060433054923008, bias: -0.40978237143683655}
      swing_ankle: {phi_a_sw: -0.0964207203185326, dphi_a_sw: 0.038636184684852665, bias: -0.024165028110343767}
      hip_adduction: {phi_a_st: 0.016625945131378585, dphi_a_st: 0.04599145814275635, phi_roll: -0.008092335985648437, phi_yaw: -0.08344478204816368, phi_add: 0.11949458657865292, dphi_roll: 0.26868677116633904, dphi_yaw: 0.0876289882239773, dphi_add: 0.022183296082982022, bias: 0.16673857551799975}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9210024381969526, inter_leg: 1.1166761434323673, stance_knee: 0.9700638704928742, swing_knee: 1.0463519472801868, stance_ankle: 0.9848439055218132, swing_ankle: 0.9827112238282932, hip_adduction: 0.998000210297844}
    pd_gains:
      upper_body: {kp: 36.849238843506896, kd: 1.0814568866949448}
      inter_leg: {kp: 28.07395635645127, kd: 0.28805891893405305}
      stance_knee: {kp: 39.646603940097634, kd: 1.260519177375041}
      swing_knee: {kp: 2.695667625587218, kd: 0.06404736099210849}
      stance_ankle: {kp: 34.45357361803659, kd: 0.46549299492879626}
      swing_ankle: {kp: 6.704602039827591, kd: 0.4550601256455865}
      hip_adduction: {kp: 15.59156714094752, kd: 1.0664928639431162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13364384552103395, phi_a_st: 0.09585045481027374, dphi_b: -0.12917601557063463, dphi_k_st: 0.05727972486140949, dphi_k_sw: 0.10229495002406057, dphi_a_st: -0.10893340288481812, bias: -0.23015262584081891}
      inter_leg: {phi_t_st: 0.12352964825279594, phi_il: 0.06601557680350906, phi_k_st: 0.03215116797689893, phi_k_sw: -0.06390394502625377, phi_a_st: 0.0174618593530506, dphi_il: -0.27416502788939656, bias: 0.7216272970105577}
      stance_knee: {phi_k_st: -0.13212051669013705, dphi_k_st: 0.002547484492788213, bias: 0.14266611911970262}
      swing_knee: {phi_k_sw: 0.09772010670717125, dphi_k_sw: -0.07344147460701954, bias: -0.11984748804388168}
      stance_ankle: {phi_b: -0.021653377699519884, phi_k_st: -0.06791642159398133, phi_a_st: 0.16429392178369456, phi_a_sw: 0.1256432748852, dphi_t_st: 0.04865656049973189, dphi_il: 0.07309939567223933, dphi_k_st: -0.15194783440582282, dphi_a_st: 0.01258305557345778, dphi_a_sw: 0.060226513925353505, bias: -0.39577185668221726}
      swing_ankle: {phi_a_sw: -0.08389160997045475, dphi_a_sw: 0.04056760451951918, bias: -0.019516394784711996}
      hip_adduction: {phi_a_st: 0.0243291004393388, dphi_a_st: 0.05177130484513862, phi_roll: -0.0003003698968384083, phi_yaw: -0.0961599094622827, phi_add: 0.10127859767483346, dphi_roll: 0.2887012911181678, dphi_yaw: 0.0423852677663788, dphi_add: 0.02705616389110358, bias: 0.17761902428362333}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9224605489586609, inter_leg: 1.11558183819215, stance_knee: 0.9778172216107153, swing_knee: 1.045697210039581, stance_ankle: 0.9922928756430596, swing_ankle: 0.9835290493220176, hip_adduction: 1.0223537974242716}
    pd_gains:
      upper_body: {kp: 36.84995045834732, kd: 1.077213762172055}
      inter_leg: {kp: 28.073945693148694, kd: 0.2590839945821648}
      stance_knee: {kp: 39.64400135247563, kd: 1.285521432280916}
      swing_knee: {kp: 2.68407652671678, kd: 0.067018686660615}
      stance_ankle: {kp: 34.428878040773704, kd: 0.4666367087517705}
      swing_ankle: {kp: 6.703392933565242, kd: 0.449656960016936}
      hip_adduction: {kp: 15.594977141898886, kd: 1.1050284003615387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12215997939896497, phi_a_st: 0.09563075780592828, dphi_b: -0.12959094830324164, dphi_k_st: 0.0937047755440708, dphi_k_sw: 0.10105971762060557, dphi_a_st: -0.08052023678878847, bias: -0.22526754493928358}
      inter_leg: {phi_t_st: 0.14151032808594122, phi_il: 0.0466885044352342, phi_k_st: 0.03132667390793368, phi_k_sw: -0.060854976594093384, phi_a_st: -0.002792191928709812, dphi_il: -0.2662389405402122, bias: 0.7117392902277252}
      stance_knee: {phi_k_st: -0.124767598561957, dphi_k_st: 0.003945255046519466, bias: 0.10631807335160612}
      swing_knee: {phi_k_sw: 0.09766626292135859, dphi_k_sw: -0.07731944605593115, bias: -0.1085695951315886}
      stance_ankle: {phi_b: -0.03332060967314858, phi_k_st: -0.04641001299722096, phi_a_st: 0.14374732838422583, phi_a_sw: 0.13711986833365783, dphi_t_st: 0.05148939745263365, dphi_il: 0.07214776663490079, dphi_k_st: -0.17830762373157405, dphi_a_st: -0.01791715140952168, dphi_a_sw: 0.06488854031813991, bias: -0.410152371259548}
      swing_ankle: {phi_a_sw: -0.10347972939725852, dphi_a_sw: 0.04587305304952962, bias: -0.01909478634511071}
      hip_adduction: {phi_a_st: 0.07098703594044395, dphi_a_st: 0.045647441494203814, phi_roll: -0.007151471934989759, phi_yaw: -0.07428497060293533, phi_add: 0.09772531691112281, dphi_roll: 0.3031126767497046, dphi_yaw: 0.0483333554624907, dphi_add: 0.03691190527736586, bias: 0.16409320505061847}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9714956045586641, inter_leg: 1.1442118406356143, stance_knee: 0.9785370568919329, swing_knee: 1.0471495015324246, stance_ankle: 0.9694923663916345, swing_ankle: 0.9994920108201248, hip_adduction: 1.0022697922323047}
    pd_gains:
      upper_body: {kp: 36.851760823366355, kd: 1.0815094293260734}
      inter_leg: {kp: 28.070029652370792, kd: 0.263244812578724}
      stance_knee: {kp: 39.65734336565572, kd: 1.2671761108717055}
      swing_knee: {kp: 2.6766179899548144, kd: 0.08258504967696419}
      stance_ankle: {kp: 34.439889885800234, kd: 0.4721890395161362}
      swing_ankle: {kp: 6.6768949468420145, kd: 0.44492991670913346}
      hip_adduction: {kp: 15.573053619810462, kd: 1.0564313569928747}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13954349912181574, phi_a_st: 0.08278215163841408, dphi_b: -0.14682350648592923, dphi_k_st: 0.07400643107771399, dphi_k_sw: 0.11350812626824913, dphi_a_st: -0.08508891712230189, bias: -0.2461807425524538}
      inter_leg: {phi_t_st: 0.16796499626650876, phi_il: 0.07064528540439627, phi_k_st: 0.02948790956962285, phi_k_sw: -0.06836799518642253, phi_a_st: 0.020050449809472154, dphi_il: -0.24617036167459194, bias: 0.7212691531358085}
      stance_knee: {phi_k_st: -0.10989239909196095, dphi_k_st: 0.027217441002779393, bias: 0.10107448550472314}
      swing_knee: {phi_k_sw: 0.09083863986119327, dphi_k_sw: -0.04411870545851011, bias: -0.07968563614615726}
      stance_ankle: {phi_b: -0.017814524195711813, phi_k_st: -0.08794867126225617, phi_a_st: 0.1901377049789837, phi_a_sw: 0.12520441578896702, dphi_t_st: 0.03764995813832457, dphi_il: 0.06988014959364468, dphi_k_st: -0.1440367117839209, dphi_a_st: -0.009912320165016288, dphi_a_sw: 0.04146261280050789, bias: -0.4058995270238645}
      swing_ankle: {phi_a_sw: -0.1007689637093589, dphi_a_sw: 0.04110234631571806, bias: -0.019536743563017912}
      hip_adduction: {phi_a_st: 0.05392548720435898, dphi_a_st: 0.022570672329843444, phi_roll: -0.03525309480016588, phi_yaw: -0.09021728701734971, phi_add: 0.10402777018829519, dphi_roll: 0.2537096565436909, dphi_yaw: 0.07707365120618724, dphi_add: 0.048502377395369944, bias: 0.17844745242391802}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930315993275189, inter_leg: 1.1455601187837756, stance_knee: 0.9942350831561825, swing_knee: 1.0556494371523464, stance_ankle: 0.9689701533504765, swing_ankle: 0.985024489122811, hip_adduction: 1.0272220008691684}
    pd_gains:
      upper_body: {kp: 36.850777748686184, kd: 1.0534478723103609}
      inter_leg: {kp: 28.08376793192431, kd: 0.26177580359723207}
      stance_knee: {kp: 39.64416870421379, kd: 1.2619926367147907}
      swing_knee: {kp: 2.682847271251309, kd: 0.09820384953383567}
      stance_ankle: {kp: 34.45929761053776, kd: 0.4714407502890073}
      swing_ankle: {kp: 6.670845804543699, kd: 0.43995297571862535}
      hip_adduction: {kp: 15.576854939586996, kd: 1.0983992386082355}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14930571491229666, phi_a_st: 0.08010478901165295, dphi_b: -0.1448995126098996, dphi_k_st: 0.0889711985543339, dphi_k_sw: 0.09104346646527448, dphi_a_st: -0.07679248984062688, bias: -0.22864149643474274}
      inter_leg: {phi_t_st: 0.16062138009566196, phi_il: 0.06684291186820028, phi_k_st: 0.031192099678396777, phi_k_sw: -0.07224684793178603, phi_a_st: 0.0008154772053477061, dphi_il: -0.24554086497731956, bias: 0.7140088348134322}
      stance_knee: {phi_k_st: -0.1158738407919103, dphi_k_st: 0.03376262798420763, bias: 0.1100856789900077}
      swing_knee: {phi_k_sw: 0.12398808216883427, dphi_k_sw: -0.08882027698599176, bias: -0.11842790877258404}
      stance_ankle: {phi_b: -0.03268198795044977, phi_k_st: -0.06638901242573524, phi_a_st: 0.1669417544005716, phi_a_sw: 0.12255488742594337, dphi_t_st: 0.03232983123720138, dphi_il: 0.0500008386759459, dphi_k_st: -0.16446865523946058, dphi_a_st: -0.0050721033570620645, dphi_a_sw: 0.047668166736448914, bias: -0.42118808539172486}
      swing_ankle: {phi_a_sw: -0.10756507399270697, dphi_a_sw: 0.03121798809959403, bias: -0.004616158236071426}
      hip_adduction: {phi_a_st: 0.0730504909458574, dphi_a_st: 0.056372306158345424, phi_roll: -0.010512089343191035, phi_yaw: -0.08080134559836816, phi_add: 0.10039131195865092, dphi_roll: 0.2987116157276676, dphi_yaw: 0.04876284599428603, dphi_add: 0.029572473264016866, bias: 0.18348999200244343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9101688363620278, inter_leg: 1.1407433759911367, stance_knee: 0.9852666538635768, swing_knee: 1.059983035577952, stance_ankle: 1.006341221144422, swing_ankle: 0.9594393417052891, hip_adduction: 1.0247555852064456}
    pd_gains:
      upper_body: {kp: 36.83353166449228, kd: 1.0829694497766809}
      inter_leg: {kp: 28.071937525142715, kd: 0.27240848351445984}
      stance_knee: {kp: 39.60513366916388, kd: 1.2663531357179203}
      swing_knee: {kp: 2.677221455576223, kd: 0.08948650741879434}
      stance_ankle: {kp: 34.45787772344263, kd: 0.46854032991417155}
      swing_ankle: {kp: 6.673500952600444, kd: 0.4427845800702405}
      hip_adduction: {kp: 15.583741198964862, kd: 1.0796363961284856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1388539842675872, phi_a_st: 0.07748607207305033, dphi_b: -0.1204473651778114, dphi_k_st: 0.08351552854061275, dphi_k_sw: 0.1135984510565829, dphi_a_st: -0.06491200746581573, bias: -0.2126434698995535}
      inter_leg: {phi_t_st: 0.19412770892291767, phi_il: 0.08441374842865362, phi_k_st: 0.024710101325301242, phi_k_sw: -0.05233970631500616, phi_a_st: 0.007240690481735734, dphi_il: -0.28132413228694836, bias: 0.7191369263669729}
      stance_knee: {phi_k_st: -0.1374013306408429, dphi_k_st: 0.010200463922397453, bias: 0.13414216634988146}
      swing_knee: {phi_k_sw: 0.07183675646651547, dphi_k_sw: -0.0941863898169469, bias: -0.08653319235126544}
      stance_ankle: {phi_b: -0.009711106978950036, phi_k_st: -0.056716324307140464, phi_a_st: 0.14704066484091846, phi_a_sw: 0.14572976733378215, dphi_t_st: 0.03636732356375252, dphi_il: 0.07409825571333396, dphi_k_st: -0.1719571260634011, dphi_a_st: 0.0052731309843374674, dphi_a_sw: 0.05712920971128399, bias: -0.3927287820929567}
      swing_ankle: {phi_a_sw: -0.10928253664436059, dphi_a_sw: 0.022406530443152523, bias: -0.021682977453523898}
      hip_adduction: {phi_a_st: 0.07277812498304803, dphi_a_st: 0.05563779738803513, phi_roll: -0.017199632259043425, phi_yaw: -0.0771370113799548, phi_add: 0.07947337730589134, dphi_roll: 0.30098166617503447, dphi_yaw: 0.05358966999424955, dphi_add: 0.0647920591488257, bias: 0.1569434587852071}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320382276856584, inter_leg: 1.1363009439747112, stance_knee: 0.9825554875859852, swing_knee: 1.0265587914963932, stance_ankle: 1.000002901495244, swing_ankle: 0.9856358242718275, hip_adduction: 0.9900990793908544}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0869838997179222}
      inter_leg: {kp: 28.08306912267012, kd: 0.24272355790007616}
      stance_knee: {kp: 39.58962952336474, kd: 1.2646120123915108}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.4379171698820794}
      swing_ankle: {kp: 6.682104815833047, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.583467662499286, kd: 1.0877563040780422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.07856094207170272, dphi_b: -0.12159081563381208, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09062840520622331, bias: -0.21652805337002767}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.0801778761222701, phi_k_st: 0.017234456533168817, phi_k_sw: -0.07210662292652792, phi_a_st: 0.013296585933702205, dphi_il: -0.27740163448706606, bias: 0.7221033293141169}
      stance_knee: {phi_k_st: -0.11539223056185488, dphi_k_st: 0.017799635841005097, bias: 0.11643020403830233}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.06836277751149358, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.06406711375402657, phi_a_st: 0.15391174350061698, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.02804199641023863, dphi_il: 0.06516600502329147, dphi_k_st: -0.18592485121342459, dphi_a_st: -0.002847068178355168, dphi_a_sw: 0.04187683831461704, bias: -0.4026697917058784}
      swing_ankle: {phi_a_sw: -0.05158981608796717, dphi_a_sw: 0.05284875269699645, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.06797878724001534, dphi_a_st: 0.08951643847554341, phi_roll: -0.02489698864505189, phi_yaw: -0.0886293391651904, phi_add: 0.04828380424143457, dphi_roll: 0.2693565608823359, dphi_yaw: 0.06826211602406924, dphi_add: 0.06297063092701069, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199545173727037, inter_leg: 1.1106996338735402, stance_knee: 0.9779116444064598, swing_knee: 1.0465379709538474, stance_ankle: 0.9922440242448013, swing_ankle: 0.9849158966959758, hip_adduction: 1.0732292070012504}
    pd_gains:
      upper_body: {kp: 36.85304548104392, kd: 1.0889921331767725}
      inter_leg: {kp: 28.0776881250146, kd: 0.25329343108227254}
      stance_knee: {kp: 39.643818461088166, kd: 1.2922741092387586}
      swing_knee: {kp: 2.681974731041311, kd: 0.06788036054116127}
      stance_ankle: {kp: 34.41775013714768, kd: 0.4655556427215901}
      swing_ankle: {kp: 6.700799156336474, kd: 0.4207621336922302}
      hip_adduction: {kp: 15.568997330507218, kd: 1.1065653293663413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13300494195439366, phi_a_st: 0.0871228578183968, dphi_b: -0.13618184426988691, dphi_k_st: 0.06862395673757846, dphi_k_sw: 0.09790640243595751, dphi_a_st: -0.06960950543054496, bias: -0.22138644483082054}
      inter_leg: {phi_t_st: 0.14630797213764757, phi_il: 0.06481019638936225, phi_k_st: 0.012216718794761224, phi_k_sw: -0.06482910632930315, phi_a_st: -0.009232921688723127, dphi_il: -0.24621935189873556, bias: 0.7146497086340355}
      stance_knee: {phi_k_st: -0.11636927735960137, dphi_k_st: 0.06668422156902937, bias: 0.11059173328250269}
      swing_knee: {phi_k_sw: 0.08578808348256783, dphi_k_sw: -0.07713800760739982, bias: -0.09116479790262011}
      stance_ankle: {phi_b: -0.026293854604888554, phi_k_st: -0.04904394198574156, phi_a_st: 0.14219325152540777, phi_a_sw: 0.13369020872183335, dphi_t_st: 0.05494718449533883, dphi_il: 0.08554172052442427, dphi_k_st: -0.15001686681345097, dphi_a_st: -0.02551672511929267, dphi_a_sw: 0.042070254505486, bias: -0.4138409735899465}
      swing_ankle: {phi_a_sw: -0.09125882684583903, dphi_a_sw: 0.06057522192243652, bias: -0.02000331832336079}
      hip_adduction: {phi_a_st: 0.07540976669202006, dphi_a_st: 0.04353548924740128, phi_roll: -0.006796032311062321, phi_yaw: -0.09374230109089597, phi_add: 0.09969850859106488, dphi_roll: 0.3027931341831704, dphi_yaw: 0.061451902589438515, dphi_add: 0.025436018580959893, bias: 0.1557850012440121}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9266559194660665, inter_leg: 1.1490974978561526, stance_knee: 0.9864731174947244, swing_knee: 1.0398374634330136, stance_ankle: 1.0250675379418617, swing_ankle: 0.968635712850743, hip_adduction: 1.0130613190805535}
    pd_gains:
      upper_body: {kp: 36.816477158747446, kd: 1.0969784787321146}
      inter_leg: {kp: 28.07408518925746, kd: 0.26034169848542527}
      stance_knee: {kp: 39.60272437717637, kd: 1.2724875834353826}
      swing_knee: {kp: 2.69408824529372, kd: 0.086844809835743}
      stance_ankle: {kp: 34.445664591686125, kd: 0.4325572244419746}
      swing_ankle: {kp: 6.681453502445738, kd: 0.41020074156364683}
      hip_adduction: {kp: 15.573028189179027, kd: 1.101756373353096}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1224265261054909, phi_a_st: 0.11167319853285004, dphi_b: -0.10818116229165756, dphi_k_st: 0.0548562220784622, dphi_k_sw: 0.07175380779668729, dphi_a_st: -0.07330487907842927, bias: -0.2183741024391936}
      inter_leg: {phi_t_st: 0.19318677139102558, phi_il: 0.06756187438564663, phi_k_st: 0.032219682076551924, phi_k_sw: -0.07894448752753826, phi_a_st: 0.0010091310427606656, dphi_il: -0.22645876945970264, bias: 0.7153148007973839}
      stance_knee: {phi_k_st: -0.13380558950763743, dphi_k_st: 0.04028551014705774, bias: 0.11146735971186361}
      swing_knee: {phi_k_sw: 0.08839225057605692, dphi_k_sw: -0.07972644938124208, bias: -0.12122073572829972}
      stance_ankle: {phi_b: -0.005136969093397203, phi_k_st: -0.05799309193973528, phi_a_st: 0.16637895589762616, phi_a_sw: 0.1378580812483071, dphi_t_st: 0.021992473571385306, dphi_il: 0.06685445641935311, dphi_k_st: -0.16529381714347147, dphi_a_st: 0.003943723921444988, dphi_a_sw: 0.06704417291246473, bias: -0.39952941044705303}
      swing_ankle: {phi_a_sw: -0.037342800305360295, dphi_a_sw: 0.06768647685509478, bias: -0.003554402276900477}
      hip_adduction: {phi_a_st: 0.06621408964793847, dphi_a_st: 0.12151942383527595, phi_roll: -0.037068751321853166, phi_yaw: -0.09510011803743197, phi_add: 0.1063281872155251, dphi_roll: 0.2620520250586897, dphi_yaw: 0.03960749059105694, dphi_add: 0.030925121832720722, bias: 0.15727163929850996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9655558453677395, inter_leg: 1.1516935302414166, stance_knee: 0.9818147882446939, swing_knee: 1.0675609535880342, stance_ankle: 0.9984395292716541, swing_ankle: 0.9924284877889302, hip_adduction: 1.015104073929388}
    pd_gains:
      upper_body: {kp: 36.84814805015636, kd: 1.0930165678786556}
      inter_leg: {kp: 28.072987678029904, kd: 0.2552902645754792}
      stance_knee: {kp: 39.65593258915327, kd: 1.2705889916381476}
      swing_knee: {kp: 2.68897912302674, kd: 0.07453497313148584}
      stance_ankle: {kp: 34.43826910651059, kd: 0.46082330207600725}
      swing_ankle: {kp: 6.684243937684062, kd: 0.4399293357432676}
      hip_adduction: {kp: 15.565529922602357, kd: 1.090871690403086}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10457046984321469, phi_a_st: 0.09259746776681158, dphi_b: -0.12752101692293738, dphi_k_st: 0.0780180183316132, dphi_k_sw: 0.11114222228525272, dphi_a_st: -0.07370230423720799, bias: -0.23404844638876984}
      inter_leg: {phi_t_st: 0.14676200623179797, phi_il: 0.04420455974979511, phi_k_st: 0.027775959427464463, phi_k_sw: -0.0675875652952788, phi_a_st: -0.0038077253233388783, dphi_il: -0.25429693559332733, bias: 0.7178401175828547}
      stance_knee: {phi_k_st: -0.10809551904496596, dphi_k_st: 0.013297980453895148, bias: 0.11686999293392479}
      swing_knee: {phi_k_sw: 0.0894900134539435, dphi_k_sw: -0.02627997550933149, bias: -0.10582188764683446}
      stance_ankle: {phi_b: -0.03794094394068144, phi_k_st: -0.04057542267214856, phi_a_st: 0.1564105621038463, phi_a_sw: 0.121667668992199, dphi_t_st: 0.04129682179085952, dphi_il: 0.07721850965138077, dphi_k_st: -0.1870400217878791, dphi_a_st: 0.004970706066053793, dphi_a_sw: 0.05059399819146818, bias: -0.41545487672955456}
      swing_ankle: {phi_a_sw: -0.09753134328107396, dphi_a_sw: 0.044310056468342914, bias: -0.012282027254680758}
      hip_adduction: {phi_a_st: 0.03602334923620455, dphi_a_st: 0.1103732569882837, phi_roll: -0.0288045220573228, phi_yaw: -0.09083055195781596, phi_add: 0.10300720909141842, dphi_roll: 0.3081978921277487, dphi_yaw: 0.07539238264884937, dphi_add: 0.016159507464436236, bias: 0.16449298827527972}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189055679001727, inter_leg: 1.1574576642701708, stance_knee: 0.9834794569265117, swing_knee: 1.0758519584667596, stance_ankle: 0.991676970178989, swing_ankle: 0.9735298829513316, hip_adduction: 1.0032732408780376}
    pd_gains:
      upper_body: {kp: 36.835835159807665, kd: 1.0857668716984805}
      inter_leg: {kp: 28.082632747577293, kd: 0.28750064341422704}
      stance_knee: {kp: 39.61985458665993, kd: 1.2470027652027367}
      swing_knee: {kp: 2.7056810487153666, kd: 0.0838663467009756}
      stance_ankle: {kp: 34.42526498155701, kd: 0.42621087507955974}
      swing_ankle: {kp: 6.706888568083956, kd: 0.41027544187059184}
      hip_adduction: {kp: 15.567725543396001, kd: 1.0639219365830248}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1416049529400936, phi_a_st: 0.09531562138218376, dphi_b: -0.15035165874271408, dphi_k_st: 0.077396819894193, dphi_k_sw: 0.07995403677700946, dphi_a_st: -0.0612112148628236, bias: -0.2386986528871187}
      inter_leg: {phi_t_st: 0.18031813858089188, phi_il: 0.07075211680518252, phi_k_st: 0.01186422316378262, phi_k_sw: -0.06740418563426887, phi_a_st: 0.025543626991779814, dphi_il: -0.2423404184374762, bias: 0.7207998256730473}
      stance_knee: {phi_k_st: -0.131743439786104, dphi_k_st: 0.03283270796997753, bias: 0.1022491028108789}
      swing_knee: {phi_k_sw: 0.06793319303686603, dphi_k_sw: -0.053086784576069634, bias: -0.09825558412157072}
      stance_ankle: {phi_b: -0.03130479596094725, phi_k_st: -0.06040091783799099, phi_a_st: 0.17617307144433356, phi_a_sw: 0.13441012675377534, dphi_t_st: 0.04427267624621367, dphi_il: 0.06519160163431661, dphi_k_st: -0.18426402289314078, dphi_a_st: -0.009637311661362141, dphi_a_sw: 0.0292149579769587, bias: -0.40157154121044136}
      swing_ankle: {phi_a_sw: -0.053170510211051826, dphi_a_sw: 0.03979399379118287, bias: -0.01859252884158804}
      hip_adduction: {phi_a_st: 0.060442194753262034, dphi_a_st: 0.06602995001002802, phi_roll: -0.027393327892003664, phi_yaw: -0.09058495862993554, phi_add: 0.09892167941754057, dphi_roll: 0.25875213902682515, dphi_yaw: 0.05783667606585016, dphi_add: 0.049942940176008616, bias: 0.1820665315989032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928083739850833, inter_leg: 1.1328257557077575, stance_knee: 0.9949654787191131, swing_knee: 1.0430019021821018, stance_ankle: 0.9975553551149786, swing_ankle: 0.9808124480906154, hip_adduction: 0.9902001553482336}
    pd_gains:
      upper_body: {kp: 36.82388572388424, kd: 1.104794464972153}
      inter_leg: {kp: 28.075830962885238, kd: 0.25769702364806996}
      stance_knee: {kp: 39.61339481701246, kd: 1.2739507524781861}
      swing_knee: {kp: 2.7157181584795986, kd: 0.08171892149279321}
      stance_ankle: {kp: 34.38940341489948, kd: 0.43819560890255566}
      swing_ankle: {kp: 6.690725121005517, kd: 0.4560512255895515}
      hip_adduction: {kp: 15.578719226606408, kd: 1.0960196179780053}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14289062312998496, phi_a_st: 0.09049783310728503, dphi_b: -0.13754010847479953, dphi_k_st: 0.07364859530410194, dphi_k_sw: 0.10715676341200382, dphi_a_st: -0.08040234851855087, bias: -0.23537731758286362}
      inter_leg: {phi_t_st: 0.16013017964809168, phi_il: 0.05235782960836776, phi_k_st: 0.004864835650305408, phi_k_sw: -0.06710333795276421, phi_a_st: 0.013368847771879895, dphi_il: -0.24562887046616017, bias: 0.7323608643921664}
      stance_knee: {phi_k_st: -0.12355121716749229, dphi_k_st: 0.017557139537798958, bias: 0.12438500589880831}
      swing_knee: {phi_k_sw: 0.07555866832081867, dphi_k_sw: -0.009487624448890392, bias: -0.08661797757243309}
      stance_ankle: {phi_b: -0.034649358884661745, phi_k_st: -0.05367500313814456, phi_a_st: 0.17306334129876716, phi_a_sw: 0.1250778242571687, dphi_t_st: 0.04179267183271017, dphi_il: 0.059754161255474336, dphi_k_st: -0.1652586731841782, dphi_a_st: 0.011711206494322312, dphi_a_sw: 0.053553872489982536, bias: -0.40841358153127244}
      swing_ankle: {phi_a_sw: -0.0582568048029354, dphi_a_sw: 0.04902246234261159, bias: -0.03964724753320404}
      hip_adduction: {phi_a_st: 0.07057558115437561, dphi_a_st: 0.05920138733059506, phi_roll: -0.028818523651030048, phi_yaw: -0.07190589238602563, phi_add: 0.09923771561739404, dphi_roll: 0.26513274581289636, dphi_yaw: 0.061891951473244146, dphi_add: 0.024064882471045136, bias: 0.15960673147834412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.91733584396955, inter_leg: 1.1149037501091923, stance_knee: 0.9796723516478795, swing_knee: 1.050360171661823, stance_ankle: 0.9708593855405713, swing_ankle: 0.9911192644120728, hip_adduction: 0.9961923200488345}
    pd_gains:
      upper_body: {kp: 36.813260860228645, kd: 1.0801832123063102}
      inter_leg: {kp: 28.10111920015611, kd: 0.2927877381690113}
      stance_knee: {kp: 39.644828373551945, kd: 1.2684175032950855}
      swing_knee: {kp: 2.6850930115300145, kd: 0.06904503227875125}
      stance_ankle: {kp: 34.43584006444869, kd: 0.4628610111239006}
      swing_ankle: {kp: 6.713873180481889, kd: 0.4266550028988289}
      hip_adduction: {kp: 15.598263667838586, kd: 1.0644887770866263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12349334573953331, phi_a_st: 0.08397434835994855, dphi_b: -0.11854383449472727, dphi_k_st: 0.052115825936473244, dphi_k_sw: 0.10519146239235508, dphi_a_st: -0.07730270598293601, bias: -0.21966809556716124}
      inter_leg: {phi_t_st: 0.13710439292720336, phi_il: 0.07461036388243625, phi_k_st: 0.03281331481876769, phi_k_sw: -0.049395113190805855, phi_a_st: 0.0016872536038632208, dphi_il: -0.2421427707979787, bias: 0.7179599370729629}
      stance_knee: {phi_k_st: -0.11372097154414268, dphi_k_st: 0.06949896106812445, bias: 0.11737392082825142}
      swing_knee: {phi_k_sw: 0.08400579621911113, dphi_k_sw: -0.07308335881312432, bias: -0.09518274869529005}
      stance_ankle: {phi_b: 0.004993614825206483, phi_k_st: -0.066957488368947, phi_a_st: 0.15032711817734698, phi_a_sw: 0.14116560602459388, dphi_t_st: 0.05084789813442606, dphi_il: 0.07508352873168982, dphi_k_st: -0.16967729772603332, dphi_a_st: -0.005924650025859337, dphi_a_sw: 0.012890026503278808, bias: -0.3993932397237502}
      swing_ankle: {phi_a_sw: -0.044917870911621006, dphi_a_sw: 0.03713710855628664, bias: -0.01438807109768165}
      hip_adduction: {phi_a_st: 0.06792381183330609, dphi_a_st: 0.056182739494163324, phi_roll: -0.022875904491037435, phi_yaw: -0.08348923225747308, phi_add: 0.09133364338049406, dphi_roll: 0.30760918993754705, dphi_yaw: 0.035124124068947535, dphi_add: 0.019475811322136178, bias: 0.17897426794934604}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9513111244101893, inter_leg: 1.1466438943766795, stance_knee: 0.9752073116025403, swing_knee: 1.0524558039960141, stance_ankle: 0.9627193356111579, swing_ankle: 0.9847441338371118, hip_adduction: 1.0014365741565883}
    pd_gains:
      upper_body: {kp: 36.83793931749417, kd: 1.0498453326494743}
      inter_leg: {kp: 28.072488172285173, kd: 0.2666350590255684}
      stance_knee: {kp: 39.6406560933344, kd: 1.2723231111237738}
      swing_knee: {kp: 2.6991067819219254, kd: 0.0964863603552218}
      stance_ankle: {kp: 34.448822208226, kd: 0.46371425460132143}
      swing_ankle: {kp: 6.684145405110234, kd: 0.44648208196222555}
      hip_adduction: {kp: 15.60057037164686, kd: 1.1053424296453886}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1506909518535295, phi_a_st: 0.08650805162933159, dphi_b: -0.13619254984009366, dphi_k_st: 0.07357553631542553, dphi_k_sw: 0.10009488569877258, dphi_a_st: -0.08293970854624448, bias: -0.234951209639499}
      inter_leg: {phi_t_st: 0.14815037365360098, phi_il: 0.06392301238897741, phi_k_st: 0.027855881119593827, phi_k_sw: -0.0809062799088009, phi_a_st: 0.03136556235843906, dphi_il: -0.254014225895521, bias: 0.7230562020230494}
      stance_knee: {phi_k_st: -0.13240977654937358, dphi_k_st: 0.039878547170505464, bias: 0.1318109263586581}
      swing_knee: {phi_k_sw: 0.10266529041802089, dphi_k_sw: -0.08161476751417523, bias: -0.08250513777534012}
      stance_ankle: {phi_b: -0.03533266625914141, phi_k_st: -0.04779493021875918, phi_a_st: 0.16720283425741594, phi_a_sw: 0.1300520528925243, dphi_t_st: 0.03113956136344885, dphi_il: 0.04397648238202389, dphi_k_st: -0.17152583081407996, dphi_a_st: -0.003215479161603919, dphi_a_sw: 0.058345711944081266, bias: -0.4113239840829659}
      swing_ankle: {phi_a_sw: -0.09915174548580694, dphi_a_sw: 0.05274893605888385, bias: -0.02601813067391738}
      hip_adduction: {phi_a_st: 0.06460827419229181, dphi_a_st: 0.13223217881590843, phi_roll: 0.01512335791286693, phi_yaw: -0.09649445566317437, phi_add: 0.09952950172339449, dphi_roll: 0.30727726199818417, dphi_yaw: 0.06150007417242952, dphi_add: 0.033873568110183515, bias: 0.17431339871967677}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256906674206583, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.049334566493817, stance_ankle: 0.9793591389659475, swing_ankle: 0.9737994371584461, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.098760813764183}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.63062092779961, kd: 1.2677421926506665}
      swing_knee: {kp: 2.688072984540309, kd: 0.060743510927675354}
      stance_ankle: {kp: 34.431321326244834, kd: 0.44315772097796025}
      swing_ankle: {kp: 6.682009717153219, kd: 0.42647662469654335}
      hip_adduction: {kp: 15.558152486553974, kd: 1.109660143362693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.07162821077319154, dphi_b: -0.10718729820024392, dphi_k_st: 0.04286924718707261, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.07119343199208955, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.14000099292825377, phi_il: 0.0656579959164232, phi_k_st: 0.023605293846186568, phi_k_sw: -0.06358278928047216, phi_a_st: 0.012596736342406082, dphi_il: -0.23560135649066735, bias: 0.7219891994279747}
      stance_knee: {phi_k_st: -0.13063092043343702, dphi_k_st: 0.002261199973334168, bias: 0.12858828099070355}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08342234885447869, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.031096180838755448, phi_k_st: -0.06766152733051928, phi_a_st: 0.169485183940158, phi_a_sw: 0.13576419125505748, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.16557685893052002, dphi_a_st: 0.0005976650124524109, dphi_a_sw: 0.061453815958237866, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.04012235743282861, bias: -0.014894660258359164}
      hip_adduction: {phi_a_st: 0.06745991846906613, dphi_a_st: 0.12261291802750995, phi_roll: -0.032270489592201926, phi_yaw: -0.0937993673235832, phi_add: 0.10520195254551573, dphi_roll: 0.29850381666711484, dphi_yaw: 0.050453559891114046, dphi_add: 0.043530080605622724, bias: 0.17032831239685756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8994954276236462, inter_leg: 1.1166836491022654, stance_knee: 0.9694644975851553, swing_knee: 1.0619464095987619, stance_ankle: 0.9991724934286912, swing_ankle: 0.9841581394691744, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.843382716469954, kd: 1.0807842848082412}
      inter_leg: {kp: 28.074131646324794, kd: 0.2525152510976166}
      stance_knee: {kp: 39.65444270851342, kd: 1.261925692866882}
      swing_knee: {kp: 2.6823967200415884, kd: 0.07096442810456441}
      stance_ankle: {kp: 34.45235159161656, kd: 0.46644011635261856}
      swing_ankle: {kp: 6.690344229094102, kd: 0.4446927708144312}
      hip_adduction: {kp: 15.581377098848371, kd: 1.0806509488423994}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11594994213124601, phi_a_st: 0.08503434458842193, dphi_b: -0.12926539496344522, dphi_k_st: 0.08073509998694045, dphi_k_sw: 0.103504017236975, dphi_a_st: -0.06704485772589958, bias: -0.21952303099068257}
      inter_leg: {phi_t_st: 0.14266420729407336, phi_il: 0.04285986278375223, phi_k_st: 0.02101945195915597, phi_k_sw: -0.05414255959577728, phi_a_st: -0.011500990444189067, dphi_il: -0.2806306807081803, bias: 0.717629607761598}
      stance_knee: {phi_k_st: -0.1354445322378409, dphi_k_st: 0.0013089296121631868, bias: 0.11692777680075907}
      swing_knee: {phi_k_sw: 0.08926375722547683, dphi_k_sw: -0.035218848857420285, bias: -0.1043855316024997}
      stance_ankle: {phi_b: -0.035947783043745914, phi_k_st: -0.04393997421007369, phi_a_st: 0.1588463297241697, phi_a_sw: 0.12413002231950693, dphi_t_st: 0.067093836215429, dphi_il: 0.06974775298004587, dphi_k_st: -0.16686737381446293, dphi_a_st: 0.00740522617384944, dphi_a_sw: 0.05789941917703741, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.10437477266759287, dphi_a_sw: 0.04920419612700826, bias: -0.02036912020379507}
      hip_adduction: {phi_a_st: 0.022328317871764203, dphi_a_st: 0.11001214513323135, phi_roll: -0.0036518857895613743, phi_yaw: -0.08686213849541789, phi_add: 0.0975956808359515, dphi_roll: 0.26293269719570955, dphi_yaw: 0.05226162149105177, dphi_add: 0.013283692097315048, bias: 0.1542188604994571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619589269147973, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.0560430524890059, stance_ankle: 0.9664312804411916, swing_ankle: 0.9710794308373191, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.85689910188135, kd: 1.0489763465935624}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.64733677597884, kd: 1.2677421926506665}
      swing_knee: {kp: 2.684537995488701, kd: 0.08298588831672077}
      stance_ankle: {kp: 34.39296258741222, kd: 0.4226159140013736}
      swing_ankle: {kp: 6.706155141827395, kd: 0.44762629230440604}
      hip_adduction: {kp: 15.583947863131762, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1540601338888071, phi_a_st: 0.08679029945976803, dphi_b: -0.1469115284340876, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.12614044637544605, bias: -0.2214977231966345}
      inter_leg: {phi_t_st: 0.1520267273737156, phi_il: 0.06638575976490825, phi_k_st: 0.03377556626167078, phi_k_sw: -0.07529289094289905, phi_a_st: 0.02699082038645194, dphi_il: -0.2489214268124876, bias: 0.7162565322219516}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.02431833360313355, bias: 0.1035169373725173}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08822626598622746, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.03643166985459194, phi_k_st: -0.05735869268022421, phi_a_st: 0.1954105469570285, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.029306582001689074, dphi_il: 0.05152198004239131, dphi_k_st: -0.1697464286253, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.057326594470705455, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.04498299906926414, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.06574146214830803, dphi_a_st: 0.04818630022983314, phi_roll: 0.006929875457428418, phi_yaw: -0.09121516412689065, phi_add: 0.10937005260600606, dphi_roll: 0.30748449484975504, dphi_yaw: 0.08188006436695486, dphi_add: 0.06684901516432568, bias: 0.16868497338165186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9731703189608789, inter_leg: 1.1146402635015302, stance_knee: 0.9738265910232858, swing_knee: 1.0606684070944463, stance_ankle: 1.001973071255378, swing_ankle: 0.9802040633869251, hip_adduction: 1.00182558462908}
    pd_gains:
      upper_body: {kp: 36.82267010154195, kd: 1.0735091839210447}
      inter_leg: {kp: 28.069777205105076, kd: 0.2549479095171981}
      stance_knee: {kp: 39.642834918267674, kd: 1.2706146331235066}
      swing_knee: {kp: 2.6946481467771926, kd: 0.09114450287515104}
      stance_ankle: {kp: 34.44370535949107, kd: 0.48025727544471347}
      swing_ankle: {kp: 6.675738875917596, kd: 0.45680291902291315}
      hip_adduction: {kp: 15.60269663978129, kd: 1.0644409850428354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10832411143852046, phi_a_st: 0.07584843907261404, dphi_b: -0.12012632782576398, dphi_k_st: 0.08221158318222385, dphi_k_sw: 0.0665587730190198, dphi_a_st: -0.08320315252984803, bias: -0.2566265564066717}
      inter_leg: {phi_t_st: 0.16346451827276212, phi_il: 0.05749048871770137, phi_k_st: 0.017101797732793772, phi_k_sw: -0.06626977754484926, phi_a_st: 0.0052839328418727745, dphi_il: -0.25173843149093267, bias: 0.7132206307386261}
      stance_knee: {phi_k_st: -0.11783495708281319, dphi_k_st: 0.05993843971674908, bias: 0.12157003223698928}
      swing_knee: {phi_k_sw: 0.08800411089940852, dphi_k_sw: -0.07655139833701424, bias: -0.09043976667438282}
      stance_ankle: {phi_b: -0.028989954445111606, phi_k_st: -0.05400555399992863, phi_a_st: 0.16537773480148965, phi_a_sw: 0.13220647863381751, dphi_t_st: 0.04259604868650253, dphi_il: 0.06833736378877951, dphi_k_st: -0.1701610123035273, dphi_a_st: 0.005070952889700872, dphi_a_sw: 0.05866045463549293, bias: -0.40873171049985085}
      swing_ankle: {phi_a_sw: -0.08923654395959701, dphi_a_sw: 0.059940092128111175, bias: -0.021027808793321993}
      hip_adduction: {phi_a_st: 0.04669037589416711, dphi_a_st: 0.028235702539279713, phi_roll: -0.017563861318806356, phi_yaw: -0.09225097306784388, phi_add: 0.10433916391721203, dphi_roll: 0.304020477368064, dphi_yaw: 0.04184183530947847, dphi_add: 0.037681801487344506, bias: 0.1698045052894122}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9194263023009189, inter_leg: 1.1221753142646687, stance_knee: 0.9803277245512843, swing_knee: 1.039016074812226, stance_ankle: 0.9650876486882146, swing_ankle: 0.9766714505433638, hip_adduction: 1.0002432822782916}
    pd_gains:
      upper_body: {kp: 36.81081106121195, kd: 1.0783675347940782}
      inter_leg: {kp: 28.07403924973555, kd: 0.25391393821476893}
      stance_knee: {kp: 39.6533119330424, kd: 1.2838365354367502}
      swing_knee: {kp: 2.679941204247254, kd: 0.07791971012269253}
      stance_ankle: {kp: 34.431932753148, kd: 0.45313818905579706}
      swing_ankle: {kp: 6.697237084126909, kd: 0.42372767011154294}
      hip_adduction: {kp: 15.604980835791396, kd: 1.0652490723888721}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338984273944854, phi_a_st: 0.06630132092665912, dphi_b: -0.11994267411528653, dphi_k_st: 0.04581525574805409, dphi_k_sw: 0.08326378656526283, dphi_a_st: -0.10261405702218217, bias: -0.22273038176255003}
      inter_leg: {phi_t_st: 0.1291034526288021, phi_il: 0.06310083744761809, phi_k_st: 0.023829200684438414, phi_k_sw: -0.07410435315764452, phi_a_st: 0.0074101654219528995, dphi_il: -0.23860399424391449, bias: 0.7057408925263989}
      stance_knee: {phi_k_st: -0.12783405102882003, dphi_k_st: 0.06945461108009707, bias: 0.13306705781327213}
      swing_knee: {phi_k_sw: 0.08275080607379949, dphi_k_sw: -0.08125098777384733, bias: -0.09565179132131982}
      stance_ankle: {phi_b: -0.04238452707581471, phi_k_st: -0.05819000801417418, phi_a_st: 0.15315991219273625, phi_a_sw: 0.13015404529637836, dphi_t_st: 0.053458405936255164, dphi_il: 0.05305678516520782, dphi_k_st: -0.15767579890348357, dphi_a_st: 0.011222163149648912, dphi_a_sw: 0.04359175188435893, bias: -0.4100210878868454}
      swing_ankle: {phi_a_sw: -0.08586630270319799, dphi_a_sw: 0.05676012401603701, bias: -0.03181580654525273}
      hip_adduction: {phi_a_st: 0.07686301731551785, dphi_a_st: 0.05647968433291395, phi_roll: 0.0023502586613461007, phi_yaw: -0.08699157151741552, phi_add: 0.08154834959477603, dphi_roll: 0.30759397835191055, dphi_yaw: 0.06775484839138392, dphi_add: 0.03458277462816449, bias: 0.16065653778304}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.948595166122453, inter_leg: 1.1337236678159783, stance_knee: 0.978466632148446, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9799780512962916, hip_adduction: 1.020639516452686}
    pd_gains:
      upper_body: {kp: 36.84106160305473, kd: 1.0489763465935624}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.64209289887942, kd: 1.2827997910436382}
      swing_knee: {kp: 2.7091796898334852, kd: 0.05359468200408613}
      stance_ankle: {kp: 34.44610717028331, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.682009717153219, kd: 0.4150460639827241}
      hip_adduction: {kp: 15.620107310016499, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14002599963119136, phi_a_st: 0.08679029945976803, dphi_b: -0.15762379176076902, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.0866817961048585, bias: -0.2309443266168109}
      inter_leg: {phi_t_st: 0.15413672178671625, phi_il: 0.053043672713408645, phi_k_st: 0.03377556626167078, phi_k_sw: -0.0773882332724935, phi_a_st: 0.025550441964897818, dphi_il: -0.2502585490308702, bias: 0.7262535593597981}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.04209556336572573, bias: 0.12930486138757033}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08822626598622746, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.03643166985459194, phi_k_st: -0.05735869268022421, phi_a_st: 0.17358487098020806, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.029306582001689074, dphi_il: 0.06332144520640551, dphi_k_st: -0.1697464286253, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.043850211501241444, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.10933872058913056, dphi_a_sw: 0.050384563136699284, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.12261291802750995, phi_roll: -0.013285805043406297, phi_yaw: -0.09121516412689065, phi_add: 0.04921152432930201, dphi_roll: 0.28725902996540004, dphi_yaw: 0.06154544508233182, dphi_add: 0.034976131353601114, bias: 0.16868497338165186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612525827765447, inter_leg: 1.1373131617653063, stance_knee: 1.032600553830613, swing_knee: 1.0468318720856025, stance_ankle: 0.9739741018239527, swing_ankle: 0.9668980238549122, hip_adduction: 1.0664111824195206}
    pd_gains:
      upper_body: {kp: 36.855474243405865, kd: 1.0794527388714197}
      inter_leg: {kp: 28.09523519893966, kd: 0.26666310466157633}
      stance_knee: {kp: 39.659565438209945, kd: 1.2765359427228635}
      swing_knee: {kp: 2.6904541961127078, kd: 0.08746153670681796}
      stance_ankle: {kp: 34.406637573116136, kd: 0.422983818155214}
      swing_ankle: {kp: 6.706552751614196, kd: 0.44390540266475065}
      hip_adduction: {kp: 15.574359509643292, kd: 1.0464219658398057}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15330889772841014, phi_a_st: 0.08877994710194437, dphi_b: -0.15562934742598997, dphi_k_st: 0.10157102790906969, dphi_k_sw: 0.10844145749976178, dphi_a_st: -0.11910564771487123, bias: -0.22438086826497258}
      inter_leg: {phi_t_st: 0.15551680122366224, phi_il: 0.05495471083561595, phi_k_st: 0.0026064264299240428, phi_k_sw: -0.05702295696929711, phi_a_st: 0.02008166599179951, dphi_il: -0.2570377607083232, bias: 0.7498951962781892}
      stance_knee: {phi_k_st: -0.13570226153410064, dphi_k_st: 0.020525256146291946, bias: 0.10680490008947698}
      swing_knee: {phi_k_sw: 0.07937705230769436, dphi_k_sw: -0.03765609726257502, bias: -0.1000257073091148}
      stance_ankle: {phi_b: -0.04190621222230698, phi_k_st: -0.058109135350207876, phi_a_st: 0.19416439568076233, phi_a_sw: 0.1511534225240918, dphi_t_st: 0.0412737549957998, dphi_il: 0.07102462804491162, dphi_k_st: -0.146947513588397, dphi_a_st: -0.02589402197972606, dphi_a_sw: 0.029022569149233957, bias: -0.4070089881798174}
      swing_ankle: {phi_a_sw: -0.04786927413213379, dphi_a_sw: 0.045269065702641574, bias: -0.022660163044051693}
      hip_adduction: {phi_a_st: 0.026049810711498873, dphi_a_st: 0.056414474798089906, phi_roll: -0.01735723212472725, phi_yaw: -0.09774063255666608, phi_add: 0.10821218619467404, dphi_roll: 0.2679031720890283, dphi_yaw: 0.08005715717101052, dphi_add: 0.0767972839718903, bias: 0.18712876577635726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9671833365222455, inter_leg: 1.1383355075472386, stance_knee: 1.001628622500424, swing_knee: 1.0603236029474403, stance_ankle: 1.0215542524873564, swing_ankle: 0.984448930304566, hip_adduction: 1.0282164319571885}
    pd_gains:
      upper_body: {kp: 36.845366956198056, kd: 1.0227226253784103}
      inter_leg: {kp: 28.024141087083542, kd: 0.24752768266626407}
      stance_knee: {kp: 39.611201943426686, kd: 1.2403011265993227}
      swing_knee: {kp: 2.6980487192536518, kd: 0.050529953955440035}
      stance_ankle: {kp: 34.44526003754491, kd: 0.4701093533956849}
      swing_ankle: {kp: 6.68102611086509, kd: 0.41754899696576603}
      hip_adduction: {kp: 15.615910961728003, kd: 1.08314191958978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15345536990731745, phi_a_st: 0.09256678815890387, dphi_b: -0.16266439258435736, dphi_k_st: 0.08916556737328013, dphi_k_sw: 0.0943408223190429, dphi_a_st: -0.07708030618923965, bias: -0.21696087579263032}
      inter_leg: {phi_t_st: 0.1562357646465162, phi_il: 0.05238219991391084, phi_k_st: 0.0030772290401916806, phi_k_sw: -0.043132455916677935, phi_a_st: 0.021682787476904313, dphi_il: -0.2525272472876132, bias: 0.7204382262613425}
      stance_knee: {phi_k_st: -0.11933607976272358, dphi_k_st: 0.057834308229689935, bias: 0.10192882593876816}
      swing_knee: {phi_k_sw: 0.072553065508573, dphi_k_sw: -0.0034471334713639017, bias: -0.10034792007294903}
      stance_ankle: {phi_b: -0.02110397773161981, phi_k_st: -0.044801351156673254, phi_a_st: 0.16977828570224265, phi_a_sw: 0.11536427180773691, dphi_t_st: 0.03277410306006502, dphi_il: 0.057984115758480344, dphi_k_st: -0.14619525118060572, dphi_a_st: 0.00045906609991882815, dphi_a_sw: 0.0369118179161158, bias: -0.4026519223830342}
      swing_ankle: {phi_a_sw: -0.07222529926511116, dphi_a_sw: 0.051518204518765494, bias: -0.034317707989507173}
      hip_adduction: {phi_a_st: 0.05491653566686307, dphi_a_st: 0.05431420734195455, phi_roll: -0.009555102653351126, phi_yaw: -0.07691258500647064, phi_add: 0.04914206783053607, dphi_roll: 0.2666203823932605, dphi_yaw: 0.08243908646783168, dphi_add: 0.06343200423761887, bias: 0.16780002590929197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9221894356792858, inter_leg: 1.1390132616470352, stance_knee: 0.9868821533970671, swing_knee: 1.076611242887132, stance_ankle: 0.9826647466251422, swing_ankle: 0.9694951162883765, hip_adduction: 0.9945051776494761}
    pd_gains:
      upper_body: {kp: 36.841872916626755, kd: 1.0781063140250153}
      inter_leg: {kp: 28.07995781760361, kd: 0.2756391553392733}
      stance_knee: {kp: 39.625116997898324, kd: 1.2558478985845585}
      swing_knee: {kp: 2.697703058567861, kd: 0.07475825312393289}
      stance_ankle: {kp: 34.4142510945425, kd: 0.42207080789173235}
      swing_ankle: {kp: 6.66593714079889, kd: 0.45026399586312066}
      hip_adduction: {kp: 15.595485271662072, kd: 1.0824012280738289}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09454148358305658, phi_a_st: 0.09838316956672476, dphi_b: -0.11327827097239987, dphi_k_st: 0.07368168776110023, dphi_k_sw: 0.10733824845881738, dphi_a_st: -0.07165856892835609, bias: -0.24444758212372328}
      inter_leg: {phi_t_st: 0.186093691094368, phi_il: 0.08456330229143197, phi_k_st: 0.009510629721230778, phi_k_sw: -0.05258281966172306, phi_a_st: 0.010966108484472471, dphi_il: -0.250125943951292, bias: 0.7254630932016207}
      stance_knee: {phi_k_st: -0.1309143843699095, dphi_k_st: 0.07182615388954268, bias: 0.10603156040265577}
      swing_knee: {phi_k_sw: 0.06456766260476092, dphi_k_sw: -0.08274420799448363, bias: -0.0942188007521397}
      stance_ankle: {phi_b: -0.044098264044213895, phi_k_st: -0.08260811597606643, phi_a_st: 0.17679274118943494, phi_a_sw: 0.13794319632415342, dphi_t_st: 0.03422492882555738, dphi_il: 0.0409047224167965, dphi_k_st: -0.18606862863085918, dphi_a_st: 0.005092393375835427, dphi_a_sw: 0.047414656167627175, bias: -0.3976580711847903}
      swing_ankle: {phi_a_sw: -0.056636750876665254, dphi_a_sw: 0.045613224932915176, bias: -0.016703872680359545}
      hip_adduction: {phi_a_st: 0.027913314858149324, dphi_a_st: 0.06532360323150811, phi_roll: -0.04487694473767142, phi_yaw: -0.10107537138993627, phi_add: 0.049410984113866574, dphi_roll: 0.27448116462251826, dphi_yaw: 0.0662181253441278, dphi_add: 0.03398440762976542, bias: 0.17809561414779906}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.919830811048301, inter_leg: 1.1134905008982203, stance_knee: 0.9683404542524144, swing_knee: 1.0509049966921473, stance_ankle: 0.9645417165214503, swing_ankle: 0.9827227042488224, hip_adduction: 1.0149169266775326}
    pd_gains:
      upper_body: {kp: 36.84595961994064, kd: 1.0750408249607806}
      inter_leg: {kp: 28.095947196835052, kd: 0.29872079189414014}
      stance_knee: {kp: 39.6441311444189, kd: 1.2731398430383516}
      swing_knee: {kp: 2.684255111770161, kd: 0.06211176582014248}
      stance_ankle: {kp: 34.42666922287414, kd: 0.47467817183445493}
      swing_ankle: {kp: 6.7028697740669445, kd: 0.4182670587358574}
      hip_adduction: {kp: 15.600484542164363, kd: 1.0678490298697696}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12054174579767613, phi_a_st: 0.09398479380207855, dphi_b: -0.11889058066962054, dphi_k_st: 0.06645079763603816, dphi_k_sw: 0.06926382340075736, dphi_a_st: -0.09506087882561981, bias: -0.23954532263070394}
      inter_leg: {phi_t_st: 0.15077005017066222, phi_il: 0.06980879301863593, phi_k_st: 0.01806159312599295, phi_k_sw: -0.06917822002617863, phi_a_st: 0.010444464177236823, dphi_il: -0.24327910565120345, bias: 0.7182023145589679}
      stance_knee: {phi_k_st: -0.11655154578866947, dphi_k_st: 0.06296920133926356, bias: 0.114893498485394}
      swing_knee: {phi_k_sw: 0.09742980794255894, dphi_k_sw: -0.07912388856944533, bias: -0.08694666279598558}
      stance_ankle: {phi_b: -0.0342784989355369, phi_k_st: -0.06119158963248111, phi_a_st: 0.15112086738883945, phi_a_sw: 0.1334088048314797, dphi_t_st: 0.043433876870321075, dphi_il: 0.06953268198546976, dphi_k_st: -0.1558614107116846, dphi_a_st: -0.02019446258327144, dphi_a_sw: 0.02301043015917749, bias: -0.40971149245354677}
      swing_ankle: {phi_a_sw: -0.0881983892308523, dphi_a_sw: 0.05406929977718024, bias: -0.02211707865950699}
      hip_adduction: {phi_a_st: 0.0694891985643701, dphi_a_st: 0.05652827678663609, phi_roll: -0.008715043956501729, phi_yaw: -0.09197948950252405, phi_add: 0.08766070478180943, dphi_roll: 0.3025466337136669, dphi_yaw: 0.06432448306903094, dphi_add: 0.035508029432656955, bias: 0.18585296405069152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9179785120063297, inter_leg: 1.1384189345136024, stance_knee: 0.9784737746923567, swing_knee: 1.0463829273797423, stance_ankle: 1.0117273026719387, swing_ankle: 0.9618686556693397, hip_adduction: 0.9962900807353581}
    pd_gains:
      upper_body: {kp: 36.84146472586756, kd: 1.0799166584075959}
      inter_leg: {kp: 28.06192884858481, kd: 0.27271123483957876}
      stance_knee: {kp: 39.60558399292134, kd: 1.2864565726699504}
      swing_knee: {kp: 2.682126541718733, kd: 0.0882392286371559}
      stance_ankle: {kp: 34.4373318540537, kd: 0.46672712821491946}
      swing_ankle: {kp: 6.715959219123935, kd: 0.4665923999181986}
      hip_adduction: {kp: 15.55390402697508, kd: 1.1170161042337399}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13935894807825164, phi_a_st: 0.10256806370200716, dphi_b: -0.14535726169434232, dphi_k_st: 0.05896382567234444, dphi_k_sw: 0.1123288371637778, dphi_a_st: -0.07308711317690245, bias: -0.2290372874774927}
      inter_leg: {phi_t_st: 0.1616595627846411, phi_il: 0.0593600976709011, phi_k_st: 0.01641426036629722, phi_k_sw: -0.05942697531265621, phi_a_st: 0.016828406283124618, dphi_il: -0.24778242046681065, bias: 0.7108963234496386}
      stance_knee: {phi_k_st: -0.1123687645186097, dphi_k_st: 0.08099978800724073, bias: 0.11127349680344811}
      swing_knee: {phi_k_sw: 0.0941253286468574, dphi_k_sw: -0.0779426001248805, bias: -0.08986410309614204}
      stance_ankle: {phi_b: -0.04040795618924864, phi_k_st: -0.06123159188925935, phi_a_st: 0.16822069967419473, phi_a_sw: 0.12422299285876415, dphi_t_st: 0.0362208866298928, dphi_il: 0.07728974234356777, dphi_k_st: -0.15118282898494195, dphi_a_st: -0.027233100751225477, dphi_a_sw: 0.051824563887519735, bias: -0.4086038673186855}
      swing_ankle: {phi_a_sw: -0.05536329087478893, dphi_a_sw: 0.024558543824702336, bias: -0.010449522854941783}
      hip_adduction: {phi_a_st: 0.08384652177759754, dphi_a_st: 0.054087000819942575, phi_roll: -0.030719482999193692, phi_yaw: -0.07576109421245393, phi_add: 0.08166870963049738, dphi_roll: 0.29968711472812887, dphi_yaw: 0.06319380669833402, dphi_add: 0.0320209510086155, bias: 0.16901318528230172}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9524056625893353, inter_leg: 1.1470887867700448, stance_knee: 0.9956943987458945, swing_knee: 1.0843593525589874, stance_ankle: 0.9641764659415062, swing_ankle: 0.9858634179237701, hip_adduction: 1.0129311110367187}
    pd_gains:
      upper_body: {kp: 36.84057573959926, kd: 1.0774239711742581}
      inter_leg: {kp: 28.098679962116876, kd: 0.26817547808984465}
      stance_knee: {kp: 39.644952612745946, kd: 1.2626029833370347}
      swing_knee: {kp: 2.6878629746168836, kd: 0.0851879156464116}
      stance_ankle: {kp: 34.416462473649176, kd: 0.4300974962841221}
      swing_ankle: {kp: 6.673737279200347, kd: 0.42192992119509354}
      hip_adduction: {kp: 15.566435493122347, kd: 1.0803651683688693}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13582337132377217, phi_a_st: 0.06643965653456611, dphi_b: -0.1366054486278902, dphi_k_st: 0.08728860196382686, dphi_k_sw: 0.10097999905398074, dphi_a_st: -0.08522039466384805, bias: -0.22285217233538343}
      inter_leg: {phi_t_st: 0.12567858903401147, phi_il: 0.06749650065839999, phi_k_st: 0.01691954657083959, phi_k_sw: -0.07166049812021433, phi_a_st: 0.024626339719380788, dphi_il: -0.24728006953307075, bias: 0.7285730670763952}
      stance_knee: {phi_k_st: -0.1448615909091562, dphi_k_st: 0.02675312555184176, bias: 0.11705301421821648}
      swing_knee: {phi_k_sw: 0.04712303709283176, dphi_k_sw: -0.05386583598583177, bias: -0.10911965239038063}
      stance_ankle: {phi_b: -0.05679192128467703, phi_k_st: -0.07505140803811128, phi_a_st: 0.16675528331045247, phi_a_sw: 0.13462782906537715, dphi_t_st: 0.04749531230427771, dphi_il: 0.06365698380451028, dphi_k_st: -0.1648890170563105, dphi_a_st: 0.018479683646272803, dphi_a_sw: 0.012132229096914526, bias: -0.41453094398443135}
      swing_ankle: {phi_a_sw: -0.09937524555354955, dphi_a_sw: 0.045906397709344474, bias: -0.0350167498849591}
      hip_adduction: {phi_a_st: 0.07697109273787789, dphi_a_st: 0.05859592917489179, phi_roll: -0.021296789001473682, phi_yaw: -0.09203258714369249, phi_add: 0.04921219470111683, dphi_roll: 0.2994864676065638, dphi_yaw: 0.04741303531858827, dphi_add: 0.05739761372619698, bias: 0.17414383740145142}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256906674206583, inter_leg: 1.1487233495430957, stance_knee: 0.9848092525510895, swing_knee: 1.0534410336642686, stance_ankle: 1.0203611229139304, swing_ankle: 0.9880874922710868, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.823152558023764, kd: 1.02608563999672}
      inter_leg: {kp: 28.02184654135308, kd: 0.284368216941942}
      stance_knee: {kp: 39.61516724704947, kd: 1.2424129663023997}
      swing_knee: {kp: 2.6973250180554342, kd: 0.04789716545246814}
      stance_ankle: {kp: 34.431321326244834, kd: 0.46944179082875825}
      swing_ankle: {kp: 6.681666405063526, kd: 0.4157029355733506}
      hip_adduction: {kp: 15.6155141529368, kd: 1.1073917394566215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15306735777166747, phi_a_st: 0.08806626116271582, dphi_b: -0.143527235987065, dphi_k_st: 0.08668139033434748, dphi_k_sw: 0.09553014349918433, dphi_a_st: -0.07301220263093738, bias: -0.22297467195285242}
      inter_leg: {phi_t_st: 0.1537431175785329, phi_il: 0.0656579959164232, phi_k_st: 0.024294964665830247, phi_k_sw: -0.047365308871386194, phi_a_st: 0.022313337213273627, dphi_il: -0.23582734891004928, bias: 0.7219891994279747}
      stance_knee: {phi_k_st: -0.13063092043343702, dphi_k_st: 0.002261199973334168, bias: 0.10662024262111038}
      swing_knee: {phi_k_sw: 0.07151452581062608, dphi_k_sw: -0.02492433516708849, bias: -0.08331722288691774}
      stance_ankle: {phi_b: -0.031096180838755448, phi_k_st: -0.06766152733051928, phi_a_st: 0.17135282871781463, phi_a_sw: 0.12750163288373847, dphi_t_st: 0.024090274209323727, dphi_il: 0.06630359701710822, dphi_k_st: -0.17005375725296265, dphi_a_st: 0.0033210861677300894, dphi_a_sw: 0.033565418696066454, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.070875966534746, dphi_a_sw: 0.05430988020288777, bias: -0.04175747079531148}
      hip_adduction: {phi_a_st: 0.05359117178896425, dphi_a_st: 0.12214810165745926, phi_roll: -0.007553170617765939, phi_yaw: -0.07520977820526509, phi_add: 0.04904741453326062, dphi_roll: 0.2983421620696917, dphi_yaw: 0.08030656168953873, dphi_add: 0.061774982179228624, bias: 0.17263431660562428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9227598256775673, inter_leg: 1.1129754718529976, stance_knee: 0.9771944704161003, swing_knee: 1.0639037754362757, stance_ankle: 0.9950128871593054, swing_ankle: 0.9835484452988448, hip_adduction: 1.0196403789582669}
    pd_gains:
      upper_body: {kp: 36.84560614128768, kd: 1.0823255091225603}
      inter_leg: {kp: 28.073795613240378, kd: 0.25835892471398914}
      stance_knee: {kp: 39.65214718059079, kd: 1.261323029275671}
      swing_knee: {kp: 2.6880865303362063, kd: 0.07126190644628355}
      stance_ankle: {kp: 34.45648727829916, kd: 0.46610537246271466}
      swing_ankle: {kp: 6.703397800441462, kd: 0.45020604095583333}
      hip_adduction: {kp: 15.587426559539699, kd: 1.0981892103659276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13026399175901368, phi_a_st: 0.0871813431179989, dphi_b: -0.1414872953293842, dphi_k_st: 0.08356129696926633, dphi_k_sw: 0.10348054503242606, dphi_a_st: -0.07360502879946118, bias: -0.22585391189525203}
      inter_leg: {phi_t_st: 0.1492052131556483, phi_il: 0.05089194280580019, phi_k_st: 0.014705425526830435, phi_k_sw: -0.0633138539263974, phi_a_st: 0.008124655606357443, dphi_il: -0.2714491108882797, bias: 0.714606158428335}
      stance_knee: {phi_k_st: -0.12942671594577362, dphi_k_st: 0.0072471672741416145, bias: 0.10979851632859136}
      swing_knee: {phi_k_sw: 0.08818525038939581, dphi_k_sw: -0.0753578650427276, bias: -0.09197387506993025}
      stance_ankle: {phi_b: -0.03196392995607862, phi_k_st: -0.044964638073484955, phi_a_st: 0.15031417772557454, phi_a_sw: 0.13434574463933902, dphi_t_st: 0.06087633256633818, dphi_il: 0.07190447727797067, dphi_k_st: -0.18327414720023216, dphi_a_st: -0.020616845885127015, dphi_a_sw: 0.060496389784510975, bias: -0.41359227774778895}
      swing_ankle: {phi_a_sw: -0.09964559692534404, dphi_a_sw: 0.056433817407184256, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.072085273932046, dphi_a_st: 0.04299431776836498, phi_roll: -0.007461546700650765, phi_yaw: -0.07931031358168468, phi_add: 0.09921436271721387, dphi_roll: 0.2647788474737474, dphi_yaw: 0.06537205362451894, dphi_add: 0.016009453922064532, bias: 0.15866777930760081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9534327207292169, inter_leg: 1.1427962962306366, stance_knee: 1.006003699064149, swing_knee: 1.049528835940583, stance_ankle: 0.9715114485007743, swing_ankle: 0.9805979122945235, hip_adduction: 1.0086199917346086}
    pd_gains:
      upper_body: {kp: 36.85557147244121, kd: 1.0619679169946572}
      inter_leg: {kp: 28.074718615523373, kd: 0.27976556946855624}
      stance_knee: {kp: 39.64291987551315, kd: 1.2582492827025151}
      swing_knee: {kp: 2.7104970550306504, kd: 0.07079760196007531}
      stance_ankle: {kp: 34.44559686713851, kd: 0.47514558062508927}
      swing_ankle: {kp: 6.671241151716945, kd: 0.43828407048917034}
      hip_adduction: {kp: 15.582160655084364, kd: 1.0788028129859784}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14517893514221308, phi_a_st: 0.0897432190691897, dphi_b: -0.14820750297593888, dphi_k_st: 0.06227908779990288, dphi_k_sw: 0.11535742199186357, dphi_a_st: -0.12725516588559285, bias: -0.22902247313160562}
      inter_leg: {phi_t_st: 0.18932508036348086, phi_il: 0.08521580729059126, phi_k_st: 0.012254448940546014, phi_k_sw: -0.058899291791634174, phi_a_st: 0.00986833805993845, dphi_il: -0.24960469211434264, bias: 0.7102045265445472}
      stance_knee: {phi_k_st: -0.13414461412344755, dphi_k_st: 0.003686504105349613, bias: 0.14176809705912416}
      swing_knee: {phi_k_sw: 0.07495361933045283, dphi_k_sw: -0.08912975331077319, bias: -0.09809133262950989}
      stance_ankle: {phi_b: 0.0022387056115126193, phi_k_st: -0.05664425289376521, phi_a_st: 0.1654946477582392, phi_a_sw: 0.12897149399438337, dphi_t_st: 0.03491435640219839, dphi_il: 0.04521423083086457, dphi_k_st: -0.16655372139107044, dphi_a_st: 0.0005862227376614786, dphi_a_sw: 0.045962829517669564, bias: -0.41973528880602595}
      swing_ankle: {phi_a_sw: -0.10241729415140392, dphi_a_sw: 0.05238898906661341, bias: -0.009058846404491103}
      hip_adduction: {phi_a_st: 0.07334163804607878, dphi_a_st: 0.025290523835237555, phi_roll: -0.017035442624037177, phi_yaw: -0.08811187243736289, phi_add: 0.08902176363244263, dphi_roll: 0.2933596091883393, dphi_yaw: 0.05542893554570308, dphi_add: 0.03162239486866376, bias: 0.15492348944220768}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147556390092277, inter_leg: 1.1404336500171584, stance_knee: 0.9704964890206433, swing_knee: 1.0407670720887259, stance_ankle: 0.9541978649945789, swing_ankle: 0.9910372806768866, hip_adduction: 1.0697620445198885}
    pd_gains:
      upper_body: {kp: 36.85872949488413, kd: 1.09497659785603}
      inter_leg: {kp: 28.075058210685157, kd: 0.2441954093750828}
      stance_knee: {kp: 39.64847766267703, kd: 1.2970587200814947}
      swing_knee: {kp: 2.7029140418632664, kd: 0.0514372195400369}
      stance_ankle: {kp: 34.44272340411845, kd: 0.456770286421056}
      swing_ankle: {kp: 6.712272682745798, kd: 0.419210688221486}
      hip_adduction: {kp: 15.566163886318906, kd: 1.090847606005945}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13421198631980222, phi_a_st: 0.07689186745513091, dphi_b: -0.10666940916389954, dphi_k_st: 0.0900985258962344, dphi_k_sw: 0.09758234374252144, dphi_a_st: -0.08351935061319679, bias: -0.22968253341051428}
      inter_leg: {phi_t_st: 0.1534235365893381, phi_il: 0.05097553823828463, phi_k_st: 0.01768780992408406, phi_k_sw: -0.06394611591249535, phi_a_st: 0.011211643954305042, dphi_il: -0.23594732627486986, bias: 0.7088895818285761}
      stance_knee: {phi_k_st: -0.12995619260508293, dphi_k_st: 0.06726753533619359, bias: 0.10793225846350811}
      swing_knee: {phi_k_sw: 0.10349145753978886, dphi_k_sw: -0.0812134186044938, bias: -0.08582514330437274}
      stance_ankle: {phi_b: -0.03587580568436843, phi_k_st: -0.05068935506631514, phi_a_st: 0.18168573948511157, phi_a_sw: 0.12394373854945254, dphi_t_st: 0.05060391454030525, dphi_il: 0.08036449372278454, dphi_k_st: -0.17724048557637637, dphi_a_st: 0.008412022468806579, dphi_a_sw: 0.025774450417686393, bias: -0.40056773306819116}
      swing_ankle: {phi_a_sw: -0.09722353514556076, dphi_a_sw: 0.056493777013398375, bias: -0.052885175233355744}
      hip_adduction: {phi_a_st: 0.08203628926452387, dphi_a_st: 0.05970839873120069, phi_roll: -0.007238638315129704, phi_yaw: -0.09294201290482412, phi_add: 0.051601224980549025, dphi_roll: 0.29510943977759163, dphi_yaw: 0.05257430508702783, dphi_add: 0.04205809627151465, bias: 0.1543780479940325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9833070912374337, inter_leg: 1.1443169548241012, stance_knee: 0.9866010545684439, swing_knee: 1.0653104327710823, stance_ankle: 0.9837519501764923, swing_ankle: 0.9900533215697275, hip_adduction: 1.0104838497876365}
    pd_gains:
      upper_body: {kp: 36.86909239450463, kd: 1.086013910319325}
      inter_leg: {kp: 28.075828369486473, kd: 0.2639475868410276}
      stance_knee: {kp: 39.6483966970749, kd: 1.2846753879957638}
      swing_knee: {kp: 2.6992001511137564, kd: 0.0711316369342076}
      stance_ankle: {kp: 34.458023927103454, kd: 0.45917821995799585}
      swing_ankle: {kp: 6.684046387378291, kd: 0.44397769640231055}
      hip_adduction: {kp: 15.584058943676965, kd: 1.0737107120953902}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13781825318500895, phi_a_st: 0.0802096250015499, dphi_b: -0.124672389651428, dphi_k_st: 0.0904447025914421, dphi_k_sw: 0.0965665760974959, dphi_a_st: -0.12904709350249288, bias: -0.21921917650472258}
      inter_leg: {phi_t_st: 0.1926685771795036, phi_il: 0.08271602502777745, phi_k_st: 0.025036183651431836, phi_k_sw: -0.03292704674946237, phi_a_st: 0.0037568325994258873, dphi_il: -0.2836449126085607, bias: 0.7175153368561816}
      stance_knee: {phi_k_st: -0.12516764322865745, dphi_k_st: 0.020911515319631382, bias: 0.10405118144809372}
      swing_knee: {phi_k_sw: 0.047774067142523066, dphi_k_sw: -0.09617716309024273, bias: -0.10840053421709259}
      stance_ankle: {phi_b: 0.0013425083419532297, phi_k_st: -0.05498802972683089, phi_a_st: 0.1499659470606683, phi_a_sw: 0.1181602417108514, dphi_t_st: 0.06143160201447889, dphi_il: 0.06886744884382401, dphi_k_st: -0.1674015561903815, dphi_a_st: 0.012120818545119663, dphi_a_sw: 0.05620331668028794, bias: -0.3989028301810294}
      swing_ankle: {phi_a_sw: -0.06200340640908845, dphi_a_sw: 0.011377869738212042, bias: -0.013654652355689014}
      hip_adduction: {phi_a_st: 0.031338342690060056, dphi_a_st: 0.0761995495597649, phi_roll: -0.011452734437249767, phi_yaw: -0.08922396237991646, phi_add: 0.09476787861848406, dphi_roll: 0.2983461189448426, dphi_yaw: 0.059073105977376535, dphi_add: 0.07131303395104431, bias: 0.1865981427700033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92842835206034, inter_leg: 1.1451137506525568, stance_knee: 0.9905121807189179, swing_knee: 1.05780375388027, stance_ankle: 0.9983921875419874, swing_ankle: 0.991238507094806, hip_adduction: 1.0122256474651328}
    pd_gains:
      upper_body: {kp: 36.83385712411007, kd: 1.0915665558338454}
      inter_leg: {kp: 28.100090094300423, kd: 0.27497451799650935}
      stance_knee: {kp: 39.65249137865645, kd: 1.2612358924219318}
      swing_knee: {kp: 2.6807362670941624, kd: 0.07934440655613557}
      stance_ankle: {kp: 34.43255187845691, kd: 0.43853961093161875}
      swing_ankle: {kp: 6.684833288027883, kd: 0.4536026283377985}
      hip_adduction: {kp: 15.580894303954613, kd: 1.095417040644662}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1174988705192171, phi_a_st: 0.09016149297574438, dphi_b: -0.13868155614284755, dphi_k_st: 0.07244976951646392, dphi_k_sw: 0.10726556689120169, dphi_a_st: -0.08895377624621913, bias: -0.21915838799186146}
      inter_leg: {phi_t_st: 0.14040100911610157, phi_il: 0.07202608301102231, phi_k_st: 0.012667535190391044, phi_k_sw: -0.07915156767544068, phi_a_st: 0.015212087697618079, dphi_il: -0.241783474785988, bias: 0.7140734513973125}
      stance_knee: {phi_k_st: -0.12151668715807161, dphi_k_st: 0.041408948597733676, bias: 0.10474588218266075}
      swing_knee: {phi_k_sw: 0.09111057697408342, dphi_k_sw: -0.01574968067935684, bias: -0.116970755134319}
      stance_ankle: {phi_b: -0.029636542265756377, phi_k_st: -0.054880555112366634, phi_a_st: 0.17046361822267847, phi_a_sw: 0.14275090000847562, dphi_t_st: 0.04757617796624256, dphi_il: 0.07560997740651833, dphi_k_st: -0.1644380318379954, dphi_a_st: -0.005853624295237882, dphi_a_sw: 0.05250271400571508, bias: -0.39720199244248877}
      swing_ankle: {phi_a_sw: -0.05221761776439292, dphi_a_sw: 0.06496457877302245, bias: -0.0014896774755905416}
      hip_adduction: {phi_a_st: 0.01697066830275717, dphi_a_st: 0.080501192465567, phi_roll: -0.027949394933798524, phi_yaw: -0.0789531310656405, phi_add: 0.09330176444878482, dphi_roll: 0.29694430120426124, dphi_yaw: 0.04640243876582032, dphi_add: 0.021049247758470228, bias: 0.1607068914322012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9192563337641881, inter_leg: 1.1309801260580647, stance_knee: 1.0013004118856863, swing_knee: 1.066000346690878, stance_ankle: 0.9612547288301931, swing_ankle: 0.9781191749317384, hip_adduction: 1.008291023195096}
    pd_gains:
      upper_body: {kp: 36.856048153551384, kd: 1.0746293691326527}
      inter_leg: {kp: 28.085402202029375, kd: 0.24573097214305675}
      stance_knee: {kp: 39.63735585270431, kd: 1.2708448705280435}
      swing_knee: {kp: 2.715409754498117, kd: 0.061603219983359624}
      stance_ankle: {kp: 34.43010237568112, kd: 0.4324981108010767}
      swing_ankle: {kp: 6.683911688829441, kd: 0.4393657030196132}
      hip_adduction: {kp: 15.62033369984919, kd: 1.0994998724641216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12920404061848256, phi_a_st: 0.08423733807753202, dphi_b: -0.12201660970201815, dphi_k_st: 0.074536630748737, dphi_k_sw: 0.1051674453638881, dphi_a_st: -0.08899252974939478, bias: -0.207466793083759}
      inter_leg: {phi_t_st: 0.14856553044501827, phi_il: 0.08551937990063486, phi_k_st: 0.023856235589269595, phi_k_sw: -0.06494615896239198, phi_a_st: 0.02478250203916294, dphi_il: -0.2804141338774498, bias: 0.728398321749365}
      stance_knee: {phi_k_st: -0.13111071432515156, dphi_k_st: 0.0073395599479365095, bias: 0.12338956322169677}
      swing_knee: {phi_k_sw: 0.1007683029581159, dphi_k_sw: -0.009403590889123835, bias: -0.08386280910898927}
      stance_ankle: {phi_b: -0.03255801001243371, phi_k_st: -0.07287885058164657, phi_a_st: 0.17127141115578076, phi_a_sw: 0.1278727405827585, dphi_t_st: 0.04179164072962202, dphi_il: 0.06485287462259648, dphi_k_st: -0.15998246879610545, dphi_a_st: 0.012140199116077251, dphi_a_sw: 0.04439796800891344, bias: -0.3930492160695616}
      swing_ankle: {phi_a_sw: -0.05430193368475943, dphi_a_sw: 0.047304743316544835, bias: -0.040772279031368014}
      hip_adduction: {phi_a_st: 0.07102517512625466, dphi_a_st: 0.11275862116588754, phi_roll: -0.013511241013882597, phi_yaw: -0.07893170743862353, phi_add: 0.0461163244690431, dphi_roll: 0.291784820216729, dphi_yaw: 0.05856622477573676, dphi_add: 0.06454961705048948, bias: 0.16566705467373372}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244327146801008, inter_leg: 1.1407433759911367, stance_knee: 0.9994872852078063, swing_knee: 1.0483821926676453, stance_ankle: 1.006341221144422, swing_ankle: 1.0006294982694337, hip_adduction: 0.9963345950757464}
    pd_gains:
      upper_body: {kp: 36.83353166449228, kd: 1.0868987991732189}
      inter_leg: {kp: 28.071937525142715, kd: 0.27240848351445984}
      stance_knee: {kp: 39.634068525267296, kd: 1.2604955398475555}
      swing_knee: {kp: 2.71917413947332, kd: 0.07287381197618613}
      stance_ankle: {kp: 34.45099222450988, kd: 0.4483487473960896}
      swing_ankle: {kp: 6.670127040499714, kd: 0.46454087168357505}
      hip_adduction: {kp: 15.56156855433353, kd: 1.0872802362214005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13329962247949995, phi_a_st: 0.08129981228730937, dphi_b: -0.1175858136356286, dphi_k_st: 0.052584979842811456, dphi_k_sw: 0.10802962769684159, dphi_a_st: -0.06491200746581573, bias: -0.2185782223830891}
      inter_leg: {phi_t_st: 0.16787033145292285, phi_il: 0.05997601216493838, phi_k_st: 0.024710101325301242, phi_k_sw: -0.05233970631500616, phi_a_st: 0.007240690481735734, dphi_il: -0.24242599665048978, bias: 0.7191369263669729}
      stance_knee: {phi_k_st: -0.1347869072827305, dphi_k_st: 0.0437420142235822, bias: 0.11538749640634813}
      swing_knee: {phi_k_sw: 0.09185314482503937, dphi_k_sw: -0.032177459545842085, bias: -0.09389810825736726}
      stance_ankle: {phi_b: -0.009711106978950036, phi_k_st: -0.056716324307140464, phi_a_st: 0.1686538286222282, phi_a_sw: 0.14572976733378215, dphi_t_st: 0.027306280321832195, dphi_il: 0.04423053046256981, dphi_k_st: -0.16230871620558804, dphi_a_st: 0.010965259379347688, dphi_a_sw: 0.04664821545282034, bias: -0.40745282761714113}
      swing_ankle: {phi_a_sw: -0.09925664602048112, dphi_a_sw: 0.022406530443152523, bias: -0.015246443651636046}
      hip_adduction: {phi_a_st: 0.05531616860177965, dphi_a_st: 0.05563779738803513, phi_roll: -0.03558357993689038, phi_yaw: -0.0771370113799548, phi_add: 0.07947337730589134, dphi_roll: 0.3040923583990957, dphi_yaw: 0.06092008069382684, dphi_add: 0.025642303111395162, bias: 0.1738234764854783}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9704413276888905, inter_leg: 1.1387939135163303, stance_knee: 1.010611426593703, swing_knee: 1.0554445557503294, stance_ankle: 0.9689728127066627, swing_ankle: 0.9664500544928931, hip_adduction: 1.001212567392052}
    pd_gains:
      upper_body: {kp: 36.853109633771126, kd: 1.0883261000354802}
      inter_leg: {kp: 28.07952756552, kd: 0.2625087086547577}
      stance_knee: {kp: 39.644766666935794, kd: 1.2719938821028016}
      swing_knee: {kp: 2.7053310094380993, kd: 0.08274604890636124}
      stance_ankle: {kp: 34.38874150653799, kd: 0.4229794766219351}
      swing_ankle: {kp: 6.707317249798534, kd: 0.42723812499708136}
      hip_adduction: {kp: 15.571595501143623, kd: 1.0658581523333963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13886005755339775, phi_a_st: 0.07991798596543627, dphi_b: -0.1450661545151532, dphi_k_st: 0.07125009684739166, dphi_k_sw: 0.08800135743059997, dphi_a_st: -0.051945667399305145, bias: -0.24176048704704825}
      inter_leg: {phi_t_st: 0.1530026150068047, phi_il: 0.07726440242853228, phi_k_st: 0.014818895034625714, phi_k_sw: -0.06141906415922425, phi_a_st: 0.01790137504855855, dphi_il: -0.24873285709971746, bias: 0.736054080171329}
      stance_knee: {phi_k_st: -0.13800075836474637, dphi_k_st: 0.023943854094046126, bias: 0.10411279586391373}
      swing_knee: {phi_k_sw: 0.08492486563837542, dphi_k_sw: -0.04297735366460653, bias: -0.10465507118569438}
      stance_ankle: {phi_b: -0.039616558728285615, phi_k_st: -0.06283683914351942, phi_a_st: 0.18796265723152067, phi_a_sw: 0.12790085167165846, dphi_t_st: 0.038017591377757426, dphi_il: 0.055006902275663884, dphi_k_st: -0.14419378815057682, dphi_a_st: -0.031014684351557777, dphi_a_sw: 0.0390063086217458, bias: -0.40348189940258117}
      swing_ankle: {phi_a_sw: -0.04923996627216246, dphi_a_sw: 0.04438630472227631, bias: -0.007331564820656026}
      hip_adduction: {phi_a_st: 0.0700047856679401, dphi_a_st: 0.04545161658517085, phi_roll: -0.018812392327546567, phi_yaw: -0.08384759449342881, phi_add: 0.10144699162512642, dphi_roll: 0.25664621615736016, dphi_yaw: 0.06003804126419475, dphi_add: 0.05143832532758764, bias: 0.18464179052308666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9136646552094853, inter_leg: 1.1379625476989255, stance_knee: 1.0286625038724813, swing_knee: 1.064769860553488, stance_ankle: 0.9725304509880873, swing_ankle: 0.9664727372877835, hip_adduction: 1.0064409980208673}
    pd_gains:
      upper_body: {kp: 36.85913162407855, kd: 1.0774709589294853}
      inter_leg: {kp: 28.090143949108523, kd: 0.29390131414690446}
      stance_knee: {kp: 39.64151841756052, kd: 1.2654186520533102}
      swing_knee: {kp: 2.6625711141991397, kd: 0.06626592529088379}
      stance_ankle: {kp: 34.43686998723296, kd: 0.4284903231982943}
      swing_ankle: {kp: 6.7173282637256, kd: 0.45351831050159275}
      hip_adduction: {kp: 15.5700127338764, kd: 1.0890572870763038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12735011538455235, phi_a_st: 0.07283028451455431, dphi_b: -0.11660147179457392, dphi_k_st: 0.07599752893455897, dphi_k_sw: 0.0953149674293155, dphi_a_st: -0.07716206406910152, bias: -0.21345669850247542}
      inter_leg: {phi_t_st: 0.1377085536820009, phi_il: 0.0822989078381051, phi_k_st: 0.015337275326683157, phi_k_sw: -0.08554396437799289, phi_a_st: 0.015317051833366024, dphi_il: -0.27624567749419804, bias: 0.7209056548616154}
      stance_knee: {phi_k_st: -0.10248715354285699, dphi_k_st: -0.0003861060557332069, bias: 0.10407815027332071}
      swing_knee: {phi_k_sw: 0.09790215210324552, dphi_k_sw: -0.06504696028732898, bias: -0.12655093995114394}
      stance_ankle: {phi_b: -0.03361922604332239, phi_k_st: -0.0679605961243392, phi_a_st: 0.14642663942695158, phi_a_sw: 0.1308474520751089, dphi_t_st: 0.022290104066018113, dphi_il: 0.06320061767251017, dphi_k_st: -0.1632740106062939, dphi_a_st: 0.018999850840106594, dphi_a_sw: 0.044104026242808084, bias: -0.40087683038852867}
      swing_ankle: {phi_a_sw: -0.11076867968638329, dphi_a_sw: 0.05383685441522322, bias: -0.029341236696142074}
      hip_adduction: {phi_a_st: 0.06131660722389622, dphi_a_st: 0.09972866041827497, phi_roll: -0.030551101345446304, phi_yaw: -0.07877939990296721, phi_add: 0.05459655794068537, dphi_roll: 0.29496741974059004, dphi_yaw: 0.0539663056745884, dphi_add: 0.0658878821993488, bias: 0.17390175686069442}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115083404722973, inter_leg: 1.1464426577394184, stance_knee: 0.9846014969205953, swing_knee: 1.0559424450173451, stance_ankle: 0.9671456644523693, swing_ankle: 0.9839048326216278, hip_adduction: 1.017132848559291}
    pd_gains:
      upper_body: {kp: 36.84808735783819, kd: 1.0698544842578697}
      inter_leg: {kp: 28.073870520199467, kd: 0.28023948519618935}
      stance_knee: {kp: 39.668952133052116, kd: 1.2670701417727965}
      swing_knee: {kp: 2.6805383609395284, kd: 0.07271174232487775}
      stance_ankle: {kp: 34.471222577352655, kd: 0.4641513705449947}
      swing_ankle: {kp: 6.7139021121134945, kd: 0.4425994970458481}
      hip_adduction: {kp: 15.585983533029129, kd: 1.0771362508115712}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.07228632803139164, dphi_b: -0.12172506794715598, dphi_k_st: 0.0755189630515697, dphi_k_sw: 0.10515111449158958, dphi_a_st: -0.07701250640329386, bias: -0.2111088443878652}
      inter_leg: {phi_t_st: 0.18937983528112137, phi_il: 0.07099226131230078, phi_k_st: 0.0213735070721882, phi_k_sw: -0.03569346209701401, phi_a_st: 0.02218281029516826, dphi_il: -0.27901515309579744, bias: 0.7161442976662195}
      stance_knee: {phi_k_st: -0.13941888090795768, dphi_k_st: 0.0030200761471520276, bias: 0.11366010581889319}
      swing_knee: {phi_k_sw: 0.09403100952165722, dphi_k_sw: -0.061230808494903685, bias: -0.07648081573015898}
      stance_ankle: {phi_b: 0.0022266629914798426, phi_k_st: -0.05888687962012085, phi_a_st: 0.16534540841840611, phi_a_sw: 0.13329973672956044, dphi_t_st: 0.03932200201635988, dphi_il: 0.07514967289791359, dphi_k_st: -0.15276141788084052, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.054385823107293015, bias: -0.40205311590190096}
      swing_ankle: {phi_a_sw: -0.11003316955313022, dphi_a_sw: 0.051787220237450714, bias: -0.01677949741214235}
      hip_adduction: {phi_a_st: 0.010744454877829707, dphi_a_st: 0.10773861333880533, phi_roll: -0.03019208764819281, phi_yaw: -0.08013668263233426, phi_add: 0.09307145853516716, dphi_roll: 0.30263496066903595, dphi_yaw: 0.04275807125475104, dphi_add: 0.0685780318010988, bias: 0.15503947005042673}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9949518485869517, inter_leg: 1.1473360992641268, stance_knee: 0.9989320146712859, swing_knee: 1.0658755235157595, stance_ankle: 0.9682664754027216, swing_ankle: 0.9924920807402446, hip_adduction: 1.0142610858169387}
    pd_gains:
      upper_body: {kp: 36.84582573112359, kd: 1.0788890244742286}
      inter_leg: {kp: 28.10412801404554, kd: 0.2646001034571582}
      stance_knee: {kp: 39.651480475811894, kd: 1.2754698834140676}
      swing_knee: {kp: 2.6774853205518574, kd: 0.07420900626567425}
      stance_ankle: {kp: 34.42450784128175, kd: 0.457932537764394}
      swing_ankle: {kp: 6.669587785904411, kd: 0.4491753033042955}
      hip_adduction: {kp: 15.576913407803811, kd: 1.0793107899506516}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13406652653812498, phi_a_st: 0.08400713452870738, dphi_b: -0.12454024897780251, dphi_k_st: 0.08724282447481706, dphi_k_sw: 0.0990507437315554, dphi_a_st: -0.08520362411800672, bias: -0.2325832887928899}
      inter_leg: {phi_t_st: 0.1400585770057574, phi_il: 0.06518795110762543, phi_k_st: 0.019507242386349717, phi_k_sw: -0.0796027800241021, phi_a_st: -0.0008435452451192006, dphi_il: -0.2487110318726414, bias: 0.7155925357062131}
      stance_knee: {phi_k_st: -0.12249161097611537, dphi_k_st: 0.030418814280684978, bias: 0.1028611136776756}
      swing_knee: {phi_k_sw: 0.053442399624513824, dphi_k_sw: -0.03062146963210724, bias: -0.11727115730359276}
      stance_ankle: {phi_b: -0.03281612542473107, phi_k_st: -0.056102561747452984, phi_a_st: 0.16630005942268491, phi_a_sw: 0.12102235015168528, dphi_t_st: 0.05114895022675515, dphi_il: 0.060797635175034836, dphi_k_st: -0.1453112205874506, dphi_a_st: -0.005319112340729607, dphi_a_sw: 0.014830974207159522, bias: -0.3901392056565152}
      swing_ankle: {phi_a_sw: -0.0970778446467366, dphi_a_sw: 0.05451201684009364, bias: -0.004138082628527296}
      hip_adduction: {phi_a_st: 0.0711913305648542, dphi_a_st: 0.050693519934716276, phi_roll: -0.004795473745947975, phi_yaw: -0.09758803549733135, phi_add: 0.09346634116638348, dphi_roll: 0.30445431500441605, dphi_yaw: 0.06373276148747035, dphi_add: 0.008743225469950648, bias: 0.1615125740686191}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233989641724414, inter_leg: 1.1155889230676377, stance_knee: 0.9711759286345005, swing_knee: 1.06869545996542, stance_ankle: 1.0253447243099123, swing_ankle: 0.9971787655100145, hip_adduction: 1.014732922854177}
    pd_gains:
      upper_body: {kp: 36.839728263932926, kd: 1.0263884996560373}
      inter_leg: {kp: 28.0255012385005, kd: 0.266351665588993}
      stance_knee: {kp: 39.649527147571824, kd: 1.2691356675543877}
      swing_knee: {kp: 2.7002072394412004, kd: 0.05721833124587833}
      stance_ankle: {kp: 34.45476897077318, kd: 0.4752793998570834}
      swing_ankle: {kp: 6.675185090557648, kd: 0.44533984944453964}
      hip_adduction: {kp: 15.596990898440835, kd: 1.0836496597672614}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11732170677636876, phi_a_st: 0.0815572550744614, dphi_b: -0.15595133884777657, dphi_k_st: 0.0918347214630961, dphi_k_sw: 0.103144752620578, dphi_a_st: -0.07174676816463885, bias: -0.22341939520542778}
      inter_leg: {phi_t_st: 0.14716491541312546, phi_il: 0.05363214277726998, phi_k_st: 0.030916534604675548, phi_k_sw: -0.03953526894542324, phi_a_st: -0.007833495726571292, dphi_il: -0.2753780088820342, bias: 0.707987930232065}
      stance_knee: {phi_k_st: -0.13529781707685462, dphi_k_st: 0.052163444689732365, bias: 0.10940082262866133}
      swing_knee: {phi_k_sw: 0.08724081845360791, dphi_k_sw: -0.0004832960990885215, bias: -0.10648313050598415}
      stance_ankle: {phi_b: -0.03401737015192706, phi_k_st: -0.03766634981333123, phi_a_st: 0.17374121554965802, phi_a_sw: 0.1146805221390001, dphi_t_st: 0.06359201640431207, dphi_il: 0.07445042121467632, dphi_k_st: -0.18880640995573678, dphi_a_st: 0.0004855777419780121, dphi_a_sw: 0.05777650586583788, bias: -0.4093585332855307}
      swing_ankle: {phi_a_sw: -0.10020389867748142, dphi_a_sw: 0.049702918647696076, bias: -0.043954586141722735}
      hip_adduction: {phi_a_st: 0.024643951174215036, dphi_a_st: 0.06058231153027077, phi_roll: -0.010656663831478556, phi_yaw: -0.08471015604681112, phi_add: 0.04926244395083791, dphi_roll: 0.26517486278829605, dphi_yaw: 0.060215252999761014, dphi_add: 0.019059168564424942, bias: 0.17396866452722856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.970565490421503, inter_leg: 1.1257525736526197, stance_knee: 1.010445453458541, swing_knee: 1.0526338221991116, stance_ankle: 0.9748384426524556, swing_ankle: 0.9749428235583643, hip_adduction: 1.0091802910736039}
    pd_gains:
      upper_body: {kp: 36.8459494917226, kd: 1.0791848273626514}
      inter_leg: {kp: 28.09622475099751, kd: 0.2711047531099334}
      stance_knee: {kp: 39.65734299674166, kd: 1.2693832826844702}
      swing_knee: {kp: 2.693484039108715, kd: 0.10189937875146282}
      stance_ankle: {kp: 34.39590784073894, kd: 0.4251574745412253}
      swing_ankle: {kp: 6.710824199552456, kd: 0.4317042708216994}
      hip_adduction: {kp: 15.570094313530747, kd: 1.062603201021714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13706716446031988, phi_a_st: 0.0800974135177615, dphi_b: -0.1437902393778941, dphi_k_st: 0.0705140538481711, dphi_k_sw: 0.08034202470371717, dphi_a_st: -0.055647910329624205, bias: -0.23449549798589917}
      inter_leg: {phi_t_st: 0.15437665866489336, phi_il: 0.0620338374794791, phi_k_st: 0.0257789060813179, phi_k_sw: -0.05914260286869259, phi_a_st: 0.021636372051742743, dphi_il: -0.24651291805724485, bias: 0.7385590349327366}
      stance_knee: {phi_k_st: -0.14251850776382768, dphi_k_st: 0.022830290295068993, bias: 0.11250307774115191}
      swing_knee: {phi_k_sw: 0.080399738826396, dphi_k_sw: -0.06037429001821779, bias: -0.10092721517499492}
      stance_ankle: {phi_b: -0.04484653374675839, phi_k_st: -0.050991084542455406, phi_a_st: 0.18728997179334803, phi_a_sw: 0.13326200727607976, dphi_t_st: 0.03486899006452236, dphi_il: 0.06298526138507905, dphi_k_st: -0.15077868685373896, dphi_a_st: -0.020613112684831375, dphi_a_sw: 0.04142539732967116, bias: -0.4115188817679145}
      swing_ankle: {phi_a_sw: -0.045642746521781616, dphi_a_sw: 0.03696731911925102, bias: -0.008822470643602393}
      hip_adduction: {phi_a_st: 0.05806969181080769, dphi_a_st: 0.049876158148980144, phi_roll: -0.018875801503993983, phi_yaw: -0.09924871204911287, phi_add: 0.10947928098863927, dphi_roll: 0.25484020777000155, dphi_yaw: 0.06535380932269218, dphi_add: 0.05307853219767238, bias: 0.1813111132569337}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931671121726976, inter_leg: 1.1449499561550711, stance_knee: 0.9822374418260345, swing_knee: 1.043162318925284, stance_ankle: 0.9657983023931498, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0799082838806409}
      inter_leg: {kp: 28.087333311474893, kd: 0.28561166053852516}
      stance_knee: {kp: 39.63967143401343, kd: 1.265184970845875}
      swing_knee: {kp: 2.6924552919524283, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.4276153552767, kd: 0.4379171698820794}
      swing_ankle: {kp: 6.704139630719223, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.577193503681219, kd: 1.0610384298406714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1282928870965443, phi_a_st: 0.07856094207170272, dphi_b: -0.11625224818049087, dphi_k_st: 0.05258123602163319, dphi_k_sw: 0.07918681374626221, dphi_a_st: -0.10563173725531552, bias: -0.21652805337002767}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.0801778761222701, phi_k_st: 0.026278134249621356, phi_k_sw: -0.07210662292652792, phi_a_st: 0.010015692179339727, dphi_il: -0.23549940206501918, bias: 0.7349890810335528}
      stance_knee: {phi_k_st: -0.10897461918287259, dphi_k_st: 0.05877268358048394, bias: 0.11643020403830233}
      swing_knee: {phi_k_sw: 0.10882901576105034, dphi_k_sw: -0.0771732245455597, bias: -0.10074360952732359}
      stance_ankle: {phi_b: -0.03402953766090507, phi_k_st: -0.06286113623230652, phi_a_st: 0.15725660613173487, phi_a_sw: 0.13650025830149748, dphi_t_st: 0.04550409921604676, dphi_il: 0.06367329140246089, dphi_k_st: -0.16203617010104612, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04187683831461704, bias: -0.4065690939010773}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.05386962385819034, bias: -0.023459078258425765}
      hip_adduction: {phi_a_st: 0.06797878724001534, dphi_a_st: 0.055700882885610495, phi_roll: -0.02489698864505189, phi_yaw: -0.0923939219692516, phi_add: 0.08750401636458113, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.035198550783992935, bias: 0.16852379375814916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9370914695644192, inter_leg: 1.1459137959316568, stance_knee: 0.9856170077844769, swing_knee: 1.0592887372499133, stance_ankle: 0.9663381102350009, swing_ankle: 0.9881763786308667, hip_adduction: 1.011403091381987}
    pd_gains:
      upper_body: {kp: 36.83061315266883, kd: 1.0513731713780867}
      inter_leg: {kp: 28.09807398474255, kd: 0.24204406261840944}
      stance_knee: {kp: 39.64839758349943, kd: 1.2533949481247488}
      swing_knee: {kp: 2.6813774888431556, kd: 0.09163465124725792}
      stance_ankle: {kp: 34.45863372553554, kd: 0.4719340841093814}
      swing_ankle: {kp: 6.682700941309533, kd: 0.4401039088975781}
      hip_adduction: {kp: 15.587570935386985, kd: 1.0983705632864365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12419978715468072, phi_a_st: 0.08259292684758167, dphi_b: -0.11740844974065194, dphi_k_st: 0.09205917002303685, dphi_k_sw: 0.09434409250768633, dphi_a_st: -0.0825660168649792, bias: -0.23404056455376782}
      inter_leg: {phi_t_st: 0.13367767819254692, phi_il: 0.07433920802055984, phi_k_st: 0.024358166615958108, phi_k_sw: -0.07982627894156649, phi_a_st: 0.010141015792479323, dphi_il: -0.2765973412553, bias: 0.7044097325245763}
      stance_knee: {phi_k_st: -0.12861999104534955, dphi_k_st: 0.04648254332555751, bias: 0.10066262557866071}
      swing_knee: {phi_k_sw: 0.09281147095557132, dphi_k_sw: -0.01362177882354023, bias: -0.11400212033240001}
      stance_ankle: {phi_b: -0.03256289808085505, phi_k_st: -0.08403097034983345, phi_a_st: 0.16326107727102196, phi_a_sw: 0.13019073782848894, dphi_t_st: 0.052450695031770245, dphi_il: 0.06574061736261552, dphi_k_st: -0.15476889459143367, dphi_a_st: -0.010930461866224244, dphi_a_sw: 0.05155477620729495, bias: -0.3954875470167845}
      swing_ankle: {phi_a_sw: -0.09508599155252839, dphi_a_sw: 0.03343340943548628, bias: 0.00040829210935805233}
      hip_adduction: {phi_a_st: 0.024732424054940964, dphi_a_st: 0.04291206464251168, phi_roll: -0.007862960312865291, phi_yaw: -0.0855727405791546, phi_add: 0.10395830932892396, dphi_roll: 0.29575801433215176, dphi_yaw: 0.038809585496862475, dphi_add: 0.01918497699336029, bias: 0.15257710929375407}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189055679001727, inter_leg: 1.1496801714993816, stance_knee: 0.9834794569265117, swing_knee: 1.0758519584667596, stance_ankle: 0.9664312804411916, swing_ankle: 0.9799780512962916, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.0776202779566184}
      inter_leg: {kp: 28.075030290448346, kd: 0.2703068346638433}
      stance_knee: {kp: 39.64209289887942, kd: 1.2470027652027367}
      swing_knee: {kp: 2.7091796898334852, kd: 0.09996092504104599}
      stance_ankle: {kp: 34.44610717028331, kd: 0.41905709982615974}
      swing_ankle: {kp: 6.669396024599086, kd: 0.44762629230440604}
      hip_adduction: {kp: 15.590190345383196, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09713635446904058, phi_a_st: 0.09531562138218376, dphi_b: -0.10658478157304985, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10764306418577026, dphi_a_st: -0.0861134514236763, bias: -0.24394683318929636}
      inter_leg: {phi_t_st: 0.18031813858089188, phi_il: 0.0905611455654562, phi_k_st: 0.03377556626167078, phi_k_sw: -0.07529289094289905, phi_a_st: 0.02699082038645194, dphi_il: -0.25005361844497237, bias: 0.7207998256730473}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.06771016219617325, bias: 0.1022491028108789}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08822626598622746, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.03746484844315623, phi_k_st: -0.07138411595786442, phi_a_st: 0.17617307144433356, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.03449560391114878, dphi_il: 0.05152198004239131, dphi_k_st: -0.1697464286253, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.057326594470705455, bias: -0.40157154121044136}
      swing_ankle: {phi_a_sw: -0.053170510211051826, dphi_a_sw: 0.053344874249236916, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.03014500062241178, dphi_a_st: 0.06602995001002802, phi_roll: 0.006929875457428418, phi_yaw: -0.0946130928469245, phi_add: 0.04527311872101309, dphi_roll: 0.27490591042027557, dphi_yaw: 0.05896673329522206, dphi_add: 0.041605518502224326, bias: 0.18302156667438885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9180723072073765, inter_leg: 1.140028689382953, stance_knee: 1.0400987890403268, swing_knee: 1.0512004501675494, stance_ankle: 0.964725533114841, swing_ankle: 0.9811608859965901, hip_adduction: 1.0085554895361062}
    pd_gains:
      upper_body: {kp: 36.85430841993432, kd: 1.0828360918264315}
      inter_leg: {kp: 28.08202594151922, kd: 0.2617254962636642}
      stance_knee: {kp: 39.62601802980613, kd: 1.2689557790882517}
      swing_knee: {kp: 2.688861632881888, kd: 0.07314766091636414}
      stance_ankle: {kp: 34.42852866827713, kd: 0.44361097954643613}
      swing_ankle: {kp: 6.702513288910838, kd: 0.43319741405715584}
      hip_adduction: {kp: 15.583590999390076, kd: 1.1101816227144288}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12526242551427702, phi_a_st: 0.08061339067104009, dphi_b: -0.10986356340684329, dphi_k_st: 0.056752834247040175, dphi_k_sw: 0.09832424011916448, dphi_a_st: -0.07311786108270249, bias: -0.21721361422467356}
      inter_leg: {phi_t_st: 0.18008231524148008, phi_il: 0.06258010909649753, phi_k_st: 0.020782050508268972, phi_k_sw: -0.07222993902405657, phi_a_st: 0.01800797272932221, dphi_il: -0.2915872284306003, bias: 0.7308080962760428}
      stance_knee: {phi_k_st: -0.1266339682585841, dphi_k_st: -0.004491318306619812, bias: 0.10854554725969624}
      swing_knee: {phi_k_sw: 0.09286278303116624, dphi_k_sw: -0.06928771600245619, bias: -0.08050007534992616}
      stance_ankle: {phi_b: -0.025007716185211096, phi_k_st: -0.06939975940775434, phi_a_st: 0.16218848045348003, phi_a_sw: 0.1394722558288655, dphi_t_st: 0.02908432122783503, dphi_il: 0.06727306229784405, dphi_k_st: -0.1627469366715008, dphi_a_st: 0.01790532506216301, dphi_a_sw: 0.06582643042821518, bias: -0.40128823653090306}
      swing_ankle: {phi_a_sw: -0.046102585639548166, dphi_a_sw: 0.057280111691912286, bias: -0.028262325660187305}
      hip_adduction: {phi_a_st: 0.07000542051519676, dphi_a_st: 0.11226690291610265, phi_roll: -0.01972334600378291, phi_yaw: -0.10000048303766382, phi_add: 0.04843202293703619, dphi_roll: 0.29154323248348846, dphi_yaw: 0.053594915128611365, dphi_add: 0.0626952761765219, bias: 0.17239088271797193}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9229508774754086, inter_leg: 1.1652638878649966, stance_knee: 0.9646440489272099, swing_knee: 1.0616481607392423, stance_ankle: 1.0185690894699693, swing_ankle: 0.9905879273820859, hip_adduction: 1.0165660302081068}
    pd_gains:
      upper_body: {kp: 36.84637953147393, kd: 1.0861160812202115}
      inter_leg: {kp: 28.096584027703898, kd: 0.24824502237676624}
      stance_knee: {kp: 39.62813688559563, kd: 1.2614547860173393}
      swing_knee: {kp: 2.726470514829904, kd: 0.07152472808856127}
      stance_ankle: {kp: 34.45699170222727, kd: 0.47652835498782514}
      swing_ankle: {kp: 6.6688491037744875, kd: 0.4520836775548344}
      hip_adduction: {kp: 15.579194372650383, kd: 1.0855219495222752}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14008211241191007, phi_a_st: 0.06849903749253745, dphi_b: -0.15152739057497844, dphi_k_st: 0.0608730433917506, dphi_k_sw: 0.10652308111224476, dphi_a_st: -0.08618272176528749, bias: -0.2224568864821196}
      inter_leg: {phi_t_st: 0.16767167185997886, phi_il: 0.04987626328283487, phi_k_st: 0.02461630686640762, phi_k_sw: -0.05310223837377056, phi_a_st: 0.00890742906773545, dphi_il: -0.23849888211142847, bias: 0.7065744351243327}
      stance_knee: {phi_k_st: -0.11393972144980741, dphi_k_st: 0.043449168323208054, bias: 0.10776906325419483}
      swing_knee: {phi_k_sw: 0.07229291995909146, dphi_k_sw: -0.033724093137952466, bias: -0.10003502178520104}
      stance_ankle: {phi_b: -0.044150395847326294, phi_k_st: -0.059821607426936894, phi_a_st: 0.15651952200576302, phi_a_sw: 0.12570232183451505, dphi_t_st: 0.028801629768744424, dphi_il: 0.04275286279195613, dphi_k_st: -0.15751202715977144, dphi_a_st: 0.008324592366467438, dphi_a_sw: 0.03949746069871264, bias: -0.4022954203453561}
      swing_ankle: {phi_a_sw: -0.10788174079242205, dphi_a_sw: 0.0692057468389087, bias: -0.01575140301038568}
      hip_adduction: {phi_a_st: 0.0629023030228328, dphi_a_st: 0.13922603650106744, phi_roll: -0.03583382400119567, phi_yaw: -0.08949803866883675, phi_add: 0.043281553081634866, dphi_roll: 0.2996684545805988, dphi_yaw: 0.06079815919335346, dphi_add: 0.021811686599866178, bias: 0.1814481927890754}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9696877059281597, inter_leg: 1.14970290550093, stance_knee: 0.9834637560498941, swing_knee: 1.0223988760511227, stance_ankle: 0.9981016699166972, swing_ankle: 0.990376587577218, hip_adduction: 1.0039928153378412}
    pd_gains:
      upper_body: {kp: 36.834223587970996, kd: 1.0812493026294137}
      inter_leg: {kp: 28.08403425705207, kd: 0.22923605102262493}
      stance_knee: {kp: 39.64569661517344, kd: 1.2742357075174837}
      swing_knee: {kp: 2.6811761495423863, kd: 0.09851245645632654}
      stance_ankle: {kp: 34.42990152874262, kd: 0.4780866461353772}
      swing_ankle: {kp: 6.685552540270663, kd: 0.44979759033638694}
      hip_adduction: {kp: 15.579098429325535, kd: 1.090731442049843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10793086541658417, phi_a_st: 0.09501442867724277, dphi_b: -0.1267763407759474, dphi_k_st: 0.07250544671557424, dphi_k_sw: 0.10382329931300822, dphi_a_st: -0.08966247851308207, bias: -0.2187564336596627}
      inter_leg: {phi_t_st: 0.17316718075021875, phi_il: 0.09069782136197108, phi_k_st: 0.03712763683201582, phi_k_sw: -0.07936828144380731, phi_a_st: -3.913300425496206e-05, dphi_il: -0.25971978686763153, bias: 0.7172246170010848}
      stance_knee: {phi_k_st: -0.11065482766681219, dphi_k_st: 0.06906414859795913, bias: 0.11639471023430177}
      swing_knee: {phi_k_sw: 0.12347607082112527, dphi_k_sw: -0.09071343995178913, bias: -0.08215207352934331}
      stance_ankle: {phi_b: -0.018319555019640495, phi_k_st: -0.07889167191276203, phi_a_st: 0.15744692052940365, phi_a_sw: 0.11935577731092528, dphi_t_st: 0.03737804644824673, dphi_il: 0.0793207162771152, dphi_k_st: -0.16271808164474577, dphi_a_st: -0.006593546465718318, dphi_a_sw: 0.04768029850250309, bias: -0.41663568962983905}
      swing_ankle: {phi_a_sw: -0.05547269811301775, dphi_a_sw: 0.059105153685383924, bias: -0.034309085635257}
      hip_adduction: {phi_a_st: 0.02754924734690469, dphi_a_st: 0.02914150124655658, phi_roll: -0.03555052327335881, phi_yaw: -0.08085523734657005, phi_add: 0.1050148476622018, dphi_roll: 0.2671857500123139, dphi_yaw: 0.06781163957824529, dphi_add: -0.006506780380920292, bias: 0.15889155910458955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92842835206034, inter_leg: 1.1547220997901146, stance_knee: 0.9669047559275835, swing_knee: 1.05780375388027, stance_ankle: 1.0226264004221324, swing_ankle: 0.991238507094806, hip_adduction: 1.01358700960518}
    pd_gains:
      upper_body: {kp: 36.852704040951075, kd: 1.0541396803121665}
      inter_leg: {kp: 28.100090094300423, kd: 0.2515977043048314}
      stance_knee: {kp: 39.65249137865645, kd: 1.2604955398475555}
      swing_knee: {kp: 2.6807362670941624, kd: 0.09177927024625654}
      stance_ankle: {kp: 34.458810094370136, kd: 0.47104690831706936}
      swing_ankle: {kp: 6.684421845104865, kd: 0.4558968619279637}
      hip_adduction: {kp: 15.580894303954613, kd: 1.0872802362214005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1174988705192171, phi_a_st: 0.08225005243803057, dphi_b: -0.11875025066477955, dphi_k_st: 0.09344471368768496, dphi_k_sw: 0.09618937242680836, dphi_a_st: -0.08895377624621913, bias: -0.23762525793686468}
      inter_leg: {phi_t_st: 0.17398595422353919, phi_il: 0.07202608301102231, phi_k_st: 0.023162433741195962, phi_k_sw: -0.05522828176192229, phi_a_st: -0.0019467584333049718, dphi_il: -0.24242599665048978, bias: 0.7140734513973125}
      stance_knee: {phi_k_st: -0.11879404458539755, dphi_k_st: 0.0437420142235822, bias: 0.10474588218266075}
      swing_knee: {phi_k_sw: 0.09111057697408342, dphi_k_sw: -0.032177459545842085, bias: -0.09389810825736726}
      stance_ankle: {phi_b: -0.040364840317020916, phi_k_st: -0.07148929814420812, phi_a_st: 0.15085132156115152, phi_a_sw: 0.12418767561877399, dphi_t_st: 0.027306280321832195, dphi_il: 0.04423053046256981, dphi_k_st: -0.15388413791896233, dphi_a_st: 0.010965259379347688, dphi_a_sw: 0.04664821545282034, bias: -0.39720199244248877}
      swing_ankle: {phi_a_sw: -0.10351086930815526, dphi_a_sw: 0.038251366916651305, bias: -0.015246443651636046}
      hip_adduction: {phi_a_st: 0.05531616860177965, dphi_a_st: 0.049581655202677447, phi_roll: -0.03558357993689038, phi_yaw: -0.09091226560468953, phi_add: 0.09330176444878482, dphi_roll: 0.3084604730613686, dphi_yaw: 0.06092008069382684, dphi_add: 0.007122916779023084, bias: 0.1607068914322012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9271399728624367, inter_leg: 1.123882993518566, stance_knee: 0.9904468773084725, swing_knee: 1.041238524988754, stance_ankle: 0.9734953323754656, swing_ankle: 0.98041043332648, hip_adduction: 1.0088492541581953}
    pd_gains:
      upper_body: {kp: 36.82232813761025, kd: 1.098771319360194}
      inter_leg: {kp: 28.09590463673913, kd: 0.2977076163682496}
      stance_knee: {kp: 39.647640376688564, kd: 1.2745107314454363}
      swing_knee: {kp: 2.6865309292532125, kd: 0.08188602826465682}
      stance_ankle: {kp: 34.42519919015807, kd: 0.46745138117944096}
      swing_ankle: {kp: 6.7037650831119056, kd: 0.4497065221711773}
      hip_adduction: {kp: 15.601323205549166, kd: 1.1090649012014362}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11026238538782816, phi_a_st: 0.07152591756349355, dphi_b: -0.15298715905828064, dphi_k_st: 0.04517375059455775, dphi_k_sw: 0.10018414208866272, dphi_a_st: -0.07572046061849069, bias: -0.2358214699467302}
      inter_leg: {phi_t_st: 0.1387244867600305, phi_il: 0.062440547598950506, phi_k_st: 0.02791236428695114, phi_k_sw: -0.06312831708604043, phi_a_st: 0.013856692122682772, dphi_il: -0.24006149516794995, bias: 0.7245757628205561}
      stance_knee: {phi_k_st: -0.12191860786927006, dphi_k_st: 0.05547090155369799, bias: 0.1350189987715334}
      swing_knee: {phi_k_sw: 0.0949876747490733, dphi_k_sw: -0.08095085943928818, bias: -0.0760932389812602}
      stance_ankle: {phi_b: -0.02707775895766868, phi_k_st: -0.0615847356250307, phi_a_st: 0.1564738390212729, phi_a_sw: 0.13533085916809112, dphi_t_st: 0.03269297863709707, dphi_il: 0.07094129969241675, dphi_k_st: -0.1635530365199164, dphi_a_st: 0.015124001340695154, dphi_a_sw: 0.053956543664489265, bias: -0.41130118257413895}
      swing_ankle: {phi_a_sw: -0.07286937898494737, dphi_a_sw: 0.04357410249423152, bias: -0.020627751609795984}
      hip_adduction: {phi_a_st: 0.029655875851641166, dphi_a_st: 0.05351557190130702, phi_roll: -0.004613466229035872, phi_yaw: -0.09946555902032607, phi_add: 0.07962161964842542, dphi_roll: 0.30502695609254876, dphi_yaw: 0.04796772052723804, dphi_add: 0.01952482092504699, bias: 0.18092405012985743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9604462288726334, inter_leg: 1.1278374481706377, stance_knee: 1.004594836889592, swing_knee: 1.0295815993361745, stance_ankle: 1.0360351439219446, swing_ankle: 0.9710827262214937, hip_adduction: 1.0205324390061368}
    pd_gains:
      upper_body: {kp: 36.84767211005496, kd: 1.0819655474757486}
      inter_leg: {kp: 28.093753318434906, kd: 0.26456456763672653}
      stance_knee: {kp: 39.66147170007569, kd: 1.2607927044435163}
      swing_knee: {kp: 2.7073973978420898, kd: 0.06609547871627926}
      stance_ankle: {kp: 34.39382565538185, kd: 0.43106803435742325}
      swing_ankle: {kp: 6.694931440557705, kd: 0.406984136069825}
      hip_adduction: {kp: 15.572987346314598, kd: 1.0609417415123714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13812670646252495, phi_a_st: 0.08373407137502772, dphi_b: -0.13270378702773744, dphi_k_st: 0.07919800235970256, dphi_k_sw: 0.08898756324474202, dphi_a_st: -0.07602780478588395, bias: -0.22640097435436143}
      inter_leg: {phi_t_st: 0.14081127170306026, phi_il: 0.06436167010048988, phi_k_st: 0.023574091903460326, phi_k_sw: -0.049246892577459976, phi_a_st: 0.02428136216004783, dphi_il: -0.23750331734215327, bias: 0.7164696044112037}
      stance_knee: {phi_k_st: -0.13137854404185212, dphi_k_st: 0.04630471018453997, bias: 0.1084201629574208}
      swing_knee: {phi_k_sw: 0.08487520600045939, dphi_k_sw: -0.05408009916998251, bias: -0.1096045351820348}
      stance_ankle: {phi_b: -0.010306928642949716, phi_k_st: -0.05423532658875439, phi_a_st: 0.1630705430455806, phi_a_sw: 0.1352982703124431, dphi_t_st: 0.04652663801990866, dphi_il: 0.07221636869813897, dphi_k_st: -0.14614406562730795, dphi_a_st: -0.009854732748739181, dphi_a_sw: 0.03392290376012473, bias: -0.4001717618765126}
      swing_ankle: {phi_a_sw: -0.040052313979837065, dphi_a_sw: 0.07556825353709783, bias: -0.01525190706653374}
      hip_adduction: {phi_a_st: 0.06903349943749167, dphi_a_st: 0.08375300667087851, phi_roll: -0.005796114005109345, phi_yaw: -0.09369285398962988, phi_add: 0.10205624158011417, dphi_roll: 0.2590819819266158, dphi_yaw: 0.05316337095899261, dphi_add: 0.03129757956069581, bias: 0.1826594934242332}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232574948137668, inter_leg: 1.1013077861607636, stance_knee: 0.9843223852860874, swing_knee: 1.0622360003107245, stance_ankle: 0.9768597977237702, swing_ankle: 0.9764764330134008, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.829624418622345, kd: 1.0717806353509962}
      inter_leg: {kp: 28.070908663116263, kd: 0.2619120295428422}
      stance_knee: {kp: 39.63911788876336, kd: 1.295040256946789}
      swing_knee: {kp: 2.6800281043223255, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.438860419153166, kd: 0.46003588271145657}
      swing_ankle: {kp: 6.680643482730796, kd: 0.45139711515120756}
      hip_adduction: {kp: 15.5633973248354, kd: 1.1108104282348168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14856603725619555, phi_a_st: 0.08889479298125477, dphi_b: -0.14443711524304317, dphi_k_st: 0.06437765750586309, dphi_k_sw: 0.10466038086998918, dphi_a_st: -0.08783941526624611, bias: -0.23192189851072914}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.06969148605060742, phi_k_st: 0.031150483095531145, phi_k_sw: -0.06615457687037452, phi_a_st: 0.003155823951546113, dphi_il: -0.24291304316825377, bias: 0.7164844166899567}
      stance_knee: {phi_k_st: -0.1288751190032573, dphi_k_st: 0.039582097505484214, bias: 0.11366279004749219}
      swing_knee: {phi_k_sw: 0.08710521820573111, dphi_k_sw: -0.07583307457508964, bias: -0.08378301646914918}
      stance_ankle: {phi_b: -0.027611443383551818, phi_k_st: -0.059345220493866375, phi_a_st: 0.14244862074536793, phi_a_sw: 0.1309144639110211, dphi_t_st: 0.02776482771373361, dphi_il: 0.056455443612224036, dphi_k_st: -0.16204094029789148, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.05048796662657802, bias: -0.40520574717475233}
      swing_ankle: {phi_a_sw: -0.11313985282452732, dphi_a_sw: 0.05839595632139421, bias: -0.02570246208270481}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.12223256812915029, phi_roll: -0.0007121917062652932, phi_yaw: -0.09195845393660053, phi_add: 0.08124409776253382, dphi_roll: 0.3160889035998861, dphi_yaw: 0.06972399661707372, dphi_add: 0.04585353571935154, bias: 0.15427671951467398}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9780731912181804, inter_leg: 1.1365195011917595, stance_knee: 0.9753180982735459, swing_knee: 1.0468066348834133, stance_ankle: 0.9610417446668099, swing_ankle: 0.969261168096039, hip_adduction: 0.9881422913118424}
    pd_gains:
      upper_body: {kp: 36.82412960768379, kd: 1.0863232545735249}
      inter_leg: {kp: 28.08893445698926, kd: 0.2595570483451581}
      stance_knee: {kp: 39.631702650014745, kd: 1.2604234009985305}
      swing_knee: {kp: 2.6749108536432553, kd: 0.07891749225901408}
      stance_ankle: {kp: 34.43559924982749, kd: 0.4638874221208278}
      swing_ankle: {kp: 6.685901116989295, kd: 0.4260354580343553}
      hip_adduction: {kp: 15.574360715168512, kd: 1.110960725165132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14024519187727616, phi_a_st: 0.11468538802955819, dphi_b: -0.13661307758482072, dphi_k_st: 0.0472758925844091, dphi_k_sw: 0.0988300953634112, dphi_a_st: -0.07138978239023318, bias: -0.2198348949223854}
      inter_leg: {phi_t_st: 0.1822957774101351, phi_il: 0.07182665688997125, phi_k_st: 0.01414386966066898, phi_k_sw: -0.058243954074707005, phi_a_st: 0.003134613392446669, dphi_il: -0.23915244476004446, bias: 0.7170827389889005}
      stance_knee: {phi_k_st: -0.13437270884285624, dphi_k_st: 0.07431966951385909, bias: 0.12163457038051344}
      swing_knee: {phi_k_sw: 0.08334248459959627, dphi_k_sw: -0.07578776274445312, bias: -0.08109493644899884}
      stance_ankle: {phi_b: -0.004471093826657705, phi_k_st: -0.05075308856986574, phi_a_st: 0.1687124456515589, phi_a_sw: 0.14368551490632941, dphi_t_st: 0.04902354748949659, dphi_il: 0.07036804478508893, dphi_k_st: -0.17424325111621428, dphi_a_st: -0.0078076826262505235, dphi_a_sw: 0.05573833050522959, bias: -0.40437283254730344}
      swing_ankle: {phi_a_sw: -0.057533894844932154, dphi_a_sw: 0.03355742350655764, bias: -0.021908571561000272}
      hip_adduction: {phi_a_st: 0.06796519738513075, dphi_a_st: 0.12435619295524543, phi_roll: -0.027337828006768025, phi_yaw: -0.08019293985934882, phi_add: 0.08516477359824708, dphi_roll: 0.3038686293544726, dphi_yaw: 0.04841804211436549, dphi_add: 0.044206055407737185, bias: 0.157320507688305}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9651376864403932, inter_leg: 1.1246356888498963, stance_knee: 0.9967609888454738, swing_knee: 1.0493417404794332, stance_ankle: 0.9674071161769097, swing_ankle: 0.9802761701143353, hip_adduction: 1.0686275452729121}
    pd_gains:
      upper_body: {kp: 36.84732715175889, kd: 1.090414423549295}
      inter_leg: {kp: 28.06972130574527, kd: 0.26513667421602033}
      stance_knee: {kp: 39.65813076559634, kd: 1.2657932400082992}
      swing_knee: {kp: 2.7021921020456414, kd: 0.07459138682373234}
      stance_ankle: {kp: 34.42916684514639, kd: 0.46121482800051666}
      swing_ankle: {kp: 6.703956397119596, kd: 0.4270520895758381}
      hip_adduction: {kp: 15.563215302664858, kd: 1.1045703503937092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13891588799841348, phi_a_st: 0.09284229482694172, dphi_b: -0.15018809157737753, dphi_k_st: 0.08497388101545748, dphi_k_sw: 0.08652494668155332, dphi_a_st: -0.06022741041392828, bias: -0.21803962768204932}
      inter_leg: {phi_t_st: 0.15677214040114232, phi_il: 0.04626268160101061, phi_k_st: 0.018334843619934274, phi_k_sw: -0.052680079012296835, phi_a_st: 0.019464501087100627, dphi_il: -0.25275751204118946, bias: 0.7430530768167228}
      stance_knee: {phi_k_st: -0.1397049139581003, dphi_k_st: 0.058892649568706296, bias: 0.11972354168614249}
      swing_knee: {phi_k_sw: 0.08966095930975668, dphi_k_sw: -0.016051338084298792, bias: -0.10023305042725753}
      stance_ankle: {phi_b: -0.0480709481668798, phi_k_st: -0.05302127378954015, phi_a_st: 0.19623900129166857, phi_a_sw: 0.13763106664494512, dphi_t_st: 0.051830716636870985, dphi_il: 0.06508110809024442, dphi_k_st: -0.14954748683638058, dphi_a_st: 0.019123873010160837, dphi_a_sw: 0.03271572131275872, bias: -0.4129214810821784}
      swing_ankle: {phi_a_sw: -0.07935091054346498, dphi_a_sw: 0.06250849786325724, bias: -0.006187576579166321}
      hip_adduction: {phi_a_st: 0.06760390508554741, dphi_a_st: 0.05167795953780013, phi_roll: -0.021999938539149135, phi_yaw: -0.09092256067441637, phi_add: 0.09929555947630127, dphi_roll: 0.31467603734362215, dphi_yaw: 0.05780555703092739, dphi_add: 0.033261237957595245, bias: 0.18217289148029883}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.915910620111642, inter_leg: 1.1180030916386943, stance_knee: 0.977639437972844, swing_knee: 1.0458608078018972, stance_ankle: 0.9920328319188095, swing_ankle: 0.9806279380560528, hip_adduction: 1.071361216563376}
    pd_gains:
      upper_body: {kp: 36.848553065883934, kd: 1.0859135530931032}
      inter_leg: {kp: 28.072750056682334, kd: 0.25899231226094405}
      stance_knee: {kp: 39.64948077336358, kd: 1.3024100436559842}
      swing_knee: {kp: 2.6788263509662302, kd: 0.06899938514096343}
      stance_ankle: {kp: 34.426686746141854, kd: 0.45627434505164505}
      swing_ankle: {kp: 6.701288184431893, kd: 0.4188351025387539}
      hip_adduction: {kp: 15.57332361026682, kd: 1.10083128531966}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12807151474246273, phi_a_st: 0.0843414600419412, dphi_b: -0.14053994818183335, dphi_k_st: 0.0723318394509127, dphi_k_sw: 0.10335644537921333, dphi_a_st: -0.07093801116157107, bias: -0.2259533833078414}
      inter_leg: {phi_t_st: 0.14437629631852839, phi_il: 0.05290051861444796, phi_k_st: 0.011632717617083791, phi_k_sw: -0.0633768720261519, phi_a_st: 0.0034243419670882836, dphi_il: -0.2546441854194793, bias: 0.7061936267633233}
      stance_knee: {phi_k_st: -0.11842273910193474, dphi_k_st: 0.06581779189572856, bias: 0.10217981833951134}
      swing_knee: {phi_k_sw: 0.094483351046695, dphi_k_sw: -0.07698628849580266, bias: -0.09350227362497555}
      stance_ankle: {phi_b: -0.03339163105187805, phi_k_st: -0.05513481778745927, phi_a_st: 0.15298106387815763, phi_a_sw: 0.13208080297646016, dphi_t_st: 0.04885950751630837, dphi_il: 0.08719277986401583, dphi_k_st: -0.16161348440540454, dphi_a_st: -0.020114205251158854, dphi_a_sw: 0.040876270547256406, bias: -0.4080691356420089}
      swing_ankle: {phi_a_sw: -0.08913057370505834, dphi_a_sw: 0.05564170094208576, bias: -0.021038286924333148}
      hip_adduction: {phi_a_st: 0.07549803349161943, dphi_a_st: 0.041290822655218946, phi_roll: -0.0041298225837316516, phi_yaw: -0.0964833968556855, phi_add: 0.09325380344280779, dphi_roll: 0.30229508850080156, dphi_yaw: 0.06368880079790577, dphi_add: 0.035371989425214995, bias: 0.15748161060925234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253892102424568, inter_leg: 1.1104730649865413, stance_knee: 0.9732859095880436, swing_knee: 1.0501069097346238, stance_ankle: 0.9856873295802695, swing_ankle: 0.9683494919793205, hip_adduction: 1.0680519024354997}
    pd_gains:
      upper_body: {kp: 36.853809046298984, kd: 1.078468215138644}
      inter_leg: {kp: 28.090176828336084, kd: 0.25659589373211067}
      stance_knee: {kp: 39.65371052055281, kd: 1.2899722753184921}
      swing_knee: {kp: 2.6793089968216997, kd: 0.0709140298788097}
      stance_ankle: {kp: 34.434213759684305, kd: 0.4658689627459381}
      swing_ankle: {kp: 6.7150198151762215, kd: 0.42889244889088946}
      hip_adduction: {kp: 15.568523915713968, kd: 1.0656251001015506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13812547440848633, phi_a_st: 0.08484585763016722, dphi_b: -0.1451102675696139, dphi_k_st: 0.07622059397235514, dphi_k_sw: 0.10188261580793463, dphi_a_st: -0.05457876772978549, bias: -0.22619105507695947}
      inter_leg: {phi_t_st: 0.1490346922708337, phi_il: 0.06814800723552508, phi_k_st: 0.020310901468481954, phi_k_sw: -0.06359983657973105, phi_a_st: -4.334520393575389e-06, dphi_il: -0.25015544770553044, bias: 0.7378511958242102}
      stance_knee: {phi_k_st: -0.1194134492982799, dphi_k_st: 0.028124371822172717, bias: 0.10367265477421275}
      swing_knee: {phi_k_sw: 0.08600721171408089, dphi_k_sw: -0.047757072077655977, bias: -0.08781106667093733}
      stance_ankle: {phi_b: -0.034549456326333834, phi_k_st: -0.05540501224666905, phi_a_st: 0.19431185099620848, phi_a_sw: 0.1288059640335314, dphi_t_st: 0.05413254059771394, dphi_il: 0.07637863581844148, dphi_k_st: -0.15885584852592557, dphi_a_st: -0.02230328178718245, dphi_a_sw: 0.04086143849064464, bias: -0.41461951568170063}
      swing_ankle: {phi_a_sw: -0.08523466648928622, dphi_a_sw: 0.03534114296474056, bias: -0.015895589067962828}
      hip_adduction: {phi_a_st: 0.08178049474024189, dphi_a_st: 0.047485364114700876, phi_roll: 0.0025774312388669894, phi_yaw: -0.10227449476081726, phi_add: 0.08529362344321054, dphi_roll: 0.2563405985085612, dphi_yaw: 0.0674366832046142, dphi_add: 0.057759730983403076, bias: 0.18195641564407766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9249809257097452, inter_leg: 1.143421954632972, stance_knee: 1.0076262400596907, swing_knee: 1.0537801099256079, stance_ankle: 0.9708759008987135, swing_ankle: 0.9641499387183725, hip_adduction: 1.0115088706814361}
    pd_gains:
      upper_body: {kp: 36.83510062728123, kd: 1.092376665651537}
      inter_leg: {kp: 28.079089991053234, kd: 0.26670564266927343}
      stance_knee: {kp: 39.65607757917926, kd: 1.2652755116893768}
      swing_knee: {kp: 2.688504926924016, kd: 0.09152646417853295}
      stance_ankle: {kp: 34.39445321218423, kd: 0.4383266709739089}
      swing_ankle: {kp: 6.685185310971769, kd: 0.4531643675281254}
      hip_adduction: {kp: 15.562963015126732, kd: 1.058980898095611}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13789506215509711, phi_a_st: 0.08867941284569612, dphi_b: -0.14698921597775955, dphi_k_st: 0.08123210668858735, dphi_k_sw: 0.08698693338193712, dphi_a_st: -0.05586447597376302, bias: -0.21521746412413123}
      inter_leg: {phi_t_st: 0.14168827815058252, phi_il: 0.08376045556058656, phi_k_st: 0.016244485992796938, phi_k_sw: -0.06135603958027875, phi_a_st: 0.02903042729547991, dphi_il: -0.23315135082412156, bias: 0.7414409490590688}
      stance_knee: {phi_k_st: -0.11393782487876011, dphi_k_st: 0.046818292161981696, bias: 0.12410118822300407}
      swing_knee: {phi_k_sw: 0.08211487079465556, dphi_k_sw: -0.04578668067566092, bias: -0.07261003936959595}
      stance_ankle: {phi_b: -0.040487265253997554, phi_k_st: -0.057217348551802494, phi_a_st: 0.18748485364304202, phi_a_sw: 0.12446915834069365, dphi_t_st: 0.052952825054931, dphi_il: 0.07392271207088727, dphi_k_st: -0.17020342840049488, dphi_a_st: 1.7904296900433068e-07, dphi_a_sw: 0.04597383347761478, bias: -0.41237492418545574}
      swing_ankle: {phi_a_sw: -0.05179675211449556, dphi_a_sw: 0.029427384385022445, bias: -0.03544077853079217}
      hip_adduction: {phi_a_st: 0.014417573334574385, dphi_a_st: 0.08347370554937635, phi_roll: -0.029184172690794735, phi_yaw: -0.06891977269453714, phi_add: 0.1048292077307194, dphi_roll: 0.2608302873446709, dphi_yaw: 0.056284630935271036, dphi_add: 0.05261430422805007, bias: 0.18166560899911743}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9225693203737491, inter_leg: 1.1055389941218556, stance_knee: 0.9757396411896008, swing_knee: 1.0470229923709289, stance_ankle: 0.9943094996415687, swing_ankle: 0.9748073482576192, hip_adduction: 1.0744369625864028}
    pd_gains:
      upper_body: {kp: 36.81546669146526, kd: 1.0746310591355523}
      inter_leg: {kp: 28.07527362812752, kd: 0.29902183357322754}
      stance_knee: {kp: 39.65085795367314, kd: 1.2655603609165251}
      swing_knee: {kp: 2.6848447614206856, kd: 0.06192199533846535}
      stance_ankle: {kp: 34.42744918382583, kd: 0.47139825746702585}
      swing_ankle: {kp: 6.688069676365917, kd: 0.42975740900328396}
      hip_adduction: {kp: 15.597107608433232, kd: 1.1039055835654545}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11779265867630356, phi_a_st: 0.08491190091341345, dphi_b: -0.1570476153620035, dphi_k_st: 0.05536390911583397, dphi_k_sw: 0.09926812248539806, dphi_a_st: -0.09996079580738347, bias: -0.22254317858596684}
      inter_leg: {phi_t_st: 0.1353164725865685, phi_il: 0.06927624168864602, phi_k_st: 0.02743198853175816, phi_k_sw: -0.07065302736391216, phi_a_st: 0.01629655500019394, dphi_il: -0.24964407174083264, bias: 0.7178861527752609}
      stance_knee: {phi_k_st: -0.1294210745817055, dphi_k_st: 0.06791327972423854, bias: 0.1338231808456115}
      swing_knee: {phi_k_sw: 0.0936325831184259, dphi_k_sw: -0.0182179171197315, bias: -0.0927929832442248}
      stance_ankle: {phi_b: -0.05474717969242565, phi_k_st: -0.0665182283592069, phi_a_st: 0.1516196265519512, phi_a_sw: 0.13602558323014424, dphi_t_st: 0.035186197463267996, dphi_il: 0.05486178300103143, dphi_k_st: -0.1606514622929412, dphi_a_st: 0.008329141521434847, dphi_a_sw: 0.023462457552727314, bias: -0.41177350264146956}
      swing_ankle: {phi_a_sw: -0.06914236842836922, dphi_a_sw: 0.04578417510540137, bias: -0.01657844543674854}
      hip_adduction: {phi_a_st: 0.03371982967345176, dphi_a_st: 0.0614113784463697, phi_roll: -0.009967081741888487, phi_yaw: -0.08825045931336366, phi_add: 0.08434350671405247, dphi_roll: 0.30040603310288644, dphi_yaw: 0.063126355824951, dphi_add: 0.04910469812393157, bias: 0.19665565469183863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253892102424568, inter_leg: 1.1321639861039634, stance_knee: 1.0091556324319289, swing_knee: 1.0501069097346238, stance_ankle: 0.9856873295802695, swing_ankle: 0.9770559708567742, hip_adduction: 1.0680519024354997}
    pd_gains:
      upper_body: {kp: 36.846895258786645, kd: 1.078468215138644}
      inter_leg: {kp: 28.090176828336084, kd: 0.25659589373211067}
      stance_knee: {kp: 39.65312753255735, kd: 1.265480947747178}
      swing_knee: {kp: 2.6793089968216997, kd: 0.0709140298788097}
      stance_ankle: {kp: 34.39409331071712, kd: 0.42410663527523057}
      swing_ankle: {kp: 6.7150198151762215, kd: 0.4340213242611435}
      hip_adduction: {kp: 15.56628501732227, kd: 1.1070440185193193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13881237682691566, phi_a_st: 0.08484585763016722, dphi_b: -0.1405849278146571, dphi_k_st: 0.06432561669850781, dphi_k_sw: 0.08672862058717902, dphi_a_st: -0.07898807659979341, bias: -0.2397646695665818}
      inter_leg: {phi_t_st: 0.15634567673162697, phi_il: 0.05807583133526257, phi_k_st: 0.020424067648030297, phi_k_sw: -0.06359983657973105, phi_a_st: 0.020970403051468942, dphi_il: -0.25015544770553044, bias: 0.7378511958242102}
      stance_knee: {phi_k_st: -0.14049063681051607, dphi_k_st: 0.07073415429661546, bias: 0.11082604403996947}
      swing_knee: {phi_k_sw: 0.08600721171408089, dphi_k_sw: -0.047757072077655977, bias: -0.10517421402696632}
      stance_ankle: {phi_b: -0.034549456326333834, phi_k_st: -0.05540501224666905, phi_a_st: 0.19431185099620848, phi_a_sw: 0.13293319322889358, dphi_t_st: 0.05413254059771394, dphi_il: 0.07637863581844148, dphi_k_st: -0.15885584852592557, dphi_a_st: -0.01896629456261778, dphi_a_sw: 0.04583304663952312, bias: -0.41461951568170063}
      swing_ankle: {phi_a_sw: -0.08523466648928622, dphi_a_sw: 0.03534114296474056, bias: -0.016592029123339843}
      hip_adduction: {phi_a_st: 0.06324258246955894, dphi_a_st: 0.050328709985051304, phi_roll: 0.0025774312388669894, phi_yaw: -0.09133719353786601, phi_add: 0.10688633235531367, dphi_roll: 0.2563405985085612, dphi_yaw: 0.0674366832046142, dphi_add: 0.057759730983403076, bias: 0.18195641564407766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9584902791579224, inter_leg: 1.1364145382169477, stance_knee: 0.9942396029017276, swing_knee: 1.0537813624871888, stance_ankle: 1.0243459830002566, swing_ankle: 0.9813014104423554, hip_adduction: 1.0308821959206482}
    pd_gains:
      upper_body: {kp: 36.84427131465107, kd: 1.0285407969623277}
      inter_leg: {kp: 28.026401810264662, kd: 0.25619313282870837}
      stance_knee: {kp: 39.61017467432515, kd: 1.2361137143098222}
      swing_knee: {kp: 2.6870303771426025, kd: 0.0400219899876479}
      stance_ankle: {kp: 34.43304554640401, kd: 0.46690654874750215}
      swing_ankle: {kp: 6.689199032404121, kd: 0.41094225282568175}
      hip_adduction: {kp: 15.619962360527389, kd: 1.081447622537928}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15755404003004722, phi_a_st: 0.08501944023562355, dphi_b: -0.16259682796655947, dphi_k_st: 0.08772831429084656, dphi_k_sw: 0.08951732192104164, dphi_a_st: -0.059374031784696094, bias: -0.2281714326420536}
      inter_leg: {phi_t_st: 0.15474170520581423, phi_il: 0.051532371342282314, phi_k_st: 0.01804905556142379, phi_k_sw: -0.04170210148986171, phi_a_st: 0.022967319388707833, dphi_il: -0.2565229334929674, bias: 0.7129294381545666}
      stance_knee: {phi_k_st: -0.11557891902816465, dphi_k_st: 0.04909694115328261, bias: 0.10511895595356707}
      swing_knee: {phi_k_sw: 0.07403309228355416, dphi_k_sw: -0.004652095624115876, bias: -0.1090535593359648}
      stance_ankle: {phi_b: -0.02836238640390954, phi_k_st: -0.048128479992444725, phi_a_st: 0.17200613919155772, phi_a_sw: 0.12955002288439332, dphi_t_st: 0.03721015266522202, dphi_il: 0.0480547329745232, dphi_k_st: -0.13185446905012288, dphi_a_st: 0.004108246637293285, dphi_a_sw: 0.02959086859589477, bias: -0.41679023878931976}
      swing_ankle: {phi_a_sw: -0.06688067608241638, dphi_a_sw: 0.06249353183822872, bias: -0.03958729304793044}
      hip_adduction: {phi_a_st: 0.05051821778633918, dphi_a_st: 0.048603164342563766, phi_roll: -0.011989840483346876, phi_yaw: -0.07190555813349736, phi_add: 0.0558767468858197, dphi_roll: 0.2702121933021062, dphi_yaw: 0.07186087329103799, dphi_add: 0.053689600709883836, bias: 0.1765375341570411}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9219308683823229, inter_leg: 1.126553478862809, stance_knee: 0.9728526424326778, swing_knee: 1.0656879705016118, stance_ankle: 0.9873274687254454, swing_ankle: 0.9973655622568091, hip_adduction: 1.014813023364278}
    pd_gains:
      upper_body: {kp: 36.84643097134533, kd: 1.0791699862386728}
      inter_leg: {kp: 28.074367409145793, kd: 0.25071523907603777}
      stance_knee: {kp: 39.65007660598939, kd: 1.2640301125386761}
      swing_knee: {kp: 2.681219596475699, kd: 0.07047681792053412}
      stance_ankle: {kp: 34.4426662352546, kd: 0.46832223822903596}
      swing_ankle: {kp: 6.684997460814166, kd: 0.45612189991458907}
      hip_adduction: {kp: 15.582717741825183, kd: 1.0968685313594861}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1139347962632926, phi_a_st: 0.09039324775623386, dphi_b: -0.1189921890048543, dphi_k_st: 0.08455121945687513, dphi_k_sw: 0.10037577104760127, dphi_a_st: -0.07090739377527805, bias: -0.2215558395757721}
      inter_leg: {phi_t_st: 0.15102988658213373, phi_il: 0.04791251286987232, phi_k_st: 0.02921701656889714, phi_k_sw: -0.05777013185423978, phi_a_st: -0.006035591058732404, dphi_il: -0.2630251226966696, bias: 0.7235692823225062}
      stance_knee: {phi_k_st: -0.13523419226718317, dphi_k_st: 0.012312761361756113, bias: 0.116683742012656}
      swing_knee: {phi_k_sw: 0.08354629239387941, dphi_k_sw: -0.02170771136003269, bias: -0.10709390016982735}
      stance_ankle: {phi_b: -0.028409623785770742, phi_k_st: -0.042399500846267243, phi_a_st: 0.15840782821411872, phi_a_sw: 0.12106761514945105, dphi_t_st: 0.06615741861308641, dphi_il: 0.07994413493476843, dphi_k_st: -0.18039277775894708, dphi_a_st: 0.004296474468433904, dphi_a_sw: 0.06559719670469524, bias: -0.41370383145815426}
      swing_ankle: {phi_a_sw: -0.09939012084260557, dphi_a_sw: 0.0472760259034554, bias: -0.022179617416990184}
      hip_adduction: {phi_a_st: 0.031837092337110566, dphi_a_st: 0.11517715638361892, phi_roll: -0.007437133337831636, phi_yaw: -0.08513024401118485, phi_add: 0.0994505770153709, dphi_roll: 0.26642867147749866, dphi_yaw: 0.045418921432272934, dphi_add: 0.018072185119427712, bias: 0.15711388006246696}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9931178268482734, inter_leg: 1.1527316086102082, stance_knee: 0.9608971900243636, swing_knee: 1.0529460780900295, stance_ankle: 1.0265301093258372, swing_ankle: 1.004160420089156, hip_adduction: 1.0151811514844855}
    pd_gains:
      upper_body: {kp: 36.83792835712397, kd: 1.0763746547486062}
      inter_leg: {kp: 28.08853969405938, kd: 0.24136590716998782}
      stance_knee: {kp: 39.631955865701144, kd: 1.276572824915274}
      swing_knee: {kp: 2.7024220803673558, kd: 0.07139037835366328}
      stance_ankle: {kp: 34.421588252538164, kd: 0.45626222664809796}
      swing_ankle: {kp: 6.674236418556828, kd: 0.43488935336574175}
      hip_adduction: {kp: 15.581083739605436, kd: 1.076531602523771}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13174495513645065, phi_a_st: 0.07420060540988975, dphi_b: -0.14381791207110964, dphi_k_st: 0.08838175266795492, dphi_k_sw: 0.10056207735617438, dphi_a_st: -0.08695127823134018, bias: -0.20890984913322774}
      inter_leg: {phi_t_st: 0.15109458019104158, phi_il: 0.056194779222281215, phi_k_st: 0.0167359898243156, phi_k_sw: -0.07176010349075918, phi_a_st: 0.0006193167023854617, dphi_il: -0.25249190075636085, bias: 0.7096332429441518}
      stance_knee: {phi_k_st: -0.10899030673848871, dphi_k_st: 0.041025824441461495, bias: 0.10349123047480414}
      swing_knee: {phi_k_sw: 0.05446252268473911, dphi_k_sw: -0.032433644457084854, bias: -0.09450039538087218}
      stance_ankle: {phi_b: -0.045341176972484624, phi_k_st: -0.06088883139631008, phi_a_st: 0.1632672409200634, phi_a_sw: 0.1223034192449888, dphi_t_st: 0.04769317676567252, dphi_il: 0.07082727783405439, dphi_k_st: -0.16514894562068605, dphi_a_st: 0.012648409015504633, dphi_a_sw: 0.05520479739163904, bias: -0.4097561327049196}
      swing_ankle: {phi_a_sw: -0.09496133596245138, dphi_a_sw: 0.07165623338021966, bias: -0.01925633406760762}
      hip_adduction: {phi_a_st: 0.07132789779389266, dphi_a_st: 0.052515663397507496, phi_roll: -0.019474096865384444, phi_yaw: -0.11139249981486718, phi_add: 0.034885170572196096, dphi_roll: 0.3198998311687119, dphi_yaw: 0.06156347608348284, dphi_add: 0.016146510431424812, bias: 0.17625076184540384}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567906412120217, inter_leg: 1.1425667319350883, stance_knee: 0.9870303769548184, swing_knee: 1.0424217562469955, stance_ankle: 0.992264651872369, swing_ankle: 0.9645545291255675, hip_adduction: 1.0655373769020244}
    pd_gains:
      upper_body: {kp: 36.86344303821492, kd: 1.0896218014364292}
      inter_leg: {kp: 28.088480038035982, kd: 0.2510571834535578}
      stance_knee: {kp: 39.641185296827274, kd: 1.267223418342553}
      swing_knee: {kp: 2.682352650503274, kd: 0.08888175941595308}
      stance_ankle: {kp: 34.43249074556796, kd: 0.46873815039076283}
      swing_ankle: {kp: 6.705790194630986, kd: 0.46091669029246657}
      hip_adduction: {kp: 15.57497084888081, kd: 1.0582060901166852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14261135142233403, phi_a_st: 0.07889649987885347, dphi_b: -0.14929063931215436, dphi_k_st: 0.05643686132747202, dphi_k_sw: 0.09336077454724821, dphi_a_st: -0.12739237527698358, bias: -0.22233198535832363}
      inter_leg: {phi_t_st: 0.16095810944461145, phi_il: 0.04347435524922098, phi_k_st: 0.009166773177288, phi_k_sw: -0.06571744547838465, phi_a_st: 0.019201527622134076, dphi_il: -0.24188068066103954, bias: 0.7047767107333954}
      stance_knee: {phi_k_st: -0.13640178019927776, dphi_k_st: 0.02447184091007104, bias: 0.11441623179398944}
      swing_knee: {phi_k_sw: 0.0875930796324932, dphi_k_sw: -0.033004800413123925, bias: -0.09657893851651259}
      stance_ankle: {phi_b: -0.03528098286969281, phi_k_st: -0.07436477230360616, phi_a_st: 0.17208443091276562, phi_a_sw: 0.1375884207735832, dphi_t_st: 0.05280887078487008, dphi_il: 0.06645718733538494, dphi_k_st: -0.15511389681917884, dphi_a_st: -0.018266718995321528, dphi_a_sw: 0.02772728513654713, bias: -0.41336168250711286}
      swing_ankle: {phi_a_sw: -0.04438803925547728, dphi_a_sw: 0.042031218302497925, bias: -0.020999676853511444}
      hip_adduction: {phi_a_st: 0.03268165855425785, dphi_a_st: 0.05550107149662097, phi_roll: -0.03229423085562018, phi_yaw: -0.09441877446747651, phi_add: 0.08230745153296862, dphi_roll: 0.26116411215592494, dphi_yaw: 0.08440847076355394, dphi_add: 0.06418841678683966, bias: 0.15707554611843044}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9201465171420252, inter_leg: 1.1215938039868447, stance_knee: 0.992995733303174, swing_knee: 1.0461553476851526, stance_ankle: 0.9933181459393725, swing_ankle: 0.9655238470687422, hip_adduction: 1.0674499629074647}
    pd_gains:
      upper_body: {kp: 36.84210209591305, kd: 1.0292289176513099}
      inter_leg: {kp: 28.083569844484362, kd: 0.2686948167655289}
      stance_knee: {kp: 39.614745958682356, kd: 1.2717250029344562}
      swing_knee: {kp: 2.7029659513982116, kd: 0.07458134852617701}
      stance_ankle: {kp: 34.429326109806496, kd: 0.4737742171928383}
      swing_ankle: {kp: 6.688352928904264, kd: 0.41449916021887595}
      hip_adduction: {kp: 15.57147459384014, kd: 1.1023670019644618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15774142412878045, phi_a_st: 0.09052790583511401, dphi_b: -0.1526213731735696, dphi_k_st: 0.08772842591575493, dphi_k_sw: 0.09900401952668429, dphi_a_st: -0.07662399415504191, bias: -0.21973831459274704}
      inter_leg: {phi_t_st: 0.159838187110546, phi_il: 0.05862129479752973, phi_k_st: 0.007266661332470853, phi_k_sw: -0.05764902690685469, phi_a_st: 0.029605767995875137, dphi_il: -0.2613494957413371, bias: 0.7126557944183775}
      stance_knee: {phi_k_st: -0.1313918247578749, dphi_k_st: 0.04501381510090722, bias: 0.11080347530832321}
      swing_knee: {phi_k_sw: 0.07285799787946436, dphi_k_sw: -0.02095083574912357, bias: -0.11394837469268182}
      stance_ankle: {phi_b: -0.020475142230905817, phi_k_st: -0.037119605134295366, phi_a_st: 0.17474617266219372, phi_a_sw: 0.12637232258419476, dphi_t_st: 0.036653527070730524, dphi_il: 0.056265007796891, dphi_k_st: -0.14637646312378585, dphi_a_st: 0.01161261652039521, dphi_a_sw: 0.04192738923110688, bias: -0.3981284725205565}
      swing_ankle: {phi_a_sw: -0.07456492660329575, dphi_a_sw: 0.05643759757269057, bias: -0.06087625093398644}
      hip_adduction: {phi_a_st: 0.061590259829192966, dphi_a_st: 0.05230692131459239, phi_roll: -0.011249717213664998, phi_yaw: -0.07473993736714662, phi_add: 0.05491516179446167, dphi_roll: 0.3156317859492445, dphi_yaw: 0.0645248591338096, dphi_add: 0.0602682440077476, bias: 0.16746280820353152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9684452807612234, inter_leg: 1.1523740290380708, stance_knee: 0.977247316499641, swing_knee: 1.0466784001163456, stance_ankle: 1.002950974404853, swing_ankle: 0.9868973355142783, hip_adduction: 1.0083515138667558}
    pd_gains:
      upper_body: {kp: 36.82669275655084, kd: 1.0802199864788833}
      inter_leg: {kp: 28.065728045137707, kd: 0.2494085059852216}
      stance_knee: {kp: 39.63728846094007, kd: 1.2730737610861724}
      swing_knee: {kp: 2.6842816892322663, kd: 0.08541316167939672}
      stance_ankle: {kp: 34.44115351474751, kd: 0.4689091162648216}
      swing_ankle: {kp: 6.6647985738998505, kd: 0.4479474143941065}
      hip_adduction: {kp: 15.568854356008913, kd: 1.104173142662984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09958826758564199, phi_a_st: 0.08313007545144538, dphi_b: -0.14154390769211114, dphi_k_st: 0.05534987747169334, dphi_k_sw: 0.10702844215623941, dphi_a_st: -0.0854285911888419, bias: -0.22366914084132494}
      inter_leg: {phi_t_st: 0.16256272212111994, phi_il: 0.056354351737101654, phi_k_st: 0.009661193392334465, phi_k_sw: -0.047437688663784644, phi_a_st: 0.0014188922590847408, dphi_il: -0.24423060694376786, bias: 0.7115832121600673}
      stance_knee: {phi_k_st: -0.12196578140519852, dphi_k_st: 0.06954273250004736, bias: 0.12032030632405899}
      swing_knee: {phi_k_sw: 0.090242665971591, dphi_k_sw: -0.09658780177922865, bias: -0.08306074281197576}
      stance_ankle: {phi_b: 0.008455860830840305, phi_k_st: -0.048902534788255216, phi_a_st: 0.17340197632761845, phi_a_sw: 0.12248355601474042, dphi_t_st: 0.03730522082008644, dphi_il: 0.08038310891830681, dphi_k_st: -0.1697081362843875, dphi_a_st: -0.0006327109374319496, dphi_a_sw: 0.0435890412960784, bias: -0.39354155142551167}
      swing_ankle: {phi_a_sw: -0.05018801113358476, dphi_a_sw: 0.053758367198065746, bias: -0.015743956316367554}
      hip_adduction: {phi_a_st: 0.05710959134682087, dphi_a_st: 0.04572467198584827, phi_roll: -0.02361250047983932, phi_yaw: -0.07264539327973892, phi_add: 0.08816138591861974, dphi_roll: 0.29263080333597774, dphi_yaw: 0.07421195948190176, dphi_add: 0.028424546795054798, bias: 0.16420271668900774}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8922550947081482, inter_leg: 1.1478446670074138, stance_knee: 0.9758402034812169, swing_knee: 1.064658809970121, stance_ankle: 0.9608065405189987, swing_ankle: 0.9726903962127098, hip_adduction: 1.0297956670050605}
    pd_gains:
      upper_body: {kp: 36.84885464715656, kd: 1.084270202471236}
      inter_leg: {kp: 28.079204515778343, kd: 0.2735163191720209}
      stance_knee: {kp: 39.64464203420386, kd: 1.2608696868536913}
      swing_knee: {kp: 2.671660747784162, kd: 0.07375270391333244}
      stance_ankle: {kp: 34.45991451916582, kd: 0.47156959380292973}
      swing_ankle: {kp: 6.678082171855124, kd: 0.44262358560167353}
      hip_adduction: {kp: 15.577888486828067, kd: 1.0811282853123538}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13668869485308277, phi_a_st: 0.07625095115353221, dphi_b: -0.11311758556125284, dphi_k_st: 0.08687544033879463, dphi_k_sw: 0.10993058468822466, dphi_a_st: -0.12567339703720187, bias: -0.21259138479269932}
      inter_leg: {phi_t_st: 0.20154276850362082, phi_il: 0.08557844373594058, phi_k_st: 0.017574705098938596, phi_k_sw: -0.03383404185920155, phi_a_st: 0.013188892306391189, dphi_il: -0.286870373248892, bias: 0.7126620787107981}
      stance_knee: {phi_k_st: -0.14397571371286388, dphi_k_st: 0.0013664985112346768, bias: 0.1161093570750121}
      swing_knee: {phi_k_sw: 0.06982017046825585, dphi_k_sw: -0.10045719064003347, bias: -0.0775532592827031}
      stance_ankle: {phi_b: 0.005086065548070697, phi_k_st: -0.05752321207998191, phi_a_st: 0.14796809416566695, phi_a_sw: 0.14683673665127922, dphi_t_st: 0.03268986958185281, dphi_il: 0.069327438321316, dphi_k_st: -0.1738535588125818, dphi_a_st: 0.009786705694874765, dphi_a_sw: 0.04870461840398355, bias: -0.38990591271452696}
      swing_ankle: {phi_a_sw: -0.11041055143398432, dphi_a_sw: 0.021825365256361882, bias: -0.011148900380982383}
      hip_adduction: {phi_a_st: 0.032584066274183365, dphi_a_st: 0.04933485540093088, phi_roll: -0.016299329302501577, phi_yaw: -0.07978328224058771, phi_add: 0.09090928657609554, dphi_roll: 0.2994232394453661, dphi_yaw: 0.052260197479551865, dphi_add: 0.0600732264552859, bias: 0.1509129299855347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9413485803957367, inter_leg: 1.1565113899064683, stance_knee: 0.9722899926898083, swing_knee: 1.0578042377206394, stance_ankle: 0.9673570744424922, swing_ankle: 0.9780474973877266, hip_adduction: 1.0330587726685223}
    pd_gains:
      upper_body: {kp: 36.83296313904828, kd: 1.106989870907954}
      inter_leg: {kp: 28.071188255651034, kd: 0.26467740676139134}
      stance_knee: {kp: 39.62900657440719, kd: 1.267022277186206}
      swing_knee: {kp: 2.6856227171478335, kd: 0.08855509688763262}
      stance_ankle: {kp: 34.442538076376884, kd: 0.4452265207437598}
      swing_ankle: {kp: 6.687689900759489, kd: 0.4313240265847073}
      hip_adduction: {kp: 15.560314134253971, kd: 1.0986312256625361}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15105500876600136, phi_a_st: 0.08768007419195367, dphi_b: -0.10522720946678955, dphi_k_st: 0.06093016349750725, dphi_k_sw: 0.10659921578901192, dphi_a_st: -0.06775075309966695, bias: -0.2159758541882849}
      inter_leg: {phi_t_st: 0.1788810319510039, phi_il: 0.07293365615889623, phi_k_st: 0.019575146972522234, phi_k_sw: -0.06749308016267602, phi_a_st: 0.0065696805128425875, dphi_il: -0.25802725241546565, bias: 0.7183735638090164}
      stance_knee: {phi_k_st: -0.127066350848183, dphi_k_st: 0.06796693477115684, bias: 0.12568951458222538}
      swing_knee: {phi_k_sw: 0.08774361901411683, dphi_k_sw: -0.0864569428977756, bias: -0.07734741486478904}
      stance_ankle: {phi_b: -0.008817563072017937, phi_k_st: -0.05706683490952123, phi_a_st: 0.17381271801472142, phi_a_sw: 0.13318724079747318, dphi_t_st: 0.03171724848040232, dphi_il: 0.048679629915959005, dphi_k_st: -0.1651481096161732, dphi_a_st: -0.00989360622523068, dphi_a_sw: 0.058003357374352874, bias: -0.40922770400644404}
      swing_ankle: {phi_a_sw: -0.10495499313166139, dphi_a_sw: 0.038692892874169105, bias: -0.03366399679329618}
      hip_adduction: {phi_a_st: 0.07374060748087621, dphi_a_st: 0.11100861242446312, phi_roll: -0.027388227440284255, phi_yaw: -0.09060938280872999, phi_add: 0.09886886265319605, dphi_roll: 0.3103929489394316, dphi_yaw: 0.04808539986465428, dphi_add: 0.04087632530908673, bias: 0.1574561004273446}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9255001507161258, inter_leg: 1.1137442744394161, stance_knee: 1.032195730506727, swing_knee: 1.042750241239953, stance_ankle: 0.9671658496936791, swing_ankle: 0.9766786114189551, hip_adduction: 1.003864025939259}
    pd_gains:
      upper_body: {kp: 36.84885905690503, kd: 1.075555512394601}
      inter_leg: {kp: 28.092963391133765, kd: 0.2516568171855167}
      stance_knee: {kp: 39.644976095309964, kd: 1.2616572977505411}
      swing_knee: {kp: 2.6805845286719854, kd: 0.08299272442425148}
      stance_ankle: {kp: 34.43427475281369, kd: 0.436246888327468}
      swing_ankle: {kp: 6.712328065892998, kd: 0.44646017534828875}
      hip_adduction: {kp: 15.574652287790082, kd: 1.0846952312046239}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1276691223699196, phi_a_st: 0.059332463516796545, dphi_b: -0.13362558982027575, dphi_k_st: 0.10498956133234151, dphi_k_sw: 0.09765312173946274, dphi_a_st: -0.06840700750437341, bias: -0.22940220480309823}
      inter_leg: {phi_t_st: 0.1418388161278901, phi_il: 0.0805645205513445, phi_k_st: 0.019864221604969694, phi_k_sw: -0.06141352284165743, phi_a_st: 0.03402579880893462, dphi_il: -0.23800369461016163, bias: 0.7271456870588797}
      stance_knee: {phi_k_st: -0.14127311296711445, dphi_k_st: 0.007801063265429337, bias: 0.11661171755125613}
      swing_knee: {phi_k_sw: 0.08631286017645909, dphi_k_sw: -0.052446586125284474, bias: -0.1255447285520773}
      stance_ankle: {phi_b: -0.026012251115700873, phi_k_st: -0.06522567337198763, phi_a_st: 0.165904451827411, phi_a_sw: 0.11711210086543013, dphi_t_st: 0.02881016375463107, dphi_il: 0.06323526046870005, dphi_k_st: -0.14763345972118283, dphi_a_st: 0.012470708850559831, dphi_a_sw: 0.04144655284433452, bias: -0.4034498623460289}
      swing_ankle: {phi_a_sw: -0.09530737401885624, dphi_a_sw: 0.04927920161477718, bias: -0.015929056818452046}
      hip_adduction: {phi_a_st: 0.070369247481291, dphi_a_st: 0.11530634053070925, phi_roll: -0.025557275669995362, phi_yaw: -0.10143417235385754, phi_add: 0.04792458493411203, dphi_roll: 0.30179064710271547, dphi_yaw: 0.05732334520574842, dphi_add: 0.05912094705645987, bias: 0.16780201814365653}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189618759729575, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.0639037754362757, stance_ankle: 0.9664312804411916, swing_ankle: 0.9917095084517282, hip_adduction: 1.0196403789582669}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.0794970073431094}
      inter_leg: {kp: 28.073795613240378, kd: 0.25835892471398914}
      stance_knee: {kp: 39.63062092779961, kd: 1.2677421926506665}
      swing_knee: {kp: 2.686583204813138, kd: 0.07126190644628355}
      stance_ankle: {kp: 34.44610717028331, kd: 0.46610537246271466}
      swing_ankle: {kp: 6.685049827756548, kd: 0.42647662469654335}
      hip_adduction: {kp: 15.558152486553974, kd: 1.0904682962385304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.1063377853653533, dphi_b: -0.10718729820024392, dphi_k_st: 0.08356129696926633, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.07242098638390301, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.14540505614999227, phi_il: 0.05089194280580019, phi_k_st: 0.023605293846186568, phi_k_sw: -0.05517580845749415, phi_a_st: -0.005807544385625667, dphi_il: -0.23560135649066735, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.12942671594577362, dphi_k_st: 0.0072471672741416145, bias: 0.11064584448890975}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08342234885447869, bias: -0.1132253645414711}
      stance_ankle: {phi_b: -0.030431822669250288, phi_k_st: -0.05198658236922312, phi_a_st: 0.15733584262648218, phi_a_sw: 0.13732190402648964, dphi_t_st: 0.06087633256633818, dphi_il: 0.07190447727797067, dphi_k_st: -0.16557685893052002, dphi_a_st: 0.003998929945639591, dphi_a_sw: 0.061453815958237866, bias: -0.416766125718454}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.04558044443399312, bias: -0.019229047690018115}
      hip_adduction: {phi_a_st: 0.06366286097027535, dphi_a_st: 0.11472296211376858, phi_roll: -0.009640918994009734, phi_yaw: -0.09119191891047491, phi_add: 0.10520195254551573, dphi_roll: 0.29850381666711484, dphi_yaw: 0.0527646949600035, dphi_add: 0.043530080605622724, bias: 0.1578306793352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9161037766167737, inter_leg: 1.128379032659671, stance_knee: 0.9841169502665231, swing_knee: 1.0812796801317586, stance_ankle: 0.986116973832012, swing_ankle: 0.9660350286497402, hip_adduction: 0.9916141872039749}
    pd_gains:
      upper_body: {kp: 36.83599053862742, kd: 1.0801167567712462}
      inter_leg: {kp: 28.08454627867927, kd: 0.268905486245568}
      stance_knee: {kp: 39.6153299452014, kd: 1.2467339576988894}
      swing_knee: {kp: 2.7065158280939285, kd: 0.07671999677554665}
      stance_ankle: {kp: 34.41307187295853, kd: 0.41838498334171936}
      swing_ankle: {kp: 6.66330530142563, kd: 0.4604143753669228}
      hip_adduction: {kp: 15.597410031421104, kd: 1.0834864347553135}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0961517206803183, phi_a_st: 0.09656642784453152, dphi_b: -0.10410860993338537, dphi_k_st: 0.07636116496330624, dphi_k_sw: 0.11146832562588303, dphi_a_st: -0.06377303344864196, bias: -0.2417126606256151}
      inter_leg: {phi_t_st: 0.17895017448752867, phi_il: 0.08073900135304349, phi_k_st: 0.008141905705429593, phi_k_sw: -0.06054261932784228, phi_a_st: 0.01592771914497676, dphi_il: -0.24189583247548407, bias: 0.7189577004990103}
      stance_knee: {phi_k_st: -0.13088052810393835, dphi_k_st: 0.0636389093456714, bias: 0.10812493667692788}
      swing_knee: {phi_k_sw: 0.07024964922593721, dphi_k_sw: -0.07355939066063917, bias: -0.0995058539059018}
      stance_ankle: {phi_b: -0.04167369601891703, phi_k_st: -0.07342802068392688, phi_a_st: 0.17602202494775765, phi_a_sw: 0.13755336643840782, dphi_t_st: 0.03556141352979385, dphi_il: 0.05103566718498572, dphi_k_st: -0.1858578014931942, dphi_a_st: 0.005009551984869244, dphi_a_sw: 0.042091423345283124, bias: -0.3956996484044513}
      swing_ankle: {phi_a_sw: -0.05358537859449715, dphi_a_sw: 0.04375013646476909, bias: -0.014967631350409847}
      hip_adduction: {phi_a_st: 0.04099260645387416, dphi_a_st: 0.0725060743699687, phi_roll: -0.0446030592160872, phi_yaw: -0.09989638503638246, phi_add: 0.04188806351367158, dphi_roll: 0.2676906999681809, dphi_yaw: 0.0673241564896625, dphi_add: 0.045137396033848684, bias: 0.18545211053513272}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9585016158971085, inter_leg: 1.1231492863701795, stance_knee: 1.0344204214704915, swing_knee: 1.0457063684877652, stance_ankle: 0.9646675479057629, swing_ankle: 0.9953444186204912, hip_adduction: 1.0064267071244193}
    pd_gains:
      upper_body: {kp: 36.85160642581045, kd: 1.1006263928850346}
      inter_leg: {kp: 28.10103743044631, kd: 0.24694688871081708}
      stance_knee: {kp: 39.64563266956148, kd: 1.2795934030845972}
      swing_knee: {kp: 2.6954420512122086, kd: 0.08379239114255539}
      stance_ankle: {kp: 34.43510872157198, kd: 0.43140535395671004}
      swing_ankle: {kp: 6.707349249305276, kd: 0.43430290327631516}
      hip_adduction: {kp: 15.581209823501835, kd: 1.0800917328697457}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1398176748505528, phi_a_st: 0.06947850760763674, dphi_b: -0.12883256827108203, dphi_k_st: 0.10590866198201497, dphi_k_sw: 0.1073870531803986, dphi_a_st: -0.06556030470904932, bias: -0.24123475257131702}
      inter_leg: {phi_t_st: 0.13514403138449047, phi_il: 0.06314526361168153, phi_k_st: 0.01478193756402536, phi_k_sw: -0.053154825802001864, phi_a_st: 0.02806574204957968, dphi_il: -0.23867052621232532, bias: 0.7176429790761173}
      stance_knee: {phi_k_st: -0.13602530302697233, dphi_k_st: 0.01426491455521334, bias: 0.11969472839576915}
      swing_knee: {phi_k_sw: 0.08182014700127584, dphi_k_sw: -0.050013663348852364, bias: -0.11704660442914085}
      stance_ankle: {phi_b: -0.007694486223088801, phi_k_st: -0.06914283003448592, phi_a_st: 0.17788050728710045, phi_a_sw: 0.13565278653814833, dphi_t_st: 0.047230427950301745, dphi_il: 0.07955719280412249, dphi_k_st: -0.16155959568411016, dphi_a_st: 0.014275869210467907, dphi_a_sw: 0.029136548162785995, bias: -0.4123452273469132}
      swing_ankle: {phi_a_sw: -0.09119585307810822, dphi_a_sw: 0.04641045873335761, bias: -0.03342743240894859}
      hip_adduction: {phi_a_st: 0.06473448449560373, dphi_a_st: 0.0730310091096057, phi_roll: -0.01949357061446419, phi_yaw: -0.10328021825968332, phi_add: 0.047835770156772484, dphi_roll: 0.2951419621061556, dphi_yaw: 0.0577499047286358, dphi_add: 0.04796462861399874, bias: 0.17797770215281833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9242679641262705, inter_leg: 1.1523731721358672, stance_knee: 0.9700140860435442, swing_knee: 1.049881644172538, stance_ankle: 1.0156877442271637, swing_ankle: 1.0039003644206044, hip_adduction: 1.0211813772049523}
    pd_gains:
      upper_body: {kp: 36.853554937418686, kd: 1.092411948247046}
      inter_leg: {kp: 28.0886608780947, kd: 0.25644431037208876}
      stance_knee: {kp: 39.63134581222422, kd: 1.2616327884449616}
      swing_knee: {kp: 2.7205635029085404, kd: 0.06010737461592127}
      stance_ankle: {kp: 34.45279485064975, kd: 0.4690543112145503}
      swing_ankle: {kp: 6.66703107843271, kd: 0.45237980666652816}
      hip_adduction: {kp: 15.578577242501696, kd: 1.0917686805178415}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13738858382340913, phi_a_st: 0.08845991045294162, dphi_b: -0.14100145552107005, dphi_k_st: 0.06844390828786058, dphi_k_sw: 0.11019354310226041, dphi_a_st: -0.08254476953327687, bias: -0.2106225801665972}
      inter_leg: {phi_t_st: 0.17165248077558132, phi_il: 0.06226157533704575, phi_k_st: 0.01452209762277543, phi_k_sw: -0.04579723780566944, phi_a_st: 0.002902696626984993, dphi_il: -0.23807703409614084, bias: 0.7007529788068512}
      stance_knee: {phi_k_st: -0.11588360687972805, dphi_k_st: 0.044592141092132526, bias: 0.12074439725209131}
      swing_knee: {phi_k_sw: 0.07473742348204358, dphi_k_sw: -0.02960983407659519, bias: -0.09677387139848316}
      stance_ankle: {phi_b: -0.04130325091592772, phi_k_st: -0.06032065091380293, phi_a_st: 0.15526531791313392, phi_a_sw: 0.12710935545243182, dphi_t_st: 0.02356871716153122, dphi_il: 0.035134932661688906, dphi_k_st: -0.15308760767704038, dphi_a_st: 0.022065885285676143, dphi_a_sw: 0.055519954839247834, bias: -0.40102407356079955}
      swing_ankle: {phi_a_sw: -0.09634079646268226, dphi_a_sw: 0.06176217442219842, bias: -0.009997714213204457}
      hip_adduction: {phi_a_st: 0.04918800499035892, dphi_a_st: 0.1433359925045844, phi_roll: -0.023037517655447676, phi_yaw: -0.08947211113713102, phi_add: 0.045377406323299625, dphi_roll: 0.31235503818925725, dphi_yaw: 0.056309448233672094, dphi_add: 0.021405927079938054, bias: 0.17117830739223724}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9685566782887028, inter_leg: 1.1474930104408347, stance_knee: 0.9751990852340986, swing_knee: 1.061911504374778, stance_ankle: 1.0020090121721446, swing_ankle: 0.9992447773761586, hip_adduction: 1.0075833966040761}
    pd_gains:
      upper_body: {kp: 36.82697797876576, kd: 1.077146282642972}
      inter_leg: {kp: 28.079467112811635, kd: 0.25113781882387487}
      stance_knee: {kp: 39.64290246917163, kd: 1.2584739803695413}
      swing_knee: {kp: 2.679868821000668, kd: 0.09059216890530246}
      stance_ankle: {kp: 34.43910790264783, kd: 0.4781320474127446}
      swing_ankle: {kp: 6.677268654037581, kd: 0.4542582064977517}
      hip_adduction: {kp: 15.560368873454621, kd: 1.098450759525954}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11618969308654932, phi_a_st: 0.07972597111553746, dphi_b: -0.13485618898821897, dphi_k_st: 0.07546204500155436, dphi_k_sw: 0.10507036002541915, dphi_a_st: -0.08513646725276904, bias: -0.2479925981932333}
      inter_leg: {phi_t_st: 0.16381028285200297, phi_il: 0.05461565640921151, phi_k_st: 0.02824614297041608, phi_k_sw: -0.06508399202934333, phi_a_st: 0.0038823800458727487, dphi_il: -0.25224562745863166, bias: 0.7223465892235681}
      stance_knee: {phi_k_st: -0.11662357310850807, dphi_k_st: 0.06939677939450403, bias: 0.12497968605679004}
      swing_knee: {phi_k_sw: 0.12978211712860377, dphi_k_sw: -0.08467133968073663, bias: -0.08575926432439368}
      stance_ankle: {phi_b: -0.011490502102940206, phi_k_st: -0.08596696067286133, phi_a_st: 0.15604465436812784, phi_a_sw: 0.1188774115447428, dphi_t_st: 0.03984669670981909, dphi_il: 0.08219178280523604, dphi_k_st: -0.17358502387702934, dphi_a_st: -0.0022094741956302493, dphi_a_sw: 0.07013899117764126, bias: -0.3960680873959613}
      swing_ankle: {phi_a_sw: -0.1150402834496001, dphi_a_sw: 0.04951178011471315, bias: -0.014260450470543334}
      hip_adduction: {phi_a_st: 0.05173690154530823, dphi_a_st: 0.025814894030096906, phi_roll: -0.021796769678636016, phi_yaw: -0.08388612372945396, phi_add: 0.10870735882209094, dphi_roll: 0.30237355860634085, dphi_yaw: 0.07315048919569923, dphi_add: 0.010499833065756291, bias: 0.16395338773661564}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9390495511084682, inter_leg: 1.1212357468634866, stance_knee: 0.985369974867528, swing_knee: 1.0418880202351126, stance_ankle: 0.964437049367493, swing_ankle: 0.9784581720388551, hip_adduction: 1.0113124352488545}
    pd_gains:
      upper_body: {kp: 36.81436393792515, kd: 1.0821007896717953}
      inter_leg: {kp: 28.117332943989663, kd: 0.2843929532876728}
      stance_knee: {kp: 39.65004989976434, kd: 1.2881645848872028}
      swing_knee: {kp: 2.692499692259764, kd: 0.08542003847904833}
      stance_ankle: {kp: 34.4238364082989, kd: 0.4618837485553451}
      swing_ankle: {kp: 6.706516618589393, kd: 0.42849257573376376}
      hip_adduction: {kp: 15.595974539660428, kd: 1.058414961797818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12283861389243309, phi_a_st: 0.0655940281539261, dphi_b: -0.10266872869973244, dphi_k_st: 0.0524904001720973, dphi_k_sw: 0.07938845322985431, dphi_a_st: -0.11285114147845857, bias: -0.23709834402565136}
      inter_leg: {phi_t_st: 0.12650342537628406, phi_il: 0.058859522561308227, phi_k_st: 0.030356005351517813, phi_k_sw: -0.07041510200572093, phi_a_st: 0.013173309272062695, dphi_il: -0.23705883307815737, bias: 0.7192841607469665}
      stance_knee: {phi_k_st: -0.12125112443845149, dphi_k_st: 0.06396388859395813, bias: 0.14478644429045978}
      swing_knee: {phi_k_sw: 0.1103961585348183, dphi_k_sw: -0.07931476649336386, bias: -0.10155056807261906}
      stance_ankle: {phi_b: -0.02395882474907969, phi_k_st: -0.06452091664346395, phi_a_st: 0.1629405654065327, phi_a_sw: 0.14158111975468585, dphi_t_st: 0.04842305086651071, dphi_il: 0.0647772245218182, dphi_k_st: -0.16364368796375975, dphi_a_st: 0.009726685760594933, dphi_a_sw: 0.009222309320039528, bias: -0.4071893781602931}
      swing_ankle: {phi_a_sw: -0.09730219685268865, dphi_a_sw: 0.07397271205560106, bias: -0.0318152620247237}
      hip_adduction: {phi_a_st: 0.03749898411497984, dphi_a_st: 0.050448750352622924, phi_roll: 0.003018132172083349, phi_yaw: -0.09784103723512166, phi_add: 0.0892426276294432, dphi_roll: 0.28687505772643934, dphi_yaw: 0.03767567015014188, dphi_add: 0.03613345743148694, bias: 0.17258362692692028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.927573768445798, inter_leg: 1.1516003572574938, stance_knee: 0.9613680141250395, swing_knee: 1.0600570597574581, stance_ankle: 0.9697434600189159, swing_ankle: 1.0030685860322832, hip_adduction: 1.0053154341101787}
    pd_gains:
      upper_body: {kp: 36.85307487086077, kd: 1.055102013434324}
      inter_leg: {kp: 28.077410495917714, kd: 0.252481957705021}
      stance_knee: {kp: 39.63117582260211, kd: 1.2570490319532335}
      swing_knee: {kp: 2.7164746991267035, kd: 0.08883211617678961}
      stance_ankle: {kp: 34.452389793368276, kd: 0.4646879400687626}
      swing_ankle: {kp: 6.667027949120423, kd: 0.44352493636264056}
      hip_adduction: {kp: 15.58124713214031, kd: 1.1003144048026294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14612799428077136, phi_a_st: 0.0822361869711055, dphi_b: -0.1478337389234362, dphi_k_st: 0.053784862247676896, dphi_k_sw: 0.11214313213223814, dphi_a_st: -0.0859444312193031, bias: -0.21329788313513026}
      inter_leg: {phi_t_st: 0.16836445805351338, phi_il: 0.08116054087700776, phi_k_st: 0.02802347556916144, phi_k_sw: -0.0556274262957388, phi_a_st: -0.010929779318067514, dphi_il: -0.2794222900598667, bias: 0.7139130612216061}
      stance_knee: {phi_k_st: -0.11846314162342961, dphi_k_st: 0.04739629821987434, bias: 0.10820251387797748}
      swing_knee: {phi_k_sw: 0.09237772806385698, dphi_k_sw: -0.020423316189945036, bias: -0.08661964421451233}
      stance_ankle: {phi_b: -0.036280307695425666, phi_k_st: -0.04835552799466092, phi_a_st: 0.15176917181383398, phi_a_sw: 0.11674963419192776, dphi_t_st: 0.026798624934715742, dphi_il: 0.07047569470240375, dphi_k_st: -0.16035128582209726, dphi_a_st: -0.0010406538644954257, dphi_a_sw: 0.0430586574461226, bias: -0.3960567546028502}
      swing_ankle: {phi_a_sw: -0.10849926319775587, dphi_a_sw: 0.029891508383108625, bias: -0.009336203475100224}
      hip_adduction: {phi_a_st: 0.031417714934946724, dphi_a_st: 0.14273126063865474, phi_roll: -0.040843328129485434, phi_yaw: -0.0890483866017268, phi_add: 0.08588433211568397, dphi_roll: 0.31398172038429584, dphi_yaw: 0.06393710919061478, dphi_add: 0.015750445140687293, bias: 0.15529796173245358}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.1347068274771897, stance_knee: 1.0026133721241328, swing_knee: 1.0577715485261934, stance_ankle: 0.9684856500530684, swing_ankle: 0.9836785273867574, hip_adduction: 1.0221515515432964}
    pd_gains:
      upper_body: {kp: 36.8368496813821, kd: 1.1067787076219864}
      inter_leg: {kp: 28.027113120379372, kd: 0.2519623312487574}
      stance_knee: {kp: 39.61101568374972, kd: 1.287566431489585}
      swing_knee: {kp: 2.718472844413688, kd: 0.048028884229124255}
      stance_ankle: {kp: 34.39262863074099, kd: 0.44184970057144646}
      swing_ankle: {kp: 6.679741380738231, kd: 0.414966569640984}
      hip_adduction: {kp: 15.61824929978226, kd: 1.0937733150127016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1431343790416906, phi_a_st: 0.060375225811650814, dphi_b: -0.15305399217297924, dphi_k_st: 0.06785834026544241, dphi_k_sw: 0.10710863944880322, dphi_a_st: -0.09127550497020734, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.05029125633180029, phi_k_st: 0.033679363002554856, phi_k_sw: -0.07544521124631309, phi_a_st: 0.02447047467562471, dphi_il: -0.24465003634189147, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09125577020144095, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.016835807195213878, phi_k_st: -0.0764129814020275, phi_a_st: 0.17643813750465698, phi_a_sw: 0.12520914157347715, dphi_t_st: 0.030027444279236593, dphi_il: 0.05804262456475293, dphi_k_st: -0.17120030850602558, dphi_a_st: 0.00784524912296553, dphi_a_sw: 0.04391936175343184, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.06312177395282101, dphi_a_sw: 0.04736096182151025, bias: -0.03627169304533335}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.062448133807304525, phi_roll: -0.015875991441306612, phi_yaw: -0.06821076977408778, phi_add: 0.05630244727349569, dphi_roll: 0.2874101032461565, dphi_yaw: 0.0679272746395239, dphi_add: 0.04952287973470605, bias: 0.16276779962622037}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9191941903657833, inter_leg: 1.1464767115150811, stance_knee: 0.9881413733662641, swing_knee: 1.0597374792697225, stance_ankle: 0.9694777007497041, swing_ankle: 0.996516941732649, hip_adduction: 1.0088456300201964}
    pd_gains:
      upper_body: {kp: 36.82856528189078, kd: 1.0599274946653474}
      inter_leg: {kp: 28.092787596962634, kd: 0.2544965248497471}
      stance_knee: {kp: 39.64721324861939, kd: 1.259655640583944}
      swing_knee: {kp: 2.686491750444537, kd: 0.09833192538289552}
      stance_ankle: {kp: 34.45349228864351, kd: 0.46641953856260715}
      swing_ankle: {kp: 6.684140882333786, kd: 0.4441889203847359}
      hip_adduction: {kp: 15.572939954753062, kd: 1.0896421770879958}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12437515028208584, phi_a_st: 0.0857298336991226, dphi_b: -0.11754320636761631, dphi_k_st: 0.08468598904808691, dphi_k_sw: 0.09984991469009188, dphi_a_st: -0.09193956638233611, bias: -0.23974270060135142}
      inter_leg: {phi_t_st: 0.1222191802818271, phi_il: 0.07364961679202589, phi_k_st: 0.02016396784417076, phi_k_sw: -0.08026857496061024, phi_a_st: 0.012827334876996378, dphi_il: -0.27146577563713525, bias: 0.727509075779098}
      stance_knee: {phi_k_st: -0.10946870886154797, dphi_k_st: 0.032063023245535775, bias: 0.09878824092772424}
      swing_knee: {phi_k_sw: 0.089143577738044, dphi_k_sw: -0.019027872224277834, bias: -0.11547645461368915}
      stance_ankle: {phi_b: -0.03707390553452112, phi_k_st: -0.06556713388295715, phi_a_st: 0.16147825304831984, phi_a_sw: 0.1308257015980331, dphi_t_st: 0.054225620036227724, dphi_il: 0.061718871161929915, dphi_k_st: -0.15372802985233297, dphi_a_st: -0.01632139273508964, dphi_a_sw: 0.05667296735541024, bias: -0.39079895831865935}
      swing_ankle: {phi_a_sw: -0.10248901431786081, dphi_a_sw: 0.037225877307098934, bias: -0.0005133230642208661}
      hip_adduction: {phi_a_st: 0.020609800217506913, dphi_a_st: 0.044596049289095996, phi_roll: 0.003480981674443856, phi_yaw: -0.07502575664777242, phi_add: 0.09864721355380182, dphi_roll: 0.2911777851788019, dphi_yaw: 0.0497760880072206, dphi_add: 0.007625447893972929, bias: 0.15619159262281598}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9307190233367187, inter_leg: 1.116328579617024, stance_knee: 1.0259229846722435, swing_knee: 1.037630225262556, stance_ankle: 0.9606813821164923, swing_ankle: 0.9777342185442817, hip_adduction: 1.0058457219306127}
    pd_gains:
      upper_body: {kp: 36.810120523211765, kd: 1.079477195611164}
      inter_leg: {kp: 28.089248149834642, kd: 0.2736465868377661}
      stance_knee: {kp: 39.64658314250447, kd: 1.2797507834486974}
      swing_knee: {kp: 2.676849919362997, kd: 0.07388728466665954}
      stance_ankle: {kp: 34.425694209939934, kd: 0.4573267892546994}
      swing_ankle: {kp: 6.705290498657576, kd: 0.434491212554547}
      hip_adduction: {kp: 15.598313524862151, kd: 1.049753142649885}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12386432930885741, phi_a_st: 0.08677924785539629, dphi_b: -0.1466119160346598, dphi_k_st: 0.09944756130996801, dphi_k_sw: 0.0994109292328611, dphi_a_st: -0.10482317558806306, bias: -0.23834782099439683}
      inter_leg: {phi_t_st: 0.15829535197288042, phi_il: 0.055845402696870376, phi_k_st: 0.013157338345997053, phi_k_sw: -0.06355205643809535, phi_a_st: -0.0012568794529382518, dphi_il: -0.2488169208054671, bias: 0.7377923959995597}
      stance_knee: {phi_k_st: -0.13050817242409157, dphi_k_st: 0.057752132364958395, bias: 0.14222404056385884}
      swing_knee: {phi_k_sw: 0.10723599568856144, dphi_k_sw: -0.07957484242753014, bias: -0.09630555557346078}
      stance_ankle: {phi_b: -0.030401751070435714, phi_k_st: -0.05804305051453681, phi_a_st: 0.1957048750769551, phi_a_sw: 0.14082722278287085, dphi_t_st: 0.03894367501455742, dphi_il: 0.07819789204723021, dphi_k_st: -0.15195641493294706, dphi_a_st: -0.020851235242186603, dphi_a_sw: 0.03512801222012605, bias: -0.4073462275306417}
      swing_ankle: {phi_a_sw: -0.08549459039325268, dphi_a_sw: 0.06488267412731845, bias: -0.036626250134848055}
      hip_adduction: {phi_a_st: 0.03391040387893145, dphi_a_st: 0.04394189376114775, phi_roll: -0.022235504106572386, phi_yaw: -0.08845949406450598, phi_add: 0.11371423284325, dphi_roll: 0.2664400856374428, dphi_yaw: 0.07770164024442767, dphi_add: 0.06612092010558913, bias: 0.19310095113251485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9474973477967525, inter_leg: 1.1162243195576353, stance_knee: 0.9968736399526642, swing_knee: 1.0548134259256654, stance_ankle: 0.9616555438631983, swing_ankle: 0.9818676198029317, hip_adduction: 1.0223180331987605}
    pd_gains:
      upper_body: {kp: 36.84508782500915, kd: 1.087226204945437}
      inter_leg: {kp: 28.016194281008605, kd: 0.2634519625548122}
      stance_knee: {kp: 39.65320887785404, kd: 1.2808722453267256}
      swing_knee: {kp: 2.6931809034381673, kd: 0.06773148923239068}
      stance_ankle: {kp: 34.39474288470528, kd: 0.4607477925071528}
      swing_ankle: {kp: 6.681896158567153, kd: 0.4133486134282309}
      hip_adduction: {kp: 15.624519871410222, kd: 1.0986675957353436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13637800865947447, phi_a_st: 0.05344099173896809, dphi_b: -0.15236576684272662, dphi_k_st: 0.08361703451161803, dphi_k_sw: 0.11191795522865236, dphi_a_st: -0.09568170853519928, bias: -0.24176099977780474}
      inter_leg: {phi_t_st: 0.16354172625929408, phi_il: 0.05987003550824702, phi_k_st: 0.035052571838068966, phi_k_sw: -0.059166439330765416, phi_a_st: 0.023597151726240148, dphi_il: -0.24249629521087737, bias: 0.7233843055175059}
      stance_knee: {phi_k_st: -0.14006135060758929, dphi_k_st: 0.0693816866844491, bias: 0.12315471880300152}
      swing_knee: {phi_k_sw: 0.09659944137290012, dphi_k_sw: -0.0072272004126554094, bias: -0.08582568709692288}
      stance_ankle: {phi_b: -0.024719817640238565, phi_k_st: -0.04697998066758892, phi_a_st: 0.14942454132582672, phi_a_sw: 0.12833925602117668, dphi_t_st: 0.04086390362637295, dphi_il: 0.06154183688037939, dphi_k_st: -0.17702574499139648, dphi_a_st: 0.002076332646628685, dphi_a_sw: 0.030200066672662878, bias: -0.4073305332525022}
      swing_ankle: {phi_a_sw: -0.06456323993809958, dphi_a_sw: 0.05472591951052026, bias: -0.04128885167347664}
      hip_adduction: {phi_a_st: 0.07005219834460372, dphi_a_st: 0.06463955539275214, phi_roll: -0.00854694808905622, phi_yaw: -0.08414262281519885, phi_add: 0.09810859740866547, dphi_roll: 0.28312439712695464, dphi_yaw: 0.06433327592871477, dphi_add: 0.03289374155446488, bias: 0.18889669697184722}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9269011504206096, inter_leg: 1.1535969981174896, stance_knee: 0.9738306961280988, swing_knee: 1.0494780434668753, stance_ankle: 0.9942306246060363, swing_ankle: 0.9851408482404963, hip_adduction: 1.015401367292286}
    pd_gains:
      upper_body: {kp: 36.84511057555061, kd: 1.1026670103088336}
      inter_leg: {kp: 28.063239246592627, kd: 0.2536096149221552}
      stance_knee: {kp: 39.66275156388744, kd: 1.2711021167296197}
      swing_knee: {kp: 2.6888605166790627, kd: 0.06578312357040465}
      stance_ankle: {kp: 34.453555306256824, kd: 0.4685702571505562}
      swing_ankle: {kp: 6.675959081640031, kd: 0.43868845864584977}
      hip_adduction: {kp: 15.592562395138263, kd: 1.1089170758021294}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11117143421673854, phi_a_st: 0.0857211091589131, dphi_b: -0.14337016970642807, dphi_k_st: 0.036500490428936445, dphi_k_sw: 0.09867150564565216, dphi_a_st: -0.08356915210576493, bias: -0.23856002973715765}
      inter_leg: {phi_t_st: 0.13813681931577448, phi_il: 0.06819273543290592, phi_k_st: 0.04165139378672466, phi_k_sw: -0.057439640357447405, phi_a_st: -0.006408095808344179, dphi_il: -0.2340042926103478, bias: 0.7167475532491091}
      stance_knee: {phi_k_st: -0.12783077010908483, dphi_k_st: -0.0007893178692669604, bias: 0.11491045684012882}
      swing_knee: {phi_k_sw: 0.0965152424288117, dphi_k_sw: -0.01971604102637955, bias: -0.079670455801189}
      stance_ankle: {phi_b: -0.028583543314010508, phi_k_st: -0.07533427072765769, phi_a_st: 0.1659347706506934, phi_a_sw: 0.14041658119259143, dphi_t_st: 0.05633341510600369, dphi_il: 0.0689348293385743, dphi_k_st: -0.16082265968706028, dphi_a_st: 0.015588812411349484, dphi_a_sw: 0.054677703687940615, bias: -0.40214902344297454}
      swing_ankle: {phi_a_sw: -0.10746464355837182, dphi_a_sw: 0.050767002090214425, bias: -0.016574944029748857}
      hip_adduction: {phi_a_st: 0.07514088983802104, dphi_a_st: 0.11722171403421554, phi_roll: -0.0107016767900751, phi_yaw: -0.08937926257900067, phi_add: 0.09994712089863945, dphi_roll: 0.26040478054123584, dphi_yaw: 0.05066130284051467, dphi_add: 0.010318635024937288, bias: 0.16000219882351147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9469401918251757, inter_leg: 1.1239534838069918, stance_knee: 0.9881602791447222, swing_knee: 1.0668496565740364, stance_ankle: 1.0086319370111323, swing_ankle: 0.9879011272178135, hip_adduction: 1.0144610598362103}
    pd_gains:
      upper_body: {kp: 36.85315058126058, kd: 1.0783956820530785}
      inter_leg: {kp: 28.106625432315948, kd: 0.2586973770544672}
      stance_knee: {kp: 39.64446881919905, kd: 1.2568780683348915}
      swing_knee: {kp: 2.702832956890094, kd: 0.07022894363167799}
      stance_ankle: {kp: 34.44463403942135, kd: 0.471758518158187}
      swing_ankle: {kp: 6.683542451660948, kd: 0.4476039264306805}
      hip_adduction: {kp: 15.584834888176871, kd: 1.0980649350177094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11811634681523851, phi_a_st: 0.09611775564660735, dphi_b: -0.11838088419716228, dphi_k_st: 0.06079447984750273, dphi_k_sw: 0.10131075654652597, dphi_a_st: -0.0749918020671868, bias: -0.2282035862059933}
      inter_leg: {phi_t_st: 0.14327272978225367, phi_il: 0.04177761337357013, phi_k_st: 0.033760357977537195, phi_k_sw: -0.06407589163275476, phi_a_st: -0.009959380826393652, dphi_il: -0.267676087131446, bias: 0.7236212303205626}
      stance_knee: {phi_k_st: -0.11042942199515493, dphi_k_st: 0.007380036932774415, bias: 0.11980536999091645}
      swing_knee: {phi_k_sw: 0.08473131432472265, dphi_k_sw: -0.08246610380165945, bias: -0.10206164418690127}
      stance_ankle: {phi_b: -0.040133195540392456, phi_k_st: -0.041814882299687973, phi_a_st: 0.16032220646861767, phi_a_sw: 0.12250294873098082, dphi_t_st: 0.06159969644219842, dphi_il: 0.08055409412893128, dphi_k_st: -0.18196718391558897, dphi_a_st: -0.018515642375895053, dphi_a_sw: 0.06384841439181195, bias: -0.41869295473666335}
      swing_ankle: {phi_a_sw: -0.0484143248656021, dphi_a_sw: 0.04605910174095873, bias: -0.019023580327993006}
      hip_adduction: {phi_a_st: 0.0218039963684112, dphi_a_st: 0.11632968260775804, phi_roll: -0.005916093577392249, phi_yaw: -0.07693314758348799, phi_add: 0.10396716891546925, dphi_roll: 0.2647733272053138, dphi_yaw: 0.06514350107312505, dphi_add: 0.019425740443059145, bias: 0.16855919688728452}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379816169579054, inter_leg: 1.1177972753014291, stance_knee: 0.9887247061238017, swing_knee: 1.0437086692309714, stance_ankle: 0.9617361647200487, swing_ankle: 0.9825247895431954, hip_adduction: 1.012728782322304}
    pd_gains:
      upper_body: {kp: 36.80431417802179, kd: 1.0849232726079665}
      inter_leg: {kp: 28.095692390826663, kd: 0.28659885091297854}
      stance_knee: {kp: 39.64068053155486, kd: 1.280991971586451}
      swing_knee: {kp: 2.703633655563992, kd: 0.0769827800771827}
      stance_ankle: {kp: 34.42454907048791, kd: 0.46220116123034105}
      swing_ankle: {kp: 6.7008338520878645, kd: 0.43436307033984284}
      hip_adduction: {kp: 15.596488432527725, kd: 1.0602914797047058}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13416404727886688, phi_a_st: 0.07547331650124074, dphi_b: -0.11818558210378732, dphi_k_st: 0.05543953631471285, dphi_k_sw: 0.07508158365430312, dphi_a_st: -0.11158185357994754, bias: -0.23131604840727304}
      inter_leg: {phi_t_st: 0.12108615373037168, phi_il: 0.06566745769896064, phi_k_st: 0.032135726973279724, phi_k_sw: -0.07048457147998753, phi_a_st: 0.019404365662121205, dphi_il: -0.2394621170065735, bias: 0.7120373967211623}
      stance_knee: {phi_k_st: -0.12391027887602131, dphi_k_st: 0.05022465711471168, bias: 0.1444025269699882}
      swing_knee: {phi_k_sw: 0.1072341382096511, dphi_k_sw: -0.07647527774542866, bias: -0.10004675829650063}
      stance_ankle: {phi_b: -0.04229129475958014, phi_k_st: -0.06799644370114694, phi_a_st: 0.15402462163889286, phi_a_sw: 0.13976243368923408, dphi_t_st: 0.03873972056072333, dphi_il: 0.05726428274813142, dphi_k_st: -0.16435880546380027, dphi_a_st: 0.013865121484823597, dphi_a_sw: 0.0221780003895201, bias: -0.40244764232536395}
      swing_ankle: {phi_a_sw: -0.08614566407125242, dphi_a_sw: 0.059319761947244844, bias: -0.02867382565271571}
      hip_adduction: {phi_a_st: 0.03630297542969219, dphi_a_st: 0.060227800867583905, phi_roll: 0.003578740294967315, phi_yaw: -0.09725517914185641, phi_add: 0.08800190256746598, dphi_roll: 0.2833254476328753, dphi_yaw: 0.04800209463965576, dphi_add: 0.03726793486132736, bias: 0.17467274924379733}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9347109586981525, inter_leg: 1.132765673298868, stance_knee: 1.0077923454199862, swing_knee: 1.026065470587404, stance_ankle: 0.9636842885264095, swing_ankle: 0.9776418208571112, hip_adduction: 0.986058357026691}
    pd_gains:
      upper_body: {kp: 36.842797043241916, kd: 1.0875831629216106}
      inter_leg: {kp: 28.082068187761166, kd: 0.24837200264341822}
      stance_knee: {kp: 39.60478323999263, kd: 1.2958064810435206}
      swing_knee: {kp: 2.6823387080706236, kd: 0.049714107250071714}
      stance_ankle: {kp: 34.43116037019536, kd: 0.4687527936400862}
      swing_ankle: {kp: 6.676995301483634, kd: 0.4524028246158064}
      hip_adduction: {kp: 15.629517358232166, kd: 1.0907462617477321}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11059385246098584, phi_a_st: 0.06308626341921555, dphi_b: -0.11536921336439318, dphi_k_st: 0.08148332548386927, dphi_k_sw: 0.1086999481403094, dphi_a_st: -0.08948934224251888, bias: -0.24439206750823225}
      inter_leg: {phi_t_st: 0.15083257287729854, phi_il: 0.04561795264995136, phi_k_st: 0.030841210912634844, phi_k_sw: -0.06883163628849404, phi_a_st: -0.008215833662777871, dphi_il: -0.2561532955839373, bias: 0.7342568341789736}
      stance_knee: {phi_k_st: -0.11717296080481658, dphi_k_st: 0.016744139712065086, bias: 0.12283364040801517}
      swing_knee: {phi_k_sw: 0.1032143407509684, dphi_k_sw: -0.015790473547946476, bias: -0.08960721487155784}
      stance_ankle: {phi_b: -0.019096338666685468, phi_k_st: -0.06667246536669542, phi_a_st: 0.17455383630625584, phi_a_sw: 0.12327731891109672, dphi_t_st: 0.035038641061583706, dphi_il: 0.06369234132848242, dphi_k_st: -0.18869325222758673, dphi_a_st: -0.006472733497946095, dphi_a_sw: 0.049593410926258706, bias: -0.40579016637945897}
      swing_ankle: {phi_a_sw: -0.05165911286071734, dphi_a_sw: 0.055639924181502355, bias: -0.02956582799792144}
      hip_adduction: {phi_a_st: 0.06423518081769528, dphi_a_st: 0.09084821641159735, phi_roll: -0.014749361242809563, phi_yaw: -0.0868302362098237, phi_add: 0.04522824344848501, dphi_roll: 0.2837237812099657, dphi_yaw: 0.06191826695346147, dphi_add: 0.007246425444674556, bias: 0.1633455498055561}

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
    learning_rates: {upper_body: 0.919225082748982, inter_leg: 1.114908451084366, stance_knee: 0.9697564193498632, swing_knee: 1.0482132113529603, stance_ankle: 0.9967026360657707, swing_ankle: 0.9780077549907215, hip_adduction: 1.059739340560646}
    pd_gains:
      upper_body: {kp: 36.84405808756146, kd: 1.0811324229231474}
      inter_leg: {kp: 28.076682956622843, kd: 0.25360982330141146}
      stance_knee: {kp: 39.651231735834884, kd: 1.2925485208161898}
      swing_knee: {kp: 2.687719329773671, kd: 0.07094668638102075}
      stance_ankle: {kp: 34.42552242728828, kd: 0.46745068701183995}
      swing_ankle: {kp: 6.706510922700126, kd: 0.4294887617216812}
      hip_adduction: {kp: 15.578280877549362, kd: 1.1060641494097876}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12761004814725868, phi_a_st: 0.088442709513436, dphi_b: -0.1330582156742282, dphi_k_st: 0.0654375705127682, dphi_k_sw: 0.10147630760806174, dphi_a_st: -0.07785818996424904, bias: -0.218272971711183}
      inter_leg: {phi_t_st: 0.14338092804694297, phi_il: 0.05619503983557458, phi_k_st: 0.01518317203272367, phi_k_sw: -0.0723353787938501, phi_a_st: 0.01236185586579863, dphi_il: -0.24005744150905048, bias: 0.7225755017503857}
      stance_knee: {phi_k_st: -0.12825092544036373, dphi_k_st: 0.05754939763454026, bias: 0.10710999873613161}
      swing_knee: {phi_k_sw: 0.09266074408993975, dphi_k_sw: -0.07841469860157729, bias: -0.09532669520857556}
      stance_ankle: {phi_b: -0.0351035408751597, phi_k_st: -0.052223640579080306, phi_a_st: 0.15023317713628898, phi_a_sw: 0.13298025435335373, dphi_t_st: 0.05710761465547111, dphi_il: 0.08439920421204712, dphi_k_st: -0.16715295221314214, dphi_a_st: -0.02193704124091619, dphi_a_sw: 0.04094317642600959, bias: -0.41504864764780186}
      swing_ankle: {phi_a_sw: -0.09392068327506563, dphi_a_sw: 0.06008037671902252, bias: -0.017836393805713804}
      hip_adduction: {phi_a_st: 0.07516772659203694, dphi_a_st: 0.04534663047569405, phi_roll: -0.0032826431830655523, phi_yaw: -0.10209527658705171, phi_add: 0.10265070490324672, dphi_roll: 0.2975686188307445, dphi_yaw: 0.0643517487230502, dphi_add: 0.034255135736783855, bias: 0.14724040098310615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9495187735227278, inter_leg: 1.1285926851051464, stance_knee: 0.9670697225855247, swing_knee: 1.052890216708563, stance_ankle: 1.016273195925002, swing_ankle: 1.0008186892020587, hip_adduction: 1.0116374810831474}
    pd_gains:
      upper_body: {kp: 36.85188602576974, kd: 1.0866334756015268}
      inter_leg: {kp: 28.09488638894446, kd: 0.24629515797931728}
      stance_knee: {kp: 39.60348664275042, kd: 1.250490978914534}
      swing_knee: {kp: 2.6999860137012646, kd: 0.07339762287769554}
      stance_ankle: {kp: 34.43869067067792, kd: 0.41745351995255797}
      swing_ankle: {kp: 6.702784971743466, kd: 0.4608033037105138}
      hip_adduction: {kp: 15.578726530236167, kd: 1.1023747501293226}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1494836949002712, phi_a_st: 0.07416023849689267, dphi_b: -0.13484770509706645, dphi_k_st: 0.08680915634424491, dphi_k_sw: 0.06768860869579105, dphi_a_st: -0.07778887861980573, bias: -0.2162820409869929}
      inter_leg: {phi_t_st: 0.16798386514151056, phi_il: 0.0708936047384893, phi_k_st: 0.030732210425159175, phi_k_sw: -0.06087859785852979, phi_a_st: 0.02456549792511933, dphi_il: -0.23248757096799272, bias: 0.7047025262509626}
      stance_knee: {phi_k_st: -0.14187790981576304, dphi_k_st: 0.046561186445708926, bias: 0.10821765530998322}
      swing_knee: {phi_k_sw: 0.09184013002424023, dphi_k_sw: -0.0336832745268919, bias: -0.12844648694549265}
      stance_ankle: {phi_b: -0.03748586302897047, phi_k_st: -0.06335877925911122, phi_a_st: 0.1667684573573042, phi_a_sw: 0.11874043269813418, dphi_t_st: 0.031452907766847275, dphi_il: 0.047705611340712106, dphi_k_st: -0.1580397901667257, dphi_a_st: 0.012133049040419397, dphi_a_sw: 0.03114750439773112, bias: -0.40422249554669476}
      swing_ankle: {phi_a_sw: -0.09745755156290856, dphi_a_sw: 0.06473399731930699, bias: -0.009712052788098433}
      hip_adduction: {phi_a_st: 0.056362486903342494, dphi_a_st: 0.07679175270792472, phi_roll: -0.011130507816352695, phi_yaw: -0.12223465290479243, phi_add: 0.03902461083726898, dphi_roll: 0.2697170328150595, dphi_yaw: 0.04200154634264963, dphi_add: 0.0235724663587829, bias: 0.17589882828893755}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9584654605977887, inter_leg: 1.1497117347717214, stance_knee: 1.0168425727420458, swing_knee: 1.048721068619917, stance_ankle: 0.9730244640983663, swing_ankle: 0.9643603369976532, hip_adduction: 1.072542535268294}
    pd_gains:
      upper_body: {kp: 36.8656819916036, kd: 1.077950980088313}
      inter_leg: {kp: 28.088169758676557, kd: 0.2769459365844446}
      stance_knee: {kp: 39.645148410279305, kd: 1.2781601096296826}
      swing_knee: {kp: 2.68862678139255, kd: 0.08936856035094826}
      stance_ankle: {kp: 34.40170393387844, kd: 0.41096060482978825}
      swing_ankle: {kp: 6.7065567817900975, kd: 0.4516678760278453}
      hip_adduction: {kp: 15.585660497618417, kd: 1.0579254994787193}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1491299009096516, phi_a_st: 0.09851196597341054, dphi_b: -0.14817247244810922, dphi_k_st: 0.10068042219315576, dphi_k_sw: 0.0958263139148737, dphi_a_st: -0.12279463799568323, bias: -0.2200456044903992}
      inter_leg: {phi_t_st: 0.16428908098067369, phi_il: 0.05935291354597792, phi_k_st: 0.0086210866545468, phi_k_sw: -0.057113945055289564, phi_a_st: 0.01290473609252355, dphi_il: -0.2558791514602664, bias: 0.7476470594456273}
      stance_knee: {phi_k_st: -0.12820567999610483, dphi_k_st: 0.01905422889370201, bias: 0.10284511306349045}
      swing_knee: {phi_k_sw: 0.08060879792869624, dphi_k_sw: -0.048141799136128115, bias: -0.10460417912980419}
      stance_ankle: {phi_b: -0.04360773425841308, phi_k_st: -0.05539266127289984, phi_a_st: 0.1856876050275682, phi_a_sw: 0.14083286093931696, dphi_t_st: 0.04500316641290498, dphi_il: 0.06788745243822908, dphi_k_st: -0.15138717821722877, dphi_a_st: -0.01763844311838251, dphi_a_sw: 0.030995563680205222, bias: -0.40534286976080924}
      swing_ankle: {phi_a_sw: -0.04924500835166905, dphi_a_sw: 0.03448497386506371, bias: -0.012270248437213421}
      hip_adduction: {phi_a_st: 0.035524562357181766, dphi_a_st: 0.04541175174234392, phi_roll: -0.015103833162276523, phi_yaw: -0.09525087526162336, phi_add: 0.11179089819722006, dphi_roll: 0.2579151061397383, dphi_yaw: 0.08167289197701139, dphi_add: 0.06711128273495168, bias: 0.18690831930674376}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244854331047633, inter_leg: 1.1427183164487906, stance_knee: 0.9924546109515061, swing_knee: 1.078081831415554, stance_ankle: 0.994289150956639, swing_ankle: 0.9679863679716041, hip_adduction: 1.0115670986988559}
    pd_gains:
      upper_body: {kp: 36.85798696522555, kd: 1.0801946489316787}
      inter_leg: {kp: 28.08835191988691, kd: 0.26821083705974275}
      stance_knee: {kp: 39.64322921540599, kd: 1.2657870818199968}
      swing_knee: {kp: 2.7000682897955985, kd: 0.0711330833355608}
      stance_ankle: {kp: 34.40979843130438, kd: 0.44365790906170877}
      swing_ankle: {kp: 6.675690959533418, kd: 0.46457148963074985}
      hip_adduction: {kp: 15.568343753947595, kd: 1.0967220179312203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13024840487723707, phi_a_st: 0.09012056762306224, dphi_b: -0.10948262703084435, dphi_k_st: 0.08003224704570838, dphi_k_sw: 0.10014720106232608, dphi_a_st: -0.07920699532040609, bias: -0.21567357586097724}
      inter_leg: {phi_t_st: 0.1770367684150734, phi_il: 0.0778619323556526, phi_k_st: 0.036616825499865606, phi_k_sw: -0.07231962869941995, phi_a_st: 0.020323541535627383, dphi_il: -0.2799709487949147, bias: 0.7244375714258956}
      stance_knee: {phi_k_st: -0.11318769636564968, dphi_k_st: 0.0022609000294845326, bias: 0.12095639657789009}
      swing_knee: {phi_k_sw: 0.0961384436006312, dphi_k_sw: -0.07483971571135704, bias: -0.12398117029335486}
      stance_ankle: {phi_b: -0.02528739954618495, phi_k_st: -0.07166026232046989, phi_a_st: 0.15847234140409813, phi_a_sw: 0.13896905399428638, dphi_t_st: 0.025657776069641914, dphi_il: 0.047637563632727024, dphi_k_st: -0.18083996276525513, dphi_a_st: 0.006026817535691224, dphi_a_sw: 0.04325810202121602, bias: -0.3982422627196891}
      swing_ankle: {phi_a_sw: -0.10916937532557663, dphi_a_sw: 0.05101583489179233, bias: -0.016923144653938446}
      hip_adduction: {phi_a_st: 0.02691557513574541, dphi_a_st: 0.10594984199876625, phi_roll: -0.027185147168770678, phi_yaw: -0.08736659547085011, phi_add: 0.03752314338390502, dphi_roll: 0.27647702862877577, dphi_yaw: 0.08196529574579142, dphi_add: 0.04740445458383855, bias: 0.1707432637358023}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964884512634675, inter_leg: 1.1355385200638097, stance_knee: 0.982751758139145, swing_knee: 1.078048734709939, stance_ankle: 1.0008405250423051, swing_ankle: 0.9693689451793649, hip_adduction: 0.9988618602503281}
    pd_gains:
      upper_body: {kp: 36.85155920179823, kd: 1.073817842080439}
      inter_leg: {kp: 28.077950092591504, kd: 0.2643929014598889}
      stance_knee: {kp: 39.65633421241763, kd: 1.2447596812508683}
      swing_knee: {kp: 2.7064223105245473, kd: 0.08181840808795433}
      stance_ankle: {kp: 34.41784041850274, kd: 0.4166714584870503}
      swing_ankle: {kp: 6.69194559944635, kd: 0.46251603901943655}
      hip_adduction: {kp: 15.583654949872065, kd: 1.083033298847486}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1457172974819607, phi_a_st: 0.0956922249088997, dphi_b: -0.14969483382402796, dphi_k_st: 0.07333024223429122, dphi_k_sw: 0.09365994611731462, dphi_a_st: -0.04810012242412567, bias: -0.24637539314146664}
      inter_leg: {phi_t_st: 0.155678344651685, phi_il: 0.09512641432902008, phi_k_st: 0.010609930900656572, phi_k_sw: -0.06185866763530635, phi_a_st: 0.02240751970119425, dphi_il: -0.2358049923830259, bias: 0.7161683449273862}
      stance_knee: {phi_k_st: -0.14475951044117238, dphi_k_st: 0.07764740481455837, bias: 0.10272619009168485}
      swing_knee: {phi_k_sw: 0.06894306864772996, dphi_k_sw: -0.07894244324171654, bias: -0.093645396288847}
      stance_ankle: {phi_b: -0.03431535418686288, phi_k_st: -0.07922976416091415, phi_a_st: 0.18022159379262193, phi_a_sw: 0.1326334204076211, dphi_t_st: 0.03240273345417631, dphi_il: 0.04428044492469887, dphi_k_st: -0.18364823489296986, dphi_a_st: -0.01926965405340145, dphi_a_sw: 0.03845111055842907, bias: -0.40247628431758015}
      swing_ankle: {phi_a_sw: -0.05636331941292448, dphi_a_sw: 0.03953364688138381, bias: -0.020784502643642542}
      hip_adduction: {phi_a_st: 0.03263130277430028, dphi_a_st: 0.05420641826551301, phi_roll: -0.047337467867645804, phi_yaw: -0.09470369996493094, phi_add: 0.05075170600626162, dphi_roll: 0.2555232860875681, dphi_yaw: 0.056997908551351346, dphi_add: 0.06902462055661318, bias: 0.18185778570628205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9248430233293476, inter_leg: 1.1557806793516545, stance_knee: 0.9665711508357657, swing_knee: 1.0587791563326403, stance_ankle: 1.0271955665270767, swing_ankle: 0.991092199442334, hip_adduction: 1.0138138989132701}
    pd_gains:
      upper_body: {kp: 36.85718482174081, kd: 1.077649271822803}
      inter_leg: {kp: 28.0788683264614, kd: 0.2573767560970939}
      stance_knee: {kp: 39.62377358754366, kd: 1.2545243800808856}
      swing_knee: {kp: 2.719371174136603, kd: 0.07180872480290455}
      stance_ankle: {kp: 34.453447368089606, kd: 0.47142649506603385}
      swing_ankle: {kp: 6.66783903538886, kd: 0.45221329690923495}
      hip_adduction: {kp: 15.586804771682115, kd: 1.0874669712524607}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14548620943709886, phi_a_st: 0.08470633634777978, dphi_b: -0.14533169902719303, dphi_k_st: 0.05637118137176768, dphi_k_sw: 0.1095132843199831, dphi_a_st: -0.07630058721699404, bias: -0.20936141090649615}
      inter_leg: {phi_t_st: 0.17029815214837934, phi_il: 0.05521273513087864, phi_k_st: 0.029284129243380773, phi_k_sw: -0.05524611936690145, phi_a_st: 0.0022491624498899394, dphi_il: -0.24272200374834016, bias: 0.7065147865642979}
      stance_knee: {phi_k_st: -0.10989829361690545, dphi_k_st: 0.040668964061324926, bias: 0.11666637773282242}
      swing_knee: {phi_k_sw: 0.06794241531112911, dphi_k_sw: -0.038807467071356704, bias: -0.08759479831977485}
      stance_ankle: {phi_b: -0.03762299581645556, phi_k_st: -0.06112427702536605, phi_a_st: 0.1550221909785706, phi_a_sw: 0.12570934295080097, dphi_t_st: 0.02849137733495108, dphi_il: 0.0485459864647564, dphi_k_st: -0.1437012104643967, dphi_a_st: 0.012229827428525995, dphi_a_sw: 0.03741775114475385, bias: -0.4096690770972678}
      swing_ankle: {phi_a_sw: -0.0938237416132631, dphi_a_sw: 0.0689589388874362, bias: -0.022965049619949066}
      hip_adduction: {phi_a_st: 0.05088222007979456, dphi_a_st: 0.12242630182593635, phi_roll: -0.04047117322037203, phi_yaw: -0.09494854136262951, phi_add: 0.04220762360946619, dphi_roll: 0.3110893011152405, dphi_yaw: 0.058102807735112116, dphi_add: 0.015678508425315787, bias: 0.17593896637790274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244366105889145, inter_leg: 1.1478753218346647, stance_knee: 0.9744510199195621, swing_knee: 1.0531838417161064, stance_ankle: 0.9997192802889057, swing_ankle: 0.9794617637706436, hip_adduction: 1.0582611757423646}
    pd_gains:
      upper_body: {kp: 36.84544624906437, kd: 1.0836870870221804}
      inter_leg: {kp: 28.080415150837165, kd: 0.2485792413076564}
      stance_knee: {kp: 39.64769504904311, kd: 1.26060212656863}
      swing_knee: {kp: 2.7237244761762742, kd: 0.07281557077991091}
      stance_ankle: {kp: 34.45546916526041, kd: 0.4702435039743287}
      swing_ankle: {kp: 6.686152652817113, kd: 0.4557223391636812}
      hip_adduction: {kp: 15.572180871699308, kd: 1.088014544997418}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13469807504319967, phi_a_st: 0.09070565360672184, dphi_b: -0.15677770866742013, dphi_k_st: 0.06132225510702568, dphi_k_sw: 0.09519660617787518, dphi_a_st: -0.08337157810465491, bias: -0.21941071360445616}
      inter_leg: {phi_t_st: 0.1800913766496508, phi_il: 0.05121804836565069, phi_k_st: 0.027610928233743344, phi_k_sw: -0.06025554556028411, phi_a_st: -0.0037117701642265634, dphi_il: -0.2294524306794081, bias: 0.7048741225266562}
      stance_knee: {phi_k_st: -0.13345443697891088, dphi_k_st: 0.06767301553356661, bias: 0.10964117566035124}
      swing_knee: {phi_k_sw: 0.0900171585710855, dphi_k_sw: -0.011083680703691663, bias: -0.10134487324843687}
      stance_ankle: {phi_b: -0.03938544731693551, phi_k_st: -0.05391041675787793, phi_a_st: 0.15524384496453952, phi_a_sw: 0.14880367856247287, dphi_t_st: 0.0318101100706814, dphi_il: 0.06376666367841384, dphi_k_st: -0.18159117719739548, dphi_a_st: 0.013412704491338754, dphi_a_sw: 0.047131743062909896, bias: -0.41185114647721854}
      swing_ankle: {phi_a_sw: -0.09472951127909357, dphi_a_sw: 0.06851594817344422, bias: -0.016104398509070545}
      hip_adduction: {phi_a_st: 0.05723576563046389, dphi_a_st: 0.07473664652109212, phi_roll: -0.03443330064104084, phi_yaw: -0.0952845486348895, phi_add: 0.09471947992510632, dphi_roll: 0.3118748535479045, dphi_yaw: 0.05726333668468762, dphi_add: 0.01807823397984966, bias: 0.17491140894030874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189618759729575, inter_leg: 1.1205894287695963, stance_knee: 0.9739237428810164, swing_knee: 1.0495265372200653, stance_ankle: 0.9950128871593054, swing_ankle: 0.9768228680218688, hip_adduction: 1.0675937590520836}
    pd_gains:
      upper_body: {kp: 36.84560614128768, kd: 1.0794970073431094}
      inter_leg: {kp: 28.073795613240378, kd: 0.2657749622568507}
      stance_knee: {kp: 39.65127308800851, kd: 1.261323029275671}
      swing_knee: {kp: 2.6998303573099682, kd: 0.07126190644628355}
      stance_ankle: {kp: 34.42687825637777, kd: 0.46610537246271466}
      swing_ankle: {kp: 6.679070062688401, kd: 0.45020604095583333}
      hip_adduction: {kp: 15.574022787353128, kd: 1.0904682962385304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11363275497246222, phi_a_st: 0.0813217693048537, dphi_b: -0.14992075526650184, dphi_k_st: 0.08653139338292556, dphi_k_sw: 0.10259323951105592, dphi_a_st: -0.09457152571136714, bias: -0.22524444380876313}
      inter_leg: {phi_t_st: 0.15377193883756496, phi_il: 0.05210081297501714, phi_k_st: 0.028635505393091697, phi_k_sw: -0.05805259351982549, phi_a_st: -0.002472322003002408, dphi_il: -0.2450559364122882, bias: 0.7211971702169412}
      stance_knee: {phi_k_st: -0.12785503320556665, dphi_k_st: 0.06063058323118127, bias: 0.11841074916621452}
      swing_knee: {phi_k_sw: 0.08818525038939581, dphi_k_sw: -0.02362978327013571, bias: -0.0934998861481344}
      stance_ankle: {phi_b: -0.030431822669250288, phi_k_st: -0.04814596152341933, phi_a_st: 0.1531251215527536, phi_a_sw: 0.136714258187907, dphi_t_st: 0.044786435289760756, dphi_il: 0.07190447727797067, dphi_k_st: -0.18327414720023216, dphi_a_st: 0.003998929945639591, dphi_a_sw: 0.03260428685366852, bias: -0.416766125718454}
      swing_ankle: {phi_a_sw: -0.07432736708327094, dphi_a_sw: 0.058056583279677436, bias: -0.019229047690018115}
      hip_adduction: {phi_a_st: 0.02680834287043277, dphi_a_st: 0.11472296211376858, phi_roll: -0.009640918994009734, phi_yaw: -0.07931031358168468, phi_add: 0.09815301542414366, dphi_roll: 0.3114332997117739, dphi_yaw: 0.062435112169442905, dphi_add: 0.016009453922064532, bias: 0.18758362896650152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9144851020208881, inter_leg: 1.1174855372372938, stance_knee: 0.978190730641396, swing_knee: 1.0510503477951012, stance_ankle: 0.9752877406018788, swing_ankle: 0.9727468946578801, hip_adduction: 1.0101196746632337}
    pd_gains:
      upper_body: {kp: 36.82227191588089, kd: 1.0732374075799986}
      inter_leg: {kp: 28.097793157994914, kd: 0.29890878429516354}
      stance_knee: {kp: 39.64762571122274, kd: 1.2700799202799251}
      swing_knee: {kp: 2.685320104661456, kd: 0.07762679163673389}
      stance_ankle: {kp: 34.4216249232294, kd: 0.47564912612830146}
      swing_ankle: {kp: 6.701866968711937, kd: 0.43310560516440466}
      hip_adduction: {kp: 15.600137126200726, kd: 1.0703680011791763}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12166104401823082, phi_a_st: 0.06786826740093173, dphi_b: -0.11969143328770117, dphi_k_st: 0.03713429145887885, dphi_k_sw: 0.06659968522558532, dphi_a_st: -0.09979942745245086, bias: -0.22819054391006413}
      inter_leg: {phi_t_st: 0.1358217373238295, phi_il: 0.06121784663837494, phi_k_st: 0.034110129981138, phi_k_sw: -0.06647137115780063, phi_a_st: -1.9863820794514993e-05, dphi_il: -0.23843968304889895, bias: 0.7275551625956861}
      stance_knee: {phi_k_st: -0.12610496992626685, dphi_k_st: 0.06253372502370498, bias: 0.12975911059891504}
      swing_knee: {phi_k_sw: 0.09155918978152693, dphi_k_sw: -0.06925409410191152, bias: -0.0977433055948419}
      stance_ankle: {phi_b: -0.026299250995994262, phi_k_st: -0.06179070892633834, phi_a_st: 0.14271024048810113, phi_a_sw: 0.1348020425611111, dphi_t_st: 0.041835452053920856, dphi_il: 0.07484273489197343, dphi_k_st: -0.1594007820710739, dphi_a_st: 0.015910360424885937, dphi_a_sw: 0.017702055972193844, bias: -0.4026986285887221}
      swing_ankle: {phi_a_sw: -0.09105549896676522, dphi_a_sw: 0.05478648895700103, bias: -0.016053324208878214}
      hip_adduction: {phi_a_st: 0.03162971124399877, dphi_a_st: 0.05407472659668452, phi_roll: -0.024129408045216377, phi_yaw: -0.09231946289751608, phi_add: 0.0940792210500373, dphi_roll: 0.30459209383413854, dphi_yaw: 0.031011636662126238, dphi_add: 0.04209580536605728, bias: 0.1833672164257253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262873084791867, inter_leg: 1.1169514172656345, stance_knee: 1.0031205422102345, swing_knee: 1.058831517512233, stance_ankle: 0.9917573219678167, swing_ankle: 0.9759614475459129, hip_adduction: 1.0790556741371053}
    pd_gains:
      upper_body: {kp: 36.84692327547114, kd: 1.088031017712975}
      inter_leg: {kp: 28.079617946066783, kd: 0.2629056216264621}
      stance_knee: {kp: 39.646939173455, kd: 1.2705988897867588}
      swing_knee: {kp: 2.7002818230480368, kd: 0.06159347278506378}
      stance_ankle: {kp: 34.42328393853969, kd: 0.4620586413044829}
      swing_ankle: {kp: 6.677446479424227, kd: 0.4326604716918843}
      hip_adduction: {kp: 15.572327342647599, kd: 1.1099800993430515}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14221586067820563, phi_a_st: 0.08146730582608934, dphi_b: -0.14011715920433837, dphi_k_st: 0.08987027460427212, dphi_k_sw: 0.09400701649993093, dphi_a_st: -0.09032595553677136, bias: -0.23012274659473414}
      inter_leg: {phi_t_st: 0.15811585309330095, phi_il: 0.047270722313784756, phi_k_st: 0.03912577788876021, phi_k_sw: -0.053944240781421654, phi_a_st: 0.007963689359789517, dphi_il: -0.24291817557088177, bias: 0.7228597984410967}
      stance_knee: {phi_k_st: -0.13530159675538636, dphi_k_st: 0.05541689769262462, bias: 0.1108129292145071}
      swing_knee: {phi_k_sw: 0.08512628627903138, dphi_k_sw: -0.013026241774672816, bias: -0.09059742885646943}
      stance_ankle: {phi_b: -0.05700824623797583, phi_k_st: -0.05853311623025866, phi_a_st: 0.15772579318765786, phi_a_sw: 0.12285694493417927, dphi_t_st: 0.054390742154137445, dphi_il: 0.061879163635654454, dphi_k_st: -0.18293916998639434, dphi_a_st: 0.002926697561712625, dphi_a_sw: 0.04046258640229674, bias: -0.4101525705344171}
      swing_ankle: {phi_a_sw: -0.07080485299107775, dphi_a_sw: 0.0570686576937508, bias: -0.06057060342764363}
      hip_adduction: {phi_a_st: 0.07009472926321732, dphi_a_st: 0.06292998744677927, phi_roll: -0.010471476287837313, phi_yaw: -0.09274885972425292, phi_add: 0.09805958707818119, dphi_roll: 0.3133647664037176, dphi_yaw: 0.06244764848057385, dphi_add: 0.03504407399279716, bias: 0.1878931964704432}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931671121726976, inter_leg: 1.1147379879484254, stance_knee: 0.9848092525510895, swing_knee: 1.0534410336642686, stance_ankle: 0.9793591389659475, swing_ankle: 0.9821030611900152, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.823152558023764, kd: 1.098381808047461}
      inter_leg: {kp: 28.107872420045325, kd: 0.284368216941942}
      stance_knee: {kp: 39.645436294288984, kd: 1.2706055725244658}
      swing_knee: {kp: 2.688072984540309, kd: 0.07398800288232536}
      stance_ankle: {kp: 34.4276153552767, kd: 0.4621906312825319}
      swing_ankle: {kp: 6.704139630719223, kd: 0.44520166287487334}
      hip_adduction: {kp: 15.602090659542295, kd: 1.1073917394566215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11244683860312285, phi_a_st: 0.06846043422039087, dphi_b: -0.143527235987065, dphi_k_st: 0.04286924718707261, dphi_k_sw: 0.07918681374626221, dphi_a_st: -0.10563173725531552, bias: -0.23396236359798175}
      inter_leg: {phi_t_st: 0.14000099292825377, phi_il: 0.0656579959164232, phi_k_st: 0.024294964665830247, phi_k_sw: -0.061680454571541164, phi_a_st: 0.010015692179339727, dphi_il: -0.23582734891004928, bias: 0.7110926438997672}
      stance_knee: {phi_k_st: -0.13063092043343702, dphi_k_st: 0.05877268358048394, bias: 0.14099913056984759}
      swing_knee: {phi_k_sw: 0.09392864342755583, dphi_k_sw: -0.0771732245455597, bias: -0.08331722288691774}
      stance_ankle: {phi_b: -0.03402953766090507, phi_k_st: -0.06766152733051928, phi_a_st: 0.16319196884089227, phi_a_sw: 0.13650025830149748, dphi_t_st: 0.04550409921604676, dphi_il: 0.06630359701710822, dphi_k_st: -0.16203617010104612, dphi_a_st: 0.016040027640905168, dphi_a_sw: 0.02388112890477564, bias: -0.4065690939010773}
      swing_ankle: {phi_a_sw: -0.09438661939357947, dphi_a_sw: 0.04102615874753185, bias: -0.031356493387642854}
      hip_adduction: {phi_a_st: 0.0372229062192818, dphi_a_st: 0.12214810165745926, phi_roll: -0.00041393783280706427, phi_yaw: -0.0937993673235832, phi_add: 0.08750401636458113, dphi_roll: 0.2983421620696917, dphi_yaw: 0.04418219604533432, dphi_add: 0.035198550783992935, bias: 0.17462672764266157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244327146801008, inter_leg: 1.1336448523237213, stance_knee: 0.9905121807189179, swing_knee: 1.0570760820011722, stance_ankle: 0.9983921875419874, swing_ankle: 0.9959884673010136, hip_adduction: 1.01358700960518}
    pd_gains:
      upper_body: {kp: 36.82846097145769, kd: 1.0915665558338454}
      inter_leg: {kp: 28.08512956481388, kd: 0.27497451799650935}
      stance_knee: {kp: 39.634068525267296, kd: 1.2604955398475555}
      swing_knee: {kp: 2.71917413947332, kd: 0.07287381197618613}
      stance_ankle: {kp: 34.45099222450988, kd: 0.43853961093161875}
      swing_ankle: {kp: 6.684833288027883, kd: 0.4558968619279637}
      hip_adduction: {kp: 15.581516420099074, kd: 1.11018181673978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1460185452783763, phi_a_st: 0.08129981228730937, dphi_b: -0.13868155614284755, dphi_k_st: 0.060850941844497956, dphi_k_sw: 0.10802962769684159, dphi_a_st: -0.08447899777094635, bias: -0.2154368534372727}
      inter_leg: {phi_t_st: 0.14040100911610157, phi_il: 0.08573332324417171, phi_k_st: 0.023162433741195962, phi_k_sw: -0.05522828176192229, phi_a_st: 0.015212087697618079, dphi_il: -0.24242599665048978, bias: 0.7252815636347091}
      stance_knee: {phi_k_st: -0.1149450344936818, dphi_k_st: 0.0437420142235822, bias: 0.11538749640634813}
      swing_knee: {phi_k_sw: 0.06920219776365945, dphi_k_sw: -0.032177459545842085, bias: -0.08013507057971869}
      stance_ankle: {phi_b: -0.040364840317020916, phi_k_st: -0.05584880184886433, phi_a_st: 0.17046361822267847, phi_a_sw: 0.14275090000847562, dphi_t_st: 0.054518152293233556, dphi_il: 0.07560997740651833, dphi_k_st: -0.1644380318379954, dphi_a_st: -0.001263091453106427, dphi_a_sw: 0.04664821545282034, bias: -0.40729498862235136}
      swing_ankle: {phi_a_sw: -0.09925664602048112, dphi_a_sw: 0.06496457877302245, bias: -0.03225948994525403}
      hip_adduction: {phi_a_st: 0.01697066830275717, dphi_a_st: 0.080501192465567, phi_roll: -0.027949394933798524, phi_yaw: -0.09091226560468953, phi_add: 0.04207733310038589, dphi_roll: 0.3084604730613686, dphi_yaw: 0.06092008069382684, dphi_add: 0.021049247758470228, bias: 0.15671507937863036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9378642029313453, inter_leg: 1.1330259556698505, stance_knee: 0.9801488740239211, swing_knee: 1.0434244572410165, stance_ankle: 0.9977188713288023, swing_ankle: 0.9876640087973194, hip_adduction: 0.9975482207983504}
    pd_gains:
      upper_body: {kp: 36.82656266574249, kd: 1.0848779534807225}
      inter_leg: {kp: 28.08498872520298, kd: 0.25917140111935516}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.684669313609098, kd: 0.08873395915184096}
      stance_ankle: {kp: 34.44261140782621, kd: 0.4683915279778414}
      swing_ankle: {kp: 6.682831627947786, kd: 0.45753041684209456}
      hip_adduction: {kp: 15.578361075359194, kd: 1.1068248866676735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14124673667359125, phi_a_st: 0.08709647425578815, dphi_b: -0.1411030356738877, dphi_k_st: 0.07300665578494547, dphi_k_sw: 0.10553230483332411, dphi_a_st: -0.12297522633423462, bias: -0.2167791865842635}
      inter_leg: {phi_t_st: 0.1433950384644024, phi_il: 0.05015472818947939, phi_k_st: 0.01759384349640072, phi_k_sw: -0.04962659127575883, phi_a_st: 0.013297882029096809, dphi_il: -0.24835986828127482, bias: 0.7170423444326587}
      stance_knee: {phi_k_st: -0.10479704716636006, dphi_k_st: 0.046227326214748767, bias: 0.10893627156921705}
      swing_knee: {phi_k_sw: 0.08813634250583896, dphi_k_sw: -0.06962689278650208, bias: -0.07643230832297472}
      stance_ankle: {phi_b: -0.02831819041758437, phi_k_st: -0.04885215680791329, phi_a_st: 0.1651952784159432, phi_a_sw: 0.14580117196522127, dphi_t_st: 0.03676397702106543, dphi_il: 0.07805856736943316, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.0031712893658247575, dphi_a_sw: 0.04743852577716944, bias: -0.4129586591927064}
      swing_ankle: {phi_a_sw: -0.04038674355262077, dphi_a_sw: 0.06253323414396927, bias: -0.031697722546921436}
      hip_adduction: {phi_a_st: 0.00795980745782095, dphi_a_st: 0.04684531911750328, phi_roll: -0.027571652981323757, phi_yaw: -0.053047059523409185, phi_add: 0.08268687429729617, dphi_roll: 0.2603426792849063, dphi_yaw: 0.07605889317387854, dphi_add: 0.01704249363043551, bias: 0.144766909811222}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9653532211553716, inter_leg: 1.1321639861039634, stance_knee: 1.0091556324319289, swing_knee: 1.0501069097346238, stance_ankle: 0.9716011826830141, swing_ankle: 0.9683494919793205, hip_adduction: 1.0110018741356037}
    pd_gains:
      upper_body: {kp: 36.846895258786645, kd: 1.0814143367384172}
      inter_leg: {kp: 28.090176828336084, kd: 0.2666086531349034}
      stance_knee: {kp: 39.65371052055281, kd: 1.265480947747178}
      swing_knee: {kp: 2.6997947331131553, kd: 0.08592829824955452}
      stance_ankle: {kp: 34.39409331071712, kd: 0.42410663527523057}
      swing_ankle: {kp: 6.70369880811006, kd: 0.4340213242611435}
      hip_adduction: {kp: 15.568523915713968, kd: 1.0656251001015506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13881237682691566, phi_a_st: 0.08484585763016722, dphi_b: -0.1451102675696139, dphi_k_st: 0.07622059397235514, dphi_k_sw: 0.08672862058717902, dphi_a_st: -0.05457876772978549, bias: -0.2397646695665818}
      inter_leg: {phi_t_st: 0.1490346922708337, phi_il: 0.06814800723552508, phi_k_st: 0.020424067648030297, phi_k_sw: -0.05815776190878487, phi_a_st: 0.020970403051468942, dphi_il: -0.25015544770553044, bias: 0.7378511958242102}
      stance_knee: {phi_k_st: -0.14049063681051607, dphi_k_st: 0.028124371822172717, bias: 0.10367265477421275}
      swing_knee: {phi_k_sw: 0.08600721171408089, dphi_k_sw: -0.047757072077655977, bias: -0.10517421402696632}
      stance_ankle: {phi_b: -0.03566458453709368, phi_k_st: -0.05306834602118215, phi_a_st: 0.19431185099620848, phi_a_sw: 0.13293319322889358, dphi_t_st: 0.03753582464773639, dphi_il: 0.06186075375441007, dphi_k_st: -0.1477354689074651, dphi_a_st: -0.01896629456261778, dphi_a_sw: 0.04086143849064464, bias: -0.41461951568170063}
      swing_ankle: {phi_a_sw: -0.04733204675120724, dphi_a_sw: 0.03534114296474056, bias: -0.015895589067962828}
      hip_adduction: {phi_a_st: 0.06324258246955894, dphi_a_st: 0.047485364114700876, phi_roll: -0.022742778222855493, phi_yaw: -0.09133719353786601, phi_add: 0.10688633235531367, dphi_roll: 0.2563405985085612, dphi_yaw: 0.057958172831748686, dphi_add: 0.057759730983403076, bias: 0.18195641564407766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9132396553236677, inter_leg: 1.1145508833513413, stance_knee: 1.015941981281793, swing_knee: 1.054733230973471, stance_ankle: 0.9661725434068764, swing_ankle: 0.9702908362749978, hip_adduction: 1.011414720167785}
    pd_gains:
      upper_body: {kp: 36.853063134901, kd: 1.076530953729421}
      inter_leg: {kp: 28.084013798139207, kd: 0.26233328866103744}
      stance_knee: {kp: 39.64918015084744, kd: 1.2620282611206386}
      swing_knee: {kp: 2.700731569674026, kd: 0.07776799658588333}
      stance_ankle: {kp: 34.3978028909327, kd: 0.4705802293115007}
      swing_ankle: {kp: 6.714632005195945, kd: 0.43007931695927304}
      hip_adduction: {kp: 15.557638035404622, kd: 1.092584895951618}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.132403200031236, phi_a_st: 0.08124993432744439, dphi_b: -0.14744162981504833, dphi_k_st: 0.07272404567228515, dphi_k_sw: 0.09008766354814743, dphi_a_st: -0.07614725212194233, bias: -0.2398665106236763}
      inter_leg: {phi_t_st: 0.15080716096202543, phi_il: 0.0710866602130132, phi_k_st: 0.01942281919057655, phi_k_sw: -0.05519916049085154, phi_a_st: -0.004632910003826259, dphi_il: -0.2578841089029654, bias: 0.7119452746217662}
      stance_knee: {phi_k_st: -0.1343698706384896, dphi_k_st: 0.028633277480629046, bias: 0.11780968891264325}
      swing_knee: {phi_k_sw: 0.07526530309334034, dphi_k_sw: -0.054536276478396956, bias: -0.11073103736745975}
      stance_ankle: {phi_b: -0.02516396373285945, phi_k_st: -0.04708783581514649, phi_a_st: 0.16735372459474265, phi_a_sw: 0.13423359671036228, dphi_t_st: 0.06409257829442858, dphi_il: 0.06698992169526345, dphi_k_st: -0.1471172524511293, dphi_a_st: 0.013316142540501254, dphi_a_sw: 0.06841863644513697, bias: -0.415544733058597}
      swing_ankle: {phi_a_sw: -0.09949833533182922, dphi_a_sw: 0.04592104583683902, bias: -0.01677749144108518}
      hip_adduction: {phi_a_st: 0.023341078483050264, dphi_a_st: 0.04728819759936229, phi_roll: -0.025305305745719528, phi_yaw: -0.09085835857604797, phi_add: 0.10792833834539332, dphi_roll: 0.25727930447193575, dphi_yaw: 0.05607265426507872, dphi_add: 0.053789187867163496, bias: 0.18722503657741113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262687624919861, inter_leg: 1.1338759386990644, stance_knee: 0.9923898530862959, swing_knee: 1.0532208991911836, stance_ankle: 0.9983921875419874, swing_ankle: 0.9808536420085906, hip_adduction: 1.0131776215585684}
    pd_gains:
      upper_body: {kp: 36.818465128173614, kd: 1.0865413574225684}
      inter_leg: {kp: 28.088578639700245, kd: 0.27497451799650935}
      stance_knee: {kp: 39.6036723159192, kd: 1.2485693161786646}
      swing_knee: {kp: 2.6944478864011483, kd: 0.05168827628385005}
      stance_ankle: {kp: 34.43255187845691, kd: 0.4268602360108167}
      swing_ankle: {kp: 6.684833288027883, kd: 0.4536026283377985}
      hip_adduction: {kp: 15.580532970320043, kd: 1.11018181673978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10175136527738415, phi_a_st: 0.08282572001726861, dphi_b: -0.13431867571452596, dphi_k_st: 0.07992840327634376, dphi_k_sw: 0.10726556689120169, dphi_a_st: -0.11839514169641319, bias: -0.22898580152930004}
      inter_leg: {phi_t_st: 0.14040100911610157, phi_il: 0.06549701314838922, phi_k_st: 0.05512686178832025, phi_k_sw: -0.09118901308051494, phi_a_st: 0.024416006289713455, dphi_il: -0.241783474785988, bias: 0.7252815636347091}
      stance_knee: {phi_k_st: -0.12151668715807161, dphi_k_st: 0.037047835029013834, bias: 0.12472491844977593}
      swing_knee: {phi_k_sw: 0.07217316462005928, dphi_k_sw: 0.003791683913281532, bias: -0.08013507057971869}
      stance_ankle: {phi_b: -0.029636542265756377, phi_k_st: -0.056420610035132934, phi_a_st: 0.17046361822267847, phi_a_sw: 0.14275090000847562, dphi_t_st: 0.054518152293233556, dphi_il: 0.07560997740651833, dphi_k_st: -0.1389997003721708, dphi_a_st: 0.020793126753517546, dphi_a_sw: 0.032441779179725884, bias: -0.40375426857055685}
      swing_ankle: {phi_a_sw: -0.03647264336986326, dphi_a_sw: 0.06865758082475452, bias: -0.03225948994525403}
      hip_adduction: {phi_a_st: 0.01697066830275717, dphi_a_st: 0.08074067159438722, phi_roll: -0.01877152336874109, phi_yaw: -0.06297453948639198, phi_add: 0.09934545757879726, dphi_roll: 0.26565787482710795, dphi_yaw: 0.039595020620649894, dphi_add: 0.021049247758470228, bias: 0.15671507937863036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.986822337070427, inter_leg: 1.132580346899793, stance_knee: 0.9951487842758824, swing_knee: 1.0763497903051888, stance_ankle: 1.0280303415342744, swing_ankle: 0.9803026627154324, hip_adduction: 1.0296802103893954}
    pd_gains:
      upper_body: {kp: 36.83766647389811, kd: 1.084072100669017}
      inter_leg: {kp: 28.03415092119607, kd: 0.2638629842286014}
      stance_knee: {kp: 39.61599404980075, kd: 1.2839012230904547}
      swing_knee: {kp: 2.704293103317981, kd: 0.0443666212230202}
      stance_ankle: {kp: 34.444459207692475, kd: 0.4497293814469198}
      swing_ankle: {kp: 6.666927141130961, kd: 0.4182712382822968}
      hip_adduction: {kp: 15.61176344112545, kd: 1.0837988361420297}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13350719664378513, phi_a_st: 0.08194496521133973, dphi_b: -0.16610518107584585, dphi_k_st: 0.08515002395898275, dphi_k_sw: 0.09829329879804916, dphi_a_st: -0.06825648031927856, bias: -0.22994118745505676}
      inter_leg: {phi_t_st: 0.13867676219129652, phi_il: 0.06019786244715351, phi_k_st: 0.020528906491958175, phi_k_sw: -0.050334253281932806, phi_a_st: -0.008244584916862162, dphi_il: -0.2650353884985584, bias: 0.7110454249345115}
      stance_knee: {phi_k_st: -0.116794590574605, dphi_k_st: 0.02317647186406061, bias: 0.09888424712848946}
      swing_knee: {phi_k_sw: 0.05300595591696854, dphi_k_sw: -0.005507816433156688, bias: -0.10872464557269665}
      stance_ankle: {phi_b: -0.016266157758976947, phi_k_st: -0.05074563907546326, phi_a_st: 0.16407002340660054, phi_a_sw: 0.12311848506480927, dphi_t_st: 0.05432505254386625, dphi_il: 0.05338797842230724, dphi_k_st: -0.16631102198412445, dphi_a_st: 0.007482876608184432, dphi_a_sw: 0.02316006336320431, bias: -0.39921084643484106}
      swing_ankle: {phi_a_sw: -0.05632301996302308, dphi_a_sw: 0.0563869695994367, bias: -0.04637342178732396}
      hip_adduction: {phi_a_st: 0.04941431527198203, dphi_a_st: 0.057794636628653466, phi_roll: -0.002996567344280012, phi_yaw: -0.10968327048332448, phi_add: 0.08763973370567947, dphi_roll: 0.3038278759462102, dphi_yaw: 0.08053057957567623, dphi_add: 0.05649603549719567, bias: 0.17368605154085218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.948595166122453, inter_leg: 1.1449499561550711, stance_knee: 1.0034386899378813, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.102506186232712}
      inter_leg: {kp: 28.020161849996114, kd: 0.25214105955639565}
      stance_knee: {kp: 39.63967143401343, kd: 1.265184970845875}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.7058629762068165, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.577193503681219, kd: 1.0970343539519467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.05734018020686193, dphi_b: -0.11585754170661933, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.0866817961048585, bias: -0.2366514911788339}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.053043672713408645, phi_k_st: 0.03377995803108643, phi_k_sw: -0.0773882332724935, phi_a_st: 0.025550441964897818, dphi_il: -0.2502585490308702, bias: 0.7349890810335528}
      stance_knee: {phi_k_st: -0.10897461918287259, dphi_k_st: 0.0019579915301790704, bias: 0.12630430420462485}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.018731135258876774, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.06589641927419286, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.16010433130884122, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.043850211501241444, bias: -0.40282226777424956}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.050384563136699284, bias: -0.023459078258425765}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.06504661747842035, phi_roll: -0.013285805043406297, phi_yaw: -0.0721156482101881, phi_add: 0.04921152432930201, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.06265957676913222, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9475002518038175, inter_leg: 1.1503052468415058, stance_knee: 0.9788494046175662, swing_knee: 1.0519661719045885, stance_ankle: 0.9621380018532151, swing_ankle: 0.9977597282700768, hip_adduction: 0.9915539443031618}
    pd_gains:
      upper_body: {kp: 36.83618072125469, kd: 1.0476327714548783}
      inter_leg: {kp: 28.076180513298535, kd: 0.2706165473374514}
      stance_knee: {kp: 39.64794412800692, kd: 1.2680043080175647}
      swing_knee: {kp: 2.6849035473419507, kd: 0.10570966224016873}
      stance_ankle: {kp: 34.441091503243065, kd: 0.4629970347928969}
      swing_ankle: {kp: 6.685411384743682, kd: 0.4589048724398614}
      hip_adduction: {kp: 15.568295775321968, kd: 1.1048575548040798}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14359758854331534, phi_a_st: 0.08110892536214025, dphi_b: -0.1387928557090702, dphi_k_st: 0.08164971118322262, dphi_k_sw: 0.1077413074609972, dphi_a_st: -0.0880896960872607, bias: -0.21610710017720647}
      inter_leg: {phi_t_st: 0.15438136189319257, phi_il: 0.0629879664369754, phi_k_st: 0.0192290510623465, phi_k_sw: -0.07619314349925249, phi_a_st: 0.026496511339813813, dphi_il: -0.2530692783240378, bias: 0.7163015270410904}
      stance_knee: {phi_k_st: -0.1245057693769135, dphi_k_st: 0.08606102453186354, bias: 0.1268679029481517}
      swing_knee: {phi_k_sw: 0.07936550378833317, dphi_k_sw: -0.08315387983551623, bias: -0.08924035174096973}
      stance_ankle: {phi_b: -0.03610152743070831, phi_k_st: -0.056094426874545106, phi_a_st: 0.1641016275065818, phi_a_sw: 0.13692800404449182, dphi_t_st: 0.03276794785553427, dphi_il: 0.076545076236663, dphi_k_st: -0.1662681168303353, dphi_a_st: -0.0035500888830675066, dphi_a_sw: 0.04261635737329333, bias: -0.40798983922132676}
      swing_ankle: {phi_a_sw: -0.10381370733164845, dphi_a_sw: 0.0289168468615009, bias: -0.023433459166090534}
      hip_adduction: {phi_a_st: 0.07753833719964652, dphi_a_st: 0.11668163290231001, phi_roll: -0.03951985331488144, phi_yaw: -0.08333277700951895, phi_add: 0.09505014266353046, dphi_roll: 0.31018476661956085, dphi_yaw: 0.07744575568008982, dphi_add: 0.025008312075420012, bias: 0.17190495938309946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9298815696579801, inter_leg: 1.1494612610542523, stance_knee: 0.9787985988693116, swing_knee: 1.0458392665848153, stance_ankle: 0.9790866603178544, swing_ankle: 1.0035267828091587, hip_adduction: 1.0072926003950418}
    pd_gains:
      upper_body: {kp: 36.862074641330835, kd: 1.104034653523432}
      inter_leg: {kp: 28.071321160507292, kd: 0.2499008432499292}
      stance_knee: {kp: 39.62113750962852, kd: 1.2612255657110079}
      swing_knee: {kp: 2.713133526046601, kd: 0.06592724487019248}
      stance_ankle: {kp: 34.45806459995268, kd: 0.46496549780963375}
      swing_ankle: {kp: 6.670505412167415, kd: 0.45749683307390404}
      hip_adduction: {kp: 15.5833616078498, kd: 1.091211167119132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14514568554538887, phi_a_st: 0.08216792701645534, dphi_b: -0.15327005698425542, dphi_k_st: 0.054020364352768815, dphi_k_sw: 0.10354124721006884, dphi_a_st: -0.07920449401347557, bias: -0.23500191568226358}
      inter_leg: {phi_t_st: 0.1341642097161647, phi_il: 0.054391214798065246, phi_k_st: 0.02475496799668568, phi_k_sw: -0.061648599125062827, phi_a_st: -0.0023155666300737113, dphi_il: -0.22833998135161368, bias: 0.7263252434781383}
      stance_knee: {phi_k_st: -0.11468965811406422, dphi_k_st: 0.0056782805830958485, bias: 0.11796809943590164}
      swing_knee: {phi_k_sw: 0.09215089592437234, dphi_k_sw: -0.02887440308571402, bias: -0.092194991284245}
      stance_ankle: {phi_b: -0.03714846976129117, phi_k_st: -0.0514425769266571, phi_a_st: 0.15022363580564962, phi_a_sw: 0.12722999967157875, dphi_t_st: 0.025913186824406523, dphi_il: 0.06951173022723646, dphi_k_st: -0.15591948285705112, dphi_a_st: 0.02097975204483787, dphi_a_sw: 0.047500749942688436, bias: -0.4060668942830867}
      swing_ankle: {phi_a_sw: -0.07636769883391711, dphi_a_sw: 0.039307393347212706, bias: -0.018052280931439436}
      hip_adduction: {phi_a_st: 0.06618346125003012, dphi_a_st: 0.1196985272465209, phi_roll: -0.03634869250049364, phi_yaw: -0.08941338205743686, phi_add: 0.10881221666301931, dphi_roll: 0.29468866110972686, dphi_yaw: 0.044357707601588615, dphi_add: 0.014983520444300971, bias: 0.17298845980832622}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9864891237379103, inter_leg: 1.120889546135361, stance_knee: 1.0312298416141925, swing_knee: 1.0841086761581957, stance_ankle: 0.9632645433794681, swing_ankle: 0.9822780204674956, hip_adduction: 1.0046053617341784}
    pd_gains:
      upper_body: {kp: 36.841452801881765, kd: 1.0950705196000976}
      inter_leg: {kp: 28.038932230795393, kd: 0.268240126023248}
      stance_knee: {kp: 39.655496721495375, kd: 1.2685534593815744}
      swing_knee: {kp: 2.7013757165869516, kd: 0.08250606640380154}
      stance_ankle: {kp: 34.42998635529931, kd: 0.4326108035109722}
      swing_ankle: {kp: 6.669888927086298, kd: 0.422471087422741}
      hip_adduction: {kp: 15.575470050728532, kd: 1.0836661368513365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1392037917463228, phi_a_st: 0.08570228091047251, dphi_b: -0.14518072740943969, dphi_k_st: 0.08531591466787944, dphi_k_sw: 0.09924789437562215, dphi_a_st: -0.08787108200808644, bias: -0.23395222955858802}
      inter_leg: {phi_t_st: 0.14758062794854288, phi_il: 0.06365854288674264, phi_k_st: 0.020852417686122365, phi_k_sw: -0.0740551384007658, phi_a_st: -0.00034803137844207407, dphi_il: -0.24730466182193192, bias: 0.7235264933643093}
      stance_knee: {phi_k_st: -0.12189915634102609, dphi_k_st: 0.026161289627630632, bias: 0.1157731246947732}
      swing_knee: {phi_k_sw: 0.08311480540079272, dphi_k_sw: -0.018564873745677272, bias: -0.11145592346390878}
      stance_ankle: {phi_b: -0.003706251967266764, phi_k_st: -0.06748763337159695, phi_a_st: 0.17002380268890457, phi_a_sw: 0.1308208625418652, dphi_t_st: 0.04380899343353535, dphi_il: 0.0618654578529627, dphi_k_st: -0.16478627119489925, dphi_a_st: 0.017756975348057983, dphi_a_sw: 0.017299250559125425, bias: -0.40850323522505344}
      swing_ankle: {phi_a_sw: -0.060610881605237636, dphi_a_sw: 0.05418738592729928, bias: -0.03367306341443862}
      hip_adduction: {phi_a_st: 0.06921813037365904, dphi_a_st: 0.06536006097470715, phi_roll: -0.022735454102508025, phi_yaw: -0.10138010238829509, phi_add: 0.04692932210144182, dphi_roll: 0.29579172677830756, dphi_yaw: 0.05303707479095209, dphi_add: 0.0541249718135352, bias: 0.19268575123603404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.951637505864228, inter_leg: 1.1339752370661773, stance_knee: 1.0060109504853074, swing_knee: 1.0518388502185618, stance_ankle: 0.9646935095971118, swing_ankle: 0.9857286013688548, hip_adduction: 1.0191416235691309}
    pd_gains:
      upper_body: {kp: 36.8389452911563, kd: 1.107701373273071}
      inter_leg: {kp: 28.02333041444292, kd: 0.2525146301293766}
      stance_knee: {kp: 39.614964324633114, kd: 1.2809083497341747}
      swing_knee: {kp: 2.7095483219938195, kd: 0.056959954446251244}
      stance_ankle: {kp: 34.39177159504411, kd: 0.4439135088149514}
      swing_ankle: {kp: 6.680069902756163, kd: 0.41573849211020353}
      hip_adduction: {kp: 15.623007263669896, kd: 1.1023491669648091}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13722534428194538, phi_a_st: 0.05603178487616607, dphi_b: -0.15172383136201611, dphi_k_st: 0.08186498406286537, dphi_k_sw: 0.1069451440314946, dphi_a_st: -0.07988146417699277, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.1502417660363437, phi_il: 0.055043016070416784, phi_k_st: 0.03366176386192806, phi_k_sw: -0.07443126655740619, phi_a_st: 0.030857673440857162, dphi_il: -0.24406050686052175, bias: 0.7250230968125412}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.027222436970987637, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08934383351802494, dphi_k_sw: -0.021833286221117663, bias: -0.09364134224800572}
      stance_ankle: {phi_b: -0.017917121445739915, phi_k_st: -0.06454791947739952, phi_a_st: 0.1791801714000334, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03297734786313355, dphi_il: 0.07398081024013498, dphi_k_st: -0.1559661224255063, dphi_a_st: 0.011550048592285707, dphi_a_sw: 0.05137626868273211, bias: -0.39880447141549175}
      swing_ankle: {phi_a_sw: -0.05216076639603409, dphi_a_sw: 0.056545046831662095, bias: -0.03745037531181945}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.0004886448017381428, phi_yaw: -0.07098033463208524, phi_add: 0.054194085512163134, dphi_roll: 0.2802949140852294, dphi_yaw: 0.055876955115361844, dphi_add: 0.06550418032367872, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9649867662922851, inter_leg: 1.1547368373871096, stance_knee: 0.9849222233461826, swing_knee: 1.0455988036648274, stance_ankle: 0.9744717735204792, swing_ankle: 0.9737232967620458, hip_adduction: 1.0688292138814444}
    pd_gains:
      upper_body: {kp: 36.85412250825775, kd: 1.085003476831617}
      inter_leg: {kp: 28.098544738185506, kd: 0.29854060078261113}
      stance_knee: {kp: 39.63750568432684, kd: 1.2856307977313297}
      swing_knee: {kp: 2.682623156446122, kd: 0.08841479751192023}
      stance_ankle: {kp: 34.43630478639199, kd: 0.4272057061902455}
      swing_ankle: {kp: 6.7053568481859545, kd: 0.4182556941306997}
      hip_adduction: {kp: 15.568744838730032, kd: 1.1153794819147895}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1375574197757569, phi_a_st: 0.08455960416298598, dphi_b: -0.1481287555594545, dphi_k_st: 0.07653313595651551, dphi_k_sw: 0.0765684059888031, dphi_a_st: -0.07282299740120025, bias: -0.24079476636291944}
      inter_leg: {phi_t_st: 0.1484153546647797, phi_il: 0.08295954857813306, phi_k_st: 0.01157850502125457, phi_k_sw: -0.06632652730278493, phi_a_st: 0.0012503008279898511, dphi_il: -0.25056970558149455, bias: 0.7282532619397777}
      stance_knee: {phi_k_st: -0.12133346493833912, dphi_k_st: 0.031455208250961486, bias: 0.10217213573808646}
      swing_knee: {phi_k_sw: 0.08799283866953805, dphi_k_sw: -0.05147346623480075, bias: -0.09815281278659027}
      stance_ankle: {phi_b: -0.02411965141654183, phi_k_st: -0.05175799128420149, phi_a_st: 0.17506021003298963, phi_a_sw: 0.12120201348081203, dphi_t_st: 0.04100300097634485, dphi_il: 0.07504706330591952, dphi_k_st: -0.16100001208381526, dphi_a_st: -0.01187300185149659, dphi_a_sw: 0.029387086451612456, bias: -0.4168898740427656}
      swing_ankle: {phi_a_sw: -0.049952906315208344, dphi_a_sw: 0.059749755033938104, bias: -0.024741922445107256}
      hip_adduction: {phi_a_st: 0.08045609094252827, dphi_a_st: 0.04237264773881432, phi_roll: -0.020534589777711127, phi_yaw: -0.10067414000515049, phi_add: 0.07874230345094377, dphi_roll: 0.3048756527008049, dphi_yaw: 0.04205779477668356, dphi_add: 0.04165169132178785, bias: 0.16322528287837218}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442823721351215, inter_leg: 1.1452783023726734, stance_knee: 1.0202561200469418, swing_knee: 1.0625850192342707, stance_ankle: 0.9671979083359833, swing_ankle: 0.9710794308373191, hip_adduction: 1.0683970871688402}
    pd_gains:
      upper_body: {kp: 36.85689910188135, kd: 1.073154559466189}
      inter_leg: {kp: 28.102334227243773, kd: 0.2598308054873341}
      stance_knee: {kp: 39.646139433645466, kd: 1.2722769005596866}
      swing_knee: {kp: 2.684537995488701, kd: 0.09607387389226078}
      stance_ankle: {kp: 34.43876412446676, kd: 0.460993600317831}
      swing_ankle: {kp: 6.678395420114932, kd: 0.4455434963005265}
      hip_adduction: {kp: 15.585828030041586, kd: 1.0923636028743138}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.152725268048176, phi_a_st: 0.08660300047742085, dphi_b: -0.13503666007551304, dphi_k_st: 0.05893830039944594, dphi_k_sw: 0.09880856098850578, dphi_a_st: -0.12614044637544605, bias: -0.2214977231966345}
      inter_leg: {phi_t_st: 0.14832384108061852, phi_il: 0.054668977645072864, phi_k_st: 0.02673815908472324, phi_k_sw: -0.06899698019989108, phi_a_st: 0.003032905755848554, dphi_il: -0.2489214268124876, bias: 0.7235024893210985}
      stance_knee: {phi_k_st: -0.11802150221891027, dphi_k_st: 0.02431833360313355, bias: 0.1035169373725173}
      swing_knee: {phi_k_sw: 0.09328910645157415, dphi_k_sw: -0.08314043483395342, bias: -0.09196041787787547}
      stance_ankle: {phi_b: -0.032264098314477, phi_k_st: -0.063024717517099, phi_a_st: 0.1954105469570285, phi_a_sw: 0.11191097306435326, dphi_t_st: 0.05341106373850767, dphi_il: 0.06880799403315382, dphi_k_st: -0.1500157317177083, dphi_a_st: -0.019060734032076337, dphi_a_sw: 0.03444794507218023, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.04738911873786819, dphi_a_sw: 0.04498299906926414, bias: -0.022006006239159676}
      hip_adduction: {phi_a_st: 0.028069573291239016, dphi_a_st: 0.04818630022983314, phi_roll: -0.02866672503536615, phi_yaw: -0.07246663315599787, phi_add: 0.10937005260600606, dphi_roll: 0.25984689541691136, dphi_yaw: 0.06033160720393287, dphi_add: 0.06684901516432568, bias: 0.16623428595750253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728931718810316, inter_leg: 1.1460287835279366, stance_knee: 0.9778204603330387, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9974606485725324, hip_adduction: 1.0039749634821635}
    pd_gains:
      upper_body: {kp: 36.83217375071472, kd: 1.0839166975033754}
      inter_leg: {kp: 28.072288403845658, kd: 0.254481135467318}
      stance_knee: {kp: 39.61409717910257, kd: 1.2827997910436382}
      swing_knee: {kp: 2.71873692454182, kd: 0.05359468200408613}
      stance_ankle: {kp: 34.44417081700645, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.684312260674969, kd: 0.45240233573241934}
      hip_adduction: {kp: 15.620107310016499, kd: 1.0988042342510274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14002599963119136, phi_a_st: 0.07939702026265769, dphi_b: -0.14288454983922563, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.08769002012488346, bias: -0.2366514911788339}
      inter_leg: {phi_t_st: 0.15413672178671625, phi_il: 0.053043672713408645, phi_k_st: 0.03313747024817675, phi_k_sw: -0.06866338669880398, phi_a_st: -0.0006484391219234572, dphi_il: -0.24937641675278774, bias: 0.7186721199090125}
      stance_knee: {phi_k_st: -0.11434397954895992, dphi_k_st: 0.0251294683312535, bias: 0.11952151536862947}
      swing_knee: {phi_k_sw: 0.12489568529074901, dphi_k_sw: -0.018731135258876774, bias: -0.0826274771154783}
      stance_ankle: {phi_b: -0.01431044341880992, phi_k_st: -0.06916277569881707, phi_a_st: 0.17358487098020806, phi_a_sw: 0.11706212668764968, dphi_t_st: 0.038183682985890886, dphi_il: 0.07334793206404713, dphi_k_st: -0.16648517343068847, dphi_a_st: 0.008384126261725657, dphi_a_sw: 0.043850211501241444, bias: -0.40282226777424956}
      swing_ankle: {phi_a_sw: -0.10523694802522489, dphi_a_sw: 0.050384563136699284, bias: -0.01827478529170167}
      hip_adduction: {phi_a_st: 0.053540515745488085, dphi_a_st: 0.06504661747842035, phi_roll: -0.030847387549782848, phi_yaw: -0.0721156482101881, phi_add: 0.04921152432930201, dphi_roll: 0.3040573131187461, dphi_yaw: 0.07463483345117297, dphi_add: 0.015545298291058652, bias: 0.16555481981311543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9470712846111813, inter_leg: 1.1225411522308306, stance_knee: 1.0038452466133831, swing_knee: 1.0324561751257393, stance_ankle: 0.970351725482677, swing_ankle: 0.985412574245882, hip_adduction: 1.0162476839735581}
    pd_gains:
      upper_body: {kp: 36.84926850465763, kd: 1.089373969264968}
      inter_leg: {kp: 28.009249471094357, kd: 0.25310473035185904}
      stance_knee: {kp: 39.631627837437016, kd: 1.2651391422275924}
      swing_knee: {kp: 2.714679151844756, kd: 0.08521859722557766}
      stance_ankle: {kp: 34.396495305308015, kd: 0.4405607012991759}
      swing_ankle: {kp: 6.676416071283952, kd: 0.4059130089706073}
      hip_adduction: {kp: 15.58154883339277, kd: 1.0823245548462952}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1420823619575898, phi_a_st: 0.06042014273738809, dphi_b: -0.13482237281242365, dphi_k_st: 0.10127696105097146, dphi_k_sw: 0.10724242953619312, dphi_a_st: -0.07064261778989668, bias: -0.24388596176514496}
      inter_leg: {phi_t_st: 0.1591885558662928, phi_il: 0.053380931335721526, phi_k_st: 0.03692236078828837, phi_k_sw: -0.07549385001348048, phi_a_st: 0.034494215759220015, dphi_il: -0.25235370009413954, bias: 0.7241069722508178}
      stance_knee: {phi_k_st: -0.12049953861579152, dphi_k_st: 0.0278766842835118, bias: 0.13070909140815734}
      swing_knee: {phi_k_sw: 0.0771169332990583, dphi_k_sw: -0.054793330608652664, bias: -0.12570458569665882}
      stance_ankle: {phi_b: -0.016121335608331247, phi_k_st: -0.06144411448526367, phi_a_st: 0.16230104405482118, phi_a_sw: 0.1294664662517491, dphi_t_st: 0.04654471698753454, dphi_il: 0.06531365120224833, dphi_k_st: -0.16416008957195033, dphi_a_st: 0.019213679721708767, dphi_a_sw: 0.03545652055425652, bias: -0.4213751908817341}
      swing_ankle: {phi_a_sw: -0.0940684366075031, dphi_a_sw: 0.05427545139868205, bias: -0.02731213904271997}
      hip_adduction: {phi_a_st: 0.07514282407235581, dphi_a_st: 0.06638232621280149, phi_roll: -0.018323158746482604, phi_yaw: -0.0967689962627348, phi_add: 0.04689255782269731, dphi_roll: 0.29099619317703374, dphi_yaw: 0.0409568256292504, dphi_add: 0.06598201858491966, bias: 0.1569934280800339}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92522452656014, inter_leg: 1.1447902858769319, stance_knee: 0.9838415937240295, swing_knee: 1.053957350688884, stance_ankle: 0.9999413998104161, swing_ankle: 0.9920006359731005, hip_adduction: 1.067187615820376}
    pd_gains:
      upper_body: {kp: 36.85103126099708, kd: 1.088422614724846}
      inter_leg: {kp: 28.088566253960167, kd: 0.25325824428030497}
      stance_knee: {kp: 39.63750371698321, kd: 1.2632227594590153}
      swing_knee: {kp: 2.705541943341502, kd: 0.05797450329356838}
      stance_ankle: {kp: 34.41725680200216, kd: 0.4637449627267789}
      swing_ankle: {kp: 6.681630047632579, kd: 0.4228498966614017}
      hip_adduction: {kp: 15.583654589060012, kd: 1.1047241498327725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13148305556635947, phi_a_st: 0.076342928934657, dphi_b: -0.14604260178039818, dphi_k_st: 0.08598741285051516, dphi_k_sw: 0.08942579872754236, dphi_a_st: -0.07296059056635541, bias: -0.22357044438695056}
      inter_leg: {phi_t_st: 0.12613266154103192, phi_il: 0.08958868810931528, phi_k_st: 0.039496849985782206, phi_k_sw: -0.06852543004442721, phi_a_st: -0.00780642896534912, dphi_il: -0.23814576807632398, bias: 0.7229386885889528}
      stance_knee: {phi_k_st: -0.1251693686895855, dphi_k_st: 0.06185410999047413, bias: 0.119007919898933}
      swing_knee: {phi_k_sw: 0.0943993404941416, dphi_k_sw: -0.014648485004089487, bias: -0.10447096729368881}
      stance_ankle: {phi_b: -0.03519306941396522, phi_k_st: -0.05068144723619153, phi_a_st: 0.16768002454086958, phi_a_sw: 0.14191073745465566, dphi_t_st: 0.04538922767303868, dphi_il: 0.05855181428556535, dphi_k_st: -0.16257693615289098, dphi_a_st: 0.023542956498314928, dphi_a_sw: 0.03463867660230678, bias: -0.40120582175003633}
      swing_ankle: {phi_a_sw: -0.1050928299820635, dphi_a_sw: 0.06472885309888578, bias: -0.05475298008037304}
      hip_adduction: {phi_a_st: 0.025386313914512775, dphi_a_st: 0.06549635291807897, phi_roll: -0.03739946134360066, phi_yaw: -0.08535796156515958, phi_add: 0.03614403911427776, dphi_roll: 0.3023478717496737, dphi_yaw: 0.05830935008482956, dphi_add: 0.06554939115009353, bias: 0.17444717074684593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9220821491408587, inter_leg: 1.1189977160832403, stance_knee: 0.9972914735156495, swing_knee: 1.0500953471220058, stance_ankle: 0.9692584453528045, swing_ankle: 0.9740946869423233, hip_adduction: 1.060816797015924}
    pd_gains:
      upper_body: {kp: 36.8459616947516, kd: 1.0827881771456807}
      inter_leg: {kp: 28.08873376572459, kd: 0.2655414876618201}
      stance_knee: {kp: 39.64559856383228, kd: 1.2769622017781017}
      swing_knee: {kp: 2.6854396331296413, kd: 0.09079255619107228}
      stance_ankle: {kp: 34.38840541694358, kd: 0.46233093574732076}
      swing_ankle: {kp: 6.701419658672332, kd: 0.44528495653255984}
      hip_adduction: {kp: 15.558554145181043, kd: 1.092451469276795}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14903827201053382, phi_a_st: 0.07956016183806083, dphi_b: -0.1527423454262089, dphi_k_st: 0.09744752628744434, dphi_k_sw: 0.0923478597990349, dphi_a_st: -0.12783645188414733, bias: -0.22085082968726807}
      inter_leg: {phi_t_st: 0.15494882833804283, phi_il: 0.04603548169634888, phi_k_st: 0.028263090520074186, phi_k_sw: -0.06066098290823295, phi_a_st: 0.022083715113547432, dphi_il: -0.25147083187231506, bias: 0.7522949016594883}
      stance_knee: {phi_k_st: -0.1254934307076713, dphi_k_st: 0.05491172544959987, bias: 0.11037936236170498}
      swing_knee: {phi_k_sw: 0.07502151046468251, dphi_k_sw: -0.028735589903215814, bias: -0.08969049834011417}
      stance_ankle: {phi_b: -0.03765489183356699, phi_k_st: -0.04463774855179785, phi_a_st: 0.14754049111483716, phi_a_sw: 0.14127003635512514, dphi_t_st: 0.03499355403296621, dphi_il: 0.06809983495733378, dphi_k_st: -0.18387057121654127, dphi_a_st: -0.016971511381382393, dphi_a_sw: 0.031630331035727696, bias: -0.41418603507800084}
      swing_ankle: {phi_a_sw: -0.045007876825905194, dphi_a_sw: 0.045673364670230795, bias: -0.05435478083855634}
      hip_adduction: {phi_a_st: 0.03159544239342842, dphi_a_st: 0.04776526692049901, phi_roll: -0.038634583665581076, phi_yaw: -0.09313957148377387, phi_add: 0.09511499768187968, dphi_roll: 0.3122651456767719, dphi_yaw: 0.07782507945704367, dphi_add: 0.03413011334583862, bias: 0.1888087942347359}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9169503429573583, inter_leg: 1.1302636073551284, stance_knee: 0.9827519582555757, swing_knee: 1.0724844648946994, stance_ankle: 0.985883978011237, swing_ankle: 0.954570680912488, hip_adduction: 1.0014664208267514}
    pd_gains:
      upper_body: {kp: 36.83071587377148, kd: 1.0695895885793043}
      inter_leg: {kp: 28.081961667406272, kd: 0.277100449164188}
      stance_knee: {kp: 39.61194478101911, kd: 1.2681562138062734}
      swing_knee: {kp: 2.7069241927444327, kd: 0.07074528759277898}
      stance_ankle: {kp: 34.41961011382331, kd: 0.4402522371189639}
      swing_ankle: {kp: 6.663784653810509, kd: 0.4593912839094515}
      hip_adduction: {kp: 15.562461381658476, kd: 1.116875344607324}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09915325907492076, phi_a_st: 0.10661595283122471, dphi_b: -0.10182482415688136, dphi_k_st: 0.06908647706370141, dphi_k_sw: 0.11364235108401648, dphi_a_st: -0.0671610014307917, bias: -0.24485708740384324}
      inter_leg: {phi_t_st: 0.17894997446326735, phi_il: 0.09442500493523515, phi_k_st: 0.0166163701207235, phi_k_sw: -0.053847747635819086, phi_a_st: 0.013642441434708441, dphi_il: -0.24453072032575, bias: 0.7156288223618764}
      stance_knee: {phi_k_st: -0.1328645144726828, dphi_k_st: 0.06781882815549059, bias: 0.10959834908783796}
      swing_knee: {phi_k_sw: 0.07114634988090818, dphi_k_sw: -0.0676022875191445, bias: -0.08932164803464253}
      stance_ankle: {phi_b: -0.045030747188177046, phi_k_st: -0.06313250361988101, phi_a_st: 0.1728438837284882, phi_a_sw: 0.1359736791432401, dphi_t_st: 0.027206189519608792, dphi_il: 0.04873253494504444, dphi_k_st: -0.16518619208261284, dphi_a_st: 0.009206941607656036, dphi_a_sw: 0.042534130483678025, bias: -0.39588135059198276}
      swing_ankle: {phi_a_sw: -0.05168236476708728, dphi_a_sw: 0.03043501695458288, bias: -0.019761164134379797}
      hip_adduction: {phi_a_st: 0.08033433133786698, dphi_a_st: 0.0682680200050829, phi_roll: -0.044225044663000056, phi_yaw: -0.071685226538989, phi_add: 0.037155486109163784, dphi_roll: 0.2671560706514745, dphi_yaw: 0.06626681992468271, dphi_add: 0.032689667285489124, bias: 0.1833764036610955}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9101688363620278, inter_leg: 1.1407433759911367, stance_knee: 0.9994872852078063, swing_knee: 1.0483821926676453, stance_ankle: 1.006341221144422, swing_ankle: 0.9594393417052891, hip_adduction: 1.0246105567315196}
    pd_gains:
      upper_body: {kp: 36.83353166449228, kd: 1.098760813764183}
      inter_leg: {kp: 28.071937525142715, kd: 0.2611940611441298}
      stance_knee: {kp: 39.60513366916388, kd: 1.2663531357179203}
      swing_knee: {kp: 2.6902735168830376, kd: 0.08948650741879434}
      stance_ankle: {kp: 34.44610717028331, kd: 0.4483487473960896}
      swing_ankle: {kp: 6.682009717153219, kd: 0.42647662469654335}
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
      upper_body: {phi_b: 0.13329962247949995, phi_a_st: 0.10521513660201595, dphi_b: -0.1175858136356286, dphi_k_st: 0.052584979842811456, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.06491200746581573, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.1827485141463448, phi_il: 0.065186018607878, phi_k_st: 0.023605293846186568, phi_k_sw: -0.05233970631500616, phi_a_st: 0.006222961109273496, dphi_il: -0.23560135649066735, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.1347869072827305, dphi_k_st: 0.0714172486278313, bias: 0.11064584448890975}
      swing_knee: {phi_k_sw: 0.09185314482503937, dphi_k_sw: -0.0673713608498844, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.009711106978950036, phi_k_st: -0.05198658236922312, phi_a_st: 0.169485183940158, phi_a_sw: 0.14572976733378215, dphi_t_st: 0.029306582001689074, dphi_il: 0.08081812507554656, dphi_k_st: -0.16230871620558804, dphi_a_st: 0.0008854414935796327, dphi_a_sw: 0.05712920971128399, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.022406530443152523, bias: -0.021682977453523898}
      hip_adduction: {phi_a_st: 0.07277812498304803, dphi_a_st: 0.05563779738803513, phi_roll: -0.03419901056552114, phi_yaw: -0.0771370113799548, phi_add: 0.10520195254551573, dphi_roll: 0.3040923583990957, dphi_yaw: 0.0655727714108732, dphi_add: 0.043530080605622724, bias: 0.15170346905795057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639739046313927, inter_leg: 1.1205894287695963, stance_knee: 0.9994925951049464, swing_knee: 1.0495265372200653, stance_ankle: 1.0203611229139304, swing_ankle: 0.9768228680218688, hip_adduction: 1.0675937590520836}
    pd_gains:
      upper_body: {kp: 36.84737464309563, kd: 1.0844981790138537}
      inter_leg: {kp: 28.08154695511917, kd: 0.2657749622568507}
      stance_knee: {kp: 39.61516724704947, kd: 1.2424129663023997}
      swing_knee: {kp: 2.6973250180554342, kd: 0.07136406403157382}
      stance_ankle: {kp: 34.42687825637777, kd: 0.46257554221985187}
      swing_ankle: {kp: 6.681666405063526, kd: 0.4300153775312606}
      hip_adduction: {kp: 15.6155141529368, kd: 1.0894229124674182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15306735777166747, phi_a_st: 0.08806626116271582, dphi_b: -0.14992075526650184, dphi_k_st: 0.08668139033434748, dphi_k_sw: 0.10259323951105592, dphi_a_st: -0.09457152571136714, bias: -0.22524444380876313}
      inter_leg: {phi_t_st: 0.15377193883756496, phi_il: 0.05210081297501714, phi_k_st: 0.013481993712747824, phi_k_sw: -0.05805259351982549, phi_a_st: -0.002472322003002408, dphi_il: -0.2450559364122882, bias: 0.7211971702169412}
      stance_knee: {phi_k_st: -0.11803075588446256, dphi_k_st: 0.047326669534558934, bias: 0.1133990267108674}
      swing_knee: {phi_k_sw: 0.09084933608460077, dphi_k_sw: -0.019966953578417216, bias: -0.0934998861481344}
      stance_ankle: {phi_b: -0.04989701745331792, phi_k_st: -0.04814596152341933, phi_a_st: 0.17135282871781463, phi_a_sw: 0.12750163288373847, dphi_t_st: 0.044786435289760756, dphi_il: 0.06304546835820019, dphi_k_st: -0.143321048750848, dphi_a_st: 0.0033210861677300894, dphi_a_sw: 0.03260428685366852, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.070875966534746, dphi_a_sw: 0.05430988020288777, bias: -0.055422533483690424}
      hip_adduction: {phi_a_st: 0.06825013922042122, dphi_a_st: 0.05528522214170061, phi_roll: -0.007553170617765939, phi_yaw: -0.09025132486824886, phi_add: 0.04904741453326062, dphi_roll: 0.2620158382383114, dphi_yaw: 0.062435112169442905, dphi_add: 0.03330974403811557, bias: 0.18758362896650152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9652105088273604, inter_leg: 1.1493504928803076, stance_knee: 0.9902926914448911, swing_knee: 1.093046149099642, stance_ankle: 1.0028204165477388, swing_ankle: 0.9933517387343646, hip_adduction: 1.0071531923294237}
    pd_gains:
      upper_body: {kp: 36.83549099611778, kd: 1.074089093172278}
      inter_leg: {kp: 28.04631894275931, kd: 0.27581387835141763}
      stance_knee: {kp: 39.65707224758539, kd: 1.2653636951556693}
      swing_knee: {kp: 2.695261934684204, kd: 0.09608523991136114}
      stance_ankle: {kp: 34.444743766300675, kd: 0.46431559589478905}
      swing_ankle: {kp: 6.673244238786117, kd: 0.4563682024133361}
      hip_adduction: {kp: 15.569224133019752, kd: 1.1113864046723916}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14665125895986578, phi_a_st: 0.08266329594911828, dphi_b: -0.15121438784752006, dphi_k_st: 0.08731648716345813, dphi_k_sw: 0.10421520540924845, dphi_a_st: -0.08893039017585354, bias: -0.22223148667883352}
      inter_leg: {phi_t_st: 0.1461358876190919, phi_il: 0.05975156865028866, phi_k_st: 0.017160893520762464, phi_k_sw: -0.0728334317070307, phi_a_st: -0.0018321769563905482, dphi_il: -0.2512104741286815, bias: 0.7072932441131519}
      stance_knee: {phi_k_st: -0.11304785513070094, dphi_k_st: 0.08240248207507066, bias: 0.11401494601152967}
      swing_knee: {phi_k_sw: 0.0538272857389317, dphi_k_sw: -0.08067101686016666, bias: -0.08275090020139998}
      stance_ankle: {phi_b: 0.003244540223837194, phi_k_st: -0.06280161995912939, phi_a_st: 0.17525848289983786, phi_a_sw: 0.14298761893960246, dphi_t_st: 0.05435796508920635, dphi_il: 0.0668861621374173, dphi_k_st: -0.16056024237902217, dphi_a_st: -0.00402619803604903, dphi_a_sw: 0.04553884707658013, bias: -0.41325946534874414}
      swing_ankle: {phi_a_sw: -0.05420434400899267, dphi_a_sw: 0.03490143071186848, bias: -0.02012210315181358}
      hip_adduction: {phi_a_st: 0.07084889823873616, dphi_a_st: 0.05981935334212629, phi_roll: -0.0276709640964535, phi_yaw: -0.07615929916728331, phi_add: 0.08995756858786211, dphi_roll: 0.30441815968805513, dphi_yaw: 0.07265349200629002, dphi_add: 0.06225048896910513, bias: 0.19761323622605623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619589269147973, inter_leg: 1.1452783023726734, stance_knee: 0.9905121807189179, swing_knee: 1.0532208991911836, stance_ankle: 0.9983921875419874, swing_ankle: 0.9959884673010136, hip_adduction: 0.9907309193256679}
    pd_gains:
      upper_body: {kp: 36.85689910188135, kd: 1.073154559466189}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.61997583164205, kd: 1.2612358924219318}
      swing_knee: {kp: 2.684537995488701, kd: 0.07934440655613557}
      stance_ankle: {kp: 34.43255187845691, kd: 0.4226159140013736}
      swing_ankle: {kp: 6.684833288027883, kd: 0.4536026283377985}
      hip_adduction: {kp: 15.57237140844935, kd: 1.056324617978364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1337109064154867, phi_a_st: 0.09016149297574438, dphi_b: -0.1469115284340876, dphi_k_st: 0.07244976951646392, dphi_k_sw: 0.09880856098850578, dphi_a_st: -0.11839514169641319, bias: -0.2214977231966345}
      inter_leg: {phi_t_st: 0.15845729094500793, phi_il: 0.057874995708287864, phi_k_st: 0.012667535190391044, phi_k_sw: -0.06342730460540043, phi_a_st: 0.015212087697618079, dphi_il: -0.241783474785988, bias: 0.7451529398620051}
      stance_knee: {phi_k_st: -0.1323131470376879, dphi_k_st: 0.041408948597733676, bias: 0.12472491844977593}
      swing_knee: {phi_k_sw: 0.07354926567671334, dphi_k_sw: -0.07057506352893513, bias: -0.10470631700949516}
      stance_ankle: {phi_b: -0.038118398263613365, phi_k_st: -0.063024717517099, phi_a_st: 0.17046361822267847, phi_a_sw: 0.1384449253572061, dphi_t_st: 0.054518152293233556, dphi_il: 0.07560997740651833, dphi_k_st: -0.1500157317177083, dphi_a_st: -0.001263091453106427, dphi_a_sw: 0.03444794507218023, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.04498299906926414, bias: -0.022006006239159676}
      hip_adduction: {phi_a_st: 0.01697066830275717, dphi_a_st: 0.080501192465567, phi_roll: -0.02866672503536615, phi_yaw: -0.09377490844447514, phi_add: 0.10937005260600606, dphi_roll: 0.25984689541691136, dphi_yaw: 0.05887643961333988, dphi_add: 0.06684901516432568, bias: 0.15671507937863036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9521088351379281, inter_leg: 1.1424328358710072, stance_knee: 0.9851983322203931, swing_knee: 1.0313583997131825, stance_ankle: 1.0280697892952557, swing_ankle: 0.9844232975984227, hip_adduction: 1.0117355871876477}
    pd_gains:
      upper_body: {kp: 36.847609627105065, kd: 1.0895908282912665}
      inter_leg: {kp: 28.088303061045238, kd: 0.25642723855194294}
      stance_knee: {kp: 39.635891489149586, kd: 1.2446741730712945}
      swing_knee: {kp: 2.6950328720675567, kd: 0.05296590192283776}
      stance_ankle: {kp: 34.43897717876417, kd: 0.43393897449974617}
      swing_ankle: {kp: 6.674708344833712, kd: 0.41663579154652186}
      hip_adduction: {kp: 15.565504974623938, kd: 1.1112746407665315}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12334252193166126, phi_a_st: 0.07993248307236238, dphi_b: -0.1351908991978578, dphi_k_st: 0.07357110027872944, dphi_k_sw: 0.08498943548663045, dphi_a_st: -0.07654633866869752, bias: -0.23306564200318092}
      inter_leg: {phi_t_st: 0.12295680226045966, phi_il: 0.08231318940426685, phi_k_st: 0.058156203578227365, phi_k_sw: -0.07029291724617129, phi_a_st: 0.019401063613250124, dphi_il: -0.22211516414042193, bias: 0.7128525658274152}
      stance_knee: {phi_k_st: -0.11423135141627812, dphi_k_st: 0.05260496432498793, bias: 0.11283208376512371}
      swing_knee: {phi_k_sw: 0.08758735516499967, dphi_k_sw: 0.0028335030650854074, bias: -0.11012029239006028}
      stance_ankle: {phi_b: -0.012274163494189437, phi_k_st: -0.06276629375619437, phi_a_st: 0.16845454067618887, phi_a_sw: 0.12293152741605848, dphi_t_st: 0.038546407415602786, dphi_il: 0.06130472246672998, dphi_k_st: -0.16772787767424346, dphi_a_st: 0.02736204069939034, dphi_a_sw: 0.03516709155502026, bias: -0.40437657666325477}
      swing_ankle: {phi_a_sw: -0.0389210740868413, dphi_a_sw: 0.07295102917351559, bias: -0.003405119115045211}
      hip_adduction: {phi_a_st: 0.02861967438342654, dphi_a_st: 0.05308491832790239, phi_roll: -0.036657115589111035, phi_yaw: -0.07634794651489205, phi_add: 0.05035222576430193, dphi_roll: 0.26170736300998054, dphi_yaw: 0.08122495948095594, dphi_add: 0.037982791395990916, bias: 0.17807020419306915}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9595567659683052, inter_leg: 1.1144819567290913, stance_knee: 0.9745193508835883, swing_knee: 1.0362979207067229, stance_ankle: 0.9914534525766477, swing_ankle: 0.9884633424536795, hip_adduction: 1.012557836164278}
    pd_gains:
      upper_body: {kp: 36.85523823205187, kd: 1.0950824262419359}
      inter_leg: {kp: 28.092269992023304, kd: 0.25876162082342397}
      stance_knee: {kp: 39.63424901217446, kd: 1.2907172997061434}
      swing_knee: {kp: 2.6916744418514056, kd: 0.08619505152593766}
      stance_ankle: {kp: 34.424109053177766, kd: 0.4373920823122089}
      swing_ankle: {kp: 6.70211434342456, kd: 0.432992708247811}
      hip_adduction: {kp: 15.588065004028081, kd: 1.096691569744187}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13188246717637264, phi_a_st: 0.06429628986731799, dphi_b: -0.13473088294594548, dphi_k_st: 0.06255191002986239, dphi_k_sw: 0.10708724793211248, dphi_a_st: -0.0806548306750685, bias: -0.2229298588552802}
      inter_leg: {phi_t_st: 0.14707022947402884, phi_il: 0.06330302842554696, phi_k_st: 0.028060260017326588, phi_k_sw: -0.05891674494328958, phi_a_st: 0.022441184031713517, dphi_il: -0.24702571771887277, bias: 0.7309466859872993}
      stance_knee: {phi_k_st: -0.1300196635908737, dphi_k_st: 0.06504814405349944, bias: 0.10635604721575287}
      swing_knee: {phi_k_sw: 0.08598089319716502, dphi_k_sw: -0.05746227959148327, bias: -0.08542500301149003}
      stance_ankle: {phi_b: 0.001722488852743168, phi_k_st: -0.04903721931533326, phi_a_st: 0.14954484232763687, phi_a_sw: 0.1372435138015726, dphi_t_st: 0.058269642116699466, dphi_il: 0.0841132167713405, dphi_k_st: -0.1651129405431015, dphi_a_st: 0.025760206894816513, dphi_a_sw: 0.043826310564993594, bias: -0.42253328664919165}
      swing_ankle: {phi_a_sw: -0.09613010747063853, dphi_a_sw: 0.05162001621538111, bias: -0.012228086919931002}
      hip_adduction: {phi_a_st: 0.05977783854254864, dphi_a_st: 0.051014809232702865, phi_roll: -0.018675711406907557, phi_yaw: -0.10146770879793286, phi_add: 0.0972199320258918, dphi_roll: 0.3058273520267654, dphi_yaw: 0.049376433079978584, dphi_add: 0.05808708623341453, bias: 0.15722314747003444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9601677796454573, inter_leg: 1.1459650488456505, stance_knee: 1.000215666495225, swing_knee: 1.0520484860509745, stance_ankle: 0.9736273178453133, swing_ankle: 0.9777208465858432, hip_adduction: 1.0103699114010807}
    pd_gains:
      upper_body: {kp: 36.852151979558904, kd: 1.0449250810015964}
      inter_leg: {kp: 28.092372610246187, kd: 0.27023018750194117}
      stance_knee: {kp: 39.635439622001144, kd: 1.2587995784641655}
      swing_knee: {kp: 2.703075733378321, kd: 0.09138043000789688}
      stance_ankle: {kp: 34.43421892728155, kd: 0.48175048038738866}
      swing_ankle: {kp: 6.66948350260653, kd: 0.4453283073699881}
      hip_adduction: {kp: 15.586266099634754, kd: 1.087999691209963}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15311904471613233, phi_a_st: 0.09305586167044931, dphi_b: -0.14896932514704395, dphi_k_st: 0.07230267555879924, dphi_k_sw: 0.11042330640212823, dphi_a_st: -0.07262400151210772, bias: -0.22489395871889345}
      inter_leg: {phi_t_st: 0.16246072211900514, phi_il: 0.0693913677701291, phi_k_st: 0.04283731869279248, phi_k_sw: -0.07142275227618866, phi_a_st: 0.03534547184737808, dphi_il: -0.24897720100359036, bias: 0.7125186049103704}
      stance_knee: {phi_k_st: -0.12076714312690268, dphi_k_st: 0.04433760878882491, bias: 0.13792983187620136}
      swing_knee: {phi_k_sw: 0.11794084413355578, dphi_k_sw: -0.09206621020747194, bias: -0.11564526823217068}
      stance_ankle: {phi_b: -0.04651469420737362, phi_k_st: -0.07044559021993223, phi_a_st: 0.16828103283953227, phi_a_sw: 0.12227588110965976, dphi_t_st: 0.02349551727928123, dphi_il: 0.06355785948331141, dphi_k_st: -0.16251484255029644, dphi_a_st: -0.002137952300108209, dphi_a_sw: 0.052066039554455025, bias: -0.41987756727299813}
      swing_ankle: {phi_a_sw: -0.030421762151476787, dphi_a_sw: 0.049176602929787434, bias: 0.0032836594220909034}
      hip_adduction: {phi_a_st: 0.07303399611738015, dphi_a_st: 0.026227961033934016, phi_roll: 0.008172156386820999, phi_yaw: -0.09106212372795704, phi_add: 0.1068608396214438, dphi_roll: 0.2971444556128256, dphi_yaw: 0.06427837821849985, dphi_add: 0.03828753256023626, bias: 0.1922006856570463}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340514667695332, inter_leg: 1.1420124340538178, stance_knee: 1.0049233282576635, swing_knee: 1.0603214582274116, stance_ankle: 1.0040535769540877, swing_ankle: 0.9484007812219385, hip_adduction: 1.0167721880564695}
    pd_gains:
      upper_body: {kp: 36.827053030976856, kd: 1.075266273656988}
      inter_leg: {kp: 28.066660258549543, kd: 0.2536650956736032}
      stance_knee: {kp: 39.607676182471046, kd: 1.2742158533603654}
      swing_knee: {kp: 2.6875722250919756, kd: 0.09025459045089324}
      stance_ankle: {kp: 34.424219824149226, kd: 0.4483775180494868}
      swing_ankle: {kp: 6.681640239893869, kd: 0.42467170275490046}
      hip_adduction: {kp: 15.565038674347052, kd: 1.1047854164961253}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12168415332763649, phi_a_st: 0.11003088845477903, dphi_b: -0.10778205230240231, dphi_k_st: 0.054867423582705854, dphi_k_sw: 0.08710973391705563, dphi_a_st: -0.07730023866245989, bias: -0.22046540548108065}
      inter_leg: {phi_t_st: 0.1625800607863189, phi_il: 0.0742094332334072, phi_k_st: 0.020956776218242313, phi_k_sw: -0.05402571584749767, phi_a_st: 0.021416278233966832, dphi_il: -0.2322326141584725, bias: 0.7057108727273362}
      stance_knee: {phi_k_st: -0.13920553495481094, dphi_k_st: 0.05189569117349333, bias: 0.13880133923785076}
      swing_knee: {phi_k_sw: 0.08430867837030617, dphi_k_sw: -0.00964240113007685, bias: -0.0844955994917029}
      stance_ankle: {phi_b: -0.03774725907836806, phi_k_st: -0.06492437653644544, phi_a_st: 0.16437602770166818, phi_a_sw: 0.131614125694044, dphi_t_st: 0.04260750249395594, dphi_il: 0.07944989668836692, dphi_k_st: -0.16885160276297853, dphi_a_st: 0.002771165426108557, dphi_a_sw: 0.03367590796064815, bias: -0.40868730681321624}
      swing_ankle: {phi_a_sw: -0.10570737138126354, dphi_a_sw: 0.030875570584686922, bias: -0.041838634216368256}
      hip_adduction: {phi_a_st: 0.0756702485430577, dphi_a_st: 0.05672170221831966, phi_roll: -0.02901156382173374, phi_yaw: -0.0796740619580264, phi_add: 0.05058615064121153, dphi_roll: 0.31134558876883645, dphi_yaw: 0.07151454257936789, dphi_add: 0.030969736495983523, bias: 0.14610669891209746}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9514730217078894, inter_leg: 1.1434697240238088, stance_knee: 0.9713887069686009, swing_knee: 1.0552886410983804, stance_ankle: 0.9648289756625706, swing_ankle: 0.9793991350331918, hip_adduction: 1.011598181069171}
    pd_gains:
      upper_body: {kp: 36.827794199553665, kd: 1.0427826414693817}
      inter_leg: {kp: 28.079748383000577, kd: 0.26501265621698944}
      stance_knee: {kp: 39.63472214254081, kd: 1.2688542518972743}
      swing_knee: {kp: 2.711415389045983, kd: 0.10522626566182446}
      stance_ankle: {kp: 34.44647604804538, kd: 0.46202574209667246}
      swing_ankle: {kp: 6.6812070631247655, kd: 0.45725980773652475}
      hip_adduction: {kp: 15.581419093669922, kd: 1.1125922739743481}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1606498473156077, phi_a_st: 0.08812708689463353, dphi_b: -0.1407249568624088, dphi_k_st: 0.08466686255547677, dphi_k_sw: 0.10556953102540284, dphi_a_st: -0.08443070535707191, bias: -0.23120966576862775}
      inter_leg: {phi_t_st: 0.14977797762827116, phi_il: 0.06782764148119955, phi_k_st: 0.03535828070532985, phi_k_sw: -0.07831152404410675, phi_a_st: 0.037401524006811786, dphi_il: -0.23564742315609022, bias: 0.722670499088767}
      stance_knee: {phi_k_st: -0.12144285624998828, dphi_k_st: 0.04641253467062081, bias: 0.1337389693952182}
      swing_knee: {phi_k_sw: 0.09564858947770828, dphi_k_sw: -0.0955512202196179, bias: -0.09100497431274839}
      stance_ankle: {phi_b: -0.04361056273188294, phi_k_st: -0.06021407405791454, phi_a_st: 0.16550096192982455, phi_a_sw: 0.1348975910200478, dphi_t_st: 0.032307237092563966, dphi_il: 0.04509431954327652, dphi_k_st: -0.1729594765941266, dphi_a_st: -0.01283675303334619, dphi_a_sw: 0.05507735641113293, bias: -0.4017888611010593}
      swing_ankle: {phi_a_sw: -0.11167397581881834, dphi_a_sw: 0.04927371417914055, bias: -0.020592025311219436}
      hip_adduction: {phi_a_st: 0.06760538153417076, dphi_a_st: 0.1257416375119248, phi_roll: 0.0011661707930444454, phi_yaw: -0.08965142120297712, phi_add: 0.09979309428042572, dphi_roll: 0.3062207605227312, dphi_yaw: 0.05433180712935905, dphi_add: 0.037451403228182356, bias: 0.16992593918072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9233540760992077, inter_leg: 1.121772569837826, stance_knee: 0.9986192652709314, swing_knee: 1.039735653711075, stance_ankle: 1.0054016143685012, swing_ankle: 0.9759533044552653, hip_adduction: 1.0110494383994018}
    pd_gains:
      upper_body: {kp: 36.82177347881503, kd: 1.0924516399243491}
      inter_leg: {kp: 28.08272703631557, kd: 0.2784680981725795}
      stance_knee: {kp: 39.64020131789881, kd: 1.2628641737198631}
      swing_knee: {kp: 2.6862790322550953, kd: 0.061625532142012385}
      stance_ankle: {kp: 34.4341400064095, kd: 0.46188808341288173}
      swing_ankle: {kp: 6.6854019880198265, kd: 0.42701631208403346}
      hip_adduction: {kp: 15.575318456765924, kd: 1.1122599391923074}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11646014444403019, phi_a_st: 0.06767637897677237, dphi_b: -0.1435399278353624, dphi_k_st: 0.08621548508092403, dphi_k_sw: 0.1080676893949767, dphi_a_st: -0.10076868465720909, bias: -0.2324199958875932}
      inter_leg: {phi_t_st: 0.1423024186439604, phi_il: 0.058417194846576384, phi_k_st: 0.03697038563288522, phi_k_sw: -0.06706740958366425, phi_a_st: 0.006913878021275138, dphi_il: -0.2488273638765248, bias: 0.7273109202451221}
      stance_knee: {phi_k_st: -0.11724721261721602, dphi_k_st: 0.0033366299141095335, bias: 0.12302414774445206}
      swing_knee: {phi_k_sw: 0.09459371011600816, dphi_k_sw: -0.021138040708716953, bias: -0.09126449836583683}
      stance_ankle: {phi_b: -0.05001029801061257, phi_k_st: -0.059092068014777635, phi_a_st: 0.16528140299981783, phi_a_sw: 0.1377625670854458, dphi_t_st: 0.018296646970962088, dphi_il: 0.06448304183581313, dphi_k_st: -0.17569570895830158, dphi_a_st: 0.0105809701279614, dphi_a_sw: 0.052551835331076255, bias: -0.4059274441219262}
      swing_ankle: {phi_a_sw: -0.07201569352174927, dphi_a_sw: 0.05569247976604937, bias: -0.014765953006336046}
      hip_adduction: {phi_a_st: 0.057707136639159884, dphi_a_st: 0.12383357376224953, phi_roll: -0.006380783927408383, phi_yaw: -0.09990567324459523, phi_add: 0.10224647073132295, dphi_roll: 0.2995923977348537, dphi_yaw: 0.06877399573584073, dphi_add: 0.028243195478567556, bias: 0.180028091502631}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308798777990154, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.049334566493817, stance_ankle: 0.9664312804411916, swing_ankle: 0.9737994371584461, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.0489763465935624}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.63062092779961, kd: 1.2677421926506665}
      swing_knee: {kp: 2.7091796898334852, kd: 0.08236643736129591}
      stance_ankle: {kp: 34.44610717028331, kd: 0.4611463900581536}
      swing_ankle: {kp: 6.682009717153219, kd: 0.44762629230440604}
      hip_adduction: {kp: 15.558152486553974, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.1063377853653533, dphi_b: -0.141561683037658, dphi_k_st: 0.055803894934967097, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.07242098638390301, bias: -0.2309443266168109}
      inter_leg: {phi_t_st: 0.1520267273737156, phi_il: 0.06638575976490825, phi_k_st: 0.03377556626167078, phi_k_sw: -0.06358278928047216, phi_a_st: 0.006222961109273496, dphi_il: -0.23560135649066735, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.04209556336572573, bias: 0.12930486138757033}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08822626598622746, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.0019531223837736473, phi_k_st: -0.05198658236922312, phi_a_st: 0.16881114621653381, phi_a_sw: 0.13732190402648964, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.16557685893052002, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.061453815958237866, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.10933872058913056, dphi_a_sw: 0.04012235743282861, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.06366286097027535, dphi_a_st: 0.12261291802750995, phi_roll: -0.032270489592201926, phi_yaw: -0.09121516412689065, phi_add: 0.10520195254551573, dphi_roll: 0.30748449484975504, dphi_yaw: 0.05896673329522206, dphi_add: 0.043530080605622724, bias: 0.16868497338165186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.943342968890405, inter_leg: 1.1393647941544052, stance_knee: 1.001614007976641, swing_knee: 1.0606814892842364, stance_ankle: 0.9646198259531692, swing_ankle: 0.9789712546867052, hip_adduction: 1.0110473638204882}
    pd_gains:
      upper_body: {kp: 36.8552828368401, kd: 1.0553664810829695}
      inter_leg: {kp: 28.086514663791238, kd: 0.2527282907398843}
      stance_knee: {kp: 39.648668676780886, kd: 1.2579572670925725}
      swing_knee: {kp: 2.70635007635426, kd: 0.10369312366122577}
      stance_ankle: {kp: 34.436961800810806, kd: 0.47339906342476423}
      swing_ankle: {kp: 6.669171932051701, kd: 0.4525972338484631}
      hip_adduction: {kp: 15.580443408010826, kd: 1.0945411066618425}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14523328628862203, phi_a_st: 0.09408516025217321, dphi_b: -0.14495475751898407, dphi_k_st: 0.06755742497518953, dphi_k_sw: 0.11457580927136926, dphi_a_st: -0.07362251837059831, bias: -0.23786125037362643}
      inter_leg: {phi_t_st: 0.14936026070855804, phi_il: 0.0673913019052571, phi_k_st: 0.04837325299472046, phi_k_sw: -0.0649904368076751, phi_a_st: 0.022192457664445473, dphi_il: -0.2579135576787292, bias: 0.7100786494223583}
      stance_knee: {phi_k_st: -0.11512376453480522, dphi_k_st: 0.04297416269478756, bias: 0.14533558563907942}
      swing_knee: {phi_k_sw: 0.12351597508620679, dphi_k_sw: -0.0909491490555205, bias: -0.09944792203846238}
      stance_ankle: {phi_b: -0.05018161917727301, phi_k_st: -0.07106465907022089, phi_a_st: 0.17556648708510544, phi_a_sw: 0.11874101405713954, dphi_t_st: 0.029712954792847104, dphi_il: 0.057035516792438096, dphi_k_st: -0.15688192790628172, dphi_a_st: 0.009368835377443298, dphi_a_sw: 0.05653546600436382, bias: -0.41352977621433107}
      swing_ankle: {phi_a_sw: -0.034594363477036, dphi_a_sw: 0.05131374370071867, bias: 0.004669933304974643}
      hip_adduction: {phi_a_st: 0.08804075588677818, dphi_a_st: 0.041719604846805036, phi_roll: 0.0168574487457466, phi_yaw: -0.08918827340960733, phi_add: 0.10560553461075022, dphi_roll: 0.3084864422826845, dphi_yaw: 0.05459208500338495, dphi_add: 0.03366935884605362, bias: 0.1868176105218734}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9728931718810316, inter_leg: 1.1496801714993816, stance_knee: 0.9778204603330387, swing_knee: 1.0560430524890059, stance_ankle: 0.9664312804411916, swing_ankle: 0.9974606485725324, hip_adduction: 1.0039749634821635}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.0489763465935624}
      inter_leg: {kp: 28.075030290448346, kd: 0.254481135467318}
      stance_knee: {kp: 39.64209289887942, kd: 1.2677421926506665}
      swing_knee: {kp: 2.7091796898334852, kd: 0.09996092504104599}
      stance_ankle: {kp: 34.44417081700645, kd: 0.472670553206248}
      swing_ankle: {kp: 6.682009717153219, kd: 0.45240233573241934}
      hip_adduction: {kp: 15.56986208557702, kd: 1.0988042342510274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10921538474231951, phi_a_st: 0.07939702026265769, dphi_b: -0.14288454983922563, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.08769002012488346, bias: -0.2309443266168109}
      inter_leg: {phi_t_st: 0.1520267273737156, phi_il: 0.06638575976490825, phi_k_st: 0.03313747024817675, phi_k_sw: -0.07529289094289905, phi_a_st: -0.0006484391219234572, dphi_il: -0.25005361844497237, bias: 0.7162565322219516}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.07415163583173733, bias: 0.11952151536862947}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.09185422606915467, bias: -0.0826274771154783}
      stance_ankle: {phi_b: -0.03643166985459194, phi_k_st: -0.08687980101447557, phi_a_st: 0.15757158571638316, phi_a_sw: 0.11706212668764968, dphi_t_st: 0.038183682985890886, dphi_il: 0.07334793206404713, dphi_k_st: -0.1697464286253, dphi_a_st: -0.006707355046526753, dphi_a_sw: 0.057326594470705455, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.10523694802522489, dphi_a_sw: 0.05555813299892323, bias: -0.01827478529170167}
      hip_adduction: {phi_a_st: 0.053540515745488085, dphi_a_st: 0.12261291802750995, phi_roll: 0.006929875457428418, phi_yaw: -0.08977549009608535, phi_add: 0.1036558970416598, dphi_roll: 0.30748449484975504, dphi_yaw: 0.05896673329522206, dphi_add: 0.015545298291058652, bias: 0.16868497338165186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9545360254673032, inter_leg: 1.1221890971181494, stance_knee: 1.030696678665457, swing_knee: 1.0424736408941393, stance_ankle: 0.9676353449476807, swing_ankle: 0.9928142123702054, hip_adduction: 1.0060975155664735}
    pd_gains:
      upper_body: {kp: 36.853171581487594, kd: 1.0968656735140583}
      inter_leg: {kp: 28.104351316060026, kd: 0.25626093845935694}
      stance_knee: {kp: 39.637456943061835, kd: 1.269298578342014}
      swing_knee: {kp: 2.6801522126201407, kd: 0.07328114682267886}
      stance_ankle: {kp: 34.42449519077965, kd: 0.4319654943281772}
      swing_ankle: {kp: 6.703705581715225, kd: 0.4340549556352027}
      hip_adduction: {kp: 15.586487221783758, kd: 1.0934714151695772}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13775143531902187, phi_a_st: 0.0643407468107601, dphi_b: -0.13268703237258966, dphi_k_st: 0.10737576138118851, dphi_k_sw: 0.10809116453807313, dphi_a_st: -0.07116253308911677, bias: -0.23532304554701777}
      inter_leg: {phi_t_st: 0.13381576021939456, phi_il: 0.05706441603329924, phi_k_st: 0.010514303732185253, phi_k_sw: -0.054025228579669515, phi_a_st: 0.03240017598355659, dphi_il: -0.24221367382130093, bias: 0.7209477795699966}
      stance_knee: {phi_k_st: -0.13882492693050863, dphi_k_st: 0.021344757794761807, bias: 0.11194316565648846}
      swing_knee: {phi_k_sw: 0.0866828164363822, dphi_k_sw: -0.047975844172164876, bias: -0.1255902506078105}
      stance_ankle: {phi_b: -0.005115866493797176, phi_k_st: -0.06339930367131111, phi_a_st: 0.174019433981171, phi_a_sw: 0.1336269550405237, dphi_t_st: 0.04279778766569237, dphi_il: 0.07452562580181658, dphi_k_st: -0.1679464576553362, dphi_a_st: 0.018273645414060586, dphi_a_sw: 0.027168935675610847, bias: -0.4006009221854188}
      swing_ankle: {phi_a_sw: -0.09417750025534205, dphi_a_sw: 0.05326154581168581, bias: -0.02423220986342107}
      hip_adduction: {phi_a_st: 0.0756254432780952, dphi_a_st: 0.060295052982759945, phi_roll: -0.035777576687571165, phi_yaw: -0.09240482225221544, phi_add: 0.04591479555445516, dphi_roll: 0.2833993357598249, dphi_yaw: 0.05031409952709579, dphi_add: 0.05530090632764243, bias: 0.17741883744565348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463262947807123, inter_leg: 1.1439932858624884, stance_knee: 1.0017564449302692, swing_knee: 1.0553962138694846, stance_ankle: 0.9689998600364568, swing_ankle: 0.9839148168751248, hip_adduction: 1.0167052096364495}
    pd_gains:
      upper_body: {kp: 36.84834491670525, kd: 1.049851933188392}
      inter_leg: {kp: 28.07616909851293, kd: 0.2484676922119896}
      stance_knee: {kp: 39.61320007196787, kd: 1.2849639041415}
      swing_knee: {kp: 2.719563966877269, kd: 0.057930759778497376}
      stance_ankle: {kp: 34.44814260183438, kd: 0.4593649909297563}
      swing_ankle: {kp: 6.686121199413326, kd: 0.40629386827816566}
      hip_adduction: {kp: 15.619546366263172, kd: 1.1034283423536424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1579268847867964, phi_a_st: 0.0585860531317486, dphi_b: -0.15515664495825374, dphi_k_st: 0.0751864001070506, dphi_k_sw: 0.10992539292345364, dphi_a_st: -0.08504615836592504, bias: -0.23439706148276382}
      inter_leg: {phi_t_st: 0.15319016683537146, phi_il: 0.0651687299050422, phi_k_st: 0.03031519715896834, phi_k_sw: -0.07328749215967158, phi_a_st: 0.02655249050601685, dphi_il: -0.24631955382511136, bias: 0.7261317495755858}
      stance_knee: {phi_k_st: -0.11926321441284578, dphi_k_st: 0.028789704931008988, bias: 0.1308334022727716}
      swing_knee: {phi_k_sw: 0.09277588914911454, dphi_k_sw: -0.027557990972843865, bias: -0.07789969258724477}
      stance_ankle: {phi_b: -0.036090106552703546, phi_k_st: -0.07217168026275325, phi_a_st: 0.16166322362938576, phi_a_sw: 0.13645910002513148, dphi_t_st: 0.028110230520940627, dphi_il: 0.06005794227584211, dphi_k_st: -0.1662270750671822, dphi_a_st: -0.008308232764812632, dphi_a_sw: 0.04739338796347525, bias: -0.4111138243264292}
      swing_ankle: {phi_a_sw: -0.11076398979590932, dphi_a_sw: 0.054018315401219, bias: -0.05214980629525301}
      hip_adduction: {phi_a_st: 0.08190471130732757, dphi_a_st: 0.12090060836560823, phi_roll: -0.0151264359491006, phi_yaw: -0.08890372663065918, phi_add: 0.05039858104909297, dphi_roll: 0.2859191876370545, dphi_yaw: 0.05720093205300451, dphi_add: 0.03145636753820054, bias: 0.16717052515369443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189618759729575, inter_leg: 1.1204312836531605, stance_knee: 0.9739237428810164, swing_knee: 1.0639037754362757, stance_ankle: 0.9959685198152751, swing_ankle: 0.9768228680218688, hip_adduction: 1.0675937590520836}
    pd_gains:
      upper_body: {kp: 36.84560614128768, kd: 1.0844981790138537}
      inter_leg: {kp: 28.08154695511917, kd: 0.2657749622568507}
      stance_knee: {kp: 39.65214718059079, kd: 1.261323029275671}
      swing_knee: {kp: 2.6835297962462326, kd: 0.07136406403157382}
      stance_ankle: {kp: 34.45648727829916, kd: 0.46610537246271466}
      swing_ankle: {kp: 6.679070062688401, kd: 0.45020604095583333}
      hip_adduction: {kp: 15.587426559539699, kd: 1.0904682962385304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13627078916917823, phi_a_st: 0.0813217693048537, dphi_b: -0.14992075526650184, dphi_k_st: 0.08653139338292556, dphi_k_sw: 0.10259323951105592, dphi_a_st: -0.07360502879946118, bias: -0.22400509608197494}
      inter_leg: {phi_t_st: 0.14540505614999227, phi_il: 0.05210081297501714, phi_k_st: 0.028635505393091697, phi_k_sw: -0.05517580845749415, phi_a_st: -0.002472322003002408, dphi_il: -0.2450559364122882, bias: 0.714606158428335}
      stance_knee: {phi_k_st: -0.12942671594577362, dphi_k_st: 0.06063058323118127, bias: 0.1133990267108674}
      swing_knee: {phi_k_sw: 0.08818525038939581, dphi_k_sw: -0.019966953578417216, bias: -0.0934998861481344}
      stance_ankle: {phi_b: -0.030431822669250288, phi_k_st: -0.04814596152341933, phi_a_st: 0.1531251215527536, phi_a_sw: 0.136714258187907, dphi_t_st: 0.044786435289760756, dphi_il: 0.06304546835820019, dphi_k_st: -0.1743228551929264, dphi_a_st: 0.013031478874189982, dphi_a_sw: 0.03260428685366852, bias: -0.4098210172677768}
      swing_ankle: {phi_a_sw: -0.07432736708327094, dphi_a_sw: 0.04558044443399312, bias: -0.019229047690018115}
      hip_adduction: {phi_a_st: 0.02680834287043277, dphi_a_st: 0.06487351186654403, phi_roll: -0.014052980355675109, phi_yaw: -0.09025132486824886, phi_add: 0.09921436271721387, dphi_roll: 0.2647788474737474, dphi_yaw: 0.062435112169442905, dphi_add: 0.03330974403811557, bias: 0.18758362896650152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639739046313927, inter_leg: 1.1401290321996458, stance_knee: 0.9994925951049464, swing_knee: 1.0562544318710698, stance_ankle: 1.0203611229139304, swing_ankle: 0.9862716741440483, hip_adduction: 1.0272831379442}
    pd_gains:
      upper_body: {kp: 36.851269613528274, kd: 1.02608563999672}
      inter_leg: {kp: 28.064646702417786, kd: 0.24944819509900767}
      stance_knee: {kp: 39.61516724704947, kd: 1.2665758582903959}
      swing_knee: {kp: 2.6973250180554342, kd: 0.04789716545246814}
      stance_ankle: {kp: 34.44340601421201, kd: 0.46944179082875825}
      swing_ankle: {kp: 6.678207431515919, kd: 0.4157029355733506}
      hip_adduction: {kp: 15.566973983038478, kd: 1.0953661762785416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15306735777166747, phi_a_st: 0.07804115924896564, dphi_b: -0.16153419196158367, dphi_k_st: 0.08668139033434748, dphi_k_sw: 0.090576713513979, dphi_a_st: -0.07328301112435485, bias: -0.22297467195285242}
      inter_leg: {phi_t_st: 0.1537431175785329, phi_il: 0.05229880651624059, phi_k_st: 0.013481993712747824, phi_k_sw: -0.047365308871386194, phi_a_st: 0.022313337213273627, dphi_il: -0.23175412055479952, bias: 0.7110258307793546}
      stance_knee: {phi_k_st: -0.12211828615852957, dphi_k_st: 0.047326669534558934, bias: 0.10662024262111038}
      swing_knee: {phi_k_sw: 0.0861991725970777, dphi_k_sw: -0.009853710616953983, bias: -0.10797937297567659}
      stance_ankle: {phi_b: -0.01885673403920585, phi_k_st: -0.06643424830238515, phi_a_st: 0.17135282871781463, phi_a_sw: 0.12336013295163539, dphi_t_st: 0.034563345382372615, dphi_il: 0.0487671798653159, dphi_k_st: -0.143321048750848, dphi_a_st: 0.0033210861677300894, dphi_a_sw: 0.033565418696066454, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.070875966534746, dphi_a_sw: 0.05430988020288777, bias: -0.04175747079531148}
      hip_adduction: {phi_a_st: 0.05359117178896425, dphi_a_st: 0.05991575087330579, phi_roll: -0.007553170617765939, phi_yaw: -0.07520977820526509, phi_add: 0.04904741453326062, dphi_roll: 0.2938634773203916, dphi_yaw: 0.08030656168953873, dphi_add: 0.061774982179228624, bias: 0.17263431660562428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9275194271993215, inter_leg: 1.141708725815772, stance_knee: 0.9848870211546215, swing_knee: 1.059974663837425, stance_ankle: 0.9634041269647993, swing_ankle: 0.9959122019226623, hip_adduction: 1.0187152993931134}
    pd_gains:
      upper_body: {kp: 36.85521161642884, kd: 1.0717832584738836}
      inter_leg: {kp: 28.073767707298583, kd: 0.2768534184013473}
      stance_knee: {kp: 39.65328554210843, kd: 1.2624832140849718}
      swing_knee: {kp: 2.679432080591452, kd: 0.08104142945843894}
      stance_ankle: {kp: 34.456127772452646, kd: 0.47238116560967675}
      swing_ankle: {kp: 6.6770505253289745, kd: 0.4519822872767121}
      hip_adduction: {kp: 15.56972639909651, kd: 1.0772366631382055}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13078142910397234, phi_a_st: 0.08874308983499146, dphi_b: -0.1371467313950312, dphi_k_st: 0.07574503426252141, dphi_k_sw: 0.10554033071297499, dphi_a_st: -0.11678584680620434, bias: -0.21484641068342297}
      inter_leg: {phi_t_st: 0.1423999703046009, phi_il: 0.09127821695134429, phi_k_st: 0.016506709559976507, phi_k_sw: -0.038060616705188136, phi_a_st: 0.013607019113452974, dphi_il: -0.2842651252844767, bias: 0.7289350621246228}
      stance_knee: {phi_k_st: -0.13948471538551557, dphi_k_st: 0.010655870135806777, bias: 0.11696914659514739}
      swing_knee: {phi_k_sw: 0.06671544069978061, dphi_k_sw: -0.0729564824069736, bias: -0.07172496920325608}
      stance_ankle: {phi_b: -0.0009806338767483704, phi_k_st: -0.04828564773725601, phi_a_st: 0.14890643725599062, phi_a_sw: 0.14009822292244078, dphi_t_st: 0.03518204592378066, dphi_il: 0.07952613089244218, dphi_k_st: -0.1689374052056294, dphi_a_st: -0.002155045059988594, dphi_a_sw: 0.04995272544409327, bias: -0.3990237971312208}
      swing_ankle: {phi_a_sw: -0.11142507584186298, dphi_a_sw: 0.01583014917954464, bias: -0.012412491884481344}
      hip_adduction: {phi_a_st: 0.02199428050327304, dphi_a_st: 0.057085507370572774, phi_roll: -0.024610206586062854, phi_yaw: -0.0597655559721654, phi_add: 0.09913732331656197, dphi_roll: 0.3062773055682645, dphi_yaw: 0.059540918546488596, dphi_add: 0.02590564571701358, bias: 0.16330021445507525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9268160881354798, inter_leg: 1.1512429707901932, stance_knee: 1.0338633639273869, swing_knee: 1.064060961065548, stance_ankle: 0.9965329479816374, swing_ankle: 0.9966218321703457, hip_adduction: 1.0160542321961812}
    pd_gains:
      upper_body: {kp: 36.864636044712995, kd: 1.0801639996156733}
      inter_leg: {kp: 28.07665449233677, kd: 0.24822150362703937}
      stance_knee: {kp: 39.6448195215453, kd: 1.2603624262157456}
      swing_knee: {kp: 2.676817838765079, kd: 0.06468870638229537}
      stance_ankle: {kp: 34.43525734730633, kd: 0.46520264027425756}
      swing_ankle: {kp: 6.6684558087488215, kd: 0.4618176576437422}
      hip_adduction: {kp: 15.577427233091177, kd: 1.0859340696690354}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1297849558045171, phi_a_st: 0.0839469264601141, dphi_b: -0.14158263164092166, dphi_k_st: 0.05575450989375034, dphi_k_sw: 0.10031213103782816, dphi_a_st: -0.083591082274051, bias: -0.21081094766245706}
      inter_leg: {phi_t_st: 0.12941868378239102, phi_il: 0.05408841236416997, phi_k_st: 0.014731761798846494, phi_k_sw: -0.05390277280232162, phi_a_st: 0.01782515069302909, dphi_il: -0.27947005520868956, bias: 0.7209603106561416}
      stance_knee: {phi_k_st: -0.10795179628110786, dphi_k_st: 0.009252419653184714, bias: 0.10788654034325258}
      swing_knee: {phi_k_sw: 0.09377628258565747, dphi_k_sw: -0.063216524140142, bias: -0.12823359462537476}
      stance_ankle: {phi_b: -0.024917024295259084, phi_k_st: -0.04555317110643413, phi_a_st: 0.1657380307374314, phi_a_sw: 0.13847202210611706, dphi_t_st: 0.045430576397684864, dphi_il: 0.06108280093758823, dphi_k_st: -0.16155434645048808, dphi_a_st: -0.008549698294168857, dphi_a_sw: 0.051036990859406925, bias: -0.39568069695895175}
      swing_ankle: {phi_a_sw: -0.05502254609514885, dphi_a_sw: 0.035631949471495124, bias: -0.0220141690650082}
      hip_adduction: {phi_a_st: 0.06641244032906751, dphi_a_st: 0.057807637010318456, phi_roll: -0.024568400959326192, phi_yaw: -0.07905906787106849, phi_add: 0.05265369213863594, dphi_roll: 0.2992558431587884, dphi_yaw: 0.04852951232515194, dphi_add: 0.06639326097255469, bias: 0.16957081013998987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9705376459652538, inter_leg: 1.1360157277056928, stance_knee: 0.9825917880647135, swing_knee: 1.071743167548648, stance_ankle: 1.0045184432296899, swing_ankle: 0.976655948285905, hip_adduction: 1.00029413408326}
    pd_gains:
      upper_body: {kp: 36.83111537632785, kd: 1.0821499777573929}
      inter_leg: {kp: 28.020581378868247, kd: 0.25703492568999675}
      stance_knee: {kp: 39.63995438854469, kd: 1.2918761908913527}
      swing_knee: {kp: 2.6728577269232416, kd: 0.09910048166717932}
      stance_ankle: {kp: 34.43978791579828, kd: 0.4418648750961571}
      swing_ankle: {kp: 6.68742907801856, kd: 0.45693772184154263}
      hip_adduction: {kp: 15.57288833873528, kd: 1.096640430871067}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13983200457877762, phi_a_st: 0.05033833454792494, dphi_b: -0.15003236477246001, dphi_k_st: 0.07416014965632364, dphi_k_sw: 0.10969770470093605, dphi_a_st: -0.09229598281269154, bias: -0.23705947867519056}
      inter_leg: {phi_t_st: 0.16771786354266963, phi_il: 0.05126333649197515, phi_k_st: 0.02680701246687102, phi_k_sw: -0.07455998779327828, phi_a_st: -0.0010157110196508164, dphi_il: -0.24368755094494135, bias: 0.7278580235556188}
      stance_knee: {phi_k_st: -0.10856951992960677, dphi_k_st: 0.037436601605393124, bias: 0.1325725341265132}
      swing_knee: {phi_k_sw: 0.11973768525662906, dphi_k_sw: -0.012352302073112574, bias: -0.08807955640622854}
      stance_ankle: {phi_b: -0.014573843409999442, phi_k_st: -0.09163968856882101, phi_a_st: 0.16089616228365863, phi_a_sw: 0.12014208520321314, dphi_t_st: 0.03323298134265418, dphi_il: 0.0657797214279886, dphi_k_st: -0.17115740496214418, dphi_a_st: -0.009428561713897297, dphi_a_sw: 0.0629521151015009, bias: -0.4115653978720914}
      swing_ankle: {phi_a_sw: -0.09984399533106565, dphi_a_sw: 0.05213995489273412, bias: -0.012874203290162065}
      hip_adduction: {phi_a_st: 0.051187093658598734, dphi_a_st: 0.02850818766053827, phi_roll: -0.029498414920603067, phi_yaw: -0.08262185746036042, phi_add: 0.04564028866188986, dphi_roll: 0.29987010915379625, dphi_yaw: 0.07078795920742953, dphi_add: 0.06322908877046789, bias: 0.1666483595899971}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9575470966384645, inter_leg: 1.1525419265272574, stance_knee: 1.0018617739499829, swing_knee: 1.0594724048699462, stance_ankle: 0.9730587015416644, swing_ankle: 0.9694453820317225, hip_adduction: 0.9998794339121309}
    pd_gains:
      upper_body: {kp: 36.84447589938239, kd: 1.0869770231168145}
      inter_leg: {kp: 28.088099555795605, kd: 0.2920783980632912}
      stance_knee: {kp: 39.656063817773145, kd: 1.2708809030526038}
      swing_knee: {kp: 2.7127130090153764, kd: 0.09125006933052732}
      stance_ankle: {kp: 34.43170879756133, kd: 0.427319634061906}
      swing_ankle: {kp: 6.7058581178580665, kd: 0.42058557836983157}
      hip_adduction: {kp: 15.568934529396119, kd: 1.0582652245970834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15248806882510768, phi_a_st: 0.08808476806419624, dphi_b: -0.15297008286485417, dphi_k_st: 0.07853158010541803, dphi_k_sw: 0.08557643421618777, dphi_a_st: -0.06357153650209177, bias: -0.242421597621586}
      inter_leg: {phi_t_st: 0.15298296151495525, phi_il: 0.0812812127990849, phi_k_st: 0.024503732786088923, phi_k_sw: -0.07042684853820352, phi_a_st: 0.03196724857339224, dphi_il: -0.2607981673475928, bias: 0.7306917377846065}
      stance_knee: {phi_k_st: -0.1314645087531486, dphi_k_st: 0.03517547727897155, bias: 0.08621529703083353}
      swing_knee: {phi_k_sw: 0.09234374921543194, dphi_k_sw: -0.049735703884847104, bias: -0.1184548094054791}
      stance_ankle: {phi_b: -0.03191908441771873, phi_k_st: -0.056344845960825646, phi_a_st: 0.1766165062584572, phi_a_sw: 0.13987280240346095, dphi_t_st: 0.03581532738870429, dphi_il: 0.06695849546936616, dphi_k_st: -0.15483524061520446, dphi_a_st: -0.013907768079835698, dphi_a_sw: 0.032651323059656935, bias: -0.4068579486628552}
      swing_ankle: {phi_a_sw: -0.04655929496258556, dphi_a_sw: 0.03450341671027374, bias: -0.0037434124016666476}
      hip_adduction: {phi_a_st: 0.05826550036738077, dphi_a_st: 0.035458693873173644, phi_roll: -0.02634757902290393, phi_yaw: -0.0885005138778972, phi_add: 0.09272815869708001, dphi_roll: 0.25771340761159306, dphi_yaw: 0.05129230518328736, dphi_add: 0.04234128157996693, bias: 0.18694182417703623}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.926384911184681, inter_leg: 1.1276927650660677, stance_knee: 0.979328631375526, swing_knee: 1.0641073071416653, stance_ankle: 0.9640247015276232, swing_ankle: 0.9866716104281864, hip_adduction: 1.0166309111467928}
    pd_gains:
      upper_body: {kp: 36.84893283997494, kd: 1.0977314892261263}
      inter_leg: {kp: 28.068967882396464, kd: 0.25196982884979996}
      stance_knee: {kp: 39.63950902389166, kd: 1.272645242807398}
      swing_knee: {kp: 2.7019907561015284, kd: 0.06006477885635427}
      stance_ankle: {kp: 34.43328523646664, kd: 0.4547874160695209}
      swing_ankle: {kp: 6.672712964188687, kd: 0.4174579913465146}
      hip_adduction: {kp: 15.562217168446486, kd: 1.0994667132220657}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1342936515080837, phi_a_st: 0.08438931758102672, dphi_b: -0.11166805393903112, dphi_k_st: 0.08338709616555247, dphi_k_sw: 0.08793873680397052, dphi_a_st: -0.07500078932998777, bias: -0.21793699569227035}
      inter_leg: {phi_t_st: 0.1384455168990087, phi_il: 0.07388805164060169, phi_k_st: 0.016218435138851, phi_k_sw: -0.07506056894553276, phi_a_st: 0.02332124009533177, dphi_il: -0.23341270366423286, bias: 0.7120016278017265}
      stance_knee: {phi_k_st: -0.12663823452928555, dphi_k_st: 0.04368797563946975, bias: 0.11605099338954752}
      swing_knee: {phi_k_sw: 0.07896813820132262, dphi_k_sw: -0.02053711272548855, bias: -0.11417182566756705}
      stance_ankle: {phi_b: -0.03728007696458966, phi_k_st: -0.0714023861142693, phi_a_st: 0.1718996221599769, phi_a_sw: 0.12390964126099097, dphi_t_st: 0.03891205389172428, dphi_il: 0.06640128233792725, dphi_k_st: -0.17147140103673744, dphi_a_st: 0.00992486150558877, dphi_a_sw: 0.03246660104502523, bias: -0.40148544518175616}
      swing_ankle: {phi_a_sw: -0.09864821210691878, dphi_a_sw: 0.05774800846004518, bias: -0.03978467821308741}
      hip_adduction: {phi_a_st: 0.03128612011119815, dphi_a_st: 0.06274329607182531, phi_roll: -0.023475064538011063, phi_yaw: -0.08176668077233962, phi_add: 0.053426936946581, dphi_roll: 0.3013242574159601, dphi_yaw: 0.08365313722472913, dphi_add: 0.06373779886705702, bias: 0.17736244305566168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9640447482105389, inter_leg: 1.1480485485918197, stance_knee: 0.9972737510304374, swing_knee: 1.0340957760674256, stance_ankle: 0.9980707151287486, swing_ankle: 0.9610221983120348, hip_adduction: 0.9887703579689633}
    pd_gains:
      upper_body: {kp: 36.84525996534999, kd: 1.0892337723802938}
      inter_leg: {kp: 28.08543067617706, kd: 0.27191274969493495}
      stance_knee: {kp: 39.6250248873339, kd: 1.2591705429754074}
      swing_knee: {kp: 2.6825520109036423, kd: 0.07772065352201134}
      stance_ankle: {kp: 34.42728200828867, kd: 0.421225144447223}
      swing_ankle: {kp: 6.679069199007489, kd: 0.4509715313915004}
      hip_adduction: {kp: 15.575452499923264, kd: 1.0535515925610293}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14423511756343874, phi_a_st: 0.09152011243595633, dphi_b: -0.15351454396738554, dphi_k_st: 0.10019552980318489, dphi_k_sw: 0.09931115532666818, dphi_a_st: -0.13036050662954962, bias: -0.218100652672833}
      inter_leg: {phi_t_st: 0.1321673311755075, phi_il: 0.058700023239914294, phi_k_st: 0.01764384561877824, phi_k_sw: -0.07446876912540147, phi_a_st: 0.0287625218288104, dphi_il: -0.23689127594131157, bias: 0.7233342224895435}
      stance_knee: {phi_k_st: -0.12422475858507773, dphi_k_st: 0.03710637153245111, bias: 0.12256862069114564}
      swing_knee: {phi_k_sw: 0.06985464192538417, dphi_k_sw: -0.06432984342537672, bias: -0.07999692121110158}
      stance_ankle: {phi_b: -0.032497645743831155, phi_k_st: -0.060848809234774454, phi_a_st: 0.1963475493963335, phi_a_sw: 0.13609783385506505, dphi_t_st: 0.06234979612618467, dphi_il: 0.07195981007884696, dphi_k_st: -0.14621013923397524, dphi_a_st: -0.02411376710675027, dphi_a_sw: 0.03469610431868975, bias: -0.4175046276943498}
      swing_ankle: {phi_a_sw: -0.04685459592520799, dphi_a_sw: 0.05173294220682002, bias: -0.022900153536575103}
      hip_adduction: {phi_a_st: 0.023241847696415543, dphi_a_st: 0.07702345173559566, phi_roll: -0.019819266946656408, phi_yaw: -0.09817322201620714, phi_add: 0.10182475886701996, dphi_roll: 0.2607191797596444, dphi_yaw: 0.0597330651847267, dphi_add: 0.06826154053241221, bias: 0.15896034302002343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9864891237379103, inter_leg: 1.1507175016087334, stance_knee: 0.9852666538635768, swing_knee: 1.0841086761581957, stance_ankle: 0.9789841211332485, swing_ankle: 0.9822780204674956, hip_adduction: 1.0247555852064456}
    pd_gains:
      upper_body: {kp: 36.85833083242737, kd: 1.0737242290646092}
      inter_leg: {kp: 28.038932230795393, kd: 0.268240126023248}
      stance_knee: {kp: 39.655496721495375, kd: 1.2737059792000867}
      swing_knee: {kp: 2.677221455576223, kd: 0.07175571431792974}
      stance_ankle: {kp: 34.42066194952926, kd: 0.45397623499349415}
      swing_ankle: {kp: 6.673500952600444, kd: 0.4427845800702405}
      hip_adduction: {kp: 15.583741198964862, kd: 1.0796363961284856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13529940084298195, phi_a_st: 0.07748607207305033, dphi_b: -0.14518072740943969, dphi_k_st: 0.08351552854061275, dphi_k_sw: 0.09924789437562215, dphi_a_st: -0.08787108200808644, bias: -0.2126434698995535}
      inter_leg: {phi_t_st: 0.19412770892291767, phi_il: 0.06365854288674264, phi_k_st: 0.014363636882561214, phi_k_sw: -0.0740551384007658, phi_a_st: 0.01597501946894302, dphi_il: -0.28132413228694836, bias: 0.711921542839532}
      stance_knee: {phi_k_st: -0.12189915634102609, dphi_k_st: 0.010200463922397453, bias: 0.11995171936792591}
      swing_knee: {phi_k_sw: 0.05288774511312995, dphi_k_sw: -0.0941863898169469, bias: -0.07513640123997149}
      stance_ankle: {phi_b: -0.04228590706913362, phi_k_st: -0.05387529948460164, phi_a_st: 0.14704066484091846, phi_a_sw: 0.1251024974200482, dphi_t_st: 0.05466748795889577, dphi_il: 0.0618654578529627, dphi_k_st: -0.1719571260634011, dphi_a_st: 0.007488055966443216, dphi_a_sw: 0.017299250559125425, bias: -0.3927287820929567}
      swing_ankle: {phi_a_sw: -0.10928253664436059, dphi_a_sw: 0.016253487689597234, bias: -0.007806550181605781}
      hip_adduction: {phi_a_st: 0.06859202292685768, dphi_a_st: 0.04864533260275349, phi_roll: -0.02139166372553033, phi_yaw: -0.08659260759852994, phi_add: 0.08379749136644628, dphi_roll: 0.30503050960316125, dphi_yaw: 0.06187432512936728, dphi_add: 0.05582268063089206, bias: 0.19268575123603404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92842835206034, inter_leg: 1.1451137506525568, stance_knee: 0.9778204603330387, swing_knee: 1.05780375388027, stance_ankle: 0.9668067127031525, swing_ankle: 0.991238507094806, hip_adduction: 1.0039749634821635}
    pd_gains:
      upper_body: {kp: 36.83385712411007, kd: 1.0839166975033754}
      inter_leg: {kp: 28.072288403845658, kd: 0.254481135467318}
      stance_knee: {kp: 39.65249137865645, kd: 1.2581936787550279}
      swing_knee: {kp: 2.6807362670941624, kd: 0.09177927024625654}
      stance_ankle: {kp: 34.44417081700645, kd: 0.472670553206248}
      swing_ankle: {kp: 6.674174786178118, kd: 0.4455101127578568}
      hip_adduction: {kp: 15.580894303954613, kd: 1.095417040644662}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1174988705192171, phi_a_st: 0.07939702026265769, dphi_b: -0.11875025066477955, dphi_k_st: 0.07720638465015965, dphi_k_sw: 0.09618937242680836, dphi_a_st: -0.08769002012488346, bias: -0.250449257342779}
      inter_leg: {phi_t_st: 0.16578560778258417, phi_il: 0.07202608301102231, phi_k_st: 0.024277817506035596, phi_k_sw: -0.07915156767544068, phi_a_st: 0.011390574619205618, dphi_il: -0.24937641675278774, bias: 0.7140734513973125}
      stance_knee: {phi_k_st: -0.11434397954895992, dphi_k_st: 0.03787135683728945, bias: 0.11952151536862947}
      swing_knee: {phi_k_sw: 0.12489568529074901, dphi_k_sw: -0.01574968067935684, bias: -0.116970755134319}
      stance_ankle: {phi_b: -0.01431044341880992, phi_k_st: -0.07148929814420812, phi_a_st: 0.15757158571638316, phi_a_sw: 0.11706212668764968, dphi_t_st: 0.04757617796624256, dphi_il: 0.06353014482570413, dphi_k_st: -0.16648517343068847, dphi_a_st: -0.006707355046526753, dphi_a_sw: 0.05250271400571508, bias: -0.39720199244248877}
      swing_ankle: {phi_a_sw: -0.10523694802522489, dphi_a_sw: 0.038251366916651305, bias: -0.0014896774755905416}
      hip_adduction: {phi_a_st: 0.027965651842623524, dphi_a_st: 0.027247791614607192, phi_roll: -0.030847387549782848, phi_yaw: -0.08977549009608535, phi_add: 0.1036558970416598, dphi_roll: 0.29694430120426124, dphi_yaw: 0.04640243876582032, dphi_add: 0.015545298291058652, bias: 0.16555481981311543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9785858241217203, inter_leg: 1.1412523732583348, stance_knee: 1.0070661895601052, swing_knee: 1.0613036458870324, stance_ankle: 0.9754068773371268, swing_ankle: 0.9722545666690503, hip_adduction: 1.0163133329879601}
    pd_gains:
      upper_body: {kp: 36.84224225465108, kd: 1.086310840749849}
      inter_leg: {kp: 28.040473197067534, kd: 0.28136690462633057}
      stance_knee: {kp: 39.65655394738461, kd: 1.284651075256858}
      swing_knee: {kp: 2.703867736436293, kd: 0.0705883389325695}
      stance_ankle: {kp: 34.39781608494986, kd: 0.45164144859793814}
      swing_ankle: {kp: 6.677313207924325, kd: 0.4310246640306592}
      hip_adduction: {kp: 15.62004600564502, kd: 1.100266901588591}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14136223144220933, phi_a_st: 0.060351396421024724, dphi_b: -0.1609162329321012, dphi_k_st: 0.08029359027800566, dphi_k_sw: 0.10607270312710709, dphi_a_st: -0.0936858422773268, bias: -0.23319596567791903}
      inter_leg: {phi_t_st: 0.1551934344004014, phi_il: 0.05798778105182143, phi_k_st: 0.03563673703411488, phi_k_sw: -0.08654984998492572, phi_a_st: -0.006881597843241915, dphi_il: -0.24777200730118695, bias: 0.7090636836854463}
      stance_knee: {phi_k_st: -0.12535198613502158, dphi_k_st: 0.019546544448689217, bias: 0.12481915725471729}
      swing_knee: {phi_k_sw: 0.09878774195616659, dphi_k_sw: -0.017823121449003148, bias: -0.07794757235852777}
      stance_ankle: {phi_b: -0.013304612499176796, phi_k_st: -0.06449781607318286, phi_a_st: 0.16743807106537323, phi_a_sw: 0.1311146309292558, dphi_t_st: 0.04004176807457328, dphi_il: 0.0689284748339688, dphi_k_st: -0.16655555744716713, dphi_a_st: 0.004495769217872913, dphi_a_sw: 0.024466940969209157, bias: -0.4153234553828028}
      swing_ankle: {phi_a_sw: -0.059065603817590795, dphi_a_sw: 0.055247520724183416, bias: -0.03858169533866083}
      hip_adduction: {phi_a_st: 0.07207390223768674, dphi_a_st: 0.0554094112306961, phi_roll: -0.014049690435611058, phi_yaw: -0.10601386142714775, phi_add: 0.0833959152235451, dphi_roll: 0.3058555616712113, dphi_yaw: 0.06409154823595119, dphi_add: 0.05777038782056152, bias: 0.17143391762624466}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9209404168252074, inter_leg: 1.138468158863254, stance_knee: 0.9780022520486349, swing_knee: 1.072915528436121, stance_ankle: 0.9951466619952747, swing_ankle: 1.0031965233573927, hip_adduction: 0.9965760310050216}
    pd_gains:
      upper_body: {kp: 36.83312826450026, kd: 1.0784360609194505}
      inter_leg: {kp: 28.068519528161136, kd: 0.26940028180138414}
      stance_knee: {kp: 39.6192453392808, kd: 1.268042214549933}
      swing_knee: {kp: 2.6806468657799543, kd: 0.08286259736357683}
      stance_ankle: {kp: 34.40866902256051, kd: 0.40928545517687387}
      swing_ankle: {kp: 6.67569079419382, kd: 0.45289048267802773}
      hip_adduction: {kp: 15.585880990538971, kd: 1.118475314104129}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13650410625214912, phi_a_st: 0.09722690500129182, dphi_b: -0.1017523727382772, dphi_k_st: 0.08026275953806883, dphi_k_sw: 0.10476891148868486, dphi_a_st: -0.11672033473375987, bias: -0.21558430262825973}
      inter_leg: {phi_t_st: 0.1797372126948297, phi_il: 0.08633459747310256, phi_k_st: 0.005644866578376396, phi_k_sw: -0.06330797419707294, phi_a_st: 0.012836828252504111, dphi_il: -0.24846923497753862, bias: 0.7195207921596858}
      stance_knee: {phi_k_st: -0.1306328749343106, dphi_k_st: 0.036822024343038884, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.06822342662791242, dphi_k_sw: -0.07195300327903316, bias: -0.10252193090435849}
      stance_ankle: {phi_b: -0.03382317586082057, phi_k_st: -0.05106935087564013, phi_a_st: 0.176538292186404, phi_a_sw: 0.1429429120282779, dphi_t_st: 0.05414246075106134, dphi_il: 0.04860229256913459, dphi_k_st: -0.18598820492144613, dphi_a_st: 0.016595651940485186, dphi_a_sw: 0.05003602053897453, bias: -0.40807145304910675}
      swing_ankle: {phi_a_sw: -0.05515874069500715, dphi_a_sw: 0.0656590333654169, bias: -0.03477565482589817}
      hip_adduction: {phi_a_st: 0.026504743027791804, dphi_a_st: 0.07780675591871092, phi_roll: -0.0280629759376042, phi_yaw: -0.05363250562992713, phi_add: 0.10284671379379857, dphi_roll: 0.2696424109633264, dphi_yaw: 0.06200337785905763, dphi_add: 0.038644688845486504, bias: 0.16084201346936963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9093058814880944, inter_leg: 1.1389547385982086, stance_knee: 0.9955847418587077, swing_knee: 1.0471590647448945, stance_ankle: 1.0006636180579698, swing_ankle: 0.9592256755729187, hip_adduction: 0.995352436280991}
    pd_gains:
      upper_body: {kp: 36.83760387395967, kd: 1.0877372984708635}
      inter_leg: {kp: 28.07302852576815, kd: 0.2661211796950912}
      stance_knee: {kp: 39.604431170461034, kd: 1.2667644092550654}
      swing_knee: {kp: 2.6881688094448664, kd: 0.09130960205258326}
      stance_ankle: {kp: 34.41353513487889, kd: 0.4439797040005551}
      swing_ankle: {kp: 6.6721983842106605, kd: 0.4638664206685017}
      hip_adduction: {kp: 15.559615244187981, kd: 1.120057396505717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1371397964955776, phi_a_st: 0.10638595760065966, dphi_b: -0.11750089336757122, dphi_k_st: 0.054627503895107114, dphi_k_sw: 0.10550521266812307, dphi_a_st: -0.06397887246730034, bias: -0.21769647723228214}
      inter_leg: {phi_t_st: 0.1709120605656175, phi_il: 0.05549418399465757, phi_k_st: 0.02086239833879614, phi_k_sw: -0.047334534514322735, phi_a_st: 0.011737937717688444, dphi_il: -0.2534329559056406, bias: 0.7246646861798101}
      stance_knee: {phi_k_st: -0.1324667960330532, dphi_k_st: 0.0636073356091827, bias: 0.13197377982391642}
      swing_knee: {phi_k_sw: 0.09789330889655458, dphi_k_sw: -0.07036647915536699, bias: -0.08325709386904839}
      stance_ankle: {phi_b: -0.010810971068271303, phi_k_st: -0.05387237749435469, phi_a_st: 0.1662782408682546, phi_a_sw: 0.1349000645711683, dphi_t_st: 0.05340915689469648, dphi_il: 0.08359855180761594, dphi_k_st: -0.16833891854676825, dphi_a_st: -0.00876318719593338, dphi_a_sw: 0.06250247348763388, bias: -0.4103454341026441}
      swing_ankle: {phi_a_sw: -0.05735801211611464, dphi_a_sw: 0.01717813893546047, bias: -0.022605066601355212}
      hip_adduction: {phi_a_st: 0.07746540052581907, dphi_a_st: 0.05785557557006967, phi_roll: -0.033647274465848406, phi_yaw: -0.0732343542667594, phi_add: 0.08586381507527405, dphi_roll: 0.30344334341223794, dphi_yaw: 0.07131655512793873, dphi_add: 0.034410199929956475, bias: 0.14696619033803385}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500982147048518, inter_leg: 1.123609254767683, stance_knee: 1.0392752564946188, swing_knee: 1.0419073646440287, stance_ankle: 0.9630016652594711, swing_ankle: 0.9917200970964295, hip_adduction: 1.0021424038871731}
    pd_gains:
      upper_body: {kp: 36.840595800607595, kd: 1.0948891674408012}
      inter_leg: {kp: 28.08973383710843, kd: 0.2556020926760149}
      stance_knee: {kp: 39.62701449091662, kd: 1.271360235864899}
      swing_knee: {kp: 2.6889658612424543, kd: 0.08039370703398474}
      stance_ankle: {kp: 34.43045839766251, kd: 0.4285117399954532}
      swing_ankle: {kp: 6.698770566467569, kd: 0.44314403964428906}
      hip_adduction: {kp: 15.589994355381794, kd: 1.0779757256714981}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12485720494549954, phi_a_st: 0.06487894320023445, dphi_b: -0.12770804612150258, dphi_k_st: 0.10041126961970809, dphi_k_sw: 0.10796572952748577, dphi_a_st: -0.07063700039523256, bias: -0.23811290359582132}
      inter_leg: {phi_t_st: 0.12403660343262199, phi_il: 0.06700939029751181, phi_k_st: 0.009487001093629698, phi_k_sw: -0.053143931439966124, phi_a_st: 0.025323402261964632, dphi_il: -0.24534517782014384, bias: 0.727395963996244}
      stance_knee: {phi_k_st: -0.13158889885737646, dphi_k_st: 0.012541791135824935, bias: 0.11455909702266452}
      swing_knee: {phi_k_sw: 0.08744531330787203, dphi_k_sw: -0.05411938800130267, bias: -0.13100495703996806}
      stance_ankle: {phi_b: -0.00020176260797768238, phi_k_st: -0.06831680792520603, phi_a_st: 0.1715155458269955, phi_a_sw: 0.12388256524494784, dphi_t_st: 0.036484432477267875, dphi_il: 0.07631482565216102, dphi_k_st: -0.17206850049063627, dphi_a_st: 0.01881677003125982, dphi_a_sw: 0.041847090643248416, bias: -0.41592764073327776}
      swing_ankle: {phi_a_sw: -0.09721928603494609, dphi_a_sw: 0.05899920798935123, bias: -0.030838424463016503}
      hip_adduction: {phi_a_st: 0.07486154663445126, dphi_a_st: 0.06318367150378959, phi_roll: -0.030190186499870954, phi_yaw: -0.10446771924370638, phi_add: 0.04499771793669602, dphi_roll: 0.2968532678550726, dphi_yaw: 0.051281951863665715, dphi_add: 0.052123065722572706, bias: 0.18607894531147748}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9579823766438608, inter_leg: 1.1287191165897201, stance_knee: 0.9944842860475055, swing_knee: 1.0485263805429919, stance_ankle: 0.9695696697407409, swing_ankle: 0.9680790075212958, hip_adduction: 1.0791803629433303}
    pd_gains:
      upper_body: {kp: 36.84718152265424, kd: 1.0823526340381369}
      inter_leg: {kp: 28.073220333905248, kd: 0.2862140351608193}
      stance_knee: {kp: 39.650300674742894, kd: 1.270716545905586}
      swing_knee: {kp: 2.7041833758680998, kd: 0.07877426346809516}
      stance_ankle: {kp: 34.417027266609324, kd: 0.46816999178637053}
      swing_ankle: {kp: 6.711816734570254, kd: 0.41932975850049387}
      hip_adduction: {kp: 15.580104373319955, kd: 1.0665861814509041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1376507316059381, phi_a_st: 0.08391903402006438, dphi_b: -0.15108407442452595, dphi_k_st: 0.08778708530756887, dphi_k_sw: 0.09911737985741549, dphi_a_st: -0.050396237695607804, bias: -0.2386994790755023}
      inter_leg: {phi_t_st: 0.14641216760119477, phi_il: 0.06220309830089873, phi_k_st: 0.011148643736516837, phi_k_sw: -0.07155342656461831, phi_a_st: -0.002990195595836337, dphi_il: -0.24537102942243894, bias: 0.7279306353669454}
      stance_knee: {phi_k_st: -0.12457265147157813, dphi_k_st: 0.03278812949712955, bias: 0.11562847024139344}
      swing_knee: {phi_k_sw: 0.0883055866477446, dphi_k_sw: -0.0540522969106125, bias: -0.10102629450400294}
      stance_ankle: {phi_b: -0.05100739160669511, phi_k_st: -0.04646758990537234, phi_a_st: 0.1564752592365944, phi_a_sw: 0.13459588668232142, dphi_t_st: 0.053931743544660495, dphi_il: 0.06153987128364328, dphi_k_st: -0.16553517729079437, dphi_a_st: 0.006316404798377319, dphi_a_sw: 0.0350256723234087, bias: -0.4119481217412425}
      swing_ankle: {phi_a_sw: -0.048976861220201104, dphi_a_sw: 0.033808914733644155, bias: -0.05417380396151628}
      hip_adduction: {phi_a_st: 0.06480121333722891, dphi_a_st: 0.02637037831148686, phi_roll: -0.028519438196295117, phi_yaw: -0.09298464959499018, phi_add: 0.0955090174571327, dphi_roll: 0.25730051851922775, dphi_yaw: 0.05828719350464347, dphi_add: 0.03360632167257085, bias: 0.1789809624742032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262687624919861, inter_leg: 1.1336448523237213, stance_knee: 0.9852666538635768, swing_knee: 1.0532208991911836, stance_ankle: 0.9983921875419874, swing_ankle: 0.977098929166097, hip_adduction: 1.0247555852064456}
    pd_gains:
      upper_body: {kp: 36.85833083242737, kd: 1.0915665558338454}
      inter_leg: {kp: 28.076583205467717, kd: 0.27497451799650935}
      stance_knee: {kp: 39.61997583164205, kd: 1.2633087807212715}
      swing_knee: {kp: 2.6839240901613657, kd: 0.07934440655613557}
      stance_ankle: {kp: 34.45787772344263, kd: 0.46854032991417155}
      swing_ankle: {kp: 6.684833288027883, kd: 0.4536026283377985}
      hip_adduction: {kp: 15.583741198964862, kd: 1.11018181673978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1337109064154867, phi_a_st: 0.09016149297574438, dphi_b: -0.1204473651778114, dphi_k_st: 0.07244976951646392, dphi_k_sw: 0.10726556689120169, dphi_a_st: -0.11839514169641319, bias: -0.21915838799186146}
      inter_leg: {phi_t_st: 0.14040100911610157, phi_il: 0.08441374842865362, phi_k_st: 0.014363636882561214, phi_k_sw: -0.06342730460540043, phi_a_st: 0.01597501946894302, dphi_il: -0.241783474785988, bias: 0.711921542839532}
      stance_knee: {phi_k_st: -0.1374013306408429, dphi_k_st: 0.010200463922397453, bias: 0.12472491844977593}
      swing_knee: {phi_k_sw: 0.07183675646651547, dphi_k_sw: -0.07057506352893513, bias: -0.07513640123997149}
      stance_ankle: {phi_b: -0.0008189292301622971, phi_k_st: -0.054880555112366634, phi_a_st: 0.14704066484091846, phi_a_sw: 0.14275090000847562, dphi_t_st: 0.03636732356375252, dphi_il: 0.07409825571333396, dphi_k_st: -0.1719571260634011, dphi_a_st: 0.0052731309843374674, dphi_a_sw: 0.05394386706415965, bias: -0.3927287820929567}
      swing_ankle: {phi_a_sw: -0.05221761776439292, dphi_a_sw: 0.016253487689597234, bias: -0.03225948994525403}
      hip_adduction: {phi_a_st: 0.02202691005138774, dphi_a_st: 0.080501192465567, phi_roll: -0.017199632259043425, phi_yaw: -0.08659260759852994, phi_add: 0.09129167438462232, dphi_roll: 0.30098166617503447, dphi_yaw: 0.05358966999424955, dphi_add: 0.021049247758470228, bias: 0.1569434587852071}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244327146801008, inter_leg: 1.1452783023726734, stance_knee: 1.0202561200469418, swing_knee: 1.0570760820011722, stance_ankle: 1.0226264004221324, swing_ankle: 1.0006294982694337, hip_adduction: 1.0683970871688402}
    pd_gains:
      upper_body: {kp: 36.852704040951075, kd: 1.0868987991732189}
      inter_leg: {kp: 28.091112390424147, kd: 0.2515977043048314}
      stance_knee: {kp: 39.634068525267296, kd: 1.2604955398475555}
      swing_knee: {kp: 2.71917413947332, kd: 0.08298588831672077}
      stance_ankle: {kp: 34.39296258741222, kd: 0.4693999072645333}
      swing_ankle: {kp: 6.670127040499714, kd: 0.4558968619279637}
      hip_adduction: {kp: 15.581516420099074, kd: 1.0872802362214005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1460185452783763, phi_a_st: 0.08129981228730937, dphi_b: -0.1465550927548375, dphi_k_st: 0.060850941844497956, dphi_k_sw: 0.09880856098850578, dphi_a_st: -0.08447899777094635, bias: -0.2214977231966345}
      inter_leg: {phi_t_st: 0.15845729094500793, phi_il: 0.05749370248588335, phi_k_st: 0.011714927938394504, phi_k_sw: -0.05522828176192229, phi_a_st: -0.0019467584333049718, dphi_il: -0.24242599665048978, bias: 0.7451529398620051}
      stance_knee: {phi_k_st: -0.1149450344936818, dphi_k_st: 0.0437420142235822, bias: 0.1035169373725173}
      swing_knee: {phi_k_sw: 0.06920219776365945, dphi_k_sw: -0.03945466744138487, bias: -0.09389810825736726}
      stance_ankle: {phi_b: -0.040364840317020916, phi_k_st: -0.05584880184886433, phi_a_st: 0.15085132156115152, phi_a_sw: 0.12418767561877399, dphi_t_st: 0.03928599244961579, dphi_il: 0.06880799403315382, dphi_k_st: -0.1500157317177083, dphi_a_st: 0.010965259379347688, dphi_a_sw: 0.03444794507218023, bias: -0.4027098490580072}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.06518383818127897, bias: -0.022006006239159676}
      hip_adduction: {phi_a_st: 0.028069573291239016, dphi_a_st: 0.13296387952501046, phi_roll: -0.03558357993689038, phi_yaw: -0.09377490844447514, phi_add: 0.10937005260600606, dphi_roll: 0.25984689541691136, dphi_yaw: 0.06092008069382684, dphi_add: 0.06684901516432568, bias: 0.1738234764854783}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8980882149542904, inter_leg: 1.1203111564314805, stance_knee: 0.991432329580589, swing_knee: 1.0625850192342707, stance_ankle: 0.9666804910713915, swing_ankle: 0.977098929166097, hip_adduction: 1.0247555852064456}
    pd_gains:
      upper_body: {kp: 36.85207359506437, kd: 1.0434706034537373}
      inter_leg: {kp: 28.102334227243773, kd: 0.2598308054873341}
      stance_knee: {kp: 39.653278062207036, kd: 1.2633087807212715}
      swing_knee: {kp: 2.677221455576223, kd: 0.09607387389226078}
      stance_ankle: {kp: 34.43876412446676, kd: 0.46854032991417155}
      swing_ankle: {kp: 6.673500952600444, kd: 0.4427845800702405}
      hip_adduction: {kp: 15.585828030041586, kd: 1.0796363961284856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1388539842675872, phi_a_st: 0.08660300047742085, dphi_b: -0.13503666007551304, dphi_k_st: 0.05893830039944594, dphi_k_sw: 0.11247683217246837, dphi_a_st: -0.12493019176249616, bias: -0.2217316750620852}
      inter_leg: {phi_t_st: 0.19412770892291767, phi_il: 0.054668977645072864, phi_k_st: 0.02673815908472324, phi_k_sw: -0.06899698019989108, phi_a_st: 0.01597501946894302, dphi_il: -0.28132413228694836, bias: 0.711921542839532}
      stance_knee: {phi_k_st: -0.1374013306408429, dphi_k_st: 0.010200463922397453, bias: 0.11995171936792591}
      swing_knee: {phi_k_sw: 0.07183675646651547, dphi_k_sw: -0.0941863898169469, bias: -0.07513640123997149}
      stance_ankle: {phi_b: -0.032264098314477, phi_k_st: -0.05387529948460164, phi_a_st: 0.14704066484091846, phi_a_sw: 0.11191097306435326, dphi_t_st: 0.03636732356375252, dphi_il: 0.07409825571333396, dphi_k_st: -0.1719571260634011, dphi_a_st: 0.0052731309843374674, dphi_a_sw: 0.05394386706415965, bias: -0.4200980886437491}
      swing_ankle: {phi_a_sw: -0.04738911873786819, dphi_a_sw: 0.016253487689597234, bias: -0.007806550181605781}
      hip_adduction: {phi_a_st: 0.01930773170156217, dphi_a_st: 0.03123647314970071, phi_roll: -0.020727360803791936, phi_yaw: -0.07246663315599787, phi_add: 0.09129167438462232, dphi_roll: 0.3026642766124881, dphi_yaw: 0.05358966999424955, dphi_add: 0.0647920591488257, bias: 0.16623428595750253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489206533557353, inter_leg: 1.1258379894225115, stance_knee: 1.0000761326746939, swing_knee: 1.0666503263230633, stance_ankle: 1.0020682435274528, swing_ankle: 1.0003960299402068, hip_adduction: 0.9802288547709405}
    pd_gains:
      upper_body: {kp: 36.85312958355206, kd: 1.0434990410647993}
      inter_leg: {kp: 28.104939065731532, kd: 0.2578877213383596}
      stance_knee: {kp: 39.64701952707851, kd: 1.259117956086316}
      swing_knee: {kp: 2.7010975656156386, kd: 0.09239402014283124}
      stance_ankle: {kp: 34.440292869548, kd: 0.45683713285561345}
      swing_ankle: {kp: 6.675078745325384, kd: 0.45826940052085824}
      hip_adduction: {kp: 15.5855653562708, kd: 1.102911606162565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15559138117923266, phi_a_st: 0.08635499977709386, dphi_b: -0.13179332005652034, dphi_k_st: 0.0583456014602476, dphi_k_sw: 0.11326227238342898, dphi_a_st: -0.07726279196030963, bias: -0.2231608524044679}
      inter_leg: {phi_t_st: 0.14490581089009022, phi_il: 0.0502614271720159, phi_k_st: 0.021461774671584957, phi_k_sw: -0.07429581906403539, phi_a_st: 0.007469247706206297, dphi_il: -0.2601641341998568, bias: 0.7179866080315949}
      stance_knee: {phi_k_st: -0.1153093862319492, dphi_k_st: 0.03827963632270697, bias: 0.14261542837868357}
      swing_knee: {phi_k_sw: 0.10167512783705832, dphi_k_sw: -0.08114575993919883, bias: -0.09385089942796698}
      stance_ankle: {phi_b: -0.03364568416336879, phi_k_st: -0.05658447297488339, phi_a_st: 0.17255321671964666, phi_a_sw: 0.11626806446825337, dphi_t_st: 0.053020940313865964, dphi_il: 0.07763409474125381, dphi_k_st: -0.174808549267321, dphi_a_st: -0.016730040210012835, dphi_a_sw: 0.06207554342386007, bias: -0.4173002637729053}
      swing_ankle: {phi_a_sw: -0.044139382780455746, dphi_a_sw: 0.06155295229732491, bias: -0.014025837991674605}
      hip_adduction: {phi_a_st: 0.017211810671042937, dphi_a_st: 0.04063138499738794, phi_roll: -0.020019522057607347, phi_yaw: -0.07812180068245424, phi_add: 0.10810797424789116, dphi_roll: 0.31209890603557483, dphi_yaw: 0.07124153890544886, dphi_add: 0.010882448744864513, bias: 0.17203798165986253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9510882865178628, inter_leg: 1.132396124335757, stance_knee: 1.009801537350265, swing_knee: 1.0592375625802002, stance_ankle: 0.9746274942526786, swing_ankle: 0.9736853577437782, hip_adduction: 1.0108346052996342}
    pd_gains:
      upper_body: {kp: 36.84299743673823, kd: 1.103788211824661}
      inter_leg: {kp: 28.070753601770537, kd: 0.24742747777785223}
      stance_knee: {kp: 39.64274331210866, kd: 1.2846964410231865}
      swing_knee: {kp: 2.7123815455417475, kd: 0.053299855697717974}
      stance_ankle: {kp: 34.44233069840629, kd: 0.4383404905661483}
      swing_ankle: {kp: 6.6878669910472865, kd: 0.4222282492833056}
      hip_adduction: {kp: 15.61682512014882, kd: 1.0919585493036852}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14523184446397563, phi_a_st: 0.060486080136807875, dphi_b: -0.14015206871693858, dphi_k_st: 0.06867408426220646, dphi_k_sw: 0.10481838900183856, dphi_a_st: -0.09484338764622902, bias: -0.2408177056448602}
      inter_leg: {phi_t_st: 0.13531619182200152, phi_il: 0.07462084945065393, phi_k_st: 0.034441539108601954, phi_k_sw: -0.07656358226657206, phi_a_st: 0.03096466469272706, dphi_il: -0.24447580155702764, bias: 0.7249291338410986}
      stance_knee: {phi_k_st: -0.12554055816912463, dphi_k_st: 0.039784399044077816, bias: 0.13253874559165127}
      swing_knee: {phi_k_sw: 0.09109488680543053, dphi_k_sw: -0.08953522605688835, bias: -0.08276661672533568}
      stance_ankle: {phi_b: -0.041739405614163824, phi_k_st: -0.06824804952022244, phi_a_st: 0.16424988520358272, phi_a_sw: 0.12545006168036044, dphi_t_st: 0.029670822656319203, dphi_il: 0.05395721300833785, dphi_k_st: -0.16770970393322537, dphi_a_st: -0.005206039451731398, dphi_a_sw: 0.04502125831603535, bias: -0.3969497209388073}
      swing_ankle: {phi_a_sw: -0.10247944284041122, dphi_a_sw: 0.05018105278663047, bias: -0.0262408669352159}
      hip_adduction: {phi_a_st: 0.06996571796877625, dphi_a_st: 0.06527168579568857, phi_roll: -0.01332910546818009, phi_yaw: -0.07027509286933994, phi_add: 0.09776173601418717, dphi_roll: 0.2841858487857861, dphi_yaw: 0.05974935670595345, dphi_add: 0.035595295779117186, bias: 0.16670302119781205}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9317069594772255, inter_leg: 1.1495647380290168, stance_knee: 1.0363564684462485, swing_knee: 1.0714698430445875, stance_ankle: 0.9641928134525601, swing_ankle: 0.9902175257554002, hip_adduction: 1.0147216970560113}
    pd_gains:
      upper_body: {kp: 36.83834985515373, kd: 1.0905986832310774}
      inter_leg: {kp: 28.07236537274482, kd: 0.2435394712539104}
      stance_knee: {kp: 39.63746266178254, kd: 1.268411019146542}
      swing_knee: {kp: 2.6743714299560346, kd: 0.06447150750831795}
      stance_ankle: {kp: 34.43560669828648, kd: 0.46429833761140177}
      swing_ankle: {kp: 6.703749011977532, kd: 0.4566979957352902}
      hip_adduction: {kp: 15.583647236253924, kd: 1.0830454223626145}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11767528195729951, phi_a_st: 0.07950621775481717, dphi_b: -0.1162189033929237, dphi_k_st: 0.07385668951131769, dphi_k_sw: 0.09974283721077006, dphi_a_st: -0.09777797292747033, bias: -0.21753005273904247}
      inter_leg: {phi_t_st: 0.13885266058457935, phi_il: 0.0851840435660203, phi_k_st: 0.019939575372519197, phi_k_sw: -0.07641379045385217, phi_a_st: 0.02197047207011656, dphi_il: -0.2818194683609225, bias: 0.7145856931953602}
      stance_knee: {phi_k_st: -0.10614190865517151, dphi_k_st: 0.004366677766036497, bias: 0.1046869365968775}
      swing_knee: {phi_k_sw: 0.09070156366488505, dphi_k_sw: -0.011009554244860291, bias: -0.09648028782416476}
      stance_ankle: {phi_b: -0.030112161030294928, phi_k_st: -0.0680965215107897, phi_a_st: 0.15542043219758708, phi_a_sw: 0.11037875562434886, dphi_t_st: 0.026257876225707952, dphi_il: 0.06519803566394439, dphi_k_st: -0.187795867638635, dphi_a_st: -0.01084392786989263, dphi_a_sw: 0.039841943830080946, bias: -0.42056878795072844}
      swing_ankle: {phi_a_sw: -0.061945058446633595, dphi_a_sw: 0.04931663315689429, bias: -0.028987178847721874}
      hip_adduction: {phi_a_st: 0.06500554203082917, dphi_a_st: 0.08229254299206173, phi_roll: -0.021447439934050006, phi_yaw: -0.08739658992352932, phi_add: 0.09596883918055606, dphi_roll: 0.2691522416715331, dphi_yaw: 0.05530714771990651, dphi_add: 0.001680878529246853, bias: 0.16810036980692364}

winners:
  {}
winner_tournament_mean:
  {}
checksum: fb5e4d1435998656
