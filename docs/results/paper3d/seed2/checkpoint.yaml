lrwalk_checkpoint: 1
config_hash: ca7e692ce6d41d11
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 245
generation: 245
evaluations: 36750
generation_rows: 245
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177]
previous_elite_fitness: []
elite_generation: [195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244]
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
    learning_rates: {upper_body: 0.9728931718810316, inter_leg: 1.1460287835279366, stance_knee: 0.9778204603330387, swing_knee: 1.058858457982681, stance_ankle: 1.001576207752987, swing_ankle: 0.9974606485725324, hip_adduction: 1.0039749634821635}
    pd_gains:
      upper_body: {kp: 36.83217375071472, kd: 1.0839166975033754}
      inter_leg: {kp: 28.072288403845658, kd: 0.254481135467318}
      stance_knee: {kp: 39.639967124312705, kd: 1.2676569297131797}
      swing_knee: {kp: 2.6800896591384697, kd: 0.09062352641713133}
      stance_ankle: {kp: 34.44417081700645, kd: 0.472670553206248}
      swing_ankle: {kp: 6.674174786178118, kd: 0.45240233573241934}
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
      upper_body: {phi_b: 0.10921538474231951, phi_a_st: 0.07939702026265769, dphi_b: -0.14288454983922563, dphi_k_st: 0.07720638465015965, dphi_k_sw: 0.11273481176423247, dphi_a_st: -0.08769002012488346, bias: -0.250449257342779}
      inter_leg: {phi_t_st: 0.16578560778258417, phi_il: 0.05703512679280914, phi_k_st: 0.03313747024817675, phi_k_sw: -0.06866338669880398, phi_a_st: -0.0006484391219234572, dphi_il: -0.24937641675278774, bias: 0.7186721199090125}
      stance_knee: {phi_k_st: -0.11434397954895992, dphi_k_st: 0.07415163583173733, bias: 0.11952151536862947}
      swing_knee: {phi_k_sw: 0.12489568529074901, dphi_k_sw: -0.09185422606915467, bias: -0.0826274771154783}
      stance_ankle: {phi_b: -0.01431044341880992, phi_k_st: -0.08687980101447557, phi_a_st: 0.15757158571638316, phi_a_sw: 0.11706212668764968, dphi_t_st: 0.038183682985890886, dphi_il: 0.07334793206404713, dphi_k_st: -0.16648517343068847, dphi_a_st: -0.006707355046526753, dphi_a_sw: 0.06261435038073905, bias: -0.4038711147509675}
      swing_ankle: {phi_a_sw: -0.10523694802522489, dphi_a_sw: 0.05555813299892323, bias: -0.01827478529170167}
      hip_adduction: {phi_a_st: 0.053540515745488085, dphi_a_st: 0.027247791614607192, phi_roll: -0.030847387549782848, phi_yaw: -0.08977549009608535, phi_add: 0.1036558970416598, dphi_roll: 0.3040573131187461, dphi_yaw: 0.07463483345117297, dphi_add: 0.015545298291058652, bias: 0.16555481981311543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352409153805441, inter_leg: 1.1149344831197658, stance_knee: 1.0104404639283924, swing_knee: 1.055628155512243, stance_ankle: 0.9686546623274729, swing_ankle: 0.9753168585714007, hip_adduction: 1.0072194480803554}
    pd_gains:
      upper_body: {kp: 36.85184741177133, kd: 1.089307070389503}
      inter_leg: {kp: 28.09989390137877, kd: 0.25728175409729503}
      stance_knee: {kp: 39.62912643611744, kd: 1.2720721082833535}
      swing_knee: {kp: 2.70533708355282, kd: 0.07148298668237923}
      stance_ankle: {kp: 34.42476681363846, kd: 0.42335085412120066}
      swing_ankle: {kp: 6.699997880059089, kd: 0.4298075705480801}
      hip_adduction: {kp: 15.562454388466392, kd: 1.0631195814915682}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13342444437014422, phi_a_st: 0.08512895682246033, dphi_b: -0.15339758167269224, dphi_k_st: 0.07622621139471983, dphi_k_sw: 0.08457772421439799, dphi_a_st: -0.058301258976332315, bias: -0.2226618220233098}
      inter_leg: {phi_t_st: 0.12619845108000083, phi_il: 0.08006328127840096, phi_k_st: 0.017110621619789487, phi_k_sw: -0.07284937837932075, phi_a_st: 0.019325568161180005, dphi_il: -0.2431115036759008, bias: 0.7190932956353523}
      stance_knee: {phi_k_st: -0.13296379302177594, dphi_k_st: 0.035274941974093164, bias: 0.12574123949894128}
      swing_knee: {phi_k_sw: 0.08414660320140131, dphi_k_sw: -0.08215432600336456, bias: -0.09921673877122554}
      stance_ankle: {phi_b: -0.04016078161727494, phi_k_st: -0.06950450811956352, phi_a_st: 0.14840236783681346, phi_a_sw: 0.13797716906000426, dphi_t_st: 0.042510565911054767, dphi_il: 0.06396007045536704, dphi_k_st: -0.15107423392307276, dphi_a_st: -0.02511569071271324, dphi_a_sw: 0.03392850187652398, bias: -0.4122339195712007}
      swing_ankle: {phi_a_sw: -0.050951079858696235, dphi_a_sw: 0.04145524042785036, bias: -0.02191138979698825}
      hip_adduction: {phi_a_st: 0.02699122463284548, dphi_a_st: 0.06381403114617859, phi_roll: -0.02465777352009272, phi_yaw: -0.10467689206885768, phi_add: 0.10857022288062217, dphi_roll: 0.2954512764409474, dphi_yaw: 0.055928526426829564, dphi_add: 0.03809704881031854, bias: 0.17846950198619443}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373914563061048, inter_leg: 1.119691350480674, stance_knee: 0.9942904324842973, swing_knee: 1.0243843769482117, stance_ankle: 0.9937938813388031, swing_ankle: 0.9909025732757141, hip_adduction: 1.0012247650392425}
    pd_gains:
      upper_body: {kp: 36.86562651385265, kd: 1.0877824775447953}
      inter_leg: {kp: 28.08654688834667, kd: 0.25621438873481617}
      stance_knee: {kp: 39.609242619580506, kd: 1.2790260445373989}
      swing_knee: {kp: 2.6994093877132737, kd: 0.07686934525208372}
      stance_ankle: {kp: 34.41422512102968, kd: 0.4201586381217196}
      swing_ankle: {kp: 6.670291103995066, kd: 0.46210687045103815}
      hip_adduction: {kp: 15.572848634928013, kd: 1.091013372238132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11150426493951983, phi_a_st: 0.09030604059845225, dphi_b: -0.14185081747855577, dphi_k_st: 0.06911681874923324, dphi_k_sw: 0.07959149145736244, dphi_a_st: -0.05938248936153687, bias: -0.22501983638765896}
      inter_leg: {phi_t_st: 0.14711218744588023, phi_il: 0.050607880538948186, phi_k_st: -0.0010115310735751438, phi_k_sw: -0.07412232660664847, phi_a_st: 0.022546465091906283, dphi_il: -0.24951095774426535, bias: 0.7162708272128102}
      stance_knee: {phi_k_st: -0.12365906697058175, dphi_k_st: 0.035051440735866475, bias: 0.14208144058008418}
      swing_knee: {phi_k_sw: 0.09213967027336167, dphi_k_sw: -0.010795765120904374, bias: -0.07025524371627748}
      stance_ankle: {phi_b: -0.04420718595654775, phi_k_st: -0.055449825396159697, phi_a_st: 0.15244727336178157, phi_a_sw: 0.1274045298427641, dphi_t_st: 0.03355869833050997, dphi_il: 0.06892328019403478, dphi_k_st: -0.18035538600889972, dphi_a_st: -0.006603178487948946, dphi_a_sw: 0.05438734073205884, bias: -0.44009251926973875}
      swing_ankle: {phi_a_sw: -0.04747545315036158, dphi_a_sw: 0.06828326495447326, bias: -0.02576346431542759}
      hip_adduction: {phi_a_st: 0.013075560315267054, dphi_a_st: 0.07293998267968778, phi_roll: -0.024675629774059973, phi_yaw: -0.06697950319778939, phi_add: 0.08535535898666506, dphi_roll: 0.2529897979302403, dphi_yaw: 0.05836894605196269, dphi_add: 0.06519614648614111, bias: 0.16992059574139687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9596497456963071, inter_leg: 1.107525168297726, stance_knee: 0.9730196984310087, swing_knee: 1.048158937597555, stance_ankle: 0.9899344443284415, swing_ankle: 0.9744940874889904, hip_adduction: 1.023251620244702}
    pd_gains:
      upper_body: {kp: 36.85567834418534, kd: 1.089453798731008}
      inter_leg: {kp: 28.028572845830528, kd: 0.2445688022086591}
      stance_knee: {kp: 39.632164780480295, kd: 1.291365506553213}
      swing_knee: {kp: 2.7023487871133973, kd: 0.06859771633157757}
      stance_ankle: {kp: 34.42828739892198, kd: 0.4627070177666153}
      swing_ankle: {kp: 6.7072910798884084, kd: 0.41351223269488135}
      hip_adduction: {kp: 15.600322918504682, kd: 1.1050518409807277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14830006860075343, phi_a_st: 0.051181377306767376, dphi_b: -0.16094009058034117, dphi_k_st: 0.06185113287490601, dphi_k_sw: 0.10472305444448557, dphi_a_st: -0.06991947582220814, bias: -0.23036779326576554}
      inter_leg: {phi_t_st: 0.13227873917034436, phi_il: 0.048949319979601835, phi_k_st: 0.01087064160490808, phi_k_sw: -0.040224710341401106, phi_a_st: 0.014750688451661251, dphi_il: -0.2392366467764312, bias: 0.7055530831576828}
      stance_knee: {phi_k_st: -0.11694509252471078, dphi_k_st: 0.04672278011446456, bias: 0.11381734360798697}
      swing_knee: {phi_k_sw: 0.09345113712859346, dphi_k_sw: -0.07488559332790101, bias: -0.12258504328971456}
      stance_ankle: {phi_b: -0.034773359520857625, phi_k_st: -0.06613086993963849, phi_a_st: 0.18059158459390195, phi_a_sw: 0.13202481878967007, dphi_t_st: 0.036868452633321766, dphi_il: 0.0859157662695387, dphi_k_st: -0.1635535936657929, dphi_a_st: -0.02953385369634594, dphi_a_sw: 0.03778251780390371, bias: -0.4021629791771185}
      swing_ankle: {phi_a_sw: -0.10607403274403329, dphi_a_sw: 0.07595077847568052, bias: -0.020543236341503606}
      hip_adduction: {phi_a_st: 0.07457270603396067, dphi_a_st: 0.05908268635286933, phi_roll: -0.007221798287480283, phi_yaw: -0.07631659689563844, phi_add: 0.04828512735959056, dphi_roll: 0.29055838587535976, dphi_yaw: 0.06466927670744492, dphi_add: 0.0412435177743789, bias: 0.17102096290699362}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619589269147973, inter_leg: 1.1452783023726734, stance_knee: 1.0202561200469418, swing_knee: 1.0463768236049404, stance_ankle: 0.9671979083359833, swing_ankle: 0.9710794308373191, hip_adduction: 1.0683970871688402}
    pd_gains:
      upper_body: {kp: 36.85689910188135, kd: 1.073154559466189}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.64733677597884, kd: 1.2722769005596866}
      swing_knee: {kp: 2.684537995488701, kd: 0.08298588831672077}
      stance_ankle: {kp: 34.39296258741222, kd: 0.4226159140013736}
      swing_ankle: {kp: 6.706155141827395, kd: 0.4455434963005265}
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
      upper_body: {phi_b: 0.14778389439944745, phi_a_st: 0.09621470993909655, dphi_b: -0.1469115284340876, dphi_k_st: 0.0990499704146343, dphi_k_sw: 0.09880856098850578, dphi_a_st: -0.12614044637544605, bias: -0.2214977231966345}
      inter_leg: {phi_t_st: 0.15845729094500793, phi_il: 0.057874995708287864, phi_k_st: 0.011714927938394504, phi_k_sw: -0.05758817248096892, phi_a_st: 0.01838151935211377, dphi_il: -0.2489214268124876, bias: 0.7451529398620051}
      stance_knee: {phi_k_st: -0.1323131470376879, dphi_k_st: 0.02431833360313355, bias: 0.1035169373725173}
      swing_knee: {phi_k_sw: 0.07354926567671334, dphi_k_sw: -0.03945466744138487, bias: -0.10470631700949516}
      stance_ankle: {phi_b: -0.038118398263613365, phi_k_st: -0.063024717517099, phi_a_st: 0.1954105469570285, phi_a_sw: 0.1384449253572061, dphi_t_st: 0.03928599244961579, dphi_il: 0.06880799403315382, dphi_k_st: -0.1500157317177083, dphi_a_st: -0.019060734032076337, dphi_a_sw: 0.03444794507218023, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.04498299906926414, bias: -0.022006006239159676}
      hip_adduction: {phi_a_st: 0.028069573291239016, dphi_a_st: 0.04818630022983314, phi_roll: -0.02866672503536615, phi_yaw: -0.09377490844447514, phi_add: 0.10937005260600606, dphi_roll: 0.25984689541691136, dphi_yaw: 0.08188006436695486, dphi_add: 0.06684901516432568, bias: 0.18625914810250147}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.962618157439867, inter_leg: 1.1323917872908238, stance_knee: 0.998666494981021, swing_knee: 1.0542771575236272, stance_ankle: 0.9676269986893845, swing_ankle: 0.9791610034218013, hip_adduction: 1.025221067773683}
    pd_gains:
      upper_body: {kp: 36.867626538324124, kd: 1.0225801399728878}
      inter_leg: {kp: 28.009203368510704, kd: 0.24297126205954778}
      stance_knee: {kp: 39.62176754859985, kd: 1.2720388520417787}
      swing_knee: {kp: 2.711714329739584, kd: 0.046819309276760465}
      stance_ankle: {kp: 34.392471487037355, kd: 0.42278324648251514}
      swing_ankle: {kp: 6.687135560420746, kd: 0.4119193517548601}
      hip_adduction: {kp: 15.615644094493085, kd: 1.1013127405426195}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10540329286192118, phi_a_st: 0.08945454035151416, dphi_b: -0.16043406370910587, dphi_k_st: 0.07675722580104907, dphi_k_sw: 0.09960172099829957, dphi_a_st: -0.07127175743003304, bias: -0.24515539646799403}
      inter_leg: {phi_t_st: 0.14503196632015308, phi_il: 0.04530131602896984, phi_k_st: 0.01697872133575857, phi_k_sw: -0.04477317334121469, phi_a_st: 0.01738623015134237, dphi_il: -0.24774339543767512, bias: 0.7062179216224137}
      stance_knee: {phi_k_st: -0.13904033553900091, dphi_k_st: 0.04009611325963952, bias: 0.10482901117213693}
      swing_knee: {phi_k_sw: 0.08548855010580574, dphi_k_sw: -0.007159979139294734, bias: -0.08161637361701446}
      stance_ankle: {phi_b: -0.027060699689516382, phi_k_st: -0.06608065361992574, phi_a_st: 0.16996811409709114, phi_a_sw: 0.12475945655168838, dphi_t_st: 0.04246103820461211, dphi_il: 0.07169646857010809, dphi_k_st: -0.147270569631163, dphi_a_st: -0.0008419527865453835, dphi_a_sw: 0.0455210427215561, bias: -0.41540094667012817}
      swing_ankle: {phi_a_sw: -0.07732370258483716, dphi_a_sw: 0.05642321990922612, bias: -0.0384896403117521}
      hip_adduction: {phi_a_st: 0.05059522337250176, dphi_a_st: 0.057378176998093736, phi_roll: -0.015214729995749476, phi_yaw: -0.07369162402876886, phi_add: 0.0535457017616887, dphi_roll: 0.255146421175167, dphi_yaw: 0.04070241678037289, dphi_add: 0.05887859746420017, bias: 0.17045838404265215}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9864891237379103, inter_leg: 1.1478275125686197, stance_knee: 0.9913554661904375, swing_knee: 1.0841086761581957, stance_ankle: 0.9789841211332485, swing_ankle: 0.9822780204674956, hip_adduction: 1.0046053617341784}
    pd_gains:
      upper_body: {kp: 36.841452801881765, kd: 1.0840966794536209}
      inter_leg: {kp: 28.038932230795393, kd: 0.268240126023248}
      stance_knee: {kp: 39.655496721495375, kd: 1.2737059792000867}
      swing_knee: {kp: 2.7013757165869516, kd: 0.07161028108598949}
      stance_ankle: {kp: 34.42066194952926, kd: 0.45397623499349415}
      swing_ankle: {kp: 6.669888927086298, kd: 0.422471087422741}
      hip_adduction: {kp: 15.575470050728532, kd: 1.0799769441256806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13529940084298195, phi_a_st: 0.08570228091047251, dphi_b: -0.14518072740943969, dphi_k_st: 0.08531591466787944, dphi_k_sw: 0.09924789437562215, dphi_a_st: -0.08787108200808644, bias: -0.2184860341517233}
      inter_leg: {phi_t_st: 0.14758062794854288, phi_il: 0.06365854288674264, phi_k_st: 0.020852417686122365, phi_k_sw: -0.0740551384007658, phi_a_st: -0.00034803137844207407, dphi_il: -0.24730466182193192, bias: 0.7120237631970318}
      stance_knee: {phi_k_st: -0.12189915634102609, dphi_k_st: 0.026161289627630632, bias: 0.10485157170386453}
      swing_knee: {phi_k_sw: 0.05288774511312995, dphi_k_sw: -0.018564873745677272, bias: -0.11145592346390878}
      stance_ankle: {phi_b: -0.04228590706913362, phi_k_st: -0.06110953995734787, phi_a_st: 0.17023814893631412, phi_a_sw: 0.1251024974200482, dphi_t_st: 0.05466748795889577, dphi_il: 0.0618654578529627, dphi_k_st: -0.16478627119489925, dphi_a_st: 0.007488055966443216, dphi_a_sw: 0.017299250559125425, bias: -0.4130760047640939}
      swing_ankle: {phi_a_sw: -0.060610881605237636, dphi_a_sw: 0.051820330562177865, bias: -0.04170683294031266}
      hip_adduction: {phi_a_st: 0.06859202292685768, dphi_a_st: 0.06536006097470715, phi_roll: -0.02139166372553033, phi_yaw: -0.10138010238829509, phi_add: 0.08379749136644628, dphi_roll: 0.30503050960316125, dphi_yaw: 0.06187432512936728, dphi_add: 0.05582268063089206, bias: 0.19268575123603404}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964365164426357, inter_leg: 1.1339633871166628, stance_knee: 0.9914173006362348, swing_knee: 1.0603378307468163, stance_ankle: 0.9884906905821284, swing_ankle: 0.9736288093923735, hip_adduction: 1.0170483128808565}
    pd_gains:
      upper_body: {kp: 36.87053728989144, kd: 1.0855968041035609}
      inter_leg: {kp: 28.04220243334688, kd: 0.2729868463950769}
      stance_knee: {kp: 39.635930102457706, kd: 1.2598920966262064}
      swing_knee: {kp: 2.708827061410052, kd: 0.04677001452095004}
      stance_ankle: {kp: 34.4448670077138, kd: 0.42513292867614566}
      swing_ankle: {kp: 6.671462736716613, kd: 0.41826750041828226}
      hip_adduction: {kp: 15.591694597175271, kd: 1.0786623151737544}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09124642525677402, phi_a_st: 0.06450258872007822, dphi_b: -0.146490079412468, dphi_k_st: 0.07483697731104162, dphi_k_sw: 0.10138971040186107, dphi_a_st: -0.06915595408559284, bias: -0.2241188000973353}
      inter_leg: {phi_t_st: 0.13934534624790162, phi_il: 0.058057979995942505, phi_k_st: 0.007115055009469535, phi_k_sw: -0.05421193197852374, phi_a_st: 0.015241619446350689, dphi_il: -0.2499030868202806, bias: 0.706184658291621}
      stance_knee: {phi_k_st: -0.12757848054300067, dphi_k_st: 0.039617757599749004, bias: 0.11156180238257132}
      swing_knee: {phi_k_sw: 0.07233886378883526, dphi_k_sw: -0.021202823264064644, bias: -0.11951416567618975}
      stance_ankle: {phi_b: -0.04082944359137099, phi_k_st: -0.06657176714332123, phi_a_st: 0.17587026292597907, phi_a_sw: 0.13387461725305339, dphi_t_st: 0.03591650551287911, dphi_il: 0.040796231840432295, dphi_k_st: -0.14961722115760787, dphi_a_st: 0.018700084264233304, dphi_a_sw: 0.0308189607828116, bias: -0.40267307856548995}
      swing_ankle: {phi_a_sw: -0.1027934440360222, dphi_a_sw: 0.06885164097574681, bias: -0.047617840610401335}
      hip_adduction: {phi_a_st: 0.02959011223857103, dphi_a_st: 0.054184932925626275, phi_roll: -0.006870811117414577, phi_yaw: -0.08585775461731944, phi_add: 0.0502568734329633, dphi_roll: 0.2926687276808851, dphi_yaw: 0.07298345160225032, dphi_add: 0.004354856016627169, bias: 0.17894318205372853}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9442823721351215, inter_leg: 1.1203111564314805, stance_knee: 0.991432329580589, swing_knee: 1.0625850192342707, stance_ankle: 1.0000480613683607, swing_ankle: 0.9889232126563243, hip_adduction: 0.9862842852857956}
    pd_gains:
      upper_body: {kp: 36.85207359506437, kd: 1.0434706034537373}
      inter_leg: {kp: 28.102334227243773, kd: 0.2598308054873341}
      stance_knee: {kp: 39.646139433645466, kd: 1.2649168626810283}
      swing_knee: {kp: 2.6995861271925596, kd: 0.09607387389226078}
      stance_ankle: {kp: 34.43876412446676, kd: 0.460993600317831}
      swing_ankle: {kp: 6.678395420114932, kd: 0.44806823757109604}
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
      upper_body: {phi_b: 0.152725268048176, phi_a_st: 0.08660300047742085, dphi_b: -0.13503666007551304, dphi_k_st: 0.05893830039944594, dphi_k_sw: 0.11247683217246837, dphi_a_st: -0.07437192576573963, bias: -0.2217316750620852}
      inter_leg: {phi_t_st: 0.14832384108061852, phi_il: 0.054668977645072864, phi_k_st: 0.02673815908472324, phi_k_sw: -0.06899698019989108, phi_a_st: 0.003032905755848554, dphi_il: -0.2590951696369225, bias: 0.7235024893210985}
      stance_knee: {phi_k_st: -0.11802150221891027, dphi_k_st: 0.036814771196851975, bias: 0.14459427515767176}
      swing_knee: {phi_k_sw: 0.09328910645157415, dphi_k_sw: -0.08314043483395342, bias: -0.09196041787787547}
      stance_ankle: {phi_b: -0.032264098314477, phi_k_st: -0.059753346209976826, phi_a_st: 0.16852410069111462, phi_a_sw: 0.11191097306435326, dphi_t_st: 0.05341106373850767, dphi_il: 0.07163505718082183, dphi_k_st: -0.17178872093762515, dphi_a_st: -0.01851667423412004, dphi_a_sw: 0.06126491163137763, bias: -0.4200980886437491}
      swing_ankle: {phi_a_sw: -0.04738911873786819, dphi_a_sw: 0.06388316016303239, bias: -0.014347698393542337}
      hip_adduction: {phi_a_st: 0.01930773170156217, dphi_a_st: 0.03123647314970071, phi_roll: -0.020727360803791936, phi_yaw: -0.07246663315599787, phi_add: 0.10616074276067768, dphi_roll: 0.3026642766124881, dphi_yaw: 0.06033160720393287, dphi_add: 0.014388370106822012, bias: 0.16623428595750253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9860017188391601, inter_leg: 1.1425670637239553, stance_knee: 1.011683156389986, swing_knee: 1.044539931098474, stance_ankle: 0.9648268385052802, swing_ankle: 0.9787751162856736, hip_adduction: 0.9895392023102667}
    pd_gains:
      upper_body: {kp: 36.81636794294471, kd: 1.0740544994888366}
      inter_leg: {kp: 28.03166554568607, kd: 0.24283574122324508}
      stance_knee: {kp: 39.60349032167017, kd: 1.2810055142845944}
      swing_knee: {kp: 2.690682385771905, kd: 0.0867404029928141}
      stance_ankle: {kp: 34.44377157924034, kd: 0.4454019557560934}
      swing_ankle: {kp: 6.671144351812702, kd: 0.4652775885670832}
      hip_adduction: {kp: 15.567417696881797, kd: 1.1047948020746114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11537781992295733, phi_a_st: 0.07241434077477531, dphi_b: -0.1247884429763734, dphi_k_st: 0.08071193889683594, dphi_k_sw: 0.09922484792326204, dphi_a_st: -0.07221217919412636, bias: -0.2324158441515408}
      inter_leg: {phi_t_st: 0.16885305464953426, phi_il: 0.04278339076602285, phi_k_st: 0.024198547965993543, phi_k_sw: -0.06015228917091126, phi_a_st: 0.03240746548532781, dphi_il: -0.2760369494445754, bias: 0.7090456663243737}
      stance_knee: {phi_k_st: -0.13683821118129466, dphi_k_st: 0.06890785446148542, bias: 0.1312301357986418}
      swing_knee: {phi_k_sw: 0.08053281943549298, dphi_k_sw: -0.06855382845085368, bias: -0.10878664122250328}
      stance_ankle: {phi_b: -0.005883455649351384, phi_k_st: -0.0669782518088401, phi_a_st: 0.16304346766636812, phi_a_sw: 0.13296759168434638, dphi_t_st: 0.0383201312170412, dphi_il: 0.07156190144366963, dphi_k_st: -0.12955791491004115, dphi_a_st: 0.004618816598539036, dphi_a_sw: 0.06380905981431469, bias: -0.4097296022758773}
      swing_ankle: {phi_a_sw: -0.05892779259366379, dphi_a_sw: 0.016061438400804755, bias: -0.04251967030758923}
      hip_adduction: {phi_a_st: 0.08355676963021796, dphi_a_st: 0.05065820997316506, phi_roll: -0.035716468093054614, phi_yaw: -0.08198493718625433, phi_add: 0.08864851145923847, dphi_roll: 0.2857269397090297, dphi_yaw: 0.06443851678326773, dphi_add: 0.06151708245236638, bias: 0.15693536729000324}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9445051127735993, inter_leg: 1.122370727267759, stance_knee: 0.9759496218217116, swing_knee: 1.054090876239316, stance_ankle: 0.9953500562928056, swing_ankle: 0.9655892817010467, hip_adduction: 1.0074894897432753}
    pd_gains:
      upper_body: {kp: 36.847012170107874, kd: 1.0770197363201968}
      inter_leg: {kp: 28.083750602479018, kd: 0.2530665200991131}
      stance_knee: {kp: 39.65201483374818, kd: 1.267879711770372}
      swing_knee: {kp: 2.6691382345346426, kd: 0.06413907218268726}
      stance_ankle: {kp: 34.45221517135861, kd: 0.4670083861057501}
      swing_ankle: {kp: 6.66255553200232, kd: 0.4335321882582754}
      hip_adduction: {kp: 15.586518045941968, kd: 1.0857715638815106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13012629950057122, phi_a_st: 0.08640232506680527, dphi_b: -0.11525144963311407, dphi_k_st: 0.0752055797186287, dphi_k_sw: 0.11594055092287761, dphi_a_st: -0.08112244602295417, bias: -0.21647312864719265}
      inter_leg: {phi_t_st: 0.12584865859573374, phi_il: 0.07905540671941094, phi_k_st: 0.030500676859219797, phi_k_sw: -0.07594961713726238, phi_a_st: 0.018289516107133953, dphi_il: -0.2521511289592398, bias: 0.711637524117567}
      stance_knee: {phi_k_st: -0.1222221468997664, dphi_k_st: 0.0026900813615109752, bias: 0.12118479696290124}
      swing_knee: {phi_k_sw: 0.09713951517283875, dphi_k_sw: -0.014593543671916454, bias: -0.11479448577107192}
      stance_ankle: {phi_b: -0.022379729725399138, phi_k_st: -0.054505588746939566, phi_a_st: 0.16146566944466934, phi_a_sw: 0.13985163477534582, dphi_t_st: 0.036136956833605176, dphi_il: 0.06560338545340264, dphi_k_st: -0.1792969986070579, dphi_a_st: -0.011139692360706381, dphi_a_sw: 0.057514810543779944, bias: -0.4008970103614863}
      swing_ankle: {phi_a_sw: -0.04585179535520337, dphi_a_sw: 0.0537787236059907, bias: -0.010218477018922747}
      hip_adduction: {phi_a_st: 0.06959287793289765, dphi_a_st: 0.026426567642242396, phi_roll: -0.05273130301155512, phi_yaw: -0.0910374490693059, phi_add: 0.09801033807686997, dphi_roll: 0.30133050250997145, dphi_yaw: 0.06076794890907013, dphi_add: 0.0756934383797854, bias: 0.16539574213795108}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920218068059328, inter_leg: 1.1486838642869213, stance_knee: 0.9817369551642949, swing_knee: 1.0464915639688508, stance_ankle: 0.9651629148998387, swing_ankle: 0.992911812912274, hip_adduction: 1.0111754290534618}
    pd_gains:
      upper_body: {kp: 36.82589661402037, kd: 1.08509944924538}
      inter_leg: {kp: 28.088828051726946, kd: 0.2562445800837216}
      stance_knee: {kp: 39.630892896429025, kd: 1.2706753524087417}
      swing_knee: {kp: 2.680423392745852, kd: 0.07454297366750341}
      stance_ankle: {kp: 34.448356839065276, kd: 0.4630544972029041}
      swing_ankle: {kp: 6.6981216939030785, kd: 0.44430340661356105}
      hip_adduction: {kp: 15.571069032652295, kd: 1.0977091517911948}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14959952804301163, phi_a_st: 0.0801475871247274, dphi_b: -0.1170372566576656, dphi_k_st: 0.04234530570765957, dphi_k_sw: 0.07203085143612933, dphi_a_st: -0.10062665814644174, bias: -0.21845947645761096}
      inter_leg: {phi_t_st: 0.1690702140033227, phi_il: 0.05713924593112386, phi_k_st: 0.010432326444019879, phi_k_sw: -0.05854652803934271, phi_a_st: 0.0016817884858721533, dphi_il: -0.23489802227766246, bias: 0.725129835041655}
      stance_knee: {phi_k_st: -0.11098404798852615, dphi_k_st: 0.07787310842727317, bias: 0.12062694234832846}
      swing_knee: {phi_k_sw: 0.12275944525296878, dphi_k_sw: -0.023424581678347066, bias: -0.09392888164802528}
      stance_ankle: {phi_b: -0.008261809659038012, phi_k_st: -0.06933014824099257, phi_a_st: 0.14775241989573182, phi_a_sw: 0.13591352060164205, dphi_t_st: 0.03750662328061693, dphi_il: 0.06120112570008795, dphi_k_st: -0.17125286202491208, dphi_a_st: 0.016839986853305195, dphi_a_sw: 0.03463375110033437, bias: -0.4133100521024435}
      swing_ankle: {phi_a_sw: -0.10628649922254303, dphi_a_sw: 0.03595975701096172, bias: -0.017349863524647686}
      hip_adduction: {phi_a_st: 0.03508371292629693, dphi_a_st: 0.14071118024528503, phi_roll: -0.03279428021709358, phi_yaw: -0.09520074335479936, phi_add: 0.10069739320442751, dphi_roll: 0.30171691717187754, dphi_yaw: 0.0807911561345604, dphi_add: 0.028829667091930043, bias: 0.16111898234754557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9262687624919861, inter_leg: 1.1336448523237213, stance_knee: 0.9905121807189179, swing_knee: 1.0532208991911836, stance_ankle: 0.9983921875419874, swing_ankle: 0.9959884673010136, hip_adduction: 0.9907309193256679}
    pd_gains:
      upper_body: {kp: 36.82846097145769, kd: 1.0915665558338454}
      inter_leg: {kp: 28.0710347602849, kd: 0.27497451799650935}
      stance_knee: {kp: 39.61997583164205, kd: 1.2612358924219318}
      swing_knee: {kp: 2.6839240901613657, kd: 0.07934440655613557}
      stance_ankle: {kp: 34.43255187845691, kd: 0.43853961093161875}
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
      upper_body: {phi_b: 0.1337109064154867, phi_a_st: 0.09016149297574438, dphi_b: -0.13868155614284755, dphi_k_st: 0.07244976951646392, dphi_k_sw: 0.10726556689120169, dphi_a_st: -0.11839514169641319, bias: -0.21915838799186146}
      inter_leg: {phi_t_st: 0.14040100911610157, phi_il: 0.08573332324417171, phi_k_st: 0.012667535190391044, phi_k_sw: -0.06342730460540043, phi_a_st: 0.015212087697618079, dphi_il: -0.241783474785988, bias: 0.7252815636347091}
      stance_knee: {phi_k_st: -0.12151668715807161, dphi_k_st: 0.041408948597733676, bias: 0.12472491844977593}
      swing_knee: {phi_k_sw: 0.07217316462005928, dphi_k_sw: -0.07057506352893513, bias: -0.08013507057971869}
      stance_ankle: {phi_b: -0.029636542265756377, phi_k_st: -0.054880555112366634, phi_a_st: 0.17046361822267847, phi_a_sw: 0.14275090000847562, dphi_t_st: 0.054518152293233556, dphi_il: 0.07560997740651833, dphi_k_st: -0.1644380318379954, dphi_a_st: -0.001263091453106427, dphi_a_sw: 0.04828281660274686, bias: -0.40729498862235136}
      swing_ankle: {phi_a_sw: -0.05221761776439292, dphi_a_sw: 0.06496457877302245, bias: -0.03225948994525403}
      hip_adduction: {phi_a_st: 0.01697066830275717, dphi_a_st: 0.080501192465567, phi_roll: -0.027949394933798524, phi_yaw: -0.06297453948639198, phi_add: 0.09934545757879726, dphi_roll: 0.25897322693210467, dphi_yaw: 0.05887643961333988, dphi_add: 0.021049247758470228, bias: 0.15671507937863036}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189618759729575, inter_leg: 1.1204312836531605, stance_knee: 0.9739237428810164, swing_knee: 1.0639037754362757, stance_ankle: 0.9950128871593054, swing_ankle: 0.9917095084517282, hip_adduction: 1.0196403789582669}
    pd_gains:
      upper_body: {kp: 36.84560614128768, kd: 1.0794970073431094}
      inter_leg: {kp: 28.073795613240378, kd: 0.25835892471398914}
      stance_knee: {kp: 39.65214718059079, kd: 1.261323029275671}
      swing_knee: {kp: 2.6835297962462326, kd: 0.07126190644628355}
      stance_ankle: {kp: 34.45648727829916, kd: 0.46610537246271466}
      swing_ankle: {kp: 6.685049827756548, kd: 0.45020604095583333}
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
      upper_body: {phi_b: 0.11363275497246222, phi_a_st: 0.09015650802658505, dphi_b: -0.12569358495657837, dphi_k_st: 0.08356129696926633, dphi_k_sw: 0.10348054503242606, dphi_a_st: -0.07360502879946118, bias: -0.22400509608197494}
      inter_leg: {phi_t_st: 0.14540505614999227, phi_il: 0.05089194280580019, phi_k_st: 0.028635505393091697, phi_k_sw: -0.05517580845749415, phi_a_st: -0.005807544385625667, dphi_il: -0.2714491108882797, bias: 0.714606158428335}
      stance_knee: {phi_k_st: -0.12942671594577362, dphi_k_st: 0.0072471672741416145, bias: 0.11841074916621452}
      swing_knee: {phi_k_sw: 0.08818525038939581, dphi_k_sw: -0.02362978327013571, bias: -0.1132253645414711}
      stance_ankle: {phi_b: -0.030431822669250288, phi_k_st: -0.044964638073484955, phi_a_st: 0.15733584262648218, phi_a_sw: 0.12178379973861504, dphi_t_st: 0.06087633256633818, dphi_il: 0.07190447727797067, dphi_k_st: -0.18327414720023216, dphi_a_st: 0.003998929945639591, dphi_a_sw: 0.060496389784510975, bias: -0.416766125718454}
      swing_ankle: {phi_a_sw: -0.09964559692534404, dphi_a_sw: 0.04558044443399312, bias: -0.019229047690018115}
      hip_adduction: {phi_a_st: 0.02680834287043277, dphi_a_st: 0.11472296211376858, phi_roll: -0.009640918994009734, phi_yaw: -0.07931031358168468, phi_add: 0.09921436271721387, dphi_roll: 0.2647788474737474, dphi_yaw: 0.0527646949600035, dphi_add: 0.016009453922064532, bias: 0.16077018811559318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9713057839390016, inter_leg: 1.1356184054982117, stance_knee: 0.9915653593916217, swing_knee: 1.0685362647996028, stance_ankle: 0.9924512029305034, swing_ankle: 0.9726098073951721, hip_adduction: 1.0011010605168658}
    pd_gains:
      upper_body: {kp: 36.85360051283665, kd: 1.08253568852996}
      inter_leg: {kp: 28.04732484581631, kd: 0.25192376229202795}
      stance_knee: {kp: 39.646570145413186, kd: 1.2902634060428653}
      swing_knee: {kp: 2.695142363408897, kd: 0.027657447266874167}
      stance_ankle: {kp: 34.42450637898398, kd: 0.43158935896313705}
      swing_ankle: {kp: 6.669371329193632, kd: 0.4207060873478555}
      hip_adduction: {kp: 15.59817762438228, kd: 1.0913572035889447}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0993521769717838, phi_a_st: 0.0868940732332524, dphi_b: -0.15179492943206732, dphi_k_st: 0.061947815205706074, dphi_k_sw: 0.10010409553988435, dphi_a_st: -0.07213048644683055, bias: -0.24129824768919214}
      inter_leg: {phi_t_st: 0.14279274048915422, phi_il: 0.052930023188706106, phi_k_st: 0.03173164518134261, phi_k_sw: -0.06136028760552833, phi_a_st: 0.006510565982416793, dphi_il: -0.24065129107564362, bias: 0.7136891639309336}
      stance_knee: {phi_k_st: -0.12461658021612533, dphi_k_st: 0.0711395560852463, bias: 0.10788072691757475}
      swing_knee: {phi_k_sw: 0.08462880049577297, dphi_k_sw: -0.08369756588455927, bias: -0.09505983925218266}
      stance_ankle: {phi_b: -0.030148997395406694, phi_k_st: -0.06878699632770012, phi_a_st: 0.14568081650213732, phi_a_sw: 0.14284093047345447, dphi_t_st: 0.05876597877571329, dphi_il: 0.06332442963253661, dphi_k_st: -0.17956188955981467, dphi_a_st: -0.016785338308741245, dphi_a_sw: 0.044900676301885344, bias: -0.4153847711394002}
      swing_ankle: {phi_a_sw: -0.07834614911517598, dphi_a_sw: 0.05736682423847108, bias: -0.036765995356427605}
      hip_adduction: {phi_a_st: 0.06783352580337774, dphi_a_st: 0.04621245170664361, phi_roll: 0.0007833515296299517, phi_yaw: -0.08813782935047086, phi_add: 0.10214741416338491, dphi_roll: 0.31246500704859204, dphi_yaw: 0.07503755722413574, dphi_add: 0.04045836417571788, bias: 0.17752948133451402}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9934183207919044, inter_leg: 1.1190668496332477, stance_knee: 1.01494140044909, swing_knee: 1.061870696027021, stance_ankle: 0.9927701160940052, swing_ankle: 0.9764044969134663, hip_adduction: 1.0729833411673708}
    pd_gains:
      upper_body: {kp: 36.85551052442833, kd: 1.080395821496947}
      inter_leg: {kp: 28.033091757307126, kd: 0.25303116479384075}
      stance_knee: {kp: 39.65832551487279, kd: 1.2941403786634484}
      swing_knee: {kp: 2.6920224676236764, kd: 0.07606619102288344}
      stance_ankle: {kp: 34.42188403107383, kd: 0.4757123305154018}
      swing_ankle: {kp: 6.706389051076052, kd: 0.4172252287796374}
      hip_adduction: {kp: 15.570725527627046, kd: 1.1078192438936714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10248541521125218, phi_a_st: 0.07172233920666088, dphi_b: -0.1409699890129131, dphi_k_st: 0.0650914223495681, dphi_k_sw: 0.10253366750301536, dphi_a_st: -0.06213104634704779, bias: -0.21512215050211916}
      inter_leg: {phi_t_st: 0.14701486648596535, phi_il: 0.056191844164062324, phi_k_st: 0.03140228092094118, phi_k_sw: -0.06010286344457505, phi_a_st: 0.008227611675168906, dphi_il: -0.27099995568309887, bias: 0.7003787852399475}
      stance_knee: {phi_k_st: -0.12774312893145337, dphi_k_st: 0.058249120183391165, bias: 0.0982929554831774}
      swing_knee: {phi_k_sw: 0.08902873620936447, dphi_k_sw: -0.07388013131042337, bias: -0.12423603930369587}
      stance_ankle: {phi_b: -0.01809130573842037, phi_k_st: -0.04568257105142251, phi_a_st: 0.15557330475483494, phi_a_sw: 0.14119867856949322, dphi_t_st: 0.03403854901999968, dphi_il: 0.07766509331800656, dphi_k_st: -0.17079233523706755, dphi_a_st: 0.009611070448009356, dphi_a_sw: 0.0393392421271517, bias: -0.41906710285520493}
      swing_ankle: {phi_a_sw: -0.10526288179592594, dphi_a_sw: 0.056541917030365436, bias: -0.00811948916085652}
      hip_adduction: {phi_a_st: 0.04801847955257543, dphi_a_st: 0.045132875822300585, phi_roll: -0.003576495882407746, phi_yaw: -0.0911986753901938, phi_add: 0.10352981659265642, dphi_roll: 0.3041007198347227, dphi_yaw: 0.05023410039681571, dphi_add: 0.029680820673045866, bias: 0.15344630946602697}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9314610729003495, inter_leg: 1.1225469742517598, stance_knee: 1.0058678476496412, swing_knee: 1.0547152835291418, stance_ankle: 1.0202655887604581, swing_ankle: 0.9815372333033219, hip_adduction: 1.0122746782007597}
    pd_gains:
      upper_body: {kp: 36.850635301599446, kd: 1.081899162130561}
      inter_leg: {kp: 28.080456383371484, kd: 0.24239392344516403}
      stance_knee: {kp: 39.632500600193076, kd: 1.2841070287532859}
      swing_knee: {kp: 2.6999720947860055, kd: 0.07168669025067415}
      stance_ankle: {kp: 34.4386250919962, kd: 0.4362990624216075}
      swing_ankle: {kp: 6.692418977986804, kd: 0.4556109208164469}
      hip_adduction: {kp: 15.577976160542, kd: 1.0893543316996837}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14907833713040006, phi_a_st: 0.0792576876224311, dphi_b: -0.13607816293634084, dphi_k_st: 0.07209683858121567, dphi_k_sw: 0.1060499094127028, dphi_a_st: -0.08766947546074087, bias: -0.2198981704296066}
      inter_leg: {phi_t_st: 0.1447218993356785, phi_il: 0.054985433999781154, phi_k_st: 0.00966241436034406, phi_k_sw: -0.05683584414006687, phi_a_st: -0.00365823469917386, dphi_il: -0.25313990826011146, bias: 0.7222981230889122}
      stance_knee: {phi_k_st: -0.13332413609338548, dphi_k_st: 0.03404489188225447, bias: 0.1119072271552131}
      swing_knee: {phi_k_sw: 0.0640096935057211, dphi_k_sw: -0.016990609763190778, bias: -0.11562555486747327}
      stance_ankle: {phi_b: -0.03596620746118248, phi_k_st: -0.06473618982436957, phi_a_st: 0.14678309430068084, phi_a_sw: 0.12512113513502907, dphi_t_st: 0.046303843997138765, dphi_il: 0.050756530791690305, dphi_k_st: -0.1511032204585126, dphi_a_st: -0.0027108113272426137, dphi_a_sw: 0.02548509864738154, bias: -0.4128260696187871}
      swing_ankle: {phi_a_sw: -0.031074965919978922, dphi_a_sw: 0.06952101302424706, bias: -0.04212100612942027}
      hip_adduction: {phi_a_st: 0.048403218836723445, dphi_a_st: 0.05923301700207834, phi_roll: 0.002779414637677397, phi_yaw: -0.07686135905833874, phi_add: 0.05633529323564894, dphi_roll: 0.275844258284612, dphi_yaw: 0.05549165460233032, dphi_add: 0.05597886693686411, bias: 0.17826894799589776}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9748789423103967, inter_leg: 1.1267159905466209, stance_knee: 1.0192895782390614, swing_knee: 1.0722769361493638, stance_ankle: 0.9853821427691255, swing_ankle: 0.9697355646302807, hip_adduction: 1.0659881814362213}
    pd_gains:
      upper_body: {kp: 36.85766039481643, kd: 1.073520195661997}
      inter_leg: {kp: 28.03793254661544, kd: 0.2641595159720591}
      stance_knee: {kp: 39.62334482339068, kd: 1.2700295426234671}
      swing_knee: {kp: 2.7137743477259297, kd: 0.042382944855959316}
      stance_ankle: {kp: 34.3936884331119, kd: 0.4265722586828355}
      swing_ankle: {kp: 6.706171658509831, kd: 0.488010087867821}
      hip_adduction: {kp: 15.595291267357387, kd: 1.050328296298903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08950218434549642, phi_a_st: 0.09869797207132797, dphi_b: -0.15017850651838635, dphi_k_st: 0.07043011087813326, dphi_k_sw: 0.10715030316193111, dphi_a_st: -0.12808304216827893, bias: -0.22480535752957315}
      inter_leg: {phi_t_st: 0.14660424704964875, phi_il: 0.08876904435937319, phi_k_st: -0.009844398784192226, phi_k_sw: -0.05897296633702792, phi_a_st: 0.01565435301473468, dphi_il: -0.2509225424141188, bias: 0.7141806162486924}
      stance_knee: {phi_k_st: -0.13806283025720809, dphi_k_st: 0.03848989718401111, bias: 0.11713079884354312}
      swing_knee: {phi_k_sw: 0.0790683480568968, dphi_k_sw: -0.050159970723393565, bias: -0.11181948858011867}
      stance_ankle: {phi_b: -0.03813281815474623, phi_k_st: -0.05971874536133125, phi_a_st: 0.19066562784735058, phi_a_sw: 0.14492894624032326, dphi_t_st: 0.037446394501577926, dphi_il: 0.061220275031122984, dphi_k_st: -0.14061796139303256, dphi_a_st: 0.009146193037208018, dphi_a_sw: 0.018990701929820466, bias: -0.411154971945978}
      swing_ankle: {phi_a_sw: -0.047025670805410494, dphi_a_sw: 0.05141512898100074, bias: -0.04678925900076582}
      hip_adduction: {phi_a_st: 0.025126108771643067, dphi_a_st: 0.06854182426002609, phi_roll: 0.00013599203619221598, phi_yaw: -0.07496311064478171, phi_add: 0.046923513458354105, dphi_roll: 0.2885723155768936, dphi_yaw: 0.089706655015798, dphi_add: 0.00854286790381524, bias: 0.18123553641880127}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232817163979776, inter_leg: 1.1580573997442607, stance_knee: 0.9775394853710683, swing_knee: 1.0517819865645484, stance_ankle: 0.9584449896804222, swing_ankle: 0.9880276362114456, hip_adduction: 1.0046394420325095}
    pd_gains:
      upper_body: {kp: 36.84100119644874, kd: 1.1001462003927054}
      inter_leg: {kp: 28.0819747029153, kd: 0.2654050258482323}
      stance_knee: {kp: 39.640995290451386, kd: 1.2729162137218728}
      swing_knee: {kp: 2.6824667117762853, kd: 0.06600559954434738}
      stance_ankle: {kp: 34.452069125064696, kd: 0.4685680741715597}
      swing_ankle: {kp: 6.67378919677609, kd: 0.4500959944221483}
      hip_adduction: {kp: 15.57845410608468, kd: 1.110380437190666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10421051068902565, phi_a_st: 0.0810744580930329, dphi_b: -0.14167157648207687, dphi_k_st: 0.07981795744918788, dphi_k_sw: 0.10887983605733459, dphi_a_st: -0.07072335717260453, bias: -0.2041076075439877}
      inter_leg: {phi_t_st: 0.12165501982000262, phi_il: 0.05697727551340518, phi_k_st: 0.02378868943808423, phi_k_sw: -0.06919993856242676, phi_a_st: 0.0064379781903806926, dphi_il: -0.27919875225383856, bias: 0.7223522503548461}
      stance_knee: {phi_k_st: -0.12083050828313834, dphi_k_st: 0.004142766881415938, bias: 0.13176508907125684}
      swing_knee: {phi_k_sw: 0.10201364262159936, dphi_k_sw: -0.018956578834873127, bias: -0.08827232733464335}
      stance_ankle: {phi_b: -0.03372129484545659, phi_k_st: -0.0561795119331913, phi_a_st: 0.16312704596180647, phi_a_sw: 0.1284031720371353, dphi_t_st: 0.031242132034491523, dphi_il: 0.06745338564639594, dphi_k_st: -0.16715991916955875, dphi_a_st: 0.0032834695686347623, dphi_a_sw: 0.05711490711427767, bias: -0.413244958210916}
      swing_ankle: {phi_a_sw: -0.10654393963028776, dphi_a_sw: 0.04403242416036702, bias: -0.020184994187552832}
      hip_adduction: {phi_a_st: 0.06572173741323063, dphi_a_st: 0.12762907668252563, phi_roll: -0.022502298369613313, phi_yaw: -0.0955923029835061, phi_add: 0.09538745840386337, dphi_roll: 0.29753002610784146, dphi_yaw: 0.053263196165390374, dphi_add: 0.03330885384932087, bias: 0.17058808955899882}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9982274279360136, inter_leg: 1.1472739443889808, stance_knee: 1.0203130851401623, swing_knee: 1.0596774967677491, stance_ankle: 0.96180428507496, swing_ankle: 0.9796117249621895, hip_adduction: 1.029639304320529}
    pd_gains:
      upper_body: {kp: 36.812923595418816, kd: 1.0703913547515855}
      inter_leg: {kp: 28.044863776876998, kd: 0.24309837382942368}
      stance_knee: {kp: 39.63800077572274, kd: 1.2826414485746669}
      swing_knee: {kp: 2.696877053778569, kd: 0.08371339243490729}
      stance_ankle: {kp: 34.43701749299617, kd: 0.46387441134499363}
      swing_ankle: {kp: 6.682365601345105, kd: 0.46619830906348897}
      hip_adduction: {kp: 15.55944237605147, kd: 1.0941734474024467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10389057739309261, phi_a_st: 0.0726844215823275, dphi_b: -0.129286860512088, dphi_k_st: 0.07478857984346732, dphi_k_sw: 0.0990307733358087, dphi_a_st: -0.06820228138600869, bias: -0.24163264883281663}
      inter_leg: {phi_t_st: 0.1416755520124566, phi_il: 0.048080345095275666, phi_k_st: 0.02120413500004466, phi_k_sw: -0.06897875047451714, phi_a_st: 0.02618662744623015, dphi_il: -0.27768759239297713, bias: 0.7036305421447948}
      stance_knee: {phi_k_st: -0.11726377271534777, dphi_k_st: 0.03238299565315363, bias: 0.10950307288116155}
      swing_knee: {phi_k_sw: 0.08143712383077974, dphi_k_sw: -0.002064100221887127, bias: -0.10600116162941763}
      stance_ankle: {phi_b: -0.022171331480731922, phi_k_st: -0.051852979550450796, phi_a_st: 0.15442914915281133, phi_a_sw: 0.1340725027666092, dphi_t_st: 0.0367709514175017, dphi_il: 0.08356151034517843, dphi_k_st: -0.1428641042487604, dphi_a_st: 0.008673319883568075, dphi_a_sw: 0.04625800823916558, bias: -0.4108036288889285}
      swing_ankle: {phi_a_sw: -0.1038489578832567, dphi_a_sw: 0.04858941506355954, bias: -0.04363962703333891}
      hip_adduction: {phi_a_st: 0.05880026846831735, dphi_a_st: 0.05075289258798889, phi_roll: -0.03337238229954605, phi_yaw: -0.09305348068810863, phi_add: 0.05381394238366524, dphi_roll: 0.28713191497330626, dphi_yaw: 0.050105428239967345, dphi_add: 0.06495780579614577, bias: 0.14550838848136854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.959191148769709, inter_leg: 1.1239387127400906, stance_knee: 1.017555257906388, swing_knee: 1.0770963211038593, stance_ankle: 0.9818275063451618, swing_ankle: 0.9708852134213353, hip_adduction: 1.015751508606484}
    pd_gains:
      upper_body: {kp: 36.84367207027545, kd: 1.0687989685859125}
      inter_leg: {kp: 28.07356050446072, kd: 0.2776714210389107}
      stance_knee: {kp: 39.63449082427587, kd: 1.2783822569704681}
      swing_knee: {kp: 2.700880685520913, kd: 0.086465082673936}
      stance_ankle: {kp: 34.42006312951615, kd: 0.47113128912472363}
      swing_ankle: {kp: 6.698467446615291, kd: 0.4388033198360258}
      hip_adduction: {kp: 15.560194908902451, kd: 1.0612352054808734}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13562400915962958, phi_a_st: 0.052780956173420254, dphi_b: -0.10394081719961265, dphi_k_st: 0.044600938652812214, dphi_k_sw: 0.08218368640647776, dphi_a_st: -0.12285387570205163, bias: -0.21902283861249286}
      inter_leg: {phi_t_st: 0.16798422931093104, phi_il: 0.0820715684538365, phi_k_st: 0.0193626046775413, phi_k_sw: -0.05891966645373151, phi_a_st: 0.00318090666359166, dphi_il: -0.2574898066289719, bias: 0.7131019522509281}
      stance_knee: {phi_k_st: -0.11857656871221646, dphi_k_st: 0.06429996985938602, bias: 0.11133940731178006}
      swing_knee: {phi_k_sw: 0.07671981135863744, dphi_k_sw: -0.056475372240008745, bias: -0.07963380269236296}
      stance_ankle: {phi_b: -0.06298460567700227, phi_k_st: -0.059395427493111067, phi_a_st: 0.15968843402997557, phi_a_sw: 0.14060544826925553, dphi_t_st: 0.03614658527136084, dphi_il: 0.06239079053390216, dphi_k_st: -0.16233403883880712, dphi_a_st: 0.00259791737271354, dphi_a_sw: 0.027276033677782963, bias: -0.40589002725213863}
      swing_ankle: {phi_a_sw: -0.0570430449908378, dphi_a_sw: 0.009033172426231102, bias: -0.010298084718148878}
      hip_adduction: {phi_a_st: 0.0875945198836078, dphi_a_st: 0.05553779686860995, phi_roll: -0.03493015269038858, phi_yaw: -0.06609890409229166, phi_add: 0.06145654274082477, dphi_roll: 0.3038346637280118, dphi_yaw: 0.07179054489139627, dphi_add: 0.05333586353240908, bias: 0.16205930753365527}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9253892102424568, inter_leg: 1.1104730649865413, stance_knee: 0.9732859095880436, swing_knee: 1.0458731916262798, stance_ankle: 0.9856873295802695, swing_ankle: 0.9770559708567742, hip_adduction: 1.0680519024354997}
    pd_gains:
      upper_body: {kp: 36.853809046298984, kd: 1.078468215138644}
      inter_leg: {kp: 28.068996272641613, kd: 0.25659589373211067}
      stance_knee: {kp: 39.65312753255735, kd: 1.2899722753184921}
      swing_knee: {kp: 2.6793089968216997, kd: 0.0709140298788097}
      stance_ankle: {kp: 34.434213759684305, kd: 0.4658689627459381}
      swing_ankle: {kp: 6.7150198151762215, kd: 0.42889244889088946}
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
      upper_body: {phi_b: 0.13812547440848633, phi_a_st: 0.09126636477909146, dphi_b: -0.1405849278146571, dphi_k_st: 0.06432561669850781, dphi_k_sw: 0.10188261580793463, dphi_a_st: -0.07898807659979341, bias: -0.22619105507695947}
      inter_leg: {phi_t_st: 0.15634567673162697, phi_il: 0.05807583133526257, phi_k_st: 0.020310901468481954, phi_k_sw: -0.06359983657973105, phi_a_st: -4.334520393575389e-06, dphi_il: -0.2412633919272357, bias: 0.7155193977199173}
      stance_knee: {phi_k_st: -0.1194134492982799, dphi_k_st: 0.07073415429661546, bias: 0.11082604403996947}
      swing_knee: {phi_k_sw: 0.08341039545205088, dphi_k_sw: -0.07879671059112889, bias: -0.08781106667093733}
      stance_ankle: {phi_b: -0.034549456326333834, phi_k_st: -0.05540501224666905, phi_a_st: 0.1481714139694637, phi_a_sw: 0.1288059640335314, dphi_t_st: 0.05413254059771394, dphi_il: 0.07637863581844148, dphi_k_st: -0.15885584852592557, dphi_a_st: -0.02230328178718245, dphi_a_sw: 0.04583304663952312, bias: -0.41608372883088685}
      swing_ankle: {phi_a_sw: -0.08523466648928622, dphi_a_sw: 0.05779565067002297, bias: -0.016592029123339843}
      hip_adduction: {phi_a_st: 0.08178049474024189, dphi_a_st: 0.050328709985051304, phi_roll: 0.0025774312388669894, phi_yaw: -0.10227449476081726, phi_add: 0.08529362344321054, dphi_roll: 0.310427226842442, dphi_yaw: 0.0674366832046142, dphi_add: 0.03853571640239375, bias: 0.16503208407683384}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96234102493028, inter_leg: 1.1320683054019074, stance_knee: 0.9903254692708455, swing_knee: 1.063585543098384, stance_ankle: 0.9910955036573577, swing_ankle: 0.9751374236101809, hip_adduction: 1.007375200382233}
    pd_gains:
      upper_body: {kp: 36.86569983815113, kd: 1.0322314936732462}
      inter_leg: {kp: 28.049628633191716, kd: 0.2728431828689445}
      stance_knee: {kp: 39.624514282498495, kd: 1.2437462503372463}
      swing_knee: {kp: 2.715098282899309, kd: 0.0369675199478462}
      stance_ankle: {kp: 34.385973979837786, kd: 0.4300621860871259}
      swing_ankle: {kp: 6.664034861125154, kd: 0.4849374408569465}
      hip_adduction: {kp: 15.591642307374874, kd: 1.070076026949246}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10084173230520722, phi_a_st: 0.09654277309216415, dphi_b: -0.13872390585616656, dphi_k_st: 0.07605051205567502, dphi_k_sw: 0.10163407308230354, dphi_a_st: -0.0644633854451158, bias: -0.24031895482521332}
      inter_leg: {phi_t_st: 0.19000801466552825, phi_il: 0.08333594497436987, phi_k_st: 0.0018075867221620506, phi_k_sw: -0.05030168682843103, phi_a_st: 0.025834376352655918, dphi_il: -0.24272027170386412, bias: 0.7145939856094707}
      stance_knee: {phi_k_st: -0.12832123869958714, dphi_k_st: 0.04326039203843252, bias: 0.10326724914872187}
      swing_knee: {phi_k_sw: 0.06602404129487376, dphi_k_sw: -0.02489363123861786, bias: -0.0933308890393313}
      stance_ankle: {phi_b: -0.04091976809042595, phi_k_st: -0.06415917953049309, phi_a_st: 0.18430231182277396, phi_a_sw: 0.13486963406727068, dphi_t_st: 0.029623537094716438, dphi_il: 0.059241142556408166, dphi_k_st: -0.17532768830670897, dphi_a_st: 0.004786207185528782, dphi_a_sw: 0.019049266125276878, bias: -0.40511477223967673}
      swing_ankle: {phi_a_sw: -0.07830115320587912, dphi_a_sw: 0.05259934357717665, bias: -0.04204473169135661}
      hip_adduction: {phi_a_st: 0.03319977797858623, dphi_a_st: 0.07105911617170386, phi_roll: 0.010001323318455744, phi_yaw: -0.08764190467519087, phi_add: 0.041053664297012564, dphi_roll: 0.2762381111197417, dphi_yaw: 0.08184189536924683, dphi_add: 0.01097677346525185, bias: 0.17792990125568725}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9189055679001727, inter_leg: 1.1356463269850614, stance_knee: 0.9834794569265117, swing_knee: 1.0758519584667596, stance_ankle: 0.991676970178989, swing_ankle: 0.9660070938874032, hip_adduction: 0.9982351811805987}
    pd_gains:
      upper_body: {kp: 36.835835159807665, kd: 1.0776202779566184}
      inter_leg: {kp: 28.082632747577293, kd: 0.2703068346638433}
      stance_knee: {kp: 39.61985458665993, kd: 1.2470027652027367}
      swing_knee: {kp: 2.7063551487854465, kd: 0.07554771666238341}
      stance_ankle: {kp: 34.41476822825503, kd: 0.41905709982615974}
      swing_ankle: {kp: 6.669396024599086, kd: 0.457527834946977}
      hip_adduction: {kp: 15.590190345383196, kd: 1.0833047564645943}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09713635446904058, phi_a_st: 0.09531562138218376, dphi_b: -0.10658478157304985, dphi_k_st: 0.07225947333665078, dphi_k_sw: 0.10764306418577026, dphi_a_st: -0.06318015042625616, bias: -0.24394683318929636}
      inter_leg: {phi_t_st: 0.18031813858089188, phi_il: 0.0905611455654562, phi_k_st: 0.012330218418674039, phi_k_sw: -0.06291830829722474, phi_a_st: 0.019379509210126145, dphi_il: -0.2423404184374762, bias: 0.7207998256730473}
      stance_knee: {phi_k_st: -0.131743439786104, dphi_k_st: 0.06771016219617325, bias: 0.1022491028108789}
      swing_knee: {phi_k_sw: 0.06793319303686603, dphi_k_sw: -0.08225593404858, bias: -0.09825558412157072}
      stance_ankle: {phi_b: -0.03746484844315623, phi_k_st: -0.07138411595786442, phi_a_st: 0.17617307144433356, phi_a_sw: 0.13443909053074654, dphi_t_st: 0.03449560391114878, dphi_il: 0.05174295483725927, dphi_k_st: -0.18426402289314078, dphi_a_st: 0.008305564416945452, dphi_a_sw: 0.044488063779984814, bias: -0.40157154121044136}
      swing_ankle: {phi_a_sw: -0.053170510211051826, dphi_a_sw: 0.03979399379118287, bias: -0.01859252884158804}
      hip_adduction: {phi_a_st: 0.03014500062241178, dphi_a_st: 0.06602995001002802, phi_roll: -0.04304116972483698, phi_yaw: -0.0946130928469245, phi_add: 0.04527311872101309, dphi_roll: 0.27490591042027557, dphi_yaw: 0.07296315538969984, dphi_add: 0.041605518502224326, bias: 0.18302156667438885}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9681540193569944, inter_leg: 1.1244522801676406, stance_knee: 1.012120298293294, swing_knee: 1.050121322989702, stance_ankle: 0.9787288136156137, swing_ankle: 0.9811622676673356, hip_adduction: 1.0019664502535233}
    pd_gains:
      upper_body: {kp: 36.85739474195137, kd: 1.086138150770795}
      inter_leg: {kp: 28.074125932804908, kd: 0.2928139485231587}
      stance_knee: {kp: 39.64646859847121, kd: 1.2902629727366246}
      swing_knee: {kp: 2.7033338053528975, kd: 0.08757038297337497}
      stance_ankle: {kp: 34.4413367466314, kd: 0.44056990640903543}
      swing_ankle: {kp: 6.691465104445431, kd: 0.47362404644789247}
      hip_adduction: {kp: 15.556002770746515, kd: 1.063165337950615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14690637211227067, phi_a_st: 0.08560077133162516, dphi_b: -0.12678350993325074, dphi_k_st: 0.07953036734937152, dphi_k_sw: 0.08719045321977686, dphi_a_st: -0.05392687084094576, bias: -0.24712161320505108}
      inter_leg: {phi_t_st: 0.15290705687219006, phi_il: 0.0719507363733934, phi_k_st: 0.019399508292939006, phi_k_sw: -0.05827025056787219, phi_a_st: -0.010904056543414569, dphi_il: -0.2513547093383948, bias: 0.711909224685812}
      stance_knee: {phi_k_st: -0.12286432223625264, dphi_k_st: 0.036278852185930376, bias: 0.10863834854603176}
      swing_knee: {phi_k_sw: 0.07527453580011198, dphi_k_sw: -0.02268791896443706, bias: -0.10995503515997475}
      stance_ankle: {phi_b: -0.023181928233544827, phi_k_st: -0.05617070496472485, phi_a_st: 0.16693622780030437, phi_a_sw: 0.12431357373094616, dphi_t_st: 0.038033023264140035, dphi_il: 0.05530265419003133, dphi_k_st: -0.14739028917566918, dphi_a_st: -0.018813737471516673, dphi_a_sw: 0.024066577803496858, bias: -0.4130665320355696}
      swing_ankle: {phi_a_sw: -0.046907247164706845, dphi_a_sw: 0.06963285580227363, bias: -0.03809522995157963}
      hip_adduction: {phi_a_st: 0.06450195862885501, dphi_a_st: 0.05340500388054972, phi_roll: -0.002413007307603631, phi_yaw: -0.07330031178447849, phi_add: 0.09915131314133381, dphi_roll: 0.25586727427253764, dphi_yaw: 0.06582038285585336, dphi_add: 0.04805671074956216, bias: 0.1787855532407827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9675017647498256, inter_leg: 1.147085469234064, stance_knee: 0.9829176048970434, swing_knee: 1.0490760762284934, stance_ankle: 0.9758202261649961, swing_ankle: 0.9833560123377567, hip_adduction: 1.0172266855629335}
    pd_gains:
      upper_body: {kp: 36.81050010905287, kd: 1.0514494272288946}
      inter_leg: {kp: 28.090955690930674, kd: 0.2614012252153668}
      stance_knee: {kp: 39.63597023101777, kd: 1.2614708842498161}
      swing_knee: {kp: 2.6886949791501014, kd: 0.0657915619944209}
      stance_ankle: {kp: 34.43059968209552, kd: 0.47364574509358626}
      swing_ankle: {kp: 6.705310666548023, kd: 0.46131552752816507}
      hip_adduction: {kp: 15.601791235200087, kd: 1.0884210896543967}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12538964812295933, phi_a_st: 0.08241775977724308, dphi_b: -0.1311222164790088, dphi_k_st: 0.09615822511337103, dphi_k_sw: 0.08526091210472521, dphi_a_st: -0.07706419662222241, bias: -0.23214227834231968}
      inter_leg: {phi_t_st: 0.13341300953940682, phi_il: 0.06914172054663884, phi_k_st: 0.004360491314287123, phi_k_sw: -0.07139612572242954, phi_a_st: 0.018177776326502214, dphi_il: -0.23237290134306227, bias: 0.7208899044743078}
      stance_knee: {phi_k_st: -0.12087732818624254, dphi_k_st: 0.04097299500804551, bias: 0.1313925834182161}
      swing_knee: {phi_k_sw: 0.11004651520026866, dphi_k_sw: -0.08350830269667342, bias: -0.08663797004527564}
      stance_ankle: {phi_b: -0.042249666474136735, phi_k_st: -0.06746070109745955, phi_a_st: 0.16685228226688517, phi_a_sw: 0.12775226824664226, dphi_t_st: 0.03865575180606798, dphi_il: 0.0700587830588631, dphi_k_st: -0.15571479985978492, dphi_a_st: 0.000876403782241208, dphi_a_sw: 0.0324252523028104, bias: -0.4057720463861437}
      swing_ankle: {phi_a_sw: -0.07890960232132399, dphi_a_sw: 0.06672478500654877, bias: -0.004062140546852728}
      hip_adduction: {phi_a_st: 0.025660861527160902, dphi_a_st: 0.046065142105265154, phi_roll: 0.005275992679130893, phi_yaw: -0.08291342119437387, phi_add: 0.09591508427720515, dphi_roll: 0.25125815983104693, dphi_yaw: 0.0555927908853017, dphi_add: 0.0349874856842872, bias: 0.19029105031703344}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9678838851481799, inter_leg: 1.1325572717631356, stance_knee: 0.978466632148446, swing_knee: 1.0537616358236273, stance_ankle: 1.0014727856046712, swing_ankle: 0.9844091710031235, hip_adduction: 1.0150881787515311}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.098760813764183}
      inter_leg: {kp: 28.075030290448346, kd: 0.27638736463364016}
      stance_knee: {kp: 39.62221687448031, kd: 1.2441006264372518}
      swing_knee: {kp: 2.686583204813138, kd: 0.03509934285673537}
      stance_ankle: {kp: 34.44610717028331, kd: 0.424227717696553}
      swing_ankle: {kp: 6.669534179173883, kd: 0.487647783057043}
      hip_adduction: {kp: 15.581625231939327, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09357890060246943, phi_a_st: 0.08284006392148677, dphi_b: -0.141561683037658, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10191812791537261, dphi_a_st: -0.07242098638390301, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.12466396483546496, phi_il: 0.08081303037010051, phi_k_st: 0.023605293846186568, phi_k_sw: -0.05923653187345258, phi_a_st: 0.006222961109273496, dphi_il: -0.24069980898716278, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.12388726434612612, dphi_k_st: 0.0407354299833428, bias: 0.11988608188204669}
      swing_knee: {phi_k_sw: 0.08523124915852721, dphi_k_sw: -0.01579634278714801, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.030551252996866476, phi_k_st: -0.05625140321981474, phi_a_st: 0.1639313842666054, phi_a_sw: 0.12940742799777494, dphi_t_st: 0.04747336610017483, dphi_il: 0.06309074837395001, dphi_k_st: -0.17290488210496124, dphi_a_st: 0.01121020256765958, dphi_a_sw: 0.033039186544488966, bias: -0.4136533568933739}
      swing_ankle: {phi_a_sw: -0.0747553575381171, dphi_a_sw: 0.05873631114663968, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.06366286097027535, dphi_a_st: 0.12261291802750995, phi_roll: -0.010713091650369305, phi_yaw: -0.09119191891047491, phi_add: 0.0972612504898286, dphi_roll: 0.29867484553985235, dphi_yaw: 0.050453559891114046, dphi_add: 0.020795708109141893, bias: 0.16868497338165186}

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
    learning_rates: {upper_body: 0.9084123956936337, inter_leg: 1.1425400364299971, stance_knee: 0.9819562299641924, swing_knee: 1.0519250479716253, stance_ankle: 0.99275878033597, swing_ankle: 0.9923066460030833, hip_adduction: 1.0067459614634104}
    pd_gains:
      upper_body: {kp: 36.83402951215334, kd: 1.0832534083038534}
      inter_leg: {kp: 28.082363130221665, kd: 0.26027071505066923}
      stance_knee: {kp: 39.649960576582, kd: 1.2712069204661622}
      swing_knee: {kp: 2.690986699567838, kd: 0.07736918216777486}
      stance_ankle: {kp: 34.410165353136335, kd: 0.46385321452083805}
      swing_ankle: {kp: 6.702752724319609, kd: 0.42262504392203704}
      hip_adduction: {kp: 15.551940066978583, kd: 1.1001019605747273}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13207116336172575, phi_a_st: 0.10132614601557642, dphi_b: -0.11013532851483197, dphi_k_st: 0.05900559126477583, dphi_k_sw: 0.10822843356362653, dphi_a_st: -0.0849410515110933, bias: -0.22045610141912714}
      inter_leg: {phi_t_st: 0.13765798934120577, phi_il: 0.07598400615348219, phi_k_st: 0.031108614065321852, phi_k_sw: -0.06322936587584199, phi_a_st: 0.015026789393979523, dphi_il: -0.23553896359545082, bias: 0.7031474026774269}
      stance_knee: {phi_k_st: -0.14330981009593233, dphi_k_st: 0.07506475129432966, bias: 0.11340998507857025}
      swing_knee: {phi_k_sw: 0.08642701131195195, dphi_k_sw: -0.06692842906196658, bias: -0.09730027021814895}
      stance_ankle: {phi_b: -0.03723348565884949, phi_k_st: -0.05553407177396659, phi_a_st: 0.15686640306261324, phi_a_sw: 0.14846733221920075, dphi_t_st: 0.04065292394227126, dphi_il: 0.08344378914675758, dphi_k_st: -0.16753663066933888, dphi_a_st: -0.015683541822130102, dphi_a_sw: 0.04700425398681534, bias: -0.4144701093647675}
      swing_ankle: {phi_a_sw: -0.08525720015835142, dphi_a_sw: 0.014465827937149253, bias: -0.016007505640870872}
      hip_adduction: {phi_a_st: 0.07118322191789782, dphi_a_st: 0.0601414781381054, phi_roll: -0.006732635159416507, phi_yaw: -0.09820535790058293, phi_add: 0.09576117997182552, dphi_roll: 0.30921547420336015, dphi_yaw: 0.06600473137089656, dphi_add: 0.03232452645037094, bias: 0.14661702730638043}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.969751051404722, inter_leg: 1.1354577458836825, stance_knee: 0.99319971525811, swing_knee: 1.0357404688918554, stance_ankle: 1.004162600803245, swing_ankle: 0.9727013862437454, hip_adduction: 0.9989022547793435}
    pd_gains:
      upper_body: {kp: 36.863241926389684, kd: 1.0267264511211271}
      inter_leg: {kp: 28.03576955664378, kd: 0.2839434537322827}
      stance_knee: {kp: 39.61950209359354, kd: 1.2370065642651777}
      swing_knee: {kp: 2.70565193179737, kd: 0.03434131110617963}
      stance_ankle: {kp: 34.39283596372816, kd: 0.4196451258746737}
      swing_ankle: {kp: 6.684955049688869, kd: 0.41037812779131627}
      hip_adduction: {kp: 15.594810485808829, kd: 1.0874274956623455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09821294696388384, phi_a_st: 0.09336457408113798, dphi_b: -0.15311810185865654, dphi_k_st: 0.08172609032295379, dphi_k_sw: 0.08679901452946685, dphi_a_st: -0.06950220828391163, bias: -0.2368963837475308}
      inter_leg: {phi_t_st: 0.1682995048512731, phi_il: 0.08369474600135975, phi_k_st: 0.016690613973977114, phi_k_sw: -0.03701611217095697, phi_a_st: 0.026285539494850352, dphi_il: -0.24330038778150176, bias: 0.7222906492469318}
      stance_knee: {phi_k_st: -0.1223864427763495, dphi_k_st: 0.032303518811761724, bias: 0.14779166672960756}
      swing_knee: {phi_k_sw: 0.08072168372094791, dphi_k_sw: -0.0067060870729020745, bias: -0.06822658204057488}
      stance_ankle: {phi_b: -0.02993155374925552, phi_k_st: -0.044122031193597436, phi_a_st: 0.1600027904651366, phi_a_sw: 0.1366134432662639, dphi_t_st: 0.0437150602920608, dphi_il: 0.06861954559250617, dphi_k_st: -0.17969075687879066, dphi_a_st: 0.013669627930378965, dphi_a_sw: 0.021893345389118236, bias: -0.42435494533175433}
      swing_ankle: {phi_a_sw: -0.07443694852358855, dphi_a_sw: 0.07052605249433534, bias: -0.02096104986885587}
      hip_adduction: {phi_a_st: 0.020132658201184827, dphi_a_st: 0.06441187243910648, phi_roll: -0.009023977600568877, phi_yaw: -0.07868322291327355, phi_add: 0.0783498362151782, dphi_roll: 0.2577526002793795, dphi_yaw: 0.0558674241638217, dphi_add: 0.07095454371205957, bias: 0.18620688395597385}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9159536412726597, inter_leg: 1.1287191313328002, stance_knee: 0.9838864367300815, swing_knee: 1.0388250095450826, stance_ankle: 0.9836281870138996, swing_ankle: 0.9791805613390828, hip_adduction: 1.0654592629698794}
    pd_gains:
      upper_body: {kp: 36.843738990246955, kd: 1.0210684960880083}
      inter_leg: {kp: 28.071246831229953, kd: 0.2610371001023109}
      stance_knee: {kp: 39.655630051875036, kd: 1.2723292080683268}
      swing_knee: {kp: 2.7131086544835226, kd: 0.052058088855755066}
      stance_ankle: {kp: 34.40475203614801, kd: 0.42493036393699213}
      swing_ankle: {kp: 6.706909877693922, kd: 0.4176416319171669}
      hip_adduction: {kp: 15.621119344992286, kd: 1.0776407186069858}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13298414142617573, phi_a_st: 0.08542780005962737, dphi_b: -0.13537415101485004, dphi_k_st: 0.08588475067738938, dphi_k_sw: 0.0989584067888238, dphi_a_st: -0.06449252194466572, bias: -0.23703411802853916}
      inter_leg: {phi_t_st: 0.1430180561496325, phi_il: 0.058869853672306, phi_k_st: 0.01776457336373517, phi_k_sw: -0.060250257403306084, phi_a_st: 0.012564321102645689, dphi_il: -0.23651855657472184, bias: 0.7232331950383593}
      stance_knee: {phi_k_st: -0.13863303502032412, dphi_k_st: 0.06785986350079808, bias: 0.10839620815349599}
      swing_knee: {phi_k_sw: 0.08617815254822986, dphi_k_sw: -0.007176007041973204, bias: -0.07730493072600675}
      stance_ankle: {phi_b: -0.030677071091232078, phi_k_st: -0.0487375728255287, phi_a_st: 0.14976024092022963, phi_a_sw: 0.1283908896877797, dphi_t_st: 0.056463677184325295, dphi_il: 0.08148691695682633, dphi_k_st: -0.1654211320651257, dphi_a_st: 8.700310478244834e-06, dphi_a_sw: 0.024068482207528507, bias: -0.41013785328719554}
      swing_ankle: {phi_a_sw: -0.04256974002644861, dphi_a_sw: 0.05318611940804533, bias: -0.012243888281568334}
      hip_adduction: {phi_a_st: 0.014166341438388201, dphi_a_st: 0.07519354036421394, phi_roll: -0.003325249853156702, phi_yaw: -0.09849589461154998, phi_add: 0.08061544288296475, dphi_roll: 0.3063157008006744, dphi_yaw: 0.05910929166406614, dphi_add: 0.06985030289599234, bias: 0.16006484576026997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9084971126243448, inter_leg: 1.1444310276724114, stance_knee: 1.0039264692620697, swing_knee: 1.047015175477105, stance_ankle: 1.003331577422713, swing_ankle: 0.9685543502498294, hip_adduction: 0.9978716080712725}
    pd_gains:
      upper_body: {kp: 36.83348206336955, kd: 1.0901768675379926}
      inter_leg: {kp: 28.065747598933058, kd: 0.2652024647367541}
      stance_knee: {kp: 39.61153688938112, kd: 1.2737049691686761}
      swing_knee: {kp: 2.687074939668214, kd: 0.08674822878978253}
      stance_ankle: {kp: 34.42534420489134, kd: 0.4444306602875925}
      swing_ankle: {kp: 6.670170483173782, kd: 0.4560875318416213}
      hip_adduction: {kp: 15.577422699160234, kd: 1.1112464222107694}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13223551878843112, phi_a_st: 0.0996194305115546, dphi_b: -0.10853748147180853, dphi_k_st: 0.05626944563552984, dphi_k_sw: 0.11342178913047216, dphi_a_st: -0.0646511106746696, bias: -0.22254250750304053}
      inter_leg: {phi_t_st: 0.17378275683372005, phi_il: 0.05353988493086404, phi_k_st: 0.02366216906082026, phi_k_sw: -0.052977210037116335, phi_a_st: 0.01203770260686936, dphi_il: -0.24589499401833423, bias: 0.7083551185021254}
      stance_knee: {phi_k_st: -0.14395114987402757, dphi_k_st: 0.06676027449868618, bias: 0.1373419979948426}
      swing_knee: {phi_k_sw: 0.10003414272383146, dphi_k_sw: -0.07361657716780412, bias: -0.08707996190386934}
      stance_ankle: {phi_b: -0.0116690418246954, phi_k_st: -0.06788075660726556, phi_a_st: 0.16316900251176203, phi_a_sw: 0.14119271529788052, dphi_t_st: 0.05051333792911053, dphi_il: 0.07981569960752546, dphi_k_st: -0.16952421241308163, dphi_a_st: -0.00027761038876307617, dphi_a_sw: 0.05234222253752713, bias: -0.3951464002028635}
      swing_ankle: {phi_a_sw: -0.04935509538485585, dphi_a_sw: 0.014337039039857296, bias: -0.021783305006197032}
      hip_adduction: {phi_a_st: 0.07506370213117455, dphi_a_st: 0.05283462477553086, phi_roll: -0.029173685820022173, phi_yaw: -0.07076520320977868, phi_add: 0.07733559263988515, dphi_roll: 0.2952242222281236, dphi_yaw: 0.06741136394668812, dphi_add: 0.03322277321047522, bias: 0.1552572223888006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9468906526663827, inter_leg: 1.1203033376596203, stance_knee: 0.9995897568744032, swing_knee: 1.0592340323551754, stance_ankle: 0.9678118851883822, swing_ankle: 0.9793640768675146, hip_adduction: 1.0018770172763058}
    pd_gains:
      upper_body: {kp: 36.869753320363834, kd: 1.0513568719927462}
      inter_leg: {kp: 28.08379066211549, kd: 0.2755725185401294}
      stance_knee: {kp: 39.61885644726544, kd: 1.2720159982158281}
      swing_knee: {kp: 2.709090454921268, kd: 0.03716640501595027}
      stance_ankle: {kp: 34.393451304315995, kd: 0.46405245368877696}
      swing_ankle: {kp: 6.659522712581454, kd: 0.48795699451955865}
      hip_adduction: {kp: 15.578823993451863, kd: 1.077966498857724}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08468328424726244, phi_a_st: 0.08470130580186946, dphi_b: -0.14728649113002326, dphi_k_st: 0.06319698784833808, dphi_k_sw: 0.11045673520473766, dphi_a_st: -0.0550847113412356, bias: -0.2387726736649414}
      inter_leg: {phi_t_st: 0.18657738923730263, phi_il: 0.08938296245943966, phi_k_st: 0.03611257162303221, phi_k_sw: -0.07731135220267418, phi_a_st: 0.012250543295118122, dphi_il: -0.2410184534891495, bias: 0.7181543053432815}
      stance_knee: {phi_k_st: -0.12964161695114224, dphi_k_st: 0.048338345932663854, bias: 0.13908032766514558}
      swing_knee: {phi_k_sw: 0.12000933768742529, dphi_k_sw: -0.09465058579176583, bias: -0.08895844011812008}
      stance_ankle: {phi_b: -0.03492542357678962, phi_k_st: -0.06889005836343486, phi_a_st: 0.17233859569057042, phi_a_sw: 0.12816301825822163, dphi_t_st: 0.03969626438637091, dphi_il: 0.06194374244869771, dphi_k_st: -0.17337121424023866, dphi_a_st: -0.005640961797775134, dphi_a_sw: 0.05544612624419815, bias: -0.40921144942687304}
      swing_ankle: {phi_a_sw: -0.047792990653373016, dphi_a_sw: 0.04499188731973486, bias: -0.019463079927669578}
      hip_adduction: {phi_a_st: 0.06093905907330889, dphi_a_st: 0.03736762004723018, phi_roll: -0.0021823437469629713, phi_yaw: -0.08521162355166317, phi_add: 0.11301594684061479, dphi_roll: 0.310150483486868, dphi_yaw: 0.08028075083486166, dphi_add: 0.04291938588058946, bias: 0.18343087679002465}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9065059759766155, inter_leg: 1.1325931414553898, stance_knee: 0.9787234500823198, swing_knee: 1.0511272015055109, stance_ankle: 0.9962899768091208, swing_ankle: 0.9925315493963422, hip_adduction: 1.0023247611157338}
    pd_gains:
      upper_body: {kp: 36.84628040617341, kd: 1.089860996938396}
      inter_leg: {kp: 28.086638815530545, kd: 0.25072776517671597}
      stance_knee: {kp: 39.61170504686033, kd: 1.2758232267940668}
      swing_knee: {kp: 2.7034054604028643, kd: 0.09020749706697402}
      stance_ankle: {kp: 34.42680060895087, kd: 0.47222988040067854}
      swing_ankle: {kp: 6.672926325719267, kd: 0.4251395699763464}
      hip_adduction: {kp: 15.559196992244827, kd: 1.0804298699606383}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13402882600071997, phi_a_st: 0.08868772277912856, dphi_b: -0.1026221938373326, dphi_k_st: 0.060095149623897684, dphi_k_sw: 0.11101728962004175, dphi_a_st: -0.12197395528142502, bias: -0.2178958444380843}
      inter_leg: {phi_t_st: 0.18237065890448953, phi_il: 0.06057412205624139, phi_k_st: 0.02151594893568028, phi_k_sw: -0.05549267051032847, phi_a_st: 0.008802382432037532, dphi_il: -0.24499554275429075, bias: 0.7177439543445666}
      stance_knee: {phi_k_st: -0.14298389746400153, dphi_k_st: 0.04185526561632355, bias: 0.12253757646821536}
      swing_knee: {phi_k_sw: 0.06808913852123, dphi_k_sw: -0.09109931978873681, bias: -0.08138465860039724}
      stance_ankle: {phi_b: 0.0036592817731926127, phi_k_st: -0.05184953154947521, phi_a_st: 0.1797797437993967, phi_a_sw: 0.13918019480557814, dphi_t_st: 0.06160194284850384, dphi_il: 0.07706499701710946, dphi_k_st: -0.17857190869111284, dphi_a_st: 0.004322486962954175, dphi_a_sw: 0.05249767689401534, bias: -0.39850043245181244}
      swing_ankle: {phi_a_sw: -0.059833525346920956, dphi_a_sw: 0.07226395290887278, bias: -0.009352345237928559}
      hip_adduction: {phi_a_st: 0.0867705770643512, dphi_a_st: 0.08174985069213983, phi_roll: -0.0256112526900114, phi_yaw: -0.07117561378214175, phi_add: 0.10379268920279228, dphi_roll: 0.2943790854853233, dphi_yaw: 0.06991103139619428, dphi_add: 0.04584480551459352, bias: 0.16569977821132367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9941845547380941, inter_leg: 1.1542382167433762, stance_knee: 1.0222416589837902, swing_knee: 1.0626010114335132, stance_ankle: 0.9672663895613041, swing_ankle: 0.9811334417618925, hip_adduction: 1.027270021261069}
    pd_gains:
      upper_body: {kp: 36.822770307071515, kd: 1.0590194694265946}
      inter_leg: {kp: 28.020285467981648, kd: 0.2448079162978568}
      stance_knee: {kp: 39.6417722203956, kd: 1.2706678353393794}
      swing_knee: {kp: 2.68227500900636, kd: 0.07909597919720493}
      stance_ankle: {kp: 34.43968590762111, kd: 0.4708398806816698}
      swing_ankle: {kp: 6.680113166298279, kd: 0.4587131435067801}
      hip_adduction: {kp: 15.574420400487627, kd: 1.0964559457779162}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1145882668731139, phi_a_st: 0.07578803693771553, dphi_b: -0.11269689532568011, dphi_k_st: 0.08073162076164729, dphi_k_sw: 0.0927192186192099, dphi_a_st: -0.06727717660525145, bias: -0.23336510914390393}
      inter_leg: {phi_t_st: 0.13449281315917805, phi_il: 0.04196863669758055, phi_k_st: 0.02685095228170984, phi_k_sw: -0.07369851373368812, phi_a_st: 0.03022419142793749, dphi_il: -0.282486245376952, bias: 0.7220260474157014}
      stance_knee: {phi_k_st: -0.11232287640333476, dphi_k_st: 0.0431414472591191, bias: 0.09290414456495685}
      swing_knee: {phi_k_sw: 0.08046756694600818, dphi_k_sw: -0.011076053429811621, bias: -0.10814601620125876}
      stance_ankle: {phi_b: -0.012991978694431298, phi_k_st: -0.056282095452288905, phi_a_st: 0.1667699841929795, phi_a_sw: 0.12963462525197686, dphi_t_st: 0.03444169229760926, dphi_il: 0.08674945310610649, dphi_k_st: -0.13867180501700271, dphi_a_st: 0.01381030391871704, dphi_a_sw: 0.054125154041341404, bias: -0.42381835281844316}
      swing_ankle: {phi_a_sw: -0.09658863514460704, dphi_a_sw: 0.04400685247906876, bias: -0.04554594909326114}
      hip_adduction: {phi_a_st: 0.04918304581719618, dphi_a_st: 0.058840539985244904, phi_roll: -0.03912661614651883, phi_yaw: -0.07700611229864199, phi_add: 0.05452928073547312, dphi_roll: 0.2830486421171897, dphi_yaw: 0.05194549342563779, dphi_add: 0.06533666457055608, bias: 0.15006277370411308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546264529628994, inter_leg: 1.1405410623434478, stance_knee: 1.0025647033916227, swing_knee: 1.054867630390443, stance_ankle: 0.9692861827523073, swing_ankle: 0.9797322912012789, hip_adduction: 1.0071668973291743}
    pd_gains:
      upper_body: {kp: 36.85414885452559, kd: 1.0520565729215003}
      inter_leg: {kp: 28.08143695340923, kd: 0.2580704597962758}
      stance_knee: {kp: 39.64621713035625, kd: 1.256663129528992}
      swing_knee: {kp: 2.7103734714850316, kd: 0.09856823818411348}
      stance_ankle: {kp: 34.44036730262302, kd: 0.4752388335575415}
      swing_ankle: {kp: 6.665247186659917, kd: 0.4507022584359087}
      hip_adduction: {kp: 15.58342049769567, kd: 1.0944284255237506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15010700574266136, phi_a_st: 0.08742087859811103, dphi_b: -0.14729510485125843, dphi_k_st: 0.06786177552952835, dphi_k_sw: 0.11029227527853304, dphi_a_st: -0.07496667042094116, bias: -0.23172476860772626}
      inter_leg: {phi_t_st: 0.15478361086579828, phi_il: 0.06704430457415349, phi_k_st: 0.039829766730969184, phi_k_sw: -0.06920478031347066, phi_a_st: 0.03487061343295187, dphi_il: -0.24791664034395064, bias: 0.7110600444972085}
      stance_knee: {phi_k_st: -0.11853672265684365, dphi_k_st: 0.04195356630771528, bias: 0.1418730966848802}
      swing_knee: {phi_k_sw: 0.12133438776365021, dphi_k_sw: -0.08809970372834039, bias: -0.10763779329512115}
      stance_ankle: {phi_b: -0.04183775201158168, phi_k_st: -0.07460297089531279, phi_a_st: 0.16885781885598872, phi_a_sw: 0.1196027588541807, dphi_t_st: 0.03221953575855989, dphi_il: 0.054590902024431384, dphi_k_st: -0.16512966298338877, dphi_a_st: 4.897889382654043e-05, dphi_a_sw: 0.05445086922554372, bias: -0.4201042323942609}
      swing_ankle: {phi_a_sw: -0.03418469173118418, dphi_a_sw: 0.048520675924142324, bias: 0.0017627076020291614}
      hip_adduction: {phi_a_st: 0.07730876362015171, dphi_a_st: 0.03433026262828648, phi_roll: 0.008197788752209856, phi_yaw: -0.0931286081443441, phi_add: 0.10687071643852442, dphi_roll: 0.3026758956368968, dphi_yaw: 0.054493221238961644, dphi_add: 0.03241490842919866, bias: 0.18497527943662267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957174165249762, inter_leg: 1.1175903143735915, stance_knee: 0.9983139373092733, swing_knee: 1.0355790184192812, stance_ankle: 0.9822204205166102, swing_ankle: 0.9804534813391456, hip_adduction: 1.008707166515092}
    pd_gains:
      upper_body: {kp: 36.84108833993373, kd: 1.1011136442389164}
      inter_leg: {kp: 28.045045844277485, kd: 0.2632347493967379}
      stance_knee: {kp: 39.637978035795534, kd: 1.2760201667852726}
      swing_knee: {kp: 2.6986257066603576, kd: 0.07171370102078989}
      stance_ankle: {kp: 34.42999085870841, kd: 0.45391752697636817}
      swing_ankle: {kp: 6.701857134647404, kd: 0.4123875493227091}
      hip_adduction: {kp: 15.571660568825054, kd: 1.0787071774554013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14173302845300212, phi_a_st: 0.06405844753199653, dphi_b: -0.1532067214025758, dphi_k_st: 0.08954768778863029, dphi_k_sw: 0.09193951234031525, dphi_a_st: -0.09090960599765371, bias: -0.22051436583004}
      inter_leg: {phi_t_st: 0.14578122770558236, phi_il: 0.06847675136793219, phi_k_st: 0.028225030391934972, phi_k_sw: -0.07840717551003475, phi_a_st: 0.004142881772240882, dphi_il: -0.255297706297324, bias: 0.7129832300831144}
      stance_knee: {phi_k_st: -0.13013480154281495, dphi_k_st: 0.03008613040095573, bias: 0.09947348125408582}
      swing_knee: {phi_k_sw: 0.052062606814457416, dphi_k_sw: -0.019092417006901438, bias: -0.10732133566352899}
      stance_ankle: {phi_b: -0.008285716203355406, phi_k_st: -0.06573176694051193, phi_a_st: 0.168756233063777, phi_a_sw: 0.13569734417468876, dphi_t_st: 0.05196063273996542, dphi_il: 0.06299667592065908, dphi_k_st: -0.1600699552133721, dphi_a_st: 0.006527069444289331, dphi_a_sw: 0.04170460278018485, bias: -0.39963102115830956}
      swing_ankle: {phi_a_sw: -0.1029796895838567, dphi_a_sw: 0.057571834818420424, bias: -0.02460198479666475}
      hip_adduction: {phi_a_st: 0.06949092673949689, dphi_a_st: 0.06608279426340903, phi_roll: -0.026553158207849866, phi_yaw: -0.06931135664195219, phi_add: 0.043021939573207456, dphi_roll: 0.2869249534665481, dphi_yaw: 0.06049036660751233, dphi_add: 0.057073970463139785, bias: 0.1834517739400855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9130842627647495, inter_leg: 1.1281780882527517, stance_knee: 0.9945916081921591, swing_knee: 1.0445437686489283, stance_ankle: 1.0109070737098482, swing_ankle: 0.9720651012891991, hip_adduction: 1.0053295341721367}
    pd_gains:
      upper_body: {kp: 36.840291081388386, kd: 1.076203042852964}
      inter_leg: {kp: 28.0903846349526, kd: 0.266638104477751}
      stance_knee: {kp: 39.60576497621874, kd: 1.2913398480063631}
      swing_knee: {kp: 2.699292806137845, kd: 0.0790745821588195}
      stance_ankle: {kp: 34.43636351136098, kd: 0.434958248420778}
      swing_ankle: {kp: 6.697518009396487, kd: 0.46333203325894445}
      hip_adduction: {kp: 15.563642790709077, kd: 1.0995263593356182}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15412642846631644, phi_a_st: 0.07744673118938741, dphi_b: -0.1071864542030782, dphi_k_st: 0.0616662927622951, dphi_k_sw: 0.10550479510921945, dphi_a_st: -0.08858505395786284, bias: -0.21643603794793967}
      inter_leg: {phi_t_st: 0.15262069555369245, phi_il: 0.06626451498969665, phi_k_st: 0.016050385569355775, phi_k_sw: -0.05407397328695469, phi_a_st: 0.006673336072630278, dphi_il: -0.24785484441443412, bias: 0.7208482590970456}
      stance_knee: {phi_k_st: -0.13885651644787853, dphi_k_st: 0.04668058114263558, bias: 0.1359145132621222}
      swing_knee: {phi_k_sw: 0.06823773749922912, dphi_k_sw: -0.017880644106194776, bias: -0.08884083371894551}
      stance_ankle: {phi_b: 0.0011933138026054505, phi_k_st: -0.07270031763373898, phi_a_st: 0.15429238098911519, phi_a_sw: 0.12468120188185722, dphi_t_st: 0.03818446007018514, dphi_il: 0.05107623822853655, dphi_k_st: -0.17084778704462772, dphi_a_st: 0.0032354202779092743, dphi_a_sw: 0.020452272431283936, bias: -0.40495560065740344}
      swing_ankle: {phi_a_sw: -0.03743915190613892, dphi_a_sw: 0.015003830631031816, bias: -0.058748444931834114}
      hip_adduction: {phi_a_st: 0.06427463537266882, dphi_a_st: 0.05998354380521919, phi_roll: -0.030094668329180268, phi_yaw: -0.07874760341114294, phi_add: 0.07496452253493578, dphi_roll: 0.3057319820498037, dphi_yaw: 0.06888122413227343, dphi_add: 0.037651414758053926, bias: 0.16778602150559316}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9846730598677473, inter_leg: 1.1451333947041216, stance_knee: 0.9948812170156417, swing_knee: 1.0792279377498561, stance_ankle: 1.0288212122269549, swing_ankle: 0.9853278898848544, hip_adduction: 1.0052532440219386}
    pd_gains:
      upper_body: {kp: 36.837752873757104, kd: 1.0796316190223885}
      inter_leg: {kp: 28.084327155080967, kd: 0.26240985494370217}
      stance_knee: {kp: 39.647020656142836, kd: 1.2775578429807866}
      swing_knee: {kp: 2.703035140587142, kd: 0.0651395971505454}
      stance_ankle: {kp: 34.44677671323634, kd: 0.42266730773877936}
      swing_ankle: {kp: 6.674942343598752, kd: 0.41855267827361026}
      hip_adduction: {kp: 15.574947332985412, kd: 1.0981199718714436}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09947766891391319, phi_a_st: 0.09273592980410936, dphi_b: -0.15109633201700123, dphi_k_st: 0.08946840319979121, dphi_k_sw: 0.09725173709973312, dphi_a_st: -0.09847823440072515, bias: -0.22271517897533313}
      inter_leg: {phi_t_st: 0.1442608752501549, phi_il: 0.06819571124112848, phi_k_st: 0.04985479415180488, phi_k_sw: -0.06458629028487975, phi_a_st: -0.004895507417663198, dphi_il: -0.2659160654325681, bias: 0.7086905069923832}
      stance_knee: {phi_k_st: -0.13602605641629192, dphi_k_st: 0.04145095007063289, bias: 0.10641766501222304}
      swing_knee: {phi_k_sw: 0.08204451247010523, dphi_k_sw: -0.0033281757270107043, bias: -0.11124122167095443}
      stance_ankle: {phi_b: -0.02159356055747364, phi_k_st: -0.05120152965664857, phi_a_st: 0.17437752519641747, phi_a_sw: 0.120486278991272, dphi_t_st: 0.05633930395349825, dphi_il: 0.06803529709976078, dphi_k_st: -0.14059540939828236, dphi_a_st: 0.0029711067111508494, dphi_a_sw: 0.021442865177435426, bias: -0.3922729954411287}
      swing_ankle: {phi_a_sw: -0.047192109208789725, dphi_a_sw: 0.053879806908706966, bias: -0.05477820143393241}
      hip_adduction: {phi_a_st: 0.07223755987652036, dphi_a_st: 0.061504187121677475, phi_roll: -0.027210731198549176, phi_yaw: -0.11994882973935952, phi_add: 0.09176624114151781, dphi_roll: 0.310145141340711, dphi_yaw: 0.04266802819112008, dphi_add: 0.05639322842149878, bias: 0.178071854822946}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9642319978183732, inter_leg: 1.1321639861039634, stance_knee: 1.0148697831421625, swing_knee: 1.0501069097346238, stance_ankle: 1.0014727856046712, swing_ankle: 0.9755703267598332, hip_adduction: 1.0042095048654875}
    pd_gains:
      upper_body: {kp: 36.850815041255636, kd: 1.0814143367384172}
      inter_leg: {kp: 28.088503739966352, kd: 0.2666086531349034}
      stance_knee: {kp: 39.645386742922014, kd: 1.2664177835037747}
      swing_knee: {kp: 2.6880626839123396, kd: 0.03509934285673537}
      stance_ankle: {kp: 34.4090771464328, kd: 0.42410663527523057}
      swing_ankle: {kp: 6.70369880811006, kd: 0.4340213242611435}
      hip_adduction: {kp: 15.601457267790634, kd: 1.0884648716714787}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15189572909183127, phi_a_st: 0.0988520949509004, dphi_b: -0.1549489927336277, dphi_k_st: 0.09555622774875669, dphi_k_sw: 0.10191812791537261, dphi_a_st: -0.12472074834984055, bias: -0.22573479737998928}
      inter_leg: {phi_t_st: 0.15808177687857577, phi_il: 0.054790034961782835, phi_k_st: -0.010628076581663932, phi_k_sw: -0.05923653187345258, phi_a_st: 0.020970403051468942, dphi_il: -0.25015544770553044, bias: 0.7178372234099932}
      stance_knee: {phi_k_st: -0.12388726434612612, dphi_k_st: 0.0407354299833428, bias: 0.11988608188204669}
      swing_knee: {phi_k_sw: 0.07433648869750664, dphi_k_sw: -0.0293849293808835, bias: -0.09127709653267617}
      stance_ankle: {phi_b: -0.040633185994821956, phi_k_st: -0.05625140321981474, phi_a_st: 0.17653182298076517, phi_a_sw: 0.13373847175459086, dphi_t_st: 0.03753582464773639, dphi_il: 0.06309074837395001, dphi_k_st: -0.17290488210496124, dphi_a_st: 0.01121020256765958, dphi_a_sw: 0.033039186544488966, bias: -0.4125030738155893}
      swing_ankle: {phi_a_sw: -0.04733204675120724, dphi_a_sw: 0.04046686422312738, bias: -0.016352281329046828}
      hip_adduction: {phi_a_st: 0.02616454838470835, dphi_a_st: 0.06354191965272311, phi_roll: -0.02694625969359704, phi_yaw: -0.09546167167442113, phi_add: 0.03991040847573129, dphi_roll: 0.27904745852687723, dphi_yaw: 0.0847014026244037, dphi_add: 0.06229306447037412, bias: 0.17919379127086732}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8980882149542904, inter_leg: 1.1507175016087334, stance_knee: 0.9852666538635768, swing_knee: 1.059983035577952, stance_ankle: 0.9666804910713915, swing_ankle: 0.977098929166097, hip_adduction: 1.0247555852064456}
    pd_gains:
      upper_body: {kp: 36.85833083242737, kd: 1.0737242290646092}
      inter_leg: {kp: 28.076583205467717, kd: 0.2767478975786266}
      stance_knee: {kp: 39.653278062207036, kd: 1.2633087807212715}
      swing_knee: {kp: 2.677221455576223, kd: 0.07175571431792974}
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
      upper_body: {phi_b: 0.1388539842675872, phi_a_st: 0.07748607207305033, dphi_b: -0.1204473651778114, dphi_k_st: 0.08351552854061275, dphi_k_sw: 0.1135984510565829, dphi_a_st: -0.12493019176249616, bias: -0.2126434698995535}
      inter_leg: {phi_t_st: 0.19412770892291767, phi_il: 0.08441374842865362, phi_k_st: 0.014363636882561214, phi_k_sw: -0.03270054051858051, phi_a_st: 0.01597501946894302, dphi_il: -0.28132413228694836, bias: 0.711921542839532}
      stance_knee: {phi_k_st: -0.1374013306408429, dphi_k_st: 0.010200463922397453, bias: 0.11995171936792591}
      swing_knee: {phi_k_sw: 0.07183675646651547, dphi_k_sw: -0.0941863898169469, bias: -0.07513640123997149}
      stance_ankle: {phi_b: -0.0008189292301622971, phi_k_st: -0.05387529948460164, phi_a_st: 0.14704066484091846, phi_a_sw: 0.13604054767416032, dphi_t_st: 0.03636732356375252, dphi_il: 0.07409825571333396, dphi_k_st: -0.1719571260634011, dphi_a_st: 0.0052731309843374674, dphi_a_sw: 0.05394386706415965, bias: -0.3927287820929567}
      swing_ankle: {phi_a_sw: -0.10928253664436059, dphi_a_sw: 0.016253487689597234, bias: -0.007806550181605781}
      hip_adduction: {phi_a_st: 0.02202691005138774, dphi_a_st: 0.04864533260275349, phi_roll: -0.017199632259043425, phi_yaw: -0.08659260759852994, phi_add: 0.09129167438462232, dphi_roll: 0.30098166617503447, dphi_yaw: 0.05358966999424955, dphi_add: 0.0647920591488257, bias: 0.1569434587852071}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639739046313927, inter_leg: 1.133291680532965, stance_knee: 0.9994925951049464, swing_knee: 1.0554887822005314, stance_ankle: 1.0203611229139304, swing_ankle: 0.9793976035510072, hip_adduction: 1.0272831379442}
    pd_gains:
      upper_body: {kp: 36.845525180507494, kd: 1.02608563999672}
      inter_leg: {kp: 28.02184654135308, kd: 0.2502771460675447}
      stance_knee: {kp: 39.61516724704947, kd: 1.2424129663023997}
      swing_knee: {kp: 2.6973250180554342, kd: 0.04789716545246814}
      stance_ankle: {kp: 34.44340601421201, kd: 0.46944179082875825}
      swing_ankle: {kp: 6.681666405063526, kd: 0.4157029355733506}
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
      upper_body: {phi_b: 0.15306735777166747, phi_a_st: 0.08806626116271582, dphi_b: -0.16153419196158367, dphi_k_st: 0.08668139033434748, dphi_k_sw: 0.09553014349918433, dphi_a_st: -0.07301220263093738, bias: -0.22297467195285242}
      inter_leg: {phi_t_st: 0.1537431175785329, phi_il: 0.05229880651624059, phi_k_st: 0.013481993712747824, phi_k_sw: -0.047365308871386194, phi_a_st: 0.022313337213273627, dphi_il: -0.2598142450491608, bias: 0.7110258307793546}
      stance_knee: {phi_k_st: -0.11803075588446256, dphi_k_st: 0.047326669534558934, bias: 0.10662024262111038}
      swing_knee: {phi_k_sw: 0.07151452581062608, dphi_k_sw: -0.009853710616953983, bias: -0.10797937297567659}
      stance_ankle: {phi_b: -0.01885673403920585, phi_k_st: -0.053665828807749616, phi_a_st: 0.17135282871781463, phi_a_sw: 0.12750163288373847, dphi_t_st: 0.03797973826442214, dphi_il: 0.0487671798653159, dphi_k_st: -0.143321048750848, dphi_a_st: 0.0033210861677300894, dphi_a_sw: 0.033565418696066454, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.070875966534746, dphi_a_sw: 0.05430988020288777, bias: -0.04175747079531148}
      hip_adduction: {phi_a_st: 0.05359117178896425, dphi_a_st: 0.05528522214170061, phi_roll: -0.007553170617765939, phi_yaw: -0.07520977820526509, phi_add: 0.04904741453326062, dphi_roll: 0.2620158382383114, dphi_yaw: 0.08030656168953873, dphi_add: 0.061774982179228624, bias: 0.17263431660562428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9401963289015308, inter_leg: 1.1308487561952563, stance_knee: 1.0002952734303028, swing_knee: 1.0264642814238452, stance_ankle: 0.9932036249854298, swing_ankle: 0.9966008158601586, hip_adduction: 1.0022910174825883}
    pd_gains:
      upper_body: {kp: 36.84382100228561, kd: 1.0861245410992757}
      inter_leg: {kp: 28.09527232669182, kd: 0.24938746250687507}
      stance_knee: {kp: 39.59576712939044, kd: 1.2692161018330068}
      swing_knee: {kp: 2.6976434239917793, kd: 0.08666359198536051}
      stance_ankle: {kp: 34.42939313721088, kd: 0.47231118005066247}
      swing_ankle: {kp: 6.682442846528978, kd: 0.467148619618896}
      hip_adduction: {kp: 15.561942657935175, kd: 1.0756328741565309}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10672641240004156, phi_a_st: 0.08958699293257533, dphi_b: -0.1353965133973475, dphi_k_st: 0.07777928981001493, dphi_k_sw: 0.11078289922142218, dphi_a_st: -0.056806087528437, bias: -0.21663830997392633}
      inter_leg: {phi_t_st: 0.14091389090067916, phi_il: 0.057597200183257785, phi_k_st: 0.005448478441443273, phi_k_sw: -0.0586767132507343, phi_a_st: -0.01314557194237663, dphi_il: -0.2443222500889546, bias: 0.7138897097195693}
      stance_knee: {phi_k_st: -0.12370061029910574, dphi_k_st: 0.04322531715304134, bias: 0.12265364291000783}
      swing_knee: {phi_k_sw: 0.09214166007436038, dphi_k_sw: -0.08179580125186073, bias: -0.07847676983770346}
      stance_ankle: {phi_b: -0.03238582512583002, phi_k_st: -0.06425986955645008, phi_a_st: 0.16143415742323033, phi_a_sw: 0.13048878807145395, dphi_t_st: 0.058868517394893856, dphi_il: 0.06362087804219115, dphi_k_st: -0.1588728530938307, dphi_a_st: 0.007414680032099528, dphi_a_sw: 0.05246889031548114, bias: -0.4297870916100057}
      swing_ankle: {phi_a_sw: -0.05202966996949039, dphi_a_sw: 0.061905338386973874, bias: -0.02055644895525155}
      hip_adduction: {phi_a_st: 0.010097128312617134, dphi_a_st: 0.0919383756724383, phi_roll: -0.018120593952575068, phi_yaw: -0.06715160759011103, phi_add: 0.07328279707962305, dphi_roll: 0.2666111353820767, dphi_yaw: 0.08015556185455786, dphi_add: 0.027773113305688234, bias: 0.16665271066035717}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546695423678926, inter_leg: 1.120889546135361, stance_knee: 1.0312298416141925, swing_knee: 1.0402528456167432, stance_ankle: 0.9632645433794681, swing_ankle: 0.9931882658831122, hip_adduction: 1.003862948389582}
    pd_gains:
      upper_body: {kp: 36.848514328419284, kd: 1.0950705196000976}
      inter_leg: {kp: 28.092554514835097, kd: 0.25587445085615884}
      stance_knee: {kp: 39.634668003079746, kd: 1.2685534593815744}
      swing_knee: {kp: 2.686548853986412, kd: 0.08250606640380154}
      stance_ankle: {kp: 34.42998635529931, kd: 0.4326108035109722}
      swing_ankle: {kp: 6.698095957682597, kd: 0.4337518102667117}
      hip_adduction: {kp: 15.584153948101068, kd: 1.0836661368513365}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1392037917463228, phi_a_st: 0.06503435590511912, dphi_b: -0.13096204874271386, dphi_k_st: 0.10428839383017106, dphi_k_sw: 0.10968439967256667, dphi_a_st: -0.06622615116809681, bias: -0.23395222955858802}
      inter_leg: {phi_t_st: 0.1295410513749203, phi_il: 0.06300213594310797, phi_k_st: 0.016643890537727097, phi_k_sw: -0.057497774698414814, phi_a_st: 0.028624798465498383, dphi_il: -0.24653752669741083, bias: 0.7235264933643093}
      stance_knee: {phi_k_st: -0.13578288104130082, dphi_k_st: 0.020270737585101346, bias: 0.1157731246947732}
      swing_knee: {phi_k_sw: 0.08311480540079272, dphi_k_sw: -0.054232334812740465, bias: -0.12614148801449396}
      stance_ankle: {phi_b: -0.003706251967266764, phi_k_st: -0.06748763337159695, phi_a_st: 0.17002380268890457, phi_a_sw: 0.1308208625418652, dphi_t_st: 0.04380899343353535, dphi_il: 0.08100055825425688, dphi_k_st: -0.16501765428984397, dphi_a_st: 0.017756975348057983, dphi_a_sw: 0.036403492340610286, bias: -0.40850323522505344}
      swing_ankle: {phi_a_sw: -0.10051606466872298, dphi_a_sw: 0.05418738592729928, bias: -0.03367306341443862}
      hip_adduction: {phi_a_st: 0.06921813037365904, dphi_a_st: 0.06116603391390852, phi_roll: -0.022735454102508025, phi_yaw: -0.09883441946604743, phi_add: 0.04692932210144182, dphi_roll: 0.29579172677830756, dphi_yaw: 0.05303707479095209, dphi_add: 0.0541249718135352, bias: 0.18045462277314728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96797910375771, inter_leg: 1.13586581945365, stance_knee: 1.007936835836676, swing_knee: 1.0473981009936963, stance_ankle: 0.9725798363318071, swing_ankle: 0.9710970856075392, hip_adduction: 1.0640499796957843}
    pd_gains:
      upper_body: {kp: 36.84186182909966, kd: 1.0790290650669216}
      inter_leg: {kp: 28.087586699322287, kd: 0.2644480788625544}
      stance_knee: {kp: 39.64637755560184, kd: 1.2580772469402999}
      swing_knee: {kp: 2.6856333109756765, kd: 0.09171846798043502}
      stance_ankle: {kp: 34.39581949820811, kd: 0.42506745689550135}
      swing_ankle: {kp: 6.704201389871597, kd: 0.43645266889554507}
      hip_adduction: {kp: 15.567365308952137, kd: 1.0523098545484435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15536135504418716, phi_a_st: 0.1069143499321704, dphi_b: -0.1438817904291055, dphi_k_st: 0.09122284157496907, dphi_k_sw: 0.09196838776201856, dphi_a_st: -0.12370731803227383, bias: -0.23627113315739606}
      inter_leg: {phi_t_st: 0.14664972279436428, phi_il: 0.04868371479537287, phi_k_st: 0.01690412512813736, phi_k_sw: -0.06303173570436554, phi_a_st: 0.014893865407327588, dphi_il: -0.24882588389553198, bias: 0.7320265414768704}
      stance_knee: {phi_k_st: -0.12525818530528504, dphi_k_st: 0.02548813371260389, bias: 0.08977866280451495}
      swing_knee: {phi_k_sw: 0.08089062360809293, dphi_k_sw: -0.052038005673136295, bias: -0.10774499026768637}
      stance_ankle: {phi_b: -0.03864168235340558, phi_k_st: -0.05596973587589768, phi_a_st: 0.19552426208571239, phi_a_sw: 0.13965876945864295, dphi_t_st: 0.03888303079923464, dphi_il: 0.06427440282823477, dphi_k_st: -0.14906482231215043, dphi_a_st: -0.010880456238857836, dphi_a_sw: 0.037261707530484536, bias: -0.40917687735931113}
      swing_ankle: {phi_a_sw: -0.04889868779887055, dphi_a_sw: 0.04596896401918679, bias: -0.007774486262932428}
      hip_adduction: {phi_a_st: 0.02384835968503688, dphi_a_st: 0.053196631974379016, phi_roll: -0.02884825376786477, phi_yaw: -0.09999637856919555, phi_add: 0.10401669208455389, dphi_roll: 0.24685484804492852, dphi_yaw: 0.08714343798277498, dphi_add: 0.057902507821430325, bias: 0.18441350028968986}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9802145616993166, inter_leg: 1.133859168507643, stance_knee: 0.9843965533566585, swing_knee: 1.0434655416150693, stance_ankle: 1.0002268145647788, swing_ankle: 0.9701569518393804, hip_adduction: 1.016443762593331}
    pd_gains:
      upper_body: {kp: 36.8658022747166, kd: 1.0781242924469359}
      inter_leg: {kp: 28.09466733840964, kd: 0.2670597671320447}
      stance_knee: {kp: 39.63565665923315, kd: 1.2654939854454654}
      swing_knee: {kp: 2.7091206877536873, kd: 0.03131693254516936}
      stance_ankle: {kp: 34.446122432350286, kd: 0.41938969989765207}
      swing_ankle: {kp: 6.672445854112395, kd: 0.4902962942616752}
      hip_adduction: {kp: 15.575182959937129, kd: 1.0943250219772238}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08471371848907368, phi_a_st: 0.10230757520400788, dphi_b: -0.15886529434555305, dphi_k_st: 0.08023871836306526, dphi_k_sw: 0.1066763922830968, dphi_a_st: -0.06365469990054229, bias: -0.20642520538440878}
      inter_leg: {phi_t_st: 0.1793445310294295, phi_il: 0.07670555696825739, phi_k_st: -0.0033058549516016495, phi_k_sw: -0.0570801170493536, phi_a_st: 0.0041313670722063055, dphi_il: -0.23521471718544515, bias: 0.7302382649090492}
      stance_knee: {phi_k_st: -0.12089748001461251, dphi_k_st: 0.07580677847421036, bias: 0.11891268990293762}
      swing_knee: {phi_k_sw: 0.0937938344186518, dphi_k_sw: -0.026109980415806616, bias: -0.07713340147539077}
      stance_ankle: {phi_b: -0.022624114956846297, phi_k_st: -0.058114983370952666, phi_a_st: 0.15753671450248766, phi_a_sw: 0.12949418980835392, dphi_t_st: 0.032864699861639056, dphi_il: 0.06445606912597276, dphi_k_st: -0.17221136428927186, dphi_a_st: 0.013916839346141279, dphi_a_sw: 0.05240884752664661, bias: -0.4073940796973859}
      swing_ankle: {phi_a_sw: -0.10991005118851668, dphi_a_sw: 0.02137957804622579, bias: -0.042733688483242285}
      hip_adduction: {phi_a_st: 0.05154773882981299, dphi_a_st: 0.07433720436078206, phi_roll: -0.0016554518413789063, phi_yaw: -0.09321944921969158, phi_add: 0.04483950353663974, dphi_roll: 0.30682150955064497, dphi_yaw: 0.07801268953633156, dphi_add: 0.015146232753286014, bias: 0.16759134970513434}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9096162621680904, inter_leg: 1.1221336652793947, stance_knee: 0.9934890195644802, swing_knee: 1.0453067025638483, stance_ankle: 0.9632196580623209, swing_ankle: 0.9510612058335426, hip_adduction: 1.0214453392762683}
    pd_gains:
      upper_body: {kp: 36.843718117306814, kd: 1.0932038010866802}
      inter_leg: {kp: 28.09989536513733, kd: 0.2834395696586201}
      stance_knee: {kp: 39.65913455505876, kd: 1.2796206460456219}
      swing_knee: {kp: 2.693787144633402, kd: 0.08284283691666744}
      stance_ankle: {kp: 34.399461748372914, kd: 0.45732278525753634}
      swing_ankle: {kp: 6.663791093482236, kd: 0.46378225004700635}
      hip_adduction: {kp: 15.56943868912051, kd: 1.091724926228289}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1517944110262181, phi_a_st: 0.059083231226939835, dphi_b: -0.12194187513883739, dphi_k_st: 0.0725284217933417, dphi_k_sw: 0.10516772837787844, dphi_a_st: -0.09206528550298895, bias: -0.23744686708147034}
      inter_leg: {phi_t_st: 0.13839293693593868, phi_il: 0.0637273941461686, phi_k_st: 0.023447083926310883, phi_k_sw: -0.04564909611669538, phi_a_st: 0.00863196245241955, dphi_il: -0.23222670947105897, bias: 0.705139068903973}
      stance_knee: {phi_k_st: -0.11756448883340977, dphi_k_st: 0.04281607066169584, bias: 0.11705229641291522}
      swing_knee: {phi_k_sw: 0.1074868132488203, dphi_k_sw: 0.0022750386515068208, bias: -0.07333166791425624}
      stance_ankle: {phi_b: -0.032087682328809736, phi_k_st: -0.08427780049767353, phi_a_st: 0.14834905716077088, phi_a_sw: 0.12998259539098458, dphi_t_st: 0.035078306615977384, dphi_il: 0.06825256952436921, dphi_k_st: -0.16852764802921072, dphi_a_st: 0.01929298275584356, dphi_a_sw: 0.027520661727886263, bias: -0.41239300203578694}
      swing_ankle: {phi_a_sw: -0.08869612990934912, dphi_a_sw: 0.058408079128720806, bias: -0.023572000900358627}
      hip_adduction: {phi_a_st: 0.03090535433686293, dphi_a_st: 0.06612689805948352, phi_roll: -0.0069917275474495, phi_yaw: -0.10186229328862184, phi_add: 0.08449558539839691, dphi_roll: 0.300328420249671, dphi_yaw: 0.0529834882275112, dphi_add: 0.0350942390289313, bias: 0.18177180693971548}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9127161491431716, inter_leg: 1.1352980422862406, stance_knee: 0.9908274996414561, swing_knee: 1.0589639779585045, stance_ankle: 0.9864284415102735, swing_ankle: 0.97843666395979, hip_adduction: 1.0101973893289968}
    pd_gains:
      upper_body: {kp: 36.85179619387951, kd: 1.0843623230869934}
      inter_leg: {kp: 28.07085390316529, kd: 0.25895495855455847}
      stance_knee: {kp: 39.627623777176304, kd: 1.2808759058706423}
      swing_knee: {kp: 2.687905029109071, kd: 0.05654169702479086}
      stance_ankle: {kp: 34.44265504328171, kd: 0.44116409153239117}
      swing_ankle: {kp: 6.681724880315772, kd: 0.43219018289972444}
      hip_adduction: {kp: 15.553678233511535, kd: 1.0960629516962934}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13333358899073947, phi_a_st: 0.10228397027039769, dphi_b: -0.10617782335121816, dphi_k_st: 0.05953150496627424, dphi_k_sw: 0.10849046803368224, dphi_a_st: -0.06638998351304258, bias: -0.2506908944201691}
      inter_leg: {phi_t_st: 0.1628412524342108, phi_il: 0.07823033051170374, phi_k_st: 0.014370718023714684, phi_k_sw: -0.06855292327153026, phi_a_st: 0.018670099863491205, dphi_il: -0.23077335647657932, bias: 0.7227198653543346}
      stance_knee: {phi_k_st: -0.12149384574879157, dphi_k_st: 0.08039936087440067, bias: 0.14212207317833148}
      swing_knee: {phi_k_sw: 0.13001235527882443, dphi_k_sw: -0.09127621802605655, bias: -0.09628512969289563}
      stance_ankle: {phi_b: -0.0019578801193251196, phi_k_st: -0.07027356963196411, phi_a_st: 0.15381599186965822, phi_a_sw: 0.13788139429965307, dphi_t_st: 0.04171278543446303, dphi_il: 0.06357379997213546, dphi_k_st: -0.1885494254287907, dphi_a_st: -0.0070546620109369585, dphi_a_sw: 0.06937905805578486, bias: -0.40680159086166723}
      swing_ankle: {phi_a_sw: -0.04228005177210221, dphi_a_sw: 0.020618027643361424, bias: -0.015032448849149631}
      hip_adduction: {phi_a_st: 0.02805727304324694, dphi_a_st: 0.03343393986466046, phi_roll: -0.0303252084923183, phi_yaw: -0.08480440676896812, phi_add: 0.10378699952809718, dphi_roll: 0.29636995147586304, dphi_yaw: 0.06031685297410657, dphi_add: 0.029954892315712828, bias: 0.15210229946448428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9285075960216304, inter_leg: 1.1242740395207713, stance_knee: 1.0036387681760897, swing_knee: 1.0593963098383836, stance_ankle: 1.0255146299339202, swing_ankle: 0.9824797913232033, hip_adduction: 1.0114473549344751}
    pd_gains:
      upper_body: {kp: 36.85392746735848, kd: 1.0824226054953765}
      inter_leg: {kp: 28.083885013904556, kd: 0.2482248606817722}
      stance_knee: {kp: 39.63185430668699, kd: 1.2601488052047476}
      swing_knee: {kp: 2.6948003720901843, kd: 0.07723882827095327}
      stance_ankle: {kp: 34.43934149466286, kd: 0.4274088864771328}
      swing_ankle: {kp: 6.708167850172149, kd: 0.40620956427362553}
      hip_adduction: {kp: 15.559060682961054, kd: 1.0903425328871807}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1500269276933408, phi_a_st: 0.0832910225526937, dphi_b: -0.1276247075294784, dphi_k_st: 0.08072311292696475, dphi_k_sw: 0.07401215802568147, dphi_a_st: -0.07377151118020916, bias: -0.21578925928469747}
      inter_leg: {phi_t_st: 0.14736706849346298, phi_il: 0.056194758396269924, phi_k_st: 0.04874475606786173, phi_k_sw: -0.0584782173980551, phi_a_st: 0.02330729439984102, dphi_il: -0.2494129500188655, bias: 0.7149510622346156}
      stance_knee: {phi_k_st: -0.1284066783657963, dphi_k_st: 0.04536864940576504, bias: 0.10585239172034305}
      swing_knee: {phi_k_sw: 0.08863490284334563, dphi_k_sw: -0.00023420635575211986, bias: -0.12045759332015081}
      stance_ankle: {phi_b: -0.03293804683112027, phi_k_st: -0.05502776225317729, phi_a_st: 0.1514259097846052, phi_a_sw: 0.11976122460880313, dphi_t_st: 0.030494093494423592, dphi_il: 0.04909379138983109, dphi_k_st: -0.15006293246627403, dphi_a_st: 0.0007548863397359316, dphi_a_sw: 0.02734278152050022, bias: -0.40571194692617746}
      swing_ankle: {phi_a_sw: -0.03337155490175241, dphi_a_sw: 0.05742093781199795, bias: -0.014092704127855009}
      hip_adduction: {phi_a_st: 0.06951666716488078, dphi_a_st: 0.0577694591644433, phi_roll: -0.002454757133006612, phi_yaw: -0.12718684910371778, phi_add: 0.0531682517884335, dphi_roll: 0.2717530664005242, dphi_yaw: 0.0628992510544695, dphi_add: 0.03664998926961452, bias: 0.17296814693573476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9653532211553716, inter_leg: 1.1192612854656918, stance_knee: 0.9922850508807889, swing_knee: 1.054611624996548, stance_ankle: 0.9758582761221404, swing_ankle: 0.9760445129050133, hip_adduction: 1.0110018741356037}
    pd_gains:
      upper_body: {kp: 36.850852612636615, kd: 1.0852531300875368}
      inter_leg: {kp: 28.08136980909149, kd: 0.2633146508778182}
      stance_knee: {kp: 39.65371052055281, kd: 1.265480947747178}
      swing_knee: {kp: 2.7046862538488434, kd: 0.08592829824955452}
      stance_ankle: {kp: 34.42159642805617, kd: 0.42385230989818085}
      swing_ankle: {kp: 6.7059629136869985, kd: 0.4128542221137791}
      hip_adduction: {kp: 15.565598357775707, kd: 1.0656251001015506}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13881237682691566, phi_a_st: 0.08484585763016722, dphi_b: -0.1557286545412983, dphi_k_st: 0.06639022738562933, dphi_k_sw: 0.12161368886397275, dphi_a_st: -0.0680050461140298, bias: -0.22786571510403825}
      inter_leg: {phi_t_st: 0.15402135997756736, phi_il: 0.05519154496353682, phi_k_st: 0.020424067648030297, phi_k_sw: -0.0604537575719344, phi_a_st: -0.0008427204517732351, dphi_il: -0.24558337329438948, bias: 0.7180475595191034}
      stance_knee: {phi_k_st: -0.14049063681051607, dphi_k_st: 0.036014249368932334, bias: 0.10367265477421275}
      swing_knee: {phi_k_sw: 0.08809845889580498, dphi_k_sw: -0.05111967935305055, bias: -0.09659676386013491}
      stance_ankle: {phi_b: -0.03566458453709368, phi_k_st: -0.06027999721897886, phi_a_st: 0.1504663168222704, phi_a_sw: 0.13293319322889358, dphi_t_st: 0.04033421300086199, dphi_il: 0.06186075375441007, dphi_k_st: -0.1477354689074651, dphi_a_st: -0.0046437622650509665, dphi_a_sw: 0.03105068602589136, bias: -0.42295450593395706}
      swing_ankle: {phi_a_sw: -0.05383571771782386, dphi_a_sw: 0.03534114296474056, bias: -0.015895589067962828}
      hip_adduction: {phi_a_st: 0.0145088180207923, dphi_a_st: 0.08378129780577745, phi_roll: -0.0198363706103284, phi_yaw: -0.07453095027113389, phi_add: 0.07647827942048109, dphi_roll: 0.2676554094705051, dphi_yaw: 0.06422095754031587, dphi_add: 0.01353403314502883, bias: 0.1642257292031713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308798777990154, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.049334566493817, stance_ankle: 0.9664312804411916, swing_ankle: 0.9737994371584461, hip_adduction: 1.0246105567315196}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.098760813764183}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.63062092779961, kd: 1.2677421926506665}
      swing_knee: {kp: 2.686583204813138, kd: 0.08236643736129591}
      stance_ankle: {kp: 34.44610717028331, kd: 0.44315772097796025}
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
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.1063377853653533, dphi_b: -0.10718729820024392, dphi_k_st: 0.055803894934967097, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.07242098638390301, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.1827485141463448, phi_il: 0.065186018607878, phi_k_st: 0.023605293846186568, phi_k_sw: -0.06358278928047216, phi_a_st: 0.006222961109273496, dphi_il: -0.23560135649066735, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.13518452215872676, dphi_k_st: 0.06243997648454476, bias: 0.11064584448890975}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08342234885447869, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.0019531223837736473, phi_k_st: -0.05198658236922312, phi_a_st: 0.169485183940158, phi_a_sw: 0.13732190402648964, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.16557685893052002, dphi_a_st: 0.0005976650124524109, dphi_a_sw: 0.061453815958237866, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.04012235743282861, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.06366286097027535, dphi_a_st: 0.12261291802750995, phi_roll: -0.032270489592201926, phi_yaw: -0.09119191891047491, phi_add: 0.10520195254551573, dphi_roll: 0.29850381666711484, dphi_yaw: 0.050453559891114046, dphi_add: 0.043530080605622724, bias: 0.1578306793352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9247368597682459, inter_leg: 1.1205894287695963, stance_knee: 0.99734444639576, swing_knee: 1.0495265372200653, stance_ankle: 0.9959685198152751, swing_ankle: 0.9768228680218688, hip_adduction: 1.0675937590520836}
    pd_gains:
      upper_body: {kp: 36.84737464309563, kd: 1.0844981790138537}
      inter_leg: {kp: 28.08154695511917, kd: 0.2657749622568507}
      stance_knee: {kp: 39.65127308800851, kd: 1.2647701529804432}
      swing_knee: {kp: 2.6998303573099682, kd: 0.07136406403157382}
      stance_ankle: {kp: 34.42687825637777, kd: 0.46257554221985187}
      swing_ankle: {kp: 6.679070062688401, kd: 0.4300153775312606}
      hip_adduction: {kp: 15.574022787353128, kd: 1.102669054129806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13627078916917823, phi_a_st: 0.0813217693048537, dphi_b: -0.14992075526650184, dphi_k_st: 0.08653139338292556, dphi_k_sw: 0.10259323951105592, dphi_a_st: -0.09457152571136714, bias: -0.22524444380876313}
      inter_leg: {phi_t_st: 0.15377193883756496, phi_il: 0.05210081297501714, phi_k_st: 0.03357077550726347, phi_k_sw: -0.05805259351982549, phi_a_st: -0.002472322003002408, dphi_il: -0.2450559364122882, bias: 0.7211971702169412}
      stance_knee: {phi_k_st: -0.12785503320556665, dphi_k_st: 0.06063058323118127, bias: 0.1133990267108674}
      swing_knee: {phi_k_sw: 0.09084933608460077, dphi_k_sw: -0.019966953578417216, bias: -0.0934998861481344}
      stance_ankle: {phi_b: -0.04989701745331792, phi_k_st: -0.04814596152341933, phi_a_st: 0.1531251215527536, phi_a_sw: 0.136714258187907, dphi_t_st: 0.044786435289760756, dphi_il: 0.06304546835820019, dphi_k_st: -0.1743228551929264, dphi_a_st: 0.013031478874189982, dphi_a_sw: 0.03260428685366852, bias: -0.4098210172677768}
      swing_ankle: {phi_a_sw: -0.07432736708327094, dphi_a_sw: 0.058056583279677436, bias: -0.055422533483690424}
      hip_adduction: {phi_a_st: 0.06825013922042122, dphi_a_st: 0.06487351186654403, phi_roll: -0.014052980355675109, phi_yaw: -0.09025132486824886, phi_add: 0.09815301542414366, dphi_roll: 0.3114332997117739, dphi_yaw: 0.062435112169442905, dphi_add: 0.03330974403811557, bias: 0.18758362896650152}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9554628518878031, inter_leg: 1.145678749864786, stance_knee: 0.9760868524442534, swing_knee: 1.047836486200323, stance_ankle: 1.0079048503797035, swing_ankle: 0.9818162013506322, hip_adduction: 1.008866751491284}
    pd_gains:
      upper_body: {kp: 36.83553727906101, kd: 1.1001369003937616}
      inter_leg: {kp: 28.08006984780239, kd: 0.2828279968413812}
      stance_knee: {kp: 39.63180413566857, kd: 1.2580505897102086}
      swing_knee: {kp: 2.6838390690324454, kd: 0.060246159744345155}
      stance_ankle: {kp: 34.431454587991034, kd: 0.4234990067122141}
      swing_ankle: {kp: 6.668540050267698, kd: 0.41423318883674}
      hip_adduction: {kp: 15.569372587264013, kd: 1.0772564670859586}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14322717433970722, phi_a_st: 0.06013374729929105, dphi_b: -0.1279191886344483, dphi_k_st: 0.07265594005978915, dphi_k_sw: 0.09296439878645532, dphi_a_st: -0.09364320084199719, bias: -0.21737405069694074}
      inter_leg: {phi_t_st: 0.14557119105884603, phi_il: 0.05618165866308214, phi_k_st: 0.033499685657568695, phi_k_sw: -0.06506274128385152, phi_a_st: 0.004796002706422371, dphi_il: -0.2484559991249732, bias: 0.7152485217481467}
      stance_knee: {phi_k_st: -0.1123009023966881, dphi_k_st: 0.02331607240877445, bias: 0.11532207779501734}
      swing_knee: {phi_k_sw: 0.09102634595697849, dphi_k_sw: -0.026440500643615174, bias: -0.12837169043661883}
      stance_ankle: {phi_b: -0.007292987738970288, phi_k_st: -0.050253862757695444, phi_a_st: 0.15130719861977085, phi_a_sw: 0.13854191036049499, dphi_t_st: 0.027521988417958936, dphi_il: 0.08139589796228054, dphi_k_st: -0.16128518737749384, dphi_a_st: 0.02239545516922401, dphi_a_sw: 0.04815760672254002, bias: -0.3995263582311908}
      swing_ankle: {phi_a_sw: -0.10258356998801511, dphi_a_sw: 0.05762570427212548, bias: -0.021525218934768088}
      hip_adduction: {phi_a_st: 0.07306873012802607, dphi_a_st: 0.06726995756544116, phi_roll: -0.028016390499040523, phi_yaw: -0.07439088337716676, phi_add: 0.03934398704980788, dphi_roll: 0.29111356557347295, dphi_yaw: 0.06619869117678853, dphi_add: 0.05011236363446189, bias: 0.1788727854620865}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9826400057968675, inter_leg: 1.1386067271177047, stance_knee: 0.9963178667768438, swing_knee: 1.0844241734311126, stance_ankle: 0.9864848574578151, swing_ankle: 0.9770166477452754, hip_adduction: 1.0025587757340453}
    pd_gains:
      upper_body: {kp: 36.85249156226775, kd: 1.0794216176404454}
      inter_leg: {kp: 28.042270724999085, kd: 0.2540000002182454}
      stance_knee: {kp: 39.647170744396966, kd: 1.2791099786252083}
      swing_knee: {kp: 2.708176669672574, kd: 0.0714828491991774}
      stance_ankle: {kp: 34.435285251591274, kd: 0.4608380183703401}
      swing_ankle: {kp: 6.678651772202774, kd: 0.42268288326484516}
      hip_adduction: {kp: 15.571428701508866, kd: 1.0677047658255379}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14348526074166398, phi_a_st: 0.08517078001188613, dphi_b: -0.15290253534550122, dphi_k_st: 0.09995470973954056, dphi_k_sw: 0.10528635894498617, dphi_a_st: -0.09518348912083661, bias: -0.2203267501594439}
      inter_leg: {phi_t_st: 0.13494780468958673, phi_il: 0.06357999575384979, phi_k_st: 0.03046707965313107, phi_k_sw: -0.06358868615570591, phi_a_st: 0.012865872148125894, dphi_il: -0.24544819137666277, bias: 0.7223344946309939}
      stance_knee: {phi_k_st: -0.12038456548049153, dphi_k_st: 0.031598577385429004, bias: 0.10110744012849025}
      swing_knee: {phi_k_sw: 0.055457814153525894, dphi_k_sw: -0.020635288962645246, bias: -0.11429178096632853}
      stance_ankle: {phi_b: -0.04229009147885082, phi_k_st: -0.05976900138124884, phi_a_st: 0.16337093497142224, phi_a_sw: 0.12445961528335785, dphi_t_st: 0.04460491834039124, dphi_il: 0.06552716208712414, dphi_k_st: -0.15681181057113305, dphi_a_st: 0.009188390592939646, dphi_a_sw: 0.024218665940461983, bias: -0.39923118861685203}
      swing_ankle: {phi_a_sw: -0.0518107895194537, dphi_a_sw: 0.058684281269123735, bias: -0.03448980179621372}
      hip_adduction: {phi_a_st: 0.06722405585593792, dphi_a_st: 0.06723987445082553, phi_roll: -0.02581564858440266, phi_yaw: -0.0960190122667202, phi_add: 0.09924572657203265, dphi_roll: 0.3124917509783281, dphi_yaw: 0.056096049583792724, dphi_add: 0.05202951483499338, bias: 0.18206109305397902}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9472545337146673, inter_leg: 1.1355747131880094, stance_knee: 1.0061344253295625, swing_knee: 1.0519354674281203, stance_ankle: 0.9665704042077023, swing_ankle: 0.965635407153439, hip_adduction: 1.0720061433931996}
    pd_gains:
      upper_body: {kp: 36.86171776112915, kd: 1.0829550656843436}
      inter_leg: {kp: 28.098020337445877, kd: 0.2533406010030929}
      stance_knee: {kp: 39.64156918031806, kd: 1.2736371117152867}
      swing_knee: {kp: 2.7013180448223664, kd: 0.09968369380964642}
      stance_ankle: {kp: 34.39937185205983, kd: 0.41354085785730504}
      swing_ankle: {kp: 6.70643404084418, kd: 0.43501586623825833}
      hip_adduction: {kp: 15.570488150350034, kd: 1.0966602877081333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1523765803709103, phi_a_st: 0.10056359293256538, dphi_b: -0.14780530091789731, dphi_k_st: 0.05849987978237245, dphi_k_sw: 0.09634280590576996, dphi_a_st: -0.1357057933661871, bias: -0.22947151382791142}
      inter_leg: {phi_t_st: 0.1641427446972344, phi_il: 0.047445194118997024, phi_k_st: 0.022155687204905503, phi_k_sw: -0.06979110956982527, phi_a_st: 0.028215018894457874, dphi_il: -0.25473438061928183, bias: 0.725671429609729}
      stance_knee: {phi_k_st: -0.11793060197420663, dphi_k_st: 0.04597721078299834, bias: 0.1386996875820208}
      swing_knee: {phi_k_sw: 0.05972476461073002, dphi_k_sw: -0.05086038570938372, bias: -0.11241375106097515}
      stance_ankle: {phi_b: -0.03310809668821317, phi_k_st: -0.050854976550414585, phi_a_st: 0.17207656593453322, phi_a_sw: 0.12844602832455163, dphi_t_st: 0.04310700859883772, dphi_il: 0.07276977224740423, dphi_k_st: -0.15183036943478972, dphi_a_st: -0.014903905775587364, dphi_a_sw: 0.0592472509845179, bias: -0.4124792460288753}
      swing_ankle: {phi_a_sw: -0.04851342975065703, dphi_a_sw: 0.03540812600293783, bias: -0.007681267732191511}
      hip_adduction: {phi_a_st: 0.02889425631272465, dphi_a_st: 0.04156156253314219, phi_roll: -0.0007819649486426727, phi_yaw: -0.0981798806053567, phi_add: 0.10657279684583203, dphi_roll: 0.25007035515999754, dphi_yaw: 0.08924980867371578, dphi_add: 0.030451947751307402, bias: 0.18520065505900693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9463840924958247, inter_leg: 1.1344280863414153, stance_knee: 0.9948086602463623, swing_knee: 1.0285866124547378, stance_ankle: 1.003920118871414, swing_ankle: 0.9912409669328738, hip_adduction: 0.9964552268494469}
    pd_gains:
      upper_body: {kp: 36.85027325888906, kd: 1.0829650168529765}
      inter_leg: {kp: 28.06625838998104, kd: 0.2624326912306899}
      stance_knee: {kp: 39.60004120033683, kd: 1.2676997638178948}
      swing_knee: {kp: 2.707139017976389, kd: 0.07070290501929634}
      stance_ankle: {kp: 34.42985768787838, kd: 0.447624985909494}
      swing_ankle: {kp: 6.66148090905253, kd: 0.46289227277349415}
      hip_adduction: {kp: 15.572400098023747, kd: 1.098587831796742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10825678391913034, phi_a_st: 0.07762193240680372, dphi_b: -0.123040800830913, dphi_k_st: 0.058276016495690135, dphi_k_sw: 0.11568310860129237, dphi_a_st: -0.06614740878980555, bias: -0.2230238932018761}
      inter_leg: {phi_t_st: 0.15719406136895456, phi_il: 0.05281675408246711, phi_k_st: 0.027400885692805885, phi_k_sw: -0.0666027425855209, phi_a_st: 0.02636043986163151, dphi_il: -0.2533238572783296, bias: 0.709739678442964}
      stance_knee: {phi_k_st: -0.11693437273639247, dphi_k_st: 0.037554209117872384, bias: 0.13074080997283954}
      swing_knee: {phi_k_sw: 0.0870443963028134, dphi_k_sw: -0.081780461315356, bias: -0.08858475390560513}
      stance_ankle: {phi_b: -0.01683024927605503, phi_k_st: -0.0830394893274178, phi_a_st: 0.16590994970696382, phi_a_sw: 0.12309927346780752, dphi_t_st: 0.04477041930122278, dphi_il: 0.06342454294485153, dphi_k_st: -0.18415513226952307, dphi_a_st: -0.007233415256281968, dphi_a_sw: 0.06938399796976105, bias: -0.4257523179262368}
      swing_ankle: {phi_a_sw: -0.05351790705907339, dphi_a_sw: 0.055775377895053546, bias: -0.025721115226677683}
      hip_adduction: {phi_a_st: 0.01776420661231682, dphi_a_st: 0.034463792406182275, phi_roll: -0.025447024308112395, phi_yaw: -0.07311794911423877, phi_add: 0.09898988785279586, dphi_roll: 0.30290237330948827, dphi_yaw: 0.05435672384568334, dphi_add: 0.014448171078174286, bias: 0.16875172478617081}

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
    learning_rates: {upper_body: 0.9227598256775673, inter_leg: 1.1129754718529976, stance_knee: 0.9771944704161003, swing_knee: 1.046525862077702, stance_ankle: 0.9880259831058401, swing_ankle: 0.9835484452988448, hip_adduction: 1.0693811059751552}
    pd_gains:
      upper_body: {kp: 36.85073059325569, kd: 1.0823255091225603}
      inter_leg: {kp: 28.07379223692572, kd: 0.25701745150031347}
      stance_knee: {kp: 39.651041732000955, kd: 1.2916110155171219}
      swing_knee: {kp: 2.6880865303362063, kd: 0.07044747445034151}
      stance_ankle: {kp: 34.42427855584505, kd: 0.462852755919791}
      swing_ankle: {kp: 6.703397800441462, kd: 0.42402091713555135}
      hip_adduction: {kp: 15.573532701726402, kd: 1.0981892103659276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13026399175901368, phi_a_st: 0.0871813431179989, dphi_b: -0.1414872953293842, dphi_k_st: 0.06549929151346454, dphi_k_sw: 0.10174066821123721, dphi_a_st: -0.07446268825143541, bias: -0.22585391189525203}
      inter_leg: {phi_t_st: 0.1492052131556483, phi_il: 0.05498580505179337, phi_k_st: 0.014705425526830435, phi_k_sw: -0.0633138539263974, phi_a_st: 0.008124655606357443, dphi_il: -0.2411262666925999, bias: 0.7113176704374002}
      stance_knee: {phi_k_st: -0.12533835272419303, dphi_k_st: 0.06621621277846777, bias: 0.10979851632859136}
      swing_knee: {phi_k_sw: 0.09072754318610336, dphi_k_sw: -0.0753578650427276, bias: -0.09197387506993025}
      stance_ankle: {phi_b: -0.03196392995607862, phi_k_st: -0.0494871930878724, phi_a_st: 0.15031417772557454, phi_a_sw: 0.13434574463933902, dphi_t_st: 0.05454020584798246, dphi_il: 0.08399173730481367, dphi_k_st: -0.16077987970568408, dphi_a_st: -0.020616845885127015, dphi_a_sw: 0.040765182418693986, bias: -0.41359227774778895}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.056433817407184256, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.072085273932046, dphi_a_st: 0.04299431776836498, phi_roll: -0.007461546700650765, phi_yaw: -0.09497499455202724, phi_add: 0.09664918689676377, dphi_roll: 0.305828974834265, dphi_yaw: 0.06537205362451894, dphi_add: 0.033767264787693, bias: 0.15866777930760081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9051053029578897, inter_leg: 1.135254056526681, stance_knee: 0.9775833047764769, swing_knee: 1.055747974992838, stance_ankle: 0.9868678637937447, swing_ankle: 0.9858446223002533, hip_adduction: 1.0128424375185097}
    pd_gains:
      upper_body: {kp: 36.84351991276497, kd: 1.0820766206158248}
      inter_leg: {kp: 28.07565131509162, kd: 0.26006653732815405}
      stance_knee: {kp: 39.64838530065076, kd: 1.27626635650543}
      swing_knee: {kp: 2.6816648011312836, kd: 0.08165050532371443}
      stance_ankle: {kp: 34.41383882462349, kd: 0.46860656960026525}
      swing_ankle: {kp: 6.661007300012632, kd: 0.4255449949129172}
      hip_adduction: {kp: 15.585319642713955, kd: 1.105989589525598}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13268960783450529, phi_a_st: 0.07817638839030044, dphi_b: -0.10509542721167618, dphi_k_st: 0.061327972576525676, dphi_k_sw: 0.11495148068007169, dphi_a_st: -0.08752458081254703, bias: -0.24440810299563076}
      inter_leg: {phi_t_st: 0.13044207207359038, phi_il: 0.07524559603693715, phi_k_st: 0.04166274785591166, phi_k_sw: -0.06865233716194374, phi_a_st: 0.02075392139005478, dphi_il: -0.25815309410185455, bias: 0.7171379097965023}
      stance_knee: {phi_k_st: -0.120065110914327, dphi_k_st: 0.0713905362577024, bias: 0.13135785232863648}
      swing_knee: {phi_k_sw: 0.0809038037225159, dphi_k_sw: -0.09548731387632743, bias: -0.07975424708434778}
      stance_ankle: {phi_b: -0.017203686795306074, phi_k_st: -0.07824347736812964, phi_a_st: 0.16815157102279826, phi_a_sw: 0.13699944366043001, dphi_t_st: 0.035568436542205505, dphi_il: 0.08920580310092993, dphi_k_st: -0.17947246090872745, dphi_a_st: 0.025376492159808053, dphi_a_sw: 0.0391847014696658, bias: -0.39488557497865345}
      swing_ankle: {phi_a_sw: -0.08805717032333958, dphi_a_sw: 0.01436747266816293, bias: -0.016914277715267212}
      hip_adduction: {phi_a_st: 0.030623322354360643, dphi_a_st: 0.023115017426159318, phi_roll: -0.03338311440329193, phi_yaw: -0.08685492704481598, phi_add: 0.10584668786211941, dphi_roll: 0.2961828059114568, dphi_yaw: 0.05570102313481594, dphi_add: 0.029547028392258937, bias: 0.16705685186247682}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.948595166122453, inter_leg: 1.1337236678159783, stance_knee: 1.0034386899378813, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9778811265051881, hip_adduction: 1.020639516452686}
    pd_gains:
      upper_body: {kp: 36.84106160305473, kd: 1.102506186232712}
      inter_leg: {kp: 28.020161849996114, kd: 0.25214105955639565}
      stance_knee: {kp: 39.61409717910257, kd: 1.2827997910436382}
      swing_knee: {kp: 2.71873692454182, kd: 0.05359468200408613}
      stance_ankle: {kp: 34.394109343831296, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.684312260674969, kd: 0.4150460639827241}
      hip_adduction: {kp: 15.620107310016499, kd: 1.0970343539519467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14002599963119136, phi_a_st: 0.05734018020686193, dphi_b: -0.15762379176076902, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.0866817961048585, bias: -0.2366514911788339}
      inter_leg: {phi_t_st: 0.15413672178671625, phi_il: 0.053043672713408645, phi_k_st: 0.03377995803108643, phi_k_sw: -0.0773882332724935, phi_a_st: 0.025550441964897818, dphi_il: -0.2502585490308702, bias: 0.7262535593597981}
      stance_knee: {phi_k_st: -0.12751243323294975, dphi_k_st: 0.0251294683312535, bias: 0.12630430420462485}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.018731135258876774, bias: -0.08518002888595863}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.06916277569881707, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.03804983661731806, dphi_il: 0.06332144520640551, dphi_k_st: -0.16527275500185853, dphi_a_st: 0.008384126261725657, dphi_a_sw: 0.043850211501241444, bias: -0.40282226777424956}
      swing_ankle: {phi_a_sw: -0.060464049178409876, dphi_a_sw: 0.050384563136699284, bias: -0.03963930779454627}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.06504661747842035, phi_roll: -0.013285805043406297, phi_yaw: -0.0721156482101881, phi_add: 0.04921152432930201, dphi_roll: 0.28725902996540004, dphi_yaw: 0.06154544508233182, dphi_add: 0.06265957676913222, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9642319978183732, inter_leg: 1.1398747566532326, stance_knee: 0.9814255257048826, swing_knee: 1.0501069097346238, stance_ankle: 0.9716011826830141, swing_ankle: 0.9683494919793205, hip_adduction: 1.0670781266455078}
    pd_gains:
      upper_body: {kp: 36.8306231102644, kd: 1.0814143367384172}
      inter_leg: {kp: 28.088751671336272, kd: 0.2599245694321849}
      stance_knee: {kp: 39.645386742922014, kd: 1.2587728578909412}
      swing_knee: {kp: 2.6822740573341752, kd: 0.0913270982367905}
      stance_ankle: {kp: 34.44606839975523, kd: 0.42410663527523057}
      swing_ankle: {kp: 6.70369880811006, kd: 0.4340213242611435}
      hip_adduction: {kp: 15.568523915713968, kd: 1.0610202021699455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15189572909183127, phi_a_st: 0.08124104634177834, dphi_b: -0.13510214818497746, dphi_k_st: 0.09555622774875669, dphi_k_sw: 0.10094148652987793, dphi_a_st: -0.07828238345905608, bias: -0.23359181133425932}
      inter_leg: {phi_t_st: 0.14027683892475884, phi_il: 0.054790034961782835, phi_k_st: 0.015673471405406474, phi_k_sw: -0.06977987222730507, phi_a_st: 0.0074592174810531745, dphi_il: -0.25015544770553044, bias: 0.71441323030741}
      stance_knee: {phi_k_st: -0.1185880869330805, dphi_k_st: 0.028124371822172717, bias: 0.1291919708923432}
      swing_knee: {phi_k_sw: 0.07433648869750664, dphi_k_sw: -0.047757072077655977, bias: -0.08562803958973143}
      stance_ankle: {phi_b: -0.040633185994821956, phi_k_st: -0.05306834602118215, phi_a_st: 0.19431185099620848, phi_a_sw: 0.13056803918829166, dphi_t_st: 0.03753582464773639, dphi_il: 0.06515751193974102, dphi_k_st: -0.15738468906060524, dphi_a_st: -0.01896629456261778, dphi_a_sw: 0.060221596410691566, bias: -0.4125030738155893}
      swing_ankle: {phi_a_sw: -0.10681507829011568, dphi_a_sw: 0.05185052357158658, bias: -0.016352281329046828}
      hip_adduction: {phi_a_st: 0.02616454838470835, dphi_a_st: 0.040585758380710144, phi_roll: -0.0008476285514361168, phi_yaw: -0.08932238768862141, phi_add: 0.10688633235531367, dphi_roll: 0.2563405985085612, dphi_yaw: 0.056257134756304936, dphi_add: 0.06229306447037412, bias: 0.18284981188024582}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9706432954674808, inter_leg: 1.1146870406919298, stance_knee: 0.9799013899913218, swing_knee: 1.0484126229532, stance_ankle: 0.9702829723902924, swing_ankle: 0.978713764481182, hip_adduction: 1.0060357937760678}
    pd_gains:
      upper_body: {kp: 36.81117805974403, kd: 1.0755824952339803}
      inter_leg: {kp: 28.09232229158617, kd: 0.2778542687885785}
      stance_knee: {kp: 39.65591540952562, kd: 1.2770144899825349}
      swing_knee: {kp: 2.706692134951785, kd: 0.07003420011424713}
      stance_ankle: {kp: 34.42653949653917, kd: 0.43023441914391486}
      swing_ankle: {kp: 6.696303858253966, kd: 0.4308607098702337}
      hip_adduction: {kp: 15.605013273319877, kd: 1.0591371275019141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14917158918359263, phi_a_st: 0.07078178519447519, dphi_b: -0.1553095465869897, dphi_k_st: 0.06882483860001695, dphi_k_sw: 0.09177248484600596, dphi_a_st: -0.053472800968312084, bias: -0.23492491834259377}
      inter_leg: {phi_t_st: 0.13112518845227286, phi_il: 0.0647868609770669, phi_k_st: 0.019109699461945955, phi_k_sw: -0.056879161983268506, phi_a_st: 0.026588547218376623, dphi_il: -0.24067618277569625, bias: 0.72086670019271}
      stance_knee: {phi_k_st: -0.1381396112898054, dphi_k_st: 0.03197327555175668, bias: 0.09766362199190272}
      swing_knee: {phi_k_sw: 0.08004443508820885, dphi_k_sw: -0.05743707663592992, bias: -0.11295021485783166}
      stance_ankle: {phi_b: -0.03713878371174616, phi_k_st: -0.07091052620743812, phi_a_st: 0.16651890341926548, phi_a_sw: 0.141844547716362, dphi_t_st: 0.05332678523965158, dphi_il: 0.06428444748633315, dphi_k_st: -0.15940823420296718, dphi_a_st: 0.018545058027805473, dphi_a_sw: 0.02179448203938297, bias: -0.4214486240364994}
      swing_ankle: {phi_a_sw: -0.04832659003794897, dphi_a_sw: 0.03493165971578244, bias: -0.010196716280584335}
      hip_adduction: {phi_a_st: 0.0341073112437193, dphi_a_st: 0.05079890467762928, phi_roll: -0.008927223703365933, phi_yaw: -0.093117845922122, phi_add: 0.10096298186730396, dphi_roll: 0.2588507221010246, dphi_yaw: 0.057089688458126106, dphi_add: 0.05880885148937702, bias: 0.1854199719988726}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9202592464207184, inter_leg: 1.1183854130655018, stance_knee: 0.9745551820723197, swing_knee: 1.05335748646742, stance_ankle: 0.9726675432173876, swing_ankle: 0.9747612449835493, hip_adduction: 1.0160370420972462}
    pd_gains:
      upper_body: {kp: 36.8195830670771, kd: 1.075814478670103}
      inter_leg: {kp: 28.10656136041369, kd: 0.2894721713106193}
      stance_knee: {kp: 39.64990976191183, kd: 1.279339669219885}
      swing_knee: {kp: 2.69031564820461, kd: 0.07446010209624092}
      stance_ankle: {kp: 34.424399377274575, kd: 0.4582941809216986}
      swing_ankle: {kp: 6.70393957558852, kd: 0.4318921728801583}
      hip_adduction: {kp: 15.60280468400637, kd: 1.0590275213182714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.125226363242456, phi_a_st: 0.06925387361391118, dphi_b: -0.12405462788055965, dphi_k_st: 0.045220662910569316, dphi_k_sw: 0.07795185881988584, dphi_a_st: -0.09216833473098501, bias: -0.2307451726956779}
      inter_leg: {phi_t_st: 0.13272199419446024, phi_il: 0.0575914867072099, phi_k_st: 0.009794236720820962, phi_k_sw: -0.06278261731827182, phi_a_st: 0.009047668391877192, dphi_il: -0.23525197901510636, bias: 0.7118714127214858}
      stance_knee: {phi_k_st: -0.12237407145482689, dphi_k_st: 0.0755366801568274, bias: 0.14324162871261054}
      swing_knee: {phi_k_sw: 0.11494740772512184, dphi_k_sw: -0.07700072176028891, bias: -0.08666522677694498}
      stance_ankle: {phi_b: -0.020416109934225886, phi_k_st: -0.06939964067007476, phi_a_st: 0.1423571361647787, phi_a_sw: 0.14270935328933126, dphi_t_st: 0.047164135186049755, dphi_il: 0.06486292106790228, dphi_k_st: -0.15483021818071713, dphi_a_st: 0.012871330216538506, dphi_a_sw: 0.026645359933607848, bias: -0.4071028901121952}
      swing_ankle: {phi_a_sw: -0.08518700651732067, dphi_a_sw: 0.05494509612385379, bias: -0.02467829369428632}
      hip_adduction: {phi_a_st: 0.04224068458276875, dphi_a_st: 0.05298789313097399, phi_roll: -0.009170295462486718, phi_yaw: -0.09961400275731522, phi_add: 0.09899003264387875, dphi_roll: 0.28718819537711443, dphi_yaw: 0.04186203165296484, dphi_add: 0.02901072971235481, bias: 0.1806422723798234}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9244327146801008, inter_leg: 1.1547220997901146, stance_knee: 0.9669047559275835, swing_knee: 1.0570760820011722, stance_ankle: 1.0226264004221324, swing_ankle: 1.0006294982694337, hip_adduction: 1.01358700960518}
    pd_gains:
      upper_body: {kp: 36.852704040951075, kd: 1.0868987991732189}
      inter_leg: {kp: 28.08512956481388, kd: 0.2515977043048314}
      stance_knee: {kp: 39.634068525267296, kd: 1.2604955398475555}
      swing_knee: {kp: 2.71917413947332, kd: 0.07287381197618613}
      stance_ankle: {kp: 34.45099222450988, kd: 0.4693999072645333}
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
      upper_body: {phi_b: 0.1460185452783763, phi_a_st: 0.08129981228730937, dphi_b: -0.1465550927548375, dphi_k_st: 0.060850941844497956, dphi_k_sw: 0.10802962769684159, dphi_a_st: -0.08447899777094635, bias: -0.2154368534372727}
      inter_leg: {phi_t_st: 0.17398595422353919, phi_il: 0.05749370248588335, phi_k_st: 0.023162433741195962, phi_k_sw: -0.05522828176192229, phi_a_st: -0.0019467584333049718, dphi_il: -0.24242599665048978, bias: 0.7083168491460567}
      stance_knee: {phi_k_st: -0.1149450344936818, dphi_k_st: 0.0437420142235822, bias: 0.11538749640634813}
      swing_knee: {phi_k_sw: 0.06920219776365945, dphi_k_sw: -0.032177459545842085, bias: -0.09389810825736726}
      stance_ankle: {phi_b: -0.040364840317020916, phi_k_st: -0.05584880184886433, phi_a_st: 0.15085132156115152, phi_a_sw: 0.12418767561877399, dphi_t_st: 0.027306280321832195, dphi_il: 0.04423053046256981, dphi_k_st: -0.15388413791896233, dphi_a_st: 0.010965259379347688, dphi_a_sw: 0.04664821545282034, bias: -0.4027098490580072}
      swing_ankle: {phi_a_sw: -0.09925664602048112, dphi_a_sw: 0.06518383818127897, bias: -0.015246443651636046}
      hip_adduction: {phi_a_st: 0.05531616860177965, dphi_a_st: 0.13296387952501046, phi_roll: -0.03558357993689038, phi_yaw: -0.09091226560468953, phi_add: 0.04207733310038589, dphi_roll: 0.3084604730613686, dphi_yaw: 0.06092008069382684, dphi_add: 0.016532851582262652, bias: 0.1738234764854783}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9169520943716473, inter_leg: 1.1403718534724818, stance_knee: 0.9808418979762483, swing_knee: 1.0552756942017258, stance_ankle: 0.9645922282117895, swing_ankle: 0.9667255666577478, hip_adduction: 0.9999446012570875}
    pd_gains:
      upper_body: {kp: 36.8554619261018, kd: 1.0901395012476627}
      inter_leg: {kp: 28.074496580580917, kd: 0.24958035578537993}
      stance_knee: {kp: 39.61663442098241, kd: 1.2728629293439007}
      swing_knee: {kp: 2.683438322063818, kd: 0.07716658088098631}
      stance_ankle: {kp: 34.45785533716039, kd: 0.4653281376180596}
      swing_ankle: {kp: 6.680620389777049, kd: 0.45888335268588054}
      hip_adduction: {kp: 15.581125647389838, kd: 1.0986518270524028}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12674769627646654, phi_a_st: 0.1031023943552198, dphi_b: -0.1151025915348509, dphi_k_st: 0.05809097842107618, dphi_k_sw: 0.11457646164414086, dphi_a_st: -0.06435267924464771, bias: -0.2270193411554159}
      inter_leg: {phi_t_st: 0.1838321529121905, phi_il: 0.08108621195607828, phi_k_st: 0.01122365981785266, phi_k_sw: -0.07842048491859988, phi_a_st: 0.012747861022880903, dphi_il: -0.277377192528334, bias: 0.7019116570553743}
      stance_knee: {phi_k_st: -0.13152058952642803, dphi_k_st: 0.06413808443873181, bias: 0.1322933413499909}
      swing_knee: {phi_k_sw: 0.08589644032768898, dphi_k_sw: -0.07762522501909026, bias: -0.11511911442589667}
      stance_ankle: {phi_b: -0.03173451354140227, phi_k_st: -0.06503195189652951, phi_a_st: 0.15265435347774525, phi_a_sw: 0.13319452397787318, dphi_t_st: 0.033565285949716445, dphi_il: 0.06722864864952735, dphi_k_st: -0.15441208334503817, dphi_a_st: -0.003912354114117142, dphi_a_sw: 0.04871653377077894, bias: -0.4012894516058887}
      swing_ankle: {phi_a_sw: -0.1100189034006196, dphi_a_sw: 0.013631222168082054, bias: -0.021239969603998907}
      hip_adduction: {phi_a_st: 0.06801382070810123, dphi_a_st: 0.04913129844108775, phi_roll: -0.026589372496706343, phi_yaw: -0.08239011602612406, phi_add: 0.07685271539611928, dphi_roll: 0.2894282930491684, dphi_yaw: 0.06911554109298426, dphi_add: 0.06907596332339679, bias: 0.1630085574510156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938100330756612, inter_leg: 1.1056801849091464, stance_knee: 0.9718310635108988, swing_knee: 1.05273794800942, stance_ankle: 0.9893549825993649, swing_ankle: 0.9799457816327539, hip_adduction: 1.0072827518786858}
    pd_gains:
      upper_body: {kp: 36.812065871027734, kd: 1.0910816329199522}
      inter_leg: {kp: 28.074697765643215, kd: 0.28025944958654386}
      stance_knee: {kp: 39.63283766982765, kd: 1.2802905344824105}
      swing_knee: {kp: 2.6735849867786965, kd: 0.06193452096084242}
      stance_ankle: {kp: 34.442766572650626, kd: 0.43224449376606755}
      swing_ankle: {kp: 6.653663220036548, kd: 0.42888660918663774}
      hip_adduction: {kp: 15.58524181159419, kd: 1.1019021251669452}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11062902664190473, phi_a_st: 0.0739361791850085, dphi_b: -0.11999179599655771, dphi_k_st: 0.06180333764226691, dphi_k_sw: 0.11369751792416234, dphi_a_st: -0.0953607852422112, bias: -0.23236540803112476}
      inter_leg: {phi_t_st: 0.16068757191433308, phi_il: 0.06740793789356526, phi_k_st: 0.033657363526013694, phi_k_sw: -0.04896214320519482, phi_a_st: 0.011379906163196615, dphi_il: -0.2302412709744946, bias: 0.721919471467281}
      stance_knee: {phi_k_st: -0.1248209492642355, dphi_k_st: 0.07855018682301967, bias: 0.1343333490726782}
      swing_knee: {phi_k_sw: 0.10225482516883319, dphi_k_sw: -0.08966347801719898, bias: -0.07389520578671659}
      stance_ankle: {phi_b: -0.027247974834687768, phi_k_st: -0.09255062426283973, phi_a_st: 0.14855038180132982, phi_a_sw: 0.11316895617510035, dphi_t_st: 0.03606376052039084, dphi_il: 0.0698213024183947, dphi_k_st: -0.15965963856023085, dphi_a_st: -0.013429044328918758, dphi_a_sw: 0.03132442825509082, bias: -0.4037830139085021}
      swing_ankle: {phi_a_sw: -0.0405214330571587, dphi_a_sw: 0.06618673768211822, bias: -0.026518497939342557}
      hip_adduction: {phi_a_st: 0.05541410780056892, dphi_a_st: 0.04853091196354531, phi_roll: -0.042860519487905396, phi_yaw: -0.09230057535502213, phi_add: 0.08663321661072658, dphi_roll: 0.2985934322049599, dphi_yaw: 0.03829875991364942, dphi_add: 0.030414447006262866, bias: 0.19295591300498113}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9288046946131314, inter_leg: 1.112717241898406, stance_knee: 0.9751567942898486, swing_knee: 1.0406662590196885, stance_ankle: 0.9961327718607805, swing_ankle: 0.9763040890068693, hip_adduction: 1.074675402318473}
    pd_gains:
      upper_body: {kp: 36.86528630454813, kd: 1.085908356126992}
      inter_leg: {kp: 28.087834406970465, kd: 0.2558900586420129}
      stance_knee: {kp: 39.646837415745765, kd: 1.2952810767886385}
      swing_knee: {kp: 2.698942362555145, kd: 0.08325954086554042}
      stance_ankle: {kp: 34.419661998990996, kd: 0.4585610401534138}
      swing_ankle: {kp: 6.707436502970055, kd: 0.41804440074787397}
      hip_adduction: {kp: 15.566061398723484, kd: 1.1038790714540343}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1290864506189722, phi_a_st: 0.08757406613164297, dphi_b: -0.1431181312474867, dphi_k_st: 0.06405159202019682, dphi_k_sw: 0.10009346489480388, dphi_a_st: -0.07381954978608594, bias: -0.23148191558884812}
      inter_leg: {phi_t_st: 0.14917831053409078, phi_il: 0.06112189994792195, phi_k_st: 0.008090566372268274, phi_k_sw: -0.059808514247308424, phi_a_st: 0.006334728433585693, dphi_il: -0.23180322207279555, bias: 0.7108096182970758}
      stance_knee: {phi_k_st: -0.12629200570755522, dphi_k_st: 0.05939045909760367, bias: 0.11347710980104575}
      swing_knee: {phi_k_sw: 0.08478690807723892, dphi_k_sw: -0.08138875430665682, bias: -0.09744171301595508}
      stance_ankle: {phi_b: -0.033455389376066576, phi_k_st: -0.04704101844667705, phi_a_st: 0.15399348034448726, phi_a_sw: 0.13236372181951744, dphi_t_st: 0.056395536013237296, dphi_il: 0.08085405357775467, dphi_k_st: -0.15554867541111425, dphi_a_st: -0.024079446602892192, dphi_a_sw: 0.03748675062013126, bias: -0.409477116286572}
      swing_ankle: {phi_a_sw: -0.09100548502619188, dphi_a_sw: 0.05499350573176894, bias: -0.023817738736231987}
      hip_adduction: {phi_a_st: 0.06975812478044333, dphi_a_st: 0.043145073186502014, phi_roll: -0.009906845466536588, phi_yaw: -0.09608600943235472, phi_add: 0.1039194845198761, dphi_roll: 0.3174666288424139, dphi_yaw: 0.052838996478974255, dphi_add: 0.03188564777889434, bias: 0.16639230666865545}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9656617245547294, inter_leg: 1.130740747726662, stance_knee: 0.9942575089212793, swing_knee: 1.0658879599838824, stance_ankle: 0.9825968481462743, swing_ankle: 0.9740748305547865, hip_adduction: 1.0111430943190067}
    pd_gains:
      upper_body: {kp: 36.87573789814965, kd: 1.02615241082539}
      inter_leg: {kp: 28.04312789823119, kd: 0.2793018684910268}
      stance_knee: {kp: 39.618253319087025, kd: 1.242128507618941}
      swing_knee: {kp: 2.715340583610685, kd: 0.042802374132139595}
      stance_ankle: {kp: 34.39555001589293, kd: 0.4224805444650148}
      swing_ankle: {kp: 6.662800939652165, kd: 0.49009158929580177}
      hip_adduction: {kp: 15.598007451890895, kd: 1.073152402229432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0947892015843959, phi_a_st: 0.09616591872928919, dphi_b: -0.15033272106143697, dphi_k_st: 0.0781823732639749, dphi_k_sw: 0.09329233879200967, dphi_a_st: -0.06910087317864846, bias: -0.22887527957351458}
      inter_leg: {phi_t_st: 0.18420369086416946, phi_il: 0.08694179747426403, phi_k_st: -0.002520397331425262, phi_k_sw: -0.05602652128786231, phi_a_st: 0.018340322081053663, dphi_il: -0.2494993563420374, bias: 0.708602803457382}
      stance_knee: {phi_k_st: -0.13434107814911572, dphi_k_st: 0.0422689437604984, bias: 0.11403315562113445}
      swing_knee: {phi_k_sw: 0.0750088571651661, dphi_k_sw: -0.023923163279775846, bias: -0.09590475109705274}
      stance_ankle: {phi_b: -0.0359155575127419, phi_k_st: -0.07008126561649157, phi_a_st: 0.17604378282634303, phi_a_sw: 0.12933939549558043, dphi_t_st: 0.034480017254169326, dphi_il: 0.05368577917674145, dphi_k_st: -0.17761391784498018, dphi_a_st: 0.007367600070002811, dphi_a_sw: 0.02685244445680696, bias: -0.4140113242168809}
      swing_ankle: {phi_a_sw: -0.07381967529525643, dphi_a_sw: 0.05789264297910522, bias: -0.04237448004434061}
      hip_adduction: {phi_a_st: 0.021359148222171914, dphi_a_st: 0.06542252403167638, phi_roll: -0.0020981087883184544, phi_yaw: -0.08886025571425231, phi_add: 0.044722410008556035, dphi_roll: 0.280567096441636, dphi_yaw: 0.07682123656495424, dphi_add: 0.00802480131309336, bias: 0.17948030120493472}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9070245918516237, inter_leg: 1.134827906121532, stance_knee: 0.984890651454274, swing_knee: 1.0455920662318998, stance_ankle: 0.9895350414362635, swing_ankle: 0.9894374234113339, hip_adduction: 1.005410918315221}
    pd_gains:
      upper_body: {kp: 36.83998444768254, kd: 1.0764142979623577}
      inter_leg: {kp: 28.076262648520142, kd: 0.2549310929181759}
      stance_knee: {kp: 39.634161774879864, kd: 1.2775240440538282}
      swing_knee: {kp: 2.6936840724613567, kd: 0.08406540274135703}
      stance_ankle: {kp: 34.42090115152998, kd: 0.4598474654529171}
      swing_ankle: {kp: 6.674907089498356, kd: 0.4275589302885859}
      hip_adduction: {kp: 15.562222566955938, kd: 1.1123241320554216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13014406295237854, phi_a_st: 0.09641841879321693, dphi_b: -0.1036987232503214, dphi_k_st: 0.047215308029704084, dphi_k_sw: 0.11603768055434216, dphi_a_st: -0.07077421176424006, bias: -0.21997730404460303}
      inter_leg: {phi_t_st: 0.13802311361731906, phi_il: 0.08202127317061077, phi_k_st: 0.013849769756713395, phi_k_sw: -0.06512098680268162, phi_a_st: -0.001682133746548525, dphi_il: -0.2278206522562361, bias: 0.7154194607432837}
      stance_knee: {phi_k_st: -0.13869850511343296, dphi_k_st: 0.06381912367612386, bias: 0.1154301686172294}
      swing_knee: {phi_k_sw: 0.08217764898721036, dphi_k_sw: -0.08521418827975286, bias: -0.08664370059569186}
      stance_ankle: {phi_b: 0.0009386057021122801, phi_k_st: -0.06961964063664751, phi_a_st: 0.1635767520802689, phi_a_sw: 0.14382843811880147, dphi_t_st: 0.04423828941120551, dphi_il: 0.08362168364763095, dphi_k_st: -0.17428506204876257, dphi_a_st: 0.009154796659450676, dphi_a_sw: 0.042265975554507625, bias: -0.415006890337202}
      swing_ankle: {phi_a_sw: -0.09904566351932823, dphi_a_sw: 0.02006204265773746, bias: -0.020653105409866028}
      hip_adduction: {phi_a_st: 0.031367860353484545, dphi_a_st: 0.04763251186555191, phi_roll: -0.0319047427488289, phi_yaw: -0.09259176559104357, phi_add: 0.09952812942981032, dphi_roll: 0.30420295647814094, dphi_yaw: 0.05008306286858017, dphi_add: 0.032312904625563424, bias: 0.1611707074782671}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9352674824413979, inter_leg: 1.1366850203493728, stance_knee: 0.9993736640203722, swing_knee: 1.0551085708324952, stance_ankle: 1.0198150242456108, swing_ankle: 0.9674506475850866, hip_adduction: 1.0025522505064357}
    pd_gains:
      upper_body: {kp: 36.85407239228242, kd: 1.0885606706242477}
      inter_leg: {kp: 28.043468451975105, kd: 0.24753384550361965}
      stance_knee: {kp: 39.64619829324562, kd: 1.2561778381367885}
      swing_knee: {kp: 2.698789630148432, kd: 0.0484076666348815}
      stance_ankle: {kp: 34.44436687922264, kd: 0.4554167425831325}
      swing_ankle: {kp: 6.671890723839265, kd: 0.41877023715584477}
      hip_adduction: {kp: 15.608264690523534, kd: 1.1065505083277911}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1504130851138268, phi_a_st: 0.0743863502093257, dphi_b: -0.16077318334810028, dphi_k_st: 0.09681207783376138, dphi_k_sw: 0.11755859784967283, dphi_a_st: -0.08484881230075399, bias: -0.2542065131209935}
      inter_leg: {phi_t_st: 0.16679320306149914, phi_il: 0.051201884232643664, phi_k_st: 0.0057190651158168905, phi_k_sw: -0.032573394448384904, phi_a_st: 0.021481821193680816, dphi_il: -0.2571217596179796, bias: 0.7141536952161976}
      stance_knee: {phi_k_st: -0.1254750837024264, dphi_k_st: 0.07935120654434154, bias: 0.14133241169743224}
      swing_knee: {phi_k_sw: 0.13414495067296184, dphi_k_sw: -0.08907209706027618, bias: -0.07134892676973806}
      stance_ankle: {phi_b: -0.006906855895173776, phi_k_st: -0.07415490413677286, phi_a_st: 0.1652761674942986, phi_a_sw: 0.11872072178500444, dphi_t_st: 0.043399299081546765, dphi_il: 0.03957348257117902, dphi_k_st: -0.15770993139226586, dphi_a_st: 0.020376647460515332, dphi_a_sw: 0.031565440556541244, bias: -0.40053047490836435}
      swing_ankle: {phi_a_sw: -0.04086209525675659, dphi_a_sw: 0.06193650650915633, bias: -0.022403086290450895}
      hip_adduction: {phi_a_st: 0.02854925981590494, dphi_a_st: 0.048726945162403286, phi_roll: -0.007320757911885354, phi_yaw: -0.0793881045269275, phi_add: 0.10426865295207649, dphi_roll: 0.3021758949286149, dphi_yaw: 0.07102650274109465, dphi_add: 0.06085644076519508, bias: 0.17112671300570553}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9568460366327822, inter_leg: 1.1332294508180152, stance_knee: 0.9925740624876289, swing_knee: 1.0643838473655014, stance_ankle: 1.0091899075881763, swing_ankle: 0.9809107301147653, hip_adduction: 1.0181521292940994}
    pd_gains:
      upper_body: {kp: 36.86629678989253, kd: 1.0179472577787965}
      inter_leg: {kp: 28.027618884671273, kd: 0.2747320963949506}
      stance_knee: {kp: 39.611148741021665, kd: 1.2672815623292866}
      swing_knee: {kp: 2.7143535079493355, kd: 0.05299098154034394}
      stance_ankle: {kp: 34.38956115026103, kd: 0.4188534338702888}
      swing_ankle: {kp: 6.670520353281001, kd: 0.49630962646984095}
      hip_adduction: {kp: 15.614211307620375, kd: 1.0846127413164486}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09902779629757169, phi_a_st: 0.09066651023723951, dphi_b: -0.15931004162266402, dphi_k_st: 0.08268592207810169, dphi_k_sw: 0.09683116977872223, dphi_a_st: -0.07106052869240284, bias: -0.24281409798517262}
      inter_leg: {phi_t_st: 0.15036944175698125, phi_il: 0.04618982110397832, phi_k_st: -0.01227122309623766, phi_k_sw: -0.05899507640767208, phi_a_st: 0.02649021759712325, dphi_il: -0.24138981949554533, bias: 0.7177884448636609}
      stance_knee: {phi_k_st: -0.12834045481369608, dphi_k_st: 0.03599147147508712, bias: 0.10620334572136951}
      swing_knee: {phi_k_sw: 0.09740493795810325, dphi_k_sw: -0.03023621200737328, bias: -0.09777646094090393}
      stance_ankle: {phi_b: -0.022849969288933007, phi_k_st: -0.04711152897510144, phi_a_st: 0.1734008834978645, phi_a_sw: 0.13353734711037074, dphi_t_st: 0.03448355612833241, dphi_il: 0.06729572266416542, dphi_k_st: -0.14280001767721437, dphi_a_st: 0.017775157255155084, dphi_a_sw: 0.03548934513659099, bias: -0.4074338053530461}
      swing_ankle: {phi_a_sw: -0.07067819259535386, dphi_a_sw: 0.05971913469179874, bias: -0.04151819905172302}
      hip_adduction: {phi_a_st: 0.015425643653783858, dphi_a_st: 0.05183797483073744, phi_roll: -0.01186665690474896, phi_yaw: -0.09640100056502672, phi_add: 0.03224613965297707, dphi_roll: 0.26089581657708427, dphi_yaw: 0.07025773999267067, dphi_add: 0.06388872281916491, bias: 0.16937609409391}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9146080480970885, inter_leg: 1.106162848538053, stance_knee: 0.9748983927605125, swing_knee: 1.0484545051784826, stance_ankle: 0.9905585726097961, swing_ankle: 0.9834323426642372, hip_adduction: 1.020781462017218}
    pd_gains:
      upper_body: {kp: 36.83759154229378, kd: 1.0840517327746462}
      inter_leg: {kp: 28.068160114059047, kd: 0.25854646443049517}
      stance_knee: {kp: 39.642370157647974, kd: 1.2679195392381073}
      swing_knee: {kp: 2.695979691262422, kd: 0.07881392597838434}
      stance_ankle: {kp: 34.425244666747304, kd: 0.45153185315032324}
      swing_ankle: {kp: 6.673033689759572, kd: 0.42203948202271335}
      hip_adduction: {kp: 15.562372992621478, kd: 1.109559857791036}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1265372180641224, phi_a_st: 0.09989445377861889, dphi_b: -0.11504704442406759, dphi_k_st: 0.09945541544044133, dphi_k_sw: 0.0970586883636582, dphi_a_st: -0.06602094709112555, bias: -0.21823861365927186}
      inter_leg: {phi_t_st: 0.14191173777504956, phi_il: 0.08450764471413609, phi_k_st: 0.015556452760767009, phi_k_sw: -0.07037446191869942, phi_a_st: 0.0015187868979916726, dphi_il: -0.23844764885582265, bias: 0.7059186760220922}
      stance_knee: {phi_k_st: -0.14305601487370448, dphi_k_st: 0.06193918270802923, bias: 0.11683840525243801}
      swing_knee: {phi_k_sw: 0.08686716764474535, dphi_k_sw: -0.07583619285775334, bias: -0.09445315600026548}
      stance_ankle: {phi_b: -0.015891199858097615, phi_k_st: -0.07028718270494232, phi_a_st: 0.15275193812152746, phi_a_sw: 0.12802319566362008, dphi_t_st: 0.05219802994603344, dphi_il: 0.0838968886208336, dphi_k_st: -0.17568359568110523, dphi_a_st: 0.02349451995442465, dphi_a_sw: 0.04373506185485471, bias: -0.40663905605613637}
      swing_ankle: {phi_a_sw: -0.08589682840710457, dphi_a_sw: 0.01866533349647228, bias: -0.01820287248035643}
      hip_adduction: {phi_a_st: 0.027999895396323974, dphi_a_st: 0.06959657051909134, phi_roll: -0.03027158321357214, phi_yaw: -0.10043893165805372, phi_add: 0.11106757864697996, dphi_roll: 0.290650558490969, dphi_yaw: 0.06254645588011733, dphi_add: 0.03554856104997858, bias: 0.15974188477770554}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9184919592194898, inter_leg: 1.1449499561550711, stance_knee: 1.0343453843789523, swing_knee: 1.0646965460332873, stance_ankle: 0.9654797048112179, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0799082838806409}
      inter_leg: {kp: 28.087333311474893, kd: 0.28867228748749024}
      stance_knee: {kp: 39.63967143401343, kd: 1.265184970845875}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.4379171698820794}
      swing_ankle: {kp: 6.7058629762068165, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.577193503681219, kd: 1.082715048550681}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.07856094207170272, dphi_b: -0.11585754170661933, dphi_k_st: 0.07655423380042625, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.08256788157048793, bias: -0.21652805337002767}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.0801778761222701, phi_k_st: 0.026278134249621356, phi_k_sw: -0.07210662292652792, phi_a_st: 0.013296585933702205, dphi_il: -0.27740163448706606, bias: 0.7349890810335528}
      stance_knee: {phi_k_st: -0.10897461918287259, dphi_k_st: 0.0019579915301790704, bias: 0.11643020403830233}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.06836277751149358, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.06589641927419286, phi_a_st: 0.15391174350061698, phi_a_sw: 0.12876194974900884, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.16010433130884122, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04187683831461704, bias: -0.4026697917058784}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.05386962385819034, bias: -0.023459078258425765}
      hip_adduction: {phi_a_st: 0.06797878724001534, dphi_a_st: 0.11074070867413724, phi_roll: -0.02489698864505189, phi_yaw: -0.08068500999781912, phi_add: 0.04828380424143457, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.06297063092701069, bias: 0.16852379375814916}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9654519902459485, inter_leg: 1.1309626177327454, stance_knee: 0.9987545761234355, swing_knee: 1.0617564482031607, stance_ankle: 0.9943821432268379, swing_ankle: 0.9784204057524606, hip_adduction: 0.9971423932205136}
    pd_gains:
      upper_body: {kp: 36.848191484478235, kd: 1.0841846495695961}
      inter_leg: {kp: 28.035426806005926, kd: 0.28038077262083355}
      stance_knee: {kp: 39.619275382174564, kd: 1.2562275147109039}
      swing_knee: {kp: 2.7142401508696983, kd: 0.03970065430883391}
      stance_ankle: {kp: 34.41072621199089, kd: 0.42738270878364365}
      swing_ankle: {kp: 6.663915975003068, kd: 0.48476983189546424}
      hip_adduction: {kp: 15.601940788984006, kd: 1.0895990700293947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09458190204381177, phi_a_st: 0.06294054249858237, dphi_b: -0.1530886632114371, dphi_k_st: 0.09430621768985818, dphi_k_sw: 0.10048156439747971, dphi_a_st: -0.0728377124702898, bias: -0.24974047463068522}
      inter_leg: {phi_t_st: 0.14329554251609924, phi_il: 0.06737024554922727, phi_k_st: -0.008426907038523881, phi_k_sw: -0.05375511951369149, phi_a_st: 0.018775262672417414, dphi_il: -0.24427043057150963, bias: 0.7112011283804662}
      stance_knee: {phi_k_st: -0.12525850480979692, dphi_k_st: 0.04527202513273265, bias: 0.11132612521528719}
      swing_knee: {phi_k_sw: 0.06341565116093391, dphi_k_sw: -0.01109731650487559, bias: -0.11933693586740668}
      stance_ankle: {phi_b: -0.0389258612426121, phi_k_st: -0.05359265673505566, phi_a_st: 0.17837586415572254, phi_a_sw: 0.13761223784180993, dphi_t_st: 0.048861469592666275, dphi_il: 0.06324481700887831, dphi_k_st: -0.15613136560295424, dphi_a_st: 0.012034489093520388, dphi_a_sw: 0.03823493870691559, bias: -0.4126882267631}
      swing_ankle: {phi_a_sw: -0.07501352863409075, dphi_a_sw: 0.07005879365784495, bias: -0.05118142575565688}
      hip_adduction: {phi_a_st: 0.016877721587378457, dphi_a_st: 0.05514791857445042, phi_roll: -0.00977330272228913, phi_yaw: -0.10184047551127651, phi_add: 0.043387283987189745, dphi_roll: 0.2843224798606186, dphi_yaw: 0.06402006057503414, dphi_add: 0.05707060102026085, bias: 0.18384740849919676}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.92842835206034, inter_leg: 1.1451137506525568, stance_knee: 0.9870349860388703, swing_knee: 1.05780375388027, stance_ankle: 0.9668067127031525, swing_ankle: 0.991238507094806, hip_adduction: 1.0122256474651328}
    pd_gains:
      upper_body: {kp: 36.83385712411007, kd: 1.0541396803121665}
      inter_leg: {kp: 28.100090094300423, kd: 0.2599840118527724}
      stance_knee: {kp: 39.65249137865645, kd: 1.2581936787550279}
      swing_knee: {kp: 2.6807362670941624, kd: 0.09177927024625654}
      stance_ankle: {kp: 34.458810094370136, kd: 0.47104690831706936}
      swing_ankle: {kp: 6.684421845104865, kd: 0.4455101127578568}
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
      upper_body: {phi_b: 0.1174988705192171, phi_a_st: 0.08225005243803057, dphi_b: -0.11875025066477955, dphi_k_st: 0.09344471368768496, dphi_k_sw: 0.09618937242680836, dphi_a_st: -0.08895377624621913, bias: -0.23762525793686468}
      inter_leg: {phi_t_st: 0.12234850565074062, phi_il: 0.07202608301102231, phi_k_st: 0.024277817506035596, phi_k_sw: -0.07915156767544068, phi_a_st: 0.011390574619205618, dphi_il: -0.27073590789032903, bias: 0.7140734513973125}
      stance_knee: {phi_k_st: -0.11879404458539755, dphi_k_st: 0.03787135683728945, bias: 0.10474588218266075}
      swing_knee: {phi_k_sw: 0.09111057697408342, dphi_k_sw: -0.01574968067935684, bias: -0.116970755134319}
      stance_ankle: {phi_b: -0.03713114992159622, phi_k_st: -0.07148929814420812, phi_a_st: 0.16422623206763529, phi_a_sw: 0.12576646048948195, dphi_t_st: 0.04757617796624256, dphi_il: 0.06353014482570413, dphi_k_st: -0.15022163052566578, dphi_a_st: -0.005853624295237882, dphi_a_sw: 0.05250271400571508, bias: -0.39720199244248877}
      swing_ankle: {phi_a_sw: -0.10351086930815526, dphi_a_sw: 0.038251366916651305, bias: -0.0014896774755905416}
      hip_adduction: {phi_a_st: 0.027965651842623524, dphi_a_st: 0.049581655202677447, phi_roll: -0.001206842888293865, phi_yaw: -0.0789531310656405, phi_add: 0.09330176444878482, dphi_roll: 0.29694430120426124, dphi_yaw: 0.04640243876582032, dphi_add: 0.007122916779023084, bias: 0.1607068914322012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9725852090853223, inter_leg: 1.141899187049891, stance_knee: 0.9860917675204083, swing_knee: 1.04260646096413, stance_ankle: 0.9978614556499885, swing_ankle: 0.995900315560264, hip_adduction: 0.988592057045061}
    pd_gains:
      upper_body: {kp: 36.8271586970329, kd: 1.0872943427493567}
      inter_leg: {kp: 28.085455650728303, kd: 0.2586184222858762}
      stance_knee: {kp: 39.63796888770925, kd: 1.2690097108620504}
      swing_knee: {kp: 2.679539283101604, kd: 0.09023222604686869}
      stance_ankle: {kp: 34.440613047246906, kd: 0.46502276831046174}
      swing_ankle: {kp: 6.667257050362942, kd: 0.4579244064160485}
      hip_adduction: {kp: 15.56964433414261, kd: 1.1092095808818667}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14783532433054045, phi_a_st: 0.08080190915200607, dphi_b: -0.14489992831165427, dphi_k_st: 0.054410120310528456, dphi_k_sw: 0.10288580998374731, dphi_a_st: -0.0728603399691442, bias: -0.22133070430824106}
      inter_leg: {phi_t_st: 0.1773174165952278, phi_il: 0.05810179396548393, phi_k_st: 0.014650833763339024, phi_k_sw: -0.05426052392479518, phi_a_st: 0.0021961986447952215, dphi_il: -0.2520217989882707, bias: 0.7146647257272081}
      stance_knee: {phi_k_st: -0.12211784969711859, dphi_k_st: 0.0761358131066881, bias: 0.11468463202091238}
      swing_knee: {phi_k_sw: 0.08407138928386677, dphi_k_sw: -0.07614175749388419, bias: -0.08671603359940158}
      stance_ankle: {phi_b: -0.00026635520317413487, phi_k_st: -0.052840384335874, phi_a_st: 0.16608520902203028, phi_a_sw: 0.14317809810112303, dphi_t_st: 0.04867641848290708, dphi_il: 0.07638857483105055, dphi_k_st: -0.16604720836108772, dphi_a_st: -0.004149340881988312, dphi_a_sw: 0.05106094710475162, bias: -0.3976099698196731}
      swing_ankle: {phi_a_sw: -0.04619250347491727, dphi_a_sw: 0.03533587844284243, bias: -0.01874173907574559}
      hip_adduction: {phi_a_st: 0.0734573550811448, dphi_a_st: 0.047696886116040414, phi_roll: -0.032228014335812495, phi_yaw: -0.07843198594577883, phi_add: 0.08072098973009212, dphi_roll: 0.30011901742446934, dphi_yaw: 0.07649167105425803, dphi_add: 0.021053460366362933, bias: 0.1657319641915663}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9203421477912493, inter_leg: 1.115631949459746, stance_knee: 0.9744372761402743, swing_knee: 1.045743951276577, stance_ankle: 0.9833154565411925, swing_ankle: 0.9878002907912774, hip_adduction: 1.0155630250992354}
    pd_gains:
      upper_body: {kp: 36.832962535814445, kd: 1.0779694506573632}
      inter_leg: {kp: 28.083041849970844, kd: 0.2461181808783099}
      stance_knee: {kp: 39.631542023522535, kd: 1.2826003425875585}
      swing_knee: {kp: 2.69945714638452, kd: 0.08290913270117725}
      stance_ankle: {kp: 34.42496139821044, kd: 0.46068702996180516}
      swing_ankle: {kp: 6.6711304290020506, kd: 0.4300677013330698}
      hip_adduction: {kp: 15.570620906841654, kd: 1.1049837787676802}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13521824324520293, phi_a_st: 0.09663924071195414, dphi_b: -0.12218413794383265, dphi_k_st: 0.05959305804409577, dphi_k_sw: 0.11359580652002514, dphi_a_st: -0.06732973033277175, bias: -0.2278741251971231}
      inter_leg: {phi_t_st: 0.14840560334536917, phi_il: 0.07722486375274501, phi_k_st: 0.01939492485827789, phi_k_sw: -0.061400712150339015, phi_a_st: 0.004118372895904079, dphi_il: -0.2412745772834496, bias: 0.7146196699642698}
      stance_knee: {phi_k_st: -0.12619186444210811, dphi_k_st: 0.0753264873902571, bias: 0.10835424625258298}
      swing_knee: {phi_k_sw: 0.09372600697775557, dphi_k_sw: -0.08766638617310263, bias: -0.09950999023864728}
      stance_ankle: {phi_b: -0.03034870907758754, phi_k_st: -0.05166406372740967, phi_a_st: 0.16310120885116294, phi_a_sw: 0.1405491708109507, dphi_t_st: 0.03810759106134454, dphi_il: 0.08201383919818668, dphi_k_st: -0.15494779633663594, dphi_a_st: -0.016465404049502592, dphi_a_sw: 0.036067267953679184, bias: -0.4051765845279592}
      swing_ankle: {phi_a_sw: -0.09156946611129543, dphi_a_sw: 0.05991694955735827, bias: -0.014757086839713343}
      hip_adduction: {phi_a_st: 0.03266368893012129, dphi_a_st: 0.04200423143416291, phi_roll: -0.033436248133665684, phi_yaw: -0.09237578802868372, phi_add: 0.08474152448092315, dphi_roll: 0.3026736711933656, dphi_yaw: 0.055177031031017676, dphi_add: 0.03954313283500112, bias: 0.15824138118221678}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9091792148399345, inter_leg: 1.123995070887727, stance_knee: 0.9974749304122718, swing_knee: 1.020674007857671, stance_ankle: 1.0016556935659042, swing_ankle: 0.9903022840675961, hip_adduction: 1.013860887292055}
    pd_gains:
      upper_body: {kp: 36.83209408491929, kd: 1.091646054577518}
      inter_leg: {kp: 28.098095549757808, kd: 0.25852665371004213}
      stance_knee: {kp: 39.604008709414614, kd: 1.2769709324016858}
      swing_knee: {kp: 2.684288941708645, kd: 0.07906137797358245}
      stance_ankle: {kp: 34.42017337158284, kd: 0.44604567812450574}
      swing_ankle: {kp: 6.677116674016914, kd: 0.4574910398424574}
      hip_adduction: {kp: 15.574828301574442, kd: 1.1060472671653998}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12411761276277403, phi_a_st: 0.08510285603456672, dphi_b: -0.1204590685581218, dphi_k_st: 0.0646235035737297, dphi_k_sw: 0.11209973425390553, dphi_a_st: -0.06197065739054316, bias: -0.22551246819814683}
      inter_leg: {phi_t_st: 0.1580354942976557, phi_il: 0.056171215506161436, phi_k_st: 0.021410082594448043, phi_k_sw: -0.07172080925065956, phi_a_st: 0.01248312280045721, dphi_il: -0.24468924057938823, bias: 0.7194097809449066}
      stance_knee: {phi_k_st: -0.14547897507189592, dphi_k_st: 0.06792330919502299, bias: 0.14816217332798667}
      swing_knee: {phi_k_sw: 0.10127163609442848, dphi_k_sw: -0.08581542667065434, bias: -0.08468238786068608}
      stance_ankle: {phi_b: -0.03463945828694532, phi_k_st: -0.07429265322966491, phi_a_st: 0.15107116354010885, phi_a_sw: 0.13014680862647982, dphi_t_st: 0.05013782814285259, dphi_il: 0.08643183615483152, dphi_k_st: -0.1653777993361119, dphi_a_st: -0.01466046505572591, dphi_a_sw: 0.042692112863199176, bias: -0.42481827645935555}
      swing_ankle: {phi_a_sw: -0.05366188559398646, dphi_a_sw: 0.01776973177850699, bias: -0.02516363518246574}
      hip_adduction: {phi_a_st: 0.01393534145616128, dphi_a_st: 0.08886138778058246, phi_roll: -0.026942983502503556, phi_yaw: -0.06736202499936407, phi_add: 0.07782609381986166, dphi_roll: 0.2601139820317276, dphi_yaw: 0.06942819759745597, dphi_add: 0.03866705763303256, bias: 0.15497366654797348}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947133627647206, inter_leg: 1.1496801714993816, stance_knee: 0.978466632148446, swing_knee: 1.0560430524890059, stance_ankle: 0.9664312804411916, swing_ankle: 0.9799780512962916, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.83038490238834, kd: 1.0489763465935624}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.64209289887942, kd: 1.2677421926506665}
      swing_knee: {kp: 2.7091796898334852, kd: 0.09996092504104599}
      stance_ankle: {kp: 34.44610717028331, kd: 0.4611463900581536}
      swing_ankle: {kp: 6.682009717153219, kd: 0.44762629230440604}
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
      upper_body: {phi_b: 0.1540601338888071, phi_a_st: 0.08679029945976803, dphi_b: -0.141561683037658, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10194527828124701, dphi_a_st: -0.0861134514236763, bias: -0.2309443266168109}
      inter_leg: {phi_t_st: 0.1520267273737156, phi_il: 0.06638575976490825, phi_k_st: 0.03377556626167078, phi_k_sw: -0.07529289094289905, phi_a_st: 0.02699082038645194, dphi_il: -0.25005361844497237, bias: 0.7162565322219516}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.04209556336572573, bias: 0.12930486138757033}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.08822626598622746, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.03643166985459194, phi_k_st: -0.05735869268022421, phi_a_st: 0.16881114621653381, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.029306582001689074, dphi_il: 0.05152198004239131, dphi_k_st: -0.1697464286253, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.057326594470705455, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.10933872058913056, dphi_a_sw: 0.053344874249236916, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.06574146214830803, dphi_a_st: 0.12261291802750995, phi_roll: 0.006929875457428418, phi_yaw: -0.09121516412689065, phi_add: 0.0972612504898286, dphi_roll: 0.30748449484975504, dphi_yaw: 0.05896673329522206, dphi_add: 0.034976131353601114, bias: 0.16868497338165186}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612529671783259, inter_leg: 1.1317604325292412, stance_knee: 1.0020485597115758, swing_knee: 1.06500053609906, stance_ankle: 0.9772871413482236, swing_ankle: 0.9826128658402116, hip_adduction: 1.0651139514801253}
    pd_gains:
      upper_body: {kp: 36.85506193331951, kd: 1.0244958991900688}
      inter_leg: {kp: 28.029480245887246, kd: 0.2721936678288018}
      stance_knee: {kp: 39.621873627558195, kd: 1.2693762180900552}
      swing_knee: {kp: 2.689887944039847, kd: 0.09516348291627191}
      stance_ankle: {kp: 34.40392284132732, kd: 0.4276126797037802}
      swing_ankle: {kp: 6.675731267379406, kd: 0.43741972183274735}
      hip_adduction: {kp: 15.614550748507012, kd: 1.0634292629104352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09839044717453012, phi_a_st: 0.0982530613365487, dphi_b: -0.15941529107761068, dphi_k_st: 0.09415937936965398, dphi_k_sw: 0.0987286118424519, dphi_a_st: -0.07147446023542724, bias: -0.23955902642836885}
      inter_leg: {phi_t_st: 0.15259037954740584, phi_il: 0.05309354234502106, phi_k_st: 0.01880438347885311, phi_k_sw: -0.05250465291803967, phi_a_st: 0.020522702230726803, dphi_il: -0.25401114231093413, bias: 0.7090756473060006}
      stance_knee: {phi_k_st: -0.1276628295881918, dphi_k_st: 0.030159508649556147, bias: 0.10843778281052013}
      swing_knee: {phi_k_sw: 0.08870757538072618, dphi_k_sw: -0.03796563513517118, bias: -0.08266158943393745}
      stance_ankle: {phi_b: -0.03724983897748933, phi_k_st: -0.07018345197127981, phi_a_st: 0.1800626151131958, phi_a_sw: 0.13122244676994702, dphi_t_st: 0.03199667108225471, dphi_il: 0.06533900790379189, dphi_k_st: -0.1524167704417656, dphi_a_st: 0.00027838762353575965, dphi_a_sw: 0.033480610208684404, bias: -0.4162631508546313}
      swing_ankle: {phi_a_sw: -0.0634577243573035, dphi_a_sw: 0.05812307205771504, bias: -0.04829249828412712}
      hip_adduction: {phi_a_st: 0.05099667733143294, dphi_a_st: 0.048266948653254656, phi_roll: -0.017052837786422973, phi_yaw: -0.07335133729832152, phi_add: 0.09944828517463093, dphi_roll: 0.2591226198897615, dphi_yaw: 0.07658533040448835, dphi_add: 0.06882003271898089, bias: 0.17644019443958123}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9432292960786068, inter_leg: 1.1406334276894796, stance_knee: 1.0049150309837696, swing_knee: 1.062423090079164, stance_ankle: 0.9777164886936432, swing_ankle: 0.9826023936601898, hip_adduction: 1.0138631148771178}
    pd_gains:
      upper_body: {kp: 36.8568082482335, kd: 1.0460924804699634}
      inter_leg: {kp: 28.088294631302972, kd: 0.2617169934485383}
      stance_knee: {kp: 39.610368992737456, kd: 1.2746410722878097}
      swing_knee: {kp: 2.70587710143763, kd: 0.051370070209611776}
      stance_ankle: {kp: 34.44778808533218, kd: 0.4634749801393568}
      swing_ankle: {kp: 6.667797381416682, kd: 0.4122336834752519}
      hip_adduction: {kp: 15.585321236160619, kd: 1.10330694529159}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14786392964017023, phi_a_st: 0.09666829891460504, dphi_b: -0.1549749620255078, dphi_k_st: 0.09429822479726618, dphi_k_sw: 0.10775835478521695, dphi_a_st: -0.0905685692100152, bias: -0.2345408376969368}
      inter_leg: {phi_t_st: 0.1516029142781725, phi_il: 0.07658401605386148, phi_k_st: 0.0452423326812766, phi_k_sw: -0.0433360456065467, phi_a_st: 0.01941673830676672, dphi_il: -0.24685661863284403, bias: 0.7151948767249933}
      stance_knee: {phi_k_st: -0.13595775834677204, dphi_k_st: 0.03737781606098982, bias: 0.1064490932446757}
      swing_knee: {phi_k_sw: 0.12946088885394463, dphi_k_sw: -0.005615094214448675, bias: -0.10841536610776001}
      stance_ankle: {phi_b: -0.022598762601670604, phi_k_st: -0.05719845061331065, phi_a_st: 0.1738749625698084, phi_a_sw: 0.1351940170591014, dphi_t_st: 0.033237774914438564, dphi_il: 0.061610038847999864, dphi_k_st: -0.17452607955605398, dphi_a_st: -0.007198343873165234, dphi_a_sw: 0.039625731718364955, bias: -0.4017525137711408}
      swing_ankle: {phi_a_sw: -0.0434833781424776, dphi_a_sw: 0.05540765832112511, bias: -0.016274344953304938}
      hip_adduction: {phi_a_st: 0.07044956709784105, dphi_a_st: 0.04147793775205695, phi_roll: 0.0011167211590547678, phi_yaw: -0.07893744115437315, phi_add: 0.05013108456416583, dphi_roll: 0.3104869823750541, dphi_yaw: 0.04564877833543323, dphi_add: 0.025438502031132113, bias: 0.19561936731257318}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9300189324174818, inter_leg: 1.1228034385097454, stance_knee: 1.0015246523105759, swing_knee: 1.039993436070074, stance_ankle: 0.9927449193976118, swing_ankle: 0.9534096170474102, hip_adduction: 1.0220614205649305}
    pd_gains:
      upper_body: {kp: 36.844933731817186, kd: 1.0952224348891932}
      inter_leg: {kp: 28.088793844750548, kd: 0.24625807842022324}
      stance_knee: {kp: 39.602296934382544, kd: 1.2827518289274331}
      swing_knee: {kp: 2.6827795624383386, kd: 0.08476724801782826}
      stance_ankle: {kp: 34.42894827950429, kd: 0.4641353357343762}
      swing_ankle: {kp: 6.660374286173094, kd: 0.45855970906428734}
      hip_adduction: {kp: 15.58001592848831, kd: 1.0916630103685396}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11407387793910762, phi_a_st: 0.08281895383375923, dphi_b: -0.13656407741130808, dphi_k_st: 0.06488407726694928, dphi_k_sw: 0.11051386906266102, dphi_a_st: -0.08289819405508081, bias: -0.22837061228212363}
      inter_leg: {phi_t_st: 0.15082964539226282, phi_il: 0.05861002717950181, phi_k_st: 0.024048071139197408, phi_k_sw: -0.061452414440309515, phi_a_st: -0.005266085005012915, dphi_il: -0.27583516389286566, bias: 0.7183202108026455}
      stance_knee: {phi_k_st: -0.12437144519100471, dphi_k_st: 0.043656511983798496, bias: 0.11737360940564791}
      swing_knee: {phi_k_sw: 0.09754437713385591, dphi_k_sw: -0.07620401538537148, bias: -0.07391030473430582}
      stance_ankle: {phi_b: -0.03159816974814701, phi_k_st: -0.07676913526160255, phi_a_st: 0.1626285108512665, phi_a_sw: 0.1312427755555691, dphi_t_st: 0.05436277932547697, dphi_il: 0.08795629153602581, dphi_k_st: -0.1741560041755595, dphi_a_st: 0.004689112330017268, dphi_a_sw: 0.03665833470360179, bias: -0.43007877702609637}
      swing_ankle: {phi_a_sw: -0.09083852551740476, dphi_a_sw: 0.07535332444877772, bias: -0.024812489316384537}
      hip_adduction: {phi_a_st: 0.07829960759799912, dphi_a_st: 0.05993445478021059, phi_roll: -0.0021107100936024453, phi_yaw: -0.07085938840118702, phi_add: 0.07951191816556115, dphi_roll: 0.2613461647589148, dphi_yaw: 0.06496540669004075, dphi_add: 0.05817431789729611, bias: 0.17791603964043334}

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
      upper_body: {kp: 36.842212589470655, kd: 1.0869838997179222}
      inter_leg: {kp: 28.08306912267012, kd: 0.24272355790007616}
      stance_knee: {kp: 39.58962952336474, kd: 1.2646120123915108}
      swing_knee: {kp: 2.6800435872953243, kd: 0.07332338110856994}
      stance_ankle: {kp: 34.425354784698825, kd: 0.47154686724083245}
      swing_ankle: {kp: 6.682104815833047, kd: 0.4510043599877317}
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
      upper_body: {phi_b: 0.11323632506602116, phi_a_st: 0.08629540021178916, dphi_b: -0.12159081563381208, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.1262684772208677, dphi_a_st: -0.09062840520622331, bias: -0.2178857529674673}
      inter_leg: {phi_t_st: 0.14436413728456127, phi_il: 0.08265751642513058, phi_k_st: 0.017234456533168817, phi_k_sw: -0.07729259730168803, phi_a_st: -0.001594706121449602, dphi_il: -0.24696528171791582, bias: 0.7221033293141169}
      stance_knee: {phi_k_st: -0.11539223056185488, dphi_k_st: 0.017799635841005097, bias: 0.11494567656565584}
      swing_knee: {phi_k_sw: 0.083220766217746, dphi_k_sw: -0.01142051307835621, bias: -0.09102283710396107}
      stance_ankle: {phi_b: -0.035335238871851395, phi_k_st: -0.06406711375402657, phi_a_st: 0.14447002530817799, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.02804199641023863, dphi_il: 0.06516600502329147, dphi_k_st: -0.18592485121342459, dphi_a_st: -0.002847068178355168, dphi_a_sw: 0.053817523464193925, bias: -0.4140551522141776}
      swing_ankle: {phi_a_sw: -0.05158981608796717, dphi_a_sw: 0.05284875269699645, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.020201022241339277, dphi_a_st: 0.08951643847554341, phi_roll: -0.020130961641737184, phi_yaw: -0.0886293391651904, phi_add: 0.09848013567699247, dphi_roll: 0.2693565608823359, dphi_yaw: 0.06826211602406924, dphi_add: 0.0032079145992301317, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9058014239333821, inter_leg: 1.134457866098936, stance_knee: 0.9871975475335817, swing_knee: 1.0504845924608806, stance_ankle: 0.9846042252693811, swing_ankle: 0.9752776102566669, hip_adduction: 1.0312908551256397}
    pd_gains:
      upper_body: {kp: 36.870085755684144, kd: 1.0844926625432811}
      inter_leg: {kp: 28.081123032975327, kd: 0.2811843033774255}
      stance_knee: {kp: 39.61443838874525, kd: 1.2395345838200085}
      swing_knee: {kp: 2.6783149770728865, kd: 0.08897553576499721}
      stance_ankle: {kp: 34.42516219495478, kd: 0.45305224046089393}
      swing_ankle: {kp: 6.666881099523247, kd: 0.4880633218216181}
      hip_adduction: {kp: 15.548168545582195, kd: 1.1041451859169398}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13983324184751428, phi_a_st: 0.09962891027377252, dphi_b: -0.1075715594892471, dphi_k_st: 0.0714142010440081, dphi_k_sw: 0.10528393807399329, dphi_a_st: -0.061283318651972445, bias: -0.22070409355392623}
      inter_leg: {phi_t_st: 0.18564419885415867, phi_il: 0.08411358872164514, phi_k_st: 0.012335086884802204, phi_k_sw: -0.0317559746473124, phi_a_st: 0.010132354226622951, dphi_il: -0.23930904716344356, bias: 0.7193703938814906}
      stance_knee: {phi_k_st: -0.12906864424922743, dphi_k_st: 0.06077952928243018, bias: 0.10862970990664368}
      swing_knee: {phi_k_sw: 0.08242466649926307, dphi_k_sw: -0.07878036822263973, bias: -0.09110331868829616}
      stance_ankle: {phi_b: -0.047846069781014494, phi_k_st: -0.07049844501059939, phi_a_st: 0.1814864465330321, phi_a_sw: 0.1363300034696264, dphi_t_st: 0.0346738543526431, dphi_il: 0.058509740998360565, dphi_k_st: -0.1761641999058442, dphi_a_st: 0.00888486130363818, dphi_a_sw: 0.02438398536905044, bias: -0.4096543034916328}
      swing_ankle: {phi_a_sw: -0.05215130693546724, dphi_a_sw: 0.010688792313308446, bias: -0.011142086462758109}
      hip_adduction: {phi_a_st: 0.030357761726944103, dphi_a_st: 0.04830968303492253, phi_roll: 0.00012839523615574546, phi_yaw: -0.09957304283756975, phi_add: 0.109601298199769, dphi_roll: 0.30041037994442243, dphi_yaw: 0.06616830282807715, dphi_add: 0.049184733517679505, bias: 0.15693893759722513}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9740716552144921, inter_leg: 1.1450090844055572, stance_knee: 0.9864018122216379, swing_knee: 1.0528765727112577, stance_ankle: 1.0024920505429762, swing_ankle: 0.9983109733025456, hip_adduction: 1.0094723144302915}
    pd_gains:
      upper_body: {kp: 36.837710076237286, kd: 1.0850281783627551}
      inter_leg: {kp: 28.081416506807372, kd: 0.2823488792827379}
      stance_knee: {kp: 39.64035106958723, kd: 1.264566476419575}
      swing_knee: {kp: 2.6897143906259626, kd: 0.07704940799331059}
      stance_ankle: {kp: 34.42259697091583, kd: 0.4442726695695329}
      swing_ankle: {kp: 6.687602984025545, kd: 0.4481863770635364}
      hip_adduction: {kp: 15.5488991198159, kd: 1.1054789119591548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13854673161659542, phi_a_st: 0.0846059796356658, dphi_b: -0.15056687236336605, dphi_k_st: 0.07670291432336587, dphi_k_sw: 0.09780505080895353, dphi_a_st: -0.0723718307601483, bias: -0.21042146788020732}
      inter_leg: {phi_t_st: 0.17860921068006338, phi_il: 0.0839873342154852, phi_k_st: 0.01597846977504885, phi_k_sw: -0.0551984757788776, phi_a_st: -0.004076920285963738, dphi_il: -0.25267572960347173, bias: 0.7261120701427161}
      stance_knee: {phi_k_st: -0.1423645474094529, dphi_k_st: 0.08263501404442103, bias: 0.11104837924282268}
      swing_knee: {phi_k_sw: 0.08206614340398102, dphi_k_sw: -0.08383612870906879, bias: -0.06853896455258499}
      stance_ankle: {phi_b: -0.010594367206972134, phi_k_st: -0.05513785001420084, phi_a_st: 0.17095315236417163, phi_a_sw: 0.13947356557946014, dphi_t_st: 0.0359315083611181, dphi_il: 0.06949478862219424, dphi_k_st: -0.17272009283682124, dphi_a_st: 0.012834721263627787, dphi_a_sw: 0.04820993617029118, bias: -0.3983455700076673}
      swing_ankle: {phi_a_sw: -0.05015815225146269, dphi_a_sw: 0.014701891526992646, bias: -0.01859350036174803}
      hip_adduction: {phi_a_st: 0.04923613242628496, dphi_a_st: 0.1267807317751387, phi_roll: -0.038473975591444456, phi_yaw: -0.09511206321494357, phi_add: 0.03301683983661239, dphi_roll: 0.303002844350239, dphi_yaw: 0.07229747185855338, dphi_add: 0.042383202154487834, bias: 0.16460383540916998}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.962273808786507, inter_leg: 1.1297585080970969, stance_knee: 0.9828723841370319, swing_knee: 1.0592773606403492, stance_ankle: 1.0088169181139672, swing_ankle: 0.9912303183698282, hip_adduction: 1.0104491955238035}
    pd_gains:
      upper_body: {kp: 36.84828488537672, kd: 1.077946962409528}
      inter_leg: {kp: 28.081780736915693, kd: 0.24734616574483748}
      stance_knee: {kp: 39.64003301861643, kd: 1.2926957154629206}
      swing_knee: {kp: 2.701600627345026, kd: 0.06721787023701349}
      stance_ankle: {kp: 34.44822058561267, kd: 0.4387382724672575}
      swing_ankle: {kp: 6.675214300821032, kd: 0.45845887886592845}
      hip_adduction: {kp: 15.57723299318463, kd: 1.0936726599775703}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15167788289473078, phi_a_st: 0.08487377965903775, dphi_b: -0.1284384122361326, dphi_k_st: 0.0951515505890799, dphi_k_sw: 0.09857731622188559, dphi_a_st: -0.08552969432814318, bias: -0.23427544012525733}
      inter_leg: {phi_t_st: 0.1453399175360514, phi_il: 0.052467499791256506, phi_k_st: 0.012554876025911387, phi_k_sw: -0.06640167983567613, phi_a_st: -0.0034897583598488, dphi_il: -0.24358846656974026, bias: 0.7065787980913245}
      stance_knee: {phi_k_st: -0.1253379231427483, dphi_k_st: 0.042205242908597264, bias: 0.13436859052390276}
      swing_knee: {phi_k_sw: 0.07316860109767136, dphi_k_sw: -0.024508033135039117, bias: -0.07894616368243193}
      stance_ankle: {phi_b: -0.03783606178000007, phi_k_st: -0.054202748590337135, phi_a_st: 0.1803100056867714, phi_a_sw: 0.12758983689702488, dphi_t_st: 0.04247138779567897, dphi_il: 0.046868462048036644, dphi_k_st: -0.16193477008198012, dphi_a_st: -0.004067058917179223, dphi_a_sw: 0.021765764162070704, bias: -0.4048146496376998}
      swing_ankle: {phi_a_sw: -0.036072171402523015, dphi_a_sw: 0.07277926425232893, bias: -0.055562856333002855}
      hip_adduction: {phi_a_st: 0.07477017358406846, dphi_a_st: 0.048156159861920705, phi_roll: -0.0002917419625070284, phi_yaw: -0.07915463742579183, phi_add: 0.10201749935713594, dphi_roll: 0.28789652374964597, dphi_yaw: 0.05518918286738195, dphi_add: 0.05512771618570901, bias: 0.16945930063717285}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9624552029270459, inter_leg: 1.1398747566532326, stance_knee: 0.9839273207563658, swing_knee: 1.049334566493817, stance_ankle: 0.9902128127863767, swing_ankle: 0.9737994371584461, hip_adduction: 1.0101110328030427}
    pd_gains:
      upper_body: {kp: 36.8306231102644, kd: 1.0530258803138188}
      inter_leg: {kp: 28.082257559328177, kd: 0.2599245694321849}
      stance_knee: {kp: 39.64099702683493, kd: 1.2587728578909412}
      swing_knee: {kp: 2.6822740573341752, kd: 0.0913270982367905}
      stance_ankle: {kp: 34.44606839975523, kd: 0.47059894582484607}
      swing_ankle: {kp: 6.677199467711377, kd: 0.45837795926948177}
      hip_adduction: {kp: 15.577215091558053, kd: 1.093388373563352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.1063377853653533, dphi_b: -0.13510214818497746, dphi_k_st: 0.089421475733299, dphi_k_sw: 0.11360845214101233, dphi_a_st: -0.12528280132529, bias: -0.21784224247906922}
      inter_leg: {phi_t_st: 0.14027683892475884, phi_il: 0.0771972588384841, phi_k_st: 0.013821547294781421, phi_k_sw: -0.06977987222730507, phi_a_st: 0.01358913016481407, dphi_il: -0.23560135649066735, bias: 0.7181758661560492}
      stance_knee: {phi_k_st: -0.13518452215872676, dphi_k_st: 0.04023091060690366, bias: 0.11064584448890975}
      swing_knee: {phi_k_sw: 0.0777306480963154, dphi_k_sw: -0.015577971202090294, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.0019531223837736473, phi_k_st: -0.05198658236922312, phi_a_st: 0.16652635431970977, phi_a_sw: 0.13732190402648964, dphi_t_st: 0.041376330690707425, dphi_il: 0.0748535549818244, dphi_k_st: -0.1716865174538113, dphi_a_st: 0.00537316604664949, dphi_a_sw: 0.05253087692569065, bias: -0.40356318712457767}
      swing_ankle: {phi_a_sw: -0.10681507829011568, dphi_a_sw: 0.0138661762033779, bias: -0.0026695710837097942}
      hip_adduction: {phi_a_st: 0.08487436316588517, dphi_a_st: 0.05092929577048161, phi_roll: -0.0008476285514361168, phi_yaw: -0.08731630124074152, phi_add: 0.09664220025340159, dphi_roll: 0.25563842507201356, dphi_yaw: 0.056257134756304936, dphi_add: 0.043530080605622724, bias: 0.1578306793352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9416091435854674, inter_leg: 1.1370661409326466, stance_knee: 0.9897720796441054, swing_knee: 1.046525862077702, stance_ankle: 0.9871015397772629, swing_ankle: 0.9835484452988448, hip_adduction: 1.0083186341441155}
    pd_gains:
      upper_body: {kp: 36.836343766864445, kd: 1.0826063678389442}
      inter_leg: {kp: 28.07379223692572, kd: 0.25569171187323314}
      stance_knee: {kp: 39.6298931048039, kd: 1.2676569297131797}
      swing_knee: {kp: 2.6924538075908075, kd: 0.05572277752051026}
      stance_ankle: {kp: 34.44417081700645, kd: 0.462852755919791}
      swing_ankle: {kp: 6.660484253644271, kd: 0.4253454531426141}
      hip_adduction: {kp: 15.559548072697805, kd: 1.10767043865087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10921538474231951, phi_a_st: 0.07888558652129785, dphi_b: -0.1132091503853836, dphi_k_st: 0.06199855371167979, dphi_k_sw: 0.10415587231871652, dphi_a_st: -0.08769002012488346, bias: -0.21855660961749504}
      inter_leg: {phi_t_st: 0.13594481206670805, phi_il: 0.07973561517161827, phi_k_st: 0.03313747024817675, phi_k_sw: -0.06866338669880398, phi_a_st: 0.00647566514191553, dphi_il: -0.25701227136724486, bias: 0.7142193260386582}
      stance_knee: {phi_k_st: -0.13889850729200076, dphi_k_st: 0.07415163583173733, bias: 0.13605409352159334}
      swing_knee: {phi_k_sw: 0.08272372778809442, dphi_k_sw: -0.09185422606915467, bias: -0.07293563150013961}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.06693755124963884, phi_a_st: 0.16258074720521423, phi_a_sw: 0.11706212668764968, dphi_t_st: 0.04389682860954471, dphi_il: 0.0851830723060645, dphi_k_st: -0.17063817407472118, dphi_a_st: -0.006707355046526753, dphi_a_sw: 0.044257039809470385, bias: -0.3944744449551779}
      swing_ankle: {phi_a_sw: -0.043776692118951535, dphi_a_sw: 0.017255329907641982, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.03593687912955541, dphi_a_st: 0.050040285892680086, phi_roll: -0.04397278511326546, phi_yaw: -0.08353115126891361, phi_add: 0.09362836578680953, dphi_roll: 0.30045059229778515, dphi_yaw: 0.05111275013475661, dphi_add: 0.02985370305654353, bias: 0.16555481981311543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9895811413216989, inter_leg: 1.1466337003679141, stance_knee: 1.0138941836990576, swing_knee: 1.057833619701278, stance_ankle: 0.9692817648380201, swing_ankle: 0.9830164845887914, hip_adduction: 1.0176752081709237}
    pd_gains:
      upper_body: {kp: 36.817082318088865, kd: 1.0663742205084714}
      inter_leg: {kp: 28.039787566425076, kd: 0.2420757736476752}
      stance_knee: {kp: 39.62720909134702, kd: 1.2791011515364472}
      swing_knee: {kp: 2.699705082974397, kd: 0.07008641446829979}
      stance_ankle: {kp: 34.44437269333123, kd: 0.47129779735721256}
      swing_ankle: {kp: 6.68796524896145, kd: 0.4699102590320088}
      hip_adduction: {kp: 15.558166011888014, kd: 1.10573629713664}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1046513896890637, phi_a_st: 0.07100270554098549, dphi_b: -0.12121406448706296, dphi_k_st: 0.06756850691173566, dphi_k_sw: 0.09167477935076096, dphi_a_st: -0.06921962156212909, bias: -0.23275989306603925}
      inter_leg: {phi_t_st: 0.13539280740252105, phi_il: 0.05337761606721689, phi_k_st: 0.02105212922393735, phi_k_sw: -0.07511955665048206, phi_a_st: 0.03126915234482918, dphi_il: -0.2849086741796231, bias: 0.7094268929810865}
      stance_knee: {phi_k_st: -0.1202085491690156, dphi_k_st: 0.04193399691405068, bias: 0.09765226441244237}
      swing_knee: {phi_k_sw: 0.09022238801363593, dphi_k_sw: -0.003752564532611105, bias: -0.11494837480298}
      stance_ankle: {phi_b: -0.01903011428438657, phi_k_st: -0.05811650768946823, phi_a_st: 0.16099442818946733, phi_a_sw: 0.1295688399393485, dphi_t_st: 0.03331947406777142, dphi_il: 0.08532261139112475, dphi_k_st: -0.13815200613694972, dphi_a_st: 0.005981698775227081, dphi_a_sw: 0.050217200536963214, bias: -0.4200177848062269}
      swing_ankle: {phi_a_sw: -0.09570043541413938, dphi_a_sw: 0.04601497850666543, bias: -0.04204744760989737}
      hip_adduction: {phi_a_st: 0.056685724493653736, dphi_a_st: 0.04988320315150672, phi_roll: -0.035455942898848826, phi_yaw: -0.0926978497659049, phi_add: 0.05912071375300611, dphi_roll: 0.284924478647312, dphi_yaw: 0.05437254496227199, dphi_add: 0.0752000863137257, bias: 0.1590227651374979}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9528545199533727, inter_leg: 1.1083685427897754, stance_knee: 0.9932203698255663, swing_knee: 1.0388150547524857, stance_ankle: 0.9984045245786549, swing_ankle: 0.9661125420658682, hip_adduction: 1.00368576945735}
    pd_gains:
      upper_body: {kp: 36.8422309417091, kd: 1.1046946816987415}
      inter_leg: {kp: 28.090902732535582, kd: 0.28545353040687316}
      stance_knee: {kp: 39.63520471455106, kd: 1.238850172880452}
      swing_knee: {kp: 2.689221059981679, kd: 0.05987913729735864}
      stance_ankle: {kp: 34.42363414213675, kd: 0.45259496565320806}
      swing_ankle: {kp: 6.67123095607557, kd: 0.4186554200543937}
      hip_adduction: {kp: 15.564863294039244, kd: 1.0705796939544092}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1382215017772646, phi_a_st: 0.09430099202170827, dphi_b: -0.11853322011261547, dphi_k_st: 0.06943334124687373, dphi_k_sw: 0.10105992489879614, dphi_a_st: -0.06293819827997701, bias: -0.2363335152910179}
      inter_leg: {phi_t_st: 0.16977203088815662, phi_il: 0.0538101049378165, phi_k_st: 0.03127669315467314, phi_k_sw: -0.08337211447249765, phi_a_st: 0.01055109343451908, dphi_il: -0.2535825223754249, bias: 0.7304066135650588}
      stance_knee: {phi_k_st: -0.13333257910530977, dphi_k_st: 0.029902002382012193, bias: 0.10859352700256561}
      swing_knee: {phi_k_sw: 0.08825428045685808, dphi_k_sw: -0.020361043170479244, bias: -0.09590729220317118}
      stance_ankle: {phi_b: -0.008617196015891374, phi_k_st: -0.05977312119799598, phi_a_st: 0.16825548993793107, phi_a_sw: 0.14127945468437525, dphi_t_st: 0.05141782944589583, dphi_il: 0.0588768592657015, dphi_k_st: -0.1506836751795309, dphi_a_st: -0.007528989350412244, dphi_a_sw: 0.042566486671954694, bias: -0.39841336474544736}
      swing_ankle: {phi_a_sw: -0.10831273425422454, dphi_a_sw: 0.015666988091588653, bias: -0.009684630646501451}
      hip_adduction: {phi_a_st: 0.07490800454881928, dphi_a_st: 0.04779368082543574, phi_roll: -0.02987325831183754, phi_yaw: -0.08115817667259477, phi_add: 0.03893187673217404, dphi_roll: 0.27834300425323777, dphi_yaw: 0.061464935608228986, dphi_add: 0.0369396045465069, bias: 0.17674281689412813}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9086751571193047, inter_leg: 1.1370661409326466, stance_knee: 0.9771944704161003, swing_knee: 1.0560430524890059, stance_ankle: 0.9871015397772629, swing_ankle: 0.9835484452988448, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.836343766864445, kd: 1.0489763465935624}
      inter_leg: {kp: 28.07379223692572, kd: 0.25569171187323314}
      stance_knee: {kp: 39.644153269901615, kd: 1.2716638483688647}
      swing_knee: {kp: 2.7091796898334852, kd: 0.09996092504104599}
      stance_ankle: {kp: 34.444776206492556, kd: 0.4611463900581536}
      swing_ankle: {kp: 6.6721980583053995, kd: 0.44762629230440604}
      hip_adduction: {kp: 15.583947863131762, kd: 1.0951745798971702}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135908040494194, phi_a_st: 0.08679029945976803, dphi_b: -0.14999429680513995, dphi_k_st: 0.0591606421104419, dphi_k_sw: 0.10415587231871652, dphi_a_st: -0.0861134514236763, bias: -0.21855660961749504}
      inter_leg: {phi_t_st: 0.13594481206670805, phi_il: 0.07973561517161827, phi_k_st: 0.03377556626167078, phi_k_sw: -0.0633138539263974, phi_a_st: 0.00647566514191553, dphi_il: -0.23370909947318896, bias: 0.7113176704374002}
      stance_knee: {phi_k_st: -0.11986300815680555, dphi_k_st: 0.04209556336572573, bias: 0.11420026903000836}
      swing_knee: {phi_k_sw: 0.08272372778809442, dphi_k_sw: -0.08418022697860034, bias: -0.10560486358254449}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.08085789680873154, phi_a_st: 0.16881114621653381, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.04389682860954471, dphi_il: 0.05152198004239131, dphi_k_st: -0.17063817407472118, dphi_a_st: -0.0066624210978848825, dphi_a_sw: 0.057326594470705455, bias: -0.4006907673454498}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.017255329907641982, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.03593687912955541, dphi_a_st: 0.050040285892680086, phi_roll: -0.03234664516099214, phi_yaw: -0.09497499455202724, phi_add: 0.1054433850576428, dphi_roll: 0.30748449484975504, dphi_yaw: 0.05896673329522206, dphi_add: 0.03441638099949734, bias: 0.15652233187253983}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9019102226494755, inter_leg: 1.1129754718529976, stance_knee: 0.9839273207563658, swing_knee: 1.046525862077702, stance_ankle: 0.9880259831058401, swing_ankle: 0.9835484452988448, hip_adduction: 1.0693811059751552}
    pd_gains:
      upper_body: {kp: 36.85073059325569, kd: 1.087354652257944}
      inter_leg: {kp: 28.082257559328177, kd: 0.25701745150031347}
      stance_knee: {kp: 39.651041732000955, kd: 1.2916110155171219}
      swing_knee: {kp: 2.681696137389496, kd: 0.07044747445034151}
      stance_ankle: {kp: 34.42427855584505, kd: 0.462852755919791}
      swing_ankle: {kp: 6.703397800441462, kd: 0.42647662469654335}
      hip_adduction: {kp: 15.558152486553974, kd: 1.0981892103659276}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.0871813431179989, dphi_b: -0.1414872953293842, dphi_k_st: 0.055803894934967097, dphi_k_sw: 0.11360845214101233, dphi_a_st: -0.12528280132529, bias: -0.22585391189525203}
      inter_leg: {phi_t_st: 0.1492052131556483, phi_il: 0.0771972588384841, phi_k_st: 0.02120613107099114, phi_k_sw: -0.04276131682331545, phi_a_st: 0.01358913016481407, dphi_il: -0.23560135649066735, bias: 0.7181758661560492}
      stance_knee: {phi_k_st: -0.13518452215872676, dphi_k_st: 0.06621621277846777, bias: 0.11064584448890975}
      swing_knee: {phi_k_sw: 0.09072754318610336, dphi_k_sw: -0.0753578650427276, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.0019531223837736473, phi_k_st: -0.0494871930878724, phi_a_st: 0.15031417772557454, phi_a_sw: 0.13732190402648964, dphi_t_st: 0.04476283187109299, dphi_il: 0.0748535549818244, dphi_k_st: -0.1716865174538113, dphi_a_st: 0.0005976650124524109, dphi_a_sw: 0.05253087692569065, bias: -0.395137232339769}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.0138661762033779, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.08487436316588517, dphi_a_st: 0.05092929577048161, phi_roll: -0.007461546700650765, phi_yaw: -0.09497499455202724, phi_add: 0.10520195254551573, dphi_roll: 0.29850381666711484, dphi_yaw: 0.06537205362451894, dphi_add: 0.043530080605622724, bias: 0.1578306793352}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9227598256775673, inter_leg: 1.133291680532965, stance_knee: 0.9771944704161003, swing_knee: 1.0554887822005314, stance_ankle: 0.9664646059294829, swing_ankle: 0.9835484452988448, hip_adduction: 1.0272831379442}
    pd_gains:
      upper_body: {kp: 36.865645436606336, kd: 1.0823255091225603}
      inter_leg: {kp: 28.020467137896375, kd: 0.2502771460675447}
      stance_knee: {kp: 39.651041732000955, kd: 1.2706807269800746}
      swing_knee: {kp: 2.6880865303362063, kd: 0.07044747445034151}
      stance_ankle: {kp: 34.42427855584505, kd: 0.462852755919791}
      swing_ankle: {kp: 6.703397800441462, kd: 0.41106913651644267}
      hip_adduction: {kp: 15.573532701726402, kd: 1.1002744675147738}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13026399175901368, phi_a_st: 0.0871813431179989, dphi_b: -0.1575118503794147, dphi_k_st: 0.08668139033434748, dphi_k_sw: 0.09553014349918433, dphi_a_st: -0.07446268825143541, bias: -0.22585391189525203}
      inter_leg: {phi_t_st: 0.1537431175785329, phi_il: 0.05229880651624059, phi_k_st: 0.022841871855758263, phi_k_sw: -0.0633138539263974, phi_a_st: 0.02518752187889707, dphi_il: -0.2411262666925999, bias: 0.7113176704374002}
      stance_knee: {phi_k_st: -0.13548778835862677, dphi_k_st: 0.044987344707543946, bias: 0.10662024262111038}
      swing_knee: {phi_k_sw: 0.09072754318610336, dphi_k_sw: -0.0753578650427276, bias: -0.08441107769503267}
      stance_ankle: {phi_b: -0.03196392995607862, phi_k_st: -0.0494871930878724, phi_a_st: 0.17522061008090184, phi_a_sw: 0.12750163288373847, dphi_t_st: 0.05454020584798246, dphi_il: 0.08399173730481367, dphi_k_st: -0.16077987970568408, dphi_a_st: -0.020616845885127015, dphi_a_sw: 0.040765182418693986, bias: -0.41359227774778895}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.05430988020288777, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.072085273932046, dphi_a_st: 0.05528522214170061, phi_roll: -0.014208227878476, phi_yaw: -0.07418718171244001, phi_add: 0.05500888734311017, dphi_roll: 0.2620158382383114, dphi_yaw: 0.06537205362451894, dphi_add: 0.061774982179228624, bias: 0.15866777930760081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.950930744368475, inter_leg: 1.133358033546665, stance_knee: 0.9966054225840772, swing_knee: 1.0619483801414995, stance_ankle: 0.9709456345999672, swing_ankle: 0.9677327011513722, hip_adduction: 1.0321759442149963}
    pd_gains:
      upper_body: {kp: 36.86229364119616, kd: 1.0230174245051373}
      inter_leg: {kp: 28.014335724401967, kd: 0.2528724671412129}
      stance_knee: {kp: 39.61530591886488, kd: 1.2680315440840093}
      swing_knee: {kp: 2.7211825985315876, kd: 0.056374152668266904}
      stance_ankle: {kp: 34.38766071431976, kd: 0.41776164669578686}
      swing_ankle: {kp: 6.676242651469394, kd: 0.4137243315488829}
      hip_adduction: {kp: 15.605373983832965, kd: 1.1092076069336634}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.099224354364153, phi_a_st: 0.09269409421546365, dphi_b: -0.16333095870295125, dphi_k_st: 0.08167576313603103, dphi_k_sw: 0.0910403734651384, dphi_a_st: -0.07847207111648005, bias: -0.23378131102296232}
      inter_leg: {phi_t_st: 0.1559175419776257, phi_il: 0.053560984775958574, phi_k_st: 0.02477375854819253, phi_k_sw: -0.04225168402611389, phi_a_st: 0.016492573461993933, dphi_il: -0.24036626435902927, bias: 0.7117434091462469}
      stance_knee: {phi_k_st: -0.13891403315928552, dphi_k_st: 0.038667994857067726, bias: 0.09748917911536192}
      swing_knee: {phi_k_sw: 0.0907696409993794, dphi_k_sw: -0.01847648920923805, bias: -0.08914827851510414}
      stance_ankle: {phi_b: -0.027406068857682563, phi_k_st: -0.07289770330468544, phi_a_st: 0.18059280028700708, phi_a_sw: 0.13391598577130942, dphi_t_st: 0.03319948192128933, dphi_il: 0.0694763798031344, dphi_k_st: -0.15148711076490862, dphi_a_st: 0.008541030440991965, dphi_a_sw: 0.041726037936153204, bias: -0.406984030140626}
      swing_ankle: {phi_a_sw: -0.08081056273711269, dphi_a_sw: 0.06529433085408876, bias: -0.04432822296216504}
      hip_adduction: {phi_a_st: 0.05388981268797935, dphi_a_st: 0.047841180586630214, phi_roll: -0.0035698122384917753, phi_yaw: -0.07970473095370431, phi_add: 0.0637127700328416, dphi_roll: 0.2664354276654069, dphi_yaw: 0.04050476442208512, dphi_add: 0.05926458512119734, bias: 0.16803911049323642}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9640006324174029, inter_leg: 1.1164186114327705, stance_knee: 0.9699212265017052, swing_knee: 1.0304437865437763, stance_ankle: 1.0158000019299325, swing_ankle: 0.987685880351684, hip_adduction: 1.0053933481007435}
    pd_gains:
      upper_body: {kp: 36.8353964915423, kd: 1.0829645649947568}
      inter_leg: {kp: 28.074199974392698, kd: 0.2840232075245355}
      stance_knee: {kp: 39.629668193496464, kd: 1.2725669647711442}
      swing_knee: {kp: 2.7043626513198102, kd: 0.06785113088211689}
      stance_ankle: {kp: 34.424343744088965, kd: 0.43496262779498857}
      swing_ankle: {kp: 6.679881320237464, kd: 0.4150459946966725}
      hip_adduction: {kp: 15.583104034992488, kd: 1.1079471757768005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13344752941006763, phi_a_st: 0.08499615841954047, dphi_b: -0.11978008377633492, dphi_k_st: 0.05410203164953936, dphi_k_sw: 0.09320280140630441, dphi_a_st: -0.0741326761746364, bias: -0.22070045445075154}
      inter_leg: {phi_t_st: 0.15092334541900765, phi_il: 0.08798534743455048, phi_k_st: 0.023710689679057383, phi_k_sw: -0.09194356465599679, phi_a_st: 0.0005243618052839455, dphi_il: -0.24253485294026622, bias: 0.7254380296653131}
      stance_knee: {phi_k_st: -0.13883651031566888, dphi_k_st: 0.078199638259505, bias: 0.11058658253245837}
      swing_knee: {phi_k_sw: 0.09209806876646555, dphi_k_sw: -0.0616608305592883, bias: -0.08760379303408397}
      stance_ankle: {phi_b: -0.015720319365473655, phi_k_st: -0.07134728774875243, phi_a_st: 0.17411637807962232, phi_a_sw: 0.13979543888665064, dphi_t_st: 0.045868084480289395, dphi_il: 0.08715330822402995, dphi_k_st: -0.1574583365652429, dphi_a_st: 0.017987358158732713, dphi_a_sw: 0.04255895303239143, bias: -0.39894934889384986}
      swing_ankle: {phi_a_sw: -0.10495403358070522, dphi_a_sw: 0.05869915702104239, bias: -0.02186817400386678}
      hip_adduction: {phi_a_st: 0.0672366755467674, dphi_a_st: 0.06171354507788263, phi_roll: -0.02036890108654373, phi_yaw: -0.06769410094719175, phi_add: 0.08971957725884475, dphi_roll: 0.2808069516607794, dphi_yaw: 0.053454064679397645, dphi_add: 0.05466176338811964, bias: 0.16991620176475547}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388341105491829, inter_leg: 1.1094954129282986, stance_knee: 0.9784669714020038, swing_knee: 1.0580301639895162, stance_ankle: 0.9892847580265405, swing_ankle: 0.9701017436325164, hip_adduction: 1.0266297428176188}
    pd_gains:
      upper_body: {kp: 36.854257853064595, kd: 1.095721265603864}
      inter_leg: {kp: 28.08174058535363, kd: 0.24496107662696287}
      stance_knee: {kp: 39.642171174873056, kd: 1.2560818674417449}
      swing_knee: {kp: 2.6806225228824117, kd: 0.0738616420744566}
      stance_ankle: {kp: 34.45283827428008, kd: 0.4694280228595666}
      swing_ankle: {kp: 6.682893378055445, kd: 0.450788650547378}
      hip_adduction: {kp: 15.571598308515533, kd: 1.0868745463076903}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14113121734078946, phi_a_st: 0.07495075083994604, dphi_b: -0.11528561740907979, dphi_k_st: 0.08271807785772957, dphi_k_sw: 0.09756445266846474, dphi_a_st: -0.09327611192317946, bias: -0.213960486853285}
      inter_leg: {phi_t_st: 0.13916514375630318, phi_il: 0.05893210293212502, phi_k_st: 0.02918614108570932, phi_k_sw: -0.07887797923227173, phi_a_st: 0.0030119432793635037, dphi_il: -0.27594191226485276, bias: 0.7071771055202164}
      stance_knee: {phi_k_st: -0.11966001339794723, dphi_k_st: 0.04924545114294708, bias: 0.11270456942794976}
      swing_knee: {phi_k_sw: 0.10119700024417044, dphi_k_sw: -0.015142911149054727, bias: -0.06166619091562714}
      stance_ankle: {phi_b: -0.0265746928729648, phi_k_st: -0.07559305679128438, phi_a_st: 0.1660450423767655, phi_a_sw: 0.14642162976491155, dphi_t_st: 0.028171562513504597, dphi_il: 0.07529032323754149, dphi_k_st: -0.17996780979618446, dphi_a_st: -0.0004092960770486505, dphi_a_sw: 0.05011589985642259, bias: -0.41563841513224126}
      swing_ankle: {phi_a_sw: -0.10504645310909184, dphi_a_sw: 0.0507802336303399, bias: -0.027637846689645484}
      hip_adduction: {phi_a_st: 0.07935834701203276, dphi_a_st: 0.0670905597839866, phi_roll: -0.008342888259699742, phi_yaw: -0.11718566541964695, phi_add: 0.09266279806731129, dphi_roll: 0.2698902605476155, dphi_yaw: 0.046704225603403766, dphi_add: 0.06442700996886964, bias: 0.156271612018521}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9639739046313927, inter_leg: 1.1401290321996458, stance_knee: 0.9771944704161003, swing_knee: 1.0562544318710698, stance_ankle: 0.9871015397772629, swing_ankle: 0.9835484452988448, hip_adduction: 1.0185532949537435}
    pd_gains:
      upper_body: {kp: 36.845525180507494, kd: 1.0826063678389442}
      inter_leg: {kp: 28.07379223692572, kd: 0.25569171187323314}
      stance_knee: {kp: 39.6298931048039, kd: 1.2424129663023997}
      swing_knee: {kp: 2.6973250180554342, kd: 0.05984649379202755}
      stance_ankle: {kp: 34.420691944603306, kd: 0.462852755919791}
      swing_ankle: {kp: 6.678207431515919, kd: 0.4157029355733506}
      hip_adduction: {kp: 15.559548072697805, kd: 1.10767043865087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15306735777166747, phi_a_st: 0.06659070640939503, dphi_b: -0.16153419196158367, dphi_k_st: 0.0591606421104419, dphi_k_sw: 0.10415587231871652, dphi_a_st: -0.07074145021772943, bias: -0.22297467195285242}
      inter_leg: {phi_t_st: 0.1440180625845682, phi_il: 0.059353075717489774, phi_k_st: 0.019406513548891807, phi_k_sw: -0.0633138539263974, phi_a_st: 0.022313337213273627, dphi_il: -0.2598142450491608, bias: 0.7113176704374002}
      stance_knee: {phi_k_st: -0.11803075588446256, dphi_k_st: 0.06621621277846777, bias: 0.10533640799867179}
      swing_knee: {phi_k_sw: 0.07151452581062608, dphi_k_sw: -0.08418022697860034, bias: -0.09197387506993025}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.06693755124963884, phi_a_st: 0.16258074720521423, phi_a_sw: 0.143900092496559, dphi_t_st: 0.04389682860954471, dphi_il: 0.0851830723060645, dphi_k_st: -0.13872676421365826, dphi_a_st: 0.012353583948982982, dphi_a_sw: 0.044257039809470385, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.06092452926520712, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.031262844988286194, dphi_a_st: 0.050040285892680086, phi_roll: -0.007553170617765939, phi_yaw: -0.07520977820526509, phi_add: 0.04904741453326062, dphi_roll: 0.29242216080837813, dphi_yaw: 0.08030656168953873, dphi_add: 0.056919553072730125, bias: 0.15652233187253983}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9595417424581265, inter_leg: 1.1574576642701708, stance_knee: 1.0090507429780595, swing_knee: 1.060674102726195, stance_ankle: 0.9690725066981789, swing_ankle: 0.9735298829513316, hip_adduction: 1.0032732408780376}
    pd_gains:
      upper_body: {kp: 36.845849809051664, kd: 1.0857668716984805}
      inter_leg: {kp: 28.09217714907632, kd: 0.28750064341422704}
      stance_knee: {kp: 39.65264257063242, kd: 1.272678913327729}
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
      upper_body: {phi_b: 0.1416049529400936, phi_a_st: 0.08693857968210354, dphi_b: -0.15035165874271408, dphi_k_st: 0.077396819894193, dphi_k_sw: 0.07995403677700946, dphi_a_st: -0.0612112148628236, bias: -0.2386986528871187}
      inter_leg: {phi_t_st: 0.14688693395055646, phi_il: 0.07075211680518252, phi_k_st: 0.01186422316378262, phi_k_sw: -0.06740418563426887, phi_a_st: 0.025543626991779814, dphi_il: -0.24658518323534118, bias: 0.7254692293803863}
      stance_knee: {phi_k_st: -0.13557200614207504, dphi_k_st: 0.03283270796997753, bias: 0.09670324956056414}
      swing_knee: {phi_k_sw: 0.08347619145063073, dphi_k_sw: -0.053086784576069634, bias: -0.12244869729251774}
      stance_ankle: {phi_b: -0.03130479596094725, phi_k_st: -0.06040091783799099, phi_a_st: 0.17574934848808282, phi_a_sw: 0.13441012675377534, dphi_t_st: 0.04427267624621367, dphi_il: 0.06519160163431661, dphi_k_st: -0.15374613903651413, dphi_a_st: -0.009637311661362141, dphi_a_sw: 0.0292149579769587, bias: -0.41251310443403433}
      swing_ankle: {phi_a_sw: -0.047000891486855725, dphi_a_sw: 0.03569478614781749, bias: -0.005143740505845944}
      hip_adduction: {phi_a_st: 0.060442194753262034, dphi_a_st: 0.029755767838389974, phi_roll: -0.027393327892003664, phi_yaw: -0.09058495862993554, phi_add: 0.09892167941754057, dphi_roll: 0.25875213902682515, dphi_yaw: 0.05783667606585016, dphi_add: 0.049942940176008616, bias: 0.1820665315989032}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9051991238239083, inter_leg: 1.1366302368631895, stance_knee: 1.002235009348967, swing_knee: 1.0549454501496711, stance_ankle: 0.9767512646298071, swing_ankle: 0.9732769421142361, hip_adduction: 1.0112134428359532}
    pd_gains:
      upper_body: {kp: 36.844725006598466, kd: 1.083439411210727}
      inter_leg: {kp: 28.086211690497358, kd: 0.2799936455968576}
      stance_knee: {kp: 39.60497246180603, kd: 1.2770391563887395}
      swing_knee: {kp: 2.6863559533944525, kd: 0.0798976805505201}
      stance_ankle: {kp: 34.41583081429085, kd: 0.4331501085704389}
      swing_ankle: {kp: 6.706716494921037, kd: 0.45970117078973327}
      hip_adduction: {kp: 15.562822720273612, kd: 1.0601378403489305}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14230500332364282, phi_a_st: 0.08726383856453558, dphi_b: -0.16106461989338794, dphi_k_st: 0.07845208513493333, dphi_k_sw: 0.11068021064789463, dphi_a_st: -0.054413095219297526, bias: -0.23675146797422883}
      inter_leg: {phi_t_st: 0.1476895385510473, phi_il: 0.06606827060441028, phi_k_st: 0.018097411839286207, phi_k_sw: -0.06073228417166259, phi_a_st: 0.001947546249419235, dphi_il: -0.24901463917388067, bias: 0.7179688734378671}
      stance_knee: {phi_k_st: -0.15298983697903132, dphi_k_st: 0.06730381629482278, bias: 0.11412932552260671}
      swing_knee: {phi_k_sw: 0.0825974716276783, dphi_k_sw: -0.07687277044871527, bias: -0.07450689459422148}
      stance_ankle: {phi_b: -0.04481291951445163, phi_k_st: -0.050439272025260745, phi_a_st: 0.16532317334720412, phi_a_sw: 0.14415913491560875, dphi_t_st: 0.039378345697180336, dphi_il: 0.06994397230486889, dphi_k_st: -0.14269225949915323, dphi_a_st: -0.0012413995989653394, dphi_a_sw: 0.028315336135831076, bias: -0.4119084214446062}
      swing_ankle: {phi_a_sw: -0.053017910617603255, dphi_a_sw: 0.016726277301651084, bias: -0.015826981008920046}
      hip_adduction: {phi_a_st: 0.07827114849198007, dphi_a_st: 0.03372943313992686, phi_roll: -0.025104324013115614, phi_yaw: -0.08969236969369002, phi_add: 0.09692632426061067, dphi_roll: 0.3088640520677624, dphi_yaw: 0.05587768822480315, dphi_add: 0.05919640098474835, bias: 0.188116707591026}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9281388887156525, inter_leg: 1.1401290321996458, stance_knee: 0.9758291669163647, swing_knee: 1.0562544318710698, stance_ankle: 0.9624408982503488, swing_ankle: 0.9862716741440483, hip_adduction: 1.0165793558991316}
    pd_gains:
      upper_body: {kp: 36.851269613528274, kd: 1.0901671517545857}
      inter_leg: {kp: 28.064646702417786, kd: 0.24944819509900767}
      stance_knee: {kp: 39.635360435554134, kd: 1.2665758582903959}
      swing_knee: {kp: 2.6973250180554342, kd: 0.05984649379202755}
      stance_ankle: {kp: 34.44340601421201, kd: 0.4568351836124279}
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
      upper_body: {phi_b: 0.12430309864583747, phi_a_st: 0.07804115924896564, dphi_b: -0.11176550317153416, dphi_k_st: 0.09126997379828228, dphi_k_sw: 0.090576713513979, dphi_a_st: -0.07328301112435485, bias: -0.22297467195285242}
      inter_leg: {phi_t_st: 0.13431246969300645, phi_il: 0.07596880500011392, phi_k_st: 0.017969447805101506, phi_k_sw: -0.07133445274999653, phi_a_st: 0.022313337213273627, dphi_il: -0.23175412055479952, bias: 0.7079692163763943}
      stance_knee: {phi_k_st: -0.12211828615852957, dphi_k_st: 0.047326669534558934, bias: 0.11669365064699237}
      swing_knee: {phi_k_sw: 0.0861991725970777, dphi_k_sw: -0.015604847973581457, bias: -0.10797937297567659}
      stance_ankle: {phi_b: -0.03521431060196022, phi_k_st: -0.06643424830238515, phi_a_st: 0.17135282871781463, phi_a_sw: 0.12336013295163539, dphi_t_st: 0.034563345382372615, dphi_il: 0.06501519774962344, dphi_k_st: -0.16977507359241772, dphi_a_st: 0.012353583948982982, dphi_a_sw: 0.033565418696066454, bias: -0.4065401424144489}
      swing_ankle: {phi_a_sw: -0.10176565673914194, dphi_a_sw: 0.06092452926520712, bias: -0.04361803816515876}
      hip_adduction: {phi_a_st: 0.028270026965187763, dphi_a_st: 0.05991575087330579, phi_roll: -0.03136524657098949, phi_yaw: -0.07520977820526509, phi_add: 0.04904741453326062, dphi_roll: 0.2938634773203916, dphi_yaw: 0.08030656168953873, dphi_add: 0.056919553072730125, bias: 0.17263431660562428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9308798777990154, inter_leg: 1.1247787562021077, stance_knee: 1.0159701717667509, swing_knee: 1.0720350563757384, stance_ankle: 0.9664312804411916, swing_ankle: 0.9844091710031235, hip_adduction: 1.0077387149209638}
    pd_gains:
      upper_body: {kp: 36.819510327245276, kd: 1.098760813764183}
      inter_leg: {kp: 28.106030793717153, kd: 0.27693085670133666}
      stance_knee: {kp: 39.651600854841156, kd: 1.2677421926506665}
      swing_knee: {kp: 2.686583204813138, kd: 0.06701974114607398}
      stance_ankle: {kp: 34.44610717028331, kd: 0.4639874674879065}
      swing_ankle: {kp: 6.69944826129536, kd: 0.4404348158149568}
      hip_adduction: {kp: 15.593921073297004, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13099350418236097, phi_a_st: 0.05950704637384806, dphi_b: -0.141561683037658, dphi_k_st: 0.04714040931555824, dphi_k_sw: 0.08529472462551389, dphi_a_st: -0.09484588136326787, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.12466396483546496, phi_il: 0.065186018607878, phi_k_st: 0.023605293846186568, phi_k_sw: -0.05863784719967583, phi_a_st: 0.006222961109273496, dphi_il: -0.2566873158100354, bias: 0.7178229801268039}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.0004707034371927467, bias: 0.13622923582055158}
      swing_knee: {phi_k_sw: 0.1095164597226751, dphi_k_sw: -0.01579634278714801, bias: -0.08459529763660205}
      stance_ankle: {phi_b: -0.06372850287953573, phi_k_st: -0.062499136407083426, phi_a_st: 0.1639313842666054, phi_a_sw: 0.1391199691789149, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.16192023265686012, dphi_a_st: 0.002647044313013616, dphi_a_sw: 0.061453815958237866, bias: -0.4066319942126378}
      swing_ankle: {phi_a_sw: -0.10933872058913056, dphi_a_sw: 0.04012235743282861, bias: -0.026094237854796462}
      hip_adduction: {phi_a_st: 0.08161769693969166, dphi_a_st: 0.05581503829878756, phi_roll: -0.017723500181631425, phi_yaw: -0.06703183926500253, phi_add: 0.054077192366258665, dphi_roll: 0.284770974919606, dphi_yaw: 0.030959787499429077, dphi_add: 0.05320925838030053, bias: 0.18577038802417756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.931671121726976, inter_leg: 1.1147379879484254, stance_knee: 0.9822374418260345, swing_knee: 1.043162318925284, stance_ankle: 0.9657983023931498, swing_ankle: 0.9821030611900152, hip_adduction: 1.0062188992504137}
    pd_gains:
      upper_body: {kp: 36.814408275158506, kd: 1.0807816609026233}
      inter_leg: {kp: 28.107872420045325, kd: 0.28561166053852516}
      stance_knee: {kp: 39.645436294288984, kd: 1.2803115027229086}
      swing_knee: {kp: 2.6924552919524283, kd: 0.07398800288232536}
      stance_ankle: {kp: 34.4276153552767, kd: 0.4562016008102716}
      swing_ankle: {kp: 6.704139630719223, kd: 0.43319715589083885}
      hip_adduction: {kp: 15.598682468218147, kd: 1.0610384298406714}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1282928870965443, phi_a_st: 0.06846043422039087, dphi_b: -0.11625224818049087, dphi_k_st: 0.05258123602163319, dphi_k_sw: 0.07918681374626221, dphi_a_st: -0.10563173725531552, bias: -0.23710814318076492}
      inter_leg: {phi_t_st: 0.12893557637252406, phi_il: 0.05742932671591344, phi_k_st: 0.016048247726781293, phi_k_sw: -0.06973401401071826, phi_a_st: 0.010015692179339727, dphi_il: -0.23549940206501918, bias: 0.7110926438997672}
      stance_knee: {phi_k_st: -0.12535023151493385, dphi_k_st: 0.05877268358048394, bias: 0.14099913056984759}
      swing_knee: {phi_k_sw: 0.10882901576105034, dphi_k_sw: -0.0771732245455597, bias: -0.10074360952732359}
      stance_ankle: {phi_b: -0.03402953766090507, phi_k_st: -0.06286113623230652, phi_a_st: 0.15725660613173487, phi_a_sw: 0.13650025830149748, dphi_t_st: 0.04550409921604676, dphi_il: 0.06367329140246089, dphi_k_st: -0.16203617010104612, dphi_a_st: 0.016040027640905168, dphi_a_sw: 0.02388112890477564, bias: -0.4065690939010773}
      swing_ankle: {phi_a_sw: -0.09438661939357947, dphi_a_sw: 0.06593210616676279, bias: -0.031356493387642854}
      hip_adduction: {phi_a_st: 0.0372229062192818, dphi_a_st: 0.055700882885610495, phi_roll: -0.00041393783280706427, phi_yaw: -0.0923939219692516, phi_add: 0.08750401636458113, dphi_roll: 0.28947533268983966, dphi_yaw: 0.039658076509728316, dphi_add: 0.035198550783992935, bias: 0.17462672764266157}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9698564219850357, inter_leg: 1.1438252111843423, stance_knee: 0.9979313774623887, swing_knee: 1.035608398565915, stance_ankle: 1.022479420629615, swing_ankle: 0.9745460077084898, hip_adduction: 1.0124863358808174}
    pd_gains:
      upper_body: {kp: 36.817487210245815, kd: 1.0879665177773061}
      inter_leg: {kp: 28.082104386003166, kd: 0.24906752205635696}
      stance_knee: {kp: 39.60033394509614, kd: 1.2619148825982012}
      swing_knee: {kp: 2.6804475237236014, kd: 0.053934333408097106}
      stance_ankle: {kp: 34.44188690506403, kd: 0.43595346645957567}
      swing_ankle: {kp: 6.709009488307399, kd: 0.41246845754803807}
      hip_adduction: {kp: 15.557123295609305, kd: 1.1025826748756056}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10130779059412844, phi_a_st: 0.0765235708288825, dphi_b: -0.12798357041423936, dphi_k_st: 0.08152247639868156, dphi_k_sw: 0.08079122245330742, dphi_a_st: -0.07061592618185515, bias: -0.22493724619602343}
      inter_leg: {phi_t_st: 0.13172588552731174, phi_il: 0.052591119693139614, phi_k_st: 0.05355302336132223, phi_k_sw: -0.09589528948990098, phi_a_st: 0.01785252948919093, dphi_il: -0.23573252088219282, bias: 0.7112779038853475}
      stance_knee: {phi_k_st: -0.13310875914165624, dphi_k_st: 0.03322178483169419, bias: 0.11204734013897634}
      swing_knee: {phi_k_sw: 0.0882299780526614, dphi_k_sw: -0.005247857536733916, bias: -0.1194010028751798}
      stance_ankle: {phi_b: -0.017618278937658945, phi_k_st: -0.04437292951536841, phi_a_st: 0.17245708335796453, phi_a_sw: 0.11195537155040125, dphi_t_st: 0.032381926953898875, dphi_il: 0.06982148286103777, dphi_k_st: -0.14261217021117298, dphi_a_st: 0.02467538785640709, dphi_a_sw: 0.03316006765570068, bias: -0.3996413566750093}
      swing_ankle: {phi_a_sw: -0.0462963144937701, dphi_a_sw: 0.057697198677801306, bias: -0.013887545443274913}
      hip_adduction: {phi_a_st: 0.0685365517722688, dphi_a_st: 0.06650179519809139, phi_roll: -0.015110010411590637, phi_yaw: -0.13126299027601426, phi_add: 0.0622445346129475, dphi_roll: 0.27162980827615985, dphi_yaw: 0.04218131604351165, dphi_add: 0.039679231620648944, bias: 0.1803914530640987}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.935465630717132, inter_leg: 1.1279133501192098, stance_knee: 1.000145651225571, swing_knee: 1.0583229637332334, stance_ankle: 0.9966330380421479, swing_ankle: 1.0068307253238145, hip_adduction: 0.9978485380910075}
    pd_gains:
      upper_body: {kp: 36.85262920193859, kd: 1.0815799268307078}
      inter_leg: {kp: 28.085705779938163, kd: 0.25126862020693636}
      stance_knee: {kp: 39.63458839855535, kd: 1.2762685288076356}
      swing_knee: {kp: 2.6680410133358254, kd: 0.04896304055227153}
      stance_ankle: {kp: 34.44603075016063, kd: 0.4360060507665606}
      swing_ankle: {kp: 6.6765940320690005, kd: 0.4431106009955003}
      hip_adduction: {kp: 15.581755085383746, kd: 1.1004702533335229}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11433366913885083, phi_a_st: 0.0838457480872246, dphi_b: -0.1319866505380917, dphi_k_st: 0.06593664956546579, dphi_k_sw: 0.11862135338321653, dphi_a_st: -0.07391899728769366, bias: -0.24523462588647557}
      inter_leg: {phi_t_st: 0.1718992466494471, phi_il: 0.062466508165187895, phi_k_st: 0.014085923813722444, phi_k_sw: -0.06457777953785591, phi_a_st: 0.022662160752247067, dphi_il: -0.25797422838341566, bias: 0.7151711757436815}
      stance_knee: {phi_k_st: -0.12866879424648747, dphi_k_st: 0.07727498776504932, bias: 0.1352285039698225}
      swing_knee: {phi_k_sw: 0.08904020105271453, dphi_k_sw: -0.09792085781299589, bias: -0.06527858027669818}
      stance_ankle: {phi_b: -0.012593256747110452, phi_k_st: -0.0889377668344358, phi_a_st: 0.15475359713559964, phi_a_sw: 0.11515033597921662, dphi_t_st: 0.04794093268128751, dphi_il: 0.0591142778147219, dphi_k_st: -0.18918968576593345, dphi_a_st: -0.005554041278696938, dphi_a_sw: 0.06317876396941115, bias: -0.42376564554421386}
      swing_ankle: {phi_a_sw: -0.05096745877046175, dphi_a_sw: 0.05452316771395495, bias: -0.008630660972631413}
      hip_adduction: {phi_a_st: 0.06426298825041091, dphi_a_st: 0.09181964179082894, phi_roll: -0.02213992371448644, phi_yaw: -0.08526192810018227, phi_add: 0.07145580814572425, dphi_roll: 0.30228006119833223, dphi_yaw: 0.0511082648133167, dphi_add: 0.034427347434242375, bias: 0.16716314129019744}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9863310058279753, inter_leg: 1.1226312409475234, stance_knee: 1.0196928356493071, swing_knee: 1.0728408406336054, stance_ankle: 0.9912465173841934, swing_ankle: 0.9790148530970337, hip_adduction: 0.9961029623597876}
    pd_gains:
      upper_body: {kp: 36.81111634379992, kd: 1.0646338806237388}
      inter_leg: {kp: 28.040910108582203, kd: 0.27668368492853324}
      stance_knee: {kp: 39.65240171237392, kd: 1.2789598707042962}
      swing_knee: {kp: 2.68574559457256, kd: 0.06463926945518253}
      stance_ankle: {kp: 34.44427754805499, kd: 0.4645350215162406}
      swing_ankle: {kp: 6.697182011391122, kd: 0.46831352883523547}
      hip_adduction: {kp: 15.589863061494873, kd: 1.0543298798033005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1278160052916402, phi_a_st: 0.062212588085534676, dphi_b: -0.11751157863611601, dphi_k_st: 0.08400601096393506, dphi_k_sw: 0.08350100237837327, dphi_a_st: -0.07069540362565532, bias: -0.2206947738780289}
      inter_leg: {phi_t_st: 0.16075599816993386, phi_il: 0.063116126123814, phi_k_st: 0.02705387225506214, phi_k_sw: -0.060437811847440126, phi_a_st: -0.011086334066958446, dphi_il: -0.25464854149309885, bias: 0.7151152479116498}
      stance_knee: {phi_k_st: -0.14000030882644057, dphi_k_st: 0.04103819236978344, bias: 0.14431791269709363}
      swing_knee: {phi_k_sw: 0.09835136194036631, dphi_k_sw: -0.06561947766560974, bias: -0.11129230165509224}
      stance_ankle: {phi_b: -0.06388200394304314, phi_k_st: -0.062476596842557706, phi_a_st: 0.15270174510643325, phi_a_sw: 0.13610618399364668, dphi_t_st: 0.03654828439024965, dphi_il: 0.08527107823821287, dphi_k_st: -0.137103065861675, dphi_a_st: 0.004327385685995265, dphi_a_sw: 0.0468365281971396, bias: -0.42112118448382146}
      swing_ankle: {phi_a_sw: -0.10255572939415053, dphi_a_sw: 0.05802439092760263, bias: -0.0411881958466142}
      hip_adduction: {phi_a_st: 0.08159984423702354, dphi_a_st: 0.05978271761391858, phi_roll: -0.013189761202577695, phi_yaw: -0.0907205887150474, phi_add: 0.05127361374823728, dphi_roll: 0.28754353573231023, dphi_yaw: 0.04562537552374058, dphi_add: 0.047682986711393274, bias: 0.19235955548683417}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260439194987014, inter_leg: 1.15182912935748, stance_knee: 0.9717627070918312, swing_knee: 1.0447449620138212, stance_ankle: 0.9634812382155327, swing_ankle: 0.9860347895310927, hip_adduction: 1.0211350164994037}
    pd_gains:
      upper_body: {kp: 36.85374354756838, kd: 1.0866705982809282}
      inter_leg: {kp: 28.070011931569802, kd: 0.2650836877142587}
      stance_knee: {kp: 39.653235738451016, kd: 1.2652321442955363}
      swing_knee: {kp: 2.6892529901387903, kd: 0.06581762042363784}
      stance_ankle: {kp: 34.43264712622969, kd: 0.4788139316305169}
      swing_ankle: {kp: 6.682714328120576, kd: 0.4507746308135453}
      hip_adduction: {kp: 15.580309938554246, kd: 1.097306748725449}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10851273615488369, phi_a_st: 0.08032463460893807, dphi_b: -0.11081129722317852, dphi_k_st: 0.0814406561487738, dphi_k_sw: 0.10608698680710825, dphi_a_st: -0.07094715368942059, bias: -0.22075643356691294}
      inter_leg: {phi_t_st: 0.13961342465509075, phi_il: 0.07502408811848375, phi_k_st: 0.020338738214195344, phi_k_sw: -0.05760497392608813, phi_a_st: 0.0011395254753761757, dphi_il: -0.22244437612349025, bias: 0.7148406227422246}
      stance_knee: {phi_k_st: -0.12745563255430908, dphi_k_st: 0.057830131645288704, bias: 0.11988242424459428}
      swing_knee: {phi_k_sw: 0.08912006627118244, dphi_k_sw: -0.07403410248211888, bias: -0.07708472764505787}
      stance_ankle: {phi_b: -0.0322043004690734, phi_k_st: -0.05995426127918991, phi_a_st: 0.14889377773797244, phi_a_sw: 0.11988041995955837, dphi_t_st: 0.03583719085341014, dphi_il: 0.06812267277207515, dphi_k_st: -0.1674316866439923, dphi_a_st: 0.009364916249987709, dphi_a_sw: 0.05505691659863544, bias: -0.41079497380636254}
      swing_ankle: {phi_a_sw: -0.09066862528611835, dphi_a_sw: 0.0367806206627382, bias: -0.012895341515367281}
      hip_adduction: {phi_a_st: 0.029604732930557733, dphi_a_st: 0.12129298514704874, phi_roll: -0.035240016306901364, phi_yaw: -0.10099901644133966, phi_add: 0.10167633879846524, dphi_roll: 0.29868332203314085, dphi_yaw: 0.05812986697760215, dphi_add: 0.03195532545735428, bias: 0.15555182204463372}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.930540847239612, inter_leg: 1.1219975380871492, stance_knee: 1.0068713662082696, swing_knee: 1.0715644843007177, stance_ankle: 0.9863353101148405, swing_ankle: 0.972398868708994, hip_adduction: 1.0035349204267958}
    pd_gains:
      upper_body: {kp: 36.82183089715807, kd: 1.0745869334899787}
      inter_leg: {kp: 28.102720969616687, kd: 0.252233615572962}
      stance_knee: {kp: 39.64604914123597, kd: 1.279780601552928}
      swing_knee: {kp: 2.6902142723718234, kd: 0.09856294516556331}
      stance_ankle: {kp: 34.429763304420135, kd: 0.46198257077374955}
      swing_ankle: {kp: 6.69881858669997, kd: 0.45124131885551594}
      hip_adduction: {kp: 15.595667084584878, kd: 1.058543335373156}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1358316301389903, phi_a_st: 0.05492292807631182, dphi_b: -0.11729833722123059, dphi_k_st: 0.04753049660181109, dphi_k_sw: 0.09144431521924638, dphi_a_st: -0.09555313241501574, bias: -0.22533558782639343}
      inter_leg: {phi_t_st: 0.14667534785708924, phi_il: 0.0774591905651796, phi_k_st: 0.025400651100744836, phi_k_sw: -0.056443001729659506, phi_a_st: 0.005730510260281763, dphi_il: -0.2621305794141085, bias: 0.7185703348576513}
      stance_knee: {phi_k_st: -0.11816317223891121, dphi_k_st: 0.04097477519903571, bias: 0.13903779302251354}
      swing_knee: {phi_k_sw: 0.07489384055068084, dphi_k_sw: -0.06598773976494209, bias: -0.06712080441297884}
      stance_ankle: {phi_b: -0.06336942728450494, phi_k_st: -0.07727279094950365, phi_a_st: 0.1550952833538185, phi_a_sw: 0.14061560249413682, dphi_t_st: 0.045262825149452, dphi_il: 0.0811502428668016, dphi_k_st: -0.1853969722264413, dphi_a_st: 0.00886577196431378, dphi_a_sw: 0.0331090384214781, bias: -0.4125574970870475}
      swing_ankle: {phi_a_sw: -0.09850342535319187, dphi_a_sw: 0.06310104123817077, bias: -0.029009934917430143}
      hip_adduction: {phi_a_st: 0.06770780243319505, dphi_a_st: 0.05579175411740413, phi_roll: -0.01319501118946486, phi_yaw: -0.10035415450761812, phi_add: 0.050296117666830446, dphi_roll: 0.2823476029555347, dphi_yaw: 0.027271449632591642, dphi_add: 0.04872231103120745, bias: 0.1763369385920148}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.962444888013138, inter_leg: 1.164932065619114, stance_knee: 0.9865883523853999, swing_knee: 1.0714797511916794, stance_ankle: 0.9827177440170856, swing_ankle: 0.9737675626541251, hip_adduction: 1.0152649706570793}
    pd_gains:
      upper_body: {kp: 36.845869294443695, kd: 1.0850065340687605}
      inter_leg: {kp: 28.09006678861197, kd: 0.2811392511618505}
      stance_knee: {kp: 39.610124186786436, kd: 1.2675136799307936}
      swing_knee: {kp: 2.7052270621555494, kd: 0.04626912801953477}
      stance_ankle: {kp: 34.38923653269408, kd: 0.4224852105060029}
      swing_ankle: {kp: 6.6769076488139945, kd: 0.48987709433023513}
      hip_adduction: {kp: 15.566335683194726, kd: 1.0753103758361027}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1361200940950336, phi_a_st: 0.07546784688841583, dphi_b: -0.1559308776266567, dphi_k_st: 0.0752827128352256, dphi_k_sw: 0.10107541815134546, dphi_a_st: -0.06342479259998195, bias: -0.2498223776117501}
      inter_leg: {phi_t_st: 0.15815213376933782, phi_il: 0.0722135435835248, phi_k_st: 0.002627208123311832, phi_k_sw: -0.0641347500963916, phi_a_st: 0.02037778833588154, dphi_il: -0.2351184725322073, bias: 0.7108754937135878}
      stance_knee: {phi_k_st: -0.13651703407597698, dphi_k_st: 0.036674767672250086, bias: 0.11038180432349808}
      swing_knee: {phi_k_sw: 0.07500063981904279, dphi_k_sw: -0.04624513591091036, bias: -0.11884871479580775}
      stance_ankle: {phi_b: -0.02967800553650015, phi_k_st: -0.06860786290594638, phi_a_st: 0.15822610519235816, phi_a_sw: 0.14122045705173858, dphi_t_st: 0.044740822549259804, dphi_il: 0.06155880659750372, dphi_k_st: -0.14817856484078873, dphi_a_st: 0.01654551668210136, dphi_a_sw: 0.02586178177432233, bias: -0.41468548417458334}
      swing_ankle: {phi_a_sw: -0.07362759965748296, dphi_a_sw: 0.03458588444618272, bias: -0.04396250331125461}
      hip_adduction: {phi_a_st: 0.025785696317599784, dphi_a_st: 0.06070868169718851, phi_roll: -0.0169696118503454, phi_yaw: -0.09206009167494915, phi_add: 0.09638212025659139, dphi_roll: 0.2805527250867454, dphi_yaw: 0.0469576304941262, dphi_add: 0.06413921102468273, bias: 0.18347734244630537}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9294082621051502, inter_leg: 1.1297010826457903, stance_knee: 0.975095016773495, swing_knee: 1.0666907181562695, stance_ankle: 0.9573181160490319, swing_ankle: 0.9914960505573448, hip_adduction: 1.013697148040865}
    pd_gains:
      upper_body: {kp: 36.85054092547688, kd: 1.0305732472262406}
      inter_leg: {kp: 28.082611064527157, kd: 0.26777880211862826}
      stance_knee: {kp: 39.62283596745173, kd: 1.279324390919548}
      swing_knee: {kp: 2.705552529855418, kd: 0.053829881459107144}
      stance_ankle: {kp: 34.40575009317874, kd: 0.4582921882445581}
      swing_ankle: {kp: 6.684079744232558, kd: 0.4121328300551807}
      hip_adduction: {kp: 15.559359286068, kd: 1.0825918535467405}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1086212855945172, phi_a_st: 0.09473060422850153, dphi_b: -0.11762194750074868, dphi_k_st: 0.07688377642289149, dphi_k_sw: 0.08850613412148539, dphi_a_st: -0.06764583950212658, bias: -0.22702776576681427}
      inter_leg: {phi_t_st: 0.15700245112561148, phi_il: 0.06063313662014956, phi_k_st: 0.014371051149256523, phi_k_sw: -0.036225803946130015, phi_a_st: 0.023759816929918166, dphi_il: -0.23634611870075098, bias: 0.7232736557793167}
      stance_knee: {phi_k_st: -0.12754152715911865, dphi_k_st: 0.05872536290286773, bias: 0.13732585655804422}
      swing_knee: {phi_k_sw: 0.08122991984634217, dphi_k_sw: -0.012427886250116519, bias: -0.10896272398337367}
      stance_ankle: {phi_b: -0.02925180491032606, phi_k_st: -0.05722334909684032, phi_a_st: 0.14556462439701318, phi_a_sw: 0.12742074209614593, dphi_t_st: 0.05131275526913726, dphi_il: 0.06280074677516728, dphi_k_st: -0.17023848165742103, dphi_a_st: 0.02444702289665332, dphi_a_sw: 0.02128525753976339, bias: -0.4050409862780061}
      swing_ankle: {phi_a_sw: -0.055678493142235316, dphi_a_sw: 0.048202493585965914, bias: -0.034626426406171265}
      hip_adduction: {phi_a_st: 0.024794362492255615, dphi_a_st: 0.07005351163066834, phi_roll: -0.026175544583271617, phi_yaw: -0.07193799788018944, phi_add: 0.10341393966251099, dphi_roll: 0.30218387125552276, dphi_yaw: 0.06187444262829353, dphi_add: 0.0421256125671256, bias: 0.16143998765305093}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964046298221367, inter_leg: 1.145275920490011, stance_knee: 1.0009054880416164, swing_knee: 1.0560430524890059, stance_ankle: 0.9669610015626434, swing_ankle: 0.9893609899052477, hip_adduction: 1.0079899702441064}
    pd_gains:
      upper_body: {kp: 36.86099985866082, kd: 1.0489763465935624}
      inter_leg: {kp: 28.091050181867974, kd: 0.25471044394764486}
      stance_knee: {kp: 39.644153269901615, kd: 1.2716638483688647}
      swing_knee: {kp: 2.712148691119179, kd: 0.05546083421305743}
      stance_ankle: {kp: 34.444776206492556, kd: 0.4611463900581536}
      swing_ankle: {kp: 6.6812210095540845, kd: 0.44762629230440604}
      hip_adduction: {kp: 15.614144103859402, kd: 1.080165648304278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10851944624626898, phi_a_st: 0.08858032903989237, dphi_b: -0.14999429680513995, dphi_k_st: 0.06386875224105087, dphi_k_sw: 0.08538139006795639, dphi_a_st: -0.06745081103583968, bias: -0.2309443266168109}
      inter_leg: {phi_t_st: 0.1520267273737156, phi_il: 0.055205280207253696, phi_k_st: 0.03377556626167078, phi_k_sw: -0.04337286919629662, phi_a_st: 0.026370953025609815, dphi_il: -0.25005361844497237, bias: 0.71659386239718}
      stance_knee: {phi_k_st: -0.11986300815680555, dphi_k_st: 0.04209556336572573, bias: 0.13798736099737505}
      swing_knee: {phi_k_sw: 0.12508320181211235, dphi_k_sw: -0.010461521858735003, bias: -0.07709051951565248}
      stance_ankle: {phi_b: -0.040823256434218365, phi_k_st: -0.08085789680873154, phi_a_st: 0.15410772947304627, phi_a_sw: 0.13010131349127277, dphi_t_st: 0.03900395032934478, dphi_il: 0.06588339803256628, dphi_k_st: -0.1697464286253, dphi_a_st: 0.00161143290759082, dphi_a_sw: 0.02057676343356675, bias: -0.43055351190589564}
      swing_ankle: {phi_a_sw: -0.040394412054617884, dphi_a_sw: 0.07358196181844381, bias: -0.027478639013265325}
      hip_adduction: {phi_a_st: 0.06574146214830803, dphi_a_st: 0.037785907913326096, phi_roll: -0.03130624634040294, phi_yaw: -0.09121516412689065, phi_add: 0.08023216609272386, dphi_roll: 0.30748449484975504, dphi_yaw: 0.05896673329522206, dphi_add: 0.034976131353601114, bias: 0.18563411948697137}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9072514802366487, inter_leg: 1.1358569209910663, stance_knee: 0.9909775206392369, swing_knee: 1.0480538059145517, stance_ankle: 1.012429756430858, swing_ankle: 0.9714752037305185, hip_adduction: 0.9979382021329836}
    pd_gains:
      upper_body: {kp: 36.83905437513722, kd: 1.077997791518892}
      inter_leg: {kp: 28.06451331206036, kd: 0.269582393990379}
      stance_knee: {kp: 39.61063308651681, kd: 1.265314862123731}
      swing_knee: {kp: 2.681553613371279, kd: 0.07672288114725476}
      stance_ankle: {kp: 34.42743901858276, kd: 0.44643730323078806}
      swing_ankle: {kp: 6.6747335832092585, kd: 0.46149701066790527}
      hip_adduction: {kp: 15.571198546947107, kd: 1.1115658371205812}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12596997514246486, phi_a_st: 0.09586595532928277, dphi_b: -0.10095542176271075, dphi_k_st: 0.06134520713417771, dphi_k_sw: 0.11665466277743186, dphi_a_st: -0.06389242396792823, bias: -0.22389525148717007}
      inter_leg: {phi_t_st: 0.1626879098058588, phi_il: 0.05024975341442937, phi_k_st: 0.01653019839950478, phi_k_sw: -0.061094974522366806, phi_a_st: 0.010396155035491766, dphi_il: -0.24577987428686346, bias: 0.7091136598656791}
      stance_knee: {phi_k_st: -0.12517147278110866, dphi_k_st: 0.06477891075481713, bias: 0.1370090779245245}
      swing_knee: {phi_k_sw: 0.09680293463941259, dphi_k_sw: -0.07213703933935378, bias: -0.07460683346346592}
      stance_ankle: {phi_b: -0.019360810004788932, phi_k_st: -0.058131958063989825, phi_a_st: 0.16546233055518114, phi_a_sw: 0.15497831830695477, dphi_t_st: 0.04406984890418907, dphi_il: 0.06943199573173432, dphi_k_st: -0.16963669483964058, dphi_a_st: -0.005056884845951986, dphi_a_sw: 0.05945207474453436, bias: -0.4065963248453969}
      swing_ankle: {phi_a_sw: -0.054330658625039746, dphi_a_sw: 0.021622502918969163, bias: -0.012730456932398016}
      hip_adduction: {phi_a_st: 0.06458348315009506, dphi_a_st: 0.04014888009117893, phi_roll: -0.035917455705325965, phi_yaw: -0.07790175232443494, phi_add: 0.08240402528313559, dphi_roll: 0.28896579056036115, dphi_yaw: 0.0795682153311271, dphi_add: 0.03444084493351862, bias: 0.15898515072250305}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9590957682574682, inter_leg: 1.1466684964038376, stance_knee: 0.989576853580692, swing_knee: 1.0407060846825265, stance_ankle: 1.028118176226852, swing_ankle: 0.9781010294967585, hip_adduction: 1.0043751426547314}
    pd_gains:
      upper_body: {kp: 36.809709497919464, kd: 1.082249623754015}
      inter_leg: {kp: 28.08450910741664, kd: 0.24711618057714024}
      stance_knee: {kp: 39.595358770587886, kd: 1.269376599366393}
      swing_knee: {kp: 2.697549142908753, kd: 0.05593557428610717}
      stance_ankle: {kp: 34.44301799506541, kd: 0.42909362052919753}
      swing_ankle: {kp: 6.708929708571564, kd: 0.39913038097943027}
      hip_adduction: {kp: 15.562110429299688, kd: 1.096494382929976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.0919928831200828, phi_a_st: 0.0846281622982954, dphi_b: -0.1200569455263465, dphi_k_st: 0.08514023062890341, dphi_k_sw: 0.06560212241697616, dphi_a_st: -0.08221982468836884, bias: -0.22752238362160077}
      inter_leg: {phi_t_st: 0.12457131012658272, phi_il: 0.06317449270140775, phi_k_st: 0.05962231780766826, phi_k_sw: -0.08607418466194462, phi_a_st: 0.03336069857619632, dphi_il: -0.23207781986161183, bias: 0.7083832283982396}
      stance_knee: {phi_k_st: -0.13080841662113243, dphi_k_st: 0.03407629066486907, bias: 0.09465947317954813}
      swing_knee: {phi_k_sw: 0.08154744869084715, dphi_k_sw: 0.0038814832240097546, bias: -0.119300264258317}
      stance_ankle: {phi_b: -0.02107727457533962, phi_k_st: -0.04979244246298047, phi_a_st: 0.1740443447067648, phi_a_sw: 0.12722038881554495, dphi_t_st: 0.03815748300453895, dphi_il: 0.06642417022205499, dphi_k_st: -0.14532282740945393, dphi_a_st: 0.02315445234196223, dphi_a_sw: 0.037897549834674256, bias: -0.40865878957283125}
      swing_ankle: {phi_a_sw: -0.051767819031481685, dphi_a_sw: 0.05892631330454483, bias: -0.018285374220279635}
      hip_adduction: {phi_a_st: 0.07178062027022522, dphi_a_st: 0.06432132650659732, phi_roll: -0.01724124220522427, phi_yaw: -0.1369615545101796, phi_add: 0.04981801081736414, dphi_roll: 0.2740062224357682, dphi_yaw: 0.036588484384533056, dphi_add: 0.035171233634367305, bias: 0.17268630190624648}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9700201560834596, inter_leg: 1.1340193200968822, stance_knee: 0.9853836766107889, swing_knee: 1.0603385369625875, stance_ankle: 0.9963498409102631, swing_ankle: 0.9708964734315216, hip_adduction: 1.0118157409280912}
    pd_gains:
      upper_body: {kp: 36.86493470305059, kd: 1.0429644426820055}
      inter_leg: {kp: 28.041685757484974, kd: 0.283816956154933}
      stance_knee: {kp: 39.61048401641808, kd: 1.2488862319135046}
      swing_knee: {kp: 2.7146085399008584, kd: 0.03849659460772216}
      stance_ankle: {kp: 34.407393530029914, kd: 0.43015847963524634}
      swing_ankle: {kp: 6.673017982534471, kd: 0.4906592103451844}
      hip_adduction: {kp: 15.596621950135278, kd: 1.0934095232189889}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09702720055663752, phi_a_st: 0.104078159329166, dphi_b: -0.1491102384910295, dphi_k_st: 0.08202142141356232, dphi_k_sw: 0.09920502013243564, dphi_a_st: -0.06519870473957676, bias: -0.23847144795591615}
      inter_leg: {phi_t_st: 0.1597399695175161, phi_il: 0.08463496792021606, phi_k_st: -0.010586691127119163, phi_k_sw: -0.0561172530123137, phi_a_st: 0.0007834353059287494, dphi_il: -0.23714917945336492, bias: 0.7135669982158346}
      stance_knee: {phi_k_st: -0.12377631652025044, dphi_k_st: 0.03890103489175182, bias: 0.10901078255581931}
      swing_knee: {phi_k_sw: 0.0891363139610511, dphi_k_sw: -0.0307604328637676, bias: -0.08544995736114201}
      stance_ankle: {phi_b: -0.02480724472323667, phi_k_st: -0.05503192095384632, phi_a_st: 0.1774207197382255, phi_a_sw: 0.13472901637221765, dphi_t_st: 0.05534074448233615, dphi_il: 0.06910323345724775, dphi_k_st: -0.16207534486761271, dphi_a_st: 0.013355972558281215, dphi_a_sw: 0.04231254459941218, bias: -0.41350801727283604}
      swing_ankle: {phi_a_sw: -0.07637378227339886, dphi_a_sw: 0.05772674592357047, bias: -0.05061803894308754}
      hip_adduction: {phi_a_st: 0.012404255601347223, dphi_a_st: 0.06816763599628045, phi_roll: -0.00871804403973845, phi_yaw: -0.10857230724847003, phi_add: 0.03903489910200983, dphi_roll: 0.28733136819527794, dphi_yaw: 0.06414514488257818, dphi_add: 0.010535671116570272, bias: 0.18293793394926428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9731876262939244, inter_leg: 1.1432813824653019, stance_knee: 0.983893339156397, swing_knee: 1.0297279719029566, stance_ankle: 1.026820799587641, swing_ankle: 0.9941395438749934, hip_adduction: 1.0014885205415707}
    pd_gains:
      upper_body: {kp: 36.81705352012663, kd: 1.091854750010075}
      inter_leg: {kp: 28.088044776513808, kd: 0.24779166971720779}
      stance_knee: {kp: 39.595159119136795, kd: 1.257918231577332}
      swing_knee: {kp: 2.688678480667754, kd: 0.05042290382113515}
      stance_ankle: {kp: 34.44664208499223, kd: 0.4293299093952081}
      swing_ankle: {kp: 6.705882984048294, kd: 0.40016489440607056}
      hip_adduction: {kp: 15.558265098375772, kd: 1.094849726488992}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.09667110509379667, phi_a_st: 0.09014563749062325, dphi_b: -0.13979181368799432, dphi_k_st: 0.08298145757729869, dphi_k_sw: 0.0677831601052421, dphi_a_st: -0.07756445543753455, bias: -0.23227340772944172}
      inter_leg: {phi_t_st: 0.13801477925066274, phi_il: 0.06276695804613695, phi_k_st: 0.04576188648721687, phi_k_sw: -0.10032450552712464, phi_a_st: 0.020261622786805947, dphi_il: -0.228518703168349, bias: 0.7092612313282171}
      stance_knee: {phi_k_st: -0.1371776200646736, dphi_k_st: 0.028247027967127244, bias: 0.10562820612989832}
      swing_knee: {phi_k_sw: 0.08438360924625811, dphi_k_sw: 0.0046968281059816454, bias: -0.10666695516763754}
      stance_ankle: {phi_b: -0.02425971967366658, phi_k_st: -0.06274261693230027, phi_a_st: 0.17433977664669517, phi_a_sw: 0.1149307694084702, dphi_t_st: 0.028187432379231228, dphi_il: 0.0777375862744414, dphi_k_st: -0.14927513834341954, dphi_a_st: 0.018424809888322936, dphi_a_sw: 0.03928662322918819, bias: -0.3989640517760314}
      swing_ankle: {phi_a_sw: -0.04434442769972535, dphi_a_sw: 0.06276988711551239, bias: -0.01789431479143589}
      hip_adduction: {phi_a_st: 0.07251753438639377, dphi_a_st: 0.06847524486074562, phi_roll: -0.009933255889362495, phi_yaw: -0.12833399695172243, phi_add: 0.05402561728390977, dphi_roll: 0.2689995269206682, dphi_yaw: 0.03711163398791917, dphi_add: 0.035500074706428006, bias: 0.17774714392981536}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.949175103801078, inter_leg: 1.144835059758922, stance_knee: 0.9959006056750348, swing_knee: 1.0545483733987127, stance_ankle: 1.0200327201847, swing_ankle: 0.9859280639627239, hip_adduction: 1.0239118388233819}
    pd_gains:
      upper_body: {kp: 36.849160786497634, kd: 1.0519474827984128}
      inter_leg: {kp: 28.026485058448653, kd: 0.2418679438052422}
      stance_knee: {kp: 39.631533487610234, kd: 1.2729713570865575}
      swing_knee: {kp: 2.700181451376984, kd: 0.0859581961440753}
      stance_ankle: {kp: 34.44076064448125, kd: 0.47265236350028805}
      swing_ankle: {kp: 6.66219534401712, kd: 0.40871262589650426}
      hip_adduction: {kp: 15.607850283523566, kd: 1.099598519676819}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14920528137331576, phi_a_st: 0.08709130237566684, dphi_b: -0.16393247231804497, dphi_k_st: 0.05919690614968811, dphi_k_sw: 0.09370042764855864, dphi_a_st: -0.08869404304924337, bias: -0.23046479116215568}
      inter_leg: {phi_t_st: 0.15903284936509782, phi_il: 0.05364275355829112, phi_k_st: 0.03295140270425711, phi_k_sw: -0.06908242862373704, phi_a_st: 0.023269181428907618, dphi_il: -0.2512823838176032, bias: 0.7191973969994837}
      stance_knee: {phi_k_st: -0.11841571768272817, dphi_k_st: 0.04481906900957619, bias: 0.10058075237948191}
      swing_knee: {phi_k_sw: 0.07154611747092898, dphi_k_sw: -0.09279121889500579, bias: -0.11534257962430652}
      stance_ankle: {phi_b: -0.04724682360265832, phi_k_st: -0.09245445761336485, phi_a_st: 0.1614708319710245, phi_a_sw: 0.1252347104229593, dphi_t_st: 0.03666538292892983, dphi_il: 0.05666358196788211, dphi_k_st: -0.16927942939077942, dphi_a_st: 0.0054859646079103465, dphi_a_sw: 0.0353139582391325, bias: -0.42306602949421335}
      swing_ankle: {phi_a_sw: -0.10654603181362456, dphi_a_sw: 0.06285011284323638, bias: -0.014746264616758858}
      hip_adduction: {phi_a_st: 0.03056777590161049, dphi_a_st: 0.03903484980121325, phi_roll: 0.010516544304446264, phi_yaw: -0.07375992370963048, phi_add: 0.05164222366123003, dphi_roll: 0.30253451813016136, dphi_yaw: 0.05422764481856817, dphi_add: 0.04930253986725844, bias: 0.16109605211324138}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9611103496895307, inter_leg: 1.1625513962825822, stance_knee: 1.0090430784191498, swing_knee: 1.0498445466929958, stance_ankle: 0.9766161715521892, swing_ankle: 0.9736235708837206, hip_adduction: 1.01266491778144}
    pd_gains:
      upper_body: {kp: 36.84924803303591, kd: 1.0799912237918017}
      inter_leg: {kp: 28.091702104286103, kd: 0.28440393387932783}
      stance_knee: {kp: 39.653570143040064, kd: 1.2643084246315728}
      swing_knee: {kp: 2.694504934709103, kd: 0.08297232621258105}
      stance_ankle: {kp: 34.438003356420744, kd: 0.4267023244098137}
      swing_ankle: {kp: 6.7023331410609055, kd: 0.4063855660396463}
      hip_adduction: {kp: 15.565394688301087, kd: 1.069719937217923}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12850176268727428, phi_a_st: 0.08939053576119622, dphi_b: -0.15643861024728897, dphi_k_st: 0.07704397738982637, dphi_k_sw: 0.08875696617876001, dphi_a_st: -0.05505573336947537, bias: -0.23919603352355848}
      inter_leg: {phi_t_st: 0.1515893366264054, phi_il: 0.06964559746430331, phi_k_st: 0.02609243735518843, phi_k_sw: -0.06642449170873689, phi_a_st: 0.02614743771975511, dphi_il: -0.25288122309487443, bias: 0.7254075172640585}
      stance_knee: {phi_k_st: -0.14561070201825518, dphi_k_st: 0.030031491965141266, bias: 0.09690267644884686}
      swing_knee: {phi_k_sw: 0.08191118399357458, dphi_k_sw: -0.055264780105678694, bias: -0.12432910919762229}
      stance_ankle: {phi_b: -0.027174223465242765, phi_k_st: -0.061878009573335425, phi_a_st: 0.1760846895185862, phi_a_sw: 0.14221058332302294, dphi_t_st: 0.04608649875653499, dphi_il: 0.06130194074074276, dphi_k_st: -0.14451071631767337, dphi_a_st: -0.005679634246691398, dphi_a_sw: 0.03415209083831546, bias: -0.4198191736937799}
      swing_ankle: {phi_a_sw: -0.04838478915804791, dphi_a_sw: 0.03908900206565589, bias: -0.01808194912213399}
      hip_adduction: {phi_a_st: 0.0713995224093873, dphi_a_st: 0.02097985044493445, phi_roll: -0.026436906704649668, phi_yaw: -0.09588596879454628, phi_add: 0.09970470221923272, dphi_roll: 0.24169235399511274, dphi_yaw: 0.058337559724971726, dphi_add: 0.06211720034027727, bias: 0.18073432218780666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9086751571193047, inter_leg: 1.1370661409326466, stance_knee: 0.9771944704161003, swing_knee: 1.046525862077702, stance_ankle: 1.0013517033805595, swing_ankle: 0.9835484452988448, hip_adduction: 0.9973573733269306}
    pd_gains:
      upper_body: {kp: 36.836343766864445, kd: 1.0826063678389442}
      inter_leg: {kp: 28.07379223692572, kd: 0.26747054778753065}
      stance_knee: {kp: 39.6298931048039, kd: 1.27795813604868}
      swing_knee: {kp: 2.6924538075908075, kd: 0.05546083421305743}
      stance_ankle: {kp: 34.40442053522764, kd: 0.42490277053940756}
      swing_ankle: {kp: 6.6721980583053995, kd: 0.4212123207511188}
      hip_adduction: {kp: 15.559548072697805, kd: 1.080165648304278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10851944624626898, phi_a_st: 0.10060320090035714, dphi_b: -0.1307726836933654, dphi_k_st: 0.07762223315754099, dphi_k_sw: 0.08538139006795639, dphi_a_st: -0.07074145021772943, bias: -0.24079155521580334}
      inter_leg: {phi_t_st: 0.13594481206670805, phi_il: 0.07973561517161827, phi_k_st: 0.010412934099005873, phi_k_sw: -0.04337286919629662, phi_a_st: 0.026370953025609815, dphi_il: -0.23370909947318896, bias: 0.71659386239718}
      stance_knee: {phi_k_st: -0.13329438532180252, dphi_k_st: 0.03001494822251214, bias: 0.13798736099737505}
      swing_knee: {phi_k_sw: 0.08111644655368927, dphi_k_sw: -0.08418022697860034, bias: -0.09197387506993025}
      stance_ankle: {phi_b: -0.03551920130492561, phi_k_st: -0.06693755124963884, phi_a_st: 0.16258074720521423, phi_a_sw: 0.13206041989292294, dphi_t_st: 0.03900395032934478, dphi_il: 0.06588339803256628, dphi_k_st: -0.1791637290160291, dphi_a_st: 0.018117029073579597, dphi_a_sw: 0.02057676343356675, bias: -0.43055351190589564}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.07358196181844381, bias: -0.01721520680027079}
      hip_adduction: {phi_a_st: 0.02097763608548775, dphi_a_st: 0.050040285892680086, phi_roll: -0.03130624634040294, phi_yaw: -0.09497499455202724, phi_add: 0.09362836578680953, dphi_roll: 0.26055787987141893, dphi_yaw: 0.06212971387151123, dphi_add: 0.03441638099949734, bias: 0.1667607328525863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964046298221367, inter_leg: 1.1307649029164681, stance_knee: 1.0009054880416164, swing_knee: 1.049291851705572, stance_ankle: 1.0013517033805595, swing_ankle: 0.9893609899052477, hip_adduction: 1.023196313953335}
    pd_gains:
      upper_body: {kp: 36.86434985202497, kd: 1.0271184349033937}
      inter_leg: {kp: 28.090982635100715, kd: 0.26747054778753065}
      stance_knee: {kp: 39.61444627948776, kd: 1.2865585156736201}
      swing_knee: {kp: 2.712148691119179, kd: 0.08513260860314843}
      stance_ankle: {kp: 34.40308527523653, kd: 0.4522187327644444}
      swing_ankle: {kp: 6.6812210095540845, kd: 0.4212123207511188}
      hip_adduction: {kp: 15.574581601067063, kd: 1.080165648304278}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14535077530240387, phi_a_st: 0.08858032903989237, dphi_b: -0.1307726836933654, dphi_k_st: 0.07762223315754099, dphi_k_sw: 0.0984656401760905, dphi_a_st: -0.08608670222337061, bias: -0.24079155521580334}
      inter_leg: {phi_t_st: 0.14323720316260488, phi_il: 0.05893104539803001, phi_k_st: 0.020932535359399342, phi_k_sw: -0.04337286919629662, phi_a_st: 0.002232456461686556, dphi_il: -0.2739618303834552, bias: 0.7116886763490539}
      stance_knee: {phi_k_st: -0.13329438532180252, dphi_k_st: 0.0494775825971956, bias: 0.13798736099737505}
      swing_knee: {phi_k_sw: 0.07570738280739245, dphi_k_sw: -0.006160770861632137, bias: -0.0693782651734227}
      stance_ankle: {phi_b: -0.035871421745932275, phi_k_st: -0.06700419122191882, phi_a_st: 0.16242049629289762, phi_a_sw: 0.13206041989292294, dphi_t_st: 0.029796542377258862, dphi_il: 0.06588339803256628, dphi_k_st: -0.1791637290160291, dphi_a_st: 0.00161143290759082, dphi_a_sw: 0.03960118466413542, bias: -0.42162380691024637}
      swing_ankle: {phi_a_sw: -0.04734187544861378, dphi_a_sw: 0.07358196181844381, bias: -0.02826543855381445}
      hip_adduction: {phi_a_st: 0.02097763608548775, dphi_a_st: 0.06798697247612365, phi_roll: -0.00821675025182428, phi_yaw: -0.10484652881814029, phi_add: 0.08023216609272386, dphi_roll: 0.26055787987141893, dphi_yaw: 0.0629360110020731, dphi_add: 0.06646138032619046, bias: 0.1667607328525863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8943523976411601, inter_leg: 1.1324721036165069, stance_knee: 0.9786026424703711, swing_knee: 1.0563863052894804, stance_ankle: 0.9897677966751601, swing_ankle: 0.980445470729547, hip_adduction: 1.0314423987756083}
    pd_gains:
      upper_body: {kp: 36.84445324871498, kd: 1.0892245595402616}
      inter_leg: {kp: 28.027370863077657, kd: 0.24351617992041008}
      stance_knee: {kp: 39.635161530537715, kd: 1.2692934864976075}
      swing_knee: {kp: 2.6833960849827707, kd: 0.07863830127491028}
      stance_ankle: {kp: 34.43458594578835, kd: 0.46143699280298994}
      swing_ankle: {kp: 6.678234398512504, kd: 0.4610427671138949}
      hip_adduction: {kp: 15.57501806554195, kd: 1.0939501870569435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13119861178621378, phi_a_st: 0.06697373107376467, dphi_b: -0.11964226845528982, dphi_k_st: 0.06263662005888622, dphi_k_sw: 0.1125091096609561, dphi_a_st: -0.12865264152711847, bias: -0.23567675592057974}
      inter_leg: {phi_t_st: 0.1819325110603233, phi_il: 0.05101741440423324, phi_k_st: 0.020886727459851394, phi_k_sw: -0.04630433435047439, phi_a_st: 0.015509838272630114, dphi_il: -0.24178193351044125, bias: 0.711822823109816}
      stance_knee: {phi_k_st: -0.11307015703157453, dphi_k_st: 0.06223314543225943, bias: 0.09858486732730311}
      swing_knee: {phi_k_sw: 0.07434257769763983, dphi_k_sw: -0.08335576809572544, bias: -0.08488418518615547}
      stance_ankle: {phi_b: 0.004802839512029936, phi_k_st: -0.0660354922930087, phi_a_st: 0.1550908811085313, phi_a_sw: 0.14053427675491997, dphi_t_st: 0.051719410859039604, dphi_il: 0.0763999825628697, dphi_k_st: -0.14414140483786794, dphi_a_st: 0.008742340230391003, dphi_a_sw: 0.05706409904241308, bias: -0.3951416031324542}
      swing_ankle: {phi_a_sw: -0.09097562171845086, dphi_a_sw: 0.016649429540868774, bias: -0.04407603747380055}
      hip_adduction: {phi_a_st: 0.07306715340978326, dphi_a_st: 0.05446733892633566, phi_roll: -0.030092105802580486, phi_yaw: -0.0921974759452089, phi_add: 0.10260610242790917, dphi_roll: 0.2925134923280337, dphi_yaw: 0.045725625835772395, dphi_add: 0.07286239462020293, bias: 0.15670148080208504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9662696694757159, inter_leg: 1.128647115893449, stance_knee: 1.0135830861560429, swing_knee: 1.0682991027643256, stance_ankle: 0.9934579377690425, swing_ankle: 0.9753394296161162, hip_adduction: 1.0029752322764984}
    pd_gains:
      upper_body: {kp: 36.865629879815344, kd: 1.0786663455724133}
      inter_leg: {kp: 28.04228805244123, kd: 0.28310577454694713}
      stance_knee: {kp: 39.658486572844595, kd: 1.2467648047808326}
      swing_knee: {kp: 2.706630786787563, kd: 0.05414263397029969}
      stance_ankle: {kp: 34.388730090623355, kd: 0.46345357193501074}
      swing_ankle: {kp: 6.659064491741216, kd: 0.4514049058466569}
      hip_adduction: {kp: 15.592821695717234, kd: 1.0820760496627462}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1306574503288662, phi_a_st: 0.10345769922474134, dphi_b: -0.1208608860874549, dphi_k_st: 0.04414388996766276, dphi_k_sw: 0.08107779449183687, dphi_a_st: -0.10182535282397444, bias: -0.23751274475075093}
      inter_leg: {phi_t_st: 0.18793520641563896, phi_il: 0.07367949937409808, phi_k_st: 0.003744124065589672, phi_k_sw: -0.05486148275587771, phi_a_st: 0.009326657069671777, dphi_il: -0.2392423523840756, bias: 0.7236126694322716}
      stance_knee: {phi_k_st: -0.13191773738778645, dphi_k_st: 0.043172738181830726, bias: 0.1436536690475705}
      swing_knee: {phi_k_sw: 0.10552501650987547, dphi_k_sw: -0.060660947999062784, bias: -0.08646034737508508}
      stance_ankle: {phi_b: -0.04235066181053338, phi_k_st: -0.06331890666692297, phi_a_st: 0.17886085022138157, phi_a_sw: 0.13465571877540009, dphi_t_st: 0.03634774697946863, dphi_il: 0.056877301559987915, dphi_k_st: -0.1679544524031061, dphi_a_st: 0.007193778346549972, dphi_a_sw: 0.0208734283057801, bias: -0.4040716954926075}
      swing_ankle: {phi_a_sw: -0.08413353049291179, dphi_a_sw: 0.057577603096782545, bias: -0.01958775624886982}
      hip_adduction: {phi_a_st: 0.08207335236969424, dphi_a_st: 0.07057651554572493, phi_roll: -0.01541710751696481, phi_yaw: -0.06588019631552884, phi_add: 0.042479350343130017, dphi_roll: 0.2736226432527482, dphi_yaw: 0.07887325961149629, dphi_add: 0.05962215476951237, bias: 0.16803180480060223}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9597716480705839, inter_leg: 1.1335687282593867, stance_knee: 1.0184612245875684, swing_knee: 1.0508827242015213, stance_ankle: 0.9727892415013728, swing_ankle: 0.9737273934631557, hip_adduction: 1.0691399309023017}
    pd_gains:
      upper_body: {kp: 36.84912683465849, kd: 1.0844390283944725}
      inter_leg: {kp: 28.082988083397062, kd: 0.2684792684332724}
      stance_knee: {kp: 39.64694963799133, kd: 1.2690204012311304}
      swing_knee: {kp: 2.692417585994133, kd: 0.0987899826924808}
      stance_ankle: {kp: 34.39380350898616, kd: 0.42375354684788713}
      swing_ankle: {kp: 6.703190068728764, kd: 0.42782316579658275}
      hip_adduction: {kp: 15.565149182889806, kd: 1.065875497546263}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15160984087012805, phi_a_st: 0.0995369075744291, dphi_b: -0.14027231624212855, dphi_k_st: 0.09860545113177901, dphi_k_sw: 0.1033292968914048, dphi_a_st: -0.12794862223404804, bias: -0.22022679636309575}
      inter_leg: {phi_t_st: 0.14990357998335158, phi_il: 0.05805964969377035, phi_k_st: 0.011661342563503492, phi_k_sw: -0.06155359424447685, phi_a_st: 0.022858254570279735, dphi_il: -0.25518732445983194, bias: 0.7328337348607206}
      stance_knee: {phi_k_st: -0.12582864524366452, dphi_k_st: 0.0325151112248994, bias: 0.09010776219165861}
      swing_knee: {phi_k_sw: 0.07743985095534218, dphi_k_sw: -0.04637357175205522, bias: -0.11311368122750295}
      stance_ankle: {phi_b: -0.03922209198241744, phi_k_st: -0.05439322699079698, phi_a_st: 0.20534456917668573, phi_a_sw: 0.1328307081709243, dphi_t_st: 0.03736004293752899, dphi_il: 0.05834827463987276, dphi_k_st: -0.15698542329791002, dphi_a_st: -0.022741048340782083, dphi_a_sw: 0.0420938265118664, bias: -0.4099720181050071}
      swing_ankle: {phi_a_sw: -0.0460982306347397, dphi_a_sw: 0.03820361554672013, bias: -0.012933725168101002}
      hip_adduction: {phi_a_st: 0.031001811019845324, dphi_a_st: 0.0488681755361711, phi_roll: -0.01823717232247396, phi_yaw: -0.10048555552501653, phi_add: 0.10915973018422512, dphi_roll: 0.2594857599464769, dphi_yaw: 0.08726735364497343, dphi_add: 0.06517484151528191, bias: 0.17957114272437888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9174757999507221, inter_leg: 1.1146437502343838, stance_knee: 0.9787479793996866, swing_knee: 1.046637913694169, stance_ankle: 0.969991664805056, swing_ankle: 0.9741073771184714, hip_adduction: 1.0100281228532786}
    pd_gains:
      upper_body: {kp: 36.81902974258076, kd: 1.07654245191495}
      inter_leg: {kp: 28.09893133322399, kd: 0.29606771553078604}
      stance_knee: {kp: 39.64346028505097, kd: 1.273282272301458}
      swing_knee: {kp: 2.689037947485064, kd: 0.07152502705657443}
      stance_ankle: {kp: 34.42629212376059, kd: 0.47254572320540056}
      swing_ankle: {kp: 6.709834283087921, kd: 0.4319258710063785}
      hip_adduction: {kp: 15.598713419988131, kd: 1.0639884216713442}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12224043045546562, phi_a_st: 0.07144451393606523, dphi_b: -0.11797993373130766, dphi_k_st: 0.04728009382441396, dphi_k_sw: 0.06905412126223442, dphi_a_st: -0.09508150786703912, bias: -0.23619229550690193}
      inter_leg: {phi_t_st: 0.13964363110842795, phi_il: 0.06782169529815411, phi_k_st: 0.022318744384826353, phi_k_sw: -0.06266602071605853, phi_a_st: 0.003332452827162464, dphi_il: -0.23861368882043962, bias: 0.7178258028206665}
      stance_knee: {phi_k_st: -0.11918591719678133, dphi_k_st: 0.06370482097081195, bias: 0.13418974915782964}
      swing_knee: {phi_k_sw: 0.09249032262093246, dphi_k_sw: -0.0774339840636069, bias: -0.09487461697491194}
      stance_ankle: {phi_b: -0.03019090902481762, phi_k_st: -0.06436388055903314, phi_a_st: 0.15135711654286688, phi_a_sw: 0.13261898900412203, dphi_t_st: 0.04074665690993516, dphi_il: 0.06959543613793949, dphi_k_st: -0.1626470787942417, dphi_a_st: 0.011562857758348491, dphi_a_sw: 0.0183925661068392, bias: -0.406879896343297}
      swing_ankle: {phi_a_sw: -0.0875041724133926, dphi_a_sw: 0.062012250965013935, bias: -0.021199948560317955}
      hip_adduction: {phi_a_st: 0.031706668441204684, dphi_a_st: 0.05482772532301927, phi_roll: -0.013953422377827259, phi_yaw: -0.08922133592306074, phi_add: 0.08646917589016567, dphi_roll: 0.3007055371313876, dphi_yaw: 0.03817923007561746, dphi_add: 0.034280972383369405, bias: 0.18243636348186798}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.971054114608082, inter_leg: 1.138537930708705, stance_knee: 0.975517518215488, swing_knee: 1.0449252186796236, stance_ankle: 1.0054612817512127, swing_ankle: 0.9766338891006336, hip_adduction: 1.0099984686758905}
    pd_gains:
      upper_body: {kp: 36.81787523896275, kd: 1.0788582252198904}
      inter_leg: {kp: 28.085087633553037, kd: 0.28489290014531254}
      stance_knee: {kp: 39.64455716799205, kd: 1.285542437422746}
      swing_knee: {kp: 2.6844426255076743, kd: 0.08613171464918223}
      stance_ankle: {kp: 34.43821996734372, kd: 0.46745851548771045}
      swing_ankle: {kp: 6.673800067981868, kd: 0.4466348881397966}
      hip_adduction: {kp: 15.585735778653953, kd: 1.0565499364895325}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12389573867259485, phi_a_st: 0.06583982650315728, dphi_b: -0.13140045258995328, dphi_k_st: 0.04330722462349265, dphi_k_sw: 0.07324501930820349, dphi_a_st: -0.10168553571786672, bias: -0.23852881601795162}
      inter_leg: {phi_t_st: 0.17839821635290276, phi_il: 0.05400635523305224, phi_k_st: 0.01377393966299495, phi_k_sw: -0.05821517281906499, phi_a_st: 0.0003519090349942411, dphi_il: -0.22032880973690694, bias: 0.7315873198182163}
      stance_knee: {phi_k_st: -0.11590560545194478, dphi_k_st: 0.06928905374608674, bias: 0.1331174181636326}
      swing_knee: {phi_k_sw: 0.09978122285824037, dphi_k_sw: -0.034345611636199584, bias: -0.09757875184867491}
      stance_ankle: {phi_b: -0.02613671290401708, phi_k_st: -0.07308748847115837, phi_a_st: 0.1602566596608619, phi_a_sw: 0.12910302191077908, dphi_t_st: 0.043905303419486626, dphi_il: 0.06559726369828275, dphi_k_st: -0.15588784380830426, dphi_a_st: 0.011419741330482878, dphi_a_sw: 0.02760859765725328, bias: -0.40801942605138}
      swing_ankle: {phi_a_sw: -0.0849445264063735, dphi_a_sw: 0.028581338043656836, bias: -0.022372376252370516}
      hip_adduction: {phi_a_st: 0.05906943587482011, dphi_a_st: 0.1273511180192936, phi_roll: -0.0336846755850431, phi_yaw: -0.08866311179278065, phi_add: 0.04425547945243278, dphi_roll: 0.3127201131932986, dphi_yaw: 0.07856091204728756, dphi_add: 0.029173179336415656, bias: 0.16604933703419966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9885365817669982, inter_leg: 1.1242740395207713, stance_knee: 0.9983139373092733, swing_knee: 1.0593963098383836, stance_ankle: 1.0152492375818745, swing_ankle: 0.9825901690813521, hip_adduction: 1.0114473549344751}
    pd_gains:
      upper_body: {kp: 36.84108833993373, kd: 1.0800481888823517}
      inter_leg: {kp: 28.083885013904556, kd: 0.2482248606817722}
      stance_knee: {kp: 39.63185430668699, kd: 1.2735852712049844}
      swing_knee: {kp: 2.7036688295658826, kd: 0.07171370102078989}
      stance_ankle: {kp: 34.442445521567116, kd: 0.45391752697636817}
      swing_ankle: {kp: 6.68941900354631, kd: 0.4648538017160267}
      hip_adduction: {kp: 15.579620218206497, kd: 1.069581615940153}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1500269276933408, phi_a_st: 0.08535752017036707, dphi_b: -0.1276247075294784, dphi_k_st: 0.08954768778863029, dphi_k_sw: 0.09311968234731108, dphi_a_st: -0.08330276557049639, bias: -0.22051436583004}
      inter_leg: {phi_t_st: 0.14736706849346298, phi_il: 0.056194758396269924, phi_k_st: 0.00986392741678134, phi_k_sw: -0.06332933191257294, phi_a_st: 0.004142881772240882, dphi_il: -0.2494129500188655, bias: 0.7149510622346156}
      stance_knee: {phi_k_st: -0.13013480154281495, dphi_k_st: 0.03008613040095573, bias: 0.11039248565016892}
      swing_knee: {phi_k_sw: 0.06759080742955989, dphi_k_sw: -0.01694575913870215, bias: -0.10732133566352899}
      stance_ankle: {phi_b: -0.03293804683112027, phi_k_st: -0.05828675759537891, phi_a_st: 0.1514259097846052, phi_a_sw: 0.1253496974800658, dphi_t_st: 0.05196063273996542, dphi_il: 0.06299667592065908, dphi_k_st: -0.15006293246627403, dphi_a_st: 0.0007548863397359316, dphi_a_sw: 0.02171514577380557, bias: -0.39963102115830956}
      swing_ankle: {phi_a_sw: -0.03337155490175241, dphi_a_sw: 0.06421326801566528, bias: -0.04649842315924872}
      hip_adduction: {phi_a_st: 0.06949092673949689, dphi_a_st: 0.06057154759250025, phi_roll: -0.002454757133006612, phi_yaw: -0.09861427825462055, phi_add: 0.0982671928036277, dphi_roll: 0.293786288420105, dphi_yaw: 0.0628992510544695, dphi_add: 0.05713697255183719, bias: 0.1834517739400855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612993861628193, inter_leg: 1.1342110680780881, stance_knee: 0.9923733555773437, swing_knee: 1.0485762270656687, stance_ankle: 0.98448707369098, swing_ankle: 0.9676669543019623, hip_adduction: 1.0282052478091437}
    pd_gains:
      upper_body: {kp: 36.819510327245276, kd: 1.0298361578314916}
      inter_leg: {kp: 28.106030793717153, kd: 0.2663805511917527}
      stance_knee: {kp: 39.6298931048039, kd: 1.279454777651795}
      swing_knee: {kp: 2.6866053833642747, kd: 0.04605654246361566}
      stance_ankle: {kp: 34.428446345012894, kd: 0.4474176725680957}
      swing_ankle: {kp: 6.6721980583053995, kd: 0.4404348158149568}
      hip_adduction: {kp: 15.559548072697805, kd: 1.0567445744743742}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13099350418236097, phi_a_st: 0.10060320090035714, dphi_b: -0.1132091503853836, dphi_k_st: 0.04714040931555824, dphi_k_sw: 0.08529472462551389, dphi_a_st: -0.09484588136326787, bias: -0.22361038029740118}
      inter_leg: {phi_t_st: 0.17361035853881748, phi_il: 0.07973561517161827, phi_k_st: 0.022035573197837353, phi_k_sw: -0.05787338482745173, phi_a_st: 0.01259893618060324, dphi_il: -0.2566873158100354, bias: 0.7089566729358859}
      stance_knee: {phi_k_st: -0.13290315778803172, dphi_k_st: 0.04045770913322408, bias: 0.13622923582055158}
      swing_knee: {phi_k_sw: 0.1095164597226751, dphi_k_sw: -0.02502444702177332, bias: -0.09606070510017}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.06598083257258489, phi_a_st: 0.16258074720521423, phi_a_sw: 0.1391199691789149, dphi_t_st: 0.04044702538201716, dphi_il: 0.06070558962200424, dphi_k_st: -0.17885511301450435, dphi_a_st: 0.002647044313013616, dphi_a_sw: 0.05362260868098058, bias: -0.4074245565955797}
      swing_ankle: {phi_a_sw: -0.07072999529218334, dphi_a_sw: 0.05946103930528925, bias: -0.01180238190390665}
      hip_adduction: {phi_a_st: 0.022965306972292748, dphi_a_st: 0.050040285892680086, phi_roll: -0.03234664516099214, phi_yaw: -0.09229330209159427, phi_add: 0.054077192366258665, dphi_roll: 0.284770974919606, dphi_yaw: 0.06602522030622958, dphi_add: 0.05320925838030053, bias: 0.1789087154698317}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9618490536356233, inter_leg: 1.1369969735021603, stance_knee: 0.988446420889536, swing_knee: 1.026295118209407, stance_ankle: 0.9685102148357687, swing_ankle: 0.9823679068854118, hip_adduction: 0.9996074277431484}
    pd_gains:
      upper_body: {kp: 36.81804066681644, kd: 1.0795515916671128}
      inter_leg: {kp: 28.089213310476385, kd: 0.24785959934657525}
      stance_knee: {kp: 39.5921192610045, kd: 1.2613356548920307}
      swing_knee: {kp: 2.699781270670795, kd: 0.07479475541379085}
      stance_ankle: {kp: 34.43920374857871, kd: 0.4342694824235253}
      swing_ankle: {kp: 6.710034978746905, kd: 0.4061991199917826}
      hip_adduction: {kp: 15.586262862537005, kd: 1.0949449094338868}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11190465008212627, phi_a_st: 0.07481937218140526, dphi_b: -0.14174550948103037, dphi_k_st: 0.08350898903524387, dphi_k_sw: 0.07223191355628922, dphi_a_st: -0.07935916776989194, bias: -0.20912217185308035}
      inter_leg: {phi_t_st: 0.1241425893399845, phi_il: 0.06046051192586537, phi_k_st: 0.016389646975201937, phi_k_sw: -0.0662020506004094, phi_a_st: 0.016140504359145977, dphi_il: -0.28193285194525153, bias: 0.7122716250957819}
      stance_knee: {phi_k_st: -0.12011544353693193, dphi_k_st: 0.004017660197875933, bias: 0.12613148442801506}
      swing_knee: {phi_k_sw: 0.08324434846718276, dphi_k_sw: -0.010686423303304469, bias: -0.08635388084330595}
      stance_ankle: {phi_b: -0.02869631919208694, phi_k_st: -0.04920402346716708, phi_a_st: 0.162878660331001, phi_a_sw: 0.12316508606367824, dphi_t_st: 0.03528582546734296, dphi_il: 0.06097480652762621, dphi_k_st: -0.1351554352725996, dphi_a_st: 0.004589397859542414, dphi_a_sw: 0.06113924807876962, bias: -0.4052665437454152}
      swing_ankle: {phi_a_sw: -0.11449149848331726, dphi_a_sw: 0.03312675877137755, bias: -0.030294147507542994}
      hip_adduction: {phi_a_st: 0.07303035819596528, dphi_a_st: 0.12685901687020867, phi_roll: -0.029563610998179765, phi_yaw: -0.13479023896024978, phi_add: 0.08617372707555358, dphi_roll: 0.2920617472550755, dphi_yaw: 0.04030139371890553, dphi_add: 0.04045360443617589, bias: 0.1748630530866028}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9546782710678458, inter_leg: 1.1342110680780881, stance_knee: 0.9923733555773437, swing_knee: 1.0485762270656687, stance_ankle: 0.993230593950281, swing_ankle: 0.9676669543019623, hip_adduction: 1.0282052478091437}
    pd_gains:
      upper_body: {kp: 36.836343766864445, kd: 1.0298361578314916}
      inter_leg: {kp: 28.072240673741618, kd: 0.2663805511917527}
      stance_knee: {kp: 39.6298931048039, kd: 1.2372505003418703}
      swing_knee: {kp: 2.6866053833642747, kd: 0.0786661134994021}
      stance_ankle: {kp: 34.420691944603306, kd: 0.4474176725680957}
      swing_ankle: {kp: 6.6721980583053995, kd: 0.4253454531426141}
      hip_adduction: {kp: 15.559548072697805, kd: 1.0897242136954854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135908040494194, phi_a_st: 0.10060320090035714, dphi_b: -0.1132091503853836, dphi_k_st: 0.07850906626737784, dphi_k_sw: 0.10379457047737693, dphi_a_st: -0.0640696573505545, bias: -0.2398550352160251}
      inter_leg: {phi_t_st: 0.17361035853881748, phi_il: 0.07973561517161827, phi_k_st: -0.0014948124766444477, phi_k_sw: -0.05787338482745173, phi_a_st: 0.01259893618060324, dphi_il: -0.24686329790098951, bias: 0.7249676850819888}
      stance_knee: {phi_k_st: -0.13290315778803172, dphi_k_st: 0.033943292394938124, bias: 0.1101896623620465}
      swing_knee: {phi_k_sw: 0.07277156373179842, dphi_k_sw: -0.02502444702177332, bias: -0.09606070510017}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.06598083257258489, phi_a_st: 0.16258074720521423, phi_a_sw: 0.143900092496559, dphi_t_st: 0.04044702538201716, dphi_il: 0.06070558962200424, dphi_k_st: -0.17885511301450435, dphi_a_st: -0.0017860622596890655, dphi_a_sw: 0.05362260868098058, bias: -0.4006907673454498}
      swing_ankle: {phi_a_sw: -0.07072999529218334, dphi_a_sw: 0.017255329907641982, bias: -0.01180238190390665}
      hip_adduction: {phi_a_st: 0.022965306972292748, dphi_a_st: 0.050040285892680086, phi_roll: -0.03234664516099214, phi_yaw: -0.09229330209159427, phi_add: 0.04268207395856085, dphi_roll: 0.30045059229778515, dphi_yaw: 0.06602522030622958, dphi_add: 0.03441638099949734, bias: 0.1789087154698317}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9227598256775673, inter_leg: 1.1129754718529976, stance_knee: 0.9897639194243473, swing_knee: 1.046525862077702, stance_ankle: 1.0255146299339202, swing_ankle: 0.9835484452988448, hip_adduction: 1.0693811059751552}
    pd_gains:
      upper_body: {kp: 36.85073059325569, kd: 1.0823255091225603}
      inter_leg: {kp: 28.087618741406068, kd: 0.25057114514275275}
      stance_knee: {kp: 39.595586019515046, kd: 1.2601488052047476}
      swing_knee: {kp: 2.6948003720901843, kd: 0.07044747445034151}
      stance_ankle: {kp: 34.42427855584505, kd: 0.462852755919791}
      swing_ankle: {kp: 6.703397800441462, kd: 0.40620956427362553}
      hip_adduction: {kp: 15.559060682961054, kd: 1.0981713692187982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13026399175901368, phi_a_st: 0.0832910225526937, dphi_b: -0.1414872953293842, dphi_k_st: 0.08072311292696475, dphi_k_sw: 0.10174066821123721, dphi_a_st: -0.07446268825143541, bias: -0.22585391189525203}
      inter_leg: {phi_t_st: 0.1492052131556483, phi_il: 0.05498580505179337, phi_k_st: 0.014705425526830435, phi_k_sw: -0.0633138539263974, phi_a_st: 0.008124655606357443, dphi_il: -0.2411262666925999, bias: 0.7113176704374002}
      stance_knee: {phi_k_st: -0.12533835272419303, dphi_k_st: 0.06621621277846777, bias: 0.10979851632859136}
      swing_knee: {phi_k_sw: 0.09072754318610336, dphi_k_sw: -0.00023420635575211986, bias: -0.09197387506993025}
      stance_ankle: {phi_b: -0.03196392995607862, phi_k_st: -0.05502776225317729, phi_a_st: 0.15031417772557454, phi_a_sw: 0.11774169465018056, dphi_t_st: 0.05454020584798246, dphi_il: 0.08399173730481367, dphi_k_st: -0.16077987970568408, dphi_a_st: 0.020431381947558447, dphi_a_sw: 0.0355324583605929, bias: -0.41359227774778895}
      swing_ankle: {phi_a_sw: -0.0904639576322467, dphi_a_sw: 0.05742093781199795, bias: -0.014092704127855009}
      hip_adduction: {phi_a_st: 0.06951666716488078, dphi_a_st: 0.06962938168145413, phi_roll: -0.007461546700650765, phi_yaw: -0.12718684910371778, phi_add: 0.052783142268727865, dphi_roll: 0.305828974834265, dphi_yaw: 0.03764158396046705, dphi_add: 0.033767264787693, bias: 0.15866777930760081}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9103100830125515, inter_leg: 1.1364296909746312, stance_knee: 0.9788340928447025, swing_knee: 1.0468420414176265, stance_ankle: 0.9835820041250543, swing_ankle: 0.9859318361202021, hip_adduction: 1.0019734081302496}
    pd_gains:
      upper_body: {kp: 36.83743599778875, kd: 1.0841694590116473}
      inter_leg: {kp: 28.028653180197452, kd: 0.24664000039978445}
      stance_knee: {kp: 39.61583058340712, kd: 1.2617941289236954}
      swing_knee: {kp: 2.722422140730394, kd: 0.07810346241279695}
      stance_ankle: {kp: 34.393007814462734, kd: 0.4172293780291662}
      swing_ankle: {kp: 6.6671164329104915, kd: 0.42243684932254466}
      hip_adduction: {kp: 15.560665914202263, kd: 1.1142883682572196}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10332534182415504, phi_a_st: 0.10682769907106858, dphi_b: -0.1123344433859702, dphi_k_st: 0.060577640041664195, dphi_k_sw: 0.09805142539461958, dphi_a_st: -0.07165148028569558, bias: -0.22333291012517476}
      inter_leg: {phi_t_st: 0.1510433607085832, phi_il: 0.05741817655703474, phi_k_st: 0.01786997827754746, phi_k_sw: -0.06450517660377389, phi_a_st: 0.007757171536436491, dphi_il: -0.23743853433110998, bias: 0.7028209092935983}
      stance_knee: {phi_k_st: -0.14024065809177358, dphi_k_st: 0.045169706669572804, bias: 0.11933639929513398}
      swing_knee: {phi_k_sw: 0.08746838605359117, dphi_k_sw: -0.08844631820674342, bias: -0.09079137126453986}
      stance_ankle: {phi_b: -0.024838575956876434, phi_k_st: -0.057680599777097635, phi_a_st: 0.17905498182769278, phi_a_sw: 0.13339128845947656, dphi_t_st: 0.04177992821623297, dphi_il: 0.08825843262889099, dphi_k_st: -0.1367042796666981, dphi_a_st: 0.01999660889508767, dphi_a_sw: 0.051389376712303675, bias: -0.4057144021934155}
      swing_ankle: {phi_a_sw: -0.09268870364055677, dphi_a_sw: 0.05544873469456451, bias: -0.031924446489862826}
      hip_adduction: {phi_a_st: 0.039241936016368106, dphi_a_st: 0.05010278105889066, phi_roll: -0.030569049156069776, phi_yaw: -0.0973498484492613, phi_add: 0.08747827482393765, dphi_roll: 0.30192115621409776, dphi_yaw: 0.03562843244806323, dphi_add: 0.025092760347261427, bias: 0.15345624047339337}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630193924106369, inter_leg: 1.1364889295864002, stance_knee: 1.0130833170627462, swing_knee: 1.0544133534265387, stance_ankle: 1.0370593741850769, swing_ankle: 0.972353983914985, hip_adduction: 1.0190621720383921}
    pd_gains:
      upper_body: {kp: 36.852076286476105, kd: 1.0730013749080727}
      inter_leg: {kp: 28.029865506855636, kd: 0.2717457007630249}
      stance_knee: {kp: 39.63678260371222, kd: 1.2662499502249054}
      swing_knee: {kp: 2.689820986060841, kd: 0.08468574771406556}
      stance_ankle: {kp: 34.44350801056721, kd: 0.4617718199016854}
      swing_ankle: {kp: 6.709143012258083, kd: 0.41891222784235016}
      hip_adduction: {kp: 15.609981596117818, kd: 1.0942054006550874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15251720178580178, phi_a_st: 0.10363202986736367, dphi_b: -0.13592496952847496, dphi_k_st: 0.0941233123968397, dphi_k_sw: 0.10703072779964959, dphi_a_st: -0.12250878461588253, bias: -0.2304209392915543}
      inter_leg: {phi_t_st: 0.15136644238383995, phi_il: 0.05924454994443394, phi_k_st: 0.01188635642825421, phi_k_sw: -0.0372279989109787, phi_a_st: 0.027981267953842003, dphi_il: -0.24382185384666805, bias: 0.6967076445448488}
      stance_knee: {phi_k_st: -0.13403724545091492, dphi_k_st: 0.030787755978455476, bias: 0.11542940482520042}
      swing_knee: {phi_k_sw: 0.07464600733229512, dphi_k_sw: -0.018581326445514405, bias: -0.11421855496709565}
      stance_ankle: {phi_b: -0.031728009521979184, phi_k_st: -0.04707057213665434, phi_a_st: 0.17479181596452348, phi_a_sw: 0.14443705889302885, dphi_t_st: 0.037074904431890834, dphi_il: 0.07046843754272163, dphi_k_st: -0.16115686460230125, dphi_a_st: 0.023847265457830783, dphi_a_sw: 0.03772628577929684, bias: -0.40391583446511103}
      swing_ankle: {phi_a_sw: -0.10682692274043562, dphi_a_sw: 0.07779417969417542, bias: -0.007796783613504471}
      hip_adduction: {phi_a_st: 0.029066541098196428, dphi_a_st: 0.04599889603005414, phi_roll: -0.029165808607675894, phi_yaw: -0.10980726501151682, phi_add: 0.11253789617446107, dphi_roll: 0.2937071304495906, dphi_yaw: 0.07680634312644984, dphi_add: 0.051534606980180975, bias: 0.18805611922858864}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234874302709173, inter_leg: 1.1415410096526803, stance_knee: 1.0131886790296423, swing_knee: 1.0614473915108062, stance_ankle: 0.9689395307046137, swing_ankle: 0.9790092601681977, hip_adduction: 1.0147759008213004}
    pd_gains:
      upper_body: {kp: 36.85466401684782, kd: 1.0812499083754712}
      inter_leg: {kp: 28.03327648410593, kd: 0.24362863805891743}
      stance_knee: {kp: 39.637560015973435, kd: 1.2791715721957746}
      swing_knee: {kp: 2.686757342087862, kd: 0.0708842193461942}
      stance_ankle: {kp: 34.44549866639871, kd: 0.4648798004588879}
      swing_ankle: {kp: 6.680304185264627, kd: 0.46331179798453404}
      hip_adduction: {kp: 15.580322380999835, kd: 1.103384574760353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10677920740477946, phi_a_st: 0.07098854004350444, dphi_b: -0.12058922681091652, dphi_k_st: 0.07950634620677371, dphi_k_sw: 0.10202561385617534, dphi_a_st: -0.08941290315483988, bias: -0.2184001602103824}
      inter_leg: {phi_t_st: 0.1294124313583299, phi_il: 0.052109332078467026, phi_k_st: 0.026417550205242103, phi_k_sw: -0.07991043547455146, phi_a_st: 0.011938436750253748, dphi_il: -0.2711789492546082, bias: 0.709967480860733}
      stance_knee: {phi_k_st: -0.1156841825893811, dphi_k_st: 0.0038658015998343717, bias: 0.10212790353165908}
      swing_knee: {phi_k_sw: 0.084849418368735, dphi_k_sw: -0.019049992280085852, bias: -0.11302159427881778}
      stance_ankle: {phi_b: -0.01740970669237718, phi_k_st: -0.05468399086754044, phi_a_st: 0.15595422966965217, phi_a_sw: 0.1296833570848972, dphi_t_st: 0.035338489646584204, dphi_il: 0.08402356760569743, dphi_k_st: -0.13868385514006693, dphi_a_st: -0.0011500440172681516, dphi_a_sw: 0.053478649450222855, bias: -0.40032588953426157}
      swing_ankle: {phi_a_sw: -0.09762485277271923, dphi_a_sw: 0.05043961702181149, bias: -0.013735963924085404}
      hip_adduction: {phi_a_st: 0.02711958510860682, dphi_a_st: 0.1203681916721394, phi_roll: -0.03076731712060818, phi_yaw: -0.0898111725239274, phi_add: 0.09836647078537518, dphi_roll: 0.2857424061566809, dphi_yaw: 0.05189092641573807, dphi_add: 0.06905609638290795, bias: 0.15598872641686884}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286357735416181, inter_leg: 1.126233470003183, stance_knee: 1.0068712461201859, swing_knee: 1.0606215670929302, stance_ankle: 1.0162157942034473, swing_ankle: 0.9926583462354617, hip_adduction: 1.0014767377545768}
    pd_gains:
      upper_body: {kp: 36.855707836025026, kd: 1.080043030971637}
      inter_leg: {kp: 28.084527297174315, kd: 0.252125657299857}
      stance_knee: {kp: 39.650261462070425, kd: 1.2818461430493016}
      swing_knee: {kp: 2.6974357916233473, kd: 0.07228101170748187}
      stance_ankle: {kp: 34.430570512751885, kd: 0.4425421050613969}
      swing_ankle: {kp: 6.680441459188566, kd: 0.43374041228509047}
      hip_adduction: {kp: 15.566254020084068, kd: 1.0683897886039424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1537779725296587, phi_a_st: 0.0809842326667138, dphi_b: -0.14942819237350893, dphi_k_st: 0.08704611228659341, dphi_k_sw: 0.10677498598782247, dphi_a_st: -0.10339673264369056, bias: -0.22044364714418324}
      inter_leg: {phi_t_st: 0.15898596306753796, phi_il: 0.06737915906560399, phi_k_st: 0.005706792074610029, phi_k_sw: -0.06703120418592574, phi_a_st: 0.0011632511996263464, dphi_il: -0.25618163050694487, bias: 0.7046882496112197}
      stance_knee: {phi_k_st: -0.12140710924112551, dphi_k_st: 0.04000790237826704, bias: 0.10372656422793156}
      swing_knee: {phi_k_sw: 0.05675249972653913, dphi_k_sw: -0.026024746246955874, bias: -0.11510800164780847}
      stance_ankle: {phi_b: -0.045484832515831575, phi_k_st: -0.06193824531425148, phi_a_st: 0.16612067633475175, phi_a_sw: 0.11779760353251667, dphi_t_st: 0.04493625708480469, dphi_il: 0.06897438523063282, dphi_k_st: -0.16925936998169325, dphi_a_st: 0.0067047562605173265, dphi_a_sw: 0.0296627144613688, bias: -0.4113770167136297}
      swing_ankle: {phi_a_sw: -0.03298201555407107, dphi_a_sw: 0.06466290785504107, bias: -0.038854830387399564}
      hip_adduction: {phi_a_st: 0.0629258076143152, dphi_a_st: 0.051009558398876685, phi_roll: -0.016769892661354004, phi_yaw: -0.07433690234421562, phi_add: 0.050610741985729166, dphi_roll: 0.31331974099138976, dphi_yaw: 0.05638261351722034, dphi_add: 0.05322009947632888, bias: 0.1764528333070662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9634823710684028, inter_leg: 1.1230670346534475, stance_knee: 0.9875115178987875, swing_knee: 1.0680611864089757, stance_ankle: 0.9784210575854793, swing_ankle: 0.9698839265205861, hip_adduction: 0.9901071717364605}
    pd_gains:
      upper_body: {kp: 36.82359620561874, kd: 1.0939544576324003}
      inter_leg: {kp: 28.10369033909489, kd: 0.2739967458699324}
      stance_knee: {kp: 39.6105331124752, kd: 1.2600109459700934}
      swing_knee: {kp: 2.7044482967653733, kd: 0.04904542978386464}
      stance_ankle: {kp: 34.43479674529822, kd: 0.4657088679170276}
      swing_ankle: {kp: 6.698539661293402, kd: 0.44208270209044903}
      hip_adduction: {kp: 15.59534501736962, kd: 1.0775828651347266}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11080333225747235, phi_a_st: 0.058683833534340105, dphi_b: -0.1168652115342354, dphi_k_st: 0.04392384004012619, dphi_k_sw: 0.08042688309515428, dphi_a_st: -0.09278868522980305, bias: -0.232081883645944}
      inter_leg: {phi_t_st: 0.14608362942552852, phi_il: 0.06144671774713601, phi_k_st: 0.011017586444812414, phi_k_sw: -0.06176810359196634, phi_a_st: -0.008339290612827684, dphi_il: -0.2623011399618312, bias: 0.7118716385239582}
      stance_knee: {phi_k_st: -0.120069080610818, dphi_k_st: 0.03929612738345551, bias: 0.13746770416142923}
      swing_knee: {phi_k_sw: 0.08940332402497098, dphi_k_sw: -0.05099583341781724, bias: -0.09581334482898927}
      stance_ankle: {phi_b: -0.011898405839443313, phi_k_st: -0.06749251003306418, phi_a_st: 0.1569471200489585, phi_a_sw: 0.11447138841632241, dphi_t_st: 0.025953447536490037, dphi_il: 0.07016077868825926, dphi_k_st: -0.16153521039757193, dphi_a_st: -0.00014340139165963228, dphi_a_sw: 0.03919370688217742, bias: -0.4214308423288983}
      swing_ankle: {phi_a_sw: -0.08081387214322178, dphi_a_sw: 0.05344455061124329, bias: -0.026642204695899657}
      hip_adduction: {phi_a_st: 0.0839036421790227, dphi_a_st: 0.05172437297277912, phi_roll: -0.022599825970917496, phi_yaw: -0.06144790655019451, phi_add: 0.0502537049371813, dphi_roll: 0.27367653970561473, dphi_yaw: 0.053800355894642535, dphi_add: 0.04830383622550282, bias: 0.1632686154216963}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8999049984059116, inter_leg: 1.141661920763414, stance_knee: 0.9875430507464873, swing_knee: 1.0413423719550468, stance_ankle: 1.0263367690063716, swing_ankle: 0.991986400752376, hip_adduction: 1.022720112034493}
    pd_gains:
      upper_body: {kp: 36.85037031323175, kd: 1.0845741412020673}
      inter_leg: {kp: 28.01869623346607, kd: 0.24703062549775529}
      stance_knee: {kp: 39.637240569854434, kd: 1.2630068622510242}
      swing_knee: {kp: 2.6856565479215475, kd: 0.0817802065768615}
      stance_ankle: {kp: 34.448445357755915, kd: 0.44058979145782584}
      swing_ankle: {kp: 6.683869121693801, kd: 0.4222764434668647}
      hip_adduction: {kp: 15.563443146770606, kd: 1.108624847315401}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12593807948819347, phi_a_st: 0.09955843625972695, dphi_b: -0.11318894093439358, dphi_k_st: 0.057527229175004906, dphi_k_sw: 0.09393867826097477, dphi_a_st: -0.06907762671331061, bias: -0.21896179291346748}
      inter_leg: {phi_t_st: 0.1308778797171148, phi_il: 0.07637459021912593, phi_k_st: 0.019559343556071543, phi_k_sw: -0.03518154438060008, phi_a_st: 0.016117757228844207, dphi_il: -0.23249580047438123, bias: 0.7214265897708511}
      stance_knee: {phi_k_st: -0.1373684772320771, dphi_k_st: 0.052090514309228404, bias: 0.11403820628166966}
      swing_knee: {phi_k_sw: 0.07067812292505753, dphi_k_sw: -0.020602530421935022, bias: -0.1152443364321633}
      stance_ankle: {phi_b: -0.03229474414447027, phi_k_st: -0.05920550065205182, phi_a_st: 0.1721613413376801, phi_a_sw: 0.13626341824430957, dphi_t_st: 0.03330485191085459, dphi_il: 0.07553965612332661, dphi_k_st: -0.1705781600315397, dphi_a_st: 0.0011842657394161554, dphi_a_sw: 0.052658555135084835, bias: -0.4094361919562759}
      swing_ankle: {phi_a_sw: -0.09489891278125998, dphi_a_sw: 0.011299913337078991, bias: -0.03738356243979295}
      hip_adduction: {phi_a_st: 0.025542990754504266, dphi_a_st: 0.06092000424863648, phi_roll: -0.006664092439871289, phi_yaw: -0.08503234293438508, phi_add: 0.11991537520926204, dphi_roll: 0.2931977234482555, dphi_yaw: 0.0796702621258313, dphi_add: 0.049655105881826304, bias: 0.16387515064840014}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157605320172563, inter_leg: 1.1278955477352546, stance_knee: 1.0026670049612485, swing_knee: 1.0619127929401648, stance_ankle: 1.0153589451242557, swing_ankle: 0.9753765261743831, hip_adduction: 1.0133683589929363}
    pd_gains:
      upper_body: {kp: 36.851820315095566, kd: 1.0852022202521985}
      inter_leg: {kp: 28.090817360009567, kd: 0.2584435447382636}
      stance_knee: {kp: 39.636308947813895, kd: 1.2838092168100412}
      swing_knee: {kp: 2.7030876339365397, kd: 0.08568134038774577}
      stance_ankle: {kp: 34.44981638829119, kd: 0.4446882822688656}
      swing_ankle: {kp: 6.685838886751941, kd: 0.4611573280021584}
      hip_adduction: {kp: 15.58764772741702, kd: 1.0892279196713834}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15204892610193227, phi_a_st: 0.07458134406737536, dphi_b: -0.13184623459737974, dphi_k_st: 0.0809200855523007, dphi_k_sw: 0.098199079322301, dphi_a_st: -0.08176866064182327, bias: -0.2162503419351995}
      inter_leg: {phi_t_st: 0.15092685514181162, phi_il: 0.05561058085881266, phi_k_st: 0.0031422416390824246, phi_k_sw: -0.06323737268137607, phi_a_st: -0.003378514504275505, dphi_il: -0.24641026843996616, bias: 0.720493241072471}
      stance_knee: {phi_k_st: -0.12451991497701308, dphi_k_st: 0.04770662164207588, bias: 0.11440145915981587}
      swing_knee: {phi_k_sw: 0.066109205075443, dphi_k_sw: -0.015869171111873786, bias: -0.10450308798885101}
      stance_ankle: {phi_b: -0.025566550448981602, phi_k_st: -0.05431779390526152, phi_a_st: 0.14913301763576864, phi_a_sw: 0.11236795352779338, dphi_t_st: 0.050492140887980506, dphi_il: 0.047536848220638084, dphi_k_st: -0.14848599103782154, dphi_a_st: 0.0025022553465728417, dphi_a_sw: 0.0321836158616915, bias: -0.4081709272736739}
      swing_ankle: {phi_a_sw: -0.033762057846474465, dphi_a_sw: 0.06471317321934032, bias: -0.03374814517891225}
      hip_adduction: {phi_a_st: 0.07731190907707972, dphi_a_st: 0.06542085516669363, phi_roll: -0.005814510524247433, phi_yaw: -0.06799353811989191, phi_add: 0.04657964080540081, dphi_roll: 0.2934245766064363, dphi_yaw: 0.0603868327459164, dphi_add: 0.052184653368625676, bias: 0.17566550397709343}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9566422910594347, inter_leg: 1.1338759386990644, stance_knee: 0.9923898530862959, swing_knee: 1.033780409297751, stance_ankle: 1.0256742321168302, swing_ankle: 0.9808536420085906, hip_adduction: 1.0131776215585684}
    pd_gains:
      upper_body: {kp: 36.818465128173614, kd: 1.0865413574225684}
      inter_leg: {kp: 28.088578639700245, kd: 0.25015271039960635}
      stance_knee: {kp: 39.6036723159192, kd: 1.2485693161786646}
      swing_knee: {kp: 2.6944478864011483, kd: 0.05168827628385005}
      stance_ankle: {kp: 34.4356146322689, kd: 0.4268602360108167}
      swing_ankle: {kp: 6.7067346459106565, kd: 0.4081838142112488}
      hip_adduction: {kp: 15.567499641832516, kd: 1.1069593772681068}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10175136527738415, phi_a_st: 0.08282572001726861, dphi_b: -0.13431867571452596, dphi_k_st: 0.07992840327634376, dphi_k_sw: 0.0684541237088448, dphi_a_st: -0.07097790571144039, bias: -0.22898580152930004}
      inter_leg: {phi_t_st: 0.1305361599582386, phi_il: 0.06549701314838922, phi_k_st: 0.05512686178832025, phi_k_sw: -0.09118901308051494, phi_a_st: 0.024416006289713455, dphi_il: -0.23178883770363592, bias: 0.7105496616198105}
      stance_knee: {phi_k_st: -0.1345827844083629, dphi_k_st: 0.037047835029013834, bias: 0.1106363863483503}
      swing_knee: {phi_k_sw: 0.09279601271932832, dphi_k_sw: 0.003791683913281532, bias: -0.12746537235226363}
      stance_ankle: {phi_b: -0.011620037796257346, phi_k_st: -0.056420610035132934, phi_a_st: 0.1676121301251506, phi_a_sw: 0.11659293761548357, dphi_t_st: 0.022006199476237324, dphi_il: 0.07402219443611076, dphi_k_st: -0.1389997003721708, dphi_a_st: 0.020793126753517546, dphi_a_sw: 0.032441779179725884, bias: -0.40375426857055685}
      swing_ankle: {phi_a_sw: -0.03647264336986326, dphi_a_sw: 0.06865758082475452, bias: -0.00562610277846313}
      hip_adduction: {phi_a_st: 0.06656705719563652, dphi_a_st: 0.08074067159438722, phi_roll: -0.01877152336874109, phi_yaw: -0.1226316406561806, phi_add: 0.04939598984664348, dphi_roll: 0.26565787482710795, dphi_yaw: 0.039595020620649894, dphi_add: 0.036036272222501275, bias: 0.17384444291224266}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.964046298221367, inter_leg: 1.1307649029164681, stance_knee: 1.0009054880416164, swing_knee: 1.0354736024706273, stance_ankle: 1.0013517033805595, swing_ankle: 0.9893609899052477, hip_adduction: 1.023196313953335}
    pd_gains:
      upper_body: {kp: 36.86434985202497, kd: 1.0271184349033937}
      inter_leg: {kp: 28.090982635100715, kd: 0.25269964740940476}
      stance_knee: {kp: 39.61444627948776, kd: 1.27795813604868}
      swing_knee: {kp: 2.712148691119179, kd: 0.08513260860314843}
      stance_ankle: {kp: 34.40442053522764, kd: 0.4522187327644444}
      swing_ankle: {kp: 6.6812210095540845, kd: 0.46102604966498156}
      hip_adduction: {kp: 15.614144103859402, kd: 1.096884566092157}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10851944624626898, phi_a_st: 0.07262296696063189, dphi_b: -0.12237748951430229, dphi_k_st: 0.07762223315754099, dphi_k_sw: 0.08538139006795639, dphi_a_st: -0.08608670222337061, bias: -0.22316006458316273}
      inter_leg: {phi_t_st: 0.14323720316260488, phi_il: 0.055205280207253696, phi_k_st: 0.020932535359399342, phi_k_sw: -0.04337286919629662, phi_a_st: 0.026370953025609815, dphi_il: -0.2739618303834552, bias: 0.71659386239718}
      stance_knee: {phi_k_st: -0.11210238868970018, dphi_k_st: 0.0494775825971956, bias: 0.11387601850388526}
      swing_knee: {phi_k_sw: 0.07570738280739245, dphi_k_sw: -0.010461521858735003, bias: -0.07709051951565248}
      stance_ankle: {phi_b: -0.03551920130492561, phi_k_st: -0.06700419122191882, phi_a_st: 0.15410772947304627, phi_a_sw: 0.1413183228750979, dphi_t_st: 0.029796542377258862, dphi_il: 0.08512376157811677, dphi_k_st: -0.1791637290160291, dphi_a_st: -0.010897741168665011, dphi_a_sw: 0.02057676343356675, bias: -0.43055351190589564}
      swing_ankle: {phi_a_sw: -0.04734187544861378, dphi_a_sw: 0.037486052659662955, bias: -0.02826543855381445}
      hip_adduction: {phi_a_st: 0.07977054303840073, dphi_a_st: 0.06450462743244513, phi_roll: -0.00821675025182428, phi_yaw: -0.07427149785264821, phi_add: 0.08849190803121183, dphi_roll: 0.26055787987141893, dphi_yaw: 0.0629360110020731, dphi_add: 0.06646138032619046, bias: 0.1667607328525863}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9902942876593036, inter_leg: 1.1372892262648913, stance_knee: 0.9980094627844223, swing_knee: 1.0493504847317918, stance_ankle: 0.9706249655808015, swing_ankle: 0.9757240199161087, hip_adduction: 1.0083559511189346}
    pd_gains:
      upper_body: {kp: 36.83326356224957, kd: 1.0859151092063872}
      inter_leg: {kp: 28.07641528591155, kd: 0.26644932717556447}
      stance_knee: {kp: 39.61110675703823, kd: 1.2669937984826758}
      swing_knee: {kp: 2.694666503858722, kd: 0.08210530520516787}
      stance_ankle: {kp: 34.41979646077779, kd: 0.45535692417472723}
      swing_ankle: {kp: 6.670621976886795, kd: 0.469230515927418}
      hip_adduction: {kp: 15.568880317025775, kd: 1.069522218299878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14880405177482373, phi_a_st: 0.08239550412970303, dphi_b: -0.15595556904208793, dphi_k_st: 0.0793578375662223, dphi_k_sw: 0.10212713115821725, dphi_a_st: -0.06274009150468333, bias: -0.2289274935355598}
      inter_leg: {phi_t_st: 0.18766858315749044, phi_il: 0.05786718613512006, phi_k_st: 0.027004709308847102, phi_k_sw: -0.05269932982974887, phi_a_st: 0.00886621581719306, dphi_il: -0.248950339175034, bias: 0.7168621674777796}
      stance_knee: {phi_k_st: -0.1447182660184114, dphi_k_st: 0.03977073773107107, bias: 0.10009028099355785}
      swing_knee: {phi_k_sw: 0.05304792327299189, dphi_k_sw: -0.01772395515108671, bias: -0.08421616721879252}
      stance_ankle: {phi_b: -0.04513974852946422, phi_k_st: -0.062290642090531416, phi_a_st: 0.1669072726620907, phi_a_sw: 0.1262250382340042, dphi_t_st: 0.04790604765367086, dphi_il: 0.06636658085259314, dphi_k_st: -0.17130608928010205, dphi_a_st: 0.008737149825966437, dphi_a_sw: 0.019035435919367148, bias: -0.40144251770297307}
      swing_ankle: {phi_a_sw: -0.05020392132397823, dphi_a_sw: 0.055308071319799985, bias: -0.023994911311728026}
      hip_adduction: {phi_a_st: 0.07475922559791223, dphi_a_st: 0.05059094583832206, phi_roll: -0.029352749499901944, phi_yaw: -0.08996512650609848, phi_add: 0.10180276954866242, dphi_roll: 0.30618738636144216, dphi_yaw: 0.06797505171744282, dphi_add: 0.055145614347048316, bias: 0.17598450214772346}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9315893316667084, inter_leg: 1.1514278033740715, stance_knee: 0.9928501702043394, swing_knee: 1.0482785028229722, stance_ankle: 0.9660939876367499, swing_ankle: 0.9913849801889942, hip_adduction: 1.0166564948377361}
    pd_gains:
      upper_body: {kp: 36.83844000804522, kd: 1.1027771537503228}
      inter_leg: {kp: 28.073248462503802, kd: 0.26485893442005887}
      stance_knee: {kp: 39.64082600539165, kd: 1.2765997667238353}
      swing_knee: {kp: 2.6907154257311507, kd: 0.06663165654763939}
      stance_ankle: {kp: 34.44691069744688, kd: 0.46547679846259193}
      swing_ankle: {kp: 6.684274193710041, kd: 0.4543126728168933}
      hip_adduction: {kp: 15.581745146335365, kd: 1.1016319940113233}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11512061824302133, phi_a_st: 0.07895688824087925, dphi_b: -0.1446191540647141, dphi_k_st: 0.07922480774946421, dphi_k_sw: 0.09777223902762192, dphi_a_st: -0.07129792036187697, bias: -0.2128755889004493}
      inter_leg: {phi_t_st: 0.11847163022292206, phi_il: 0.06861866979658901, phi_k_st: 0.025173991681217794, phi_k_sw: -0.061321937999828144, phi_a_st: 0.012454799412148014, dphi_il: -0.2912026481374179, bias: 0.7118039002513413}
      stance_knee: {phi_k_st: -0.12294259678659002, dphi_k_st: -0.0017636375111468013, bias: 0.12622261892156833}
      swing_knee: {phi_k_sw: 0.09266188498486033, dphi_k_sw: -0.019591151568921893, bias: -0.08724519286888993}
      stance_ankle: {phi_b: -0.03482962325532236, phi_k_st: -0.061117191845521474, phi_a_st: 0.17075495677731006, phi_a_sw: 0.1361195675676641, dphi_t_st: 0.01895076304251266, dphi_il: 0.07269344390772653, dphi_k_st: -0.16323298028057937, dphi_a_st: 0.004736987621676258, dphi_a_sw: 0.05718435631176107, bias: -0.40543477715761556}
      swing_ankle: {phi_a_sw: -0.10126605559473427, dphi_a_sw: 0.030093433682985615, bias: -0.02425195564079674}
      hip_adduction: {phi_a_st: 0.05949957108764215, dphi_a_st: 0.12187071884812785, phi_roll: -0.04539633807059394, phi_yaw: -0.08963348990842164, phi_add: 0.08958850797191743, dphi_roll: 0.2969807298332326, dphi_yaw: 0.044170477492698444, dphi_add: 0.008636788416031538, bias: 0.17465027030975888}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9301989541444508, inter_leg: 1.1308908441944994, stance_knee: 1.003427316525687, swing_knee: 1.0633467875290048, stance_ankle: 1.0082128065844411, swing_ankle: 0.9913426513525108, hip_adduction: 0.9968801539896345}
    pd_gains:
      upper_body: {kp: 36.86347296868323, kd: 1.0281164889499814}
      inter_leg: {kp: 28.08632443189337, kd: 0.27320208980776006}
      stance_knee: {kp: 39.6389693025695, kd: 1.294834138582724}
      swing_knee: {kp: 2.7120126544349565, kd: 0.05444048505817666}
      stance_ankle: {kp: 34.40664873549313, kd: 0.42515743989614585}
      swing_ankle: {kp: 6.684418774801606, kd: 0.46229406315000493}
      hip_adduction: {kp: 15.612553885918114, kd: 1.0838955106520518}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1563275366291719, phi_a_st: 0.07935380276116621, dphi_b: -0.13070929894532635, dphi_k_st: 0.08132669855830413, dphi_k_sw: 0.08360922800741802, dphi_a_st: -0.08468310656244599, bias: -0.2141388062990905}
      inter_leg: {phi_t_st: 0.14996042636557547, phi_il: 0.050284463179912024, phi_k_st: 0.006336131505205006, phi_k_sw: -0.044425878465532996, phi_a_st: -0.005428178172093238, dphi_il: -0.2361317557548232, bias: 0.7148494165242962}
      stance_knee: {phi_k_st: -0.12614972170653457, dphi_k_st: 0.019187117377577386, bias: 0.11273220440632357}
      swing_knee: {phi_k_sw: 0.06437657629680905, dphi_k_sw: -0.012906171620787162, bias: -0.10836236409590713}
      stance_ankle: {phi_b: -0.03587092008489694, phi_k_st: -0.06109742578107641, phi_a_st: 0.14984441298003798, phi_a_sw: 0.1320072390906143, dphi_t_st: 0.041518686179039546, dphi_il: 0.07225049305234042, dphi_k_st: -0.17800582506473475, dphi_a_st: 0.005920589056184096, dphi_a_sw: 0.020803485054683393, bias: -0.4090480974478028}
      swing_ankle: {phi_a_sw: -0.034011475463624534, dphi_a_sw: 0.06581086714128936, bias: -0.03903955830876206}
      hip_adduction: {phi_a_st: 0.025188567682537723, dphi_a_st: 0.055574114425520064, phi_roll: -0.02616672979656716, phi_yaw: -0.07481255154276298, phi_add: 0.05406705503080148, dphi_roll: 0.28559310581222164, dphi_yaw: 0.05625214912290276, dphi_add: 0.05124220576146311, bias: 0.16589692769575146}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619303327058174, inter_leg: 1.1259011132522732, stance_knee: 1.0030854796846929, swing_knee: 1.0710116889952863, stance_ankle: 0.9931249072694002, swing_ankle: 0.9849664350166327, hip_adduction: 1.0050460491382027}
    pd_gains:
      upper_body: {kp: 36.86700453101048, kd: 1.0539706580162334}
      inter_leg: {kp: 28.098092536995484, kd: 0.2501947236823953}
      stance_knee: {kp: 39.61861463971619, kd: 1.26740664765871}
      swing_knee: {kp: 2.704805444088965, kd: 0.0994017617208356}
      stance_ankle: {kp: 34.44544922085059, kd: 0.4699474628911227}
      swing_ankle: {kp: 6.672707705632358, kd: 0.48563095274176393}
      hip_adduction: {kp: 15.588349270822825, kd: 1.1017947452821522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.08961213439052831, phi_a_st: 0.09608980712917842, dphi_b: -0.14453389006597614, dphi_k_st: 0.05543336887021434, dphi_k_sw: 0.10620159975460369, dphi_a_st: -0.05989550535470598, bias: -0.23540719243825173}
      inter_leg: {phi_t_st: 0.186120001458401, phi_il: 0.06936600754731156, phi_k_st: -0.006969227833072593, phi_k_sw: -0.04602142389169017, phi_a_st: 0.01725893661454561, dphi_il: -0.24146933684269475, bias: 0.7182503568562438}
      stance_knee: {phi_k_st: -0.1070126050404303, dphi_k_st: 0.03922375649061065, bias: 0.10773323030581124}
      swing_knee: {phi_k_sw: 0.08316088433231239, dphi_k_sw: -0.09331447201185865, bias: -0.09363607077560758}
      stance_ankle: {phi_b: -0.04257315794869712, phi_k_st: -0.08027802402596106, phi_a_st: 0.16720476701321346, phi_a_sw: 0.13389552405736302, dphi_t_st: 0.041321694872478144, dphi_il: 0.054265805329256615, dphi_k_st: -0.17958488321980576, dphi_a_st: 0.0075823731234396724, dphi_a_sw: 0.0625142987066136, bias: -0.4226588765491917}
      swing_ankle: {phi_a_sw: -0.0742568734451282, dphi_a_sw: 0.05547658188803463, bias: -0.014815195122370037}
      hip_adduction: {phi_a_st: 0.03526026583231867, dphi_a_st: 0.07181979103078154, phi_roll: 0.0018490958786097102, phi_yaw: -0.09299421282856736, phi_add: 0.04422989946335973, dphi_roll: 0.3052472316297792, dphi_yaw: 0.07562998101503939, dphi_add: 0.03329831974026662, bias: 0.18573160453129636}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313188458602856, inter_leg: 1.1222021893674683, stance_knee: 1.0004496877756592, swing_knee: 1.0482513441128323, stance_ankle: 0.9975973975358033, swing_ankle: 0.956254479115525, hip_adduction: 1.0209440549929505}
    pd_gains:
      upper_body: {kp: 36.84405963018101, kd: 1.0962493978270151}
      inter_leg: {kp: 28.09450175099528, kd: 0.25674352844555487}
      stance_knee: {kp: 39.65126723949547, kd: 1.2897679815067113}
      swing_knee: {kp: 2.6871067030796922, kd: 0.09906981957218731}
      stance_ankle: {kp: 34.40072439346626, kd: 0.4495603699126499}
      swing_ankle: {kp: 6.673243665379385, kd: 0.4632413093743653}
      hip_adduction: {kp: 15.572173047128876, kd: 1.0904125664641984}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14627460437099765, phi_a_st: 0.07224907772968618, dphi_b: -0.13123762412935516, dphi_k_st: 0.07592770719855234, dphi_k_sw: 0.09913831154882764, dphi_a_st: -0.08629253420627699, bias: -0.21846317584460553}
      inter_leg: {phi_t_st: 0.14072130996397442, phi_il: 0.06441604443826994, phi_k_st: 0.02418783579342433, phi_k_sw: -0.045678121835387886, phi_a_st: -0.0020644465101027536, dphi_il: -0.2836792220423355, bias: 0.7066882097196522}
      stance_knee: {phi_k_st: -0.11629227010375684, dphi_k_st: 0.05362516743491635, bias: 0.11876524408698717}
      swing_knee: {phi_k_sw: 0.07433657740909858, dphi_k_sw: -0.008554515038208558, bias: -0.06866662472626382}
      stance_ankle: {phi_b: -0.04408599263225935, phi_k_st: -0.07207529277793814, phi_a_st: 0.16157335025130729, phi_a_sw: 0.1438502066120848, dphi_t_st: 0.034521956049412696, dphi_il: 0.08366151817886605, dphi_k_st: -0.17962753557764563, dphi_a_st: -0.0038230381372988268, dphi_a_sw: 0.04218521002396589, bias: -0.4222386674956836}
      swing_ankle: {phi_a_sw: -0.09842442477329547, dphi_a_sw: 0.0400917026575486, bias: -0.02179158922392463}
      hip_adduction: {phi_a_st: 0.07606638412065199, dphi_a_st: 0.06614428807987877, phi_roll: -0.009090642447025375, phi_yaw: -0.10691699739938133, phi_add: 0.08179821678015546, dphi_roll: 0.2628361773874588, dphi_yaw: 0.06253811772138759, dphi_add: 0.05305114302985096, bias: 0.17597581845552795}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.944450774290101, inter_leg: 1.1508055248379137, stance_knee: 0.9742254146532427, swing_knee: 1.0561496662180476, stance_ankle: 0.977987540119461, swing_ankle: 0.988064176369173, hip_adduction: 1.0096861358296543}
    pd_gains:
      upper_body: {kp: 36.83414652088038, kd: 1.095320426463841}
      inter_leg: {kp: 28.06600278592461, kd: 0.2604648179865009}
      stance_knee: {kp: 39.645696725063665, kd: 1.267173418837873}
      swing_knee: {kp: 2.6895827754035753, kd: 0.0649251210422728}
      stance_ankle: {kp: 34.44781875868687, kd: 0.4731235901072341}
      swing_ankle: {kp: 6.68496351161712, kd: 0.4547840496832731}
      hip_adduction: {kp: 15.576198773393594, kd: 1.1004608119713026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11312275342152583, phi_a_st: 0.0754624825939513, dphi_b: -0.1454067428598861, dphi_k_st: 0.08675336771227009, dphi_k_sw: 0.0905555201315945, dphi_a_st: -0.06806976985122162, bias: -0.2068805992016344}
      inter_leg: {phi_t_st: 0.12416802987455233, phi_il: 0.0666964770227307, phi_k_st: 0.024404402823424723, phi_k_sw: -0.059329711933022264, phi_a_st: 0.007518894032983898, dphi_il: -0.28922095692376587, bias: 0.7259284765042979}
      stance_knee: {phi_k_st: -0.13033647513036836, dphi_k_st: -0.0011948523406003185, bias: 0.13039266063113497}
      swing_knee: {phi_k_sw: 0.09001771247292861, dphi_k_sw: -0.022091214590449153, bias: -0.08728478770598828}
      stance_ankle: {phi_b: -0.03321616592734232, phi_k_st: -0.057750926220164485, phi_a_st: 0.16541558090836544, phi_a_sw: 0.1239513759285802, dphi_t_st: 0.024856840159032143, dphi_il: 0.0669014589310601, dphi_k_st: -0.1721127027275221, dphi_a_st: -0.007864301875908631, dphi_a_sw: 0.06765992523133804, bias: -0.40993757379525}
      swing_ankle: {phi_a_sw: -0.11346606544875118, dphi_a_sw: 0.04032696640004092, bias: -0.02801765990270592}
      hip_adduction: {phi_a_st: 0.06999996970666586, dphi_a_st: 0.12386018052009244, phi_roll: -0.03374968684997132, phi_yaw: -0.08902611755735516, phi_add: 0.10292135078633331, dphi_roll: 0.3047435391390504, dphi_yaw: 0.05313978825810018, dphi_add: 0.015536160088985977, bias: 0.17135007962776377}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9234874302709173, inter_leg: 1.14587564407192, stance_knee: 0.9897639194243473, swing_knee: 1.0582405096920071, stance_ankle: 1.0255146299339202, swing_ankle: 0.9824797913232033, hip_adduction: 1.0147759008213004}
    pd_gains:
      upper_body: {kp: 36.85466401684782, kd: 1.0824226054953765}
      inter_leg: {kp: 28.087618741406068, kd: 0.25057114514275275}
      stance_knee: {kp: 39.64833095433551, kd: 1.2663534445308713}
      swing_knee: {kp: 2.681879312351825, kd: 0.05312801634606591}
      stance_ankle: {kp: 34.45700630518192, kd: 0.4648798004588879}
      swing_ankle: {kp: 6.680304185264627, kd: 0.40620956427362553}
      hip_adduction: {kp: 15.580322380999835, kd: 1.087184703857977}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.10039836516230835, phi_a_st: 0.0832910225526937, dphi_b: -0.13478311036716373, dphi_k_st: 0.08072311292696475, dphi_k_sw: 0.10202561385617534, dphi_a_st: -0.08941290315483988, bias: -0.2184001602103824}
      inter_leg: {phi_t_st: 0.13422449771637393, phi_il: 0.06518591287929545, phi_k_st: 0.04874475606786173, phi_k_sw: -0.09039623265225678, phi_a_st: 0.02330729439984102, dphi_il: -0.23300530661425364, bias: 0.7083484037577394}
      stance_knee: {phi_k_st: -0.11551353159794912, dphi_k_st: 0.03334198475071718, bias: 0.11437787992907199}
      swing_knee: {phi_k_sw: 0.09220958406750811, dphi_k_sw: -0.019049992280085852, bias: -0.12045759332015081}
      stance_ankle: {phi_b: -0.030979708749829984, phi_k_st: -0.05468399086754044, phi_a_st: 0.17000916822188575, phi_a_sw: 0.11774169465018056, dphi_t_st: 0.029485354020273753, dphi_il: 0.07118903813563746, dphi_k_st: -0.1430602319236559, dphi_a_st: 0.020431381947558447, dphi_a_sw: 0.05428963105938028, bias: -0.40571194692617746}
      swing_ankle: {phi_a_sw: -0.04646512699780391, dphi_a_sw: 0.039837508373173645, bias: -0.014092704127855009}
      hip_adduction: {phi_a_st: 0.02711958510860682, dphi_a_st: 0.06962938168145413, phi_roll: -0.02500386420450139, phi_yaw: -0.12718684910371778, phi_add: 0.09836647078537518, dphi_roll: 0.2717530664005242, dphi_yaw: 0.05189092641573807, dphi_add: 0.06905609638290795, bias: 0.16123149036233755}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9608182073708715, inter_leg: 1.122691577145377, stance_knee: 0.9847610557332365, swing_knee: 1.059883581018322, stance_ankle: 0.9871772224752157, swing_ankle: 0.998305892041195, hip_adduction: 1.0249453213295805}
    pd_gains:
      upper_body: {kp: 36.85427012880948, kd: 1.0770996338203218}
      inter_leg: {kp: 28.06871752989041, kd: 0.256224811691408}
      stance_knee: {kp: 39.63551275318397, kd: 1.2549522555314578}
      swing_knee: {kp: 2.6880475418150294, kd: 0.09563043942188364}
      stance_ankle: {kp: 34.44476595888116, kd: 0.4688633506638046}
      swing_ankle: {kp: 6.686955863437693, kd: 0.4622683536860523}
      hip_adduction: {kp: 15.578644701158257, kd: 1.1014554330024071}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14662656982431563, phi_a_st: 0.07656541996982795, dphi_b: -0.14092327293025683, dphi_k_st: 0.06388734191979313, dphi_k_sw: 0.10566634666274141, dphi_a_st: -0.08110419371095356, bias: -0.24315612911942125}
      inter_leg: {phi_t_st: 0.16035081227730985, phi_il: 0.05885367321906871, phi_k_st: 0.029062683193785167, phi_k_sw: -0.06560325092165188, phi_a_st: 0.026124007883063724, dphi_il: -0.24346191606549783, bias: 0.7081503812761415}
      stance_knee: {phi_k_st: -0.11479761122514053, dphi_k_st: 0.03707539004709204, bias: 0.12671897015618064}
      swing_knee: {phi_k_sw: 0.07184083295461315, dphi_k_sw: -0.09266503996748697, bias: -0.08136882455301217}
      stance_ankle: {phi_b: -0.008088666235177143, phi_k_st: -0.09218610591396083, phi_a_st: 0.15832164029957338, phi_a_sw: 0.12504082390365429, dphi_t_st: 0.034700214977981404, dphi_il: 0.058575408227414, dphi_k_st: -0.1520526907931093, dphi_a_st: 0.00910844609034793, dphi_a_sw: 0.05810781205115248, bias: -0.39184943770442937}
      swing_ankle: {phi_a_sw: -0.04065472853793547, dphi_a_sw: 0.0534372991355943, bias: -0.008644477677797736}
      hip_adduction: {phi_a_st: 0.06344629218960401, dphi_a_st: 0.02445112864162026, phi_roll: -0.05101688161074405, phi_yaw: -0.07975299645604782, phi_add: 0.10048665735677141, dphi_roll: 0.2501507079974142, dphi_yaw: 0.06106628628506504, dphi_add: 0.03826279486531796, bias: 0.15622558512089033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9101232521703863, inter_leg: 1.132906835948986, stance_knee: 0.975697352159306, swing_knee: 1.04841428968872, stance_ankle: 1.0015335287201692, swing_ankle: 0.9676777740732055, hip_adduction: 1.0289849124876331}
    pd_gains:
      upper_body: {kp: 36.829679973289295, kd: 1.0295287047164077}
      inter_leg: {kp: 28.07265341880537, kd: 0.2870863458684055}
      stance_knee: {kp: 39.63719878251999, kd: 1.2372066534850794}
      swing_knee: {kp: 2.6791014328048064, kd: 0.08374923739778388}
      stance_ankle: {kp: 34.422199588994154, kd: 0.4392083269690968}
      swing_ankle: {kp: 6.666788832393574, kd: 0.4245330458321128}
      hip_adduction: {kp: 15.55873912773796, kd: 1.1175674250093228}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12196725244016456, phi_a_st: 0.10555817337744015, dphi_b: -0.0987976807870268, dphi_k_st: 0.053389247329310205, dphi_k_sw: 0.10880626146611226, dphi_a_st: -0.06596271237413154, bias: -0.2366536121769456}
      inter_leg: {phi_t_st: 0.17414530553697416, phi_il: 0.08310877564512838, phi_k_st: 0.013382594754899953, phi_k_sw: -0.044843364781087885, phi_a_st: 0.011251254164447127, dphi_il: -0.2538535730292575, bias: 0.7210621560080355}
      stance_knee: {phi_k_st: -0.13932859439364761, dphi_k_st: 0.03049864001625774, bias: 0.10864536665186575}
      swing_knee: {phi_k_sw: 0.07632106461060421, dphi_k_sw: -0.08895372493483132, bias: -0.09508273633009859}
      stance_ankle: {phi_b: 0.00238542396639698, phi_k_st: -0.05354170602751448, phi_a_st: 0.17114548989653514, phi_a_sw: 0.1433437788939178, dphi_t_st: 0.045728116234299905, dphi_il: 0.06668398567263115, dphi_k_st: -0.16728002512174575, dphi_a_st: -0.002657618329668586, dphi_a_sw: 0.04766655529584706, bias: -0.4107575359497401}
      swing_ankle: {phi_a_sw: -0.071941535399005, dphi_a_sw: 0.01156557539026623, bias: -0.011739633814319507}
      hip_adduction: {phi_a_st: 0.025333990179797625, dphi_a_st: 0.04187697247051781, phi_roll: -0.02644071306196851, phi_yaw: -0.09085667381694108, phi_add: 0.10134807049393817, dphi_roll: 0.2944500352651668, dphi_yaw: 0.06905144245860916, dphi_add: 0.03914496167761951, bias: 0.16337093425336188}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256906674206583, inter_leg: 1.1487233495430957, stance_knee: 0.9848092525510895, swing_knee: 1.0534410336642686, stance_ankle: 0.9793591389659475, swing_ankle: 0.9880874922710868, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.823152558023764, kd: 1.098381808047461}
      inter_leg: {kp: 28.07396575499555, kd: 0.284368216941942}
      stance_knee: {kp: 39.64587382479026, kd: 1.2706055725244658}
      swing_knee: {kp: 2.688072984540309, kd: 0.060743510927675354}
      stance_ankle: {kp: 34.431321326244834, kd: 0.4621906312825319}
      swing_ankle: {kp: 6.686126575475709, kd: 0.44520166287487334}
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
      upper_body: {phi_b: 0.11244683860312285, phi_a_st: 0.07162821077319154, dphi_b: -0.143527235987065, dphi_k_st: 0.04286924718707261, dphi_k_sw: 0.10073051036501617, dphi_a_st: -0.07119343199208955, bias: -0.23396236359798175}
      inter_leg: {phi_t_st: 0.14000099292825377, phi_il: 0.0656579959164232, phi_k_st: 0.024294964665830247, phi_k_sw: -0.061680454571541164, phi_a_st: 0.012596736342406082, dphi_il: -0.23582734891004928, bias: 0.7219891994279747}
      stance_knee: {phi_k_st: -0.13063092043343702, dphi_k_st: 0.002261199973334168, bias: 0.12858828099070355}
      swing_knee: {phi_k_sw: 0.09392864342755583, dphi_k_sw: -0.02492433516708849, bias: -0.08331722288691774}
      stance_ankle: {phi_b: -0.031096180838755448, phi_k_st: -0.06766152733051928, phi_a_st: 0.16319196884089227, phi_a_sw: 0.13576419125505748, dphi_t_st: 0.024090274209323727, dphi_il: 0.06630359701710822, dphi_k_st: -0.17005375725296265, dphi_a_st: 0.01367761583058275, dphi_a_sw: 0.050916570183781006, bias: -0.40578835387353873}
      swing_ankle: {phi_a_sw: -0.08246420899311563, dphi_a_sw: 0.04102615874753185, bias: -0.014894660258359164}
      hip_adduction: {phi_a_st: 0.06745991846906613, dphi_a_st: 0.12214810165745926, phi_roll: -0.0063376705808979306, phi_yaw: -0.0937993673235832, phi_add: 0.10335097195012355, dphi_roll: 0.2983421620696917, dphi_yaw: 0.04418219604533432, dphi_add: 0.019060107397811915, bias: 0.17032831239685756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9339136039584809, inter_leg: 1.1398747566532326, stance_knee: 0.9814255257048826, swing_knee: 1.064115728045814, stance_ankle: 1.0003360860939285, swing_ankle: 0.9881007303009977, hip_adduction: 0.9927449799757412}
    pd_gains:
      upper_body: {kp: 36.8306231102644, kd: 1.0530258803138188}
      inter_leg: {kp: 28.088751671336272, kd: 0.2633146508778182}
      stance_knee: {kp: 39.60486142367488, kd: 1.2587728578909412}
      swing_knee: {kp: 2.7046862538488434, kd: 0.06949603862301809}
      stance_ankle: {kp: 34.42159642805617, kd: 0.47059894582484607}
      swing_ankle: {kp: 6.677199467711377, kd: 0.46105723139398175}
      hip_adduction: {kp: 15.575951739434592, kd: 1.093388373563352}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1101945311605792, phi_a_st: 0.08313846181935608, dphi_b: -0.1332347792511062, dphi_k_st: 0.06639022738562933, dphi_k_sw: 0.12161368886397275, dphi_a_st: -0.0680050461140298, bias: -0.22786571510403825}
      inter_leg: {phi_t_st: 0.14027683892475884, phi_il: 0.05519154496353682, phi_k_st: 0.013821547294781421, phi_k_sw: -0.0604537575719344, phi_a_st: -0.0008427204517732351, dphi_il: -0.2551886998335264, bias: 0.7180475595191034}
      stance_knee: {phi_k_st: -0.1185880869330805, dphi_k_st: 0.036014249368932334, bias: 0.1320527856849949}
      swing_knee: {phi_k_sw: 0.0654095066278668, dphi_k_sw: -0.015577971202090294, bias: -0.09659676386013491}
      stance_ankle: {phi_b: -0.04006115699661647, phi_k_st: -0.06027999721897886, phi_a_st: 0.1504663168222704, phi_a_sw: 0.13056803918829166, dphi_t_st: 0.0519686444361437, dphi_il: 0.04946947439238129, dphi_k_st: -0.15738468906060524, dphi_a_st: -0.0046437622650509665, dphi_a_sw: 0.060221596410691566, bias: -0.40356318712457767}
      swing_ankle: {phi_a_sw: -0.10681507829011568, dphi_a_sw: 0.05888553799021064, bias: -0.025263461995112934}
      hip_adduction: {phi_a_st: 0.028541551051216967, dphi_a_st: 0.08378129780577745, phi_roll: -0.0198363706103284, phi_yaw: -0.08932238768862141, phi_add: 0.07647827942048109, dphi_roll: 0.25563842507201356, dphi_yaw: 0.06422095754031587, dphi_add: 0.01353403314502883, bias: 0.1642257292031713}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9285075960216304, inter_leg: 1.1242740395207713, stance_knee: 1.0036387681760897, swing_knee: 1.0593963098383836, stance_ankle: 1.0022808251209798, swing_ankle: 0.9676669543019623, hip_adduction: 1.0114473549344751}
    pd_gains:
      upper_body: {kp: 36.85392746735848, kd: 1.0800481888823517}
      inter_leg: {kp: 28.083885013904556, kd: 0.26760669609513776}
      stance_knee: {kp: 39.63185430668699, kd: 1.2927984854322903}
      swing_knee: {kp: 2.6866053833642747, kd: 0.07723882827095327}
      stance_ankle: {kp: 34.442445521567116, kd: 0.4474176725680957}
      swing_ankle: {kp: 6.68941900354631, kd: 0.4627767812496268}
      hip_adduction: {kp: 15.579620218206497, kd: 1.10767043865087}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135908040494194, phi_a_st: 0.10060320090035714, dphi_b: -0.1132091503853836, dphi_k_st: 0.0591606421104419, dphi_k_sw: 0.11167482990883738, dphi_a_st: -0.06617936686921695, bias: -0.22180002995989695}
      inter_leg: {phi_t_st: 0.17678516174084385, phi_il: 0.056194758396269924, phi_k_st: 0.00986392741678134, phi_k_sw: -0.05787338482745173, phi_a_st: -0.0006643749845516916, dphi_il: -0.24686329790098951, bias: 0.7154322845842279}
      stance_knee: {phi_k_st: -0.13889850729200076, dphi_k_st: 0.06820814541080439, bias: 0.11039248565016892}
      swing_knee: {phi_k_sw: 0.09164692191991052, dphi_k_sw: -0.01694575913870215, bias: -0.08479022744365758}
      stance_ankle: {phi_b: -0.008481583919005688, phi_k_st: -0.05828675759537891, phi_a_st: 0.1514259097846052, phi_a_sw: 0.143900092496559, dphi_t_st: 0.05038177200457547, dphi_il: 0.07605102610440191, dphi_k_st: -0.17063817407472118, dphi_a_st: 0.0007548863397359316, dphi_a_sw: 0.02734278152050022, bias: -0.4069235718208089}
      swing_ankle: {phi_a_sw: -0.053395104979809156, dphi_a_sw: 0.017255329907641982, bias: -0.020767618442500576}
      hip_adduction: {phi_a_st: 0.06655572139146324, dphi_a_st: 0.0577694591644433, phi_roll: -0.002454757133006612, phi_yaw: -0.0741863147404588, phi_add: 0.07872638484757241, dphi_roll: 0.293786288420105, dphi_yaw: 0.0628992510544695, dphi_add: 0.053670523742890275, bias: 0.17296814693573476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9279647196533454, inter_leg: 1.1226999856569444, stance_knee: 0.9730437725665031, swing_knee: 1.0543024067636189, stance_ankle: 0.9554138057818035, swing_ankle: 0.9851389661555133, hip_adduction: 1.0152647514509006}
    pd_gains:
      upper_body: {kp: 36.85526056250101, kd: 1.0877043162845261}
      inter_leg: {kp: 28.060732875273697, kd: 0.2622827707527994}
      stance_knee: {kp: 39.64908444321418, kd: 1.2719361873182402}
      swing_knee: {kp: 2.699847434650565, kd: 0.07871530995112858}
      stance_ankle: {kp: 34.42617703747618, kd: 0.4669208507498459}
      swing_ankle: {kp: 6.676510391344456, kd: 0.4302156301622567}
      hip_adduction: {kp: 15.568395137644323, kd: 1.1021662320543748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11661028227417934, phi_a_st: 0.07508646698374943, dphi_b: -0.10631304362086773, dphi_k_st: 0.0902851454924507, dphi_k_sw: 0.11774491779056324, dphi_a_st: -0.07614673819822947, bias: -0.22896653486356094}
      inter_leg: {phi_t_st: 0.13553339798446778, phi_il: 0.07669947666128768, phi_k_st: 0.017512261206364423, phi_k_sw: -0.07009140415080613, phi_a_st: 0.0023020644885516244, dphi_il: -0.24196585889236708, bias: 0.7049923282005173}
      stance_knee: {phi_k_st: -0.1225294314932585, dphi_k_st: 0.06410232577341386, bias: 0.10853810584532343}
      swing_knee: {phi_k_sw: 0.08999193865689803, dphi_k_sw: -0.07553099287950961, bias: -0.10236024533416418}
      stance_ankle: {phi_b: -0.045421099529248804, phi_k_st: -0.06939173916750449, phi_a_st: 0.14814341780821816, phi_a_sw: 0.1319253808387274, dphi_t_st: 0.05026929470787304, dphi_il: 0.07188725566741637, dphi_k_st: -0.17047129735857652, dphi_a_st: 0.026921309584914017, dphi_a_sw: 0.05698879036055441, bias: -0.4072862345291879}
      swing_ankle: {phi_a_sw: -0.08501273380609597, dphi_a_sw: 0.054257173610227305, bias: -0.01821989606263709}
      hip_adduction: {phi_a_st: 0.028129259274575907, dphi_a_st: 0.06886314290007489, phi_roll: -0.023092686927603055, phi_yaw: -0.11537620100004668, phi_add: 0.09963743580205871, dphi_roll: 0.28907478010528814, dphi_yaw: 0.055030190367624375, dphi_add: 0.040983839895895414, bias: 0.15957524121132352}

winners:
  {}
winner_tournament_mean:
  {}
checksum: ee0c5f3875e2cd3f
